//! The exchange grid (DESIGN.md "Exchanging fields"): FMI 2.0 carries only scalars,
//! so a field crosses between the FMUs as samples on a fixed [`GRID_NX`] × [`GRID_NY`]
//! grid of points over a rectangle — Casting.fmu's `window.T/u/v[i,j]` outputs,
//! Bifilm.fmu's `farfield.u/v[i,j]` inputs. Declared once here.
//!
//! Point (i, j), 0-based, sits at (x0 + i W/(nx−1), y0 + j H/(ny−1)), the rectangle's
//! edges included (a single point along an axis sits at its centre); values are
//! stored `i + nx j` (i fastest). [`ExchangeGrid::interpolate`] is bilinear between
//! the points, so any field linear in x and y is reproduced exactly (to rounding).

/// Exchange grid points along x of the FMU variables.
pub const GRID_NX: usize = 11;
/// Exchange grid points along y of the FMU variables.
pub const GRID_NY: usize = 21;
/// Points of the FMU exchange grid.
pub const GRID_POINTS: usize = GRID_NX * GRID_NY;

/// An `nx × ny` grid of sample points over the rectangle `[x0, x0 + width] × [y0, y0 +
/// height]` (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExchangeGrid {
    /// Left edge (m).
    pub x0: f64,
    /// Bottom edge (m).
    pub y0: f64,
    /// Width (m).
    pub width: f64,
    /// Height (m).
    pub height: f64,
    /// Points along x (at least 1).
    pub nx: usize,
    /// Points along y (at least 1).
    pub ny: usize,
}

impl ExchangeGrid {
    /// The FMU grid ([`GRID_NX`] × [`GRID_NY`]) over `[0, width] × [0, height]` (m).
    pub fn fmu(width: f64, height: f64) -> Self {
        Self {
            x0: 0.0,
            y0: 0.0,
            width,
            height,
            nx: GRID_NX,
            ny: GRID_NY,
        }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.nx.max(1) * self.ny.max(1)
    }

    /// Whether the grid has no points (never: counts below 1 count as 1).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Storage index of point (i, j): `i + nx j`.
    pub fn index(&self, i: usize, j: usize) -> usize {
        i + self.nx.max(1) * j
    }

    /// Position (m) of point (i, j), 0-based.
    pub fn point(&self, i: usize, j: usize) -> [f64; 2] {
        [
            coordinate(self.x0, self.width, i, self.nx.max(1)),
            coordinate(self.y0, self.height, j, self.ny.max(1)),
        ]
    }

    /// All points in storage order (i fastest).
    pub fn points(&self) -> Vec<[f64; 2]> {
        let (nx, ny) = (self.nx.max(1), self.ny.max(1));
        let mut p = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                p.push(self.point(i, j));
            }
        }
        p
    }

    /// Bilinear interpolation at (x, y) (m) of `values` stored in grid order, the
    /// position clamped to the rectangle (NaN counts as its lower-left corner). Needs at
    /// least two points along each axis.
    pub fn interpolate(&self, values: &[f64], x: f64, y: f64) -> f64 {
        let (i, fx) = cell((x - self.x0) / self.width, self.nx);
        let (j, fy) = cell((y - self.y0) / self.height, self.ny);
        let k = self.index(i, j);
        let (a00, a10) = (values[k], values[k + 1]);
        let (a01, a11) = (values[k + self.nx], values[k + self.nx + 1]);
        (1.0 - fy) * ((1.0 - fx) * a00 + fx * a10) + fy * ((1.0 - fx) * a01 + fx * a11)
    }
}

/// Coordinate of point `k` of `n` spanning `[origin, origin + length]` edges included.
fn coordinate(origin: f64, length: f64, k: usize, n: usize) -> f64 {
    if n == 1 {
        origin + 0.5 * length
    } else {
        origin + length * k as f64 / (n - 1) as f64
    }
}

/// Cell index and local coordinate in [0, 1] of the normalised position `s` ∈ [0, 1]
/// on a line of `n ≥ 2` points.
fn cell(s: f64, n: usize) -> (usize, f64) {
    let cells = (n - 1) as f64;
    let t = if s.is_nan() { 0.0 } else { s.clamp(0.0, 1.0) } * cells;
    let k = (t.floor() as usize).min(n - 2);
    (k, t - k as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_span_the_rectangle_edges_included() {
        let g = ExchangeGrid {
            x0: 0.01,
            y0: 0.02,
            width: 0.1,
            height: 0.2,
            nx: GRID_NX,
            ny: GRID_NY,
        };
        let p = g.points();
        assert_eq!(p.len(), GRID_POINTS);
        assert_eq!(p[0], [0.01, 0.02]);
        let last = p[g.index(GRID_NX - 1, GRID_NY - 1)];
        // 0.01 + 0.1 and 0.02 + 0.2 in floating point: exact to one rounding.
        assert!((last[0] - 0.11).abs() < 1e-15 && (last[1] - 0.22).abs() < 1e-15);
        let single = ExchangeGrid { nx: 1, ny: 1, ..g };
        assert_eq!(single.points(), vec![[0.01 + 0.05, 0.02 + 0.1]]);
    }

    #[test]
    fn interpolation_reproduces_a_linear_field() {
        let g = ExchangeGrid::fmu(0.01, 0.02);
        let f = |[x, y]: [f64; 2]| 3.0 + 200.0 * x - 50.0 * y;
        let values: Vec<f64> = g.points().into_iter().map(f).collect();
        for &(x, y) in &[(0.0, 0.0), (0.0033, 0.0171), (0.01, 0.02), (0.0071, 0.0004)] {
            // Bilinear weights sum to 1: a linear field is exact to a few roundings of
            // values of order 5.
            assert!((g.interpolate(&values, x, y) - f([x, y])).abs() < 1e-13);
        }
        // Outside: clamped to the edge.
        assert_eq!(g.interpolate(&values, -1.0, 0.0), f([0.0, 0.0]));
    }
}
