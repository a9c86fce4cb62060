//! Element-free Galerkin (EFG) discretisation of a 2D linear-elastic solid,
//! PHYSICS.md part B, thesis §3 (weak form (3.7), MLS (3.12)–(3.16)): small-strain
//! Hooke on the configuration the shape tables were built on.
//!
//! Pieces, each usable alone: shapes ([`SolidShape`]: [`Disk`], [`Square`]) giving the
//! particles, their spacing and a boundary quadrature; background Gauss cells (cut cells
//! keep their points inside the shape); the test-gradient correction
//! [`Integration::VariationallyConsistent`] (VCI: the linear patch test to round-off);
//! stiffness and mass ([`EfgSolid`], [`Hooke`]); Nitsche essential conditions. Particle
//! I owns dofs (2I, 2I+1) = (u_x, u_y) in m; Voigt order (ε_xx, ε_yy, γ_xy). The
//! large-deformation solid is [`crate::bifilm::solid::ElasticSolid`].
//!
//! Derivation and why (VCI, Nitsche): `docs/NUMERICS.md`, "EFG solid and VCI".

use crate::numerics::mls::{shape_functions, MlsError, MlsScratch, MlsSupport};
use crate::numerics::neighbours::{CellList, NeighbourError};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;
use thiserror::Error;

/// A point of a boundary quadrature: position [m], outward unit normal, weight [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryPoint {
    /// Position [m].
    pub x: [f64; 2],
    /// Outward unit normal.
    pub normal: [f64; 2],
    /// Arc-length weight [m].
    pub weight: f64,
}

/// A 2D solid shape: where it is, its particles and its boundary. Open: new
/// shapes (the ring-shaped bifilm of thesis ch. V) implement it.
pub trait SolidShape {
    /// Whether `p` [m] lies inside (closed set).
    fn contains(&self, p: [f64; 2]) -> bool;
    /// Axis-aligned bounding box (min, max) [m].
    fn bounding_box(&self) -> ([f64; 2], [f64; 2]);
    /// Exact area [m²].
    fn area(&self) -> f64;
    /// Nominal particle spacing h [m] (the h of d = d_max·h).
    fn spacing(&self) -> f64;
    /// Particle positions [m].
    fn particles(&self) -> Vec<[f64; 2]>;
    /// Quadrature of the boundary: ∮ f dΓ ≈ Σ_b f(x_b) w_b.
    fn boundary_quadrature(&self) -> Vec<BoundaryPoint>;
}

/// Disk of diameter `diameter` [m] centred at `centre`, particles on
/// `rings` concentric rings (ring k at radius kR/rings with 6k particles, plus
/// the centre: 1 + 3·rings·(rings + 1) particles, spacing ≈ R/rings).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disk {
    /// Centre [m].
    pub centre: [f64; 2],
    /// Diameter [m].
    pub diameter: f64,
    /// Number of particle rings (≥ 1).
    pub rings: usize,
}

impl Disk {
    /// The thesis disk (Table 3.1): d = 2 mm; 7 rings give 169 particles (the
    /// thesis's Delaunay set had 161), spacing h = 1/7 mm.
    pub fn thesis(centre: [f64; 2]) -> Self {
        Self {
            centre,
            diameter: 2.0e-3,
            rings: 7,
        }
    }
}

