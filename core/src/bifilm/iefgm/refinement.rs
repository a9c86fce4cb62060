//! Local refinement that follows the solid (thesis ch. IV–V's "adaptive meshing
//! scheme ... refines the Eulerian grid locally near the position of the solid"):
//! the fluid mesh is a base mesh refined `levels` times over a [`Patch`] of base
//! cells around the solid ([`crate::numerics::refine`]). When the solid's bounding
//! box, grown by half the margin, leaves the patch, the patch is recentred on it and
//! the fluid and the heat move to the new mesh by the conservative transfer
//! (momentum and heat content kept to round-off, the walls' values kept). The move
//! happens at the start of a step and is undone with it if the step fails.
//! Why tensor-product bands and not hanging nodes: `docs/NUMERICS.md`, "Local
//! refinement that follows the solid".

use crate::flow::FluidSolver;
use crate::numerics::neighbours::CellList;
use crate::numerics::node_mesh::NodeMesh;
use crate::numerics::refine::{node_integrals, refined_mesh, Patch};

use super::thermal::Thermal;
use super::{bounding_box, fluid_node_cells, IefgmError, IefgmSimulation};

/// Most refinement levels (each halves the spacing): 2^8 = 256 fine cells per base
/// cell and axis is past any mesh the direct solve affords.
pub const MAX_LEVELS: u32 = 8;

/// A refinement that follows the solid: the base mesh, its levels and margin, and
/// the patch refined now.
#[derive(Debug, Clone, PartialEq)]
pub struct FollowingPatch {
    /// The unrefined mesh (its node lines are all kept).
    pub base: NodeMesh,
    /// Halvings of the base spacing over the patch (1..=[`MAX_LEVELS`]).
    pub levels: u32,
    /// Base cells between the solid's bounding box and the patch's edge (≥ 1).
    pub margin: f64,
    /// The base cells refined now.
    pub patch: Patch,
}

impl FollowingPatch {
    /// The patch around the box `[lo, hi]` (m) of a solid on `base`.
    pub fn around(
        base: NodeMesh,
        levels: u32,
        margin: f64,
        lo: [f64; 2],
        hi: [f64; 2],
    ) -> Result<Self, IefgmError> {
        if !(1..=MAX_LEVELS).contains(&levels) {
            return Err(IefgmError::InvalidParameter {
                name: "refinement.levels",
                value: levels as f64,
                unit: "1",
                allowed: "1 to 8 (0: no refinement)",
            });
        }
        if !(margin.is_finite() && (1.0..=50.0).contains(&margin)) {
            return Err(IefgmError::InvalidParameter {
                name: "refinement.margin",
                value: margin,
                unit: "base cells",
                allowed: "1 to 50",
            });
        }
        let patch = Patch::covering(&base, lo, hi, margin);
        Ok(Self {
            base,
            levels,
            margin,
            patch,
        })
    }

    /// The refined mesh of the current patch.
    pub fn mesh(&self) -> NodeMesh {
        refined_mesh(&self.base, &self.patch, self.levels)
    }
}

/// What depends on the fluid mesh: kept aside while a step runs on a new mesh, put
/// back if it fails.
#[derive(Debug)]
pub(super) struct MeshBound {
    fluid: FluidSolver,
    thermal: Option<Thermal>,
    node_xy: Vec<[f64; 2]>,
    node_cells: CellList,
    node_area: Vec<f64>,
    patch: Patch,
}

/// The node coordinates (m), their cell list and lumped areas (m²) of a mesh.
pub(super) type NodeTables = (Vec<[f64; 2]>, CellList, Vec<f64>);

/// The node coordinates, their cell list and lumped areas of `mesh`.
pub(super) fn node_tables(mesh: &NodeMesh, fluid_support: f64) -> Result<NodeTables, IefgmError> {
    let node_xy: Vec<[f64; 2]> = (0..mesh.n_nodes()).map(|k| mesh.node_xy(k)).collect();
    let cells = fluid_node_cells(mesh, &node_xy, fluid_support)?;
    // Lumped nodal areas ∫N_k dA (m²).
    Ok((node_xy, cells, node_integrals(mesh)))
}

impl IefgmSimulation {
    /// The refinement that follows the solid (`None`: a fixed mesh).
    pub fn refinement(&self) -> Option<&FollowingPatch> {
        self.refinement.as_ref()
    }

    /// Moves the patch onto the solid when its box (grown by half the margin) has
    /// left it; returns what the old mesh held (for [`Self::put_back`]), `None` when
    /// the mesh stays. On error nothing has changed.
    pub(super) fn follow_solid(&mut self) -> Result<Option<MeshBound>, IefgmError> {
        let Some(r) = &self.refinement else {
            return Ok(None);
        };
        let (lo, hi) = bounding_box(&self.x);
        if r.patch.holds(&r.base, lo, hi, 0.5 * r.margin) {
            return Ok(None);
        }
        let patch = Patch::covering(&r.base, lo, hi, r.margin);
        self.move_to(patch).map(Some)
    }

    /// The fluid and the heat on the mesh of `patch` (transferred conservatively);
    /// returns the old mesh's state. On error nothing has changed.
    pub(super) fn move_to(&mut self, patch: Patch) -> Result<MeshBound, IefgmError> {
        let r = self
            .refinement
            .as_ref()
            .expect("only a refined simulation moves its patch");
        let mesh = refined_mesh(&r.base, &patch, r.levels);
        let fluid = self.fluid.remeshed(mesh.clone())?;
        let thermal = self
            .thermal
            .as_ref()
            .map(|th| th.remeshed(mesh.clone()))
            .transpose()?;
        let (node_xy, node_cells, node_area) = node_tables(&mesh, self.fluid_support)?;
        let old = MeshBound {
            fluid: std::mem::replace(&mut self.fluid, fluid),
            thermal: std::mem::replace(&mut self.thermal, thermal),
            node_xy: std::mem::replace(&mut self.node_xy, node_xy),
            node_cells: std::mem::replace(&mut self.node_cells, node_cells),
            node_area: std::mem::replace(&mut self.node_area, node_area),
            patch: r.patch,
        };
        self.refinement.as_mut().expect("checked above").patch = patch;
        self.remeshes += 1;
        Ok(old)
    }

    /// Undoes [`Self::move_to`].
    pub(super) fn put_back(&mut self, old: MeshBound) {
        self.fluid = old.fluid;
        self.thermal = old.thermal;
        self.node_xy = old.node_xy;
        self.node_cells = old.node_cells;
        self.node_area = old.node_area;
        if let Some(r) = self.refinement.as_mut() {
            r.patch = old.patch;
        }
        self.remeshes -= 1;
    }

    /// Times the patch has moved so far.
    pub fn remeshes(&self) -> u64 {
        self.remeshes
    }
}
