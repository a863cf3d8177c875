//! The report's section on nonlinear hunting: the paper's bogie on the configured
//! geometry, its limit-cycle amplitude against speed from constant-speed runs (a bifurcation
//! diagram, the linear critical speed marked) and a hunting time history above it.

use crate::analysis::hunting::{self, Amplitude, RunSettings};
use crate::analysis::simulation::{SimulationError, WheelsetRun, simulate_system};
use crate::model::Model;
use crate::study::figure::{Colour, Figure, Line, Series};
use crate::study::stability_report::{StabilityReport, StabilityRequest};
use crate::vehicle::StabilityModel;
use serde::Serialize;

/// The section's data (its figures are among the study's).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HuntingSection {
    /// The linear model's critical speed of the bogie, m/s.
    pub linear_critical_speed_m_s: f64,
    /// Where the runs are in elastic contact (real profiles) and the linear model is the
    /// geometry's: the bogie's critical speed of the elastic linearisation
    /// (`contact.linearisation = "elastic"`, docs/model.md §13.6), m/s, the one the runs
    /// linearise to. `None` otherwise (or where it has none in 1–300 m/s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub elastic_linear_critical_speed_m_s: Option<f64>,
    /// The bifurcation diagram's runs (from 5 mm, 8 s each, 0.8–1.2 × the linear Vc).
    pub runs: Vec<Amplitude>,
    /// The lowest speed run from which on no run decays, m/s.
    pub nonlinear_critical_speed_m_s: Option<f64>,
    /// The time history's speed, m/s (1.1 × the linear Vc; 6 s from 0.5 mm).
    pub history_speed_m_s: f64,
    /// Its largest |y| of the leading wheelset, m.
    pub history_max_abs_lateral_m: f64,
    /// When the time history left what the contact models (a wheel climbed its flange or
    /// lifted), s: the history is then drawn up to just before it. `None` for a whole run.
    pub history_left_geometry_at_s: Option<f64>,
}

/// Speeds of the diagram, as fractions of the linear critical speed.
const FRACTIONS: [f64; 9] = [0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15, 1.2];

/// The section and its two figures; `None` when the bogie has no linear critical speed in
/// 1–300 m/s (nothing to look for).
pub fn hunting_section(
    model: &Model,
) -> Result<Option<(HuntingSection, Vec<Figure>)>, SimulationError> {
    let Ok(report) = StabilityReport::compute(model, &StabilityRequest::new(StabilityModel::Bogie))
    else {
        return Ok(None);
    };
    let Some(vc) = report.critical_speed_m_s else {
        return Ok(None);
    };
    let elastic_vc = elastic_critical_speed(model);
    let settings = RunSettings::new(StabilityModel::Bogie, 5e-3, 8.0);
    let speeds: Vec<f64> = FRACTIONS.iter().map(|f| f * vc).collect();
    let runs = hunting::bifurcation(model, &settings, &speeds)?;
    let nonlinear = hunting::persisting_from(&runs);
    let v = 1.1 * vc;
    let history_run = |duration_s: f64| WheelsetRun {
        speed_m_s: v,
        speed_to_m_s: None,
        duration_s,
        initial_lateral_m: 5e-4,
        output_step_s: 0.01,
        options: settings.options,
    };
    let (history, left_at) =
        match simulate_system(model, StabilityModel::Bogie, &history_run(6.0), &|_| {}) {
            Ok(h) => (h, None),
            // A run that leaves the contact geometry is drawn up to just before it left.
            Err(e) => match hunting::left_geometry_at(&e) {
                Some(t) if t > 0.1 => {
                    let h = simulate_system(
                        model,
                        StabilityModel::Bogie,
                        &history_run(0.98 * t),
                        &|_| {},
                    )?;
                    (h, Some(t))
                }
                _ => return Err(e),
            },
        };
    let diagram = bifurcation_figure(&runs, vc, elastic_vc);
    let (i1, i2) = (history.wheelsets[0].0, history.wheelsets[1].0);
    let trace = |i: usize| -> Vec<(f64, f64)> {
        history
            .time_s
            .iter()
            .zip(&history.states)
            .map(|(t, s)| (*t, s[i] * 1e3))
            .collect()
    };
    let max_abs = history
        .states
        .iter()
        .map(|s| s[i1].abs())
        .fold(0.0, f64::max);
    let time = Figure {
        id: "hunting_history".into(),
        title: format!("Bogie hunting at {v:.1} m/s (1.1 × Vc) from y(0) = 0.5 mm"),
        x_label: "t [s]".into(),
        y_label: "y [mm]".into(),
        log_x: false,
        series: vec![
            Series::new("leading wheelset", trace(i1), Colour::Cycle(0), Line::Solid),
            Series::new(
                "trailing wheelset",
                trace(i2),
                Colour::Cycle(1),
                Line::Solid,
            ),
        ],
        columns: "time_s,lateral_mm".into(),
        y_range: None,
        note: None,
    };
    Ok(Some((
        HuntingSection {
            linear_critical_speed_m_s: vc,
            elastic_linear_critical_speed_m_s: elastic_vc,
            runs,
            nonlinear_critical_speed_m_s: nonlinear,
            history_speed_m_s: v,
            history_max_abs_lateral_m: max_abs,
            history_left_geometry_at_s: left_at,
        },
        vec![diagram, time],
    )))
}

