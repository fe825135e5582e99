//! The Phong core against an independent numpy implementation.
//!
//! `scripts/phong_reference.py` draws random configurations (point, directional and spot
//! lights, one to three of them, grey and RGB terms, Phong and Blinn–Phong, the n̂·l̂ ≤ 0 setting
//! on and off) and lights them straight from the formulas; its output is checked in as
//! `core/tests/data/phong_reference.json`.

use cg_core::phong::{PhongInput, shade};
use glam::DVec3;
use serde::Deserialize;

#[derive(Deserialize)]
struct Doc {
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    input: PhongInput,
    expected: Expected,
}

#[derive(Deserialize)]
struct Expected {
    n: [f64; 3],
    v: [f64; 3],
    r: [f64; 3],
    ambient: [f64; 3],
    diffuse: [f64; 3],
    specular: [f64; 3],
    total: [f64; 3],
    clamped: [f64; 3],
    lights: Vec<ExpectedLight>,
}

#[derive(Deserialize)]
struct ExpectedLight {
    l: [f64; 3],
    r_l: [f64; 3],
    cos_theta: f64,
    cos_alpha: f64,
    power: f64,
    spot_factor: Option<f64>,
}

fn load() -> Vec<Case> {
    let text = include_str!("data/phong_reference.json");
    let doc: Doc = serde_json::from_str(text).expect("reference file parses");
    doc.cases
}

fn near(a: f64, b: f64) -> bool {
    cg_core::approx::close(a, b, 1e-9)
}

fn check(case: usize, what: &str, got: DVec3, want: [f64; 3]) {
    for (g, w) in got.to_array().into_iter().zip(want) {
        assert!(
            near(g, w),
            "case {case}: {what} = {got}, reference {want:?}"
        );
    }
}

#[test]
fn reference_file_covers_the_cases() {
    let cases = load();
    assert_eq!(cases.len(), 250);
    let lights = cases.iter().flat_map(|c| &c.expected.lights);
    let spots: Vec<f64> = lights.clone().filter_map(|l| l.spot_factor).collect();
    assert!(
        spots.iter().filter(|&&f| f > 0.0).count() > 50,
        "spots inside"
    );
    assert!(
        spots.iter().filter(|&&f| f == 0.0).count() > 20,
        "spots outside"
    );
    assert!(lights.clone().filter(|l| l.cos_theta < 0.0).count() > 50);
    assert!(
        cases.iter().filter(|c| c.expected.total[0] > 1.0).count() > 10,
        "clamped sums"
    );
}

#[test]
fn traced_computation_matches_the_reference() {
    for (i, case) in load().iter().enumerate() {
        let r = cg_core::phong::phong(&case.input).unwrap_or_else(|e| panic!("case {i}: {e}"));
        let x = &case.expected;
        check(i, "n̂", r.n_hat, x.n);
        check(i, "v̂", r.v_hat, x.v);
        check(i, "r̂_v", r.r_v, x.r);
        check(i, "I_a", r.terms.ambient, x.ambient);
        check(i, "I_d", r.terms.diffuse, x.diffuse);
        check(i, "I_s", r.terms.specular, x.specular);
        check(i, "I", r.total, x.total);
        check(i, "I clamped", r.clamped, x.clamped);
        assert_eq!(r.lights.len(), x.lights.len());
        for (lt, xl) in r.lights.iter().zip(&x.lights) {
            check(i, "l̂", lt.l_hat, xl.l);
            check(i, "r̂_l", lt.r_l, xl.r_l);
            assert!(near(lt.cos_theta, xl.cos_theta), "case {i}: cos Θ");
            let cos_a = lt.cos_alpha.expect("defined in every reference case");
            assert!(near(cos_a, xl.cos_alpha), "case {i}: cos α");
            assert!(near(lt.power, xl.power), "case {i}: power");
            match (lt.spot, xl.spot_factor) {
                (Some((_, s)), Some(f)) => assert!(near(s.factor, f), "case {i}: spot factor"),
                (None, None) => {}
                _ => panic!("case {i}: spot mismatch"),
            }
        }
        // The JSON result carries the same numbers.
        let total: Vec<f64> =
            serde_json::from_value(r.trace.result["total"].clone()).expect("total is an array");
        assert_eq!(total, r.total.to_array().to_vec());
    }
}

#[test]
fn untraced_lighting_matches_the_reference() {
    for (i, case) in load().iter().enumerate() {
        let input = &case.input;
        let c = shade(
            input.point,
            input.normal,
            input.viewer,
            &input.material,
            &input.lights,
            input.settings(),
        )
        .unwrap_or_else(|| panic!("case {i}: degenerate"));
        check(i, "I_a", c.ambient, case.expected.ambient);
        check(i, "I_d", c.diffuse, case.expected.diffuse);
        check(i, "I_s", c.specular, case.expected.specular);
        check(i, "I clamped", c.clamped(), case.expected.clamped);
    }
}
