//! Hydrogen microporosity, PHYSICS.md part A (2.5)–(2.12): pores that originate on
//! transported inclusions (2.5) and grow by hydrogen diffusion from the liquid
//! (2.6)–(2.10); the sink (2.12) is implicit in the cell's dissolved hydrogen, so that
//! liquid + solid + pores conserve hydrogen to round-off; the casting average (2.11).
//!
//! Options: the origin criterion [`PoreOrigin`] ((2.5b) with or without the
//! Laplace pressure 2σ/r0), the gradient closure [`PoreFlux`] (the thesis's boundary
//! layer (2.9) or Epstein–Plesset), the gas pressure [`GasPressure`] (the thesis's rate form or
//! mechanical equilibrium), the pressure the pores see [`PorePressure`] (metallostatic
//! or the flow's), and [`PoreConfinement`] (pores pinned between the dendrite arms,
//! curvature radius at most λ2/2; not in PHYSICS.md). Types: [`PoreParams`], [`Pore`],
//! [`PoreField`] (the pores of every cell).
//!
//! Derivation and why: `docs/NUMERICS.md`, "Hydrogen porosity".

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use thiserror::Error;

use crate::casting::solute::Diffusivity;

/// Gas constant of hydrogen R_H = R/M_H2 (J/(kg K)), PHYSICS.md (2.7).
pub const HYDROGEN_GAS_CONSTANT: f64 = 4124.0;

/// Standard pressure p° of Sievert's law (Pa).
pub const STANDARD_PRESSURE: f64 = 101_325.0;

/// cc(STP)/100 g of hydrogen in one wt% (PHYSICS.md part A).
pub const CC_PER_100G_PER_WT_PERCENT: f64 = 1.12e4;

/// Mass fraction of one cc(STP)/100 g of hydrogen (1 wt% = 1.12e4 cc/100 g).
pub const MASS_FRACTION_PER_CC_100G: f64 = 0.01 / CC_PER_100G_PER_WT_PERCENT;

/// Largest relative growth of a pore's volume within one integration piece.
pub const MAX_PIECE_GROWTH: f64 = 0.05;

/// Most pieces one step of one pore population is cut into; beyond it the last
/// piece takes the rest (still conservative and bounded by the implicit sink).
const MAX_PIECES: usize = 4096;

/// Lowest gas pressure the model uses (Pa): a flow pressure at or below zero (a
/// cut-off pocket sucking) still leaves a finite gas density.
pub const MIN_GAS_PRESSURE: f64 = 100.0;

/// Radial concentration gradient at the pore surface, (2.9) or its alternative.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PoreFlux {
    /// The thesis (Yin & Koster): `(C_l − C_P)/√(4 D τ)`.
    BoundaryLayer,
    /// Epstein–Plesset: `(C_l − C_P)(1/r + 1/√(π D τ))`.
    EpsteinPlesset,
    /// Epstein–Plesset scaled by χ(ε) so that a bubble growing from zero radius
    /// follows Scriven's (1959) exact similarity solution at any supersaturation
    /// ε = ρl (C_l − C_P)/ρ_g ([`similarity_factor`]); → Epstein–Plesset as ε → 0.
    Similarity,
}

/// The factor χ(ε) of [`PoreFlux::Similarity`]: with the Epstein–Plesset gradient
/// times χ, growth from R → 0 gives `R = 2β√(Dt)` with `β² − χε β/√π − χε/2 = 0`;
/// χ makes that β Scriven's exact β_S(ε) (liquid displaced by the growth, κ = 1):
/// `χ = β_S² / ((β_S/√π + 1/2) ε)`. Tabulated once over ε ∈ [1e-8, 10] (10 points
/// per decade, quadratic in log ε: interpolation error in β < 1e-4, tested) from
/// [`super::similarity::scriven_beta`]; 1 below, the last value above.
pub fn similarity_factor(eps: f64) -> f64 {
    use std::sync::OnceLock;
    const LO: f64 = -8.0;
    const HI: f64 = 1.0;
    const PER_DECADE: f64 = 10.0;
    static TABLE: OnceLock<Vec<f64>> = OnceLock::new();
    let table = TABLE.get_or_init(|| {
        let n = ((HI - LO) * PER_DECADE) as usize + 1;
        (0..n)
            .map(|i| {
                let e = 10f64.powf(LO + i as f64 / PER_DECADE);
                match super::similarity::scriven_beta(e, 1.0) {
                    Ok(b) => b * b / ((b / PI.sqrt() + 0.5) * e),
                    Err(_) => 1.0,
                }
            })
            .collect()
    });
    if eps.is_nan() || eps <= 0.0 {
        return 1.0;
    }
    let x = (eps.log10() - LO) * PER_DECADE;
    if x <= 0.0 {
        return table[0];
    }
    let last = table.len() - 1;
    if x >= last as f64 {
        return table[last];
    }
    // Quadratic (three-point Lagrange) interpolation in log ε: O(h³).
    let i = (x.round() as usize).clamp(1, last - 1);
    let t = x - i as f64;
    let (a, b, c) = (table[i - 1], table[i], table[i + 1]);
    b + 0.5 * t * (c - a) + 0.5 * t * t * (c - 2.0 * b + a)
}

/// The origin criterion (2.5b): what the Sievert pressure p_S of the dissolved
/// hydrogen must exceed for a pore to originate on an inclusion.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PoreOrigin {
    /// (2.5b) as written: `p + 2σ/r0 < p_S`, the gas of a spherical nucleus of
    /// radius r0 (with [`PoreConfinement`]'s curvature bound).
    #[default]
    Laplace,
    /// `p < p_S`, no 2σ/r0: the nucleus has no curvature to overcome (an
    /// unfurled bifilm, a gas film on an inclusion). The nucleus forms from the
    /// hydrogen above the solubility at p; it grows, by (2.6), only once C_l
    /// exceeds C_P at its own gas pressure.
    Sievert,
}

/// Gas pressure of the ideal-gas volume rate (2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GasPressure {
    /// The thesis: p_g = p_S, the Sievert pressure of the local liquid.
    Sievert,
    /// Mechanical equilibrium of the pore: p_g = p + 2σ/r.
    Mechanical,
}

