//! Parameter grids for sweeps: `key=start:stop:step` or `key=v1,v2,…`, expanded as a full grid
//! (the last parameter varies fastest). Each value is typed once, when the grid is parsed
//! ([`Assignment`]): a case is a list of typed changes of the base config, no text.

use crate::config::{Assignment, Unit};

/// One swept key with its values, as written and typed.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Dotted config key as written (`track.gauge_mm` for a key given in mm).
    pub key: String,
    values: Values,
}

/// A parameter's values: a list, typed once each, or a range `start + i·step`, generated on
/// demand so that a grid of 10⁸ cases holds three numbers, not 10⁸ strings.
#[derive(Debug, Clone, PartialEq)]
enum Values {
    List {
        text: Vec<String>,
        assignments: Vec<Assignment>,
    },
    Range {
        start: f64,
        step: f64,
        n: u64,
        /// The first value's assignment: the others differ only in the number.
        template: Assignment,
    },
}

impl Parameter {
    /// Number of values.
    pub fn len(&self) -> u64 {
        match &self.values {
            Values::List { text, .. } => text.len() as u64,
            Values::Range { n, .. } => *n,
        }
    }

    /// True without values (never, for a parsed parameter).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Value `i` as written after `key=` (a range's `start + i·step` to 12 significant digits).
    pub fn text(&self, i: u64) -> std::borrow::Cow<'_, str> {
        match &self.values {
            Values::List { text, .. } => std::borrow::Cow::Borrowed(&text[i as usize]),
            Values::Range { start, step, .. } => {
                std::borrow::Cow::Owned(format!("{:?}", range_value(*start, *step, i)))
            }
        }
    }

    /// Value `i` typed: one change of the config.
    pub fn assignment(&self, i: u64) -> std::borrow::Cow<'_, Assignment> {
        match &self.values {
            Values::List { assignments, .. } => {
                std::borrow::Cow::Borrowed(&assignments[i as usize])
            }
            Values::Range {
                start,
                step,
                template,
                ..
            } => {
                let v = range_value(*start, *step, i);
                let mut a = template.clone();
                a.value = toml::Value::Float(match a.unit {
                    Unit::Si => v,
                    Unit::Millimetre => v / 1000.0,
                });
                std::borrow::Cow::Owned(a)
            }
        }
    }

    /// Every value as written (for tests and small grids).
    pub fn texts(&self) -> Vec<String> {
        (0..self.len()).map(|i| self.text(i).into_owned()).collect()
    }
}

/// `start + i·step`, rounded to 12 significant digits so that 0.1 + 2·0.1 prints as 0.3.
fn range_value(start: f64, step: f64, i: u64) -> f64 {
    let v = start + i as f64 * step;
    format!("{v:.11e}").parse().unwrap_or(v)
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
    // Each value typed for its key: a described vehicle's item key as `--set` reads it (checked
    // against the item when a case applies it), a parameter against the parameter's type.
    type Typed<'a> = Box<dyn Fn(&str) -> Result<Assignment, crate::config::ConfigError> + 'a>;
    let typed: Typed = match Assignment::item(key) {
        Some(target) => {
            Box::new(move |v| Assignment::of_item(target.clone(), key, Assignment::value_of(v)))
        }
        None => {
            if key.split('.').count() != 2 || key.split('.').any(str::is_empty) {
                return Err(bad(
                    "the key must be section.key (track.curve_radius_m) or vehicle.<name>.<key> (vehicle.primary1.lateral_stiffness_n_m)",
                ));
            }
            let (param, unit) = Assignment::resolve(key).map_err(|e| bad(&e.to_string()))?;
            Box::new(move |v| {
                // A text key's value is its text (`60e1` is a rail, not 600).
                let value = if param.is_text() {
                    toml::Value::String(v.trim().trim_matches('"').to_string())
                } else {
                    Assignment::value_of(v)
                };
                Assignment::typed(param, key, unit, value)
            })
        }
    };
    let typed = |v: &str| typed(v).map_err(|e| bad(&e.to_string()));
    let values = match range_of(spec, rhs)? {
        Some((start, step, n)) => Values::Range {
            start,
            step,
            n,
            template: typed(&format!("{start:?}"))?,
        },
        None => {
            let text = parse_values(spec, rhs)?;
            let assignments = text
                .iter()
                .map(|v| typed(v))
                .collect::<Result<Vec<_>, _>>()?;
            Values::List { text, assignments }
        }
    };
    Ok(Parameter {
        key: key.to_string(),
        values,
    })
}

