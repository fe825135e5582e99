//! The exam trainer: generators over many seeds, the check's verdicts, and the `exam` and
//! `check` command-line contract.

use crate::common::run_cli as run;
use cg_core::trainer::{self, CellRole, Difficulty, Topic};
use cg_core::{Lang, Trace};
use cg_workbench::cli::trace::replay;
use std::collections::HashSet;
use std::process::Command;

fn traced(t: &trainer::Task) -> Trace {
    replay(&t.argv).unwrap_or_else(|e| panic!("{} {:?}: {}", t.id, t.argv, e.line(Lang::En)))
}

fn solution_grids(t: &trainer::Task, trace: &Trace) -> Vec<Vec<Vec<String>>> {
    trainer::sheet_task(t, trace, Lang::En, true)
        .tables
        .into_iter()
        .map(|t| t.rows)
        .collect()
}

/// The (table, row, column) of every asked cell, in reading order.
fn asked(topic: Topic, trace: &Trace) -> Vec<(usize, usize, usize)> {
    let mut cells = Vec::new();
    for (t, table) in trainer::task_tables(topic, trace).into_iter().enumerate() {
        for (r, row) in trainer::roles(topic, t, table).iter().enumerate() {
            for (c, role) in row.iter().enumerate() {
                if *role == CellRole::Asked {
                    cells.push((t, r, c));
                }
            }
        }
    }
    cells
}

/// A wrong answer for a cell whose solution is `s`.
fn wrong(s: &str) -> String {
    if let Ok(n) = s.parse::<i64>() {
        return (n + 7).to_string();
    }
    if let Ok(x) = s.parse::<f64>() {
        return format!("{}", x + 3.25);
    }
    format!("{s} x")
}

#[test]
fn every_task_replays_and_its_solution_scores_one() {
    for topic in Topic::ALL {
        for level in Difficulty::ALL {
            for seed in 0..40u64 {
                let t = trainer::task(topic, seed, level);
                assert_eq!(t.argv[0], "trace");
                assert_eq!(t.argv[1], topic.name());
                let trace = traced(&t);
                assert!(!trace.table.rows.is_empty(), "{:?}", t.argv);
                assert!(
                    !asked(topic, &trace).is_empty(),
                    "{:?} asks nothing",
                    t.argv
                );
                let grids = solution_grids(&t, &trace);
                // The solution's cells are the trace's cells as the CSV export writes them.
                for (g, table) in grids.iter().zip(trainer::task_tables(topic, &trace)) {
                    for (row, trow) in g.iter().zip(&table.rows) {
                        for (cell, v) in row.iter().zip(&trow.cells) {
                            assert_eq!(*cell, cg_core::export::csv_value(v, 4));
                        }
                    }
                }
                let report = trainer::check_task(&t.id, topic, &trace, &grids, Lang::En);
                assert!(
                    report.correct && report.right == report.cells && report.cells > 0,
                    "{:?}: {report:?}",
                    t.argv
                );
                // The same seed draws the same task.
                assert_eq!(trainer::task(topic, seed, level), t);
            }
        }
    }
}

#[test]
fn one_changed_cell_is_named_and_of_two_the_earlier() {
    for topic in Topic::ALL {
        for seed in 0..12u64 {
            let t = trainer::task(topic, seed, Difficulty::Exam);
            let trace = traced(&t);
            let cells = asked(topic, &trace);
            let pick = |k: u64| cells[(k as usize * 7919 + seed as usize) % cells.len()];
            let (a, b) = (pick(1), pick(2));
            let mut grids = solution_grids(&t, &trace);
            let original = grids[b.0][b.1][b.2].clone();
            grids[b.0][b.1][b.2] = wrong(&original);
            let r = trainer::check_task(&t.id, topic, &trace, &grids, Lang::De);
            let w = r.first_wrong.expect("a wrong cell");
            assert_eq!((w.table, w.row, w.column), b, "{:?}", t.argv);
            assert_eq!(w.got, wrong(&original));
            assert!(!w.explanation.is_empty());
            assert_eq!(r.right + 1, r.cells);
            if a != b {
                grids[a.0][a.1][a.2] = wrong(&grids[a.0][a.1][a.2].clone());
                let r = trainer::check_task(&t.id, topic, &trace, &grids, Lang::En);
                let w = r.first_wrong.expect("a wrong cell");
                assert_eq!((w.table, w.row, w.column), a.min(b), "{:?}", t.argv);
                assert_eq!(r.right + 2, r.cells);
            }
        }
    }
}

