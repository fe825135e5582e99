//! Clipping in homogeneous clip space, before the perspective divide.
//!
//! A point `(x, y, z, w)` is inside the view volume when its six WEC
//! `w+x, w−x, w+y, w−y, w+z, w−z` (planes L, R, B, T, N, F) are all ≥ 0. Adding the two WEC of
//! one axis gives `2w ≥ 0`, so a point with `w < 0` (behind the eye) is always outside, and the
//! only point with `w = 0` that passes is `(0, 0, 0, 0)`, which is no point at all. A segment
//! is clipped parametrically (Liang–Barsky over the six planes), a triangle with
//! Sutherland–Hodgman plane by plane; only then are the vertices divided by w.
//!
//! Dividing first is wrong: `(0.5, −0.5, 0.5, −1)` divides to `(−0.5, 0.5, −0.5)`, which looks
//! inside the NDC cube although the point lies behind the eye.

use super::line::{LbKind, LbRow, liang_barsky_table};
use super::polygon::{
    PolygonFrame, ShLabels, ShLines, ShStage, dedup_ring, sh_table, sutherland_hodgman,
    trace_stages,
};
use super::{
    BitOrder, ClipError, Edge, Linear, Outcode, check_coord, ex, lerp, num_json, pt, pt_exact,
    pt_json, q,
};
use crate::i18n::Message;
use crate::rational::Rational;
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// A point in homogeneous clip space `(x, y, z, w)`.
pub type Point4 = [Rational; 4];

/// What is clipped.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Primitive {
    /// One point.
    Point(Point4),
    /// A segment from the first to the second point.
    Segment([Point4; 2]),
    /// A triangle.
    Triangle([Point4; 3]),
}

impl Primitive {
    fn vertices(&self) -> Vec<Point4> {
        match self {
            Primitive::Point(p) => vec![p.clone()],
            Primitive::Segment(s) => s.to_vec(),
            Primitive::Triangle(t) => t.to_vec(),
        }
    }

    fn name(&self) -> &'static str {
        match self {
            Primitive::Point(_) => "point",
            Primitive::Segment(_) => "segment",
            Primitive::Triangle(_) => "triangle",
        }
    }
}

/// The input of one homogeneous clipping run.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct HomogeneousInput {
    /// The primitive, in clip coordinates.
    pub primitive: Primitive,
    /// How the six-bit outcodes are written.
    #[serde(default)]
    pub bits: BitOrder,
}

impl Default for HomogeneousInput {
    /// The worked example of the lesson: a triangle that sticks out through R and T.
    fn default() -> Self {
        let v = |x: &str, y: &str, z: &str, w: &str| [q(x), q(y), q(z), q(w)];
        Self {
            primitive: Primitive::Triangle([
                v("0", "0", "0", "1"),
                v("3", "0", "1", "2"),
                v("0", "3", "1", "2"),
            ]),
            bits: BitOrder::Lrbt,
        }
    }
}

/// A clipped vertex in clip space and after the divide.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ClippedVertex {
    /// `(x, y, z, w)`.
    pub clip: Point4,
    /// `(x/w, y/w, z/w)`; `None` only for `w = 0`.
    pub ndc: Option<[Rational; 3]>,
}

/// What a canvas shows at one step.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HomogeneousFrame {
    /// The plane this step works on.
    pub plane: Option<Edge>,
    /// Segment: the parameter interval after this step.
    pub alpha_range: Option<[Rational; 2]>,
    /// Triangle: the stage, pair and output count (as for polygon clipping).
    pub polygon: Option<PolygonFrame>,
    /// True at the last step.
    pub done: bool,
}

/// A traced homogeneous clipping run.
#[derive(Debug, Clone, PartialEq)]
pub struct HomogeneousClip {
    /// The trace.
    pub trace: Trace,
    /// How outcodes are written.
    pub bits: BitOrder,
    /// The input vertices.
    pub vertices: Vec<Point4>,
    /// Their WEC `(w+x, w−x, w+y, w−y, w+z, w−z)`.
    pub wec: Vec<[Rational; 6]>,
    /// Their outcodes (bits of L, R, B, T, N, F).
    pub outcodes: Vec<Outcode>,
    /// What dividing before clipping would give for each input vertex (`None` for w = 0).
    pub divided_first: Vec<Option<[Rational; 3]>>,
    /// Segment: the Liang–Barsky table over the six planes.
    pub lb_rows: Vec<LbRow>,
    /// Segment: the final `[α_in, α_out]`.
    pub alpha_range: Option<[Rational; 2]>,
    /// Triangle: one Sutherland–Hodgman stage per plane processed.
    pub stages: Vec<ShStage<4>>,
    /// One frame per trace step.
    pub frames: Vec<HomogeneousFrame>,
    /// The clipped primitive: the point, the two endpoints or the polygon's vertices; empty
    /// when nothing is inside.
    pub clipped: Vec<ClippedVertex>,
    /// True when something is inside.
    pub visible: bool,
}

