//! Conservative finite-volume transport of the solutes (2.4):
//! `∂Q_j/∂t + ∇·(ρl u C_l,j) = ∇·(g_l ρl D_j ∇C_l,j)` (from (2.4) with (2.1), see
//! [`crate::casting::solute`]).
//!
//! Backward Euler, first-order upwind advection with the face fluxes of [`FaceFluxes`],
//! two-point diffusion with harmonic face coefficients, implicit in C_l through the
//! closure's balance Q = a C_l + b: an M-matrix, solved by the band LU of
//! [`JacobianSolver`], with no new extrema at any Péclet number. Q is then updated by
//! the conservative face balance, so Σ V Q changes only through open walls whatever the
//! solver residual. [`SoluteTransport`], [`TransportReport`].
//!
//! Derivation and why: `docs/NUMERICS.md`, "Solute transport".

use crate::numerics::linalg::JacobianSolver;
use crate::numerics::mesh::{FaceFluxes, Mesh};

use super::{CellState, Closure, SoluteError, SoluteField, SoluteSpec, A_MIN_REL};

/// Solves per solute before every eutectic pin is released (see `solve`).
const MAX_RELEASE_PASSES: usize = 8;

/// What one transport solve did.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct TransportReport {
    /// Per solute, the largest |ΔQ| of this solve against the previous iterate,
    /// relative to the nominal content ρl C0 (–): the coupling's convergence measure.
    pub max_relative_change: Vec<f64>,
    /// Per solute, net solute mass that entered through open walls in the step
    /// (kg per metre of depth); for an untransported solute the total gained by
    /// local feeding.
    pub boundary_inflow: Vec<f64>,
}

/// The inputs of one transport solve.
#[derive(Clone, Copy, Debug)]
pub struct TransportStep<'a> {
    /// The casting mesh.
    pub mesh: &'a Mesh,
    /// Face fluxes (m²/s), satisfying (2.1) discretely.
    pub fluxes: &'a FaceFluxes,
    /// Closure per cell at the current iterate ([`Closure::state`]).
    pub states: &'a [CellState],
    /// Time step (s).
    pub dt: f64,
    /// Inflow concentration per solute for open wall faces with inflow (mass
    /// fraction; the nominal melt).
    pub inflow: &'a [f64],
}

/// The solver scratch of the transport (not serialised; rebuilt on demand).
#[derive(Default)]
pub struct SoluteTransport {
    solver: Option<(usize, usize, JacobianSolver)>,
}

impl std::fmt::Debug for SoluteTransport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("SoluteTransport")
    }
}

impl Clone for SoluteTransport {
    /// Scratch only: a clone starts empty (same pattern ⇒ same results).
    fn clone(&self) -> Self {
        Self::default()
    }
}

/// Outward flux of cell (i, j) through its four faces, west, east, south, north,
/// with the neighbour (None at a wall).
fn faces(
    mesh: &Mesh,
    fluxes: &FaceFluxes,
    i: usize,
    j: usize,
) -> [(f64, Option<usize>, f64, f64); 4] {
    // (outward flux, neighbour, face length, centre distance to the neighbour half)
    let (nx, ny) = (mesh.nx, mesh.ny);
    let p = mesh.index(i, j);
    [
        (
            -fluxes.x_face(mesh, i, j),
            (i > 0).then(|| p - 1),
            mesh.dy[j],
            0.5 * mesh.dx[i],
        ),
        (
            fluxes.x_face(mesh, i + 1, j),
            (i + 1 < nx).then(|| p + 1),
            mesh.dy[j],
            0.5 * mesh.dx[i],
        ),
        (
            -fluxes.y_face(mesh, i, j),
            (j > 0).then(|| p - nx),
            mesh.dx[i],
            0.5 * mesh.dy[j],
        ),
        (
            fluxes.y_face(mesh, i, j + 1),
            (j + 1 < ny).then(|| p + nx),
            mesh.dx[i],
            0.5 * mesh.dy[j],
        ),
    ]
}

/// Half-distance of the neighbour across face `f` (0 W, 1 E, 2 S, 3 N).
fn neighbour_half(mesh: &Mesh, i: usize, j: usize, f: usize) -> f64 {
    match f {
        0 => 0.5 * mesh.dx[i - 1],
        1 => 0.5 * mesh.dx[i + 1],
        2 => 0.5 * mesh.dy[j - 1],
        _ => 0.5 * mesh.dy[j + 1],
    }
}

impl SoluteTransport {
    /// Empty scratch.
    pub fn new() -> Self {
        Self::default()
    }

