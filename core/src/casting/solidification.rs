//! Alloy, microsegregation and the volumetric enthalpy H(T) of the mushy zone, for the
//! energy (2.3) of PHYSICS.md part A.
//!
//! Local equilibrium `T = T_m + Σ_j m_j C_l,j`, `C_s,j* = k_j C_l,j`, each liquid
//! concentration a function of g_l by its [`Microsegregation`] model (lever rule or
//! Scheil), down to the Si eutectic plateau (with none reachable, to the solidus or
//! [`SCHEIL_FLOOR`]). The enthalpy is the state function
//! `H(T, g) = ρs cs T + g [ρs L + (ρl cl − ρs cs)(T − T_m)]` ([`Alloy::enthalpy_at`]):
//! exact in ∂H/∂T, O(β) in ∂H/∂g, and independent of the path.
//!
//! [`Alloy`] and [`Solute`] describe the alloy; [`EnthalpyTable`] tabulates H along the
//! nominal path with an exact inverse T(H), g_l(H) (the table is the material model),
//! [`State`] a point of it. Derivation: `docs/NUMERICS.md`, "Enthalpy and
//! microsegregation".

use serde::{Deserialize, Serialize};

/// Scheil cut-off liquid fraction when no eutectic ends solidification.
pub const SCHEIL_FLOOR: f64 = 1e-3;

/// Number of tabulation segments of the mushy zone.
const MUSHY_SEGMENTS: usize = 600;

/// Microsegregation model of the solutes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Microsegregation {
    /// Complete diffusion in the solid (equilibrium).
    Lever,
    /// No diffusion in the solid.
    Scheil,
}

/// One solute, SI inside: concentrations as mass fractions (wt% / 100).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Solute {
    /// Nominal concentration (mass fraction).
    pub c0: f64,
    /// Partition coefficient k = C_s*/C_l (–).
    pub k: f64,
    /// Liquidus slope (K per unit mass fraction; −6.62 K/wt% = −662 K).
    pub m: f64,
    /// Eutectic liquid concentration (mass fraction), `None` if this solute does
    /// not end solidification by a eutectic.
    pub c_eutectic: Option<f64>,
}

impl Solute {
    /// Liquid concentration at liquid fraction `g` (mass fraction).
    pub fn liquid_concentration(&self, model: Microsegregation, g: f64) -> f64 {
        match model {
            Microsegregation::Lever => self.c0 / (self.k + (1.0 - self.k) * g),
            Microsegregation::Scheil => self.c0 * g.powf(self.k - 1.0),
        }
    }

    /// Liquid fraction at which the liquid reaches `c` (inverse of
    /// [`Self::liquid_concentration`]), `None` if it never does for g in (0, 1].
    pub fn fraction_at(&self, model: Microsegregation, c: f64) -> Option<f64> {
        if self.c0 <= 0.0 {
            return None;
        }
        if self.c0 >= c {
            return Some(1.0);
        }
        match model {
            Microsegregation::Lever => {
                let g = (self.c0 / c - self.k) / (1.0 - self.k);
                (g > 0.0).then_some(g)
            }
            Microsegregation::Scheil => Some((c / self.c0).powf(1.0 / (self.k - 1.0))),
        }
    }
}

/// Thermophysical properties of the alloy, SI.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Alloy {
    /// Melting point of the solvent T_m (K).
    pub t_melt: f64,
    /// Latent heat L at T_m (J/kg).
    pub latent_heat: f64,
    /// Liquid density ρl (kg/m³).
    pub rho_l: f64,
    /// Solid density ρs (kg/m³).
    pub rho_s: f64,
    /// Liquid specific heat cl (J/(kg K)).
    pub c_l: f64,
    /// Solid specific heat cs (J/(kg K)).
    pub c_s: f64,
    /// Liquid conductivity κl (W/(m K)).
    pub k_l: f64,
    /// Solid conductivity κs (W/(m K)).
    pub k_s: f64,
    /// Microsegregation model.
    pub microsegregation: Microsegregation,
    /// Solutes (Si first: it carries the eutectic).
    pub solutes: Vec<Solute>,
}

impl Alloy {
    /// True when no solute is present: isothermal freezing at T_m.
    pub fn is_pure(&self) -> bool {
        self.solutes.iter().all(|s| s.c0 <= 0.0)
    }

    /// Mushy-zone temperature at liquid fraction `g`: `T_m + Σ m_j C_l,j(g)` (K).
    pub fn temperature_at(&self, g: f64) -> f64 {
        self.t_melt
            + self
                .solutes
                .iter()
                .filter(|s| s.c0 > 0.0)
                .map(|s| s.m * s.liquid_concentration(self.microsegregation, g))
                .sum::<f64>()
    }

