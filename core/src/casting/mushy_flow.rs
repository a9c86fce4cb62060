//! Mushy-zone flow of the casting model: mass (2.1) and momentum (2.2) of PHYSICS.md
//! part A for the superficial velocity u = g_l v_l on the casting [`Mesh`], with the
//! face fluxes that the finite-volume heat and solute transport need.
//!
//! The cells are the Q4 elements of a [`FluidSolver`] (penalty, SUPG, backward Euler,
//! Picard), driven through its per-element terms ([`ElementTerms`]: density ρl/g_l,
//! viscosity μl/g_l, Darcy drag μl/K clamped as g_l → 0, buoyancy (ρ(T, C) − ρl) g,
//! the shrinkage dilatation β ∂g_l/∂t of (2.1)). A cell-centred projection of the face
//! fluxes then makes (2.1) exact per cell; its potential is the Darcy feeding pressure.
//! The solve covers only the bounding box of the cells holding liquid.
//!
//! [`MushyFlow`] (solve, accept, step) with its [`MushyProperties`] and
//! [`MushyNumerics`], the [`FlowReport`] of a solve. Derivation and why (penalty rather
//! than PSPG, the drag clamp, the projection): `docs/NUMERICS.md`, "Mushy-zone flow".

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::flow::{
    ElementTerms, FluidError, FluidNumerics, FluidProperties, FluidSolver, Nonlinear, WallBc,
    WallConditions, Walls,
};
use crate::numerics::linalg::JacobianSolver;
use crate::numerics::mesh::{FaceFluxes, Mesh};
use crate::numerics::node_mesh::NodeMesh;

/// Liquid fraction below which inertia, viscosity and advection use this value
/// (1): ρl/g_l, μl/g_l and u/g_l stay finite in solid cells, where the clamped drag
/// holds u ≈ 0 anyway.
pub const LIQUID_FRACTION_FLOOR: f64 = 1e-3;

/// Failure of the mushy-zone flow, naming what failed and where.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum MushyFlowError {
    /// A property or numerical parameter is out of range.
    #[error("mushy flow parameter {name} = {value} {unit}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// SI unit.
        unit: &'static str,
        /// Allowed range.
        reason: &'static str,
    },
    /// An input array has the wrong length.
    #[error("mushy flow input {what}: {got} values, expected {expected}")]
    InputLength {
        /// Which input.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The expected length.
        expected: usize,
    },
    /// An input value is NaN or out of range.
    #[error("mushy flow input {what} = {value} at cell {cell} (i = {i}, j = {j}): {reason}")]
    BadInput {
        /// Which input.
        what: &'static str,
        /// Offending value.
        value: f64,
        /// Cell index `j nx + i`.
        cell: usize,
        /// Cell column.
        i: usize,
        /// Cell row.
        j: usize,
        /// Allowed range.
        reason: &'static str,
    },
    /// The FEM momentum solve failed (Picard not converged, singular matrix, …).
    #[error("mushy flow momentum solve at t = {time} s on cells {solve_box}: {source}")]
    Momentum {
        /// End time of the attempted step (s).
        time: f64,
        /// The solve box.
        solve_box: CellBox,
        /// The fluid solver's error.
        source: FluidError,
    },
    /// The flux projection failed.
    #[error("mushy flow flux projection at t = {time} s: {reason}")]
    Projection {
        /// End time of the attempted step (s).
        time: f64,
        /// What failed.
        reason: String,
    },
    /// The stored state is inconsistent (a bad restore) or a call came out of order.
    #[error("mushy flow state: {0}")]
    State(String),
}

/// Velocity condition of a casting wall.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FlowWall {
    /// u = 0 (mould walls, chill); no flux.
    NoSlip,
    /// Stress-free σ·n = 0 (an open riser top feeding shrinkage); φ = 0 there.
    Open,
    /// Normal velocity zero, tangential free (a symmetry line); no flux.
    Slip,
    /// Open to normal flow with the tangential velocity zero and the normal traction
    /// zero (a fully developed in/outflow: a feeder neck, a test channel's ends);
    /// φ = 0 there like [`FlowWall::Open`].
    Parallel,
    /// The free surface of an open top: the momentum sees a slip wall (the melt's
    /// convection turns along the surface instead of leaving and re-entering through
    /// it), the projection an opening (φ = 0), so the only flux through it is the
    /// feeding of the shrinkage, as the falling level of a real free surface.
    FreeSurface,
}

impl FlowWall {
    fn bc(self) -> WallBc {
        match self {
            FlowWall::NoSlip => WallBc::NoSlip,
            FlowWall::Open => WallBc::TractionFree,
            FlowWall::Slip => WallBc::Slip,
            FlowWall::Parallel => WallBc::ParallelFlow,
            FlowWall::FreeSurface => WallBc::Slip,
        }
    }

    /// Whether liquid can cross the wall (it is a φ = 0 face of the projection).
    pub fn is_open(self) -> bool {
        matches!(
            self,
            FlowWall::Open | FlowWall::Parallel | FlowWall::FreeSurface
        )
    }
}

/// Conditions of the four casting walls.
pub type FlowWalls = Walls<FlowWall>;

impl FlowWalls {
    /// The A356 plate: no-slip bottom and sides, open top.
    pub fn open_top() -> Self {
        Self {
            bottom: FlowWall::NoSlip,
            top: FlowWall::Open,
            left: FlowWall::NoSlip,
            right: FlowWall::NoSlip,
        }
    }
}

/// Material properties of the flow (SI).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MushyProperties {
    /// Liquid density ρl (kg/m³).
    pub liquid_density: f64,
    /// Solid density ρs (kg/m³).
    pub solid_density: f64,
    /// Liquid dynamic viscosity μl (Pa s).
    pub viscosity: f64,
    /// Thermal expansion coefficient β_T (1/K).
    pub thermal_expansion: f64,
    /// Reference temperature T_ref of the Boussinesq density (K).
    pub reference_temperature: f64,
    /// Solutal expansion coefficients β_C,j per solute (per unit mass fraction).
    pub solutal_expansion: Vec<f64>,
    /// Reference liquid concentrations C_ref,j (mass fraction), one per solute.
    pub reference_concentration: Vec<f64>,
    /// Gravitational acceleration (m/s²), acting along −y.
    pub gravity: f64,
    /// Ambient pressure on the top (Pa).
    pub ambient_pressure: f64,
    /// Default secondary dendrite arm spacing λ2 of every cell (m).
    pub arm_spacing: f64,
}

impl Default for MushyProperties {
    /// A356 (PHYSICS.md defaults): ρl 2420, ρs 2580, μl 1.3e-3, β_T 1.2e-4, T_ref the
    /// liquidus 888 K, no solutal buoyancy, g = 9.81, 101325 Pa, λ2 = 30 µm.
    fn default() -> Self {
        Self {
            liquid_density: 2420.0,
            solid_density: 2580.0,
            viscosity: 1.3e-3,
            thermal_expansion: 1.2e-4,
            reference_temperature: 888.0,
            solutal_expansion: Vec::new(),
            reference_concentration: Vec::new(),
            gravity: 9.81,
            ambient_pressure: 101_325.0,
            arm_spacing: 30e-6,
        }
    }
}

fn parameter(
    name: &'static str,
    value: f64,
    unit: &'static str,
    ok: bool,
    reason: &'static str,
) -> Result<(), MushyFlowError> {
    if ok {
        Ok(())
    } else {
        Err(MushyFlowError::InvalidParameter {
            name,
            value,
            unit,
            reason,
        })
    }
}

fn positive(name: &'static str, value: f64, unit: &'static str) -> Result<(), MushyFlowError> {
    parameter(
        name,
        value,
        unit,
        value.is_finite() && value > 0.0,
        "must be finite and > 0",
    )
}

fn finite(name: &'static str, value: f64, unit: &'static str) -> Result<(), MushyFlowError> {
    parameter(name, value, unit, value.is_finite(), "must be finite")
}

impl MushyProperties {
    /// Shrinkage coefficient β = (ρs − ρl)/ρl (1).
    pub fn shrinkage(&self) -> f64 {
        (self.solid_density - self.liquid_density) / self.liquid_density
    }

