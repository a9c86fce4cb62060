//! Nodal temperature on the fluid's Q4 node mesh: the energy equation of the thermally
//! convecting fluid (PHYSICS.md part B, (3.4) "+ Boussinesq with thermal convection";
//! part A (2.3) with g_l = 1, no latent heat), `ρ c (∂T/∂t + v·∇T) = ∇·(κ ∇T) + s`,
//! T bilinear on the same [`NodeMesh`] as the velocity.
//!
//! SUPG-weighted Galerkin (as the momentum equation of [`super`]), backward Euler or
//! steady ([`HeatSolver::solve_steady`]), one sparse LU per solve; the wall heat flow
//! ([`HeatSolver::wall_heat_flow`]) is the variationally consistent residual flux, so
//! steady wall flows balance to round-off. [`HeatSolver`], [`ThermalProperties`], walls
//! [`ThermalBc`].
//!
//! Weak form and why: `docs/NUMERICS.md`, "Fluid heat equation".

use thiserror::Error;

use super::sparse::ScalarSystem;
// The Q4 shape functions and the 2 × 2 Gauss rule are the fluid's.
use super::{shape, FluidError, NodeMesh, Wall, Walls, GAUSS};

/// Failure of the heat solver, naming what failed and where.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum HeatError {
    /// A property or numerical parameter is out of range.
    #[error("heat parameter {name} = {value} {unit}: {reason}")]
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
    #[error("thermal boundary condition on the {wall:?} wall: {reason}")]
    Boundary {
        /// The wall.
        wall: Wall,
        /// What is wrong.
        reason: String,
    },
    /// A field given to the solver has the wrong length.
    #[error("{what}: {got} values for {expected} nodes")]
    Size {
        /// Which field.
        what: &'static str,
        /// Values given.
        got: usize,
        /// Values expected.
        expected: usize,
    },
    /// A NaN or infinity appeared.
    #[error("non-finite {what} at node {node} (x = {x} m, y = {y} m)")]
    NonFinite {
        /// Which quantity (temperature, velocity, source, matrix, …).
        what: &'static str,
        /// Node number.
        node: usize,
        /// Node position (m).
        x: f64,
        /// Node position (m).
        y: f64,
    },
    /// The LU factorisation failed or the problem is undetermined.
    #[error("singular heat matrix: {reason}")]
    SingularMatrix {
        /// Where and why.
        reason: String,
    },
}

/// Thermal properties of the fluid (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThermalProperties {
    /// Density ρ (kg/m³).
    pub density: f64,
    /// Specific heat c (J/(kg K)).
    pub specific_heat: f64,
    /// Thermal conductivity κ (W/(m K)).
    pub conductivity: f64,
}

impl ThermalProperties {
    /// Thermal diffusivity κ/(ρc) (m²/s).
    pub fn diffusivity(&self) -> f64 {
        self.conductivity / (self.density * self.specific_heat)
    }
}

/// Thermal condition on one wall.
#[derive(Debug, Clone, PartialEq)]
pub enum ThermalBc {
    /// T = value (K) on the whole wall.
    Temperature(f64),
    /// One temperature (K) per wall node, in increasing coordinate along the wall.
    NodalTemperature(Vec<f64>),
    /// Zero flux (the natural condition).
    Insulated,
    /// Prescribed heat flux into the fluid q̄ (W/m²).
    HeatFlux(f64),
    /// Heat flux into the fluid h (T∞ − T).
    Convective {
        /// Heat-transfer coefficient h (W/(m² K)), ≥ 0.
        h: f64,
        /// Ambient temperature T∞ (K).
        ambient: f64,
    },
}

impl ThermalBc {
    fn is_fixed(&self) -> bool {
        matches!(
            self,
            ThermalBc::Temperature(_) | ThermalBc::NodalTemperature(_)
        )
    }
}

/// Thermal conditions of the four walls.
pub type ThermalWalls = Walls<ThermalBc>;

impl ThermalWalls {
    /// Every wall insulated.
    pub fn insulated() -> Self {
        Self::all(ThermalBc::Insulated)
    }
}

