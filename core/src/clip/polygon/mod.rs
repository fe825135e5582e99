//! Polygon clipping after Sutherland and Hodgman, against the window (edges L, R, B, T in
//! that order) or against any convex polygon (generalised WEC with outward normals).
//!
//! Per clip edge the input list is walked pair by pair, `(S, E)` with `S` the vertex before
//! `E` (the last vertex for the first `E`). "Inside" means `wec ≥ 0`, so a vertex on the edge is
//! inside. The four cases output: in→in `E`; out→in `I, E`; in→out `I`; out→out nothing, with
//! `I = S + α (E − S)`, `α = wec(S) / (wec(S) − wec(E))`. When `S` or `E` lies exactly on the
//! edge, `I` is that vertex; it is written once, never twice.

mod area;
#[cfg(test)]
mod tests;

pub use area::{even_odd_area, self_intersection};

use crate::clip::{
    ClipError, Edge, Linear, MAX_VERTICES, Point, Window, alpha, check_coord, ex, lerp, pt,
    pt_exact, pt_json, pts, q, twice_signed_area,
};
use crate::i18n::Message;
use crate::rational::Rational;
use crate::trace::{Step, Table, Trace, Value};
use area::{covered_area, subject_is_concave};
use serde::{Deserialize, Serialize};

/// What the polygon is clipped against.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ClipRegion {
    /// The window `x_min, y_min, x_max, y_max`.
    Window([Rational; 4]),
    /// A convex polygon `Q_1 … Q_n`, in either vertex order.
    Convex(Vec<Point>),
}

/// How Sutherland–Hodgman writes an intersection that coincides with a vertex on the clip
/// edge (`wec = 0`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EdgeVertex {
    /// Once: for out → in with `wec(E) = 0` only E, for in → out with `wec(S) = 0` nothing
    /// (S is already in the list). The default.
    #[default]
    Once,
    /// As the course writes the loop: I in every out → in and in → out case, also when it
    /// is S or E, so that such a vertex appears twice in the output list. The clipped
    /// polygon (repeats removed) and its area are the same.
    Twice,
}

impl EdgeVertex {
    /// Whether this is the default (left out of the trace's input).
    pub fn is_once(&self) -> bool {
        *self == EdgeVertex::Once
    }
}

/// The input of one polygon clipping run.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PolygonClipInput {
    /// The subject polygon (convex or concave).
    pub subject: Vec<Point>,
    /// The window or convex clip polygon.
    pub clip: ClipRegion,
    /// How a vertex on a clip edge is written.
    #[serde(default, skip_serializing_if = "EdgeVertex::is_once")]
    pub on_edge: EdgeVertex,
}

impl Default for PolygonClipInput {
    /// The worked example of the lesson: a triangle sticking out of NDC on the right and at
    /// the top.
    fn default() -> Self {
        Self {
            subject: vec![[q("-0.5"), q("-0.5")], [q("2"), q("0")], [q("0"), q("2")]],
            clip: ClipRegion::Window(Window::NDC.rect()),
            on_edge: EdgeVertex::Once,
        }
    }
}

/// The vertex order of a convex clip polygon.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Orientation {
    /// Positive signed area; the outward normal of `Q_i Q_{i+1}` is `(Δy, −Δx)`.
    CounterClockwise,
    /// Negative signed area; the outward normal is `(−Δy, Δx)`.
    Clockwise,
}

/// One clip edge: its line, its outward normal and its WEC.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ClipEdge {
    /// `L`, `R`, `B`, `T`, or `Q1Q2`, ...
    pub label: String,
    /// The window edge, for a window.
    pub edge: Option<Edge>,
    /// The edge as a segment, for drawing.
    pub segment: [Point; 2],
    /// The outward normal `n` (not normalised).
    pub normal: Point,
    /// `wec(P) = −(n · (P − Q))` with `Q = segment[0]`, written out (`x + 1`, `−2x + y + 3`).
    pub formula: String,
}

impl ClipEdge {
    fn linear(&self) -> Result<Linear<2>, ClipError> {
        let [nx, ny] = &self.normal;
        let [qx, qy] = &self.segment[0];
        Ok(Linear {
            a: [-nx.clone(), -ny.clone()],
            c: nx.checked_mul(qx)?.checked_add(ny.checked_mul(qy)?)?,
        })
    }

    /// The WEC of `p` against this edge.
    pub fn wec(&self, p: &Point) -> Result<Rational, ClipError> {
        self.linear()?.eval(p)
    }
}

/// The case of one vertex pair `(S, E)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShCase {
    /// Both inside: output E.
    InIn,
    /// S outside, E inside: output I, E.
    OutIn,
    /// S inside, E outside: output I.
    InOut,
    /// Both outside: output nothing.
    OutOut,
}