    /// Checks every property is in range.
    pub fn validate(&self) -> Result<(), MushyFlowError> {
        positive("liquid_density", self.liquid_density, "kg/m3")?;
        positive("solid_density", self.solid_density, "kg/m3")?;
        positive("viscosity", self.viscosity, "Pa s")?;
        finite("thermal_expansion", self.thermal_expansion, "1/K")?;
        finite("reference_temperature", self.reference_temperature, "K")?;
        parameter(
            "gravity",
            self.gravity,
            "m/s2",
            self.gravity.is_finite() && self.gravity >= 0.0,
            "must be finite and >= 0",
        )?;
        finite("ambient_pressure", self.ambient_pressure, "Pa")?;
        positive("arm_spacing", self.arm_spacing, "m")?;
        let n = self.solutal_expansion.len();
        parameter(
            "reference_concentration (count)",
            self.reference_concentration.len() as f64,
            "1",
            self.reference_concentration.len() == n,
            "one reference concentration per solutal expansion coefficient",
        )?;
        for &b in &self.solutal_expansion {
            finite("solutal_expansion", b, "1")?;
        }
        for &c in &self.reference_concentration {
            finite("reference_concentration", c, "1")?;
        }
        Ok(())
    }
}

/// Kozeny–Carman permeability K = λ2² g_l³ / (180 (1 − g_l)²) (m²), PHYSICS.md part A;
/// +∞ for g_l ≥ 1, 0 for g_l ≤ 0.
pub fn permeability(liquid_fraction: f64, arm_spacing: f64) -> f64 {
    let g = liquid_fraction;
    if g >= 1.0 {
        f64::INFINITY
    } else if g <= 0.0 {
        0.0
    } else {
        arm_spacing * arm_spacing * g * g * g / (180.0 * (1.0 - g) * (1.0 - g))
    }
}

/// Darcy drag coefficient μl/K (N s/m⁴): 0 in the liquid, +∞ in the solid.
fn darcy_drag(viscosity: f64, liquid_fraction: f64, arm_spacing: f64) -> f64 {
    let g = liquid_fraction;
    if g >= 1.0 {
        0.0
    } else if g <= 0.0 {
        f64::INFINITY
    } else {
        // μ 180 (1 − g)² / (λ2² g³); g³ may underflow to 0 → +∞, clamped by the caller.
        viscosity * 180.0 * (1.0 - g) * (1.0 - g) / (arm_spacing * arm_spacing * g * g * g)
    }
}

/// Numerical parameters of the flow solve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MushyNumerics {
    /// Penalty λ (Pa s) of p = −λ(∇·u − β ∂g_l/∂t); see [`FluidNumerics::penalty`].
    pub penalty: f64,
    /// SUPG weighting of advection.
    pub supg: bool,
    /// Picard tolerance on ‖u^{k+1} − u^k‖∞/‖u^{k+1}‖∞.
    pub tolerance: f64,
    /// Picard iteration cap (a step that does not converge is an error).
    pub max_iterations: usize,
    /// Solve the momentum equation (2.2). False: potential flow only — no FEM, F* = 0,
    /// the flux is the projection's mobility-weighted (Darcy in the mush, Chorin in
    /// the liquid) potential flow that feeds (2.1) exactly, without buoyancy or
    /// inertia-driven convection; the nodal velocity is zero. The cheap choice when
    /// only shrinkage feeding and its pressure matter.
    pub momentum: bool,
    /// One linearised solve per step (advection velocity uⁿ/g_l) instead of Picard.
    pub linearised: bool,
    /// Reuse the last LU while defect correction contracts
    /// ([`FluidNumerics::reuse_factorisation`]): Picard iterations and slowly
    /// changing steps cost a matvec and two triangular solves instead of a
    /// factorisation. The result then depends on the LU history within the
    /// tolerance (a restored state, which refactorises, is not bit-identical).
    pub reuse_factorisation: bool,
    /// Speed floor of the Picard change measure (m/s): ‖Δu‖∞/max(‖u‖∞, floor), so
    /// a melt almost at rest converges (see [`FluidSolver::set_change_floor`]).
    pub velocity_floor: f64,
    /// C of the drag clamp D_e ≤ C λ/A_e (1); see the module doc.
    pub drag_cap: f64,
    /// Extra cells (fraction of the liquid's box) the solve box may keep before it is
    /// shrunk and the solver rebuilt (1).
    pub box_slack: f64,
}

impl MushyNumerics {
    /// λ = 1e4 max(μl, ρl U L) for a speed scale U (m/s) and length scale L (m), SUPG,
    /// Picard to 1e-7 (at most 50 iterations) with a speed floor 1e-6 U, drag cap 1e4,
    /// box slack 0.25.
    ///
    /// λ is lower than the bifilm fluid's 1e6: the projection makes (2.1) exact
    /// whatever λ, so λ only has to keep the penalty's velocity error (~ 20
    /// max(μ, ρUL)/λ, a few 1e-3) small, while the Picard change stalls at round-off
    /// ≈ 1e-13 λ/max(μl, ρl U L) (measured on a 8 × 32 mush: 1e-9 at 1e4, 4e-8 at 1e6),
    /// which must stay below the tolerance.
    pub fn for_flow(props: &MushyProperties, speed: f64, length: f64) -> Self {
        Self {
            penalty: 1e4
                * props
                    .viscosity
                    .max(props.liquid_density * speed.abs() * length.abs()),
            supg: true,
            tolerance: 1e-7,
            max_iterations: 50,
            momentum: true,
            linearised: false,
            reuse_factorisation: false,
            velocity_floor: 1e-6 * speed.abs(),
            drag_cap: 1e4,
            box_slack: 0.25,
        }
    }

    /// Checks every parameter is in range.
    pub fn validate(&self) -> Result<(), MushyFlowError> {
        positive("penalty", self.penalty, "Pa s")?;
        positive("tolerance", self.tolerance, "1")?;
        parameter(
            "max_iterations",
            self.max_iterations as f64,
            "1",
            self.max_iterations >= 1,
            "must be at least 1",
        )?;
        positive("drag_cap", self.drag_cap, "1")?;
        parameter(
            "velocity_floor",
            self.velocity_floor,
            "m/s",
            self.velocity_floor.is_finite() && self.velocity_floor >= 0.0,
            "must be finite and >= 0",
        )?;
        parameter(
            "box_slack",
            self.box_slack,
            "1",
            self.box_slack.is_finite() && self.box_slack >= 0.0,
            "must be finite and >= 0",
        )
    }
}

/// A rectangle of cells `i0..i1` × `j0..j1` (half open).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct CellBox {
    /// First column.
    pub i0: usize,
    /// One past the last column.
    pub i1: usize,
    /// First row.
    pub j0: usize,
    /// One past the last row.
    pub j1: usize,
}

impl std::fmt::Display for CellBox {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "i {}..{}, j {}..{}", self.i0, self.i1, self.j0, self.j1)
    }
}

impl CellBox {
    /// Columns.
    pub fn nx(&self) -> usize {
        self.i1 - self.i0
    }

    /// Rows.
    pub fn ny(&self) -> usize {
        self.j1 - self.j0
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.nx() * self.ny()
    }

    /// Whether `other` lies inside this box.
    pub fn contains(&self, other: &CellBox) -> bool {
        self.i0 <= other.i0 && other.i1 <= self.i1 && self.j0 <= other.j0 && other.j1 <= self.j1
    }

    /// Whether cell (i, j) lies inside.
    pub fn contains_cell(&self, i: usize, j: usize) -> bool {
        (self.i0..self.i1).contains(&i) && (self.j0..self.j1).contains(&j)
    }
}

/// Inputs of one step, all per cell (`j nx + i`).
#[derive(Debug, Clone, Copy)]
pub struct MushyInputs<'a> {
    /// Liquid fraction g_l^{n+1} (estimate at the end of the step), in [0, 1].
    pub liquid_fraction: &'a [f64],
    /// Liquid fraction g_lⁿ at the start of the step, in [0, 1].
    pub liquid_fraction_old: &'a [f64],
    /// Temperature (K).
    pub temperature: &'a [f64],
    /// Liquid concentrations C_l,j (mass fraction), one vector per solute of
    /// [`MushyProperties::solutal_expansion`]; None: no solutal buoyancy.
    pub liquid_concentration: Option<&'a [Vec<f64>]>,
}

