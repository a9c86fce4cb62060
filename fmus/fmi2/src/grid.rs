//! Fields on the exchange grid as FMI scalars (DESIGN.md "Exchanging fields"). Field
//! `f` of a [`Grid`] is the variables `f[i,j]`, 1-based i = 1..=GRID_NX, j =
//! 1..=GRID_NY, at value references `base + (i-1) + (j-1)·GRID_NX` (i fastest, the
//! core's exchange-grid storage order). A model declares its grid once; names, value
//! references, descriptions and variables follow from it here.

use castfmu_core::exchange::{GRID_NX, GRID_NY, GRID_POINTS};

use crate::model::ValueReference;
use crate::units::fmi_unit;
use crate::variables::{Causality, Initial, ScalarVariable, Variability, VariableKind};

/// One field of a grid: `name[i,j]` (unit `unit`) from value reference `base` on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridField {
    /// The name before the indices: `window.T`.
    pub name: &'static str,
    /// The value reference of `name[1,1]`.
    pub base: ValueReference,
    pub unit: &'static str,
    /// The description up to the point: "`what` grid point (i, j) of NX × NY `span`".
    pub what: &'static str,
}

/// Continuous Real fields on the exchange grid, all of one causality.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub fields: &'static [GridField],
    pub causality: Causality,
    pub initial: Option<Initial>,
    pub start: Option<f64>,
    /// The end of every description: what the grid spans.
    pub span: &'static str,
}

/// A variable of a grid: field `field` (index into [`Grid::fields`]) at 0-based (i, j).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GridPoint {
    pub field: usize,
    pub i: usize,
    pub j: usize,
}

impl GridPoint {
    /// The point's index `i + GRID_NX j` in its field's values.
    pub fn index(self) -> usize {
        self.i + GRID_NX * self.j
    }
}

impl Grid {
    /// Every variable, field by field, each in value-reference order (i fastest).
    ///
    /// One counter over every point rather than nested `flat_map`s: valgrind's memcheck
    /// reports an "uninitialised value" in the optimised code of `FlatMap`'s inner
    /// `Option` states (a false positive of the kind of rust-lang/rust#63023), and a
    /// master that runs the FMUs under valgrind should see only its own errors.
    pub fn points(&self) -> impl Iterator<Item = GridPoint> {
        (0..self.fields.len() * GRID_POINTS).map(|k| GridPoint {
            field: k / GRID_POINTS,
            i: k % GRID_NX,
            j: k % GRID_POINTS / GRID_NX,
        })
    }

    /// The number of variables.
    pub fn len(&self) -> usize {
        self.fields.len() * GRID_POINTS
    }

    /// Whether the grid has no fields.
    pub fn is_empty(&self) -> bool {
        self.fields.is_empty()
    }

    /// The position of `p` in [`Grid::points`].
    pub fn position(&self, p: GridPoint) -> usize {
        p.field * GRID_POINTS + p.index()
    }

    pub fn value_reference(&self, p: GridPoint) -> ValueReference {
        self.fields[p.field].base + p.index() as ValueReference
    }

    /// The variable at `vr`, if it is one of the grid.
    pub fn from_vr(&self, vr: ValueReference) -> Option<GridPoint> {
        self.fields.iter().enumerate().find_map(|(field, f)| {
            let k = vr.checked_sub(f.base)? as usize;
            (k < GRID_POINTS).then_some(GridPoint {
                field,
                i: k % GRID_NX,
                j: k / GRID_NX,
            })
        })
    }

    /// The structured name, 1-based indices: `window.T[3,7]`.
    pub fn name(&self, p: GridPoint) -> String {
        format!("{}[{},{}]", self.fields[p.field].name, p.i + 1, p.j + 1)
    }

    pub fn description(&self, p: GridPoint) -> String {
        format!(
            "{} grid point ({}, {}) of {GRID_NX} × {GRID_NY} {}",
            self.fields[p.field].what,
            p.i + 1,
            p.j + 1,
            self.span
        )
    }

    pub fn variable(&self, p: GridPoint) -> ScalarVariable {
        ScalarVariable {
            name: self.name(p),
            value_reference: self.value_reference(p),
            description: self.description(p),
            causality: self.causality,
            variability: Variability::Continuous,
            initial: self.initial,
            kind: VariableKind::Real {
                unit: fmi_unit(self.fields[p.field].unit),
                start: self.start,
                min: None,
                max: None,
            },
        }
    }

    /// Every variable of the grid, in [`Grid::points`] order.
    pub fn variables(&self) -> impl Iterator<Item = ScalarVariable> + '_ {
        self.points().map(|p| self.variable(p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GRID: Grid = Grid {
        fields: &[
            GridField {
                name: "g.a",
                base: 10_000,
                unit: "K",
                what: "A at",
            },
            GridField {
                name: "g.b",
                base: 20_000,
                unit: "",
                what: "B at",
            },
        ],
        causality: Causality::Output,
        initial: Some(Initial::Calculated),
        start: None,
        span: "over the box",
    };

    #[test]
    fn value_references_round_trip_in_order() {
        let points: Vec<GridPoint> = GRID.points().collect();
        assert_eq!(points.len(), GRID.len());
        for (k, &p) in points.iter().enumerate() {
            assert_eq!(GRID.position(p), k);
            assert_eq!(GRID.from_vr(GRID.value_reference(p)), Some(p));
        }
        assert_eq!(GRID.value_reference(points[1]), 10_001);
        assert_eq!(
            GRID.value_reference(points[GRID_NX]),
            10_000 + GRID_NX as u32
        );
        assert_eq!(GRID.from_vr(10_000 + GRID_POINTS as u32), None);
        assert_eq!(GRID.from_vr(9_999), None);
    }

    #[test]
    fn names_and_descriptions_are_one_based() {
        let last = GRID.points().last().unwrap();
        assert_eq!(GRID.name(last), format!("g.b[{GRID_NX},{GRID_NY}]"));
        let first = GRID.variable(GRID.points().next().unwrap());
        assert_eq!(first.name, "g.a[1,1]");
        assert_eq!(
            first.description,
            format!("A at grid point (1, 1) of {GRID_NX} × {GRID_NY} over the box")
        );
        assert_eq!(first.unit(), Some("K"));
    }
}
