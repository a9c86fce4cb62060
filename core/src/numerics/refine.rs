//! Local refinement of a tensor-product Q4 mesh ([`NodeMesh`]) and the conservative
//! transfer of nodal fields between two such meshes.
//!
//! **The refined mesh** keeps every node line of a base mesh and splits base cells:
//! those of a [`Patch`] (a range of base cells per axis) into `2^levels` equal
//! parts, their neighbours `d` base cells away into `2^(levels − d)` (one base cell
//! per level: each line spacing at most halves from one cell to the next). The mesh
//! stays conforming (no hanging nodes) because the refinement is per axis: the
//! refined band of each axis crosses the whole domain, so elements outside the
//! patch's square are stretched (up to `2^levels` : 1) but every Q4 node is a
//! corner of all its elements. Why this and not a quadtree with hanging nodes:
//! `docs/NUMERICS.md`, "Local refinement that follows the solid".
//!
//! **The transfer** ([`transfer`]) is the L² projection onto the new mesh's Q4 space
//! with the prescribed (Dirichlet) values kept and one conservation constraint per
//! component: find u ∈ V_new with u = g on the prescribed dofs,
//! ∫u dΩ = ∫u_old dΩ, minimising ‖u − u_old‖². The integrals ∫N_i u_old are exact:
//! on the common refinement of the two meshes (the union of their node lines, again a
//! tensor grid) both are bilinear per cell and 2 × 2 Gauss points integrate their
//! product exactly. A field the new mesh represents (refining) is reproduced to solver
//! tolerance; a coarsened region takes its L²-best approximation.

use serde::{Deserialize, Serialize};

use super::node_mesh::NodeMesh;

/// Solver tolerance of the projection (relative residual of the mass system):
/// the Jacobi-scaled Q4 mass matrix has condition number ≤ 9 on any tensor grid
/// (3 per axis), so CG reaches it in ~30 iterations.
pub const TRANSFER_TOLERANCE: f64 = 1e-14;

/// The refined base cells: `[x.0, x.1) × [y.0, y.1)` in base-cell indices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Patch {
    /// Base-cell range along x (start inclusive, end exclusive).
    pub x: (usize, usize),
    /// Base-cell range along y.
    pub y: (usize, usize),
}

/// Index of the base cell of `lines` containing `v` (clamped to the mesh).
fn cell_of(lines: &[f64], v: f64) -> usize {
    let n = lines.len() - 1;
    lines[1..n].partition_point(|&l| l <= v)
}

impl Patch {
    /// The base cells that meet the box `[lo, hi]` (m) grown by `margin` base-cell
    /// spacings (the local spacing on each side).
    pub fn covering(base: &NodeMesh, lo: [f64; 2], hi: [f64; 2], margin: f64) -> Self {
        let range = |lines: &[f64], a: f64, b: f64| {
            let (ia, ib) = (cell_of(lines, a), cell_of(lines, b));
            let ha = lines[ia + 1] - lines[ia];
            let hb = lines[ib + 1] - lines[ib];
            let start = cell_of(lines, a - margin * ha);
            let end = cell_of(lines, b + margin * hb) + 1;
            (start, end)
        };
        Self {
            x: range(base.xs(), lo[0], hi[0]),
            y: range(base.ys(), lo[1], hi[1]),
        }
    }

    /// Whether the box `[lo, hi]` (m) grown by `margin` base spacings lies inside the
    /// patch's base cells.
    pub fn holds(&self, base: &NodeMesh, lo: [f64; 2], hi: [f64; 2], margin: f64) -> bool {
        let inside = |lines: &[f64], (s, e): (usize, usize), a: f64, b: f64| {
            let h = lines[s + 1] - lines[s];
            let h_end = lines[e] - lines[e - 1];
            let at_start = s == 0 || a - margin * h >= lines[s];
            let at_end = e == lines.len() - 1 || b + margin * h_end <= lines[e];
            at_start && at_end
        };
        inside(base.xs(), self.x, lo[0], hi[0]) && inside(base.ys(), self.y, lo[1], hi[1])
    }
}

