//! Hand-worked examples and edge cases of the colour conversions.

use super::*;
use crate::Explain;
use crate::i18n::{Lang, template};

fn conv(from: Model, to: Model, value: &[f64]) -> Conversion {
    convert(&ColourInput {
        from,
        to,
        value: value.to_vec(),
        ..ColourInput::default()
    })
    .unwrap()
}

fn close(a: &[f64], b: &[f64], eps: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= eps)
}

#[track_caller]
fn assert_close(a: &[f64], b: &[f64], eps: f64) {
    assert!(close(a, b, eps), "{a:?} vs {b:?} (eps {eps})");
}

/// The row of the trace table whose quantity is `q` (the first).
fn row<'a>(c: &'a Conversion, q: &str) -> &'a [Value] {
    &c.trace
        .table
        .rows
        .iter()
        .find(|r| r.cells[1] == Value::from(q))
        .unwrap_or_else(|| panic!("no row {q}"))
        .cells
}

/// By hand: max 0.8, min 0.2, L = 0.5, S = 0.6/1.0 = 0.6 (L ≤ 0.5), R is the max,
/// H′ = (0.2 − 0.4)/0.6 = −1/3, H = −20° + 360° = 340°.
#[test]
fn exam_rgb_to_hls() {
    let c = conv(Model::Rgb, Model::Hls, &[0.8, 0.2, 0.4]);
    assert_close(&c.value, &[340.0, 0.5, 0.6], 1e-12);
    assert!(!c.hue_undefined);
    let l = row(&c, "L");
    assert_eq!(l[2], Value::from("(max + min)/2"));
    assert_eq!(l[3].format(4), "(0.8 + 0.2)/2");
    assert_eq!(l[4], Value::Num(0.5));
    let s = row(&c, "S");
    assert_eq!(s[2], Value::from("(max − min)/(max + min)"));
    assert_eq!(row(&c, "argmax")[4], Value::from("R"));
    assert_eq!(row(&c, "H′")[3].format(4), "(0.2 − 0.4)/0.6");
    // The negative hue is corrected by a full turn, as its own step.
    let hs: Vec<&Value> = c
        .trace
        .table
        .rows
        .iter()
        .filter(|r| r.cells[1] == Value::from("H"))
        .map(|r| &r.cells[4])
        .collect();
    assert_eq!(hs.len(), 2);
    crate::assert_close!(hs[0].as_f64().unwrap(), -20.0, 1e-12);
    crate::assert_close!(hs[1].as_f64().unwrap(), 340.0, 1e-12);
    assert_eq!(
        c.trace.result["value"][0].as_f64().map(f64::round),
        Some(340.0)
    );
    // The message of the L step shows the hand computation.
    let msg = c
        .trace
        .steps
        .iter()
        .find(|s| s.message.key == "colour.msg.hls.l")
        .unwrap();
    assert_eq!(
        msg.message.render(Lang::En),
        "Lightness, the mean of the largest and the smallest channel: L = (max + min)/2 = (0.8 + 0.2)/2 = 0.5"
    );
    // A view with another decimals setting prints the same step from its data.
    let s_step = c
        .trace
        .steps
        .iter()
        .find(|s| s.message.key == "colour.msg.hls.s_low")
        .unwrap();
    assert_eq!(substituted(s_step, 2).unwrap(), "(0.8 − 0.2)/(0.8 + 0.2)");
    let h6 = c
        .trace
        .steps
        .iter()
        .find(|s| s.message.key == "colour.msg.hue_sector")
        .unwrap();
    assert_eq!(
        equation(h6, 2).unwrap(),
        "H′ = (G − B)/Δ = (0.2 − 0.4)/0.6 = -1/3"
    );
    assert_eq!(
        equation(h6, 6).unwrap(),
        "H′ = (G − B)/Δ = (0.2 − 0.4)/0.6 = -1/3"
    );
    assert!(equation(&c.trace.steps[0], 2).is_none());
    // The other models, as worked out by hand.
    assert_close(&c.all.hsv.unwrap(), &[340.0, 0.75, 0.8], 1e-12);
    assert_close(&c.all.cmy.unwrap(), &[0.2, 0.8, 0.6], 1e-12);
    assert_eq!(c.all.rgb255, Some([204, 51, 102]));
}

