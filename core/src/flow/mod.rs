//! The Eulerian FEM fluid of both models (the IEFGM fluid of PHYSICS.md part B, thesis
//! ch. III, and the casting's mushy flow): incompressible Navier–Stokes (3.4)–(3.5) on
//! bilinear quadrilaterals (Q4), penalty incompressibility p = −λ∇·v with a reduced
//! one-point penalty integral, SUPG (Petrov–Galerkin) advection (3.10)–(3.11), backward
//! Euler or variable-step BDF2 in time ([`TimeScheme`]), Picard iteration on the
//! advection velocity, faer sparse LU.
//!
//! [`FluidSolver`] with its [`FluidProperties`], [`FluidNumerics`] and walls
//! ([`WallBc`]); body forces (the FSI force (3.21), Boussinesq buoyancy; the uniform
//! ρ g left out) and nodal loads; per-element porous, variable-density terms
//! ([`ElementTerms`]) for the mushy zone (2.1)–(2.2). Submodules: [`heat`],
//! [`convection`], [`sparse`].
//!
//! Weak forms and why: `docs/NUMERICS.md`, "Penalty/SUPG fluid".

pub mod convection;
pub mod heat;
mod remesh;
pub mod sparse;

pub use crate::numerics::node_mesh::Wall;
use crate::numerics::node_mesh::{NodeMesh, NodeMeshError};

use sparse::{QuadSystem, ELEMENT_DOFS};
use thiserror::Error;

/// Failure of the fluid solver, naming what failed and where.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum FluidError {
    /// The node mesh is unusable.
    #[error("fluid mesh: {0}")]
    Mesh(String),
    /// A property or numerical parameter is out of range.
    #[error("fluid parameter {name} = {value} {unit}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// SI unit of the value.
        unit: &'static str,
        /// Allowed range or reason.
        reason: &'static str,
    },
    /// A boundary condition does not fit the mesh.
    #[error("fluid boundary condition on the {wall:?} wall: {reason}")]
    Boundary {
        /// The wall.
        wall: Wall,
        /// What is wrong.
        reason: String,
    },
    /// The Picard iteration hit its cap.
    #[error(
        "fluid Picard iteration not converged at t = {time} s: relative velocity change \
         {change:.3e} > tolerance {tolerance:.1e} after {iterations} iterations"
    )]
    NotConverged {
        /// Time at the end of the attempted step (s); NaN for a steady solve.
        time: f64,
        /// Iterations done.
        iterations: usize,
        /// Last relative change ‖v^{k+1} − v^k‖∞ / ‖v^{k+1}‖∞.
        change: f64,
        /// Tolerance asked for.
        tolerance: f64,
    },
    /// A NaN or infinity appeared.
    #[error("non-finite {what} at node {node} (x = {x} m, y = {y} m), component {component}")]
    NonFinite {
        /// Which quantity (body force, matrix, velocity, …).
        what: &'static str,
        /// Node number.
        node: usize,
        /// Component (0 = x, 1 = y).
        component: usize,
        /// Node position (m).
        x: f64,
        /// Node position (m).
        y: f64,
    },
    /// The LU factorisation failed or produced a non-finite solution.
    #[error("singular fluid matrix: {reason}")]
    SingularMatrix {
        /// Where and why.
        reason: String,
    },
}

impl From<NodeMeshError> for FluidError {
    fn from(e: NodeMeshError) -> Self {
        FluidError::Mesh(e.0)
    }
}

/// Velocity boundary condition on one wall.
#[derive(Debug, Clone, PartialEq)]
pub enum WallBc {
    /// v = 0.
    NoSlip,
    /// v = (vx, vy) (m/s), uniform: a moving lid or a uniform inlet.
    Velocity([f64; 2]),
    /// Normal velocity `4 v_max s (1 − s)` with s ∈ [0, 1] the position along the
    /// wall, tangential velocity 0; `v_max` (m/s) is signed along +x (left/right
    /// walls) or +y (bottom/top).
    Parabolic {
        /// Centre-line velocity (m/s), along the positive axis.
        v_max: f64,
    },
    /// One prescribed velocity (m/s) per wall node, in increasing coordinate.
    Nodal(Vec<[f64; 2]>),
    /// Normal component zero, tangential free (symmetry line, free-slip wall).
    Slip,
    /// Tangential component zero, normal free (parallel in/outflow of a fully
    /// developed channel; the normal traction is zero).
    ParallelFlow,
    /// σ·n = 0: the natural condition (outflow).
    TractionFree,
}

/// One condition `B` per wall of the rectangle: the fluid's [`WallConditions`] and
/// the heat solve's [`heat::ThermalWalls`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Walls<B> {
    /// y = y_min.
    pub bottom: B,
    /// y = y_max.
    pub top: B,
    /// x = x_min.
    pub left: B,
    /// x = x_max.
    pub right: B,
}

impl<B: Clone> Walls<B> {
    /// The same condition on all four walls.
    pub fn all(bc: B) -> Self {
        Self {
            bottom: bc.clone(),
            top: bc.clone(),
            left: bc.clone(),
            right: bc,
        }
    }
}

impl<B> Walls<B> {
    /// The condition on `wall`.
    pub fn get(&self, wall: Wall) -> &B {
        match wall {
            Wall::Bottom => &self.bottom,
            Wall::Top => &self.top,
            Wall::Left => &self.left,
            Wall::Right => &self.right,
        }
    }

    /// Mutable condition on `wall`.
    pub fn get_mut(&mut self, wall: Wall) -> &mut B {
        match wall {
            Wall::Bottom => &mut self.bottom,
            Wall::Top => &mut self.top,
            Wall::Left => &mut self.left,
            Wall::Right => &mut self.right,
        }
    }
}

/// Boundary conditions of the four walls.
pub type WallConditions = Walls<WallBc>;

impl WallConditions {
    /// No-slip on every wall (a closed box).
    pub fn closed() -> Self {
        Self::all(WallBc::NoSlip)
    }
}

/// Fluid properties (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FluidProperties {
    /// Density ρ (kg/m³).
    pub density: f64,
    /// Dynamic viscosity μ (Pa·s).
    pub viscosity: f64,
}

/// Treatment of the advection nonlinearity ρ(v·∇)v in a solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Nonlinear {
    /// Picard (Oseen) iteration a = v^k → v^{k+1} until the relative change is
    /// below [`FluidNumerics::tolerance`], at most
    /// [`FluidNumerics::max_iterations`] times, else [`FluidError::NotConverged`].
    Picard,
    /// One linear solve per step with a = vⁿ (semi-implicit): a linearisation
    /// error O(Δt), the order of backward Euler itself; the cheap choice for the
    /// small steps of explicit FSI coupling (Δt ~ 1e-4 s).
    Linearised,
}

