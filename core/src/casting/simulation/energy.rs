//! The energy step (2.3) of the casting: `∂H/∂t + ρl cl u·∇T = ∇·(κ̄ ∇T)` on
//! cell-centred finite volumes, backward Euler in the enthalpy form H, Newton on H
//! with a line search, lagged face conductances, implicit first-order upwind
//! advection with the face fluxes of the mushy flow, and a final conservative update
//! so that the energy balance holds to round-off (`docs/NUMERICS.md`, "Casting
//! energy"). Also the per-cell foundry outputs of a sub-step: cooling rate, thermal
//! gradient, local solidification time and the Niyama criterion.

use serde::{Deserialize, Serialize};

use super::{CastingSimulation, EnergySolution, BOTTOM, LEFT, RIGHT, TOP};
use crate::casting::config::{WallConfig, WallKind};
use crate::casting::solidification::State;
use crate::numerics::linalg::JacobianSolver;
use crate::numerics::mesh::{FaceFluxes, Mesh};

/// Fraction of the diagonal-dominance bound up to which a negative dT/dH enters
/// the energy Jacobian (`solve_energy`).
const NEGATIVE_SLOPE_MARGIN: f64 = 0.9;
/// Backtracking steps of the line search.
const LINE_SEARCH_STEPS: usize = 6;
/// Smallest cooling rate used in the Niyama criterion (K/s), avoids 1/0.
const MIN_COOLING_RATE: f64 = 1e-9;
/// Neighbour directions of the advection coefficients.
const WEST: usize = 0;
const EAST: usize = 1;
const SOUTH: usize = 2;
const NORTH: usize = 3;

/// Largest energy residual accepted, in units of the tolerance, when the closure of
/// transported solutes stalls Newton (see `solve_energy`).
const RELAXED_FACTOR: f64 = 10.0;

/// Solver scratch: never serialised, rebuilt lazily (same pattern ⇒ same
/// symbolic factorisation ⇒ bit-identical continuation). Cloning drops it.
#[derive(Default)]
pub(super) struct Scratch(pub(super) Option<Box<JacobianSolver>>);

impl Clone for Scratch {
    fn clone(&self) -> Self {
        Scratch(None)
    }
}

impl std::fmt::Debug for Scratch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "Scratch(built)"
        } else {
            "Scratch(empty)"
        })
    }
}

/// One boundary condition resolved for the solver.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub(super) struct Wall {
    kind: WallKind,
    /// Wall or ambient temperature (K).
    temperature: f64,
    /// h (W/(m² K)).
    htc: f64,
    /// An opening of the flow (stress-free, feeds shrinkage).
    pub(super) open: bool,
}

impl From<&WallConfig> for Wall {
    fn from(w: &WallConfig) -> Self {
        match w.kind {
            WallKind::Fixed => Wall {
                kind: w.kind,
                temperature: w.temperature,
                htc: 0.0,
                open: w.open,
            },
            _ => Wall {
                kind: w.kind,
                temperature: w.ambient,
                htc: w.htc,
                open: w.open,
            },
        }
    }
}

impl Wall {
    /// Conductance of a boundary face (W/(m K) per metre of depth): area `a` (m),
    /// centre-to-wall distance `d` (m), cell conductivity `k` (W/(m K)).
    fn conductance(&self, a: f64, d: f64, k: f64) -> f64 {
        match self.kind {
            WallKind::Insulated => 0.0,
            WallKind::Fixed => a * k / d,
            WallKind::Convective => {
                if self.htc <= 0.0 {
                    0.0
                } else {
                    a / (1.0 / self.htc + d / k)
                }
            }
        }
    }
}

/// Face and boundary conductances of one sub-step (lagged κ̄).
#[derive(Debug, Clone, Default)]
struct Conductances {
    /// x faces between (i, j) and (i+1, j): index j*(nx-1) + i.
    gx: Vec<f64>,
    /// y faces between (i, j) and (i, j+1): index j*nx + i.
    gy: Vec<f64>,
    /// Σ of all conductances of each cell, including boundary faces.
    sum: Vec<f64>,
    /// Σ_b G_b T_b of each cell (W/m).
    source: Vec<f64>,
    /// Σ_b G_b of each cell (boundary part only).
    boundary: Vec<f64>,
}

