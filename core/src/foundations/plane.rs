//! A plane in its three forms (SYLLABUS 1.1) and the conversions between them: parametric
//! `x = p + λ1 r1 + λ2 r2`, normal form `n·(x − p) = 0` with `n = r1 × r2`, and Hesse normal
//! form `x·n̂ = d` with `d = p·n̂`.
//!
//! The normal, the normal form's right-hand side `n·p`, a point and two directions are exact;
//! `n̂` and `d` are exact where `|n|` is a rational root.

use super::{
    Paper, Scalar, cross, cross_text, dot, dot_text, is_zero_vec, scalar_exact_json, scalar_json,
    scalars, scale, vec_exact_json, vec_json, vec_text, vec_value,
};
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::Trace;
use serde::{Deserialize, Serialize};

/// The plane as given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "form", rename_all = "snake_case")]
pub enum PlaneInput {
    /// `x = p + λ1 r1 + λ2 r2`.
    Parametric {
        /// The point p.
        point: Vec<Rational>,
        /// The first direction.
        r1: Vec<Rational>,
        /// The second direction.
        r2: Vec<Rational>,
    },
    /// `n·(x − p) = 0`.
    PointNormal {
        /// The point p.
        point: Vec<Rational>,
        /// The normal n.
        normal: Vec<Rational>,
    },
    /// `n·x = d` (for a unit n the Hesse normal form).
    NormalDistance {
        /// The normal n.
        normal: Vec<Rational>,
        /// The right-hand side.
        d: Rational,
    },
}

impl Default for PlaneInput {
    fn default() -> Self {
        let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
        PlaneInput::Parametric {
            point: v([1, 0, 0]),
            r1: v([0, 1, 0]),
            r2: v([0, 0, 1]),
        }
    }
}

/// Why the plane cannot be converted.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PlaneError {
    /// Not a 3D vector.
    #[error("{name} must have 3 components, not {got}")]
    Dimension {
        /// The vector's name.
        name: &'static str,
        /// Its number of components.
        got: usize,
    },
    /// Parallel directions span no plane.
    #[error("r1 and r2 are parallel (r1 × r2 = 0): they do not span a plane")]
    Parallel,
    /// The zero normal.
    #[error("the normal n is the zero vector: it defines no plane")]
    ZeroNormal,
}

impl crate::Explain for PlaneError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        match self {
            PlaneError::Dimension { name, got } => Message::new("plane.err.dimension")
                .arg("name", *name)
                .arg("got", *got),
            PlaneError::Parallel => Message::new("plane.err.parallel"),
            PlaneError::ZeroNormal => Message::new("plane.err.zero_normal"),
        }
    }
}

/// A converted plane: every form.
#[derive(Debug, Clone, PartialEq)]
pub struct Plane {
    /// The trace.
    pub trace: Trace,
    /// The normal n (`r1 × r2`, or as given).
    pub normal: Vec<Scalar>,
    /// `n̂ = n/|n|`.
    pub unit_normal: Vec<Scalar>,
    /// The normal form's right-hand side `n·p` (`n·x = n·p`).
    pub n_dot_p: Scalar,
    /// Hesse: `d = p·n̂` (`x·n̂ = d`).
    pub d: Scalar,
    /// A point of the plane.
    pub point: Vec<Scalar>,
    /// Two directions spanning it.
    pub directions: [Vec<Scalar>; 2],
}

mod line {
    pub const NORMAL: usize = 0;
    pub const NORMAL_FORM: usize = 1;
    pub const UNIT: usize = 2;
    pub const HESSE: usize = 3;
    pub const POINT: usize = 4;
    pub const DIRECTIONS: usize = 5;
    pub const COUNT: usize = 6;
}

fn three(name: &'static str, v: &[Rational]) -> Result<Vec<Scalar>, PlaneError> {
    if v.len() == 3 {
        Ok(scalars(v))
    } else {
        Err(PlaneError::Dimension { name, got: v.len() })
    }
}

/// Two directions perpendicular to `n ≠ 0`: `r1 = e_k × n` for the axis `e_k` of the smallest
/// component of n, `r2 = n × r1`.
fn directions_of(n: &[Scalar]) -> (usize, Vec<Scalar>, Vec<Scalar>) {
    let k = (0..3)
        .min_by(|&a, &b| n[a].to_f64().abs().total_cmp(&n[b].to_f64().abs()))
        .unwrap_or(0);
    let mut e_k = vec![Scalar::ZERO, Scalar::ZERO, Scalar::ZERO];
    e_k[k] = Scalar::ONE;
    let r1 = cross(&e_k, n);
    let r2 = cross(n, &r1);
    (k, r1, r2)
}

