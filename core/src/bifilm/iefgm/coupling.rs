//! The IEFGM coupling stages over plain data (PHYSICS.md part B, thesis
//! (3.17)–(3.24)), each a function testable alone:
//!
//! * [`CouplingMap::build`]: MLS shape functions Φ_k(x_I) of the **fluid
//!   nodes** at every particle, neighbours from a [`CellList`] over the fluid nodes;
//! * [`interaction_force`] (3.3)/(3.7), [`distribute_force`] (3.19)–(3.21),
//!   [`interpolate_velocity`] (3.18), [`move_particles`] (3.22);
//! * [`RigidMotion::project`]: the mass-weighted least-squares rigid motion
//!   (translation and rotation), the generalisation of the thesis's average (3.24).
//!
//! Φ is the same matrix in distribution and interpolation: the coupling is
//! power-consistent and, by the partition of unity, Σ_k F_k = Σ_I F_I
//! (action–reaction). `docs/NUMERICS.md`, "IEFGM coupling".

use crate::numerics::mls::{shape_functions, MlsError, MlsScratch, MlsSupport};
use crate::numerics::neighbours::CellList;
use crate::numerics::node_mesh::NodeMesh;

/// MLS shape functions of the fluid nodes at the particles, CSR by particle.
#[derive(Debug, Clone, Default)]
pub struct CouplingMap {
    /// `start[I]..start[I+1]` are particle I's entries.
    pub start: Vec<usize>,
    /// Fluid node of each entry.
    pub node: Vec<usize>,
    /// Φ_k(x_I) of each entry.
    pub phi: Vec<f64>,
}

/// Failure to build the coupling map at one particle.
#[derive(Debug, Clone, PartialEq)]
pub struct MapError {
    /// Particle (or constraint point) index.
    pub particle: usize,
    /// Its position (m).
    pub position: [f64; 2],
    /// The MLS failure (names the point and the neighbour count).
    pub source: MlsError,
}

/// Local fluid spacing (m) at `x`: the larger side of the Q4 element that
/// contains it (clamped to the mesh).
pub fn local_spacing(mesh: &NodeMesh, x: [f64; 2]) -> f64 {
    let side = |c: &[f64], v: f64| -> f64 {
        let n = c.len() - 1;
        let i = c.partition_point(|&p| p <= v).clamp(1, n) - 1;
        c[i + 1] - c[i]
    };
    side(mesh.xs(), x[0]).max(side(mesh.ys(), x[1]))
}

impl CouplingMap {
    /// Φ_k(x_I) for all particles `x` (m): support radius
    /// `fluid_support`·[`local_spacing`] at each particle, neighbours from
    /// `cells` (a cell list over `nodes`, the fluid node coordinates).
    pub fn build(
        mesh: &NodeMesh,
        nodes: &[[f64; 2]],
        cells: &CellList,
        x: &[[f64; 2]],
        fluid_support: f64,
        neighbours: &mut Vec<usize>,
        scratch: &mut MlsScratch,
    ) -> Result<Self, MapError> {
        let mut map = CouplingMap {
            start: Vec::with_capacity(x.len() + 1),
            node: Vec::with_capacity(16 * x.len()),
            phi: Vec::with_capacity(16 * x.len()),
        };
        map.start.push(0);
        for (particle, &p) in x.iter().enumerate() {
            let support = MlsSupport::new(fluid_support, local_spacing(mesh, p));
            cells.within(p, support.radius(), neighbours);
            shape_functions(p, nodes, neighbours, &support, scratch).map_err(|source| {
                MapError {
                    particle,
                    position: p,
                    source,
                }
            })?;
            for (k, &node) in neighbours.iter().enumerate() {
                if scratch.phi[k] != 0.0 {
                    map.node.push(node);
                    map.phi.push(scratch.phi[k]);
                }
            }
            map.start.push(map.node.len());
        }
        Ok(map)
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.start.len().saturating_sub(1)
    }

    /// Whether the map has no particles.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Entries of particle `i`.
    pub fn entries(&self, i: usize) -> std::ops::Range<usize> {
        self.start[i]..self.start[i + 1]
    }

    /// Sorted fluid nodes with a non-zero Φ at some particle (the footprint).
    pub fn footprint(&self) -> Vec<usize> {
        let mut nodes = self.node.clone();
        nodes.sort_unstable();
        nodes.dedup();
        nodes
    }
}

