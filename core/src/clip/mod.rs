//! Clipping: window edge coordinates (WEC), outcodes, line clipping (the outcode algorithm of
//! Cohen and Sutherland with WEC, and the parametric Liang–Barsky algorithm), polygon clipping
//! after Sutherland and Hodgman (against the window or any convex polygon), and clipping in
//! homogeneous clip space before the perspective divide.
//!
//! Conventions (SYLLABUS 7.1):
//! - The window is `[x_min, x_max] × [y_min, y_max]`, NDC `[−1, 1]²` by default, with
//!   `WEC(P) = (p_x − x_min, x_max − p_x, p_y − y_min, y_max − p_y)`: a coordinate is ≥ 0 inside
//!   its edge and its magnitude is the distance to the edge. Points on an edge are inside.
//! - An outcode has one bit per edge, set where the WEC is negative. The bits are written in the
//!   order L R B T by default, or T B R L (Cohen–Sutherland's order) as a [`BitOrder`] setting;
//!   the order only changes how a code is written, never which edges are processed when: edges
//!   are always processed L, R, B, T.
//! - α against one edge is `wec(P1) / (wec(P1) − wec(P2))`, the point `P1 + α (P2 − P1)`; the
//!   clipped coordinate is then set exactly onto the edge. With the exact arithmetic used here
//!   ([`Rational`]) that assignment never changes a value; [`line::outcode_clip_f64`] shows
//!   what goes wrong with floating point numbers when it is left out.
//! - Against a convex polygon `Q_1 … Q_n`: `wec_i(P) = −(n_i · (P − Q_i))` with the outward
//!   normal `n_i` of the edge `Q_i Q_{i+1}`. Either vertex order is accepted; the orientation is
//!   found from the signed area and stated in the trace.
//! - In clip space a point `(x, y, z, w)` is inside when `w+x, w−x, w+y, w−y, w+z, w−z ≥ 0`,
//!   the planes L, R, B, T, N (near), F (far). Adding a pair gives `2w ≥ 0`, so a point with
//!   `w < 0` is always outside: clipping before the divide removes everything behind the eye.
//!
//! Every number is exact. The machine-readable keys of each step are documented with
//! [`clip_line`], [`clip_polygon`] and [`clip_homogeneous`].

mod homogeneous;
pub mod line;
mod messages;
pub mod polygon;

pub use homogeneous::{
    ClippedVertex, HomogeneousClip, HomogeneousFrame, HomogeneousInput, Point4, Primitive,
    clip_homogeneous, clip_space_wec, divide, homogeneous_presets,
};
pub use line::{
    LbKind, LbRow, LineClip, LineClipInput, LineFrame, LineMethod, LineStatus, OutcodeDecision,
    OutcodeStep, clip_line, line_presets,
};
pub(crate) use messages::MESSAGES;
pub use polygon::{
    ClipEdge, ClipRegion, EdgeVertex, Orientation, PolygonClip, PolygonClipInput, PolygonFrame,
    ShCase, ShEmit, ShPair, ShStage, clip_polygon, even_odd_area, polygon_presets,
    self_intersection,
};

use crate::i18n::Message;
use crate::rational::{Rational, RationalError};
use crate::trace::Value;
use serde::{Deserialize, Serialize};

/// A point of the plane, exact.
pub type Point = [Rational; 2];

/// The most vertices a subject or clip polygon may have.
pub const MAX_VERTICES: usize = 1000;

/// The largest coordinate magnitude accepted, so that exact arithmetic stays within 128 bits
/// for every input of reasonable precision.
pub const MAX_COORD: i64 = 1_000_000;

/// How an outcode is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BitOrder {
    /// `b_L b_R b_B b_T` (the course's order); in clip space `b_L b_R b_B b_T b_N b_F`.
    #[default]
    Lrbt,
    /// `b_T b_B b_R b_L` (Cohen–Sutherland's order); in clip space `b_F b_N b_T b_B b_R b_L`.
    Tbrl,
}

