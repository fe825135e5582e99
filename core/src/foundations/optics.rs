//! Refraction and the thin lens (SYLLABUS 2).
//!
//! Snell's law `n1 sin θ1 = n2 sin θ2` with angles from the normal, total internal reflection
//! where `n1/n2 · sin θ1 > 1`, the critical angle `θ_c = arcsin(n2/n1)` for `n1 > n2`
//! (decimals: sines and arcsines). The thin lens `1/f = 1/g + 1/b` with the magnification
//! `m = −b/g` (exact: the distances are fractions).

use super::{Paper, Scalar};
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::{Trace, Value};
use serde::{Deserialize, Serialize};

/// Refraction at a boundary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SnellInput {
    /// Refractive index of the medium the ray comes from.
    pub n1: f64,
    /// Refractive index of the medium it enters.
    pub n2: f64,
    /// The angle of incidence θ1 in degrees, from the normal.
    pub angle: f64,
}

impl Default for SnellInput {
    fn default() -> Self {
        Self {
            n1: 1.0,
            n2: 1.333,
            angle: 45.0,
        }
    }
}

/// Why refraction cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SnellError {
    /// A refractive index ≤ 0.
    #[error("the refractive index {which} = {value} must be positive (n = c_vacuum / v_material)")]
    NonPositive {
        /// `n1` or `n2`.
        which: &'static str,
        /// The value given.
        value: f64,
    },
    /// An angle outside [0°, 90°].
    #[error(
        "the angle of incidence {value}° must lie between 0° and 90° (measured from the normal)"
    )]
    Angle {
        /// The value given.
        value: f64,
    },
    /// NaN or infinite input.
    #[error("the input is not a finite number")]
    NotFinite,
}

impl crate::Explain for SnellError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        match self {
            SnellError::NonPositive { which, value } => Message::new("optics.err.index")
                .arg("which", *which)
                .arg("value", *value),
            SnellError::Angle { value } => Message::new("optics.err.angle").arg("value", *value),
            SnellError::NotFinite => Message::new("optics.err.not_finite"),
        }
    }
}

/// A traced refraction.
#[derive(Debug, Clone, PartialEq)]
pub struct Snell {
    /// The trace.
    pub trace: Trace,
    /// `n1/n2 · sin θ1`: the sine of the refracted angle where it is at most 1.
    pub sin_refracted: f64,
    /// θ2 in degrees, `None` on total internal reflection.
    pub angle: Option<f64>,
    /// Whether the ray is totally reflected.
    pub total_internal_reflection: bool,
    /// The critical angle `θ_c` in degrees, `None` when `n1 ≤ n2`.
    pub critical_angle: Option<f64>,
}

/// A value whose rounding residue is dropped: within 1e-9 of an integer it is the integer.
fn tidy(x: f64) -> f64 {
    if (x - x.round()).abs() < 1e-9 {
        x.round()
    } else {
        x
    }
}

/// `sin` of an angle in degrees, exact at the multiples of 30° where it is rational.
pub fn sin_deg(deg: f64) -> f64 {
    let r = deg.rem_euclid(360.0);
    if r.fract() == 0.0 && (r as i64) % 30 == 0 {
        return match r as i64 {
            0 | 180 => 0.0,
            30 | 150 => 0.5,
            90 => 1.0,
            210 | 330 => -0.5,
            270 => -1.0,
            _ => deg.to_radians().sin(),
        };
    }
    deg.to_radians().sin()
}

mod line {
    pub const SIN1: usize = 0;
    pub const SIN2: usize = 1;
    pub const ANGLE2: usize = 2;
    pub const CRITICAL: usize = 3;
    pub const COUNT: usize = 4;
}