/// `start:stop:step` as `(start, step, number of values)`; `None` for a list (with commas, or
/// one value: `1:40` is an inclination).
fn range_of(spec: &str, rhs: &str) -> Result<Option<(f64, f64, u64)>, ParameterError> {
    let bad = |reason: &str| ParameterError {
        spec: spec.to_string(),
        reason: reason.to_string(),
    };
    // A list (`v1,v2,…`) has commas, a range none; a value with one colon is an inclination
    // written `1:N`, a value of a list of one.
    if rhs.contains(',') {
        return Ok(None);
    }
    let parts: Vec<&str> = rhs.trim().split(':').collect();
    match parts.len() {
        1 | 2 => Ok(None),
        3 => {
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
            Ok(Some((start, step, n as u64 + 1)))
        }
        _ => Err(bad("a range is start:stop:step")),
    }
}

/// The values of `start:stop:step` (stop included within rounding, each `start + i·step` to 12
/// significant digits) or `v1,v2,…`, as text; `spec` names the whole argument in errors.
pub fn parse_values(spec: &str, rhs: &str) -> Result<Vec<String>, ParameterError> {
    let bad = |reason: &str| ParameterError {
        spec: spec.to_string(),
        reason: reason.to_string(),
    };
    let rhs = rhs.trim();
    if let Some((start, step, n)) = range_of(spec, rhs)? {
        return Ok((0..n)
            .map(|i| format!("{:?}", range_value(start, step, i)))
            .collect());
    }
    let v: Vec<String> = rhs.split(',').map(|s| s.trim().to_string()).collect();
    if v.iter().any(String::is_empty) {
        return Err(bad("an empty value in the list"));
    }
    Ok(v)
}

impl Grid {
    /// Number of cases (1 for an empty grid).
    pub fn len(&self) -> u64 {
        self.parameters
            .iter()
            .fold(1u64, |n, p| n.saturating_mul(p.len()))
    }

    /// True when the grid has no case.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values of case `i` as written (last parameter fastest).
    pub fn case(&self, i: u64) -> Vec<String> {
        self.parameters
            .iter()
            .zip(self.indexes(i))
            .map(|(p, k)| p.text(k).into_owned())
            .collect()
    }

    /// The index of each parameter's value in case `i` (last parameter fastest).
    pub fn indexes(&self, mut i: u64) -> Vec<u64> {
        let mut out = vec![0; self.parameters.len()];
        for (k, p) in self.parameters.iter().enumerate().rev() {
            let n = p.len();
            out[k] = i % n;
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
        assert_eq!(p.texts(), ["200.0", "250.0", "300.0"]);
        let q = parse_parameter("contact.model=two-arc-linear, two-arc-exact").unwrap();
        assert_eq!(q.texts(), ["two-arc-linear", "two-arc-exact"]);
        let g = Grid {
            parameters: vec![p, q],
        };
        assert_eq!(g.len(), 6);
        assert_eq!(g.case(0), ["200.0", "two-arc-linear"]);
        assert_eq!(g.case(1), ["200.0", "two-arc-exact"]);
        assert_eq!(g.case(5), ["300.0", "two-arc-exact"]);
        // 0.1 steps stay exact to the printed digit: values are start + i·step.
        let r = parse_parameter("contact.equivalent_conicity=0.1:0.3:0.1").unwrap();
        assert_eq!(r.texts(), ["0.1", "0.2", "0.3"]);
        assert!(parse_parameter("track.curve_radius_m=300:200:50").is_err());
        assert!(parse_parameter("track.curve_radius_m=1:2:0").is_err());
        assert_eq!(
            parse_parameter("radius=1,2").unwrap_err().to_string(),
            "--param radius=1,2: the key must be section.key (track.curve_radius_m) or vehicle.<name>.<key> (vehicle.primary1.lateral_stiffness_n_m)"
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
