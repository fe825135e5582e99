//! Intersections of the ray `R(α) = V + α r` (α > 0) with the course's surfaces (SYLLABUS 8):
//! an implicit surface `F: R³ → R` is met where `F(V + α r) = 0`, for a sphere
//! `|x − C|² − R² = 0` the quadratic `a α² + b α + c = 0` with `a = r·r`, `b = 2 r·(V − C)`,
//! `c = |V − C|² − R²` (both roots), for a plane `n·(x − P) = 0` the one root
//! `α = n·(P − V) / (n·r)`, for a general quadric its quadratic; a triangle is met where its
//! plane is and the barycentric coordinates of the point are ≥ 0, a polygon where its plane is
//! and the point lies in the polygon (the course's test, [`super::polygon`]).
//!
//! Exact as far as the numbers allow: a root of a discriminant that is no square makes the
//! roots decimals.

use super::polygon::{self, PointInPolygon, PolygonInput, newell};
use super::{RayError, three, vcross, vdot, vsub, vzero};
use crate::foundations::{Paper, Scalar, dot_text, vec_json, vec_text, vec_value};
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::{Trace, Value};
use serde::{Deserialize, Serialize};

/// The surface a ray is intersected with.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Surface {
    /// `|x − C|² − R² = 0`.
    Sphere {
        /// The centre C.
        center: Vec<Rational>,
        /// The radius R > 0.
        radius: Rational,
    },
    /// `n·(x − P) = 0`.
    Plane {
        /// A point P.
        point: Vec<Rational>,
        /// The normal n.
        normal: Vec<Rational>,
    },
    /// A triangle ABC.
    Triangle {
        /// A, B, C.
        vertices: Vec<Vec<Rational>>,
    },
    /// A planar polygon.
    Polygon {
        /// Its vertices.
        vertices: Vec<Vec<Rational>>,
    },
    /// `F = A x² + B y² + C z² + D xy + E yz + F xz + G x + H y + I z + J = 0`.
    Quadric {
        /// The ten coefficients A … J.
        coefficients: Vec<Rational>,
    },
}

/// The input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IntersectInput {
    /// V.
    pub origin: Vec<Rational>,
    /// r.
    pub direction: Vec<Rational>,
    /// The surface.
    pub surface: Surface,
}

impl Default for IntersectInput {
    fn default() -> Self {
        let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
        Self {
            origin: v([0, 0, 0]),
            direction: v([0, 0, -1]),
            surface: Surface::Sphere {
                center: v([0, 0, -5]),
                radius: Rational::int(3),
            },
        }
    }
}

/// The presets: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, IntersectInput)> {
    let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
    vec![
        ("isect.preset.sphere", IntersectInput::default()),
        (
            "isect.preset.inside",
            IntersectInput {
                origin: v([0, 0, -5]),
                ..IntersectInput::default()
            },
        ),
        (
            "isect.preset.plane",
            IntersectInput {
                origin: v([0, 1, 0]),
                direction: v([1, -1, 0]),
                surface: Surface::Plane {
                    point: v([0, 0, 0]),
                    normal: v([0, 1, 0]),
                },
            },
        ),
        (
            "isect.preset.triangle",
            IntersectInput {
                origin: v([1, 1, 5]),
                direction: v([0, 0, -1]),
                surface: Surface::Triangle {
                    vertices: vec![v([0, 0, 0]), v([4, 0, 0]), v([0, 4, 0])],
                },
            },
        ),
    ]
}

/// The result.
#[derive(Debug, Clone, PartialEq)]
pub struct Intersection {
    /// The trace.
    pub trace: Trace,
    /// Every α where the line meets the surface, ascending.
    pub alphas: Vec<Scalar>,
    /// The nearest α > 0.
    pub hit: Option<Scalar>,
    /// `R(hit)`.
    pub point: Option<Vec<Scalar>>,
    /// The surface normal at the hit (the gradient of F, or the plane's n), not normalised.
    pub normal: Option<Vec<Scalar>>,
    /// For a triangle: the barycentric coordinates `(λ_A, λ_B, λ_C)` of the plane hit.
    pub barycentric: Option<[Rational; 3]>,
    /// For a polygon: the point in polygon test of the plane hit.
    pub polygon: Option<Box<PointInPolygon>>,
    /// The line lies in the plane (every α meets it).
    pub contained: bool,
}