/// What one solve did.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlowReport {
    /// False when no cell held liquid: no solve, u = 0.
    pub solved: bool,
    /// The cells the FEM solve ran on.
    pub solve_box: Option<CellBox>,
    /// Whether the solver (pattern, symbolic LU) was rebuilt for this solve.
    pub rebuilt: bool,
    /// Rebuilds since construction (or restore).
    pub rebuilds: usize,
    /// Picard iterations.
    pub picard_iterations: usize,
    /// Final Picard change.
    pub picard_change: f64,
    /// Relative size of the projection, max_f |F − F*| / max_f |F| (1): the penalty's
    /// compressibility (F* the nodal-velocity fluxes).
    pub projection_correction: f64,
    /// max over cells of |Σ_f F*_f − β V Δg_l/Δt| (m²/s), before the projection.
    pub unprojected_imbalance: f64,
    /// The same after the projection (round-off).
    pub imbalance: f64,
    /// Shrinkage of liquid regions without an open face, that no flow can feed (m²/s,
    /// positive when shrinking).
    pub unfed_shrinkage: f64,
    /// Largest cell-centre superficial speed (m/s).
    pub max_speed: f64,
    /// Wall time of the FEM assembly and LU (s): informational.
    pub momentum_seconds: f64,
    /// The assembly's part of it (s).
    pub assembly_seconds: f64,
}

/// Solver scratch of the projection (rebuilt on clone / restore: it holds no state).
#[derive(Debug, Default)]
struct ProjectionScratch {
    solver: Option<((usize, usize), JacobianSolver)>,
}

impl Clone for ProjectionScratch {
    fn clone(&self) -> Self {
        Self::default()
    }
}

/// A step solved but not yet accepted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Pending {
    dt: f64,
}

/// The mushy-zone flow on the casting mesh. Clone is deep; serde saves the state
/// (velocities, fluxes, pressure, solve box, parameters) and rebuilds the solvers.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MushyFlow {
    mesh: Mesh,
    props: MushyProperties,
    numerics: MushyNumerics,
    walls: FlowWalls,
    arm_spacing: Vec<f64>,
    buoyancy_scale: f64,
    time: f64,
    /// Accepted nodal superficial velocity uⁿ (m/s), node `j (nx+1) + i`.
    velocity_old: Vec<[f64; 2]>,
    /// Nodal velocity of the last solve (m/s).
    velocity: Vec<[f64; 2]>,
    /// Cell-centre velocity from the projected fluxes (m/s).
    cell_velocity: Vec<[f64; 2]>,
    fluxes: FaceFluxes,
    unprojected: FaceFluxes,
    pressure: Vec<f64>,
    pending: Option<Pending>,
    /// Penalty pressure of the last momentum solve on its box (Pa), for
    /// [`MushyFlow::reproject`] within the same step.
    #[serde(skip, default)]
    penalty_pressure: Vec<f64>,
    solve_box: Option<CellBox>,
    rebuilds: usize,
    report: Option<FlowReport>,
    #[serde(skip)]
    solver: Option<FluidSolver>,
    #[serde(skip)]
    projection: ProjectionScratch,
}

impl MushyFlow {
    /// A flow at rest on `mesh` with the given walls.
    pub fn new(
        mesh: Mesh,
        props: MushyProperties,
        numerics: MushyNumerics,
        walls: FlowWalls,
    ) -> Result<Self, MushyFlowError> {
        props.validate()?;
        numerics.validate()?;
        if numerics.penalty < props.viscosity {
            return Err(MushyFlowError::InvalidParameter {
                name: "penalty",
                value: numerics.penalty,
                unit: "Pa s",
                reason: "must be at least the viscosity (typically 1e6 times max(mu, rho U L))",
            });
        }
        NodeMesh::from_lines(mesh.x_faces.clone(), mesh.y_faces.clone())
            .map_err(|e| MushyFlowError::State(format!("casting mesh: {e}")))?;
        let nodes = (mesh.nx + 1) * (mesh.ny + 1);
        let n = mesh.len();
        let mut flow = Self {
            arm_spacing: vec![props.arm_spacing; n],
            buoyancy_scale: 1.0,
            time: 0.0,
            velocity_old: vec![[0.0; 2]; nodes],
            velocity: vec![[0.0; 2]; nodes],
            cell_velocity: vec![[0.0; 2]; n],
            fluxes: FaceFluxes::zeros(&mesh),
            unprojected: FaceFluxes::zeros(&mesh),
            pressure: vec![0.0; n],
            pending: None,
            penalty_pressure: Vec::new(),
            solve_box: None,
            rebuilds: 0,
            report: None,
            solver: None,
            projection: ProjectionScratch::default(),
            mesh,
            props,
            numerics,
            walls,
        };
        flow.hydrostatic_pressure();
        Ok(flow)
    }

    /// The casting mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// Material properties.
    pub fn properties(&self) -> &MushyProperties {
        &self.props
    }

    /// Numerical parameters.
    pub fn numerics(&self) -> &MushyNumerics {
        &self.numerics
    }

    /// Wall conditions.
    pub fn walls(&self) -> &FlowWalls {
        &self.walls
    }

    /// Time of the accepted state (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Sets the time of the accepted state (s).
    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    /// Secondary dendrite arm spacing λ2 per cell (m).
    pub fn arm_spacing(&self) -> &[f64] {
        &self.arm_spacing
    }

    /// Sets λ2 per cell (m), each finite and > 0 (a constant or a cooling-rate
    /// correlation, the caller's choice); used from the next solve on.
    pub fn set_arm_spacing(&mut self, lambda2: &[f64]) -> Result<(), MushyFlowError> {
        self.check_len("arm spacing", lambda2.len(), self.mesh.len())?;
        for (c, &v) in lambda2.iter().enumerate() {
            if !(v.is_finite() && v > 0.0) {
                return Err(self.bad_input("arm spacing", v, c, "must be finite and > 0 (m)"));
            }
        }
        self.arm_spacing.copy_from_slice(lambda2);
        Ok(())
    }

    /// Buoyancy scale (1): 0 switches buoyancy off, 1 is nominal.
    pub fn buoyancy_scale(&self) -> f64 {
        self.buoyancy_scale
    }

    /// Sets the buoyancy scale (finite, ≥ 0).
    pub fn set_buoyancy_scale(&mut self, scale: f64) -> Result<(), MushyFlowError> {
        parameter(
            "buoyancy_scale",
            scale,
            "1",
            scale.is_finite() && scale >= 0.0,
            "must be finite and >= 0",
        )?;
        self.buoyancy_scale = scale;
        Ok(())
    }

    /// Nodal superficial velocity of the last solve (m/s), node `j (nx+1) + i`
    /// (the cell corners; unprojected FEM values).
    pub fn nodal_velocity(&self) -> &[[f64; 2]] {
        &self.velocity
    }

    /// Cell-centre superficial velocity (m/s) of the last solve, from the projected
    /// face fluxes: ((F_w + F_e)/(2 Δy), (F_s + F_n)/(2 Δx)).
    pub fn cell_velocity(&self) -> &[[f64; 2]] {
        &self.cell_velocity
    }

    /// Projected face fluxes of the last solve (m²/s): (2.1) exact per cell.
    pub fn face_fluxes(&self) -> &FaceFluxes {
        &self.fluxes
    }

    /// Face fluxes of the nodal velocity before the projection (m²/s).
    pub fn unprojected_fluxes(&self) -> &FaceFluxes {
        &self.unprojected
    }

    /// Pressure per cell (Pa): ambient + metallostatic ρl g (y_top − y) + the dynamic
    /// part (penalty element pressure + projection correction φ) in cells with liquid.
    pub fn pressure(&self) -> &[f64] {
        &self.pressure
    }

    /// Largest cell-centre superficial speed of the last solve (m/s).
    pub fn max_speed(&self) -> f64 {
        self.cell_velocity
            .iter()
            .map(|u| u[0].hypot(u[1]))
            .fold(0.0, f64::max)
    }

    /// The current solve box (None: no liquid at the last solve).
    pub fn solve_box(&self) -> Option<CellBox> {
        self.solve_box
    }

    /// Solver rebuilds since construction (or restore).
    pub fn rebuilds(&self) -> usize {
        self.rebuilds
    }

    /// Report of the last solve.
    pub fn last_report(&self) -> Option<&FlowReport> {
        self.report.as_ref()
    }

    /// Whether a solved step awaits [`MushyFlow::accept`].
    pub fn is_pending(&self) -> bool {
        self.pending.is_some()
    }