impl BitOrder {
    /// The edges in the order their bits are written, for `edges` given in L, R, B, T (N, F)
    /// order.
    pub fn arrange(self, edges: &[Edge]) -> Vec<Edge> {
        match self {
            BitOrder::Lrbt => edges.to_vec(),
            BitOrder::Tbrl => edges.iter().rev().copied().collect(),
        }
    }

    /// The name of the order, as the letters of its edges (`LRBT`, `TBRL`, `LRBTNF`, ...).
    pub fn letters(self, edges: &[Edge]) -> String {
        self.arrange(edges).iter().map(|e| e.symbol()).collect()
    }
}

/// A window edge or, in clip space, a clipping plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Edge {
    /// Left: `x ≥ x_min` (clip space `w + x ≥ 0`).
    L,
    /// Right: `x ≤ x_max` (clip space `w − x ≥ 0`).
    R,
    /// Bottom: `y ≥ y_min` (clip space `w + y ≥ 0`).
    B,
    /// Top: `y ≤ y_max` (clip space `w − y ≥ 0`).
    T,
    /// Near: clip space `w + z ≥ 0` (NDC z = −1 is the near plane).
    N,
    /// Far: clip space `w − z ≥ 0`.
    F,
}

impl Edge {
    /// The four window edges in processing order.
    pub const WINDOW: [Edge; 4] = [Edge::L, Edge::R, Edge::B, Edge::T];
    /// The six planes of clip space in processing order.
    pub const CLIP_SPACE: [Edge; 6] = [Edge::L, Edge::R, Edge::B, Edge::T, Edge::N, Edge::F];

    /// The outcode bit of this edge (independent of how codes are written).
    pub const fn bit(self) -> u8 {
        match self {
            Edge::L => 1,
            Edge::R => 2,
            Edge::B => 4,
            Edge::T => 8,
            Edge::N => 16,
            Edge::F => 32,
        }
    }

    /// The letter: `L`, `R`, `B`, `T`, `N`, `F`.
    pub const fn symbol(self) -> &'static str {
        match self {
            Edge::L => "L",
            Edge::R => "R",
            Edge::B => "B",
            Edge::T => "T",
            Edge::N => "N",
            Edge::F => "F",
        }
    }

    /// The catalogue key of the edge's name (`left`, `links`, ...).
    pub const fn name_key(self) -> &'static str {
        match self {
            Edge::L => "clip.edge.l",
            Edge::R => "clip.edge.r",
            Edge::B => "clip.edge.b",
            Edge::T => "clip.edge.t",
            Edge::N => "clip.edge.n",
            Edge::F => "clip.edge.f",
        }
    }

    /// The clip-space WEC formula of this plane, for example `w+x`.
    pub const fn clip_space_formula(self) -> &'static str {
        match self {
            Edge::L => "w+x",
            Edge::R => "w−x",
            Edge::B => "w+y",
            Edge::T => "w−y",
            Edge::N => "w+z",
            Edge::F => "w−z",
        }
    }
}

/// An outcode: one bit per edge, set where the point is outside that edge (WEC < 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub struct Outcode(pub u8);

impl Outcode {
    /// The outcode of a point from its WEC, `wec[i]` belonging to `edges[i]`.
    pub fn from_wec(wec: &[Rational], edges: &[Edge]) -> Self {
        Outcode(
            wec.iter()
                .zip(edges)
                .filter(|(w, _)| **w < Rational::ZERO)
                .fold(0, |acc, (_, e)| acc | e.bit()),
        )
    }

    /// True when the bit of `edge` is set.
    pub const fn has(self, edge: Edge) -> bool {
        self.0 & edge.bit() != 0
    }

    /// Bitwise AND.
    #[must_use]
    pub const fn and(self, other: Self) -> Self {
        Outcode(self.0 & other.0)
    }

