//! The typed configuration of a bifilm-scale scene: [`BifilmConfig`].
//!
//! One struct, filled from TOML scene files ([`BifilmConfig::from_toml_str`]) and from
//! Bifilm.fmu parameters (through [`super::params::bifilm_params`]); validation uses the
//! registry's ranges, so a value is refused with the same message from both.
//!
//! The defaults are the rigid disk of Table 3.1 (PHYSICS.md part B, "Cases"): a
//! 10 × 20 mm box of Pb–Sn-like liquid (ρf 8800 kg/m³, μ 2e-3 Pa s), a 2 mm disk of
//! ρs 12000 kg/m³ starting at rest at (5, 15) mm, g = 9.81 m/s² along −y.

use serde::{Deserialize, Serialize};

use crate::config::Preset;

pub use super::channel::{ChannelConfig, OutflowKind, ReferenceConfig};

/// The `model` key a bifilm scene carries at its top level.
pub use crate::config::BIFILM_MODEL_NAME as MODEL_NAME;

/// Fluid domain `[0, width] × [0, height]` (m); gravity usually along −y.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BifilmDomainConfig {
    /// Width along x (m).
    pub width: f64,
    /// Height along y (m).
    pub height: f64,
}

impl Default for BifilmDomainConfig {
    fn default() -> Self {
        Self {
            width: 0.010,
            height: 0.020,
        }
    }
}

/// Fluid mesh (Q4 elements); `None` ⇒ from the preset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct BifilmMeshConfig {
    /// Elements along x.
    pub nx: Option<u32>,
    /// Elements along y.
    pub ny: Option<u32>,
    /// Last/first element width ratio along x (geometric; 1 = uniform).
    pub grading_x: Option<f64>,
    /// Last/first element height ratio along y (geometric; 1 = uniform).
    pub grading_y: Option<f64>,
}

/// Fluid properties (SI).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FluidConfig {
    /// Density ρf (kg/m³).
    pub density: f64,
    /// Dynamic viscosity μ (Pa s).
    pub viscosity: f64,
    /// Penalty λ (Pa s) of p = −λ ∇·v; `None` ⇒ 1e6 × max(μ, ρf U d) with the
    /// constant-C_D terminal speed U ([`super::BifilmNumerics::penalty`]).
    pub penalty: Option<f64>,
}

impl Default for FluidConfig {
    fn default() -> Self {
        Self {
            density: 8800.0,
            viscosity: 2.0e-3,
            penalty: None,
        }
    }
}

/// Solid shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum ShapeKind {
    /// A disk of diameter `size`, particles on concentric rings.
    #[default]
    Disk,
    /// An axis-aligned square of side `size`, `per_side²` particles.
    Square,
    /// The ring bifilm of ch. V ([`crate::bifilm::ring::Ring`]): a stadium annulus
    /// `size` long and `width` wide outside, a wall `wall` thick, `layers` particle
    /// rows across it.
    Ring,
}

impl ShapeKind {
    /// FMU integer code: 0 disk, 1 square, 2 ring.
    pub fn code(self) -> i32 {
        match self {
            ShapeKind::Disk => 0,
            ShapeKind::Square => 1,
            ShapeKind::Ring => 2,
        }
    }
    /// Inverse of [`Self::code`].
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(ShapeKind::Disk),
            1 => Some(ShapeKind::Square),
            2 => Some(ShapeKind::Ring),
            _ => None,
        }
    }
}

/// Constitutive model of the solid (the core's `solid::MaterialModel`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum MaterialKind {
    /// Updated-Lagrangian Hooke (the thesis).
    #[default]
    Hooke,
    /// Compressible neo-Hookean hyperelasticity.
    NeoHooke,
}

impl MaterialKind {
    /// FMU integer code: 0 hooke, 1 neo_hooke.
    pub fn code(self) -> i32 {
        match self {
            MaterialKind::Hooke => 0,
            MaterialKind::NeoHooke => 1,
        }
    }
    /// Inverse of [`Self::code`].
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(MaterialKind::Hooke),
            1 => Some(MaterialKind::NeoHooke),
            _ => None,
        }
    }
}

