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
    /// An exact fraction whose numerator or denominator does not fit in `i64`.
    LongFrac(LongFrac),
    /// A formula with its numbers put in, printed at the reader's decimals. In JSON it is the
    /// text at [`Formula::DECIMALS`] places (a trace read back holds that text).
    #[serde(serialize_with = "Formula::serialize_text", skip_deserializing)]
    Formula(Box<Formula>),
}

/// A formula with its numbers put in, kept as its template and operands so that a view prints
/// the numbers at its own decimals: `q = (max + min)/2 = (0.8 + 0.2)/2 = 0.5`.
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    /// `Some(q)`: the whole equation `q = formula = numbers = value`; `None`: the formula with
    /// the numbers put in, alone.
    pub quantity: Option<String>,
    /// The formula, each operand as `{name}`: `({max} + {min})/2`.
    pub template: String,
    /// The operands' names and values.
    pub operands: Vec<(String, f64)>,
    /// The value the formula gives.
    pub value: f64,
}

impl Formula {
    /// The places of a trace's own texts and of the JSON.
    pub const DECIMALS: usize = 4;

    /// The formula with its numbers at `decimals` places (see [`Formula::number`]), or the whole
    /// equation with repeats left out.
    pub fn render(&self, decimals: usize) -> String {
        let ops: Vec<(&str, f64)> = self
            .operands
            .iter()
            .map(|(n, x)| (n.as_str(), *x))
            .collect();
        let substituted = substitute(&self.template, &ops, decimals);
        let Some(q) = &self.quantity else {
            return substituted;
        };
        let mut parts = vec![q.clone()];
        let formula = self.template.replace(['{', '}'], "");
        let value = Formula::number("", self.value, decimals);
        for p in [formula, substituted, value] {
            if parts.last().is_none_or(|l| *l != p) && !p.is_empty() {
                parts.push(p);
            }
        }
        parts.join(" = ")
    }

    /// A number for a formula or a table: at least six places for matrix entries (operands
    /// named `m11` … `m99`, so the course's 0.17697 shows in full), at least four significant
    /// digits for small numbers (0.004919, not 0.0049), else `decimals` places; a small
    /// fraction whose decimal does not end there as the fraction ([`small_fraction`]: `−1/3`).
    pub fn number(name: &str, x: f64, decimals: usize) -> String {
        let b = name.as_bytes();
        let is_entry =
            b.len() == 3 && b[0] == b'm' && b[1].is_ascii_digit() && b[2].is_ascii_digit();
        let places = if is_entry {
            decimals.max(6)
        } else if x != 0.0 && x.abs() < 0.1 {
            decimals.max((3 - x.abs().log10().floor() as i32).clamp(0, 12) as usize)
        } else {
            decimals
        };
        small_fraction(x, places).unwrap_or_else(|| format_decimal(x, places))
    }

    fn serialize_text<S: serde::Serializer>(f: &Formula, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&f.render(Formula::DECIMALS))
    }
}

/// `template` with each `{name}` replaced by its operand at `decimals` places (negatives in
/// parentheses); an unknown name stays as it is, without braces.
pub fn substitute(template: &str, args: &[(&str, f64)], decimals: usize) -> String {
    let mut out = String::with_capacity(template.len() + 16);
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        let Some(close) = after.find('}') else {
            out.push_str(&rest[open..]);
            return out;
        };
        let name = &after[..close];
        match args.iter().find(|(n, _)| *n == name) {
            Some((n, v)) => {
                let s = Formula::number(n, *v, decimals);
                if s.starts_with('-') {
                    out.push('(');
                    out.push_str(&s);
                    out.push(')');
                } else {
                    out.push_str(&s);
                }
            }
            None => out.push_str(name),
        }
        rest = &after[close + 1..];
    }
    out.push_str(rest);
    out
}

/// An exact fraction as stored in JSON: `{"num": 3, "den": 2}`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Frac {
    /// Numerator.
    pub num: i64,
    /// Denominator (positive).
    pub den: i64,
}

/// An exact fraction too long for [`Frac`], as stored in JSON:
/// `{"num": "-12345678901234567890123", "den": "1000000000000000000000"}` (decimal digits).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct LongFrac {
    /// Numerator, decimal digits with an optional `-`.
    pub num: String,
    /// Denominator (positive), decimal digits.
    pub den: String,
}

impl LongFrac {
    /// The most characters of a numerator or denominator read back (a loaded trace is
    /// untrusted input).
    const MAX_LEN: usize = 4096;

    /// The exact value, where the digits read as one.
    pub fn to_rational(&self) -> Option<Rational> {
        let digits = |s: &str| {
            let t = s.strip_prefix('-').unwrap_or(s);
            s.len() <= Self::MAX_LEN && !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit())
        };
        if !digits(&self.num) || !digits(&self.den) || self.den.starts_with('-') {
            return None;
        }
        Rational::from_big(self.num.parse().ok()?, self.den.parse().ok()?).ok()
    }
}

