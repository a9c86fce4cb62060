//! The speed/accuracy presets: `fast`, `balanced`, `accurate`. What each stands for
//! is the model's own rule (`crate::casting::preset`, `crate::bifilm::preset`);
//! explicit mesh, time-step and tolerance keys always win over the preset.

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

impl Preset {
    /// All presets, fastest first.
    pub const ALL: [Preset; 3] = [Preset::Fast, Preset::Balanced, Preset::Accurate];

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
}
