//! The task generators: one per topic, each drawing hand-friendly numbers and the cases exams
//! love from a seeded [`Rng`]. A generator returns the `trace` command line that computes its
//! task (the replay contract of the `exam` command) and the question in words.

use super::rng::Rng;
use super::{Difficulty, Topic};
use crate::i18n::Message;

/// What a generator sets: the `trace …` arguments and the question.
#[derive(Debug, Clone, PartialEq)]
pub struct Generated {
    /// `["trace", "<topic>", "--flag", "value", …]`.
    pub argv: Vec<String>,
    /// The question, with its numbers as arguments.
    pub question: Message,
}

/// Draws a task of `topic` at `difficulty` from `rng`.
pub fn generate(topic: Topic, rng: &mut Rng, difficulty: Difficulty) -> Generated {
    match topic {
        Topic::Bresenham => bresenham(rng, difficulty),
        Topic::Scanline => scanline(rng, difficulty),
        Topic::ClipLine => clip_line(rng, difficulty),
        Topic::ClipPolygon => clip_polygon(rng, difficulty),
        Topic::ClipHomogeneous => clip_homogeneous(rng, difficulty),
        Topic::Wtv => wtv(rng, difficulty),
        Topic::Color => colour(rng, difficulty),
        Topic::Phong => phong(rng, difficulty),
        Topic::Vertex => vertex(rng, difficulty),
        Topic::Vector => super::generate_foundations::vector(rng, difficulty),
        Topic::Plane => super::generate_foundations::plane(rng, difficulty),
        Topic::Basis => super::generate_foundations::basis(rng, difficulty),
        Topic::Snell => super::generate_foundations::snell(rng, difficulty),
        Topic::Lens => super::generate_foundations::lens(rng, difficulty),
        Topic::Transform => super::generate_foundations::transform(rng, difficulty),
        Topic::SceneGraph => super::generate_foundations::scene_graph(rng, difficulty),
        Topic::PointInPolygon => super::generate_raytrace::point_in_polygon(rng, difficulty),
        Topic::Slab => super::generate_raytrace::slab(rng, difficulty),
        Topic::Intersect => super::generate_raytrace::intersect(rng, difficulty),
        Topic::RayTree => super::generate_raytrace::ray_tree(rng, difficulty),
        Topic::Texture => super::generate_texture::texture(rng, difficulty),
        Topic::CubeMap => super::generate_texture::cube_map(rng, difficulty),
        Topic::Mipmap => super::generate_texture::mipmap(rng, difficulty),
        Topic::Perspective => super::generate_texture::perspective(rng, difficulty),
        Topic::Rle => super::generate_storage::rle(rng, difficulty),
        Topic::Huffman => super::generate_storage::huffman(rng, difficulty),
        Topic::Blend => super::generate_storage::blend(rng, difficulty),
        Topic::Primitives => super::generate_storage::primitives(rng, difficulty),
    }
}

fn argv(topic: Topic, rest: &[&str]) -> Vec<String> {
    let mut v = vec!["trace".to_string(), topic.name().to_string()];
    v.extend(rest.iter().map(|s| (*s).to_string()));
    v
}

fn pair(p: [i64; 2]) -> String {
    format!("{},{}", p[0], p[1])
}

fn tuple_text(items: &[String]) -> String {
    format!("({})", items.join(", "))
}

fn points_arg(points: &[[i64; 2]]) -> String {
    points
        .iter()
        .map(|p| pair(*p))
        .collect::<Vec<_>>()
        .join(" ")
}

