//! The report's curve-entry run: the paper's bogie from straight track through a
//! clothoid into a 300 m curve by its nonlinear equations of motion, its wheelsets' y, the
//! leading outer wheel's Y/Q and the axles' ΣY against time, with steady curving's equilibrium
//! of the same curve drawn as the target (docs/model.md §13.3).

use crate::analysis::curving;
use crate::analysis::curving::CurvingResult;
use crate::analysis::simulation::{
    SimulationError, SystemHistory, TrackInput, WheelsetRun, simulate_on_track,
};
use crate::config::{Config, Param};
use crate::model::Model;
use crate::study::figure::{Colour, Figure, Line, Series};
use crate::study::paper::report::StudyError;
use crate::track::layout::TrackLayout;
use crate::vehicle::StabilityModel;
use serde::Serialize;

/// The curve's radius, m (left-hand).
pub const RADIUS_M: f64 = 300.0;
/// Straight track before the transition, m.
pub const TANGENT_M: f64 = 20.0;
/// The clothoid's length, m.
pub const TRANSITION_M: f64 = 60.0;
/// The distance run, m: 160 m of the curve after the transition.
pub const DISTANCE_M: f64 = 240.0;

/// The section's data (its three figures are among the study's).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurveEntrySection {
    /// `V`, m/s (the configuration's).
    pub speed_m_s: f64,
    /// Cant, m (the configuration's).
    pub cant_m: f64,
    /// The creep law run.
    pub creep_law: &'static str,
    /// Why it is not the configuration's, if it is not.
    pub law_note: Option<String>,
    /// Leading and trailing wheelsets' y at the end of the run, m.
    pub final_lateral_m: [f64; 2],
    /// The same from steady curving; `None` where it found no equilibrium.
    pub steady_lateral_m: Option<[f64; 2]>,
    /// The largest Y/Q of the leading outer wheel over the run.
    pub max_y_over_q: f64,
    /// Steady curving's.
    pub steady_y_over_q: Option<f64>,
    /// The largest outward ΣY of either axle over the run, N.
    pub max_sum_y_n: f64,
    /// Steady curving's of the leading axle, N.
    pub steady_sum_y_n: Option<f64>,
    /// Prud'homme's limit `10 kN + P/3`, N.
    pub prudhomme_limit_n: f64,
}

/// The section and its figures, the configuration's geometry and speed in a 300 m left-hand
/// curve; its creep law unless it is the linear one, which does not saturate (Polach's then,
/// as the profile-curving section chooses: `profile_curving::section_law`).
pub fn curve_entry_section(cfg: &Config) -> Result<(CurveEntrySection, Vec<Figure>), StudyError> {
    let curve = cfg.with(Param::TrackCurveRadiusM, RADIUS_M)?;
    let (curve, law, law_note) = crate::study::paper::profile_curving::section_law(&curve)?;
    entry_run(curve, law, law_note).map_err(StudyError::CurveEntry)
}

/// The run on `curve` (the section's configuration), the bogie's axle load and steady
/// curving's equilibrium of the same curve (`None` where it found none).
fn entry_history(
    curve: &Config,
) -> Result<(SystemHistory, f64, Option<CurvingResult>), SimulationError> {
    let speed = curve.operation.speed_m_s;
    let model = Model::new(crate::model::time_domain_config(
        curve.clone(),
        StabilityModel::Bogie,
    ))?;
    let layout = TrackLayout::curve_entry(TANGENT_M, TRANSITION_M, RADIUS_M, curve.track.cant_m)?;
    let run = WheelsetRun {
        speed_m_s: speed,
        speed_to_m_s: None,
        duration_s: DISTANCE_M / speed,
        initial_lateral_m: 0.0,
        output_step_s: 0.02,
        options: Default::default(),
    };
    let track = TrackInput {
        layout: Some(&layout),
        alignment: None,
    };
    let h = simulate_on_track(&model, StabilityModel::Bogie, &run, track, &|_| {})?;
    let bogie = model.bogie()?;
    let steady = curving::solve(&bogie, &model.curve_case(), None).ok();
    Ok((h, bogie.bogie.axle_load_n, steady))
}