impl SolidShape for Disk {
    fn contains(&self, p: [f64; 2]) -> bool {
        let r = 0.5 * self.diameter;
        let (dx, dy) = (p[0] - self.centre[0], p[1] - self.centre[1]);
        dx * dx + dy * dy <= r * r
    }
    fn bounding_box(&self) -> ([f64; 2], [f64; 2]) {
        let r = 0.5 * self.diameter;
        (
            [self.centre[0] - r, self.centre[1] - r],
            [self.centre[0] + r, self.centre[1] + r],
        )
    }
    fn area(&self) -> f64 {
        0.25 * PI * self.diameter * self.diameter
    }
    fn spacing(&self) -> f64 {
        0.5 * self.diameter / self.rings as f64
    }
    fn particles(&self) -> Vec<[f64; 2]> {
        let mut p = vec![self.centre];
        let h = self.spacing();
        for k in 1..=self.rings {
            let n = 6 * k;
            let r = k as f64 * h;
            // Alternate rings are rotated by half a step to avoid radial lines.
            let phase = if k % 2 == 0 { PI / n as f64 } else { 0.0 };
            for j in 0..n {
                let t = phase + 2.0 * PI * j as f64 / n as f64;
                p.push([self.centre[0] + r * t.cos(), self.centre[1] + r * t.sin()]);
            }
        }
        p
    }
    /// Midpoint rule on 4 arcs per boundary particle (the integrands are
    /// smooth and periodic, so the rule converges fast).
    fn boundary_quadrature(&self) -> Vec<BoundaryPoint> {
        let n = 24 * self.rings.max(1);
        let r = 0.5 * self.diameter;
        (0..n)
            .map(|j| {
                let t = 2.0 * PI * (j as f64 + 0.5) / n as f64;
                let normal = [t.cos(), t.sin()];
                BoundaryPoint {
                    x: [
                        self.centre[0] + r * normal[0],
                        self.centre[1] + r * normal[1],
                    ],
                    normal,
                    weight: 2.0 * PI * r / n as f64,
                }
            })
            .collect()
    }
}

/// Axis-aligned square of side `side` [m], `per_side × per_side` particles on
/// a regular grid including the boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Square {
    /// Centre [m].
    pub centre: [f64; 2],
    /// Side [m].
    pub side: f64,
    /// Particles per side (≥ 2).
    pub per_side: usize,
}

impl Square {
    /// The thesis square (Table 3.1): 1.5 mm, 11 × 11 = 121 particles.
    pub fn thesis(centre: [f64; 2]) -> Self {
        Self {
            centre,
            side: 1.5e-3,
            per_side: 11,
        }
    }
}

/// 3-point Gauss–Legendre on [−1, 1]: (nodes, weights).
const GAUSS3: ([f64; 3], [f64; 3]) = (
    [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4],
    [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0],
);

impl SolidShape for Square {
    fn contains(&self, p: [f64; 2]) -> bool {
        let a = 0.5 * self.side;
        (p[0] - self.centre[0]).abs() <= a && (p[1] - self.centre[1]).abs() <= a
    }
    fn bounding_box(&self) -> ([f64; 2], [f64; 2]) {
        let a = 0.5 * self.side;
        (
            [self.centre[0] - a, self.centre[1] - a],
            [self.centre[0] + a, self.centre[1] + a],
        )
    }
    fn area(&self) -> f64 {
        self.side * self.side
    }
    fn spacing(&self) -> f64 {
        self.side / (self.per_side.max(2) - 1) as f64
    }
    fn particles(&self) -> Vec<[f64; 2]> {
        let (lo, _) = self.bounding_box();
        let h = self.spacing();
        let n = self.per_side.max(2);
        let mut p = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                p.push([lo[0] + i as f64 * h, lo[1] + j as f64 * h]);
            }
        }
        p
    }
    /// 3-point Gauss on each particle interval of each side.
    fn boundary_quadrature(&self) -> Vec<BoundaryPoint> {
        let (lo, hi) = self.bounding_box();
        let n = self.per_side.max(2) - 1;
        let h = self.spacing();
        let mut out = Vec::with_capacity(4 * n * 3);
        // (start, direction, normal) of each side, counter-clockwise.
        let sides = [
            ([lo[0], lo[1]], [1.0, 0.0], [0.0, -1.0]),
            ([hi[0], lo[1]], [0.0, 1.0], [1.0, 0.0]),
            ([hi[0], hi[1]], [-1.0, 0.0], [0.0, 1.0]),
            ([lo[0], hi[1]], [0.0, -1.0], [-1.0, 0.0]),
        ];
        for (start, dir, normal) in sides {
            for s in 0..n {
                for q in 0..3 {
                    let t = (s as f64 + 0.5 * (1.0 + GAUSS3.0[q])) * h;
                    out.push(BoundaryPoint {
                        x: [start[0] + t * dir[0], start[1] + t * dir[1]],
                        normal,
                        weight: 0.5 * h * GAUSS3.1[q],
                    });
                }
            }
        }
        out
    }
}

