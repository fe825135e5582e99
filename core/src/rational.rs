//! Exact rational numbers for traces that a student computes by hand.
//!
//! The course's integer algorithms (scanline fill, clipping with integer or decimal input,
//! window-to-viewport with decimal input) have exact answers; a trace shows them as fractions
//! where a float would round. The numbers have arbitrary precision: a fraction whose numerator
//! and denominator fit in 128 bits is computed in `i128` (the course's numbers, fast), any other
//! in big integers (`num-bigint`), so typed input with full double precision is never refused.
//! Where such a fraction is shown, [`Rational::to_short_string`] rounds it (marked `≈`); the
//! exact value is kept (its [`Display`](fmt::Display) and serde form are the exact fraction).

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;
use std::fmt;

/// The largest decimal exponent [`Rational::parse`] takes (after moving the decimal point):
/// `1e1000` has 1001 digits; a typed `f64` needs at most about ±340.
pub const MAX_EXPONENT: u32 = 1000;

/// More digits than this in the numerator or denominator make a fraction long: it is shown as a
/// rounded decimal marked `≈` ([`Rational::to_short_string`], [`crate::Value`]).
pub const SHORT_DIGITS: usize = 12;

/// The error of an exact computation.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RationalError {
    /// A division by zero.
    #[error("division by zero")]
    DivisionByZero,
    /// A decimal exponent beyond ±[`MAX_EXPONENT`].
    #[error("the exponent of '{0}' is beyond ±{MAX_EXPONENT}")]
    ExponentOutOfRange(String),
    /// The text is not a decimal number.
    #[error("'{0}' is not a number")]
    Parse(String),
}

/// A reduced fraction with a positive denominator, of any size.
#[derive(Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub struct Rational(Repr);

/// `Small` whenever numerator and denominator fit in `i128` (and neither is `i128::MIN`), so
/// that every value has one representation and the derived equality and hash are the exact
/// ones.
#[derive(Clone, PartialEq, Eq, Hash)]
enum Repr {
    Small { num: i128, den: i128 },
    Big(Box<BigRational>),
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    a = a.abs();
    b = b.abs();
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

impl Rational {
    /// Zero.
    pub const ZERO: Self = Self(Repr::Small { num: 0, den: 1 });
    /// One.
    pub const ONE: Self = Self(Repr::Small { num: 1, den: 1 });

    /// The fraction `num / den`, reduced.
    pub fn new(num: i128, den: i128) -> Result<Self, RationalError> {
        if den == 0 {
            return Err(RationalError::DivisionByZero);
        }
        if num == i128::MIN || den == i128::MIN {
            return Self::from_big(BigInt::from(num), BigInt::from(den));
        }
        let g = gcd(num, den).max(1);
        let (mut n, mut d) = (num / g, den / g);
        if d < 0 {
            // Neither is i128::MIN, so the negations do not overflow.
            n = -n;
            d = -d;
        }
        Ok(Self(Repr::Small { num: n, den: d }))
    }

    /// The fraction `num / den` of big integers, reduced.
    pub fn from_big(num: BigInt, den: BigInt) -> Result<Self, RationalError> {
        if den.is_zero() {
            return Err(RationalError::DivisionByZero);
        }
        Ok(Self::from_ratio(BigRational::new(num, den)))
    }

    /// A reduced big fraction in its one representation.
    fn from_ratio(r: BigRational) -> Self {
        match (r.numer().to_i128(), r.denom().to_i128()) {
            (Some(num), Some(den)) if num != i128::MIN && den != i128::MIN => {
                Self(Repr::Small { num, den })
            }
            _ => Self(Repr::Big(Box::new(r))),
        }
    }

    /// The value as a big fraction.
    fn to_ratio(&self) -> BigRational {
        match &self.0 {
            Repr::Small { num, den } => {
                BigRational::new_raw(BigInt::from(*num), BigInt::from(*den))
            }
            Repr::Big(r) => (**r).clone(),
        }
    }

    /// The integer `n`.
    pub const fn int(n: i64) -> Self {
        Self(Repr::Small {
            num: n as i128,
            den: 1,
        })
    }

