// The oracle helpers take their numbers by value so the formulas read as on paper.
#![allow(clippy::needless_pass_by_value)]
//! Window-to-viewport mapping: exact properties over random decimal input, and hand-worked exam
//! tables with non-terminating fractions.
//!
//! The oracle is the formula of SYLLABUS 7.2 written out here with exact rationals,
//! `q_x = x^V_min + (x^V_max − x^V_min)/(x^W_max − x^W_min) · (p_x − x^W_min)` (likewise y; with the
//! raster y axis down, y is measured from the window's top), and geometric facts that hold for any
//! correct mapping: corners go to corners, relative positions are kept, the letterboxed image is
//! centred and has the window's aspect ratio.

use cg_core::Rational;
use cg_core::trace::{Frac, Trace, Value};
use cg_core::wtv::{Wtv, WtvError, WtvInput, YAxis, wtv};
use proptest::prelude::*;
use std::ops::{Add, Div, Mul, Sub};

/// A rational with panicking operators, for readable test formulas (the inputs are small).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
struct Q(Rational);

impl Add for Q {
    type Output = Q;
    fn add(self, o: Q) -> Q {
        Q(self.0.checked_add(o.0).expect("add"))
    }
}
impl Sub for Q {
    type Output = Q;
    fn sub(self, o: Q) -> Q {
        Q(self.0.checked_sub(o.0).expect("sub"))
    }
}
impl Mul for Q {
    type Output = Q;
    fn mul(self, o: Q) -> Q {
        Q(self.0.checked_mul(o.0).expect("mul"))
    }
}
impl Div for Q {
    type Output = Q;
    fn div(self, o: Q) -> Q {
        Q(self.0.checked_div(o.0).expect("div"))
    }
}

fn q(s: &str) -> Q {
    Q(Rational::parse(s).expect("a number"))
}

fn qi(n: i64) -> Q {
    Q(Rational::int(n))
}

fn qs<const N: usize>(r: [Rational; N]) -> [Q; N] {
    r.map(Q)
}

/// An exact decimal with up to three places in [−20, 20].
fn decimal() -> impl Strategy<Value = Rational> {
    (-20_000i64..=20_000, 0u32..=3)
        .prop_map(|(n, k)| Rational::new(i128::from(n), 10i128.pow(k)).expect("a decimal"))
}

/// A positive exact decimal in (0, 20].
fn positive() -> impl Strategy<Value = Rational> {
    (1i64..=20_000, 0u32..=3)
        .prop_map(|(n, k)| Rational::new(i128::from(n), 10i128.pow(k)).expect("a decimal"))
}

/// A rectangle `x_min, y_min, x_max, y_max` with `min < max`.
fn rect() -> impl Strategy<Value = [Rational; 4]> {
    (decimal(), decimal(), positive(), positive()).prop_map(|(x, y, w, h)| {
        let (x, y, w, h) = (Q(x), Q(y), Q(w), Q(h));
        [x.0.clone(), y.0.clone(), (x + w).0, (y + h).0]
    })
}

fn y_axis() -> impl Strategy<Value = YAxis> {
    prop_oneof![Just(YAxis::Up), Just(YAxis::Down)]
}

fn input() -> impl Strategy<Value = WtvInput> {
    (
        rect(),
        rect(),
        prop::collection::vec((decimal(), decimal()).prop_map(|(x, y)| [x, y]), 0..6),
        y_axis(),
        any::<bool>(),
    )
        .prop_map(|(window, viewport, points, y_axis, letterbox)| WtvInput {
            window,
            viewport,
            points,
            y_axis,
            letterbox,
        })
}

fn map(input: &WtvInput) -> Wtv {
    wtv(input).expect("a valid mapping")
}

/// The formula of the course, without letterboxing.
fn formula(input: &WtvInput, p: [Rational; 2]) -> [Q; 2] {
    let [wx0, wy0, wx1, wy1] = qs(input.window.clone());
    let [vx0, vy0, vx1, vy1] = qs(input.viewport.clone());
    let [px, py] = qs(p);
    let qx = vx0.clone() + (vx1 - vx0) / (wx1 - wx0.clone()) * (px - wx0);
    let qy = match input.y_axis {
        YAxis::Up => vy0.clone() + (vy1 - vy0) / (wy1 - wy0.clone()) * (py - wy0),
        YAxis::Down => vy0.clone() + (vy1 - vy0) / (wy1.clone() - wy0) * (wy1 - py),
    };
    [qx, qy]
}

