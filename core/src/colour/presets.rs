//! The lesson's presets.

use super::{ColourInput, MatrixChoice, MatrixDirection, Model, matrix};

/// Named example inputs, including the edge cases of the lesson: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, ColourInput)> {
    let p = |key, from, to, value: &[f64]| {
        (
            key,
            ColourInput {
                from,
                to,
                value: value.to_vec(),
                ..ColourInput::default()
            },
        )
    };
    let with =
        |(key, input): (&'static str, ColourInput), matrix| (key, ColourInput { matrix, ..input });
    vec![
        p(
            "colour.preset.exam_hls",
            Model::Rgb,
            Model::Hls,
            &[0.8, 0.2, 0.4],
        ),
        p(
            "colour.preset.hls_back",
            Model::Hls,
            Model::Rgb,
            &[210.0, 0.25, 0.8],
        ),
        p(
            "colour.preset.grey",
            Model::Rgb,
            Model::Hls,
            &[0.5, 0.5, 0.5],
        ),
        p(
            "colour.preset.black",
            Model::Rgb,
            Model::Hsi,
            &[0.0, 0.0, 0.0],
        ),
        p(
            "colour.preset.white",
            Model::Rgb,
            Model::Cmyk,
            &[1.0, 1.0, 1.0],
        ),
        p(
            "colour.preset.pure_green",
            Model::Hls,
            Model::Rgb,
            &[120.0, 0.5, 1.0],
        ),
        p(
            "colour.preset.hsv",
            Model::Rgb,
            Model::Hsv,
            &[0.2, 0.6, 0.4],
        ),
        p(
            "colour.preset.hsi",
            Model::Rgb,
            Model::Hsi,
            &[0.8, 0.4, 0.2],
        ),
        p(
            "colour.preset.cmyk",
            Model::Rgb,
            Model::Cmyk,
            &[0.8, 0.4, 0.2],
        ),
        p(
            "colour.preset.white_e",
            Model::Xyz,
            Model::Rgb,
            &[1.0, 1.0, 1.0],
        ),
        p(
            "colour.preset.chain",
            Model::Hls,
            Model::Xyy,
            &[30.0, 0.5, 0.6],
        ),
        p(
            "colour.preset.out_of_gamut",
            Model::Xyy,
            Model::Rgb,
            &[0.0082, 0.5384, 0.3230],
        ),
        with(
            p(
                "colour.preset.pitfall",
                Model::Xyz,
                Model::Rgb,
                &[1.0, 1.0, 1.0],
            ),
            MatrixChoice::Custom {
                matrix: matrix::PITFALL_RGB_FROM_XYZ,
                direction: MatrixDirection::XyzToRgb,
            },
        ),
        with(
            p(
                "colour.preset.srgb_orange",
                Model::Rgb,
                Model::Xyz,
                &[1.0, 0.5, 0.0],
            ),
            MatrixChoice::Srgb,
        ),
    ]
}