/// The solid: shape, size, initial position, particles and material.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SolidConfig {
    /// Shape.
    pub shape: ShapeKind,
    /// Diameter (disk), side (square) or outer length (ring) (m).
    pub size: f64,
    /// Outer width of a ring (m).
    pub width: f64,
    /// Wall thickness of a ring (m).
    pub wall: f64,
    /// Particle rows across a ring's wall; `None` ⇒ preset.
    pub layers: Option<u32>,
    /// Initial centre x (m).
    pub centre_x: f64,
    /// Initial centre y (m).
    pub centre_y: f64,
    /// Particle rings of a disk (1 + 3 r (r + 1) particles); `None` ⇒ preset.
    pub rings: Option<u32>,
    /// Particles per side of a square (`per_side²` particles); `None` ⇒ preset.
    pub per_side: Option<u32>,
    /// MLS support factor d_max of the solid (d = d_max h_s); `None` ⇒ preset.
    pub support: Option<f64>,
    /// Density ρs (kg/m³).
    pub density: f64,
    /// Young's modulus E (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio ν (–).
    pub poisson: f64,
    /// Constitutive model.
    pub material: MaterialKind,
}

impl Default for SolidConfig {
    fn default() -> Self {
        Self {
            shape: ShapeKind::Disk,
            size: 2.0e-3,
            width: 0.2e-3,
            wall: 20e-6,
            layers: None,
            centre_x: 5.0e-3,
            centre_y: 15.0e-3,
            rings: None,
            per_side: None,
            support: None,
            density: 12000.0,
            youngs_modulus: 1.0e5,
            poisson: 0.3,
            material: MaterialKind::Hooke,
        }
    }
}

/// What the solid is in the coupling (the core's `iefgm::CouplingMode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum ModeKind {
    /// Passive tracer: particles follow the fluid, no feedback.
    Tracer,
    /// Rigid body: one translation and rotation, held by a constraint on the fluid
    /// inside it (`bifilm::iefgm::rigid`).
    #[default]
    Rigid,
    /// Elastic solid (Hooke or neo-Hooke).
    Elastic,
    /// Held body: the rigid constraint with the body's motion prescribed at rest
    /// (the fluid flows past it; `bifilm::iefgm::force` measures the force).
    Fixed,
}

impl ModeKind {
    /// FMU integer code: 0 tracer, 1 rigid, 2 elastic, 3 fixed.
    pub fn code(self) -> i32 {
        match self {
            ModeKind::Tracer => 0,
            ModeKind::Rigid => 1,
            ModeKind::Elastic => 2,
            ModeKind::Fixed => 3,
        }
    }
    /// Inverse of [`Self::code`].
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(ModeKind::Tracer),
            1 => Some(ModeKind::Rigid),
            2 => Some(ModeKind::Elastic),
            3 => Some(ModeKind::Fixed),
            _ => None,
        }
    }
}

/// Time integration of the coupling (the core's `iefgm::CouplingScheme`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum SchemeKind {
    /// Explicit interaction force, step from the stability limits (the thesis).
    #[default]
    Explicit,
    /// Implicit (or semi-implicit) coupling: steps beyond the explicit limit.
    Implicit,
}

impl SchemeKind {
    /// FMU integer code: 0 explicit, 1 implicit.
    pub fn code(self) -> i32 {
        match self {
            SchemeKind::Explicit => 0,
            SchemeKind::Implicit => 1,
        }
    }
    /// Inverse of [`Self::code`].
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(SchemeKind::Explicit),
            1 => Some(SchemeKind::Implicit),
            _ => None,
        }
    }
}

/// The fluid–solid coupling.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CouplingConfig {
    /// Tracer, rigid or elastic.
    pub mode: ModeKind,
    /// Explicit or implicit.
    pub scheme: SchemeKind,
    /// Fraction of the stability limit the internal step takes (–), in (0, 1];
    /// `None` ⇒ preset.
    pub safety: Option<f64>,
    /// Upper bound of the internal step (s); `None` ⇒ preset.
    pub max_step: Option<f64>,
    /// MLS support factor d_max over the fluid nodes (coupling interpolation and
    /// distribution (3.18), (3.21)); `None` ⇒ preset.
    pub fluid_support: Option<f64>,
}

impl Default for CouplingConfig {
    fn default() -> Self {
        Self {
            mode: ModeKind::Rigid,
            scheme: SchemeKind::Explicit,
            safety: None,
            max_step: None,
            fluid_support: None,
        }
    }
}

