//! The vector calculator (SYLLABUS 1.1): dot product, norm, normalisation, the enclosed angle,
//! the cross product, the parallelogram area, the projection of v along n, the reflection of v
//! at n and the test of linear independence, each stepped as on paper.
//!
//! The components are exact; dot and cross products, projections, reflections and
//! determinants stay exact. A norm is exact where it is a rational root (`|(1, 2, 2)| = 3`),
//! an angle is exact where `cos² θ` is one of 0, 1/4, 1/2, 3/4, 1 (0°, 30°, 45°, 60°, 90°, …).

use super::{
    Paper, Scalar, cross, cross_text, dot, dot_text, is_zero_vec, scalar_exact_json, scalar_json,
    scalars, scale, sub, vec_exact_json, vec_json, vec_text, vec_value,
};
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::{Trace, Value};
use serde::{Deserialize, Serialize};

/// What to compute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum VectorOp {
    /// `u·v`.
    #[default]
    Dot,
    /// `u×v` (in 2D: of the vectors with z = 0).
    Cross,
    /// The enclosed angle in degrees.
    Angle,
    /// The parallelogram area `|u×v|`.
    Area,
    /// `|u|`.
    Norm,
    /// `û = u/|u|`.
    Normalize,
    /// `(v·n̂)n̂`.
    Project,
    /// `2(v·n̂)n̂ − v`.
    Reflect,
    /// Whether u, v (and w) are linearly independent.
    Independent,
}

impl VectorOp {
    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            VectorOp::Dot => "dot",
            VectorOp::Cross => "cross",
            VectorOp::Angle => "angle",
            VectorOp::Area => "area",
            VectorOp::Norm => "norm",
            VectorOp::Normalize => "normalize",
            VectorOp::Project => "project",
            VectorOp::Reflect => "reflect",
            VectorOp::Independent => "independent",
        }
    }

    /// The vectors the operation takes, required ones first; the last of `independent` (w)
    /// is optional.
    pub fn operands(self) -> &'static [&'static str] {
        match self {
            VectorOp::Dot | VectorOp::Cross | VectorOp::Angle | VectorOp::Area => &["u", "v"],
            VectorOp::Norm | VectorOp::Normalize => &["u"],
            VectorOp::Project | VectorOp::Reflect => &["v", "n"],
            VectorOp::Independent => &["u", "v", "w"],
        }
    }
}

/// The input: the operation and its vectors (2 or 3 components each).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct VectorInput {
    /// The operation.
    pub op: VectorOp,
    /// u.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub u: Option<Vec<Rational>>,
    /// v.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v: Option<Vec<Rational>>,
    /// w (independence of three vectors).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub w: Option<Vec<Rational>>,
    /// n (projection and reflection).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n: Option<Vec<Rational>>,
}

/// Why the calculator cannot compute.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum VectorError {
    /// A vector the operation needs is missing.
    #[error("the operation {op} needs the vector {name}")]
    Missing {
        /// The operation.
        op: &'static str,
        /// The vector's name.
        name: &'static str,
    },
    /// A vector the operation does not use is given.
    #[error("the operation {op} does not use the vector {name}")]
    Unused {
        /// The operation.
        op: &'static str,
        /// The vector's name.
        name: &'static str,
    },
    /// Neither 2 nor 3 components.
    #[error("the vector {name} has {got} components; give 2 or 3")]
    Dimension {
        /// The vector's name.
        name: &'static str,
        /// Its number of components.
        got: usize,
    },
    /// Vectors of different dimensions.
    #[error("the vectors {a} and {b} have different dimensions ({da} and {db})")]
    Mismatch {
        /// The first vector.
        a: &'static str,
        /// The second vector.
        b: &'static str,
        /// Its dimension.
        da: usize,
        /// The other's.
        db: usize,
    },
    /// Normalising the zero vector.
    #[error(
        "{name} is the zero vector: it has no direction, so it cannot be normalised (|{name}| = 0)"
    )]
    ZeroNormalize {
        /// The vector's name.
        name: &'static str,
    },
    /// An angle with the zero vector.
    #[error("{name} is the zero vector: the angle with it is not defined (|{name}| = 0)")]
    ZeroAngle {
        /// The vector's name.
        name: &'static str,
    },
    /// Projection onto or reflection at the zero vector.
    #[error("n is the zero vector: there is no direction n̂ to project onto or reflect at")]
    ZeroAxis,
    /// Three vectors of the plane.
    #[error(
        "three vectors in 2D are always linearly dependent; give two 2D vectors or three 3D vectors"
    )]
    ThreeInPlane,
}