    /// Solves and accepts one step of `dt` (s).
    pub fn step(&mut self, dt: f64, inputs: &MushyInputs) -> Result<FlowReport, MushyFlowError> {
        let report = self.solve(dt, inputs)?;
        self.accept()?;
        Ok(report)
    }

    /// Makes the last solve the accepted state (time advances by its Δt).
    pub fn accept(&mut self) -> Result<(), MushyFlowError> {
        let pending = self
            .pending
            .take()
            .ok_or_else(|| MushyFlowError::State("accept without a solved step".into()))?;
        self.velocity_old.copy_from_slice(&self.velocity);
        self.time += pending.dt;
        Ok(())
    }

    fn check_len(
        &self,
        what: &'static str,
        got: usize,
        expected: usize,
    ) -> Result<(), MushyFlowError> {
        if got == expected {
            Ok(())
        } else {
            Err(MushyFlowError::InputLength {
                what,
                got,
                expected,
            })
        }
    }

    fn bad_input(
        &self,
        what: &'static str,
        value: f64,
        cell: usize,
        reason: &'static str,
    ) -> MushyFlowError {
        MushyFlowError::BadInput {
            what,
            value,
            cell,
            i: cell % self.mesh.nx,
            j: cell / self.mesh.nx,
            reason,
        }
    }

    /// Checks the inputs (and, after a restore, the stored state).
    fn check_inputs(&self, dt: f64, inputs: &MushyInputs) -> Result<(), MushyFlowError> {
        positive("dt", dt, "s")?;
        let n = self.mesh.len();
        let nodes = (self.mesh.nx + 1) * (self.mesh.ny + 1);
        for (what, got, expected) in [
            ("stored nodal velocity", self.velocity_old.len(), nodes),
            ("stored arm spacing", self.arm_spacing.len(), n),
            ("stored pressure", self.pressure.len(), n),
        ] {
            if got != expected {
                return Err(MushyFlowError::State(format!(
                    "{what}: {got} values, expected {expected}"
                )));
            }
        }
        if let Some((k, _)) = self
            .velocity_old
            .iter()
            .enumerate()
            .find(|(_, u)| !(u[0].is_finite() && u[1].is_finite()))
        {
            return Err(MushyFlowError::State(format!(
                "stored nodal velocity non-finite at node {k}"
            )));
        }
        if let Some(b) = self.solve_box {
            if b.i0 >= b.i1 || b.j0 >= b.j1 || b.i1 > self.mesh.nx || b.j1 > self.mesh.ny {
                return Err(MushyFlowError::State(format!(
                    "stored solve box {b} outside the {} x {} mesh",
                    self.mesh.nx, self.mesh.ny
                )));
            }
        }
        let fractions = [
            ("liquid fraction", inputs.liquid_fraction),
            ("old liquid fraction", inputs.liquid_fraction_old),
        ];
        for (what, g) in fractions {
            self.check_len(what, g.len(), n)?;
            if let Some(c) = g.iter().position(|&v| !(0.0..=1.0).contains(&v)) {
                return Err(self.bad_input(what, g[c], c, "must be in [0, 1]"));
            }
        }
        self.check_len("temperature", inputs.temperature.len(), n)?;
        if let Some(c) = inputs.temperature.iter().position(|v| !v.is_finite()) {
            return Err(self.bad_input(
                "temperature",
                inputs.temperature[c],
                c,
                "must be finite (K)",
            ));
        }
        if let Some(cs) = inputs.liquid_concentration {
            self.check_len(
                "liquid concentration (solutes)",
                cs.len(),
                self.props.solutal_expansion.len(),
            )?;
            for c in cs {
                self.check_len("liquid concentration", c.len(), n)?;
                if let Some(k) = c.iter().position(|v| !v.is_finite()) {
                    return Err(self.bad_input(
                        "liquid concentration",
                        c[k],
                        k,
                        "must be finite (mass fraction)",
                    ));
                }
            }
        }
        Ok(())
    }

    /// Ambient + metallostatic pressure everywhere (no flow).
    fn hydrostatic_pressure(&mut self) {
        let top = self.mesh.height();
        let rg = self.props.liquid_density * self.props.gravity;
        for j in 0..self.mesh.ny {
            let p = self.props.ambient_pressure + rg * (top - self.mesh.yc[j]);
            for i in 0..self.mesh.nx {
                self.pressure[j * self.mesh.nx + i] = p;
            }
        }
    }

    /// Buoyancy force density (ρ(T, C) − ρl) g (N/m³) of cell c, scaled.
    fn buoyancy(&self, c: usize, inputs: &MushyInputs) -> [f64; 2] {
        let p = &self.props;
        let mut expansion = p.thermal_expansion * (inputs.temperature[c] - p.reference_temperature);
        if let Some(cs) = inputs.liquid_concentration {
            for (j, conc) in cs.iter().enumerate() {
                expansion += p.solutal_expansion[j] * (conc[c] - p.reference_concentration[j]);
            }
        }
        // ρ − ρl = −ρl (β_T ΔT + Σ β_C ΔC); g = (0, −g): force (0, ρl g (β_T ΔT + …)).
        [
            0.0,
            self.buoyancy_scale * p.liquid_density * p.gravity * expansion,
        ]
    }

    /// Solves one step of `dt` (s) from the accepted state; the outputs become those
    /// of this step, the state changes only at [`MushyFlow::accept`].
    pub fn solve(&mut self, dt: f64, inputs: &MushyInputs) -> Result<FlowReport, MushyFlowError> {
        self.check_inputs(dt, inputs)?;
        let (nx, ny) = (self.mesh.nx, self.mesh.ny);
        let g_new = inputs.liquid_fraction;
        let g_old = inputs.liquid_fraction_old;
        let active: Vec<bool> = (0..nx * ny)
            .map(|c| g_new[c] > 0.0 || g_old[c] > 0.0)
            .collect();
        let Some(tight) = bounding_box(&active, nx, ny) else {
            // All solid: nothing moves, no solve at all.
            self.solver = None;
            self.solve_box = None;
            self.velocity.iter_mut().for_each(|u| *u = [0.0; 2]);
            self.cell_velocity.iter_mut().for_each(|u| *u = [0.0; 2]);
            self.fluxes = FaceFluxes::zeros(&self.mesh);
            self.unprojected = FaceFluxes::zeros(&self.mesh);
            self.hydrostatic_pressure();
            let report = FlowReport {
                solved: false,
                solve_box: None,
                rebuilt: false,
                rebuilds: self.rebuilds,
                picard_iterations: 0,
                picard_change: 0.0,
                projection_correction: 0.0,
                unprojected_imbalance: 0.0,
                imbalance: 0.0,
                unfed_shrinkage: 0.0,
                max_speed: 0.0,
                momentum_seconds: 0.0,
                assembly_seconds: 0.0,
            };
            self.pending = Some(Pending { dt });
            self.report = Some(report);
            return Ok(report);
        };
        let time = self.time + dt;
        let (bx, rebuilt, fe_report, penalty_pressure) = if self.numerics.momentum {
            self.momentum(tight, dt, inputs, &active, time)?
        } else {
            // Potential flow only: no FEM, F* = 0, the projection is the whole flow.
            self.solver = None;
            self.solve_box = Some(tight);
            self.velocity.iter_mut().for_each(|u| *u = [0.0; 2]);
            let report = crate::flow::SolveReport {
                iterations: 0,
                change: 0.0,
                assembly_seconds: 0.0,
                solve_seconds: 0.0,
            };
            (tight, false, report, vec![0.0; tight.cells()])
        };

        // F* from the nodal velocity, then the projection.
        self.unprojected = self.nodal_fluxes();
        self.penalty_pressure = penalty_pressure;
        self.finish_projection(bx, dt, inputs, &active, rebuilt, fe_report)
    }

