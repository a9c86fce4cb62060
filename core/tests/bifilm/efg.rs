//! EFG solid (efg.rs): patch test, rigid modes, mass. Numbers asserted with
//! their tolerance's reason; run with --nocapture for the measured values.
use castfmu_core::bifilm::efg::{
    BoundaryPoint, Disk, EfgOptions, EfgScratch, EfgSolid, Hooke, Integration, SolidShape, Square,
};
use nalgebra::DVector;

const STEEL_LIKE: Hooke = Hooke {
    youngs_modulus: 3000.0, // Pa, thesis soft solid (Table 3.1)
    poisson: 0.3,
};

/// A square whose interior particles are randomly displaced by up to 0.3 h:
/// also shows that a new shape only implements the trait.
struct PerturbedSquare(Square, u64);
impl SolidShape for PerturbedSquare {
    fn contains(&self, p: [f64; 2]) -> bool {
        self.0.contains(p)
    }
    fn bounding_box(&self) -> ([f64; 2], [f64; 2]) {
        self.0.bounding_box()
    }
    fn area(&self) -> f64 {
        self.0.area()
    }
    fn spacing(&self) -> f64 {
        self.0.spacing()
    }
    fn particles(&self) -> Vec<[f64; 2]> {
        let mut s = self.1;
        let mut next = || {
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
        };
        let h = self.spacing();
        let (lo, hi) = self.bounding_box();
        self.0
            .particles()
            .into_iter()
            .map(|p| {
                let inner = p[0] > lo[0] + 1e-3 * h
                    && p[0] < hi[0] - 1e-3 * h
                    && p[1] > lo[1] + 1e-3 * h
                    && p[1] < hi[1] - 1e-3 * h;
                if inner {
                    [
                        p[0] + 0.3 * h * (2.0 * next() - 1.0),
                        p[1] + 0.3 * h * (2.0 * next() - 1.0),
                    ]
                } else {
                    p
                }
            })
            .collect()
    }
    fn boundary_quadrature(&self) -> Vec<BoundaryPoint> {
        self.0.boundary_quadrature()
    }
}

fn shapes() -> Vec<(&'static str, Box<dyn SolidShape>)> {
    vec![
        ("disk d=2mm", Box::new(Disk::thesis([5.0e-3, 15.0e-3]))),
        ("square 1.5mm", Box::new(Square::thesis([5.0e-3, 15.0e-3]))),
        (
            "perturbed square",
            Box::new(PerturbedSquare(Square::thesis([5.0e-3, 15.0e-3]), 42)),
        ),
    ]
}

/// Linear displacement field u = c + G x [m] (strain 1e-3 scale).
const G: [[f64; 2]; 2] = [[1.0e-3, 2.0e-3], [-0.5e-3, 1.5e-3]];
fn linear(x: [f64; 2]) -> [f64; 2] {
    [
        1e-5 + G[0][0] * x[0] + G[0][1] * x[1],
        -2e-5 + G[1][0] * x[0] + G[1][1] * x[1],
    ]
}
const EPS_EXACT: [f64; 3] = [G[0][0], G[1][1], G[0][1] + G[1][0]];

/// Solves the Dirichlet patch test (u = linear on the whole boundary, by
/// Nitsche) and returns the largest strain error at the Gauss points,
/// relative to the largest exact strain component.
fn patch_test_error(shape: &dyn SolidShape, integration: Integration) -> f64 {
    let opts = EfgOptions {
        integration,
        ..EfgOptions::default()
    };
    let solid = EfgSolid::new(shape, &opts).expect("discretisation");
    let mut k = solid.stiffness(&STEEL_LIKE);
    let mut f = DVector::zeros(2 * solid.len());
    // β = 100 E/h: well above the Nitsche stability bound (~ C E/h, C = O(10)).
    let beta = 100.0 * STEEL_LIKE.youngs_modulus / solid.spacing;
    solid.nitsche_dirichlet(&STEEL_LIKE, beta, |_| true, linear, &mut k, &mut f);
    let lu = k.clone().lu();
    let mut u = lu.solve(&f).expect("regular Nitsche system");
    // One step of iterative refinement of the LU solution (cond(K) ~1e7).
    let r = &f - &k * &u;
    u += lu.solve(&r).expect("same factors");
    let eps = solid.strain_at_gauss(u.as_slice()).unwrap();
    let mut worst = 0.0f64;
    for e in &eps {
        for c in 0..3 {
            worst = worst.max((e[c] - EPS_EXACT[c]).abs());
        }
    }
    worst / 2.0e-3
}