/// The run and its figures on `curve` (the section's configuration) with creep law `law`.
fn entry_run(
    curve: Config,
    law: &'static str,
    law_note: Option<String>,
) -> Result<(CurveEntrySection, Vec<Figure>), SimulationError> {
    let speed = curve.operation.speed_m_s;
    let duration_s = DISTANCE_M / speed;
    let (h, p, steady) = entry_history(&curve)?;
    let (l1, l2) = (h.wheelsets[0].0, h.wheelsets[1].0);
    let time = &h.time_s;
    let trace = |f: &dyn Fn(usize) -> f64| -> Vec<(f64, f64)> {
        time.iter().enumerate().map(|(k, t)| (*t, f(k))).collect()
    };
    // A colour per wheelset (axle), the steady value dashed in its colour, limits dotted.
    let target = |label: &str, v: Option<f64>, k| {
        constant(label, v, duration_s, Colour::Cycle(k), Line::Dashed)
    };
    let limit =
        |label: &str, v: Option<f64>| constant(label, v, duration_s, Colour::Limit, Line::Dotted);
    // The left-hand curve's outer wheel is the right one (steady curving's wheel 1).
    let outer = 1;
    let yq = |k: usize| h.wheel_forces[k][0].right_y_over_q;
    let sum_y = |k: usize, axle: usize| -h.wheel_forces[k][axle].sum_y_n * 1e-3;
    let title = format!("R = {RADIUS_M:.0} m, V = {speed} m/s");
    let figure = |id, what, y_label, series, columns| {
        entry_figure(&title, [id, what, y_label, columns], series)
    };
    let steady_y = steady
        .as_ref()
        .map(|s| [s.wheelsets[0].lateral_m, s.wheelsets[1].lateral_m]);
    let lateral = figure(
        "curve_entry_lateral",
        "wheelset y",
        "y [mm]",
        vec![
            solid("leading wheelset", trace(&|k| h.states[k][l1] * 1e3), 0),
            solid("trailing wheelset", trace(&|k| h.states[k][l2] * 1e3), 1),
            target("steady curving, leading", steady_y.map(|y| y[0] * 1e3), 0),
            target("steady curving, trailing", steady_y.map(|y| y[1] * 1e3), 1),
        ],
        "time_s,lateral_mm",
    );
    let steady_yq = steady
        .as_ref()
        .map(|s| s.wheelsets[0].wheels[outer].y_over_q);
    let nadal = steady
        .as_ref()
        .and_then(|s| s.wheelsets[0].wheels[outer].nadal_limit);
    let quotient = figure(
        "curve_entry_y_over_q",
        "Y/Q of the leading outer wheel",
        "Y/Q",
        vec![
            solid("leading outer wheel", trace(&yq), 0),
            target("steady curving", steady_yq, 0),
            limit("Nadal limit of steady curving's flange contact", nadal),
        ],
        "time_s,y_over_q",
    );
    let prudhomme = 10e3 + p / 3.0;
    let steady_sum = steady.as_ref().map(|s| s.wheelsets[0].sum_y_outward_n);
    let forces = figure(
        "curve_entry_sum_y",
        "ΣY outward per axle",
        "ΣY [kN]",
        vec![
            solid("leading axle", trace(&|k| sum_y(k, 0)), 0),
            solid("trailing axle", trace(&|k| sum_y(k, 1)), 1),
            target(
                "steady curving, leading axle",
                steady_sum.map(|v| v * 1e-3),
                0,
            ),
            limit("Prud'homme limit 10 kN + P/3", Some(prudhomme * 1e-3)),
        ],
        "time_s,sum_y_kn",
    );
    let finite_max = |f: &dyn Fn(usize) -> f64| {
        (0..time.len())
            .map(f)
            .filter(|v| v.is_finite())
            .fold(0.0f64, f64::max)
    };
    let end = h.states.last().map_or([f64::NAN; 2], |s| [s[l1], s[l2]]);
    let section = CurveEntrySection {
        speed_m_s: speed,
        cant_m: curve.track.cant_m,
        creep_law: law,
        law_note,
        final_lateral_m: end,
        steady_lateral_m: steady_y,
        max_y_over_q: finite_max(&yq),
        steady_y_over_q: steady_yq,
        max_sum_y_n: finite_max(&|k| sum_y(k, 0).max(sum_y(k, 1))) * 1e3,
        steady_sum_y_n: steady_sum,
        prudhomme_limit_n: prudhomme,
    };
    Ok((section, vec![lateral, quotient, forces]))
}

/// A figure of the run against time: `[id, what it shows, y label, columns]` and its series.
fn entry_figure(
    title: &str,
    [id, what, y_label, columns]: [&str; 4],
    series: Vec<Series>,
) -> Figure {
    Figure {
        id: id.into(),
        title: format!("Curve entry ({title}): {what}"),
        x_label: "t [s]".into(),
        y_label: y_label.into(),
        log_x: false,
        series,
        columns: columns.into(),
        y_range: None,
        note: None,
    }
}

/// A constant `v` (steady curving's value, a limit) as a line over the run's `duration_s` (none
/// without it).
fn constant(label: &str, v: Option<f64>, duration_s: f64, colour: Colour, line: Line) -> Series {
    let points = v.map_or_else(Vec::new, |v| vec![(0.0, v), (duration_s, v)]);
    Series::new(label, points, colour, line)
}

/// A solid line through `points` in the palette's colour `k`.
fn solid(label: &str, points: Vec<(f64, f64)>, k: usize) -> Series {
    Series::new(label, points, Colour::Cycle(k), Line::Solid)
}