#[test]
fn equal_forms_are_accepted_in_a_real_task() {
    // Bresenham from (0,0) to (8,3) by hand: d = −2, 4, −6, 0, −10, −4, 2, −8.
    let t = trainer::Task {
        id: "bresenham-1".into(),
        topic: Topic::Bresenham,
        seed: 0,
        difficulty: Difficulty::Exam,
        argv: ["trace", "bresenham", "--from", "0,0", "--to", "8,3"]
            .map(String::from)
            .to_vec(),
        question: cg_core::Message::new("trainer.q.bresenham"),
    };
    let trace = traced(&t);
    let mut grids = solution_grids(&t, &trace);
    let d = trace
        .table
        .columns
        .iter()
        .position(|c| c.key == "d")
        .unwrap();
    let m = trace
        .table
        .columns
        .iter()
        .position(|c| c.key == "m")
        .unwrap();
    assert_eq!(grids[0][0][d], "-2");
    grids[0][0][d] = " −2.0 ".into();
    grids[0][1][d] = "8/2".into();
    grids[0][0][m] = "(1,0.5)".into();
    let r = trainer::check_task(&t.id, t.topic, &trace, &grids, Lang::En);
    assert!(r.correct, "{r:?}");
    grids[0][3][d] = "1".into();
    let r = trainer::check_task(&t.id, t.topic, &trace, &grids, Lang::En);
    let w = r.first_wrong.unwrap();
    assert_eq!((w.row, w.column, w.expected.as_str()), (3, d, "0"));
    assert!(w.explanation.contains("you wrote 1"), "{}", w.explanation);
}

#[allow(clippy::unwrap_used)] // a test helper: a missing flag is a failed test
fn flag<'a>(argv: &'a [String], name: &str) -> &'a str {
    let i = argv.iter().position(|a| a == name).unwrap();
    &argv[i + 1]
}

#[allow(clippy::unwrap_used)] // a test helper
fn ints(s: &str) -> Vec<i64> {
    s.split([',', ' ']).map(|p| p.parse().unwrap()).collect()
}

