//! The hand computation as a trace: one step per equation, as on paper.

use super::lighting::{SpotEval, cos_theta, half_vector, normalise, reflect, spot};
use super::{
    Components, LightKind, MAX_LIGHTS, MAX_MAGNITUDE, Model, PhongError, PhongInput, Term,
};
use crate::i18n::Message;
use crate::trace::{Step, Table, Trace, Value};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// One light of a traced computation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LightTrace {
    /// The light's position (point and spot lights).
    pub position: Option<DVec3>,
    /// `l` before normalising.
    pub l: DVec3,
    /// `|l|`.
    pub l_len: f64,
    /// `l̂`.
    pub l_hat: DVec3,
    /// The spot's unit axis d̂₀ and its evaluation (spot lights).
    pub spot: Option<(DVec3, SpotEval)>,
    /// The factor on the diffuse and specular terms (the spot factor, else 1).
    pub factor: f64,
    /// `cos Θ = n̂·l̂`.
    pub cos_theta: f64,
    /// `r̂_l = 2(n̂·l̂)n̂ − l̂`.
    pub r_l: DVec3,
    /// The half vector (Blinn–Phong; `None` when undefined or for Phong).
    pub h: Option<DVec3>,
    /// `cos α`: `l̂·r̂_v` (Phong) or `n̂·ĥ` (Blinn–Phong); `None` when ĥ is undefined.
    pub cos_alpha: Option<f64>,
    /// `max(cos α, 0)^n` as used (0 when dropped or undefined).
    pub power: f64,
    /// True when the specular term was dropped because `n̂·l̂ ≤ 0`.
    pub specular_dropped: bool,
    /// This light's terms.
    pub terms: Components,
}

/// A traced computation: the trace and every vector a canvas draws.
#[derive(Debug, Clone, PartialEq)]
pub struct Phong {
    /// The trace.
    pub trace: Trace,
    /// P.
    pub point: DVec3,
    /// V.
    pub viewer: DVec3,
    /// `|n|`.
    pub n_len: f64,
    /// `n̂`.
    pub n_hat: DVec3,
    /// `v = V − P`.
    pub v: DVec3,
    /// `|v|`.
    pub v_len: f64,
    /// `v̂`.
    pub v_hat: DVec3,
    /// `n̂·v̂`.
    pub n_dot_v: f64,
    /// `r̂_v = 2(n̂·v̂)n̂ − v̂`.
    pub r_v: DVec3,
    /// One entry per light.
    pub lights: Vec<LightTrace>,
    /// The sum over the lights.
    pub terms: Components,
    /// `I`, unclamped.
    pub total: DVec3,
    /// `I` clamped to [0, 1].
    pub clamped: DVec3,
}

/// Pseudocode line numbers (the panel highlights the picture by them).
pub mod line {
    #![allow(missing_docs)] // each constant is the line its name says
    pub const NORMAL: usize = 0;
    pub const LIGHT: usize = 1;
    pub const SPOT: usize = 2;
    pub const VIEWER: usize = 3;
    pub const REFLECT: usize = 4;
    pub const HALF: usize = 5;
    pub const COS_THETA: usize = 6;
    pub const COS_ALPHA: usize = 7;
    pub const OTHER_FORM: usize = 8;
    pub const POWER: usize = 9;
    pub const AMBIENT: usize = 10;
    pub const DIFFUSE: usize = 11;
    pub const SPECULAR: usize = 12;
    pub const SUM: usize = 13;
    pub const CLAMP: usize = 14;
    pub const COUNT: usize = 15;
}

pub(super) fn check_vec(what: &str, v: DVec3) -> Result<(), PhongError> {
    for x in v.to_array() {
        check_num(what, x)?;
    }
    Ok(())
}

pub(super) fn check_num(what: &str, x: f64) -> Result<(), PhongError> {
    if !x.is_finite() {
        return Err(PhongError::NotFinite { what: what.into() });
    }
    if x.abs() > MAX_MAGNITUDE {
        return Err(PhongError::TooLarge {
            what: what.into(),
            value: x,
        });
    }
    Ok(())
}

pub(super) fn check_term(what: &str, t: Term) -> Result<(), PhongError> {
    for x in t.values() {
        check_num(what, x)?;
        if x < 0.0 {
            return Err(PhongError::NegativeTerm {
                what: what.into(),
                value: x,
            });
        }
    }
    Ok(())
}

