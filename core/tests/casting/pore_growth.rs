//! Single-pore growth (PHYSICS.md (2.6)–(2.9)) against an independent solution
//! of diffusion-controlled growth of a gas bubble in a uniformly supersaturated liquid
//! (castfmu_core::verification::bubble): the reference solver first against Scriven's
//! (1959) similarity solution and the Epstein–Plesset limit, then the pore model against
//! the reference at A356 conditions.
//!
//! Figures: `cargo test --release -p castfmu-core --test pore_growth -- --nocapture`.
use castfmu_core::casting::similarity::*;
use castfmu_core::verification::bubble::*;

/// A356-like melt: T = 870 K, 1 atm.
const T: f64 = 870.0;
const P: f64 = 101_325.0;
/// Hydrogen diffusivity in liquid Al (Vashchenko et al. 1972, PHYSICS.md), m²/s.
fn d_h(t: f64) -> f64 {
    2.34e-4 * (-62_760.0 / (8.314 * t)).exp()
}
/// 1-atm hydrogen solubility in liquid Al (Talbot & Anyalebechi 1988), mass fraction:
/// log10 S = −2700/T + 2.72 cc/100 g, 1 cc/100 g = 8.93e-7.
fn s_h(t: f64) -> f64 {
    10f64.powf(-2700.0 / t + 2.72) * 8.93e-7
}

/// The bubble problem at A356 conditions with far-field concentration `c_inf`.
fn melt(c_inf: f64, r0: f64, sigma: f64, displacement: bool) -> BubbleProblem {
    BubbleProblem {
        diffusivity: d_h(T),
        temperature: T,
        pressure: P,
        surface_tension: sigma,
        far_concentration: c_inf,
        solubility: s_h(T),
        standard_pressure: P,
        initial_radius: r0,
        liquid_density: 2420.0,
        gas_constant: 4124.0,
        displacement,
    }
}

/// σ = 0, R₀ = 1 nm (R(1 s)/R₀ > 1e3: the R₀ → 0 limit), supersaturation `eps`.
fn scriven_problem(eps: f64, displacement: bool) -> BubbleProblem {
    let mut p = melt(0.0, 1e-9, 0.0, displacement);
    p.far_concentration = p.solubility + eps * p.density_ratio();
    p
}

/// R/(2√(D t)) of each sample.
fn betas(p: &BubbleProblem, s: &[BubbleSample]) -> Vec<f64> {
    s.iter()
        .map(|s| s.radius / (2.0 * (p.diffusivity * s.time).sqrt()))
        .collect()
}

const TIMES: [f64; 3] = [1.0, 10.0, 100.0];

#[test]
fn scriven_equation_limits_and_closed_form() {
    // κ = 0: the quadrature equals the erfc closed form ε = 2β²[1 − √π β e^{β²} erfc β]
    // (adaptive Simpson to 1e-14 absolute; erfc to ~1e-15).
    for &b in &[0.01, 0.1, 0.5, 1.0, 2.0] {
        let (q, c) = (
            scriven_supersaturation(b, 0.0),
            diffusive_supersaturation(b),
        );
        assert!((q - c).abs() < 1e-10 * c, "beta {b}: {q} vs {c}");
    }
    // Small β: ε = 2β² (1 + O(β)); large β, κ = 1: ε → β √(π/3) (Scriven 1959 limits).
    let b = 1e-4;
    let rel = scriven_supersaturation(b, 1.0) / (2.0 * b * b) - 1.0;
    assert!(rel.abs() < 10.0 * b, "{rel}");
    let b = 30.0;
    let rel = scriven_supersaturation(b, 1.0) / (b * (std::f64::consts::PI / 3.0).sqrt()) - 1.0;
    assert!(rel.abs() < 1.0 / b, "{rel}"); // next term O(1/β)
                                           // The root inverts the equation.
    for &eps in &[0.01, 0.1, 1.0] {
        let beta = scriven_beta(eps, 1.0).expect("root");
        println!(
            "Scriven beta(eps = {eps}) = {beta:.8}  (Epstein-Plesset {:.8})",
            epstein_plesset_beta(eps)
        );
        assert!((scriven_supersaturation(beta, 1.0) / eps - 1.0).abs() < 1e-12);
    }
    // No growing similarity solution without displacement for ε ≥ 1.
    assert!(matches!(
        scriven_beta(1.0, 0.0),
        Err(SimilarityError::NoRoot { .. })
    ));
}

