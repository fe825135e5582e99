//! Panel 7.4: scanline polygon fill with the edge table (ET) and the active edge table (AET).
//!
//! The polygon is edited on the pixel grid (click adds a vertex, drag moves one, right click
//! deletes one) or in the vertex list; the player walks the scanlines from bottom to top. The
//! canvas fills the rows up to the current one, marks the current scanline with its exact
//! intersections `s_x = x + k/Δy` and labels every edge by its ID; beside it the ET and the AET
//! of the current scanline, in the course's column order.

use super::shell::{CanvasView, Shell, SteppedPanel, algorithm};
use super::{Env, PanelId, presets_ui};
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use cg_core::i18n::text;
use cg_core::scanline::{
    self, ActiveEdge, Removal, Rule, ScanlineError, ScanlineFill, ScanlineInput, ScanlineRow,
};
use cg_core::{Lang, Message};
use egui_extras::{Column, TableBuilder};
use serde::{Deserialize, Serialize};

/// The largest coordinate the vertex fields accept.
const COORD_LIMIT: i64 = 500;

/// Colours given to new vertices in Gouraud mode, in turn.
const VERTEX_COLOURS: [[f64; 3]; 8] = [
    [0.9, 0.1, 0.1],
    [0.1, 0.75, 0.2],
    [0.15, 0.3, 0.95],
    [0.95, 0.85, 0.1],
    [0.1, 0.8, 0.85],
    [0.85, 0.2, 0.8],
    [1.0, 1.0, 1.0],
    [0.0, 0.0, 0.0],
];

/// The scanline fill panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct ScanlinePanel {
    /// Player, run, canvas (only the player is saved).
    #[serde(flatten)]
    pub shell: Shell<ScanlineAlgo>,
    /// The vertices `P1, P2, …`; the last edge runs back to `P1`.
    pub vertices: Vec<[i64; 2]>,
    /// False while a new polygon is being clicked in: nothing is filled until it is closed.
    pub closed: bool,
    /// Which pixels count as filled.
    pub rule: Rule,
    /// When the edges with `y_max = y` leave the AET (after drawing: the teaching mode).
    pub removal: Removal,
    /// Interpolate the vertex colours (Gouraud).
    pub gouraud: bool,
    /// One colour per vertex (kept in step with `vertices`), used when `gouraud` is on.
    pub colours: Vec<[f64; 3]>,
    /// The grid region shown, kept still while editing on the canvas.
    #[serde(skip)]
    bounds: Option<([f64; 2], [f64; 2])>,
    /// The vertex being dragged.
    #[serde(skip)]
    dragging: Option<usize>,
    /// Decimal places of shown decimals (from the app settings).
    #[serde(skip)]
    decimals: usize,
    /// The UI language (from the app settings), for the messages of invalid input.
    #[serde(skip)]
    lang: Lang,
    /// The width of a vertex in the list, as last drawn (a vertex never breaks across rows).
    #[serde(skip)]
    chip_width: f32,
}

impl Default for ScanlinePanel {
    fn default() -> Self {
        let input = ScanlineInput::default();
        let n = input.vertices.len();
        Self {
            shell: Shell::default(),
            vertices: input.vertices,
            closed: true,
            rule: input.rule,
            removal: input.removal,
            gouraud: false,
            colours: default_colours(n),
            bounds: None,
            dragging: None,
            decimals: 4,
            lang: Lang::De,
            chip_width: 180.0,
        }
    }
}

fn default_colours(n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|i| VERTEX_COLOURS[i % VERTEX_COLOURS.len()])
        .collect()
}

/// Subscript digits for a vertex or edge number: 12 → "₁₂".
fn sub(n: usize) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '0'..='9' => char::from_u32(0x2080 + (c as u32 - '0' as u32)).unwrap_or(c),
            _ => c,
        })
        .collect()
}

/// `s_x` as the course writes it and as a decimal: `2 + 2/6 ≈ 2.333`, `9 + 2/4 = 9.5`, `6`.
fn sx_label(a: &ActiveEdge, decimals: usize) -> String {
    let exact = a.sx_text();
    if a.k == 0 {
        return exact;
    }
    match a.sx.terminating_decimal(decimals.max(1)) {
        Some(d) => format!("{exact} = {d}"),
        None => format!(
            "{exact} ≈ {}",
            cg_core::trace::format_decimal(a.sx.to_f64(), decimals.clamp(1, 3))
        ),
    }
}

/// The distance from `p` to the segment `a b`.
fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (qx, qy) = (a[0] + t * dx, a[1] + t * dy);
    ((p[0] - qx).powi(2) + (p[1] - qy).powi(2)).sqrt()
}

fn to_f(p: [i64; 2]) -> [f64; 2] {
    [p[0] as f64, p[1] as f64]
}

/// What the user did to the polygon this frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Edit {
    /// A field, a setting or a button: stay on the step shown.
    Form,
    /// A preset or a new polygon: start at the first scanline.
    Restart,
    /// On the canvas: show the whole fill.
    Canvas,
}

algorithm! {
    /// The scanline fill of the core.
    ScanlineAlgo: ScanlineInput => ScanlineFill, ScanlineError;
    run: scanline::scanline
}

impl ScanlinePanel {
    /// The input of the core for the current settings.
    pub fn input(&self) -> ScanlineInput {
        ScanlineInput {
            vertices: self.vertices.clone(),
            rule: self.rule,
            removal: self.removal,
            colours: self.gouraud.then(|| self.colours.clone()),
        }
    }

    /// The current run, if the polygon is closed and valid.
    pub fn run(&self) -> Option<&ScanlineFill> {
        self.shell.memo.ok()
    }

    /// The screen position of grid point `p` in the last frame (for tests).
    pub fn screen_of(&self, p: [i64; 2]) -> Option<egui::Pos2> {
        self.shell.screen_of(to_f(p))
    }

    /// Loads preset `i` of the core: its polygon, its colours (which turn Gouraud on) and the
    /// teaching mode if it asks for it; the rule stays as chosen.
    pub fn load_preset(&mut self, i: usize) {
        let presets = scanline::presets();
        let Some((_, input)) = presets.get(i) else {
            return;
        };
        self.vertices.clone_from(&input.vertices);
        self.closed = true;
        if input.removal == Removal::AfterDrawing {
            self.removal = Removal::AfterDrawing;
        }
        match &input.colours {
            Some(c) => {
                self.colours.clone_from(c);
                self.gouraud = true;
            }
            None => self.colours = default_colours(self.vertices.len()),
        }
        self.bounds = None;
        self.shell.pending_step = Some(0);
    }

    /// Adds a vertex at `p`: appended while drawing a new polygon, else inserted into the
    /// nearest edge (with the mean colour of its ends).
    pub fn add_vertex(&mut self, p: [i64; 2]) {
        let n = self.vertices.len();
        if n >= Self::MAX_VERTICES {
            return;
        }
        if !self.closed || n < 2 {
            self.vertices.push(p);
            self.colours.push(VERTEX_COLOURS[n % VERTEX_COLOURS.len()]);
            return;
        }
        let q = to_f(p);
        let mut best = (f64::INFINITY, n - 1);
        for i in 0..n {
            let d = segment_distance(q, to_f(self.vertices[i]), to_f(self.vertices[(i + 1) % n]));
            if d < best.0 - 1e-9 {
                best = (d, i);
            }
        }
        let i = best.1;
        let (ca, cb) = (
            self.colours.get(i).copied().unwrap_or([1.0; 3]),
            self.colours.get((i + 1) % n).copied().unwrap_or([1.0; 3]),
        );
        self.vertices.insert(i + 1, p);
        let mean = [0, 1, 2].map(|c| f64::midpoint(ca[c], cb[c]));
        self.colours.insert((i + 1).min(self.colours.len()), mean);
    }

