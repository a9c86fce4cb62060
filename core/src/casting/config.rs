//! The typed configuration of a casting scene: [`CastingConfig`].
//!
//! One struct, filled from TOML scene files ([`CastingConfig::from_toml_str`]) and
//! from FMU parameters (through [`crate::casting::params::casting_params`]). Validation
//! ([`CastingConfig::validate`]) uses the ranges of the parameter registry, so the
//! scene file and the FMU refuse the same values with the same message.
//!
//! Units at the edge: compositions in wt%, liquidus slopes in K/wt%; everything
//! else SI. The defaults are the A356 plate of PHYSICS.md ("A356 property
//! defaults"): Al–7Si–0.35Mg, 26 × 300 mm, 958 K initial, bottom chill.

use serde::{Deserialize, Serialize};

use super::porosity::CC_PER_100G_PER_WT_PERCENT;
use super::solidification::{Alloy, Microsegregation, Solute};
use super::solute::{Closure, Diffusivity, SoluteError, SoluteSpec};
use crate::config::{format_number, ConfigError, Preset};

/// Domain size.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DomainConfig {
    /// Width along x (m).
    pub width: f64,
    /// Height along y (m), gravity along −y.
    pub height: f64,
}

impl Default for DomainConfig {
    fn default() -> Self {
        Self {
            width: 0.026,
            height: 0.3,
        }
    }
}

/// Mesh; `None` ⇒ from the preset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct MeshConfig {
    /// Cells along x.
    pub nx: Option<u32>,
    /// Cells along y.
    pub ny: Option<u32>,
    /// Last/first cell width ratio along x (1 = uniform).
    pub grading_x: Option<f64>,
    /// Last/first cell height ratio along y (1 = uniform, < 1 refines at the top).
    pub grading_y: Option<f64>,
}

/// Silicon (the eutectic-forming solute); wt% and K/wt%.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SiConfig {
    /// Nominal composition (wt%).
    pub c0: f64,
    /// Partition coefficient (–).
    pub k: f64,
    /// Liquidus slope (K/wt%).
    pub m: f64,
    /// Eutectic composition (wt%).
    pub c_eutectic: f64,
    /// Solutal expansion coefficient β_C of the liquid (1/wt%), (2.2):
    /// ρ = ρl[1 − β_T (T − T_ref) − Σ β_C (C_l − C_ref)].
    pub beta_c: f64,
    /// Diffusion coefficient in the liquid D (m²/s), (2.4).
    pub diffusivity: f64,
}

impl Default for SiConfig {
    fn default() -> Self {
        Self {
            c0: 7.0,
            k: 0.13,
            m: -6.62,
            c_eutectic: 12.6,
            beta_c: SI_BETA_C,
            diffusivity: SOLUTE_DIFFUSIVITY,
        }
    }
}

/// Default solutal expansion of Si in liquid Al (1/wt%) *(default)*: ideal volume
/// mixing of the pure liquids at the melting point, β_C = −(1 − ρ_Al/ρ_Si) per unit
/// mass fraction with ρ_Al = 2377 kg/m³ (Assael et al. 2006) and ρ_Si = 2570 kg/m³:
/// −0.075 per mass fraction. Negative: Si-rich liquid is denser (Schmitz, Brillo et
/// al. 2012 measured the density rising with Si).
pub const SI_BETA_C: f64 = -7.5e-4;
/// Default solutal expansion of Mg in liquid Al (1/wt%) *(default)*: ideal mixing with
/// ρ_Mg = 1584 kg/m³, +0.50 per mass fraction (Mg-rich liquid is lighter).
pub const MG_BETA_C: f64 = 5.0e-3;
/// Default liquid diffusivity of Si and Mg in Al (m²/s).
pub const SOLUTE_DIFFUSIVITY: f64 = super::solute::DEFAULT_LIQUID_DIFFUSIVITY;

