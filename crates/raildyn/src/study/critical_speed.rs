//! The nonlinear critical speed as a whole answer (`raildyn critical-speed`, the Python
//! package's `critical_speed`): the linear critical speed, the speeds around it the method
//! runs at (by default 0.6–1.2 × the linear one), and the method's result
//! (`analysis::hunting`).

use crate::analysis::hunting::{self, Amplitude, DisturbanceResult, RampResult, RunSettings};
use crate::analysis::simulation::SimulationError;
use crate::invalid::InvalidInput;
use crate::model::Model;
use crate::study::stability_report::{StabilityReport, StabilityReportError, StabilityRequest};
use crate::vehicle::StabilityModel;
use serde::Serialize;

/// The method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// One run with the speed falling ([`hunting::ramp`]).
    Ramp,
    /// Bisection on the decay of a disturbance ([`hunting::initial_disturbance`]).
    Disturbance,
    /// Constant-speed runs ([`hunting::bifurcation`]).
    Bifurcation,
}

impl Method {
    /// `ramp`, `disturbance` or `bifurcation`.
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "ramp" => Some(Self::Ramp),
            "disturbance" => Some(Self::Disturbance),
            "bifurcation" => Some(Self::Bifurcation),
            _ => None,
        }
    }
}

/// What to run; `None` fields take their defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalSpeedRequest {
    /// The model.
    pub model: StabilityModel,
    /// The method.
    pub method: Method,
    /// Upper speed, m/s (default 1.2 × the linear critical speed).
    pub speed_from_m_s: Option<f64>,
    /// Lower speed, m/s (default 0.6 × the linear critical speed).
    pub speed_to_m_s: Option<f64>,
    /// The bifurcation diagram's speeds, m/s (default 13 over the two speeds above).
    pub speeds: Option<Vec<f64>>,
    /// The ramp's time, or each run's, s (default 60 for the ramp, 10 for the others).
    pub duration_s: Option<f64>,
    /// The leading wheelset's initial lateral displacement, m (default 5 mm; 1 mm for the
    /// disturbance method).
    pub initial_lateral_m: Option<f64>,
    /// The ramp's threshold on |y|, m.
    pub threshold_m: f64,
    /// The disturbance method's bracket width, m/s.
    pub tolerance_m_s: f64,
}

impl CriticalSpeedRequest {
    /// The defaults of `method` on `model` (threshold 0.5 mm, bracket 0.25 m/s).
    pub fn new(model: StabilityModel, method: Method) -> Self {
        Self {
            model,
            method,
            speed_from_m_s: None,
            speed_to_m_s: None,
            speeds: None,
            duration_s: None,
            initial_lateral_m: None,
            threshold_m: 5e-4,
            tolerance_m_s: 0.25,
        }
    }
}

/// The answer (SI units).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NonlinearCriticalSpeed {
    /// The model's name.
    pub model: String,
    /// The method.
    pub method: Method,
    /// The linear model's critical speed (1–300 m/s), m/s.
    pub linear_critical_speed_m_s: Option<f64>,
    /// Whether that linear model is the elastic linearisation (`contact.linearisation =
    /// "elastic"`, docs/model.md §13.6) rather than the contact geometry's.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub elastic_linearisation: bool,
    /// The method's critical speed, m/s.
    pub nonlinear_critical_speed_m_s: Option<f64>,
    /// Upper speed used, m/s.
    pub speed_from_m_s: f64,
    /// Lower speed used, m/s.
    pub speed_to_m_s: f64,
    /// Time of the ramp or of each run, s.
    pub duration_s: f64,
    /// Initial lateral displacement, m.
    pub initial_lateral_m: f64,
    /// The ramp's result.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ramp: Option<RampResult>,
    /// The disturbance method's result.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub disturbance: Option<DisturbanceResult>,
    /// The bifurcation diagram's runs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bifurcation: Option<Vec<Amplitude>>,
}

