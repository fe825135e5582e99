//! Property tests at the command line's boundaries: the number and list parsers take any
//! string, and `trace --load` takes any mutation of a valid trace, without a panic.
#![allow(clippy::unwrap_used)]

use cg_core::{Format, Lang, Trace};
use cg_workbench::cli;
use proptest::prelude::*;
use std::sync::OnceLock;

/// Strings that look like the numbers and lists the flags take, and any string at all.
fn flag_text() -> impl Strategy<Value = String> {
    prop_oneof![
        "[-+0-9.,/eE \t]{0,40}",
        "[-0-9]{0,45}(/[-0-9]{0,45})?",
        "[-+0-9.eEinfatyNI,/ ]{0,30}",
        any::<String>(),
    ]
}

/// Calls every parser of the command line with `s`. Each returns `Ok` or `Err`; a value it
/// accepts is finite where the parser promises so.
fn parse_all(s: &str) {
    if let Ok(v) = cli::parse_floats(s) {
        assert!(v.iter().all(|x| x.is_finite()), "{s:?}: {v:?}");
    }
    for maps in [cli::MatrixMapsArg::XyzToRgb, cli::MatrixMapsArg::RgbToXyz] {
        let _ = cli::parse_matrix(s, maps);
    }
    if let Ok(p) = cli::parse_points2(s) {
        assert!(!p.0.is_empty());
    }
    if let Ok(p) = cli::parse_points4(s) {
        assert!(!p.0.is_empty());
    }
    let _ = cli::parse_point4(s);
    if let Ok(x) = cli::parse_real(s) {
        assert!(x.is_finite(), "{s:?}: {x}");
    }
    if let Ok(v) = cli::parse_vec3(s) {
        assert!(v.iter().all(|x| x.is_finite()), "{s:?}: {v:?}");
    }
    let _ = cli::parse_colour(s);
    let _ = cli::parse_int_pair(s);
    let _ = cli::parse_num_pair(s);
    let _ = cli::parse_rect(s);
    for n in 0..5 {
        if let Ok(v) = cli::parse_numbers(s, n) {
            assert_eq!(v.len(), n);
        }
    }
    let _ = cli::parse_size(s);
    // An integer flag takes exactly the numbers whose exact value is whole.
    if let Ok(n) = cli::numbers::parse_u64(s) {
        let r = cg_core::Rational::parse(s).expect("an integer flag's number is a number");
        assert!(r.is_integer() && r.floor() == i128::from(n), "{s:?}: {n}");
    }
    let _ = cg_core::scanline::parse_polygon(s);
    let _ = cg_core::scanline::parse_colours(s);
    let _ = cg_core::Rational::parse(s);
    // The one line an error becomes has no line break, whatever the input.
    let line = cli::Failure::Input(format!("'{s}' is not a number")).line(Lang::En);
    assert_eq!(line.lines().count(), 1, "{line:?}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn parsers_never_panic(s in flag_text()) {
        parse_all(&s);
    }

    #[test]
    fn lists_of_numbers_never_panic(parts in prop::collection::vec(flag_text(), 0..6), sep in "[, ]") {
        parse_all(&parts.join(&sep));
    }
}

/// The JSON of every sample trace, made once by the binary.
fn valid_traces() -> &'static [String] {
    static TRACES: OnceLock<Vec<String>> = OnceLock::new();
    TRACES.get_or_init(|| {
        crate::samples::SAMPLES
            .iter()
            .map(|(_, args)| {
                let out = std::process::Command::new(env!("CARGO_BIN_EXE_cg-workbench"))
                    .arg("trace")
                    .args(*args)
                    .args(["--format", "json"])
                    .output()
                    .unwrap();
                assert!(out.status.success(), "{args:?}");
                String::from_utf8(out.stdout).unwrap()
            })
            .collect()
    })
}

/// What `trace --load` does with a file's text: load, then print in every format and
/// language. Either step may refuse; neither may panic.
fn load_and_print(text: &str) -> bool {
    let Ok(trace) = Trace::from_json(text) else {
        return false;
    };
    for format in Format::ALL {
        for lang in [Lang::En, Lang::De] {
            let out = cg_core::export::render(&trace, format, lang, 4);
            if format == Format::Tex {
                assert!(out.is_ascii(), "{out}");
            }
        }
    }
    let _ = cli::non_finite(&trace, Lang::En);
    true
}