/// Gravity (m/s²).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GravityConfig {
    /// g_x (m/s²).
    pub x: f64,
    /// g_y (m/s²), −9.81 on Earth with y up.
    pub y: f64,
}

impl Default for GravityConfig {
    fn default() -> Self {
        Self { x: 0.0, y: -9.81 }
    }
}

/// Treatment of the fluid's advection nonlinearity (the core's `fluid::Nonlinear`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum NonlinearKind {
    /// Picard iteration to the tolerance.
    Picard,
    /// One linearised solve per step (semi-implicit advection).
    Linearised,
}

impl NonlinearKind {
    /// FMU integer code: 1 picard, 2 linearised (0 is "from preset").
    pub fn code(self) -> i32 {
        match self {
            NonlinearKind::Picard => 1,
            NonlinearKind::Linearised => 2,
        }
    }
    /// Inverse of [`Self::code`].
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            1 => Some(NonlinearKind::Picard),
            2 => Some(NonlinearKind::Linearised),
            _ => None,
        }
    }
}

/// Time discretisation of the fluid (the core's `flow::TimeScheme`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TimeSchemeKind {
    /// Backward Euler: first order (the default).
    #[default]
    BackwardEuler,
    /// Variable-step BDF2: second order, the first step backward Euler.
    Bdf2,
}

impl TimeSchemeKind {
    /// FMU integer code: 0 backward Euler, 1 BDF2.
    pub fn code(self) -> i32 {
        match self {
            TimeSchemeKind::BackwardEuler => 0,
            TimeSchemeKind::Bdf2 => 1,
        }
    }
    /// Inverse of [`Self::code`].
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(TimeSchemeKind::BackwardEuler),
            1 => Some(TimeSchemeKind::Bdf2),
            _ => None,
        }
    }
}

/// Speed/accuracy preset and the fluid-solver overrides.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct NumericsConfig {
    /// Preset: mesh, particles, supports, step bound, safety and tolerances where
    /// not given.
    pub preset: Preset,
    /// Fluid nonlinear iteration; `None` ⇒ preset.
    pub nonlinear: Option<NonlinearKind>,
    /// The fluid's time scheme (every preset: backward Euler).
    pub time_scheme: TimeSchemeKind,
    /// Picard tolerance on the relative velocity change (–); `None` ⇒ preset.
    pub fluid_tolerance: Option<f64>,
    /// Picard iteration cap; `None` ⇒ preset.
    pub fluid_max_iterations: Option<u32>,
    /// Bifilm.fmu: the most internal steps one fmi2DoStep may take (a longer
    /// communication step is discarded before it starts); `None` ⇒ unlimited.
    pub max_substeps: Option<u32>,
}

/// Time control of a native run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunConfig {
    /// End time (s).
    pub end: f64,
}

impl Default for RunConfig {
    fn default() -> Self {
        Self { end: 0.125 }
    }
}

/// The far-field input grid of Bifilm.fmu (DESIGN.md "Exchanging fields").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct FarFieldConfig {
    /// Use the `farfield.u[i,j]`, `farfield.v[i,j]` inputs as the wall velocities
    /// (and `farfield.T[i,j]` on the thermal walls of kind `farfield`).
    /// Off: closed no-slip box.
    pub enabled: bool,
}

/// Which physics the scene models beyond the isothermal fluid–solid interaction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct BifilmPhysicsConfig {
    /// Heat: the energy equation on the fluid mesh and its Boussinesq buoyancy
    /// (PHYSICS.md part B (3.4), thesis ch. IV). Off: no temperature is computed
    /// (bit-identical to the isothermal model, no extra cost).
    pub thermal: bool,
}

/// Thermal condition of one wall of the bifilm domain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum ThermalWallKind {
    /// Zero heat flux.
    #[default]
    Insulated,
    /// T = `temperature`.
    Fixed,
    /// Heat flux h (T∞ − T) with `htc` and `ambient`.
    Convective,
    /// Prescribed heat flux `heat_flux` into the liquid.
    Flux,
    /// T from the far-field inputs `farfield.T[i,j]` at the wall nodes (Bifilm.fmu,
    /// the chain).
    Farfield,
}