/// Node lines of `base` with the cells of `range` split into `2^levels` and their
/// neighbours graded down by one level per base cell.
pub fn refined_lines(base: &[f64], range: (usize, usize), levels: u32) -> Vec<f64> {
    let mut lines = vec![base[0]];
    for i in 0..base.len() - 1 {
        let distance = if i < range.0 {
            range.0 - i
        } else if i >= range.1 {
            i + 1 - range.1
        } else {
            0
        };
        let level = levels.saturating_sub(distance.min(u32::MAX as usize) as u32);
        let parts = 1u64 << level;
        let (a, b) = (base[i], base[i + 1]);
        // k/2^l is exact in binary: nested levels give bitwise-equal lines.
        for k in 1..parts {
            lines.push(a + (b - a) * (k as f64 / parts as f64));
        }
        lines.push(b);
    }
    lines
}

/// `base` refined `levels` times over `patch` ([`refined_lines`] per axis).
pub fn refined_mesh(base: &NodeMesh, patch: &Patch, levels: u32) -> NodeMesh {
    NodeMesh::from_lines(
        refined_lines(base.xs(), patch.x, levels),
        refined_lines(base.ys(), patch.y, levels),
    )
    .expect("splitting increasing lines keeps them increasing")
}

/// Q4 mass-matrix product y = M x for one component on `mesh` (consistent mass:
/// the element block (hx hy/36)[4 2 1 2; 2 4 2 1; 1 2 4 2; 2 1 2 4]).
fn mass_apply(mesh: &NodeMesh, x: &[f64], y: &mut [f64]) {
    const LOCAL: [[f64; 4]; 4] = [
        [4.0, 2.0, 1.0, 2.0],
        [2.0, 4.0, 2.0, 1.0],
        [1.0, 2.0, 4.0, 2.0],
        [2.0, 1.0, 2.0, 4.0],
    ];
    y.fill(0.0);
    for e in 0..mesh.n_elements() {
        let (_, _, hx, hy) = mesh.element_box(e);
        let nodes = mesh.element_nodes(e);
        let w = hx * hy / 36.0;
        for (a, &na) in nodes.iter().enumerate() {
            y[na] += w * (0..4).map(|b| LOCAL[a][b] * x[nodes[b]]).sum::<f64>();
        }
    }
}

/// ∫N_i dΩ per node of `mesh` (the row sums of the mass matrix).
pub fn node_integrals(mesh: &NodeMesh) -> Vec<f64> {
    let mut c = vec![0.0; mesh.n_nodes()];
    for e in 0..mesh.n_elements() {
        let (_, _, hx, hy) = mesh.element_box(e);
        for n in mesh.element_nodes(e) {
            c[n] += 0.25 * hx * hy;
        }
    }
    c
}

