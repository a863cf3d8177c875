//! The one error of every layer for an input that breaks a rule: which input, its value, the
//! rule. Each layer's error enum carries it in its `Invalid` variant, so a message reads the same
//! wherever the input was refused (`name = value: rule`).

use std::borrow::Cow;
use std::fmt::Display;

/// An input that breaks a rule of the model: its name (the config key where it is one), the
/// value as given, and the rule.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{name} = {value}: {rule}")]
pub struct InvalidInput {
    /// The input's name (a dotted config key where the input is one).
    pub name: Cow<'static, str>,
    /// The offending value, as written (numbers with Rust's `Display`).
    pub value: String,
    /// The rule it breaks.
    pub rule: Cow<'static, str>,
}

impl InvalidInput {
    /// `name = value: rule`.
    pub fn new(
        name: impl Into<Cow<'static, str>>,
        value: impl Display,
        rule: impl Into<Cow<'static, str>>,
    ) -> Self {
        Self {
            name: name.into(),
            value: value.to_string(),
            rule: rule.into(),
        }
    }
}
