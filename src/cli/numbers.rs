//! The one number grammar of the command line: every flag that takes numbers reads them here.
//!
//! ```text
//! number   = [sign] decimal [exponent] [ "/" [sign] decimal [exponent] ]
//! decimal  = digits [ "." [digits] ] | "." digits
//! exponent = ("e" | "E") [sign] digits
//! ```
//!
//! So `3`, `-0.25`, `1e-3` and `1/3` are numbers everywhere: an exact flag (clipping, the
//! window-to-viewport mapping) keeps the fraction, a real flag (camera, lighting, colour) takes
//! the nearest `f64` (a plain number correctly rounded, a fraction as the quotient of its two
//! parts), an integer flag (pixels, counts, Bresenham's endpoints) takes a number whose value
//! is whole (`6/2` is 3). Words such as `NaN` or `inf` are refused as not finite.
//!
//! Every error is a [`NumberError`] in English and German; the flag is put in front where the
//! error is reported (`error: --eye: 'x' is not a number …`).

use cg_core::phong::Term;
use cg_core::rational::RationalError;
use cg_core::{Lang, Rational};

/// Why a flag's text is not the numbers it needs, in English and in German.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NumberError {
    /// English.
    pub en: String,
    /// German.
    pub de: String,
}

impl NumberError {
    /// An error in English and German.
    pub(crate) fn new(en: impl Into<String>, de: impl Into<String>) -> Self {
        Self {
            en: en.into(),
            de: de.into(),
        }
    }

    /// The text in `lang`.
    pub fn text(&self, lang: Lang) -> &str {
        lang.pick(&self.en, &self.de)
    }

    /// The error with a prefix in both languages (`vertex 2: …`).
    fn prefixed(self, en: &str, de: &str) -> Self {
        Self::new(format!("{en}: {}", self.en), format!("{de}: {}", self.de))
    }

    fn not_a_number(t: &str) -> Self {
        Self::new(
            format!(
                "'{t}' is not a number (write an integer, a decimal such as -0.25 or 1e-3, or a fraction such as 1/3)"
            ),
            format!(
                "'{t}' ist keine Zahl (erlaubt sind ganze Zahlen, Dezimalzahlen wie -0.25 oder 1e-3 und Brüche wie 1/3)"
            ),
        )
    }

    fn not_finite(t: &str) -> Self {
        Self::new(
            format!("'{t}' is not a finite number"),
            format!("'{t}' ist keine endliche Zahl"),
        )
    }

    fn not_an_integer(t: &str) -> Self {
        Self::new(
            format!("'{t}' is not an integer"),
            format!("'{t}' ist keine ganze Zahl"),
        )
    }

    fn count(n: usize, got: usize) -> Self {
        Self::new(
            format!("expected {n} comma-separated numbers, got {got}"),
            format!("erwartet werden {n} durch Kommas getrennte Zahlen, angegeben sind {got}"),
        )
    }
}

impl std::fmt::Display for NumberError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.en)
    }
}

impl std::error::Error for NumberError {}

/// Whether `t` is a number of the grammar (without reading its value).
fn is_number(t: &str) -> bool {
    fn part(p: &str) -> bool {
        let p = p.strip_prefix(['-', '+']).unwrap_or(p);
        let (mantissa, exponent) = match p.find(['e', 'E']) {
            Some(i) => (&p[..i], Some(&p[i + 1..])),
            None => (p, None),
        };
        let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        let digits = |s: &str| s.bytes().all(|b| b.is_ascii_digit());
        let exponent_ok = exponent.is_none_or(|e| {
            let e = e.strip_prefix(['-', '+']).unwrap_or(e);
            !e.is_empty() && digits(e)
        });
        !(int.is_empty() && frac.is_empty()) && digits(int) && digits(frac) && exponent_ok
    }
    match t.split_once('/') {
        Some((a, b)) => part(a) && part(b),
        None => part(t),
    }
}

/// Whether `t` names NaN or an infinity, as `f64`'s parser would read it.
fn is_non_finite_word(t: &str) -> bool {
    let w = t.trim_start_matches(['-', '+']).to_ascii_lowercase();
    matches!(w.as_str(), "nan" | "inf" | "infinity")
}

/// The trimmed text of a number in the grammar, or why it is none (NaN and the infinities
/// are named as such).
fn number_text(text: &str) -> Result<&str, NumberError> {
    let t = text.trim();
    if is_non_finite_word(t) {
        Err(NumberError::not_finite(t))
    } else if is_number(t) {
        Ok(t)
    } else {
        Err(NumberError::not_a_number(t))
    }
}