/// Jacobi-preconditioned CG for M_FF x_F = b_F on the free dofs (`free[k]`), x's
/// other entries held at their values (they enter through the product).
fn solve_mass(mesh: &NodeMesh, free: &[bool], b: &[f64], x: &mut [f64]) {
    let n = mesh.n_nodes();
    let mut diag = vec![0.0; n];
    for e in 0..mesh.n_elements() {
        let (_, _, hx, hy) = mesh.element_box(e);
        for k in mesh.element_nodes(e) {
            diag[k] += hx * hy / 9.0;
        }
    }
    let mut mx = vec![0.0; n];
    mass_apply(mesh, x, &mut mx);
    let mut r: Vec<f64> = (0..n)
        .map(|k| if free[k] { b[k] - mx[k] } else { 0.0 })
        .collect();
    let norm_b = (0..n)
        .filter(|&k| free[k])
        .map(|k| b[k] * b[k])
        .sum::<f64>()
        .sqrt();
    let mut z: Vec<f64> = (0..n).map(|k| r[k] / diag[k]).collect();
    let mut p = z.clone();
    let mut rz: f64 = r.iter().zip(&z).map(|(a, b)| a * b).sum();
    let mut ap = vec![0.0; n];
    for _ in 0..10 * n.max(10) {
        let norm_r = r.iter().map(|v| v * v).sum::<f64>().sqrt();
        if norm_r <= TRANSFER_TOLERANCE * norm_b || norm_r == 0.0 {
            break;
        }
        mass_apply(mesh, &p, &mut ap);
        for k in 0..n {
            if !free[k] {
                ap[k] = 0.0;
            }
        }
        let pap: f64 = p.iter().zip(&ap).map(|(a, b)| a * b).sum();
        if pap <= 0.0 {
            break;
        }
        let alpha = rz / pap;
        for k in 0..n {
            x[k] += alpha * p[k];
            r[k] -= alpha * ap[k];
            z[k] = r[k] / diag[k];
        }
        let rz_new: f64 = r.iter().zip(&z).map(|(a, b)| a * b).sum();
        let beta = rz_new / rz;
        rz = rz_new;
        for k in 0..n {
            p[k] = z[k] + beta * p[k];
        }
    }
}

/// The common refinement of two increasing line sets with the same end points.
fn merged_lines(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut all: Vec<f64> = a.iter().chain(b).copied().collect();
    all.sort_by(f64::total_cmp);
    let span = all[all.len() - 1] - all[0];
    all.dedup_by(|x, y| (*x - *y).abs() <= 1e-12 * span);
    all
}

/// Cell of `lines` holding the interval `[a, b]` of a finer line set, and the
/// local coordinates (0..1) of a and b in it.
fn host(lines: &[f64], a: f64, b: f64) -> (usize, f64, f64) {
    let i = cell_of(lines, 0.5 * (a + b));
    let h = lines[i + 1] - lines[i];
    (i, (a - lines[i]) / h, (b - lines[i]) / h)
}

/// ∫ N_i^new u_old dΩ for every node i of `new`, one component of `field`
/// (interleaved with `components` per node) on `old`, exact (module doc).
fn load_vector(
    old: &NodeMesh,
    new: &NodeMesh,
    field: &[f64],
    components: usize,
    component: usize,
) -> Vec<f64> {
    let gauss = [0.5 - 0.5 / 3f64.sqrt(), 0.5 + 0.5 / 3f64.sqrt()];
    let xs = merged_lines(old.xs(), new.xs());
    let ys = merged_lines(old.ys(), new.ys());
    let mut b = vec![0.0; new.n_nodes()];
    for wy in ys.windows(2) {
        let (jo, so0, so1) = host(old.ys(), wy[0], wy[1]);
        let (jn, sn0, sn1) = host(new.ys(), wy[0], wy[1]);
        for wx in xs.windows(2) {
            let (io, ro0, ro1) = host(old.xs(), wx[0], wx[1]);
            let (in_, rn0, rn1) = host(new.xs(), wx[0], wx[1]);
            let area = (wx[1] - wx[0]) * (wy[1] - wy[0]);
            let u = |i: usize, j: usize| field[components * old.node(i, j) + component];
            let corners = [u(io, jo), u(io + 1, jo), u(io + 1, jo + 1), u(io, jo + 1)];
            let targets = [
                new.node(in_, jn),
                new.node(in_ + 1, jn),
                new.node(in_ + 1, jn + 1),
                new.node(in_, jn + 1),
            ];
            for &gy in &gauss {
                for &gx in &gauss {
                    let (r, s) = (ro0 + gx * (ro1 - ro0), so0 + gy * (so1 - so0));
                    let value = corners[0] * (1.0 - r) * (1.0 - s)
                        + corners[1] * r * (1.0 - s)
                        + corners[2] * r * s
                        + corners[3] * (1.0 - r) * s;
                    let (p, q) = (rn0 + gx * (rn1 - rn0), sn0 + gy * (sn1 - sn0));
                    let shapes = [(1.0 - p) * (1.0 - q), p * (1.0 - q), p * q, (1.0 - p) * q];
                    for (t, n) in targets.iter().zip(shapes) {
                        b[*t] += 0.25 * area * n * value;
                    }
                }
            }
        }
    }
    b
}

