//! Composed transformations in homogeneous coordinates (SYLLABUS 4) and the normal matrix
//! (SYLLABUS 3).
//!
//! A product is written as the course writes it, `T(2,0,0) Rz(90) S(2,2,2)`, and means
//! `M = T · Rz · S`, so `P′ = M·P = T·(Rz·(S·P))`. Read right to left, each factor acts in
//! world coordinates (S first); read left to right, each factor acts in the model's own,
//! already moved coordinates (T first). The factors: `T(x,y,z)`, `S(x,y,z)`, `Rx(deg)`,
//! `Ry(deg)`, `Rz(deg)`, and `R(ax,ay,az,deg)`, a rotation about the axis through the origin
//! (Rodrigues: `R = cos θ I + (1 − cos θ) â âᵀ + sin θ [â]×`).
//!
//! T and S are exact; cosines and sines are exact at the angles where they are rational
//! (multiples of 90°, and ±1/2 at 30°, 60°, …), decimals otherwise.
//!
//! Normals transform with `(M⁻¹)ᵀ` of the upper 3×3 block, not with M (the **pitfall**).

use super::{
    Paper, Scalar, cross, determinant, dot, exact_sqrt, identity, inverse, is_zero_vec, mat_mul,
    mat_vec, matrix_exact_json, matrix_json, matrix_table, matrix_text, scalar_json, scale,
    transpose, vec_exact_json, vec_json, vec_text, vec_value,
};
use crate::i18n::Message;
use crate::rational::Rational;
use crate::trace::Trace;
use serde::{Deserialize, Serialize};

mod messages;
pub(crate) use messages::MESSAGES;

/// A matrix as rows of scalars.
type Matrix = Vec<Vec<Scalar>>;

/// The most factors of one product.
pub const MAX_OPS: usize = 64;

/// One factor of a product.
#[derive(Debug, Clone, PartialEq)]
pub enum Op {
    /// Translation.
    T([Rational; 3]),
    /// Scaling.
    S([Rational; 3]),
    /// Rotation about the x axis, degrees.
    Rx(Rational),
    /// Rotation about the y axis, degrees.
    Ry(Rational),
    /// Rotation about the z axis, degrees.
    Rz(Rational),
    /// Rotation about an axis through the origin, degrees.
    R {
        /// The axis (need not be a unit vector, must not be 0).
        axis: [Rational; 3],
        /// The angle in degrees.
        angle: Rational,
    },
}

/// Why a product cannot be read or computed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TransformError {
    /// No factor given.
    #[error("no transformation given; write factors such as T(2,0,0) Rz(90) S(2,2,2)")]
    Empty,
    /// An unknown name.
    #[error(
        "unknown transformation '{0}'; the factors are T(x,y,z), S(x,y,z), Rx(deg), Ry(deg), Rz(deg), R(ax,ay,az,deg)"
    )]
    UnknownOp(String),
    /// Not `Name(args)`.
    #[error("cannot read '{0}': write a factor as Name(numbers), e.g. T(2,0,0) Rz(90)")]
    Malformed(String),
    /// The wrong number of arguments.
    #[error("{op} takes {want} numbers, got {got}")]
    Arguments {
        /// The factor's name.
        op: String,
        /// Expected.
        want: usize,
        /// Given.
        got: usize,
    },
    /// An argument that is not a number.
    #[error(
        "'{0}' is not a number (write an integer, a decimal such as -0.25 or a fraction such as 1/3)"
    )]
    Number(String),
    /// More than [`MAX_OPS`] factors.
    #[error("at most {MAX_OPS} factors")]
    TooMany,
    /// `R` about the zero vector.
    #[error("the rotation axis of R must not be the zero vector")]
    ZeroAxis,
    /// The point or normal has the wrong number of components.
    #[error("{what} must have {want} components, not {got}")]
    Dimension {
        /// `point` or `normal`.
        what: &'static str,
        /// Expected (`3 or 4`, `3`).
        want: &'static str,
        /// Given.
        got: usize,
    },
    /// The normal is the zero vector.
    #[error("the normal n is the zero vector")]
    ZeroNormal,
    /// A singular upper 3×3 block.
    #[error(
        "the upper 3×3 block of M is singular (det = 0, e.g. a scaling by 0): it has no inverse, so normals cannot be transformed"
    )]
    Singular,
}

