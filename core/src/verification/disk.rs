//! Rigid-disk sedimentation studies (PHYSICS.md part B "Verification
//! references", thesis ch. III Table 3.1): the coupled run, and the reference
//! ODEs it is compared with.
//!
//! * [`drag_ode`]: dv/dt = (1 − ρf/ρs) g − (2ρf C_D/(πρs d)) v² (PHYSICS.md),
//!   with C_D constant or White's C_D = 1 + 10 Re^(−2/3), Re = ρf v d/μ,
//!   integrated by classical RK4;
//! * [`faxen_settling_velocity`]: creeping flow, a cylinder midway between two
//!   plane walls (Faxén 1946, the wall-corrected Stokes drag on a cylinder);
//! * [`run_disk`]: the IEFGM run of a rigid disk in a closed box, sampled
//!   velocity history.

use crate::bifilm::efg::{Disk, EfgOptions, SolidShape};
use crate::bifilm::iefgm::refinement::FollowingPatch;
use crate::bifilm::iefgm::{
    CouplingMode, CouplingScheme, IefgmError, IefgmSetup, IefgmSimulation, IefgmStepReport,
};
use crate::bifilm::solid::{ElasticSolid, Material, MaterialModel};
use crate::flow::{FluidError, FluidNumerics, FluidProperties, Nonlinear, WallConditions};
use crate::numerics::node_mesh::NodeMesh;
use std::f64::consts::PI;

/// Drag law of the reference ODE.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DragLaw {
    /// Constant drag coefficient.
    Constant(f64),
    /// White (1991) for a cylinder: C_D ≈ 1 + 10 Re^(−2/3).
    White,
}

impl DragLaw {
    /// C_D at Reynolds number `re` (White: capped at Re ≥ 1e-6 to stay finite).
    pub fn coefficient(self, re: f64) -> f64 {
        match self {
            DragLaw::Constant(c) => c,
            DragLaw::White => 1.0 + 10.0 * re.max(1e-6).powf(-2.0 / 3.0),
        }
    }
}

/// Settling parameters of a disk (cylinder of diameter d per unit depth).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settling {
    /// Fluid density ρf (kg/m³).
    pub rho_f: f64,
    /// Fluid viscosity μ (Pa s).
    pub mu: f64,
    /// Solid density ρs (kg/m³).
    pub rho_s: f64,
    /// Diameter d (m).
    pub diameter: f64,
    /// |g| (m/s²).
    pub gravity: f64,
}

impl Settling {
    /// Table 3.1: ρf 8800, μ 2e-3, ρs 12000, d 2 mm, g 9.81.
    pub const TABLE_3_1: Settling = Settling {
        rho_f: 8800.0,
        mu: 2e-3,
        rho_s: 12000.0,
        diameter: 2e-3,
        gravity: 9.81,
    };

    /// Terminal velocity (m/s) for drag law `law`: the root of
    /// (ρs − ρf) g π d²/4 = ½ ρf C_D(Re) v² d, by fixed-point iteration on C_D.
    pub fn terminal_velocity(&self, law: DragLaw) -> f64 {
        let mut v = 0.1;
        for _ in 0..200 {
            let re = self.rho_f * v * self.diameter / self.mu;
            let cd = law.coefficient(re);
            let next = ((self.rho_s - self.rho_f) * self.gravity * PI * self.diameter
                / (2.0 * self.rho_f * cd))
                .sqrt();
            if (next - v).abs() < 1e-14 {
                return next;
            }
            v = 0.5 * (v + next);
        }
        v
    }
}