/// Refracts the ray and traces every step.
pub fn snell(input: &SnellInput) -> Result<Snell, SnellError> {
    let SnellInput { n1, n2, angle } = *input;
    if !(n1.is_finite() && n2.is_finite() && angle.is_finite()) {
        return Err(SnellError::NotFinite);
    }
    for (which, value) in [("n1", n1), ("n2", n2)] {
        if value <= 0.0 {
            return Err(SnellError::NonPositive { which, value });
        }
    }
    if !(0.0..=90.0).contains(&angle) {
        return Err(SnellError::Angle { value: angle });
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut p = Paper::new("snell", "snell.title", "snell", line::COUNT, input_json);
    let num = |x: f64| Value::from(tidy(x));
    let s1 = sin_deg(angle);
    let text = |x: f64| Scalar::Real(tidy(x)).text();
    let subst = format!("sin({}°)", text(angle));
    p.line(
        line::SIN1,
        Message::new("snell.msg.sin1")
            .arg("sub", subst.as_str())
            .arg("value", num(s1)),
        "sin θ1",
        "sin θ1",
        &subst,
        num(s1),
    );
    let s2 = n1 / n2 * s1;
    let subst = format!("{}/{}·{}", text(n1), text(n2), text(s1));
    p.line(
        line::SIN2,
        Message::new("snell.msg.sin2")
            .arg("sub", subst.as_str())
            .arg("value", num(s2)),
        "sin θ2",
        "n1/n2 · sin θ1",
        &subst,
        num(s2),
    );
    let critical = (n1 > n2).then(|| tidy((n2 / n1).asin().to_degrees()));
    let tir = s2 > 1.0 + 1e-12;
    let refracted = if tir {
        p.note(
            line::ANGLE2,
            Message::new("snell.msg.tir").arg("value", num(s2)),
        );
        None
    } else {
        let theta2 = tidy(s2.min(1.0).asin().to_degrees());
        let subst = format!("arcsin({})", text(s2));
        p.line(
            line::ANGLE2,
            Message::new(if n1 < n2 {
                "snell.msg.angle2_towards"
            } else if n1 > n2 {
                "snell.msg.angle2_away"
            } else {
                "snell.msg.angle2_same"
            })
            .arg("sub", subst.as_str())
            .arg("value", num(theta2)),
            "θ2",
            "arcsin(sin θ2)  [°]",
            &subst,
            num(theta2),
        );
        Some(theta2)
    };
    match critical {
        Some(c) => {
            let subst = format!("arcsin({}/{})", text(n2), text(n1));
            p.line(
                line::CRITICAL,
                Message::new("snell.msg.critical")
                    .arg("sub", subst.as_str())
                    .arg("value", num(c))
                    .arg(
                        "verdict",
                        if tir {
                            "snell.msg.beyond"
                        } else {
                            "snell.msg.below"
                        },
                    ),
                "θ_c",
                "arcsin(n2/n1)  [°]",
                &subst,
                num(c),
            );
        }
        None => {
            p.note(line::CRITICAL, Message::new("snell.msg.no_critical"));
        }
    }
    let mut trace = p.trace;
    trace.summary.push(match refracted {
        Some(t) => Message::new("snell.sum").arg("value", num(t)),
        None => Message::new("snell.sum.tir"),
    });
    trace.result = serde_json::json!({
        "angle": refracted,
        "sin_refracted": tidy(s2),
        "total_internal_reflection": tir,
        "critical_angle": critical,
    });
    Ok(Snell {
        trace,
        sin_refracted: s2,
        angle: refracted,
        total_internal_reflection: tir,
        critical_angle: critical,
    })
}

/// A thin lens and an object in front of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LensInput {
    /// The focal length f (negative for a diverging lens).
    pub focal: Rational,
    /// The object distance g (> 0).
    pub object: Rational,
}

impl Default for LensInput {
    fn default() -> Self {
        Self {
            focal: Rational::int(2),
            object: Rational::int(3),
        }
    }
}

/// Why the lens equation cannot be solved.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LensError {
    /// f = 0.
    #[error("the focal length f must not be 0")]
    ZeroFocal,
    /// g ≤ 0.
    #[error(
        "the object distance g = {0} must be positive (the object stands in front of the lens)"
    )]
    Object(String),
}

impl crate::Explain for LensError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        match self {
            LensError::ZeroFocal => Message::new("lens.err.zero_focal"),
            LensError::Object(g) => Message::new("lens.err.object").arg("value", g.as_str()),
        }
    }
}