impl crate::Explain for VectorError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        match self {
            VectorError::Missing { op, name } => Message::new("vector.err.missing")
                .arg("op", *op)
                .arg("name", *name),
            VectorError::Unused { op, name } => Message::new("vector.err.unused")
                .arg("op", *op)
                .arg("name", *name),
            VectorError::Dimension { name, got } => Message::new("vector.err.dimension")
                .arg("name", *name)
                .arg("got", *got),
            VectorError::Mismatch { a, b, da, db } => Message::new("vector.err.mismatch")
                .arg("a", *a)
                .arg("b", *b)
                .arg("da", *da)
                .arg("db", *db),
            VectorError::ZeroNormalize { name } => {
                Message::new("vector.err.zero_normalize").arg("name", *name)
            }
            VectorError::ZeroAngle { name } => {
                Message::new("vector.err.zero_angle").arg("name", *name)
            }
            VectorError::ZeroAxis => Message::new("vector.err.zero_axis"),
            VectorError::ThreeInPlane => Message::new("vector.err.three_in_plane"),
        }
    }
}

/// The value computed.
#[derive(Debug, Clone, PartialEq)]
pub enum VectorValue {
    /// A number (dot product, norm, area, angle in degrees).
    Number(Scalar),
    /// A vector (cross product, û, projection, reflection).
    Vector(Vec<Scalar>),
    /// Independent or not.
    Bool(bool),
}

/// A traced computation.
#[derive(Debug, Clone, PartialEq)]
pub struct VectorResult {
    /// The trace.
    pub trace: Trace,
    /// The value asked for.
    pub value: VectorValue,
    /// `independent`: the determinant (three vectors, or two in 2D), or `None`.
    pub determinant: Option<Scalar>,
    /// `independent`, when dependent: coefficients `(a, b[, c])` with
    /// `a·u + b·v (+ c·w) = 0`, not all zero.
    pub combination: Option<Vec<Scalar>>,
}

/// Pseudocode lines.
mod line {
    pub const DOT: usize = 0;
    pub const NORM: usize = 1;
    pub const NORMALIZE: usize = 2;
    pub const ANGLE: usize = 3;
    pub const CROSS: usize = 4;
    pub const AREA: usize = 5;
    pub const PROJECT: usize = 6;
    pub const REFLECT: usize = 7;
    pub const DET: usize = 8;
    pub const COMBINATION: usize = 9;
    pub const COUNT: usize = 10;
}

fn check_dim(name: &'static str, v: &[Rational]) -> Result<Vec<Scalar>, VectorError> {
    if v.len() == 2 || v.len() == 3 {
        Ok(scalars(v))
    } else {
        Err(VectorError::Dimension { name, got: v.len() })
    }
}

/// `√(1² + 2² + 2²)`.
fn squares_text(v: &[Scalar]) -> String {
    let terms: Vec<String> = v.iter().map(|x| format!("{}²", x.par())).collect();
    format!("√({})", terms.join(" + "))
}

fn dot_formula(a: &str, b: &str, dim: usize) -> String {
    let axes = ["x", "y", "z"];
    let terms: Vec<String> = axes[..dim]
        .iter()
        .map(|x| format!("{a}_{x}·{b}_{x}"))
        .collect();
    terms.join(" + ")
}

/// The norm with its step: `|u| = √(u·u)`.
fn norm_line(p: &mut Paper, name: &str, v: &[Scalar]) -> Scalar {
    let sq = dot(v, v);
    let len = sq.sqrt();
    let subst = format!("{} = √{}", squares_text(v), sq.par());
    p.line(
        line::NORM,
        Message::new("vector.msg.norm")
            .arg("name", name)
            .arg("sub", subst.as_str())
            .arg("value", len.value()),
        &format!("|{name}|"),
        &format!("√({name}·{name})"),
        &subst,
        len.value(),
    );
    len
}

fn dot_line(p: &mut Paper, a: (&str, &[Scalar]), b: (&str, &[Scalar])) -> Scalar {
    let d = dot(a.1, b.1);
    let subst = dot_text(a.1, b.1);
    p.line(
        line::DOT,
        Message::new("vector.msg.dot")
            .arg("a", a.0)
            .arg("b", b.0)
            .arg("sub", subst.as_str())
            .arg("value", d.value()),
        &format!("{}·{}", a.0, b.0),
        &dot_formula(a.0, b.0, a.1.len()),
        &subst,
        d.value(),
    );
    d
}