/// (3.3)/(3.7) interaction force at each particle, the force the solid
/// region adds to the fluid (N/m):
///   F_I = −m̃_I a_I − f_int,I + m̃_I g,   m̃_I = (ρs − ρf) V_I,
/// with `excess_mass` m̃_I (kg/m), `acceleration` a_I (m/s²), `internal_force`
/// f_int (dofs (2I, 2I+1), N/m; `None` for a rigid body or a tracer) and
/// `gravity` g (m/s²). The uniform ρf g is absent by design (fluid.rs "Forces").
pub fn interaction_force(
    excess_mass: &[f64],
    acceleration: &[[f64; 2]],
    internal_force: Option<&[f64]>,
    gravity: [f64; 2],
    out: &mut [[f64; 2]],
) {
    for (i, f) in out.iter_mut().enumerate() {
        let m = excess_mass[i];
        for c in 0..2 {
            let fint = internal_force.map_or(0.0, |f| f[2 * i + c]);
            f[c] = -m * acceleration[i][c] - fint + m * gravity[c];
        }
    }
}

/// (3.19)–(3.21) nodal loads F_k = Σ_I Φ_k(x_I) F_I (N/m), written into
/// `nodal_load` (zeroed first; one entry per fluid node).
pub fn distribute_force(map: &CouplingMap, forces: &[[f64; 2]], nodal_load: &mut [[f64; 2]]) {
    for f in nodal_load.iter_mut() {
        *f = [0.0; 2];
    }
    for (i, fi) in forces.iter().enumerate() {
        for e in map.entries(i) {
            let k = map.node[e];
            nodal_load[k][0] += map.phi[e] * fi[0];
            nodal_load[k][1] += map.phi[e] * fi[1];
        }
    }
}

/// (3.18) particle velocities v_I = Σ_k Φ_k(x_I) v_k (m/s) from the
/// interleaved fluid nodal velocities `[vx0, vy0, vx1, …]`.
pub fn interpolate_velocity(map: &CouplingMap, fluid_velocity: &[f64], out: &mut [[f64; 2]]) {
    for (i, v) in out.iter_mut().enumerate() {
        *v = [0.0; 2];
        for e in map.entries(i) {
            let k = map.node[e];
            v[0] += map.phi[e] * fluid_velocity[2 * k];
            v[1] += map.phi[e] * fluid_velocity[2 * k + 1];
        }
    }
}

/// (3.22) x_I ← x_I + Δt v_I (m).
pub fn move_particles(x: &mut [[f64; 2]], v: &[[f64; 2]], dt: f64) {
    for (p, v) in x.iter_mut().zip(v) {
        p[0] += dt * v[0];
        p[1] += dt * v[1];
    }
}

/// A planar rigid motion: the velocity field V + ω × (x − c).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RigidMotion {
    /// Mass centroid c (m).
    pub centroid: [f64; 2],
    /// Translation velocity V of the centroid (m/s).
    pub velocity: [f64; 2],
    /// Angular velocity ω (rad/s, counter-clockwise).
    pub angular_velocity: f64,
    /// Total weight Σ m_I (kg/m).
    pub mass: f64,
    /// Polar moment J = Σ m_I |x_I − c|² (kg m).
    pub inertia: f64,
}

impl RigidMotion {
    /// Mass-weighted least-squares rigid motion of the particle velocities:
    /// minimises Σ_I m_I |v_I − V − ω × (x_I − c)|² with c the mass centroid,
    /// so V = Σ m v / Σ m and ω = Σ m (r × v) / Σ m |r|² (RᵀMR is diagonal about
    /// the centroid). This is P v, P = R(RᵀMR)⁻¹RᵀM; (3.24) keeps only V.
    pub fn project(mass: &[f64], x: &[[f64; 2]], v: &[[f64; 2]]) -> Self {
        let total: f64 = mass.iter().sum();
        let mut c = [0.0; 2];
        let mut vel = [0.0; 2];
        for ((m, p), u) in mass.iter().zip(x).zip(v) {
            for k in 0..2 {
                c[k] += m * p[k];
                vel[k] += m * u[k];
            }
        }
        for k in 0..2 {
            c[k] /= total;
            vel[k] /= total;
        }
        let (mut moment, mut inertia) = (0.0, 0.0);
        for ((m, p), u) in mass.iter().zip(x).zip(v) {
            let r = [p[0] - c[0], p[1] - c[1]];
            moment += m * (r[0] * (u[1] - vel[1]) - r[1] * (u[0] - vel[0]));
            inertia += m * (r[0] * r[0] + r[1] * r[1]);
        }
        let omega = if inertia > 0.0 { moment / inertia } else { 0.0 };
        Self {
            centroid: c,
            velocity: vel,
            angular_velocity: omega,
            mass: total,
            inertia,
        }
    }

