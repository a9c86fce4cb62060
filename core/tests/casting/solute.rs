//! Solutes (2.4): the local-equilibrium closure with transported composition and
//! the conservative upwind FV transport.
// Per-solute index loops over parallel arrays read like the balances.
use castfmu_core::casting::solidification::{Alloy, EnthalpyTable, Microsegregation, Solute};
use castfmu_core::casting::solute::{
    CellState, Closure, Diffusivity, SoluteError, SoluteField, SoluteSpec, SoluteTransport,
    TransportStep,
};
use castfmu_core::numerics::mesh::{FaceFluxes, Mesh};

fn alloy(model: Microsegregation, mg: f64, rho_s: f64) -> Alloy {
    Alloy {
        t_melt: 933.5,
        latent_heat: 3.89e5,
        rho_l: 2420.0,
        rho_s,
        c_l: 1180.0,
        c_s: 1100.0,
        k_l: 80.0,
        k_s: 150.0,
        microsegregation: model,
        solutes: vec![
            Solute {
                c0: 0.07,
                k: 0.13,
                m: -662.0,
                c_eutectic: Some(0.126),
            },
            Solute {
                c0: mg,
                k: 0.45,
                m: -590.0,
                c_eutectic: None,
            },
        ],
    }
}

fn closure(model: Microsegregation, mg: f64, rho_s: f64, hydrogen: bool) -> Closure {
    let a = alloy(model, mg, rho_s);
    let mut s = SoluteSpec::from_alloy(&a);
    if hydrogen {
        // 0.25 cc/100g = 2.23e-5 mass fraction (1 wt% = 1.12e4 cc/100g).
        s.push(SoluteSpec::hydrogen(0.25 / 1.12e4 / 100.0));
    }
    Closure::new(&a, s).expect("closure")
}

/// One record of a single-cell cooling run.
struct Record {
    g: f64,
    t: f64,
    c_si: f64,
    e: f64,
    dt_dh: f64,
}

/// Cools one cell from 5 K above the liquidus to fully solid by removing `dh` per
/// step. `fed`: the cell takes in liquid at its own C_l for the shrinkage,
/// `Q = Q^n + (ρs − ρl)(g^n − g) C_l` iterated to a fixed point (the energy ↔
/// solute loop on one cell); otherwise Q stays fixed.
fn cool(cl: &Closure, dh: f64, fed: bool) -> (Vec<Record>, SoluteField) {
    let mut f = SoluteField::liquid(cl, 1);
    let a = cl.alloy();
    let t_liq = a.t_melt + cl.solutes().iter().map(|s| s.m * s.c0).sum::<f64>();
    let mut h = cl.enthalpy_at(t_liq + 5.0, 1.0);
    let h_end = cl.enthalpy_at(700.0, 0.0);
    let mut out = Vec::new();
    while h > h_end {
        h -= dh;
        let mut st = cl.state(&f, 0, h).expect("state");
        if fed {
            for _ in 0..50 {
                let gn = f.liquid_fraction()[0];
                let mut moved = 0.0f64;
                for j in 0..cl.solutes().len() {
                    let q = f.content_old(j)[0]
                        + (a.rho_s - a.rho_l) * (gn - st.liquid_fraction).max(0.0) * st.c_l[j];
                    moved = moved.max((q - f.content(j)[0]).abs());
                    f.content_mut(j)[0] = q;
                }
                st = cl.state(&f, 0, h).expect("state");
                if moved < 1e-15 {
                    break;
                }
            }
        }
        f.commit(cl, &[st]).expect("commit");
        out.push(Record {
            g: st.liquid_fraction,
            t: st.temperature,
            c_si: st.c_l[0],
            e: f.eutectic_fraction()[0],
            dt_dh: st.dt_dh,
        });
    }
    (out, f)
}

/// Largest relative error of C_l,Si against `exact(g)` over the primary range, and
/// the eutectic onset fraction (g + E at the first step on the plateau).
fn compare(run: &[Record], exact: impl Fn(f64) -> f64) -> (f64, f64) {
    let mut err = 0.0f64;
    let mut g_e = -1.0;
    for r in run {
        if r.e > 0.0 {
            if g_e < 0.0 {
                g_e = r.g + r.e;
            }
            continue;
        }
        if r.g < 1.0 && r.g > 0.0 {
            err = err.max((r.c_si / exact(r.g) - 1.0).abs());
        }
    }
    (err, g_e)
}

#[test]
fn scheil_closed_cell_reproduces_the_scheil_curve_and_the_table() {
    // ρs = ρl: a fixed-Q cell is the classical closed Scheil system.
    let cl = closure(Microsegregation::Scheil, 0.0, 2420.0, false);
    let table = EnthalpyTable::new(cl.alloy());
    let g_e_exact = table.eutectic_fraction(); // 0.50890 = (12.6/7)^(1/(0.13−1))
    let (k, c0) = (0.13, 0.07);
    let mut errors = Vec::new();
    for dh in [2e5, 1e5] {
        let (run, f) = cool(&cl, dh, false);
        let (err, g_e) = compare(&run, |g| c0 * g.powf(k - 1.0));
        println!(
            "Scheil closed, dH = {dh:e} J/m³ ({} steps): max |C_l/C_Scheil − 1| = {err:.3e}, g_E = {g_e:.6} (table {g_e_exact:.6})",
            run.len()
        );
        // Backward Euler in g: the new solid of a step forms at the end-of-step C_l,
        // a first-order error in the step Δg ≈ dH/(ρs L) ≈ 1e-4 (measured 9.4e-6 and
        // 4.7e-6 for the two steps): 2e-5.
        assert!(err < 2e-5, "{err}");
        // Same first-order error in the onset: measured 5e-6, 2e-6.
        assert!((g_e - g_e_exact).abs() < 1e-5, "{g_e}");
        // The plateau sits at T_E = 933.5 − 662 × 0.126 = 850.088 K with dT/dH = 0.
        for r in run.iter().filter(|r| r.e > 0.0 && r.g > 0.0) {
            assert!((r.t - 850.088).abs() < 1e-9, "{}", r.t);
            assert_eq!(r.dt_dh, 0.0);
        }
        // The whole eutectic fraction ends up as eutectic solid.
        assert!((f.eutectic_fraction()[0] - g_e).abs() < 1e-12);
        // Fully solid: T = H/(ρs cs), and all Si is in the solid: S = Q.
        let last = run.last().expect("steps");
        assert_eq!(last.g, 0.0);
        assert!((f.solid_content(0)[0] - f.content(0)[0]).abs() < 1e-12);
        errors.push(err);
    }
    // First order: halving the enthalpy step halves the error (ratio 2 ± 0.3).
    let ratio = errors[0] / errors[1];
    println!("Scheil error ratio for dH halved: {ratio:.3}");
    assert!((ratio - 2.0).abs() < 0.3, "{ratio}");
}

