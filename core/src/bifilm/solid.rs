//! Large-deformation EFG solid of the IEFGM bifilm model, PHYSICS.md part B ((3.3)
//! momentum of the solid, weak form (3.7) ∫∇δu : σ), built on the particles, background
//! Gauss points, MLS shape tables (3.12)–(3.16) and VCI test-gradient correction of
//! [`crate::bifilm::efg`].
//!
//! F_g = Σ_I x_I ⊗ ∇φ_I at each Gauss point (rigid motions strain-free to round-off);
//! internal force f_int = Σ_g P(F_g) ∇φ̃ w_g and its exact tangent (not symmetric with
//! VCI). Materials ([`MaterialModel`]): total-Lagrangian compressible neo-Hooke, and the
//! thesis's updated-Lagrangian Hooke as St Venant–Kirchhoff increments (the Truesdell
//! rate), the shape tables pushed forward at each commit and rebuilt past a strain
//! threshold ([`ElasticSolid::set_rebuild_strain`]).
//!
//! [`ElasticSolid`], [`Material`], [`SolidState`]. Derivation and why (Truesdell, energy
//! with VCI): `docs/NUMERICS.md`, "Large-deformation solid".

use crate::bifilm::efg::{BoundaryPoint, EfgError, EfgOptions, EfgSolid, GaussPoint, SolidShape};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Constitutive law of the solid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MaterialModel {
    /// Hooke's law (thesis (3.3)); see the module doc for the formulation.
    Hooke,
    /// Compressible neo-Hookean hyperelastic solid, total Lagrangian.
    NeoHooke,
}

/// Isotropic elastic material, plane strain.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// Constitutive law.
    pub model: MaterialModel,
    /// Young's modulus E [Pa], > 0.
    pub youngs_modulus: f64,
    /// Poisson's ratio ν, −1 < ν < 0.5.
    pub poisson: f64,
}

impl Material {
    /// Lamé constants (μ, λ) [Pa] (plane strain uses the 3D λ).
    pub fn lame(&self) -> (f64, f64) {
        let (e, nu) = (self.youngs_modulus, self.poisson);
        (
            e / (2.0 * (1.0 + nu)),
            e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)),
        )
    }

    fn validate(&self) -> Result<(), SolidError> {
        let e = self.youngs_modulus;
        if !(e.is_finite() && e > 0.0) {
            return Err(SolidError::InvalidMaterial {
                name: "youngs_modulus",
                value: e,
                allowed: "finite, > 0 Pa",
            });
        }
        let nu = self.poisson;
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(SolidError::InvalidMaterial {
                name: "poisson",
                value: nu,
                allowed: "-1 < nu < 0.5",
            });
        }
        Ok(())
    }
}

/// Failure of the large-deformation solid.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum SolidError {
    /// A material parameter is out of range.
    #[error("solid material {name} = {value} is out of range ({allowed})")]
    InvalidMaterial {
        /// Parameter name.
        name: &'static str,
        /// Given value.
        value: f64,
        /// Allowed range.
        allowed: &'static str,
    },
    /// Discretisation failure: option out of range, singular or
    /// ill-conditioned MLS moment matrix (names the point and its
    /// coordinates), particle without Gauss points.
    #[error(transparent)]
    Efg(#[from] EfgError),
    /// A position or force array of the wrong length.
    #[error("{what} has {got} entries, expected {expected}")]
    Length {
        /// Which array.
        what: &'static str,
        /// Entries given.
        got: usize,
        /// Entries expected.
        expected: usize,
    },
    /// A particle position is NaN or infinite.
    #[error("particle {particle} position ({x}, {y}) m is not finite")]
    NonFinite {
        /// Particle index.
        particle: usize,
        /// x [m].
        x: f64,
        /// y [m].
        y: f64,
    },
    /// A [`SolidState`] that does not fit this solid (other shape, options,
    /// material or format version).
    #[error("solid state does not fit this solid: {what} is {got}, expected {expected}")]
    StateMismatch {
        /// Which quantity differs.
        what: &'static str,
        /// Value in the state.
        got: String,
        /// Value of this solid.
        expected: String,
    },
    /// The deformation inverts the material at a Gauss point (J = det F ≤ 0).
    #[error(
        "inverted material at Gauss point {gauss} near ({x:.6e}, {y:.6e}) m: \
         J = det F = {jacobian:.3e} <= 0 (time step too large or solid too soft)"
    )]
    Inverted {
        /// Gauss point index.
        gauss: usize,
        /// Gauss point x in the deformed configuration [m].
        x: f64,
        /// Gauss point y in the deformed configuration [m].
        y: f64,
        /// det F.
        jacobian: f64,
    },
}

type Mat2 = [[f64; 2]; 2];
/// Fourth-order tangent A_iJkL = ∂P_iJ/∂F_kL, indexed [i][J][k][L].
type Tangent4 = [[[[f64; 2]; 2]; 2]; 2];

#[inline]
fn det2(a: &Mat2) -> f64 {
    a[0][0] * a[1][1] - a[0][1] * a[1][0]
}

#[inline]
fn inv2(a: &Mat2, det: f64) -> Mat2 {
    let r = 1.0 / det;
    [[a[1][1] * r, -a[0][1] * r], [-a[1][0] * r, a[0][0] * r]]
}

/// Green–Lagrange strain E = ½(FᵀF − I).
#[inline]
fn green_lagrange(f: &Mat2) -> Mat2 {
    let mut e = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            e[i][j] = 0.5 * (f[0][i] * f[0][j] + f[1][i] * f[1][j]);
        }
        e[i][i] -= 0.5;
    }
    e
}