/// By hand: L = 0.25 ≤ 0.5, m2 = 0.25·1.8 = 0.45, m1 = 0.5 − 0.45 = 0.05; `h_R` = 330° → m1,
/// `h_G` = 210° → 0.05 + 0.4·30/60 = 0.25, `h_B` = 90° → m2.
#[test]
fn hls_to_rgb_by_hand() {
    let c = conv(Model::Hls, Model::Rgb, &[210.0, 0.25, 0.8]);
    assert_close(&c.value, &[0.05, 0.25, 0.45], 1e-12);
    assert_eq!(row(&c, "m2")[3].format(4), "0.25·(1 + 0.8)");
    // L > 0.5 and a wrap of h_R past 360°.
    let c = conv(Model::Hls, Model::Rgb, &[340.0, 0.7, 0.5]);
    assert_close(&c.value, &[0.85, 0.55, 0.65], 1e-12);
    assert!(
        c.trace
            .steps
            .iter()
            .any(|s| s.message.key == "colour.msg.hls.h_wrap")
    );
    // Pure hues: S = 1 is a pure hue at L = 0.5.
    for (h, rgb) in [
        (0.0, [1.0, 0.0, 0.0]),
        (60.0, [1.0, 1.0, 0.0]),
        (120.0, [0.0, 1.0, 0.0]),
        (180.0, [0.0, 1.0, 1.0]),
        (240.0, [0.0, 0.0, 1.0]),
        (300.0, [1.0, 0.0, 1.0]),
    ] {
        assert_close(
            &conv(Model::Hls, Model::Rgb, &[h, 0.5, 1.0]).value,
            &rgb,
            1e-12,
        );
        assert_close(
            &conv(Model::Rgb, Model::Hls, &rgb).value,
            &[h, 0.5, 1.0],
            1e-12,
        );
        assert_close(
            &conv(Model::Hsv, Model::Rgb, &[h, 1.0, 1.0]).value,
            &rgb,
            1e-12,
        );
    }
    // S = 1 at L = 0.75 is not a pure hue: a tint.
    assert_close(
        &conv(Model::Hls, Model::Rgb, &[0.0, 0.75, 1.0]).value,
        &[1.0, 0.5, 0.5],
        1e-12,
    );
}

#[test]
fn grey_has_an_undefined_hue() {
    for to in [Model::Hls, Model::Hsv, Model::Hsi] {
        let c = conv(Model::Rgb, to, &[0.5, 0.5, 0.5]);
        assert!(c.hue_undefined, "{to:?}");
        assert_eq!(c.value[0], 0.0);
        assert!(
            c.trace
                .steps
                .iter()
                .any(|s| s.message.key == "colour.msg.hue_undefined")
        );
        assert!(
            c.trace.result["flags"]
                .as_array()
                .unwrap()
                .contains(&serde_json::json!("hue_undefined"))
        );
        assert!(
            c.trace
                .summary
                .iter()
                .any(|m| m.key == "colour.sum.hue_undefined")
        );
    }
    assert_close(
        &conv(Model::Rgb, Model::Hls, &[0.5, 0.5, 0.5]).value,
        &[0.0, 0.5, 0.0],
        0.0,
    );
    assert_close(
        &conv(Model::Rgb, Model::Hsv, &[0.5, 0.5, 0.5]).value,
        &[0.0, 0.0, 0.5],
        0.0,
    );
    // A grey given in HLS with some hue: H has no effect.
    let c = conv(Model::Hls, Model::Rgb, &[123.0, 0.3, 0.0]);
    assert_close(&c.value, &[0.3, 0.3, 0.3], 0.0);
    assert!(
        c.trace
            .steps
            .iter()
            .any(|s| s.message.key == "colour.msg.input.grey")
    );
    // HLS (grey) → HSV: the hue stays undefined through the chain.
    assert!(conv(Model::Hls, Model::Hsv, &[123.0, 0.3, 0.0]).hue_undefined);
    // RGB → HSI of a grey whose mean is not exact in binary.
    let c = conv(Model::Rgb, Model::Hsi, &[0.1, 0.1, 0.1]);
    assert!(c.hue_undefined);
    assert_eq!(c.value[1], 0.0);
}

