//! Time-series figures written as PNG and SVG.
//!
//! A [`Figure`] is a stack of panels sharing one time axis; each panel has its
//! own quantity and unit and holds named series. Desired/reference signals
//! are drawn dashed (on top, in a darker shade), measured/actual ones solid,
//! in the same colour when they belong together (set [`Series::colour`]).
//!
//! Text is drawn with the DejaVu Sans font embedded in the binary
//! (`assets/DejaVuSans.ttf`, registered with plotters' `ab_glyph` backend),
//! so rendering does not depend on the fonts installed on the machine.

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};

use crate::error::CliError;

/// DejaVu Sans (Bitstream Vera licence, `assets/DejaVuSans-LICENSE.txt`).
static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
static REGISTER_FONT: Once = Once::new();

/// Width and height of a figure panel in pixels.
const PANEL_SIZE: (u32, u32) = (960, 300);
/// Height of the title band above the panels.
const TITLE_HEIGHT: u32 = 44;
/// Samples kept per series; more than the pixel width of a panel only makes
/// the SVG larger. Decimation keeps each bucket's extremes, so peaks survive.
const MAX_POINTS: usize = 2000;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    /// A measured or actual signal.
    Solid,
    /// A desired or reference signal.
    Dashed,
}

/// One named curve of a panel; NaN marks a sample where the signal was not
/// available (it is skipped).
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend entry, e.g. `"q1 desired"`.
    pub label: String,
    /// Values, one per sample of the figure's time axis.
    pub values: Vec<f64>,
    /// Solid (actual) or dashed (desired).
    pub stroke: Stroke,
    /// Index into the palette; give a desired signal the colour of its actual.
    pub colour: usize,
}

/// One plot area: a quantity with its unit and the curves of it.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Quantity on the vertical axis, e.g. `"joint 1 position"`.
    pub quantity: String,
    /// Unit of that quantity, e.g. `"rad"`.
    pub unit: String,
    /// The curves.
    pub series: Vec<Series>,
}

/// Panels stacked over one shared time axis.
#[derive(Clone, Debug)]
pub struct Figure {
    /// Title drawn above the panels.
    pub title: String,
    /// Sample times in seconds.
    pub time: Vec<f64>,
    /// The panels, top to bottom.
    pub panels: Vec<Panel>,
}

/// The files one figure was written to.
#[derive(Clone, Debug)]
pub struct Rendered {
    /// The PNG image.
    pub png: PathBuf,
    /// The SVG image.
    pub svg: PathBuf,
}

/// The palette: colour-blind-friendly (Okabe–Ito) colours.
const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

impl Figure {
    /// Checks that the figure can be drawn: samples present, every series as
    /// long as the time axis, all numbers finite.
    fn validate(&self) -> Result<(), String> {
        if self.time.len() < 2 {
            return Err(format!(
                "figure '{}' has fewer than two samples",
                self.title
            ));
        }
        if self.panels.is_empty() {
            return Err(format!("figure '{}' has no panels", self.title));
        }
        if let Some(t) = self.time.iter().find(|t| !t.is_finite()) {
            return Err(format!("figure '{}' has a non-finite time {t}", self.title));
        }
        for panel in &self.panels {
            for s in &panel.series {
                if s.values.len() != self.time.len() {
                    return Err(format!(
                        "series '{}' of figure '{}' has {} samples for {} times",
                        s.label,
                        self.title,
                        s.values.len(),
                        self.time.len()
                    ));
                }
                if s.values.iter().any(|v| v.is_infinite()) {
                    return Err(format!(
                        "series '{}' of figure '{}' has an infinite value",
                        s.label, self.title
                    ));
                }
            }
        }
        Ok(())
    }

    fn pixel_size(&self) -> (u32, u32) {
        let panels = u32::try_from(self.panels.len()).unwrap_or(u32::MAX);
        (
            PANEL_SIZE.0,
            TITLE_HEIGHT.saturating_add(PANEL_SIZE.1.saturating_mul(panels)),
        )
    }
}

