//! The image-storage and blending cores against an independent Python implementation, and
//! property tests.
//!
//! `scripts/storage_reference.py` draws random texts, sequences, colours and 8×8 blocks and
//! computes them with its own code (a regular-expression RLE decoder, a heapq Huffman tree,
//! scipy's DCT, the OpenGL blend equation with fractions); its output is checked in as
//! `core/tests/data/storage_reference.json`.

// Helpers and strategies of a test: a missing field or a refused input is a failed test.
#![allow(clippy::unwrap_used)]

use cg_core::Rational;
use cg_core::blend::{BlendInput, Factor, PrimitiveKind, PrimitivesInput, blend, primitives};
use cg_core::storage::dct::{DctInput, ZIGZAG, dct};
use cg_core::storage::diff::{DiffInput, diff, undiff};
use cg_core::storage::huffman::{HuffmanInput, huffman};
use cg_core::storage::quantize::{QuantizeInput, quantize};
use cg_core::storage::rle::{RleInput, rle};
use proptest::prelude::*;
use serde_json::Value as Json;
use std::collections::BTreeMap;

fn doc() -> Json {
    let text = include_str!("data/storage_reference.json");
    serde_json::from_str(text).expect("the reference data is JSON")
}

fn list<'a>(d: &'a Json, key: &str) -> &'a Vec<Json> {
    d[key].as_array().expect("a list")
}

fn ints(v: &Json) -> Vec<i64> {
    v.as_array()
        .expect("a list")
        .iter()
        .map(|x| x.as_i64().expect("an integer"))
        .collect()
}

fn q(s: &str) -> Rational {
    Rational::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"))
}

fn encode(text: &str) -> String {
    rle(&RleInput {
        text: text.into(),
        decode: false,
    })
    .unwrap()
    .code
}

fn decode(code: &str) -> String {
    rle(&RleInput {
        text: code.into(),
        decode: true,
    })
    .unwrap()
    .text
}

#[test]
fn rle_matches_the_reference_and_decodes_it() {
    let d = doc();
    let cases = list(&d, "rle");
    assert!(cases.len() >= 40);
    for c in cases {
        let text = c["text"].as_str().unwrap();
        let want = c["encoded"].as_str().unwrap();
        assert_eq!(encode(text), want, "{text:?}");
        assert_eq!(decode(want), text, "{want:?}");
        let r = rle(&RleInput {
            text: text.into(),
            decode: false,
        })
        .unwrap();
        assert_eq!(r.trace.result["encoded"], want);
        assert_eq!(
            r.trace.result["saved"],
            text.chars().count() as i64 - want.chars().count() as i64
        );
    }
}

#[test]
fn huffman_matches_the_heap_reference() {
    let d = doc();
    for c in list(&d, "huffman") {
        let text = c["text"].as_str().unwrap();
        let h = huffman(&HuffmanInput { text: text.into() }).unwrap();
        let want: BTreeMap<char, String> = c["codes"]
            .as_object()
            .unwrap()
            .iter()
            .map(|(k, v)| (k.chars().next().unwrap(), v.as_str().unwrap().to_string()))
            .collect();
        assert_eq!(h.codes, want, "{text:?}");
        assert_eq!(h.bits() as u64, c["bits"].as_u64().unwrap(), "{text:?}");
        assert_eq!(h.trace.result["bits"], c["bits"]);
    }
}

#[test]
fn dct_matches_scipy() {
    let d = doc();
    for c in list(&d, "dct") {
        let input = DctInput {
            block: ints(&c["block"]),
            quality: c["quality"].as_i64().unwrap(),
        };
        let out = dct(&input).unwrap();
        let coef = c["coefficients"].as_array().unwrap();
        for (u, (row, want_row)) in out.coefficients.iter().zip(coef).enumerate() {
            for (v, got) in row.iter().enumerate() {
                let want = want_row[v].as_f64().unwrap();
                assert!((got - want).abs() < 1e-9, "F({u},{v}) {got} vs {want}");
            }
        }
        let rows =
            |key: &str| -> Vec<Vec<i64>> { c[key].as_array().unwrap().iter().map(ints).collect() };
        assert_eq!(
            out.table.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
            rows("table")
        );
        assert_eq!(
            out.quantized.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
            rows("quantized"),
            "quality {}",
            input.quality
        );
        assert_eq!(out.zigzag.to_vec(), ints(&c["zigzag"]));
        assert_eq!(
            out.reconstructed
                .iter()
                .map(|r| r.to_vec())
                .collect::<Vec<_>>(),
            rows("reconstructed"),
            "quality {}",
            input.quality
        );
        assert_eq!(out.trace.result["zigzag"], c["zigzag"]);
    }
    // The block of the JPEG examples at quality 50 begins −26 −3 0 −3 −2 −6 2 −4 1 −3.
    let ex = dct(&DctInput::default()).unwrap();
    assert_eq!(&ex.zigzag[..10], &[-26, -3, 0, -3, -2, -6, 2, -4, 1, -3]);
    assert_eq!(ZIGZAG[2], (1, 0));
}

#[test]
fn blend_matches_the_opengl_equation() {
    let d = doc();
    let cases = list(&d, "blend");
    assert_eq!(cases.len(), 100);
    let four = |v: &Json| -> [Rational; 4] {
        let v: Vec<Rational> = v
            .as_array()
            .unwrap()
            .iter()
            .map(|x| q(x.as_str().unwrap()))
            .collect();
        [v[0].clone(), v[1].clone(), v[2].clone(), v[3].clone()]
    };
    for c in cases {
        let input = BlendInput {
            src: four(&c["src"]),
            dst: four(&c["dst"]),
            sfactor: Factor::parse(c["sfactor"].as_str().unwrap()).unwrap(),
            dfactor: Factor::parse(c["dfactor"].as_str().unwrap()).unwrap(),
        };
        let b = blend(&input).unwrap();
        assert_eq!(b.color(), four(&c["color"]), "{c}");
    }
}