/// The conservative projection of `field` (interleaved, `components` per node) from
/// `old` to `new` (module doc): `prescribed[components·k + c]` holds the value the
/// new mesh prescribes for that dof (a wall), `None` where free. Each component's
/// integral ∫u dΩ is that of the old field to round-off whenever a dof is free.
pub fn transfer(
    old: &NodeMesh,
    new: &NodeMesh,
    field: &[f64],
    components: usize,
    prescribed: &[Option<f64>],
) -> Vec<f64> {
    let n = new.n_nodes();
    let mut out = vec![0.0; components * n];
    let integrals = node_integrals(new);
    for c in 0..components {
        let b = load_vector(old, new, field, components, c);
        let target: f64 = b.iter().sum();
        let free: Vec<bool> = (0..n)
            .map(|k| prescribed[components * k + c].is_none())
            .collect();
        let mut u: Vec<f64> = (0..n)
            .map(|k| prescribed[components * k + c].unwrap_or(0.0))
            .collect();
        solve_mass(new, &free, &b, &mut u);
        // The conservation constraint's multiplier: u += λ z, M_FF z = c_F.
        let now: f64 = u.iter().zip(&integrals).map(|(a, w)| a * w).sum();
        let mut z = vec![0.0; n];
        let rhs: Vec<f64> = (0..n)
            .map(|k| if free[k] { integrals[k] } else { 0.0 })
            .collect();
        solve_mass(new, &free, &rhs, &mut z);
        let cz: f64 = z.iter().zip(&integrals).map(|(a, w)| a * w).sum();
        if cz > 0.0 {
            let lambda = (target - now) / cz;
            for k in 0..n {
                u[k] += lambda * z[k];
            }
        }
        for k in 0..n {
            out[components * k + c] = u[k];
        }
    }
    out
}

/// Values on the nodes of `new`'s wall `wall` by linear interpolation along it of
/// `values` given on `old`'s wall nodes (in increasing coordinate): nodal wall data
/// (a far field's velocities or temperatures) carried to a refined mesh.
pub fn wall_values<T: Copy + Lerp>(
    old: &NodeMesh,
    new: &NodeMesh,
    wall: super::node_mesh::Wall,
    values: &[T],
) -> Vec<T> {
    use super::node_mesh::Wall;
    let (from, to) = match wall {
        Wall::Bottom | Wall::Top => (old.xs(), new.xs()),
        Wall::Left | Wall::Right => (old.ys(), new.ys()),
    };
    to.iter()
        .map(|&s| {
            let i = cell_of(from, s);
            let t = ((s - from[i]) / (from[i + 1] - from[i])).clamp(0.0, 1.0);
            values[i].lerp(values[i + 1], t)
        })
        .collect()
}

/// Linear interpolation of a wall datum.
pub trait Lerp {
    /// (1 − t) self + t other.
    fn lerp(self, other: Self, t: f64) -> Self;
}

impl Lerp for f64 {
    fn lerp(self, other: Self, t: f64) -> Self {
        if t == 0.0 {
            self
        } else if t == 1.0 {
            other
        } else {
            self + t * (other - self)
        }
    }
}

