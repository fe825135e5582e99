// Exact zeros (a dropped term, a spot outside its cone) are part of the contract.
#![allow(clippy::float_cmp)]
use super::*;
use crate::Explain;
use crate::i18n::Lang;
use crate::trace::{Trace, Value};

fn close(a: f64, b: f64) {
    crate::assert_close!(a, b, 1e-12, "{a} != {b} (diff {})", a - b);
}

fn close3(a: DVec3, b: [f64; 3]) {
    for (x, y) in a.to_array().into_iter().zip(b) {
        crate::assert_close!(x, y, 1e-12, "{a} != {b:?}");
    }
}

fn preset(key: &str) -> PhongInput {
    presets()
        .into_iter()
        .find(|(k, _)| *k == key)
        .map(|(_, i)| i)
        .expect("preset exists")
}

fn run(input: &PhongInput) -> Phong {
    phong(input).expect("valid input")
}

// Worked by hand: P = 0, n = (0,0,3), L = (3,0,4), V = (0,4,3), k = 0.1/0.5/0.4, n = 2.
// |n| = 3, n̂ = (0,0,1); l = (3,0,4), |l| = 5, l̂ = (0.6,0,0.8); v = (0,4,3), |v| = 5,
// v̂ = (0,0.8,0.6); n̂·v̂ = 0.6; r̂_v = 1.2·(0,0,1) − v̂ = (0,−0.8,0.6); cos Θ = 0.8;
// cos α = l̂·r̂_v = 0.8·0.6 = 0.48; r̂_l = 1.6·(0,0,1) − l̂ = (−0.6,0,0.8), r̂_l·v̂ = 0.48;
// 0.48² = 0.2304; I_a = 0.1, I_d = 0.8·0.5 = 0.4, I_s = 0.2304·0.4 = 0.09216;
// I = 0.59216.
#[test]
fn hand_worked_grey() {
    let r = run(&preset("phong.preset.exam_grey"));
    close(r.n_len, 3.0);
    close3(r.n_hat, [0.0, 0.0, 1.0]);
    let l = &r.lights[0];
    close(l.l_len, 5.0);
    close3(l.l_hat, [0.6, 0.0, 0.8]);
    close(r.v_len, 5.0);
    close3(r.v_hat, [0.0, 0.8, 0.6]);
    close(r.n_dot_v, 0.6);
    close3(r.r_v, [0.0, -0.8, 0.6]);
    close(l.cos_theta, 0.8);
    close(l.cos_alpha.expect("phong"), 0.48);
    close3(l.r_l, [-0.6, 0.0, 0.8]);
    close(l.r_l.dot(r.v_hat), 0.48);
    close(l.power, 0.2304);
    close3(r.terms.ambient, [0.1; 3]);
    close3(r.terms.diffuse, [0.4; 3]);
    close3(r.terms.specular, [0.09216; 3]);
    close3(r.total, [0.59216; 3]);
    close3(r.clamped, [0.59216; 3]);
    // Grey input: the sheet shows scalars, not triples.
    let last = r.trace.table.rows.last().expect("rows");
    assert!(matches!(last.cells[3], Value::Num(_)));
}

