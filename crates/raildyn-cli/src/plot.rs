//! Line charts with plotters: SVG (text as SVG text, inlined in the HTML report) and PNG (bitmap
//! backend with the DejaVu Sans font embedded, so no system font library is needed). One drawing
//! routine serves both, so the two files show the same figure.

use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;
use std::path::Path;

pub use raildyn::study::figure::Figure as Chart;

const SIZE: (u32, u32) = (860, 480);
/// Font sizes as plotters takes them; its SVG writes 1/1.24 of them as px, so the tick labels
/// and the legend come out at 12.5 px and the axis titles at 13.7 px at the figure's 860 px.
const TICK_FONT: f64 = 15.5;
const AXIS_FONT: f64 = 17.0;
const TITLE_FONT: f64 = 21.0;
const LEGEND_FONT: f64 = 15.5;
const COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TrueType font shipped by the dejavu crate; a failure would only
        // leave text unrendered.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

fn bounds(c: &Chart) -> (f64, f64, f64, f64) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in c.series.iter().flat_map(|s| s.points.iter()) {
        if p.0.is_finite() && p.1.is_finite() && (!c.log_x || p.0 > 0.0) {
            x0 = x0.min(p.0);
            x1 = x1.max(p.0);
            y0 = y0.min(p.1);
            y1 = y1.max(p.1);
        }
    }
    if x0 > x1 {
        return (1.0, 10.0, 0.0, 1.0);
    }
    if x1 == x0 {
        x1 = x0 * 2.0 + 1.0;
    }
    if y1 == y0 {
        y0 -= 1.0;
        y1 += 1.0;
    }
    let pad = 0.05 * (y1 - y0);
    (x0, x1, y0 - pad, y1 + pad)
}

/// A tick label without trailing zeros (scientific for very large or small values).
fn short(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 1e5 || v.abs() < 1e-3 {
        format!("{v:.0e}")
    } else {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

fn draw_on<DB, X>(root: &DrawingArea<DB, Shift>, c: &Chart, x: X, y: (f64, f64)) -> DrawResult<DB>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
{
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(root)
        .caption(&c.title, ("sans-serif", TITLE_FONT))
        .margin(12)
        .margin_right(36)
        .x_label_area_size(50)
        .y_label_area_size(76)
        .build_cartesian_2d(x, y.0..y.1)?;
    chart
        .configure_mesh()
        .x_desc(&c.x_label)
        .y_desc(&c.y_label)
        .label_style(("sans-serif", TICK_FONT))
        .axis_desc_style(("sans-serif", AXIS_FONT))
        .x_label_formatter(&|v: &f64| short(*v))
        .y_label_formatter(&|v: &f64| short(*v))
        .light_line_style(RGBColor(235, 235, 235))
        // A log axis's minor lines crowd into a grey band below each decade: none there.
        .x_max_light_lines(if c.log_x { 0 } else { 10 })
        .draw()?;
    // Dashed and marker series take the colours of the solid lines, in order.
    let solid = c
        .series
        .iter()
        .filter(|s| !s.dashed && !s.markers)
        .count()
        .max(1);
    let mut marker_rows = 0;
    let mut marker_legend = false;
    for (k, s) in c.series.iter().enumerate() {
        let colour = COLOURS[if s.dashed || s.markers { k % solid } else { k } % COLOURS.len()];
        let style = colour.stroke_width(2);
        if s.markers {
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .collect();
            if pts.is_empty() {
                continue;
            }
            // Each series' crosses a row of their own below the point (pixels, not data).
            let dy = 9 * marker_rows;
            marker_rows += 1;
            let anno = chart.draw_series(
                pts.into_iter()
                    .map(|p| EmptyElement::at(p) + Cross::new((0, dy), 5, style)),
            )?;
            if !marker_legend {
                marker_legend = true;
                anno.label("× unstable at any speed (in the curve's colour)")
                    .legend(move |(x, y)| Cross::new((x + 8, y), 5, BLACK.stroke_width(2)));
            }
            continue;
        }
        let mut segments: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for p in &s.points {
            if p.0.is_finite() && p.1.is_finite() && (!c.log_x || p.0 > 0.0) {
                if let Some(last) = segments.last_mut() {
                    last.push(*p);
                }
            } else if segments.last().is_some_and(|l| !l.is_empty()) {
                segments.push(Vec::new());
            }
        }
        let mut labelled = false;
        for seg in segments.into_iter().filter(|s| !s.is_empty()) {
            let anno = if s.dashed {
                chart.draw_series(DashedLineSeries::new(seg, 6, 4, style))?
            } else {
                chart.draw_series(LineSeries::new(seg, style))?
            };
            if !labelled {
                let dashed = s.dashed;
                anno.label(s.label.clone()).legend(move |(x, y)| {
                    let end = if dashed { x + 10 } else { x + 22 };
                    PathElement::new(vec![(x, y), (end, y)], colour.stroke_width(2))
                });
                labelled = true;
            }
        }
    }
    // Legend in the upper corner that the curves leave free.
    let corner = legend_corner(c, y);
    chart
        .configure_series_labels()
        .position(corner)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .label_font(("sans-serif", LEGEND_FONT))
        .draw()?;
    root.present()
}

/// The upper corner the curves leave free for the legend: the right one unless a curve runs
/// through its upper right part.
fn legend_corner(c: &Chart, y: (f64, f64)) -> SeriesLabelPosition {
    let (x0, x1) = (
        c.series
            .iter()
            .flat_map(|s| s.points.iter())
            .map(|p| p.0)
            .filter(|x| x.is_finite())
            .fold(f64::MAX, f64::min),
        c.series
            .iter()
            .flat_map(|s| s.points.iter())
            .map(|p| p.0)
            .filter(|x| x.is_finite())
            .fold(f64::MIN, f64::max),
    );
    let right_busy = c.series.iter().flat_map(|s| s.points.iter()).any(|p| {
        let fx = if c.log_x {
            (p.0.ln() - x0.ln()) / (x1.ln() - x0.ln())
        } else {
            (p.0 - x0) / (x1 - x0)
        };
        fx > 0.6 && (p.1 - y.0) / (y.1 - y.0) > 0.55
    });
    if right_busy {
        SeriesLabelPosition::UpperLeft
    } else {
        SeriesLabelPosition::UpperRight
    }
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, c: &Chart) -> DrawResult<DB> {
    let (x0, x1, y0, y1) = bounds(c);
    if c.log_x {
        draw_on(root, c, (x0..x1).log_scale(), (y0, y1))
    } else {
        draw_on(root, c, x0..x1, (y0, y1))
    }
}

/// The chart as an SVG document.
pub fn svg(c: &Chart) -> Result<String, String> {
    register_font();
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, SIZE).into_drawing_area();
        draw(&root, c).map_err(|e| e.to_string())?;
    }
    Ok(s)
}

/// The chart as a PNG file at `path`.
pub fn png(c: &Chart, path: &Path) -> Result<(), String> {
    register_font();
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    draw(&root, c).map_err(|e| e.to_string())
}