/// The liquid pressure the pores see, p in (2.5b), the solubility and the gas.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PorePressure {
    /// Ambient + metallostatic ρl g (y_top − y): the pressure of a fed casting
    /// (the model's gas phase does not feed the shrinkage, so the pores do not
    /// take the place of the unfed liquid).
    Metallostatic,
    /// The flow solution's pressure, with the Darcy feeding pressure drop of the
    /// mushy zone (floored at 0; module doc "Pressure"). Without flow it is the
    /// metallostatic pressure.
    Flow,
}

/// How the dendrites bound the curvature of a pore's interface in the mushy zone.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PoreConfinement {
    /// The thesis: the pore stays a free sphere, its gas at p + 2σ/r at any size.
    Free,
    /// Pinned by the dendrite arms (module doc "Confinement"): in the mushy zone the
    /// interface's radius of curvature is at most half the secondary arm spacing,
    /// `r_c = λ2/2`, so a pore grown past it holds its gas at `p + 2σ/r_c`.
    ArmSpacing,
}

/// Secondary arm spacing of a cell that has been mushy for a time t_m (m): the
/// coarsening law `λ2 = a Ṫ^(−n)` with the mean cooling rate of the mush so far,
/// `Ṫ = ΔT_f/t_m` (ΔT_f the alloy's freezing range, the x axis of the fig. 2.1
/// pictures at complete solidification), or the constant λ2 when a = 0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArmSpacing {
    /// λ2 when `coefficient` is 0 (m).
    pub constant: f64,
    /// a of `λ2 = a Ṫ^(−n)` (m at 1 K/s); 0: the constant λ2.
    pub coefficient: f64,
    /// n of `λ2 = a Ṫ^(−n)` (–).
    pub exponent: f64,
    /// Liquidus − solidus of the alloy (K).
    pub freezing_range: f64,
}

/// Mean mushy cooling rates the arm-spacing law is evaluated within (K/s): a cell
/// that just entered the mush has no mean rate yet, one on a long plateau a tiny one.
const ARM_SPACING_RATES: (f64, f64) = (1e-3, 1e3);

impl ArmSpacing {
    /// λ2 (m) after `mush_time` seconds in the mushy zone.
    pub fn at(&self, mush_time: f64) -> f64 {
        if self.coefficient <= 0.0 {
            return self.constant;
        }
        let rate = (self.freezing_range / mush_time.max(0.0))
            .clamp(ARM_SPACING_RATES.0, ARM_SPACING_RATES.1);
        self.coefficient * rate.powf(-self.exponent)
    }
}

/// Bad porosity input, naming the parameter and its allowed range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PoreError {
    /// A parameter outside its range.
    #[error("porosity: {parameter} = {value} is invalid: {allowed}")]
    InvalidParameter {
        /// Parameter name (scene key).
        parameter: &'static str,
        /// The refused value.
        value: f64,
        /// What would be right.
        allowed: String,
    },
    /// A non-finite cell input.
    #[error("porosity: cell {cell}: {quantity} = {value} is not finite")]
    NonFinite {
        /// Cell index.
        cell: usize,
        /// Which input.
        quantity: &'static str,
        /// The value.
        value: f64,
    },
    /// Arrays that do not match the mesh.
    #[error("porosity: {what} has {got} values, expected {expected}")]
    SizeMismatch {
        /// Which input.
        what: &'static str,
        /// Length given.
        got: usize,
        /// Length expected.
        expected: usize,
    },
}

/// Largest initial pore volume fraction n0 π d0³/6 (–): the model neglects the gas
/// phase in the transport equations, valid below about 1 % porosity (PHYSICS.md);
/// origins filling 5 % of the volume before any growth are outside it by far.
pub const MAX_ORIGIN_VOLUME_FRACTION: f64 = 0.05;

/// Material and model parameters of the pores.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoreParams {
    /// Initial pore diameter d0 (m).
    pub initial_diameter: f64,
    /// Initial inclusion density n0 (1/m³), for the origin-volume check.
    pub inclusion_density: f64,
    /// Shape factor α (2.10), in the mushy zone (–).
    pub shape_factor: f64,
    /// Pore–liquid surface tension σ (N/m).
    pub surface_tension: f64,
    /// Alloy correction f of the solubility, `C = f S(T) √(p/p°)` (–).
    pub solubility_factor: f64,
    /// Origin criterion (2.5b); FMU states written before it existed load as
    /// the then only criterion, laplace.
    #[serde(default)]
    pub origin: PoreOrigin,
    /// Radial gradient closure.
    pub flux: PoreFlux,
    /// Gas pressure of (2.7).
    pub gas_pressure: GasPressure,
    /// Bound of the interface curvature in the mushy zone.
    pub confinement: PoreConfinement,
    /// The arm spacing λ2 that bounds it.
    pub arm_spacing: ArmSpacing,
    /// Liquid density ρl (kg/m³).
    pub liquid_density: f64,
    /// Hydrogen diffusivity in the liquid.
    pub liquid_diffusivity: Diffusivity,
    /// Hydrogen diffusivity in the solid.
    pub solid_diffusivity: Diffusivity,
}

impl PoreParams {
    /// The A356 defaults of PHYSICS.md: d0 = 3 µm, n0 = 2e11 m⁻³, α = 1,
    /// σ = 0.86 N/m, f = 1, the thesis closures, ρl 2420, D_H liquid (Vashchenko
    /// et al. 1972) and solid (Ichimura et al. 1979).
    pub fn a356() -> Self {
        Self {
            initial_diameter: 3e-6,
            inclusion_density: 2e11,
            shape_factor: 1.0,
            surface_tension: 0.86,
            solubility_factor: 1.0,
            origin: PoreOrigin::Laplace,
            flux: PoreFlux::BoundaryLayer,
            gas_pressure: GasPressure::Sievert,
            confinement: PoreConfinement::Free,
            arm_spacing: ArmSpacing {
                constant: 30e-6,
                coefficient: 0.0,
                exponent: 1.0 / 3.0,
                freezing_range: 38.0,
            },
            liquid_density: 2420.0,
            liquid_diffusivity: Diffusivity::Arrhenius {
                d0: 2.34e-4,
                activation_energy: 62_760.0,
            },
            solid_diffusivity: Diffusivity::Arrhenius {
                d0: 4.58e-6,
                activation_energy: 37_030.0,
            },
        }
    }

