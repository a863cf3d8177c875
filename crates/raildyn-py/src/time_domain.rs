//! The time domain from Python: `simulate` (the series as arrays) and `critical_speed`, as
//! `raildyn simulate` and `raildyn critical-speed` run them.

use crate::analyses::stability_model;
use crate::config::PyConfig;
use crate::convert::one;
use crate::errors;
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLike1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use raildyn::analysis::simulation::{
    SimulationError, SystemHistory, TrackInput, WheelsetRun, simulate_on_track_until_stopped,
};
use raildyn::model;
use raildyn::numerics::ode::OdeOptions;
use raildyn::vehicle::StabilityModel;

/// Nonlinear time-domain run, as ``raildyn simulate``: ``model`` (the free
/// or restrained wheelset, the bogie or the 17-DOF vehicle, the wheelsets by their nonlinear
/// equations) at the constant speed ``speed_m_s`` (m/s; default ``operation.speed_m_s``) for
/// ``duration_s`` (s), the first wheelset starting ``initial_lateral_m`` (m) off centre,
/// sampled every ``output_step_s`` (s), Dormand–Prince 5(4) at relative tolerance ``rtol``;
/// with ``speed_to_m_s`` (m/s) the speed imposed changes linearly from ``speed_m_s`` to it over
/// the run (a ramp); ``irregularities`` is a CSV of the track's lateral alignment and
/// optionally its cross level, gauge and vertical level
/// (``s_m,lateral_m[,cross_level_m][,gauge_m][,vertical_m]``, as ``raildyn simulate
/// --irregularities``; the gauge on real profiles in elastic contact only; a vertical level
/// adds the bogie frames' and the body's bounce and pitch);
/// ``spectrum="ore-b176-high"`` generates the lateral alignment instead from ORE B176's
/// high-level density with the phases of ``seed`` (3–150 m waves, as ``raildyn simulate
/// --spectrum``). ``scenario="curve"`` runs
/// through a curve entry: ``tangent_m`` (m) of straight track, a clothoid of ``transition_m``
/// (m) over which curvature and cant rise linearly, then the circular curve of the config's
/// ``track.curve_radius_m`` with ``track.cant_m`` (``raildyn simulate --scenario curve``).
/// ``integrator`` is ``"auto"`` (Dormand–Prince 5(4), the rest of the run by BDF where it turns
/// stiff with steps below 0.1 ms, as ``raildyn simulate``), ``"dopri5"`` (Dormand–Prince
/// throughout) or ``"bdf"`` (diffsol's implicit BDF throughout: far fewer evaluations on stiff,
/// smooth runs).
/// Returns a dict: ``series`` (``time_s``, ``distance_m``, ``speed_m_s`` and every column of
/// ``raildyn simulate --format csv``, ``wheelset1.lateral_m`` …, each a float64 array),
/// ``summary`` (growth or decay, amplitude, frequency), ``forces`` (per wheelset from the
/// front: ``max_y_over_q``, ``max_abs_sum_y_n`` (N), ``max_unloading``,
/// ``flange_contact_from_s`` (s, or None), ``flange_contact_share``), ``vertical`` (over a
/// vertical level, per body with bounce and pitch: ``body``, ``max_abs_bounce_m``,
/// ``max_abs_pitch_rad``; empty without) and ``statistics`` (steps, rejected steps,
/// evaluations). A run that stops before its end (a wheel lifts or climbs its flange, the elastic balance
/// fails, the contact geometry is left) raises ``ConvergenceError``; with
/// ``until_stopped=True`` it returns its samples before the stop instead, with ``stopped``
/// (``time_s`` of the last sample, ``reason``; ``None`` for a whole run) and zero statistics.
#[pyfunction]
#[pyo3(signature = (config, model = None, speed_m_s = None, duration_s = 5.0, initial_lateral_m = 0.001, output_step_s = 0.005, rtol = 1e-6, speed_to_m_s = None, irregularities = None, scenario = "tangent", tangent_m = 20.0, transition_m = 60.0, integrator = "auto", spectrum = None, seed = 1, until_stopped = false))]
#[allow(clippy::too_many_arguments)]
pub fn simulate<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyConfig>,
    model: Option<&str>,
    speed_m_s: Option<f64>,
    duration_s: f64,
    initial_lateral_m: f64,
    output_step_s: f64,
    rtol: f64,
    speed_to_m_s: Option<f64>,
    irregularities: Option<std::path::PathBuf>,
    scenario: &str,
    tangent_m: f64,
    transition_m: f64,
    integrator: &str,
    spectrum: Option<&str>,
    seed: u64,
    until_stopped: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let method = raildyn::numerics::ode::Method::parse(integrator).ok_or_else(|| {
        errors::input(format!(
            "integrator = {integrator:?}: must be \"auto\", \"dopri5\" or \"bdf\""
        ))
    })?;
    let which = stability_model(model, StabilityModel::FreeWheelset, &config.get().config)?;
    let track = &config.get().config.track;
    let layout = scenario_layout(scenario, tangent_m, transition_m, track)?;
    let alignment = match &irregularities {
        Some(path) => Some(
            raildyn::track::irregularity::LateralAlignment::parse(
                &raildyn::text_file::read(path).map_err(errors::input)?,
            )
            .map_err(|e| errors::input(format!("{}: {e}", path.display())))?,
        ),
        None => None,
    };
    let cfg = model::time_domain_config(config.get().config.clone(), which);
    if !(rtol.is_finite() && rtol > 1e-14 && rtol < 0.1) {
        return Err(errors::input(format!(
            "rtol = {}: must lie in (1e-14, 0.1)",
            raildyn::invalid::number(rtol)
        )));
    }
    let speeds = [("speed_m_s", speed_m_s), ("speed_to_m_s", speed_to_m_s)];
    errors::check_speeds(&cfg, &speeds)?;
    let speed = speed_m_s.unwrap_or(cfg.operation.speed_m_s);
    let run = WheelsetRun {
        speed_m_s: speed,
        speed_to_m_s,
        duration_s,
        initial_lateral_m,
        output_step_s,
        options: OdeOptions {
            rtol,
            method,
            ..OdeOptions::default()
        },
    };
    let alignment = alignment_of(alignment, spectrum, &run, seed)?;
    let (history, stopped) = crate::interrupt::interruptible(py, || {
        let m = model::Model::new(cfg).map_err(|e| errors::input(e.to_string()))?;
        let track = TrackInput {
            layout: layout.as_ref(),
            alignment: alignment.as_ref(),
        };
        let outcome = simulate_on_track_until_stopped(&m, which, &run, track, &|_| {})
            .map_err(|e| errors::input(e.to_string()))?;
        match outcome.stopped {
            Some(e) if !until_stopped || outcome.history.time_s.is_empty() => Err(
                errors::convergence(SimulationError::Integration(e).to_string()),
            ),
            stopped => Ok((outcome.history, stopped.map(|e| e.to_string()))),
        }
    })??;
    let series = series(py, &history)?;
    let d = PyDict::new(py);
    d.set_item("model", which.as_str())?;
    d.set_item("speed_m_s", speed)?;
    d.set_item("duration_s", duration_s)?;
    d.set_item("initial_lateral_m", initial_lateral_m)?;
    d.set_item("series", series)?;
    d.set_item("summary", one(py, &history.summary())?)?;
    d.set_item("forces", one(py, &history.force_summaries())?)?;
    d.set_item("vertical", one(py, &history.vertical_maxima())?)?;
    d.set_item("statistics", one(py, &history.statistics)?)?;
    if until_stopped {
        let stop = match stopped {
            Some(reason) => {
                let s = PyDict::new(py);
                s.set_item("time_s", history.time_s.last().copied())?;
                s.set_item("reason", reason)?;
                s.into_any()
            }
            None => py.None().into_bound(py),
        };
        d.set_item("stopped", stop)?;
    }
    Ok(d.into_any())
}