impl crate::Explain for TransformError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        let m = Message::new;
        match self {
            TransformError::Empty => m("transform.err.empty"),
            TransformError::UnknownOp(t) => m("transform.err.unknown").arg("name", t.as_str()),
            TransformError::Malformed(t) => m("transform.err.malformed").arg("text", t.as_str()),
            TransformError::Arguments { op, want, got } => m("transform.err.arguments")
                .arg("op", op.as_str())
                .arg("want", *want)
                .arg("got", *got),
            TransformError::Number(t) => m("transform.err.number").arg("text", t.as_str()),
            TransformError::TooMany => m("transform.err.too_many").arg("max", MAX_OPS),
            TransformError::ZeroAxis => m("transform.err.zero_axis"),
            TransformError::Dimension { what, want, got } => m(if *what == "normal" {
                "transform.err.dimension_normal"
            } else {
                "transform.err.dimension_point"
            })
            .arg("want", *want)
            .arg("got", *got),
            TransformError::ZeroNormal => m("transform.err.zero_normal"),
            TransformError::Singular => m("transform.err.singular"),
        }
    }
}

/// Reads a product such as `T(2,0,0) Rz(90) S(2,2,2)`: factors separated by spaces, `·` or
/// `*`, names case-insensitive, numbers integers, decimals or fractions.
pub fn parse_ops(text: &str) -> Result<Vec<Op>, TransformError> {
    let mut ops = Vec::new();
    let mut rest = text.trim_start_matches(|c: char| c.is_whitespace() || c == '·' || c == '*');
    while !rest.is_empty() {
        let name_len = rest
            .find(|c: char| !c.is_ascii_alphabetic())
            .unwrap_or(rest.len());
        let name = &rest[..name_len];
        let after = rest[name_len..].trim_start();
        let shown = |s: &str| s.chars().take(40).collect::<String>();
        if name.is_empty() {
            return Err(TransformError::Malformed(shown(rest)));
        }
        let Some(args_text) = after.strip_prefix('(') else {
            return Err(if known(name) {
                TransformError::Malformed(shown(rest))
            } else {
                TransformError::UnknownOp(name.to_string())
            });
        };
        let Some(close) = args_text.find(')') else {
            return Err(TransformError::Malformed(shown(rest)));
        };
        let args: Vec<Rational> = args_text[..close]
            .split(',')
            .map(|a| {
                let a = a.trim();
                Rational::parse(a).map_err(|_| TransformError::Number(a.to_string()))
            })
            .collect::<Result<_, _>>()?;
        ops.push(make_op(name, &args)?);
        if ops.len() > MAX_OPS {
            return Err(TransformError::TooMany);
        }
        rest = args_text[close + 1..]
            .trim_start_matches(|c: char| c.is_whitespace() || c == '·' || c == '*');
    }
    if ops.is_empty() {
        return Err(TransformError::Empty);
    }
    Ok(ops)
}

fn known(name: &str) -> bool {
    matches!(
        name.to_ascii_lowercase().as_str(),
        "t" | "s" | "rx" | "ry" | "rz" | "r"
    )
}

fn make_op(name: &str, args: &[Rational]) -> Result<Op, TransformError> {
    let lower = name.to_ascii_lowercase();
    let want = match lower.as_str() {
        "t" | "s" => 3,
        "rx" | "ry" | "rz" => 1,
        "r" => 4,
        _ => return Err(TransformError::UnknownOp(name.to_string())),
    };
    if args.len() != want {
        return Err(TransformError::Arguments {
            op: name.to_string(),
            want,
            got: args.len(),
        });
    }
    let a = |i: usize| args[i].clone();
    Ok(match lower.as_str() {
        "t" => Op::T([a(0), a(1), a(2)]),
        "s" => Op::S([a(0), a(1), a(2)]),
        "rx" => Op::Rx(a(0)),
        "ry" => Op::Ry(a(0)),
        "rz" => Op::Rz(a(0)),
        _ => {
            if args[..3].iter().all(|x| x.signum() == 0) {
                return Err(TransformError::ZeroAxis);
            }
            Op::R {
                axis: [a(0), a(1), a(2)],
                angle: a(3),
            }
        }
    })
}

/// `cos` and `sin` of an angle in degrees, exact where they are rational (0, ±1/2, ±1).
pub fn cos_sin(deg: &Rational) -> (Scalar, Scalar) {
    // The angle reduced to [0°, 360°) when it is a whole number of degrees.
    let reduced = deg.is_integer().then(|| {
        let n = deg.floor();
        n.rem_euclid(360)
    });
    let half = Rational::new(1, 2).unwrap_or(Rational::ONE);
    let ex = |n: i64| Scalar::Exact(Rational::int(n));
    let h = |neg: bool| Scalar::Exact(if neg { -half.clone() } else { half.clone() });
    let rad = deg.to_f64().to_radians();
    let cos = match reduced {
        Some(0) => ex(1),
        Some(90 | 270) => ex(0),
        Some(180) => ex(-1),
        Some(60 | 300) => h(false),
        Some(120 | 240) => h(true),
        _ => Scalar::Real(rad.cos()),
    };
    let sin = match reduced {
        Some(0 | 180) => ex(0),
        Some(90) => ex(1),
        Some(270) => ex(-1),
        Some(30 | 150) => h(false),
        Some(210 | 330) => h(true),
        _ => Scalar::Real(rad.sin()),
    };
    (cos, sin)
}