/// One exact number.
pub fn exact(text: &str) -> Result<Rational, NumberError> {
    let t = number_text(text)?;
    Rational::parse(t).map_err(|e| match e {
        RationalError::DivisionByZero => NumberError::new(
            format!("'{t}' divides by zero"),
            format!("'{t}' teilt durch null"),
        ),
        RationalError::ExponentOutOfRange(_) => NumberError::new(
            format!(
                "the exponent of '{t}' is beyond ±{}",
                cg_core::rational::MAX_EXPONENT
            ),
            format!(
                "der Exponent von '{t}' liegt jenseits von ±{}",
                cg_core::rational::MAX_EXPONENT
            ),
        ),
        RationalError::Parse(_) => NumberError::not_a_number(t),
    })
}

/// One real number, the nearest `f64`; NaN and infinities are refused.
pub fn real(text: &str) -> Result<f64, NumberError> {
    let t = number_text(text)?;
    let plain = |p: &str| p.parse::<f64>().map_err(|_| NumberError::not_a_number(t));
    let x = match t.split_once('/') {
        Some((a, b)) => {
            let (a, b) = (plain(a)?, plain(b)?);
            if b == 0.0 {
                return Err(NumberError::new(
                    format!("'{t}' divides by zero"),
                    format!("'{t}' teilt durch null"),
                ));
            }
            a / b
        }
        None => plain(t)?,
    };
    if x.is_finite() {
        Ok(x)
    } else {
        Err(NumberError::new(
            format!("'{t}' is too large to be a finite number"),
            format!("'{t}' ist zu groß für eine endliche Zahl"),
        ))
    }
}

/// One integer in `lo..=hi`: a number of the grammar whose value is whole.
pub fn integer(text: &str, lo: i128, hi: i128) -> Result<i128, NumberError> {
    let t = text.trim();
    let outside = || {
        NumberError::new(
            format!("'{t}' is outside {lo}–{hi}"),
            format!("'{t}' liegt außerhalb von {lo}–{hi}"),
        )
    };
    if !is_number(t) {
        return Err(NumberError::not_an_integer(t));
    }
    let r = match Rational::parse(t) {
        Ok(r) => r,
        // A huge positive exponent: an integer far outside any flag's range.
        Err(RationalError::ExponentOutOfRange(_))
            if !t.contains('/') && !t.trim_start_matches(['-', '+']).contains('-') =>
        {
            return Err(outside());
        }
        Err(_) => return Err(NumberError::not_an_integer(t)),
    };
    if !r.is_integer() {
        return Err(NumberError::not_an_integer(t));
    }
    let n = r.floor();
    if n < lo || n > hi {
        return Err(outside());
    }
    Ok(n)
}

/// `s` split at commas into exactly `n` parts.
fn split(s: &str, n: usize) -> Result<Vec<&str>, NumberError> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() == n {
        Ok(parts)
    } else {
        Err(NumberError::count(n, parts.len()))
    }
}

/// `n` comma-separated exact numbers.
pub fn parse_numbers(s: &str, n: usize) -> Result<Vec<Rational>, NumberError> {
    split(s, n)?.into_iter().map(exact).collect()
}

/// Comma-separated real numbers, any count.
pub fn parse_floats(s: &str) -> Result<Vec<f64>, NumberError> {
    s.split(',').map(real).collect()
}

/// One real number (a value parser).
pub fn parse_real(s: &str) -> Result<f64, NumberError> {
    real(s)
}

/// `X,Y,Z` as three real numbers.
pub fn parse_vec3(s: &str) -> Result<[f64; 3], NumberError> {
    let p = split(s, 3)?;
    Ok([real(p[0])?, real(p[1])?, real(p[2])?])
}

/// A colour term: `R,G,B`, or one number for grey.
pub fn parse_colour(s: &str) -> Result<Term, NumberError> {
    if s.contains(',') {
        let p = split(s, 3).map_err(|e| {
            NumberError::new(
                format!("{} (a colour is R,G,B or one number)", e.en),
                format!("{} (eine Farbe ist R,G,B oder eine Zahl)", e.de),
            )
        })?;
        Ok(Term::Rgb([real(p[0])?, real(p[1])?, real(p[2])?]))
    } else {
        real(s).map(Term::Grey)
    }
}