impl ShCase {
    fn name(self) -> &'static str {
        match self {
            ShCase::InIn => "in_in",
            ShCase::OutIn => "out_in",
            ShCase::InOut => "in_out",
            ShCase::OutOut => "out_out",
        }
    }

    /// The case cell: a catalogue word, "in → out" or "innen → außen" in the reader's language.
    fn cell(self) -> &'static str {
        match self {
            ShCase::InIn => "clip.cell.in_in",
            ShCase::OutIn => "clip.cell.out_in",
            ShCase::InOut => "clip.cell.in_out",
            ShCase::OutOut => "clip.cell.out_out",
        }
    }
}

/// Which point a pair outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ShEmit {
    /// The intersection with the clip edge.
    I,
    /// The end vertex of the pair.
    E,
}

/// One vertex pair of one clip edge.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ShPair<const D: usize> {
    /// The start vertex S.
    pub s: [Rational; D],
    /// The end vertex E.
    pub e: [Rational; D],
    /// `wec(S)`.
    pub wec_s: Rational,
    /// `wec(E)`.
    pub wec_e: Rational,
    /// The case.
    pub case: ShCase,
    /// α of the intersection, where the pair crosses the edge.
    pub alpha: Option<Rational>,
    /// The intersection `I = S + α (E − S)`.
    pub intersection: Option<[Rational; D]>,
    /// True when `I` coincides with S or E (a vertex on the edge), so it is not written again.
    pub vertex_on_edge: bool,
    /// What this pair appends to the output list, in order.
    pub emitted: Vec<(ShEmit, [Rational; D])>,
}

/// One clip edge: its input list, the pairs and its output list.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ShStage<const D: usize> {
    /// The index of the clip edge (or plane).
    pub edge: usize,
    /// The input list.
    pub input: Vec<[Rational; D]>,
    /// The pairs, in order.
    pub pairs: Vec<ShPair<D>>,
    /// The output list.
    pub output: Vec<[Rational; D]>,
}

/// What a canvas shows at one step (one frame per trace step).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PolygonFrame {
    /// The stage (clip edge) of this step.
    pub stage: Option<usize>,
    /// The pair of this step within the stage.
    pub pair: Option<usize>,
    /// How many vertices of the stage's output list exist after this step.
    pub emitted: usize,
    /// True at the final step.
    pub done: bool,
}

/// A traced polygon clipping run.
#[derive(Debug, Clone, PartialEq)]
pub struct PolygonClip {
    /// The trace.
    pub trace: Trace,
    /// The subject polygon.
    pub subject: Vec<Point>,
    /// The clip edges in processing order.
    pub edges: Vec<ClipEdge>,
    /// The window, when clipping against one.
    pub window: Option<Window>,
    /// The vertex order of a convex clip polygon.
    pub orientation: Option<Orientation>,
    /// One stage per clip edge processed (fewer when the list became empty).
    pub stages: Vec<ShStage<2>>,
    /// One frame per trace step.
    pub frames: Vec<PolygonFrame>,
    /// The clipped polygon: the last output list with repeated consecutive vertices removed;
    /// empty when nothing with positive area is left.
    pub polygon: Vec<Point>,
    /// Its area (zero when empty).
    pub area: Rational,
}

