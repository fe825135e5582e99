//! Property tests of the clipping core over many random inputs, degenerate ones included
//! (points on edges, along edges, through corners, point segments, repeated vertices), with
//! exact oracles that do not reuse the algorithms under test.
#![allow(clippy::unwrap_used)]
// The oracle helpers take their numbers by value so the formulas read as on paper.
#![allow(clippy::needless_pass_by_value)]

use cg_core::Rational;
use cg_core::clip::line::outcode_clip_f64;
use cg_core::clip::{
    BitOrder, ClipError, ClipRegion, HomogeneousInput, LineClipInput, LineMethod, Point, Point4,
    PolygonClipInput, Primitive, Window, clip_homogeneous, clip_line, clip_polygon,
    twice_signed_area,
};
use proptest::prelude::*;

fn rq(n: i64, d: i64) -> Rational {
    Rational::new(i128::from(n), i128::from(d)).unwrap()
}

/// A window on the quarter grid.
fn window() -> impl Strategy<Value = [Rational; 4]> {
    prop_oneof![
        Just(Window::NDC.rect()),
        (-8i64..4, -8i64..4, 1i64..12, 1i64..12).prop_map(|(x, y, w, h)| [
            rq(x, 4),
            rq(y, 4),
            rq(x + w, 4),
            rq(y + h, 4)
        ]),
    ]
}

/// A coordinate: often exactly a window edge value, otherwise on the eighth grid.
fn coord(lo: Rational, hi: Rational) -> impl Strategy<Value = Rational> {
    prop_oneof![
        2 => Just(lo),
        2 => Just(hi),
        6 => (-40i64..=40).prop_map(|n| rq(n, 8)),
    ]
}

fn point_near(w: [Rational; 4]) -> impl Strategy<Value = Point> {
    (
        coord(w[0].clone(), w[2].clone()),
        coord(w[1].clone(), w[3].clone()),
    )
        .prop_map(|(x, y)| [x, y])
}

/// A window and a segment near it; one case in ten is a point segment.
fn line_case() -> impl Strategy<Value = ([Rational; 4], Point, Point)> {
    window().prop_flat_map(|w| {
        (
            Just(w.clone()),
            point_near(w.clone()),
            point_near(w),
            0u8..10,
        )
            .prop_map(|(w, a, b, k)| if k == 0 { (w, a.clone(), a) } else { (w, a, b) })
    })
}

fn sub(a: Rational, b: Rational) -> Rational {
    a.checked_sub(b).unwrap()
}
fn mul(a: Rational, b: Rational) -> Rational {
    a.checked_mul(b).unwrap()
}
fn add(a: Rational, b: Rational) -> Rational {
    a.checked_add(b).unwrap()
}

fn at(p1: Point, p2: Point, t: Rational) -> Point {
    [
        add(
            p1[0].clone(),
            mul(t.clone(), sub(p2[0].clone(), p1[0].clone())),
        ),
        add(p1[1].clone(), mul(t, sub(p2[1].clone(), p1[1].clone()))),
    ]
}

/// The parameter t of a point known to lie on the segment.
fn param(p1: Point, p2: Point, p: Point) -> Rational {
    let axis = usize::from(p1[0] == p2[0]);
    if p1[axis] == p2[axis] {
        return Rational::ZERO;
    }
    sub(p[axis].clone(), p1[axis].clone())
        .checked_div(sub(p2[axis].clone(), p1[axis].clone()))
        .unwrap()
}

fn inside(w: &[Rational; 4], p: Point) -> bool {
    p[0] >= w[0] && p[0] <= w[2] && p[1] >= w[1] && p[1] <= w[3]
}

