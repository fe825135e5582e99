//! One panel per algorithm. Each keeps its inputs (persisted), its cached trace (recomputed
//! when the inputs change) and the current step; the shared layout puts the canvas, the
//! pseudocode, the variables, the explanation, the player and the trace table in their places.

pub mod bresenham;
mod clip_draw;
pub mod clip_homogeneous;
pub mod clip_line;
pub mod clip_polygon;
pub mod colour;
pub mod phong;
pub mod pipeline;
pub mod scanline;
pub mod wtv;

use crate::widgets::player::Player;
use crate::widgets::trace_view;
use cg_core::{Lang, Trace};
use serde::{Deserialize, Serialize};

/// The panels, in the order of the course.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum PanelId {
    /// 1.2 Colour models.
    Colour,
    /// 3 Phong lighting, the hand computation.
    Phong,
    /// 4.1 The 3D pipeline.
    Pipeline,
    /// 7.1 Line clipping.
    ClipLine,
    /// 7.1 Polygon clipping (Sutherland–Hodgman).
    ClipPolygon,
    /// 7.1 Clipping in homogeneous clip space.
    ClipHomogeneous,
    /// 7.2 Window-to-viewport mapping.
    Wtv,
    /// 7.3 Line rasterisation.
    #[default]
    Bresenham,
    /// 7.4 Scanline polygon fill.
    Scanline,
}

impl PanelId {
    /// Every panel in course order.
    pub const ALL: [PanelId; 9] = [
        PanelId::Colour,
        PanelId::Phong,
        PanelId::Pipeline,
        PanelId::ClipLine,
        PanelId::ClipPolygon,
        PanelId::ClipHomogeneous,
        PanelId::Wtv,
        PanelId::Bresenham,
        PanelId::Scanline,
    ];

    /// The chapter the panel belongs to (course numbering).
    pub fn chapter(self) -> (u32, &'static str, &'static str) {
        match self {
            PanelId::Colour => (1, "Foundations", "Grundlagen"),
            PanelId::Phong => (3, "Lighting", "Beleuchtung"),
            PanelId::Pipeline => (
                4,
                "Transformations, viewing, hierarchies",
                "Transformationen, Betrachtung, Hierarchien",
            ),
            PanelId::ClipLine
            | PanelId::ClipPolygon
            | PanelId::ClipHomogeneous
            | PanelId::Wtv
            | PanelId::Bresenham
            | PanelId::Scanline => (7, "Raster algorithms", "Rasteralgorithmen"),
        }
    }

    /// The section number.
    pub fn section(self) -> &'static str {
        match self {
            PanelId::Colour => "1.2",
            PanelId::Phong => "3",
            PanelId::Pipeline => "4.1",
            PanelId::ClipLine | PanelId::ClipPolygon | PanelId::ClipHomogeneous => "7.1",
            PanelId::Wtv => "7.2",
            PanelId::Bresenham => "7.3",
            PanelId::Scanline => "7.4",
        }
    }

    /// The title in `lang`.
    pub fn title(self, lang: Lang) -> &'static str {
        match self {
            PanelId::Colour => lang.pick("Colour models", "Farbmodelle"),
            PanelId::Pipeline => lang.pick("3D pipeline", "3D-Pipeline"),
            PanelId::Phong => lang.pick("Phong lighting", "Phong-Beleuchtung"),
            PanelId::ClipLine => lang.pick("Line clipping", "Linien-Clipping"),
            PanelId::ClipPolygon => lang.pick("Polygon clipping", "Polygon-Clipping"),
            PanelId::ClipHomogeneous => lang.pick("Homogeneous clipping", "Homogenes Clipping"),
            PanelId::Wtv => lang.pick("Window to viewport", "Fenster → Sichtbereich"),
            PanelId::Bresenham => lang.pick("Bresenham line", "Bresenham-Linie"),
            PanelId::Scanline => lang.pick("Scanline polygon fill", "Scanline-Polygonfüllung"),
        }
    }

    /// The lesson folder.
    pub fn lesson(self) -> &'static str {
        match self {
            PanelId::Colour => "colour",
            PanelId::Pipeline => "pipeline",
            PanelId::Phong => "phong",
            PanelId::ClipLine => "clipping-lines",
            PanelId::ClipPolygon | PanelId::ClipHomogeneous => "clipping-polygons",
            PanelId::Wtv => "window-viewport",
            PanelId::Bresenham => "bresenham",
            PanelId::Scanline => "scanline",
        }
    }

    /// Further lessons of the panel besides [`PanelId::lesson`], all in course order (the
    /// lesson pane offers them as tabs); empty when the panel has one lesson.
    pub fn lessons(self) -> &'static [&'static str] {
        match self {
            PanelId::Pipeline => &["transformations", "viewing", "pipeline", "shading"],
            _ => &[],
        }
    }
}