#[test]
fn patch_test_uniform_strain_at_every_gauss_point() {
    for (name, shape) in shapes() {
        let vci = patch_test_error(shape.as_ref(), Integration::VariationallyConsistent);
        let gauss = patch_test_error(shape.as_ref(), Integration::Gauss);
        println!(
            "patch test {name}: VCI {vci:.2e}, plain Gauss {gauss:.2e} (relative strain error)"
        );
        // 1e-10: exact in exact arithmetic with VCI + Nitsche (module doc of
        // efg.rs); what is left is the solve's round-off (cond(K) ~1e7 at
        // β = 100E/h): measured 1.6e-11–2.5e-11 without and 0.9e-12–7.4e-12
        // with one refinement step (--nocapture).
        assert!(vci < 1e-10, "{name}: {vci:e}");
    }
}

#[test]
fn rigid_translation_and_rotation_are_strain_free() {
    let mut scratch = EfgScratch::default();
    for (name, shape) in shapes() {
        let solid = EfgSolid::new(shape.as_ref(), &EfgOptions::default()).unwrap();
        let k = solid.stiffness(&STEEL_LIKE);
        let theta = 1.0e-3; // rad, infinitesimal rotation
        let (c0, c1) = (3.0e-5, -1.0e-5); // m
        let xc = [5.0e-3, 15.0e-3];
        let mut u = Vec::new();
        for p in &solid.particles {
            u.push(c0 - theta * (p[1] - xc[1]));
            u.push(c1 + theta * (p[0] - xc[0]));
        }
        let eps = solid.strain_at_gauss(&u).unwrap();
        let worst = eps
            .iter()
            .flat_map(|e| e.iter())
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let e_pt = solid
            .strain_at([5.3e-3, 15.2e-3], &u, &mut scratch)
            .unwrap();
        let worst = e_pt.iter().fold(worst, |m, v| m.max(v.abs()));
        // |u|/h ~ 2e-4 of strain scale: the reproduction error is ~1e-15·|u|/h,
        // so 1e-12·θ leaves three digits of margin.
        println!("{name}: max rigid strain {worst:.2e}");
        assert!(worst < 1e-12 * theta, "{name}: {worst:e}");
        // K u_rigid = 0 to round-off: |K u| ≤ 1e-12 ‖K‖ ‖u‖ (sums of ~200
        // terms of size ‖K‖‖u‖, each with error ε).
        let uv = DVector::from_vec(u.clone());
        let ku = &k * &uv;
        let rel = ku.amax() / (k.amax() * uv.amax());
        println!("{name}: |K u_rigid| / (|K| |u|) = {rel:.2e}");
        assert!(rel < 1e-12, "{name}: {rel:e}");
    }
}

#[test]
fn free_body_stiffness_has_exactly_three_zero_modes() {
    for (name, shape) in shapes() {
        // Plain Gauss: K symmetric positive semi-definite, eigenvalues real.
        let g = EfgSolid::new(
            shape.as_ref(),
            &EfgOptions {
                integration: Integration::Gauss,
                ..EfgOptions::default()
            },
        )
        .unwrap();
        let k = g.stiffness(&STEEL_LIKE);
        let asym = (&k - k.transpose()).amax() / k.amax();
        assert!(asym < 1e-14, "{name}: Gauss K symmetric, {asym:e}");
        let mut ev: Vec<f64> = k.symmetric_eigenvalues().iter().copied().collect();
        ev.sort_by(f64::total_cmp);
        let top = ev[ev.len() - 1];
        // Zero: below 1e-10·λmax (round-off is ~n·ε·λmax ~1e-13·λmax);
        // the first elastic mode is ≥ 1e-4·λmax (measured below).
        let zeros = ev.iter().filter(|l| l.abs() < 1e-10 * top).count();
        println!(
            "{name} (Gauss): λ1..4/λmax = {:.1e} {:.1e} {:.1e} {:.2e}",
            ev[0] / top,
            ev[1] / top,
            ev[2] / top,
            ev[3] / top
        );
        assert_eq!(zeros, 3, "{name}");
        assert!(ev[3] > 1e-5 * top, "{name}: no spurious zero-energy mode");
        // VCI: K not symmetric; its singular values show the same 3-dim null space.
        let v = EfgSolid::new(shape.as_ref(), &EfgOptions::default()).unwrap();
        let kv = v.stiffness(&STEEL_LIKE);
        let mut sv: Vec<f64> = kv.singular_values().iter().copied().collect();
        sv.sort_by(f64::total_cmp);
        let top = sv[sv.len() - 1];
        println!(
            "{name} (VCI): σ1..4/σmax = {:.1e} {:.1e} {:.1e} {:.2e}",
            sv[0] / top,
            sv[1] / top,
            sv[2] / top,
            sv[3] / top
        );
        assert_eq!(sv.iter().filter(|s| **s < 1e-10 * top).count(), 3, "{name}");
        assert!(sv[3] > 1e-5 * top, "{name}");
    }
}