/// A traced lens equation.
#[derive(Debug, Clone, PartialEq)]
pub struct Lens {
    /// The trace.
    pub trace: Trace,
    /// The image distance b (negative: a virtual image on the object's side); `None` when the
    /// object stands in the focal plane (the rays leave parallel).
    pub image: Option<Rational>,
    /// `m = −b/g` (negative: the image is upside down), `None` with the image.
    pub magnification: Option<Rational>,
}

mod lens_line {
    pub const RECIPROCAL: usize = 0;
    pub const IMAGE: usize = 1;
    pub const MAGNIFICATION: usize = 2;
    pub const CONSTRUCTION: usize = 3;
    pub const COUNT: usize = 4;
}

/// Solves `1/f = 1/g + 1/b` for b and traces every step.
pub fn lens(input: &LensInput) -> Result<Lens, LensError> {
    let f = Scalar::Exact(input.focal.clone());
    let g = Scalar::Exact(input.object.clone());
    if f.is_zero() {
        return Err(LensError::ZeroFocal);
    }
    if input.object.signum() <= 0 {
        return Err(LensError::Object(input.object.to_string()));
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut p = Paper::new("lens", "lens.title", "lens", lens_line::COUNT, input_json);
    let inv = |x: &Scalar| Scalar::ONE.div(x).unwrap_or(Scalar::ZERO);
    let inv_b = inv(&f).sub(&inv(&g));
    let subst = format!("1/{} − 1/{}", f.par(), g.par());
    p.line(
        lens_line::RECIPROCAL,
        Message::new("lens.msg.reciprocal")
            .arg("sub", subst.as_str())
            .arg("value", inv_b.value()),
        "1/b",
        "1/f − 1/g",
        &subst,
        inv_b.value(),
    );
    let (image, magnification) = if inv_b.is_zero() {
        p.note(lens_line::IMAGE, Message::new("lens.msg.focal_plane"));
        (None, None)
    } else {
        let b = inv(&inv_b);
        let subst = format!("1/{}", inv_b.par());
        p.line(
            lens_line::IMAGE,
            Message::new(if b.to_f64() > 0.0 {
                "lens.msg.image_real"
            } else {
                "lens.msg.image_virtual"
            })
            .arg("sub", subst.as_str())
            .arg("value", b.value()),
            "b",
            "1 / (1/b) = f·g / (g − f)",
            &subst,
            b.value(),
        );
        let m = b.neg().div(&g).unwrap_or(Scalar::ZERO);
        let subst = format!("−{}/{}", b.par(), g.par());
        let size = if m.to_f64().abs() > 1.0 {
            "lens.msg.larger"
        } else if m.to_f64().abs() < 1.0 {
            "lens.msg.smaller"
        } else {
            "lens.msg.same_size"
        };
        p.line(
            lens_line::MAGNIFICATION,
            Message::new(if m.to_f64() < 0.0 {
                "lens.msg.inverted"
            } else {
                "lens.msg.upright"
            })
            .arg("sub", subst.as_str())
            .arg("value", m.value())
            .arg("size", size),
            "m",
            "−b/g",
            &subst,
            m.value(),
        );
        (b.exact().cloned(), m.exact().cloned())
    };
    p.note(
        lens_line::CONSTRUCTION,
        Message::new("lens.msg.construction"),
    );
    let mut trace = p.trace;
    let opt = |r: &Option<Rational>| r.as_ref().map(Rational::to_f64);
    let opt_exact = |r: &Option<Rational>| r.as_ref().map(ToString::to_string);
    trace.summary.push(match &image {
        Some(b) => Message::new("lens.sum").arg("value", Value::exact(b.clone())),
        None => Message::new("lens.sum.none"),
    });
    trace.result = serde_json::json!({
        "image": opt(&image),
        "image_exact": opt_exact(&image),
        "magnification": opt(&magnification),
        "magnification_exact": opt_exact(&magnification),
    });
    Ok(Lens {
        trace,
        image,
        magnification,
    })
}

/// Named example inputs of Snell's law: `(message key, input)`.
pub fn snell_presets() -> Vec<(&'static str, SnellInput)> {
    vec![
        ("snell.preset.water", SnellInput::default()),
        (
            "snell.preset.tir",
            SnellInput {
                n1: 1.62,
                n2: 1.0,
                angle: 60.0,
            },
        ),
    ]
}

/// Named example lenses: `(message key, input)`.
pub fn lens_presets() -> Vec<(&'static str, LensInput)> {
    let r = Rational::int;
    vec![
        ("lens.preset.real", LensInput::default()),
        (
            "lens.preset.virtual",
            LensInput {
                focal: r(4),
                object: r(2),
            },
        ),
        (
            "lens.preset.focal_plane",
            LensInput {
                focal: r(2),
                object: r(2),
            },
        ),
        (
            "lens.preset.diverging",
            LensInput {
                focal: r(-3),
                object: r(6),
            },
        ),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "snell.title",
        "Refraction (Snell's law)",
        "Brechung (Snelliussches Gesetz)",
    ),
    e("lens.title", "Thin lens", "Dünne Linse"),
    e(
        "optics.err.index",
        "the refractive index {which} = {value} must be positive (n = c_vacuum / v_material)",
        "der Brechungsindex {which} = {value} muss positiv sein (n = c_Vakuum / v_Material)",
    ),
    e(
        "optics.err.angle",
        "the angle of incidence {value}° must lie between 0° and 90° (measured from the normal)",
        "der Einfallswinkel {value}° muss zwischen 0° und 90° liegen (gemessen vom Lot)",
    ),
    e(
        "optics.err.not_finite",
        "the input is not a finite number",
        "die Eingabe ist keine endliche Zahl",
    ),
    e(
        "lens.err.zero_focal",
        "the focal length f must not be 0",
        "die Brennweite f darf nicht 0 sein",
    ),
    e(
        "lens.err.object",
        "the object distance g = {value} must be positive (the object stands in front of the lens)",
        "die Gegenstandsweite g = {value} muss positiv sein (der Gegenstand steht vor der Linse)",
    ),
    e("snell.code.0", "sin θ1", "sin θ1"),
    e(
        "snell.code.1",
        "sin θ2 ← n1/n2 · sin θ1  (from n1 sin θ1 = n2 sin θ2)",
        "sin θ2 ← n1/n2 · sin θ1  (aus n1 sin θ1 = n2 sin θ2)",
    ),
    e(
        "snell.code.2",
        "if sin θ2 > 1: total internal reflection, else θ2 ← arcsin(sin θ2)",
        "falls sin θ2 > 1: Totalreflexion, sonst θ2 ← arcsin(sin θ2)",
    ),
    e(
        "snell.code.3",
        "if n1 > n2: critical angle θ_c ← arcsin(n2/n1)",
        "falls n1 > n2: Grenzwinkel θ_c ← arcsin(n2/n1)",
    ),
    e(
        "snell.msg.sin1",
        "The sine of the angle of incidence (from the normal): sin θ1 = {sub} = {value}.",
        "Der Sinus des Einfallswinkels (vom Lot gemessen): sin θ1 = {sub} = {value}.",
    ),
    e(
        "snell.msg.sin2",
        "Snell's law n1 sin θ1 = n2 sin θ2 solved for sin θ2: {sub} = {value}.",
        "Das Brechungsgesetz n1 sin θ1 = n2 sin θ2 nach sin θ2 aufgelöst: {sub} = {value}.",
    ),
    e(
        "snell.msg.tir",
        "sin θ2 = {value} > 1: no refracted ray exists — total internal reflection; the ray is reflected at the boundary.",
        "sin θ2 = {value} > 1: es gibt keinen gebrochenen Strahl — Totalreflexion; der Strahl wird an der Grenzfläche reflektiert.",
    ),
    e(
        "snell.msg.angle2_towards",
        "The angle of refraction θ2 = {sub} = {value}°: into the optically denser medium the ray bends towards the normal.",
        "Der Brechungswinkel θ2 = {sub} = {value}°: ins optisch dichtere Medium wird der Strahl zum Lot hin gebrochen.",
    ),
    e(
        "snell.msg.angle2_away",
        "The angle of refraction θ2 = {sub} = {value}°: into the optically thinner medium the ray bends away from the normal.",
        "Der Brechungswinkel θ2 = {sub} = {value}°: ins optisch dünnere Medium wird der Strahl vom Lot weg gebrochen.",
    ),
    e(
        "snell.msg.angle2_same",
        "The angle of refraction θ2 = {sub} = {value}°: equal indices, the ray goes straight on.",
        "Der Brechungswinkel θ2 = {sub} = {value}°: gleiche Brechungsindizes, der Strahl geht geradeaus.",
    ),
    e(
        "snell.msg.critical",
        "n1 > n2: the critical angle θ_c = {sub} = {value}°; {@verdict}",
        "n1 > n2: der Grenzwinkel θ_c = {sub} = {value}°; {@verdict}",
    ),
    e(
        "snell.msg.beyond",
        "θ1 is beyond it, so the ray is totally reflected.",
        "θ1 liegt darüber, also wird der Strahl totalreflektiert.",
    ),
    e(
        "snell.msg.below",
        "θ1 is below it, so the ray is refracted.",
        "θ1 liegt darunter, also wird der Strahl gebrochen.",
    ),
    e(
        "snell.msg.no_critical",
        "n1 ≤ n2: sin θ2 ≤ sin θ1 ≤ 1, so there is no total internal reflection and no critical angle.",
        "n1 ≤ n2: sin θ2 ≤ sin θ1 ≤ 1, also gibt es keine Totalreflexion und keinen Grenzwinkel.",
    ),
    e("snell.sum", "θ2 = {value}°", "θ2 = {value}°"),
    e(
        "snell.sum.tir",
        "total internal reflection",
        "Totalreflexion",
    ),
    e("snell.preset.water", "Air into water", "Luft in Wasser"),
    e(
        "snell.preset.tir",
        "Flint glass into air: total internal reflection",
        "Flintglas in Luft: Totalreflexion",
    ),
    e(
        "lens.code.0",
        "1/b ← 1/f − 1/g  (from 1/f = 1/g + 1/b)",
        "1/b ← 1/f − 1/g  (aus 1/f = 1/g + 1/b)",
    ),
    e(
        "lens.code.1",
        "b ← 1/(1/b); no image when 1/b = 0 (g = f)",
        "b ← 1/(1/b); kein Bild, wenn 1/b = 0 (g = f)",
    ),
    e("lens.code.2", "m ← −b/g", "m ← −b/g"),
    e(
        "lens.code.3",
        "construct the image with the principal rays",
        "das Bild mit den Hauptstrahlen konstruieren",
    ),
    e(
        "lens.msg.reciprocal",
        "The lens equation 1/f = 1/g + 1/b solved for 1/b: {sub} = {value}.",
        "Die Linsengleichung 1/f = 1/g + 1/b nach 1/b aufgelöst: {sub} = {value}.",
    ),
    e(
        "lens.msg.focal_plane",
        "1/b = 0: the object stands in the focal plane (g = f); the rays leave the lens parallel and form no image.",
        "1/b = 0: der Gegenstand steht in der Brennebene (g = f); die Strahlen verlassen die Linse parallel und erzeugen kein Bild.",
    ),
    e(
        "lens.msg.image_real",
        "The image distance b = {sub} = {value} > 0: a real image behind the lens.",
        "Die Bildweite b = {sub} = {value} > 0: ein reelles Bild hinter der Linse.",
    ),
    e(
        "lens.msg.image_virtual",
        "The image distance b = {sub} = {value} < 0: a virtual image on the object's side of the lens.",
        "Die Bildweite b = {sub} = {value} < 0: ein virtuelles Bild auf der Gegenstandsseite der Linse.",
    ),
    e(
        "lens.msg.inverted",
        "The magnification m = −b/g = {sub} = {value} < 0: the image is upside down; {@size}",
        "Der Abbildungsmaßstab m = −b/g = {sub} = {value} < 0: das Bild steht auf dem Kopf; {@size}",
    ),
    e(
        "lens.msg.upright",
        "The magnification m = −b/g = {sub} = {value} > 0: the image is upright; {@size}",
        "Der Abbildungsmaßstab m = −b/g = {sub} = {value} > 0: das Bild steht aufrecht; {@size}",
    ),
    e(
        "lens.msg.larger",
        "it is larger than the object.",
        "es ist größer als der Gegenstand.",
    ),
    e(
        "lens.msg.smaller",
        "it is smaller than the object.",
        "es ist kleiner als der Gegenstand.",
    ),
    e(
        "lens.msg.same_size",
        "it has the object's size.",
        "es ist so groß wie der Gegenstand.",
    ),
    e(
        "lens.msg.construction",
        "Construction: the ray parallel to the axis goes through the focal point behind the lens, the ray through the centre goes straight on, the ray through the focal point in front leaves parallel; the image point is where they meet. On an image plane at another distance the point is a blurred disc.",
        "Konstruktion: der achsenparallele Strahl geht hinter der Linse durch den Brennpunkt, der Mittelpunktstrahl geht geradeaus, der Brennpunktstrahl verlässt die Linse achsenparallel; der Bildpunkt liegt, wo sie sich schneiden. Auf einer Bildebene in anderem Abstand wird der Punkt zu einem unscharfen Fleck.",
    ),
    e("lens.sum", "b = {value}", "b = {value}"),
    e(
        "lens.preset.real",
        "A real, inverted image",
        "Ein reelles, umgekehrtes Bild",
    ),
    e(
        "lens.preset.virtual",
        "Inside the focal length: a virtual image (magnifier)",
        "Innerhalb der Brennweite: ein virtuelles Bild (Lupe)",
    ),
    e(
        "lens.preset.focal_plane",
        "In the focal plane: no image",
        "In der Brennebene: kein Bild",
    ),
    e(
        "lens.preset.diverging",
        "A diverging lens (f < 0)",
        "Eine Zerstreuungslinse (f < 0)",
    ),
    e(
        "lens.sum.none",
        "no image: the object stands in the focal plane",
        "kein Bild: der Gegenstand steht in der Brennebene",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snell_by_hand() {
        // Glass 1.5 into air at 30°: sin θ2 = 1.5·0.5 = 0.75; θ_c = arcsin(2/3).
        let s = snell(&SnellInput {
            n1: 1.5,
            n2: 1.0,
            angle: 30.0,
        })
        .unwrap();
        assert!((s.angle.unwrap() - 0.75f64.asin().to_degrees()).abs() < 1e-12);
        assert!((s.critical_angle.unwrap() - (2.0f64 / 3.0).asin().to_degrees()).abs() < 1e-12);
        let t = snell(&snell_presets()[1].1).unwrap();
        assert!(t.total_internal_reflection && t.angle.is_none());
        let u = snell(&SnellInput {
            n1: 1.0,
            n2: 2.0,
            angle: 90.0,
        })
        .unwrap();
        assert_eq!(u.angle, Some(30.0));
        assert_eq!(u.critical_angle, None);
    }

    #[test]
    fn lens_by_hand() {
        // f = 2, g = 3: 1/b = 1/2 − 1/3 = 1/6, b = 6, m = −2.
        let l = lens(&LensInput::default()).unwrap();
        assert_eq!(l.image, Some(Rational::int(6)));
        assert_eq!(l.magnification, Some(Rational::int(-2)));
        let f = lens(&LensInput {
            focal: Rational::int(2),
            object: Rational::int(2),
        })
        .unwrap();
        assert_eq!(f.image, None);
        assert_eq!(
            lens(&LensInput {
                focal: Rational::ZERO,
                object: Rational::int(2)
            })
            .unwrap_err(),
            LensError::ZeroFocal
        );
    }
}