// Worked by hand: n = (1,2,2), L − P = (2,1,2), V − P = (0,0,3), all of length 3:
// n̂ = (1,2,2)/3, l̂ = (2,1,2)/3, v̂ = (0,0,1). n̂·l̂ = (2+2+4)/9 = 8/9, n̂·v̂ = 2/3,
// r̂_v = (4/3)n̂ − v̂ = (4/9, 8/9, −1/9), cos α = (8+8−2)/27 = 14/27;
// r̂_l = (16/9)n̂ − l̂ = (−2/27, 23/27, 14/27), r̂_l·v̂ = 14/27.
// k_d * L_d = (0.9, 0.45, 0.27) * (1, 1, 0.5) = (0.9, 0.45, 0.135), I_d = 8/9 of it =
// (0.8, 0.4, 0.12); (14/27)³ = 2744/19683, I_s = 0.5 · that = 1372/19683 ≈ 0.069705;
// I = (0.1 + 0.8, 0.1 + 0.4, 0.1 + 0.12) + 1372/19683.
#[test]
fn hand_worked_rgb() {
    let r = run(&preset("phong.preset.exam_rgb"));
    close3(r.n_hat, [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0]);
    let l = &r.lights[0];
    close3(l.l_hat, [2.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0]);
    close(l.cos_theta, 8.0 / 9.0);
    close(r.n_dot_v, 2.0 / 3.0);
    close3(r.r_v, [4.0 / 9.0, 8.0 / 9.0, -1.0 / 9.0]);
    close(l.cos_alpha.expect("phong"), 14.0 / 27.0);
    close3(l.r_l, [-2.0 / 27.0, 23.0 / 27.0, 14.0 / 27.0]);
    close(l.power, 2744.0 / 19683.0);
    close3(r.terms.diffuse, [0.8, 0.4, 0.12]);
    let s = 1372.0 / 19683.0;
    close3(r.terms.specular, [s, s, s]);
    close3(r.total, [0.9 + s, 0.5 + s, 0.22 + s]);
    // RGB input: the sheet shows triples.
    let last = r.trace.table.rows.last().expect("rows");
    assert!(matches!(last.cells[3], Value::List(_)));
}

// V in the mirror direction of L: r̂_v = l̂, cos α = 1, I_s = k_s L_s = 0.4, I = 0.9.
// Blinn–Phong agrees here: ĥ = (l̂ + v̂)/|l̂ + v̂| = (0, 0, 1.6)/1.6 = n̂.
#[test]
fn mirror_direction() {
    let input = preset("phong.preset.mirror");
    let r = run(&input);
    close3(r.r_v, [0.6, 0.0, 0.8]);
    close(r.lights[0].cos_alpha.expect("phong"), 1.0);
    close3(r.total, [0.9; 3]);
    let b = run(&PhongInput {
        model: Model::BlinnPhong,
        ..input
    });
    close3(b.lights[0].h.expect("defined"), [0.0, 0.0, 1.0]);
    close3(b.total, [0.9; 3]);
    // cos α = 1 and 1⁵⁰ = 1: the sharp preset has the same I, but its highlight is narrow.
    let sharp = run(&preset("phong.preset.sharp"));
    close(sharp.lights[0].power, 1.0);
    close3(sharp.total, [0.9; 3]);
}

// l̂ = (−24,0,−7)/25 = (−0.96,0,−0.28), v̂ = (0.8,0,0.6), r̂_v = (−0.8,0,0.6):
// cos Θ = −0.28 ≤ 0 but cos α = 0.768 − 0.168 = 0.6. With the setting (default) I_s = 0
// and I = I_a = 0.1; without it I_s = 0.6²·0.4 = 0.144, a highlight on the unlit side.
#[test]
fn light_behind_drops_specular() {
    let input = preset("phong.preset.light_behind");
    let r = run(&input);
    let l = &r.lights[0];
    close(l.cos_theta, -0.28);
    close(l.cos_alpha.expect("phong"), 0.6);
    assert!(l.specular_dropped);
    close3(r.terms.diffuse, [0.0; 3]);
    close3(r.terms.specular, [0.0; 3]);
    close3(r.total, [0.1; 3]);
    assert!(r.trace.summary.iter().any(|m| m.key == "phong.sum.dropped"));
    let kept = run(&PhongInput {
        drop_specular_when_unlit: false,
        ..input
    });
    assert!(!kept.lights[0].specular_dropped);
    close3(kept.terms.specular, [0.144; 3]);
    close3(kept.total, [0.244; 3]);
    assert!(
        kept.trace
            .summary
            .iter()
            .any(|m| m.key == "phong.sum.kept_back")
    );
}

