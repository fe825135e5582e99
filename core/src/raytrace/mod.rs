//! Ray tracing (SYLLABUS 8): rays `R(α) = V + α r` with α > 0, their intersections with
//! planes, spheres, triangles, polygons and implicit quadrics `F: R³ → R`, the course's point
//! in polygon test, bounding boxes and the slab test (Kay–Kajiya), an octree that counts its
//! intersection tests, ray casting of the rasteriser's scene and recursive ray tracing with
//! shadow rays, reflection and refraction.
//!
//! The hand computations ([`polygon`], [`slab`], [`intersect`], [`raysum`]) are exact
//! ([`Rational`], a root makes a decimal [`Scalar::Real`]) and return a typed result with a
//! [`crate::Trace`] stepped per edge, per axis or per node as on paper. The pictures
//! ([`cast`], [`tracer`]) work in floating point over the renderer's [`crate::render::Scene`]
//! and [`crate::render::Camera`], accelerated by a flat BVH ([`accel`]); [`octree`] is the
//! course's octree with its walk as a trace.

pub mod accel;
pub mod cast;
pub mod intersect;
pub mod octree;
pub mod polygon;
pub mod raysum;
pub mod slab;
pub mod tracer;

use crate::foundations::Scalar;
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;

/// Why a ray computation cannot be done: degenerate input, one line in either language.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RayError {
    /// A vector or point without three components.
    #[error("{name} must have 3 components, not {got}")]
    Dimension {
        /// The quantity's name.
        name: &'static str,
        /// Its number of components.
        got: usize,
    },
    /// The direction r = 0 defines no ray.
    #[error("the direction r is the zero vector: it defines no ray")]
    ZeroDirection,
    /// A box whose minimum exceeds its maximum on an axis.
    #[error("the box is empty: its minimum {axis} is greater than its maximum {axis}")]
    EmptyBox {
        /// The axis (`x`, `y`, `z`).
        axis: &'static str,
    },
    /// A polygon of fewer than three vertices.
    #[error("a polygon needs at least 3 vertices, got {0}")]
    TooFewVertices(usize),
    /// More vertices than a hand computation can show.
    #[error("a polygon may have at most {max} vertices, got {got}", max = MAX_VERTICES)]
    TooManyVertices {
        /// The vertices given.
        got: usize,
    },
    /// A polygon or triangle of zero area (all vertices on one line).
    #[error("the polygon has zero area (its vertices lie on one line): it spans no plane")]
    ZeroArea,
    /// A sphere of radius ≤ 0.
    #[error("the sphere's radius must be greater than 0")]
    Radius,
    /// A plane with the zero normal.
    #[error("the normal n is the zero vector: it defines no plane")]
    ZeroNormal,
    /// A quadric whose coefficients are all zero.
    #[error("every coefficient of F is 0: F = 0 is no surface")]
    ZeroQuadric,
    /// A node path of a ray tree that is not made of `r` and `t`, or whose parent is missing.
    #[error(
        "ray tree node '{0}': a path is a word of r (reflected) and t (transmitted) whose parent node is given"
    )]
    BadNode(String),
    /// A ray tree deeper than [`MAX_TREE_DEPTH`] or given a node twice.
    #[error("ray tree node '{0}' is given twice or lies deeper than {max}", max = MAX_TREE_DEPTH)]
    NodeTwice(String),
    /// A coefficient outside [0, 1].
    #[error("{name} must lie in [0, 1]")]
    Coefficient {
        /// Its name.
        name: &'static str,
    },
    /// A number that is NaN or infinite.
    #[error("{0} is NaN or infinite")]
    NotFinite(&'static str),
    /// An unknown scene name.
    #[error("unknown ray-tracing scene '{0}' (known: {known})", known = tracer::scene_names())]
    UnknownScene(String),
}

/// The most vertices of a polygon given to the hand computation.
pub const MAX_VERTICES: usize = 4096;
/// The deepest node of a ray tree given by hand (the root has depth 0).
pub const MAX_TREE_DEPTH: usize = 8;