mod line {
    pub const SETUP: usize = 0;
    pub const QUADRATIC: usize = 1;
    pub const DISC: usize = 2;
    pub const ROOTS: usize = 3;
    pub const PLANE: usize = 4;
    pub const INSIDE: usize = 5;
    pub const HIT: usize = 6;
    pub const COUNT: usize = 7;
}

fn ex(r: &Rational) -> Scalar {
    Scalar::Exact(r.clone())
}

fn sv(a: &[Rational; 3]) -> Vec<Scalar> {
    a.iter().map(ex).collect()
}

/// The roots of `a α² + b α + c = 0`, ascending, stepped; `a = 0` leaves the linear case.
fn quadratic(p: &mut Paper, a: &Rational, b: &Rational, c: &Rational) -> Vec<Scalar> {
    let (a, b, c) = (ex(a), ex(b), ex(c));
    if a.is_zero() {
        if b.is_zero() {
            p.note(line::ROOTS, Message::new("isect.msg.no_equation"));
            return Vec::new();
        }
        let alpha = c.neg().div(&b).unwrap_or(Scalar::ZERO);
        let sub = format!("−{}/{}", c.par(), b.par());
        p.line(
            line::ROOTS,
            Message::new("isect.msg.linear").arg("alpha", alpha.value()),
            "α",
            "−c/b",
            &sub,
            alpha.value(),
        );
        return vec![alpha];
    }
    let four = Scalar::int(4);
    let disc = b.mul(&b).sub(&four.mul(&a).mul(&c));
    let sub = format!("{}² − 4·{}·{}", b.par(), a.par(), c.par());
    p.line(
        line::DISC,
        Message::new("isect.msg.disc").arg("disc", disc.value()),
        "Δ",
        "b² − 4ac",
        &sub,
        disc.value(),
    );
    if disc.to_f64() < 0.0 && !disc.is_zero() {
        p.note(line::ROOTS, Message::new("isect.msg.no_roots"));
        return Vec::new();
    }
    let root = disc.sqrt();
    let two_a = Scalar::int(2).mul(&a);
    let mut roots: Vec<Scalar> = [root.neg(), root.clone()]
        .iter()
        .filter_map(|s| b.neg().add(s).div(&two_a))
        .collect();
    roots.sort_by(|x, y| x.to_f64().total_cmp(&y.to_f64()));
    if disc.is_zero() {
        roots.truncate(1);
    }
    for (i, (alpha, sign)) in roots.iter().zip(["−", "+"]).enumerate() {
        let sign = if disc.is_zero() { "±" } else { sign };
        let sub = format!("(−{} {sign} √{})/(2·{})", b.par(), disc.par(), a.par());
        let name = if roots.len() == 1 {
            "α".to_string()
        } else {
            format!("α{}", i + 1)
        };
        p.line(
            line::ROOTS,
            Message::new("isect.msg.root")
                .arg("name", name.as_str())
                .arg("sub", sub.as_str())
                .arg("alpha", alpha.value()),
            &name,
            &format!("(−b {sign} √Δ)/(2a)"),
            &sub,
            alpha.value(),
        );
    }
    roots
}

/// `V + α r`.
fn point_at(v: &[Rational; 3], r: &[Rational; 3], alpha: &Scalar) -> Vec<Scalar> {
    (0..3)
        .map(|k| ex(&v[k]).add(&alpha.mul(&ex(&r[k]))))
        .collect()
}

