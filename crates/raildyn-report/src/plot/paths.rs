//! A chart's curves in pixels: each series mapped by the chart's coordinates and clipped to its
//! plotting area, the marker series' crosses in rows below their points. The one geometry both
//! the drawing and the legend's placement read, so that the legend is placed against what is
//! drawn.

use raildyn::study::figure::{Colour, Line};

use super::Chart;

/// A rectangle in pixels: left, top, right, bottom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    pub left: f64,
    pub top: f64,
    pub right: f64,
    pub bottom: f64,
}

impl Rect {
    pub fn width(&self) -> f64 {
        self.right - self.left
    }

    pub fn height(&self) -> f64 {
        self.bottom - self.top
    }

    /// The part of the segment a–b inside the rectangle (Liang–Barsky), if any.
    pub fn clip(&self, a: (f64, f64), b: (f64, f64)) -> Option<((f64, f64), (f64, f64))> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, a.0 - self.left),
            (dx, self.right - a.0),
            (-dy, a.1 - self.top),
            (dy, self.bottom - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
                continue;
            }
            let t = q / p;
            if p < 0.0 {
                if t > t1 {
                    return None;
                }
                t0 = t0.max(t);
            } else {
                if t < t0 {
                    return None;
                }
                t1 = t1.min(t);
            }
        }
        let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
        Some((at(t0), at(t1)))
    }

    /// Whether the segment a–b meets the rectangle.
    pub fn meets(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        self.clip(a, b).is_some()
    }
}

/// Half the size of a marker's cross, px.
pub const CROSS_PX: f64 = 5.0;
/// The distance between two rows of markers, px.
pub const MARKER_ROW_PX: f64 = 9.0;

/// What one series draws, in pixels.
#[derive(Debug, Clone, PartialEq)]
pub enum Drawn {
    /// Runs of a line inside the plotting area.
    Path {
        runs: Vec<Vec<(f64, f64)>>,
        colour: Colour,
        line: Line,
    },
    /// Crosses centred at these points.
    Crosses { at: Vec<(f64, f64)>, colour: Colour },
}

impl Drawn {
    /// The segments it draws (a cross as its two strokes).
    pub fn segments(&self) -> Vec<((f64, f64), (f64, f64))> {
        match self {
            Self::Path { runs, .. } => runs
                .iter()
                .flat_map(|r| {
                    if r.len() == 1 {
                        vec![(r[0], r[0])]
                    } else {
                        r.windows(2).map(|w| (w[0], w[1])).collect()
                    }
                })
                .collect(),
            Self::Crosses { at, .. } => at
                .iter()
                .flat_map(|&(x, y)| {
                    let d = CROSS_PX;
                    [
                        ((x - d, y - d), (x + d, y + d)),
                        ((x - d, y + d), (x + d, y - d)),
                    ]
                })
                .collect(),
        }
    }
}

/// Whether a point is drawn on this chart (finite, and positive on a log axis).
pub fn shown(c: &Chart, p: (f64, f64)) -> bool {
    p.0.is_finite() && p.1.is_finite() && (!c.log_x || p.0 > 0.0)
}

/// The number of marker series with a point to draw.
pub fn marker_rows(c: &Chart) -> usize {
    c.series
        .iter()
        .filter(|s| s.line == Line::Markers && s.points.iter().any(|p| shown(c, *p)))
        .count()
}

/// The lowest value of the marker series (their rows go below it), if there are any.
pub fn markers_floor(c: &Chart) -> Option<f64> {
    let lowest = c
        .series
        .iter()
        .filter(|s| s.line == Line::Markers)
        .flat_map(|s| s.points.iter())
        .filter(|p| shown(c, **p))
        .map(|p| p.1)
        .fold(f64::INFINITY, f64::min);
    lowest.is_finite().then_some(lowest)
}

/// Every series of `c` in pixels by `to_px`, clipped to `area`; a non-drawable point ends a
/// line's run.
pub fn drawn(c: &Chart, to_px: &dyn Fn((f64, f64)) -> (f64, f64), area: Rect) -> Vec<Drawn> {
    let mut out = Vec::with_capacity(c.series.len());
    let mut row = 0.0;
    for s in &c.series {
        if s.line == Line::Markers {
            let at: Vec<(f64, f64)> = s
                .points
                .iter()
                .filter(|p| shown(c, **p))
                .map(|p| {
                    let (x, y) = to_px(*p);
                    (x, y + MARKER_ROW_PX * row)
                })
                .collect();
            if !at.is_empty() {
                row += 1.0;
                out.push(Drawn::Crosses {
                    at,
                    colour: s.colour,
                });
            }
            continue;
        }
        let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
        let mut open = false;
        let mut last: Option<(f64, f64)> = None;
        for p in &s.points {
            if !shown(c, *p) {
                last = None;
                open = false;
                continue;
            }
            let b = to_px(*p);
            let Some(a) = last.replace(b) else {
                // A run's first point: kept where it is inside (a lone point is drawn).
                if let Some((q, _)) = area.clip(b, b) {
                    runs.push(vec![q]);
                    open = true;
                }
                continue;
            };
            match area.clip(a, b) {
                Some((qa, qb)) => {
                    if !open || qa != a {
                        runs.push(vec![qa]);
                    }
                    if let Some(r) = runs.last_mut() {
                        r.push(qb);
                    }
                    open = qb == b;
                }
                None => open = false,
            }
        }
        out.push(Drawn::Path {
            runs,
            colour: s.colour,
            line: s.line,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const AREA: Rect = Rect {
        left: 0.0,
        top: 0.0,
        right: 100.0,
        bottom: 50.0,
    };

    #[test]
    fn a_segment_is_clipped_to_the_area() {
        let (a, b) = AREA.clip((-50.0, 25.0), (150.0, 25.0)).unwrap();
        assert_eq!((a, b), ((0.0, 25.0), (100.0, 25.0)));
        assert!(AREA.clip((-50.0, -1.0), (150.0, -1.0)).is_none());
        assert!(AREA.meets((50.0, -10.0), (50.0, 10.0)));
        assert!(!AREA.meets((110.0, 0.0), (120.0, 60.0)));
    }
}
