//! Contract of `cg-workbench trace phong`: exit status, one-line errors, JSON keys and values.

use std::process::{Command, Output};

// The grey exam task: P = 0, n = (0,0,3), L = (3,0,4), V = (0,4,3), k = 0.1/0.5/0.4, n = 2.
// By hand: n̂ = (0,0,1), l̂ = (0.6,0,0.8), v̂ = (0,0.8,0.6), r̂_v = 2·0.6·n̂ − v̂ = (0,−0.8,0.6),
// cos Θ = 0.8, cos α = 0.48, 0.48² = 0.2304; I_a = 0.1, I_d = 0.4, I_s = 0.09216,
// I = 0.59216.
const GREY: &[(&str, &str)] = &[
    ("--point", "0,0,0"),
    ("--normal", "0,0,3"),
    ("--light", "3,0,4"),
    ("--viewer", "0,4,3"),
    ("--ka", "0.1"),
    ("--kd", "0.5"),
    ("--ks", "0.4"),
    ("--shininess", "2"),
    ("--la", "1"),
    ("--ld", "1"),
    ("--ls", "1"),
];

// Runs `trace phong` with the grey task, `changes` replacing or adding flags, `extra` appended.
fn run(changes: &[(&str, &str)], extra: &[&str]) -> Output {
    let mut args: Vec<String> = vec!["trace".into(), "phong".into()];
    for (flag, value) in GREY {
        let value = changes
            .iter()
            .find(|(f, _)| f == flag)
            .map_or(*value, |(_, v)| *v);
        args.push((*flag).into());
        args.push(value.into());
    }
    for (flag, value) in changes {
        if !GREY.iter().any(|(f, _)| f == flag) {
            args.push((*flag).into());
            args.push((*value).into());
        }
    }
    args.extend(extra.iter().map(|s| (*s).to_string()));
    Command::new(env!("CARGO_BIN_EXE_cg-workbench"))
        .args(&args)
        .output()
        .expect("the binary runs")
}

