//! The differentially heated square cavity of de Vahl Davis (1983), the
//! natural-convection benchmark of PHYSICS.md part A "Verification references":
//! side L, left wall hot, right wall cold, top and bottom insulated, no slip,
//! Pr = 0.71, Ra = g β_T ΔT L³/(ν α); solved in unit scales, so velocities come out in
//! α/L and Nu is the hot wall's heat flow ([`crate::flow::heat::HeatSolver::wall_heat_flow`]).
//! [`solve_cavity`] on a [`CavitySetup`] gives a [`CavityResult`] for [`reference_for`].
//!
//! References: G. de Vahl Davis (1983), "Natural convection of air in a square cavity: a
//! bench mark numerical solution", Int. J. Numer. Meth. Fluids 3, 249–264 (tables
//! restated by e.g. cardinal.cels.anl.gov/vv/square_cavity_natural_convection.html;
//! stated accurate to better than 1 % at Ra = 1e6, ≈ 0.1 % at 1e3): [`DE_VAHL_DAVIS`].
//! P. Le Quéré (1991), "Accurate solutions to the square thermally driven cavity at high
//! Rayleigh number", Computers & Fluids 20, 29–41 (pseudo-spectral): [`LE_QUERE_1E6`].
//! Scales and continuation: `docs/NUMERICS.md`, "Natural-convection cavity".

use crate::flow::convection::{Buoyancy, ConvectionError, CouplingNumerics, NaturalConvection};
use crate::flow::heat::{HeatNumerics, HeatSolver, ThermalBc, ThermalProperties, ThermalWalls};
use crate::flow::{
    FluidError, FluidNumerics, FluidProperties, FluidSolver, Nonlinear, Wall, WallConditions,
};
use crate::numerics::node_mesh::{Grading, NodeMesh};

/// Published values for one Rayleigh number (velocities in α/L, positions in L).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CavityReference {
    /// Rayleigh number.
    pub rayleigh: f64,
    /// Average Nusselt number of the hot wall.
    pub nusselt: f64,
    /// Maximum horizontal velocity on the vertical mid-line x = L/2.
    pub u_max: f64,
    /// Its height y/L.
    pub y_u_max: f64,
    /// Maximum vertical velocity on the horizontal mid-line y = L/2.
    pub v_max: f64,
    /// Its abscissa x/L.
    pub x_v_max: f64,
    /// Where the numbers come from.
    pub source: &'static str,
}

/// de Vahl Davis (1983) benchmark solution, Ra = 1e3, 1e4, 1e5, 1e6.
pub const DE_VAHL_DAVIS: [CavityReference; 4] = [
    CavityReference {
        rayleigh: 1e3,
        nusselt: 1.118,
        u_max: 3.649,
        y_u_max: 0.813,
        v_max: 3.697,
        x_v_max: 0.178,
        source: "de Vahl Davis 1983",
    },
    CavityReference {
        rayleigh: 1e4,
        nusselt: 2.243,
        u_max: 16.178,
        y_u_max: 0.823,
        v_max: 19.617,
        x_v_max: 0.119,
        source: "de Vahl Davis 1983",
    },
    CavityReference {
        rayleigh: 1e5,
        nusselt: 4.519,
        u_max: 34.73,
        y_u_max: 0.855,
        v_max: 68.59,
        x_v_max: 0.066,
        source: "de Vahl Davis 1983",
    },
    CavityReference {
        rayleigh: 1e6,
        nusselt: 8.800,
        u_max: 64.63,
        y_u_max: 0.850,
        v_max: 219.36,
        x_v_max: 0.0379,
        source: "de Vahl Davis 1983",
    },
];

/// Le Quéré (1991) pseudo-spectral solution at Ra = 1e6.
pub const LE_QUERE_1E6: CavityReference = CavityReference {
    rayleigh: 1e6,
    nusselt: 8.8252,
    u_max: 64.8344,
    y_u_max: 0.8504,
    v_max: 220.6618,
    x_v_max: 0.0379,
    source: "Le Quere 1991",
};

/// The reference a run at `rayleigh` is judged against: de Vahl Davis for
/// 1e3–1e5, Le Quéré for 1e6 (de Vahl Davis's own 1 % bound there).
pub fn reference_for(rayleigh: f64) -> Option<CavityReference> {
    if (rayleigh - 1e6).abs() < 1e-6 * rayleigh {
        return Some(LE_QUERE_1E6);
    }
    DE_VAHL_DAVIS
        .iter()
        .copied()
        .find(|r| (r.rayleigh - rayleigh).abs() < 1e-6 * rayleigh)
}

