//! The `castfmu` command line as a library: the commands (`run`, `couple`, `sweep`,
//! `pack`, `bench`), the output writers they share and the FMU importer handle ([`fmu`]).
//! `main.rs` only parses arguments and prints errors.

pub mod bench;
pub mod cli;
pub mod couple;
pub mod fmu;
pub mod output;
pub mod pack;
pub mod run;
pub mod sweep;