/// RK4 solution from v(0) = 0 of
///   (ρs + C_a ρf) dv/dt = (ρs − ρf) g − (2ρf C_D/(π d)) v²,
/// sampled at `times` (s, increasing); v > 0 downward (m/s). C_a = 0 is the
/// PHYSICS.md ODE; C_a = 1 adds the potential-flow added mass of a cylinder
/// (the transient then is slower, the terminal velocity the same).
pub fn drag_ode(s: &Settling, law: DragLaw, added_mass: f64, times: &[f64]) -> Vec<f64> {
    let rhs = |v: f64| {
        let re = s.rho_f * v.abs() * s.diameter / s.mu;
        ((s.rho_s - s.rho_f) * s.gravity
            - 2.0 * s.rho_f * law.coefficient(re) / (PI * s.diameter) * v * v.abs())
            / (s.rho_s + added_mass * s.rho_f)
    };
    let (mut t, mut v) = (0.0, 0.0);
    let h: f64 = 1e-5;
    let mut out = Vec::with_capacity(times.len());
    for &target in times {
        while t < target - 1e-15 {
            let dt = h.min(target - t);
            let k1 = rhs(v);
            let k2 = rhs(v + 0.5 * dt * k1);
            let k3 = rhs(v + 0.5 * dt * k2);
            let k4 = rhs(v + dt * k3);
            v += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            t += dt;
        }
        out.push(v);
    }
    out
}

/// Faxén's wall-corrected Stokes settling velocity (m/s) of a cylinder of
/// diameter d midway between plane walls a distance `width` apart, k = d/width:
///   F = 4πμU / (ln(1/k) − 0.9157 + 1.7244 k² − 1.7302 k⁴ + 2.4056 k⁶ − 4.5913 k⁸)
/// per unit length (Faxén 1946; Happel & Brenner 1965 §7-5), balanced
/// against (ρs − ρf) g π d²/4.
pub fn faxen_settling_velocity(s: &Settling, width: f64) -> f64 {
    let k = s.diameter / width;
    let denom = (1.0 / k).ln() - 0.9157 + 1.7244 * k.powi(2) - 1.7302 * k.powi(4)
        + 2.4056 * k.powi(6)
        - 4.5913 * k.powi(8);
    let weight = (s.rho_s - s.rho_f) * s.gravity * PI * s.diameter * s.diameter / 4.0;
    weight * denom / (4.0 * PI * s.mu)
}

/// Potential-flow added-mass coefficient C_a (added mass C_a ρf πR² per unit
/// length) of a cylinder of radius `radius` at `centre` in the closed box
/// [0, W] × [0, H] (`domain` = [W, H]), moving along y, to first order in the
/// wall interaction (method of images: a doublet's image in a plane wall is
/// its mirror doublet, Milne-Thomson, Theoretical Hydrodynamics):
///
///   C_a = 1 + 2k,   k = −v_i/V,   v_i = V R² Σ σ (Δy² − Δx²)/r⁴,
///
/// the velocity the image doublets induce at the centre: a y-doublet reflects
/// with the same sign in the side walls and the opposite sign in the end
/// walls, so the images sit at (2nW ± x₀, 2mH + y₀) with σ = +1 and
/// (2nW ± x₀, 2mH − y₀) with σ = −1. The sum is taken column by column
/// (each column's alternating doublets decay like 1/m³, the column sums
/// exponentially in n once 2nW exceeds H: 40 columns serve H ≤ 20 W; the
/// Table 3.1 box converges to 1e-9 with 10). Checks: a single wall at distance h gives
/// C_a = 1 + R²/(2h²), a concentric circular wall of radius b gives
/// 1 + 2R²/b², the first term of the exact (b² + R²)/(b² − R²). The neglected
/// terms (images of the reflected doublet, the non-uniformity of the image
/// flow over the body) are O((R/L)⁴), L the distance to the nearest wall.
pub fn added_mass_in_box(radius: f64, centre: [f64; 2], domain: [f64; 2]) -> f64 {
    let ([x0, y0], [w, h]) = (centre, domain);
    let (columns, rows) = (40i64, 1000i64);
    let mut v = 0.0;
    for n in -columns..=columns {
        for sx in [1.0, -1.0] {
            let dx = 2.0 * n as f64 * w + sx * x0 - x0;
            for m in -rows..=rows {
                for (sy, sigma) in [(1.0, 1.0), (-1.0, -1.0)] {
                    let dy = 2.0 * m as f64 * h + sy * y0 - y0;
                    let r2 = dx * dx + dy * dy;
                    if r2 == 0.0 {
                        continue; // the body itself
                    }
                    v += sigma * (dy * dy - dx * dx) / (r2 * r2);
                }
            }
        }
    }
    1.0 - 2.0 * radius * radius * v
}