fn points_text(points: &[[i64; 2]]) -> String {
    points
        .iter()
        .enumerate()
        .map(|(i, p)| format!("P{} = ({}, {})", i + 1, p[0], p[1]))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A decimal of at most six places, trailing zeros dropped (the CLI's number grammar).
fn dec(x: f64) -> String {
    crate::value::format_decimal(x, 6)
}

fn rect_text(r: [i64; 4]) -> String {
    format!("[{}, {}] × [{}, {}]", r[0], r[2], r[1], r[3])
}

fn rect_arg(r: [i64; 4]) -> String {
    format!("{},{},{},{}", r[0], r[1], r[2], r[3])
}

// ---------------------------------------------------------------------------------------------
// Bresenham

/// Whether the midpoint algorithm meets a tie `d = 0` on the reduced line `(a, b)`,
/// `0 ≤ b ≤ a`.
pub(crate) fn has_tie(a: i64, b: i64) -> bool {
    let mut d = 2 * b - a;
    for _ in 0..a {
        if d == 0 {
            return true;
        }
        d += if d > 0 { 2 * (b - a) } else { 2 * b };
    }
    false
}

fn bresenham(r: &mut Rng, level: Difficulty) -> Generated {
    let octant = match level {
        Difficulty::WarmUp => 0,
        _ => r.below(8),
    };
    // 6–12 pixels: a major length of 5–11 steps.
    let a = r.range(5, 11);
    let want_tie = match level {
        Difficulty::WarmUp => None,
        Difficulty::Exam => Some(r.chance(1, 2)),
        Difficulty::Tricky => Some(true),
    };
    let mut b = r.range(1, a - 1);
    for _ in 0..64 {
        if want_tie.is_none_or(|w| w == has_tie(a, b)) {
            break;
        }
        b = r.range(1, a - 1);
    }
    let (dx, dy) = match octant {
        0 => (a, b),
        1 => (b, a),
        2 => (-b, a),
        3 => (-a, b),
        4 => (-a, -b),
        5 => (-b, -a),
        6 => (b, -a),
        _ => (a, -b),
    };
    let x0 = r.range(0, 4) + (-dx).max(0);
    let y0 = r.range(0, 4) + (-dy).max(0);
    let from = [x0, y0];
    let to = [x0 + dx, y0 + dy];
    let east_ties = level == Difficulty::Tricky && r.chance(1, 2);
    let (f, t) = (pair(from), pair(to));
    let mut rest = vec!["--from", f.as_str(), "--to", t.as_str()];
    if east_ties {
        rest.extend(["--ties", "e"]);
    }
    Generated {
        argv: argv(Topic::Bresenham, &rest),
        question: Message::new(if east_ties {
            "trainer.q.bresenham.e"
        } else {
            "trainer.q.bresenham"
        })
        .arg("p0", format!("({}, {})", from[0], from[1]))
        .arg("p1", format!("({}, {})", to[0], to[1])),
    }
}

// ---------------------------------------------------------------------------------------------
// Polygons on the integer grid

fn cross(o: [i64; 2], a: [i64; 2], b: [i64; 2]) -> i64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

fn on_segment(p: [i64; 2], a: [i64; 2], b: [i64; 2]) -> bool {
    cross(a, b, p) == 0
        && p[0] >= a[0].min(b[0])
        && p[0] <= a[0].max(b[0])
        && p[1] >= a[1].min(b[1])
        && p[1] <= a[1].max(b[1])
}

/// Whether the closed segments `ab` and `cd` meet (touching counts).
fn segments_meet(a: [i64; 2], b: [i64; 2], c: [i64; 2], d: [i64; 2]) -> bool {
    let d1 = cross(c, d, a).signum();
    let d2 = cross(c, d, b).signum();
    let d3 = cross(a, b, c).signum();
    let d4 = cross(a, b, d).signum();
    if d1 * d2 < 0 && d3 * d4 < 0 {
        return true;
    }
    on_segment(a, c, d) || on_segment(b, c, d) || on_segment(c, a, b) || on_segment(d, a, b)
}

/// A simple polygon: no two non-adjacent edges meet, no two adjacent edges are collinear, no
/// vertex repeats.
pub(crate) fn is_simple(p: &[[i64; 2]]) -> bool {
    let n = p.len();
    if n < 3 {
        return false;
    }
    for i in 0..n {
        for j in i + 1..n {
            if p[i] == p[j] {
                return false;
            }
        }
        if cross(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) == 0 {
            return false;
        }
    }
    for i in 0..n {
        for j in i + 1..n {
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if adjacent {
                continue;
            }
            if segments_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]) {
                return false;
            }
        }
    }
    true
}

/// Twice the signed area.
fn area2(p: &[[i64; 2]]) -> i64 {
    let n = p.len();
    (0..n)
        .map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1])
        .sum()
}

fn is_convex(p: &[[i64; 2]]) -> bool {
    let n = p.len();
    let signs: Vec<i64> = (0..n)
        .map(|i| cross(p[i], p[(i + 1) % n], p[(i + 2) % n]).signum())
        .collect();
    signs.iter().all(|s| *s > 0) || signs.iter().all(|s| *s < 0)
}

/// Sorts points by angle around their centroid, exactly (half-plane, then cross product), so
/// that the polygon through them is star-shaped.
fn sort_around_centroid(points: &mut [[i64; 2]]) {
    let n = points.len() as i64;
    let c = points
        .iter()
        .fold([0, 0], |acc, p| [acc[0] + p[0], acc[1] + p[1]]);
    let rel = |p: &[i64; 2]| [p[0] * n - c[0], p[1] * n - c[1]];
    let half = |v: [i64; 2]| i64::from(!(v[1] > 0 || (v[1] == 0 && v[0] > 0)));
    points.sort_by(|p, q| {
        let (u, v) = (rel(p), rel(q));
        half(u)
            .cmp(&half(v))
            .then_with(|| 0.cmp(&(u[0] * v[1] - u[1] * v[0])))
    });
}

/// How often the direction of travel in y changes sign around the polygon (horizontal edges
/// skipped): 2 for a y-monotone polygon, 4 or more when it has a second local minimum.
fn y_turns(p: &[[i64; 2]]) -> usize {
    let n = p.len();
    let dirs: Vec<i64> = (0..n)
        .map(|i| (p[(i + 1) % n][1] - p[i][1]).signum())
        .filter(|d| *d != 0)
        .collect();
    let m = dirs.len();
    (0..m).filter(|&i| dirs[i] != dirs[(i + 1) % m]).count()
}

