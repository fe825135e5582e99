//! Colour models: RGB, CMY, CMYK, HLS, HSV, HSI, CIE XYZ and xyY, converted step by step.
//!
//! The models form a small graph with RGB in the middle: CMY, CMYK, HLS, HSV, HSI and XYZ are
//! one leg from RGB, CMY ↔ CMYK is direct, and xyY is one leg from XYZ. A conversion runs the
//! shortest path (for example HLS → RGB → XYZ) as one trace, each leg stepped as a hand
//! computation. RGB ↔ XYZ uses the chosen [`MatrixChoice`]: CIE 1931 RGB with white E (the
//! course's default), sRGB (D65, with or without its transfer function) or a user-entered
//! matrix.
//!
//! Conventions (SYLLABUS 1.2): RGB, CMY(K), L, S, V, I in [0, 1]; H in degrees [0, 360) with red
//! 0, green 120, blue 240; HLS as in Foley et al. A grey has no hue: the trace says "undefined"
//! and computes with H = 0. Inputs outside their range are refused, never wrapped or clipped; an
//! RGB computed outside [0, 1] (a colour outside the gamut, or an HSI triple outside the RGB
//! cube) is flagged, and refused where a later model needs RGB in [0, 1], unless the
//! [`OutOfGamut::Clip`] setting clips it as a traced step.

mod legs;
pub mod matrix;
mod messages;
mod presets;
pub mod solids;
pub mod spectral;
mod wavelength;

pub use matrix::{Mat3, MatrixChoice, MatrixDirection, RgbSpace};
pub(crate) use messages::MESSAGES;
pub use presets::presets;
pub use spectral::{GamutTest, GamutTriangle, LocusPoint};
pub use wavelength::{Spectral, spectral_colour};

use crate::i18n::Message;
use crate::trace::{Step, Table, Trace, Value};
use legs::{LegOut, Tracer, tuple};
use serde::{Deserialize, Serialize};

/// A colour model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// RGB in [0, 1]³ (in the chosen RGB space; gamma-encoded for sRGB).
    #[default]
    Rgb,
    /// CMY = (1, 1, 1) − RGB.
    Cmy,
    /// CMYK with K = min(C, M, Y).
    Cmyk,
    /// HLS (Foley): H in degrees, L, S in [0, 1]; order H, L, S.
    Hls,
    /// HSV: order H, S, V.
    Hsv,
    /// HSI: I = (R + G + B)/3, S = 1 − min/I, H by the arccos formula; order H, S, I.
    Hsi,
    /// CIE XYZ.
    Xyz,
    /// CIE xyY: chromaticity x, y and luminance Y.
    Xyy,
}

impl Model {
    /// Every model, in menu order.
    pub const ALL: [Model; 8] = [
        Model::Rgb,
        Model::Cmy,
        Model::Cmyk,
        Model::Hls,
        Model::Hsv,
        Model::Hsi,
        Model::Xyz,
        Model::Xyy,
    ];

    /// The machine name (`rgb`, `hls`, ...), as on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Model::Rgb => "rgb",
            Model::Cmy => "cmy",
            Model::Cmyk => "cmyk",
            Model::Hls => "hls",
            Model::Hsv => "hsv",
            Model::Hsi => "hsi",
            Model::Xyz => "xyz",
            Model::Xyy => "xyy",
        }
    }

    /// The display name (`RGB`, `xyY`, ...).
    pub fn label(self) -> &'static str {
        match self {
            Model::Rgb => "RGB",
            Model::Cmy => "CMY",
            Model::Cmyk => "CMYK",
            Model::Hls => "HLS",
            Model::Hsv => "HSV",
            Model::Hsi => "HSI",
            Model::Xyz => "XYZ",
            Model::Xyy => "xyY",
        }
    }

    /// The model named `s` (case-insensitive).
    pub fn parse(s: &str) -> Option<Model> {
        Model::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(s.trim()))
    }

    /// The components in the model's own order.
    pub fn components(self) -> &'static [&'static str] {
        match self {
            Model::Rgb => &["R", "G", "B"],
            Model::Cmy => &["C", "M", "Y"],
            Model::Cmyk => &["C", "M", "Y", "K"],
            Model::Hls => &["H", "L", "S"],
            Model::Hsv => &["H", "S", "V"],
            Model::Hsi => &["H", "S", "I"],
            Model::Xyz => &["X", "Y", "Z"],
            Model::Xyy => &["x", "y", "Y"],
        }
    }

    /// How many values the model has (4 for CMYK, else 3).
    pub fn arity(self) -> usize {
        self.components().len()
    }

    /// True for the models with a hue (HLS, HSV, HSI).
    pub fn has_hue(self) -> bool {
        matches!(self, Model::Hls | Model::Hsv | Model::Hsi)
    }

    /// The models one leg away.
    fn neighbours(self) -> &'static [Model] {
        use Model::{Cmy, Cmyk, Hls, Hsi, Hsv, Rgb, Xyy, Xyz};
        match self {
            Rgb => &[Cmy, Cmyk, Hls, Hsv, Hsi, Xyz],
            Cmy => &[Rgb, Cmyk],
            Cmyk => &[Rgb, Cmy],
            Hls | Hsv | Hsi => &[Rgb],
            Xyz => &[Rgb, Xyy],
            Xyy => &[Xyz],
        }
    }

    /// True when the model needs RGB in [0, 1] as its source.
    fn needs_unit_rgb(self) -> bool {
        matches!(
            self,
            Model::Cmy | Model::Cmyk | Model::Hls | Model::Hsv | Model::Hsi
        )
    }
}