    /// The numerator (its sign is the value's sign).
    pub fn numer(&self) -> BigInt {
        match &self.0 {
            Repr::Small { num, .. } => BigInt::from(*num),
            Repr::Big(r) => r.numer().clone(),
        }
    }

    /// The denominator, always positive.
    pub fn denom(&self) -> BigInt {
        match &self.0 {
            Repr::Small { den, .. } => BigInt::from(*den),
            Repr::Big(r) => r.denom().clone(),
        }
    }

    /// Numerator and denominator where both fit in `i64`.
    pub fn to_i64_parts(&self) -> Option<(i64, i64)> {
        match &self.0 {
            Repr::Small { num, den } => {
                Some((i64::try_from(*num).ok()?, i64::try_from(*den).ok()?))
            }
            Repr::Big(_) => None,
        }
    }

    /// Parses a decimal such as `-2`, `0.25`, `1e-3` or a fraction `3/4` exactly, with any
    /// number of digits and an exponent of at most ±[`MAX_EXPONENT`].
    pub fn parse(text: &str) -> Result<Self, RationalError> {
        let t = text.trim();
        let err = || RationalError::Parse(t.to_string());
        if let Some((a, b)) = t.split_once('/') {
            let a = Self::parse(a).map_err(|_| err())?;
            let b = Self::parse(b).map_err(|_| err())?;
            return a.checked_div(b);
        }
        let (mantissa, exponent) = match t.find(['e', 'E']) {
            Some(i) => (&t[..i], t[i + 1..].parse::<i64>().map_err(|_| err())?),
            None => (t, 0),
        };
        let (neg, digits) = match mantissa.strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, mantissa.strip_prefix('+').unwrap_or(mantissa)),
        };
        let (int_part, frac_part) = digits.split_once('.').unwrap_or((digits, ""));
        if int_part.is_empty() && frac_part.is_empty() {
            return Err(err());
        }
        if !int_part
            .bytes()
            .chain(frac_part.bytes())
            .all(|b| b.is_ascii_digit())
        {
            return Err(err());
        }
        let all: String = int_part.chars().chain(frac_part.chars()).collect();
        let num = all.parse::<BigInt>().map_err(|_| err())?;
        let frac_len = i64::try_from(frac_part.len()).map_err(|_| err())?;
        let scale = exponent.saturating_sub(frac_len);
        if scale.unsigned_abs() > u64::from(MAX_EXPONENT) {
            return Err(RationalError::ExponentOutOfRange(t.to_string()));
        }
        let pow = num_traits::pow(BigInt::from(10), scale.unsigned_abs() as usize);
        let r = if scale >= 0 {
            Self::from_big(num * pow, BigInt::one())?
        } else {
            Self::from_big(num, pow)?
        };
        Ok(if neg { -r } else { r })
    }

    /// The nearest `f64` (for a small fraction the quotient of the two `f64`s, as always).
    pub fn to_f64(&self) -> f64 {
        match &self.0 {
            Repr::Small { num, den } => *num as f64 / *den as f64,
            Repr::Big(r) => r.to_f64().unwrap_or(f64::NAN),
        }
    }

    /// True when the denominator is 1.
    pub fn is_integer(&self) -> bool {
        match &self.0 {
            Repr::Small { den, .. } => *den == 1,
            Repr::Big(r) => r.is_integer(),
        }
    }

    /// The sign: −1, 0 or 1.
    pub fn signum(&self) -> i32 {
        match &self.0 {
            Repr::Small { num, .. } => num.signum() as i32,
            Repr::Big(r) => {
                if r.is_negative() {
                    -1
                } else {
                    1
                }
            }
        }
    }

    /// `|self|`.
    #[must_use]
    pub fn abs(&self) -> Self {
        if self.signum() < 0 {
            -self
        } else {
            self.clone()
        }
    }

    /// `⌊self⌋`, saturated to the `i128` range.
    pub fn floor(&self) -> i128 {
        match &self.0 {
            Repr::Small { num, den } => num.div_euclid(*den),
            Repr::Big(r) => saturate(&r.floor().to_integer()),
        }
    }

    /// `⌈self⌉`, saturated to the `i128` range.
    pub fn ceil(&self) -> i128 {
        match &self.0 {
            Repr::Small { num, den } => -(-num).div_euclid(*den),
            Repr::Big(r) => saturate(&r.ceil().to_integer()),
        }
    }

    /// `self + rhs`. Never fails (the `Result` lets traces chain it with the division).
    pub fn checked_add(&self, rhs: impl AsRational) -> Result<Self, RationalError> {
        Ok(self + rhs.as_rational())
    }

    /// `self − rhs`. Never fails.
    pub fn checked_sub(&self, rhs: impl AsRational) -> Result<Self, RationalError> {
        Ok(self - rhs.as_rational())
    }

    /// `self · rhs`. Never fails.
    pub fn checked_mul(&self, rhs: impl AsRational) -> Result<Self, RationalError> {
        Ok(self * rhs.as_rational())
    }

    /// `self / rhs`; dividing by zero is an error.
    pub fn checked_div(&self, rhs: impl AsRational) -> Result<Self, RationalError> {
        let rhs = rhs.as_rational();
        match &rhs.0 {
            Repr::Small { num: 0, .. } => Err(RationalError::DivisionByZero),
            Repr::Small { num, den } => Ok(self * &Self::new(*den, *num)?),
            Repr::Big(r) => Ok(Self::from_ratio(self.to_ratio() / &**r)),
        }
    }

    /// The decimal expansion if it terminates within `max_digits` places.
    pub fn terminating_decimal(&self, max_digits: usize) -> Option<String> {
        let (num, den) = (self.numer(), self.denom());
        let mut d = den.clone();
        let (two, five) = (BigInt::from(2), BigInt::from(5));
        let mut twos = 0usize;
        let mut fives = 0usize;
        while d.is_even() {
            d /= &two;
            twos += 1;
        }
        while (&d % &five).is_zero() {
            d /= &five;
            fives += 1;
        }
        if !d.is_one() {
            return None;
        }
        let places = twos.max(fives);
        if places > max_digits {
            return None;
        }
        let scale = num_traits::pow(BigInt::from(10), places);
        let scaled = num * (&scale / den);
        let sign = if scaled.is_negative() { "-" } else { "" };
        let abs = scaled.abs();
        if places == 0 {
            return Some(format!("{sign}{abs}"));
        }
        let (int, frac) = abs.div_rem(&scale);
        Some(format!("{sign}{int}.{frac:0>places$}"))
    }

    /// True when the numerator or the denominator has more than [`SHORT_DIGITS`] digits.
    pub fn is_long(&self) -> bool {
        let lim = 10i128.pow(SHORT_DIGITS as u32);
        match &self.0 {
            Repr::Small { num, den } => num.abs() >= lim || *den >= lim,
            Repr::Big(_) => true,
        }
    }

    /// The value as a student reads it: a decimal where it terminates within six places, the
    /// exact fraction where it is short (`7/3`), else the decimal rounded to `decimals` places
    /// and marked `≈` (`≈0.333333`).
    pub fn to_short_string(&self, decimals: usize) -> String {
        if let Some(d) = self.terminating_decimal(6)
            && !self.is_long()
        {
            return d;
        }
        if !self.is_long() {
            return self.to_string();
        }
        format!("≈{}", crate::value::format_decimal(self.to_f64(), decimals))
    }
}