fn has_horizontal_edge(p: &[[i64; 2]]) -> bool {
    let n = p.len();
    (0..n).any(|i| p[i][1] == p[(i + 1) % n][1])
}

fn random_polygon(
    r: &mut Rng,
    n: usize,
    x: (i64, i64),
    y: (i64, i64),
    accept: impl Fn(&[[i64; 2]]) -> bool,
) -> Vec<[i64; 2]> {
    let mut last = Vec::new();
    for _ in 0..4000 {
        let mut p: Vec<[i64; 2]> = (0..n)
            .map(|_| [r.range(x.0, x.1), r.range(y.0, y.1)])
            .collect();
        sort_around_centroid(&mut p);
        if !is_simple(&p) {
            continue;
        }
        if area2(&p) < 0 {
            p.reverse();
        }
        // Start at the lowest vertex (then leftmost), as a lecturer numbers them.
        let start = (0..n).min_by_key(|&i| (p[i][1], p[i][0])).unwrap_or(0);
        p.rotate_left(start);
        last.clone_from(&p);
        if accept(&p) {
            return p;
        }
    }
    last
}

// ---------------------------------------------------------------------------------------------
// Scanline

fn scanline(r: &mut Rng, level: Difficulty) -> Generated {
    let n = match level {
        Difficulty::WarmUp => 4,
        Difficulty::Exam => r.range(4, 5) as usize,
        Difficulty::Tricky => r.range(5, 6) as usize,
    };
    let want_turns = level != Difficulty::WarmUp && (level == Difficulty::Tricky || r.chance(1, 2));
    let want_horizontal = level == Difficulty::Tricky || (level == Difficulty::Exam && !want_turns);
    let polygon = random_polygon(r, n, (0, 10), (0, 8), |p| {
        area2(p) >= 24
            && (y_turns(p) >= 4) == want_turns
            && (!want_horizontal || has_horizontal_edge(p))
    });
    let closed = level == Difficulty::Tricky && r.chance(1, 2);
    let poly = points_arg(&polygon);
    let mut rest = vec!["--polygon", poly.as_str()];
    if closed {
        rest.extend(["--rule", "closed"]);
    }
    Generated {
        argv: argv(Topic::Scanline, &rest),
        question: Message::new(if closed {
            "trainer.q.scanline.closed"
        } else {
            "trainer.q.scanline"
        })
        .arg("polygon", points_text(&polygon)),
    }
}

// ---------------------------------------------------------------------------------------------
// Clipping

const WINDOWS: [[i64; 4]; 5] = [
    [0, 0, 8, 6],
    [1, 1, 9, 7],
    [-4, -3, 4, 3],
    [0, 0, 10, 8],
    [2, 1, 10, 7],
];

fn outcode(p: [i64; 2], w: [i64; 4]) -> u8 {
    u8::from(p[0] < w[0])
        | u8::from(p[0] > w[2]) << 1
        | u8::from(p[1] < w[1]) << 2
        | u8::from(p[1] > w[3]) << 3
}

/// Only the prime factors 2 and 5: `1/n` is a terminating decimal.
fn terminates(mut n: i64) -> bool {
    n = n.abs();
    if n == 0 {
        return true;
    }
    while n % 2 == 0 {
        n /= 2;
    }
    while n % 5 == 0 {
        n /= 5;
    }
    n == 1
}

/// The case of a segment against a window, as the clipping lessons name them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum LineCase {
    /// Both end points inside.
    Accept,
    /// Both outside one edge (a shared outcode bit).
    Reject,
    /// Both outside, no shared bit, and the segment misses the window.
    OutsideNotRejected,
    /// One end point inside.
    OneInside,
    /// Both outside, the segment crosses the window.
    Crosses,
    /// The segment only touches the window (at a corner or along nothing but a point).
    Touches,
}

/// The case of `p1 p2` against `w`, with exact integer arithmetic (Liang–Barsky's parameters
/// compared as fractions).
pub(crate) fn line_case(p1: [i64; 2], p2: [i64; 2], w: [i64; 4]) -> LineCase {
    let (o1, o2) = (outcode(p1, w), outcode(p2, w));
    if o1 | o2 == 0 {
        return LineCase::Accept;
    }
    if o1 & o2 != 0 {
        return LineCase::Reject;
    }
    if o1 == 0 || o2 == 0 {
        return LineCase::OneInside;
    }
    let (dx, dy) = (p2[0] - p1[0], p2[1] - p1[1]);
    // t_in = max of entering q/p, t_out = min of leaving, as fractions (num, den > 0).
    let mut t_in = (0i64, 1i64);
    let mut t_out = (1i64, 1i64);
    for (p, q) in [
        (-dx, p1[0] - w[0]),
        (dx, w[2] - p1[0]),
        (-dy, p1[1] - w[1]),
        (dy, w[3] - p1[1]),
    ] {
        if p == 0 {
            continue;
        }
        let t = if p < 0 { (-q, -p) } else { (q, p) };
        if p < 0 {
            if t.0 * t_in.1 > t_in.0 * t.1 {
                t_in = t;
            }
        } else if t.0 * t_out.1 < t_out.0 * t.1 {
            t_out = t;
        }
    }
    let (a, b) = (t_in.0 * t_out.1, t_out.0 * t_in.1);
    match a.cmp(&b) {
        std::cmp::Ordering::Less => LineCase::Crosses,
        std::cmp::Ordering::Equal => LineCase::Touches,
        std::cmp::Ordering::Greater => LineCase::OutsideNotRejected,
    }
}