pub(super) fn validate(input: &PhongInput) -> Result<(), PhongError> {
    check_vec("P", input.point)?;
    check_vec("n", input.normal)?;
    check_vec("V", input.viewer)?;
    let m = &input.material;
    check_term("k_a", m.ambient)?;
    check_term("k_d", m.diffuse)?;
    check_term("k_s", m.specular)?;
    check_num("n (shininess)", m.shininess)?;
    if m.shininess < 0.0 {
        return Err(PhongError::NegativeShininess(m.shininess));
    }
    if input.lights.is_empty() {
        return Err(PhongError::NoLight);
    }
    if input.lights.len() > MAX_LIGHTS {
        return Err(PhongError::TooManyLights(input.lights.len()));
    }
    for (i, light) in input.lights.iter().enumerate() {
        let j = i + 1;
        check_term(&format!("L_a of light {j}"), light.ambient)?;
        check_term(&format!("L_d of light {j}"), light.diffuse)?;
        check_term(&format!("L_s of light {j}"), light.specular)?;
        match light.kind {
            LightKind::Point { position } => check_vec(&format!("L of light {j}"), position)?,
            LightKind::Directional { direction } => {
                check_vec(&format!("direction of light {j}"), direction)?;
            }
            LightKind::Spot {
                position,
                direction,
                exponent,
                cutoff_deg,
            } => {
                check_vec(&format!("L of light {j}"), position)?;
                check_vec(&format!("spot direction of light {j}"), direction)?;
                check_num(&format!("spot exponent of light {j}"), exponent)?;
                check_num(&format!("spot cut-off of light {j}"), cutoff_deg)?;
                if exponent < 0.0 {
                    return Err(PhongError::NegativeSpotExponent {
                        light: j,
                        value: exponent,
                    });
                }
                if !(0.0..=90.0).contains(&cutoff_deg) {
                    return Err(PhongError::SpotCutoff {
                        light: j,
                        value: cutoff_deg,
                    });
                }
            }
        }
    }
    Ok(())
}

pub(super) fn vv(v: DVec3) -> Value {
    Value::tuple(v.to_array())
}

/// Builds the trace: the hand computation, one step per line a student writes.
pub(super) struct Sheet {
    trace: Trace,
    grey: bool,
}

impl Sheet {
    /// A colour as a number when every term is grey, else as a triple.
    fn cv(&self, c: DVec3) -> Value {
        if self.grey { Value::Num(c.x) } else { vv(c) }
    }

    /// Pushes a step and its table rows `(quantity, formula, value)`.
    fn step(
        &mut self,
        line: usize,
        light: Option<usize>,
        message: Message,
        rows: Vec<(&str, &str, Value)>,
    ) -> usize {
        let mut step = Step::new(line, message);
        for (q, _, v) in &rows {
            step = step.var(q, v.clone());
        }
        if let Some(j) = light {
            step.data.insert("light".into(), serde_json::json!(j));
        }
        let first_row = self.trace.table.rows.len();
        if !rows.is_empty() {
            step = step.row(first_row);
        }
        let s = self.trace.push(step);
        for (q, f, v) in rows {
            self.trace.table.push(
                Some(s),
                vec![
                    light.map_or(Value::None, Value::from),
                    Value::from(q),
                    Value::from(f),
                    v,
                ],
            );
        }
        s
    }
}

/// The geometry of one light at P.
pub(super) struct Geo {
    position: Option<DVec3>,
    l: DVec3,
    l_len: f64,
    l_hat: DVec3,
    spot: Option<(DVec3, SpotEval)>,
}