    /// Repeats only the projection of the pending step for a new estimate of
    /// g_l^{n+1}, keeping its momentum solution F*: inside a coupling loop the
    /// estimate changes the shrinkage target of (2.1), which the projection enforces
    /// exactly, while its effect on the momentum (through the dilatation and the
    /// element terms) is a small change of F* that the projection then corrects
    /// anyway. Falls back to [`MushyFlow::solve`] when there is no pending solve of
    /// the same Δt, or the liquid left the solve box.
    pub fn reproject(
        &mut self,
        dt: f64,
        inputs: &MushyInputs,
    ) -> Result<FlowReport, MushyFlowError> {
        let same_step = self.pending.is_some_and(|p| p.dt == dt);
        if !same_step || !self.numerics.momentum || self.penalty_pressure.is_empty() {
            return self.solve(dt, inputs);
        }
        self.check_inputs(dt, inputs)?;
        let (nx, ny) = (self.mesh.nx, self.mesh.ny);
        let active: Vec<bool> = (0..nx * ny)
            .map(|c| inputs.liquid_fraction[c] > 0.0 || inputs.liquid_fraction_old[c] > 0.0)
            .collect();
        let (Some(tight), Some(bx)) = (bounding_box(&active, nx, ny), self.solve_box) else {
            return self.solve(dt, inputs);
        };
        if !bx.contains(&tight) || self.penalty_pressure.len() != bx.cells() {
            return self.solve(dt, inputs);
        }
        let fe_report = crate::flow::SolveReport {
            iterations: 0,
            change: 0.0,
            assembly_seconds: 0.0,
            solve_seconds: 0.0,
        };
        self.finish_projection(bx, dt, inputs, &active, false, fe_report)
    }

    /// The projection of F* onto the discrete (2.1) on box `bx`, the pressure and
    /// the report of a step.
    fn finish_projection(
        &mut self,
        bx: CellBox,
        dt: f64,
        inputs: &MushyInputs,
        active: &[bool],
        rebuilt: bool,
        fe_report: crate::flow::SolveReport,
    ) -> Result<FlowReport, MushyFlowError> {
        let (g_new, g_old) = (inputs.liquid_fraction, inputs.liquid_fraction_old);
        let time = self.time + dt;
        let beta = self.props.shrinkage();
        let projected = self.project(bx, dt, g_new, g_old, active, beta, time)?;
        let penalty_pressure = std::mem::take(&mut self.penalty_pressure);

        // Pressure: ambient + metallostatic + dynamic (penalty + φ) where liquid.
        self.hydrostatic_pressure();
        for b in 0..bx.ny() {
            for a in 0..bx.nx() {
                let c = self.mesh.index(bx.i0 + a, bx.j0 + b);
                if active[c] {
                    let l = b * bx.nx() + a;
                    self.pressure[c] += penalty_pressure[l] + projected.phi[l];
                }
            }
        }
        self.penalty_pressure = penalty_pressure;
        self.fluxes = projected.fluxes;
        self.cell_velocities();
        let report = FlowReport {
            solved: true,
            solve_box: Some(bx),
            rebuilt,
            rebuilds: self.rebuilds,
            picard_iterations: fe_report.iterations,
            picard_change: fe_report.change,
            projection_correction: projected.correction,
            unprojected_imbalance: projected.unprojected_imbalance,
            imbalance: projected.imbalance,
            unfed_shrinkage: projected.unfed,
            max_speed: self.max_speed(),
            momentum_seconds: fe_report.assembly_seconds + fe_report.solve_seconds,
            assembly_seconds: fe_report.assembly_seconds,
        };
        self.pending = Some(Pending { dt });
        self.report = Some(report);
        Ok(report)
    }

    /// The FEM momentum solve on the solve box (chosen around `tight`, rebuilt when
    /// it changes): the box, whether it was rebuilt, the solver's report and the
    /// penalty element pressures; the nodal velocity is written.
    fn momentum(
        &mut self,
        tight: CellBox,
        dt: f64,
        inputs: &MushyInputs,
        active: &[bool],
        time: f64,
    ) -> Result<(CellBox, bool, crate::flow::SolveReport, Vec<f64>), MushyFlowError> {
        let chosen = match self.solve_box {
            Some(b)
                if b.contains(&tight)
                    && b.cells() as f64
                        <= (1.0 + self.numerics.box_slack) * tight.cells() as f64 =>
            {
                b
            }
            _ => tight,
        };
        let rebuilt = self.solver.is_none() || self.solve_box != Some(chosen);
        if rebuilt {
            self.solver = Some(self.build_solver(chosen)?);
            self.solve_box = Some(chosen);
            self.rebuilds += 1;
        }
        let bx = chosen;

        // Element terms of the box (module doc, "Discretisation").
        let mut solver = self
            .solver
            .take()
            .ok_or_else(|| MushyFlowError::State("internal: solver missing after build".into()))?;
        let mut terms = solver.take_element_terms();
        self.fill_terms(&mut terms, bx, dt, inputs, active);
        let result = (|| {
            solver.set_element_terms(terms)?;
            let nxn = bx.nx() + 1;
            let mut v0 = vec![0.0; 2 * nxn * (bx.ny() + 1)];
            for b in 0..=bx.ny() {
                for a in 0..nxn {
                    let u = self.velocity_old[self.node(bx.i0 + a, bx.j0 + b)];
                    v0[2 * (b * nxn + a)] = u[0];
                    v0[2 * (b * nxn + a) + 1] = u[1];
                }
            }
            solver.set_velocity(&v0)?;
            solver.step(dt)
        })();
        let fe_report = match result {
            Ok(r) => r,
            Err(source) => {
                self.solver = Some(solver);
                return Err(MushyFlowError::Momentum {
                    time,
                    solve_box: bx,
                    source,
                });
            }
        };
        // Nodal velocity: the box's, zero outside.
        self.velocity.iter_mut().for_each(|u| *u = [0.0; 2]);
        let nxn = bx.nx() + 1;
        for b in 0..=bx.ny() {
            for a in 0..nxn {
                let k = self.node(bx.i0 + a, bx.j0 + b);
                self.velocity[k] = solver.node_velocity(b * nxn + a);
            }
        }
        let penalty_pressure = solver.element_pressure();
        self.solver = Some(solver);

        Ok((bx, rebuilt, fe_report, penalty_pressure))
    }

    /// Node number `j (nx+1) + i` of the casting mesh corners.
    fn node(&self, i: usize, j: usize) -> usize {
        j * (self.mesh.nx + 1) + i
    }

    /// The fluid solver on the sub-mesh of `bx`: mesh walls where the box reaches
    /// them, no-slip on its interior edges.
    fn build_solver(&self, bx: CellBox) -> Result<FluidSolver, MushyFlowError> {
        let state = |e: FluidError| MushyFlowError::Momentum {
            time: self.time,
            solve_box: bx,
            source: e,
        };
        let sub = NodeMesh::from_lines(
            self.mesh.x_faces[bx.i0..=bx.i1].to_vec(),
            self.mesh.y_faces[bx.j0..=bx.j1].to_vec(),
        )
        .map_err(|e| state(e.into()))?;
        let wall = |reached: bool, w: FlowWall| {
            if reached {
                w.bc()
            } else {
                WallBc::NoSlip
            }
        };
        let walls = WallConditions {
            bottom: wall(bx.j0 == 0, self.walls.bottom),
            top: wall(bx.j1 == self.mesh.ny, self.walls.top),
            left: wall(bx.i0 == 0, self.walls.left),
            right: wall(bx.i1 == self.mesh.nx, self.walls.right),
        };
        let n = &self.numerics;
        FluidSolver::new(
            sub,
            FluidProperties {
                density: self.props.liquid_density,
                viscosity: self.props.viscosity,
            },
            FluidNumerics {
                penalty: n.penalty,
                supg: n.supg,
                tolerance: n.tolerance,
                max_iterations: n.max_iterations,
                nonlinear: if n.linearised {
                    Nonlinear::Linearised
                } else {
                    Nonlinear::Picard
                },
                reuse_factorisation: n.reuse_factorisation,
                time_scheme: crate::flow::TimeScheme::BackwardEuler,
            },
            walls,
        )
        .and_then(|mut s| {
            s.set_change_floor(n.velocity_floor)?;
            Ok(s)
        })
        .map_err(state)
    }