/// What every panel needs from the app.
#[derive(Debug, Clone, Copy)]
pub struct Env {
    /// UI language.
    pub lang: Lang,
    /// Decimal places shown.
    pub decimals: usize,
}

/// A panel of the workbench.
pub trait Panel {
    /// Which panel this is.
    fn id(&self) -> PanelId;
    /// The current trace, if the input is valid.
    fn trace(&self) -> Option<&Trace>;
    /// The step player.
    fn player(&mut self) -> &mut Player;
    /// The whole panel.
    fn ui(&mut self, ui: &mut egui::Ui, env: Env);
    /// The canvas as last drawn, PNG-encoded.
    fn canvas_png(&self) -> Option<&[u8]>;
}

/// The regions of the shared layout a panel fills itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Region {
    /// The inputs and presets above everything.
    Controls,
    /// The canvas, showing the given step.
    Canvas(usize),
}

/// The shared layout: controls on top, trace views on the right, player and tables at the
/// bottom, canvas in the middle. `region` fills the controls and the canvas.
pub fn layout(
    ui: &mut egui::Ui,
    salt: &str,
    trace: Option<&Trace>,
    error: Option<&str>,
    player: &mut Player,
    env: Env,
    mut region: impl FnMut(Region, &mut egui::Ui),
) {
    let len = trace.map_or(0, |t| t.steps.len());
    player.clamp(len);
    player.tick(ui.ctx(), len);
    let step = player.step;

    egui::Panel::top(format!("{salt}-controls")).show(ui, |ui| {
        ui.add_space(4.0);
        ui.horizontal_wrapped(|ui| region(Region::Controls, ui));
        if let Some(e) = error {
            ui.add_space(2.0);
            ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {e}"));
        }
        ui.add_space(4.0);
    });

    let mut jump = None;
    egui::Panel::bottom(format!("{salt}-tables"))
        .resizable(true)
        .default_size(230.0)
        .min_size(120.0)
        .show(ui, |ui| {
            ui.add_space(4.0);
            let before = player.step;
            ui.horizontal(|ui| player.ui(ui, len, env.lang));
            if player.step != before {
                // The views above were drawn for the old step.
                ui.ctx().request_repaint();
            }
            ui.separator();
            let Some(t) = trace else {
                return;
            };
            let current_row = t.steps.get(step).and_then(|s| s.row);
            // The tables live in exactly the rest of the panel: a panel takes the height of its
            // content, so a table that is taller for one frame (a new table's sizing pass) would
            // grow the panel for good and shrink the canvas from step to step.
            let rect = ui.available_rect_before_wrap();
            let mut tables_ui = ui.new_child(egui::UiBuilder::new().max_rect(rect));
            tables_ui.shrink_clip_rect(rect);
            ui.advance_cursor_after_rect(rect);
            let ui = &mut tables_ui;
            let step_tables = t
                .steps
                .get(step)
                .map(|s| s.tables.as_slice())
                .unwrap_or_default();
            egui::ScrollArea::horizontal()
                .id_salt(format!("{salt}-tables-h"))
                .show(ui, |ui| {
                    ui.horizontal_top(|ui| {
                        ui.vertical(|ui| {
                            // Titles never wrap: a table's own width decides the column's.
                            ui.add(
                                egui::Label::new(
                                    egui::RichText::new(cg_core::i18n::text(
                                        &t.table.title,
                                        env.lang,
                                    ))
                                    .strong(),
                                )
                                .extend(),
                            );
                            if let Some(s) = trace_view::table_ui_fill(
                                ui,
                                &t.table,
                                current_row,
                                env.decimals,
                                env.lang,
                                player.playing,
                                step_tables.is_empty(),
                            ) {
                                jump = Some(s);
                            }
                        });
                        for table in step_tables {
                            ui.separator();
                            ui.vertical(|ui| {
                                ui.add(
                                    egui::Label::new(
                                        egui::RichText::new(cg_core::i18n::text(
                                            &table.title,
                                            env.lang,
                                        ))
                                        .strong(),
                                    )
                                    .extend(),
                                );
                                trace_view::table_ui_fill(
                                    ui,
                                    table,
                                    None,
                                    env.decimals,
                                    env.lang,
                                    false,
                                    false,
                                );
                            });
                        }
                    });
                });
        });
    if let Some(s) = jump {
        player.step = s;
        player.playing = false;
        ui.ctx().request_repaint();
    }

    egui::Panel::right(format!("{salt}-trace"))
        .resizable(true)
        .default_size(420.0)
        .min_size(300.0)
        .show(ui, |ui| {
            // As with the tables: a long value must not widen the panel for good.
            let rect = ui.available_rect_before_wrap();
            let mut trace_ui = ui.new_child(egui::UiBuilder::new().max_rect(rect));
            trace_ui.shrink_clip_rect(rect);
            ui.advance_cursor_after_rect(rect);
            let ui = &mut trace_ui;
            egui::ScrollArea::vertical()
                .id_salt(format!("{salt}-trace-scroll"))
                .show(ui, |ui| {
                    let Some(t) = trace else {
                        return;
                    };
                    ui.add_space(6.0);
                    ui.label(
                        egui::RichText::new(env.lang.pick("Explanation", "Erklärung")).strong(),
                    );
                    trace_view::explanation_ui(ui, t, step, env.lang, env.decimals);
                    ui.add_space(6.0);
                    ui.label(
                        egui::RichText::new(env.lang.pick("Pseudocode", "Pseudocode")).strong(),
                    );
                    trace_view::pseudocode_ui(ui, t, step, env.lang);
                    ui.add_space(6.0);
                    ui.label(egui::RichText::new(env.lang.pick("Variables", "Variablen")).strong());
                    trace_view::variables_in_ui(ui, t, step, env.decimals, Some(env.lang));
                    if !t.summary.is_empty() {
                        ui.add_space(6.0);
                        ui.label(egui::RichText::new(env.lang.pick("Result", "Ergebnis")).strong());
                        for m in &t.summary {
                            ui.label(format!("• {}", m.render_with(env.lang, env.decimals)));
                        }
                    }
                });
        });

    egui::CentralPanel::default().show(ui, |ui| region(Region::Canvas(step), ui));
}

