//! The CIE 1931 2° colour matching functions, the spectral locus and gamut tests.
//!
//! The table `core/data/cie1931_2deg_cmf.csv` (380–780 nm, 1 nm) is compiled in and parsed once.
//! Between two rows the functions are interpolated linearly. The chromaticity of a spectral
//! colour is `x = x̄/(x̄ + ȳ + z̄)`, `y = ȳ/(x̄ + ȳ + z̄)`; its CIE RGB weights are
//! `(r̄, ḡ, b̄) = rgb_from_xyz · (x̄, ȳ, z̄)`. A negative weight means that no mixture of the
//! three primaries matches this colour: the experiment matches it only by adding that primary
//! to the test colour instead.

use super::matrix::{self, Mat3, RgbSpace};
use serde::Serialize;
use std::sync::OnceLock;

const CSV: &str = include_str!("../../data/cie1931_2deg_cmf.csv");

/// First wavelength of the table, nm.
pub const NM_MIN: f64 = 380.0;
/// Last wavelength of the table, nm.
pub const NM_MAX: f64 = 780.0;

/// One row of the colour matching functions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CmfRow {
    /// Wavelength in nm.
    pub nm: f64,
    /// `x̄, ȳ, z̄`.
    pub xyz: [f64; 3],
}

/// A point of the spectral locus.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LocusPoint {
    /// Wavelength in nm.
    pub nm: f64,
    /// Chromaticity `(x, y)`.
    pub xy: [f64; 2],
    /// The CIE RGB colour matching functions `(r̄, ḡ, b̄)` at this wavelength.
    pub cie_rgb: [f64; 3],
    /// Which CIE RGB weight is negative (see [`negative_weights`]).
    pub negative: [bool; 3],
}

/// Why the table could not be read (a broken asset; a test guards against it).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("line {line} of the colour matching table: {what}")]
pub struct TableError {
    /// 1-based line number.
    pub line: usize,
    /// What is wrong.
    pub what: String,
}

/// Parses the CSV text of a colour matching table (`#` comments, a header `nm,...`, then
/// `nm,x̄,ȳ,z̄` rows with wavelengths rising by 1 nm).
pub fn parse_table(text: &str) -> Result<Vec<CmfRow>, TableError> {
    let mut rows: Vec<CmfRow> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') || line.starts_with("nm") {
            continue;
        }
        let err = |what: String| TableError { line: i + 1, what };
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != 4 {
            return Err(err(format!("{} cells instead of 4", cells.len())));
        }
        let mut v = [0.0; 4];
        for (o, c) in v.iter_mut().zip(&cells) {
            *o = c
                .parse::<f64>()
                .map_err(|_| err(format!("'{c}' is not a number")))?;
            if !o.is_finite() || *o < 0.0 {
                return Err(err(format!("'{c}' is not a finite non-negative number")));
            }
        }
        if let Some(last) = rows.last()
            && (v[0] - last.nm - 1.0).abs() > 1e-9
        {
            return Err(err(format!("{} nm does not follow {} nm", v[0], last.nm)));
        }
        rows.push(CmfRow {
            nm: v[0],
            xyz: [v[1], v[2], v[3]],
        });
    }
    Ok(rows)
}

/// The shipped table, 380–780 nm (empty only if the asset were broken).
pub fn cmf_table() -> &'static [CmfRow] {
    static TABLE: OnceLock<Vec<CmfRow>> = OnceLock::new();
    TABLE.get_or_init(|| parse_table(CSV).unwrap_or_default())
}

/// `x̄, ȳ, z̄` at `nm`, interpolated linearly between the 1 nm rows; `None` outside 380–780 nm.
pub fn cmf_at(nm: f64) -> Option<[f64; 3]> {
    let table = cmf_table();
    let first = table.first()?;
    if !(nm >= first.nm && nm <= table.last()?.nm) {
        return None;
    }
    let pos = nm - first.nm;
    let i = (pos.floor() as usize).min(table.len() - 1);
    let f = pos - i as f64;
    let a = table[i].xyz;
    let Some(b) = table.get(i + 1).map(|r| r.xyz) else {
        return Some(a);
    };
    Some([0, 1, 2].map(|k| a[k] + f * (b[k] - a[k])))
}

/// `(x, y)` of a tristimulus triple; `None` when `X + Y + Z = 0`.
pub fn chromaticity(xyz: [f64; 3]) -> Option<[f64; 2]> {
    let s = xyz[0] + xyz[1] + xyz[2];
    (s.abs() > 0.0).then(|| [xyz[0] / s, xyz[1] / s])
}

