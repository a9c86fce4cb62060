//! Hydrogen microporosity in the casting (PHYSICS.md (2.5)–(2.12)): pores originate on inclusions
//! (2.5), grow by diffusion (2.6)–(2.10), and the sink (2.12) removes exactly what
//! enters them — in `CastingSimulation` with the flow and the solutes.
use castfmu_core::casting::porosity::{
    PoreConfinement, PoreFlux, PoreOrigin, HYDROGEN_GAS_CONSTANT,
};
use castfmu_core::casting::{CastingConfig, CastingSimulation};
use castfmu_core::config::Preset;
use castfmu_core::verification::{mushy_cooling_rate, plate_config, porosity_config, power_fit};

/// The thesis's porous casting at `h0` cc/100 g (scenes/a356-porosity-*.toml: flow,
/// Si, Mg, H, d0 3 µm, n0 2e11 m⁻³, α 4/1/1) at the fast preset (5 × 60).
fn porous_plate(h0: f64) -> CastingConfig {
    let mut cfg = porosity_config(h0).expect("porosity scene");
    cfg.preset = Preset::Fast;
    cfg
}

/// Runs to complete solidification; returns the simulation and the relative
/// hydrogen balance error `(H_dissolved + H_pores − H_0 − H_in_through_top) / H_0`.
fn run(cfg: &CastingConfig) -> (CastingSimulation, f64) {
    let mut sim = CastingSimulation::new(cfg).expect("plate");
    let h0 = sim.solute_mass("H").expect("H transported");
    sim.run_to_end(2.0, |_| {}).expect("plate run");
    assert!(sim.totals().fully_solid);
    let h = sim.solute_mass("H").expect("H") + sim.pore_hydrogen_mass();
    let inflow = sim.solute_boundary_inflow("H").expect("H");
    (sim, (h - h0 - inflow) / h0)
}

/// Least-squares log–log slopes of the cells' porosity and pore diameter against
/// their mean mushy cooling rate (the fit of the fig. 2.1 pictures).
fn cooling_rate_slopes(sim: &CastingSimulation) -> (f64, f64) {
    let rate = mushy_cooling_rate(sim);
    let slope = |y: &[f64]| power_fit(&rate, y).expect("pores at many rates").slope;
    (
        slope(&sim.porosity().expect("porosity")),
        slope(&sim.pore_diameter().expect("diameter")),
    )
}

#[test]
fn castings_conserve_hydrogen_and_porosity_falls_with_the_cooling_rate_at_025_031_flat_at_011() {
    let mut mean = Vec::new();
    for h0 in [0.11, 0.25, 0.31] {
        let cfg = porous_plate(h0);
        let (sim, balance) = run(&cfg);
        // (2.12): every kg that enters a pore leaves the dissolved hydrogen; the
        // only other change is the nominal melt fed through the top. 1e-8 is the
        // must-show; the updates are exact, round-off gives ~1e-16.
        assert!(balance.abs() < 1e-8, "H0 {h0}: balance {balance:e}");
        let pore_h = sim.pore_hydrogen_mass();
        let dissolved = sim.solute_mass("H").expect("H");
        assert!(
            pore_h > 1e-3 * dissolved,
            "H0 {h0}: pores hold too little to test"
        );
        // The cooling-rate trend (fig. 2.1 of the thesis), from the scenes' pores
        // pinned by the dendrite arms (porosity.confinement = "arm-spacing", λ2
        // coarsening with the mush time): where the cooling is fast the arms are
        // fine, the pinned gas pressure p + 4σ/λ2 is high, more hydrogen stays
        // dissolved and the gas it leaves is denser. A sign test (the trend's size
        // is the model's result, not a target):
        // - 0.25 and 0.31 cc/100 g: negative log–log slopes for porosity and
        //   diameter at every preset (porosity fast / balanced / accurate −0.064 /
        //   −0.057 / −0.058, −0.077 / −0.070 / −0.070; `castfmu bench porosity
        //   --accurate`), the must-show.
        // - 0.11 cc/100 g: flat. Its 29 µm pores outgrow λ2/2 only above ~3 K/s,
        //   and in the upper plate hydrogen diffuses from the earlier-solid wall
        //   cells into the liquid centre, leaving slow cells with less porosity:
        //   porosity slope −0.011 / +0.001 / +0.013, diameter −0.005 / −0.004 /
        //   −0.002 — the thesis's falling trend at this hydrogen is not reproduced
        //   (a known departure from the thesis). Asserted |slope| < 0.05, as for free pores.
        let (sf, sd) = cooling_rate_slopes(&sim);
        if h0 < 0.2 {
            assert!(
                sf.abs() < 0.05 && sd.abs() < 0.05,
                "H0 {h0}: slopes {sf}, {sd}"
            );
        } else {
            assert!(sf < 0.0 && sd < 0.0, "H0 {h0}: slopes {sf}, {sd}");
        }
        // The hydrogen mass-balance bound (PHYSICS.md): pores cannot hold more gas
        // than the casting's hydrogen at the lowest gas pressure (ambient) and the
        // highest temperature (the liquidus): f_P ≤ m_H R_H T_liq / (p V).
        let area = cfg.domain.width * cfg.domain.height;
        let t_liq = sim.enthalpy_table().liquidus();
        let bound = (dissolved + pore_h) * HYDROGEN_GAS_CONSTANT * t_liq
            / (cfg.flow.ambient_pressure * area);
        let f_p = sim.mean_porosity();
        assert!(
            f_p > 0.0 && f_p < bound,
            "H0 {h0}: f_P {f_p:e}, bound {bound:e}"
        );
        eprintln!(
            "H0 {h0}: f_P {f_p:.3e} (bound {bound:.3e}), slopes {sf:.3} / {sd:.3}, balance {balance:.1e}"
        );
        mean.push(f_p);
    }
    // Porosity grows with the initial hydrogen.
    assert!(mean[0] < mean[1] && mean[1] < mean[2], "{mean:?}");
}