#[test]
fn tasks_vary_over_forty_seeds() {
    // Bresenham: all eight octants, with and without a tie.
    let mut octants = HashSet::new();
    let mut ties = HashSet::new();
    for seed in 0..40 {
        let t = trainer::task(Topic::Bresenham, seed, Difficulty::Exam);
        let (a, b) = (ints(flag(&t.argv, "--from")), ints(flag(&t.argv, "--to")));
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let pixels = dx.abs().max(dy.abs()) + 1;
        assert!((6..=12).contains(&pixels), "{:?}", t.argv);
        octants.insert((dx > 0, dy > 0, dx.abs() > dy.abs()));
        let trace = traced(&t);
        let d = trace
            .table
            .columns
            .iter()
            .position(|c| c.key == "d")
            .unwrap();
        ties.insert(
            trace
                .table
                .rows
                .iter()
                .any(|r| r.cells[d] == cg_core::Value::Int(0)),
        );
    }
    assert_eq!(octants.len(), 8, "{octants:?}");
    assert_eq!(ties.len(), 2);

    // Scanline: horizontal edges and a second local minimum appear.
    let (mut horizontal, mut non_monotone) = (0, 0);
    for seed in 0..40 {
        let t = trainer::task(Topic::Scanline, seed, Difficulty::Exam);
        let p = ints(flag(&t.argv, "--polygon"));
        let pts: Vec<[i64; 2]> = p.chunks(2).map(|c| [c[0], c[1]]).collect();
        let n = pts.len();
        assert!((4..=6).contains(&n));
        if (0..n).any(|i| pts[i][1] == pts[(i + 1) % n][1]) {
            horizontal += 1;
        }
        let minima = (0..n)
            .filter(|&i| {
                let (prev, next) = (pts[(i + n - 1) % n][1], pts[(i + 1) % n][1]);
                pts[i][1] < prev && pts[i][1] < next
            })
            .count();
        if minima >= 2 {
            non_monotone += 1;
        }
        traced(&t);
    }
    assert!(horizontal >= 8, "{horizontal} tasks with a horizontal edge");
    assert!(
        non_monotone >= 4,
        "{non_monotone} tasks with two local minima"
    );

    // Line clipping: visible and rejected results, both methods, and the trivial cases
    // (both inside: every outcode 0000; a shared bit: one row).
    let (mut visible, mut hidden, mut lb) = (0, 0, 0);
    let mut outside_not_trivial = 0;
    for seed in 0..40 {
        let t = trainer::task(Topic::ClipLine, seed, Difficulty::Exam);
        let trace = traced(&t);
        if trace.result["visible"] == serde_json::Value::Bool(true) {
            visible += 1;
        } else {
            hidden += 1;
            // Rejected after more than one edge: no shared outcode bit rejected it.
            if trace.table.rows.len() > 1 {
                outside_not_trivial += 1;
            }
        }
        if t.argv.iter().any(|a| a == "liang-barsky") {
            lb += 1;
        }
    }
    assert!(
        visible >= 10 && hidden >= 5 && lb >= 5,
        "{visible} {hidden} {lb}"
    );
    assert!(outside_not_trivial >= 1);
    let warm: Vec<Trace> = (0..40)
        .map(|s| traced(&trainer::task(Topic::ClipLine, s, Difficulty::WarmUp)))
        .collect();
    assert!(
        warm.iter()
            .any(|t| t.result["visible"] == serde_json::Value::Bool(false))
    );

    // Colour: several conversions, grey among the tricky ones.
    let pairs: HashSet<(String, String)> = (0..40)
        .map(|s| {
            let t = trainer::task(Topic::Color, s, Difficulty::Exam);
            (
                flag(&t.argv, "--from").to_string(),
                flag(&t.argv, "--to").to_string(),
            )
        })
        .collect();
    assert!(pairs.len() >= 4, "{pairs:?}");
    // Phong: a light behind the surface among the tricky tasks.
    assert!((0..40).any(|s| {
        let t = trainer::task(Topic::Phong, s, Difficulty::Tricky);
        let l = ints(flag(&t.argv, "--light"));
        let p = ints(flag(&t.argv, "--point"));
        l[2] < p[2]
    }));
    // Phong: two lights in some exam tasks, never in the same place.
    let two = (0..40)
        .map(|s| trainer::task(Topic::Phong, s, Difficulty::Exam))
        .filter(|t| t.argv.iter().filter(|a| *a == "--light").count() == 2)
        .inspect(|t| {
            let at: Vec<&String> = t
                .argv
                .windows(2)
                .filter(|w| w[0] == "--light")
                .map(|w| &w[1])
                .collect();
            assert_ne!(at[0], at[1], "{:?}", t.argv);
        })
        .count();
    assert!(two >= 5, "{two} tasks with two lights");
    // Homogeneous clipping: a segment crossing w = 0 among the tricky tasks.
    assert!((0..40).any(|s| {
        let t = trainer::task(Topic::ClipHomogeneous, s, Difficulty::Tricky);
        t.argv.iter().any(|a| a == "--segment") && {
            let v = ints(flag(&t.argv, "--segment"));
            v[3] > 0 && v[7] < 0
        }
    }));

    // Point in polygon: 4 to 6 vertices, S inside and outside, never on the boundary, and
    // on the exam level some task with a vertex on the positive x axis; on the tricky level
    // every task has one.
    // A vertex on the x axis adds a row after the n edges'.
    let vertex_row = |trace: &Trace| {
        trace.table.rows.len() > trace.input["polygon"].as_array().map_or(0, Vec::len)
    };
    let (mut inside, mut outside, mut on_axis) = (0, 0, 0);
    for seed in 0..40 {
        let t = trainer::task(Topic::PointInPolygon, seed, Difficulty::Exam);
        let n = flag(&t.argv, "--polygon").split_whitespace().count();
        assert!((4..=6).contains(&n), "{:?}", t.argv);
        let trace = traced(&t);
        assert_eq!(trace.result["on_boundary"], false, "{:?}", t.argv);
        if trace.result["inside"] == true {
            inside += 1;
        } else {
            outside += 1;
        }
        if vertex_row(&trace) {
            on_axis += 1;
        }
    }
    assert!(inside >= 10 && outside >= 10, "{inside} {outside}");
    assert!(on_axis >= 5, "{on_axis} tasks with a vertex on the axis");
    for seed in 0..40 {
        let trace = traced(&trainer::task(
            Topic::PointInPolygon,
            seed,
            Difficulty::Tricky,
        ));
        assert!(vertex_row(&trace), "{:?}", trace.input);
    }

    // Slab: hits and misses; no zero direction component at warm-up, some on the exam level,
    // one in every tricky task.
    let zero_components = |t: &trainer::Task| {
        ints(flag(&t.argv, "--direction"))
            .iter()
            .filter(|c| **c == 0)
            .count()
    };
    let mut hits = [0, 0];
    for level in Difficulty::ALL {
        let mut zeros = 0;
        for seed in 0..40 {
            let t = trainer::task(Topic::Slab, seed, level);
            let z = zero_components(&t);
            match level {
                Difficulty::WarmUp => assert_eq!(z, 0, "{:?}", t.argv),
                Difficulty::Tricky => assert!(z >= 1, "{:?}", t.argv),
                Difficulty::Exam => {}
            }
            zeros += usize::from(z > 0);
            hits[usize::from(traced(&t).result["hit"] == true)] += 1;
        }
        if level == Difficulty::Exam {
            assert!((5..35).contains(&zeros), "{zeros} exam tasks with r_k = 0");
        }
    }
    assert!(hits[0] >= 20 && hits[1] >= 20, "{hits:?}");

    // Ray–sphere: every root is an integer where the ray meets the sphere; misses on the
    // exam level.
    let mut misses = 0;
    for level in Difficulty::ALL {
        for seed in 0..40 {
            let t = trainer::task(Topic::Intersect, seed, level);
            let trace = traced(&t);
            let alphas = trace.result["alphas_exact"].as_array().unwrap();
            if alphas.is_empty() {
                misses += 1;
                assert_ne!(level, Difficulty::WarmUp, "{:?}", t.argv);
            }
            for a in alphas {
                let a = a.as_str().unwrap_or("not exact");
                assert!(a.parse::<i64>().is_ok(), "α = {a}: {:?}", t.argv);
            }
        }
    }
    assert!(misses >= 5, "{misses} misses");

    // Ray tree: two levels at least; on the tricky level a ray that brings the background.
    let mut background = 0;
    for seed in 0..40 {
        let t = trainer::task(Topic::RayTree, seed, Difficulty::Exam);
        assert!(
            t.argv.iter().filter(|a| *a == "--node").count() >= 2,
            "{:?}",
            t.argv
        );
        let tricky = trainer::task(Topic::RayTree, seed, Difficulty::Tricky);
        let trace = traced(&tricky);
        if trace
            .steps
            .iter()
            .any(|s| s.message.key == "rsum.msg.node_bg")
        {
            background += 1;
        }
    }
    assert!(
        background >= 10,
        "{background} tricky trees with the background"
    );
}

