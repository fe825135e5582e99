//! The foundations core against an independent numpy implementation, hand-worked examples,
//! the syllabus pitfalls and property tests.
//!
//! `scripts/foundations_reference.py` draws random vectors, planes, bases, refractions, lenses,
//! composed transformations and normals and computes them with numpy straight from the
//! formulas; its output is checked in as `core/tests/data/foundations_reference.json`.

use cg_core::Explain;
use cg_core::Rational;
use cg_core::foundations::basis::{BasisInput, basis};
use cg_core::foundations::optics::{LensInput, SnellInput, lens, snell};
use cg_core::foundations::plane::{PlaneInput, plane};
use cg_core::foundations::transform::{
    NormalInput, Op, TransformInput, compose, normal_transform, parse_ops, transform,
};
use cg_core::foundations::vector::{VectorInput, VectorOp, VectorValue, cross_pitfall, vector};
use cg_core::foundations::{Scalar, identity, mat_mul};
use proptest::prelude::*;
use serde_json::Value as Json;

const TOL: f64 = 1e-9;

fn doc() -> Json {
    let text = include_str!("data/foundations_reference.json");
    serde_json::from_str(text).expect("the reference data is JSON")
}

fn q(s: &str) -> Rational {
    Rational::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"))
}

fn qs(v: &Json) -> Vec<Rational> {
    v.as_array()
        .expect("a list")
        .iter()
        .map(|x| q(x.as_str().expect("a string")))
        .collect()
}

fn floats(v: &Json) -> Vec<f64> {
    v.as_array()
        .expect("a list")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

fn close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        (got - want).abs() <= tol * want.abs().max(1.0),
        "{what}: got {got}, want {want}"
    );
}

fn close_vec(got: &[Scalar], want: &[f64], tol: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (g, w) in got.iter().zip(want) {
        close(g.to_f64(), *w, tol, what);
    }
}

fn close_rows(got: &[Vec<Scalar>], want: &Json, tol: f64, what: &str) {
    let want = want.as_array().expect("rows");
    assert_eq!(got.len(), want.len(), "{what}: rows");
    for (g, w) in got.iter().zip(want) {
        close_vec(g, &floats(w), tol, what);
    }
}

fn run(op: VectorOp, u: Option<Vec<Rational>>, v: Option<Vec<Rational>>) -> VectorValue {
    let mut input = VectorInput {
        op,
        ..VectorInput::default()
    };
    if matches!(op, VectorOp::Project | VectorOp::Reflect) {
        input.v = u;
        input.n = v;
    } else {
        input.u = u;
        input.v = v;
    }
    vector(&input)
        .unwrap_or_else(|e| panic!("{op:?}: {e}"))
        .value
}

fn number(v: &VectorValue) -> f64 {
    match v {
        VectorValue::Number(s) => s.to_f64(),
        other => panic!("not a number: {other:?}"),
    }
}

fn vector_of(v: &VectorValue) -> Vec<Scalar> {
    match v {
        VectorValue::Vector(s) => s.clone(),
        other => panic!("not a vector: {other:?}"),
    }
}

#[test]
fn vector_operations_match_numpy() {
    let d = doc();
    let cases = d["vectors"].as_array().expect("cases");
    assert!(cases.len() >= 50);
    for c in cases {
        let (u, v, n) = (qs(&c["u"]), qs(&c["v"]), qs(&c["n"]));
        let two = || (Some(u.clone()), Some(v.clone()));
        let (a, b) = two();
        close(
            number(&run(VectorOp::Dot, a, b)),
            c["dot"].as_f64().unwrap(),
            TOL,
            "dot",
        );
        let (a, b) = two();
        close_vec(
            &vector_of(&run(VectorOp::Cross, a, b)),
            &floats(&c["cross"]),
            TOL,
            "cross",
        );
        let (a, b) = two();
        close(
            number(&run(VectorOp::Area, a, b)),
            c["area"].as_f64().unwrap(),
            TOL,
            "area",
        );
        let (a, b) = two();
        close(
            number(&run(VectorOp::Angle, a, b)),
            c["angle"].as_f64().unwrap(),
            1e-6,
            "angle",
        );
        close(
            number(&run(VectorOp::Norm, Some(u.clone()), None)),
            c["norm"].as_f64().unwrap(),
            TOL,
            "norm",
        );
        close_vec(
            &vector_of(&run(VectorOp::Normalize, Some(u.clone()), None)),
            &floats(&c["normalize"]),
            TOL,
            "normalize",
        );
        close_vec(
            &vector_of(&run(VectorOp::Project, Some(v.clone()), Some(n.clone()))),
            &floats(&c["project"]),
            TOL,
            "project",
        );
        close_vec(
            &vector_of(&run(VectorOp::Reflect, Some(v.clone()), Some(n.clone()))),
            &floats(&c["reflect"]),
            TOL,
            "reflect",
        );
    }
}

