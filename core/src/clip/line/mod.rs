//! Line clipping against a window: the outcode algorithm (Cohen–Sutherland with window edge
//! coordinates) and the parametric Liang–Barsky algorithm.
//!
//! Both run on exact numbers and give the same visible part. The outcode algorithm visits the
//! edges L, R, B, T once each: trivial reject (`oc1 AND oc2 ≠ 0`)? trivial accept
//! (`oc1 OR oc2 = 0`)? otherwise the endpoint outside this edge (if any) is moved to the edge
//! with `α = wec(P1) / (wec(P1) − wec(P2))`. Liang–Barsky writes the table
//! `p_k = wec_k(P1) − wec_k(P2)`, `q_k = wec_k(P1)`, `q_k/p_k` and keeps the parameter
//! interval `[α_in, α_out]`.

#[cfg(test)]
mod tests;

use crate::clip::{
    BitOrder, ClipError, Edge, Outcode, Point, Region, Window, alpha, ex, lerp, num_json, pt,
    pt_exact, pt_json, q,
};
use crate::i18n::Message;
use crate::rational::Rational;
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// Which line clipping algorithm runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LineMethod {
    /// Outcodes with window edge coordinates (Cohen–Sutherland), edges L, R, B, T.
    #[default]
    Outcode,
    /// The parametric algorithm of Liang and Barsky.
    LiangBarsky,
}

/// The input of one line clipping run.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct LineClipInput {
    /// The window `x_min, y_min, x_max, y_max`.
    pub window: [Rational; 4],
    /// The start point P1.
    pub from: Point,
    /// The end point P2.
    pub to: Point,
    /// The algorithm.
    #[serde(default)]
    pub method: LineMethod,
    /// How outcodes are written.
    #[serde(default)]
    pub bits: BitOrder,
}

impl Default for LineClipInput {
    /// The worked example of the lesson: NDC, P1 = (−2, −0.5), P2 = (2, 1.5).
    fn default() -> Self {
        Self {
            window: Window::NDC.rect(),
            from: [q("-2"), q("-0.5")],
            to: [q("2"), q("1.5")],
            method: LineMethod::Outcode,
            bits: BitOrder::Lrbt,
        }
    }
}

/// Whether the visible part is known yet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LineStatus {
    /// Still being clipped.
    Open,
    /// The current segment is the visible part.
    Accepted,
    /// Nothing is visible.
    Rejected,
}

impl LineStatus {
    fn name(self) -> &'static str {
        match self {
            LineStatus::Open => "open",
            LineStatus::Accepted => "accepted",
            LineStatus::Rejected => "rejected",
        }
    }
}

/// What a canvas shows at one step (one frame per trace step).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LineFrame {
    /// The current start point (moved by earlier clips).
    pub from: Point,
    /// The current end point.
    pub to: Point,
    /// The outcode of `from`.
    pub oc_from: Outcode,
    /// The outcode of `to`.
    pub oc_to: Outcode,
    /// The edge this step tests or clips against.
    pub edge: Option<Edge>,
    /// The points computed in this step (an α-clip, or `P(α_in)` and `P(α_out)`).
    pub new_points: [Option<Point>; 2],
    /// Liang–Barsky: the parameter interval `[α_in, α_out]` after this step.
    pub alpha_range: Option<[Rational; 2]>,
    /// The decision so far.
    pub status: LineStatus,
}

/// What the outcode algorithm decides at one edge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutcodeDecision {
    /// `oc1 AND oc2 ≠ 0`: both ends outside one edge.
    TrivialReject,
    /// `oc1 OR oc2 = 0`: both ends inside.
    TrivialAccept,
    /// P1 is outside this edge and is moved onto it.
    ClipFrom,
    /// P2 is outside this edge and is moved onto it.
    ClipTo,
    /// Neither end is outside this edge.
    NothingToClip,
}

impl OutcodeDecision {
    fn name(self) -> &'static str {
        match self {
            OutcodeDecision::TrivialReject => "trivial_reject",
            OutcodeDecision::TrivialAccept => "trivial_accept",
            OutcodeDecision::ClipFrom => "clip_p1",
            OutcodeDecision::ClipTo => "clip_p2",
            OutcodeDecision::NothingToClip => "nothing_to_clip",
        }
    }

    fn cell(self) -> &'static str {
        match self {
            OutcodeDecision::TrivialReject => "AND ≠ 0 ⇒ ✗",
            OutcodeDecision::TrivialAccept => "OR = 0 ⇒ ✓",
            OutcodeDecision::ClipFrom => "P1 ← P(α)",
            OutcodeDecision::ClipTo => "P2 ← P(α)",
            OutcodeDecision::NothingToClip => "—",
        }
    }
}

