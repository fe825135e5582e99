//! Alpha blending `dst ← k_src·src + k_dst·dst`, per channel R, G, B, A, with the factors of
//! `glBlendFunc`. Every factor is an RGBA quadruple (OpenGL's table): `SRC_COLOR` is
//! `(R_s, G_s, B_s, A_s)`, `SRC_ALPHA` is `(A_s, A_s, A_s, A_s)`, and so on; the result is
//! clamped to [0, 1]. The numbers are exact fractions (the course's colours are decimals such
//! as 0.5 and 0.25), so a hand computation and the trace agree to the last digit.

use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// A blend factor of `glBlendFunc`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "SCREAMING_SNAKE_CASE")]
pub enum Factor {
    /// `(0, 0, 0, 0)`.
    Zero,
    /// `(1, 1, 1, 1)`.
    One,
    /// `(R_s, G_s, B_s, A_s)`.
    SrcColor,
    /// `(1, 1, 1, 1) − (R_s, G_s, B_s, A_s)`.
    OneMinusSrcColor,
    /// `(R_d, G_d, B_d, A_d)`.
    DstColor,
    /// `(1, 1, 1, 1) − (R_d, G_d, B_d, A_d)`.
    OneMinusDstColor,
    /// `(A_s, A_s, A_s, A_s)`.
    SrcAlpha,
    /// `(1, 1, 1, 1) − (A_s, A_s, A_s, A_s)`.
    OneMinusSrcAlpha,
    /// `(A_d, A_d, A_d, A_d)`.
    DstAlpha,
    /// `(1, 1, 1, 1) − (A_d, A_d, A_d, A_d)`.
    OneMinusDstAlpha,
}

impl Factor {
    /// Every factor, in OpenGL's order.
    pub const ALL: [Factor; 10] = [
        Factor::Zero,
        Factor::One,
        Factor::SrcColor,
        Factor::OneMinusSrcColor,
        Factor::DstColor,
        Factor::OneMinusDstColor,
        Factor::SrcAlpha,
        Factor::OneMinusSrcAlpha,
        Factor::DstAlpha,
        Factor::OneMinusDstAlpha,
    ];

    /// The OpenGL name without `GL_`: `ONE_MINUS_SRC_ALPHA`.
    pub fn name(self) -> &'static str {
        match self {
            Factor::Zero => "ZERO",
            Factor::One => "ONE",
            Factor::SrcColor => "SRC_COLOR",
            Factor::OneMinusSrcColor => "ONE_MINUS_SRC_COLOR",
            Factor::DstColor => "DST_COLOR",
            Factor::OneMinusDstColor => "ONE_MINUS_DST_COLOR",
            Factor::SrcAlpha => "SRC_ALPHA",
            Factor::OneMinusSrcAlpha => "ONE_MINUS_SRC_ALPHA",
            Factor::DstAlpha => "DST_ALPHA",
            Factor::OneMinusDstAlpha => "ONE_MINUS_DST_ALPHA",
        }
    }

    /// The factor of a name: any case, `-` or `_`, with or without `GL_`
    /// (`one-minus-src-alpha`, `GL_ONE_MINUS_SRC_ALPHA`).
    pub fn parse(text: &str) -> Option<Factor> {
        let t = text.trim().to_ascii_uppercase().replace('-', "_");
        let t = t.strip_prefix("GL_").unwrap_or(&t);
        Factor::ALL.into_iter().find(|f| f.name() == t)
    }

    /// The factor as a formula for channel `i` (0–3): `1 − A_s`.
    pub fn formula(self, i: usize) -> String {
        const CH: [&str; 4] = ["R", "G", "B", "A"];
        let ch = CH.get(i).copied().unwrap_or("A");
        match self {
            Factor::Zero => "0".into(),
            Factor::One => "1".into(),
            Factor::SrcColor => format!("{ch}_s"),
            Factor::OneMinusSrcColor => format!("1 − {ch}_s"),
            Factor::DstColor => format!("{ch}_d"),
            Factor::OneMinusDstColor => format!("1 − {ch}_d"),
            Factor::SrcAlpha => "A_s".into(),
            Factor::OneMinusSrcAlpha => "1 − A_s".into(),
            Factor::DstAlpha => "A_d".into(),
            Factor::OneMinusDstAlpha => "1 − A_d".into(),
        }
    }

    /// The factor's value for channel `i` of `src` and `dst` (OpenGL's quadruple).
    pub fn value(self, i: usize, src: &[Rational; 4], dst: &[Rational; 4]) -> Rational {
        let one_minus = |x: &Rational| Rational::ONE.checked_sub(x).unwrap_or(Rational::ZERO);
        match self {
            Factor::Zero => Rational::ZERO,
            Factor::One => Rational::ONE,
            Factor::SrcColor => src[i].clone(),
            Factor::OneMinusSrcColor => one_minus(&src[i]),
            Factor::DstColor => dst[i].clone(),
            Factor::OneMinusDstColor => one_minus(&dst[i]),
            Factor::SrcAlpha => src[3].clone(),
            Factor::OneMinusSrcAlpha => one_minus(&src[3]),
            Factor::DstAlpha => dst[3].clone(),
            Factor::OneMinusDstAlpha => one_minus(&dst[3]),
        }
    }
}