/// Time discretisation of ρ ∂v/∂t in (3.10) ([`FluidSolver::step`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TimeScheme {
    /// ρ (v^{n+1} − vⁿ)/Δt: first order, L-stable; damps oscillations by
    /// ≈ (ωΔt)²/2 per step (the Schäfer–Turek 2D-2 table in `docs/NUMERICS.md`).
    #[default]
    BackwardEuler,
    /// Variable-step BDF2, ω = Δt_n/Δt_{n−1}:
    /// ρ (α₀ v^{n+1} − (1 + ω) vⁿ + ω²/(1 + ω) v^{n−1})/Δt_n, α₀ = (1 + 2ω)/(1 + ω),
    /// second order for any step sequence (zero-stable for ω < 1 + √2); the first
    /// step after a new initial condition ([`FluidSolver::set_velocity`],
    /// [`FluidSolver::solve_steady`]) is backward Euler. With
    /// [`Nonlinear::Linearised`] the advection velocity is the extrapolation
    /// (1 + ω) vⁿ − ω v^{n−1}, second order too (a = vⁿ would be first).
    Bdf2,
}

/// The step before the last for BDF2: v^{n−1} (m/s, interleaved) and
/// Δt_{n−1} (s), the length of the step that led from it to vⁿ.
#[derive(Debug, Clone, PartialEq)]
pub struct StepHistory {
    /// v^{n−1} (m/s), interleaved like [`FluidSolver::velocity`].
    pub velocity: Vec<f64>,
    /// Δt_{n−1} (s).
    pub dt: f64,
}

/// Numerical parameters of the fluid solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FluidNumerics {
    /// Penalty parameter λ (Pa·s) of p = −λ∇·v. The velocity error is O(p/λ),
    /// the element divergence ∇·v = −p/λ (measured: Poiseuille error ≈ 23 μ/λ
    /// of u_max, cavity divergence ∝ 1/λ). The round-off of the LU grows like
    /// ε λ/μ: at λ = 1e7 ρUL (λ/μ = 1e9) the Picard change stalls near 5e-7, so
    /// λ ≈ 1e5–1e6 × max(μ, ρUL) is the useful range for tolerances ≤ 1e-7.
    pub penalty: f64,
    /// Petrov–Galerkin (SUPG) weighting of advection.
    pub supg: bool,
    /// Picard tolerance on ‖v^{k+1} − v^k‖∞ / ‖v^{k+1}‖∞.
    pub tolerance: f64,
    /// Picard iteration cap.
    pub max_iterations: usize,
    /// Picard iteration or one linearised solve per step.
    pub nonlinear: Nonlinear,
    /// Reuse the last LU factorisation as long as defect correction
    /// x ← x + F⁻¹(b − A x) with the new matrix A contracts (rate < 1/2, ≤ 8
    /// sweeps, to 1e-2 × tolerance); refactorise otherwise. Pays when the
    /// matrix changes slowly (small Δt): a sweep is a matvec and two triangular
    /// solves instead of a numeric factorisation.
    pub reuse_factorisation: bool,
    /// Backward Euler or BDF2 in time.
    pub time_scheme: TimeScheme,
}

impl FluidNumerics {
    /// λ = 1e6 × max(μ, ρ U L), SUPG on, tolerance 1e-8, 100 iterations, for a
    /// flow of speed scale U (m/s) and length scale L (m); backward Euler.
    pub fn for_flow(props: FluidProperties, speed: f64, length: f64) -> Self {
        Self {
            penalty: 1e6 * props.viscosity.max(props.density * speed.abs() * length),
            supg: true,
            tolerance: 1e-8,
            max_iterations: 100,
            nonlinear: Nonlinear::Picard,
            reuse_factorisation: false,
            time_scheme: TimeScheme::BackwardEuler,
        }
    }
}

/// What one solve did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveReport {
    /// Picard iterations (each one assembly + one LU).
    pub iterations: usize,
    /// Final relative change ‖v^{k+1} − v^k‖∞ / ‖v^{k+1}‖∞.
    pub change: f64,
    /// Wall time in assembly (s).
    pub assembly_seconds: f64,
    /// Wall time in numeric LU factorisation and solve (s).
    pub solve_seconds: f64,
}

/// Per-element coefficients of the generalised momentum equation (see the module doc,
/// "Porous, variable-density media"). Each vector is either empty (the term is absent:
/// the fluid's own density and viscosity, a = v, no drag, ∇·v = 0, no element force)
/// or holds one value per element.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ElementTerms {
    /// Inertia density ρ_e (kg/m³) of ρ_e (∂v/∂t + (a·∇)v); > 0.
    pub density: Vec<f64>,
    /// Viscosity μ_e (Pa s) of the viscous term; > 0.
    pub viscosity: Vec<f64>,
    /// Advection factor s_e (1): the advection velocity is a = s_e v; > 0.
    pub advection_factor: Vec<f64>,
    /// Linear drag coefficient D_e (N s/m⁴): the force −D_e v; ≥ 0.
    pub drag: Vec<f64>,
    /// Prescribed dilatation (1/s): the penalty enforces ∇·v → this value.
    pub dilatation: Vec<f64>,
    /// Force density f_e (N/m³), constant over the element.
    pub force: Vec<[f64; 2]>,
}

impl ElementTerms {
    /// True when no term is set (the plain equations).
    pub fn is_empty(&self) -> bool {
        self.density.is_empty()
            && self.viscosity.is_empty()
            && self.advection_factor.is_empty()
            && self.drag.is_empty()
            && self.dilatation.is_empty()
            && self.force.is_empty()
    }

