//! The far-field input of the bifilm model: velocity and temperature samples on the
//! exchange grid ([`crate::exchange`]) spanning the whole bifilm domain, applied as wall
//! velocities of the fluid ([`WallBc::Nodal`]) and, on the thermal walls of kind
//! `farfield`, as wall temperatures ([`ThermalBc::NodalTemperature`]); a wall node
//! takes the grid's bilinear interpolation at its position, so a far field linear in
//! x and y is reproduced exactly on the walls.
//!
//! The velocities a master sends should carry no net inflow into the closed domain
//! (a divergence-free far field); the penalty fluid otherwise absorbs the imbalance as
//! a compression ∇·v = −p/λ with a large pressure.

use serde::{Deserialize, Serialize};

use crate::exchange::{ExchangeGrid, GRID_POINTS};
use crate::flow::heat::{ThermalBc, ThermalWalls};
use crate::flow::{Wall, WallBc, WallConditions};
use crate::numerics::node_mesh::NodeMesh;

use super::config::{BifilmThermalConfig, ThermalWallConfig, ThermalWallKind};

/// The far-field temperature before a master sets one (K): the default
/// `thermal.initial_temperature` (the start value of Bifilm.fmu's `farfield.T`).
pub const FARFIELD_START_TEMPERATURE: f64 = 550.0;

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
    /// Temperature (K) at grid point `i + NX j` (empty in states written before the
    /// thermal far field: no wall of kind `farfield` can use it then).
    #[serde(default)]
    pub temperature: Vec<f64>,
}

impl FarField {
    /// A fluid at rest over `width × height` (m).
    pub fn at_rest(width: f64, height: f64) -> Self {
        Self {
            width,
            height,
            u: vec![0.0; GRID_POINTS],
            v: vec![0.0; GRID_POINTS],
            temperature: vec![FARFIELD_START_TEMPERATURE; GRID_POINTS],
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

    /// Bilinear interpolation of the grid's temperature at (x, y) (m), clamped to the
    /// domain; `None` when the field carries no temperature.
    pub fn temperature_at(&self, x: f64, y: f64) -> Option<f64> {
        (self.temperature.len() == GRID_POINTS)
            .then(|| self.grid().interpolate(&self.temperature, x, y))
    }

    /// The thermal walls of `mesh` from `config`: each wall's kind, the `farfield` ones
    /// as nodal temperatures from this grid (nodes in increasing coordinate along the
    /// wall). `Err` names a `farfield` wall when the field carries no temperature.
    pub fn thermal_walls(
        &self,
        mesh: &NodeMesh,
        config: &BifilmThermalConfig,
    ) -> Result<ThermalWalls, String> {
        let mut walls = ThermalWalls::insulated();
        for wall in Wall::ALL {
            *walls.get_mut(wall) = self.thermal_wall(mesh, wall, wall_config(config, wall))?;
        }
        Ok(walls)
    }

    /// One wall's condition ([`Self::thermal_walls`]).
    pub fn thermal_wall(
        &self,
        mesh: &NodeMesh,
        wall: Wall,
        c: &ThermalWallConfig,
    ) -> Result<ThermalBc, String> {
        Ok(match c.kind {
            ThermalWallKind::Insulated => ThermalBc::Insulated,
            ThermalWallKind::Fixed => ThermalBc::Temperature(c.temperature),
            ThermalWallKind::Convective => ThermalBc::Convective {
                h: c.htc,
                ambient: c.ambient,
            },
            ThermalWallKind::Flux => ThermalBc::HeatFlux(c.heat_flux),
            ThermalWallKind::Farfield => {
                let mut values = Vec::new();
                for k in mesh.wall_nodes(wall) {
                    let [x, y] = mesh.node_xy(k);
                    values.push(self.temperature_at(x, y).ok_or_else(|| {
                        format!(
                            "thermal.{}.kind = farfield but the far field carries no temperature",
                            wall_key(wall)
                        )
                    })?);
                }
                ThermalBc::NodalTemperature(values)
            }
        })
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

/// The `[thermal.<wall>]` table of `wall`.
pub fn wall_config(config: &BifilmThermalConfig, wall: Wall) -> &ThermalWallConfig {
    match wall {
        Wall::Left => &config.left,
        Wall::Right => &config.right,
        Wall::Bottom => &config.bottom,
        Wall::Top => &config.top,
    }
}

/// The scene key of `wall` (`left`, `right`, `bottom`, `top`).
pub fn wall_key(wall: Wall) -> &'static str {
    match wall {
        Wall::Left => "left",
        Wall::Right => "right",
        Wall::Bottom => "bottom",
        Wall::Top => "top",
    }
}