/// One cavity run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CavitySetup {
    /// Rayleigh number g β ΔT L³/(ν α).
    pub rayleigh: f64,
    /// Prandtl number ν/α.
    pub prandtl: f64,
    /// Elements per side (even, so the mid-lines are node lines).
    pub elements: usize,
    /// tanh clustering β of [`Grading::BothEnds`] on both axes (0: uniform).
    pub grading: f64,
    /// Penalty λ = factor × ρ U L with U = max(1, 0.25 √Ra) α/L the velocity scale.
    pub penalty_factor: f64,
    /// Coupling tolerance.
    pub tolerance: f64,
}

impl CavitySetup {
    /// Pr = 0.71, penalty factor 1e5, tolerance 1e-6 (just above the LU
    /// round-off floor of the per-iteration velocity change on the finest
    /// meshes at Ra = 1e6, and still tight enough to fix the benchmark
    /// quantities far below their reference tolerances).
    pub fn new(rayleigh: f64, elements: usize, grading: f64) -> Self {
        Self {
            rayleigh,
            prandtl: 0.71,
            elements,
            grading,
            penalty_factor: 1e5,
            tolerance: 1e-6,
        }
    }
}

/// The measured benchmark quantities of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CavityResult {
    /// The setup.
    pub setup: CavitySetup,
    /// Hot-wall average Nusselt number (consistent FE flux).
    pub nusselt_hot: f64,
    /// Cold-wall average Nusselt number (heat leaving, positive).
    pub nusselt_cold: f64,
    /// u_max (α/L) on x = L/2 and its height (L).
    pub u_max: f64,
    /// Height of u_max (L).
    pub y_u_max: f64,
    /// v_max (α/L) on y = L/2 and its abscissa (L).
    pub v_max: f64,
    /// Abscissa of v_max (L).
    pub x_v_max: f64,
    /// Coupling iterations.
    pub iterations: usize,
    /// Wall time of the solve (s), set-up included.
    pub seconds: f64,
}

/// The extremum of nodal values `v` on increasing abscissae `s`, refined by the
/// parabola through the largest node and its two neighbours.
fn peak(s: &[f64], v: &[f64]) -> (f64, f64) {
    let (mut k, mut best) = (0, f64::NEG_INFINITY);
    for (i, &x) in v.iter().enumerate() {
        if x > best {
            best = x;
            k = i;
        }
    }
    if k == 0 || k + 1 >= v.len() {
        return (s[k], v[k]);
    }
    let (x0, x1, x2) = (s[k - 1], s[k], s[k + 1]);
    let (y0, y1, y2) = (v[k - 1], v[k], v[k + 1]);
    // Newton form y = y0 + d1 (x − x0) + d2 (x − x0)(x − x1).
    let d1 = (y1 - y0) / (x1 - x0);
    let d2 = ((y2 - y1) / (x2 - x1) - d1) / (x2 - x0);
    if d2 >= 0.0 {
        return (x1, y1);
    }
    let xm = 0.5 * (x0 + x1 - d1 / d2);
    (xm, y0 + d1 * (xm - x0) + d2 * (xm - x0) * (xm - x1))
}

/// Velocity scale U = max(1, 0.25 √Ra) α/L (v_max ≈ 0.22 √Ra α/L at Ra = 1e6).
fn velocity_scale(rayleigh: f64) -> f64 {
    (0.25 * rayleigh.sqrt()).max(1.0)
}