/// A [`Rational`] or a reference to one, as the right operand of the checked operations.
pub trait AsRational {
    /// The number.
    fn as_rational(&self) -> &Rational;
}

impl AsRational for Rational {
    fn as_rational(&self) -> &Rational {
        self
    }
}

impl<T: AsRational + ?Sized> AsRational for &T {
    fn as_rational(&self) -> &Rational {
        (**self).as_rational()
    }
}

impl PartialEq<Rational> for &Rational {
    fn eq(&self, other: &Rational) -> bool {
        **self == *other
    }
}

impl PartialOrd<Rational> for &Rational {
    fn partial_cmp(&self, other: &Rational) -> Option<Ordering> {
        Some((**self).cmp(other))
    }
}

impl PartialEq<&Rational> for Rational {
    fn eq(&self, other: &&Rational) -> bool {
        *self == **other
    }
}

impl PartialOrd<&Rational> for Rational {
    fn partial_cmp(&self, other: &&Rational) -> Option<Ordering> {
        Some(self.cmp(*other))
    }
}

/// `x` clamped to the `i128` range.
fn saturate(x: &BigInt) -> i128 {
    x.to_i128().unwrap_or(if x.is_negative() {
        i128::MIN
    } else {
        i128::MAX
    })
}

impl<'a> std::ops::Add<&'a Rational> for &'a Rational {
    type Output = Rational;
    fn add(self, rhs: &'a Rational) -> Rational {
        if let (Repr::Small { num: a, den: b }, Repr::Small { num: c, den: d }) = (&self.0, &rhs.0)
        {
            let g = gcd(*b, *d).max(1);
            let l = b / g;
            let num = a
                .checked_mul(d / g)
                .zip(c.checked_mul(l))
                .and_then(|(x, y)| x.checked_add(y));
            if let (Some(n), Some(den)) = (num, l.checked_mul(*d))
                && let Ok(r) = Rational::new(n, den)
            {
                return r;
            }
        }
        Rational::from_ratio(self.to_ratio() + rhs.to_ratio())
    }
}

