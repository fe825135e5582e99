//! Point in polygon as the course computes it (SYLLABUS 8): project along the dominant axis
//! of the normal (drop the largest `|n_k|`), move S to the origin, and count the crossings of
//! the edges with the positive x axis:
//!
//! - sure hit: `x_i > 0, x_i+1 > 0, y_i·y_i+1 < 0`;
//! - no hit: both `x < 0`, or both `y < 0`, or both `y > 0`;
//! - an edge that meets the x axis at a vertex counts nothing itself: a vertex on the positive
//!   x axis counts once when the y signs of its neighbours differ, and a run of vertices on the
//!   axis is looked past (its neighbours before and after decide);
//! - otherwise `α_i = −y_i / (y_i+1 − y_i)` and the crossing's `x = x_i + α_i (x_i+1 − x_i)`
//!   counts when it is > 0.
//!
//! S is inside when the count is odd. A point on the boundary (on an edge or a vertex) is
//! reported as such and counts as inside (a ray that grazes a polygon's edge hits it).
//! Everything is exact.

use super::{AXES, RayError, add, div, mul, par, sub, three, txt, vcross, vjson, vvalue, vzero};
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// The input: a planar polygon in 3D and the point S (in its plane, or projected onto it
/// along the dropped axis).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PolygonInput {
    /// The vertices `P_0 … P_n−1`, each `[x, y, z]`.
    pub polygon: Vec<Vec<Rational>>,
    /// The point S.
    pub point: Vec<Rational>,
}

impl Default for PolygonInput {
    fn default() -> Self {
        let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
        Self {
            polygon: vec![
                v([0, 0, 0]),
                v([4, 0, 0]),
                v([4, 4, 0]),
                v([2, 2, 0]),
                v([0, 4, 0]),
            ],
            point: v([1, 2, 0]),
        }
    }
}

/// The presets: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, PolygonInput)> {
    let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
    vec![
        ("pip.preset.concave", PolygonInput::default()),
        (
            "pip.preset.vertex_on_axis",
            PolygonInput {
                polygon: vec![v([0, 0, 0]), v([4, -2, 0]), v([3, 0, 0]), v([4, 2, 0])],
                point: v([1, 0, 0]),
            },
        ),
        (
            "pip.preset.run_on_axis",
            PolygonInput {
                polygon: vec![
                    v([0, -2, 1]),
                    v([2, 0, 1]),
                    v([3, 0, 1]),
                    v([4, 2, 1]),
                    v([0, 2, 1]),
                ],
                point: v([1, 0, 1]),
            },
        ),
        (
            "pip.preset.tilted",
            PolygonInput {
                polygon: vec![v([1, 0, 0]), v([0, 2, 0]), v([0, 0, 3])],
                point: v([1, 1, 1]),
            },
        ),
    ]
}

/// How one edge meets the positive x axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "case")]
pub enum EdgeCase {
    /// `x_i > 0, x_i+1 > 0, y_i·y_i+1 < 0`: one crossing.
    SureHit,
    /// Both x < 0.
    BothXNegative,
    /// Both y < 0.
    BothYNegative,
    /// Both y > 0.
    BothYPositive,
    /// The edge meets the x axis at a vertex: the vertex decides.
    AtVertex,
    /// The edge lies on the x axis: looked past.
    OnAxis,
    /// `α_i` and the crossing's x.
    Alpha {
        /// `α_i = −y_i / (y_i+1 − y_i)`.
        alpha: Rational,
        /// `x = x_i + α_i (x_i+1 − x_i)`.
        x: Rational,
    },
}

/// One edge of the walk.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EdgeStep {
    /// The edge runs from vertex `from` to vertex `from + 1` (mod n).
    pub from: usize,
    /// The moved start `(x_i, y_i)`.
    pub start: [Rational; 2],
    /// The moved end `(x_i+1, y_i+1)`.
    pub end: [Rational; 2],
    /// The case.
    pub case: EdgeCase,
    /// Whether it counts a crossing.
    pub counted: bool,
    /// S lies on this edge.
    pub boundary: bool,
}

