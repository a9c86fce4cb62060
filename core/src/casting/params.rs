//! The parameter registry: one table describing every scalar of
//! [`CastingConfig`] — key, unit, description, allowed range, getter and setter.
//!
//! The FMU's variable table is generated from it (variable name = key) and
//! [`CastingConfig::validate`] checks the same ranges, so a value is refused with
//! the same message whether it comes from a scene file or from `fmi2SetReal`.
//! Enumerations (preset, microsegregation, wall kind) are integers with their
//! meanings listed; optional numbers use 0 = "from preset".

use super::config::{CastingConfig, WallKind};
use super::porosity::{GasPressure, PoreConfinement, PoreFlux, PoreOrigin, PorePressure};
use super::solidification::Microsegregation;
use crate::config::registry::{
    bool_param, count_param, enum_param, optional_real_param, positive, real, real_or_preset,
    real_param, ParamKind, ParamSpec, ParamValue, PRESETS,
};
use crate::config::{ConfigError, Preset};

/// Registry entry of the casting configuration.
pub type CastingParam = ParamSpec<CastingConfig>;
type Spec = CastingParam;

const WALLS: &[(i32, &str)] = &[(0, "insulated"), (1, "fixed"), (2, "convective")];
const MESH_COUNT: ParamKind = ParamKind::Integer {
    min: 0,
    max: 4000,
    meanings: &[(0, "from preset")],
};
const WINDOW_COUNT: ParamKind = ParamKind::Integer {
    min: 1,
    max: 1000,
    meanings: &[],
};
const TEMPERATURE: ParamKind = positive(1e4);

// Physical ranges of the material properties: liquid and solid metals and alloys from
// Li to Os and Hg to W (CRC Handbook of Chemistry and Physics, "Properties of the
// elements"), the scenes' A356 and Pb–Sn well inside. A value outside is refused where
// it is set, instead of failing later as a non-finite residual.
/// Solvent melting point: Hg 234 K … W 3695 K.
const MELTING_POINT: ParamKind = real(200.0, 4000.0, false, false);
/// Densities: liquid Li 512 … Os 22 590 kg/m³.
const DENSITY: ParamKind = real(100.0, 3e4, false, false);
/// Specific heats: Bi, Pb about 125 … liquid Li about 4 200 J/(kg K).
const SPECIFIC_HEAT: ParamKind = real(50.0, 1e4, false, false);
/// Thermal conductivities: liquid alloys of a few W/(m K) … Ag 430, with room for
/// composites.
const CONDUCTIVITY: ParamKind = real(0.1, 2000.0, false, false);
/// A casting's extent: 0.1 mm (a thin section) … 10 m.
const CASTING_SIZE: ParamKind = real(1e-4, 10.0, false, false);
/// Melt viscosities: liquid alkali metals about 4e-4 … slags and glassy melts 10 Pa s.
const VISCOSITY: ParamKind = real(1e-4, 10.0, false, false);
/// Liquid-metal surface tensions: Hg 0.48 … W 2.5 N/m, with room on both sides.
const SURFACE_TENSION: ParamKind = real(0.01, 5.0, false, false);

macro_rules! wall_params {
    ($w:ident) => {
        [
            Spec {
                key: concat!("boundary.", stringify!($w), ".kind"),
                unit: "",
                description: concat!("Thermal condition of the ", stringify!($w), " wall"),
                kind: ParamKind::Integer {
                    min: 0,
                    max: 2,
                    meanings: WALLS,
                },
                get: |c| ParamValue::Integer(c.boundary.$w.kind.code()),
                set: |c, v| {
                    if let Some(k) = v.as_integer().and_then(WallKind::from_code) {
                        c.boundary.$w.kind = k;
                    }
                },
            },
            real_param!(
                concat!("boundary.", stringify!($w), ".temperature"),
                "K",
                "Wall temperature (kind = fixed)",
                TEMPERATURE,
                boundary.$w.temperature
            ),
            real_param!(
                concat!("boundary.", stringify!($w), ".htc"),
                "W/(m2.K)",
                "Heat-transfer coefficient to the ambient (kind = convective)",
                real(0.0, 1e8, false, false),
                boundary.$w.htc
            ),
            real_param!(
                concat!("boundary.", stringify!($w), ".ambient"),
                "K",
                "Ambient temperature (kind = convective)",
                TEMPERATURE,
                boundary.$w.ambient
            ),
            bool_param!(
                concat!("boundary.", stringify!($w), ".open"),
                "Flow: an opening feeding the shrinkage (stress-free) instead of a no-slip wall",
                boundary.$w.open
            ),
        ]
    };
}

