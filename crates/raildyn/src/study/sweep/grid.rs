//! Parameter grids for sweeps: `key=start:stop:step` or `key=v1,v2,…`, expanded as a full grid
//! (the last parameter varies fastest). Each value is typed once, when the grid is parsed
//! ([`Assignment`]): a case is a list of typed changes of the base config, no text.

use crate::config::{Assignment, ConfigError};

/// One swept key with its values, as written and typed.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Dotted config key as written (`track.gauge_mm` for a key given in mm).
    pub key: String,
    /// Values, each as written after `key=`.
    pub values: Vec<String>,
    /// The values typed: one change of the config each.
    pub assignments: Vec<Assignment>,
}

/// A grid of parameters.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Grid {
    /// The parameters, outermost first.
    pub parameters: Vec<Parameter>,
}

/// Largest number of cases of a grid.
pub const MAX_CASES: u64 = 1_000_000_000;

/// A bad parameter specification.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("--param {spec}: {reason}")]
pub struct ParameterError {
    /// The specification as given.
    pub spec: String,
    /// Why it was refused.
    pub reason: String,
}

/// Parses `key=start:stop:step` (inclusive of stop within rounding) or `key=v1,v2,…`, and types
/// every value for the key (a value of the wrong type, or an unknown key, is refused here).
pub fn parse_parameter(spec: &str) -> Result<Parameter, ParameterError> {
    let bad = |reason: &str| ParameterError {
        spec: spec.to_string(),
        reason: reason.to_string(),
    };
    let (key, rhs) = spec
        .split_once('=')
        .ok_or_else(|| bad("expected key=start:stop:step or key=v1,v2,…"))?;
    let key = key.trim();
    if key.split('.').count() != 2 || key.split('.').any(str::is_empty) {
        return Err(bad(
            "the key must be section.key, e.g. track.curve_radius_m",
        ));
    }
    let values = parse_values(spec, rhs)?;
    let (param, unit) = Assignment::resolve(key).map_err(|e| bad(&e.to_string()))?;
    let assignments = values
        .iter()
        .map(|v| Assignment::typed(param, key, unit, Assignment::value_of(v)))
        .collect::<Result<Vec<_>, ConfigError>>()
        .map_err(|e| bad(&e.to_string()))?;
    Ok(Parameter {
        key: key.to_string(),
        values,
        assignments,
    })
}

/// The values of `start:stop:step` (stop included within rounding, each `start + i·step` to 12
/// significant digits) or `v1,v2,…`, as text; `spec` names the whole argument in errors.
pub fn parse_values(spec: &str, rhs: &str) -> Result<Vec<String>, ParameterError> {
    let bad = |reason: &str| ParameterError {
        spec: spec.to_string(),
        reason: reason.to_string(),
    };
    let rhs = rhs.trim();
    let parts: Vec<&str> = rhs.split(':').collect();
    let values = if parts.len() == 3 {
        let num = |s: &str, what: &str| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(&format!("{what} is not a finite number")))
        };
        let (start, stop, step) = (
            num(parts[0], "start")?,
            num(parts[1], "stop")?,
            num(parts[2], "step")?,
        );
        if step == 0.0 || (stop - start) * step < 0.0 {
            return Err(bad("the step must be non-zero and lead from start to stop"));
        }
        let n = ((stop - start) / step + 1e-9).floor();
        if n + 1.0 > MAX_CASES as f64 {
            return Err(bad("too many values"));
        }
        // start + i·step, rounded to 12 significant digits so that 0.1 + 2·0.1 prints as 0.3.
        (0..=n as u64)
            .map(|i| {
                let v = start + i as f64 * step;
                let r: f64 = format!("{v:.11e}").parse().unwrap_or(v);
                format!("{r:?}")
            })
            .collect()
    } else if parts.len() == 1 {
        let v: Vec<String> = rhs.split(',').map(|s| s.trim().to_string()).collect();
        if v.iter().any(String::is_empty) {
            return Err(bad("an empty value in the list"));
        }
        v
    } else {
        return Err(bad("a range is start:stop:step"));
    };
    Ok(values)
}

impl Grid {
    /// Number of cases (1 for an empty grid).
    pub fn len(&self) -> u64 {
        self.parameters
            .iter()
            .fold(1u64, |n, p| n.saturating_mul(p.values.len() as u64))
    }

    /// True when the grid has no case.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values of case `i` (last parameter fastest).
    pub fn case(&self, mut i: u64) -> Vec<&str> {
        let mut out = vec![""; self.parameters.len()];
        for (k, p) in self.parameters.iter().enumerate().rev() {
            let n = p.values.len() as u64;
            out[k] = &p.values[(i % n) as usize];
            i /= n;
        }
        out
    }

    /// The index of each parameter's value in case `i` (last parameter fastest).
    pub fn indexes(&self, mut i: u64) -> Vec<usize> {
        let mut out = vec![0; self.parameters.len()];
        for (k, p) in self.parameters.iter().enumerate().rev() {
            let n = p.values.len() as u64;
            out[k] = (i % n) as usize;
            i /= n;
        }
        out
    }

    /// Case `i` as `key=value` text, as it would be given to `--set`.
    pub fn overrides(&self, i: u64) -> Vec<String> {
        self.case(i)
            .iter()
            .zip(&self.parameters)
            .map(|(v, p)| format!("{}={v}", p.key))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_lists_and_the_grid_order() {
        let p = parse_parameter("track.curve_radius_m=200:300:50").unwrap();
        assert_eq!(p.values, ["200.0", "250.0", "300.0"]);
        let q = parse_parameter("contact.model=two-arc-linear, two-arc-exact").unwrap();
        assert_eq!(q.values, ["two-arc-linear", "two-arc-exact"]);
        let g = Grid {
            parameters: vec![p, q],
        };
        assert_eq!(g.len(), 6);
        assert_eq!(g.case(0), ["200.0", "two-arc-linear"]);
        assert_eq!(g.case(1), ["200.0", "two-arc-exact"]);
        assert_eq!(g.case(5), ["300.0", "two-arc-exact"]);
        // 0.1 steps stay exact to the printed digit: values are start + i·step.
        let r = parse_parameter("contact.equivalent_conicity=0.1:0.3:0.1").unwrap();
        assert_eq!(r.values, ["0.1", "0.2", "0.3"]);
        assert!(parse_parameter("track.curve_radius_m=300:200:50").is_err());
        assert!(parse_parameter("track.curve_radius_m=1:2:0").is_err());
        assert_eq!(
            parse_parameter("radius=1,2").unwrap_err().to_string(),
            "--param radius=1,2: the key must be section.key, e.g. track.curve_radius_m"
        );
        // Values are typed when the grid is parsed.
        assert_eq!(
            parse_parameter("track.curve_radius_m=0,500,abc")
                .unwrap_err()
                .to_string(),
            "--param track.curve_radius_m=0,500,abc: track.curve_radius_m: invalid type: \
             string \"abc\", expected f64"
        );
    }
}
