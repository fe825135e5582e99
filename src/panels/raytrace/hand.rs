//! The 2D views of the hand computations: point in polygon in the projected plane, the slab
//! test as α intervals, the ray against a surface with its roots, the octree walk with its
//! tests against brute force, and the ray-tree sum as a tree. Each draws what the core
//! computed, up to the step shown.

use super::scenes::{OctreeInput, OctreeRun};
use super::{RtOut, RtTask};
use crate::canvas::grid::fill_grid;
use crate::canvas::labels::{Labels, label_inside};
use crate::canvas::{Align, Painter, Palette, View, with_alpha};
use crate::widgets::number::display;
use cg_core::foundations::Scalar;
use cg_core::raytrace::AXES;
use cg_core::raytrace::intersect::{IntersectInput, Intersection, Surface};
use cg_core::raytrace::polygon::{EdgeCase, PointInPolygon, dominant_axis, kept_axes, newell};
use cg_core::raytrace::raysum::{RaySum, RaySumInput};
use cg_core::raytrace::slab::{AxisCase, Slab};
use cg_core::trace::format_decimal;
use cg_core::{Lang, Rational, Trace};
use glam::DVec3;
use std::fmt::Write as _;
use tiny_skia::Color;

/// Draws the view of a hand computation at `step`.
#[allow(clippy::too_many_arguments)]
pub(super) fn draw(
    p: &mut Painter,
    task: &RtTask,
    out: &RtOut,
    trace: &Trace,
    step: usize,
    done: bool,
    pal: &Palette,
    lang: Lang,
) {
    match (task, out) {
        (_, RtOut::PointInPolygon(r)) => draw_pip(p, r, step, done, pal, lang),
        (_, RtOut::Slab(r)) => draw_slab(p, r, step, done, pal, lang),
        (RtTask::Intersect(i), RtOut::Intersect(r)) => {
            draw_intersect(p, i, r, trace, step, done, pal, lang);
        }
        (RtTask::Octree(i), RtOut::Octree(r)) => draw_octree(p, i, r, step, pal, lang),
        (RtTask::RaySum(i), RtOut::RaySum(r)) => draw_sum(p, i, r, trace, step, pal, lang),
        _ => {}
    }
}

fn midpoint(a: [f32; 2], b: [f32; 2]) -> [f32; 2] {
    [f32::midpoint(a[0], b[0]), f32::midpoint(a[1], b[1])]
}

fn f(r: &Rational) -> f64 {
    r.to_f64()
}

fn bounds_of(pts: impl IntoIterator<Item = [f64; 2]>) -> ([f64; 2], [f64; 2]) {
    let mut lo = [f64::MAX, f64::MAX];
    let mut hi = [f64::MIN, f64::MIN];
    for q in pts {
        lo = [lo[0].min(q[0]), lo[1].min(q[1])];
        hi = [hi[0].max(q[0]), hi[1].max(q[1])];
    }
    (lo, hi)
}

fn padded((lo, hi): ([f64; 2], [f64; 2]), pad: f64) -> ([f64; 2], [f64; 2]) {
    ([lo[0] - pad, lo[1] - pad], [hi[0] + pad, hi[1] + pad])
}

/// A line of text at the top left, `row` lines down.
fn note(p: &mut Painter, row: usize, text: &str, colour: Color, pal: &Palette) {
    let y = (14.0 + 17.0 * row as f32) * p.ppp;
    label_inside(
        p,
        [8.0 * p.ppp, y],
        text,
        pal.tag_in(colour, 12.0, 0.88),
        Align::Left,
    );
}

// ---------------------------------------------------------------------------------------------
// Point in polygon
// ---------------------------------------------------------------------------------------------

fn case_text(case: &EdgeCase, counted: bool, lang: Lang) -> String {
    match case {
        EdgeCase::SureHit => lang.pick("sure hit", "sicherer Schnitt").into(),
        EdgeCase::BothXNegative => lang.pick("no hit: x < 0", "kein Schnitt: x < 0").into(),
        EdgeCase::BothYNegative => lang.pick("no hit: y < 0", "kein Schnitt: y < 0").into(),
        EdgeCase::BothYPositive => lang.pick("no hit: y > 0", "kein Schnitt: y > 0").into(),
        EdgeCase::AtVertex => lang
            .pick(
                "vertex on the axis: decided below",
                "Ecke auf der Achse: unten entschieden",
            )
            .into(),
        EdgeCase::OnAxis => lang
            .pick("on the axis: looked past", "auf der Achse: übergangen")
            .into(),
        EdgeCase::Alpha { alpha, x } => format!(
            "α_i = {}, x = {} {}",
            display(alpha),
            display(x),
            if counted { "> 0 ✓" } else { "≤ 0" }
        ),
    }
}

