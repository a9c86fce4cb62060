//! What a run writes for a person: time series (CSV), fields (VTK for ParaView),
//! pictures (PNG), a progress bar while it runs and a summary at the end.
//!
//! The writers know nothing of the solver: fields come as a [`StructuredField`],
//! time series as plain names and `f64` rows.

pub mod csv;
pub mod field;
pub mod frame;
pub mod png;
pub mod progress;
pub mod summary;
pub mod table;
pub mod vtk;

pub use field::{FieldError, StructuredField};
