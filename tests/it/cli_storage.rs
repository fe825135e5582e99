//! Contract of the image-storage and blending commands: `trace rle`, `huffman`,
//! `diff-coding`, `quantize`, `dct`, `blend` and `primitives` — the result fields and values of
//! issue #17, and one-line refusals with exit status 2 and nothing on stdout.

use crate::common::{trace_refused as refused, trace_result as result};
use serde_json::Value;

fn ints(v: &Value) -> Vec<i64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not a list: {v}"))
        .iter()
        .map(|x| x.as_i64().unwrap_or(i64::MIN))
        .collect()
}

#[test]
fn rle_encodes_decodes_and_escapes_digits() {
    let r = result(&["rle", "--text", "HAAAALLO"]);
    assert_eq!(r["encoded"], "H4ALLO");
    assert_eq!(r["saved"], 2);
    let d = result(&["rle", "--text", "H4ALLO", "--decode"]);
    assert_eq!(d["decoded"], "HAAAALLO");
    // Digits in the data round-trip through their escape.
    for text in ["A5555B11C", "1234", "\\\\\\x", "-12-", "ÄÄÄÄ 9 9 9"] {
        let code = result(&["rle", "--text", text])["encoded"]
            .as_str()
            .unwrap()
            .to_string();
        let back = result(&["rle", "--text", &code, "--decode"]);
        assert_eq!(back["decoded"], text, "{text} → {code}");
    }
    assert_eq!(
        result(&["rle", "--text", "A5555B11C"])["encoded"],
        "A4\\5B\\1\\1C"
    );
}

#[test]
fn huffman_gives_prefix_free_optimal_codes() {
    let r = result(&["huffman", "--text", "ABRACADABRA"]);
    assert_eq!(r["bits"], 23);
    assert_eq!(r["codes"]["A"], "0");
    assert_eq!(r["codes"]["C"], "100");
    assert_eq!(r["codes"]["R"], "111");
    assert_eq!(r["fixed_bits"], 33);
    let codes: Vec<String> = r["codes"]
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    for a in &codes {
        for b in &codes {
            assert!(a == b || !b.starts_with(a.as_str()), "{a} prefixes {b}");
        }
    }
    assert_eq!(result(&["huffman", "--text", "ZZZ"])["codes"]["Z"], "0");
}

#[test]
fn diff_coding_and_quantize() {
    let r = result(&["diff-coding", "--values", "100 102 103 103 101"]);
    assert_eq!(ints(&r["encoded"]), [100, 2, 1, 0, -2]);
    let r = result(&["diff-coding", "--values", "5,-3,-3"]);
    assert_eq!(ints(&r["encoded"]), [5, -8, 0]);
    let q = result(&["quantize", "--rgb", "200,100,50", "--format", "rgb565"]);
    assert_eq!(q["packed"], (25 << 11) | (25 << 5) | 6);
    assert_eq!(ints(&q["fields"]), [25, 25, 6]);
    assert_eq!(ints(&q["rgb"]), [206, 101, 49]);
    // --format is the pixel format here, and given again the output format: in any order.
    let (code, out, _) =
        crate::common::trace_cli(&["quantize", "--rgb", "200,100,50", "--format", "rgb565"]);
    assert_eq!(code, 0);
    assert!(out.contains("52006"), "{out}");
    let (code, out, _) = crate::common::trace_cli(&[
        "quantize",
        "--format",
        "json",
        "--rgb",
        "200,100,50",
        "--format",
        "rgb565",
    ]);
    assert_eq!(code, 0);
    let json: Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(json["result"]["packed"], 52006);
    let w = result(&["quantize", "--rgb", "255,255,255", "--format", "rgb565"]);
    assert_eq!(
        (w["packed"].as_i64(), ints(&w["rgb"])),
        (Some(65535), vec![255; 3])
    );
}

const EXAMPLE: &str = "52 55 61 66 70 61 64 73 63 59 55 90 109 85 69 72 62 59 68 113 144 104 66 73 63 58 71 122 154 106 70 69 67 61 68 104 126 88 68 70 79 65 60 70 77 68 58 75 85 71 64 59 55 61 65 83 87 79 69 68 65 76 78 94";