/// The angle in degrees whose cosine is `c`, exact where `c²` is one of the table's values.
fn angle_degrees(dot_uv: &Scalar, sq_u: &Scalar, sq_v: &Scalar, cos: &Scalar) -> Scalar {
    if let (Some(d), Some(a), Some(b)) = (dot_uv.exact(), sq_u.exact(), sq_v.exact())
        && let Ok(ab) = a.checked_mul(b)
        && let Ok(dd) = d.checked_mul(d)
        && let Ok(c2) = dd.checked_div(&ab)
    {
        let table: [(i128, i128, i64, i64); 5] = [
            (0, 1, 90, 90),
            (1, 4, 60, 120),
            (1, 2, 45, 135),
            (3, 4, 30, 150),
            (1, 1, 0, 180),
        ];
        for (n, den, acute, obtuse) in table {
            if Rational::new(n, den).is_ok_and(|t| t == c2) {
                return Scalar::int(if d.signum() >= 0 { acute } else { obtuse });
            }
        }
    }
    Scalar::Real(cos.to_f64().clamp(-1.0, 1.0).acos().to_degrees())
}

/// Computes the operation and traces it.
pub fn vector(input: &VectorInput) -> Result<VectorResult, VectorError> {
    let op = input.op;
    let given = [
        ("u", &input.u),
        ("v", &input.v),
        ("w", &input.w),
        ("n", &input.n),
    ];
    let wanted = op.operands();
    let mut vs: Vec<(&'static str, Vec<Scalar>)> = Vec::new();
    for (name, v) in given {
        match (v, wanted.contains(&name)) {
            (Some(_), false) => {
                return Err(VectorError::Unused {
                    op: op.name(),
                    name,
                });
            }
            (Some(v), true) => vs.push((name, check_dim(name, v)?)),
            (None, true) if !(op == VectorOp::Independent && name == "w") => {
                return Err(VectorError::Missing {
                    op: op.name(),
                    name,
                });
            }
            (None, _) => {}
        }
    }
    for pair in vs.windows(2) {
        if pair[0].1.len() != pair[1].1.len() {
            return Err(VectorError::Mismatch {
                a: pair[0].0,
                b: pair[1].0,
                da: pair[0].1.len(),
                db: pair[1].1.len(),
            });
        }
    }
    let dim = vs.first().map_or(3, |(_, v)| v.len());
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut p = Paper::new("vector", "vector.title", "vector", line::COUNT, input_json);
    let mut determinant = None;
    let mut combination = None;
    let get = |i: usize| vs.get(i).map(|(_, v)| v.clone()).unwrap_or_default();
    let (a, b) = (get(0), get(1));
    let value = match op {
        VectorOp::Dot => {
            let d = dot_line(&mut p, ("u", &a), ("v", &b));
            if d.is_zero() {
                p.note(line::DOT, Message::new("vector.msg.orthogonal"));
            }
            VectorValue::Number(d)
        }
        VectorOp::Norm => VectorValue::Number(norm_line(&mut p, "u", &a)),
        VectorOp::Normalize => {
            let len = norm_line(&mut p, "u", &a);
            let inv = Scalar::ONE
                .div(&len)
                .ok_or(VectorError::ZeroNormalize { name: "u" })?;
            let hat = scale(&inv, &a);
            let subst = format!("{} / {}", vec_text(&a), len.par());
            p.line(
                line::NORMALIZE,
                Message::new("vector.msg.normalize")
                    .arg("sub", subst.as_str())
                    .arg("value", vec_value(&hat)),
                "û",
                "u / |u|",
                &subst,
                vec_value(&hat),
            );
            VectorValue::Vector(hat)
        }
        VectorOp::Angle => {
            let d = dot_line(&mut p, ("u", &a), ("v", &b));
            let lu = norm_line(&mut p, "u", &a);
            let lv = norm_line(&mut p, "v", &b);
            if lu.is_zero() {
                return Err(VectorError::ZeroAngle { name: "u" });
            }
            if lv.is_zero() {
                return Err(VectorError::ZeroAngle { name: "v" });
            }
            let cos = d
                .div(&lu.mul(&lv))
                .ok_or(VectorError::ZeroAngle { name: "u" })?;
            let subst = format!("{} / ({}·{})", d.par(), lu.par(), lv.par());
            p.line(
                line::ANGLE,
                Message::new("vector.msg.cos")
                    .arg("sub", subst.as_str())
                    .arg("value", cos.value()),
                "cos θ",
                "u·v / (|u|·|v|)",
                &subst,
                cos.value(),
            );
            let theta = angle_degrees(&d, &dot(&a, &a), &dot(&b, &b), &cos);
            let subst = format!("arccos({})", cos.text());
            p.line(
                line::ANGLE,
                Message::new("vector.msg.angle")
                    .arg("sub", subst.as_str())
                    .arg("value", theta.value()),
                "θ",
                "arccos(cos θ)  [°]",
                &subst,
                theta.value(),
            );
            VectorValue::Number(theta)
        }
        VectorOp::Cross | VectorOp::Area => {
            let (a3, b3) = if dim == 2 {
                p.note(line::CROSS, Message::new("vector.msg.cross_2d"));
                let lift = |v: &[Scalar]| vec![v[0].clone(), v[1].clone(), Scalar::ZERO];
                (lift(&a), lift(&b))
            } else {
                (a.clone(), b.clone())
            };
            let c = cross(&a3, &b3);
            let subst = cross_text(&a3, &b3);
            p.line(
                line::CROSS,
                Message::new("vector.msg.cross")
                    .arg("sub", subst.as_str())
                    .arg("value", vec_value(&c)),
                "u×v",
                "(u_y v_z − u_z v_y, u_z v_x − u_x v_z, u_x v_y − u_y v_x)",
                &subst,
                vec_value(&c),
            );
            p.note(
                line::CROSS,
                Message::new("vector.msg.cross_check")
                    .arg("cu", dot(&c, &a3).value())
                    .arg("cv", dot(&c, &b3).value()),
            );
            if op == VectorOp::Cross {
                VectorValue::Vector(c)
            } else {
                let sq = dot(&c, &c);
                let area = sq.sqrt();
                let subst = format!("{} = √{}", squares_text(&c), sq.par());
                p.line(
                    line::AREA,
                    Message::new("vector.msg.area")
                        .arg("sub", subst.as_str())
                        .arg("value", area.value()),
                    "A",
                    "|u×v|",
                    &subst,
                    area.value(),
                );
                VectorValue::Number(area)
            }
        }
        VectorOp::Project | VectorOp::Reflect => {
            let (v, n) = (a, b);
            if is_zero_vec(&n) {
                return Err(VectorError::ZeroAxis);
            }
            let vn = dot_line(&mut p, ("v", &v), ("n", &n));
            let nn = dot(&n, &n);
            let len = norm_line(&mut p, "n", &n);
            let vn_hat = vn.div(&len).ok_or(VectorError::ZeroAxis)?;
            let subst = format!("{} / {}", vn.par(), len.par());
            p.line(
                line::PROJECT,
                Message::new("vector.msg.v_n_hat")
                    .arg("sub", subst.as_str())
                    .arg("value", vn_hat.value()),
                "v·n̂",
                "v·n / |n|",
                &subst,
                vn_hat.value(),
            );
            let factor = vn.div(&nn).ok_or(VectorError::ZeroAxis)?;
            let proj = scale(&factor, &n);
            let subst = format!("{}/{}·{}", vn.par(), nn.par(), vec_text(&n));
            p.line(
                line::PROJECT,
                Message::new("vector.msg.project")
                    .arg("sub", subst.as_str())
                    .arg("value", vec_value(&proj)),
                "p",
                "(v·n̂)n̂ = (v·n)/(n·n)·n",
                &subst,
                vec_value(&proj),
            );
            if op == VectorOp::Project {
                VectorValue::Vector(proj)
            } else {
                let two_p = scale(&Scalar::int(2), &proj);
                let r = sub(&two_p, &v);
                let subst = format!("2·{} − {}", vec_text(&proj), vec_text(&v));
                p.line(
                    line::REFLECT,
                    Message::new("vector.msg.reflect")
                        .arg("sub", subst.as_str())
                        .arg("value", vec_value(&r)),
                    "r",
                    "2(v·n̂)n̂ − v",
                    &subst,
                    vec_value(&r),
                );
                p.note(
                    line::REFLECT,
                    Message::new("vector.msg.reflect_norm")
                        .arg("rr", dot(&r, &r).value())
                        .arg("vv", dot(&v, &v).value()),
                );
                VectorValue::Vector(r)
            }
        }
        VectorOp::Independent => {
            let w = vs.get(2).map(|(_, w)| w.clone());
            let (independent, comb) = match (dim, w) {
                (2, Some(_)) => return Err(VectorError::ThreeInPlane),
                (2, None) => {
                    let det = a[0].mul(&b[1]).sub(&a[1].mul(&b[0]));
                    let subst = format!(
                        "{}·{} − {}·{}",
                        a[0].par(),
                        b[1].par(),
                        a[1].par(),
                        b[0].par()
                    );
                    p.line(
                        line::DET,
                        Message::new("vector.msg.det2")
                            .arg("sub", subst.as_str())
                            .arg("value", det.value()),
                        "det(u, v)",
                        "u_x v_y − u_y v_x",
                        &subst,
                        det.value(),
                    );
                    let indep = !det.is_zero();
                    determinant = Some(det);
                    (indep, (!indep).then(|| parallel_combination(&a, &b)))
                }
                (_, None) => {
                    let c = cross(&a, &b);
                    let subst = cross_text(&a, &b);
                    p.line(
                        line::DET,
                        Message::new("vector.msg.cross_two")
                            .arg("sub", subst.as_str())
                            .arg("value", vec_value(&c)),
                        "u×v",
                        "(u_y v_z − u_z v_y, u_z v_x − u_x v_z, u_x v_y − u_y v_x)",
                        &subst,
                        vec_value(&c),
                    );
                    let indep = !is_zero_vec(&c);
                    (indep, (!indep).then(|| parallel_combination(&a, &b)))
                }
                (_, Some(w)) => {
                    let vw = cross(&b, &w);
                    let subst = cross_text(&b, &w);
                    p.line(
                        line::DET,
                        Message::new("vector.msg.cross")
                            .arg("sub", subst.as_str())
                            .arg("value", vec_value(&vw)),
                        "v×w",
                        "(v_y w_z − v_z w_y, v_z w_x − v_x w_z, v_x w_y − v_y w_x)",
                        &subst,
                        vec_value(&vw),
                    );
                    let det = dot(&a, &vw);
                    let subst = dot_text(&a, &vw);
                    p.line(
                        line::DET,
                        Message::new("vector.msg.det3")
                            .arg("sub", subst.as_str())
                            .arg("value", det.value()),
                        "det(u, v, w)",
                        "u·(v×w)",
                        &subst,
                        det.value(),
                    );
                    let indep = !det.is_zero();
                    determinant = Some(det);
                    (indep, (!indep).then(|| three_combination(&a, &b, &w)))
                }
            };
            let names = if vs.len() == 3 { "u, v, w" } else { "u, v" };
            let verdict = if independent {
                "vector.msg.independent"
            } else {
                "vector.msg.dependent"
            };
            if let Some(comb) = &comb {
                let terms: Vec<String> = comb
                    .iter()
                    .zip(["u", "v", "w"])
                    .map(|(c, n)| format!("{}·{n}", c.par()))
                    .collect();
                let text = format!("{} = 0", terms.join(" + "));
                p.line(
                    line::COMBINATION,
                    Message::new(verdict)
                        .arg("names", names)
                        .arg("combination", text.as_str()),
                    "λ",
                    if comb.len() == 3 {
                        "λ₁u + λ₂v + λ₃w = 0"
                    } else {
                        "λ₁u + λ₂v = 0"
                    },
                    &text,
                    vec_value(comb),
                );
            } else {
                p.note(
                    line::COMBINATION,
                    Message::new(verdict)
                        .arg("names", names)
                        .arg("combination", ""),
                );
            }
            combination = comb;
            VectorValue::Bool(independent)
        }
    };
    let (json, exact) = match &value {
        VectorValue::Number(s) => (scalar_json(s), scalar_exact_json(s)),
        VectorValue::Vector(v) => (vec_json(v), vec_exact_json(v)),
        VectorValue::Bool(b) => (serde_json::json!(b), serde_json::Value::Null),
    };
    let summary_value = match &value {
        VectorValue::Number(s) => s.value(),
        VectorValue::Vector(v) => vec_value(v),
        VectorValue::Bool(b) => Value::Bool(*b),
    };
    let mut trace = p.trace;
    trace.summary.push(
        Message::new("vector.sum")
            .arg("op", op.name())
            .arg("value", summary_value),
    );
    trace.result = serde_json::json!({
        "op": op.name(),
        "value": json,
        "exact": exact,
        "determinant": determinant.as_ref().map(scalar_json),
        "combination": combination.as_deref().map(vec_json),
    });
    Ok(VectorResult {
        trace,
        value,
        determinant,
        combination,
    })
}

/// Coefficients `(a, b)` with `a·u + b·v = 0` for parallel `u`, `v`.
fn parallel_combination(u: &[Scalar], v: &[Scalar]) -> Vec<Scalar> {
    if is_zero_vec(u) {
        return vec![Scalar::ONE, Scalar::ZERO];
    }
    // v = k·u with k = (v·u)/(u·u): k·u − v = 0.
    let k = dot(v, u).div(&dot(u, u)).unwrap_or(Scalar::ZERO);
    vec![k, Scalar::int(-1)]
}

/// Coefficients `(a, b, c)` with `a·u + b·v + c·w = 0` for dependent `u`, `v`, `w`.
fn three_combination(u: &[Scalar], v: &[Scalar], w: &[Scalar]) -> Vec<Scalar> {
    let c = cross(u, v);
    if is_zero_vec(&c) {
        let mut two = parallel_combination(u, v);
        two.push(Scalar::ZERO);
        return two;
    }
    // w lies in the plane of u and v: w = a·u + b·v with Cramer's rule in the cross products.
    let cc = dot(&c, &c);
    let a = dot(&cross(w, v), &c).div(&cc).unwrap_or(Scalar::ZERO);
    let b = dot(&cross(u, w), &c).div(&cc).unwrap_or(Scalar::ZERO);
    vec![a, b, Scalar::int(-1)]
}

/// The associativity pitfall of the cross product: `(u×v)×w`, `u×(v×w)` and their
/// difference, which equals `(w×u)×v`.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossPitfall {
    /// `(u×v)×w`.
    pub left: Vec<Scalar>,
    /// `u×(v×w)`.
    pub right: Vec<Scalar>,
    /// `u×(v×w) − (u×v)×w`, which equals `(w×u)×v`.
    pub difference: Vec<Scalar>,
    /// `(w×u)×v`.
    pub w_u_v: Vec<Scalar>,
}

