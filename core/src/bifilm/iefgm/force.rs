//! The hydrodynamic force and torque on the solid, two ways (issue 18).
//!
//! **From the interaction force** (PHYSICS.md part B, (3.3)/(3.19)–(3.21)): the whole
//! domain is fluid, the body's region included, so the force the outer fluid puts on
//! the body is what changes the momentum of the fluid inside it less what the solid
//! puts on that fluid (Uhlmann 2005, eq. (25)):
//!
//! ```text
//! F_h = d/dt ∫_body ρf v dA − Σ_k F_k^FSI,   T_h = d/dt ∫_body r × ρf v dA − Σ_k r_k × F_k^FSI,
//! ```
//!
//! with Σ_k F_k^FSI = −Σ_I f^FSI,s_I the total force on the fluid (action–reaction,
//! checked every step) and r about the body's centroid. The fluid carries no
//! hydrostatic ρf g (docs/NUMERICS.md, "Penalty/SUPG fluid"), so F_h is the force
//! beyond the hydrostatic buoyancy: a body settling at its plateau has
//! F_h = −(ρs − ρf) V g, its buoyant weight.
//!
//! **From a control-volume momentum balance** around the body (the rectangle of mesh
//! lines [`ControlVolume`], a few fluid spacings outside every node the coupling
//! touches): the fluid's momentum equation (3.4) over the box,
//!
//! ```text
//! F_h = ∮_S (σ·n − ρf v (v·n)) ds − d/dt ∫_CV ρf v dA + d/dt ∫_body ρf v dA,
//! ```
//!
//! with σ = −p I + μ(∇v + ∇vᵀ), p the element pressure −λ∇·v; the two neighbouring
//! elements' tractions averaged on each edge, 2-point Gauss, v^{n+1} (the backward-Euler
//! state). It is an independent estimate: it never reads the interaction force, and it
//! differs from the first by the strong form's O(h) error on the box (the Q1–P0
//! pressure and the element gradients) and the SUPG terms of the discrete equations.

use super::coupling::{self, RigidMotion};
use super::{bounding_box, CouplingMode, IefgmSimulation, IefgmStepReport, HOLD_PENALTY};
use crate::flow::FluidSolver;
use crate::numerics::node_mesh::NodeMesh;
use serde::{Deserialize, Serialize};

/// Fluid spacings between the coupling's reach and the control volume's boundary.
pub const CV_MARGIN: f64 = 2.0;

/// The force and torque on the solid after a step (per metre of depth).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BodyForce {
    /// F_h from the interaction force (N/m).
    pub force: [f64; 2],
    /// T_h about the centroid from the interaction force (N m/m).
    pub torque: f64,
    /// F_h from the control-volume balance (N/m).
    pub cv_force: [f64; 2],
    /// T_h about the centroid from the control-volume balance (N m/m).
    pub cv_torque: f64,
    /// p(c − R e_x) − p(c + R e_x) (Pa): the pressure difference across the solid
    /// along x, R half its initial frontal width (the Schäfer–Turek Δp).
    pub pressure_difference: f64,
}

/// The rate of change of the momentum and angular momentum of the fluid inside the
/// body, d/dt ∫_body ρf v and d/dt ∫_body r × ρf v ((N/m, N m/m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InnerRate {
    /// d/dt ∫ ρf v (N/m).
    pub momentum: [f64; 2],
    /// d/dt ∫ r × ρf v (N m/m).
    pub angular: f64,
}

impl InnerRate {
    /// Of a rigid motion: the fluid mass `mass` ρf V (kg/m) and polar moment `inertia`
    /// (kg m) inside the body, the rigid velocities (U_x, U_y, ω) before and after a step
    /// of `dt` (s).
    pub fn rigid(mass: f64, inertia: f64, before: [f64; 3], after: [f64; 3], dt: f64) -> Self {
        Self {
            momentum: [
                mass * (after[0] - before[0]) / dt,
                mass * (after[1] - before[1]) / dt,
            ],
            angular: inertia * (after[2] - before[2]) / dt,
        }
    }

