//! The workbench window: navigation by chapter, the panel, the lesson pane, menus, export and
//! persistence.

use crate::commands::{self, Command};
use crate::panels::{Env, Panel, PanelId, Panels};
use cg_core::{Format, Lang};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// The app's name, which also names eframe's storage folder.
pub const APP_ID: &str = "cg-workbench";

/// The narrowest the panel beside the lesson pane gets (points).
pub const MIN_PANEL_WIDTH: f32 = 600.0;

/// The narrowest lesson pane (points).
const LESSON_MIN_WIDTH: f32 = 260.0;

/// The storage key of the saved state.
pub const STATE_KEY: &str = "cg-workbench-state";

/// What the user chose, saved across restarts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// UI language.
    pub lang: Lang,
    /// Dark theme.
    pub dark: bool,
    /// The panel shown.
    pub panel: PanelId,
    /// Show the lesson pane.
    pub show_lesson: bool,
    /// Decimal places of shown decimals.
    pub decimals: usize,
    /// Folder for exports.
    pub export_dir: String,
}

impl Default for Settings {
    fn default() -> Self {
        let home = crate::platform::home_dir();
        Self {
            lang: Lang::De,
            dark: false,
            panel: PanelId::Bresenham,
            show_lesson: true,
            decimals: 4,
            export_dir: format!("{home}/cg-workbench"),
        }
    }
}

/// Everything persisted: `{ settings, panels }`.
#[derive(Default, Serialize, Deserialize)]
#[serde(default)]
pub struct Saved {
    /// Settings.
    pub settings: Settings,
    /// Every panel's inputs.
    pub panels: Panels,
}

impl Saved {
    /// Bounds every number and list to what the panels support; returns the names of what was
    /// changed.
    fn sanitize(&mut self) -> Vec<String> {
        let mut changed: Vec<String> = self
            .settings
            .sanitize()
            .into_iter()
            .map(|f| format!("settings.{f}"))
            .collect();
        changed.extend(self.panels.sanitize());
        changed
    }
}

impl Settings {
    /// The most decimal places the window shows (the command line's `--decimals` range).
    pub const MAX_DECIMALS: usize = 12;
    /// The longest export folder kept.
    pub const MAX_PATH: usize = 4096;

    /// Bounds the settings; returns the names of the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = Vec::new();
        if self.decimals > Self::MAX_DECIMALS {
            self.decimals = Self::MAX_DECIMALS;
            changed.push("decimals");
        }
        if self.export_dir.len() > Self::MAX_PATH || self.export_dir.contains('\0') {
            self.export_dir = Settings::default().export_dir;
            changed.push("export_dir");
        }
        changed
    }
}

/// A message shown for a while in the corner.
struct Notice {
    text: String,
    error: bool,
    until: f64,
}

/// The export dialog's state.
struct ExportDialog {
    open: bool,
    format: Format,
    path: String,
    path_for: Option<(PanelId, Format)>,
}

/// The app.
pub struct WorkbenchApp {
    /// Settings.
    pub settings: Settings,
    /// Every panel.
    pub panels: Panels,
    /// The lesson tab chosen for a panel with several lessons.
    lesson_tab: Option<(PanelId, &'static str)>,
    notices: Vec<Notice>,
    pending_notice: Vec<(String, bool)>,
    export: ExportDialog,
    show_shortcuts: bool,
    lesson_cache: egui_commonmark::CommonMarkCache,
    applied_theme: Option<bool>,
    fonts_installed: bool,
    /// The lesson shown as a window (when the window is too narrow for the pane).
    lesson_window: bool,
    /// Frames run in the window (counted to two: the first-frame report).
    frames_run: u8,
}

impl Default for WorkbenchApp {
    fn default() -> Self {
        Self::from_saved(Saved::default())
    }
}

impl WorkbenchApp {
    fn from_saved(saved: Saved) -> Self {
        Self {
            settings: saved.settings,
            panels: saved.panels,
            lesson_tab: None,
            notices: Vec::new(),
            pending_notice: Vec::new(),
            export: ExportDialog {
                open: false,
                format: Format::Md,
                path: String::new(),
                path_for: None,
            },
            show_shortcuts: false,
            lesson_cache: egui_commonmark::CommonMarkCache::default(),
            applied_theme: None,
            frames_run: 0,
            fonts_installed: false,
            lesson_window: false,
        }
    }

