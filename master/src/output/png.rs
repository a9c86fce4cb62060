//! Pictures a person looks at first: a field map (one cell array in colour, with a
//! colour bar, its min/max, a title and the time), probe curves (lines over time
//! with axes, labels and a legend) and log–log scatter panels (a dot per cell with a
//! power-law fit line).
//!
//! Drawn with plotters' bitmap backend. Text uses a TrueType font embedded at build
//! time (`build.rs`: DejaVu Sans from Debian's fonts-dejavu-core), so no font lookup
//! or system library is needed at run time.

use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::{ReverseCoordTranslate, Shift};
use plotters::prelude::*;

use super::field::{FieldError, StructuredField};

/// The embedded font (see build.rs for where it comes from).
static FONT: &[u8] = include_bytes!(env!("CASTFMU_FONT_PATH"));
pub(crate) const FAMILY: &str = "sans-serif";

#[derive(Debug, thiserror::Error)]
pub enum PngError {
    #[error("cannot draw `{path}`: {message}")]
    Draw { path: PathBuf, message: String },
    #[error("invalid field for `{path}`")]
    Field {
        path: PathBuf,
        #[source]
        source: FieldError,
    },
    #[error("nothing to plot in `{path}`: {reason}")]
    NoData { path: PathBuf, reason: String },
    #[error("the embedded font could not be loaded (rebuild with CASTFMU_FONT pointing at a valid .ttf)")]
    Font,
}

/// Registers the embedded font with plotters once per process.
fn ensure_font() -> Result<(), PngError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED
        .get_or_init(|| plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err(PngError::Font)
    }
}

/// Registers the embedded font (for the other picture writers of this module tree).
pub(crate) fn ensure_font_registered() -> Result<(), PngError> {
    ensure_font()
}

/// Maps a drawing error of the picture at `path` to [`PngError::Draw`].
pub(super) fn draw_err<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> PngError + '_ {
    move |e| PngError::Draw {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// Matplotlib's viridis (perceptually uniform, readable in grey and by colour-blind
/// readers), as 8 stops interpolated linearly; `t` in [0, 1].
pub fn viridis(t: f64) -> RGBColor {
    const STOPS: [(u8, u8, u8); 8] = [
        (68, 1, 84),
        (70, 50, 127),
        (54, 92, 141),
        (39, 127, 143),
        (31, 162, 136),
        (74, 194, 110),
        (160, 219, 57),
        (254, 232, 37),
    ];
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let s = t * (STOPS.len() - 1) as f64;
    let k = (s.floor() as usize).min(STOPS.len() - 2);
    let f = s - k as f64;
    let lerp = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    RGBColor(lerp(a.0, b.0), lerp(a.1, b.1), lerp(a.2, b.2))
}

/// A short label for an axis value: plain decimals in the everyday range, exponent
/// form outside it.
pub fn number_label(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if (1e-3..1e5).contains(&a) {
        // Five significant digits, trailing zeros dropped.
        let decimals = (4 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{v:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        // Four significant digits, trailing zeros of the mantissa dropped (1e-4,
        // not 1.000e-4).
        let s = format!("{v:.3e}");
        match s.split_once('e') {
            Some((mantissa, exponent)) if mantissa.contains('.') => {
                let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
                format!("{mantissa}e{exponent}")
            }
            _ => s,
        }
    }
}

/// How to draw a field map.
#[derive(Debug, Clone)]
pub struct FieldMapStyle<'a> {
    /// Title line, e.g. `"Temperature T"`.
    pub title: &'a str,
    /// Unit of the values, shown on the colour bar (e.g. `"K"`).
    pub unit: &'a str,
    /// Simulated time of the picture (s), shown after the title.
    pub time: Option<f64>,
    /// Length in pixels of the longer side of the map; the other side follows the
    /// domain's aspect ratio (never narrower than [`MIN_MAP_SIDE`]).
    pub map_size: u32,
    /// Colour range; `None` uses the data's min and max.
    pub range: Option<(f64, f64)>,
    /// Vectors drawn as arrows over the colours (the liquid velocity over the liquid
    /// fraction), one per cell in cell order; scaled so the longest spans one
    /// sampling interval.
    pub arrows: Option<&'a [[f64; 2]]>,
    /// Paths drawn over the colours (bodies carried through the field), each ending
    /// in a labelled dot.
    pub tracks: &'a [Track<'a>],
}

/// A labelled path on a field map: points (m) in order, the last one marked.
#[derive(Debug, Clone)]
pub struct Track<'a> {
    pub label: &'a str,
    pub points: &'a [[f64; 2]],
}