#[test]
fn independence_matches_numpy_and_the_combination_vanishes() {
    let d = doc();
    let mut dependent = 0;
    for c in d["independence"].as_array().expect("cases") {
        let (u, v, w) = (qs(&c["u"]), qs(&c["v"]), qs(&c["w"]));
        let r = vector(&VectorInput {
            op: VectorOp::Independent,
            u: Some(u.clone()),
            v: Some(v.clone()),
            w: Some(w.clone()),
            n: None,
        })
        .expect("independence");
        let want = c["independent"].as_bool().unwrap();
        assert_eq!(r.value, VectorValue::Bool(want), "{c}");
        close(
            r.determinant.as_ref().map_or(f64::NAN, Scalar::to_f64),
            c["det"].as_f64().unwrap(),
            1e-7,
            "det",
        );
        if !want {
            dependent += 1;
            let k = r.combination.expect("a combination");
            assert!(k.iter().any(|x| !x.is_zero()));
            for i in 0..3 {
                let sum = k[0].to_f64() * u[i].to_f64()
                    + k[1].to_f64() * v[i].to_f64()
                    + k[2].to_f64() * w[i].to_f64();
                assert!(sum.abs() < 1e-9, "{c}: {k:?}");
            }
            // Exact: the combination's coefficients are fractions.
            assert!(k.iter().all(|x| x.exact().is_some()));
        }
    }
    assert!(dependent >= 15);
}

#[test]
fn planes_match_numpy() {
    let d = doc();
    for c in d["planes"].as_array().expect("cases") {
        let input = match c["form"].as_str().unwrap() {
            "parametric" => PlaneInput::Parametric {
                point: qs(&c["point"]),
                r1: qs(&c["r1"]),
                r2: qs(&c["r2"]),
            },
            "point_normal" => PlaneInput::PointNormal {
                point: qs(&c["point"]),
                normal: qs(&c["normal_in"]),
            },
            _ => PlaneInput::NormalDistance {
                normal: qs(&c["normal_in"]),
                d: q(c["d_in"].as_str().unwrap()),
            },
        };
        let r = plane(&input).unwrap_or_else(|e| panic!("{c}: {e}"));
        close_vec(&r.normal, &floats(&c["normal"]), TOL, "normal");
        close_vec(
            &r.unit_normal,
            &floats(&c["unit_normal"]),
            TOL,
            "unit normal",
        );
        close(r.d.to_f64(), c["d"].as_f64().unwrap(), TOL, "d");
        // The other forms describe the same plane: the point satisfies x·n̂ = d and the
        // directions are perpendicular to n and span a plane.
        let dot = |a: &[Scalar], b: &[Scalar]| {
            a.iter()
                .zip(b)
                .map(|(x, y)| x.to_f64() * y.to_f64())
                .sum::<f64>()
        };
        close(
            dot(&r.point, &r.unit_normal),
            r.d.to_f64(),
            TOL,
            "point on the plane",
        );
        for dir in &r.directions {
            assert!(dot(dir, &r.normal).abs() < 1e-9);
        }
    }
}

#[test]
fn basis_matrices_match_numpy() {
    let d = doc();
    for c in d["bases"].as_array().expect("cases") {
        let list = |v: &Json| v.as_array().unwrap().iter().map(qs).collect::<Vec<_>>();
        let r = basis(&BasisInput {
            from: list(&c["from"]),
            to: list(&c["to"]),
        })
        .unwrap_or_else(|e| panic!("{c}: {e}"));
        close_rows(&r.matrix, &c["matrix"], TOL, "B′ id B");
        close_rows(&r.inverse, &c["inverse"], TOL, "B id B′");
        assert!(r.matrix.iter().flatten().all(|x| x.exact().is_some()));
    }
}

