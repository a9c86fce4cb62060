//! The parameter registry of the bifilm model: every scalar of [`BifilmConfig`] with
//! its key (the TOML path and the Bifilm.fmu variable name), unit, meaning, range,
//! getter and setter — like [`crate::casting::params`] for the casting, with the same
//! [`ParamKind`]/[`ParamValue`] and the same range check
//! ([`crate::config::check_value`]).
//!
//! Enumerations are Integer codes with their meanings listed; optional numbers use
//! 0 = "from preset".

use crate::config::registry::{
    bool_param, integer, optional_real_param, positive, real, real_or_preset, real_param,
    ParamKind, ParamSpec, ParamValue, PRESETS,
};
use crate::config::{ConfigError, Preset};

use super::config::{
    BifilmConfig, MaterialKind, ModeKind, NonlinearKind, OutflowKind, SchemeKind, ShapeKind,
    ThermalWallKind, TimeSchemeKind,
};

/// One scalar of [`BifilmConfig`]: the shared [`ParamSpec`] (key, unit, meaning,
/// kind, getter/setter; `range_text`, `check`, `apply`).
pub type BifilmParam = ParamSpec<BifilmConfig>;

/// Registry entry type the shared `real_param!`/`optional_real_param!` build.
type Spec = BifilmParam;

/// Densities from a light gas (0.1 kg/m³) to 1e5 kg/m³: the IEFGM extremes reach
/// 1e3 × ρf with a dense fluid, and a body lighter than the liquid is allowed.
const DENSITY: ParamKind = real(0.1, 1e5, false, false);

/// Temperatures (K): above 0 K, below 1e4 K.
const TEMPERATURE: ParamKind = positive(1e4);

/// Looks a bifilm parameter up by key.
pub fn find_bifilm_param(key: &str) -> Result<&'static BifilmParam, ConfigError> {
    bifilm_params()
        .iter()
        .find(|p| p.key == key)
        .ok_or_else(|| ConfigError::UnknownKey(key.to_string()))
}

const SHAPES: &[(i32, &str)] = &[(0, "disk"), (1, "square"), (2, "ring")];
const MATERIALS: &[(i32, &str)] = &[(0, "hooke"), (1, "neo_hooke")];
const MODES: &[(i32, &str)] = &[(0, "tracer"), (1, "rigid"), (2, "elastic"), (3, "fixed")];
const OUTFLOWS: &[(i32, &str)] = &[(0, "do_nothing"), (1, "parallel")];
const SCHEMES: &[(i32, &str)] = &[(0, "explicit"), (1, "implicit")];
const NONLINEAR: &[(i32, &str)] = &[(0, "from preset"), (1, "picard"), (2, "linearised")];
const TIME_SCHEMES: &[(i32, &str)] = &[(0, "backward_euler"), (1, "bdf2")];
const THERMAL_WALLS: &[(i32, &str)] = &[
    (0, "insulated"),
    (1, "fixed"),
    (2, "convective"),
    (3, "flux"),
    (4, "farfield"),
];
const FROM_PRESET: &[(i32, &str)] = &[(0, "from preset")];

/// An optional count: 0 = from preset.
macro_rules! optional_count_param {
    ($key:expr, $desc:literal, $max:expr, $($f:ident).+) => {
        Spec {
            key: $key,
            unit: "",
            description: $desc,
            kind: ParamKind::Integer {
                min: 0,
                max: $max,
                meanings: FROM_PRESET,
            },
            get: |c| ParamValue::Integer(c.$($f).+.map_or(0, |v| v as i32)),
            set: |c, v| {
                if let Some(i) = v.as_integer() {
                    c.$($f).+ = (i > 0).then_some(i as u32);
                }
            },
        }
    };
}

/// An enumeration stored as a plain enum with `code`/`from_code`.
macro_rules! enum_param {
    ($key:expr, $desc:literal, $meanings:expr, $ty:ident, $($f:ident).+) => {
        Spec {
            key: $key,
            unit: "",
            description: $desc,
            kind: integer(0, $meanings.len() as i32 - 1, $meanings),
            get: |c| ParamValue::Integer(c.$($f).+.code()),
            set: |c, v| {
                if let Some(k) = v.as_integer().and_then($ty::from_code) {
                    c.$($f).+ = k;
                }
            },
        }
    };
}