fn draw_pip(
    p: &mut Painter,
    r: &PointInPolygon,
    step: usize,
    done: bool,
    pal: &Palette,
    lang: Lang,
) {
    let pts: Vec<[f64; 2]> = r.moved.iter().map(|q| [f(&q[0]), f(&q[1])]).collect();
    let (lo, hi) = padded(bounds_of(pts.iter().copied().chain([[0.0, 0.0]])), 1.0);
    let top = 64.0 * p.ppp;
    let size = [p.width(), p.height() - top];
    let view = View::fit(lo, hi, size, 30.0 * p.ppp, false).offset_px(0.0, top);
    fill_grid(p, &view, top, pal);
    let px: Vec<[f32; 2]> = pts.iter().map(|q| view.to_px(*q)).collect();
    p.fill_polygon(&px, with_alpha(pal.accent, 0.10));
    // The positive x axis from S: the ray whose crossings are counted.
    let o = view.to_px([0.0, 0.0]);
    p.arrow(o, [p.width() - 8.0 * p.ppp, o[1]], pal.ideal, 2.0);
    let n = r.edges.len();
    let shown = step.saturating_sub(2).min(n);
    let current = (3..3 + n).contains(&step).then(|| step - 3);
    let mut labels = Labels::new([0.0, top, p.width(), p.height()]);
    for (i, e) in r.edges.iter().enumerate() {
        let (a, b) = (px[e.from], px[(e.from + 1) % n]);
        let (colour, width) = if i >= shown {
            (pal.axis, 1.5)
        } else if e.counted {
            (pal.chosen, 3.5)
        } else {
            match e.case {
                EdgeCase::AtVertex | EdgeCase::OnAxis => (pal.warn, 2.5),
                EdgeCase::Alpha { .. } => (pal.accent, 2.5),
                _ => (pal.muted, 2.0),
            }
        };
        let (colour, width) = if Some(i) == current {
            (pal.current, 4.5)
        } else {
            (colour, width)
        };
        p.line(a, b, colour, width, None);
        if i < shown {
            if let EdgeCase::Alpha { x, .. } = &e.case {
                let c = view.to_px([f(x), 0.0]);
                p.disc(c, 4.5, if e.counted { pal.chosen } else { pal.muted });
            }
            let mid = midpoint(a, b);
            let text = format!(
                "P{}P{}: {}",
                e.from,
                (e.from + 1) % n,
                case_text(&e.case, e.counted, lang)
            );
            labels.put(p, mid, &text, pal.tag_in(colour, 11.0, 0.85), Align::Center);
        }
    }
    let v_shown = step.saturating_sub(2 + n).min(r.vertices.len());
    for v in &r.vertices[..v_shown] {
        let mut k = v.first;
        loop {
            p.circle(
                px[k],
                8.0,
                if v.counted { pal.chosen } else { pal.warn },
                2.5,
            );
            if k == v.last {
                break;
            }
            k = (k + 1) % n;
        }
        let text = format!(
            "{}: y {} {}, y {} {} → {}",
            if v.first == v.last {
                format!("P{}", v.first)
            } else {
                format!("P{}…P{}", v.first, v.last)
            },
            lang.pick("before", "davor"),
            display(&v.y_before),
            lang.pick("after", "danach"),
            display(&v.y_after),
            if v.counted {
                lang.pick("signs differ: counts 1", "Vorzeichen verschieden: zählt 1")
            } else {
                lang.pick("counts 0", "zählt 0")
            }
        );
        let at = px[v.first];
        labels.put(
            p,
            [at[0] + 10.0 * p.ppp, at[1] + 14.0 * p.ppp],
            &text,
            pal.tag_in(pal.warn, 11.0, 0.9),
            Align::Left,
        );
    }
    for (i, q) in px.iter().enumerate() {
        p.disc(*q, 3.5, pal.text);
        labels.put(
            p,
            [q[0] - 8.0 * p.ppp, q[1] - 10.0 * p.ppp],
            &format!("P{i}"),
            pal.tag(11.0, 0.7),
            Align::Right,
        );
    }
    p.disc(o, 5.0, pal.ideal);
    labels.put(
        p,
        [o[0] - 8.0 * p.ppp, o[1] + 12.0 * p.ppp],
        "S",
        pal.tag_in(pal.ideal, 12.0, 0.8),
        Align::Right,
    );
    let (u, v) = (AXES[r.kept[0]], AXES[r.kept[1]]);
    note(
        p,
        0,
        &format!(
            "{} {} ({} |n_k|): {} {u}–{v}",
            lang.pick("dropped axis", "weggelassene Achse"),
            AXES[r.dropped_axis],
            lang.pick("largest", "größtes"),
            lang.pick("plane", "Ebene"),
        ),
        pal.text,
        pal,
    );
    note(
        p,
        1,
        &format!(
            "S = ({}, {}) {}",
            display(&r.point_2d[0]),
            display(&r.point_2d[1]),
            lang.pick("moved to the origin", "in den Ursprung verschoben"),
        ),
        pal.text,
        pal,
    );
    let counted = r.edges[..shown].iter().filter(|e| e.counted).count()
        + r.vertices[..v_shown].iter().filter(|v| v.counted).count();
    let result = if done {
        let parity = if r.crossings % 2 == 1 {
            lang.pick("odd → S inside", "ungerade → S innen")
        } else {
            lang.pick("even → S outside", "gerade → S außen")
        };
        let boundary = if r.on_boundary {
            lang.pick(" (S on the boundary: inside)", " (S auf dem Rand: innen)")
        } else {
            ""
        };
        format!(
            "{}: {} — {parity}{boundary}",
            lang.pick("crossings", "Schnitte"),
            r.crossings
        )
    } else {
        format!(
            "{}: {counted}",
            lang.pick("crossings so far", "Schnitte bisher")
        )
    };
    let colour = if done && r.inside {
        pal.chosen
    } else {
        pal.text
    };
    note(p, 2, &result, colour, pal);
}