impl CastingSimulation {
    /// Face and boundary conductances from the current κ̄ (lagged).
    fn conductances(&self) -> Conductances {
        let m = &self.mesh;
        let (nx, ny) = (m.nx, m.ny);
        let kappa: Vec<f64> = self
            .liquid_fraction
            .iter()
            .map(|&g| self.alloy.conductivity(g))
            .collect();
        let mut c = Conductances {
            gx: vec![0.0; (nx - 1) * ny],
            gy: vec![0.0; nx * (ny - 1)],
            sum: vec![0.0; nx * ny],
            source: vec![0.0; nx * ny],
            boundary: vec![0.0; nx * ny],
        };
        // Interior faces: harmonic mean, resistance d_P/κ_P + d_N/κ_N.
        for j in 0..ny {
            for i in 0..nx.saturating_sub(1) {
                let (p, e) = (m.index(i, j), m.index(i + 1, j));
                let g = m.dy[j] / (0.5 * m.dx[i] / kappa[p] + 0.5 * m.dx[i + 1] / kappa[e]);
                c.gx[j * (nx - 1) + i] = g;
                c.sum[p] += g;
                c.sum[e] += g;
            }
        }
        for j in 0..ny.saturating_sub(1) {
            for i in 0..nx {
                let (p, nn) = (m.index(i, j), m.index(i, j + 1));
                let g = m.dx[i] / (0.5 * m.dy[j] / kappa[p] + 0.5 * m.dy[j + 1] / kappa[nn]);
                c.gy[j * nx + i] = g;
                c.sum[p] += g;
                c.sum[nn] += g;
            }
        }
        let mut add_wall = |p: usize, wall: &Wall, a: f64, d: f64| {
            let g = wall.conductance(a, d, kappa[p]);
            c.sum[p] += g;
            c.boundary[p] += g;
            c.source[p] += g * wall.temperature;
        };
        for j in 0..ny {
            add_wall(m.index(0, j), &self.walls[LEFT], m.dy[j], 0.5 * m.dx[0]);
            add_wall(
                m.index(nx - 1, j),
                &self.walls[RIGHT],
                m.dy[j],
                0.5 * m.dx[nx - 1],
            );
        }
        for i in 0..nx {
            add_wall(m.index(i, 0), &self.walls[BOTTOM], m.dx[i], 0.5 * m.dy[0]);
            add_wall(
                m.index(i, ny - 1),
                &self.walls[TOP],
                m.dx[i],
                0.5 * m.dy[ny - 1],
            );
        }
        c
    }

    /// Net heat flow into each cell (W/m): Σ_f G_f (T_j − T_i) + Σ_b G_b (T_b − T_i).
    fn heat_flow(&self, c: &Conductances, t: &[f64], out: &mut [f64]) {
        let m = &self.mesh;
        let (nx, ny) = (m.nx, m.ny);
        for k in 0..nx * ny {
            out[k] = c.source[k] - c.boundary[k] * t[k];
        }
        for j in 0..ny {
            for i in 0..nx.saturating_sub(1) {
                let (p, e) = (m.index(i, j), m.index(i + 1, j));
                let q = c.gx[j * (nx - 1) + i] * (t[e] - t[p]);
                out[p] += q;
                out[e] -= q;
            }
        }
        for j in 0..ny.saturating_sub(1) {
            for i in 0..nx {
                let (p, nn) = (m.index(i, j), m.index(i, j + 1));
                let q = c.gy[j * nx + i] * (t[nn] - t[p]);
                out[p] += q;
                out[nn] -= q;
            }
        }
    }

    /// Scaled residual (K) of the backward Euler system at enthalpy `h`; fills
    /// `t`, `dtdh`, `res` (W/m) and returns (max |r|, Σ r²).
    #[allow(clippy::too_many_arguments)]
    fn residual(
        &self,
        c: &Conductances,
        dt: f64,
        h: &[f64],
        t: &mut [f64],
        dtdh: &mut [f64],
        flow: &mut [f64],
        res: &mut [f64],
    ) -> Result<(f64, f64), String> {
        for k in 0..h.len() {
            let s = self.cell_state(k, h[k])?;
            t[k] = s.temperature;
            dtdh[k] = s.dt_dh;
        }
        self.heat_flow(c, t, flow);
        if let Some(f) = &self.fluxes {
            self.advective_heat(f, t, flow);
        }
        let m = &self.mesh;
        let (mut max, mut sq) = (0.0f64, 0.0);
        for j in 0..m.ny {
            for i in 0..m.nx {
                let k = m.index(i, j);
                let v = m.volume(i, j);
                res[k] = v * (h[k] - self.enthalpy[k]) / dt - flow[k];
                let r = res[k] * dt / (v * self.rho_c_min);
                max = max.max(r.abs());
                sq += r * r;
            }
        }
        if !sq.is_finite() {
            return Ok((f64::INFINITY, f64::INFINITY));
        }
        Ok((max, sq))
    }