/// `M · (p, 1)` with the full 3×3 product.
fn apply(m: &[[Rational; 3]; 3], p: [Rational; 2]) -> [Q; 3] {
    let v = [Q(p[0].clone()), Q(p[1].clone()), qi(1)];
    std::array::from_fn(|r| (0..3).fold(qi(0), |acc, c| acc + Q(m[r][c].clone()) * v[c].clone()))
}

/// The four window corners, as `[bottom-left, bottom-right, top-left, top-right]`.
fn corners(r: [Rational; 4]) -> Vec<[Rational; 2]> {
    vec![
        [r[0].clone(), r[1].clone()],
        [r[2].clone(), r[1].clone()],
        [r[0].clone(), r[3].clone()],
        [r[2].clone(), r[3].clone()],
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// The plain mapping sends the window's corners to the viewport's corners; with y down the
    /// window's top-left goes to (x_min^V, y_min^V).
    #[test]
    fn corners_go_to_corners(window in rect(), viewport in rect(), y in y_axis()) {
        let input = WtvInput { window: window.clone(), viewport: viewport.clone(), points: corners(window), y_axis: y, letterbox: false };
        let w = map(&input);
        let [vx0, vy0, vx1, vy1] = viewport.clone();
        let expect = match y {
            YAxis::Up => vec![[vx0.clone(), vy0.clone()], [vx1.clone(), vy0], [vx0, vy1.clone()], [vx1, vy1]],
            YAxis::Down => vec![[vx0.clone(), vy1.clone()], [vx1.clone(), vy1], [vx0, vy0.clone()], [vx1, vy0]],
        };
        prop_assert_eq!(&w.images, &expect);
        prop_assert_eq!(w.image_rect, viewport);
        prop_assert_eq!(w.scale, w.plain_scale);
        // Corners lie on the window's edges, which belong to the window.
        for row in &w.trace.table.rows {
            prop_assert_eq!(&row.cells[5], &Value::from("✓"));
        }
    }

    /// Images equal the formula and the matrix times (p, 1); the matrix has the course's shape.
    #[test]
    fn images_are_the_formula_and_the_matrix(input in input()) {
        let w = map(&input);
        prop_assert_eq!(w.images.len(), input.points.len());
        let m = &w.viewport_from_window;
        let z = Rational::ZERO;
        prop_assert_eq!([m[0][1].clone(), m[1][0].clone(), m[2][0].clone(), m[2][1].clone(), m[2][2].clone()], [z.clone(), z.clone(), z.clone(), z, Rational::ONE]);
        let [sx, sy] = w.scale;
        prop_assert_eq!(&m[0][0], sx);
        prop_assert_eq!(&m[1][1], if input.y_axis == YAxis::Down { -sy } else { sy });
        for (p, img) in input.points.iter().zip(&w.images) {
            let h = apply(m, p.clone());
            prop_assert_eq!([h[0].0.clone(), h[1].0.clone(), h[2].0.clone()], [img[0].clone(), img[1].clone(), Rational::ONE]);
            if !input.letterbox {
                let f = formula(&input, p.clone());
                prop_assert_eq!(&[f[0].0.clone(), f[1].0.clone()], img, "P = {:?}", p);
            }
        }
        // The trace table lists the same points and images, exactly.
        let rows = &w.trace.table.rows;
        prop_assert_eq!(rows.len(), input.points.len());
        for (i, (row, (p, img))) in rows.iter().zip(input.points.iter().zip(&w.images)).enumerate() {
            prop_assert_eq!(&row.cells[0], &Value::from(i + 1));
            for (cell, r) in row.cells[1..5].iter().zip([p[0].clone(), p[1].clone(), img[0].clone(), img[1].clone()]) {
                prop_assert_eq!(cell, &Value::exact(r));
            }
            let s = row.step.expect("row → step");
            prop_assert_eq!(w.trace.steps[s].row, Some(i));
            // In the window ⇔ the plain image in the viewport (the mapping is monotone per axis).
            let [ref wx0, ref wy0, ref wx1, ref wy1] = input.window;
            let inside = (wx0..=wx1).contains(&p[0]) && (wy0..=wy1).contains(&p[1]);
            prop_assert_eq!(&row.cells[5], &Value::from(if inside { "✓" } else { "✗" }));
            let [ref rx0, ref ry0, ref rx1, ref ry1] = w.image_rect;
            prop_assert_eq!(inside, (rx0..=rx1).contains(&img[0]) && (ry0..=ry1).contains(&img[1]));
        }
        let back = Trace::from_json(&w.trace.to_json()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(&back, &w.trace);
    }

    /// Letterboxed: one scale s = min(s_x, s_y); the image rectangle is centred, lies in the
    /// viewport, fills it along one axis and has the window's aspect ratio exactly; the window's
    /// corners go to its corners.
    #[test]
    fn letterbox_is_centred_with_the_window_aspect(window in rect(), viewport in rect(), y in y_axis()) {
        let input = WtvInput { window: window.clone(), viewport: viewport.clone(), points: corners(window.clone()), y_axis: y, letterbox: true };
        let w = map(&input);
        let [wx0, wy0, wx1, wy1] = qs(window);
        let [vx0, vy0, vx1, vy1] = qs(viewport.clone());
        let (sx, sy) = ((vx1.clone() - vx0.clone()) / (wx1.clone() - wx0.clone()), (vy1.clone() - vy0.clone()) / (wy1.clone() - wy0.clone()));
        let s = sx.clone().min(sy.clone());
        prop_assert_eq!(&w.plain_scale, &[sx.0, sy.0]);
        prop_assert_eq!(&w.scale, &[s.0.clone(), s.0]);
        let [rx0, ry0, rx1, ry1] = qs(w.image_rect.clone());
        prop_assert_eq!(rx0.clone() - vx0.clone(), vx1.clone() - rx1.clone(), "centred in x");
        prop_assert_eq!(ry0.clone() - vy0.clone(), vy1.clone() - ry1.clone(), "centred in y");
        prop_assert!(vx0 <= rx0 && rx1 <= vx1 && vy0 <= ry0 && ry1 <= vy1, "inside the viewport");
        prop_assert!((rx0 == vx0 && rx1 == vx1) || (ry0 == vy0 && ry1 == vy1), "fills one axis");
        prop_assert_eq!((rx1.clone() - rx0.clone()) * (wy1.clone() - wy0.clone()), (ry1.clone() - ry0.clone()) * (wx1.clone() - wx0.clone()), "aspect ratio");
        prop_assert_eq!(w.aspect_equal, (wx1 - wx0) / (wy1 - wy0) == (vx1 - vx0) / (vy1 - vy0));
        if w.aspect_equal {
            prop_assert_eq!(&w.image_rect, &viewport);
        }
        let r = w.image_rect.clone();
        let expect = match y {
            YAxis::Up => vec![[r[0].clone(), r[1].clone()], [r[2].clone(), r[1].clone()], [r[0].clone(), r[3].clone()], [r[2].clone(), r[3].clone()]],
            YAxis::Down => vec![[r[0].clone(), r[3].clone()], [r[2].clone(), r[3].clone()], [r[0].clone(), r[1].clone()], [r[2].clone(), r[1].clone()]],
        };
        prop_assert_eq!(&w.images, &expect);
    }

    /// A point at relative position t in the window (t may lie outside [0, 1]) is at relative
    /// position t in the viewport (1 − t_y with y down), or in the image rectangle when
    /// letterboxed.
    #[test]
    fn relative_positions_are_kept(
        window in rect(),
        viewport in rect(),
        y in y_axis(),
        letterbox in any::<bool>(),
        ts in prop::collection::vec(((-50i64..=150), (-50i64..=150), 1i64..=12), 1..6),
    ) {
        let [wx0, wy0, wx1, wy1] = qs(window.clone());
        let t: Vec<[Q; 2]> = ts.iter().map(|&(a, b, d)| [qi(a) / qi(d * 25), qi(b) / qi(d * 25)]).collect();
        let points = t.iter().map(|[tx, ty]| [(wx0.clone() + tx.clone() * (wx1.clone() - wx0.clone())).0, (wy0.clone() + ty.clone() * (wy1.clone() - wy0.clone())).0]).collect();
        let input = WtvInput { window, viewport, points, y_axis: y, letterbox };
        let w = map(&input);
        let [rx0, ry0, rx1, ry1] = qs(w.image_rect);
        for ([tx, ty], img) in t.iter().zip(&w.images) {
            let [qx, qy] = qs(img.clone());
            prop_assert_eq!(&((qx - rx0.clone()) / (rx1.clone() - rx0.clone())), tx);
            let rel_y = (qy - ry0.clone()) / (ry1.clone() - ry0.clone());
            match y {
                YAxis::Up => prop_assert_eq!(&rel_y, ty),
                YAxis::Down => prop_assert_eq!(rel_y, qi(1) - ty.clone()),
            }
        }
    }

    /// A rectangle with min ≥ max on an axis is refused with a clear error naming it.
    #[test]
    fn degenerate_rectangles_are_errors(
        window in rect(),
        viewport in rect(),
        which in 0usize..4,
        shrink in prop_oneof![Just(0i64), 1i64..=1000],
    ) {
        // which: 0 = window x, 1 = window y, 2 = viewport x, 3 = viewport y.
        let (mut window, mut viewport) = (window, viewport);
        let r = if which < 2 { &mut window } else { &mut viewport };
        let axis = which % 2;
        r[axis + 2] = (Q(r[axis].clone()) - qi(shrink) / qi(100)).0;
        let input = WtvInput { window: window.clone(), viewport: viewport.clone(), points: vec![[Rational::ZERO; 2]], ..WtvInput::default() };
        let err = wtv(&input).expect_err("degenerate");
        let (what, ax) = (if which < 2 { "window" } else { "viewport" }, if axis == 0 { "x" } else { "y" });
        match &err {
            WtvError::Degenerate { what: w, axis: a, min, max } => {
                prop_assert_eq!((*w, *a), (what, ax));
                let rr = if which < 2 { window } else { viewport };
                prop_assert_eq!(min, &rr[axis].to_string());
                prop_assert_eq!(max, &rr[axis + 2].to_string());
            }
            other => prop_assert!(false, "{:?}", other),
        }
        let text = err.to_string();
        prop_assert!(text.starts_with(what) && text.contains(&format!("{ax}_max")), "{}", text);
    }

    /// Huge or extreme exact numbers: a mapping or an error, never a panic.
    #[test]
    fn extreme_numbers_never_panic(
        nums in prop::array::uniform10(prop_oneof![
            any::<i128>(),
            Just(i128::MAX),
            Just(i128::MIN + 1),
            Just(1i128 << 63),
            Just(-(1i128 << 64)),
            -1000i128..=1000,
        ]),
        dens in prop::array::uniform10(prop_oneof![1i128..=1000, any::<i128>()]),
        y in y_axis(),
        letterbox in any::<bool>(),
    ) {
        let r: Vec<Rational> = nums
            .iter()
            .zip(&dens)
            .map(|(&n, &d)| Rational::new(n, d).unwrap_or(Rational::ONE))
            .collect();
        let input = WtvInput {
            window: [r[0].clone(), r[1].clone(), r[2].clone(), r[3].clone()],
            viewport: [r[4].clone(), r[5].clone(), r[6].clone(), r[7].clone()],
            points: vec![[r[8].clone(), r[9].clone()]],
            y_axis: y,
            letterbox,
        };
        match wtv(&input) {
            Ok(w) => {
                // The matrix form agrees with the formula wherever the formula is computable.
                let [sx, sy] = w.scale;
                let [ox, oy] = [w.image_rect[0].clone(), w.image_rect[1].clone()];
                let (wx0, wy0, wy1) = (r[0].clone(), r[1].clone(), r[3].clone());
                let qx = r[8].checked_sub(wx0).and_then(|d| sx.checked_mul(d)).and_then(|d| ox.checked_add(d));
                let dy = if y == YAxis::Up { r[9].checked_sub(wy0) } else { wy1.checked_sub(&r[9]) };
                let qy = dy.and_then(|d| sy.checked_mul(d)).and_then(|d| oy.checked_add(d));
                if let (Ok(qx), Ok(qy)) = (qx, qy) {
                    prop_assert_eq!(&w.images[0], &[qx, qy]);
                }
            }
            Err(WtvError::Degenerate { .. }) => {}
            Err(other) => prop_assert!(false, "unexpected error {:?}", other),
        }
    }
}

/// A value as the trace shows it: an integer, a terminating decimal or a fraction.
fn frac(num: i64, den: i64) -> Value {
    Value::Frac(Frac { num, den })
}

/// Exam example, worked by hand. Window [−2, 4] × [−1, 2], viewport [0, 100] × [0, 70]:
/// `s_x = 100/6 = 50/3`, `s_y = 70/3`; aspect ratios 2 and 10/7 differ, `s_x/s_y = 5/7`.
///
/// | P           | q (y up)          | q (y down)        | q (letterbox, y up) |
/// |-------------|-------------------|-------------------|---------------------|
/// | (1, 1)      | (50, 140/3)       | (50, 70/3)        | (50, 130/3)         |
/// | (0, 0)      | (100/3, 70/3)     | (100/3, 140/3)    | (100/3, 80/3)       |
/// | (3.5, −0.25)| (275/3, 17.5)     | (275/3, 52.5)     | (275/3, 22.5)       |
/// | (5, −2)     | (350/3, −70/3)    | (350/3, 280/3)    | (350/3, −20/3)      |
///
/// Letterbox: `s = 50/3`, image 100 × 50, `o_x = 0`, `o_y = (70 − 50)/2 = 10`, rect [0,100]×[10,60].
#[test]
fn exam_example_with_thirds() {
    let window = qs([
        Rational::int(-2),
        Rational::int(-1),
        Rational::int(4),
        Rational::int(2),
    ]);
    let viewport = [qi(0), qi(0), qi(100), qi(70)];
    let points = [
        [q("1"), q("1")],
        [q("0"), q("0")],
        [q("3.5"), q("-0.25")],
        [q("5"), q("-2")],
    ];
    let input = WtvInput {
        window: window.map(|r| r.0),
        viewport: viewport.map(|r| r.0),
        points: points.iter().map(|p| p.clone().map(|r| r.0)).collect(),
        y_axis: YAxis::Up,
        letterbox: false,
    };
    let up = map(&input);
    let expect_up = [
        ["50", "140/3"],
        ["100/3", "70/3"],
        ["275/3", "17.5"],
        ["350/3", "-70/3"],
    ];
    assert_eq!(
        up.images,
        expect_up.map(|p| p.map(|s| q(s).0)).to_vec(),
        "y up"
    );
    assert_eq!(up.scale, [q("50/3").0, q("70/3").0]);
    assert!(!up.aspect_equal);
    assert_eq!(
        up.viewport_from_window,
        [
            [q("50/3").0, Rational::ZERO, q("100/3").0],
            [Rational::ZERO, q("70/3").0, q("70/3").0],
            [Rational::ZERO, Rational::ZERO, Rational::ONE],
        ]
    );
    // The table a student writes, with exact fractions where the decimal does not terminate.
    let cells: Vec<Vec<Value>> = up
        .trace
        .table
        .rows
        .iter()
        .map(|r| r.cells.clone())
        .collect();
    assert_eq!(
        cells,
        vec![
            vec![
                Value::Int(1),
                Value::Int(1),
                Value::Int(1),
                Value::Int(50),
                frac(140, 3),
                "✓".into()
            ],
            vec![
                Value::Int(2),
                Value::Int(0),
                Value::Int(0),
                frac(100, 3),
                frac(70, 3),
                "✓".into()
            ],
            vec![
                Value::Int(3),
                Value::Num(3.5),
                Value::Num(-0.25),
                frac(275, 3),
                Value::Num(17.5),
                "✓".into()
            ],
            vec![
                Value::Int(4),
                Value::Int(5),
                Value::Int(-2),
                frac(350, 3),
                frac(-70, 3),
                "✗".into()
            ],
        ]
    );
    // The aspect step shows both ratios and s_x/s_y = 5/7.
    let aspect = &up.trace.steps[2];
    assert_eq!(aspect.get("Δx_W/Δy_W"), Some(&Value::Int(2)));
    assert_eq!(aspect.get("Δx_V/Δy_V"), Some(&frac(10, 7)));
    assert_eq!(aspect.get("s_x/s_y"), Some(&frac(5, 7)));
    assert_eq!(aspect.message.key, "wtv.msg.aspect_differs");
    let keys: Vec<&str> = up.trace.summary.iter().map(|m| m.key.as_str()).collect();
    assert!(
        keys.contains(&"wtv.sum.distorted") && keys.contains(&"wtv.sum.outside"),
        "{keys:?}"
    );

    let down = map(&WtvInput {
        y_axis: YAxis::Down,
        ..input.clone()
    });
    let expect_down = [
        ["50", "70/3"],
        ["100/3", "140/3"],
        ["275/3", "52.5"],
        ["350/3", "280/3"],
    ];
    assert_eq!(
        down.images,
        expect_down.map(|p| p.map(|s| q(s).0)).to_vec(),
        "y down"
    );
    assert_eq!(
        down.viewport_from_window[1],
        [Rational::ZERO, q("-70/3").0, q("140/3").0]
    );

    let lb = map(&WtvInput {
        letterbox: true,
        ..input.clone()
    });
    let expect_lb = [
        ["50", "130/3"],
        ["100/3", "80/3"],
        ["275/3", "22.5"],
        ["350/3", "-20/3"],
    ];
    assert_eq!(
        lb.images,
        expect_lb.map(|p| p.map(|s| q(s).0)).to_vec(),
        "letterbox"
    );
    assert_eq!(lb.scale, [q("50/3").0, q("50/3").0]);
    assert_eq!(lb.image_rect, [qi(0), qi(10), qi(100), qi(60)].map(|r| r.0));
    let step = lb
        .trace
        .steps
        .iter()
        .find(|s| s.line == Some(3))
        .expect("letterbox step");
    assert_eq!(step.get("s"), Some(&frac(50, 3)));
    assert_eq!(step.get("o_x"), Some(&Value::Int(0)));
    assert_eq!(step.get("o_y"), Some(&Value::Int(10)));
}

/// A second exam-style example with decimal input and an offset viewport. Window
/// [−1.5, 1.5] × [−1, 1], viewport [10, 330] × [20, 260]: `s_x = 320/3`, `s_y = 120`.
/// (0.25, 0.5) ↦ (10 + 320/3·1.75, 20 + 120·1.5) = (590/3, 200);
/// (−1.2, −0.1) ↦ (10 + 320/3·0.3, 20 + 120·0.9) = (42, 128).
/// y down: `q_y = 20 + 120·(1 − p_y)`: 80 and 152. Matrix (y up): `t_x = 10 + 160 = 170`, `t_y = 140`.
#[test]
fn exam_example_decimal_window() {
    let r = |s: &str| q(s).0;
    let input = WtvInput {
        window: [r("-1.5"), r("-1"), r("1.5"), r("1")],
        viewport: [r("10"), r("20"), r("330"), r("260")],
        points: vec![[r("0.25"), r("0.5")], [r("-1.2"), r("-0.1")]],
        y_axis: YAxis::Up,
        letterbox: false,
    };
    let up = map(&input);
    assert_eq!(up.images, vec![[r("590/3"), r("200")], [r("42"), r("128")]]);
    assert_eq!(
        up.viewport_from_window[0],
        [r("320/3"), Rational::ZERO, r("170")]
    );
    assert_eq!(
        up.viewport_from_window[1],
        [Rational::ZERO, r("120"), r("140")]
    );
    let down = map(&WtvInput {
        y_axis: YAxis::Down,
        ..input
    });
    assert_eq!(
        down.images,
        vec![[r("590/3"), r("80")], [r("42"), r("152")]]
    );
    assert_eq!(
        down.viewport_from_window[1],
        [Rational::ZERO, r("-120"), r("140")]
    );
}

/// Found by these tests: a translation of exactly 2^127 used to overflow inside `Rational`'s
/// negation (a panic in debug builds, the wrong sign `t_x = −2^127` in release builds), then
/// was refused; with arbitrary precision it is exact.
#[test]
fn translation_at_the_i128_limit_is_exact() {
    let r = |n: i128| Rational::new(n, 1).expect("in range");
    let input = WtvInput {
        window: [r(-(1 << 64)), r(0), r(-(1 << 64) + 1), r(1)],
        viewport: [r(0), r(0), r(1 << 63), r(1)],
        points: vec![[r(0), r(0)]],
        ..WtvInput::default()
    };
    let w = wtv(&input).expect("exact at any size");
    let two_127 = Rational::parse("170141183460469231731687303715884105728").expect("2^127");
    assert_eq!(w.viewport_from_window[0][2], two_127);
    assert_eq!(-Rational::new(i128::MIN, 1).expect("exact"), two_127);
}

/// Found by these tests: `serde_json` without `float_roundtrip` read 0.09257116408238832 back as
/// …833, so a loaded trace differed from the saved one.
#[test]
fn json_round_trip_keeps_every_float() {
    let r = |s: &str| q(s).0;
    let w = map(&WtvInput {
        window: [r("0"), r("0"), r("0.1"), r("43.21")],
        viewport: [r("0"), r("-589.6"), r("455"), r("-585.6")],
        points: vec![[r("0.05"), r("1/3")]],
        ..WtvInput::default()
    });
    let json = w.trace.to_json();
    let back = Trace::from_json(&json).expect("loads");
    assert_eq!(back, w.trace);
    assert_eq!(back.to_json(), json);
}
