//! The renderer's matrices against reference vectors computed independently with numpy from
//! Mesa's and GLU's formulas (`scripts/render_reference.py` → `core/tests/data/render_reference.json`).

#![allow(clippy::unwrap_used)] // tests may unwrap

use cg_core::render::transform::{self, ViewFrame, from_rows};
use glam::{DMat4, DVec3, DVec4};
use serde_json::Value;

fn data() -> Value {
    let text = include_str!("data/render_reference.json");
    serde_json::from_str(text).expect("reference JSON")
}

fn mat(v: &Value) -> DMat4 {
    let rows: Vec<Vec<f64>> = serde_json::from_value(v.clone()).expect("4×4 rows");
    let mut r = [[0.0; 4]; 4];
    for (i, row) in rows.iter().enumerate() {
        r[i].copy_from_slice(row);
    }
    from_rows(r)
}

fn vec3(v: &Value) -> DVec3 {
    let a: Vec<f64> = serde_json::from_value(v.clone()).expect("vector");
    DVec3::new(a[0], a[1], a[2])
}

fn f(v: &Value) -> f64 {
    v.as_f64().expect("number")
}

#[track_caller]
fn assert_mat_eq(a: &DMat4, b: &DMat4, rel: f64, what: &str) {
    let scale = b.to_cols_array().iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (x, y) in a.to_cols_array().iter().zip(b.to_cols_array()) {
        cg_core::assert_close!(
            *x,
            y,
            rel * scale,
            "{what}: {x} vs {y}\nleft  {a:?}\nright {b:?}"
        );
    }
}

#[test]
fn gl_frustum_and_the_course_perspective() {
    let d = data();
    let cases = d["frustum"].as_array().expect("cases");
    assert_eq!(cases.len(), 40);
    for c in cases {
        let (b, h, n, fa) = (f(&c["b"]), f(&c["h"]), f(&c["n"]), f(&c["f"]));
        let reference = mat(&c["gl_frustum"]);
        let ours =
            transform::gl_frustum(-b / 2.0, b / 2.0, -h / 2.0, h / 2.0, n, fa).expect("frustum");
        assert_mat_eq(&ours, &reference, 1e-12, "glFrustum");
        // The course's T_P equals (1/n)·glFrustum(−b/2, b/2, −h/2, h/2, n, f).
        let tp = transform::perspective_course(b, h, n, fa).expect("T_P");
        assert_mat_eq(&tp, &(reference * (1.0 / n)), 1e-12, "T_P = glFrustum/n");
        // Both give the same NDC for every point (the divide removes the factor 1/n).
        for (p, clip) in c["points"]
            .as_array()
            .unwrap()
            .iter()
            .zip(c["clip"].as_array().unwrap())
        {
            let p = vec3(p);
            let cl: Vec<f64> = serde_json::from_value(clip.clone()).unwrap();
            let reference = DVec4::new(cl[0], cl[1], cl[2], cl[3]);
            let ours = tp * p.extend(1.0);
            let ndc_ref = reference.truncate() / reference.w;
            let ndc = ours.truncate() / ours.w;
            assert!(
                (ndc - ndc_ref).abs().max_element() < 1e-9 * ndc_ref.abs().max_element().max(1.0)
            );
        }
        // z = −n ↦ −1 and z = −f ↦ +1.
        for (z, expect) in [(-n, -1.0), (-fa, 1.0)] {
            let c = tp * DVec4::new(0.0, 0.0, z, 1.0);
            cg_core::assert_close!(c.z / c.w, expect, 1e-9, "z {z} ↦ {}", c.z / c.w);
        }
    }
}