/// Does the closed segment meet the closed window? Separating-axis test, exact: the window's
/// two axes and the segment's normal.
fn meets(w: &[Rational; 4], p1: Point, p2: Point) -> bool {
    let (lo_x, hi_x) = (
        p1[0].clone().min(p2[0].clone()),
        p1[0].clone().max(p2[0].clone()),
    );
    let (lo_y, hi_y) = (
        p1[1].clone().min(p2[1].clone()),
        p1[1].clone().max(p2[1].clone()),
    );
    if hi_x < w[0] || lo_x > w[2] || hi_y < w[1] || lo_y > w[3] {
        return false;
    }
    if p1 == p2 {
        return true;
    }
    let n = [
        sub(p2[1].clone(), p1[1].clone()),
        sub(p1[0].clone(), p2[0].clone()),
    ];
    let side = |c: Point| {
        add(
            mul(n[0].clone(), sub(c[0].clone(), p1[0].clone())),
            mul(n[1].clone(), sub(c[1].clone(), p1[1].clone())),
        )
    };
    let s: Vec<Rational> = [
        [w[0].clone(), w[1].clone()],
        [w[2].clone(), w[1].clone()],
        [w[2].clone(), w[3].clone()],
        [w[0].clone(), w[3].clone()],
    ]
    .into_iter()
    .map(side)
    .collect();
    !(s.iter().all(|v| *v > Rational::ZERO) || s.iter().all(|v| *v < Rational::ZERO))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 4000, ..ProptestConfig::default() })]

    /// Outcode and Liang–Barsky agree exactly; the visible part lies in the window, on the
    /// segment, in its direction; it is found exactly when the segment meets the window; it is
    /// maximal: just beyond each clipped end the segment is outside.
    #[test]
    fn line_clipping_is_exact_and_maximal((w, p1, p2) in line_case(), tbrl in any::<bool>()) {
        let bits = if tbrl { BitOrder::Tbrl } else { BitOrder::Lrbt };
        let input = LineClipInput { window: w.clone(), from: p1.clone(), to: p2.clone(), method: LineMethod::Outcode, bits };
        let oc = clip_line(&input).unwrap();
        let lb = clip_line(&LineClipInput { method: LineMethod::LiangBarsky, ..input }).unwrap();
        prop_assert_eq!(&oc.visible, &lb.visible);
        prop_assert_eq!(oc.frames.len(), oc.trace.steps.len());
        prop_assert_eq!(lb.frames.len(), lb.trace.steps.len());
        prop_assert_eq!(oc.visible.is_some(), meets(&w, p1.clone(), p2.clone()));
        if let Some([a, b]) = oc.visible.clone() {
            prop_assert!(inside(&w, a.clone()) && inside(&w, b.clone()));
            let (ta, tb) = (param(p1.clone(), p2.clone(), a.clone()), param(p1.clone(), p2.clone(), b.clone()));
            prop_assert_eq!(at(p1.clone(), p2.clone(), ta.clone()), a);
            prop_assert_eq!(at(p1.clone(), p2.clone(), tb.clone()), b);
            prop_assert!(Rational::ZERO <= ta && ta <= tb && tb <= Rational::ONE);
            if p1 != p2 {
                let eps = rq(1, 1_000_000_000);
                if ta > Rational::ZERO {
                    prop_assert!(!inside(&w, at(p1.clone(), p2.clone(), sub(ta, eps.clone()))));
                }
                if tb < Rational::ONE {
                    prop_assert!(!inside(&w, at(p1, p2, add(tb, eps))));
                }
            }
            // The outcode visits end with both codes zero.
            let last = oc.outcode_steps.last().unwrap();
            prop_assert!(last.oc_from.or(last.oc_to).is_zero());
        }
        // Every step carries both outcodes as bit strings in the chosen order.
        let s0 = &oc.trace.steps[0].data;
        prop_assert_eq!(s0["oc1"].as_str().unwrap(), oc.frames[0].oc_from.bits4(bits));
    }

    /// Reversing the segment reverses the visible part.
    #[test]
    fn reversing_reverses((w, p1, p2) in line_case()) {
        let a = clip_line(&LineClipInput { window: w.clone(), from: p1.clone(), to: p2.clone(), ..LineClipInput::default() }).unwrap();
        let b = clip_line(&LineClipInput { window: w, from: p2, to: p1, ..LineClipInput::default() }).unwrap();
        prop_assert_eq!(a.visible, b.visible.map(|[x, y]| [y, x]));
    }
}