/// One stage of Sutherland–Hodgman against the half-space `wec ≥ 0`.
pub(crate) fn sh_stage<const D: usize>(
    input: &[[Rational; D]],
    edge: usize,
    wec: &Linear<D>,
    snap: Option<&(usize, Rational)>,
    on_edge: EdgeVertex,
) -> Result<ShStage<D>, ClipError> {
    let n = input.len();
    let mut pairs = Vec::with_capacity(n);
    let mut output = Vec::new();
    for i in 0..n {
        let s = &input[(i + n - 1) % n];
        let e = &input[i];
        let (ws, we) = (wec.eval(s)?, wec.eval(e)?);
        let zero = Rational::ZERO;
        let (s_in, e_in) = (ws >= zero, we >= zero);
        let case = match (s_in, e_in) {
            (true, true) => ShCase::InIn,
            (false, true) => ShCase::OutIn,
            (true, false) => ShCase::InOut,
            (false, false) => ShCase::OutOut,
        };
        let mut pair = ShPair {
            s: s.clone(),
            e: e.clone(),
            wec_s: ws.clone(),
            wec_e: we.clone(),
            case,
            alpha: None,
            intersection: None,
            vertex_on_edge: false,
            emitted: Vec::new(),
        };
        match case {
            ShCase::InIn => pair.emitted.push((ShEmit::E, e.clone())),
            ShCase::OutOut => {}
            ShCase::OutIn | ShCase::InOut => {
                let a = alpha(&ws, &we)?;
                let mut i_pt = lerp(s, e, &a)?;
                if let Some((axis, value)) = snap {
                    debug_assert_eq!(&i_pt[*axis], value, "exact intersection lies on the edge");
                    i_pt[*axis] = value.clone();
                }
                pair.alpha = Some(a);
                pair.intersection = Some(i_pt.clone());
                let twice = on_edge == EdgeVertex::Twice;
                if case == ShCase::OutIn {
                    pair.vertex_on_edge = we == zero;
                    if !pair.vertex_on_edge || twice {
                        pair.emitted.push((ShEmit::I, i_pt));
                    }
                    pair.emitted.push((ShEmit::E, e.clone()));
                } else {
                    // With wec(S) = 0, I = S is already in the output list.
                    pair.vertex_on_edge = ws == zero;
                    if !pair.vertex_on_edge || twice {
                        pair.emitted.push((ShEmit::I, i_pt));
                    }
                }
            }
        }
        output.extend(pair.emitted.iter().map(|(_, p)| p.clone()));
        pairs.push(pair);
    }
    Ok(ShStage {
        edge,
        input: input.to_vec(),
        pairs,
        output,
    })
}

/// All stages; stops after the first empty output list.
pub(crate) fn sutherland_hodgman<const D: usize>(
    subject: &[[Rational; D]],
    planes: &[(Linear<D>, Option<(usize, Rational)>)],
    on_edge: EdgeVertex,
) -> Result<Vec<ShStage<D>>, ClipError> {
    let mut list = subject.to_vec();
    let mut stages = Vec::with_capacity(planes.len());
    for (i, (lin, snap)) in planes.iter().enumerate() {
        let stage = sh_stage(&list, i, lin, snap.as_ref(), on_edge)?;
        list.clone_from(&stage.output);
        stages.push(stage);
        if list.is_empty() {
            break;
        }
    }
    Ok(stages)
}

/// Removes repeated consecutive vertices (also last = first).
pub(crate) fn dedup_ring<const D: usize>(ring: &[[Rational; D]]) -> Vec<[Rational; D]> {
    let mut out: Vec<[Rational; D]> = Vec::with_capacity(ring.len());
    for p in ring {
        if out.last() != Some(p) {
            out.push(p.clone());
        }
    }
    while out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

/// Names for the stage tables and steps.
pub(crate) struct ShLabels<'a> {
    /// The label of each clip edge or plane.
    pub edges: &'a [String],
    /// The WEC formula of each.
    pub formulas: &'a [String],
    /// The pseudocode line keys prefix of the caller (lines 1..=8 have the same meaning).
    pub lines: ShLines,
}

/// Pseudocode line numbers of the shared Sutherland–Hodgman loop.
#[derive(Clone, Copy)]
pub(crate) struct ShLines {
    pub stage: usize,
    pub empty: usize,
    pub in_in: usize,
    pub out_in: usize,
    pub in_out: usize,
    pub out_out: usize,
    pub stage_end: usize,
}

impl ShLines {
    pub const STANDARD: Self = Self {
        stage: 1,
        empty: 2,
        in_in: 4,
        out_in: 5,
        in_out: 6,
        out_out: 7,
        stage_end: 8,
    };
}

