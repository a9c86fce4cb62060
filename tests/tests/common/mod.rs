//! Helpers shared by the importer tests (the `fmi` crate is a dev-dependency, so
//! they live here rather than in the castfmu-tests library).
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

/// The value reference of the variable `name` of an imported FMU; panics naming
/// the FMU and the variable when it does not declare it.
pub fn vr(import: &Fmi2Import, name: &str) -> u32 {
    let description = import.model_description();
    description
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{} declares no variable {name}", description.model_name))
        .value_reference
}
