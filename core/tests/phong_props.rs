//! Properties of the Phong core over many random inputs, degenerate ones included.

// Exact zeros (a dropped term, a spot factor outside the cone) are part of the contract.
#![allow(clippy::float_cmp)]

use cg_core::phong::{
    Light, LightKind, Material, Model, PhongInput, Term, lighting, normalise, phong, reflect, shade,
};
use glam::DVec3;
use proptest::prelude::*;

fn small_int() -> impl Strategy<Value = f64> + Clone {
    (-6i32..=6).prop_map(f64::from)
}

/// Exam-like vectors (small integers, often zero components) and general decimals.
fn vec3() -> impl Strategy<Value = DVec3> + Clone {
    prop_oneof![
        (small_int(), small_int(), small_int()).prop_map(|(x, y, z)| DVec3::new(x, y, z)),
        (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z)),
    ]
}

/// Vectors including the degenerate and extreme ones.
fn any_vec3() -> impl Strategy<Value = DVec3> + Clone {
    prop_oneof![
        4 => vec3(),
        1 => Just(DVec3::ZERO),
        1 => (-1e-300..1e-300f64, -1e-300..1e-300f64).prop_map(|(x, y)| DVec3::new(x, y, 0.0)),
        1 => (-1e15..1e15f64, -1e15..1e15f64).prop_map(|(x, y)| DVec3::new(x, y, 1.0)),
        1 => Just(DVec3::new(f64::NAN, 0.0, 1.0)),
        1 => Just(DVec3::new(0.0, f64::INFINITY, 1.0)),
        1 => Just(DVec3::new(3e15, 0.0, 0.0)),
    ]
}

fn term() -> impl Strategy<Value = Term> {
    prop_oneof![
        (0.0..2.0f64).prop_map(Term::Grey),
        (0.0..2.0f64, 0.0..2.0f64, 0.0..2.0f64).prop_map(|(r, g, b)| Term::Rgb([r, g, b])),
    ]
}

fn light(position: impl Strategy<Value = DVec3> + Clone) -> impl Strategy<Value = Light> {
    let kind = prop_oneof![
        position
            .clone()
            .prop_map(|position| LightKind::Point { position }),
        position
            .clone()
            .prop_map(|direction| LightKind::Directional { direction }),
        (position.clone(), position, 0.0..10.0f64, 0.0..=90.0f64).prop_map(
            |(position, direction, exponent, cutoff_deg)| LightKind::Spot {
                position,
                direction,
                exponent,
                cutoff_deg,
            }
        ),
    ];
    (kind, term(), term(), term()).prop_map(|(kind, ambient, diffuse, specular)| Light {
        kind,
        ambient,
        diffuse,
        specular,
    })
}

fn input(vectors: impl Strategy<Value = DVec3> + Clone) -> impl Strategy<Value = PhongInput> {
    (
        vectors.clone(),
        vectors.clone(),
        vectors.clone(),
        (
            term(),
            term(),
            term(),
            prop_oneof![Just(0.0), 0.0..200.0f64],
        ),
        prop::collection::vec(light(vectors), 1..4),
        prop_oneof![Just(Model::Phong), Just(Model::BlinnPhong)],
        any::<bool>(),
    )
        .prop_map(
            |(point, normal, viewer, (ka, kd, ks, shininess), lights, model, drop)| PhongInput {
                point,
                normal,
                viewer,
                material: Material {
                    ambient: ka,
                    diffuse: kd,
                    specular: ks,
                    shininess,
                },
                lights,
                model,
                drop_specular_when_unlit: drop,
                spot_scales_ambient: false,
            },
        )
}