/// Every scalar of [`BifilmConfig`], in TOML order (the FMU's parameter order).
pub fn bifilm_params() -> &'static [BifilmParam] {
    static PARAMS: std::sync::OnceLock<Vec<BifilmParam>> = std::sync::OnceLock::new();
    PARAMS.get_or_init(build_params)
}

/// The registry, one block per TOML section in TOML order (the order is the
/// FMU's value references).
fn build_params() -> Vec<BifilmParam> {
    [
        domain_params(),
        mesh_params(),
        fluid_params(),
        solid_params(),
        coupling_params(),
        gravity_params(),
        numerics_params(),
        run_params(),
        farfield_params(),
        physics_params(),
        thermal_params(),
        channel_params(),
        refinement_params(),
        ring_params(),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// `[domain]`: the fluid domain.
fn domain_params() -> Vec<BifilmParam> {
    vec![
        real_param!(
            "domain.width",
            "m",
            "Fluid domain width along x",
            positive(1.0),
            domain.width
        ),
        real_param!(
            "domain.height",
            "m",
            "Fluid domain height along y",
            positive(1.0),
            domain.height
        ),
    ]
}

/// `[mesh]`: the fluid Q4 mesh.
fn mesh_params() -> Vec<BifilmParam> {
    vec![
        optional_count_param!(
            "mesh.nx",
            "Fluid Q4 elements along x (0 = from preset)",
            2000,
            mesh.nx
        ),
        optional_count_param!(
            "mesh.ny",
            "Fluid Q4 elements along y (0 = from preset)",
            2000,
            mesh.ny
        ),
        optional_real_param!(
            "mesh.grading_x",
            "1",
            "Last/first element width ratio along x, geometric (0 = from preset, uniform)",
            real_or_preset(0.01, 100.0),
            mesh.grading_x
        ),
        optional_real_param!(
            "mesh.grading_y",
            "1",
            "Last/first element height ratio along y, geometric (0 = from preset, uniform)",
            real_or_preset(0.01, 100.0),
            mesh.grading_y
        ),
    ]
}

/// `[fluid]`: the liquid (PHYSICS.md part B (3.4)–(3.5), penalty (3.10)–(3.11)).
fn fluid_params() -> Vec<BifilmParam> {
    vec![
        real_param!(
            "fluid.density",
            "kg/m3",
            "Fluid density rho_f",
            DENSITY,
            fluid.density
        ),
        real_param!(
            "fluid.viscosity",
            "Pa.s",
            "Fluid dynamic viscosity mu",
            real(1e-6, 1e4, false, false),
            fluid.viscosity
        ),
        optional_real_param!(
            "fluid.penalty",
            "Pa.s",
            "Penalty lambda of p = -lambda div v (0 = 1e6 max(mu, rho_f U d), U the C_D = 1 terminal speed)",
            real_or_preset(1e-3, 1e15),
            fluid.penalty
        ),
    ]
}

/// `[solid]`: the EFG body (shape, particles, MLS support (3.12)–(3.16), material).
fn solid_params() -> Vec<BifilmParam> {
    vec![
        enum_param!("solid.shape", "Solid shape", SHAPES, ShapeKind, solid.shape),
        real_param!(
            "solid.size",
            "m",
            "Disk diameter, square side or ring outer length",
            positive(1.0),
            solid.size
        ),
        real_param!(
            "solid.centre_x",
            "m",
            "Initial centre of the solid, x",
            real(0.0, 1.0, true, true),
            solid.centre_x
        ),
        real_param!(
            "solid.centre_y",
            "m",
            "Initial centre of the solid, y",
            real(0.0, 1.0, true, true),
            solid.centre_y
        ),
        optional_count_param!(
            "solid.rings",
            "Particle rings of a disk, 1 + 3 r (r + 1) particles (0 = from preset)",
            60,
            solid.rings
        ),
        optional_count_param!(
            "solid.per_side",
            "Particles per side of a square (0 = from preset)",
            200,
            solid.per_side
        ),
        optional_real_param!(
            "solid.support",
            "1",
            "MLS support factor d_max of the solid, d = d_max h_s (0 = from preset)",
            real_or_preset(1.5, 4.0),
            solid.support
        ),
        real_param!(
            "solid.density",
            "kg/m3",
            "Solid density rho_s",
            DENSITY,
            solid.density
        ),
        real_param!(
            "solid.youngs_modulus",
            "Pa",
            "Young's modulus E of the solid",
            real(1e-3, 1e12, false, false),
            solid.youngs_modulus
        ),
        real_param!(
            "solid.poisson",
            "1",
            "Poisson's ratio nu of the solid (plane strain)",
            real(0.0, 0.5, false, true),
            solid.poisson
        ),
        enum_param!(
            "solid.material",
            "Constitutive model of an elastic solid",
            MATERIALS,
            MaterialKind,
            solid.material
        ),
    ]
}

/// `[coupling]`: the IEFGM coupling (mode, scheme, step, fluid MLS support (3.17)–(3.21)).
fn coupling_params() -> Vec<BifilmParam> {
    vec![
        enum_param!(
            "coupling.mode",
            "What the solid is: passive tracer, rigid body, elastic, or fixed (held at rest)",
            MODES,
            ModeKind,
            coupling.mode
        ),
        enum_param!(
            "coupling.scheme",
            "Coupling time integration",
            SCHEMES,
            SchemeKind,
            coupling.scheme
        ),
        optional_real_param!(
            "coupling.safety",
            "1",
            "Fraction of the stability limit the internal step takes (0 = from preset)",
            real_or_preset(1e-3, 1.0),
            coupling.safety
        ),
        optional_real_param!(
            "coupling.max_step",
            "s",
            "Upper bound of the internal coupled step (0 = from preset)",
            real_or_preset(1e-8, 1.0),
            coupling.max_step
        ),
        optional_real_param!(
            "coupling.fluid_support",
            "1",
            "MLS support factor over the fluid nodes for interpolation (3.18) and distribution (3.21) (0 = from preset)",
            real_or_preset(1.5, 6.0),
            coupling.fluid_support
        ),
    ]
}

/// `[gravity]`: the gravity vector.
fn gravity_params() -> Vec<BifilmParam> {
    vec![
        real_param!(
            "gravity.x",
            "m/s2",
            "Gravity, x component",
            real(-1e4, 1e4, false, false),
            gravity.x
        ),
        real_param!(
            "gravity.y",
            "m/s2",
            "Gravity, y component",
            real(-1e4, 1e4, false, false),
            gravity.y
        ),
    ]
}

/// `[numerics]`: preset, fluid nonlinear iteration and time scheme.
fn numerics_params() -> Vec<BifilmParam> {
    vec![
        Spec {
            key: "numerics.preset",
            unit: "",
            description: "Speed/accuracy preset: mesh, particles, supports, step bound and tolerances where not given",
            kind: integer(0, 2, PRESETS),
            get: |c| ParamValue::Integer(c.numerics.preset.code()),
            set: |c, v| {
                if let Some(p) = v.as_integer().and_then(Preset::from_code) {
                    c.numerics.preset = p;
                }
            },
        },
        Spec {
            key: "numerics.nonlinear",
            unit: "",
            description: "Fluid advection nonlinearity per step",
            kind: integer(0, 2, NONLINEAR),
            get: |c| ParamValue::Integer(c.numerics.nonlinear.map_or(0, NonlinearKind::code)),
            set: |c, v| {
                if let Some(i) = v.as_integer() {
                    c.numerics.nonlinear = NonlinearKind::from_code(i);
                }
            },
        },
        Spec {
            key: "numerics.time_scheme",
            unit: "",
            description: "Fluid time scheme: backward Euler (first order) or variable-step BDF2 \
                          (second order, its first step backward Euler)",
            kind: integer(0, 1, TIME_SCHEMES),
            get: |c| ParamValue::Integer(c.numerics.time_scheme.code()),
            set: |c, v| {
                if let Some(t) = v.as_integer().and_then(TimeSchemeKind::from_code) {
                    c.numerics.time_scheme = t;
                }
            },
        },
        optional_real_param!(
            "numerics.fluid_tolerance",
            "1",
            "Picard tolerance on the relative velocity change (0 = from preset)",
            real_or_preset(1e-14, 1e-1),
            numerics.fluid_tolerance
        ),
        optional_count_param!(
            "numerics.fluid_max_iterations",
            "Picard iteration cap per step (0 = from preset)",
            1000,
            numerics.fluid_max_iterations
        ),
        Spec {
            key: "numerics.max_substeps",
            unit: "",
            description: "Most internal coupled steps one fmi2DoStep may take: a longer \
                          communication step is discarded before it starts, the state untouched, \
                          so that a master bounds the work of a call and halves its step",
            kind: ParamKind::Integer {
                min: 0,
                max: i32::MAX,
                meanings: &[(0, "unlimited")],
            },
            get: |c| ParamValue::Integer(c.numerics.max_substeps.map_or(0, |v| v as i32)),
            set: |c, v| {
                if let Some(i) = v.as_integer() {
                    c.numerics.max_substeps = (i > 0).then_some(i as u32);
                }
            },
        },
    ]
}

/// `[run]`: a native run.
fn run_params() -> Vec<BifilmParam> {
    vec![real_param!(
        "run.end",
        "s",
        "End time of a native run",
        positive(1e3),
        run.end
    )]
}

/// `[farfield]`: the far-field wall velocities of Bifilm.fmu.
fn farfield_params() -> Vec<BifilmParam> {
    vec![
        Spec {
            key: "farfield.enabled",
            unit: "",
            description: "Use the farfield.u[i,j], farfield.v[i,j] inputs as wall velocities (off: closed no-slip box)",
            kind: ParamKind::Boolean,
            get: |c| ParamValue::Boolean(c.farfield.enabled),
            set: |c, v| {
                if let Some(b) = v.as_boolean() {
                    c.farfield.enabled = b;
                }
            },
        },
    ]
}

/// `[physics]`: which physics beyond the isothermal interaction.
fn physics_params() -> Vec<BifilmParam> {
    vec![bool_param!(
        "physics.thermal",
        "Heat: the energy equation on the fluid mesh with its Boussinesq buoyancy (3.4) (off: isothermal, no temperature computed)",
        physics.thermal
    )]
}

/// `[thermal.<wall>]`: one wall's thermal condition.
macro_rules! thermal_wall_params {
    ($w:ident) => {
        [
            enum_param!(
                concat!("thermal.", stringify!($w), ".kind"),
                "Thermal condition of the wall",
                THERMAL_WALLS,
                ThermalWallKind,
                thermal.$w.kind
            ),
            real_param!(
                concat!("thermal.", stringify!($w), ".temperature"),
                "K",
                "Wall temperature (kind = fixed)",
                TEMPERATURE,
                thermal.$w.temperature
            ),
            real_param!(
                concat!("thermal.", stringify!($w), ".htc"),
                "W/(m2.K)",
                "Heat-transfer coefficient to the ambient (kind = convective)",
                real(0.0, 1e8, false, false),
                thermal.$w.htc
            ),
            real_param!(
                concat!("thermal.", stringify!($w), ".ambient"),
                "K",
                "Ambient temperature (kind = convective)",
                TEMPERATURE,
                thermal.$w.ambient
            ),
            real_param!(
                concat!("thermal.", stringify!($w), ".heat_flux"),
                "W/m2",
                "Heat flux into the liquid (kind = flux)",
                real(-1e9, 1e9, false, false),
                thermal.$w.heat_flux
            ),
        ]
    };
}

/// `[thermal]`: the liquid's thermal properties (PHYSICS.md part B defaults), the
/// temperatures, the pre-heat and the walls.
fn thermal_params() -> Vec<BifilmParam> {
    let mut params = vec![
        real_param!(
            "thermal.conductivity",
            "W/(m.K)",
            "Thermal conductivity kappa of the liquid",
            real(0.1, 2000.0, false, false),
            thermal.conductivity
        ),
        real_param!(
            "thermal.specific_heat",
            "J/(kg.K)",
            "Specific heat c of the liquid",
            real(50.0, 1e4, false, false),
            thermal.specific_heat
        ),
        real_param!(
            "thermal.expansion",
            "1/K",
            "Thermal expansion coefficient beta_T of the buoyancy -rho_f beta_T (T - T_ref) g",
            real(0.0, 1e-2, false, false),
            thermal.expansion
        ),
        real_param!(
            "thermal.initial_temperature",
            "K",
            "Initial temperature T0 of the liquid",
            TEMPERATURE,
            thermal.initial_temperature
        ),
        bool_param!(
            "thermal.initial_from_farfield",
            "Start the liquid at the far field's temperature farfield.T (bilinear over the grid) instead of the uniform initial_temperature",
            thermal.initial_from_farfield
        ),
        real_param!(
            "thermal.reference_temperature",
            "K",
            "Reference temperature T_ref at which the buoyancy vanishes",
            TEMPERATURE,
            thermal.reference_temperature
        ),
        real_param!(
            "thermal.preheat",
            "s",
            "Pre-heat: the liquid convects this long before the solid is placed (thesis ch. IV: 1 s)",
            real(0.0, 1e3, false, false),
            thermal.preheat
        ),
    ];
    params.extend(thermal_wall_params!(left));
    params.extend(thermal_wall_params!(right));
    params.extend(thermal_wall_params!(bottom));
    params.extend(thermal_wall_params!(top));
    params
}

/// `[channel]` and `[reference]`: the channel walls past the solid and the scales of
/// its force coefficients (`bifilm::channel`).
fn channel_params() -> Vec<BifilmParam> {
    vec![
        bool_param!(
            "channel.enabled",
            "Parabolic inflow on the left wall, outflow on the right, no slip top and bottom (off: closed box)",
            channel.enabled
        ),
        real_param!(
            "channel.mean_speed",
            "m/s",
            "Mean inflow speed of the parabolic profile (centre line 3/2 of it)",
            real(-1e3, 1e3, false, false),
            channel.mean_speed
        ),
        enum_param!(
            "channel.outflow",
            "Outflow condition of the right wall",
            OUTFLOWS,
            OutflowKind,
            channel.outflow
        ),
        optional_real_param!(
            "reference.speed",
            "m/s",
            "Reference speed U of C = 2F/(rho_f U^2 L) (0 = channel.mean_speed when the channel is on, else no coefficients)",
            real_or_preset(1e-9, 1e3),
            reference.speed
        ),
        optional_real_param!(
            "reference.length",
            "m",
            "Reference length L of the force coefficients (0 = solid.size)",
            real_or_preset(1e-9, 1e3),
            reference.length
        ),
    ]
}

const NO_REFINEMENT: &[(i32, &str)] = &[(0, "no refinement")];

/// `[refinement]`: the fluid mesh refined around the solid, following it.
fn refinement_params() -> Vec<BifilmParam> {
    vec![
        Spec {
            key: "refinement.levels",
            unit: "",
            description: "Halvings of the fluid spacing over a patch that follows the solid (0 = no refinement)",
            kind: ParamKind::Integer {
                min: 0,
                max: crate::bifilm::iefgm::refinement::MAX_LEVELS as i32,
                meanings: NO_REFINEMENT,
            },
            get: |c| ParamValue::Integer(c.refinement.levels as i32),
            set: |c, v| {
                if let Some(i) = v.as_integer() {
                    c.refinement.levels = i.max(0) as u32;
                }
            },
        },
        optional_real_param!(
            "refinement.margin",
            "",
            "Base cells between the solid's bounding box and the refined patch's edge (0 = from preset)",
            real_or_preset(1.0, 50.0),
            refinement.margin
        ),
    ]
}

/// The ring's own data (`solid.shape = "ring"`), after the older keys so that their
/// value references stay.
fn ring_params() -> Vec<BifilmParam> {
    vec![
        real_param!(
            "solid.width",
            "m",
            "Outer width of a ring (shape ring; thesis ch. V: 0.2 mm)",
            positive(1.0),
            solid.width
        ),
        real_param!(
            "solid.wall",
            "m",
            "Wall thickness of a ring (shape ring; thesis ch. V: 20 um)",
            positive(1.0),
            solid.wall
        ),
        optional_count_param!(
            "solid.layers",
            "Particle rows across a ring's wall (0 = from preset)",
            40,
            solid.layers
        ),
    ]
}
