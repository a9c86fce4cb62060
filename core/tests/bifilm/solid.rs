//! Large-deformation EFG solid (solid.rs): consistent tangent, objectivity,
//! finite-strain patch test, area. Numbers asserted with their tolerance's
//! reason; run with --nocapture for the measured values.
use castfmu_core::bifilm::efg::{Disk, EfgOptions, SolidShape, Square};
use castfmu_core::bifilm::solid::{ElasticSolid, Material, MaterialModel, SolidError};

const E: f64 = 3000.0; // Pa, thesis soft solid (Table 3.1)
const NU: f64 = 0.3;

fn material(model: MaterialModel) -> Material {
    Material {
        model,
        youngs_modulus: E,
        poisson: NU,
    }
}

fn shapes() -> Vec<(&'static str, Box<dyn SolidShape>)> {
    vec![
        ("disk", Box::new(Disk::thesis([5.0e-3, 15.0e-3]))),
        ("square", Box::new(Square::thesis([5.0e-3, 15.0e-3]))),
    ]
}

const MODELS: [MaterialModel; 2] = [MaterialModel::NeoHooke, MaterialModel::Hooke];

/// Deterministic pseudo-random numbers in [−1, 1] (xorshift).
fn noise(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        let u = (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
        2.0 * u - 1.0
    }
}

/// x = c + G (X − X₀) about the first particle's … centroid X₀ of the reference.
fn affine(solid: &ElasticSolid, g: [[f64; 2]; 2], c: [f64; 2]) -> Vec<[f64; 2]> {
    let x0 = centroid(solid.reference_positions());
    solid
        .reference_positions()
        .iter()
        .map(|p| {
            let d = [p[0] - x0[0], p[1] - x0[1]];
            [
                x0[0] + c[0] + g[0][0] * d[0] + g[0][1] * d[1],
                x0[1] + c[1] + g[1][0] * d[0] + g[1][1] * d[1],
            ]
        })
        .collect()
}

fn centroid(x: &[[f64; 2]]) -> [f64; 2] {
    let n = x.len() as f64;
    let s = x.iter().fold([0.0; 2], |a, p| [a[0] + p[0], a[1] + p[1]]);
    [s[0] / n, s[1] / n]
}

fn rotation(theta: f64) -> [[f64; 2]; 2] {
    let (s, c) = theta.sin_cos();
    [[c, -s], [s, c]]
}

fn dense(n: usize, triplets: &[(usize, usize, f64)]) -> Vec<Vec<f64>> {
    let mut k = vec![vec![0.0; n]; n];
    for &(r, c, v) in triplets {
        k[r][c] += v;
    }
    k
}

/// The tangent is the exact derivative of f_int: compare with a central
/// difference of internal_force at a large, non-affine deformation (stretch +
/// shear + random particle noise of 0.05 h).
///
/// Tolerance 1e-6 of max|K|: the central difference with step δ = 1e-6 h
/// has truncation error O((δ/h)²) ≈ 1e-12 and round-off ≈ ε_mach·|f|/δ ≈
/// 1e-16/1e-6 ≈ 1e-10 relative; a wrong term in A (say the geometric part
/// δ_ik S_JL, or a transposed F⁻¹) shows up at O(strain) ≈ 0.1–1.
#[test]
fn tangent_equals_central_difference_of_internal_force() {
    for (name, shape) in shapes() {
        for model in MODELS {
            let mut solid =
                ElasticSolid::new(shape.as_ref(), &EfgOptions::default(), material(model)).unwrap();
            let h = solid.spacing();
            let n = 2 * solid.len();
            let mut rnd = noise(7);
            let mut x = affine(&solid, [[1.25, 0.3], [-0.1, 0.85]], [1e-4, -2e-4]);
            for p in x.iter_mut() {
                p[0] += 0.05 * h * rnd();
                p[1] += 0.05 * h * rnd();
            }
            let mut trip = Vec::new();
            solid.tangent(&x, &mut trip).unwrap();
            let k = dense(n, &trip);
            let kmax = k.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            let delta = 1e-6 * h;
            let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
            let mut worst = 0.0f64;
            for col in 0..n {
                let mut xp = x.clone();
                xp[col / 2][col % 2] += delta;
                solid.internal_force(&xp, &mut fp).unwrap();
                xp[col / 2][col % 2] -= 2.0 * delta;
                solid.internal_force(&xp, &mut fm).unwrap();
                for row in 0..n {
                    let fd = (fp[row] - fm[row]) / (2.0 * delta);
                    worst = worst.max((fd - k[row][col]).abs());
                }
            }
            println!(
                "{name} {model:?}: max|K − FD| / max|K| = {:.2e} ({} triplets)",
                worst / kmax,
                trip.len()
            );
            assert!(worst <= 1e-6 * kmax, "{name} {model:?}: {}", worst / kmax);
        }
    }
}

/// A rigid translation plus a 60° rotation is strain- and stress-free: F is a
/// rotation to round-off (MLS reproduces linear fields exactly).
///
/// Tolerances: F is a sum of ~25 terms x_I ∇φ_I of size |x|/h ≈ 100 each, so
/// round-off in F − R is ≈ 1e-13; strain and force scale like that, and
/// strain 1e-10 / force 1e-9·E·h sit far above it and far below any real
/// strain (a 1e-6 stretch would fail them).
#[test]
fn rigid_motion_is_strain_free() {
    for (name, shape) in shapes() {
        for model in MODELS {
            let mut solid =
                ElasticSolid::new(shape.as_ref(), &EfgOptions::default(), material(model)).unwrap();
            let h = solid.spacing();
            let x = affine(&solid, rotation(60f64.to_radians()), [3e-4, -7e-4]);
            let mut f = vec![0.0; 2 * solid.len()];
            solid.internal_force(&x, &mut f).unwrap();
            let fmax = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            solid.commit(&x).unwrap();
            let (strain, energy) = (solid.max_strain(), solid.strain_energy());
            let area0 = solid.efg().integrated_area();
            println!(
                "{name} {model:?}: max|f| = {:.2e} N/m, max strain {strain:.2e}, W {energy:.2e} J/m",
                fmax
            );
            assert!(fmax <= 1e-9 * E * h, "{name} {model:?}: force {fmax:e}");
            assert!(strain <= 1e-10, "{name} {model:?}: strain {strain:e}");
            // The neo-Hookean density μ(tr E − ln J) + λ/2 ln²J cancels at first
            // order, so its round-off is ≈ ε_mach·μ per unit area, not strain²:
            // 1e-14·E·A bounds it, while a real 1e-6 strain gives ≈ 1e-12·E·A.
            let w_tol = 1e-14 * E * area0;
            assert!(energy.abs() <= w_tol, "{name} {model:?}: W {energy:e}");
            // The stretch of a 1e-6 perturbation is detected (the test can fail).
            let y = affine(&solid, [[1.0 + 1e-6, 0.0], [0.0, 1.0]], [0.0, 0.0]);
            solid.commit(&y).unwrap();
            assert!(solid.max_strain() > 1e-7);
            assert!(solid.strain_energy() > 10.0 * w_tol);
        }
    }
}