/// Writes the steps, the trace table rows and the lists table of the stages. The main table
/// must have the columns of [`sh_table`].
pub(crate) fn trace_stages<const D: usize>(
    trace: &mut Trace,
    frames: &mut Vec<PolygonFrame>,
    stages: &[ShStage<D>],
    labels: &ShLabels<'_>,
    total_edges: usize,
) {
    let l = labels.lines;
    let mut lists = Table::new(
        "lists",
        "clip.table.lists",
        &[
            ("edge", "clip.col.edge"),
            ("input", "clip.col.input_list"),
            ("output", "clip.col.output_list"),
        ],
    );
    for (si, st) in stages.iter().enumerate() {
        let label = Value::from(labels.edges[st.edge].clone());
        let formula = labels.formulas[st.edge].clone();
        let mut input_table = Table::new(
            "input",
            "clip.col.input_list",
            &[("i", "i"), ("vertex", "clip.col.point")],
        );
        for (i, p) in st.input.iter().enumerate() {
            input_table.push(None, vec![Value::from(i + 1), pt(p)]);
        }
        let mut step = Step::new(
            l.stage,
            Message::new("clip.sh.msg.stage")
                .arg("edge", label.clone())
                .arg("formula", formula.clone())
                .arg("n", st.input.len())
                .arg("list", pts(&st.input)),
        )
        .var("k", label.clone())
        .var("wec", formula.clone())
        .var("clip.sh.var.input", pts(&st.input));
        step.tables.push(input_table);
        step.data.insert("edge".into(), label.to_string().into());
        step.data.insert(
            "input".into(),
            serde_json::Value::Array(st.input.iter().map(pt_json).collect()),
        );
        trace.push(step);
        frames.push(PolygonFrame {
            stage: Some(si),
            pair: None,
            emitted: 0,
            done: false,
        });
        let mut emitted = 0usize;
        for (pi, pair) in st.pairs.iter().enumerate() {
            let (line, key) = match (pair.case, pair.vertex_on_edge) {
                (ShCase::InIn, _) => (l.in_in, "clip.sh.msg.in_in"),
                (ShCase::OutIn, false) => (l.out_in, "clip.sh.msg.out_in"),
                (ShCase::OutIn, true) if pair.emitted.len() == 2 => {
                    (l.out_in, "clip.sh.msg.out_in_on_edge_twice")
                }
                (ShCase::OutIn, true) => (l.out_in, "clip.sh.msg.out_in_on_edge"),
                (ShCase::InOut, false) => (l.in_out, "clip.sh.msg.in_out"),
                (ShCase::InOut, true) if !pair.emitted.is_empty() => {
                    (l.in_out, "clip.sh.msg.in_out_on_edge_twice")
                }
                (ShCase::InOut, true) => (l.in_out, "clip.sh.msg.in_out_on_edge"),
                (ShCase::OutOut, _) => (l.out_out, "clip.sh.msg.out_out"),
            };
            emitted += pair.emitted.len();
            let out_value = if pair.emitted.is_empty() {
                Value::None
            } else {
                Value::List(
                    pair.emitted
                        .iter()
                        .map(|(k, p)| {
                            Value::from(format!(
                                "{} = {}",
                                match k {
                                    ShEmit::I => "I",
                                    ShEmit::E => "E",
                                },
                                pt(p)
                            ))
                        })
                        .collect(),
                )
            };
            let mut msg = Message::new(key)
                .arg("edge", label.clone())
                .arg("s", pt(&pair.s))
                .arg("e", pt(&pair.e))
                .arg("ws", ex(pair.wec_s.clone()))
                .arg("we", ex(pair.wec_e.clone()));
            if let (Some(a), Some(ip)) = (pair.alpha.clone(), pair.intersection.clone()) {
                msg = msg.arg("alpha", ex(a)).arg("i", pt(&ip));
            }
            let row = trace.table.rows.len();
            let mut step = Step::new(line, msg)
                .var("S", pt(&pair.s))
                .var("E", pt(&pair.e))
                .var("wec(S)", ex(pair.wec_s.clone()))
                .var("wec(E)", ex(pair.wec_e.clone()))
                .var("α", Value::from(pair.alpha.clone().map(ex)))
                .var("I", Value::from(pair.intersection.as_ref().map(pt)))
                .var(
                    "clip.sh.var.output",
                    pts(&st.output[..emitted.min(st.output.len())]),
                )
                .row(row);
            let d = &mut step.data;
            d.insert("edge".into(), label.to_string().into());
            d.insert("s".into(), pt_json(&pair.s));
            d.insert("e".into(), pt_json(&pair.e));
            d.insert("case".into(), pair.case.name().into());
            d.insert(
                "emitted".into(),
                serde_json::Value::Array(pair.emitted.iter().map(|(_, p)| pt_json(p)).collect()),
            );
            let s = trace.push(step);
            trace.table.push(
                Some(s),
                vec![
                    label.clone(),
                    pt(&pair.s),
                    pt(&pair.e),
                    ex(pair.wec_s.clone()),
                    ex(pair.wec_e.clone()),
                    Value::from(pair.case.cell()),
                    Value::from(pair.alpha.clone().map(ex)),
                    Value::from(pair.intersection.as_ref().map(pt)),
                    out_value,
                ],
            );
            frames.push(PolygonFrame {
                stage: Some(si),
                pair: Some(pi),
                emitted,
                done: false,
            });
        }
        let mut output_table = Table::new(
            "output",
            "clip.col.output_list",
            &[("i", "i"), ("vertex", "clip.col.point")],
        );
        for (i, p) in st.output.iter().enumerate() {
            output_table.push(None, vec![Value::from(i + 1), pt(p)]);
        }
        let mut step = Step::new(
            l.stage_end,
            Message::new("clip.sh.msg.stage_end")
                .arg("edge", label.clone())
                .arg("n", st.output.len())
                .arg("list", pts(&st.output)),
        )
        .var("clip.sh.var.output", pts(&st.output));
        step.tables.push(output_table);
        step.data.insert("edge".into(), label.to_string().into());
        step.data.insert(
            "output".into(),
            serde_json::Value::Array(st.output.iter().map(pt_json).collect()),
        );
        let s = trace.push(step);
        frames.push(PolygonFrame {
            stage: Some(si),
            pair: None,
            emitted: st.output.len(),
            done: false,
        });
        lists.push(Some(s), vec![label, pts(&st.input), pts(&st.output)]);
        if st.output.is_empty() && st.edge + 1 < total_edges {
            let mut step = Step::new(
                l.empty,
                Message::new("clip.sh.msg.empty")
                    .arg("edge", Value::from(labels.edges[st.edge + 1].clone())),
            );
            step.data.insert(
                "edge".into(),
                serde_json::json!(labels.edges[st.edge + 1].clone()),
            );
            trace.push(step);
            frames.push(PolygonFrame {
                stage: Some(si),
                pair: None,
                emitted: 0,
                done: false,
            });
        }
    }
    trace.tables.push(lists);
}

