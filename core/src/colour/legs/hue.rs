//! The legs RGB ↔ HLS, RGB ↔ HSV and RGB ↔ HSI, with the hue they share.

use super::{LegOut, Tracer, m, max3, min3, rgb3, snap, substitute, tuple};
use crate::trace::Value;

/// `max`, `min` of RGB as two steps on `line`.
pub(super) fn max_min(t: &mut Tracer, line: usize, v: [f64; 3]) -> (f64, f64) {
    let args = [("R", v[0]), ("G", v[1]), ("B", v[2])];
    let mx = t.calc(
        line,
        m("colour.msg.max"),
        "max",
        "max({R}, {G}, {B})",
        &args,
        max3(v),
    );
    let mn = t.calc(
        line,
        m("colour.msg.min"),
        "min",
        "min({R}, {G}, {B})",
        &args,
        min3(v),
    );
    (mx, mn)
}

/// The hue of HLS and HSV (Foley): `Δ`, the channel that is the max, `H` in sectors, `·60°`.
pub(super) fn hue(
    t: &mut Tracer,
    line_sector: usize,
    line_degrees: usize,
    v: [f64; 3],
    mx: f64,
    mn: f64,
) -> f64 {
    let [r, g, b] = v;
    let d = t.calc(
        line_sector,
        m("colour.msg.delta"),
        "Δ",
        "{max} − {min}",
        &[("max", mx), ("min", mn)],
        mx - mn,
    );
    // The first channel that is the max (Foley's order R, G, B); comparisons, not equality.
    let (channel, template, args, h6) = if r >= g && r >= b {
        (
            "R",
            "({G} − {B})/{Δ}",
            [("G", g), ("B", b), ("Δ", d)],
            (g - b) / d,
        )
    } else if g >= b {
        (
            "G",
            "2 + ({B} − {R})/{Δ}",
            [("B", b), ("R", r), ("Δ", d)],
            2.0 + (b - r) / d,
        )
    } else {
        (
            "B",
            "4 + ({R} − {G})/{Δ}",
            [("R", r), ("G", g), ("Δ", d)],
            4.0 + (r - g) / d,
        )
    };
    t.push(
        Some(line_sector),
        m("colour.msg.max_channel")
            .arg("channel", channel)
            .arg("max", mx),
        "argmax",
        "argmax(R, G, B)",
        &substitute("argmax({R}, {G}, {B})", &[("R", r), ("G", g), ("B", b)]),
        Value::from(channel),
    );
    let h6 = t.calc(
        line_sector,
        m("colour.msg.hue_sector"),
        "H′",
        template,
        &args,
        h6,
    );
    let mut h = t.calc(
        line_degrees,
        m("colour.msg.hue_degrees"),
        "H",
        "60°·{H′}",
        &[("H′", h6)],
        60.0 * h6,
    );
    if h < 0.0 {
        h = t.calc(
            line_degrees,
            m("colour.msg.hue_negative"),
            "H",
            "{H} + 360°",
            &[("H", h)],
            h + 360.0,
        );
        // H′ a rounding error below 0 gives 360 − ε, which rounds to 360 = 0°.
        if h >= 360.0 {
            h = 0.0;
        }
    }
    h
}