/// Magnesium; wt% and K/wt%.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MgConfig {
    /// Nominal composition (wt%).
    pub c0: f64,
    /// Partition coefficient (–).
    pub k: f64,
    /// Liquidus slope (K/wt%).
    pub m: f64,
    /// Solutal expansion coefficient β_C of the liquid (1/wt%).
    pub beta_c: f64,
    /// Diffusion coefficient in the liquid (m²/s).
    pub diffusivity: f64,
}

impl Default for MgConfig {
    fn default() -> Self {
        Self {
            c0: 0.35,
            k: 0.45,
            m: -5.9,
            beta_c: MG_BETA_C,
            diffusivity: SOLUTE_DIFFUSIVITY,
        }
    }
}

/// Dissolved hydrogen: complete diffusion in the solid (lever rule), no effect on
/// the liquidus. Concentration at the edge in cc(STP)/100 g (1 wt% = 1.12e4 cc/100g).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HydrogenConfig {
    /// Initial dissolved hydrogen (cc(STP)/100 g).
    pub c0: f64,
    /// Partition coefficient k_H (–).
    pub k: f64,
    /// Arrhenius prefactor of the liquid diffusivity D_H = D0 exp(−Q/(R T)) (m²/s).
    pub d0_liquid: f64,
    /// Activation energy of the liquid diffusivity (J/mol).
    pub q_liquid: f64,
    /// Arrhenius prefactor of the solid diffusivity (m²/s), used by the pores in
    /// the mushy zone.
    pub d0_solid: f64,
    /// Activation energy of the solid diffusivity (J/mol).
    pub q_solid: f64,
}

impl Default for HydrogenConfig {
    fn default() -> Self {
        // PHYSICS.md: k_H 0.069; D_H liquid 2.34e-4 exp(−62 760/(R T)) (Vashchenko
        // 1972), solid 4.58e-6 exp(−37 030/(R T)) (Ichimura et al. 1979).
        Self {
            c0: 0.25,
            k: 0.069,
            d0_liquid: 2.34e-4,
            q_liquid: 62_760.0,
            d0_solid: 4.58e-6,
            q_solid: 37_030.0,
        }
    }
}

impl HydrogenConfig {
    /// Initial hydrogen as a mass fraction (–).
    pub fn mass_fraction(&self) -> f64 {
        self.c0 / CC_PER_100G_PER_WT_PERCENT / 100.0
    }
}

/// Alloy properties (SI except compositions).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AlloyConfig {
    /// Solvent melting point T_m (K).
    pub t_melt: f64,
    /// Latent heat L (J/kg).
    pub latent_heat: f64,
    /// Liquid density (kg/m³).
    pub rho_l: f64,
    /// Solid density (kg/m³).
    pub rho_s: f64,
    /// Liquid specific heat (J/(kg K)).
    pub c_l: f64,
    /// Solid specific heat (J/(kg K)).
    pub c_s: f64,
    /// Liquid conductivity (W/(m K)).
    pub k_l: f64,
    /// Solid conductivity (W/(m K)).
    pub k_s: f64,
    /// Microsegregation model.
    pub microsegregation: Microsegregation,
    /// Silicon.
    pub si: SiConfig,
    /// Magnesium.
    pub mg: MgConfig,
    /// Dissolved hydrogen.
    pub h: HydrogenConfig,
}

impl Default for AlloyConfig {
    fn default() -> Self {
        Self {
            t_melt: 933.5,
            latent_heat: 3.89e5,
            rho_l: 2420.0,
            rho_s: 2580.0,
            c_l: 1180.0,
            c_s: 1100.0,
            k_l: 80.0,
            k_s: 150.0,
            microsegregation: Microsegregation::Scheil,
            si: SiConfig::default(),
            mg: MgConfig::default(),
            h: HydrogenConfig::default(),
        }
    }
}