fn clip_line(r: &mut Rng, level: Difficulty) -> Generated {
    let w = *r.pick(&WINDOWS);
    let cases: &[LineCase] = match level {
        Difficulty::WarmUp => &[LineCase::Accept, LineCase::Reject, LineCase::OneInside],
        Difficulty::Exam => &[
            LineCase::OneInside,
            LineCase::Crosses,
            LineCase::Crosses,
            LineCase::Reject,
            LineCase::OutsideNotRejected,
        ],
        Difficulty::Tricky => &[
            LineCase::OutsideNotRejected,
            LineCase::Touches,
            LineCase::Crosses,
        ],
    };
    let case = *r.pick(cases);
    let mut p1 = [w[0] - 1, w[1] - 1];
    let mut p2 = [w[2] + 1, w[3] + 1];
    for _ in 0..20_000 {
        let (a, b) = if case == LineCase::Touches {
            // Through a corner: the corner plus and minus multiples of one direction.
            let corner = [
                if r.chance(1, 2) { w[0] } else { w[2] },
                if r.chance(1, 2) { w[1] } else { w[3] },
            ];
            let d = [r.range(1, 2), r.range(1, 2)];
            let s = if (corner[0] == w[0]) == (corner[1] == w[1]) {
                -1
            } else {
                1
            };
            let (k1, k2) = (r.range(1, 3), r.range(1, 3));
            (
                [corner[0] + k1 * d[0], corner[1] + s * k1 * d[1]],
                [corner[0] - k2 * d[0], corner[1] - s * k2 * d[1]],
            )
        } else {
            (
                [r.range(w[0] - 5, w[2] + 5), r.range(w[1] - 5, w[3] + 5)],
                [r.range(w[0] - 5, w[2] + 5), r.range(w[1] - 5, w[3] + 5)],
            )
        };
        if a == b || line_case(a, b, w) != case {
            continue;
        }
        let nice = level == Difficulty::Tricky || {
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            terminates(dx) && terminates(dy)
        };
        if nice {
            p1 = a;
            p2 = b;
            break;
        }
    }
    let liang_barsky = match level {
        Difficulty::WarmUp => false,
        Difficulty::Exam => r.chance(1, 3),
        Difficulty::Tricky => r.chance(1, 2),
    };
    let (wa, fa, ta) = (rect_arg(w), pair(p1), pair(p2));
    let mut rest = vec![
        "--window",
        wa.as_str(),
        "--from",
        fa.as_str(),
        "--to",
        ta.as_str(),
    ];
    if liang_barsky {
        rest.extend(["--method", "liang-barsky"]);
    }
    Generated {
        argv: argv(Topic::ClipLine, &rest),
        question: Message::new(if liang_barsky {
            "trainer.q.clip_line.lb"
        } else {
            "trainer.q.clip_line"
        })
        .arg("p1", format!("({}, {})", p1[0], p1[1]))
        .arg("p2", format!("({}, {})", p2[0], p2[1]))
        .arg("window", rect_text(w)),
    }
}

fn inside(p: [i64; 2], w: [i64; 4]) -> bool {
    outcode(p, w) == 0
}

fn clip_polygon(r: &mut Rng, level: Difficulty) -> Generated {
    let w = *r.pick(&WINDOWS);
    let n = match level {
        Difficulty::WarmUp => 3,
        Difficulty::Exam => r.range(3, 4) as usize,
        Difficulty::Tricky => r.range(5, 6) as usize,
    };
    let concave = level == Difficulty::Tricky;
    let edges_nice = |p: &[[i64; 2]]| {
        (0..p.len()).all(|i| {
            let q = p[(i + 1) % p.len()];
            terminates(q[0] - p[i][0]) && terminates(q[1] - p[i][1])
        })
    };
    let polygon = random_polygon(r, n, (w[0] - 4, w[2] + 4), (w[1] - 4, w[3] + 4), |p| {
        let inside_count = p.iter().filter(|v| inside(**v, w)).count();
        let sides = [
            p.iter().any(|v| v[0] < w[0]),
            p.iter().any(|v| v[0] > w[2]),
            p.iter().any(|v| v[1] < w[1]),
            p.iter().any(|v| v[1] > w[3]),
        ]
        .iter()
        .filter(|s| **s)
        .count();
        let wanted = match level {
            Difficulty::WarmUp => inside_count == 2 && sides == 1,
            Difficulty::Exam => inside_count >= 1 && inside_count < p.len() && sides >= 2,
            Difficulty::Tricky => sides >= 2 && inside_count < p.len(),
        };
        wanted && is_convex(p) != concave && (level == Difficulty::Tricky || edges_nice(p))
    });
    let (wa, pa) = (rect_arg(w), points_arg(&polygon));
    Generated {
        argv: argv(
            Topic::ClipPolygon,
            &["--window", wa.as_str(), "--polygon", pa.as_str()],
        ),
        question: Message::new("trainer.q.clip_polygon")
            .arg("polygon", points_text(&polygon))
            .arg("window", rect_text(w)),
    }
}