/// A strictly star-shaped (hence simple) polygon on the eighth grid around a centre: lattice
/// offsets sorted exactly by angle, each turn around the centre less than 180°. Vertices may
/// repeat and may lie on the window's edges.
fn star(center: Point, k: usize) -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec(((-24i64..24, -24i64..24), any::<bool>()), k).prop_map(move |v| {
        let mut v: Vec<((i64, i64), bool)> = v.into_iter().filter(|(p, _)| *p != (0, 0)).collect();
        let half = |(x, y): (i64, i64)| y < 0 || (y == 0 && x < 0);
        v.sort_by(|(a, _), (b, _)| {
            half(*a)
                .cmp(&half(*b))
                .then_with(|| (b.0 * a.1).cmp(&(a.0 * b.1)))
        });
        v.dedup_by(|(a, _), (b, _)| half(*a) == half(*b) && a.0 * b.1 == a.1 * b.0);
        let n = v.len();
        let simple = n >= 3
            && (0..n).all(|i| {
                let (a, b) = (v[i].0, v[(i + 1) % n].0);
                a.0 * b.1 - a.1 * b.0 > 0
            });
        let mut out: Vec<Point> = Vec::new();
        if simple {
            for ((x, y), dup) in v {
                let p = [
                    add(center[0].clone(), rq(x, 8)),
                    add(center[1].clone(), rq(y, 8)),
                ];
                if dup {
                    out.push(p.clone());
                }
                out.push(p);
            }
        }
        out
    })
}

fn subject() -> impl Strategy<Value = Vec<Point>> {
    ((-16i64..16, -16i64..16), 3usize..10)
        .prop_flat_map(|((x, y), k)| star([rq(x, 8), rq(y, 8)], k))
        .prop_filter("three vertices", |v| v.len() >= 3)
}

/// Any polygon, not necessarily simple.
fn any_polygon() -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec((-24i64..24, -24i64..24), 3..9)
        .prop_map(|v| v.into_iter().map(|(x, y)| [rq(x, 8), rq(y, 8)]).collect())
}

fn area2(p: &[Point]) -> Rational {
    if p.len() < 3 {
        return Rational::ZERO;
    }
    twice_signed_area(p).unwrap()
}

fn abs(r: Rational) -> Rational {
    if r < Rational::ZERO { -r } else { r }
}

fn run(subject: &[Point], clip: ClipRegion) -> cg_core::clip::PolygonClip {
    clip_polygon(&PolygonClipInput {
        subject: subject.to_vec(),
        clip,
        on_edge: cg_core::clip::EdgeVertex::default(),
    })
    .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    /// Every output vertex is inside every clip edge; a subject inside the window comes back
    /// unchanged; clipping the result again changes nothing; area never grows.
    #[test]
    fn polygon_clipping_properties(s in subject(), w in window()) {
        let c = run(&s, ClipRegion::Window(w.clone()));
        prop_assert_eq!(c.frames.len(), c.trace.steps.len());
        for p in &c.polygon {
            prop_assert!(inside(&w, p.clone()));
        }
        for st in &c.stages {
            for p in &st.output {
                prop_assert!(c.edges[st.edge].wec(p).unwrap() >= Rational::ZERO);
            }
        }
        prop_assert!(c.area <= abs(area2(&s)).checked_div(Rational::int(2)).unwrap());
        let win_area = mul(sub(w[2].clone(), w[0].clone()), sub(w[3].clone(), w[1].clone()));
        prop_assert!(c.area <= win_area);
        if s.iter().all(|p| inside(&w, p.clone())) && c.area > Rational::ZERO {
            let mut d = s.clone();
            d.dedup();
            while d.len() > 1 && d.first() == d.last() { d.pop(); }
            prop_assert_eq!(&c.polygon, &d);
        }
        if !c.polygon.is_empty() {
            let again = run(&c.polygon, ClipRegion::Window(w));
            prop_assert_eq!(again.area, c.area);
            prop_assert_eq!(&again.polygon, &c.polygon);
        }
    }

    /// The window as a convex polygon, in both vertex orders and from any start vertex, gives
    /// exactly the same area as the window.
    #[test]
    fn window_as_convex_polygon(s in subject(), w in window(), start in 0usize..4, cw in any::<bool>()) {
        let direct = run(&s, ClipRegion::Window(w.clone()));
        let mut q = vec![[w[0].clone(), w[1].clone()], [w[2].clone(), w[1].clone()], [w[2].clone(), w[3].clone()], [w[0].clone(), w[3].clone()]];
        q.rotate_left(start);
        if cw { q.reverse(); }
        let convex = run(&s, ClipRegion::Convex(q));
        prop_assert_eq!(convex.area, direct.area);
        prop_assert_eq!(convex.polygon.is_empty(), direct.polygon.is_empty());
    }

    /// Areas add up: a line through a big square cuts it into two convex polygons; the parts of
    /// any simple subject in the two add up exactly to the subject's area.
    #[test]
    fn areas_add_up(s in subject(), a in -20i64..20, b in -20i64..20) {
        // The line from (a/8, −8) to (b/8, 8) splits the square [−8, 8]², which holds every
        // subject, into two quadrilaterals.
        let (four, m4) = (Rational::int(8), Rational::int(-8));
        let (xa, xb) = (rq(a, 8), rq(b, 8));
        let left = vec![[m4.clone(), m4.clone()], [xa.clone(), m4.clone()], [xb.clone(), four.clone()], [m4.clone(), four.clone()]];
        let right = vec![[xa, m4.clone()], [four.clone(), m4], [four.clone(), four.clone()], [xb, four]];
        let l = run(&s, ClipRegion::Convex(left));
        let r = run(&s, ClipRegion::Convex(right));
        let whole = abs(area2(&s)).checked_div(Rational::int(2)).unwrap();
        prop_assert_eq!(add(l.area, r.area), whole);
    }

    /// Anything (non-simple subjects, collinear or repeated vertices, bad clip polygons) gives a
    /// result or a clear error, never a panic; a result's vertices are inside.
    #[test]
    fn never_panics(s in any_polygon(), q in any_polygon()) {
        match clip_polygon(&PolygonClipInput { subject: s, clip: ClipRegion::Convex(q), on_edge: cg_core::clip::EdgeVertex::default() }) {
            Ok(c) => {
                for p in &c.polygon {
                    for e in &c.edges {
                        prop_assert!(e.wec(p).unwrap() >= Rational::ZERO);
                    }
                }
            }
            Err(e) => prop_assert!(matches!(
                e,
                ClipError::NotConvex { .. }
                    | ClipError::CollinearClipPolygon
                    | ClipError::RepeatedClipVertex { .. }
            ), "{e}"),
        }
    }
}