#[derive(Debug, Clone)]
enum Mutation {
    /// Cut the text at this fraction of its length.
    Truncate(f64),
    /// Set the byte at this fraction to a value.
    Byte(f64, u8),
    /// Remove the bytes from one fraction to another.
    Remove(f64, f64),
    /// Replace the n-th number with a text.
    Number(usize, String),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (0.0..1.0f64).prop_map(Mutation::Truncate),
        (0.0..1.0f64, any::<u8>()).prop_map(|(f, b)| Mutation::Byte(f, b)),
        (0.0..1.0f64, 0.0..0.05f64).prop_map(|(f, l)| Mutation::Remove(f, l)),
        (
            0usize..400,
            prop_oneof![
                Just("-1".to_string()),
                Just("0".to_string()),
                Just("18446744073709551615".to_string()),
                Just("-9223372036854775808".to_string()),
                Just("1e308".to_string()),
                Just("1e999".to_string()),
                Just("4294967296".to_string()),
                Just("null".to_string()),
                Just("\"x\"".to_string()),
                Just("[]".to_string()),
                Just("{\"num\":1,\"den\":0}".to_string()),
                "-?[0-9]{1,25}(\\.[0-9]{1,5})?",
            ]
        )
            .prop_map(|(n, t)| Mutation::Number(n, t)),
    ]
}

fn apply(text: &str, m: &Mutation) -> Vec<u8> {
    let mut b = text.as_bytes().to_vec();
    let at = |f: f64| ((b.len() as f64 * f) as usize).min(b.len().saturating_sub(1));
    match m {
        Mutation::Truncate(f) => b.truncate(at(*f)),
        Mutation::Byte(f, v) => {
            let i = at(*f);
            if let Some(x) = b.get_mut(i) {
                *x = *v;
            }
        }
        Mutation::Remove(f, l) => {
            let i = at(*f);
            let j = (i + (b.len() as f64 * l) as usize).min(b.len());
            b.drain(i..j);
        }
        Mutation::Number(n, t) => {
            // The n-th run of digits (counted cyclically) becomes `t`.
            let runs: Vec<(usize, usize)> = {
                let mut v = Vec::new();
                let mut i = 0;
                while i < b.len() {
                    if b[i].is_ascii_digit() {
                        let s = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
                        while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
                            i += 1;
                        }
                        v.push((s, i));
                    } else {
                        i += 1;
                    }
                }
                v
            };
            if !runs.is_empty() {
                let (s, e) = runs[n % runs.len()];
                b.splice(s..e, t.bytes());
            }
        }
    }
    b
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn loading_a_mutated_trace_never_panics(
        which in 0usize..64,
        mutations in prop::collection::vec(mutation(), 1..4),
    ) {
        let traces = valid_traces();
        let original = &traces[which % traces.len()];
        let mut text = original.clone();
        for m in &mutations {
            // `trace --load` refuses text that is not UTF-8 before parsing.
            text = String::from_utf8_lossy(&apply(&text, m)).into_owned();
        }
        load_and_print(&text);
    }
}

#[test]
fn changed_numbers_often_still_load_and_print() {
    // The mutations reach the exports, not only the JSON parser: a trace whose numbers are
    // changed is often still a trace.
    let (mut loaded, mut tried) = (0, 0);
    for original in valid_traces() {
        for n in 0..40 {
            for t in ["-1", "0", "18446744073709551615", "1e308", "4294967296"] {
                let text =
                    String::from_utf8(apply(original, &Mutation::Number(n, t.into()))).unwrap();
                tried += 1;
                if load_and_print(&text) {
                    loaded += 1;
                }
            }
        }
    }
    assert!(loaded * 4 > tried, "{loaded} of {tried} loaded");
}

#[test]
fn parsers_take_the_extremes() {
    for s in [
        "-9223372036854775808,0",
        "9223372036854775807,-9223372036854775808",
        "-9223372036854775808,0 1,1 2,2",
        "-170141183460469231731687303715884105728",
        "170141183460469231731687303715884105727/-1",
        "1/0",
        "-0/-0",
        "1e308,1e308,1e308",
        "1e-400",
        "0x10",
        "1_000",
        "\u{0}",
        "1\n2",
        "",
        ",",
        " , , ",
    ] {
        parse_all(s);
    }
}

#[test]
fn every_valid_sample_loads_back() {
    for (json, (name, _)) in valid_traces().iter().zip(crate::samples::SAMPLES) {
        let t = Trace::from_json(json).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(cli::non_finite(&t, Lang::En), None, "{name}");
        assert!(load_and_print(json), "{name}");
    }
}
