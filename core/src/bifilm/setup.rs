//! From a [`BifilmConfig`] to the coupled solver's [`IefgmSetup`]: the fluid mesh,
//! properties, numerics and walls, and the solid's particles at their initial
//! positions; and the far-field grid applied to a running simulation.

use crate::bifilm::efg::{Disk, EfgOptions, Integration, SolidShape, Square};
use crate::bifilm::iefgm::refinement::FollowingPatch;
use crate::bifilm::iefgm::thermal::ThermalSetup;
use crate::bifilm::iefgm::{CouplingMode, CouplingScheme, IefgmSetup, IefgmSimulation};
use crate::bifilm::ring::{Ring, RingGauge};
use crate::bifilm::solid::{ElasticSolid, Material, MaterialModel};
use crate::config::format_number;
use crate::config::ConfigError;
use crate::flow::heat::{HeatError, ThermalProperties};
use crate::flow::{
    FluidError, FluidNumerics, FluidProperties, Nonlinear, TimeScheme, Wall, WallConditions,
};
use crate::numerics::node_mesh::{Grading, NodeMesh};

use super::config::{
    BifilmConfig, MaterialKind, ModeKind, NonlinearKind, SchemeKind, ShapeKind, ThermalWallKind,
    TimeSchemeKind,
};
use super::farfield::{wall_config, wall_key, FarField};

/// Geometric grading with last/first element ratio `ratio` over `n` elements:
/// consecutive elements differ by `ratio^(1/(n−1))`.
fn grading(ratio: f64, n: usize) -> Grading {
    if n < 2 || (ratio - 1.0).abs() < 1e-12 {
        Grading::Uniform
    } else {
        Grading::Geometric {
            ratio: ratio.powf(1.0 / (n - 1) as f64),
        }
    }
}

impl BifilmConfig {
    /// The solid shape at its initial position (particles from the resolved
    /// numerics).
    pub fn shape(&self) -> Box<dyn SolidShape> {
        let n = self.numerics();
        let s = &self.solid;
        let centre = [s.centre_x, s.centre_y];
        match s.shape {
            ShapeKind::Disk => Box::new(Disk {
                centre,
                diameter: s.size,
                rings: n.rings,
            }),
            ShapeKind::Square => Box::new(Square {
                centre,
                side: s.size,
                per_side: n.per_side,
            }),
            ShapeKind::Ring => Box::new(self.ring()),
        }
    }

    /// The ring of a `shape = "ring"` scene (its data whatever the shape).
    pub fn ring(&self) -> Ring {
        let s = &self.solid;
        Ring {
            centre: [s.centre_x, s.centre_y],
            length: s.size,
            width: s.width,
            wall: s.wall,
            layers: self.numerics().layers,
        }
    }

    /// The fluid node mesh over the domain: the base mesh refined around the solid
    /// when `refinement.levels` > 0.
    pub fn fluid_mesh(&self) -> Result<NodeMesh, ConfigError> {
        Ok(match self.refinement()? {
            Some(r) => r.mesh(),
            None => self.base_mesh()?,
        })
    }

    /// The refinement that follows the solid, placed around its initial position
    /// (`None` when `refinement.levels` is 0).
    pub fn refinement(&self) -> Result<Option<FollowingPatch>, ConfigError> {
        if self.refinement.levels == 0 {
            return Ok(None);
        }
        let (lo, hi) = self.shape().bounding_box();
        let margin = self.numerics().refinement_margin;
        FollowingPatch::around(self.base_mesh()?, self.refinement.levels, margin, lo, hi)
            .map(Some)
            .map_err(|e| ConfigError::Inconsistent {
                key: "refinement.levels".into(),
                value: self.refinement.levels.to_string(),
                reason: e.to_string(),
            })
    }