fn point4_arg(p: [i64; 4]) -> String {
    format!("{},{},{},{}", p[0], p[1], p[2], p[3])
}

fn point4_text(p: [i64; 4]) -> String {
    format!("({}, {}, {}, {})", p[0], p[1], p[2], p[3])
}

fn inside4(p: [i64; 4]) -> bool {
    p[..3].iter().all(|c| -p[3] <= *c && *c <= p[3])
}

fn clip_homogeneous(r: &mut Rng, level: Difficulty) -> Generated {
    let point = |r: &mut Rng, w: i64| {
        let s = w.abs() + 2;
        [r.range(-s, s), r.range(-s, s), r.range(-s, s), w]
    };
    let (flag, primitive, points): (&str, &str, Vec<[i64; 4]>) = match level {
        Difficulty::WarmUp => {
            let w = r.range(1, 4);
            ("--point", "trainer.prim.point", vec![point(r, w)])
        }
        Difficulty::Exam => {
            let mut seg = vec![point(r, 1), point(r, 2)];
            for _ in 0..1000 {
                let (w1, w2) = (r.range(1, 4), r.range(1, 4));
                seg = vec![point(r, w1), point(r, w2)];
                if inside4(seg[0]) != inside4(seg[1]) || (!inside4(seg[0]) && r.chance(1, 3)) {
                    break;
                }
            }
            ("--segment", "trainer.prim.segment", seg)
        }
        Difficulty::Tricky => {
            if r.chance(1, 3) {
                let w = -r.range(1, 3);
                ("--point", "trainer.prim.point", vec![point(r, w)])
            } else {
                let (w1, w2) = (r.range(1, 3), -r.range(1, 3));
                (
                    "--segment",
                    "trainer.prim.segment",
                    vec![point(r, w1), point(r, w2)],
                )
            }
        }
    };
    let arg = points
        .iter()
        .map(|p| point4_arg(*p))
        .collect::<Vec<_>>()
        .join(" ");
    let text = points
        .iter()
        .map(|p| point4_text(*p))
        .collect::<Vec<_>>()
        .join(", ");
    Generated {
        argv: argv(Topic::ClipHomogeneous, &[flag, arg.as_str()]),
        question: Message::new("trainer.q.clip_homogeneous")
            .arg("primitive", primitive)
            .arg("points", text),
    }
}

// ---------------------------------------------------------------------------------------------
// Window to viewport

fn wtv(r: &mut Rng, level: Difficulty) -> Generated {
    const WINDOWS: [[i64; 4]; 5] = [
        [0, 0, 4, 3],
        [-2, -1, 2, 1],
        [0, 0, 10, 5],
        [-1, -1, 1, 1],
        [1, 1, 5, 4],
    ];
    const VIEWPORTS: [[i64; 4]; 5] = [
        [0, 0, 800, 600],
        [100, 50, 500, 350],
        [0, 0, 640, 480],
        [0, 0, 300, 200],
        [20, 10, 220, 160],
    ];
    let w = *r.pick(&WINDOWS);
    let v = *r.pick(&VIEWPORTS);
    let count = match level {
        Difficulty::WarmUp => 1,
        Difficulty::Exam => 2,
        Difficulty::Tricky => 3,
    };
    // Points on a grid of halves; in a tricky task the last may lie outside the window.
    let mut points = Vec::new();
    for i in 0..count {
        let outside = level == Difficulty::Tricky && i == count - 1;
        let m = if outside { 2 } else { 0 };
        let x2 = r.range(2 * w[0] - m, 2 * w[2] + m);
        let y2 = r.range(2 * w[1] - m, 2 * w[3] + m);
        points.push([x2, y2]);
    }
    let half = |n: i64| {
        if n % 2 == 0 {
            (n / 2).to_string()
        } else {
            format!("{n}/2")
        }
    };
    let down = match level {
        Difficulty::WarmUp => false,
        Difficulty::Exam => r.chance(1, 2),
        Difficulty::Tricky => true,
    };
    let letterbox = level == Difficulty::Tricky && r.chance(1, 2);
    let (wa, va) = (rect_arg(w), rect_arg(v));
    let mut rest: Vec<String> = vec!["--window".into(), wa, "--viewport".into(), va];
    for p in &points {
        rest.push("--point".into());
        rest.push(format!("{},{}", half(p[0]), half(p[1])));
    }
    if down {
        rest.extend(["--y-axis".into(), "down".into()]);
    }
    if letterbox {
        rest.push("--letterbox".into());
    }
    let refs: Vec<&str> = rest.iter().map(String::as_str).collect();
    let text = points
        .iter()
        .enumerate()
        .map(|(i, p)| format!("P{} = ({}, {})", i + 1, half(p[0]), half(p[1])))
        .collect::<Vec<_>>()
        .join(", ");
    let key = match (down, letterbox) {
        (false, _) => "trainer.q.wtv.up",
        (true, false) => "trainer.q.wtv.down",
        (true, true) => "trainer.q.wtv.letterbox",
    };
    Generated {
        argv: argv(Topic::Wtv, &refs),
        question: Message::new(key)
            .arg("points", text)
            .arg("window", rect_text(w))
            .arg("viewport", rect_text(v)),
    }
}

