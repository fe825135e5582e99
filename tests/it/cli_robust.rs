//! Command-line contract for untrusted input: bad input gives one line on stderr and exit
//! status 2, never a panic, an abort, a hang or unbounded memory.
#![allow(clippy::unwrap_used)]

use std::path::Path;
use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_cg-workbench");

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(BIN)
        .args(args)
        .stdin(Stdio::null())
        .output()
        .expect("binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Exit status 2, nothing on stdout, exactly one line on stderr containing every needle.
/// Returns the line.
fn one_line_error(args: &[&str], needles: &[&str]) -> String {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "exit status for {args:?}; stderr: {err}");
    assert!(out.is_empty(), "nothing on stdout: {out}");
    assert!(err.ends_with('\n'), "{err:?}");
    assert_eq!(err.lines().count(), 1, "one line: {err:?}");
    for needle in needles {
        assert!(err.contains(needle), "'{needle}' in: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
    err.trim_end().to_string()
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

const SQUARE_OFF: &str = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";

fn render_args<'a>(mesh: &'a str, out: &'a str) -> Vec<&'a str> {
    vec![
        "render", "--mesh", mesh, "--width", "8", "--height", "8", "-o", out,
    ]
}

#[test]
fn off_face_vertex_count_of_u64_max_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let off = write(
        dir.path(),
        "max.off",
        "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n18446744073709551615 0 1 2\n",
    );
    let png = dir.path().join("o.png");
    let png = png.to_str().unwrap();
    let needle = "line 6: the face says 18446744073709551615 vertices, but its line has 3 indices";
    one_line_error(&render_args(&off, png), &[needle]);
    one_line_error(&["bench", "--mesh", &off, "--frames", "1"], &[needle]);
    assert!(!Path::new(png).exists(), "no image for a refused mesh");
    // In German, too.
    let mut de = render_args(&off, png);
    de.extend(["--lang", "de"]);
    one_line_error(
        &de,
        &[
            "Fehler: ",
            "Zeile 6: die Fläche nennt 18446744073709551615 Ecken, ihre Zeile hat aber 3 Indizes",
        ],
    );
}

#[test]
fn off_header_counts_are_checked_against_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("o.png");
    let png = png.to_str().unwrap();
    let off = write(
        dir.path(),
        "big.off",
        "OFF\n5000000000 60000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
    );
    one_line_error(
        &render_args(&off, png),
        &["the mesh is too large (at most 67108864 triangles)"],
    );
    let off = write(
        dir.path(),
        "promise.off",
        "OFF\n50000000 50000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
    );
    one_line_error(
        &render_args(&off, png),
        &[
            "line 2: the header promises 50000000 vertices and 50000000 faces, more than the 4 lines after it",
        ],
    );
    // The good square still renders.
    let ok = write(dir.path(), "square.off", SQUARE_OFF);
    let (code, _, err) = run(&render_args(&ok, png));
    assert_eq!(code, 0, "{err}");
    assert!(Path::new(png).exists());
}

#[test]
fn obj_indices_that_do_not_exist_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("o.png");
    let png = png.to_str().unwrap();
    for face in [
        "f 1 2 18446744073709551615",
        "f 1 2 9223372036854775807",
        "f 1 2 -9223372036854775808",
        "f 1 2 4",
    ] {
        let obj = write(
            dir.path(),
            "bad.obj",
            &format!("v 0 0 0\nv 1 0 0\nv 0 1 0\n{face}\n"),
        );
        one_line_error(&render_args(&obj, png), &["bad.obj: OBJ: "]);
    }
}