    /// Of particles with fluid masses `mass` ρf V_I (kg/m) at `x` (m), velocities
    /// `before` and `after` a step of `dt` (s), moments about `about` (m).
    pub fn particles(
        mass: &[f64],
        x: &[[f64; 2]],
        before: &[[f64; 2]],
        after: &[[f64; 2]],
        about: [f64; 2],
        dt: f64,
    ) -> Self {
        let mut out = Self::default();
        for (((m, p), u0), u1) in mass.iter().zip(x).zip(before).zip(after) {
            let a = [m * (u1[0] - u0[0]) / dt, m * (u1[1] - u0[1]) / dt];
            out.momentum[0] += a[0];
            out.momentum[1] += a[1];
            out.angular += cross([p[0] - about[0], p[1] - about[1]], a);
        }
        out
    }

    /// F_h, T_h from the force and torque on the fluid (`on_fluid`, `torque_on_fluid`):
    /// the module doc's first formula.
    pub fn hydrodynamic(&self, on_fluid: [f64; 2], torque_on_fluid: f64) -> ([f64; 2], f64) {
        (
            [
                self.momentum[0] - on_fluid[0],
                self.momentum[1] - on_fluid[1],
            ],
            self.angular - torque_on_fluid,
        )
    }
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Σ_k (x_k − c) × F_k (N m/m): the torque of nodal loads `loads` about `about`.
pub fn nodal_torque(mesh: &NodeMesh, loads: &[[f64; 2]], about: [f64; 2]) -> f64 {
    loads
        .iter()
        .enumerate()
        .map(|(k, f)| {
            let p = mesh.node_xy(k);
            cross([p[0] - about[0], p[1] - about[1]], *f)
        })
        .sum()
}

/// A rectangle of mesh lines: elements i0 ≤ i < i1, j0 ≤ j < j1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ControlVolume {
    /// First and one-past-last element column.
    pub i: (usize, usize),
    /// First and one-past-last element row.
    pub j: (usize, usize),
}

/// Bilinear shape functions and their x, y derivatives on an `hx` × `hy` rectangle at
/// local coordinates (s, t) ∈ [0, 1]², nodes in [`NodeMesh::element_nodes`] order.
fn bilinear(s: f64, t: f64, hx: f64, hy: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
    (
        [(1.0 - s) * (1.0 - t), s * (1.0 - t), s * t, (1.0 - s) * t],
        [-(1.0 - t) / hx, (1.0 - t) / hx, t / hx, -t / hx],
        [-(1.0 - s) / hy, -s / hy, s / hy, (1.0 - s) / hy],
    )
}

/// First index whose line lies at or beyond `v` along `lines` (clamped to [0, n]).
fn line_at_or_after(lines: &[f64], v: f64) -> usize {
    lines.partition_point(|&c| c < v).min(lines.len() - 1)
}

impl ControlVolume {
    /// The smallest mesh-line rectangle containing the box `lo`–`hi` (m) grown by
    /// `margin` (m), kept one element inside the domain where it can be (so that every
    /// edge has an element on both sides).
    pub fn around(mesh: &NodeMesh, lo: [f64; 2], hi: [f64; 2], margin: f64) -> Self {
        let span = |lines: &[f64], a: f64, b: f64| {
            let n = lines.len() - 1;
            let first = line_at_or_after(lines, a - margin).saturating_sub(1).max(1);
            let last = line_at_or_after(lines, b + margin).min(n - 1);
            (first.min(last.saturating_sub(1)), last.max(first + 1))
        };
        Self {
            i: span(mesh.xs(), lo[0], hi[0]),
            j: span(mesh.ys(), lo[1], hi[1]),
        }
    }

    fn contains(&self, i: usize, j: usize) -> bool {
        (self.i.0..self.i.1).contains(&i) && (self.j.0..self.j.1).contains(&j)
    }