#[test]
fn exam_json_contract() {
    let args = ["exam", "--topics", "bresenham,wtv,color", "--seed", "4711"];
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["seed"], 4711);
    assert_eq!(v["lang"], "en");
    assert!(v["schema_version"].is_u64());
    let tasks = v["tasks"].as_array().unwrap();
    assert_eq!(tasks.len(), 3);
    for (task, topic) in tasks.iter().zip(["bresenham", "wtv", "color"]) {
        assert_eq!(task["topic"], topic);
        let command: Vec<String> = task["command"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_str().unwrap().to_string())
            .collect();
        assert_eq!(command[0], "trace");
        // tables[0] is the trace's main table: its given cells are the CSV's cells.
        let mut argv: Vec<&str> = command.iter().map(String::as_str).collect();
        argv.extend(["--format", "csv"]);
        let (code, csv, _) = run(&argv);
        assert_eq!(code, 0);
        let main: Vec<&str> = csv.split("\n\n").next().unwrap().lines().skip(1).collect();
        let rows = task["tables"][0]["rows"].as_array().unwrap();
        assert_eq!(rows.len(), main.len());
        let empty = rows
            .iter()
            .flat_map(|r| r.as_array().unwrap())
            .filter(|c| c.as_str() == Some(""))
            .count();
        assert!(empty > 0, "a task leaves cells to compute");
        assert!(task["question"].as_str().unwrap().len() > 20);
    }
    // The same arguments give the same bytes; another seed other tasks.
    assert_eq!(run(&args).1, out);
    let other = run(&["exam", "--topics", "bresenham,wtv,color", "--seed", "4712"]).1;
    assert_ne!(other, out);
    // --count: K tasks per topic; the solution sheet asks the same tasks in the same order.
    let (_, three, _) = run(&[
        "exam", "--topics", "scanline", "--seed", "9", "--count", "3",
    ]);
    let (_, sol, _) = run(&[
        "exam",
        "--topics",
        "scanline",
        "--seed",
        "9",
        "--count",
        "3",
        "--solutions",
    ]);
    let (a, b): (serde_json::Value, serde_json::Value) = (
        serde_json::from_str(&three).unwrap(),
        serde_json::from_str(&sol).unwrap(),
    );
    assert_eq!(a["tasks"].as_array().unwrap().len(), 3);
    for (x, y) in a["tasks"]
        .as_array()
        .unwrap()
        .iter()
        .zip(b["tasks"].as_array().unwrap())
    {
        assert_eq!(x["command"], y["command"]);
        assert_eq!(x["id"], y["id"]);
    }
}