// Grazing light (n̂·l̂ = 0 exactly) counts as unlit: no diffuse, specular dropped.
#[test]
fn grazing_light_is_unlit() {
    let input = PhongInput {
        normal: DVec3::Z,
        viewer: DVec3::new(-1.0, 0.0, 1.0),
        lights: vec![Light::white_point(DVec3::new(5.0, 0.0, 0.0))],
        ..PhongInput::default()
    };
    let r = run(&input);
    assert_eq!(r.lights[0].cos_theta, 0.0);
    assert!(r.lights[0].specular_dropped);
    close3(r.total, [0.1; 3]);
    // With n̂ = (1,2,2)/3 and l̂ ⟂ n̂ the rounded dot product is snapped to 0 as well.
    let tilted = PhongInput {
        normal: DVec3::new(1.0, 2.0, 2.0),
        lights: vec![Light::white_point(DVec3::new(2.0, -1.0, 0.0))],
        ..input
    };
    assert_eq!(run(&tilted).lights[0].cos_theta, 0.0);
}

// Spot at L = (0,0,4) with axis (0,0,−2), e = 2, P = (3,0,0): d̂ = (0.6,0,−0.8), d̂₀ =
// (0,0,−1), d̂₀·d̂ = 0.8, angle = acos 0.8 ≈ 36.87°. Cut-off 45°: inside, f = 0.64;
// cos Θ = 0.8, v̂ = n̂ so r̂_v = n̂ and cos α = 0.8; I_d = 0.64·0.8·0.5 = 0.256,
// I_s = 0.64·0.64·0.4 = 0.16384, I = 0.1 + 0.256 + 0.16384 = 0.51984.
// Cut-off 30°: outside, f = 0, I = I_a = 0.1.
#[test]
fn spot_inside_and_outside() {
    let r = run(&preset("phong.preset.spot"));
    let (d0, s) = r.lights[0].spot.expect("spot");
    close3(d0, [0.0, 0.0, -1.0]);
    close(s.cos, 0.8);
    close(s.angle_deg, 0.8f64.acos().to_degrees());
    assert!(s.inside);
    close(s.factor, 0.64);
    close3(r.terms.diffuse, [0.256; 3]);
    close3(r.terms.specular, [0.16384; 3]);
    close3(r.total, [0.51984; 3]);
    let o = run(&preset("phong.preset.spot_outside"));
    let (_, s) = o.lights[0].spot.expect("spot");
    assert!(!s.inside);
    assert_eq!(s.factor, 0.0);
    close3(o.total, [0.1; 3]);
}

// P = (4,0,0) under a spot at (0,0,4) pointing down: the angle is exactly 45°.
// A cut-off of 45° puts P on the edge, which counts as outside; 45.001° is inside with
// f = (1/√2)^e; 44.999° is outside.
#[test]
fn spot_cutoff_boundary() {
    let at = |cutoff: f64| {
        let input = PhongInput {
            point: DVec3::new(4.0, 0.0, 0.0),
            normal: DVec3::Z,
            viewer: DVec3::new(4.0, 0.0, 4.0),
            lights: vec![Light {
                kind: LightKind::Spot {
                    position: DVec3::new(0.0, 0.0, 4.0),
                    direction: DVec3::NEG_Z,
                    exponent: 4.0,
                    cutoff_deg: cutoff,
                },
                ..Light::white_point(DVec3::ZERO)
            }],
            ..PhongInput::default()
        };
        run(&input).lights[0].spot.expect("spot").1
    };
    let edge = at(45.0);
    close(edge.angle_deg, 45.0);
    assert!(!edge.inside);
    assert_eq!(edge.factor, 0.0);
    let wider = at(45.001);
    assert!(wider.inside);
    close(wider.factor, 0.25);
    assert!(!at(44.999).inside);
    // Straight below the spot the angle is 0: a cut-off of 0° still excludes it.
    let axis = spot(DVec3::NEG_Z, DVec3::NEG_Z, 1.0, 0.0);
    assert!(!axis.inside);
    let axis = spot(DVec3::NEG_Z, DVec3::NEG_Z, 1.0, 1e-6);
    assert!(axis.inside);
    close(axis.factor, 1.0);
}

