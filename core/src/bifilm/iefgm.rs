//! Immersed Element-Free Galerkin (IEFGM) coupling, PHYSICS.md part B, thesis
//! ch. III: a Lagrangian EFG solid ([`ElasticSolid`]) on top of the Eulerian
//! Q4 fluid ([`FluidSolver`]) that fills the whole domain, coupled by MLS.
//!
//! One step is the thesis's stages (b)–(f), each a function in [`coupling`]: interaction
//! force (3.3)/(3.7), distribution to the fluid (3.19)–(3.21), fluid solve, velocity
//! interpolation (3.18), particle move (3.22). Modes ([`CouplingMode`]): tracer, rigid
//! (a constraint on an inset ring and the enclosed fluid, [`rigid`], with the excess
//! inertia and weight on its rigid modes), elastic, fixed (the same constraint with the
//! motion held at rest); the hydrodynamic force and torque on the solid every step, two
//! ways ([`force`]); schemes ([`CouplingScheme`]):
//! the thesis's explicit one, and an implicit one with the solid's inertia and stiffness
//! pulled back to the fluid. A step is refused on divergence ([`IefgmError`]), energy
//! growth beyond [`ENERGY_MARGIN`] of the work budget included.
//!
//! [`IefgmSimulation`], [`IefgmSetup`], [`IefgmStepReport`]. Derivation and why (one MLS
//! matrix both ways, the implicit scheme): `docs/NUMERICS.md`, "IEFGM coupling".

pub mod coupling;
pub mod force;
pub mod refinement;
pub mod rigid;
pub mod thermal;

use crate::bifilm::ring::{RingGauge, RingMetrics};
use crate::bifilm::solid::{ElasticSolid, SolidError, SolidState};
use crate::flow::heat::HeatError;
use crate::flow::{
    FluidError, FluidNumerics, FluidProperties, FluidSolver, SolveReport, StepHistory, WallBc,
    WallConditions,
};
use crate::numerics::mls::{MlsError, MlsScratch};
use crate::numerics::neighbours::CellList;
use crate::numerics::node_mesh::NodeMesh;
use crate::numerics::refine::Patch;
use coupling::{CouplingMap, Footprint, MovedParticles, RigidMotion};
use force::{BodyForce, InnerRate};
use refinement::{node_tables, FollowingPatch};
use rigid::{BodyPose, FluidNodes, RigidBody, RigidConstraint};
use serde::{Deserialize, Serialize};
use thermal::{Thermal, ThermalBalance, ThermalSetup, ThermalState};
use thiserror::Error;

/// Rigidity penalty factor κ of the rigid mode (dimensionless): the
/// constraint force (κ W/Δt)(I − P)v on the constraint points
/// ([`rigid::RigidConstraint`]) removes the non-rigid part of their velocity
/// to O(1/κ) each step (measured in tests/iefgm.rs).
pub const RIGID_PENALTY: f64 = 1e3;

/// Hold factor of the fixed mode (dimensionless): the held body's rigid modes
/// q = (U, ω) carry the penalty (κ_h/Δt′) M (q − q_p)², M the fluid mass and polar
/// moment of the body's region, so that q leaks at F Δt′/(κ_h M) (measured on
/// Schäfer–Turek 2D-1: |q|/Ū ≈ 1e-6); Δt′ = min(Δt, ρf h_f²/μ) keeps the ring's and
/// the hold's penalties above the viscous stiffness in steps to a steady state.
pub const HOLD_PENALTY: f64 = 1e6;

/// Node rings added around the footprint of the augmentation block (the
/// block's pattern then survives a displacement of about one fluid spacing).
pub const FOOTPRINT_PAD: usize = 1;

/// Fewest steps of a pre-heat ([`IefgmSimulation`]'s thermal start): the
/// heat penetrates √(α t) ≈ 3.5 mm in the 1 s of ch. IV, resolved in time by
/// 50 backward-Euler steps to a few per cent of the penetration.
pub const PREHEAT_MIN_STEPS: f64 = 50.0;

/// Factor on the energy budget before a step is refused as unstable.
pub const ENERGY_MARGIN: f64 = 1.5;

/// Version of the serialised [`IefgmState`].
pub const IEFGM_STATE_VERSION: u32 = 2;

/// How the solid acts on the fluid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum CouplingMode {
    /// Passive tracer particles, no feedback.
    Tracer,
    /// Rigid body: translation and rotation, rigidity constraint on the fluid.
    Rigid,
    /// Elastic body ([`ElasticSolid`]).
    Elastic,
    /// Held body: the rigid constraint with the body's motion prescribed at rest
    /// ([`rigid`], [`HOLD_PENALTY`]); the fluid flows past it.
    Fixed,
}

/// Time coupling of the interaction force.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum CouplingScheme {
    /// Force from the state at tⁿ (thesis), stability-limited step.
    Explicit,
    /// Inertia and stiffness pulled back into the fluid system.
    Implicit,
}

/// Everything needed to start a coupled simulation.
#[derive(Debug, Clone)]
pub struct IefgmSetup {
    /// Fluid node mesh.
    pub fluid_mesh: NodeMesh,
    /// Fluid density and viscosity.
    pub fluid: FluidProperties,
    /// Fluid numerics (penalty, SUPG, nonlinear iteration).
    pub fluid_numerics: FluidNumerics,
    /// Wall conditions.
    pub walls: WallConditions,
    /// The solid, particles at their initial positions.
    pub solid: ElasticSolid,
    /// Solid density ρs (kg/m³).
    pub solid_density: f64,
    /// Coupling mode.
    pub mode: CouplingMode,
    /// Coupling scheme.
    pub scheme: CouplingScheme,
    /// Gravity (m/s²).
    pub gravity: [f64; 2],
    /// Upper bound on the internal step (s).
    pub max_step: f64,
    /// Fraction of the stability limits taken (0 < safety ≤ 1).
    pub safety: f64,
    /// MLS support size d_max over the fluid nodes (support d_max·h_f).
    pub fluid_support: f64,
    /// The energy equation and its buoyancy ([`thermal`]); `None`: isothermal (no
    /// temperature is computed, the step is the isothermal one bit for bit).
    pub thermal: Option<ThermalSetup>,
    /// Local refinement that follows the solid ([`refinement`]); `fluid_mesh` is then
    /// its current mesh. `None`: the fluid mesh stays as given.
    pub refinement: Option<FollowingPatch>,
    /// The ring bifilm's gauge ([`crate::bifilm::ring`]): wall thickness and enclosed
    /// area in the diagnostics (`None`: not a ring).
    pub ring: Option<RingGauge>,
}