    /// Checks every parameter; the error names it and what would be right.
    pub fn validate(&self) -> Result<(), PoreError> {
        let bad = |parameter, value: f64, allowed: &str| PoreError::InvalidParameter {
            parameter,
            value,
            allowed: allowed.to_string(),
        };
        let positive = [
            ("porosity.d0", self.initial_diameter),
            ("porosity.alpha", self.shape_factor),
            ("porosity.solubility_factor", self.solubility_factor),
            ("alloy.rho_l", self.liquid_density),
        ];
        for (p, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(p, v, "finite and > 0"));
            }
        }
        for (p, v) in [
            ("porosity.n0", self.inclusion_density),
            ("porosity.sigma", self.surface_tension),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(p, v, "finite and >= 0"));
            }
        }
        let origin = self.inclusion_density * self.initial_volume();
        if origin > MAX_ORIGIN_VOLUME_FRACTION {
            return Err(PoreError::InvalidParameter {
                parameter: "porosity.n0",
                value: self.inclusion_density,
                allowed: format!(
                    "the pores at origin would fill {:.3e} of the volume (n0 π d0³/6 with d0 = {:e} m); \
                     the model neglects the gas phase (valid below ~1 % porosity) and refuses more than {MAX_ORIGIN_VOLUME_FRACTION} at origin: \
                     use n0 <= {:.3e} m⁻³ or a smaller d0",
                    origin,
                    self.initial_diameter,
                    MAX_ORIGIN_VOLUME_FRACTION / self.initial_volume()
                ),
            });
        }
        if self.confinement == PoreConfinement::ArmSpacing {
            let law = &self.arm_spacing;
            if !(law.constant.is_finite() && law.constant > 0.0) {
                return Err(bad("flow.lambda2", law.constant, "finite and > 0 (m)"));
            }
            if !(law.coefficient.is_finite() && law.coefficient >= 0.0) {
                return Err(bad(
                    "porosity.lambda2_coefficient",
                    law.coefficient,
                    "finite and >= 0 (m at 1 K/s; 0 = the constant flow.lambda2)",
                ));
            }
            if !(0.0..=1.0).contains(&law.exponent) {
                return Err(bad(
                    "porosity.lambda2_exponent",
                    law.exponent,
                    "between 0 and 1 (coarsening laws give about 1/3)",
                ));
            }
        }
        for (p, d) in [
            ("alloy.h.d0_liquid", self.liquid_diffusivity),
            ("alloy.h.d0_solid", self.solid_diffusivity),
        ] {
            let v = match d {
                Diffusivity::Constant(v) => v,
                Diffusivity::Arrhenius { d0, .. } => d0,
            };
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(p, v, "finite and >= 0 (m²/s)"));
            }
        }
        Ok(())
    }

    /// Initial pore radius r0 = d0/2 (m).
    pub fn initial_radius(&self) -> f64 {
        0.5 * self.initial_diameter
    }

    /// Initial pore volume V0 = π d0³/6 (m³).
    pub fn initial_volume(&self) -> f64 {
        PI / 6.0 * self.initial_diameter.powi(3)
    }

    /// Hydrogen solubility at temperature `t` (K) and pressure `p` (Pa), mass
    /// fraction: `f S(T) √(p/p°)`, `log10 S = −2700/T + 2.72` cc/100 g (Talbot &
    /// Anyalebechi 1988, pure Al; PHYSICS.md). p below zero counts as zero.
    pub fn solubility(&self, t: f64, p: f64) -> f64 {
        let s = 10f64.powf(-2700.0 / t + 2.72) * MASS_FRACTION_PER_CC_100G;
        self.solubility_factor * s * (p.max(0.0) / STANDARD_PRESSURE).sqrt()
    }

    /// Sievert pressure p_S (Pa) of a dissolved mass fraction `c` at `t` (K): the
    /// gas pressure in equilibrium with it, `p° (c/(f S(T)))²`.
    pub fn sievert_pressure(&self, c: f64, t: f64) -> f64 {
        let s = self.solubility(t, STANDARD_PRESSURE);
        STANDARD_PRESSURE * (c.max(0.0) / s).powi(2)
    }

    /// Hydrogen diffusivity at `t` (K) and liquid fraction `g`: `g D_l + (1 − g) D_s`
    /// (the liquid/solid average of the mushy zone), m²/s.
    pub fn diffusivity(&self, t: f64, g: f64) -> f64 {
        let g = g.clamp(0.0, 1.0);
        g * self.liquid_diffusivity.at(t) + (1.0 - g) * self.solid_diffusivity.at(t)
    }

    /// Gas pressure in a pore whose interface has radius of curvature `r` at liquid
    /// pressure `p`, p + 2σ/r (Pa), at least [`MIN_GAS_PRESSURE`] (the curvature of
    /// a pore of radius r in `s` is [`Surroundings::curvature`]).
    pub fn pore_pressure(&self, p: f64, r: f64) -> f64 {
        (p.max(0.0) + 2.0 * self.surface_tension / r).max(MIN_GAS_PRESSURE)
    }

    /// Gas pressure of a pore of (equivalent) radius `r` in `s`: p + 2σ/r_c with
    /// its interface curvature r_c = [`Surroundings::curvature`] (Pa).
    pub fn gas_pressure_in(&self, s: &Surroundings, r: f64) -> f64 {
        self.pore_pressure(s.pressure, s.curvature(r))
    }

    /// Solubility C_P at the surface of a pore of radius `r` in `s` (mass
    /// fraction): at the local temperature and the pore's gas pressure.
    pub fn pore_solubility(&self, s: &Surroundings, r: f64) -> f64 {
        self.solubility(s.temperature, self.gas_pressure_in(s, r))
    }

    /// Shape factor at liquid fraction `g`: α in the mushy zone, 1 in the liquid.
    fn shape_at(&self, g: f64) -> f64 {
        if g < 1.0 {
            self.shape_factor
        } else {
            1.0
        }
    }

    /// Gas pressure of (2.7) for a pore of radius `r` in liquid of mass fraction `c`.
    fn volume_pressure(&self, s: &Surroundings, c: f64, r: f64) -> f64 {
        match self.gas_pressure {
            GasPressure::Sievert => self.sievert_pressure(c, s.temperature),
            GasPressure::Mechanical => self.gas_pressure_in(s, r),
        }
        .max(MIN_GAS_PRESSURE)
    }

    /// Volume (m³) of a pore holding `m` kg of hydrogen at temperature `t` in liquid
    /// at pressure `p`, in mechanical equilibrium: `(p + 2σ/r) 4πr³/3 = m R_H T`,
    /// i.e. `p r³ + 2σ r² = 3 m R_H T/(4π)`, solved for r by Newton from above (the
    /// left side is increasing and convex in r > 0, so the iterates decrease
    /// monotonically to the root). A pore whose root exceeds the confinement
    /// radius `r_c` has its interface pinned at that curvature:
    /// `V = m R_H T/(p + 2σ/r_c)` (continuous at r = r_c). The gas pressure is
    /// floored at [`MIN_GAS_PRESSURE`] like everywhere else.
    pub fn equilibrium_volume(&self, m: f64, t: f64, p: f64, confinement: f64) -> f64 {
        let rhs = 3.0 * m.max(0.0) * HYDROGEN_GAS_CONSTANT * t / (4.0 * PI);
        if rhs <= 0.0 {
            return 0.0;
        }
        let pl = p.max(0.0);
        let sigma2 = 2.0 * self.surface_tension;
        // Start above the root: each term alone bounds r from above.
        let mut r = f64::INFINITY;
        if pl > 0.0 {
            r = r.min((rhs / pl).cbrt());
        }
        if sigma2 > 0.0 {
            r = r.min((rhs / sigma2).sqrt());
        }
        if !r.is_finite() {
            return m * HYDROGEN_GAS_CONSTANT * t / MIN_GAS_PRESSURE;
        }
        for _ in 0..60 {
            let f = pl * r * r * r + sigma2 * r * r - rhs;
            let df = 3.0 * pl * r * r + 2.0 * sigma2 * r;
            let step = f / df;
            r -= step;
            if step.abs() <= 1e-15 * r {
                break;
            }
        }
        let volume = if r > confinement {
            m * HYDROGEN_GAS_CONSTANT * t / self.pore_pressure(pl, confinement)
        } else {
            4.0 / 3.0 * PI * r.powi(3)
        };
        // The floor: a gas pressure below MIN_GAS_PRESSURE counts as that.
        volume.min(m * HYDROGEN_GAS_CONSTANT * t / MIN_GAS_PRESSURE)
    }

    /// The pressure p_S must exceed for a pore to originate in `s` (Pa), (2.5b):
    /// `p + 2σ/r_c(r0)` ([`PoreOrigin::Laplace`]) or `p` ([`PoreOrigin::Sievert`]),
    /// both floored at [`MIN_GAS_PRESSURE`].
    pub fn origin_pressure(&self, s: &Surroundings) -> f64 {
        match self.origin {
            PoreOrigin::Laplace => self.gas_pressure_in(s, self.initial_radius()),
            PoreOrigin::Sievert => s.pressure.max(0.0).max(MIN_GAS_PRESSURE),
        }
    }

    /// The dissolved hydrogen (mass fraction) above which a pore originates in
    /// `s`: the solubility at [`Self::origin_pressure`]. The supersaturation above
    /// it is what the new pores may take from the liquid.
    pub fn origin_solubility(&self, s: &Surroundings) -> f64 {
        self.solubility(s.temperature, self.origin_pressure(s))
    }

    /// True when (2.5b) holds in `s` under [`Self::origin`]:
    /// `origin_pressure < p_S(C_l, T)`.
    pub fn can_originate(&self, s: &Surroundings) -> bool {
        s.liquid_fraction > 0.0
            && self.origin_pressure(s) < self.sievert_pressure(s.liquid_hydrogen, s.temperature)
    }
}