// Directional light (0,0,1): cos Θ = 1, cos α = l̂·r̂_v = 0.6, I_s = 0.36·0.4 = 0.144,
// I = 0.1 + 0.5 + 0.144 = 0.744. With the point light of the grey task (0.59216) the sum
// is 1.33616, clamped to 1.
#[test]
fn directional_and_two_lights() {
    let d = run(&preset("phong.preset.directional"));
    close3(d.total, [0.744; 3]);
    let two = run(&preset("phong.preset.two_lights"));
    close3(two.terms.ambient, [0.2; 3]);
    close3(two.total, [1.33616; 3]);
    close3(two.clamped, [1.0; 3]);
    assert!(
        two.trace
            .summary
            .iter()
            .any(|m| m.key == "phong.sum.clamped")
    );
}

// Blinn–Phong on the grey task: l̂ + v̂ = (0.6, 0.8, 1.4), |l̂ + v̂|² = 2.96,
// n̂·ĥ = 1.4/√2.96, (n̂·ĥ)² = 1.96/2.96, I_s = 0.4·1.96/2.96.
#[test]
fn blinn_phong_hand_worked() {
    let r = run(&preset("phong.preset.blinn"));
    let l = &r.lights[0];
    close(l.cos_alpha.expect("defined"), 1.4 / 2.96f64.sqrt());
    close(l.power, 1.96 / 2.96);
    close3(r.terms.specular, [0.4 * 1.96 / 2.96; 3]);
    assert!(
        r.trace
            .steps
            .iter()
            .all(|s| s.message.key != "phong.msg.reflect")
    );
}

// l̂ = −v̂: no half vector, the specular term is 0 (not NaN).
#[test]
fn blinn_half_vector_undefined() {
    let input = PhongInput {
        normal: DVec3::Z,
        viewer: DVec3::new(-3.0, 0.0, -4.0),
        model: Model::BlinnPhong,
        drop_specular_when_unlit: false,
        ..PhongInput::default()
    };
    let r = run(&input);
    assert_eq!(r.lights[0].h, None);
    assert_eq!(r.lights[0].cos_alpha, None);
    close3(r.terms.specular, [0.0; 3]);
    assert!(r.total.is_finite());
}

// V = (0,4,−3): v̂ = (0,0.8,−0.6), n̂·v̂ = −0.6 < 0, r̂_v = (0,−0.8,−0.6),
// cos α = −0.48 → 0; I = 0.1 + 0.4 = 0.5, with a notice.
#[test]
fn viewer_behind() {
    let r = run(&preset("phong.preset.viewer_behind"));
    close(r.n_dot_v, -0.6);
    close(r.lights[0].cos_alpha.expect("phong"), -0.48);
    close3(r.total, [0.5; 3]);
    assert!(
        r.trace
            .summary
            .iter()
            .any(|m| m.key == "phong.sum.viewer_behind")
    );
}

// Pitfall: the power before the max. (−0.48)² = 0.2304 would give a highlight where
// cos α < 0; max first gives 0.
#[test]
fn max_before_power() {
    let r = run(&preset("phong.preset.viewer_behind"));
    assert_eq!(r.lights[0].power, 0.0);
    assert!((-0.48f64).powi(2) > 0.2);
}

