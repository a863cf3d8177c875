//! A figure as data: its curves, title and axis labels, for a renderer to draw (the CLI's SVG and
//! PNG) and to write as CSV, and the numbers of its labels.

use serde::Serialize;

/// How a curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Line {
    /// A solid line.
    Solid,
    /// A dashed line: the second quantity of a pair, or a target drawn against a run.
    Dashed,
    /// A dotted line: a limit.
    Dotted,
    /// A broad translucent band under a line of the same colour: where that line is in a state
    /// (in flange contact, say).
    Band,
    /// A cross at each point, not joined (where a curve has no value, say): in rows of their own
    /// below the point, one row per marker series.
    Markers,
}

/// A curve's colour: one of the palette's, in a mapping its figure family keeps (one colour per
/// inclination, per β, per conicity, per wheelset), or the colour of limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Colour {
    /// The palette's k-th colour (repeating after ten).
    Cycle(usize),
    /// Black: a limit or a marked speed.
    Limit,
}

/// One curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points (x, y); a non-finite y ends the current segment.
    pub points: Vec<(f64, f64)>,
    /// Its colour.
    pub colour: Colour,
    /// How it is drawn.
    pub line: Line,
}

impl Series {
    /// A curve `label` through `points` in `colour`, drawn as `line`.
    pub fn new(
        label: impl Into<String>,
        points: Vec<(f64, f64)>,
        colour: Colour,
        line: Line,
    ) -> Self {
        Self {
            label: label.into(),
            points,
            colour,
            line,
        }
    }
}

/// A line chart.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Figure {
    /// File stem of its files (`fig5`, `locus`, …).
    pub id: String,
    /// Title above the plot.
    pub title: String,
    /// x-axis label (with unit).
    pub x_label: String,
    /// y-axis label (with unit).
    pub y_label: String,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// The curves.
    pub series: Vec<Series>,
    /// Names of the x and y columns of its data (`curve_radius_m,y_star_outward_mm`).
    pub columns: String,
    /// The y range drawn, where the data's own would flatten what the figure is about (the
    /// curves leave it at its edges; the data file keeps every point); `None`: the data's.
    pub y_range: Option<(f64, f64)>,
    /// A line of text under the legend (what the range leaves out, say).
    pub note: Option<String>,
}

/// Thousands grouped by spaces: 17000 → "17 000".
pub fn grouped(v: f64) -> String {
    let s = format!("{:.0}", v.abs());
    let mut out = String::new();
    for (i, ch) in s.chars().enumerate() {
        if i > 0 && (s.len() - i) % 3 == 0 {
            out.push(' ');
        }
        out.push(ch);
    }
    if v < 0.0 { format!("-{out}") } else { out }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thousands_are_grouped() {
        assert_eq!(grouped(17_000.0), "17 000");
        assert_eq!(grouped(1_234_567.0), "1 234 567");
        assert_eq!(grouped(950.0), "950");
        assert_eq!(grouped(0.0), "0");
    }
}