    /// Velocity of the rigid field at `p` (m/s).
    pub fn velocity_at(&self, p: [f64; 2]) -> [f64; 2] {
        let r = [p[0] - self.centroid[0], p[1] - self.centroid[1]];
        [
            self.velocity[0] - self.angular_velocity * r[1],
            self.velocity[1] + self.angular_velocity * r[0],
        ]
    }

    /// Moves `x` rigidly over `dt`: exact rotation by ω Δt about the centroid
    /// and translation by V Δt (no spurious stretch, unlike (3.22) applied to a
    /// rotating field). Returns the new centroid.
    pub fn advance(&self, x: &mut [[f64; 2]], dt: f64) -> [f64; 2] {
        let (s, co) = (self.angular_velocity * dt).sin_cos();
        let c = self.centroid;
        let cn = [c[0] + dt * self.velocity[0], c[1] + dt * self.velocity[1]];
        for p in x.iter_mut() {
            let r = [p[0] - c[0], p[1] - c[1]];
            *p = [cn[0] + co * r[0] - s * r[1], cn[1] + s * r[0] + co * r[1]];
        }
        cn
    }
}

/// Particles after the move (e) of a step: positions x^{n+1} (m), velocities
/// v^{n+1} (m/s), rotation ωΔt (rad, rigid; 0 otherwise) and the non-rigid
/// fraction of the interpolated velocities (rigid; 0 otherwise).
#[derive(Debug, Clone, PartialEq)]
pub struct MovedParticles {
    /// Positions x^{n+1} (m).
    pub positions: Vec<[f64; 2]>,
    /// Velocities v^{n+1} (m/s).
    pub velocities: Vec<[f64; 2]>,
    /// Rotation ωΔt over the step (rad, counter-clockwise).
    pub rotation: f64,
    /// ‖(I − P)u‖ / ‖u‖ (mass-weighted RMS, [`non_rigid_fraction`]).
    pub non_rigid: f64,
}

/// Non-rigid fraction ‖u − r‖ / ‖u‖ (mass-weighted RMS, 0 for u = 0) of the
/// velocities `u` at `x` about the rigid motion `rigid` (the (I − P)u of (3.24)).
pub fn non_rigid_fraction(
    mass: &[f64],
    x: &[[f64; 2]],
    u: &[[f64; 2]],
    rigid: &RigidMotion,
) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for (i, ui) in u.iter().enumerate() {
        let r = rigid.velocity_at(x[i]);
        let d = [ui[0] - r[0], ui[1] - r[1]];
        num += mass[i] * (d[0] * d[0] + d[1] * d[1]);
        den += mass[i] * (ui[0] * ui[0] + ui[1] * ui[1]);
    }
    if den > 0.0 {
        (num / den).sqrt()
    } else {
        0.0
    }
}

/// Rigid projection and move ((3.24) generalised, (3.22)): P u, the
/// mass-weighted rigid motion of the interpolated velocities `u` at `x`; the
/// particles moved by its exact rotation and translation over `dt`, their
/// velocities that motion at the new positions.
pub fn rigid_step(mass: &[f64], x: &[[f64; 2]], u: &[[f64; 2]], dt: f64) -> MovedParticles {
    let rigid = RigidMotion::project(mass, x, u);
    MovedParticles {
        non_rigid: non_rigid_fraction(mass, x, u, &rigid),
        ..rigid_move(&rigid, x, dt)
    }
}

/// (3.22) for a rigid body: the particles `x` moved by the exact rotation
/// and translation of `motion` over `dt`, their velocities that motion at the
/// new positions (non-rigid fraction 0).
pub fn rigid_move(motion: &RigidMotion, x: &[[f64; 2]], dt: f64) -> MovedParticles {
    let mut positions = x.to_vec();
    let cn = motion.advance(&mut positions, dt);
    let moved = RigidMotion {
        centroid: cn,
        ..*motion
    };
    let velocities = positions.iter().map(|p| moved.velocity_at(*p)).collect();
    MovedParticles {
        positions,
        velocities,
        rotation: motion.angular_velocity * dt,
        non_rigid: 0.0,
    }
}