/// The local conditions around a pore population.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surroundings {
    /// Temperature (K).
    pub temperature: f64,
    /// Liquid pressure (Pa).
    pub pressure: f64,
    /// Liquid fraction (–).
    pub liquid_fraction: f64,
    /// Dissolved hydrogen in the liquid, far from the pore (mass fraction).
    pub liquid_hydrogen: f64,
    /// Largest radius of curvature of a pore's interface (m): `λ2/2` in the mushy
    /// zone with [`PoreConfinement::ArmSpacing`], `f64::INFINITY` for a free pore.
    pub confinement: f64,
}

impl Surroundings {
    /// Radius of curvature of the interface of a pore of (equivalent) radius `r`.
    pub fn curvature(&self, r: f64) -> f64 {
        r.min(self.confinement)
    }
}

/// One (mean) pore of a population.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pore {
    /// Volume (m³).
    pub volume: f64,
    /// Hydrogen mass (kg).
    pub hydrogen: f64,
    /// Time since origin τ (s).
    pub age: f64,
}

impl Pore {
    /// A new pore of radius r0 in `s`, holding its gas at the pressure of (2.7).
    pub fn originate(params: &PoreParams, s: &Surroundings) -> Pore {
        let volume = params.initial_volume();
        let p_g = params.volume_pressure(s, s.liquid_hydrogen, params.initial_radius());
        Pore {
            volume,
            hydrogen: p_g * volume / (HYDROGEN_GAS_CONSTANT * s.temperature),
            age: 0.0,
        }
    }

    /// Radius (2.8), (3V/4π)^⅓ (m).
    pub fn radius(&self) -> f64 {
        (3.0 * self.volume / (4.0 * PI)).cbrt()
    }
}

