//! `castfmu bench refinement`: local refinement that follows the solid
//! (`castfmu_core::bifilm::iefgm::refinement`) against uniform meshes of the same
//! finest spacing, on the rigid-disk cases of `castfmu bench disk` / `creeping`:
//!
//! * **creeping settling** (μ = 2 Pa s, the disk centred; steady at 0.1 s): the speed
//!   against Faxén's wall-corrected one on the 41 × 81 base refined 0–3 times, and on
//!   the uniform 81 × 161 of the 1-level spacing — the error, the wall time, and the
//!   cost ratio at equal finest spacing;
//! * **the Table 3.1 disk** (ρs = 12000, falling; v(0.125 s)): 41 × 81 refined 0–2
//!   times beside uniform 81 × 161 — the patch moves with the falling disk.

use castfmu_core::verification::disk::{faxen_settling_velocity, run_disk, DiskCase, DiskRun};

use super::disk::creeping_case;
use super::table::{BenchRow, BenchTable};

fn last(run: &DiskRun) -> f64 {
    *run.velocity.last().unwrap_or(&f64::NAN)
}

fn label(case: &DiskCase) -> String {
    if case.refinement_levels > 0 {
        format!(
            "{}x{}+L{}",
            case.elements[0], case.elements[1], case.refinement_levels
        )
    } else {
        format!("{}x{}", case.elements[0], case.elements[1])
    }
}

/// The cases: (study, case), in the order of the table.
fn cases() -> Vec<(&'static str, DiskCase)> {
    let mut out = Vec::new();
    for levels in 0..=3 {
        let mut c = creeping_case([41, 81]);
        c.refinement_levels = levels;
        out.push(("creeping", c));
    }
    out.push(("creeping", creeping_case([81, 161])));
    for levels in 0..=2 {
        let mut c = DiskCase::table_3_1();
        c.max_step = 2e-3;
        c.safety = 1.0;
        c.refinement_levels = levels;
        out.push(("falling", c));
    }
    let mut fine = DiskCase::table_3_1();
    fine.max_step = 2e-3;
    fine.safety = 1.0;
    fine.elements = [81, 161];
    out.push(("falling", fine));
    out
}

/// Runs every case once (their wall time is the run's).
pub fn refinement() -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = vec![
        "study | mesh | v m/s | reference | v/ref | wall s (creeping: Faxen's speed; falling: the 81x161+... finest run)"
            .to_string(),
    ];
    let mut runs = Vec::new();
    for (study, case) in cases() {
        let r = if study == "creeping" {
            run_disk(&case, 0.1, 0.02)?
        } else {
            run_disk(&case, 0.125, 0.0125)?
        };
        runs.push((study, case, r));
    }
    // The falling disk's reference: its finest refined run (41x81+L2, the 161 x 321
    // spacing at the disk).
    let falling_ref = runs
        .iter()
        .filter(|(s, c, _)| *s == "falling" && c.refinement_levels == 2)
        .map(|(_, _, r)| last(r))
        .next()
        .unwrap_or(f64::NAN);
    for (study, case, r) in &runs {
        let v = last(r);
        let reference = if *study == "creeping" {
            faxen_settling_velocity(&case.settling, case.domain[0])
        } else {
            falling_ref
        };
        rows.push(BenchRow {
            preset: study.to_string(),
            mesh: label(case),
            dt: case.max_step,
            error: (v - reference).abs() / reference,
            wall_time: r.wall,
            order: None,
        });
        notes.push(format!(
            "  {study} | {} | {v:.5e} | {reference:.5e} | {:.4} | {:.1}",
            label(case),
            v / reference,
            r.wall
        ));
    }
    let wall = |study: &str, levels: u32, elements: [usize; 2]| {
        runs.iter()
            .find(|(s, c, _)| {
                *s == study && c.refinement_levels == levels && c.elements == elements
            })
            .map_or(f64::NAN, |(_, _, r)| r.wall)
    };
    for study in ["creeping", "falling"] {
        notes.push(format!(
            "{study}: wall of uniform 81x161 / 41x81+L1 (the same finest spacing) = {:.2}",
            wall(study, 0, [81, 161]) / wall(study, 1, [41, 81])
        ));
    }
    Ok(BenchTable {
        name: "refinement".into(),
        error_meaning:
            "|v - reference| / reference (creeping: Faxen's wall-corrected speed at t = 0.1 s; \
                        falling: v(0.125 s) against the 41x81+L2 run)"
                .into(),
        rows,
        notes,
    })
}