/// Numerical parameters of the heat solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeatNumerics {
    /// Petrov–Galerkin (SUPG) weighting of advection.
    pub supg: bool,
}

impl Default for HeatNumerics {
    fn default() -> Self {
        Self { supg: true }
    }
}

/// What one heat solve did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeatReport {
    /// Largest |T^{new} − T^{old}| (K).
    pub change: f64,
    /// Wall time in assembly (s).
    pub assembly_seconds: f64,
    /// Wall time in the LU factorisation and solve (s).
    pub solve_seconds: f64,
}

/// Brooks–Hughes τ (s) for advection velocity `a` (m/s), volumetric heat
/// capacity `rho_c` (J/(m³ K)) and conductivity `k` (W/(m K)), from the centre
/// shape-function gradients; limited by Δt/2 in transient steps.
fn supg_tau(a: [f64; 2], dx: &[f64; 4], dy: &[f64; 4], rho_c: f64, k: f64, dt: Option<f64>) -> f64 {
    let speed = a[0].hypot(a[1]);
    let sum: f64 = (0..4).map(|b| (a[0] * dx[b] + a[1] * dy[b]).abs()).sum();
    if speed <= 0.0 || sum <= 0.0 {
        return 0.0;
    }
    let h = 2.0 * speed / sum;
    let pe = rho_c * speed * h / (2.0 * k);
    // ξ(Pe) = coth Pe − 1/Pe; series Pe/3 − Pe³/45 below 1e-3 (cancellation).
    let xi = if pe < 1e-3 {
        pe / 3.0 - pe * pe * pe / 45.0
    } else {
        1.0 / pe.tanh() - 1.0 / pe
    };
    let tau = xi * h / (2.0 * speed);
    dt.map_or(tau, |dt| tau.min(0.5 * dt))
}

/// The shared sparse system's failure as a heat error, the reason text kept.
fn system_error(e: FluidError) -> HeatError {
    match e {
        FluidError::SingularMatrix { reason } => HeatError::SingularMatrix { reason },
        other => HeatError::SingularMatrix {
            reason: other.to_string(),
        },
    }
}

fn check_positive(name: &'static str, value: f64, unit: &'static str) -> Result<(), HeatError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(HeatError::InvalidParameter {
            name,
            value,
            unit,
            reason: "must be finite and > 0",
        })
    }
}

/// A wall edge's boundary term: its two nodes, 2 × 2 matrix and load.
type EdgeTerm = ([usize; 2], [[f64; 2]; 2], [f64; 2]);

/// The energy equation on the fluid's node mesh: state, walls, sparse system.
/// Clone is a deep copy (the sparse system's pattern and LU workspace included).
#[derive(Debug, Clone)]
pub struct HeatSolver {
    mesh: NodeMesh,
    props: ThermalProperties,
    numerics: HeatNumerics,
    walls: ThermalWalls,
    /// Prescribed temperature of each node and the wall it came from.
    dirichlet: Vec<Option<(f64, Wall)>>,
    /// Nodal temperatures (K).
    temperature: Vec<f64>,
    previous: Vec<f64>,
    /// Volumetric heat source s (W/m³) per node, interpolated with the shape
    /// functions.
    pub source: Vec<f64>,
    system: ScalarSystem,
    rhs: Vec<f64>,
    /// Heat entering through each fixed-temperature node (W/m), from the last solve.
    reaction: Vec<f64>,
    time: f64,
}

impl HeatSolver {
    /// A fluid at uniform temperature `initial` (K) on `mesh`; builds the sparse
    /// pattern and the symbolic LU once. Fixed-temperature walls take their
    /// values at once.
    pub fn new(
        mesh: NodeMesh,
        props: ThermalProperties,
        numerics: HeatNumerics,
        walls: ThermalWalls,
        initial: f64,
    ) -> Result<Self, HeatError> {
        check_positive("density", props.density, "kg/m3")?;
        check_positive("specific_heat", props.specific_heat, "J/(kg K)")?;
        check_positive("conductivity", props.conductivity, "W/(m K)")?;
        if !initial.is_finite() {
            return Err(HeatError::InvalidParameter {
                name: "initial temperature",
                value: initial,
                unit: "K",
                reason: "must be finite",
            });
        }
        let system = ScalarSystem::new(&mesh).map_err(system_error)?;
        let n = mesh.n_nodes();
        let mut solver = Self {
            source: vec![0.0; n],
            mesh,
            props,
            numerics,
            walls,
            dirichlet: vec![None; n],
            temperature: vec![initial; n],
            previous: vec![initial; n],
            system,
            rhs: vec![0.0; n],
            reaction: vec![0.0; n],
            time: 0.0,
        };
        solver.apply_walls()?;
        Ok(solver)
    }