pub(crate) fn rgb_to_hls(t: &mut Tracer, v: &[f64]) -> LegOut {
    t.block(
        "RGB → HLS".into(),
        &[
            "colour.code.rgb_hls.0",
            "colour.code.maxmin",
            "colour.code.rgb_hls.2",
            "colour.code.rgb_hls.3",
            "colour.code.rgb_hls.4",
            "colour.code.hue.sector",
            "colour.code.hue.degrees",
        ],
    );
    let v = rgb3(v);
    let (mx, mn) = max_min(t, 1, v);
    let l = t.calc(
        2,
        m("colour.msg.hls.l"),
        "L",
        "({max} + {min})/2",
        &[("max", mx), ("min", mn)],
        f64::midpoint(mx, mn),
    );
    // max − min is exactly 0 for a grey (and only then).
    if mx - mn == 0.0 {
        t.fact(
            3,
            m("colour.msg.grey_s").arg("max", mx),
            "S",
            "max = min",
            Value::from(0.0),
        );
        t.fact(
            3,
            m("colour.msg.hue_undefined"),
            "H",
            "S = 0 ⇒ H ≔ 0",
            Value::from(0.0),
        );
        return LegOut {
            value: vec![0.0, l, 0.0],
            hue_undefined: true,
            chromaticity_undefined: false,
        };
    }
    let args = [("max", mx), ("min", mn)];
    let s = if l <= 0.5 {
        t.calc(
            4,
            m("colour.msg.hls.s_low").arg("l", l),
            "S",
            "({max} − {min})/({max} + {min})",
            &args,
            (mx - mn) / (mx + mn),
        )
    } else {
        t.calc(
            4,
            m("colour.msg.hls.s_high").arg("l", l),
            "S",
            "({max} − {min})/(2 − {max} − {min})",
            &args,
            (mx - mn) / (2.0 - mx - mn),
        )
    };
    let h = hue(t, 5, 6, v, mx, mn);
    LegOut::plain(vec![h, l, s])
}

pub(crate) fn hls_to_rgb(t: &mut Tracer, v: &[f64]) -> LegOut {
    t.block(
        "HLS → RGB".into(),
        &[
            "colour.code.hls_rgb.0",
            "colour.code.hls_rgb.1",
            "colour.code.hls_rgb.2",
            "colour.code.hls_rgb.3",
            "colour.code.hls_rgb.4",
            "colour.code.hls_rgb.5",
            "colour.code.hls_rgb.6",
            "colour.code.hls_rgb.7",
            "colour.code.hls_rgb.8",
        ],
    );
    let [h, l, s] = rgb3(v);
    if s == 0.0 {
        t.fact(
            1,
            m("colour.msg.hls.grey").arg("l", l),
            "R = G = B",
            "S = 0 ⇒ L",
            Value::from(l),
        );
        return LegOut::plain(vec![l, l, l]);
    }
    let m2 = if l <= 0.5 {
        t.calc(
            2,
            m("colour.msg.hls.m2_low").arg("l", l),
            "m2",
            "{L}·(1 + {S})",
            &[("L", l), ("S", s)],
            l * (1.0 + s),
        )
    } else {
        t.calc(
            2,
            m("colour.msg.hls.m2_high").arg("l", l),
            "m2",
            "{L} + {S} − {L}·{S}",
            &[("L", l), ("S", s)],
            l + s - l * s,
        )
    };
    let m1 = t.calc(
        2,
        m("colour.msg.hls.m1"),
        "m1",
        "2·{L} − {m2}",
        &[("L", l), ("m2", m2)],
        2.0 * l - m2,
    );
    let mut out = Vec::with_capacity(3);
    for (q, shift) in [("R", 120.0), ("G", 0.0), ("B", -120.0)] {
        let hq = format!("h_{q}");
        let mut hh = if shift > 0.0 {
            t.calc(
                3,
                m("colour.msg.hls.h_arg").arg("c", q),
                &hq,
                "{H} + 120°",
                &[("H", h)],
                h + shift,
            )
        } else if shift < 0.0 {
            t.calc(
                3,
                m("colour.msg.hls.h_arg").arg("c", q),
                &hq,
                "{H} − 120°",
                &[("H", h)],
                h + shift,
            )
        } else {
            t.calc(
                3,
                m("colour.msg.hls.h_arg").arg("c", q),
                &hq,
                "{H}",
                &[("H", h)],
                h,
            )
        };
        if hh >= 360.0 {
            hh = t.calc(
                4,
                m("colour.msg.hls.h_wrap"),
                &hq,
                &format!("{{{hq}}} − 360°"),
                &[(&hq, hh)],
                hh - 360.0,
            );
        } else if hh < 0.0 {
            hh = t.calc(
                4,
                m("colour.msg.hls.h_wrap"),
                &hq,
                &format!("{{{hq}}} + 360°"),
                &[(&hq, hh)],
                hh + 360.0,
            );
        }
        let args = [("m1", m1), ("m2", m2), (hq.as_str(), hh)];
        let c = if hh < 60.0 {
            let tpl = format!("{{m1}} + ({{m2}} − {{m1}})·{{{hq}}}/60°");
            t.calc(
                5,
                m("colour.msg.hls.rise").arg("h", hh),
                q,
                &tpl,
                &args,
                m1 + (m2 - m1) * hh / 60.0,
            )
        } else if hh < 180.0 {
            t.calc(
                6,
                m("colour.msg.hls.top").arg("h", hh),
                q,
                "{m2}",
                &args,
                m2,
            )
        } else if hh < 240.0 {
            let tpl = format!("{{m1}} + ({{m2}} − {{m1}})·(240° − {{{hq}}})/60°");
            t.calc(
                7,
                m("colour.msg.hls.fall").arg("h", hh),
                q,
                &tpl,
                &args,
                m1 + (m2 - m1) * (240.0 - hh) / 60.0,
            )
        } else {
            t.calc(
                8,
                m("colour.msg.hls.bottom").arg("h", hh),
                q,
                "{m1}",
                &args,
                m1,
            )
        };
        out.push(snap(c));
    }
    LegOut::plain(out)
}