/// The shortest chain of models from `from` to `to` (both included).
pub fn path(from: Model, to: Model) -> Vec<Model> {
    let mut prev: [Option<Model>; 8] = [None; 8];
    let idx = |m: Model| Model::ALL.iter().position(|x| *x == m).unwrap_or(0);
    let mut queue = std::collections::VecDeque::from([from]);
    let mut seen = [false; 8];
    seen[idx(from)] = true;
    while let Some(m) = queue.pop_front() {
        if m == to {
            break;
        }
        for &n in m.neighbours() {
            if !seen[idx(n)] {
                seen[idx(n)] = true;
                prev[idx(n)] = Some(m);
                queue.push_back(n);
            }
        }
    }
    let mut out = vec![to];
    let mut cur = to;
    while let Some(p) = prev[idx(cur)] {
        out.push(p);
        cur = p;
    }
    out.reverse();
    out
}

/// How black is taken out of CMY.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CmykRule {
    /// `C′ = C − K` (undercolour removal as in Foley et al.); back: `C = C′ + K`.
    #[default]
    Subtract,
    /// `C′ = (C − K)/(1 − K)` (rescaled, as colour-science and most software); back:
    /// `C = C′·(1 − K) + K`.
    Normalised,
}

/// What happens to an RGB computed outside [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum OutOfGamut {
    /// Flag it; refuse to go on to a model that needs RGB in [0, 1].
    #[default]
    Refuse,
    /// Clip each channel to [0, 1] as a traced step, and say so.
    Clip,
}

/// The input of one conversion.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ColourInput {
    /// The model of `value`.
    pub from: Model,
    /// The model wanted.
    pub to: Model,
    /// The colour in `from`'s own order (4 values for CMYK, else 3; hues in degrees).
    pub value: Vec<f64>,
    /// The RGB space of the XYZ conversions.
    #[serde(default)]
    pub matrix: MatrixChoice,
    /// How CMYK takes out black.
    #[serde(default)]
    pub cmyk: CmykRule,
    /// What happens to an RGB computed outside [0, 1].
    #[serde(default)]
    pub out_of_gamut: OutOfGamut,
}

impl Default for ColourInput {
    fn default() -> Self {
        Self {
            from: Model::Rgb,
            to: Model::Hls,
            value: vec![0.8, 0.2, 0.4],
            matrix: MatrixChoice::CieRgb,
            cmyk: CmykRule::Subtract,
            out_of_gamut: OutOfGamut::Refuse,
        }
    }
}

/// Why a conversion is impossible.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ColourError {
    /// The wrong number of values for the model.
    #[error("{model} takes {expected} values ({components}), got {got}")]
    WrongCount {
        /// The model's display name.
        model: &'static str,
        /// How many it takes.
        expected: usize,
        /// Its components, comma-separated.
        components: String,
        /// How many were given.
        got: usize,
    },
    /// NaN or an infinity.
    #[error("{model}: {component} is not a finite number")]
    NotFinite {
        /// The model's display name (or `matrix`).
        model: &'static str,
        /// The component.
        component: String,
    },
    /// A value outside its range.
    #[error("{model}: {component} = {value} is outside {range}")]
    OutOfRange {
        /// The model's display name.
        model: &'static str,
        /// The component (or a sum such as `C + K`).
        component: String,
        /// The value given.
        value: String,
        /// The allowed range.
        range: &'static str,
    },
    /// xyY with y = 0 but Y > 0 (no finite XYZ).
    #[error("xyY: y = 0 with Y = {big_y} > 0 has no XYZ (X = x·Y/y divides by 0)")]
    ZeroY {
        /// The luminance given.
        big_y: String,
    },
    /// A singular matrix (no inverse).
    #[error("the matrix is singular (det = {det}), so it has no inverse")]
    Singular {
        /// Its determinant.
        det: String,
    },
    /// A computed RGB outside [0, 1] where the next model needs [0, 1].
    #[error(
        "{component} = {value} lies outside [0, 1] (the colour is outside the RGB gamut), so it has no {next} value; clip it (--clip) or convert to rgb"
    )]
    OutOfGamut {
        /// The channel.
        component: &'static str,
        /// Its value.
        value: String,
        /// The model that needs RGB in [0, 1].
        next: &'static str,
    },
    /// A wavelength outside the table.
    #[error("wavelength {0} nm is outside the colour matching table (380–780 nm)")]
    Wavelength(String),
}

