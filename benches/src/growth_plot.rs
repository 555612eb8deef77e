//! The "how cost grows" figure: operation counts and derivation time
//! against the number of joints, both axes logarithmic (a cost growing like
//! nᵏ is a line of slope k), as PNG; text is drawn with the CLI's embedded
//! DejaVu Sans, so no system font is needed.

use std::path::Path;
use std::sync::Once;
use std::time::Duration;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};

use crate::growth::Row;
use crate::references::{featherstone_crba, featherstone_rnea};

/// DejaVu Sans, the file the CLI embeds (`cli/assets/`, Bitstream Vera licence).
static FONT: &[u8] = include_bytes!("../../cli/assets/DejaVuSans.ttf");
static REGISTER_FONT: Once = Once::new();

const SIZE: (u32, u32) = (1200, 520);
const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(90, 90, 90),
];

/// One line of a panel.
struct Line {
    label: String,
    points: Vec<(f64, f64)>,
    colour: RGBColor,
    dashed: bool,
}

/// Writes the figure of `rows` to `path` (PNG); `other` (a profile name and
/// its derivation times by DOF) adds the other build's line to the right panel.
pub fn write_png(
    path: &Path,
    rows: &[Row],
    profile: &str,
    other: Option<(&str, &[(usize, Duration)])>,
) -> Result<(), String> {
    if rows.is_empty() {
        return Err("no rows to plot".into());
    }
    REGISTER_FONT.call_once(|| {
        // A valid TrueType file; were it not, drawing text fails below with an error.
        let _ = register_font("sans-serif", FontStyle::Normal, FONT);
    });
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    draw(&root, rows, profile, other).map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    rows: &[Row],
    profile: &str,
    other: Option<(&str, &[(usize, Duration)])>,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let (title, body) = root.split_vertically(44);
    title.titled(
        "How cost grows: synthetic arms, 1 to 12 joints",
        ("sans-serif", 24),
    )?;
    let (left, right) = body.split_horizontally(SIZE.0 / 2);
    let ops = |f: fn(&Row) -> &symdyn_expr::OpCount| -> Vec<(f64, f64)> {
        rows.iter()
            .map(|r| {
                let c = f(r);
                (r.dof as f64, (c.mul + c.add) as f64)
            })
            .collect()
    };
    let reference = |f: fn(u32) -> crate::references::Reference| -> Vec<(f64, f64)> {
        rows.iter()
            .filter(|r| r.dof >= 2)
            .map(|r| {
                let c = f(r.dof as u32);
                (r.dof as f64, f64::from(c.mul + c.add))
            })
            .collect()
    };
    let line = |label: &str, points, k: usize, dashed| Line {
        label: label.into(),
        points,
        colour: COLOURS[k],
        dashed,
    };
    let op_lines = vec![
        line("τ (Newton–Euler)", ops(|r| &r.counts.tau), 0, false),
        line(
            "B (upper triangle)",
            ops(|r| &r.counts.mass_matrix),
            1,
            false,
        ),
        line("C (Christoffel)", ops(|r| &r.counts.coriolis), 2, false),
        line("g", ops(|r| &r.counts.gravity), 3, false),
        line("J", ops(|r| &r.counts.jacobian), 4, false),
        line("Featherstone RNEA", reference(featherstone_rnea), 0, true),
        line("Featherstone CRBA", reference(featherstone_crba), 1, true),
    ];
    panel(
        &left,
        "operations (mul + add)",
        &op_lines,
        SeriesLabelPosition::LowerRight,
    )?;
    let ms = |times: Vec<(usize, Duration)>| -> Vec<(f64, f64)> {
        times
            .into_iter()
            .map(|(dof, t)| (dof as f64, t.as_secs_f64() * 1e3))
            .collect()
    };
    let own: Vec<(usize, Duration)> = rows.iter().map(|r| (r.dof, r.generation.time)).collect();
    let mut time_lines = vec![line(&format!("{profile} build"), ms(own), 0, false)];
    if let Some((other_profile, times)) = other {
        time_lines.push(line(
            &format!("{other_profile} build"),
            ms(times.to_vec()),
            3,
            false,
        ));
    }
    let kib = rows
        .iter()
        .map(|r| (r.dof as f64, r.generation.bytes as f64 / 1024.0))
        .collect();
    time_lines.push(line("code size [KiB]", kib, 5, true));
    panel(
        &right,
        "derive time [ms CPU]; code size [KiB]",
        &time_lines,
        SeriesLabelPosition::UpperLeft,
    )
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    y_desc: &str,
    lines: &[Line],
    legend: SeriesLabelPosition,
) -> DrawResult<DB> {
    let values = lines.iter().flat_map(|l| l.points.iter().map(|p| p.1));
    let (lo, hi) = values
        .filter(|v| *v > 0.0)
        .fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    let (lo, hi) = if lo.is_finite() {
        (lo / 2.0, hi * 2.0)
    } else {
        (0.1, 10.0)
    };
    let max_dof = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.0))
        .fold(1.0, f64::max);
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (0.9..max_dof * 1.1)
                .log_scale()
                .with_key_points(vec![1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0, 12.0]),
            (lo..hi).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("joints")
        .y_desc(y_desc)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(205, 205, 205))
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_label_formatter(&|y| {
            if *y >= 1.0 {
                format!("{y:.0}")
            } else {
                format!("{y}")
            }
        })
        .draw()?;
    for l in lines {
        let points: Vec<(f64, f64)> = l.points.iter().copied().filter(|p| p.1 > 0.0).collect();
        let style = ShapeStyle::from(&l.colour).stroke_width(2);
        let series = if l.dashed {
            chart.draw_series(DashedLineSeries::new(points.clone(), 8, 5, style))?
        } else {
            chart.draw_series(LineSeries::new(points.clone(), style))?
        };
        let dashed = l.dashed;
        series.label(l.label.clone()).legend(move |(x, y)| {
            DashedPathElement::new(
                vec![(x, y), (x + 24, y)],
                7,
                if dashed { 5 } else { 0 },
                style,
            )
        });
        if !l.dashed {
            chart.draw_series(points.iter().map(|p| Circle::new(*p, 3, style.filled())))?;
        }
    }
    chart
        .configure_series_labels()
        .position(legend)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .label_font(("sans-serif", 14))
        .draw()?;
    Ok(())
}