/// Writes `figure` to `stem.png` and `stem.svg` (any extension of `stem` is
/// replaced).
pub fn render(figure: &Figure, stem: &Path) -> Result<Rendered, CliError> {
    figure.validate().map_err(CliError::Plot)?;
    REGISTER_FONT.call_once(|| {
        // The embedded file is a valid TrueType font; should it ever not be,
        // text drawing fails below with an error instead.
        let _ = register_font("sans-serif", FontStyle::Normal, FONT);
    });
    if let Some(dir) = stem.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| CliError::io(dir, e))?;
    }
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    let size = figure.pixel_size();
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        draw(&root, figure).map_err(|e| plot_error(&png, e))?;
        root.present().map_err(|e| plot_error(&png, e))?;
    }
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        draw(&root, figure).map_err(|e| plot_error(&svg, e))?;
        root.present().map_err(|e| plot_error(&svg, e))?;
    }
    Ok(Rendered { png, svg })
}

fn plot_error(path: &Path, e: impl std::fmt::Display) -> CliError {
    CliError::Plot(format!("cannot draw {}: {e}", path.display()))
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, figure: &Figure) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let (title_area, body) = root.split_vertically(TITLE_HEIGHT);
    title_area.titled(&figure.title, ("sans-serif", 26))?;
    let areas = body.split_evenly((figure.panels.len(), 1));
    let t0 = figure.time[0];
    let t1 = figure.time[figure.time.len() - 1];
    let t_range = if t1 > t0 { t0..t1 } else { t0..t0 + 1.0 };
    let last = figure.panels.len() - 1;
    for (i, (panel, area)) in figure.panels.iter().zip(areas.iter()).enumerate() {
        draw_panel(area, &figure.time, t_range.clone(), panel, i == last)?;
    }
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    time: &[f64],
    t_range: std::ops::Range<f64>,
    panel: &Panel,
    is_last: bool,
) -> DrawResult<DB> {
    let y_range = value_range(panel);
    let mut chart = ChartBuilder::on(area)
        .margin_left(10)
        .margin_right(20)
        .margin_top(8)
        .margin_bottom(4)
        .x_label_area_size(if is_last { 44 } else { 28 })
        .y_label_area_size(78)
        .build_cartesian_2d(t_range, y_range)?;
    let y_step = (y_range_of(panel).end - y_range_of(panel).start) / 6.0;
    let t_step =
        (time.last().copied().unwrap_or(1.0) - time.first().copied().unwrap_or(0.0)) / 10.0;
    let y_format = move |v: &f64| tick_label(*v, y_step);
    let t_format = move |v: &f64| tick_label(*v, t_step);
    let mut mesh = chart.configure_mesh();
    mesh.y_desc(format!("{} [{}]", panel.quantity, panel.unit))
        .y_label_formatter(&y_format)
        .x_label_formatter(&t_format)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(205, 205, 205))
        .y_labels(6)
        .x_labels(10);
    if is_last {
        mesh.x_desc("time [s]");
    }
    mesh.draw()?;
    // Actual (solid) curves first, references (dashed) on top in a darker
    // shade of the same colour, so a reference followed exactly stays visible.
    let solid_then_dashed = panel
        .series
        .iter()
        .filter(|s| s.stroke == Stroke::Solid)
        .chain(panel.series.iter().filter(|s| s.stroke == Stroke::Dashed));
    for s in solid_then_dashed {
        let RGBColor(r, g, b) = PALETTE[s.colour % PALETTE.len()];
        let colour = match s.stroke {
            Stroke::Solid => RGBColor(r, g, b),
            Stroke::Dashed => RGBColor(r / 2, g / 2, b / 2),
        };
        let style = ShapeStyle::from(&colour).stroke_width(2);
        let mut points = decimate(time, &s.values);
        points.retain(|(_, v)| v.is_finite());
        let anno = match s.stroke {
            Stroke::Solid => chart.draw_series(LineSeries::new(points, style))?,
            Stroke::Dashed => chart.draw_series(DashedLineSeries::new(points, 9, 6, style))?,
        };
        let stroke = s.stroke;
        anno.label(s.label.clone()).legend(move |(x, y)| {
            let ends = vec![(x, y), (x + 24, y)];
            let gap = if stroke == Stroke::Dashed { 5 } else { 0 };
            DashedPathElement::new(ends, 7, gap, style)
        });
    }
    chart
        .configure_series_labels()
        .position(legend_corner(time, panel))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .label_font(("sans-serif", 14))
        .draw()?;
    Ok(())
}

/// The panel's value range (what [`value_range`] draws).
fn y_range_of(panel: &Panel) -> std::ops::Range<f64> {
    value_range(panel)
}

