//! The task generators of the chapter "Foundations and transformations": vectors, planes, the
//! change of basis, refraction, the thin lens and a composed transformation, with numbers a
//! student can work by hand.

use super::generate::Generated;
use super::rng::Rng;
use super::{Difficulty, Topic};
use crate::i18n::{Entry, Message, e};

fn argv(topic: Topic, rest: &[&str]) -> Vec<String> {
    let mut v = vec!["trace".to_string(), topic.name().to_string()];
    v.extend(rest.iter().map(|s| (*s).to_string()));
    v
}

fn arg(v: &[i64]) -> String {
    v.iter().map(i64::to_string).collect::<Vec<_>>().join(",")
}

fn text(v: &[i64]) -> String {
    format!(
        "({})",
        v.iter().map(i64::to_string).collect::<Vec<_>>().join(", ")
    )
}

fn dec(x: f64) -> String {
    crate::value::format_decimal(x, 6)
}

fn small_vec(r: &mut Rng, lo: i64, hi: i64) -> [i64; 3] {
    loop {
        let v = [r.range(lo, hi), r.range(lo, hi), r.range(lo, hi)];
        if v != [0, 0, 0] {
            return v;
        }
    }
}

fn cross(a: [i64; 3], b: [i64; 3]) -> [i64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Vectors whose lengths are whole numbers.
const WHOLE_LENGTH: [[i64; 3]; 8] = [
    [1, 2, 2],
    [2, 1, 2],
    [2, 2, 1],
    [3, 0, 4],
    [0, 4, 3],
    [2, 3, 6],
    [0, 0, 2],
    [1, 4, 8],
];

/// Pairs with an angle of 45°, 60°, 90°, 120° or 135° between them.
const NICE_ANGLES: [([i64; 3], [i64; 3]); 6] = [
    ([1, 0, 0], [1, 1, 0]),
    ([1, 1, 0], [0, 1, 1]),
    ([1, 0, 1], [0, 1, 0]),
    ([1, 1, 0], [-1, 0, 1]),
    ([1, 2, 2], [2, 1, -2]),
    ([1, 0, 0], [-1, 0, 1]),
];

/// A permutation and sign change applied to both vectors keeps their angle.
fn shuffle(r: &mut Rng, a: [i64; 3], b: [i64; 3]) -> ([i64; 3], [i64; 3]) {
    let perms = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let p = *r.pick(&perms);
    let s = [
        if r.chance(1, 2) { 1 } else { -1 },
        if r.chance(1, 2) { 1 } else { -1 },
        if r.chance(1, 2) { 1 } else { -1 },
    ];
    let k = r.range(1, 2);
    let f = |v: [i64; 3], k: i64| [0, 1, 2].map(|i| s[i] * v[p[i]] * k);
    (f(a, 1), f(b, k))
}

pub(super) fn vector(r: &mut Rng, level: Difficulty) -> Generated {
    let op = match level {
        Difficulty::WarmUp => *r.pick(&["dot", "cross"]),
        Difficulty::Exam => *r.pick(&["dot", "cross", "angle", "area"]),
        Difficulty::Tricky => *r.pick(&["angle", "reflect", "independent"]),
    };
    let (mut rest, question) = match op {
        "angle" => {
            let (a, b) = *r.pick(&NICE_ANGLES);
            let (u, v) = shuffle(r, a, b);
            (
                vec!["--u".into(), arg(&u), "--v".into(), arg(&v)],
                Message::new("trainer.q.vector.angle")
                    .arg("u", text(&u))
                    .arg("v", text(&v)),
            )
        }
        "reflect" => {
            let v = small_vec(r, -3, 3);
            let n = *r.pick(&WHOLE_LENGTH);
            (
                vec!["--v".into(), arg(&v), "--n".into(), arg(&n)],
                Message::new("trainer.q.vector.reflect")
                    .arg("v", text(&v))
                    .arg("n", text(&n)),
            )
        }
        "independent" => {
            let u = small_vec(r, -2, 2);
            let mut v = small_vec(r, -2, 2);
            if cross(u, v) == [0, 0, 0] {
                v = [u[1] + 1, u[2], u[0] + 1];
            }
            let w = if r.chance(1, 2) {
                let (a, b) = (r.range(-2, 2), r.range(1, 2));
                [0, 1, 2].map(|i| a * u[i] + b * v[i])
            } else {
                small_vec(r, -2, 2)
            };
            (
                vec![
                    "--u".into(),
                    arg(&u),
                    "--v".into(),
                    arg(&v),
                    "--w".into(),
                    arg(&w),
                ],
                Message::new("trainer.q.vector.independent")
                    .arg("u", text(&u))
                    .arg("v", text(&v))
                    .arg("w", text(&w)),
            )
        }
        _ => {
            let u = small_vec(r, -4, 4);
            let v = small_vec(r, -4, 4);
            (
                vec!["--u".into(), arg(&u), "--v".into(), arg(&v)],
                Message::new(match op {
                    "dot" => "trainer.q.vector.dot",
                    "cross" => "trainer.q.vector.cross",
                    _ => "trainer.q.vector.area",
                })
                .arg("u", text(&u))
                .arg("v", text(&v)),
            )
        }
    };
    rest.insert(0, op.to_string());
    rest.insert(0, "--op".into());
    let refs: Vec<&str> = rest.iter().map(String::as_str).collect();
    Generated {
        argv: argv(Topic::Vector, &refs),
        question,
    }
}

pub(super) fn plane(r: &mut Rng, level: Difficulty) -> Generated {
    let form = match level {
        Difficulty::WarmUp => 0,
        Difficulty::Exam => r.below(2),
        Difficulty::Tricky => r.below(3),
    };
    let p = [r.range(-2, 3), r.range(-2, 3), r.range(-2, 3)];
    match form {
        0 => {
            let r1 = small_vec(r, -2, 2);
            let mut r2 = small_vec(r, -2, 2);
            if cross(r1, r2) == [0, 0, 0] {
                r2 = [r1[1], r1[2] + 1, r1[0] - 1];
            }
            if cross(r1, r2) == [0, 0, 0] {
                r2 = [1, 0, 0];
            }
            if cross(r1, r2) == [0, 0, 0] {
                r2 = [0, 1, 0];
            }
            let (pa, a1, a2) = (arg(&p), arg(&r1), arg(&r2));
            Generated {
                argv: argv(Topic::Plane, &["--point", &pa, "--r1", &a1, "--r2", &a2]),
                question: Message::new("trainer.q.plane.parametric")
                    .arg("p", text(&p))
                    .arg("r1", text(&r1))
                    .arg("r2", text(&r2)),
            }
        }
        1 => {
            let mut n = *r.pick(&WHOLE_LENGTH);
            if r.chance(1, 2) {
                n[0] = -n[0];
            }
            let (pa, na) = (arg(&p), arg(&n));
            Generated {
                argv: argv(Topic::Plane, &["--point", &pa, "--normal", &na]),
                question: Message::new("trainer.q.plane.point_normal")
                    .arg("p", text(&p))
                    .arg("n", text(&n)),
            }
        }
        _ => {
            let n = *r.pick(&WHOLE_LENGTH);
            let d = r.range(-6, 9);
            let (na, da) = (arg(&n), d.to_string());
            Generated {
                argv: argv(Topic::Plane, &["--normal", &na, "--d", &da]),
                question: Message::new("trainer.q.plane.hesse")
                    .arg("n", text(&n))
                    .arg("d", d),
            }
        }
    }
}

fn det2(m: [[i64; 2]; 2]) -> i64 {
    m[0][0] * m[1][1] - m[0][1] * m[1][0]
}

fn det3(c: [[i64; 3]; 3]) -> i64 {
    let x = cross(c[1], c[2]);
    c[0][0] * x[0] + c[0][1] * x[1] + c[0][2] * x[2]
}

pub(super) fn basis(r: &mut Rng, level: Difficulty) -> Generated {
    let join = |vs: &[Vec<i64>]| vs.iter().map(|v| arg(v)).collect::<Vec<_>>().join(";");
    let show = |vs: &[Vec<i64>]| vs.iter().map(|v| text(v)).collect::<Vec<_>>().join(", ");
    let (from, to) = if level == Difficulty::Tricky && r.chance(1, 2) {
        // 3D: B′ with det ±1 or ±2, B any basis.
        let mut to;
        loop {
            to = [
                small_vec(r, -1, 1),
                small_vec(r, -1, 1),
                small_vec(r, -1, 1),
            ];
            if matches!(det3(to).abs(), 1 | 2) {
                break;
            }
        }
        let mut from;
        loop {
            from = [
                small_vec(r, -2, 2),
                small_vec(r, -2, 2),
                small_vec(r, -2, 2),
            ];
            if det3(from) != 0 {
                break;
            }
        }
        (
            from.iter().map(|v| v.to_vec()).collect::<Vec<_>>(),
            to.iter().map(|v| v.to_vec()).collect::<Vec<_>>(),
        )
    } else {
        let wanted: &[i64] = match level {
            Difficulty::WarmUp => &[1],
            _ => &[1, 2],
        };
        let mut to;
        loop {
            to = [
                [r.range(-2, 2), r.range(-2, 2)],
                [r.range(-2, 2), r.range(-2, 2)],
            ];
            if wanted.contains(&det2(to).abs()) {
                break;
            }
        }
        let mut from;
        loop {
            from = [
                [r.range(-3, 3), r.range(-3, 3)],
                [r.range(-3, 3), r.range(-3, 3)],
            ];
            if det2(from) != 0 {
                break;
            }
        }
        (
            from.iter().map(|v| v.to_vec()).collect::<Vec<_>>(),
            to.iter().map(|v| v.to_vec()).collect::<Vec<_>>(),
        )
    };
    let (fa, ta) = (join(&from), join(&to));
    Generated {
        argv: argv(Topic::Basis, &["--from", &fa, "--to", &ta]),
        question: Message::new("trainer.q.basis")
            .arg("from", show(&from))
            .arg("to", show(&to)),
    }
}

/// Air, water, glass, flint glass.
const INDICES: [f64; 4] = [1.0, 1.333, 1.5, 1.62];

pub(super) fn snell(r: &mut Rng, level: Difficulty) -> Generated {
    let tir = match level {
        Difficulty::WarmUp => false,
        Difficulty::Exam => r.chance(1, 2),
        Difficulty::Tricky => r.chance(3, 4),
    };
    let (n1, n2, angle) = if tir {
        // From a denser medium, beyond the critical angle.
        let i = r.range(1, 3) as usize;
        let j = r.range(0, i as i64 - 1) as usize;
        let (n1, n2) = (INDICES[i], INDICES[j]);
        let critical = (n2 / n1).asin().to_degrees();
        let lo = (critical / 5.0).floor() as i64 + 1;
        (n1, n2, 5 * r.range(lo, 17))
    } else if level == Difficulty::WarmUp || r.chance(1, 2) {
        // Into a denser medium: always refracted.
        let i = r.range(0, 2) as usize;
        let j = r.range(i as i64 + 1, 3) as usize;
        (INDICES[i], INDICES[j], 5 * r.range(2, 16))
    } else {
        // Into a thinner medium below the critical angle.
        let i = r.range(1, 3) as usize;
        let j = r.range(0, i as i64 - 1) as usize;
        let (n1, n2) = (INDICES[i], INDICES[j]);
        let critical = (n2 / n1).asin().to_degrees();
        let hi = ((critical - 1.0) / 5.0).floor() as i64;
        (n1, n2, 5 * r.range(1, hi.max(1)))
    };
    let (a1, a2, aa) = (dec(n1), dec(n2), angle.to_string());
    Generated {
        argv: argv(Topic::Snell, &["--n1", &a1, "--n2", &a2, "--angle", &aa]),
        question: Message::new("trainer.q.snell")
            .arg("n1", a1.clone())
            .arg("n2", a2.clone())
            .arg("angle", angle),
    }
}

pub(super) fn lens(r: &mut Rng, level: Difficulty) -> Generated {
    let f = r.range(1, 6);
    let g = match level {
        Difficulty::WarmUp => f + r.range(1, 6),
        Difficulty::Exam => {
            if r.chance(1, 4) {
                r.range(1, f.max(2) - 1).min(f - 1).max(1)
            } else {
                f + r.range(1, 8)
            }
        }
        Difficulty::Tricky => {
            if r.chance(1, 2) {
                f + r.range(1, 8)
            } else {
                r.range(1, 10)
            }
        }
    };
    let f = if level == Difficulty::Tricky && r.chance(1, 3) {
        -f
    } else {
        f
    };
    // g = f has no image: move the object a little.
    let g = if g == f || g <= 0 { f.abs() + 1 } else { g };
    let (fa, ga) = (f.to_string(), g.to_string());
    Generated {
        argv: argv(Topic::Lens, &["--focal", &fa, "--object", &ga]),
        question: Message::new("trainer.q.lens").arg("f", f).arg("g", g),
    }
}

pub(super) fn transform(r: &mut Rng, level: Difficulty) -> Generated {
    let count = match level {
        Difficulty::WarmUp => 2,
        _ => 3,
    };
    let mut ops: Vec<String> = Vec::new();
    for _ in 0..count {
        let kind = r.below(if level == Difficulty::Tricky { 4 } else { 3 });
        ops.push(match kind {
            0 => format!(
                "T({},{},{})",
                r.range(-3, 3),
                r.range(-3, 3),
                r.range(-3, 3)
            ),
            1 => format!("S({},{},{})", r.range(1, 3), r.range(1, 3), r.range(1, 3)),
            2 => format!(
                "{}({})",
                r.pick(&["Rx", "Ry", "Rz"]),
                r.pick(&[90, 180, -90, 270])
            ),
            _ => (*r.pick(&[
                "R(0,0,1,90)",
                "R(1,0,0,-90)",
                "R(0,1,0,180)",
                "R(1,1,1,120)",
            ]))
            .to_string(),
        });
    }
    let mut p = vec![r.range(-2, 3), r.range(-2, 3), r.range(-2, 3)];
    let vector = level == Difficulty::Tricky && r.chance(1, 3);
    p.push(i64::from(!vector));
    let (oa, pa) = (ops.join(" "), arg(&p));
    Generated {
        argv: argv(Topic::Transform, &["--ops", &oa, "--point", &pa]),
        question: Message::new(if vector {
            "trainer.q.transform.vector"
        } else {
            "trainer.q.transform"
        })
        .arg("ops", oa.clone())
        .arg("p", text(&p)),
    }
}

/// The questions of this chapter.
/// A node of a generated graph, written as `--graph` reads it.
fn node(name: &str, kind: &str, what: &str, children: &[usize]) -> serde_json::Value {
    let mut n = serde_json::json!({"name": name, "kind": kind, "children": children});
    match kind {
        "transform" => n["ops"] = what.into(),
        "primitive" => n["shape"] = what.into(),
        _ => {}
    }
    n
}

pub(super) fn scene_graph(r: &mut Rng, level: Difficulty) -> Generated {
    use crate::foundations::scene_graph::{SceneGraphInput, StackOp, graph_from_json, run};
    let turn = *r.pick(&[90, -90, 180]);
    let (a, b) = (r.range(-3, 3), r.range(1, 3));
    let base = format!("T({a},{b},0)");
    let mut nodes = vec![node("scene", "group", "", &[1])];
    nodes.push(node("base", "transform", &base, &[2, 3]));
    nodes.push(node("plate", "primitive", "cube", &[]));
    nodes.push(node("joint", "transform", &format!("Rz({turn})"), &[4]));
    if level == Difficulty::WarmUp {
        nodes.push(node("box", "primitive", "cube", &[]));
    } else {
        let link = format!("T({},0,0) S({},1,1)", r.range(1, 3), r.range(2, 3));
        if level == Difficulty::Tricky {
            // The wheel hangs below the link twice: a node with two parents.
            nodes.push(node("link", "transform", &link, &[5, 6]));
            let w = r.range(1, 2);
            nodes.push(node("left", "transform", &format!("T(0,{w},0)"), &[7]));
            nodes.push(node("right", "transform", &format!("T(0,-{w},0)"), &[7]));
            nodes.push(node("wheel", "transform", &format!("Rz({})", -turn), &[8]));
            nodes.push(node("disc", "primitive", "cylinder", &[]));
        } else {
            nodes.push(node("link", "transform", &link, &[5]));
            nodes.push(node("box", "primitive", "cube", &[]));
        }
    }
    let json = serde_json::json!({"root": 0, "nodes": nodes}).to_string();
    // The stack is asked at the last primitive drawn at the greatest depth.
    let at = graph_from_json(&json)
        .ok()
        .and_then(|g| {
            let input = SceneGraphInput {
                scene: "graph".into(),
                graph: Some(g),
                at: None,
            };
            run(&input).ok()
        })
        .and_then(|w| {
            w.ops
                .iter()
                .enumerate()
                .filter(|(_, (op, _))| matches!(op, StackOp::Draw { .. }))
                .max_by_key(|(i, (_, stack))| (stack.len(), *i))
                .map(|(i, _)| i + 1)
        })
        .unwrap_or(1);
    let at_text = at.to_string();
    let described: Vec<String> = nodes
        .iter()
        .map(|n| {
            let name = n["name"].as_str().unwrap_or("?");
            let what = n["ops"].as_str().or(n["shape"].as_str()).unwrap_or("");
            let children: Vec<&str> = n["children"]
                .as_array()
                .map(|c| {
                    c.iter()
                        .filter_map(|i| {
                            i.as_u64().and_then(|i| nodes.get(usize::try_from(i).ok()?))
                        })
                        .filter_map(|c| c["name"].as_str())
                        .collect()
                })
                .unwrap_or_default();
            match (what.is_empty(), children.is_empty()) {
                (true, _) => format!("{name} → {}", children.join(", ")),
                (false, true) => format!("{name} ({what})"),
                (false, false) => format!("{name} = {what} → {}", children.join(", ")),
            }
        })
        .collect();
    Generated {
        argv: argv(Topic::SceneGraph, &["--graph", &json, "--at", &at_text]),
        question: Message::new("trainer.q.scene_graph")
            .arg("graph", described.join("; "))
            .arg("at", at),
    }
}

pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "trainer.q.scene_graph",
        "Walk the scene graph {graph} depth first with a matrix stack (push, CTM ← CTM·M, draw, pop; the stack starts with I). Give every matrix on the stack after operation {at}.",
        "Durchlaufen Sie den Szenengraphen {graph} in die Tiefe mit einem Matrix-Stack (push, CTM ← CTM·M, zeichnen, pop; der Stack beginnt mit I). Geben Sie jede Matrix auf dem Stack nach Operation {at} an.",
    ),
    e(
        "trainer.q.vector.dot",
        "Compute the dot product u·v of u = {u} and v = {v}.",
        "Berechnen Sie das Skalarprodukt u·v von u = {u} und v = {v}.",
    ),
    e(
        "trainer.q.vector.cross",
        "Compute the cross product u×v of u = {u} and v = {v}, and check that it is perpendicular to both.",
        "Berechnen Sie das Kreuzprodukt u×v von u = {u} und v = {v} und prüfen Sie, dass es auf beiden senkrecht steht.",
    ),
    e(
        "trainer.q.vector.area",
        "Compute the area of the parallelogram spanned by u = {u} and v = {v}.",
        "Berechnen Sie die Fläche des von u = {u} und v = {v} aufgespannten Parallelogramms.",
    ),
    e(
        "trainer.q.vector.angle",
        "Compute the angle enclosed by u = {u} and v = {v} in degrees.",
        "Berechnen Sie den von u = {u} und v = {v} eingeschlossenen Winkel in Grad.",
    ),
    e(
        "trainer.q.vector.reflect",
        "Reflect v = {v} at n = {n}: r = 2(v·n̂)n̂ − v.",
        "Spiegeln Sie v = {v} an n = {n}: r = 2(v·n̂)n̂ − v.",
    ),
    e(
        "trainer.q.vector.independent",
        "Are u = {u}, v = {v}, w = {w} linearly independent? Use the determinant; if they are dependent, give the combination that is 0.",
        "Sind u = {u}, v = {v}, w = {w} linear unabhängig? Verwenden Sie die Determinante; geben Sie bei Abhängigkeit die Kombination an, die 0 ergibt.",
    ),
    e(
        "trainer.q.plane.parametric",
        "The plane x = {p} + λ1·{r1} + λ2·{r2}: give its normal form and its Hesse normal form.",
        "Die Ebene x = {p} + λ1·{r1} + λ2·{r2}: geben Sie ihre Normalenform und ihre Hessesche Normalform an.",
    ),
    e(
        "trainer.q.plane.point_normal",
        "The plane through p = {p} with the normal n = {n}: give its Hesse normal form and a parametric form.",
        "Die Ebene durch p = {p} mit dem Normalenvektor n = {n}: geben Sie ihre Hessesche Normalform und eine Parameterform an.",
    ),
    e(
        "trainer.q.plane.hesse",
        "The plane n·x = {d} with n = {n}: give a point on it, two directions, and the Hesse normal form.",
        "Die Ebene n·x = {d} mit n = {n}: geben Sie einen Punkt, zwei Richtungen und die Hessesche Normalform an.",
    ),
    e(
        "trainer.q.basis",
        "B = ({from}), B′ = ({to}) in standard coordinates: give the matrix B′ id B of the change from B to B′ and its inverse B id B′.",
        "B = ({from}), B′ = ({to}) in Standardkoordinaten: geben Sie die Matrix B′ id B des Basiswechsels von B nach B′ und ihre Inverse B id B′ an.",
    ),
    e(
        "trainer.q.snell",
        "A ray passes from a medium with n1 = {n1} into one with n2 = {n2} at {angle}° from the normal. Give the angle of refraction, or say that it is totally reflected, and the critical angle where there is one.",
        "Ein Strahl tritt unter {angle}° zum Lot aus einem Medium mit n1 = {n1} in eines mit n2 = {n2}. Geben Sie den Brechungswinkel an oder dass er totalreflektiert wird, und den Grenzwinkel, wo es einen gibt.",
    ),
    e(
        "trainer.q.lens",
        "A thin lens with focal length f = {f}, an object at g = {g}: compute the image distance b and the magnification.",
        "Eine dünne Linse mit der Brennweite f = {f}, ein Gegenstand bei g = {g}: berechnen Sie die Bildweite b und den Abbildungsmaßstab.",
    ),
    e(
        "trainer.q.transform",
        "Compute M = {ops} and P′ = M·P for P = {p}, and the point after each factor from right to left.",
        "Berechnen Sie M = {ops} und P′ = M·P für P = {p}, sowie den Punkt nach jedem Faktor von rechts nach links.",
    ),
    e(
        "trainer.q.transform.vector",
        "Compute M = {ops} and apply it to the vector {p} (w = 0), factor by factor from right to left.",
        "Berechnen Sie M = {ops} und wenden Sie es auf den Vektor {p} (w = 0) an, Faktor für Faktor von rechts nach links.",
    ),
];