/// Finite-strain patch test: under an affine deformation x = c + G X (large:
/// 30 % stretch, shear, compression) F_g = G at every Gauss point, the stress
/// is the analytic one, and with VCI the internal force equals the boundary
/// traction ∮ φ_I P N dΓ exactly: zero on interior particles, the nodal
/// traction load on the boundary ones.
///
/// Analytic neo-Hookean Cauchy stress: σ = μ/J (B − I) + λ ln J / J I,
/// B = G Gᵀ; St Venant–Kirchhoff: σ = G S Gᵀ / J, S = λ tr E I + 2μ E.
/// Tolerance 1e-10 (stress relative to E, force relative to E·h): only
/// round-off of sums of ~25–500 terms of size ≤ |x|/h remains.
#[test]
fn finite_strain_patch_test() {
    let g = [[1.3, 0.2], [-0.1, 0.9]];
    let j = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    let m = material(MaterialModel::NeoHooke);
    let (mu, lambda) = m.lame();
    for (name, shape) in shapes() {
        for model in MODELS {
            let mut solid =
                ElasticSolid::new(shape.as_ref(), &EfgOptions::default(), material(model)).unwrap();
            let h = solid.spacing();
            let x = affine(&solid, g, [2e-4, 1e-4]);
            let mut f = vec![0.0; 2 * solid.len()];
            solid.internal_force(&x, &mut f).unwrap();
            // Analytic Cauchy and first Piola stresses.
            let sigma = analytic_cauchy(model, g, mu, lambda);
            let ginv_t = [[g[1][1] / j, -g[1][0] / j], [-g[0][1] / j, g[0][0] / j]];
            let mut p = [[0.0; 2]; 2]; // P = J σ G⁻ᵀ
            for i in 0..2 {
                for k in 0..2 {
                    p[i][k] = j * (sigma[i][0] * ginv_t[0][k] + sigma[i][1] * ginv_t[1][k]);
                }
            }
            let load = solid.efg().traction_load(|_, n| {
                [
                    p[0][0] * n[0] + p[0][1] * n[1],
                    p[1][0] * n[0] + p[1][1] * n[1],
                ]
            });
            // Reference integrated area Σ_g w_g, taken before the commit (the
            // updated-Lagrangian commit rebuilds the tables on the deformed
            // configuration, boundary included).
            let a0 = solid.efg().integrated_area();
            solid.commit(&x).unwrap();
            let mut stress_err = 0.0f64;
            for s in solid.cauchy_stress() {
                for i in 0..2 {
                    for k in 0..2 {
                        stress_err = stress_err.max((s[i][k] - sigma[i][k]).abs());
                    }
                }
            }
            let force_err = f
                .iter()
                .zip(load.iter())
                .fold(0.0f64, |e, (a, b)| e.max((a - b).abs()));
            let fmax = f.iter().fold(0.0f64, |e, a| e.max(a.abs()));
            println!(
                "{name} {model:?}: stress error {:.2e} E, force error {:.2e} E h (max |f| {:.2e} E h)",
                stress_err / E,
                force_err / (E * h),
                fmax / (E * h)
            );
            assert!(stress_err <= 1e-10 * E, "{name} {model:?}");
            assert!(force_err <= 1e-10 * E * h, "{name} {model:?}");
            assert!(fmax > 1e-3 * E * h, "the boundary carries a real load");
            // Area: Σ_g J w_g = det G · Σ_g w_g (round-off only).
            // Energy and strain: W(G)·Σ_g w_g and max |eig E(G)|, round-off only.
            let (w_exact, strain_exact) = analytic_energy_strain(model, g, mu, lambda);
            let w_rel = (solid.strain_energy() - w_exact * a0).abs() / (w_exact * a0);
            let s_rel = (solid.max_strain() - strain_exact).abs() / strain_exact;
            println!("  energy rel error {w_rel:.1e}, max strain {strain_exact:.4} rel error {s_rel:.1e}");
            assert!(w_rel <= 1e-12 && s_rel <= 1e-12, "{name} {model:?}");
            let v_sum: f64 = solid.particle_areas().iter().sum();
            assert!((v_sum - a0).abs() <= 1e-12 * a0, "Σ V_I = Σ_g w_g");
            let rel = (solid.area() - j * a0).abs() / (j * a0);
            assert!(rel <= 1e-12, "{name} {model:?}: area {rel:e}");
        }
    }
}

/// Analytic energy density W(G) [J/m³] and max |principal Green–Lagrange strain|.
fn analytic_energy_strain(
    model: MaterialModel,
    g: [[f64; 2]; 2],
    mu: f64,
    lambda: f64,
) -> (f64, f64) {
    let j: f64 = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    let c = [
        [
            g[0][0] * g[0][0] + g[1][0] * g[1][0],
            g[0][0] * g[0][1] + g[1][0] * g[1][1],
        ],
        [
            g[0][1] * g[0][0] + g[1][1] * g[1][0],
            g[0][1] * g[0][1] + g[1][1] * g[1][1],
        ],
    ];
    let e = [
        [0.5 * (c[0][0] - 1.0), 0.5 * c[0][1]],
        [0.5 * c[1][0], 0.5 * (c[1][1] - 1.0)],
    ];
    let tr_e = e[0][0] + e[1][1];
    let m = 0.5 * tr_e;
    let r = (0.25 * (e[0][0] - e[1][1]).powi(2) + e[0][1] * e[0][1]).sqrt();
    let strain = (m + r).abs().max((m - r).abs());
    let w = match model {
        MaterialModel::NeoHooke => {
            0.5 * mu * (c[0][0] + c[1][1] - 2.0) - mu * j.ln() + 0.5 * lambda * j.ln().powi(2)
        }
        MaterialModel::Hooke => {
            let ee = e[0][0].powi(2) + 2.0 * e[0][1].powi(2) + e[1][1].powi(2);
            0.5 * lambda * tr_e * tr_e + mu * ee
        }
    };
    (w, strain)
}

fn analytic_cauchy(model: MaterialModel, g: [[f64; 2]; 2], mu: f64, lambda: f64) -> [[f64; 2]; 2] {
    let j = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    let mut s = [[0.0; 2]; 2];
    match model {
        MaterialModel::NeoHooke => {
            for i in 0..2 {
                for k in 0..2 {
                    let b = g[i][0] * g[k][0] + g[i][1] * g[k][1];
                    let id = if i == k { 1.0 } else { 0.0 };
                    s[i][k] = mu / j * (b - id) + lambda * j.ln() / j * id;
                }
            }
        }
        MaterialModel::Hooke => {
            let mut e = [[0.0; 2]; 2];
            for i in 0..2 {
                for k in 0..2 {
                    e[i][k] = 0.5 * (g[0][i] * g[0][k] + g[1][i] * g[1][k])
                        - if i == k { 0.5 } else { 0.0 };
                }
            }
            let tr = e[0][0] + e[1][1];
            let mut sk = [[0.0; 2]; 2];
            for i in 0..2 {
                for k in 0..2 {
                    sk[i][k] = 2.0 * mu * e[i][k] + if i == k { lambda * tr } else { 0.0 };
                }
            }
            for i in 0..2 {
                for k in 0..2 {
                    let mut v = 0.0;
                    for a in 0..2 {
                        for b in 0..2 {
                            v += g[i][a] * sk[a][b] * g[k][b];
                        }
                    }
                    s[i][k] = v / j;
                }
            }
        }
    }
    s
}