/// Why a coupled step failed.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum IefgmError {
    /// A NaN or infinity appeared.
    #[error("non-finite {what} at {location}, t = {time} s")]
    NonFinite {
        /// Which quantity.
        what: &'static str,
        /// Where (particle index and position).
        location: String,
        /// Time at the end of the attempted step (s).
        time: f64,
    },
    /// Energy grew beyond what gravity supplied (an unstable coupling).
    #[error(
        "energy growth at t = {time} s: E = {energy:.4e} J/m exceeds {margin} x (E0 + W_gravity) = \
         {budget:.4e} J/m ({scheme:?} {mode:?} coupling unstable at dt = {dt:.3e} s; explicit needs \
         rho_s below about 3-4 rho_f and dt below the elastic limit, try the implicit scheme)"
    )]
    EnergyGrowth {
        /// Time at the end of the step (s).
        time: f64,
        /// Total energy (J/m).
        energy: f64,
        /// Allowed energy (J/m).
        budget: f64,
        /// The margin factor.
        margin: f64,
        /// Step (s).
        dt: f64,
        /// Mode.
        mode: CouplingMode,
        /// Scheme.
        scheme: CouplingScheme,
    },
    /// A particle left the fluid domain.
    #[error(
        "particle {particle} left the domain at t = {time} s: position ({:.6e}, {:.6e}) m outside \
         [{:.4e}, {:.4e}] x [{:.4e}, {:.4e}] m", position[0], position[1], domain.0[0], domain.1[0],
        domain.0[1], domain.1[1]
    )]
    ParticleLeftDomain {
        /// Particle index.
        particle: usize,
        /// Its position (m).
        position: [f64; 2],
        /// Domain (min, max) corners (m).
        domain: ([f64; 2], [f64; 2]),
        /// Time (s).
        time: f64,
    },
    /// The MLS moment matrix over the fluid nodes is singular at a particle.
    #[error("singular MLS over the fluid nodes at particle {particle} ({:.6e}, {:.6e}) m, t = {time} s: {source}", position[0], position[1])]
    SingularMls {
        /// Particle index.
        particle: usize,
        /// Particle position (m).
        position: [f64; 2],
        /// Time (s).
        time: f64,
        /// The MLS error.
        #[source]
        source: MlsError,
    },
    /// The fluid solve failed.
    #[error("fluid: {0}")]
    Fluid(#[from] FluidError),
    /// The solid failed.
    #[error("solid: {0}")]
    Solid(#[from] SolidError),
    /// The energy equation failed.
    #[error("heat: {0}")]
    Heat(#[from] HeatError),
    /// A setup parameter is out of range.
    #[error("IEFGM parameter {name} = {value} {unit} out of range: {allowed}")]
    InvalidParameter {
        /// Name.
        name: &'static str,
        /// Value.
        value: f64,
        /// Unit.
        unit: &'static str,
        /// Allowed range.
        allowed: &'static str,
    },
}

/// A failed [`IefgmSimulation::advance`]: the state is that of `reached_time`.
#[derive(Debug, Clone, Error, PartialEq)]
#[error("IEFGM advance stopped at t = {reached_time} s: {error}")]
pub struct AdvanceError {
    /// Time of the last completed sub-step (s).
    pub reached_time: f64,
    /// The cause.
    #[source]
    pub error: IefgmError,
}

/// What one coupled step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IefgmStepReport {
    /// Step (s).
    pub dt: f64,
    /// The fluid solve (None when skipped: quiescent tracer fluid).
    pub fluid: Option<SolveReport>,
    /// |Σ_k F_k − Σ_I F_I|∞ / Σ_I |F_I| (action–reaction, relative).
    pub action_reaction_residual: f64,
    /// Σ_I F_I, the total force the solid region applied to the fluid (N/m).
    pub total_force: [f64; 2],
    /// Total energy E after the step (J/m).
    pub energy: f64,
    /// Energy budget E0 + max(W, 0) (J/m).
    pub energy_budget: f64,
    /// Non-rigid fraction of the interpolated velocity (rigid mode):
    /// ‖(I − P)Φv‖ / ‖Φv‖ (mass-weighted RMS), 0 otherwise.
    pub non_rigid: f64,
    /// The hydrodynamic force and torque on the solid ([`force`]; the control-volume
    /// estimate is filled by [`IefgmSimulation::step`]).
    pub body_force: BodyForce,
}

impl IefgmStepReport {
    /// A step of length `dt` (s) with nothing measured yet.
    fn empty(dt: f64) -> Self {
        Self {
            dt,
            fluid: None,
            action_reaction_residual: 0.0,
            total_force: [0.0; 2],
            energy: 0.0,
            energy_budget: 0.0,
            non_rigid: 0.0,
            body_force: BodyForce::default(),
        }
    }
}

/// What an [`IefgmSimulation::advance`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdvanceReport {
    /// Sub-steps taken.
    pub steps: u64,
    /// Last sub-step length (s).
    pub dt: f64,
    /// Largest action–reaction residual over the sub-steps.
    pub max_action_reaction_residual: f64,
}

/// Outputs of the coupled model (what Bifilm.fmu reports after a step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diagnostics {
    /// Area-weighted centroid of the particles (m).
    pub centroid: [f64; 2],
    /// Area-weighted mean particle velocity (m/s).
    pub velocity: [f64; 2],
    /// Rotation angle (rad, counter-clockwise; rigid: integrated ω, else the
    /// best-fit rotation against the initial positions).
    pub rotation: f64,
    /// Least-squares angular velocity (rad/s).
    pub angular_velocity: f64,
    /// Solid area (m²): [`ElasticSolid::area`] (rigid and tracer: the initial one).
    pub area: f64,
    /// (A − A0)/A0.
    pub area_change: f64,
    /// x extent of the particles (m).
    pub frontal_width: f64,
    /// Largest principal strain ([`ElasticSolid::max_strain`]; 0 rigid/tracer).
    pub max_strain: f64,
    /// Largest nodal fluid speed (m/s).
    pub fluid_max_speed: f64,
    /// ρf |v| d0/μ with d0 the initial frontal width.
    pub reynolds: f64,
    /// Internal steps taken since the start.
    pub substeps: u64,
    /// Action–reaction residual of the last step (relative).
    pub action_reaction_residual: f64,
    /// The hydrodynamic force and torque on the solid in the last step ([`force`]).
    pub body_force: BodyForce,
    /// The thermal outputs (`None` when isothermal).
    pub thermal: Option<ThermalDiagnostics>,
    /// The ring's wall and opening (`None`: not a ring).
    pub ring: Option<RingMetrics>,
    /// ρf |v|max H/μ with H the domain height (the thesis's Reynolds number of ch. V).
    pub reynolds_height: f64,
}

/// The thermal outputs of the coupled model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThermalDiagnostics {
    /// Temperature (K) of the fluid at the solid's centroid: the solid's
    /// ([`thermal`], "The solid's heat").
    pub solid_temperature: f64,
    /// ∫ ρc T dA (J/m) over the domain.
    pub heat_content: f64,
    /// The last step's balance (wall heat flows in [`crate::flow::Wall::ALL`] order).
    pub balance: ThermalBalance,
}

/// Serialisable dynamic state (FMU get/set state), versioned. The solid's own
/// dynamic state ([`SolidState`], the updated-Lagrangian Hooke history
/// included) travels with it, so a serde round trip restores bit for bit.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct IefgmState {
    /// [`IEFGM_STATE_VERSION`].
    pub version: u32,
    /// Time (s).
    pub time: f64,
    /// Fluid nodal velocities (interleaved, m/s).
    pub fluid_velocity: Vec<f64>,
    /// Particle positions (m).
    pub particles: Vec<[f64; 2]>,
    /// Particle velocities (m/s).
    pub particle_velocities: Vec<[f64; 2]>,
    /// Lagged particle accelerations (m/s²).
    pub acceleration: Vec<[f64; 2]>,
    /// Integrated rotation angle (rad, rigid mode).
    pub angle: f64,
    /// Internal steps.
    pub substeps: u64,
    /// Energy at the start (J/m).
    pub energy0: f64,
    /// Work of the buoyancy-corrected weight so far (J/m).
    pub gravity_work: f64,
    /// Last action–reaction residual.
    pub residual: f64,
    /// The solid's state (elastic mode; rigid and tracer modes never change
    /// the solid).
    #[serde(default)]
    pub solid: Option<SolidState>,
    /// Whether a wall has driven the flow so far (energy check off).
    #[serde(default)]
    pub walls_driven: bool,
    /// The temperature (thermal simulations only).
    #[serde(default)]
    pub thermal: Option<ThermalState>,
    /// The force on the solid in the last step (an output, restored with the state).
    #[serde(default)]
    pub body_force: BodyForce,
    /// The refined patch of the fluid mesh (refined simulations only).
    #[serde(default)]
    pub patch: Option<Patch>,
    /// Times the patch has moved.
    #[serde(default)]
    pub remeshes: u64,
    /// Sorted fluid nodes of the augmentation block (empty: none). The block's node
    /// set is history (kept while it covers the footprint, [`FOOTPRINT_PAD`]) and
    /// fixes the sparse pattern, hence the LU's pivot order: restored with the state,
    /// a continuation equals the uninterrupted run bit for bit. A state without it
    /// (written before it existed) continues to the LU's round-off.
    #[serde(default)]
    pub block_nodes: Vec<usize>,
    /// The fluid spacing (m) of the rigid constraint's ring layout (rigid and fixed
    /// modes, after the first step): history like the block's node set
    /// ([`rigid::RigidBody::layout_spacing`]).
    #[serde(default)]
    pub ring_spacing: Option<f64>,
    /// BDF2's previous-step fluid velocity and step ([`crate::flow::StepHistory`]);
    /// absent with backward Euler and in states written before it (then the next
    /// step after a restore is backward Euler).
    #[serde(default)]
    pub fluid_history: Option<FluidHistoryState>,
}

/// Serialisable [`crate::flow::StepHistory`]: v^{n−1} (m/s, interleaved) and Δt_{n−1} (s).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FluidHistoryState {
    /// v^{n−1} (m/s).
    pub velocity: Vec<f64>,
    /// Δt_{n−1} (s).
    pub dt: f64,
}

impl FluidHistoryState {
    fn of(h: &StepHistory) -> Self {
        Self {
            velocity: h.velocity.clone(),
            dt: h.dt,
        }
    }
    fn history(&self) -> StepHistory {
        StepHistory {
            velocity: self.velocity.clone(),
            dt: self.dt,
        }
    }
}

