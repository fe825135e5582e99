//! The task generators of the chapter "Ray tracing": point in polygon, the slab test, the ray
//! against a sphere and the intensity of a ray tree, with numbers an exam would use (small
//! integers and halves, spheres whose roots are integers).
//!
//! Where a task must come out one way (the point inside, the ray a hit), the generator asks
//! the core, which computes exactly, and draws again until it does.

use super::generate::Generated;
use super::rng::Rng;
use super::{Difficulty, Topic};
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::raytrace::{polygon, slab as slab_core};

fn argv(topic: Topic, rest: &[String]) -> Vec<String> {
    let mut v = vec!["trace".to_string(), topic.name().to_string()];
    v.extend(rest.iter().cloned());
    v
}

/// A number given in halves (`x2 = 2x`) as the command line and the question write it.
fn half(x2: i64) -> String {
    if x2 % 2 == 0 {
        (x2 / 2).to_string()
    } else {
        let sign = if x2 < 0 { "-" } else { "" };
        format!("{sign}{}.5", x2.abs() / 2)
    }
}

fn half_rational(x2: i64) -> Rational {
    Rational::new(i128::from(x2), 2).unwrap_or(Rational::ZERO)
}

/// `X,Y,Z` of a point in halves.
fn arg3(p: [i64; 3]) -> String {
    p.map(half).join(",")
}

/// `(x, y, z)` of a point in halves.
fn text3(p: [i64; 3]) -> String {
    format!("({})", p.map(half).join(", "))
}

fn ints3(p: [i64; 3]) -> [i64; 3] {
    p.map(|x| 2 * x)
}

/// The eight compass directions, counter-clockwise from the positive x axis.
const DIRS: [[i64; 2]; 8] = [
    [1, 0],
    [1, 1],
    [0, 1],
    [-1, 1],
    [-1, 0],
    [-1, -1],
    [0, -1],
    [1, -1],
];

/// A polygon of `n` vertices around `(0, 0)`, star-shaped from it: the vertices lie on `n` of
/// the eight compass directions in counter-clockwise order, no two neighbours 180° or more
/// apart, so the polygon is simple and the origin strictly inside.
fn star(r: &mut Rng, n: usize) -> Vec<[i64; 2]> {
    loop {
        let mut picked: Vec<usize> = Vec::new();
        while picked.len() < n {
            let d = r.below(8) as usize;
            if !picked.contains(&d) {
                picked.push(d);
            }
        }
        picked.sort_unstable();
        let gaps_ok = (0..n).all(|i| {
            let next = if i + 1 == n {
                picked[0] + 8
            } else {
                picked[i + 1]
            };
            next - picked[i] < 4
        });
        if !gaps_ok {
            continue;
        }
        return picked
            .iter()
            .map(|&d| {
                let [dx, dy] = DIRS[d];
                let k = if dx != 0 && dy != 0 {
                    r.range(1, 2)
                } else {
                    r.range(1, 3)
                };
                [dx * k, dy * k]
            })
            .collect();
    }
}

/// Whether the point (in halves) is inside `poly`, or `None` on the boundary.
fn classify(poly: &[[i64; 2]], s2: [i64; 2]) -> Option<bool> {
    let input = polygon::PolygonInput {
        polygon: poly
            .iter()
            .map(|p| vec![Rational::int(p[0]), Rational::int(p[1]), Rational::ZERO])
            .collect(),
        point: vec![half_rational(s2[0]), half_rational(s2[1]), Rational::ZERO],
    };
    let r = polygon::point_in_polygon(&input).ok()?;
    (!r.on_boundary).then_some(r.inside)
}