    /// Bitwise OR.
    #[must_use]
    pub const fn or(self, other: Self) -> Self {
        Outcode(self.0 | other.0)
    }

    /// True when no bit is set.
    pub const fn is_zero(self) -> bool {
        self.0 == 0
    }

    /// The code as a bit string in `order`, one digit per edge of `edges` (given in L, R, B, T
    /// (N, F) order): LRBT writes `1010` for a point left of and below the window.
    pub fn bits(self, order: BitOrder, edges: &[Edge]) -> String {
        order
            .arrange(edges)
            .iter()
            .map(|e| if self.has(*e) { '1' } else { '0' })
            .collect()
    }

    /// The four-bit code of a window point as a bit string.
    pub fn bits4(self, order: BitOrder) -> String {
        self.bits(order, &Edge::WINDOW)
    }
}

/// Why a clipping run is impossible.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ClipError {
    /// A window with `min ≥ max` on an axis.
    #[error("window: {axis}_max ({max}) must be greater than {axis}_min ({min})")]
    DegenerateWindow {
        /// `x` or `y`.
        axis: &'static str,
        /// The minimum given.
        min: String,
        /// The maximum given.
        max: String,
    },
    /// A polygon with fewer than three vertices.
    #[error("the {what} needs at least three vertices, got {count}")]
    TooFewVertices {
        /// `polygon` or `clip polygon`.
        what: &'static str,
        /// How many were given.
        count: usize,
    },
    /// A polygon with too many vertices.
    #[error("the {what} has {count} vertices; at most {MAX_VERTICES} are accepted")]
    TooManyVertices {
        /// `polygon` or `clip polygon`.
        what: &'static str,
        /// How many were given.
        count: usize,
    },
    /// A coordinate too large for exact arithmetic.
    #[error("coordinate {0} is outside the range ±{MAX_COORD}")]
    OutOfRange(String),
    /// Two vertices of the clip polygon coincide.
    #[error(
        "the clip polygon is degenerate: Q{first} and Q{second} are the same point {point}; give each vertex once"
    )]
    RepeatedClipVertex {
        /// 1-based index of the first.
        first: usize,
        /// 1-based index of the second.
        second: usize,
        /// The point.
        point: String,
    },
    /// All vertices of the clip polygon lie on one line.
    #[error("the clip polygon is degenerate: its vertices lie on one line (area 0)")]
    CollinearClipPolygon,
    /// The clip polygon is not convex.
    #[error(
        "the clip polygon is not convex: Q{vertex} lies outside the line through its edge Q{edge_from}Q{edge_to}; Sutherland–Hodgman needs a convex clip polygon"
    )]
    NotConvex {
        /// 1-based index of the offending vertex.
        vertex: usize,
        /// 1-based index of the edge's start.
        edge_from: usize,
        /// 1-based index of the edge's end.
        edge_to: usize,
    },
    /// A homogeneous vertex with all four coordinates zero.
    #[error("vertex {0} is (0, 0, 0, 0), which is no point in homogeneous coordinates")]
    ZeroHomogeneous(usize),
    /// Exact arithmetic failed.
    #[error(transparent)]
    Arithmetic(#[from] RationalError),
}