#[test]
fn lever_closed_cell_is_exact() {
    let cl = closure(Microsegregation::Lever, 0.0, 2420.0, false);
    let (k, c0) = (0.13, 0.07);
    let (run, _) = cool(&cl, 2e5, false);
    let (err, g_e) = compare(&run, |g| c0 / (k + (1.0 - k) * g));
    let exact = (c0 / 0.126 - k) / (1.0 - k); // 0.48920
    println!("lever closed: max rel. error {err:.3e}, g_E = {g_e:.8} (exact {exact:.8})");
    // The lever balance Q = C_l (ρl g + ρs k (1 − g)) has no history: exact to round-off.
    assert!(err < 1e-12, "{err}");
    // The onset g_p comes from the Si balance in closed form: exact to round-off.
    assert!((g_e - exact).abs() < 1e-9, "{g_e}");
}

#[test]
fn fed_cell_with_shrinkage_follows_the_modified_scheil_and_lever_curves() {
    let (rl, rs, k, c0) = (2420.0f64, 2580.0f64, 0.13f64, 0.07f64);
    // Scheil fed at its own C_l: C_l = C0 g^(−(1−k) ρs/ρl).
    let cl = closure(Microsegregation::Scheil, 0.0, rs, false);
    let (run, _) = cool(&cl, 1e5, true);
    let p = (1.0 - k) * rs / rl;
    let (err, g_e) = compare(&run, |g| c0 * g.powf(-p));
    let exact = (0.126f64 / c0).powf(-1.0 / p); // 0.5306
    println!("Scheil fed: max rel. error {err:.3e}, g_E = {g_e:.5} (exact {exact:.5}, table path 0.50890)");
    // First order in Δg ≈ 5e-5 as in the closed case (measured 2.4e-6): 1e-5.
    assert!(err < 1e-5, "{err}");
    assert!((g_e - exact).abs() < 1e-5, "{g_e}");
    // Lever fed: C_l = C0 [ρl/(ρs k + (ρl − ρs k) g)]^(ρs (1−k)/(ρl − ρs k)).
    let cl = closure(Microsegregation::Lever, 0.0, rs, false);
    let (run, _) = cool(&cl, 1e5, true);
    let ex = |g: f64| c0 * (rl / (rs * k + (rl - rs * k) * g)).powf(rs * (1.0 - k) / (rl - rs * k));
    let (err, _) = compare(&run, ex);
    println!("lever fed: max rel. error {err:.3e}");
    // The feed of a step is taken at the end-of-step C_l: first order (2.1e-6): 1e-5.
    assert!(err < 1e-5, "{err}");
}

#[test]
fn ternary_plateau_matches_the_table_and_hydrogen_does_not_move_it() {
    let cl = closure(Microsegregation::Scheil, 0.0035, 2420.0, false);
    let table = EnthalpyTable::new(cl.alloy());
    let (run, _) = cool(&cl, 1e5, false);
    let plateau: Vec<&Record> = run.iter().filter(|r| r.e > 0.0 && r.g > 0.0).collect();
    let t_e = plateau[0].t;
    println!("ternary plateau {t_e:.4} K, table {:.4} K", table.solidus());
    // Mg enriched to ≈ 0.507 wt% on the path; the step error in C_Mg (~1e-3
    // relative) moves T_E by ≈ 5.9 × 0.5e-3 ≈ 0.003 K: 0.02 K.
    assert!((t_e - table.solidus()).abs() < 0.02);
    for r in &plateau {
        // Isothermal: the Mg balance coefficient is independent of g on the plateau.
        assert!((r.t - t_e).abs() < 1e-9, "{} {t_e}", r.t);
    }
    // Hydrogen (m = 0) changes nothing thermal: identical T and g, step by step.
    let clh = closure(Microsegregation::Scheil, 0.0035, 2420.0, true);
    let (runh, fh) = cool(&clh, 1e5, false);
    assert_eq!(run.len(), runh.len());
    for (a, b) in run.iter().zip(&runh) {
        assert_eq!(a.t, b.t);
        assert_eq!(a.g, b.g);
    }
    // Hydrogen is conserved in the solid (lever): S = Q when solid.
    assert!((fh.solid_content(2)[0] / fh.content(2)[0] - 1.0).abs() < 1e-12);
}