pub(super) fn point_in_polygon(r: &mut Rng, level: Difficulty) -> Generated {
    for _ in 0..64 {
        let n = match level {
            Difficulty::WarmUp => r.range(4, 5),
            _ => r.range(4, 6),
        } as usize;
        let centre = [r.range(-1, 3), r.range(-1, 3)];
        let poly: Vec<[i64; 2]> = star(r, n)
            .into_iter()
            .map(|p| [p[0] + centre[0], p[1] + centre[1]])
            .collect();
        let want_inside = match level {
            Difficulty::WarmUp => true,
            _ => r.chance(1, 2),
        };
        let (lo_u, hi_u) = (
            poly.iter().map(|p| p[0]).min().unwrap_or(0) - 1,
            poly.iter().map(|p| p[0]).max().unwrap_or(0) + 1,
        );
        let (lo_v, hi_v) = (
            poly.iter().map(|p| p[1]).min().unwrap_or(0) - 1,
            poly.iter().map(|p| p[1]).max().unwrap_or(0) + 1,
        );
        // Candidates in halves: u whole; v half at warm-up (no vertex on the axis), whole
        // otherwise; on the tricky level a vertex lies on the positive x axis.
        let mut candidates = Vec::new();
        for u in lo_u..=hi_u {
            for v2 in (2 * lo_v)..=(2 * hi_v) {
                let whole = v2 % 2 == 0;
                if whole == (level == Difficulty::WarmUp) {
                    continue;
                }
                if level == Difficulty::Tricky && !poly.iter().any(|p| 2 * p[1] == v2 && p[0] > u) {
                    continue;
                }
                if classify(&poly, [2 * u, v2]) == Some(want_inside) {
                    candidates.push([u, v2]);
                }
            }
        }
        if candidates.is_empty() {
            continue;
        }
        let [su, sv2] = *r.pick(&candidates);
        // The plane: x, y or z constant, or on the tricky level sometimes z = c + x/2.
        let c = r.range(-2, 3);
        let tilted = level == Difficulty::Tricky && r.chance(1, 3);
        let axis = if tilted { 2 } else { r.below(3) as usize };
        let embed = |u2: i64, v2: i64| -> [i64; 3] {
            let kept = polygon::kept_axes(axis);
            let mut p = [0; 3];
            p[kept[0]] = u2;
            p[kept[1]] = v2;
            p[axis] = if tilted { 2 * c + u2 / 2 } else { 2 * c };
            p
        };
        let pts: Vec<[i64; 3]> = poly.iter().map(|p| embed(2 * p[0], 2 * p[1])).collect();
        let s = embed(2 * su, sv2);
        let polygon_arg = pts.iter().map(|p| arg3(*p)).collect::<Vec<_>>().join(" ");
        let polygon_text = pts
            .iter()
            .enumerate()
            .map(|(i, p)| format!("P{i} = {}", text3(*p)))
            .collect::<Vec<_>>()
            .join(", ");
        return Generated {
            argv: argv(
                Topic::PointInPolygon,
                &["--polygon".into(), polygon_arg, "--point".into(), arg3(s)],
            ),
            question: Message::new("trainer.q.point_in_polygon")
                .arg("s", text3(s))
                .arg("polygon", polygon_text),
        };
    }
    // Not reached for the polygons above; a square with S inside.
    Generated {
        argv: argv(
            Topic::PointInPolygon,
            &[
                "--polygon".into(),
                "0,0,0 4,0,0 4,4,0 0,4,0".into(),
                "--point".into(),
                "1,1.5,0".into(),
            ],
        ),
        question: Message::new("trainer.q.point_in_polygon")
            .arg("s", "(1, 1.5, 0)")
            .arg(
                "polygon",
                "P0 = (0, 0, 0), P1 = (4, 0, 0), P2 = (4, 4, 0), P3 = (0, 4, 0)",
            ),
    }
}

fn rationals(p: [i64; 3]) -> Vec<Rational> {
    p.map(Rational::int).to_vec()
}

fn slab_hits(lo: [i64; 3], hi: [i64; 3], v: [i64; 3], d: [i64; 3]) -> Option<bool> {
    slab_core::slab(&slab_core::SlabInput {
        min: rationals(lo),
        max: rationals(hi),
        origin: rationals(v),
        direction: rationals(d),
        pitfall: false,
    })
    .ok()
    .map(|s| s.hit)
}