/// One visit of the outcode algorithm: the tests at one edge and the α-clip it leads to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OutcodeStep {
    /// The edge, `None` for the final test after T.
    pub edge: Option<Edge>,
    /// P1 before this visit.
    pub from: Point,
    /// P2 before this visit.
    pub to: Point,
    /// Outcode of P1 before this visit.
    pub oc_from: Outcode,
    /// Outcode of P2 before this visit.
    pub oc_to: Outcode,
    /// The decision.
    pub decision: OutcodeDecision,
    /// `wec_e(P1)` and `wec_e(P2)` for this edge.
    pub wec: Option<[Rational; 2]>,
    /// α of the clip.
    pub alpha: Option<Rational>,
    /// The new endpoint, exactly on the edge.
    pub new_point: Option<Point>,
    /// The outcode of the new endpoint.
    pub new_outcode: Option<Outcode>,
}

/// How an edge bounds the parameter interval in Liang–Barsky.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LbKind {
    /// `p < 0`: the line enters the inside of this edge; `q/p` is a candidate for `α_in`.
    Entering,
    /// `p > 0`: the line leaves; `q/p` is a candidate for `α_out`.
    Leaving,
    /// `p = 0, q ≥ 0`: parallel to the edge, on its inner side: no bound.
    ParallelInside,
    /// `p = 0, q < 0`: parallel and outside: nothing is visible.
    ParallelOutside,
}

impl LbKind {
    fn name(self) -> &'static str {
        match self {
            LbKind::Entering => "entering",
            LbKind::Leaving => "leaving",
            LbKind::ParallelInside => "parallel_inside",
            LbKind::ParallelOutside => "parallel_outside",
        }
    }

    /// The case cell (entering and leaving as catalogue words in the reader's language).
    pub(crate) fn cell(self) -> &'static str {
        match self {
            LbKind::Entering => "clip.cell.entering",
            LbKind::Leaving => "clip.cell.leaving",
            LbKind::ParallelInside => "p = 0, q ≥ 0",
            LbKind::ParallelOutside => "p = 0, q < 0 ⇒ ✗",
        }
    }
}

/// One row of the Liang–Barsky table.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LbRow {
    /// The edge (or clip-space plane) k.
    pub edge: Edge,
    /// `wec_k(P1)`.
    pub wec_from: Rational,
    /// `wec_k(P2)`.
    pub wec_to: Rational,
    /// `p_k = wec_k(P1) − wec_k(P2)`.
    pub p: Rational,
    /// `q_k = wec_k(P1)`.
    pub q: Rational,
    /// `q_k / p_k`, `None` where `p_k = 0`.
    pub ratio: Option<Rational>,
    /// Entering, leaving or parallel.
    pub kind: LbKind,
    /// `α_in` after this row.
    pub alpha_in: Rational,
    /// `α_out` after this row.
    pub alpha_out: Rational,
}

/// The outcome of the Liang–Barsky table.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct LbOutcome {
    pub rows: Vec<LbRow>,
    pub alpha_in: Rational,
    pub alpha_out: Rational,
    /// The first edge with `p = 0, q < 0`.
    pub parallel_outside: Option<Edge>,
}

impl LbOutcome {
    pub fn visible(&self) -> bool {
        self.parallel_outside.is_none() && self.alpha_in <= self.alpha_out
    }
}

/// The Liang–Barsky table from the WEC of both endpoints (any number of edges or planes).
pub(crate) fn liang_barsky_table(
    wec_from: &[Rational],
    wec_to: &[Rational],
    edges: &[Edge],
) -> Result<LbOutcome, ClipError> {
    let mut alpha_in = Rational::ZERO;
    let mut alpha_out = Rational::ONE;
    let mut parallel_outside = None;
    let mut rows = Vec::with_capacity(edges.len());
    for ((w1, w2), edge) in wec_from.iter().zip(wec_to).zip(edges) {
        let p = w1.checked_sub(w2)?;
        let qk = w1;
        let (ratio, kind) = if p == Rational::ZERO {
            if qk < Rational::ZERO {
                parallel_outside.get_or_insert(*edge);
                (None, LbKind::ParallelOutside)
            } else {
                (None, LbKind::ParallelInside)
            }
        } else {
            let r = qk.checked_div(&p)?;
            if p < Rational::ZERO {
                alpha_in = alpha_in.max(r.clone());
                (Some(r), LbKind::Entering)
            } else {
                alpha_out = alpha_out.min(r.clone());
                (Some(r), LbKind::Leaving)
            }
        };
        rows.push(LbRow {
            edge: *edge,
            wec_from: w1.clone(),
            wec_to: w2.clone(),
            p,
            q: qk.clone(),
            ratio,
            kind,
            alpha_in: alpha_in.clone(),
            alpha_out: alpha_out.clone(),
        });
    }
    Ok(LbOutcome {
        rows,
        alpha_in,
        alpha_out,
        parallel_outside,
    })
}

/// A traced line clipping run.
#[derive(Debug, Clone, PartialEq)]
pub struct LineClip {
    /// The trace.
    pub trace: Trace,
    /// The window.
    pub window: Window,
    /// The algorithm that ran.
    pub method: LineMethod,
    /// How outcodes are written.
    pub bits: BitOrder,
    /// The nine outcode regions, for the canvas.
    pub regions: Vec<Region>,
    /// One frame per trace step.
    pub frames: Vec<LineFrame>,
    /// The outcode algorithm's visits (empty for Liang–Barsky).
    pub outcode_steps: Vec<OutcodeStep>,
    /// The Liang–Barsky table (empty for the outcode algorithm).
    pub lb_rows: Vec<LbRow>,
    /// Liang–Barsky: the final `[α_in, α_out]`.
    pub alpha_range: Option<[Rational; 2]>,
    /// The visible part from P1's side to P2's side; `None` when nothing is visible. A segment
    /// that only touches the window in one point gives that point twice.
    pub visible: Option<[Point; 2]>,
}