pub(crate) fn rgb_to_hsv(t: &mut Tracer, v: &[f64]) -> LegOut {
    t.block(
        "RGB → HSV".into(),
        &[
            "colour.code.rgb_hsv.0",
            "colour.code.maxmin",
            "colour.code.rgb_hsv.2",
            "colour.code.rgb_hsv.3",
            "colour.code.rgb_hsv.4",
            "colour.code.hue.sector",
            "colour.code.hue.degrees",
        ],
    );
    let v = rgb3(v);
    let (mx, mn) = max_min(t, 1, v);
    let val = t.calc(2, m("colour.msg.hsv.v"), "V", "{max}", &[("max", mx)], mx);
    let s = if mx == 0.0 {
        t.fact(
            3,
            m("colour.msg.hsv.black"),
            "S",
            "max = 0",
            Value::from(0.0),
        );
        0.0
    } else {
        t.calc(
            3,
            m("colour.msg.hsv.s"),
            "S",
            "({max} − {min})/{max}",
            &[("max", mx), ("min", mn)],
            (mx - mn) / mx,
        )
    };
    if s == 0.0 {
        t.fact(
            4,
            m("colour.msg.hue_undefined"),
            "H",
            "S = 0 ⇒ H ≔ 0",
            Value::from(0.0),
        );
        return LegOut {
            value: vec![0.0, 0.0, val],
            hue_undefined: true,
            chromaticity_undefined: false,
        };
    }
    let h = hue(t, 5, 6, v, mx, mn);
    LegOut::plain(vec![h, s, val])
}