/// How the weak form is integrated over the background cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integration {
    /// Plain Gauss quadrature on the background cells (Bubnov–Galerkin, K
    /// symmetric; fails the patch test by the quadrature error).
    Gauss,
    /// Gauss plus the VCI test-gradient correction (module doc): exact patch test.
    VariationallyConsistent,
}

/// Discretisation options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EfgOptions {
    /// MLS support size d_max (d = d_max·h), 1.5–4.
    pub d_max: f64,
    /// Background cell side / particle spacing h.
    pub cell_factor: f64,
    /// Gauss points per cell direction, 1–5.
    pub gauss_order: usize,
    /// Integration scheme.
    pub integration: Integration,
}

impl Default for EfgOptions {
    /// d_max = 2.5, cells of side h with 4 × 4 Gauss points (Dolbow &
    /// Belytschko 1999: one cell per particle, 4 × 4 points), VCI.
    fn default() -> Self {
        Self {
            d_max: 2.5,
            cell_factor: 1.0,
            gauss_order: 4,
            integration: Integration::VariationallyConsistent,
        }
    }
}

/// Isotropic linear elasticity, plane strain (Hooke's law, small strain).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hooke {
    /// Young's modulus E [Pa].
    pub youngs_modulus: f64,
    /// Poisson's ratio ν (< 0.5).
    pub poisson: f64,
}

impl Hooke {
    /// Plane-strain D (Voigt, engineering shear):
    /// D = E/((1+ν)(1−2ν)) [[1−ν, ν, 0], [ν, 1−ν, 0], [0, 0, (1−2ν)/2]];
    /// returned as (D11, D12, D33) [Pa].
    pub fn d(&self) -> (f64, f64, f64) {
        let (e, nu) = (self.youngs_modulus, self.poisson);
        let c = e / ((1.0 + nu) * (1.0 - 2.0 * nu));
        (c * (1.0 - nu), c * nu, c * 0.5 * (1.0 - 2.0 * nu))
    }

    /// σ = D ε (Voigt (σ_xx, σ_yy, σ_xy)) [Pa].
    pub fn stress(&self, eps: [f64; 3]) -> [f64; 3] {
        let (d11, d12, d33) = self.d();
        [
            d11 * eps[0] + d12 * eps[1],
            d12 * eps[0] + d11 * eps[1],
            d33 * eps[2],
        ]
    }
}

/// Failure to build or evaluate the EFG discretisation.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum EfgError {
    /// An option is out of range.
    #[error("EFG option {name} = {value} is out of range ({range})")]
    Option {
        /// Option name.
        name: &'static str,
        /// Given value.
        value: f64,
        /// Allowed range.
        range: &'static str,
    },
    /// MLS failed at a quadrature or evaluation point.
    #[error("EFG shape functions at {location}: {source}")]
    Mls {
        /// Which point ("Gauss point 12", "boundary point 3", "point").
        location: String,
        /// The MLS error (names the coordinates and neighbour count).
        #[source]
        source: MlsError,
    },
    /// Neighbour search failed (non-finite particle positions, …).
    #[error(transparent)]
    Neighbours(#[from] NeighbourError),
    /// A particle's support contains no Gauss point: VCI undefined and the
    /// particle carries no stiffness.
    #[error(
        "particle {index} at ({x:.6e}, {y:.6e}) m has no Gauss point within its support \
         (refine the background cells or increase d_max)"
    )]
    EmptySupport {
        /// Particle index.
        index: usize,
        /// x [m].
        x: f64,
        /// y [m].
        y: f64,
    },
    /// A displacement vector of the wrong length.
    #[error("displacement vector has {got} entries, expected 2 x {particles} particles")]
    DofMismatch {
        /// Entries given.
        got: usize,
        /// Particle count.
        particles: usize,
    },
}

/// Shape functions at a set of points, CSR by point.
#[derive(Debug, Clone, Default)]
pub struct ShapeTable {
    /// `start[p]..start[p+1]` are point p's entries.
    pub start: Vec<usize>,
    /// Particle index of each entry.
    pub node: Vec<usize>,
    /// φ_I.
    pub phi: Vec<f64>,
    /// Trial gradient ∂φ_I/∂x, ∂φ_I/∂y [1/m].
    pub grad: Vec<[f64; 2]>,
    /// Test gradient (VCI-corrected, or equal to `grad`) [1/m].
    pub test_grad: Vec<[f64; 2]>,
}