#[test]
fn exam_bad_input_is_one_line_and_exit_2() {
    for (args, needle) in [
        (
            vec!["exam", "--topics", "bresenham,foo", "--seed", "1"],
            "foo",
        ),
        (vec!["exam", "--topics", "", "--seed", "1"], "topic"),
        (vec!["exam", "--topics", "wtv", "--seed", "-3"], "--seed"),
        (
            vec!["exam", "--topics", "wtv", "--seed", "1", "--count", "0"],
            "--count",
        ),
        (
            vec!["exam", "--topics", "wtv", "--seed", "1", "--count", "x"],
            "--count",
        ),
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty());
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(needle), "{needle} in {err}");
    }
    let (code, _, err) = run(&["exam", "--topics", "foo", "--seed", "1", "--lang", "de"]);
    assert_eq!(code, 2);
    assert!(err.contains("unbekanntes Thema"), "{err}");
}

#[test]
fn check_contract() {
    let dir = tempfile::tempdir().unwrap();
    let exam = dir.path().join("exam.json");
    let sol = dir.path().join("sol.json");
    let topics =
        "bresenham,scanline,clip-line,clip-polygon,clip-homogeneous,wtv,color,phong,vertex";
    let base = ["exam", "--topics", topics, "--seed", "31"];
    let write = |path: &std::path::Path, extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend(extra);
        a.extend(["-o", path.to_str().unwrap()]);
        assert_eq!(run(&a).0, 0);
    };
    write(&exam, &[]);
    write(&sol, &["--solutions"]);
    let check = |answers: &std::path::Path| {
        let (code, out, err) = run(&[
            "check",
            "--exam",
            exam.to_str().unwrap(),
            "--answers",
            answers.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str::<serde_json::Value>(&out).unwrap()
    };
    let perfect = check(&sol);
    assert_eq!(perfect["score"], 1.0);
    for t in perfect["tasks"].as_array().unwrap() {
        assert_eq!(t["correct"], true);
        assert!(t["first_wrong"].is_null());
        assert_eq!(t["cells"], t["right"]);
    }
    // Empty answers: exit 0, score 0, the first asked cell named.
    let empty = check(&exam);
    assert_eq!(empty["score"], 0.0);
    let fw = &empty["tasks"][0]["first_wrong"];
    assert_eq!(fw["table"], 0);
    assert_eq!(fw["got"], "");
    // One changed cell of the second task.
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&sol).unwrap()).unwrap();
    let cell = &mut v["tasks"][1]["tables"][0]["rows"][2][6];
    let old = cell.as_str().unwrap().to_string();
    *cell = serde_json::Value::String(wrong(&old));
    let changed = dir.path().join("changed.json");
    std::fs::write(&changed, v.to_string()).unwrap();
    let r = check(&changed);
    let fw = &r["tasks"][1]["first_wrong"];
    assert_eq!(
        (
            fw["table"].as_u64(),
            fw["row"].as_u64(),
            fw["column"].as_u64()
        ),
        (Some(0), Some(2), Some(6))
    );
    assert_eq!(fw["expected"], old.as_str());
    let score = r["score"].as_f64().unwrap();
    assert!(score < 1.0 && score > 0.9, "{score}");
    // The text report and German.
    let (code, out, _) = run(&[
        "check",
        "--exam",
        exam.to_str().unwrap(),
        "--answers",
        changed.to_str().unwrap(),
        "--format",
        "text",
        "--lang",
        "de",
    ]);
    assert_eq!(code, 0);
    assert!(
        out.contains("✗ scanline-1") && out.contains("Punkte"),
        "{out}"
    );

    // Malformed and mismatched files: one line, exit 2.
    let garbage = dir.path().join("garbage.json");
    std::fs::write(&garbage, "{ not json").unwrap();
    let other = dir.path().join("other.json");
    assert_eq!(
        run(&[
            "exam",
            "--topics",
            "wtv",
            "--seed",
            "5",
            "-o",
            other.to_str().unwrap()
        ])
        .0,
        0
    );
    let mut short: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&sol).unwrap()).unwrap();
    short["tasks"][0]["tables"][0]["rows"]
        .as_array_mut()
        .unwrap()
        .pop();
    let shortened = dir.path().join("short.json");
    std::fs::write(&shortened, short.to_string()).unwrap();
    for answers in [
        &garbage,
        &other,
        &shortened,
        &dir.path().join("missing.json"),
    ] {
        let (code, out, err) = run(&[
            "check",
            "--exam",
            exam.to_str().unwrap(),
            "--answers",
            answers.to_str().unwrap(),
        ]);
        assert_eq!(code, 2, "{answers:?}: {err}");
        assert!(out.is_empty());
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
}