/// Pseudocode lines of the outcode algorithm.
mod oc_line {
    pub const INIT: usize = 0;
    pub const EDGE: usize = 1;
    pub const REJECT: usize = 2;
    pub const ACCEPT: usize = 3;
    pub const OUTSIDE: usize = 4;
    pub const ALPHA: usize = 5;
    pub const POINT: usize = 6;
    pub const FINAL: usize = 8;
}

/// Pseudocode lines of Liang–Barsky.
mod lb_line {
    pub const WEC: usize = 0;
    pub const INIT: usize = 1;
    pub const PARALLEL: usize = 3;
    pub const ENTER: usize = 4;
    pub const LEAVE: usize = 5;
    pub const REJECT: usize = 6;
    pub const VISIBLE: usize = 7;
}

struct Run {
    trace: Trace,
    frames: Vec<LineFrame>,
}

impl Run {
    fn push(&mut self, mut step: Step, frame: &LineFrame) -> usize {
        let d = &mut step.data;
        d.insert("from".into(), pt_json(&frame.from));
        d.insert("to".into(), pt_json(&frame.to));
        d.insert("status".into(), serde_json::json!(frame.status.name()));
        if let Some(e) = frame.edge {
            d.insert("edge".into(), serde_json::json!(e.symbol()));
        }
        self.frames.push(frame.clone());
        self.trace.push(step)
    }
}

fn edge_name(e: Edge) -> Value {
    Value::from(e.symbol())
}