    /// The unrefined fluid mesh of `[mesh]` (or the preset).
    pub fn base_mesh(&self) -> Result<NodeMesh, ConfigError> {
        let n = self.numerics();
        NodeMesh::graded(
            self.domain.width,
            self.domain.height,
            n.nx,
            n.ny,
            grading(n.grading_x, n.nx),
            grading(n.grading_y, n.ny),
        )
        .map_err(|e| ConfigError::Inconsistent {
            key: "mesh.nx".into(),
            value: n.nx.to_string(),
            reason: e.to_string(),
        })
    }

    /// The fluid solver's numerics: penalty, SUPG, the nonlinear treatment and its
    /// tolerance; a fresh LU every solve (no reuse across steps: the augmentation
    /// block changes every step, so the stale factorisation never contracted,
    /// measured 70 refactorisations in 70 steps on the Table 3.1 disk, and a step that
    /// depends only on the state restores bit for bit, docs/NUMERICS.md "Sparse nodal
    /// systems").
    pub fn fluid_numerics(&self) -> FluidNumerics {
        let n = self.numerics();
        FluidNumerics {
            penalty: n.penalty,
            supg: true,
            tolerance: n.fluid_tolerance,
            max_iterations: n.fluid_max_iterations,
            nonlinear: match n.nonlinear {
                NonlinearKind::Picard => Nonlinear::Picard,
                NonlinearKind::Linearised => Nonlinear::Linearised,
            },
            reuse_factorisation: false,
            time_scheme: match self.numerics.time_scheme {
                TimeSchemeKind::BackwardEuler => TimeScheme::BackwardEuler,
                TimeSchemeKind::Bdf2 => TimeScheme::Bdf2,
            },
        }
    }

    /// Everything the IEFGM solver needs, validated; with `farfield.enabled` the walls
    /// are those of a far field at rest ([`Self::setup_with_farfield`]).
    pub fn setup(&self) -> Result<IefgmSetup, ConfigError> {
        self.setup_with_farfield(&FarField::at_rest(self.domain.width, self.domain.height))
    }

    /// As [`Self::setup`], the walls taking `farfield`'s velocities when
    /// `farfield.enabled` (closed no-slip walls otherwise). Walls that move, now or
    /// later, turn the solver's energy-growth check off (it counts only the work of
    /// gravity).
    pub fn setup_with_farfield(&self, farfield: &FarField) -> Result<IefgmSetup, ConfigError> {
        self.validate()?;
        let n = self.numerics();
        let fluid_mesh = self.fluid_mesh()?;
        let walls = if self.farfield.enabled {
            farfield.wall_conditions(&fluid_mesh)
        } else if self.channel.enabled {
            self.channel.walls()
        } else {
            WallConditions::closed()
        };
        let options = EfgOptions {
            d_max: n.solid_support,
            cell_factor: 1.0,
            gauss_order: n.gauss_order,
            integration: Integration::VariationallyConsistent,
        };
        let material = Material {
            model: match self.solid.material {
                MaterialKind::Hooke => MaterialModel::Hooke,
                MaterialKind::NeoHooke => MaterialModel::NeoHooke,
            },
            youngs_modulus: self.solid.youngs_modulus,
            poisson: self.solid.poisson,
        };
        let shape = self.shape();
        let s_shape = self.solid.shape;
        let solid = ElasticSolid::new(shape.as_ref(), &options, material).map_err(|e| {
            ConfigError::Inconsistent {
                key: "solid.support".into(),
                value: format_number(n.solid_support),
                reason: format!(
                    "the solid's particles cannot be built ({} particles, spacing {} m): {e}",
                    self.particle_count(),
                    format_number(shape.spacing())
                ),
            }
        })?;
        Ok(IefgmSetup {
            fluid_mesh,
            fluid: FluidProperties {
                density: self.fluid.density,
                viscosity: self.fluid.viscosity,
            },
            fluid_numerics: self.fluid_numerics(),
            walls,
            solid,
            solid_density: self.solid.density,
            mode: match self.coupling.mode {
                ModeKind::Tracer => CouplingMode::Tracer,
                ModeKind::Rigid => CouplingMode::Rigid,
                ModeKind::Elastic => CouplingMode::Elastic,
                ModeKind::Fixed => CouplingMode::Fixed,
            },
            scheme: match self.coupling.scheme {
                SchemeKind::Explicit => CouplingScheme::Explicit,
                SchemeKind::Implicit => CouplingScheme::Implicit,
            },
            gravity: [self.gravity.x, self.gravity.y],
            max_step: n.max_step,
            safety: n.safety,
            fluid_support: n.fluid_support,
            thermal: self.thermal_setup(farfield)?,
            refinement: self.refinement()?,
            ring: (s_shape == ShapeKind::Ring).then(|| RingGauge::new(&self.ring())),
        })
    }