    /// Checks each vector is empty or `n` long and its values are in range.
    fn validate(&self, n: usize) -> Result<(), FluidError> {
        type Check = fn(f64) -> bool;
        let positive: Check = |v| v.is_finite() && v > 0.0;
        let non_negative: Check = |v| v.is_finite() && v >= 0.0;
        let finite: Check = f64::is_finite;
        let scalars: [(&'static str, &Vec<f64>, Check, &'static str); 5] = [
            ("density", &self.density, positive, "must be finite and > 0"),
            (
                "viscosity",
                &self.viscosity,
                positive,
                "must be finite and > 0",
            ),
            (
                "advection factor",
                &self.advection_factor,
                positive,
                "must be finite and > 0",
            ),
            ("drag", &self.drag, non_negative, "must be finite and >= 0"),
            ("dilatation", &self.dilatation, finite, "must be finite"),
        ];
        for (name, v, ok, reason) in scalars {
            if !v.is_empty() && v.len() != n {
                return Err(FluidError::Mesh(format!(
                    "element {name}: {} values for {n} elements",
                    v.len()
                )));
            }
            if let Some(e) = v.iter().position(|&x| !ok(x)) {
                return Err(FluidError::Mesh(format!(
                    "element {name} = {} at element {e}: {reason}",
                    v[e]
                )));
            }
        }
        if !self.force.is_empty() && self.force.len() != n {
            return Err(FluidError::Mesh(format!(
                "element force: {} values for {n} elements",
                self.force.len()
            )));
        }
        if let Some(e) = self
            .force
            .iter()
            .position(|f| !(f[0].is_finite() && f[1].is_finite()))
        {
            return Err(FluidError::Mesh(format!(
                "element force = {:?} at element {e}: must be finite",
                self.force[e]
            )));
        }
        Ok(())
    }
}

/// Gauss abscissa 1/√3 of the 2 × 2 rule.
const G: f64 = 0.577_350_269_189_625_8;
/// Reference coordinates of the four element nodes (counter-clockwise).
const CORNERS: [[f64; 2]; 4] = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
/// The 2 × 2 Gauss points (also the heat solve's, [`heat`]).
pub(crate) const GAUSS: [[f64; 2]; 4] = [[-G, -G], [G, -G], [G, G], [-G, G]];

/// Bilinear shape functions and their x, y derivatives on a rectangle of sides
/// (hx, hy) at reference point (ξ, η): N_a = (1 + ξ_a ξ)(1 + η_a η)/4.
pub(crate) fn shape(xi: f64, eta: f64, hx: f64, hy: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let mut n = [0.0; 4];
    let mut dx = [0.0; 4];
    let mut dy = [0.0; 4];
    for (a, [xa, ya]) in CORNERS.iter().enumerate() {
        n[a] = 0.25 * (1.0 + xa * xi) * (1.0 + ya * eta);
        dx[a] = 0.25 * xa * (1.0 + ya * eta) * 2.0 / hx;
        dy[a] = 0.25 * ya * (1.0 + xa * xi) * 2.0 / hy;
    }
    (n, dx, dy)
}

/// Brooks–Hughes SUPG parameter τ (s) for advection velocity `a` (m/s) on an
/// element with centre shape-function gradients (dx, dy); `dt` limits it to
/// Δt/2 in transient steps.
fn supg_tau(a: [f64; 2], dx: &[f64; 4], dy: &[f64; 4], rho: f64, mu: f64, dt: Option<f64>) -> f64 {
    let speed = (a[0] * a[0] + a[1] * a[1]).sqrt();
    let sum: f64 = (0..4).map(|k| (a[0] * dx[k] + a[1] * dy[k]).abs()).sum();
    if speed <= 0.0 || sum <= 0.0 {
        return 0.0;
    }
    let h = 2.0 * speed / sum;
    let pe = rho * speed * h / (2.0 * mu);
    // ξ(Pe) = coth Pe − 1/Pe; its series Pe/3 − Pe³/45 below 1e-3 avoids cancellation.
    let xi = if pe < 1e-3 {
        pe / 3.0 - pe * pe * pe / 45.0
    } else {
        1.0 / pe.tanh() - 1.0 / pe
    };
    let tau = xi * h / (2.0 * speed);
    match dt {
        Some(dt) => tau.min(0.5 * dt),
        None => tau,
    }
}

/// The Eulerian fluid: mesh, state, boundary conditions and the sparse system.
/// Clone is a deep copy (the LU workspaces are fresh buffers).
#[derive(Debug, Clone)]
pub struct FluidSolver {
    mesh: NodeMesh,
    props: FluidProperties,
    numerics: FluidNumerics,
    walls: WallConditions,
    /// Prescribed value of each dof, None where free.
    dirichlet: Vec<Option<f64>>,
    /// Nodal velocities (m/s), interleaved `[vx0, vy0, vx1, …]`.
    velocity: Vec<f64>,
    /// Body-force density f (N/m³) per node, interpolated with the shape
    /// functions: f^FSI (3.21), Boussinesq buoyancy, a driving pressure gradient.
    pub body_force: Vec<[f64; 2]>,
    /// Point load F (N per metre of depth) per node, added to the nodal
    /// equations unweighted: Σ_k F_k is exactly the total force the fluid
    /// receives (the action–reaction check of (3.19)–(3.21)). Loads on
    /// Dirichlet dofs are taken by the wall.
    pub nodal_load: Vec<[f64; 2]>,
    /// Dense block B (row-major over `system.block_dofs()`) added to the
    /// matrix: the IEFGM implicit/rigid coupling terms (see
    /// [`FluidSolver::set_augmentation`]).
    block: Vec<f64>,
    /// Per-element coefficients (empty: the plain equations).
    terms: ElementTerms,
    /// Speed floor (m/s) of the Picard change measure (0: purely relative).
    change_floor: f64,
    system: QuadSystem,
    rhs: Vec<f64>,
    /// The old-time velocity of the inertia term: vⁿ (backward Euler, or BDF2's
    /// first step), BDF2's v̂ = ((1 + ω) vⁿ − ω²/(1 + ω) v^{n−1})/α₀ otherwise.
    previous: Vec<f64>,
    /// BDF2 only: v^{n−1} and Δt_{n−1}; `None` before the first step.
    history: Option<StepHistory>,
    time: f64,
}

fn check_positive(name: &'static str, value: f64, unit: &'static str) -> Result<(), FluidError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(FluidError::InvalidParameter {
            name,
            value,
            unit,
            reason: "must be finite and > 0",
        })
    }
}

impl FluidSolver {
    /// A fluid at rest on `mesh` with the given walls; builds the sparse pattern
    /// and the symbolic LU once.
    pub fn new(
        mesh: NodeMesh,
        props: FluidProperties,
        numerics: FluidNumerics,
        walls: WallConditions,
    ) -> Result<Self, FluidError> {
        check_positive("density", props.density, "kg/m3")?;
        check_positive("viscosity", props.viscosity, "Pa s")?;
        check_positive("penalty", numerics.penalty, "Pa s")?;
        check_positive("tolerance", numerics.tolerance, "1")?;
        if numerics.penalty < props.viscosity {
            return Err(FluidError::InvalidParameter {
                name: "penalty",
                value: numerics.penalty,
                unit: "Pa s",
                reason: "must be at least the viscosity (typically 1e6-1e8 times it)",
            });
        }
        if numerics.max_iterations == 0 {
            return Err(FluidError::InvalidParameter {
                name: "max_iterations",
                value: 0.0,
                unit: "1",
                reason: "must be at least 1",
            });
        }
        let system = QuadSystem::new(&mesh)?;
        let n = system.len();
        let mut solver = Self {
            body_force: vec![[0.0; 2]; mesh.n_nodes()],
            nodal_load: vec![[0.0; 2]; mesh.n_nodes()],
            block: Vec::new(),
            terms: ElementTerms::default(),
            change_floor: 0.0,
            mesh,
            props,
            numerics,
            walls,
            dirichlet: vec![None; n],
            velocity: vec![0.0; n],
            system,
            rhs: vec![0.0; n],
            previous: vec![0.0; n],
            history: None,
            time: 0.0,
        };
        solver.apply_walls()?;
        Ok(solver)
    }