#[test]
fn devices_and_fifos_are_not_read() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("o.png");
    let png = png.to_str().unwrap();
    one_line_error(
        &render_args("/dev/zero", png),
        &["/dev/zero: unknown mesh format"],
    );
    // A device with a mesh's name.
    let link = dir.path().join("zero.off");
    std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
    let link = link.to_str().unwrap();
    one_line_error(
        &render_args(link, png),
        &["the mesh file ", "zero.off is not a regular file"],
    );
    one_line_error(
        &["trace", "--load", "/dev/urandom"],
        &["the trace file /dev/urandom is not a regular file"],
    );
    one_line_error(
        &["trace", "--load", "/dev/urandom", "--lang", "de"],
        &["Fehler: die Trace-Datei /dev/urandom ist keine gewöhnliche Datei"],
    );
    one_line_error(
        &["trace", "--load", dir.path().to_str().unwrap()],
        &["is not a regular file"],
    );
    // An OBJ whose mtllib names a device.
    let obj = write(
        dir.path(),
        "m.obj",
        "mtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    );
    one_line_error(
        &render_args(&obj, png),
        &["the MTL file /dev/zero is not a regular file"],
    );
    // A FIFO would block the reader: it is refused before it is opened.
    let fifo = dir.path().join("pipe.json");
    if Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success())
    {
        one_line_error(
            &["trace", "--load", fifo.to_str().unwrap()],
            &["pipe.json is not a regular file"],
        );
    } else {
        println!("note: mkfifo is not available; the FIFO case is not checked");
    }
}

#[test]
fn files_beyond_the_limits_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("o.png");
    let png = png.to_str().unwrap();
    // Sparse files: large, but they take no disk.
    let sparse = |name: &str, len: u64| {
        let p = dir.path().join(name);
        std::fs::File::create(&p).unwrap().set_len(len).unwrap();
        p.to_str().unwrap().to_string()
    };
    let off = sparse("huge.off", (256 << 20) + 1);
    one_line_error(
        &render_args(&off, png),
        &["the mesh file ", "huge.off is larger than 256 MiB"],
    );
    let json = sparse("huge.json", (64 << 20) + 1);
    one_line_error(
        &["trace", "--load", &json],
        &["the trace file ", "huge.json is larger than 64 MiB"],
    );
    sparse("big.mtl", (16 << 20) + 1);
    let obj = write(
        dir.path(),
        "m.obj",
        "mtllib big.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    );
    one_line_error(
        &render_args(&obj, png),
        &["the MTL file ", "big.mtl is larger than 16 MiB"],
    );
    // A missing MTL file still gives the default material.
    let obj = write(
        dir.path(),
        "n.obj",
        "mtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    );
    let (code, _, err) = run(&render_args(&obj, png));
    assert_eq!(code, 0, "{err}");
    // A trace that is not UTF-8.
    let bin = dir.path().join("bin.json");
    std::fs::write(&bin, [0xff, 0xfe, b'{']).unwrap();
    one_line_error(
        &["trace", "--load", bin.to_str().unwrap()],
        &["not a trace file: the text is not UTF-8"],
    );
}

#[test]
fn bench_numbers_are_bounded() {
    for frames in ["2147483648", "18446744073709551615", "10000000", "0"] {
        one_line_error(
            &["bench", "--frames", frames, "--width", "8", "--height", "8"],
            &[&format!("--frames must be 1–10000, got {frames}")],
        );
    }
    one_line_error(
        &["bench", "--frames", "5", "--lang", "de", "--width", "0"],
        &["Fehler: --width muss 1–16384 Pixel sein, nicht 0"],
    );
    one_line_error(
        &["bench", "--frames", "1", "--height", "16385"],
        &["--height must be 1–16384 pixels, got 16385"],
    );
    one_line_error(
        &[
            "bench", "--frames", "10000", "--width", "1000", "--height", "1000",
        ],
        &["--frames × --width × --height must be at most 2147483648 pixels, got 10000000000"],
    );
    one_line_error(
        &["bench", "--frames", "1", "--threads", "100000"],
        &["--threads must be 0–256, got 100000"],
    );
    // Beyond u64: clap refuses it, in one line.
    one_line_error(
        &["bench", "--frames", "99999999999999999999999"],
        &["--frames"],
    );
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("o.png");
    one_line_error(
        &[
            "render",
            "--scene",
            "cube",
            "--width",
            "0",
            "--height",
            "8",
            "-o",
            png.to_str().unwrap(),
        ],
        &["--width must be 1–16384 pixels, got 0"],
    );
}

#[test]
fn bench_work_is_bounded_by_the_mesh() {
    // 10 000 frames of a mesh of 300 000 triangles would take hours.
    let dir = tempfile::tempdir().unwrap();
    let mut off = String::from("OFF\n3 300000 0\n0 0 0\n1 0 0\n0 1 0\n");
    for _ in 0..300_000 {
        off.push_str("3 0 1 2\n");
    }
    let off = write(dir.path(), "many.off", &off);
    one_line_error(
        &[
            "bench", "--mesh", &off, "--frames", "10000", "--width", "8", "--height", "8",
        ],
        &["--frames × the mesh's 300000 triangles must be at most 2147483648, got 3000000000"],
    );
}

/// Runs `sh -c 'ulimit -v KB; exec BIN ARGS'`; `None` where there is no `sh`.
fn run_limited(kib: u64, args: &[&str]) -> Option<(i32, String)> {
    let script = format!("ulimit -v {kib} && exec \"$0\" \"$@\"");
    let out = Command::new("sh")
        .arg("-c")
        .arg(script)
        .arg(BIN)
        .args(args)
        .output()
        .ok()?;
    Some((
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    ))
}

#[test]
fn a_large_render_where_memory_is_short_is_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("o.png");
    let png = png.to_str().unwrap();
    // 16384² pixels need 3.25 GiB of framebuffer (colour, depth, face and stencil: 13 bytes
    // a pixel); give the process 2 GiB of address space.
    let Some((code, err)) = run_limited(
        2 << 20,
        &[
            "render", "--scene", "cube", "--width", "16384", "--height", "16384", "-o", png,
        ],
    ) else {
        println!("note: no sh; the memory limit is not checked");
        return;
    };
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.lines().count(), 1, "{err:?}");
    assert!(
        err.contains("not enough memory for a 16384×16384 image (3328 MiB)"),
        "{err}"
    );
    assert!(!Path::new(png).exists());
}