impl ShapeTable {
    fn entries(&self, p: usize) -> std::ops::Range<usize> {
        self.start[p]..self.start[p + 1]
    }
}

/// An integration point of the background mesh: position [m], weight w·|J| [m²].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussPoint {
    /// Position [m].
    pub x: [f64; 2],
    /// Weight w_i w_j |J| [m²].
    pub weight: f64,
}

/// Scratch for point evaluations ([`EfgSolid::strain_at`]).
#[derive(Debug, Clone, Default)]
pub struct EfgScratch {
    neighbours: Vec<usize>,
    mls: MlsScratch,
}

/// The EFG solid: particles, background Gauss points, boundary quadrature
/// and the shape tables at both (reference configuration).
#[derive(Debug, Clone)]
pub struct EfgSolid {
    /// Particle positions [m].
    pub particles: Vec<[f64; 2]>,
    /// Particle spacing h [m].
    pub spacing: f64,
    /// MLS support.
    pub support: MlsSupport,
    /// Background Gauss points inside the shape.
    pub gauss: Vec<GaussPoint>,
    /// Boundary quadrature.
    pub boundary: Vec<BoundaryPoint>,
    /// Shape functions at the Gauss points.
    pub gauss_shapes: ShapeTable,
    /// Shape functions at the boundary points.
    pub boundary_shapes: ShapeTable,
    /// VCI correction ξ_I per particle [1/m] (zero for plain Gauss).
    pub vci: Vec<[f64; 2]>,
    cells: CellList,
}

/// Gauss–Legendre nodes and weights on [−1, 1], orders 1–5.
fn gauss_legendre(order: usize) -> (&'static [f64], &'static [f64]) {
    match order {
        1 => (&[0.0], &[2.0]),
        2 => (
            &[-0.577_350_269_189_625_8, 0.577_350_269_189_625_8],
            &[1.0, 1.0],
        ),
        3 => (&GAUSS3.0, &GAUSS3.1),
        4 => (
            &[
                -0.861_136_311_594_052_6,
                -0.339_981_043_584_856_3,
                0.339_981_043_584_856_3,
                0.861_136_311_594_052_6,
            ],
            &[
                0.347_854_845_137_453_9,
                0.652_145_154_862_546_1,
                0.652_145_154_862_546_1,
                0.347_854_845_137_453_9,
            ],
        ),
        _ => (
            &[
                -0.906_179_845_938_664,
                -0.538_469_310_105_683,
                0.0,
                0.538_469_310_105_683,
                0.906_179_845_938_664,
            ],
            &[
                0.236_926_885_056_189_1,
                0.478_628_670_499_366_5,
                0.568_888_888_888_888_9,
                0.478_628_670_499_366_5,
                0.236_926_885_056_189_1,
            ],
        ),
    }
}

/// 2×2 block aᵀ-side contraction used by K and the Nitsche terms:
/// Bᵀ(a, b) D B(c, e) with B(c, e) = [[c, 0], [0, e], [e, c]] (Voigt), i.e. the
/// force on (x, y) from a unit (u_x, u_y) for test gradient (a, b) and trial
/// gradient (c, e); with (a, b) = n it is the traction N D B.
#[inline]
fn btdb(a: f64, b: f64, c: f64, e: f64, d: (f64, f64, f64)) -> [[f64; 2]; 2] {
    let (d11, d12, d33) = d;
    [
        [a * d11 * c + b * d33 * e, a * d12 * e + b * d33 * c],
        [b * d12 * c + a * d33 * e, b * d11 * e + a * d33 * c],
    ]
}

