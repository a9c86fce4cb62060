//! The rigid-body constraint of the IEFGM rigid mode (PHYSICS.md part B: the
//! rigid "average velocity" (3.24) generalised to translation and rotation),
//! in the manner of distributed-Lagrange-multiplier / fictitious-domain and
//! immersed-boundary methods (Glowinski et al. 2001, Uhlmann 2005, Breugem
//! 2012): a constraint on the fluid at **fewer points than the fluid has
//! dofs under the body**, all inside it.
//!
//! * the **ring**: points about one fluid spacing apart on the boundary moved
//!   inward by [`RING_INSET`] fluid spacings; the MLS velocity of the fluid
//!   nodes (3.18) there is held to one rigid motion q = (U, ω) by the penalty
//!   (κ/Δt) Φᵀ W (I − P) Φ (no slip on the body);
//! * the **interior**: the fluid enclosed by the ring (the body's background
//!   Gauss points inside it, Q4 velocity) keeps the momentum and angular
//!   momentum of the same rigid motion (3 constraints), so that the body is
//!   that fluid plus its excess mass, as (3.3) assumes.
//!
//! [`RigidBody`] holds the reference geometry and the excess mass and polar
//! moment; [`RigidConstraint`] is one step's constraint at a [`BodyPose`].
//! Why the ring and its inset (measured against the alternatives):
//! `docs/NUMERICS.md`, "IEFGM coupling".

use super::coupling::{self, CouplingMap, Footprint, MapError, RigidMotion};
use crate::bifilm::solid::ElasticSolid;
use crate::numerics::mls::MlsScratch;
use crate::numerics::neighbours::CellList;
use crate::numerics::node_mesh::NodeMesh;

/// Inset of the constraint ring from the body boundary, in local fluid
/// spacings h_f (capped at half the inradius). Chosen by measurement
/// (docs/NUMERICS.md, "IEFGM coupling"): with the MLS support of 2 h_f and
/// the excess inertia on the rigid modes, the potential-flow (added-mass)
/// boundary of the ring lies ≈ 0.6 h_f outside it: the first-step
/// acceleration of the Table 3.1 disk is 0.976 and 1.013 of the
/// wall-corrected (ρs − ρf) g/(ρs + C_a ρf) at d/h_f = 8 and 16 (means over
/// 9 positions on the mesh; 0.5 h_f gives 0.945 and 0.989, 0.75 h_f 1.042
/// and 1.044).
pub const RING_INSET: f64 = 0.6;

/// Spacing of the ring points along the inset boundary, in fluid spacings
/// (at least 6 points on any body).
pub const RING_SPACING: f64 = 1.0;

/// The body's reference geometry and mass data (constant: the rigid mode
/// never commits the solid), and the ring layout of the last fluid spacing.
#[derive(Debug, Clone)]
pub struct RigidBody {
    /// Reference background Gauss points (m) and weights (m²).
    gauss: Vec<([f64; 2], f64)>,
    /// Reference boundary quadrature, in order along the boundary: points (m)
    /// and outward normals.
    boundary: Vec<([f64; 2], [f64; 2])>,
    /// Mass centroid of the reference particles (m).
    reference_centroid: [f64; 2],
    /// Excess mass m̃ = Σ (ρs − ρf) V_I (kg/m).
    excess_mass: f64,
    /// Excess polar moment Ĩ = Σ (ρs − ρf) V_I |X_I − C|² (kg m).
    excess_inertia: f64,
    /// Solid density ρs (kg/m³): the scale of the ring weights.
    density: f64,
    /// Ring layout in the reference frame for the fluid spacing it was made for.
    layout: Option<RingLayout>,
}

/// The ring points and the enclosed Gauss points in the reference frame.
#[derive(Debug, Clone)]
struct RingLayout {
    /// Fluid spacing h_f (m) this layout is for.
    spacing: f64,
    /// Ring points (m) and the arc length each stands for (m).
    ring: Vec<[f64; 2]>,
    arc: f64,
    /// Gauss points inside the ring (m) and weights (m²).
    inner: Vec<([f64; 2], f64)>,
}

/// Where the body is: centroid c (m) and rotation θ (rad) from the reference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPose {
    /// Mass centroid (m).
    pub centroid: [f64; 2],
    /// Rotation from the reference configuration (rad, counter-clockwise).
    pub angle: f64,
}