    /// Deletes vertex `i`.
    pub fn delete_vertex(&mut self, i: usize) {
        if i < self.vertices.len() {
            self.vertices.remove(i);
        }
        if i < self.colours.len() {
            self.colours.remove(i);
        }
    }

    /// Turns the polygon by 90° counter-clockwise about an integer point near its centre.
    fn rotate(&mut self) {
        let (Some(x0), Some(x1), Some(y0), Some(y1)) = (
            self.vertices.iter().map(|v| v[0]).min(),
            self.vertices.iter().map(|v| v[0]).max(),
            self.vertices.iter().map(|v| v[1]).min(),
            self.vertices.iter().map(|v| v[1]).max(),
        ) else {
            return;
        };
        let (cx, cy) = ((x0 + x1).div_euclid(2), (y0 + y1).div_euclid(2));
        for v in &mut self.vertices {
            *v = [cx - (v[1] - cy), cy + (v[0] - cx)];
        }
    }
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let before = (
            self.input(),
            self.closed,
            self.colours.clone(),
            self.gouraud,
        );
        let mut edit = None;
        ui.vertical(|ui| {
            ui.horizontal_wrapped(|ui| {
                ui.label(egui::RichText::new(lang.pick("Polygon", "Polygon")).strong());
                let mut delete = None;
                for i in 0..self.vertices.len() {
                    let n = i + 1;
                    // A vertex never breaks across rows.
                    if ui.available_rect_before_wrap().width() < self.chip_width {
                        ui.end_row();
                    }
                    let chip = ui.group(|ui| {
                        ui.spacing_mut().item_spacing.x = 4.0;
                        let name = ui.label(egui::RichText::new(format!("P{}", sub(n))).strong());
                        if self.gouraud
                            && let Some(c) = self.colours.get_mut(i)
                        {
                            let mut rgb = c.map(|v| v as f32);
                            if egui::color_picker::color_edit_button_rgb(ui, &mut rgb)
                                .labelled_by(name.id)
                                .on_hover_text(lang.pick("colour of the vertex", "Farbe des Eckpunkts"))
                                .changed()
                            {
                                *c = rgb.map(f64::from);
                            }
                        }
                        let v = &mut self.vertices[i];
                        for (axis, letter) in ["x", "y"].iter().enumerate() {
                            let l = ui.label(*letter);
                            ui.add(
                                egui::DragValue::new(&mut v[axis])
                                    .range(-COORD_LIMIT..=COORD_LIMIT)
                                    .speed(0.1),
                            )
                            .labelled_by(l.id);
                        }
                        if ui
                            .small_button("✖")
                            .on_hover_text(format!(
                                "{} P{n}",
                                lang.pick("Delete", "Lösche")
                            ))
                            .clicked()
                        {
                            delete = Some(i);
                        }
                    });
                    self.chip_width = chip.response.rect.width() + 8.0;
                }
                if let Some(i) = delete {
                    self.delete_vertex(i);
                }
                let room = self.vertices.len() < Self::MAX_VERTICES;
                if ui
                    .add_enabled(room, egui::Button::new(lang.pick("+ vertex", "+ Eckpunkt")))
                    .on_hover_text(lang.pick(
                        "add a vertex after the last one (or click on the grid)",
                        "Eckpunkt hinter dem letzten anfügen (oder auf das Raster klicken)",
                    ))
                    .on_disabled_hover_text(lang.pick(
                        "the panel takes at most 64 vertices",
                        "das Panel nimmt höchstens 64 Eckpunkte",
                    ))
                    .clicked()
                {
                    let last = self.vertices.last().copied().unwrap_or([0, 0]);
                    let p = [last[0] + 2, last[1]];
                    self.vertices.push(p);
                    let k = self.colours.len();
                    self.colours.push(VERTEX_COLOURS[k % VERTEX_COLOURS.len()]);
                }
                if !self.closed {
                    let can_close = self.vertices.len() >= 3;
                    if ui
                        .add_enabled(
                            can_close,
                            egui::Button::new(lang.pick("Close polygon", "Polygon schließen")),
                        )
                        .on_hover_text(lang.pick(
                            "join the last vertex to P₁ and fill (or click on P₁)",
                            "letzten Eckpunkt mit P₁ verbinden und füllen (oder auf P₁ klicken)",
                        ))
                        .clicked()
                    {
                        self.closed = true;
                        edit = Some(Edit::Restart);
                    }
                }
                if ui
                    .button(lang.pick("Clear", "Leeren"))
                    .on_hover_text(lang.pick(
                        "start a new polygon: click its vertices on the grid, then close it",
                        "neues Polygon: Eckpunkte auf das Raster klicken, dann schließen",
                    ))
                    .clicked()
                {
                    self.vertices.clear();
                    self.colours.clear();
                    self.closed = false;
                    edit = Some(Edit::Restart);
                }
                if ui
                    .button("⟲ 90°")
                    .on_hover_text(lang.pick(
                        "turn the polygon by 90° (with its colours): does the fill turn with it?",
                        "Polygon um 90° drehen (mit seinen Farben): dreht sich die Füllung mit?",
                    ))
                    .clicked()
                {
                    self.rotate();
                    self.bounds = None;
                }
            });
            ui.horizontal_wrapped(|ui| {
                ui.label(lang.pick("Rule:", "Regel:"));
                ui.radio_value(
                    &mut self.rule,
                    Rule::HalfOpen,
                    lang.pick("half-open", "halboffen"),
                )
                .on_hover_text(lang.pick(
                    "the course's rule ⌈s_l⌉ … ⌈s_r⌉ − 1: pixels on left and bottom edges are set, on right and top edges not",
                    "die Regel des Kurses ⌈s_l⌉ … ⌈s_r⌉ − 1: Pixel auf linken und unteren Kanten werden gesetzt, auf rechten und oberen nicht",
                ));
                ui.radio_value(
                    &mut self.rule,
                    Rule::Closed,
                    lang.pick("closed", "geschlossen"),
                )
                .on_hover_text(lang.pick(
                    "every pixel inside or on the boundary: ⌈s_l⌉ … ⌊s_r⌋, plus the top vertices and the horizontal edges",
                    "jedes Pixel innen oder auf dem Rand: ⌈s_l⌉ … ⌊s_r⌋, dazu die oberen Endpunkte und die waagerechten Kanten",
                ));
                ui.add_space(10.0);
                let mut after = self.removal == Removal::AfterDrawing;
                if ui
                    .checkbox(
                        &mut after,
                        lang.pick("remove after drawing (teaching mode)", "nach dem Zeichnen entfernen (Lehrmodus)"),
                    )
                    .on_hover_text(lang.pick(
                        "the wrong loop order of some notes: edges with y_max = y stay in the AET while y is drawn; the canvas marks what goes wrong",
                        "die falsche Reihenfolge mancher Skripte: Kanten mit y_max = y bleiben beim Zeichnen von y in der AET; die Zeichnung markiert, was schiefgeht",
                    ))
                    .changed()
                {
                    self.removal = if after {
                        Removal::AfterDrawing
                    } else {
                        Removal::BeforeDrawing
                    };
                }
                ui.add_space(10.0);
                ui.checkbox(
                    &mut self.gouraud,
                    lang.pick("Gouraud colours", "Gouraud-Farben"),
                )
                .on_hover_text(lang.pick(
                    "interpolate the colours along the edges, then along each scanline",
                    "Farben entlang der Kanten, dann entlang jeder Scanline interpolieren",
                ));
                ui.add_space(10.0);
                let presets = scanline::presets();
                let names: Vec<String> = presets.iter().map(|(k, _)| text(k, lang)).collect();
                // A preset is current while the polygon is its polygon (and, with Gouraud,
                // its colours when it has them).
                let current = presets.iter().position(|(_, p)| {
                    p.vertices == self.vertices
                        && self.closed
                        && p.colours.as_ref().is_none_or(|c| !self.gouraud || *c == self.colours)
                });
                if let Some(i) = presets_ui(ui, "scanline", &names, current, lang) {
                    self.load_preset(i);
                    edit = Some(Edit::Restart);
                }
            });
        });
        let after = (
            self.input(),
            self.closed,
            self.colours.clone(),
            self.gouraud,
        );
        if after != before {
            let edit = edit.unwrap_or(Edit::Form);
            self.changed(edit);
        }
    }

    /// After an edit: recompute, pick the step to show, refit the grid when needed.
    fn changed(&mut self, edit: Edit) {
        if edit == Edit::Restart {
            self.bounds = None;
        }
        let _ = SteppedPanel::refresh(self, self.lang);
        match edit {
            Edit::Restart => self.shell.pending_step = Some(0),
            Edit::Canvas => {
                self.shell.pending_step = self.run().map(|r| r.trace.steps.len().saturating_sub(1));
            }
            Edit::Form => {}
        }
        // A vertex typed outside the grid shown: fit the grid again (not while dragging).
        if self.dragging.is_none()
            && let Some((lo, hi)) = self.bounds
            && self.vertices.iter().any(|v| {
                (v[0] as f64) < lo[0]
                    || (v[0] as f64) > hi[0]
                    || (v[1] as f64) < lo[1]
                    || (v[1] as f64) > hi[1]
            })
        {
            self.bounds = None;
        }
    }

    fn fit_bounds(&self) -> ([f64; 2], [f64; 2]) {
        let xs = self.vertices.iter().map(|v| v[0]);
        let ys = self.vertices.iter().map(|v| v[1]);
        let (mut lo, mut hi) = match (xs.clone().min(), xs.max(), ys.clone().min(), ys.max()) {
            (Some(x0), Some(x1), Some(y0), Some(y1)) => {
                ([x0 as f64, y0 as f64], [x1 as f64, y1 as f64])
            }
            _ => ([0.0, 0.0], [16.0, 12.0]),
        };
        // At least a 13 × 10 grid, one cell of margin.
        for (axis, min_span) in [(0, 12.0), (1, 9.0)] {
            let span = hi[axis] - lo[axis];
            if span < min_span {
                let pad = (min_span - span) / 2.0;
                lo[axis] -= pad.floor();
                hi[axis] += pad.ceil();
            }
            lo[axis] -= 1.0;
            hi[axis] += 1.0;
        }
        (lo, hi)
    }

    /// The central region: the canvas, and the ET and AET beside or below it.
    fn central_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let full = ui.available_rect_before_wrap();
        let run = self.shell.memo.ok_arc();
        let side = full.width() >= 860.0;
        let (canvas_rect, tables_rect) = if side {
            let w = 390.0f32.min(full.width() * 0.45);
            let (c, t) = full.split_left_right_at_x(full.max.x - w);
            (c, t.shrink2(egui::vec2(6.0, 0.0)))
        } else {
            // Title, header, the rows, and the lines under the tables (legend, dropped edges;
            // spans).
            let want = run.as_ref().map_or(0.0, |r| {
                let (aet, removed) = r
                    .rows
                    .get(step)
                    .map_or((0, 0), |row| (row.aet.len(), row.removed.len()));
                let et = r.edge_table.len() as f32 + 1.0 + 0.85 * r.dropped.len() as f32;
                let aet = (aet.max(1) + usize::from(removed > 0)) as f32 + 1.0;
                let line = ui.text_style_height(&egui::TextStyle::Monospace) + 4.0;
                30.0 + line * (1.0 + et.max(aet)) + 14.0
            });
            // The canvas keeps its minimum height; the tables scroll in what is left.
            let h = want
                .min(full.height() * 0.42)
                .min((full.height() - super::MIN_CANVAS.y).max(0.0));
            let (c, t) = full.split_top_bottom_at_y(full.max.y - h);
            (c, t.shrink2(egui::vec2(0.0, 2.0)))
        };
        let mut canvas_ui = ui.new_child(egui::UiBuilder::new().max_rect(canvas_rect));
        self.canvas_ui(&mut canvas_ui, canvas_rect, step, lang);
        if let Some(r) = run
            && tables_rect.height() > 20.0
        {
            let mut t = ui.new_child(
                egui::UiBuilder::new()
                    .max_rect(tables_rect)
                    .layout(egui::Layout::top_down(egui::Align::Min)),
            );
            egui::ScrollArea::both()
                .id_salt("scanline-tables")
                .auto_shrink([false, false])
                .show(&mut t, |ui| {
                    if side {
                        self.tables_ui(ui, &r, step, lang, true);
                    } else {
                        ui.horizontal_top(|ui| self.tables_ui(ui, &r, step, lang, false));
                    }
                });
        }
        ui.advance_cursor_after_rect(full);
    }

    /// The ET, the dropped edges, the AET of the current scanline and (beside the canvas) the
    /// events of the scanline.
    fn tables_ui(
        &self,
        ui: &mut egui::Ui,
        run: &ScanlineFill,
        step: usize,
        lang: Lang,
        with_events: bool,
    ) {
        let Some(row) = run.rows.get(step) else {
            return;
        };
        ui.vertical(|ui| {
            ui.label(
                egui::RichText::new(lang.pick("Edge table (ET)", "Kantentabelle (ET)")).strong(),
            )
            .on_hover_text(lang.pick(
                "sorted by (y_min, x, Δx/Δy); highlighted: in the AET at this scanline",
                "sortiert nach (y_min, x, Δx/Δy); hervorgehoben: in der AET dieser Scanline",
            ));
            et_table_ui(ui, run, row, lang);
            for d in &run.dropped {
                ui.label(
                    egui::RichText::new(format!(
                        "{} {}: ({}, {}) – ({}, {}), Δy = 0 → {}",
                        lang.pick("Edge", "Kante"),
                        d.id,
                        d.from[0],
                        d.from[1],
                        d.to[0],
                        d.to[1],
                        lang.pick("dropped", "verworfen")
                    ))
                    .small()
                    .weak(),
                );
            }
        });
        if with_events {
            ui.add_space(6.0);
        } else {
            ui.separator();
        }
        ui.vertical(|ui| {
            ui.label(
                egui::RichText::new(format!(
                    "{} y = {}",
                    lang.pick("AET at", "AET bei"),
                    row.y
                ))
                .strong(),
            )
            .on_hover_text(lang.pick(
                "after taking in and removing, sorted by s_x; pairs (l, r) fill ⌈s_l⌉ … p_x(r)",
                "nach Aufnehmen und Entfernen, nach s_x sortiert; Paare (l, r) füllen ⌈s_l⌉ … p_x(r)",
            ));
            aet_table_ui(ui, run, row, self.decimals, lang, with_events);
        });
        if with_events {
            ui.add_space(6.0);
            ui.label(
                egui::RichText::new(format!(
                    "{} y = {}",
                    lang.pick("Step by step:", "Schritt für Schritt:"),
                    row.y
                ))
                .strong(),
            );
            events_ui(ui, &run.events(step), lang);
        }
    }
    fn canvas_ui(&mut self, ui: &mut egui::Ui, rect: egui::Rect, step: usize, lang: Lang) {
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let ppp = ui.ctx().pixels_per_point();
        let size = [rect.width() * ppp, rect.height() * ppp];
        let (lo, hi) = if let Some(b) = self.bounds {
            b
        } else {
            let b = self.fit_bounds();
            self.bounds = Some(b);
            b
        };
        // Room for the coordinates at the left and the bottom, and for the legend lines at the
        // top (the scanline; the teaching mode; Gouraud).
        let legend_lines = if self.closed {
            1 + usize::from(self.removal == Removal::AfterDrawing) + usize::from(self.gouraud)
        } else {
            0
        };
        let top = (17.0 * legend_lines as f32 + 8.0) * ppp;
        let view = View::fit(
            [lo[0] - 0.5, lo[1] - 0.5],
            [hi[0] + 0.5, hi[1] + 0.5],
            [size[0] - 26.0 * ppp, size[1] - 18.0 * ppp - top],
            14.0 * ppp,
            false,
        )
        .offset_px(26.0 * ppp, top);
        self.shell.last_view = Some(CanvasView { rect, view, ppp });
        let to_model = |pos: egui::Pos2| {
            view.from_px([(pos.x - rect.min.x) * ppp, (pos.y - rect.min.y) * ppp])
        };
        let to_screen = |p: [f64; 2]| {
            let px = view.to_px(p);
            egui::pos2(rect.min.x + px[0] / ppp, rect.min.y + px[1] / ppp)
        };
        let snap = |pos: egui::Pos2| {
            let m = to_model(pos);
            [
                (m[0].round() as i64).clamp(-COORD_LIMIT, COORD_LIMIT),
                (m[1].round() as i64).clamp(-COORD_LIMIT, COORD_LIMIT),
            ]
        };
        let verts = self.vertices.clone();
        let near = |pos: egui::Pos2| -> Option<usize> {
            let mut best = None;
            let mut best_d = 12.0f32;
            for (i, v) in verts.iter().enumerate() {
                let d = to_screen(to_f(*v)).distance(pos);
                if d < best_d {
                    best_d = d;
                    best = Some(i);
                }
            }
            best
        };

        let mut edit = None;
        if response.drag_started()
            && let Some(pos) = ui.input(|i| i.pointer.press_origin())
        {
            self.dragging = near(pos);
        }
        if response.dragged()
            && let (Some(i), Some(pos)) = (self.dragging, response.interact_pointer_pos())
        {
            let p = snap(pos);
            if self.vertices.get(i).is_some_and(|v| *v != p) {
                self.vertices[i] = p;
                edit = Some(Edit::Canvas);
            }
        }
        if response.drag_stopped() {
            self.dragging = None;
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            match near(pos) {
                Some(0) if !self.closed && self.vertices.len() >= 3 => {
                    self.closed = true;
                    edit = Some(Edit::Restart);
                }
                Some(_) => {}
                None => {
                    self.add_vertex(snap(pos));
                    edit = Some(Edit::Canvas);
                }
            }
        }
        if response.secondary_clicked()
            && let Some(i) = response.interact_pointer_pos().and_then(near)
        {
            self.delete_vertex(i);
            edit = Some(Edit::Canvas);
        }
        if let Some(e) = edit {
            self.changed(e);
            if e == Edit::Restart {
                // Keep the grid where the polygon was clicked in.
                self.bounds = Some((lo, hi));
            }
        }
        let hover = ui
            .input(|i| i.pointer.hover_pos())
            .filter(|p| rect.contains(*p));
        if response.hovered() {
            if self.dragging.is_some() {
                ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
            } else if hover.and_then(near).is_some() {
                ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
            } else {
                ui.ctx().set_cursor_icon(egui::CursorIcon::Crosshair);
            }
        }

        let dark = ui.visuals().dark_mode;
        let run = self.shell.memo.ok_arc();
        let input = self.input();
        let key = hash_of(
            &(&input, self.closed, step, dark, lang, lo, hi, self.decimals),
            4,
        );
        let scene = Scene {
            view: &view,
            run: run.as_deref(),
            step,
            vertices: &self.vertices,
            colours: self.gouraud.then_some(self.colours.as_slice()),
            closed: self.closed,
            dark,
            lang,
            decimals: self.decimals,
            top,
        };
        self.shell.canvas.show(ui, rect, key, |p| draw(p, &scene));
        if let Some(pos) = hover
            && self.dragging.is_none()
        {
            let [x, y] = snap(pos);
            let set = run
                .as_deref()
                .and_then(|r| r.row(y))
                .is_some_and(|row| row.spans.iter().any(|s| s[0] <= x && x <= s[1]));
            let state = if set {
                lang.pick("set", "gesetzt")
            } else {
                lang.pick("not set", "nicht gesetzt")
            };
            response.on_hover_text_at_pointer(format!("({x}, {y}): {state}"));
        }
    }
}