/// Area-weighted mean liquid fraction at pore origin over the cells with pores (the
/// `activation_liquid_fraction_mean` of `castfmu run`).
fn mean_activation_fraction(sim: &CastingSimulation) -> f64 {
    let mesh = sim.mesh();
    let g = sim.pore_origin_fraction().expect("porosity");
    let (mut sum, mut area) = (0.0, 0.0);
    for j in 0..mesh.ny {
        for i in 0..mesh.nx {
            let c = mesh.index(i, j);
            if g[c] >= 0.0 {
                sum += mesh.volume(i, j) * g[c];
                area += mesh.volume(i, j);
            }
        }
    }
    sum / area
}

#[test]
fn the_sievert_origin_activates_pores_earlier_and_leaves_the_porosity() {
    // porosity.origin = "sievert" (p < p_S, no 2σ/r0 ≈ 11 atm at d0 = 3 µm): pores
    // originate as soon as the melt is supersaturated at the local pressure, at a
    // hydrogen √12 ≈ 3.5 times below the laplace threshold, so at a higher liquid
    // fraction. Measured (fast / balanced): laplace 0.055 / 0.048, 0.160 / 0.153,
    // 0.212 / 0.207; sievert 0.282 / 0.271, 0.626 / 0.629, 0.728 / 0.728 for 0.11 /
    // 0.25 / 0.31 cc/100 g (thesis 0.45 / 0.75 / 0.85). Asserted: sievert at least
    // three times laplace and rising with the hydrogen. The porosity stays: a pore
    // born early grows by (2.6) only once C_l exceeds C_P at its own gas pressure
    // p + 2σ/r, the laplace threshold again, and the gas of the waiting nuclei
    // (n0 V0 at ~12 atm) is ~2e-3 of the dissolved hydrogen (0.25 cc/100 g): f_P within 0.5 % of
    // laplace (measured 0.004 % / 0.13 % / 0.21 % fast).
    let mut previous = 0.0;
    for h0 in [0.11, 0.25, 0.31] {
        let laplace = porous_plate(h0);
        let mut sievert = laplace.clone();
        sievert.porosity.origin = PoreOrigin::Sievert;
        let (a, balance_a) = run(&laplace);
        let (b, balance_b) = run(&sievert);
        assert!(balance_a.abs() < 1e-8 && balance_b.abs() < 1e-8);
        let (ga, gb) = (mean_activation_fraction(&a), mean_activation_fraction(&b));
        let (fa, fb) = (a.mean_porosity(), b.mean_porosity());
        eprintln!(
            "H0 {h0}: activation g_l laplace {ga:.4} sievert {gb:.4}; f_P {fa:.4e} / {fb:.4e}"
        );
        assert!(gb > 3.0 * ga && gb > previous, "H0 {h0}: {ga} {gb}");
        assert!(
            (fb / fa - 1.0).abs() < 5e-3,
            "H0 {h0}: f_P {fa:e} vs {fb:e}"
        );
        previous = gb;
    }
}

