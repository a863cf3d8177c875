//! The analyses: each takes a `Config` and NumPy arrays, computes with the GIL released, and
//! returns the CLI's JSON keys as a dict (arrays where the call was vectorised).

use crate::config::PyConfig;
use crate::convert::{many, one};
use crate::errors;
use numpy::{AllowTypeChange, Complex64, IntoPyArray, PyArrayLike1, PyArrayLike2};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyInt};
use raildyn::analysis::CurvingError;
use raildyn::analysis::curving;
use raildyn::contact::conicity::{ConicityMethod, DeltaR};
use raildyn::creep::{CreepError, CreepInput};
use raildyn::model;
use raildyn::study::stability_report::{StabilityReport, StabilityReportError, StabilityRequest};
use raildyn::track::GRAVITY_M_S2;
use raildyn::vehicle::StabilityModel;

fn finite(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(errors::input(format!(
            "{name} = {v}: must be a finite number"
        )))
    }
}

pub(crate) fn curving_error(e: CurvingError, at: &str) -> PyErr {
    match e {
        CurvingError::NoConvergence { .. } => errors::convergence(format!("{at}{e}")),
        other => errors::input(format!("{at}{other}")),
    }
}

/// The model an analysis of `config` runs: `name` (or `default`) for the paper's vehicles, the
/// configured vehicle whole for a preset or a description (`model::analysed_model`).
pub(crate) fn stability_model(
    name: Option<&str>,
    default: StabilityModel,
    config: &raildyn::config::Config,
) -> PyResult<StabilityModel> {
    let requested = match name {
        None => None,
        Some(n) => Some(StabilityModel::parse(n).ok_or_else(|| {
            errors::input(format!(
                "model = {n:?}: one of \"free-wheelset\", \"restrained-wheelset\", \"bogie\", \"vehicle\""
            ))
        })?),
    };
    raildyn::model::analysed_model(config, requested, default)
        .map_err(|e| errors::input(format!("model = {name:?}: {e}")))
}

/// The contact geometry of ``config``'s model at each lateral displacement ``y_m`` (m, +y to
/// the left; an array-like of numbers) and the yaw ``yaw_rad`` (rad): a dict with the keys of
/// ``raildyn contact --format json``'s rows — ``y_m``, ``roll_rad``, ``centre_height_m``,
/// ``delta_r_m`` (r1 − r2, m) and per wheel (``left``, ``right``) the rolling radius (m),
/// contact angle (rad), contact positions (m) and curvatures (1/m) — each a float64 array of
/// ``len(y_m)``, and ``model``, the geometry's name.
#[pyfunction]
#[pyo3(signature = (config, y_m, yaw_rad = 0.0))]
pub fn contact_table<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyConfig>,
    y_m: PyArrayLike1<'py, f64, AllowTypeChange>,
    yaw_rad: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let cfg = config.get();
    let ys: Vec<f64> = y_m.as_array().to_vec();
    if ys.is_empty() {
        return Err(errors::input(
            "y_m is empty: give at least one displacement",
        ));
    }
    for (i, &y) in ys.iter().enumerate() {
        finite(&format!("y_m[{i}]"), y)?;
    }
    if !(yaw_rad.is_finite() && yaw_rad.abs() < 0.5) {
        return Err(errors::input(format!(
            "yaw_rad = {yaw_rad}: must be a finite angle below 0.5 rad"
        )));
    }
    let (rows, name) = py.detach(|| -> PyResult<_> {
        let m = cfg.model()?;
        let rows = raildyn::contact::contact_table(m.geometry().as_ref(), &ys, yaw_rad)
            .map_err(|e| errors::input(format!("{e} (model {})", m.geometry().name())))?;
        Ok((rows, m.geometry().name()))
    })?;
    let out = many(py, &rows)?;
    out.set_item("model", name)?;
    Ok(out)
}