fn p4(x: i64, y: i64, z: i64, w: i64) -> Point4 {
    [rq(x, 8), rq(y, 8), rq(z, 8), rq(w, 8)]
}

fn vertex4() -> impl Strategy<Value = Point4> {
    (-24i64..24, -24i64..24, -24i64..24, -16i64..24)
        .prop_map(|(x, y, z, w)| p4(x, y, z, w))
        .prop_filter("not the zero vector", |v| {
            v.iter().any(|c| *c != Rational::ZERO)
        })
}

fn ndc_ring(h: &cg_core::clip::HomogeneousClip) -> Vec<[Rational; 3]> {
    let mut v: Vec<[Rational; 3]> = h.clipped.iter().map(|c| c.ndc.clone().unwrap()).collect();
    v.dedup();
    while v.len() > 1 && v.first() == v.last() {
        v.pop();
    }
    v
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    /// In the plane z = 0, w = 1 homogeneous clipping is 2D clipping against NDC.
    #[test]
    fn homogeneous_in_the_plane_is_2d(s in subject(), (_, p1, p2) in line_case()) {
        let tri = [s[0].clone(), s[1].clone(), s[2].clone()];
        let lift = |p: Point| [p[0].clone(), p[1].clone(), Rational::ZERO, Rational::ONE];
        let h = clip_homogeneous(&HomogeneousInput {
            primitive: Primitive::Triangle(tri.clone().map(lift)),
            bits: BitOrder::Lrbt,
        }).unwrap();
        let flat = run(&tri, ClipRegion::Window(Window::NDC.rect()));
        if flat.area > Rational::ZERO {
            let ours: Vec<Point> = h.clipped.iter().map(|c| [c.clip[0].clone(), c.clip[1].clone()]).collect();
            prop_assert_eq!(ours, flat.polygon);
        }
        let h = clip_homogeneous(&HomogeneousInput {
            primitive: Primitive::Segment([lift(p1.clone()), lift(p2.clone())]),
            bits: BitOrder::Lrbt,
        }).unwrap();
        let l = clip_line(&LineClipInput { window: Window::NDC.rect(), from: p1, to: p2, ..LineClipInput::default() }).unwrap();
        let ours = (h.clipped.len() == 2).then(|| {
            [[h.clipped[0].clip[0].clone(), h.clipped[0].clip[1].clone()], [h.clipped[1].clip[0].clone(), h.clipped[1].clip[1].clone()]]
        });
        prop_assert_eq!(ours, l.visible);
    }

    /// Clipped vertices satisfy all six inequalities, have w > 0 and land in the NDC cube;
    /// scaling the input vertices by positive factors changes nothing after the divide.
    #[test]
    fn homogeneous_properties(a in vertex4(), b in vertex4(), c in vertex4(), k in prop::array::uniform3(1i64..5)) {
        let run4 = |prim| clip_homogeneous(&HomogeneousInput { primitive: prim, bits: BitOrder::Lrbt }).unwrap();
        let scale = |p: Point4, s: i64| p.map(|x| mul(x, rq(s, 2)));
        for prim in [Primitive::Triangle([a.clone(), b.clone(), c.clone()]), Primitive::Segment([a.clone(), b.clone()]), Primitive::Point(a.clone())] {
            let h = run4(prim);
            prop_assert_eq!(h.frames.len(), h.trace.steps.len());
            for v in &h.clipped {
                for wec in cg_core::clip::clip_space_wec(&v.clip).unwrap() {
                    prop_assert!(wec >= Rational::ZERO);
                }
                prop_assert!(v.clip[3] > Rational::ZERO);
                let ndc = v.ndc.clone().unwrap();
                prop_assert!(ndc.iter().all(|x| *x >= Rational::int(-1) && *x <= Rational::ONE));
            }
            // A vertex with w ≤ 0 is never inside.
            for (v, oc) in h.vertices.iter().zip(&h.outcodes) {
                if v[3] <= Rational::ZERO {
                    prop_assert!(!oc.is_zero());
                }
            }
        }
        let h = run4(Primitive::Triangle([a.clone(), b.clone(), c.clone()]));
        let hs = run4(Primitive::Triangle([scale(a.clone(), k[0]), scale(b.clone(), k[1]), scale(c, k[2])]));
        prop_assert_eq!(ndc_ring(&h), ndc_ring(&hs));
        let h = run4(Primitive::Segment([a.clone(), b.clone()]));
        let hs = run4(Primitive::Segment([scale(a, k[0]), scale(b, k[1])]));
        prop_assert_eq!(ndc_ring(&h), ndc_ring(&hs));
    }
}