#[test]
fn snell_matches_numpy() {
    let d = doc();
    let mut tir = 0;
    for c in d["snell"].as_array().expect("cases") {
        let r = snell(&SnellInput {
            n1: c["n1"].as_f64().unwrap(),
            n2: c["n2"].as_f64().unwrap(),
            angle: c["angle_in"].as_f64().unwrap(),
        })
        .unwrap_or_else(|e| panic!("{c}: {e}"));
        let want_tir = c["total_internal_reflection"].as_bool().unwrap();
        assert_eq!(r.total_internal_reflection, want_tir, "{c}");
        tir += usize::from(want_tir);
        match (r.angle, c["angle"].as_f64()) {
            (Some(g), Some(w)) => close(g, w, 1e-9, "θ2"),
            (None, None) => {}
            other => panic!("{c}: {other:?}"),
        }
        match (r.critical_angle, c["critical_angle"].as_f64()) {
            (Some(g), Some(w)) => close(g, w, 1e-9, "θ_c"),
            (None, None) => {}
            other => panic!("{c}: {other:?}"),
        }
    }
    assert!(tir >= 3);
}

#[test]
fn lens_matches_numpy() {
    let d = doc();
    for c in d["lens"].as_array().expect("cases") {
        let r = lens(&LensInput {
            focal: q(c["focal"].as_str().unwrap()),
            object: q(c["object"].as_str().unwrap()),
        })
        .unwrap_or_else(|e| panic!("{c}: {e}"));
        close(
            r.image.as_ref().map_or(f64::NAN, Rational::to_f64),
            c["image"].as_f64().unwrap(),
            TOL,
            "b",
        );
        close(
            r.magnification.as_ref().map_or(f64::NAN, Rational::to_f64),
            c["magnification"].as_f64().unwrap(),
            TOL,
            "m",
        );
    }
}

#[test]
fn transforms_match_numpy() {
    let d = doc();
    let (mut axes, mut inverses, mut singular) = (0, 0, 0);
    for c in d["transforms"].as_array().expect("cases") {
        let ops = c["ops"].as_str().unwrap();
        axes += usize::from(ops.contains("R("));
        let r = transform(&TransformInput {
            ops: ops.into(),
            point: qs(&c["point"]),
        })
        .unwrap_or_else(|e| panic!("{c}: {e}"));
        close_rows(&r.matrix, &c["matrix"], 1e-9, ops);
        close_vec(&r.point, &floats(&c["result"]), 1e-9, ops);
        match (&r.inverse, c["inverse"].is_null()) {
            (Some(inv), false) => {
                inverses += 1;
                close_rows(inv, &c["inverse"], 1e-8, ops);
            }
            (None, true) => singular += 1,
            (got, _) => panic!("{ops}: inverse {got:?} against numpy {}", c["inverse"]),
        }
    }
    assert!(axes >= 5, "only {axes} rotations about an axis");
    assert!(
        inverses >= 30 && singular >= 1,
        "{inverses} inverses, {singular} singular"
    );
}

#[test]
fn normals_match_numpy() {
    let d = doc();
    for c in d["normals"].as_array().expect("cases") {
        let ops = c["ops"].as_str().unwrap();
        let r = normal_transform(&NormalInput {
            ops: ops.into(),
            normal: qs(&c["normal_in"]),
        })
        .unwrap_or_else(|e| panic!("{c}: {e}"));
        close_vec(&r.normal, &floats(&c["normal"]), 1e-8, ops);
        close_vec(&r.unit_normal, &floats(&c["unit_normal"]), 1e-9, ops);
        close_vec(&r.wrong, &floats(&c["wrong"]), 1e-9, ops);
    }
}

// ---------------------------------------------------------------------------------------------
// Worked by hand