impl<'a> std::ops::Sub<&'a Rational> for &'a Rational {
    type Output = Rational;
    fn sub(self, rhs: &'a Rational) -> Rational {
        self + &(-rhs)
    }
}

impl<'a> std::ops::Mul<&'a Rational> for &'a Rational {
    type Output = Rational;
    fn mul(self, rhs: &'a Rational) -> Rational {
        if let (Repr::Small { num: a, den: b }, Repr::Small { num: c, den: d }) = (&self.0, &rhs.0)
        {
            let g1 = gcd(*a, *d).max(1);
            let g2 = gcd(*c, *b).max(1);
            let num = (a / g1).checked_mul(c / g2);
            let den = (b / g2).checked_mul(d / g1);
            if let (Some(n), Some(den)) = (num, den)
                && let Ok(r) = Rational::new(n, den)
            {
                return r;
            }
        }
        Rational::from_ratio(self.to_ratio() * rhs.to_ratio())
    }
}

impl std::ops::Neg for &Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        match &self.0 {
            // num > i128::MIN for every small value, so the negation does not overflow.
            Repr::Small { num, den } => Rational(Repr::Small {
                num: -num,
                den: *den,
            }),
            Repr::Big(r) => Rational::from_ratio(-(**r).clone()),
        }
    }
}

impl std::ops::Neg for Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        -&self
    }
}

impl From<Rational> for String {
    fn from(r: Rational) -> Self {
        r.to_string()
    }
}

impl TryFrom<String> for Rational {
    type Error = RationalError;
    fn try_from(s: String) -> Result<Self, Self::Error> {
        Rational::parse(&s)
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Rational {
    fn cmp(&self, other: &Self) -> Ordering {
        if let (Repr::Small { num: a, den: b }, Repr::Small { num: c, den: d }) =
            (&self.0, &other.0)
            && let (Some(l), Some(r)) = (a.checked_mul(*d), c.checked_mul(*b))
        {
            return l.cmp(&r);
        }
        self.to_ratio().cmp(&other.to_ratio())
    }
}

impl fmt::Display for Rational {
    /// `3`, `-1/2`, never a decimal: the exact value.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            Repr::Small { num, den: 1 } => write!(f, "{num}"),
            Repr::Small { num, den } => write!(f, "{num}/{den}"),
            Repr::Big(r) if r.is_integer() => write!(f, "{}", r.numer()),
            Repr::Big(r) => write!(f, "{}/{}", r.numer(), r.denom()),
        }
    }
}

