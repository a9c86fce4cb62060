//! 200 load / instantiate / free / unload cycles of Casting.fmu without memory growth
//! (fmpy unloads the library in fmi2FreeInstance). Alone in its test binary so that
//! no other test's allocations move the resident-set size it measures.

use castfmu::fmu::Fmu;
use castfmu_tests::{load_fmu, vr};
use fmi::fmi2::instance::{CoSimulation, Common};

/// Resident set size of this process in bytes, from /proc/self/statm.
fn resident_bytes() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = statm
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .expect("statm resident field");
    pages * 4096
}

/// One cycle: dlopen, instantiate, a tiny run, free, dlclose.
fn cycle(import: &Fmu, nx: u32, ny: u32) {
    let mut inst = import.instantiate("cycle", false).expect("instantiate");
    inst.set_integer(
        &[vr(import, "mesh.nx"), vr(import, "mesh.ny")],
        &[nx as i32, ny as i32],
    )
    .expect("set mesh");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    inst.do_step(0.0, 1.0, true).expect("doStep");
    inst.terminate().expect("terminate");
    // dropping the instance frees it and unloads the library
}

#[test]
fn two_hundred_load_cycles_do_not_grow_memory() {
    let import = load_fmu("Casting");
    // Warm-up: allocator arenas, the importer's own caches, lazily mapped pages.
    for _ in 0..20 {
        cycle(&import, 4, 40);
    }
    let before = resident_bytes();
    for _ in 0..200 {
        cycle(&import, 4, 40);
    }
    let growth = resident_bytes().saturating_sub(before);
    // A leak of one mesh per cycle (4 × 40 cells × ~20 f64 arrays ≈ 25 kB) or of the
    // library mapping (~MBs) would exceed 2 MiB over 200 cycles; allocator noise
    // stays far below it.
    assert!(
        growth < 2 * 1024 * 1024,
        "resident set grew by {growth} bytes over 200 cycles"
    );
}
