//! `castfmu bench NAME`: run a benchmark case at every preset, compare with its analytic
//! or published answer and time it; the result is a table (preset, mesh, Δt, error,
//! wall time) — the speed/accuracy trade, measured.
//!
//! This module is the table of names only. Each benchmark is a module of its own,
//! built on two leaf modules that know no benchmark: [`table`] (the rows and their
//! printing) and [`timing`] (repeated runs, medians).

pub mod bifilm;
pub mod cavity;
pub mod convection;
pub mod couple;
pub mod cylinder;
pub mod disk;
pub mod fmu_overhead;
pub mod fsi_cost;
pub mod macroseg;
pub mod plate;
pub mod plate_flow;
pub mod porosity;
pub mod refinement;
pub mod stefan;
pub mod table;
pub mod timing;

use anyhow::bail;

pub use table::{BenchRow, BenchTable};

/// Benchmarks `castfmu bench` knows.
pub const BENCHMARKS: &[&str] = &[
    "stefan",
    "plate",
    "fmu",
    "disk",
    "fsicost",
    "creeping",
    "sedimentation",
    "cavity",
    "softdisk",
    "stability",
    "modes",
    "plate-flow",
    "porosity",
    "couple",
    "convection",
    "cylinder",
    "shedding",
    "macroseg",
    "chill",
    "refinement",
];

/// Options of `castfmu bench`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BenchOptions {
    /// plate-flow: add the (long) accurate preset as the reference row; porosity:
    /// add the three castings at the accurate preset to the trend table; shedding:
    /// add d/16 at T/65 and backward Euler's rows.
    pub accurate: bool,
}

/// Runs benchmark `name` at every preset (default options).
pub fn bench(name: &str) -> anyhow::Result<BenchTable> {
    bench_with(name, BenchOptions::default())
}

/// Runs benchmark `name` at every preset.
pub fn bench_with(name: &str, options: BenchOptions) -> anyhow::Result<BenchTable> {
    match name {
        "stefan" => stefan::stefan(),
        "plate" => plate::plate(),
        "fmu" => fmu_overhead::fmu_overhead(),
        "disk" => disk::disk(),
        "fsicost" => fsi_cost::fsicost(),
        "creeping" => disk::creeping(),
        "sedimentation" => disk::sedimentation(),
        "cavity" => cavity::cavity(),
        "softdisk" => bifilm::softdisk(),
        "stability" => bifilm::stability(),
        "modes" => bifilm::modes(),
        "plate-flow" => plate_flow::plate_flow(options.accurate),
        "porosity" => porosity::porosity(options.accurate),
        "couple" => couple::couple_bench(),
        "convection" => convection::convection(),
        "cylinder" => cylinder::cylinder(),
        "shedding" => cylinder::shedding(options.accurate),
        "macroseg" => macroseg::macroseg(),
        "chill" => macroseg::chill(),
        "refinement" => refinement::refinement(),
        _ => bail!(
            "unknown benchmark `{name}`; known: {}",
            BENCHMARKS.join(", ")
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_benchmark_lists_the_known_ones() {
        let err = bench("nope").unwrap_err().to_string();
        assert!(err.contains("stefan"), "{err}");
    }
}