/// The six clip-space planes as linear forms in `(x, y, z, w)`.
fn planes() -> [Linear<4>; 6] {
    let (o, z, m) = (Rational::ONE, Rational::ZERO, -Rational::ONE);
    let lin = |a: [Rational; 4]| Linear { a, c: z.clone() };
    [
        lin([o.clone(), z.clone(), z.clone(), o.clone()]),
        lin([m.clone(), z.clone(), z.clone(), o.clone()]),
        lin([z.clone(), o.clone(), z.clone(), o.clone()]),
        lin([z.clone(), m.clone(), z.clone(), o.clone()]),
        lin([z.clone(), z.clone(), o.clone(), o.clone()]),
        lin([z.clone(), z.clone(), m, o]),
    ]
}

/// The six WEC of a clip-space point.
pub fn clip_space_wec(p: &Point4) -> Result<[Rational; 6], ClipError> {
    let pl = planes();
    let mut out = [Rational::ZERO; 6];
    for (o, l) in out.iter_mut().zip(&pl) {
        *o = l.eval(p)?;
    }
    Ok(out)
}

/// `(x/w, y/w, z/w)`, `None` for `w = 0`.
pub fn divide(p: &Point4) -> Result<Option<[Rational; 3]>, ClipError> {
    let w = &p[3];
    if w == Rational::ZERO {
        return Ok(None);
    }
    Ok(Some([
        p[0].checked_div(w)?,
        p[1].checked_div(w)?,
        p[2].checked_div(w)?,
    ]))
}

mod hline {
    pub const WEC: usize = 0;
    pub const POINT: usize = 1;
    pub const LB_ROW: usize = 2;
    pub const LB_REJECT: usize = 3;
    pub const LB_VISIBLE: usize = 4;
    pub const DIVIDE: usize = 13;
}

const SH_LINES: ShLines = ShLines {
    stage: 5,
    empty: 6,
    in_in: 8,
    out_in: 9,
    in_out: 10,
    out_out: 11,
    stage_end: 12,
};

fn in_cube(p: &[Rational; 3]) -> bool {
    p.iter()
        .all(|c| *c >= -Rational::ONE && *c <= Rational::ONE)
}