#[test]
fn remelting_cycle_returns_to_the_start() {
    for model in [Microsegregation::Scheil, Microsegregation::Lever] {
        let cl = closure(model, 0.0035, 2580.0, true);
        let mut f = SoluteField::liquid(&cl, 1);
        let h0 = cl.enthalpy_at(900.0, 1.0);
        let start = cl.state(&f, 0, h0).expect("state");
        // Into the eutectic plateau (≈ 10 % eutectic), then back, in steps.
        let h_low = cl.enthalpy_at(850.0, 0.4);
        let n = 400;
        for k in 1..=2 * n {
            let w = if k <= n {
                k as f64 / n as f64
            } else {
                (2 * n - k) as f64 / n as f64
            };
            let st = cl.state(&f, 0, h0 + w * (h_low - h0)).expect("state");
            f.commit(&cl, &[st]).expect("commit");
        }
        let end = cl.state(&f, 0, h0).expect("state");
        // Fully remelted with Q unchanged: C_l = Q/ρl = C0 and T from H exactly
        // (the solid is taken back at its mean composition, so none is left).
        assert_eq!(end.liquid_fraction, 1.0);
        assert!((end.temperature - start.temperature).abs() < 1e-9);
        for j in 0..3 {
            let c0 = cl.solutes()[j].c0;
            assert!(
                (end.c_l[j] / c0 - 1.0).abs() < 1e-12,
                "{model:?} {j} {}",
                end.c_l[j]
            );
            assert!(f.solid_content(j)[0].abs() < 1e-9 * c0 * 2580.0);
        }
        assert!(f.eutectic_fraction()[0] < 1e-12);
    }
}

#[test]
fn liquid_and_solid_limits() {
    let cl = closure(Microsegregation::Scheil, 0.0035, 2580.0, true);
    let f = SoluteField::liquid(&cl, 1);
    let a = cl.alloy().clone();
    let s = cl.state(&f, 0, a.enthalpy_at(1000.0, 1.0)).expect("liquid");
    // Above the liquidus: g = 1, T from the liquid slope, C_l = C0 (round-off).
    assert_eq!(s.liquid_fraction, 1.0);
    assert!((s.temperature - 1000.0).abs() < 1e-9);
    assert_eq!(s.dt_dh, 1.0 / (a.rho_l * a.c_l));
    assert!((s.c_l[0] / 0.07 - 1.0).abs() < 1e-14);
    // Far below the solidus in one step: g = 0, T = H/(ρs cs).
    let s = cl.state(&f, 0, a.enthalpy_at(500.0, 0.0)).expect("solid");
    assert_eq!(s.liquid_fraction, 0.0);
    assert!((s.temperature - 500.0).abs() < 1e-9);
    assert_eq!(s.dt_dh, 1.0 / (a.rho_s * a.c_s));
    // Inside the mushy zone the root satisfies H(T, g) = H to round-off.
    let h = a.enthalpy_at(870.0, 0.6);
    let s = cl.state(&f, 0, h).expect("mushy");
    let back = a.enthalpy_at(s.temperature, s.liquid_fraction);
    assert!((back - h).abs() < 1e-12 * h, "{back} {h}");
    assert!(s.dt_dh > 0.0 && s.liquid_fraction > 0.0 && s.liquid_fraction < 1.0);
    // A pure metal (no solutes): the plateau at T_m, dT/dH = 0, g linear in H.
    let pure = Closure::new(&a, vec![]).expect("pure");
    let fp = SoluteField::liquid(&pure, 1);
    let s3 = pure
        .state(&fp, 0, a.enthalpy_at(a.t_melt, 0.25))
        .expect("pure");
    assert_eq!(s3.temperature, a.t_melt);
    assert_eq!(s3.dt_dh, 0.0);
    assert!((s3.liquid_fraction - 0.25).abs() < 1e-12);
    // dT/dH against a central difference of the closure (same frozen Q, S, g^n).
    let e = 1e3;
    let (sp, sm) = (
        cl.state(&f, 0, h + e).expect("p"),
        cl.state(&f, 0, h - e).expect("m"),
    );
    let fd = (sp.temperature - sm.temperature) / (2.0 * e);
    // Smooth branch: the O(e²) difference error is ≪ 1e-6 relative.
    assert!((fd / s.dt_dh - 1.0).abs() < 1e-6, "{fd} {}", s.dt_dh);
}

#[test]
fn bad_input_gives_typed_errors() {
    let cl = closure(Microsegregation::Scheil, 0.0035, 2580.0, false);
    let mut f = SoluteField::liquid(&cl, 3);
    assert!(matches!(
        cl.state(&f, 1, f64::NAN),
        Err(SoluteError::NonFinite { cell: 1, .. })
    ));
    f.content_mut(1)[2] = -1.0;
    let e = cl.state(&f, 2, 2.0e9).unwrap_err();
    assert!(
        matches!(&e, SoluteError::NegativeContent { cell: 2, solute, value } if solute == "Mg" && *value == -1.0)
    );
    assert!(e.to_string().contains("cell 2") && e.to_string().contains("Mg"));
    f.content_mut(0)[0] = f64::INFINITY;
    assert!(matches!(
        cl.state(&f, 0, 2.0e9),
        Err(SoluteError::NonFinite { cell: 0, .. })
    ));
    let a = alloy(Microsegregation::Scheil, 0.0, 2580.0);
    let mut bad = SoluteSpec::from_alloy(&a);
    bad[0].k = 1.5;
    let e = Closure::new(&a, bad).unwrap_err();
    assert!(matches!(
        &e,
        SoluteError::InvalidParameter { parameter: "k", .. }
    ));
    assert!(e.to_string().contains("Si"), "{e}");
    let many = vec![SoluteSpec::hydrogen(1e-6); 5];
    assert!(matches!(
        Closure::new(&a, many),
        Err(SoluteError::TooManySolutes { count: 5, .. })
    ));
    // Transport: wrong sizes, bad step.
    let mesh = Mesh::new(0.01, 0.01, 3, 1, 1.0, 1.0);
    let f = SoluteField::liquid(&cl, 3);
    let st: Vec<CellState> = (0..3)
        .map(|c| cl.at_fraction(&f, c, 1.0).expect("st"))
        .collect();
    let mut tr = SoluteTransport::new();
    let fl = FaceFluxes::zeros(&mesh);
    let mut f2 = f.clone();
    assert!(matches!(
        tr.solve(
            &cl,
            &mut f2,
            &ts(&mesh, &fl, &st[..2], 1.0, &[0.07, 0.0035])
        ),
        Err(SoluteError::SizeMismatch { what: "states", .. })
    ));
    assert!(matches!(
        tr.solve(&cl, &mut f2, &ts(&mesh, &fl, &st, 0.0, &[0.07, 0.0035])),
        Err(SoluteError::InvalidStep { .. })
    ));
    assert!(matches!(
        tr.solve(&cl, &mut f2, &ts(&mesh, &fl, &st, 1.0, &[0.07])),
        Err(SoluteError::SizeMismatch { .. })
    ));
}