impl RigidBody {
    /// The rigid body of `solid` in its reference configuration, with
    /// particle masses `mass` = ρs V_I and excess masses `excess` = (ρs − ρf) V_I
    /// (kg/m), solid density `density` ρs (kg/m³).
    pub fn new(solid: &ElasticSolid, density: f64, mass: &[f64], excess: &[f64]) -> Self {
        let x = solid.reference_positions();
        let c = RigidMotion::project(mass, x, &vec![[0.0; 2]; x.len()]).centroid;
        let excess_inertia = excess
            .iter()
            .zip(x)
            .map(|(m, p)| m * ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2)))
            .sum();
        let efg = solid.efg();
        Self {
            gauss: efg.gauss.iter().map(|g| (g.x, g.weight)).collect(),
            boundary: efg.boundary.iter().map(|b| (b.x, b.normal)).collect(),
            reference_centroid: c,
            excess_mass: excess.iter().sum(),
            excess_inertia,
            density,
            layout: None,
        }
    }

    /// Excess mass m̃ (kg/m).
    pub fn excess_mass(&self) -> f64 {
        self.excess_mass
    }

    /// Excess polar moment Ĩ about the centroid (kg m).
    pub fn excess_inertia(&self) -> f64 {
        self.excess_inertia
    }

    /// Current position of the reference point `q` (m) at `pose`.
    pub fn to_current(&self, pose: &BodyPose, q: [f64; 2]) -> [f64; 2] {
        let (s, co) = pose.angle.sin_cos();
        let c0 = self.reference_centroid;
        let r = [q[0] - c0[0], q[1] - c0[1]];
        [
            pose.centroid[0] + co * r[0] - s * r[1],
            pose.centroid[1] + s * r[0] + co * r[1],
        ]
    }

    /// Signed distance (m, < 0 inside) of the reference point `q` to the
    /// boundary: (q − X_b)·n_b at the nearest boundary quadrature point X_b
    /// (the distance along the normal of a smooth boundary; convex corners
    /// keep the sign).
    pub fn reference_signed_distance(&self, q: [f64; 2]) -> f64 {
        let mut best = (f64::INFINITY, 0.0);
        for (b, n) in &self.boundary {
            let d = [q[0] - b[0], q[1] - b[1]];
            let dist2 = d[0] * d[0] + d[1] * d[1];
            if dist2 < best.0 {
                best = (dist2, d[0] * n[0] + d[1] * n[1]);
            }
        }
        best.1
    }

    /// The fluid spacing (m) the current ring layout was made for (None before the
    /// first step). History: the layout is kept while the local spacing stays within
    /// 1e-12 of it, and a uniform mesh's element sides differ in their last bits, so
    /// it travels with the state ([`super::IefgmState`]).
    pub fn layout_spacing(&self) -> Option<f64> {
        self.layout.as_ref().map(|l| l.spacing)
    }

    /// Makes the ring layout for spacing `h` (m) the current one (state restore).
    pub fn restore_layout(&mut self, h: f64) {
        self.layout = Some(self.make_layout(h));
    }

    /// The ring and the enclosed Gauss points for fluid spacing `h` (m),
    /// made once per spacing.
    fn layout(&mut self, h: f64) -> &RingLayout {
        let stale = self
            .layout
            .as_ref()
            .is_none_or(|l| (l.spacing - h).abs() > 1e-12 * h);
        if stale {
            self.layout = Some(self.make_layout(h));
        }
        self.layout.as_ref().expect("made above")
    }

    fn make_layout(&self, h: f64) -> RingLayout {
        let loops = boundary_loops(&self.boundary);
        let perimeter: f64 = loops.iter().map(|l| loop_length(l)).sum();
        let inradius = -self.reference_signed_distance(self.reference_centroid);
        let inset = (RING_INSET * h).min(0.5 * inradius.max(0.0));
        let target = (RING_SPACING * h).min(perimeter / 6.0);
        let mut ring = Vec::new();
        for l in &loops {
            // An even count keeps a shape's mirror symmetries (with the
            // origin of `resample_loop`): a symmetric body gets no torque.
            let n = 2 * ((0.5 * loop_length(l) / target).round() as usize).max(2);
            for (p, nrm) in resample_loop(l, n) {
                ring.push([p[0] - inset * nrm[0], p[1] - inset * nrm[1]]);
            }
        }
        let inner = self
            .gauss
            .iter()
            .filter(|(q, _)| self.reference_signed_distance(*q) <= -inset)
            .copied()
            .collect();
        RingLayout {
            spacing: h,
            arc: perimeter / ring.len().max(1) as f64,
            ring,
            inner,
        }
    }
}

