//! Structured node mesh of bilinear quadrilaterals (Q4) for the Eulerian fluid.
//!
//! Nodes sit on the tensor grid `xs × ys` (m), numbered `k = j·(nx+1) + i`
//! (`i` along x, `j` along y); element `e = j·nx + i` is the rectangle
//! `[xs[i], xs[i+1]] × [ys[j], ys[j+1]]` with its nodes counter-clockwise from
//! the lower left. Spacings may vary (graded meshes); elements stay
//! axis-aligned rectangles, so the isoparametric Jacobian is the constant
//! `diag(hx/2, hy/2)`.
//!
//! This is the node-based mesh of the FEM fluid ([`crate::flow`]); the cell-centred
//! finite-volume mesh of the casting lives in [`super::mesh`].

/// A node mesh that cannot be built: which axis and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct NodeMeshError(pub String);

/// A side of the rectangular domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wall {
    /// y = y_min.
    Bottom,
    /// y = y_max.
    Top,
    /// x = x_min.
    Left,
    /// x = x_max.
    Right,
}

impl Wall {
    /// All walls in the order their conditions are applied (later wins at corners).
    pub const ALL: [Wall; 4] = [Wall::Bottom, Wall::Top, Wall::Left, Wall::Right];
}

/// Node coordinates of a structured rectangular Q4 mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeMesh {
    xs: Vec<f64>,
    ys: Vec<f64>,
}

impl NodeMesh {
    /// Mesh with the given node lines (m); each strictly increasing, ≥ 2 lines.
    pub fn from_lines(xs: Vec<f64>, ys: Vec<f64>) -> Result<Self, NodeMeshError> {
        for (axis, c) in [("x", &xs), ("y", &ys)] {
            if c.len() < 2 {
                return Err(NodeMeshError(format!(
                    "{axis}: {} node lines, need at least 2",
                    c.len()
                )));
            }
            if let Some(k) = c.iter().position(|v| !v.is_finite()) {
                return Err(NodeMeshError(format!(
                    "{axis}: node line {k} is {} (not finite)",
                    c[k]
                )));
            }
            if let Some(k) = c.windows(2).position(|w| w[1] <= w[0]) {
                return Err(NodeMeshError(format!(
                    "{axis}: node lines {k} and {} not increasing ({} m, {} m)",
                    k + 1,
                    c[k],
                    c[k + 1]
                )));
            }
        }
        Ok(Self { xs, ys })
    }

    /// Uniform `nx × ny` elements over `[0, lx] × [0, ly]` (m).
    pub fn uniform(lx: f64, ly: f64, nx: usize, ny: usize) -> Result<Self, NodeMeshError> {
        Self::from_lines(
            Grading::Uniform.lines(lx, nx),
            Grading::Uniform.lines(ly, ny),
        )
    }

    /// `nx × ny` elements over `[0, lx] × [0, ly]` with a grading per axis.
    pub fn graded(
        lx: f64,
        ly: f64,
        nx: usize,
        ny: usize,
        gx: Grading,
        gy: Grading,
    ) -> Result<Self, NodeMeshError> {
        Self::from_lines(gx.lines(lx, nx), gy.lines(ly, ny))
    }

    /// Node lines along x (m).
    pub fn xs(&self) -> &[f64] {
        &self.xs
    }

    /// Node lines along y (m).
    pub fn ys(&self) -> &[f64] {
        &self.ys
    }

    /// Elements along x.
    pub fn nx(&self) -> usize {
        self.xs.len() - 1
    }

    /// Elements along y.
    pub fn ny(&self) -> usize {
        self.ys.len() - 1
    }

    /// Number of nodes `(nx+1)(ny+1)`.
    pub fn n_nodes(&self) -> usize {
        self.xs.len() * self.ys.len()
    }

    /// Number of elements `nx·ny`.
    pub fn n_elements(&self) -> usize {
        self.nx() * self.ny()
    }

    /// Node number of grid point `(i, j)`.
    pub fn node(&self, i: usize, j: usize) -> usize {
        j * self.xs.len() + i
    }

