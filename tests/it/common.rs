//! What every UI test shares: the workbench in a 1500 × 940 window, rendered with wgpu on the
//! CPU, after three frames; an app opened on a panel, a radio clicked, a field typed into. And
//! what every command-line test shares: the binary run, a trace's result, a refusal.

use cg_core::Lang;
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

/// A harness showing `app` in a 1500 × 940 window, three frames in.
pub fn harness(app: WorkbenchApp) -> Harness<'static, WorkbenchApp> {
    let mut h = Harness::builder()
        .with_size([1500.0, 940.0])
        .wgpu()
        .build_ui_state(|ui, app: &mut WorkbenchApp| app.frame_ui(ui), app);
    h.run_steps(3);
    h
}

/// The workbench in `lang`, showing `panel`.
pub fn app(lang: Lang, panel: PanelId) -> WorkbenchApp {
    let mut app = WorkbenchApp::default();
    app.settings.lang = lang;
    app.settings.panel = panel;
    app
}

/// Goes to the last step of the player (the End key).
pub fn last_step(h: &mut Harness<'static, WorkbenchApp>) {
    h.key_press(egui::Key::End);
    h.run_steps(3);
}

/// A primary click at `pos` on a canvas (hover, press, release), then three frames.
pub fn click_at(h: &mut Harness<'static, WorkbenchApp>, pos: egui::Pos2) {
    h.hover_at(pos);
    h.run_steps(1);
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(1);
    }
    h.run_steps(3);
}

/// Clicks the radio button labelled `label`.
pub fn click_radio(h: &mut Harness<'static, WorkbenchApp>, label: &str) {
    h.get_by_role_and_label(egui::accesskit::Role::RadioButton, label)
        .click();
    h.run_steps(3);
}

/// Replaces the text of the field named `name` by `text` and presses Enter.
pub fn type_into(h: &mut Harness<'static, WorkbenchApp>, name: &str, text: &str) {
    let field = h.get_by_label(name);
    field.focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    field.type_text(text);
    h.run_steps(2);
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
}

/// Runs the binary with `args` (no input on stdin): exit status, stdout, stderr.
pub fn run_cli(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cg-workbench"))
        .args(args)
        .stdin(std::process::Stdio::null())
        .output()
        .expect("the binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// [`run_cli`] of `trace` with `args`.
pub fn trace_cli(args: &[&str]) -> (i32, String, String) {
    let mut a = vec!["trace"];
    a.extend(args);
    run_cli(&a)
}

/// The `result` of `trace` with `args` as JSON (the run must succeed).
pub fn trace_result(args: &[&str]) -> serde_json::Value {
    let mut a = args.to_vec();
    a.extend(["--format", "json"]);
    let (code, out, err) = trace_cli(&a);
    assert_eq!(code, 0, "{args:?}: {err}");
    let json: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    json["result"].clone()
}

/// `trace` with `args` is refused: exit 2, nothing on stdout, one line on stderr containing
/// `needle` (in the language of `args`).
pub fn trace_refused(args: &[&str], needle: &str) {
    let (code, out, err) = trace_cli(args);
    assert_eq!(code, 2, "{args:?}: {out}{err}");
    assert!(out.is_empty(), "{args:?}: {out}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: {err}");
}