    /// Per-element coefficients of the box (module doc, "Discretisation").
    fn fill_terms(
        &self,
        terms: &mut ElementTerms,
        bx: CellBox,
        dt: f64,
        inputs: &MushyInputs,
        active: &[bool],
    ) {
        let p = &self.props;
        let (rho, mu) = (p.liquid_density, p.viscosity);
        let beta = p.shrinkage();
        let cap = self.numerics.drag_cap * self.numerics.penalty;
        terms.density.clear();
        terms.viscosity.clear();
        terms.advection_factor.clear();
        terms.drag.clear();
        terms.dilatation.clear();
        terms.force.clear();
        for j in bx.j0..bx.j1 {
            for i in bx.i0..bx.i1 {
                let c = self.mesh.index(i, j);
                let g = inputs.liquid_fraction[c];
                let floor = g.max(LIQUID_FRACTION_FLOOR);
                terms.density.push(rho / floor);
                terms.viscosity.push(mu / floor);
                terms.advection_factor.push(1.0 / floor);
                let area = self.mesh.volume(i, j);
                terms
                    .drag
                    .push(darcy_drag(mu, g, self.arm_spacing[c]).min(cap / area));
                // (2.1) ∇·u = β ∂g_l/∂t.
                terms.dilatation.push(if active[c] {
                    beta * (g - inputs.liquid_fraction_old[c]) / dt
                } else {
                    0.0
                });
                terms.force.push(if g > 0.0 {
                    self.buoyancy(c, inputs)
                } else {
                    [0.0; 2]
                });
            }
        }
    }

    /// Face fluxes of the nodal velocity, trapezoid along each face (exact for Q4).
    fn nodal_fluxes(&self) -> FaceFluxes {
        let m = &self.mesh;
        let mut f = FaceFluxes::zeros(m);
        for j in 0..m.ny {
            for i in 0..=m.nx {
                let (a, b) = (
                    self.velocity[self.node(i, j)],
                    self.velocity[self.node(i, j + 1)],
                );
                f.x[j * (m.nx + 1) + i] = 0.5 * m.dy[j] * (a[0] + b[0]);
            }
        }
        for j in 0..=m.ny {
            for i in 0..m.nx {
                let (a, b) = (
                    self.velocity[self.node(i, j)],
                    self.velocity[self.node(i + 1, j)],
                );
                f.y[j * m.nx + i] = 0.5 * m.dx[i] * (a[1] + b[1]);
            }
        }
        f
    }

    /// Cell-centre velocities from the projected fluxes.
    fn cell_velocities(&mut self) {
        let m = &self.mesh;
        for j in 0..m.ny {
            for i in 0..m.nx {
                let fx = self.fluxes.x_face(m, i, j) + self.fluxes.x_face(m, i + 1, j);
                let fy = self.fluxes.y_face(m, i, j) + self.fluxes.y_face(m, i, j + 1);
                self.cell_velocity[m.index(i, j)] = [0.5 * fx / m.dy[j], 0.5 * fy / m.dx[i]];
            }
        }
    }

    /// The flux projection (module doc, "Face fluxes and the projection") on box
    /// `bx`: mobilities and (2.1) targets, face conductances, F*, the connected
    /// liquid regions, closed regions made unfed, the five-point correction solve.
    #[allow(clippy::too_many_arguments)]
    fn project(
        &mut self,
        bx: CellBox,
        dt: f64,
        g_new: &[f64],
        g_old: &[f64],
        active: &[bool],
        beta: f64,
        time: f64,
    ) -> Result<Projected, MushyFlowError> {
        let index = BoxIndex {
            bx,
            nx: self.mesh.nx,
        };
        let mut cells = self.box_cells(bx, dt, g_new, g_old, active, beta);
        let g = BoxConductances {
            gx: self.x_face_conductances(bx, &cells.mobility),
            gy: self.y_face_conductances(bx, &cells.mobility),
        };
        let f = self.masked_fluxes(index, &g);
        let raw = &self.unprojected;
        let unprojected_imbalance = largest_imbalance(index, raw, &cells.target);
        let regions = liquid_regions(index, &cells.mobility, &g);
        let (pinned, unfed) =
            spread_closed_shrinkage(index, &regions, &f, &cells.volume, &mut cells.target);
        let entries = five_point_entries(index, &g, &regions, &pinned);
        let system = CorrectionSystem {
            index,
            g: &g,
            regions: &regions,
            pinned: &pinned,
            target: &cells.target,
            entries: &entries,
        };
        let (out, mut phi, imbalance) = system.solve(&mut self.projection.solver, f, time)?;
        let correction = relative_correction(&out, raw);
        for l in 0..index.cells() {
            if regions.component[l] == usize::MAX {
                phi[l] = 0.0;
            }
        }
        Ok(Projected {
            fluxes: out,
            phi,
            correction,
            unprojected_imbalance,
            imbalance,
            unfed,
        })
    }

    /// Per box cell: the volume, the mobility 1/(ρl/(g_l Δt) + μl/K) at the
    /// step-mean liquid fraction (2.2) and the shrinkage target β V Δg_l/Δt (2.1).
    fn box_cells(
        &self,
        bx: CellBox,
        dt: f64,
        g_new: &[f64],
        g_old: &[f64],
        active: &[bool],
        beta: f64,
    ) -> BoxCells {
        let m = &self.mesh;
        let (bnx, bny) = (bx.nx(), bx.ny());
        let nb = bnx * bny;
        let p = &self.props;
        let mut mobility = vec![0.0; nb];
        let mut target = vec![0.0; nb];
        let mut volume = vec![0.0; nb];
        for b in 0..bny {
            for a in 0..bnx {
                let (i, j) = (bx.i0 + a, bx.j0 + b);
                let c = m.index(i, j);
                let l = b * bnx + a;
                volume[l] = m.volume(i, j);
                if active[c] {
                    let g = 0.5 * (g_new[c] + g_old[c]);
                    let inertia = p.liquid_density / (g.max(LIQUID_FRACTION_FLOOR) * dt);
                    let drag = darcy_drag(p.viscosity, g, self.arm_spacing[c]);
                    let mob = 1.0 / (inertia + drag);
                    mobility[l] = if mob.is_finite() && mob > 0.0 {
                        mob
                    } else {
                        0.0
                    };
                    // (2.1) integrated over the cell.
                    target[l] = beta * volume[l] * (g_new[c] - g_old[c]) / dt;
                }
            }
        }
        BoxCells {
            mobility,
            target,
            volume,
        }
    }

    /// Conductances G (m²/(Pa s)) of the box's x-faces a = 0..=bnx of each row b:
    /// the two half-cell mobilities in series; an open left or right wall through
    /// its one half cell; 0 elsewhere.
    fn x_face_conductances(&self, bx: CellBox, mobility: &[f64]) -> Vec<f64> {
        let m = &self.mesh;
        let (bnx, bny) = (bx.nx(), bx.ny());
        let mut gx = vec![0.0; (bnx + 1) * bny];
        for b in 0..bny {
            let j = bx.j0 + b;
            for a in 0..=bnx {
                let i = bx.i0 + a;
                gx[b * (bnx + 1) + a] = if a > 0 && a < bnx {
                    series_conductance(
                        m.dy[j],
                        0.5 * m.dx[i - 1],
                        mobility[b * bnx + a - 1],
                        0.5 * m.dx[i],
                        mobility[b * bnx + a],
                    )
                } else if a == 0 && i == 0 && self.walls.left.is_open() {
                    let mo = mobility[b * bnx];
                    if mo > 0.0 {
                        m.dy[j] * mo / (0.5 * m.dx[i])
                    } else {
                        0.0
                    }
                } else if a == bnx && i == m.nx && self.walls.right.is_open() {
                    let mo = mobility[b * bnx + bnx - 1];
                    if mo > 0.0 {
                        m.dy[j] * mo / (0.5 * m.dx[i - 1])
                    } else {
                        0.0
                    }
                } else {
                    0.0
                };
            }
        }
        gx
    }

    /// Conductances G (m²/(Pa s)) of the box's y-faces b = 0..=bny of each column a:
    /// as [`Self::x_face_conductances`], with the bottom and top walls.
    fn y_face_conductances(&self, bx: CellBox, mobility: &[f64]) -> Vec<f64> {
        let m = &self.mesh;
        let (bnx, bny) = (bx.nx(), bx.ny());
        let mut gy = vec![0.0; bnx * (bny + 1)];
        for b in 0..=bny {
            let j = bx.j0 + b;
            for a in 0..bnx {
                let i = bx.i0 + a;
                gy[b * bnx + a] = if b > 0 && b < bny {
                    series_conductance(
                        m.dx[i],
                        0.5 * m.dy[j - 1],
                        mobility[(b - 1) * bnx + a],
                        0.5 * m.dy[j],
                        mobility[b * bnx + a],
                    )
                } else if b == 0 && j == 0 && self.walls.bottom.is_open() {
                    let mo = mobility[a];
                    if mo > 0.0 {
                        m.dx[i] * mo / (0.5 * m.dy[j])
                    } else {
                        0.0
                    }
                } else if b == bny && j == m.ny && self.walls.top.is_open() {
                    let mo = mobility[(bny - 1) * bnx + a];
                    if mo > 0.0 {
                        m.dx[i] * mo / (0.5 * m.dy[j - 1])
                    } else {
                        0.0
                    }
                } else {
                    0.0
                };
            }
        }
        gy
    }

