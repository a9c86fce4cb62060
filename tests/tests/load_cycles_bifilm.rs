//! 200 load / instantiate / free / unload cycles of Bifilm.fmu without memory growth
//! (fmpy unloads the library in fmi2FreeInstance; build.rs marks it NODELETE). Alone
//! in its test binary so that no other test's allocations move the resident-set size.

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

/// One cycle: dlopen, instantiate the quick case (fast preset, 11 × 21 elements, 37
/// particles), one step, free, dlclose.
fn cycle(import: &Fmu) {
    let mut inst = import.instantiate("cycle", false).expect("instantiate");
    let vrs = [
        vr(import, "numerics.preset"),
        vr(import, "mesh.nx"),
        vr(import, "mesh.ny"),
        vr(import, "solid.rings"),
    ];
    inst.set_integer(&vrs, &[0, 11, 21, 3])
        .expect("set quick case");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    inst.do_step(0.0, 2e-3, true).expect("doStep");
    inst.terminate().expect("terminate");
}

#[test]
fn two_hundred_load_cycles_do_not_grow_memory() {
    let import = load_fmu("Bifilm");
    for _ in 0..20 {
        cycle(&import);
    }
    let before = resident_bytes();
    for _ in 0..200 {
        cycle(&import);
    }
    let growth = resident_bytes().saturating_sub(before);
    // A leak of one simulation per cycle (264 nodes, 37 particles with their Gauss
    // points and shape tables, the LU: ~100 kB) or of the library mapping (~MBs)
    // would exceed 2 MiB over 200 cycles; allocator noise stays far below it.
    assert!(
        growth < 2 * 1024 * 1024,
        "resident set grew by {growth} bytes over 200 cycles"
    );
}
