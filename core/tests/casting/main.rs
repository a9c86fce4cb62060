//! Tests of the casting model (PHYSICS.md part A): configuration, energy and
//! solidification, mushy flow, solutes, pores. One test binary, a module per topic.

// Index loops over parallel cell arrays read like the formulas they check.
#![allow(clippy::needless_range_loop)]

mod casting_flow;
mod config;
mod energy;
mod heat_advection;
mod inverse_segregation;
mod mushy_flow;
mod pore_closure;
mod pore_growth;
mod porosity;
mod scene_mutations;
mod scheil;
mod solute;
mod stability;
mod state;
mod stefan;
