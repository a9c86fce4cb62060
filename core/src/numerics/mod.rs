//! Numerics both models build on, knowing no physics: the cell-centred finite-volume
//! mesh of the casting ([`mesh`]), the Q4 node mesh of the fluid ([`node_mesh`]), the
//! sparse Newton solve ([`linalg`]), moving-least-squares shape functions ([`mls`],
//! PHYSICS.md (3.13)–(3.16)), local refinement of the node mesh and conservative
//! transfer between meshes ([`refine`]), the cell-list neighbour search ([`neighbours`]) and special functions
//! ([`special`]).

pub mod linalg;
pub mod mesh;
pub mod mls;
pub mod neighbours;
pub mod node_mesh;
pub mod refine;
pub mod special;
