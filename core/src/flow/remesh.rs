//! The fluid and the heat carried to another node mesh of the same domain (local
//! refinement that follows a solid, [`crate::numerics::refine`]): the same
//! properties, numerics, walls and clock, the fields by the conservative L²
//! transfer ([`refine::transfer`]: ∫ρv dΩ and ∫ρcT dΩ kept to round-off, the walls'
//! prescribed values kept), nodal wall data interpolated along the walls.

use crate::numerics::node_mesh::{NodeMesh, Wall};
use crate::numerics::refine::{self, wall_values};

use super::heat::{HeatError, HeatSolver, ThermalBc};
use super::{FluidError, FluidSolver, WallBc};

impl FluidSolver {
    /// This fluid on `mesh` (same domain): velocities transferred conservatively,
    /// walls with nodal data interpolated to the new wall nodes, the clock and the
    /// change floor kept; forces, loads and any augmentation block start empty (the
    /// coupling sets them every step), and BDF2's previous-step velocity is not
    /// carried (the step after a move is backward Euler, as after `set_velocity`).
    pub fn remeshed(&self, mesh: NodeMesh) -> Result<Self, FluidError> {
        let mut walls = self.walls.clone();
        for wall in Wall::ALL {
            if let WallBc::Nodal(values) = walls.get_mut(wall) {
                *values = wall_values(&self.mesh, &mesh, wall, values);
            }
        }
        let mut fluid = FluidSolver::new(mesh, self.props, self.numerics, walls)?;
        let v = refine::transfer(&self.mesh, &fluid.mesh, &self.velocity, 2, &fluid.dirichlet);
        fluid.set_velocity(&v)?;
        fluid.time = self.time;
        fluid.change_floor = self.change_floor;
        Ok(fluid)
    }
}

impl HeatSolver {
    /// This heat solve on `mesh` (same domain): the temperature transferred
    /// conservatively, nodal wall temperatures interpolated, the clock kept.
    pub fn remeshed(&self, mesh: NodeMesh) -> Result<Self, HeatError> {
        let mut walls = self.walls().clone();
        for wall in Wall::ALL {
            if let ThermalBc::NodalTemperature(values) = walls.get_mut(wall) {
                *values = wall_values(self.mesh(), &mesh, wall, values);
            }
        }
        let mut heat = HeatSolver::new(
            mesh,
            self.properties(),
            self.numerics(),
            walls,
            self.temperature()[0],
        )?;
        let t = refine::transfer(
            self.mesh(),
            heat.mesh(),
            self.temperature(),
            1,
            &heat.prescribed(),
        );
        heat.set_temperature(&t)?;
        heat.set_time(self.time());
        Ok(heat)
    }
}
