//! What the speed/accuracy presets stand for in the casting model: mesh spacing, time
//! step and Newton tolerance, as a rule ([`CastingPresetRule`], [`rule`]) that fits every
//! scene type: the longer side gets `cells_long` cells, the shorter side keeps them as
//! square as possible ([`cells`]); Δt = Fo · Δx²/α_max ([`time_step`]).
//!
//! | preset   | cells on long side | Fo  | tolerance (K) | plate (26 × 300 mm)      |
//! |----------|--------------------|-----|---------------|---------------------------|
//! | fast     | 60                 | 25  | 1e-3          | 5 × 60 cells, Δt ≈ 11.8 s |
//! | balanced | 150                | 12  | 1e-4          | 13 × 150, Δt ≈ 0.91 s     |
//! | accurate | 300                | 8   | 1e-5          | 26 × 300, Δt ≈ 0.15 s     |
//!
//! Explicit `mesh.nx`, `mesh.ny`, `mesh.grading_*`, `time.dt`, `solver.tolerance`
//! always win. Why Δt ∝ Δx²: `docs/NUMERICS.md`, "Casting presets".

use crate::config::Preset;

/// The numbers a preset stands for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CastingPresetRule {
    /// Cells along the longer side of the domain.
    pub cells_long: usize,
    /// Mesh Fourier number α_max Δt / Δx² (–).
    pub fourier: f64,
    /// Newton tolerance (K).
    pub tolerance: f64,
}

/// The rule of a preset.
pub fn rule(preset: Preset) -> CastingPresetRule {
    match preset {
        Preset::Fast => CastingPresetRule {
            cells_long: 60,
            fourier: 25.0,
            tolerance: 1e-3,
        },
        Preset::Balanced => CastingPresetRule {
            cells_long: 150,
            fourier: 12.0,
            tolerance: 1e-4,
        },
        Preset::Accurate => CastingPresetRule {
            cells_long: 300,
            fourier: 8.0,
            tolerance: 1e-5,
        },
    }
}

/// Cell counts (nx, ny) for a `width × height` domain (m).
pub fn cells(preset: Preset, width: f64, height: f64) -> (usize, usize) {
    let n = rule(preset).cells_long;
    let long = width.max(height);
    let h = long / n as f64;
    let count = |len: f64| ((len / h).round() as usize).clamp(1, 4000);
    (count(width), count(height))
}

/// Time step (s) for cell size `dx` (m) and largest diffusivity `alpha` (m²/s),
/// clamped to the allowed [1e-6, 100] s.
pub fn time_step(preset: Preset, dx: f64, alpha: f64) -> f64 {
    (rule(preset).fourier * dx * dx / alpha).clamp(1e-6, 100.0)
}
