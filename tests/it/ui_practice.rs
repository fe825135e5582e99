//! Practising in the panels: a seeded task, a wrong cell typed, checked and explained;
//! snapshots of the Bresenham and scanline panels practising.

use cg_core::Lang;
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use egui_kittest::kittest::Queryable as _;

use crate::common::{app, harness};

/// Switches the shown panel to practising and draws a task (the seed 0 of a new app).
fn new_task(h: &mut egui_kittest::Harness<'_, WorkbenchApp>, lang: Lang) {
    let (practise, new) = match lang {
        Lang::En => ("Practise", "🎲 New task"),
        Lang::De => ("Üben", "🎲 Neue Aufgabe"),
    };
    h.get_by_role_and_label(egui::accesskit::Role::Button, practise)
        .click();
    h.run_steps(2);
    h.get_by_role_and_label(egui::accesskit::Role::Button, new)
        .click();
    h.run_steps(3);
}

#[test]
fn bresenham_practice_marks_the_first_wrong_cell() {
    let mut h = harness(app(Lang::En, PanelId::Bresenham));
    new_task(&mut h, Lang::En);
    let task = h.state().panels.bresenham.shell.practice.argv.clone();
    assert_eq!(task[..2], ["trace".to_string(), "bresenham".to_string()]);
    // The panel shows the task's line.
    let input = h.state().panels.bresenham.input;
    let from = format!("{},{}", input.from[0], input.from[1]);
    let to = format!("{},{}", input.to[0], input.to[1]);
    assert!(
        task.contains(&from) && task.contains(&to),
        "{task:?} vs {from} {to}"
    );
    // The trace's working is hidden: the player reaches only the set-up before row 0.
    assert_eq!(h.state().panels.bresenham.shell.player.step, 0);
    let shown = h
        .state_mut()
        .panels
        .bresenham
        .shell
        .practice
        .visible_trace(Lang::En)
        .unwrap();
    assert!(shown.table.rows.is_empty());
    assert!(shown.steps.iter().all(|s| s.row.is_none()));

    // d of row 0 is 2Dy − Dx; type something else there, and the right x of row 1.
    let trace = cg_workbench::cli::trace::replay(&task).unwrap();
    let d = trace
        .table
        .columns
        .iter()
        .position(|c| c.key == "d")
        .unwrap();
    let x = trace
        .table
        .columns
        .iter()
        .position(|c| c.key == "x")
        .unwrap();
    let right_d = trace.table.rows[0].cells[d].format(4);
    let right_x = trace.table.rows[1].cells[x].format(4);
    let wrong_d = format!("{}", right_d.replace('−', "-").parse::<i64>().unwrap() + 1);
    {
        let p = &mut h.state_mut().panels.bresenham.shell.practice;
        p.answers[0][0][d].clone_from(&wrong_d);
        p.answers[0][1][x].clone_from(&right_x);
    }
    h.run_steps(2);
    h.get_by_role_and_label(egui::accesskit::Role::Button, "✔ Check")
        .click();
    h.run_steps(3);
    let explanation = format!("expected {right_d}, you wrote {wrong_d}");
    assert!(
        h.query_by_label_contains(&explanation).is_some(),
        "the first wrong cell is explained: {explanation}"
    );
    h.snapshot("practice_bresenham_en");

    // A hint fills the next empty cell; the solution fills all and reveals the working.
    h.get_by_role_and_label(egui::accesskit::Role::Button, "💡 Hint")
        .click();
    h.run_steps(2);
    assert_eq!(h.state().panels.bresenham.shell.practice.hints, 1);
    h.get_by_role_and_label(egui::accesskit::Role::Button, "Solution")
        .click();
    h.run_steps(3);
    let p = &h.state().panels.bresenham.shell.practice;
    assert!(p.solution_shown);
    assert_eq!(p.answers[0][0][d], right_d.replace('−', "-"));
    assert_eq!(p.progress.tried, 1);
    assert_eq!(p.progress.solved_clean, 0);
}

#[test]
fn scanline_practice_in_german_counts_a_clean_solve() {
    let mut h = harness(app(Lang::De, PanelId::Scanline));
    new_task(&mut h, Lang::De);
    let task = h.state().panels.scanline.shell.practice.argv.clone();
    assert_eq!(task[1], "scanline");
    let trace = cg_workbench::cli::trace::replay(&task).unwrap();
    let vertices: Vec<[i64; 2]> = serde_json::from_value(trace.input["vertices"].clone()).unwrap();
    assert_eq!(h.state().panels.scanline.vertices, vertices);
    // Type the whole solution as a student would (equal forms), then check.
    {
        let p = &mut h.state_mut().panels.scanline.shell.practice;
        let tables = cg_core::trainer::task_tables(cg_core::trainer::Topic::Scanline, &trace);
        for (t, table) in tables.iter().enumerate() {
            for (r, row) in table.rows.iter().enumerate() {
                for (c, v) in row.cells.iter().enumerate() {
                    p.answers[t][r][c] = cg_core::export::csv_value(v, 4).replace(", ", ",");
                }
            }
        }
    }
    h.get_by_role_and_label(egui::accesskit::Role::Button, "✔ Prüfen")
        .click();
    h.run_steps(3);
    assert!(h.query_by_label_contains("Jede Zelle stimmt").is_some());
    assert_eq!(
        h.state()
            .panels
            .scanline
            .shell
            .practice
            .progress
            .solved_clean,
        1
    );
    h.snapshot("practice_scanline_de");
}

