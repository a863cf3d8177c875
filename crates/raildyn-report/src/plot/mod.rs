//! Line charts with plotters: SVG (text as SVG text, inlined in the HTML report) and PNG (bitmap
//! backend with the DejaVu Sans font embedded, so no system font library is needed). One drawing
//! routine serves both, so the two files show the same figure. The curves are drawn in pixels,
//! clipped to the plotting area (`paths`), and the legend is placed against them (`legend`).

mod legend;
mod paths;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use raildyn::study::figure::{Colour, Line};
use std::path::Path;

use legend::Legend;
use paths::{CROSS_PX, Drawn, MARKER_ROW_PX, Rect};

pub use raildyn::study::figure::Figure as Chart;

const SIZE: (u32, u32) = (860, 480);
/// Font sizes as plotters takes them; its SVG writes 1/1.24 of them as px, so the tick labels
/// and the legend come out at 12.5 px and the axis titles at 13.7 px at the figure's 860 px.
const TICK_FONT: f64 = 15.5;
const AXIS_FONT: f64 = 17.0;
const TITLE_FONT: f64 = 21.0;
const LEGEND_FONT: f64 = 15.5;
/// A band's stroke width, px, and its opacity.
const BAND_PX: u32 = 7;
const BAND_OPACITY: f64 = 0.3;
/// The plot's right margin without a legend beside it, and the gap between the plot and a
/// legend beside it, px.
const MARGIN_RIGHT: u32 = 36;
const BESIDE_GAP: f64 = 16.0;
/// The largest share of the plot's height given to headroom for the legend: beyond it the
/// curves would be pressed into less than half the plot, and the column beside is the better
/// choice even where it takes more width.
const MAX_HEADROOM: f64 = 0.45;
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

fn colour(c: Colour) -> RGBColor {
    match c {
        Colour::Cycle(k) => COLOURS[k % COLOURS.len()],
        Colour::Limit => BLACK,
    }
}

