//! The report's figures as data: Figures 5–9 from the curving sweeps (a colour per β, the second
//! quantity dashed, Fig. 9 over the tread's range), Figures 10–11's critical speed per β (a
//! colour per conicity, crosses where the wheelset is unstable at any speed) and the free
//! wheelset's root locus.

use crate::study::figure::{Colour, Figure, Line, Series};
use crate::study::paper::curving::{CurvingFigure, CurvingPoint};
use crate::study::paper::report::StudyError;
use crate::study::paper::stability::StabilityCurve;

/// A quantity of a curving point with its legend name.
type Quantity = (&'static str, fn(&CurvingPoint) -> f64);

/// The curving figures' series: one per (quantity, β), a colour per β, the second quantity
/// dashed.
fn curving_series(fig: &CurvingFigure, pick: &[Quantity], scale: f64) -> Vec<Series> {
    let mut out = Vec::new();
    for (k, (name, f)) in pick.iter().enumerate() {
        for (b, s) in fig.series.iter().enumerate() {
            out.push(Series::new(
                format!("{name} β={:.0}°", s.beta_deg),
                s.points.iter().map(|p| (p.x, f(p) * scale)).collect(),
                Colour::Cycle(b),
                if k > 0 { Line::Dashed } else { Line::Solid },
            ));
        }
    }
    out
}

/// The critical speed per β of each conicity at one load: a gap where the wheelset is unstable at
/// any speed, marked by crosses on the β axis — a marker series after the lines, one per
/// conicity in its colour.
pub(in crate::study) fn vc_series(curves: &[StabilityCurve], load: f64) -> Vec<Series> {
    let mut lines = Vec::new();
    let mut marks = Vec::new();
    for (k, c) in curves.iter().filter(|c| c.load_kg == load).enumerate() {
        let mut unstable = Vec::new();
        let points = c
            .points
            .iter()
            .map(|p| {
                let v = match p.critical {
                    Some(cs) if cs.unstable_from_start => {
                        unstable.push((p.beta_rad, 0.0));
                        f64::NAN
                    }
                    Some(cs) => cs.critical_speed_m_s.unwrap_or(f64::NAN),
                    None => f64::NAN,
                };
                (p.beta_rad, v)
            })
            .collect();
        lines.push(Series::new(
            format!("γe={}", c.equivalent_conicity),
            points,
            Colour::Cycle(k),
            Line::Solid,
        ));
        marks.push(Series::new(
            format!("γe={}: unstable at any speed", c.equivalent_conicity),
            unstable,
            Colour::Cycle(k),
            Line::Markers,
        ));
    }
    if marks.iter().all(|m| m.points.is_empty()) {
        return lines;
    }
    lines.extend(marks);
    lines
}

pub(in crate::study) fn figure(
    id: &str,
    title: String,
    x: &str,
    y: &str,
    log_x: bool,
    series: Vec<Series>,
    columns: &str,
) -> Figure {
    Figure {
        id: id.into(),
        title,
        x_label: x.into(),
        y_label: y.into(),
        log_x,
        series,
        columns: columns.into(),
        y_range: None,
        note: None,
    }
}

/// Figures 5–9 from the curving sweeps; the flangeway clearance `clearance_m` sets Fig. 9's
/// range.
pub(in crate::study) fn curving_figures(figs: &[CurvingFigure], clearance_m: f64) -> Vec<Figure> {
    let (f5, f6, f7) = (&figs[0], &figs[1], &figs[2]);
    let y11: Quantity = ("y*11", |p| p.y_star_leading_outward_m);
    let y12: Quantity = ("y*12", |p| p.y_star_trailing_outward_m);
    let a11: Quantity = ("α11", |p| p.yaw_leading_rad);
    let a12: Quantity = ("α12", |p| p.yaw_trailing_rad);
    vec![
        figure(
            "fig5",
            "Figure 5: y*11, y*12 versus Rc".into(),
            "Rc [m]",
            "y* outward [mm]",
            false,
            curving_series(f5, &[y11, y12], 1e3),
            "curve_radius_m,y_star_outward_mm",
        ),
        figure(
            "fig6",
            "Figure 6: y*11 versus Kx (Rc = 500 m)".into(),
            "Kx [N/m]",
            "y*11 outward [mm]",
            true,
            curving_series(f6, &[y11], 1e3),
            "primary_longitudinal_stiffness_n_m,y_star_outward_mm",
        ),
        figure(
            "fig7",
            "Figure 7: y*11 versus γe (Rc = 500 m)".into(),
            "γe [-]",
            "y*11 outward [mm]",
            false,
            curving_series(f7, &[y11], 1e3),
            "equivalent_conicity,y_star_outward_mm",
        ),
        figure(
            "fig7y",
            "Figure 7 as displacements: y11 versus γe (Rc = 500 m), held at the flange".into(),
            "γe [-]",
            "y11 outward [mm]",
            false,
            curving_series(f7, &[("y11", |p| p.y_leading_outward_m)], 1e3),
            "equivalent_conicity,y_outward_mm",
        ),
        figure(
            "fig8",
            "Figure 8: α11 versus Kx (Rc = 500 m)".into(),
            "Kx [N/m]",
            "α11 [mrad]",
            true,
            curving_series(f6, &[a11], 1e3),
            "primary_longitudinal_stiffness_n_m,yaw_mrad",
        ),
        tread_range(
            figure(
                "fig9",
                "Figure 9: α11, α12 versus Rc".into(),
                "Rc [m]",
                "yaw [mrad]",
                false,
                curving_series(f5, &[a11, a12], 1e3),
                "curve_radius_m,yaw_mrad",
            ),
            f5,
            &[a11, a12],
            1e3,
            clearance_m,
        ),
    ]
}

/// `figure` drawn over the range of its points where the leading wheelset is off the flange
/// (its shift below the flangeway clearance `clearance_m`): at the flange the yaw angles (α11
/// near −9.5 mrad at 200 m against tenths of a mrad on the tread) would flatten the rest into a
/// line. The radii left out are named in the figure's note; its data file keeps them.
fn tread_range(
    mut figure: Figure,
    fig: &CurvingFigure,
    pick: &[Quantity],
    scale: f64,
    clearance_m: f64,
) -> Figure {
    let held = |p: &CurvingPoint| p.y_leading_outward_m.abs() >= clearance_m * (1.0 - 1e-9);
    let points = || fig.series.iter().flat_map(|s| s.points.iter());
    let range = |at_flange: bool| {
        points()
            .filter(move |p| held(p) == at_flange)
            .flat_map(|p| pick.iter().map(move |(_, f)| f(p) * scale))
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            })
    };
    let ((lo, hi), (out_lo, out_hi)) = (range(false), range(true));
    if lo >= hi || (out_lo >= lo && out_hi <= hi) {
        return figure;
    }
    let up_to = points()
        .filter(|p| held(p))
        .map(|p| p.x)
        .fold(f64::NEG_INFINITY, f64::max);
    let pad = 0.1 * (hi - lo);
    figure.y_range = Some((lo - pad, hi + pad));
    figure.note = Some(format!(
        "off scale: at the flange, Rc ≤ {up_to:.0} m (to {:.1})",
        if out_lo < lo { out_lo } else { out_hi }
    ));
    figure
}

