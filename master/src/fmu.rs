//! The FMI 2.0 importer handle: an FMU unzipped and its modelDescription.xml parsed by
//! the `fmi` crate's importer — a master written by others, so a packed FMU is met
//! here as fmpy or OMSimulator meet it. `castfmu bench fmu`, the cross-crate tests
//! and the co-simulation master load FMUs through [`Fmu`] and look variables up by
//! name through [`Fmu::value_reference`], the one lookup there is.

use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::Instance;
use fmi::traits::FmiImport;
use fmi::CS;

/// Why an FMU could not be imported or used.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// The file is not an FMU the importer reads (missing, not a zip, bad XML, ...).
    #[error("cannot import {}: {message}", path.display())]
    Import { path: PathBuf, message: String },
    /// The model description declares no variable of that name.
    #[error("{model} declares no variable {name}")]
    UnknownVariable { model: String, name: String },
    /// fmi2Instantiate failed (or the library did not load).
    #[error("instantiate: {message}")]
    Instantiate { model: String, message: String },
}

/// An imported FMU: its unzipped files and its parsed model description.
#[derive(Debug)]
pub struct Fmu {
    import: Fmi2Import,
    path: PathBuf,
}

impl Fmu {
    /// Imports the FMU at `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, FmuError> {
        let path = path.as_ref().to_path_buf();
        match fmi::import::from_path(&path) {
            Ok(import) => Ok(Self { import, path }),
            Err(e) => Err(FmuError::Import {
                path,
                message: e.to_string(),
            }),
        }
    }

    /// The file it was imported from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The model description's `modelName`.
    pub fn model_name(&self) -> &str {
        &self.import.model_description().model_name
    }

    /// The importer itself, for what this handle does not wrap.
    pub fn import(&self) -> &Fmi2Import {
        &self.import
    }

    /// The value reference of the variable `name`.
    pub fn value_reference(&self, name: &str) -> Result<u32, FmuError> {
        self.import
            .model_description()
            .model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.value_reference)
            .ok_or_else(|| FmuError::UnknownVariable {
                model: self.model_name().to_string(),
                name: name.to_string(),
            })
    }

    /// A new co-simulation instance named `instance_name` (not visible: no master
    /// here shows a user interface), with the FMU's debug logging on or off.
    pub fn instantiate(
        &self,
        instance_name: &str,
        logging_on: bool,
    ) -> Result<Instance<CS>, FmuError> {
        self.import
            .instantiate_cs(instance_name, false, logging_on)
            .map_err(|e| FmuError::Instantiate {
                model: self.model_name().to_string(),
                message: e.to_string(),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_file_is_an_import_error_naming_it() {
        let err = Fmu::load("no/such/Casting.fmu").unwrap_err();
        assert!(matches!(err, FmuError::Import { .. }), "{err:?}");
        assert!(err.to_string().contains("no/such/Casting.fmu"), "{err}");
    }
}
