//! The values a trace and a message hold: integers, decimals, exact fractions, words, tuples.
//!
//! With [`crate::i18n`] this is the bottom layer of the crate: it names no algorithm module.

use crate::rational::Rational;
use serde::{Deserialize, Serialize};
use std::fmt;

/// A value a student writes down: an integer, a decimal, an exact fraction, a word, a tuple.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Value {
    /// Nothing (shown as a dash), for example the decision after the last pixel.
    None,
    /// A truth value.
    Bool(bool),
    /// An integer.
    Int(i64),
    /// A decimal.
    Num(f64),
    /// A word or a formatted expression.
    Text(String),
    /// A tuple such as a point `(3, 1.5)`. (Before `Frac`: serde would read `[4, 2]` as a
    /// fraction's fields.)
    List(Vec<Value>),
    /// An exact fraction.
    Frac(Frac),
}

/// An exact fraction as stored in JSON: `{"num": 3, "den": 2}`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Frac {
    /// Numerator.
    pub num: i64,
    /// Denominator (positive).
    pub den: i64,
}

impl Value {
    /// A point or tuple of numbers.
    pub fn tuple<T: Into<Value>>(items: impl IntoIterator<Item = T>) -> Self {
        Value::List(items.into_iter().map(Into::into).collect())
    }

    /// An exact number shown as a decimal where the decimal terminates within six places, as a
    /// fraction otherwise.
    pub fn exact(r: Rational) -> Self {
        if r.is_integer() {
            return Value::from(r);
        }
        match r.terminating_decimal(6) {
            Some(_) => Value::Num(r.to_f64()),
            None => Value::from(r),
        }
    }

    /// Formats with at most `decimals` places for decimals (trailing zeros dropped).
    pub fn format(&self, decimals: usize) -> String {
        match self {
            Value::None => "—".to_string(),
            Value::Bool(b) => b.to_string(),
            Value::Int(i) => i.to_string(),
            Value::Num(x) => format_decimal(*x, decimals),
            Value::Frac(f) => match Rational::new(i128::from(f.num), i128::from(f.den)) {
                Ok(r) => r.to_string(),
                Err(_) => format!("{}/{}", f.num, f.den),
            },
            Value::Text(s) => s.clone(),
            Value::List(items) => {
                let inner: Vec<String> = items.iter().map(|v| v.format(decimals)).collect();
                format!("({})", inner.join(", "))
            }
        }
    }

    /// The value as a number, where it is one.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Int(i) => Some(*i as f64),
            Value::Num(x) => Some(*x),
            Value::Frac(f) if f.den != 0 => Some(f.num as f64 / f.den as f64),
            _ => None,
        }
    }
}

/// The most decimal places [`format_decimal`] writes, whatever it is asked for.
pub const MAX_FORMAT_DECIMALS: usize = 1074;

/// Formats `x` with at most `decimals` places, trailing zeros dropped, `-0` as `0`.
pub fn format_decimal(x: f64, decimals: usize) -> String {
    if !x.is_finite() {
        return if x.is_nan() {
            "NaN".into()
        } else if x > 0.0 {
            "∞".into()
        } else {
            "−∞".into()
        };
    }
    // A format precision above 65 535 panics; no f64 has more than 1 074 meaningful places.
    let decimals = decimals.min(MAX_FORMAT_DECIMALS);
    let mut s = format!("{x:.decimals$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        s = "0".into();
    }
    s
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.format(4))
    }
}

impl From<i64> for Value {
    fn from(v: i64) -> Self {
        Value::Int(v)
    }
}
impl From<i32> for Value {
    fn from(v: i32) -> Self {
        Value::Int(i64::from(v))
    }
}
impl From<usize> for Value {
    fn from(v: usize) -> Self {
        Value::Int(v as i64)
    }
}
impl From<f64> for Value {
    fn from(v: f64) -> Self {
        if v.is_finite() {
            Value::Num(v)
        } else {
            Value::Text(format_decimal(v, 0))
        }
    }
}
impl From<bool> for Value {
    fn from(v: bool) -> Self {
        Value::Bool(v)
    }
}
impl From<&str> for Value {
    fn from(v: &str) -> Self {
        Value::Text(v.to_string())
    }
}
impl From<String> for Value {
    fn from(v: String) -> Self {
        Value::Text(v)
    }
}
impl From<Rational> for Value {
    fn from(r: Rational) -> Self {
        match (i64::try_from(r.num), i64::try_from(r.den)) {
            (Ok(num), Ok(1)) => Value::Int(num),
            (Ok(num), Ok(den)) => Value::Frac(Frac { num, den }),
            _ => Value::Num(r.to_f64()),
        }
    }
}
impl<T: Into<Value>> From<Option<T>> for Value {
    fn from(v: Option<T>) -> Self {
        v.map_or(Value::None, Into::into)
    }
}
