//! The scanline fill against an independent reference: the even-odd crossing test at every
//! integer pixel, in exact rational arithmetic, for thousands of random polygons (convex,
//! concave, self-intersecting, with collinear and repeated vertices and many vertices sharing a
//! scanline, which small coordinate ranges produce all the time).

use cg_core::Rational;
use cg_core::scanline::{
    Removal, Rule, ScanlineFill, ScanlineInput, fill_buffer, fill_spans, scanline,
};
use proptest::prelude::*;
use std::collections::BTreeSet;

type Pixels = BTreeSet<(i64, i64)>;

/// The crossings of row y: every edge with `y_min ≤ y < y_max` crosses it at
/// `s = a.x + (y − a.y)·(b.x − a.x)/(b.y − a.y)`, computed exactly.
fn crossings(v: &[[i64; 2]], y: i64) -> Vec<Rational> {
    let n = v.len();
    let mut out = Vec::new();
    for i in 0..n {
        let (mut a, mut b) = (v[i], v[(i + 1) % n]);
        if a[1] == b[1] {
            continue;
        }
        if a[1] > b[1] {
            std::mem::swap(&mut a, &mut b);
        }
        if !(a[1] <= y && y < b[1]) {
            continue;
        }
        let t = Rational::new(i128::from(y - a[1]), i128::from(b[1] - a[1])).expect("Δy > 0");
        let s = Rational::int(a[0])
            .checked_add(t.checked_mul(Rational::int(b[0] - a[0])).expect("exact"))
            .expect("exact");
        out.push(s);
    }
    out
}

/// Even-odd: pixel x of row y is inside when an odd number of crossings lie strictly right of it.
fn even_odd_inside_with(crossings: &[Rational], x: i64) -> bool {
    crossings.iter().filter(|s| **s > Rational::int(x)).count() % 2 == 1
}

fn even_odd_inside(v: &[[i64; 2]], x: i64, y: i64) -> bool {
    even_odd_inside_with(&crossings(v, y), x)
}

/// True when the integer point lies on an edge (exact cross product and bounding box).
fn on_boundary(v: &[[i64; 2]], x: i64, y: i64) -> bool {
    edges_through(v, x, y) > 0
}

fn edges_through(v: &[[i64; 2]], x: i64, y: i64) -> usize {
    let n = v.len();
    (0..n)
        .filter(|&i| {
            let (a, b) = (v[i], v[(i + 1) % n]);
            let cross = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
            cross == 0
                && a[0].min(b[0]) <= x
                && x <= a[0].max(b[0])
                && a[1].min(b[1]) <= y
                && y <= a[1].max(b[1])
        })
        .count()
}

fn bbox(v: &[[i64; 2]]) -> (i64, i64, i64, i64) {
    let xs = v.iter().map(|p| p[0]);
    let ys = v.iter().map(|p| p[1]);
    (
        xs.clone().min().expect("a polygon has vertices"),
        xs.max().expect("a polygon has vertices"),
        ys.clone().min().expect("a polygon has vertices"),
        ys.max().expect("a polygon has vertices"),
    )
}

fn reference(v: &[[i64; 2]], rule: Rule) -> Pixels {
    let (x0, x1, y0, y1) = bbox(v);
    let mut out = Pixels::new();
    for y in y0..=y1 {
        let row = crossings(v, y);
        for x in x0..=x1 {
            let inside = match rule {
                Rule::HalfOpen => even_odd_inside_with(&row, x),
                Rule::Closed => on_boundary(v, x, y) || even_odd_inside_with(&row, x),
            };
            if inside {
                out.insert((x, y));
            }
        }
    }
    out
}

fn traced(v: &[[i64; 2]], rule: Rule) -> ScanlineFill {
    scanline(&ScanlineInput {
        vertices: v.to_vec(),
        rule,
        removal: Removal::BeforeDrawing,
        colours: None,
    })
    .expect("valid polygon")
}

fn pixel_set(f: &ScanlineFill) -> Pixels {
    f.pixels().map(|[x, y]| (x, y)).collect()
}

/// Polygons of 3 to 12 vertices; the coordinate range is drawn too, so that tiny ranges give
/// repeated and collinear vertices and many shared scanlines.
fn polygon() -> impl Strategy<Value = Vec<[i64; 2]>> {
    prop_oneof![Just(3i64), Just(6), Just(12), Just(40)]
        .prop_flat_map(|r| prop::collection::vec(prop::array::uniform2(-r..=r), 3..=12))
}

/// Simple polygons (mostly concave): random points joined in the order of their angle around
/// their mean.
fn star_shaped() -> impl Strategy<Value = Vec<[i64; 2]>> {
    prop::collection::vec(prop::array::uniform2(-30i64..=30), 3..=16).prop_map(|mut v| {
        let n = v.len() as f64;
        let cx = v.iter().map(|p| p[0] as f64).sum::<f64>() / n;
        let cy = v.iter().map(|p| p[1] as f64).sum::<f64>() / n;
        v.sort_by(|a, b| {
            let ta = (a[1] as f64 - cy).atan2(a[0] as f64 - cx);
            let tb = (b[1] as f64 - cy).atan2(b[0] as f64 - cx);
            ta.total_cmp(&tb)
        });
        v
    })
}