impl Default for FieldMapStyle<'_> {
    fn default() -> Self {
        Self {
            title: "",
            unit: "",
            time: None,
            map_size: 700,
            range: None,
            arrows: None,
            tracks: &[],
        }
    }
}

/// Narrowest side of a map, in pixels: a 26 × 300 mm plate stays visible.
pub const MIN_MAP_SIDE: u32 = 80;

const TITLE_H: u32 = 60;
const X_LABEL_H: u32 = 50;
const Y_LABEL_W: u32 = 80;
const BAR_W: u32 = 150;
const PAD: u32 = 15;

/// Draws cell array `array` of `field` to a PNG at `path`, cells at their true
/// positions (graded meshes stay graded), axes in mm. Returns the picture size.
pub fn write_field_map(
    path: &Path,
    field: &StructuredField,
    array: &str,
    style: &FieldMapStyle,
) -> Result<(u32, u32), PngError> {
    ensure_font()?;
    let field_err = |source| PngError::Field {
        path: path.to_path_buf(),
        source,
    };
    field.validate().map_err(field_err)?;
    let values = field.array(array).map_err(field_err)?;
    let (lo, hi) = match style.range {
        Some(r) => r,
        None => finite_range(values).ok_or_else(|| PngError::NoData {
            path: path.to_path_buf(),
            reason: format!("cell array `{array}` has no finite value"),
        })?,
    };
    let (x0, x1) = (field.x_edges[0], field.x_edges[field.nx()]);
    let (y0, y1) = (field.y_edges[0], field.y_edges[field.ny()]);
    let (map_w, map_h) = map_pixels(x1 - x0, y1 - y0, style.map_size);
    let title = match style.time {
        Some(t) => format!("{} at t = {} s", style.title, number_label(t)),
        None => style.title.to_string(),
    };
    // Wide enough for the title (about 12 px per character at 22 px).
    let title_w = 12 * title.chars().count() as u32 + 2 * PAD;
    let width = (Y_LABEL_W + map_w + BAR_W + 2 * PAD).max(title_w);
    let height = TITLE_H + map_h + X_LABEL_H + PAD;

    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    let e = draw_err(path);
    root.fill(&WHITE).map_err(&e)?;
    let body = root.titled(&title, (FAMILY, 22)).map_err(&e)?;
    let (main, bar) = body.split_horizontally(Y_LABEL_W + map_w + PAD);
    let mm = 1e3;
    let mut chart = ChartBuilder::on(&main)
        .margin_left(PAD)
        .margin_top(TITLE_H - 30)
        .margin_bottom(PAD)
        .x_label_area_size(X_LABEL_H - PAD)
        .y_label_area_size(Y_LABEL_W - PAD)
        .build_cartesian_2d(x0 * mm..x1 * mm, y0 * mm..y1 * mm)
        .map_err(&e)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x (mm)")
        .y_desc("y (mm)")
        .x_labels(3)
        .y_labels(8)
        .label_style((FAMILY, 14))
        .axis_desc_style((FAMILY, 16))
        .draw()
        .map_err(&e)?;
    // Paint every pixel of the plotting area with the colour of the cell under it.
    let area = chart.plotting_area();
    let (px, py) = area.get_pixel_range();
    let coord = chart.as_coord_spec();
    for y in py.clone() {
        for x in px.clone() {
            let Some((cx, cy)) = coord.reverse_translate((x, y)) else {
                continue;
            };
            let Some((i, j)) = field.cell_at(cx / mm, cy / mm) else {
                continue;
            };
            let v = values[i + field.nx() * j];
            let color = if v.is_finite() {
                viridis(normalize(v, lo, hi))
            } else {
                RGBColor(255, 0, 255) // NaN/inf stands out in magenta
            };
            root.draw_pixel((x, y), &color).map_err(&e)?;
        }
    }
    if let Some(vectors) = style.arrows {
        draw_arrows(&mut chart, field, vectors, path)?;
    }
    draw_tracks(&mut chart, style.tracks, path)?;
    let py_range = py.clone();
    draw_color_bar(&bar, py_range, lo, hi, style.unit, path)?;
    root.present().map_err(&e)?;
    Ok((width, height))
}

