//! Tests of the bifilm model (PHYSICS.md part B): configuration, the EFG solid and
//! the IEFGM coupling against the Table 3.1 cases and published references. One test
//! binary, a module per topic.

mod bifilm_config;
mod cylinder;
mod efg;
mod iefgm;
mod iefgm_disk;
mod iefgm_extremes;
mod iefgm_rigid;
mod iefgm_soft;
mod iefgm_thermal;
mod refinement;
mod ring;
mod scene_mutations;
mod solid;