    /// One backward Euler sub-step of `dt` s. On success the state is advanced
    /// (except `time`) and the Newton iteration count returned; on failure the
    /// state is untouched.
    pub(super) fn substep(&mut self, dt: f64) -> Result<usize, String> {
        if self.melt.is_some() {
            return self.coupled_substep(dt);
        }
        let e = self.solve_energy(dt)?;
        self.advected_heat_in += dt * e.advected_heat;
        self.accept(e.enthalpy, dt, dt * e.boundary_heat, None);
        Ok(e.iterations)
    }

    /// Newton solve of the backward Euler energy step (2.3) of `dt` s with the
    /// current face fluxes and cell closure, and the conservative update. Changes
    /// nothing but the solver scratch.
    pub(super) fn solve_energy(&mut self, dt: f64) -> Result<EnergySolution, String> {
        let c = self.conductances();
        // The fluxes are fixed within a sub-step: the advection part of the
        // Jacobian is computed once.
        let adv = self.fluxes.as_ref().map(|f| self.advection_coefficients(f));
        self.prepare_jacobian_solver(dt, &c, adv.as_ref())?;
        let tol = self.numerics.tolerance;
        let max_it = self.numerics.max_iterations;
        let (s, iterations, max_r) = self.newton(dt, &c, adv.as_ref())?;
        let converged = max_r <= tol;
        // With transported solutes the closure's T(H) has kinks where a cell changes
        // branch (on/off the eutectic plateau), and Newton can stall just above the
        // tolerance; up to RELAXED_FACTOR × tolerance the step is accepted and counted
        // (the conservative update keeps the energy balance exact whatever the
        // residual; the residual is the temperature mismatch it leaves, in K).
        let relaxed =
            !converged && max_r <= RELAXED_FACTOR * tol && self.transported_solutes().is_some();
        if !converged && !relaxed {
            return Err(format!(
                "no convergence in {max_it} Newton iterations (largest residual {max_r:.3e} K > tolerance {tol:e} K)"
            ));
        }
        let mut flow = s.flow;
        let (enthalpy, boundary_heat, advected_heat) =
            self.conservative_update(&c, dt, &s.t, &mut flow)?;
        Ok(EnergySolution {
            enthalpy,
            boundary_heat,
            advected_heat,
            iterations,
            relaxed,
        })
    }

    /// The band LU needs a column diagonally dominant Jacobian. Column k's sum is
    /// V/Δt + (G_b + A_in − A_out) dT/dH_k with 0 ≤ dT/dH ≤ 1/ρc_min; the upwind
    /// advection can make A_in < A_out (a cell passing on an open wall's inflow),
    /// so the pivoting LU is used when that could break the dominance.
    fn needs_pivoting(&self, dt: f64, c: &Conductances, adv: Option<&Advection>) -> bool {
        let n = self.mesh.len();
        let nx = self.mesh.nx;
        adv.is_some_and(|(a_in, a_out)| {
            (0..n).any(|k| {
                let (i, j) = (k % nx, k / nx);
                let out: f64 = a_out[4 * k..4 * k + 4].iter().sum();
                let margin = (c.boundary[k] + a_in[k] - out).min(0.0) / self.rho_c_min;
                self.mesh.volume(i, j) / dt + margin < 0.0
            })
        })
    }

    /// Builds the Jacobian's LU scratch when missing or of the wrong kind
    /// ([`Self::needs_pivoting`]).
    fn prepare_jacobian_solver(
        &mut self,
        dt: f64,
        c: &Conductances,
        adv: Option<&Advection>,
    ) -> Result<(), String> {
        let (nx, ny) = (self.mesh.nx, self.mesh.ny);
        let pivoting = self.needs_pivoting(dt, c, adv);
        if self
            .scratch
            .0
            .as_ref()
            .is_none_or(|lu| pivoting != lu.is_pivoting())
        {
            let lu = if pivoting {
                JacobianSolver::with_pivoting(nx, ny)
            } else {
                JacobianSolver::new(nx, ny)
            }
            .map_err(|e| e.to_string())?;
            self.scratch.0 = Some(Box::new(lu));
        }
        Ok(())
    }

