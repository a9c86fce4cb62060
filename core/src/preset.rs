//! Speed/accuracy presets: mesh spacing, time step and Newton tolerance.
//!
//! A preset is a rule, not a fixed mesh, so that it fits every scene type (the
//! 1D-like Stefan strip as well as the 26 × 300 mm plate):
//!
//! * the longer side of the domain gets `cells_long` cells, the shorter side the
//!   number that keeps cells as square as possible (at least 1);
//! * Δt = Fo · Δx² / α_max, a fixed mesh Fourier number with the largest thermal
//!   diffusivity of the alloy (α = κ/(ρc) of solid or liquid): backward Euler is
//!   first order in time and the fluxes second order in space, so Δt ∝ Δx² keeps
//!   the two error terms balanced as the preset is refined;
//! * the Newton tolerance (largest cell energy residual, expressed in kelvin).
//!
//! | preset   | cells on long side | Fo  | tolerance (K) | plate (26 × 300 mm)      |
//! |----------|--------------------|-----|---------------|---------------------------|
//! | fast     | 60                 | 25  | 1e-3          | 5 × 60 cells, Δt ≈ 11.8 s |
//! | balanced | 150                | 12  | 1e-4          | 13 × 150, Δt ≈ 0.91 s     |
//! | accurate | 300                | 8   | 1e-5          | 26 × 300, Δt ≈ 0.15 s     |
//!
//! Explicit `mesh.nx`, `mesh.ny`, `mesh.grading_*`, `time.dt`, `solver.tolerance`
//! always win over the preset.

use serde::{Deserialize, Serialize};

/// Speed/accuracy preset.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Preset {
    /// Coarse and quick.
    Fast,
    /// The default trade.
    #[default]
    Balanced,
    /// Fine mesh, small steps.
    Accurate,
}

/// The numbers a preset stands for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PresetRule {
    /// Cells along the longer side of the domain.
    pub cells_long: usize,
    /// Mesh Fourier number α_max Δt / Δx² (–).
    pub fourier: f64,
    /// Newton tolerance (K).
    pub tolerance: f64,
}

impl Preset {
    /// All presets, fastest first.
    pub const ALL: [Preset; 3] = [Preset::Fast, Preset::Balanced, Preset::Accurate];

    /// The rule of this preset.
    pub fn rule(self) -> PresetRule {
        match self {
            Preset::Fast => PresetRule {
                cells_long: 60,
                fourier: 25.0,
                tolerance: 1e-3,
            },
            Preset::Balanced => PresetRule {
                cells_long: 150,
                fourier: 12.0,
                tolerance: 1e-4,
            },
            Preset::Accurate => PresetRule {
                cells_long: 300,
                fourier: 8.0,
                tolerance: 1e-5,
            },
        }
    }

    /// Lower-case name as in scene files.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Fast => "fast",
            Preset::Balanced => "balanced",
            Preset::Accurate => "accurate",
        }
    }

    /// Integer code used by FMU parameters (0 fast, 1 balanced, 2 accurate).
    pub fn code(self) -> i32 {
        match self {
            Preset::Fast => 0,
            Preset::Balanced => 1,
            Preset::Accurate => 2,
        }
    }

    /// Inverse of [`Self::code`].
    pub fn from_code(code: i32) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.code() == code)
    }

    /// Cell counts (nx, ny) for a `width × height` domain (m).
    pub fn cells(self, width: f64, height: f64) -> (usize, usize) {
        let n = self.rule().cells_long;
        let long = width.max(height);
        let h = long / n as f64;
        let count = |len: f64| ((len / h).round() as usize).clamp(1, 4000);
        (count(width), count(height))
    }

    /// Time step (s) for cell size `dx` (m) and largest diffusivity `alpha` (m²/s),
    /// clamped to the allowed [1e-6, 100] s.
    pub fn time_step(self, dx: f64, alpha: f64) -> f64 {
        (self.rule().fourier * dx * dx / alpha).clamp(1e-6, 100.0)
    }
}