impl AlloyConfig {
    /// The SI alloy of the solver (wt% → mass fraction, K/wt% → K).
    pub fn to_alloy(&self) -> Alloy {
        Alloy {
            t_melt: self.t_melt,
            latent_heat: self.latent_heat,
            rho_l: self.rho_l,
            rho_s: self.rho_s,
            c_l: self.c_l,
            c_s: self.c_s,
            k_l: self.k_l,
            k_s: self.k_s,
            microsegregation: self.microsegregation,
            solutes: vec![
                Solute {
                    c0: self.si.c0 / 100.0,
                    k: self.si.k,
                    m: self.si.m * 100.0,
                    c_eutectic: Some(self.si.c_eutectic / 100.0),
                },
                Solute {
                    c0: self.mg.c0 / 100.0,
                    k: self.mg.k,
                    m: self.mg.m * 100.0,
                    c_eutectic: None,
                },
            ],
        }
    }
}

/// Initial state: uniform temperature, all liquid above the liquidus.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct InitialConfig {
    /// Initial temperature (K).
    pub temperature: f64,
}

impl Default for InitialConfig {
    fn default() -> Self {
        Self { temperature: 958.0 }
    }
}

/// Thermal boundary condition kind of one wall.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WallKind {
    /// Zero heat flux.
    Insulated,
    /// Fixed wall temperature `temperature`.
    Fixed,
    /// Heat-transfer coefficient `htc` to `ambient`.
    Convective,
}

impl WallKind {
    /// FMU integer code: 0 insulated, 1 fixed, 2 convective.
    pub fn code(self) -> i32 {
        match self {
            WallKind::Insulated => 0,
            WallKind::Fixed => 1,
            WallKind::Convective => 2,
        }
    }

    /// Inverse of [`Self::code`].
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(WallKind::Insulated),
            1 => Some(WallKind::Fixed),
            2 => Some(WallKind::Convective),
            _ => None,
        }
    }
}

/// One wall. Only the fields its `kind` needs are used.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WallConfig {
    /// Kind of condition.
    pub kind: WallKind,
    /// Wall temperature for `fixed` (K).
    pub temperature: f64,
    /// Heat-transfer coefficient for `convective` (W/(m² K)).
    pub htc: f64,
    /// Ambient temperature for `convective` (K).
    pub ambient: f64,
    /// Flow condition (with `physics.flow`): true = an opening, stress-free, through
    /// which melt feeds the shrinkage (a riser); false = a no-slip mould wall.
    pub open: bool,
}

impl Default for WallConfig {
    fn default() -> Self {
        Self {
            kind: WallKind::Insulated,
            temperature: 300.0,
            htc: 0.0,
            ambient: 300.0,
            open: false,
        }
    }
}

impl WallConfig {
    fn convective(htc: f64) -> Self {
        Self {
            kind: WallKind::Convective,
            htc,
            ..Self::default()
        }
    }
}

/// The four walls.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BoundaryConfig {
    /// x = 0.
    pub left: WallConfig,
    /// x = width.
    pub right: WallConfig,
    /// y = 0 (the chill of the plate).
    pub bottom: WallConfig,
    /// y = height (open top of the plate).
    pub top: WallConfig,
}

/// Plate defaults: see scenes/a356-plate-thermal.toml for the reasoning.
pub const PLATE_CHILL_HTC: f64 = 3000.0;
/// Weak side cooling of the plate (W/(m² K)).
pub const PLATE_SIDE_HTC: f64 = 50.0;

impl Default for BoundaryConfig {
    fn default() -> Self {
        Self {
            left: WallConfig::convective(PLATE_SIDE_HTC),
            right: WallConfig::convective(PLATE_SIDE_HTC),
            bottom: WallConfig::convective(PLATE_CHILL_HTC),
            top: WallConfig {
                open: true,
                ..WallConfig::default()
            },
        }
    }
}

/// Time control.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TimeConfig {
    /// End time of a native run (s).
    pub end: f64,
    /// Internal time step (s); `None` ⇒ from the preset.
    pub dt: Option<f64>,
    /// Stop a native run once the casting is fully solid.
    pub stop_when_solid: bool,
}

impl Default for TimeConfig {
    fn default() -> Self {
        Self {
            end: 3000.0,
            dt: None,
            stop_when_solid: true,
        }
    }
}