/// The columns of the main Sutherland–Hodgman table.
pub(crate) fn sh_table(title: &str) -> Table {
    Table::new(
        "trace",
        title,
        &[
            ("edge", "clip.col.edge"),
            ("s", "S"),
            ("e", "E"),
            ("wec_s", "wec(S)"),
            ("wec_e", "wec(E)"),
            ("case", "clip.col.case"),
            ("alpha", "α"),
            ("i", "I"),
            ("output", "clip.col.output"),
        ],
    )
}

/// A linear form `a·x + b·y + c` written out, for example `−2x + y + 3`.
pub(crate) fn linear_formula(coef: &[Rational], names: &[&str], c: Rational) -> String {
    let mut s = String::new();
    for (a, name) in coef.iter().zip(names) {
        if *a == Rational::ZERO {
            continue;
        }
        let mag = if a.abs() == Rational::ONE {
            String::new()
        } else {
            ex(a.abs()).to_string()
        };
        if s.is_empty() {
            if *a < Rational::ZERO {
                s.push('−');
            }
        } else {
            s.push_str(if *a < Rational::ZERO { " − " } else { " + " });
        }
        s.push_str(&mag);
        s.push_str(name);
    }
    if c != Rational::ZERO || s.is_empty() {
        if s.is_empty() {
            s = ex(c).to_string();
        } else {
            s.push_str(if c < Rational::ZERO { " − " } else { " + " });
            s.push_str(&ex(c.abs()).to_string());
        }
    }
    s
}

fn window_edges(w: &Window) -> Vec<ClipEdge> {
    let (x0, y0, x1, y1) = (
        w.x_min.clone(),
        w.y_min.clone(),
        w.x_max.clone(),
        w.y_max.clone(),
    );
    let z = Rational::ZERO;
    let one = Rational::ONE;
    let mk = |edge: Edge, segment: [Point; 2], normal: Point| ClipEdge {
        label: edge.symbol().to_string(),
        edge: Some(edge),
        segment,
        normal,
        formula: w.wec_formula(edge),
    };
    vec![
        mk(
            Edge::L,
            [[x0.clone(), y1.clone()], [x0.clone(), y0.clone()]],
            [-one.clone(), z.clone()],
        ),
        mk(
            Edge::R,
            [[x1.clone(), y0.clone()], [x1.clone(), y1.clone()]],
            [one.clone(), z.clone()],
        ),
        mk(
            Edge::B,
            [[x0.clone(), y0.clone()], [x1.clone(), y0]],
            [z.clone(), -one.clone()],
        ),
        mk(Edge::T, [[x1, y1.clone()], [x0, y1]], [z, one]),
    ]
}

