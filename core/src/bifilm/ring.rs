//! The ring bifilm of thesis ch. V (PHYSICS.md part B, "Cases"): an oxide bifilm
//! folded into a closed tube, in section an elongated ring — here a stadium annulus
//! (two straight walls joined by half-circles), `length` × `width` outside with a
//! wall `wall` thick, so the wall is of one thickness all round. [`Ring`] gives its
//! particles, `layers` rows across the wall; [`RingGauge`] measures the deformed
//! ring from the particles: the wall thickness (its minimum and maximum round the
//! ring) and the area the wall encloses — the bifilm's opening, which the chain feeds
//! back as pore origins.

use std::f64::consts::PI;

use crate::bifilm::efg::{BoundaryPoint, SolidShape};

/// A stadium annulus centred at `centre`, long axis along x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ring {
    /// Centre (m).
    pub centre: [f64; 2],
    /// Outer length along x (m).
    pub length: f64,
    /// Outer width along y (m), < `length`.
    pub width: f64,
    /// Wall thickness (m), < `width`/2.
    pub wall: f64,
    /// Particle rows across the wall (≥ 2).
    pub layers: usize,
}

impl Ring {
    /// The thesis's ring (ch. V): 1.2 mm × 0.2 mm outside, a 20 µm wall.
    pub fn thesis(centre: [f64; 2], layers: usize) -> Self {
        Self {
            centre,
            length: 1.2e-3,
            width: 0.2e-3,
            wall: 20e-6,
            layers,
        }
    }

    /// Half the straight part of the walls (m).
    fn half_straight(&self) -> f64 {
        0.5 * (self.length - self.width)
    }

    /// Radius of the wall's mid-line at the ends (m).
    fn mid_radius(&self) -> f64 {
        0.5 * (self.width - self.wall)
    }

    /// Offset of particle row `k` from the mid-line (m, outward positive): the
    /// centres of `layers` equal sub-layers of the wall.
    fn row_offset(&self, k: usize) -> f64 {
        self.wall * ((k as f64 + 0.5) / self.layers as f64 - 0.5)
    }

    /// Particles on row `k` (its perimeter over the spacing, at least 8).
    pub fn row_count(&self, k: usize) -> usize {
        let r = self.mid_radius() + self.row_offset(k);
        let perimeter = 4.0 * self.half_straight() + 2.0 * PI * r;
        ((perimeter / self.spacing()).round() as usize).max(8)
    }

    /// The point at arc length `s` ∈ [0, P) of the stadium of end radius `r`
    /// (counter-clockwise from the lower straight's left end) and its outward normal.
    fn stadium_point(&self, r: f64, s: f64) -> ([f64; 2], [f64; 2]) {
        let a = self.half_straight();
        let straight = 2.0 * a;
        let arc = PI * r;
        let [cx, cy] = self.centre;
        if s < straight {
            ([cx - a + s, cy - r], [0.0, -1.0])
        } else if s < straight + arc {
            let t = -0.5 * PI + (s - straight) / r;
            ([cx + a + r * t.cos(), cy + r * t.sin()], [t.cos(), t.sin()])
        } else if s < 2.0 * straight + arc {
            ([cx + a - (s - straight - arc), cy + r], [0.0, 1.0])
        } else {
            let t = 0.5 * PI + (s - 2.0 * straight - arc) / r;
            ([cx - a + r * t.cos(), cy + r * t.sin()], [t.cos(), t.sin()])
        }
    }

    /// Distance (m) from `p` to the straight spine [−a, a] × {0} (local frame).
    fn spine_distance(&self, p: [f64; 2]) -> f64 {
        let a = self.half_straight();
        let x = (p[0] - self.centre[0]).clamp(-a, a);
        (p[0] - self.centre[0] - x).hypot(p[1] - self.centre[1])
    }

    /// The area enclosed by the inner surface of the undeformed wall (m²).
    pub fn inner_area(&self) -> f64 {
        let r = 0.5 * self.width - self.wall;
        4.0 * self.half_straight() * r + PI * r * r
    }

