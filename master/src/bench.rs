//! `castfmu bench NAME`: run a benchmark case at every preset, compare with its analytic
//! or published answer and time it; the result is a table (preset, mesh, Δt, error,
//! wall time) — the speed/accuracy trade, measured.

use std::fmt;

use anyhow::bail;

/// One row of a benchmark table.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchRow {
    pub preset: String,
    /// Mesh as `nx×ny`.
    pub mesh: String,
    /// Time step (s).
    pub dt: f64,
    /// Error measure of the case (relative, unless the case says otherwise).
    pub error: f64,
    /// Wall time (s).
    pub wall_time: f64,
}

/// A benchmark's result.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchTable {
    pub name: String,
    /// What `error` measures, e.g. "front position, relative to Neumann's solution".
    pub error_meaning: String,
    pub rows: Vec<BenchRow>,
}

impl fmt::Display for BenchTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "benchmark {}: error = {}", self.name, self.error_meaning)?;
        writeln!(
            f,
            "{:<10} {:>10} {:>12} {:>12} {:>10}",
            "preset", "mesh", "dt (s)", "error", "wall (s)"
        )?;
        for r in &self.rows {
            writeln!(
                f,
                "{:<10} {:>10} {:>12.4e} {:>12.4e} {:>10.3}",
                r.preset, r.mesh, r.dt, r.error, r.wall_time
            )?;
        }
        Ok(())
    }
}

/// Benchmarks `castfmu bench` knows.
pub const BENCHMARKS: &[&str] = &["stefan"];

/// Runs benchmark `name` at every preset.
pub fn bench(name: &str) -> anyhow::Result<BenchTable> {
    if !BENCHMARKS.contains(&name) {
        bail!(
            "unknown benchmark `{name}`; known: {}",
            BENCHMARKS.join(", ")
        );
    }
    bail!("`castfmu bench {name}` is not wired to the solver yet (see issue 2)")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_benchmark_lists_the_known_ones() {
        let err = bench("nope").unwrap_err().to_string();
        assert!(err.contains("stefan"), "{err}");
    }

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
            }],
        };
        let s = t.to_string();
        assert!(
            s.contains("fast") && s.contains("60×1") && s.contains("1.2000e-2"),
            "{s}"
        );
    }
}
