//! The chain's pictures: the casting's porosity at the end with each bifilm's path
//! through it, and what the feedback changed (with − without the bifilms' origins).
//!
//! The master sees the casting only through Casting.fmu's window, so it tiles the
//! casting with window placements: the window spans the casting's width (11 points)
//! and a height of 20 point spacings, the spacing along y chosen so that whole tiles
//! cover the height. The picture's cells are centred on the sample points.

use std::path::{Path, PathBuf};

use castfmu_core::exchange::{ExchangeGrid, GRID_NX, GRID_NY};

use super::unit::Unit;
use super::window::{self, CastingReferences, WindowSample};
use crate::output::field::StructuredField;
use crate::output::png::{write_field_map, FieldMapStyle, Track};

/// The casting sampled on tiles of the window: points (x fastest) and their values.
pub struct CastingSample {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// One field of [`WindowSample`] at every point, `i + nx j`.
    pub values: Vec<f64>,
}

/// Samples `field` (a [`WindowSample`] accessor) over the whole `width × height`
/// casting of `casting`.
pub fn sample_casting(
    casting: &mut dyn Unit,
    refs: &CastingReferences,
    (width, height): (f64, f64),
    field: fn(&WindowSample) -> &[f64],
) -> anyhow::Result<CastingSample> {
    let spacing_x = width / (GRID_NX - 1) as f64;
    let rows_per_tile = GRID_NY - 1;
    let tiles = ((height / spacing_x) / rows_per_tile as f64)
        .ceil()
        .max(1.0) as usize;
    let tile_height = height / tiles as f64;
    let rows = tiles * rows_per_tile + 1;
    let x: Vec<f64> = (0..GRID_NX).map(|i| spacing_x * i as f64).collect();
    let y: Vec<f64> = (0..rows)
        .map(|j| height * j as f64 / (rows - 1) as f64)
        .collect();
    let mut values = vec![0.0; GRID_NX * rows];
    for t in 0..tiles {
        let grid = ExchangeGrid {
            x0: 0.0,
            y0: tile_height * t as f64,
            width,
            height: tile_height,
            nx: GRID_NX,
            ny: GRID_NY,
        };
        let sample = window::sample(casting, refs, grid)?;
        let data = field(&sample);
        for j in 0..GRID_NY {
            let row = t * rows_per_tile + j;
            values[row * GRID_NX..(row + 1) * GRID_NX]
                .copy_from_slice(&data[j * GRID_NX..(j + 1) * GRID_NX]);
        }
    }
    Ok(CastingSample { x, y, values })
}

fn porosity(s: &WindowSample) -> &[f64] {
    &s.porosity
}

/// Cell edges around sample points: midway between neighbours, the outer ones at the
/// first and last point.
fn edges(points: &[f64]) -> Vec<f64> {
    let n = points.len();
    let mut e = Vec::with_capacity(n + 1);
    e.push(points[0]);
    e.extend(points.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    e.push(points[n - 1]);
    e
}

/// Draws `values` on the sample's points to `path` with the bifilms' `tracks`.
pub fn write_map(
    path: &Path,
    sample: &CastingSample,
    values: &[f64],
    style: FieldMapStyle,
) -> anyhow::Result<PathBuf> {
    let (xe, ye) = (edges(&sample.x), edges(&sample.y));
    let arrays = [("value", values)];
    let field = StructuredField {
        x_edges: &xe,
        y_edges: &ye,
        cell_arrays: &arrays,
    };
    write_field_map(path, &field, "value", &style)?;
    Ok(path.to_path_buf())
}

/// The two pictures of a finished chain: `porosity_final.png` (with the feedback)
/// and, with a reference casting, `porosity_feedback.png` (with − without).
pub fn write_pictures(
    out_dir: &Path,
    casting: &mut dyn Unit,
    reference: Option<&mut Box<dyn Unit>>,
    refs: &CastingReferences,
    size: (f64, f64),
    tracks: &[Track],
    time: f64,
) -> anyhow::Result<Vec<PathBuf>> {
    let with = sample_casting(casting, refs, size, porosity)?;
    let mut files = vec![write_map(
        &out_dir.join("porosity_final.png"),
        &with,
        &with.values,
        FieldMapStyle {
            title: "Porosity with the bifilms' pore origins",
            unit: "1",
            time: Some(time),
            tracks,
            ..Default::default()
        },
    )?];
    if let Some(reference) = reference {
        let without = sample_casting(reference.as_mut(), refs, size, porosity)?;
        let change: Vec<f64> = with
            .values
            .iter()
            .zip(&without.values)
            .map(|(a, b)| a - b)
            .collect();
        files.push(write_map(
            &out_dir.join("porosity_feedback.png"),
            &with,
            &change,
            FieldMapStyle {
                title: "Porosity change by the feedback (with - without)",
                unit: "1",
                time: Some(time),
                tracks,
                ..Default::default()
            },
        )?);
    }
    Ok(files)
}