/// Clips a point, segment or triangle in clip space and traces every step.
///
/// JSON: `result` has `primitive`, `visible` (for a point also `inside`), `clip` (the clipped
/// vertices `[x, y, z, w]`, empty when nothing is inside), `ndc` (`[x/w, y/w, z/w]` each, null
/// for w = 0) and the exact forms `clip_exact`, `ndc_exact`. The first steps carry each
/// vertex's `wec` (six numbers) and `oc` (six bits in the chosen order); segment rows carry
/// `edge`, `p`, `q`, `ratio`, `kind`, `alpha_in`, `alpha_out`; triangle steps are those of
/// [`super::clip_polygon`] with points of four coordinates.
pub fn clip_homogeneous(input: &HomogeneousInput) -> Result<HomogeneousClip, ClipError> {
    let vertices = input.primitive.vertices();
    for (i, v) in vertices.iter().enumerate() {
        for c in v {
            check_coord(c)?;
        }
        if v.iter().all(|c| *c == Rational::ZERO) {
            return Err(ClipError::ZeroHomogeneous(i + 1));
        }
    }
    let bits = input.bits;
    let b6 = |oc: Outcode| oc.bits(bits, &Edge::CLIP_SPACE);
    let names: Vec<String> = match input.primitive {
        Primitive::Point(_) => vec!["P".into()],
        Primitive::Segment(_) => vec!["P1".into(), "P2".into()],
        Primitive::Triangle(_) => vec!["A".into(), "B".into(), "C".into()],
    };
    let wec: Vec<[Rational; 6]> = vertices
        .iter()
        .map(clip_space_wec)
        .collect::<Result<_, _>>()?;
    let outcodes: Vec<Outcode> = wec
        .iter()
        .map(|w| Outcode::from_wec(w, &Edge::CLIP_SPACE))
        .collect();
    let divided_first: Vec<Option<[Rational; 3]>> =
        vertices.iter().map(divide).collect::<Result<_, _>>()?;

    let mut wec_table = Table::new(
        "wec",
        "clip.table.wec_clip",
        &[
            ("vertex", "clip.col.point"),
            ("xyzw", "(x, y, z, w)"),
            ("l", "w+x"),
            ("r", "w−x"),
            ("b", "w+y"),
            ("t", "w−y"),
            ("n", "w+z"),
            ("f", "w−z"),
            ("oc", "clip.col.outcode"),
        ],
    );
    for ((name, v), (w, oc)) in names.iter().zip(&vertices).zip(wec.iter().zip(&outcodes)) {
        let mut cells = vec![Value::from(name.clone()), pt(v)];
        cells.extend(w.iter().map(|r| ex(r.clone())));
        cells.push(Value::from(b6(*oc)));
        wec_table.push(None, cells);
    }
    let input_json = serde_json::json!({
        "primitive": input.primitive.name(),
        "vertices": vertices.iter().map(|v| v.each_ref().map(Rational::to_f64)).collect::<Vec<_>>(),
        "bits": bits,
    });
    let main = match input.primitive {
        Primitive::Point(_) => wec_table.clone(),
        Primitive::Segment(_) => Table::new(
            "trace",
            "clip.line.table_lb",
            &[
                ("k", "k"),
                ("wec1", "wec_k(P1)"),
                ("wec2", "wec_k(P2)"),
                ("p", "p_k"),
                ("q", "q_k"),
                ("ratio", "q_k/p_k"),
                ("case", "clip.col.case"),
                ("alpha_in", "α_in"),
                ("alpha_out", "α_out"),
            ],
        ),
        Primitive::Triangle(_) => sh_table("clip.table.pairs_planes"),
    };
    let mut main = main;
    main.id = "trace".into();
    let mut trace = Trace::new("clip-homogeneous", "clip.hom.title", input_json, main);
    trace.pseudocode = (0..14).map(|i| format!("clip.hom.code.{i}")).collect();
    let mut frames = Vec::new();
    let plain = |plane: Option<Edge>| HomogeneousFrame {
        plane,
        alpha_range: None,
        polygon: None,
        done: false,
    };

    for (i, ((name, v), (w, oc))) in names
        .iter()
        .zip(&vertices)
        .zip(wec.iter().zip(&outcodes))
        .enumerate()
    {
        let mut step = Step::new(
            hline::WEC,
            Message::new("clip.hom.msg.wec")
                .arg("name", name.clone())
                .arg("p", pt(v))
                .arg("wec", pt(w))
                .arg("oc", b6(*oc))
                .arg("order", bits.letters(&Edge::CLIP_SPACE)),
        )
        .var(name, pt(v))
        .var("WEC", pt(w))
        .var("oc", b6(*oc));
        if matches!(input.primitive, Primitive::Point(_)) {
            step = step.row(i);
        }
        step.data.insert("vertex".into(), name.clone().into());
        step.data.insert("wec".into(), pt_json(w));
        step.data.insert("oc".into(), b6(*oc).into());
        trace.push(step);
        frames.push(plain(None));
    }

    let mut lb_rows = Vec::new();
    let mut alpha_range = None;
    let mut stages = Vec::new();
    let clipped_clip: Vec<Point4> = match &input.primitive {
        Primitive::Point(p) => {
            let inside = outcodes[0].is_zero();
            let key = if inside {
                "clip.hom.msg.point_inside"
            } else if p[3] <= Rational::ZERO {
                "clip.hom.msg.point_behind"
            } else {
                "clip.hom.msg.point_outside"
            };
            let mut step = Step::new(
                hline::POINT,
                Message::new(key)
                    .arg("oc", b6(outcodes[0]))
                    .arg("w", ex(p[3].clone())),
            )
            .row(0);
            step.data.insert("inside".into(), inside.into());
            trace.push(step);
            frames.push(plain(None));
            if inside { vec![p.clone()] } else { Vec::new() }
        }
        Primitive::Segment([p1, p2]) => {
            let out = liang_barsky_table(&wec[0], &wec[1], &Edge::CLIP_SPACE)?;
            let mut prev = [Rational::ZERO, Rational::ONE];
            for (row, r) in out.rows.iter().enumerate() {
                let msg = match r.kind {
                    LbKind::Entering => Message::new("clip.line.msg.lb_enter")
                        .arg("ratio", Value::from(r.ratio.clone().map(ex)))
                        .arg("old", ex(prev[0].clone()))
                        .arg("new", ex(r.alpha_in.clone())),
                    LbKind::Leaving => Message::new("clip.line.msg.lb_leave")
                        .arg("ratio", Value::from(r.ratio.clone().map(ex)))
                        .arg("old", ex(prev[1].clone()))
                        .arg("new", ex(r.alpha_out.clone())),
                    LbKind::ParallelInside => Message::new("clip.line.msg.lb_parallel_in"),
                    LbKind::ParallelOutside => Message::new("clip.line.msg.lb_parallel_out"),
                }
                .arg(
                    "edge",
                    format!("{} ({})", r.edge.symbol(), r.edge.clip_space_formula()),
                )
                .arg("w1", ex(r.wec_from.clone()))
                .arg("w2", ex(r.wec_to.clone()))
                .arg("p", ex(r.p.clone()))
                .arg("q", ex(r.q.clone()));
                let line = if r.kind == LbKind::ParallelOutside {
                    hline::LB_REJECT
                } else {
                    hline::LB_ROW
                };
                let mut step = Step::new(line, msg)
                    .var("p_k", ex(r.p.clone()))
                    .var("q_k", ex(r.q.clone()))
                    .var("q_k/p_k", Value::from(r.ratio.clone().map(ex)))
                    .var("α_in", ex(r.alpha_in.clone()))
                    .var("α_out", ex(r.alpha_out.clone()))
                    .row(row);
                let d = &mut step.data;
                d.insert("edge".into(), r.edge.symbol().into());
                d.insert("p".into(), num_json(&r.p));
                d.insert("q".into(), num_json(&r.q));
                d.insert(
                    "ratio".into(),
                    r.ratio.as_ref().map_or(serde_json::Value::Null, num_json),
                );
                d.insert(
                    "kind".into(),
                    serde_json::to_value(r.kind).unwrap_or_default(),
                );
                d.insert("alpha_in".into(), num_json(&r.alpha_in));
                d.insert("alpha_out".into(), num_json(&r.alpha_out));
                let s = trace.push(step);
                frames.push(HomogeneousFrame {
                    plane: Some(r.edge),
                    alpha_range: Some([r.alpha_in.clone(), r.alpha_out.clone()]),
                    polygon: None,
                    done: false,
                });
                trace.table.push(
                    Some(s),
                    vec![
                        Value::from(format!(
                            "{} ({})",
                            r.edge.symbol(),
                            r.edge.clip_space_formula()
                        )),
                        ex(r.wec_from.clone()),
                        ex(r.wec_to.clone()),
                        ex(r.p.clone()),
                        ex(r.q.clone()),
                        Value::from(r.ratio.clone().map(ex)),
                        Value::from(r.kind.cell()),
                        ex(r.alpha_in.clone()),
                        ex(r.alpha_out.clone()),
                    ],
                );
                prev = [r.alpha_in.clone(), r.alpha_out.clone()];
            }
            let (ai, ao) = (out.alpha_in.clone(), out.alpha_out.clone());
            alpha_range = Some([ai.clone(), ao.clone()]);
            let visible = out.visible();
            let result = if visible {
                vec![lerp(p1, p2, &ai)?, lerp(p1, p2, &ao)?]
            } else {
                Vec::new()
            };
            let msg = match (visible, out.parallel_outside) {
                (true, _) => Message::new("clip.line.msg.lb_visible")
                    .arg("ai", ex(ai.clone()))
                    .arg("ao", ex(ao.clone()))
                    .arg("p1", pt(&result[0]))
                    .arg("p2", pt(&result[1])),
                (false, Some(e)) => Message::new("clip.line.msg.lb_reject_parallel").arg(
                    "edge",
                    format!("{} ({})", e.symbol(), e.clip_space_formula()),
                ),
                (false, None) => Message::new("clip.line.msg.lb_reject_empty")
                    .arg("ai", ex(ai.clone()))
                    .arg("ao", ex(ao.clone())),
            };
            let mut step = Step::new(
                if visible {
                    hline::LB_VISIBLE
                } else {
                    hline::LB_REJECT
                },
                msg,
            )
            .var("α_in", ex(ai.clone()))
            .var("α_out", ex(ao.clone()));
            step.data.insert(
                "decision".into(),
                if visible { "visible" } else { "reject" }.into(),
            );
            trace.push(step);
            frames.push(HomogeneousFrame {
                plane: None,
                alpha_range: Some([ai, ao]),
                polygon: None,
                done: false,
            });
            lb_rows = out.rows;
            result
        }
        Primitive::Triangle(tri) => {
            let pl: Vec<(Linear<4>, Option<(usize, Rational)>)> =
                planes().into_iter().map(|l| (l, None)).collect();
            stages = sutherland_hodgman(tri.as_slice(), &pl, super::polygon::EdgeVertex::Once)?;
            let labels: Vec<String> = Edge::CLIP_SPACE
                .iter()
                .map(|e| e.symbol().to_string())
                .collect();
            let formulas: Vec<String> = Edge::CLIP_SPACE
                .iter()
                .map(|e| e.clip_space_formula().to_string())
                .collect();
            let mut poly_frames = Vec::new();
            let before = trace.steps.len();
            trace_stages(
                &mut trace,
                &mut poly_frames,
                &stages,
                &ShLabels {
                    edges: &labels,
                    formulas: &formulas,
                    lines: SH_LINES,
                },
                6,
            );
            debug_assert_eq!(trace.steps.len() - before, poly_frames.len());
            for (f, step) in poly_frames.iter().zip(&trace.steps[before..]) {
                let plane = step
                    .data
                    .get("edge")
                    .and_then(|v| v.as_str())
                    .and_then(|s| Edge::CLIP_SPACE.iter().find(|e| e.symbol() == s))
                    .copied();
                frames.push(HomogeneousFrame {
                    plane,
                    alpha_range: None,
                    polygon: Some(*f),
                    done: false,
                });
            }
            let last = stages.last().map(|s| s.output.clone()).unwrap_or_default();
            let ring = dedup_ring(&last);
            if ring.len() >= 3 { ring } else { Vec::new() }
        }
    };

    let mut clipped = Vec::with_capacity(clipped_clip.len());
    let mut ndc_table = Table::new(
        "ndc",
        "clip.table.ndc",
        &[
            ("i", "i"),
            ("clip", "(x, y, z, w)"),
            ("ndc", "(x/w, y/w, z/w)"),
        ],
    );
    for (i, c) in clipped_clip.iter().enumerate() {
        let ndc = divide(c)?;
        ndc_table.push(
            None,
            vec![Value::from(i + 1), pt(c), Value::from(ndc.as_ref().map(pt))],
        );
        clipped.push(ClippedVertex {
            clip: c.clone(),
            ndc,
        });
    }
    let visible = !clipped.is_empty();
    let ndc_values: Vec<Value> = clipped
        .iter()
        .map(|c| Value::from(c.ndc.as_ref().map(pt)))
        .collect();
    let mut step = Step::new(
        hline::DIVIDE,
        if visible {
            Message::new("clip.hom.msg.divide")
                .arg("n", clipped.len())
                .arg("ndc", Value::List(ndc_values.clone()))
        } else {
            Message::new("clip.hom.msg.nothing")
        },
    )
    .var("NDC", Value::List(ndc_values));
    step.tables.push(ndc_table.clone());
    step.data.insert("visible".into(), visible.into());
    trace.push(step);
    frames.push(HomogeneousFrame {
        plane: None,
        alpha_range: alpha_range.clone(),
        polygon: None,
        done: true,
    });

    let mut first_table = Table::new(
        "divide_first",
        "clip.table.divide_first",
        &[
            ("vertex", "clip.col.point"),
            ("w", "w"),
            ("ndc", "(x/w, y/w, z/w)"),
            ("cube", "clip.col.in_cube"),
            ("inside", "clip.col.inside"),
        ],
    );
    let mut misleading = Vec::new();
    for (((name, v), d), oc) in names
        .iter()
        .zip(&vertices)
        .zip(&divided_first)
        .zip(&outcodes)
    {
        let cube = d.as_ref().is_some_and(in_cube);
        if cube && !oc.is_zero() {
            misleading.push(name.clone());
        }
        first_table.push(
            None,
            vec![
                Value::from(name.clone()),
                ex(v[3].clone()),
                Value::from(d.as_ref().map(pt)),
                Value::from(if cube { "✓" } else { "✗" }),
                Value::from(if oc.is_zero() { "✓" } else { "✗" }),
            ],
        );
    }
    if matches!(input.primitive, Primitive::Point(_)) {
        trace.tables.push(ndc_table);
    } else {
        trace.tables.push(wec_table);
        trace.tables.push(ndc_table);
    }
    trace.tables.push(first_table);

    trace.summary.push(if visible {
        Message::new("clip.hom.sum.visible").arg("n", clipped.len())
    } else {
        Message::new("clip.hom.sum.nothing")
    });
    if !misleading.is_empty() {
        trace
            .summary
            .push(Message::new("clip.hom.sum.divide_first").arg("list", misleading.join(", ")));
    }
    if vertices.iter().any(|v| v[3] <= Rational::ZERO) {
        trace
            .summary
            .push(Message::new("clip.hom.sum.w_nonpositive"));
    }
    trace.summary.push(
        Message::new("clip.sum.bits6")
            .arg("order", bits.letters(&Edge::CLIP_SPACE))
            .arg(
                "example",
                Outcode(Edge::L.bit() | Edge::N.bit()).bits(bits, &Edge::CLIP_SPACE),
            ),
    );
    let opt_json = |o: &Option<[Rational; 3]>| o.as_ref().map_or(serde_json::Value::Null, pt_json);
    let opt_exact =
        |o: &Option<[Rational; 3]>| o.as_ref().map_or(serde_json::Value::Null, pt_exact);
    trace.result = serde_json::json!({
        "primitive": input.primitive.name(),
        "visible": visible,
        "clip": clipped.iter().map(|c| pt_json(&c.clip)).collect::<Vec<_>>(),
        "ndc": clipped.iter().map(|c| opt_json(&c.ndc)).collect::<Vec<_>>(),
        "clip_exact": clipped.iter().map(|c| pt_exact(&c.clip)).collect::<Vec<_>>(),
        "ndc_exact": clipped.iter().map(|c| opt_exact(&c.ndc)).collect::<Vec<_>>(),
        "bits": bits,
    });
    if matches!(input.primitive, Primitive::Point(_))
        && let Some(obj) = trace.result.as_object_mut()
    {
        obj.insert("inside".into(), visible.into());
    }
    if let Some([ai, ao]) = &alpha_range
        && let Some(obj) = trace.result.as_object_mut()
    {
        obj.insert("alpha_in".into(), num_json(ai));
        obj.insert("alpha_out".into(), num_json(ao));
    }
    debug_assert_eq!(frames.len(), trace.steps.len());
    Ok(HomogeneousClip {
        trace,
        bits,
        vertices,
        wec,
        outcodes,
        divided_first,
        lb_rows,
        alpha_range,
        stages,
        frames,
        clipped,
        visible,
    })
}

