//! One way to compare computed floating-point numbers with expected ones, for the tests of
//! every crate of the workspace: equal within `tol`, absolutely near zero and relatively
//! beyond 1 (`|a − b| ≤ tol · max(1, |b|)`).

/// True when `a` is within `tol` of `b` (absolutely for |b| ≤ 1, relatively beyond).
pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

/// True when every component of `a` is [`close`] to the one of `b` (and the lengths agree).
pub fn all_close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| close(*x, *y, tol))
}

/// A number [`assert_close!`] compares, also behind references (the items of an iterator).
pub trait Number {
    /// The number as a double.
    fn value(&self) -> f64;
}

impl Number for f64 {
    fn value(&self) -> f64 {
        *self
    }
}

impl Number for f32 {
    fn value(&self) -> f64 {
        f64::from(*self)
    }
}

impl<T: Number + ?Sized> Number for &T {
    fn value(&self) -> f64 {
        (**self).value()
    }
}

/// Asserts that two numbers (`f64` or `f32`, or references to them) are [`close`]: the default
/// tolerance is 1e-12; a third argument sets it, more arguments are a message.
#[macro_export]
macro_rules! assert_close {
    ($a:expr, $b:expr $(,)?) => {
        $crate::assert_close!($a, $b, 1e-12)
    };
    ($a:expr, $b:expr, $tol:expr $(,)?) => {{
        let (a, b, tol): (f64, f64, f64) = (
            $crate::approx::Number::value(&$a),
            $crate::approx::Number::value(&$b),
            $tol,
        );
        assert!(
            $crate::approx::close(a, b, tol),
            "{} = {a} is not within {tol} of {} = {b}",
            stringify!($a),
            stringify!($b)
        );
    }};
    ($a:expr, $b:expr, $tol:expr, $($msg:tt)+) => {{
        let (a, b, tol): (f64, f64, f64) = (
            $crate::approx::Number::value(&$a),
            $crate::approx::Number::value(&$b),
            $tol,
        );
        assert!(
            $crate::approx::close(a, b, tol),
            "{a} is not within {tol} of {b}: {}",
            format_args!($($msg)+)
        );
    }};
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn absolute_near_zero_relative_beyond_one() {
        assert!(close(1e-13, 0.0, 1e-12));
        assert!(!close(2e-12, 0.0, 1e-12));
        assert!(close(1e6 + 1e-7, 1e6, 1e-12));
        assert!(!close(1e6 + 1e-5, 1e6, 1e-12));
        assert!(!close(f64::NAN, 0.0, 1.0));
        assert!(all_close(&[1.0, 2.0], &[1.0, 2.0 + 1e-13], 1e-12));
        assert!(!all_close(&[1.0], &[1.0, 2.0], 1e-12));
        assert_close!(0.1 + 0.2, 0.3);
        assert_close!(1.0 / 3.0, 0.333_333, 1e-6, "a third");
    }

    #[test]
    #[should_panic(expected = "is not within")]
    fn assert_close_fails_with_both_values() {
        assert_close!(1.0, 1.1, 1e-3);
    }
}