fn fmt(x: f64) -> String {
    crate::trace::format_decimal(x, 6)
}

impl ColourError {
    /// The component of the input the error is about, where it names one (`R`, `H`, `C + K`).
    pub fn component(&self) -> Option<&str> {
        match self {
            ColourError::NotFinite { component, .. }
            | ColourError::OutOfRange { component, .. } => Some(component),
            ColourError::ZeroY { .. } => Some("y"),
            _ => None,
        }
    }
}

impl crate::Explain for ColourError {
    /// The error as a catalogue message, for a panel in either language (the `Display` form
    /// is the English line of the command line, which names its options).
    fn message(&self) -> Message {
        match self {
            ColourError::WrongCount {
                model,
                expected,
                components,
                got,
            } => Message::new("colour.err.wrong_count")
                .arg("model", *model)
                .arg("expected", *expected)
                .arg("components", components.as_str())
                .arg("got", *got),
            ColourError::NotFinite { model, component } => Message::new("colour.err.not_finite")
                .arg("model", *model)
                .arg("component", component.as_str()),
            ColourError::OutOfRange {
                model,
                component,
                value,
                range,
            } => Message::new("colour.err.out_of_range")
                .arg("model", *model)
                .arg("component", component.as_str())
                .arg("value", value.as_str())
                .arg("range", *range),
            ColourError::ZeroY { big_y } => {
                Message::new("colour.err.zero_y").arg("big_y", big_y.as_str())
            }
            ColourError::Singular { det } => {
                Message::new("colour.err.singular").arg("det", det.as_str())
            }
            ColourError::OutOfGamut {
                component,
                value,
                next,
            } => Message::new("colour.err.out_of_gamut")
                .arg("component", *component)
                .arg("value", value.as_str())
                .arg("next", *next),
            ColourError::Wavelength(nm) => {
                Message::new("colour.err.wavelength").arg("nm", nm.as_str())
            }
        }
    }
}

/// The colour in every model (absent where it has no value there), for the panel.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct AllModels {
    /// RGB in the chosen space (may lie outside [0, 1] for colours outside the gamut).
    pub rgb: Option<[f64; 3]>,
    /// RGB · 255, rounded.
    pub rgb255: Option<[i64; 3]>,
    /// CMY.
    pub cmy: Option<[f64; 3]>,
    /// CMYK.
    pub cmyk: Option<[f64; 4]>,
    /// HLS as `[H°, L, S]`.
    pub hls: Option<[f64; 3]>,
    /// HSV as `[H°, S, V]`.
    pub hsv: Option<[f64; 3]>,
    /// HSI as `[H°, S, I]`.
    pub hsi: Option<[f64; 3]>,
    /// XYZ.
    pub xyz: Option<[f64; 3]>,
    /// xyY.
    pub xyy: Option<[f64; 3]>,
    /// The hue is undefined (grey): the H values above are 0 by convention.
    pub hue_undefined: bool,
}

impl AllModels {
    /// The value in `model`, in its order.
    pub fn get(&self, model: Model) -> Option<Vec<f64>> {
        match model {
            Model::Rgb => self.rgb.map(|v| v.to_vec()),
            Model::Cmy => self.cmy.map(|v| v.to_vec()),
            Model::Cmyk => self.cmyk.map(|v| v.to_vec()),
            Model::Hls => self.hls.map(|v| v.to_vec()),
            Model::Hsv => self.hsv.map(|v| v.to_vec()),
            Model::Hsi => self.hsi.map(|v| v.to_vec()),
            Model::Xyz => self.xyz.map(|v| v.to_vec()),
            Model::Xyy => self.xyy.map(|v| v.to_vec()),
        }
    }
}