/// Tracks as red paths (white-edged so they show on any colour) ending in a dot with
/// the track's label beside it.
fn draw_tracks<DB: DrawingBackend>(
    chart: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    tracks: &[Track],
    path: &Path,
) -> Result<(), PngError> {
    let e = draw_err(path);
    let mm = 1e3;
    let red = RGBColor(220, 30, 30);
    for track in tracks {
        let points: Vec<(f64, f64)> = track
            .points
            .iter()
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .map(|p| (p[0] * mm, p[1] * mm))
            .collect();
        let Some(&last) = points.last() else {
            continue;
        };
        chart
            .draw_series(LineSeries::new(points.clone(), WHITE.stroke_width(4)))
            .map_err(&e)?;
        chart
            .draw_series(LineSeries::new(points, red.stroke_width(2)))
            .map_err(&e)?;
        chart
            .draw_series(std::iter::once(Circle::new(last, 5, red.filled())))
            .map_err(&e)?;
        chart
            .draw_series(std::iter::once(Text::new(
                track.label.to_string(),
                // Beside the dot, not on it.
                (last.0 + 1.5, last.1),
                (FAMILY, 14).into_font().color(&BLACK),
            )))
            .map_err(&e)?;
    }
    Ok(())
}

/// Arrows drawn along the shorter side of a map at most (cells sub-sampled beyond).
const ARROWS_SHORT: usize = 12;

/// Cell-centred vectors as arrows (white shaft, black head) on a map in mm, sampled
/// on a regular stride of cells; the longest sampled arrow is one stride long.
fn draw_arrows<DB: DrawingBackend>(
    chart: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    field: &StructuredField,
    vectors: &[[f64; 2]],
    path: &Path,
) -> Result<(), PngError> {
    let e = draw_err(path);
    let (nx, ny) = (field.nx(), field.ny());
    if vectors.len() != nx * ny {
        return Err(PngError::NoData {
            path: path.to_path_buf(),
            reason: format!("{} arrows for {} cells", vectors.len(), nx * ny),
        });
    }
    let (lx, ly) = (
        field.x_edges[nx] - field.x_edges[0],
        field.y_edges[ny] - field.y_edges[0],
    );
    // A square sampling spacing: ARROWS_SHORT samples along the shorter side.
    let spacing = lx.min(ly) / ARROWS_SHORT as f64;
    let centre = |e: &[f64], k: usize| 0.5 * (e[k] + e[k + 1]);
    let mut samples = Vec::new();
    let mut y = field.y_edges[0] + 0.5 * spacing;
    while y < field.y_edges[ny] {
        let mut x = field.x_edges[0] + 0.5 * spacing;
        while x < field.x_edges[nx] {
            if let Some((i, j)) = field.cell_at(x, y) {
                samples.push((
                    centre(field.x_edges, i),
                    centre(field.y_edges, j),
                    vectors[i + nx * j],
                ));
            }
            x += spacing;
        }
        y += spacing;
    }
    let vmax = samples
        .iter()
        .map(|s| s.2[0].hypot(s.2[1]))
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    if vmax <= 0.0 {
        return Ok(());
    }
    let mm = 1e3;
    let scale = 0.9 * spacing / vmax;
    for (x, y, v) in samples {
        if !(v[0].is_finite() && v[1].is_finite()) {
            continue;
        }
        let (x1, y1) = (x + scale * v[0], y + scale * v[1]);
        let shaft = [(x * mm, y * mm), (x1 * mm, y1 * mm)];
        chart
            .draw_series(std::iter::once(PathElement::new(
                shaft,
                WHITE.stroke_width(2),
            )))
            .map_err(&e)?;
        // Head: two short strokes at ±25° back from the tip, a third of the length.
        let (dx, dy) = (x1 - x, y1 - y);
        let len = dx.hypot(dy);
        if len > 0.0 {
            for a in [0.44f64, -0.44] {
                let (c, s) = (a.cos(), a.sin());
                let (hx, hy) = (-(dx * c - dy * s) / 3.0, -(dx * s + dy * c) / 3.0);
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        [(x1 * mm, y1 * mm), ((x1 + hx) * mm, (y1 + hy) * mm)],
                        BLACK.stroke_width(2),
                    )))
                    .map_err(&e)?;
            }
        }
    }
    Ok(())
}

/// Map size in pixels keeping the aspect ratio of a `lx × ly` domain.
fn map_pixels(lx: f64, ly: f64, longer: u32) -> (u32, u32) {
    let longer = longer.max(MIN_MAP_SIDE);
    let (w, h) = if lx >= ly {
        (longer as f64, longer as f64 * ly / lx)
    } else {
        (longer as f64 * lx / ly, longer as f64)
    };
    (
        (w.round() as u32).max(MIN_MAP_SIDE),
        (h.round() as u32).max(MIN_MAP_SIDE),
    )
}

pub(crate) fn finite_range(values: &[f64]) -> Option<(f64, f64)> {
    let mut it = values.iter().copied().filter(|v| v.is_finite());
    let first = it.next()?;
    Some(it.fold((first, first), |(a, b), v| (a.min(v), b.max(v))))
}

