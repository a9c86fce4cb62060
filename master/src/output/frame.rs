//! The fluid–solid picture of the bifilm model, like the thesis's figures (ch. III):
//! the Eulerian fluid mesh in light grey, velocity arrows at its nodes, the solid's
//! particles and the Gauss points of its background integration cells, in the
//! current configuration.

use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::png::{
    draw_color_bar, draw_err, ensure_font_registered, finite_range, normalize, number_label,
    viridis, PngError, FAMILY,
};

/// What one frame shows (SI units; the picture is in mm).
#[derive(Debug, Clone, Copy)]
pub struct FsiFrame<'a> {
    /// Fluid node lines along x (m), increasing.
    pub xs: &'a [f64],
    /// Fluid node lines along y (m), increasing.
    pub ys: &'a [f64],
    /// Nodal fluid velocities (m/s), interleaved `[vx0, vy0, ...]`, node `i + nx' j`.
    pub velocity: &'a [f64],
    /// Solid particles (m).
    pub particles: &'a [[f64; 2]],
    /// Gauss points of the solid's background cells (m).
    pub gauss_points: &'a [[f64; 2]],
    /// Nodal temperatures (K), node `i + nx' j`, drawn as the background colour with
    /// its colour bar (`None`: isothermal, a white background).
    pub temperature: Option<&'a [f64]>,
    /// Simulated time (s).
    pub time: f64,
    /// Title before the time.
    pub title: &'a str,
}

/// Pixels of the longer side of the plotting area.
const MAP_SIZE: u32 = 800;
/// Arrows drawn along the longer side at most (nodes are sub-sampled beyond).
const ARROWS_LONG: usize = 41;

/// The chart the frame draws on: x and y in mm.
type MmChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Draws `frame` to `path`; returns the picture size.
pub fn write_fsi_frame(path: &Path, frame: &FsiFrame) -> Result<(u32, u32), PngError> {
    ensure_font_registered()?;
    let (nxn, nyn) = (frame.xs.len(), frame.ys.len());
    if nxn < 2 || nyn < 2 || frame.velocity.len() != 2 * nxn * nyn {
        return Err(PngError::NoData {
            path: path.to_path_buf(),
            reason: format!(
                "{} velocity values for a {nxn} × {nyn} node mesh",
                frame.velocity.len()
            ),
        });
    }
    let e = draw_err(path);
    let [x0, x1, y0, y1] = extent_mm(frame);
    let (map_w, map_h) = map_size(x1 - x0, y1 - y0);
    let vmax = max_speed(frame);
    if let Some(t) = frame.temperature {
        if t.len() != nxn * nyn {
            return Err(PngError::NoData {
                path: path.to_path_buf(),
                reason: format!("{} temperatures for a {nxn} × {nyn} node mesh", t.len()),
            });
        }
    }
    let t_range = frame.temperature.and_then(finite_range);
    let title = format!(
        "{} at t = {} s, max |v| = {} m/s",
        frame.title,
        number_label(frame.time),
        number_label(vmax)
    );
    // Chart area: the map plus label areas and margins, so that 1 mm is the same
    // number of pixels along x and y (the solid's shape is not distorted).
    const MARGIN: u32 = 12;
    const X_LABELS: u32 = 40;
    const Y_LABELS: u32 = 55;
    const TITLE: u32 = 40;
    const BAR: u32 = 140;
    let chart_w = map_w + Y_LABELS + 2 * MARGIN;
    let chart_h = map_h + X_LABELS + 2 * MARGIN;
    let bar_w = if t_range.is_some() { BAR } else { 0 };
    let width = (chart_w + bar_w).max(11 * title.chars().count() as u32 + 30);
    let height = TITLE + chart_h;
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    let (top, rest) = root.split_vertically(TITLE);
    top.draw(&Text::new(
        title.clone(),
        (15, 10),
        TextStyle::from((FAMILY, 20).into_font()).color(&BLACK),
    ))
    .map_err(&e)?;
    let (body, bar_area) = rest.split_horizontally(chart_w);
    let mut chart = ChartBuilder::on(&body)
        .margin(MARGIN)
        .x_label_area_size(X_LABELS)
        .y_label_area_size(Y_LABELS)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(&e)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x (mm)")
        .y_desc("y (mm)")
        .x_labels(5)
        .y_labels(9)
        .label_style((FAMILY, 13))
        .axis_desc_style((FAMILY, 15))
        .draw()
        .map_err(&e)?;
    if let (Some(t), Some((lo, hi))) = (frame.temperature, t_range) {
        draw_temperature(&mut chart, frame, t, (lo, hi), path)?;
        let rows = chart.plotting_area().get_pixel_range().1;
        draw_color_bar(&bar_area, rows, lo, hi, "T (K)", path)?;
    }
    if t_range.is_none() {
        // Over a temperature map the element colours show the mesh already.
        draw_fluid_mesh(&mut chart, frame, path)?;
    }
    draw_velocity_arrows(&mut chart, frame, vmax, path)?;
    draw_solid_and_legend(&mut chart, frame, path)?;
    root.present().map_err(&e)?;
    Ok((width, height))
}