#[test]
fn reference_converges_to_scriven_at_second_order() {
    // ε = 0.01, 0.1, 1 at A356 density ratio (ρ_g/ρ_l = 1.17e-5), N = 200, 400, 800 with
    // dt halved alongside h. Measured |β/β_S − 1| ≈ 3.8e-4, 9.4e-5, 2.4e-5 (ε = 0.01),
    // 3.5e-4 … (0.1), 2.9e-4 … (1): second order, the same at 1, 10 and 100 s.
    for &eps in &[0.01, 0.1, 1.0] {
        let p = scriven_problem(eps, true);
        let beta = scriven_beta(p.supersaturation(), p.displacement_factor()).expect("root");
        let mut errors = Vec::new();
        for k in 0..3 {
            let g = BubbleGrid::default().refined(k);
            let s = grow_bubble(&p, &g, &TIMES).expect("reference");
            let e: Vec<f64> = betas(&p, &s).iter().map(|b| b / beta - 1.0).collect();
            println!(
                "eps {eps}: N = {:4}  beta/beta_S - 1 at 1, 10, 100 s: {:+.3e} {:+.3e} {:+.3e}",
                g.cells, e[0], e[1], e[2]
            );
            errors.push(e);
        }
        for i in 0..TIMES.len() {
            // Default grid within 1e-3 (2.5× the measured 4e-4), finest within 1e-4.
            assert!(errors[0][i].abs() < 1e-3, "eps {eps}: {errors:?}");
            assert!(errors[2][i].abs() < 1e-4, "eps {eps}: {errors:?}");
            for k in 0..2 {
                let order = (errors[k][i] / errors[k + 1][i]).abs().log2();
                assert!(
                    (1.8..2.2).contains(&order),
                    "eps {eps}: order {order}, {errors:?}"
                );
            }
        }
    }
}

#[test]
fn reference_without_displacement_matches_the_diffusive_similarity() {
    // u = 0: β from ε = 2β²[1 − √π β e^{β²} erfc β]; same grid error as with displacement.
    for &eps in &[0.1, 0.5] {
        let p = scriven_problem(eps, false);
        let beta = scriven_beta(eps, 0.0).expect("root");
        let s = grow_bubble(&p, &BubbleGrid::default(), &TIMES).expect("reference");
        for b in betas(&p, &s) {
            println!("no displacement, eps {eps}: beta {b:.6} vs {beta:.6}");
            assert!((b / beta - 1.0).abs() < 1e-3, "{b} vs {beta}");
        }
    }
}

#[test]
fn epstein_plesset_is_the_small_supersaturation_limit() {
    // R₀ → 0: the quasi-stationary β_EP (β² − (ε/√π)β − ε/2 = 0) approaches the reference
    // as ε → 0, the relative error ∝ √ε (the transient term of a fixed sphere misses the
    // O(β) effect of the growing interface): from Scriven's β, (β − β_EP)/β = 0.229 √ε
    // at ε = 1e-4 … 1e-2. The reference on the twice-refined grid (β error ≤ 4e-5, so
    // the coefficient is known to ±0.004 at ε = 1e-4): assert it within [0.21, 0.245].
    for &eps in &[1e-4, 1e-3, 1e-2] {
        let p = scriven_problem(eps, true);
        let g = BubbleGrid::default().refined(2);
        let s = grow_bubble(&p, &g, &[100.0]).expect("reference");
        let b = betas(&p, &s)[0];
        let coefficient = (b - epstein_plesset_beta(eps)) / b / eps.sqrt();
        println!(
            "eps {eps:.0e}: (beta - beta_EP)/beta = {:.3e} = {coefficient:.3} sqrt(eps)",
            coefficient * eps.sqrt()
        );
        assert!((0.21..0.245).contains(&coefficient), "{coefficient}");
    }
}

