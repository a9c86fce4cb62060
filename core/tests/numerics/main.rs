//! Tests of the shared numerics and the fluid: MLS shape functions, neighbour search,
//! the Q4 penalty/SUPG fluid and Boussinesq convection. One test binary, a module per
//! topic.

mod convection;
mod fluid;
mod mls;
mod neighbours;