/// The plane hit `α = n·(P − V)/(n·r)`; `None` (and a note) when the ray is parallel.
fn plane_hit(
    p: &mut Paper,
    v: &[Rational; 3],
    r: &[Rational; 3],
    point: &[Rational; 3],
    n: &[Rational; 3],
    contained: &mut bool,
) -> Option<Rational> {
    let nr = vdot(n, r);
    let sub_nr = dot_text(&sv(n), &sv(r));
    p.line(
        line::PLANE,
        Message::new("isect.msg.n_dot_r").arg("value", Value::exact(nr.clone())),
        "n·r",
        "n·r",
        &sub_nr,
        Value::exact(nr.clone()),
    );
    let pv = vsub(point, v);
    let npv = vdot(n, &pv);
    let sub = dot_text(&sv(n), &sv(&pv));
    p.line(
        line::PLANE,
        Message::new("isect.msg.n_dot_pv").arg("value", Value::exact(npv.clone())),
        "n·(P − V)",
        "n·(P − V)",
        &sub,
        Value::exact(npv.clone()),
    );
    if nr.signum() == 0 {
        *contained = npv.signum() == 0;
        p.note(
            line::PLANE,
            Message::new(if *contained {
                "isect.msg.in_plane"
            } else {
                "isect.msg.parallel"
            }),
        );
        return None;
    }
    let alpha = super::div(&npv, &nr);
    let sub = format!("{}/{}", super::par(&npv), super::par(&nr));
    p.line(
        line::PLANE,
        Message::new("isect.msg.plane_alpha").arg("alpha", Value::exact(alpha.clone())),
        "α",
        "n·(P − V)/(n·r)",
        &sub,
        Value::exact(alpha.clone()),
    );
    Some(alpha)
}

/// The normal of the surface at a point of it.
type NormalAt = Box<dyn Fn(&[Scalar]) -> Vec<Scalar>>;