impl crate::Explain for ClipError {
    /// The error as a catalogue message, so the app can show it in German or English; its
    /// English text is the `Display` text.
    fn message(&self) -> Message {
        let what = |what: &str| if what == "polygon" { "polygon" } else { "clip" };
        match self {
            ClipError::DegenerateWindow { axis, min, max } => {
                Message::new("clip.err.degenerate_window")
                    .arg("axis", *axis)
                    .arg("min", min.as_str())
                    .arg("max", max.as_str())
            }
            ClipError::TooFewVertices { what: w, count } => {
                Message::new(&format!("clip.err.too_few.{}", what(w))).arg("count", *count)
            }
            ClipError::TooManyVertices { what: w, count } => {
                Message::new(&format!("clip.err.too_many.{}", what(w)))
                    .arg("count", *count)
                    .arg("max", MAX_VERTICES)
            }
            ClipError::OutOfRange(c) => Message::new("clip.err.out_of_range")
                .arg("c", c.as_str())
                .arg("max", MAX_COORD),
            ClipError::RepeatedClipVertex {
                first,
                second,
                point,
            } => Message::new("clip.err.repeated")
                .arg("first", *first)
                .arg("second", *second)
                .arg("point", point.as_str()),
            ClipError::CollinearClipPolygon => Message::new("clip.err.collinear"),
            ClipError::NotConvex {
                vertex,
                edge_from,
                edge_to,
            } => Message::new("clip.err.not_convex")
                .arg("vertex", *vertex)
                .arg("edge_from", *edge_from)
                .arg("edge_to", *edge_to),
            ClipError::ZeroHomogeneous(i) => Message::new("clip.err.zero_homogeneous").arg("i", *i),
            ClipError::Arithmetic(e) => Message::new(match e {
                RationalError::DivisionByZero => "clip.err.division_by_zero",
                RationalError::ExponentOutOfRange(_) => "clip.err.exponent",
                RationalError::Parse(_) => "clip.err.parse",
            })
            .arg(
                "text",
                match e {
                    RationalError::Parse(t) | RationalError::ExponentOutOfRange(t) => t.as_str(),
                    RationalError::DivisionByZero => "",
                },
            )
            .arg("max", i64::from(crate::rational::MAX_EXPONENT)),
        }
    }
}

/// A window `[x_min, x_max] × [y_min, y_max]`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Window {
    /// Left edge.
    pub x_min: Rational,
    /// Bottom edge.
    pub y_min: Rational,
    /// Right edge.
    pub x_max: Rational,
    /// Top edge.
    pub y_max: Rational,
}

impl Default for Window {
    fn default() -> Self {
        Self::NDC
    }
}

impl Window {
    /// The NDC window `[−1, 1]²`.
    pub const NDC: Self = Self {
        x_min: Rational::int(-1),
        y_min: Rational::int(-1),
        x_max: Rational::int(1),
        y_max: Rational::int(1),
    };

    /// The window `x_min, y_min, x_max, y_max`, refused when `min ≥ max` on an axis.
    pub fn new(rect: [Rational; 4]) -> Result<Self, ClipError> {
        for c in &rect {
            check_coord(c)?;
        }
        let [x_min, y_min, x_max, y_max] = rect;
        for (axis, lo, hi) in [("x", &x_min, &x_max), ("y", &y_min, &y_max)] {
            if lo >= hi {
                return Err(ClipError::DegenerateWindow {
                    axis,
                    min: lo.to_string(),
                    max: hi.to_string(),
                });
            }
        }
        Ok(Self {
            x_min,
            y_min,
            x_max,
            y_max,
        })
    }

    /// `x_min, y_min, x_max, y_max`.
    pub fn rect(&self) -> [Rational; 4] {
        [
            self.x_min.clone(),
            self.y_min.clone(),
            self.x_max.clone(),
            self.y_max.clone(),
        ]
    }

    /// True for `[−1, 1]²`.
    pub fn is_ndc(&self) -> bool {
        *self == Self::NDC
    }

    /// The coordinate value of an edge: `x_min` for L, `x_max` for R, `y_min` for B, `y_max`
    /// for T; `None` for the clip-space planes N and F.
    pub fn edge_value(&self, edge: Edge) -> Option<Rational> {
        match edge {
            Edge::L => Some(self.x_min.clone()),
            Edge::R => Some(self.x_max.clone()),
            Edge::B => Some(self.y_min.clone()),
            Edge::T => Some(self.y_max.clone()),
            Edge::N | Edge::F => None,
        }
    }