/// Bad input is a typed error, not a panic: material out of range, wrong
/// lengths, NaN positions, an inverted configuration (J < 0, a reflection).
#[test]
fn bad_input_is_a_typed_error() {
    let disk = Disk::thesis([0.0, 0.0]);
    let opts = EfgOptions::default();
    for (e, nu) in [(-1.0, 0.3), (f64::NAN, 0.3), (3000.0, 0.5), (3000.0, -1.0)] {
        let m = Material {
            model: MaterialModel::NeoHooke,
            youngs_modulus: e,
            poisson: nu,
        };
        assert!(matches!(
            ElasticSolid::new(&disk, &opts, m),
            Err(SolidError::InvalidMaterial { .. })
        ));
    }
    for model in MODELS {
        let mut solid = ElasticSolid::new(&disk, &opts, material(model)).unwrap();
        let n = solid.len();
        let mut f = vec![0.0; 2 * n];
        assert!(matches!(
            solid.internal_force(&vec![[0.0; 2]; n - 1], &mut f),
            Err(SolidError::Length { .. })
        ));
        let mut x = solid.reference_positions().to_vec();
        x[3][1] = f64::NAN;
        assert!(matches!(
            solid.commit(&x),
            Err(SolidError::NonFinite { particle: 3, .. })
        ));
        let mirrored = affine(&solid, [[-1.0, 0.0], [0.0, 1.0]], [0.0, 0.0]);
        let err = solid.internal_force(&mirrored, &mut f).unwrap_err();
        assert!(matches!(err, SolidError::Inverted { .. }), "{err}");
        let mut trip = Vec::new();
        assert!(solid.tangent(&mirrored, &mut trip).is_err());
        assert!(solid.commit(&mirrored).is_err());
        // The failed commit left the configuration unchanged.
        assert_eq!(solid.positions(), solid.reference_positions());
    }
}

/// Applies x_k = affine(G_k) for k = 1..=steps, committing each.
fn commit_path(solid: &mut ElasticSolid, steps: usize, g_of: impl Fn(f64) -> [[f64; 2]; 2]) {
    for k in 1..=steps {
        let x = affine(solid, g_of(k as f64 / steps as f64), [0.0, 0.0]);
        solid.commit(&x).unwrap();
    }
}

fn max_abs_stress(solid: &ElasticSolid) -> f64 {
    solid
        .cauchy_stress()
        .iter()
        .flatten()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()))
}

/// Updated-Lagrangian Hooke: a full turn in 360 increments of 1° stays
/// stress-free, with the tables rebuilt at every commit (thesis) and with the
/// default threshold (pushed-forward tables); the updated stress is objective
/// (f S fᵀ/J with S − σ_n = C : E(f) = 0 for a rotation f).
///
/// Tolerance: each increment adds round-off ≈ 1e-13 strain (F of sums of
/// |x|/h-sized terms), so after 360 increments ≲ 1e-10·E; a non-objective
/// update (σ += C : sym ∇Δu, no rotation) would give ≈ E·(1 − cos 1°)/2·360
/// ≈ 0.03 E.
#[test]
fn updated_lagrangian_rigid_rotation_in_increments_is_stress_free() {
    for (name, shape) in shapes() {
        for rebuild in [0.0, castfmu_core::bifilm::solid::DEFAULT_REBUILD_STRAIN] {
            let mut solid = ElasticSolid::new(
                shape.as_ref(),
                &EfgOptions::default(),
                material(MaterialModel::Hooke),
            )
            .unwrap();
            solid.set_rebuild_strain(rebuild).unwrap();
            let h = solid.spacing();
            commit_path(&mut solid, 360, |s| {
                rotation(2.0 * std::f64::consts::PI * s)
            });
            let smax = max_abs_stress(&solid);
            let x = solid.positions().to_vec();
            let mut f = vec![0.0; 2 * solid.len()];
            solid.internal_force(&x, &mut f).unwrap();
            let fmax = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            println!(
                "{name} rebuild {rebuild}: {} rebuilds, max|σ| {:.2e} E, max|f| {:.2e} E h, W {:.2e} J/m, strain {:.1e}",
                solid.rebuilds(),
                smax / E,
                fmax / (E * h),
                solid.strain_energy(),
                solid.max_strain(),
            );
            assert!(smax <= 1e-10 * E, "{name}: stress {smax:e}");
            assert!(fmax <= 1e-10 * E * h, "{name}: force {fmax:e}");
            assert!(solid.max_strain() <= 1e-10);
            assert!(solid.strain_energy().abs() <= 1e-20 * E);
            if rebuild == 0.0 {
                assert_eq!(solid.rebuilds(), 360);
            }
        }
    }
}

/// A prestressed body (uniaxial stretch committed first) rotated rigidly by
/// 90° in 90 increments carries the rotated stress R σ₀ Rᵀ (objectivity of
/// the update with stress present: for a rotation step f = R, E(f) = 0 and
/// σ_{n+1} = R σ_n Rᵀ exactly). Tolerance 1e-9 relative: round-off only
/// (≈ 1e-13 per step); a Jaumann-type first-order update would err by
/// O(Δθ²) per step ≈ 1e-4 · 90 ≈ 1e-2.
#[test]
fn updated_lagrangian_stress_rotates_with_the_body() {
    let shape = Square::thesis([5.0e-3, 15.0e-3]);
    let mut solid = ElasticSolid::new(
        &shape,
        &EfgOptions::default(),
        material(MaterialModel::Hooke),
    )
    .unwrap();
    let stretch = [[1.02, 0.0], [0.0, 1.0]];
    commit_path(&mut solid, 1, |_| stretch);
    let s0 = solid.cauchy_stress()[0];
    assert!(s0[0][0] > 10.0, "stressed: σxx = {}", s0[0][0]);
    commit_path(&mut solid, 90, |s| {
        let r = rotation(0.5 * std::f64::consts::PI * s);
        [
            [r[0][0] * stretch[0][0], r[0][1]],
            [r[1][0] * stretch[0][0], r[1][1]],
        ]
    });
    // R(90°) σ₀ Rᵀ swaps xx and yy and negates xy.
    let expected = [[s0[1][1], -s0[0][1]], [-s0[1][0], s0[0][0]]];
    let mut err = 0.0f64;
    for s in solid.cauchy_stress() {
        for i in 0..2 {
            for k in 0..2 {
                err = err.max((s[i][k] - expected[i][k]).abs());
            }
        }
    }
    println!(
        "rotated prestress error {:.2e} of |σ₀| = {:.3} Pa",
        err / s0[0][0],
        s0[0][0]
    );
    assert!(err <= 1e-9 * s0[0][0]);
}