    /// One backward Euler transport solve of every solute over `step.dt` with the
    /// face fluxes fixed, the closure `step.states` at the current iterate (liquid
    /// fraction, temperature for D(T), balances a, b) and the inflow concentrations.
    /// Updates the iterate Q of `field` from its start-of-step Q.
    pub fn solve(
        &mut self,
        closure: &Closure,
        field: &mut SoluteField,
        step: &TransportStep<'_>,
    ) -> Result<TransportReport, SoluteError> {
        check_step(closure, field, step)?;
        let n = step.mesh.len();
        let lu = self.solver(step.mesh.nx, step.mesh.ny)?;
        let rl = closure.alloy().rho_l;
        let mut report = TransportReport::default();
        let mut rhs = vec![0.0; n];
        let mut kappa = vec![0.0; n];
        for (js, spec) in closure.solutes().iter().enumerate() {
            liquid_diffusion(step.states, rl, spec, &mut kappa);
            let solute = SoluteSolve {
                step,
                js,
                rl,
                c_in: step.inflow[js],
                kappa: &kappa,
            };
            if !spec.transported {
                let (change, gained) = solute.local_feeding(field, spec.c0);
                report.max_relative_change.push(change);
                report.boundary_inflow.push(gained);
                continue;
            }
            let (out, wall_in) = solute.outflow_releasing_pins(lu, field, &mut rhs)?;
            let change = solute.update_content(field, &out, spec.c0)?;
            report.max_relative_change.push(change);
            report.boundary_inflow.push(step.dt * wall_in);
        }
        Ok(report)
    }

    /// The band LU scratch for an `nx` × `ny` mesh, rebuilt when the size changed.
    fn solver(&mut self, nx: usize, ny: usize) -> Result<&mut JacobianSolver, SoluteError> {
        let rebuild = !matches!(&self.solver, Some((a, b, _)) if *a == nx && *b == ny);
        if rebuild {
            let s = JacobianSolver::new(nx, ny).map_err(|e| SoluteError::Linalg(e.to_string()))?;
            self.solver = Some((nx, ny, s));
        }
        let Some((_, _, lu)) = self.solver.as_mut() else {
            return Err(SoluteError::Linalg("solver scratch missing".into()));
        };
        Ok(lu)
    }
}

/// Refuses a step with a bad Δt, sizes that do not match the mesh and closure,
/// non-finite face fluxes or a negative inflow concentration.
fn check_step(
    closure: &Closure,
    field: &SoluteField,
    step: &TransportStep<'_>,
) -> Result<(), SoluteError> {
    let TransportStep {
        mesh,
        fluxes,
        states,
        dt,
        inflow,
    } = *step;
    let n = mesh.len();
    let ns = closure.solutes().len();
    if !(dt.is_finite() && dt > 0.0) {
        return Err(SoluteError::InvalidStep { dt });
    }
    for (what, got, expected) in [
        ("states", states.len(), n),
        ("field cells", field.len(), n),
        ("inflow concentrations", inflow.len(), ns),
        ("field solutes", field.solute_count(), ns),
        ("x face fluxes", fluxes.x.len(), (mesh.nx + 1) * mesh.ny),
        ("y face fluxes", fluxes.y.len(), mesh.nx * (mesh.ny + 1)),
    ] {
        if got != expected {
            return Err(SoluteError::SizeMismatch {
                what,
                got,
                expected,
            });
        }
    }
    for (k, v) in fluxes.x.iter().chain(&fluxes.y).enumerate() {
        if !v.is_finite() {
            return Err(SoluteError::NonFinite {
                cell: k,
                quantity: "face flux",
                value: *v,
            });
        }
    }
    for (j, c) in inflow.iter().enumerate() {
        if !(c.is_finite() && *c >= 0.0) {
            return Err(SoluteError::InvalidParameter {
                solute: closure.solutes()[j].name.clone(),
                parameter: "inflow concentration",
                value: *c,
                allowed: "finite and >= 0",
            });
        }
    }
    Ok(())
}

/// g_l ρl D(T) per cell (kg/(m s)), the diffusion coefficient of (2.4).
fn liquid_diffusion(states: &[CellState], rl: f64, spec: &SoluteSpec, kappa: &mut [f64]) {
    for (k, st) in states.iter().enumerate() {
        kappa[k] = st.liquid_fraction * rl * spec.diffusivity.at(st.temperature);
    }
}

/// The transport solve of one solute `js` of a step.
struct SoluteSolve<'a> {
    step: &'a TransportStep<'a>,
    js: usize,
    /// Liquid density ρl (kg/m³).
    rl: f64,
    /// Inflow concentration (mass fraction).
    c_in: f64,
    /// g_l ρl D per cell (kg/(m s)).
    kappa: &'a [f64],
}