/// The boundary quadrature split into closed loops (a gap above 4 × the
/// median point spacing starts a new loop, e.g. the two edges of an annulus).
fn boundary_loops(b: &[([f64; 2], [f64; 2])]) -> Vec<Vec<([f64; 2], [f64; 2])>> {
    let gap = |i: usize| {
        let (p, q) = (b[i].0, b[i + 1].0);
        (p[0] - q[0]).hypot(p[1] - q[1])
    };
    let mut gaps: Vec<f64> = (0..b.len().saturating_sub(1)).map(gap).collect();
    gaps.sort_by(f64::total_cmp);
    let median = gaps.get(gaps.len() / 2).copied().unwrap_or(0.0);
    let mut loops = vec![Vec::new()];
    for (i, &pt) in b.iter().enumerate() {
        if i > 0 && gap(i - 1) > 4.0 * median {
            loops.push(Vec::new());
        }
        loops.last_mut().expect("one loop at least").push(pt);
    }
    loops.retain(|l| !l.is_empty());
    loops
}

/// Length of a closed polygon through the points (m).
fn loop_length(l: &[([f64; 2], [f64; 2])]) -> f64 {
    (0..l.len())
        .map(|i| {
            let (p, q) = (l[i].0, l[(i + 1) % l.len()].0);
            (p[0] - q[0]).hypot(p[1] - q[1])
        })
        .sum()
}

/// `n` points equally spaced in arc length along the closed polygon `l`,
/// at (k + ½)/n of its length from an origin half the closing gap before the
/// first point (the origin of the shapes' boundary parametrisation: θ = 0 of
/// the disk, near the first corner of the square), with the normals
/// interpolated and rescaled.
fn resample_loop(l: &[([f64; 2], [f64; 2])], n: usize) -> Vec<([f64; 2], [f64; 2])> {
    let total = loop_length(l);
    let (first, last) = (l[0].0, l[l.len() - 1].0);
    let origin = 0.5 * (first[0] - last[0]).hypot(first[1] - last[1]);
    let mut out = Vec::with_capacity(n);
    let (mut seg, mut start) = (0, 0.0);
    for k in 0..n {
        let s = ((k as f64 + 0.5) / n as f64 * total - origin).rem_euclid(total);
        if s < start {
            (seg, start) = (0, 0.0);
        }
        loop {
            let (p, q) = (l[seg].0, l[(seg + 1) % l.len()].0);
            let len = (p[0] - q[0]).hypot(p[1] - q[1]);
            if s <= start + len || seg + 1 == l.len() {
                let t = if len > 0.0 { (s - start) / len } else { 0.0 };
                let (a, b) = (l[seg], l[(seg + 1) % l.len()]);
                let lerp =
                    |u: [f64; 2], v: [f64; 2]| [u[0] + t * (v[0] - u[0]), u[1] + t * (v[1] - u[1])];
                let m = lerp(a.1, b.1);
                let norm = m[0].hypot(m[1]).max(1e-300);
                out.push((lerp(a.0, b.0), [m[0] / norm, m[1] / norm]));
                break;
            }
            start += len;
            seg += 1;
        }
    }
    out
}

/// The element of `mesh` containing `p` (clamped) and its four bilinear
/// shape functions: (node, N_k(p)) pairs.
pub fn q4_weights(mesh: &NodeMesh, p: [f64; 2]) -> [(usize, f64); 4] {
    let locate = |c: &[f64], v: f64| -> (usize, f64) {
        let n = c.len() - 1;
        let i = c.partition_point(|&q| q <= v).clamp(1, n) - 1;
        (i, ((v - c[i]) / (c[i + 1] - c[i])).clamp(0.0, 1.0))
    };
    let (i, s) = locate(mesh.xs(), p[0]);
    let (j, t) = locate(mesh.ys(), p[1]);
    [
        (mesh.node(i, j), (1.0 - s) * (1.0 - t)),
        (mesh.node(i + 1, j), s * (1.0 - t)),
        (mesh.node(i + 1, j + 1), s * t),
        (mesh.node(i, j + 1), (1.0 - s) * t),
    ]
}