impl Lerp for [f64; 2] {
    fn lerp(self, other: Self, t: f64) -> Self {
        [self[0].lerp(other[0], t), self[1].lerp(other[1], t)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base() -> NodeMesh {
        NodeMesh::uniform(1.0, 2.0, 10, 20).unwrap()
    }

    #[test]
    fn refined_lines_keep_the_base_and_grade_one_level_per_cell() {
        let base: Vec<f64> = (0..=10).map(|k| k as f64 / 10.0).collect();
        let lines = refined_lines(&base, (4, 6), 2);
        // Cells 4, 5 in 4 parts, 3 and 6 in 2, the other six whole.
        assert_eq!(lines.len() - 1, 2 * 4 + 2 * 2 + 6);
        assert!(base.iter().all(|b| lines.contains(b)));
        assert!(lines.windows(2).all(|w| w[1] > w[0]));
        // The finest spacing is the base's over 2^levels.
        let finest = lines.windows(2).map(|w| w[1] - w[0]).fold(1.0, f64::min);
        assert!((finest - 0.025).abs() < 1e-15);
    }

    #[test]
    fn a_bilinear_field_survives_refining_and_coarsening() {
        let coarse = base();
        let fine = refined_mesh(
            &coarse,
            &Patch {
                x: (3, 6),
                y: (8, 12),
            },
            3,
        );
        let f = |p: [f64; 2]| 1.0 + 2.0 * p[0] - 0.5 * p[1] + 0.3 * p[0] * p[1];
        let on = |m: &NodeMesh| {
            (0..m.n_nodes())
                .map(|k| f(m.node_xy(k)))
                .collect::<Vec<_>>()
        };
        let none = |m: &NodeMesh| vec![None; m.n_nodes()];
        // Refining: the old field is in the new space, reproduced to solver tolerance
        // (1e-12: the CG stops at 1e-14 of the load, amplified by the mass matrix's
        // condition ≤ 9).
        let up = transfer(&coarse, &fine, &on(&coarse), 1, &none(&fine));
        for (a, b) in up.iter().zip(on(&fine)) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
        // A bilinear field is in both spaces: coarsening reproduces it too.
        let down = transfer(&fine, &coarse, &on(&fine), 1, &none(&coarse));
        for (a, b) in down.iter().zip(on(&coarse)) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn coarsening_conserves_the_integral_with_prescribed_walls() {
        let coarse = base();
        let fine = refined_mesh(
            &coarse,
            &Patch {
                x: (0, 4),
                y: (0, 5),
            },
            2,
        );
        // Not in the coarse space: a bump near the prescribed corner.
        let g = |p: [f64; 2]| (-(p[0] - 0.2).powi(2) / 0.01 - (p[1] - 0.3).powi(2) / 0.02).exp();
        let field: Vec<f64> = (0..fine.n_nodes()).map(|k| g(fine.node_xy(k))).collect();
        let old_integral: f64 = field
            .iter()
            .zip(node_integrals(&fine))
            .map(|(a, w)| a * w)
            .sum();
        let prescribed: Vec<Option<f64>> = (0..coarse.n_nodes())
            .map(|k| (coarse.node_ij(k).0 == 0).then_some(0.0))
            .collect();
        let out = transfer(&fine, &coarse, &field, 1, &prescribed);
        let new_integral: f64 = out
            .iter()
            .zip(node_integrals(&coarse))
            .map(|(a, w)| a * w)
            .sum();
        // Round-off of sums over ~1e3 terms of O(1e-3).
        assert!(
            (new_integral - old_integral).abs() < 1e-13,
            "{new_integral} vs {old_integral}"
        );
        for k in 0..coarse.n_nodes() {
            if let Some(v) = prescribed[k] {
                assert_eq!(out[k], v);
            }
        }
    }

    #[test]
    fn a_patch_holds_the_box_it_was_built_for() {
        let m = base();
        let p = Patch::covering(&m, [0.42, 1.0], [0.48, 1.05], 2.0);
        assert_eq!(p.x, (2, 7));
        assert!(p.holds(&m, [0.42, 1.0], [0.48, 1.05], 1.0));
        assert!(!p.holds(&m, [0.62, 1.0], [0.68, 1.05], 1.0));
    }
}