/// A tick label with as many decimals as the tick spacing `step` needs
/// (so neighbouring ticks never read the same), and never `-0`.
fn tick_label(v: f64, step: f64) -> String {
    let decimals = if step > 0.0 && step.is_finite() {
        (-(step.abs().log10().floor())).max(0.0) as usize + 1
    } else {
        3
    };
    let decimals = decimals.min(9);
    let text = format!("{v:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".to_string()
    } else {
        text
    }
}

/// The corner of the panel whose quarter holds the fewest samples, so the
/// legend covers as little of the curves as possible.
fn legend_corner(time: &[f64], panel: &Panel) -> SeriesLabelPosition {
    let range = value_range(panel);
    let (t0, t1) = (
        time.first().copied().unwrap_or(0.0),
        time.last().copied().unwrap_or(1.0),
    );
    let corners = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let mut best = (usize::MAX, SeriesLabelPosition::UpperRight);
    for (position, right, upper) in corners {
        let count = panel
            .series
            .iter()
            .flat_map(|s| time.iter().zip(&s.values))
            .filter(|(t, v)| {
                let x = (**t - t0) / (t1 - t0).max(f64::MIN_POSITIVE);
                let y = (**v - range.start) / (range.end - range.start).max(f64::MIN_POSITIVE);
                (if right { x > 0.6 } else { x < 0.4 }) && (if upper { y > 0.6 } else { y < 0.4 })
            })
            .count();
        if count < best.0 {
            best = (count, position);
        }
    }
    best.1
}

/// The vertical range of a panel with a 5 % margin; a constant signal gets a
/// band around its value so its line is visible.
fn value_range(panel: &Panel) -> std::ops::Range<f64> {
    let (lo, hi) = panel
        .series
        .iter()
        .flat_map(|s| s.values.iter().copied())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() || !hi.is_finite() {
        return -1.0..1.0;
    }
    let span = hi - lo;
    if span <= 1e-12 * (1.0 + lo.abs().max(hi.abs())) {
        let pad = 0.1 * lo.abs().max(1e-3);
        return lo - pad..hi + pad;
    }
    lo - 0.05 * span..hi + 0.05 * span
}