/// A polygon with some vertices repeated in place (zero-length edges).
fn with_repeats() -> impl Strategy<Value = Vec<[i64; 2]>> {
    (
        polygon(),
        prop::collection::vec(any::<prop::sample::Index>(), 1..4),
    )
        .prop_map(|(mut v, idx)| {
            for i in idx {
                let k = i.index(v.len());
                let p = v[k];
                v.insert(k, p);
            }
            v
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn half_open_is_the_even_odd_interior(v in polygon()) {
        let f = traced(&v, Rule::HalfOpen);
        prop_assert_eq!(pixel_set(&f), reference(&v, Rule::HalfOpen));
        prop_assert_eq!(f.pixel_count as usize, pixel_set(&f).len());
    }

    #[test]
    fn closed_is_inside_or_on_the_boundary(v in polygon()) {
        let f = traced(&v, Rule::Closed);
        prop_assert_eq!(pixel_set(&f), reference(&v, Rule::Closed));
    }

}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn simple_concave_polygons(v in star_shaped()) {
        for rule in [Rule::HalfOpen, Rule::Closed] {
            let f = traced(&v, rule);
            prop_assert_eq!(pixel_set(&f), reference(&v, rule));
        }
    }

    #[test]
    fn repeated_vertices(v in with_repeats()) {
        for rule in [Rule::HalfOpen, Rule::Closed] {
            let f = traced(&v, rule);
            prop_assert_eq!(pixel_set(&f), reference(&v, rule));
        }
    }

    /// Every AET entry is the exact crossing: `x + k/Δy = x_lo + Δx·(y − y_lo)/Δy`, `0 ≤ k < Δy`,
    /// and the AET is sorted by it.
    #[test]
    fn aet_entries_are_exact(v in polygon()) {
        let f = traced(&v, Rule::HalfOpen);
        for row in &f.rows {
            for a in &row.aet {
                let e = f.edge_table.iter().find(|e| e.id == a.id).unwrap();
                prop_assert!(e.y_min <= row.y && row.y < e.y_max);
                prop_assert!(0 <= a.k && a.k < a.dy);
                let want = Rational::new(
                    i128::from(e.lower[0]) * i128::from(e.dy)
                        + i128::from(e.delta_x) * i128::from(row.y - e.y_min),
                    i128::from(e.dy),
                ).unwrap();
                prop_assert_eq!(&a.sx, want);
            }
            prop_assert!(row.aet.windows(2).all(|w| w[0].sx <= w[1].sx));
            prop_assert_eq!(row.aet.len() % 2, 0);
        }
    }

    /// The untraced fill gives the same runs as the trace, and the clipped buffer fill the
    /// visible part of them.
    #[test]
    fn untraced_fill_matches(v in polygon(), closed in any::<bool>()) {
        let rule = if closed { Rule::Closed } else { Rule::HalfOpen };
        let f = traced(&v, rule);
        let mut runs = Vec::new();
        fill_spans(&v, rule, |y, a, b| runs.push((y, a, b))).unwrap();
        let want: Vec<(i64, i64, i64)> = f
            .rows
            .iter()
            .flat_map(|r| r.spans.iter().map(move |s| (r.y, s[0], s[1])))
            .collect();
        prop_assert_eq!(runs, want);
        let (w, h) = (25usize, 20usize);
        let mut buf = vec![0u8; w * h];
        let n = fill_buffer(&v, rule, w, h, &mut buf, 1).unwrap();
        let visible: Pixels = pixel_set(&f)
            .into_iter()
            .filter(|&(x, y)| (0..w as i64).contains(&x) && (0..h as i64).contains(&y))
            .collect();
        prop_assert_eq!(n as usize, visible.len());
        for (x, y) in visible {
            prop_assert_eq!(buf[y as usize * w + x as usize], 1);
        }
    }

    /// The teaching mode only ever differs on scanlines through a vertex, and it reports
    /// exactly the difference from the correct order.
    #[test]
    fn after_drawing_differences_are_reported(v in polygon(), closed in any::<bool>()) {
        let rule = if closed { Rule::Closed } else { Rule::HalfOpen };
        let good = traced(&v, rule);
        let bad = scanline(&ScanlineInput {
            vertices: v.clone(),
            rule,
            removal: Removal::AfterDrawing,
            colours: None,
        }).unwrap();
        prop_assert_eq!(good.rows.len(), bad.rows.len());
        for (g, b) in good.rows.iter().zip(&bad.rows) {
            let gs: Pixels = g.spans.iter().flat_map(|s| (s[0]..=s[1]).map(|x| (x, g.y))).collect();
            let bs: Pixels = b.spans.iter().flat_map(|s| (s[0]..=s[1]).map(|x| (x, g.y))).collect();
            match &b.difference {
                None => prop_assert_eq!(&gs, &bs),
                Some(d) => {
                    prop_assert!(v.iter().any(|p| p[1] == g.y));
                    let missing: Pixels = d.missing.iter().flat_map(|s| (s[0]..=s[1]).map(|x| (x, g.y))).collect();
                    let extra: Pixels = d.extra.iter().flat_map(|s| (s[0]..=s[1]).map(|x| (x, g.y))).collect();
                    prop_assert_eq!(missing, gs.difference(&bs).copied().collect::<Pixels>());
                    prop_assert_eq!(extra, bs.difference(&gs).copied().collect::<Pixels>());
                    prop_assert!(gs != bs);
                }
            }
        }
    }
}

/// The reference itself on a case worked by hand: the pitfall quad's row 6.
#[test]
fn reference_sanity() {
    let q = [[6, 1], [16, 6], [11, 11], [1, 6]];
    let row6: Vec<i64> = reference(&q, Rule::HalfOpen)
        .into_iter()
        .filter(|p| p.1 == 6)
        .map(|p| p.0)
        .collect();
    assert_eq!(row6, (1..=15).collect::<Vec<_>>());
    assert!(on_boundary(&q, 16, 6) && !even_odd_inside(&q, 16, 6));
    assert_eq!(edges_through(&q, 1, 6), 2);
}