/// Newton solver.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SolverConfig {
    /// Largest cell energy residual, as a temperature (K); `None` ⇒ preset.
    pub tolerance: Option<f64>,
    /// Newton iterations per sub-step before the sub-step is halved.
    pub max_iterations: u32,
    /// Convergence of the energy–solute–flow coupling within a sub-step: largest
    /// change of a cell's liquid fraction between two coupling iterations (–).
    pub coupling_tolerance: f64,
    /// Coupling iterations per sub-step before the sub-step is halved.
    pub coupling_iterations: u32,
}

impl Default for SolverConfig {
    fn default() -> Self {
        Self {
            tolerance: None,
            max_iterations: 30,
            coupling_tolerance: 1e-4,
            coupling_iterations: 20,
        }
    }
}

/// Which physics a scene models ("model only what a scene requires", DESIGN.md):
/// with everything off the model is the conduction-only thermal solver.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct PhysicsConfig {
    /// Mushy-zone and bulk liquid flow, (2.1)–(2.2).
    pub flow: bool,
    /// Transported solutes, (2.4).
    pub solutes: SoluteSwitches,
    /// Hydrogen microporosity (2.5)–(2.12); needs `solutes.h`.
    pub porosity: bool,
}

/// `[porosity]`: the pore micro-model (2.5)–(2.12), used with `physics.porosity`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PorosityConfig {
    /// Initial pore diameter d0 (m).
    pub d0: f64,
    /// Initial inclusion density n0 (1/m³), inside the inclusion box.
    pub n0: f64,
    /// Pore shape factor α (2.10) in the mushy zone (–).
    pub alpha: f64,
    /// Pore–liquid surface tension σ (N/m).
    pub sigma: f64,
    /// Alloy correction f of the hydrogen solubility, C = f S(T) √(p/p°) (–).
    pub solubility_factor: f64,
    /// Origin criterion (2.5b): "laplace" (p + 2σ/r0 < p_S, as written) or
    /// "sievert" (p < p_S).
    pub origin: crate::casting::porosity::PoreOrigin,
    /// Radial gradient at the pore (2.9): the thesis's boundary layer √(4 D t), or
    /// Epstein–Plesset.
    pub flux: crate::casting::porosity::PoreFlux,
    /// Gas pressure of (2.7): the Sievert pressure (thesis) or p + 2σ/r.
    pub gas_pressure: crate::casting::porosity::GasPressure,
    /// The liquid pressure the pores see: metallostatic, or the flow's (with the
    /// Darcy feeding drop).
    pub pressure: crate::casting::porosity::PorePressure,
    /// Bound of the pore interface's curvature in the mushy zone: "free" (the
    /// thesis) or "arm-spacing" (r_c = λ2/2).
    pub confinement: crate::casting::porosity::PoreConfinement,
    /// a of the pores' arm spacing λ2 = a Ṫ^(−n), Ṫ the mean cooling rate of the
    /// cell's mush so far (m at 1 K/s); 0 = the constant `flow.lambda2`.
    pub lambda2_coefficient: f64,
    /// n of λ2 = a Ṫ^(−n) (–).
    pub lambda2_exponent: f64,
    /// Partition coefficient of the inclusions between solid and liquid (–);
    /// 1 = engulfed by the solid as it forms (no segregation of inclusions).
    pub inclusion_partition: f64,
    /// The box holding the initial inclusions (m): x_min, x_max, y_min, y_max; no
    /// inclusions outside it (n(x, 0) = 0 there).
    pub inclusion_x_min: f64,
    /// See `inclusion_x_min`.
    pub inclusion_x_max: f64,
    /// See `inclusion_x_min`.
    pub inclusion_y_min: f64,
    /// See `inclusion_x_min`.
    pub inclusion_y_max: f64,
}

