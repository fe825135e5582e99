//! One panel per algorithm. Each keeps its inputs (persisted), its cached trace (recomputed
//! when the inputs change) and the current step; the shared layout puts the canvas, the
//! pseudocode, the variables, the explanation, the player and the trace table in their places.

pub mod blending;
pub mod bresenham;
pub mod clip_homogeneous;
pub mod clip_line;
pub mod clip_polygon;
pub mod colour;
pub mod optics;
pub mod phong;
pub mod pipeline;
pub mod practice;
pub mod raytrace;
pub mod scanline;
pub mod shell;
pub mod storage;
pub mod textures;
pub mod transform;
pub mod vectors;
pub mod wtv;

use crate::widgets::player::Player;
use crate::widgets::trace_view;
use cg_core::{Lang, Trace};
use serde::{Deserialize, Serialize};

/// One entry of the panel registry: where the panel stands in the course and what it is
/// called. The navigation, [`PanelId::ALL`] and the lesson pane are derived from the table.
#[derive(Debug, Clone, Copy)]
pub struct PanelInfo {
    /// Which panel.
    pub id: PanelId,
    /// The chapter number (see [`CHAPTERS`]).
    pub chapter: u32,
    /// The section number.
    pub section: &'static str,
    /// The panel's title in English and German.
    pub title: (&'static str, &'static str),
    /// The lesson folder shown first.
    pub lesson: &'static str,
    /// All lessons of a panel with several, in course order (tabs); empty for one lesson.
    pub tabs: &'static [&'static str],
}