    /// One window edge coordinate of `p`.
    pub fn wec_of(&self, p: &Point, edge: Edge) -> Result<Rational, ClipError> {
        Ok(match edge {
            Edge::L => p[0].checked_sub(&self.x_min)?,
            Edge::R => self.x_max.checked_sub(&p[0])?,
            Edge::B => p[1].checked_sub(&self.y_min)?,
            Edge::T => self.y_max.checked_sub(&p[1])?,
            Edge::N | Edge::F => Rational::ZERO,
        })
    }

    /// The window edge coordinates `(wec_L, wec_R, wec_B, wec_T)` of `p`.
    pub fn wec(&self, p: &Point) -> Result<[Rational; 4], ClipError> {
        Ok([
            self.wec_of(p, Edge::L)?,
            self.wec_of(p, Edge::R)?,
            self.wec_of(p, Edge::B)?,
            self.wec_of(p, Edge::T)?,
        ])
    }

    /// The outcode of `p`.
    pub fn outcode(&self, p: &Point) -> Result<Outcode, ClipError> {
        Ok(Outcode::from_wec(&self.wec(p)?, &Edge::WINDOW))
    }

    /// True when `p` lies in the closed window.
    pub fn contains(&self, p: &Point) -> bool {
        p[0] >= self.x_min && p[0] <= self.x_max && p[1] >= self.y_min && p[1] <= self.y_max
    }

    /// The WEC formula of an edge with this window's numbers, for example `x − (−1)` or `1 − x`.
    fn wec_formula(&self, edge: Edge) -> String {
        let v = |r: Rational| Value::exact(r).to_string();
        let minus = |r: Rational| {
            if r < Rational::ZERO {
                format!("+ {}", v(-r))
            } else {
                format!("− {}", v(r))
            }
        };
        match edge {
            Edge::L => format!("x {}", minus(self.x_min.clone())),
            Edge::R => format!("{} − x", v(self.x_max.clone())),
            Edge::B => format!("y {}", minus(self.y_min.clone())),
            Edge::T => format!("{} − y", v(self.y_max.clone())),
            Edge::N | Edge::F => String::new(),
        }
    }

    /// The nine regions around and inside the window, each with its outcode, for a canvas.
    pub fn regions(&self, order: BitOrder) -> Vec<Region> {
        let xs = [
            (None, Some(self.x_min.clone()), Edge::L.bit()),
            (Some(self.x_min.clone()), Some(self.x_max.clone()), 0),
            (Some(self.x_max.clone()), None, Edge::R.bit()),
        ];
        let ys = [
            (Some(self.y_max.clone()), None, Edge::T.bit()),
            (Some(self.y_min.clone()), Some(self.y_max.clone()), 0),
            (None, Some(self.y_min.clone()), Edge::B.bit()),
        ];
        let mut out = Vec::with_capacity(9);
        for (y0, y1, by) in ys {
            for (x0, x1, bx) in xs.clone() {
                let outcode = Outcode(bx | by);
                out.push(Region {
                    outcode,
                    bits: outcode.bits4(order),
                    x: [x0, x1],
                    y: [y0.clone(), y1.clone()],
                });
            }
        }
        out
    }
}

/// One of the nine outcode regions of a window; an unbounded side is `None`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Region {
    /// The outcode shared by every point of the region's interior.
    pub outcode: Outcode,
    /// The code as a bit string in the chosen order.
    pub bits: String,
    /// `[x_from, x_to]`; `None` where the region is unbounded.
    pub x: [Option<Rational>; 2],
    /// `[y_from, y_to]`; `None` where the region is unbounded.
    pub y: [Option<Rational>; 2],
}

/// A linear WEC `wec(P) = a · P + c` of one clip edge or plane, in any dimension.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Linear<const D: usize> {
    pub a: [Rational; D],
    pub c: Rational,
}

