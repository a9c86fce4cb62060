//! MLS shape functions (3.12)–(3.16): partition of unity and linear
//! reproduction (the consistency that the EFG patch test rests on).
use castfmu_core::numerics::mls::{
    cubic_spline, shape_functions, MlsError, MlsScratch, MlsSupport,
};
use castfmu_core::numerics::neighbours::CellList;

/// Deterministic xorshift64* in [0, 1): no rand dependency.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// n × n grid of spacing h [m] from the origin, optionally perturbed by up to
/// ±jitter·h in each direction.
fn grid(n: usize, h: f64, jitter: f64, rng: &mut Rng) -> Vec<[f64; 2]> {
    let mut p = Vec::new();
    for j in 0..n {
        for i in 0..n {
            p.push([
                (i as f64 + jitter * (2.0 * rng.next() - 1.0)) * h,
                (j as f64 + jitter * (2.0 * rng.next() - 1.0)) * h,
            ]);
        }
    }
    p
}

/// Largest deviations from the consistency conditions over random points of
/// the grid's interior: (Σφ − 1, Σφx_I − x / h, Σφ_,x − 0, Σφ_,x x_I − 1 times h, …).
fn consistency_errors(nodes: &[[f64; 2]], n: usize, h: f64, d_max: f64, rng: &mut Rng) -> [f64; 3] {
    let support = MlsSupport::new(d_max, h);
    let cells = CellList::new(nodes, support.radius()).expect("cell list");
    let mut nb = Vec::new();
    let mut s = MlsScratch::with_capacity(64);
    let mut err = [0.0f64; 3];
    for _ in 0..500 {
        let x = [
            (1.0 + (n as f64 - 3.0) * rng.next()) * h,
            (1.0 + (n as f64 - 3.0) * rng.next()) * h,
        ];
        cells.within(x, support.radius(), &mut nb);
        shape_functions(x, nodes, &nb, &support, &mut s).expect("regular A");
        let (mut s0, mut sx, mut sy) = (0.0, 0.0, 0.0);
        let (mut d0x, mut d0y, mut dxx, mut dxy, mut dyx, mut dyy) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for (k, &i) in nb.iter().enumerate() {
            let [xi, yi] = nodes[i];
            s0 += s.phi[k];
            sx += s.phi[k] * xi;
            sy += s.phi[k] * yi;
            d0x += s.dphi_dx[k];
            d0y += s.dphi_dy[k];
            dxx += s.dphi_dx[k] * xi;
            dxy += s.dphi_dy[k] * xi;
            dyx += s.dphi_dx[k] * yi;
            dyy += s.dphi_dy[k] * yi;
        }
        // Values: dimensionless (Σφ = 1, Σφ x_I / h = x / h).
        err[0] = err[0]
            .max((s0 - 1.0).abs())
            .max(((sx - x[0]) / h).abs())
            .max(((sy - x[1]) / h).abs());
        // Derivatives of constants, made dimensionless by h: Σ∂φ = 0.
        err[1] = err[1].max((d0x * h).abs()).max((d0y * h).abs());
        // Derivatives of linear fields: ∂x/∂x = 1, ∂x/∂y = 0, …
        err[2] = err[2]
            .max((dxx - 1.0).abs())
            .max(dxy.abs())
            .max(dyx.abs())
            .max((dyy - 1.0).abs());
    }
    err
}

#[test]
fn cubic_spline_is_c1_and_compact() {
    // Values at the knots: w(0) = 2/3, w(1/2) = 1/6 from both sides, w(1) = 0.
    let (w0, _) = cubic_spline(0.0);
    assert!((w0 - 2.0 / 3.0).abs() < 1e-15);
    let (wl, dl) = cubic_spline(0.5);
    let (wr, dr) = cubic_spline(0.5 + 1e-15);
    assert!((wl - 1.0 / 6.0).abs() < 1e-14 && (wr - wl).abs() < 1e-13);
    assert!((dl - dr).abs() < 1e-12, "w' continuous at 1/2: {dl} {dr}");
    assert_eq!(cubic_spline(1.0 + 1e-12), (0.0, 0.0));
    // w'(s)/s against a central difference (step 1e-6: truncation ~1e-12, round-off ~1e-10).
    for &s in &[0.1, 0.3, 0.6, 0.9] {
        let fd = (cubic_spline(s + 1e-6).0 - cubic_spline(s - 1e-6).0) / 2e-6;
        assert!((fd / s - cubic_spline(s).1).abs() < 1e-8, "s = {s}");
    }
}