/// Declares the panels: the id enum, the registry table, and the [`Panels`] struct with one
/// field per panel. Adding a panel is its own module plus one line here.
macro_rules! registry {
    ($(
        $(#[$meta:meta])*
        $id:ident => $field:ident: $ty:ty, $chapter:literal, $section:literal,
        ($en:literal, $de:literal), $lesson:literal $([$($tab:literal),+])?;
    )*) => {
        /// The panels, in the order of the course.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
        pub enum PanelId {
            $(
                #[doc = concat!($section, " ", $en, ".")]
                $(#[$meta])*
                $id,
            )*
        }

        impl PanelId {
            /// The panel's name in saved states and addresses (`clip_line`; the web build opens
            /// `index.html#clip_line` on that panel).
            pub fn field_name(self) -> &'static str {
                match self {
                    $(PanelId::$id => stringify!($field),)*
                }
            }

            /// The panel named `name` (as [`PanelId::field_name`], `-` read as `_`, any case).
            pub fn from_field_name(name: &str) -> Option<PanelId> {
                let name = name.trim().to_ascii_lowercase().replace('-', "_");
                PanelId::ALL.iter().copied().find(|p| p.field_name() == name)
            }
        }

        /// The registry: every panel in course order.
        pub const REGISTRY: &[PanelInfo] = &[$(
            PanelInfo {
                id: PanelId::$id,
                chapter: $chapter,
                section: $section,
                title: ($en, $de),
                lesson: $lesson,
                tabs: &[$($($tab),+)?],
            },
        )*];

        /// Every panel's state, saved across restarts.
        #[derive(Default, Serialize, Deserialize)]
        #[serde(default)]
        pub struct Panels {
            $(
                #[doc = concat!("Panel ", $section, ": ", $en, ".")]
                pub $field: $ty,
            )*
        }

        impl Panels {
            /// The panel `id`.
            pub fn get(&self, id: PanelId) -> &dyn Panel {
                match id {
                    $(PanelId::$id => &self.$field,)*
                }
            }

            /// The panel `id`, mutable.
            pub fn get_mut(&mut self, id: PanelId) -> &mut dyn Panel {
                match id {
                    $(PanelId::$id => &mut self.$field,)*
                }
            }

            /// The panels from a saved JSON object, field by field (see
            /// [`crate::app::lenient`]); the names of what did not read go to `reset`.
            pub fn from_saved(
                saved: &serde_json::Map<String, serde_json::Value>,
                reset: &mut Vec<String>,
            ) -> Self {
                Self {
                    $($field: crate::app::lenient(
                        saved.get(stringify!($field)).cloned(),
                        stringify!($field),
                        reset,
                    ),)*
                }
            }

            /// Bounds every panel's saved state; returns `panel.field` for what changed.
            pub fn sanitize(&mut self) -> Vec<String> {
                let mut changed = Vec::new();
                $(changed.extend(
                    self.$field
                        .sanitize()
                        .into_iter()
                        .map(|f| format!("{}.{f}", stringify!($field))),
                );)*
                changed
            }
        }
    };
}

registry! {
    // id => field: type, chapter, section, (English, German title), lesson [tabs];
    Vectors => vectors: vectors::VectorsPanel, 1, "1.1", ("Vectors and planes", "Vektoren und Ebenen"),
        "vectors";
    Colour => colour: colour::ColourPanel, 1, "1.2", ("Colour models", "Farbmodelle"), "colour";
    Optics => optics: optics::OpticsPanel, 2, "2", ("Refraction and lenses", "Brechung und Linsen"),
        "optics";
    Phong => phong: phong::PhongPanel, 3, "3", ("Phong lighting", "Phong-Beleuchtung"), "phong";
    Transform => transform: transform::TransformPanel, 4, "4", ("Transformations", "Transformationen"),
        "transformations";
    Pipeline => pipeline: pipeline::PipelinePanel, 4, "4.1", ("3D pipeline", "3D-Pipeline"),
        "pipeline" ["transformations", "viewing", "pipeline", "shading"];
    Storage => storage: storage::StoragePanel, 5, "5", ("Image storage", "Bildspeicherung"),
        "storage";
    Textures => textures: textures::TexturesPanel, 6, "6", ("Textures", "Texturen"), "textures";
    ClipLine => clip_line: clip_line::ClipLinePanel, 7, "7.1",
        ("Line clipping", "Linien-Clipping"), "clipping-lines";
    ClipPolygon => clip_polygon: clip_polygon::ClipPolygonPanel, 7, "7.1",
        ("Polygon clipping", "Polygon-Clipping"), "clipping-polygons";
    ClipHomogeneous => clip_homogeneous: clip_homogeneous::ClipHomogeneousPanel, 7, "7.1",
        ("Homogeneous clipping", "Homogenes Clipping"), "clipping-homogeneous"
        ["clipping-homogeneous", "clipping-polygons"];
    Wtv => wtv: wtv::WtvPanel, 7, "7.2", ("Window to viewport", "Fenster → Viewport"),
        "window-viewport";
    #[default]
    Bresenham => bresenham: bresenham::BresenhamPanel, 7, "7.3",
        ("Bresenham line", "Bresenham-Linie"), "bresenham";
    Scanline => scanline: scanline::ScanlinePanel, 7, "7.4",
        ("Scanline polygon fill", "Scanline-Polygonfüllung"), "scanline";
    Raytrace => raytrace: raytrace::RaytracePanel, 8, "8", ("Ray tracing", "Raytracing"),
        "raytracing";
    Blending => blending: blending::BlendingPanel, 9, "9",
        ("Blending and buffers", "Blending und Puffer"), "blending";
}

/// The chapters of the course the panels belong to: number, English and German title.
pub const CHAPTERS: &[(u32, &str, &str)] = &[
    (1, "Foundations", "Grundlagen"),
    (2, "Raster graphics basics", "Grundlagen der Rastergrafik"),
    (3, "Lighting", "Beleuchtung"),
    (
        4,
        "Transformations, viewing, hierarchies",
        "Transformationen, Betrachtung, Hierarchien",
    ),
    (5, "Image storage", "Bildspeicherung"),
    (6, "Textures", "Texturen"),
    (7, "Raster algorithms", "Rasteralgorithmen"),
    (8, "Ray tracing", "Raytracing"),
    (
        9,
        "Advanced raster graphics",
        "Fortgeschrittene Rastergrafik",
    ),
];

impl PanelId {
    /// Every panel in course order.
    pub const ALL: [PanelId; REGISTRY.len()] = {
        let mut all = [PanelId::Bresenham; REGISTRY.len()];
        let mut i = 0;
        while i < REGISTRY.len() {
            all[i] = REGISTRY[i].id;
            i += 1;
        }
        all
    };

    /// The panel's registry entry.
    pub fn info(self) -> &'static PanelInfo {
        // Every id has exactly one entry: the table and the enum come from one macro call.
        REGISTRY
            .iter()
            .find(|i| i.id == self)
            .unwrap_or(&REGISTRY[0])
    }

    /// The chapter the panel belongs to (course numbering).
    pub fn chapter(self) -> (u32, &'static str, &'static str) {
        let n = self.info().chapter;
        CHAPTERS
            .iter()
            .find(|c| c.0 == n)
            .copied()
            .unwrap_or((n, "", ""))
    }

    /// The section number.
    pub fn section(self) -> &'static str {
        self.info().section
    }

    /// The title in `lang`.
    pub fn title(self, lang: Lang) -> &'static str {
        let (en, de) = self.info().title;
        lang.pick(en, de)
    }

    /// The lesson folder.
    pub fn lesson(self) -> &'static str {
        self.info().lesson
    }

    /// Further lessons of the panel besides [`PanelId::lesson`], all in course order (the
    /// lesson pane offers them as tabs); empty when the panel has one lesson.
    pub fn lessons(self) -> &'static [&'static str] {
        self.info().tabs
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
    /// Whether the panel is practising (the lesson pane then offers "How tasks are checked").
    fn practising(&self) -> bool {
        false
    }
}