/// The pitfall of SYLLABUS 7.1, measured: in floating point, without setting the clipped
/// coordinate onto the edge, the outcode loop rejects a few per cent of the visible segments.
#[test]
fn snapping_pitfall_measured() {
    let mut state: u64 = 0x5eed;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let (n, mut visible, mut lost, mut lost_snapped) = (20_000, 0, 0, 0);
    for _ in 0..n {
        let mut c = || ((-2.0 + 4.0 * next()) * 100.0).round() / 100.0;
        let (p1, p2) = ([c(), c()], [c(), c()]);
        let exact = clip_line(&LineClipInput {
            from: p1.map(|v| Rational::parse(&v.to_string()).unwrap()),
            to: p2.map(|v| Rational::parse(&v.to_string()).unwrap()),
            ..LineClipInput::default()
        })
        .unwrap();
        if exact.visible.is_some() {
            visible += 1;
            let w = [-1.0, -1.0, 1.0, 1.0];
            lost += usize::from(outcode_clip_f64(w, p1, p2, false).is_none());
            lost_snapped += usize::from(outcode_clip_f64(w, p1, p2, true).is_none());
        }
    }
    let rate = lost as f64 / visible as f64;
    println!(
        "visible {visible}, lost without snapping {lost} ({:.2} %), with snapping {lost_snapped}",
        100.0 * rate
    );
    assert!(rate > 0.01 && rate < 0.1, "{rate}");
    assert_eq!(lost_snapped, 0);
}

/// The lesson's concrete example: P1 = (0.21, 1.55), P2 = (0.51, −1.94) against NDC. At B,
/// α = 2.55/3.49 and the float y of P2′ is −1.0000000000000002: the B bit stays set and the
/// segment is lost; exactly, P2′ = (14979/34900, −1).
#[test]
fn snapping_pitfall_example() {
    let w = [-1.0, -1.0, 1.0, 1.0];
    assert_eq!(
        outcode_clip_f64(w, [0.21, 1.55], [0.51, -1.94], false),
        None
    );
    let snapped = outcode_clip_f64(w, [0.21, 1.55], [0.51, -1.94], true).unwrap();
    cg_core::assert_close!(snapped[1][1], -1.0, f64::EPSILON);
    let exact = clip_line(&LineClipInput {
        from: [rq(21, 100), rq(155, 100)],
        to: [rq(51, 100), rq(-194, 100)],
        ..LineClipInput::default()
    })
    .unwrap();
    assert_eq!(
        exact.visible,
        Some([
            [rq(8979, 34900), Rational::ONE],
            [rq(14979, 34900), Rational::int(-1)]
        ])
    );
}