    /// Restores the saved state from its JSON text. The text is untrusted: a field that does
    /// not read gets its default, every list and number is bounded to what its panel supports
    /// (see each panel's `sanitize`), and a notice names what was reset, so nothing crashes,
    /// nothing hangs and the user knows why an input changed.
    pub fn from_state_text(text: Option<&str>) -> Self {
        let Some(text) = text else {
            return Self::default();
        };
        let lang_hint = Settings::default().lang;
        let Ok(serde_json::Value::Object(root)) = serde_json::from_str::<serde_json::Value>(text)
        else {
            let mut app = Self::default();
            app.pending_notice
                .push((unreadable_notice(lang_hint, None), true));
            return app;
        };
        let mut reset = Vec::new();
        // The panels' object; a state saved before `panels` existed has them at the top.
        let panels = match root.get("panels") {
            Some(serde_json::Value::Object(p)) => p.clone(),
            Some(_) => {
                reset.push("panels".to_string());
                serde_json::Map::new()
            }
            None => root.clone(),
        };
        let mut saved = Saved {
            settings: lenient(root.get("settings").cloned(), "settings", &mut reset),
            panels: Panels::from_saved(&panels, &mut reset),
        };
        reset.extend(saved.sanitize());
        let lang = saved.settings.lang;
        let mut app = Self::from_saved(saved);
        if !reset.is_empty() {
            app.pending_notice
                .push((unreadable_notice(lang, Some(&reset)), true));
        }
        app
    }

    /// The notice for a saved state file that eframe could not read at all (its storage then
    /// hands over nothing): the file exists and is not empty, but holds no state.
    pub fn note_unreadable_file(&mut self, path: &std::path::Path) {
        let lang = self.settings.lang;
        self.pending_notice.push((
            format!(
                "{} ({})",
                unreadable_notice(lang, None),
                escape_line(&path.display().to_string())
            ),
            true,
        ));
    }

    /// The state as JSON text.
    pub fn state_text(&self) -> String {
        #[derive(Serialize)]
        struct SavedRef<'a> {
            settings: &'a Settings,
            panels: &'a Panels,
        }
        serde_json::to_string(&SavedRef {
            settings: &self.settings,
            panels: &self.panels,
        })
        .unwrap_or_default()
    }

    /// The window-to-viewport trace as JSON (for tests).
    pub fn wtv_trace_json(&self) -> serde_json::Value {
        self.panels
            .wtv
            .trace()
            .map(|t| serde_json::to_value(t).unwrap_or_default())
            .unwrap_or_default()
    }

    /// How many notices wait for the next frame (for tests of the loader).
    pub fn pending_notice_count(&self) -> usize {
        self.pending_notice.len()
    }

    /// The shown panel's canvas as last drawn, PNG-encoded (for export and tests).
    pub fn shown_canvas_png(&self) -> Option<&[u8]> {
        self.panel().canvas_png()
    }

    fn panel_mut(&mut self) -> &mut dyn Panel {
        self.panels.get_mut(self.settings.panel)
    }

    fn panel(&self) -> &dyn Panel {
        self.panels.get(self.settings.panel)
    }

    fn notify(&mut self, ctx: &egui::Context, text: String, error: bool) {
        let now = ctx.input(|i| i.time);
        self.notices.push(Notice {
            text,
            error,
            until: now + if error { 12.0 } else { 6.0 },
        });
    }

    fn run_command(&mut self, ctx: &egui::Context, command: Command) {
        let lang = self.settings.lang;
        match command {
            Command::ToggleLanguage => {
                self.settings.lang = match lang {
                    Lang::En => Lang::De,
                    Lang::De => Lang::En,
                };
            }
            Command::ToggleTheme => self.settings.dark = !self.settings.dark,
            Command::ToggleLesson => self.settings.show_lesson = !self.settings.show_lesson,
            Command::Export => self.export.open = true,
            Command::CopyMarkdown => {
                if let Some(t) = self.panel().trace() {
                    let md = cg_core::export::render(t, Format::Md, lang, self.settings.decimals);
                    ctx.copy_text(md);
                    self.notify(
                        ctx,
                        lang.pick("Trace copied as Markdown.", "Tabelle als Markdown kopiert.")
                            .into(),
                        false,
                    );
                }
            }
            _ => {
                let len = self.panel().trace().map_or(0, |t| t.steps.len());
                self.panel_mut().player().apply(command, len);
            }
        }
    }

