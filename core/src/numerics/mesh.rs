//! Structured 2D rectangular mesh, cell-centred, optionally graded per axis.
//!
//! Cells are numbered `c = j * nx + i` (i along x fastest, j along y), x to the
//! right, y up (gravity along −y). Lengths in m. In 2D every "volume" is an area
//! (m², per metre of depth) and every face "area" is a length (m).

use serde::{Deserialize, Serialize};

/// Geometric face positions along one axis: `n` cells over `length`, the cell
/// sizes growing geometrically so that `size(last) / size(first) = grading`
/// (the blockMesh `simpleGrading` convention; 1 = uniform, < 1 refines toward the
/// far end, > 1 toward the origin).
pub fn graded_faces(length: f64, n: usize, grading: f64) -> Vec<f64> {
    let n = n.max(1);
    let mut faces = Vec::with_capacity(n + 1);
    if n == 1 || (grading - 1.0).abs() < 1e-12 {
        for k in 0..=n {
            faces.push(length * k as f64 / n as f64);
        }
    } else {
        // ratio r between neighbouring cells: r^(n-1) = grading.
        let r = grading.powf(1.0 / (n as f64 - 1.0));
        let mut sizes: Vec<f64> = (0..n).map(|k| r.powi(k as i32)).collect();
        let total: f64 = sizes.iter().sum();
        for s in &mut sizes {
            *s *= length / total;
        }
        let mut x = 0.0;
        faces.push(0.0);
        for s in sizes.iter().take(n - 1) {
            x += s;
            faces.push(x);
        }
        faces.push(length);
    }
    faces
}

/// A structured, cell-centred, tensor-product mesh of `nx × ny` cells.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Mesh {
    /// Number of cells along x.
    pub nx: usize,
    /// Number of cells along y.
    pub ny: usize,
    /// Face x positions, `nx + 1` values from 0 to the width (m).
    pub x_faces: Vec<f64>,
    /// Face y positions, `ny + 1` values from 0 to the height (m).
    pub y_faces: Vec<f64>,
    /// Cell-centre x positions (m).
    pub xc: Vec<f64>,
    /// Cell-centre y positions (m).
    pub yc: Vec<f64>,
    /// Cell widths (m).
    pub dx: Vec<f64>,
    /// Cell heights (m).
    pub dy: Vec<f64>,
}

impl Mesh {
    /// Builds a `nx × ny` mesh over `width × height` (m) with the given gradings.
    pub fn new(
        width: f64,
        height: f64,
        nx: usize,
        ny: usize,
        grading_x: f64,
        grading_y: f64,
    ) -> Self {
        let x_faces = graded_faces(width, nx, grading_x);
        let y_faces = graded_faces(height, ny, grading_y);
        let centres = |f: &[f64]| f.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
        let sizes = |f: &[f64]| f.windows(2).map(|w| w[1] - w[0]).collect();
        Self {
            nx: nx.max(1),
            ny: ny.max(1),
            xc: centres(&x_faces),
            yc: centres(&y_faces),
            dx: sizes(&x_faces),
            dy: sizes(&y_faces),
            x_faces,
            y_faces,
        }
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.nx * self.ny
    }

    /// Always false: a mesh has at least one cell.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Cell index of (i, j).
    #[inline]
    pub fn index(&self, i: usize, j: usize) -> usize {
        j * self.nx + i
    }

    /// Cell "volume" (area per metre of depth, m²).
    #[inline]
    pub fn volume(&self, i: usize, j: usize) -> f64 {
        self.dx[i] * self.dy[j]
    }

    /// `Σ V_c f_c` over the cells (per metre of depth), Neumaier-compensated so that
    /// the balance of a few small steps is not drowned in the round-off of a large
    /// total (energy and solute balances to 1e-15).
    pub fn integrate(&self, f: &[f64]) -> f64 {
        let (mut s, mut comp) = (0.0f64, 0.0f64);
        for j in 0..self.ny {
            for i in 0..self.nx {
                let x = self.volume(i, j) * f[self.index(i, j)];
                let t = s + x;
                comp += if s.abs() >= x.abs() {
                    (s - t) + x
                } else {
                    (x - t) + s
                };
                s = t;
            }
        }
        s + comp
    }

    /// Domain width (m).
    pub fn width(&self) -> f64 {
        self.x_faces[self.nx]
    }

    /// Domain height (m).
    pub fn height(&self) -> f64 {
        self.y_faces[self.ny]
    }

    /// The cell containing the point (x, y) (a point on a face belongs to the cell
    /// above / right of it; points outside are clamped to the boundary cells).
    pub fn cell_at(&self, x: f64, y: f64) -> usize {
        let find = |faces: &[f64], v: f64| {
            let n = faces.len() - 1;
            faces[1..n].partition_point(|&f| f <= v).min(n - 1)
        };
        self.index(find(&self.x_faces, x), find(&self.y_faces, y))
    }

    /// Bilinear interpolation weights of a point among cell centres:
    /// `[(cell, weight); 4]`. Outside the band of centres (within half a cell of a
    /// wall) the value of the nearest centre row/column is used.
    pub fn bilinear(&self, x: f64, y: f64) -> [(usize, f64); 4] {
        let (i0, i1, wx) = bracket(&self.xc, x);
        let (j0, j1, wy) = bracket(&self.yc, y);
        [
            (self.index(i0, j0), (1.0 - wx) * (1.0 - wy)),
            (self.index(i1, j0), wx * (1.0 - wy)),
            (self.index(i0, j1), (1.0 - wx) * wy),
            (self.index(i1, j1), wx * wy),
        ]
    }
}

