//! Units of the models' variables: the `unit` attribute from a unit text, and the one
//! table of SI base-unit exponents every model's UnitDefinitions come from. The
//! core's registry writes units as text (`W/(m2.K)`); this table is the one place
//! that knows their dimensions. A model names the units it declares, in its order.

use crate::variables::{ScalarVariable, UnitDefinition};

/// One row of the unit table: (name, [kg, m, s, A, K, mol, cd, rad]).
pub type UnitRow = (&'static str, [i32; 8]);

/// Every unit a variable of a castfmu model may carry.
pub const UNITS: &[UnitRow] = &[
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
    ("W/m", [1, 1, -3, 0, 0, 0, 0, 0]),
    ("W/m2", [1, 0, -3, 0, 0, 0, 0, 0]),
    ("1/K", [0, 0, 0, 0, -1, 0, 0, 0]),
    ("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
    ("m2", [0, 2, 0, 0, 0, 0, 0, 0]),
    ("kg/m", [1, -1, 0, 0, 0, 0, 0, 0]),
    ("N/m", [1, 0, -2, 0, 0, 0, 0, 0]),
    // A force (or, per metre of depth, a torque: N m/m).
    ("N", [1, 1, -2, 0, 0, 0, 0, 0]),
    ("1/m3", [0, -3, 0, 0, 0, 0, 0, 0]),
    ("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
    ("m2/s", [0, 2, -1, 0, 0, 0, 0, 0]),
    ("Pa", [1, -1, -2, 0, 0, 0, 0, 0]),
    ("Pa.s", [1, -1, -1, 0, 0, 0, 0, 0]),
    ("J/mol", [1, 2, -2, 0, 0, -1, 0, 0]),
    ("rad", [0, 0, 0, 0, 0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]),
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

/// The FMI unit attribute for a unit text (`""` = no unit).
pub fn fmi_unit(unit: &str) -> Option<String> {
    (!unit.is_empty()).then(|| unit.to_string())
}

/// The UnitDefinitions of the units `names` that `variables` use, in the order of
/// `names` (a model's own order). A unit used but not named, or not in [`UNITS`], is
/// left out and then refused by `ModelInfo::validate`.
pub fn declared_units(names: &[&str], variables: &[ScalarVariable]) -> Vec<UnitDefinition> {
    names
        .iter()
        .filter(|name| variables.iter().any(|v| v.unit() == Some(**name)))
        .filter_map(|name| UNITS.iter().find(|(n, _)| n == name))
        .map(|&(name, [kg, m, s, a, k, mol, cd, rad])| UnitDefinition {
            name: name.to_string(),
            kg,
            m,
            s,
            a,
            k,
            mol,
            cd,
            rad,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_unit_is_in_the_table_once() {
        let mut seen = std::collections::HashSet::new();
        for (name, _) in UNITS {
            assert!(seen.insert(name), "{name} twice");
        }
    }
}