#[test]
fn mass_matrices_carry_the_integrated_mass() {
    let rho = 12000.0 - 8800.0; // kg/m³, excess density ρs − ρf of (3.7)
    for (name, shape) in shapes() {
        let solid = EfgSolid::new(shape.as_ref(), &EfgOptions::default()).unwrap();
        let area = solid.integrated_area();
        let m = solid.consistent_mass(rho);
        let ml = solid.lumped_mass(rho);
        let total_c: f64 = m.iter().sum();
        let total_l: f64 = ml.iter().sum();
        // Σ_IJ φ_I φ_J = 1 at every Gauss point: totals equal ρ Σ w to round-off.
        assert!((total_c / (rho * area) - 1.0).abs() < 1e-12, "{name}");
        assert!((total_l / (rho * area) - 1.0).abs() < 1e-12, "{name}");
        assert!(
            ml.iter().all(|&v| v > 0.0),
            "{name}: positive lumped masses"
        );
        let cut = area / shape.area() - 1.0;
        println!(
            "{name}: {} particles, {} Gauss points, integrated/true area − 1 = {cut:+.2e}",
            solid.len(),
            solid.gauss.len()
        );
        // Cut cells: the kept Gauss points cover the shape to ~1 % with 4 × 4 points.
        assert!(cut.abs() < 0.02, "{name}: {cut:e}");
    }
}

#[test]
fn thesis_particle_sets() {
    let d = Disk::thesis([0.0, 0.0]);
    assert_eq!(d.particles().len(), 169); // thesis: 161 (Delaunay), ours 1 + 3·7·8
    assert!((d.spacing() - 1.0e-3 / 7.0).abs() < 1e-18);
    assert_eq!(Square::thesis([0.0, 0.0]).particles().len(), 121); // thesis: 121
                                                                   // Boundary quadrature integrates the perimeter and ∮ n dΓ = 0.
    for (name, s) in shapes() {
        let b = s.boundary_quadrature();
        let per: f64 = b.iter().map(|p| p.weight).sum();
        let nx: f64 = b.iter().map(|p| p.weight * p.normal[0]).sum();
        println!("{name}: perimeter {per:.6e} m, ∮n_x = {nx:.1e}");
        assert!(nx.abs() < 1e-15 * per.max(1.0), "{name}");
    }
}

#[test]
fn options_out_of_range_are_typed_errors() {
    let bad = EfgOptions {
        d_max: 0.5,
        ..EfgOptions::default()
    };
    let e = EfgSolid::new(&Disk::thesis([0.0, 0.0]), &bad).unwrap_err();
    assert!(e.to_string().contains("d_max = 0.5"), "{e}");
    let solid = EfgSolid::new(&Disk::thesis([0.0, 0.0]), &EfgOptions::default()).unwrap();
    assert!(solid.strain_at_gauss(&[0.0; 3]).is_err());
}

#[test]
fn traction_patch_test_uniaxial_plane_strain() {
    // Pure Neumann problem: uniform σ_xx = s on the boundary (t = σn), the 3
    // rigid modes removed by fixing 3 dofs at their exact values. Exact
    // solution (plane strain): ε_xx = (1 − ν²)s/E, ε_yy = −ν(1 + ν)s/E, γ = 0.
    let s = 10.0; // Pa
    let (e, nu) = (STEEL_LIKE.youngs_modulus, STEEL_LIKE.poisson);
    let exx = (1.0 - nu * nu) * s / e;
    let eyy = -nu * (1.0 + nu) * s / e;
    for (name, shape) in shapes() {
        let solid = EfgSolid::new(shape.as_ref(), &EfgOptions::default()).unwrap();
        let mut k = solid.stiffness(&STEEL_LIKE);
        let mut f = solid.traction_load(|_, n| [s * n[0], 0.0]);
        let exact = |p: [f64; 2]| [exx * p[0], eyy * p[1]];
        // Fix particle 0 (both dofs) and the y dof of the particle farthest in x.
        let far = (0..solid.len())
            .max_by(|&a, &b| {
                let d = |i: usize| (solid.particles[i][0] - solid.particles[0][0]).abs();
                d(a).total_cmp(&d(b))
            })
            .unwrap();
        for (dof, value) in [
            (0, exact(solid.particles[0])[0]),
            (1, exact(solid.particles[0])[1]),
            (2 * far + 1, exact(solid.particles[far])[1]),
        ] {
            k.row_mut(dof).fill(0.0);
            k[(dof, dof)] = 1.0;
            f[dof] = value;
        }
        let lu = k.clone().lu();
        let mut u = lu.solve(&f).expect("rigid modes removed");
        let r = &f - &k * &u;
        u += lu.solve(&r).unwrap();
        let eps = solid.strain_at_gauss(u.as_slice()).unwrap();
        let worst = eps.iter().fold(0.0f64, |m, v| {
            m.max((v[0] - exx).abs())
                .max((v[1] - eyy).abs())
                .max(v[2].abs())
        }) / exx.abs();
        println!("traction patch test {name}: relative strain error {worst:.2e}");
        // Same argument as the Dirichlet patch test: exact with VCI up to the
        // solve's round-off.
        assert!(worst < 1e-10, "{name}: {worst:e}");
        // And the matrix-free internal force equals K u = f on free dofs.
        let k0 = solid.stiffness(&STEEL_LIKE);
        let mut fint = vec![0.0; 2 * solid.len()];
        solid
            .internal_force(&STEEL_LIKE, u.as_slice(), &mut fint)
            .unwrap();
        let ku = &k0 * &u;
        let diff = fint
            .iter()
            .zip(ku.iter())
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        // Same sums in a different order: round-off of ~200 terms, 1e-12 relative.
        assert!(diff < 1e-12 * ku.amax(), "{name}: f_int vs K u {diff:e}");
    }
}