/// Integrates the growth of `count` pores per m³ of one cell over `dt` (s), with
/// the sink implicit in the liquid concentration (module doc). `capacity` is the
/// cell's `a = ∂Q_H/∂C_l` (kg/m³); `None` is an infinite reservoir (C_l fixed).
/// Returns the hydrogen mass that entered one pore (kg) and the cell's final
/// liquid concentration.
fn grow_population(
    params: &PoreParams,
    pore: &mut Pore,
    count: f64,
    s: &Surroundings,
    capacity: Option<f64>,
    dt: f64,
) -> (f64, f64) {
    let mut c = s.liquid_hydrogen;
    let mut taken = 0.0;
    if !dt.is_finite() || dt <= 0.0 || s.liquid_fraction <= 0.0 {
        return (taken, c);
    }
    let d = params.diffusivity(s.temperature, s.liquid_fraction);
    let alpha = params.shape_at(s.liquid_fraction);
    let sink = |k: f64| match capacity {
        Some(a) if a > 0.0 => count * k / a,
        Some(_) => f64::INFINITY,
        None => 0.0,
    };
    let mut remaining = dt;
    for piece_index in 0..MAX_PIECES {
        if remaining <= 0.0 {
            break;
        }
        let r = pore.radius();
        let c_p = params.pore_solubility(s, r);
        if c <= c_p || d <= 0.0 {
            pore.age += remaining;
            break;
        }
        let area_rate = alpha * 4.0 * PI * r * r * params.liquid_density * d;
        // Supersaturation ε = ρl (C_l − C_P)/ρ_g for the similarity factor.
        let chi = if params.flux == PoreFlux::Similarity {
            let rho_g = params.gas_pressure_in(s, r) / (HYDROGEN_GAS_CONSTANT * s.temperature);
            similarity_factor(params.liquid_density * (c - c_p) / rho_g)
        } else {
            1.0
        };
        // ∫ G dτ over [τ, τ + h] of the gradient factor G (module doc).
        let age = pore.age;
        let integral_at = |h: f64, r: f64| {
            let (t0, t1) = (age, age + h);
            let transient = |den: f64| (t1.sqrt() - t0.sqrt()) * 2.0 / den.sqrt();
            match params.flux {
                PoreFlux::BoundaryLayer => transient(4.0 * d),
                PoreFlux::EpsteinPlesset => h / r + transient(PI * d),
                PoreFlux::Similarity => chi * (h / r + transient(PI * d)),
            }
        };
        let integral = |h: f64| integral_at(h, r);
        // Piece length: the volume may grow by at most MAX_PIECE_GROWTH within it
        // (a few contractions of h; the gain is monotone in h).
        let p_g = params.volume_pressure(s, c, r);
        let dvdm = HYDROGEN_GAS_CONSTANT * s.temperature / p_g;
        let gain = |h: f64| {
            let k = area_rate * integral(h);
            dvdm * k * (c - c_p) / (1.0 + sink(k))
        };
        let mut h = remaining;
        if piece_index + 1 < MAX_PIECES {
            for _ in 0..8 {
                let dv = gain(h);
                if dv <= MAX_PIECE_GROWTH * pore.volume {
                    break;
                }
                h *= (0.9 * MAX_PIECE_GROWTH * pore.volume / dv).max(1e-3);
            }
        }
        // Midpoint corrector: r, C_P and the gas pressure at the piece's mid
        // volume make the piece second order in h.
        let v_mid = pore.volume + 0.5 * gain(h);
        let r_mid = (3.0 * v_mid / (4.0 * PI)).cbrt();
        let c_p_mid = params.pore_solubility(s, r_mid);
        let area_mid = alpha * 4.0 * PI * r_mid * r_mid * params.liquid_density * d;
        let k = area_mid * integral_at(h, r_mid);
        let dm = (k * (c - c_p_mid) / (1.0 + sink(k))).max(0.0);
        c -= match capacity {
            Some(a) if a > 0.0 => count * dm / a,
            _ => 0.0,
        };
        pore.hydrogen += dm;
        pore.volume = match params.gas_pressure {
            // (2.7) as the thesis writes it: dV = R_H T dm / p_S.
            GasPressure::Sievert => {
                pore.volume
                    + HYDROGEN_GAS_CONSTANT * s.temperature * dm / params.volume_pressure(s, c, r)
            }
            // The ideal gas itself, (p + 2σ/r) V = m R_H T: the volume rate then
            // includes −V dp_g/p_g (the Laplace pressure falls as the pore grows).
            GasPressure::Mechanical => {
                params.equilibrium_volume(pore.hydrogen, s.temperature, s.pressure, s.confinement)
            }
        };
        pore.age += h;
        taken += dm;
        remaining -= h;
    }
    (taken, c)
}

/// Grows one pore over `dt` (s) in an infinite reservoir at `s` (C_l fixed): the
/// single-pore model of (2.6)–(2.10). Returns the hydrogen mass that entered (kg).
pub fn grow(params: &PoreParams, pore: &mut Pore, s: &Surroundings, dt: f64) -> f64 {
    grow_population(params, pore, 1.0, s, None, dt).0
}

/// What one cell provides to the pore update.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellConditions {
    /// The surroundings (T, p, g_l, C_l,H).
    pub surroundings: Surroundings,
    /// `a = ∂Q_H/∂C_l` of the cell's hydrogen balance (kg/m³).
    pub capacity: f64,
    /// Free inclusions in the cell (1/m³).
    pub inclusions: f64,
    /// Liquid fraction at the start of the step (–): a cell that finishes
    /// solidifying within the step still had liquid during it.
    pub liquid_fraction_start: f64,
}

/// What the pore update did to one cell.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct CellExchange {
    /// Dissolved hydrogen taken into pores (kg/m³).
    pub hydrogen: f64,
    /// Inclusions consumed by new pores (1/m³), a share of the cell's free ones.
    pub inclusions: f64,
}

/// The pores of every cell.
/// `Clone` is deep; serde round trips are bit-exact.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoreField {
    /// Pores per m³ of the cell, N.
    count: Vec<f64>,
    /// The mean pore of the cell.
    pore: Vec<Pore>,
    /// Liquid fraction when the cell's first pores originated; −1 before.
    origin_fraction: Vec<f64>,
    /// Time of the first origin (s); −1 before.
    origin_time: Vec<f64>,
    /// Locked at complete solidification.
    locked: Vec<bool>,
    /// Pore origins added by an external model, waiting for (2.5b) (1/m³).
    pending: Vec<f64>,
    /// Time the cell entered the mushy zone (s), for its arm spacing; −1 before.
    mush_start: Vec<f64>,
}

impl PoreField {
    /// `n` cells without pores.
    pub fn new(n: usize) -> Self {
        Self {
            count: vec![0.0; n],
            pore: vec![
                Pore {
                    volume: 0.0,
                    hydrogen: 0.0,
                    age: 0.0
                };
                n
            ],
            origin_fraction: vec![-1.0; n],
            origin_time: vec![-1.0; n],
            locked: vec![false; n],
            pending: vec![0.0; n],
            mush_start: vec![-1.0; n],
        }
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.count.len()
    }