/// The regions of the shared layout a panel fills itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Region {
    /// The inputs and presets above everything.
    Controls,
    /// The canvas, showing the given step.
    Canvas(usize),
}

/// The room the canvas keeps in a panel, in points, however small the window: the picture is
/// the point of a panel, so the side texts scroll and the tables shrink before it does.
pub const MIN_CANVAS: egui::Vec2 = egui::vec2(320.0, 220.0);

/// What a panel's frame and separators take around the canvas (points): the central panel's
/// margins on both sides and a little air.
const FRAME: f32 = 24.0;

/// The narrowest the explanation and pseudocode column on the right may be; below that (plus
/// [`MIN_CANVAS`]) the column moves into the bottom panel beside the tables.
const TRACE_MIN_WIDTH: f32 = 300.0;

/// Whether a panel of `width` points has room for the trace column on the right of the canvas.
pub fn trace_column_beside(width: f32) -> bool {
    width >= TRACE_MIN_WIDTH + MIN_CANVAS.x + FRAME
}

/// The size range of a bottom panel when `height` points are left below the controls: at most
/// what leaves the canvas [`MIN_CANVAS`] high, at least a player row.
pub fn bottom_range(height: f32, preferred_min: f32) -> egui::Rangef {
    let max = (height - MIN_CANVAS.y - FRAME).max(60.0);
    egui::Rangef::new(preferred_min.min(max), max)
}

/// The tallest the controls on top of a panel of `height` points get before they scroll: what
/// leaves the canvas its minimum and the bottom panel a player row and a few table rows.
pub fn controls_max_height(height: f32) -> f32 {
    (height - MIN_CANVAS.y - 120.0 - 2.0 * FRAME).max(48.0)
}

/// The size range of a side panel (inputs, side views) when `width` points are left beside
/// it: at most what leaves the canvas [`MIN_CANVAS`] wide (but never under 160 points, the
/// narrowest a side panel is of use), at least `preferred_min` where that fits.
pub fn side_range(width: f32, preferred_min: f32) -> egui::Rangef {
    let max = (width - MIN_CANVAS.x - FRAME).max(160.0);
    egui::Rangef::new(preferred_min.min(max), max)
}

/// A resizable panel starting at `preferred` points, kept inside `range` (a [`bottom_range`] or
/// [`side_range`]).
pub fn sized_panel(panel: egui::Panel, preferred: f32, range: egui::Rangef) -> egui::Panel {
    panel
        .resizable(true)
        .default_size(preferred.clamp(range.min, range.max))
        .size_range(range)
}