    fn menu_ui(&mut self, ui: &mut egui::Ui) {
        let lang = self.settings.lang;
        let mut run = None;
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button(lang.pick("File", "Datei"), |ui| {
                run = run.or(commands::menu_buttons(ui, &commands::FILE_MENU, lang));
            });
            ui.menu_button(lang.pick("Step", "Schritt"), |ui| {
                run = run.or(commands::menu_buttons(ui, &commands::STEP_MENU, lang));
            });
            ui.menu_button(lang.pick("View", "Ansicht"), |ui| {
                run = run.or(commands::menu_buttons(ui, &commands::VIEW_MENU, lang));
                ui.separator();
                ui.horizontal(|ui| {
                    let l = ui.label(lang.pick("Decimals", "Nachkommastellen"));
                    ui.add(egui::DragValue::new(&mut self.settings.decimals).range(0..=10))
                        .labelled_by(l.id);
                });
            });
            ui.menu_button(lang.pick("Help", "Hilfe"), |ui| {
                if ui
                    .button(lang.pick("Keyboard shortcuts", "Tastenkürzel"))
                    .clicked()
                {
                    self.show_shortcuts = true;
                    ui.close();
                }
            });
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                let theme_icon = if self.settings.dark { "☀" } else { "🌙" };
                if ui
                    .button(theme_icon)
                    .on_hover_text(Command::ToggleTheme.label(lang))
                    .clicked()
                {
                    run = Some(Command::ToggleTheme);
                }
                ui.selectable_value(&mut self.settings.lang, Lang::En, "EN")
                    .on_hover_text("English");
                ui.selectable_value(&mut self.settings.lang, Lang::De, "DE")
                    .on_hover_text("Deutsch");
                ui.add_space(8.0);
                let lesson = if self.settings.show_lesson {
                    lang.pick("Hide lesson", "Lektion ausblenden")
                } else {
                    lang.pick("Show lesson", "Lektion zeigen")
                };
                if ui.button(format!("📖 {lesson}")).clicked() {
                    run = Some(Command::ToggleLesson);
                }
                if ui
                    .button(format!("💾 {}", lang.pick("Export", "Export")))
                    .clicked()
                {
                    run = Some(Command::Export);
                }
            });
        });
        if let Some(c) = run {
            self.run_command(ui.ctx(), c);
        }
    }

    fn nav_ui(&mut self, ui: &mut egui::Ui) {
        let lang = self.settings.lang;
        ui.add_space(8.0);
        ui.heading("cg-workbench");
        ui.label(egui::RichText::new(lang.pick("Computer Graphics I", "Computergrafik I")).weak());
        ui.separator();
        // The chapters scroll when the window is too low for all of them (at 1000 × 650 the
        // last chapter lay below the window's edge, out of reach).
        egui::ScrollArea::vertical()
            .id_salt("nav-scroll")
            .show(ui, |ui| self.chapters_ui(ui));
    }

    /// The chapters and their panels, the one shown selected.
    fn chapters_ui(&mut self, ui: &mut egui::Ui) {
        let lang = self.settings.lang;
        let mut chapter = None;
        for id in PanelId::ALL {
            let (n, en, de) = id.chapter();
            if chapter != Some(n) {
                chapter = Some(n);
                ui.add_space(6.0);
                ui.label(egui::RichText::new(format!("{n}  {}", lang.pick(en, de))).strong());
            }
            let selected = self.settings.panel == id;
            if ui
                .selectable_label(selected, format!("{}  {}", id.section(), id.title(lang)))
                .clicked()
            {
                self.settings.panel = id;
            }
        }
    }

    fn lesson_ui(&mut self, ui: &mut egui::Ui) {
        let lang = self.settings.lang;
        let panel = self.settings.panel;
        // Practising adds the lesson on how tasks are checked, and opens it.
        let practising = self.panels.get(panel).practising();
        let mut tabs: Vec<&'static str> = panel.lessons().to_vec();
        if practising {
            if tabs.is_empty() {
                tabs.push(panel.lesson());
            }
            tabs.push("practice");
        }
        let mut name = match self.lesson_tab {
            Some((p, n)) if p == panel && tabs.contains(&n) => n,
            _ if practising => "practice",
            _ => panel.lesson(),
        };
        if !tabs.is_empty() {
            ui.add_space(4.0);
            ui.horizontal_wrapped(|ui| {
                for &n in &tabs {
                    let title = crate::lessons::lesson(n, lang)
                        .and_then(|md| md.lines().next())
                        .map_or(n, |l| l.trim_start_matches("# "));
                    if ui.selectable_label(name == n, title).clicked() {
                        name = n;
                        self.lesson_tab = Some((panel, n));
                    }
                }
            });
            ui.separator();
        }
        crate::lessons::style_pane(ui);
        egui::ScrollArea::vertical()
            .id_salt(("lesson-scroll", name))
            .show(ui, |ui| {
                ui.add_space(6.0);
                match crate::lessons::shown(name, lang) {
                    Some(md) => {
                        crate::lessons::view(ui, &mut self.lesson_cache, md);
                    }
                    None => {
                        ui.label(lang.pick(
                            "No lesson for this panel.",
                            "Zu diesem Panel gibt es keine Lektion.",
                        ));
                    }
                }
            });
    }

    fn export_ui(&mut self, ctx: &egui::Context) {
        if !self.export.open {
            return;
        }
        let lang = self.settings.lang;
        let panel = self.settings.panel;
        let algorithm = self
            .panel()
            .trace()
            .map_or_else(|| "trace".to_string(), |t| t.algorithm.clone());
        if self.export.path_for != Some((panel, self.export.format)) {
            self.export.path = format!(
                "{}/{algorithm}.{}",
                self.settings.export_dir,
                self.export.format.extension()
            );
            self.export.path_for = Some((panel, self.export.format));
        }
        let mut open = self.export.open;
        let mut result: Option<(String, bool)> = None;
        // Below the Export button at the top right, not over the navigation.
        let screen = ctx.content_rect();
        egui::Window::new(lang.pick("Export", "Exportieren"))
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .pivot(egui::Align2::RIGHT_TOP)
            .default_pos(egui::pos2(screen.right() - 120.0, screen.top() + 34.0))
            .show(ctx, |ui| {
                ui.label(lang.pick("Trace format", "Format der Tabelle"));
                ui.horizontal(|ui| {
                    for f in Format::ALL {
                        ui.radio_value(&mut self.export.format, f, f.name());
                    }
                });
                ui.horizontal(|ui| {
                    let l = ui.label(lang.pick("File", "Datei"));
                    // Wide enough for the whole path.
                    let chars = self.export.path.chars().count() as f32;
                    let width = (chars * 7.5 + 16.0).clamp(360.0, 760.0);
                    ui.add(egui::TextEdit::singleline(&mut self.export.path).desired_width(width))
                        .labelled_by(l.id);
                });
                ui.horizontal(|ui| {
                    if ui
                        .button(lang.pick("Save trace", "Tabelle speichern"))
                        .clicked()
                    {
                        result = Some(self.save_trace());
                    }
                    if ui
                        .button(lang.pick("Save canvas as PNG", "Zeichnung als PNG speichern"))
                        .clicked()
                    {
                        result = Some(self.save_png());
                    }
                });
            });
        self.export.open = open;
        if let Some((text, error)) = result {
            self.notify(ctx, text, error);
        }
    }

    fn save_trace(&mut self) -> (String, bool) {
        let lang = self.settings.lang;
        let Some(trace) = self.panel().trace() else {
            return (
                lang.pick(
                    "There is no trace to export: the input is invalid.",
                    "Es gibt keine Tabelle: die Eingabe ist ungültig.",
                )
                .into(),
                true,
            );
        };
        let text = cg_core::export::render(trace, self.export.format, lang, self.settings.decimals);
        write_file(&self.export.path, text.as_bytes(), lang)
    }

    fn save_png(&mut self) -> (String, bool) {
        let lang = self.settings.lang;
        let path = match self.export.path.rsplit_once('.') {
            Some((stem, _)) => format!("{stem}.png"),
            None => format!("{}.png", self.export.path),
        };
        let Some(png) = self.panel().canvas_png().map(<[u8]>::to_vec) else {
            return (
                lang.pick(
                    "The canvas has not been drawn yet.",
                    "Die Zeichnung ist noch leer.",
                )
                .into(),
                true,
            );
        };
        write_file(&path, &png, lang)
    }

    fn shortcuts_ui(&mut self, ctx: &egui::Context) {
        let lang = self.settings.lang;
        let mut open = self.show_shortcuts;
        // Beside the navigation, under the Help menu, not over it.
        let screen = ctx.content_rect();
        egui::Window::new(lang.pick("Keyboard shortcuts", "Tastenkürzel"))
            .open(&mut open)
            .default_pos(egui::pos2(screen.left() + 220.0, screen.top() + 34.0))
            .show(ctx, |ui| {
                egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
                    for c in Command::ALL {
                        if let Some(sc) = c.shortcut() {
                            let keys = crate::commands::shortcut_text(ctx, &sc, lang);
                            ui.label(egui::RichText::new(keys).monospace());
                            ui.label(c.label(lang));
                            ui.end_row();
                        }
                    }
                });
            });
        self.show_shortcuts = open;
    }

    fn notices_ui(&mut self, ctx: &egui::Context) {
        let now = ctx.input(|i| i.time);
        for (text, error) in std::mem::take(&mut self.pending_notice) {
            self.notify(ctx, text, error);
        }
        self.notices.retain(|n| n.until > now);
        if self.notices.is_empty() {
            return;
        }
        ctx.request_repaint_after(std::time::Duration::from_millis(250));
        let mut dismiss = None;
        egui::Area::new(egui::Id::unique("notices"))
            .anchor(egui::Align2::RIGHT_BOTTOM, egui::vec2(-16.0, -16.0))
            .show(ctx, |ui| {
                for (i, n) in self.notices.iter().enumerate() {
                    let fill = if n.error {
                        ui.visuals().error_fg_color
                    } else {
                        ui.visuals().selection.bg_fill
                    };
                    egui::Frame::popup(ui.style())
                        .stroke(egui::Stroke::new(1.5, fill))
                        .show(ui, |ui| {
                            ui.set_max_width(420.0);
                            if ui
                                .add(egui::Label::new(&n.text).sense(egui::Sense::click()))
                                .clicked()
                            {
                                dismiss = Some(i);
                            }
                        });
                }
            });
        if let Some(i) = dismiss {
            self.notices.remove(i);
        }
    }

    /// One frame of the whole window.
    pub fn frame_ui(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        if !self.fonts_installed {
            crate::fonts::install(&ctx);
            // Small text (captions under matrices, the RGB toggles, hints) one step below the
            // body size of 12.5, not egui's 9: readable in both themes.
            ctx.all_styles_mut(|style| {
                if let Some(small) = style.text_styles.get_mut(&egui::TextStyle::Small) {
                    small.size = 11.0;
                }
            });
            self.fonts_installed = true;
        }
        if self.applied_theme != Some(self.settings.dark) {
            ctx.set_theme(if self.settings.dark {
                egui::Theme::Dark
            } else {
                egui::Theme::Light
            });
            self.applied_theme = Some(self.settings.dark);
        }
        for c in commands::pressed(&ctx) {
            self.run_command(&ctx, c);
        }
        egui::Panel::top("menu").show(ui, |ui| self.menu_ui(ui));
        egui::Panel::left("nav")
            .resizable(false)
            .exact_size(200.0)
            .show(ui, |ui| self.nav_ui(ui));
        // The lesson pane takes what the panel can spare: the panel keeps MIN_PANEL_WIDTH (room
        // for its canvas and the trace views below it); with less room the pane stays closed.
        let spare = ui.available_rect_before_wrap().width() - MIN_PANEL_WIDTH;
        // With less room the pane folds into a strip at the right edge whose button opens the
        // lesson as a window above the panel.
        if self.settings.show_lesson && spare >= LESSON_MIN_WIDTH {
            self.lesson_window = false;
            egui::Panel::right("lesson")
                .resizable(true)
                .default_size(380.0_f32.min(spare))
                .size_range(LESSON_MIN_WIDTH..=spare)
                .show(ui, |ui| self.lesson_ui(ui));
        } else if self.settings.show_lesson {
            let lang = self.settings.lang;
            egui::Panel::right("lesson-strip")
                .resizable(false)
                .exact_size(34.0)
                .show(ui, |ui| {
                    ui.add_space(6.0);
                    let label = lang.pick("Lesson", "Lektion");
                    let tip = if self.lesson_window {
                        lang.pick("close the lesson window", "Lektionsfenster schließen")
                    } else {
                        lang.pick(
                            "open the lesson (the window is too narrow for it beside the panel)",
                            "Lektion öffnen (das Fenster ist zu schmal für sie neben dem Panel)",
                        )
                    };
                    if ui
                        .add(egui::Button::selectable(self.lesson_window, "📖"))
                        .on_hover_text(format!("{label}: {tip}"))
                        .clicked()
                    {
                        self.lesson_window = !self.lesson_window;
                    }
                });
            if self.lesson_window {
                let mut open = true;
                let height = ctx.content_rect().height() - 80.0;
                egui::Window::new(lang.pick("Lesson", "Lektion"))
                    .id(egui::Id::unique("lesson-window"))
                    .open(&mut open)
                    .anchor(egui::Align2::RIGHT_TOP, egui::vec2(-44.0, 40.0))
                    .default_width(LESSON_MIN_WIDTH + 80.0)
                    .max_height(height.max(200.0))
                    .resizable(true)
                    .show(&ctx, |ui| self.lesson_ui(ui));
                self.lesson_window &= open;
            }
        }
        let env = Env {
            lang: self.settings.lang,
            decimals: self.settings.decimals,
        };
        egui::CentralPanel::default().show(ui, |ui| self.panel_mut().ui(ui, env));
        self.export_ui(&ctx);
        self.shortcuts_ui(&ctx);
        self.notices_ui(&ctx);
    }
}

