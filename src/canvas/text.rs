//! Text for canvases and controls: numbers as the panels print them, subscripts.

use crate::widgets::number::display;
use cg_core::Rational;

/// A rational as a float, for drawing only.
pub fn f(r: &Rational) -> f64 {
    r.to_f64()
}

/// A point of any dimension as `(a, b, ...)`, decimals where they terminate.
pub fn show_point(p: &[Rational]) -> String {
    let parts: Vec<String> = p.iter().map(display).collect();
    format!("({})", parts.join(", "))
}

/// `n` written with subscript digits: `12` → `₁₂`.
pub fn subscript(n: usize) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '0' => '₀',
            '1' => '₁',
            '2' => '₂',
            '3' => '₃',
            '4' => '₄',
            '5' => '₅',
            '6' => '₆',
            '7' => '₇',
            '8' => '₈',
            _ => '₉',
        })
        .collect()
}

/// `n` written with superscript digits: `12` → `¹²`.
pub fn superscript(n: usize) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    n.to_string()
        .bytes()
        .map(|b| DIGITS[usize::from(b.saturating_sub(b'0')).min(9)])
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn subscript_digits() {
        assert_eq!(super::subscript(12), "₁₂");
        assert_eq!(super::subscript(90), "₉₀");
    }

    #[test]
    fn superscript_digits() {
        assert_eq!(super::superscript(3), "³");
        assert_eq!(super::superscript(105), "¹⁰⁵");
    }
}