/// The shared layout: controls on top, trace views on the right, player and tables at the
/// bottom, canvas in the middle. `region` fills the controls and the canvas. In a narrow panel
/// the trace views share the bottom panel with the tables, so the canvas keeps its room.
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

    // Many controls (a long vertex list) scroll instead of pushing the canvas off the panel.
    let controls_max = controls_max_height(ui.available_rect_before_wrap().height());
    egui::Panel::top(format!("{salt}-controls")).show(ui, |ui| {
        egui::ScrollArea::vertical()
            .id_salt(format!("{salt}-controls-scroll"))
            .max_height(controls_max)
            // The panel offers only last frame's height: without this the area would keep it.
            .min_scrolled_height(controls_max)
            .show(ui, |ui| {
                ui.add_space(4.0);
                ui.horizontal_wrapped(|ui| region(Region::Controls, ui));
                if let Some(e) = error {
                    ui.add_space(2.0);
                    ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {e}"));
                }
                ui.add_space(4.0);
            });
    });

    let room = ui.available_rect_before_wrap().size();
    let beside = trace_column_beside(room.x);
    let range = bottom_range(room.y, 120.0);
    let mut jump = None;
    // A short window gives the tables a smaller share at first (they scroll).
    let tables = egui::Panel::bottom(format!("{salt}-tables"));
    sized_panel(tables, 230.0_f32.min(room.y * 0.36), range).show(ui, |ui| {
        ui.add_space(4.0);
        let before = player.step;
        ui.horizontal_wrapped(|ui| player.ui(ui, len, env.lang));
        if player.step != before {
            // The views above were drawn for the old step.
            ui.ctx().request_repaint();
        }
        ui.separator();
        let Some(t) = trace else {
            return;
        };
        if beside {
            jump = tables_ui(ui, salt, t, step, player.playing, env);
        } else {
            let rect = ui.available_rect_before_wrap();
            let split = (rect.width() * 0.45).round();
            let left =
                egui::Rect::from_min_max(rect.min, egui::pos2(rect.min.x + split, rect.max.y));
            let right =
                egui::Rect::from_min_max(egui::pos2(left.max.x + 8.0, rect.min.y), rect.max);
            let mut left_ui = ui.new_child(egui::UiBuilder::new().max_rect(left));
            left_ui.shrink_clip_rect(left);
            trace_views_ui(&mut left_ui, salt, t, step, env);
            let mut right_ui = ui.new_child(egui::UiBuilder::new().max_rect(right));
            right_ui.shrink_clip_rect(right);
            jump = tables_ui(&mut right_ui, salt, t, step, player.playing, env);
            ui.advance_cursor_after_rect(rect);
        }
    });
    if let Some(s) = jump {
        player.step = s;
        player.playing = false;
        ui.ctx().request_repaint();
    }

    if beside {
        egui::Panel::right(format!("{salt}-trace"))
            .resizable(true)
            // Narrower at first in a narrow panel, so the canvas gets more than its minimum.
            .default_size((room.x - 440.0).clamp(TRACE_MIN_WIDTH, 420.0))
            .size_range(TRACE_MIN_WIDTH..=(room.x - MIN_CANVAS.x - FRAME))
            .show(ui, |ui| {
                if let Some(t) = trace {
                    trace_views_ui(ui, salt, t, step, env);
                }
            });
    }

    egui::CentralPanel::default().show(ui, |ui| region(Region::Canvas(step), ui));
}

/// The trace table and the step's own tables side by side, filling exactly the rest of `ui`;
/// returns the step of a clicked row.
fn tables_ui(
    ui: &mut egui::Ui,
    salt: &str,
    t: &Trace,
    step: usize,
    playing: bool,
    env: Env,
) -> Option<usize> {
    let mut jump = None;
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
    let title = |ui: &mut egui::Ui, text: &str| {
        // Titles never wrap: a table's own width decides the column's.
        ui.add(
            egui::Label::new(egui::RichText::new(cg_core::i18n::text(text, env.lang)).strong())
                .extend(),
        );
    };
    egui::ScrollArea::horizontal()
        .id_salt(format!("{salt}-tables-h"))
        .show(ui, |ui| {
            ui.horizontal_top(|ui| {
                ui.vertical(|ui| {
                    title(ui, &t.table.title);
                    if let Some(s) = trace_view::table_ui(
                        ui,
                        &t.table,
                        current_row,
                        env.decimals,
                        env.lang,
                        playing,
                        step_tables.is_empty(),
                    ) {
                        jump = Some(s);
                    }
                });
                for table in step_tables {
                    ui.separator();
                    ui.vertical(|ui| {
                        title(ui, &table.title);
                        trace_view::table_ui(ui, table, None, env.decimals, env.lang, false, false);
                    });
                }
            });
        });
    jump
}