#[test]
fn every_practice_panel_takes_its_tasks() {
    use cg_core::trainer::{Difficulty, Topic, task};
    use cg_workbench::panels::shell::SteppedPanel as _;
    let mut panels = cg_workbench::panels::Panels::default();
    for seed in 0..10 {
        for level in Difficulty::ALL {
            for topic in Topic::ALL {
                let t = task(topic, seed, level);
                let Ok(trace) = cg_workbench::cli::trace::replay(&t.argv) else {
                    panic!("{:?}", t.argv);
                };
                let taken = match topic {
                    Topic::Bresenham => panels.bresenham.load_task(&trace.input),
                    Topic::Scanline => panels.scanline.load_task(&trace.input),
                    Topic::ClipLine => panels.clip_line.load_task(&trace.input),
                    Topic::ClipPolygon => panels.clip_polygon.load_task(&trace.input),
                    Topic::ClipHomogeneous => panels.clip_homogeneous.load_task(&trace.input),
                    Topic::Wtv => panels.wtv.load_task(&trace.input),
                    Topic::Phong => panels.phong.load_task(&trace.input),
                    // A panel of several topics takes the task of the topic set (as the
                    // practice bar sets it before the panel loads the task).
                    Topic::Vector | Topic::Plane | Topic::Basis => {
                        panels.vectors.shell.practice.argv.clone_from(&t.argv);
                        panels.vectors.load_task(&trace.input)
                    }
                    Topic::Snell | Topic::Lens => {
                        panels.optics.shell.practice.argv.clone_from(&t.argv);
                        panels.optics.load_task(&trace.input)
                    }
                    Topic::Transform | Topic::SceneGraph => {
                        panels.transform.shell.practice.argv.clone_from(&t.argv);
                        panels.transform.load_task(&trace.input)
                    }
                    Topic::PointInPolygon | Topic::Slab | Topic::Intersect | Topic::RayTree => {
                        panels.raytrace.shell.practice.argv.clone_from(&t.argv);
                        let taken = panels.raytrace.load_task(&trace.input);
                        // The panel then runs exactly the task's trace.
                        let run = panels.raytrace.input(Lang::En).map(|task| {
                            <cg_workbench::panels::raytrace::RtAlgo as cg_workbench::panels::shell::Algorithm>::run(&task)
                                .map(|r| r.trace.table)
                                .ok()
                        });
                        assert_eq!(run, Ok(Some(trace.table.clone())), "{:?}", t.argv);
                        taken
                    }
                    Topic::Texture | Topic::CubeMap | Topic::Mipmap | Topic::Perspective => {
                        panels.textures.shell.practice.argv.clone_from(&t.argv);
                        let taken = panels.textures.load_task(&trace.input);
                        // The panel then runs exactly the task's trace.
                        let run = panels.textures.input(Lang::En).map(|task| {
                            <cg_workbench::panels::textures::TexAlgo as cg_workbench::panels::shell::Algorithm>::run(&task)
                                .map(|r| r.trace.table)
                                .ok()
                        });
                        assert_eq!(run, Ok(Some(trace.table.clone())), "{:?}", t.argv);
                        taken
                    }
                    Topic::Rle | Topic::Huffman => {
                        panels.storage.shell.practice.argv.clone_from(&t.argv);
                        panels.storage.load_task(&trace.input)
                    }
                    Topic::Blend | Topic::Primitives => {
                        panels.blending.shell.practice.argv.clone_from(&t.argv);
                        panels.blending.load_task(&trace.input)
                    }
                    // The colour and pipeline panels take their tasks in their own `ui`
                    // (tested below).
                    Topic::Color | Topic::Vertex => true,
                };
                assert!(taken, "{:?}", t.argv);
            }
        }
    }
    // The panel then runs exactly the task's trace.
    let t = task(Topic::ClipLine, 3, Difficulty::Exam);
    let trace = cg_workbench::cli::trace::replay(&t.argv).unwrap();
    assert!(panels.clip_line.load_task(&trace.input));
    // Its run is the task's trace, cell for cell.
    let run = cg_core::clip::clip_line(&panels.clip_line.input(Lang::En).unwrap()).unwrap();
    assert_eq!(run.trace.table, trace.table);
    // A scene-graph task: the panel walks the task's own graph and shows the stack asked for.
    let t = task(Topic::SceneGraph, 5, Difficulty::Tricky);
    let trace = cg_workbench::cli::trace::replay(&t.argv).unwrap();
    panels.transform.shell.practice.argv.clone_from(&t.argv);
    assert!(panels.transform.load_task(&trace.input));
    let cg_workbench::panels::transform::TransformTask::SceneGraph(input) =
        panels.transform.input(Lang::En).unwrap()
    else {
        panic!("not a scene-graph task");
    };
    let run = cg_core::foundations::scene_graph::run(&input).unwrap();
    assert_eq!(run.trace.table, trace.table);
    assert_eq!(run.trace.tables, trace.tables);
    // The tricky graph draws the wheel twice and asks for the stack at the deeper draw.
    assert_eq!(run.draws.len(), 3);
    assert!(
        trace.tables.iter().any(|t| t.id == "stack_at_5"),
        "{:?}",
        trace.tables.iter().map(|t| &t.id).collect::<Vec<_>>()
    );
}