/// Where the current colour lies in the chromaticity diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GamutReport {
    /// Its chromaticity (absent for black).
    pub xy: Option<[f64; 2]>,
    /// True when `xy` lies inside the spectral locus and the purple line (a real colour).
    pub inside_locus: Option<bool>,
    /// The test against CIE RGB.
    pub cie_rgb: GamutTest,
    /// The test against (linear) sRGB.
    pub srgb: GamutTest,
    /// The test against the chosen space.
    pub chosen: GamutTest,
}

/// One leg of a conversion.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Leg {
    /// Source model.
    pub from: Model,
    /// Target model.
    pub to: Model,
    /// The value it produced.
    pub value: Vec<f64>,
    /// The steps of this leg (indices into the trace), first and last.
    pub steps: [usize; 2],
}

/// A traced conversion and everything the panel shows about the colour.
// The flags are independent facts the panel shows one by one; an enum would not fit.
#[allow(clippy::struct_excessive_bools)]
#[derive(Debug, Clone, PartialEq)]
pub struct Conversion {
    /// The trace.
    pub trace: Trace,
    /// The chain of models.
    pub path: Vec<Model>,
    /// The legs in order.
    pub legs: Vec<Leg>,
    /// The result in the target model's order.
    pub value: Vec<f64>,
    /// The result's hue is undefined (computed with 0).
    pub hue_undefined: bool,
    /// The result's chromaticity is undefined (black; the white point was used).
    pub chromaticity_undefined: bool,
    /// An RGB on the way lay outside [0, 1].
    pub rgb_out_of_range: bool,
    /// It was clipped (setting [`OutOfGamut::Clip`]).
    pub clipped: bool,
    /// The RGB space used, with both matrices.
    pub space: RgbSpace,
    /// The colour in every model.
    pub all: AllModels,
    /// The colour in the chromaticity diagram and the gamut tests.
    pub gamut: Option<GamutReport>,
    /// The colour for the screen: sRGB 0–255, clipped (white adapted to D65 by XYZ scaling).
    pub display: Option<[u8; 3]>,
    /// The display colour had to be clipped.
    pub display_clipped: bool,
    /// The complement (1 − R, 1 − G, 1 − B) in the chosen space, for the screen.
    pub complement_display: Option<[u8; 3]>,
    /// The spectral locus (380–780 nm, 1 nm) with the CIE RGB weights.
    pub locus: &'static [LocusPoint],
    /// The purple line's ends.
    pub purple_line: [[f64; 2]; 2],
    /// The gamut triangles: CIE RGB, sRGB and a custom matrix's.
    pub triangles: Vec<GamutTriangle>,
}

/// The range of each component, `(lo, hi, hi_open)`; `None` for no upper bound.
fn ranges(model: Model) -> [(f64, Option<f64>, bool); 4] {
    let unit = (0.0, Some(1.0), false);
    let hue = (0.0, Some(360.0), true);
    let pos = (0.0, None, false);
    match model {
        Model::Rgb | Model::Cmy | Model::Cmyk => [unit; 4],
        Model::Hls | Model::Hsv | Model::Hsi => [hue, unit, unit, unit],
        Model::Xyz => [pos; 4],
        Model::Xyy => [unit, unit, pos, pos],
    }
}

fn range_text(r: (f64, Option<f64>, bool)) -> &'static str {
    match r {
        (_, None, _) => "[0, ∞)",
        (_, Some(_), true) => "[0°, 360°)",
        _ => "[0, 1]",
    }
}

/// Checks the count, finiteness and range of `value` as a colour in `model`.
pub fn validate(model: Model, value: &[f64], rule: CmykRule) -> Result<(), ColourError> {
    let comps = model.components();
    if value.len() != comps.len() {
        return Err(ColourError::WrongCount {
            model: model.label(),
            expected: comps.len(),
            components: comps.join(", "),
            got: value.len(),
        });
    }
    for ((c, v), r) in comps.iter().zip(value).zip(ranges(model)) {
        if !v.is_finite() {
            return Err(ColourError::NotFinite {
                model: model.label(),
                component: (*c).to_string(),
            });
        }
        let (lo, hi, open) = r;
        let bad = *v < lo || hi.is_some_and(|h| if open { *v >= h } else { *v > h });
        if bad {
            return Err(ColourError::OutOfRange {
                model: model.label(),
                component: (*c).to_string(),
                value: fmt(*v),
                range: range_text(r),
            });
        }
    }
    if model == Model::Cmyk && rule == CmykRule::Subtract {
        for (c, v) in comps.iter().zip(value).take(3) {
            if v + value[3] > 1.0 + legs::SNAP {
                return Err(ColourError::OutOfRange {
                    model: model.label(),
                    component: format!("{c} + K"),
                    value: fmt(v + value[3]),
                    range: "[0, 1]",
                });
            }
        }
    }
    if model == Model::Xyy {
        if value[0] + value[1] > 1.0 + legs::SNAP {
            return Err(ColourError::OutOfRange {
                model: model.label(),
                component: "x + y".into(),
                value: fmt(value[0] + value[1]),
                range: "[0, 1]",
            });
        }
        if value[1] == 0.0 && value[2] > 0.0 {
            return Err(ColourError::ZeroY {
                big_y: fmt(value[2]),
            });
        }
    }
    Ok(())
}