/// Action–reaction balance (3.19)–(3.21): the total Σ_I (F_I − (X u)_I) the
/// particles apply (`forces` F, `xu` the implicit part X u) against the total
/// Σ_k (F_k − (B v)_k) the fluid receives (`loads` F_k, `block` the dofs and
/// row-major B of the augmentation, `fluid_velocity` v interleaved). Returns
/// the particle total (N/m) and |difference|∞ / Σ_I (|F_I| + |(X u)_I|)
/// (0 when that sum is 0).
pub fn action_reaction(
    forces: &[[f64; 2]],
    xu: &[[f64; 2]],
    loads: &[[f64; 2]],
    block: Option<(&[usize], &[f64])>,
    fluid_velocity: &[f64],
) -> ([f64; 2], f64) {
    let mut particle_total = [0.0; 2];
    let mut scale = 0.0;
    for (f, g) in forces.iter().zip(xu) {
        for c in 0..2 {
            particle_total[c] += f[c] - g[c];
            scale += f[c].abs() + g[c].abs();
        }
    }
    let mut nodal_total = [0.0; 2];
    for f in loads {
        nodal_total[0] += f[0];
        nodal_total[1] += f[1];
    }
    if let Some((dofs, block)) = block {
        let nb = dofs.len();
        for a in 0..nb {
            let bv: f64 = (0..nb)
                .map(|b| block[a * nb + b] * fluid_velocity[dofs[b]])
                .sum();
            nodal_total[dofs[a] % 2] -= bv;
        }
    }
    let diff = (nodal_total[0] - particle_total[0])
        .abs()
        .max((nodal_total[1] - particle_total[1]).abs());
    let residual = if scale > 0.0 { diff / scale } else { 0.0 };
    (particle_total, residual)
}

/// Best-fit rotation angle (rad) of the current positions `x` against the
/// reference `x0`, mass weights `m`: the polar-decomposition angle of
/// Σ m (x − c)(X − C)ᵀ.
pub fn rotation_angle(mass: &[f64], x0: &[[f64; 2]], x: &[[f64; 2]]) -> f64 {
    let centroid = |p: &[[f64; 2]]| {
        let t: f64 = mass.iter().sum();
        let mut c = [0.0; 2];
        for (m, q) in mass.iter().zip(p) {
            c[0] += m * q[0] / t;
            c[1] += m * q[1] / t;
        }
        c
    };
    let (c0, c) = (centroid(x0), centroid(x));
    let mut a = [[0.0; 2]; 2];
    for ((m, p0), p) in mass.iter().zip(x0).zip(x) {
        let r0 = [p0[0] - c0[0], p0[1] - c0[1]];
        let r = [p[0] - c[0], p[1] - c[1]];
        for i in 0..2 {
            for j in 0..2 {
                a[i][j] += m * r[i] * r0[j];
            }
        }
    }
    (a[1][0] - a[0][1]).atan2(a[0][0] + a[1][1])
}

/// Footprint bookkeeping: block index of each fluid node (`usize::MAX` when
/// outside) and the sorted footprint dofs.
#[derive(Debug, Clone, Default)]
pub struct Footprint {
    /// Sorted footprint nodes.
    pub nodes: Vec<usize>,
    /// Sorted dofs (2k, 2k+1 of each node).
    pub dofs: Vec<usize>,
    /// Node → position in `nodes`.
    pub index: Vec<usize>,
}

impl Footprint {
    /// The footprint of `map` over `n_nodes` fluid nodes.
    pub fn new(map: &CouplingMap, n_nodes: usize) -> Self {
        Self::from_nodes(map.footprint(), n_nodes)
    }

    /// A block over the sorted node set `nodes` (a superset of the map's
    /// footprint; the extra nodes get zero rows and columns).
    pub fn from_nodes(nodes: Vec<usize>, n_nodes: usize) -> Self {
        let mut index = vec![usize::MAX; n_nodes];
        let mut dofs = Vec::with_capacity(2 * nodes.len());
        for (p, &k) in nodes.iter().enumerate() {
            index[k] = p;
            dofs.push(2 * k);
            dofs.push(2 * k + 1);
        }
        Self { nodes, dofs, index }
    }

    /// Block size (dofs).
    pub fn len(&self) -> usize {
        self.dofs.len()
    }

    /// Whether the footprint is empty.
    pub fn is_empty(&self) -> bool {
        self.dofs.is_empty()
    }
}