/// How an ET row stands at the current scanline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum EdgeState {
    /// `y < y_min`: still in the ET.
    Waiting,
    /// Taken into the AET at this scanline.
    New,
    /// In the AET.
    Active,
    /// Removed at this scanline.
    Removed,
    /// Removed earlier.
    Done,
}

fn edge_state(row: &ScanlineRow, id: usize, y_min: i64) -> EdgeState {
    let in_aet = row.aet.iter().any(|a| a.id == id);
    if row.taken_in.contains(&id) && in_aet {
        EdgeState::New
    } else if in_aet {
        EdgeState::Active
    } else if row.removed.contains(&id) {
        EdgeState::Removed
    } else if row.y < y_min {
        EdgeState::Waiting
    } else {
        EdgeState::Done
    }
}

fn highlight(ui: &egui::Ui) -> egui::Color32 {
    if ui.visuals().dark_mode {
        egui::Color32::from_rgb(70, 62, 20)
    } else {
        egui::Color32::from_rgb(255, 240, 170)
    }
}

/// One row of a [`simple_table`].
struct TableRow {
    /// The cells, one per column.
    cells: Vec<String>,
    /// The row's background, if highlighted.
    fill: Option<egui::Color32>,
    /// Greyed out.
    muted: bool,
    /// What hovering the row explains.
    hover: Option<String>,
    /// Shown in the error colour (an entry the teaching mode keeps too long).
    warn: bool,
}