/// The creep forces of ``config``'s law (``creep.law``: linear, shen-hedrick-elkins, polach,
/// fastsim) at one contact for each row of ``creepages``, an (n, 3) array of (ξ, η, φ in 1/m).
/// The contact is the configured centred wheel's (Hertz ellipse from its curvatures A, B in
/// 1/m and the load N = W·g / (2 cos δ0) in N) unless ``a_per_m``, ``b_per_m`` and
/// ``normal_load_n`` are given; ``speed_m_s`` (m/s) is the rolling speed of Polach's falling
/// friction. Returns a dict: ``law``, ``normal_load_n``, ``friction_coefficient``,
/// ``ellipse`` (``a_m``, ``b_m``, ``max_pressure_pa``, ``approach_m``, …), ``coefficients``
/// (f11 … f33 in N and N·m), and ``fx_n``, ``fy_n`` (N), ``mz_n_m`` (N·m) as arrays of n.
#[pyfunction]
#[pyo3(signature = (config, creepages, speed_m_s = 30.0, normal_load_n = None, a_per_m = None, b_per_m = None))]
pub fn creep<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyConfig>,
    creepages: PyArrayLike2<'py, f64, AllowTypeChange>,
    speed_m_s: f64,
    normal_load_n: Option<f64>,
    a_per_m: Option<f64>,
    b_per_m: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let cfg = config.get();
    let c = creepages.as_array();
    if c.ncols() != 3 {
        return Err(errors::input(format!(
            "creepages has shape {:?}: expected (n, 3) rows of (ξ, η, φ in 1/m)",
            c.shape()
        )));
    }
    let rows: Vec<[f64; 3]> = c.rows().into_iter().map(|r| [r[0], r[1], r[2]]).collect();
    let out = py.detach(|| creep_forces(cfg, &rows, speed_m_s, normal_load_n, a_per_m, b_per_m))?;
    let d = PyDict::new(py);
    d.set_item(intern!(py, "law"), out.law)?;
    d.set_item(intern!(py, "normal_load_n"), out.normal_load_n)?;
    d.set_item(
        "friction_coefficient",
        cfg.config.creep.friction_coefficient,
    )?;
    d.set_item(intern!(py, "ellipse"), one(py, &out.mechanics.ellipse)?)?;
    d.set_item(
        intern!(py, "coefficients"),
        one(py, &out.mechanics.coefficients)?,
    )?;
    d.set_item(intern!(py, "fx_n"), out.fx.into_pyarray(py))?;
    d.set_item(intern!(py, "fy_n"), out.fy.into_pyarray(py))?;
    d.set_item(intern!(py, "mz_n_m"), out.mz.into_pyarray(py))?;
    Ok(d.into_any())
}

/// What [`creep`] computes, before any Python object is made.
pub(crate) struct CreepOut {
    law: &'static str,
    normal_load_n: f64,
    mechanics: model::ContactMechanics,
    fx: Vec<f64>,
    fy: Vec<f64>,
    mz: Vec<f64>,
}