    /// F_h and T_h about `about` (module doc, second formula) of the fluid after a
    /// step of `dt` (s) from `v_old` (interleaved nodal velocities, m/s), with `inner`
    /// the rate of change of the fluid's momentum inside the body.
    pub fn force(
        &self,
        fluid: &FluidSolver,
        v_old: &[f64],
        dt: f64,
        about: [f64; 2],
        inner: &InnerRate,
    ) -> ([f64; 2], f64) {
        let mesh = fluid.mesh();
        let rho = fluid.properties().density;
        let pressure = fluid.element_pressure();
        let v = fluid.velocity();
        let (mut f, mut t) = ([0.0; 2], 0.0);
        // − d/dt ∫_CV ρ v (2 × 2 Gauss).
        let g = [0.5 - 0.5 / 3f64.sqrt(), 0.5 + 0.5 / 3f64.sqrt()];
        for j in self.j.0..self.j.1 {
            for i in self.i.0..self.i.1 {
                let e = j * mesh.nx() + i;
                let (x0, y0, hx, hy) = mesh.element_box(e);
                let nodes = mesh.element_nodes(e);
                for (s, tt) in g.iter().flat_map(|&s| g.iter().map(move |&t| (s, t))) {
                    let (n, _, _) = bilinear(s, tt, hx, hy);
                    let mut dv = [0.0; 2];
                    for a in 0..4 {
                        for c in 0..2 {
                            dv[c] += n[a] * (v[2 * nodes[a] + c] - v_old[2 * nodes[a] + c]);
                        }
                    }
                    let w = 0.25 * hx * hy * rho / dt;
                    let r = [x0 + s * hx - about[0], y0 + tt * hy - about[1]];
                    f[0] -= w * dv[0];
                    f[1] -= w * dv[1];
                    t -= w * cross(r, dv);
                    // + ∫_CV f_b: the fluid's own body force (the Boussinesq buoyancy
                    // under heat; 0 isothermal), the body's share taken off by the
                    // caller with the interaction estimate's.
                    let mut fb = [0.0; 2];
                    for a in 0..4 {
                        for c in 0..2 {
                            fb[c] += n[a] * fluid.body_force[nodes[a]][c];
                        }
                    }
                    let wb = 0.25 * hx * hy;
                    f[0] += wb * fb[0];
                    f[1] += wb * fb[1];
                    t += wb * cross(r, fb);
                }
            }
        }
        let (sf, st) = self.surface(mesh, fluid, &pressure, about);
        let f = [
            f[0] + sf[0] + inner.momentum[0],
            f[1] + sf[1] + inner.momentum[1],
        ];
        (f, t + st + inner.angular)
    }