#[test]
fn quantize_diff_and_primitives_match() {
    let d = doc();
    for c in list(&d, "quantize") {
        let rgb = ints(&c["rgb"]);
        let out = quantize(&QuantizeInput {
            rgb: [rgb[0], rgb[1], rgb[2]],
        })
        .unwrap();
        let fields: Vec<i64> = out.fields.iter().map(|&f| i64::from(f)).collect();
        assert_eq!(fields, ints(&c["fields"]));
        assert_eq!(i64::from(out.packed), c["packed"].as_i64().unwrap());
        let back: Vec<i64> = out.rgb.iter().map(|&f| i64::from(f)).collect();
        assert_eq!(back, ints(&c["restored"]));
    }
    for c in list(&d, "diff") {
        let values = ints(&c["values"]);
        let out = diff(&DiffInput {
            values: values.clone(),
        })
        .unwrap();
        assert_eq!(out.encoded, ints(&c["encoded"]));
        assert_eq!(undiff(&out.encoded), values);
    }
    for c in list(&d, "primitives") {
        let n = c["triangles"].as_u64().unwrap() as u32;
        let count = |kind| {
            primitives(&PrimitivesInput {
                kind,
                triangles: n,
                ..PrimitivesInput::default()
            })
            .unwrap()
        };
        assert_eq!(u64::from(count(PrimitiveKind::List).vertices), c["list"]);
        assert_eq!(u64::from(count(PrimitiveKind::Strip).vertices), c["strip"]);
        assert_eq!(u64::from(count(PrimitiveKind::Fan).vertices), c["fan"]);
        let i = count(PrimitiveKind::Indexed);
        assert_eq!(
            vec![i64::from(i.vertices), i64::from(i.indices.unwrap())],
            ints(&c["indexed"])
        );
    }
}

/// Texts rich in runs, digits and backslashes.
fn runny_text() -> impl Strategy<Value = String> {
    prop::collection::vec(
        (
            prop::sample::select(vec!['A', 'B', '0', '7', '\\', ' ', 'ä', '9']),
            1usize..14,
        ),
        1..20,
    )
    .prop_map(|runs| {
        runs.into_iter()
            .flat_map(|(c, n)| std::iter::repeat_n(c, n))
            .collect()
    })
}

/// The optimal total length of a prefix code for `weights`: the sum of the merged weights.
fn optimum(mut weights: Vec<usize>) -> usize {
    if weights.len() == 1 {
        return weights[0];
    }
    let mut total = 0;
    while weights.len() > 1 {
        weights.sort_unstable_by(|a, b| b.cmp(a));
        let (a, b) = (weights.pop().unwrap(), weights.pop().unwrap());
        total += a + b;
        weights.push(a + b);
    }
    total
}

fn unit() -> impl Strategy<Value = Rational> {
    (0i128..=8).prop_map(|n| Rational::new(n, 8).unwrap())
}

fn colour() -> impl Strategy<Value = [Rational; 4]> {
    [unit(), unit(), unit(), unit()]
}

proptest! {
    #[test]
    fn rle_round_trips_any_text(text in runny_text()) {
        let code = encode(&text);
        prop_assert_eq!(decode(&code), text.clone());
        // Never longer than twice the text (an escaped single digit is the worst case).
        prop_assert!(code.chars().count() <= 2 * text.chars().count());
    }

    #[test]
    fn rle_round_trips_arbitrary_strings(text in "\\PC{1,60}") {
        prop_assert_eq!(decode(&encode(&text)), text);
    }

    #[test]
    fn huffman_is_prefix_free_and_optimal(text in "[A-Fa ]{1,80}") {
        let h = huffman(&HuffmanInput { text: text.clone() }).unwrap();
        let codes: Vec<&String> = h.codes.values().collect();
        for (i, a) in codes.iter().enumerate() {
            for (j, b) in codes.iter().enumerate() {
                prop_assert!(i == j || !b.starts_with(a.as_str()), "{} is a prefix of {}", a, b);
            }
        }
        let mut freq: BTreeMap<char, usize> = BTreeMap::new();
        for c in text.chars() {
            *freq.entry(c).or_default() += 1;
        }
        prop_assert_eq!(h.bits(), optimum(freq.values().copied().collect()));
        prop_assert!(h.bits() <= h.fixed_bits);
    }

    #[test]
    fn blending_with_one_and_zero_is_the_identity(src in colour(), dst in colour()) {
        let take = |sfactor, dfactor| blend(&BlendInput {
            src: src.clone(),
            dst: dst.clone(),
            sfactor,
            dfactor,
        }).unwrap().color();
        prop_assert_eq!(take(Factor::One, Factor::Zero), src.clone());
        prop_assert_eq!(take(Factor::Zero, Factor::One), dst.clone());
    }

    #[test]
    fn difference_coding_round_trips(values in prop::collection::vec(-1000i64..1000, 1..50)) {
        let d = diff(&DiffInput { values: values.clone() }).unwrap();
        prop_assert_eq!(undiff(&d.encoded), values);
    }

    #[test]
    fn the_dct_at_quality_100_is_close(block in prop::collection::vec(0i64..=255, 64)) {
        // With every divisor 1 only rounding is lost: at most a few levels per pixel.
        let d = dct(&DctInput { block, quality: 100 }).unwrap();
        prop_assert!(d.max_error() <= 4, "max error {}", d.max_error());
    }
}