/// Initial acceleration from rest (m/s², downward) of a cylinder released in
/// a fluid at rest, with added-mass coefficient `c_a`: the weight balanced by
/// the inertia of the body and of the potential flow it starts,
/// a₀ = (ρs − ρf) g / (ρs + C_a ρf) (drag and history forces vanish at t = 0).
pub fn initial_acceleration(s: &Settling, c_a: f64) -> f64 {
    (s.rho_s - s.rho_f) * s.gravity / (s.rho_s + c_a * s.rho_f)
}

/// A rigid-disk run in a closed box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiskCase {
    /// Fluid and solid data.
    pub settling: Settling,
    /// Box width × height (m).
    pub domain: [f64; 2],
    /// Q4 elements nx × ny.
    pub elements: [usize; 2],
    /// Initial disk centre (m).
    pub centre: [f64; 2],
    /// Particle rings of the disk ([`Disk::rings`]).
    pub rings: usize,
    /// Coupling scheme.
    pub scheme: CouplingScheme,
    /// Largest step (s).
    pub max_step: f64,
    /// Safety factor.
    pub safety: f64,
    /// MLS support over the fluid nodes.
    pub fluid_support: f64,
    /// Local refinement following the disk: levels over `elements` (0: none), the
    /// patch 2 base cells beyond the disk ([`crate::bifilm::iefgm::refinement`]).
    pub refinement_levels: u32,
}

impl DiskCase {
    /// Table 3.1: 10 × 20 mm, 41 × 81 Q4, disk d = 2 mm at (5, 15) mm (7 rings,
    /// 169 particles), implicit, Δt ≤ 1 ms.
    pub fn table_3_1() -> Self {
        Self {
            settling: Settling::TABLE_3_1,
            domain: [0.01, 0.02],
            elements: [41, 81],
            centre: [0.005, 0.015],
            rings: 7,
            scheme: CouplingScheme::Implicit,
            max_step: 1e-3,
            safety: 0.5,
            fluid_support: 2.0,
            refinement_levels: 0,
        }
    }

    /// The IEFGM setup of this case (rigid mode).
    pub fn setup(&self) -> Result<IefgmSetup, IefgmError> {
        let s = &self.settling;
        let props = FluidProperties {
            density: s.rho_f,
            viscosity: s.mu,
        };
        let v_t = s.terminal_velocity(DragLaw::White);
        let mut numerics = FluidNumerics::for_flow(props, v_t, s.diameter);
        numerics.nonlinear = Nonlinear::Linearised;
        let solid = ElasticSolid::new(
            &Disk {
                centre: self.centre,
                diameter: s.diameter,
                rings: self.rings,
            },
            &EfgOptions::default(),
            // The material is unused in rigid mode.
            Material {
                model: MaterialModel::NeoHooke,
                youngs_modulus: 1e5,
                poisson: 0.3,
            },
        )?;
        let base = NodeMesh::uniform(
            self.domain[0],
            self.domain[1],
            self.elements[0],
            self.elements[1],
        )
        .map_err(FluidError::from)?;
        let refinement = if self.refinement_levels > 0 {
            let (lo, hi) = Disk {
                centre: self.centre,
                diameter: s.diameter,
                rings: self.rings,
            }
            .bounding_box();
            Some(FollowingPatch::around(
                base.clone(),
                self.refinement_levels,
                2.0,
                lo,
                hi,
            )?)
        } else {
            None
        };
        Ok(IefgmSetup {
            fluid_mesh: refinement.as_ref().map_or(base, FollowingPatch::mesh),
            fluid: props,
            fluid_numerics: numerics,
            walls: WallConditions::closed(),
            solid,
            solid_density: s.rho_s,
            mode: CouplingMode::Rigid,
            scheme: self.scheme,
            gravity: [0.0, -s.gravity],
            max_step: self.max_step,
            safety: self.safety,
            fluid_support: self.fluid_support,
            thermal: None,
            refinement,
            ring: None,
        })
    }
}