    /// ∮_S (σ·n − ρ v (v·n)) ds and its moment about `about`: each edge of the box at
    /// its two Gauss points, the tractions of the elements on both sides averaged.
    fn surface(
        &self,
        mesh: &NodeMesh,
        fluid: &FluidSolver,
        pressure: &[f64],
        about: [f64; 2],
    ) -> ([f64; 2], f64) {
        let (mut f, mut t) = ([0.0; 2], 0.0);
        let g = [0.5 - 0.5 / 3f64.sqrt(), 0.5 + 0.5 / 3f64.sqrt()];
        let (nx, ny) = (mesh.nx(), mesh.ny());
        // (inside element (i, j), outward normal, the edge's local coordinate at a
        // Gauss point g as (s, t) in the inside element and in the outside one).
        let mut edges: Vec<(usize, usize, [f64; 2])> = Vec::new();
        for i in self.i.0..self.i.1 {
            edges.push((i, self.j.0, [0.0, -1.0]));
            edges.push((i, self.j.1 - 1, [0.0, 1.0]));
        }
        for j in self.j.0..self.j.1 {
            edges.push((self.i.0, j, [-1.0, 0.0]));
            edges.push((self.i.1 - 1, j, [1.0, 0.0]));
        }
        for (i, j, n) in edges {
            let (io, jo) = (i as i64 + n[0] as i64, j as i64 + n[1] as i64);
            let outside = (io >= 0 && jo >= 0 && (io as usize) < nx && (jo as usize) < ny)
                .then_some((io as usize, jo as usize))
                .filter(|&(a, b)| !self.contains(a, b));
            let e_in = j * nx + i;
            let (x0, y0, hx, hy) = mesh.element_box(e_in);
            let length = if n[0] != 0.0 { hy } else { hx };
            for &gp in &g {
                // Local coordinates of the Gauss point on the edge in the inside element.
                let (s, tt) = match (n[0] as i64, n[1] as i64) {
                    (0, -1) => (gp, 0.0),
                    (0, _) => (gp, 1.0),
                    (-1, _) => (0.0, gp),
                    _ => (1.0, gp),
                };
                let point = [x0 + s * hx, y0 + tt * hy];
                let mut traction = element_traction(mesh, fluid, pressure, e_in, s, tt, n);
                if let Some((a, b)) = outside {
                    // The same point seen from the neighbour: s or t flips 0 ↔ 1.
                    let (so, to) = if n[0] != 0.0 {
                        (1.0 - s, tt)
                    } else {
                        (s, 1.0 - tt)
                    };
                    let out = element_traction(mesh, fluid, pressure, b * nx + a, so, to, n);
                    traction = [0.5 * (traction[0] + out[0]), 0.5 * (traction[1] + out[1])];
                }
                let w = 0.5 * length;
                let r = [point[0] - about[0], point[1] - about[1]];
                f[0] += w * traction[0];
                f[1] += w * traction[1];
                t += w * cross(r, traction);
            }
        }
        (f, t)
    }
}

/// σ·n − ρ v (v·n) (N/m²) at local (s, t) of element `e`, from that element's velocity
/// gradient and pressure.
fn element_traction(
    mesh: &NodeMesh,
    fluid: &FluidSolver,
    pressure: &[f64],
    e: usize,
    s: f64,
    t: f64,
    n: [f64; 2],
) -> [f64; 2] {
    let (_, _, hx, hy) = mesh.element_box(e);
    let (shape, dx, dy) = bilinear(s, t, hx, hy);
    let nodes = mesh.element_nodes(e);
    let v = fluid.velocity();
    let (mut u, mut grad) = ([0.0; 2], [[0.0; 2]; 2]);
    for a in 0..4 {
        for c in 0..2 {
            let va = v[2 * nodes[a] + c];
            u[c] += shape[a] * va;
            grad[c][0] += dx[a] * va;
            grad[c][1] += dy[a] * va;
        }
    }
    let props = fluid.properties();
    let (mu, rho, p) = (props.viscosity, props.density, pressure[e]);
    let un = u[0] * n[0] + u[1] * n[1];
    let mut out = [0.0; 2];
    for c in 0..2 {
        // σ_cd n_d = −p n_c + μ (∂_d v_c + ∂_c v_d) n_d
        let viscous: f64 = (0..2).map(|d| (grad[c][d] + grad[d][c]) * n[d]).sum();
        out[c] = -p * n[c] + mu * viscous - rho * u[c] * un;
    }
    out
}

/// The pressure (Pa) at `x` (m): the element pressures averaged to the nodes (area
/// weights) and interpolated bilinearly.
pub fn pressure_at(mesh: &NodeMesh, pressure: &[f64], x: [f64; 2]) -> f64 {
    let (xs, ys) = (mesh.xs(), mesh.ys());
    let locate = |c: &[f64], v: f64| -> (usize, f64) {
        let n = c.len() - 1;
        let i = c.partition_point(|&q| q <= v).clamp(1, n) - 1;
        (i, ((v - c[i]) / (c[i + 1] - c[i])).clamp(0.0, 1.0))
    };
    let (i, s) = locate(xs, x[0]);
    let (j, t) = locate(ys, x[1]);
    let nodal = |ni: usize, nj: usize| {
        let (mut sum, mut area) = (0.0, 0.0);
        for ej in nj.saturating_sub(1)..(nj + 1).min(mesh.ny()) {
            for ei in ni.saturating_sub(1)..(ni + 1).min(mesh.nx()) {
                let e = ej * mesh.nx() + ei;
                let (_, _, hx, hy) = mesh.element_box(e);
                sum += hx * hy * pressure[e];
                area += hx * hy;
            }
        }
        sum / area
    };
    (1.0 - s) * (1.0 - t) * nodal(i, j)
        + s * (1.0 - t) * nodal(i + 1, j)
        + s * t * nodal(i + 1, j + 1)
        + (1.0 - s) * t * nodal(i, j + 1)
}