/// Resolves the matrix choice, refusing a singular or non-finite matrix.
pub fn resolve_space(choice: &MatrixChoice) -> Result<RgbSpace, ColourError> {
    if let MatrixChoice::Custom { matrix, .. } = choice
        && let Some(k) = matrix.iter().flatten().position(|x| !x.is_finite())
    {
        return Err(ColourError::NotFinite {
            model: "matrix",
            component: format!("m{}{}", k / 3 + 1, k % 3 + 1),
        });
    }
    choice
        .resolve()
        .map_err(|s| ColourError::Singular { det: fmt(s.det) })
}

/// The input-check message of each model.
fn input_key(model: Model) -> &'static str {
    match model {
        Model::Rgb => "colour.msg.input.rgb",
        Model::Cmy => "colour.msg.input.cmy",
        Model::Cmyk => "colour.msg.input.cmyk",
        Model::Hls => "colour.msg.input.hls",
        Model::Hsv => "colour.msg.input.hsv",
        Model::Hsi => "colour.msg.input.hsi",
        Model::Xyz => "colour.msg.input.xyz",
        Model::Xyy => "colour.msg.input.xyy",
    }
}

fn to255(rgb: [f64; 3]) -> [i64; 3] {
    rgb.map(|c| (c * 255.0).round() as i64)
}

struct Run {
    tracer: Tracer,
    legs: Vec<Leg>,
    value: Vec<f64>,
    out: LegOut,
    rgb_out_of_range: bool,
    clipped: bool,
    space: RgbSpace,
}

fn run(input: &ColourInput) -> Result<Run, ColourError> {
    let space = resolve_space(&input.matrix)?;
    validate(input.from, &input.value, input.cmyk)?;
    let chain = path(input.from, input.to);
    let input_json = serde_json::to_value(input).unwrap_or(serde_json::Value::Null);
    let mut t = Tracer::new(input_json);
    t.block(input.from.label().to_string(), &["colour.code.input"]);
    let value: Vec<f64> = input
        .value
        .iter()
        .map(|v| if *v == 0.0 { 0.0 } else { *v })
        .collect();
    let mut msg = Message::new(input_key(input.from)).arg("value", tuple(&value));
    if input.from == Model::Rgb {
        msg = msg.arg("v255", Value::tuple(to255([value[0], value[1], value[2]])));
    }
    t.fact(0, msg, input.from.label(), "", tuple(&value));
    let saturation = match input.from {
        Model::Hls => Some(value[2]),
        Model::Hsv | Model::Hsi => Some(value[1]),
        _ => None,
    };
    if saturation == Some(0.0) {
        t.fact(
            0,
            Message::new("colour.msg.input.grey").arg("h", value[0]),
            "H",
            "S = 0",
            Value::from(value[0]),
        );
    }
    let mut cur = LegOut {
        value,
        hue_undefined: false,
        chromaticity_undefined: false,
    };
    let mut legs = Vec::new();
    let mut rgb_out_of_range = false;
    let mut clipped = false;
    for w in chain.windows(2) {
        let (a, b) = (w[0], w[1]);
        if a == Model::Rgb && input.from != Model::Rgb {
            let outside = cur.value.iter().position(|c| !(0.0..=1.0).contains(c));
            if let Some(k) = outside {
                rgb_out_of_range = true;
                if b.needs_unit_rgb() {
                    match input.out_of_gamut {
                        OutOfGamut::Refuse => {
                            return Err(ColourError::OutOfGamut {
                                component: ["R", "G", "B"][k],
                                value: fmt(cur.value[k]),
                                next: b.label(),
                            });
                        }
                        OutOfGamut::Clip => {
                            cur.value = clip_steps(&mut t, &cur.value);
                            clipped = true;
                        }
                    }
                }
            }
        }
        t.leg = legs.len();
        let first = t.trace.steps.len();
        cur = legs::leg(&mut t, a, b, &cur.value, &space, input.cmyk);
        legs.push(Leg {
            from: a,
            to: b,
            value: cur.value.clone(),
            steps: [first, t.trace.steps.len().saturating_sub(1)],
        });
    }
    if input.to == Model::Rgb
        && input.from != Model::Rgb
        && cur.value.iter().any(|c| !(0.0..=1.0).contains(c))
    {
        rgb_out_of_range = true;
        if input.out_of_gamut == OutOfGamut::Clip {
            cur.value = clip_steps(&mut t, &cur.value);
            clipped = true;
        }
    }
    Ok(Run {
        tracer: t,
        legs,
        value: cur.value.clone(),
        out: cur,
        rgb_out_of_range,
        clipped,
        space,
    })
}