#[test]
fn black_and_white() {
    let black = conv(Model::Rgb, Model::Hsi, &[0.0, 0.0, 0.0]);
    assert_eq!(black.value, vec![0.0, 0.0, 0.0]);
    assert!(black.hue_undefined);
    assert!(
        black
            .trace
            .steps
            .iter()
            .any(|s| s.message.key == "colour.msg.hsi.black")
    );
    assert_eq!(
        conv(Model::Rgb, Model::Cmyk, &[0.0, 0.0, 0.0]).value,
        vec![0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(
        conv(Model::Rgb, Model::Cmyk, &[1.0, 1.0, 1.0]).value,
        vec![0.0, 0.0, 0.0, 0.0]
    );
    assert_eq!(
        conv(Model::Rgb, Model::Hls, &[1.0, 1.0, 1.0]).value,
        vec![0.0, 1.0, 0.0]
    );
    assert_eq!(
        conv(Model::Rgb, Model::Hsv, &[0.0, 0.0, 0.0]).value,
        vec![0.0, 0.0, 0.0]
    );
    // Black in xyY: the chromaticity is undefined; the white point is used.
    let c = conv(Model::Rgb, Model::Xyy, &[0.0, 0.0, 0.0]);
    assert!(c.chromaticity_undefined);
    assert_close(&c.value, &[1.0 / 3.0, 1.0 / 3.0, 0.0], 1e-15);
    assert_eq!(
        conv(Model::Xyy, Model::Xyz, &[0.3, 0.0, 0.0]).value,
        vec![0.0, 0.0, 0.0]
    );
}

/// By hand: max 0.6 (G), min 0.2, V = 0.6, S = 0.4/0.6, H′ = 2 + (0.4 − 0.2)/0.4 = 2.5, H = 150°.
#[test]
fn hsv_by_hand() {
    let c = conv(Model::Rgb, Model::Hsv, &[0.2, 0.6, 0.4]);
    assert_close(&c.value, &[150.0, 2.0 / 3.0, 0.6], 1e-12);
    // Back: h = 2.5, i = 2, f = 0.5, p = 0.2, q = 0.4, t = 0.4 → (p, V, t).
    let b = conv(Model::Hsv, Model::Rgb, &[150.0, 2.0 / 3.0, 0.6]);
    assert_close(&b.value, &[0.2, 0.6, 0.4], 1e-12);
    assert_eq!(row(&b, "i")[4], Value::Int(2));
    assert_eq!(row(&b, "(R, G, B)")[2], Value::from("(p, V, t)"));
}

/// By hand: I = 1.4/3, S = 1 − 0.2/I = 4/7, n = ½(0.4 + 0.6) = 0.5,
/// d = √(0.16 + 0.6·0.2) = √0.28, θ = arccos(0.5/√0.28) = 19.1066°, B ≤ G so H = θ.
#[test]
fn hsi_by_hand() {
    let c = conv(Model::Rgb, Model::Hsi, &[0.8, 0.4, 0.2]);
    let theta = (0.5 / 0.28_f64.sqrt()).acos().to_degrees();
    crate::assert_close!(theta, 19.106_605, 1e-6);
    assert_close(&c.value, &[theta, 4.0 / 7.0, 1.4 / 3.0], 1e-12);
    // B > G: H = 360° − θ.
    let c = conv(Model::Rgb, Model::Hsi, &[0.8, 0.2, 0.4]);
    assert!(
        c.trace
            .steps
            .iter()
            .any(|s| s.message.key == "colour.msg.hsi.h_high")
    );
    assert_close(&c.value[..1], &[360.0 - theta], 1e-12);
    // Back in each sector.
    for rgb in [
        [0.8, 0.4, 0.2],
        [0.2, 0.8, 0.4],
        [0.4, 0.2, 0.8],
        [0.8, 0.2, 0.4],
    ] {
        let hsi = conv(Model::Rgb, Model::Hsi, &rgb).value;
        assert_close(&conv(Model::Hsi, Model::Rgb, &hsi).value, &rgb, 1e-12);
    }
}

#[test]
fn hsi_outside_the_rgb_cube_is_flagged_and_refused_later() {
    let c = conv(Model::Hsi, Model::Rgb, &[10.0, 1.0, 0.9]);
    assert!(c.rgb_out_of_range);
    assert!(c.value[0] > 2.0);
    let err = convert(&ColourInput {
        from: Model::Hsi,
        to: Model::Hls,
        value: vec![10.0, 1.0, 0.9],
        ..ColourInput::default()
    })
    .unwrap_err();
    assert!(
        matches!(
            err,
            ColourError::OutOfGamut {
                component: "R",
                next: "HLS",
                ..
            }
        ),
        "{err}"
    );
}

#[test]
fn cmyk_both_rules() {
    let c = conv(Model::Rgb, Model::Cmyk, &[0.8, 0.4, 0.2]);
    assert_close(&c.value, &[0.0, 0.4, 0.6, 0.2], 1e-12);
    let n = convert(&ColourInput {
        from: Model::Rgb,
        to: Model::Cmyk,
        value: vec![0.8, 0.4, 0.2],
        cmyk: CmykRule::Normalised,
        ..ColourInput::default()
    })
    .unwrap();
    assert_close(&n.value, &[0.0, 0.5, 0.75, 0.2], 1e-12);
    // CMY → CMYK is one leg, not through RGB.
    assert_eq!(path(Model::Cmy, Model::Cmyk), vec![Model::Cmy, Model::Cmyk]);
    assert_close(
        &conv(Model::Cmy, Model::Cmyk, &[0.2, 0.6, 0.8]).value,
        &[0.0, 0.4, 0.6, 0.2],
        1e-12,
    );
    assert_close(
        &conv(Model::Cmyk, Model::Cmy, &[0.0, 0.4, 0.6, 0.2]).value,
        &[0.2, 0.6, 0.8],
        1e-12,
    );
    assert_close(
        &conv(Model::Cmyk, Model::Rgb, &[0.0, 0.4, 0.6, 0.2]).value,
        &[0.8, 0.4, 0.2],
        1e-12,
    );
    // With the subtract rule C′ + K may not exceed 1.
    let err = convert(&ColourInput {
        from: Model::Cmyk,
        to: Model::Rgb,
        value: vec![0.5, 0.0, 0.0, 0.6],
        ..ColourInput::default()
    })
    .unwrap_err();
    assert_eq!(err.to_string(), "CMYK: C + K = 1.1 is outside [0, 1]");
    // The normalised rule accepts it: R = 0.5·0.4 = 0.2.
    let ok = convert(&ColourInput {
        from: Model::Cmyk,
        to: Model::Rgb,
        value: vec![0.5, 0.0, 0.0, 0.6],
        cmyk: CmykRule::Normalised,
        ..ColourInput::default()
    })
    .unwrap();
    assert_close(&ok.value, &[0.2, 0.4, 0.4], 1e-12);
}

#[test]
fn white_e_gives_ones_in_cie_rgb_but_not_with_the_pitfall_matrix() {
    let c = conv(Model::Xyz, Model::Rgb, &[1.0, 1.0, 1.0]);
    assert_close(&c.value, &[1.0, 1.0, 1.0], 1e-12);
    assert!(c.space.white_ok);
    assert!(!c.rgb_out_of_range);
    // The other way: R = G = B = 1 is E.
    assert_close(
        &conv(Model::Rgb, Model::Xyz, &[1.0, 1.0, 1.0]).value,
        &[1.0, 1.0, 1.0],
        1e-12,
    );
    let (_, pitfall) = presets()
        .into_iter()
        .find(|(k, _)| *k == "colour.preset.pitfall")
        .unwrap();
    let p = convert(&pitfall).unwrap();
    assert_close(&p.value, &[1.0215, 0.9761, 1.0], 1e-12);
    assert!(!p.space.white_ok);
    let flags = p.trace.result["flags"].as_array().unwrap();
    assert!(flags.contains(&serde_json::json!("white_not_rgb_ones")));
    assert!(
        p.trace
            .steps
            .iter()
            .any(|s| s.message.key == "colour.msg.white_wrong")
    );
    assert!(
        p.trace
            .summary
            .iter()
            .any(|m| m.key == "colour.sum.white_wrong")
    );
    // The course's printed (rounded) matrix still maps E to (1, 1, 1).
    let printed = convert(&ColourInput {
        matrix: MatrixChoice::Custom {
            matrix: matrix::CIE_RGB_RGB_FROM_XYZ_PRINTED,
            direction: MatrixDirection::XyzToRgb,
        },
        ..pitfall
    })
    .unwrap();
    assert_close(&printed.value, &[1.0, 1.0, 1.0], 1e-12);
    assert!(printed.space.white_ok);
}

#[test]
fn srgb_white_is_d65_and_the_transfer_function_is_traced() {
    let c = convert(&ColourInput {
        from: Model::Rgb,
        to: Model::Xyz,
        value: vec![1.0, 1.0, 1.0],
        matrix: MatrixChoice::Srgb,
        ..ColourInput::default()
    })
    .unwrap();
    assert_close(&c.value, &matrix::xyz_of_xy(matrix::D65), 1e-12);
    let c = convert(&ColourInput {
        from: Model::Rgb,
        to: Model::Xyz,
        value: vec![1.0, 0.5, 0.0],
        matrix: MatrixChoice::Srgb,
        ..ColourInput::default()
    })
    .unwrap();
    let keys: Vec<&str> = c
        .trace
        .steps
        .iter()
        .map(|s| s.message.key.as_str())
        .collect();
    assert!(keys.contains(&"colour.msg.decode_high") && keys.contains(&"colour.msg.decode_low"));
    // G′ = 0.5 decodes to ((0.5 + 0.055)/1.055)^2.4 = 0.214041.
    crate::assert_close!(row(&c, "G")[4].as_f64().unwrap(), 0.214_041_140_5, 1e-9);
}

#[test]
fn spectral_colour_outside_the_gamut() {
    // Chromaticity of 500 nm, Y = 0.323: R < 0 in CIE RGB.
    let xy = spectral::wavelength_xy(500.0).unwrap();
    let c = conv(Model::Xyy, Model::Rgb, &[xy[0], xy[1], 0.323]);
    assert!(c.value[0] < 0.0);
    assert!(c.rgb_out_of_range);
    let g = c.gamut.as_ref().unwrap();
    assert_eq!(g.cie_rgb.negative, [true, false, false]);
    assert!(!g.srgb.chromaticity_inside);
    assert_eq!(g.inside_locus, Some(true));
    assert!(
        c.trace
            .steps
            .iter()
            .any(|s| s.message.key == "colour.msg.gamut_negative")
    );
    // Going on to HLS is refused, unless clipping is asked for.
    let input = ColourInput {
        from: Model::Xyy,
        to: Model::Hls,
        value: vec![xy[0], xy[1], 0.323],
        ..ColourInput::default()
    };
    assert!(matches!(
        convert(&input),
        Err(ColourError::OutOfGamut { component: "R", .. })
    ));
    let clipped = convert(&ColourInput {
        out_of_gamut: OutOfGamut::Clip,
        ..input
    })
    .unwrap();
    assert!(clipped.clipped);
    assert!(
        clipped
            .trace
            .steps
            .iter()
            .any(|s| s.message.key == "colour.msg.clip")
    );
    assert_eq!(clipped.all.rgb.unwrap()[0], 0.0);
    // The traced spectral colour.
    let s = spectral_colour(500.0).unwrap();
    assert_eq!(s.negative, [true, false, false]);
    assert_close(&s.xy, &xy, 1e-15);
    assert!(matches!(
        spectral_colour(300.0),
        Err(ColourError::Wavelength(_))
    ));
    assert!(spectral_colour(f64::NAN).is_err());
    // An imaginary colour (outside the horseshoe).
    let c = conv(Model::Xyy, Model::Xyz, &[0.1, 0.1, 0.5]);
    assert_eq!(c.gamut.unwrap().inside_locus, Some(false));
    assert!(
        c.trace.result["flags"]
            .as_array()
            .unwrap()
            .contains(&serde_json::json!("outside_spectral_locus"))
    );
}

#[test]
fn bad_input_is_refused_with_one_clear_message() {
    let err = |from, value: &[f64]| {
        convert(&ColourInput {
            from,
            to: Model::Rgb,
            value: value.to_vec(),
            ..ColourInput::default()
        })
        .unwrap_err()
        .to_string()
    };
    assert_eq!(
        err(Model::Rgb, &[0.1, 0.2]),
        "RGB takes 3 values (R, G, B), got 2"
    );
    assert_eq!(
        err(Model::Cmyk, &[0.1, 0.2, 0.3]),
        "CMYK takes 4 values (C, M, Y, K), got 3"
    );
    assert_eq!(
        err(Model::Rgb, &[f64::NAN, 0.2, 0.3]),
        "RGB: R is not a finite number"
    );
    assert_eq!(
        err(Model::Rgb, &[1.1, 0.2, 0.3]),
        "RGB: R = 1.1 is outside [0, 1]"
    );
    assert_eq!(
        err(Model::Hls, &[360.0, 0.5, 0.5]),
        "HLS: H = 360 is outside [0°, 360°)"
    );
    assert_eq!(
        err(Model::Hls, &[-10.0, 0.5, 0.5]),
        "HLS: H = -10 is outside [0°, 360°)"
    );
    assert_eq!(
        err(Model::Hls, &[10.0, 0.5, 1.2]),
        "HLS: S = 1.2 is outside [0, 1]"
    );
    assert_eq!(
        err(Model::Hsv, &[10.0, -0.5, 1.0]),
        "HSV: S = -0.5 is outside [0, 1]"
    );
    assert_eq!(
        err(Model::Xyz, &[0.1, -0.2, 0.3]),
        "XYZ: Y = -0.2 is outside [0, ∞)"
    );
    assert_eq!(
        err(Model::Xyy, &[0.7, 0.5, 0.3]),
        "xyY: x + y = 1.2 is outside [0, 1]"
    );
    assert_eq!(
        err(Model::Xyy, &[0.3, 0.0, 0.3]),
        "xyY: y = 0 with Y = 0.3 > 0 has no XYZ (X = x·Y/y divides by 0)"
    );
    let singular = convert(&ColourInput {
        from: Model::Xyz,
        to: Model::Rgb,
        value: vec![1.0, 1.0, 1.0],
        matrix: MatrixChoice::Custom {
            matrix: [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]],
            direction: MatrixDirection::XyzToRgb,
        },
        ..ColourInput::default()
    })
    .unwrap_err();
    assert_eq!(
        singular.to_string(),
        "the matrix is singular (det = 0), so it has no inverse"
    );
    let nan = resolve_space(&MatrixChoice::Custom {
        matrix: [[1.0, 0.0, 0.0], [0.0, f64::INFINITY, 0.0], [0.0, 0.0, 1.0]],
        direction: MatrixDirection::XyzToRgb,
    })
    .unwrap_err();
    assert_eq!(nan.to_string(), "matrix: m22 is not a finite number");
}

#[test]
fn paths_go_through_rgb_and_xyz() {
    use Model::{Cmy, Cmyk, Hls, Hsv, Rgb, Xyy, Xyz};
    assert_eq!(path(Hls, Xyz), vec![Hls, Rgb, Xyz]);
    assert_eq!(path(Hsv, Xyy), vec![Hsv, Rgb, Xyz, Xyy]);
    assert_eq!(path(Xyy, Cmyk), vec![Xyy, Xyz, Rgb, Cmyk]);
    assert_eq!(path(Hls, Hsv), vec![Hls, Rgb, Hsv]);
    assert_eq!(path(Cmy, Cmy), vec![Cmy]);
    // A chain is one trace with one leg per edge, each leg with its steps.
    let c = conv(Hls, Xyy, &[30.0, 0.5, 0.6]);
    assert_eq!(c.legs.len(), 3);
    assert_close(&c.legs[0].value, &[0.8, 0.5, 0.2], 1e-12);
    assert_eq!(c.legs[1].to, Xyz);
    assert!(c.legs[1].steps[0] > c.legs[0].steps[1]);
    let direct = conv(Rgb, Xyy, &[0.8, 0.5, 0.2]);
    assert_close(&c.value, &direct.value, 1e-15);
    // XYZ by hand: X = 0.49·0.8 + 0.31·0.5 + 0.2·0.2 = 0.587.
    crate::assert_close!(c.legs[1].value[0], 0.587, 1e-12);
    // The same model: only the input check.
    let same = conv(Rgb, Rgb, &[0.1, 0.2, 0.3]);
    assert!(same.legs.is_empty());
    assert_eq!(same.value, vec![0.1, 0.2, 0.3]);
}

#[test]
fn hue_just_below_360_rounds_to_0() {
    // G − B is a rounding error below 0: H = 360° − ε is 360 in f64, which is 0°.
    let c = conv(Model::Rgb, Model::Hls, &[1.0, 0.0, 1e-18]);
    assert!(c.value[0] >= 0.0 && c.value[0] < 360.0, "{}", c.value[0]);
}

#[test]
fn every_trace_is_consistent_and_every_text_exists() {
    let mut inputs: Vec<ColourInput> = presets().into_iter().map(|(_, i)| i).collect();
    let samples: [(Model, Vec<f64>); 8] = [
        (Model::Rgb, vec![0.3, 0.6, 0.9]),
        (Model::Cmy, vec![0.7, 0.4, 0.1]),
        (Model::Cmyk, vec![0.5, 0.2, 0.0, 0.1]),
        (Model::Hls, vec![210.0, 0.6, 0.5]),
        (Model::Hsv, vec![300.0, 0.5, 0.9]),
        (Model::Hsi, vec![250.0, 0.3, 0.5]),
        (Model::Xyz, vec![0.3, 0.35, 0.4]),
        (Model::Xyy, vec![0.31, 0.33, 0.5]),
    ];
    for (from, value) in &samples {
        for to in Model::ALL {
            for matrix in [MatrixChoice::CieRgb, MatrixChoice::Srgb] {
                inputs.push(ColourInput {
                    from: *from,
                    to,
                    value: value.clone(),
                    matrix,
                    ..ColourInput::default()
                });
            }
        }
    }
    let mut traces: Vec<Trace> = inputs
        .iter()
        .filter_map(|i| convert(i).ok().map(|c| c.trace))
        .collect();
    assert!(traces.len() > 100, "{}", traces.len());
    traces.push(spectral_colour(546.1).unwrap().trace);
    for t in &traces {
        // Loads back (line and row indices consistent); floats may lose their last bit in JSON.
        let back = Trace::from_json(&t.to_json()).unwrap();
        assert_eq!(back.pseudocode, t.pseudocode);
        assert_eq!(back.steps.len(), t.steps.len());
        assert_eq!(back.table.rows.len(), t.table.rows.len());
        assert!(
            t.steps
                .iter()
                .all(|s| s.line.is_some() || s.message.key == "colour.msg.result")
        );
        let mut keys: Vec<&str> = t.pseudocode.iter().map(String::as_str).collect();
        keys.push(&t.title);
        keys.extend(t.steps.iter().map(|s| s.message.key.as_str()));
        keys.extend(t.summary.iter().map(|m| m.key.as_str()));
        for table in std::iter::once(&t.table)
            .chain(&t.tables)
            .chain(t.steps.iter().flat_map(|s| &s.tables))
        {
            keys.push(&table.title);
            keys.extend(table.columns.iter().map(|c| c.label.as_str()));
        }
        for k in keys {
            assert!(template(k, Lang::De).is_some(), "missing text {k}");
        }
        // Every message renders without a placeholder left over.
        for s in &t.steps {
            for lang in [Lang::En, Lang::De] {
                let r = s.message.render(lang);
                assert!(
                    !r.contains('{'),
                    "{} in {}: {r}",
                    s.message.key,
                    lang.code()
                );
            }
        }
        for m in &t.summary {
            assert!(!m.render(Lang::De).contains('{'), "{}", m.key);
        }
    }
    for (k, _) in presets() {
        assert!(template(k, Lang::En).is_some(), "{k}");
    }
}

#[test]
fn presets_run_and_show_what_they_promise() {
    for (key, input) in presets() {
        let c = convert(&input).unwrap_or_else(|e| panic!("{key}: {e}"));
        match key {
            "colour.preset.grey" | "colour.preset.black" => assert!(c.hue_undefined, "{key}"),
            "colour.preset.out_of_gamut" => assert!(c.rgb_out_of_range, "{key}"),
            "colour.preset.pitfall" => assert!(!c.space.white_ok),
            "colour.preset.white_e" => assert_close(&c.value, &[1.0, 1.0, 1.0], 1e-12),
            "colour.preset.pure_green" => assert_close(&c.value, &[0.0, 1.0, 0.0], 1e-12),
            _ => {}
        }
    }
}

#[test]
fn the_panel_gets_everything_it_draws() {
    let c = conv(Model::Rgb, Model::Hls, &[0.8, 0.2, 0.4]);
    assert_eq!(c.locus.len(), 401);
    assert_eq!(c.triangles.len(), 2);
    assert!(c.display.is_some() && c.complement_display.is_some());
    assert!(c.gamut.is_some());
    for m in Model::ALL {
        assert!(c.all.get(m).is_some(), "{m:?}");
    }
    // White E shows as the screen's white.
    let w = conv(Model::Rgb, Model::Hls, &[1.0, 1.0, 1.0]);
    assert_eq!(w.display, Some([255, 255, 255]));
    assert_eq!(w.complement_display, Some([0, 0, 0]));
    // A custom matrix adds its own triangle.
    let (_, pitfall) = presets()
        .into_iter()
        .find(|(k, _)| *k == "colour.preset.pitfall")
        .unwrap();
    assert_eq!(convert(&pitfall).unwrap().triangles.len(), 3);
    // An sRGB colour shows as itself.
    let s = convert(&ColourInput {
        from: Model::Rgb,
        to: Model::Hsv,
        value: vec![1.0, 0.5, 0.0],
        matrix: MatrixChoice::Srgb,
        ..ColourInput::default()
    })
    .unwrap();
    assert_eq!(s.display, Some([255, 128, 0]));
    assert!(!s.display_clipped);
}

/// Every input error has a message in both languages that names the same facts as the
/// command line's English line.
#[test]
fn errors_have_bilingual_messages() {
    let input = |from, value: &[f64]| ColourInput {
        from,
        to: Model::Hls,
        value: value.to_vec(),
        ..ColourInput::default()
    };
    let singular = ColourInput {
        matrix: MatrixChoice::Custom {
            matrix: [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]],
            direction: MatrixDirection::XyzToRgb,
        },
        ..ColourInput::default()
    };
    let errors = [
        convert(&input(Model::Rgb, &[1.2, 0.5, 0.5])).unwrap_err(),
        convert(&input(Model::Rgb, &[0.5, 0.5])).unwrap_err(),
        convert(&input(Model::Hls, &[f64::NAN, 0.5, 0.5])).unwrap_err(),
        convert(&input(Model::Xyy, &[0.3, 0.0, 0.5])).unwrap_err(),
        convert(&input(Model::Xyy, &[0.0082, 0.5384, 0.3230])).unwrap_err(),
        convert(&singular).unwrap_err(),
        spectral_colour(900.0).unwrap_err(),
    ];
    assert!(matches!(errors[0], ColourError::OutOfRange { .. }));
    assert!(matches!(errors[4], ColourError::OutOfGamut { .. }));
    assert!(matches!(errors[5], ColourError::Singular { .. }));
    for e in &errors {
        let m = e.message();
        for lang in [Lang::En, Lang::De] {
            let text = m.render(lang);
            assert!(!text.contains('{') && text != m.key, "{text}");
        }
    }
    // The input checks read exactly as on the command line.
    for e in &errors[..4] {
        assert_eq!(e.message().render(Lang::En), e.to_string());
    }
    assert_eq!(
        errors[0].message().render(Lang::De),
        "RGB: R = 1.2 liegt außerhalb von [0, 1]"
    );
    assert_eq!(errors[0].component(), Some("R"));
    assert_eq!(errors[3].component(), Some("y"));
    assert!(
        errors[5]
            .message()
            .render(Lang::De)
            .starts_with("die Matrix ist singulär (det = 0)")
    );
}