impl EfgSolid {
    /// Particles, background Gauss points and shape tables for `shape`.
    pub fn new(shape: &dyn SolidShape, options: &EfgOptions) -> Result<Self, EfgError> {
        let check = |name, value: f64, ok: bool, range| {
            if ok {
                Ok(())
            } else {
                Err(EfgError::Option { name, value, range })
            }
        };
        check(
            "d_max",
            options.d_max,
            options.d_max.is_finite() && options.d_max >= 1.0 && options.d_max <= 6.0,
            "1 to 6",
        )?;
        check(
            "cell_factor",
            options.cell_factor,
            options.cell_factor.is_finite() && options.cell_factor > 0.05,
            "> 0.05",
        )?;
        check(
            "gauss_order",
            options.gauss_order as f64,
            (1..=5).contains(&options.gauss_order),
            "1 to 5",
        )?;
        let particles = shape.particles();
        let spacing = shape.spacing();
        let support = MlsSupport::new(options.d_max, spacing);
        let cells = CellList::new(&particles, support.radius())?;
        let gauss =
            background_gauss_points(shape, options.cell_factor * spacing, options.gauss_order);
        let boundary = shape.boundary_quadrature();
        let mut solid = Self {
            particles,
            spacing,
            support,
            gauss,
            boundary,
            gauss_shapes: ShapeTable::default(),
            boundary_shapes: ShapeTable::default(),
            vci: Vec::new(),
            cells,
        };
        solid.shape_tables(options.integration)?;
        Ok(solid)
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.particles.len()
    }

    /// Whether there are no particles.
    pub fn is_empty(&self) -> bool {
        self.particles.is_empty()
    }

    /// Area integrated by the Gauss points, Σ_g w_g [m²] (differs from the
    /// shape's area by the cut-cell error).
    pub fn integrated_area(&self) -> f64 {
        self.gauss.iter().map(|g| g.weight).sum()
    }

    /// Moves the discretisation to a new configuration (updated Lagrangian:
    /// particles, Gauss points and boundary points carried by the motion) and
    /// rebuilds the neighbour cells, the shape tables and the VCI correction
    /// there. The support radius d = d_max·h is kept.
    pub fn reconfigure(
        &mut self,
        particles: Vec<[f64; 2]>,
        gauss: Vec<GaussPoint>,
        boundary: Vec<BoundaryPoint>,
        integration: Integration,
    ) -> Result<(), EfgError> {
        self.cells = CellList::new(&particles, self.support.radius())?;
        self.particles = particles;
        self.gauss = gauss;
        self.boundary = boundary;
        self.shape_tables(integration)
    }

    /// (Re)builds the shape tables at the Gauss and boundary points for the
    /// current particle positions, and the VCI correction.
    pub fn shape_tables(&mut self, integration: Integration) -> Result<(), EfgError> {
        let gx: Vec<[f64; 2]> = self.gauss.iter().map(|g| g.x).collect();
        let bx: Vec<[f64; 2]> = self.boundary.iter().map(|b| b.x).collect();
        self.gauss_shapes = self.table(&gx, "Gauss point")?;
        self.boundary_shapes = self.table(&bx, "boundary point")?;
        let n = self.particles.len();
        self.vci = vec![[0.0; 2]; n];
        if integration == Integration::Gauss {
            return Ok(());
        }
        // ξ_I = (Σ_b φ_I n w_b − Σ_g ∇φ_I w_g) / Σ_{g∈supp I} w_g.
        let mut target = vec![[0.0f64; 2]; n];
        let mut measure = vec![0.0f64; n];
        for (b, bp) in self.boundary.iter().enumerate() {
            for k in self.boundary_shapes.entries(b) {
                let i = self.boundary_shapes.node[k];
                let f = self.boundary_shapes.phi[k] * bp.weight;
                target[i][0] += f * bp.normal[0];
                target[i][1] += f * bp.normal[1];
            }
        }
        for (g, gp) in self.gauss.iter().enumerate() {
            for k in self.gauss_shapes.entries(g) {
                let i = self.gauss_shapes.node[k];
                let gr = self.gauss_shapes.grad[k];
                target[i][0] -= gr[0] * gp.weight;
                target[i][1] -= gr[1] * gp.weight;
                measure[i] += gp.weight;
            }
        }
        for i in 0..n {
            if measure[i] <= 0.0 {
                return Err(EfgError::EmptySupport {
                    index: i,
                    x: self.particles[i][0],
                    y: self.particles[i][1],
                });
            }
            self.vci[i] = [target[i][0] / measure[i], target[i][1] / measure[i]];
        }
        let t = &mut self.gauss_shapes;
        for k in 0..t.node.len() {
            let xi = self.vci[t.node[k]];
            t.test_grad[k] = [t.grad[k][0] + xi[0], t.grad[k][1] + xi[1]];
        }
        Ok(())
    }

