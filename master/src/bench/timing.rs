//! Timing a benchmark on a noisy machine: repeated runs and their median.

/// Median of the wall times of `repeats` runs of `run` (these machines are noisy);
/// the other results are those of the last run (the solver is deterministic).
pub fn median_run<T>(
    repeats: usize,
    mut run: impl FnMut() -> anyhow::Result<T>,
    wall: impl Fn(&T) -> f64,
) -> anyhow::Result<(T, f64)> {
    let mut times = Vec::with_capacity(repeats);
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let r = run()?;
        times.push(wall(&r));
        last = Some(r);
    }
    // repeats.max(1) ≥ 1 iterations ran, so `last` is set.
    Ok((last.expect("at least one run"), median(times)))
}

/// The median of `values` (the upper one of an even count); `values` must not be
/// empty.
pub fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}