fn homogeneous(a: &[Vec<Scalar>], t: &[Scalar; 3]) -> Vec<Vec<Scalar>> {
    let mut m = identity(4);
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = a[i][j].clone();
        }
        m[i][3] = t[i].clone();
    }
    m
}

impl Op {
    /// The factor as written: `Rz(90)`.
    pub fn label(&self) -> String {
        let t = |r: &Rational| Scalar::Exact(r.clone()).text();
        let list = |v: &[Rational]| v.iter().map(t).collect::<Vec<_>>().join(",");
        match self {
            Op::T(v) => format!("T({})", list(v)),
            Op::S(v) => format!("S({})", list(v)),
            Op::Rx(a) => format!("Rx({})", t(a)),
            Op::Ry(a) => format!("Ry({})", t(a)),
            Op::Rz(a) => format!("Rz({})", t(a)),
            Op::R { axis, angle } => format!("R({},{})", list(axis), t(angle)),
        }
    }

    /// The inverse factor: `T(−t)`, `S(1/s)`, the rotation through `−θ` about the same axis;
    /// `None` for a scaling by 0, which has no inverse.
    pub fn inverse(&self) -> Option<Op> {
        let neg = |v: &[Rational; 3]| v.clone().map(|x| -x);
        Some(match self {
            Op::T(v) => Op::T(neg(v)),
            Op::S(v) => {
                let [a, b, c] = v.clone().map(|x| Rational::ONE.checked_div(&x).ok());
                Op::S([a?, b?, c?])
            }
            Op::Rx(a) => Op::Rx(-a.clone()),
            Op::Ry(a) => Op::Ry(-a.clone()),
            Op::Rz(a) => Op::Rz(-a.clone()),
            Op::R { axis, angle } => Op::R {
                axis: axis.clone(),
                angle: -angle.clone(),
            },
        })
    }

    /// The factor a fraction `t` of the way from the identity (`t = 0`) to itself (`t = 1`),
    /// in floating point, for drawing it as it acts: `T(t·v)`, `S(1 + t(s − 1))`, the rotation
    /// through `t·θ`.
    pub fn matrix_at(&self, t: f64) -> glam::DMat4 {
        use glam::{DMat4, DVec3};
        let v3 = |v: &[Rational; 3]| DVec3::new(v[0].to_f64(), v[1].to_f64(), v[2].to_f64());
        let rad = |a: &Rational| t * a.to_f64().to_radians();
        match self {
            Op::T(v) => DMat4::from_translation(t * v3(v)),
            Op::S(v) => DMat4::from_scale(DVec3::ONE + t * (v3(v) - DVec3::ONE)),
            Op::Rx(a) => DMat4::from_rotation_x(rad(a)),
            Op::Ry(a) => DMat4::from_rotation_y(rad(a)),
            Op::Rz(a) => DMat4::from_rotation_z(rad(a)),
            Op::R { axis, angle } => {
                DMat4::from_axis_angle(v3(axis).normalize_or(DVec3::Z), rad(angle))
            }
        }
    }

    /// The 4×4 matrix (rows).
    pub fn matrix(&self) -> Vec<Vec<Scalar>> {
        let z = || Scalar::ZERO;
        let o = || Scalar::ONE;
        match self {
            Op::T(v) => homogeneous(
                &identity(3),
                &[0, 1, 2].map(|i| Scalar::Exact(v[i].clone())),
            ),
            Op::S(v) => {
                let mut m = identity(4);
                for (i, s) in v.iter().enumerate() {
                    m[i][i] = Scalar::Exact(s.clone());
                }
                m
            }
            Op::Rx(a) => {
                let (c, s) = cos_sin(a);
                let r = vec![
                    vec![o(), z(), z()],
                    vec![z(), c.clone(), s.neg()],
                    vec![z(), s, c],
                ];
                homogeneous(&r, &[z(), z(), z()])
            }
            Op::Ry(a) => {
                let (c, s) = cos_sin(a);
                let r = vec![
                    vec![c.clone(), z(), s.clone()],
                    vec![z(), o(), z()],
                    vec![s.neg(), z(), c],
                ];
                homogeneous(&r, &[z(), z(), z()])
            }
            Op::Rz(a) => {
                let (c, s) = cos_sin(a);
                let r = vec![
                    vec![c.clone(), s.neg(), z()],
                    vec![s, c, z()],
                    vec![z(), z(), o()],
                ];
                homogeneous(&r, &[z(), z(), z()])
            }
            Op::R { axis, angle } => homogeneous(&rodrigues(axis, angle), &[z(), z(), z()]),
        }
    }
}