/// The two bracketings of `u×v×w` for 3D vectors (SYLLABUS 1.1 pitfall: equal iff u ∥ w, or
/// v ⊥ u and v ⊥ w; "iff u = w" is wrong).
pub fn cross_pitfall(u: &[Rational; 3], v: &[Rational; 3], w: &[Rational; 3]) -> CrossPitfall {
    let (u, v, w) = (scalars(u), scalars(v), scalars(w));
    let left = cross(&cross(&u, &v), &w);
    let right = cross(&u, &cross(&v, &w));
    CrossPitfall {
        difference: sub(&right, &left),
        w_u_v: cross(&cross(&w, &u), &v),
        left,
        right,
    }
}

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, VectorInput)> {
    let v = |a: &[i64]| Some(a.iter().map(|&x| Rational::int(x)).collect::<Vec<_>>());
    vec![
        (
            "vector.preset.dot",
            VectorInput {
                op: VectorOp::Dot,
                u: v(&[1, 2, 3]),
                v: v(&[4, -5, 6]),
                ..VectorInput::default()
            },
        ),
        (
            "vector.preset.angle",
            VectorInput {
                op: VectorOp::Angle,
                u: v(&[1, 0, 0]),
                v: v(&[1, 1, 0]),
                ..VectorInput::default()
            },
        ),
        (
            "vector.preset.reflect",
            VectorInput {
                op: VectorOp::Reflect,
                v: v(&[1, 1, 0]),
                n: v(&[0, 2, 0]),
                ..VectorInput::default()
            },
        ),
        (
            "vector.preset.dependent",
            VectorInput {
                op: VectorOp::Independent,
                u: v(&[1, 0, 1]),
                v: v(&[0, 1, 1]),
                w: v(&[1, 1, 2]),
                ..VectorInput::default()
            },
        ),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e("vector.title", "Vector calculator", "Vektorrechner"),
    e(
        "vector.err.missing",
        "the operation {op} needs the vector {name}",
        "die Operation {op} braucht den Vektor {name}",
    ),
    e(
        "vector.err.unused",
        "the operation {op} does not use the vector {name}",
        "die Operation {op} verwendet den Vektor {name} nicht",
    ),
    e(
        "vector.err.dimension",
        "the vector {name} has {got} components; give 2 or 3",
        "der Vektor {name} hat {got} Komponenten; erlaubt sind 2 oder 3",
    ),
    e(
        "vector.err.mismatch",
        "the vectors {a} and {b} have different dimensions ({da} and {db})",
        "die Vektoren {a} und {b} haben verschiedene Dimensionen ({da} und {db})",
    ),
    e(
        "vector.err.zero_normalize",
        "{name} is the zero vector: it has no direction, so it cannot be normalised (|{name}| = 0)",
        "{name} ist der Nullvektor: er hat keine Richtung und lässt sich nicht normieren (|{name}| = 0)",
    ),
    e(
        "vector.err.zero_angle",
        "{name} is the zero vector: the angle with it is not defined (|{name}| = 0)",
        "{name} ist der Nullvektor: der Winkel mit ihm ist nicht definiert (|{name}| = 0)",
    ),
    e(
        "vector.err.zero_axis",
        "n is the zero vector: there is no direction n̂ to project onto or reflect at",
        "n ist der Nullvektor: es gibt keine Richtung n̂, auf die projiziert oder an der gespiegelt werden kann",
    ),
    e(
        "vector.err.three_in_plane",
        "three vectors in 2D are always linearly dependent; give two 2D vectors or three 3D vectors",
        "drei Vektoren in 2D sind immer linear abhängig; zwei 2D-Vektoren oder drei 3D-Vektoren angeben",
    ),
    e(
        "vector.code.0",
        "a·b ← a_x b_x + a_y b_y + a_z b_z",
        "a·b ← a_x b_x + a_y b_y + a_z b_z",
    ),
    e("vector.code.1", "|a| ← √(a·a)", "|a| ← √(a·a)"),
    e("vector.code.2", "â ← a / |a|", "â ← a / |a|"),
    e(
        "vector.code.3",
        "cos θ ← u·v / (|u|·|v|);  θ ← arccos(cos θ)",
        "cos θ ← u·v / (|u|·|v|);  θ ← arccos(cos θ)",
    ),
    e(
        "vector.code.4",
        "u×v ← (u_y v_z − u_z v_y, u_z v_x − u_x v_z, u_x v_y − u_y v_x)",
        "u×v ← (u_y v_z − u_z v_y, u_z v_x − u_x v_z, u_x v_y − u_y v_x)",
    ),
    e(
        "vector.code.5",
        "A ← |u×v|  (area of the parallelogram)",
        "A ← |u×v|  (Fläche des Parallelogramms)",
    ),
    e(
        "vector.code.6",
        "p ← (v·n̂) n̂ = (v·n)/(n·n) · n",
        "p ← (v·n̂) n̂ = (v·n)/(n·n) · n",
    ),
    e("vector.code.7", "r ← 2(v·n̂) n̂ − v", "r ← 2(v·n̂) n̂ − v"),
    e(
        "vector.code.8",
        "det(u, v, w) ← u·(v×w);  independent ⇔ det ≠ 0",
        "det(u, v, w) ← u·(v×w);  linear unabhängig ⇔ det ≠ 0",
    ),
    e(
        "vector.code.9",
        "if dependent: find λ ≠ 0 with λ₁u + λ₂v + λ₃w = 0",
        "falls abhängig: λ ≠ 0 mit λ₁u + λ₂v + λ₃w = 0 bestimmen",
    ),
    e(
        "vector.msg.dot",
        "Dot product: multiply the components pairwise and add: {a}·{b} = {sub} = {value}.",
        "Skalarprodukt: die Komponenten paarweise multiplizieren und addieren: {a}·{b} = {sub} = {value}.",
    ),
    e(
        "vector.msg.orthogonal",
        "The dot product is 0: the vectors are orthogonal.",
        "Das Skalarprodukt ist 0: die Vektoren sind orthogonal (stehen senkrecht aufeinander).",
    ),
    e(
        "vector.msg.norm",
        "Length (norm): |{name}| = {sub} = {value}.",
        "Länge (Betrag): |{name}| = {sub} = {value}.",
    ),
    e(
        "vector.msg.normalize",
        "Normalise: divide every component by the length: û = {sub} = {value} (length 1).",
        "Normieren: jede Komponente durch die Länge teilen: û = {sub} = {value} (Länge 1).",
    ),
    e(
        "vector.msg.cos",
        "Cosine of the enclosed angle: cos θ = u·v / (|u|·|v|) = {sub} = {value}.",
        "Kosinus des eingeschlossenen Winkels: cos θ = u·v / (|u|·|v|) = {sub} = {value}.",
    ),
    e(
        "vector.msg.angle",
        "The enclosed angle: θ = {sub} = {value}° (between 0° and 180°).",
        "Der eingeschlossene Winkel: θ = {sub} = {value}° (zwischen 0° und 180°).",
    ),
    e(
        "vector.msg.cross_2d",
        "2D vectors: the cross product is taken of (u_x, u_y, 0) and (v_x, v_y, 0); only its z component u_x v_y − u_y v_x can be non-zero.",
        "2D-Vektoren: das Kreuzprodukt wird von (u_x, u_y, 0) und (v_x, v_y, 0) gebildet; nur seine z-Komponente u_x v_y − u_y v_x kann ungleich 0 sein.",
    ),
    e(
        "vector.msg.cross",
        "Cross product, component by component: {sub} = {value}.",
        "Kreuzprodukt, Komponente für Komponente: {sub} = {value}.",
    ),
    e(
        "vector.msg.cross_two",
        "Two 3D vectors are independent exactly when their cross product is not the zero vector: u×v = {sub} = {value}.",
        "Zwei 3D-Vektoren sind genau dann linear unabhängig, wenn ihr Kreuzprodukt nicht der Nullvektor ist: u×v = {sub} = {value}.",
    ),
    e(
        "vector.msg.cross_check",
        "Check: u×v is perpendicular to both, (u×v)·u = {cu} and (u×v)·v = {cv}.",
        "Probe: u×v steht senkrecht auf beiden, (u×v)·u = {cu} und (u×v)·v = {cv}.",
    ),
    e(
        "vector.msg.area",
        "The parallelogram spanned by u and v has the area A = |u×v| = {sub} = {value} (the triangle half of it).",
        "Das von u und v aufgespannte Parallelogramm hat die Fläche A = |u×v| = {sub} = {value} (das Dreieck die Hälfte).",
    ),
    e(
        "vector.msg.v_n_hat",
        "The component of v along n̂: v·n̂ = v·n / |n| = {sub} = {value}.",
        "Der Anteil von v in Richtung n̂: v·n̂ = v·n / |n| = {sub} = {value}.",
    ),
    e(
        "vector.msg.project",
        "Projection of v along n: p = (v·n̂)n̂ = (v·n)/(n·n)·n = {sub} = {value} (no root needed).",
        "Projektion von v auf n: p = (v·n̂)n̂ = (v·n)/(n·n)·n = {sub} = {value} (ohne Wurzel).",
    ),
    e(
        "vector.msg.reflect",
        "Reflection of v at n: r = 2(v·n̂)n̂ − v = {sub} = {value}.",
        "Spiegelung von v an n: r = 2(v·n̂)n̂ − v = {sub} = {value}.",
    ),
    e(
        "vector.msg.reflect_norm",
        "Check: the reflection keeps the length, r·r = {rr} = v·v = {vv}.",
        "Probe: die Spiegelung erhält die Länge, r·r = {rr} = v·v = {vv}.",
    ),
    e(
        "vector.msg.det2",
        "The determinant of the two column vectors: det(u, v) = {sub} = {value}.",
        "Die Determinante der beiden Spaltenvektoren: det(u, v) = {sub} = {value}.",
    ),
    e(
        "vector.msg.det3",
        "The determinant as the triple product: det(u, v, w) = u·(v×w) = {sub} = {value}.",
        "Die Determinante als Spatprodukt: det(u, v, w) = u·(v×w) = {sub} = {value}.",
    ),
    e(
        "vector.msg.independent",
        "The determinant is not 0: {names} are linearly independent.{combination}",
        "Die Determinante ist nicht 0: {names} sind linear unabhängig.{combination}",
    ),
    e(
        "vector.msg.dependent",
        "{names} are linearly dependent: {combination}.",
        "{names} sind linear abhängig: {combination}.",
    ),
    e("vector.sum", "{op}: {value}", "{op}: {value}"),
    e("vector.preset.dot", "Dot product", "Skalarprodukt"),
    e("vector.preset.angle", "A 45° angle", "Ein Winkel von 45°"),
    e(
        "vector.preset.reflect",
        "Reflection at n",
        "Spiegelung an n",
    ),
    e(
        "vector.preset.dependent",
        "Three dependent vectors",
        "Drei linear abhängige Vektoren",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[allow(clippy::unnecessary_wraps)] // the input's fields are options
    fn v(a: &[i64]) -> Option<Vec<Rational>> {
        Some(a.iter().map(|&x| Rational::int(x)).collect())
    }

    fn run(op: VectorOp, u: &[i64], w: &[i64]) -> VectorResult {
        let mut input = VectorInput {
            op,
            ..VectorInput::default()
        };
        if matches!(op, VectorOp::Project | VectorOp::Reflect) {
            input.v = v(u);
            input.n = v(w);
        } else {
            input.u = v(u);
            if !w.is_empty() {
                input.v = v(w);
            }
        }
        vector(&input).unwrap()
    }

    #[test]
    fn by_hand() {
        let num = |r: &VectorResult| match &r.value {
            VectorValue::Number(s) => s.clone(),
            _ => Scalar::Real(f64::NAN),
        };
        assert_eq!(
            num(&run(VectorOp::Dot, &[1, 2, 3], &[4, -5, 6])),
            Scalar::int(12)
        );
        assert_eq!(num(&run(VectorOp::Norm, &[1, 2, 2], &[])), Scalar::int(3));
        assert_eq!(
            num(&run(VectorOp::Angle, &[1, 0, 0], &[1, 1, 0])),
            Scalar::int(45)
        );
        assert_eq!(
            num(&run(VectorOp::Angle, &[1, 0], &[-1, 0])),
            Scalar::int(180)
        );
        assert_eq!(num(&run(VectorOp::Area, &[3, 0], &[0, 2])), Scalar::int(6));
        let r = run(VectorOp::Reflect, &[1, 1, 0], &[0, 2, 0]);
        assert_eq!(
            r.value,
            VectorValue::Vector(scalars(&v(&[-1, 1, 0]).unwrap()))
        );
        let r = run(VectorOp::Project, &[3, 4, 0], &[1, 1, 0]);
        let half = Rational::new(7, 2).unwrap();
        assert_eq!(
            r.value,
            VectorValue::Vector(vec![
                Scalar::Exact(half.clone()),
                Scalar::Exact(half),
                Scalar::ZERO
            ])
        );
    }

    #[test]
    fn dependent_vectors_get_their_combination() {
        let r = vector(&VectorInput {
            op: VectorOp::Independent,
            u: v(&[1, 0, 1]),
            v: v(&[0, 1, 1]),
            w: v(&[1, 1, 2]),
            n: None,
        })
        .unwrap();
        assert_eq!(r.value, VectorValue::Bool(false));
        let c = r.combination.unwrap();
        assert_eq!(c, vec![Scalar::int(1), Scalar::int(1), Scalar::int(-1)]);
    }

    #[test]
    fn zero_vectors_are_refused() {
        let e = vector(&VectorInput {
            op: VectorOp::Normalize,
            u: v(&[0, 0, 0]),
            ..VectorInput::default()
        })
        .unwrap_err();
        assert_eq!(e, VectorError::ZeroNormalize { name: "u" });
    }
}
