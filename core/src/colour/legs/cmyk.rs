//! The legs RGB ↔ CMY, RGB ↔ CMYK and CMY ↔ CMYK.

use super::{LegOut, Tracer, m, min3, rgb3, snap, tuple};
use crate::colour::CmykRule;

pub(crate) fn rgb_to_cmy(t: &mut Tracer, v: &[f64]) -> LegOut {
    t.block(
        "RGB → CMY".into(),
        &["colour.code.rgb_cmy.0", "colour.code.rgb_cmy.1"],
    );
    let out = sub_from_one(t, 1, v, ["R", "G", "B"], ["C", "M", "Y"]);
    LegOut::plain(out)
}

pub(crate) fn cmy_to_rgb(t: &mut Tracer, v: &[f64]) -> LegOut {
    t.block(
        "CMY → RGB".into(),
        &["colour.code.cmy_rgb.0", "colour.code.cmy_rgb.1"],
    );
    let out = sub_from_one(t, 1, v, ["C", "M", "Y"], ["R", "G", "B"]);
    LegOut::plain(out)
}

pub(super) fn sub_from_one(
    t: &mut Tracer,
    line: usize,
    v: &[f64],
    from: [&str; 3],
    to: [&str; 3],
) -> Vec<f64> {
    (0..3)
        .map(|i| {
            let template = format!("1 − {{{}}}", from[i]);
            t.calc(
                line,
                m("colour.msg.sub_from_one"),
                to[i],
                &template,
                &[(from[i], v[i])],
                1.0 - v[i],
            )
        })
        .collect()
}

pub(super) fn k_steps(t: &mut Tracer, line: usize, cmy: [f64; 3], rule: CmykRule) -> Vec<f64> {
    let k = t.calc(
        line,
        m("colour.msg.k"),
        "K",
        "min({C}, {M}, {Y})",
        &[("C", cmy[0]), ("M", cmy[1]), ("Y", cmy[2])],
        min3(cmy),
    );
    if k >= 1.0 {
        t.fact(
            line + 1,
            m("colour.msg.k_black"),
            "C, M, Y",
            "K = 1",
            tuple(&[0.0, 0.0, 0.0]),
        );
        return vec![0.0, 0.0, 0.0, 1.0];
    }
    let mut out: Vec<f64> = ["C", "M", "Y"]
        .iter()
        .zip(cmy)
        .map(|(q, c)| match rule {
            CmykRule::Subtract => t.calc(
                line + 2,
                m("colour.msg.k_sub"),
                &format!("{q}′"),
                &format!("{{{q}}} − {{K}}"),
                &[(q, c), ("K", k)],
                c - k,
            ),
            CmykRule::Normalised => t.calc(
                line + 2,
                m("colour.msg.k_norm"),
                &format!("{q}′"),
                &format!("({{{q}}} − {{K}})/(1 − {{K}})"),
                &[(q, c), ("K", k)],
                (c - k) / (1.0 - k),
            ),
        })
        .collect();
    out.push(k);
    out
}

pub(super) fn cmyk_lines(rule: CmykRule) -> &'static str {
    match rule {
        CmykRule::Subtract => "colour.code.cmyk.sub",
        CmykRule::Normalised => "colour.code.cmyk.norm",
    }
}

pub(crate) fn rgb_to_cmyk(t: &mut Tracer, v: &[f64], rule: CmykRule) -> LegOut {
    t.block(
        "RGB → CMYK".into(),
        &[
            "colour.code.rgb_cmyk.0",
            "colour.code.rgb_cmy.1",
            "colour.code.cmyk.k",
            "colour.code.cmyk.black",
            cmyk_lines(rule),
        ],
    );
    let cmy = sub_from_one(t, 1, v, ["R", "G", "B"], ["C", "M", "Y"]);
    LegOut::plain(k_steps(t, 2, rgb3(&cmy), rule))
}

pub(crate) fn cmy_to_cmyk(t: &mut Tracer, v: &[f64], rule: CmykRule) -> LegOut {
    t.block(
        "CMY → CMYK".into(),
        &[
            "colour.code.cmy_cmyk.0",
            "colour.code.cmyk.k",
            "colour.code.cmyk.black",
            cmyk_lines(rule),
        ],
    );
    LegOut::plain(k_steps(t, 1, rgb3(v), rule))
}

pub(crate) fn cmyk_to_rgb(t: &mut Tracer, v: &[f64], rule: CmykRule) -> LegOut {
    let line = match rule {
        CmykRule::Subtract => "colour.code.cmyk_rgb.sub",
        CmykRule::Normalised => "colour.code.cmyk_rgb.norm",
    };
    t.block("CMYK → RGB".into(), &["colour.code.cmyk_rgb.0", line]);
    let k = v[3];
    let out = ["C", "M", "Y"]
        .iter()
        .zip(["R", "G", "B"])
        .zip(v)
        .map(|((c, q), x)| match rule {
            CmykRule::Subtract => t.calc(
                1,
                m("colour.msg.cmyk_rgb"),
                q,
                &format!("1 − ({{{c}′}} + {{K}})"),
                &[(&format!("{c}′"), *x), ("K", k)],
                snap(1.0 - (x + k)),
            ),
            CmykRule::Normalised => t.calc(
                1,
                m("colour.msg.cmyk_rgb"),
                q,
                &format!("(1 − {{{c}′}})·(1 − {{K}})"),
                &[(&format!("{c}′"), *x), ("K", k)],
                snap((1.0 - x) * (1.0 - k)),
            ),
        })
        .collect();
    LegOut::plain(out)
}

pub(crate) fn cmyk_to_cmy(t: &mut Tracer, v: &[f64], rule: CmykRule) -> LegOut {
    let line = match rule {
        CmykRule::Subtract => "colour.code.cmyk_cmy.sub",
        CmykRule::Normalised => "colour.code.cmyk_cmy.norm",
    };
    t.block("CMYK → CMY".into(), &["colour.code.cmyk_cmy.0", line]);
    let k = v[3];
    let out = ["C", "M", "Y"]
        .iter()
        .zip(v)
        .map(|(c, x)| {
            let p = format!("{c}′");
            match rule {
                CmykRule::Subtract => t.calc(
                    1,
                    m("colour.msg.cmyk_cmy"),
                    c,
                    &format!("{{{p}}} + {{K}}"),
                    &[(&p, *x), ("K", k)],
                    snap(x + k),
                ),
                CmykRule::Normalised => t.calc(
                    1,
                    m("colour.msg.cmyk_cmy"),
                    c,
                    &format!("{{{p}}}·(1 − {{K}}) + {{K}}"),
                    &[(&p, *x), ("K", k)],
                    snap(x * (1.0 - k) + k),
                ),
            }
        })
        .collect();
    LegOut::plain(out)
}