/// The coupled fluid + solid model. Clone is a deep copy.
#[derive(Debug, Clone)]
pub struct IefgmSimulation {
    fluid: FluidSolver,
    solid: ElasticSolid,
    solid_density: f64,
    mode: CouplingMode,
    scheme: CouplingScheme,
    gravity: [f64; 2],
    max_step: f64,
    safety: f64,
    fluid_support: f64,
    node_xy: Vec<[f64; 2]>,
    node_cells: CellList,
    node_area: Vec<f64>,
    domain: ([f64; 2], [f64; 2]),
    /// Particle positions xⁿ (m), velocities v_Iⁿ (m/s), lagged accelerations.
    x: Vec<[f64; 2]>,
    v: Vec<[f64; 2]>,
    accel: Vec<[f64; 2]>,
    /// m̃_I = (ρs − ρf) V_I and ρs V_I (kg/m).
    excess_mass: Vec<f64>,
    mass: Vec<f64>,
    area0: f64,
    width0: f64,
    /// Explicit elastic step limit (s), ∞ when not elastic.
    elastic_limit: f64,
    time: f64,
    angle: f64,
    substeps: u64,
    energy0: f64,
    /// M_s |g| L (J/m): the scale of the energy-growth floor.
    energy_scale: f64,
    gravity_work: f64,
    residual: f64,
    /// Whether a wall has prescribed a non-zero velocity at any step so far
    /// (sticky: the work such a wall did is not in the energy budget and its
    /// energy stays in the fluid), so the energy-growth check is off.
    driven_walls: bool,
    neighbours: Vec<usize>,
    mls: MlsScratch,
    /// Rigid and fixed modes: the body (reference geometry, excess mass and moment).
    body: Option<RigidBody>,
    /// The energy equation and its buoyancy (`None`: isothermal).
    thermal: Option<Thermal>,
    /// The force on the solid in the last step.
    body_force: BodyForce,
    /// The step's rate of change of the momentum inside the body and the centroid
    /// (between the stage that measures it and [`Self::step`]'s control volume).
    pending_force: (InnerRate, [f64; 2]),
    /// Local refinement that follows the solid (`None`: a fixed mesh).
    refinement: Option<FollowingPatch>,
    /// Times the refined patch has moved.
    remeshes: u64,
    /// The ring's gauge (`None`: not a ring).
    ring: Option<RingGauge>,
}

fn invalid(
    name: &'static str,
    value: f64,
    unit: &'static str,
    allowed: &'static str,
) -> IefgmError {
    IefgmError::InvalidParameter {
        name,
        value,
        unit,
        allowed,
    }
}

/// Whether any wall prescribes a non-zero velocity (does work on the fluid).
fn walls_driven(walls: &WallConditions) -> bool {
    crate::flow::Wall::ALL.iter().any(|&w| match walls.get(w) {
        WallBc::Velocity(v) => v[0] != 0.0 || v[1] != 0.0,
        WallBc::Parabolic { v_max } => *v_max != 0.0,
        WallBc::Nodal(vals) => vals.iter().any(|v| v[0] != 0.0 || v[1] != 0.0),
        WallBc::NoSlip | WallBc::Slip | WallBc::ParallelFlow | WallBc::TractionFree => false,
    })
}

/// Checks the scalars of a setup: ρs, the step bound, the safety factor, the
/// fluid MLS support d_max (3.17) and gravity; a solid with particles.
fn check_setup(setup: &IefgmSetup) -> Result<(), IefgmError> {
    let IefgmSetup {
        solid_density,
        max_step,
        safety,
        fluid_support,
        gravity,
        ..
    } = *setup;
    if !(solid_density.is_finite() && solid_density > 0.0) {
        return Err(invalid(
            "solid_density",
            solid_density,
            "kg/m3",
            "finite, > 0",
        ));
    }
    if !(max_step.is_finite() && max_step > 0.0) {
        return Err(invalid("max_step", max_step, "s", "finite, > 0"));
    }
    if !(safety.is_finite() && safety > 0.0 && safety <= 1.0) {
        return Err(invalid("safety", safety, "1", "0 < safety <= 1"));
    }
    if !(fluid_support.is_finite() && (1.5..=6.0).contains(&fluid_support)) {
        return Err(invalid("fluid_support", fluid_support, "1", "1.5 to 6"));
    }
    for g in gravity {
        if !g.is_finite() {
            return Err(invalid("gravity", g, "m/s2", "finite"));
        }
    }
    if setup.solid.is_empty() {
        return Err(invalid("solid particles", 0.0, "1", "at least 3"));
    }
    Ok(())
}

/// Cell list over the fluid nodes for the MLS neighbours of (3.17), cells of
/// the support radius `fluid_support`·h_max (h_max the largest fluid spacing).
fn fluid_node_cells(
    mesh: &NodeMesh,
    node_xy: &[[f64; 2]],
    fluid_support: f64,
) -> Result<CellList, IefgmError> {
    let h_max = mesh
        .xs()
        .windows(2)
        .chain(mesh.ys().windows(2))
        .map(|w| w[1] - w[0])
        .fold(0.0, f64::max);
    CellList::new(node_xy, fluid_support * h_max)
        .map_err(|e| FluidError::Mesh(format!("cell list over the fluid nodes: {e}")).into())
}

/// Bounding box (min, max corners, m) of the particles.
fn bounding_box(x: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    x.iter().fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        },
    )
}

/// Operator X acting on the interpolated particle velocities u = Φv in the
/// implicit/rigid fluid system (the part pulled back into the matrix).
struct ParticleOperator {
    /// Diagonal s_I (both components), N s/m per metre.
    diagonal: Vec<f64>,
    /// Triplets (row dof, col dof, value).
    triplets: Vec<(usize, usize, f64)>,
}

impl ParticleOperator {
    /// X u per particle.
    fn apply(&self, u: &[[f64; 2]]) -> Vec<[f64; 2]> {
        let mut out: Vec<[f64; 2]> = u
            .iter()
            .zip(&self.diagonal)
            .map(|(u, s)| [s * u[0], s * u[1]])
            .collect();
        for &(r, c, v) in &self.triplets {
            out[r / 2][r % 2] += v * u[c / 2][c % 2];
        }
        out
    }

    /// B = Φᵀ X Φ over the footprint dofs (row-major): X pulled back to the
    /// fluid nodes by the MLS map of (3.18)/(3.21).
    fn pull_back(&self, map: &CouplingMap, fp: &Footprint) -> Vec<f64> {
        let mut block = vec![0.0; fp.len() * fp.len()];
        coupling::pull_back_diagonal(map, fp, &self.diagonal, &mut block);
        coupling::pull_back_triplets(map, fp, &self.triplets, &mut block);
        block
    }
}

/// Lagged particle accelerations (v^{n+1} − vⁿ)/Δt (m/s²), the aⁿ of the
/// explicit (3.3) at the next step.
fn lagged_acceleration(accel: &mut [[f64; 2]], new: &[[f64; 2]], old: &[[f64; 2]], dt: f64) {
    for (a, (un, uo)) in accel.iter_mut().zip(new.iter().zip(old)) {
        *a = [(un[0] - uo[0]) / dt, (un[1] - uo[1]) / dt];
    }
}

impl IefgmSimulation {
    /// Validates the setup, builds the fluid and the MLS neighbour structure.
    pub fn new(setup: IefgmSetup) -> Result<Self, IefgmError> {
        check_setup(&setup)?;
        let IefgmSetup {
            fluid_mesh,
            fluid,
            fluid_numerics,
            walls,
            solid,
            solid_density,
            mode,
            scheme,
            gravity,
            max_step,
            safety,
            fluid_support,
            thermal,
            refinement,
            ring,
        } = setup;
        if let Some(r) = &refinement {
            if r.mesh() != fluid_mesh {
                return Err(invalid(
                    "fluid mesh",
                    fluid_mesh.n_nodes() as f64,
                    "nodes",
                    "the refinement's mesh (its base refined over its patch)",
                ));
            }
        }
        let driven_walls = walls_driven(&walls);
        let fluid_solver = FluidSolver::new(fluid_mesh, fluid, fluid_numerics, walls)?;
        let preheat = thermal.as_ref().map_or(0.0, |t| t.preheat);
        let thermal = thermal
            .map(|t| Thermal::new(t, &fluid_solver))
            .transpose()?;
        let mesh = fluid_solver.mesh();
        let (node_xy, node_cells, node_area) = node_tables(mesh, fluid_support)?;
        let (xs, ys) = (mesh.xs(), mesh.ys());
        let domain = ([xs[0], ys[0]], [xs[xs.len() - 1], ys[ys.len() - 1]]);
        let x = solid.positions().to_vec();
        let areas = solid.particle_areas();
        let rho_f = fluid.density;
        let excess_mass: Vec<f64> = areas.iter().map(|a| (solid_density - rho_f) * a).collect();
        let mass: Vec<f64> = areas.iter().map(|a| solid_density * a).collect();
        let n = x.len();
        let (lo, hi) = bounding_box(&x);
        let body = matches!(mode, CouplingMode::Rigid | CouplingMode::Fixed)
            .then(|| RigidBody::new(&solid, solid_density, &mass, &excess_mass));
        let sim = Self {
            fluid: fluid_solver,
            area0: solid.area(),
            width0: hi[0] - lo[0],
            solid,
            solid_density,
            mode,
            scheme,
            gravity,
            max_step,
            safety,
            fluid_support,
            node_xy,
            node_cells,
            node_area,
            domain,
            v: vec![[0.0; 2]; n],
            accel: vec![[0.0; 2]; n],
            x,
            excess_mass,
            mass,
            elastic_limit: f64::INFINITY,
            time: 0.0,
            angle: 0.0,
            substeps: 0,
            energy0: 0.0,
            energy_scale: 0.0,
            gravity_work: 0.0,
            residual: 0.0,
            driven_walls,
            neighbours: Vec::new(),
            mls: MlsScratch::default(),
            body,
            thermal,
            body_force: BodyForce::default(),
            pending_force: Default::default(),
            refinement,
            remeshes: 0,
            ring,
        };
        sim.preheat(preheat)?.start()
    }