/// The most fields a notice names before it says "and N more".
const NOTICE_FIELDS: usize = 6;

/// The notice for a saved state that was unreadable as a whole (`fields` is `None`) or in the
/// named fields.
fn unreadable_notice(lang: Lang, fields: Option<&[String]>) -> String {
    match fields {
        None => lang
            .pick(
                "The saved state could not be read; the defaults are restored",
                "Der gespeicherte Zustand war nicht lesbar; die Standardwerte wurden wiederhergestellt",
            )
            .to_string(),
        Some(fields) => {
            let mut list = fields
                .iter()
                .take(NOTICE_FIELDS)
                .map(|f| escape_line(f))
                .collect::<Vec<_>>()
                .join(", ");
            if fields.len() > NOTICE_FIELDS {
                let more = fields.len() - NOTICE_FIELDS;
                let _ = match lang {
                    Lang::En => write!(list, " and {more} more"),
                    Lang::De => write!(list, " und {more} weitere"),
                };
            }
            format!(
                "{}: {list}",
                lang.pick(
                    "Parts of the saved state were unreadable or out of range and were reset",
                    "Teile des gespeicherten Zustands waren nicht lesbar oder außerhalb des Bereichs und wurden zurückgesetzt",
                )
            )
        }
    }
}

/// `text` on one line, at most 80 characters: control characters escaped, the rest cut with an
/// ellipsis (a crafted field name must not flood the notice).
fn escape_line(text: &str) -> String {
    let escaped: String = text.chars().flat_map(char::escape_default).collect();
    if escaped.chars().count() > 80 {
        let mut cut: String = escaped.chars().take(79).collect();
        cut.push('…');
        cut
    } else {
        escaped
    }
}

