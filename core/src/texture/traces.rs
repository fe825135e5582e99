//! The textures chapter's hand computations as traces: a texture sampled (nearest or
//! bilinear, with the wrap per axis), the mip level of a footprint, a cube-map lookup,
//! object-linear texture coordinates, and perspective-correct against affine interpolation.

use super::cube::{CubeTable, Face, lookup_exact};
use super::{Filter, Image, MipMode, TextureError, Wrap, filtered, footprint, levels_for};
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// Where a texture comes from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TextureSource {
    /// The `n × n` checkerboard (texel (i, j) white when i + j is even).
    Checker(u64),
    /// An image file (read by the caller).
    File(String),
}

impl Default for TextureSource {
    fn default() -> Self {
        TextureSource::Checker(4)
    }
}

/// The input of [`sample`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampleInput {
    /// The texture.
    pub texture: TextureSource,
    /// `s`.
    pub s: f64,
    /// `t`.
    pub t: f64,
    /// Nearest or bilinear.
    #[serde(default)]
    pub filter: Filter,
    /// The wrap of `s`.
    #[serde(default)]
    pub wrap_s: Wrap,
    /// The wrap of `t`.
    #[serde(default)]
    pub wrap_t: Wrap,
}

impl Default for SampleInput {
    fn default() -> Self {
        Self {
            texture: TextureSource::Checker(4),
            s: 0.3,
            t: 0.45,
            filter: Filter::Bilinear,
            wrap_s: Wrap::Repeat,
            wrap_t: Wrap::Repeat,
        }
    }
}

/// The result of [`sample`].
#[derive(Debug, Clone, PartialEq)]
pub struct Sampled {
    /// The trace.
    pub trace: Trace,
    /// The colour, 0–255 per channel, unrounded.
    pub color: [f64; 4],
    /// `s′`, `t′` after the repeat rule.
    pub st_wrapped: [f64; 2],
    /// The footprint in the image.
    pub footprint: super::Footprint,
}

fn wrap_key(w: Wrap) -> &'static str {
    match w {
        Wrap::Repeat => "tex.word.repeat",
        Wrap::Clamp => "tex.word.clamp",
    }
}

fn rgba(c: [f64; 4]) -> Value {
    Value::tuple(c.map(Value::from))
}

/// Samples `img` (the texture of `input.texture`, loaded by the caller) at `(s, t)`.
pub fn sample(input: &SampleInput, img: &Image) -> Result<Sampled, TextureError> {
    if !input.s.is_finite() {
        return Err(TextureError::NotFinite("s"));
    }
    if !input.t.is_finite() {
        return Err(TextureError::NotFinite("t"));
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "tex.sample.table",
        &[
            ("tap", "tex.col.tap"),
            ("i", "i"),
            ("j", "j"),
            ("texel", "B"),
            ("weight", "tex.col.weight"),
            ("part", "tex.col.part"),
        ],
    );
    let mut trace = Trace::new("texture", "tex.sample.title", input_json, table);
    trace.pseudocode = (0..5).map(|i| format!("tex.sample.code.{i}")).collect();
    let f = footprint(
        img,
        input.s,
        input.t,
        input.filter,
        input.wrap_s,
        input.wrap_t,
    );
    let sw = super::wrap_coord(input.s, input.wrap_s);
    let tw = super::wrap_coord(input.t, input.wrap_t);
    trace.push(
        Step::new(
            0,
            Message::new("tex.sample.msg.wrap")
                .arg("s", input.s)
                .arg("t", input.t)
                .arg("ws", wrap_key(input.wrap_s))
                .arg("wt", wrap_key(input.wrap_t))
                .arg("s2", sw)
                .arg("t2", tw),
        )
        .var("s′", sw)
        .var("t′", tw),
    );
    trace.push(
        Step::new(
            1,
            Message::new("tex.sample.msg.uv")
                .arg("w", i64::from(img.width))
                .arg("h", i64::from(img.height))
                .arg("u", f.uv[0])
                .arg("v", f.uv[1]),
        )
        .var("u", f.uv[0])
        .var("v", f.uv[1]),
    );
    match input.filter {
        Filter::Nearest => trace.push(
            Step::new(
                2,
                Message::new("tex.sample.msg.nearest")
                    .arg("i", i64::from(f.i[0]))
                    .arg("j", i64::from(f.j[0])),
            )
            .var("i", i64::from(f.i[0]))
            .var("j", i64::from(f.j[0])),
        ),
        Filter::Bilinear => trace.push(
            Step::new(
                2,
                Message::new("tex.sample.msg.bilinear")
                    .arg("i0", i64::from(f.i[0]))
                    .arg("i1", i64::from(f.i[1]))
                    .arg("j0", i64::from(f.j[0]))
                    .arg("j1", i64::from(f.j[1]))
                    .arg("alpha", f.alpha)
                    .arg("beta", f.beta),
            )
            .var("α", f.alpha)
            .var("β", f.beta),
        ),
    };
    let names = match input.filter {
        Filter::Nearest => vec!["B_ij"],
        Filter::Bilinear => vec!["B_ij", "B_i+1,j", "B_i,j+1", "B_i+1,j+1"],
    };
    let mut texels_json = Vec::new();
    let mut weights = Vec::new();
    for (k, ([i, j], w)) in f.taps().into_iter().enumerate() {
        let b = img.texel(i, j).map(f64::from);
        let part = b.map(|x| w * x);
        let row = trace.table.rows.len();
        let st = trace.push(
            Step::new(
                3,
                Message::new("tex.sample.msg.tap")
                    .arg("name", names[k])
                    .arg("i", i64::from(i))
                    .arg("j", i64::from(j))
                    .arg("b", rgba(b))
                    .arg("w", w),
            )
            .row(row),
        );
        trace.table.push(
            Some(st),
            vec![
                Value::from(names[k]),
                Value::from(i64::from(i)),
                Value::from(i64::from(j)),
                rgba(b),
                Value::from(w),
                rgba(part),
            ],
        );
        texels_json.push(serde_json::json!({"i": i, "j": j, "color": b}));
        weights.push(w);
    }
    let color = filtered(img, &f);
    let msg = Message::new("tex.sample.msg.result").arg("c", rgba(color));
    trace.push(Step::new(4, msg.clone()).var("C", rgba(color)));
    trace.summary.push(msg);
    trace.result = serde_json::json!({
        "color": color,
        "texels": texels_json,
        "weights": weights,
        "alpha": f.alpha,
        "beta": f.beta,
        "u": f.uv[0],
        "v": f.uv[1],
        "size": [img.width, img.height],
    });
    Ok(Sampled {
        trace,
        color,
        st_wrapped: [sw, tw],
        footprint: f,
    })
}