#[test]
fn free_pores_are_hydrogen_limited_and_flat_in_cooling_rate() {
    // The same castings with free spherical pores (porosity.confinement = "free"):
    // the verified gradient (similarity, within 0.13 % of the independent bubble
    // solution) drains a cell's supersaturation in seconds, far inside every local
    // solidification time (8–800 s), and the pores end at a size the cooling rate
    // does not set: log–log slopes within ±0.02 (measured, fast and balanced).
    // Asserted |slope| < 0.05: the trend of the scenes is the confinement's.
    for h0 in [0.11, 0.25, 0.31] {
        let mut cfg = porous_plate(h0);
        cfg.porosity.confinement = PoreConfinement::Free;
        let (sim, balance) = run(&cfg);
        assert!(balance.abs() < 1e-8, "H0 {h0}: balance {balance:e}");
        let (sf, sd) = cooling_rate_slopes(&sim);
        eprintln!("free pores, H0 {h0}: slopes {sf:.3} / {sd:.3}");
        assert!(
            sf.abs() < 0.05 && sd.abs() < 0.05,
            "H0 {h0}: slopes {sf}, {sd}"
        );
    }
}

#[test]
fn the_thesis_closures_give_the_falling_trend_with_micrometre_pores() {
    // The thesis's own forms, boundary layer δ = √(4 D t) and p_g = p_S: growth is
    // kinetically limited (the flux to a micrometre pore is r/δ ~ 1e-2 of the
    // diffusive one), so less time to grow — a higher cooling rate — means smaller
    // pores: negative slopes for every casting (measured −0.035 / −0.076 / −0.090
    // for porosity, fast preset), as the thesis reports. But the pores stay at
    // 4–7 µm and f_P ~ 1e-5, far below the measured porosity the thesis compares
    // with (its fig. 2.1 lies at 0.1–1 %): documented in the closing note.
    for h0 in [0.11, 0.25, 0.31] {
        let mut cfg = porous_plate(h0);
        cfg.porosity.flux = PoreFlux::BoundaryLayer;
        cfg.porosity.gas_pressure = castfmu_core::casting::porosity::GasPressure::Sievert;
        cfg.porosity.confinement = PoreConfinement::Free;
        let (sim, balance) = run(&cfg);
        assert!(balance.abs() < 1e-8, "H0 {h0}: balance {balance:e}");
        let (sf, sd) = cooling_rate_slopes(&sim);
        let f_p = sim.mean_porosity();
        eprintln!("thesis closures, H0 {h0}: f_P {f_p:.3e}, slopes {sf:.3} / {sd:.3}");
        assert!(sf < 0.0 && sd < 0.0, "H0 {h0}: slopes {sf}, {sd}");
        assert!(f_p > 0.0 && f_p < 1e-4, "H0 {h0}: f_P {f_p:e}");
    }
}

#[test]
fn the_flow_pressure_option_conserves_hydrogen_and_adds_the_feeding_drop() {
    // porosity.pressure = "flow": the pores see the Darcy feeding drop (floored at 0);
    // the sink stays exact, and lower pressure means more gas volume than with the
    // metallostatic pressure of the scenes (porosity.rs, "Pressure").
    let meta = run(&porous_plate(0.25));
    let mut cfg = porous_plate(0.25);
    cfg.porosity.pressure = castfmu_core::casting::porosity::PorePressure::Flow;
    let (sim, balance) = run(&cfg);
    assert!(balance.abs() < 1e-8, "balance {balance:e}");
    let (f_flow, f_meta) = (sim.mean_porosity(), meta.0.mean_porosity());
    eprintln!("f_P flow pressure {f_flow:.3e}, metallostatic {f_meta:.3e}");
    assert!(f_flow > f_meta, "{f_flow} vs {f_meta}");
}