fn clip_steps(t: &mut Tracer, v: &[f64]) -> Vec<f64> {
    t.block("RGB".into(), &["colour.code.clip"]);
    v.iter()
        .zip(["R", "G", "B"])
        .map(|(c, q)| {
            let clipped = c.clamp(0.0, 1.0);
            if !(0.0..=1.0).contains(c) {
                t.fact(
                    0,
                    Message::new("colour.msg.clip")
                        .arg("c", q)
                        .arg("from", *c)
                        .arg("to", clipped),
                    q,
                    "clip to [0, 1]",
                    Value::from(clipped),
                );
            }
            clipped
        })
        .collect()
}

/// Converts without a trace (the same code, the steps thrown away).
pub fn convert_value(input: &ColourInput) -> Result<Vec<f64>, ColourError> {
    run(input).map(|r| r.value)
}

fn arr3(v: &[f64]) -> Option<[f64; 3]> {
    (v.len() == 3).then(|| [v[0], v[1], v[2]])
}

/// The colour of `input` in every model.
pub fn all_models(input: &ColourInput) -> AllModels {
    let get = |to: Model| {
        run(&ColourInput {
            to,
            ..input.clone()
        })
        .ok()
    };
    let mut all = AllModels::default();
    for model in Model::ALL {
        let Some(r) = get(model) else { continue };
        let v = r.value;
        if model.has_hue() && r.out.hue_undefined {
            all.hue_undefined = true;
        }
        match model {
            Model::Rgb => {
                all.rgb = arr3(&v);
                all.rgb255 = all.rgb.map(to255);
            }
            Model::Cmy => all.cmy = arr3(&v),
            Model::Cmyk => all.cmyk = (v.len() == 4).then(|| [v[0], v[1], v[2], v[3]]),
            Model::Hls => all.hls = arr3(&v),
            Model::Hsv => all.hsv = arr3(&v),
            Model::Hsi => all.hsi = arr3(&v),
            Model::Xyz => all.xyz = arr3(&v),
            Model::Xyy => all.xyy = arr3(&v),
        }
    }
    all
}

/// Gamut tests of a colour given by its XYZ.
pub fn gamut_report(xyz: [f64; 3], space: &RgbSpace) -> GamutReport {
    let xy = spectral::chromaticity(xyz);
    let cie = MatrixChoice::CieRgb
        .resolve()
        .map_or(matrix::CIE_RGB_RGB_FROM_XYZ_PRINTED, |s| s.rgb_from_xyz);
    let srgb = MatrixChoice::SrgbLinear
        .resolve()
        .map_or(cie, |s| s.rgb_from_xyz);
    GamutReport {
        xy,
        inside_locus: xy.map(spectral::inside_locus),
        cie_rgb: spectral::gamut_test("cie-rgb", &cie, xyz),
        srgb: spectral::gamut_test("srgb", &srgb, xyz),
        chosen: spectral::gamut_test(space.name, &space.rgb_from_xyz, xyz),
    }
}

/// XYZ (white of `space`) → sRGB 0–255 for the screen, adapting the white to D65 by XYZ scaling;
/// also whether it had to be clipped.
fn display_of(xyz: [f64; 3], space: &RgbSpace) -> Option<([u8; 3], bool)> {
    let srgb = MatrixChoice::SrgbLinear.resolve().ok()?;
    let from_w = matrix::xyz_of_xy(space.white);
    let to_w = matrix::xyz_of_xy(matrix::D65);
    let adapted = [0, 1, 2].map(|i| xyz[i] * to_w[i] / from_w[i]);
    let lin = matrix::mul(&srgb.rgb_from_xyz, adapted);
    let clipped = lin.iter().any(|c| !(-1e-9..=1.0 + 1e-9).contains(c));
    Some((
        lin.map(|c| (matrix::srgb_encode(c.clamp(0.0, 1.0)) * 255.0).round() as u8),
        clipped,
    ))
}

