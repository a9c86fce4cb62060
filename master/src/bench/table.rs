//! A benchmark's result as printed: one row per preset or study point (mesh, Δt,
//! error, wall time, observed order) and the notes under it.

use std::fmt;

/// One row of a benchmark table.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchRow {
    /// Preset name, or the study the row belongs to (`space`, `time`).
    pub preset: String,
    /// Mesh as `nx×ny`.
    pub mesh: String,
    /// Time step (s).
    pub dt: f64,
    /// Error measure of the case (relative, unless the case says otherwise).
    pub error: f64,
    /// Median wall time over the repeats (s).
    pub wall_time: f64,
    /// Observed order of convergence against the previous row of the same study.
    pub order: Option<f64>,
}

/// A benchmark's result.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchTable {
    pub name: String,
    /// What `error` measures, e.g. "front position, relative to Neumann's solution".
    pub error_meaning: String,
    pub rows: Vec<BenchRow>,
    /// Further lines printed under the table (ratios, ranges, notes).
    pub notes: Vec<String>,
}

impl fmt::Display for BenchTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "benchmark {}: error = {}", self.name, self.error_meaning)?;
        writeln!(
            f,
            "{:<10} {:>10} {:>12} {:>12} {:>10} {:>7}",
            "preset", "mesh", "dt (s)", "error", "wall (s)", "order"
        )?;
        for r in &self.rows {
            let order = r.order.map_or(String::new(), |o| format!("{o:.2}"));
            writeln!(
                f,
                "{:<10} {:>10} {:>12.4e} {:>12.4e} {:>10.3} {:>7}",
                r.preset, r.mesh, r.dt, r.error, r.wall_time, order
            )?;
        }
        for n in &self.notes {
            writeln!(f, "{n}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_prints_every_column() {
        let t = BenchTable {
            name: "stefan".into(),
            error_meaning: "front position, relative".into(),
            rows: vec![BenchRow {
                preset: "fast".into(),
                mesh: "60×1".into(),
                dt: 0.5,
                error: 0.012,
                wall_time: 0.02,
                order: Some(1.98),
            }],
            notes: vec!["a note".into()],
        };
        let s = t.to_string();
        assert!(
            s.contains("fast")
                && s.contains("60×1")
                && s.contains("1.2000e-2")
                && s.contains("1.98")
                && s.contains("a note"),
            "{s}"
        );
    }
}