/// Clips the segment from `from` to `to` against the window and traces every step.
///
/// JSON: `result` has `visible` (bool), `from` and `to` (`[x, y]` or null when nothing is
/// visible) and their exact forms `from_exact`, `to_exact`. Every step carries `from`, `to`
/// (the current segment), `status` (`open`, `accepted`, `rejected`) and, where it belongs to
/// an edge, `edge`. Outcodes are bit strings in the chosen order: `oc1`, `oc2` (and `and`,
/// `or`, `decision` at each test of the outcode algorithm; `alpha`, `new_point`, `new_oc` at a
/// clip). Liang–Barsky rows carry `p`, `q`, `ratio` (null where p = 0), `kind`, `alpha_in`,
/// `alpha_out`.
pub fn clip_line(input: &LineClipInput) -> Result<LineClip, ClipError> {
    let window = Window::new(input.window.clone())?;
    for c in input.from.iter().chain(&input.to) {
        super::check_coord(c)?;
    }
    let input_json = serde_json::json!({
        "window": input.window.each_ref().map(Rational::to_f64),
        "from": input.from.each_ref().map(Rational::to_f64),
        "to": input.to.each_ref().map(Rational::to_f64),
        "method": input.method,
        "bits": input.bits,
    });
    let (title, table) = match input.method {
        LineMethod::Outcode => (
            "clip.line.title_outcode",
            Table::new(
                "trace",
                "clip.line.table_outcode",
                &[
                    ("edge", "clip.col.edge"),
                    ("p1", "P1"),
                    ("oc1", "oc1"),
                    ("p2", "P2"),
                    ("oc2", "oc2"),
                    ("and", "oc1 AND oc2"),
                    ("or", "oc1 OR oc2"),
                    ("decision", "clip.col.decision"),
                    ("wec1", "wec_e(P1)"),
                    ("wec2", "wec_e(P2)"),
                    ("alpha", "α"),
                    ("new_point", "clip.col.new_point"),
                ],
            ),
        ),
        LineMethod::LiangBarsky => (
            "clip.line.title_lb",
            Table::new(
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
        ),
    };
    let mut trace = Trace::new("clip-line", title, input_json, table);
    trace.pseudocode = match input.method {
        LineMethod::Outcode => (0..9).map(|i| format!("clip.line.oc.code.{i}")).collect(),
        LineMethod::LiangBarsky => (0..8).map(|i| format!("clip.line.lb.code.{i}")).collect(),
    };
    let mut wec_table = Table::new(
        "wec",
        "clip.table.wec",
        &[
            ("point", "clip.col.point"),
            ("xy", "(x, y)"),
            ("wec_l", "wec_L"),
            ("wec_r", "wec_R"),
            ("wec_b", "wec_B"),
            ("wec_t", "wec_T"),
            ("oc", "clip.col.outcode"),
        ],
    );
    let bits = input.bits;
    let mut push_wec = |name: &str, p: Point| -> Result<(), ClipError> {
        let w = window.wec(&p)?;
        let oc = Outcode::from_wec(&w, &Edge::WINDOW);
        let mut cells = vec![Value::from(name), pt(&p)];
        cells.extend(w.iter().map(|r| ex(r.clone())));
        cells.push(Value::from(oc.bits4(bits)));
        wec_table.push(None, cells);
        Ok(())
    };
    push_wec("P1", input.from.clone())?;
    push_wec("P2", input.to.clone())?;

    let mut run = Run {
        trace,
        frames: Vec::new(),
    };
    let mut outcode_steps = Vec::new();
    let mut lb_rows = Vec::new();
    let mut alpha_range = None;
    let visible = match input.method {
        LineMethod::Outcode => {
            outcode_method(&window, input, &mut run, &mut outcode_steps, &mut push_wec)?
        }
        LineMethod::LiangBarsky => {
            let (vis, rows, range) = liang_barsky_method(&window, input, &mut run)?;
            lb_rows = rows;
            alpha_range = Some(range);
            vis
        }
    };
    let mut trace = run.trace;
    trace.tables.push(wec_table);

    match visible {
        Some([ref a, ref b]) if a == b => trace
            .summary
            .push(Message::new("clip.line.sum.point").arg("p", pt(a))),
        Some([ref a, ref b]) => trace.summary.push(
            Message::new("clip.line.sum.visible")
                .arg("from", pt(a))
                .arg("to", pt(b)),
        ),
        None => trace.summary.push(Message::new("clip.line.sum.rejected")),
    }
    if window.is_ndc() {
        trace.summary.push(Message::new("clip.sum.ndc"));
    }
    trace.summary.push(
        Message::new("clip.sum.bits")
            .arg("order", bits.letters(&Edge::WINDOW))
            .arg(
                "example",
                Outcode(Edge::L.bit() | Edge::B.bit()).bits4(bits),
            ),
    );
    trace.result = serde_json::json!({
        "visible": visible.is_some(),
        "from": visible.clone().map(|v| pt_json(&v[0])),
        "to": visible.clone().map(|v| pt_json(&v[1])),
        "from_exact": visible.clone().map(|v| pt_exact(&v[0])),
        "to_exact": visible.clone().map(|v| pt_exact(&v[1])),
        "method": input.method,
        "bits": bits,
    });
    if let Some([ref ai, ref ao]) = alpha_range
        && let Some(obj) = trace.result.as_object_mut()
    {
        obj.insert("alpha_in".into(), num_json(ai));
        obj.insert("alpha_out".into(), num_json(ao));
    }
    Ok(LineClip {
        trace,
        window: window.clone(),
        method: input.method,
        bits,
        regions: window.regions(bits),
        frames: run.frames,
        outcode_steps,
        lb_rows,
        alpha_range,
        visible,
    })
}

fn frame(from: &Point, to: &Point, window: &Window) -> Result<LineFrame, ClipError> {
    Ok(LineFrame {
        from: from.clone(),
        to: to.clone(),
        oc_from: window.outcode(from)?,
        oc_to: window.outcode(to)?,
        edge: None,
        new_points: [None, None],
        alpha_range: None,
        status: LineStatus::Open,
    })
}

/// The outcode algorithm; returns the visible part.
fn outcode_method(
    window: &Window,
    input: &LineClipInput,
    run: &mut Run,
    visits: &mut Vec<OutcodeStep>,
    push_wec: &mut impl FnMut(&str, Point) -> Result<(), ClipError>,
) -> Result<Option<[Point; 2]>, ClipError> {
    let bits = input.bits;
    let b4 = |oc: Outcode| oc.bits4(bits);
    let (mut p1, mut p2) = (input.from.clone(), input.to.clone());
    let w1 = window.wec(&p1)?;
    let w2 = window.wec(&p2)?;
    let (mut oc1, mut oc2) = (window.outcode(&p1)?, window.outcode(&p2)?);
    let mut step = Step::new(
        oc_line::INIT,
        Message::new("clip.line.msg.init")
            .arg("p1", pt(&p1))
            .arg("w1", pt(&w1))
            .arg("oc1", b4(oc1))
            .arg("p2", pt(&p2))
            .arg("w2", pt(&w2))
            .arg("oc2", b4(oc2))
            .arg("order", bits.letters(&Edge::WINDOW)),
    )
    .var("P1", pt(&p1))
    .var("WEC(P1)", pt(&w1))
    .var("oc1", b4(oc1))
    .var("P2", pt(&p2))
    .var("WEC(P2)", pt(&w2))
    .var("oc2", b4(oc2));
    step.data.insert("wec1".into(), pt_json(&w1));
    step.data.insert("wec2".into(), pt_json(&w2));
    step.data.insert("oc1".into(), b4(oc1).into());
    step.data.insert("oc2".into(), b4(oc2).into());
    run.push(step, &frame(&p1, &p2, window)?);

    let mut moved = [0usize; 2];
    for (row, edge) in Edge::WINDOW.into_iter().enumerate() {
        let and = oc1.and(oc2);
        let or = oc1.or(oc2);
        let we = [window.wec_of(&p1, edge)?, window.wec_of(&p2, edge)?];
        let decision = if !and.is_zero() {
            OutcodeDecision::TrivialReject
        } else if or.is_zero() {
            OutcodeDecision::TrivialAccept
        } else if oc1.has(edge) {
            OutcodeDecision::ClipFrom
        } else if oc2.has(edge) {
            OutcodeDecision::ClipTo
        } else {
            OutcodeDecision::NothingToClip
        };
        let (line, key) = match decision {
            OutcodeDecision::TrivialReject => (oc_line::REJECT, "clip.line.msg.reject"),
            OutcodeDecision::TrivialAccept => (oc_line::ACCEPT, "clip.line.msg.accept"),
            OutcodeDecision::ClipFrom | OutcodeDecision::ClipTo => {
                (oc_line::OUTSIDE, "clip.line.msg.outside")
            }
            OutcodeDecision::NothingToClip => (oc_line::EDGE, "clip.line.msg.nothing"),
        };
        let which = if decision == OutcodeDecision::ClipTo {
            "P2"
        } else {
            "P1"
        };
        let mut f = frame(&p1, &p2, window)?;
        f.edge = Some(edge);
        f.status = match decision {
            OutcodeDecision::TrivialReject => LineStatus::Rejected,
            OutcodeDecision::TrivialAccept => LineStatus::Accepted,
            _ => LineStatus::Open,
        };
        let mut step = Step::new(
            line,
            Message::new(key)
                .arg("edge", edge_name(edge))
                .arg("oc1", b4(oc1))
                .arg("oc2", b4(oc2))
                .arg("and", b4(and))
                .arg("or", b4(or))
                .arg("which", which),
        )
        .var("P1", pt(&p1))
        .var("oc1", b4(oc1))
        .var("P2", pt(&p2))
        .var("oc2", b4(oc2))
        .var("oc1 AND oc2", b4(and))
        .var("oc1 OR oc2", b4(or))
        .row(row);
        for (k, v) in [
            ("oc1", b4(oc1)),
            ("oc2", b4(oc2)),
            ("and", b4(and)),
            ("or", b4(or)),
            ("decision", decision.name().to_string()),
        ] {
            step.data.insert(k.into(), v.into());
        }
        let test_step = run.push(step, &f);
        let mut visit = OutcodeStep {
            edge: Some(edge),
            from: p1.clone(),
            to: p2.clone(),
            oc_from: oc1,
            oc_to: oc2,
            decision,
            wec: Some(we.clone()),
            alpha: None,
            new_point: None,
            new_outcode: None,
        };
        let mut cells = vec![
            edge_name(edge),
            pt(&p1),
            Value::from(b4(oc1)),
            pt(&p2),
            Value::from(b4(oc2)),
            Value::from(b4(and)),
            Value::from(b4(or)),
            Value::from(decision.cell()),
        ];
        match decision {
            OutcodeDecision::TrivialReject => {
                cells.extend([Value::None, Value::None, Value::None, Value::None]);
                run.trace.table.push(Some(test_step), cells);
                visits.push(visit);
                return Ok(None);
            }
            OutcodeDecision::TrivialAccept => {
                cells.extend([Value::None, Value::None, Value::None, Value::None]);
                run.trace.table.push(Some(test_step), cells);
                visits.push(visit);
                return Ok(Some([p1, p2]));
            }
            OutcodeDecision::NothingToClip => {
                cells.extend([
                    ex(we[0].clone()),
                    ex(we[1].clone()),
                    Value::None,
                    Value::None,
                ]);
                run.trace.table.push(Some(test_step), cells);
                visits.push(visit);
                continue;
            }
            OutcodeDecision::ClipFrom | OutcodeDecision::ClipTo => {}
        }
        // α-clip the endpoint outside this edge.
        let a = alpha(&we[0], &we[1])?;
        let mut f = frame(&p1, &p2, window)?;
        f.edge = Some(edge);
        let mut step = Step::new(
            oc_line::ALPHA,
            Message::new("clip.line.msg.alpha")
                .arg("edge", edge_name(edge))
                .arg("w1", ex(we[0].clone()))
                .arg("w2", ex(we[1].clone()))
                .arg("alpha", ex(a.clone())),
        )
        .var(&format!("wec_{}(P1)", edge.symbol()), ex(we[0].clone()))
        .var(&format!("wec_{}(P2)", edge.symbol()), ex(we[1].clone()))
        .var("α", ex(a.clone()))
        .row(row);
        step.data.insert("wec_e1".into(), num_json(&we[0]));
        step.data.insert("wec_e2".into(), num_json(&we[1]));
        step.data.insert("alpha".into(), num_json(&a));
        step.data
            .insert("alpha_exact".into(), serde_json::json!(a.to_string()));
        run.push(step, &f);

        let computed = lerp(&p1, &p2, &a)?;
        let mut snapped = computed.clone();
        let axis = usize::from(matches!(edge, Edge::B | Edge::T));
        let edge_value = window.edge_value(edge).unwrap_or(Rational::ZERO);
        snapped[axis] = edge_value.clone();
        debug_assert_eq!(snapped, computed, "exact α-clipping lands on the edge");
        let new_oc = window.outcode(&snapped)?;
        let idx = usize::from(decision == OutcodeDecision::ClipTo);
        moved[idx] += 1;
        let label = format!("{which}{}", "′".repeat(moved[idx]));
        push_wec(&label, snapped.clone())?;
        if idx == 0 {
            p1.clone_from(&snapped);
            oc1 = new_oc;
        } else {
            p2.clone_from(&snapped);
            oc2 = new_oc;
        }
        let mut f = frame(&p1, &p2, window)?;
        f.edge = Some(edge);
        f.new_points[idx] = Some(snapped.clone());
        let coord = if axis == 0 { "x" } else { "y" };
        let mut step = Step::new(
            oc_line::POINT,
            Message::new("clip.line.msg.point")
                .arg("which", which)
                .arg("alpha", ex(a.clone()))
                .arg("p", pt(&computed))
                .arg("coord", coord)
                .arg("value", ex(edge_value))
                .arg("edge", edge_name(edge))
                .arg("oc", b4(new_oc)),
        )
        .var(which, pt(&snapped))
        .var(&format!("oc{}", idx + 1), b4(new_oc))
        .row(row);
        step.data.insert("new_point".into(), pt_json(&snapped));
        step.data
            .insert("new_point_exact".into(), pt_exact(&snapped));
        step.data.insert("new_oc".into(), b4(new_oc).into());
        step.data.insert("oc1".into(), b4(oc1).into());
        step.data.insert("oc2".into(), b4(oc2).into());
        run.push(step, &f);
        cells.extend([
            ex(we[0].clone()),
            ex(we[1].clone()),
            ex(a.clone()),
            pt(&snapped),
        ]);
        run.trace.table.push(Some(test_step), cells);
        visit.alpha = Some(a);
        visit.new_point = Some(snapped);
        visit.new_outcode = Some(new_oc);
        visits.push(visit);
    }
    // After T every bit is clear: the segment lies in the window.
    let or = oc1.or(oc2);
    debug_assert!(or.is_zero(), "every edge has been clipped");
    let accepted = or.is_zero();
    let mut f = frame(&p1, &p2, window)?;
    f.status = if accepted {
        LineStatus::Accepted
    } else {
        LineStatus::Rejected
    };
    let mut step = Step::new(
        oc_line::FINAL,
        Message::new("clip.line.msg.final")
            .arg("oc1", b4(oc1))
            .arg("oc2", b4(oc2))
            .arg("or", b4(or)),
    )
    .var("P1", pt(&p1))
    .var("P2", pt(&p2))
    .var("oc1 OR oc2", b4(or))
    .row(4);
    step.data.insert("oc1".into(), b4(oc1).into());
    step.data.insert("oc2".into(), b4(oc2).into());
    step.data.insert("or".into(), b4(or).into());
    step.data.insert(
        "decision".into(),
        OutcodeDecision::TrivialAccept.name().into(),
    );
    let s = run.push(step, &f);
    run.trace.table.push(
        Some(s),
        vec![
            Value::from("—"),
            pt(&p1),
            Value::from(b4(oc1)),
            pt(&p2),
            Value::from(b4(oc2)),
            Value::from(b4(oc1.and(oc2))),
            Value::from(b4(or)),
            Value::from(OutcodeDecision::TrivialAccept.cell()),
            Value::None,
            Value::None,
            Value::None,
            Value::None,
        ],
    );
    visits.push(OutcodeStep {
        edge: None,
        from: p1.clone(),
        to: p2.clone(),
        oc_from: oc1,
        oc_to: oc2,
        decision: OutcodeDecision::TrivialAccept,
        wec: None,
        alpha: None,
        new_point: None,
        new_outcode: None,
    });
    Ok(accepted.then_some([p1, p2]))
}

type LbResult = (Option<[Point; 2]>, Vec<LbRow>, [Rational; 2]);

/// Liang–Barsky; returns the visible part, the table and `[α_in, α_out]`.
fn liang_barsky_method(
    window: &Window,
    input: &LineClipInput,
    run: &mut Run,
) -> Result<LbResult, ClipError> {
    let bits = input.bits;
    let b4 = |oc: Outcode| oc.bits4(bits);
    let (p1, p2) = (input.from.clone(), input.to.clone());
    let w1 = window.wec(&p1)?;
    let w2 = window.wec(&p2)?;
    let (oc1, oc2) = (window.outcode(&p1)?, window.outcode(&p2)?);
    let mut step = Step::new(
        lb_line::WEC,
        Message::new("clip.line.msg.lb_wec")
            .arg("p1", pt(&p1))
            .arg("w1", pt(&w1))
            .arg("p2", pt(&p2))
            .arg("w2", pt(&w2)),
    )
    .var("WEC(P1)", pt(&w1))
    .var("WEC(P2)", pt(&w2))
    .var("oc1", b4(oc1))
    .var("oc2", b4(oc2));
    step.data.insert("wec1".into(), pt_json(&w1));
    step.data.insert("wec2".into(), pt_json(&w2));
    step.data.insert("oc1".into(), b4(oc1).into());
    step.data.insert("oc2".into(), b4(oc2).into());
    run.push(step, &frame(&p1, &p2, window)?);

    let mut f = frame(&p1, &p2, window)?;
    f.alpha_range = Some([Rational::ZERO, Rational::ONE]);
    run.push(
        Step::new(lb_line::INIT, Message::new("clip.line.msg.lb_init"))
            .var("α_in", 0i64)
            .var("α_out", 1i64),
        &f,
    );

    let out = liang_barsky_table(&w1, &w2, &Edge::WINDOW)?;
    let mut prev = [Rational::ZERO, Rational::ONE];
    for (row, r) in out.rows.iter().enumerate() {
        let (line, msg) = match r.kind {
            LbKind::Entering => (
                lb_line::ENTER,
                Message::new("clip.line.msg.lb_enter")
                    .arg("ratio", Value::from(r.ratio.clone().map(ex)))
                    .arg("old", ex(prev[0].clone()))
                    .arg("new", ex(r.alpha_in.clone())),
            ),
            LbKind::Leaving => (
                lb_line::LEAVE,
                Message::new("clip.line.msg.lb_leave")
                    .arg("ratio", Value::from(r.ratio.clone().map(ex)))
                    .arg("old", ex(prev[1].clone()))
                    .arg("new", ex(r.alpha_out.clone())),
            ),
            LbKind::ParallelInside => (
                lb_line::PARALLEL,
                Message::new("clip.line.msg.lb_parallel_in"),
            ),
            LbKind::ParallelOutside => (
                lb_line::PARALLEL,
                Message::new("clip.line.msg.lb_parallel_out"),
            ),
        };
        let msg = msg
            .arg("edge", edge_name(r.edge))
            .arg("w1", ex(r.wec_from.clone()))
            .arg("w2", ex(r.wec_to.clone()))
            .arg("p", ex(r.p.clone()))
            .arg("q", ex(r.q.clone()));
        let mut f = frame(&p1, &p2, window)?;
        f.edge = Some(r.edge);
        f.alpha_range = Some([r.alpha_in.clone(), r.alpha_out.clone()]);
        let mut step = Step::new(line, msg)
            .var("p_k", ex(r.p.clone()))
            .var("q_k", ex(r.q.clone()))
            .var("q_k/p_k", Value::from(r.ratio.clone().map(ex)))
            .var("α_in", ex(r.alpha_in.clone()))
            .var("α_out", ex(r.alpha_out.clone()))
            .row(row);
        step.data.insert("p".into(), num_json(&r.p));
        step.data.insert("q".into(), num_json(&r.q));
        step.data.insert(
            "ratio".into(),
            r.ratio.as_ref().map_or(serde_json::Value::Null, num_json),
        );
        step.data.insert("kind".into(), r.kind.name().into());
        step.data.insert("alpha_in".into(), num_json(&r.alpha_in));
        step.data.insert("alpha_out".into(), num_json(&r.alpha_out));
        let s = run.push(step, &f);
        run.trace.table.push(
            Some(s),
            vec![
                edge_name(r.edge),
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
    let (ai, ao) = (out.alpha_in, out.alpha_out);
    let mut f = frame(&p1, &p2, window)?;
    f.alpha_range = Some([ai.clone(), ao.clone()]);
    if let Some(edge) = out.parallel_outside {
        f.status = LineStatus::Rejected;
        let mut step = Step::new(
            lb_line::REJECT,
            Message::new("clip.line.msg.lb_reject_parallel").arg("edge", edge_name(edge)),
        )
        .var("α_in", ex(ai.clone()))
        .var("α_out", ex(ao.clone()));
        step.data.insert("decision".into(), "reject".into());
        step.data.insert("alpha_in".into(), num_json(&ai));
        step.data.insert("alpha_out".into(), num_json(&ao));
        run.push(step, &f);
        return Ok((None, out.rows, [ai, ao]));
    }
    if ai > ao {
        f.status = LineStatus::Rejected;
        let mut step = Step::new(
            lb_line::REJECT,
            Message::new("clip.line.msg.lb_reject_empty")
                .arg("ai", ex(ai.clone()))
                .arg("ao", ex(ao.clone())),
        )
        .var("α_in", ex(ai.clone()))
        .var("α_out", ex(ao.clone()));
        step.data.insert("decision".into(), "reject".into());
        step.data.insert("alpha_in".into(), num_json(&ai));
        step.data.insert("alpha_out".into(), num_json(&ao));
        run.push(step, &f);
        return Ok((None, out.rows, [ai, ao]));
    }
    // The new endpoints; each is set exactly onto the edge that gave its α.
    let snap = |mut p: Point, a: Rational, entering: bool| -> Point {
        let edge = out.rows.iter().find(|r| {
            r.ratio == Some(a.clone())
                && (if entering {
                    r.kind == LbKind::Entering
                } else {
                    r.kind == LbKind::Leaving
                })
        });
        if let Some(r) = edge
            && let Some(v) = window.edge_value(r.edge)
        {
            let axis = usize::from(matches!(r.edge, Edge::B | Edge::T));
            debug_assert_eq!(p[axis], v, "exact α lands on the edge");
            p[axis] = v;
        }
        p
    };
    let n1 = snap(lerp(&p1, &p2, &ai)?, ai.clone(), true);
    let n2 = snap(lerp(&p1, &p2, &ao)?, ao.clone(), false);
    f.status = LineStatus::Accepted;
    f.from.clone_from(&n1);
    f.to.clone_from(&n2);
    f.oc_from = window.outcode(&n1)?;
    f.oc_to = window.outcode(&n2)?;
    f.new_points = [
        (ai != Rational::ZERO).then_some(n1.clone()),
        (ao != Rational::ONE).then_some(n2.clone()),
    ];
    let mut step = Step::new(
        lb_line::VISIBLE,
        Message::new("clip.line.msg.lb_visible")
            .arg("ai", ex(ai.clone()))
            .arg("ao", ex(ao.clone()))
            .arg("p1", pt(&n1))
            .arg("p2", pt(&n2)),
    )
    .var("α_in", ex(ai.clone()))
    .var("α_out", ex(ao.clone()))
    .var("P(α_in)", pt(&n1))
    .var("P(α_out)", pt(&n2));
    step.data.insert("decision".into(), "visible".into());
    step.data.insert("alpha_in".into(), num_json(&ai));
    step.data.insert("alpha_out".into(), num_json(&ao));
    step.data.insert("oc1".into(), b4(f.oc_from).into());
    step.data.insert("oc2".into(), b4(f.oc_to).into());
    run.push(step, &f);
    Ok((Some([n1, n2]), out.rows, [ai, ao]))
}

/// The outcode algorithm in floating point, with or without setting the clipped coordinate
/// exactly onto the edge. Exists to show the pitfall: without the assignment the recomputed
/// outcode of a clipped endpoint can still have the bit of the edge it was just clipped
/// against, and the final test after T wrongly rejects the segment.
pub fn outcode_clip_f64(
    window: [f64; 4],
    from: [f64; 2],
    to: [f64; 2],
    snap: bool,
) -> Option<[[f64; 2]; 2]> {
    let [x_min, y_min, x_max, y_max] = window;
    let wec = |p: [f64; 2]| [p[0] - x_min, x_max - p[0], p[1] - y_min, y_max - p[1]];
    let code = |p: [f64; 2]| {
        wec(p)
            .iter()
            .enumerate()
            .filter(|(_, w)| **w < 0.0)
            .fold(0u8, |acc, (i, _)| acc | (1 << i))
    };
    let (mut p1, mut p2) = (from, to);
    for (i, value) in [x_min, x_max, y_min, y_max].into_iter().enumerate() {
        let (c1, c2) = (code(p1), code(p2));
        if c1 & c2 != 0 {
            return None;
        }
        if c1 | c2 == 0 {
            return Some([p1, p2]);
        }
        let bit = 1u8 << i;
        if (c1 | c2) & bit == 0 {
            continue;
        }
        let (w1, w2) = (wec(p1)[i], wec(p2)[i]);
        let a = w1 / (w1 - w2);
        let mut p = [p1[0] + a * (p2[0] - p1[0]), p1[1] + a * (p2[1] - p1[1])];
        if snap {
            p[i / 2] = value;
        }
        if c1 & bit != 0 {
            p1 = p;
        } else {
            p2 = p;
        }
    }
    (code(p1) | code(p2) == 0).then_some([p1, p2])
}

/// Named example inputs, including the edge cases; each key is a catalogue key.
pub fn line_presets() -> Vec<(&'static str, LineClipInput)> {
    let p = |x: &str, y: &str| [q(x), q(y)];
    let ndc = Window::NDC.rect();
    let mk = |window: [Rational; 4], from: Point, to: Point| LineClipInput {
        window,
        from,
        to,
        ..LineClipInput::default()
    };
    vec![
        ("clip.preset.line.worked", LineClipInput::default()),
        (
            "clip.preset.line.inside",
            mk(ndc.clone(), p("-0.5", "-0.5"), p("0.5", "0.75")),
        ),
        (
            "clip.preset.line.trivial_reject",
            mk(ndc.clone(), p("-3", "2"), p("3", "1.5")),
        ),
        (
            "clip.preset.line.late_reject",
            mk(ndc.clone(), p("-3", "0"), p("0", "-3")),
        ),
        (
            "clip.preset.line.corner",
            mk(ndc.clone(), p("-2", "0"), p("0", "-2")),
        ),
        (
            "clip.preset.line.on_edge",
            mk(ndc.clone(), p("-1", "-2"), p("-1", "0.5")),
        ),
        (
            "clip.preset.line.parallel_outside",
            mk(ndc.clone(), p("-2", "1.5"), p("2", "1.5")),
        ),
        (
            "clip.preset.line.vertical",
            mk(ndc.clone(), p("0.5", "-3"), p("0.5", "3")),
        ),
        (
            "clip.preset.line.point_inside",
            mk(ndc.clone(), p("0.25", "0.5"), p("0.25", "0.5")),
        ),
        (
            "clip.preset.line.point_outside",
            mk(ndc, p("2", "0"), p("2", "0")),
        ),
        (
            "clip.preset.line.window",
            mk([q("1"), q("1"), q("7"), q("5")], p("0", "0"), p("9", "6")),
        ),
        (
            "clip.preset.line.thirds",
            mk(
                [q("0"), q("0"), q("1"), q("1")],
                p("-1", "0.5"),
                p("2", "0"),
            ),
        ),
    ]
}