impl Default for PorosityConfig {
    fn default() -> Self {
        // PHYSICS.md A356 case: d0 3 µm, n0 2e11 m⁻³, α 1, σ 0.86 N/m; the thesis's
        // closures; inclusions everywhere.
        Self {
            d0: 3e-6,
            n0: 2e11,
            alpha: 1.0,
            sigma: 0.86,
            solubility_factor: 1.0,
            origin: crate::casting::porosity::PoreOrigin::Laplace,
            flux: crate::casting::porosity::PoreFlux::BoundaryLayer,
            gas_pressure: crate::casting::porosity::GasPressure::Sievert,
            pressure: crate::casting::porosity::PorePressure::Metallostatic,
            confinement: crate::casting::porosity::PoreConfinement::Free,
            lambda2_coefficient: 0.0,
            lambda2_exponent: 1.0 / 3.0,
            inclusion_partition: 1.0,
            inclusion_x_min: 0.0,
            inclusion_x_max: 1e3,
            inclusion_y_min: 0.0,
            inclusion_y_max: 1e3,
        }
    }
}

impl PorosityConfig {
    /// The pore model's parameters with the alloy's liquid density and hydrogen
    /// diffusivities, and the flow's constant arm spacing `lambda2` (m) for the
    /// confinement. The arm-spacing law's freezing range is the caller's (the
    /// enthalpy table's liquidus − solidus; 38 K, A356, until then).
    pub fn pore_params(
        &self,
        alloy: &AlloyConfig,
        lambda2: f64,
    ) -> crate::casting::porosity::PoreParams {
        crate::casting::porosity::PoreParams {
            initial_diameter: self.d0,
            inclusion_density: self.n0,
            shape_factor: self.alpha,
            surface_tension: self.sigma,
            solubility_factor: self.solubility_factor,
            origin: self.origin,
            flux: self.flux,
            gas_pressure: self.gas_pressure,
            confinement: self.confinement,
            arm_spacing: crate::casting::porosity::ArmSpacing {
                constant: lambda2,
                coefficient: self.lambda2_coefficient,
                exponent: self.lambda2_exponent,
                freezing_range: 38.0,
            },
            liquid_density: alloy.rho_l,
            liquid_diffusivity: Diffusivity::Arrhenius {
                d0: alloy.h.d0_liquid,
                activation_energy: alloy.h.q_liquid,
            },
            solid_diffusivity: Diffusivity::Arrhenius {
                d0: alloy.h.d0_solid,
                activation_energy: alloy.h.q_solid,
            },
        }
    }

    /// True when the point (x, y) lies in the inclusion box.
    pub fn holds_inclusions(&self, x: f64, y: f64) -> bool {
        (self.inclusion_x_min..=self.inclusion_x_max).contains(&x)
            && (self.inclusion_y_min..=self.inclusion_y_max).contains(&y)
    }
}

/// One switch per solute of (2.4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct SoluteSwitches {
    /// Silicon, negligible solid diffusion.
    pub si: bool,
    /// Magnesium, negligible solid diffusion.
    pub mg: bool,
    /// Hydrogen, complete solid diffusion.
    pub h: bool,
}

impl SoluteSwitches {
    /// True when any solute is transported.
    pub fn any(&self) -> bool {
        self.si || self.mg || self.h
    }
}

/// Liquid flow properties (used with `physics.flow`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FlowConfig {
    /// Liquid dynamic viscosity μl (Pa s).
    pub viscosity: f64,
    /// Secondary dendrite arm spacing λ2 of the Kozeny–Carman permeability
    /// K = λ2² g_l³ / (180 (1 − g_l)²) (m).
    pub lambda2: f64,
    /// Thermal expansion coefficient β_T of the liquid (1/K).
    pub beta_t: f64,
    /// Reference temperature of the Boussinesq density (K); `None` ⇒ the liquidus.
    pub t_ref: Option<f64>,
    /// Multiplier of the buoyancy force (0 = off, 1 = nominal).
    pub buoyancy_scale: f64,
    /// Gravitational acceleration, along −y (m/s²).
    pub gravity: f64,
    /// Pressure at the open top (Pa).
    pub ambient_pressure: f64,
    /// λ2 from the local cooling rate, λ2 = a Ṫ^(−n) (the usual dendrite-arm
    /// coarsening law; a in m (K/s)^n): a = 0 keeps the constant `lambda2`.
    pub lambda2_coefficient: f64,
    /// Exponent n of λ2 = a Ṫ^(−n) (–), typically 1/3.
    pub lambda2_exponent: f64,
}