pub(crate) fn hsv_to_rgb(t: &mut Tracer, v: &[f64]) -> LegOut {
    t.block(
        "HSV → RGB".into(),
        &[
            "colour.code.hsv_rgb.0",
            "colour.code.hsv_rgb.1",
            "colour.code.hsv_rgb.2",
            "colour.code.hsv_rgb.3",
            "colour.code.hsv_rgb.4",
        ],
    );
    let [h, s, val] = rgb3(v);
    if s == 0.0 {
        t.fact(
            1,
            m("colour.msg.hsv.grey").arg("v", val),
            "R = G = B",
            "S = 0 ⇒ V",
            Value::from(val),
        );
        return LegOut::plain(vec![val, val, val]);
    }
    let hs = t.calc(
        2,
        m("colour.msg.hsv.h6"),
        "h",
        "{H}/60°",
        &[("H", h)],
        h / 60.0,
    );
    let i = hs.floor().clamp(0.0, 5.0);
    t.fact(
        2,
        m("colour.msg.hsv.i").arg("h", hs).arg("i", i as i64),
        "i",
        "⌊h⌋",
        Value::from(i as i64),
    );
    let f = t.calc(
        2,
        m("colour.msg.hsv.f"),
        "f",
        "{h} − {i}",
        &[("h", hs), ("i", i)],
        hs - i,
    );
    let p = t.calc(
        3,
        m("colour.msg.hsv.p"),
        "p",
        "{V}·(1 − {S})",
        &[("V", val), ("S", s)],
        val * (1.0 - s),
    );
    let q = t.calc(
        3,
        m("colour.msg.hsv.q"),
        "q",
        "{V}·(1 − {S}·{f})",
        &[("V", val), ("S", s), ("f", f)],
        val * (1.0 - s * f),
    );
    let tt = t.calc(
        3,
        m("colour.msg.hsv.t"),
        "t",
        "{V}·(1 − {S}·(1 − {f}))",
        &[("V", val), ("S", s), ("f", f)],
        val * (1.0 - s * (1.0 - f)),
    );
    let (rgb, names) = match i as i64 {
        0 => ([val, tt, p], "(V, t, p)"),
        1 => ([q, val, p], "(q, V, p)"),
        2 => ([p, val, tt], "(p, V, t)"),
        3 => ([p, q, val], "(p, q, V)"),
        4 => ([tt, p, val], "(t, p, V)"),
        _ => ([val, p, q], "(V, p, q)"),
    };
    let rgb = rgb.map(snap);
    t.fact(
        4,
        m("colour.msg.hsv.case")
            .arg("i", i as i64)
            .arg("names", names),
        "(R, G, B)",
        names,
        tuple(&rgb),
    );
    LegOut::plain(rgb.to_vec())
}

pub(crate) fn rgb_to_hsi(t: &mut Tracer, v: &[f64]) -> LegOut {
    t.block(
        "RGB → HSI".into(),
        &[
            "colour.code.rgb_hsi.0",
            "colour.code.rgb_hsi.1",
            "colour.code.rgb_hsi.2",
            "colour.code.rgb_hsi.3",
            "colour.code.rgb_hsi.4",
            "colour.code.rgb_hsi.5",
            "colour.code.rgb_hsi.6",
        ],
    );
    let [r, g, b] = rgb3(v);
    let args = [("R", r), ("G", g), ("B", b)];
    let i = t.calc(
        1,
        m("colour.msg.hsi.i"),
        "I",
        "({R} + {G} + {B})/3",
        &args,
        (r + g + b) / 3.0,
    );
    let undefined = |t: &mut Tracer, line: usize, s: f64, i: f64| LegOut {
        value: {
            t.fact(
                line,
                m("colour.msg.hue_undefined"),
                "H",
                "S = 0 ⇒ H ≔ 0",
                Value::from(0.0),
            );
            vec![0.0, s, i]
        },
        hue_undefined: true,
        chromaticity_undefined: false,
    };
    if i == 0.0 {
        t.fact(2, m("colour.msg.hsi.black"), "S", "I = 0", Value::from(0.0));
        return undefined(t, 2, 0.0, 0.0);
    }
    let mn = t.calc(
        3,
        m("colour.msg.min"),
        "min",
        "min({R}, {G}, {B})",
        &args,
        min3([r, g, b]),
    );
    let s = snap(t.calc(
        3,
        m("colour.msg.hsi.s"),
        "S",
        "1 − {min}/{I}",
        &[("min", mn), ("I", i)],
        1.0 - mn / i,
    ));
    if s == 0.0 {
        return undefined(t, 4, 0.0, i);
    }
    let n = t.calc(
        5,
        m("colour.msg.hsi.num"),
        "n",
        "½·(({R} − {G}) + ({R} − {B}))",
        &args,
        0.5 * ((r - g) + (r - b)),
    );
    let d = t.calc(
        5,
        m("colour.msg.hsi.den"),
        "d",
        "√(({R} − {G})² + ({R} − {B})·({G} − {B}))",
        &args,
        ((r - g) * (r - g) + (r - b) * (g - b)).sqrt(),
    );
    // n/d lies in [−1, 1]; clamp only the last bit of rounding.
    let theta = t.calc(
        5,
        m("colour.msg.hsi.theta"),
        "θ",
        "arccos({n}/{d})",
        &[("n", n), ("d", d)],
        (n / d).clamp(-1.0, 1.0).acos().to_degrees(),
    );
    let h = if b <= g {
        t.calc(
            6,
            m("colour.msg.hsi.h_low").arg("b", b).arg("g", g),
            "H",
            "{θ}",
            &[("θ", theta)],
            theta,
        )
    } else {
        let h = t.calc(
            6,
            m("colour.msg.hsi.h_high").arg("b", b).arg("g", g),
            "H",
            "360° − {θ}",
            &[("θ", theta)],
            360.0 - theta,
        );
        if h >= 360.0 { 0.0 } else { h }
    };
    LegOut::plain(vec![h, s, i])
}