#[test]
fn overflowing_results_are_refused() {
    fn vertex<'a>(extra: &[&'a str]) -> Vec<&'a str> {
        let mut a = vec!["trace", "vertex"];
        a.extend_from_slice(extra);
        a
    }
    let line = one_line_error(&vertex(&["--point", "1e308,0,0"]), &[]);
    assert_eq!(
        line,
        "error: the input is too large: x (clip) overflows (is not a finite number)"
    );
    let line = one_line_error(&vertex(&["--point", "0,0,0", "--far", "1e308"]), &[]);
    assert_eq!(
        line,
        "error: the input is too large: z (clip) overflows (is not a finite number)"
    );
    let line = one_line_error(&vertex(&["--point", "1e308,0,0", "--lang", "de"]), &[]);
    assert_eq!(
        line,
        "Fehler: die Eingabe ist zu groß: x (clip) läuft über (ist keine endliche Zahl)"
    );
    // Colour conversions in floating point overflow too.
    one_line_error(
        &[
            "trace",
            "color",
            "--from",
            "xyz",
            "--to",
            "rgb",
            "--value",
            "1e308,1e308,1e308",
        ],
        &["error: the input is too large: value (XYZ → RGB, R) overflows"],
    );
    one_line_error(
        &[
            "trace",
            "color",
            "--from",
            "xyy",
            "--to",
            "xyz",
            "--value",
            "0.3,1e-300,1e308",
        ],
        &["error: the input is too large: value (xyY → XYZ, X) overflows"],
    );
    // A finite input whose result is finite still prints.
    let (code, out, err) = run(&vertex(&["--point", "1e3,0,0"]));
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains("NaN") && !out.contains('∞'), "{out}");
}