#[test]
fn the_course_example_and_exact_quarter_turns() {
    // T(2,0,0)·Rz(90)·S(2,2,2)·(1,0,0,1) = (2,2,0,1), exactly.
    let r = transform(&TransformInput {
        ops: "T(2,0,0) Rz(90) S(2,2,2)".into(),
        point: vec![q("1"), q("0"), q("0"), q("1")],
    })
    .unwrap();
    assert_eq!(r.point, [2, 2, 0, 1].map(Scalar::int).to_vec());
    assert!(r.matrix.iter().flatten().all(|x| x.exact().is_some()));
    // A vector (w = 0) is not moved by the translation: Rz(90)·S·(1,0,0,0) = (0,2,0,0).
    let v = transform(&TransformInput {
        ops: "T(2,0,0) Rz(90) S(2,2,2)".into(),
        point: vec![q("1"), q("0"), q("0"), q("0")],
    })
    .unwrap();
    assert_eq!(v.point, [0, 2, 0, 0].map(Scalar::int).to_vec());
    // Rz(90) is exactly [[0,−1],[1,0]]; Rx(−90) sends y to −z.
    let rz = Op::Rz(q("90")).matrix();
    assert_eq!(rz[0][0], Scalar::ZERO);
    assert_eq!(rz[0][1], Scalar::int(-1));
    assert_eq!(rz[1][0], Scalar::int(1));
    let rx = transform(&TransformInput {
        ops: "Rx(-90)".into(),
        point: vec![q("0"), q("1"), q("0")],
    })
    .unwrap();
    assert_eq!(rx.point, [0, 0, -1, 1].map(Scalar::int).to_vec());
    // About (1,1,1) by 120° the axes cycle: x → y.
    let cyc = transform(&TransformInput {
        ops: "R(1,1,1,120)".into(),
        point: vec![q("1"), q("0"), q("0")],
    })
    .unwrap();
    close_vec(&cyc.point, &[0.0, 1.0, 0.0, 1.0], 1e-12, "R(1,1,1,120)");
}

#[test]
fn the_course_example_inverts_factor_by_factor_in_reverse_order() {
    // (T(2,0,0)·Rz(90)·S(2,2,2))⁻¹ = S(1/2,1/2,1/2)·Rz(−90)·T(−2,0,0), worked by hand:
    // rows (0, 1/2, 0, 0), (−1/2, 0, 0, 1), (0, 0, 1/2, 0), (0, 0, 0, 1); it takes
    // P′ = (2, 2, 0, 1) back to P = (1, 0, 0, 1) through T(−2,0,0)·P′ = (0, 2, 0, 1) and
    // Rz(−90)·(0, 2, 0, 1) = (2, 0, 0, 1).
    let r = transform(&TransformInput::default()).unwrap();
    let h = Rational::new(1, 2).unwrap();
    let e = |x: &Rational| Scalar::Exact(x.clone());
    let (z, o) = (Scalar::ZERO, Scalar::ONE);
    let want = vec![
        vec![z.clone(), e(&h), z.clone(), z.clone()],
        vec![e(&-h.clone()), z.clone(), z.clone(), o.clone()],
        vec![z.clone(), z.clone(), e(&h), z.clone()],
        vec![z.clone(), z.clone(), z.clone(), o.clone()],
    ];
    assert_eq!(r.inverse.as_ref(), Some(&want));
    let ints = |v: [i64; 4]| v.map(Scalar::int).to_vec();
    assert_eq!(
        r.inverse_points,
        vec![ints([0, 2, 0, 1]), ints([2, 0, 0, 1]), ints([1, 0, 0, 1])]
    );
    assert_eq!(
        Op::S([q("2"), q("-4"), q("1/3")]).inverse(),
        Some(Op::S([h.clone(), q("-1/4"), q("3")]))
    );
    assert_eq!(
        Op::R {
            axis: [q("1"), q("1"), q("0")],
            angle: q("30")
        }
        .inverse(),
        Some(Op::R {
            axis: [q("1"), q("1"), q("0")],
            angle: q("-30")
        })
    );
    // A scaling by 0 flattens the model: no inverse, and the trace says which factor.
    let flat = transform(&TransformInput {
        ops: "T(1,0,0) S(1,0,1)".into(),
        point: vec![q("1"), q("1"), q("1")],
    })
    .unwrap();
    assert!(flat.inverse.is_none() && flat.inverse_points.is_empty());
    assert!(flat.trace.result["inverse"].is_null());
    let last = flat.trace.steps.last().unwrap();
    assert_eq!(last.message.key, "transform.msg.no_inverse");
    assert_eq!(last.message.args["op"], cg_core::Value::from("S(1,0,1)"));
}