    /// Newton iterations on the (2.3) residual from the predicted enthalpy until
    /// the largest scaled residual is within the tolerance or the iteration cap:
    /// the final iterate, the iteration count and its largest residual (K).
    fn newton(
        &mut self,
        dt: f64,
        c: &Conductances,
        adv: Option<&Advection>,
    ) -> Result<(NewtonState, usize, f64), String> {
        let tol = self.numerics.tolerance;
        let max_it = self.numerics.max_iterations;
        let mut s = NewtonState::new(self.predicted_enthalpy(dt));
        // The previous Newton iterate: secant slopes where T(H) decreases.
        let transported = self.transported_solutes().is_some();
        let (mut max_r, mut sq) =
            self.residual(c, dt, &s.h, &mut s.t, &mut s.dtdh, &mut s.flow, &mut s.res)?;
        let mut iterations = 0;
        let mut converged = max_r <= tol;
        while !converged && iterations < max_it {
            iterations += 1;
            // The scratch was built above and is only dropped by clone/deserialize.
            let Some(lu) = self.scratch.0.as_deref_mut() else {
                return Err("solver scratch missing".into());
            };
            assemble_jacobian(lu, &self.mesh, c, dt, &s.dtdh, adv);
            for k in 0..s.h.len() {
                s.delta[k] = -s.res[k];
            }
            lu.factorize_and_solve(&mut s.delta)
                .map_err(|e| e.to_string())?;
            if s.delta.iter().any(|d| !d.is_finite()) {
                return Err("non-finite Newton update".into());
            }
            s.h_prev.copy_from_slice(&s.h);
            s.t_prev.copy_from_slice(&s.t);
            (max_r, sq) = self.line_search(c, dt, sq, &mut s)?;
            if !sq.is_finite() {
                return Err("non-finite residual".into());
            }
            converged = max_r <= tol;
            if transported {
                s.secant_slopes();
            }
        }
        Ok((s, iterations, max_r))
    }

    /// Predictor: the last sub-step's rate ∂H/∂t extrapolated (a starting guess
    /// only; the converged solution does not depend on it beyond the tolerance).
    fn predicted_enthalpy(&self, dt: f64) -> Vec<f64> {
        self.enthalpy
            .iter()
            .zip(&self.enthalpy_rate)
            .map(|(h, r)| h + dt * r)
            .collect()
    }

    /// Backtracking line search on Σ r² along the Newton update `s.delta`; the
    /// iterate's new (max |r|, Σ r²).
    fn line_search(
        &self,
        c: &Conductances,
        dt: f64,
        sq: f64,
        s: &mut NewtonState,
    ) -> Result<(f64, f64), String> {
        let tol = self.numerics.tolerance;
        let n = s.h.len();
        let mut alpha = 1.0;
        for _ in 0..LINE_SEARCH_STEPS {
            for k in 0..n {
                s.trial[k] = s.h[k] + alpha * s.delta[k];
            }
            let (m2, s2) = self.residual(
                c,
                dt,
                &s.trial,
                &mut s.t,
                &mut s.dtdh,
                &mut s.flow,
                &mut s.res,
            )?;
            if s2 < sq || m2 <= tol {
                std::mem::swap(&mut s.h, &mut s.trial);
                return Ok((m2, s2));
            }
            alpha *= 0.5;
        }
        // No decrease: take the full step anyway (piecewise-linear kinks can
        // need it); the iteration cap bounds the cost.
        for k in 0..n {
            s.h[k] += s.delta[k];
        }
        self.residual(c, dt, &s.h, &mut s.t, &mut s.dtdh, &mut s.flow, &mut s.res)
    }