// ---------------------------------------------------------------- transport

fn ts<'a>(
    mesh: &'a Mesh,
    fluxes: &'a FaceFluxes,
    states: &'a [CellState],
    dt: f64,
    inflow: &'a [f64],
) -> TransportStep<'a> {
    TransportStep {
        mesh,
        fluxes,
        states,
        dt,
        inflow,
    }
}

/// Stream-function fluxes: ψ at the nodes, F_x(i, j) = ψ(i, j+1) − ψ(i, j),
/// F_y(i, j) = −(ψ(i+1, j) − ψ(i, j)); ψ = 0 on the walls ⇒ closed box, and the net
/// outflow of every cell is zero (to round-off of four additions).
fn stream_fluxes(mesh: &Mesh, psi: impl Fn(f64, f64) -> f64) -> FaceFluxes {
    stream_fluxes_in_liquid(mesh, psi, &vec![1.0; mesh.len()])
}

/// As [`stream_fluxes`] with ψ scaled at each node by the smallest `weight` of its
/// cells: ψ is 0 around a cell of weight 0, so no flow crosses a solid cell.
fn stream_fluxes_in_liquid(
    mesh: &Mesh,
    psi: impl Fn(f64, f64) -> f64,
    weight: &[f64],
) -> FaceFluxes {
    let (nx, ny) = (mesh.nx, mesh.ny);
    let node = |i: usize, j: usize| {
        if i == 0 || j == 0 || i == nx || j == ny {
            0.0
        } else {
            let w = [(i - 1, j - 1), (i, j - 1), (i - 1, j), (i, j)]
                .iter()
                .map(|&(a, b)| weight[mesh.index(a, b)])
                .fold(1.0f64, f64::min);
            w * psi(mesh.x_faces[i], mesh.y_faces[j])
        }
    };
    let mut f = FaceFluxes::zeros(mesh);
    for j in 0..ny {
        for i in 0..=nx {
            f.x[j * (nx + 1) + i] = node(i, j + 1) - node(i, j);
        }
    }
    for j in 0..=ny {
        for i in 0..nx {
            f.y[j * nx + i] = -(node(i + 1, j) - node(i, j));
        }
    }
    f
}

/// Adds the shrinkage flow of a liquid-fraction change, column by column from the
/// closed bottom up to the open top: net outflow = β V Δg/Δt in every cell.
fn add_shrinkage(mesh: &Mesh, f: &mut FaceFluxes, beta: f64, dg: &[f64], dt: f64) {
    let (nx, ny) = (mesh.nx, mesh.ny);
    for i in 0..nx {
        let mut acc = 0.0;
        for j in 0..ny {
            acc += beta * mesh.volume(i, j) * dg[mesh.index(i, j)] / dt;
            f.y[(j + 1) * nx + i] += acc;
        }
    }
}

/// One coupled step with a prescribed liquid fraction: closure at g → transport →
/// closure with the new Q, iterated, then commit.
#[allow(clippy::too_many_arguments)]
fn step(
    cl: &Closure,
    f: &mut SoluteField,
    tr: &mut SoluteTransport,
    mesh: &Mesh,
    fl: &FaceFluxes,
    g: &[f64],
    dt: f64,
    inflow: &[f64],
) -> Vec<f64> {
    let mut wall = vec![0.0; cl.solutes().len()];
    for _ in 0..4 {
        let st: Vec<CellState> = (0..mesh.len())
            .map(|c| cl.at_fraction(f, c, g[c]).expect("closure"))
            .collect();
        let r = tr
            .solve(cl, f, &ts(mesh, fl, &st, dt, inflow))
            .expect("transport");
        wall = r.boundary_inflow;
    }
    let st: Vec<CellState> = (0..mesh.len())
        .map(|c| cl.at_fraction(f, c, g[c]).expect("closure"))
        .collect();
    f.commit(cl, &st).expect("commit");
    wall
}

fn prescribed_g(mesh: &Mesh, t: f64) -> Vec<f64> {
    // A front rising from the bottom with a tilt: g from 1 to 0 over 60 s.
    (0..mesh.len())
        .map(|c| {
            let (x, y) = (mesh.xc[c % mesh.nx], mesh.yc[c / mesh.nx]);
            let s = (t / 60.0) * 1.4 - y / mesh.height() - 0.2 * x / mesh.width();
            (1.0 - s.clamp(0.0, 1.0)).clamp(0.0, 1.0)
        })
        .collect()
}