/// `cos θ I + (1 − cos θ) â âᵀ + sin θ [â]×` with `â âᵀ = a aᵀ/(a·a)` (exact) and
/// `[â]× = [a]×/|a|` (exact where |a| is rational).
fn rodrigues(axis: &[Rational; 3], angle: &Rational) -> Vec<Vec<Scalar>> {
    let a: Vec<Scalar> = axis.iter().cloned().map(Scalar::Exact).collect();
    let aa = dot(&a, &a);
    let len = match aa.exact().and_then(exact_sqrt) {
        Some(r) => Scalar::Exact(r),
        None => Scalar::Real(aa.to_f64().sqrt()),
    };
    let (c, s) = cos_sin(angle);
    let one_c = Scalar::ONE.sub(&c);
    let k = [
        [Scalar::ZERO, a[2].neg(), a[1].clone()],
        [a[2].clone(), Scalar::ZERO, a[0].neg()],
        [a[1].neg(), a[0].clone(), Scalar::ZERO],
    ];
    (0..3)
        .map(|i| {
            (0..3)
                .map(|j| {
                    let diag = if i == j { c.clone() } else { Scalar::ZERO };
                    let outer = a[i].mul(&a[j]).div(&aa).unwrap_or(Scalar::ZERO).mul(&one_c);
                    let skew = s.mul(&k[i][j].div(&len).unwrap_or(Scalar::ZERO));
                    diag.add(&outer).add(&skew)
                })
                .collect()
        })
        .collect()
}

/// The numbers of Rodrigues' formula for one `R` factor, as a message.
fn rodrigues_message(axis: &[Rational; 3], angle: &Rational) -> Message {
    let a: Vec<Scalar> = axis.iter().cloned().map(Scalar::Exact).collect();
    let aa = dot(&a, &a);
    let len = aa.sqrt();
    let hat = scale(&Scalar::ONE.div(&len).unwrap_or(Scalar::ZERO), &a);
    let (c, s) = cos_sin(angle);
    Message::new("transform.msg.rodrigues")
        .arg("axis", vec_value(&a))
        .arg("len", len.value())
        .arg("hat", vec_value(&hat))
        .arg("angle", Scalar::Exact(angle.clone()).value())
        .arg("cos", c.value())
        .arg("sin", s.value())
}

/// The product of the factors in the written order.
pub fn compose(ops: &[Op]) -> Vec<Vec<Scalar>> {
    ops.iter()
        .fold(identity(4), |m, op| mat_mul(&m, &op.matrix()))
}

/// A product applied to a point (`w = 1`) or a vector (`w = 0`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TransformInput {
    /// The product as written, e.g. `T(2,0,0) Rz(90) S(2,2,2)`.
    pub ops: String,
    /// The point `x, y, z[, w]` (w defaults to 1).
    pub point: Vec<Rational>,
}

impl Default for TransformInput {
    fn default() -> Self {
        Self {
            ops: "T(2,0,0) Rz(90) S(2,2,2)".into(),
            point: vec![Rational::ONE, Rational::ZERO, Rational::ZERO, Rational::ONE],
        }
    }
}

/// A traced product.
#[derive(Debug, Clone, PartialEq)]
pub struct Transform {
    /// The trace.
    pub trace: Trace,
    /// The factors.
    pub ops: Vec<Op>,
    /// `M_k = F_1 · … · F_k` for each k (left to right).
    pub partial: Vec<Vec<Vec<Scalar>>>,
    /// `M = F_1 · … · F_n` (rows).
    pub matrix: Vec<Vec<Scalar>>,
    /// The point after each factor, right to left: `F_n·P`, `F_{n−1}·F_n·P`, …
    pub points: Vec<Vec<Scalar>>,
    /// `P′ = M·P` (homogeneous).
    pub point: Vec<Scalar>,
    /// `M⁻¹ = F_n⁻¹ · … · F_1⁻¹`, or `None` when a factor scales by 0.
    pub inverse: Option<Vec<Vec<Scalar>>>,
    /// `P′` taken back by the inverse factors, right to left of `M⁻¹`: `F_1⁻¹·P′`,
    /// `F_2⁻¹·F_1⁻¹·P′`, …, ending at P (empty without an inverse).
    pub inverse_points: Vec<Vec<Scalar>>,
}

mod line {
    pub const READING: usize = 0;
    pub const FACTOR: usize = 1;
    pub const POINT: usize = 2;
    pub const RESULT: usize = 3;
    pub const INVERSE: usize = 4;
    pub const COUNT: usize = 5;
}

/// What a step of a composed transformation's trace shows, and how many factors it has applied
/// so far (a panel draws the model at that stage).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reading {
    /// Left to right: the model's frame after `F_1 · … · F_k`.
    Model(usize),
    /// Right to left: the model after the last `k` factors, in world coordinates.
    World(usize),
    /// Undoing the factors: the image after `F_k⁻¹ · … · F_1⁻¹`, on its way back to the model.
    Inverse(usize),
}