/// Checks a convex clip polygon and returns its edges with outward normals.
fn convex_edges(poly: &[Point]) -> Result<(Vec<ClipEdge>, Orientation, Rational), ClipError> {
    let n = poly.len();
    if n < 3 {
        return Err(ClipError::TooFewVertices {
            what: "clip polygon",
            count: n,
        });
    }
    if n > MAX_VERTICES {
        return Err(ClipError::TooManyVertices {
            what: "clip polygon",
            count: n,
        });
    }
    for p in poly {
        check_coord(&p[0])?;
        check_coord(&p[1])?;
    }
    for i in 0..n {
        for j in i + 1..n {
            if poly[i] == poly[j] {
                return Err(ClipError::RepeatedClipVertex {
                    first: i + 1,
                    second: j + 1,
                    point: pt(&poly[i]).to_string(),
                });
            }
        }
    }
    let area2 = twice_signed_area(poly)?;
    if area2 == Rational::ZERO {
        return Err(ClipError::CollinearClipPolygon);
    }
    let orientation = if area2 > Rational::ZERO {
        Orientation::CounterClockwise
    } else {
        Orientation::Clockwise
    };
    let mut edges = Vec::with_capacity(n);
    for i in 0..n {
        let (a, b) = (poly[i].clone(), poly[(i + 1) % n].clone());
        let dx = b[0].checked_sub(&a[0])?;
        let dy = b[1].checked_sub(&a[1])?;
        let normal = match orientation {
            Orientation::CounterClockwise => [dy, -dx],
            Orientation::Clockwise => [-dy, dx],
        };
        let mut edge = ClipEdge {
            label: format!("Q{}Q{}", i + 1, (i + 1) % n + 1),
            edge: None,
            segment: [a, b],
            normal,
            formula: String::new(),
        };
        let lin = edge.linear()?;
        edge.formula = linear_formula(&lin.a, &["x", "y"], lin.c.clone());
        for (j, p) in poly.iter().enumerate() {
            if lin.eval(p)? < Rational::ZERO {
                return Err(ClipError::NotConvex {
                    vertex: j + 1,
                    edge_from: i + 1,
                    edge_to: (i + 1) % n + 1,
                });
            }
        }
        edges.push(edge);
    }
    Ok((edges, orientation, area2))
}

/// Pseudocode line numbers of the polygon trace.
mod poly_line {
    pub const SETUP: usize = 0;
    pub const RESULT: usize = 9;
}