#[test]
fn dct_of_the_example_block() {
    let r = result(&["dct", "--block", EXAMPLE]);
    let dc = r["coefficients"][0][0].as_f64().unwrap();
    assert!((dc - -415.375).abs() < 1e-9, "{dc}");
    assert_eq!(r["quantized"][0][0], -26);
    assert_eq!(
        ints(&r["zigzag"])[..12],
        [-26, -3, 0, -3, -2, -6, 2, -4, 1, -3, 1, 1]
    );
    assert_eq!(r["reconstructed"].as_array().unwrap().len(), 8);
    // A higher quality keeps more coefficients and loses less.
    let fine = result(&["dct", "--block", EXAMPLE, "--quality", "90"]);
    let nonzero = |v: &Value| ints(v).iter().filter(|&&x| x != 0).count();
    assert!(nonzero(&fine["zigzag"]) > nonzero(&r["zigzag"]));
    assert!(fine["max_error"].as_i64() < r["max_error"].as_i64());
    let flat = result(&["dct", "--block", &["128"; 64].join(","), "--quality", "100"]);
    assert_eq!(ints(&flat["zigzag"]), vec![0; 64]);
}

#[test]
fn blend_and_primitives() {
    let r = result(&[
        "blend",
        "--src",
        "1,0.5,0,0.75",
        "--dst",
        "0,0.25,1,1",
        "--sfactor",
        "SRC_ALPHA",
        "--dfactor",
        "ONE_MINUS_SRC_ALPHA",
    ]);
    assert_eq!(r["color"], serde_json::json!([0.75, 0.4375, 0.25, 0.8125]));
    // ONE, ONE adds and clamps to 1.
    let add = result(&[
        "blend",
        "--src",
        "0.75,0.5,0,1",
        "--dst",
        "0.5,0.5,0,1",
        "--sfactor",
        "one",
        "--dfactor",
        "one",
    ]);
    assert_eq!(add["color"], serde_json::json!([1.0, 1.0, 0.0, 1.0]));
    for (kind, n, want) in [
        ("list", 6, 18),
        ("strip", 6, 8),
        ("fan", 6, 8),
        ("indexed", 6, 8),
    ] {
        let r = result(&["primitives", "--kind", kind, "--triangles", &n.to_string()]);
        assert_eq!(r["vertices"], want, "{kind}");
    }
    let i = result(&["primitives", "--kind", "indexed", "--triangles", "6"]);
    assert_eq!(i["indices"], 18);
    assert!(result(&["primitives", "--kind", "strip", "--triangles", "6"])["indices"].is_null());
}

#[test]
fn bad_input_is_one_line_and_exit_two() {
    refused(&["rle", "--text", ""], "empty");
    refused(&["rle", "--text", "", "--lang", "de"], "leer");
    refused(
        &["rle", "--text", "A4", "--decode"],
        "not followed by a symbol",
    );
    refused(&["rle", "--text", "A\\", "--decode"], "backslash");
    refused(&["huffman", "--text", ""], "empty");
    refused(&["diff-coding", "--values", ""], "empty");
    refused(&["diff-coding", "--values", "1 x 3"], "value 2");
    refused(&["quantize", "--rgb", "256,0,0"], "0–255");
    refused(&["quantize", "--rgb", "1,2"], "R,G,B");
    refused(
        &["quantize", "--rgb", "1,2,3", "--format", "rgb555"],
        "rgb555",
    );
    refused(
        &[
            "bresenham",
            "--from",
            "0,0",
            "--to",
            "3,1",
            "--format",
            "rgb565",
        ],
        "pixel format",
    );
    refused(&["dct", "--block", "1 2 3"], "64 values");
    refused(&["dct", "--block", &["300"; 64].join(" ")], "outside 0–255");
    refused(
        &["dct", "--block", EXAMPLE, "--quality", "0"],
        "outside 1–100",
    );
    refused(
        &[
            "blend",
            "--src",
            "1,1,1,1",
            "--dst",
            "0,0,0,0",
            "--sfactor",
            "HALF",
            "--dfactor",
            "ONE",
        ],
        "not a blend factor",
    );
    refused(
        &[
            "blend",
            "--src",
            "1,1,1,1",
            "--dst",
            "0,0,0,0",
            "--sfactor",
            "HALF",
            "--dfactor",
            "ONE",
            "--lang",
            "de",
        ],
        "kein Blending-Faktor",
    );
    refused(
        &[
            "blend",
            "--src",
            "2,0,0,1",
            "--dst",
            "0,0,0,0",
            "--sfactor",
            "ONE",
            "--dfactor",
            "ZERO",
        ],
        "outside [0, 1]",
    );
    refused(
        &["primitives", "--kind", "strip", "--triangles", "0"],
        "1–1000",
    );
    refused(
        &["primitives", "--kind", "ring", "--triangles", "3"],
        "ring",
    );
}