pub(crate) fn normalize(v: f64, lo: f64, hi: f64) -> f64 {
    if hi > lo {
        (v - lo) / (hi - lo)
    } else {
        0.5
    }
}

/// The inner ticks of a colour bar over `[lo, hi]`: round values, multiples of a
/// step of 1, 2, 2.5 or 5 × 10^k, the finest that gives at most six, none within
/// 8 % of the range from an end (where the min and max labels are).
fn color_bar_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let range = hi - lo;
    if !(range.is_finite() && range > 0.0) {
        return Vec::new();
    }
    let margin = 0.08 * range;
    let count = |step: f64| {
        let first = ((lo + margin) / step).ceil() as i64;
        let last = ((hi - margin) / step).floor() as i64;
        (first, last)
    };
    // The finest round step that gives at most six ticks.
    let decade = 10f64.powf(range.log10().floor() - 1.0);
    let step = [1.0, 2.0, 2.5, 5.0, 10.0, 20.0, 25.0, 50.0, 100.0]
        .iter()
        .map(|m| m * decade)
        .find(|&s| {
            let (first, last) = count(s);
            last - first < 6
        })
        .unwrap_or(100.0 * decade);
    let (first, last) = count(step);
    // A multiple of the step, snapped to it (k · step in floats is not always
    // the round value: 3 · 0.1 = 0.30000000000000004).
    let scale = 10f64.powi((2.0 - step.log10().floor()).max(0.0) as i32);
    (first..=last)
        .map(|k| (k as f64 * step * scale).round() / scale)
        .collect()
}

/// A vertical colour bar spanning backend rows `rows`, with the min/max values
/// written at its ends, round values between them and the unit.
pub(crate) fn draw_color_bar(
    area: &DrawingArea<BitMapBackend, Shift>,
    rows: Range<i32>,
    lo: f64,
    hi: f64,
    unit: &str,
    path: &Path,
) -> Result<(), PngError> {
    let e = draw_err(path);
    let (_, ay) = area.get_base_pixel();
    let bar_x = 10;
    let bar_w = 22;
    let (top, bottom) = (rows.start - ay, rows.end - ay);
    let span = (bottom - top).max(1) as f64;
    for y in top..bottom {
        let t = 1.0 - (y - top) as f64 / span;
        area.draw(&Rectangle::new(
            [(bar_x, y), (bar_x + bar_w, y + 1)],
            viridis(t).filled(),
        ))
        .map_err(&e)?;
    }
    area.draw(&Rectangle::new(
        [(bar_x, top), (bar_x + bar_w, bottom)],
        BLACK.stroke_width(1),
    ))
    .map_err(&e)?;
    let text = TextStyle::from((FAMILY, 14).into_font()).color(&BLACK);
    let ends = [
        (lo, format!("min {}", number_label(lo))),
        (hi, format!("max {}", number_label(hi))),
    ];
    let inner = color_bar_ticks(lo, hi)
        .into_iter()
        .map(|v| (v, number_label(v)));
    for (v, label) in ends.into_iter().chain(inner) {
        let f = normalize(v, lo, hi);
        let y = bottom - (f * span) as i32;
        area.draw(&PathElement::new(
            [(bar_x + bar_w, y), (bar_x + bar_w + 5, y)],
            BLACK,
        ))
        .map_err(&e)?;
        area.draw(&Text::new(label, (bar_x + bar_w + 8, y - 7), text.clone()))
            .map_err(&e)?;
    }
    if !unit.is_empty() {
        area.draw(&Text::new(
            unit.to_string(),
            (bar_x, top - 24),
            TextStyle::from((FAMILY, 16).into_font()).color(&BLACK),
        ))
        .map_err(&e)?;
    }
    Ok(())
}

/// One line of a curve plot.
#[derive(Debug, Clone, Copy)]
pub struct Curve<'a> {
    pub label: &'a str,
    /// One value per entry of the plot's x values; non-finite values break the line.
    pub y: &'a [f64],
}

/// How to draw a curve plot.
#[derive(Debug, Clone)]
pub struct CurveStyle<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub width: u32,
    pub height: u32,
}

impl Default for CurveStyle<'_> {
    fn default() -> Self {
        Self {
            title: "",
            x_label: "time (s)",
            y_label: "",
            width: 900,
            height: 600,
        }
    }
}