/// `value` read as a `T`, field by field: the whole value when it reads, else the default with
/// every field of `value` that reads on its own; the names of the fields that did not read go to
/// `reset` as `name.field` (or `name` when `value` is no object at all).
pub(crate) fn lenient<T>(value: Option<serde_json::Value>, name: &str, reset: &mut Vec<String>) -> T
where
    T: Default + Serialize + serde::de::DeserializeOwned,
{
    let Some(value) = value else {
        return T::default();
    };
    if let Ok(t) = serde_json::from_value::<T>(value.clone()) {
        return t;
    }
    let serde_json::Value::Object(saved) = value else {
        reset.push(name.to_string());
        return T::default();
    };
    let Ok(serde_json::Value::Object(mut merged)) = serde_json::to_value(T::default()) else {
        reset.push(name.to_string());
        return T::default();
    };
    for (key, v) in saved {
        if !merged.contains_key(&key) {
            continue; // unknown fields are ignored, as serde does
        }
        let before = merged.insert(key.clone(), v);
        if serde_json::from_value::<T>(serde_json::Value::Object(merged.clone())).is_err() {
            if let Some(b) = before {
                merged.insert(key.clone(), b);
            }
            reset.push(format!("{name}.{key}"));
        }
    }
    serde_json::from_value(serde_json::Value::Object(merged)).unwrap_or_else(|_| {
        reset.push(name.to_string());
        T::default()
    })
}