    /// The node mesh.
    pub fn mesh(&self) -> &NodeMesh {
        &self.mesh
    }

    /// Fluid properties.
    pub fn properties(&self) -> FluidProperties {
        self.props
    }

    /// Numerical parameters.
    pub fn numerics(&self) -> FluidNumerics {
        self.numerics
    }

    /// Current time (s), advanced by [`FluidSolver::step`].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Sets the time (s) (state restore).
    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    /// Adds a dense block to the momentum system, (A + B) v^{n+1} = b, from
    /// the next solve on: `matrix` is row-major `dofs.len()²` (N s/m² per
    /// metre of depth, the units of A), `dofs` sorted and unique. The IEFGM
    /// coupling pulls the solid's inertia, stiffness or rigidity penalty back
    /// to the fluid nodes with it (Φᵀ(M̃/Δt + Δt K_t)Φ). The sparse pattern
    /// becomes the union of the Q4 pattern and the block; it and the symbolic
    /// LU are rebuilt only when `dofs` changes. Rows of Dirichlet dofs are
    /// ignored (the wall takes them), Dirichlet columns move to the
    /// right-hand side. An empty `dofs` removes the block.
    pub fn set_augmentation(&mut self, dofs: &[usize], matrix: &[f64]) -> Result<(), FluidError> {
        if matrix.len() != dofs.len() * dofs.len() {
            return Err(FluidError::Mesh(format!(
                "augmentation: {} values for a {} x {} block",
                matrix.len(),
                dofs.len(),
                dofs.len()
            )));
        }
        if let Some(k) = matrix.iter().position(|v| !v.is_finite()) {
            return Err(self.node_error("augmentation block", dofs[k / dofs.len()]));
        }
        self.system.set_dense_block(&self.mesh, dofs)?;
        self.block.clear();
        self.block.extend_from_slice(matrix);
        Ok(())
    }

    /// Dofs of the current augmentation block (sorted; empty when none).
    pub fn augmentation_dofs(&self) -> &[usize] {
        self.system.block_dofs()
    }

    /// Sets the per-element coefficients used from the next solve on (see
    /// [`ElementTerms`]); each vector empty or one value per element, in range.
    /// On error the previous terms stay.
    pub fn set_element_terms(&mut self, terms: ElementTerms) -> Result<(), FluidError> {
        terms.validate(self.mesh.n_elements())?;
        self.terms = terms;
        Ok(())
    }

    /// Measures the Picard change as ‖v^{k+1} − v^k‖∞ / max(‖v^{k+1}‖∞, `floor`)
    /// (floor in m/s, finite, ≥ 0; 0 by default: purely relative). A floor at the
    /// smallest speed that matters stops a fluid almost at rest (round-off
    /// velocities, whose relative change is O(1)) from failing to converge.
    pub fn set_change_floor(&mut self, floor: f64) -> Result<(), FluidError> {
        if !(floor.is_finite() && floor >= 0.0) {
            return Err(FluidError::InvalidParameter {
                name: "change floor",
                value: floor,
                unit: "m/s",
                reason: "must be finite and >= 0",
            });
        }
        self.change_floor = floor;
        Ok(())
    }

    /// The per-element coefficients.
    pub fn element_terms(&self) -> &ElementTerms {
        &self.terms
    }

    /// Takes the per-element coefficients out (leaving none), to refill their
    /// buffers without reallocating.
    pub fn take_element_terms(&mut self) -> ElementTerms {
        std::mem::take(&mut self.terms)
    }

    /// Whether a step would provably leave the fluid at rest: every velocity,
    /// force, load, element force and dilatation and prescribed wall value is
    /// zero and there is no augmentation (the solution of the linear system is
    /// then v = 0).
    pub fn is_quiescent(&self) -> bool {
        self.velocity.iter().all(|&v| v == 0.0)
            && self.body_force.iter().all(|f| f[0] == 0.0 && f[1] == 0.0)
            && self.nodal_load.iter().all(|f| f[0] == 0.0 && f[1] == 0.0)
            && self.terms.force.iter().all(|f| f[0] == 0.0 && f[1] == 0.0)
            && self.terms.dilatation.iter().all(|&d| d == 0.0)
            && self.block.is_empty()
            && self.dirichlet.iter().all(|g| g.is_none_or(|g| g == 0.0))
    }

    /// The wall conditions.
    pub fn walls(&self) -> &WallConditions {
        &self.walls
    }

    /// Replaces the condition on one wall (takes effect at the next solve; the
    /// current velocity is set to the new Dirichlet values).
    pub fn set_wall(&mut self, wall: Wall, bc: WallBc) -> Result<(), FluidError> {
        let old = std::mem::replace(self.walls.get_mut(wall), bc);
        if let Err(e) = self.apply_walls() {
            *self.walls.get_mut(wall) = old;
            self.apply_walls()?;
            return Err(e);
        }
        Ok(())
    }

    /// Nodal velocities (m/s), interleaved `[vx0, vy0, vx1, vy1, …]`.
    pub fn velocity(&self) -> &[f64] {
        &self.velocity
    }

    /// Velocity (m/s) of node `k`.
    pub fn node_velocity(&self, k: usize) -> [f64; 2] {
        [self.velocity[2 * k], self.velocity[2 * k + 1]]
    }

    /// Sets all nodal velocities (interleaved, m/s); Dirichlet dofs keep their
    /// prescribed values.
    pub fn set_velocity(&mut self, v: &[f64]) -> Result<(), FluidError> {
        if v.len() != self.velocity.len() {
            return Err(FluidError::Mesh(format!(
                "set_velocity: {} values for {} dofs",
                v.len(),
                self.velocity.len()
            )));
        }
        self.check_finite("initial velocity", v)?;
        self.velocity.copy_from_slice(v);
        self.impose_dirichlet();
        self.history = None;
        Ok(())
    }