#[test]
fn sheets_in_markdown_and_latex() {
    let dir = tempfile::tempdir().unwrap();
    let md = dir.path().join("sheet.md");
    let topics =
        "bresenham,scanline,clip-line,clip-polygon,clip-homogeneous,wtv,color,phong,vertex";
    let (code, _, err) = run(&[
        "exam",
        "--topics",
        topics,
        "--seed",
        "4711",
        "--format",
        "md",
        "--lang",
        "de",
        "-o",
        md.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&md).unwrap();
    assert!(text.starts_with("# Übungsblatt (Seed 4711)"), "{text}");
    assert!(text.contains("![bresenham-1](sheet-bresenham-1.svg)"));
    let svg = std::fs::read_to_string(dir.path().join("sheet-bresenham-1.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("<polyline"));
    assert!(dir.path().join("sheet-clip-polygon-1.svg").exists());
    assert!(
        !dir.path().join("sheet-phong-1.svg").exists(),
        "Phong needs no picture"
    );

    for (lang, solutions) in [("en", false), ("de", true)] {
        let tex = dir.path().join(format!("sheet-{lang}.tex"));
        let mut args = vec![
            "exam",
            "--topics",
            topics,
            "--seed",
            "4711",
            "--format",
            "tex",
            "--lang",
            lang,
            "-o",
            tex.to_str().unwrap(),
        ];
        if solutions {
            args.push("--solutions");
        }
        assert_eq!(run(&args).0, 0);
        let source = std::fs::read_to_string(&tex).unwrap();
        assert!(source.contains("\\begin{tikzpicture}"));
        assert!(
            source.is_ascii(),
            "pdflatex reads ASCII without an encoding"
        );
        let Ok(out) = Command::new("pdflatex")
            .args(["-interaction=nonstopmode", "-halt-on-error"])
            .arg(&tex)
            .current_dir(dir.path())
            .output()
        else {
            eprintln!("pdflatex is not installed: the sheet is not compiled");
            continue;
        };
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stdout)
        );
    }
}

/// The panels' course rules (the settings a practice task is computed and checked with): a
/// task with the rule's arguments replays, its solution scores 1, and over forty seeds the
/// rule changes some task's table (it is not a no-op on the generated tasks).
#[test]
fn tasks_under_the_course_rules_replay_and_score_one() {
    let rules: [(Topic, &[&str]); 3] = [
        (Topic::ClipPolygon, &["--on-edge", "twice"]),
        (Topic::Scanline, &["--remove-after-drawing"]),
        (Topic::Phong, &["--keep-unlit-specular"]),
    ];
    for (topic, args) in rules {
        let mut changed = 0;
        for level in Difficulty::ALL {
            for seed in 0..40u64 {
                let plain = trainer::task(topic, seed, level);
                let mut t = plain.clone();
                if !t.argv.iter().any(|a| a == args[0]) {
                    t.argv.extend(args.iter().map(|s| (*s).to_string()));
                }
                let trace = traced(&t);
                let grids = solution_grids(&t, &trace);
                let report = trainer::check_task(&t.id, topic, &trace, &grids, Lang::En);
                assert!(report.correct, "{:?}: {report:?}", t.argv);
                if trace.tables != traced(&plain).tables || trace.table != traced(&plain).table {
                    changed += 1;
                }
            }
        }
        assert!(changed > 0, "{topic:?}: {args:?} never changes a task");
    }
}

/// The words of a ray-tracing table are catalogue keys: a German sheet shows them in German,
/// and the check takes them in either language.
#[test]
fn table_words_follow_the_sheet_language_and_check_in_both() {
    let t = trainer::Task {
        id: "point-in-polygon-1".into(),
        topic: Topic::PointInPolygon,
        seed: 0,
        difficulty: Difficulty::Exam,
        argv: [
            "trace",
            "point-in-polygon",
            "--polygon",
            "0,-2,1 2,0,1 3,0,1 4,2,1 0,2,1",
            "--point",
            "1,0,1",
        ]
        .map(String::from)
        .to_vec(),
        question: cg_core::Message::new("trainer.q.point_in_polygon"),
    };
    let trace = traced(&t);
    let case = trace
        .table
        .columns
        .iter()
        .position(|c| c.key == "case")
        .unwrap();
    let de = trainer::sheet_task(&t, &trace, Lang::De, true);
    let en = trainer::sheet_task(&t, &trace, Lang::En, true);
    assert_eq!(de.tables[0].rows[0][case], "Ecke");
    assert_eq!(en.tables[0].rows[0][case], "vertex");
    assert_eq!(de.tables[0].rows[5][case], "Vorzeichen verschieden");
    let mut grids: Vec<Vec<Vec<String>>> = en.tables.iter().map(|t| t.rows.clone()).collect();
    grids[0][0][case] = "Ecke".into();
    grids[0][1][case] = "on axis".into();
    let r = trainer::check_task(&t.id, t.topic, &trace, &grids, Lang::En);
    assert!(r.correct, "{r:?}");
    grids[0][0][case] = "Kante".into();
    let r = trainer::check_task(&t.id, t.topic, &trace, &grids, Lang::De);
    let w = r.first_wrong.unwrap();
    assert_eq!((w.row, w.column, w.expected.as_str()), (0, case, "Ecke"));
}

#[test]
fn run_length_and_huffman_codes_are_checked_as_written() {
    // An RLE task: the written code of a run in lower case is wrong, as written it is right.
    let t = trainer::Task {
        id: "rle-1".into(),
        topic: Topic::Rle,
        seed: 0,
        difficulty: Difficulty::Exam,
        argv: ["trace", "rle", "--text", "HAAAALLO"]
            .map(String::from)
            .to_vec(),
        question: cg_core::Message::new("trainer.q.rle"),
    };
    let trace = traced(&t);
    let written = trace
        .table
        .columns
        .iter()
        .position(|c| c.key == "written")
        .unwrap();
    let mut grids = solution_grids(&t, &trace);
    assert_eq!(grids[0][1][written], "4A");
    assert!(trainer::check_task(&t.id, t.topic, &trace, &grids, Lang::En).correct);
    grids[0][1][written] = "4a".into();
    let r = trainer::check_task(&t.id, t.topic, &trace, &grids, Lang::En);
    let w = r.first_wrong.expect("4a is wrong");
    assert_eq!((w.row, w.column), (1, written));
    // A Huffman task (ABRACADABRA: A = 0, B = 110): A's code written 00 is wrong, although
    // it reads as the same number.
    let t = trainer::Task {
        id: "huffman-1".into(),
        topic: Topic::Huffman,
        seed: 0,
        difficulty: Difficulty::Exam,
        argv: ["trace", "huffman", "--text", "ABRACADABRA"]
            .map(String::from)
            .to_vec(),
        question: cg_core::Message::new("trainer.q.huffman"),
    };
    let trace = traced(&t);
    let mut grids = solution_grids(&t, &trace);
    let codes = &trainer::task_tables(Topic::Huffman, &trace)[1];
    assert_eq!(codes.id, "codes");
    let col = codes.columns.iter().position(|c| c.key == "code").unwrap();
    assert_eq!(grids[1][0][col], "0");
    assert_eq!(grids[1][1][col], "110");
    grids[1][0][col] = "00".into();
    let r = trainer::check_task(&t.id, t.topic, &trace, &grids, Lang::De);
    let w = r.first_wrong.expect("00 is not 0");
    assert_eq!((w.table, w.row, w.column), (1, 0, col));
}
