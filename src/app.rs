//! The workbench window: navigation by chapter, the panel, the lesson pane, menus, export and
//! persistence.

use crate::commands::{self, Command};
use crate::panels::bresenham::BresenhamPanel;
use crate::panels::clip_homogeneous::ClipHomogeneousPanel;
use crate::panels::clip_line::ClipLinePanel;
use crate::panels::clip_polygon::ClipPolygonPanel;
use crate::panels::colour::ColourPanel;
use crate::panels::phong::PhongPanel;
use crate::panels::pipeline::PipelinePanel;
use crate::panels::scanline::ScanlinePanel;
use crate::panels::wtv::WtvPanel;
use crate::panels::{Env, Panel, PanelId};
use cg_core::{Format, Lang};
use serde::{Deserialize, Serialize};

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
        let home = std::env::var("HOME").unwrap_or_else(|_| ".".into());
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

/// Everything persisted.
#[derive(Default, Serialize, Deserialize)]
#[serde(default)]
pub struct Saved {
    /// Settings.
    pub settings: Settings,
    /// The Bresenham panel's inputs.
    pub bresenham: BresenhamPanel,
    /// The window-to-viewport panel's inputs.
    pub wtv: WtvPanel,
    /// The line clipping panel's inputs.
    pub clip_line: ClipLinePanel,
    /// The polygon clipping panel's inputs.
    pub clip_polygon: ClipPolygonPanel,
    /// The homogeneous clipping panel's inputs.
    pub clip_homogeneous: ClipHomogeneousPanel,
    /// The scanline fill panel's inputs.
    pub scanline: ScanlinePanel,
    /// The pipeline panel's inputs.
    pub pipeline: PipelinePanel,
    /// The colour models panel's inputs.
    pub colour: ColourPanel,
    /// The Phong panel's inputs.
    pub phong: PhongPanel,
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
    /// Panel 7.3.
    pub bresenham: BresenhamPanel,
    /// Panel 7.2.
    pub wtv: WtvPanel,
    /// Panel 7.1.
    pub clip_line: ClipLinePanel,
    /// Panel 1.2.
    pub colour: ColourPanel,
    /// Panel 7.1, polygons.
    pub clip_polygon: ClipPolygonPanel,
    /// Panel 7.1, clip space.
    pub clip_homogeneous: ClipHomogeneousPanel,
    /// Panel 7.4.
    pub scanline: ScanlinePanel,
    /// Panel 4.1.
    pub pipeline: PipelinePanel,
    /// The lesson tab chosen for a panel with several lessons.
    lesson_tab: Option<(PanelId, &'static str)>,
    /// Panel 3.
    pub phong: PhongPanel,
    notices: Vec<Notice>,
    pending_notice: Vec<(String, bool)>,
    export: ExportDialog,
    show_shortcuts: bool,
    lesson_cache: egui_commonmark::CommonMarkCache,
    applied_theme: Option<bool>,
    fonts_installed: bool,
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
            bresenham: saved.bresenham,
            wtv: saved.wtv,
            clip_line: saved.clip_line,
            clip_polygon: saved.clip_polygon,
            clip_homogeneous: saved.clip_homogeneous,
            scanline: saved.scanline,
            pipeline: saved.pipeline,
            lesson_tab: None,
            colour: saved.colour,
            phong: saved.phong,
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
            fonts_installed: false,
        }
    }

    /// Restores the saved state from its JSON text; unreadable text gives the defaults and a
    /// notice, so nothing crashes and the user knows why the inputs are gone.
    pub fn from_state_text(text: Option<&str>) -> Self {
        match text {
            None => Self::default(),
            Some(t) => match serde_json::from_str::<Saved>(t) {
                Ok(saved) => Self::from_saved(saved),
                Err(e) => {
                    let mut app = Self::default();
                    app.pending_notice.push((
                        format!(
                            "{} ({e})",
                            app.settings.lang.pick(
                                "The saved state could not be read; the defaults are restored",
                                "Der gespeicherte Zustand war nicht lesbar; die Voreinstellungen wurden wiederhergestellt"
                            )
                        ),
                        true,
                    ));
                    app
                }
            },
        }
    }

    /// The state as JSON text.
    pub fn state_text(&self) -> String {
        #[derive(Serialize)]
        struct SavedRef<'a> {
            settings: &'a Settings,
            bresenham: &'a BresenhamPanel,
            wtv: &'a WtvPanel,
            clip_line: &'a ClipLinePanel,
            clip_polygon: &'a ClipPolygonPanel,
            clip_homogeneous: &'a ClipHomogeneousPanel,
            scanline: &'a ScanlinePanel,
            pipeline: &'a PipelinePanel,
            colour: &'a ColourPanel,
            phong: &'a PhongPanel,
        }
        serde_json::to_string(&SavedRef {
            settings: &self.settings,
            bresenham: &self.bresenham,
            wtv: &self.wtv,
            clip_line: &self.clip_line,
            clip_polygon: &self.clip_polygon,
            clip_homogeneous: &self.clip_homogeneous,
            scanline: &self.scanline,
            pipeline: &self.pipeline,
            colour: &self.colour,
            phong: &self.phong,
        })
        .unwrap_or_default()
    }

    /// The window-to-viewport trace as JSON (for tests).
    pub fn wtv_trace_json(&self) -> serde_json::Value {
        self.wtv
            .trace()
            .map(|t| serde_json::to_value(t).unwrap_or_default())
            .unwrap_or_default()
    }

    fn panel_mut(&mut self) -> &mut dyn Panel {
        match self.settings.panel {
            PanelId::Bresenham => &mut self.bresenham,
            PanelId::Wtv => &mut self.wtv,
            PanelId::ClipLine => &mut self.clip_line,
            PanelId::Colour => &mut self.colour,
            PanelId::ClipPolygon => &mut self.clip_polygon,
            PanelId::ClipHomogeneous => &mut self.clip_homogeneous,
            PanelId::Scanline => &mut self.scanline,
            PanelId::Pipeline => &mut self.pipeline,
            PanelId::Phong => &mut self.phong,
        }
    }

    fn panel(&self) -> &dyn Panel {
        match self.settings.panel {
            PanelId::Bresenham => &self.bresenham,
            PanelId::Wtv => &self.wtv,
            PanelId::ClipLine => &self.clip_line,
            PanelId::Colour => &self.colour,
            PanelId::ClipPolygon => &self.clip_polygon,
            PanelId::ClipHomogeneous => &self.clip_homogeneous,
            PanelId::Scanline => &self.scanline,
            PanelId::Pipeline => &self.pipeline,
            PanelId::Phong => &self.phong,
        }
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
                for c in [Command::Export, Command::CopyMarkdown] {
                    if commands::menu_button(ui, c, lang) {
                        run = Some(c);
                        ui.close();
                    }
                }
            });
            ui.menu_button(lang.pick("Step", "Schritt"), |ui| {
                for c in [
                    Command::First,
                    Command::Back,
                    Command::PlayPause,
                    Command::Next,
                    Command::Last,
                ] {
                    if commands::menu_button(ui, c, lang) {
                        run = Some(c);
                        ui.close();
                    }
                }
            });
            ui.menu_button(lang.pick("View", "Ansicht"), |ui| {
                for c in [
                    Command::ToggleLanguage,
                    Command::ToggleTheme,
                    Command::ToggleLesson,
                ] {
                    if commands::menu_button(ui, c, lang) {
                        run = Some(c);
                        ui.close();
                    }
                }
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
        let mut name = match self.lesson_tab {
            Some((p, n)) if p == panel => n,
            _ => panel.lesson(),
        };
        if !panel.lessons().is_empty() {
            ui.add_space(4.0);
            ui.horizontal_wrapped(|ui| {
                for &n in panel.lessons() {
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
        // Thin scroll bars that stay visible: a table wider than the pane shows at once that
        // it scrolls sideways instead of looking cut off.
        ui.spacing_mut().scroll = egui::style::ScrollStyle::thin();
        egui::ScrollArea::vertical()
            .id_salt("lesson-scroll")
            .show(ui, |ui| {
                ui.add_space(6.0);
                match crate::lessons::lesson(name, lang) {
                    Some(md) => {
                        egui_commonmark::CommonMarkViewer::new().show(
                            ui,
                            &mut self.lesson_cache,
                            md,
                        );
                    }
                    None => {
                        ui.label(lang.pick(
                            "No lesson for this panel.",
                            "Zu diesem Bereich gibt es keine Lektion.",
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
        egui::Window::new(lang.pick("Export", "Exportieren"))
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                ui.label(lang.pick("Trace format", "Format der Tabelle"));
                ui.horizontal(|ui| {
                    for f in Format::ALL {
                        ui.radio_value(&mut self.export.format, f, f.name());
                    }
                });
                ui.horizontal(|ui| {
                    let l = ui.label(lang.pick("File", "Datei"));
                    ui.add(egui::TextEdit::singleline(&mut self.export.path).desired_width(360.0))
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
        egui::Window::new(lang.pick("Keyboard shortcuts", "Tastenkürzel"))
            .open(&mut open)
            .show(ctx, |ui| {
                egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
                    for c in Command::ALL {
                        if let Some(sc) = c.shortcut() {
                            ui.label(egui::RichText::new(ctx.format_shortcut(&sc)).monospace());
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
        if self.settings.show_lesson {
            egui::Panel::right("lesson")
                .resizable(true)
                .default_size(380.0)
                .min_size(260.0)
                .show(ui, |ui| self.lesson_ui(ui));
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

fn write_file(path: &str, bytes: &[u8], lang: Lang) -> (String, bool) {
    let p = std::path::Path::new(path);
    if let Some(dir) = p.parent()
        && !dir.as_os_str().is_empty()
        && let Err(e) = std::fs::create_dir_all(dir)
    {
        return (
            format!(
                "{} {}: {e}",
                lang.pick("Cannot create", "Kann nicht anlegen:"),
                dir.display()
            ),
            true,
        );
    }
    match std::fs::write(p, bytes) {
        Ok(()) => (
            format!("{} {path}", lang.pick("Saved", "Gespeichert:")),
            false,
        ),
        Err(e) => (
            format!(
                "{} {path}: {e}",
                lang.pick("Cannot write", "Kann nicht schreiben:")
            ),
            true,
        ),
    }
}

impl eframe::App for WorkbenchApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.frame_ui(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(STATE_KEY, self.state_text());
    }
}

/// Opens the window, painted by `painter`.
pub fn run(painter: crate::cli::Painter) -> anyhow::Result<()> {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("cg-workbench")
            .with_inner_size([1500.0, 940.0])
            .with_min_inner_size([1000.0, 640.0]),
        renderer: match painter {
            crate::cli::Painter::Glow => eframe::Renderer::Glow,
            crate::cli::Painter::Wgpu => eframe::Renderer::Wgpu,
        },
        ..Default::default()
    };
    let other = match painter {
        crate::cli::Painter::Glow => "wgpu",
        crate::cli::Painter::Wgpu => "glow",
    };
    eframe::run_native(
        "cg-workbench",
        options,
        Box::new(|cc| {
            let text = cc.storage.and_then(|s| s.get_string(STATE_KEY));
            Ok(Box::new(WorkbenchApp::from_state_text(text.as_deref())))
        }),
    )
    .map_err(|e| anyhow::anyhow!("cannot open the window: {e} (try --painter {other})"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_round_trips() {
        let mut app = WorkbenchApp::default();
        app.settings.lang = Lang::En;
        app.settings.panel = PanelId::Wtv;
        app.bresenham.input.to = [7, -3];
        let back = WorkbenchApp::from_state_text(Some(&app.state_text()));
        assert_eq!(back.settings, app.settings);
        assert_eq!(back.bresenham.input.to, [7, -3]);
        assert!(back.pending_notice.is_empty());
    }

    #[test]
    fn unreadable_state_falls_back_with_a_notice() {
        let app = WorkbenchApp::from_state_text(Some("{not json"));
        assert_eq!(app.settings, Settings::default());
        assert_eq!(app.pending_notice.len(), 1);
        assert!(app.pending_notice[0].1);
    }
}