    /// True without cells.
    pub fn is_empty(&self) -> bool {
        self.count.is_empty()
    }

    /// Adds `density` (1/m³) externally supplied pore origins to `cell` (the bifilm
    /// feedback): they originate, like inclusions, when (2.5b) holds there.
    pub fn add_origins(&mut self, cell: usize, density: f64) {
        if let Some(p) = self.pending.get_mut(cell) {
            if density.is_finite() && density > 0.0 {
                *p += density;
            }
        }
    }

    /// Origins added externally and still waiting (1/m³) per cell.
    pub fn pending_origins(&self) -> &[f64] {
        &self.pending
    }

    /// One accepted step of `dt` ending at `time`: origin (2.5) and growth
    /// (2.6)–(2.10) in every cell. `cells` gives each cell's conditions; the
    /// returned exchange per cell is what the caller removes from the dissolved
    /// hydrogen and the free inclusions.
    pub fn step(
        &mut self,
        params: &PoreParams,
        cells: &[CellConditions],
        time: f64,
        dt: f64,
        out: &mut Vec<CellExchange>,
    ) -> Result<(), PoreError> {
        if cells.len() != self.len() {
            return Err(PoreError::SizeMismatch {
                what: "cell conditions",
                got: cells.len(),
                expected: self.len(),
            });
        }
        out.clear();
        for (k, cc) in cells.iter().enumerate() {
            let end = cc.surroundings;
            for (quantity, v) in [
                (
                    "liquid fraction at the step start",
                    cc.liquid_fraction_start,
                ),
                ("temperature", end.temperature),
                ("pressure", end.pressure),
                ("liquid fraction", end.liquid_fraction),
                ("liquid hydrogen", end.liquid_hydrogen),
                ("hydrogen capacity", cc.capacity),
                ("inclusions", cc.inclusions),
            ] {
                if !v.is_finite() {
                    return Err(PoreError::NonFinite {
                        cell: k,
                        quantity,
                        value: v,
                    });
                }
            }
            let mut exchange = CellExchange::default();
            if self.locked[k] {
                out.push(exchange);
                continue;
            }
            // The step's mean liquid fraction: a cell that finishes its eutectic
            // within one step (g 0.4 → 0 on the plateau) had liquid during it, and
            // its last liquid, the richest in hydrogen (C_l at g → 0 is the
            // committed value), may still originate and grow pores.
            let g_step = 0.5 * (cc.liquid_fraction_start.max(0.0) + end.liquid_fraction.max(0.0));
            if g_step <= 0.0 {
                // (2.6) only while liquid surrounds the pores: sizes lock.
                self.locked[k] = self.count[k] > 0.0;
                out.push(exchange);
                continue;
            }
            if self.mush_start[k] < 0.0 && g_step < 1.0 {
                self.mush_start[k] = time - dt;
            }
            let confinement = match params.confinement {
                PoreConfinement::ArmSpacing if g_step < 1.0 => {
                    0.5 * params.arm_spacing.at(time - self.mush_start[k])
                }
                _ => f64::INFINITY,
            };
            let s = Surroundings {
                liquid_fraction: g_step,
                confinement,
                ..end
            };
            let mut c = s.liquid_hydrogen;
            // (2.5): free inclusions and externally added origins become pores.
            let candidates = cc.inclusions.max(0.0) + self.pending[k];
            if candidates > 0.0 && params.can_originate(&s) {
                let new = Pore::originate(params, &s);
                // (2.5b): the solubility at the criterion's pressure (for
                // "laplace" C_P of the r0 nucleus).
                let c_p = params.origin_solubility(&s);
                let available = (cc.capacity * (c - c_p)).max(0.0);
                // As many sites as the supersaturation can fill become pores; the
                // rest wait for more (a fraction of every kind of site).
                let born = candidates.min(available / new.hydrogen);
                if born > 0.0 {
                    let share = born / candidates;
                    let n0 = self.count[k];
                    let total = n0 + born;
                    let p = &mut self.pore[k];
                    p.volume = (n0 * p.volume + born * new.volume) / total;
                    p.hydrogen = (n0 * p.hydrogen + born * new.hydrogen) / total;
                    if n0 == 0.0 {
                        p.age = 0.0;
                        self.origin_fraction[k] = s.liquid_fraction;
                        self.origin_time[k] = time - dt;
                    }
                    self.count[k] = total;
                    let needed = born * new.hydrogen;
                    exchange.hydrogen += needed;
                    exchange.inclusions = share * cc.inclusions.max(0.0);
                    self.pending[k] *= 1.0 - share;
                    if cc.capacity > 0.0 {
                        c -= needed / cc.capacity;
                    }
                }
            }
            if self.count[k] > 0.0 {
                let here = Surroundings {
                    liquid_hydrogen: c,
                    ..s
                };
                let (dm, _) = grow_population(
                    params,
                    &mut self.pore[k],
                    self.count[k],
                    &here,
                    Some(cc.capacity),
                    dt,
                );
                exchange.hydrogen += self.count[k] * dm;
            }
            if end.liquid_fraction <= 0.0 {
                self.locked[k] = self.count[k] > 0.0;
            }
            out.push(exchange);
        }
        Ok(())
    }

    /// Pore volume fraction f = N V_P per cell (–).
    pub fn porosity(&self) -> Vec<f64> {
        self.count
            .iter()
            .zip(&self.pore)
            .map(|(n, p)| n * p.volume)
            .collect()
    }

    /// Mean pore diameter 2 r_P per cell (m); 0 without pores.
    pub fn diameter(&self) -> Vec<f64> {
        self.count
            .iter()
            .zip(&self.pore)
            .map(|(&n, p)| if n > 0.0 { 2.0 * p.radius() } else { 0.0 })
            .collect()
    }

    /// Pores per m³ per cell.
    pub fn count(&self) -> &[f64] {
        &self.count
    }

    /// Liquid fraction at which each cell's pores originated; −1 without pores.
    pub fn origin_fraction(&self) -> &[f64] {
        &self.origin_fraction
    }

    /// Time each cell's pores originated (s); −1 without pores.
    pub fn origin_time(&self) -> &[f64] {
        &self.origin_time
    }