#[test]
fn hand_worked_vectors_planes_and_optics() {
    let v = |a: &[i64]| Some(a.iter().map(|&x| Rational::int(x)).collect::<Vec<_>>());
    assert_eq!(
        run(VectorOp::Dot, v(&[1, 2, 3]), v(&[4, -5, 6])),
        VectorValue::Number(Scalar::int(12))
    );
    // (1,0,0)×(0,1,0) = (0,0,1); 2D: (3,0)×(0,2) is taken as (0,0,6).
    assert_eq!(
        run(VectorOp::Cross, v(&[1, 0, 0]), v(&[0, 1, 0])),
        VectorValue::Vector([0, 0, 1].map(Scalar::int).to_vec())
    );
    assert_eq!(
        run(VectorOp::Cross, v(&[3, 0]), v(&[0, 2])),
        VectorValue::Vector([0, 0, 6].map(Scalar::int).to_vec())
    );
    // The angle between (1,1,0) and (0,1,1) is exactly 60°.
    assert_eq!(
        run(VectorOp::Angle, v(&[1, 1, 0]), v(&[0, 1, 1])),
        VectorValue::Number(Scalar::int(60))
    );
    // A plane through (0,0,3) with n = (0,0,2): n̂ = (0,0,1), d = 3.
    let p = plane(&PlaneInput::PointNormal {
        point: vec![q("0"), q("0"), q("3")],
        normal: vec![q("0"), q("0"), q("2")],
    })
    .unwrap();
    assert_eq!(p.d, Scalar::int(3));
    assert_eq!(p.unit_normal, [0, 0, 1].map(Scalar::int).to_vec());
    // Air into water at 45°: sin θ2 = 0.7071/1.333, θ2 ≈ 32.03°.
    let s = snell(&SnellInput::default()).unwrap();
    close(s.angle.unwrap(), 32.0367, 1e-5, "θ2");
    // f = 10, g = 15: b = 30, m = −2 (an inverted, doubled real image).
    let l = lens(&LensInput {
        focal: q("10"),
        object: q("15"),
    })
    .unwrap();
    assert_eq!(l.image, Some(q("30")));
    assert_eq!(l.magnification, Some(q("-2")));
}

#[test]
fn the_cross_product_pitfall_counterexample() {
    // u = e1, v = e3, w = e2: u×v = −e2 and (−e2)×e2 = 0; v×w = −e1 and e1×(−e1) = 0. Both
    // bracketings are 0 although u ≠ w, so "equal iff u = w" is wrong (here v ⊥ u, v ⊥ w).
    let e = |i: usize| {
        let mut v = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
        v[i] = Rational::ONE;
        v
    };
    let r = cross_pitfall(&e(0), &e(2), &e(1));
    assert_eq!(r.left, r.right);
    assert!(r.left.iter().all(Scalar::is_zero));
    // In general u×(v×w) − (u×v)×w = (w×u)×v: u = (1,2,0), v = (0,1,3), w = (2,0,1).
    let t = |a: [i64; 3]| a.map(Rational::int);
    let g = cross_pitfall(&t([1, 2, 0]), &t([0, 1, 3]), &t([2, 0, 1]));
    assert_eq!(g.difference, g.w_u_v);
    assert_ne!(g.left, g.right);
}

#[test]
fn degenerate_input_is_refused_not_panicked() {
    use cg_core::foundations::basis::BasisError;
    use cg_core::foundations::optics::{LensError, SnellError};
    use cg_core::foundations::plane::PlaneError;
    use cg_core::foundations::transform::TransformError;
    let z = || Some(vec![q("0"), q("0"), q("0")]);
    let one = || Some(vec![q("1"), q("0"), q("0")]);
    for (op, u, v) in [
        (VectorOp::Normalize, z(), None),
        (VectorOp::Angle, z(), one()),
        (VectorOp::Project, one(), z()),
    ] {
        let mut input = VectorInput {
            op,
            ..VectorInput::default()
        };
        if op == VectorOp::Project {
            input.v = u;
            input.n = v;
        } else {
            input.u = u;
            input.v = v;
        }
        assert!(vector(&input).is_err(), "{op:?}");
    }
    assert_eq!(
        plane(&PlaneInput::Parametric {
            point: vec![q("0"), q("0"), q("0")],
            r1: vec![q("1"), q("2"), q("3")],
            r2: vec![q("2"), q("4"), q("6")],
        })
        .unwrap_err(),
        PlaneError::Parallel
    );
    assert!(matches!(
        basis(&BasisInput {
            from: vec![vec![q("1"), q("0")], vec![q("0"), q("1")]],
            to: vec![vec![q("1"), q("1")], vec![q("2"), q("2")]],
        }),
        Err(BasisError::Singular { .. })
    ));
    assert!(matches!(
        snell(&SnellInput {
            n1: 0.0,
            n2: 1.0,
            angle: 10.0
        }),
        Err(SnellError::NonPositive { .. })
    ));
    assert_eq!(
        lens(&LensInput {
            focal: q("0"),
            object: q("1")
        })
        .unwrap_err(),
        LensError::ZeroFocal
    );
    assert_eq!(
        normal_transform(&NormalInput {
            ops: "S(1,0,1)".into(),
            normal: vec![q("0"), q("1"), q("0")],
        })
        .unwrap_err(),
        TransformError::Singular
    );
    for bad in [
        "T(1,2,3",
        "Foo(1)",
        "T(1,2)",
        "Rz(ninety)",
        "",
        "R(0,0,0,90)",
        "T 1",
    ] {
        assert!(parse_ops(bad).is_err(), "{bad}");
    }
}