/// At most [`MAX_POINTS`] points of `(t, v)`: each bucket of consecutive
/// samples contributes its first sample and its minimum and maximum in time
/// order, so spikes are kept.
fn decimate(time: &[f64], values: &[f64]) -> Vec<(f64, f64)> {
    let n = time.len().min(values.len());
    if n <= MAX_POINTS {
        return time.iter().copied().zip(values.iter().copied()).collect();
    }
    let bucket = n.div_ceil(MAX_POINTS / 3);
    let mut out = Vec::with_capacity(MAX_POINTS + 3);
    let mut start = 0;
    while start < n {
        let end = (start + bucket).min(n);
        let (mut i_min, mut i_max) = (start, start);
        for i in start..end {
            if values[i] < values[i_min] {
                i_min = i;
            }
            if values[i] > values[i_max] {
                i_max = i;
            }
        }
        let mut picks = [start, i_min, i_max];
        picks.sort_unstable();
        let mut previous = None;
        for i in picks {
            if previous != Some(i) {
                out.push((time[i], values[i]));
                previous = Some(i);
            }
        }
        start = end;
    }
    if let Some(&(t_last, _)) = out.last()
        && t_last < time[n - 1]
    {
        out.push((time[n - 1], values[n - 1]));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_extremes_and_ends() {
        let time: Vec<f64> = (0..100_000).map(|i| f64::from(i) * 1e-4).collect();
        let mut values: Vec<f64> = time.iter().map(|t| t.sin()).collect();
        values[54_321] = 50.0;
        values[12_345] = -50.0;
        let points = decimate(&time, &values);
        assert!(points.len() <= MAX_POINTS + 3, "{} points", points.len());
        assert!(points.iter().any(|&(_, v)| v == 50.0));
        assert!(points.iter().any(|&(_, v)| v == -50.0));
        assert_eq!(points.first().map(|p| p.0), Some(0.0));
        assert_eq!(points.last().map(|p| p.0), time.last().copied());
        assert!(points.windows(2).all(|w| w[0].0 < w[1].0), "time order");
    }

    #[test]
    fn a_series_of_the_wrong_length_is_an_error() {
        let figure = Figure {
            title: "bad".into(),
            time: vec![0.0, 1.0, 2.0],
            panels: vec![Panel {
                quantity: "x".into(),
                unit: "m".into(),
                series: vec![Series {
                    label: "x".into(),
                    values: vec![0.0, 1.0],
                    stroke: Stroke::Solid,
                    colour: 0,
                }],
            }],
        };
        let dir = std::env::temp_dir().join("symdyn-plot-bad");
        let err = render(&figure, &dir.join("bad")).unwrap_err();
        assert!(err.to_string().contains("2 samples for 3 times"), "{err}");
    }

    /// A figure of two panels with a desired (dashed) and an actual (solid)
    /// series each.
    fn step_response() -> Figure {
        let time: Vec<f64> = (0..=3000).map(|i| f64::from(i) * 1e-3).collect();
        let panel = |j: usize, unit: &str| {
            let target = 0.3 * (j as f64 + 1.0);
            Panel {
                quantity: format!("joint {} position", j + 1),
                unit: unit.into(),
                series: vec![
                    Series {
                        label: format!("q{} desired", j + 1),
                        values: vec![target; time.len()],
                        stroke: Stroke::Dashed,
                        colour: j,
                    },
                    Series {
                        label: format!("q{} actual", j + 1),
                        values: time
                            .iter()
                            .map(|t| target * (1.0 - (-4.0 * t).exp()))
                            .collect(),
                        stroke: Stroke::Solid,
                        colour: j,
                    },
                ],
            }
        };
        Figure {
            title: "Step response".into(),
            panels: vec![panel(0, "rad"), panel(1, "m")],
            time,
        }
    }

    #[test]
    fn a_figure_renders_as_a_decodable_png_and_a_well_formed_svg() {
        let dir = std::env::temp_dir().join(format!("symdyn-plot-{}", std::process::id()));
        let figure = step_response();
        let out = render(&figure, &dir.join("step")).expect("renders");
        let png = image::open(&out.png).expect("PNG decodes").to_rgb8();
        assert_eq!(png.dimensions(), figure.pixel_size());
        // Not blank: the curves' colours appear among the pixels.
        let blue = png.pixels().filter(|p| p.0 == [0, 114, 178]).count();
        let orange = png.pixels().filter(|p| p.0 == [213, 94, 0]).count();
        assert!(
            blue > 500 && orange > 500,
            "{blue} blue, {orange} orange pixels"
        );
        // Text was drawn with the embedded font: dark anti-aliased glyph
        // pixels exist in the title band, where no curve or axis is.
        let title_ink = (0..TITLE_HEIGHT)
            .flat_map(|y| (0..png.width()).map(move |x| (x, y)))
            .filter(|&(x, y)| png.get_pixel(x, y).0.iter().all(|&c| c < 128))
            .count();
        assert!(title_ink > 100, "{title_ink} title pixels");
        let svg = std::fs::read_to_string(&out.svg).expect("SVG written");
        let doc = roxmltree::Document::parse(&svg).expect("SVG is well-formed XML");
        assert_eq!(doc.root_element().tag_name().name(), "svg");
        let texts: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text())
            .map(str::trim)
            .collect();
        for label in [
            "Step response",
            "time [s]",
            "joint 2 position [m]",
            "q1 desired",
            "q2 actual",
        ] {
            assert!(
                texts.contains(&label),
                "missing text '{label}' in {texts:?}"
            );
        }
        let dashed = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline") || n.has_tag_name("path"))
            .count();
        assert!(dashed > 10, "{dashed} line elements");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn tick_labels_have_the_digits_their_spacing_needs_and_no_negative_zero() {
        assert_eq!(tick_label(0.56970, 1e-4), "0.5697");
        assert_eq!(tick_label(0.56975, 1e-5), "0.56975");
        assert_eq!(tick_label(-0.00001, 0.1), "0");
        assert_eq!(tick_label(2.0, 0.5), "2");
        assert_eq!(tick_label(150.0, 50.0), "150");
    }

    #[test]
    fn a_constant_signal_gets_a_visible_band() {
        let panel = Panel {
            quantity: "x".into(),
            unit: "m".into(),
            series: vec![Series {
                label: "x".into(),
                values: vec![2.0; 5],
                stroke: Stroke::Solid,
                colour: 0,
            }],
        };
        let r = value_range(&panel);
        assert!(r.start < 2.0 && r.end > 2.0);
    }
}