/// xyY of a colour with Y = 0 but X + Z > 0: X and Z cannot be recovered.
fn xyy_loses_xz(c: &Conversion) -> bool {
    c.path.contains(&Model::Xyy) && c.all.xyz.is_some_and(|v| v[1] == 0.0 && v[0] + v[2] > 0.0)
}

fn flags(c: &Conversion) -> Vec<&'static str> {
    let mut f = Vec::new();
    if c.hue_undefined {
        f.push("hue_undefined");
    }
    if c.chromaticity_undefined {
        f.push("chromaticity_undefined");
    }
    if c.rgb_out_of_range {
        f.push("rgb_out_of_range");
    }
    if c.clipped {
        f.push("clipped");
    }
    if !c.space.white_ok {
        f.push("white_not_rgb_ones");
    }
    if c.gamut.as_ref().and_then(|g| g.inside_locus) == Some(false) {
        f.push("outside_spectral_locus");
    }
    if xyy_loses_xz(c) {
        f.push("xyy_y_zero");
    }
    f
}

/// Converts `input.value` from `input.from` to `input.to` and traces every step.
pub fn convert(input: &ColourInput) -> Result<Conversion, ColourError> {
    let r = run(input)?;
    let mut trace = r.tracer.trace;
    let all = all_models(input);
    let space = r.space;
    let gamut = all.xyz.map(|xyz| gamut_report(xyz, &space));
    let disp = match (space.name, all.rgb) {
        // sRGB shows as itself (no detour through XYZ that could flip a rounding tie).
        ("srgb" | "srgb-linear", Some(rgb)) => {
            let enc = if space.transfer {
                rgb
            } else {
                rgb.map(matrix::srgb_encode)
            };
            let clipped = enc.iter().any(|c| !(0.0..=1.0).contains(c));
            Some((
                enc.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8),
                clipped,
            ))
        }
        _ => all.xyz.and_then(|xyz| display_of(xyz, &space)),
    };
    let complement_display = all.rgb.and_then(|rgb| {
        let comp = rgb.map(|c| 1.0 - c);
        if comp.iter().any(|c| !(0.0..=1.0).contains(c)) {
            return None;
        }
        let lin = if space.transfer {
            comp.map(matrix::srgb_decode)
        } else {
            comp
        };
        display_of(matrix::mul(&space.xyz_from_rgb, lin), &space).map(|d| d.0)
    });
    let mut triangles = spectral::standard_triangles();
    if space.name == "custom"
        && let Some(tri) = GamutTriangle::of(&space)
    {
        triangles.push(tri);
    }
    let to = input.to;
    let result_step = Step {
        line: None,
        message: Message::new("colour.msg.result")
            .arg("model", to.label())
            .arg("value", tuple(&r.value)),
        ..Step::default()
    }
    .var(to.label(), tuple(&r.value));
    trace.push(result_step);
    // The table of every model and the matrices.
    let mut models = Table::new(
        "models",
        "colour.models",
        &[
            ("model", "colour.col.model"),
            ("components", "colour.col.components"),
            ("value", "colour.col.value"),
        ],
    );
    for m in Model::ALL {
        models.push(
            None,
            vec![
                Value::from(m.label()),
                Value::from(m.components().join(", ")),
                all.get(m).map_or(Value::None, |v| tuple(&v)),
            ],
        );
    }
    trace.tables.push(models);
    if r.legs.iter().any(|l| {
        matches!(
            (l.from, l.to),
            (Model::Rgb, Model::Xyz) | (Model::Xyz, Model::Rgb)
        )
    }) {
        trace.tables.extend(legs::matrix_tables(&space));
    }
    let mut conv = Conversion {
        trace,
        path: path(input.from, input.to),
        legs: r.legs,
        value: r.value,
        hue_undefined: to.has_hue() && r.out.hue_undefined,
        chromaticity_undefined: to == Model::Xyy && r.out.chromaticity_undefined,
        rgb_out_of_range: r.rgb_out_of_range,
        clipped: r.clipped,
        space,
        all,
        gamut,
        display: disp.map(|d| d.0),
        display_clipped: disp.is_some_and(|d| d.1),
        complement_display,
        locus: spectral::spectral_locus(),
        purple_line: spectral::purple_line(),
        triangles,
    };
    summarise(&mut conv, input);
    Ok(conv)
}