/// Builds the cavity at rest with T = T_ref and the conduction walls.
pub fn build_cavity(setup: &CavitySetup) -> Result<NaturalConvection, ConvectionError> {
    let n = setup.elements;
    if n < 2 || !n.is_multiple_of(2) {
        return Err(ConvectionError::InvalidParameter {
            name: "elements",
            value: n as f64,
            unit: "1",
            reason: "must be even and >= 2 (the mid-lines must be node lines)",
        });
    }
    for (name, value) in [("rayleigh", setup.rayleigh), ("prandtl", setup.prandtl)] {
        if !(value.is_finite() && value > 0.0) {
            return Err(ConvectionError::InvalidParameter {
                name,
                value,
                unit: "1",
                reason: "must be finite and > 0",
            });
        }
    }
    let grading = Grading::BothEnds {
        beta: setup.grading,
    };
    let mesh = NodeMesh::graded(1.0, 1.0, n, n, grading, grading).map_err(FluidError::from)?;
    let fluid_props = FluidProperties {
        density: 1.0,
        viscosity: setup.prandtl,
    };
    let speed = velocity_scale(setup.rayleigh);
    let fluid_numerics = FluidNumerics {
        penalty: setup.penalty_factor * fluid_props.density * speed,
        supg: true,
        tolerance: setup.tolerance,
        max_iterations: 1,
        nonlinear: Nonlinear::Linearised,
        reuse_factorisation: false,
        time_scheme: crate::flow::TimeScheme::BackwardEuler,
    };
    let fluid = FluidSolver::new(
        mesh.clone(),
        fluid_props,
        fluid_numerics,
        WallConditions::closed(),
    )?;
    let walls = ThermalWalls {
        left: ThermalBc::Temperature(1.0),
        right: ThermalBc::Temperature(0.0),
        ..ThermalWalls::insulated()
    };
    let thermal = ThermalProperties {
        density: 1.0,
        specific_heat: 1.0,
        conductivity: 1.0,
    };
    let heat = HeatSolver::new(mesh, thermal, HeatNumerics { supg: true }, walls, 0.5)?;
    let buoyancy = Buoyancy {
        expansion: 1.0,
        reference_temperature: 0.5,
        gravity: [0.0, -setup.rayleigh * setup.prandtl],
    };
    NaturalConvection::new(
        fluid,
        heat,
        buoyancy,
        CouplingNumerics {
            tolerance: setup.tolerance,
            max_iterations: 500,
            relaxation: 1.0,
            anderson_depth: 8,
            pseudo_time_step: None,
        },
    )
}

/// Measures Nu, u_max, v_max of a solved cavity.
pub fn measure(
    model: &NaturalConvection,
    setup: CavitySetup,
    iterations: usize,
    seconds: f64,
) -> CavityResult {
    let mesh = model.fluid.mesh();
    let mid = setup.elements / 2;
    let ys = mesh.ys().to_vec();
    let xs = mesh.xs().to_vec();
    let u: Vec<f64> = (0..ys.len())
        .map(|j| model.fluid.node_velocity(mesh.node(mid, j))[0])
        .collect();
    let v: Vec<f64> = (0..xs.len())
        .map(|i| model.fluid.node_velocity(mesh.node(i, mid))[1])
        .collect();
    let (y_u_max, u_max) = peak(&ys, &u);
    let (x_v_max, v_max) = peak(&xs, &v);
    CavityResult {
        setup,
        nusselt_hot: model.heat.wall_heat_flow(Wall::Left),
        nusselt_cold: -model.heat.wall_heat_flow(Wall::Right),
        u_max,
        y_u_max,
        v_max,
        x_v_max,
        iterations,
        seconds,
    }
}

/// Builds and solves the cavity to steady state and measures it. Above
/// Ra = 1e4 the steady solve is continued from the solution at Ra/10 (a
/// continuation in gravity on the same mesh), which the plain alternation
/// needs to converge from rest; the iterations and the time include the whole
/// continuation.
pub fn solve_cavity(setup: &CavitySetup) -> Result<CavityResult, ConvectionError> {
    let t0 = std::time::Instant::now();
    let mut model = build_cavity(setup)?;
    let mut stages = vec![setup.rayleigh];
    while stages.last().is_some_and(|&ra| ra > 1.5e4) {
        let next = stages.last().map_or(1e4, |&ra| ra / 10f64.sqrt());
        stages.push(next);
    }
    stages.reverse();
    let mut iterations = 0;
    for ra in stages {
        let mut b = model.buoyancy();
        b.gravity = [0.0, -ra * setup.prandtl];
        model.set_buoyancy(b)?;
        // Above Ra ≈ 2e5 the alternation diverges on fine meshes even from the
        // solution at Ra/√10: damp it by pseudo-time steps of half the transit
        // time L/U.
        let mut numerics = model.numerics();
        numerics.pseudo_time_step = (ra > 2e5).then(|| 0.5 / velocity_scale(ra));
        model.set_numerics(numerics)?;
        iterations += model.solve_steady()?.iterations;
    }
    Ok(measure(
        &model,
        *setup,
        iterations,
        t0.elapsed().as_secs_f64(),
    ))
}