/// Every scalar of [`CastingConfig`], in TOML order.
pub fn casting_params() -> &'static [CastingParam] {
    static PARAMS: std::sync::OnceLock<Vec<CastingParam>> = std::sync::OnceLock::new();
    PARAMS.get_or_init(build_params)
}

/// The registry in TOML order (the order defines the FMU value references): one
/// block per section, concatenated.
fn build_params() -> Vec<CastingParam> {
    [
        geometry_params(),
        alloy_params(),
        solute_params(),
        hydrogen_params(),
        initial_params(),
        boundary_params(),
        time_params(),
        solver_params(),
        physics_params(),
        flow_params(),
        pore_params(),
        pore_model_params(),
        inclusion_params(),
        probe_params(),
        window_params(),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// `preset`, `[domain]` and `[mesh]`: the speed preset, the casting's size and its grid.
fn geometry_params() -> Vec<CastingParam> {
    vec![
        Spec {
            key: "preset",
            unit: "",
            description: "Speed/accuracy preset: mesh, time step and tolerance where not given",
            kind: ParamKind::Integer {
                min: 0,
                max: 2,
                meanings: PRESETS,
            },
            get: |c| ParamValue::Integer(c.preset.code()),
            set: |c, v| {
                if let Some(p) = v.as_integer().and_then(Preset::from_code) {
                    c.preset = p;
                }
            },
        },
        real_param!(
            "domain.width",
            "m",
            "Casting width along x",
            CASTING_SIZE,
            domain.width
        ),
        real_param!(
            "domain.height",
            "m",
            "Casting height along y (gravity along -y)",
            CASTING_SIZE,
            domain.height
        ),
        Spec {
            key: "mesh.nx",
            unit: "",
            description: "Cells along x (0 = from preset)",
            kind: MESH_COUNT,
            get: |c| ParamValue::Integer(c.mesh.nx.map_or(0, |v| v as i32)),
            set: |c, v| {
                if let Some(i) = v.as_integer() {
                    c.mesh.nx = (i > 0).then_some(i as u32);
                }
            },
        },
        Spec {
            key: "mesh.ny",
            unit: "",
            description: "Cells along y (0 = from preset)",
            kind: MESH_COUNT,
            get: |c| ParamValue::Integer(c.mesh.ny.map_or(0, |v| v as i32)),
            set: |c, v| {
                if let Some(i) = v.as_integer() {
                    c.mesh.ny = (i > 0).then_some(i as u32);
                }
            },
        },
        optional_real_param!(
            "mesh.grading_x",
            "1",
            "Last/first cell width ratio along x (0 = from preset, uniform)",
            real_or_preset(0.01, 100.0),
            mesh.grading_x
        ),
        optional_real_param!(
            "mesh.grading_y",
            "1",
            "Last/first cell height ratio along y (0 = from preset, uniform)",
            real_or_preset(0.01, 100.0),
            mesh.grading_y
        ),
    ]
}

/// `[alloy]`: the solvent's properties of the energy equation (2.3) and the microsegregation model.
fn alloy_params() -> Vec<CastingParam> {
    vec![
        real_param!(
            "alloy.t_melt",
            "K",
            "Melting point of the solvent (pure Al 933.5 K)",
            MELTING_POINT,
            alloy.t_melt
        ),
        real_param!(
            "alloy.latent_heat",
            "J/kg",
            "Latent heat of fusion at t_melt",
            real(0.0, 1e7, false, false),
            alloy.latent_heat
        ),
        real_param!(
            "alloy.rho_l",
            "kg/m3",
            "Liquid density",
            DENSITY,
            alloy.rho_l
        ),
        real_param!(
            "alloy.rho_s",
            "kg/m3",
            "Solid density",
            DENSITY,
            alloy.rho_s
        ),
        real_param!(
            "alloy.c_l",
            "J/(kg.K)",
            "Liquid specific heat",
            SPECIFIC_HEAT,
            alloy.c_l
        ),
        real_param!(
            "alloy.c_s",
            "J/(kg.K)",
            "Solid specific heat",
            SPECIFIC_HEAT,
            alloy.c_s
        ),
        real_param!(
            "alloy.k_l",
            "W/(m.K)",
            "Liquid thermal conductivity",
            CONDUCTIVITY,
            alloy.k_l
        ),
        real_param!(
            "alloy.k_s",
            "W/(m.K)",
            "Solid thermal conductivity",
            CONDUCTIVITY,
            alloy.k_s
        ),
        enum_param!(
            "alloy.microsegregation",
            "Microsegregation model of the solutes",
            alloy.microsegregation,
            [
                (0, "lever", Microsegregation::Lever),
                (1, "scheil", Microsegregation::Scheil),
            ]
        ),
    ]
}

/// `[alloy.si]`, `[alloy.mg]`: liquidus lines and partition coefficients, solutal expansion
/// (2.2), diffusivities (2.4).
fn solute_params() -> Vec<CastingParam> {
    vec![
        real_param!(
            "alloy.si.c0",
            "wt%",
            "Nominal Si content (0 with Mg 0 = pure metal)",
            real(0.0, 100.0, false, true),
            alloy.si.c0
        ),
        real_param!(
            "alloy.si.k",
            "1",
            "Si partition coefficient",
            real(0.0, 1.0, true, true),
            alloy.si.k
        ),
        real_param!(
            "alloy.si.m",
            "K/wt%",
            "Si liquidus slope",
            real(-1e3, 0.0, false, false),
            alloy.si.m
        ),
        real_param!(
            "alloy.si.c_eutectic",
            "wt%",
            "Eutectic Si content of the liquid",
            real(0.0, 100.0, true, false),
            alloy.si.c_eutectic
        ),
        real_param!(
            "alloy.mg.c0",
            "wt%",
            "Nominal Mg content",
            real(0.0, 100.0, false, true),
            alloy.mg.c0
        ),
        real_param!(
            "alloy.mg.k",
            "1",
            "Mg partition coefficient",
            real(0.0, 1.0, true, true),
            alloy.mg.k
        ),
        real_param!(
            "alloy.mg.m",
            "K/wt%",
            "Mg liquidus slope",
            real(-1e3, 0.0, false, false),
            alloy.mg.m
        ),
        real_param!(
            "alloy.si.beta_c",
            "1/wt%",
            "Solutal expansion coefficient of Si in the liquid (2.2)",
            real(-0.1, 0.1, false, false),
            alloy.si.beta_c
        ),
        real_param!(
            "alloy.si.diffusivity",
            "m2/s",
            "Liquid diffusion coefficient of Si (2.4)",
            real(0.0, 1e-3, false, false),
            alloy.si.diffusivity
        ),
        real_param!(
            "alloy.mg.beta_c",
            "1/wt%",
            "Solutal expansion coefficient of Mg in the liquid (2.2)",
            real(-0.1, 0.1, false, false),
            alloy.mg.beta_c
        ),
        real_param!(
            "alloy.mg.diffusivity",
            "m2/s",
            "Liquid diffusion coefficient of Mg (2.4)",
            real(0.0, 1e-3, false, false),
            alloy.mg.diffusivity
        ),
    ]
}

/// `[alloy.h]`: dissolved hydrogen, its partition and Arrhenius diffusivities (2.4), (2.12).
fn hydrogen_params() -> Vec<CastingParam> {
    vec![
        real_param!(
            "alloy.h.c0",
            "cc/100g",
            "Initial dissolved hydrogen, cc(STP) per 100 g",
            real(0.0, 10.0, false, false),
            alloy.h.c0
        ),
        real_param!(
            "alloy.h.k",
            "1",
            "Hydrogen partition coefficient",
            real(0.0, 1.0, true, false),
            alloy.h.k
        ),
        real_param!(
            "alloy.h.d0_liquid",
            "m2/s",
            "Prefactor of the liquid hydrogen diffusivity D0 exp(-Q/(R T))",
            real(0.0, 1.0, false, false),
            alloy.h.d0_liquid
        ),
        real_param!(
            "alloy.h.q_liquid",
            "J/mol",
            "Activation energy of the liquid hydrogen diffusivity",
            real(0.0, 1e6, false, false),
            alloy.h.q_liquid
        ),
        real_param!(
            "alloy.h.d0_solid",
            "m2/s",
            "Arrhenius prefactor of the solid hydrogen diffusivity",
            real(0.0, 1.0, false, false),
            alloy.h.d0_solid
        ),
        real_param!(
            "alloy.h.q_solid",
            "J/mol",
            "Activation energy of the solid hydrogen diffusivity",
            real(0.0, 1e6, false, false),
            alloy.h.q_solid
        ),
    ]
}

/// `[initial]`: the uniform starting temperature.
fn initial_params() -> Vec<CastingParam> {
    vec![real_param!(
        "initial.temperature",
        "K",
        "Initial uniform temperature",
        TEMPERATURE,
        initial.temperature
    )]
}

/// `[boundary.left]`, `.right`, `.bottom`, `.top`: each wall's thermal condition and opening.
fn boundary_params() -> Vec<CastingParam> {
    [
        wall_params!(left),
        wall_params!(right),
        wall_params!(bottom),
        wall_params!(top),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// `[time]`: end time, internal step, stop when solid.
fn time_params() -> Vec<CastingParam> {
    vec![
        real_param!(
            "time.end",
            "s",
            "End time of a native run",
            positive(1e8),
            time.end
        ),
        optional_real_param!(
            "time.dt",
            "s",
            "Internal time step (0 = from preset)",
            real_or_preset(1e-6, 100.0),
            time.dt
        ),
        Spec {
            key: "time.stop_when_solid",
            unit: "",
            description: "Stop a native run when the casting is fully solid",
            kind: ParamKind::Boolean,
            get: |c| ParamValue::Boolean(c.time.stop_when_solid),
            set: |c, v| {
                if let Some(b) = v.as_boolean() {
                    c.time.stop_when_solid = b;
                }
            },
        },
    ]
}

/// `[solver]`: Newton and coupling tolerances and iteration caps.
fn solver_params() -> Vec<CastingParam> {
    vec![
        optional_real_param!(
            "solver.tolerance",
            "K",
            "Newton tolerance: largest cell energy residual as a temperature (0 = from preset)",
            real_or_preset(1e-12, 10.0),
            solver.tolerance
        ),
        Spec {
            key: "solver.max_iterations",
            unit: "",
            description: "Newton iterations per sub-step before it is halved",
            kind: ParamKind::Integer {
                min: 1,
                max: 1000,
                meanings: &[],
            },
            get: |c| ParamValue::Integer(c.solver.max_iterations as i32),
            set: |c, v| {
                if let Some(i) = v.as_integer() {
                    c.solver.max_iterations = i.max(1) as u32;
                }
            },
        },
        real_param!(
            "solver.coupling_tolerance",
            "1",
            "Energy-solute-flow coupling: largest liquid-fraction change between iterations",
            real(1e-14, 0.1, false, false),
            solver.coupling_tolerance
        ),
        count_param!(
            "solver.coupling_iterations",
            "Coupling iterations per sub-step before it is halved",
            1,
            1000,
            solver.coupling_iterations
        ),
    ]
}

/// `[physics]`: the flow (2.1)-(2.2) and solute (2.4) switches (`physics.porosity` opens the
/// porosity block).
fn physics_params() -> Vec<CastingParam> {
    vec![
        bool_param!(
            "physics.flow",
            "Model the liquid and mushy-zone flow (2.1)-(2.2)",
            physics.flow
        ),
        bool_param!(
            "physics.solutes.si",
            "Transport silicon (2.4)",
            physics.solutes.si
        ),
        bool_param!(
            "physics.solutes.mg",
            "Transport magnesium (2.4)",
            physics.solutes.mg
        ),
        bool_param!(
            "physics.solutes.h",
            "Transport dissolved hydrogen (2.4)",
            physics.solutes.h
        ),
    ]
}

/// `[flow]`: viscosity, Kozeny-Carman arm spacing, Boussinesq buoyancy (2.2), open-top pressure.
fn flow_params() -> Vec<CastingParam> {
    vec![
        real_param!(
            "flow.viscosity",
            "Pa.s",
            "Liquid dynamic viscosity",
            VISCOSITY,
            flow.viscosity
        ),
        real_param!(
            "flow.lambda2",
            "m",
            "Secondary dendrite arm spacing of the Kozeny-Carman permeability",
            real(1e-7, 1e-2, false, false),
            flow.lambda2
        ),
        real_param!(
            "flow.beta_t",
            "1/K",
            "Thermal expansion coefficient of the liquid",
            real(-1e-2, 1e-2, false, false),
            flow.beta_t
        ),
        optional_real_param!(
            "flow.t_ref",
            "K",
            "Boussinesq reference temperature (0 = the liquidus)",
            real_or_preset(1.0, 1e4),
            flow.t_ref
        ),
        real_param!(
            "flow.buoyancy_scale",
            "1",
            "Multiplier of the buoyancy force (0 = off, 1 = nominal)",
            real(0.0, 1e3, false, false),
            flow.buoyancy_scale
        ),
        real_param!(
            "flow.gravity",
            "m/s2",
            "Gravitational acceleration along -y",
            real(0.0, 1e3, false, false),
            flow.gravity
        ),
        real_param!(
            "flow.lambda2_coefficient",
            "m",
            "a of lambda2 = a (cooling rate in K/s)^(-n) from the local cooling rate (0 = constant flow.lambda2); unit m at 1 K/s",
            real(0.0, 1e-2, false, false),
            flow.lambda2_coefficient
        ),
        real_param!(
            "flow.lambda2_exponent",
            "1",
            "n of lambda2 = a (cooling rate)^(-n)",
            real(0.0, 2.0, false, false),
            flow.lambda2_exponent
        ),
        real_param!(
            "flow.ambient_pressure",
            "Pa",
            "Pressure at the open top",
            real(0.0, 1e9, false, false),
            flow.ambient_pressure
        ),
    ]
}

/// `physics.porosity` and the pores of `[porosity]`: origin (2.5), shape factor (2.10), Sievert
/// solubility.
fn pore_params() -> Vec<CastingParam> {
    vec![
        bool_param!(
            "physics.porosity",
            "Hydrogen microporosity (2.5)-(2.12); needs physics.solutes.h",
            physics.porosity
        ),
        real_param!(
            "porosity.d0",
            "m",
            "Initial pore diameter d0",
            real(0.0, 1e-3, true, false),
            porosity.d0
        ),
        real_param!(
            "porosity.n0",
            "1/m3",
            "Initial inclusion density n0 (inside the inclusion box)",
            real(0.0, 1e18, false, false),
            porosity.n0
        ),
        real_param!(
            "porosity.alpha",
            "1",
            "Pore shape factor alpha (2.10) in the mushy zone",
            real(0.0, 100.0, true, false),
            porosity.alpha
        ),
        real_param!(
            "porosity.sigma",
            "N/m",
            "Pore-liquid surface tension",
            SURFACE_TENSION,
            porosity.sigma
        ),
        real_param!(
            "porosity.solubility_factor",
            "1",
            "Alloy correction f of the hydrogen solubility C = f S(T) sqrt(p/p0)",
            real(0.0, 10.0, true, false),
            porosity.solubility_factor
        ),
    ]
}

/// `[porosity]` model choices: origin criterion (2.5b), pore flux (2.9), gas pressure
/// (2.7), liquid pressure, confinement and its arm spacing.
fn pore_model_params() -> Vec<CastingParam> {
    vec![
        enum_param!(
            "porosity.origin",
            "Pore origin criterion (2.5b): the Sievert pressure must exceed p + 2 sigma/r0 (laplace) or p (sievert)",
            porosity.origin,
            [
                (0, "laplace", PoreOrigin::Laplace),
                (1, "sievert", PoreOrigin::Sievert),
            ]
        ),
        enum_param!(
            "porosity.flux",
            "Radial hydrogen gradient at the pore (2.9)",
            porosity.flux,
            [
                (0, "boundary-layer", PoreFlux::BoundaryLayer),
                (1, "epstein-plesset", PoreFlux::EpsteinPlesset),
                (2, "similarity", PoreFlux::Similarity),
            ]
        ),
        enum_param!(
            "porosity.gas_pressure",
            "Gas pressure of the pore volume rate (2.7)",
            porosity.gas_pressure,
            [
                (0, "sievert", GasPressure::Sievert),
                (1, "mechanical", GasPressure::Mechanical),
            ]
        ),
        enum_param!(
            "porosity.pressure",
            "Liquid pressure seen by the pores",
            porosity.pressure,
            [
                (0, "metallostatic", PorePressure::Metallostatic),
                (1, "flow", PorePressure::Flow),
            ]
        ),
        enum_param!(
            "porosity.confinement",
            "Bound of the pore interface curvature in the mushy zone (arm-spacing: radius at most lambda2/2)",
            porosity.confinement,
            [
                (0, "free", PoreConfinement::Free),
                (1, "arm-spacing", PoreConfinement::ArmSpacing),
            ]
        ),
        real_param!(
            "porosity.lambda2_coefficient",
            "m",
            "a of the pores' arm spacing lambda2 = a (mean mushy cooling rate in K/s)^(-n) (0 = constant flow.lambda2); unit m at 1 K/s",
            real(0.0, 1e-2, false, false),
            porosity.lambda2_coefficient
        ),
        real_param!(
            "porosity.lambda2_exponent",
            "1",
            "n of the pores' arm spacing lambda2 = a (mean mushy cooling rate)^(-n)",
            real(0.0, 1.0, false, false),
            porosity.lambda2_exponent
        ),
    ]
}

/// `[porosity]` inclusions: partition and the box holding n0 (2.5a).
fn inclusion_params() -> Vec<CastingParam> {
    vec![
        real_param!(
            "porosity.inclusion_partition",
            "1",
            "Partition coefficient of the inclusions (1 = engulfed by the solid)",
            real(0.0, 1.0, true, false),
            porosity.inclusion_partition
        ),
        real_param!(
            "porosity.inclusion_x_min",
            "m",
            "Inclusion box: lowest x",
            real(0.0, 1e3, false, false),
            porosity.inclusion_x_min
        ),
        real_param!(
            "porosity.inclusion_x_max",
            "m",
            "Inclusion box: highest x",
            real(0.0, 1e3, false, false),
            porosity.inclusion_x_max
        ),
        real_param!(
            "porosity.inclusion_y_min",
            "m",
            "Inclusion box: lowest y",
            real(0.0, 1e3, false, false),
            porosity.inclusion_y_min
        ),
        real_param!(
            "porosity.inclusion_y_max",
            "m",
            "Inclusion box: highest y",
            real(0.0, 1e3, false, false),
            porosity.inclusion_y_max
        ),
    ]
}

/// `[probe]`: the point whose history is recorded.
fn probe_params() -> Vec<CastingParam> {
    vec![
        real_param!(
            "probe.x",
            "m",
            "Probe x",
            real(0.0, 10.0, false, false),
            probe.x
        ),
        real_param!(
            "probe.y",
            "m",
            "Probe y",
            real(0.0, 10.0, false, false),
            probe.y
        ),
    ]
}

/// `[window]`: the sampling window on the exchange grid.
fn window_params() -> Vec<CastingParam> {
    vec![
        real_param!(
            "window.x0",
            "m",
            "Sampling window lower-left x",
            real(0.0, 10.0, false, false),
            window.x0
        ),
        real_param!(
            "window.y0",
            "m",
            "Sampling window lower-left y",
            real(0.0, 10.0, false, false),
            window.y0
        ),
        real_param!(
            "window.width",
            "m",
            "Sampling window width",
            real(0.0, 10.0, false, false),
            window.width
        ),
        real_param!(
            "window.height",
            "m",
            "Sampling window height",
            real(0.0, 10.0, false, false),
            window.height
        ),
        Spec {
            key: "window.nx",
            unit: "",
            description: "Sampling points along x",
            kind: WINDOW_COUNT,
            get: |c| ParamValue::Integer(c.window.nx as i32),
            set: |c, v| {
                if let Some(i) = v.as_integer() {
                    c.window.nx = i.max(1) as u32;
                }
            },
        },
        Spec {
            key: "window.ny",
            unit: "",
            description: "Sampling points along y",
            kind: WINDOW_COUNT,
            get: |c| ParamValue::Integer(c.window.ny as i32),
            set: |c, v| {
                if let Some(i) = v.as_integer() {
                    c.window.ny = i.max(1) as u32;
                }
            },
        },
    ]
}

/// Looks a parameter up by key.
pub fn find_param(key: &str) -> Result<&'static CastingParam, ConfigError> {
    casting_params()
        .iter()
        .find(|p| p.key == key)
        .ok_or_else(|| ConfigError::UnknownKey(key.to_string()))
}