/// The free wheelset's least-damped eigenvalue over 1–60 m/s: its real part (1/s) and, in a
/// figure of its own, its frequency (Hz), the critical speed marked in both.
pub(in crate::study) fn locus_figures(
    free: &crate::vehicle::linear::LinearSystem,
    critical_m_s: Option<f64>,
) -> Result<[Figure; 2], StudyError> {
    let speeds: Vec<f64> = (0..40).map(|i| 1.0 * 60f64.powf(i as f64 / 39.0)).collect();
    let locus = free.root_locus(&speeds)?;
    let lead: Vec<(f64, f64)> = locus.iter().map(|(v, ev)| (*v, ev[0].0)).collect();
    let freq: Vec<(f64, f64)> = locus
        .iter()
        .map(|(v, ev)| (*v, ev[0].1.abs() / (2.0 * std::f64::consts::PI)))
        .collect();
    let line = |label: &str, points| Series::new(label, points, Colour::Cycle(0), Line::Solid);
    // The critical speed as a vertical dashed line over the curve's range.
    let mark = |pts: &[(f64, f64)]| -> Option<Series> {
        let v = critical_m_s?;
        let lo = pts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        let hi = pts.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        Some(Series::new(
            format!("Vc = {v:.2} m/s"),
            vec![(v, lo), (v, hi)],
            Colour::Limit,
            Line::Dashed,
        ))
    };
    let re_series: Vec<Series> = std::iter::once(line("Re λ", lead.clone()))
        .chain(mark(&lead))
        .collect();
    let f_series: Vec<Series> = std::iter::once(line("f", freq.clone()))
        .chain(mark(&freq))
        .collect();
    Ok([
        figure(
            "locus",
            "Free wheelset: real part of the least-damped eigenvalue versus V".into(),
            "V [m/s]",
            "Re λ [1/s]",
            true,
            re_series,
            "speed_m_s,re_per_s",
        ),
        figure(
            "locus_frequency",
            "Free wheelset: frequency of the least-damped eigenvalue versus V".into(),
            "V [m/s]",
            "f [Hz]",
            true,
            f_series,
            "speed_m_s,frequency_hz",
        ),
    ])
}