/// Explanation, pseudocode, variables and result of `step`, scrolling inside exactly the rest
/// of `ui` (a long value must not widen its panel for good).
fn trace_views_ui(ui: &mut egui::Ui, salt: &str, t: &Trace, step: usize, env: Env) {
    let rect = ui.available_rect_before_wrap();
    let mut trace_ui = ui.new_child(egui::UiBuilder::new().max_rect(rect));
    trace_ui.shrink_clip_rect(rect);
    ui.advance_cursor_after_rect(rect);
    let ui = &mut trace_ui;
    egui::ScrollArea::vertical()
        .id_salt(format!("{salt}-trace-scroll"))
        .show(ui, |ui| {
            ui.add_space(6.0);
            ui.label(egui::RichText::new(env.lang.pick("Explanation", "Erklärung")).strong());
            trace_view::explanation_ui(ui, t, step, env.lang, env.decimals);
            ui.add_space(6.0);
            ui.label(egui::RichText::new(env.lang.pick("Pseudocode", "Pseudocode")).strong());
            trace_view::pseudocode_ui(ui, t, step, env.lang);
            ui.add_space(6.0);
            ui.label(egui::RichText::new(env.lang.pick("Variables", "Variablen")).strong());
            trace_view::variables_in_ui(ui, t, step, env.decimals, Some(env.lang));
            if !t.summary.is_empty() {
                ui.add_space(6.0);
                ui.label(egui::RichText::new(env.lang.pick("Result", "Ergebnis")).strong());
                for m in &t.summary {
                    crate::notation::label(
                        ui,
                        &format!("• {}", m.render_with(env.lang, env.decimals)),
                        |t| t,
                    );
                }
            }
        });
}

/// [`presets_ui`] over a core's `(message key, input)` presets: sets `value` to the preset
/// chosen this frame; true when it did.
pub fn preset_picker<T: PartialEq + Clone>(
    ui: &mut egui::Ui,
    salt: &str,
    presets: &[(&str, T)],
    value: &mut T,
    lang: Lang,
) -> bool {
    let names: Vec<String> = presets
        .iter()
        .map(|(k, _)| cg_core::i18n::text(k, lang))
        .collect();
    let current = presets.iter().position(|(_, p)| p == value);
    match presets_ui(ui, salt, &names, current, lang).and_then(|i| presets.get(i)) {
        Some((_, p)) => {
            *value = p.clone();
            true
        }
        None => false,
    }
}

/// A preset picker showing the preset the input equals (`current`), or "own input" once the
/// student has changed it; returns the index chosen this frame.
pub fn presets_ui(
    ui: &mut egui::Ui,
    salt: &str,
    names: &[String],
    current: Option<usize>,
    lang: Lang,
) -> Option<usize> {
    let mut chosen = ui
        .data_mut(|d| {
            d.insert_temp(preset_count_id(), names.len());
            d.remove_temp::<usize>(preset_request_id())
        })
        .filter(|i| *i < names.len());
    let shown = current
        .and_then(|i| names.get(i))
        .map_or(lang.pick("own input", "eigene Eingabe"), String::as_str);
    egui::ComboBox::new(format!("{salt}-presets"), lang.pick("Presets", "Beispiele"))
        .selected_text(shown)
        // Room for a dozen presets without scrolling.
        .height(420.0)
        .show_ui(ui, |ui| {
            for (i, n) in names.iter().enumerate() {
                if ui.selectable_label(current == Some(i), n).clicked() {
                    chosen = Some(i);
                }
            }
        });
    chosen
}

fn preset_request_id() -> egui::Id {
    egui::Id::unique("presets-request")
}

fn preset_count_id() -> egui::Id {
    egui::Id::unique("presets-count")
}

/// Loads preset `i` of the presets picker drawn next, as if chosen in its menu (for tests and
/// scripted tours of every preset).
pub fn request_preset(ctx: &egui::Context, i: usize) {
    ctx.data_mut(|d| d.insert_temp(preset_request_id(), i));
}

/// How many presets the picker drawn last offered.
pub fn preset_count(ctx: &egui::Context) -> Option<usize> {
    ctx.data(|d| d.get_temp(preset_count_id()))
}

/// Bounds for a saved state: each records the field's name in `changed` when it had to change
/// a value (the app names them in its notice).
pub mod bounds {
    use cg_core::Rational;

    /// Keeps at most `max` items of `list`.
    pub fn len<T>(
        list: &mut Vec<T>,
        max: usize,
        field: &'static str,
        changed: &mut Vec<&'static str>,
    ) {
        if list.len() > max {
            list.truncate(max);
            changed.push(field);
        }
    }

