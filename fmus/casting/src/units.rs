//! The units of Casting.fmu's variables as FMI 2.0 UnitDefinitions (SI base-unit
//! exponents). The core's registry writes units as text (`W/(m2.K)`); this table
//! is the one place that knows their dimensions.

pub use castfmu_fmi2::units::fmi_unit;
use castfmu_fmi2::units::UnitRow;
use castfmu_fmi2::variables::{ScalarVariable, UnitDefinition};

/// (name, [kg, m, s, A, K, mol, cd, rad]) of every unit a variable may carry.
const UNITS: &[UnitRow] = &[
    ("1", [0, 0, 0, 0, 0, 0, 0, 0]),
    ("m", [0, 1, 0, 0, 0, 0, 0, 0]),
    ("s", [0, 0, 1, 0, 0, 0, 0, 0]),
    ("K", [0, 0, 0, 0, 1, 0, 0, 0]),
    ("K/s", [0, 0, -1, 0, 1, 0, 0, 0]),
    ("K/m", [0, -1, 0, 0, 1, 0, 0, 0]),
    ("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0]),
    ("J/kg", [0, 2, -2, 0, 0, 0, 0, 0]),
    ("J/(kg.K)", [0, 2, -2, 0, -1, 0, 0, 0]),
    ("J/m", [1, 1, -2, 0, 0, 0, 0, 0]),
    ("W/(m.K)", [1, 1, -3, 0, -1, 0, 0, 0]),
    ("W/(m2.K)", [1, 0, -3, 0, -1, 0, 0, 0]),
    ("1/K", [0, 0, 0, 0, -1, 0, 0, 0]),
    ("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
    ("m2", [0, 2, 0, 0, 0, 0, 0, 0]),
    ("kg/m", [1, -1, 0, 0, 0, 0, 0, 0]),
    ("N/m", [1, 0, -2, 0, 0, 0, 0, 0]),
    ("1/m3", [0, -3, 0, 0, 0, 0, 0, 0]),
    ("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
    ("m2/s", [0, 2, -1, 0, 0, 0, 0, 0]),
    ("Pa", [1, -1, -2, 0, 0, 0, 0, 0]),
    ("Pa.s", [1, -1, -1, 0, 0, 0, 0, 0]),
    ("J/mol", [1, 2, -2, 0, 0, -1, 0, 0]),
    // Gas volume at STP per 100 g of metal: a volume per mass (the factor 1e-8 m³/kg
    // per cc/100g is carried by the name).
    ("cc/100g", [-1, 3, 0, 0, 0, 0, 0, 0]),
    // Mass percent and the liquidus slope per mass percent: dimensionless and K
    // (the factor 0.01 is not expressible without BaseUnit factors; the unit name
    // carries it).
    ("wt%", [0, 0, 0, 0, 0, 0, 0, 0]),
    ("K/wt%", [0, 0, 0, 0, 1, 0, 0, 0]),
    ("1/wt%", [0, 0, 0, 0, 0, 0, 0, 0]),
    // The Niyama criterion G/sqrt(dT/dt) has half-integer exponents (K^0.5 s^0.5 m^-1),
    // which FMI's integer BaseUnit exponents cannot state; declared by name only.
    ("K0.5.s0.5/m", [0, 0, 0, 0, 0, 0, 0, 0]),
];

/// The UnitDefinitions the variables use, in table order.
///
/// A unit missing from [`UNITS`] is a programming error caught by the test below
/// (and by `ModelInfo::validate`, which refuses undeclared units).
pub fn declared_units(variables: &[ScalarVariable]) -> Vec<UnitDefinition> {
    castfmu_fmi2::units::declared_units(UNITS, variables)
}