/// mm per m: the picture's unit.
const MM: f64 = 1e3;

/// The fluid domain's first and last node lines in mm: `[x0, x1, y0, y1]`.
fn extent_mm(frame: &FsiFrame) -> [f64; 4] {
    let (nxn, nyn) = (frame.xs.len(), frame.ys.len());
    [
        frame.xs[0] * MM,
        frame.xs[nxn - 1] * MM,
        frame.ys[0] * MM,
        frame.ys[nyn - 1] * MM,
    ]
}

/// Pixels of the map for a domain of `lx` × `ly` (any unit): the longer side
/// [`MAP_SIZE`], the shorter in proportion but at least 80.
fn map_size(lx: f64, ly: f64) -> (u32, u32) {
    if lx >= ly {
        (
            MAP_SIZE,
            ((MAP_SIZE as f64 * ly / lx).round() as u32).max(80),
        )
    } else {
        (
            ((MAP_SIZE as f64 * lx / ly).round() as u32).max(80),
            MAP_SIZE,
        )
    }
}

/// The largest nodal speed |v| (m/s).
fn max_speed(frame: &FsiFrame) -> f64 {
    let nodes = frame.xs.len() * frame.ys.len();
    let speed = |k: usize| frame.velocity[2 * k].hypot(frame.velocity[2 * k + 1]);
    (0..nodes).map(speed).fold(0.0, f64::max)
}

/// The temperature as each element's mean on the viridis scale over `[lo, hi]` (K).
fn draw_temperature<'a, DB: DrawingBackend + 'a>(
    chart: &mut MmChart<'a, DB>,
    frame: &FsiFrame,
    t: &[f64],
    (lo, hi): (f64, f64),
    path: &Path,
) -> Result<(), PngError> {
    let e = draw_err(path);
    let nxn = frame.xs.len();
    let mut cells = Vec::with_capacity((nxn - 1) * (frame.ys.len() - 1));
    for j in 0..frame.ys.len() - 1 {
        for i in 0..nxn - 1 {
            let k = i + nxn * j;
            let mean = 0.25 * (t[k] + t[k + 1] + t[k + nxn] + t[k + nxn + 1]);
            let colour = viridis(normalize(mean, lo, hi)).mix(0.55).filled();
            cells.push(Rectangle::new(
                [
                    (frame.xs[i] * MM, frame.ys[j] * MM),
                    (frame.xs[i + 1] * MM, frame.ys[j + 1] * MM),
                ],
                colour,
            ));
        }
    }
    chart.draw_series(cells).map_err(&e)?;
    Ok(())
}

/// The fluid mesh in light grey.
fn draw_fluid_mesh<'a, DB: DrawingBackend + 'a>(
    chart: &mut MmChart<'a, DB>,
    frame: &FsiFrame,
    path: &Path,
) -> Result<(), PngError> {
    let e = draw_err(path);
    let [x0, x1, y0, y1] = extent_mm(frame);
    let grey = RGBColor(215, 215, 215);
    for &x in frame.xs {
        chart
            .draw_series(std::iter::once(PathElement::new(
                [(x * MM, y0), (x * MM, y1)],
                grey,
            )))
            .map_err(&e)?;
    }
    for &y in frame.ys {
        chart
            .draw_series(std::iter::once(PathElement::new(
                [(x0, y * MM), (x1, y * MM)],
                grey,
            )))
            .map_err(&e)?;
    }
    Ok(())
}