/// A small table of text cells in the course's column order, the header first.
fn simple_table(ui: &mut egui::Ui, id: &str, header: &[&str], rows: &[TableRow]) {
    let row_height = ui.text_style_height(&egui::TextStyle::Monospace) + 4.0;
    ui.push_id(id, |ui| {
        ui.spacing_mut().item_spacing.x = 6.0;
        let mut builder = TableBuilder::new(ui)
            .striped(false)
            .resizable(false)
            .vscroll(false)
            .sense(egui::Sense::hover())
            .cell_layout(egui::Layout::right_to_left(egui::Align::Center));
        for _ in header {
            builder = builder.column(Column::auto().at_least(18.0));
        }
        builder
            .header(row_height + 2.0, |mut h| {
                for c in header {
                    h.col(|ui| {
                        ui.add(egui::Label::new(egui::RichText::new(*c).strong()).extend());
                    });
                }
            })
            .body(|mut body| {
                for r in rows {
                    body.row(row_height, |mut row| {
                        for cell in &r.cells {
                            row.col(|ui| {
                                if let Some(f) = r.fill {
                                    ui.painter().rect_filled(
                                        ui.max_rect().expand2(egui::vec2(3.0, 1.0)),
                                        0.0,
                                        f,
                                    );
                                }
                                let t = egui::RichText::new(cell).monospace();
                                let t = if r.warn {
                                    t.strong().color(ui.visuals().error_fg_color)
                                } else if r.muted {
                                    t.weak()
                                } else if r.fill.is_some() {
                                    t.strong()
                                } else {
                                    t
                                };
                                ui.add(egui::Label::new(t).selectable(false).extend());
                            });
                        }
                        if let Some(h) = &r.hover {
                            row.response().on_hover_text(h);
                        }
                    });
                }
            });
    });
}