    /// BDF2's v^{n−1} and Δt_{n−1} (`None` with backward Euler, before the first
    /// step and after a new initial condition): part of the dynamic state.
    pub fn history(&self) -> Option<&StepHistory> {
        self.history.as_ref()
    }

    /// Sets BDF2's v^{n−1} and Δt_{n−1} (state restore, after
    /// [`FluidSolver::set_velocity`], which clears them); `None` makes the next
    /// step backward Euler. Ignored by backward Euler.
    pub fn set_history(&mut self, history: Option<StepHistory>) -> Result<(), FluidError> {
        if let Some(h) = &history {
            if h.velocity.len() != self.velocity.len() {
                return Err(FluidError::Mesh(format!(
                    "set_history: {} values for {} dofs",
                    h.velocity.len(),
                    self.velocity.len()
                )));
            }
            self.check_finite("previous-step velocity", &h.velocity)?;
            check_positive("previous step", h.dt, "s")?;
        }
        self.history = history;
        Ok(())
    }

    /// Fills [`FluidSolver::body_force`] from `f(node, [x, y], [vx, vy]) → f`
    /// (N/m³): the hook for f^FSI, gravity differences and Boussinesq buoyancy.
    pub fn set_body_force_with(
        &mut self,
        mut f: impl FnMut(usize, [f64; 2], [f64; 2]) -> [f64; 2],
    ) {
        for k in 0..self.mesh.n_nodes() {
            let xy = self.mesh.node_xy(k);
            let v = self.node_velocity(k);
            self.body_force[k] = f(k, xy, v);
        }
    }

    /// Velocity (m/s) interpolated at (x, y) (m), clamped to the domain.
    pub fn velocity_at(&self, x: f64, y: f64) -> [f64; 2] {
        let locate = |c: &[f64], v: f64| -> (usize, f64) {
            let n = c.len() - 1;
            let i = c.partition_point(|&p| p <= v).clamp(1, n) - 1;
            let s = ((v - c[i]) / (c[i + 1] - c[i])).clamp(0.0, 1.0);
            (i, s)
        };
        let (i, s) = locate(self.mesh.xs(), x);
        let (j, t) = locate(self.mesh.ys(), y);
        let e = j * self.mesh.nx() + i;
        let (n, _, _) = shape(2.0 * s - 1.0, 2.0 * t - 1.0, 1.0, 1.0);
        let nodes = self.mesh.element_nodes(e);
        let mut out = [0.0; 2];
        for a in 0..4 {
            for c in 0..2 {
                out[c] += n[a] * self.velocity[2 * nodes[a] + c];
            }
        }
        out
    }

    /// Divergence ∇·v (1/s) at the centre of element `e`.
    pub fn element_divergence(&self, e: usize) -> f64 {
        let (_, _, hx, hy) = self.mesh.element_box(e);
        let (_, dx, dy) = shape(0.0, 0.0, hx, hy);
        let nodes = self.mesh.element_nodes(e);
        (0..4)
            .map(|a| dx[a] * self.velocity[2 * nodes[a]] + dy[a] * self.velocity[2 * nodes[a] + 1])
            .sum()
    }

    /// Element pressures p_e = −λ ((∇·v)(centre) − s_e′) (Pa), s_e′ the prescribed
    /// dilatation ([`ElementTerms::dilatation`], 0 when absent), relative to the
    /// level set by the boundary tractions.
    pub fn element_pressure(&self) -> Vec<f64> {
        (0..self.mesh.n_elements())
            .map(|e| {
                let source = self.terms.dilatation.get(e).copied().unwrap_or(0.0);
                -self.numerics.penalty * (self.element_divergence(e) - source)
            })
            .collect()
    }

    /// Σ_e |∫_e ∇·v dA| (m²/s): the net volume flux out of the elements, summed
    /// in absolute value. ∇·v is linear on a rectangle, so ∫_e ∇·v = A_e ∇·v(centre)
    /// exactly, and the penalty makes this O(1/λ).
    pub fn divergence_flux_l1(&self) -> f64 {
        (0..self.mesh.n_elements())
            .map(|e| {
                let (_, _, hx, hy) = self.mesh.element_box(e);
                (hx * hy * self.element_divergence(e)).abs()
            })
            .sum()
    }

    /// One step of length `dt` (s) by [`FluidNumerics::time_scheme`]: v^{n+1}
    /// from vⁿ (and v^{n−1} for BDF2). On error the velocity and the history stay.
    pub fn step(&mut self, dt: f64) -> Result<SolveReport, FluidError> {
        check_positive("dt", dt, "s")?;
        let report = self.solve(Some(dt))?;
        self.time += dt;
        Ok(report)
    }

    /// The steady solution (no ∂v/∂t term), by Picard iteration from the current
    /// velocity.
    pub fn solve_steady(&mut self) -> Result<SolveReport, FluidError> {
        let report = self.solve(None)?;
        self.history = None;
        Ok(report)
    }

    /// Sets `previous`, the old-time velocity of the inertia term, for a step of
    /// `dt` (None: steady) and returns α₀, the coefficient of ρ v^{n+1}/Δt.
    /// BDF2 with a history ([`TimeScheme::Bdf2`]): previous = v̂ with
    /// α₀ (v^{n+1} − v̂) = α₀ v^{n+1} − (1 + ω) vⁿ + ω²/(1 + ω) v^{n−1}, and the
    /// velocity (the Picard start and the linearised advection velocity) becomes
    /// the extrapolation (1 + ω) vⁿ − ω v^{n−1}. A step longer than (1 + √2) Δt_{n−1}
    /// (where variable-step BDF2 stops being zero-stable) restarts with backward
    /// Euler. Otherwise previous = vⁿ and α₀ = 1.
    fn prepare_inertia(&mut self, dt: Option<f64>) -> f64 {
        self.previous.copy_from_slice(&self.velocity);
        let (Some(dt), TimeScheme::Bdf2, Some(h)) =
            (dt, self.numerics.time_scheme, self.history.as_ref())
        else {
            return 1.0;
        };
        let w = dt / h.dt;
        if w >= 1.0 + std::f64::consts::SQRT_2 {
            return 1.0;
        }
        let alpha0 = (1.0 + 2.0 * w) / (1.0 + w);
        let (c1, c2) = ((1.0 + w) / alpha0, w * w / ((1.0 + w) * alpha0));
        for ((p, v), old) in self
            .previous
            .iter_mut()
            .zip(self.velocity.iter_mut())
            .zip(&h.velocity)
        {
            let now = *v;
            *p = c1 * now - c2 * old;
            *v = (1.0 + w) * now - w * old;
        }
        self.impose_dirichlet();
        alpha0
    }