#[test]
fn epstein_plesset_with_finite_radius_and_surface_tension() {
    // The closure integrated for finite R₀ and σ (epstein_plesset_growth, exact ideal-gas
    // m(R)) against the reference, from the planar start (√(D t) ≪ R₀ at 1e-3 s) to
    // 100 s. Measured: R₀ = 1.5 µm, σ = 0, C∞ = 1.01 S (ε = 3.2e-4): −0.42 % at 100 s;
    // R₀ = 100 µm, σ = 0.86 N/m, C∞ = 1.1 S (ε = 3.2e-3): −0.50 % at 100 s. Assert within
    // 0.3 √ε (the R₀ → 0 coefficient 0.23 with margin) and within 1 %; the reference
    // (default grid) is converged to ≤ 5e-4 here (N = 400 differs by ≤ 4.6e-4).
    let times = [1e-3, 0.1, 10.0, 100.0];
    for &(r0, sigma, k) in &[(1.5e-6, 0.0, 1.01), (100e-6, 0.86, 1.1)] {
        let p = melt(k * s_h(T), r0, sigma, true);
        let eps = p.supersaturation();
        let r = grow_bubble(&p, &BubbleGrid::default(), &times).expect("reference");
        let ep = epstein_plesset_growth(&p, 0.01, &times).expect("closure");
        for (a, b) in r.iter().zip(&ep) {
            let e = b.radius / a.radius - 1.0;
            println!(
                "R0 {r0:.1e} m, sigma {sigma}, C_inf {k} S (eps {eps:.2e}), t {:.0e} s: R {:.4e} m, EP {e:+.3e}",
                a.time, a.radius
            );
            assert!(e.abs() < (0.3 * eps.sqrt()).min(0.01), "{e}");
        }
    }
}

/// The lead's single-pore model (castfmu_core::casting::porosity, PHYSICS.md (2.6)–(2.9)) against
/// the reference at A356 conditions: T = 870 K, p = 1 atm, g_l = 1, R₀ = d0/2 = 1.5 µm,
/// C∞ = k S(870 K) (S = 0.414 cc/100 g), over 0.1–100 s. The reference takes the model's
/// own solubility and diffusivity (same inputs; the physics is independent).
mod pore_model {
    use super::*;
    use castfmu_core::casting::porosity::{
        self, GasPressure, Pore, PoreFlux, PoreParams, Surroundings,
    };

    const TIMES: [f64; 7] = [0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0];

    /// One comparison: the reference radii and ε.
    struct Case {
        params: PoreParams,
        surroundings: Surroundings,
        eps: f64,
        reference: Vec<f64>,
    }

    fn case(k: f64, sigma: f64) -> Case {
        let mut params = PoreParams::a356();
        params.surface_tension = sigma;
        let s = Surroundings {
            temperature: T,
            pressure: P,
            liquid_fraction: 1.0,
            liquid_hydrogen: k * params.solubility(T, porosity::STANDARD_PRESSURE),
            confinement: f64::INFINITY,
        };
        let mut p = melt(s.liquid_hydrogen, params.initial_radius(), sigma, true);
        p.solubility = params.solubility(T, porosity::STANDARD_PRESSURE);
        p.diffusivity = params.diffusivity(T, 1.0);
        p.gas_constant = porosity::HYDROGEN_GAS_CONSTANT;
        p.standard_pressure = porosity::STANDARD_PRESSURE;
        p.liquid_density = params.liquid_density;
        let r = grow_bubble(&p, &BubbleGrid::default(), &TIMES).expect("reference");
        let fine = grow_bubble(&p, &BubbleGrid::default().refined(1), &TIMES).expect("reference");
        for (a, b) in r.iter().zip(&fine) {
            // The reference is converged far below the 1 % under test (measured ≤ 1.3e-4).
            assert!((a.radius / b.radius - 1.0).abs() < 5e-4, "{a:?} {b:?}");
        }
        Case {
            params,
            surroundings: s,
            eps: p.supersaturation(),
            reference: r.iter().map(|s| s.radius).collect(),
        }
    }

