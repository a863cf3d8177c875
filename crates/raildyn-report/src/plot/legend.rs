//! The legend as the chart draws it: one entry per drawn series (one for all marker series), its
//! box measured in the chart's font, and where it goes: a corner of the plotting area that no
//! curve or marker passes through, else room made for it (headroom above the curves, or a
//! column beside the plot, whichever takes less of the plot).

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use raildyn::study::figure::{Colour, Line};

use super::Chart;
use super::paths::{Drawn, Rect, shown};

/// The legend's inner padding, the height added to a text row, the width of a line's sample and
/// the gap before its text, px.
const PAD: f64 = 6.0;
const ROW_GAP: f64 = 5.0;
const SAMPLE: f64 = 24.0;
const GAP: f64 = 6.0;
/// The space kept between the legend and the plotting area's edges, px.
pub const INSET: f64 = 8.0;

/// One entry: its sample and text.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// `None`: a line of text without a sample (the figure's note).
    pub sample: Option<(Colour, Line)>,
    pub text: String,
}

/// The legend's entries and its measured size.
#[derive(Debug, Clone, PartialEq)]
pub struct Legend {
    pub entries: Vec<Entry>,
    pub row_px: f64,
    pub width_px: f64,
    pub height_px: f64,
}

/// The legend text of the marker series: the part of the first one's label after its curve's
/// name ("γe=0.03: unstable at any speed" → "unstable at any speed"), said to be in each
/// curve's colour.
fn markers_text(label: &str) -> String {
    let what = label.split_once(": ").map_or(label, |(_, w)| w);
    format!("× {what} (in the curve's colour)")
}

/// The entries of `c`: each series with a point to draw, the marker series once, then the note.
pub fn entries(c: &Chart) -> Vec<Entry> {
    let mut out = Vec::new();
    let mut markers = false;
    for s in &c.series {
        if !s.points.iter().any(|p| shown(c, *p)) {
            continue;
        }
        if s.line == Line::Markers {
            if !markers {
                markers = true;
                out.push(Entry {
                    sample: Some((Colour::Limit, Line::Markers)),
                    text: markers_text(&s.label),
                });
            }
            continue;
        }
        out.push(Entry {
            sample: Some((s.colour, s.line)),
            text: s.label.clone(),
        });
    }
    if let Some(n) = &c.note {
        out.push(Entry {
            sample: None,
            text: n.clone(),
        });
    }
    out
}

/// The narrowest width a note is wrapped to, px.
const NOTE_MIN_PX: f64 = 160.0;

/// The legend of `c` measured on `area` in `font`; the note wrapped at spaces to the width of
/// the widest entry (at least `NOTE_MIN_PX`).
pub fn measure<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    c: &Chart,
    font: &TextStyle,
) -> Legend {
    // A backend that cannot measure (none here: the font is embedded) gets a guess of 7 px per
    // character.
    let size = |t: &str| {
        area.estimate_text_size(t, font)
            .map_or((7.0 * t.chars().count() as f64, 14.0), |(a, b)| {
                (a as f64, b as f64)
            })
    };
    let mut entries = entries(c);
    let note = match entries.last() {
        Some(e) if e.sample.is_none() => entries.pop().map(|e| e.text),
        _ => None,
    };
    let (mut w, mut h) = (0.0f64, 0.0f64);
    for e in &entries {
        let (tw, th) = size(&e.text);
        w = w.max(SAMPLE + GAP + tw);
        h = h.max(th);
    }
    if let Some(note) = note {
        let limit = w.max(NOTE_MIN_PX);
        let mut line = String::new();
        for word in note.split(' ') {
            let longer = if line.is_empty() {
                word.to_string()
            } else {
                format!("{line} {word}")
            };
            if !line.is_empty() && size(&longer).0 > limit {
                entries.push(Entry {
                    sample: None,
                    text: std::mem::replace(&mut line, word.into()),
                });
            } else {
                line = longer;
            }
        }
        entries.push(Entry {
            sample: None,
            text: line,
        });
        for e in entries.iter().filter(|e| e.sample.is_none()) {
            let (tw, th) = size(&e.text);
            w = w.max(tw);
            h = h.max(th);
        }
    }
    let row_px = h + ROW_GAP;
    Legend {
        width_px: (w + 2.0 * PAD).ceil(),
        height_px: (entries.len() as f64 * row_px + 2.0 * PAD).ceil(),
        row_px,
        entries,
    }
}

