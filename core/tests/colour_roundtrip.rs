//! Round trips of the colour conversions over many random colours, and robustness against any
//! input: a conversion either gives finite numbers or a clear error, and never panics.

use cg_core::colour::{
    self, CmykRule, ColourInput, MatrixChoice, MatrixDirection, Model, OutOfGamut,
};
use proptest::prelude::*;

fn conv(from: Model, to: Model, value: &[f64], matrix: MatrixChoice, cmyk: CmykRule) -> Vec<f64> {
    colour::convert_value(&ColourInput {
        from,
        to,
        value: value.to_vec(),
        matrix,
        cmyk,
        out_of_gamut: OutOfGamut::Refuse,
    })
    .unwrap_or_else(|e| panic!("{from:?} {value:?} → {to:?}: {e}"))
}

fn hue_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

fn unit() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.0..=1.0_f64,
        1 => Just(0.0),
        1 => Just(1.0),
        1 => (0..=255_u32).prop_map(|v| f64::from(v) / 255.0),
    ]
}

fn rgb() -> impl Strategy<Value = [f64; 3]> {
    [unit(), unit(), unit()]
}

fn matrix() -> impl Strategy<Value = MatrixChoice> {
    prop_oneof![
        Just(MatrixChoice::CieRgb),
        Just(MatrixChoice::Srgb),
        Just(MatrixChoice::SrgbLinear)
    ]
}