    /// The node mesh.
    pub fn mesh(&self) -> &NodeMesh {
        &self.mesh
    }

    /// Thermal properties.
    pub fn properties(&self) -> ThermalProperties {
        self.props
    }

    /// The wall conditions.
    pub fn walls(&self) -> &ThermalWalls {
        &self.walls
    }

    /// Numerical options.
    pub fn numerics(&self) -> HeatNumerics {
        self.numerics
    }

    /// The temperature each node's wall prescribes (K), `None` where free.
    pub fn prescribed(&self) -> Vec<Option<f64>> {
        self.dirichlet.iter().map(|d| d.map(|(t, _)| t)).collect()
    }

    /// Current time (s), advanced by [`HeatSolver::step`].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Sets the time (s) (state restore, pseudo-time stepping).
    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    /// Nodal temperatures (K).
    pub fn temperature(&self) -> &[f64] {
        &self.temperature
    }

    /// Sets all nodal temperatures (K); fixed-temperature nodes keep their values.
    pub fn set_temperature(&mut self, t: &[f64]) -> Result<(), HeatError> {
        self.check_len("temperature", t.len())?;
        self.check_finite("temperature", t)?;
        self.temperature.copy_from_slice(t);
        self.impose_dirichlet();
        Ok(())
    }

    /// Replaces the condition on one wall (fixed values are imposed at once);
    /// on error the old condition stays.
    pub fn set_wall(&mut self, wall: Wall, bc: ThermalBc) -> Result<(), HeatError> {
        let old = std::mem::replace(self.walls.get_mut(wall), bc);
        if let Err(e) = self.apply_walls() {
            *self.walls.get_mut(wall) = old;
            self.apply_walls()?;
            return Err(e);
        }
        Ok(())
    }

    /// Temperature (K) interpolated at (x, y) (m), clamped to the domain.
    pub fn temperature_at(&self, x: f64, y: f64) -> f64 {
        let locate = |c: &[f64], v: f64| -> (usize, f64) {
            let n = c.len() - 1;
            let i = c.partition_point(|&p| p <= v).clamp(1, n) - 1;
            (i, ((v - c[i]) / (c[i + 1] - c[i])).clamp(0.0, 1.0))
        };
        let (i, s) = locate(self.mesh.xs(), x);
        let (j, t) = locate(self.mesh.ys(), y);
        let nodes = self.mesh.element_nodes(j * self.mesh.nx() + i);
        let (n, _, _) = shape(2.0 * s - 1.0, 2.0 * t - 1.0, 1.0, 1.0);
        (0..4).map(|a| n[a] * self.temperature[nodes[a]]).sum()
    }

    /// Heat entering the fluid through `wall` (W per metre of depth) in the last
    /// solve: for a fixed temperature the sum of the FE residuals of its nodes
    /// (the consistent flux, see the module notes; a corner node counts for the
    /// wall that fixed its value), for a flux or convective wall the boundary
    /// integral of the imposed flux on the current temperature, 0 when insulated.
    pub fn wall_heat_flow(&self, wall: Wall) -> f64 {
        let nodes = self.mesh.wall_nodes(wall);
        match self.walls.get(wall) {
            ThermalBc::Temperature(_) | ThermalBc::NodalTemperature(_) => nodes
                .iter()
                .filter(|&&k| matches!(self.dirichlet[k], Some((_, w)) if w == wall))
                .map(|&k| self.reaction[k])
                .sum(),
            ThermalBc::Insulated => 0.0,
            bc => {
                let along = self.wall_coordinates(wall);
                let mut q = 0.0;
                for m in 0..nodes.len() - 1 {
                    let le = along[m + 1] - along[m];
                    let (ta, tb) = (self.temperature[nodes[m]], self.temperature[nodes[m + 1]]);
                    q += match bc {
                        ThermalBc::HeatFlux(q) => q * le,
                        ThermalBc::Convective { h, ambient } => {
                            h * (ambient - 0.5 * (ta + tb)) * le
                        }
                        _ => 0.0,
                    };
                }
                q
            }
        }
    }