impl ThermalWallKind {
    /// FMU integer code: 0 insulated, 1 fixed, 2 convective, 3 flux, 4 farfield.
    pub fn code(self) -> i32 {
        match self {
            ThermalWallKind::Insulated => 0,
            ThermalWallKind::Fixed => 1,
            ThermalWallKind::Convective => 2,
            ThermalWallKind::Flux => 3,
            ThermalWallKind::Farfield => 4,
        }
    }
    /// Inverse of [`Self::code`].
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(ThermalWallKind::Insulated),
            1 => Some(ThermalWallKind::Fixed),
            2 => Some(ThermalWallKind::Convective),
            3 => Some(ThermalWallKind::Flux),
            4 => Some(ThermalWallKind::Farfield),
            _ => None,
        }
    }
}

/// `[thermal.left]`, … : one wall's thermal condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ThermalWallConfig {
    /// Kind of condition.
    pub kind: ThermalWallKind,
    /// Wall temperature for `fixed` (K).
    pub temperature: f64,
    /// Heat-transfer coefficient for `convective` (W/(m² K)).
    pub htc: f64,
    /// Ambient temperature for `convective` (K).
    pub ambient: f64,
    /// Heat flux into the liquid for `flux` (W/m²).
    pub heat_flux: f64,
}

impl Default for ThermalWallConfig {
    fn default() -> Self {
        Self {
            kind: ThermalWallKind::Insulated,
            temperature: 550.0,
            htc: 0.0,
            ambient: 550.0,
            heat_flux: 0.0,
        }
    }
}

/// `[thermal]`: the liquid's thermal properties (PHYSICS.md part B, "Cases": κ, c,
/// β_T are the thesis's unstated values, the defaults given there), the initial
/// and reference temperatures, the pre-heat and the walls. Used with
/// `physics.thermal`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BifilmThermalConfig {
    /// Thermal conductivity κ (W/(m K)).
    pub conductivity: f64,
    /// Specific heat c (J/(kg K)).
    pub specific_heat: f64,
    /// Thermal expansion coefficient β_T (1/K).
    pub expansion: f64,
    /// Initial temperature T0 of the liquid (K).
    pub initial_temperature: f64,
    /// Start the liquid at the far field's temperature (the grid's bilinear
    /// interpolation at every node) instead of the uniform T0: a bifilm immersed in a
    /// casting's temperature field (`castfmu couple` sets it).
    pub initial_from_farfield: bool,
    /// T_ref of the buoyancy −ρf β_T (T − T_ref) g (K).
    pub reference_temperature: f64,
    /// Pre-heat (s): the liquid convects this long before the solid is placed.
    pub preheat: f64,
    /// x = 0.
    pub left: ThermalWallConfig,
    /// x = width.
    pub right: ThermalWallConfig,
    /// y = 0.
    pub bottom: ThermalWallConfig,
    /// y = height.
    pub top: ThermalWallConfig,
}

impl Default for BifilmThermalConfig {
    fn default() -> Self {
        Self {
            conductivity: 20.0,
            specific_heat: 180.0,
            expansion: 1.2e-4,
            initial_temperature: 550.0,
            initial_from_farfield: false,
            reference_temperature: 550.0,
            preheat: 0.0,
            left: ThermalWallConfig::default(),
            right: ThermalWallConfig::default(),
            bottom: ThermalWallConfig::default(),
            top: ThermalWallConfig::default(),
        }
    }
}

/// `[refinement]`: local refinement of the fluid mesh that follows the solid
/// ([`crate::bifilm::iefgm::refinement`]).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RefinementConfig {
    /// Halvings of the base spacing over the patch around the solid (0: none).
    pub levels: u32,
    /// Base cells between the solid's bounding box and the patch's edge; `None` ⇒
    /// from the preset.
    pub margin: Option<f64>,
}

/// `[output]` of a native run (not FMU parameters: a master samples the outputs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BifilmOutputConfig {
    /// CSV row interval, the communication step of the run (s); `None` ⇒ `run.end / 50`.
    pub interval: Option<f64>,
    /// Times (s) of the PNG frames (the end of the run always gets one).
    pub pictures: Vec<f64>,
    /// A VTK frame every this many intervals.
    pub fields_every: u32,
}

impl Default for BifilmOutputConfig {
    fn default() -> Self {
        Self {
            interval: None,
            pictures: Vec::new(),
            fields_every: 5,
        }
    }
}