// ---------------------------------------------------------------------------------------------
// Colour

/// The course's XYZ → CIE RGB matrix rounded to two places, as an exam hands it out.
const ROUNDED_XYZ_TO_RGB: [f64; 9] = [2.36, -0.90, -0.47, -0.52, 1.43, 0.09, 0.01, -0.01, 1.01];

fn tenths(r: &mut Rng, lo: i64, hi: i64) -> f64 {
    r.range(lo, hi) as f64 / 10.0
}

fn colour(r: &mut Rng, level: Difficulty) -> Generated {
    #[derive(Clone, Copy, PartialEq)]
    enum Kind {
        RgbToCmy,
        RgbToCmyk,
        RgbToHls,
        GreyToHls,
        HlsToRgb,
        RgbToHsv,
        HsvToRgb,
        XyzToRgb,
    }
    let kinds: &[Kind] = match level {
        Difficulty::WarmUp => &[Kind::RgbToCmy, Kind::RgbToCmyk, Kind::RgbToHls],
        Difficulty::Exam => &[
            Kind::RgbToHls,
            Kind::HlsToRgb,
            Kind::RgbToHsv,
            Kind::XyzToRgb,
            Kind::RgbToCmyk,
        ],
        Difficulty::Tricky => &[
            Kind::GreyToHls,
            Kind::HlsToRgb,
            Kind::HsvToRgb,
            Kind::XyzToRgb,
        ],
    };
    let kind = *r.pick(kinds);
    let rgb = |r: &mut Rng| {
        // Three different tenths, so that max, min and the hue sector are clear.
        loop {
            let c = [r.range(0, 10), r.range(0, 10), r.range(0, 10)];
            if c[0] != c[1] && c[1] != c[2] && c[0] != c[2] {
                return c.map(|t| t as f64 / 10.0);
            }
        }
    };
    let (from, to, value, matrix): (&str, &str, Vec<f64>, bool) = match kind {
        Kind::RgbToCmy => ("rgb", "cmy", rgb(r).to_vec(), false),
        Kind::RgbToCmyk => ("rgb", "cmyk", rgb(r).to_vec(), false),
        Kind::RgbToHls => {
            let mut c = rgb(r);
            if level != Difficulty::WarmUp && r.chance(1, 2) {
                // L > 0.5: the other case of S.
                while (c.iter().copied().fold(0.0, f64::max)
                    + c.iter().copied().fold(1.0, f64::min))
                    <= 1.0
                {
                    c = rgb(r);
                }
            }
            ("rgb", "hls", c.to_vec(), false)
        }
        Kind::GreyToHls => {
            let g = tenths(r, 1, 9);
            ("rgb", "hls", vec![g, g, g], false)
        }
        Kind::HlsToRgb => {
            let h = if level == Difficulty::Tricky {
                *r.pick(&[330.0, 345.0, 15.0, 300.0])
            } else {
                (r.range(0, 11) * 30) as f64
            };
            let l = tenths(r, 2, 8);
            let s = tenths(r, 2, 10);
            ("hls", "rgb", vec![h, l, s], false)
        }
        Kind::RgbToHsv => ("rgb", "hsv", rgb(r).to_vec(), false),
        Kind::HsvToRgb => {
            let h = (r.range(0, 23) * 15) as f64;
            (
                "hsv",
                "rgb",
                vec![h, tenths(r, 2, 10), tenths(r, 2, 10)],
                false,
            )
        }
        Kind::XyzToRgb => {
            let m = ROUNDED_XYZ_TO_RGB;
            let mut xyz = vec![0.5, 0.5, 0.5];
            for _ in 0..1000 {
                let c = [tenths(r, 1, 9), tenths(r, 1, 9), tenths(r, 1, 9)];
                let ok = (0..3).all(|i| {
                    let v = m[3 * i] * c[0] + m[3 * i + 1] * c[1] + m[3 * i + 2] * c[2];
                    (0.0..=1.0).contains(&v)
                });
                if ok {
                    xyz = c.to_vec();
                    break;
                }
            }
            ("xyz", "rgb", xyz, true)
        }
    };
    let value_arg = value.iter().map(|x| dec(*x)).collect::<Vec<_>>().join(",");
    let mut rest: Vec<String> = vec![
        "--from".into(),
        from.into(),
        "--to".into(),
        to.into(),
        "--value".into(),
        value_arg,
    ];
    if matrix {
        rest.push("--matrix".into());
        rest.push(
            ROUNDED_XYZ_TO_RGB
                .iter()
                .map(|x| dec(*x))
                .collect::<Vec<_>>()
                .join(","),
        );
    }
    let refs: Vec<&str> = rest.iter().map(String::as_str).collect();
    let value_text = tuple_text(&value.iter().map(|x| dec(*x)).collect::<Vec<_>>());
    let mut q = Message::new(if matrix {
        "trainer.q.colour.matrix"
    } else {
        "trainer.q.colour"
    })
    .arg("from", from.to_uppercase())
    .arg("to", to.to_uppercase())
    .arg("value", value_text);
    if matrix {
        let rows: Vec<String> = (0..3)
            .map(|i| {
                tuple_text(
                    &ROUNDED_XYZ_TO_RGB[3 * i..3 * i + 3]
                        .iter()
                        .map(|x| dec(*x))
                        .collect::<Vec<_>>(),
                )
            })
            .collect();
        q = q.arg("matrix", rows.join(", "));
    }
    Generated {
        argv: argv(Topic::Color, &refs),
        question: q,
    }
}