    /// Thesis ch. IV's pre-heat: the liquid alone (fluid and heat, the solid not
    /// yet placed) convects for `duration` (s) in staggered backward-Euler steps
    /// of at most `duration`/[`PREHEAT_MIN_STEPS`] and `safety` fluid spacings per
    /// step (the advective limit of [`Self::stable_step`]; no coupling limit
    /// applies without the solid); then both clocks return to 0. Nothing when
    /// `duration` is 0 or the simulation isothermal.
    fn preheat(mut self, duration: f64) -> Result<Self, IefgmError> {
        if !(duration.is_finite() && duration >= 0.0) {
            return Err(invalid("preheat", duration, "s", "finite, >= 0"));
        }
        // Out of `self` while it runs (a failure drops the whole simulation anyway).
        let Some(mut thermal) = self.thermal.take() else {
            return Ok(self);
        };
        let mesh = self.fluid.mesh();
        let spacing = |c: &[f64]| {
            c.windows(2)
                .map(|w| w[1] - w[0])
                .fold(f64::INFINITY, f64::min)
        };
        let h = spacing(mesh.xs()).min(spacing(mesh.ys()));
        let mut t = 0.0;
        while duration - t > 1e-12 * duration {
            let vmax = self.fluid_max_speed();
            let mut dt = (duration / PREHEAT_MIN_STEPS).min(duration - t);
            if vmax > 0.0 {
                dt = dt.min(self.safety * h / vmax);
            }
            thermal.advance(dt, &self.fluid)?;
            thermal.apply_buoyancy(&mut self.fluid, self.gravity);
            self.fluid.step(dt)?;
            t += dt;
        }
        self.fluid.set_time(0.0);
        thermal.heat_mut().set_time(0.0);
        self.thermal = Some(thermal);
        Ok(self)
    }

    /// The start: particles inside the domain with a regular MLS map (3.17),
    /// the elastic step limit, E(0) and the energy scale M_s |g| L.
    fn start(mut self) -> Result<Self, IefgmError> {
        self.check_domain(&self.x.clone(), 0.0)?;
        self.map(&self.x.clone(), 0.0)?;
        if self.mode == CouplingMode::Elastic {
            self.elastic_limit = self.elastic_step_limit()?;
        }
        self.energy0 = self.energy();
        let (lo, hi) = self.domain;
        let diagonal = (hi[0] - lo[0]).hypot(hi[1] - lo[1]);
        self.energy_scale =
            self.mass.iter().sum::<f64>() * self.gravity[0].hypot(self.gravity[1]) * diagonal;
        Ok(self)
    }