/// [`sample`] of a texture the core builds itself (a checkerboard); a file needs its bytes
/// read by the caller, so it is refused here.
pub fn sample_builtin(input: &SampleInput) -> Result<Sampled, TextureError> {
    match &input.texture {
        TextureSource::Checker(n) => sample(input, &Image::checker(*n)?),
        TextureSource::File(_) => Err(TextureError::Unreadable(
            "a texture file is read by the caller".into(),
        )),
    }
}

/// The input of [`mipmap`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MipInput {
    /// The texture's size `W × H` in texels.
    pub texture_size: [u32; 2],
    /// The pixels that cover the texture along its width.
    pub footprint: f64,
}

impl Default for MipInput {
    fn default() -> Self {
        Self {
            texture_size: [256, 256],
            footprint: 40.0,
        }
    }
}

/// The result of [`mipmap`].
#[derive(Debug, Clone, PartialEq)]
pub struct MipLevel {
    /// The trace.
    pub trace: Trace,
    /// `λ = log₂ ρ`.
    pub lambda: f64,
    /// The finer level used.
    pub level_lo: usize,
    /// The coarser level used.
    pub level_hi: usize,
    /// The blend weight towards `level_hi`.
    pub weight: f64,
    /// The sizes of the chain.
    pub sizes: Vec<[u32; 2]>,
}

/// The mip chain of a `W × H` texture and the levels a pixel covering it with `P` pixels
/// along its width uses: `ρ = W/P` texels per pixel, `λ = log₂ ρ`.
pub fn mipmap(input: &MipInput) -> Result<MipLevel, TextureError> {
    let [w, h] = input.texture_size;
    if w == 0 || h == 0 {
        return Err(TextureError::ZeroSize);
    }
    if w > super::MAX_SIDE || h > super::MAX_SIDE {
        return Err(TextureError::TooLarge {
            width: w,
            height: h,
        });
    }
    if !input.footprint.is_finite() {
        return Err(TextureError::NotFinite("P"));
    }
    if input.footprint <= 0.0 {
        return Err(TextureError::NotPositive("P"));
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "tex.mip.table",
        &[
            ("level", "tex.col.level"),
            ("size", "W × H"),
            ("texels_per_pixel", "ρ_level"),
            ("used", "tex.col.used"),
        ],
    );
    let mut trace = Trace::new("mipmap", "tex.mip.title", input_json, table);
    trace.pseudocode = (0..4).map(|i| format!("tex.mip.code.{i}")).collect();
    let mut sizes = vec![[w, h]];
    while let Some(&[a, b]) = sizes.last() {
        if a == 1 && b == 1 {
            break;
        }
        sizes.push([(a / 2).max(1), (b / 2).max(1)]);
    }
    let rho = f64::from(w) / input.footprint;
    let lambda = rho.log2();
    trace.push(
        Step::new(
            0,
            Message::new("tex.mip.msg.chain")
                .arg("n", sizes.len())
                .arg("w", i64::from(w))
                .arg("h", i64::from(h)),
        )
        .var("levels", sizes.len()),
    );
    trace.push(
        Step::new(
            1,
            Message::new("tex.mip.msg.rho")
                .arg("w", i64::from(w))
                .arg("p", input.footprint)
                .arg("rho", rho)
                .arg("lambda", lambda),
        )
        .var("ρ", rho)
        .var("λ", lambda),
    );
    let (lo, hi, weight) = levels_for(lambda, sizes.len(), MipMode::Linear);
    let (nearest, _, _) = levels_for(lambda, sizes.len(), MipMode::Nearest);
    let key = if lambda <= 0.0 {
        "tex.mip.msg.magnify"
    } else if lo == hi {
        "tex.mip.msg.last"
    } else {
        "tex.mip.msg.levels"
    };
    trace.push(
        Step::new(
            2,
            Message::new(key)
                .arg("lo", lo)
                .arg("hi", hi)
                .arg("weight", weight)
                .arg("nearest", nearest),
        )
        .var("level_lo", lo)
        .var("level_hi", hi)
        .var("weight", weight),
    );
    for (l, [a, b]) in sizes.iter().enumerate() {
        let used = if l == lo && l == hi {
            "tex.cell.only"
        } else if l == lo {
            "tex.cell.finer"
        } else if l == hi {
            "tex.cell.coarser"
        } else {
            "—"
        };
        let row = trace.table.rows.len();
        let st = trace.push(
            Step::new(
                3,
                Message::new("tex.mip.msg.level")
                    .arg("l", l)
                    .arg("w", i64::from(*a))
                    .arg("h", i64::from(*b)),
            )
            .row(row),
        );
        trace.table.push(
            Some(st),
            vec![
                Value::from(l),
                Value::from(format!("{a} × {b}")),
                Value::from(rho / f64::from(1u32 << l.min(31))),
                Value::from(used),
            ],
        );
    }
    let msg = Message::new("tex.mip.msg.result")
        .arg("lambda", lambda)
        .arg("lo", lo)
        .arg("hi", hi)
        .arg("weight", weight);
    trace.summary.push(msg);
    trace.result = serde_json::json!({
        "rho": rho,
        "lambda": lambda,
        "level_lo": lo,
        "level_hi": hi,
        "weight": weight,
        "level_nearest": nearest,
        "sizes": sizes,
    });
    Ok(MipLevel {
        trace,
        lambda,
        level_lo: lo,
        level_hi: hi,
        weight,
        sizes,
    })
}