/// `X,Y` as two integers (any `i64`; the core checks its own range).
pub fn parse_int_pair(s: &str) -> Result<[i64; 2], NumberError> {
    let p = split(s, 2)?;
    let int = |t: &str| {
        integer(t, i128::from(i64::MIN), i128::from(i64::MAX))
            .map(|n| n as i64)
            .map_err(|e| e.prefixed("coordinate", "Koordinate"))
    };
    Ok([int(p[0])?, int(p[1])?])
}

/// `W,H` as two whole numbers of pixels.
pub fn parse_size(s: &str) -> Result<[u32; 2], NumberError> {
    let p = split(s, 2)?;
    let px = |t: &str| integer(t, 0, i128::from(u32::MAX)).map(|n| n as u32);
    Ok([px(p[0])?, px(p[1])?])
}

/// A whole number in `0..=u32::MAX` (a value parser).
pub fn parse_u32(s: &str) -> Result<u32, NumberError> {
    integer(s, 0, i128::from(u32::MAX)).map(|n| n as u32)
}

/// A whole number in `0..=u64::MAX` (a value parser).
pub fn parse_u64(s: &str) -> Result<u64, NumberError> {
    integer(s, 0, i128::from(u64::MAX)).map(|n| n as u64)
}

/// A whole number in `0..=usize::MAX` (a value parser).
pub fn parse_usize(s: &str) -> Result<usize, NumberError> {
    integer(s, 0, usize::MAX as i128).map(|n| n as usize)
}

/// Integers separated by spaces or commas (`"100 102 103"`, `"1,2,3"`), any count; each in
/// `lo..=hi`. An empty list is an empty vector (the core says why it cannot use it).
pub fn int_list(s: &str, lo: i128, hi: i128) -> Result<Vec<i64>, NumberError> {
    s.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .enumerate()
        .map(|(i, t)| {
            integer(t, lo, hi)
                .map(|n| n as i64)
                .map_err(|e| e.prefixed(&format!("value {}", i + 1), &format!("Wert {}", i + 1)))
        })
        .collect()
}

/// `X,Y` as two exact numbers.
pub fn parse_num_pair(s: &str) -> Result<[Rational; 2], NumberError> {
    let v = parse_numbers(s, 2)?;
    Ok([v[0].clone(), v[1].clone()])
}

/// `XMIN,YMIN,XMAX,YMAX`.
pub fn parse_rect(s: &str) -> Result<[Rational; 4], NumberError> {
    let v = parse_numbers(s, 4)?;
    Ok([v[0].clone(), v[1].clone(), v[2].clone(), v[3].clone()])
}

/// `X,Y,Z,W`.
pub fn parse_point4(s: &str) -> Result<[Rational; 4], NumberError> {
    let v = parse_numbers(s, 4)?;
    Ok([v[0].clone(), v[1].clone(), v[2].clone(), v[3].clone()])
}

/// Points `X,Y X,Y ...`.
#[derive(Debug, Clone)]
pub struct PointList2(pub Vec<[Rational; 2]>);

/// Points `X,Y,Z,W X,Y,Z,W ...`.
#[derive(Debug, Clone)]
pub struct PointList4(pub Vec<[Rational; 4]>);

fn parse_point_list<const N: usize>(s: &str) -> Result<Vec<[Rational; N]>, NumberError> {
    let tokens: Vec<&str> = s.split_whitespace().collect();
    if tokens.is_empty() {
        return Err(NumberError::new(
            "no vertices given",
            "keine Eckpunkte angegeben",
        ));
    }
    tokens
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let v = parse_numbers(t, N).map_err(|e| {
                e.prefixed(&format!("vertex {}", i + 1), &format!("Eckpunkt {}", i + 1))
            })?;
            let mut out = [Rational::ZERO; N];
            out.clone_from_slice(&v);
            Ok(out)
        })
        .collect()
}

/// Parses `X,Y X,Y ...` (vertices separated by spaces).
pub fn parse_points2(s: &str) -> Result<PointList2, NumberError> {
    parse_point_list::<2>(s).map(PointList2)
}

/// Parses `X,Y,Z,W X,Y,Z,W ...` (vertices separated by spaces).
pub fn parse_points4(s: &str) -> Result<PointList4, NumberError> {
    parse_point_list::<4>(s).map(PointList4)
}