/// Small-strain limit: at the reference configuration the tangent of the
/// updated-Lagrangian Hooke solid equals the linear EFG stiffness
/// K = Σ_g B̃ᵀ D B w_g of efg.rs (round-off: 1e-12 of max|K|), and
/// f_int(X + u) = K u for a displacement of 1e-7 h (rel 1e-6: the geometric
/// nonlinearity is O(|∇u|) ≈ 1e-7 relative).
#[test]
fn small_strain_limit_is_linear_hooke() {
    use castfmu_core::bifilm::efg::{EfgSolid, Hooke};
    for (name, shape) in shapes() {
        for model in MODELS {
            let opts = EfgOptions::default();
            let mut solid = ElasticSolid::new(shape.as_ref(), &opts, material(model)).unwrap();
            let lin = EfgSolid::new(shape.as_ref(), &opts).unwrap();
            let k_lin = lin.stiffness(&Hooke {
                youngs_modulus: E,
                poisson: NU,
            });
            let n = 2 * solid.len();
            let mut trip = Vec::new();
            let x0 = solid.reference_positions().to_vec();
            solid.tangent(&x0, &mut trip).unwrap();
            let k = dense(n, &trip);
            let kmax = k_lin.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let mut kerr = 0.0f64;
            for r in 0..n {
                for c in 0..n {
                    kerr = kerr.max((k[r][c] - k_lin[(r, c)]).abs());
                }
            }
            let h = solid.spacing();
            let mut rnd = noise(3);
            let u: Vec<f64> = (0..n).map(|_| 1e-7 * h * rnd()).collect();
            let x: Vec<[f64; 2]> = x0
                .iter()
                .enumerate()
                .map(|(i, p)| [p[0] + u[2 * i], p[1] + u[2 * i + 1]])
                .collect();
            let mut f = vec![0.0; n];
            solid.internal_force(&x, &mut f).unwrap();
            let ku = &k_lin * nalgebra::DVector::from_vec(u);
            let fmax = ku.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let ferr = f
                .iter()
                .zip(ku.iter())
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            println!(
                "{name} {model:?}: max|K − K_lin| {:.1e} max|K|, max|f − K u| {:.1e} max|K u|",
                kerr / kmax,
                ferr / fmax
            );
            assert!(kerr <= 1e-12 * kmax, "{name} {model:?}");
            assert!(ferr <= 1e-6 * fmax, "{name} {model:?}");
        }
    }
}

/// Plane-strain uniaxial stretch λ (x = diag(λ, 1) X) in N increments
/// against the analytic hypoelastic answer of the Truesdell rate that the
/// update integrates (module doc): with d = diag(λ̇/λ, 0),
///   dσxx/d ln λ = D11 + σxx  ⇒  σxx = D11 (λ − 1),
///   dσyy/d ln λ = D12 − σyy  ⇒  σyy = D12 (1 − 1/λ)
/// (D11 = λ_L + 2μ, D12 = λ_L). The incremental update is first-order
/// accurate in the increment: the error must be ≤ 1 % at N = 100 for λ = 1.5
/// and halve (ratio 2 ± 0.2) from N = 50 to N = 100 (in a coupled run the
/// strain per step is ≲ 1e-3, so the error is ≲ 1e-3 relative). Spatially the
/// deformation is affine, so every Gauss point carries the same stress
/// (patch test, 1e-10 relative).
#[test]
fn updated_lagrangian_uniaxial_stretch_matches_truesdell_hypoelasticity() {
    let shape = Square::thesis([5.0e-3, 15.0e-3]);
    let lam = 1.5;
    let (mu, lame) = material(MaterialModel::Hooke).lame();
    let (d11, d12) = (lame + 2.0 * mu, lame);
    let exact = [d11 * (lam - 1.0), d12 * (1.0 - 1.0 / lam)];
    let mut errors = Vec::new();
    for steps in [50, 100] {
        let mut solid = ElasticSolid::new(
            &shape,
            &EfgOptions::default(),
            material(MaterialModel::Hooke),
        )
        .unwrap();
        commit_path(&mut solid, steps, |s| {
            [[1.0 + (lam - 1.0) * s, 0.0], [0.0, 1.0]]
        });
        let stresses = solid.cauchy_stress();
        let s = stresses[0];
        let spread = stresses.iter().fold(0.0f64, |m, t| {
            m.max((t[0][0] - s[0][0]).abs())
                .max((t[1][1] - s[1][1]).abs())
                .max(t[0][1].abs())
        });
        let err = ((s[0][0] - exact[0]) / exact[0])
            .abs()
            .max(((s[1][1] - exact[1]) / exact[1]).abs());
        println!(
            "N = {steps}: σxx {:.4} (exact {:.4}), σyy {:.4} (exact {:.4}) Pa, rel error {err:.2e}, spread {:.1e}, {} rebuilds",
            s[0][0], exact[0], s[1][1], exact[1], spread / exact[0], solid.rebuilds()
        );
        assert!(spread <= 1e-10 * exact[0]);
        errors.push(err);
    }
    // First order: error ≈ 0.63/N for λ = 1.5 (measured), so ≤ 1 % at N = 100.
    assert!(errors[1] <= 1e-2, "N = 100 error {}", errors[1]);
    let ratio = errors[0] / errors[1];
    assert!(
        (1.8..=2.2).contains(&ratio),
        "first-order convergence: ratio {ratio}"
    );
}

/// Updated-Lagrangian patch test on the deformed configuration: after an
/// affine path (stretch, shear, compression) in 20 increments with table
/// rebuilds, the stress is uniform and, with the tables rebuilt on the
/// current configuration (VCI on the moved boundary), the internal force at
/// the committed positions equals the current traction ∮ φ_I σ n da:
/// interior particles force-free. Tolerance 1e-10 (round-off; the moved
/// boundary quadrature and Gauss weights are exact for an affine motion).
#[test]
fn updated_lagrangian_patch_test_on_the_current_configuration() {
    let target = [[1.3, 0.2], [-0.1, 0.9]];
    for (name, shape) in shapes() {
        let mut solid = ElasticSolid::new(
            shape.as_ref(),
            &EfgOptions::default(),
            material(MaterialModel::Hooke),
        )
        .unwrap();
        let h = solid.spacing();
        let a0 = solid.efg().integrated_area();
        commit_path(&mut solid, 20, |s| {
            [[1.0 + 0.3 * s, 0.2 * s], [-0.1 * s, 1.0 - 0.1 * s]]
        });
        solid.rebuild_tables().unwrap();
        let stresses = solid.cauchy_stress();
        let s = stresses[0];
        let spread = stresses
            .iter()
            .flatten()
            .flatten()
            .zip(s.iter().flatten().cycle())
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let x = solid.positions().to_vec();
        let mut f = vec![0.0; 2 * solid.len()];
        solid.internal_force(&x, &mut f).unwrap();
        let load = solid.efg().traction_load(|_, n| {
            [
                s[0][0] * n[0] + s[0][1] * n[1],
                s[1][0] * n[0] + s[1][1] * n[1],
            ]
        });
        let err = f
            .iter()
            .zip(load.iter())
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let fmax = f.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let j = target[0][0] * target[1][1] - target[0][1] * target[1][0];
        let area_err = (solid.area() - j * a0).abs() / (j * a0);
        let current_area_err = (solid.efg().integrated_area() - j * a0).abs() / (j * a0);
        println!(
            "{name}: {} rebuilds, stress spread {:.1e} E, force error {:.1e} E h (max |f| {:.2e} E h), area errors {area_err:.1e} {current_area_err:.1e}",
            solid.rebuilds(),
            spread / E,
            err / (E * h),
            fmax / (E * h)
        );
        assert!(solid.rebuilds() >= 5);
        assert!(spread <= 1e-10 * E);
        assert!(err <= 1e-10 * E * h, "{name}");
        assert!(fmax > 1e-3 * E * h);
        assert!(area_err <= 1e-12 && current_area_err <= 1e-12);
    }
}

