//! castfmu-core: the numerics and physics of both models (PHYSICS.md parts A and B),
//! with their typed configurations. Knows nothing of FMI or files.
//!
//! * [`config`] — errors, the parameter registry, presets, which model a scene is;
//! * [`numerics`] — meshes, sparse solves, MLS shape functions, neighbour search;
//! * [`flow`] — the Q4 penalty/SUPG fluid, its heat equation and Boussinesq
//!   convection, shared by the casting's mushy flow and the bifilm's FSI;
//! * [`exchange`] — the grid on which fields cross between the FMUs;
//! * [`casting`] — the casting model: [`casting::CastingConfig`],
//!   [`casting::CastingSimulation`];
//! * [`bifilm`] — the bifilm model: [`bifilm::BifilmConfig`], the IEFGM coupling;
//! * [`verification`] — the analytic and benchmark references `castfmu bench` times.

// Index loops over several parallel cell arrays read like the formulas they
// implement (R_i, J_ik); iterator zips of 4–6 slices would not.
#![allow(clippy::needless_range_loop)]

pub mod bifilm;
pub mod casting;
pub mod config;
pub mod exchange;
pub mod flow;
pub mod numerics;
pub mod verification;
