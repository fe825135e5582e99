//! Clipping typed input with full double precision (17 significant digits): the exact
//! arithmetic never refuses it, and agrees with the same clipping in `f64` within a tolerance.
#![allow(clippy::unwrap_used)]

use cg_core::Rational;
use cg_core::clip::{
    BitOrder, ClipRegion, LineClipInput, LineMethod, PolygonClipInput, clip_line, clip_polygon,
};
use proptest::prelude::*;

/// A number with 17 significant digits in (−10⁴, 10⁴), as typed: its text, read exactly and
/// as the nearest `f64`.
fn typed() -> impl Strategy<Value = (Rational, f64)> {
    (
        any::<bool>(),
        10_000_000_000_000_000u64..100_000_000_000_000_000,
        -4i32..4,
    )
        .prop_map(|(neg, mantissa, exp)| {
            let digits = mantissa.to_string();
            let text = format!(
                "{}{}.{}e{exp}",
                if neg { "-" } else { "" },
                &digits[..1],
                &digits[1..]
            );
            (
                Rational::parse(&text).unwrap(),
                text.parse::<f64>().unwrap(),
            )
        })
}

/// A window `x_min, y_min, x_max, y_max` from four typed numbers.
fn window() -> impl Strategy<Value = ([Rational; 4], [f64; 4])> {
    proptest::array::uniform4(typed()).prop_filter_map("an empty window", |[a, b, c, d]| {
        let (x0, x1) = if a.0 < c.0 { (a, c) } else { (c, a) };
        let (y0, y1) = if b.0 < d.0 { (b, d) } else { (d, b) };
        (x0.0 != x1.0 && y0.0 != y1.0)
            .then_some(([x0.0, y0.0, x1.0, y1.0], [x0.1, y0.1, x1.1, y1.1]))
    })
}

fn point() -> impl Strategy<Value = ([Rational; 2], [f64; 2])> {
    (typed(), typed()).prop_map(|((x, xf), (y, yf))| ([x, y], [xf, yf]))
}

/// Sutherland–Hodgman against the window in `f64`, the edges L, R, B, T in that order.
fn sh_f64(poly: &[[f64; 2]], w: [f64; 4]) -> Vec<[f64; 2]> {
    let wec: [&dyn Fn([f64; 2]) -> f64; 4] =
        [&|p| p[0] - w[0], &|p| w[2] - p[0], &|p| p[1] - w[1], &|p| {
            w[3] - p[1]
        }];
    let mut list = poly.to_vec();
    for e in wec {
        let input = std::mem::take(&mut list);
        for (i, &end) in input.iter().enumerate() {
            let start = input[(i + input.len() - 1) % input.len()];
            let (ws, we) = (e(start), e(end));
            if (ws >= 0.0) != (we >= 0.0) {
                let a = ws / (ws - we);
                list.push([
                    start[0] + a * (end[0] - start[0]),
                    start[1] + a * (end[1] - start[1]),
                ]);
            }
            if we >= 0.0 {
                list.push(end);
            }
        }
    }
    list
}

/// Liang–Barsky in `f64`: the visible part of `p1 p2` in the window.
fn lb_f64(w: [f64; 4], p1: [f64; 2], p2: [f64; 2]) -> Option<[[f64; 2]; 2]> {
    let d = [p2[0] - p1[0], p2[1] - p1[1]];
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-d[0], p1[0] - w[0]),
        (d[0], w[2] - p1[0]),
        (-d[1], p1[1] - w[1]),
        (d[1], w[3] - p1[1]),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else if p < 0.0 {
            t0 = t0.max(q / p);
        } else {
            t1 = t1.min(q / p);
        }
    }
    (t0 <= t1).then(|| {
        let at = |t: f64| [p1[0] + t * d[0], p1[1] + t * d[1]];
        [at(t0), at(t1)]
    })
}

/// The largest magnitude of the numbers, at least 1.
fn magnitude<'a>(xs: impl IntoIterator<Item = &'a f64>) -> f64 {
    xs.into_iter().fold(1.0, |m, x| m.max(x.abs()))
}