    /// R_pore/R_ref − 1 at TIMES for the closure and gas pressure.
    fn deviation(c: &Case, flux: PoreFlux, gas: GasPressure) -> Vec<f64> {
        let mut params = c.params.clone();
        params.flux = flux;
        params.gas_pressure = gas;
        let mut pore = Pore::originate(&params, &c.surroundings);
        let mut t = 0.0;
        let e: Vec<f64> = TIMES
            .iter()
            .zip(&c.reference)
            .map(|(&to, r)| {
                porosity::grow(&params, &mut pore, &c.surroundings, to - t);
                t = to;
                pore.radius() / r - 1.0
            })
            .collect();
        let shown: Vec<String> = e.iter().map(|e| format!("{e:+.4}")).collect();
        println!(
            "  C_inf {:.2} S, sigma {}, eps {:.2e}, {flux:?}/{gas:?}, R/R_ref - 1 at 0.1 ... 100 s: {}",
            c.surroundings.liquid_hydrogen / c.params.solubility(T, P),
            c.params.surface_tension,
            c.eps,
            shown.join(" ")
        );
        e
    }

    #[test]
    fn epstein_plesset_closure_within_one_percent_for_small_supersaturation() {
        // σ = 0, p_g = p: measured −0.28 … −0.61 % (C∞ = 1.02 S, ε = 6.3e-4) and
        // −0.5 … −0.85 % (1.04 S, ε = 1.3e-3). The closure's error is −0.23 √ε for R₀ → 0
        // (epstein_plesset_is_the_small_supersaturation_limit): within 1 % for
        // ε ≲ 1.7e-3, i.e. C∞ ≲ 1.055 S at 870 K.
        for k in [1.02, 1.04] {
            let c = case(k, 0.0);
            for e in deviation(&c, PoreFlux::EpsteinPlesset, GasPressure::Mechanical) {
                assert!(e.abs() < 0.01, "{e}");
            }
        }
    }

    #[test]
    fn epstein_plesset_closure_underestimates_by_the_square_root_of_supersaturation() {
        // σ = 0, C∞ = 1.02 … 5 S (ε = 6.3e-4 … 0.127): measured R/R_ref − 1 from −0.28 %
        // (1.02 S, 0.1 s) to −8.2 % (5 S, 100 s); at every time −e/√ε lies in
        // [0.1, 0.3] (0.23 for R₀ → 0; 0.11 at 1.02 S, 0.1 s, before self-similarity). Outside ε ≲ 1.7e-3 the closure is not within 1 %.
        // The model integrates its closure exactly: it equals the independent
        // epstein_plesset_growth to 2e-4 (measured ≤ 1e-4).
        for k in [1.02, 1.1, 1.5, 2.0, 3.0, 5.0] {
            let c = case(k, 0.0);
            let e = deviation(&c, PoreFlux::EpsteinPlesset, GasPressure::Mechanical);
            let mut p = melt(c.surroundings.liquid_hydrogen, 1.5e-6, 0.0, true);
            p.solubility = c.params.solubility(T, P);
            p.diffusivity = c.params.diffusivity(T, 1.0);
            let ode = epstein_plesset_growth(&p, 0.01, &TIMES).expect("closure");
            for ((e, r), o) in e.iter().zip(&c.reference).zip(&ode) {
                let ratio = -e / c.eps.sqrt();
                assert!(
                    (0.1..0.3).contains(&ratio),
                    "C_inf {k} S: {e} = -{ratio} sqrt(eps)"
                );
                assert!(
                    ((1.0 + e) * r / o.radius - 1.0).abs() < 2e-4,
                    "{e} {r} {o:?}"
                );
            }
        }
    }