    /// Checks the proportions; when they make no ring, which datum (`"length"`,
    /// `"width"`, `"wall"` or `"layers"`) and why.
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        if self.length <= self.width {
            return Err((
                "length",
                format!(
                    "a ring is longer than wide (length {} m, width {} m)",
                    self.length, self.width
                ),
            ));
        }
        if !(self.wall > 0.0 && 2.0 * self.wall < self.width) {
            return Err((
                "wall",
                format!(
                    "the wall ({} m) must be thinner than half the width ({} m)",
                    self.wall,
                    0.5 * self.width
                ),
            ));
        }
        if self.layers < 2 {
            return Err((
                "layers",
                format!(
                    "{} particle rows across the wall: need at least 2 to measure its thickness",
                    self.layers
                ),
            ));
        }
        Ok(())
    }
}

impl SolidShape for Ring {
    fn contains(&self, p: [f64; 2]) -> bool {
        (self.spine_distance(p) - self.mid_radius()).abs() <= 0.5 * self.wall
    }
    fn bounding_box(&self) -> ([f64; 2], [f64; 2]) {
        let (hx, hy) = (0.5 * self.length, 0.5 * self.width);
        let [cx, cy] = self.centre;
        ([cx - hx, cy - hy], [cx + hx, cy + hy])
    }
    /// t (4a + 2π r_mid): the outer stadium less the inner.
    fn area(&self) -> f64 {
        self.wall * (4.0 * self.half_straight() + 2.0 * PI * self.mid_radius())
    }
    fn spacing(&self) -> f64 {
        self.wall / self.layers as f64
    }
    /// Row 0 (innermost) to row `layers − 1`, each counter-clockwise from the
    /// lower straight's left end.
    fn particles(&self) -> Vec<[f64; 2]> {
        let mut out = Vec::new();
        for k in 0..self.layers {
            let r = self.mid_radius() + self.row_offset(k);
            let perimeter = 4.0 * self.half_straight() + 2.0 * PI * r;
            let n = self.row_count(k);
            // Rows staggered by half a spacing, no radial lines.
            let phase = if k % 2 == 1 { 0.5 } else { 0.0 };
            for j in 0..n {
                let s = perimeter * (j as f64 + phase) / n as f64;
                out.push(self.stadium_point(r, s).0);
            }
        }
        out
    }
    /// Midpoint rule on 4 intervals per boundary spacing, outer (normal outward)
    /// and inner (normal toward the spine) surfaces.
    fn boundary_quadrature(&self) -> Vec<BoundaryPoint> {
        let mut out = Vec::new();
        for (r, sign) in [
            (0.5 * self.width, 1.0),
            (0.5 * self.width - self.wall, -1.0),
        ] {
            let perimeter = 4.0 * self.half_straight() + 2.0 * PI * r;
            let n = ((4.0 * perimeter / self.spacing()).round() as usize).max(16);
            let w = perimeter / n as f64;
            for j in 0..n {
                let (x, normal) = self.stadium_point(r, w * (j as f64 + 0.5));
                out.push(BoundaryPoint {
                    x,
                    normal: [sign * normal[0], sign * normal[1]],
                    weight: w,
                });
            }
        }
        out
    }
}

/// What the gauge reads on a deformed ring.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RingMetrics {
    /// Thinnest wall round the ring (m).
    pub wall_min: f64,
    /// Thickest wall round the ring (m).
    pub wall_max: f64,
    /// Area enclosed by the wall's inner surface (m²).
    pub inner_area: f64,
    /// (A_in − A_in,0)/A_in,0: the opening (> 0) or closing of the bifilm.
    pub inner_area_change: f64,
}

/// Reads [`RingMetrics`] from the particles of a [`Ring`] (in its particle order).
#[derive(Debug, Clone, PartialEq)]
pub struct RingGauge {
    /// Particle index ranges of the innermost and outermost rows.
    inner: std::ops::Range<usize>,
    outer: std::ops::Range<usize>,
    /// Wall thickness over the distance of the two rows' mid-lines: n/(n − 1).
    row_to_wall: f64,
    /// Half a sub-layer (m): from the inner row to the inner surface.
    half_layer: f64,
    /// The enclosed area of the undeformed ring as the gauge measures it (m²).
    inner_area0: f64,
}