impl Transform {
    /// The reading of every step of the trace, in order.
    pub fn readings(&self) -> Vec<Reading> {
        let mut out = Vec::with_capacity(self.trace.steps.len());
        let (mut model, mut world, mut back) = (0, 0, 0);
        for step in &self.trace.steps {
            let has = |prefix: &str| step.tables.iter().any(|t| t.id.starts_with(prefix));
            out.push(match step.line {
                Some(line::FACTOR) => {
                    model += usize::from(has("product_"));
                    Reading::Model(model)
                }
                Some(line::POINT) => {
                    world += usize::from(step.row.is_some());
                    Reading::World(world)
                }
                Some(line::INVERSE) => {
                    back += usize::from(has("inverse_product_"));
                    Reading::Inverse(back)
                }
                Some(line::RESULT) => Reading::World(self.ops.len()),
                _ => Reading::Model(0),
            });
        }
        out
    }
}

/// The steps of the inverse: the factors undone one by one, the first factor first (it acted
/// last on P), each inverse multiplied from the left, so `M⁻¹ = F_n⁻¹ · … · F_1⁻¹`; then the
/// check `M·M⁻¹ = I`. `None` when a factor scales by 0.
fn inverse_steps(
    p: &mut Paper,
    ops: &[Op],
    matrix: &[Vec<Scalar>],
    image: &[Scalar],
) -> Option<(Matrix, Vec<Vec<Scalar>>)> {
    let mut m_inv = identity(4);
    let mut labels: Vec<String> = Vec::new();
    let mut back = Vec::with_capacity(ops.len());
    let mut q = image.to_vec();
    for (k, op) in ops.iter().enumerate() {
        let Some(inv) = op.inverse() else {
            p.note(
                line::INVERSE,
                Message::new("transform.msg.no_inverse").arg("op", op.label()),
            );
            return None;
        };
        let f = inv.matrix();
        m_inv = mat_mul(&f, &m_inv);
        let before = q.clone();
        q = mat_vec(&f, &q);
        labels.insert(0, format!("{}⁻¹", op.label()));
        let s = p.note(
            line::INVERSE,
            Message::new("transform.msg.inverse_factor")
                .arg("k", k + 1)
                .arg("op", op.label())
                .arg("inverse", inv.label())
                .arg("factor", matrix_text(&f))
                .arg("product", labels.join(" · "))
                .arg("value", matrix_text(&m_inv))
                .arg("before", vec_value(&before))
                .arg("point", vec_value(&q)),
        );
        let step = &mut p.trace.steps[s];
        step.tables.push(matrix_table(
            &format!("inverse_factor_{}", k + 1),
            &format!("{}⁻¹ = {}", op.label(), inv.label()),
            &f,
        ));
        step.tables.push(matrix_table(
            &format!("inverse_product_{}", k + 1),
            &labels.join("·"),
            &m_inv,
        ));
        back.push(q.clone());
    }
    let check = mat_mul(matrix, &m_inv);
    let is_identity = check.iter().enumerate().all(|(i, row)| {
        row.iter().enumerate().all(|(j, x)| {
            let want = if i == j { 1.0 } else { 0.0 };
            (x.to_f64() - want).abs() < 1e-9
        })
    });
    let s = p.note(
        line::INVERSE,
        Message::new(if is_identity {
            "transform.msg.inverse_check"
        } else {
            "transform.msg.inverse_check_failed"
        })
        .arg("inverse", matrix_text(&m_inv))
        .arg("image", vec_value(image))
        .arg("value", vec_value(&q)),
    );
    p.trace.steps[s]
        .tables
        .push(matrix_table("inverse_check", "M·M⁻¹", &check));
    Some((m_inv, back))
}

/// The factor matrices and the running product, one step each (left to right).
fn matrix_steps(p: &mut Paper, ops: &[Op]) -> (Vec<Vec<Vec<Scalar>>>, Vec<Vec<Scalar>>) {
    let labels: Vec<String> = ops.iter().map(Op::label).collect();
    p.note(
        line::READING,
        Message::new("transform.msg.reading")
            .arg("product", labels.join(" · "))
            .arg("first_world", labels.last().cloned().unwrap_or_default())
            .arg("first_model", labels.first().cloned().unwrap_or_default()),
    );
    let mut m = identity(4);
    let mut partial = Vec::with_capacity(ops.len());
    for (k, op) in ops.iter().enumerate() {
        let f = op.matrix();
        m = mat_mul(&m, &f);
        let s = p.note(
            line::FACTOR,
            Message::new(if k == 0 {
                "transform.msg.first_factor"
            } else {
                "transform.msg.factor"
            })
            .arg("k", k + 1)
            .arg("op", labels[k].as_str())
            .arg("product", labels[..=k].join(" · "))
            .arg("factor", matrix_text(&f))
            .arg("value", matrix_text(&m)),
        );
        if let Op::R { axis, angle } = op {
            p.note(line::FACTOR, rodrigues_message(axis, angle));
        }
        let step = &mut p.trace.steps[s];
        step.tables
            .push(matrix_table(&format!("factor_{}", k + 1), &labels[k], &f));
        step.tables.push(matrix_table(
            &format!("product_{}", k + 1),
            &labels[..=k].join("·"),
            &m,
        ));
        step.data.insert("matrix".into(), matrix_json(&m));
        partial.push(m.clone());
    }
    (partial, m)
}