    #[test]
    fn thesis_boundary_layer_closure_bracket() {
        // (2.9) δ = √(4 D τ): R_BL ≈ ε √(D t) (β_BL = ε/2) against Scriven's β: the thesis
        // closure gives 4 … 57 % of the reference radius for σ = 0, C∞ = 1.02 … 5 S
        // (measured R/R_ref − 1 ∈ [−0.962, −0.438]); by 100 s at C∞ ≥ 2 S it is the
        // similarity ratio ε/(2β_S) to 3 % (measured 0.115, 0.153, 0.202 for 2, 3, 5 S).
        // With the thesis gas pressure p_g = p_S (the scene default) it is smaller still:
        // measured [−0.991, −0.439].
        for k in [1.02, 1.1, 1.5, 2.0, 3.0, 5.0] {
            let c = case(k, 0.0);
            let e = deviation(&c, PoreFlux::BoundaryLayer, GasPressure::Mechanical);
            for &e in &e {
                assert!((-0.97..-0.43).contains(&e), "C_inf {k} S: {e}");
            }
            if k >= 2.0 {
                let beta = scriven_beta(c.eps, 1.0).expect("root");
                let similarity = c.eps / (2.0 * beta);
                let last = 1.0 + e[TIMES.len() - 1];
                assert!(
                    (last / similarity - 1.0).abs() < 0.03,
                    "{last} vs {similarity}"
                );
            }
            for e in deviation(&c, PoreFlux::BoundaryLayer, GasPressure::Sievert) {
                assert!((-0.995..-0.43).contains(&e), "C_inf {k} S: {e}");
            }
        }
    }

    #[test]
    fn surface_tension_pores_against_the_reference() {
        // σ = 0.86 N/m: at R₀ = 1.5 µm, 2σ/R₀ = 11.3 atm, so a pore grows only for
        // C∞ > 3.5 S (the reference dissolves the bubble at 3 S). At 4 S and 5 S (ε = 0.095,
        // 0.127), measured R/R_ref − 1 over 0.1 … 100 s:
        // * the Epstein–Plesset closure with the exact ideal gas (epstein_plesset_growth):
        //   −9.5 … −7.2 % (the √ε deficit above);
        // * the model's Epstein–Plesset closure with GasPressure::Mechanical, which takes V
        //   from the ideal gas (p + 2σ/r) V = m R_H T (porosity::PoreParams::
        //   equilibrium_volume): the same, within 0.5 % of the exact-gas integration
        //   (the rate form dV = R_H T dm/p_g, without −V dp_g, measured −30 % at 0.1 s
        //   before this was fixed);
        // * the thesis boundary layer: −98 … −86 %.
        let dissolving = case_dissolves(3.0);
        assert!(
            dissolving,
            "C_inf = 3 S must dissolve a 1.5 µm pore with sigma = 0.86"
        );
        for k in [4.0, 5.0] {
            let c = case(k, 0.86);
            let mut p = melt(c.surroundings.liquid_hydrogen, 1.5e-6, 0.86, true);
            p.solubility = c.params.solubility(T, P);
            p.diffusivity = c.params.diffusivity(T, 1.0);
            let ode = epstein_plesset_growth(&p, 0.01, &TIMES).expect("closure");
            for (o, r) in ode.iter().zip(&c.reference) {
                let e = o.radius / r - 1.0;
                assert!((-0.10..-0.07).contains(&e), "exact-gas EP {e}");
            }
            let ep = deviation(&c, PoreFlux::EpsteinPlesset, GasPressure::Mechanical);
            let gaps: Vec<f64> = ep
                .iter()
                .zip(&c.reference)
                .zip(&ode)
                .map(|((e, r), o)| (1.0 + e) * r / o.radius - 1.0)
                .collect();
            let shown: Vec<String> = gaps.iter().map(|g| format!("{g:+.2e}")).collect();
            println!(
                "    model EP vs the exact-gas EP integration: {}",
                shown.join(" ")
            );
            assert!(gaps.iter().all(|g| g.abs() < 5e-3), "{gaps:?}");
            for e in deviation(&c, PoreFlux::BoundaryLayer, GasPressure::Mechanical) {
                assert!((-0.99..-0.85).contains(&e), "model BL {e}");
            }
        }
    }

    /// True when the reference bubble dissolves at C∞ = k S, σ = 0.86 N/m, R₀ = 1.5 µm.
    fn case_dissolves(k: f64) -> bool {
        let params = PoreParams::a356();
        let mut p = melt(
            k * params.solubility(T, P),
            params.initial_radius(),
            0.86,
            true,
        );
        p.solubility = params.solubility(T, P);
        p.diffusivity = params.diffusivity(T, 1.0);
        let r = grow_bubble(&p, &BubbleGrid::default(), &TIMES);
        println!("reference at C_inf {k} S, sigma 0.86, R0 1.5 um: {r:?}");
        matches!(r, Err(BubbleError::Dissolved { .. }))
    }
}

