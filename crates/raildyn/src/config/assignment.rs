//! One `key=value` change typed: what it changes (a parameter, or a key of a described
//! vehicle's body, wheelset or element), the key as written, its unit and its value.

use super::param::{Param, store};
use super::{Config, ConfigError, Location};
use toml::Value;

/// How a key was written: in its SI unit, or as its `…_mm` spelling (the value in millimetres).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// The key as the config spells it.
    Si,
    /// `…_mm` for the length key `…_m`: the value is divided by 1000.
    Millimetre,
}

/// What an [`Assignment`] changes: a parameter of the config, or one key of a body, wheelset
/// or force element of the configured vehicle's description, named `vehicle.<name>.<key>`
/// (`vehicle.primary1.lateral_stiffness_n_m`; a preset is written out as its description
/// first).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Target {
    /// A parameter.
    Param(Param),
    /// A key of the described vehicle's body, wheelset or element `name`.
    Item {
        /// The body's, wheelset's or element's name.
        name: String,
        /// Its key, as its description spells it (`lateral_stiffness_n_m`).
        field: String,
    },
}

impl Target {
    /// The parameter, where it is one.
    pub fn param(&self) -> Option<Param> {
        match self {
            Self::Param(p) => Some(*p),
            Self::Item { .. } => None,
        }
    }

    /// The dotted key in its SI spelling.
    pub fn key(&self) -> std::borrow::Cow<'static, str> {
        match self {
            Self::Param(p) => std::borrow::Cow::Borrowed(p.key()),
            Self::Item { name, field } => {
                std::borrow::Cow::Owned(format!("vehicle.{name}.{field}"))
            }
        }
    }
}

/// One `key=value` change, parsed and typed: what it changes, the key as written, and the value
/// converted to the key's unit.
#[derive(Debug, Clone, PartialEq)]
pub struct Assignment {
    /// What it changes.
    pub target: Target,
    /// The key as written (`track.gauge_mm` for [`Param::TrackGaugeM`] in mm).
    pub key: String,
    /// The unit it was written in.
    pub unit: Unit,
    /// The value, converted to the key's SI unit.
    pub value: Value,
}

impl Assignment {
    /// Parses `section.key=value`: the value as TOML (a bare word is a string), a `…_mm` key
    /// converted to its `…_m` key (value / 1000). The type of the value is checked here (a
    /// number for a length, a known spelling for an enum); the model's rules by validation.
    pub fn parse(arg: &str) -> Result<Assignment, ConfigError> {
        let refuse = |reason: &str| ConfigError::Override {
            arg: arg.to_string(),
            reason: reason.to_string(),
        };
        let (path, raw) = arg
            .split_once('=')
            .ok_or_else(|| refuse("expected section.key=value, e.g. track.curve_radius_m=500"))?;
        let key = path.trim();
        let raw = raw.trim();
        if let Some(target) = Self::item(key) {
            if raw.is_empty() {
                return Err(refuse("the value is empty"));
            }
            return Self::of_item(target, key, Self::value_of(raw)).map_err(|mut e| {
                e.set_location(Location::Override(arg.to_string()));
                e
            });
        }
        let parts: Vec<&str> = key.split('.').collect();
        if parts.len() != 2 || parts.iter().any(|p| p.is_empty()) {
            return Err(refuse(
                "the key must be section.key (track.curve_radius_m) or vehicle.<name>.<key> for a described vehicle's body, wheelset or element (vehicle.primary1.lateral_stiffness_n_m)",
            ));
        }
        if raw.is_empty() {
            return Err(refuse("the value is empty"));
        }
        let value = match Self::resolve(key) {
            // A bare word (or one that reads as a number) for a text key is that text.
            Ok((p, _)) if p.is_text() && !raw.starts_with('"') && !raw.starts_with('\'') => {
                Value::String(raw.to_string())
            }
            _ => Self::value_of(raw),
        };
        Self::new(key, value).map_err(|mut e| {
            e.set_location(Location::Override(arg.to_string()));
            e
        })
    }

    /// `vehicle.<name>.<key>` as the [`Target::Item`] it names; `None` for any other key.
    pub fn item(key: &str) -> Option<Target> {
        let parts: Vec<&str> = key.split('.').collect();
        match parts.as_slice() {
            ["vehicle", name, field] if !name.is_empty() && !field.is_empty() => {
                Some(Target::Item {
                    name: name.to_string(),
                    field: field.to_string(),
                })
            }
            _ => None,
        }
    }

    /// The assignment of `value` to the vehicle item `target` under `key` (its type is checked
    /// when it is applied: the item's own keys and types are its description's).
    pub fn of_item(target: Target, key: &str, value: Value) -> Result<Assignment, ConfigError> {
        if let Value::Float(x) = value {
            if !x.is_finite() {
                return Err(ConfigError::invalid(key, x, "must be a finite number"));
            }
        }
        Ok(Assignment {
            target,
            key: key.to_string(),
            unit: Unit::Si,
            value,
        })
    }

