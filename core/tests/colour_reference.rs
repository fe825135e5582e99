//! The colour conversions against independent references: Python's `colorsys` (HLS, HSV),
//! colour-science (CMYK, the CIE RGB and sRGB matrices and conversions, xyY, the CIE 1931
//! table), an atan2/geometric HSI and numpy's matrix inverse. Vectors from
//! `scripts/colour_reference.py`, checked in as `tests/data/colour_reference.json`.

// Exact float equality is meant where it is asserted (table wavelengths, undefined hue = 0).
#![allow(clippy::float_cmp)]

use cg_core::colour::{self, CmykRule, ColourInput, MatrixChoice, Model, matrix, spectral};
use serde_json::Value;

fn data() -> Value {
    serde_json::from_str(include_str!("data/colour_reference.json")).expect("reference JSON")
}

fn vec_of(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

fn mat_of(v: &Value) -> [[f64; 3]; 3] {
    let rows: Vec<Vec<f64>> = v.as_array().expect("rows").iter().map(vec_of).collect();
    [0, 1, 2].map(|i| [rows[i][0], rows[i][1], rows[i][2]])
}

fn hue_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

fn run(from: Model, to: Model, value: &[f64], matrix: MatrixChoice) -> Vec<f64> {
    colour::convert(&ColourInput {
        from,
        to,
        value: value.to_vec(),
        matrix,
        ..ColourInput::default()
    })
    .unwrap_or_else(|e| panic!("{from:?} {value:?} → {to:?}: {e}"))
    .value
}

#[track_caller]
fn assert_close(got: &[f64], want: &[f64], eps: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (g, w) in got.iter().zip(want) {
        cg_core::assert_close!(g, w, eps, "{what}: got {got:?}, want {want:?} (eps {eps})");
    }
}

/// Compares a hue-bearing triple; the hue circularly and only where it is defined.
#[track_caller]
fn assert_hue_close(got: &[f64], want: &[f64], sat: f64, eps: f64, what: &str) {
    if sat > 1e-9 {
        assert!(
            hue_diff(got[0], want[0]) <= eps,
            "{what}: hue {} vs {}",
            got[0],
            want[0]
        );
    } else {
        assert_eq!(got[0], 0.0, "{what}: an undefined hue is computed as 0");
    }
    assert_close(&got[1..], &want[1..], eps, what);
}

#[test]
fn hls_and_hsv_match_colorsys() {
    let d = data();
    let mut n = 0;
    for case in d["hls"].as_array().expect("hls") {
        let rgb = vec_of(&case["rgb"]);
        let want = vec_of(&case["hls"]);
        let got = run(Model::Rgb, Model::Hls, &rgb, MatrixChoice::CieRgb);
        assert_hue_close(&got, &want, want[2], 1e-9, &format!("RGB {rgb:?} → HLS"));
        n += 1;
    }
    for case in d["hsv"].as_array().expect("hsv") {
        let rgb = vec_of(&case["rgb"]);
        let want = vec_of(&case["hsv"]);
        let got = run(Model::Rgb, Model::Hsv, &rgb, MatrixChoice::CieRgb);
        assert_hue_close(&got, &want, want[1], 1e-9, &format!("RGB {rgb:?} → HSV"));
        n += 1;
    }
    for case in d["hls_to_rgb"].as_array().expect("hls_to_rgb") {
        let hls = vec_of(&case["hls"]);
        let got = run(Model::Hls, Model::Rgb, &hls, MatrixChoice::CieRgb);
        assert_close(
            &got,
            &vec_of(&case["rgb"]),
            1e-12,
            &format!("HLS {hls:?} → RGB"),
        );
        n += 1;
    }
    for case in d["hsv_to_rgb"].as_array().expect("hsv_to_rgb") {
        let hsv = vec_of(&case["hsv"]);
        let got = run(Model::Hsv, Model::Rgb, &hsv, MatrixChoice::CieRgb);
        assert_close(
            &got,
            &vec_of(&case["rgb"]),
            1e-12,
            &format!("HSV {hsv:?} → RGB"),
        );
        n += 1;
    }
    assert!(n > 1000, "{n} cases");
}

#[test]
fn hsi_matches_the_atan2_and_geometric_construction() {
    let d = data();
    for case in d["hsi"].as_array().expect("hsi") {
        let rgb = vec_of(&case["rgb"]);
        let want = vec_of(&case["hsi"]);
        let got = run(Model::Rgb, Model::Hsi, &rgb, MatrixChoice::CieRgb);
        // Near a grey the arccos loses digits; 1e-6° is far below any shown decimal.
        assert_hue_close(&got, &want, want[1], 1e-6, &format!("RGB {rgb:?} → HSI"));
    }
    let mut outside = 0;
    for case in d["hsi_to_rgb"].as_array().expect("hsi_to_rgb") {
        let hsi = vec_of(&case["hsi"]);
        let want = vec_of(&case["rgb"]);
        let c = colour::convert(&ColourInput {
            from: Model::Hsi,
            to: Model::Rgb,
            value: hsi.clone(),
            ..ColourInput::default()
        })
        .expect("HSI → RGB");
        assert_close(&c.value, &want, 1e-9, &format!("HSI {hsi:?} → RGB"));
        let in_cube = want.iter().all(|x| (-1e-9..=1.0 + 1e-9).contains(x));
        assert_eq!(c.rgb_out_of_range, !in_cube, "HSI {hsi:?}: flag");
        outside += usize::from(!in_cube);
    }
    assert!(
        outside > 10,
        "the references must include HSI outside the cube ({outside})"
    );
}

#[test]
fn cmyk_normalised_matches_colour_science() {
    let d = data();
    for case in d["cmyk_normalised"].as_array().expect("cmyk") {
        let rgb = vec_of(&case["rgb"]);
        let got = colour::convert(&ColourInput {
            from: Model::Rgb,
            to: Model::Cmyk,
            value: rgb.clone(),
            cmyk: CmykRule::Normalised,
            ..ColourInput::default()
        })
        .expect("RGB → CMYK")
        .value;
        assert_close(
            &got,
            &vec_of(&case["cmyk"]),
            1e-12,
            &format!("RGB {rgb:?} → CMYK"),
        );
    }
}

#[test]
fn matrices_match_numpy_and_colour_science() {
    let d = data();
    let m = &d["matrices"];
    let cie = MatrixChoice::CieRgb.resolve().expect("cie");
    // Our inverse of the course's matrix equals numpy's.
    let np_inv = mat_of(&m["cie_rgb_rgb_from_xyz_numpy_inverse"]);
    assert_close(
        cie.rgb_from_xyz.as_flattened(),
        np_inv.as_flattened(),
        1e-12,
        "CIE RGB inverse",
    );
    // colour-science derives CIE RGB from primaries rounded to 4 decimals (0.1769 for 0.17697).
    for key in [
        "cie_rgb_xyz_from_rgb_colour_science",
        "cie_rgb_npm_of_colour_science_primaries",
    ] {
        let cs = mat_of(&m[key]);
        assert_close(
            cie.xyz_from_rgb.as_flattened(),
            cs.as_flattened(),
            8e-4,
            key,
        );
    }
    let cs_inv = mat_of(&m["cie_rgb_rgb_from_xyz_colour_science"]);
    assert_close(
        cie.rgb_from_xyz.as_flattened(),
        cs_inv.as_flattened(),
        2e-3,
        "CIE RGB inverse vs colour-science",
    );
    // sRGB from the primaries and D65, exactly as colour-science's normalised primary matrix.
    let srgb = MatrixChoice::Srgb.resolve().expect("srgb");
    let npm = mat_of(&m["srgb_npm"]);
    let npm_inv = mat_of(&m["srgb_npm_inverse"]);
    let printed = mat_of(&m["srgb_xyz_from_rgb_printed"]);
    let printed_inv = mat_of(&m["srgb_rgb_from_xyz_printed"]);
    for i in 0..3 {
        assert_close(&srgb.xyz_from_rgb[i], &npm[i], 1e-12, "sRGB NPM");
        assert_close(
            &srgb.rgb_from_xyz[i],
            &npm_inv[i],
            1e-12,
            "sRGB NPM inverse",
        );
        // The standard's printed four-decimal matrices agree to their last digit.
        assert_close(&srgb.xyz_from_rgb[i], &printed[i], 5e-5, "sRGB printed");
        assert_close(
            &srgb.rgb_from_xyz[i],
            &printed_inv[i],
            5e-4,
            "sRGB printed inverse",
        );
    }
}

#[test]
fn xyz_conversions_match_colour_science() {
    let d = data();
    let np_inv = mat_of(&d["matrices"]["cie_rgb_rgb_from_xyz_numpy_inverse"]);
    for case in d["cie_rgb"].as_array().expect("cie_rgb") {
        let xyz = vec_of(&case["xyz"]);
        let got = run(Model::Xyz, Model::Rgb, &xyz, MatrixChoice::CieRgb);
        let exact = matrix::mul(&np_inv, [xyz[0], xyz[1], xyz[2]]);
        assert_close(
            &got,
            &exact,
            1e-12,
            &format!("XYZ {xyz:?} → CIE RGB (numpy inverse)"),
        );
        // colour-science's rounded CIE RGB.
        let scale = xyz.iter().fold(1.0_f64, |a, b| a.max(*b));
        assert_close(
            &got,
            &vec_of(&case["rgb"]),
            2e-3 * scale,
            &format!("XYZ {xyz:?} → CIE RGB (colour-science)"),
        );
    }
    for case in d["srgb"].as_array().expect("srgb") {
        let xyz = vec_of(&case["xyz"]);
        let lin = run(Model::Xyz, Model::Rgb, &xyz, MatrixChoice::SrgbLinear);
        let enc = run(Model::Xyz, Model::Rgb, &xyz, MatrixChoice::Srgb);
        let scale = xyz.iter().fold(1.0_f64, |a, b| a.max(*b));
        // colour-science uses the printed inverse [[3.2406, ...]]: agreement to its rounding.
        assert_close(
            &lin,
            &vec_of(&case["linear"]),
            1e-3 * scale,
            &format!("XYZ {xyz:?} → linear sRGB"),
        );
        // Out of gamut the linear piece multiplies the difference by 12.92.
        let encoded = vec_of(&case["encoded"]);
        let big = encoded.iter().fold(scale, |a, b| a.max(b.abs()));
        assert_close(&enc, &encoded, 2e-3 * big, &format!("XYZ {xyz:?} → sRGB"));
    }
    for case in d["xyy"].as_array().expect("xyy") {
        let xyz = vec_of(&case["xyz"]);
        let want = vec_of(&case["xyy"]);
        assert_close(
            &run(Model::Xyz, Model::Xyy, &xyz, MatrixChoice::CieRgb),
            &want,
            1e-12,
            "XYZ → xyY",
        );
        assert_close(
            &run(Model::Xyy, Model::Xyz, &want, MatrixChoice::CieRgb),
            &xyz,
            1e-12,
            "xyY → XYZ",
        );
    }
}

#[test]
fn spectral_locus_matches_colour_science() {
    let d = data();
    let locus = spectral::spectral_locus();
    let want = d["locus"].as_array().expect("locus");
    assert_eq!(locus.len(), want.len());
    for (p, w) in locus.iter().zip(want) {
        assert_eq!(p.nm, w["nm"].as_f64().expect("nm"));
        assert_close(&p.xy, &vec_of(&w["xy"]), 1e-12, &format!("{} nm", p.nm));
    }
    for w in d["locus_fractional"].as_array().expect("fractional") {
        let nm = w["nm"].as_f64().expect("nm");
        let xy = spectral::wavelength_xy(nm).expect("in range");
        assert_close(&xy, &vec_of(&w["xy"]), 1e-12, &format!("{nm} nm"));
    }
}

/// The CIE RGB weights of the spectral colours, from the XYZ table and the course's matrix,
/// agree with Wright & Guild's RGB colour matching functions (measured in 1931): the same
/// chromaticities within 0.015 and the same sign wherever a chromaticity is not near zero (|r|, |g|, |b| > 0.001).
#[test]
fn negative_weights_match_wright_and_guild() {
    let d = data();
    let locus = spectral::spectral_locus();
    let mut negative_seen = [0; 3];
    for w in d["wright_guild"].as_array().expect("wg") {
        let nm = w["nm"].as_f64().expect("nm");
        let Some(p) = locus.iter().find(|p| p.nm == nm) else {
            panic!("{nm}")
        };
        let sum: f64 = p.cie_rgb.iter().sum();
        let ours: Vec<f64> = p.cie_rgb.iter().map(|x| x / sum).collect();
        let theirs = vec_of(&w["rgb_chromaticity"]);
        assert_close(&ours, &theirs, 0.015, &format!("{nm} nm"));
        for k in 0..3 {
            if theirs[k].abs() > 1e-3 {
                assert_eq!(p.negative[k], theirs[k] < 0.0, "{nm} nm channel {k}");
                negative_seen[k] += usize::from(p.negative[k]);
            }
        }
    }
    // Each primary is negative somewhere on the locus; r̄ most (the famous dip near 500 nm).
    assert!(negative_seen.iter().all(|&n| n > 0), "{negative_seen:?}");
    assert!(negative_seen[0] > 15, "{negative_seen:?}");
}