    /// Heat entering through each fixed-temperature node in the last solve (W/m),
    /// zero at the other nodes.
    pub fn nodal_heat_flow(&self) -> &[f64] {
        &self.reaction
    }

    /// ∫ ρ c T dA (J per metre of depth): the heat content relative to 0 K.
    pub fn heat_content(&self) -> f64 {
        let rho_c = self.props.density * self.props.specific_heat;
        (0..self.mesh.n_elements())
            .map(|e| {
                let (_, _, hx, hy) = self.mesh.element_box(e);
                let nodes = self.mesh.element_nodes(e);
                0.25 * hx * hy * rho_c * nodes.iter().map(|&k| self.temperature[k]).sum::<f64>()
            })
            .sum()
    }

    /// Heat carried in by the flow, −∫ ρ c v·∇T dA (W per metre of depth), for the
    /// velocity `velocity` (m/s, interleaved) and the current temperature, with the
    /// 2 × 2 Gauss rule of the assembly. The balance of a step: summed over every
    /// node the discrete equations give
    ///
    ///   (H^{n+1} − Hⁿ)/Δt = Σ_walls [`Self::wall_heat_flow`] + ∫ s + this,
    ///
    /// (the SUPG weights sum to one over an element, Σ_a ∇N_a = 0), to the LU's
    /// round-off; with no-slip walls it is ∫ ρ c T ∇·v, the penalty fluid's
    /// compressibility.
    pub fn advected_heat(&self, velocity: &[f64]) -> f64 {
        let rho_c = self.props.density * self.props.specific_heat;
        let mut total = 0.0;
        for e in 0..self.mesh.n_elements() {
            let nodes = self.mesh.element_nodes(e);
            let (_, _, hx, hy) = self.mesh.element_box(e);
            let w = 0.25 * hx * hy;
            for &[xi, eta] in &GAUSS {
                let (n, dx, dy) = shape(xi, eta, hx, hy);
                let (mut adv, mut grad) = ([0.0; 2], [0.0; 2]);
                for a in 0..4 {
                    let k = nodes[a];
                    adv[0] += n[a] * velocity[2 * k];
                    adv[1] += n[a] * velocity[2 * k + 1];
                    grad[0] += dx[a] * self.temperature[k];
                    grad[1] += dy[a] * self.temperature[k];
                }
                total -= rho_c * (adv[0] * grad[0] + adv[1] * grad[1]) * w;
            }
        }
        total
    }

    /// One backward-Euler step of length `dt` (s) with the fluid velocity
    /// `velocity` (m/s, interleaved `[vx0, vy0, …]` as in
    /// [`super::FluidSolver::velocity`]).
    pub fn step(&mut self, dt: f64, velocity: &[f64]) -> Result<HeatReport, HeatError> {
        check_positive("dt", dt, "s")?;
        let report = self.solve(Some(dt), velocity)?;
        self.time += dt;
        Ok(report)
    }

    /// The steady temperature for the fluid velocity `velocity` (m/s, interleaved).
    pub fn solve_steady(&mut self, velocity: &[f64]) -> Result<HeatReport, HeatError> {
        let anchored = self.dirichlet.iter().any(Option::is_some)
            || Wall::ALL
                .iter()
                .any(|&w| matches!(self.walls.get(w), ThermalBc::Convective { h, .. } if *h > 0.0));
        if !anchored {
            return Err(HeatError::SingularMatrix {
                reason: "steady solve with no fixed-temperature or convective (h > 0) wall: \
                         the temperature level is undetermined"
                    .into(),
            });
        }
        self.solve(None, velocity)
    }