    /// The TOML value of `raw` as `--set` reads it: a number, a boolean, a quoted string, an
    /// array…, or else (a bare word) the text itself.
    pub fn value_of(raw: &str) -> Value {
        plain_number(raw).unwrap_or_else(|| {
            format!("v = {raw}")
                .parse::<toml::Table>()
                .ok()
                .and_then(|mut t| t.remove("v"))
                .unwrap_or_else(|| Value::String(raw.to_string()))
        })
    }

    /// The parameter of `key` as written and the unit it was written in (`…_mm` for the length
    /// `…_m`).
    pub fn resolve(key: &str) -> Result<(Param, Unit), ConfigError> {
        match key.strip_suffix("_mm") {
            // Only a length key has a millimetre spelling; anything else is refused under the
            // key as written (`wheelset.mass_kg_mm` is unknown, not `mass_kg_m`).
            Some(stem) if !key.ends_with("_n_mm") => match format!("{stem}_m").parse::<Param>() {
                Ok(p) => Ok((p, Unit::Millimetre)),
                Err(_) => Ok((key.parse::<Param>()?, Unit::Si)),
            },
            _ => Ok((key.parse::<Param>()?, Unit::Si)),
        }
    }

    /// The assignment of `value` to `key` as written (`…_mm` converted); the value's type is
    /// checked against the key's.
    pub fn new(key: &str, value: Value) -> Result<Assignment, ConfigError> {
        let (param, unit) = Self::resolve(key)?;
        Self::typed(param, key, unit, value)
    }

    /// The assignment of `value`, written in `unit` under `key`, to `param` (what
    /// [`Assignment::resolve`] gave for `key`); the value's type is checked against the key's.
    pub fn typed(
        param: Param,
        key: &str,
        unit: Unit,
        value: Value,
    ) -> Result<Assignment, ConfigError> {
        let value = match (unit, value) {
            (Unit::Si, v) => v,
            (Unit::Millimetre, Value::Float(x)) => Value::Float(x / 1000.0),
            (Unit::Millimetre, Value::Integer(i)) => Value::Float(i as f64 / 1000.0),
            (Unit::Millimetre, _) => {
                return Err(ConfigError::Type {
                    key: key.to_string(),
                    message: "expected a number of millimetres".into(),
                    location: Location::Unknown,
                });
            }
        };
        let a = Assignment {
            target: Target::Param(param),
            key: key.to_string(),
            unit,
            value,
        };
        // Type-check on a scratch config: the value must fit the key.
        thread_local! {
            static SCRATCH: std::cell::RefCell<Config> = std::cell::RefCell::new(Config::default());
        }
        SCRATCH.with(|c| a.apply(&mut c.borrow_mut()))?;
        Ok(a)
    }

    /// The typed change of `config` (not validated): a non-finite number or a value of the wrong
    /// type is refused, naming the key as written.
    pub fn apply(&self, config: &mut Config) -> Result<(), ConfigError> {
        match &self.target {
            Target::Param(p) => store(config, *p, self.value.clone(), &self.key),
            Target::Item { name, field } => config
                .vehicle
                .set_item(name, field, self.value.clone())
                .map_err(|message| ConfigError::Type {
                    key: self.key.clone(),
                    message,
                    location: Location::Unknown,
                }),
        }
    }
}

/// A number in the plain form that TOML and Rust read alike — an optional minus, digits without
/// a leading zero, an optional fraction and exponent — as TOML types it (an integer without
/// fraction and exponent, else a float); `None` for anything else, which goes to the TOML parser.
/// Sweeps parse a value per grid point; this skips building a TOML document for each.
pub(super) fn plain_number(raw: &str) -> Option<Value> {
    let b = raw.as_bytes();
    let mut i = usize::from(b.first() == Some(&b'-'));
    let digits = |i: &mut usize| {
        let start = *i;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
        *i - start
    };
    let lead = i;
    let n = digits(&mut i);
    if n == 0 || (n > 1 && b[lead] == b'0') {
        return None;
    }
    let mut float = false;
    if i < b.len() && b[i] == b'.' {
        i += 1;
        if digits(&mut i) == 0 {
            return None;
        }
        float = true;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
            i += 1;
        }
        if digits(&mut i) == 0 {
            return None;
        }
        float = true;
    }
    if i != b.len() {
        return None;
    }
    if float {
        raw.parse::<f64>().ok().map(Value::Float)
    } else {
        raw.parse::<i64>().ok().map(Value::Integer)
    }
}