#[test]
fn manufactured_solution_converges_at_second_order() {
    // u_x = u_y = U sin(aX) sin(aY) on the 1.5 mm square (X, Y from its corner,
    // a = π/L), Dirichlet (Nitsche) on the whole boundary, body force
    // b = −∇·σ = −[μ Δu + (λ + μ) ∇(∇·u)] = (2μa² f − (λ + μ) a² cos(a(X + Y))) (1, 1).
    let (e, nu) = (STEEL_LIKE.youngs_modulus, STEEL_LIKE.poisson);
    let lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    let mu = e / (2.0 * (1.0 + nu));
    let side = 1.5e-3;
    let a = std::f64::consts::PI / side;
    let amp = 1.0e-5; // m
    let lo = [5.0e-3 - 0.5 * side, 15.0e-3 - 0.5 * side];
    let exact = move |p: [f64; 2]| {
        let f = amp * (a * (p[0] - lo[0])).sin() * (a * (p[1] - lo[1])).sin();
        [f, f]
    };
    let body = move |p: [f64; 2]| {
        let (x, y) = (p[0] - lo[0], p[1] - lo[1]);
        let f = amp * (a * x).sin() * (a * y).sin();
        let b = 2.0 * mu * a * a * f - (lambda + mu) * a * a * amp * (a * (x + y)).cos();
        [b, b]
    };
    let mut errors = Vec::new();
    for per_side in [6, 11, 21] {
        let shape = Square {
            centre: [5.0e-3, 15.0e-3],
            side,
            per_side,
        };
        let solid = EfgSolid::new(&shape, &EfgOptions::default()).unwrap();
        let mut k = solid.stiffness(&STEEL_LIKE);
        let mut f = solid.body_force_load(body);
        let beta = 100.0 * e / solid.spacing;
        solid.nitsche_dirichlet(&STEEL_LIKE, beta, |_| true, exact, &mut k, &mut f);
        let u = k.lu().solve(&f).expect("regular");
        let uh = solid.displacement_at_gauss(u.as_slice()).unwrap();
        let (mut num, mut den) = (0.0, 0.0);
        for (g, gp) in solid.gauss.iter().enumerate() {
            let ue = exact(gp.x);
            num += gp.weight * ((uh[g][0] - ue[0]).powi(2) + (uh[g][1] - ue[1]).powi(2));
            den += gp.weight * (ue[0] * ue[0] + ue[1] * ue[1]);
        }
        let err = (num / den).sqrt();
        println!(
            "h = {:.3e} m: relative L2 displacement error {err:.3e}",
            solid.spacing
        );
        errors.push((solid.spacing, err));
    }
    let rate =
        |i: usize| (errors[i].1 / errors[i + 1].1).ln() / (errors[i].0 / errors[i + 1].0).ln();
    println!("observed L2 rates: {:.2}, {:.2}", rate(0), rate(1));
    // Linear-basis MLS: O(h²) in L2 (Belytschko et al. 1994); 1.8 allows
    // the pre-asymptotic coarse level.
    assert!(rate(1) > 1.8, "rate {:.2}", rate(1));
    // Measured 5.30e-3, 7.56e-4, 1.51e-4 (rates 2.81, 2.32); 2× margin on the finest.
    assert!(errors[2].1 < 3e-4, "{:?}", errors);
}