/// Converts the plane into all three forms and traces every step.
pub fn plane(input: &PlaneInput) -> Result<Plane, PlaneError> {
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut p = Paper::new("plane", "plane.title", "plane", line::COUNT, input_json);
    let (point, n, n_dot_p, dirs) = match input {
        PlaneInput::Parametric { point, r1, r2 } => {
            let (pt, r1, r2) = (three("p", point)?, three("r1", r1)?, three("r2", r2)?);
            let n = cross(&r1, &r2);
            let subst = cross_text(&r1, &r2);
            p.line(
                line::NORMAL,
                Message::new("plane.msg.normal")
                    .arg("sub", subst.as_str())
                    .arg("value", vec_value(&n)),
                "n",
                "r1 × r2",
                &subst,
                vec_value(&n),
            );
            if is_zero_vec(&n) {
                return Err(PlaneError::Parallel);
            }
            let np = dot(&n, &pt);
            let subst = dot_text(&n, &pt);
            p.line(
                line::NORMAL_FORM,
                Message::new("plane.msg.normal_form")
                    .arg("n", vec_value(&n))
                    .arg("p", vec_value(&pt))
                    .arg("sub", subst.as_str())
                    .arg("value", np.value()),
                "n·p",
                "n·(x − p) = 0 ⇔ n·x = n·p",
                &subst,
                np.value(),
            );
            (pt, n, np, [r1, r2])
        }
        PlaneInput::PointNormal { point, normal } => {
            let (pt, n) = (three("p", point)?, three("n", normal)?);
            if is_zero_vec(&n) {
                return Err(PlaneError::ZeroNormal);
            }
            let np = dot(&n, &pt);
            let subst = dot_text(&n, &pt);
            p.line(
                line::NORMAL_FORM,
                Message::new("plane.msg.normal_form")
                    .arg("n", vec_value(&n))
                    .arg("p", vec_value(&pt))
                    .arg("sub", subst.as_str())
                    .arg("value", np.value()),
                "n·p",
                "n·(x − p) = 0 ⇔ n·x = n·p",
                &subst,
                np.value(),
            );
            let dirs = directions_line(&mut p, &n);
            (pt, n, np, dirs)
        }
        PlaneInput::NormalDistance { normal, d } => {
            let n = three("n", normal)?;
            if is_zero_vec(&n) {
                return Err(PlaneError::ZeroNormal);
            }
            let rhs = Scalar::Exact(d.clone());
            let nn = dot(&n, &n);
            let factor = rhs.div(&nn).ok_or(PlaneError::ZeroNormal)?;
            let pt = scale(&factor, &n);
            let subst = format!("{}/{}·{}", rhs.par(), nn.par(), vec_text(&n));
            p.line(
                line::POINT,
                Message::new("plane.msg.foot")
                    .arg("d", rhs.value())
                    .arg("sub", subst.as_str())
                    .arg("value", vec_value(&pt)),
                "p",
                "d/(n·n) · n",
                &subst,
                vec_value(&pt),
            );
            let dirs = directions_line(&mut p, &n);
            (pt, n, rhs, dirs)
        }
    };
    let sq = dot(&n, &n);
    let len = sq.sqrt();
    let subst = format!("√{}", sq.par());
    p.line(
        line::UNIT,
        Message::new("plane.msg.length")
            .arg("sub", subst.as_str())
            .arg("value", len.value()),
        "|n|",
        "√(n·n)",
        &subst,
        len.value(),
    );
    let inv = Scalar::ONE.div(&len).ok_or(PlaneError::ZeroNormal)?;
    let unit = scale(&inv, &n);
    let subst = format!("{} / {}", vec_text(&n), len.par());
    p.line(
        line::UNIT,
        Message::new("plane.msg.unit")
            .arg("sub", subst.as_str())
            .arg("value", vec_value(&unit)),
        "n̂",
        "n / |n|",
        &subst,
        vec_value(&unit),
    );
    let d = n_dot_p.div(&len).ok_or(PlaneError::ZeroNormal)?;
    let subst = format!("{} / {}", n_dot_p.par(), len.par());
    p.line(
        line::HESSE,
        Message::new("plane.msg.hesse")
            .arg("sub", subst.as_str())
            .arg("value", d.value())
            .arg("n_hat", vec_value(&unit)),
        "d",
        "p·n̂ = n·p / |n|",
        &subst,
        d.value(),
    );
    if d.to_f64() < 0.0 && !d.is_zero() {
        p.note(
            line::HESSE,
            Message::new("plane.msg.negative_d").arg("distance", d.neg().value()),
        );
    }
    p.note(
        line::DIRECTIONS,
        Message::new("plane.msg.parametric")
            .arg("p", vec_value(&point))
            .arg("r1", vec_value(&dirs[0]))
            .arg("r2", vec_value(&dirs[1])),
    );
    let mut trace = p.trace;
    trace.summary.push(
        Message::new("plane.sum")
            .arg("n", vec_value(&n))
            .arg("np", n_dot_p.value())
            .arg("n_hat", vec_value(&unit))
            .arg("d", d.value()),
    );
    trace.result = serde_json::json!({
        "normal": vec_json(&n),
        "normal_exact": vec_exact_json(&n),
        "unit_normal": vec_json(&unit),
        "d": scalar_json(&d),
        "d_exact": scalar_exact_json(&d),
        "n_dot_p": scalar_json(&n_dot_p),
        "parametric": {
            "point": vec_json(&point),
            "r1": vec_json(&dirs[0]),
            "r2": vec_json(&dirs[1]),
        },
    });
    Ok(Plane {
        trace,
        normal: n,
        unit_normal: unit,
        n_dot_p,
        d,
        point,
        directions: dirs,
    })
}