/// The tangent of the updated-Lagrangian solid after committed increments
/// (prestress, pushed-forward and rebuilt tables) is still the exact
/// derivative of f_int, and, with plain Gauss integration (test = trial
/// gradients), f_int is the exact gradient of trial_strain_energy (both by
/// central differences; tolerances as in
/// tangent_equals_central_difference_of_internal_force, δ = 1e-6 h). With VCI
/// f_int differs from ∂W/∂x by Σ_g P ξ_I w_g (Petrov–Galerkin), measured and
/// printed, not asserted.
#[test]
fn updated_lagrangian_tangent_and_energy_are_consistent_after_increments() {
    use castfmu_core::bifilm::efg::Integration;
    for (name, shape) in shapes() {
        for (model, integration) in [
            (MaterialModel::NeoHooke, Integration::Gauss),
            (MaterialModel::Hooke, Integration::Gauss),
            (
                MaterialModel::NeoHooke,
                Integration::VariationallyConsistent,
            ),
            (MaterialModel::Hooke, Integration::VariationallyConsistent),
        ] {
            let opts = EfgOptions {
                integration,
                ..EfgOptions::default()
            };
            let mut solid = ElasticSolid::new(shape.as_ref(), &opts, material(model)).unwrap();
            commit_path(&mut solid, 4, |s| {
                [[1.0 + 0.2 * s, 0.1 * s], [0.0, 1.0 - 0.05 * s]]
            });
            let h = solid.spacing();
            let n = 2 * solid.len();
            let mut rnd = noise(11);
            let mut x = affine(&solid, [[1.3, 0.1], [0.05, 0.9]], [0.0, 0.0]);
            for p in x.iter_mut() {
                p[0] += 0.05 * h * rnd();
                p[1] += 0.05 * h * rnd();
            }
            let mut trip = Vec::new();
            solid.tangent(&x, &mut trip).unwrap();
            let k = dense(n, &trip);
            let kmax = k.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            let mut f = vec![0.0; n];
            solid.internal_force(&x, &mut f).unwrap();
            let fscale = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let delta = 1e-6 * h;
            let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
            let (mut kerr, mut ferr) = (0.0f64, 0.0f64);
            for col in 0..n {
                let mut xp = x.clone();
                xp[col / 2][col % 2] += delta;
                solid.internal_force(&xp, &mut fp).unwrap();
                let wp = solid.trial_strain_energy(&xp).unwrap();
                xp[col / 2][col % 2] -= 2.0 * delta;
                solid.internal_force(&xp, &mut fm).unwrap();
                let wm = solid.trial_strain_energy(&xp).unwrap();
                for row in 0..n {
                    kerr = kerr.max(((fp[row] - fm[row]) / (2.0 * delta) - k[row][col]).abs());
                }
                ferr = ferr.max(((wp - wm) / (2.0 * delta) - f[col]).abs());
            }
            println!(
                "{name} {model:?} {integration:?}: {} rebuilds, max|K − FD| {:.1e} max|K|, max|f − dW/dx| {:.1e} max|f|",
                solid.rebuilds(),
                kerr / kmax,
                ferr / fscale
            );
            assert!(kerr <= 1e-6 * kmax, "{name} {model:?}");
            // Energy differences lose digits: W ≈ 1e-3 J/m, δ-differences
            // ≈ |f|δ ≈ 1e-6 of W, so round-off ≈ 1e-16/1e-6 = 1e-10 of |f|…
            // scaled by W/(|f| h) ≈ 10: 1e-6 still bounds it by far.
            if integration == Integration::Gauss {
                assert!(ferr <= 1e-6 * fscale, "{name} {model:?}");
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Dynamics of the free solid (no fluid): lumped mass m_I = ρ V_I, velocity
// Verlet (symplectic, explicit with a diagonal mass).

const RHO: f64 = 12000.0; // kg/m³, thesis disk (Table 3.1)

/// A free run: positions after each step are committed; `observe(t, solid,
/// velocities)` is called after every step.
fn verlet(
    solid: &mut ElasticSolid,
    x0: Vec<[f64; 2]>,
    dt: f64,
    steps: usize,
    mut observe: impl FnMut(f64, &ElasticSolid, &[[f64; 2]]),
) {
    let n = solid.len();
    let m: Vec<f64> = solid.particle_areas().iter().map(|v| RHO * v).collect();
    let mut x = x0;
    solid.commit(&x).unwrap();
    let mut v = vec![[0.0; 2]; n];
    let mut f = vec![0.0; 2 * n];
    solid.internal_force(&x, &mut f).unwrap();
    observe(0.0, solid, &v);
    for step in 1..=steps {
        for i in 0..n {
            for c in 0..2 {
                v[i][c] -= 0.5 * dt * f[2 * i + c] / m[i];
                x[i][c] += dt * v[i][c];
            }
        }
        solid.commit(&x).unwrap();
        solid.internal_force(&x, &mut f).unwrap();
        for i in 0..n {
            for c in 0..2 {
                v[i][c] -= 0.5 * dt * f[2 * i + c] / m[i];
            }
        }
        observe(step as f64 * dt, solid, &v);
    }
}

fn kinetic_energy(solid: &ElasticSolid, v: &[[f64; 2]]) -> f64 {
    solid
        .particle_areas()
        .iter()
        .zip(v)
        .map(|(a, w)| 0.5 * RHO * a * (w[0] * w[0] + w[1] * w[1]))
        .sum()
}

/// Longitudinal wave speed c = √((λ + 2μ)/ρ) [m/s].
fn wave_speed() -> f64 {
    let (mu, lambda) = material(MaterialModel::Hooke).lame();
    ((lambda + 2.0 * mu) / RHO).sqrt()
}

/// Fundamental period of the free disk, two ways: (i) the generalised
/// eigenproblem K φ = ω² M φ of the linear EFG stiffness (efg.rs, plain
/// Gauss integration so K is symmetric) and the lumped mass, taking the
/// non-rigid mode the initial shape excites most (the elliptical n = 2 mode,
/// u = a(x, −y) near the centre); (ii) the dynamic run of the large-
/// deformation solid at a tiny amplitude (a = 1e-6), period from the zero
/// crossings of that mode's coordinate q(t) = φᵀ M (x − X). Must agree within
/// 2 % (brief); expected far better: at a = 1e-6 the nonlinearity is 1e-6
/// and the Verlet period error is (ωΔt)²/24 ≈ 1e-5.
///
/// At a finite amplitude (a = 0.05) the period shift is printed, and the
/// total energy of the neo-Hookean and the updated-Lagrangian Hooke runs
/// is checked in the energy test below.
#[test]
fn free_disk_fundamental_period_matches_the_eigenproblem() {
    use castfmu_core::bifilm::efg::{EfgSolid, Hooke, Integration};
    use nalgebra::{DMatrix, SymmetricEigen};
    let disk = Disk::thesis([5.0e-3, 15.0e-3]);
    let opts = EfgOptions {
        integration: Integration::Gauss,
        ..EfgOptions::default()
    };
    let lin = EfgSolid::new(&disk, &opts).unwrap();
    let k = lin.stiffness(&Hooke {
        youngs_modulus: E,
        poisson: NU,
    });
    let mass = lin.lumped_mass(RHO);
    let n = 2 * lin.len();
    let s: Vec<f64> = (0..n).map(|d| 1.0 / mass[d / 2].sqrt()).collect();
    let a = DMatrix::from_fn(n, n, |r, c| s[r] * k[(r, c)] * s[c]);
    let eig = SymmetricEigen::new(0.5 * (&a + a.transpose()));
    // Initial displacement u0 = a (x − xc, −(y − yc)) in M^{1/2} coordinates.
    let xc = centroid(&lin.particles);
    let y0: Vec<f64> = (0..n)
        .map(|d| {
            let p = lin.particles[d / 2];
            let u = if d % 2 == 0 {
                p[0] - xc[0]
            } else {
                -(p[1] - xc[1])
            };
            u / s[d]
        })
        .collect();
    let omega2_max = eig.eigenvalues.iter().fold(0.0f64, |m, v| m.max(*v));
    let (mut best, mut best_c) = (0, 0.0f64);
    let mut lowest = f64::INFINITY;
    for j in 0..n {
        let w2 = eig.eigenvalues[j];
        if w2 < 1e-8 * omega2_max {
            continue; // rigid modes
        }
        lowest = lowest.min(w2);
        let c: f64 = (0..n).map(|d| eig.eigenvectors[(d, j)] * y0[d]).sum();
        if c.abs() > best_c.abs() {
            (best, best_c) = (j, c);
        }
    }
    let omega = eig.eigenvalues[best].sqrt();
    let period_eig = 2.0 * std::f64::consts::PI / omega;
    let y_norm: f64 = y0.iter().map(|v| v * v).sum::<f64>().sqrt();
    println!(
        "eigen: excited mode ω = {omega:.2} rad/s, T = {:.4} ms (lowest non-rigid ω = {:.2}), \
         share of the initial shape {:.3}, highest ω = {:.0} rad/s",
        period_eig * 1e3,
        lowest.sqrt(),
        best_c.abs() / y_norm,
        omega2_max.sqrt()
    );
    // Angular content of the lowest and the excited mode: radial displacement
    // of the outer ring, Fourier amplitudes n = 0..4.
    for (label, j) in [
        (
            "lowest",
            (0..n)
                .filter(|&j| eig.eigenvalues[j] >= 1e-8 * omega2_max)
                .min_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]))
                .unwrap(),
        ),
        ("excited", best),
    ] {
        let r_out = 0.5 * disk.diameter;
        let mut amp = [0.0f64; 5];
        let mut amp_s = [0.0f64; 5];
        for (i, p) in lin.particles.iter().enumerate() {
            let (dx, dy) = (p[0] - xc[0], p[1] - xc[1]);
            if ((dx * dx + dy * dy).sqrt() - r_out).abs() > 1e-3 * lin.spacing {
                continue;
            }
            let th = dy.atan2(dx);
            let ur = eig.eigenvectors[(2 * i, j)] * s[2 * i] * th.cos()
                + eig.eigenvectors[(2 * i + 1, j)] * s[2 * i + 1] * th.sin();
            for (m, a) in amp.iter_mut().enumerate() {
                *a += ur * (m as f64 * th).cos();
            }
            for (m, a) in amp_s.iter_mut().enumerate() {
                *a += ur * (m as f64 * th).sin();
            }
        }
        println!(
            "{label} mode ω = {:.1}: outer-ring u_r cos(nθ) content n=0..4: {:?}, sin(nθ): {:?}",
            eig.eigenvalues[j].sqrt(),
            amp.map(|v| format!("{v:.2e}")),
            amp_s.map(|v| format!("{v:.2e}"))
        );
    }
    // Where the lowest non-rigid mode lives (printed): per particle ring, the
    // largest radial and tangential displacement (found: concentrated on
    // ring 2, a discretisation mode of the ring layout the smooth initial
    // shape hardly excites).
    {
        let j = (0..n)
            .filter(|&j| eig.eigenvalues[j] >= 1e-8 * omega2_max)
            .min_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]))
            .unwrap();
        let mut rings = [(0.0f64, 0.0f64, 0usize); 8];
        for (i, p) in lin.particles.iter().enumerate() {
            let (dx, dy) = (p[0] - xc[0], p[1] - xc[1]);
            let r = (dx * dx + dy * dy).sqrt();
            let k = (r / lin.spacing + 0.5) as usize;
            let th = dy.atan2(dx);
            let ux = eig.eigenvectors[(2 * i, j)] * s[2 * i];
            let uy = eig.eigenvectors[(2 * i + 1, j)] * s[2 * i + 1];
            let ur = ux * th.cos() + uy * th.sin();
            let ut = -ux * th.sin() + uy * th.cos();
            rings[k].0 = rings[k].0.max(ur.abs());
            rings[k].1 = rings[k].1.max(ut.abs());
            rings[k].2 += 1;
        }
        println!(
            "lowest mode per ring (max|u_r|, max|u_t|, count): {:?}",
            rings
                .iter()
                .map(|r| format!("{:.2e} {:.2e} {}", r.0, r.1, r.2))
                .collect::<Vec<_>>()
        );
    }
    // Mode shape φ in physical coordinates, for q(t) = φᵀ M u.
    let phi: Vec<f64> = (0..n).map(|d| eig.eigenvectors[(d, best)] * s[d]).collect();
    let h = lin.spacing;
    let dt = 0.2 * h / wave_speed();
    for (model, amp) in [
        (MaterialModel::NeoHooke, 1e-6),
        (MaterialModel::Hooke, 1e-6),
        (MaterialModel::NeoHooke, 0.05),
        (MaterialModel::Hooke, 0.05),
    ] {
        let mut solid = ElasticSolid::new(&disk, &opts, material(model)).unwrap();
        let x0 = affine(&solid, [[1.0 + amp, 0.0], [0.0, 1.0 - amp]], [0.0, 0.0]);
        let steps = (3.2 * period_eig / dt).ceil() as usize;
        let mut q = Vec::with_capacity(steps + 1);
        let reference = solid.reference_positions().to_vec();
        verlet(&mut solid, x0, dt, steps, |t, s, _| {
            let qq: f64 = s
                .positions()
                .iter()
                .zip(&reference)
                .enumerate()
                .map(|(i, (x, r))| {
                    mass[i] * (phi[2 * i] * (x[0] - r[0]) + phi[2 * i + 1] * (x[1] - r[1]))
                })
                .sum();
            q.push((t, qq));
        });
        // Zero crossings by linear interpolation; period = 2 × mean spacing.
        let mut crossings = Vec::new();
        for w in q.windows(2) {
            let ((t0, q0), (t1, q1)) = (w[0], w[1]);
            if q0 * q1 < 0.0 {
                crossings.push(t0 + (t1 - t0) * q0 / (q0 - q1));
            }
        }
        assert!(
            crossings.len() >= 5,
            "{model:?}: {} crossings",
            crossings.len()
        );
        let period =
            2.0 * (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
        let rel = (period - period_eig) / period_eig;
        println!(
            "{model:?} a = {amp}: dynamic T = {:.4} ms ({} steps of {:.2e} s, {} crossings), \
             relative to the eigenperiod {rel:+.2e}, {} rebuilds",
            period * 1e3,
            steps,
            dt,
            crossings.len(),
            solid.rebuilds()
        );
        if amp < 1e-3 {
            assert!(rel.abs() <= 0.02, "{model:?}: period {rel:e}");
        }
    }
}