/// The creep forces of `rows`: the law, the contact (given or the centred wheel's), each row
/// checked, then evaluated.
pub(crate) fn creep_forces(
    cfg: &PyConfig,
    rows: &[[f64; 3]],
    speed_m_s: f64,
    normal_load_n: Option<f64>,
    a_per_m: Option<f64>,
    b_per_m: Option<f64>,
) -> PyResult<CreepOut> {
    errors::check_speeds(&cfg.config, &[("speed_m_s", Some(speed_m_s))])?;
    let law = model::creep_law(&cfg.config).map_err(|e| errors::input(e.to_string()))?;
    let (a, b) = match (a_per_m, b_per_m) {
        (Some(a), Some(b)) => (a, b),
        (None, None) => {
            let m = cfg.model()?;
            let c = m
                .geometry()
                .evaluate(0.0, 0.0)
                .map_err(|e| errors::input(e.to_string()))?;
            let k = c.left.curvatures.ok_or_else(|| {
                errors::input(format!(
                    "contact model {} has no contact curvature: give a_per_m and b_per_m",
                    m.geometry().name()
                ))
            })?;
            (k.a_per_m(), k.b_per_m())
        }
        _ => return Err(errors::input("give both a_per_m and b_per_m, or neither")),
    };
    let n = match normal_load_n {
        Some(n) => n,
        None => {
            let w = cfg.config.wheelset.load_kg;
            if w <= 0.0 {
                return Err(errors::input("wheelset.load_kg is 0: give normal_load_n"));
            }
            w * GRAVITY_M_S2 / 2.0 / cfg.config.effective_contact_angle_rad().cos()
        }
    };
    let cm =
        model::contact_mechanics(&cfg.config, a, b, n).map_err(|e| errors::input(e.to_string()))?;
    let input = |c: &[f64; 3]| CreepInput {
        xi: c[0],
        eta: c[1],
        phi_per_m: c[2],
        normal_load_n: n,
        a_m: cm.ellipse.a_m,
        b_m: cm.ellipse.b_m,
        friction: cfg.config.creep.friction_coefficient,
        coefficients: cm.coefficients,
        speed_m_s,
    };
    for (i, r) in rows.iter().enumerate() {
        input(r).check().map_err(|e| match e {
            CreepError::Invalid(v) => errors::input(format!(
                "creepages[{i}]: {} = {}: {}",
                v.name, v.value, v.rule
            )),
            other => errors::input(format!("creepages[{i}]: {other}")),
        })?;
    }
    let mut fx = Vec::with_capacity(rows.len());
    let mut fy = Vec::with_capacity(rows.len());
    let mut mz = Vec::with_capacity(rows.len());
    for r in rows {
        let f = law.forces(&input(r));
        fx.push(f.fx_n);
        fy.push(f.fy_n);
        mz.push(f.mz_n_m);
    }
    Ok(CreepOut {
        law: law.name(),
        normal_load_n: n,
        mechanics: cm,
        fx,
        fy,
        mz,
    })
}

/// A scalar or an array-like of numbers.
enum Many {
    One(f64),
    Array(Vec<f64>),
}

fn scalar_or_array(name: &str, v: Option<&Bound<'_, PyAny>>, default: f64) -> PyResult<Many> {
    let Some(v) = v else {
        return Ok(Many::One(default));
    };
    if v.is_instance_of::<PyFloat>() || v.is_instance_of::<PyInt>() {
        return Ok(Many::One(v.extract()?));
    }
    let a: PyArrayLike1<'_, f64, AllowTypeChange> = v.extract().map_err(|_| {
        errors::input(format!(
            "{name}: a number or a one-dimensional array of numbers"
        ))
    })?;
    Ok(Many::Array(a.as_array().to_vec()))
}