impl<const D: usize> Linear<D> {
    pub fn eval(&self, p: &[Rational; D]) -> Result<Rational, ClipError> {
        let mut s = self.c.clone();
        for (a, x) in self.a.iter().zip(p) {
            s = s.checked_add(a.checked_mul(x)?)?;
        }
        Ok(s)
    }
}

/// `α = w1 / (w1 − w2)`.
pub(crate) fn alpha(w1: &Rational, w2: &Rational) -> Result<Rational, ClipError> {
    Ok(w1.checked_div(w1.checked_sub(w2)?)?)
}

/// `P1 + α (P2 − P1)`.
pub(crate) fn lerp<const D: usize>(
    p1: &[Rational; D],
    p2: &[Rational; D],
    a: &Rational,
) -> Result<[Rational; D], ClipError> {
    let mut out = p1.clone();
    for i in 0..D {
        out[i] = p1[i].checked_add(a.checked_mul(p2[i].checked_sub(&p1[i])?)?)?;
    }
    Ok(out)
}

pub(crate) fn check_coord(c: &Rational) -> Result<(), ClipError> {
    let lim = Rational::int(MAX_COORD);
    if c > lim || c < -lim {
        return Err(ClipError::OutOfRange(c.to_string()));
    }
    Ok(())
}

/// An exact number as a trace value.
pub(crate) fn ex(r: Rational) -> Value {
    Value::exact(r)
}

/// A point as a trace value.
pub(crate) fn pt<const D: usize>(p: &[Rational; D]) -> Value {
    Value::List(p.iter().map(|r| ex(r.clone())).collect())
}

/// A list of points as a trace value.
pub(crate) fn pts<const D: usize>(ps: &[[Rational; D]]) -> Value {
    Value::List(ps.iter().map(pt).collect())
}

/// A point as JSON numbers.
pub(crate) fn pt_json<const D: usize>(p: &[Rational; D]) -> serde_json::Value {
    serde_json::Value::Array(p.iter().map(|r| serde_json::json!(r.to_f64())).collect())
}

/// A point as exact JSON strings.
pub(crate) fn pt_exact<const D: usize>(p: &[Rational; D]) -> serde_json::Value {
    serde_json::Value::Array(p.iter().map(|r| serde_json::json!(r.to_string())).collect())
}

/// A number as JSON.
pub(crate) fn num_json(r: &Rational) -> serde_json::Value {
    serde_json::json!(r.to_f64())
}

/// Twice the signed area of a polygon (positive when counter-clockwise).
pub fn twice_signed_area(poly: &[Point]) -> Result<Rational, ClipError> {
    let mut s = Rational::ZERO;
    for (i, p) in poly.iter().enumerate() {
        let q = &poly[(i + 1) % poly.len()];
        s = s.checked_add(
            p[0].checked_mul(&q[1])?
                .checked_sub(q[0].checked_mul(&p[1])?)?,
        )?;
    }
    Ok(s)
}

