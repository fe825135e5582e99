//! The task generators of the chapter "Textures": bilinear weights on a checkerboard, the
//! cube-map face and `(s, t)` of a direction, the mip level of a footprint and the
//! perspective-correct parameter, with numbers an exam would use (weights in quarters, depths
//! and β that give short fractions).

use super::generate::Generated;
use super::rng::Rng;
use super::{Difficulty, Topic};
use crate::i18n::{Entry, Message, e};

fn argv(topic: Topic, rest: &[String]) -> Vec<String> {
    let mut v = vec!["trace".to_string(), topic.name().to_string()];
    v.extend(rest.iter().cloned());
    v
}

/// A decimal with at most 4 places, as the command line and the question write it.
fn dec(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

/// Bilinear sampling of an N×N checkerboard at a point whose α and β are quarters (halves
/// at warm-up); tricky tasks leave [0, 1] so that the wrap decides.
pub(super) fn texture(r: &mut Rng, level: Difficulty) -> Generated {
    let n = *r.pick(&[2i64, 4, 4, 8]);
    let fracs: &[f64] = match level {
        Difficulty::WarmUp => &[0.5],
        _ => &[0.25, 0.5, 0.75],
    };
    // u − ½ = i + f: s = (i + ½ + f)/n with a texel index i inside.
    let coord = |r: &mut Rng| {
        let i = r.range(0, n - 2);
        let f = *r.pick(fracs);
        (i as f64 + 0.5 + f) / n as f64
    };
    let (mut s, mut t) = (coord(r), coord(r));
    let mut rest = vec!["--checker".to_string(), n.to_string()];
    let mut wrap_note = String::new();
    if level == Difficulty::Tricky {
        // Outside [0, 1]: repeat takes s − ⌊s⌋, clamp keeps the edge.
        s += *r.pick(&[1.0, -1.0, 2.0]);
        if r.chance(1, 2) {
            rest.extend(["--wrap-t".to_string(), "clamp".to_string()]);
            t += 1.0;
            wrap_note = "t: clamp".into();
        }
    }
    rest.extend(["--st".to_string(), format!("{},{}", dec(s), dec(t))]);
    Generated {
        argv: argv(Topic::Texture, &rest),
        question: Message::new(if wrap_note.is_empty() {
            "trainer.q.texture"
        } else {
            "trainer.q.texture_clamp"
        })
        .arg("n", n)
        .arg("s", dec(s))
        .arg("t", dec(t)),
    }
}

/// The cube-map face and `(s, t)` of an integer direction; tricky tasks use the printed table
/// on a face that it turns.
pub(super) fn cube_map(r: &mut Rng, level: Difficulty) -> Generated {
    let m = match level {
        Difficulty::WarmUp => 2,
        _ => *r.pick(&[2i64, 4, 5]),
    };
    let axis = r.below(3) as usize;
    let sign = if r.chance(1, 2) { 1 } else { -1 };
    let mut d = [0i64; 3];
    d[axis] = sign * m;
    for (k, c) in d.iter_mut().enumerate() {
        if k != axis {
            *c = r.range(-(m - 1), m - 1);
        }
    }
    let mut rest = vec![
        "--direction".to_string(),
        d.map(|x| x.to_string()).join(","),
    ];
    let printed = level == Difficulty::Tricky && r.chance(1, 2);
    if printed {
        rest.extend(["--table".to_string(), "printed".to_string()]);
    }
    Generated {
        argv: argv(Topic::CubeMap, &rest),
        question: Message::new(if printed {
            "trainer.q.cube_map_printed"
        } else {
            "trainer.q.cube_map"
        })
        .arg("d", format!("({})", d.map(|x| x.to_string()).join(", "))),
    }
}

/// The mip levels of a square texture seen by a footprint of P pixels.
pub(super) fn mipmap(r: &mut Rng, level: Difficulty) -> Generated {
    let w = *r.pick(&[64i64, 128, 256, 512]);
    let p = match level {
        Difficulty::WarmUp => w >> r.range(1, 4),
        Difficulty::Exam => *r.pick(&[10i64, 20, 24, 40, 48, 80, 100]),
        // Magnification or beyond the last level.
        Difficulty::Tricky => *r.pick(&[w * 2, w * 3, 3, 6]),
    };
    Generated {
        argv: argv(
            Topic::Mipmap,
            &[
                "--texture-size".to_string(),
                format!("{w},{w}"),
                "--footprint".to_string(),
                p.to_string(),
            ],
        ),
        question: Message::new("trainer.q.mipmap").arg("w", w).arg("p", p),
    }
}

/// α and S at a screen parameter β along an edge between depths z₁ and z₂.
pub(super) fn perspective(r: &mut Rng, level: Difficulty) -> Generated {
    let z1 = r.range(1, 3);
    let z2 = z1 * r.range(2, 4);
    let beta = match level {
        Difficulty::WarmUp => "1/2".to_string(),
        _ => (*r.pick(&["1/4", "1/2", "3/4", "1/3", "2/3"])).to_string(),
    };
    let (s1, s2) = match level {
        Difficulty::Tricky => (r.range(-2, 2), r.range(3, 6)),
        _ => (0, 1),
    };
    Generated {
        argv: argv(
            Topic::Perspective,
            &[
                "--z1".to_string(),
                z1.to_string(),
                "--z2".to_string(),
                z2.to_string(),
                "--s1".to_string(),
                s1.to_string(),
                "--s2".to_string(),
                s2.to_string(),
                "--beta".to_string(),
                beta.clone(),
            ],
        ),
        question: Message::new("trainer.q.perspective")
            .arg("z1", z1)
            .arg("z2", z2)
            .arg("s1", s1)
            .arg("s2", s2)
            .arg("beta", beta),
    }
}

/// The questions of the textures chapter.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "trainer.q.texture",
        "Sample the {n} × {n} checkerboard (texel (i, j) white when i + j is even) bilinearly at (s, t) = ({s}, {t}) with repeat: the four texels, their weights and the colour.",
        "Tasten Sie das {n} × {n}-Schachbrett (Texel (i, j) weiß, wenn i + j gerade ist) bilinear bei (s, t) = ({s}, {t}) mit Wiederholen ab: die vier Texel, ihre Gewichte und die Farbe.",
    ),
    e(
        "trainer.q.texture_clamp",
        "Sample the {n} × {n} checkerboard (texel (i, j) white when i + j is even) bilinearly at (s, t) = ({s}, {t}): s repeats, t is clamped to the edge. The four texels, their weights and the colour.",
        "Tasten Sie das {n} × {n}-Schachbrett (Texel (i, j) weiß, wenn i + j gerade ist) bilinear bei (s, t) = ({s}, {t}) ab: s wird wiederholt, t am Rand festgehalten. Die vier Texel, ihre Gewichte und die Farbe.",
    ),
    e(
        "trainer.q.cube_map",
        "Which face of the cube map does the direction {d} hit, and at which (s, t)? Use OpenGL's table.",
        "Welche Seite der Cube-Map trifft die Richtung {d}, und bei welchem (s, t)? Verwenden Sie die OpenGL-Tabelle.",
    ),
    e(
        "trainer.q.cube_map_printed",
        "Which face and (s, t) does the direction {d} give with the printed table divided by the signed component? (Compare with OpenGL's.)",
        "Welche Seite und welches (s, t) ergibt die Richtung {d} mit der abgedruckten Tabelle, geteilt durch die Komponente mit Vorzeichen? (Vergleichen Sie mit OpenGL.)",
    ),
    e(
        "trainer.q.mipmap",
        "A {w} × {w} texture covers {p} pixels along its width. What are ρ, λ = log₂ ρ, the two mip levels and the blend weight?",
        "Eine Textur mit {w} × {w} Texeln überdeckt {p} Pixel entlang ihrer Breite. Wie groß sind ρ, λ = log₂ ρ, die beiden Mip-Stufen und das Gewicht?",
    ),
    e(
        "trainer.q.perspective",
        "An edge runs from depth z₁ = {z1} (S₁ = {s1}) to z₂ = {z2} (S₂ = {s2}). At the screen parameter β = {beta}: what are α, the perspective-correct S and the affine S?",
        "Eine Kante läuft von der Tiefe z₁ = {z1} (S₁ = {s1}) nach z₂ = {z2} (S₂ = {s2}). Beim Bildschirmparameter β = {beta}: wie groß sind α, das perspektivisch korrekte S und das affine S?",
    ),
];