    /// F*: the nodal fluxes, zero where no liquid can pass (G = 0).
    fn masked_fluxes(&self, index: BoxIndex, g: &BoxConductances) -> FaceFluxes {
        let (bnx, bny) = (index.bx.nx(), index.bx.ny());
        let mut f = self.unprojected.clone();
        for b in 0..bny {
            for a in 0..=bnx {
                if g.gx[b * (bnx + 1) + a] == 0.0 {
                    f.x[index.xf(a, b)] = 0.0;
                }
            }
        }
        for b in 0..=bny {
            for a in 0..bnx {
                if g.gy[b * bnx + a] == 0.0 {
                    f.y[index.yf(a, b)] = 0.0;
                }
            }
        }
        f
    }
}

/// Result of the projection.
struct Projected {
    fluxes: FaceFluxes,
    /// Correction pressure per box cell (Pa).
    phi: Vec<f64>,
    correction: f64,
    unprojected_imbalance: f64,
    imbalance: f64,
    unfed: f64,
}

/// A projection box on the mesh: box cell `l = b bnx + a` is mesh cell
/// (i0 + a, j0 + b); its faces index the mesh's face-flux arrays.
#[derive(Debug, Clone, Copy)]
struct BoxIndex {
    bx: CellBox,
    /// Mesh columns.
    nx: usize,
}

impl BoxIndex {
    /// Number of box cells.
    fn cells(&self) -> usize {
        self.bx.cells()
    }

    /// Mesh x-face index of the box's x-face a of row b.
    fn xf(&self, a: usize, b: usize) -> usize {
        (self.bx.j0 + b) * (self.nx + 1) + self.bx.i0 + a
    }

    /// Mesh y-face index of the box's y-face b of column a.
    fn yf(&self, a: usize, b: usize) -> usize {
        (self.bx.j0 + b) * self.nx + self.bx.i0 + a
    }

    /// Net volumetric outflow (m²/s) of box cell (a, b) under `f`, the discrete ∇·u of (2.1).
    fn net(&self, f: &FaceFluxes, a: usize, b: usize) -> f64 {
        f.x[self.xf(a + 1, b)] - f.x[self.xf(a, b)] + f.y[self.yf(a, b + 1)] - f.y[self.yf(a, b)]
    }

    /// [`Self::net`] of box cell `l`.
    fn net_at(&self, f: &FaceFluxes, l: usize) -> f64 {
        let bnx = self.bx.nx();
        self.net(f, l % bnx, l / bnx)
    }
}

/// Per box cell of a projection.
struct BoxCells {
    /// Mobility (m³ s/kg) at the step-mean liquid fraction; 0 where no liquid.
    mobility: Vec<f64>,
    /// (2.1) integrated over the cell: the net outflow the fluxes must have (m²/s).
    target: Vec<f64>,
    /// Cell volume (m², per unit depth).
    volume: Vec<f64>,
}

/// Face conductances G (m²/(Pa s)) of a projection box: x-faces at
/// `b (bnx + 1) + a`, a = 0..=bnx; y-faces at `b bnx + a`, b = 0..=bny.
struct BoxConductances {
    gx: Vec<f64>,
    gy: Vec<f64>,
}

/// Conductance of a face of length `len` between two half cells of widths d1, d2
/// and mobilities m1, m2 in series; 0 when either holds no liquid.
fn series_conductance(len: f64, d1: f64, m1: f64, d2: f64, m2: f64) -> f64 {
    if m1 > 0.0 && m2 > 0.0 {
        len / (d1 / m1 + d2 / m2)
    } else {
        0.0
    }
}

/// Largest |net(F) − target| over every box cell.
fn largest_imbalance(index: BoxIndex, f: &FaceFluxes, target: &[f64]) -> f64 {
    let (bnx, bny) = (index.bx.nx(), index.bx.ny());
    let mut imbalance = 0.0f64;
    for b in 0..bny {
        for a in 0..bnx {
            imbalance = imbalance.max((index.net(f, a, b) - target[b * bnx + a]).abs());
        }
    }
    imbalance
}

/// Connected liquid regions of a projection box.
struct LiquidRegions {
    /// Region of each box cell (`usize::MAX`: no liquid).
    component: Vec<usize>,
    /// Per region: whether it has an open face (its pressure is anchored there).
    anchored: Vec<bool>,
}

impl LiquidRegions {
    /// φ of box cell `l`, 0 outside the liquid.
    fn phi_at(&self, phi: &[f64], l: usize) -> f64 {
        if self.component[l] == usize::MAX {
            0.0
        } else {
            phi[l]
        }
    }
}

/// Connected liquid regions (through faces with G > 0); anchored if one has an
/// open face.
fn liquid_regions(index: BoxIndex, mobility: &[f64], g: &BoxConductances) -> LiquidRegions {
    let (bnx, bny) = (index.bx.nx(), index.bx.ny());
    let nb = bnx * bny;
    let (gx, gy) = (&g.gx, &g.gy);
    let mut component = vec![usize::MAX; nb];
    let mut anchored = Vec::new();
    let mut stack = Vec::new();
    for start in 0..nb {
        if component[start] != usize::MAX || mobility[start] == 0.0 {
            continue;
        }
        let id = anchored.len();
        anchored.push(false);
        component[start] = id;
        stack.push(start);
        while let Some(l) = stack.pop() {
            let (a, b) = (l % bnx, l / bnx);
            let open = (a == 0 && gx[b * (bnx + 1)] > 0.0)
                || (a + 1 == bnx && gx[b * (bnx + 1) + bnx] > 0.0)
                || (b == 0 && gy[a] > 0.0)
                || (b + 1 == bny && gy[bny * bnx + a] > 0.0);
            if open {
                anchored[id] = true;
            }
            let mut visit = |n: usize, g: f64| {
                if g > 0.0 && component[n] == usize::MAX {
                    component[n] = id;
                    stack.push(n);
                }
            };
            if a > 0 {
                visit(l - 1, gx[b * (bnx + 1) + a]);
            }
            if a + 1 < bnx {
                visit(l + 1, gx[b * (bnx + 1) + a + 1]);
            }
            if b > 0 {
                visit(l - bnx, gy[b * bnx + a]);
            }
            if b + 1 < bny {
                visit(l + bnx, gy[(b + 1) * bnx + a]);
            }
        }
    }
    LiquidRegions {
        component,
        anchored,
    }
}

/// Closed regions: their shrinkage spread uniformly over their volume (unfed, so
/// the target is what F* gives them), one cell pinned each. Returns the pinned
/// cells and the unfed shrinkage (m²/s).
fn spread_closed_shrinkage(
    index: BoxIndex,
    regions: &LiquidRegions,
    f: &FaceFluxes,
    volume: &[f64],
    target: &mut [f64],
) -> (Vec<bool>, f64) {
    let nb = index.cells();
    let (component, anchored) = (&regions.component, &regions.anchored);
    let nc = anchored.len();
    let mut total = vec![0.0; nc];
    let mut vol = vec![0.0; nc];
    let mut pinned = vec![false; nb];
    let mut first = vec![usize::MAX; nc];
    for l in 0..nb {
        let id = component[l];
        if id != usize::MAX && !anchored[id] {
            total[id] += target[l] - index.net_at(f, l);
            vol[id] += volume[l];
            if first[id] == usize::MAX {
                first[id] = l;
                pinned[l] = true;
            }
        }
    }
    let mut unfed = 0.0;
    for id in 0..nc {
        if !anchored[id] {
            unfed -= total[id];
        }
    }
    for l in 0..nb {
        let id = component[l];
        if id != usize::MAX && !anchored[id] {
            target[l] -= volume[l] / vol[id] * total[id];
        }
    }
    (pinned, unfed)
}