// ---------------------------------------------------------------------------------------------
// Phong

/// Integer vectors of integer length: hand-friendly directions.
const PYTHAGOREAN: [[i64; 3]; 12] = [
    [3, 0, 4],
    [0, 3, 4],
    [4, 0, 3],
    [0, 4, 3],
    [2, 1, 2],
    [1, 2, 2],
    [2, 2, 1],
    [-2, 1, 2],
    [1, -2, 2],
    [-3, 0, 4],
    [0, 0, 2],
    [2, 3, 6],
];

fn vec3_arg(v: [i64; 3]) -> String {
    format!("{},{},{}", v[0], v[1], v[2])
}

fn vec3_text(v: [i64; 3]) -> String {
    format!("({}, {}, {})", v[0], v[1], v[2])
}

fn phong(r: &mut Rng, level: Difficulty) -> Generated {
    let p = [r.range(0, 2), r.range(0, 2), 0];
    let normal = *r.pick(&[[0, 0, 1], [0, 0, 2], [0, 0, 3]]);
    let behind = level == Difficulty::Tricky && r.chance(1, 2);
    let mut l = *r.pick(&PYTHAGOREAN);
    let mut v = *r.pick(&PYTHAGOREAN);
    if behind {
        l[2] = -l[2].abs();
    } else {
        l[2] = l[2].abs();
    }
    v[2] = v[2].abs();
    let light = [p[0] + l[0], p[1] + l[1], p[2] + l[2]];
    let viewer = [p[0] + v[0], p[1] + v[1], p[2] + v[2]];
    let ka = dec(r.range(1, 2) as f64 / 10.0);
    let kd = dec(r.range(4, 6) as f64 / 10.0);
    let ks = dec(r.range(2, 5) as f64 / 10.0);
    let shininess = match level {
        Difficulty::WarmUp => r.range(1, 2),
        _ => r.range(1, 4),
    }
    .to_string();
    let (la, ld) = match level {
        Difficulty::WarmUp => ("1".to_string(), "1".to_string()),
        _ => (
            dec(r.range(5, 10) as f64 / 10.0),
            dec(r.range(8, 10) as f64 / 10.0),
        ),
    };
    let keep = behind && r.chance(1, 2);
    // A second light in some exam and tricky tasks, always in front of the surface (drawn
    // last, so the rest of a seed's task stays as it was).
    let second = (level != Difficulty::WarmUp && r.chance(1, 3)).then(|| {
        let mut l2 = *r.pick(&PYTHAGOREAN);
        l2[2] = l2[2].abs();
        if l2 == l {
            // A quarter turn about the normal; an axis direction gives way to (2, 1, 2).
            l2 = [-l2[1], l2[0], l2[2]];
            if l2 == l {
                l2 = [2, 1, 2];
            }
        }
        [p[0] + l2[0], p[1] + l2[1], p[2] + l2[2]]
    });
    let l2a = second.map(vec3_arg);
    let (pa, na, la_, va) = (
        vec3_arg(p),
        vec3_arg(normal),
        vec3_arg(light),
        vec3_arg(viewer),
    );
    let mut rest: Vec<&str> = vec![
        "--point",
        pa.as_str(),
        "--normal",
        na.as_str(),
        "--light",
        la_.as_str(),
        "--viewer",
        va.as_str(),
        "--ka",
        ka.as_str(),
        "--kd",
        kd.as_str(),
        "--ks",
        ks.as_str(),
        "--shininess",
        shininess.as_str(),
        "--la",
        la.as_str(),
        "--ld",
        ld.as_str(),
        "--ls",
        ld.as_str(),
    ];
    if let Some(l2) = &l2a {
        rest.extend(["--light", l2.as_str()]);
    }
    if keep {
        rest.push("--keep-unlit-specular");
    }
    Generated {
        argv: argv(Topic::Phong, &rest),
        question: Message::new(if keep {
            "trainer.q.phong.keep"
        } else {
            "trainer.q.phong"
        })
        .arg("p", vec3_text(p))
        .arg("n", vec3_text(normal))
        .arg(
            "lights",
            if second.is_some() {
                "trainer.q.light2"
            } else {
                "trainer.q.light1"
            },
        )
        .arg("l", vec3_text(light))
        .arg("l2", second.map(vec3_text).unwrap_or_default())
        .arg("v", vec3_text(viewer))
        .arg("ka", ka.clone())
        .arg("kd", kd.clone())
        .arg("ks", ks.clone())
        .arg("shininess", shininess.clone())
        .arg("la", la.clone())
        .arg("ld", ld.clone()),
    }
}