    fn node_error(&self, what: &'static str, node: usize) -> HeatError {
        let [x, y] = self.mesh.node_xy(node);
        HeatError::NonFinite { what, node, x, y }
    }

    fn check_len(&self, what: &'static str, got: usize) -> Result<(), HeatError> {
        if got == self.mesh.n_nodes() {
            Ok(())
        } else {
            Err(HeatError::Size {
                what,
                got,
                expected: self.mesh.n_nodes(),
            })
        }
    }

    /// `per_node` values per node (1 or 2 components); the first non-finite → error.
    fn check_finite_strided(
        &self,
        what: &'static str,
        v: &[f64],
        per_node: usize,
    ) -> Result<(), HeatError> {
        match v.iter().position(|x| !x.is_finite()) {
            Some(i) => Err(self.node_error(what, i / per_node)),
            None => Ok(()),
        }
    }

    fn check_finite(&self, what: &'static str, v: &[f64]) -> Result<(), HeatError> {
        self.check_finite_strided(what, v, 1)
    }

    fn wall_coordinates(&self, wall: Wall) -> &[f64] {
        match wall {
            Wall::Bottom | Wall::Top => self.mesh.xs(),
            Wall::Left | Wall::Right => self.mesh.ys(),
        }
    }

    /// Fixed values from the walls: fixed beats natural at corners, left/right
    /// beat bottom/top between two fixed walls.
    fn apply_walls(&mut self) -> Result<(), HeatError> {
        let mut dirichlet: Vec<Option<(f64, Wall)>> = vec![None; self.mesh.n_nodes()];
        for wall in Wall::ALL {
            let nodes = self.mesh.wall_nodes(wall);
            let bc = self.walls.get(wall);
            let bad = |reason: String| HeatError::Boundary { wall, reason };
            match bc {
                ThermalBc::Temperature(t) if !t.is_finite() => {
                    return Err(bad(format!("temperature {t} K is not finite")))
                }
                ThermalBc::NodalTemperature(v) if v.len() != nodes.len() => {
                    return Err(bad(format!(
                        "{} nodal temperatures for {} wall nodes",
                        v.len(),
                        nodes.len()
                    )))
                }
                ThermalBc::NodalTemperature(v) => {
                    if let Some(m) = v.iter().position(|t| !t.is_finite()) {
                        return Err(bad(format!(
                            "non-finite temperature {} K at wall node {m}",
                            v[m]
                        )));
                    }
                }
                ThermalBc::HeatFlux(q) if !q.is_finite() => {
                    return Err(bad(format!("heat flux {q} W/m2 is not finite")))
                }
                ThermalBc::Convective { h, ambient } => {
                    if !(h.is_finite() && *h >= 0.0) {
                        return Err(bad(format!(
                            "heat-transfer coefficient {h} W/(m2 K) must be finite and >= 0"
                        )));
                    }
                    if !ambient.is_finite() {
                        return Err(bad(format!(
                            "ambient temperature {ambient} K is not finite"
                        )));
                    }
                }
                _ => {}
            }
            if !bc.is_fixed() {
                continue;
            }
            for (m, &k) in nodes.iter().enumerate() {
                let t = match bc {
                    ThermalBc::Temperature(t) => *t,
                    ThermalBc::NodalTemperature(v) => v[m],
                    _ => continue,
                };
                dirichlet[k] = Some((t, wall));
            }
        }
        self.dirichlet = dirichlet;
        self.impose_dirichlet();
        Ok(())
    }

    fn impose_dirichlet(&mut self) {
        for (t, g) in self.temperature.iter_mut().zip(&self.dirichlet) {
            if let Some((g, _)) = g {
                *t = *g;
            }
        }
    }