#[test]
fn conservation_closed_box_and_open_top() {
    let mesh = Mesh::new(0.02, 0.04, 12, 16, 2.0, 0.5);
    let inflow = [0.07, 0.0035, 0.25 / 1.12e6];
    // (a) closed box, ρs = ρl (β = 0: any g history is consistent with div-free F).
    let cl = closure(Microsegregation::Scheil, 0.0035, 2420.0, true);
    let mut f = SoluteField::liquid(&cl, mesh.len());
    let mut tr = SoluteTransport::new();
    let psi = |x: f64, y: f64| {
        2e-4 * (std::f64::consts::PI * x / 0.02).sin() * (std::f64::consts::PI * y / 0.04).sin()
    };
    let m0: Vec<f64> = (0..3).map(|j| f.total_mass(j, &mesh)).collect();
    let dt = 0.5;
    let mut g_old = vec![1.0; mesh.len()];
    for n in 1..=120 {
        let g = prescribed_g(&mesh, n as f64 * dt);
        // Flow only where liquid at both ends of the step (sqrt: a Darcy-like fade).
        let w: Vec<f64> = g
            .iter()
            .zip(&g_old)
            .map(|(a, b)| a.min(*b).sqrt())
            .collect();
        let fl = stream_fluxes_in_liquid(&mesh, psi, &w);
        step(&cl, &mut f, &mut tr, &mesh, &fl, &g, dt, &inflow);
        g_old = g;
    }
    for j in 0..3 {
        let rel = (f.total_mass(j, &mesh) / m0[j] - 1.0).abs();
        println!("closed box: solute {j} relative mass change {rel:.2e}");
        // Pairwise face fluxes cancel exactly; only the summation round-off remains
        // (≈ 1e-15 per step × 120 steps): 1e-12, the must-show is 1e-6.
        assert!(rel < 1e-12, "{j} {rel}");
    }
    // The flow did segregate: C̄ − C0 is not zero everywhere.
    let seg = (0..mesh.len())
        .map(|c| f.segregation(&cl, 0, c).abs())
        .fold(0.0, f64::max);
    assert!(seg > 1e-4, "{seg}");
    // (b) ρs ≠ ρl, shrinkage fed through the open top at the nominal composition.
    let cl = closure(Microsegregation::Scheil, 0.0035, 2580.0, true);
    let beta = (2580.0 - 2420.0) / 2420.0;
    let mut f = SoluteField::liquid(&cl, mesh.len());
    let mut g_old = vec![1.0; mesh.len()];
    let mut fed = [0.0; 3];
    for n in 1..=120 {
        let g = prescribed_g(&mesh, n as f64 * dt);
        let dg: Vec<f64> = g.iter().zip(&g_old).map(|(a, b)| a - b).collect();
        let w: Vec<f64> = g
            .iter()
            .zip(&g_old)
            .map(|(a, b)| a.min(*b).sqrt())
            .collect();
        let mut fl = stream_fluxes_in_liquid(&mesh, |x, y| 0.5 * psi(x, y), &w);
        add_shrinkage(&mesh, &mut fl, beta, &dg, dt);
        let before: Vec<f64> = (0..3).map(|j| f.total_mass(j, &mesh)).collect();
        let wall = step(&cl, &mut f, &mut tr, &mesh, &fl, &g, dt, &inflow);
        for j in 0..3 {
            let after = f.total_mass(j, &mesh);
            // Σ V ΔQ = solute fed through the top, to round-off.
            assert!(
                (after - before[j] - wall[j]).abs() < 1e-12 * after,
                "{n} {j} {after} {} {}",
                before[j],
                wall[j]
            );
            fed[j] += wall[j];
        }
        g_old = g;
    }
    // The feed equals ρl C0 × β × solidified volume (inflow at the nominal melt).
    let solid: f64 = (0..mesh.len())
        .map(|c| mesh.volume(c % mesh.nx, c / mesh.nx) * (1.0 - g_old[c]))
        .sum();
    let expect = 2420.0 * 0.07 * beta * solid;
    println!(
        "open top: Si fed {:.6e} kg/m, ρl C0 β V_s = {expect:.6e}",
        fed[0]
    );
    assert!((fed[0] / expect - 1.0).abs() < 1e-9);
}

