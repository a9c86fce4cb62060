//! `castfmu bench macroseg`: the SMACS Pb-18Sn side-cooled cavity
//! (scenes/macroseg-cavity-pbsn.toml) at three meshes, the numbers a comparison with
//! the benchmark's participants needs: the final segregation map's extremes, the
//! global macrosegregation index, the number of channels, and their mesh convergence.
//! `castfmu bench chill`: the inverse-segregation column
//! (scenes/inverse-segregation-column.toml) from 25 to 400 cells against the closed
//! form of the chill-face composition (core/tests/casting/inverse_segregation.rs).

use std::time::Instant;

use castfmu_core::casting::{CastingConfig, CastingSimulation};
use castfmu_core::verification::segregation::BinaryAlloy;

use super::table::{BenchRow, BenchTable};

const CAVITY: &str = include_str!("../../../scenes/macroseg-cavity-pbsn.toml");
const COLUMN: &str = include_str!("../../../scenes/inverse-segregation-column.toml");

/// The cavity meshes (nx, ny) and time steps (s): the scene's 50 × 30 at 0.5 s,
/// halved and doubled with Δt ∝ Δx.
const CAVITY_MESHES: [(u32, u32, f64); 3] = [(25, 15, 1.0), (50, 30, 0.5), (100, 60, 0.25)];

/// A channel is a connected group (4-neighbour) of at least this many cells ...
const CHANNEL_MIN_CELLS: usize = 3;
/// ... whose segregation exceeds this fraction of C0 ...
const CHANNEL_THRESHOLD: f64 = 0.05;
/// ... and that stays below this fraction of the height (the Sn-rich top layer is
/// not a channel).
const CHANNEL_MAX_HEIGHT: f64 = 0.9;

/// The final Sn map of one cavity run, as the benchmark reports it.
#[derive(Debug, Clone, Copy)]
pub struct CavityMap {
    /// Lowest and highest mixture composition C̄ (wt%).
    pub min: f64,
    pub max: f64,
    /// Global macrosegregation index, volume mean of |C̄ − C0| / C0 (–).
    pub gmi_mean: f64,
    /// Its RMS variant, √(mean of (C̄ − C0)²) / C0 (–).
    pub gmi_rms: f64,
    /// Channels (see [`CHANNEL_MIN_CELLS`]).
    pub channels: usize,
    /// Time of complete solidification (s).
    pub solid_at: f64,
}

/// Connected groups of `flag`ged cells on an nx × ny grid with at least `min` cells.
fn count_groups(flag: &[bool], nx: usize, ny: usize, min: usize) -> usize {
    let mut seen = vec![false; flag.len()];
    let mut count = 0;
    for start in 0..flag.len() {
        if !flag[start] || seen[start] {
            continue;
        }
        let (mut stack, mut size) = (vec![start], 0);
        seen[start] = true;
        while let Some(c) = stack.pop() {
            size += 1;
            let (i, j) = (c % nx, c / nx);
            let mut near = Vec::with_capacity(4);
            if i > 0 {
                near.push(c - 1);
            }
            if i + 1 < nx {
                near.push(c + 1);
            }
            if j > 0 {
                near.push(c - nx);
            }
            if j + 1 < ny {
                near.push(c + nx);
            }
            for n in near {
                if flag[n] && !seen[n] {
                    seen[n] = true;
                    stack.push(n);
                }
            }
        }
        count += usize::from(size >= min);
    }
    count
}

/// Runs the cavity at `nx × ny`, Δt `dt`, to complete solidification.
pub fn cavity_map(nx: u32, ny: u32, dt: f64) -> anyhow::Result<(CavityMap, f64)> {
    let mut cfg = CastingConfig::from_toml_str(CAVITY)?;
    cfg.mesh.nx = Some(nx);
    cfg.mesh.ny = Some(ny);
    cfg.time.dt = Some(dt);
    let c0 = cfg.alloy.si.c0 / 100.0;
    let start = Instant::now();
    let mut sim = CastingSimulation::new(&cfg)?;
    sim.run_to_end(5.0, |_| {})?;
    let wall = start.elapsed().as_secs_f64();
    let mesh = sim.mesh();
    let seg = sim
        .segregation("Si")
        .ok_or_else(|| anyhow::anyhow!("the cavity scene transports Sn (the Si slot)"))?;
    let (mut abs, mut sq, mut volume) = (0.0, 0.0, 0.0);
    let mut flag = vec![false; seg.len()];
    for j in 0..mesh.ny {
        for i in 0..mesh.nx {
            let c = mesh.index(i, j);
            let v = mesh.volume(i, j);
            abs += v * seg[c].abs();
            sq += v * seg[c] * seg[c];
            volume += v;
            flag[c] =
                seg[c] > CHANNEL_THRESHOLD * c0 && mesh.yc[j] < CHANNEL_MAX_HEIGHT * mesh.height();
        }
    }
    let (lo, hi) = seg
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &s| {
            (l.min(s), h.max(s))
        });
    let map = CavityMap {
        min: 100.0 * (c0 + lo),
        max: 100.0 * (c0 + hi),
        gmi_mean: abs / volume / c0,
        gmi_rms: (sq / volume).sqrt() / c0,
        channels: count_groups(&flag, mesh.nx, mesh.ny, CHANNEL_MIN_CELLS),
        solid_at: sim.totals().solidification_end_time,
    };
    Ok((map, wall))
}