// The lesson's pitfalls: the wrong value next to the one the trace gives.
#[test]
fn lesson_pitfalls() {
    let r = run(&preset("phong.preset.exam_grey"));
    let lt = &r.lights[0];
    // Not normalised: n·l̂ = 2.4 with n = (0,0,3), a "cosine" above 1.
    close(DVec3::new(0.0, 0.0, 3.0).dot(lt.l_hat), 2.4);
    close(lt.cos_theta, 0.8);
    // l the wrong way round (P − L): the lit point turns dark.
    let (_, wrong_l) = normalise(-lt.l).expect("non-zero");
    close(r.n_hat.dot(wrong_l), -0.8);
    // The shader-style reflect(v̂, n̂) = v̂ − 2(n̂·v̂)n̂ is −r̂_v: the highlight vanishes.
    let shader = r.v_hat - 2.0 * r.n_hat.dot(r.v_hat) * r.n_hat;
    close3(shader, [0.0, 0.8, -0.6]);
    close(lt.l_hat.dot(shader), -0.48);
    close(lt.cos_alpha.expect("phong"), 0.48);
    // Spot factor with l̂ instead of d̂ = −l̂: 143° and "outside".
    let s = run(&preset("phong.preset.spot"));
    let (d0, right) = s.lights[0].spot.expect("spot");
    let wrong = spot(d0, s.lights[0].l_hat, 2.0, 45.0);
    assert!(right.inside && !wrong.inside);
    close(wrong.cos, -0.8);
    close(wrong.angle_deg, 180.0 - 0.8f64.acos().to_degrees());
    // Component-wise, not a dot product: k_d * L_d is a colour.
    let rgb = run(&preset("phong.preset.exam_rgb"));
    let row = rgb
        .trace
        .table
        .rows
        .iter()
        .find(|row| row.cells[1] == Value::from("k_d * L_d"))
        .expect("product row");
    assert_eq!(row.cells[3], Value::tuple([0.9, 0.45, 0.135]));
}

// n = 0: 0⁰ = 1, so I_s = k_s L_s.
#[test]
fn zero_exponent() {
    let mut input = preset("phong.preset.viewer_behind");
    input.material.shininess = 0.0;
    let r = run(&input);
    close3(r.terms.specular, [0.4; 3]);
    assert!(
        r.trace
            .summary
            .iter()
            .any(|m| m.key == "phong.sum.zero_exponent")
    );
}

#[test]
fn errors_are_clear() {
    let base = PhongInput::default();
    let err = |i: PhongInput| phong(&i).expect_err("invalid").to_string();
    assert_eq!(
        err(PhongInput {
            normal: DVec3::ZERO,
            ..base.clone()
        }),
        "the normal n is the zero vector and has no direction"
    );
    assert_eq!(
        err(PhongInput {
            lights: vec![Light::white_point(DVec3::ZERO)],
            ..base.clone()
        }),
        "light 1 sits at the point P itself: l = L − P is the zero vector"
    );
    assert_eq!(
        err(PhongInput {
            viewer: DVec3::ZERO,
            ..base.clone()
        }),
        "the viewer V sits at the point P itself: v = V − P is the zero vector"
    );
    let mut neg = base.clone();
    neg.material.shininess = -1.0;
    assert_eq!(
        err(neg),
        "the shininess exponent n = -1 is negative; it must be at least 0"
    );
    let mut dir = base.clone();
    dir.lights.push(Light {
        kind: LightKind::Directional {
            direction: DVec3::ZERO,
        },
        ..Light::white_point(DVec3::ZERO)
    });
    assert_eq!(
        err(dir),
        "light 2: the direction towards the light is the zero vector"
    );
    let spot_with = |direction: DVec3, exponent: f64, cutoff_deg: f64| PhongInput {
        lights: vec![Light {
            kind: LightKind::Spot {
                position: DVec3::new(0.0, 0.0, 4.0),
                direction,
                exponent,
                cutoff_deg,
            },
            ..Light::white_point(DVec3::ZERO)
        }],
        ..PhongInput::default()
    };
    assert_eq!(
        err(spot_with(DVec3::ZERO, 1.0, 30.0)),
        "light 1: the spot direction is the zero vector"
    );
    assert_eq!(
        err(spot_with(DVec3::NEG_Z, -2.0, 30.0)),
        "light 1: the spot exponent -2 is negative; it must be at least 0"
    );
    assert_eq!(
        err(spot_with(DVec3::NEG_Z, 1.0, 95.0)),
        "light 1: the spot cut-off 95° is outside [0°, 90°]"
    );
    assert_eq!(
        err(PhongInput {
            point: DVec3::new(f64::NAN, 0.0, 0.0),
            ..base.clone()
        }),
        "P is not a finite number"
    );
    assert_eq!(
        err(PhongInput {
            viewer: DVec3::new(0.0, 2e15, 0.0),
            ..base.clone()
        }),
        "V = 2000000000000000 is too large; magnitudes up to 1e15 are accepted"
    );
    let mut k = base.clone();
    k.material.diffuse = Term::Rgb([0.5, -0.1, 0.5]);
    assert_eq!(
        err(k),
        "k_d = -0.1 is negative; coefficients and intensities must be at least 0"
    );
    assert_eq!(
        err(PhongInput {
            lights: vec![],
            ..base.clone()
        }),
        "there is no light source; give at least one"
    );
    assert_eq!(
        err(PhongInput {
            lights: vec![Light::white_point(DVec3::ONE); MAX_LIGHTS + 1],
            ..base
        }),
        "17 lights given; at most 16 are accepted"
    );
}