fn write_file(path: &str, bytes: &[u8], lang: Lang) -> (String, bool) {
    use crate::platform::SaveError;
    match crate::platform::save_file(path, bytes) {
        Ok(()) => (
            format!("{} {path}", lang.pick("Saved", "Gespeichert:")),
            false,
        ),
        Err(SaveError::Folder(dir, e)) => (
            format!(
                "{} {}: {e}",
                lang.pick("Cannot create", "Kann nicht anlegen:"),
                dir.display()
            ),
            true,
        ),
        Err(SaveError::Write(e)) => (
            format!(
                "{} {path}: {e}",
                lang.pick("Cannot write", "Kann nicht schreiben:")
            ),
            true,
        ),
        Err(SaveError::Browser(e)) => (
            format!(
                "{} {}: {e}",
                lang.pick(
                    "The browser refused the download of",
                    "Der Browser hat den Download abgelehnt:"
                ),
                crate::platform::file_name(path)
            ),
            true,
        ),
    }
}

impl eframe::App for WorkbenchApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.first_frames(ui.ctx());
        self.frame_ui(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(STATE_KEY, self.state_text());
    }

    /// In the browser the state is saved every 2 s of use (eframe's default is 30 s) and when
    /// the page is hidden or left (`web::start`): a closed tab loses nothing.
    #[cfg(target_arch = "wasm32")]
    fn auto_save_interval(&self) -> std::time::Duration {
        std::time::Duration::from_secs(2)
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}