    /// Explicit elastic step limit (s): Δt_e = h / c with the plane-strain
    /// P-wave speed c = √(E(1−ν)/((1+ν)(1−2ν)) / ρ_e), ρ_e = min(ρf, ρs) (with
    /// the excess inertia lagged only the fluid mass under the body resists
    /// f_int instantly) and h = max(h_s, h_f): f_int reaches the fluid through
    /// Φᵀ, which filters out the particle-scale modes finer than the fluid
    /// spacing. This is the thesis's h_s/√(E/ρs) with the modulus, density and
    /// length the lagged scheme actually sees. Measured on the Table 3.1 disk
    /// (E = 1e4 and 1e5 Pa, tests/iefgm.rs): stable at 2.4 Δt_e, energy growth
    /// at 4.7 Δt_e, so safety ≤ 1 keeps a margin above 2.
    fn elastic_step_limit(&self) -> Result<f64, IefgmError> {
        let m = self.solid.material();
        let (e, nu) = (m.youngs_modulus, m.poisson);
        let modulus = e * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu));
        let rho = self.fluid.properties().density.min(self.solid_density);
        let mesh = self.fluid.mesh();
        let h_f = self
            .x
            .iter()
            .map(|&p| coupling::local_spacing(mesh, p))
            .fold(f64::INFINITY, f64::min);
        Ok(self.solid.spacing().max(h_f) / (modulus / rho).sqrt())
    }

    fn map(&mut self, x: &[[f64; 2]], time: f64) -> Result<CouplingMap, IefgmError> {
        CouplingMap::build(
            self.fluid.mesh(),
            &self.node_xy,
            &self.node_cells,
            x,
            self.fluid_support,
            &mut self.neighbours,
            &mut self.mls,
        )
        .map_err(|e| IefgmError::SingularMls {
            particle: e.particle,
            position: x[e.particle],
            time,
            source: e.source,
        })
    }

    fn check_domain(&self, x: &[[f64; 2]], time: f64) -> Result<(), IefgmError> {
        let (lo, hi) = self.domain;
        for (particle, p) in x.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(IefgmError::NonFinite {
                    what: "particle position",
                    location: format!("particle {particle} ({}, {})", p[0], p[1]),
                    time,
                });
            }
            if p[0] < lo[0] || p[0] > hi[0] || p[1] < lo[1] || p[1] > hi[1] {
                return Err(IefgmError::ParticleLeftDomain {
                    particle,
                    position: *p,
                    domain: self.domain,
                    time,
                });
            }
        }
        Ok(())
    }

    /// Total energy E (J/m): fluid kinetic + excess kinetic + strain energy.
    fn energy(&self) -> f64 {
        let rho = self.fluid.properties().density;
        let v = self.fluid.velocity();
        let fluid: f64 = self
            .node_area
            .iter()
            .enumerate()
            .map(|(k, a)| 0.5 * rho * a * (v[2 * k] * v[2 * k] + v[2 * k + 1] * v[2 * k + 1]))
            .sum();
        let excess: f64 = self
            .excess_mass
            .iter()
            .zip(&self.v)
            .map(|(m, u)| 0.5 * m * (u[0] * u[0] + u[1] * u[1]))
            .sum();
        let strain = if self.mode == CouplingMode::Elastic {
            self.solid.strain_energy()
        } else {
            0.0
        };
        fluid + excess + strain
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The coupling mode.
    pub fn mode(&self) -> CouplingMode {
        self.mode
    }

    /// The coupling scheme.
    pub fn scheme(&self) -> CouplingScheme {
        self.scheme
    }

    /// Explicit elastic stability limit (s) without the safety factor
    /// (∞ unless elastic).
    pub fn elastic_limit(&self) -> f64 {
        self.elastic_limit
    }

    /// The step the scheme takes now (s): min(max_step, safety·h_f/|v|max,
    /// safety·Δt_e (explicit elastic only)).
    ///
    /// * advective: a particle moves at most `safety` local fluid spacings per
    ///   step (3.22 is explicit; the MLS map and the footprint follow it);
    ///   |v|max over the particles and the fluid nodes within the coupling's
    ///   reach of them (the particles' box grown by `fluid_support` spacings, the
    ///   nodes their velocity is interpolated from) — the fluid and the heat are
    ///   backward Euler, so a fast wall layer far from the solid limits neither;
    /// * elastic ([`Self::elastic_limit`]): only for the explicit elastic
    ///   scheme; the implicit scheme takes f_int into the fluid matrix;
    /// * viscous ρf h_f²/μ: does not apply, viscosity is backward Euler in the
    ///   fluid (unconditionally stable) and never lagged by the coupling;
    /// * a fixed body does not move: max_step alone.
    pub fn stable_step(&self) -> f64 {
        let mesh = self.fluid.mesh();
        let h = self
            .x
            .iter()
            .map(|&p| coupling::local_spacing(mesh, p))
            .fold(f64::INFINITY, f64::min);
        let vmax = self
            .fluid_speed_near_solid()
            .max(self.v.iter().map(|u| u[0].hypot(u[1])).fold(0.0, f64::max));
        let mut dt = self.max_step;
        // A held body does not move: only the step bound applies (backward Euler).
        if vmax > 0.0 && self.mode != CouplingMode::Fixed {
            dt = dt.min(self.safety * h / vmax);
        }
        if self.mode == CouplingMode::Elastic && self.scheme == CouplingScheme::Explicit {
            dt = dt.min(self.safety * self.elastic_limit);
        }
        dt
    }

    /// Largest nodal fluid speed over the nodes of the particles' bounding box grown
    /// by `fluid_support` local spacings on each side (m/s).
    fn fluid_speed_near_solid(&self) -> f64 {
        let mesh = self.fluid.mesh();
        let (lo, hi) = bounding_box(&self.x);
        let reach = |p: [f64; 2]| self.fluid_support * coupling::local_spacing(mesh, p);
        let (r_lo, r_hi) = (reach(lo), reach(hi));
        let range = |lines: &[f64], a: f64, b: f64| {
            let start = lines.partition_point(|&l| l < a).saturating_sub(1);
            let end = lines.partition_point(|&l| l <= b).min(lines.len() - 1);
            start..=end
        };
        let mut vmax: f64 = 0.0;
        for j in range(mesh.ys(), lo[1] - r_lo, hi[1] + r_hi) {
            for i in range(mesh.xs(), lo[0] - r_lo, hi[0] + r_hi) {
                let v = self.fluid.node_velocity(mesh.node(i, j));
                vmax = vmax.max(v[0].hypot(v[1]));
            }
        }
        vmax
    }

    fn fluid_max_speed(&self) -> f64 {
        let v = self.fluid.velocity();
        (0..v.len() / 2)
            .map(|k| v[2 * k].hypot(v[2 * k + 1]))
            .fold(0.0, f64::max)
    }

    /// One coupled step (b)–(f) of length `dt` (s). On error the state is
    /// unchanged.
    pub fn step(&mut self, dt: f64) -> Result<IefgmStepReport, IefgmError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(invalid("dt", dt, "s", "finite, > 0"));
        }
        // Walls may be changed between steps (the far field, `fluid_mut`).
        self.driven_walls |= walls_driven(self.fluid.walls());
        let old_mesh = self.follow_solid()?;
        let t_new = self.time + dt;
        let backup_velocity = self.fluid.velocity().to_vec();
        let backup_time = self.fluid.time();
        let backup_history = self.fluid.history().cloned();
        let backup_heat = self.thermal.as_ref().map(Thermal::state);
        let mut result = self.try_step(dt, t_new);
        if let Ok(report) = result.as_mut() {
            self.record_force(report, &backup_velocity, dt);
        }
        if result.is_err() {
            // The fluid keeps its velocity on its own errors; restore it after
            // failures of the later stages too.
            self.fluid
                .set_velocity(&backup_velocity)
                .expect("same length, finite: it was the fluid's own state");
            self.fluid
                .set_history(backup_history)
                .expect("same length, finite, dt > 0: it was the fluid's own history");
            self.fluid.set_time(backup_time);
            if let (Some(th), Some(state)) = (self.thermal.as_mut(), backup_heat) {
                th.restore(&state)
                    .expect("the solver's own field: same length, finite");
            }
            if let Some(old) = old_mesh {
                self.put_back(old);
            }
        }
        result
    }

    /// One coupled step (b)–(f) (PHYSICS.md part B, (3.17)–(3.22)) as its
    /// stages; the caller restores the fluid on error.
    fn try_step(&mut self, dt: f64, t_new: f64) -> Result<IefgmStepReport, IefgmError> {
        // (3.4) energy first: T^{n+1} advected by vⁿ, its buoyancy on the fluid.
        if let Some(th) = self.thermal.as_mut() {
            th.advance(dt, &self.fluid)?;
            th.apply_buoyancy(&mut self.fluid, self.gravity);
        }
        let x = self.x.clone();
        // The rigid body couples through its constraint, not through Φ.
        let held = matches!(self.mode, CouplingMode::Rigid | CouplingMode::Fixed);
        let map = if held {
            CouplingMap::default()
        } else {
            self.map(&x, self.time)?
        };
        let mut report = IefgmStepReport::empty(dt);
        if self.mode == CouplingMode::Tracer {
            return self.tracer_step(&map, x, dt, t_new, report);
        }
        if held {
            return self.rigid_body_step(x, dt, t_new, report);
        }
        // (b) interaction force at the particles, from the state at tⁿ.
        let fint = self.internal_force(&x, t_new)?;
        let forces = self.interaction_force(&x, fint.as_deref(), dt, t_new)?;
        // (c) distribute to the fluid nodes.
        let loads = self.distribute_force(&map, &forces);
        // The implicit part X of the particle equations, pulled back to the fluid.
        let op = self.particle_operator(&x, dt)?;
        let block = self.assemble_block(&map, &op)?;
        // (f) fluid solve.
        let solve = self.fluid.step(dt)?;
        let vf = self.fluid.velocity().to_vec();
        // (d) interpolate the solid velocity.
        let u = self.interpolate_velocity(&map, &vf, t_new)?;
        // Action–reaction: Σ_k (F_k − (B v)_k) against Σ_I (F_I − (X u)_I).
        let xu = op.apply(&u);
        let block = block.as_ref().map(|(fp, b)| (&fp.dofs[..], &b[..]));
        let (total_force, residual) = coupling::action_reaction(&forces, &xu, &loads, block, &vf);
        report.action_reaction_residual = residual;
        report.total_force = total_force;
        report.body_force = self.elastic_force(&x, &forces, &xu, &u, total_force, dt);
        // (e) move the particles.
        let moved = self.move_particles(&x, &u, dt);
        self.check_domain(&moved.positions, t_new)?;
        report.fluid = Some(solve);
        self.commit(moved, dt, t_new, report)
    }

    /// Rigid step (PHYSICS.md part B, (3.3)/(3.7) and (3.24) generalised, on
    /// the rigid modes q = (U, ω) of the constraint, [`rigid`]): (b) the body's
    /// weight and inertia load on q, (c) distributed by the rows ℓ of
    /// q = L v, the constraint and the inertia Σ_a M̃_a ℓ_aᵀℓ_a/Δt (the
    /// consistent Φᵀ M̃ P Φ/Δt: inertia on the rigid modes only) pulled back,
    /// (f) the fluid solve, (d) q^{n+1} = L v^{n+1}, (e) the exact rigid move.
    fn rigid_body_step(
        &mut self,
        x: Vec<[f64; 2]>,
        dt: f64,
        t_new: f64,
        mut report: IefgmStepReport,
    ) -> Result<IefgmStepReport, IefgmError> {
        let (con, pose) = self.rigid_constraint(&x)?;
        let fp = self.block_footprint(con.footprint());
        let rows = con.rows(&fp, pose.centroid);
        let fixed = self.mode == CouplingMode::Fixed;
        // The penalties' step: Δt′ = min(Δt, ρf h²/μ) when held ([`HOLD_PENALTY`]).
        let dt_penalty = if fixed {
            self.hold_step(pose.centroid, dt)
        } else {
            dt
        };
        // (b) generalised load on q from the state at tⁿ.
        let (load, inertia) = if fixed {
            self.hold_load(&x, pose.centroid, dt, dt_penalty)
        } else {
            self.rigid_load(&x, dt)
        };
        // (c) F_k = Σ_a ℓ_a,k load_a: the partition of unity of ℓ (Σ_k ℓ_x = 1
        // on the x dofs, 0 for ℓ_y and ℓ_ω) makes Σ_k F_k the body's force.
        let mut loads = vec![[0.0; 2]; self.node_xy.len()];
        for (p, &d) in fp.dofs.iter().enumerate() {
            loads[d / 2][d % 2] = (0..3).map(|a| rows[a][p] * load[a]).sum();
        }
        self.fluid.nodal_load.copy_from_slice(&loads);
        let mut block = vec![0.0; fp.len() * fp.len()];
        con.pull_back_penalty(
            &fp,
            &rows,
            pose.centroid,
            RIGID_PENALTY / dt_penalty,
            &mut block,
        );
        for (row, m) in rows.iter().zip(inertia) {
            if m != 0.0 {
                coupling::rank_one(&mut block, row, m / dt);
            }
        }
        self.fluid.set_augmentation(&fp.dofs, &block)?;
        // (f) fluid solve.
        let solve = self.fluid.step(dt)?;
        let vf = self.fluid.velocity().to_vec();
        // (d) the body's motion: the constraint's own rigid motion.
        let q = rigid::apply_rows(&rows, &fp, &vf);
        if q.iter().any(|c| !c.is_finite()) {
            return Err(IefgmError::NonFinite {
                what: "rigid-body velocity",
                location: format!("body at ({:e}, {:e}) m", pose.centroid[0], pose.centroid[1]),
                time: t_new,
            });
        }
        // Action–reaction: the body's force (load − M̃ U^{n+1}/Δt) against
        // Σ_k (F_k − (B v)_k) (the constraint's forces have no resultant).
        let body_force = [[load[0], load[1]]];
        let body_inertia = [[inertia[0] * q[0] / dt, inertia[1] * q[1] / dt]];
        let (total, residual) = coupling::action_reaction(
            &body_force,
            &body_inertia,
            &loads,
            Some((&fp.dofs, &block)),
            &vf,
        );
        report.action_reaction_residual = residual;
        report.total_force = total;
        // The held body stays at rest: q is the penalty's leak, not its motion.
        let q = if fixed { [0.0; 3] } else { q };
        let torque = load[2] - inertia[2] * rigid::apply_rows(&rows, &fp, &vf)[2] / dt;
        report.body_force = self.rigid_force(&x, pose.centroid, q, total, torque, dt);
        // (e) move by the exact rigid motion.
        let motion = RigidMotion {
            centroid: pose.centroid,
            velocity: [q[0], q[1]],
            angular_velocity: q[2],
            mass: 0.0,
            inertia: 0.0,
        };
        let mut moved = coupling::rigid_move(&motion, &x, dt);
        moved.non_rigid = con.non_rigid(&vf);
        report.non_rigid = moved.non_rigid;
        self.check_domain(&moved.positions, t_new)?;
        report.fluid = Some(solve);
        self.commit(moved, dt, t_new, report)
    }

    /// (3.3)/(3.7) on the rigid modes: the generalised load (F_x, F_y, T)
    /// on q and the inertia (m̃, m̃, Ĩ) kept in the matrix (zero explicit).
    /// Implicit: load M̃ qⁿ/Δt + m̃ g (the −M̃ q^{n+1}/Δt part in the matrix);
    /// explicit: m̃ g − M̃ aⁿ, aⁿ the rigid fit of the lagged accelerations.
    fn rigid_load(&self, x: &[[f64; 2]], dt: f64) -> ([f64; 3], [f64; 3]) {
        let body = self.body.as_ref().expect("rigid mode has a body");
        let (m, j) = (body.excess_mass(), body.excess_inertia());
        let g = self.gravity;
        if self.scheme == CouplingScheme::Implicit {
            // self.v is a rigid field: its projection is exact.
            let now = RigidMotion::project(&self.mass, x, &self.v);
            let u = now.velocity;
            (
                [
                    m * (u[0] / dt + g[0]),
                    m * (u[1] / dt + g[1]),
                    j * now.angular_velocity / dt,
                ],
                [m, m, j],
            )
        } else {
            let a = RigidMotion::project(&self.mass, x, &self.accel);
            (
                [
                    m * (g[0] - a.velocity[0]),
                    m * (g[1] - a.velocity[1]),
                    -j * a.angular_velocity,
                ],
                [0.0; 3],
            )
        }
    }

    /// Tracer step ((3.18), (3.22)): the fluid alone (not solved while at
    /// rest), the particles interpolate its velocity and move, no force back.
    fn tracer_step(
        &mut self,
        map: &CouplingMap,
        x: Vec<[f64; 2]>,
        dt: f64,
        t_new: f64,
        mut report: IefgmStepReport,
    ) -> Result<IefgmStepReport, IefgmError> {
        let solve = if self.fluid.is_quiescent() {
            self.fluid.set_time(self.fluid.time() + dt);
            None
        } else {
            Some(self.fluid.step(dt)?)
        };
        let u = self.interpolate_velocity(map, self.fluid.velocity(), t_new)?;
        let mut xn = x;
        coupling::move_particles(&mut xn, &u, dt);
        self.check_domain(&xn, t_new)?;
        lagged_acceleration(&mut self.accel, &u, &self.v, dt);
        self.x = xn;
        self.v = u;
        report.fluid = solve;
        Ok(self.finish(report, dt))
    }

    /// (3.3)/(3.7) internal force f_int(xⁿ) of the elastic solid (dofs 2I,
    /// 2I+1, N/m), checked finite; `None` for a rigid body.
    fn internal_force(
        &mut self,
        x: &[[f64; 2]],
        t_new: f64,
    ) -> Result<Option<Vec<f64>>, IefgmError> {
        if self.mode != CouplingMode::Elastic {
            return Ok(None);
        }
        let mut fint = vec![0.0; 2 * x.len()];
        self.solid.internal_force(x, &mut fint)?;
        if let Some(k) = fint.iter().position(|f| !f.is_finite()) {
            return Err(IefgmError::NonFinite {
                what: "internal force",
                location: format!(
                    "particle {} ({:e}, {:e}) m",
                    k / 2,
                    x[k / 2][0],
                    x[k / 2][1]
                ),
                time: t_new,
            });
        }
        Ok(Some(fint))
    }

    /// (b) (3.3)/(3.7) interaction force F_I (N/m) from the state at tⁿ:
    /// explicit −m̃ aⁿ − f_int + m̃ g, implicit its load part m̃ v_sⁿ/Δt − f_int + m̃ g.
    fn interaction_force(
        &self,
        x: &[[f64; 2]],
        fint: Option<&[f64]>,
        dt: f64,
        t_new: f64,
    ) -> Result<Vec<[f64; 2]>, IefgmError> {
        let mut forces = vec![[0.0; 2]; x.len()];
        if self.scheme == CouplingScheme::Implicit {
            // Load part: F_I = m̃ v_sⁿ/Δt − f_int(xⁿ) + m̃ g (the −m̃ v^{n+1}/Δt
            // and −Δt K v^{n+1} parts go into the matrix).
            let minus_a: Vec<[f64; 2]> = self.v.iter().map(|u| [-u[0] / dt, -u[1] / dt]).collect();
            coupling::interaction_force(
                &self.excess_mass,
                &minus_a,
                fint,
                self.gravity,
                &mut forces,
            );
        } else {
            coupling::interaction_force(
                &self.excess_mass,
                &self.accel,
                fint,
                self.gravity,
                &mut forces,
            );
        }
        if let Some(i) = forces
            .iter()
            .position(|f| !(f[0].is_finite() && f[1].is_finite()))
        {
            return Err(IefgmError::NonFinite {
                what: "interaction force",
                location: format!("particle {i} ({:e}, {:e}) m", x[i][0], x[i][1]),
                time: t_new,
            });
        }
        Ok(forces)
    }

    /// (c) (3.19)–(3.21) nodal loads F_k = Σ_I Φ_k(x_I) F_I (N/m), handed to
    /// the fluid as its nodal load.
    fn distribute_force(&mut self, map: &CouplingMap, forces: &[[f64; 2]]) -> Vec<[f64; 2]> {
        let mut loads = vec![[0.0; 2]; self.node_xy.len()];
        coupling::distribute_force(map, forces, &mut loads);
        self.fluid.nodal_load.copy_from_slice(&loads);
        loads
    }

    /// Particle operator X = M̃/Δt + Δt K_t (implicit elastic): the part of
    /// (3.7) taken into the fluid matrix.
    fn particle_operator(
        &mut self,
        x: &[[f64; 2]],
        dt: f64,
    ) -> Result<ParticleOperator, IefgmError> {
        let mut op = ParticleOperator {
            diagonal: vec![0.0; x.len()],
            triplets: Vec::new(),
        };
        if self.scheme == CouplingScheme::Implicit {
            for (d, m) in op.diagonal.iter_mut().zip(&self.excess_mass) {
                *d = m / dt;
            }
            if self.mode == CouplingMode::Elastic {
                let mut k = Vec::new();
                self.solid.tangent(x, &mut k)?;
                op.triplets = k.into_iter().map(|(r, c, v)| (r, c, dt * v)).collect();
            }
        }
        Ok(op)
    }

    /// The rigid body's pose at the particles `x` (mass centroid, integrated
    /// rotation) and its constraint there ([`RigidConstraint::build`]).
    fn rigid_constraint(
        &mut self,
        x: &[[f64; 2]],
    ) -> Result<(RigidConstraint, BodyPose), IefgmError> {
        let centroid = RigidMotion::project(&self.mass, x, &vec![[0.0; 2]; x.len()]).centroid;
        let pose = BodyPose {
            centroid,
            angle: self.angle,
        };
        let mesh = self.fluid.mesh();
        let fluid = FluidNodes {
            mesh,
            xy: &self.node_xy,
            cells: &self.node_cells,
            support: self.fluid_support,
            density: self.fluid.properties().density,
        };
        let body = self.body.as_mut().expect("rigid mode has a body");
        let h = coupling::local_spacing(mesh, centroid);
        let con =
            RigidConstraint::build(body, &pose, h, &fluid, &mut self.neighbours, &mut self.mls)
                .map_err(|e| IefgmError::SingularMls {
                    particle: e.particle,
                    position: e.position,
                    time: self.time,
                    source: e.source,
                })?;
        Ok((con, pose))
    }

    /// Nodes of the augmentation block: the current set while it still covers
    /// the `needed` nodes (the footprint of Φ or of the rigid constraint),
    /// else those padded by [`FOOTPRINT_PAD`]
    /// node rings, so that the pattern and its symbolic LU change only every
    /// few steps.
    fn block_footprint(&self, needed: Vec<usize>) -> Footprint {
        let current: Vec<usize> = self
            .fluid
            .augmentation_dofs()
            .iter()
            .step_by(2)
            .map(|d| d / 2)
            .collect();
        let nodes =
            if !current.is_empty() && needed.iter().all(|k| current.binary_search(k).is_ok()) {
                current
            } else {
                coupling::pad_nodes(self.fluid.mesh(), &needed, FOOTPRINT_PAD)
            };
        Footprint::from_nodes(nodes, self.node_xy.len())
    }

    /// Block assembly: B = Φᵀ X Φ ((3.18), (3.21)) set as the fluid's
    /// augmentation when X is used (implicit), else cleared.
    fn assemble_block(
        &mut self,
        map: &CouplingMap,
        op: &ParticleOperator,
    ) -> Result<Option<(Footprint, Vec<f64>)>, IefgmError> {
        if self.scheme == CouplingScheme::Implicit {
            let fp = self.block_footprint(map.footprint());
            let block = op.pull_back(map, &fp);
            self.fluid.set_augmentation(&fp.dofs, &block)?;
            Ok(Some((fp, block)))
        } else {
            if !self.fluid.augmentation_dofs().is_empty() {
                self.fluid.set_augmentation(&[], &[])?;
            }
            Ok(None)
        }
    }

    /// (d) (3.18) particle velocities v_I = Σ_k Φ_k(x_I) v_k^{n+1} (m/s),
    /// checked finite.
    fn interpolate_velocity(
        &self,
        map: &CouplingMap,
        fluid_velocity: &[f64],
        t_new: f64,
    ) -> Result<Vec<[f64; 2]>, IefgmError> {
        let mut u = vec![[0.0; 2]; self.x.len()];
        coupling::interpolate_velocity(map, fluid_velocity, &mut u);
        self.check_velocities(&u, t_new)?;
        Ok(u)
    }

    /// (e) (3.22) x^{n+1} = xⁿ + Δt v_I.
    fn move_particles(&self, x: &[[f64; 2]], u: &[[f64; 2]], dt: f64) -> MovedParticles {
        let mut positions = x.to_vec();
        coupling::move_particles(&mut positions, u, dt);
        MovedParticles {
            positions,
            velocities: u.to_vec(),
            rotation: 0.0,
            non_rigid: 0.0,
        }
    }

    /// Commits a step: the elastic solid at x^{n+1}, the energy check against
    /// E(0) + W (module doc), then the particle state; unchanged on error.
    fn commit(
        &mut self,
        moved: MovedParticles,
        dt: f64,
        t_new: f64,
        mut report: IefgmStepReport,
    ) -> Result<IefgmStepReport, IefgmError> {
        let elastic = self.mode == CouplingMode::Elastic;
        // Committing changes the solid; on a later failure restore a copy.
        let saved = elastic.then(|| self.solid.clone());
        if elastic {
            if let Err(e) = self.solid.commit(&moved.positions) {
                if let Some(solid) = saved {
                    self.solid = solid;
                }
                return Err(e.into());
            }
        }
        // Energy of the new state (its excess kinetic part uses v^{n+1}).
        let old_v = std::mem::replace(&mut self.v, moved.velocities);
        let work = self.work(&self.v, dt)
            + self
                .thermal
                .as_ref()
                .map_or(0.0, |th| th.buoyancy_work(&self.fluid, dt));
        let energy = self.energy();
        let budget = self.energy0 + (self.gravity_work + work).max(0.0);
        if let Err(e) = self.energy_check(energy, budget, dt, t_new) {
            self.v = old_v;
            if let Some(solid) = saved {
                self.solid = solid;
            }
            return Err(e);
        }
        self.gravity_work += work;
        lagged_acceleration(&mut self.accel, &self.v, &old_v, dt);
        self.x = moved.positions;
        self.angle += moved.rotation;
        report.energy = energy;
        report.energy_budget = self.energy0 + self.gravity_work.max(0.0);
        Ok(self.finish(report, dt))
    }

    fn finish(&mut self, report: IefgmStepReport, dt: f64) -> IefgmStepReport {
        self.time += dt;
        self.substeps += 1;
        self.residual = report.action_reaction_residual;
        report
    }

    /// Work of the buoyancy-corrected weight over a step, Δt Σ m̃ g·v (J/m) (the
    /// thermal buoyancy's is added by [`Thermal::buoyancy_work`]).
    fn work(&self, v: &[[f64; 2]], dt: f64) -> f64 {
        dt * self
            .excess_mass
            .iter()
            .zip(v)
            .map(|(m, u)| m * (self.gravity[0] * u[0] + self.gravity[1] * u[1]))
            .sum::<f64>()
    }

    fn energy_check(&self, energy: f64, budget: f64, dt: f64, time: f64) -> Result<(), IefgmError> {
        if !energy.is_finite() {
            return Err(IefgmError::NonFinite {
                what: "energy",
                location: "whole domain".into(),
                time,
            });
        }
        if self.driven_walls {
            return Ok(());
        }
        // Floor: round-off of a state at rest. With ρs = ρf the budget is 0,
        // and the elastic solid's f_int at its reference configuration is
        // round-off, not 0 (measured 6e-31 J/m of strain energy on the fast
        // soft disk, tests/iefgm_extremes.rs): the floor is the larger of the
        // strain energy ½ E A0 ε² of a uniform strain ε = 1e-8 (elastic) and
        // 1e-10 of the energy scale M_s |g| L + E0 (the body's weight over the
        // domain diagonal), far below any physical motion and crossed within a
        // few steps by a geometric growth.
        let strain_floor = if self.mode == CouplingMode::Elastic {
            0.5 * self.solid.material().youngs_modulus * self.area0 * 1e-16
        } else {
            0.0
        };
        let floor = strain_floor
            .max(1e-10 * (self.energy_scale + self.energy0))
            .max(1e-300);
        let allowed = ENERGY_MARGIN * budget + floor;
        if energy > allowed {
            return Err(IefgmError::EnergyGrowth {
                time,
                energy,
                budget: allowed,
                margin: ENERGY_MARGIN,
                dt,
                mode: self.mode,
                scheme: self.scheme,
            });
        }
        Ok(())
    }

    fn check_velocities(&self, u: &[[f64; 2]], time: f64) -> Result<(), IefgmError> {
        if let Some(i) = u
            .iter()
            .position(|v| !(v[0].is_finite() && v[1].is_finite()))
        {
            return Err(IefgmError::NonFinite {
                what: "particle velocity",
                location: format!("particle {i} ({:e}, {:e}) m", self.x[i][0], self.x[i][1]),
                time,
            });
        }
        Ok(())
    }

    /// Sub-steps to time() + h with equal steps ≤ [`Self::stable_step`]
    /// (re-planned when the limit drops); on failure the state is that of the
    /// last completed sub-step and the error says the time reached.
    pub fn advance(&mut self, h: f64) -> Result<AdvanceReport, AdvanceError> {
        if !(h.is_finite() && h >= 0.0) {
            return Err(AdvanceError {
                reached_time: self.time,
                error: invalid("h", h, "s", "finite, >= 0"),
            });
        }
        let end = self.time + h;
        let mut report = AdvanceReport {
            steps: 0,
            dt: 0.0,
            max_action_reaction_residual: 0.0,
        };
        // Relative end tolerance: the sum of equal steps hits `end` to round-off.
        let tol = 1e-12 * end.abs().max(h);
        let mut planned = 0.0;
        while end - self.time > tol {
            let remaining = end - self.time;
            let limit = self.stable_step();
            if planned <= 0.0
                || planned > limit * (1.0 + 1e-9)
                || planned > remaining * (1.0 + 1e-9)
            {
                // 1e-9 slack: `end − time` carries the round-off of the sum.
                let steps = (remaining / limit * (1.0 - 1e-9)).ceil().max(1.0);
                planned = remaining / steps;
            }
            let dt = planned.min(remaining);
            match self.step(dt) {
                Ok(r) => {
                    report.steps += 1;
                    report.dt = dt;
                    report.max_action_reaction_residual = report
                        .max_action_reaction_residual
                        .max(r.action_reaction_residual);
                }
                Err(error) => {
                    return Err(AdvanceError {
                        reached_time: self.time,
                        error,
                    })
                }
            }
        }
        Ok(report)
    }

    /// Particle positions (m).
    pub fn particles(&self) -> &[[f64; 2]] {
        &self.x
    }

    /// Particle velocities (m/s).
    pub fn particle_velocities(&self) -> &[[f64; 2]] {
        &self.v
    }

    /// The solid (its configuration is committed every step in elastic mode only).
    pub fn solid(&self) -> &ElasticSolid {
        &self.solid
    }

    /// The fluid.
    pub fn fluid(&self) -> &FluidSolver {
        &self.fluid
    }

    /// The fluid, mutable (boundary data from the far field).
    pub fn fluid_mut(&mut self) -> &mut FluidSolver {
        &mut self.fluid
    }

    /// The outputs.
    pub fn diagnostics(&self) -> Diagnostics {
        let areas = self.solid.particle_areas();
        let total: f64 = areas.iter().sum();
        let mut c = [0.0; 2];
        let mut v = [0.0; 2];
        for ((a, p), u) in areas.iter().zip(&self.x).zip(&self.v) {
            for k in 0..2 {
                c[k] += a * p[k] / total;
                v[k] += a * u[k] / total;
            }
        }
        let fit = RigidMotion::project(areas, &self.x, &self.v);
        let rotation = match self.mode {
            CouplingMode::Rigid | CouplingMode::Fixed => self.angle,
            _ => coupling::rotation_angle(areas, self.solid.reference_positions(), &self.x),
        };
        let (area, max_strain) = match self.mode {
            CouplingMode::Elastic => (self.solid.area(), self.solid.max_strain()),
            _ => (self.area0, 0.0),
        };
        let (lo, hi) = self
            .x
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[0]), hi.max(p[0]))
            });
        let props = self.fluid.properties();
        Diagnostics {
            centroid: c,
            velocity: v,
            rotation,
            angular_velocity: fit.angular_velocity,
            area,
            area_change: (area - self.area0) / self.area0,
            frontal_width: hi - lo,
            max_strain,
            fluid_max_speed: self.fluid_max_speed(),
            reynolds: props.density * v[0].hypot(v[1]) * self.width0 / props.viscosity,
            substeps: self.substeps,
            action_reaction_residual: self.residual,
            thermal: self.thermal.as_ref().map(|th| ThermalDiagnostics {
                solid_temperature: th.heat().temperature_at(c[0], c[1]),
                heat_content: th.heat().heat_content(),
                balance: th.balance(),
            }),
            body_force: self.body_force,
            ring: self.ring.as_ref().map(|g| g.read(&self.x)),
            reynolds_height: props.density
                * self.fluid_max_speed()
                * (self.domain.1[1] - self.domain.0[1])
                / props.viscosity,
        }
    }

    /// The energy equation (`None` when isothermal).
    pub fn thermal(&self) -> Option<&Thermal> {
        self.thermal.as_ref()
    }

    /// The energy equation, for wall changes between steps (the far field).
    pub fn thermal_mut(&mut self) -> Option<&mut Thermal> {
        self.thermal.as_mut()
    }

    /// The dynamic state (serde).
    pub fn state(&self) -> IefgmState {
        IefgmState {
            version: IEFGM_STATE_VERSION,
            time: self.time,
            fluid_velocity: self.fluid.velocity().to_vec(),
            particles: self.x.clone(),
            particle_velocities: self.v.clone(),
            acceleration: self.accel.clone(),
            angle: self.angle,
            substeps: self.substeps,
            energy0: self.energy0,
            gravity_work: self.gravity_work,
            residual: self.residual,
            solid: (self.mode == CouplingMode::Elastic).then(|| self.solid.state()),
            walls_driven: self.driven_walls,
            thermal: self.thermal.as_ref().map(Thermal::state),
            body_force: self.body_force,
            patch: self.refinement.as_ref().map(|r| r.patch),
            remeshes: self.remeshes,
            block_nodes: self
                .fluid
                .augmentation_dofs()
                .iter()
                .step_by(2)
                .map(|d| d / 2)
                .collect(),
            ring_spacing: self.body.as_ref().and_then(RigidBody::layout_spacing),
            fluid_history: self.fluid.history().map(FluidHistoryState::of),
        }
    }

    /// The augmentation block's dofs for the sorted, unique fluid nodes `nodes` of a
    /// state (refused when out of order or beyond the mesh).
    fn block_dofs_of(&self, nodes: &[usize]) -> Result<Vec<usize>, IefgmError> {
        if let Some(w) = nodes.windows(2).find(|w| w[0] >= w[1]) {
            return Err(invalid(
                "state block node",
                w[1] as f64,
                "1",
                "sorted and unique fluid node numbers",
            ));
        }
        if let Some(&k) = nodes.iter().find(|&&k| k >= self.node_xy.len()) {
            return Err(invalid(
                "state block node",
                k as f64,
                "1",
                "a fluid node number below the mesh's node count",
            ));
        }
        Ok(nodes.iter().flat_map(|&k| [2 * k, 2 * k + 1]).collect())
    }

    /// Restores a state from [`Self::state`] of a simulation with the same
    /// setup. Elastic: the solid's state when present, else the solid
    /// re-committed at the stored positions.
    pub fn restore(&mut self, state: &IefgmState) -> Result<(), IefgmError> {
        let old_mesh = self.restore_patch(state)?;
        let result = self.restore_on_mesh(state);
        match (&result, old_mesh) {
            (Err(_), Some(old)) => self.put_back(old),
            (Err(_), None) => {}
            (Ok(()), _) => self.remeshes = state.remeshes,
        }
        result
    }

    /// The mesh of the state's refined patch (moved to when it differs; what the old
    /// mesh held is returned for a failure later in the restore).
    fn restore_patch(
        &mut self,
        state: &IefgmState,
    ) -> Result<Option<refinement::MeshBound>, IefgmError> {
        match (&self.refinement, state.patch) {
            (None, None) => Ok(None),
            (Some(r), Some(p)) if p == r.patch => Ok(None),
            (Some(r), Some(p)) => {
                let fits = |(s, e): (usize, usize), n: usize| s < e && e <= n;
                if !(fits(p.x, r.base.nx()) && fits(p.y, r.base.ny())) {
                    return Err(invalid(
                        "state patch",
                        p.x.1.max(p.y.1) as f64,
                        "base cells",
                        "a patch of base cells inside the base mesh",
                    ));
                }
                self.move_to(p).map(Some)
            }
            (None, Some(_)) => Err(invalid(
                "state patch",
                1.0,
                "1",
                "an unrefined simulation restores only a state without a refined patch",
            )),
            (Some(_), None) => Err(invalid(
                "state patch",
                0.0,
                "1",
                "a refined simulation restores only a state with its refined patch",
            )),
        }
    }

    /// [`Self::restore`] once the mesh is the state's.
    fn restore_on_mesh(&mut self, state: &IefgmState) -> Result<(), IefgmError> {
        let n = self.x.len();
        if state.version != IEFGM_STATE_VERSION {
            return Err(invalid(
                "state version",
                state.version as f64,
                "1",
                "the current IEFGM_STATE_VERSION",
            ));
        }
        if state.particles.len() != n
            || state.particle_velocities.len() != n
            || state.acceleration.len() != n
        {
            return Err(invalid(
                "state particles",
                state.particles.len() as f64,
                "1",
                "the setup's particle count",
            ));
        }
        if !state.time.is_finite() {
            return Err(invalid("state time", state.time, "s", "finite"));
        }
        if let Some(h) = state.ring_spacing.filter(|h| !(h.is_finite() && *h > 0.0)) {
            return Err(invalid("state ring spacing", h, "m", "finite, > 0"));
        }
        self.check_domain(&state.particles, state.time)?;
        let thermal =
            match (&self.thermal, &state.thermal) {
                (None, None) => None,
                (Some(th), Some(st)) => {
                    let mut th = th.clone();
                    th.restore(st)?;
                    Some(th)
                }
                (Some(_), None) => {
                    return Err(invalid(
                        "state temperature",
                        0.0,
                        "1",
                        "a thermal simulation restores only a state with a temperature field",
                    ))
                }
                (None, Some(_)) => return Err(invalid(
                    "state temperature",
                    1.0,
                    "1",
                    "an isothermal simulation restores only a state without a temperature field",
                )),
            };
        let mut fluid = self.fluid.clone();
        fluid.set_velocity(&state.fluid_velocity)?;
        // The block's pattern as it was (its values are rebuilt by every step).
        let dofs = self.block_dofs_of(&state.block_nodes)?;
        fluid.set_augmentation(&dofs, &vec![0.0; dofs.len() * dofs.len()])?;
        fluid.set_history(state.fluid_history.as_ref().map(FluidHistoryState::history))?;
        fluid.set_time(state.time);
        if self.mode == CouplingMode::Elastic {
            let mut solid = self.solid.clone();
            match &state.solid {
                Some(st) => solid.restore(st)?,
                None => solid.commit(&state.particles)?,
            }
            self.solid = solid;
        }
        self.fluid = fluid;
        if let (Some(body), Some(h)) = (self.body.as_mut(), state.ring_spacing) {
            body.restore_layout(h);
        }
        if thermal.is_some() {
            self.thermal = thermal;
        }
        self.time = state.time;
        self.x = state.particles.clone();
        self.v = state.particle_velocities.clone();
        self.accel = state.acceleration.clone();
        self.angle = state.angle;
        self.substeps = state.substeps;
        self.energy0 = state.energy0;
        self.gravity_work = state.gravity_work;
        self.residual = state.residual;
        self.driven_walls = state.walls_driven || walls_driven(self.fluid.walls());
        self.body_force = state.body_force;
        Ok(())
    }
}