/// Total energy (kinetic + strain) of the free disk released from a 5 %
/// stretched shape over 3 and 12 fundamental periods with velocity Verlet at
/// Δt = 0.2 h/c: Verlet conserves a shadow energy, so the error is bounded
/// (no drift) and O(Δt²); asserted ≤ 2e-3 of the initial energy with plain
/// Gauss integration (forces exactly conservative) for both laws (measured
/// 1.2e-3: (ωΔt)²/8 of the excited mode is 1.5e-4, the rest comes from the
/// higher modes the finite stretch couples in), and
/// the error shrinks ≈ 4× when Δt halves (second order, ratio within 3–5).
/// and stays there over 12 periods (no drift; ≤ 5e-3 for the
/// updated-Lagrangian solid, whose table rebuilds change the discretisation).
/// With VCI the force is not exactly conservative (module doc): the
/// change is printed, not asserted (measured: the energy grows by ≈ 0.5 %
/// per period for neo-Hooke, ≈ 5 % over 12 periods — the undamped solid
/// alone should be run with plain Gauss integration).
#[test]
fn free_disk_conserves_energy_with_verlet() {
    use castfmu_core::bifilm::efg::Integration;
    let disk = Disk::thesis([5.0e-3, 15.0e-3]);
    let period = 0.0113; // s, ≈ the eigenperiod printed by the test above
    for integration in [Integration::Gauss, Integration::VariationallyConsistent] {
        for model in MODELS {
            let opts = EfgOptions {
                integration,
                ..EfgOptions::default()
            };
            let (mut errs, mut long_worst) = (Vec::new(), 0.0);
            // The Δt/2 run only serves the order check (Gauss).
            let runs: &[(f64, f64)] = if integration == Integration::Gauss {
                &[(1.0, 12.0), (0.5, 3.0)]
            } else {
                &[(1.0, 12.0)]
            };
            for &(refine, periods) in runs {
                let mut solid = ElasticSolid::new(&disk, &opts, material(model)).unwrap();
                let h = solid.spacing();
                let dt = refine * 0.2 * h / wave_speed();
                let steps = (periods * period / dt).ceil() as usize;
                let x0 = affine(&solid, [[1.05, 0.0], [0.0, 0.95]], [0.0, 0.0]);
                let mut e0 = None;
                let (mut worst3, mut worst, mut last, mut kmax) = (0.0f64, 0.0f64, 0.0, 0.0f64);
                verlet(&mut solid, x0, dt, steps, |t, s, v| {
                    let ke = kinetic_energy(s, v);
                    let e = ke + s.strain_energy();
                    let e0 = *e0.get_or_insert(e);
                    worst = worst.max((e - e0).abs() / e0);
                    if t <= 3.0 * period {
                        worst3 = worst;
                    }
                    last = (e - e0) / e0;
                    kmax = kmax.max(ke / e0);
                });
                println!(
                    "{integration:?} {model:?} Δt = {dt:.2e} s × {steps} ({periods} periods): max |ΔE|/E0 \
                     {worst3:.2e} over 3 periods, {worst:.2e} over the run, final {last:+.2e}, \
                     max KE/E0 = {kmax:.2}, {} rebuilds",
                    solid.rebuilds()
                );
                assert!(kmax > 0.5, "the disk oscillates");
                errs.push(worst3);
                if periods > 3.0 {
                    long_worst = worst;
                }
            }
            if integration == Integration::Gauss {
                assert!(errs[0] <= 2e-3, "{model:?}: {}", errs[0]);
                let ratio = errs[0] / errs[1];
                assert!((3.0..=5.0).contains(&ratio), "{model:?}: ratio {ratio}");
                // No drift: over 12 periods the error stays at its 3-period
                // bound for neo-Hooke. The updated-Lagrangian solid switches
                // discretisation at each table rebuild (new MLS functions and
                // quadrature on the moved points), which costs energy at the
                // 1e-3 level: measured 1.4e-3 without rebuilds, 3.4e-3 with
                // 10 or with 1399 rebuilds (not growing with their number),
                // hence 5e-3.
                let bound = if model == MaterialModel::Hooke {
                    5e-3
                } else {
                    2e-3
                };
                assert!(long_worst <= bound, "{model:?}: 12 periods {long_worst}");
            }
        }
    }
}