fn finite_json(v: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
        serde_json::Value::Array(a) => a.iter().all(finite_json),
        serde_json::Value::Object(o) => o.values().all(finite_json),
        _ => true,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// `l̂·r̂_v = r̂_l·v̂`: reflecting the view vector or the light vector gives the same cosine.
    #[test]
    fn the_two_specular_forms_agree(n in vec3(), l in vec3(), v in vec3()) {
        let (Some((_, n)), Some((_, l)), Some((_, v))) = (normalise(n), normalise(l), normalise(v))
        else {
            return Ok(());
        };
        let view_form = l.dot(reflect(v, n));
        let light_form = reflect(l, n).dot(v);
        prop_assert!(cg_core::approx::close(view_form, light_form, 1e-12), "{view_form} vs {light_form}");
        // Both are 2(n̂·l̂)(n̂·v̂) − l̂·v̂.
        let closed = 2.0 * n.dot(l) * n.dot(v) - l.dot(v);
        prop_assert!(cg_core::approx::close(view_form, closed, 1e-12));
        // The reflected vector is a unit vector.
        prop_assert!(cg_core::approx::close(reflect(v, n).length(), 1.0, 1e-12));
    }

    /// The trace shows both forms with equal values.
    #[test]
    fn trace_shows_equal_forms(i in input(vec3())) {
        let i = PhongInput { model: Model::Phong, ..i };
        if let Ok(r) = phong(&i) {
            for l in &r.lights {
                let c = l.cos_alpha.expect("Phong always defines cos α");
                prop_assert!(cg_core::approx::close(c, l.r_l.dot(r.v_hat), 1e-12));
            }
        }
    }

    /// Any input, degenerate or not: a clear error or finite numbers everywhere, never a panic
    /// or NaN.
    #[test]
    fn never_nan(i in input(any_vec3())) {
        match phong(&i) {
            Ok(r) => {
                prop_assert!(r.total.is_finite() && r.clamped.is_finite());
                prop_assert!(finite_json(&r.trace.result));
                let json = r.trace.to_json();
                prop_assert!(!json.contains("NaN") && !json.contains("inf"), "{json}");
                for s in &r.trace.steps {
                    let text = s.message.render(cg_core::Lang::En);
                    prop_assert!(!text.contains("NaN") && !text.contains('∞'), "{text}");
                }
            }
            Err(e) => prop_assert!(!e.to_string().is_empty() && !e.to_string().contains('\n')),
        }
        // Vectors without a direction give no shade, never NaN.
        let c = shade(i.point, i.normal, i.viewer, &i.material, &i.lights, i.settings());
        if phong(&i).is_ok() {
            prop_assert!(c.is_some_and(|c| c.total().is_finite()));
        }
        if !(i.normal.is_finite() && i.normal != DVec3::ZERO) {
            prop_assert!(c.is_none());
        }
    }

    /// The traced and the untraced computation agree, and the terms obey their bounds.
    #[test]
    fn trace_and_renderer_agree(i in input(vec3())) {
        let Ok(r) = phong(&i) else { return Ok(()); };
        let c = shade(i.point, i.normal, i.viewer, &i.material, &i.lights, i.settings())
            .expect("valid for the trace, so valid for the renderer");
        for (a, b) in [
            (r.terms.ambient, c.ambient),
            (r.terms.diffuse, c.diffuse),
            (r.terms.specular, c.specular),
        ] {
            prop_assert!((a - b).abs().max_element() <= 1e-12 * b.abs().max_element().max(1.0));
        }
        prop_assert!(r.terms.diffuse.min_element() >= 0.0);
        prop_assert!(r.terms.specular.min_element() >= 0.0);
        prop_assert!(r.clamped.min_element() >= 0.0 && r.clamped.max_element() <= 1.0);
        prop_assert_eq!(r.total, r.terms.ambient + r.terms.diffuse + r.terms.specular);
    }

    /// Where n̂·l̂ ≤ 0 a light adds no diffuse light, and with the setting no specular light.
    #[test]
    fn unlit_side(i in input(vec3())) {
        let Ok(r) = phong(&i) else { return Ok(()); };
        for l in &r.lights {
            if l.cos_theta <= 0.0 {
                prop_assert_eq!(l.terms.diffuse, DVec3::ZERO);
                if i.drop_specular_when_unlit {
                    prop_assert_eq!(l.terms.specular, DVec3::ZERO);
                    prop_assert_eq!(l.specular_dropped, l.cos_alpha.is_some());
                }
            } else {
                prop_assert!(!l.specular_dropped);
            }
        }
    }

    /// A spot's factor is 0 outside its cone and in [0, 1] inside; the cone grows with the
    /// cut-off.
    #[test]
    fn spot_factor_bounds(d0 in vec3(), d in vec3(), e in 0.0..20.0f64, cutoff in 0.0..=90.0f64) {
        let (Some((_, d0)), Some((_, d))) = (normalise(d0), normalise(d)) else {
            return Ok(());
        };
        let s = cg_core::phong::spot(d0, d, e, cutoff);
        prop_assert!((0.0..=1.0).contains(&s.factor));
        if !s.inside {
            prop_assert_eq!(s.factor, 0.0);
        }
        prop_assert_eq!(s.inside, s.angle_deg < cutoff - 1e-9);
        let wider = cg_core::phong::spot(d0, d, e, (cutoff + 1.0).min(90.0));
        prop_assert!(wider.inside || !s.inside);
    }

    /// `lighting` with unit vectors is what `shade` sums for one light.
    #[test]
    fn lighting_is_the_per_light_term(n in vec3(), l in vec3(), v in vec3(), e in 0.0..50.0f64) {
        let (Some((_, n_hat)), Some((_, l_hat)), Some((_, v_hat))) =
            (normalise(n), normalise(l), normalise(v))
        else {
            return Ok(());
        };
        let material = Material { shininess: e, ..Material::default() };
        let light = Light {
            kind: LightKind::Directional { direction: l },
            ambient: Term::Grey(1.0),
            diffuse: Term::Grey(1.0),
            specular: Term::Grey(1.0),
        };
        let settings = cg_core::phong::Settings::default();
        let one = lighting(n_hat, l_hat, v_hat, &material, &light, 1.0, settings);
        let sum = shade(DVec3::ZERO, n, v, &material, &[light], settings).expect("valid");
        prop_assert_eq!(one, sum);
    }
}