/// The data's range: x over every drawable point; y the figure's own range where it sets one,
/// else the points' with 5 % above and below.
fn bounds(c: &Chart) -> (f64, f64, f64, f64) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in c.series.iter().flat_map(|s| s.points.iter()) {
        if paths::shown(c, *p) {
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
    if let Some((lo, hi)) = c.y_range.filter(|(lo, hi)| lo < hi) {
        return (x0, x1, lo, hi);
    }
    if y1 == y0 {
        y0 -= 1.0;
        y1 += 1.0;
    }
    let pad = 0.05 * (y1 - y0);
    (x0, x1, y0 - pad, y1 + pad)
}

/// A tick label without trailing zeros (scientific for very large or small values); a value
/// below 1e-9 of the axis's `span` is the zero it rounds from (−3e-17 is a tick at 0).
fn short(v: f64, span: f64) -> String {
    if v == 0.0 || v.abs() < 1e-9 * span.abs() {
        "0".into()
    } else if v.abs() >= 1e5 || v.abs() < 1e-3 {
        format!("{v:.0e}")
    } else {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;
type Chart2d<'a, DB, X> =
    ChartContext<'a, DB, Cartesian2d<<X as AsRangedCoord>::CoordDescType, RangedCoordf64>>;

fn legend_font() -> TextStyle<'static> {
    TextStyle::from(("sans-serif", LEGEND_FONT).into_font())
}

/// The chart's frame (caption, label areas, coordinates) on `root`, nothing plotted.
fn build<'a, DB, X>(
    root: &'a DrawingArea<DB, Shift>,
    c: &Chart,
    x: X,
    y: (f64, f64),
    margin_right: u32,
) -> Result<Chart2d<'a, DB, X>, DrawingAreaErrorKind<DB::ErrorType>>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
{
    ChartBuilder::on(root)
        .caption(&c.title, ("sans-serif", TITLE_FONT))
        .margin(12)
        .margin_right(margin_right)
        .x_label_area_size(50)
        .y_label_area_size(76)
        .build_cartesian_2d(x, y.0..y.1)
}

/// The plotting area of `chart` in pixels.
fn area_of<DB: DrawingBackend, CT: CoordTranslate>(chart: &ChartContext<'_, DB, CT>) -> Rect {
    let (xs, ys) = chart.plotting_area().get_pixel_range();
    Rect {
        left: xs.start as f64,
        top: ys.start as f64,
        right: (xs.end - 1) as f64,
        bottom: (ys.end - 1) as f64,
    }
}

/// Every series of `c` in pixels on `chart`.
fn drawn_on<DB, XR>(
    chart: &ChartContext<'_, DB, Cartesian2d<XR, RangedCoordf64>>,
    c: &Chart,
) -> Vec<Drawn>
where
    DB: DrawingBackend,
    XR: Ranged<ValueType = f64>,
{
    let to_px = |p: (f64, f64)| {
        let (x, y) = chart.backend_coord(&p);
        (x as f64, y as f64)
    };
    paths::drawn(c, &to_px, area_of(chart))
}

/// Where the chart goes: its y range, its right margin and the legend's top-left corner.
struct Plan {
    y: (f64, f64),
    margin_right: u32,
    legend: Legend,
    legend_at: (f64, f64),
}

/// The lower end of a y range [y0, y1] moved down so that the value `m` lies at least `px`
/// pixels above the bottom of a plot `h` pixels high (the rows of markers below it fit).
fn room_below(y: (f64, f64), m: f64, px: f64, h: f64) -> f64 {
    let f = (px / h).min(0.9);
    y.0.min((m - f * y.1) / (1.0 - f))
}

/// The upper end moved up so that the value `m` lies at least `px` pixels below the top.
fn room_above(y: (f64, f64), m: f64, px: f64, h: f64) -> f64 {
    let f = (px / h).min(0.9);
    y.1.max((m - f * y.0) / (1.0 - f))
}

/// The plan for `c` with x coordinates `x` and data range `y`, worked out on a scratch SVG of the
/// figure's size (the same fonts, so the same layout as the real backend's).
fn plan<X>(c: &Chart, x: X, y: (f64, f64)) -> Plan
where
    X: AsRangedCoord<Value = f64> + Clone,
{
    let mut scratch = String::new();
    let area = SVGBackend::with_string(&mut scratch, SIZE).into_drawing_area();
    let font = legend_font();
    let legend = legend::measure(&area, c, &font);
    let mut y = y;
    let beside = |legend: Legend, y| Plan {
        y,
        margin_right: MARGIN_RIGHT + (legend.width_px + BESIDE_GAP).ceil() as u32,
        legend_at: (SIZE.0 as f64 - 12.0 - legend.width_px, 0.0),
        legend,
    };
    let Ok(chart) = build(&area, c, x.clone(), y, MARGIN_RIGHT) else {
        return beside(legend, y);
    };
    let plot = area_of(&chart);
    // The rows of markers inside the plot, above the x axis and its labels.
    let rows = paths::marker_rows(c);
    if let Some(lowest) = paths::markers_floor(c) {
        let px = MARKER_ROW_PX * (rows - 1) as f64 + CROSS_PX + 4.0;
        y.0 = room_below(y, lowest.max(y.0), px, plot.height());
    }
    let Ok(chart) = build(&area, c, x.clone(), y, MARGIN_RIGHT) else {
        return beside(legend, y);
    };
    let drawn = drawn_on(&chart, c);
    if let Some(at) = legend::free_corner(&legend, plot, &drawn) {
        return Plan {
            y,
            margin_right: MARGIN_RIGHT,
            legend,
            legend_at: at,
        };
    }
    // No corner is free: headroom above the curves or a column beside the plot, whichever
    // takes the smaller share of the plot.
    let headroom = (legend.height_px + 2.0 * legend::INSET) / plot.height();
    let column = (legend.width_px + BESIDE_GAP) / plot.width();
    if headroom < column && headroom < MAX_HEADROOM {
        let top = drawn
            .iter()
            .flat_map(Drawn::segments)
            .map(|(p, q)| p.1.min(q.1))
            .fold(f64::INFINITY, f64::min);
        // The highest value drawn, from its pixel row.
        let highest = y.1 - (top - plot.top) / plot.height() * (y.1 - y.0);
        let raised = (
            y.0,
            room_above(
                y,
                highest,
                legend.height_px + 2.0 * legend::INSET + 2.0,
                plot.height(),
            ),
        );
        if let Ok(chart) = build(&area, c, x, raised, MARGIN_RIGHT) {
            let drawn = drawn_on(&chart, c);
            if let Some(at) = legend::free_corner(&legend, area_of(&chart), &drawn) {
                return Plan {
                    y: raised,
                    margin_right: MARGIN_RIGHT,
                    legend,
                    legend_at: at,
                };
            }
        }
    }
    let mut p = beside(legend, y);
    p.legend_at.1 = plot.top;
    p
}

fn draw_on<DB, X>(
    root: &DrawingArea<DB, Shift>,
    c: &Chart,
    x: X,
    x_span: f64,
    y: (f64, f64),
) -> DrawResult<DB>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64> + Clone,
    X::CoordDescType: ValueFormatter<f64>,
{
    let plan = plan(c, x.clone(), y);
    root.fill(&WHITE)?;
    let (x_span, y_span) = (x_span, plan.y.1 - plan.y.0);
    // Below the markers' value the y axis is their band, not a range of the quantity: no
    // labels there (a speed axis does not read −20 m/s).
    let band = paths::markers_floor(c).map_or(f64::NEG_INFINITY, |m| m - 1e-9 * y_span);
    let mut chart = build(root, c, x, plan.y, plan.margin_right)?;
    chart
        .configure_mesh()
        .x_desc(&c.x_label)
        .y_desc(&c.y_label)
        .label_style(("sans-serif", TICK_FONT))
        .axis_desc_style(("sans-serif", AXIS_FONT))
        .x_label_formatter(&|v: &f64| {
            // A log axis labels 1, 2, 3 and 5 of each decade: all nine crowd into each other
            // towards its end (700 800 900 1000).
            let mantissa = (v.abs() / 10f64.powf(v.abs().log10().floor())).round();
            if c.log_x && ![1.0, 2.0, 3.0, 5.0, 10.0].contains(&mantissa) {
                String::new()
            } else {
                short(*v, x_span)
            }
        })
        .y_label_formatter(&|v: &f64| {
            if *v < band {
                String::new()
            } else {
                short(*v, y_span)
            }
        })
        .light_line_style(RGBColor(235, 235, 235))
        // A log axis's minor lines crowd into a grey band below each decade: none there.
        .x_max_light_lines(if c.log_x { 0 } else { 10 })
        .draw()?;
    for d in drawn_on(&chart, c) {
        draw_series(root, &d)?;
    }
    legend::draw(root, &plan.legend, plan.legend_at, &legend_font(), &colour)?;
    root.present()
}

/// One series' pixels on `root`.
fn draw_series<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, d: &Drawn) -> DrawResult<DB> {
    let px = |p: &(f64, f64)| (p.0.round() as i32, p.1.round() as i32);
    match d {
        Drawn::Crosses { at, colour: c } => {
            let style = colour(*c).stroke_width(2);
            for p in at {
                root.draw(&Cross::new(px(p), CROSS_PX as i32, style))?;
            }
        }
        Drawn::Path {
            runs,
            colour: c,
            line,
        } => {
            let style = colour(*c).stroke_width(2);
            for run in runs {
                let pts: Vec<(i32, i32)> = run.iter().map(px).collect();
                match line {
                    Line::Dashed => {
                        root.draw(&DashedPathElement::new(pts, 6, 4, style))?;
                    }
                    Line::Dotted => {
                        root.draw(&DashedPathElement::new(pts, 2, 3, style))?;
                    }
                    Line::Band => {
                        let band = colour(*c).mix(BAND_OPACITY).stroke_width(BAND_PX);
                        root.draw(&PathElement::new(pts, band))?;
                    }
                    Line::Solid | Line::Markers => {
                        root.draw(&PathElement::new(pts, style))?;
                    }
                }
            }
        }
    }
    Ok(())
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, c: &Chart) -> DrawResult<DB> {
    let (x0, x1, y0, y1) = bounds(c);
    if c.log_x {
        draw_on(root, c, (x0..x1).log_scale(), x1 - x0, (y0, y1))
    } else {
        draw_on(root, c, x0..x1, x1 - x0, (y0, y1))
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

#[cfg(test)]
mod tests {
    use super::*;
    use raildyn::study::figure::Series;

    fn chart(series: Vec<Series>) -> Chart {
        Chart {
            id: "t".into(),
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            log_x: false,
            series,
            columns: "x,y".into(),
            y_range: None,
            note: None,
        }
    }

    /// The legend's box on the chart as planned meets none of its curves or markers, and every
    /// marker lies inside the plotting area (the crosses of Figs 10–11 covered the x axis's
    /// labels).
    fn check(c: &Chart) {
        register_font();
        let (x0, x1, y0, y1) = bounds(c);
        let p = plan(c, x0..x1, (y0, y1));
        let mut scratch = String::new();
        let area = SVGBackend::with_string(&mut scratch, SIZE).into_drawing_area();
        let built = build(&area, c, x0..x1, p.y, p.margin_right).unwrap();
        let drawn = drawn_on(&built, c);
        let frame = legend::frame(&p.legend, p.legend_at);
        for (a, b) in drawn.iter().flat_map(Drawn::segments) {
            assert!(!frame.meets(a, b), "legend {frame:?} over {a:?}–{b:?}");
        }
        let plot = area_of(&built);
        for d in &drawn {
            if let Drawn::Crosses { at, .. } = d {
                for &(x, y) in at {
                    assert!(
                        y + CROSS_PX <= plot.bottom,
                        "cross at {y} below {}",
                        plot.bottom
                    );
                    assert!(x >= plot.left - CROSS_PX && x <= plot.right + CROSS_PX);
                }
            }
        }
    }

    #[test]
    fn the_legend_covers_no_curve_where_every_corner_is_taken() {
        let line = |label: &str, y: f64, k| {
            Series::new(
                label,
                vec![(0.0, y), (10.0, y)],
                Colour::Cycle(k),
                Line::Solid,
            )
        };
        // Curves along the top and the bottom of the range, and one through the middle.
        check(&chart(vec![
            line("top", 1.0, 0),
            line("bottom", 0.0, 1),
            line("middle", 0.5, 2),
        ]));
        // Twelve entries (Fig. 5's): no headroom would hold them.
        check(&chart(
            (0..12)
                .map(|k| line(&format!("curve {k}"), k as f64 / 11.0, k))
                .collect(),
        ));
    }

    #[test]
    fn markers_sit_inside_the_plot_in_rows_below_their_value() {
        let mut series = vec![Series::new(
            "γe=0.1",
            vec![(0.0, 5.0), (1.0, 20.0)],
            Colour::Cycle(0),
            Line::Solid,
        )];
        for k in 0..5 {
            series.push(Series::new(
                format!("γe={k}: unstable at any speed"),
                (0..20).map(|i| (i as f64 * 0.05, 0.0)).collect(),
                Colour::Cycle(k),
                Line::Markers,
            ));
        }
        check(&chart(series));
    }
}