fn json(changes: &[(&str, &str)], extra: &[&str]) -> serde_json::Value {
    let mut extra = extra.to_vec();
    extra.extend(["--format", "json"]);
    let out = run(changes, &extra);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

fn vec3(v: &serde_json::Value) -> [f64; 3] {
    serde_json::from_value(v.clone()).expect("an [x, y, z] array")
}

fn close(v: &serde_json::Value, want: [f64; 3]) {
    let got = vec3(v);
    for (g, w) in got.into_iter().zip(want) {
        cg_core::assert_close!(g, w, 1e-12, "{got:?} != {want:?}");
    }
}

// Exit status 2 with exactly one line on stderr that contains `needle`.
fn fails(changes: &[(&str, &str)], extra: &[&str], needle: &str) {
    let out = run(changes, extra);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains(needle), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn grey_exam_task() {
    let doc = json(&[], &[]);
    for key in ["algorithm", "input", "steps", "result"] {
        assert!(doc.get(key).is_some(), "missing {key}");
    }
    assert_eq!(doc["algorithm"], "phong");
    let r = &doc["result"];
    close(&r["ambient"], [0.1; 3]);
    close(&r["diffuse"], [0.4; 3]);
    close(&r["specular"], [0.09216; 3]);
    close(&r["total"], [0.59216; 3]);
    close(&r["clamped"], [0.59216; 3]);
    close(&r["n"], [0.0, 0.0, 1.0]);
    close(&r["l"], [0.6, 0.0, 0.8]);
    close(&r["v"], [0.0, 0.8, 0.6]);
    close(&r["r"], [0.0, -0.8, 0.6]);
}

// RGB terms: n = (1,2,2), L − P = (2,1,2), V − P = (0,0,3); n̂·l̂ = 8/9, cos α = 14/27.
// I_d = 8/9 · (0.9, 0.45, 0.27) * (1, 1, 0.5) = (0.8, 0.4, 0.12);
// I_s = (14/27)³ · 0.5 = 1372/19683; I = (0.9, 0.5, 0.22) + 1372/19683.
#[test]
fn rgb_terms() {
    let doc = json(
        &[
            ("--normal", "1,2,2"),
            ("--light", "2,1,2"),
            ("--viewer", "0,0,3"),
            ("--kd", "0.9,0.45,0.27"),
            ("--ks", "0.5"),
            ("--shininess", "3"),
            ("--ld", "1,1,0.5"),
        ],
        &[],
    );
    let r = &doc["result"];
    close(&r["diffuse"], [0.8, 0.4, 0.12]);
    let s = 1372.0 / 19683.0;
    close(&r["specular"], [s; 3]);
    close(&r["total"], [0.9 + s, 0.5 + s, 0.22 + s]);
    close(&r["r"], [4.0 / 9.0, 8.0 / 9.0, -1.0 / 9.0]);
}

// Directional light (0,0,2) towards the light: l̂ = (0,0,1), cos Θ = 1, cos α = 0.6,
// I = 0.1 + 0.5 + 0.36·0.4 = 0.744.
#[test]
fn directional_light() {
    let doc = json(
        &[("--light", "0,0,2"), ("--light-type", "directional")],
        &[],
    );
    close(&doc["result"]["l"], [0.0, 0.0, 1.0]);
    close(&doc["result"]["total"], [0.744; 3]);
}

// Spot at (0,0,4) along (0,0,−1), e = 2, P = (3,0,0): angle acos 0.8 ≈ 36.87°.
// Cut-off 45°: f = 0.64, I = 0.1 + 0.64·0.8·0.5 + 0.64·0.64·0.4 = 0.51984; 30°: I = 0.1.
#[test]
fn spot_light_cone() {
    let spot = |cutoff: &'static str| {
        json(
            &[
                ("--point", "3,0,0"),
                ("--normal", "0,0,1"),
                ("--light", "0,0,4"),
                ("--viewer", "3,0,5"),
                ("--light-type", "spot"),
                ("--spot-direction", "0,0,-1"),
                ("--spot-exponent", "2"),
                ("--spot-cutoff", cutoff),
            ],
            &[],
        )
    };
    let inside = spot("45");
    close(&inside["result"]["total"], [0.51984; 3]);
    assert!(
        (inside["result"]["lights"][0]["spot_factor"]
            .as_f64()
            .expect("f")
            - 0.64)
            .abs()
            < 1e-12
    );
    close(&spot("30")["result"]["total"], [0.1; 3]);
}

// Blinn–Phong: ĥ = (0.6, 0.8, 1.4)/√2.96, (n̂·ĥ)² = 1.96/2.96, I_s = 0.4 · 1.96/2.96.
#[test]
fn blinn_phong() {
    let doc = json(&[("--model", "blinn-phong")], &[]);
    close(&doc["result"]["specular"], [0.4 * 1.96 / 2.96; 3]);
    assert_eq!(doc["result"]["model"], "blinn-phong");
}

// Light behind the surface: l̂ = (−0.96,0,−0.28), v̂ = (0.8,0,0.6), cos α = 0.6 although
// n̂·l̂ = −0.28. Dropped by default (I = 0.1); kept with the flag (I_s = 0.144, I = 0.244).
#[test]
fn unlit_specular_setting() {
    let behind = [
        ("--normal", "0,0,1"),
        ("--light", "-24,0,-7"),
        ("--viewer", "4,0,3"),
    ];
    let dropped = json(&behind, &[]);
    close(&dropped["result"]["total"], [0.1; 3]);
    assert_eq!(dropped["result"]["lights"][0]["specular_dropped"], true);
    let kept = json(&behind, &["--keep-unlit-specular"]);
    close(&kept["result"]["specular"], [0.144; 3]);
    close(&kept["result"]["total"], [0.244; 3]);
}

// Two lights' worth of light in one: L_d = 2 pushes the sum over 1, and it is clamped.
#[test]
fn sum_is_clamped() {
    let doc = json(&[("--ld", "2"), ("--ls", "2")], &[]);
    close(&doc["result"]["total"], [0.1 + 0.8 + 0.18432; 3]);
    close(&doc["result"]["clamped"], [1.0; 3]);
}

#[test]
fn text_output_in_german() {
    let out = run(&[], &["--lang", "de", "--decimals", "3"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("Phong-Beleuchtung (Handrechnung)"), "{text}");
    assert!(text.contains("I = 0.592 (unbegrenzt)"), "{text}");
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    fails(
        &[("--normal", "0,0,0")],
        &[],
        "the normal n is the zero vector",
    );
    fails(
        &[("--light", "0,0,0")],
        &[],
        "light 1 sits at the point P itself",
    );
    fails(
        &[("--viewer", "0,0,0")],
        &[],
        "the viewer V sits at the point P itself",
    );
    fails(
        &[("--shininess", "-1")],
        &[],
        "shininess exponent n = -1 is negative",
    );
    fails(
        &[("--light-type", "directional"), ("--light", "0,0,0")],
        &[],
        "direction towards the light is the zero vector",
    );
    fails(
        &[("--light-type", "spot")],
        &[],
        "--light-type spot needs --spot-direction, --spot-exponent, --spot-cutoff",
    );
    fails(
        &[("--spot-cutoff", "30")],
        &[],
        "--spot-cutoff is only used with --light-type spot",
    );
    fails(
        &[
            ("--light-type", "spot"),
            ("--spot-direction", "0,0,-1"),
            ("--spot-exponent", "1"),
            ("--spot-cutoff", "95"),
        ],
        &[],
        "cut-off 95° is outside [0°, 90°]",
    );
    fails(
        &[
            ("--light-type", "spot"),
            ("--spot-direction", "0,0,0"),
            ("--spot-exponent", "1"),
            ("--spot-cutoff", "30"),
        ],
        &[],
        "spot direction is the zero vector",
    );
    fails(
        &[("--kd", "0.5,0.5")],
        &[],
        "a colour is R,G,B or one number",
    );
    fails(&[("--kd", "-0.5")], &[], "k_d = -0.5 is negative");
    fails(&[("--point", "nan,0,0")], &[], "--point");
    fails(&[("--model", "gouraud")], &[], "--model");
    fails(&[("--light-type", "area")], &[], "--light-type");
}

#[test]
fn missing_flag_is_one_line_and_exit_2() {
    let out = Command::new(env!("CARGO_BIN_EXE_cg-workbench"))
        .args(["trace", "phong", "--point", "0,0,0"])
        .output()
        .expect("the binary runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("required"), "{err}");
}

#[test]
fn two_lights_add_up() {
    // The grey task with k_d = 0.2 and a second light at (0, 0, 5), by hand: light 1 gives
    // I_a = 0.1, I_d = 0.2·0.8 = 0.16, I_s = 0.4·0.48² = 0.09216; light 2 has l̂ = n̂ = (0,0,1),
    // cos Θ = 1, cos α = l̂·r̂_v = 0.6: I_a = 0.1, I_d = 0.2, I_s = 0.4·0.36 = 0.144.
    // I = 0.2 + 0.36 + 0.23616 = 0.79616.
    let v = json(&[("--kd", "0.2")], &["--light", "0,0,5"]);
    let lights = v["result"]["lights"].as_array().expect("lights");
    assert_eq!(lights.len(), 2);
    close(&v["result"]["total"], [0.79616; 3]);
    close(&lights[1]["specular"], [0.144; 3]);
    // Seventeen lights are refused in one line.
    let mut many = Vec::new();
    for _ in 0..16 {
        many.extend(["--light", "1,0,1"]);
    }
    fails(&[], &many, "16");
}