/// Points with weights and the map G of the fluid nodes at them, and the
/// weighted fit data (centroid, Σ w, Σ w |x − c|²).
#[derive(Debug, Clone)]
pub struct ConstraintPoints {
    /// G: the fluid nodes' shape functions at each point.
    pub map: CouplingMap,
    /// Points (m).
    pub points: Vec<[f64; 2]>,
    /// Weights w_j (kg/m).
    pub weights: Vec<f64>,
    /// Weighted centroid, Σ w and Σ w |x − c|².
    pub fit: RigidMotion,
}

impl ConstraintPoints {
    fn new(map: CouplingMap, points: Vec<[f64; 2]>, weights: Vec<f64>) -> Self {
        let fit = RigidMotion::project(&weights, &points, &vec![[0.0; 2]; points.len()]);
        Self {
            map,
            points,
            weights,
            fit,
        }
    }

    /// Rows ℓ_x, ℓ_y, ℓ_ω over the footprint dofs of the weighted
    /// least-squares rigid motion q = (U(about), ω) = L v of G v:
    /// U_W = Σ w G v / Σ w, ω = Σ w r × G v / Σ w |r|² (r about the points'
    /// centroid c_W) and U(about) = U_W + ω ẑ × (about − c_W).
    pub fn rows(&self, fp: &Footprint, about: [f64; 2]) -> [Vec<f64>; 3] {
        let c = self.fit.centroid;
        let row = |w: Vec<[f64; 2]>, s: f64| -> Vec<f64> {
            let mut u = coupling::pull_back_vector(&self.map, fp, &w);
            u.iter_mut().for_each(|v| *v *= s);
            u
        };
        let m = self.fit.mass;
        let lx = row(self.weights.iter().map(|&w| [w, 0.0]).collect(), 1.0 / m);
        let ly = row(self.weights.iter().map(|&w| [0.0, w]).collect(), 1.0 / m);
        let moment: Vec<[f64; 2]> = self
            .weights
            .iter()
            .zip(&self.points)
            .map(|(&w, p)| [-w * (p[1] - c[1]), w * (p[0] - c[0])])
            .collect();
        let j = self.fit.inertia;
        let lw = if j > 0.0 {
            row(moment, 1.0 / j)
        } else {
            vec![0.0; fp.len()]
        };
        let (dx, dy) = (about[0] - c[0], about[1] - c[1]);
        let lx = lx.iter().zip(&lw).map(|(a, b)| a - dy * b).collect();
        let ly = ly.iter().zip(&lw).map(|(a, b)| a + dx * b).collect();
        [lx, ly, lw]
    }
}

/// One step's rigid constraint at a pose: the ring and the enclosed fluid.
#[derive(Debug, Clone)]
pub struct RigidConstraint {
    /// Ring points, MLS map over the fluid nodes (3.17), weights ρs × arc × h_f.
    pub ring: ConstraintPoints,
    /// Gauss points inside the ring, Q4 map, weights ρf w_g (None when the
    /// body is too small to enclose any).
    pub interior: Option<ConstraintPoints>,
}

/// Fluid-side data the constraint is built on.
pub struct FluidNodes<'a> {
    /// The fluid mesh.
    pub mesh: &'a NodeMesh,
    /// Node coordinates (m).
    pub xy: &'a [[f64; 2]],
    /// Cell list over the nodes.
    pub cells: &'a CellList,
    /// MLS support factor d_max of (3.17).
    pub support: f64,
    /// Fluid density ρf (kg/m³).
    pub density: f64,
}