/// Computes `P′ = M·P` and traces both readings of the product.
pub fn transform(input: &TransformInput) -> Result<Transform, TransformError> {
    let ops = parse_ops(&input.ops)?;
    let mut point: Vec<Scalar> = match input.point.len() {
        3 | 4 => input.point.iter().cloned().map(Scalar::Exact).collect(),
        got => {
            return Err(TransformError::Dimension {
                what: "point",
                want: "3 or 4",
                got,
            });
        }
    };
    if point.len() == 3 {
        point.push(Scalar::ONE);
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut p = Paper::new(
        "transform",
        "transform.title",
        "transform",
        line::COUNT,
        input_json,
    );
    let (partial, matrix) = matrix_steps(&mut p, &ops);
    let w = point[3].clone();
    if w.is_zero() {
        p.note(line::POINT, Message::new("transform.msg.vector"));
    }
    // Right to left: the point after each factor, in world coordinates.
    let mut points = Vec::with_capacity(ops.len());
    let mut q = point.clone();
    let mut applied: Vec<String> = Vec::new();
    for (k, op) in ops.iter().enumerate().rev() {
        let before = q.clone();
        q = mat_vec(&op.matrix(), &q);
        applied.insert(0, op.label());
        let quantity = format!("P{}", superscript(ops.len() - k));
        let subst = format!("{}·{}", op.label(), vec_text(&before));
        p.line(
            line::POINT,
            Message::new("transform.msg.point")
                .arg("op", op.label())
                .arg("before", vec_value(&before))
                .arg("value", vec_value(&q))
                .arg("applied", applied.join("·")),
            &quantity,
            &format!("{}·P", applied.join("·")),
            &subst,
            vec_value(&q),
        );
        points.push(q.clone());
    }
    let direct = mat_vec(&matrix, &point);
    p.line(
        line::RESULT,
        Message::new("transform.msg.result")
            .arg("point", vec_value(&point))
            .arg("value", vec_value(&direct)),
        "P′",
        "M·P",
        &format!("M·{}", vec_text(&point)),
        vec_value(&direct),
    );
    let cartesian = (!w.is_zero() && w != Scalar::ONE)
        .then(|| {
            let w2 = direct[3].clone();
            direct[..3]
                .iter()
                .map(|x| x.div(&w2))
                .collect::<Option<Vec<_>>>()
        })
        .flatten();
    if let Some(c) = &cartesian {
        p.note(
            line::RESULT,
            Message::new("transform.msg.divide")
                .arg("w", direct[3].value())
                .arg("value", vec_value(c)),
        );
    }
    let (inverse, inverse_points) = match inverse_steps(&mut p, &ops, &matrix, &direct) {
        Some((m, back)) => (Some(m), back),
        None => (None, Vec::new()),
    };
    let mut trace = p.trace;
    trace
        .tables
        .push(matrix_table("matrix", "transform.table.matrix", &matrix));
    if let Some(m) = &inverse {
        trace
            .tables
            .push(matrix_table("inverse", "transform.table.inverse", m));
    }
    trace.summary.push(
        Message::new("transform.sum")
            .arg("matrix", matrix_text(&matrix))
            .arg("value", vec_value(&direct)),
    );
    trace.result = serde_json::json!({
        "matrix": matrix_json(&matrix),
        "matrix_exact": matrix_exact_json(&matrix),
        "point": vec_json(&direct),
        "point_exact": vec_exact_json(&direct),
        "cartesian": cartesian.as_deref().map(vec_json),
        "factors": ops.iter().map(Op::label).collect::<Vec<_>>(),
        "inverse": inverse.as_deref().map(matrix_json),
        "inverse_exact": inverse.as_deref().map(matrix_exact_json),
    });
    Ok(Transform {
        trace,
        ops,
        partial,
        matrix,
        points,
        point: direct,
        inverse,
        inverse_points,
    })
}

fn superscript(n: usize) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    n.to_string()
        .chars()
        .map(|c| c.to_digit(10).map_or(c, |d| DIGITS[d as usize]))
        .collect()
}

/// A product applied to a normal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NormalInput {
    /// The product as written.
    pub ops: String,
    /// The normal n.
    pub normal: Vec<Rational>,
}

impl Default for NormalInput {
    fn default() -> Self {
        Self {
            ops: "S(2,1,1)".into(),
            normal: vec![Rational::ONE, Rational::ONE, Rational::ZERO],
        }
    }
}