#[test]
fn dissolution_of_a_bubble_held_by_surface_tension() {
    // Epstein & Plesset's (1950) problem: a bubble in liquid saturated at the ambient
    // pressure dissolves because 2σ/R raises its gas pressure. σ = 0.86 N/m, C∞ = S(870 K),
    // the reference (collapse: R < 1e-3 R₀; halved steps near it) against the closure
    // (epstein_plesset_growth, θ = 1e-3 in √t: the crossing of m = 0 to ≤ 0.2 %).
    // Measured t_d: R₀ = 50 µm 5.312 s, 20 µm 0.5238 s (N = 400: +3e-4), 10 µm 0.1108 s;
    // the closure is shorter by 0.15 % at 50 µm, 0.57 % at 20 µm and 0.9 % at 10 µm
    // (ε = ρ_l ΔC/ρ_g at R₀ is −3.7e-3 … −1.6e-2). Assert within 1.5 %, and R(t) within 0.5 % while R > R₀/2.
    for &r0 in &[50e-6, 20e-6] {
        let p = melt(s_h(T), r0, 0.86, true);
        let td = match grow_bubble(&p, &BubbleGrid::default(), &[1e3]) {
            Err(BubbleError::Dissolved { time }) => time,
            other => panic!("the bubble must dissolve: {other:?}"),
        };
        let td_ep = match epstein_plesset_growth(&p, 1e-3, &[1e3]) {
            Err(BubbleError::Dissolved { time }) => time,
            other => panic!("the closure must dissolve: {other:?}"),
        };
        println!(
            "R0 {r0:.0e} m dissolves in {td:.4} s (Epstein-Plesset {td_ep:.4} s, {:+.2e})",
            td_ep / td - 1.0
        );
        assert!((td_ep / td - 1.0).abs() < 0.015);
        let times: Vec<f64> = [0.25, 0.5, 0.75].iter().map(|f| f * td).collect();
        let r = grow_bubble(&p, &BubbleGrid::default(), &times).expect("reference");
        let ep = epstein_plesset_growth(&p, 0.01, &times).expect("closure");
        for (a, b) in r.iter().zip(&ep) {
            if a.radius > 0.5 * r0 {
                assert!((b.radius / a.radius - 1.0).abs() < 5e-3, "{a:?} {b:?}");
            }
        }
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let p = scriven_problem(0.1, true);
    let g = BubbleGrid::default();
    let bad_d = BubbleProblem {
        diffusivity: -1.0,
        ..p
    };
    assert!(matches!(
        grow_bubble(&bad_d, &g, &[1.0]),
        Err(BubbleError::InvalidParameter {
            name: "diffusivity",
            ..
        })
    ));
    let bad_c = BubbleProblem {
        far_concentration: f64::NAN,
        ..p
    };
    assert!(matches!(
        grow_bubble(&bad_c, &g, &[1.0]),
        Err(BubbleError::InvalidParameter {
            name: "far_concentration",
            ..
        })
    ));
    let coarse = BubbleGrid { cells: 2, ..g };
    assert!(matches!(
        grow_bubble(&p, &coarse, &[1.0]),
        Err(BubbleError::InvalidParameter { name: "cells", .. })
    ));
    for times in [&[1.0, 0.5][..], &[f64::NAN], &[0.0]] {
        assert!(matches!(
            grow_bubble(&p, &g, times),
            Err(BubbleError::BadOutputTime { .. })
        ));
    }
    assert!(matches!(
        scriven_beta(-0.1, 1.0),
        Err(SimilarityError::InvalidParameter {
            name: "epsilon",
            ..
        })
    ));
    assert!(matches!(
        epstein_plesset_growth(&p, 0.0, &[1.0]),
        Err(BubbleError::InvalidParameter {
            name: "step_growth",
            ..
        })
    ));
}