#[test]
fn gl_ortho_equals_the_corrected_course_form() {
    let d = data();
    for c in d["ortho"].as_array().unwrap() {
        let (l, r, b, t, n, fa) = (
            f(&c["l"]),
            f(&c["r"]),
            f(&c["b"]),
            f(&c["t"]),
            f(&c["n"]),
            f(&c["f"]),
        );
        let reference = mat(&c["gl_ortho"]);
        assert_mat_eq(
            &transform::gl_ortho(l, r, b, t, n, fa).unwrap(),
            &reference,
            1e-12,
            "glOrtho",
        );
        // T_O with z_min = −f, z_max = −n and the corrected z row is glOrtho.
        let to = transform::orthographic_course([l, r], [b, t], [-fa, -n]).unwrap();
        assert_mat_eq(&to, &reference, 1e-12, "T_O = glOrtho");
        // The pitfall row maps [z_min, z_max] = [−f, −n] to [1, 3] instead of [1, −1].
        let bad = transform::orthographic_course_pitfall([l, r], [b, t], [-fa, -n]).unwrap();
        let z = |m: &DMat4, zv: f64| (*m * DVec4::new(0.0, 0.0, zv, 1.0)).z;
        cg_core::assert_close!(z(&bad, -fa), 1.0, 1e-9);
        cg_core::assert_close!(z(&bad, -n), 3.0, 1e-9);
        cg_core::assert_close!(z(&to, -n), -1.0, 1e-9);
    }
}

#[test]
fn glu_perspective_from_the_field_of_view() {
    let d = data();
    for c in d["perspective"].as_array().unwrap() {
        let (fovy, aspect, n, fa) = (f(&c["fovy_deg"]), f(&c["aspect"]), f(&c["n"]), f(&c["f"]));
        let reference = mat(&c["glu_perspective"]);
        let ours = transform::perspective_fov(fovy.to_radians(), aspect, n, fa).unwrap();
        assert_mat_eq(&ours, &reference, 1e-12, "gluPerspective");
        // T_P from the same fov is (1/n) of it.
        let (b, h) = transform::window_from_fov(fovy.to_radians(), aspect, n).unwrap();
        let tp = transform::perspective_course(b, h, n, fa).unwrap();
        assert_mat_eq(&tp, &(reference * (1.0 / n)), 1e-12, "T_P from fov");
    }
}

#[test]
fn look_at_equals_glu_look_at() {
    let d = data();
    for c in d["look_at"].as_array().unwrap() {
        let frame =
            ViewFrame::look_at(vec3(&c["eye"]), vec3(&c["target"]), vec3(&c["up"])).unwrap();
        let reference = mat(&c["glu_look_at"]);
        assert_mat_eq(&frame.view_from_world(), &reference, 1e-12, "gluLookAt");
        assert_mat_eq(
            &(frame.world_from_view() * reference),
            &DMat4::IDENTITY,
            1e-12,
            "T_V⁻¹ = [A | V]",
        );
    }
}

#[test]
fn rotations_composition_and_normal_matrix() {
    let d = data();
    for c in d["rotate"].as_array().unwrap() {
        let ours =
            transform::rotation_axis(vec3(&c["axis"]), f(&c["angle_deg"]).to_radians()).unwrap();
        assert_mat_eq(&ours, &mat(&c["gl_rotate"]), 1e-12, "glRotate");
    }
    for c in d["compose"].as_array().unwrap() {
        let t = transform::translation(vec3(&c["translate"]));
        let r =
            transform::rotation_axis(vec3(&c["axis"]), f(&c["angle_deg"]).to_radians()).unwrap();
        let s = transform::scaling(vec3(&c["scale"]));
        let model = mat(&c["model"]);
        assert_mat_eq(
            &transform::compose_model_order(&[t, r, s]),
            &model,
            1e-12,
            "T R S",
        );
        assert_mat_eq(
            &transform::compose_world_order(&[s, r, t]),
            &model,
            1e-12,
            "world order",
        );
        let nm = transform::normal_matrix(&model).unwrap();
        let reference = mat(&c["normal_matrix"]
            .as_array()
            .map(|rows| {
                let mut v: Vec<Value> = rows
                    .iter()
                    .map(|row| {
                        let mut r = row.as_array().unwrap().clone();
                        r.push(Value::from(0.0));
                        Value::Array(r)
                    })
                    .collect();
                v.push(serde_json::json!([0.0, 0.0, 0.0, 1.0]));
                Value::Array(v)
            })
            .unwrap());
        assert_mat_eq(&DMat4::from_mat3(nm), &reference, 1e-10, "(M⁻¹)ᵀ");
    }
}