/// Set (to anything) on the desktop, the window closes once its first frame is painted: a cold
/// start measured from the command line (`hyperfine`).
pub const QUIT_AFTER_FIRST_FRAME: &str = "CG_WORKBENCH_QUIT_AFTER_FIRST_FRAME";

impl WorkbenchApp {
    /// The first frame is painted when the second begins: then the line
    /// `cg-workbench: first frame after N ms` is reported (standard error, or the browser's
    /// console) and, when [`QUIT_AFTER_FIRST_FRAME`] is set, the window closes.
    fn first_frames(&mut self, ctx: &egui::Context) {
        match self.frames_run {
            0 => ctx.request_repaint(),
            1 => {
                let ms = crate::platform::since_start().as_secs_f64() * 1e3;
                crate::platform::report(&format!("cg-workbench: first frame after {ms:.0} ms"));
                #[cfg(not(target_arch = "wasm32"))]
                if std::env::var_os(QUIT_AFTER_FIRST_FRAME).is_some() {
                    ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                }
            }
            _ => return,
        }
        self.frames_run += 1;
    }
}

/// Whether eframe's state file at `file` exists but held nothing readable: called only when
/// eframe gave no state, so a file that is there (even an empty one) was unreadable. A file
/// that is not there is a first start.
pub fn saved_file_unreadable(file: &std::path::Path) -> bool {
    file.exists()
}

/// Opens the window, painted by `painter`.
#[cfg(not(target_arch = "wasm32"))]
pub fn run(painter: crate::Painter) -> anyhow::Result<()> {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("cg-workbench")
            .with_inner_size([1500.0, 940.0])
            .with_min_inner_size([1000.0, 640.0])
            // An unreadable PNG gives the empty icon, which eframe treats as none.
            .with_icon(
                eframe::icon_data::from_png_bytes(include_bytes!(
                    "../assets/icon/cg-workbench-256.png"
                ))
                .unwrap_or_default(),
            ),
        renderer: match painter {
            crate::Painter::Glow => eframe::Renderer::Glow,
            crate::Painter::Wgpu => eframe::Renderer::Wgpu,
        },
        ..Default::default()
    };
    let other = match painter {
        crate::Painter::Glow => "wgpu",
        crate::Painter::Wgpu => "glow",
    };
    eframe::run_native(APP_ID, options, Box::new(|cc| Ok(Box::new(create(cc)))))
        .map_err(|e| anyhow::anyhow!("cannot open the window: {e} (try --painter {other})"))
}