    /// Gives `list` at least `min` items, else `fallback`.
    pub fn at_least<T>(
        list: &mut Vec<T>,
        min: usize,
        fallback: impl FnOnce() -> Vec<T>,
        field: &'static str,
        changed: &mut Vec<&'static str>,
    ) {
        if list.len() < min {
            *list = fallback();
            changed.push(field);
        }
    }

    /// Keeps `x` inside `lo..=hi`; a NaN or infinity becomes `default`.
    pub fn float(
        x: &mut f64,
        lo: f64,
        hi: f64,
        default: f64,
        field: &'static str,
        changed: &mut Vec<&'static str>,
    ) {
        let bounded = if x.is_finite() {
            x.clamp(lo, hi)
        } else {
            default
        };
        if bounded.to_bits() != x.to_bits() {
            *x = bounded;
            changed.push(field);
        }
    }

    /// [`float`] for an `f32` (exact: every `f32` is an `f64`).
    pub fn float32(
        x: &mut f32,
        lo: f32,
        hi: f32,
        default: f32,
        field: &'static str,
        changed: &mut Vec<&'static str>,
    ) {
        let mut wide = f64::from(*x);
        float(
            &mut wide,
            lo.into(),
            hi.into(),
            default.into(),
            field,
            changed,
        );
        *x = wide as f32;
    }

    /// Keeps an integer inside `lo..=hi`.
    pub fn int<T: Ord + Copy>(
        x: &mut T,
        lo: T,
        hi: T,
        field: &'static str,
        changed: &mut Vec<&'static str>,
    ) {
        let bounded = (*x).max(lo).min(hi);
        if bounded != *x {
            *x = bounded;
            changed.push(field);
        }
    }

    /// Keeps exact coordinates inside `±limit`.
    pub fn rationals<'a>(
        values: impl IntoIterator<Item = &'a mut Rational>,
        limit: i64,
        field: &'static str,
        changed: &mut Vec<&'static str>,
    ) {
        let (lo, hi) = (Rational::int(-limit), Rational::int(limit));
        let mut any = false;
        for r in values {
            let bounded = r.clone().max(lo.clone()).min(hi.clone());
            if bounded != *r {
                *r = bounded;
                any = true;
            }
        }
        if any {
            changed.push(field);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_address_names_a_panel_by_its_saved_name() {
        assert_eq!(PanelId::ClipLine.field_name(), "clip_line");
        assert_eq!(
            PanelId::from_field_name("clip-line"),
            Some(PanelId::ClipLine)
        );
        assert_eq!(
            PanelId::from_field_name("Scanline"),
            Some(PanelId::Scanline)
        );
        assert_eq!(PanelId::from_field_name("wtv"), Some(PanelId::Wtv));
        assert_eq!(PanelId::from_field_name(""), None);
        assert_eq!(PanelId::from_field_name("bresenhams"), None);
        // Every panel's name leads back to it; the saved state uses the same names.
        let saved = serde_json::to_value(Panels::default()).unwrap();
        for p in PanelId::ALL {
            assert_eq!(PanelId::from_field_name(p.field_name()), Some(p));
            assert!(saved.get(p.field_name()).is_some(), "{p:?}");
        }
    }

    #[test]
    fn the_registry_is_complete_and_in_course_order() {
        // Every panel once, every chapter named, sections in course order.
        for (i, a) in PanelId::ALL.iter().enumerate() {
            assert_eq!(a.info().id, *a);
            assert!(PanelId::ALL[i + 1..].iter().all(|b| b != a), "{a:?} twice");
            let (n, en, de) = a.chapter();
            assert!(
                n > 0 && !en.is_empty() && !de.is_empty(),
                "{a:?}: chapter {n}"
            );
        }
        let sections: Vec<&str> = PanelId::ALL.iter().map(|p| p.section()).collect();
        assert_eq!(
            sections,
            [
                "1.1", "1.2", "2", "3", "4", "4.1", "5", "6", "7.1", "7.1", "7.1", "7.2", "7.3",
                "7.4", "8", "9"
            ]
        );
        assert_eq!(PanelId::Pipeline.lessons().len(), 4);
        assert!(PanelId::Bresenham.lessons().is_empty());
        assert_eq!(PanelId::default(), PanelId::Bresenham);
        assert_eq!(PanelId::Wtv.title(Lang::En), "Window to viewport");
    }
}