/// Computes the lighting at P and traces every step of the hand computation.
pub fn phong(input: &PhongInput) -> Result<Phong, PhongError> {
    validate(input)?;
    let p = input.point;
    let settings = input.settings();
    let mat = &input.material;
    let grey = [mat.ambient, mat.diffuse, mat.specular]
        .into_iter()
        .chain(
            input
                .lights
                .iter()
                .flat_map(|l| [l.ambient, l.diffuse, l.specular]),
        )
        .all(Term::is_grey);

    let table = Table::new(
        "trace",
        "phong.table",
        &[
            ("light", "phong.col.light"),
            ("quantity", "phong.col.quantity"),
            ("formula", "phong.col.formula"),
            ("value", "phong.col.value"),
        ],
    );
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut trace = Trace::new("phong", "phong.title", input_json, table);
    trace.pseudocode = (0..line::COUNT)
        .map(|i| format!("phong.code.{i}"))
        .collect();
    let mut sheet = Sheet { trace, grey };

    // n̂.
    let (n_len, n_hat) = normalise(input.normal).ok_or(PhongError::ZeroNormal)?;
    sheet.step(
        line::NORMAL,
        None,
        Message::new("phong.msg.normal")
            .arg("n", vv(input.normal))
            .arg("sq", n_len * n_len)
            .arg("len", n_len)
            .arg("n_hat", vv(n_hat)),
        vec![
            ("|n|", "√(n·n)", Value::from(n_len)),
            ("n̂", "n / |n|", vv(n_hat)),
        ],
    );

    // l̂ of each light, with its spot factor.
    let mut geos = Vec::with_capacity(input.lights.len());
    for (i, light) in input.lights.iter().enumerate() {
        let j = i + 1;
        let (position, l, key, formula) = match light.kind {
            LightKind::Point { position } => (
                Some(position),
                position - p,
                "phong.msg.light_point",
                "(L − P) / |L − P|",
            ),
            LightKind::Spot { position, .. } => (
                Some(position),
                position - p,
                "phong.msg.light_spot",
                "(L − P) / |L − P|",
            ),
            LightKind::Directional { direction } => {
                (None, direction, "phong.msg.light_dir", "l / |l|")
            }
        };
        let (l_len, l_hat) = normalise(l).ok_or(match light.kind {
            LightKind::Directional { .. } => PhongError::ZeroLightDirection { light: j },
            _ => PhongError::LightAtPoint { light: j },
        })?;
        let mut msg = Message::new(key)
            .arg("j", j)
            .arg("p", vv(p))
            .arg("l", vv(l))
            .arg("sq", l_len * l_len)
            .arg("len", l_len)
            .arg("l_hat", vv(l_hat));
        if let Some(pos) = position {
            msg = msg.arg("pos", vv(pos));
        }
        sheet.step(
            line::LIGHT,
            Some(j),
            msg,
            vec![
                ("l", "L − P", vv(l)),
                ("|l|", "√(l·l)", Value::from(l_len)),
                ("l̂", formula, vv(l_hat)),
            ],
        );
        let spot_eval = if let LightKind::Spot {
            direction,
            exponent,
            cutoff_deg,
            ..
        } = light.kind
        {
            let (d0_len, d0_hat) =
                normalise(direction).ok_or(PhongError::ZeroSpotDirection { light: j })?;
            let d_hat = -l_hat;
            let s = spot(d0_hat, d_hat, exponent, cutoff_deg);
            let key = if s.inside {
                "phong.msg.spot_inside"
            } else {
                "phong.msg.spot_outside"
            };
            sheet.step(
                line::SPOT,
                Some(j),
                Message::new(key)
                    .arg("j", j)
                    .arg("d_hat", vv(d_hat))
                    .arg("d0", vv(direction))
                    .arg("d0_len", d0_len)
                    .arg("d0_hat", vv(d0_hat))
                    .arg("cos", s.cos)
                    .arg("angle", s.angle_deg)
                    .arg("cutoff", cutoff_deg)
                    .arg("e", exponent)
                    .arg("f", s.factor),
                vec![
                    ("d̂", "−l̂", vv(d_hat)),
                    ("d̂₀", "d₀ / |d₀|", vv(d0_hat)),
                    ("d̂₀·d̂", "d̂₀·d̂", Value::from(s.cos)),
                    ("∠(d̂₀, d̂)", "acos(d̂₀·d̂)", Value::from(s.angle_deg)),
                    (
                        "f",
                        if s.inside { "(d̂₀·d̂)^e" } else { "0" },
                        Value::from(s.factor),
                    ),
                ],
            );
            Some((d0_hat, s))
        } else {
            None
        };
        geos.push(Geo {
            position,
            l,
            l_len,
            l_hat,
            spot: spot_eval,
        });
    }

    // v̂.
    let v = input.viewer - p;
    let (v_len, v_hat) = normalise(v).ok_or(PhongError::ViewerAtPoint)?;
    sheet.step(
        line::VIEWER,
        None,
        Message::new("phong.msg.viewer")
            .arg("pos", vv(input.viewer))
            .arg("p", vv(p))
            .arg("v", vv(v))
            .arg("sq", v_len * v_len)
            .arg("len", v_len)
            .arg("v_hat", vv(v_hat)),
        vec![
            ("v", "V − P", vv(v)),
            ("|v|", "√(v·v)", Value::from(v_len)),
            ("v̂", "(V − P) / |V − P|", vv(v_hat)),
        ],
    );

    // r̂_v (Phong only needs it, but the canvas draws it for both).
    let n_dot_v = n_hat.dot(v_hat);
    let r_v = reflect(v_hat, n_hat);
    if settings.model == Model::Phong {
        sheet.step(
            line::REFLECT,
            None,
            Message::new("phong.msg.reflect")
                .arg("ndotv", n_dot_v)
                .arg("n_hat", vv(n_hat))
                .arg("v_hat", vv(v_hat))
                .arg("r", vv(r_v)),
            vec![
                ("n̂·v̂", "n̂·v̂", Value::from(n_dot_v)),
                ("r̂_v", "2(n̂·v̂)n̂ − v̂", vv(r_v)),
            ],
        );
    }

    let mut lights = Vec::with_capacity(geos.len());
    let mut sum = Components::default();
    for (i, (geo, light)) in geos.into_iter().zip(&input.lights).enumerate() {
        let j = i + 1;
        let l_hat = geo.l_hat;
        let factor = geo.spot.map_or(1.0, |(_, s)| s.factor);

        let h = if settings.model == Model::BlinnPhong {
            if let Some((len, h)) = half_vector(l_hat, v_hat) {
                sheet.step(
                    line::HALF,
                    Some(j),
                    Message::new("phong.msg.half")
                        .arg("j", j)
                        .arg("sum", vv(l_hat + v_hat))
                        .arg("len", len)
                        .arg("h", vv(h)),
                    vec![
                        ("l̂ + v̂", "l̂ + v̂", vv(l_hat + v_hat)),
                        ("ĥ", "(l̂ + v̂) / |l̂ + v̂|", vv(h)),
                    ],
                );
                Some(h)
            } else {
                sheet.step(
                    line::HALF,
                    Some(j),
                    Message::new("phong.msg.half_undefined").arg("j", j),
                    vec![("ĥ", "(l̂ + v̂) / |l̂ + v̂|", Value::None)],
                );
                None
            }
        } else {
            None
        };

        // cos Θ.
        let cos_t = cos_theta(n_hat, l_hat);
        let max_t = cos_t.max(0.0);
        sheet.step(
            line::COS_THETA,
            Some(j),
            Message::new(if cos_t > 0.0 {
                "phong.msg.cos_theta"
            } else {
                "phong.msg.cos_theta_back"
            })
            .arg("j", j)
            .arg("n_hat", vv(n_hat))
            .arg("l_hat", vv(l_hat))
            .arg("cos", cos_t)
            .arg("max", max_t),
            vec![
                ("cos Θ", "n̂·l̂", Value::from(cos_t)),
                ("max(cos Θ, 0)", "max(n̂·l̂, 0)", Value::from(max_t)),
            ],
        );

        // cos α, both forms for Phong.
        let r_l = reflect(l_hat, n_hat);
        let cos_a = match settings.model {
            Model::Phong => {
                let c = l_hat.dot(r_v);
                sheet.step(
                    line::COS_ALPHA,
                    Some(j),
                    Message::new("phong.msg.cos_alpha")
                        .arg("j", j)
                        .arg("l_hat", vv(l_hat))
                        .arg("r", vv(r_v))
                        .arg("cos", c),
                    vec![("cos α", "l̂·r̂_v", Value::from(c))],
                );
                let c2 = r_l.dot(v_hat);
                sheet.step(
                    line::OTHER_FORM,
                    Some(j),
                    Message::new("phong.msg.other_form")
                        .arg("j", j)
                        .arg("ndotl", n_hat.dot(l_hat))
                        .arg("n_hat", vv(n_hat))
                        .arg("l_hat", vv(l_hat))
                        .arg("v_hat", vv(v_hat))
                        .arg("r_l", vv(r_l))
                        .arg("cos2", c2)
                        .arg("cos", c),
                    vec![
                        ("r̂_l", "2(n̂·l̂)n̂ − l̂", vv(r_l)),
                        ("r̂_l·v̂", "r̂_l·v̂ = l̂·r̂_v", Value::from(c2)),
                    ],
                );
                Some(c)
            }
            Model::BlinnPhong => h.map(|h| {
                let c = n_hat.dot(h);
                sheet.step(
                    line::COS_ALPHA,
                    Some(j),
                    Message::new("phong.msg.cos_alpha_blinn")
                        .arg("j", j)
                        .arg("n_hat", vv(n_hat))
                        .arg("h", vv(h))
                        .arg("cos", c),
                    vec![("cos α", "n̂·ĥ", Value::from(c))],
                );
                c
            }),
        };

        // The power, or the dropped term.
        let n_exp = mat.shininess;
        let would_be = cos_a.map_or(0.0, |c| c.max(0.0).powf(n_exp));
        let dropped = settings.drop_specular_when_unlit && cos_t <= 0.0;
        let power = if dropped { 0.0 } else { would_be };
        if let Some(c) = cos_a {
            let (key, formula) = if dropped {
                ("phong.msg.power_dropped", "0  (n̂·l̂ ≤ 0)")
            } else {
                ("phong.msg.power", "max(cos α, 0)^n")
            };
            sheet.step(
                line::POWER,
                Some(j),
                Message::new(key)
                    .arg("j", j)
                    .arg("cos", c)
                    .arg("max", c.max(0.0))
                    .arg("n", n_exp)
                    .arg("ndotl", cos_t)
                    .arg("power", would_be),
                vec![
                    ("max(cos α, 0)", "max(cos α, 0)", Value::from(c.max(0.0))),
                    ("max(cos α, 0)^n", formula, Value::from(power)),
                ],
            );
        }

        // The three products.
        let ka = mat.ambient.rgb();
        let la = light.ambient.rgb();
        if settings.spot_scales_ambient && geo.spot.is_some() {
            // The course's convention: the spot factor scales the whole light.
            let kala = ka * la;
            let ia = factor * kala;
            sheet.step(
                line::AMBIENT,
                Some(j),
                Message::new("phong.msg.ambient_spot")
                    .arg("j", j)
                    .arg("f", factor)
                    .arg("ka", sheet.cv(ka))
                    .arg("la", sheet.cv(la))
                    .arg("kala", sheet.cv(kala))
                    .arg("ia", sheet.cv(ia)),
                vec![("I_a", "f · k_a * L_a", sheet.cv(ia))],
            );
        } else {
            let ia = ka * la;
            sheet.step(
                line::AMBIENT,
                Some(j),
                Message::new("phong.msg.ambient")
                    .arg("j", j)
                    .arg("ka", sheet.cv(ka))
                    .arg("la", sheet.cv(la))
                    .arg("ia", sheet.cv(ia)),
                vec![("I_a", "k_a * L_a", sheet.cv(ia))],
            );
        }
        let ia = if settings.spot_scales_ambient {
            factor * (ka * la)
        } else {
            ka * la
        };
        let kd = mat.diffuse.rgb();
        let ld = light.diffuse.rgb();
        let kdld = kd * ld;
        let id = factor * max_t * kdld;
        let spot_light = geo.spot.is_some();
        sheet.step(
            line::DIFFUSE,
            Some(j),
            Message::new(if spot_light {
                "phong.msg.diffuse_spot"
            } else {
                "phong.msg.diffuse"
            })
            .arg("j", j)
            .arg("f", factor)
            .arg("max", max_t)
            .arg("kd", sheet.cv(kd))
            .arg("ld", sheet.cv(ld))
            .arg("kdld", sheet.cv(kdld))
            .arg("id", sheet.cv(id)),
            vec![
                ("k_d * L_d", "k_d * L_d", sheet.cv(kdld)),
                (
                    "I_d",
                    if spot_light {
                        "f · max(cos Θ, 0) · k_d * L_d"
                    } else {
                        "max(cos Θ, 0) · k_d * L_d"
                    },
                    sheet.cv(id),
                ),
            ],
        );
        let ks = mat.specular.rgb();
        let ls = light.specular.rgb();
        let ksls = ks * ls;
        let is = factor * power * ksls;
        sheet.step(
            line::SPECULAR,
            Some(j),
            Message::new(if spot_light {
                "phong.msg.specular_spot"
            } else {
                "phong.msg.specular"
            })
            .arg("j", j)
            .arg("f", factor)
            .arg("power", power)
            .arg("ks", sheet.cv(ks))
            .arg("ls", sheet.cv(ls))
            .arg("ksls", sheet.cv(ksls))
            .arg("is", sheet.cv(is)),
            vec![
                ("k_s * L_s", "k_s * L_s", sheet.cv(ksls)),
                (
                    "I_s",
                    if spot_light {
                        "f · max(cos α, 0)^n · k_s * L_s"
                    } else {
                        "max(cos α, 0)^n · k_s * L_s"
                    },
                    sheet.cv(is),
                ),
            ],
        );
        let terms = Components {
            ambient: ia,
            diffuse: id,
            specular: is,
        };
        sum = sum + terms;
        lights.push(LightTrace {
            position: geo.position,
            l: geo.l,
            l_len: geo.l_len,
            l_hat,
            spot: geo.spot,
            factor,
            cos_theta: cos_t,
            r_l,
            h,
            cos_alpha: cos_a,
            power,
            specular_dropped: dropped && cos_a.is_some(),
            terms,
        });
    }

    // The sum and the clamp.
    let total = sum.total();
    let clamped = sum.clamped();
    let several = input.lights.len() > 1;
    sheet.step(
        line::SUM,
        None,
        Message::new(if several {
            "phong.msg.sum_lights"
        } else {
            "phong.msg.sum"
        })
        .arg("count", input.lights.len())
        .arg("ia", sheet.cv(sum.ambient))
        .arg("id", sheet.cv(sum.diffuse))
        .arg("is", sheet.cv(sum.specular))
        .arg("total", sheet.cv(total)),
        vec![(
            "I",
            if several {
                "Σ (I_a + I_d + I_s)"
            } else {
                "I_a + I_d + I_s"
            },
            sheet.cv(total),
        )],
    );
    let changed = total != clamped;
    sheet.step(
        line::CLAMP,
        None,
        Message::new(if changed {
            "phong.msg.clamp"
        } else {
            "phong.msg.clamp_none"
        })
        .arg("total", sheet.cv(total))
        .arg("clamped", sheet.cv(clamped)),
        vec![("I'", "clamp(I, 0, 1)", sheet.cv(clamped))],
    );

    // Summary and notices.
    let mut trace = sheet.trace;
    trace.summary.push(
        Message::new("phong.sum.total")
            .arg("total", if grey { Value::Num(total.x) } else { vv(total) })
            .arg(
                "clamped",
                if grey {
                    Value::Num(clamped.x)
                } else {
                    vv(clamped)
                },
            ),
    );
    if settings.model == Model::BlinnPhong {
        trace.summary.push(Message::new("phong.sum.blinn"));
    }
    if n_dot_v < 0.0 {
        trace
            .summary
            .push(Message::new("phong.sum.viewer_behind").arg("ndotv", n_dot_v));
    }
    for (i, lt) in lights.iter().enumerate() {
        let j = i + 1;
        if lt.specular_dropped {
            trace
                .summary
                .push(Message::new("phong.sum.dropped").arg("j", j));
        } else if lt.cos_theta <= 0.0 && lt.power > 0.0 {
            trace
                .summary
                .push(Message::new("phong.sum.kept_back").arg("j", j));
        }
        if lt.spot.is_some_and(|(_, s)| !s.inside) {
            trace
                .summary
                .push(Message::new("phong.sum.spot_outside").arg("j", j));
        }
        if lt.h.is_none() && settings.model == Model::BlinnPhong {
            trace
                .summary
                .push(Message::new("phong.sum.half_undefined").arg("j", j));
        }
    }
    if mat.shininess == 0.0 {
        trace.summary.push(Message::new("phong.sum.zero_exponent"));
    }
    if changed {
        trace.summary.push(Message::new("phong.sum.clamped"));
    }
    let arr = |v: DVec3| v.to_array();
    trace.result = serde_json::json!({
        "ambient": arr(sum.ambient),
        "diffuse": arr(sum.diffuse),
        "specular": arr(sum.specular),
        "total": arr(total),
        "clamped": arr(clamped),
        "n": arr(n_hat),
        "l": arr(lights.first().map_or(DVec3::ZERO, |l| l.l_hat)),
        "v": arr(v_hat),
        "r": arr(r_v),
        "model": settings.model,
        "lights": lights.iter().map(|lt| serde_json::json!({
            "l": arr(lt.l_hat),
            "r_l": arr(lt.r_l),
            "h": lt.h.map(arr),
            "cos_theta": lt.cos_theta,
            "cos_alpha": lt.cos_alpha,
            "power": lt.power,
            "spot_factor": lt.spot.map(|(_, s)| s.factor),
            "specular_dropped": lt.specular_dropped,
            "ambient": arr(lt.terms.ambient),
            "diffuse": arr(lt.terms.diffuse),
            "specular": arr(lt.terms.specular),
        })).collect::<Vec<_>>(),
    });
    Ok(Phong {
        trace,
        point: p,
        viewer: input.viewer,
        n_len,
        n_hat,
        v,
        v_len,
        v_hat,
        n_dot_v,
        r_v,
        lights,
        terms: sum,
        total,
        clamped,
    })
}