pub(super) fn slab(r: &mut Rng, level: Difficulty) -> Generated {
    let want_hit = match level {
        Difficulty::WarmUp => r.chance(2, 3),
        _ => r.chance(1, 2),
    };
    let zeros = match level {
        Difficulty::WarmUp => 0,
        Difficulty::Exam => usize::from(r.chance(1, 3)),
        Difficulty::Tricky => 1 + usize::from(r.chance(1, 4)),
    };
    let inside_origin = level == Difficulty::Tricky && r.chance(1, 5);
    let mut last = None;
    for _ in 0..400 {
        let lo = [r.range(-2, 1), r.range(-2, 1), r.range(-2, 1)];
        let hi = [0, 1, 2].map(|k| lo[k] + r.range(1, 4));
        let mut d = [0, 1, 2].map(|_| *r.pick(&[-2i64, -1, 1, 2]));
        let mut zeroed = Vec::new();
        while zeroed.len() < zeros {
            let k = r.below(3) as usize;
            if !zeroed.contains(&k) {
                zeroed.push(k);
                d[k] = 0;
            }
        }
        let v = [0, 1, 2].map(|_| r.range(-4, 5));
        let inside = (0..3).all(|k| lo[k] <= v[k] && v[k] <= hi[k]);
        // An origin on a face or an edge is a case of its own; the tasks keep clear of it.
        let on_face = (0..3).all(|k| lo[k] <= v[k] && v[k] <= hi[k])
            && (0..3).any(|k| v[k] == lo[k] || v[k] == hi[k]);
        if inside != inside_origin || on_face {
            continue;
        }
        let Some(hit) = slab_hits(lo, hi, v, d) else {
            continue;
        };
        last = Some((lo, hi, v, d));
        if hit == want_hit {
            break;
        }
    }
    let (lo, hi, v, d) = last.unwrap_or(([0, 0, 0], [2, 2, 2], [-2, 1, 1], [1, 0, 0]));
    let boxed = format!("{},{}", arg3(ints3(lo)), arg3(ints3(hi)));
    let box_text = (0..3)
        .map(|k| format!("[{}, {}]", lo[k], hi[k]))
        .collect::<Vec<_>>()
        .join(" × ");
    Generated {
        argv: argv(
            Topic::Slab,
            &[
                "--box".into(),
                boxed,
                "--origin".into(),
                arg3(ints3(v)),
                "--direction".into(),
                arg3(ints3(d)),
            ],
        ),
        question: Message::new("trainer.q.slab")
            .arg("v", text3(ints3(v)))
            .arg("r", text3(ints3(d)))
            .arg("box", box_text),
    }
}

fn dot(a: [i64; 3], b: [i64; 3]) -> i64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 { a.abs() } else { gcd(b, a % b) }
}

/// The points with integer coordinates on the sphere of radius `radius` around the origin.
fn lattice(radius: i64) -> Vec<[i64; 3]> {
    let mut out = Vec::new();
    for x in -radius..=radius {
        for y in -radius..=radius {
            for z in -radius..=radius {
                if dot([x, y, z], [x, y, z]) == radius * radius {
                    out.push([x, y, z]);
                }
            }
        }
    }
    out
}

/// How a sphere task comes out.
#[derive(Clone, Copy, PartialEq)]
enum SphereCase {
    /// Two hits in front of V.
    Hit,
    /// V inside: one hit behind, one in front.
    Inside,
    /// Both hits behind V.
    Behind,
    /// The ray touches the sphere.
    Tangent,
    /// No real root.
    Miss,
}