    /// Liquid fraction at which solidification ends isothermally (eutectic or
    /// Scheil floor), 0 if it ends at a lever-rule solidus.
    pub fn terminal_fraction(&self) -> f64 {
        if self.is_pure() {
            return 1.0;
        }
        let eutectic = self
            .solutes
            .iter()
            .filter_map(|s| {
                s.c_eutectic
                    .and_then(|ce| s.fraction_at(self.microsegregation, ce))
            })
            .fold(None, |acc: Option<f64>, g| {
                Some(acc.map_or(g, |a| a.max(g)))
            });
        match (eutectic, self.microsegregation) {
            (Some(g), _) => g,
            (None, Microsegregation::Lever) => 0.0,
            (None, Microsegregation::Scheil) => SCHEIL_FLOOR,
        }
    }

    /// Effective latent heat `L + (cl − cs)(T − T_H)` with T_H = T_m (J/kg).
    pub fn latent_at(&self, t: f64) -> f64 {
        self.latent_heat + (self.c_l - self.c_s) * (t - self.t_melt)
    }

    /// The volumetric enthalpy state function (J/m³) at temperature `t` (K) and
    /// liquid fraction `g`: `H = ρs cs T + g [ρs L + (ρl cl − ρs cs)(T − T_m)]`
    /// (module doc: consistent with (2.3) to O(β)).
    pub fn enthalpy_at(&self, t: f64, g: f64) -> f64 {
        self.rho_s * self.c_s * t + g * self.latent_volumetric(t)
    }

    /// `∂H/∂g` of [`Self::enthalpy_at`]: `ρs L + (ρl cl − ρs cs)(T − T_m)` (J/m³).
    pub fn latent_volumetric(&self, t: f64) -> f64 {
        self.rho_s * self.latent_heat
            + (self.rho_l * self.c_l - self.rho_s * self.c_s) * (t - self.t_melt)
    }

    /// Mixture heat capacity `ρ̄c̄ = g ρl cl + (1 − g) ρs cs` (J/(m³ K)).
    pub fn rho_c(&self, g: f64) -> f64 {
        g * self.rho_l * self.c_l + (1.0 - g) * self.rho_s * self.c_s
    }

    /// Mixture conductivity `κ̄ = g κl + (1 − g) κs` (W/(m K)).
    pub fn conductivity(&self, g: f64) -> f64 {
        g * self.k_l + (1.0 - g) * self.k_s
    }
}

/// Monotone piecewise-linear volumetric enthalpy table H ↔ (T, g_l).
///
/// Nodes are sorted by strictly increasing H; T is non-decreasing (equal on a
/// plateau), g_l non-decreasing. Below the first node the solid extrapolates with
/// slope `ρs cs` (H = ρs cs T, so H = 0 at 0 K); above the last node the liquid with
/// slope `ρl cl`. Units: H in J/m³, T in K.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnthalpyTable {
    t: Vec<f64>,
    h: Vec<f64>,
    g: Vec<f64>,
    solid_rho_c: f64,
    liquid_rho_c: f64,
}

/// A point of the enthalpy curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Temperature (K).
    pub temperature: f64,
    /// Liquid fraction (–).
    pub liquid_fraction: f64,
    /// dT/dH on the segment (m³ K / J); 0 on a plateau.
    pub dt_dh: f64,
}