/// Velocity arrows at the nodes, sub-sampled to at most [`ARROWS_LONG`] along the
/// longer side: the fastest node's arrow spans two sampled node spacings.
fn draw_velocity_arrows<'a, DB: DrawingBackend + 'a>(
    chart: &mut MmChart<'a, DB>,
    frame: &FsiFrame,
    vmax: f64,
    path: &Path,
) -> Result<(), PngError> {
    let e = draw_err(path);
    let (nxn, nyn) = (frame.xs.len(), frame.ys.len());
    let [x0, x1, y0, y1] = extent_mm(frame);
    let (lx, ly) = (x1 - x0, y1 - y0);
    let stride = nxn.max(nyn).div_ceil(ARROWS_LONG).max(1);
    let spacing = (lx / (nxn - 1) as f64).min(ly / (nyn - 1) as f64) * stride as f64;
    let scale = if vmax > 0.0 {
        2.0 * spacing / vmax
    } else {
        0.0
    };
    for j in (0..nyn).step_by(stride) {
        for i in (0..nxn).step_by(stride) {
            let k = i + nxn * j;
            let (vx, vy) = (frame.velocity[2 * k], frame.velocity[2 * k + 1]);
            let len = vx.hypot(vy) * scale;
            if len.is_nan() || len <= 1e-3 * spacing {
                continue;
            }
            let (px, py) = (frame.xs[i] * MM, frame.ys[j] * MM);
            let (ex, ey) = (px + vx * scale, py + vy * scale);
            // Head: two strokes at ±25° back from the tip, 30 % of the length.
            let (ux, uy) = (vx * scale / len, vy * scale / len);
            let head = 0.3 * len;
            let (c, s) = (25f64.to_radians().cos(), 25f64.to_radians().sin());
            let left = (ex - head * (c * ux - s * uy), ey - head * (s * ux + c * uy));
            let right = (
                ex - head * (c * ux + s * uy),
                ey - head * (-s * ux + c * uy),
            );
            chart
                .draw_series([
                    PathElement::new([(px, py), (ex, ey)], ARROW),
                    PathElement::new([left, (ex, ey), right], ARROW),
                ])
                .map_err(&e)?;
        }
    }
    Ok(())
}

/// Colour of the velocity arrows.
const ARROW: RGBColor = RGBColor(30, 60, 160);

/// The particles, then the Gauss points of the background cells over them, and the
/// legend of the three.
fn draw_solid_and_legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut MmChart<'a, DB>,
    frame: &FsiFrame,
    path: &Path,
) -> Result<(), PngError> {
    let e = draw_err(path);
    let [x0, _, y0, _] = extent_mm(frame);
    chart
        .draw_series(
            frame
                .particles
                .iter()
                .map(|p| Circle::new((p[0] * MM, p[1] * MM), 3, RED.filled())),
        )
        .map_err(&e)?
        .label("solid particles")
        .legend(|(x, y)| Circle::new((x, y), 3, RED.filled()));
    let cells = RGBColor(60, 170, 80);
    chart
        .draw_series(
            frame
                .gauss_points
                .iter()
                .map(|p| Circle::new((p[0] * MM, p[1] * MM), 1, cells.filled())),
        )
        .map_err(&e)?
        .label("Gauss points of the background cells")
        .legend(move |(x, y)| Circle::new((x, y), 2, cells.filled()));
    chart
        .draw_series(std::iter::once(PathElement::new(
            [(x0, y0), (x0, y0)],
            ARROW,
        )))
        .map_err(&e)?
        .label("fluid velocity")
        .legend(move |(x, y)| PathElement::new([(x - 8, y), (x + 8, y)], ARROW));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FAMILY, 13))
        .draw()
        .map_err(&e)?;
    Ok(())
}
