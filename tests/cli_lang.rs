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
            "99999999999999999999999999999999999999,1",
        ],
        &["exakte Arithmetik"],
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