    fn node_error(&self, what: &'static str, dof: usize) -> FluidError {
        let node = dof / 2;
        let [x, y] = self.mesh.node_xy(node);
        FluidError::NonFinite {
            what,
            node,
            component: dof % 2,
            x,
            y,
        }
    }

    fn check_finite(&self, what: &'static str, v: &[f64]) -> Result<(), FluidError> {
        match v.iter().position(|x| !x.is_finite()) {
            Some(dof) => Err(self.node_error(what, dof)),
            None => Ok(()),
        }
    }

    /// Recomputes the Dirichlet values from the wall conditions (left/right win
    /// at corners) and imposes them on the current velocity.
    fn apply_walls(&mut self) -> Result<(), FluidError> {
        let mut dirichlet = vec![None; self.velocity.len()];
        for wall in Wall::ALL {
            let nodes = self.mesh.wall_nodes(wall);
            // Normal component index and coordinate along the wall.
            let (normal, along): (usize, &[f64]) = match wall {
                Wall::Bottom | Wall::Top => (1, self.mesh.xs()),
                Wall::Left | Wall::Right => (0, self.mesh.ys()),
            };
            let bc = self.walls.get(wall);
            if let WallBc::Nodal(values) = bc {
                if values.len() != nodes.len() {
                    return Err(FluidError::Boundary {
                        wall,
                        reason: format!(
                            "{} nodal values for {} wall nodes",
                            values.len(),
                            nodes.len()
                        ),
                    });
                }
            }
            for (m, &k) in nodes.iter().enumerate() {
                let value: [Option<f64>; 2] = match bc {
                    WallBc::NoSlip => [Some(0.0), Some(0.0)],
                    WallBc::Velocity(v) => [Some(v[0]), Some(v[1])],
                    WallBc::Parabolic { v_max } => {
                        let (a, b) = (along[0], along[along.len() - 1]);
                        let s = (along[m] - a) / (b - a);
                        let mut v = [Some(0.0), Some(0.0)];
                        v[normal] = Some(4.0 * v_max * s * (1.0 - s));
                        v
                    }
                    WallBc::Nodal(values) => [Some(values[m][0]), Some(values[m][1])],
                    WallBc::Slip => {
                        let mut v = [None, None];
                        v[normal] = Some(0.0);
                        v
                    }
                    WallBc::ParallelFlow => {
                        let mut v = [None, None];
                        v[1 - normal] = Some(0.0);
                        v
                    }
                    WallBc::TractionFree => [None, None],
                };
                for c in 0..2 {
                    if let Some(g) = value[c] {
                        if !g.is_finite() {
                            return Err(FluidError::Boundary {
                                wall,
                                reason: format!(
                                    "non-finite velocity {g} at wall node {m} (node {k})"
                                ),
                            });
                        }
                        dirichlet[2 * k + c] = Some(g);
                    }
                }
            }
        }
        self.dirichlet = dirichlet;
        self.impose_dirichlet();
        Ok(())
    }

    fn impose_dirichlet(&mut self) {
        for (v, g) in self.velocity.iter_mut().zip(&self.dirichlet) {
            if let Some(g) = g {
                *v = *g;
            }
        }
    }

    /// Picard iteration: assemble with a = v^k, solve for v^{k+1}, until the
    /// relative change is below the tolerance.
    fn solve(&mut self, dt: Option<f64>) -> Result<SolveReport, FluidError> {
        if dt.is_none() {
            // Without inertia the operator annihilates rigid translations unless
            // some dof of each component is prescribed (a rigid rotation is then
            // excluded too: two fixed dofs on a wall line stop it). LU with
            // pivoting would return finite garbage, so refuse here.
            for (c, axis) in ["x", "y"].into_iter().enumerate() {
                if !self
                    .dirichlet
                    .iter()
                    .skip(c)
                    .step_by(2)
                    .any(Option::is_some)
                {
                    return Err(FluidError::SingularMatrix {
                        reason: format!(
                            "steady solve with no prescribed {axis}-velocity on any wall: \
                             a rigid translation along {axis} is undetermined"
                        ),
                    });
                }
            }
        }
        let mut forces = Vec::with_capacity(2 * self.body_force.len());
        for f in &self.body_force {
            forces.extend_from_slice(f);
        }
        self.check_finite("body force", &forces)?;
        forces.clear();
        for f in &self.nodal_load {
            forces.extend_from_slice(f);
        }
        self.check_finite("nodal load", &forces)?;
        let saved = self.velocity.clone();
        let alpha0 = self.prepare_inertia(dt);
        let mut change = f64::INFINITY;
        let (mut assembly_seconds, mut solve_seconds) = (0.0, 0.0);
        let linearised = self.numerics.nonlinear == Nonlinear::Linearised;
        let cap = if linearised {
            1
        } else {
            self.numerics.max_iterations
        };
        for iteration in 1..=cap {
            let t0 = std::time::Instant::now();
            self.assemble(dt, alpha0);
            assembly_seconds += t0.elapsed().as_secs_f64();
            if let Some(k) = self.system.values.iter().position(|x| !x.is_finite()) {
                // Column of entry k: the first column whose end lies beyond k.
                let (cp, _) = self.system.pattern();
                let col = cp.partition_point(|&p| p <= k) - 1;
                self.velocity.copy_from_slice(&saved);
                return Err(self.node_error("matrix entry", col));
            }
            if let Err(e) = self.check_finite("right-hand side", &self.rhs) {
                self.velocity.copy_from_slice(&saved);
                return Err(e);
            }
            let mut x = std::mem::take(&mut self.rhs);
            let t0 = std::time::Instant::now();
            let solved = self.linear_solve(&mut x);
            solve_seconds += t0.elapsed().as_secs_f64();
            if let Err(e) = solved {
                self.rhs = x;
                self.velocity.copy_from_slice(&saved);
                return Err(e);
            }
            if let Some(dof) = x.iter().position(|v| !v.is_finite()) {
                let [px, py] = self.mesh.node_xy(dof / 2);
                self.rhs = x;
                self.velocity.copy_from_slice(&saved);
                return Err(FluidError::SingularMatrix {
                    reason: format!(
                        "numerically singular: non-finite solution at node {} (x = {px} m, y = {py} m), \
                         component {}, Picard iteration {iteration}",
                        dof / 2,
                        dof % 2
                    ),
                });
            }
            let (mut dmax, mut vmax) = (0.0f64, 0.0f64);
            for (new, old) in x.iter().zip(&self.velocity) {
                dmax = dmax.max((new - old).abs());
                vmax = vmax.max(new.abs());
            }
            let vmax = vmax.max(self.change_floor);
            change = if vmax > 0.0 { dmax / vmax } else { 0.0 };
            self.velocity.copy_from_slice(&x);
            self.rhs = x;
            if linearised || change <= self.numerics.tolerance {
                if let (Some(dt), TimeScheme::Bdf2) = (dt, self.numerics.time_scheme) {
                    self.history = Some(StepHistory {
                        velocity: saved,
                        dt,
                    });
                }
                return Ok(SolveReport {
                    iterations: iteration,
                    change,
                    assembly_seconds,
                    solve_seconds,
                });
            }
        }
        let time = dt.map_or(f64::NAN, |dt| self.time + dt);
        self.velocity.copy_from_slice(&saved);
        Err(FluidError::NotConverged {
            time,
            iterations: self.numerics.max_iterations,
            change,
            tolerance: self.numerics.tolerance,
        })
    }