// ---------------------------------------------------------------------------------------------
// Slab test
// ---------------------------------------------------------------------------------------------

fn bound_text(v: Option<&Rational>, neg: bool) -> String {
    v.map_or_else(|| if neg { "−∞".into() } else { "∞".into() }, display)
}

fn draw_slab(p: &mut Painter, r: &Slab, step: usize, done: bool, pal: &Palette, lang: Lang) {
    let mut values = vec![0.0];
    for a in &r.axes {
        if let AxisCase::Crossing { near, far, .. } = &a.case {
            values.extend([f(near), f(far)]);
        }
    }
    values.extend(r.correct_alpha_max.iter().map(f));
    let lo = values.iter().copied().fold(f64::MAX, f64::min);
    let hi = values.iter().copied().fold(f64::MIN, f64::max);
    let span = (hi - lo).max(1.0);
    let (lo, hi) = (lo - span * 0.15, hi + span * 0.15);
    let left = 150.0 * p.ppp;
    let right = p.width() - 30.0 * p.ppp;
    let x_of = |a: f64| left + ((a - lo) / (hi - lo)) as f32 * (right - left);
    let top = 70.0 * p.ppp;
    let row_h = ((p.height() - top - 40.0 * p.ppp) / 4.6).clamp(30.0 * p.ppp, 90.0 * p.ppp);
    // α = 0 and the region behind the origin.
    let x0 = x_of(0.0);
    let bottom = top + row_h * 4.3;
    p.rect(
        [left, top - 10.0 * p.ppp],
        [x0, bottom],
        with_alpha(pal.muted, 0.10),
    );
    p.line(
        [x0, top - 10.0 * p.ppp],
        [x0, bottom],
        pal.axis,
        1.5,
        Some(4.0),
    );
    p.text(
        [x0 - 4.0 * p.ppp, top - 18.0 * p.ppp],
        lang.pick("α ≤ 0: behind V", "α ≤ 0: hinter V"),
        10.5,
        pal.muted,
        Align::Right,
    );
    p.text(
        [x0 + 4.0 * p.ppp, top - 18.0 * p.ppp],
        "α = 0",
        10.5,
        pal.muted,
        Align::Left,
    );
    // The α axis with ticks.
    let step_a = crate::canvas::grid::nice_step(hi - lo);
    let axis_y = bottom;
    p.line([left, axis_y], [right, axis_y], pal.axis, 1.2, None);
    let mut t = (lo / step_a).ceil() * step_a;
    while t <= hi {
        let x = x_of(t);
        p.line(
            [x, axis_y - 3.0 * p.ppp],
            [x, axis_y + 3.0 * p.ppp],
            pal.axis,
            1.0,
            None,
        );
        p.text(
            [x, axis_y + 12.0 * p.ppp],
            &format_decimal(t, 2),
            10.0,
            pal.muted,
            Align::Center,
        );
        t += step_a;
    }
    p.text(
        [right, axis_y - 10.0 * p.ppp],
        "α",
        12.0,
        pal.text,
        Align::Right,
    );
    let shown = step.min(r.axes.len());
    let mut labels = Labels::new([0.0, 0.0, p.width(), p.height()]);
    for (k, a) in r.axes.iter().enumerate() {
        let y = top + row_h * (k as f32 + 0.5);
        let name = AXES[a.axis];
        p.text(
            [10.0 * p.ppp, y],
            &format!("{name}-Slab"),
            12.0,
            pal.text,
            Align::Left,
        );
        if k >= shown {
            continue;
        }
        let colour = pal.accent;
        match &a.case {
            AxisCase::Crossing { near, far, .. } => {
                let (xa, xb) = (x_of(f(near)), x_of(f(far)));
                p.rect(
                    [xa, y - 7.0 * p.ppp],
                    [xb, y + 7.0 * p.ppp],
                    with_alpha(colour, 0.35),
                );
                p.rect_outline([xa, y - 7.0 * p.ppp], [xb, y + 7.0 * p.ppp], colour, 1.5);
                labels.put(
                    p,
                    [xa, y - 18.0 * p.ppp],
                    &format!("α_near = {}", display(near)),
                    pal.tag_in(colour, 11.0, 0.85),
                    Align::Center,
                );
                labels.put(
                    p,
                    [xb, y + 18.0 * p.ppp],
                    &format!("α_far = {}", display(far)),
                    pal.tag_in(colour, 11.0, 0.85),
                    Align::Center,
                );
            }
            AxisCase::Parallel { inside } => {
                let text = if *inside {
                    format!(
                        "r_{name} = 0, V_{name} {}",
                        lang.pick("inside the slab: skipped", "im Slab: übersprungen")
                    )
                } else {
                    format!(
                        "r_{name} = 0, V_{name} {}",
                        lang.pick("outside the slab: miss", "außerhalb des Slabs: verfehlt")
                    )
                };
                let c = if *inside { pal.muted } else { pal.ideal };
                p.line([left, y], [right, y], c, 2.0, Some(5.0));
                label_inside(
                    p,
                    [left + 6.0 * p.ppp, y - 12.0 * p.ppp],
                    &text,
                    pal.tag_in(c, 11.0, 0.85),
                    Align::Left,
                );
            }
        }
        // The running interval after this axis.
        let (amin, amax) = (a.alpha_min.as_ref(), a.alpha_max.as_ref());
        let xa = amin.map_or(left, |v| x_of(f(v)));
        let xb = amax.map_or(right, |v| x_of(f(v)));
        let yy = y + row_h * 0.42;
        let c = if xa <= xb { pal.chosen } else { pal.ideal };
        p.line([xa, yy], [xb, yy], c, 2.5, None);
        p.disc([xa, yy], 3.0, c);
        p.disc([xb, yy], 3.0, c);
        let text = format!(
            "[α_min, α_max] = [{}, {}]",
            bound_text(amin, true),
            bound_text(amax, false)
        );
        p.text([10.0 * p.ppp, yy], &text, 10.5, c, Align::Left);
    }
    let rule = if r
        .trace
        .input
        .get("pitfall")
        .and_then(serde_json::Value::as_bool)
        == Some(true)
    {
        lang.pick(
            "rule: α_min ← max{α_min, α_near}, α_max ← max{α_max, α_far} (the misprint)",
            "Regel: α_min ← max{α_min, α_near}, α_max ← max{α_max, α_far} (der Druckfehler)",
        )
    } else {
        lang.pick(
            "rule: α_min ← max{α_min, α_near}, α_max ← min{α_max, α_far}",
            "Regel: α_min ← max{α_min, α_near}, α_max ← min{α_max, α_far}",
        )
    };
    note(p, 0, rule, pal.text, pal);
    if done {
        let verdict = |hit: bool| {
            if hit {
                lang.pick("hit", "Treffer")
            } else {
                lang.pick("miss", "verfehlt")
            }
        };
        let result = format!(
            "α_min = {}, α_max = {} → {}",
            bound_text(r.alpha_min.as_ref(), true),
            bound_text(r.alpha_max.as_ref(), false),
            verdict(r.hit)
        );
        let wrong = r.hit != r.correct_hit;
        note(
            p,
            1,
            &result,
            if r.hit { pal.chosen } else { pal.ideal },
            pal,
        );
        if wrong {
            let text = format!(
                "{}: α_max = {} → {}",
                lang.pick(
                    "false hit! correct with min",
                    "falscher Treffer! richtig mit min"
                ),
                bound_text(r.correct_alpha_max.as_ref(), false),
                verdict(r.correct_hit)
            );
            note(p, 2, &text, pal.ideal, pal);
            if let Some(m) = &r.correct_alpha_max {
                let x = x_of(f(m));
                p.line(
                    [x, top - 10.0 * p.ppp],
                    [x, bottom],
                    pal.ideal,
                    2.0,
                    Some(3.0),
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Intersections
// ---------------------------------------------------------------------------------------------

fn dv(v: &[Rational]) -> DVec3 {
    let c = |i: usize| v.get(i).map_or(0.0, Rational::to_f64);
    DVec3::new(c(0), c(1), c(2))
}

fn scalar_text(s: &Scalar) -> String {
    match s {
        Scalar::Exact(r) => display(r),
        Scalar::Real(x) => format_decimal(*x, 4),
    }
}

#[allow(clippy::too_many_arguments)]
fn draw_intersect(
    p: &mut Painter,
    input: &IntersectInput,
    r: &Intersection,
    trace: &Trace,
    step: usize,
    done: bool,
    pal: &Palette,
    lang: Lang,
) {
    // The roots are shown once the trace has computed them.
    let reached = done
        || trace
            .steps
            .iter()
            .take(step + 1)
            .any(|s| matches!(s.line, Some(3 | 4)));
    let v = dv(&input.origin);
    let dir = dv(&input.direction);
    let len = dir.length().max(1e-12);
    let u_hat = dir / len;
    // The plane of the drawing: the ray's line and a second direction w.
    let hint = match &input.surface {
        Surface::Sphere { center, .. } => dv(center) - v,
        Surface::Plane { normal, .. } => dv(normal),
        Surface::Triangle { vertices } | Surface::Polygon { vertices } => {
            vertices.first().map_or(DVec3::Y, |a| dv(a) - v)
        }
        Surface::Quadric { .. } => DVec3::Y,
    };
    let mut w = hint - u_hat * hint.dot(u_hat);
    if w.length() < 1e-9 {
        w = u_hat.any_orthonormal_vector();
    }
    let w_hat = w.normalize();
    let to2 = |q: DVec3| [(q - v).dot(u_hat), (q - v).dot(w_hat)];
    let alphas: Vec<f64> = r.alphas.iter().map(Scalar::to_f64).collect();
    let mut pts = vec![[0.0, 0.0], [len * 1.0, 0.0]];
    pts.extend(alphas.iter().map(|a| [a * len, 0.0]));
    match &input.surface {
        Surface::Sphere { center, radius } => {
            let c = to2(dv(center));
            let rr = radius.to_f64();
            pts.extend([[c[0] - rr, c[1] - rr], [c[0] + rr, c[1] + rr]]);
        }
        Surface::Plane { point, .. } => pts.push(to2(dv(point))),
        Surface::Triangle { vertices } | Surface::Polygon { vertices } => {
            pts.extend(vertices.iter().map(|a| to2(dv(a))));
        }
        Surface::Quadric { .. } => {}
    }
    let (lo, hi) = padded(bounds_of(pts), 1.0);
    let top = 70.0 * p.ppp;
    let view =
        View::fit(lo, hi, [p.width(), p.height() - top], 30.0 * p.ppp, false).offset_px(0.0, top);
    fill_grid(p, &view, top, pal);
    let px = |q: [f64; 2]| view.to_px(q);
    match &input.surface {
        Surface::Sphere { center, radius } => {
            let c = px(to2(dv(center)));
            let rr = (radius.to_f64() * view.scale) as f32 / p.ppp;
            p.disc(c, rr, with_alpha(pal.accent, 0.12));
            p.circle(c, rr, pal.accent, 2.0);
            p.disc(c, 3.0, pal.accent);
            name_beside(p, c, "C", pal.accent);
        }
        Surface::Plane { point, normal } => {
            let q = to2(dv(point));
            let n2 = [dv(normal).dot(u_hat), dv(normal).dot(w_hat)];
            let t = [-n2[1], n2[0]];
            let big = (hi[0] - lo[0]).max(hi[1] - lo[1]) * 2.0;
            let a = px([q[0] - t[0] * big, q[1] - t[1] * big]);
            let b = px([q[0] + t[0] * big, q[1] + t[1] * big]);
            p.line(a, b, pal.accent, 2.5, None);
            let qp = px(q);
            p.disc(qp, 3.5, pal.accent);
            name_beside(p, qp, "P", pal.accent);
        }
        Surface::Triangle { vertices } | Surface::Polygon { vertices } => {
            let q: Vec<[f32; 2]> = vertices.iter().map(|a| px(to2(dv(a)))).collect();
            p.fill_polygon(&q, with_alpha(pal.accent, 0.12));
            p.polyline(&q, true, pal.accent, 2.0, None);
            for (i, a) in q.iter().enumerate() {
                let name = ["A", "B", "C"]
                    .get(i)
                    .map_or_else(|| format!("P{i}"), |s| (*s).to_string());
                name_beside(p, *a, &name, pal.accent);
            }
        }
        Surface::Quadric { .. } => {}
    }
    // The ray R(α) = V + α r, α > 0, the line behind V dashed.
    let o = px([0.0, 0.0]);
    let far = px([hi[0] + 10.0, 0.0]);
    let back = px([lo[0] - 10.0, 0.0]);
    p.line(back, o, with_alpha(pal.muted, 0.8), 1.2, Some(5.0));
    p.line(o, far, pal.ideal, 1.8, None);
    p.arrow(o, px([len, 0.0]), pal.ideal, 2.5);
    p.disc(o, 4.0, pal.ideal);
    p.text(
        [o[0] - 6.0 * p.ppp, o[1] + 12.0 * p.ppp],
        "V",
        12.0,
        pal.ideal,
        Align::Right,
    );
    p.text(
        [px([len, 0.0])[0], o[1] - 12.0 * p.ppp],
        "r",
        12.0,
        pal.ideal,
        Align::Center,
    );
    note(
        p,
        0,
        lang.pick(
            "Drawn in the plane of the ray and the surface; F(V + α r) = 0 for α > 0",
            "Gezeichnet in der Ebene von Strahl und Fläche; F(V + α r) = 0 für α > 0",
        ),
        pal.muted,
        pal,
    );
    if !reached {
        return;
    }
    let mut labels = Labels::new([0.0, top, p.width(), p.height()]);
    for (i, (s, a)) in r.alphas.iter().zip(&alphas).enumerate() {
        let at = px([a * len, 0.0]);
        let is_hit = r
            .hit
            .as_ref()
            .is_some_and(|h| (h.to_f64() - a).abs() < 1e-12);
        let c = if is_hit {
            pal.chosen
        } else if *a <= 0.0 {
            pal.muted
        } else {
            pal.accent
        };
        p.disc(at, if is_hit { 6.0 } else { 4.5 }, c);
        let name = if r.alphas.len() > 1 {
            format!("α{} = {}", i + 1, scalar_text(s))
        } else {
            format!("α = {}", scalar_text(s))
        };
        let note_text = if *a <= 0.0 {
            format!("{name} ({})", lang.pick("behind V", "hinter V"))
        } else {
            name
        };
        labels.put(
            p,
            [at[0], at[1] + 16.0 * p.ppp],
            &note_text,
            pal.tag_in(c, 11.5, 0.85),
            Align::Center,
        );
    }
    let result = match (&r.hit, &r.point) {
        (Some(h), Some(q)) => format!(
            "{}: α = {}, R(α) = ({})",
            lang.pick("hit", "Treffer"),
            scalar_text(h),
            q.iter().map(scalar_text).collect::<Vec<_>>().join(", ")
        ),
        _ if r.contained => lang
            .pick("the ray lies in the plane", "der Strahl liegt in der Ebene")
            .into(),
        _ => lang
            .pick("no hit with α > 0", "kein Treffer mit α > 0")
            .into(),
    };
    let mut text = result;
    if let Some([l0, l1, l2]) = &r.barycentric {
        let _ = write!(
            text,
            "; λ = ({}, {}, {})",
            display(l0),
            display(l1),
            display(l2)
        );
    }
    note(
        p,
        1,
        &text,
        if r.hit.is_some() {
            pal.chosen
        } else {
            pal.ideal
        },
        pal,
    );
    // The plane of a triangle hit as the point in polygon view would project it.
    if let (Surface::Triangle { vertices }, Some(_)) = (&input.surface, &r.barycentric) {
        let pts: Option<Vec<[Rational; 3]>> = vertices
            .iter()
            .map(|a| <[Rational; 3]>::try_from(a.clone()).ok())
            .collect();
        if let Some(pts) = pts {
            let n = newell(&pts);
            let kept = kept_axes(dominant_axis(&n));
            let t = format!(
                "{} {}: {} {}–{}",
                lang.pick("normal n ∥", "Normale n ∥"),
                crate::canvas::text::show_point(&n),
                lang.pick(
                    "barycentric coordinates from the plane",
                    "baryzentrische Koordinaten aus der Ebene"
                ),
                AXES[kept[0]],
                AXES[kept[1]]
            );
            note(p, 2, &t, pal.muted, pal);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Octree
// ---------------------------------------------------------------------------------------------

fn len_of(d: [f64; 3]) -> f64 {
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

fn draw_octree(
    p: &mut Painter,
    input: &OctreeInput,
    r: &OctreeRun,
    step: usize,
    pal: &Palette,
    lang: Lang,
) {
    let d = input.direction.map(f64::abs);
    // Drop the axis the ray runs least along: the walk shows longest in the other two.
    let dropped = (0..3).fold(0, |m, k| if d[k] < d[m] { k } else { m });
    let kept = kept_axes(dropped);
    let to2 = |q: [f32; 3]| [f64::from(q[kept[0]]), f64::from(q[kept[1]])];
    let split = p.width() * 0.6;
    let top = 62.0 * p.ppp;
    let mut pts: Vec<[f64; 2]> = vec![];
    for t in &r.triangles {
        let a = t.v0;
        pts.push(to2(a.to_array()));
        pts.push(to2((a + t.e1).to_array()));
        pts.push(to2((a + t.e2).to_array()));
    }
    let origin = [input.origin[kept[0]], input.origin[kept[1]]];
    pts.push(origin);
    let (lo, hi) = padded(bounds_of(pts), 0.3);
    let view =
        View::fit(lo, hi, [split, p.height() - top], 20.0 * p.ppp, false).offset_px(0.0, top);
    let faint = with_alpha(pal.muted, 0.12);
    for t in r.triangles.iter().take(40_000) {
        let a = t.v0;
        let q = [
            view.to_px(to2(a.to_array())),
            view.to_px(to2((a + t.e1).to_array())),
            view.to_px(to2((a + t.e2).to_array())),
        ];
        p.fill_polygon(&q, faint);
    }
    let shown = step.min(r.walk.cells.len());
    let current = step.checked_sub(1).filter(|s| *s < r.walk.cells.len());
    for (i, c) in r.walk.cells[..shown].iter().enumerate() {
        let a = view.to_px(to2(c.lo));
        let b = view.to_px(to2(c.hi));
        let colour = if c.hit.is_some() {
            pal.chosen
        } else {
            pal.accent
        };
        p.rect(a, b, with_alpha(colour, 0.30));
        let (edge, width) = if Some(i) == current {
            (pal.current, 2.5)
        } else {
            (colour, 1.2)
        };
        p.rect_outline(a, b, edge, width);
        if c.tests > 0 {
            let mid = midpoint(a, b);
            if (b[0] - a[0]).abs() > 18.0 * p.ppp {
                p.text(mid, &c.tests.to_string(), 10.0, pal.text, Align::Center);
            }
        }
    }
    // The ray.
    let dir = input.direction;
    let along = |t: f64| [origin[0] + t * dir[kept[0]], origin[1] + t * dir[kept[1]]];
    let reach = (hi[0] - lo[0]).max(hi[1] - lo[1]) * 2.0;
    let t_end = r.walk.hit.map_or(reach / len_of(dir).max(1e-12), f64::from);
    p.line(
        view.to_px(along(0.0)),
        view.to_px(along(t_end)),
        pal.ideal,
        2.0,
        None,
    );
    if r.walk.hit.is_none() {
        p.arrow(
            view.to_px(along(0.0)),
            view.to_px(along(0.5)),
            pal.ideal,
            2.5,
        );
    }
    p.disc(view.to_px(origin), 4.0, pal.ideal);
    if let Some(h) = r.walk.hit {
        p.disc(view.to_px(along(f64::from(h))), 5.0, pal.chosen);
    }
    note(
        p,
        0,
        &format!(
            "{} {}, {} {} ({} {} {}); {} {}–{}",
            r.triangles.len(),
            lang.pick("triangles", "Dreiecke"),
            r.cells,
            lang.pick("cells", "Zellen"),
            lang.pick("at most", "höchstens"),
            cg_core::raytrace::octree::MAX_PER_CELL,
            lang.pick("triangles per cell", "Dreiecke je Zelle"),
            lang.pick("drawn in the plane", "gezeichnet in der Ebene"),
            AXES[kept[0]],
            AXES[kept[1]],
        ),
        pal.text,
        pal,
    );
    let hit = r.walk.hit.map_or_else(
        || lang.pick("no hit", "kein Treffer").to_string(),
        |h| {
            format!(
                "{} α = {}",
                lang.pick("hit at", "Treffer bei"),
                format_decimal(f64::from(h), 4)
            )
        },
    );
    note(
        p,
        1,
        &format!(
            "{hit}: {} {} {} {} {}, {} {}",
            r.walk.tests,
            lang.pick("tests in", "Tests in"),
            r.walk.cells_visited,
            lang.pick("cells", "Zellen"),
            lang.pick("walked", "durchlaufen"),
            lang.pick("brute force", "Brute Force"),
            r.walk.tests_brute_force
        ),
        if r.walk.hit.is_some() {
            pal.chosen
        } else {
            pal.text
        },
        pal,
    );
    draw_series(
        p,
        r,
        [
            split + 10.0 * p.ppp,
            top,
            p.width() - 10.0 * p.ppp,
            p.height() - 10.0 * p.ppp,
        ],
        pal,
        lang,
    );
}

/// A curve of the plot: its colour, its name and what it counts.
type Series<'a> = (Color, &'a str, fn(&super::scenes::SizePoint) -> usize);

/// Tests of the ray against scenes of growing size, log–log.
fn draw_series(p: &mut Painter, r: &OctreeRun, area: [f32; 4], pal: &Palette, lang: Lang) {
    let s = &r.series;
    if s.is_empty() {
        return;
    }
    let lg = |x: usize| (x.max(1) as f64).log10();
    let x_lo = lg(s[0].triangles) - 0.2;
    let x_hi = lg(s[s.len() - 1].triangles) + 0.2;
    let y_hi = s.iter().map(|q| lg(q.brute_force)).fold(1.0, f64::max) + 0.3;
    let (l, t, rr, b) = (
        area[0] + 34.0 * p.ppp,
        area[1] + 44.0 * p.ppp,
        area[2],
        area[3] - 40.0 * p.ppp,
    );
    if rr - l < 40.0 || b - t < 40.0 {
        return;
    }
    let xp = |x: f64| l + ((x - x_lo) / (x_hi - x_lo)) as f32 * (rr - l);
    let yp = |y: f64| b - (y / y_hi) as f32 * (b - t);
    let title = [
        lang.pick("Tests of this ray", "Tests dieses Strahls"),
        lang.pick(
            "against scene size (icospheres)",
            "über der Szenengröße (Ikosaederkugeln)",
        ),
    ];
    for (k, t) in title.iter().enumerate() {
        label_inside(
            p,
            [area[0], area[1] + (10.0 + 14.0 * k as f32) * p.ppp],
            t,
            pal.tag(11.0, 0.0),
            Align::Left,
        );
    }
    p.line([l, b], [rr, b], pal.axis, 1.0, None);
    p.line([l, b], [l, t], pal.axis, 1.0, None);
    for e in 0..=(y_hi.floor() as i32) {
        let y = yp(f64::from(e));
        p.line([l - 3.0 * p.ppp, y], [l, y], pal.axis, 1.0, None);
        p.text(
            [l - 5.0 * p.ppp, y],
            &format!("10^{e}"),
            9.5,
            pal.muted,
            Align::Right,
        );
    }
    for q in s {
        let x = xp(lg(q.triangles));
        p.text(
            [x, b + 10.0 * p.ppp],
            &q.triangles.to_string(),
            9.5,
            pal.muted,
            Align::Center,
        );
    }
    p.text(
        [f32::midpoint(l, rr), b + 26.0 * p.ppp],
        lang.pick("triangles", "Dreiecke"),
        10.5,
        pal.text,
        Align::Center,
    );
    let series: [Series<'_>; 2] = [
        (pal.ideal, lang.pick("brute force", "Brute Force"), |q| {
            q.brute_force
        }),
        (pal.chosen, lang.pick("octree", "Octree"), |q| q.octree),
    ];
    for (k, (c, name, get)) in series.iter().enumerate() {
        let pts: Vec<[f32; 2]> = s
            .iter()
            .map(|q| [xp(lg(q.triangles)), yp(lg(get(q)))])
            .collect();
        p.polyline(&pts, false, *c, 2.0, None);
        for (q, at) in s.iter().zip(&pts) {
            p.disc(*at, 3.0, *c);
            if k == 1 {
                p.text(
                    [at[0], at[1] - 9.0 * p.ppp],
                    &get(q).to_string(),
                    9.5,
                    *c,
                    Align::Center,
                );
            }
        }
        let ly = t + 14.0 * p.ppp * k as f32;
        p.line([l + 8.0 * p.ppp, ly], [l + 24.0 * p.ppp, ly], *c, 2.0, None);
        p.text([l + 28.0 * p.ppp, ly], name, 10.5, pal.text, Align::Left);
    }
}

// ---------------------------------------------------------------------------------------------
// Ray-tree sum
// ---------------------------------------------------------------------------------------------

fn draw_sum(
    p: &mut Painter,
    input: &RaySumInput,
    r: &RaySum,
    trace: &Trace,
    step: usize,
    pal: &Palette,
    lang: Lang,
) {
    let depth = input.nodes.iter().map(|n| n.path.len()).max().unwrap_or(0) + 1;
    let top = 76.0 * p.ppp;
    let level_h = ((p.height() - top - 30.0 * p.ppp) / (depth as f32 + 0.5)).max(40.0 * p.ppp);
    let width = p.width();
    let pos = |path: &str| -> [f32; 2] {
        let d = path.len();
        let index = path
            .chars()
            .fold(0usize, |i, c| i * 2 + usize::from(c == 't'));
        let slots = (1usize << d) as f32;
        [
            width * (index as f32 + 0.5) / slots,
            top + level_h * (d as f32 + 0.4),
        ]
    };
    // How many node sums the steps shown have reached (the table's rows, leaves first).
    let rows_done: Vec<usize> = trace
        .steps
        .iter()
        .take(step + 1)
        .filter_map(|s| s.row)
        .collect();
    let done_paths: Vec<&str> = r
        .sums
        .iter()
        .enumerate()
        .filter(|(i, _)| rows_done.contains(i))
        .map(|(_, s)| s.path.as_str())
        .collect();
    let label_of = |path: &str| {
        if path.is_empty() {
            "I".to_string()
        } else {
            format!("I_{path}")
        }
    };
    let mut labels = Labels::new([0.0, top - 20.0 * p.ppp, p.width(), p.height()]);
    for n in &input.nodes {
        let at = pos(&n.path);
        for (c, k, name) in [('r', &n.ks, "k_s"), ('t', &n.kt, "k_t")] {
            if k.signum() == 0 {
                continue;
            }
            let child = format!("{}{c}", n.path);
            let to = pos(&child);
            let given = input.nodes.iter().any(|m| m.path == child);
            let colour = if c == 'r' {
                pal.chosen
            } else {
                Color::from_rgba8(150, 70, 210, 255)
            };
            p.line(at, to, colour, 2.0, if given { None } else { Some(4.0) });
            let mid = midpoint(at, to);
            labels.put(
                p,
                mid,
                &format!("{name} = {}", display(k)),
                pal.tag_in(colour, 10.5, 0.85),
                Align::Center,
            );
            if !given {
                p.disc(to, 5.0, pal.muted);
                labels.put(
                    p,
                    [to[0], to[1] + 14.0 * p.ppp],
                    &format!(
                        "{} = {} ({})",
                        label_of(&child),
                        display(&input.background),
                        lang.pick("background", "Hintergrund")
                    ),
                    pal.tag_in(pal.muted, 10.5, 0.85),
                    Align::Center,
                );
            }
        }
    }
    for n in &input.nodes {
        let at = pos(&n.path);
        let sum = r.sums.iter().find(|s| s.path == n.path);
        let is_done = done_paths.contains(&n.path.as_str());
        let colour = if is_done { pal.chosen } else { pal.accent };
        p.disc(at, 7.0, colour);
        let mut text = format!("{} = {}", label_of(&n.path), display(&n.local));
        if n.ks.signum() != 0 {
            let _ = write!(text, " + {}·I_r", display(&n.ks));
        }
        if n.kt.signum() != 0 {
            let _ = write!(text, " + {}·I_t", display(&n.kt));
        }
        if let (true, Some(s)) = (is_done, sum) {
            let mut sub = display(&n.local);
            if n.ks.signum() != 0 {
                let _ = write!(sub, " + {}·{}", display(&n.ks), display(&s.reflected));
            }
            if n.kt.signum() != 0 {
                let _ = write!(sub, " + {}·{}", display(&n.kt), display(&s.transmitted));
            }
            text = format!("{} = {sub} = {}", label_of(&n.path), display(&s.intensity));
        }
        labels.reserve_point(at, 8.0 * p.ppp);
        labels.put(
            p,
            [at[0], at[1] - 16.0 * p.ppp],
            &text,
            pal.tag_in(colour, 11.5, 0.9),
            Align::Center,
        );
    }
    note(
        p,
        0,
        lang.pick(
            "I = I_local + k_s I_r + k_t I_t, from the leaves up",
            "I = I_lokal + k_s I_r + k_t I_t, von den Blättern aufwärts",
        ),
        pal.text,
        pal,
    );
    note(
        p,
        1,
        lang.pick(
            "a ray not given misses: the background (dashed)",
            "ein nicht angegebener Strahl verfehlt: Hintergrund (gestrichelt)",
        ),
        pal.muted,
        pal,
    );
    if done_paths.contains(&"") {
        note(
            p,
            2,
            &format!(
                "{}: I = {}",
                lang.pick("pixel intensity", "Intensität des Pixels"),
                display(&r.intensity)
            ),
            pal.chosen,
            pal,
        );
    }
}

/// A point's name beside it, up and to the right.
fn name_beside(p: &mut Painter, at: [f32; 2], name: &str, colour: tiny_skia::Color) {
    p.text(
        [at[0] + 6.0 * p.ppp, at[1] - 8.0 * p.ppp],
        name,
        12.0,
        colour,
        Align::Left,
    );
}
