//! Single-pore growth (PHYSICS.md (2.6)–(2.9), issue 5) against an independent solution
//! of diffusion-controlled growth of a gas bubble in a uniformly supersaturated liquid
//! (castfmu_core::verification::bubble): the reference solver first against Scriven's
//! (1959) similarity solution and the Epstein–Plesset limit, then the pore model against
//! the reference at A356 conditions.
//!
//! Figures: `cargo test --release -p castfmu-core --test pore_growth -- --nocapture`.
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
        Err(BubbleError::NoRoot { .. })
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