/// Which of the weights `w` are negative. Weights smaller in size than 10⁻⁶ of the largest
/// are rounding noise and count as zero (at 700 nm the CIE RGB ḡ is −10⁻¹⁹, say).
pub fn negative_weights(w: [f64; 3]) -> [bool; 3] {
    let big = w.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    w.map(|x| x < -1e-6 * big)
}

/// The spectral locus, one point per table row.
pub fn spectral_locus() -> &'static [LocusPoint] {
    static LOCUS: OnceLock<Vec<LocusPoint>> = OnceLock::new();
    LOCUS.get_or_init(|| {
        let rgb_from_xyz = matrix::inverse(&matrix::CIE_RGB_XYZ_FROM_RGB)
            .unwrap_or(matrix::CIE_RGB_RGB_FROM_XYZ_PRINTED);
        cmf_table()
            .iter()
            .filter_map(|r| {
                let xy = chromaticity(r.xyz)?;
                let cie_rgb = matrix::mul(&rgb_from_xyz, r.xyz);
                Some(LocusPoint {
                    nm: r.nm,
                    xy,
                    cie_rgb,
                    negative: negative_weights(cie_rgb),
                })
            })
            .collect()
    })
}

/// The chromaticity of the spectral colour of wavelength `nm` (380–780), `None` outside.
pub fn wavelength_xy(nm: f64) -> Option<[f64; 2]> {
    chromaticity(cmf_at(nm)?)
}

/// The purple line: from the locus's end at 380 nm to its end at 780 nm.
pub fn purple_line() -> [[f64; 2]; 2] {
    let locus = spectral_locus();
    match (locus.first(), locus.last()) {
        (Some(a), Some(b)) => [a.xy, b.xy],
        _ => [[0.0; 2]; 2],
    }
}

/// True when `xy` lies inside the region bounded by the spectral locus and the purple line
/// (the chromaticities of real colours); points on the boundary count as inside.
pub fn inside_locus(xy: [f64; 2]) -> bool {
    let poly: Vec<[f64; 2]> = spectral_locus().iter().map(|p| p.xy).collect();
    if poly.len() < 3 {
        return false;
    }
    let mut inside = false;
    for i in 0..poly.len() {
        let a = poly[i];
        let b = poly[(i + 1) % poly.len()];
        if on_segment(xy, a, b) {
            return true;
        }
        if (a[1] > xy[1]) != (b[1] > xy[1]) {
            let x_cross = a[0] + (xy[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if xy[0] < x_cross {
                inside = !inside;
            }
        }
    }
    inside
}

fn on_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> bool {
    let cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    let len = (b[0] - a[0]).hypot(b[1] - a[1]);
    if cross.abs() > 1e-12 * len.max(1e-12) {
        return false;
    }
    let dot = (p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1]);
    dot >= -1e-15 && dot <= len * len + 1e-15
}

/// A gamut triangle for the chromaticity diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GamutTriangle {
    /// Machine name: `cie-rgb`, `srgb`, `custom`.
    pub name: &'static str,
    /// Display name: a catalogue key.
    pub label: &'static str,
    /// Chromaticities of R, G, B.
    pub primaries: [[f64; 2]; 3],
    /// Chromaticity of the white.
    pub white: [f64; 2],
}

impl GamutTriangle {
    /// The triangle of a resolved space, where its primaries exist.
    pub fn of(space: &RgbSpace) -> Option<Self> {
        Some(Self {
            name: space.name,
            label: space.label,
            primaries: space.primaries?,
            white: space.white,
        })
    }
}

/// The triangles of CIE RGB and sRGB.
pub fn standard_triangles() -> Vec<GamutTriangle> {
    [
        matrix::MatrixChoice::CieRgb,
        matrix::MatrixChoice::SrgbLinear,
    ]
    .iter()
    .filter_map(|c| c.resolve().ok())
    .filter_map(|s| GamutTriangle::of(&s))
    .collect()
}

/// Whether a colour lies in the gamut of an RGB space.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GamutTest {
    /// The space tested (`cie-rgb`, `srgb`, ...).
    pub space: &'static str,
    /// The linear weights `(R, G, B) = rgb_from_xyz · XYZ`.
    pub weights: [f64; 3],
    /// Which weight is negative (its chromaticity lies outside the triangle).
    pub negative: [bool; 3],
    /// Which weight exceeds 1 (the colour is too bright for the device).
    pub above_one: [bool; 3],
    /// True when the chromaticity lies inside the triangle (no negative weight).
    pub chromaticity_inside: bool,
    /// True when all weights lie in [0, 1]: the device can show the colour.
    pub inside: bool,
}