    fn table(&self, points: &[[f64; 2]], what: &str) -> Result<ShapeTable, EfgError> {
        let mut t = ShapeTable {
            start: vec![0],
            ..Default::default()
        };
        let mut s = EfgScratch::default();
        for (p, &x) in points.iter().enumerate() {
            self.cells
                .within(x, self.support.radius(), &mut s.neighbours);
            shape_functions(x, &self.particles, &s.neighbours, &self.support, &mut s.mls).map_err(
                |source| EfgError::Mls {
                    location: format!("{what} {p}"),
                    source,
                },
            )?;
            for (k, &i) in s.neighbours.iter().enumerate() {
                t.node.push(i);
                t.phi.push(s.mls.phi[k]);
                let g = [s.mls.dphi_dx[k], s.mls.dphi_dy[k]];
                t.grad.push(g);
                t.test_grad.push(g);
            }
            t.start.push(t.node.len());
        }
        Ok(t)
    }

    /// Stiffness K = Σ_g B̃ᵀ D B w_g (weak form (3.7), ∫∇δu : σ), dense
    /// 2n × 2n [N/m]. Symmetric for [`Integration::Gauss`].
    pub fn stiffness(&self, material: &Hooke) -> DMatrix<f64> {
        let n = 2 * self.particles.len();
        let d = material.d();
        let mut k = DMatrix::<f64>::zeros(n, n);
        let t = &self.gauss_shapes;
        for (g, gp) in self.gauss.iter().enumerate() {
            for a in t.entries(g) {
                let i = t.node[a];
                let [ta, tb] = t.test_grad[a];
                for b in t.entries(g) {
                    let j = t.node[b];
                    let [c, e] = t.grad[b];
                    let blk = btdb(ta, tb, c, e, d);
                    for r in 0..2 {
                        for s in 0..2 {
                            k[(2 * i + r, 2 * j + s)] += gp.weight * blk[r][s];
                        }
                    }
                }
            }
        }
        k
    }

    /// Internal force f_int,I = Σ_g B̃_Iᵀ σ(ε(x_g)) w_g [N/m] (the ∫∇δu : σ term
    /// of (3.7)), matrix-free, written into `out` (length 2n); equals K·u for
    /// Hooke. This is what an explicit step needs; no allocation.
    pub fn internal_force(
        &self,
        material: &Hooke,
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), EfgError> {
        self.check_dofs(u)?;
        self.check_dofs(out)?;
        out.fill(0.0);
        let t = &self.gauss_shapes;
        for (g, gp) in self.gauss.iter().enumerate() {
            let mut e = [0.0; 3];
            for a in t.entries(g) {
                let i = t.node[a];
                let [c, d] = t.grad[a];
                e[0] += c * u[2 * i];
                e[1] += d * u[2 * i + 1];
                e[2] += d * u[2 * i] + c * u[2 * i + 1];
            }
            let sig = material.stress(e);
            for a in t.entries(g) {
                let i = t.node[a];
                let [c, d] = t.test_grad[a];
                // B̃ᵀσ = (φ̃_,x σ_xx + φ̃_,y σ_xy, φ̃_,x σ_xy + φ̃_,y σ_yy).
                out[2 * i] += gp.weight * (c * sig[0] + d * sig[2]);
                out[2 * i + 1] += gp.weight * (c * sig[2] + d * sig[1]);
            }
        }
        Ok(())
    }