/// The input of [`cube_map`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CubeInput {
    /// The direction.
    pub direction: Vec<Rational>,
    /// The table.
    #[serde(default)]
    pub table: CubeTable,
}

impl Default for CubeInput {
    fn default() -> Self {
        Self {
            direction: vec![Rational::int(1), Rational::int(2), Rational::int(-4)],
            table: CubeTable::Opengl,
        }
    }
}

/// The result of [`cube_map`].
#[derive(Debug, Clone, PartialEq)]
pub struct CubeLookup {
    /// The trace.
    pub trace: Trace,
    /// The face.
    pub face: Face,
    /// `s`, exact.
    pub s: Rational,
    /// `t`, exact.
    pub t: Rational,
    /// OpenGL's answer (equal to `s`, `t` unless the printed table is used).
    pub correct: (Face, Rational, Rational),
}

const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

fn entry_text((ax, sg): (usize, i32)) -> String {
    format!("{}{}", if sg < 0 { "−" } else { "+" }, AXIS_NAMES[ax])
}

/// The face and `(s, t)` of a direction, exact.
pub fn cube_map(input: &CubeInput) -> Result<CubeLookup, TextureError> {
    let d: [Rational; 3] = input
        .direction
        .clone()
        .try_into()
        .map_err(|_| TextureError::ZeroDirection)?;
    let look = lookup_exact(&d, input.table).ok_or(TextureError::ZeroDirection)?;
    let correct = lookup_exact(&d, CubeTable::Opengl).ok_or(TextureError::ZeroDirection)?;
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "tex.cube.table",
        &[
            ("coord", "tex.col.coord"),
            ("entry", "tex.col.entry"),
            ("value", "tex.col.value"),
            ("divided", "tex.col.divided"),
            ("result", "tex.col.result"),
        ],
    );
    let mut trace = Trace::new("cube-map", "tex.cube.title", input_json, table);
    trace.pseudocode = (0..4)
        .map(|i| {
            if i == 2 && input.table == CubeTable::Printed {
                "tex.cube.code.printed".to_string()
            } else {
                format!("tex.cube.code.{i}")
            }
        })
        .collect();
    let dv = Value::tuple(d.iter().map(|x| Value::exact(x.clone())));
    trace.push(
        Step::new(
            0,
            Message::new("tex.cube.msg.face")
                .arg("d", dv)
                .arg("face", look.face.label())
                .arg("m", Value::exact(look.m.clone())),
        )
        .var("face", look.face.label())
        .var("m", Value::exact(look.m.clone())),
    );
    let entries = match input.table {
        CubeTable::Opengl => look.face.opengl_entries(),
        CubeTable::Printed => look.face.printed_entries(),
    };
    trace.push(Step::new(
        1,
        Message::new("tex.cube.msg.entries")
            .arg("face", look.face.label())
            .arg("se", entry_text(entries[0]))
            .arg("te", entry_text(entries[1]))
            .arg("sc", Value::exact(look.sc.clone()))
            .arg("tc", Value::exact(look.tc.clone())),
    ));
    for (name, entry, c, res) in [
        ("s", entries[0], &look.sc, &look.s),
        ("t", entries[1], &look.tc, &look.t),
    ] {
        let q = c
            .checked_div(&look.divisor)
            .unwrap_or_else(|_| Rational::int(0));
        let row = trace.table.rows.len();
        let st = trace.push(
            Step::new(
                2,
                Message::new("tex.cube.msg.coord")
                    .arg("name", name)
                    .arg("c", Value::exact(c.clone()))
                    .arg("div", Value::exact(look.divisor.clone()))
                    .arg("q", Value::exact(q.clone()))
                    .arg("r", Value::exact(res.clone())),
            )
            .var(name, Value::exact(res.clone()))
            .row(row),
        );
        trace.table.push(
            Some(st),
            vec![
                Value::from(name),
                Value::from(entry_text(entry)),
                Value::exact(c.clone()),
                Value::exact(q),
                Value::exact(res.clone()),
            ],
        );
    }
    let msg = Message::new("tex.cube.msg.result")
        .arg("face", look.face.label())
        .arg("s", Value::exact(look.s.clone()))
        .arg("t", Value::exact(look.t.clone()));
    trace.push(Step::new(3, msg.clone()));
    trace.summary.push(msg);
    let turned = look.s != correct.s || look.t != correct.t;
    if input.table == CubeTable::Printed && turned {
        let m = Message::new("tex.cube.msg.turned")
            .arg("s", Value::exact(correct.s.clone()))
            .arg("t", Value::exact(correct.t.clone()));
        trace.push(Step::new(3, m.clone()));
        trace.summary.push(m);
    }
    trace.result = serde_json::json!({
        "face": look.face.name(),
        "m": look.m.to_f64(),
        "s": look.s.to_f64(),
        "t": look.t.to_f64(),
        "s_exact": look.s.to_string(),
        "t_exact": look.t.to_string(),
        "table": input.table,
        "opengl": {"s": correct.s.to_f64(), "t": correct.t.to_f64()},
    });
    Ok(CubeLookup {
        trace,
        face: look.face,
        s: look.s,
        t: look.t,
        correct: (correct.face, correct.s, correct.t),
    })
}