/// Repeated evaluations are bit-identical (no hidden state in the scratch),
/// and the cost of one internal_force and one tangent is printed for the
/// thesis disk and square (release, --nocapture; not asserted).
#[test]
fn evaluations_are_deterministic_and_cost_is_reported() {
    for (name, shape) in shapes() {
        for model in MODELS {
            let mut solid =
                ElasticSolid::new(shape.as_ref(), &EfgOptions::default(), material(model)).unwrap();
            let x = affine(&solid, [[1.1, 0.05], [0.0, 0.95]], [0.0, 0.0]);
            let n = 2 * solid.len();
            let (mut f1, mut f2) = (vec![0.0; n], vec![0.0; n]);
            let (mut k1, mut k2) = (Vec::new(), Vec::new());
            solid.internal_force(&x, &mut f1).unwrap();
            solid.tangent(&x, &mut k1).unwrap();
            // Minimum over repetitions: the machine is shared, the minimum is
            // the least disturbed figure.
            let reps = 30;
            let (mut t_force, mut t_tangent) = (f64::INFINITY, f64::INFINITY);
            for _ in 0..reps {
                let t0 = std::time::Instant::now();
                solid.internal_force(&x, &mut f2).unwrap();
                assert_eq!(f1, f2);
                t_force = t_force.min(t0.elapsed().as_secs_f64());
                k2.clear();
                let t0 = std::time::Instant::now();
                solid.tangent(&x, &mut k2).unwrap();
                t_tangent = t_tangent.min(t0.elapsed().as_secs_f64());
                assert_eq!(k1, k2);
            }
            let t0 = std::time::Instant::now();
            solid.commit(&x).unwrap();
            let t_commit = t0.elapsed().as_secs_f64();
            let mut t_rebuild = f64::INFINITY;
            for _ in 0..5 {
                let t0 = std::time::Instant::now();
                solid.rebuild_tables().unwrap();
                t_rebuild = t_rebuild.min(t0.elapsed().as_secs_f64());
            }
            // The tangent after a rebuild (pattern rebuilt lazily) is still
            // the one at the same configuration up to the new tables.
            k2.clear();
            solid.tangent(&x, &mut k2).unwrap();
            assert!(!k2.is_empty());
            println!(
                "{name} {model:?}: {} particles, {} Gauss points, internal_force {:.3} ms, \
                 tangent {:.3} ms (min of 30) ({} triplets), commit {:.3} ms, table rebuild {:.3} ms",
                solid.len(),
                solid.gauss_count(),
                t_force * 1e3,
                t_tangent * 1e3,
                k1.len(),
                t_commit * 1e3,
                t_rebuild * 1e3
            );
            assert_eq!(f1, f2);
        }
    }
}