/// Largest |eigenvalue| of a symmetric 2×2.
#[inline]
fn max_abs_eigen_sym(e: &Mat2) -> f64 {
    let m = 0.5 * (e[0][0] + e[1][1]);
    let r = (0.25 * (e[0][0] - e[1][1]).powi(2) + e[0][1] * e[1][0]).sqrt();
    (m + r).abs().max((m - r).abs())
}

/// Stress response at one Gauss point: first Piola–Kirchhoff P [Pa], its
/// derivative A = ∂P/∂F [Pa] when `tangent`, and the strain-energy density
/// W [J/m³] (per unit volume of the tables' configuration).
struct Response {
    p: Mat2,
    a: Tangent4,
    w: f64,
}

/// Neo-Hookean response (module doc); `None` when J ≤ 0.
fn neo_hooke(f: &Mat2, mu: f64, lambda: f64, tangent: bool) -> Option<Response> {
    let j = det2(f);
    if j.is_nan() || j <= 0.0 {
        return None;
    }
    let fi = inv2(f, j); // F⁻¹
    let ln_j = j.ln();
    let mut p = [[0.0; 2]; 2];
    for i in 0..2 {
        for jj in 0..2 {
            // P = μ(F − F⁻ᵀ) + λ ln J F⁻ᵀ,  (F⁻ᵀ)_iJ = F⁻¹_Ji.
            p[i][jj] = mu * f[i][jj] + (lambda * ln_j - mu) * fi[jj][i];
        }
    }
    let mut a = [[[[0.0; 2]; 2]; 2]; 2];
    if tangent {
        let c = mu - lambda * ln_j;
        for i in 0..2 {
            for jj in 0..2 {
                for k in 0..2 {
                    for l in 0..2 {
                        let id = if i == k && jj == l { mu } else { 0.0 };
                        a[i][jj][k][l] =
                            id + c * fi[jj][k] * fi[l][i] + lambda * fi[jj][i] * fi[l][k];
                    }
                }
            }
        }
    }
    // W = μ/2 (tr C − 2) − μ ln J + λ/2 ln²J written as μ(tr E − ln J) + …
    // with ln J = ln_1p(J − 1), so a small strain keeps its digits.
    let e = green_lagrange(f);
    let ln_j1 = (j - 1.0).ln_1p();
    let w = mu * (e[0][0] + e[1][1] - ln_j1) + 0.5 * lambda * ln_j1 * ln_j1;
    Some(Response { p, a, w })
}

/// St Venant–Kirchhoff response with a prestress S₀ (second Piola–Kirchhoff,
/// [Pa]): S = S₀ + λ tr E I + 2μ E, P = F S, W = S₀ : E + λ/2 (tr E)² + μ E:E,
/// A_iJkL = δ_ik S_JL + F_iM C_MJNL F_kN with C_MJNL = λ δ_MJ δ_NL +
/// μ (δ_MN δ_JL + δ_ML δ_JN). `None` when J ≤ 0.
fn st_venant_kirchhoff(
    f: &Mat2,
    s0: &Mat2,
    mu: f64,
    lambda: f64,
    tangent: bool,
) -> Option<Response> {
    let j = det2(f);
    if j.is_nan() || j <= 0.0 {
        return None;
    }
    let e = green_lagrange(f);
    let tr = e[0][0] + e[1][1];
    let mut s = *s0;
    for i in 0..2 {
        for jj in 0..2 {
            s[i][jj] += 2.0 * mu * e[i][jj];
        }
        s[i][i] += lambda * tr;
    }
    let mut p = [[0.0; 2]; 2];
    for i in 0..2 {
        for jj in 0..2 {
            p[i][jj] = f[i][0] * s[0][jj] + f[i][1] * s[1][jj];
        }
    }
    let mut a = [[[[0.0; 2]; 2]; 2]; 2];
    if tangent {
        for i in 0..2 {
            for jj in 0..2 {
                for k in 0..2 {
                    for l in 0..2 {
                        // F_iM C_MJNL F_kN = λ F_iJ F_kL + μ (F_iL F_kJ + δ_JL (F Fᵀ)_ik).
                        let ffik = f[i][0] * f[k][0] + f[i][1] * f[k][1];
                        let mut v = lambda * f[i][jj] * f[k][l] + mu * f[i][l] * f[k][jj];
                        if jj == l {
                            v += mu * ffik;
                        }
                        if i == k {
                            v += s[jj][l];
                        }
                        a[i][jj][k][l] = v;
                    }
                }
            }
        }
    }
    let mut ee = 0.0;
    let mut s0e = 0.0;
    for i in 0..2 {
        for jj in 0..2 {
            ee += e[i][jj] * e[i][jj];
            s0e += s0[i][jj] * e[i][jj];
        }
    }
    let w = s0e + 0.5 * lambda * tr * tr + mu * ee;
    Some(Response { p, a, w })
}

/// Particle-pair sparsity of the tangent: row I lists (sorted) the particles
/// sharing a Gauss point with I; `values` holds one 2×2 block per pair and
/// `slots` the block of every (Gauss point, entry a, entry b) triple in
/// table order, so assembly does no search.
#[derive(Debug, Clone, Default)]
struct PairPattern {
    start: Vec<usize>,
    col: Vec<usize>,
    values: Vec<Mat2>,
    slots: Vec<u32>,
}