/// The workbench with the state eframe kept (a file on the desktop, the local storage in the
/// browser), or the defaults with a notice when the saved state was unreadable.
pub fn create(cc: &eframe::CreationContext<'_>) -> WorkbenchApp {
    let text = cc.storage.and_then(|s| s.get_string(STATE_KEY));
    #[allow(unused_mut)] // the browser has no state file to name
    let mut app = WorkbenchApp::from_state_text(text.as_deref());
    // eframe hands over nothing when it cannot read its file at all (truncated, empty,
    // garbage): say so instead of starting silently with the defaults.
    #[cfg(not(target_arch = "wasm32"))]
    if text.is_none()
        && let Some(file) = eframe::storage_dir(APP_ID).map(|d| d.join("app.ron"))
        && saved_file_unreadable(&file)
    {
        app.note_unreadable_file(&file);
    }
    app
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_round_trips() {
        let mut app = WorkbenchApp::default();
        app.settings.lang = Lang::En;
        app.settings.panel = PanelId::Wtv;
        app.panels.bresenham.input.to = [7, -3];
        let back = WorkbenchApp::from_state_text(Some(&app.state_text()));
        assert_eq!(back.settings, app.settings);
        assert_eq!(back.panels.bresenham.input.to, [7, -3]);
        assert!(back.pending_notice.is_empty());
    }

    #[test]
    fn a_bad_field_falls_back_alone_and_is_named() {
        let mut app = WorkbenchApp::default();
        app.settings.lang = Lang::En;
        app.panels.bresenham.input.to = [7, -3];
        app.panels.scanline.closed = false;
        let mut v: serde_json::Value = serde_json::from_str(&app.state_text()).unwrap();
        v["panels"]["scanline"]["vertices"] = serde_json::json!("not a list");
        v["settings"]["decimals"] = serde_json::json!(70_000);
        let back = WorkbenchApp::from_state_text(Some(&v.to_string()));
        // The other fields of the same panel, and the other panels, are kept.
        assert_eq!(back.panels.bresenham.input.to, [7, -3]);
        assert!(!back.panels.scanline.closed);
        assert_eq!(
            back.panels.scanline.vertices,
            crate::panels::scanline::ScanlinePanel::default().vertices
        );
        assert_eq!(back.settings.lang, Lang::En);
        assert_eq!(back.settings.decimals, Settings::MAX_DECIMALS);
        assert_eq!(back.pending_notice.len(), 1);
        let (text, error) = &back.pending_notice[0];
        assert!(*error);
        assert!(text.contains("scanline.vertices"), "{text}");
        assert!(text.contains("settings.decimals"), "{text}");
        assert!(text.starts_with("Parts of the saved state"), "{text}");
    }

    #[test]
    fn a_state_saved_before_the_panels_object_still_loads() {
        let mut app = WorkbenchApp::default();
        app.panels.bresenham.input.to = [5, 9];
        app.panels.scanline.vertices = vec![[0, 0], [4, 0], [2, 3]];
        let v: serde_json::Value = serde_json::from_str(&app.state_text()).unwrap();
        // The old layout: the panels beside the settings.
        let mut old = v["panels"].clone();
        old["settings"] = v["settings"].clone();
        let back = WorkbenchApp::from_state_text(Some(&old.to_string()));
        assert_eq!(back.panels.bresenham.input.to, [5, 9]);
        assert_eq!(back.panels.scanline.vertices, vec![[0, 0], [4, 0], [2, 3]]);
        assert!(back.pending_notice.is_empty());
    }

    #[test]
    fn the_notice_is_one_line_and_bounded() {
        let fields: Vec<String> = (0..20).map(|i| format!("a\nb{i}")).collect();
        let t = unreadable_notice(Lang::De, Some(&fields));
        assert!(!t.contains('\n'));
        assert!(t.ends_with("und 14 weitere"), "{t}");
        assert_eq!(escape_line(&"x".repeat(200)).chars().count(), 80);
    }

    #[test]
    fn unreadable_state_falls_back_with_a_notice() {
        let app = WorkbenchApp::from_state_text(Some("{not json"));
        assert_eq!(app.settings, Settings::default());
        assert_eq!(app.pending_notice.len(), 1);
        assert!(app.pending_notice[0].1);
    }
}