    /// Element matrix and load of element `e` (interior terms only).
    fn element_system(
        &self,
        e: usize,
        dt: Option<f64>,
        velocity: &[f64],
    ) -> ([usize; 4], [[f64; 4]; 4], [f64; 4]) {
        let rho_c = self.props.density * self.props.specific_heat;
        let k = self.props.conductivity;
        let inv_dt = dt.map_or(0.0, |dt| 1.0 / dt);
        let nodes = self.mesh.element_nodes(e);
        let (_, _, hx, hy) = self.mesh.element_box(e);
        let va: [[f64; 2]; 4] =
            std::array::from_fn(|a| [velocity[2 * nodes[a]], velocity[2 * nodes[a] + 1]]);
        let to: [f64; 4] = std::array::from_fn(|a| self.previous[nodes[a]]);
        let sa: [f64; 4] = std::array::from_fn(|a| self.source[nodes[a]]);
        let (nc, dxc, dyc) = shape(0.0, 0.0, hx, hy);
        let tau = if self.numerics.supg {
            let ac = [0, 1].map(|c| (0..4).map(|a| nc[a] * va[a][c]).sum::<f64>());
            supg_tau(ac, &dxc, &dyc, rho_c, k, dt)
        } else {
            0.0
        };
        let mut ke = [[0.0; 4]; 4];
        let mut fe = [0.0; 4];
        let w = 0.25 * hx * hy;
        for &[xi, eta] in &GAUSS {
            let (n, dx, dy) = shape(xi, eta, hx, hy);
            let mut adv = [0.0; 2];
            let (mut told, mut s) = (0.0, 0.0);
            for a in 0..4 {
                adv[0] += n[a] * va[a][0];
                adv[1] += n[a] * va[a][1];
                told += n[a] * to[a];
                s += n[a] * sa[a];
            }
            let a_grad: [f64; 4] = std::array::from_fn(|b| adv[0] * dx[b] + adv[1] * dy[b]);
            for a in 0..4 {
                let weight = n[a] + tau * a_grad[a];
                // Right-hand side: W_a (ρc Tⁿ/Δt + s).
                fe[a] += weight * (rho_c * inv_dt * told + s) * w;
                for b in 0..4 {
                    // W_a ρc (N_b/Δt + v·∇N_b) + κ ∇N_a·∇N_b.
                    ke[a][b] += (weight * rho_c * (inv_dt * n[b] + a_grad[b])
                        + k * (dx[a] * dx[b] + dy[a] * dy[b]))
                        * w;
                }
            }
        }
        (nodes, ke, fe)
    }

    /// Boundary terms of the flux and convective walls: (node pair, 2 × 2
    /// matrix, load) per wall edge; an edge mass h·le/6 [2 1; 1 2].
    fn boundary_edges(&self) -> Vec<EdgeTerm> {
        let mut out = Vec::new();
        for wall in Wall::ALL {
            let (h, load) = match *self.walls.get(wall) {
                ThermalBc::HeatFlux(q) => (0.0, q),
                ThermalBc::Convective { h, ambient } => (h, h * ambient),
                _ => continue,
            };
            let nodes = self.mesh.wall_nodes(wall);
            let along = self.wall_coordinates(wall);
            for m in 0..nodes.len() - 1 {
                let le = along[m + 1] - along[m];
                let (d, o) = (h * le / 3.0, h * le / 6.0);
                out.push((
                    [nodes[m], nodes[m + 1]],
                    [[d, o], [o, d]],
                    [0.5 * load * le, 0.5 * load * le],
                ));
            }
        }
        out
    }