/// The force stages of [`IefgmSimulation`]: the held body's load, the two estimates.
impl IefgmSimulation {
    /// Δt′ = min(Δt, ρf h_f²/μ) (s) of the held body's penalties ([`HOLD_PENALTY`]),
    /// h_f the fluid spacing at `centroid`.
    pub(super) fn hold_step(&self, centroid: [f64; 2], dt: f64) -> f64 {
        let p = self.fluid.properties();
        let h = coupling::local_spacing(self.fluid.mesh(), centroid);
        dt.min(p.density * h * h / p.viscosity)
    }

    /// The fluid mass ρf V (kg/m) and polar moment (kg m) of the body's region about
    /// `centroid`, from the particles `x`.
    fn region_fluid_mass(&self, x: &[[f64; 2]], centroid: [f64; 2]) -> (f64, f64) {
        let mut out = (0.0, 0.0);
        for ((m, e), p) in self.mass.iter().zip(&self.excess_mass).zip(x) {
            let mf = m - e;
            out.0 += mf;
            out.1 += mf * ((p[0] - centroid[0]).powi(2) + (p[1] - centroid[1]).powi(2));
        }
        out
    }

    /// The held body's "load and inertia" on q = (U, ω) for the rigid step: the
    /// hold (κ_h/Δt′) M (q − q_p)² with q_p = 0 (at rest), as `inertia`·q/Δt in the
    /// rigid step's terms (load κ_h M q_p/Δt′ = 0).
    pub(super) fn hold_load(
        &self,
        x: &[[f64; 2]],
        centroid: [f64; 2],
        dt: f64,
        dt_penalty: f64,
    ) -> ([f64; 3], [f64; 3]) {
        let (m, j) = self.region_fluid_mass(x, centroid);
        let s = HOLD_PENALTY * dt / dt_penalty;
        ([0.0; 3], [s * m, s * m, s * j])
    }

    /// F_h, T_h of a rigid or held body (module doc): `on_fluid` and `torque_on_fluid`
    /// the resultant the constraint and the body's load put on the fluid, `after` the
    /// body's rigid velocity (U, ω) at the end of the step.
    pub(super) fn rigid_force(
        &mut self,
        x: &[[f64; 2]],
        centroid: [f64; 2],
        after: [f64; 3],
        on_fluid: [f64; 2],
        torque_on_fluid: f64,
        dt: f64,
    ) -> BodyForce {
        let (m, j) = self.region_fluid_mass(x, centroid);
        let before = if self.mode == CouplingMode::Fixed {
            [0.0; 3]
        } else {
            // self.v is a rigid field: its projection is exact.
            let now = RigidMotion::project(&self.mass, x, &self.v);
            [now.velocity[0], now.velocity[1], now.angular_velocity]
        };
        let inner = InnerRate::rigid(m, j, before, after, dt);
        self.pending_force = (inner, centroid);
        let (force, torque) = inner.hydrodynamic(on_fluid, torque_on_fluid);
        BodyForce {
            force,
            torque,
            ..BodyForce::default()
        }
    }