/// A run of vertices on the x axis (one vertex, or several in a row), decided by its
/// neighbours.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VertexStep {
    /// The first vertex of the run.
    pub first: usize,
    /// The last vertex of the run (equal to `first` for a single vertex).
    pub last: usize,
    /// y of the vertex before the run.
    pub y_before: Rational,
    /// y of the vertex after the run.
    pub y_after: Rational,
    /// Every vertex of the run has x > 0.
    pub positive: bool,
    /// Whether it counts a crossing.
    pub counted: bool,
    /// S lies on the run.
    pub boundary: bool,
}

/// The result.
#[derive(Debug, Clone, PartialEq)]
pub struct PointInPolygon {
    /// The trace.
    pub trace: Trace,
    /// S lies inside (or on the boundary).
    pub inside: bool,
    /// S lies on an edge or a vertex.
    pub on_boundary: bool,
    /// The crossings counted.
    pub crossings: usize,
    /// The normal `n = Σ P_i × P_i+1` (twice the area vector).
    pub normal: [Rational; 3],
    /// The axis dropped (0 = x, 1 = y, 2 = z).
    pub dropped_axis: usize,
    /// The two axes kept, as (x, y) of the plane.
    pub kept: [usize; 2],
    /// The vertices projected and moved so that S is the origin.
    pub moved: Vec<[Rational; 2]>,
    /// S projected (before the move).
    pub point_2d: [Rational; 2],
    /// One step per edge.
    pub edges: Vec<EdgeStep>,
    /// One step per run of vertices on the x axis.
    pub vertices: Vec<VertexStep>,
}

mod line {
    pub const NORMAL: usize = 0;
    pub const DROP: usize = 1;
    pub const MOVE: usize = 2;
    pub const SURE: usize = 4;
    pub const NO_HIT: usize = 5;
    pub const VERTEX: usize = 6;
    pub const ALPHA: usize = 7;
    pub const RUN: usize = 8;
    pub const RESULT: usize = 9;
    pub const COUNT: usize = 10;
}

/// The normal of a polygon by Newell's sum `n = Σ P_i × P_i+1`.
pub fn newell(points: &[[Rational; 3]]) -> [Rational; 3] {
    let mut n = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
    for (i, p) in points.iter().enumerate() {
        let q = &points[(i + 1) % points.len()];
        let c = vcross(p, q);
        for k in 0..3 {
            n[k] = add(&n[k], &c[k]);
        }
    }
    n
}

/// The axis of the largest `|n_k|` (the first of equal ones).
pub fn dominant_axis(n: &[Rational; 3]) -> usize {
    let mut best = 0;
    for k in 1..3 {
        if n[k].abs() > n[best].abs() {
            best = k;
        }
    }
    best
}

/// The axes kept when `dropped` is dropped, in ascending order.
pub fn kept_axes(dropped: usize) -> [usize; 2] {
    match dropped {
        0 => [1, 2],
        1 => [0, 2],
        _ => [0, 1],
    }
}

fn sign(x: &Rational) -> i32 {
    x.signum()
}

/// Classifies the edge from `a` to `b` (S at the origin).
fn classify(a: &[Rational; 2], b: &[Rational; 2]) -> (EdgeCase, bool, bool) {
    let (xa, ya, xb, yb) = (&a[0], &a[1], &b[0], &b[1]);
    let (sxa, sya, sxb, syb) = (sign(xa), sign(ya), sign(xb), sign(yb));
    if sxa > 0 && sxb > 0 && sya * syb < 0 {
        return (EdgeCase::SureHit, true, false);
    }
    if sxa < 0 && sxb < 0 {
        return (EdgeCase::BothXNegative, false, false);
    }
    if sya < 0 && syb < 0 {
        return (EdgeCase::BothYNegative, false, false);
    }
    if sya > 0 && syb > 0 {
        return (EdgeCase::BothYPositive, false, false);
    }
    if sya == 0 && syb == 0 {
        let boundary = sxa * sxb <= 0;
        return (EdgeCase::OnAxis, false, boundary);
    }
    if sya == 0 || syb == 0 {
        let boundary = (sya == 0 && sxa == 0) || (syb == 0 && sxb == 0);
        return (EdgeCase::AtVertex, false, boundary);
    }
    let alpha = div(&ya.clone().neg_r(), &sub(yb, ya));
    let x = add(xa, &mul(&alpha, &sub(xb, xa)));
    let s = sign(&x);
    (EdgeCase::Alpha { alpha, x }, s > 0, s == 0)
}