    /// Conservative update with the converged temperatures `t`: ΣV ΔH = Δt Σ_b Q_b
    /// (+ the advected heat, recorded from the same fluxes). Returns the new
    /// enthalpy, the boundary heat rate and the advected heat rate (W/m).
    fn conservative_update(
        &self,
        c: &Conductances,
        dt: f64,
        t: &[f64],
        flow: &mut [f64],
    ) -> Result<(Vec<f64>, f64, f64), String> {
        let n = self.mesh.len();
        self.heat_flow(c, t, flow);
        let mut q_adv = 0.0;
        if let Some(f) = &self.fluxes {
            let mut adv = vec![0.0; n];
            self.advective_heat(f, t, &mut adv);
            for k in 0..n {
                flow[k] += adv[k];
                q_adv += adv[k];
            }
        }
        let m = &self.mesh;
        let mut new_h = vec![0.0; n];
        for j in 0..m.ny {
            for i in 0..m.nx {
                let k = m.index(i, j);
                new_h[k] = self.enthalpy[k] + dt * flow[k] / m.volume(i, j);
            }
        }
        let mut q_in = 0.0;
        for k in 0..n {
            q_in += c.source[k] - c.boundary[k] * t[k];
        }
        if new_h.iter().any(|v| !v.is_finite()) || !q_in.is_finite() || !q_adv.is_finite() {
            return Err("non-finite enthalpy".into());
        }
        Ok((new_h, q_in, q_adv))
    }

    /// Temperature, liquid fraction and dT/dH of cell `k` at enthalpy `h`: the
    /// alloy's table, or with transported solutes the cell's local-equilibrium
    /// closure at its current composition.
    fn cell_state(&self, k: usize, h: f64) -> Result<State, String> {
        match self.transported_solutes() {
            Some(sol) => sol
                .closure
                .state(&sol.field, k, h)
                .map(|c| c.state())
                .map_err(|e| e.to_string()),
            None => Ok(self.table.state(h)),
        }
    }

    /// Installs the new enthalpy and updates the derived fields and histories;
    /// `states` are the cells' closure states at `new_h` when solutes are
    /// transported (else the table is used).
    pub(super) fn accept(
        &mut self,
        new_h: Vec<f64>,
        dt: f64,
        heat_in: f64,
        states: Option<&[State]>,
    ) {
        let t_n = self.time;
        let (h_liq, h_sol, h_ny) = (
            self.table.liquid_enthalpy(),
            self.table.solid_enthalpy(),
            self.h_niyama,
        );
        // Liquidus and end-of-solidification enthalpies per cell: the table's, or
        // with transported solutes those of each cell's own composition.
        let levels: Option<Vec<(f64, f64)>> = self
            .transported_solutes()
            .filter(|_| states.is_some())
            .map(|sol| {
                (0..self.mesh.len())
                    .map(|k| sol.enthalpy_levels(k, self.temperature[k]))
                    .collect()
            });
        let old_h = std::mem::replace(&mut self.enthalpy, new_h);
        for k in 0..old_h.len() {
            self.enthalpy_rate[k] = (self.enthalpy[k] - old_h[k]) / dt;
            let s = match states {
                Some(st) => st[k],
                None => self.table.state(self.enthalpy[k]),
            };
            self.cooling_rate[k] = -(s.temperature - self.temperature[k]) / dt;
            self.temperature[k] = s.temperature;
            self.liquid_fraction[k] = s.liquid_fraction;
        }
        self.update_gradient();
        self.boundary_heat_in += heat_in;
        // Crossing time of an enthalpy level inside the sub-step (linear in H).
        let crossing = |h0: f64, h1: f64, level: f64| {
            let f = if h0 > h1 {
                ((h0 - level) / (h0 - h1)).clamp(0.0, 1.0)
            } else {
                1.0
            };
            t_n + f * dt
        };
        let mut all_solid = true;
        for k in 0..old_h.len() {
            let (h0, h1) = (old_h[k], self.enthalpy[k]);
            let (h_liq, h_sol) = levels.as_ref().map_or((h_liq, h_sol), |l| l[k]);
            let h1 = if levels.is_some() && self.liquid_fraction[k] <= 0.0 {
                h1.min(h_sol) // fully solid by the closure: the level is reached
            } else {
                h1
            };
            if self.t_liquidus[k] < 0.0 && h1 < h_liq {
                self.t_liquidus[k] = crossing(h0, h1, h_liq);
            }
            if self.niyama[k] < 0.0 && h1 <= h_ny {
                // Niyama G/√Ṫ at the threshold T_sol + 0.1 (T_liq − T_sol).
                self.niyama[k] =
                    self.gradient[k] / self.cooling_rate[k].max(MIN_COOLING_RATE).sqrt();
            }
            if self.t_solid[k] < 0.0 && h1 <= h_sol {
                self.t_solid[k] = crossing(h0, h1, h_sol);
                self.solidification_time[k] = self.t_solid[k] - self.t_liquidus[k].max(0.0);
            }
            all_solid &= self.t_solid[k] >= 0.0;
        }
        if all_solid && self.solidification_end_time < 0.0 {
            self.solidification_end_time = self.t_solid.iter().copied().fold(0.0, f64::max);
        }
    }