    /// F_h, T_h of an elastic body: `forces` − `xu` the particles' force on the fluid
    /// (total `on_fluid`), `u` their velocities at the end of the step.
    pub(super) fn elastic_force(
        &mut self,
        x: &[[f64; 2]],
        forces: &[[f64; 2]],
        xu: &[[f64; 2]],
        u: &[[f64; 2]],
        on_fluid: [f64; 2],
        dt: f64,
    ) -> BodyForce {
        let centroid = RigidMotion::project(&self.mass, x, &vec![[0.0; 2]; x.len()]).centroid;
        let torque_on_fluid: f64 = x
            .iter()
            .zip(forces.iter().zip(xu))
            .map(|(p, (f, g))| {
                cross(
                    [p[0] - centroid[0], p[1] - centroid[1]],
                    [f[0] - g[0], f[1] - g[1]],
                )
            })
            .sum();
        let fluid_mass: Vec<f64> = self
            .mass
            .iter()
            .zip(&self.excess_mass)
            .map(|(m, e)| m - e)
            .collect();
        let inner = InnerRate::particles(&fluid_mass, x, &self.v, u, centroid, dt);
        self.pending_force = (inner, centroid);
        let (force, torque) = inner.hydrodynamic(on_fluid, torque_on_fluid);
        BodyForce {
            force,
            torque,
            ..BodyForce::default()
        }
    }

    /// After a successful step from the fluid velocities `v_old`: the control-volume
    /// estimate and the pressure difference join the interaction estimate of
    /// `report`, and the whole becomes the simulation's [`BodyForce`]. A tracer exerts
    /// no force: all zero.
    pub(super) fn record_force(&mut self, report: &mut IefgmStepReport, v_old: &[f64], dt: f64) {
        if self.mode == CouplingMode::Tracer {
            self.body_force = BodyForce::default();
            return;
        }
        let (inner, about) = std::mem::take(&mut self.pending_force);
        let mesh = self.fluid.mesh();
        let (lo, hi) = bounding_box(&self.x);
        let h = coupling::local_spacing(mesh, about);
        let margin = (self.fluid_support + CV_MARGIN) * h;
        let cv = ControlVolume::around(mesh, lo, hi, margin);
        let (mut cv_force, mut cv_torque) = cv.force(&self.fluid, v_old, dt, about, &inner);
        // Under heat the fluid inside the body carries its buoyancy too: the part of
        // (3.4)'s body force that acts on the body's region is the body's own, not the
        // outer fluid's (thermal.rs, "The solid's heat"); off both estimates.
        if let Some(th) = &self.thermal {
            let (fb, tb) =
                th.buoyancy_on(&self.x, self.solid.particle_areas(), about, self.gravity);
            for c in 0..2 {
                report.body_force.force[c] -= fb[c];
                cv_force[c] -= fb[c];
            }
            report.body_force.torque -= tb;
            cv_torque -= tb;
        }
        let centroid = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
        let pressure_difference = self.pressure_difference(centroid, h);
        report.body_force.cv_force = cv_force;
        report.body_force.cv_torque = cv_torque;
        report.body_force.pressure_difference = pressure_difference;
        self.body_force = report.body_force;
    }

    /// p(c − R e_x) − p(c + R e_x) (Pa) across the body at `centre` (m), R half the
    /// boundary's x extent: each surface pressure extrapolated linearly from two
    /// points outside the coupling's reach (the constraint's forces spread the
    /// pressure jump over the MLS support, (3.21)), at R + a and R + a + h with
    /// a = d_max h (h the fluid spacing `h`), so p(R) ≈ p₁ + (a/h)(p₁ − p₂).
    fn pressure_difference(&self, centre: [f64; 2], h: f64) -> f64 {
        let boundary = &self.solid.efg().boundary;
        let (lo, hi) = boundary
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.x[0]), b.max(p.x[0]))
            });
        let half = 0.5 * (hi - lo);
        let mesh = self.fluid.mesh();
        let pressure = self.fluid.element_pressure();
        let a = self.fluid_support * h;
        let surface = |side: f64| {
            let at = |r: f64| pressure_at(mesh, &pressure, [centre[0] + side * r, centre[1]]);
            let (p1, p2) = (at(half + a), at(half + a + h));
            p1 + (a / h) * (p1 - p2)
        };
        surface(-1.0) - surface(1.0)
    }
}