/// What a disk run produced.
#[derive(Debug, Clone, PartialEq)]
pub struct DiskRun {
    /// Sample times (s).
    pub times: Vec<f64>,
    /// Downward centroid velocity at the samples (m/s).
    pub velocity: Vec<f64>,
    /// Centroid height at the samples (m).
    pub height: Vec<f64>,
    /// Internal steps.
    pub steps: u64,
    /// Largest action–reaction residual.
    pub max_residual: f64,
    /// Largest non-rigid fraction of the interpolated velocity.
    pub max_non_rigid: f64,
    /// Wall time (s) of the run, and of its fluid assembly / LU parts.
    pub wall: f64,
    /// Fluid assembly seconds.
    pub assembly: f64,
    /// Fluid LU (factorisation + solve) seconds.
    pub lu: f64,
    /// Fluid dofs.
    pub dofs: usize,
    /// Largest Reynolds number.
    pub max_reynolds: f64,
}

/// Runs `case` to `t_end` (s), sampling every `sample` s.
pub fn run_disk(case: &DiskCase, t_end: f64, sample: f64) -> Result<DiskRun, IefgmError> {
    let start = std::time::Instant::now();
    let mut sim = IefgmSimulation::new(case.setup()?)?;
    let mut run = DiskRun {
        times: Vec::new(),
        velocity: Vec::new(),
        height: Vec::new(),
        steps: 0,
        max_residual: 0.0,
        max_non_rigid: 0.0,
        wall: 0.0,
        assembly: 0.0,
        lu: 0.0,
        dofs: sim.fluid().velocity().len(),
        max_reynolds: 0.0,
    };
    let n = (t_end / sample).round() as usize;
    for k in 1..=n {
        let target = k as f64 * sample;
        while target - sim.time() > 1e-12 * target {
            let remaining = target - sim.time();
            let steps = (remaining / sim.stable_step() * (1.0 - 1e-9))
                .ceil()
                .max(1.0);
            let r: IefgmStepReport = sim.step(remaining / steps)?;
            run.steps += 1;
            run.max_residual = run.max_residual.max(r.action_reaction_residual);
            run.max_non_rigid = run.max_non_rigid.max(r.non_rigid);
            if let Some(f) = r.fluid {
                run.assembly += f.assembly_seconds;
                run.lu += f.solve_seconds;
            }
        }
        let d = sim.diagnostics();
        run.times.push(sim.time());
        run.velocity.push(-d.velocity[1]);
        run.height.push(d.centroid[1]);
        run.max_reynolds = run.max_reynolds.max(d.reynolds);
    }
    run.wall = start.elapsed().as_secs_f64();
    Ok(run)
}

/// Least-squares fit of v(t) = v_t tanh(t/τ) to a history (the constant-C_D
/// solution shape): returns (v_t, τ, RMS residual). τ by golden-section search
/// on a log scale, v_t linear given τ.
pub fn fit_tanh(times: &[f64], v: &[f64]) -> (f64, f64, f64) {
    let solve = |tau: f64| {
        let (mut num, mut den) = (0.0, 0.0);
        for (t, vi) in times.iter().zip(v) {
            let g = (t / tau).tanh();
            num += g * vi;
            den += g * g;
        }
        let vt = if den > 0.0 { num / den } else { 0.0 };
        let res: f64 = times
            .iter()
            .zip(v)
            .map(|(t, vi)| (vi - vt * (t / tau).tanh()).powi(2))
            .sum();
        (vt, res)
    };
    let t_max = times.iter().cloned().fold(0.0, f64::max).max(1e-12);
    let (mut a, mut b) = ((1e-3 * t_max).ln(), (1e3 * t_max).ln());
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..200 {
        let c = b - phi * (b - a);
        let d = a + phi * (b - a);
        if solve(c.exp()).1 < solve(d.exp()).1 {
            b = d;
        } else {
            a = c;
        }
    }
    let tau = (0.5 * (a + b)).exp();
    let (vt, res) = solve(tau);
    (vt, tau, (res / times.len().max(1) as f64).sqrt())
}