/// The input of [`texgen`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TexgenInput {
    /// `(a_s, b_s, c_s, d_s)`.
    pub plane_s: Vec<Rational>,
    /// `(a_t, b_t, c_t, d_t)`.
    pub plane_t: Vec<Rational>,
    /// The point `(x, y, z)` in object coordinates.
    pub point: Vec<Rational>,
}

impl Default for TexgenInput {
    fn default() -> Self {
        let r = |a: &[i64]| a.iter().map(|&x| Rational::int(x)).collect();
        Self {
            plane_s: vec![
                Rational::new(1, 4).unwrap_or_else(|_| Rational::int(0)),
                Rational::int(0),
                Rational::int(0),
                Rational::new(1, 2).unwrap_or_else(|_| Rational::int(0)),
            ],
            plane_t: r(&[0, 0, 1, 0]),
            point: r(&[2, 1, 3]),
        }
    }
}

/// The result of [`texgen`].
#[derive(Debug, Clone, PartialEq)]
pub struct Texgen {
    /// The trace.
    pub trace: Trace,
    /// `(s, t)`.
    pub st: [Rational; 2],
}

/// Object-linear texture coordinates: `s = a_s x + b_s y + c_s z + d_s`, the same for `t`.
pub fn texgen(input: &TexgenInput) -> Result<Texgen, TextureError> {
    let four = |v: &Vec<Rational>, name: &'static str| -> Result<[Rational; 4], TextureError> {
        v.clone()
            .try_into()
            .map_err(|_| TextureError::NotFinite(name))
    };
    let ps = four(&input.plane_s, "plane s")?;
    let pt = four(&input.plane_t, "plane t")?;
    let p: [Rational; 3] = input
        .point
        .clone()
        .try_into()
        .map_err(|_| TextureError::NotFinite("point"))?;
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "tex.gen.table",
        &[
            ("coord", "tex.col.coord"),
            ("plane", "(a, b, c, d)"),
            ("sum", "a·x + b·y + c·z + d"),
            ("value", "tex.col.value"),
            ("length", "|(a, b, c)|²"),
        ],
    );
    let mut trace = Trace::new("texgen", "tex.gen.title", input_json, table);
    trace.pseudocode = (0..3).map(|i| format!("tex.gen.code.{i}")).collect();
    let pv = Value::tuple(p.iter().map(|x| Value::exact(x.clone())));
    trace.push(Step::new(0, Message::new("tex.gen.msg.point").arg("p", pv)));
    let mut st = Vec::new();
    for (name, pl) in [("s", &ps), ("t", &pt)] {
        let value = &(&(&(&pl[0] * &p[0]) + &(&pl[1] * &p[1])) + &(&pl[2] * &p[2])) + &pl[3];
        let len2 = &(&(&pl[0] * &pl[0]) + &(&pl[1] * &pl[1])) + &(&pl[2] * &pl[2]);
        let sum = format!(
            "{}·{} + {}·{} + {}·{} + {}",
            pl[0],
            paren(&p[0]),
            pl[1],
            paren(&p[1]),
            pl[2],
            paren(&p[2]),
            pl[3]
        );
        let unit = len2 == Rational::int(1);
        let row = trace.table.rows.len();
        let step = trace.push(
            Step::new(
                1,
                Message::new(if unit {
                    "tex.gen.msg.distance"
                } else {
                    "tex.gen.msg.value"
                })
                .arg("name", name)
                .arg("sum", sum.as_str())
                .arg("value", Value::exact(value.clone()))
                .arg("len2", Value::exact(len2.clone())),
            )
            .var(name, Value::exact(value.clone()))
            .row(row),
        );
        trace.table.push(
            Some(step),
            vec![
                Value::from(name),
                Value::tuple(pl.iter().map(|x| Value::exact(x.clone()))),
                Value::from(sum),
                Value::exact(value.clone()),
                Value::exact(len2),
            ],
        );
        st.push(value);
    }
    let [s, t]: [Rational; 2] = st.try_into().map_err(|_| TextureError::NotFinite("st"))?;
    let msg = Message::new("tex.gen.msg.result")
        .arg("s", Value::exact(s.clone()))
        .arg("t", Value::exact(t.clone()));
    trace.push(Step::new(2, msg.clone()));
    trace.summary.push(msg);
    trace.result = serde_json::json!({
        "st": [s.to_f64(), t.to_f64()],
        "st_exact": [s.to_string(), t.to_string()],
    });
    Ok(Texgen { trace, st: [s, t] })
}

fn paren(r: &Rational) -> String {
    if r.signum() < 0 {
        format!("({r})")
    } else {
        r.to_string()
    }
}