impl crate::Explain for RayError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        let m = Message::new;
        match self {
            RayError::Dimension { name, got } => {
                m("rt.err.dimension").arg("name", *name).arg("got", *got)
            }
            RayError::ZeroDirection => m("rt.err.zero_direction"),
            RayError::EmptyBox { axis } => m("rt.err.empty_box").arg("axis", *axis),
            RayError::TooFewVertices(n) => m("rt.err.too_few").arg("got", *n),
            RayError::TooManyVertices { got } => m("rt.err.too_many")
                .arg("got", *got)
                .arg("max", MAX_VERTICES),
            RayError::ZeroArea => m("rt.err.zero_area"),
            RayError::Radius => m("rt.err.radius"),
            RayError::ZeroNormal => m("rt.err.zero_normal"),
            RayError::ZeroQuadric => m("rt.err.zero_quadric"),
            RayError::BadNode(p) => m("rt.err.bad_node").arg("node", p.as_str()),
            RayError::NodeTwice(p) => m("rt.err.node_twice")
                .arg("node", p.as_str())
                .arg("max", MAX_TREE_DEPTH),
            RayError::Coefficient { name } => m("rt.err.coefficient").arg("name", *name),
            RayError::NotFinite(name) => m("rt.err.not_finite").arg("name", *name),
            RayError::UnknownScene(name) => m("rt.err.unknown_scene")
                .arg("name", name.as_str())
                .arg("known", tracer::scene_names()),
        }
    }
}

/// The axis names.
pub const AXES: [&str; 3] = ["x", "y", "z"];

/// Three exact components, or the error naming the quantity.
pub(crate) fn three(name: &'static str, v: &[Rational]) -> Result<[Rational; 3], RayError> {
    match v {
        [a, b, c] => Ok([a.clone(), b.clone(), c.clone()]),
        _ => Err(RayError::Dimension { name, got: v.len() }),
    }
}

/// Exact arithmetic whose only failure, division by zero, the callers exclude.
pub(crate) fn add(a: &Rational, b: &Rational) -> Rational {
    a.checked_add(b).unwrap_or(Rational::ZERO)
}
/// `a − b`.
pub(crate) fn sub(a: &Rational, b: &Rational) -> Rational {
    a.checked_sub(b).unwrap_or(Rational::ZERO)
}
/// `a · b`.
pub(crate) fn mul(a: &Rational, b: &Rational) -> Rational {
    a.checked_mul(b).unwrap_or(Rational::ZERO)
}
/// `a / b` for `b ≠ 0` (0 otherwise; callers check).
pub(crate) fn div(a: &Rational, b: &Rational) -> Rational {
    a.checked_div(b).unwrap_or(Rational::ZERO)
}

/// `a − b` of 3-vectors.
pub(crate) fn vsub(a: &[Rational; 3], b: &[Rational; 3]) -> [Rational; 3] {
    [sub(&a[0], &b[0]), sub(&a[1], &b[1]), sub(&a[2], &b[2])]
}
/// `a · b`.
pub(crate) fn vdot(a: &[Rational; 3], b: &[Rational; 3]) -> Rational {
    add(
        &add(&mul(&a[0], &b[0]), &mul(&a[1], &b[1])),
        &mul(&a[2], &b[2]),
    )
}
/// `a × b`.
pub(crate) fn vcross(a: &[Rational; 3], b: &[Rational; 3]) -> [Rational; 3] {
    let c = |i: usize, j: usize| sub(&mul(&a[i], &b[j]), &mul(&a[j], &b[i]));
    [c(1, 2), c(2, 0), c(0, 1)]
}
/// `a + s·b`.
pub(crate) fn vaxpy(a: &[Rational; 3], s: &Rational, b: &[Rational; 3]) -> [Rational; 3] {
    [
        add(&a[0], &mul(s, &b[0])),
        add(&a[1], &mul(s, &b[1])),
        add(&a[2], &mul(s, &b[2])),
    ]
}
/// Whether every component is zero.
pub(crate) fn vzero(a: &[Rational; 3]) -> bool {
    a.iter().all(|x| x.signum() == 0)
}
/// As scalars of the foundations' helpers.
pub(crate) fn vscalars(a: &[Rational; 3]) -> Vec<Scalar> {
    a.iter().cloned().map(Scalar::Exact).collect()
}
/// As a trace value.
pub(crate) fn vvalue(a: &[Rational; 3]) -> crate::Value {
    crate::foundations::vec_value(&vscalars(a))
}
/// As JSON numbers.
pub(crate) fn vjson(a: &[Rational; 3]) -> serde_json::Value {
    serde_json::json!(a.iter().map(Rational::to_f64).collect::<Vec<_>>())
}
/// As written after an operator: a negative number in parentheses.
pub(crate) fn par(a: &Rational) -> String {
    Scalar::Exact(a.clone()).par()
}
/// As written in a formula.
pub(crate) fn txt(a: &Rational) -> String {
    Scalar::Exact(a.clone()).text()
}

