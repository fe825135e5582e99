//! Every core error reaches the command line in the chosen language: bad input for each
//! algorithm with `--lang de` gives one German line on stderr and exit status 2.
#![allow(clippy::unwrap_used)]

use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_cg-workbench");

/// Runs with `--lang de`: exit 2, nothing on stdout, one line on stderr starting `Fehler:`
/// and containing every needle.
fn german(args: &[&str], needles: &[&str]) {
    let out = Command::new(BIN)
        .args(args)
        .args(["--lang", "de"])
        .stdin(Stdio::null())
        .output()
        .expect("binary runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?}");
    assert_eq!(err.lines().count(), 1, "one line: {err:?}");
    assert!(err.starts_with("Fehler: "), "{err}");
    for n in needles {
        assert!(err.contains(n), "'{n}' in: {err}");
    }
}

const PHONG: [&str; 22] = [
    "--point",
    "0,0,0",
    "--light",
    "1,1,1",
    "--viewer",
    "0,0,1",
    "--ka",
    "0.1",
    "--kd",
    "0.5",
    "--ks",
    "0.5",
    "--la",
    "1",
    "--ld",
    "1",
    "--ls",
    "1",
    "--shininess",
    "2",
    "--normal",
    "0,0,1",
];

fn phong(extra: &[&'static str]) -> Vec<&'static str> {
    let mut v = vec!["trace", "phong"];
    v.extend(PHONG);
    v.extend(extra);
    v
}

#[test]
fn bresenham_in_german() {
    german(
        &["trace", "bresenham", "--from", "0,0", "--to", "9999999,0"],
        &["Fehler: die Koordinate 9999999 liegt außerhalb des Bereichs ±1000000"],
    );
}

#[test]
fn wtv_in_german() {
    german(
        &[
            "trace",
            "wtv",
            "--window",
            "0,0,1,1",
            "--viewport",
            "0,2,10,1",
            "--point",
            "0,0",
        ],
        &["Viewport: y_max (1) muss größer als y_min (2) sein"],
    );
    german(
        &[
            "trace",
            "wtv",
            "--window",
            "0,0,1,1",
            "--viewport",
            "0,0,10,10",
            "--point",
            "1e1001,1",
        ],
        &["der Exponent von '1e1001'"],
    );
}

#[test]
fn scanline_in_german() {
    german(
        &["trace", "scanline", "--polygon", "0,0 1,1"],
        &["mindestens 3 Eckpunkte, angegeben sind 2"],
    );
    german(
        &["trace", "scanline", "--polygon", "0,0 1,1 0.5,2"],
        &["Eckpunkt 3", "keine ganze Zahl"],
    );
}

#[test]
fn clipping_in_german() {
    german(
        &["trace", "clip-polygon", "--polygon", "0,0 1,1"],
        &["mindestens drei Eckpunkte"],
    );
    german(
        &["trace", "clip-homogeneous", "--point", "0,0,0,0"],
        &["homogenen Koordinaten"],
    );
}

#[test]
fn phong_in_german() {
    let mut zero = phong(&[]);
    *zero.last_mut().unwrap() = "0,0,0";
    german(&zero, &["die Normale n ist der Nullvektor"]);
    german(
        &phong(&[
            "--light-type",
            "spot",
            "--spot-direction",
            "0,0,0",
            "--spot-exponent",
            "1",
            "--spot-cutoff",
            "30",
        ]),
        &["Lichtquelle 1: die Spotrichtung ist der Nullvektor"],
    );
}

#[test]
fn vertex_and_render_in_german() {
    german(
        &[
            "trace", "vertex", "--point", "0,0,0", "--eye", "1,1,1", "--target", "1,1,1",
        ],
        &["Kamera: Beobachterpunkt und Zielpunkt müssen verschieden sein"],
    );
    german(
        &["trace", "vertex", "--point", "0,0,0", "--near", "0"],
        &["Kamera: near muss größer als 0 sein"],
    );
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("x.png");
    let png = png.to_str().unwrap();
    german(
        &[
            "render", "--scene", "nope", "--width", "8", "--height", "8", "-o", png,
        ],
        &["unbekannte Szene 'nope'"],
    );
    let off = dir.path().join("a.off");
    std::fs::write(&off, "OFF\n1 0 0\n0 x 0\n").unwrap();
    german(
        &[
            "render",
            "--mesh",
            off.to_str().unwrap(),
            "--width",
            "8",
            "--height",
            "8",
            "-o",
            png,
        ],
        &["OFF: Zeile 3: 'x' ist keine Zahl"],
    );
    let trace = dir.path().join("t.json");
    std::fs::write(&trace, "{").unwrap();
    german(
        &["trace", "--load", trace.to_str().unwrap()],
        &["keine Trace-Datei"],
    );
}

/// Runs and returns stdout, asserting success.
fn ok(args: &[&str]) -> String {
    let out = Command::new(BIN)
        .args(args)
        .stdin(Stdio::null())
        .output()
        .expect("binary runs");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn one_number_grammar_on_every_flag() {
    // A fraction on a camera flag is the same camera as its decimal where that is exact.
    let vertex = |eye: &str| {
        ok(&[
            "trace", "vertex", "--point", "0,0,0", "--eye", eye, "--format", "json",
        ])
    };
    assert_eq!(vertex("1/4,1,4"), vertex("0.25,1,4"));
    assert_eq!(vertex("2/8,2/2,8/2"), vertex("0.25,1,4"));
    // Integer flags take any spelling of a whole number.
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.png");
    let b = dir.path().join("b.png");
    ok(&[
        "render",
        "--scene",
        "cube",
        "--width",
        "16",
        "--height",
        "12",
        "-o",
        a.to_str().unwrap(),
    ]);
    ok(&[
        "render",
        "--scene",
        "cube",
        "--width",
        "32/2",
        "--height",
        "1.2e1",
        "--fovy",
        "90/2",
        "--eye",
        "0,0,36/10",
        "-o",
        b.to_str().unwrap(),
    ]);
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    let bresenham = |to: &str| {
        ok(&[
            "trace",
            "bresenham",
            "--from",
            "0,0",
            "--to",
            to,
            "--format",
            "json",
        ])
    };
    assert_eq!(bresenham("16/2,3"), bresenham("8,3"));
}

#[test]
fn number_errors_name_the_flag_in_the_chosen_language() {
    german(
        &["trace", "vertex", "--point", "0,0,0", "--eye", "1/0,1,4"],
        &["Fehler: --eye: '1/0' teilt durch null"],
    );
    german(
        &[
            "render", "--scene", "cube", "--width", "2.5", "--height", "8", "-o", "x.png",
        ],
        &["Fehler: --width: '2.5' ist keine ganze Zahl"],
    );
    german(
        &["trace", "phong", "--point", "x,0,0"],
        &["Fehler: --point: 'x' ist keine Zahl"],
    );
    german(
        &["trace", "clip-polygon", "--polygon", "0,0 1,0 1,x"],
        &["Fehler: --polygon: Eckpunkt 3: 'x' ist keine Zahl"],
    );
    german(
        &["bench", "--frames", "1e40"],
        &["Fehler: --frames: '1e40' liegt außerhalb von 0–18446744073709551615"],
    );
    german(
        &[
            "trace",
            "color",
            "--from",
            "rgb",
            "--to",
            "hsv",
            "--value",
            "1/3,0,NaN",
        ],
        &["Fehler: --value: 'NaN' ist keine endliche Zahl"],
    );
}

#[test]
fn clap_usage_errors_in_german() {
    german(
        &["trace", "bresenham", "--frm", "0,0", "--to", "1,1"],
        &["unbekanntes Argument", "--frm"],
    );
    german(
        &["trace", "bresenham", "--from", "0,0"],
        &["es fehlen die Argumente", "--to"],
    );
    german(
        &[
            "trace",
            "bresenham",
            "--from",
            "0,0",
            "--to",
            "1,1",
            "--format",
            "pdf",
        ],
        &["ungültiger Wert 'pdf'", "--format"],
    );
    german(
        &["trace", "bresenhem"],
        &["unbekannter Unterbefehl 'bresenhem'"],
    );
}