    /// Grid indices `(i, j)` of node `k`.
    pub fn node_ij(&self, k: usize) -> (usize, usize) {
        (k % self.xs.len(), k / self.xs.len())
    }

    /// Coordinates (m) of node `k`.
    pub fn node_xy(&self, k: usize) -> [f64; 2] {
        let (i, j) = self.node_ij(k);
        [self.xs[i], self.ys[j]]
    }

    /// The four nodes of element `e`, counter-clockwise from the lower left.
    pub fn element_nodes(&self, e: usize) -> [usize; 4] {
        let (i, j) = (e % self.nx(), e / self.nx());
        let n0 = self.node(i, j);
        let row = self.xs.len();
        [n0, n0 + 1, n0 + row + 1, n0 + row]
    }

    /// Lower-left corner and sides `(x0, y0, hx, hy)` (m) of element `e`.
    pub fn element_box(&self, e: usize) -> (f64, f64, f64, f64) {
        let (i, j) = (e % self.nx(), e / self.nx());
        (
            self.xs[i],
            self.ys[j],
            self.xs[i + 1] - self.xs[i],
            self.ys[j + 1] - self.ys[j],
        )
    }

    /// Nodes on a wall, in increasing coordinate along it.
    pub fn wall_nodes(&self, wall: Wall) -> Vec<usize> {
        let (nxn, nyn) = (self.xs.len(), self.ys.len());
        match wall {
            Wall::Bottom => (0..nxn).map(|i| self.node(i, 0)).collect(),
            Wall::Top => (0..nxn).map(|i| self.node(i, nyn - 1)).collect(),
            Wall::Left => (0..nyn).map(|j| self.node(0, j)).collect(),
            Wall::Right => (0..nyn).map(|j| self.node(nxn - 1, j)).collect(),
        }
    }
}

/// Distribution of node lines along one axis of length `L`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Grading {
    /// Equal spacing `L/n`.
    Uniform,
    /// Clustered towards both ends: `x_k = L/2 (1 + tanh(β(2k/n − 1)) / tanh β)`,
    /// β > 0 (larger β, finer at the walls; β → 0 is uniform).
    BothEnds {
        /// Stretching parameter β (dimensionless).
        beta: f64,
    },
    /// Geometric: each element `ratio` times the previous one (ratio < 1 refines
    /// towards `L`, ratio > 1 towards 0).
    Geometric {
        /// Ratio of consecutive element sizes.
        ratio: f64,
    },
}

impl Grading {
    /// The `n + 1` node lines over `[0, length]`.
    pub fn lines(self, length: f64, n: usize) -> Vec<f64> {
        let n = n.max(1);
        let s: Vec<f64> = match self {
            Grading::Uniform => (0..=n).map(|k| k as f64 / n as f64).collect(),
            Grading::BothEnds { beta } if beta > 1e-12 => (0..=n)
                .map(|k| {
                    0.5 * (1.0 + (beta * (2.0 * k as f64 / n as f64 - 1.0)).tanh() / beta.tanh())
                })
                .collect(),
            Grading::BothEnds { .. } => (0..=n).map(|k| k as f64 / n as f64).collect(),
            Grading::Geometric { ratio } if (ratio - 1.0).abs() > 1e-12 && ratio > 0.0 => {
                // h_k = h0 r^k, Σ h_k = h0 (r^n − 1)/(r − 1) = 1.
                let total = (ratio.powi(n as i32) - 1.0) / (ratio - 1.0);
                let mut x = 0.0;
                let mut out = vec![0.0];
                for k in 0..n {
                    x += ratio.powi(k as i32) / total;
                    out.push(x);
                }
                out
            }
            Grading::Geometric { .. } => (0..=n).map(|k| k as f64 / n as f64).collect(),
        };
        let mut lines: Vec<f64> = s.into_iter().map(|v| v * length).collect();
        // Exact end points whatever the rounding of the formula.
        lines[0] = 0.0;
        lines[n] = length;
        lines
    }
}