/// A ray `R(α) = V + α r` in floating point, as the pictures use it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// The origin V.
    pub origin: glam::Vec3,
    /// The direction r (not necessarily unit).
    pub dir: glam::Vec3,
}

impl Ray {
    /// `R(α)`.
    pub fn at(&self, alpha: f32) -> glam::Vec3 {
        self.origin + alpha * self.dir
    }
}

/// The chapter's messages: errors and shared words.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "rt.err.dimension",
        "{name} must have 3 components, not {got}",
        "{name} muss 3 Komponenten haben, nicht {got}",
    ),
    e(
        "rt.err.zero_direction",
        "the direction r is the zero vector: it defines no ray",
        "die Richtung r ist der Nullvektor: sie legt keinen Strahl fest",
    ),
    e(
        "rt.err.empty_box",
        "the box is empty: its minimum {axis} is greater than its maximum {axis}",
        "der Quader ist leer: sein kleinstes {axis} ist größer als sein größtes {axis}",
    ),
    e(
        "rt.err.too_few",
        "a polygon needs at least 3 vertices, got {got}",
        "ein Polygon braucht mindestens 3 Ecken, angegeben sind {got}",
    ),
    e(
        "rt.err.too_many",
        "a polygon may have at most {max} vertices, got {got}",
        "ein Polygon darf höchstens {max} Ecken haben, angegeben sind {got}",
    ),
    e(
        "rt.err.zero_area",
        "the polygon has zero area (its vertices lie on one line): it spans no plane",
        "das Polygon hat den Flächeninhalt 0 (seine Ecken liegen auf einer Geraden): es spannt keine Ebene auf",
    ),
    e(
        "rt.err.radius",
        "the sphere's radius must be greater than 0",
        "der Radius der Kugel muss größer als 0 sein",
    ),
    e(
        "rt.err.zero_normal",
        "the normal n is the zero vector: it defines no plane",
        "die Normale n ist der Nullvektor: sie legt keine Ebene fest",
    ),
    e(
        "rt.err.zero_quadric",
        "every coefficient of F is 0: F = 0 is no surface",
        "alle Koeffizienten von F sind 0: F = 0 ist keine Fläche",
    ),
    e(
        "rt.err.bad_node",
        "ray tree node '{node}': a path is a word of r (reflected) and t (transmitted) whose parent node is given",
        "Knoten '{node}' des Strahlbaums: ein Pfad ist ein Wort aus r (reflektiert) und t (transmittiert), dessen Elternknoten angegeben ist",
    ),
    e(
        "rt.err.node_twice",
        "ray tree node '{node}' is given twice or lies deeper than {max}",
        "Knoten '{node}' des Strahlbaums ist doppelt angegeben oder liegt tiefer als {max}",
    ),
    e(
        "rt.err.coefficient",
        "{name} must lie in [0, 1]",
        "{name} muss in [0, 1] liegen",
    ),
    e(
        "rt.err.not_finite",
        "{name} is NaN or infinite",
        "{name} ist NaN oder unendlich",
    ),
    e(
        "rt.err.unknown_scene",
        "unknown ray-tracing scene '{name}' (known: {known})",
        "unbekannte Raytracing-Szene '{name}' (bekannt: {known})",
    ),
    e("rt.col.quantity", "quantity", "Größe"),
    e("rt.col.formula", "formula", "Formel"),
    e("rt.col.substituted", "numbers put in", "eingesetzt"),
    e("rt.col.value", "value", "Wert"),
];