/// Tests `xyz` against the gamut of `rgb_from_xyz` (linear, no transfer function).
pub fn gamut_test(space: &'static str, rgb_from_xyz: &Mat3, xyz: [f64; 3]) -> GamutTest {
    let weights = matrix::mul(rgb_from_xyz, xyz);
    let negative = negative_weights(weights);
    let above_one = weights.map(|w| w > 1.0 + 1e-9);
    let chromaticity_inside = !negative.iter().any(|&n| n);
    GamutTest {
        space,
        weights,
        negative,
        above_one,
        chromaticity_inside,
        inside: chromaticity_inside && !above_one.iter().any(|&a| a),
    }
}

/// The wavelength ranges (nm, inclusive, 1 nm rows) in which a CIE RGB weight is negative,
/// per channel R, G, B.
pub fn negative_ranges() -> [Vec<[f64; 2]>; 3] {
    let mut out: [Vec<[f64; 2]>; 3] = Default::default();
    for (ch, ranges) in out.iter_mut().enumerate() {
        let mut start: Option<f64> = None;
        let mut last = 0.0;
        for p in spectral_locus() {
            match (p.negative[ch], start) {
                (true, None) => start = Some(p.nm),
                (false, Some(s)) => {
                    ranges.push([s, last]);
                    start = None;
                }
                _ => {}
            }
            last = p.nm;
        }
        if let Some(s) = start {
            ranges.push([s, last]);
        }
    }
    out
}

/// An approximate screen colour (sRGB 0–255) for the chromaticity `xy`, to fill the diagram:
/// the linear sRGB of `(x/y, 1, (1 − x − y)/y)`, desaturated toward white until no channel is
/// negative (the screen cannot show the rest), scaled so the largest channel is 1, then
/// gamma-encoded. `None` for `y ≤ 0` or `x + y > 1`. Only the hue and rough saturation are
/// right; every chromaticity outside the sRGB triangle is shown too pale.
pub fn approx_screen_colour(xy: [f64; 2]) -> Option<[u8; 3]> {
    // Called for every pixel of the diagram: the matrix is computed once.
    static SRGB_FROM_XYZ: OnceLock<Option<Mat3>> = OnceLock::new();
    let [x, y] = xy;
    if !(y > 0.0 && x >= 0.0 && x + y <= 1.0) {
        return None;
    }
    let rgb_from_xyz = SRGB_FROM_XYZ
        .get_or_init(|| {
            matrix::inverse(&matrix::xyz_from_rgb_of_primaries(
                matrix::SRGB_PRIMARIES,
                matrix::D65,
            )?)
        })
        .as_ref()?;
    let mut lin = matrix::mul(rgb_from_xyz, [x / y, 1.0, (1.0 - x - y) / y]);
    let lo = lin[0].min(lin[1]).min(lin[2]);
    if lo < 0.0 {
        lin = lin.map(|c| c - lo);
    }
    let hi = lin[0].max(lin[1]).max(lin[2]);
    if !(hi > 0.0 && hi.is_finite()) {
        return None;
    }
    Some(lin.map(|c| (matrix::srgb_encode(c / hi) * 255.0).round() as u8))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)]
mod tests {
    use super::*;

    #[test]
    fn screen_colours_of_the_srgb_primaries_and_white() {
        // Independent: the sRGB primaries are pure channels, D65 is white.
        assert_eq!(approx_screen_colour([0.64, 0.33]), Some([255, 0, 0]));
        assert_eq!(approx_screen_colour([0.30, 0.60]), Some([0, 255, 0]));
        assert_eq!(approx_screen_colour([0.15, 0.06]), Some([0, 0, 255]));
        assert_eq!(approx_screen_colour(matrix::D65), Some([255, 255, 255]));
        // 520 nm is a green beyond sRGB: shown as a paler green, green the largest channel.
        let g = approx_screen_colour(wavelength_xy(520.0).unwrap()).unwrap();
        assert!(g[1] == 255 && g[0] < 200 && g[2] < 200, "{g:?}");
        assert_eq!(approx_screen_colour([0.3, 0.0]), None);
        assert_eq!(approx_screen_colour([0.7, 0.5]), None);
    }

    #[test]
    fn table_has_401_rows_and_known_values() {
        let t = cmf_table();
        assert_eq!(t.len(), 401);
        assert_eq!(t[0].nm, 380.0);
        assert_eq!(t[400].nm, 780.0);
        // ȳ peaks at 555 nm with the value 1.
        let peak = t
            .iter()
            .max_by(|a, b| a.xyz[1].total_cmp(&b.xyz[1]))
            .unwrap();
        assert_eq!(peak.nm, 555.0);
        assert_eq!(peak.xyz[1], 1.0);
        assert_eq!(t[545 - 380].xyz, [0.3597, 0.9803, 0.0134]);
    }