pub(crate) fn hsi_to_rgb(t: &mut Tracer, v: &[f64]) -> LegOut {
    t.block(
        "HSI → RGB".into(),
        &[
            "colour.code.hsi_rgb.0",
            "colour.code.hsi_rgb.1",
            "colour.code.hsi_rgb.2",
            "colour.code.hsi_rgb.3",
            "colour.code.hsi_rgb.4",
            "colour.code.hsi_rgb.5",
        ],
    );
    let [h, s, i] = rgb3(v);
    if s == 0.0 {
        t.fact(
            1,
            m("colour.msg.hsi.grey").arg("i", i),
            "R = G = B",
            "S = 0 ⇒ I",
            Value::from(i),
        );
        return LegOut::plain(vec![i, i, i]);
    }
    // (sector name, offset, channel order: low, first, remaining)
    let (sector, offset, [low, first, rest]) = if h < 120.0 {
        ("RG", 0.0, [2, 0, 1])
    } else if h < 240.0 {
        ("GB", 120.0, [0, 1, 2])
    } else {
        ("BR", 240.0, [1, 2, 0])
    };
    let names = ["R", "G", "B"];
    let hp = if offset == 0.0 {
        t.calc(
            2,
            m("colour.msg.hsi.sector").arg("sector", sector),
            "H′",
            "{H}",
            &[("H", h)],
            h,
        )
    } else {
        let tpl = format!("{{H}} − {offset}°");
        t.calc(
            2,
            m("colour.msg.hsi.sector").arg("sector", sector),
            "H′",
            &tpl,
            &[("H", h)],
            h - offset,
        )
    };
    let mut rgb = [0.0; 3];
    rgb[low] = t.calc(
        3,
        m("colour.msg.hsi.low"),
        names[low],
        "{I}·(1 − {S})",
        &[("I", i), ("S", s)],
        i * (1.0 - s),
    );
    let hr = hp.to_radians();
    rgb[first] = t.calc(
        4,
        m("colour.msg.hsi.first"),
        names[first],
        "{I}·(1 + {S}·cos {H′}° / cos(60° − {H′}°))",
        &[("I", i), ("S", s), ("H′", hp)],
        i * (1.0 + s * hr.cos() / (60f64.to_radians() - hr).cos()),
    );
    let tpl = format!("3·{{I}} − ({{{}}} + {{{}}})", names[low], names[first]);
    rgb[rest] = t.calc(
        5,
        m("colour.msg.hsi.rest"),
        names[rest],
        &tpl,
        &[("I", i), (names[low], rgb[low]), (names[first], rgb[first])],
        3.0 * i - (rgb[low] + rgb[first]),
    );
    LegOut::plain(rgb.map(snap).to_vec())
}