/// The legend's box with its top-left corner at `at`.
pub fn frame(l: &Legend, at: (f64, f64)) -> Rect {
    Rect {
        left: at.0,
        top: at.1,
        right: at.0 + l.width_px,
        bottom: at.1 + l.height_px,
    }
}

/// The first of the plotting area's corners (upper right, upper left, lower right, lower left,
/// upper and lower middle) where the legend's box meets none of `drawn`; its top-left corner.
pub fn free_corner(l: &Legend, area: Rect, drawn: &[Drawn]) -> Option<(f64, f64)> {
    if l.entries.is_empty() {
        return Some((area.right, area.top));
    }
    let (left, right) = (area.left + INSET, area.right - INSET - l.width_px);
    let (top, bottom) = (area.top + INSET, area.bottom - INSET - l.height_px);
    let middle = 0.5 * (area.left + area.right - l.width_px);
    if right < left || bottom < top {
        return None;
    }
    let segments: Vec<_> = drawn.iter().flat_map(Drawn::segments).collect();
    [
        (right, top),
        (left, top),
        (right, bottom),
        (left, bottom),
        (middle, top),
        (middle, bottom),
    ]
    .into_iter()
    .find(|&at| {
        // A pixel of margin around the box: a line along its edge still touches it.
        let b = frame(l, at);
        let b = Rect {
            left: b.left - 1.0,
            top: b.top - 1.0,
            right: b.right + 1.0,
            bottom: b.bottom + 1.0,
        };
        !segments.iter().any(|&(p, q)| b.meets(p, q))
    })
}

/// Draws the legend `l` with its top-left corner at `at` on `root` (pixels).
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    l: &Legend,
    at: (f64, f64),
    font: &TextStyle,
    colour: &dyn Fn(Colour) -> RGBColor,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    if l.entries.is_empty() {
        return Ok(());
    }
    let b = frame(l, at);
    let corners = [
        (b.left as i32, b.top as i32),
        (b.right as i32, b.bottom as i32),
    ];
    root.draw(&Rectangle::new(corners, WHITE.mix(0.85).filled()))?;
    root.draw(&Rectangle::new(corners, RGBColor(180, 180, 180)))?;
    for (k, e) in l.entries.iter().enumerate() {
        let y = b.top + PAD + (k as f64 + 0.5) * l.row_px;
        let x = b.left + PAD;
        let text_x = match e.sample {
            Some((c, line)) => {
                sample(root, (x, y), colour(c), line)?;
                x + SAMPLE + GAP
            }
            None => x,
        };
        root.draw(&Text::new(
            e.text.clone(),
            (text_x as i32, y as i32),
            font.pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Left,
                plotters::style::text_anchor::VPos::Center,
            )),
        ))?;
    }
    Ok(())
}

/// A line's or a marker's sample centred vertically at `at.1`, starting at `at.0`.
fn sample<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    at: (f64, f64),
    colour: RGBColor,
    line: Line,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (x, y) = (at.0 as i32, at.1 as i32);
    let end = x + SAMPLE as i32;
    let stroke = colour.stroke_width(2);
    match line {
        Line::Solid => root.draw(&PathElement::new(vec![(x, y), (end, y)], stroke)),
        Line::Dashed => root.draw(&DashedPathElement::new(
            vec![(x, y), (end, y)],
            6,
            4,
            stroke,
        )),
        Line::Dotted => root.draw(&DashedPathElement::new(
            vec![(x, y), (end, y)],
            2,
            3,
            stroke,
        )),
        Line::Band => root.draw(&PathElement::new(
            vec![(x, y), (end, y)],
            colour.mix(super::BAND_OPACITY).stroke_width(super::BAND_PX),
        )),
        Line::Markers => root.draw(&Cross::new((x + 8, y), 5, BLACK.stroke_width(2))),
    }
}