/// Which formula takes the screen parameter β back to α.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PerspectiveFormula {
    /// `α = β z₁ / ((1−β) z₂ + β z₁)`.
    #[default]
    Correct,
    /// The pitfall: `β = α z₂ / ((1−α) z₁ + α z₂) / (α z₂)`, solved for α.
    Printed,
}

/// The input of [`perspective`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PerspectiveInput {
    /// The positive view depth of the first end point.
    pub z1: Rational,
    /// The positive view depth of the second end point.
    pub z2: Rational,
    /// The attribute at the first end point.
    pub s1: Rational,
    /// The attribute at the second end point.
    pub s2: Rational,
    /// The screen parameter β.
    pub beta: Rational,
    /// The formula.
    #[serde(default)]
    pub formula: PerspectiveFormula,
}

impl Default for PerspectiveInput {
    fn default() -> Self {
        Self {
            z1: Rational::int(1),
            z2: Rational::int(4),
            s1: Rational::int(0),
            s2: Rational::int(1),
            beta: Rational::new(1, 2).unwrap_or_else(|_| Rational::int(0)),
            formula: PerspectiveFormula::Correct,
        }
    }
}

/// The result of [`perspective`].
#[derive(Debug, Clone, PartialEq)]
pub struct Perspective {
    /// The trace.
    pub trace: Trace,
    /// α (by the chosen formula).
    pub alpha: Rational,
    /// `S = (1−α) S₁ + α S₂`, perspective-correct.
    pub s: Rational,
    /// `(1−β) S₁ + β S₂`, affine on screen.
    pub s_affine: Rational,
    /// The correct α.
    pub correct_alpha: Rational,
}

/// Perspective-correct interpolation along an edge: α from β, the attribute, and the affine
/// value beside it; also the same value through `S/w` and `1/w` as the renderer computes it.
pub fn perspective(input: &PerspectiveInput) -> Result<Perspective, TextureError> {
    let zero = Rational::int(0);
    let one = Rational::int(1);
    if input.z1 <= zero {
        return Err(TextureError::Depth("z1"));
    }
    if input.z2 <= zero {
        return Err(TextureError::Depth("z2"));
    }
    if input.beta < zero || input.beta > one {
        return Err(TextureError::Beta);
    }
    let (z1, z2, s1, s2, b) = (&input.z1, &input.z2, &input.s1, &input.s2, &input.beta);
    let ob = &one - b;
    let den = &(&ob * z2) + &(b * z1);
    let correct_alpha = (b * z1)
        .checked_div(&den)
        .map_err(|_| TextureError::PrintedUnsolvable)?;
    let alpha = match input.formula {
        PerspectiveFormula::Correct => correct_alpha.clone(),
        PerspectiveFormula::Printed => {
            // β = 1/((1−α) z₁ + α z₂)  ⇒  α = (1/β − z₁)/(z₂ − z₁).
            let inv_b = one
                .checked_div(b)
                .map_err(|_| TextureError::PrintedUnsolvable)?;
            (&inv_b - z1)
                .checked_div(&(z2 - z1))
                .map_err(|_| TextureError::PrintedUnsolvable)?
        }
    };
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "tex.persp.table",
        &[
            ("quantity", "tex.col.quantity"),
            ("formula", "tex.col.formula"),
            ("value", "tex.col.value"),
        ],
    );
    let mut trace = Trace::new("perspective", "tex.persp.title", input_json, table);
    trace.pseudocode = (0..4)
        .map(|i| {
            if i == 0 && input.formula == PerspectiveFormula::Printed {
                "tex.persp.code.printed".to_string()
            } else {
                format!("tex.persp.code.{i}")
            }
        })
        .collect();
    let x = |r: &Rational| Value::exact(r.clone());
    let oa = &one - &alpha;
    let s = &(&oa * s1) + &(&alpha * s2);
    let s_affine = &(&ob * s1) + &(b * s2);
    // Through S/w and 1/w (w = z for a perspective projection).
    let inv1 = one.checked_div(z1).map_err(|_| TextureError::Depth("z1"))?;
    let inv2 = one.checked_div(z2).map_err(|_| TextureError::Depth("z2"))?;
    let q = &(&ob * &inv1) + &(b * &inv2);
    let sq = &(&ob * &(s1 * &inv1)) + &(b * &(s2 * &inv2));
    let s_via_w = sq.checked_div(&q).map_err(|_| TextureError::Beta)?;
    let rows: Vec<(&str, String, Value, Message)> = vec![
        (
            "α",
            match input.formula {
                PerspectiveFormula::Correct => {
                    format!("β·z₁/((1−β)·z₂ + β·z₁) = {b}·{z1}/({ob}·{z2} + {b}·{z1})")
                }
                PerspectiveFormula::Printed => {
                    format!("(1/β − z₁)/(z₂ − z₁) = (1/{b} − {z1})/({z2} − {z1})")
                }
            },
            x(&alpha),
            Message::new(match input.formula {
                PerspectiveFormula::Correct => "tex.persp.msg.alpha",
                PerspectiveFormula::Printed => "tex.persp.msg.alpha_printed",
            })
            .arg("alpha", x(&alpha)),
        ),
        (
            "S",
            format!(
                "(1−α)·S₁ + α·S₂ = {oa}·{} + {alpha}·{}",
                paren(s1),
                paren(s2)
            ),
            x(&s),
            Message::new("tex.persp.msg.s").arg("s", x(&s)),
        ),
        (
            "S (1/w)",
            format!("((1−β)·S₁/z₁ + β·S₂/z₂)/((1−β)/z₁ + β/z₂) = {sq}/{q}"),
            x(&s_via_w),
            Message::new("tex.persp.msg.via_w").arg("s", x(&s_via_w)),
        ),
        (
            "S_affine",
            format!("(1−β)·S₁ + β·S₂ = {ob}·{} + {b}·{}", paren(s1), paren(s2)),
            x(&s_affine),
            Message::new("tex.persp.msg.affine").arg("s", x(&s_affine)),
        ),
    ];
    for (k, (name, formula, value, msg)) in rows.into_iter().enumerate() {
        let row = trace.table.rows.len();
        let st = trace.push(Step::new(k, msg).var(name, value.clone()).row(row));
        trace.table.push(
            Some(st),
            vec![Value::from(name), Value::from(formula), value],
        );
    }
    if input.formula == PerspectiveFormula::Printed && alpha != correct_alpha {
        let m = Message::new("tex.persp.msg.wrong").arg("alpha", x(&correct_alpha));
        trace.push(Step::new(0, m.clone()));
        trace.summary.push(m);
    }
    trace.summary.push(
        Message::new("tex.persp.msg.result")
            .arg("alpha", x(&alpha))
            .arg("s", x(&s))
            .arg("affine", x(&s_affine)),
    );
    trace.result = serde_json::json!({
        "alpha": alpha.to_f64(),
        "s": s.to_f64(),
        "s_affine": s_affine.to_f64(),
        "alpha_exact": alpha.to_string(),
        "s_exact": s.to_string(),
        "s_affine_exact": s_affine.to_string(),
        "s_via_inverse_w": s_via_w.to_f64(),
        "formula": input.formula,
    });
    Ok(Perspective {
        trace,
        alpha,
        s,
        s_affine,
        correct_alpha,
    })
}