// Tiny and large (but accepted) vectors normalise without underflow or overflow.
#[test]
fn errors_in_german() {
    let bad = PhongInput {
        normal: DVec3::ZERO,
        ..PhongInput::default()
    };
    let e = phong(&bad).expect_err("invalid");
    assert_eq!(e.message().render(Lang::En), e.to_string());
    assert_eq!(
        e.message().render(Lang::De),
        "die Normale n ist der Nullvektor und hat keine Richtung"
    );
    let mut neg = PhongInput::default();
    neg.lights[0].diffuse = Term::Grey(-1.0);
    let e = phong(&neg).expect_err("invalid");
    assert_eq!(
        e.message().render(Lang::De),
        "L_d von Lichtquelle 1 = -1 ist negativ; Reflexionsfaktoren und Intensitäten müssen mindestens 0 sein"
    );
    let mut spot = preset("phong.preset.spot");
    if let LightKind::Spot { exponent, .. } = &mut spot.lights[0].kind {
        *exponent = f64::NAN;
    }
    let e = phong(&spot).expect_err("invalid");
    assert_eq!(
        e.message().render(Lang::De),
        "der Spot-Exponent von Lichtquelle 1 ist keine endliche Zahl"
    );
}

#[test]
fn extreme_magnitudes_stay_finite() {
    let input = PhongInput {
        normal: DVec3::new(0.0, 0.0, 1e-300),
        viewer: DVec3::new(0.0, 4e14, 3e14),
        lights: vec![Light::white_point(DVec3::new(3e-200, 0.0, 4e-200))],
        ..PhongInput::default()
    };
    let r = run(&input);
    close3(r.n_hat, [0.0, 0.0, 1.0]);
    close3(r.lights[0].l_hat, [0.6, 0.0, 0.8]);
    close3(r.total, [0.59216; 3]);
}

// The trace's steps read as the hand computation.
#[test]
fn steps_read_as_on_paper() {
    let r = run(&preset("phong.preset.exam_grey"));
    let lines: Vec<String> = r
        .trace
        .steps
        .iter()
        .map(|s| s.message.render_with(Lang::En, 4))
        .collect();
    assert_eq!(
        lines[0],
        "Normalise the normal: |n| = √(n·n) = √9 = 3; n̂ = (0, 0, 3) / 3 = (0, 0, 1)."
    );
    assert!(lines.contains(
        &"Reflect v̂ at n̂: n̂·v̂ = 0.6; r̂_v = 2(n̂·v̂)n̂ − v̂ = 2·0.6·(0, 0, 1) − (0, 0.8, 0.6) = (0, -0.8, 0.6).".to_string()
    ));
    assert!(
        lines.contains(&"Light 1: max(cos α, 0)^n = max(0.48, 0)^2 = 0.48^2 = 0.2304.".to_string())
    );
    assert!(lines.contains(
        &"Light 1: I_s = max(cos α, 0)^n · k_s * L_s = 0.2304 · 0.4 * 1 = 0.2304 · 0.4 = 0.0922.".to_string()
    ));
    // The number of decimals is the reader's choice.
    let specular = r
        .trace
        .steps
        .iter()
        .find(|s| s.message.key == "phong.msg.specular")
        .expect("specular step");
    assert_eq!(
        specular.message.render_with(Lang::De, 5),
        "Lichtquelle 1: I_s = max(cos α, 0)^n · k_s * L_s = 0.2304 · 0.4 * 1 = 0.2304 · 0.4 = 0.09216."
    );
    assert_eq!(
        lines.last().map(String::as_str),
        Some("Every channel of 0.5922 lies in [0, 1]: nothing to clamp, I' = 0.5922.")
    );
    // Every step and table row are in order and linked.
    for (i, row) in r.trace.table.rows.iter().enumerate() {
        let s = row.step.expect("linked");
        assert!(r.trace.steps[s].row.is_some_and(|first| first <= i));
    }
}