/// Steady curving of ``config``'s bogie: the curve radius ``radius_m`` (m, positive for a
/// left-hand curve; default ``track.curve_radius_m``) at the speed ``speed_m_s`` (m/s; default
/// ``operation.speed_m_s``), with the cant that balances the centrifugal acceleration if
/// ``balanced`` (else ``track.cant_m``). One case gives a dict with the keys of
/// ``raildyn curve --format json``; arrays of radii and/or speeds (broadcast against each
/// other) give the same keys with an array (one value per case) at every numeric leaf. A case
/// that does not converge raises ``ConvergenceError`` naming it.
#[pyfunction]
#[pyo3(signature = (config, radius_m = None, speed_m_s = None, balanced = false))]
pub fn curve<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyConfig>,
    radius_m: Option<&Bound<'py, PyAny>>,
    speed_m_s: Option<&Bound<'py, PyAny>>,
    balanced: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let cfg = config.get();
    let m = cfg.model()?;
    let base = m.curve_case();
    let radii = scalar_or_array("radius_m", radius_m, base.radius_m)?;
    let speeds = scalar_or_array("speed_m_s", speed_m_s, base.speed_m_s)?;
    let given: &[f64] = match &speeds {
        Many::One(v) => std::slice::from_ref(v),
        Many::Array(a) => a,
    };
    for &v in given {
        errors::check_speeds(&cfg.config, &[("speed_m_s", Some(v))])?;
    }
    let bogie = cfg.bogie()?;
    let case_at = |r: f64, v: f64| {
        let mut case = base;
        case.radius_m = r;
        case.speed_m_s = v;
        if balanced {
            case.cant_m = case.balanced_cant_m(bogie.rail_centre_distance_m);
        }
        case
    };
    // A described vehicle (a preset, a description) is solved whole; the paper's by its bogie.
    let whole = !cfg.config.vehicle.is_paper();
    let vehicle = |case: &curving::CurveCase| {
        curving::solve_vehicle(m, raildyn::vehicle::StabilityModel::Vehicle, case)
    };
    let cases: Vec<(f64, f64)> = match (radii, speeds) {
        (Many::One(r), Many::One(v)) => {
            let case = case_at(r, v);
            if whole {
                let result = py
                    .detach(|| vehicle(&case))
                    .map_err(|e| curving_error(e, ""))?;
                return one(py, &result);
            }
            let result = py
                .detach(|| curving::solve(bogie, &case, None))
                .map_err(|e| curving_error(e, ""))?;
            return one(py, &result);
        }
        (Many::Array(r), Many::One(v)) => r.into_iter().map(|r| (r, v)).collect(),
        (Many::One(r), Many::Array(v)) => v.into_iter().map(|v| (r, v)).collect(),
        (Many::Array(r), Many::Array(v)) => {
            if r.len() != v.len() {
                return Err(errors::input(format!(
                    "radius_m has {} values and speed_m_s {}: give arrays of one length, or a number",
                    r.len(),
                    v.len()
                )));
            }
            r.into_iter().zip(v).collect()
        }
    };
    if cases.is_empty() {
        return Err(errors::input("no cases: the arrays are empty"));
    }
    let at = |i: usize, r: f64, v: f64| format!("case {i} (radius_m = {r}, speed_m_s = {v}): ");
    if whole {
        let results = py.detach(|| {
            cases
                .iter()
                .enumerate()
                .map(|(i, &(r, v))| {
                    vehicle(&case_at(r, v)).map_err(|e| curving_error(e, &at(i, r, v)))
                })
                .collect::<PyResult<Vec<_>>>()
        })?;
        return many(py, &results);
    }
    let results = py.detach(|| {
        cases
            .iter()
            .enumerate()
            .map(|(i, &(r, v))| {
                curving::solve(bogie, &case_at(r, v), None)
                    .map_err(|e| curving_error(e, &at(i, r, v)))
            })
            .collect::<PyResult<Vec<_>>>()
    })?;
    many(py, &results)
}

/// Linear stability of ``model`` (``"free-wheelset"``, the default, ``"restrained-wheelset"``,
/// ``"bogie"``, ``"vehicle"`` — the 17-DOF car; a configured vehicle, ``vehicle.preset`` or a
/// description, is analysed whole): the keys of ``raildyn stability --format json`` —
/// ``critical_speed_m_s`` (m/s, None when stable or unstable throughout
/// ``speed_min_m_s``–``speed_max_m_s``), ``hunting_frequency_hz``, ``instability``
/// (``"hunting"``/``"divergence"``), ``stable_throughout``, ``unstable_from_start``, and at
/// ``speed_m_s`` (default ``operation.speed_m_s``) ``eigenvalues`` as a complex128 array
/// (re in 1/s, im in rad/s) and ``modes`` (frequency, damping ratio and shape of each).
#[pyfunction]
#[pyo3(signature = (config, model = None, speed_m_s = None, speed_min_m_s = 1.0, speed_max_m_s = 300.0, grid = 40))]
pub fn stability<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyConfig>,
    model: Option<&str>,
    speed_m_s: Option<f64>,
    speed_min_m_s: f64,
    speed_max_m_s: f64,
    grid: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let cfg = config.get();
    let request = StabilityRequest {
        model: stability_model(model, StabilityModel::FreeWheelset, &cfg.config)?,
        speed_m_s,
        speed_min_m_s,
        speed_max_m_s,
        grid,
    };
    let report = py.detach(|| -> PyResult<_> {
        let m = cfg.model()?;
        StabilityReport::compute(m, &request).map_err(|e| match e {
            StabilityReportError::Stability(
                s @ raildyn::analysis::stability::StabilityError::Eigen { .. },
            ) => errors::convergence(s.to_string()),
            other => errors::input(other.to_string()),
        })
    })?;
    let out = one(py, &report)?;
    let eig: Vec<Complex64> = report
        .eigenvalues
        .iter()
        .map(|[re, im]| Complex64::new(*re, *im))
        .collect();
    out.set_item("eigenvalues", eig.into_pyarray(py))?;
    Ok(out)
}

