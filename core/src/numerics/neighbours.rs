//! Fixed-radius neighbour search by a cell list (uniform bins), never
//! all-pairs: the points are bucketed once (counting sort, O(n)) into square
//! cells of side c; a query for the points within r of x visits only the
//! cells overlapping the square [x − r, x + r]², i.e. (2⌈r/c⌉ + 1)² cells.
//! With c ≈ r (the MLS support, PHYSICS.md part B (3.15)) that is 9 cells and
//! O(number of neighbours) work per query.
//!
//! Particles move every step (3.22): [`CellList::rebuild`] re-bins them
//! reusing the buffers.

use thiserror::Error;

/// Largest number of cells accepted (a bounding box far larger than the cell
/// size, usually a particle that left to infinity or a wrong unit).
pub const MAX_CELLS: usize = 1 << 24;

/// Failure to build a cell list.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum NeighbourError {
    /// The cell size is not a positive finite length.
    #[error("cell-list cell size {0} m is not a positive finite length")]
    CellSize(f64),
    /// A point coordinate is not finite.
    #[error("point {index} at ({x}, {y}) m is not finite")]
    NonFinite {
        /// Index of the point.
        index: usize,
        /// x [m].
        x: f64,
        /// y [m].
        y: f64,
    },
    /// Bounding box / cell size gives too many cells.
    #[error(
        "cell list of {nx} x {ny} cells (bounding box {width:.3e} x {height:.3e} m, cell {cell:.3e} m) \
         exceeds {MAX_CELLS} cells"
    )]
    TooManyCells {
        /// Cells along x.
        nx: usize,
        /// Cells along y.
        ny: usize,
        /// Bounding-box width [m].
        width: f64,
        /// Bounding-box height [m].
        height: f64,
        /// Cell size [m].
        cell: f64,
    },
}

/// Points bucketed into uniform square cells.
#[derive(Debug, Clone, Default)]
pub struct CellList {
    origin: [f64; 2],
    cell: f64,
    nx: usize,
    ny: usize,
    /// `start[c]..start[c+1]` indexes `items`/`sorted` for cell c (row-major).
    start: Vec<usize>,
    /// Original point indices, grouped by cell.
    items: Vec<usize>,
    /// Copies of the points in `items` order (contiguous per cell).
    sorted: Vec<[f64; 2]>,
    cell_of: Vec<usize>,
}

impl CellList {
    /// Bins `points` [m] into cells of side `cell_size` [m].
    pub fn new(points: &[[f64; 2]], cell_size: f64) -> Result<Self, NeighbourError> {
        let mut list = Self::default();
        list.rebuild(points, cell_size)?;
        Ok(list)
    }

    /// Re-bins `points` reusing the buffers.
    pub fn rebuild(&mut self, points: &[[f64; 2]], cell_size: f64) -> Result<(), NeighbourError> {
        if !(cell_size.is_finite() && cell_size > 0.0) {
            return Err(NeighbourError::CellSize(cell_size));
        }
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for (index, p) in points.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(NeighbourError::NonFinite {
                    index,
                    x: p[0],
                    y: p[1],
                });
            }
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        if points.is_empty() {
            lo = [0.0; 2];
            hi = [0.0; 2];
        }
        let width = hi[0] - lo[0];
        let height = hi[1] - lo[1];
        let fx = (width / cell_size).floor() + 1.0;
        let fy = (height / cell_size).floor() + 1.0;
        if fx * fy > MAX_CELLS as f64 {
            return Err(NeighbourError::TooManyCells {
                nx: fx as usize,
                ny: fy as usize,
                width,
                height,
                cell: cell_size,
            });
        }
        self.origin = lo;
        self.cell = cell_size;
        self.nx = fx as usize;
        self.ny = fy as usize;
        let ncell = self.nx * self.ny;
        self.start.clear();
        self.start.resize(ncell + 1, 0);
        self.cell_of.clear();
        for p in points {
            let c = self.cell_index(p);
            self.cell_of.push(c);
            self.start[c + 1] += 1;
        }
        for c in 0..ncell {
            self.start[c + 1] += self.start[c];
        }
        self.items.clear();
        self.items.resize(points.len(), 0);
        self.sorted.clear();
        self.sorted.resize(points.len(), [0.0; 2]);
        // Counting sort: `fill` is the next free slot of each cell.
        let mut fill: Vec<usize> = self.start[..ncell].to_vec();
        for (i, p) in points.iter().enumerate() {
            let c = self.cell_of[i];
            self.items[fill[c]] = i;
            self.sorted[fill[c]] = *p;
            fill[c] += 1;
        }
        Ok(())
    }

    #[inline]
    fn cell_index(&self, p: &[f64; 2]) -> usize {
        let i = (((p[0] - self.origin[0]) / self.cell) as usize).min(self.nx - 1);
        let j = (((p[1] - self.origin[1]) / self.cell) as usize).min(self.ny - 1);
        j * self.nx + i
    }

    /// Number of binned points.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether no point is binned.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// Cell side [m].
    pub fn cell_size(&self) -> f64 {
        self.cell
    }

    /// Indices of the points with |p − x| ≤ r, appended to `out` after
    /// clearing it (cell order, not sorted).
    pub fn within(&self, x: [f64; 2], r: f64, out: &mut Vec<usize>) {
        out.clear();
        if self.items.is_empty() || r.is_nan() || r < 0.0 {
            return;
        }
        // Cell range covering [x − r, x + r], clamped to the grid.
        let range = |xk: f64, o: f64, n: usize| -> Option<(usize, usize)> {
            let a = ((xk - r - o) / self.cell).floor();
            let b = ((xk + r - o) / self.cell).floor();
            if b < 0.0 || a > (n - 1) as f64 || a.is_nan() || b.is_nan() {
                return None;
            }
            Some((a.max(0.0) as usize, (b as usize).min(n - 1)))
        };
        let Some((i0, i1)) = range(x[0], self.origin[0], self.nx) else {
            return;
        };
        let Some((j0, j1)) = range(x[1], self.origin[1], self.ny) else {
            return;
        };
        let r2 = r * r;
        for j in j0..=j1 {
            let row = j * self.nx;
            for k in self.start[row + i0]..self.start[row + i1 + 1] {
                let p = self.sorted[k];
                let dx = p[0] - x[0];
                let dy = p[1] - x[1];
                if dx * dx + dy * dy <= r2 {
                    out.push(self.items[k]);
                }
            }
        }
    }
}
