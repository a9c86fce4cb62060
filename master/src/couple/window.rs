//! The exchange through Casting.fmu's moving window: the window placed over a
//! bifilm's domain, its fields read, and turned into the bifilm's far field.
//!
//! Which velocity the bifilm sees: Casting.fmu's `window.u/v` are superficial
//! velocities g_l v_l (the Darcy flux of the mushy zone, PHYSICS.md (2.1)); the bifilm
//! model is pure liquid carried by the liquid itself, so the master sends the
//! interstitial velocity v_l = (window.u, window.v) / g_l (0 where g_l = 0, where the
//! superficial velocity is 0 as well). Above the liquidus g_l = 1 and the two agree.

use castfmu_core::exchange::{ExchangeGrid, GRID_POINTS};

use super::unit::{Unit, UnitError};

/// The window fields the chain reads, in Casting.fmu's field order.
pub const WINDOW_FIELDS: [&str; 5] = [
    "window.T",
    "window.u",
    "window.v",
    "window.liquid_fraction",
    "window.porosity",
];

/// Below this liquid fraction a window point sends no velocity (there is no liquid).
const NO_LIQUID: f64 = 1e-9;

/// The value references of Casting.fmu the chain uses.
pub struct CastingReferences {
    /// window.x0, window.y0, window.width, window.height.
    pub placement: [u32; 4],
    /// Every point of every [`WINDOW_FIELDS`] field, field after field.
    pub fields: Vec<u32>,
    pub origin_x: u32,
    pub origin_y: u32,
    pub origin_density: u32,
    pub fully_solid: u32,
}

impl CastingReferences {
    pub fn of(unit: &dyn Unit) -> anyhow::Result<Self> {
        let grid = ExchangeGrid::fmu(1.0, 1.0);
        let mut fields = Vec::with_capacity(WINDOW_FIELDS.len() * GRID_POINTS);
        for field in WINDOW_FIELDS {
            for j in 0..grid.ny {
                for i in 0..grid.nx {
                    fields.push(unit.vr(&format!("{field}[{},{}]", i + 1, j + 1))?);
                }
            }
        }
        Ok(Self {
            placement: [
                unit.vr("window.x0")?,
                unit.vr("window.y0")?,
                unit.vr("window.width")?,
                unit.vr("window.height")?,
            ],
            fields,
            origin_x: unit.vr("origin.x")?,
            origin_y: unit.vr("origin.y")?,
            origin_density: unit.vr("origin.density")?,
            fully_solid: unit.vr("casting.fully_solid")?,
        })
    }
}

/// The casting's fields on a window: the exchange grid in casting coordinates and
/// the values at its points (index `i + nx j`).
#[derive(Clone, Debug, PartialEq)]
pub struct WindowSample {
    pub grid: ExchangeGrid,
    pub temperature: Vec<f64>,
    /// Superficial velocity.
    pub u: Vec<f64>,
    pub v: Vec<f64>,
    pub liquid_fraction: Vec<f64>,
    pub porosity: Vec<f64>,
}

impl WindowSample {
    /// The liquid's own (interstitial) velocity at every point: the far field a bifilm
    /// gets, `[u..., v...]`.
    pub fn interstitial(&self) -> Vec<f64> {
        let liquid = |k: usize, s: f64| {
            let g = self.liquid_fraction[k];
            if g > NO_LIQUID {
                s / g
            } else {
                0.0
            }
        };
        let u = (0..GRID_POINTS).map(|k| liquid(k, self.u[k]));
        let v = (0..GRID_POINTS).map(|k| liquid(k, self.v[k]));
        u.chain(v).collect()
    }

    /// Bilinear interpolation of `values` (a field of this sample) at casting point
    /// (x, y), clamped to the window.
    pub fn at(&self, values: &[f64], x: f64, y: f64) -> f64 {
        self.grid.interpolate(values, x, y)
    }
}

/// Places Casting.fmu's window on `grid` (casting coordinates) and reads its fields.
pub fn sample(
    casting: &mut dyn Unit,
    refs: &CastingReferences,
    grid: ExchangeGrid,
) -> Result<WindowSample, UnitError> {
    place(casting, refs, grid)?;
    let mut values = vec![0.0; refs.fields.len()];
    casting.get_reals(&refs.fields, &mut values)?;
    let field = |f: usize| values[f * GRID_POINTS..(f + 1) * GRID_POINTS].to_vec();
    Ok(WindowSample {
        grid,
        temperature: field(0),
        u: field(1),
        v: field(2),
        liquid_fraction: field(3),
        porosity: field(4),
    })
}

/// Places Casting.fmu's window on `grid`.
pub fn place(
    casting: &mut dyn Unit,
    refs: &CastingReferences,
    grid: ExchangeGrid,
) -> Result<(), UnitError> {
    casting.set_reals(
        &refs.placement,
        &[grid.x0, grid.y0, grid.width, grid.height],
    )
}