    /// Nitsche's method for u = ḡ(x) on the boundary points where
    /// `on_dirichlet` holds, added to K and f:
    ///   K_IJ += −∮ φ_I N D B_J − ∮ (N D B_I)ᵀ φ_J + β ∮ φ_I φ_J I,
    ///   f_I  += −∮ (N D B_I)ᵀ ḡ + β ∮ φ_I ḡ,
    /// N = [[n_x, 0, n_y], [0, n_y, n_x]]. Consistent: the exact solution
    /// satisfies it for any β; stable for β ≳ c·E/h (β [Pa/m]).
    pub fn nitsche_dirichlet(
        &self,
        material: &Hooke,
        beta: f64,
        on_dirichlet: impl Fn(&BoundaryPoint) -> bool,
        g: impl Fn([f64; 2]) -> [f64; 2],
        k: &mut DMatrix<f64>,
        f: &mut DVector<f64>,
    ) {
        let d = material.d();
        let t = &self.boundary_shapes;
        for (b, bp) in self.boundary.iter().enumerate() {
            if !on_dirichlet(bp) {
                continue;
            }
            let w = bp.weight;
            let [nx, ny] = bp.normal;
            let gb = g(bp.x);
            for a in t.entries(b) {
                let i = t.node[a];
                let phi_i = t.phi[a];
                let [ci, ei] = t.grad[a];
                let ti = btdb(nx, ny, ci, ei, d); // traction of unit u_I
                for r in 0..2 {
                    f[2 * i + r] +=
                        w * (beta * phi_i * gb[r] - (ti[0][r] * gb[0] + ti[1][r] * gb[1]));
                }
                for c in t.entries(b) {
                    let j = t.node[c];
                    let phi_j = t.phi[c];
                    let [cj, ej] = t.grad[c];
                    let tj = btdb(nx, ny, cj, ej, d);
                    for r in 0..2 {
                        for s in 0..2 {
                            let pen = if r == s { beta * phi_i * phi_j } else { 0.0 };
                            k[(2 * i + r, 2 * j + s)] +=
                                w * (pen - phi_i * tj[r][s] - ti[s][r] * phi_j);
                        }
                    }
                }
            }
        }
    }

    /// Load of a boundary traction t(x, n) [Pa]: f_I = ∮ φ_I t dΓ [N/m].
    pub fn traction_load(&self, traction: impl Fn([f64; 2], [f64; 2]) -> [f64; 2]) -> DVector<f64> {
        let mut f = DVector::zeros(2 * self.particles.len());
        let t = &self.boundary_shapes;
        for (b, bp) in self.boundary.iter().enumerate() {
            let tr = traction(bp.x, bp.normal);
            for a in t.entries(b) {
                let i = t.node[a];
                f[2 * i] += bp.weight * t.phi[a] * tr[0];
                f[2 * i + 1] += bp.weight * t.phi[a] * tr[1];
            }
        }
        f
    }

    /// Load of a body force b(x) [N/m³]: f_I = Σ_g φ_I b(x_g) w_g [N/m]; the
    /// gravity term ∫ δu·(ρs − ρf) g of (3.7) is b = (ρs − ρf) g.
    pub fn body_force_load(&self, b: impl Fn([f64; 2]) -> [f64; 2]) -> DVector<f64> {
        let mut f = DVector::zeros(2 * self.particles.len());
        let t = &self.gauss_shapes;
        for (g, gp) in self.gauss.iter().enumerate() {
            let bg = b(gp.x);
            for a in t.entries(g) {
                let i = t.node[a];
                f[2 * i] += gp.weight * t.phi[a] * bg[0];
                f[2 * i + 1] += gp.weight * t.phi[a] * bg[1];
            }
        }
        f
    }

    /// Displacement u^h(x_g) = Σ_I φ_I(x_g) u_I [m] at every Gauss point (not
    /// u_I: MLS does not interpolate).
    pub fn displacement_at_gauss(&self, u: &[f64]) -> Result<Vec<[f64; 2]>, EfgError> {
        self.check_dofs(u)?;
        let t = &self.gauss_shapes;
        Ok((0..self.gauss.len())
            .map(|g| {
                let mut v = [0.0; 2];
                for a in t.entries(g) {
                    let i = t.node[a];
                    v[0] += t.phi[a] * u[2 * i];
                    v[1] += t.phi[a] * u[2 * i + 1];
                }
                v
            })
            .collect())
    }

    /// Consistent mass per direction, M_IJ = Σ_g ρ φ_I φ_J w_g [kg/m], n × n
    /// (the same block for u_x and u_y). In (3.7) ρ is the excess density ρs − ρf.
    pub fn consistent_mass(&self, density: f64) -> DMatrix<f64> {
        let n = self.particles.len();
        let mut m = DMatrix::zeros(n, n);
        let t = &self.gauss_shapes;
        for (g, gp) in self.gauss.iter().enumerate() {
            for a in t.entries(g) {
                for b in t.entries(g) {
                    m[(t.node[a], t.node[b])] += density * gp.weight * t.phi[a] * t.phi[b];
                }
            }
        }
        m
    }

