//! The plain description of a field that every writer takes: cell-centred values on a
//! rectangular, possibly graded mesh.

/// Cell-centred arrays on a rectangular mesh with cell edges `x_edges` × `y_edges`
/// (m, strictly increasing; a graded mesh simply has unequal spacing).
///
/// Cell `(i, j)` spans `[x_edges[i], x_edges[i+1]] × [y_edges[j], y_edges[j+1]]` and
/// its value is `array[i + nx * j]` (i fastest), for `nx = x_edges.len() - 1`.
#[derive(Debug, Clone, Copy)]
pub struct StructuredField<'a> {
    pub x_edges: &'a [f64],
    pub y_edges: &'a [f64],
    /// `(name, values)`; names are what ParaView and the picture titles show, e.g.
    /// `"T"` or `"liquid_fraction"`.
    pub cell_arrays: &'a [(&'a str, &'a [f64])],
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FieldError {
    #[error("{axis}_edges has {len} entries; a mesh needs at least 2 (one cell)")]
    TooFewEdges { axis: char, len: usize },
    #[error("{axis}_edges must be finite and strictly increasing, but entry {index} is {value} after {previous}")]
    EdgesNotIncreasing {
        axis: char,
        index: usize,
        value: f64,
        previous: f64,
    },
    #[error("cell array `{name}` has {len} values, the {nx}×{ny} mesh has {cells} cells")]
    WrongLength {
        name: String,
        len: usize,
        nx: usize,
        ny: usize,
        cells: usize,
    },
    #[error("no cell array named `{0}`")]
    NoSuchArray(String),
}

impl<'a> StructuredField<'a> {
    /// Number of cells along x.
    pub fn nx(&self) -> usize {
        self.x_edges.len().saturating_sub(1)
    }

    /// Number of cells along y.
    pub fn ny(&self) -> usize {
        self.y_edges.len().saturating_sub(1)
    }

    pub fn cell_count(&self) -> usize {
        self.nx() * self.ny()
    }

    /// Number of mesh vertices, `(nx + 1)(ny + 1)`.
    pub fn point_count(&self) -> usize {
        self.x_edges.len() * self.y_edges.len()
    }

    /// Checks the edges and every array's length; writers call it first.
    pub fn validate(&self) -> Result<(), FieldError> {
        for (axis, edges) in [('x', self.x_edges), ('y', self.y_edges)] {
            if edges.len() < 2 {
                return Err(FieldError::TooFewEdges {
                    axis,
                    len: edges.len(),
                });
            }
            for (index, pair) in edges.windows(2).enumerate() {
                let ordered = pair[0].is_finite() && pair[1].is_finite() && pair[0] < pair[1];
                if !ordered {
                    return Err(FieldError::EdgesNotIncreasing {
                        axis,
                        index: index + 1,
                        value: pair[1],
                        previous: pair[0],
                    });
                }
            }
        }
        let cells = self.cell_count();
        for (name, values) in self.cell_arrays {
            if values.len() != cells {
                return Err(FieldError::WrongLength {
                    name: name.to_string(),
                    len: values.len(),
                    nx: self.nx(),
                    ny: self.ny(),
                    cells,
                });
            }
        }
        Ok(())
    }

    /// The values of the array called `name`.
    pub fn array(&self, name: &str) -> Result<&'a [f64], FieldError> {
        self.cell_arrays
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
            .ok_or_else(|| FieldError::NoSuchArray(name.to_string()))
    }

    /// Index of the cell containing `(x, y)`, or `None` outside the mesh. A point on an
    /// interior edge belongs to the cell above/right of it.
    pub fn cell_at(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        Some((locate(self.x_edges, x)?, locate(self.y_edges, y)?))
    }
}

/// Interval `k` with `edges[k] <= v < edges[k+1]` (the last interval is closed).
fn locate(edges: &[f64], v: f64) -> Option<usize> {
    let (first, last) = (*edges.first()?, *edges.last()?);
    // NaN is in no range.
    if !(first..=last).contains(&v) {
        return None;
    }
    // Number of edges <= v, minus one, clamped to the last cell for v == last.
    let k = edges.partition_point(|&e| e <= v);
    Some(k.saturating_sub(1).min(edges.len() - 2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validate_reports_the_wrong_array() {
        let x = [0.0, 1.0, 3.0];
        let y = [0.0, 2.0];
        let t = [1.0, 2.0, 3.0];
        let f = StructuredField {
            x_edges: &x,
            y_edges: &y,
            cell_arrays: &[("T", &t)],
        };
        let err = f.validate().unwrap_err();
        assert!(err.to_string().contains("`T` has 3 values"), "{err}");
    }

    #[test]
    fn validate_refuses_non_increasing_edges() {
        let x = [0.0, 1.0, 1.0];
        let y = [0.0, f64::NAN];
        let f = StructuredField {
            x_edges: &x,
            y_edges: &y,
            cell_arrays: &[],
        };
        assert!(matches!(
            f.validate(),
            Err(FieldError::EdgesNotIncreasing { axis: 'x', .. })
        ));
    }

    #[test]
    fn cell_at_on_a_graded_mesh() {
        let x = [0.0, 1.0, 3.0, 7.0];
        let y = [0.0, 0.5, 1.0];
        let f = StructuredField {
            x_edges: &x,
            y_edges: &y,
            cell_arrays: &[],
        };
        assert_eq!(f.cell_at(0.0, 0.0), Some((0, 0)));
        assert_eq!(f.cell_at(2.0, 0.7), Some((1, 1)));
        assert_eq!(f.cell_at(3.0, 0.5), Some((2, 1)));
        assert_eq!(f.cell_at(7.0, 1.0), Some((2, 1)));
        assert_eq!(f.cell_at(7.1, 1.0), None);
        assert_eq!(f.cell_at(f64::NAN, 0.2), None);
    }
}