    /// Hydrogen held in pores per cell, N m_H (kg/m³).
    pub fn hydrogen(&self) -> Vec<f64> {
        self.count
            .iter()
            .zip(&self.pore)
            .map(|(n, p)| n * p.hydrogen)
            .collect()
    }

    /// True where the cell's pores are locked (complete solidification).
    pub fn locked(&self) -> &[bool] {
        &self.locked
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn liquid(c: f64) -> Surroundings {
        Surroundings {
            temperature: 870.0,
            pressure: STANDARD_PRESSURE,
            liquid_fraction: 1.0,
            liquid_hydrogen: c,
            confinement: f64::INFINITY,
        }
    }

    #[test]
    fn sievert_pressure_inverts_the_solubility() {
        // p_S(C(T, p)) = p: the two are one law; round-off only.
        let p = PoreParams::a356();
        for (t, pr) in [(850.0, 2e5), (900.0, 101_325.0), (930.0, 5e4)] {
            let c = p.solubility(t, pr);
            assert!((p.sievert_pressure(c, t) / pr - 1.0).abs() < 1e-12);
        }
        // log10 S(900 K) = −3 + 2.72 ⇒ S = 0.5248 cc/100 g = 4.686e-7 (1 atm).
        let s = p.solubility(900.0, STANDARD_PRESSURE);
        assert!((s / (10f64.powf(-0.28) * MASS_FRACTION_PER_CC_100G) - 1.0).abs() < 1e-14);
        assert!((s - 4.686e-7).abs() < 1e-10);
    }

    #[test]
    fn a_boundary_layer_pore_without_surface_tension_follows_its_closed_form() {
        // σ = 0, p_g = p (mechanical), constant C_l: dV/dt = (R T/p) 4π r² ρl D ΔC
        // /√(4Dt) ⇒ dr/dt = ε √D/(2√t), ε = ρl ΔC R T/p ⇒ r = r0 + ε √(D t).
        // Midpoint pieces of ≤ 5 % volume growth are second order; the error is
        // largest at the first output (the fastest relative growth), 2e-4 allows for it.
        let mut p = PoreParams::a356();
        p.surface_tension = 0.0;
        p.gas_pressure = GasPressure::Mechanical;
        let s = liquid(3.0 * p.solubility(870.0, STANDARD_PRESSURE));
        let c_p = p.solubility(870.0, STANDARD_PRESSURE);
        let d = p.diffusivity(870.0, 1.0);
        let eps = p.liquid_density * (s.liquid_hydrogen - c_p) * HYDROGEN_GAS_CONSTANT * 870.0
            / STANDARD_PRESSURE;
        let mut pore = Pore::originate(&p, &s);
        let r0 = pore.radius();
        let mut t = 0.0;
        for dt in [0.01, 0.09, 0.9, 9.0] {
            grow(&p, &mut pore, &s, dt);
            t += dt;
            let exact = r0 + eps * (d * t).sqrt();
            let err = pore.radius() / exact - 1.0;
            assert!(
                err.abs() < 2e-4,
                "t {t}: r {} vs {exact} ({err:e})",
                pore.radius()
            );
        }
    }

    #[test]
    fn the_similarity_factor_reproduces_scriven_growth() {
        // χ(ε) turns the Epstein–Plesset root β_EP(χ ε) into Scriven's β_S(ε):
        // checked at table nodes and between them (interpolation < 1e-4).
        for eps in [1e-6, 3.3e-5, 1e-3, 0.0123, 0.047, 0.1, 0.53, 1.0, 3.1, 7.0] {
            let chi = similarity_factor(eps);
            let e = chi * eps;
            let beta_ep = 0.5 * (e / PI.sqrt() + (e * e / PI + 2.0 * e).sqrt());
            let beta_s = crate::casting::similarity::scriven_beta(eps, 1.0).unwrap();
            assert!(
                (beta_ep / beta_s - 1.0).abs() < 1e-4,
                "eps {eps}: {beta_ep} vs {beta_s}"
            );
        }
        assert_eq!(similarity_factor(0.0), 1.0);
        assert!((similarity_factor(1e-9) - 1.0).abs() < 1e-3);
    }

    #[test]
    fn the_mechanical_volume_solves_the_equation_of_state() {
        // (p + 2σ/r) V = m R T at the returned V, to round-off; σ = 0 gives
        // V = m R T/p exactly.
        let p = PoreParams::a356();
        for (m, t, pr) in [
            (1e-18, 870.0, 1e5),
            (1e-12, 850.0, 2e5),
            (1e-20, 900.0, 0.0),
        ] {
            let v = p.equilibrium_volume(m, t, pr, f64::INFINITY);
            let r = (3.0 * v / (4.0 * PI)).cbrt();
            let lhs = (pr + 2.0 * p.surface_tension / r) * v;
            assert!((lhs / (m * HYDROGEN_GAS_CONSTANT * t) - 1.0).abs() < 1e-12);
        }
        let q = PoreParams {
            surface_tension: 0.0,
            ..PoreParams::a356()
        };
        let v = q.equilibrium_volume(1e-15, 870.0, 1e5, f64::INFINITY);
        assert!((v / (1e-15 * HYDROGEN_GAS_CONSTANT * 870.0 / 1e5) - 1.0).abs() < 1e-14);
    }

    #[test]
    fn the_implicit_sink_never_overshoots_and_conserves() {
        // A huge pore count in a small reservoir: the liquid drops to the pore
        // solubility, not below; the hydrogen taken equals N Δm exactly.
        let p = PoreParams {
            flux: PoreFlux::EpsteinPlesset,
            ..PoreParams::a356()
        };
        let c0 = 4.0 * p.solubility(870.0, STANDARD_PRESSURE);
        let s = liquid(c0);
        let mut pore = Pore::originate(&p, &s);
        let n = 1e14;
        let a = 2420.0;
        let (dm, c) = grow_population(&p, &mut pore, n, &s, Some(a), 10.0);
        let c_p = p.solubility(870.0, p.pore_pressure(s.pressure, pore.radius()));
        assert!(c >= c_p * (1.0 - 1e-9), "overshoot: {c} < {c_p}");
        assert!(((c0 - c) * a / (n * dm) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn a_confined_pore_holds_its_gas_at_the_arm_spacing_curvature() {
        // Past r_c the equation of state is linear, V = m R T/(p + 2σ/r_c), and
        // continuous with the free sphere at r = r_c (both to round-off).
        let p = PoreParams::a356();
        let (t, pr, rc): (f64, f64, f64) = (860.0, 1.05e5, 10e-6);
        let sphere = 4.0 / 3.0 * PI * rc.powi(3);
        let m_c = (pr + 2.0 * p.surface_tension / rc) * sphere / (HYDROGEN_GAS_CONSTANT * t);
        let at_rc = p.equilibrium_volume(m_c, t, pr, rc);
        assert!((at_rc / sphere - 1.0).abs() < 1e-12, "{at_rc} vs {sphere}");
        for m in [2.0 * m_c, 50.0 * m_c] {
            let v = p.equilibrium_volume(m, t, pr, rc);
            let exact = m * HYDROGEN_GAS_CONSTANT * t / (pr + 2.0 * p.surface_tension / rc);
            assert!((v / exact - 1.0).abs() < 1e-14, "m {m}: {v} vs {exact}");
            assert!(v > p.equilibrium_volume(m, t, pr, 0.5 * rc));
        }
        // A smaller pore is unaffected.
        let free = p.equilibrium_volume(0.5 * m_c, t, pr, f64::INFINITY);
        assert_eq!(p.equilibrium_volume(0.5 * m_c, t, pr, rc), free);
    }

    #[test]
    fn a_confined_population_drains_its_cell_to_the_pinned_solubility() {
        // Many pores in a closed cell, 2000 s: long enough to reach equilibrium
        // (200 s is not; 1e-6 asserted): the
        // liquid ends at the solubility of the pinned gas pressure p + 2σ/r_c
        // (not of p + 2σ/r of the larger equivalent sphere), the pores hold what
        // the liquid lost and their volume is m R T/(p + 2σ/r_c).
        let p = PoreParams {
            flux: PoreFlux::Similarity,
            gas_pressure: GasPressure::Mechanical,
            confinement: PoreConfinement::ArmSpacing,
            ..PoreParams::a356()
        };
        let rc = 8e-6;
        let s = Surroundings {
            liquid_fraction: 0.5,
            confinement: rc,
            ..liquid(4.0 * p.solubility(870.0, STANDARD_PRESSURE))
        };
        let mut pore = Pore::originate(&p, &s);
        let (n, a) = (2e11, 1500.0);
        let (dm, c) = grow_population(&p, &mut pore, n, &s, Some(a), 2000.0);
        let pinned = STANDARD_PRESSURE + 2.0 * p.surface_tension / rc;
        let c_eq = p.solubility(870.0, pinned);
        assert!(
            pore.radius() > 2.0 * rc,
            "not confined: r {}",
            pore.radius()
        );
        assert!((c / c_eq - 1.0).abs() < 1e-6, "C_l {c} vs {c_eq}");
        assert!(((s.liquid_hydrogen - c) * a / (n * dm) - 1.0).abs() < 1e-9);
        let v = pore.hydrogen * HYDROGEN_GAS_CONSTANT * 870.0 / pinned;
        assert!((pore.volume / v - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_arm_spacing_follows_the_mean_mushy_cooling_rate() {
        // λ2 = a (ΔT_f/t_m)^(−n): after t_m = ΔT_f/Ṫ it is a Ṫ^(−n); it coarsens
        // with the mush time; a = 0 is the constant.
        let law = ArmSpacing {
            constant: 30e-6,
            coefficient: 40e-6,
            exponent: 1.0 / 3.0,
            freezing_range: 38.0,
        };
        let at_10 = law.at(3.8);
        assert!((at_10 / (40e-6 * 10f64.powf(-1.0 / 3.0)) - 1.0).abs() < 1e-14);
        assert!(law.at(380.0) > law.at(38.0) && law.at(38.0) > at_10);
        assert!(law.at(0.0).is_finite() && law.at(0.0) > 0.0);
        let constant = ArmSpacing {
            coefficient: 0.0,
            ..law
        };
        assert_eq!(constant.at(12.0), 30e-6);
    }

    #[test]
    fn origin_needs_the_sievert_pressure_above_the_pore_pressure() {
        let p = PoreParams::a356();
        let r0 = p.initial_radius();
        let threshold = p.solubility(870.0, STANDARD_PRESSURE + 2.0 * 0.86 / r0);
        assert!(!p.can_originate(&liquid(0.99 * threshold)));
        assert!(p.can_originate(&liquid(1.01 * threshold)));
    }

    #[test]
    fn the_sievert_origin_needs_the_sievert_pressure_above_the_liquid_pressure_only() {
        // origin = "sievert": p < p_S, the threshold is the solubility at p itself
        // (C(T, p) ↔ p_S = p, one law); 2σ/r0 ≈ 11 atm at r0 = 1.5 µm is gone, so
        // the threshold is √12 ≈ 3.5 times lower than the laplace one.
        let laplace = PoreParams::a356();
        let p = PoreParams {
            origin: PoreOrigin::Sievert,
            ..laplace.clone()
        };
        let threshold = p.solubility(870.0, STANDARD_PRESSURE);
        assert!(!p.can_originate(&liquid(0.99 * threshold)));
        assert!(p.can_originate(&liquid(1.01 * threshold)));
        assert_eq!(p.origin_solubility(&liquid(0.0)), threshold);
        let ratio = laplace.origin_solubility(&liquid(0.0)) / threshold;
        let r0 = laplace.initial_radius();
        let expected = (1.0 + 2.0 * 0.86 / (r0 * STANDARD_PRESSURE)).sqrt();
        assert!(
            (ratio / expected - 1.0).abs() < 1e-14,
            "{ratio} vs {expected}"
        );
        // A cut-off pocket (p ≤ 0) still needs the floor MIN_GAS_PRESSURE.
        let sucking = Surroundings {
            pressure: -5e4,
            ..liquid(0.0)
        };
        assert_eq!(p.origin_pressure(&sucking), MIN_GAS_PRESSURE);
    }

    #[test]
    fn too_many_too_large_origins_are_refused_with_the_bound() {
        let p = PoreParams {
            inclusion_density: 1e15,
            initial_diameter: 50e-6,
            ..PoreParams::a356()
        };
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("porosity.n0") && e.contains("smaller d0"), "{e}");
    }
}