/// The table's short text of a case (the message key names it in words): a condition in the
/// course's symbols, or the catalogue key of a short word (`pip.cell.*`, shown in the
/// table's language, see [`crate::value::cell_word`]).
fn case_cell(key: &str) -> &'static str {
    match key {
        "pip.case.sure_hit" => "pip.cell.sure_hit",
        "pip.case.both_y_neg" => "y < 0",
        "pip.case.both_y_pos" => "y > 0",
        "pip.case.at_vertex" => "pip.cell.vertex",
        "pip.case.on_axis" => "pip.cell.on_axis",
        "pip.case.alpha_hit" => "α, x > 0",
        "pip.case.alpha_miss" => "α, x ≤ 0",
        "pip.case.vertex_differ" => "pip.cell.signs_differ",
        "pip.case.vertex_same" => "pip.cell.signs_equal",
        // "pip.case.both_x_neg", "pip.case.vertex_negative" and any other key.
        _ => "x < 0",
    }
}

trait NegR {
    fn neg_r(self) -> Rational;
}
impl NegR for Rational {
    fn neg_r(self) -> Rational {
        -self
    }
}

/// The course's point in polygon test, stepped per edge.
pub fn point_in_polygon(input: &PolygonInput) -> Result<PointInPolygon, RayError> {
    let n_in = input.polygon.len();
    if n_in < 3 {
        return Err(RayError::TooFewVertices(n_in));
    }
    if n_in > super::MAX_VERTICES {
        return Err(RayError::TooManyVertices { got: n_in });
    }
    let pts: Vec<[Rational; 3]> = input
        .polygon
        .iter()
        .map(|p| three("P_i", p))
        .collect::<Result<_, _>>()?;
    let s3 = three("S", &input.point)?;
    let normal = newell(&pts);
    if vzero(&normal) {
        return Err(RayError::ZeroArea);
    }
    let dropped = dominant_axis(&normal);
    let kept = kept_axes(dropped);
    let point_2d = [s3[kept[0]].clone(), s3[kept[1]].clone()];
    let moved: Vec<[Rational; 2]> = pts
        .iter()
        .map(|p| {
            [
                sub(&p[kept[0]], &point_2d[0]),
                sub(&p[kept[1]], &point_2d[1]),
            ]
        })
        .collect();

    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "pip.table",
        &[
            ("edge", "pip.col.edge"),
            ("x0", "x_i"),
            ("y0", "y_i"),
            ("x1", "x_i+1"),
            ("y1", "y_i+1"),
            ("case", "pip.col.case"),
            ("alpha", "α_i"),
            ("x", "x"),
            ("crossings", "pip.col.crossings"),
        ],
    );
    let mut trace = Trace::new("point-in-polygon", "pip.title", input_json, table);
    trace.pseudocode = (0..line::COUNT).map(|i| format!("pip.code.{i}")).collect();

    // The setup as a small table of its own.
    let mut setup = Table::new(
        "setup",
        "pip.setup",
        &[
            ("quantity", "rt.col.quantity"),
            ("formula", "rt.col.formula"),
            ("value", "rt.col.value"),
        ],
    );
    setup.push(
        Some(0),
        vec![
            Value::from("n"),
            Value::from("Σ P_i × P_i+1"),
            vvalue(&normal),
        ],
    );
    trace.push(
        Step::new(
            line::NORMAL,
            Message::new("pip.msg.normal").arg("n", vvalue(&normal)),
        )
        .var("n", vvalue(&normal)),
    );
    setup.push(
        Some(1),
        vec![
            Value::from("pip.cell.dropped_axis"),
            Value::from(format!("max |n_k| = |n_{}|", AXES[dropped])),
            Value::from(AXES[dropped]),
        ],
    );
    trace.push(
        Step::new(
            line::DROP,
            Message::new("pip.msg.drop")
                .arg("axis", AXES[dropped])
                .arg("u", AXES[kept[0]])
                .arg("v", AXES[kept[1]]),
        )
        .var("dropped", AXES[dropped]),
    );
    let moved_text: Vec<String> = moved
        .iter()
        .map(|m| format!("({}, {})", txt(&m[0]), txt(&m[1])))
        .collect();
    setup.push(
        Some(2),
        vec![
            Value::from("P_i − S"),
            Value::from(format!(
                "S = ({}, {})",
                txt(&point_2d[0]),
                txt(&point_2d[1])
            )),
            Value::from(moved_text.join(" ")),
        ],
    );
    trace.push(Step::new(
        line::MOVE,
        Message::new("pip.msg.move")
            .arg(
                "s",
                format!("({}, {})", txt(&point_2d[0]), txt(&point_2d[1])),
            )
            .arg("points", moved_text.join(" ")),
    ));
    trace.tables.push(setup);

    let n = moved.len();
    let mut crossings = 0usize;
    let mut on_boundary = false;
    let mut edges = Vec::with_capacity(n);
    for i in 0..n {
        let j = (i + 1) % n;
        let (a, b) = (&moved[i], &moved[j]);
        let (case, counted, boundary) = classify(a, b);
        if counted {
            crossings += 1;
        }
        on_boundary |= boundary;
        let edge = format!("P{i}P{j}");
        let (key, line_no, alpha, x) = match &case {
            EdgeCase::SureHit => ("pip.case.sure_hit", line::SURE, Value::None, Value::None),
            EdgeCase::BothXNegative => (
                "pip.case.both_x_neg",
                line::NO_HIT,
                Value::None,
                Value::None,
            ),
            EdgeCase::BothYNegative => (
                "pip.case.both_y_neg",
                line::NO_HIT,
                Value::None,
                Value::None,
            ),
            EdgeCase::BothYPositive => (
                "pip.case.both_y_pos",
                line::NO_HIT,
                Value::None,
                Value::None,
            ),
            EdgeCase::AtVertex => ("pip.case.at_vertex", line::VERTEX, Value::None, Value::None),
            EdgeCase::OnAxis => ("pip.case.on_axis", line::VERTEX, Value::None, Value::None),
            EdgeCase::Alpha { alpha, x } => (
                if counted {
                    "pip.case.alpha_hit"
                } else {
                    "pip.case.alpha_miss"
                },
                line::ALPHA,
                Value::exact(alpha.clone()),
                Value::exact(x.clone()),
            ),
        };
        let row = trace.table.rows.len();
        let mut msg = Message::new(&format!("{key}.msg"))
            .arg("edge", edge.as_str())
            .arg("count", crossings);
        if let EdgeCase::Alpha { alpha, x } = &case {
            msg = msg.arg(
                "sub",
                format!(
                    "α = −{}/({} − {}) = {}, x = {} + {}·({} − {}) = {}",
                    par(&a[1]),
                    par(&b[1]),
                    par(&a[1]),
                    txt(alpha),
                    txt(&a[0]),
                    par(alpha),
                    par(&b[0]),
                    par(&a[0]),
                    txt(x)
                ),
            );
        }
        let s = trace.push(
            Step::new(line_no, msg)
                .var("edge", edge.as_str())
                .var("crossings", crossings)
                .row(row),
        );
        trace.table.push(
            Some(s),
            vec![
                Value::from(edge.as_str()),
                Value::exact(a[0].clone()),
                Value::exact(a[1].clone()),
                Value::exact(b[0].clone()),
                Value::exact(b[1].clone()),
                Value::from(case_cell(key)),
                alpha,
                x,
                Value::from(crossings),
            ],
        );
        edges.push(EdgeStep {
            from: i,
            start: a.clone(),
            end: b.clone(),
            case,
            counted,
            boundary,
        });
    }

    // Runs of vertices on the x axis, each decided by its neighbours.
    let mut vertices = Vec::new();
    for first in 0..n {
        let prev = (first + n - 1) % n;
        if moved[first][1].signum() != 0 || moved[prev][1].signum() == 0 {
            continue;
        }
        let mut last = first;
        while moved[(last + 1) % n][1].signum() == 0 {
            last = (last + 1) % n;
        }
        let after = (last + 1) % n;
        let run: Vec<usize> = {
            let mut v = vec![first];
            let mut k = first;
            while k != last {
                k = (k + 1) % n;
                v.push(k);
            }
            v
        };
        let positive = run.iter().all(|&k| moved[k][0].signum() > 0);
        let negative = run.iter().all(|&k| moved[k][0].signum() < 0);
        let boundary = !positive && !negative;
        let (yb, ya) = (moved[prev][1].clone(), moved[after][1].clone());
        let differ = yb.signum() != ya.signum();
        let counted = positive && differ;
        if counted {
            crossings += 1;
        }
        on_boundary |= boundary;
        let name = if first == last {
            format!("P{first}")
        } else {
            format!("P{first}…P{last}")
        };
        let key = if !positive {
            "pip.case.vertex_negative"
        } else if differ {
            "pip.case.vertex_differ"
        } else {
            "pip.case.vertex_same"
        };
        let row = trace.table.rows.len();
        let s = trace.push(
            Step::new(
                line::RUN,
                Message::new(&format!("{key}.msg"))
                    .arg("vertex", name.as_str())
                    .arg("before", Value::exact(yb.clone()))
                    .arg("after", Value::exact(ya.clone()))
                    .arg("count", crossings),
            )
            .var("vertex", name.as_str())
            .var("crossings", crossings)
            .row(row),
        );
        trace.table.push(
            Some(s),
            vec![
                Value::from(name.as_str()),
                Value::exact(moved[first][0].clone()),
                Value::exact(yb.clone()),
                Value::exact(moved[last][0].clone()),
                Value::exact(ya.clone()),
                Value::from(case_cell(key)),
                Value::None,
                Value::None,
                Value::from(crossings),
            ],
        );
        vertices.push(VertexStep {
            first,
            last,
            y_before: yb,
            y_after: ya,
            positive,
            counted,
            boundary,
        });
    }

    let inside = on_boundary || crossings % 2 == 1;
    let key = if on_boundary {
        "pip.msg.boundary"
    } else if inside {
        "pip.msg.inside"
    } else {
        "pip.msg.outside"
    };
    let msg = Message::new(key).arg("count", crossings);
    trace.push(Step::new(line::RESULT, msg.clone()).var("inside", inside));
    trace.summary.push(msg);
    trace.result = serde_json::json!({
        "inside": inside,
        "on_boundary": on_boundary,
        "crossings": crossings,
        "dropped_axis": AXES[dropped],
        "normal": vjson(&normal),
    });
    Ok(PointInPolygon {
        trace,
        inside,
        on_boundary,
        crossings,
        normal,
        dropped_axis: dropped,
        kept,
        moved,
        point_2d,
        edges,
        vertices,
    })
}