fn directions_line(p: &mut Paper, n: &[Scalar]) -> [Vec<Scalar>; 2] {
    let (k, r1, r2) = directions_of(n);
    let axis = ["e_x", "e_y", "e_z"][k];
    let mut e_k = vec![Scalar::ZERO, Scalar::ZERO, Scalar::ZERO];
    e_k[k] = Scalar::ONE;
    let subst = cross_text(&e_k, n);
    p.line(
        line::DIRECTIONS,
        Message::new("plane.msg.r1")
            .arg("axis", axis)
            .arg("sub", subst.as_str())
            .arg("value", vec_value(&r1)),
        "r1",
        &format!("{axis} × n"),
        &subst,
        vec_value(&r1),
    );
    let subst = cross_text(n, &r1);
    p.line(
        line::DIRECTIONS,
        Message::new("plane.msg.r2")
            .arg("sub", subst.as_str())
            .arg("value", vec_value(&r2)),
        "r2",
        "n × r1",
        &subst,
        vec_value(&r2),
    );
    [r1, r2]
}

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, PlaneInput)> {
    let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
    vec![
        (
            "plane.preset.parametric",
            PlaneInput::Parametric {
                point: v([1, 2, 3]),
                r1: v([1, 0, 2]),
                r2: v([0, 1, 2]),
            },
        ),
        (
            "plane.preset.point_normal",
            PlaneInput::PointNormal {
                point: v([1, 1, 1]),
                normal: v([1, 2, 2]),
            },
        ),
        (
            "plane.preset.hesse",
            PlaneInput::NormalDistance {
                normal: v([0, 0, 2]),
                d: Rational::int(6),
            },
        ),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e("plane.title", "Plane forms", "Ebenendarstellungen"),
    e(
        "plane.err.dimension",
        "{name} must have 3 components, not {got}",
        "{name} muss 3 Komponenten haben, nicht {got}",
    ),
    e(
        "plane.err.parallel",
        "r1 and r2 are parallel (r1 × r2 = 0): they do not span a plane",
        "r1 und r2 sind parallel (r1 × r2 = 0): sie spannen keine Ebene auf",
    ),
    e(
        "plane.err.zero_normal",
        "the normal n is the zero vector: it defines no plane",
        "der Normalenvektor n ist der Nullvektor: er legt keine Ebene fest",
    ),
    e("plane.code.0", "n ← r1 × r2", "n ← r1 × r2"),
    e(
        "plane.code.1",
        "normal form: n·(x − p) = 0, i.e. n·x = n·p",
        "Normalenform: n·(x − p) = 0, also n·x = n·p",
    ),
    e("plane.code.2", "n̂ ← n / |n|", "n̂ ← n / |n|"),
    e(
        "plane.code.3",
        "Hesse normal form: x·n̂ = d with d ← p·n̂",
        "Hessesche Normalform: x·n̂ = d mit d ← p·n̂",
    ),
    e(
        "plane.code.4",
        "a point: p ← d/(n·n) · n (the foot of the perpendicular from the origin)",
        "ein Punkt: p ← d/(n·n) · n (Lotfußpunkt des Ursprungs)",
    ),
    e(
        "plane.code.5",
        "directions: r1 ← e_k × n, r2 ← n × r1; x = p + λ1 r1 + λ2 r2",
        "Richtungen: r1 ← e_k × n, r2 ← n × r1; x = p + λ1 r1 + λ2 r2",
    ),
    e(
        "plane.msg.normal",
        "The normal is perpendicular to both directions: n = r1 × r2 = {sub} = {value}.",
        "Der Normalenvektor steht senkrecht auf beiden Richtungen: n = r1 × r2 = {sub} = {value}.",
    ),
    e(
        "plane.msg.normal_form",
        "Normal form n·(x − p) = 0 with n = {n}, p = {p}: n·x = n·p = {sub} = {value}.",
        "Normalenform n·(x − p) = 0 mit n = {n}, p = {p}: n·x = n·p = {sub} = {value}.",
    ),
    e(
        "plane.msg.foot",
        "The plane n·x = {d}: the point p = d/(n·n)·n = {sub} = {value} lies on it (the foot of the perpendicular from the origin).",
        "Die Ebene n·x = {d}: der Punkt p = d/(n·n)·n = {sub} = {value} liegt auf ihr (Lotfußpunkt des Ursprungs).",
    ),
    e(
        "plane.msg.length",
        "The length of the normal: |n| = {sub} = {value}.",
        "Die Länge des Normalenvektors: |n| = {sub} = {value}.",
    ),
    e(
        "plane.msg.unit",
        "The unit normal: n̂ = n/|n| = {sub} = {value}.",
        "Der Normaleneinheitsvektor: n̂ = n/|n| = {sub} = {value}.",
    ),
    e(
        "plane.msg.hesse",
        "Hesse normal form x·n̂ = d with n̂ = {n_hat}: d = p·n̂ = {sub} = {value}.",
        "Hessesche Normalform x·n̂ = d mit n̂ = {n_hat}: d = p·n̂ = {sub} = {value}.",
    ),
    e(
        "plane.msg.negative_d",
        "d < 0: the origin lies on the side n̂ points to; with −n̂ the form reads x·(−n̂) = {distance}, the distance of the plane from the origin.",
        "d < 0: der Ursprung liegt auf der Seite, in die n̂ zeigt; mit −n̂ lautet die Form x·(−n̂) = {distance}, der Abstand der Ebene vom Ursprung.",
    ),
    e(
        "plane.msg.r1",
        "A first direction in the plane, perpendicular to n: r1 = {axis} × n = {sub} = {value}.",
        "Eine erste Richtung in der Ebene, senkrecht zu n: r1 = {axis} × n = {sub} = {value}.",
    ),
    e(
        "plane.msg.r2",
        "A second direction, perpendicular to n and r1: r2 = n × r1 = {sub} = {value}.",
        "Eine zweite Richtung, senkrecht zu n und r1: r2 = n × r1 = {sub} = {value}.",
    ),
    e(
        "plane.msg.parametric",
        "Parametric form: x = {p} + λ1·{r1} + λ2·{r2}.",
        "Parameterform: x = {p} + λ1·{r1} + λ2·{r2}.",
    ),
    e(
        "plane.sum",
        "n = {n}; normal form n·x = {np}; Hesse normal form x·{n_hat} = {d}",
        "n = {n}; Normalenform n·x = {np}; Hessesche Normalform x·{n_hat} = {d}",
    ),
    e(
        "plane.preset.parametric",
        "From the parametric form",
        "Aus der Parameterform",
    ),
    e(
        "plane.preset.point_normal",
        "From a point and a normal",
        "Aus Punkt und Normalenvektor",
    ),
    e("plane.preset.hesse", "From n·x = d", "Aus n·x = d"),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parametric_by_hand() {
        // p = (1,2,3), r1 = (1,0,2), r2 = (0,1,2): n = (0·2 − 2·1, 2·0 − 1·2, 1·1 − 0·0)
        // = (−2, −2, 1), |n| = 3, n·p = −2 − 4 + 3 = −3, d = −1.
        let r = plane(&presets()[0].1).unwrap();
        assert_eq!(
            r.normal,
            vec![Scalar::int(-2), Scalar::int(-2), Scalar::int(1)]
        );
        assert_eq!(r.n_dot_p, Scalar::int(-3));
        assert_eq!(r.d, Scalar::int(-1));
    }

    #[test]
    fn normal_distance_round_trips() {
        let r = plane(&presets()[2].1).unwrap();
        assert_eq!(r.point, vec![Scalar::ZERO, Scalar::ZERO, Scalar::int(3)]);
        assert_eq!(r.d, Scalar::int(3));
        for dir in &r.directions {
            assert!(dot(dir, &r.normal).is_zero());
            assert!(!is_zero_vec(dir));
        }
    }
}