#[test]
fn colour_practice_and_progress_survive_a_restart() {
    let mut h = harness(app(Lang::En, PanelId::Colour));
    new_task(&mut h, Lang::En);
    let argv = h.state().panels.colour.practice.argv.clone();
    assert_eq!(argv[1], "color");
    let trace = cg_workbench::cli::trace::replay(&argv).unwrap();
    // The panel converts the task's colour.
    let input: cg_core::colour::ColourInput = serde_json::from_value(trace.input.clone()).unwrap();
    assert_eq!(h.state().panels.colour.input, input);
    // A typed answer survives a restart, and so does the progress.
    h.state_mut().panels.colour.practice.answers[0][1][4] = "0.5".into();
    let text = h.state().state_text();
    let restored = WorkbenchApp::from_state_text(Some(&text));
    let p = &restored.panels.colour.practice;
    assert!(p.on);
    assert_eq!(p.argv, argv);
    assert_eq!(p.answers[0][1][4], "0.5");
    assert_eq!(p.progress.tried, 1);
    assert_eq!(p.progress.last_seed, Some(0));
    assert_eq!(p.seed, 1, "the next task is the next seed");
}

#[test]
fn pipeline_practice_sets_the_vertex_task_and_hides_the_working() {
    let mut h = harness(app(Lang::En, PanelId::Pipeline));
    new_task(&mut h, Lang::En);
    h.run_steps(1);
    let argv = h.state().panels.pipeline.practice.argv.clone();
    assert_eq!(argv[..2], ["trace".to_string(), "vertex".to_string()]);
    let trace = cg_workbench::cli::trace::replay(&argv).unwrap();
    // The panel's camera is the task's.
    let camera: cg_core::render::Camera =
        serde_json::from_value(trace.input["camera"].clone()).unwrap();
    let input = &h.state().panels.pipeline.input;
    let eye = input.orbit.eye();
    assert!(
        (eye - camera.eye).length() < 1e-9,
        "{eye:?} vs {:?}",
        camera.eye
    );
    assert_eq!(
        input.near.to_bits(),
        camera.near.to_bits(),
        "copied, not computed"
    );
    assert_eq!(input.far.to_bits(), camera.far.to_bits());
    // The matrices are the working: hidden until the solution is shown.
    let hidden = "part of the working";
    assert!(h.query_by_label_contains(hidden).is_some());
    // Type a wrong x in the view-coordinates row (row 2) and check.
    let x = trace
        .table
        .columns
        .iter()
        .position(|c| c.key == "x")
        .unwrap();
    let right = trace.table.rows[2].cells[x].format(3);
    let wrong = format!("{right}1");
    h.state_mut().panels.pipeline.practice.answers[0][2][x].clone_from(&wrong);
    h.run_steps(2);
    h.get_by_role_and_label(egui::accesskit::Role::Button, "✔ Check")
        .click();
    h.run_steps(3);
    assert!(
        h.query_by_label_contains(&format!("you wrote {wrong}"))
            .is_some(),
        "the wrong cell is explained"
    );
    h.snapshot("practice_pipeline_en");
    h.get_by_role_and_label(egui::accesskit::Role::Button, "Solution")
        .click();
    h.run_steps(3);
    assert!(h.query_by_label_contains(hidden).is_none());
    assert!(h.query_all_by_label_contains("T_V").next().is_some());
}