/// A panel whose `ui` is the shared layout around one cached run (see [`stepped_ui`]).
pub trait Stepped {
    /// The typed result of one run.
    type Run;
    /// The cached run (recomputed if the input changed), or why the input is unusable.
    fn current(&mut self) -> Option<Result<std::sync::Arc<Self::Run>, String>>;
    /// The trace inside a run.
    fn trace_of(run: &Self::Run) -> &Trace;
    /// The step player and a step the panel asked for during the frame.
    fn player_and_pending(&mut self) -> (&mut Player, &mut Option<usize>);
    /// Fills the controls or the canvas.
    fn region_ui(&mut self, region: Region, ui: &mut egui::Ui, lang: Lang);
}

/// The `ui` every stepped panel shares: the layout for the current run, then the step the panel
/// asked for (a new input starts at step 0, a drag shows its own step).
pub fn stepped_ui<P: Stepped>(panel: &mut P, ui: &mut egui::Ui, salt: &str, env: Env) {
    let run = panel.current();
    let (trace, error) = match &run {
        Some(Ok(r)) => (Some(P::trace_of(r)), None),
        Some(Err(e)) => (None, Some(e.as_str())),
        None => (None, None),
    };
    let mut player = std::mem::take(panel.player_and_pending().0);
    layout(ui, salt, trace, error, &mut player, env, |region, ui| {
        panel.region_ui(region, ui, env.lang);
    });
    let (slot, pending) = panel.player_and_pending();
    if let Some(s) = pending.take() {
        player.step = s;
        player.playing = false;
        ui.ctx().request_repaint();
    }
    *slot = player;
}

/// A preset picker: returns the index chosen this frame.
pub fn presets_ui(ui: &mut egui::Ui, salt: &str, names: &[String], lang: Lang) -> Option<usize> {
    let mut chosen = None;
    let _ = salt;
    egui::ComboBox::from_label(lang.pick("Presets", "Beispiele"))
        .selected_text(lang.pick("choose…", "wählen…"))
        // Room for a dozen presets without scrolling.
        .height(420.0)
        .show_ui(ui, |ui| {
            for (i, n) in names.iter().enumerate() {
                if ui.selectable_label(false, n).clicked() {
                    chosen = Some(i);
                }
            }
        });
    chosen
}