impl PairPattern {
    /// Rows by particle: for each particle I, the particles of every Gauss
    /// point in I's support, deduplicated with a stamp array (no sort of the
    /// Σ_g n_g² pairs), then the triple → block map.
    fn build(n: usize, efg: &EfgSolid) -> Self {
        let t = &efg.gauss_shapes;
        let ng = efg.gauss.len();
        // Entries of each particle (CSR) and the Gauss point of each entry.
        let mut gauss_of = vec![0usize; t.node.len()];
        let mut count = vec![0usize; n + 1];
        for g in 0..ng {
            for a in t.start[g]..t.start[g + 1] {
                gauss_of[a] = g;
                count[t.node[a] + 1] += 1;
            }
        }
        for i in 0..n {
            count[i + 1] += count[i];
        }
        let mut fill = count.clone();
        let mut entries = vec![0usize; t.node.len()];
        for a in 0..t.node.len() {
            let i = t.node[a];
            entries[fill[i]] = a;
            fill[i] += 1;
        }
        // Offset of Gauss point g's n_g × n_g triples.
        let mut base = vec![0usize; ng + 1];
        for g in 0..ng {
            let m = t.start[g + 1] - t.start[g];
            base[g + 1] = base[g] + m * m;
        }
        let mut p = PairPattern {
            start: vec![0],
            slots: vec![0; base[ng]],
            ..Default::default()
        };
        let mut stamp = vec![usize::MAX; n];
        let mut pos = vec![0usize; n];
        for i in 0..n {
            let row_start = p.col.len();
            for &a in &entries[count[i]..count[i + 1]] {
                let g = gauss_of[a];
                for b in t.start[g]..t.start[g + 1] {
                    let j = t.node[b];
                    if stamp[j] != i {
                        stamp[j] = i;
                        p.col.push(j);
                    }
                }
            }
            p.col[row_start..].sort_unstable();
            for (k, &j) in p.col[row_start..].iter().enumerate() {
                pos[j] = row_start + k;
            }
            p.start.push(p.col.len());
            for &a in &entries[count[i]..count[i + 1]] {
                let g = gauss_of[a];
                let (s0, m) = (t.start[g], t.start[g + 1] - t.start[g]);
                for b in s0..s0 + m {
                    p.slots[base[g] + (a - s0) * m + (b - s0)] = pos[t.node[b]] as u32;
                }
            }
        }
        p.values = vec![[[0.0; 2]; 2]; p.col.len()];
        p
    }
}

/// Default rebuild threshold of the updated-Lagrangian shape tables: the
/// largest principal Green–Lagrange strain since the last rebuild (module doc).
pub const DEFAULT_REBUILD_STRAIN: f64 = 0.05;

/// The large-deformation EFG solid (module doc). `Clone` is a deep copy.
#[derive(Debug, Clone)]
pub struct ElasticSolid {
    /// Particles, Gauss points and shape tables of the tables' configuration
    /// r: the reference one for the neo-Hookean solid, the last rebuild for
    /// the updated-Lagrangian Hooke solid.
    efg: EfgSolid,
    options: EfgOptions,
    material: Material,
    mu: f64,
    lambda: f64,
    /// Reference positions X_I [m].
    reference: Vec<[f64; 2]>,
    /// Committed positions x_I [m].
    positions: Vec<[f64; 2]>,
    /// Lumped reference areas V_I = Σ_g φ_I w_g [m²].
    areas: Vec<f64>,
    /// Reference Gauss weights w_g⁰ [m²].
    reference_weights: Vec<f64>,
    /// Trial gradients ∇_n φ_I on the committed configuration n, in the
    /// order of `efg.gauss_shapes` [1/m] (reference gradients for neo-Hooke).
    grad: Vec<[f64; 2]>,
    /// VCI test gradients on configuration n [1/m].
    test_grad: Vec<[f64; 2]>,
    /// Gauss weights on configuration n, w_g = J_g w_g⁰ (reference weights
    /// for neo-Hooke) [m²].
    weight: Vec<f64>,
    /// Cauchy stress σ_n per Gauss point (Hooke, updated Lagrangian) [Pa].
    stress: Vec<Mat2>,
    /// Deformation gradient F_n of the committed configuration relative to
    /// the reference, per Gauss point.
    deformation: Vec<Mat2>,
    /// Deformation gradient relative to the tables' configuration r.
    table_deformation: Vec<Mat2>,
    /// Accumulated strain energy of the updated-Lagrangian Hooke solid [J/m].
    energy: f64,
    /// Rebuild threshold (see [`ElasticSolid::set_rebuild_strain`]).
    rebuild_strain: f64,
    /// Number of table rebuilds so far.
    rebuilds: usize,
    /// Tangent sparsity; rebuilt lazily by the first tangent call after a
    /// table rebuild (an explicit run never pays for it).
    pattern: PairPattern,
    pattern_stale: bool,
}

impl ElasticSolid {
    /// Particles of `shape` in the reference configuration (x = X), stress-free.
    pub fn new(
        shape: &dyn SolidShape,
        options: &EfgOptions,
        material: Material,
    ) -> Result<Self, SolidError> {
        material.validate()?;
        let efg = EfgSolid::new(shape, options)?;
        let ng = efg.gauss.len();
        let reference = efg.particles.clone();
        let areas = efg.lumped_mass(1.0);
        let (mu, lambda) = material.lame();
        let reference_weights: Vec<f64> = efg.gauss.iter().map(|g| g.weight).collect();
        const IDENTITY: Mat2 = [[1.0, 0.0], [0.0, 1.0]];
        Ok(Self {
            grad: efg.gauss_shapes.grad.clone(),
            test_grad: efg.gauss_shapes.test_grad.clone(),
            weight: reference_weights.clone(),
            reference_weights,
            stress: vec![[[0.0; 2]; 2]; ng],
            deformation: vec![IDENTITY; ng],
            table_deformation: vec![IDENTITY; ng],
            energy: 0.0,
            rebuild_strain: DEFAULT_REBUILD_STRAIN,
            rebuilds: 0,
            // Built by the first tangent call (≈ 4 bytes per Gauss-point
            // entry pair, 6 MB for the thesis disk: explicit runs skip it).
            pattern: PairPattern::default(),
            pattern_stale: true,
            positions: reference.clone(),
            reference,
            areas,
            options: *options,
            material,
            mu,
            lambda,
            efg,
        })
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.reference.len()
    }

