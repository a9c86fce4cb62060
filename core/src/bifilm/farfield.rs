//! The far-field input of the bifilm model: velocity samples on the exchange grid
//! ([`crate::exchange`]) spanning the whole bifilm domain, applied as wall velocities of
//! the fluid ([`WallBc::Nodal`]); a wall node takes the grid's bilinear interpolation
//! at its position.
//!
//! The velocities a master sends should carry no net inflow into the closed domain
//! (a divergence-free far field); the penalty fluid otherwise absorbs the imbalance as
//! a compression ∇·v = −p/λ with a large pressure. Temperature is not part of the
//! far field yet: the IEFGM coupled step carries no temperature.

use serde::{Deserialize, Serialize};

use crate::exchange::{ExchangeGrid, GRID_POINTS};
use crate::flow::{Wall, WallBc, WallConditions};
use crate::numerics::node_mesh::NodeMesh;

/// Velocity samples on the far-field grid over `[0, width] × [0, height]` (m, m/s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FarField {
    /// Domain width (m).
    pub width: f64,
    /// Domain height (m).
    pub height: f64,
    /// x velocity (m/s) at grid point `i + NX j`.
    pub u: Vec<f64>,
    /// y velocity (m/s) at grid point `i + NX j`.
    pub v: Vec<f64>,
}

impl FarField {
    /// A fluid at rest over `width × height` (m).
    pub fn at_rest(width: f64, height: f64) -> Self {
        Self {
            width,
            height,
            u: vec![0.0; GRID_POINTS],
            v: vec![0.0; GRID_POINTS],
        }
    }

    /// A far field sampled from `f(x, y) -> [u, v]` at the grid points.
    pub fn sampled(width: f64, height: f64, f: impl Fn(f64, f64) -> [f64; 2]) -> Self {
        let mut field = Self::at_rest(width, height);
        for (k, [x, y]) in field.grid().points().into_iter().enumerate() {
            let [u, v] = f(x, y);
            field.u[k] = u;
            field.v[k] = v;
        }
        field
    }

    /// The exchange grid over the domain.
    pub fn grid(&self) -> ExchangeGrid {
        ExchangeGrid::fmu(self.width, self.height)
    }

    /// Position (m) of grid point (i, j), 0-based.
    pub fn point(&self, i: usize, j: usize) -> [f64; 2] {
        self.grid().point(i, j)
    }

    /// Bilinear interpolation of the grid at (x, y) (m), clamped to the domain.
    pub fn velocity_at(&self, x: f64, y: f64) -> [f64; 2] {
        let grid = self.grid();
        [
            grid.interpolate(&self.u, x, y),
            grid.interpolate(&self.v, x, y),
        ]
    }

    /// The wall velocities of `mesh` (nodes in increasing coordinate along each wall)
    /// from the grid: every wall [`WallBc::Nodal`].
    pub fn wall_conditions(&self, mesh: &NodeMesh) -> WallConditions {
        let mut walls = WallConditions::closed();
        for wall in Wall::ALL {
            let values = mesh
                .wall_nodes(wall)
                .into_iter()
                .map(|k| {
                    let [x, y] = mesh.node_xy(k);
                    self.velocity_at(x, y)
                })
                .collect();
            *walls.get_mut(wall) = WallBc::Nodal(values);
        }
        walls
    }
}