#[test]
fn no_pore_forms_where_there_are_no_inclusions() {
    // Flow off: the inclusions stay where they start, in the lower half only.
    let mut cfg = porous_plate(0.31);
    cfg.physics.flow = false;
    cfg.physics.solutes.si = false;
    cfg.physics.solutes.mg = false;
    cfg.porosity.inclusion_y_max = 0.15;
    let (sim, balance) = run(&cfg);
    assert!(balance.abs() < 1e-8, "balance {balance:e}");
    let f = sim.porosity().expect("porosity");
    let m = sim.mesh();
    let (mut below, mut above) = (0, 0);
    for j in 0..m.ny {
        for i in 0..m.nx {
            let k = m.index(i, j);
            if m.yc[j] > 0.15 {
                assert_eq!(f[k], 0.0, "a pore at y = {} without inclusions", m.yc[j]);
                above += 1;
            } else if f[k] > 0.0 {
                below += 1;
            }
        }
    }
    assert!(above > 0 && below > 0, "{above} {below}");
    // n0 = 0 everywhere, with flow: no pore anywhere (the nominal melt fed through
    // the top carries no inclusions either).
    let mut cfg = porous_plate(0.31);
    cfg.porosity.n0 = 0.0;
    let (sim, _) = run(&cfg);
    assert_eq!(sim.mean_porosity(), 0.0);
    assert_eq!(sim.pore_hydrogen_mass(), 0.0);
}

#[test]
fn external_pore_origins_grow_where_they_are_added() {
    // No inclusions: only the origins an external model (the bifilm) adds.
    let mut cfg = porous_plate(0.31);
    cfg.porosity.n0 = 0.0;
    let mut sim = CastingSimulation::new(&cfg).expect("plate");
    let (x, y) = (0.013, 0.05);
    sim.add_pore_origins(x, y, 1e11)
        .expect("inside the casting");
    sim.run_to_end(2.0, |_| {}).expect("run");
    let f = sim.porosity().expect("porosity");
    let cell = sim.mesh().cell_at(x, y);
    assert!(f[cell] > 0.0);
    assert!(f.iter().enumerate().all(|(k, &v)| k == cell || v == 0.0));
    // Bad requests are refused with what was wrong.
    let e = sim.add_pore_origins(0.5, y, 1e11).unwrap_err().to_string();
    assert!(
        e.contains("pore origin x") && e.contains("inside the casting"),
        "{e}"
    );
    let e = sim
        .add_pore_origins(x, y, f64::NAN)
        .unwrap_err()
        .to_string();
    assert!(e.contains("density"), "{e}");
    let mut off = CastingSimulation::new(&plate_config().expect("plate")).expect("plate");
    let e = off.add_pore_origins(x, y, 1.0).unwrap_err().to_string();
    assert!(e.contains("physics.porosity"), "{e}");
}

#[test]
fn porosity_needs_hydrogen_and_refuses_origins_beyond_the_model() {
    let mut cfg = porous_plate(0.25);
    cfg.physics.solutes.h = false;
    let e = cfg.validate().unwrap_err().to_string();
    assert!(e.contains("physics.solutes.h = true"), "{e}");
    let mut cfg = porous_plate(0.25);
    cfg.porosity.n0 = 1e15;
    cfg.porosity.d0 = 50e-6;
    let e = cfg.validate().unwrap_err().to_string();
    assert!(e.contains("porosity.n0") && e.contains("smaller d0"), "{e}");
}

#[test]
fn porosity_extremes_conserve_hydrogen_or_fail_clearly() {
    // The required ranges: hydrogen 0.02–0.6 cc/100 g, n0 1e6–1e15 m⁻³, d0 0.1–50 µm, one at a
    // time from the 0.25 casting, both gradient closures at the corners.
    let mut cases: Vec<(&str, CastingConfig)> = Vec::new();
    for h0 in [0.02, 0.6] {
        let mut c = porous_plate(0.25);
        c.alloy.h.c0 = h0;
        cases.push(("hydrogen", c));
    }
    for n0 in [1e6, 1e15] {
        let mut c = porous_plate(0.25);
        c.porosity.n0 = n0;
        cases.push(("n0", c));
    }
    for d0 in [0.1e-6, 50e-6] {
        for flux in [PoreFlux::BoundaryLayer, PoreFlux::EpsteinPlesset] {
            let mut c = porous_plate(0.31);
            c.alloy.h.c0 = 0.6;
            c.porosity.alpha = 4.0;
            c.porosity.d0 = d0;
            c.porosity.flux = flux;
            cases.push(("d0", c));
        }
    }
    for (what, cfg) in cases {
        let (sim, balance) = run(&cfg);
        let f = sim.porosity().expect("porosity");
        assert!(f.iter().all(|v| v.is_finite() && *v >= 0.0), "{what}");
        assert!(balance.abs() < 1e-8, "{what}: balance {balance:e}");
        eprintln!(
            "{what}: H0 {} n0 {:e} d0 {:e}: f_P {:.3e}, balance {balance:.1e}",
            cfg.alloy.h.c0,
            cfg.porosity.n0,
            cfg.porosity.d0,
            sim.mean_porosity()
        );
    }
}