/// Intersects the ray with the surface, stepped.
#[allow(clippy::too_many_lines)] // one case per surface, each as on paper
pub fn intersect(input: &IntersectInput) -> Result<Intersection, RayError> {
    let v = three("V", &input.origin)?;
    let r = three("r", &input.direction)?;
    if vzero(&r) {
        return Err(RayError::ZeroDirection);
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut p = Paper::new("intersect", "isect.title", "isect", line::COUNT, input_json);
    let mut barycentric = None;
    let mut polygon_result = None;
    let mut contained = false;
    let normal_at: NormalAt;
    let alphas: Vec<Scalar> = match &input.surface {
        Surface::Sphere { center, radius } => {
            let c = three("C", center)?;
            if radius.signum() <= 0 {
                return Err(RayError::Radius);
            }
            let vc = vsub(&v, &c);
            p.line(
                line::SETUP,
                Message::new("isect.msg.v_minus_c").arg("value", vec_value(&sv(&vc))),
                "V − C",
                "V − C",
                &format!("{} − {}", vec_text(&sv(&v)), vec_text(&sv(&c))),
                vec_value(&sv(&vc)),
            );
            let a = vdot(&r, &r);
            let b = super::mul(&Rational::int(2), &vdot(&r, &vc));
            let cc = super::sub(&vdot(&vc, &vc), &super::mul(radius, radius));
            p.line(
                line::QUADRATIC,
                Message::new("isect.msg.a").arg("value", Value::exact(a.clone())),
                "a",
                "r·r",
                &dot_text(&sv(&r), &sv(&r)),
                Value::exact(a.clone()),
            );
            p.line(
                line::QUADRATIC,
                Message::new("isect.msg.b").arg("value", Value::exact(b.clone())),
                "b",
                "2 r·(V − C)",
                &format!("2·({})", dot_text(&sv(&r), &sv(&vc))),
                Value::exact(b.clone()),
            );
            p.line(
                line::QUADRATIC,
                Message::new("isect.msg.c").arg("value", Value::exact(cc.clone())),
                "c",
                "(V − C)·(V − C) − R²",
                &format!("{} − {}²", dot_text(&sv(&vc), &sv(&vc)), super::par(radius)),
                Value::exact(cc.clone()),
            );
            let roots = quadratic(&mut p, &a, &b, &cc);
            let (c2, rad) = (sv(&c), ex(radius));
            normal_at = Box::new(move |x: &[Scalar]| {
                x.iter()
                    .zip(&c2)
                    .map(|(xi, ci)| xi.sub(ci).div(&rad).unwrap_or(Scalar::ZERO))
                    .collect()
            });
            roots
        }
        Surface::Plane { point, normal } => {
            let pt = three("P", point)?;
            let n = three("n", normal)?;
            if vzero(&n) {
                return Err(RayError::ZeroNormal);
            }
            let nn = sv(&n);
            normal_at = Box::new(move |_| nn.clone());
            plane_hit(&mut p, &v, &r, &pt, &n, &mut contained)
                .map(|a| vec![ex(&a)])
                .unwrap_or_default()
        }
        Surface::Triangle { vertices } => {
            if vertices.len() != 3 {
                return Err(RayError::Dimension {
                    name: "triangle",
                    got: vertices.len(),
                });
            }
            let a = three("A", &vertices[0])?;
            let b = three("B", &vertices[1])?;
            let c = three("C", &vertices[2])?;
            let (e1, e2) = (vsub(&b, &a), vsub(&c, &a));
            let n = vcross(&e1, &e2);
            p.line(
                line::SETUP,
                Message::new("isect.msg.tri_normal").arg("value", vec_value(&sv(&n))),
                "n",
                "(B − A) × (C − A)",
                &format!("{} × {}", vec_text(&sv(&e1)), vec_text(&sv(&e2))),
                vec_value(&sv(&n)),
            );
            if vzero(&n) {
                return Err(RayError::ZeroArea);
            }
            let nn = sv(&n);
            normal_at = Box::new(move |_| nn.clone());
            match plane_hit(&mut p, &v, &r, &a, &n, &mut contained) {
                None => Vec::new(),
                Some(alpha) => {
                    let q = super::vaxpy(&v, &alpha, &r);
                    p.line(
                        line::INSIDE,
                        Message::new("isect.msg.point").arg("value", vec_value(&sv(&q))),
                        "Q",
                        "V + α r",
                        &format!(
                            "{} + {}·{}",
                            vec_text(&sv(&v)),
                            super::par(&alpha),
                            vec_text(&sv(&r))
                        ),
                        vec_value(&sv(&q)),
                    );
                    let qa = vsub(&q, &a);
                    let n2 = vdot(&n, &n);
                    let beta = super::div(&vdot(&vcross(&qa, &e2), &n), &n2);
                    let gamma = super::div(&vdot(&vcross(&e1, &qa), &n), &n2);
                    let lam_a = super::sub(&super::sub(&Rational::ONE, &beta), &gamma);
                    for (name, formula, val) in [
                        ("λ_B", "((Q − A) × (C − A))·n / (n·n)", &beta),
                        ("λ_C", "((B − A) × (Q − A))·n / (n·n)", &gamma),
                        ("λ_A", "1 − λ_B − λ_C", &lam_a),
                    ] {
                        p.line(
                            line::INSIDE,
                            Message::new("isect.msg.bary")
                                .arg("name", name)
                                .arg("value", Value::exact(val.clone())),
                            name,
                            formula,
                            "",
                            Value::exact(val.clone()),
                        );
                    }
                    let inside = [&lam_a, &beta, &gamma].iter().all(|l| l.signum() >= 0);
                    p.note(
                        line::INSIDE,
                        Message::new(if inside {
                            "isect.msg.tri_inside"
                        } else {
                            "isect.msg.tri_outside"
                        }),
                    );
                    barycentric = Some([lam_a, beta, gamma]);
                    if inside { vec![ex(&alpha)] } else { Vec::new() }
                }
            }
        }
        Surface::Polygon { vertices } => {
            if vertices.len() < 3 {
                return Err(RayError::TooFewVertices(vertices.len()));
            }
            let pts: Vec<[Rational; 3]> = vertices
                .iter()
                .map(|q| three("P_i", q))
                .collect::<Result<_, _>>()?;
            let n = newell(&pts);
            if vzero(&n) {
                return Err(RayError::ZeroArea);
            }
            p.line(
                line::SETUP,
                Message::new("isect.msg.poly_normal").arg("value", vec_value(&sv(&n))),
                "n",
                "Σ P_i × P_i+1",
                "",
                vec_value(&sv(&n)),
            );
            let nn = sv(&n);
            normal_at = Box::new(move |_| nn.clone());
            match plane_hit(&mut p, &v, &r, &pts[0], &n, &mut contained) {
                None => Vec::new(),
                Some(alpha) => {
                    let q = super::vaxpy(&v, &alpha, &r);
                    let pip = polygon::point_in_polygon(&PolygonInput {
                        polygon: vertices.clone(),
                        point: q.to_vec(),
                    })?;
                    p.note(
                        line::INSIDE,
                        Message::new(if pip.inside {
                            "isect.msg.poly_inside"
                        } else {
                            "isect.msg.poly_outside"
                        })
                        .arg("point", vec_value(&sv(&q)))
                        .arg("count", pip.crossings),
                    );
                    let mut t = pip.trace.table.clone();
                    t.id = "point_in_polygon".into();
                    for row in &mut t.rows {
                        row.step = None;
                    }
                    p.trace.tables.push(t);
                    let inside = pip.inside;
                    polygon_result = Some(Box::new(pip));
                    if inside { vec![ex(&alpha)] } else { Vec::new() }
                }
            }
        }
        Surface::Quadric { coefficients } => {
            if coefficients.len() != 10 {
                return Err(RayError::Dimension {
                    name: "F (10 coefficients)",
                    got: coefficients.len(),
                });
            }
            if coefficients.iter().all(|c| c.signum() == 0) {
                return Err(RayError::ZeroQuadric);
            }
            let k = coefficients;
            let (m, ad) = (super::mul, super::add);
            let two = Rational::int(2);
            let a = [
                m(&k[0], &m(&r[0], &r[0])),
                m(&k[1], &m(&r[1], &r[1])),
                m(&k[2], &m(&r[2], &r[2])),
                m(&k[3], &m(&r[0], &r[1])),
                m(&k[4], &m(&r[1], &r[2])),
                m(&k[5], &m(&r[0], &r[2])),
            ]
            .iter()
            .fold(Rational::ZERO, |s, t| ad(&s, t));
            let b = [
                m(&two, &m(&k[0], &m(&v[0], &r[0]))),
                m(&two, &m(&k[1], &m(&v[1], &r[1]))),
                m(&two, &m(&k[2], &m(&v[2], &r[2]))),
                m(&k[3], &ad(&m(&v[0], &r[1]), &m(&v[1], &r[0]))),
                m(&k[4], &ad(&m(&v[1], &r[2]), &m(&v[2], &r[1]))),
                m(&k[5], &ad(&m(&v[0], &r[2]), &m(&v[2], &r[0]))),
                m(&k[6], &r[0]),
                m(&k[7], &r[1]),
                m(&k[8], &r[2]),
            ]
            .iter()
            .fold(Rational::ZERO, |s, t| ad(&s, t));
            let c = quadric_value(k, &v);
            p.line(
                line::QUADRATIC,
                Message::new("isect.msg.quadric"),
                "a, b, c",
                "F(V + α r) = a α² + b α + c",
                "",
                Value::List(vec![
                    Value::exact(a.clone()),
                    Value::exact(b.clone()),
                    Value::exact(c.clone()),
                ]),
            );
            let kk: Vec<Scalar> = k.iter().map(ex).collect();
            normal_at = Box::new(move |x: &[Scalar]| quadric_gradient(&kk, x));
            quadratic(&mut p, &a, &b, &c)
        }
    };
    let hit = alphas
        .iter()
        .find(|a| a.to_f64() > 0.0 && !a.is_zero())
        .cloned();
    let point = hit.as_ref().map(|a| point_at(&v, &r, a));
    let normal = point.as_ref().map(|q| normal_at(q));
    match (&hit, &point) {
        (Some(a), Some(q)) => {
            let sub = format!("{} + {}·{}", vec_text(&sv(&v)), a.par(), vec_text(&sv(&r)));
            p.line(
                line::HIT,
                Message::new("isect.msg.hit")
                    .arg("alpha", a.value())
                    .arg("point", vec_value(q)),
                "R(α)",
                "V + α r",
                &sub,
                vec_value(q),
            );
        }
        _ => {
            p.note(
                line::HIT,
                Message::new(if alphas.is_empty() {
                    "isect.msg.miss"
                } else {
                    "isect.msg.behind"
                }),
            );
        }
    }
    let mut trace = p.trace;
    trace.summary.push(match &hit {
        Some(a) => Message::new("isect.msg.summary_hit").arg("alpha", a.value()),
        None => Message::new("isect.msg.summary_miss"),
    });
    trace.result = serde_json::json!({
        "alphas": alphas.iter().map(|a| a.value().as_f64()).collect::<Vec<_>>(),
        "alphas_exact": alphas.iter().map(|a| a.exact().map(ToString::to_string)).collect::<Vec<_>>(),
        "hit": hit.as_ref().map(|a| a.value().as_f64()),
        "point": point.as_ref().map(|q| vec_json(q)),
        "normal": normal.as_ref().map(|n| vec_json(n)),
        "contained": contained,
    });
    Ok(Intersection {
        trace,
        alphas,
        hit,
        point,
        normal,
        barycentric,
        polygon: polygon_result,
        contained,
    })
}

/// `F(x)` of the quadric with coefficients A … J.
pub fn quadric_value(k: &[Rational], x: &[Rational; 3]) -> Rational {
    let (m, ad) = (super::mul, super::add);
    [
        m(&k[0], &m(&x[0], &x[0])),
        m(&k[1], &m(&x[1], &x[1])),
        m(&k[2], &m(&x[2], &x[2])),
        m(&k[3], &m(&x[0], &x[1])),
        m(&k[4], &m(&x[1], &x[2])),
        m(&k[5], &m(&x[0], &x[2])),
        m(&k[6], &x[0]),
        m(&k[7], &x[1]),
        m(&k[8], &x[2]),
        k[9].clone(),
    ]
    .iter()
    .fold(Rational::ZERO, |s, t| ad(&s, t))
}

/// `∇F` of the quadric at x.
fn quadric_gradient(k: &[Scalar], x: &[Scalar]) -> Vec<Scalar> {
    let two = Scalar::int(2);
    let gx = two
        .mul(&k[0])
        .mul(&x[0])
        .add(&k[3].mul(&x[1]))
        .add(&k[5].mul(&x[2]))
        .add(&k[6]);
    let gy = two
        .mul(&k[1])
        .mul(&x[1])
        .add(&k[3].mul(&x[0]))
        .add(&k[4].mul(&x[2]))
        .add(&k[7]);
    let gz = two
        .mul(&k[2])
        .mul(&x[2])
        .add(&k[4].mul(&x[1]))
        .add(&k[5].mul(&x[0]))
        .add(&k[8]);
    vec![gx, gy, gz]
}

/// The texts of the intersections.
pub(crate) const MESSAGES: &[Entry] = &[
    e("isect.title", "Ray intersection", "Schnitt mit dem Strahl"),
    e("isect.preset.sphere", "Ray and sphere", "Strahl und Kugel"),
    e(
        "isect.preset.inside",
        "Origin inside the sphere",
        "Ursprung in der Kugel",
    ),
    e("isect.preset.plane", "Ray and plane", "Strahl und Ebene"),
    e(
        "isect.preset.triangle",
        "Ray and triangle",
        "Strahl und Dreieck",
    ),
    e(
        "isect.code.0",
        "set up F(V + α r) = 0",
        "F(V + α r) = 0 aufstellen",
    ),
    e("isect.code.1", "a α² + b α + c = 0", "a α² + b α + c = 0"),
    e("isect.code.2", "Δ = b² − 4ac", "Δ = b² − 4ac"),
    e("isect.code.3", "α = (−b ∓ √Δ)/(2a)", "α = (−b ∓ √Δ)/(2a)"),
    e(
        "isect.code.4",
        "plane: α = n·(P − V)/(n·r)",
        "Ebene: α = n·(P − V)/(n·r)",
    ),
    e(
        "isect.code.5",
        "is the plane hit inside the triangle / polygon?",
        "liegt der Schnittpunkt mit der Ebene im Dreieck / Polygon?",
    ),
    e(
        "isect.code.6",
        "hit: the nearest α > 0, R(α) = V + α r",
        "Treffer: das kleinste α > 0, R(α) = V + α r",
    ),
    e("isect.msg.v_minus_c", "V − C = {value}", "V − C = {value}"),
    e("isect.msg.a", "a = r·r = {value}", "a = r·r = {value}"),
    e(
        "isect.msg.b",
        "b = 2 r·(V − C) = {value}",
        "b = 2 r·(V − C) = {value}",
    ),
    e(
        "isect.msg.c",
        "c = |V − C|² − R² = {value}",
        "c = |V − C|² − R² = {value}",
    ),
    e(
        "isect.msg.disc",
        "Δ = b² − 4ac = {disc}",
        "Δ = b² − 4ac = {disc}",
    ),
    e(
        "isect.msg.no_roots",
        "Δ < 0: the line misses the surface.",
        "Δ < 0: die Gerade verfehlt die Fläche.",
    ),
    e(
        "isect.msg.no_equation",
        "a = b = 0: no α solves the equation (or every α does).",
        "a = b = 0: kein α löst die Gleichung (oder jedes).",
    ),
    e(
        "isect.msg.linear",
        "a = 0: α = −c/b = {alpha}",
        "a = 0: α = −c/b = {alpha}",
    ),
    e(
        "isect.msg.root",
        "{name} = {sub} = {alpha}",
        "{name} = {sub} = {alpha}",
    ),
    e("isect.msg.n_dot_r", "n·r = {value}", "n·r = {value}"),
    e(
        "isect.msg.n_dot_pv",
        "n·(P − V) = {value}",
        "n·(P − V) = {value}",
    ),
    e(
        "isect.msg.parallel",
        "n·r = 0: the ray runs parallel to the plane and misses it.",
        "n·r = 0: der Strahl verläuft parallel zur Ebene und verfehlt sie.",
    ),
    e(
        "isect.msg.in_plane",
        "n·r = 0 and n·(P − V) = 0: the ray lies in the plane.",
        "n·r = 0 und n·(P − V) = 0: der Strahl liegt in der Ebene.",
    ),
    e(
        "isect.msg.plane_alpha",
        "α = n·(P − V)/(n·r) = {alpha}",
        "α = n·(P − V)/(n·r) = {alpha}",
    ),
    e(
        "isect.msg.tri_normal",
        "n = (B − A) × (C − A) = {value}",
        "n = (B − A) × (C − A) = {value}",
    ),
    e(
        "isect.msg.poly_normal",
        "n = Σ P_i × P_i+1 = {value}",
        "n = Σ P_i × P_i+1 = {value}",
    ),
    e(
        "isect.msg.point",
        "Q = V + α r = {value}",
        "Q = V + α r = {value}",
    ),
    e("isect.msg.bary", "{name} = {value}", "{name} = {value}"),
    e(
        "isect.msg.tri_inside",
        "All barycentric coordinates are ≥ 0: Q lies in the triangle.",
        "Alle baryzentrischen Koordinaten sind ≥ 0: Q liegt im Dreieck.",
    ),
    e(
        "isect.msg.tri_outside",
        "A barycentric coordinate is < 0: Q lies outside the triangle.",
        "Eine baryzentrische Koordinate ist < 0: Q liegt außerhalb des Dreiecks.",
    ),
    e(
        "isect.msg.poly_inside",
        "Q = {point}: {count} crossings, Q lies in the polygon.",
        "Q = {point}: {count} Schnitte, Q liegt im Polygon.",
    ),
    e(
        "isect.msg.poly_outside",
        "Q = {point}: {count} crossings, Q lies outside the polygon.",
        "Q = {point}: {count} Schnitte, Q liegt außerhalb des Polygons.",
    ),
    e(
        "isect.msg.quadric",
        "Substitute x = V + α r into F: the coefficients a, b, c.",
        "x = V + α r in F einsetzen: die Koeffizienten a, b, c.",
    ),
    e(
        "isect.msg.hit",
        "The nearest α > 0 is {alpha}: R(α) = {point}.",
        "Das kleinste α > 0 ist {alpha}: R(α) = {point}.",
    ),
    e(
        "isect.msg.miss",
        "The ray misses the surface.",
        "Der Strahl verfehlt die Fläche.",
    ),
    e(
        "isect.msg.behind",
        "Every α ≤ 0: the surface lies behind the origin; no hit.",
        "Alle α ≤ 0: die Fläche liegt hinter dem Ursprung; kein Treffer.",
    ),
    e(
        "isect.msg.summary_hit",
        "Hit at α = {alpha}.",
        "Treffer bei α = {alpha}.",
    ),
    e("isect.msg.summary_miss", "No hit.", "Kein Treffer."),
];