// Every message of every preset's trace has English and German text.
#[test]
fn every_key_is_in_the_catalogue() {
    for (key, input) in presets() {
        assert_ne!(crate::i18n::text(key, Lang::De), key);
        let mut variants = vec![input.clone()];
        variants.push(PhongInput {
            model: Model::BlinnPhong,
            drop_specular_when_unlit: false,
            ..input
        });
        for v in variants {
            let r = run(&v);
            let keys = r
                .trace
                .steps
                .iter()
                .map(|s| &s.message)
                .chain(&r.trace.summary)
                .map(|m| m.key.clone())
                .chain(r.trace.pseudocode.iter().cloned())
                .chain(r.trace.table.columns.iter().map(|c| c.label.clone()));
            for k in keys {
                for lang in [Lang::En, Lang::De] {
                    assert!(
                        crate::i18n::template(&k, lang).is_some(),
                        "{k} missing in {lang:?}"
                    );
                }
            }
            // serde_json without `float_roundtrip` may change the last bit of a decimal,
            // so compare the structure.
            let back = Trace::from_json(&r.trace.to_json()).expect("loads back");
            assert_eq!(back.steps.len(), r.trace.steps.len());
            assert_eq!(back.table.rows.len(), r.trace.table.rows.len());
        }
    }
}

/// The course's spot convention scales the whole light: the lesson's spot preset worked by
/// hand (f = 0.8² = 0.64, `k_a L_a` = 0.1, `k_d L_d` cos Θ = 0.5 · 0.8, `k_s L_s` cos² α = 0.4 · 0.64)
/// gives 0.64 · (0.1 + 0.4 + 0.256) = 0.48384 instead of 0.1 + 0.64 · 0.656 = 0.51984, and
/// outside the cone 0 instead of the ambient 0.1. Lights that are no spots are not touched.
#[test]
fn the_course_spot_scales_the_ambient_term_too() {
    let course = |mut i: PhongInput| {
        i.spot_scales_ambient = true;
        i
    };
    close3(run(&preset("phong.preset.spot")).total, [0.51984; 3]);
    let r = run(&course(preset("phong.preset.spot")));
    close3(r.total, [0.48384; 3]);
    assert!(
        r.trace
            .steps
            .iter()
            .any(|s| s.message.key == "phong.msg.ambient_spot")
    );
    close3(run(&preset("phong.preset.spot_outside")).total, [0.1; 3]);
    close3(
        run(&course(preset("phong.preset.spot_outside"))).total,
        [0.0; 3],
    );
    let grey = preset("phong.preset.exam_grey");
    close3(run(&course(grey.clone())).total, [0.59216; 3]);
    // The renderer's lighting agrees with the trace.
    let i = course(preset("phong.preset.spot"));
    let shaded = shade(
        i.point,
        i.normal,
        i.viewer,
        &i.material,
        &i.lights,
        i.settings(),
    )
    .unwrap();
    close3(
        shaded.ambient + shaded.diffuse + shaded.specular,
        [0.48384; 3],
    );
}