/// A traced normal transformation.
#[derive(Debug, Clone, PartialEq)]
pub struct NormalTransform {
    /// The trace.
    pub trace: Trace,
    /// M (4×4).
    pub matrix: Vec<Vec<Scalar>>,
    /// `(A⁻¹)ᵀ` of the upper 3×3 block A of M.
    pub normal_matrix: Vec<Vec<Scalar>>,
    /// `n′ = (A⁻¹)ᵀ n`.
    pub normal: Vec<Scalar>,
    /// `n′/|n′|`.
    pub unit_normal: Vec<Scalar>,
    /// The pitfall `A n`.
    pub wrong: Vec<Scalar>,
}

mod nline {
    pub const BLOCK: usize = 2;
    pub const NORMAL_MATRIX: usize = 2;
    pub const NORMAL: usize = 3;
    pub const UNIT: usize = 4;
    pub const PITFALL: usize = 5;
    pub const COUNT: usize = 6;
}

/// Transforms a normal with `(A⁻¹)ᵀ` and traces the wrong `A n` beside it.
pub fn normal_transform(input: &NormalInput) -> Result<NormalTransform, TransformError> {
    let ops = parse_ops(&input.ops)?;
    if input.normal.len() != 3 {
        return Err(TransformError::Dimension {
            what: "normal",
            want: "3",
            got: input.normal.len(),
        });
    }
    let n: Vec<Scalar> = input.normal.iter().cloned().map(Scalar::Exact).collect();
    if is_zero_vec(&n) {
        return Err(TransformError::ZeroNormal);
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut p = Paper::new(
        "normal_transform",
        "normal.title",
        "normal",
        nline::COUNT,
        input_json,
    );
    let (_, matrix) = matrix_steps(&mut p, &ops);
    let a: Vec<Vec<Scalar>> = matrix[..3].iter().map(|r| r[..3].to_vec()).collect();
    let det = determinant(&a);
    let s = p.line(
        nline::BLOCK,
        Message::new("normal.msg.block").arg("value", det.value()),
        "det A",
        "A = upper 3×3 block of M",
        &matrix_text(&a),
        det.value(),
    );
    p.trace.steps[s]
        .tables
        .push(matrix_table("a", "normal.table.a", &a));
    let inv = inverse(&a).ok_or(TransformError::Singular)?;
    if det.is_zero() {
        return Err(TransformError::Singular);
    }
    let nm = transpose(&inv);
    let s = p.note(
        nline::NORMAL_MATRIX,
        Message::new("normal.msg.normal_matrix")
            .arg("inverse", matrix_text(&inv))
            .arg("value", matrix_text(&nm)),
    );
    p.trace.steps[s]
        .tables
        .push(matrix_table("a_inverse", "normal.table.a_inverse", &inv));
    let nm_table = matrix_table("normal_matrix", "normal.table.normal_matrix", &nm);
    p.trace.steps[s].tables.push(nm_table.clone());
    let n2 = mat_vec(&nm, &n);
    let subst = format!("(A⁻¹)ᵀ·{}", vec_text(&n));
    p.line(
        nline::NORMAL,
        Message::new("normal.msg.normal")
            .arg("n", vec_value(&n))
            .arg("value", vec_value(&n2)),
        "n′",
        "(A⁻¹)ᵀ n",
        &subst,
        vec_value(&n2),
    );
    let len = dot(&n2, &n2).sqrt();
    let unit = scale(&Scalar::ONE.div(&len).ok_or(TransformError::Singular)?, &n2);
    let subst = format!("{} / {}", vec_text(&n2), len.par());
    p.line(
        nline::UNIT,
        Message::new("normal.msg.unit")
            .arg("len", len.value())
            .arg("value", vec_value(&unit)),
        "n̂′",
        "n′ / |n′|",
        &subst,
        vec_value(&unit),
    );
    let wrong = mat_vec(&a, &n);
    let subst = format!("A·{}", vec_text(&n));
    // A tangent t ⊥ n: the transformed tangent A t must stay perpendicular to the normal.
    let k = (0..3)
        .min_by(|&x, &y| n[x].to_f64().abs().total_cmp(&n[y].to_f64().abs()))
        .unwrap_or(0);
    let mut e_k = vec![Scalar::ZERO, Scalar::ZERO, Scalar::ZERO];
    e_k[k] = Scalar::ONE;
    let t = cross(&e_k, &n);
    let at = mat_vec(&a, &t);
    let parallel = is_zero_vec(&cross(&wrong, &n2));
    p.line(
        nline::PITFALL,
        Message::new(if parallel {
            "normal.msg.pitfall_same"
        } else {
            "normal.msg.pitfall"
        })
        .arg("value", vec_value(&wrong))
        .arg("t", vec_value(&t))
        .arg("at", vec_value(&at))
        .arg("right", dot(&n2, &at).value())
        .arg("wrong_dot", dot(&wrong, &at).value()),
        "M n",
        "A n  (wrong)",
        &subst,
        vec_value(&wrong),
    );
    let mut trace = p.trace;
    trace.tables.push(nm_table);
    trace.summary.push(
        Message::new("normal.sum")
            .arg("value", vec_value(&n2))
            .arg("unit", vec_value(&unit)),
    );
    trace.result = serde_json::json!({
        "normal": vec_json(&n2),
        "normal_exact": vec_exact_json(&n2),
        "unit_normal": vec_json(&unit),
        "length": scalar_json(&len),
        "normal_matrix": matrix_json(&nm),
        "matrix": matrix_json(&matrix),
        "wrong": vec_json(&wrong),
    });
    Ok(NormalTransform {
        trace,
        matrix,
        normal_matrix: nm,
        normal: n2,
        unit_normal: unit,
        wrong,
    })
}

/// Named example products: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, TransformInput)> {
    let p = |a: [i64; 4]| a.map(Rational::int).to_vec();
    vec![
        ("transform.preset.course", TransformInput::default()),
        (
            "transform.preset.order",
            TransformInput {
                ops: "S(2,2,2) Rz(90) T(2,0,0)".into(),
                point: p([1, 0, 0, 1]),
            },
        ),
        (
            "transform.preset.vector",
            TransformInput {
                ops: "T(2,0,0) Rz(90) S(2,2,2)".into(),
                point: p([1, 0, 0, 0]),
            },
        ),
        (
            "transform.preset.axis",
            TransformInput {
                ops: "R(1,1,1,120)".into(),
                point: p([1, 0, 0, 1]),
            },
        ),
    ]
}

