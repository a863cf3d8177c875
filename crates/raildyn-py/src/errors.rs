//! The exceptions: every refusal of an input is an `InputError` (a `ValueError`), a refused
//! configuration key a `ConfigError` carrying the key, the value and the rule, a solver that did
//! not converge a `ConvergenceError` (a `RuntimeError`).

use pyo3::exceptions::{PyException, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use raildyn::config::{ConfigError as LibConfigError, Location};

pyo3::create_exception!(
    raildyn,
    RaildynError,
    PyException,
    "Any error of raildyn that is neither a bad input nor a solver failure."
);
pyo3::create_exception!(
    raildyn,
    InputError,
    PyValueError,
    "An input raildyn refuses (a ValueError): the message names the input and the rule."
);
pyo3::create_exception!(
    raildyn,
    ConfigError,
    InputError,
    "A configuration key refused: attributes `key`, `value`, `rule` and `line` (None where \
     they do not apply), and the message as `raildyn --set` prints it."
);
pyo3::create_exception!(
    raildyn,
    ConvergenceError,
    PyRuntimeError,
    "A solver that did not converge (a RuntimeError): the message says where it stopped."
);

/// An input refused, with its message.
pub fn input(message: impl Into<String>) -> PyErr {
    InputError::new_err(message.into())
}

/// Speeds given to a call (`speed_m_s` and its kin), each checked by the range of
/// `operation.speed_m_s`, as `raildyn`'s options are: an `InputError` naming the argument.
pub fn check_speeds(cfg: &raildyn::config::Config, given: &[(&str, Option<f64>)]) -> PyResult<()> {
    for &(name, v) in given {
        if let Some(v) = v {
            cfg.with(raildyn::config::Param::OperationSpeedMS, v)
                .map_err(|e| input(format!("{name} = {v}: {}", e.report(None))))?;
        }
    }
    Ok(())
}

/// A solver that did not converge.
pub fn convergence(message: impl Into<String>) -> PyErr {
    ConvergenceError::new_err(message.into())
}

/// A configuration error as a `ConfigError` with its key, value, rule and line.
pub fn config(py: Python<'_>, e: &LibConfigError, file: Option<&str>) -> PyErr {
    let message = match e.location() {
        // `with_` goes through the `--set` path; the Python user did not write `--set`.
        Location::Override(_) => e.to_string(),
        _ => e.report(file),
    };
    let err = ConfigError::new_err(message);
    let value = err.value(py);
    let (key, val, rule) = match e {
        LibConfigError::Invalid { input, .. } => (
            Some(input.name.to_string()),
            Some(input.value.clone()),
            Some(input.rule.to_string()),
        ),
        LibConfigError::Type { key, message, .. } => {
            (Some(key.clone()), None, Some(message.clone()))
        }
        LibConfigError::Override { arg, reason } => (None, Some(arg.clone()), Some(reason.clone())),
        other => (other.key().map(str::to_string), None, None),
    };
    let line = match e.location() {
        Location::Line(n) | Location::FileLine { line: n, .. } => Some(n),
        _ => None,
    };
    // Setting attributes on a fresh exception instance does not fail.
    let _ = value.setattr("key", key);
    let _ = value.setattr("value", val);
    let _ = value.setattr("rule", rule);
    let _ = value.setattr("line", line);
    err
}