impl Default for FlowConfig {
    fn default() -> Self {
        // PHYSICS.md A356 defaults: μl 1.3e-3 Pa s, β_T 1.2e-4 1/K, λ2 30 µm.
        Self {
            viscosity: 1.3e-3,
            lambda2: 30e-6,
            beta_t: 1.2e-4,
            t_ref: None,
            buoyancy_scale: 1.0,
            gravity: 9.81,
            ambient_pressure: 101_325.0,
            lambda2_coefficient: 0.0,
            lambda2_exponent: 1.0 / 3.0,
        }
    }
}

/// Probe point (m).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ProbeConfig {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
}

impl Default for ProbeConfig {
    fn default() -> Self {
        Self { x: 0.013, y: 0.05 }
    }
}

/// Sampling window: a rectangle sampled on an `nx × ny` grid of points.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WindowConfig {
    /// Lower-left corner x (m).
    pub x0: f64,
    /// Lower-left corner y (m).
    pub y0: f64,
    /// Width (m).
    pub width: f64,
    /// Height (m).
    pub height: f64,
    /// Sample points along x.
    pub nx: u32,
    /// Sample points along y.
    pub ny: u32,
}

impl Default for WindowConfig {
    fn default() -> Self {
        Self {
            x0: 0.003,
            y0: 0.04,
            width: 0.02,
            height: 0.04,
            nx: 11,
            ny: 21,
        }
    }
}

/// The whole configuration of a casting scene (TOML sections of the same names).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct CastingConfig {
    /// Speed/accuracy preset.
    pub preset: Preset,
    /// `[domain]`.
    pub domain: DomainConfig,
    /// `[mesh]`.
    pub mesh: MeshConfig,
    /// `[alloy]`, `[alloy.si]`, `[alloy.mg]`.
    pub alloy: AlloyConfig,
    /// `[initial]`.
    pub initial: InitialConfig,
    /// `[boundary.left|right|bottom|top]`.
    pub boundary: BoundaryConfig,
    /// `[time]`.
    pub time: TimeConfig,
    /// `[solver]`.
    pub solver: SolverConfig,
    /// `[physics]`, `[physics.solutes]`: which physics the scene models.
    pub physics: PhysicsConfig,
    /// `[flow]`: liquid flow properties.
    pub flow: FlowConfig,
    /// `[porosity]`: the pore micro-model.
    pub porosity: PorosityConfig,
    /// `[probe]`.
    pub probe: ProbeConfig,
    /// `[window]`.
    pub window: WindowConfig,
    /// `[output]`: what a native run writes and when (not an FMU parameter: an FMU's
    /// outputs are sampled by its master).
    pub output: OutputConfig,
}

/// `[output]` of a scene: the communication grid and the pictures of `castfmu run`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OutputConfig {
    /// Interval of the CSV rows, the communication step of the run (s); None ⇒
    /// `time.end / 200`. An fmpy run with `output_interval` equal to it takes the
    /// same internal sub-steps.
    pub interval: Option<f64>,
    /// Times (s) of the temperature and liquid-fraction PNG maps (the end of the run
    /// always gets one).
    pub pictures: Vec<f64>,
    /// A VTK frame every this many intervals.
    pub fields_every: u32,
}

impl Default for OutputConfig {
    fn default() -> Self {
        Self {
            interval: None,
            pictures: Vec::new(),
            fields_every: 10,
        }
    }
}