/// A computed step keeps its formula as template and operands: the substituted column and the
/// message's equation print at the reader's decimals, and the JSON holds the text at four.
#[test]
fn formulas_print_at_the_readers_decimals_and_as_text_in_json() {
    let c = conv(Model::Rgb, Model::Hls, &[0.123_456, 0.2, 0.4]);
    let l = row(&c, "L");
    assert_eq!(l[3].format(4), "(0.4 + 0.1235)/2");
    assert_eq!(l[3].format(6), "(0.4 + 0.123456)/2");
    let step = c
        .trace
        .steps
        .iter()
        .find(|s| s.message.args.contains_key("eq") && s.vars.iter().any(|v| v.name == "L"))
        .unwrap();
    let eq = &step.message.args["eq"];
    assert_eq!(eq.format(2), "L = (max + min)/2 = (0.4 + 0.12)/2 = 0.26");
    assert_eq!(
        eq.format(6),
        "L = (max + min)/2 = (0.4 + 0.123456)/2 = 0.261728"
    );
    let json = serde_json::to_value(&c.trace).unwrap();
    let rows = json["table"]["rows"].as_array().unwrap();
    let l_json = rows.iter().find(|r| r["cells"][1] == "L").unwrap();
    assert_eq!(l_json["cells"][3], "(0.4 + 0.1235)/2");
}