    /// Temperature of the melt entering through an open wall: the wall temperature of
    /// a `fixed` wall, else `None` (the cell's own temperature: no advective heat).
    fn inflow_temperature(&self, wall: usize) -> Option<f64> {
        let w = &self.walls[wall];
        (w.kind == WallKind::Fixed).then_some(w.temperature)
    }

    /// Adds the upwind advection of (2.3), `−ρl cl Σ_{inflow f} |F_f| (T_P − T_up)`,
    /// to the net heat flow of each cell (W/m).
    fn advective_heat(&self, f: &FaceFluxes, t: &[f64], out: &mut [f64]) {
        let m = &self.mesh;
        let (nx, ny) = (m.nx, m.ny);
        let rc = self.alloy.rho_l * self.alloy.c_l;
        // Face between upwind cell `from` (or a wall) and downwind cell `to`.
        let mut exchange = |to: usize, t_up: f64, q: f64| out[to] -= rc * q * (t[to] - t_up);
        for j in 0..ny {
            for i in 0..=nx {
                let q = f.x_face(m, i, j);
                if q > 0.0 && i > 0 && i < nx {
                    exchange(m.index(i, j), t[m.index(i - 1, j)], q);
                } else if q < 0.0 && i > 0 && i < nx {
                    exchange(m.index(i - 1, j), t[m.index(i, j)], -q);
                } else if q > 0.0 && i == 0 {
                    if let Some(tw) = self.inflow_temperature(LEFT) {
                        exchange(m.index(0, j), tw, q);
                    }
                } else if q < 0.0 && i == nx {
                    if let Some(tw) = self.inflow_temperature(RIGHT) {
                        exchange(m.index(nx - 1, j), tw, -q);
                    }
                }
            }
        }
        for j in 0..=ny {
            for i in 0..nx {
                let q = f.y_face(m, i, j);
                if q > 0.0 && j > 0 && j < ny {
                    exchange(m.index(i, j), t[m.index(i, j - 1)], q);
                } else if q < 0.0 && j > 0 && j < ny {
                    exchange(m.index(i, j - 1), t[m.index(i, j)], -q);
                } else if q > 0.0 && j == 0 {
                    if let Some(tw) = self.inflow_temperature(BOTTOM) {
                        exchange(m.index(i, 0), tw, q);
                    }
                } else if q < 0.0 && j == ny {
                    if let Some(tw) = self.inflow_temperature(TOP) {
                        exchange(m.index(i, ny - 1), tw, -q);
                    }
                }
            }
        }
    }

    /// Jacobian coefficients of the advection (W/(m K)): per cell the total inflow
    /// `ρl cl Σ_in |F|` (diagonal), and per cell and direction (west, east, south,
    /// north) the outflow `ρl cl F` into that neighbour (its column entry).
    fn advection_coefficients(&self, f: &FaceFluxes) -> (Vec<f64>, Vec<f64>) {
        let m = &self.mesh;
        let (nx, ny) = (m.nx, m.ny);
        let rc = self.alloy.rho_l * self.alloy.c_l;
        let mut inflow = vec![0.0; m.len()];
        let mut outflow = vec![0.0; 4 * m.len()];
        for j in 0..ny {
            for i in 0..=nx {
                let q = rc * f.x_face(m, i, j);
                if i > 0 && i < nx {
                    let (w, e) = (m.index(i - 1, j), m.index(i, j));
                    if q > 0.0 {
                        inflow[e] += q;
                        outflow[4 * w + EAST] += q;
                    } else {
                        inflow[w] -= q;
                        outflow[4 * e + WEST] -= q;
                    }
                } else if i == 0 && q > 0.0 && self.inflow_temperature(LEFT).is_some() {
                    inflow[m.index(0, j)] += q;
                } else if i == nx && q < 0.0 && self.inflow_temperature(RIGHT).is_some() {
                    inflow[m.index(nx - 1, j)] -= q;
                }
            }
        }
        for j in 0..=ny {
            for i in 0..nx {
                let q = rc * f.y_face(m, i, j);
                if j > 0 && j < ny {
                    let (s, n) = (m.index(i, j - 1), m.index(i, j));
                    if q > 0.0 {
                        inflow[n] += q;
                        outflow[4 * s + NORTH] += q;
                    } else {
                        inflow[s] -= q;
                        outflow[4 * n + SOUTH] -= q;
                    }
                } else if j == 0 && q > 0.0 && self.inflow_temperature(BOTTOM).is_some() {
                    inflow[m.index(i, 0)] += q;
                } else if j == ny && q < 0.0 && self.inflow_temperature(TOP).is_some() {
                    inflow[m.index(i, ny - 1)] -= q;
                }
            }
        }
        (inflow, outflow)
    }

