//! The colour of one wavelength: its colour matching values, chromaticity and RGB.

use super::legs::{self, Tracer, tuple};
use super::{ColourError, MatrixChoice, fmt, resolve_space, spectral};
use crate::i18n::Message;
use crate::trace::{Trace, Value};

/// A traced spectral colour: wavelength → x̄ȳz̄ → xy and its CIE RGB weights.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectral {
    /// The trace.
    pub trace: Trace,
    /// `x̄, ȳ, z̄` at the wavelength.
    pub cmf: [f64; 3],
    /// Its chromaticity.
    pub xy: [f64; 2],
    /// The CIE RGB weights `(r̄, ḡ, b̄)`.
    pub cie_rgb: [f64; 3],
    /// Which weight is negative.
    pub negative: [bool; 3],
}

/// Traces the spectral colour of wavelength `nm` (380–780 nm).
pub fn spectral_colour(nm: f64) -> Result<Spectral, ColourError> {
    let Some(cmf) = spectral::cmf_at(nm) else {
        return Err(ColourError::Wavelength(fmt(nm)));
    };
    let space = resolve_space(&MatrixChoice::CieRgb)?;
    let mut t = Tracer::new(serde_json::json!({"nm": nm}));
    t.trace.algorithm = "colour-spectral".into();
    t.trace.title = "colour.spectral.title".into();
    t.block(
        format!("λ = {} nm", fmt(nm)),
        &[
            "colour.code.spectral.0",
            "colour.code.spectral.1",
            "colour.code.spectral.2",
            "colour.code.spectral.3",
        ],
    );
    let lo = nm.floor();
    t.fact(
        0,
        Message::new("colour.msg.spectral.cmf")
            .arg("nm", nm)
            .arg("lo", lo)
            .arg("hi", (lo + 1.0).min(spectral::NM_MAX)),
        "(x̄, ȳ, z̄)",
        "table",
        tuple(&cmf),
    );
    let s = t.calc(
        1,
        Message::new("colour.msg.xyy.sum"),
        "s",
        "{x̄} + {ȳ} + {z̄}",
        &[("x̄", cmf[0]), ("ȳ", cmf[1]), ("z̄", cmf[2])],
        cmf[0] + cmf[1] + cmf[2],
    );
    let x = t.calc(
        1,
        Message::new("colour.msg.xyy.x"),
        "x",
        "{x̄}/{s}",
        &[("x̄", cmf[0]), ("s", s)],
        cmf[0] / s,
    );
    let y = t.calc(
        1,
        Message::new("colour.msg.xyy.y"),
        "y",
        "{ȳ}/{s}",
        &[("ȳ", cmf[1]), ("s", s)],
        cmf[1] / s,
    );
    let mat = space.rgb_from_xyz;
    let mut w = [0.0; 3];
    for (i, q) in ["r̄", "ḡ", "b̄"].iter().enumerate() {
        let n = legs::entry_names(i);
        let args = [
            (n[0].as_str(), mat[i][0]),
            (n[1].as_str(), mat[i][1]),
            (n[2].as_str(), mat[i][2]),
            ("x̄", cmf[0]),
            ("ȳ", cmf[1]),
            ("z̄", cmf[2]),
        ];
        w[i] = t.calc(
            2,
            Message::new("colour.msg.row").arg("row", (i + 1) as i64),
            q,
            &format!(
                "{{{}}}·{{x̄}} + {{{}}}·{{ȳ}} + {{{}}}·{{z̄}}",
                n[0], n[1], n[2]
            ),
            &args,
            mat[i][0] * cmf[0] + mat[i][1] * cmf[1] + mat[i][2] * cmf[2],
        );
    }
    let negative = spectral::negative_weights(w);
    let names: Vec<&str> = ["R", "G", "B"]
        .iter()
        .zip(negative)
        .filter_map(|(n, b)| b.then_some(*n))
        .collect();
    if names.is_empty() {
        t.fact(
            3,
            Message::new("colour.msg.spectral.inside"),
            "RGB",
            "≥ 0",
            Value::Bool(true),
        );
    } else {
        t.fact(
            3,
            Message::new("colour.msg.spectral.negative").arg("channels", names.join(", ")),
            "RGB",
            "< 0",
            Value::from(names.join(", ")),
        );
    }
    t.trace.result =
        serde_json::json!({"nm": nm, "cmf": cmf, "xy": [x, y], "cie_rgb": w, "negative": negative});
    t.trace.summary.push(
        Message::new("colour.sum.spectral")
            .arg("nm", nm)
            .arg("xy", tuple(&[x, y]))
            .arg("rgb", tuple(&w)),
    );
    Ok(Spectral {
        trace: t.trace,
        cmf,
        xy: [x, y],
        cie_rgb: w,
        negative,
    })
}