/// The alignment read from a file, or generated from `spectrum` over the run's distance.
fn alignment_of(
    alignment: Option<raildyn::track::irregularity::LateralAlignment>,
    spectrum: Option<&str>,
    run: &WheelsetRun,
    seed: u64,
) -> PyResult<Option<raildyn::track::irregularity::LateralAlignment>> {
    Ok(match (alignment, spectrum) {
        (Some(_), Some(_)) => {
            return Err(errors::input(
                "irregularities and spectrum: give one of them".to_string(),
            ));
        }
        (None, Some("ore-b176-high")) => {
            use raildyn::track::spectrum::{ORE_B176_HIGH_ALIGNMENT, Realisation};
            Some(
                Realisation::new(run.distance_at(run.duration_s) + 1.0, seed)
                    .alignment(&ORE_B176_HIGH_ALIGNMENT)
                    .map_err(|e| errors::input(e.to_string()))?,
            )
        }
        (None, Some(other)) => {
            return Err(errors::input(format!(
                "spectrum = {other:?}: must be \"ore-b176-high\""
            )));
        }
        (a, None) => a,
    })
}

/// The layout of `scenario` (`None`: straight track).
fn scenario_layout(
    scenario: &str,
    tangent_m: f64,
    transition_m: f64,
    track: &raildyn::config::Track,
) -> PyResult<Option<raildyn::track::layout::TrackLayout>> {
    Ok(match scenario {
        "tangent" => None,
        "curve" => Some(
            raildyn::track::layout::TrackLayout::curve_entry(
                tangent_m,
                transition_m,
                track.curve_radius_m,
                track.cant_m,
            )
            .map_err(|e| errors::input(e.to_string()))?,
        ),
        other => {
            return Err(errors::input(format!(
                "scenario = {other:?}: must be \"tangent\" or \"curve\""
            )));
        }
    })
}