/// `castfmu bench macroseg`: the cavity at three meshes; error = the GMI's relative
/// difference from the finest mesh's.
pub fn macroseg() -> anyhow::Result<BenchTable> {
    let mut maps = Vec::new();
    for (nx, ny, dt) in CAVITY_MESHES {
        maps.push((nx, ny, dt, cavity_map(nx, ny, dt)?));
    }
    let finest = maps.last().map(|m| m.3 .0.gmi_mean).unwrap_or(f64::NAN);
    let mut notes = vec![
        format!(
            "GMI = volume mean of |C - C0| / C0 (RMS variant beside it); channels = connected groups of >= {CHANNEL_MIN_CELLS} cells with C - C0 > {CHANNEL_THRESHOLD} C0 below {CHANNEL_MAX_HEIGHT} of the height (a proxy of the benchmark's count by eye)"
        ),
        format!(
            "{:>8} {:>6} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9}",
            "mesh", "dt", "min C wt%", "max C wt%", "GMI", "GMI rms", "channels", "solid (s)"
        ),
    ];
    let mut rows = Vec::new();
    for (nx, ny, dt, (m, wall)) in &maps {
        notes.push(format!(
            "{:>8} {:>6} {:>10.3} {:>10.3} {:>10.4e} {:>10.4e} {:>9} {:>9.1}",
            format!("{nx}×{ny}"),
            dt,
            m.min,
            m.max,
            m.gmi_mean,
            m.gmi_rms,
            m.channels,
            m.solid_at
        ));
        rows.push(BenchRow {
            preset: "space-time".into(),
            mesh: format!("{nx}×{ny}"),
            dt: *dt,
            error: (m.gmi_mean - finest).abs() / finest,
            wall_time: *wall,
            order: None,
        });
    }
    // Observed order of the GMI from the three meshes (refinement ratio 2).
    if let [a, b, c] = maps.as_slice() {
        let (g1, g2, g3) = (a.3 .0.gmi_mean, b.3 .0.gmi_mean, c.3 .0.gmi_mean);
        notes.push(format!(
            "observed order of the GMI, log2(|G1 - G2| / |G2 - G3|): {:.2}",
            ((g1 - g2).abs() / (g2 - g3).abs()).log2()
        ));
    }
    Ok(BenchTable {
        name: "macroseg".into(),
        error_meaning: "global macrosegregation index, relative to the finest mesh's".into(),
        rows,
        notes,
    })
}

/// `castfmu bench chill`: the column at 25–400 cells (Δt ∝ Δy); error = the
/// chill-face C̄ − C0 (first two cells extrapolated to the face) relative to the
/// closed form, the first cell's in the notes.
pub fn chill() -> anyhow::Result<BenchTable> {
    let mut rows: Vec<BenchRow> = Vec::new();
    let mut notes = Vec::new();
    let mut previous: Option<(f64, f64)> = None;
    for ny in [25u32, 50, 100, 200, 400] {
        let mut cfg = CastingConfig::from_toml_str(COLUMN)?;
        cfg.mesh.ny = Some(ny);
        let dt = 0.5 * 100.0 / f64::from(ny);
        cfg.time.dt = Some(dt);
        let alloy = BinaryAlloy {
            c0: cfg.alloy.si.c0 / 100.0,
            k: cfg.alloy.si.k,
            c_eutectic: cfg.alloy.si.c_eutectic / 100.0,
            rho_l: cfg.alloy.rho_l,
            rho_s: cfg.alloy.rho_s,
        };
        let exact = alloy.chill_face_scheil() - alloy.c0;
        let start = Instant::now();
        let mut sim = CastingSimulation::new(&cfg)?;
        sim.run_to_end(5.0, |_| {})?;
        let wall = start.elapsed().as_secs_f64();
        let seg = sim
            .segregation("Si")
            .ok_or_else(|| anyhow::anyhow!("the column transports Si"))?;
        let face = 1.5 * seg[0] - 0.5 * seg[1];
        let (e_face, e_cell) = ((face / exact - 1.0).abs(), (seg[0] / exact - 1.0).abs());
        let order = previous.map(|(f, _)| (f / e_face).log2());
        let cell_order = previous.map_or(String::new(), |(_, c)| {
            format!(", order {:.2}", (c / e_cell).log2())
        });
        notes.push(format!(
            "{ny} cells: face C - C0 {:.5} wt%, first cell {:.5} wt% (error {:.3e}{cell_order}), closed form {:.5} wt%",
            100.0 * face,
            100.0 * seg[0],
            e_cell,
            100.0 * exact
        ));
        rows.push(BenchRow {
            preset: "space-time".into(),
            mesh: format!("1×{ny}"),
            dt,
            error: e_face,
            wall_time: wall,
            order,
        });
        previous = Some((e_face, e_cell));
    }
    Ok(BenchTable {
        name: "chill".into(),
        error_meaning: "chill-face C - C0, relative to the closed form (Scheil with the eutectic)"
            .into(),
        rows,
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_are_counted_by_connection_and_size() {
        // 4 × 3: a vertical streak of 3, a pair, a single cell diagonal to the pair.
        #[rustfmt::skip]
        let flag = [
            true,  false, true,  false,
            true,  false, true,  false,
            true,  false, false, true,
        ];
        let flag: Vec<bool> = flag.to_vec();
        assert_eq!(count_groups(&flag, 4, 3, 3), 1);
        assert_eq!(count_groups(&flag, 4, 3, 2), 2);
        assert_eq!(count_groups(&flag, 4, 3, 1), 3);
        assert_eq!(count_groups(&[false; 12], 4, 3, 1), 0);
    }
}