impl fmt::Debug for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Rational({self})")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_decimals_exactly() {
        assert_eq!(
            Rational::parse("0.25").unwrap(),
            Rational::new(1, 4).unwrap()
        );
        assert_eq!(
            Rational::parse("-1.5").unwrap(),
            Rational::new(-3, 2).unwrap()
        );
        assert_eq!(
            Rational::parse("3/6").unwrap(),
            Rational::new(1, 2).unwrap()
        );
        assert_eq!(Rational::parse("2e2").unwrap(), Rational::int(200));
        assert_eq!(Rational::parse(".5").unwrap(), Rational::new(1, 2).unwrap());
        assert!(Rational::parse("abc").is_err());
        assert!(Rational::parse("").is_err());
        assert!(Rational::parse("1/0").is_err());
        assert!(Rational::parse("NaN").is_err());
        assert!(Rational::parse("1.2.3").is_err());
    }

    #[test]
    fn arithmetic_and_rounding() {
        let a = Rational::new(7, 3).unwrap();
        let b = Rational::new(-1, 6).unwrap();
        assert_eq!(a.checked_add(&b).unwrap(), Rational::new(13, 6).unwrap());
        assert_eq!(a.checked_mul(&b).unwrap(), Rational::new(-7, 18).unwrap());
        assert_eq!(a.checked_div(&b).unwrap(), Rational::int(-14));
        assert_eq!(a.floor(), 2);
        assert_eq!(a.ceil(), 3);
        assert_eq!(Rational::new(-7, 3).unwrap().floor(), -3);
        assert_eq!(Rational::new(-7, 3).unwrap().ceil(), -2);
        assert_eq!(Rational::int(4).ceil(), 4);
        assert!(Rational::new(1, 3).unwrap() < Rational::new(1, 2).unwrap());
    }

    #[test]
    fn decimals() {
        assert_eq!(
            Rational::new(-1, 8)
                .unwrap()
                .terminating_decimal(6)
                .as_deref(),
            Some("-0.125")
        );
        assert_eq!(Rational::new(1, 3).unwrap().terminating_decimal(6), None);
        assert_eq!(
            Rational::int(5).terminating_decimal(6).as_deref(),
            Some("5")
        );
        assert_eq!(Rational::new(1, 3).unwrap().to_string(), "1/3");
    }

    #[test]
    fn large_values_are_exact_and_come_back_small() {
        let big = Rational::new(i128::MAX / 2, 1).unwrap();
        let sq = big.checked_mul(&big).unwrap();
        assert!(matches!(sq.0, Repr::Big(_)));
        assert_eq!(sq.checked_div(&big).unwrap(), big);
        assert!(matches!(
            sq.checked_div(&big).unwrap().0,
            Repr::Small { .. }
        ));
        assert_eq!(
            Rational::new(i128::MIN, 2).unwrap(),
            Rational::new(i128::MIN / 2, 1).unwrap()
        );
        assert_eq!(
            -Rational::new(i128::MIN, 1).unwrap(),
            Rational::parse("170141183460469231731687303715884105728").unwrap()
        );
        let third = Rational::new(1, 3).unwrap();
        let tiny = Rational::parse("1e-40").unwrap();
        let sum = third.checked_add(&tiny).unwrap();
        assert!(sum > third);
        assert_eq!(sum.checked_sub(&tiny).unwrap(), third);
        assert_eq!(
            Rational::parse(&sum.to_string()).unwrap(),
            sum,
            "the exact text reads back"
        );
    }

    #[test]
    fn seventeen_digit_decimals_parse_exactly() {
        let r = Rational::parse("0.12345678901234567").unwrap();
        assert_eq!(r.to_string(), "12345678901234567/100000000000000000");
        assert!(r.is_long());
        assert_eq!(r.to_short_string(6), "≈0.123457");
        let e = Rational::parse("-1.2345678901234567e-300").unwrap();
        assert!(e < Rational::ZERO);
        assert!((e.to_f64() - -1.234_567_890_123_456_7e-300).abs() < 1e-310);
        assert!(matches!(
            Rational::parse("1e1001"),
            Err(RationalError::ExponentOutOfRange(_))
        ));
        assert!(Rational::parse("1e1000").is_ok());
    }

    #[test]
    fn short_strings() {
        assert_eq!(Rational::new(1, 6).unwrap().to_short_string(6), "1/6");
        assert_eq!(Rational::new(7, 3).unwrap().to_short_string(6), "7/3");
        assert_eq!(Rational::new(-1, 8).unwrap().to_short_string(6), "-0.125");
        assert_eq!(Rational::int(12).to_short_string(6), "12");
        let long = Rational::new(1, 3_000_000_000_000).unwrap();
        assert!(long.is_long());
        assert_eq!(long.to_short_string(15), "≈0.000000000000333");
    }
}