pub(super) fn intersect(r: &mut Rng, level: Difficulty) -> Generated {
    let case = match level {
        Difficulty::WarmUp => SphereCase::Hit,
        Difficulty::Exam => *r.pick(&[SphereCase::Hit, SphereCase::Hit, SphereCase::Miss]),
        Difficulty::Tricky => *r.pick(&[
            SphereCase::Hit,
            SphereCase::Inside,
            SphereCase::Behind,
            SphereCase::Tangent,
            SphereCase::Miss,
        ]),
    };
    let radius = match level {
        Difficulty::WarmUp => *r.pick(&[1, 2]),
        Difficulty::Exam => *r.pick(&[1, 2, 3]),
        Difficulty::Tricky => *r.pick(&[2, 3, 5]),
    };
    let centre = if level == Difficulty::WarmUp && r.chance(1, 2) {
        [0, 0, 0]
    } else {
        [r.range(-2, 2), r.range(-2, 2), r.range(-2, 2)]
    };
    let points = lattice(radius);
    let mut found = None;
    for _ in 0..400 {
        let p1 = *r.pick(&points);
        let (w, d) = match case {
            SphereCase::Miss => {
                let w = [0, 1, 2].map(|_| r.range(-radius - 3, radius + 3));
                let d = [0, 1, 2].map(|_| r.range(-2, 2));
                let (a, b, c) = (dot(d, d), 2 * dot(d, w), dot(w, w) - radius * radius);
                // Heading towards the sphere, and still missing it.
                if a == 0 || dot(d, w) >= 0 || b * b - 4 * a * c >= 0 {
                    continue;
                }
                (w, d)
            }
            SphereCase::Tangent => {
                let d = [0, 1, 2].map(|_| r.range(-2, 2));
                if d == [0, 0, 0] || dot(d, p1) != 0 {
                    continue;
                }
                let t = r.range(1, 3);
                ([0, 1, 2].map(|k| p1[k] - t * d[k]), d)
            }
            _ => {
                let p2 = *r.pick(&points);
                if p2 == p1 {
                    continue;
                }
                let chord = [0, 1, 2].map(|k| p2[k] - p1[k]);
                let g = gcd(gcd(chord[0], chord[1]), chord[2]);
                let d = chord.map(|x| x / g);
                let limit = if level == Difficulty::WarmUp { 1 } else { 2 };
                if d.iter().any(|x| x.abs() > limit) {
                    continue;
                }
                // V = C + p1 − t d: the roots are t and t + g.
                let t = match case {
                    SphereCase::Inside if g >= 2 => -r.range(1, g - 1),
                    SphereCase::Inside => continue,
                    SphereCase::Behind => -(g + r.range(1, 2)),
                    _ => r.range(1, 3),
                };
                ([0, 1, 2].map(|k| p1[k] - t * d[k]), d)
            }
        };
        let v = [0, 1, 2].map(|k| centre[k] + w[k]);
        if v.iter().any(|x| x.abs() > 9) {
            continue;
        }
        found = Some((v, d));
        break;
    }
    let (v, d) = found.unwrap_or(([centre[0] - radius - 2, centre[1], centre[2]], [1, 0, 0]));
    let sphere = format!("{},{radius}", arg3(ints3(centre)));
    Generated {
        argv: argv(
            Topic::Intersect,
            &[
                "--origin".into(),
                arg3(ints3(v)),
                "--direction".into(),
                arg3(ints3(d)),
                "--sphere".into(),
                sphere,
            ],
        ),
        question: Message::new("trainer.q.intersect.sphere")
            .arg("v", text3(ints3(v)))
            .arg("r", text3(ints3(d)))
            .arg("c", text3(ints3(centre)))
            .arg("radius", radius),
    }
}

/// One hit of a generated ray tree: its path, `I_local`, `k_s` and `k_t` as the command line
/// writes them.
struct TreeNode {
    path: String,
    local: &'static str,
    ks: &'static str,
    kt: &'static str,
}

/// The weights `k_s`, `k_t` of a ray that is followed.
const WEIGHTS: [&str; 3] = ["0.5", "0.25", "0.2"];

const LOCALS: [&str; 9] = [
    "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9",
];

fn grow(r: &mut Rng, level: Difficulty, path: &str, nodes: &mut Vec<TreeNode>) {
    let depth = path.len();
    let max_depth = match level {
        Difficulty::WarmUp => 1,
        Difficulty::Exam => 2,
        Difficulty::Tricky => 3,
    };
    let leaf = depth == max_depth;
    let weight = |r: &mut Rng, p: (u64, u64)| -> &'static str {
        if r.chance(p.0, p.1) {
            WEIGHTS[r.below(3) as usize]
        } else {
            "0"
        }
    };
    let (ks, kt) = if depth == 0 {
        // The root reflects and usually transmits.
        (WEIGHTS[r.below(3) as usize], weight(r, (2, 3)))
    } else if leaf && level != Difficulty::Tricky {
        ("0", "0")
    } else {
        (weight(r, (1, 2)), weight(r, (1, 3)))
    };
    nodes.push(TreeNode {
        path: path.to_string(),
        local: LOCALS[r.below(9) as usize],
        ks,
        kt,
    });
    if leaf {
        return;
    }
    for (child, k) in [('r', ks), ('t', kt)] {
        // A ray with a weight hits something, or (on the harder levels sometimes) nothing
        // and brings the background.
        // The root's rays always hit, so that every tree has a second level.
        let misses = depth > 0 && level != Difficulty::WarmUp && r.chance(1, 4);
        if k != "0" && !misses {
            grow(r, level, &format!("{path}{child}"), nodes);
        }
    }
}