/// EN 15302 equivalent conicity tan γe of a rolling-radius-difference function Δr(y) given as
/// arrays ``y_m`` (m, strictly ascending) and ``delta_r_m`` (m), at each amplitude in
/// ``amplitudes_m`` (m, positive): ``method`` ``"integration"`` (Annex B: integration of the
/// kinematic equation, Klingel's formula; about the centre where Δr rises through zero),
/// ``"harmonic"`` or ``"regression"`` (Annex C). A float64 array, NaN where the amplitude's
/// motion leaves the table.
#[pyfunction]
#[pyo3(signature = (y_m, delta_r_m, amplitudes_m, method = "integration"))]
pub fn conicity<'py>(
    py: Python<'py>,
    y_m: PyArrayLike1<'py, f64, AllowTypeChange>,
    delta_r_m: PyArrayLike1<'py, f64, AllowTypeChange>,
    amplitudes_m: PyArrayLike1<'py, f64, AllowTypeChange>,
    method: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let method = match method {
        "integration" => ConicityMethod::Integration,
        "harmonic" => ConicityMethod::Harmonic,
        "regression" => ConicityMethod::Regression,
        other => {
            return Err(errors::input(format!(
                "method = {other:?}: one of \"integration\", \"harmonic\", \"regression\""
            )));
        }
    };
    let (y, d) = (y_m.as_array(), delta_r_m.as_array());
    if y.len() != d.len() {
        return Err(errors::input(format!(
            "y_m has {} values and delta_r_m {}: one Δr per y",
            y.len(),
            d.len()
        )));
    }
    let points: Vec<(f64, f64)> = y.iter().copied().zip(d.iter().copied()).collect();
    let table = DeltaR::new(&points).map_err(|e| errors::input(e.to_string()))?;
    let amps: Vec<f64> = amplitudes_m.as_array().to_vec();
    for (i, &a) in amps.iter().enumerate() {
        if !(a.is_finite() && a > 0.0) {
            return Err(errors::input(format!(
                "amplitudes_m[{i}] = {a}: must be a positive amplitude in m"
            )));
        }
    }
    let out: Vec<f64> = py.detach(|| {
        amps.iter()
            .map(|&a| table.equivalent_conicity(a, method).unwrap_or(f64::NAN))
            .collect()
    });
    Ok(out.into_pyarray(py).into_any())
}

/// The paper's whole study on ``config``, written to the folder ``out_dir`` (created if
/// missing; files replaced atomically) as ``raildyn report --out`` writes it: index.html,
/// report.md, each figure as SVG, PNG and CSV. Returns a dict: ``index_html`` (the page's
/// path) and ``summary`` (what ``raildyn report`` prints).
#[pyfunction]
pub fn report<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyConfig>,
    out_dir: std::path::PathBuf,
) -> PyResult<Bound<'py, PyAny>> {
    let cfg = config.get();
    let written = crate::interrupt::interruptible(py, || {
        raildyn_report::report::write_report(&cfg.config, &out_dir)
    })?
    .map_err(|e| {
        if e.downcast_ref::<raildyn_report::UsageError>().is_some() {
            errors::input(e.to_string())
        } else {
            errors::RaildynError::new_err(format!("{e:#}"))
        }
    })?;
    let d = PyDict::new(py);
    d.set_item("index_html", written.index_html)?;
    d.set_item("summary", written.summary)?;
    Ok(d.into_any())
}