/// The texts of the point in polygon test.
pub(crate) const MESSAGES: &[Entry] = &[
    e("pip.title", "Point in polygon", "Punkt im Polygon"),
    e(
        "pip.table",
        "Edges and the positive x axis",
        "Kanten und die positive x-Achse",
    ),
    e("pip.setup", "Projection", "Projektion"),
    e("pip.dropped", "dropped axis", "weggelassene Achse"),
    e("pip.col.edge", "edge", "Kante"),
    e("pip.col.case", "case", "Fall"),
    e("pip.col.crossings", "crossings", "Schnitte"),
    e("pip.preset.concave", "Concave pentagon", "Konkaves Fünfeck"),
    e(
        "pip.preset.vertex_on_axis",
        "A vertex on the axis",
        "Eine Ecke auf der Achse",
    ),
    e(
        "pip.preset.run_on_axis",
        "An edge on the axis",
        "Eine Kante auf der Achse",
    ),
    e(
        "pip.preset.tilted",
        "A tilted triangle",
        "Ein schräges Dreieck",
    ),
    e("pip.code.0", "n ← Σ P_i × P_i+1", "n ← Σ P_i × P_i+1"),
    e(
        "pip.code.1",
        "drop the axis of the largest |n_k|",
        "die Achse des größten |n_k| weglassen",
    ),
    e(
        "pip.code.2",
        "P_i ← P_i − S (S to the origin)",
        "P_i ← P_i − S (S in den Ursprung)",
    ),
    e(
        "pip.code.3",
        "for every edge P_i P_i+1:",
        "für jede Kante P_i P_i+1:",
    ),
    e(
        "pip.code.4",
        "  x_i > 0, x_i+1 > 0, y_i·y_i+1 < 0: sure hit, count",
        "  x_i > 0, x_i+1 > 0, y_i·y_i+1 < 0: sicherer Schnitt, zählen",
    ),
    e(
        "pip.code.5",
        "  both x < 0, both y < 0 or both y > 0: no hit",
        "  beide x < 0, beide y < 0 oder beide y > 0: kein Schnitt",
    ),
    e(
        "pip.code.6",
        "  a vertex on the x axis: the vertex decides",
        "  eine Ecke auf der x-Achse: die Ecke entscheidet",
    ),
    e(
        "pip.code.7",
        "  else α_i = −y_i/(y_i+1 − y_i), x = x_i + α_i(x_i+1 − x_i); count when x > 0",
        "  sonst α_i = −y_i/(y_i+1 − y_i), x = x_i + α_i(x_i+1 − x_i); zählen, wenn x > 0",
    ),
    e(
        "pip.code.8",
        "a vertex (a run of vertices) on the positive x axis counts when the y signs of its neighbours differ",
        "eine Ecke (eine Folge von Ecken) auf der positiven x-Achse zählt, wenn die y-Vorzeichen ihrer Nachbarn verschieden sind",
    ),
    e(
        "pip.code.9",
        "inside ⇔ the count is odd",
        "innen ⇔ die Anzahl ist ungerade",
    ),
    e(
        "pip.msg.normal",
        "n = Σ P_i × P_i+1 = {n}",
        "n = Σ P_i × P_i+1 = {n}",
    ),
    e(
        "pip.msg.drop",
        "The largest |n_k| is that of {axis}: drop {axis}, keep ({u}, {v}) as (x, y).",
        "Das größte |n_k| hat {axis}: {axis} weglassen, ({u}, {v}) als (x, y) behalten.",
    ),
    e(
        "pip.msg.move",
        "Move S = {s} to the origin: {points}",
        "S = {s} in den Ursprung verschieben: {points}",
    ),
    e("pip.case.sure_hit", "sure hit", "sicherer Schnitt"),
    // The short words of the table's cells.
    e("pip.cell.sure_hit", "sure hit", "sicherer Schnitt"),
    e("pip.cell.vertex", "vertex", "Ecke"),
    e("pip.cell.on_axis", "on axis", "auf der Achse"),
    e(
        "pip.cell.signs_differ",
        "signs differ",
        "Vorzeichen verschieden",
    ),
    e("pip.cell.signs_equal", "signs equal", "Vorzeichen gleich"),
    e(
        "pip.cell.dropped_axis",
        "dropped axis",
        "weggelassene Achse",
    ),
    e(
        "pip.case.both_x_neg",
        "no hit: both x < 0",
        "kein Schnitt: beide x < 0",
    ),
    e(
        "pip.case.both_y_neg",
        "no hit: both y < 0",
        "kein Schnitt: beide y < 0",
    ),
    e(
        "pip.case.both_y_pos",
        "no hit: both y > 0",
        "kein Schnitt: beide y > 0",
    ),
    e(
        "pip.case.at_vertex",
        "vertex on the axis",
        "Ecke auf der Achse",
    ),
    e(
        "pip.case.on_axis",
        "edge on the axis",
        "Kante auf der Achse",
    ),
    e(
        "pip.case.alpha_hit",
        "α_i: x > 0, hit",
        "α_i: x > 0, Schnitt",
    ),
    e(
        "pip.case.alpha_miss",
        "α_i: x ≤ 0, no hit",
        "α_i: x ≤ 0, kein Schnitt",
    ),
    e(
        "pip.case.vertex_differ",
        "neighbours' y signs differ: count",
        "y-Vorzeichen der Nachbarn verschieden: zählen",
    ),
    e(
        "pip.case.vertex_same",
        "neighbours' y signs equal: no count",
        "y-Vorzeichen der Nachbarn gleich: nicht zählen",
    ),
    e(
        "pip.case.vertex_negative",
        "on the negative x axis: no count",
        "auf der negativen x-Achse: nicht zählen",
    ),
    e(
        "pip.case.sure_hit.msg",
        "{edge}: both x > 0 and the y signs differ: a sure hit; crossings {count}.",
        "{edge}: beide x > 0 und die y-Vorzeichen verschieden: sicherer Schnitt; Schnitte {count}.",
    ),
    e(
        "pip.case.both_x_neg.msg",
        "{edge}: both x < 0: no hit; crossings {count}.",
        "{edge}: beide x < 0: kein Schnitt; Schnitte {count}.",
    ),
    e(
        "pip.case.both_y_neg.msg",
        "{edge}: both y < 0: no hit; crossings {count}.",
        "{edge}: beide y < 0: kein Schnitt; Schnitte {count}.",
    ),
    e(
        "pip.case.both_y_pos.msg",
        "{edge}: both y > 0: no hit; crossings {count}.",
        "{edge}: beide y > 0: kein Schnitt; Schnitte {count}.",
    ),
    e(
        "pip.case.at_vertex.msg",
        "{edge} meets the x axis at a vertex: the vertex decides; crossings {count}.",
        "{edge} trifft die x-Achse in einer Ecke: die Ecke entscheidet; Schnitte {count}.",
    ),
    e(
        "pip.case.on_axis.msg",
        "{edge} lies on the x axis: look past it; crossings {count}.",
        "{edge} liegt auf der x-Achse: darüber hinwegsehen; Schnitte {count}.",
    ),
    e(
        "pip.case.alpha_hit.msg",
        "{edge}: {sub} > 0: a hit; crossings {count}.",
        "{edge}: {sub} > 0: Schnitt; Schnitte {count}.",
    ),
    e(
        "pip.case.alpha_miss.msg",
        "{edge}: {sub} ≤ 0: no hit; crossings {count}.",
        "{edge}: {sub} ≤ 0: kein Schnitt; Schnitte {count}.",
    ),
    e(
        "pip.case.vertex_differ.msg",
        "{vertex} on the positive x axis, neighbours' y = {before} and {after} differ in sign: count; crossings {count}.",
        "{vertex} auf der positiven x-Achse, die y = {before} und {after} der Nachbarn haben verschiedene Vorzeichen: zählen; Schnitte {count}.",
    ),
    e(
        "pip.case.vertex_same.msg",
        "{vertex} on the positive x axis, neighbours' y = {before} and {after} have the same sign: no count; crossings {count}.",
        "{vertex} auf der positiven x-Achse, die y = {before} und {after} der Nachbarn haben gleiche Vorzeichen: nicht zählen; Schnitte {count}.",
    ),
    e(
        "pip.case.vertex_negative.msg",
        "{vertex} is not on the positive x axis: no count; crossings {count}.",
        "{vertex} liegt nicht auf der positiven x-Achse: nicht zählen; Schnitte {count}.",
    ),
    e(
        "pip.msg.inside",
        "{count} crossings, odd: S lies inside.",
        "{count} Schnitte, ungerade: S liegt innen.",
    ),
    e(
        "pip.msg.outside",
        "{count} crossings, even: S lies outside.",
        "{count} Schnitte, gerade: S liegt außen.",
    ),
    e(
        "pip.msg.boundary",
        "S lies on the polygon's boundary: it counts as inside.",
        "S liegt auf dem Rand des Polygons: es zählt als innen.",
    ),
];