/// The texts of the texture traces.
pub(crate) const MESSAGES: &[Entry] = &[
    e("tex.word.repeat", "repeat", "wiederholen"),
    e("tex.word.clamp", "clamp to edge", "am Rand festhalten"),
    e("tex.col.tap", "texel", "Texel"),
    e("tex.col.weight", "weight", "Gewicht"),
    e("tex.col.part", "weight · B", "Gewicht · B"),
    e("tex.col.level", "level", "Stufe"),
    e("tex.col.used", "used", "benutzt"),
    e("tex.col.coord", "coordinate", "Koordinate"),
    e("tex.col.entry", "table entry", "Tabelleneintrag"),
    e("tex.col.value", "value", "Wert"),
    e("tex.col.divided", "÷ m", "÷ m"),
    e("tex.col.result", "½·(…) + ½", "½·(…) + ½"),
    e("tex.col.quantity", "quantity", "Größe"),
    e("tex.col.formula", "formula", "Formel"),
    e("tex.cell.only", "only level", "einzige Stufe"),
    e("tex.cell.finer", "finer", "feiner"),
    e("tex.cell.coarser", "coarser", "gröber"),
    // Sampling.
    e("tex.sample.title", "Sampling a texture", "Textur abtasten"),
    e(
        "tex.sample.table",
        "Texels and weights",
        "Texel und Gewichte",
    ),
    e(
        "tex.sample.code.0",
        "s′ ← wrap(s), t′ ← wrap(t)      (repeat: s − ⌊s⌋)",
        "s′ ← wrap(s), t′ ← wrap(t)      (wiederholen: s − ⌊s⌋)",
    ),
    e(
        "tex.sample.code.1",
        "u ← s′·W, v ← t′·H",
        "u ← s′·W, v ← t′·H",
    ),
    e(
        "tex.sample.code.2",
        "nearest: i ← ⌊u⌋, j ← ⌊v⌋;  bilinear: i ← ⌊u − ½⌋, α ← (u − ½) − i, j, β alike",
        "nächster: i ← ⌊u⌋, j ← ⌊v⌋;  bilinear: i ← ⌊u − ½⌋, α ← (u − ½) − i, j, β ebenso",
    ),
    e(
        "tex.sample.code.3",
        "for each texel B used: its weight ((1−α)(1−β), α(1−β), (1−α)β, αβ)",
        "für jedes benutzte Texel B: sein Gewicht ((1−α)(1−β), α(1−β), (1−α)β, αβ)",
    ),
    e("tex.sample.code.4", "C ← Σ weight · B", "C ← Σ Gewicht · B"),
    e(
        "tex.sample.msg.wrap",
        "s = {s}, t = {t}: wrap s by {ws}, t by {wt}: s′ = {s2}, t′ = {t2}.",
        "s = {s}, t = {t}: s wird mit {ws}, t mit {wt} behandelt: s′ = {s2}, t′ = {t2}.",
    ),
    e(
        "tex.sample.msg.uv",
        "The texture has {w} × {h} texels: u = s′·{w} = {u}, v = t′·{h} = {v}.",
        "Die Textur hat {w} × {h} Texel: u = s′·{w} = {u}, v = t′·{h} = {v}.",
    ),
    e(
        "tex.sample.msg.nearest",
        "Nearest: the sample point lies in texel (i, j) = ({i}, {j}).",
        "Nächster Nachbar: der Abtastpunkt liegt im Texel (i, j) = ({i}, {j}).",
    ),
    e(
        "tex.sample.msg.bilinear",
        "Bilinear: the four nearest texel centres are columns {i0}, {i1} and rows {j0}, {j1}; α = {alpha}, β = {beta}.",
        "Bilinear: die vier nächsten Texelmitten liegen in den Spalten {i0}, {i1} und Zeilen {j0}, {j1}; α = {alpha}, β = {beta}.",
    ),
    e(
        "tex.sample.msg.tap",
        "{name} = texel ({i}, {j}) = {b}, weight {w}.",
        "{name} = Texel ({i}, {j}) = {b}, Gewicht {w}.",
    ),
    e(
        "tex.sample.msg.result",
        "The sample is C = {c} (RGBA, 0–255).",
        "Der Abtastwert ist C = {c} (RGBA, 0–255).",
    ),
    // Mip-maps.
    e(
        "tex.mip.title",
        "Mip level of a footprint",
        "Mip-Stufe eines Pixels",
    ),
    e("tex.mip.table", "The mip chain", "Die Mip-Map-Kette"),
    e(
        "tex.mip.code.0",
        "levels: halve W and H (at least 1) down to 1 × 1",
        "Stufen: W und H halbieren (mindestens 1) bis 1 × 1",
    ),
    e(
        "tex.mip.code.1",
        "ρ ← texels per pixel = W / P;  λ ← log₂ ρ",
        "ρ ← Texel je Pixel = W / P;  λ ← log₂ ρ",
    ),
    e(
        "tex.mip.code.2",
        "λ ≤ 0: level 0 (magnification); else levels ⌊λ⌋ and ⌊λ⌋ + 1, weight λ − ⌊λ⌋",
        "λ ≤ 0: Stufe 0 (Vergrößerung); sonst Stufen ⌊λ⌋ und ⌊λ⌋ + 1, Gewicht λ − ⌊λ⌋",
    ),
    e(
        "tex.mip.code.3",
        "each level's size",
        "die Größe jeder Stufe",
    ),
    e(
        "tex.mip.msg.chain",
        "A {w} × {h} texture has {n} mip levels.",
        "Eine Textur mit {w} × {h} Texeln hat {n} Mip-Stufen.",
    ),
    e(
        "tex.mip.msg.rho",
        "{p} pixels cover {w} texels: ρ = {w}/{p} = {rho} texels per pixel, λ = log₂ ρ = {lambda}.",
        "{p} Pixel decken {w} Texel ab: ρ = {w}/{p} = {rho} Texel je Pixel, λ = log₂ ρ = {lambda}.",
    ),
    e(
        "tex.mip.msg.magnify",
        "λ ≤ 0: the texture is magnified; level 0 is used.",
        "λ ≤ 0: die Textur wird vergrößert; Stufe 0 wird benutzt.",
    ),
    e(
        "tex.mip.msg.last",
        "λ lies beyond the last level: level {lo} is used alone.",
        "λ liegt hinter der letzten Stufe: nur Stufe {lo} wird benutzt.",
    ),
    e(
        "tex.mip.msg.levels",
        "Between level {lo} and level {hi}, weight {weight} towards level {hi} (the nearest level is {nearest}).",
        "Zwischen Stufe {lo} und Stufe {hi}, Gewicht {weight} zu Stufe {hi} (die nächste Stufe ist {nearest}).",
    ),
    e(
        "tex.mip.msg.level",
        "Level {l}: {w} × {h}.",
        "Stufe {l}: {w} × {h}.",
    ),
    e(
        "tex.mip.msg.result",
        "λ = {lambda}: levels {lo} and {hi}, weight {weight}.",
        "λ = {lambda}: Stufen {lo} und {hi}, Gewicht {weight}.",
    ),
    // Cube maps.
    e("tex.cube.title", "Cube-map lookup", "Cube-Map-Zugriff"),
    e(
        "tex.cube.table",
        "Face coordinates",
        "Koordinaten auf der Seite",
    ),
    e(
        "tex.cube.code.0",
        "face ← the axis of the largest |component| m, with its sign",
        "Seite ← die Achse der betragsgrößten Komponente m, mit ihrem Vorzeichen",
    ),
    e(
        "tex.cube.code.1",
        "(s′, t′) ← the face's row: +x (−z, −y), −x (+z, −y), +y (+x, +z), −y (+x, −z), +z (+x, −y), −z (−x, −y)",
        "(s′, t′) ← die Zeile der Seite: +x (−z, −y), −x (+z, −y), +y (+x, +z), −y (+x, −z), +z (+x, −y), −z (−x, −y)",
    ),
    e(
        "tex.cube.code.2",
        "s ← ½·s′/|m| + ½,  t ← ½·t′/|m| + ½",
        "s ← ½·s′/|m| + ½,  t ← ½·t′/|m| + ½",
    ),
    e(
        "tex.cube.code.printed",
        "Pitfall: s ← ½·s′/m + ½,  t ← ½·t′/m + ½ with the printed table, m signed",
        "Falle: s ← ½·s′/m + ½,  t ← ½·t′/m + ½ mit der abgedruckten Tabelle, m mit Vorzeichen",
    ),
    e(
        "tex.cube.code.3",
        "look up (s, t) on the face",
        "(s, t) auf der Seite nachschlagen",
    ),
    e(
        "tex.cube.msg.face",
        "d = {d}: the largest |component| is m = {m}, so the face is {face}.",
        "d = {d}: die betragsgrößte Komponente ist m = {m}, also die Seite {face}.",
    ),
    e(
        "tex.cube.msg.entries",
        "Row {face} of the table: s′ = {se} = {sc}, t′ = {te} = {tc}.",
        "Zeile {face} der Tabelle: s′ = {se} = {sc}, t′ = {te} = {tc}.",
    ),
    e(
        "tex.cube.msg.coord",
        "{name} = ½·{c}/{div} + ½ = ½·{q} + ½ = {r}.",
        "{name} = ½·{c}/{div} + ½ = ½·{q} + ½ = {r}.",
    ),
    e(
        "tex.cube.msg.result",
        "Face {face}, (s, t) = ({s}, {t}).",
        "Seite {face}, (s, t) = ({s}, {t}).",
    ),
    e(
        "tex.cube.msg.turned",
        "Pitfall: OpenGL gives (s, t) = ({s}, {t}) here: the printed table turns this face by 180°.",
        "Falle: OpenGL ergibt hier (s, t) = ({s}, {t}): die abgedruckte Tabelle dreht diese Seite um 180°.",
    ),
    // Object-linear coordinates.
    e(
        "tex.gen.title",
        "Object-linear texture coordinates",
        "Objektlineare Texturkoordinaten",
    ),
    e("tex.gen.table", "The two planes", "Die beiden Ebenen"),
    e(
        "tex.gen.code.0",
        "P = (x, y, z) in model coordinates",
        "P = (x, y, z) in Modellkoordinaten",
    ),
    e(
        "tex.gen.code.1",
        "s ← a_s·x + b_s·y + c_s·z + d_s,  t ← a_t·x + b_t·y + c_t·z + d_t",
        "s ← a_s·x + b_s·y + c_s·z + d_s,  t ← a_t·x + b_t·y + c_t·z + d_t",
    ),
    e("tex.gen.code.2", "(s, t)", "(s, t)"),
    e(
        "tex.gen.msg.point",
        "The point is P = {p}.",
        "Der Punkt ist P = {p}.",
    ),
    e(
        "tex.gen.msg.value",
        "{name} = {sum} = {value}. |(a, b, c)|² = {len2} ≠ 1: {name} is not a distance, only proportional to one.",
        "{name} = {sum} = {value}. |(a, b, c)|² = {len2} ≠ 1: {name} ist kein Abstand, nur proportional zu einem.",
    ),
    e(
        "tex.gen.msg.distance",
        "{name} = {sum} = {value}. (a, b, c) has length 1: {name} is the signed distance of P from the plane {name} = 0.",
        "{name} = {sum} = {value}. (a, b, c) hat die Länge 1: {name} ist der vorzeichenbehaftete Abstand von P zur Ebene {name} = 0.",
    ),
    e(
        "tex.gen.msg.result",
        "(s, t) = ({s}, {t}).",
        "(s, t) = ({s}, {t}).",
    ),
    // Perspective-correct interpolation.
    e(
        "tex.persp.title",
        "Perspective-correct interpolation",
        "Perspektivisch korrekte Interpolation",
    ),
    e("tex.persp.table", "From β back to α", "Von β zurück zu α"),
    e(
        "tex.persp.code.0",
        "α ← β·z₁ / ((1−β)·z₂ + β·z₁)",
        "α ← β·z₁ / ((1−β)·z₂ + β·z₁)",
    ),
    e(
        "tex.persp.code.printed",
        "Pitfall: β = α·z₂ / ((1−α)·z₁ + α·z₂) / (α·z₂), solved for α",
        "Falle: β = α·z₂ / ((1−α)·z₁ + α·z₂) / (α·z₂), nach α aufgelöst",
    ),
    e(
        "tex.persp.code.1",
        "S ← (1−α)·S₁ + α·S₂",
        "S ← (1−α)·S₁ + α·S₂",
    ),
    e(
        "tex.persp.code.2",
        "the same: S ← ((1−β)·S₁/w₁ + β·S₂/w₂) / ((1−β)/w₁ + β/w₂)",
        "dasselbe: S ← ((1−β)·S₁/w₁ + β·S₂/w₂) / ((1−β)/w₁ + β/w₂)",
    ),
    e(
        "tex.persp.code.3",
        "affine (wrong under perspective): S ← (1−β)·S₁ + β·S₂",
        "affin (falsch bei Perspektive): S ← (1−β)·S₁ + β·S₂",
    ),
    e(
        "tex.persp.msg.alpha",
        "The point at β on the screen lies at α = {alpha} on the edge in 3D.",
        "Der Punkt bei β auf dem Bildschirm liegt bei α = {alpha} auf der Kante im Raum.",
    ),
    e(
        "tex.persp.msg.alpha_printed",
        "The printed formula, solved for α, gives α = {alpha}.",
        "Die abgedruckte Formel, nach α aufgelöst, ergibt α = {alpha}.",
    ),
    e(
        "tex.persp.msg.s",
        "The attribute there is S = {s}.",
        "Das Attribut dort ist S = {s}.",
    ),
    e(
        "tex.persp.msg.via_w",
        "Interpolating S/w and 1/w on the screen gives the same S = {s}.",
        "S/w und 1/w auf dem Bildschirm interpoliert ergibt dasselbe S = {s}.",
    ),
    e(
        "tex.persp.msg.affine",
        "Interpolated on the screen directly (affine), S would be {s}.",
        "Direkt auf dem Bildschirm interpoliert (affin) wäre S = {s}.",
    ),
    e(
        "tex.persp.msg.wrong",
        "Pitfall: the correct α is {alpha}; the extra division by α·z₂ breaks the formula (at β = 0 it does not even give α = 0).",
        "Falle: das richtige α ist {alpha}; die zusätzliche Division durch α·z₂ zerstört die Formel (bei β = 0 ergibt sie nicht einmal α = 0).",
    ),
    e(
        "tex.persp.msg.result",
        "α = {alpha}, S = {s} (affine: {affine}).",
        "α = {alpha}, S = {s} (affin: {affine}).",
    ),
];
