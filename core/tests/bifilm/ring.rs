//! The ring bifilm of thesis ch. V (scenes/bifilm-ring.toml): the scene builds the
//! ring on a refined patch, its gauge reads the undeformed wall, and at the extremes
//! (E 10 Pa to 1e5 Pa, refinement levels 0 to 4) a few steps either run with the
//! material area kept or stop with a named error — never a NaN.

use castfmu_core::bifilm::iefgm::IefgmSimulation;
use castfmu_core::bifilm::BifilmConfig;
use castfmu_core::config::Preset;

const RING: &str = include_str!("../../../scenes/bifilm-ring.toml");

fn ring_config(preset: Preset, levels: u32, e: f64) -> BifilmConfig {
    let mut c = BifilmConfig::from_toml_str(RING).unwrap();
    c.numerics.preset = preset;
    c.refinement.levels = levels;
    c.solid.youngs_modulus = e;
    c.validate().unwrap();
    c
}

/// The balanced ring: 3 rows across the 20 µm wall (6.7 µm apart), the fluid spacing at
/// the ring the base's 0.2 mm over 2³ = 25 µm, and the gauge reads the wall as 20 µm
/// (0.5 %: the rows' chords on the 0.08–0.1 mm end arcs) with no opening.
#[test]
fn the_ring_scene_builds_its_wall_on_a_refined_patch() {
    let c = ring_config(Preset::Balanced, 3, 3000.0);
    let sim = IefgmSimulation::new(c.setup().unwrap()).unwrap();
    assert_eq!(sim.solid().len(), c.particle_count());
    let mesh = sim.fluid().mesh();
    let h = castfmu_core::bifilm::iefgm::coupling::local_spacing(mesh, [0.008, 0.017]);
    assert!((h - 25e-6).abs() < 1e-12, "fluid spacing at the ring {h}");
    let d = sim.diagnostics();
    let ring = d.ring.expect("a ring scene has a gauge");
    assert!((ring.wall_min - 20e-6).abs() < 5e-3 * 20e-6, "{ring:?}");
    assert!((ring.wall_max - 20e-6).abs() < 5e-3 * 20e-6, "{ring:?}");
    assert_eq!(ring.inner_area_change, 0.0);
    // The particles' area is the wall's: t (4a + 2π r_mid), to the rows' chords.
    let exact = 20e-6 * (2.0e-3 + 2.0 * std::f64::consts::PI * 90e-6);
    assert!(
        (d.area - exact).abs() < 5e-3 * exact,
        "{} vs {exact}",
        d.area
    );
}

/// E from 10 Pa (300 × softer than the thesis's) to 1e5 Pa, the patch from none to 4
/// levels (12.5 µm): five steps of 5 ms each (the liquid starts at rest beside the
/// 900 K wall). Each either completes with every output finite and the material area
/// within 1 % (the ring is incompressible to the solid's ν = 0.3 and the strains are
/// small this early), or stops with a named error; none may give a NaN.
#[test]
fn the_ring_at_the_extremes_runs_or_names_why() {
    for levels in [0, 2, 4] {
        for e in [10.0, 3000.0, 1e5] {
            let c = ring_config(Preset::Fast, levels, e);
            let mut sim = IefgmSimulation::new(c.setup().unwrap()).unwrap();
            let mut outcome = "ran";
            for _ in 0..5 {
                match sim.step(5e-3) {
                    Ok(_) => {}
                    Err(err) => {
                        let text = err.to_string();
                        assert!(!text.is_empty());
                        println!("levels {levels}, E {e}: stopped: {text}");
                        outcome = "stopped";
                        break;
                    }
                }
                let d = sim.diagnostics();
                let ring = d.ring.unwrap();
                for v in [
                    d.centroid[0],
                    d.centroid[1],
                    d.area,
                    d.max_strain,
                    ring.wall_min,
                    ring.wall_max,
                    ring.inner_area,
                ] {
                    assert!(v.is_finite(), "levels {levels}, E {e}: {d:?}");
                }
                assert!(
                    d.area_change.abs() < 0.01,
                    "levels {levels}, E {e}: area change {}",
                    d.area_change
                );
            }
            let d = sim.diagnostics();
            println!(
                "levels {levels}, E {e}: {outcome} to t = {}, {} elements, area change {:.2e}, wall {:.2}-{:.2} um",
                sim.time(),
                sim.fluid().mesh().n_elements(),
                d.area_change,
                1e6 * d.ring.unwrap().wall_min,
                1e6 * d.ring.unwrap().wall_max
            );
        }
    }
}