// ---------------------------------------------------------------------------------------------
// Vertex through T_V and T_P

fn vertex(r: &mut Rng, level: Difficulty) -> Generated {
    let d = *r.pick(&[2, 4, 5]);
    let eye = match level {
        Difficulty::Tricky if r.chance(1, 2) => [d, 0, 0],
        _ => [0, 0, d],
    };
    let far = *r.pick(&[3, 5, 9]);
    let viewport = *r.pick(&[[200, 200], [400, 200], [100, 100]]);
    // A point in front of the eye, inside the 90° frustum: distance from the eye along the
    // view direction in [1, far), the other two coordinates at most that distance.
    let depth = r.range(2, far - 1);
    let s = (depth * viewport[1] / viewport[0]).max(1);
    let (mut a, mut b) = (r.range(-s, s), r.range(-depth, depth));
    if a == 0 && b == 0 {
        // A point on the axis teaches nothing about the division by w.
        a = 1;
        b = -1;
    }
    let point = if eye[0] != 0 {
        [d - depth, b, a]
    } else {
        [a, b, d - depth]
    };
    let orthographic = level == Difficulty::Tricky && r.chance(1, 3);
    let (pa, ea) = (vec3_arg(point), vec3_arg(eye));
    let fa = far.to_string();
    let va = format!("{},{}", viewport[0], viewport[1]);
    let mut rest = vec![
        "--point",
        pa.as_str(),
        "--eye",
        ea.as_str(),
        "--target",
        "0,0,0",
        "--up",
        "0,1,0",
        "--fovy",
        "90",
        "--near",
        "1",
        "--far",
        fa.as_str(),
        "--viewport",
        va.as_str(),
    ];
    if orthographic {
        rest.extend(["--projection", "orthographic"]);
    }
    Generated {
        argv: argv(Topic::Vertex, &rest),
        question: Message::new(if orthographic {
            "trainer.q.vertex.ortho"
        } else {
            "trainer.q.vertex"
        })
        .arg("p", vec3_text(point))
        .arg("eye", vec3_text(eye))
        .arg("far", far)
        .arg("w", viewport[0])
        .arg("h", viewport[1]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ties_by_hand() {
        // (0,0)–(4,2): d = 0, then 0 − 4 … a tie at the first step.
        assert!(has_tie(4, 2));
        // (0,0)–(5,2): d = −1, 3, −3, 1, −5: no tie.
        assert!(!has_tie(5, 2));
        // (0,0)–(8,3): d = −2, 4, −6, 0: a tie at the fourth step.
        assert!(has_tie(8, 3));
    }

    #[test]
    fn line_cases_by_hand() {
        let w = [0, 0, 8, 6];
        assert_eq!(line_case([1, 1], [7, 5], w), LineCase::Accept);
        assert_eq!(line_case([-3, 1], [-1, 5], w), LineCase::Reject);
        assert_eq!(line_case([4, 3], [12, 3], w), LineCase::OneInside);
        assert_eq!(line_case([-2, 3], [10, 3], w), LineCase::Crosses);
        // Past the corner (0, 6): from (−2, 5) to (1, 9) the line x − … misses the window.
        assert_eq!(line_case([-2, 5], [1, 9], w), LineCase::OutsideNotRejected);
        // Through the corner (8, 6) only.
        assert_eq!(line_case([7, 7], [9, 5], w), LineCase::Touches);
    }

    #[test]
    fn simple_polygons_by_hand() {
        assert!(is_simple(&[[0, 0], [4, 0], [4, 3], [0, 3]]));
        // Bow tie.
        assert!(!is_simple(&[[0, 0], [4, 3], [4, 0], [0, 3]]));
        // A vertex on a non-adjacent edge.
        assert!(!is_simple(&[[0, 0], [4, 0], [2, 0], [2, 3]]));
        assert!(!is_convex(&[[0, 0], [4, 0], [2, 1], [2, 3]]));
        assert_eq!(y_turns(&[[0, 0], [4, 0], [4, 3], [0, 3]]), 2);
        assert_eq!(y_turns(&[[0, 0], [2, 3], [4, 0], [4, 5], [0, 5]]), 4);
    }
}