#[test]
fn a_newline_in_the_input_stays_on_one_line() {
    let line = one_line_error(
        &[
            "trace", "color", "--from", "rgb", "--to", "hsv", "--value", "1\n2,0,0",
        ],
        &["'1\\n2' is not a number"],
    );
    assert!(line.starts_with("error: --value: "), "{line}");
    let line = one_line_error(
        &["trace", "--load", "/nonexistent/a\nb.json"],
        &["/nonexistent/a\\nb.json"],
    );
    assert!(line.contains("cannot read the trace file"), "{line}");
    // Arguments clap refuses are one line too.
    one_line_error(
        &["trace", "bresenham", "--from", "0,0\n1", "--to", "1,1"],
        &["--from"],
    );
}

#[test]
fn extreme_integers_are_refused_not_panicked_on() {
    one_line_error(
        &[
            "trace",
            "scanline",
            "--polygon",
            "-9223372036854775808,0 9223372036854775807,5 0,9",
        ],
        &["coordinate -9223372036854775808 is outside the range ±1000000"],
    );
    one_line_error(
        &[
            "trace",
            "bresenham",
            "--from",
            "-9223372036854775808,0",
            "--to",
            "9223372036854775807,0",
        ],
        &["outside the range ±1000000"],
    );
    one_line_error(
        &[
            "trace",
            "vertex",
            "--point",
            "1,1,1",
            "--viewport",
            "4294967295,4294967295",
        ],
        &["the viewport may be at most 16384×16384"],
    );
}

#[test]
fn camera_and_scene_numbers_are_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("o.png");
    let png = png.to_str().unwrap();
    let render = |extra: &[&str]| {
        let mut a = vec![
            "render", "--scene", "cube", "--width", "8", "--height", "8", "-o", png,
        ];
        a.extend_from_slice(extra);
        one_line_error(&a, &[])
    };
    assert_eq!(
        render(&["--eye", "1e308,1e308,1e308"]),
        "error: --eye and --target are too far apart: their distance overflows (is not a finite number)"
    );
    assert_eq!(
        render(&["--background", "2,0,0"]),
        "error: --background: each channel must lie in [0, 1], got 2"
    );
    assert_eq!(
        render(&["--background", "0,-0.5,0", "--lang", "de"]),
        "Fehler: --background: jeder Kanal muss in [0, 1] liegen, nicht -0.5"
    );
    one_line_error(
        &[
            "bench",
            "--frames",
            "1",
            "--width",
            "8",
            "--height",
            "8",
            "--distance",
            "1e300",
        ],
        &["--distance must be at most 1000000 (the mesh has extent 2), got 1e300"],
    );
    one_line_error(
        &[
            "trace",
            "vertex",
            "--point",
            "1,1,1",
            "--eye",
            "-1e308,0,0",
            "--target",
            "1e308,0,0",
        ],
        &["their distance overflows"],
    );
}

#[test]
fn core_errors_follow_the_language_where_the_core_has_german() {
    let line = one_line_error(
        &[
            "trace",
            "clip-line",
            "--window",
            "1,0,0,1",
            "--from",
            "0,0",
            "--to",
            "1,1",
            "--lang",
            "de",
        ],
        &[],
    );
    assert_eq!(
        line,
        "Fehler: Fenster: x_max (0) muss größer als x_min (1) sein"
    );
    let line = one_line_error(
        &[
            "trace", "color", "--from", "rgb", "--to", "hsv", "--value", "2,0,0", "--lang", "de",
        ],
        &[],
    );
    assert_eq!(line, "Fehler: RGB: R = 2 liegt außerhalb von [0, 1]");
    let line = one_line_error(
        &[
            "trace", "color", "--from", "rgb", "--to", "hsv", "--value", "2,0,0",
        ],
        &[],
    );
    assert_eq!(line, "error: RGB: R = 2 is outside [0, 1]");
}
