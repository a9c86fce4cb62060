//! What the speed/accuracy presets ([`Preset`]) mean for the bifilm model.
//!
//! | preset   | elements, long side | 10 × 20 mm box | disk rings (particles) | square per side | d_max solid / fluid | Gauss | max step | safety | fluid solve |
//! |----------|-----|----------|----------|----|-----------|---|---------|-----|--------------------|
//! | fast     | 41  | 21 × 41  | 5 (91)   | 8  | 2.0 / 2.0 | 2 | 2e-3 s  | 0.8 | linearised         |
//! | balanced | 81  | 41 × 81 (Table 3.1) | 7 (169) | 11 (121) | 2.5 / 2.0 | 4 | 1e-3 s | 0.5 | linearised |
//! | accurate | 161 | 81 × 161 | 10 (331) | 16 | 2.5 / 2.0 | 4 | 2.5e-4 s| 0.5 | Picard to 1e-8     |
//!
//! A ring (ch. V) has 2 / 3 / 4 particle rows across its wall (fast / balanced /
//! accurate), each row at the wall's thickness over the rows as spacing.
//!
//! With `refinement.levels` > 0 the refined patch reaches `refinement_margin` base cells
//! beyond the solid's box: 1.5 (fast), 2 (balanced), 3 (accurate) — the MLS support of
//! the coupling (2 fine spacings) and the near field of the body inside the fine cells;
//! the levels themselves are the scene's (they follow from the solid's size).
//!
//! The longer side gets `cells_long` elements, the shorter side in proportion (the
//! thesis box is 41 × 81 at balanced); the internal step is the smallest of `max_step`
//! and `safety` × the scheme's stability limit; the fluid is solved once per step
//! except at accurate. The balanced numbers are those of the Table 3.1 rigid-disk study
//! ([`crate::verification::disk::DiskCase::table_3_1`]). Explicit keys always win.
//! Why: `docs/NUMERICS.md`, "Bifilm presets".

use crate::config::Preset;

use super::config::NonlinearKind;

/// The numbers a preset stands for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BifilmPresetRule {
    /// Fluid elements along the longer side of the domain.
    pub cells_long: usize,
    /// Disk particle rings.
    pub rings: usize,
    /// Square particles per side.
    pub per_side: usize,
    /// Ring particle rows across the wall.
    pub layers: usize,
    /// Solid MLS support factor d_max.
    pub solid_support: f64,
    /// Gauss points per background-cell direction.
    pub gauss_order: usize,
    /// Fluid-node MLS support factor of the coupling.
    pub fluid_support: f64,
    /// Internal step bound (s).
    pub max_step: f64,
    /// Fraction of the stability limit.
    pub safety: f64,
    /// Fluid nonlinear treatment.
    pub nonlinear: NonlinearKind,
    /// Picard tolerance.
    pub fluid_tolerance: f64,
    /// Picard cap.
    pub fluid_max_iterations: usize,
    /// Base cells between the solid's box and the refined patch's edge (scenes with
    /// `refinement.levels` > 0).
    pub refinement_margin: f64,
}

/// The rule of `preset`.
pub fn rule(preset: Preset) -> BifilmPresetRule {
    match preset {
        Preset::Fast => BifilmPresetRule {
            cells_long: 41,
            rings: 5,
            per_side: 8,
            layers: 2,
            solid_support: 2.0,
            gauss_order: 2,
            fluid_support: 2.0,
            max_step: 2e-3,
            safety: 0.8,
            nonlinear: NonlinearKind::Linearised,
            fluid_tolerance: 1e-6,
            fluid_max_iterations: 30,
            refinement_margin: 1.5,
        },
        Preset::Balanced => BifilmPresetRule {
            cells_long: 81,
            rings: 7,
            per_side: 11,
            layers: 3,
            solid_support: 2.5,
            gauss_order: 4,
            fluid_support: 2.0,
            max_step: 1e-3,
            safety: 0.5,
            nonlinear: NonlinearKind::Linearised,
            fluid_tolerance: 1e-7,
            fluid_max_iterations: 50,
            refinement_margin: 2.0,
        },
        Preset::Accurate => BifilmPresetRule {
            cells_long: 161,
            rings: 10,
            per_side: 16,
            layers: 4,
            solid_support: 2.5,
            gauss_order: 4,
            fluid_support: 2.0,
            max_step: 2.5e-4,
            safety: 0.5,
            nonlinear: NonlinearKind::Picard,
            fluid_tolerance: 1e-8,
            fluid_max_iterations: 100,
            refinement_margin: 3.0,
        },
    }
}

impl BifilmPresetRule {
    /// Element counts (nx, ny) of a `width × height` domain (m).
    pub fn cells(&self, width: f64, height: f64) -> (usize, usize) {
        let n = self.cells_long;
        let (long, short) = (width.max(height), width.min(height));
        let other = ((n as f64 * short / long).round() as usize).clamp(1, 4000);
        if width >= height {
            (n, other)
        } else {
            (other, n)
        }
    }
}