fn rule() -> impl Strategy<Value = CmykRule> {
    prop_oneof![Just(CmykRule::Subtract), Just(CmykRule::Normalised)]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// RGB → any model → RGB gives the colour back.
    #[test]
    fn rgb_round_trips_through_every_model(rgb in rgb(), m in matrix(), r in rule()) {
        for model in Model::ALL {
            let there = conv(Model::Rgb, model, &rgb, m, r);
            let back = conv(model, Model::Rgb, &there, m, r);
            for k in 0..3 {
                prop_assert!(cg_core::approx::close(back[k], rgb[k], 1e-9), "{model:?}: {rgb:?} → {there:?} → {back:?}");
            }
        }
    }

    /// HLS → RGB → HLS where the hue and saturation are defined.
    #[test]
    fn hls_round_trips(h in 0.0..360.0_f64, l in 0.01..0.99_f64, s in 0.01..=1.0_f64) {
        let rgb = conv(Model::Hls, Model::Rgb, &[h, l, s], MatrixChoice::CieRgb, CmykRule::Subtract);
        prop_assert!(rgb.iter().all(|c| (0.0..=1.0).contains(c)), "{rgb:?}");
        let back = conv(Model::Rgb, Model::Hls, &rgb, MatrixChoice::CieRgb, CmykRule::Subtract);
        prop_assert!(hue_diff(back[0], h) < 1e-7, "{h} → {back:?}");
        prop_assert!((back[1] - l).abs() < 1e-9 && (back[2] - s).abs() < 1e-7, "{l}, {s} → {back:?}");
    }

    /// HSV → RGB → HSV where the hue is defined.
    #[test]
    fn hsv_round_trips(h in 0.0..360.0_f64, s in 0.01..=1.0_f64, v in 0.01..=1.0_f64) {
        let rgb = conv(Model::Hsv, Model::Rgb, &[h, s, v], MatrixChoice::CieRgb, CmykRule::Subtract);
        let back = conv(Model::Rgb, Model::Hsv, &rgb, MatrixChoice::CieRgb, CmykRule::Subtract);
        prop_assert!(hue_diff(back[0], h) < 1e-7, "{h} → {back:?}");
        prop_assert!((back[1] - s).abs() < 1e-9 && (back[2] - v).abs() < 1e-12, "{back:?}");
    }

    /// HSI → RGB → HSI for triples inside the RGB cube; outside it the RGB is flagged.
    #[test]
    fn hsi_round_trips_or_is_flagged(h in 0.0..360.0_f64, s in 0.01..=1.0_f64, i in 0.01..=1.0_f64) {
        let c = colour::convert(&ColourInput {
            from: Model::Hsi,
            to: Model::Rgb,
            value: vec![h, s, i],
            ..ColourInput::default()
        })
        .expect("valid HSI");
        let inside = c.value.iter().all(|x| (0.0..=1.0).contains(x));
        prop_assert_eq!(c.rgb_out_of_range, !inside);
        prop_assert!(cg_core::approx::close(c.value.iter().sum::<f64>(), 3.0 * i, 1e-12), "R + G + B = 3I");
        if inside {
            let back = conv(Model::Rgb, Model::Hsi, &c.value, MatrixChoice::CieRgb, CmykRule::Subtract);
            prop_assert!(hue_diff(back[0], h) < 1e-6, "{h} → {back:?}");
            prop_assert!((back[1] - s).abs() < 1e-9 && (back[2] - i).abs() < 1e-12, "{back:?}");
        } else {
            let refused = colour::convert(&ColourInput {
                from: Model::Hsi,
                to: Model::Hls,
                value: vec![h, s, i],
                ..ColourInput::default()
            });
            let is_gamut_error = matches!(refused, Err(colour::ColourError::OutOfGamut { .. }));
            prop_assert!(is_gamut_error, "{:?}", refused.err());
        }
    }

    /// XYZ → xyY → XYZ (Y > 0; with Y = 0 xyY loses X and Z, see the unit tests).
    #[test]
    fn xyy_round_trips(xyz in [0.0..2.0_f64, 1e-6..2.0_f64, 0.0..2.0_f64]) {
        let xyy = conv(Model::Xyz, Model::Xyy, &xyz, MatrixChoice::CieRgb, CmykRule::Subtract);
        let back = conv(Model::Xyy, Model::Xyz, &xyy, MatrixChoice::CieRgb, CmykRule::Subtract);
        for k in 0..3 {
            prop_assert!(cg_core::approx::close(back[k], xyz[k], 1e-9), "{xyz:?} → {xyy:?} → {back:?}");
        }
    }

    /// RGB → XYZ → RGB through a random user-entered RGB → XYZ matrix with positive entries
    /// (so XYZ stays ≥ 0), and XYZ → RGB → XYZ through the standard spaces.
    #[test]
    fn custom_matrices_round_trip(rgb in rgb(), entries in proptest::array::uniform9(0.0..1.0_f64),
                                  xyz in [0.0..1.0_f64, 0.0..1.0_f64, 0.0..1.0_f64]) {
        let m = [[entries[0], entries[1], entries[2]], [entries[3], entries[4], entries[5]], [entries[6], entries[7], entries[8]]];
        let choice = MatrixChoice::Custom { matrix: m, direction: MatrixDirection::RgbToXyz };
        match colour::resolve_space(&choice) {
            Ok(space) => {
                // Well-conditioned matrices only: the round-trip error grows with the condition.
                let norm = |a: &[[f64; 3]; 3]| a.iter().flatten().map(|x| x.abs()).fold(0.0, f64::max);
                prop_assume!(norm(&space.rgb_from_xyz) * norm(&space.xyz_from_rgb) < 1e4);
                let there = conv(Model::Rgb, Model::Xyz, &rgb, choice, CmykRule::Subtract);
                let back = conv(Model::Xyz, Model::Rgb, &there, choice, CmykRule::Subtract);
                for k in 0..3 {
                    prop_assert!(cg_core::approx::close(back[k], rgb[k], 1e-8), "{rgb:?} → {there:?} → {back:?}");
                }
            }
            Err(e) => prop_assert!(e.to_string().contains("singular"), "{e}"),
        }
        for space in [MatrixChoice::CieRgb, MatrixChoice::SrgbLinear] {
            let rgb = conv(Model::Xyz, Model::Rgb, &xyz, space, CmykRule::Subtract);
            let inside = rgb.iter().all(|c| (0.0..=1.0).contains(c));
            if inside {
                let back = conv(Model::Rgb, Model::Xyz, &rgb, space, CmykRule::Subtract);
                for k in 0..3 {
                    prop_assert!(cg_core::approx::close(back[k], xyz[k], 1e-12), "{xyz:?} → {rgb:?} → {back:?}");
                }
            }
        }
    }

    /// Any numbers at all: finite results or a clear error, never a panic, never a NaN.
    #[test]
    fn any_input_gives_numbers_or_an_error(
        from in 0..8_usize, to in 0..8_usize,
        value in proptest::collection::vec(prop_oneof![
            4 => -0.5..1.5_f64,
            1 => -1e6..1e6_f64,
            1 => Just(f64::NAN),
            1 => Just(f64::INFINITY),
            1 => Just(0.0),
            1 => Just(1.0),
            1 => 0.0..360.0_f64,
        ], 2..=5),
        m in matrix(), r in rule(), clip in any::<bool>(),
    ) {
        let input = ColourInput {
            from: Model::ALL[from],
            to: Model::ALL[to],
            value,
            matrix: m,
            cmyk: r,
            out_of_gamut: if clip { OutOfGamut::Clip } else { OutOfGamut::Refuse },
        };
        match colour::convert(&input) {
            Ok(c) => {
                prop_assert_eq!(c.value.len(), input.to.arity());
                prop_assert!(c.value.iter().all(|x| x.is_finite()), "{:?}", c.value);
                if input.to.has_hue() {
                    prop_assert!((0.0..360.0).contains(&c.value[0]), "hue {}", c.value[0]);
                }
                if clip && input.to == Model::Rgb {
                    prop_assert!(c.value.iter().all(|x| (0.0..=1.0).contains(x)));
                }
                // The typed result agrees with the trace's JSON and with the other models.
                let json: Vec<f64> = c.trace.result["value"].as_array().expect("value")
                    .iter().filter_map(serde_json::Value::as_f64).collect();
                prop_assert_eq!(&json, &c.value);
                if let Some(v) = c.all.get(input.to) {
                    prop_assert_eq!(&v, &c.value);
                }
            }
            Err(e) => {
                let text = e.to_string();
                prop_assert!(!text.is_empty() && !text.contains('\n'), "{text}");
            }
        }
    }
}