/// Why there is no answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CriticalSpeedError {
    /// A request outside its range, or defaults that need a linear critical speed there is
    /// none of.
    #[error(transparent)]
    Invalid(#[from] InvalidInput),
    /// The linear model.
    #[error(transparent)]
    Stability(#[from] StabilityReportError),
    /// A run.
    #[error(transparent)]
    Simulation(#[from] SimulationError),
}

/// Runs the request on an assembled model.
pub fn nonlinear_critical_speed(
    model: &Model,
    req: &CriticalSpeedRequest,
) -> Result<NonlinearCriticalSpeed, CriticalSpeedError> {
    let linear =
        StabilityReport::compute(model, &StabilityRequest::new(req.model))?.critical_speed_m_s;
    let around = |given: Option<f64>, name: &'static str, f: f64| match (given, linear) {
        (Some(v), _) if v.is_finite() && v > 0.0 => Ok(v),
        (Some(v), _) => Err(InvalidInput::new(
            name,
            v,
            "must be a positive speed in m/s",
        )),
        (None, Some(vc)) => Ok(f * vc),
        (None, None) => Err(InvalidInput::new(
            name,
            "none",
            "the linear model has no critical speed in 1–300 m/s to place the speeds around: give them",
        )),
    };
    let from = around(req.speed_from_m_s, "speed_from_m_s", 1.2)?;
    let to = around(req.speed_to_m_s, "speed_to_m_s", 0.6)?;
    if to >= from {
        return Err(InvalidInput::new("speed_to_m_s", to, "must lie below speed_from_m_s").into());
    }
    let duration = req.duration_s.unwrap_or(match req.method {
        Method::Ramp => 60.0,
        _ => 10.0,
    });
    if !(duration.is_finite() && duration > 0.0) {
        return Err(InvalidInput::new("duration_s", duration, "must be positive").into());
    }
    let d = req.initial_lateral_m.unwrap_or(match req.method {
        Method::Disturbance => 1e-3,
        _ => 5e-3,
    });
    let settings = RunSettings::new(req.model, d, duration);
    let mut out = NonlinearCriticalSpeed {
        model: req.model.as_str().to_string(),
        method: req.method,
        linear_critical_speed_m_s: linear,
        elastic_linearisation: model.config().contact.linearisation
            != crate::config::Linearisation::Geometry
            && model.elastic().is_some(),
        nonlinear_critical_speed_m_s: None,
        speed_from_m_s: from,
        speed_to_m_s: to,
        duration_s: duration,
        initial_lateral_m: d,
        ramp: None,
        disturbance: None,
        bifurcation: None,
    };
    match req.method {
        Method::Ramp => {
            let r = hunting::ramp(model, &settings, from, to, req.threshold_m)?;
            out.nonlinear_critical_speed_m_s = r.critical_speed_m_s;
            out.ramp = Some(r);
        }
        Method::Disturbance => {
            let r = hunting::initial_disturbance(model, &settings, to, from, req.tolerance_m_s)?;
            out.nonlinear_critical_speed_m_s = r.critical_speed_m_s;
            out.disturbance = Some(r);
        }
        Method::Bifurcation => {
            let speeds: Vec<f64> = match &req.speeds {
                Some(s) => {
                    if let Some(v) = s.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
                        return Err(InvalidInput::new(
                            "speeds",
                            *v,
                            "must be positive speeds in m/s",
                        )
                        .into());
                    }
                    if s.is_empty() || s.len() > 10_000 {
                        return Err(InvalidInput::new("speeds", s.len(), "give 1 … 10 000").into());
                    }
                    s.clone()
                }
                None => (0..13)
                    .map(|i| to + (from - to) * i as f64 / 12.0)
                    .collect(),
            };
            let points = hunting::bifurcation(model, &settings, &speeds)?;
            out.nonlinear_critical_speed_m_s = hunting::persisting_from(&points);
            out.bifurcation = Some(points);
        }
    }
    Ok(out)
}