/// Parses a decimal that is known to be valid (presets and tests).
pub(crate) fn q(s: &str) -> Rational {
    Rational::parse(s).unwrap_or(Rational::ZERO)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::Explain;

    fn p(x: &str, y: &str) -> Point {
        [q(x), q(y)]
    }

    /// Hand-worked: NDC window. P = (−2, 0.5): WEC (−1, 3, 1.5, 0.5), outcode L only.
    /// Q = (1.5, −3): WEC (2.5, −0.5, −2, 4), outcode R and B.
    #[test]
    fn hand_worked_wec_and_outcodes() {
        let w = Window::NDC;
        assert_eq!(
            w.wec(&p("-2", "0.5")).unwrap(),
            [q("-1"), q("3"), q("1.5"), q("0.5")]
        );
        let oc = w.outcode(&p("-2", "0.5")).unwrap();
        assert_eq!(oc.bits4(BitOrder::Lrbt), "1000");
        assert_eq!(oc.bits4(BitOrder::Tbrl), "0001");
        assert_eq!(
            w.wec(&p("1.5", "-3")).unwrap(),
            [q("2.5"), q("-0.5"), q("-2"), q("4")]
        );
        let oc2 = w.outcode(&p("1.5", "-3")).unwrap();
        assert_eq!(oc2.bits4(BitOrder::Lrbt), "0110");
        assert_eq!(oc2.bits4(BitOrder::Tbrl), "0110");
        assert!(oc.and(oc2).is_zero());
        assert_eq!(oc.or(oc2).bits4(BitOrder::Lrbt), "1110");
        // On the edge counts as inside.
        assert!(w.outcode(&p("1", "-1")).unwrap().is_zero());
    }

    /// Hand-worked: window [2, 6] × [1, 4]; P = (0, 5): WEC (−2, 6, 4, −1), left and above.
    #[test]
    fn general_window_wec() {
        let w = Window::new([q("2"), q("1"), q("6"), q("4")]).unwrap();
        assert_eq!(
            w.wec(&p("0", "5")).unwrap(),
            [q("-2"), q("6"), q("4"), q("-1")]
        );
        let oc = w.outcode(&p("0", "5")).unwrap();
        assert_eq!(oc.bits4(BitOrder::Lrbt), "1001");
        assert_eq!(oc.bits4(BitOrder::Tbrl), "1001");
        assert_eq!(w.wec_formula(Edge::L), "x − 2");
        assert_eq!(Window::NDC.wec_formula(Edge::L), "x + 1");
        assert_eq!(Window::NDC.wec_formula(Edge::T), "1 − y");
    }

    /// The table of all nine regions, LRBT and TBRL, written out by hand.
    #[test]
    fn nine_region_table() {
        let lrbt: Vec<String> = Window::NDC
            .regions(BitOrder::Lrbt)
            .into_iter()
            .map(|r| r.bits)
            .collect();
        assert_eq!(
            lrbt,
            [
                "1001", "0001", "0101", // top row: left, middle, right
                "1000", "0000", "0100", // middle row
                "1010", "0010", "0110", // bottom row
            ]
        );
        let tbrl: Vec<String> = Window::NDC
            .regions(BitOrder::Tbrl)
            .into_iter()
            .map(|r| r.bits)
            .collect();
        assert_eq!(
            tbrl,
            [
                "1001", "1000", "1010", "0001", "0000", "0010", "0101", "0100", "0110"
            ]
        );
        // Each region's code is the code of an interior sample point.
        for r in Window::NDC.regions(BitOrder::Lrbt) {
            let mid = |lo: Option<Rational>, hi: Option<Rational>| match (lo, hi) {
                (None, Some(h)) => h.checked_sub(Rational::ONE).unwrap(),
                (Some(l), None) => l.checked_add(Rational::ONE).unwrap(),
                (Some(l), Some(h)) => l
                    .checked_add(h)
                    .unwrap()
                    .checked_div(Rational::int(2))
                    .unwrap(),
                (None, None) => Rational::ZERO,
            };
            let sample = [
                mid(r.x[0].clone(), r.x[1].clone()),
                mid(r.y[0].clone(), r.y[1].clone()),
            ];
            assert_eq!(Window::NDC.outcode(&sample).unwrap(), r.outcode);
        }
    }

    #[test]
    fn degenerate_windows_are_refused() {
        let e = Window::new([q("1"), q("0"), q("1"), q("2")]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "window: x_max (1) must be greater than x_min (1)"
        );
        let e = Window::new([q("0"), q("3"), q("1"), q("2")]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "window: y_max (2) must be greater than y_min (3)"
        );
        assert!(matches!(
            Window::new([q("0"), q("0"), q("1e7"), q("2")]),
            Err(ClipError::OutOfRange(_))
        ));
    }

    /// Every preset's trace loads back from JSON unchanged and renders in every format and
    /// both languages; every message key it uses is in the catalogue.
    #[test]
    fn preset_traces_round_trip_and_render() {
        let mut traces = Vec::new();
        for (_, input) in line_presets() {
            for method in [LineMethod::Outcode, LineMethod::LiangBarsky] {
                traces.push(
                    clip_line(&LineClipInput {
                        method,
                        ..input.clone()
                    })
                    .unwrap()
                    .trace,
                );
            }
        }
        for (_, input) in polygon_presets() {
            traces.push(clip_polygon(&input).unwrap().trace);
        }
        for (_, input) in homogeneous_presets() {
            traces.push(clip_homogeneous(&input).unwrap().trace);
        }
        for t in &traces {
            let back = crate::trace::Trace::from_json(&t.to_json()).unwrap();
            assert_eq!(&back, t);
            for format in crate::Format::ALL {
                for lang in [crate::Lang::En, crate::Lang::De] {
                    assert!(!crate::export::render(t, format, lang, 4).is_empty());
                }
            }
            let keys = std::iter::once(&t.title)
                .chain(&t.pseudocode)
                .chain(t.steps.iter().map(|s| &s.message.key))
                .chain(t.summary.iter().map(|m| &m.key))
                .chain(std::iter::once(&t.table.title))
                .chain(t.tables.iter().map(|x| &x.title))
                .chain(t.table.columns.iter().map(|c| &c.label));
            for k in keys {
                if k.contains('.') {
                    assert!(crate::i18n::template(k, crate::Lang::De).is_some(), "{k}");
                }
            }
        }
    }

    /// The catalogue message of every error renders, in English, exactly the `Display` text,
    /// and has a German text of its own.
    #[test]
    fn error_messages_match_display_and_are_translated() {
        let errors = [
            ClipError::DegenerateWindow {
                axis: "x",
                min: "1".into(),
                max: "0".into(),
            },
            ClipError::TooFewVertices {
                what: "polygon",
                count: 2,
            },
            ClipError::TooFewVertices {
                what: "clip polygon",
                count: 1,
            },
            ClipError::TooManyVertices {
                what: "polygon",
                count: 1001,
            },
            ClipError::TooManyVertices {
                what: "clip polygon",
                count: 1002,
            },
            ClipError::OutOfRange("10000000".into()),
            ClipError::RepeatedClipVertex {
                first: 2,
                second: 3,
                point: "(1, 0)".into(),
            },
            ClipError::CollinearClipPolygon,
            ClipError::NotConvex {
                vertex: 4,
                edge_from: 2,
                edge_to: 3,
            },
            ClipError::ZeroHomogeneous(1),
            ClipError::Arithmetic(RationalError::DivisionByZero),
            ClipError::Arithmetic(RationalError::ExponentOutOfRange("1e9999".into())),
            ClipError::Arithmetic(RationalError::Parse("x".into())),
        ];
        for e in errors {
            let m = e.message();
            assert_eq!(m.render(crate::Lang::En), e.to_string());
            let de = m.render(crate::Lang::De);
            assert_ne!(de, e.to_string(), "{de}");
            assert!(!de.contains('{'), "{de}");
        }
        let de = ClipError::NotConvex {
            vertex: 4,
            edge_from: 2,
            edge_to: 3,
        }
        .message()
        .render(crate::Lang::De);
        assert_eq!(
            de,
            "das Clip-Polygon ist nicht konvex: Q4 liegt außerhalb der Geraden durch seine Kante Q2Q3; Sutherland–Hodgman braucht ein konvexes Clip-Polygon"
        );
    }

    #[test]
    fn six_bit_codes() {
        let oc = Outcode(Edge::L.bit() | Edge::N.bit());
        assert_eq!(oc.bits(BitOrder::Lrbt, &Edge::CLIP_SPACE), "100010");
        assert_eq!(oc.bits(BitOrder::Tbrl, &Edge::CLIP_SPACE), "010001");
        assert_eq!(BitOrder::Tbrl.letters(&Edge::CLIP_SPACE), "FNTBRL");
    }
}
