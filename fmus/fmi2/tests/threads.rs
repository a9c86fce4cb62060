//! Per-instance state only: instances on several threads at once give exactly what
//! the same instances give one after the other.

#[allow(dead_code)]
#[path = "../examples/cooling.rs"]
mod cooling;
mod support;

use castfmu_fmi2::ffi::*;
use cooling::vr;
use support::Fmu;

/// A run whose result depends on the instance's own parameters.
fn run(name: &str, h_coefficient: f64, steps: usize) -> Vec<u64> {
    let f = Fmu::new(name);
    assert_eq!(f.set_real(vr::H, h_coefficient), fmi2OK);
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2OK);
    let mut out = Vec::with_capacity(steps);
    for i in 0..steps {
        let t = i as f64 * 0.25;
        assert_eq!(
            f.set_real(vr::T_AMB, 300.0 + (t * h_coefficient).sin()),
            fmi2OK
        );
        assert_eq!(f.do_step(t, 0.25), fmi2OK);
        out.push(f.real(vr::T).to_bits());
    }
    // Every message went to this instance's own logger.
    assert!(f.log.records().iter().all(|r| r.instance == name));
    out
}

#[test]
fn two_instances_on_two_threads_equal_sequential_runs() {
    let steps = 4000;
    let sequential = [run("a", 10.0, steps), run("b", 60.0, steps)];
    assert_ne!(sequential[0], sequential[1]);
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let a = s.spawn(|| run("a", 10.0, steps));
        let b = s.spawn(|| run("b", 60.0, steps));
        vec![a.join().unwrap(), b.join().unwrap()]
    });
    assert_eq!(parallel[0], sequential[0]);
    assert_eq!(parallel[1], sequential[1]);
}

#[test]
fn an_instance_may_move_between_threads() {
    struct Handle(Fmu);
    // SAFETY: FMI allows an instance to be used from any thread, one call at a time.
    unsafe impl Send for Handle {}
    let f = Handle(Fmu::initialized("mover"));
    let f = std::thread::spawn(move || {
        let f = f;
        assert_eq!(f.0.do_step(0.0, 1.0), fmi2OK);
        f
    })
    .join()
    .unwrap();
    assert_eq!(f.0.do_step(1.0, 1.0), fmi2OK);
}