    fn solve(&mut self, dt: Option<f64>, velocity: &[f64]) -> Result<HeatReport, HeatError> {
        let n = self.mesh.n_nodes();
        if velocity.len() != 2 * n {
            return Err(HeatError::Size {
                what: "velocity (2 per node)",
                got: velocity.len(),
                expected: 2 * n,
            });
        }
        self.check_finite_strided("velocity", velocity, 2)?;
        self.check_len("source", self.source.len())?;
        self.check_finite("source", &self.source)?;
        self.previous.copy_from_slice(&self.temperature);
        let t0 = std::time::Instant::now();
        self.system.values.fill(0.0);
        self.rhs.fill(0.0);
        for e in 0..self.mesh.n_elements() {
            let (nodes, ke, fe) = self.element_system(e, dt, velocity);
            // Scatter with symmetric elimination of the fixed temperatures.
            for r in 0..4 {
                let row = nodes[r];
                if self.dirichlet[row].is_some() {
                    continue;
                }
                self.rhs[row] += fe[r];
                for s in 0..4 {
                    match self.dirichlet[nodes[s]] {
                        Some((g, _)) => self.rhs[row] -= ke[r][s] * g,
                        None => {
                            self.system.values[self.system.scatter[16 * e + 4 * s + r]] += ke[r][s]
                        }
                    }
                }
            }
        }
        for (pair, ke, fe) in self.boundary_edges() {
            for r in 0..2 {
                let row = pair[r];
                if self.dirichlet[row].is_some() {
                    continue;
                }
                self.rhs[row] += fe[r];
                for s in 0..2 {
                    match self.dirichlet[pair[s]] {
                        Some((g, _)) => self.rhs[row] -= ke[r][s] * g,
                        None => {
                            let col = pair[s];
                            let (cp, ri) = self.system.pattern();
                            // Neighbouring wall nodes share an element, so the
                            // entry exists in the pattern.
                            let pos = cp[col]
                                + ri[cp[col]..cp[col + 1]]
                                    .binary_search(&row)
                                    .expect("wall neighbours share an element");
                            self.system.values[pos] += ke[r][s];
                        }
                    }
                }
            }
        }
        for (k, g) in self.dirichlet.iter().enumerate() {
            if let Some((g, _)) = g {
                self.system.values[self.system.diag[k]] = 1.0;
                self.rhs[k] = *g;
            }
        }
        let assembly_seconds = t0.elapsed().as_secs_f64();
        if let Some(pos) = self.system.values.iter().position(|x| !x.is_finite()) {
            let col = self.system.pattern().0.partition_point(|&p| p <= pos) - 1;
            self.temperature.copy_from_slice(&self.previous);
            return Err(self.node_error("matrix entry", col));
        }
        let mut x = std::mem::take(&mut self.rhs);
        let t0 = std::time::Instant::now();
        let solved = self.system.factorize_and_solve(&mut x);
        let solve_seconds = t0.elapsed().as_secs_f64();
        if let Err(e) = solved {
            self.rhs = x;
            self.temperature.copy_from_slice(&self.previous);
            return Err(system_error(e));
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let [px, py] = self.mesh.node_xy(k);
            self.rhs = x;
            self.temperature.copy_from_slice(&self.previous);
            return Err(HeatError::SingularMatrix {
                reason: format!(
                    "numerically singular: non-finite temperature at node {k} (x = {px} m, y = {py} m)"
                ),
            });
        }
        let change = x
            .iter()
            .zip(&self.temperature)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        self.temperature.copy_from_slice(&x);
        self.rhs = x;
        self.compute_reactions(dt, velocity);
        Ok(HeatReport {
            change,
            assembly_seconds,
            solve_seconds,
        })
    }

    /// R_a = Σ_e (k_e T_e − f_e)_a at the fixed-temperature nodes: the heat
    /// entering there (W/m). Flux and convective edges never touch a fixed row's
    /// balance except at a shared corner, where their boundary term is included.
    fn compute_reactions(&mut self, dt: Option<f64>, velocity: &[f64]) {
        let mut reaction = vec![0.0; self.mesh.n_nodes()];
        for e in 0..self.mesh.n_elements() {
            let nodes = self.mesh.element_nodes(e);
            if nodes.iter().all(|&k| self.dirichlet[k].is_none()) {
                continue;
            }
            let (nodes, ke, fe) = self.element_system(e, dt, velocity);
            for r in 0..4 {
                if self.dirichlet[nodes[r]].is_some() {
                    let kt: f64 = (0..4).map(|s| ke[r][s] * self.temperature[nodes[s]]).sum();
                    reaction[nodes[r]] += kt - fe[r];
                }
            }
        }
        for (pair, ke, fe) in self.boundary_edges() {
            for r in 0..2 {
                if self.dirichlet[pair[r]].is_some() {
                    let kt: f64 = (0..2).map(|s| ke[r][s] * self.temperature[pair[s]]).sum();
                    // The edge term is part of the boundary flux, not of the
                    // fixed wall's: move it to the left-hand side of the balance.
                    reaction[pair[r]] += kt - fe[r];
                }
            }
        }
        self.reaction = reaction;
    }
}