    /// Solves A x = b (b given in `x`, overwritten): defect correction with the
    /// stored factorisation when allowed and contracting, else a fresh LU.
    fn linear_solve(&mut self, x: &mut [f64]) -> Result<(), FluidError> {
        if self.numerics.reuse_factorisation && self.system.is_factored() {
            let b = x.to_vec();
            let mut guess = self.velocity.clone();
            let mut r = vec![0.0; b.len()];
            let target = 1e-2 * self.numerics.tolerance;
            let mut last = f64::INFINITY;
            for _sweep in 0..8 {
                self.system.residual(&guess, &b, &mut r);
                self.system.solve_factored(&mut r)?;
                let (mut dmax, mut xmax) = (0.0f64, 0.0f64);
                for (g, d) in guess.iter_mut().zip(&r) {
                    *g += d;
                    dmax = dmax.max(d.abs());
                    xmax = xmax.max(g.abs());
                }
                if !dmax.is_finite() || dmax > 0.5 * last {
                    break;
                }
                if dmax <= target * xmax.max(f64::MIN_POSITIVE) {
                    x.copy_from_slice(&guess);
                    return Ok(());
                }
                last = dmax;
            }
            x.copy_from_slice(&b);
        }
        self.system.factorize_and_solve(x)
    }

    /// Assembles the linearised system (3.10) with the Picard advection velocity
    /// a = current `velocity` and the old-time velocity `previous`, the inertia
    /// ρ α₀/Δt (α₀ from [`Self::prepare_inertia`]).
    fn assemble(&mut self, dt: Option<f64>, alpha0: f64) {
        self.system.values.fill(0.0);
        self.rhs.fill(0.0);
        for e in 0..self.mesh.n_elements() {
            let fields = self.element_fields(e);
            let (ke, fe) = element_system(&fields, self.numerics, dt, alpha0);
            self.scatter_element(e, &ke, &fe);
        }
        self.scatter_block();
        self.impose_dirichlet_rows();
    }

    /// Coefficients and nodal fields of element `e` in (3.10) (module doc,
    /// "Porous, variable-density media").
    fn element_fields(&self, e: usize) -> ElementFields {
        let FluidProperties {
            density: rho,
            viscosity: mu,
        } = self.props;
        let terms = &self.terms;
        let nodes = self.mesh.element_nodes(e);
        let (_, _, hx, hy) = self.mesh.element_box(e);
        let mut advection: [[f64; 2]; 4] = std::array::from_fn(|a| {
            let k = nodes[a];
            [self.velocity[2 * k], self.velocity[2 * k + 1]]
        });
        if let Some(&s) = terms.advection_factor.get(e) {
            // a = s_e v (the interstitial velocity u/g_l of a mushy zone).
            for v in &mut advection {
                v[0] *= s;
                v[1] *= s;
            }
        }
        ElementFields {
            hx,
            hy,
            rho: terms.density.get(e).copied().unwrap_or(rho),
            mu: terms.viscosity.get(e).copied().unwrap_or(mu),
            drag: terms.drag.get(e).copied(),
            dilatation: terms.dilatation.get(e).copied(),
            force: terms.force.get(e).copied(),
            advection,
            previous: std::array::from_fn(|a| {
                [self.previous[2 * nodes[a]], self.previous[2 * nodes[a] + 1]]
            }),
            body_force: std::array::from_fn(|a| self.body_force[nodes[a]]),
        }
    }

    /// Scatters an element system into the global one with symmetric
    /// elimination of the Dirichlet dofs (their columns move to the right-hand side).
    fn scatter_element(&mut self, e: usize, ke: &ElementMatrix, fe: &[f64; ELEMENT_DOFS]) {
        let nodes = self.mesh.element_nodes(e);
        let dofs: [usize; ELEMENT_DOFS] = std::array::from_fn(|r| 2 * nodes[r / 2] + r % 2);
        let base = 64 * e;
        for r in 0..ELEMENT_DOFS {
            let row = dofs[r];
            if self.dirichlet[row].is_some() {
                continue;
            }
            self.rhs[row] += fe[r];
            for s in 0..ELEMENT_DOFS {
                match self.dirichlet[dofs[s]] {
                    Some(g) => self.rhs[row] -= ke[r][s] * g,
                    None => self.system.values[self.system.scatter[base + 8 * s + r]] += ke[r][s],
                }
            }
        }
    }

    /// Adds the augmentation block B over the footprint dofs (the IEFGM
    /// coupling, PHYSICS.md (3.17)–(3.21)), with the same Dirichlet elimination.
    fn scatter_block(&mut self) {
        let dofs = self.system.block_dofs().to_vec();
        let nb = dofs.len();
        for (a, &row) in dofs.iter().enumerate() {
            if self.dirichlet[row].is_some() {
                continue;
            }
            for (b, &col) in dofs.iter().enumerate() {
                let v = self.block[a * nb + b];
                match self.dirichlet[col] {
                    Some(g) => self.rhs[row] -= v * g,
                    None => self.system.values[self.system.block_pos[a * nb + b]] += v,
                }
            }
        }
    }

    /// Dirichlet rows (unit diagonal, the prescribed value on the right-hand
    /// side) and the nodal loads (the IEFGM interaction force (3.21)) on the others.
    fn impose_dirichlet_rows(&mut self) {
        for (dof, g) in self.dirichlet.iter().enumerate() {
            match g {
                Some(g) => {
                    self.system.values[self.system.diag[dof]] = 1.0;
                    self.rhs[dof] = *g;
                }
                None => self.rhs[dof] += self.nodal_load[dof / 2][dof % 2],
            }
        }
    }
}