impl OutputConfig {
    /// Checks the output keys: positive finite interval and picture times, at least
    /// one interval per frame.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let refuse = |key: &str, value: f64, range: &str, unit: &str| ConfigError::OutOfRange {
            key: key.to_string(),
            value: format_number(value),
            range: range.to_string(),
            unit: unit.to_string(),
        };
        if let Some(dt) = self.interval {
            if !(dt.is_finite() && dt > 0.0) {
                return Err(refuse("output.interval", dt, "(0, time.end]", "s"));
            }
        }
        if let Some(&t) = self
            .pictures
            .iter()
            .find(|t| !(t.is_finite() && **t >= 0.0))
        {
            return Err(refuse("output.pictures", t, "[0, time.end]", "s"));
        }
        if self.fields_every == 0 {
            return Err(refuse("output.fields_every", 0.0, "[1, 2^32)", "intervals"));
        }
        Ok(())
    }
}

/// The numerical choices after the preset has been applied.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Numerics {
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Grading along x.
    pub grading_x: f64,
    /// Grading along y.
    pub grading_y: f64,
    /// Internal time step (s).
    pub dt: f64,
    /// Newton tolerance (K).
    pub tolerance: f64,
    /// Newton iteration cap.
    pub max_iterations: usize,
}

impl CastingConfig {
    /// The solute closure of the scene (PHYSICS.md (2.4) with local equilibrium): Si and Mg whenever their c0 > 0 (they set the
    /// liquidus; `transported` = the `physics.solutes` switch), H when switched on;
    /// the alloy's microsegregation model for Si and Mg, the configured
    /// diffusivities. Compositions converted from wt% and cc/100 g.
    pub fn solute_closure(&self) -> Result<Closure, SoluteError> {
        let cfg = self;
        let alloy = cfg.alloy.to_alloy();
        let sw = &cfg.physics.solutes;
        let mut specs = Vec::new();
        for (name, s, on, d) in [
            ("Si", &alloy.solutes[0], sw.si, cfg.alloy.si.diffusivity),
            ("Mg", &alloy.solutes[1], sw.mg, cfg.alloy.mg.diffusivity),
        ] {
            if s.c0 > 0.0 {
                specs.push(SoluteSpec {
                    name: name.into(),
                    c0: s.c0,
                    k: s.k,
                    m: s.m,
                    c_eutectic: s.c_eutectic,
                    model: alloy.microsegregation,
                    eutectic_member: true,
                    diffusivity: Diffusivity::Constant(d),
                    transported: on,
                });
            }
        }
        if sw.h {
            let h = &cfg.alloy.h;
            let mut spec = SoluteSpec::hydrogen(h.mass_fraction());
            spec.k = h.k;
            spec.diffusivity = Diffusivity::Arrhenius {
                d0: h.d0_liquid,
                activation_energy: h.q_liquid,
            };
            specs.push(spec);
        }
        if cfg.physics.porosity && cfg.porosity.n0 > 0.0 {
            specs.push(SoluteSpec::inclusions(cfg.porosity.inclusion_partition));
        }
        Closure::new(&alloy, specs)
    }

    /// Largest thermal diffusivity of the alloy, κ/(ρc) of solid or liquid (m²/s).
    pub fn max_diffusivity(&self) -> f64 {
        let a = &self.alloy;
        (a.k_s / (a.rho_s * a.c_s)).max(a.k_l / (a.rho_l * a.c_l))
    }

    /// Applies the preset where no explicit value is given.
    pub fn numerics(&self) -> Numerics {
        let (pnx, pny) = super::preset::cells(self.preset, self.domain.width, self.domain.height);
        let nx = self.mesh.nx.map_or(pnx, |v| v as usize);
        let ny = self.mesh.ny.map_or(pny, |v| v as usize);
        let dx = (self.domain.width / nx.max(1) as f64).min(self.domain.height / ny.max(1) as f64);
        Numerics {
            nx,
            ny,
            grading_x: self.mesh.grading_x.unwrap_or(1.0),
            grading_y: self.mesh.grading_y.unwrap_or(1.0),
            dt: self.time.dt.unwrap_or_else(|| {
                super::preset::time_step(self.preset, dx, self.max_diffusivity())
            }),
            tolerance: self
                .solver
                .tolerance
                .unwrap_or(super::preset::rule(self.preset).tolerance),
            max_iterations: self.solver.max_iterations as usize,
        }
    }
}
