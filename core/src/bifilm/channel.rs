//! A bifilm scene as a channel flow past the solid: the `[channel]` walls (a parabolic
//! inflow on the left wall, an outflow on the right, no-slip top and bottom: the
//! Schäfer–Turek 1996 set-up) and the `[reference]` speed and length of the force
//! coefficients C = 2 F / (ρf U² L) (`bifilm::iefgm::force`).

use serde::{Deserialize, Serialize};

use crate::flow::{WallBc, WallConditions};

/// The outflow condition of a channel (right wall).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum OutflowKind {
    /// "Do nothing": the natural condition σ·n = 0 of the weak form (Schäfer–Turek
    /// use the do-nothing condition μ ∂v/∂n − p n = 0; with the symmetric stress of the
    /// penalty fluid it is σ·n = 0, which differs by μ (∇v)ᵀ·n, zero in a parallel
    /// outflow).
    #[default]
    DoNothing,
    /// Parallel outflow: the tangential velocity held at zero, the normal traction
    /// zero (a fully developed channel).
    Parallel,
}

impl OutflowKind {
    /// FMU integer code: 0 do_nothing, 1 parallel.
    pub fn code(self) -> i32 {
        match self {
            OutflowKind::DoNothing => 0,
            OutflowKind::Parallel => 1,
        }
    }
    /// Inverse of [`Self::code`].
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(OutflowKind::DoNothing),
            1 => Some(OutflowKind::Parallel),
            _ => None,
        }
    }
}

/// `[channel]`: flow along +x through the domain.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ChannelConfig {
    /// Parabolic inflow on the left wall, outflow on the right, no-slip top and
    /// bottom. Off: the closed box (or the far field).
    pub enabled: bool,
    /// Mean inflow speed Ū (m/s): the profile u(y) = 4 U_max y (H − y)/H² with
    /// U_max = 3/2 Ū.
    pub mean_speed: f64,
    /// The outflow condition of the right wall.
    pub outflow: OutflowKind,
}

impl Default for ChannelConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            mean_speed: 0.0,
            outflow: OutflowKind::DoNothing,
        }
    }
}

impl ChannelConfig {
    /// The fluid's walls: parabolic inflow (centre-line speed 3/2 Ū) on the left,
    /// the outflow on the right, no slip on the bottom and top.
    pub fn walls(&self) -> WallConditions {
        let mut walls = WallConditions::closed();
        walls.left = WallBc::Parabolic {
            v_max: 1.5 * self.mean_speed,
        };
        walls.right = match self.outflow {
            OutflowKind::DoNothing => WallBc::TractionFree,
            OutflowKind::Parallel => WallBc::ParallelFlow,
        };
        walls
    }
}

/// `[reference]`: the scales of the drag and lift coefficients.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct ReferenceConfig {
    /// Reference speed U (m/s); `None` ⇒ `channel.mean_speed` when the channel is on,
    /// else no coefficients.
    pub speed: Option<f64>,
    /// Reference length L (m); `None` ⇒ `solid.size`.
    pub length: Option<f64>,
}

impl super::BifilmConfig {
    /// The reference speed U and length L (m/s, m) of the force coefficients: the
    /// `[reference]` keys, U from `channel.mean_speed` and L from `solid.size` where
    /// absent; `None` when U is 0 (no channel and no reference speed).
    pub fn coefficient_scales(&self) -> Option<[f64; 2]> {
        let speed = self.reference.speed.unwrap_or(if self.channel.enabled {
            self.channel.mean_speed.abs()
        } else {
            0.0
        });
        let length = self.reference.length.unwrap_or(self.solid.size);
        (speed > 0.0 && length > 0.0).then_some([speed, length])
    }

    /// The flow's velocity scale (m/s) for the penalty: the larger of the C_D = 1
    /// terminal speed and the channel's centre-line speed 3/2 Ū.
    pub fn flow_speed_scale(&self) -> f64 {
        let channel = if self.channel.enabled {
            1.5 * self.channel.mean_speed.abs()
        } else {
            0.0
        };
        super::terminal_speed_estimate(self).max(channel)
    }
}
