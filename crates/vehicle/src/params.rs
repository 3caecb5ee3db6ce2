//! Parameter tables (name, default, unit, kind, description, source of the default) and the
//! validation error every model constructor returns.
//!
//! A table is plain data: an FMU crate maps each row to one FMU parameter, in table order, and
//! reads the values back in the same order; the documentation renders the same rows.

use std::fmt;

/// The value type of a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamKind {
    /// A real number.
    Real,
    /// An integer (stored as an exact `f64`).
    Integer,
    /// An enumeration; the string is the type name ([`crate::ROAD_MODE_TYPE`] or
    /// [`crate::ROAD_CLASS_TYPE`]). Values are item numbers counted from 1.
    Enumeration(&'static str),
}

/// One row of a parameter table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpec {
    /// Parameter name (the FMU variable name).
    pub name: &'static str,
    /// Default value in SI units (enumerations: item number from 1).
    pub default: f64,
    /// SI unit name as in `seatvib_fmi::units`, `None` for dimensionless or non-Real.
    pub unit: Option<&'static str>,
    /// The value type.
    pub kind: ParamKind,
    /// One-line description.
    pub description: &'static str,
    /// Where the default comes from (a reference, "derived from ..." or "assumed").
    pub source: &'static str,
}

/// A refused parameter value: names the parameter, the value and the rule it breaks.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// The parameter's name.
    pub parameter: &'static str,
    /// The refused value.
    pub value: f64,
    /// The rule it breaks, e.g. "must be finite and > 0".
    pub rule: String,
}

impl ParamError {
    /// A refusal of `value` for `parameter` because of `rule`.
    pub fn new(parameter: &'static str, value: f64, rule: impl Into<String>) -> Self {
        ParamError {
            parameter,
            value,
            rule: rule.into(),
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter {} = {} is refused: {}",
            self.parameter, self.value, self.rule
        )
    }
}

impl std::error::Error for ParamError {}

/// Refuses a value that is not finite and strictly positive.
pub fn positive(name: &'static str, value: f64) -> Result<f64, ParamError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ParamError::new(name, value, "must be finite and > 0"))
    }
}

/// Smallest mass or inertia accepted (kg, kg m2): lighter elements make the exact
/// discretisation overflow at any practical step size.
pub const MIN_INERTIA: f64 = 1e-3;

/// Refuses a mass or inertia that is not finite or below [`MIN_INERTIA`].
pub fn inertia(name: &'static str, value: f64) -> Result<f64, ParamError> {
    if value.is_finite() && value >= MIN_INERTIA {
        Ok(value)
    } else {
        Err(ParamError::new(
            name,
            value,
            "must be finite and >= 1e-3 (a mass in kg or inertia in kg m2)",
        ))
    }
}

/// Refuses a value that is not finite and non-negative.
pub fn non_negative(name: &'static str, value: f64) -> Result<f64, ParamError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ParamError::new(name, value, "must be finite and >= 0"))
    }
}

/// Refuses a value that is not finite.
pub fn finite(name: &'static str, value: f64) -> Result<f64, ParamError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ParamError::new(name, value, "must be finite"))
    }
}

/// Refuses a value that is not an integer in `[lo, hi]`.
pub fn integer_in(name: &'static str, value: f64, lo: i64, hi: i64) -> Result<i64, ParamError> {
    if value.is_finite() && value.fract() == 0.0 && value >= lo as f64 && value <= hi as f64 {
        Ok(value as i64)
    } else {
        Err(ParamError::new(
            name,
            value,
            format!("must be an integer in {lo}..={hi}"),
        ))
    }
}