/// A colour swatch and its meaning, for a table's legend.
fn swatch(ui: &mut egui::Ui, colour: egui::Color32, meaning: &str) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(11.0, 11.0), egui::Sense::hover());
    ui.painter().rect_filled(rect, 2.0, colour);
    ui.painter().rect_stroke(
        rect,
        2.0,
        egui::Stroke::new(1.0, ui.visuals().weak_text_color()),
        egui::StrokeKind::Inside,
    );
    ui.label(egui::RichText::new(meaning).small());
}

fn new_colour(ui: &egui::Ui) -> egui::Color32 {
    if ui.visuals().dark_mode {
        egui::Color32::from_rgb(30, 70, 45)
    } else {
        egui::Color32::from_rgb(200, 240, 205)
    }
}

fn et_table_ui(ui: &mut egui::Ui, run: &ScanlineFill, row: &ScanlineRow, lang: Lang) {
    let hl = highlight(ui);
    let new = new_colour(ui);
    let y = row.y;
    let rows: Vec<TableRow> = run
        .edge_table
        .iter()
        .map(|e| {
            let state = edge_state(row, e.id, e.y_min);
            let hover = match state {
                EdgeState::Waiting => format!(
                    "{} y_min = {} > y = {y}",
                    lang.pick("still in the ET:", "noch in der ET:"),
                    e.y_min
                ),
                EdgeState::New => format!(
                    "{} y_min = y = {y}",
                    lang.pick("taken into the AET now:", "jetzt in die AET übernommen:"),
                ),
                EdgeState::Active => format!(
                    "{} y_min ≤ y = {y} < y_max = {}",
                    lang.pick("in the AET:", "in der AET:"),
                    e.y_max
                ),
                EdgeState::Removed => format!(
                    "{} y_max = y = {y}",
                    lang.pick("removed now:", "jetzt entfernt:"),
                ),
                EdgeState::Done => format!(
                    "{} y_max = {} < y = {y}",
                    lang.pick("done:", "fertig:"),
                    e.y_max
                ),
            };
            TableRow {
                cells: vec![
                    e.id.to_string(),
                    e.x.to_string(),
                    e.k.to_string(),
                    e.y_min.to_string(),
                    e.y_max.to_string(),
                    e.dx.to_string(),
                    e.rx.to_string(),
                    e.dy.to_string(),
                ],
                fill: match state {
                    EdgeState::New => Some(new),
                    EdgeState::Active => Some(hl),
                    _ => None,
                },
                muted: matches!(state, EdgeState::Removed | EdgeState::Done),
                hover: Some(hover),
                warn: false,
            }
        })
        .collect();
    simple_table(
        ui,
        "scanline-et",
        &["ID", "x", "k", "y_min", "y_max", "dx", "rx", "Δy"],
        &rows,
    );
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 4.0;
        swatch(ui, new, lang.pick("taken in", "aufgenommen"));
        ui.add_space(4.0);
        swatch(ui, hl, lang.pick("in the AET", "in der AET"));
        ui.add_space(4.0);
        ui.label(
            egui::RichText::new(lang.pick("grey: done", "grau: fertig"))
                .small()
                .weak(),
        );
    });
}

/// The AET of `row`; `with_pairs` adds a column naming each entry's pair and end (the tint
/// shows the pairs anyway, the hover text explains).
fn aet_table_ui(
    ui: &mut egui::Ui,
    run: &ScanlineFill,
    row: &ScanlineRow,
    decimals: usize,
    lang: Lang,
    with_pairs: bool,
) {
    if row.aet.is_empty() {
        ui.label(egui::RichText::new(lang.pick("(empty)", "(leer)")).weak());
    }
    let tints = if ui.visuals().dark_mode {
        [
            egui::Color32::from_rgb(70, 62, 20),
            egui::Color32::from_rgb(40, 55, 80),
        ]
    } else {
        [
            egui::Color32::from_rgb(255, 240, 170),
            egui::Color32::from_rgb(215, 230, 250),
        ]
    };
    let after = run.input.removal == Removal::AfterDrawing;
    let mut rows: Vec<TableRow> = row
        .aet
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let paired = a.px.is_some();
            let (end, hover) = if !paired {
                (
                    "—".to_string(),
                    lang.pick(
                        "an odd number of intersections: no partner",
                        "ungerade Anzahl von Schnittpunkten: kein Partner",
                    )
                    .to_string(),
                )
            } else if i % 2 == 0 {
                (
                    format!("{} l", i / 2 + 1),
                    format!(
                        "{} {}: p_x = ⌈s_x⌉",
                        lang.pick("left end of pair", "linkes Ende von Paar"),
                        i / 2 + 1
                    ),
                )
            } else {
                let rule = match run.input.rule {
                    Rule::HalfOpen => "⌈s_x⌉ − 1",
                    Rule::Closed => "⌊s_x⌋",
                };
                (
                    format!("{} r", i / 2 + 1),
                    format!(
                        "{} {}: p_x = {rule}",
                        lang.pick("right end of pair", "rechtes Ende von Paar"),
                        i / 2 + 1
                    ),
                )
            };
            let late = after && row.removed.contains(&a.id);
            let hover = if late {
                format!(
                    "{hover}; {}",
                    lang.pick(
                        "y_max = y: should have been removed before drawing",
                        "y_max = y: hätte vor dem Zeichnen entfernt werden müssen"
                    )
                )
            } else {
                hover
            };
            let hover = format!("s_x = {}; {hover}", sx_label(a, decimals));
            TableRow {
                cells: vec![
                    a.id.to_string(),
                    a.x.to_string(),
                    a.k.to_string(),
                    // A space keeps the exact s_x clear of k, both right-aligned. Beside the
                    // canvas there is room for the decimal too; below it, it is in the hover.
                    if with_pairs {
                        format!(" {}", sx_label(a, decimals))
                    } else {
                        format!(" {}", a.sx_text())
                    },
                    a.px.map_or_else(|| "—".to_string(), |p| p.to_string()),
                    if late { format!("{end} !") } else { end },
                ],
                fill: paired.then_some(tints[(i / 2) % 2]),
                muted: false,
                hover: Some(hover),
                warn: late,
            }
        })
        .collect();
    if !with_pairs {
        for r in &mut rows {
            r.cells.truncate(5);
        }
    }
    let mut header = vec!["ID", "x", "k", "s_x = x + k/Δy", "p_x"];
    if with_pairs {
        header.push(lang.pick("pair", "Paar"));
    }
    if !rows.is_empty() {
        simple_table(ui, "scanline-aet", &header, &rows);
    }
    if !after && !row.removed.is_empty() {
        let ids: Vec<String> = row.removed.iter().map(ToString::to_string).collect();
        ui.label(
            egui::RichText::new(format!(
                "{} {} (y_max = {})",
                lang.pick("removed before drawing:", "vor dem Zeichnen entfernt:"),
                ids.join(", "),
                row.y
            ))
            .weak(),
        )
        .on_hover_text(lang.pick(
            "their top vertex is the bottom end of the next edge: it counts once",
            "ihr oberer Endpunkt ist das untere Ende der nächsten Kante: er zählt einmal",
        ));
    }
    let spans: Vec<String> = row
        .spans
        .iter()
        .map(|[a, b]| {
            if a == b {
                format!("[{a}]")
            } else {
                format!("[{a}, {b}]")
            }
        })
        .collect();
    ui.label(format!(
        "{} {}  ({} {})",
        lang.pick("spans:", "Spans:"),
        if spans.is_empty() {
            "—".to_string()
        } else {
            spans.join(" ")
        },
        row.pixel_count(),
        lang.pick("pixels", "Pixel")
    ));
}