/// The five-point system A φ = target − net(F*), symmetric, SPD: identity rows
/// off the liquid and on the pinned cells. Every entry of the pattern is written
/// (zeros included): the sparse LU keeps old values.
fn five_point_entries(
    index: BoxIndex,
    g: &BoxConductances,
    regions: &LiquidRegions,
    pinned: &[bool],
) -> Vec<(usize, usize, f64)> {
    let (bnx, bny) = (index.bx.nx(), index.bx.ny());
    let nb = bnx * bny;
    let (gx, gy) = (&g.gx, &g.gy);
    let mut entries: Vec<(usize, usize, f64)> = Vec::with_capacity(5 * nb);
    for l in 0..nb {
        let (a, b) = (l % bnx, l / bnx);
        let faces = [
            (gx[b * (bnx + 1) + a], (a > 0).then(|| l.wrapping_sub(1))),
            (gx[b * (bnx + 1) + a + 1], (a + 1 < bnx).then_some(l + 1)),
            (gy[b * bnx + a], (b > 0).then(|| l.wrapping_sub(bnx))),
            (gy[(b + 1) * bnx + a], (b + 1 < bny).then_some(l + bnx)),
        ];
        let identity = regions.component[l] == usize::MAX || pinned[l];
        let mut diag = 0.0;
        for (g, nbr) in faces {
            diag += g;
            if let Some(n) = nbr {
                let coupled = !identity && g > 0.0 && !pinned[n];
                entries.push((l, n, if coupled { -g } else { 0.0 }));
            }
        }
        entries.push((l, l, if identity { 1.0 } else { diag }));
    }
    entries
}

/// The pressure correction of the fluxes: F = F* − G (φ_right − φ_left) on every
/// face with G > 0, φ = 0 outside the liquid and the box.
fn apply_correction(
    index: BoxIndex,
    g: &BoxConductances,
    regions: &LiquidRegions,
    f: &mut FaceFluxes,
    phi: &[f64],
) {
    let (bnx, bny) = (index.bx.nx(), index.bx.ny());
    for b in 0..bny {
        for a in 0..=bnx {
            let g = g.gx[b * (bnx + 1) + a];
            if g == 0.0 {
                continue;
            }
            // Outward of the left cell is +x: F = F* − G (φ_right − φ_left), φ = 0 outside.
            let left = if a > 0 {
                regions.phi_at(phi, b * bnx + a - 1)
            } else {
                0.0
            };
            let right = if a < bnx {
                regions.phi_at(phi, b * bnx + a)
            } else {
                0.0
            };
            f.x[index.xf(a, b)] -= g * (right - left);
        }
    }
    for b in 0..=bny {
        for a in 0..bnx {
            let g = g.gy[b * bnx + a];
            if g == 0.0 {
                continue;
            }
            let below = if b > 0 {
                regions.phi_at(phi, (b - 1) * bnx + a)
            } else {
                0.0
            };
            let above = if b < bny {
                regions.phi_at(phi, b * bnx + a)
            } else {
                0.0
            };
            f.y[index.yf(a, b)] -= g * (above - below);
        }
    }
}

/// Largest flux change of the projection relative to the largest projected flux
/// (0 when every flux is 0).
fn relative_correction(out: &FaceFluxes, raw: &FaceFluxes) -> f64 {
    let mut dmax = 0.0f64;
    let mut fmax = 0.0f64;
    for (new, old) in out.x.iter().zip(&raw.x).chain(out.y.iter().zip(&raw.y)) {
        dmax = dmax.max((new - old).abs());
        fmax = fmax.max(new.abs());
    }
    if fmax > 0.0 {
        dmax / fmax
    } else {
        0.0
    }
}

/// The correction-pressure system of a projection box, assembled.
struct CorrectionSystem<'a> {
    index: BoxIndex,
    g: &'a BoxConductances,
    regions: &'a LiquidRegions,
    pinned: &'a [bool],
    target: &'a [f64],
    entries: &'a [(usize, usize, f64)],
}

impl CorrectionSystem<'_> {
    /// Solves for φ with the LU of `solver` (rebuilt for a new box size, kept on
    /// failure too): the projected fluxes, φ and the imbalance left.
    fn solve(
        &self,
        solver: &mut Option<((usize, usize), JacobianSolver)>,
        f: FaceFluxes,
        time: f64,
    ) -> Result<(FaceFluxes, Vec<f64>, f64), MushyFlowError> {
        let (bnx, bny) = (self.index.bx.nx(), self.index.bx.ny());
        let key = (bnx, bny);
        let mut lu = match solver.take() {
            Some((k, s)) if k == key => s,
            _ => JacobianSolver::new(bnx, bny).map_err(|e| MushyFlowError::Projection {
                time,
                reason: format!("five-point solver on {bnx} x {bny} cells: {e}"),
            })?,
        };
        let solved = self.refine(&mut lu, f, time);
        *solver = Some((key, lu));
        solved
    }

    /// One solve plus up to two refinement sweeps on the residual.
    fn refine(
        &self,
        lu: &mut JacobianSolver,
        f: FaceFluxes,
        time: f64,
    ) -> Result<(FaceFluxes, Vec<f64>, f64), MushyFlowError> {
        let nb = self.index.cells();
        let mut phi = vec![0.0; nb];
        let mut rhs = vec![0.0; nb];
        let mut imbalance = f64::INFINITY;
        let scale = self
            .target
            .iter()
            .map(|v| v.abs())
            .chain(f.x.iter().chain(&f.y).map(|v| v.abs()))
            .fold(f64::MIN_POSITIVE, f64::max);
        let projected_fluxes = f.clone();
        let mut out = f;
        for sweep in 0..3 {
            self.residual(&out, &mut rhs);
            if sweep > 0 && imbalance <= 1e-14 * scale {
                break;
            }
            self.solve_once(lu, &mut rhs, time)?;
            for l in 0..nb {
                phi[l] += rhs[l];
            }
            out = projected_fluxes.clone();
            apply_correction(self.index, self.g, self.regions, &mut out, &phi);
            imbalance = self.imbalance(&out);
        }
        Ok((out, phi, imbalance))
    }

    /// Right-hand side target − net(F) on the free liquid cells, 0 on the others.
    fn residual(&self, f: &FaceFluxes, rhs: &mut [f64]) {
        for l in 0..rhs.len() {
            rhs[l] = if self.regions.component[l] == usize::MAX || self.pinned[l] {
                0.0
            } else {
                self.target[l] - self.index.net_at(f, l)
            };
        }
    }

    /// Largest |net(F) − target| over the liquid cells.
    fn imbalance(&self, f: &FaceFluxes) -> f64 {
        let mut imbalance = 0.0f64;
        for l in 0..self.index.cells() {
            if self.regions.component[l] != usize::MAX {
                imbalance = imbalance.max((self.index.net_at(f, l) - self.target[l]).abs());
            }
        }
        imbalance
    }

    /// Assembles A into `lu` and solves A x = `rhs` in place; refuses a
    /// non-finite correction.
    fn solve_once(
        &self,
        lu: &mut JacobianSolver,
        rhs: &mut [f64],
        time: f64,
    ) -> Result<(), MushyFlowError> {
        lu.begin();
        for &(r, c, v) in self.entries {
            lu.set(r, c, v);
        }
        lu.factorize_and_solve(rhs)
            .map_err(|e| MushyFlowError::Projection {
                time,
                reason: format!("five-point LU: {e}"),
            })?;
        if let Some(l) = rhs.iter().position(|v| !v.is_finite()) {
            let bnx = self.index.bx.nx();
            return Err(MushyFlowError::Projection {
                time,
                reason: format!(
                    "non-finite correction pressure at cell (i = {}, j = {})",
                    self.index.bx.i0 + l % bnx,
                    self.index.bx.j0 + l / bnx
                ),
            });
        }
        Ok(())
    }
}

/// Bounding box of the `true` cells (None when there is none).
fn bounding_box(active: &[bool], nx: usize, ny: usize) -> Option<CellBox> {
    let mut b: Option<CellBox> = None;
    for j in 0..ny {
        for i in 0..nx {
            if active[j * nx + i] {
                b = Some(match b {
                    None => CellBox {
                        i0: i,
                        i1: i + 1,
                        j0: j,
                        j1: j + 1,
                    },
                    Some(b) => CellBox {
                        i0: b.i0.min(i),
                        i1: b.i1.max(i + 1),
                        j0: b.j0.min(j),
                        j1: b.j1.max(j + 1),
                    },
                });
            }
        }
    }
    b
}