impl EnthalpyTable {
    /// Tabulates the state function H(T, g_l) ([`Alloy::enthalpy_at`]) along the
    /// nominal microsegregation path T(g_l) of the alloy.
    pub fn new(alloy: &Alloy) -> Self {
        let solid_rho_c = alloy.rho_s * alloy.c_s;
        let liquid_rho_c = alloy.rho_l * alloy.c_l;
        let (mut t, mut h, mut g) = (Vec::new(), Vec::new(), Vec::new());
        if alloy.is_pure() {
            let tm = alloy.t_melt;
            t.extend([tm, tm]);
            h.extend([alloy.enthalpy_at(tm, 0.0), alloy.enthalpy_at(tm, 1.0)]);
            g.extend([0.0, 1.0]);
        } else {
            let g_end = alloy.terminal_fraction();
            let t_end = alloy.temperature_at(g_end.max(f64::MIN_POSITIVE));
            let t_end = if g_end == 0.0 && alloy.microsegregation == Microsegregation::Lever {
                alloy.temperature_at(0.0)
            } else {
                t_end
            };
            // Fully solid at the terminal temperature.
            t.push(t_end);
            h.push(alloy.enthalpy_at(t_end, 0.0));
            g.push(0.0);
            if g_end > 0.0 {
                // Isothermal plateau: the last liquid g_end freezes at t_end.
                t.push(t_end);
                h.push(alloy.enthalpy_at(t_end, g_end));
                g.push(g_end);
            }
            // Mushy zone, nodes dense near the terminal fraction (quadratic map).
            for k in 1..=MUSHY_SEGMENTS {
                let s = k as f64 / MUSHY_SEGMENTS as f64;
                let gk = g_end + (1.0 - g_end) * s * s;
                let gk = if k == MUSHY_SEGMENTS { 1.0 } else { gk };
                let t0 = *t.last().unwrap_or(&t_end);
                let h0 = *h.last().unwrap_or(&0.0);
                // Monotone guard (round-off only for m ≤ 0).
                let tk = alloy.temperature_at(gk).max(t0);
                // The state function at the node: H(T, g) is increasing in both
                // arguments on the path (∂H/∂T = ρ̄c̄ > 0, ∂H/∂g > 0), the guard only
                // absorbs round-off.
                t.push(tk);
                g.push(gk);
                h.push(alloy.enthalpy_at(tk, gk).max(h0));
            }
        }
        Self {
            t,
            h,
            g,
            solid_rho_c,
            liquid_rho_c,
        }
    }

    /// Temperature, liquid fraction and dT/dH at enthalpy `h` (J/m³).
    pub fn state(&self, h: f64) -> State {
        let n = self.h.len();
        if h <= self.h[0] {
            return State {
                temperature: self.t[0] + (h - self.h[0]) / self.solid_rho_c,
                liquid_fraction: 0.0,
                dt_dh: 1.0 / self.solid_rho_c,
            };
        }
        if h >= self.h[n - 1] {
            return State {
                temperature: self.t[n - 1] + (h - self.h[n - 1]) / self.liquid_rho_c,
                liquid_fraction: 1.0,
                dt_dh: 1.0 / self.liquid_rho_c,
            };
        }
        // h[0] < h < h[n-1]: the segment k with h[k] <= h < h[k+1] exists.
        let k = self.h.partition_point(|&v| v <= h).clamp(1, n - 1) - 1;
        let w = (h - self.h[k]) / (self.h[k + 1] - self.h[k]);
        let slope = (self.t[k + 1] - self.t[k]) / (self.h[k + 1] - self.h[k]);
        State {
            temperature: self.t[k] + w * (self.t[k + 1] - self.t[k]),
            liquid_fraction: self.g[k] + w * (self.g[k + 1] - self.g[k]),
            dt_dh: slope,
        }
    }

    /// Enthalpy at temperature `t` (J/m³); at a plateau temperature the upper
    /// (liquid-side) end is returned.
    pub fn enthalpy(&self, t: f64) -> f64 {
        let n = self.t.len();
        if t < self.t[0] {
            return self.h[0] + (t - self.t[0]) * self.solid_rho_c;
        }
        if t >= self.t[n - 1] {
            return self.h[n - 1] + (t - self.t[n - 1]) * self.liquid_rho_c;
        }
        // Last node with T <= t, then interpolate on the next (strictly warmer) node.
        let k = self.t.partition_point(|&v| v <= t).clamp(1, n - 1) - 1;
        if self.t[k + 1] > self.t[k] {
            let w = (t - self.t[k]) / (self.t[k + 1] - self.t[k]);
            self.h[k] + w * (self.h[k + 1] - self.h[k])
        } else {
            self.h[k]
        }
    }

    /// Lowest enthalpy at which T(H) ≥ `t` (J/m³): the entry of a plateau from below.
    pub fn enthalpy_lower(&self, t: f64) -> f64 {
        let n = self.t.len();
        if t <= self.t[0] {
            return self.h[0] + (t - self.t[0]) * self.solid_rho_c;
        }
        if t > self.t[n - 1] {
            return self.h[n - 1] + (t - self.t[n - 1]) * self.liquid_rho_c;
        }
        let k = self.t.partition_point(|&v| v < t).clamp(1, n - 1);
        let w = (t - self.t[k - 1]) / (self.t[k] - self.t[k - 1]);
        self.h[k - 1] + w * (self.h[k] - self.h[k - 1])
    }

    /// Solidus / end-of-solidification temperature (K).
    pub fn solidus(&self) -> f64 {
        self.t[0]
    }