/// Named example normals: `(message key, input)`.
pub fn normal_presets() -> Vec<(&'static str, NormalInput)> {
    let n = |a: [i64; 3]| a.map(Rational::int).to_vec();
    vec![
        ("normal.preset.stretch", NormalInput::default()),
        (
            "normal.preset.rotation",
            NormalInput {
                ops: "T(1,2,3) Rz(90)".into(),
                normal: n([1, 0, 0]),
            },
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> Rational {
        Rational::int(n)
    }

    #[test]
    fn the_course_example_by_hand() {
        // T(2,0,0)·Rz(90)·S(2,2,2)·(1,0,0,1): S gives (2,0,0,1), Rz(90) (0,2,0,1), T (2,2,0,1).
        let t = transform(&TransformInput::default()).unwrap();
        let s = Scalar::int;
        assert_eq!(t.point, vec![s(2), s(2), s(0), s(1)]);
        assert_eq!(
            t.points,
            vec![
                vec![s(2), s(0), s(0), s(1)],
                vec![s(0), s(2), s(0), s(1)],
                vec![s(2), s(2), s(0), s(1)]
            ]
        );
        assert_eq!(
            t.matrix,
            vec![
                vec![s(0), s(-2), s(0), s(2)],
                vec![s(2), s(0), s(0), s(0)],
                vec![s(0), s(0), s(2), s(0)],
                vec![s(0), s(0), s(0), s(1)]
            ]
        );
    }

    #[test]
    fn rodrigues_about_z_is_rz() {
        let r = Op::R {
            axis: [q(0), q(0), q(3)],
            angle: q(90),
        };
        assert_eq!(r.matrix(), Op::Rz(q(90)).matrix());
    }

    #[test]
    fn parsing_refuses_what_it_cannot_read() {
        assert_eq!(
            parse_ops("Q(1)"),
            Err(TransformError::UnknownOp("Q".into()))
        );
        assert!(matches!(
            parse_ops("T(1,2"),
            Err(TransformError::Malformed(_))
        ));
        assert!(matches!(
            parse_ops("T(1,2)"),
            Err(TransformError::Arguments {
                want: 3,
                got: 2,
                ..
            })
        ));
        assert_eq!(parse_ops("  "), Err(TransformError::Empty));
        assert_eq!(parse_ops("rz(x)"), Err(TransformError::Number("x".into())));
        assert_eq!(
            parse_ops("T(1,2,3)·rz(90)*S(1,1,1)").map(|v| v.len()),
            Ok(3)
        );
    }

    #[test]
    fn normals_use_the_inverse_transpose() {
        // S(2,1,1), n = (1,1,0): A⁻¹ = diag(1/2, 1, 1), n′ = (1/2, 1, 0); A n = (2, 1, 0).
        let r = normal_transform(&NormalInput::default()).unwrap();
        let half = Scalar::Exact(Rational::new(1, 2).unwrap());
        assert_eq!(r.normal, vec![half, Scalar::int(1), Scalar::ZERO]);
        assert_eq!(r.wrong, vec![Scalar::int(2), Scalar::int(1), Scalar::ZERO]);
    }
}