    /// |∇T| per cell from flux-continuous face temperatures (K/m).
    pub(super) fn update_gradient(&mut self) {
        let m = &self.mesh;
        let (nx, ny) = (m.nx, m.ny);
        let t = &self.temperature;
        let kappa: Vec<f64> = self
            .liquid_fraction
            .iter()
            .map(|&g| self.alloy.conductivity(g))
            .collect();
        // Face temperature between P and N: (κ_P/d_P T_P + κ_N/d_N T_N) / (κ_P/d_P + κ_N/d_N).
        let face = |p: usize, dp: f64, q: usize, dq: f64| {
            let (a, b) = (kappa[p] / dp, kappa[q] / dq);
            (a * t[p] + b * t[q]) / (a + b)
        };
        let wall_face = |p: usize, d: f64, wall: &Wall| match wall.kind {
            WallKind::Insulated => t[p],
            WallKind::Fixed => wall.temperature,
            WallKind::Convective => {
                if wall.htc <= 0.0 {
                    t[p]
                } else {
                    // Film and half cell in series: T_f = T_P + (T_b − T_P) (d/κ)/(1/h + d/κ).
                    let r = d / kappa[p];
                    t[p] + (wall.temperature - t[p]) * r / (1.0 / wall.htc + r)
                }
            }
        };
        for j in 0..ny {
            for i in 0..nx {
                let p = m.index(i, j);
                let (hx, hy) = (0.5 * m.dx[i], 0.5 * m.dy[j]);
                let tw = if i > 0 {
                    face(p, hx, p - 1, 0.5 * m.dx[i - 1])
                } else {
                    wall_face(p, hx, &self.walls[LEFT])
                };
                let te = if i + 1 < nx {
                    face(p, hx, p + 1, 0.5 * m.dx[i + 1])
                } else {
                    wall_face(p, hx, &self.walls[RIGHT])
                };
                let ts = if j > 0 {
                    face(p, hy, p - nx, 0.5 * m.dy[j - 1])
                } else {
                    wall_face(p, hy, &self.walls[BOTTOM])
                };
                let tn = if j + 1 < ny {
                    face(p, hy, p + nx, 0.5 * m.dy[j + 1])
                } else {
                    wall_face(p, hy, &self.walls[TOP])
                };
                let gx = (te - tw) / m.dx[i];
                let gy = (tn - ts) / m.dy[j];
                self.gradient[p] = (gx * gx + gy * gy).sqrt();
            }
        }
    }
}

/// Jacobian coefficients of the advection (W/(m K)): per cell the inflow, per cell
/// and direction the outflow ([`CastingSimulation::advection_coefficients`]).
type Advection = (Vec<f64>, Vec<f64>);

/// The iterate and scratch of the energy Newton solve, per cell.
struct NewtonState {
    /// Enthalpy iterate (J/m³).
    h: Vec<f64>,
    /// Temperature (K) and dT/dH at the last residual evaluation.
    t: Vec<f64>,
    dtdh: Vec<f64>,
    /// Heat flow into the cell (W/m) and the residual (W/m).
    flow: Vec<f64>,
    res: Vec<f64>,
    /// Line-search trial enthalpy and the Newton update.
    trial: Vec<f64>,
    delta: Vec<f64>,
    /// The previous Newton iterate, for the secant slopes.
    h_prev: Vec<f64>,
    t_prev: Vec<f64>,
}