/// `nodes` (sorted) plus all grid nodes within `rings` rings of them, sorted.
pub fn pad_nodes(mesh: &NodeMesh, nodes: &[usize], rings: usize) -> Vec<usize> {
    let (nxn, nyn) = (mesh.nx() + 1, mesh.ny() + 1);
    let mut out = Vec::with_capacity(nodes.len() * 2);
    for &k in nodes {
        let (i, j) = mesh.node_ij(k);
        for jj in j.saturating_sub(rings)..=(j + rings).min(nyn - 1) {
            for ii in i.saturating_sub(rings)..=(i + rings).min(nxn - 1) {
                out.push(mesh.node(ii, jj));
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

/// Pulls a particle-dof operator X back to the fluid footprint:
/// B += Φᵀ X Φ, i.e. B[(k,c),(l,d)] += Σ Φ_k(x_I) X[(I,c),(J,d)] Φ_l(x_J), for X
/// given as triplets (row dof 2I+c, column dof 2J+d, value); B row-major over
/// the footprint dofs.
pub fn pull_back_triplets(
    map: &CouplingMap,
    fp: &Footprint,
    triplets: &[(usize, usize, f64)],
    block: &mut [f64],
) {
    let nb = fp.len();
    for &(r, s, v) in triplets {
        let (i, c) = (r / 2, r % 2);
        let (j, d) = (s / 2, s % 2);
        for a in map.entries(i) {
            let row = 2 * fp.index[map.node[a]] + c;
            let va = v * map.phi[a];
            for b in map.entries(j) {
                let col = 2 * fp.index[map.node[b]] + d;
                block[row * nb + col] += va * map.phi[b];
            }
        }
    }
}

/// B += Σ_I s_I Φ(x_I)ᵀ Φ(x_I) on both components: the pull-back of a
/// diagonal particle operator diag(s_I) (a lumped mass / Δt).
pub fn pull_back_diagonal(map: &CouplingMap, fp: &Footprint, s: &[f64], block: &mut [f64]) {
    let nb = fp.len();
    for (i, &si) in s.iter().enumerate() {
        for a in map.entries(i) {
            let ka = fp.index[map.node[a]];
            let va = si * map.phi[a];
            for b in map.entries(i) {
                let kb = fp.index[map.node[b]];
                let v = va * map.phi[b];
                block[(2 * ka) * nb + 2 * kb] += v;
                block[(2 * ka + 1) * nb + 2 * kb + 1] += v;
            }
        }
    }
}

/// u = Φᵀ w over the footprint dofs for a particle vector w (one [f64; 2] per
/// particle).
pub fn pull_back_vector(map: &CouplingMap, fp: &Footprint, w: &[[f64; 2]]) -> Vec<f64> {
    let mut u = vec![0.0; fp.len()];
    for (i, wi) in w.iter().enumerate() {
        for a in map.entries(i) {
            let k = fp.index[map.node[a]];
            u[2 * k] += map.phi[a] * wi[0];
            u[2 * k + 1] += map.phi[a] * wi[1];
        }
    }
    u
}

/// B += s u uᵀ (a rank-one update of the row-major block).
pub fn rank_one(block: &mut [f64], u: &[f64], s: f64) {
    let nb = u.len();
    for a in 0..nb {
        if u[a] == 0.0 {
            continue;
        }
        let sa = s * u[a];
        let row = &mut block[a * nb..(a + 1) * nb];
        for (r, ub) in row.iter_mut().zip(u) {
            *r += sa * ub;
        }
    }
}

/// The rigidity penalty pulled back to the fluid: B += (κ/Δt) Φᵀ M (I − P) Φ
/// with P the mass-weighted rigid projection about `rigid.centroid`
/// (M P = M R (RᵀMR)⁻¹ RᵀM, rank 3, RᵀMR = diag(m, m, J) about the centroid).
/// `mass` are the weights m_I (kg/m), `x` the particles.
pub fn pull_back_rigid_penalty(
    map: &CouplingMap,
    fp: &Footprint,
    mass: &[f64],
    x: &[[f64; 2]],
    rigid: &RigidMotion,
    kappa_over_dt: f64,
    block: &mut [f64],
) {
    let s: Vec<f64> = mass.iter().map(|m| kappa_over_dt * m).collect();
    pull_back_diagonal(map, fp, &s, block);
    let c = rigid.centroid;
    let tx: Vec<[f64; 2]> = mass.iter().map(|&m| [m, 0.0]).collect();
    let ty: Vec<[f64; 2]> = mass.iter().map(|&m| [0.0, m]).collect();
    let rot: Vec<[f64; 2]> = mass
        .iter()
        .zip(x)
        .map(|(&m, p)| [-m * (p[1] - c[1]), m * (p[0] - c[0])])
        .collect();
    for (w, norm) in [(tx, rigid.mass), (ty, rigid.mass), (rot, rigid.inertia)] {
        if norm > 0.0 {
            let u = pull_back_vector(map, fp, &w);
            rank_one(block, &u, -kappa_over_dt / norm);
        }
    }
}