// ---------------------------------------------------------------------------------------------
// Properties

fn small() -> impl Strategy<Value = i64> {
    -6i64..=6
}

fn op_text() -> impl Strategy<Value = String> {
    prop_oneof![
        (small(), small(), small()).prop_map(|(a, b, c)| format!("T({a},{b},{c})")),
        (1i64..=4, 1i64..=4, -3i64..=3).prop_map(|(a, b, c)| format!("S({a},{b},{c})")),
        (0usize..3, -8i64..=8).prop_map(|(k, d)| format!("{}({})", ["Rx", "Ry", "Rz"][k], d * 45)),
        (small(), small(), 1i64..=4, -360i64..=360)
            .prop_map(|(a, b, c, d)| format!("R({a},{b},{c},{d})")),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// The composed matrix is the product of the factors, and P′ = M·P equals applying the
    /// factors right to left.
    #[test]
    fn composed_matrix_is_the_product_of_the_factors(
        ops in proptest::collection::vec(op_text(), 1..5),
        p in (small(), small(), small()),
    ) {
        let text = ops.join(" ");
        let r = transform(&TransformInput {
            ops: text.clone(),
            point: vec![Rational::int(p.0), Rational::int(p.1), Rational::int(p.2)],
        }).unwrap();
        let mut m = identity(4);
        for o in &ops {
            let f = compose(&parse_ops(o).unwrap());
            m = mat_mul(&m, &f);
        }
        for (a, b) in r.matrix.iter().flatten().zip(m.iter().flatten()) {
            prop_assert!((a.to_f64() - b.to_f64()).abs() < 1e-9, "{}", text);
        }
        let last = r.points.last().unwrap();
        for (a, b) in last.iter().zip(&r.point) {
            prop_assert!((a.to_f64() - b.to_f64()).abs() < 1e-9, "{}", text);
        }
        // The inverse, built from the inverted factors in reverse order, times M is the
        // identity, and it takes P′ back to P; it is missing exactly when a factor scales by 0.
        let flat = ops.iter().any(|o| o.starts_with("S(") && parse_ops(o).unwrap()[0].inverse().is_none());
        prop_assert_eq!(r.inverse.is_none(), flat, "{}", text);
        if let Some(inv) = &r.inverse {
            for (k, (a, b)) in mat_mul(&r.matrix, inv).iter().flatten().zip(identity(4).iter().flatten()).enumerate() {
                prop_assert!((a.to_f64() - b.to_f64()).abs() < 1e-9, "{} entry {}", text, k);
            }
            let back = r.inverse_points.last().unwrap();
            for (a, b) in back.iter().zip([p.0, p.1, p.2, 1]) {
                prop_assert!((a.to_f64() - b as f64).abs() < 1e-9, "{}", text);
            }
        }
    }

    /// The basis matrix times its inverse is the identity, exactly.
    #[test]
    fn basis_matrix_times_inverse_is_identity(
        b in proptest::collection::vec(small(), 4),
        c in proptest::collection::vec(small(), 4),
    ) {
        let det = |m: &[i64]| m[0] * m[3] - m[1] * m[2];
        prop_assume!(det(&b) != 0 && det(&c) != 0);
        let two = |m: &[i64]| vec![
            vec![Rational::int(m[0]), Rational::int(m[1])],
            vec![Rational::int(m[2]), Rational::int(m[3])],
        ];
        let r = basis(&BasisInput { from: two(&b), to: two(&c) }).unwrap();
        prop_assert_eq!(mat_mul(&r.matrix, &r.inverse), identity(2));
        prop_assert_eq!(mat_mul(&r.inverse, &r.matrix), identity(2));
    }

    /// Any text is read or refused, never a panic.
    #[test]
    fn any_product_text_is_read_or_refused(text in "\\PC{0,40}", tail in "[TSRxyz(),0-9. ·*-]{0,30}") {
        let _ = parse_ops(&text);
        let _ = parse_ops(&tail);
        let joined = format!("{text}{tail}");
        if let Ok(ops) = parse_ops(&joined) {
            prop_assert!(!ops.is_empty() && ops.len() <= cg_core::foundations::transform::MAX_OPS);
        }
    }

    /// The reflection keeps the length exactly.
    #[test]
    fn reflection_keeps_the_norm(
        v in proptest::collection::vec(small(), 3),
        n in proptest::collection::vec(small(), 3),
    ) {
        prop_assume!(n.iter().any(|&x| x != 0));
        let ints = |a: &[i64]| Some(a.iter().map(|&x| Rational::int(x)).collect::<Vec<_>>());
        let r = vector(&VectorInput {
            op: VectorOp::Reflect,
            v: ints(&v),
            n: ints(&n),
            ..VectorInput::default()
        }).unwrap();
        let VectorValue::Vector(rv) = r.value else { panic!("a vector") };
        let sq = |a: &[Scalar]| a.iter().fold(Scalar::ZERO, |s, x| s.add(&x.mul(x)));
        let vv: Vec<Scalar> = v.iter().map(|&x| Scalar::int(x)).collect();
        prop_assert_eq!(sq(&rv), sq(&vv));
    }
}

#[test]
fn every_error_reads_the_same_in_display_and_message_and_has_german() {
    use cg_core::Lang;
    use cg_core::foundations::basis::BasisError as B;
    use cg_core::foundations::optics::{LensError as L, SnellError as S};
    use cg_core::foundations::plane::PlaneError as P;
    use cg_core::foundations::scene_graph::SceneGraphError as G;
    use cg_core::foundations::transform::TransformError as T;
    use cg_core::foundations::vector::VectorError as V;
    let pairs: Vec<(String, cg_core::Message)> = vec![
        (
            V::Missing {
                op: "dot",
                name: "v",
            }
            .to_string(),
            V::Missing {
                op: "dot",
                name: "v",
            }
            .message(),
        ),
        (
            V::Unused {
                op: "norm",
                name: "v",
            }
            .to_string(),
            V::Unused {
                op: "norm",
                name: "v",
            }
            .message(),
        ),
        (
            V::Dimension { name: "u", got: 4 }.to_string(),
            V::Dimension { name: "u", got: 4 }.message(),
        ),
        (
            V::Mismatch {
                a: "u",
                b: "v",
                da: 2,
                db: 3,
            }
            .to_string(),
            V::Mismatch {
                a: "u",
                b: "v",
                da: 2,
                db: 3,
            }
            .message(),
        ),
        (
            V::ZeroNormalize { name: "u" }.to_string(),
            V::ZeroNormalize { name: "u" }.message(),
        ),
        (
            V::ZeroAngle { name: "v" }.to_string(),
            V::ZeroAngle { name: "v" }.message(),
        ),
        (V::ZeroAxis.to_string(), V::ZeroAxis.message()),
        (V::ThreeInPlane.to_string(), V::ThreeInPlane.message()),
        (P::Parallel.to_string(), P::Parallel.message()),
        (P::ZeroNormal.to_string(), P::ZeroNormal.message()),
        (
            P::Dimension { name: "r1", got: 2 }.to_string(),
            P::Dimension { name: "r1", got: 2 }.message(),
        ),
        (
            B::Singular { which: "B′" }.to_string(),
            B::Singular { which: "B′" }.message(),
        ),
        (
            B::Count { which: "B", got: 4 }.to_string(),
            B::Count { which: "B", got: 4 }.message(),
        ),
        (
            B::Mismatch { from: 2, to: 3 }.to_string(),
            B::Mismatch { from: 2, to: 3 }.message(),
        ),
        (
            B::Dimension {
                which: "B",
                index: 2,
                got: 3,
                want: 2,
            }
            .to_string(),
            B::Dimension {
                which: "B",
                index: 2,
                got: 3,
                want: 2,
            }
            .message(),
        ),
        (
            S::NonPositive {
                which: "n2",
                value: -1.5,
            }
            .to_string(),
            S::NonPositive {
                which: "n2",
                value: -1.5,
            }
            .message(),
        ),
        (
            S::Angle { value: 95.0 }.to_string(),
            S::Angle { value: 95.0 }.message(),
        ),
        (S::NotFinite.to_string(), S::NotFinite.message()),
        (L::ZeroFocal.to_string(), L::ZeroFocal.message()),
        (
            L::Object("-2".into()).to_string(),
            L::Object("-2".into()).message(),
        ),
        (T::Empty.to_string(), T::Empty.message()),
        (
            T::UnknownOp("Q".into()).to_string(),
            T::UnknownOp("Q".into()).message(),
        ),
        (
            T::Malformed("T(1".into()).to_string(),
            T::Malformed("T(1".into()).message(),
        ),
        (
            T::Arguments {
                op: "T".into(),
                want: 3,
                got: 2,
            }
            .to_string(),
            T::Arguments {
                op: "T".into(),
                want: 3,
                got: 2,
            }
            .message(),
        ),
        (
            T::Number("x".into()).to_string(),
            T::Number("x".into()).message(),
        ),
        (T::TooMany.to_string(), T::TooMany.message()),
        (T::ZeroAxis.to_string(), T::ZeroAxis.message()),
        (
            T::Dimension {
                what: "point",
                want: "3 or 4",
                got: 2,
            }
            .to_string(),
            T::Dimension {
                what: "point",
                want: "3 or 4",
                got: 2,
            }
            .message(),
        ),
        (
            T::Dimension {
                what: "normal",
                want: "3",
                got: 2,
            }
            .to_string(),
            T::Dimension {
                what: "normal",
                want: "3",
                got: 2,
            }
            .message(),
        ),
        (T::ZeroNormal.to_string(), T::ZeroNormal.message()),
        (T::Singular.to_string(), T::Singular.message()),
        (
            G::Unknown { name: "x".into() }.to_string(),
            G::Unknown { name: "x".into() }.message(),
        ),
        (G::NoSuchNode(7).to_string(), G::NoSuchNode(7).message()),
        (G::TooLarge.to_string(), G::TooLarge.message()),
        (
            G::Ops {
                node: "leg".into(),
                error: T::Empty,
            }
            .to_string(),
            G::Ops {
                node: "leg".into(),
                error: T::Empty,
            }
            .message(),
        ),
    ];
    for (display, message) in pairs {
        assert_eq!(message.render(Lang::En), display, "{}", message.key);
        let de = message.render(Lang::De);
        assert!(
            !de.contains('{') && !de.contains(&message.key) && de != display,
            "{de}"
        );
    }
}

#[test]
fn every_preset_runs_and_names_a_catalogued_text() {
    use cg_core::foundations::{basis as b, optics as o, plane as p, scene_graph as g};
    use cg_core::foundations::{transform as t, vector as v};
    let known = |key: &str| {
        assert!(cg_core::i18n::entry(key).is_some(), "{key}");
    };
    for (key, input) in v::presets() {
        known(key);
        assert!(vector(&input).is_ok(), "{key}");
    }
    for (key, input) in p::presets() {
        known(key);
        assert!(plane(&input).is_ok(), "{key}");
    }
    for (key, input) in b::presets() {
        known(key);
        assert!(basis(&input).is_ok(), "{key}");
    }
    for (key, input) in o::snell_presets() {
        known(key);
        assert!(snell(&input).is_ok(), "{key}");
    }
    for (key, input) in o::lens_presets() {
        known(key);
        assert!(lens(&input).is_ok(), "{key}");
    }
    for (key, input) in t::presets() {
        known(key);
        assert!(transform(&input).is_ok(), "{key}");
    }
    for (key, input) in t::normal_presets() {
        known(key);
        assert!(normal_transform(&input).is_ok(), "{key}");
    }
    for name in g::SCENES {
        let w = g::scene_graph(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(!w.draws.is_empty());
        // Every push has its pop, and the walk ends with the identity alone on the stack.
        let pushes = w
            .ops
            .iter()
            .filter(|(op, _)| matches!(op, g::StackOp::Push { .. }))
            .count();
        let pops = w
            .ops
            .iter()
            .filter(|(op, _)| matches!(op, g::StackOp::Pop { .. }))
            .count();
        assert_eq!(pushes, pops, "{name}");
        assert_eq!(w.ops.last().map(|(_, s)| s.len()), Some(1), "{name}");
    }
    // The rotation about an axis explains Rodrigues' formula with its numbers.
    let r = transform(&t::presets()[3].1).unwrap();
    assert!(
        r.trace
            .steps
            .iter()
            .any(|s| s.message.key == "transform.msg.rodrigues")
    );
}