/// The bogie's critical speed of the elastic linearisation where `model` runs in elastic
/// contact but linearises the geometry (m/s; `None` otherwise or where there is none).
fn elastic_critical_speed(model: &Model) -> Option<f64> {
    use crate::config::Linearisation;
    let config = model.config();
    if model.elastic().is_none() || config.contact.linearisation != Linearisation::Geometry {
        return None;
    }
    let mut elastic = config.clone();
    elastic.contact.linearisation = Linearisation::Elastic;
    let m = Model::sharing(elastic, model);
    StabilityReport::compute(&m, &StabilityRequest::new(StabilityModel::Bogie))
        .ok()?
        .critical_speed_m_s
}

/// The bifurcation diagram: each run's amplitude against its speed, the linear critical speed
/// `vc` (m/s) marked, and the elastic linearisation's `elastic_vc` where there is one.
fn bifurcation_figure(runs: &[Amplitude], vc: f64, elastic_vc: Option<f64>) -> Figure {
    let top = runs.iter().map(|p| p.amplitude_m).fold(0.0f64, f64::max) * 1e3;
    let mut marks = vec![Series::new(
        "linear critical speed",
        vec![(vc, 0.0), (vc, top.max(1.0))],
        Colour::Limit,
        Line::Dashed,
    )];
    if let Some(v) = elastic_vc {
        marks.push(Series::new(
            "linear critical speed, elastic contact",
            vec![(v, 0.0), (v, top.max(1.0))],
            Colour::Limit,
            Line::Dotted,
        ));
    }
    Figure {
        id: "hunting_bifurcation".into(),
        title: match elastic_vc {
            Some(v) => format!(
                "Bogie hunting: limit-cycle amplitude versus V (linear Vc {vc:.1} m/s; elastic contact's {v:.1} m/s)"
            ),
            None => {
                format!("Bogie hunting: limit-cycle amplitude versus V (linear Vc {vc:.1} m/s)")
            }
        },
        x_label: "V [m/s]".into(),
        y_label: "largest |y| of the last quarter [mm]".into(),
        log_x: false,
        series: std::iter::once(Series::new(
            "leading wheelset",
            runs.iter()
                .map(|p| (p.speed_m_s, p.amplitude_m * 1e3))
                .collect(),
            Colour::Cycle(0),
            Line::Solid,
        ))
        .chain(marks)
        .collect(),
        columns: "speed_m_s,amplitude_mm".into(),
        y_range: None,
        note: None,
    }
}