/// The whole configuration of a bifilm scene (TOML tables of the same names).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BifilmConfig {
    /// Which model a scene file is for: always `"bifilm"` ([`MODEL_NAME`]).
    pub model: String,
    /// `[domain]`.
    pub domain: BifilmDomainConfig,
    /// `[mesh]`.
    pub mesh: BifilmMeshConfig,
    /// `[fluid]`.
    pub fluid: FluidConfig,
    /// `[solid]`.
    pub solid: SolidConfig,
    /// `[coupling]`.
    pub coupling: CouplingConfig,
    /// `[gravity]`.
    pub gravity: GravityConfig,
    /// `[numerics]`.
    pub numerics: NumericsConfig,
    /// `[run]`.
    pub run: RunConfig,
    /// `[farfield]`.
    pub farfield: FarFieldConfig,
    /// `[physics]`.
    pub physics: BifilmPhysicsConfig,
    /// `[thermal]`.
    pub thermal: BifilmThermalConfig,
    /// `[output]`.
    pub output: BifilmOutputConfig,
    /// `[channel]`: inflow/outflow walls.
    pub channel: ChannelConfig,
    /// `[reference]`: the speed and length of the force coefficients.
    pub reference: ReferenceConfig,
    /// `[refinement]`: the fluid mesh refined around the solid.
    pub refinement: RefinementConfig,
}

impl Default for BifilmConfig {
    fn default() -> Self {
        Self {
            model: MODEL_NAME.to_string(),
            domain: BifilmDomainConfig::default(),
            mesh: BifilmMeshConfig::default(),
            fluid: FluidConfig::default(),
            solid: SolidConfig::default(),
            coupling: CouplingConfig::default(),
            gravity: GravityConfig::default(),
            numerics: NumericsConfig::default(),
            run: RunConfig::default(),
            farfield: FarFieldConfig::default(),
            physics: BifilmPhysicsConfig::default(),
            thermal: BifilmThermalConfig::default(),
            output: BifilmOutputConfig::default(),
            channel: ChannelConfig::default(),
            reference: ReferenceConfig::default(),
            refinement: RefinementConfig::default(),
        }
    }
}

/// The numerical choices after the preset has been applied (explicit keys win).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BifilmNumerics {
    /// Fluid elements along x.
    pub nx: usize,
    /// Fluid elements along y.
    pub ny: usize,
    /// Last/first element ratio along x.
    pub grading_x: f64,
    /// Last/first element ratio along y.
    pub grading_y: f64,
    /// Disk particle rings.
    pub rings: usize,
    /// Square particles per side.
    pub per_side: usize,
    /// Ring particle rows across the wall.
    pub layers: usize,
    /// Solid MLS support factor d_max.
    pub solid_support: f64,
    /// Gauss points per background cell direction.
    pub gauss_order: usize,
    /// Fluid-node MLS support factor of the coupling.
    pub fluid_support: f64,
    /// Internal step bound (s).
    pub max_step: f64,
    /// Fraction of the stability limit (–).
    pub safety: f64,
    /// Penalty λ (Pa s).
    pub penalty: f64,
    /// Fluid nonlinear treatment.
    pub nonlinear: NonlinearKind,
    /// Picard tolerance (–).
    pub fluid_tolerance: f64,
    /// Picard cap.
    pub fluid_max_iterations: usize,
    /// Base cells between the solid and the refined patch's edge.
    pub refinement_margin: f64,
}

/// Terminal speed (m/s) of a rigid cylinder with constant C_D = 1 (PHYSICS.md part B,
/// "Verification references"): v_t = √(|ρs − ρf| |g| π d / (2 ρf C_D)). The velocity
/// scale of the penalty and of the Reynolds number estimate.
pub fn terminal_speed_estimate(config: &BifilmConfig) -> f64 {
    let g = config.gravity.x.hypot(config.gravity.y);
    let (rs, rf) = (config.solid.density, config.fluid.density);
    ((rs - rf).abs() * g * std::f64::consts::PI * config.solid.size / (2.0 * rf)).sqrt()
}

impl BifilmConfig {
    /// The communication step of a native run (s): `output.interval`, else
    /// `run.end / 50`.
    pub fn output_interval(&self) -> f64 {
        self.output
            .interval
            .unwrap_or(self.run.end / 50.0)
            .min(self.run.end)
    }
}
