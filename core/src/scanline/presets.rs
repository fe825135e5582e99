//! The lesson's presets.

use super::{EXAM_POLYGON, PITFALL_QUAD, Removal, ScanlineInput};

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, ScanlineInput)> {
    let p = |v: &[[i64; 2]]| ScanlineInput::polygon(v.to_vec());
    let mut pitfall = p(&PITFALL_QUAD);
    pitfall.removal = Removal::AfterDrawing;
    let mut gouraud_triangle = p(&[[2, 1], [17, 4], [7, 14]]);
    gouraud_triangle.colours = Some(vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let mut gouraud_quad = p(&[[1, 1], [13, 1], [13, 13], [1, 13]]);
    gouraud_quad.colours = Some(vec![
        [0.0, 0.0, 0.0],
        [1.0, 1.0, 1.0],
        [0.0, 0.0, 0.0],
        [1.0, 1.0, 1.0],
    ]);
    // The same corner colours on the square turned by 45°: the centre row comes out white
    // instead of grey, because the interpolation follows the scanlines.
    let mut gouraud_diamond = p(&[[7, 1], [13, 7], [7, 13], [1, 7]]);
    gouraud_diamond.colours.clone_from(&gouraud_quad.colours);
    vec![
        ("scanline.preset.exam", p(&EXAM_POLYGON)),
        ("scanline.preset.triangle", p(&[[2, 1], [12, 4], [5, 10]])),
        (
            "scanline.preset.concave",
            p(&[[1, 1], [10, 3], [14, 12], [8, 7], [2, 11]]),
        ),
        (
            "scanline.preset.star",
            p(&[[10, 1], [15, 17], [2, 7], [18, 7], [5, 17]]),
        ),
        (
            "scanline.preset.self_intersecting",
            p(&[[1, 1], [11, 9], [11, 1], [1, 9]]),
        ),
        (
            "scanline.preset.horizontal",
            p(&[[2, 1], [12, 1], [12, 4], [7, 4], [5, 8], [2, 8]]),
        ),
        (
            "scanline.preset.vertex_on_scanline",
            p(&[[3, 1], [9, 2], [7, 5], [10, 8], [2, 6]]),
        ),
        ("scanline.preset.pitfall", pitfall),
        ("scanline.preset.gouraud_triangle", gouraud_triangle),
        ("scanline.preset.gouraud_quad", gouraud_quad),
        ("scanline.preset.gouraud_diamond", gouraud_diamond),
    ]
}