#[test]
fn uniform_stays_uniform_and_no_new_extrema() {
    let mesh = Mesh::new(0.02, 0.02, 24, 24, 1.0, 1.0);
    let pi = std::f64::consts::PI;
    let h = 0.02 / 24.0;
    for (pe, rho_s, solidify) in [(1e3, 2420.0, false), (1e6, 2420.0, true)] {
        let a = alloy(Microsegregation::Scheil, 0.0, rho_s);
        let u = 0.05; // m/s: rotation with peak speed ≈ u
        let mut s = SoluteSpec::from_alloy(&a);
        s[0].diffusivity = Diffusivity::Constant(u * h / pe);
        let cl = Closure::new(&a, s).expect("closure");
        let fl = stream_fluxes(&mesh, |x, y| {
            u * 0.02 / pi * (pi * x / 0.02).sin() * (pi * y / 0.02).sin()
        });
        let mut tr = SoluteTransport::new();
        // Uniform: every cell the same g history ⇒ the same C_l, whatever the flow.
        let mut f = SoluteField::liquid(&cl, mesh.len());
        for n in 1..=40 {
            let g = vec![if solidify { 1.0 - 0.01 * n as f64 } else { 1.0 }; mesh.len()];
            step(&cl, &mut f, &mut tr, &mesh, &fl, &g, 0.05, &[0.07]);
        }
        let c = f.liquid_concentration(0);
        let (lo, hi) = c
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, u), &v| (l.min(v), u.max(v)));
        println!("Pe {pe:e}: uniform C_l spread {:.2e}", (hi - lo) / hi);
        // Round-off only (div-free to four-addition round-off): 1e-13 relative.
        assert!((hi - lo) / hi < 1e-13, "{lo} {hi}");
        // Step profile, all liquid: C_l ∈ [0.05, 0.09] at cell Pe up to 1e6 and
        // Courant numbers u Δt/h ≈ 0.6 and 60.
        for dt in [0.01, 1.0] {
            let mut f = SoluteField::liquid(&cl, mesh.len());
            for c in 0..mesh.len() {
                let v = if mesh.xc[c % mesh.nx] < 0.01 {
                    0.05
                } else {
                    0.09
                };
                f.content_mut(0)[c] = 2420.0 * v;
            }
            let g = vec![1.0; mesh.len()];
            let st: Vec<CellState> = (0..mesh.len())
                .map(|c| cl.at_fraction(&f, c, 1.0).expect("st"))
                .collect();
            f.commit(&cl, &st).expect("commit");
            // 0.3 s and 2 s of rotation (2 s ≈ 1.6 turns: upwind smears, never overshoots).
            for _ in 0..if dt < 0.1 { 30 } else { 2 } {
                step(&cl, &mut f, &mut tr, &mesh, &fl, &g, dt, &[0.07]);
            }
            let c = f.liquid_concentration(0);
            let (lo, hi) = c
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, u), &v| (l.min(v), u.max(v)));
            println!("Pe {pe:e} dt {dt}: C_l in [{lo:.15}, {hi:.15}]");
            // M-matrix: a convex combination of old values — bounds up to round-off.
            assert!(lo >= 0.05 * (1.0 - 1e-13) && hi <= 0.09 * (1.0 + 1e-13));
            assert!(hi - lo > 1e-3, "the profile should still be there");
        }
    }
}

/// Steady 1D advection–diffusion between two pinned cells (Dirichlet at the two
/// end-cell centres, C = 1 and 0): exact `C = (e^{Pe x/L} − e^{Pe})/(1 − e^{Pe})`.
fn steady_error(n: usize, pe: f64) -> f64 {
    let a = alloy(Microsegregation::Lever, 0.0, 2420.0);
    let big_l = 1.0;
    let h = big_l / (n - 1) as f64;
    let mesh = Mesh::new(big_l + h, h, n, 1, 1.0, 1.0);
    let u = 1e-3;
    let d = u * big_l / pe;
    let mut s = SoluteSpec::from_alloy(&a);
    s[0].diffusivity = Diffusivity::Constant(d);
    let cl = Closure::new(&a, s).expect("closure");
    let mut f = SoluteField::liquid(&cl, n);
    let mut st: Vec<CellState> = (0..n)
        .map(|c| cl.at_fraction(&f, c, 1.0).expect("st"))
        .collect();
    // Pinned as cells without liquid (a = 0): C_l held at c_l, never released.
    for (c, v) in [(0, 1.0), (n - 1, 0.0)] {
        st[c].pinned[0] = true;
        st[c].a[0] = 0.0;
        st[c].c_l[0] = v;
    }
    let mut fl = FaceFluxes::zeros(&mesh);
    for v in fl.x.iter_mut() {
        *v = u * h;
    }
    let mut tr = SoluteTransport::new();
    // Δt = 1e9 s ≫ L/u: one backward Euler step is the steady state (to 1e-9).
    tr.solve(&cl, &mut f, &ts(&mesh, &fl, &st, 1e9, &[1.0]))
        .expect("solve");
    // C_l = (Q − b)/a of the solve: read it back through the closure at g = 1.
    let mut err = 0.0f64;
    for c in 1..n - 1 {
        let x = c as f64 * h;
        let exact = ((pe * x / big_l).exp() - pe.exp()) / (1.0 - pe.exp());
        let cnum = f.content(0)[c] / 2420.0;
        err = err.max((cnum - exact).abs());
    }
    err
}

#[test]
fn steady_advection_diffusion_converges() {
    // Upwind is first order at every Péclet number: its truncation error is the
    // numerical diffusion u h/2, O(h) relative to D·Pe_cell. Measured orders on the
    // finest pair: 0.86 at Pe = 50 (cell Pe 0.6→0.3, still approaching 1 from the
    // unresolved layer at cell Pe 2.5) and 0.98 at Pe = 1 (cell Pe ≤ 0.05).
    for (pe, lo, hi) in [(50.0, 0.75, 1.2), (1.0, 0.9, 1.1)] {
        let errs: Vec<f64> = [21usize, 41, 81, 161]
            .iter()
            .map(|&n| steady_error(n, pe))
            .collect();
        let orders: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        println!(
            "Pe = {pe}: max errors {errs:?}, observed orders {orders:.3?} (cell Pe {:.3}..{:.3})",
            pe / 20.0,
            pe / 160.0
        );
        for w in errs.windows(2) {
            assert!(w[1] < w[0], "{errs:?}");
        }
        let last = *orders.last().expect("orders");
        assert!(last > lo && last < hi, "{orders:?}");
    }
}

