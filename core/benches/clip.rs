//! Sutherland–Hodgman with exact arithmetic: a 9-vertex polygon typed with full double
//! precision (17 significant digits) against such a window, against a baseline measured in the
//! same run: the same polygon and window with small integer coordinates (the course's numbers).
//!
//! Run: `cargo bench -p cg-core --bench clip`; compare the two medians.

// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use cg_core::Rational;
use cg_core::clip::{ClipRegion, PolygonClipInput, clip_polygon};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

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

fn q(s: &str) -> Rational {
    Rational::parse(s).expect("a number")
}

/// The input, with every coordinate typed (`digits`) or rounded to an integer after scaling
/// by 10 (the same shape with small integers).
fn input(digits: bool) -> PolygonClipInput {
    let c = |s: &str| {
        if digits {
            q(s)
        } else {
            Rational::int((s.parse::<f64>().expect("a number") * 10.0).round() as i64)
        }
    };
    PolygonClipInput {
        subject: NINE.iter().map(|[x, y]| [c(x), c(y)]).collect(),
        clip: ClipRegion::Window(WINDOW.map(c)),
        on_edge: cg_core::clip::EdgeVertex::default(),
    }
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("clip_polygon");
    let small = input(false);
    let typed = input(true);
    g.bench_function("baseline: 9 vertices, small integers", |b| {
        b.iter(|| clip_polygon(black_box(&small)).expect("clips"));
    });
    g.bench_function("9 vertices, 17 significant digits", |b| {
        b.iter(|| clip_polygon(black_box(&typed)).expect("clips"));
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