/// The run's columns as a dict of float64 arrays, `time_s`, `distance_m`, `speed_m_s`, then
/// [`SystemHistory::columns`].
fn series<'py>(py: Python<'py>, history: &SystemHistory) -> PyResult<Bound<'py, PyDict>> {
    let series = PyDict::new(py);
    series.set_item("time_s", history.time_s.clone().into_pyarray(py))?;
    series.set_item("distance_m", history.distance_m.clone().into_pyarray(py))?;
    series.set_item("speed_m_s", history.speed_m_s.clone().into_pyarray(py))?;
    let n_states = history.states.first().map_or(0, Vec::len);
    let columns = history.columns();
    let (states, forces) = columns.split_at(n_states.min(columns.len()));
    for (j, name) in states.iter().enumerate() {
        let col: Vec<f64> = history.states.iter().map(|s| s[j]).collect();
        series.set_item(name, col.into_pyarray(py))?;
    }
    // Each wheelset's record field by field (its fields are the columns' names after
    // `wheelsetN.`).
    let fields = raildyn::analysis::simulation::WheelsetRecord::FIELDS.len();
    for (j, name) in forces.iter().enumerate() {
        let (n, f) = (j / fields, j % fields);
        let col: Vec<f64> = history
            .wheel_forces
            .iter()
            .map(|w| w.get(n).map_or(f64::NAN, |r| r.field(f)))
            .collect();
        series.set_item(name, col.into_pyarray(py))?;
    }
    Ok(series)
}

/// The nonlinear critical speed by time-domain runs, as ``raildyn critical-speed``: ``method``
/// ``"ramp"`` (one run with V falling from ``speed_from_m_s`` to ``speed_to_m_s`` over
/// ``duration_s``; the speed of the last swing of |y| ≥ ``threshold_m``), ``"disturbance"``
/// (bisection to ``tolerance_m_s`` for the speed above which ``initial_lateral_m`` does not
/// decay in ``duration_s``) or ``"bifurcation"`` (the limit-cycle amplitude at each of
/// ``speeds``), on ``model`` (default the bogie). Speeds in m/s (default 1.2 and 0.6 × the
/// linear critical speed), lengths in m, times in s. Returns the keys of
/// ``raildyn critical-speed --format json``: ``linear_critical_speed_m_s``,
/// ``nonlinear_critical_speed_m_s`` and the method's runs.
#[pyfunction]
#[pyo3(signature = (config, method = "ramp", model = None, speed_from_m_s = None, speed_to_m_s = None, speeds = None, duration_s = None, initial_lateral_m = None, threshold_m = 5e-4, tolerance_m_s = 0.25))]
#[allow(clippy::too_many_arguments)]
pub fn critical_speed<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyConfig>,
    method: &str,
    model: Option<&str>,
    speed_from_m_s: Option<f64>,
    speed_to_m_s: Option<f64>,
    speeds: Option<PyArrayLike1<'py, f64, AllowTypeChange>>,
    duration_s: Option<f64>,
    initial_lateral_m: Option<f64>,
    threshold_m: f64,
    tolerance_m_s: f64,
) -> PyResult<Bound<'py, PyAny>> {
    use raildyn::study::critical_speed::{
        CriticalSpeedError, CriticalSpeedRequest, Method, nonlinear_critical_speed,
    };
    let which = stability_model(model, StabilityModel::Bogie, &config.get().config)?;
    let method = Method::parse(method).ok_or_else(|| {
        errors::input(format!(
            "method = {method:?}: one of \"ramp\", \"disturbance\", \"bifurcation\""
        ))
    })?;
    let cfg = model::time_domain_config(config.get().config.clone(), which);
    errors::check_speeds(
        &cfg,
        &[
            ("speed_from_m_s", speed_from_m_s),
            ("speed_to_m_s", speed_to_m_s),
        ],
    )?;
    let speeds = speeds.map(|s| s.as_array().to_vec());
    for &v in speeds.iter().flatten() {
        errors::check_speeds(&cfg, &[("speeds", Some(v))])?;
    }
    let request = CriticalSpeedRequest {
        model: which,
        method,
        speed_from_m_s,
        speed_to_m_s,
        speeds,
        duration_s,
        initial_lateral_m,
        threshold_m,
        tolerance_m_s,
    };
    let report = crate::interrupt::interruptible(py, || {
        let m = model::Model::new(cfg).map_err(|e| errors::input(e.to_string()))?;
        nonlinear_critical_speed(&m, &request).map_err(|e| match e {
            CriticalSpeedError::Simulation(SimulationError::Integration(_)) => {
                errors::convergence(e.to_string())
            }
            other => errors::input(other.to_string()),
        })
    })??;
    one(py, &report)
}