#[test]
fn partition_of_unity_and_linear_reproduction_regular_and_perturbed() {
    // 1e-12: the conditions hold exactly in exact arithmetic; in floating point
    // the error is ~cond(A)·ε with cond(A) ≲ 1e2 for the scaled basis, i.e. ~1e-14.
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let h = 1.0e-4; // 0.1 mm spacing, SI, the thesis's particle scale
    for &(jitter, d_max) in &[(0.0, 2.0), (0.0, 3.5), (0.3, 2.0), (0.45, 2.5)] {
        let nodes = grid(15, h, jitter, &mut rng);
        let err = consistency_errors(&nodes, 15, h, d_max, &mut rng);
        println!(
            "jitter {jitter}, d_max {d_max}: values {:.2e}, d(const) {:.2e}, d(linear) {:.2e}",
            err[0], err[1], err[2]
        );
        for e in err {
            assert!(e < 1e-12, "jitter {jitter} d_max {d_max}: {err:?}");
        }
    }
}

#[test]
fn gradients_match_finite_differences() {
    // φ_I is C² inside the supports; central difference with step 1e-6·h has
    // truncation ~(1e-6)²·|φ'''|h² ~1e-12 and round-off ~ε/1e-6 ~2e-10 (relative to 1/h).
    let mut rng = Rng(7);
    let h = 1.0e-3;
    let nodes = grid(9, h, 0.3, &mut rng);
    let support = MlsSupport::new(2.5, h);
    let all: Vec<usize> = (0..nodes.len()).collect();
    let mut s = MlsScratch::default();
    let x = [3.7 * h, 4.2 * h];
    shape_functions(x, &nodes, &all, &support, &mut s).unwrap();
    let (gx, gy) = (s.dphi_dx.clone(), s.dphi_dy.clone());
    let e = 1e-6 * h;
    let phi_at = |p: [f64; 2], s: &mut MlsScratch| {
        shape_functions(p, &nodes, &all, &support, s).unwrap();
        s.phi.clone()
    };
    let (xp, xm) = (
        phi_at([x[0] + e, x[1]], &mut s),
        phi_at([x[0] - e, x[1]], &mut s),
    );
    let (yp, ym) = (
        phi_at([x[0], x[1] + e], &mut s),
        phi_at([x[0], x[1] - e], &mut s),
    );
    let mut worst = 0.0f64;
    for k in 0..all.len() {
        worst = worst
            .max(((xp[k] - xm[k]) / (2.0 * e) - gx[k]).abs() * h)
            .max(((yp[k] - ym[k]) / (2.0 * e) - gy[k]).abs() * h);
    }
    assert!(worst < 1e-8, "{worst:e}");
}

#[test]
fn singular_moment_matrix_is_a_typed_error() {
    let support = MlsSupport::new(2.0, 1.0e-3);
    let mut s = MlsScratch::default();
    // Two neighbours: fewer than the 3 the linear basis needs.
    let two = [[0.0, 0.0], [1.0e-3, 0.0]];
    let e = shape_functions([0.5e-3, 0.0], &two, &[0, 1], &support, &mut s).unwrap_err();
    assert!(
        matches!(
            e,
            MlsError::Singular {
                neighbours: 2,
                weighted: 2,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("2 neighbours"), "{e}");
    // Five collinear neighbours: A has rank 2.
    let line: Vec<[f64; 2]> = (0..5).map(|i| [i as f64 * 0.5e-3, 0.0]).collect();
    let e = shape_functions([1.0e-3, 0.0], &line, &[0, 1, 2, 3, 4], &support, &mut s).unwrap_err();
    assert!(
        matches!(
            e,
            MlsError::Singular { .. } | MlsError::IllConditioned { .. }
        ),
        "{e}"
    );
    println!("{e}");
    // Nearly collinear (offset 1e-9 of the support): ill-conditioned.
    let mut near = line.clone();
    near[2][1] = 2e-12;
    let e = shape_functions([1.0e-3, 0.0], &near, &[0, 1, 2, 3, 4], &support, &mut s).unwrap_err();
    assert!(
        matches!(e, MlsError::IllConditioned { neighbours: 5, .. }),
        "{e}"
    );
    assert!(e.to_string().contains("(1.000000e-3, 0.000000e0)"), "{e}");
}