    /// Row-sum lumped mass m_I = Σ_J M_IJ = Σ_g ρ φ_I w_g (Σ_J φ_J = 1) [kg/m].
    pub fn lumped_mass(&self, density: f64) -> Vec<f64> {
        let mut m = vec![0.0; self.particles.len()];
        let t = &self.gauss_shapes;
        for (g, gp) in self.gauss.iter().enumerate() {
            for a in t.entries(g) {
                m[t.node[a]] += density * gp.weight * t.phi[a];
            }
        }
        m
    }

    fn check_dofs(&self, u: &[f64]) -> Result<(), EfgError> {
        if u.len() == 2 * self.particles.len() {
            Ok(())
        } else {
            Err(EfgError::DofMismatch {
                got: u.len(),
                particles: self.particles.len(),
            })
        }
    }

    /// Small strain ε = Σ_I B_I u_I (Voigt, engineering shear) at every Gauss point.
    pub fn strain_at_gauss(&self, u: &[f64]) -> Result<Vec<[f64; 3]>, EfgError> {
        self.check_dofs(u)?;
        let t = &self.gauss_shapes;
        Ok((0..self.gauss.len())
            .map(|g| {
                let mut e = [0.0; 3];
                for a in t.entries(g) {
                    let i = t.node[a];
                    let [c, d] = t.grad[a];
                    e[0] += c * u[2 * i];
                    e[1] += d * u[2 * i + 1];
                    e[2] += d * u[2 * i] + c * u[2 * i + 1];
                }
                e
            })
            .collect())
    }

    /// Small strain at an arbitrary point `x` [m] from particle displacements.
    pub fn strain_at(
        &self,
        x: [f64; 2],
        u: &[f64],
        scratch: &mut EfgScratch,
    ) -> Result<[f64; 3], EfgError> {
        self.check_dofs(u)?;
        self.cells
            .within(x, self.support.radius(), &mut scratch.neighbours);
        shape_functions(
            x,
            &self.particles,
            &scratch.neighbours,
            &self.support,
            &mut scratch.mls,
        )
        .map_err(|source| EfgError::Mls {
            location: "point".into(),
            source,
        })?;
        let mut e = [0.0; 3];
        for (k, &i) in scratch.neighbours.iter().enumerate() {
            let (c, d) = (scratch.mls.dphi_dx[k], scratch.mls.dphi_dy[k]);
            e[0] += c * u[2 * i];
            e[1] += d * u[2 * i + 1];
            e[2] += d * u[2 * i] + c * u[2 * i + 1];
        }
        Ok(e)
    }
}

/// Gauss points of uniform square cells of side `cell` [m] covering the
/// bounding box of `shape`; only the points inside the shape are kept (cut
/// cells keep their inside points with full weights).
pub fn background_gauss_points(shape: &dyn SolidShape, cell: f64, order: usize) -> Vec<GaussPoint> {
    let (lo, hi) = shape.bounding_box();
    let nx = (((hi[0] - lo[0]) / cell).ceil() as usize).max(1);
    let ny = (((hi[1] - lo[1]) / cell).ceil() as usize).max(1);
    // Centre the cell grid on the box so the cut is symmetric.
    let ox = 0.5 * (lo[0] + hi[0]) - 0.5 * nx as f64 * cell;
    let oy = 0.5 * (lo[1] + hi[1]) - 0.5 * ny as f64 * cell;
    let (xi, wi) = gauss_legendre(order);
    let jac = 0.25 * cell * cell;
    let mut out = Vec::new();
    for cj in 0..ny {
        for ci in 0..nx {
            for (q, &eta) in xi.iter().enumerate() {
                for (p, &zeta) in xi.iter().enumerate() {
                    let x = [
                        ox + (ci as f64 + 0.5 * (1.0 + zeta)) * cell,
                        oy + (cj as f64 + 0.5 * (1.0 + eta)) * cell,
                    ];
                    if shape.contains(x) {
                        out.push(GaussPoint {
                            x,
                            weight: wi[p] * wi[q] * jac,
                        });
                    }
                }
            }
        }
    }
    out
}