/// Element matrix of the 8 velocity dofs (row-major, dof 2a + c).
type ElementMatrix = [[f64; ELEMENT_DOFS]; ELEMENT_DOFS];

/// Coefficients and nodal fields of one Q4 element in the linearised (3.10).
struct ElementFields {
    /// Element sides (m).
    hx: f64,
    hy: f64,
    /// Density ρ_e (kg/m³) and viscosity μ_e (Pa s).
    rho: f64,
    mu: f64,
    /// Darcy drag D_e (N s/m⁴), prescribed dilatation (1/s), force density
    /// (N/m³), when set.
    drag: Option<f64>,
    dilatation: Option<f64>,
    force: Option<[f64; 2]>,
    /// Advection velocity a = s_e v at the nodes (m/s).
    advection: [[f64; 2]; 4],
    /// Old-time velocity at the nodes (m/s): vⁿ, or BDF2's v̂.
    previous: [[f64; 2]; 4],
    /// Body force at the nodes (N/m³).
    body_force: [[f64; 2]; 4],
}

/// The element system (K_e, f_e) of (3.10)–(3.11): the Petrov–Galerkin terms
/// at 2 × 2 Gauss points, then the penalty at the centre.
fn element_system(
    f: &ElementFields,
    numerics: FluidNumerics,
    dt: Option<f64>,
    alpha0: f64,
) -> (ElementMatrix, [f64; ELEMENT_DOFS]) {
    let mut ke = [[0.0f64; ELEMENT_DOFS]; ELEMENT_DOFS];
    let mut fe = [0.0f64; ELEMENT_DOFS];
    let (nc, dxc, dyc) = shape(0.0, 0.0, f.hx, f.hy);
    let tau = if numerics.supg {
        element_tau(f, &nc, &dxc, &dyc, dt)
    } else {
        0.0
    };
    // α₀ = 1 (backward Euler) gives exactly 1/Δt.
    add_galerkin_terms(f, tau, dt.map_or(0.0, |dt| alpha0 / dt), &mut ke, &mut fe);
    add_penalty(f, numerics.penalty, [dxc, dyc], &mut ke, &mut fe);
    (ke, fe)
}

/// (3.11) SUPG τ at the element centre (shape functions `nc`, derivatives
/// `dxc`, `dyc` there), limited by the drag relaxation time ρ_e/D_e.
fn element_tau(
    f: &ElementFields,
    nc: &[f64; 4],
    dxc: &[f64; 4],
    dyc: &[f64; 4],
    dt: Option<f64>,
) -> f64 {
    let ac = [0, 1].map(|c| (0..4).map(|a| nc[a] * f.advection[a][c]).sum::<f64>());
    let tau = supg_tau(ac, dxc, dyc, f.rho, f.mu, dt);
    match f.drag {
        // Reaction limit: τ ≤ ρ_e/D_e, the drag relaxation time.
        Some(d) if d > 0.0 => tau.min(f.rho / d),
        _ => tau,
    }
}

/// (3.10) inertia, advection (Petrov–Galerkin weighted with `tau`), drag,
/// viscosity and force at the 2 × 2 Gauss points; `inv_dt` α₀/Δt (0 steady),
/// `f.previous` the matching old-time velocity ([`FluidSolver::prepare_inertia`]).
fn add_galerkin_terms(
    f: &ElementFields,
    tau: f64,
    inv_dt: f64,
    ke: &mut ElementMatrix,
    fe: &mut [f64; ELEMENT_DOFS],
) {
    let (rho, mu) = (f.rho, f.mu);
    let w = 0.25 * f.hx * f.hy;
    for &[xi, eta] in &GAUSS {
        let (n, dx, dy) = shape(xi, eta, f.hx, f.hy);
        let mut adv = [0.0; 2];
        let mut fg = [0.0; 2];
        let mut vold = [0.0; 2];
        for a in 0..4 {
            for c in 0..2 {
                adv[c] += n[a] * f.advection[a][c];
                fg[c] += n[a] * f.body_force[a][c];
                vold[c] += n[a] * f.previous[a][c];
            }
        }
        if let Some(force) = f.force {
            fg[0] += force[0];
            fg[1] += force[1];
        }
        let a_grad: [f64; 4] = std::array::from_fn(|b| adv[0] * dx[b] + adv[1] * dy[b]);
        let weight: [f64; 4] = std::array::from_fn(|a| n[a] + tau * a_grad[a]);
        let grads = [dx, dy];
        for a in 0..4 {
            for c in 0..2 {
                // (3.10) right-hand side: W_a (ρ α₀ v̂/Δt + f), v̂ = vⁿ for backward Euler.
                fe[2 * a + c] += weight[a] * (rho * inv_dt * vold[c] + fg[c]) * w;
            }
            for b in 0..4 {
                // (3.10) inertia and advection, Petrov–Galerkin weighted.
                let mut conv = weight[a] * rho * (inv_dt * n[b] + a_grad[b]) * w;
                if let Some(d) = f.drag {
                    // Darcy drag D_e v, weighted like the inertia.
                    conv += weight[a] * d * n[b] * w;
                }
                // (3.10) viscous: μ ∇N_a·∇N_b δ_cd + μ ∂_d N_a ∂_c N_b.
                let lap = mu * (dx[a] * dx[b] + dy[a] * dy[b]) * w;
                for c in 0..2 {
                    ke[2 * a + c][2 * b + c] += conv + lap;
                    for d in 0..2 {
                        ke[2 * a + c][2 * b + d] += mu * grads[d][a] * grads[c][b] * w;
                    }
                }
            }
        }
    }
}

/// (3.10)–(3.11) penalty term λ (∇·N_a)(∇·N_b), one-point rule (weight = area,
/// `grads` the centre derivatives), and a prescribed dilatation λ (∇·N_a) s_e′
/// on the right-hand side.
fn add_penalty(
    f: &ElementFields,
    lambda: f64,
    grads: [[f64; 4]; 2],
    ke: &mut ElementMatrix,
    fe: &mut [f64; ELEMENT_DOFS],
) {
    let area = f.hx * f.hy;
    for a in 0..4 {
        for b in 0..4 {
            for c in 0..2 {
                for d in 0..2 {
                    ke[2 * a + c][2 * b + d] += lambda * grads[c][a] * grads[d][b] * area;
                }
            }
        }
    }
    if let Some(s) = f.dilatation {
        for a in 0..4 {
            for c in 0..2 {
                fe[2 * a + c] += lambda * grads[c][a] * s * area;
            }
        }
    }
}