/// Line colours: Tableau 10, distinguishable and print-safe.
const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// Draws `curves` over `x` (e.g. probe temperatures over time) to a PNG at `path`.
pub fn write_curves(
    path: &Path,
    x: &[f64],
    curves: &[Curve],
    style: &CurveStyle,
) -> Result<(), PngError> {
    ensure_font()?;
    let no_data = |reason: String| PngError::NoData {
        path: path.to_path_buf(),
        reason,
    };
    if curves.is_empty() {
        return Err(no_data("no curve given".into()));
    }
    for c in curves {
        if c.y.len() != x.len() {
            return Err(no_data(format!(
                "curve `{}` has {} values for {} x values",
                c.label,
                c.y.len(),
                x.len()
            )));
        }
    }
    let (x0, x1) = finite_range(x).ok_or_else(|| no_data("no finite x value".into()))?;
    let all_y: Vec<f64> = curves.iter().flat_map(|c| c.y.iter().copied()).collect();
    let (y0, y1) = finite_range(&all_y).ok_or_else(|| no_data("no finite y value".into()))?;
    let (x0, x1) = widen(x0, x1);
    let pad = 0.05 * (y1 - y0);
    let (y0, y1) = widen(y0 - pad, y1 + pad);

    let e = draw_err(path);
    let root = BitMapBackend::new(path, (style.width, style.height)).into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(style.title, (FAMILY, 22))
        .margin(PAD)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(&e)?;
    chart
        .configure_mesh()
        .x_desc(style.x_label)
        .y_desc(style.y_label)
        .x_label_formatter(&|v| number_label(*v))
        .y_label_formatter(&|v| number_label(*v))
        .label_style((FAMILY, 14))
        .axis_desc_style((FAMILY, 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(&e)?;
    for (k, c) in curves.iter().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        // Split at non-finite values so a gap shows as a gap, not a spike.
        let mut first = true;
        for segment in x
            .iter()
            .zip(c.y)
            .map(|(&a, &b)| (a, b))
            .collect::<Vec<_>>()
            .split(|(a, b)| !a.is_finite() || !b.is_finite())
            .filter(|s| !s.is_empty())
        {
            let series = chart
                .draw_series(LineSeries::new(
                    segment.iter().copied(),
                    color.stroke_width(2),
                ))
                .map_err(&e)?;
            if first {
                series.label(c.label).legend(move |(lx, ly)| {
                    PathElement::new([(lx, ly), (lx + 20, ly)], color.stroke_width(2))
                });
                first = false;
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FAMILY, 14))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(&e)?;
    root.present().map_err(&e)?;
    Ok(())
}

/// A power law `y = prefactor · x^exponent`, a straight line on log axes.
#[derive(Debug, Clone, PartialEq)]
pub struct PowerLaw {
    /// What the line is, shown in the panel's caption (e.g. "least squares, slope
    /// -0.17").
    pub label: String,
    pub prefactor: f64,
    pub exponent: f64,
}

/// One panel of a log–log scatter plot: a dot per (x, y) pair, optionally a power
/// law drawn across the dots' x range.
#[derive(Debug, Clone)]
pub struct ScatterPanel<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    /// Pairs with x ≤ 0, y ≤ 0 or non-finite values cannot sit on log axes and are
    /// left out.
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub line: Option<PowerLaw>,
}

/// Height of the common title above the panels of [`write_log_scatter`] (pixels).
const SCATTER_TITLE_H: u32 = 40;

/// Draws `panels` side by side, each `panel_size` pixels, under `title`, with
/// logarithmic axes. Returns the picture size. A panel with no drawable pair is an
/// error naming it.
pub fn write_log_scatter(
    path: &Path,
    title: &str,
    panels: &[ScatterPanel],
    panel_size: (u32, u32),
) -> Result<(u32, u32), PngError> {
    ensure_font()?;
    let no_data = |reason: String| PngError::NoData {
        path: path.to_path_buf(),
        reason,
    };
    if panels.is_empty() {
        return Err(no_data("no panel given".into()));
    }
    let mut points = Vec::with_capacity(panels.len());
    for p in panels {
        if p.x.len() != p.y.len() {
            return Err(no_data(format!(
                "panel `{}` has {} x and {} y values",
                p.title,
                p.x.len(),
                p.y.len()
            )));
        }
        let pts = log_points(p.x, p.y);
        if pts.is_empty() {
            return Err(no_data(format!(
                "panel `{}` has no pair with x > 0 and y > 0",
                p.title
            )));
        }
        points.push(pts);
    }
    let size = (
        panel_size.0 * panels.len() as u32,
        panel_size.1 + SCATTER_TITLE_H,
    );
    let e = draw_err(path);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    let body = root.titled(title, (FAMILY, 22)).map_err(&e)?;
    let areas = body.split_evenly((1, panels.len()));
    for ((panel, pts), area) in panels.iter().zip(&points).zip(&areas) {
        let xs: Vec<f64> = pts.iter().map(|p| p.0).collect();
        let ys: Vec<f64> = pts.iter().map(|p| p.1).collect();
        // Both ranges: nonempty by the check above, so finite_range is Some.
        let (x0, x1) = log_widen(finite_range(&xs).unwrap_or((1.0, 1.0)));
        let (y0, y1) = log_widen(finite_range(&ys).unwrap_or((1.0, 1.0)));
        // The caption carries what a legend would (a box would hide dots): the
        // count of dots and the line's label.
        let caption = match &panel.line {
            Some(law) => format!("{} ({} cells; {})", panel.title, pts.len(), law.label),
            None => format!("{} ({} cells)", panel.title, pts.len()),
        };
        let mut chart = ChartBuilder::on(area)
            .caption(caption, (FAMILY, 17))
            .margin(PAD)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
            .map_err(&e)?;
        chart
            .configure_mesh()
            .x_desc(panel.x_label)
            .y_desc(panel.y_label)
            // Ask for many ticks (plotters then marks 1..9 per decade on a narrow
            // range) and label only 1, 2 and 5 of each decade.
            .x_labels(20)
            .y_labels(20)
            .x_label_formatter(&|v| log_tick_label(*v))
            .y_label_formatter(&|v| log_tick_label(*v))
            .label_style((FAMILY, 14))
            .axis_desc_style((FAMILY, 16))
            .light_line_style(RGBColor(245, 245, 245))
            .draw()
            .map_err(&e)?;
        let dots = PALETTE[4];
        chart
            .draw_series(pts.iter().map(|&p| Circle::new(p, 2, dots.filled())))
            .map_err(&e)?;
        if let Some(law) = &panel.line {
            let (a, b) = (law.prefactor, law.exponent);
            let (lo, hi) = finite_range(&xs).unwrap_or((x0, x1));
            // A straight line on log axes: its ends suffice, sampled for clipping.
            let line: Vec<(f64, f64)> = (0..=32)
                .map(|k| lo * (hi / lo).powf(k as f64 / 32.0))
                .map(|x| (x, a * x.powf(b)))
                .filter(|&(_, y)| y.is_finite() && y > 0.0)
                .collect();
            chart
                .draw_series(LineSeries::new(line, BLACK.stroke_width(2)))
                .map_err(&e)?;
        }
    }
    root.present().map_err(&e)?;
    Ok(size)
}

/// The label of a log-axis tick: 1, 2 and 5 times a power of ten labelled, the
/// other ticks left blank (a readable axis over a fraction of a decade or many).
fn log_tick_label(v: f64) -> String {
    if !(v.is_finite() && v > 0.0) {
        return String::new();
    }
    let mantissa = v / 10f64.powf(v.log10().floor());
    if [1.0, 2.0, 5.0, 10.0]
        .iter()
        .any(|m| (mantissa - m).abs() < 1e-6 * m)
    {
        number_label(v)
    } else {
        String::new()
    }
}

/// The pairs of `x`, `y` that log axes can show (both finite and positive).
fn log_points(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter()
        .zip(y)
        .map(|(&a, &b)| (a, b))
        .filter(|&(a, b)| a.is_finite() && b.is_finite() && a > 0.0 && b > 0.0)
        .collect()
}

/// A log-axis range around positive `(lo, hi)`: 10 % of a decade either side, a
/// decade around a single value; a range holding fewer than two powers of ten is
/// widened to the enclosing decades (plotters puts key points only at powers of
/// ten on such a narrow log range: the axis would show one label or none), the
/// lower one a hair below its power of ten: plotters starts its key points at
/// `10^ceil(ln lo / ln 10)`, and `ln 0.1 / ln 10` rounds to just above −1, which
/// would drop the whole lower decade (0.1, 0.2 … 0.9) from the axis.
fn log_widen((lo, hi): (f64, f64)) -> (f64, f64) {
    let (lo, hi) = if hi > lo {
        let pad = (hi / lo).powf(0.05).max(1.05);
        (lo / pad, hi * pad)
    } else {
        (lo / 10f64.sqrt(), hi * 10f64.sqrt())
    };
    let (d0, d1) = (lo.log10().ceil(), hi.log10().floor());
    if d1 - d0 < 1.0 {
        (
            10f64.powf(lo.log10().floor()) * (1.0 - 1e-9),
            10f64.powf(hi.log10().ceil()),
        )
    } else {
        (lo, hi)
    }
}

/// A range a chart can draw: a single value gets a width.
fn widen(lo: f64, hi: f64) -> (f64, f64) {
    if hi > lo {
        (lo, hi)
    } else {
        let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.01 };
        (lo - d, hi + d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::coord::ranged1d::Ranged;

    /// The labelled ticks plotters gives a log axis over `range` (it repeats the
    /// top of a decade as the last light point and the next bold one: one label).
    fn log_axis_labels(range: (f64, f64)) -> Vec<String> {
        let (lo, hi) = log_widen(range);
        let axis: LogCoord<f64> = (lo..hi).log_scale().into();
        let mut labels: Vec<String> = axis
            .key_points(20)
            .into_iter()
            .map(log_tick_label)
            .filter(|l| !l.is_empty())
            .collect();
        labels.dedup();
        labels
    }

    #[test]
    fn a_log_axis_within_one_decade_labels_that_decade() {
        // A porosity (%) within one decade: the axis showed only "1" before the
        // lower decade was kept (ln 0.1 / ln 10 > −1 in floats).
        assert_eq!(log_axis_labels((0.15, 0.3)), ["0.1", "0.2", "0.5", "1"]);
        assert_eq!(log_axis_labels((26.0, 30.0)), ["10", "20", "50", "100"]);
        assert_eq!(
            log_axis_labels((0.002, 0.004)),
            ["0.001", "0.002", "0.005", "0.01"]
        );
    }

    fn png_size(path: &Path) -> (u32, u32) {
        let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
        let mut reader = decoder.read_info().expect("a valid PNG header");
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).expect("decodable pixels");
        (info.width, info.height)
    }

    /// A tall graded mesh like the 26 × 300 mm plate, with a temperature gradient.
    fn plate() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let nx = 13;
        let ny = 60;
        let x: Vec<f64> = (0..=nx)
            .map(|i| 0.026 * (i as f64 / nx as f64).powf(1.3))
            .collect();
        let y: Vec<f64> = (0..=ny).map(|j| 0.3 * j as f64 / ny as f64).collect();
        let mut t = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                t.push(700.0 + 200.0 * j as f64 / ny as f64 + 3.0 * i as f64);
            }
        }
        (x, y, t)
    }

    #[test]
    fn field_map_decodes_with_the_reported_size() {
        let (x, y, t) = plate();
        let arrays: [(&str, &[f64]); 1] = [("T", &t)];
        let field = StructuredField {
            x_edges: &x,
            y_edges: &y,
            cell_arrays: &arrays,
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("T.png");
        let style = FieldMapStyle {
            title: "Temperature T",
            unit: "K",
            time: Some(12.5),
            ..Default::default()
        };
        let size = write_field_map(&path, &field, "T", &style).unwrap();
        assert_eq!(png_size(&path), size);
        // Tall domain: the picture is taller than wide.
        assert!(size.1 > size.0, "{size:?}");
        if let Ok(keep) = std::env::var("CASTFMU_KEEP_PNG") {
            std::fs::copy(&path, Path::new(&keep).join("field_map.png")).unwrap();
        }
    }

    #[test]
    fn field_map_of_a_missing_array_is_an_error() {
        let (x, y, t) = plate();
        let arrays: [(&str, &[f64]); 1] = [("T", &t)];
        let field = StructuredField {
            x_edges: &x,
            y_edges: &y,
            cell_arrays: &arrays,
        };
        let dir = tempfile::tempdir().unwrap();
        let err = write_field_map(
            &dir.path().join("a.png"),
            &field,
            "fl",
            &FieldMapStyle::default(),
        )
        .unwrap_err();
        assert!(err.to_string().contains("a.png"), "{err}");
    }

    #[test]
    fn curves_decode_with_the_requested_size() {
        let time: Vec<f64> = (0..200).map(|k| k as f64 * 0.5).collect();
        let a: Vec<f64> = time.iter().map(|t| 900.0 - 2.0 * t).collect();
        let mut b: Vec<f64> = time
            .iter()
            .map(|t| 880.0 - 1.5 * t + (t * 0.3).sin())
            .collect();
        b[50] = f64::NAN; // a gap must not break drawing
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("probes.png");
        let style = CurveStyle {
            title: "Probe temperatures",
            y_label: "T (K)",
            width: 800,
            height: 500,
            ..Default::default()
        };
        write_curves(
            &path,
            &time,
            &[
                Curve {
                    label: "probe.T",
                    y: &a,
                },
                Curve {
                    label: "chill.T",
                    y: &b,
                },
            ],
            &style,
        )
        .unwrap();
        assert_eq!(png_size(&path), (800, 500));
        if let Ok(keep) = std::env::var("CASTFMU_KEEP_PNG") {
            std::fs::copy(&path, Path::new(&keep).join("curves.png")).unwrap();
        }
    }

    #[test]
    fn log_scatter_decodes_and_refuses_an_empty_panel() {
        let x: Vec<f64> = (0..50).map(|k| 0.1 * 1.1f64.powi(k)).collect();
        let y: Vec<f64> = x.iter().map(|r| 1e-3 * r.powf(-0.5)).collect();
        let mut with_bad = y.clone();
        with_bad[3] = 0.0; // no pore in that cell: left out, not an error
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("scatter.png");
        let panel = ScatterPanel {
            title: "f",
            x_label: "rate (K/s)",
            y_label: "f (1)",
            x: &x,
            y: &with_bad,
            line: Some(PowerLaw {
                label: "fit slope -0.5".into(),
                prefactor: 1e-3,
                exponent: -0.5,
            }),
        };
        let size = write_log_scatter(
            &path,
            "two panels",
            &[panel.clone(), panel.clone()],
            (400, 300),
        )
        .unwrap();
        assert_eq!(size, (800, 340));
        assert_eq!(png_size(&path), size);
        if let Ok(keep) = std::env::var("CASTFMU_KEEP_PNG") {
            std::fs::copy(&path, Path::new(&keep).join("scatter.png")).unwrap();
        }
        let zeros = vec![0.0; x.len()];
        let empty = ScatterPanel {
            title: "no pores",
            y: &zeros,
            ..panel
        };
        let err = write_log_scatter(&path, "t", &[empty], (400, 300)).unwrap_err();
        assert!(err.to_string().contains("no pores"), "{err}");
    }

    #[test]
    fn colour_bar_ticks_are_round_values_clear_of_the_ends() {
        // A porosity map's range: round steps inside it, not min + k (max − min)/5.
        let t = color_bar_ticks(0.0, 0.0030793);
        assert_eq!(t, [0.0005, 0.001, 0.0015, 0.002, 0.0025]);
        let labels: Vec<String> = t.iter().map(|&v| number_label(v)).collect();
        assert_eq!(labels, ["5e-4", "0.001", "0.0015", "0.002", "0.0025"]);
        // A temperature range: steps of 100 K.
        assert_eq!(
            color_bar_ticks(301.2, 958.0),
            [400.0, 500.0, 600.0, 700.0, 800.0, 900.0]
        );
        // Negative ranges (segregation) and tiny ones.
        assert_eq!(color_bar_ticks(-1.8, 0.3), [-1.5, -1.0, -0.5, 0.0]);
        assert_eq!(color_bar_ticks(1e-7, 5e-7), [2e-7, 3e-7, 4e-7]);
        // None within 8 % of an end; nothing for an empty range.
        for (lo, hi) in [(0.0, 1.0), (886.1, 958.0), (-2.28, 0.17), (0.0, 3.3e-3)] {
            let t = color_bar_ticks(lo, hi);
            assert!((3..=6).contains(&t.len()), "{lo} … {hi}: {t:?}");
            assert!(t
                .iter()
                .all(|&v| v >= lo + 0.08 * (hi - lo) && v <= hi - 0.08 * (hi - lo)));
        }
        assert!(color_bar_ticks(1.0, 1.0).is_empty());
        assert!(color_bar_ticks(f64::NAN, 1.0).is_empty());
    }

    #[test]
    fn log_ticks_label_one_two_five() {
        assert_eq!(log_tick_label(0.1), "0.1");
        assert_eq!(log_tick_label(0.2), "0.2");
        assert_eq!(log_tick_label(0.3), "");
        assert_eq!(log_tick_label(50.0), "50");
        assert_eq!(log_tick_label(1e-4), "1e-4");
        assert_eq!(log_tick_label(0.0), "");
    }

    #[test]
    fn viridis_ends() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(254, 232, 37));
        assert_eq!(viridis(f64::NAN), RGBColor(68, 1, 84));
    }

    #[test]
    fn labels() {
        assert_eq!(number_label(933.47), "933.47");
        assert_eq!(number_label(0.0), "0");
        assert_eq!(number_label(1.5e-6), "1.5e-6");
        assert_eq!(number_label(1e-4), "1e-4");
        assert_eq!(number_label(-2.468e7), "-2.468e7");
        assert_eq!(number_label(1.2e5), "1.2e5");
        assert_eq!(number_label(600.0), "600");
        assert_eq!(number_label(886.13333), "886.13");
        assert_eq!(number_label(0.012345678), "0.012346");
        assert_eq!(number_label(-2.5), "-2.5");
    }
}