pub(super) fn ray_tree(r: &mut Rng, level: Difficulty) -> Generated {
    let mut nodes = Vec::new();
    grow(r, level, "", &mut nodes);
    let background = match level {
        Difficulty::Tricky => *r.pick(&["0.1", "0.2"]),
        _ => "0",
    };
    let mut rest = Vec::new();
    for n in &nodes {
        rest.push("--node".to_string());
        rest.push(format!("{}={},{},{}", n.path, n.local, n.ks, n.kt));
    }
    rest.push("--background".into());
    rest.push(background.into());
    let listing = nodes
        .iter()
        .map(|n| {
            let name = if n.path.is_empty() {
                "I".to_string()
            } else {
                format!("I_{}", n.path)
            };
            format!(
                "{name}: I_local = {}, k_s = {}, k_t = {}",
                n.local, n.ks, n.kt
            )
        })
        .collect::<Vec<_>>()
        .join("; ");
    Generated {
        argv: argv(Topic::RayTree, &rest),
        question: Message::new("trainer.q.ray_tree")
            .arg("nodes", listing)
            .arg("background", background),
    }
}

/// The questions of this chapter.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "trainer.q.point_in_polygon",
        "Is S = {s} inside the polygon {polygon}? Drop the axis of the largest normal component, move S to the origin and count the crossings of the edges with the positive x axis.",
        "Liegt S = {s} im Polygon {polygon}? Lassen Sie die Achse der betragsgrößten Komponente der Normalen weg, verschieben Sie S in den Ursprung und zählen Sie die Schnitte der Kanten mit der positiven x-Achse.",
    ),
    e(
        "trainer.q.slab",
        "Does the ray V + α·r with V = {v} and r = {r} hit the box {box}? Use the slab test: α_near and α_far for each axis, then α_min and α_max.",
        "Trifft der Strahl V + α·r mit V = {v} und r = {r} den Quader {box}? Verwenden Sie den Slab-Test: α_near und α_far je Achse, dann α_min und α_max.",
    ),
    e(
        "trainer.q.intersect.sphere",
        "Intersect the ray V + α·r with V = {v} and r = {r} with the sphere around C = {c} of radius R = {radius}: give a, b, c of the quadratic in α, its discriminant, the roots and the first hit point in front of V, or say that the ray misses.",
        "Schneiden Sie den Strahl V + α·r mit V = {v} und r = {r} mit der Kugel um C = {c} mit Radius R = {radius}: geben Sie a, b, c der quadratischen Gleichung in α, ihre Diskriminante, die Nullstellen und den ersten Schnittpunkt vor V an, oder dass der Strahl die Kugel verfehlt.",
    ),
    e(
        "trainer.q.ray_tree",
        "A ray tree with the hits {nodes} (I_r is the reflected ray's hit, I_t the transmitted one's, I_rt below I_r and so on). A ray with a weight that is not listed hits nothing and brings the background intensity {background}. Compute I = I_local + k_s·I_r + k_t·I_t from the leaves up.",
        "Ein Strahlbaum mit den Treffern {nodes} (I_r ist der Treffer des reflektierten Strahls, I_t der des transmittierten, I_rt liegt unter I_r usw.). Ein Strahl mit Gewicht, der nicht aufgeführt ist, trifft nichts und bringt die Hintergrundintensität {background}. Berechnen Sie I = I_local + k_s·I_r + k_t·I_t von den Blättern aufwärts.",
    ),
];