#[test]
fn a_saved_task_of_the_wrong_shape_or_panel_is_refused_or_mended() {
    let mut h = harness(app(Lang::En, PanelId::Bresenham));
    new_task(&mut h, Lang::En);
    // A saved state with the cells cut short: the grid is mended, a hint fills a cell.
    h.state_mut().panels.bresenham.shell.practice.answers = vec![vec![vec![]]];
    let text = h.state().state_text();
    let mut h = harness(WorkbenchApp::from_state_text(Some(&text)));
    h.get_by_role_and_label(egui::accesskit::Role::Button, "💡 Hint")
        .click();
    h.run_steps(2);
    let p = &h.state().panels.bresenham.shell.practice;
    assert_eq!(p.hints, 1);
    let rows = cg_workbench::cli::trace::replay(&p.argv)
        .unwrap()
        .table
        .rows
        .len();
    assert_eq!(p.answers[0].len(), rows);
    // A task of another panel in the saved state is refused with a reason, not shown.
    let mut state: serde_json::Value = serde_json::from_str(&text).unwrap();
    let argv = cg_core::trainer::task(
        cg_core::trainer::Topic::Wtv,
        1,
        cg_core::trainer::Difficulty::Exam,
    )
    .argv;
    state["panels"]["bresenham"]["practice"]["argv"] = serde_json::json!(argv);
    let h = harness(WorkbenchApp::from_state_text(Some(&state.to_string())));
    assert!(h.state().panels.bresenham.shell.practice.argv.is_empty());
    assert!(
        h.query_by_label_contains("belongs to another panel")
            .is_some()
    );
}

#[test]
fn a_task_is_set_and_checked_with_the_panels_course_rule() {
    let mut a = app(Lang::En, PanelId::ClipPolygon);
    a.panels.clip_polygon.on_edge = cg_core::clip::EdgeVertex::Twice;
    let mut h = harness(a);
    new_task(&mut h, Lang::En);
    let p = &h.state().panels.clip_polygon.shell.practice;
    let n = p.argv.len();
    assert_eq!(
        p.argv[n - 2..],
        ["--on-edge".to_string(), "twice".to_string()]
    );
    // The panel keeps the rule for the task, and the question names it.
    assert_eq!(
        h.state().panels.clip_polygon.on_edge,
        cg_core::clip::EdgeVertex::Twice
    );
    assert!(
        h.query_by_label_contains("Rule: a vertex on a clip edge is written twice")
            .is_some()
    );
}

#[test]
fn tab_and_enter_move_to_the_next_cell() {
    let mut h = harness(app(Lang::En, PanelId::Pipeline));
    new_task(&mut h, Lang::En);
    // The first asked cells: row 2 (WC), columns x, y, z (row 1, MC, is given). Text goes to
    // the focused widget, wherever Tab and Enter moved the focus.
    h.get_by_label("x, row 2").click();
    h.run_steps(2);
    let typed = |h: &mut egui_kittest::Harness<'_, WorkbenchApp>, s: &str| {
        h.event(egui::Event::Text(s.into()));
        h.run_steps(1);
    };
    typed(&mut h, "-4");
    h.key_press(egui::Key::Tab);
    h.run_steps(2);
    typed(&mut h, "-2");
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
    typed(&mut h, "1");
    let p = &h.state().panels.pipeline.practice;
    assert_eq!(p.answers[0][1][1..4], ["-4", "-2", "1"]);
}

#[test]
fn scene_graph_practice_asks_for_the_stack_of_its_own_graph() {
    use cg_core::trainer::Topic;
    let mut results = egui_kittest::SnapshotResults::new();
    for (lang, tag, graph) in [
        (Lang::En, "en", "Scene graph"),
        (Lang::De, "de", "Szenengraph"),
    ] {
        let mut h = harness(app(lang, PanelId::Transform));
        h.get_by_role_and_label(egui::accesskit::Role::RadioButton, graph)
            .click();
        h.run_steps(2);
        new_task(&mut h, lang);
        let panel = &h.state().panels.transform;
        assert_eq!(
            panel.mode,
            cg_workbench::panels::transform::TransformMode::SceneGraph
        );
        assert_eq!(panel.shell.practice.task_topic(), Some(Topic::SceneGraph));
        // The panel walks the task's graph, not a built-in scene, and names the operation.
        let graph = panel.graph.as_ref().expect("the task's graph");
        assert!(graph.nodes.iter().any(|n| n.name == "joint"));
        let at = panel.at.expect("the operation asked for");
        let replayed = cg_workbench::cli::trace::replay(&panel.shell.practice.argv).unwrap();
        assert_eq!(replayed.input["at"], at);
        let operation = match lang {
            Lang::En => format!("stack after operation {at}"),
            Lang::De => format!("Stack nach Operation {at}"),
        };
        assert!(h.query_by_label(&operation).is_some(), "{operation}");
        results.add(h.try_snapshot(format!("practice_scene_graph_{tag}")));
    }
}