fn summarise(c: &mut Conversion, input: &ColourInput) {
    let to = input.to;
    let path_text = c
        .path
        .iter()
        .map(|m| m.label())
        .collect::<Vec<_>>()
        .join(" → ");
    let loses_xz = xyy_loses_xz(c);
    let s = &mut c.trace.summary;
    s.push(
        Message::new("colour.sum.result")
            .arg("path", path_text)
            .arg("model", to.label())
            .arg("value", tuple(&c.value)),
    );
    if let (Some(rgb), Some(v255)) = (c.all.rgb, c.all.rgb255)
        && rgb.iter().all(|x| (0.0..=1.0).contains(x))
    {
        s.push(
            Message::new("colour.sum.rgb255")
                .arg("rgb", tuple(&rgb))
                .arg("v255", Value::tuple(v255)),
        );
    }
    if c.hue_undefined {
        s.push(Message::new("colour.sum.hue_undefined"));
    }
    if c.chromaticity_undefined {
        s.push(Message::new("colour.sum.chromaticity_undefined"));
    }
    if c.rgb_out_of_range {
        s.push(Message::new(if c.clipped {
            "colour.sum.clipped"
        } else {
            "colour.sum.out_of_gamut"
        }));
    }
    let uses_matrix = c.legs.iter().any(|l| {
        matches!(
            (l.from, l.to),
            (Model::Rgb, Model::Xyz) | (Model::Xyz, Model::Rgb)
        )
    });
    if uses_matrix && !c.space.white_ok {
        s.push(Message::new("colour.sum.white_wrong").arg("rgb", tuple(&c.space.white_rgb)));
    }
    if loses_xz {
        s.push(Message::new("colour.sum.xyy_y_zero"));
    }
    if let Some(g) = &c.gamut {
        if g.inside_locus == Some(false) {
            s.push(Message::new("colour.sum.outside_locus"));
        }
        if uses_matrix
            || matches!(input.from, Model::Xyz | Model::Xyy)
            || matches!(to, Model::Xyz | Model::Xyy)
        {
            let neg: Vec<&str> = ["R", "G", "B"]
                .iter()
                .zip(g.cie_rgb.negative)
                .filter_map(|(n, b)| b.then_some(*n))
                .collect();
            if !neg.is_empty() {
                s.push(Message::new("colour.sum.cie_negative").arg("channels", neg.join(", ")));
            }
        }
    }
    let flags = flags(c);
    let legs_json: Vec<serde_json::Value> = c
        .legs
        .iter()
        .map(
            |l| serde_json::json!({"from": l.from, "to": l.to, "value": l.value, "steps": l.steps}),
        )
        .collect();
    c.trace.result = serde_json::json!({
        "from": input.from,
        "to": to,
        "components": to.components(),
        "value": c.value,
        "path": c.path,
        "legs": legs_json,
        "hue_undefined": c.hue_undefined,
        "chromaticity_undefined": c.chromaticity_undefined,
        "rgb_out_of_range": c.rgb_out_of_range,
        "clipped": c.clipped,
        "flags": flags,
        "matrix": {
            "name": c.space.name,
            "rgb_from_xyz": c.space.rgb_from_xyz,
            "xyz_from_rgb": c.space.xyz_from_rgb,
            "transfer": c.space.transfer,
            "white_xy": c.space.white,
            "white_rgb": c.space.white_rgb,
            "white_ok": c.space.white_ok,
        },
        "all": c.all,
        "gamut": c.gamut,
    });
}

/// A step's formula template, its named operands and its value.
type Operands<'a> = (&'a str, Vec<(&'a str, f64)>, f64);

/// The operands of a computed step, from its machine-readable data.
fn step_operands(step: &Step) -> Option<Operands<'_>> {
    let template = step.data.get("template")?.as_str()?;
    let ops = step
        .data
        .get("operands")?
        .as_array()?
        .iter()
        .map(|pair| Some((pair.get(0)?.as_str()?, pair.get(1)?.as_f64()?)))
        .collect::<Option<Vec<_>>>()?;
    let value = step.data.get("value")?.as_f64()?;
    Some((template, ops, value))
}

/// The numbers substituted into the formula of a computed step, at `decimals` places (matrix
/// entries keep at least six, small numbers four significant digits); `None` for a step that
/// is a decision or a fact. The trace's own texts use four places; a view with a decimals
/// setting prints with this instead.
pub fn substituted(step: &Step, decimals: usize) -> Option<String> {
    let (template, ops, value) = step_operands(step)?;
    Some(legs::formula(None, template, &ops, value).render(decimals))
}

/// The whole equation of a computed step, `q = formula = numbers = value`, at `decimals` places.
pub fn equation(step: &Step, decimals: usize) -> Option<String> {
    let (template, ops, value) = step_operands(step)?;
    let q = step.data.get("quantity")?.as_str()?;
    Some(legs::formula(Some(q), template, &ops, value).render(decimals))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)]
mod tests;