impl NewtonState {
    /// Starting at enthalpy `h`, every other field 0.
    fn new(h: Vec<f64>) -> Self {
        let n = h.len();
        Self {
            h,
            t: vec![0.0; n],
            dtdh: vec![0.0; n],
            flow: vec![0.0; n],
            res: vec![0.0; n],
            trial: vec![0.0; n],
            delta: vec![0.0; n],
            h_prev: vec![0.0; n],
            t_prev: vec![0.0; n],
        }
    }

    /// The closure reports dT/dH clamped at 0 (an M-matrix Jacobian), but
    /// with transported solutes T(H) can decrease: a cell freezing the last
    /// of a hypereutectic liquid at fixed solute contents (the lumped
    /// eutectic-and-primary branch of crate::casting::solute) dilutes its Mg as the
    /// denser solid forms, and its eutectic temperature rises. With the
    /// slope taken as 0 Newton contracts only linearly there (measured on
    /// the accurate plate: side-wall cells at g_l ≈ 0.01, factor 0.77 per
    /// iteration, 30 iterations leaving 2e-4 K of a 1e-5 K tolerance). Such
    /// cells use the secant slope of the last Newton step in the next
    /// Jacobian, limited for the band LU ([`assemble_jacobian`]). Only the
    /// Jacobian changes: the converged solution is the same.
    fn secant_slopes(&mut self) {
        for k in 0..self.h.len() {
            let dh = self.h[k] - self.h_prev[k];
            if self.dtdh[k] == 0.0 && dh != 0.0 {
                self.dtdh[k] = ((self.t[k] - self.t_prev[k]) / dh).min(0.0);
            }
        }
    }
}

/// J_ik = ∂R_i/∂H_k = V_i/Δt δ_ik + (S_i δ_ik − G_ik) dT/dH_k, plus the upwind
/// advection ρl cl (A_in,i δ_ik − F_{k→i}) dT/dH_k, of the (2.3) residual, into `lu`.
fn assemble_jacobian(
    lu: &mut JacobianSolver,
    mesh: &Mesh,
    c: &Conductances,
    dt: f64,
    dtdh: &[f64],
    adv: Option<&Advection>,
) {
    let (nx, ny) = (mesh.nx, mesh.ny);
    // Advective coupling of column k into its neighbour in direction `dir`.
    let out_to = |k: usize, dir: usize| adv.map_or(0.0, |(_, a)| a[4 * k + dir]);
    lu.begin();
    for j in 0..ny {
        for i in 0..nx {
            let k = mesh.index(i, j);
            let inflow = adv.map_or(0.0, |(a, _)| a[k]);
            // A negative slope (NewtonState::secant_slopes) only as far as column k
            // stays diagonally dominant, which the band LU needs: the diagonal
            // V/Δt − (sum + inflow)|d| must exceed the off-diagonal
            // (sum − G_b + Σ_f F_out,f)|d|; with margin,
            // |d| (2 sum + inflow + Σ_f F_out,f) ≤ NEGATIVE_SLOPE_MARGIN V/Δt.
            let d = if dtdh[k] < 0.0 {
                let out: f64 = (0..4).map(|dir| out_to(k, dir)).sum();
                let bound = NEGATIVE_SLOPE_MARGIN * mesh.volume(i, j)
                    / (dt * (2.0 * c.sum[k] + inflow + out));
                dtdh[k].max(-bound)
            } else {
                dtdh[k]
            };
            lu.set(k, k, mesh.volume(i, j) / dt + (c.sum[k] + inflow) * d);
            if i > 0 {
                lu.set(
                    k - 1,
                    k,
                    -(c.gx[j * (nx - 1) + i - 1] + out_to(k, WEST)) * d,
                );
            }
            if i + 1 < nx {
                lu.set(k + 1, k, -(c.gx[j * (nx - 1) + i] + out_to(k, EAST)) * d);
            }
            if j > 0 {
                lu.set(k - nx, k, -(c.gy[(j - 1) * nx + i] + out_to(k, SOUTH)) * d);
            }
            if j + 1 < ny {
                lu.set(k + nx, k, -(c.gy[j * nx + i] + out_to(k, NORTH)) * d);
            }
        }
    }
}