#[test]
fn untransported_solute_is_fed_locally_through_the_transport_call() {
    // One cell, the shrinkage fed through its open top: F_top = β V Δg/Δt. Si not
    // transported ⇒ fed at its own C_l ⇒ the fed-cell Scheil curve
    // C_l = C0 g^(−(1−k) ρs/ρl) as in the closure-only test, through the same
    // energy ↔ solute iteration the lead runs.
    let (rl, rs, k, c0) = (2420.0f64, 2580.0f64, 0.13f64, 0.07f64);
    let a = alloy(Microsegregation::Scheil, 0.0, rs);
    let mut specs = SoluteSpec::from_alloy(&a);
    specs[0].transported = false;
    let cl = Closure::new(&a, specs).expect("closure");
    let mesh = Mesh::new(0.01, 0.01, 1, 1, 1.0, 1.0);
    let v = mesh.volume(0, 0);
    let beta = (rs - rl) / rl;
    let mut f = SoluteField::liquid(&cl, 1);
    let mut tr = SoluteTransport::new();
    let mut h = cl.enthalpy_at(890.0, 1.0);
    let (dh, dt) = (1e5, 0.1);
    let p = (1.0 - k) * rs / rl;
    let mut err = 0.0f64;
    while h > cl.enthalpy_at(860.0, 0.6) {
        h -= dh;
        let mut st = cl.state(&f, 0, h).expect("state");
        for _ in 0..30 {
            let mut fl = FaceFluxes::zeros(&mesh);
            fl.y[1] = beta * v * (st.liquid_fraction - f.liquid_fraction()[0]) / dt;
            let r = tr
                .solve(&cl, &mut f, &ts(&mesh, &fl, &[st], dt, &[c0]))
                .expect("transport");
            st = cl.state(&f, 0, h).expect("state");
            if r.max_relative_change[0] < 1e-14 {
                break;
            }
        }
        f.commit(&cl, &[st]).expect("commit");
        if st.liquid_fraction < 1.0 && f.eutectic_fraction()[0] == 0.0 {
            let g = st.liquid_fraction;
            err = err.max((st.c_l[0] / (c0 * g.powf(-p)) - 1.0).abs());
        }
    }
    println!("untransported Si, fed through the top: max rel. error {err:.3e}");
    // First order in Δg ≈ 5e-5 per step as in the closure-only fed test: 1e-5.
    assert!(err < 1e-5 && err > 0.0, "{err}");
}

#[test]
fn closure_from_the_scene_config() {
    let mut cfg = castfmu_core::casting::CastingConfig::default();
    cfg.physics.solutes.si = true;
    cfg.physics.solutes.h = true;
    let cl = cfg.solute_closure().expect("closure");
    let names: Vec<&str> = cl.solutes().iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["Si", "Mg", "H"]);
    let s = cl.solutes();
    // wt% → mass fraction, K/wt% → K per mass fraction, cc/100g → mass fraction.
    assert!((s[0].c0 - 0.07).abs() < 1e-15 && (s[0].m + 662.0).abs() < 1e-9);
    assert!(s[0].transported && !s[1].transported && s[2].transported);
    assert!((s[2].c0 - 0.25 / 1.12e6).abs() < 1e-20);
    assert_eq!(cl.index_of("H"), Some(2));
    // The nominal liquidus of the closure = the table's (885.095 K, Si + Mg).
    let f = SoluteField::liquid(&cl, 1);
    let st = cl.at_fraction(&f, 0, 1.0).expect("st");
    let table = EnthalpyTable::new(&cfg.alloy.to_alloy());
    assert!((st.temperature - table.liquidus()).abs() < 1e-9);
}

/// Cost figures for the lead's budget (run explicitly:
/// `cargo test --release -p castfmu-core --test solute -- --ignored --nocapture`).
#[test]
#[ignore]
fn cost_of_closure_and_transport_on_the_plate_mesh() {
    let cl = closure(Microsegregation::Scheil, 0.0035, 2580.0, true);
    let mesh = Mesh::new(0.026, 0.3, 26, 300, 1.0, 1.0);
    let n = mesh.len();
    let mut f = SoluteField::liquid(&cl, n);
    // A mushy field: H spread over the mushy zone and the plateau.
    let h: Vec<f64> = (0..n)
        .map(|c| {
            let w = c as f64 / n as f64;
            cl.enthalpy_at(850.0 + 40.0 * w, 0.3 + 0.7 * w)
        })
        .collect();
    let mut st = Vec::new();
    let t0 = std::time::Instant::now();
    let reps = 20;
    for _ in 0..reps {
        cl.states(&f, &h, &mut st).expect("states");
    }
    let per = t0.elapsed().as_secs_f64() / (reps * n) as f64;
    let fl = stream_fluxes(&mesh, |x, y| {
        1e-5 * (x / 0.026 * std::f64::consts::PI).sin() * (y / 0.3 * std::f64::consts::PI).sin()
    });
    let mut tr = SoluteTransport::new();
    let t1 = std::time::Instant::now();
    for _ in 0..reps {
        tr.solve(
            &cl,
            &mut f,
            &ts(&mesh, &fl, &st, 0.1, &[0.07, 0.0035, 2e-7]),
        )
        .expect("solve");
    }
    let per_solve = t1.elapsed().as_secs_f64() / reps as f64;
    println!(
        "closure.state: {:.0} ns per cell; transport.solve (3 solutes, 26x300): {:.2} ms",
        per * 1e9,
        per_solve * 1e3
    );
    assert!(st.iter().all(|s| s.temperature.is_finite()));
}