    /// The energy equation's setup with `physics.thermal` (`None` otherwise); the
    /// walls of kind `farfield` from `farfield`'s temperature.
    pub fn thermal_setup(&self, farfield: &FarField) -> Result<Option<ThermalSetup>, ConfigError> {
        if !self.physics.thermal {
            return Ok(None);
        }
        let t = &self.thermal;
        let mesh = self.fluid_mesh()?;
        let walls =
            farfield
                .thermal_walls(&mesh, t)
                .map_err(|reason| ConfigError::Inconsistent {
                    key: "farfield.T".into(),
                    value: "absent".into(),
                    reason,
                })?;
        Ok(Some(ThermalSetup {
            properties: ThermalProperties {
                density: self.fluid.density,
                specific_heat: t.specific_heat,
                conductivity: t.conductivity,
            },
            walls,
            initial: t.initial_temperature,
            initial_field: t
                .initial_from_farfield
                .then(|| {
                    (0..mesh.n_nodes())
                        .map(|k| {
                            let [x, y] = mesh.node_xy(k);
                            farfield.temperature_at(x, y)
                        })
                        .collect::<Option<Vec<f64>>>()
                        .ok_or_else(|| ConfigError::Inconsistent {
                            key: "thermal.initial_from_farfield".into(),
                            value: "true".into(),
                            reason: "the far field carries no temperature".into(),
                        })
                })
                .transpose()?,
            expansion: t.expansion,
            reference_temperature: t.reference_temperature,
            preheat: t.preheat,
        }))
    }
}

impl FarField {
    /// Sets the four walls of `sim`'s fluid to this far field's velocities
    /// ([`FarField::wall_conditions`]); the fluid's wall nodes take the new values at
    /// once (`FluidSolver::set_wall`).
    pub fn apply(&self, sim: &mut IefgmSimulation) -> Result<(), FluidError> {
        let walls = self.wall_conditions(sim.fluid().mesh());
        for wall in Wall::ALL {
            sim.fluid_mut().set_wall(wall, walls.get(wall).clone())?;
        }
        Ok(())
    }

    /// Sets the thermal walls of kind `farfield` of a thermal `sim` to this far field's
    /// temperatures (the fixed values are imposed at once, `HeatSolver::set_wall`);
    /// nothing for an isothermal simulation or walls of other kinds.
    pub fn apply_thermal(
        &self,
        sim: &mut IefgmSimulation,
        config: &BifilmConfig,
    ) -> Result<(), String> {
        let Some(thermal) = sim.thermal_mut() else {
            return Ok(());
        };
        let mesh = thermal.heat().mesh().clone();
        for wall in Wall::ALL {
            let c = wall_config(&config.thermal, wall);
            if c.kind != ThermalWallKind::Farfield {
                continue;
            }
            let bc = self.thermal_wall(&mesh, wall, c)?;
            thermal
                .heat_mut()
                .set_wall(wall, bc)
                .map_err(|e: HeatError| format!("thermal.{}: {e}", wall_key(wall)))?;
        }
        Ok(())
    }
}