    /// Whether there are no particles.
    pub fn is_empty(&self) -> bool {
        self.reference.is_empty()
    }

    /// The material.
    pub fn material(&self) -> Material {
        self.material
    }

    /// The discretisation options.
    pub fn options(&self) -> &EfgOptions {
        &self.options
    }

    /// The EFG discretisation of the tables' configuration (the reference
    /// one for neo-Hooke; the last rebuild for the updated-Lagrangian Hooke).
    pub fn efg(&self) -> &EfgSolid {
        &self.efg
    }

    /// Reference positions X_I [m].
    pub fn reference_positions(&self) -> &[[f64; 2]] {
        &self.reference
    }

    /// Committed positions x_I [m].
    pub fn positions(&self) -> &[[f64; 2]] {
        &self.positions
    }

    /// Lumped reference areas V_I = Σ_g φ_I(X_g) w_g [m²]; Σ V_I equals the
    /// integrated reference area Σ_g w_g (partition of unity). The lumped
    /// mass is ρ V_I [kg/m] (mass is conserved, so V_I stays the reference one).
    /// Caution: MLS functions do not interpolate, and with a support
    /// d_max > 2 some particle patterns have u^h ≈ 0 (no strain) but full
    /// lumped mass — spurious soft modes (thesis disk, d_max = 2.5: many modes
    /// below the physical elliptical one; none at d_max = 2.0;
    /// core/tests/bifilm/solid.rs).
    pub fn particle_areas(&self) -> &[f64] {
        &self.areas
    }

    /// Particle spacing h_s [m].
    pub fn spacing(&self) -> f64 {
        self.efg.spacing
    }

    /// Number of Gauss points.
    pub fn gauss_count(&self) -> usize {
        self.weight.len()
    }

    /// Updated-Lagrangian Hooke only: the shape tables are rebuilt on the
    /// current configuration at a commit where the largest principal
    /// Green–Lagrange strain relative to the tables' configuration exceeds
    /// `strain` (0 = at every commit, as in the thesis; `f64::INFINITY` =
    /// never). Between rebuilds the tables are pushed forward exactly
    /// (∇_nφ = F_r⁻ᵀ ∇_rφ), so the threshold trades MLS cost against the
    /// distortion of the pushed-forward functions, not accuracy of the stress.
    /// Errors on a negative or NaN value.
    pub fn set_rebuild_strain(&mut self, strain: f64) -> Result<(), SolidError> {
        if strain.is_nan() || strain < 0.0 {
            return Err(SolidError::InvalidMaterial {
                name: "rebuild_strain",
                value: strain,
                allowed: ">= 0",
            });
        }
        self.rebuild_strain = strain;
        Ok(())
    }

    /// Shape-table rebuilds so far (updated-Lagrangian Hooke).
    pub fn rebuilds(&self) -> usize {
        self.rebuilds
    }