/// Clips the subject polygon against the window or convex polygon and traces every step.
///
/// JSON: `result.polygon` is `[[x, y], ...]` (empty when nothing is left), with
/// `polygon_exact`, `area`, `area_exact` and `stages` (`edge`, `input`, `output` per clip
/// edge). Steps carry `edge`; a stage's first step its `input` list, its last its `output`
/// list; each pair step `s`, `e`, `case` (`in_in`, `out_in`, `in_out`, `out_out`) and
/// `emitted` (the points it appends).
pub fn clip_polygon(input: &PolygonClipInput) -> Result<PolygonClip, ClipError> {
    let n = input.subject.len();
    if n < 3 {
        return Err(ClipError::TooFewVertices {
            what: "polygon",
            count: n,
        });
    }
    if n > MAX_VERTICES {
        return Err(ClipError::TooManyVertices {
            what: "polygon",
            count: n,
        });
    }
    for p in &input.subject {
        check_coord(&p[0])?;
        check_coord(&p[1])?;
    }
    let (edges, window, orientation, clip_area2) = match &input.clip {
        ClipRegion::Window(rect) => {
            let w = Window::new(rect.clone())?;
            (window_edges(&w), Some(w), None, None)
        }
        ClipRegion::Convex(poly) => {
            let (edges, o, a2) = convex_edges(poly)?;
            (edges, None, Some(o), Some(a2))
        }
    };
    let mut input_json = serde_json::json!({
        "subject": input.subject.iter().map(|p| p.each_ref().map(Rational::to_f64)).collect::<Vec<_>>(),
        "clip": match &input.clip {
            ClipRegion::Window(r) => serde_json::json!({"window": r.each_ref().map(Rational::to_f64)}),
            ClipRegion::Convex(p) => serde_json::json!({
                "convex": p.iter().map(|p| p.each_ref().map(Rational::to_f64)).collect::<Vec<_>>()
            }),
        },
    });
    if !input.on_edge.is_once() {
        input_json["on_edge"] = serde_json::json!(input.on_edge);
    }
    let mut trace = Trace::new(
        "clip-polygon",
        "clip.poly.title",
        input_json,
        sh_table("clip.table.pairs"),
    );
    trace.pseudocode = (0..10).map(|i| format!("clip.poly.code.{i}")).collect();
    let mut frames = Vec::new();

    // Set-up step: the clip edges.
    let mut edge_table = Table::new(
        "edges",
        "clip.table.edges",
        &[
            ("edge", "clip.col.edge"),
            ("from", "clip.col.from"),
            ("to", "clip.col.to"),
            ("normal", "clip.col.normal"),
            ("wec", "wec(P)"),
        ],
    );
    for e in &edges {
        edge_table.push(
            None,
            vec![
                Value::from(e.label.clone()),
                pt(&e.segment[0]),
                pt(&e.segment[1]),
                pt(&e.normal),
                Value::from(e.formula.clone()),
            ],
        );
    }
    let setup_msg = match (&window, orientation) {
        (Some(w), _) => Message::new("clip.poly.msg.window")
            .arg("x_min", ex(w.x_min.clone()))
            .arg("x_max", ex(w.x_max.clone()))
            .arg("y_min", ex(w.y_min.clone()))
            .arg("y_max", ex(w.y_max.clone())),
        (None, Some(Orientation::CounterClockwise)) => Message::new("clip.poly.msg.ccw")
            .arg("n", edges.len())
            .arg("area2", ex(clip_area2.unwrap_or(Rational::ZERO))),
        (None, _) => Message::new("clip.poly.msg.cw")
            .arg("n", edges.len())
            .arg("area2", ex(clip_area2.unwrap_or(Rational::ZERO))),
    };
    let mut step =
        Step::new(poly_line::SETUP, setup_msg).var("clip.sh.var.subject", pts(&input.subject));
    step.tables.push(edge_table.clone());
    if let Some(o) = orientation {
        step.data.insert(
            "orientation".into(),
            serde_json::to_value(o).unwrap_or_default(),
        );
    }
    trace.push(step);
    frames.push(PolygonFrame {
        stage: None,
        pair: None,
        emitted: 0,
        done: false,
    });
    trace.tables.push(edge_table);

    let planes: Vec<(Linear<2>, Option<(usize, Rational)>)> = edges
        .iter()
        .map(|e| {
            let snap = match (e.edge, &window) {
                (Some(edge), Some(w)) => w
                    .edge_value(edge)
                    .map(|v| (usize::from(matches!(edge, Edge::B | Edge::T)), v)),
                _ => None,
            };
            e.linear().map(|l| (l, snap))
        })
        .collect::<Result<_, _>>()?;
    let stages = sutherland_hodgman(&input.subject, &planes, input.on_edge)?;
    let labels: Vec<String> = edges.iter().map(|e| e.label.clone()).collect();
    let formulas: Vec<String> = edges.iter().map(|e| e.formula.clone()).collect();
    trace_stages(
        &mut trace,
        &mut frames,
        &stages,
        &ShLabels {
            edges: &labels,
            formulas: &formulas,
            lines: ShLines::STANDARD,
        },
        edges.len(),
    );

    let last = stages.last().map(|s| s.output.clone()).unwrap_or_default();
    let cleaned = dedup_ring(&last);
    let area2 = if cleaned.len() >= 3 {
        twice_signed_area(&cleaned)?
    } else {
        Rational::ZERO
    };
    // A self-intersecting subject (a bow tie has signed area 0) is measured by the area it
    // covers; a simple one by its signed area, which is the same number then.
    let crossing = self_intersection(&input.subject)?;
    let (area, rounded) = if crossing.is_some() {
        covered_area(&cleaned)?
    } else {
        let area = area2.checked_div(Rational::int(2))?;
        (if area < Rational::ZERO { -area } else { area }, false)
    };
    let (polygon, key) = if last.is_empty() {
        (Vec::new(), "clip.poly.msg.result_empty")
    } else if area == Rational::ZERO {
        (Vec::new(), "clip.poly.msg.result_degenerate")
    } else if cleaned.len() < last.len() {
        (cleaned.clone(), "clip.poly.msg.result_dedup")
    } else {
        (cleaned.clone(), "clip.poly.msg.result")
    };
    let mut step = Step::new(
        poly_line::RESULT,
        Message::new(key)
            .arg("n", polygon.len())
            .arg("removed", last.len() - cleaned.len())
            .arg("list", pts(&polygon))
            .arg("area", ex(area.clone())),
    )
    .var("clip.sh.var.output", pts(&polygon))
    .var("A", ex(area.clone()));
    step.data.insert(
        "polygon".into(),
        serde_json::Value::Array(polygon.iter().map(pt_json).collect()),
    );
    trace.push(step);
    frames.push(PolygonFrame {
        stage: stages.len().checked_sub(1),
        pair: None,
        emitted: last.len(),
        done: true,
    });

    trace.summary.push(if polygon.is_empty() {
        Message::new("clip.poly.sum.empty")
    } else {
        Message::new("clip.poly.sum.polygon")
            .arg("n", polygon.len())
            .arg("list", pts(&polygon))
            .arg("area", ex(area.clone()))
    });
    if let Some(o) = orientation {
        trace.summary.push(Message::new(match o {
            Orientation::CounterClockwise => "clip.poly.sum.ccw",
            Orientation::Clockwise => "clip.poly.sum.cw",
        }));
    }
    if let Some((i, j)) = crossing {
        let n = input.subject.len();
        trace.summary.push(
            Message::new("clip.poly.sum.self_intersecting")
                .arg("i", i)
                .arg("i1", i % n + 1)
                .arg("j", j)
                .arg("j1", j % n + 1),
        );
        if rounded && !polygon.is_empty() {
            trace
                .summary
                .push(Message::new("clip.poly.sum.area_rounded"));
        }
    } else if !polygon.is_empty() && subject_is_concave(&input.subject)? {
        trace.summary.push(Message::new("clip.poly.sum.concave"));
    }
    trace.result = serde_json::json!({
        "polygon": polygon.iter().map(pt_json).collect::<Vec<_>>(),
        "polygon_exact": polygon.iter().map(pt_exact).collect::<Vec<_>>(),
        "area": area.to_f64(),
        "area_exact": area.to_string(),
        "orientation": orientation,
        "stages": stages.iter().map(|s| serde_json::json!({
            "edge": labels[s.edge],
            "input": s.input.iter().map(pt_json).collect::<Vec<_>>(),
            "output": s.output.iter().map(pt_json).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    });
    Ok(PolygonClip {
        trace,
        subject: input.subject.clone(),
        edges,
        window,
        orientation,
        stages,
        frames,
        polygon,
        area,
    })
}

/// Named example inputs, including the edge cases; each key is a catalogue key.
pub fn polygon_presets() -> Vec<(&'static str, PolygonClipInput)> {
    let p = |x: &str, y: &str| [q(x), q(y)];
    let ndc = || ClipRegion::Window(Window::NDC.rect());
    let mk = |subject: Vec<Point>, clip: ClipRegion| PolygonClipInput {
        subject,
        clip,
        on_edge: EdgeVertex::Once,
    };
    let hexagon = vec![
        p("1", "0"),
        p("0.5", "1"),
        p("-0.5", "1"),
        p("-1", "0"),
        p("-0.5", "-1"),
        p("0.5", "-1"),
    ];
    let mut hexagon_cw = hexagon.clone();
    hexagon_cw.reverse();
    vec![
        ("clip.preset.poly.worked", PolygonClipInput::default()),
        (
            "clip.preset.poly.inside",
            mk(
                vec![p("-0.5", "-0.5"), p("0.5", "-0.5"), p("0", "0.5")],
                ndc(),
            ),
        ),
        (
            "clip.preset.poly.outside",
            mk(vec![p("2", "2"), p("3", "2"), p("3", "3")], ndc()),
        ),
        (
            "clip.preset.poly.covers",
            mk(
                vec![p("-2", "-2"), p("2", "-2"), p("2", "2"), p("-2", "2")],
                ndc(),
            ),
        ),
        (
            "clip.preset.poly.concave",
            mk(
                vec![
                    p("-1.5", "2"),
                    p("-1.5", "0"),
                    p("-0.5", "0"),
                    p("-0.5", "1.5"),
                    p("0.5", "1.5"),
                    p("0.5", "0"),
                    p("1.5", "0"),
                    p("1.5", "2"),
                ],
                ndc(),
            ),
        ),
        (
            "clip.preset.poly.on_edges",
            mk(
                vec![p("-1", "-1"), p("1", "0"), p("0", "1"), p("-1", "0.5")],
                ndc(),
            ),
        ),
        (
            "clip.preset.poly.repeated",
            mk(
                vec![
                    p("0", "0"),
                    p("2", "0"),
                    p("2", "0"),
                    p("0", "2"),
                    p("0", "0"),
                ],
                ndc(),
            ),
        ),
        (
            "clip.preset.poly.touching",
            mk(vec![p("1", "-0.5"), p("2", "-0.5"), p("1", "0.5")], ndc()),
        ),
        (
            "clip.preset.poly.window",
            mk(
                vec![p("0", "3"), p("4", "-1"), p("8", "3"), p("4", "7")],
                ClipRegion::Window([q("1"), q("1"), q("7"), q("5")]),
            ),
        ),
        (
            "clip.preset.poly.convex_ccw",
            mk(
                vec![p("-1.5", "-0.5"), p("1.5", "-0.5"), p("0", "1.5")],
                ClipRegion::Convex(hexagon),
            ),
        ),
        (
            "clip.preset.poly.convex_cw",
            mk(
                vec![p("-1.5", "-0.5"), p("1.5", "-0.5"), p("0", "1.5")],
                ClipRegion::Convex(hexagon_cw),
            ),
        ),
        (
            "clip.preset.poly.convex_triangle",
            mk(
                vec![p("0", "0"), p("4", "0"), p("4", "4"), p("0", "4")],
                ClipRegion::Convex(vec![p("1", "-1"), p("5", "3"), p("-1", "3")]),
            ),
        ),
    ]
}