/// Volumetric fluxes through the faces of a [`Mesh`], per metre of depth (m²/s),
/// positive along +x and +y: the superficial velocity (Darcy u = g_l v_l, (2.1))
/// integrated over each face. The currency between the mushy-zone flow and the
/// finite-volume transport of heat and solutes: one value per face, used with
/// opposite signs by its two cells, so the transport is conservative by construction.
///
/// `x[j * (nx + 1) + i]` is the face at `x_faces[i]` of cell row j (i = 0 the left
/// wall, i = nx the right wall); `y[j * nx + i]` is the face at `y_faces[j]` of cell
/// column i (j = 0 the bottom wall, j = ny the top).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FaceFluxes {
    /// Fluxes through the x-normal faces, `(nx + 1) × ny` values (m²/s).
    pub x: Vec<f64>,
    /// Fluxes through the y-normal faces, `nx × (ny + 1)` values (m²/s).
    pub y: Vec<f64>,
}

impl FaceFluxes {
    /// No flow anywhere.
    pub fn zeros(mesh: &Mesh) -> Self {
        Self {
            x: vec![0.0; (mesh.nx + 1) * mesh.ny],
            y: vec![0.0; mesh.nx * (mesh.ny + 1)],
        }
    }

    /// Flux through the x-normal face at `x_faces[i]` of row j (m²/s).
    #[inline]
    pub fn x_face(&self, mesh: &Mesh, i: usize, j: usize) -> f64 {
        self.x[j * (mesh.nx + 1) + i]
    }

    /// Flux through the y-normal face at `y_faces[j]` of column i (m²/s).
    #[inline]
    pub fn y_face(&self, mesh: &Mesh, i: usize, j: usize) -> f64 {
        self.y[j * mesh.nx + i]
    }

    /// Net volumetric outflow of cell (i, j), `Σ_f F_f n_f` (m²/s): the discrete
    /// `∫ ∇·u dV`, which (2.1) sets to `β V ∂g_l/∂t`.
    pub fn net_outflow(&self, mesh: &Mesh, i: usize, j: usize) -> f64 {
        self.x_face(mesh, i + 1, j) - self.x_face(mesh, i, j) + self.y_face(mesh, i, j + 1)
            - self.y_face(mesh, i, j)
    }

    /// Volumetric inflow through the top wall, `−Σ_i F_y(i, ny)` (m²/s): the feeding
    /// of an open riser top.
    pub fn top_inflow(&self, mesh: &Mesh) -> f64 {
        -(0..mesh.nx)
            .map(|i| self.y_face(mesh, i, mesh.ny))
            .sum::<f64>()
    }
}

/// Finds `k` with `c[k] <= x <= c[k+1]` and the weight of `c[k+1]`, clamped.
fn bracket(c: &[f64], x: f64) -> (usize, usize, f64) {
    let n = c.len();
    if n == 1 || x <= c[0] {
        return (0, 0, 0.0);
    }
    if x >= c[n - 1] {
        return (n - 1, n - 1, 0.0);
    }
    // c is strictly increasing: partition_point gives the first centre > x.
    let k = c.partition_point(|&v| v <= x).clamp(1, n - 1) - 1;
    let w = (x - c[k]) / (c[k + 1] - c[k]);
    (k, k + 1, w.clamp(0.0, 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn graded_faces_span_and_ratio() {
        let f = graded_faces(0.3, 10, 4.0);
        assert_eq!(f.len(), 11);
        assert!((f[10] - 0.3).abs() < 1e-15);
        let first = f[1] - f[0];
        let last = f[10] - f[9];
        // Geometric grading: last/first equals the requested ratio to round-off.
        assert!((last / first - 4.0).abs() < 1e-9);
    }

    #[test]
    fn face_fluxes_balance_is_boundary_flow() {
        let m = Mesh::new(1.0, 2.0, 3, 4, 2.0, 0.5);
        let mut f = FaceFluxes::zeros(&m);
        for (k, v) in f.x.iter_mut().enumerate() {
            *v = (k as f64 * 0.37).sin();
        }
        for (k, v) in f.y.iter_mut().enumerate() {
            *v = (k as f64 * 0.91).cos();
        }
        let net: f64 = (0..m.ny)
            .flat_map(|j| (0..m.nx).map(move |i| (i, j)))
            .map(|(i, j)| f.net_outflow(&m, i, j))
            .sum();
        // Interior faces cancel pairwise: the total is the boundary outflow (round-off).
        let walls: f64 = (0..m.ny)
            .map(|j| f.x_face(&m, m.nx, j) - f.x_face(&m, 0, j))
            .sum::<f64>()
            + (0..m.nx)
                .map(|i| f.y_face(&m, i, m.ny) - f.y_face(&m, i, 0))
                .sum::<f64>();
        assert!((net - walls).abs() < 1e-13);
        assert!(
            (f.top_inflow(&m) + (0..m.nx).map(|i| f.y_face(&m, i, m.ny)).sum::<f64>()).abs()
                < 1e-15
        );
    }

    #[test]
    fn bilinear_reproduces_linear_field() {
        let m = Mesh::new(1.0, 2.0, 5, 7, 2.0, 0.5);
        let f = |x: f64, y: f64| 3.0 * x - 2.0 * y + 1.0;
        let (x, y) = (0.43, 1.1);
        let v: f64 = m
            .bilinear(x, y)
            .iter()
            .map(|&(c, w)| w * f(m.xc[c % m.nx], m.yc[c / m.nx]))
            .sum();
        // Bilinear interpolation is exact for linear fields (round-off only).
        assert!((v - f(x, y)).abs() < 1e-12);
    }
}