impl RingGauge {
    /// The gauge of `ring`'s particles at their initial positions.
    pub fn new(ring: &Ring) -> Self {
        let n = ring.layers;
        let inner = 0..ring.row_count(0);
        let outer_start: usize = (0..n - 1).map(|k| ring.row_count(k)).sum();
        let outer = outer_start..outer_start + ring.row_count(n - 1);
        let mut gauge = Self {
            inner,
            outer,
            row_to_wall: n as f64 / (n - 1) as f64,
            half_layer: 0.5 * ring.spacing(),
            inner_area0: 1.0,
        };
        gauge.inner_area0 = gauge.enclosed(&ring.particles());
        gauge
    }

    /// The area inside the inner surface (m²): the inner row's polygon (shoelace)
    /// grown by half a sub-layer along its perimeter (A + ℓ δ + π δ² for a convex
    /// offset; the ring's wall stays smooth at the row spacing).
    fn enclosed(&self, x: &[[f64; 2]]) -> f64 {
        let row = &x[self.inner.clone()];
        let (mut area, mut perimeter) = (0.0, 0.0);
        for (j, p) in row.iter().enumerate() {
            let q = row[(j + 1) % row.len()];
            area += p[0] * q[1] - q[0] * p[1];
            perimeter += (q[0] - p[0]).hypot(q[1] - p[1]);
        }
        let area = 0.5 * area.abs();
        let d = -self.half_layer;
        area + perimeter * d + PI * d * d
    }

    /// The metrics of the particles `x` (m).
    pub fn read(&self, x: &[[f64; 2]]) -> RingMetrics {
        let inner = &x[self.inner.clone()];
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for p in &x[self.outer.clone()] {
            let d = (0..inner.len())
                .map(|j| segment_distance(*p, inner[j], inner[(j + 1) % inner.len()]))
                .fold(f64::INFINITY, f64::min);
            lo = lo.min(d);
            hi = hi.max(d);
        }
        let inner_area = self.enclosed(x);
        RingMetrics {
            wall_min: lo * self.row_to_wall,
            wall_max: hi * self.row_to_wall,
            inner_area,
            inner_area_change: (inner_area - self.inner_area0) / self.inner_area0,
        }
    }
}

/// Distance (m) from `p` to the segment [a, b].
fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The particles fill the wall: each row at its offset, the rows' counts make the
    /// spacing, every particle inside the shape; the gauge reads the undeformed wall
    /// as the wall (1e-3: the inner row's chords on the end arcs, (h/r)²/8 ≈ 7e-4 at
    /// 4 rows) and no opening.
    #[test]
    fn the_thesis_ring_is_its_wall() {
        let ring = Ring::thesis([5e-3, 10e-3], 4);
        ring.check().unwrap();
        let x = ring.particles();
        assert!(x.iter().all(|&p| ring.contains(p)));
        let m = RingGauge::new(&ring).read(&x);
        assert!((m.wall_min - 20e-6).abs() < 1e-3 * 20e-6, "{m:?}");
        assert!((m.wall_max - 20e-6).abs() < 5e-3 * 20e-6, "{m:?}");
        assert_eq!(m.inner_area_change, 0.0);
        // The gauge's enclosed area against the exact inner stadium: the chords.
        let exact = ring.inner_area();
        assert!(
            (m.inner_area - exact).abs() < 1e-3 * exact,
            "{} vs {exact}",
            m.inner_area
        );
        // Area of the wall: t (4a + 2π r_mid) = 20 µm × 2.5655 mm.
        assert!((ring.area() - 20e-6 * (2.0e-3 + 2.0 * PI * 90e-6)).abs() < 1e-18);
    }

    /// Opening the ring by stretching it across (y × 1.2): the enclosed area grows by
    /// nearly 20 % (less the half sub-layer's offset, which does not stretch); the long
    /// walls, whose thickness lies along y, thicken by 20 %, the tips keep theirs.
    #[test]
    fn stretching_the_ring_across_opens_it() {
        let ring = Ring::thesis([0.0, 0.0], 3);
        let gauge = RingGauge::new(&ring);
        let x: Vec<[f64; 2]> = ring
            .particles()
            .iter()
            .map(|p| [p[0], 1.2 * p[1]])
            .collect();
        let m = gauge.read(&x);
        assert!(
            m.inner_area_change > 0.18 && m.inner_area_change < 0.21,
            "{m:?}"
        );
        assert!((m.wall_max - 1.2 * 20e-6).abs() < 0.01 * 20e-6, "{m:?}");
        assert!((m.wall_min - 20e-6).abs() < 0.01 * 20e-6, "{m:?}");
    }
}