fn events_ui(ui: &mut egui::Ui, events: &[(usize, Message)], lang: Lang) {
    egui::Grid::new("scanline-events")
        .num_columns(2)
        .spacing([6.0, 3.0])
        .striped(true)
        .show(ui, |ui| {
            for (line, m) in events {
                ui.label(
                    egui::RichText::new(format!("{:>2}", line + 1))
                        .monospace()
                        .weak(),
                );
                ui.add(egui::Label::new(m.render(lang)).wrap());
                ui.end_row();
            }
        });
}

/// Everything the canvas shows.
struct Scene<'a> {
    view: &'a View,
    run: Option<&'a ScanlineFill>,
    step: usize,
    vertices: &'a [[i64; 2]],
    colours: Option<&'a [[f64; 3]]>,
    closed: bool,
    dark: bool,
    lang: Lang,
    decimals: usize,
    /// Pixmap rows kept free at the top for the legend.
    top: f32,
}

fn rgb_colour(c: [f64; 3]) -> tiny_skia::Color {
    let u = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    tiny_skia::Color::from_rgba8(u(c[0]), u(c[1]), u(c[2]), 255)
}

fn overlaps(a: [f32; 4], b: [f32; 4]) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// The box of a label drawn with [`Painter::label`] at `pos` (left aligned).
fn label_rect(p: &Painter, pos: [f32; 2], s: &str, size: f32) -> [f32; 4] {
    let w = p.text_width(s, size);
    let h = size * p.ppp * 1.35;
    let pad = 3.0 * p.ppp;
    [
        pos[0] - pad,
        pos[1] - h / 2.0,
        pos[0] + w + pad,
        pos[1] + h / 2.0,
    ]
}

/// Keeps a left-aligned label of width `w` inside the pixmap.
fn clamp_x(p: &Painter, x: f32, w: f32) -> f32 {
    x.min(p.width() - w - 6.0 * p.ppp).max(30.0 * p.ppp)
}