/// Named example inputs, including the edge cases; each key is a catalogue key.
pub fn homogeneous_presets() -> Vec<(&'static str, HomogeneousInput)> {
    let v = |x: &str, y: &str, z: &str, w: &str| [q(x), q(y), q(z), q(w)];
    let mk = |primitive| HomogeneousInput {
        primitive,
        bits: BitOrder::Lrbt,
    };
    vec![
        ("clip.preset.hom.worked", HomogeneousInput::default()),
        (
            "clip.preset.hom.point_inside",
            mk(Primitive::Point(v("0.5", "0.2", "-0.3", "1"))),
        ),
        (
            "clip.preset.hom.point_behind",
            mk(Primitive::Point(v("0.5", "-0.5", "0.5", "-1"))),
        ),
        (
            "clip.preset.hom.segment_near",
            mk(Primitive::Segment([
                v("0", "0", "0", "1"),
                v("0", "0", "-3", "1"),
            ])),
        ),
        (
            "clip.preset.hom.segment_behind",
            mk(Primitive::Segment([
                v("0.5", "0", "0", "1"),
                v("0.5", "0", "0", "-1"),
            ])),
        ),
        (
            "clip.preset.hom.triangle_inside",
            mk(Primitive::Triangle([
                v("0", "0", "0", "1"),
                v("1", "0", "0", "2"),
                v("0", "1", "0.5", "2"),
            ])),
        ),
        (
            "clip.preset.hom.triangle_outside",
            mk(Primitive::Triangle([
                v("2", "0", "0", "1"),
                v("3", "1", "0", "1"),
                v("3", "-1", "0", "2"),
            ])),
        ),
        (
            "clip.preset.hom.triangle_near",
            mk(Primitive::Triangle([
                v("0", "0", "0", "2"),
                v("0.5", "0", "-3", "1"),
                v("0", "0.5", "-2", "1"),
            ])),
        ),
        (
            "clip.preset.hom.triangle_behind",
            mk(Primitive::Triangle([
                v("0", "0", "0", "1"),
                v("0.5", "0", "0", "1"),
                v("0", "0.5", "0", "-1"),
            ])),
        ),
    ]
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::super::polygon::ShCase;
    use super::*;

    fn v(x: &str, y: &str, z: &str, w: &str) -> Point4 {
        [q(x), q(y), q(z), q(w)]
    }

    fn run(primitive: &Primitive) -> HomogeneousClip {
        clip_homogeneous(&HomogeneousInput {
            primitive: primitive.clone(),
            bits: BitOrder::Lrbt,
        })
        .unwrap()
    }

    /// Worked by hand: A = (0, 0, 0, 1), B = (3, 0, 1, 2), C = (0, 3, 1, 2).
    /// WEC(B) = (5, −1, 2, 2, 3, 1): outside R; WEC(C) = (2, 2, 5, −1, 3, 1): outside T.
    /// R (w − x: A 1, B −1, C 2): (A, B) α = 1/2, I = (1.5, 0, 0.5, 1.5); (B, C) α = 1/3,
    /// I = (2, 1, 1, 2). T (w − y: A 1, 1.5, 1, C −1): (C, A) α = 1/2, I = (0, 1.5, 0.5, 1.5);
    /// ((2, 1, 1, 2), C) α = 1/2, I = (1, 2, 1, 2).
    #[test]
    fn hand_worked_triangle() {
        let h = clip_homogeneous(&HomogeneousInput::default()).unwrap();
        assert_eq!(h.wec[1], [q("5"), q("-1"), q("2"), q("2"), q("3"), q("1")]);
        assert_eq!(
            h.outcodes[1].bits(BitOrder::Lrbt, &Edge::CLIP_SPACE),
            "010000"
        );
        assert_eq!(
            h.outcodes[2].bits(BitOrder::Lrbt, &Edge::CLIP_SPACE),
            "000100"
        );
        let clip: Vec<Point4> = h.clipped.iter().map(|c| c.clip.clone()).collect();
        assert_eq!(
            clip,
            vec![
                v("0", "1.5", "0.5", "1.5"),
                v("0", "0", "0", "1"),
                v("1.5", "0", "0.5", "1.5"),
                v("2", "1", "1", "2"),
                v("1", "2", "1", "2"),
            ]
        );
        let ndc: Vec<[Rational; 3]> = h.clipped.iter().map(|c| c.ndc.clone().unwrap()).collect();
        assert_eq!(
            ndc,
            vec![
                [q("0"), q("1"), q("1/3")],
                [q("0"), q("0"), q("0")],
                [q("1"), q("0"), q("1/3")],
                [q("1"), q("0.5"), q("0.5")],
                [q("0.5"), q("1"), q("0.5")],
            ]
        );
        assert_eq!(h.stages.len(), 6);
        assert_eq!(h.stages[1].pairs[1].alpha, Some(q("1/2")));
        assert_eq!(h.stages[1].pairs[2].alpha, Some(q("1/3")));
        assert_eq!(h.frames.len(), h.trace.steps.len());
        assert!((h.trace.result["ndc"][0][2].as_f64().unwrap() - 1.0 / 3.0).abs() < 1e-15);
        assert_eq!(h.trace.result["ndc_exact"][0][2], "1/3");
    }

    /// A point behind the eye: every pair w ± c sums to 2w < 0; dividing first would put it
    /// inside the cube.
    #[test]
    fn point_behind_the_eye() {
        let h = run(&Primitive::Point(v("0.5", "-0.5", "0.5", "-1")));
        assert!(!h.visible);
        assert_eq!(
            h.wec[0],
            [
                q("-0.5"),
                q("-1.5"),
                q("-1.5"),
                q("-0.5"),
                q("-0.5"),
                q("-1.5")
            ]
        );
        assert_eq!(h.divided_first[0], Some([q("-0.5"), q("0.5"), q("-0.5")]));
        assert!(
            h.trace
                .summary
                .iter()
                .any(|m| m.key == "clip.hom.sum.divide_first")
        );
        let h = run(&Primitive::Point(v("0.5", "0.2", "-0.3", "1")));
        assert!(h.visible);
        assert_eq!(h.trace.result["inside"], true);
    }

    /// The segment (0.5, 0, 0, 1) → (0.5, 0, 0, −1): dividing first gives (0.5, 0, 0) to
    /// (−0.5, 0, 0), all inside; clipping first keeps only α ∈ [0, 1/4]: R (w − x) has
    /// q = 0.5, p = 0.5 − (−1.5) = 2.
    #[test]
    fn segment_through_w_zero() {
        let h = run(&Primitive::Segment([
            v("0.5", "0", "0", "1"),
            v("0.5", "0", "0", "-1"),
        ]));
        assert_eq!(h.alpha_range, Some([q("0"), q("1/4")]));
        assert_eq!(h.clipped[1].clip, v("0.5", "0", "0", "0.5"));
        assert_eq!(h.clipped[1].ndc, Some([q("1"), q("0"), q("0")]));
        assert_eq!(h.clipped[0].ndc, Some([q("0.5"), q("0"), q("0")]));
    }

    #[test]
    fn triangle_behind_and_outside() {
        let h = run(&Primitive::Triangle([
            v("2", "0", "0", "1"),
            v("3", "1", "0", "1"),
            v("3", "-1", "0", "2"),
        ]));
        assert!(!h.visible);
        assert_eq!(h.trace.result["clip"], serde_json::json!([]));
        let h = run(&Primitive::Triangle([
            v("0", "0", "0", "1"),
            v("0.5", "0", "0", "1"),
            v("0", "0.5", "0", "-1"),
        ]));
        assert!(h.visible);
        for c in &h.clipped {
            assert!(c.clip[3] > Rational::ZERO);
            assert!(in_cube(&c.ndc.clone().unwrap()));
        }
    }

    /// Worked by hand: A = (0, 0, 0, 2), B = (0.5, 0, −3, 1), C = (0, 0.5, −2, 1) cross the near
    /// plane. L, R, B, T, F keep every vertex; N (w + z: A 2, B −2, C −1): (C, A) out → in,
    /// α = −1/(−1 − 2) = 1/3, I = (0, 1/3, −4/3, 4/3); (A, B) in → out, α = 2/(2 + 2) = 1/2,
    /// I = (0.25, 0, −1.5, 1.5); (B, C) out → out. After the divide: (0, 1/4, −1), (0, 0, 0),
    /// (1/6, 0, −1): both new vertices lie on the near plane z = −1.
    #[test]
    fn hand_worked_triangle_through_the_near_plane() {
        let (_, input) = homogeneous_presets()
            .into_iter()
            .find(|(k, _)| *k == "clip.preset.hom.triangle_near")
            .unwrap();
        let h = clip_homogeneous(&input).unwrap();
        assert_eq!(
            h.wec[1],
            [q("1.5"), q("0.5"), q("1"), q("1"), q("-2"), q("4")]
        );
        assert_eq!(
            h.outcodes[2].bits(BitOrder::Lrbt, &Edge::CLIP_SPACE),
            "000010"
        );
        let n = &h.stages[4];
        assert_eq!(
            n.pairs.iter().map(|p| p.case).collect::<Vec<_>>(),
            vec![ShCase::OutIn, ShCase::InOut, ShCase::OutOut]
        );
        assert_eq!(n.pairs[0].alpha, Some(q("1/3")));
        assert_eq!(n.pairs[1].alpha, Some(q("1/2")));
        let clip: Vec<Point4> = h.clipped.iter().map(|c| c.clip.clone()).collect();
        assert_eq!(
            clip,
            vec![
                v("0", "1/3", "-4/3", "4/3"),
                v("0", "0", "0", "2"),
                v("0.25", "0", "-1.5", "1.5"),
            ]
        );
        let ndc: Vec<[Rational; 3]> = h.clipped.iter().map(|c| c.ndc.clone().unwrap()).collect();
        assert_eq!(
            ndc,
            vec![
                [q("0"), q("1/4"), q("-1")],
                [q("0"), q("0"), q("0")],
                [q("1/6"), q("0"), q("-1")],
            ]
        );
    }

    #[test]
    fn zero_vertex_is_refused() {
        let e = clip_homogeneous(&HomogeneousInput {
            primitive: Primitive::Point(v("0", "0", "0", "0")),
            bits: BitOrder::Lrbt,
        })
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "vertex 1 is (0, 0, 0, 0), which is no point in homogeneous coordinates"
        );
    }

    #[test]
    fn presets_run() {
        for (key, input) in homogeneous_presets() {
            let h = clip_homogeneous(&input).unwrap();
            assert_eq!(h.frames.len(), h.trace.steps.len(), "{key}");
            assert!(
                crate::i18n::template(key, crate::Lang::De).is_some(),
                "{key}"
            );
        }
    }
}