impl SoluteSolve<'_> {
    /// Diffusive conductance (kg/(m s)) of a face of length `len` between cells p and
    /// q at centre distances dp, dq: the two κ in series, 0 where either is dry.
    fn conductance(&self, p: usize, dp: f64, q: usize, dq: f64, len: f64) -> f64 {
        let kappa = self.kappa;
        if kappa[p] > 0.0 && kappa[q] > 0.0 {
            len / (dp / kappa[p] + dq / kappa[q])
        } else {
            0.0
        }
    }

    /// Local feeding at the cell's own liquid composition (SoluteSpec doc):
    /// V (Q − Q^n)/Δt = −ρl N_P C_P with N_P the net volumetric outflow. Returns the
    /// largest relative change and the solute gained.
    fn local_feeding(&self, field: &mut SoluteField, c0: f64) -> (f64, f64) {
        let TransportStep {
            mesh,
            fluxes,
            states,
            dt,
            ..
        } = *self.step;
        let (js, rl) = (self.js, self.rl);
        let mut change = 0.0f64;
        let mut gained = 0.0;
        for j in 0..mesh.ny {
            for i in 0..mesh.nx {
                let p = mesh.index(i, j);
                let st = &states[p];
                let w = dt * rl * fluxes.net_outflow(mesh, i, j) / mesh.volume(i, j);
                let q_old = field.content_old(js)[p];
                let d = st.a[js] + w;
                let c = if st.pinned[js] || d <= A_MIN_REL * rl {
                    st.c_l[js]
                } else {
                    ((q_old - st.b[js]) / d).max(0.0)
                };
                let q_new = q_old - w * c;
                let slot = &mut field.content_mut(js)[p];
                change = change.max((q_new - *slot).abs() / (rl * c0.max(1e-12)));
                *slot = q_new;
                gained += mesh.volume(i, j) * (q_new - q_old);
            }
        }
        (change, gained)
    }

    /// A pinned (eutectic) cell whose balance would leave less solute than its
    /// solid holds (Q < b: a strong through-flow of leaner liquid) leaves the
    /// plateau: released to its linear balance and solved again; each pass
    /// releases at least one cell, the last pass releases every pin. Returns the
    /// net solute outflow per cell (kg/(m s)) and the wall inflow rate.
    fn outflow_releasing_pins(
        &self,
        lu: &mut JacobianSolver,
        field: &SoluteField,
        rhs: &mut [f64],
    ) -> Result<(Vec<f64>, f64), SoluteError> {
        let n = self.step.mesh.len();
        let mut released = vec![false; n];
        let mut out = vec![0.0; n]; // net solute outflow (kg/(m s))
        let mut wall_in = 0.0;
        for pass in 0..MAX_RELEASE_PASSES {
            if pass + 1 == MAX_RELEASE_PASSES {
                released.iter_mut().for_each(|r| *r = true);
            }
            self.assemble(lu, field, &released, rhs);
            lu.factorize_and_solve(rhs)
                .map_err(|e| SoluteError::Linalg(e.to_string()))?;
            if let Some((k, v)) = rhs.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(SoluteError::NonFinite {
                    cell: k,
                    quantity: "C_l (transport)",
                    value: *v,
                });
            }
            wall_in = self.conservative_outflow(rhs, &mut out);
            if !self.release_pins(field, &out, &mut released) {
                break;
            }
        }
        Ok((out, wall_in))
    }

    /// The backward Euler (2.4) for C_l into `lu` and `rhs`: upwind advection,
    /// diffusion, open-wall inflow at `c_in`; a pinned cell's row holds C_l at its
    /// closure value (scaled like its column).
    fn assemble(
        &self,
        lu: &mut JacobianSolver,
        field: &SoluteField,
        released: &[bool],
        rhs: &mut [f64],
    ) {
        let TransportStep {
            mesh,
            fluxes,
            states,
            dt,
            ..
        } = *self.step;
        let (js, rl, c_in) = (self.js, self.rl, self.c_in);
        lu.begin();
        for j in 0..mesh.ny {
            for i in 0..mesh.nx {
                let p = mesh.index(i, j);
                let v = mesh.volume(i, j);
                let st = &states[p];
                let a_p = st.a[js];
                let pinned = (st.pinned[js] && !released[p]) || a_p <= A_MIN_REL * rl;
                let mut diag = a_p * v / dt;
                let mut col = rl * v / dt; // pinned-row scale: V/Δt + P's column entries
                let mut r = v / dt * (field.content_old(js)[p] - st.b[js]);
                let mut offs = [(0usize, 0.0f64); 4];
                let mut m = 0;
                for (f, &(phi, nb, len, dp)) in faces(mesh, fluxes, i, j).iter().enumerate() {
                    match nb {
                        Some(q) => {
                            let g = self.conductance(p, dp, q, neighbour_half(mesh, i, j, f), len);
                            let adv_out = rl * phi.max(0.0);
                            let adv_in = rl * phi.min(0.0); // ≤ 0: coefficient of C_N
                            diag += adv_out + g;
                            col += adv_out + g;
                            offs[m] = (q, adv_in - g);
                            m += 1;
                        }
                        None => {
                            if phi > 0.0 {
                                diag += rl * phi;
                                col += rl * phi;
                            } else {
                                r -= rl * phi * c_in;
                            }
                        }
                    }
                }
                if pinned {
                    lu.set(p, p, col);
                    for &(q, _) in &offs[..m] {
                        lu.set(p, q, 0.0);
                    }
                    rhs[p] = col * st.c_l[js];
                } else {
                    lu.set(p, p, diag);
                    for &(q, val) in &offs[..m] {
                        lu.set(p, q, val);
                    }
                    rhs[p] = r;
                }
            }
        }
    }

    /// Conservative update: each face flux once, opposite signs, into the net
    /// solute outflow `out` (kg/(m s)) at concentrations `c`; returns the inflow
    /// rate through the walls.
    fn conservative_outflow(&self, c: &[f64], out: &mut [f64]) -> f64 {
        let TransportStep { mesh, fluxes, .. } = *self.step;
        let (rl, c_in) = (self.rl, self.c_in);
        out.iter_mut().for_each(|v| *v = 0.0);
        let mut wall_in = 0.0;
        for j in 0..mesh.ny {
            for i in 0..mesh.nx {
                let p = mesh.index(i, j);
                for (f, &(phi, nb, len, dp)) in faces(mesh, fluxes, i, j).iter().enumerate() {
                    match nb {
                        // Each interior face once: from its west/south cell (E, N).
                        Some(q) if f == 1 || f == 3 => {
                            let g = self.conductance(p, dp, q, neighbour_half(mesh, i, j, f), len);
                            let up = if phi >= 0.0 { c[p] } else { c[q] };
                            let flux = rl * phi * up - g * (c[q] - c[p]);
                            out[p] += flux;
                            out[q] -= flux;
                        }
                        Some(_) => {}
                        None => {
                            let up = if phi > 0.0 { c[p] } else { c_in };
                            let flux = rl * phi * up;
                            out[p] += flux;
                            wall_in -= flux;
                        }
                    }
                }
            }
        }
        wall_in
    }

    /// Releases the pinned cells whose new content would fall below their solid's
    /// (Q < b); whether any was released.
    fn release_pins(&self, field: &SoluteField, out: &[f64], released: &mut [bool]) -> bool {
        let TransportStep {
            mesh, states, dt, ..
        } = *self.step;
        let (js, rl, nx) = (self.js, self.rl, mesh.nx);
        let mut again = false;
        for p in 0..mesh.len() {
            let st = &states[p];
            let v = mesh.volume(p % nx, p / nx);
            let q_new = field.content_old(js)[p] - dt * out[p] / v;
            if st.pinned[js] && !released[p] && st.a[js] > A_MIN_REL * rl && q_new < st.b[js] {
                released[p] = true;
                again = true;
            }
        }
        again
    }

    /// Q = Qⁿ − Δt out / V per cell; returns the largest |ΔQ| against the previous
    /// iterate relative to ρl C0.
    fn update_content(
        &self,
        field: &mut SoluteField,
        out: &[f64],
        c0: f64,
    ) -> Result<f64, SoluteError> {
        let TransportStep { mesh, dt, .. } = *self.step;
        let js = self.js;
        let scale = self.rl * c0.max(1e-12);
        let mut change = 0.0f64;
        for j in 0..mesh.ny {
            for i in 0..mesh.nx {
                let p = mesh.index(i, j);
                let q_new = field.content_old(js)[p] - dt * out[p] / mesh.volume(i, j);
                if !q_new.is_finite() {
                    return Err(SoluteError::NonFinite {
                        cell: p,
                        quantity: "Q (transport)",
                        value: q_new,
                    });
                }
                let slot = &mut field.content_mut(js)[p];
                change = change.max((q_new - *slot).abs() / scale);
                *slot = q_new;
            }
        }
        Ok(change)
    }
}