    fn check_positions(&self, x: &[[f64; 2]]) -> Result<(), SolidError> {
        if x.len() != self.len() {
            return Err(SolidError::Length {
                what: "positions",
                got: x.len(),
                expected: self.len(),
            });
        }
        for (i, p) in x.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(SolidError::NonFinite {
                    particle: i,
                    x: p[0],
                    y: p[1],
                });
            }
        }
        Ok(())
    }

    /// Deformation gradient of configuration x relative to the committed one
    /// n (Hooke) or to the reference (neo-Hooke): f_g = Σ_I x_I ⊗ ∇_nφ_I(x_g).
    #[inline]
    fn step_gradient(&self, g: usize, x: &[[f64; 2]]) -> Mat2 {
        let t = &self.efg.gauss_shapes;
        let mut f = [[0.0; 2]; 2];
        for a in t.start[g]..t.start[g + 1] {
            let xi = x[t.node[a]];
            let d = self.grad[a];
            for i in 0..2 {
                f[i][0] += xi[i] * d[0];
                f[i][1] += xi[i] * d[1];
            }
        }
        f
    }

    /// Deformation gradient of configuration x relative to the tables'
    /// configuration r: F_g = Σ_I x_I ⊗ ∇_rφ_I (the tables' own gradients).
    #[inline]
    fn table_gradient(&self, g: usize, x: &[[f64; 2]]) -> Mat2 {
        let t = &self.efg.gauss_shapes;
        let mut f = [[0.0; 2]; 2];
        for a in t.start[g]..t.start[g + 1] {
            let xi = x[t.node[a]];
            let d = t.grad[a];
            for i in 0..2 {
                f[i][0] += xi[i] * d[0];
                f[i][1] += xi[i] * d[1];
            }
        }
        f
    }

    /// Shape tables of Gauss point g pushed forward from the tables'
    /// configuration r to the committed one with F = `table_deformation[g]`:
    /// ∇_nφ = F⁻ᵀ∇_rφ, (F⁻ᵀ d)_J = Σ_i F⁻¹_iJ d_i, for trial and test
    /// gradients, and w_n = det F · w_r. Computed from r every time (no
    /// accumulated round-off), so a restored state reproduces it exactly.
    fn push_forward(&mut self, g: usize) {
        let t = &self.efg.gauss_shapes;
        let f = self.table_deformation[g];
        let j = det2(&f);
        let fi = inv2(&f, j);
        self.weight[g] = j * self.efg.gauss[g].weight;
        for a in t.start[g]..t.start[g + 1] {
            for (out, d) in [
                (&mut self.grad[a], t.grad[a]),
                (&mut self.test_grad[a], t.test_grad[a]),
            ] {
                *out = [
                    fi[0][0] * d[0] + fi[1][0] * d[1],
                    fi[0][1] * d[0] + fi[1][1] * d[1],
                ];
            }
        }
    }

    /// Position Σ_I φ_I(X_g) x_I of Gauss point g in configuration x [m]
    /// (φ of a material point does not change with the motion).
    fn gauss_position(&self, g: usize, x: &[[f64; 2]]) -> [f64; 2] {
        let t = &self.efg.gauss_shapes;
        let mut p = [0.0; 2];
        for a in t.start[g]..t.start[g + 1] {
            let xi = x[t.node[a]];
            p[0] += t.phi[a] * xi[0];
            p[1] += t.phi[a] * xi[1];
        }
        p
    }

    /// Stress response to the step gradient f at Gauss point g: P, A per unit
    /// volume of configuration n (the reference one for neo-Hooke).
    fn response(
        &self,
        g: usize,
        f: &Mat2,
        x: &[[f64; 2]],
        tangent: bool,
    ) -> Result<Response, SolidError> {
        let r = match self.material.model {
            MaterialModel::NeoHooke => neo_hooke(f, self.mu, self.lambda, tangent),
            // (3.3) updated Lagrangian: S = σ_n + C : E(f) on configuration n.
            MaterialModel::Hooke => {
                st_venant_kirchhoff(f, &self.stress[g], self.mu, self.lambda, tangent)
            }
        };
        r.ok_or_else(|| self.inverted(g, f, x))
    }

    fn inverted(&self, g: usize, f: &Mat2, x: &[[f64; 2]]) -> SolidError {
        let p = self.gauss_position(g, x);
        SolidError::Inverted {
            gauss: g,
            x: p[0],
            y: p[1],
            jacobian: det2(f),
        }
    }

    /// Internal force f_int,Ii = Σ_g P_iJ(f_g) ∇φ̃_I,J w_g at trial positions
    /// `x` [m] (= ∂W/∂x with plain Gauss integration; with VCI see the module
    /// doc), written into `out` (length 2n, dofs (2I, 2I+1))
    /// [N/m]. Does not commit.
    pub fn internal_force(&mut self, x: &[[f64; 2]], out: &mut [f64]) -> Result<(), SolidError> {
        self.check_positions(x)?;
        if out.len() != 2 * self.len() {
            return Err(SolidError::Length {
                what: "internal force",
                got: out.len(),
                expected: 2 * self.len(),
            });
        }
        out.fill(0.0);
        let t = &self.efg.gauss_shapes;
        for g in 0..self.weight.len() {
            let f = self.step_gradient(g, x);
            let p = self.response(g, &f, x, false)?.p;
            let w = self.weight[g];
            for a in t.start[g]..t.start[g + 1] {
                let i = t.node[a];
                let d = self.test_grad[a];
                out[2 * i] += w * (p[0][0] * d[0] + p[0][1] * d[1]);
                out[2 * i + 1] += w * (p[1][0] * d[0] + p[1][1] * d[1]);
            }
        }
        Ok(())
    }

    /// Tangent stiffness K = ∂f_int/∂x at trial positions `x` [m] as triplets
    /// (row dof, col dof, value) [N/m²], appended to `out` (one entry per dof
    /// pair of particles sharing a Gauss point; no duplicates).
    pub fn tangent(
        &mut self,
        x: &[[f64; 2]],
        out: &mut Vec<(usize, usize, f64)>,
    ) -> Result<(), SolidError> {
        self.check_positions(x)?;
        if self.pattern_stale {
            self.pattern = PairPattern::build(self.len(), &self.efg);
            self.pattern_stale = false;
        }
        let mut values = std::mem::take(&mut self.pattern.values);
        values.fill([[0.0; 2]; 2]);
        let result = self.accumulate_tangent(x, &mut values);
        self.pattern.values = values;
        result?;
        let p = &self.pattern;
        out.reserve(4 * p.col.len());
        for i in 0..self.len() {
            for s in p.start[i]..p.start[i + 1] {
                let j = p.col[s];
                let v = &p.values[s];
                for r in 0..2 {
                    for c in 0..2 {
                        out.push((2 * i + r, 2 * j + c, v[r][c]));
                    }
                }
            }
        }
        Ok(())
    }

    /// K_(Ii)(Kk) += Σ_g ∇φ̃_I,J A_iJkL ∇φ_K,L w_g into the pair blocks.
    fn accumulate_tangent(&self, x: &[[f64; 2]], values: &mut [Mat2]) -> Result<(), SolidError> {
        let t = &self.efg.gauss_shapes;
        let mut next_slot = 0usize;
        for g in 0..self.weight.len() {
            let f = self.step_gradient(g, x);
            let a4 = self.response(g, &f, x, true)?.a;
            let w = self.weight[g];
            for a in t.start[g]..t.start[g + 1] {
                let dt = self.test_grad[a];
                // H_ikL = Σ_J ∇φ̃_I,J A_iJkL w.
                let mut h = [[[0.0; 2]; 2]; 2];
                for ii in 0..2 {
                    for k in 0..2 {
                        for l in 0..2 {
                            h[ii][k][l] = w * (dt[0] * a4[ii][0][k][l] + dt[1] * a4[ii][1][k][l]);
                        }
                    }
                }
                for b in t.start[g]..t.start[g + 1] {
                    let d = self.grad[b];
                    let blk = &mut values[self.pattern.slots[next_slot] as usize];
                    next_slot += 1;
                    for ii in 0..2 {
                        for k in 0..2 {
                            blk[ii][k] += h[ii][k][0] * d[0] + h[ii][k][1] * d[1];
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// Accepts `x` [m] as the new configuration. Atomic: on error nothing
    /// changes.
    ///
    /// Neo-Hooke (total Lagrangian): records x and F = Σ x_I ⊗ ∇₀φ_I.
    ///
    /// Hooke (updated Lagrangian, (3.3); Bathe 1996 §6.2.3): with the step
    /// gradient f = ∂x_{n+1}/∂x_n at each Gauss point,
    ///   S = σ_n + C : ½(fᵀf − I),   σ_{n+1} = f S fᵀ / det f,
    /// then the Gauss point moves with the interpolated motion
    /// (x_g = Σ φ_I x_I), its weight and gradients become det F_r · w_r and
    /// F_r⁻ᵀ∇_rφ (F_r = Σ x_I ⊗ ∇_rφ_I relative to the tables'
    /// configuration r); the energy accumulates W += Σ_g (σ_n : E + ½ E : C : E) w_g.
    /// When the strain since the last rebuild exceeds the rebuild threshold,
    /// the MLS tables and the VCI correction are rebuilt on the current
    /// particles, Gauss points and boundary (boundary points moved with the
    /// motion, normals and lengths by Nanson's formula n da = J F⁻ᵀ N dA).
    pub fn commit(&mut self, x: &[[f64; 2]]) -> Result<(), SolidError> {
        self.check_positions(x)?;
        let updated = self.material.model == MaterialModel::Hooke;
        let mut table_strain = 0.0f64;
        for g in 0..self.weight.len() {
            let f = self.step_gradient(g, x);
            if det2(&f).is_nan() || det2(&f) <= 0.0 {
                return Err(self.inverted(g, &f, x));
            }
            if updated {
                let ft = self.table_gradient(g, x);
                if det2(&ft).is_nan() || det2(&ft) <= 0.0 {
                    return Err(self.inverted(g, &ft, x));
                }
                table_strain = table_strain.max(max_abs_eigen_sym(&green_lagrange(&ft)));
            }
        }
        let rebuilt = if updated && table_strain > self.rebuild_strain {
            Some(self.moved_discretisation(x)?)
        } else {
            None
        };
        // From here on nothing fails.
        for g in 0..self.weight.len() {
            let f = self.step_gradient(g, x);
            match self.material.model {
                MaterialModel::NeoHooke => self.deformation[g] = f,
                MaterialModel::Hooke => {
                    let j = det2(&f);
                    // J > 0 checked above, so the response exists.
                    let Some(r) =
                        st_venant_kirchhoff(&f, &self.stress[g], self.mu, self.lambda, false)
                    else {
                        continue;
                    };
                    self.energy += r.w * self.weight[g];
                    // σ_{n+1} = P fᵀ / det f  (P = f S).
                    let mut sigma = [[0.0; 2]; 2];
                    for i in 0..2 {
                        for k in 0..2 {
                            sigma[i][k] = (r.p[i][0] * f[k][0] + r.p[i][1] * f[k][1]) / j;
                        }
                    }
                    // Exact symmetry (round-off of the two products).
                    let s01 = 0.5 * (sigma[0][1] + sigma[1][0]);
                    sigma[0][1] = s01;
                    sigma[1][0] = s01;
                    self.stress[g] = sigma;
                    self.deformation[g] = mat_mul(&f, &self.deformation[g]);
                    self.table_deformation[g] = self.table_gradient(g, x);
                    self.push_forward(g);
                }
            }
        }
        self.positions.copy_from_slice(x);
        if let Some(efg) = rebuilt {
            self.install_tables(efg);
        }
        Ok(())
    }

    /// Rebuilds the MLS tables on the committed configuration now
    /// (updated-Lagrangian Hooke; for neo-Hooke the reference tables are
    /// kept and this does nothing).
    pub fn rebuild_tables(&mut self) -> Result<(), SolidError> {
        if self.material.model == MaterialModel::NeoHooke {
            return Ok(());
        }
        let x = self.positions.clone();
        let efg = self.moved_discretisation(&x)?;
        self.install_tables(efg);
        Ok(())
    }

    /// The discretisation carried to configuration x: particles at x, Gauss
    /// points at Σ φ_I x_I with weights det f · w_g, boundary points moved
    /// with normals/lengths by Nanson; MLS tables and VCI rebuilt there.
    fn moved_discretisation(&self, x: &[[f64; 2]]) -> Result<EfgSolid, SolidError> {
        let gauss: Vec<GaussPoint> = (0..self.weight.len())
            .map(|g| GaussPoint {
                x: self.gauss_position(g, x),
                weight: self.weight[g] * det2(&self.step_gradient(g, x)),
            })
            .collect();
        let bt = &self.efg.boundary_shapes;
        let boundary: Vec<BoundaryPoint> = self
            .efg
            .boundary
            .iter()
            .enumerate()
            .map(|(b, bp)| {
                let mut p = [0.0; 2];
                let mut f = [[0.0; 2]; 2]; // relative to the tables' configuration
                for a in bt.start[b]..bt.start[b + 1] {
                    let xi = x[bt.node[a]];
                    let d = bt.grad[a];
                    for i in 0..2 {
                        p[i] += bt.phi[a] * xi[i];
                        f[i][0] += xi[i] * d[0];
                        f[i][1] += xi[i] * d[1];
                    }
                }
                let j = det2(&f);
                let fi = inv2(&f, j);
                // n da = J F⁻ᵀ N dA.
                let m = [
                    j * (fi[0][0] * bp.normal[0] + fi[1][0] * bp.normal[1]),
                    j * (fi[0][1] * bp.normal[0] + fi[1][1] * bp.normal[1]),
                ];
                let len = (m[0] * m[0] + m[1] * m[1]).sqrt();
                BoundaryPoint {
                    x: p,
                    normal: [m[0] / len, m[1] / len],
                    weight: bp.weight * len,
                }
            })
            .collect();
        let mut efg = self.efg.clone();
        efg.reconfigure(x.to_vec(), gauss, boundary, self.options.integration)?;
        Ok(efg)
    }

    fn install_tables(&mut self, efg: EfgSolid) {
        self.grad.clone_from(&efg.gauss_shapes.grad);
        self.test_grad.clone_from(&efg.gauss_shapes.test_grad);
        for (w, gp) in self.weight.iter_mut().zip(&efg.gauss) {
            *w = gp.weight;
        }
        self.table_deformation.fill([[1.0, 0.0], [0.0, 1.0]]);
        self.pattern_stale = true;
        self.efg = efg;
        self.rebuilds += 1;
    }

    /// Current area Σ_g J_g w_g⁰ [m²] of the committed configuration.
    pub fn area(&self) -> f64 {
        self.deformation
            .iter()
            .zip(&self.reference_weights)
            .map(|(f, w)| det2(f) * w)
            .sum()
    }

    /// Largest principal Green–Lagrange strain magnitude max_g |eig E_g|,
    /// E = ½(FᵀF − I), F of the committed configuration relative to the
    /// reference.
    pub fn max_strain(&self) -> f64 {
        self.deformation
            .iter()
            .map(|f| max_abs_eigen_sym(&green_lagrange(f)))
            .fold(0.0, f64::max)
    }

    /// Strain energy of the committed configuration [J/m]: Σ_g W(F_g) w_g⁰
    /// for neo-Hooke; for the updated-Lagrangian Hooke solid the work stored
    /// by the increments, Σ_steps Σ_g (σ_n : E + ½ E : C : E) w_g, whose
    /// derivative with respect to the trial positions is exactly f_int (equal
    /// to ½ ε : D : ε in the small-strain limit).
    pub fn strain_energy(&self) -> f64 {
        match self.material.model {
            MaterialModel::Hooke => self.energy,
            MaterialModel::NeoHooke => self
                .deformation
                .iter()
                .zip(&self.reference_weights)
                .map(|(f, w)| neo_hooke(f, self.mu, self.lambda, false).map_or(0.0, |r| r.w) * w)
                .sum(),
        }
    }

    /// Strain energy at trial positions x without committing [J/m]: the
    /// potential whose gradient is [`ElasticSolid::internal_force`].
    pub fn trial_strain_energy(&self, x: &[[f64; 2]]) -> Result<f64, SolidError> {
        self.check_positions(x)?;
        let mut total = match self.material.model {
            MaterialModel::Hooke => self.energy,
            MaterialModel::NeoHooke => 0.0,
        };
        for g in 0..self.weight.len() {
            let f = self.step_gradient(g, x);
            total += self.response(g, &f, x, false)?.w * self.weight[g];
        }
        Ok(total)
    }

    /// Cauchy stress σ at every Gauss point of the committed configuration
    /// [Pa] (in-plane components).
    pub fn cauchy_stress(&self) -> Vec<Mat2> {
        match self.material.model {
            MaterialModel::Hooke => self.stress.clone(),
            MaterialModel::NeoHooke => self
                .deformation
                .iter()
                .map(|f| {
                    let j = det2(f);
                    let p =
                        neo_hooke(f, self.mu, self.lambda, false).map_or([[0.0; 2]; 2], |r| r.p);
                    let mut s = [[0.0; 2]; 2];
                    for i in 0..2 {
                        for k in 0..2 {
                            s[i][k] = (p[i][0] * f[k][0] + p[i][1] * f[k][1]) / j;
                        }
                    }
                    s
                })
                .collect(),
        }
    }

    /// Positions Σ_I φ_I(X_g) x_I of the Gauss points in the committed
    /// configuration [m].
    pub fn gauss_positions(&self) -> Vec<[f64; 2]> {
        (0..self.weight.len())
            .map(|g| self.gauss_position(g, &self.positions))
            .collect()
    }

    /// Gauss weights of the committed configuration, J_g w_g⁰ [m²].
    pub fn gauss_weights(&self) -> Vec<f64> {
        self.deformation
            .iter()
            .zip(&self.reference_weights)
            .map(|(f, w)| det2(f) * w)
            .collect()
    }
}

#[inline]
fn mat_mul(a: &Mat2, b: &Mat2) -> Mat2 {
    [
        [
            a[0][0] * b[0][0] + a[0][1] * b[1][0],
            a[0][0] * b[0][1] + a[0][1] * b[1][1],
        ],
        [
            a[1][0] * b[0][0] + a[1][1] * b[1][0],
            a[1][0] * b[0][1] + a[1][1] * b[1][1],
        ],
    ]
}

/// Format version of [`SolidState`]; bumped on any change of its fields.
pub const SOLID_STATE_VERSION: u32 = 1;

/// Serialisable dynamic state of an [`ElasticSolid`] (FMU state of
/// Bifilm.fmu). Restoring it into a solid built from the same shape,
/// options and material reproduces internal force, tangent and energy bit
/// for bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolidState {
    /// [`SOLID_STATE_VERSION`].
    pub version: u32,
    /// The material (checked on restore).
    pub material: Material,
    /// Committed positions x_I [m].
    pub positions: Vec<[f64; 2]>,
    /// Updated-Lagrangian Hooke only: the per-Gauss-point history.
    pub updated_lagrangian: Option<UpdatedLagrangianState>,
}

/// History of the updated-Lagrangian Hooke solid (see [`SolidState`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UpdatedLagrangianState {
    /// Particle positions of the tables' configuration (last rebuild) [m].
    pub table_particles: Vec<[f64; 2]>,
    /// Gauss points of the tables' configuration: (x, y [m], weight [m²]).
    pub table_gauss: Vec<[f64; 3]>,
    /// Boundary points of the tables' configuration: (x, y [m], n_x, n_y, weight [m]).
    pub table_boundary: Vec<[f64; 5]>,
    /// Cauchy stress per Gauss point (σxx, σyy, σxy) [Pa].
    pub stress: Vec<[f64; 3]>,
    /// F relative to the reference per Gauss point (F11, F12, F21, F22).
    pub deformation: Vec<[f64; 4]>,
    /// F relative to the tables' configuration per Gauss point.
    pub table_deformation: Vec<[f64; 4]>,
    /// Accumulated strain energy [J/m].
    pub energy: f64,
    /// Table rebuilds so far.
    pub rebuilds: u64,
    /// Rebuild threshold.
    pub rebuild_strain: f64,
}

fn flat4(m: &Mat2) -> [f64; 4] {
    [m[0][0], m[0][1], m[1][0], m[1][1]]
}

fn unflat4(v: &[f64; 4]) -> Mat2 {
    [[v[0], v[1]], [v[2], v[3]]]
}

fn mismatch(
    what: &'static str,
    got: impl std::fmt::Debug,
    expected: impl std::fmt::Debug,
) -> SolidError {
    SolidError::StateMismatch {
        what,
        got: format!("{got:?}"),
        expected: format!("{expected:?}"),
    }
}

impl ElasticSolid {
    /// The dynamic state (module doc of [`SolidState`]).
    pub fn state(&self) -> SolidState {
        let updated_lagrangian =
            (self.material.model == MaterialModel::Hooke).then(|| UpdatedLagrangianState {
                table_particles: self.efg.particles.clone(),
                table_gauss: self
                    .efg
                    .gauss
                    .iter()
                    .map(|g| [g.x[0], g.x[1], g.weight])
                    .collect(),
                table_boundary: self
                    .efg
                    .boundary
                    .iter()
                    .map(|b| [b.x[0], b.x[1], b.normal[0], b.normal[1], b.weight])
                    .collect(),
                stress: self
                    .stress
                    .iter()
                    .map(|s| [s[0][0], s[1][1], s[0][1]])
                    .collect(),
                deformation: self.deformation.iter().map(flat4).collect(),
                table_deformation: self.table_deformation.iter().map(flat4).collect(),
                energy: self.energy,
                rebuilds: self.rebuilds as u64,
                rebuild_strain: self.rebuild_strain,
            });
        SolidState {
            version: SOLID_STATE_VERSION,
            material: self.material,
            positions: self.positions.clone(),
            updated_lagrangian,
        }
    }

    /// Restores a state taken from a solid of the same shape, options and
    /// material. Checks version, material and sizes; on error the solid is
    /// unchanged.
    pub fn restore(&mut self, state: &SolidState) -> Result<(), SolidError> {
        if state.version != SOLID_STATE_VERSION {
            return Err(mismatch("version", state.version, SOLID_STATE_VERSION));
        }
        if state.material != self.material {
            return Err(mismatch("material", state.material, self.material));
        }
        self.check_positions(&state.positions)?;
        let ng = self.weight.len();
        match (&state.updated_lagrangian, self.material.model) {
            (None, MaterialModel::NeoHooke) => self.commit(&state.positions),
            (Some(ul), MaterialModel::Hooke) => {
                let sizes = [
                    ("table particles", ul.table_particles.len(), self.len()),
                    ("table Gauss points", ul.table_gauss.len(), ng),
                    (
                        "table boundary points",
                        ul.table_boundary.len(),
                        self.efg.boundary.len(),
                    ),
                    ("stresses", ul.stress.len(), ng),
                    ("deformations", ul.deformation.len(), ng),
                    ("table deformations", ul.table_deformation.len(), ng),
                ];
                for (what, got, expected) in sizes {
                    if got != expected {
                        return Err(mismatch(what, got, expected));
                    }
                }
                if ul.rebuild_strain.is_nan() || ul.rebuild_strain < 0.0 {
                    return Err(mismatch("rebuild_strain", ul.rebuild_strain, ">= 0"));
                }
                // Rebuild the tables of the stored configuration (deterministic:
                // the same inputs give the same tables bit for bit).
                let mut efg = self.efg.clone();
                efg.reconfigure(
                    ul.table_particles.clone(),
                    ul.table_gauss
                        .iter()
                        .map(|g| GaussPoint {
                            x: [g[0], g[1]],
                            weight: g[2],
                        })
                        .collect(),
                    ul.table_boundary
                        .iter()
                        .map(|b| BoundaryPoint {
                            x: [b[0], b[1]],
                            normal: [b[2], b[3]],
                            weight: b[4],
                        })
                        .collect(),
                    self.options.integration,
                )?;
                self.pattern_stale = true;
                self.efg = efg;
                self.stress = ul
                    .stress
                    .iter()
                    .map(|s| [[s[0], s[2]], [s[2], s[1]]])
                    .collect();
                self.deformation = ul.deformation.iter().map(unflat4).collect();
                self.table_deformation = ul.table_deformation.iter().map(unflat4).collect();
                self.grad.clone_from(&self.efg.gauss_shapes.grad);
                self.test_grad.clone_from(&self.efg.gauss_shapes.test_grad);
                for g in 0..ng {
                    self.push_forward(g);
                }
                self.energy = ul.energy;
                self.rebuilds = ul.rebuilds as usize;
                self.rebuild_strain = ul.rebuild_strain;
                self.positions.clone_from(&state.positions);
                Ok(())
            }
            (got, _) => Err(mismatch(
                "updated-Lagrangian history present",
                got.is_some(),
                self.material.model == MaterialModel::Hooke,
            )),
        }
    }
}