/// Where the vertex names go: outward from the centre if that is free, else above, below,
/// right or left of the vertex; kept inside the pixmap; left anchors. `placed` gains them.
fn vertex_labels(
    p: &Painter,
    pts: &[[f32; 2]],
    vertices: &[[i64; 2]],
    centroid: [f32; 2],
    placed: &mut Vec<[f32; 4]>,
) -> Vec<([f32; 2], String)> {
    let size = 11.0;
    let mut out = Vec::with_capacity(pts.len());
    for (i, (q, v)) in pts.iter().zip(vertices).enumerate() {
        let (dx, dy) = (q[0] - centroid[0], q[1] - centroid[1]);
        let len = (dx * dx + dy * dy).sqrt().max(1e-3);
        let (ux, uy) = (dx / len, dy / len);
        let t = format!("P{} ({}, {})", sub(i + 1), v[0], v[1]);
        let w = p.text_width(&t, size);
        let gap = 15.0 * p.ppp;
        let outward = {
            let at = [q[0] + ux * gap, q[1] + uy * gap];
            let x = if ux < -0.35 {
                at[0] - w
            } else if ux > 0.35 {
                at[0]
            } else {
                at[0] - w / 2.0
            };
            [x, at[1]]
        };
        let candidates = [
            outward,
            [q[0] - w / 2.0, q[1] - gap],
            [q[0] - w / 2.0, q[1] + gap],
            [q[0] + gap, q[1]],
            [q[0] - gap - w, q[1]],
        ];
        let fit = |c: [f32; 2]| {
            [
                clamp_x(p, c[0], w),
                crate::canvas::fit_within(c[1], 10.0 * p.ppp, p.height() - 10.0 * p.ppp),
            ]
        };
        let pos = candidates
            .into_iter()
            .map(fit)
            .find(|c| {
                let r = label_rect(p, *c, &t, size);
                !placed.iter().any(|o| overlaps(*o, r))
            })
            .unwrap_or_else(|| fit(outward));
        placed.push(label_rect(p, pos, &t, size));
        out.push((pos, t));
    }
    out
}
fn draw(p: &mut Painter, s: &Scene) {
    let pal = Palette::new(s.dark);
    let view = s.view;
    let lang = s.lang;
    let cell = view.scale as f32;
    let band_left = 26.0 * p.ppp;
    let band_bottom = 18.0 * p.ppp;
    let top_left = view.from_px([band_left, s.top]);
    let bottom_right = view.from_px([p.width(), p.height() - band_bottom]);
    let x_lo = (top_left[0] + 0.5).ceil() as i64;
    let x_hi = (bottom_right[0] - 0.5).floor() as i64;
    let y_lo = (bottom_right[1] + 0.5).ceil() as i64;
    let y_hi = (top_left[1] - 0.5).floor() as i64;
    let cell_rect = |x: i64, y: i64| {
        (
            view.to_px([x as f64 - 0.5, y as f64 - 0.5]),
            view.to_px([x as f64 + 0.5, y as f64 + 0.5]),
        )
    };
    let row = s.run.and_then(|r| r.rows.get(s.step));
    let current_y = row.map(|r| r.y);

    // The pixels set so far: the rows below the current one, then the current one.
    if let Some(r) = s.run {
        for (i, rw) in r.rows.iter().enumerate().take(s.step + 1) {
            if rw.y < y_lo - 1 || rw.y > y_hi + 1 {
                continue;
            }
            let is_current = i == s.step;
            for &[a, b] in &rw.spans {
                for x in a.max(x_lo - 1)..=b.min(x_hi + 1) {
                    let (c0, c1) = cell_rect(x, rw.y);
                    let colour = match (s.colours.is_some(), is_current) {
                        (true, _) => r.colour_at(x, rw.y).map_or(pal.accent, rgb_colour),
                        (false, true) => with_alpha(pal.current, 0.9),
                        (false, false) => with_alpha(pal.accent, 0.55),
                    };
                    p.rect(c0, c1, colour);
                }
            }
            if is_current && s.colours.is_some() {
                for &[a, b] in &rw.spans {
                    let (c0, _) = cell_rect(a, rw.y);
                    let (_, c1) = cell_rect(b, rw.y);
                    p.rect_outline(c0, c1, pal.current, 2.5);
                }
            }
            // The teaching mode: what the correct order would set differently.
            if let Some(d) = &rw.difference {
                for &[a, b] in &d.missing {
                    for x in a.max(x_lo - 1)..=b.min(x_hi + 1) {
                        let (c0, c1) = cell_rect(x, rw.y);
                        p.rect(c0, c1, with_alpha(pal.ideal, 0.18));
                        let inset = 3.0 * p.ppp;
                        p.rect_outline(
                            [c0[0] + inset, c0[1] - inset],
                            [c1[0] - inset, c1[1] + inset],
                            pal.ideal,
                            1.5,
                        );
                    }
                }
                for &[a, b] in &d.extra {
                    for x in a.max(x_lo - 1)..=b.min(x_hi + 1) {
                        let (c0, c1) = cell_rect(x, rw.y);
                        p.line(c0, c1, pal.ideal, 2.0, None);
                        p.line([c0[0], c1[1]], [c1[0], c0[1]], pal.ideal, 2.0, None);
                    }
                }
            }
        }
    }

    // The current scanline as a band.
    if let Some(y) = current_y {
        let a = view.to_px([x_lo as f64 - 0.5, y as f64 - 0.5]);
        let b = view.to_px([x_hi as f64 + 0.5, y as f64 + 0.5]);
        p.rect(a, b, with_alpha(pal.current, 0.12));
    }

    // Grid lines on the cell borders, pixel centres, coordinates.
    if cell >= 4.0 * p.ppp {
        for x in x_lo..=x_hi + 1 {
            let a = view.to_px([x as f64 - 0.5, y_lo as f64 - 0.5]);
            let b = view.to_px([x as f64 - 0.5, y_hi as f64 + 0.5]);
            p.line(a, b, pal.grid, 1.0, None);
        }
        for y in y_lo..=y_hi + 1 {
            let a = view.to_px([x_lo as f64 - 0.5, y as f64 - 0.5]);
            let b = view.to_px([x_hi as f64 + 0.5, y as f64 - 0.5]);
            p.line(a, b, pal.grid, 1.0, None);
        }
    }
    if cell >= 12.0 * p.ppp {
        for x in x_lo..=x_hi {
            for y in y_lo..=y_hi {
                p.disc(
                    view.to_px([x as f64, y as f64]),
                    1.2,
                    with_alpha(pal.axis, 0.6),
                );
            }
        }
    }
    let every = [1, 2, 5, 10, 20, 50, 100]
        .into_iter()
        .find(|e| cell * *e as f32 >= 16.0 * p.ppp)
        .unwrap_or(200);
    let label_size = 11.0_f32.min(cell / p.ppp * 0.55).max(8.0);
    // Label boxes drawn so far, for the labels placed later to keep clear of.
    let mut placed: Vec<[f32; 4]> = Vec::new();
    let flagged: Vec<i64> = s
        .run
        .map(|r| r.differences.iter().map(|d| d.y).collect())
        .unwrap_or_default();
    for x in x_lo..=x_hi {
        if x % every == 0 {
            let at = view.to_px([x as f64, y_lo as f64 - 0.5]);
            p.text(
                [at[0], at[1] + 9.0 * p.ppp],
                &x.to_string(),
                label_size,
                pal.muted,
                Align::Center,
            );
        }
    }
    for y in y_lo..=y_hi {
        let at = view.to_px([x_lo as f64 - 0.5, y as f64]);
        let pos = [at[0] - 5.0 * p.ppp, at[1]];
        if Some(y) == current_y {
            let t = y.to_string();
            let w = p.text_width(&t, label_size + 1.0);
            p.label(
                [pos[0] - w, pos[1]],
                &t,
                label_size + 1.0,
                pal.text,
                with_alpha(pal.current, 0.8),
                Align::Left,
            );
            placed.push(label_rect(p, [pos[0] - w, pos[1]], &t, label_size + 1.0));
        } else if flagged.contains(&y) {
            p.text(pos, &format!("!{y}"), label_size, pal.ideal, Align::Right);
        } else if y % every == 0 {
            p.text(pos, &y.to_string(), label_size, pal.muted, Align::Right);
        }
    }

    // The polygon: edges labelled by their ID, dropped ones dashed.
    let n = s.vertices.len();
    let pts: Vec<[f32; 2]> = s.vertices.iter().map(|v| view.to_px(to_f(*v))).collect();
    let centroid = if n == 0 {
        [0.0, 0.0]
    } else {
        let sx: f32 = pts.iter().map(|q| q[0]).sum();
        let sy: f32 = pts.iter().map(|q| q[1]).sum();
        [sx / n as f32, sy / n as f32]
    };
    let active: Vec<usize> = row
        .map(|r| r.aet.iter().map(|a| a.id).collect())
        .unwrap_or_default();
    let edges = if s.closed { n } else { n.saturating_sub(1) };
    let mut edge_tags = Vec::new();
    for i in 0..edges {
        let (a, b) = (pts[i], pts[(i + 1) % n]);
        let id = i + 1;
        let horizontal = s.vertices[i][1] == s.vertices[(i + 1) % n][1];
        let is_active = active.contains(&id);
        let (colour, width, dash) = if horizontal {
            (pal.muted, 1.6, Some(5.0))
        } else if is_active {
            (pal.ideal, 2.6, None)
        } else {
            (with_alpha(pal.ideal, 0.75), 1.6, None)
        };
        p.line(a, b, colour, width, dash);
        // The tag sits beside the edge, away from the polygon's centre and off the current
        // scanline (where the intersection label goes).
        let (ya, yb) = (s.vertices[i][1] as f64, s.vertices[(i + 1) % n][1] as f64);
        let t = [0.5f32, 0.3, 0.7, 0.2, 0.8]
            .into_iter()
            .find(|t| {
                current_y.is_none_or(|y| (ya + (yb - ya) * f64::from(*t) - y as f64).abs() >= 0.8)
            })
            .unwrap_or(0.5);
        let mid = [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = (dx * dx + dy * dy).sqrt().max(1e-3);
        let mut normal = [-dy / len, dx / len];
        if (mid[0] - centroid[0]) * normal[0] + (mid[1] - centroid[1]) * normal[1] < 0.0 {
            normal = [-normal[0], -normal[1]];
        }
        // A horizontal edge lies on a row of pixels: its tag goes to the next row out.
        let off = if horizontal {
            (cell * 0.9).max(12.0 * p.ppp)
        } else {
            12.0 * p.ppp
        };
        let at = [mid[0] + normal[0] * off, mid[1] + normal[1] * off];
        edge_tags.push((id, at, horizontal, is_active));
    }
    if !s.closed && n >= 2 {
        // The edge that closing would add.
        p.line(
            pts[n - 1],
            pts[0],
            with_alpha(pal.muted, 0.8),
            1.2,
            Some(3.0),
        );
    }
    for (id, at, horizontal, is_active) in edge_tags {
        let t = if horizontal {
            format!("{id} {}", lang.pick("dropped", "verworfen"))
        } else {
            id.to_string()
        };
        let size = 11.0;
        let w = p.text_width(&t, size);
        let pos = [at[0] - w / 2.0, at[1]];
        let (fg, bg) = if horizontal {
            (pal.muted, with_alpha(pal.bg, 0.9))
        } else if is_active {
            (pal.bg, pal.ideal)
        } else {
            (pal.ideal, with_alpha(pal.bg, 0.92))
        };
        p.label(pos, &t, size, fg, bg, Align::Left);
        placed.push(label_rect(p, pos, &t, size));
    }

    // Vertex handles and names: drawn last, placed before the intersection labels keep clear.
    for (i, q) in pts.iter().enumerate() {
        if let Some(c) = s.colours.and_then(|c| c.get(i)) {
            p.disc(*q, 6.0, rgb_colour(*c));
        }
    }
    for q in &pts {
        let r = 8.0 * p.ppp;
        placed.push([q[0] - r, q[1] - r, q[0] + r, q[1] + r]);
    }
    // Vertex names keep off the current scanline's pixels.
    let band = current_y.map(|y| {
        let a = view.to_px([x_lo as f64 - 0.5, y as f64 + 0.45]);
        let b = view.to_px([x_hi as f64 + 0.5, y as f64 - 0.45]);
        [a[0], a[1], b[0], b[1]]
    });
    let band_at = placed.len();
    placed.extend(band);
    let vertex_labels = vertex_labels(p, &pts, s.vertices, centroid, &mut placed);

    // The intersection labels sit beside the scanline, never on it: the band can go.
    if band.is_some() {
        placed.remove(band_at);
    }

    // The current scanline and its intersections s_x.
    if let (Some(rw), Some(y)) = (row, current_y) {
        let a = view.to_px([x_lo as f64 - 0.5, y as f64]);
        let b = view.to_px([x_hi as f64 + 0.5, y as f64]);
        p.line(a, b, pal.current, 2.0, None);
        let size = 11.0;
        let step_y = 17.0 * p.ppp;
        for (i, e) in rw.aet.iter().enumerate() {
            let at = view.to_px([e.sx.to_f64(), y as f64]);
            p.disc(at, 4.0, pal.text);
            p.disc(at, 2.6, pal.current);
            let t = format!("s{} = {}", sub(e.id), sx_label(e, s.decimals));
            let w = p.text_width(&t, size);
            let x = clamp_x(p, at[0] - w / 2.0, w);
            // Left ends above the scanline, right ends below; further out where labels meet.
            let above = i % 2 == 0;
            let side = if above { -1.0 } else { 1.0 };
            let pos = [side, -side]
                .into_iter()
                .flat_map(|dir| (1..=3).map(move |level| dir * level as f32))
                .map(|k| [x, at[1] + step_y * k])
                .find(|pos| {
                    let r = label_rect(p, *pos, &t, size);
                    !placed.iter().any(|o| overlaps(*o, r))
                })
                .unwrap_or([x, at[1] + step_y * side]);
            let up = pos[1] < at[1];
            p.line(
                at,
                [at[0], pos[1] + if up { 7.0 } else { -7.0 } * p.ppp],
                with_alpha(pal.text, 0.5),
                1.0,
                None,
            );
            p.label(
                pos,
                &t,
                size,
                pal.text,
                with_alpha(pal.bg, 0.92),
                Align::Left,
            );
            placed.push(label_rect(p, pos, &t, size));
        }
    }

    for (q, (pos, t)) in pts.iter().zip(&vertex_labels) {
        p.circle(*q, 6.5, pal.handle, 2.0);
        p.label(
            *pos,
            t,
            11.0,
            pal.text,
            with_alpha(pal.bg, 0.85),
            Align::Left,
        );
    }

    // Hints and legend.
    let hint = if s.closed {
        lang.pick(
            "click: add a vertex · drag: move · right click: delete",
            "Klick: Eckpunkt einfügen · Ziehen: verschieben · Rechtsklick: löschen",
        )
    } else {
        lang.pick(
            "click the vertices one after another; click P₁ or “Close polygon” to fill",
            "Eckpunkte nacheinander anklicken; P₁ oder „Polygon schließen“ klicken zum Füllen",
        )
    };
    p.label(
        [p.width() - 6.0 * p.ppp, 10.0 * p.ppp],
        hint,
        10.5,
        pal.muted,
        with_alpha(pal.bg, 0.85),
        Align::Right,
    );
    let Some(r) = s.run else {
        return;
    };
    let mut legend: Vec<(String, tiny_skia::Color)> = Vec::new();
    if let Some(y) = current_y {
        legend.push((
            format!(
                "y = {y}: {} {}",
                row.map_or(0, ScanlineRow::pixel_count),
                lang.pick("pixels on this scanline", "Pixel auf dieser Scanline")
            ),
            pal.text,
        ));
    }
    if r.input.removal == Removal::AfterDrawing {
        let t = if r.differences.is_empty() {
            lang.pick(
                "teaching mode: removing after drawing gives the same pixels here",
                "Lehrmodus: Entfernen nach dem Zeichnen ergibt hier dieselben Pixel",
            )
            .to_string()
        } else {
            let ys: Vec<String> = r.differences.iter().map(|d| d.y.to_string()).collect();
            format!(
                "{} y = {}   □ {}   ✕ {}",
                lang.pick("teaching mode: wrong on", "Lehrmodus: falsch bei"),
                ys.join(", "),
                lang.pick("missing", "fehlt"),
                lang.pick("extra", "zu viel")
            )
        };
        legend.push((t, pal.ideal));
    }
    if s.colours.is_some() {
        legend.push((
            lang.pick(
                "Gouraud along the edges, then the scanline · try ⟲ 90° on a quad",
                "Gouraud entlang der Kanten, dann der Scanline · ⟲ 90° an einem Viereck",
            )
            .to_string(),
            pal.muted,
        ));
    }
    let mut y = 10.0 * p.ppp;
    for (t, colour) in legend {
        p.label(
            [band_left + 4.0 * p.ppp, y + 16.0 * p.ppp],
            &t,
            11.0,
            colour,
            with_alpha(pal.bg, 0.88),
            Align::Left,
        );
        y += 17.0 * p.ppp;
    }
}

impl SteppedPanel for ScanlinePanel {
    type Algo = ScanlineAlgo;

    fn shell(&self) -> &Shell<ScanlineAlgo> {
        &self.shell
    }

    fn shell_mut(&mut self) -> &mut Shell<ScanlineAlgo> {
        &mut self.shell
    }
    const ID: PanelId = PanelId::Scanline;
    const SALT: &'static str = "scanline";

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        let Ok(i) = serde_json::from_value::<cg_core::scanline::ScanlineInput>(input.clone())
        else {
            return false;
        };
        self.vertices = i.vertices;
        self.rule = i.rule;
        self.removal = i.removal;
        self.gouraud = false;
        self.closed = true;
        true
    }

    fn task_rules(&self) -> Vec<super::practice::Rule> {
        if self.removal != Removal::AfterDrawing {
            return Vec::new();
        }
        vec![super::practice::Rule {
            args: vec!["--remove-after-drawing".into()],
            en: "the edges with y_max = y are removed after drawing scanline y, as in the course's loop",
            de: "die Kanten mit y_max = y werden nach dem Zeichnen der Scanline y entfernt, wie in der Schleife des Kurses",
        }]
    }

    fn input(&self, lang: Lang) -> Result<ScanlineInput, String> {
        if !self.closed {
            return Err(format!(
                "{} ({} {})",
                lang.pick(
                    "The polygon is open: click its vertices on the grid, then click P₁ or “Close polygon”",
                    "Das Polygon ist offen: Eckpunkte auf das Raster klicken, dann P₁ oder „Polygon schließen“ klicken",
                ),
                self.vertices.len(),
                lang.pick("vertices so far", "Eckpunkte bisher"),
            ));
        }
        Ok(self.input())
    }

    /// Keeps one colour per vertex (a vertex added or removed elsewhere).
    fn before_run(&mut self) {
        if self.colours.len() != self.vertices.len() {
            let n = self.vertices.len();
            let mut c = std::mem::take(&mut self.colours);
            c.truncate(n);
            let start = c.len();
            c.extend(default_colours(n).into_iter().skip(start));
            self.colours = c;
        }
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        self.decimals = env.decimals;
        self.lang = env.lang;
        ScanlinePanel::controls_ui(self, ui, env.lang);
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, env: Env) {
        ScanlinePanel::central_ui(self, ui, step, env.lang);
    }
}

impl ScanlinePanel {
    /// The most vertices the panel takes (its controls add no more): every vertex is labelled
    /// on the canvas and has a row in the vertex list.
    pub const MAX_VERTICES: usize = 64;

    /// Bounds a saved state to what the panel supports; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        super::bounds::len(
            &mut self.vertices,
            Self::MAX_VERTICES,
            "vertices",
            &mut changed,
        );
        for v in &mut self.vertices {
            for c in v.iter_mut() {
                super::bounds::int(c, -COORD_LIMIT, COORD_LIMIT, "vertices", &mut changed);
            }
        }
        super::bounds::len(
            &mut self.colours,
            Self::MAX_VERTICES,
            "colours",
            &mut changed,
        );
        for c in self.colours.iter_mut().flatten() {
            super::bounds::float(c, 0.0, 1.0, 0.5, "colours", &mut changed);
        }
        changed.dedup();
        changed
    }
}