#[test]
fn closure_never_fails_on_arbitrary_consistent_input() {
    // Pseudo-random cells (LCG, reproducible): g^n anywhere (10 % fully solid),
    // committed at Q up to twice the eutectic liquid content (hypereutectic
    // included), then Q perturbed by ±30 % as a transport iterate would, and any H
    // from 300 K solid to 1100 K liquid. The closure must return finite T,
    // g ∈ [0, 1], C_l ≥ 0, dT/dH ≥ 0 and, strictly inside the mushy zone, H(T, g) = H.
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for model in [Microsegregation::Scheil, Microsegregation::Lever] {
        let cl = closure(model, 0.0035, 2580.0, true);
        let n = 4000;
        let mut f = SoluteField::liquid(&cl, n);
        let mut h = vec![0.0; n];
        let mut start = Vec::with_capacity(n);
        for c in 0..n {
            let gn = if rnd() < 0.1 { 0.0 } else { rnd() };
            for (j, ce) in [0.126, 0.01, 1e-6].iter().enumerate() {
                f.content_mut(j)[c] = rnd() * 2.0 * 2420.0 * ce;
            }
            h[c] = cl.enthalpy_at(300.0 + 800.0 * rnd(), rnd());
            // Commit a state at g^n: sets g^n, S, C_l consistently with Q.
            start.push(cl.at_fraction(&f, c, gn).expect("at g^n"));
        }
        f.commit(&cl, &start).expect("commit");
        for j in 0..3 {
            for c in 0..n {
                let q = f.content(j)[c] * (0.7 + 0.6 * rnd());
                f.content_mut(j)[c] = q;
            }
        }
        let mut inside = 0;
        for c in 0..n {
            let s = cl.state(&f, c, h[c]).expect("state");
            assert!(
                s.temperature.is_finite() && s.dt_dh.is_finite() && s.dt_dh >= 0.0,
                "{model:?} cell {c}: {s:?}"
            );
            assert!((0.0..=1.0).contains(&s.liquid_fraction));
            assert!(s.c_l.iter().all(|v| v.is_finite() && *v >= 0.0));
            let g = s.liquid_fraction;
            if g > 1e-9 && g < 1.0 {
                inside += 1;
                let back = cl.enthalpy_at(s.temperature, g);
                // The root to round-off of H ≈ 2e9 J/m³ (a few ulps × Newton steps).
                assert!(
                    (back - h[c]).abs() < 1e-9 * h[c],
                    "{model:?} cell {c}: {back} vs {}",
                    h[c]
                );
            }
        }
        println!("{model:?}: {inside} of {n} random cells inside the mushy zone");
        assert!(inside > n / 10);
    }
}

#[test]
fn eutectic_cells_under_a_strong_through_flow_stay_bounded_and_conservative() {
    // Left half cooled (no flow) into the eutectic plateau, right half liquid C0;
    // then a rotation at Courant ≈ 40 carries lean liquid through eutectic cells
    // that keep solidifying. The pinned rows must release instead of driving Q
    // below the solid content: no error, Q ≥ 0, C_l ≤ C_E, mass to round-off.
    let mesh = Mesh::new(0.02, 0.02, 16, 16, 1.0, 1.0);
    let cl = closure(Microsegregation::Scheil, 0.0035, 2420.0, true);
    let mut f = SoluteField::liquid(&cl, mesh.len());
    let mut tr = SoluteTransport::new();
    let inflow = [0.07, 0.0035, 2e-7];
    let left = |c: usize| mesh.xc[c % mesh.nx] < 0.01;
    let still = FaceFluxes::zeros(&mesh);
    for n in 1..=60 {
        let g: Vec<f64> = (0..mesh.len())
            .map(|c| if left(c) { 1.0 - 0.01 * n as f64 } else { 1.0 })
            .collect();
        step(&cl, &mut f, &mut tr, &mesh, &still, &g, 1.0, &inflow);
    }
    assert!(
        f.eutectic_fraction()[0] > 0.05,
        "{}",
        f.eutectic_fraction()[0]
    );
    let m0: Vec<f64> = (0..3).map(|j| f.total_mass(j, &mesh)).collect();
    let pi = std::f64::consts::PI;
    let fl = stream_fluxes(&mesh, |x, y| {
        0.05 * 0.02 / pi * (pi * x / 0.02).sin() * (pi * y / 0.02).sin()
    });
    for n in 1..=10 {
        let g: Vec<f64> = (0..mesh.len())
            .map(|c| if left(c) { 0.4 - 0.01 * n as f64 } else { 1.0 })
            .collect();
        step(&cl, &mut f, &mut tr, &mesh, &fl, &g, 1.0, &inflow);
    }
    for j in 0..3 {
        let rel = (f.total_mass(j, &mesh) / m0[j] - 1.0).abs();
        // Conservative face fluxes: round-off (≈ 1e-16 per step), 1e-12.
        assert!(rel < 1e-12, "{j} {rel}");
        assert!(f.content(j).iter().all(|&q| q >= 0.0));
    }
    let c_max = f
        .liquid_concentration(0)
        .iter()
        .copied()
        .fold(0.0, f64::max);
    println!("strong through-flow: max C_l,Si = {c_max:.6}");
    // C_E = 0.126 bounds the liquid (the pins hold it there, upwind never overshoots).
    assert!(c_max <= 0.126 * (1.0 + 1e-12), "{c_max}");
}

#[test]
fn field_and_closure_round_trip_bit_exactly() {
    let cl = closure(Microsegregation::Lever, 0.0035, 2580.0, true);
    let (_, f) = cool(&cl, 3e6, true);
    let text = serde_json::to_string(&f).expect("ser");
    let back: SoluteField = serde_json::from_str(&text).expect("de");
    // Plain f64 with float_roundtrip: identical bits.
    assert_eq!(back, f);
    let clone = f.clone();
    assert_eq!(clone, f);
    let text = serde_json::to_string(&cl).expect("ser");
    let back: Closure = serde_json::from_str(&text).expect("de");
    assert_eq!(back, cl);
    // Accessors agree: segregation = Q/ρ̄ − C0 (a solid cell fed at its own
    // composition ends richer than C0 by the shrinkage feed).
    let seg = f.segregation_field(&cl, 0);
    let rho = cl.mixture_density(f.liquid_fraction()[0]);
    assert!((seg[0] - (f.content(0)[0] / rho - 0.07)).abs() < 1e-15);
    assert_eq!(
        f.liquid_concentrations()[0][0],
        f.liquid_concentration(0)[0]
    );
}