/// The flag and the error of a value clap refused because a number parser here refused it,
/// as one line in `lang` (`--eye: 'x' is not a number …`); `None` for other clap errors.
pub fn clap_error_line(e: &clap::Error, lang: Lang) -> Option<String> {
    use clap::error::{ContextKind, ContextValue};
    let source = std::error::Error::source(e)?;
    let number = source.downcast_ref::<NumberError>()?;
    let flag = match e.get(ContextKind::InvalidArg) {
        Some(ContextValue::String(s)) => s.split_whitespace().next().unwrap_or("").to_string(),
        _ => String::new(),
    };
    let prefix = lang.pick("error", "Fehler");
    Some(if flag.is_empty() {
        format!("{prefix}: {}", number.text(lang))
    } else {
        format!("{prefix}: {flag}: {}", number.text(lang))
    })
}

/// The language a raw command line asks for (`--lang de` or `--lang=de`), for the errors
/// clap reports before the arguments are parsed.
pub fn lang_of_args(args: &[String]) -> Lang {
    let mut lang = Lang::En;
    for (i, a) in args.iter().enumerate() {
        let value = match a.strip_prefix("--lang=") {
            Some(v) => Some(v),
            None if a == "--lang" => args.get(i + 1).map(String::as_str),
            None => None,
        };
        match value {
            Some("de") => lang = Lang::De,
            Some("en") => lang = Lang::En,
            _ => {}
        }
    }
    lang
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Rational {
        Rational::parse(s).unwrap_or(Rational::ZERO)
    }

    #[test]
    fn one_grammar_three_readings() {
        assert_eq!(exact("1/3").ok(), Rational::new(1, 3).ok());
        assert_eq!(exact(" -0.25 ").ok(), Some(q("-1/4")));
        assert_eq!(exact("1e-3").ok(), Rational::new(1, 1000).ok());
        assert_eq!(exact("1.5/0.5").ok(), Some(Rational::int(3)));
        assert_eq!(real("1/3").ok(), Some(1.0 / 3.0));
        assert_eq!(real("0.1").ok(), Some(0.1));
        assert_eq!(real("1e300").ok(), Some(1e300));
        assert_eq!(real("-2/8").ok(), Some(-0.25));
        assert_eq!(integer("6/2", 0, 10).ok(), Some(3));
        assert_eq!(integer("1e3", 0, 1000).ok(), Some(1000));
        assert_eq!(parse_vec3("1/3,1,4").ok(), Some([1.0 / 3.0, 1.0, 4.0]));
        assert_eq!(parse_size("1024,768").ok(), Some([1024, 768]));
    }

    #[test]
    fn refusals_in_both_languages() {
        for t in ["", "x", "1..2", "0x10", "1/", "/2", "1e", "--1", "1,2"] {
            let e = real(t).expect_err(t);
            assert!(e.en.contains("is not a number"), "{t}: {}", e.en);
            assert!(e.de.contains("ist keine Zahl"), "{t}: {}", e.de);
        }
        for t in ["NaN", "inf", "-Infinity"] {
            assert!(real(t).expect_err(t).en.contains("not a finite number"));
        }
        assert!(real("1e309").expect_err("overflow").de.contains("zu groß"));
        assert!(
            real("1/0")
                .expect_err("zero")
                .en
                .contains("divides by zero")
        );
        assert!(
            exact("1/0")
                .expect_err("zero")
                .de
                .contains("teilt durch null")
        );
        assert_eq!(
            exact("1e40").ok(),
            Rational::parse("10000000000000000000000000000000000000000").ok()
        );
        assert!(
            exact("1e1001")
                .expect_err("exponent")
                .de
                .contains("der Exponent von '1e1001'")
        );
        assert_eq!(
            integer("2.5", 0, 9).expect_err("half").de,
            "'2.5' ist keine ganze Zahl"
        );
        assert_eq!(
            integer("10", 0, 9).expect_err("range").en,
            "'10' is outside 0–9"
        );
        assert_eq!(
            parse_vec3("1,2").expect_err("count").de,
            "erwartet werden 3 durch Kommas getrennte Zahlen, angegeben sind 2"
        );
        assert_eq!(
            parse_points2("0,0 1,x").expect_err("vertex").en,
            "vertex 2: 'x' is not a number (write an integer, a decimal such as -0.25 or 1e-3, or a fraction such as 1/3)"
        );
    }

    #[test]
    fn the_language_is_read_from_the_raw_arguments() {
        let args = |a: &[&str]| a.iter().map(ToString::to_string).collect::<Vec<_>>();
        assert_eq!(lang_of_args(&args(&["x", "--lang", "de"])), Lang::De);
        assert_eq!(lang_of_args(&args(&["x", "--lang=de"])), Lang::De);
        assert_eq!(lang_of_args(&args(&["x", "--eye", "de"])), Lang::En);
    }
}