    #[test]
    fn parse_refuses_broken_tables() {
        assert!(parse_table("380,1,2").is_err());
        assert!(parse_table("380,1,2,x").is_err());
        assert!(parse_table("380,1,2,3\n382,1,2,3").is_err());
        assert!(parse_table("380,1,-2,3").is_err());
        assert_eq!(
            parse_table("# c\nnm,a,b,c\n380,1,2,3\n381,1,2,3\n")
                .unwrap()
                .len(),
            2
        );
    }

    #[test]
    fn interpolates_linearly() {
        let a = cmf_at(546.0).unwrap();
        let b = cmf_at(547.0).unwrap();
        let m = cmf_at(546.1).unwrap();
        for k in 0..3 {
            assert!((m[k] - (0.9 * a[k] + 0.1 * b[k])).abs() < 1e-15);
        }
        assert!(cmf_at(379.9).is_none());
        assert!(cmf_at(780.1).is_none());
        assert!(cmf_at(f64::NAN).is_none());
        assert_eq!(cmf_at(780.0).unwrap(), cmf_table()[400].xyz);
    }

    #[test]
    fn the_cie_rgb_primaries_lie_on_the_locus() {
        // The columns of the course's matrix are the chromaticities of 700, 546.1, 435.8 nm.
        let p = matrix::primaries_of(&matrix::CIE_RGB_XYZ_FROM_RGB).unwrap();
        for (k, nm) in [700.0, 546.1, 435.8].into_iter().enumerate() {
            let xy = wavelength_xy(nm).unwrap();
            assert!(
                (xy[0] - p[k][0]).abs() < 2e-3 && (xy[1] - p[k][1]).abs() < 2e-3,
                "{nm}: {xy:?} vs {:?}",
                p[k]
            );
        }
    }

    #[test]
    fn locus_inside_test() {
        assert!(inside_locus([1.0 / 3.0, 1.0 / 3.0]));
        assert!(inside_locus(matrix::D65));
        assert!(!inside_locus([0.1, 0.1]));
        assert!(!inside_locus([0.7, 0.6]));
        assert!(!inside_locus([0.0, 0.0]));
        // A point of the locus itself and of the purple line.
        assert!(inside_locus(wavelength_xy(520.0).unwrap()));
        let [a, b] = purple_line();
        assert!(inside_locus([
            f64::midpoint(a[0], b[0]),
            f64::midpoint(a[1], b[1])
        ]));
        // Every primary of sRGB is a real colour.
        for p in matrix::SRGB_PRIMARIES {
            assert!(inside_locus(p));
        }
    }

    #[test]
    fn negative_weights_of_spectral_colours() {
        let [r, g, b] = negative_ranges();
        // r̄ < 0 between the blue and the green primary: from 436 nm to 546 nm.
        assert_eq!(r, vec![[436.0, 546.0]]);
        // ḡ < 0 below the blue primary and above the red one.
        assert_eq!(g.first().unwrap()[0], 380.0);
        assert!(g.first().unwrap()[1] < 436.0);
        // b̄ < 0 between the green and the red primary.
        assert_eq!(b.len(), 1);
        assert_eq!(b[0][0], 547.0);
        // Every spectral colour between the primaries needs one negative weight.
        let spectral500 = spectral_locus().iter().find(|p| p.nm == 500.0).unwrap();
        assert_eq!(spectral500.negative, [true, false, false]);
    }

    #[test]
    fn gamut_of_white_and_spectral_colours() {
        let cie = matrix::MatrixChoice::CieRgb.resolve().unwrap();
        let e = gamut_test("cie-rgb", &cie.rgb_from_xyz, [1.0, 1.0, 1.0]);
        assert!(e.inside);
        assert!(e.weights.iter().all(|w| (w - 1.0).abs() < 1e-12));
        let c = cmf_at(500.0).unwrap();
        let t = gamut_test("cie-rgb", &cie.rgb_from_xyz, c);
        assert_eq!(t.negative, [true, false, false]);
        assert!(!t.inside);
        let bright = gamut_test("cie-rgb", &cie.rgb_from_xyz, [2.0, 2.0, 2.0]);
        assert!(bright.chromaticity_inside && !bright.inside);
        assert_eq!(standard_triangles().len(), 2);
    }
}