impl RigidConstraint {
    /// The constraint of `body` at `pose`, for the local fluid spacing `h`
    /// (m). Fails where the MLS map of a ring point is singular.
    pub fn build(
        body: &mut RigidBody,
        pose: &BodyPose,
        h: f64,
        fluid: &FluidNodes,
        neighbours: &mut Vec<usize>,
        scratch: &mut MlsScratch,
    ) -> Result<Self, MapError> {
        let rho_s = body.density;
        let layout = body.layout(h).clone();
        let ring: Vec<[f64; 2]> = layout
            .ring
            .iter()
            .map(|&q| body.to_current(pose, q))
            .collect();
        let map = CouplingMap::build(
            fluid.mesh,
            fluid.xy,
            fluid.cells,
            &ring,
            fluid.support,
            neighbours,
            scratch,
        )?;
        let weights = vec![rho_s * layout.arc * h; ring.len()];
        let ring = ConstraintPoints::new(map, ring, weights);
        let interior = (!layout.inner.is_empty()).then(|| {
            let mut map = CouplingMap {
                start: vec![0],
                ..Default::default()
            };
            let mut points = Vec::with_capacity(layout.inner.len());
            let mut weights = Vec::with_capacity(layout.inner.len());
            for &(q, w) in &layout.inner {
                let p = body.to_current(pose, q);
                for (k, nk) in q4_weights(fluid.mesh, p) {
                    if nk != 0.0 {
                        map.node.push(k);
                        map.phi.push(nk);
                    }
                }
                map.start.push(map.node.len());
                points.push(p);
                weights.push(fluid.density * w);
            }
            ConstraintPoints::new(map, points, weights)
        });
        Ok(Self { ring, interior })
    }

    /// Sorted fluid nodes the constraint acts on.
    pub fn footprint(&self) -> Vec<usize> {
        let mut nodes = self.ring.map.footprint();
        if let Some(int) = &self.interior {
            nodes.extend(int.map.footprint());
            nodes.sort_unstable();
            nodes.dedup();
        }
        nodes
    }

    /// The rigid motion q = (U(about), ω) of the body as rows over the
    /// footprint dofs: the ring's fit.
    pub fn rows(&self, fp: &Footprint, about: [f64; 2]) -> [Vec<f64>; 3] {
        self.ring.rows(fp, about)
    }

    /// The constraint penalty pulled back to the fluid, B += (κ/Δt) times
    /// * Φᵀ W (I − P) Φ over the ring (its velocities one rigid motion), and
    /// * Σ_a M_a (ℓ_a^int − ℓ_a)ᵀ(ℓ_a^int − ℓ_a), M = (M_int, M_int, J_int):
    ///   the enclosed fluid's rigid fit equals the ring's (momentum and
    ///   angular momentum of that fluid are those of the body's motion);
    ///
    /// with `rows` the ring rows about `about` ([`Self::rows`]).
    pub fn pull_back_penalty(
        &self,
        fp: &Footprint,
        rows: &[Vec<f64>; 3],
        about: [f64; 2],
        kappa_over_dt: f64,
        block: &mut [f64],
    ) {
        let r = &self.ring;
        coupling::pull_back_rigid_penalty(
            &r.map,
            fp,
            &r.weights,
            &r.points,
            &r.fit,
            kappa_over_dt,
            block,
        );
        let Some(int) = &self.interior else {
            return;
        };
        let inner = int.rows(fp, about);
        let weights = [int.fit.mass, int.fit.mass, int.fit.inertia];
        for ((li, l), m) in inner.iter().zip(rows).zip(weights) {
            let d: Vec<f64> = li.iter().zip(l).map(|(a, b)| a - b).collect();
            coupling::rank_one(block, &d, kappa_over_dt * m);
        }
    }

    /// Non-rigid fraction of the ring velocities Φv (weighted RMS about their
    /// own rigid fit): the constraint's residual.
    pub fn non_rigid(&self, fluid_velocity: &[f64]) -> f64 {
        let r = &self.ring;
        let mut u = vec![[0.0; 2]; r.points.len()];
        coupling::interpolate_velocity(&r.map, fluid_velocity, &mut u);
        let fit = RigidMotion::project(&r.weights, &r.points, &u);
        coupling::non_rigid_fraction(&r.weights, &r.points, &u, &fit)
    }
}

/// q = (U_x, U_y, ω) = ℓ · v over the footprint dofs (`fluid_velocity`
/// interleaved over all nodes).
pub fn apply_rows(rows: &[Vec<f64>; 3], fp: &Footprint, fluid_velocity: &[f64]) -> [f64; 3] {
    let mut q = [0.0; 3];
    for (qa, row) in q.iter_mut().zip(rows) {
        *qa = row
            .iter()
            .zip(&fp.dofs)
            .map(|(l, &d)| l * fluid_velocity[d])
            .sum();
    }
    q
}