/// state()/restore() through JSON: a fresh solid of the same shape restored
/// from the state of one that went through increments (with table rebuilds
/// for the updated-Lagrangian Hooke solid) gives bit-identical internal
/// force, tangent, energy and stress, and stays identical over further
/// commits. A state of another solid is a typed error and leaves the
/// solid unchanged.
#[test]
fn state_restore_is_bit_identical() {
    use castfmu_core::bifilm::solid::SolidState;
    let disk = Disk::thesis([5.0e-3, 15.0e-3]);
    let opts = EfgOptions::default();
    for model in MODELS {
        let mut a = ElasticSolid::new(&disk, &opts, material(model)).unwrap();
        commit_path(&mut a, 8, |s| {
            [[1.0 + 0.3 * s, 0.1 * s], [0.0, 1.0 - 0.1 * s]]
        });
        if model == MaterialModel::Hooke {
            assert!(a.rebuilds() >= 2, "rebuilds {}", a.rebuilds());
        }
        let json = serde_json::to_string(&a.state()).unwrap();
        let state: SolidState = serde_json::from_str(&json).unwrap();
        let mut b = ElasticSolid::new(&disk, &opts, material(model)).unwrap();
        b.restore(&state).unwrap();
        let mut rnd = noise(5);
        let h = a.spacing();
        let x: Vec<[f64; 2]> = a
            .positions()
            .iter()
            .map(|p| [p[0] + 0.02 * h * rnd(), p[1] + 0.02 * h * rnd()])
            .collect();
        let n = 2 * a.len();
        let compare = |a: &mut ElasticSolid, b: &mut ElasticSolid, x: &[[f64; 2]]| {
            let (mut fa, mut fb) = (vec![0.0; n], vec![0.0; n]);
            a.internal_force(x, &mut fa).unwrap();
            b.internal_force(x, &mut fb).unwrap();
            assert_eq!(fa, fb, "{model:?}: internal force");
            let (mut ka, mut kb) = (Vec::new(), Vec::new());
            a.tangent(x, &mut ka).unwrap();
            b.tangent(x, &mut kb).unwrap();
            assert_eq!(ka, kb, "{model:?}: tangent");
            assert_eq!(a.strain_energy().to_bits(), b.strain_energy().to_bits());
            assert_eq!(a.cauchy_stress(), b.cauchy_stress());
            assert_eq!(a.area().to_bits(), b.area().to_bits());
        };
        compare(&mut a, &mut b, &x);
        for k in 0..5 {
            let y = affine(&a, [[1.3 + 0.05 * k as f64, 0.1], [0.0, 0.9]], [0.0, 0.0]);
            a.commit(&y).unwrap();
            b.commit(&y).unwrap();
        }
        compare(&mut a, &mut b, &x);
        assert_eq!(a.state(), b.state());
        println!(
            "{model:?}: state JSON {} kB, {} rebuilds",
            json.len() / 1000,
            a.rebuilds()
        );
        // Another solid's state: typed error, solid unchanged.
        let square = Square::thesis([5.0e-3, 15.0e-3]);
        let mut c = ElasticSolid::new(&square, &opts, material(model)).unwrap();
        let before = c.state();
        assert!(matches!(
            c.restore(&state),
            Err(SolidError::Length { .. }) | Err(SolidError::StateMismatch { .. })
        ));
        assert_eq!(c.state(), before);
        let other = ElasticSolid::new(
            &disk,
            &opts,
            material(MODELS[(model == MaterialModel::NeoHooke) as usize]),
        )
        .unwrap();
        assert!(matches!(
            b.restore(&other.state()),
            Err(SolidError::StateMismatch { .. })
        ));
    }
}

/// Lumped-mass spectrum of the free thesis disk (K φ = ω² M φ, plain Gauss,
/// M = ρ V_I on the particle dofs) for the supports d_max = 2.0 and 2.5.
/// The elliptical n = 2 mode (the one a stretch excites) is a physical
/// mode: its frequency must not depend on the support (within 2 %). With
/// d_max = 2.0 it is the lowest non-rigid mode; with larger supports the
/// MLS smoothing leaves particle patterns with almost no strain but full
/// lumped mass (u^h ≈ 0 while u_I ≠ 0: MLS does not interpolate), i.e.
/// spurious soft modes below it — their count is printed (measured: 56
/// below 710 rad/s at d_max = 2.5, lowest 258 rad/s; at 3.0 the lowest
/// is 39 rad/s), with the consistent/lumped kinetic-energy ratio of the
/// lowest one as the evidence of u^h ≈ 0. A coupled run that uses the lumped mass should keep
/// d_max ≈ 2 or damp them.
#[test]
fn lumped_mass_spectrum_and_support_size() {
    use castfmu_core::bifilm::efg::{EfgSolid, Hooke, Integration};
    use nalgebra::{DMatrix, SymmetricEigen};
    let disk = Disk::thesis([5.0e-3, 15.0e-3]);
    let mut elliptic = Vec::new();
    for d_max in [2.0, 2.5] {
        let opts = EfgOptions {
            integration: Integration::Gauss,
            d_max,
            ..EfgOptions::default()
        };
        let lin = EfgSolid::new(&disk, &opts).unwrap();
        let k = lin.stiffness(&Hooke {
            youngs_modulus: E,
            poisson: NU,
        });
        let mass = lin.lumped_mass(RHO);
        let n = 2 * lin.len();
        let s: Vec<f64> = (0..n).map(|d| 1.0 / mass[d / 2].sqrt()).collect();
        let a = DMatrix::from_fn(n, n, |r, c| s[r] * k[(r, c)] * s[c]);
        let eig = SymmetricEigen::new(0.5 * (&a + a.transpose()));
        let xc = centroid(&lin.particles);
        // u0 = (x − xc, −(y − yc)) in M^{1/2} coordinates; the mode with the
        // largest share of it is the elliptical one.
        let y0: Vec<f64> = (0..n)
            .map(|d| {
                let p = lin.particles[d / 2];
                let u = if d % 2 == 0 {
                    p[0] - xc[0]
                } else {
                    -(p[1] - xc[1])
                };
                u / s[d]
            })
            .collect();
        let w2max = eig.eigenvalues.iter().fold(0.0f64, |m, v| m.max(*v));
        let (mut best, mut best_c) = (0, 0.0f64);
        for j in 0..n {
            let c: f64 = (0..n).map(|d| eig.eigenvectors[(d, j)] * y0[d]).sum();
            if eig.eigenvalues[j] > 1e-8 * w2max && c.abs() > best_c {
                (best, best_c) = (j, c.abs());
            }
        }
        let w_ell = eig.eigenvalues[best].sqrt();
        let below: Vec<f64> = eig
            .eigenvalues
            .iter()
            .filter(|&&v| v > 1e-8 * w2max && v.sqrt() < 0.99 * w_ell)
            .map(|v| v.sqrt())
            .collect();
        let lowest = below.iter().fold(w_ell, |m, v| m.min(*v));
        // Consistent / lumped kinetic energy of the lowest non-rigid mode:
        // ≪ 1 means u^h = Σ φ_I u_I nearly vanishes while the u_I do not.
        let j_low = (0..n)
            .filter(|&j| eig.eigenvalues[j] > 1e-8 * w2max)
            .min_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]))
            .unwrap();
        let mc = lin.consistent_mass(RHO);
        let u: Vec<f64> = (0..n)
            .map(|d| eig.eigenvectors[(d, j_low)] * s[d])
            .collect();
        let (mut consistent, mut lumped) = (0.0, 0.0);
        for i in 0..n / 2 {
            lumped += mass[i] * (u[2 * i].powi(2) + u[2 * i + 1].powi(2));
            for j in 0..n / 2 {
                consistent += mc[(i, j)] * (u[2 * i] * u[2 * j] + u[2 * i + 1] * u[2 * j + 1]);
            }
        }
        println!(
            "d_max {d_max}: elliptical mode ω = {w_ell:.1} rad/s, {} non-rigid modes below it \
             (lowest {lowest:.1} rad/s, its consistent/lumped kinetic energy {:.3})",
            below.len(),
            consistent / lumped
        );
        if d_max == 2.0 {
            assert!(below.is_empty(), "d_max 2: {} modes below", below.len());
        }
        elliptic.push(w_ell);
    }
    let rel = (elliptic[1] - elliptic[0]).abs() / elliptic[0];
    assert!(rel <= 0.02, "elliptical mode depends on d_max: {rel}");
}