/// Two colours and the factors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct BlendInput {
    /// The incoming fragment (R, G, B, A in [0, 1]).
    pub src: [Rational; 4],
    /// The colour in the framebuffer.
    pub dst: [Rational; 4],
    /// The factor of the source.
    pub sfactor: Factor,
    /// The factor of the destination.
    pub dfactor: Factor,
}

impl Default for BlendInput {
    fn default() -> Self {
        let q = |n: i128, d: i128| Rational::new(n, d).unwrap_or(Rational::ZERO);
        Self {
            src: [q(1, 1), q(1, 2), q(0, 1), q(3, 4)],
            dst: [q(0, 1), q(1, 4), q(1, 1), q(1, 1)],
            sfactor: Factor::SrcAlpha,
            dfactor: Factor::OneMinusSrcAlpha,
        }
    }
}

/// Why two colours cannot be blended.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BlendError {
    /// A component outside [0, 1].
    #[error("the {which} component {channel} = {value} lies outside [0, 1]")]
    Component {
        /// `src` or `dst`.
        which: &'static str,
        /// R, G, B or A.
        channel: &'static str,
        /// The value given.
        value: String,
    },
}

impl crate::Explain for BlendError {
    fn message(&self) -> Message {
        match self {
            BlendError::Component {
                which,
                channel,
                value,
            } => Message::new("blend.err.component")
                .arg("which", *which)
                .arg("channel", *channel)
                .arg("value", value.as_str()),
        }
    }
}

/// One channel's computation.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelBlend {
    /// `k_src`.
    pub k_src: Rational,
    /// `k_dst`.
    pub k_dst: Rational,
    /// `k_src·src`.
    pub src_term: Rational,
    /// `k_dst·dst`.
    pub dst_term: Rational,
    /// The sum before clamping.
    pub sum: Rational,
    /// The sum clamped to [0, 1].
    pub value: Rational,
}

/// A traced blend.
#[derive(Debug, Clone, PartialEq)]
pub struct Blended {
    /// The trace.
    pub trace: Trace,
    /// R, G, B, A.
    pub channels: Vec<ChannelBlend>,
}

impl Blended {
    /// The blended colour.
    pub fn color(&self) -> [Rational; 4] {
        std::array::from_fn(|i| {
            self.channels
                .get(i)
                .map_or(Rational::ZERO, |c| c.value.clone())
        })
    }
}

const CHANNELS: [&str; 4] = ["R", "G", "B", "A"];