/// The signed area of a ring (shoelace).
fn area(ring: &[[f64; 2]]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        / 2.0
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// A polygon of 3–9 typed vertices against a typed window: clipped exactly (never
    /// refused), the result's area agrees with the `f64` clipping.
    #[test]
    fn seventeen_digit_polygons_clip(
        (w, wf) in window(),
        vertices in proptest::collection::vec(point(), 3..=9),
    ) {
        let subject: Vec<[Rational; 2]> = vertices.iter().map(|v| v.0.clone()).collect();
        let subject_f: Vec<[f64; 2]> = vertices.iter().map(|v| v.1).collect();
        let clip = clip_polygon(&PolygonClipInput {
            subject,
            clip: ClipRegion::Window(w),
            on_edge: cg_core::clip::EdgeVertex::default(),
        });
        let clip = match clip {
            Ok(c) => c,
            Err(e) => return Err(TestCaseError::fail(format!("refused: {e}"))),
        };
        // The last output list of Sutherland–Hodgman (before the trace drops repeated vertices
        // and measures the covered area).
        let last = clip.stages.last().map(|s| s.output.clone()).unwrap_or_default();
        let got: Vec<[f64; 2]> = last.iter().map(|p| [p[0].to_f64(), p[1].to_f64()]).collect();
        let want = sh_f64(&subject_f, wf);
        let scale = magnitude(wf.iter().chain(subject_f.iter().flatten()));
        let tol = 1e-9 * scale * scale;
        prop_assert!(cg_core::approx::close(area(&got), area(&want), tol), "areas {} and {}", area(&got), area(&want));
        if got.len() == want.len() {
            for (g, f) in got.iter().zip(&want) {
                prop_assert!((g[0] - f[0]).abs() <= 1e-9 * scale && (g[1] - f[1]).abs() <= 1e-9 * scale, "{g:?} vs {f:?}");
            }
        }
    }

    /// A typed segment against a typed window, both methods: clipped exactly (never refused),
    /// the visible part agrees with the `f64` outcode clipping.
    #[test]
    fn seventeen_digit_lines_clip((w, wf) in window(), (p1, p1f) in point(), (p2, p2f) in point()) {
        let scale = magnitude(wf.iter().chain(&p1f).chain(&p2f));
        let want = lb_f64(wf, p1f, p2f);
        for method in [LineMethod::Outcode, LineMethod::LiangBarsky] {
            let input = LineClipInput {
                window: w.clone(),
                from: p1.clone(),
                to: p2.clone(),
                method,
                bits: BitOrder::Lrbt,
            };
            let c = match clip_line(&input) {
                Ok(c) => c,
                Err(e) => return Err(TestCaseError::fail(format!("refused: {e}"))),
            };
            match (&c.visible, want) {
                (Some(v), Some(f)) => {
                    for (g, f) in v.iter().zip(f) {
                        prop_assert!(cg_core::approx::close(g[0].to_f64(), f[0], 1e-9 * scale));
                        prop_assert!(cg_core::approx::close(g[1].to_f64(), f[1], 1e-9 * scale));
                    }
                }
                (None, None) => {}
                // Only where the segment grazes the window within rounding.
                (Some(v), None) => {
                    let len = (v[1][0].to_f64() - v[0][0].to_f64()).hypot(v[1][1].to_f64() - v[0][1].to_f64());
                    prop_assert!(len <= 1e-9 * scale, "exact {v:?}, f64 nothing");
                }
                (None, Some(f)) => {
                    let len = (f[1][0] - f[0][0]).hypot(f[1][1] - f[0][1]);
                    prop_assert!(len <= 1e-9 * scale, "exact nothing, f64 {f:?}");
                }
            }
        }
    }
}

/// The case of the issue: 9 vertices with 17 significant digits against such a window.
#[test]
fn nine_vertices_with_seventeen_digits() {
    let q = |s: &str| Rational::parse(s).unwrap();
    let subject: Vec<[Rational; 2]> = NINE.iter().map(|[x, y]| [q(x), q(y)]).collect();
    let window = WINDOW.map(q);
    let c = clip_polygon(&PolygonClipInput {
        subject,
        clip: ClipRegion::Window(window),
        on_edge: cg_core::clip::EdgeVertex::default(),
    })
    .unwrap();
    assert!(!c.polygon.is_empty());
    let json = c.trace.to_json();
    assert!(
        json.contains("\"den\": \""),
        "long fractions are exact in the JSON"
    );
}

/// A 9-vertex polygon typed with full double precision (also used by the CLI test and the
/// bench).
const NINE: [[&str; 2]; 9] = [
    ["-0.73412095361208791", "0.12873451920034817"],
    ["0.51098234765012394", "-0.92817364501928374"],
    ["1.2839471029384756", "0.33910283746501928"],
    ["0.61029384756102938", "0.87162534987162534"],
    ["1.1928374650192837", "1.4019283746501928"],
    ["-0.19283746501928374", "1.2309182736450192"],
    ["-1.3019283746501928", "0.76192837465019283"],
    ["-0.58192837465019283", "0.40192837465019283"],
    ["-1.1029384756102938", "-0.61928374650192837"],
];

const WINDOW: [&str; 4] = [
    "-0.81726354019283746",
    "-0.51928374650192837",
    "0.91827364501928374",
    "1.0192837465019283",
];