impl Frac {
    /// True when the numerator or the denominator has more than
    /// [`SHORT_DIGITS`](crate::rational::SHORT_DIGITS) digits: shown rounded, marked `≈`.
    pub fn is_long(&self) -> bool {
        let lim = 10i64.pow(crate::rational::SHORT_DIGITS as u32);
        self.num.unsigned_abs() >= lim.unsigned_abs()
            || self.den.unsigned_abs() >= lim.unsigned_abs()
    }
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
            Value::Num(x) => {
                small_fraction(*x, decimals).unwrap_or_else(|| format_decimal(*x, decimals))
            }
            Value::Frac(f) => match Rational::new(i128::from(f.num), i128::from(f.den)) {
                Ok(r) if f.is_long() => format!("≈{}", format_decimal(r.to_f64(), decimals)),
                Ok(r) => r.to_string(),
                Err(_) => format!("{}/{}", f.num, f.den),
            },
            Value::LongFrac(f) => match f.to_rational() {
                Some(r) => format!("≈{}", format_decimal(r.to_f64(), decimals)),
                None => format!("{}/{}", f.num, f.den),
            },
            Value::Text(s) => {
                cell_word(s, crate::i18n::Lang::En).map_or_else(|| s.clone(), str::to_string)
            }
            Value::List(items) => {
                let inner: Vec<String> = items.iter().map(|v| v.format(decimals)).collect();
                format!("({})", inner.join(", "))
            }
            Value::Formula(f) => f.render(decimals),
        }
    }

    /// [`Value::format`] in `lang`: a word written as a catalogue key (see [`cell_word`]) in
    /// that language, everything else as `format` writes it.
    pub fn format_in(&self, decimals: usize, lang: crate::i18n::Lang) -> String {
        match self {
            Value::Text(s) => cell_word(s, lang).map_or_else(|| s.clone(), str::to_string),
            Value::List(items) => {
                let inner: Vec<String> =
                    items.iter().map(|v| v.format_in(decimals, lang)).collect();
                format!("({})", inner.join(", "))
            }
            other => other.format(decimals),
        }
    }

    /// The value as a number, where it is one.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Int(i) => Some(*i as f64),
            Value::Num(x) => Some(*x),
            Value::Frac(f) if f.den != 0 => Some(f.num as f64 / f.den as f64),
            Value::LongFrac(f) => f.to_rational().map(|r| r.to_f64()),
            _ => None,
        }
    }
}

/// A word of a table cell: a text that is a catalogue key (`pip.cell.sure_hit`: a dot, no
/// space) stands for the catalogue's text in `lang`, so that a table shows its words in the
/// reader's language while the trace (and its JSON) keeps one form for both. `None` for any
/// other text.
pub fn cell_word(text: &str, lang: crate::i18n::Lang) -> Option<&'static str> {
    if !text.contains('.') || text.contains(char::is_whitespace) {
        return None;
    }
    crate::i18n::entry(text).map(|e| lang.pick(e.en, e.de))
}

/// The most decimal places [`format_decimal`] writes, whatever it is asked for.
pub const MAX_FORMAT_DECIMALS: usize = 1074;

/// `x` as the fraction `p/q` with a denominator from 3 to 12 when it is that fraction up to the
/// rounding of a few operations and its decimal does not end within `decimals` places: `1/3`
/// and `2/9` where a decimal would show `0.3333` and `0.2222`. Terminating values stay decimals
/// (`0.5`, `0.25`), as does anything else (`None`).
pub fn small_fraction(x: f64, decimals: usize) -> Option<String> {
    if !x.is_finite() || x.abs() > 1e6 {
        return None;
    }
    let scale = 10f64.powi(i32::try_from(decimals.min(15)).unwrap_or(15));
    let tol = 16.0 * f64::EPSILON * x.abs().max(1.0);
    if ((x * scale).round() / scale - x).abs() <= tol {
        return None;
    }
    (3..=12_i64).find_map(|q| {
        let p = (x * q as f64).round();
        let exact = (p / q as f64 - x).abs() <= tol;
        // Lowest terms: a smaller denominator would have been found first.
        (exact && p != 0.0).then(|| format!("{}/{q}", p as i64))
    })
}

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
        match r.to_i64_parts() {
            Some((num, 1)) => Value::Int(num),
            Some((num, den)) => Value::Frac(Frac { num, den }),
            None => Value::LongFrac(LongFrac {
                num: r.numer().to_string(),
                den: r.denom().to_string(),
            }),
        }
    }
}
impl<T: Into<Value>> From<Option<T>> for Value {
    fn from(v: Option<T>) -> Self {
        v.map_or(Value::None, Into::into)
    }
}

#[cfg(test)]
mod small_fraction_tests {
    use super::*;

    #[test]
    fn repeating_decimals_are_fractions() {
        assert_eq!(small_fraction(1.0 / 3.0, 4).as_deref(), Some("1/3"));
        assert_eq!(small_fraction(2.0 / 3.0, 4).as_deref(), Some("2/3"));
        assert_eq!(small_fraction(-2.0 / 9.0, 4).as_deref(), Some("-2/9"));
        assert_eq!(small_fraction(7.0 / 6.0, 4).as_deref(), Some("7/6"));
        // A few operations of rounding: the unit normal of (1, 2, 2).
        let n = 2.0 / (1.0_f64 + 4.0 + 4.0).sqrt();
        assert_eq!(small_fraction(n, 4).as_deref(), Some("2/3"));
        assert_eq!(Value::Num(1.0 / 3.0).format(4), "1/3");
    }

    #[test]
    fn terminating_and_other_values_stay_decimals() {
        for x in [
            0.5,
            0.25,
            0.125,
            1.0,
            0.0,
            0.3,
            0.3333,
            0.5922,
            1.0 / 13.0,
            0.1 + 0.2,
        ] {
            assert_eq!(small_fraction(x, 4), None, "{x}");
        }
        assert_eq!(small_fraction(1.0 / 7.0, 4).as_deref(), Some("1/7"));
        // 1/8 ends at 3 places: a decimal at 4, a fraction at 2 (where 0.13 would be wrong).
        assert_eq!(small_fraction(0.125, 2).as_deref(), Some("1/8"));
        assert_eq!(small_fraction(f64::NAN, 4), None);
        assert_eq!(Value::Num(0.3333).format(4), "0.3333");
    }
}