    /// Liquidus temperature (K).
    pub fn liquidus(&self) -> f64 {
        self.t[self.t.len() - 1]
    }

    /// Enthalpy at the end of solidification (fully solid below) (J/m³).
    pub fn solid_enthalpy(&self) -> f64 {
        self.h[0]
    }

    /// Enthalpy at the liquidus (fully liquid above) (J/m³).
    pub fn liquid_enthalpy(&self) -> f64 {
        self.h[self.h.len() - 1]
    }

    /// Liquid fraction at the top of the terminal plateau (eutectic fraction g_E),
    /// 0 when solidification ends at a solidus, 1 for a pure metal.
    pub fn eutectic_fraction(&self) -> f64 {
        if self.t.len() >= 2 && self.t[1] == self.t[0] {
            self.g[1]
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn a356(model: Microsegregation, mg: f64) -> Alloy {
        Alloy {
            t_melt: 933.5,
            latent_heat: 3.89e5,
            rho_l: 2420.0,
            rho_s: 2580.0,
            c_l: 1180.0,
            c_s: 1100.0,
            k_l: 80.0,
            k_s: 150.0,
            microsegregation: model,
            solutes: vec![
                Solute {
                    c0: 0.07,
                    k: 0.13,
                    m: -662.0,
                    c_eutectic: Some(0.126),
                },
                Solute {
                    c0: mg,
                    k: 0.45,
                    m: -590.0,
                    c_eutectic: None,
                },
            ],
        }
    }

    #[test]
    fn plateau_temperatures() {
        let bin = EnthalpyTable::new(&a356(Microsegregation::Scheil, 0.0));
        // 933.5 − 6.62 × 12.6 = 850.088 K exactly (closed form).
        assert!((bin.solidus() - 850.088).abs() < 1e-9);
        let ter = EnthalpyTable::new(&a356(Microsegregation::Scheil, 0.0035));
        // Mg enriched to 0.35 × 0.509^(−0.55) ≈ 0.507 wt% ⇒ ≈ 847.1 K (±0.1 K).
        assert!((ter.solidus() - 847.1).abs() < 0.1, "{}", ter.solidus());
        // Liquidus 933.5 − 46.34 − 2.065 = 885.095 K.
        assert!((ter.liquidus() - 885.095).abs() < 1e-6);
    }

    #[test]
    fn table_is_the_state_function_on_the_nominal_path() {
        for model in [Microsegregation::Scheil, Microsegregation::Lever] {
            let alloy = a356(model, 0.0035);
            let tab = EnthalpyTable::new(&alloy);
            for k in 0..tab.h.len() {
                // Nodes hold H(T, g) exactly (round-off of one evaluation).
                let h = alloy.enthalpy_at(tab.t[k], tab.g[k]);
                assert!((tab.h[k] - h).abs() <= 1e-15 * h, "{k}");
            }
        }
        let a = a356(Microsegregation::Scheil, 0.0);
        let (t, g, e) = (870.0, 0.4, 1e-3);
        let dhdt = (a.enthalpy_at(t + e, g) - a.enthalpy_at(t - e, g)) / (2.0 * e);
        let dhdg = (a.enthalpy_at(t, g + e) - a.enthalpy_at(t, g - e)) / (2.0 * e);
        // H is bilinear in (T, g): central differences are exact up to round-off of
        // H ≈ 1.5e9 J/m³ over 2e-3 (≈ 1e-3 relative of the 2.8e6 J/(m³K) slope).
        assert!((dhdt - a.rho_c(g)).abs() < 1e-3 * a.rho_c(g));
        // ∂H/∂g vs (2.3)'s ρs L_eff: differ by (ρl − ρs) cl (T − T_m) (O(β)).
        let diff = dhdg - a.rho_s * a.latent_at(t);
        let expect = (a.rho_l - a.rho_s) * a.c_l * (t - a.t_melt);
        assert!((diff - expect).abs() < 1e-6 * a.rho_s * a.latent_heat);
    }

    #[test]
    fn inverse_is_exact() {
        let tab = EnthalpyTable::new(&a356(Microsegregation::Lever, 0.0035));
        for &t in &[300.0, 850.0, 860.0, 870.5, 884.9, 900.0, 1200.0] {
            let h = tab.enthalpy(t);
            let s = tab.state(h);
            // Piecewise-linear inverse: exact to round-off.
            assert!(
                (s.temperature - t).abs() < 1e-9 * t,
                "{t} {}",
                s.temperature
            );
        }
    }
}