/// Blends `src` over `dst` and traces every channel.
pub fn blend(input: &BlendInput) -> Result<Blended, BlendError> {
    for (which, colour) in [("src", &input.src), ("dst", &input.dst)] {
        for (i, x) in colour.iter().enumerate() {
            if x.signum() < 0 || *x > Rational::ONE {
                return Err(BlendError::Component {
                    which,
                    channel: CHANNELS[i],
                    value: x.to_string(),
                });
            }
        }
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "blend.table",
        &[
            ("channel", "blend.col.channel"),
            ("k_src", "k_src"),
            ("k_dst", "k_dst"),
            ("src_term", "k_src·src"),
            ("dst_term", "k_dst·dst"),
            ("sum", "blend.col.sum"),
            ("result", "blend.col.result"),
        ],
    );
    let mut trace = Trace::new("blend", "blend.title", input_json, table);
    trace.pseudocode = (0..4).map(|i| format!("blend.code.{i}")).collect();
    let (src, dst) = (&input.src, &input.dst);
    let mut channels = Vec::new();
    let v = |r: &Rational| Value::exact(r.clone());
    for i in 0..4 {
        let k_src = input.sfactor.value(i, src, dst);
        let k_dst = input.dfactor.value(i, src, dst);
        let mul = |a: &Rational, b: &Rational| a.checked_mul(b).unwrap_or(Rational::ZERO);
        let src_term = mul(&k_src, &src[i]);
        let dst_term = mul(&k_dst, &dst[i]);
        let sum = src_term.checked_add(&dst_term).unwrap_or(Rational::ZERO);
        let value = if sum > Rational::ONE {
            Rational::ONE
        } else {
            sum.clone()
        };
        let clamped = sum > Rational::ONE;
        let row = trace.table.rows.len();
        let s = trace.push(
            Step::new(
                if clamped { 3 } else { 2 },
                Message::new(if clamped {
                    "blend.msg.channel_clamped"
                } else {
                    "blend.msg.channel"
                })
                .arg("ch", CHANNELS[i])
                .arg("ks_formula", input.sfactor.formula(i))
                .arg("kd_formula", input.dfactor.formula(i))
                .arg("ks", v(&k_src))
                .arg("kd", v(&k_dst))
                .arg("s", v(&src[i]))
                .arg("d", v(&dst[i]))
                .arg("sum", v(&sum))
                .arg("value", v(&value)),
            )
            .var("k_src", v(&k_src))
            .var("k_dst", v(&k_dst))
            .var(CHANNELS[i], v(&value))
            .row(row),
        );
        trace.table.push(
            Some(s),
            vec![
                Value::from(CHANNELS[i]),
                v(&k_src),
                v(&k_dst),
                v(&src_term),
                v(&dst_term),
                v(&sum),
                v(&value),
            ],
        );
        channels.push(ChannelBlend {
            k_src,
            k_dst,
            src_term,
            dst_term,
            sum,
            value,
        });
    }
    let out = Blended { trace, channels };
    let colour = out.color();
    let mut trace = out.trace;
    trace.steps.insert(
        0,
        Step::new(
            0,
            Message::new("blend.msg.factors")
                .arg("sfactor", input.sfactor.name())
                .arg("dfactor", input.dfactor.name()),
        ),
    );
    // The steps moved by one: their rows' step links too.
    for row in &mut trace.table.rows {
        row.step = row.step.map(|s| s + 1);
    }
    trace
        .summary
        .push(Message::new("blend.sum").arg("color", Value::List(colour.iter().map(v).collect())));
    trace.result = serde_json::json!({
        "color": colour.iter().map(Rational::to_f64).collect::<Vec<_>>(),
        "color_exact": colour.iter().map(ToString::to_string).collect::<Vec<_>>(),
        "unclamped": out.channels.iter().map(|c| c.sum.to_f64()).collect::<Vec<_>>(),
    });
    Ok(Blended {
        trace,
        channels: out.channels,
    })
}

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, BlendInput)> {
    let q = |n: i128, d: i128| Rational::new(n, d).unwrap_or(Rational::ZERO);
    let base = BlendInput::default();
    vec![
        ("blend.preset.over", base.clone()),
        (
            "blend.preset.additive",
            BlendInput {
                src: [q(3, 4), q(1, 2), q(1, 4), q(1, 1)],
                dst: [q(1, 2), q(1, 2), q(1, 2), q(1, 1)],
                sfactor: Factor::One,
                dfactor: Factor::One,
            },
        ),
        (
            "blend.preset.multiply",
            BlendInput {
                src: [q(1, 2), q(1, 1), q(1, 4), q(1, 1)],
                dst: [q(4, 5), q(1, 2), q(1, 1), q(1, 1)],
                sfactor: Factor::DstColor,
                dfactor: Factor::Zero,
            },
        ),
        (
            "blend.preset.replace",
            BlendInput {
                sfactor: Factor::One,
                dfactor: Factor::Zero,
                ..base
            },
        ),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e("blend.title", "Alpha blending", "Alpha-Blending"),
    e(
        "blend.table",
        "Blend equation per channel",
        "Blending-Gleichung je Kanal",
    ),
    e("blend.col.channel", "channel", "Kanal"),
    e("blend.col.sum", "sum", "Summe"),
    e("blend.col.result", "result", "Ergebnis"),
    e(
        "blend.err.component",
        "the {which} component {channel} = {value} lies outside [0, 1]",
        "die Komponente {channel} von {which} = {value} liegt außerhalb von [0, 1]",
    ),
    e(
        "blend.code.0",
        "k_src, k_dst ← the factors' quadruples (glBlendFunc(sfactor, dfactor))",
        "k_src, k_dst ← die Quadrupel der Faktoren (glBlendFunc(sfactor, dfactor))",
    ),
    e(
        "blend.code.1",
        "for each channel c of R, G, B, A:",
        "für jeden Kanal c von R, G, B, A:",
    ),
    e(
        "blend.code.2",
        "  c_dst ← k_src·c_src + k_dst·c_dst",
        "  c_dst ← k_src·c_src + k_dst·c_dst",
    ),
    e(
        "blend.code.3",
        "  clamp to [0, 1]",
        "  auf [0, 1] begrenzen",
    ),
    e(
        "blend.msg.factors",
        "The source factor is {sfactor}, the destination factor {dfactor}; each is a quadruple, one value per channel.",
        "Der Quellfaktor ist {sfactor}, der Zielfaktor {dfactor}; jeder ist ein Quadrupel, ein Wert je Kanal.",
    ),
    e(
        "blend.msg.channel",
        "{ch}: k_src = {ks_formula} = {ks}, k_dst = {kd_formula} = {kd}; {ks}·{s} + {kd}·{d} = {sum}.",
        "{ch}: k_src = {ks_formula} = {ks}, k_dst = {kd_formula} = {kd}; {ks}·{s} + {kd}·{d} = {sum}.",
    ),
    e(
        "blend.msg.channel_clamped",
        "{ch}: k_src = {ks_formula} = {ks}, k_dst = {kd_formula} = {kd}; {ks}·{s} + {kd}·{d} = {sum} > 1, clamped to {value}.",
        "{ch}: k_src = {ks_formula} = {ks}, k_dst = {kd_formula} = {kd}; {ks}·{s} + {kd}·{d} = {sum} > 1, auf {value} begrenzt.",
    ),
    e("blend.sum", "colour {color}", "Farbe {color}"),
    e(
        "blend.preset.over",
        "Transparency: SRC_ALPHA, ONE_MINUS_SRC_ALPHA",
        "Transparenz: SRC_ALPHA, ONE_MINUS_SRC_ALPHA",
    ),
    e(
        "blend.preset.additive",
        "Additive: ONE, ONE (clamped)",
        "Additiv: ONE, ONE (begrenzt)",
    ),
    e(
        "blend.preset.multiply",
        "Multiply: DST_COLOR, ZERO",
        "Multiplizieren: DST_COLOR, ZERO",
    ),
    e(
        "blend.preset.replace",
        "No blending: ONE, ZERO",
        "Kein Blending: ONE, ZERO",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn over_by_hand() {
        // src (1, 0.5, 0, 0.75) over dst (0, 0.25, 1, 1): R = 0.75, G = 0.375 + 0.0625,
        // B = 0.25, A = 0.5625 + 0.25.
        let b = blend(&BlendInput::default()).unwrap();
        let c: Vec<f64> = b.color().iter().map(Rational::to_f64).collect();
        assert_eq!(c, vec![0.75, 0.4375, 0.25, 0.8125]);
        assert_eq!(b.trace.steps.len(), 5);
        assert_eq!(b.trace.table.rows[0].step, Some(1));
        assert_eq!(
            Factor::parse("gl_one-minus-src-alpha"),
            Some(Factor::OneMinusSrcAlpha)
        );
        assert_eq!(Factor::parse("ONE_MINUS"), None);
    }
}
