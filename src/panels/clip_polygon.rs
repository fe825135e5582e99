//! Panel 7.1: polygon clipping after Sutherland–Hodgman against the window or a convex clip
//! polygon. The subject P (and the clip polygon Q) are edited on the canvas; every clip edge
//! and every pair (S, E) is a step, with its case, the input list and the output list so far.

use super::clip_draw::{
    Labels, badge, f, grid, half_plane_in_rect, line_in_rect, nice_step, show_point, snap,
    snap_step, subscript,
};
use super::shell::{Algorithm, CanvasView, Shell, SteppedPanel, algorithm, shell_regions};
use super::{PanelId, presets_ui};
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use crate::widgets::number::rational_edit;
use cg_core::clip::{
    self, ClipError, ClipRegion, EdgeVertex, Orientation, Point, PolygonClip, PolygonClipInput,
    ShCase, ShEmit, ShPair, Window,
};
use cg_core::i18n::text;
use cg_core::{Lang, Rational};
use serde::{Deserialize, Serialize};

/// What the subject is clipped against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum ClipKind {
    /// The window `[x_min, x_max] × [y_min, y_max]`, edges L, R, B, T.
    #[default]
    Window,
    /// A convex clip polygon Q.
    Convex,
}

/// Which polygon a click on the canvas extends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum EditTarget {
    /// The subject polygon P.
    #[default]
    Subject,
    /// The convex clip polygon Q.
    Clip,
}

/// Something on the canvas that can be dragged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Handle {
    Subject(usize),
    Clip(usize),
    /// A window corner, counter-clockwise from the bottom left.
    Corner(usize),
}

/// The polygon clipping panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct ClipPolygonPanel {
    /// Player, run, canvas (only the player is saved).
    #[serde(flatten)]
    pub shell: Shell<ClipPolygonAlgo>,
    /// The subject polygon P.
    pub subject: Vec<Point>,
    /// Window or convex clip polygon.
    pub kind: ClipKind,
    /// The window `x_min, y_min, x_max, y_max`.
    pub window: [Rational; 4],
    /// The convex clip polygon Q (kept while the window is used).
    pub clip_polygon: Vec<Point>,
    /// Which polygon a click extends.
    pub edit: EditTarget,
    /// How a vertex on a clip edge is written (the course writes it twice).
    pub on_edge: EdgeVertex,
    /// The model region shown, kept still while editing on the canvas.
    #[serde(skip)]
    bounds: Option<([f64; 2], [f64; 2])>,
    #[serde(skip)]
    dragging: Option<Handle>,
    /// The canvas and its view when the drag began: the drawing stays under the pointer even
    /// when the panel around it moves (an error line appearing above).
    #[serde(skip)]
    drag_view: Option<(egui::Rect, View)>,
    /// The height of the lists below the canvas, kept while dragging so the canvas stays put.
    #[serde(skip)]
    strip_h: Option<f32>,
}

impl Default for ClipPolygonPanel {
    fn default() -> Self {
        let input = PolygonClipInput::default();
        let hexagon = clip::polygon_presets()
            .into_iter()
            .find_map(|(_, i)| match i.clip {
                ClipRegion::Convex(q) => Some(q),
                ClipRegion::Window(_) => None,
            })
            .unwrap_or_default();
        Self {
            shell: Shell::default(),
            subject: input.subject,
            kind: ClipKind::Window,
            window: Window::NDC.rect(),
            clip_polygon: hexagon,
            edit: EditTarget::Subject,
            on_edge: EdgeVertex::Once,
            bounds: None,
            dragging: None,
            drag_view: None,
            strip_h: None,
        }
    }
}

/// Where a step stands in the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    /// The clip edges are set up.
    Setup,
    /// A clip edge begins with its input list.
    StageStart,
    /// One pair (S, E).
    Pair(usize),
    /// A clip edge ends with its output list.
    StageEnd,
    /// The list became empty; the rest is skipped.
    Empty,
    /// The clipped polygon.
    Result,
}

fn phase_of(run: &PolygonClip, step: usize) -> Phase {
    let Some(fr) = run.frames.get(step) else {
        return Phase::Setup;
    };
    if fr.done {
        return Phase::Result;
    }
    if let Some(p) = fr.pair {
        return Phase::Pair(p);
    }
    if fr.stage.is_none() {
        return Phase::Setup;
    }
    match run.trace.steps.get(step).map(|s| s.message.key.as_str()) {
        Some("clip.sh.msg.stage_end") => Phase::StageEnd,
        Some("clip.sh.msg.empty") => Phase::Empty,
        _ => Phase::StageStart,
    }
}

algorithm! {
    /// Polygon clipping of the core (Sutherland–Hodgman).
    ClipPolygonAlgo: PolygonClipInput => PolygonClip, ClipError;
    run: clip::clip_polygon
}

impl ClipPolygonPanel {
    /// The input of the core run.
    pub fn input(&self) -> PolygonClipInput {
        PolygonClipInput {
            subject: self.subject.clone(),
            clip: match self.kind {
                ClipKind::Window => ClipRegion::Window(self.window.clone()),
                ClipKind::Convex => ClipRegion::Convex(self.clip_polygon.clone()),
            },
            on_edge: self.on_edge,
        }
    }

    /// The current run, if the input is valid.
    pub fn run(&self) -> Option<&PolygonClip> {
        self.shell.memo.ok()
    }

    /// Why the input is refused, in `lang`.
    pub fn error(&self, lang: Lang) -> Option<String> {
        self.shell
            .memo
            .err()
            .map(|e| ClipPolygonAlgo::error_text(e, lang))
    }

    /// The canvas rectangle of the last frame (for tests).
    pub fn canvas_rect(&self) -> Option<egui::Rect> {
        self.shell.last_view.map(|v| v.rect)
    }

    /// The screen position of model point `p` in the last frame (for tests).
    pub fn screen_of(&self, p: [f64; 2]) -> Option<egui::Pos2> {
        self.shell.screen_of(p)
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let before = self.input();
        ui.vertical(|ui| {
            ui.horizontal_wrapped(|ui| {
                ui.label(egui::RichText::new(lang.pick("Clip region", "Clip-Bereich")).strong());
                ui.radio_value(
                    &mut self.kind,
                    ClipKind::Window,
                    lang.pick("Window (L, R, B, T)", "Fenster (L, R, B, T)"),
                );
                ui.radio_value(
                    &mut self.kind,
                    ClipKind::Convex,
                    lang.pick("Convex clip polygon Q", "Konvexes Clip-Polygon Q"),
                );
                ui.add_space(12.0);
                let mut twice = self.on_edge == EdgeVertex::Twice;
                ui.checkbox(
                    &mut twice,
                    lang.pick("vertex on an edge twice", "Eckpunkt auf der Kante zweimal"),
                )
                .on_hover_text(lang.pick(
                    "The course's rule (what its exam expects): I is written in every \
                     out → in and in → out case, also when it is the vertex S or E lying on \
                     the edge, so that vertex appears twice in the output list. The clipped \
                     polygon and its area are the same. Off: such a vertex is written once.",
                    "Die Regel des Kurses (so erwartet es die Klausur): I wird in jedem Fall \
                     außen → innen und innen → außen ausgegeben, auch wenn es der Eckpunkt S \
                     oder E auf der Kante ist; dieser steht dann zweimal in der Ausgabeliste. \
                     Das geclippte Polygon und seine Fläche bleiben gleich. Aus: ein solcher \
                     Eckpunkt wird einmal ausgegeben.",
                ));
                self.on_edge = if twice {
                    EdgeVertex::Twice
                } else {
                    EdgeVertex::Once
                };
                ui.add_space(12.0);
                let presets = clip::polygon_presets();
                let names: Vec<String> = presets.iter().map(|(k, _)| text(k, lang)).collect();
                let current = presets.iter().position(|(_, p)| {
                    p.subject == self.subject
                        && match &p.clip {
                            ClipRegion::Window(w) => {
                                self.kind == ClipKind::Window && *w == self.window
                            }
                            ClipRegion::Convex(q) => {
                                self.kind == ClipKind::Convex && *q == self.clip_polygon
                            }
                        }
                });
                if let Some(i) = presets_ui(ui, "clip-polygon", &names, current, lang) {
                    let input = presets[i].1.clone();
                    self.subject = input.subject;
                    match input.clip {
                        ClipRegion::Window(w) => {
                            self.kind = ClipKind::Window;
                            self.window = w;
                        }
                        ClipRegion::Convex(q) => {
                            self.kind = ClipKind::Convex;
                            self.clip_polygon = q;
                        }
                    }
                    self.edit = EditTarget::Subject;
                }
            });
            ui.horizontal_wrapped(|ui| match self.kind {
                ClipKind::Window => {
                    ui.label(egui::RichText::new(lang.pick("Window", "Fenster")).strong());
                    for (i, n) in ["x_min", "y_min", "x_max", "y_max"].iter().enumerate() {
                        rational_edit(
                            ui,
                            egui::Id::unique(("clip-poly-win", i)),
                            &mut self.window[i],
                            n,
                        );
                    }
                    ui.label(
                        egui::RichText::new(lang.pick(
                            "edges in the order L, R, B, T",
                            "Kanten in der Reihenfolge L, R, B, T",
                        ))
                        .weak(),
                    );
                }
                ClipKind::Convex => {
                    ui.label(lang.pick("A click on the canvas adds to", "Ein Klick fügt an:"));
                    ui.radio_value(
                        &mut self.edit,
                        EditTarget::Subject,
                        lang.pick("polygon P", "Polygon P"),
                    );
                    ui.radio_value(
                        &mut self.edit,
                        EditTarget::Clip,
                        lang.pick("clip polygon Q", "Clip-Polygon Q"),
                    );
                    ui.add_space(8.0);
                    if ui
                        .button(lang.pick("⇄ Reverse Q", "⇄ Q umkehren"))
                        .on_hover_text(lang.pick(
                            "Reverse the vertex order of Q: the result stays the same",
                            "Reihenfolge der Eckpunkte von Q umkehren: das Ergebnis bleibt gleich",
                        ))
                        .clicked()
                    {
                        self.clip_polygon.reverse();
                    }
                    ui.add_space(8.0);
                    let order = self.run().and_then(|r| r.orientation).map(|o| match o {
                        Orientation::CounterClockwise => lang.pick(
                            "Q runs counter-clockwise: n_i = (Δy, −Δx)",
                            "Q läuft gegen den Uhrzeigersinn: n_i = (Δy, −Δx)",
                        ),
                        Orientation::Clockwise => lang.pick(
                            "Q runs clockwise: n_i = (−Δy, Δx)",
                            "Q läuft im Uhrzeigersinn: n_i = (−Δy, Δx)",
                        ),
                    });
                    ui.label(
                        egui::RichText::new(format!(
                            "{} {}",
                            order.unwrap_or_default(),
                            lang.pick(
                                "(either order; found from the signed area)",
                                "(beide Reihenfolgen; aus der orientierten Fläche)"
                            )
                        ))
                        .weak(),
                    );
                }
            });
            egui::CollapsingHeader::new(lang.pick(
                "Vertex coordinates (type exact values: 0.25, 2/3)",
                "Koordinaten der Eckpunkte (exakt eintippen: 0.25, 2/3)",
            ))
            .id_salt("clip-poly-coords")
            .show(ui, |ui| {
                vertex_grid(ui, "P", &mut self.subject, lang);
                if self.kind == ClipKind::Convex {
                    ui.add_space(4.0);
                    vertex_grid(ui, "Q", &mut self.clip_polygon, lang);
                }
            });
        });
        if self.input() != before {
            self.shell.pending_step = Some(0);
            if self.dragging.is_none() {
                self.bounds = None;
            }
            // The trace views were drawn for the old input: draw again at once.
            ui.ctx().request_repaint();
        }
    }

    fn fit_bounds(&self) -> ([f64; 2], [f64; 2]) {
        let mut pts: Vec<[f64; 2]> = self.subject.iter().map(|p| p.each_ref().map(f)).collect();
        let region: Vec<[f64; 2]> = match self.kind {
            ClipKind::Window => {
                let w = self.window.each_ref().map(f);
                vec![[w[0], w[1]], [w[2], w[3]]]
            }
            ClipKind::Convex => self
                .clip_polygon
                .iter()
                .map(|p| p.each_ref().map(f))
                .collect(),
        };
        pts.extend(&region);
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in &pts {
            lo = [lo[0].min(p[0]), lo[1].min(p[1])];
            hi = [hi[0].max(p[0]), hi[1].max(p[1])];
        }
        if !lo[0].is_finite() {
            return ([-2.0, -2.0], [2.0, 2.0]);
        }
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-6);
        let pad = span * 0.12;
        ([lo[0] - pad, lo[1] - pad], [hi[0] + pad, hi[1] + pad])
    }

    /// The snapping step of canvas edits.
    fn snap_of(&self) -> Rational {
        let (lo, hi) = self.bounds.unwrap_or_else(|| self.fit_bounds());
        snap_step((hi[0] - lo[0]).max(hi[1] - lo[1]) * 0.6)
    }

    fn handles(&self) -> Vec<(Handle, [f64; 2])> {
        let mut out: Vec<(Handle, [f64; 2])> = Vec::new();
        match self.kind {
            ClipKind::Window => {
                let w = self.window.each_ref().map(f);
                for (i, c) in [[w[0], w[1]], [w[2], w[1]], [w[2], w[3]], [w[0], w[3]]]
                    .into_iter()
                    .enumerate()
                {
                    out.push((Handle::Corner(i), c));
                }
            }
            ClipKind::Convex => {
                for (i, q) in self.clip_polygon.iter().enumerate() {
                    out.push((Handle::Clip(i), q.each_ref().map(f)));
                }
            }
        }
        // The subject last: on a tie it wins.
        for (i, p) in self.subject.iter().enumerate() {
            out.push((Handle::Subject(i), p.each_ref().map(f)));
        }
        out
    }

    fn move_handle(&mut self, h: Handle, to: Point) {
        match h {
            Handle::Subject(i) => {
                if let Some(p) = self.subject.get_mut(i) {
                    *p = to;
                }
            }
            Handle::Clip(i) => {
                if let Some(p) = self.clip_polygon.get_mut(i) {
                    *p = to;
                }
            }
            Handle::Corner(c) => {
                let (xi, yi) = match c {
                    0 => (0, 1),
                    1 => (2, 1),
                    2 => (2, 3),
                    _ => (0, 3),
                };
                self.window[xi] = to[0].clone();
                self.window[yi] = to[1].clone();
            }
        }
    }

    /// After an edit on the canvas: show the outcome.
    fn edited(&mut self) {
        self.shell.memo.refresh(&self.input());
        self.shell.pending_step = self.run().map(|r| r.trace.steps.len().saturating_sub(1));
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        // The controls may have changed the input during this frame: show its new run at the
        // step asked for.
        self.shell.memo.refresh(&self.input());
        let step = self.shell.pending_step.unwrap_or(step);
        let full = ui.available_rect_before_wrap();
        let strip_h = match (self.dragging, self.strip_h) {
            (Some(_), Some(h)) => h,
            // The canvas keeps its minimum height; the lists get the rest.
            _ => self
                .lists_height()
                .min(full.height() * 0.4)
                .min((full.height() - super::MIN_CANVAS.y).max(0.0)),
        };
        self.strip_h = Some(strip_h);
        let rect = egui::Rect::from_min_max(full.min, egui::pos2(full.max.x, full.max.y - strip_h));
        let strip = egui::Rect::from_min_max(egui::pos2(full.min.x, rect.max.y), full.max);
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let ppp = ui.ctx().pixels_per_point();
        let size = [rect.width() * ppp, rect.height() * ppp];
        if self.bounds.is_none() {
            self.bounds = Some(self.fit_bounds());
        }
        let (lo, hi) = self.bounds.unwrap_or_else(|| self.fit_bounds());
        let view = match self.drag_view {
            Some((r0, v0)) if self.dragging.is_some() => {
                v0.offset_px((r0.min.x - rect.min.x) * ppp, (r0.min.y - rect.min.y) * ppp)
            }
            _ => View::fit(lo, hi, size, 36.0 * ppp, false),
        };
        self.shell.last_view = Some(CanvasView { rect, view, ppp });
        let to_model = |pos: egui::Pos2| {
            view.from_px([(pos.x - rect.min.x) * ppp, (pos.y - rect.min.y) * ppp])
        };
        let to_screen = |p: [f64; 2]| {
            let px = view.to_px(p);
            egui::pos2(rect.min.x + px[0] / ppp, rect.min.y + px[1] / ppp)
        };
        let handles = self.handles();
        let near = |pos: egui::Pos2| -> Option<Handle> {
            handles
                .iter()
                .map(|(h, p)| (*h, to_screen(*p).distance(pos)))
                .filter(|(_, d)| *d < 12.0)
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(h, _)| h)
        };
        let st = self.snap_of();
        let snapped = |pos: egui::Pos2| {
            let m = to_model(pos);
            [snap(m[0], st.clone()), snap(m[1], st.clone())]
        };
        if response.drag_started()
            && let Some(pos) = ui.input(|i| i.pointer.press_origin())
        {
            self.dragging = near(pos);
            self.drag_view = Some((rect, view));
        }
        if response.dragged()
            && let (Some(h), Some(pos)) = (self.dragging, response.interact_pointer_pos())
        {
            let before = self.input();
            self.move_handle(h, snapped(pos));
            if self.input() != before {
                self.edited();
            }
        }
        if response.drag_stopped() {
            self.dragging = None;
            self.drag_view = None;
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
            && near(pos).is_none()
        {
            let q = snapped(pos);
            let list = match (self.kind, self.edit) {
                (ClipKind::Convex, EditTarget::Clip) => &mut self.clip_polygon,
                _ => &mut self.subject,
            };
            if list.len() < Self::MAX_VERTICES {
                list.push(q);
            }
            self.edited();
        }
        if response.secondary_clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            match near(pos) {
                Some(Handle::Subject(i)) if i < self.subject.len() => {
                    self.subject.remove(i);
                    self.edited();
                }
                Some(Handle::Clip(i)) if i < self.clip_polygon.len() => {
                    self.clip_polygon.remove(i);
                    self.edited();
                }
                _ => {}
            }
        }
        if response.hovered() {
            let hover = ui.input(|i| i.pointer.hover_pos());
            if self.dragging.is_some() {
                ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
            } else if hover.and_then(near).is_some() {
                ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
            } else {
                ui.ctx().set_cursor_icon(egui::CursorIcon::Crosshair);
            }
        }

        let dark = ui.visuals().dark_mode;
        let input = self.input();
        let key = hash_of(
            &(
                &input,
                self.edit,
                step,
                dark,
                lang,
                [view.x0, view.y_top, view.scale],
            ),
            71,
        );
        let run = self.shell.memo.ok_arc();
        let scene = Scene {
            run: run.as_deref(),
            subject: &self.subject,
            kind: self.kind,
            window: self.window.clone(),
            clip_polygon: &self.clip_polygon,
            edit: self.edit,
            step,
            lang,
            error: self.shell.memo.err(),
        };
        self.shell
            .canvas
            .show(ui, rect, key, |p| draw(p, &view, &scene, dark));

        if strip_h > 0.0 {
            ui.scope_builder(
                egui::UiBuilder::new().max_rect(strip.shrink2(egui::vec2(4.0, 2.0))),
                |ui| {
                    self.lists_ui(ui, step, lang);
                },
            );
        }
    }

    /// The height of the lists strip below the canvas: the longest list of the run, so that
    /// stepping does not move the canvas.
    fn lists_height(&self) -> f32 {
        let Some(r) = self.run() else {
            return 0.0;
        };
        let rows = r
            .stages
            .iter()
            .map(|s| s.input.len().max(s.output.len()))
            .chain([r.subject.len(), r.polygon.len(), r.edges.len() + 1])
            .max()
            .unwrap_or(0);
        50.0 + 20.0 * (rows.clamp(3, 9) as f32 + 1.0)
    }

    /// The input list (with wec against the current edge) and the output list so far.
    fn lists_ui(&self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let Some(run) = self.run() else {
            return;
        };
        let phase = phase_of(run, step);
        let frame = run.frames.get(step).copied();
        let stage = frame
            .and_then(|fr| fr.stage)
            .and_then(|s| run.stages.get(s));
        let hl = if ui.visuals().dark_mode {
            egui::Color32::from_rgb(70, 62, 20)
        } else {
            egui::Color32::from_rgb(255, 240, 170)
        };
        let bad = ui.visuals().error_fg_color;
        let good = if ui.visuals().dark_mode {
            egui::Color32::from_rgb(90, 210, 130)
        } else {
            egui::Color32::from_rgb(20, 130, 60)
        };
        let mono = |s: String| egui::RichText::new(s).monospace();
        let cell = |ui: &mut egui::Ui, s: egui::RichText, on: bool| {
            let s = if on {
                s.strong().background_color(hl)
            } else {
                s
            };
            ui.label(s);
        };
        ui.separator();
        egui::ScrollArea::both()
            .id_salt("clip-poly-lists")
            .auto_shrink([false, false])
            .show(ui, |ui| {
                ui.horizontal_top(|ui| match (phase, stage) {
                    (Phase::Setup, _) | (_, None) => {
                        ui.vertical(|ui| {
                            ui.label(
                                egui::RichText::new(lang.pick(
                                    "Polygon P = the first input list",
                                    "Polygon P = die erste Eingabeliste",
                                ))
                                .strong(),
                            );
                            egui::Grid::new("clip-poly-subject")
                                .striped(true)
                                .show(ui, |ui| {
                                    for (i, p) in run.subject.iter().enumerate() {
                                        ui.label(mono(format!("P{}", i + 1)));
                                        ui.label(mono(show_point(p)));
                                        ui.end_row();
                                    }
                                });
                        });
                        ui.separator();
                        // The clip edges in processing order, with their outward normals.
                        ui.vertical(|ui| {
                            ui.label(
                                egui::RichText::new(lang.pick(
                                    "Clip edges, in this order",
                                    "Clip-Kanten, in dieser Reihenfolge",
                                ))
                                .strong(),
                            );
                            egui::Grid::new("clip-poly-edges")
                                .striped(true)
                                .spacing([10.0, 2.0])
                                .min_col_width(0.0)
                                .show(ui, |ui| {
                                    for h in [
                                        "",
                                        lang.pick("from", "von"),
                                        lang.pick("to", "bis"),
                                        "n",
                                        "wec(P)",
                                    ] {
                                        ui.label(egui::RichText::new(h).weak());
                                    }
                                    ui.end_row();
                                    for e in &run.edges {
                                        ui.label(egui::RichText::new(&e.label).strong());
                                        ui.label(mono(show_point(&e.segment[0])));
                                        ui.label(mono(show_point(&e.segment[1])));
                                        ui.label(mono(show_point(&e.normal)));
                                        ui.label(mono(e.formula.clone()));
                                        ui.end_row();
                                    }
                                });
                        });
                    }
                    (Phase::Result, Some(last)) => {
                        list_grid(
                            ui,
                            "clip-poly-last",
                            lang.pick("last output list", "letzte Ausgabeliste"),
                            &last.output,
                        );
                        ui.separator();
                        list_grid(
                            ui,
                            "clip-poly-result",
                            &format!(
                                "{} (A = {})",
                                lang.pick("clipped polygon", "geclipptes Polygon"),
                                exact_approx(&run.area)
                            ),
                            &run.polygon,
                        );
                    }
                    (_, Some(st)) => {
                        let edge = &run.edges[st.edge];
                        let n = st.input.len();
                        let pair = match phase {
                            Phase::Pair(p) => Some(p),
                            _ => None,
                        };
                        let (s_idx, e_idx) =
                            pair.map_or((None, None), |p| (Some((p + n - 1) % n), Some(p)));
                        ui.vertical(|ui| {
                            ui.add(
                                egui::Label::new(
                                    egui::RichText::new(format!(
                                        "{} {}",
                                        lang.pick("Input list of", "Eingabeliste von"),
                                        edge.label,
                                    ))
                                    .strong(),
                                )
                                .extend(),
                            );
                            ui.add(
                                egui::Label::new(
                                    egui::RichText::new(format!("wec = {}", edge.formula))
                                        .monospace()
                                        .weak(),
                                )
                                .extend(),
                            );
                            egui::Grid::new("clip-poly-input")
                                .striped(true)
                                .spacing([10.0, 2.0])
                                .min_col_width(0.0)
                                .show(ui, |ui| {
                                    for h in ["i", lang.pick("vertex", "Eckpunkt"), "wec", ""] {
                                        ui.label(egui::RichText::new(h).weak());
                                    }
                                    ui.end_row();
                                    for (i, v) in st.input.iter().enumerate() {
                                        let on = s_idx == Some(i) || e_idx == Some(i);
                                        let w = st.pairs.get(i).map(|p| p.wec_e.clone());
                                        cell(ui, mono((i + 1).to_string()), on);
                                        cell(ui, mono(show_point(v)), on);
                                        let ws = w.clone().map(display_exact).unwrap_or_default();
                                        let inside = w.is_some_and(|w| w >= Rational::ZERO);
                                        ui.label(mono(ws).color(if inside { good } else { bad }));
                                        let role = match (s_idx == Some(i), e_idx == Some(i)) {
                                            (true, true) => "S = E",
                                            (true, false) => "S",
                                            (false, true) => "E",
                                            _ => "",
                                        };
                                        ui.label(egui::RichText::new(role).strong());
                                        ui.end_row();
                                    }
                                });
                        });
                        ui.separator();
                        // The output so far, each with the pair that wrote it.
                        let shown = frame.map_or(0, |fr| fr.emitted);
                        let mut rows = Vec::new();
                        for (pi, p) in st.pairs.iter().enumerate() {
                            for (k, q) in &p.emitted {
                                rows.push((pi, *k, q.clone()));
                            }
                        }
                        ui.vertical(|ui| {
                            ui.add(
                                egui::Label::new(
                                    egui::RichText::new(format!(
                                        "{} {} ({} / {})",
                                        lang.pick("Output list of", "Ausgabeliste von"),
                                        edge.label,
                                        shown.min(rows.len()),
                                        rows.len()
                                    ))
                                    .strong(),
                                )
                                .extend(),
                            );
                            if shown == 0 {
                                ui.label(
                                    egui::RichText::new(lang.pick("(empty so far)", "(noch leer)"))
                                        .weak(),
                                );
                            }
                            egui::Grid::new("clip-poly-output")
                                .striped(true)
                                .spacing([10.0, 2.0])
                                .min_col_width(0.0)
                                .show(ui, |ui| {
                                    if shown > 0 {
                                        for h in
                                            ["i", "", lang.pick("vertex", "Eckpunkt"), "(S, E)"]
                                        {
                                            ui.label(egui::RichText::new(h).weak());
                                        }
                                        ui.end_row();
                                    }
                                    for (i, (pi, k, q)) in rows.iter().enumerate().take(shown) {
                                        let on = pair == Some(*pi);
                                        // Which point, and the pair (S, E) by input index.
                                        cell(ui, mono((i + 1).to_string()), on);
                                        ui.label(
                                            mono(
                                                match k {
                                                    ShEmit::I => "I",
                                                    ShEmit::E => "E",
                                                }
                                                .to_string(),
                                            )
                                            .strong(),
                                        );
                                        cell(ui, mono(show_point(q)), on);
                                        let s = (pi + n - 1) % n + 1;
                                        ui.label(mono(format!("({s}, {})", pi + 1)).weak());
                                        ui.end_row();
                                    }
                                });
                        });
                    }
                });
            });
    }
}

fn display_exact(r: Rational) -> String {
    cg_core::Value::exact(r).to_string()
}

/// An exact number, with its decimal where the fraction does not terminate.
fn exact_approx(r: &Rational) -> String {
    let exact = display_exact(r.clone());
    if exact.contains('/') {
        format!("{exact} ≈ {}", cg_core::Value::Num(r.to_f64()).format(4))
    } else {
        exact
    }
}

fn list_grid(ui: &mut egui::Ui, id: &str, title: &str, pts: &[Point]) {
    ui.vertical(|ui| {
        ui.add(egui::Label::new(egui::RichText::new(title).strong()).extend());
        egui::Grid::new(id)
            .striped(true)
            .spacing([10.0, 2.0])
            .min_col_width(0.0)
            .show(ui, |ui| {
                for (i, p) in pts.iter().enumerate() {
                    ui.label(egui::RichText::new((i + 1).to_string()).monospace());
                    ui.label(egui::RichText::new(show_point(p)).monospace());
                    ui.end_row();
                }
            });
    });
}

/// The coordinates of a polygon as a table: one column per vertex, rows x, y and delete.
fn vertex_grid(ui: &mut egui::Ui, name: &str, pts: &mut Vec<Point>, lang: Lang) {
    let mut remove = None;
    egui::ScrollArea::horizontal()
        .id_salt(("clip-poly-grid-scroll", name))
        .show(ui, |ui| {
            egui::Grid::new(("clip-poly-grid", name))
                .spacing([4.0, 3.0])
                .show(ui, |ui| {
                    ui.label(egui::RichText::new(name).strong());
                    for i in 0..pts.len() {
                        ui.label("");
                        ui.label(egui::RichText::new(format!("{name}{}", i + 1)).strong());
                    }
                    ui.end_row();
                    for (axis, a) in ["x", "y"].iter().enumerate() {
                        ui.label("");
                        for (i, p) in pts.iter_mut().enumerate() {
                            rational_edit(
                                ui,
                                egui::Id::unique(("clip-poly-v", name, i, axis)),
                                &mut p[axis],
                                &format!("{a}{}", subscript(i + 1)),
                            );
                        }
                        ui.end_row();
                    }
                    ui.label("");
                    for i in 0..pts.len() {
                        ui.label("");
                        if ui
                            .small_button("✕")
                            .on_hover_text(format!(
                                "{} {name}{}",
                                lang.pick("Delete", "Lösche"),
                                i + 1
                            ))
                            .clicked()
                        {
                            remove = Some(i);
                        }
                    }
                    ui.end_row();
                });
        });
    if let Some(i) = remove {
        pts.remove(i);
    }
}

/// What the canvas shows.
struct Scene<'a> {
    run: Option<&'a PolygonClip>,
    subject: &'a [Point],
    kind: ClipKind,
    window: [Rational; 4],
    clip_polygon: &'a [Point],
    edit: EditTarget,
    step: usize,
    lang: Lang,
    /// Why the input is refused, to mark the offending vertices on the canvas.
    error: Option<&'a ClipError>,
}

fn px_of(view: &View, pts: &[Point]) -> Vec<[f32; 2]> {
    pts.iter()
        .map(|p| view.to_px(p.each_ref().map(f)))
        .collect()
}

fn centroid(pts: &[[f32; 2]]) -> [f32; 2] {
    let n = pts.len().max(1) as f32;
    let s = pts
        .iter()
        .fold([0.0, 0.0], |a, p| [a[0] + p[0], a[1] + p[1]]);
    [s[0] / n, s[1] / n]
}

/// A point `d` pixels from `at`, away from `from`.
fn away(at: [f32; 2], from: [f32; 2], d: f32) -> [f32; 2] {
    let (dx, dy) = (at[0] - from[0], at[1] - from[1]);
    let len = dx.hypot(dy);
    if len < 1e-3 {
        return [at[0], at[1] - d];
    }
    [at[0] + dx / len * d, at[1] + dy / len * d]
}

fn case_text(pair: &ShPair<2>, lang: Lang) -> String {
    let on_edge = pair.vertex_on_edge;
    // By the course's rule the vertex on the edge is written once more, as I.
    let twice = match pair.case {
        ShCase::OutIn => pair.emitted.len() == 2,
        _ => !pair.emitted.is_empty(),
    };
    let (name, out) = match pair.case {
        ShCase::OutIn if on_edge && twice => (
            lang.pick("out → in", "außen → innen"),
            lang.pick(
                "E on the edge: output I = E, then E (course)",
                "E auf der Kante: I = E, dann E ausgeben (Kurs)",
            ),
        ),
        ShCase::InOut if on_edge && twice => (
            lang.pick("in → out", "innen → außen"),
            lang.pick(
                "S on the edge: output I = S again (course)",
                "S auf der Kante: I = S noch einmal ausgeben (Kurs)",
            ),
        ),
        ShCase::InIn => (
            lang.pick("in → in", "innen → innen"),
            lang.pick("output E", "E ausgeben"),
        ),
        ShCase::OutIn if on_edge => (
            lang.pick("out → in", "außen → innen"),
            lang.pick(
                "E on the edge: output E once",
                "E auf der Kante: E einmal ausgeben",
            ),
        ),
        ShCase::OutIn => (
            lang.pick("out → in", "außen → innen"),
            lang.pick("output I, E", "I, E ausgeben"),
        ),
        ShCase::InOut if on_edge => (
            lang.pick("in → out", "innen → außen"),
            lang.pick(
                "S on the edge: nothing new",
                "S auf der Kante: nichts Neues",
            ),
        ),
        ShCase::InOut => (
            lang.pick("in → out", "innen → außen"),
            lang.pick("output I", "I ausgeben"),
        ),
        ShCase::OutOut => (
            lang.pick("out → out", "außen → außen"),
            lang.pick("output nothing", "nichts ausgeben"),
        ),
    };
    format!("{name}: {out}")
}
fn draw(p: &mut Painter, view: &View, sc: &Scene<'_>, dark: bool) {
    let pal = Palette::new(dark);
    let lang = sc.lang;
    let vlo = view.from_px([0.0, p.height()]);
    let vhi = view.from_px([p.width(), 0.0]);
    grid(
        p,
        view,
        vlo,
        vhi,
        nice_step((vhi[0] - vlo[0]).max(vhi[1] - vlo[1])),
        &pal,
    );
    let area = [0.0, 0.0, p.width(), p.height()];
    let mut labels = Labels::new(area);
    // Every handle first, so that no label covers one.
    for q in sc.subject.iter().chain(match sc.kind {
        ClipKind::Window => &[][..],
        ClipKind::Convex => sc.clip_polygon,
    }) {
        labels.reserve_point(view.to_px(q.each_ref().map(f)), 9.0 * p.ppp);
    }
    let run = sc.run;
    let phase = run.map_or(Phase::Setup, |r| phase_of(r, sc.step));
    let frame = run.and_then(|r| r.frames.get(sc.step)).copied();
    let stage = run.and_then(|r| frame.and_then(|fr| fr.stage).and_then(|s| r.stages.get(s)));
    let current_edge = match phase {
        Phase::Setup | Phase::Result | Phase::Empty => None,
        _ => stage.and_then(|st| run.and_then(|r| r.edges.get(st.edge))),
    };

    // The banner: edge, pair and case.
    let banner = match (phase, run) {
        (Phase::Setup, Some(r)) => Some(match (sc.kind, r.orientation) {
            (ClipKind::Window, _) => lang
                .pick(
                    "Window: the edges L, R, B, T are processed in this order",
                    "Fenster: die Kanten L, R, B, T werden in dieser Reihenfolge bearbeitet",
                )
                .to_string(),
            (_, Some(Orientation::Clockwise)) => lang
                .pick(
                    "Q is clockwise: outward normals n_i = (−Δy, Δx)",
                    "Q läuft im Uhrzeigersinn: Normalen nach außen n_i = (−Δy, Δx)",
                )
                .to_string(),
            _ => lang
                .pick(
                    "Q is counter-clockwise: outward normals n_i = (Δy, −Δx)",
                    "Q läuft gegen den Uhrzeigersinn: Normalen nach außen n_i = (Δy, −Δx)",
                )
                .to_string(),
        }),
        (Phase::StageStart, Some(r)) => stage.map(|st| {
            format!(
                "{} {}: {} {}",
                lang.pick("Clip edge", "Clip-Kante"),
                r.edges[st.edge].label,
                st.input.len(),
                lang.pick(
                    "vertices in the input list",
                    "Eckpunkte in der Eingabeliste"
                ),
            )
        }),
        (Phase::Pair(pi), Some(r)) => stage.and_then(|st| {
            st.pairs.get(pi).map(|pair| {
                format!(
                    "{} · {} {}/{} · {}",
                    r.edges[st.edge].label,
                    lang.pick("pair", "Paar"),
                    pi + 1,
                    st.pairs.len(),
                    case_text(pair, lang)
                )
            })
        }),
        (Phase::StageEnd, Some(r)) => stage.map(|st| {
            format!(
                "{} {}: {} {}",
                lang.pick("Output list of", "Ausgabeliste von"),
                r.edges[st.edge].label,
                st.output.len(),
                lang.pick("vertices", "Eckpunkte")
            )
        }),
        (Phase::Empty, _) => Some(
            lang.pick(
                "The list is empty: nothing is left",
                "Die Liste ist leer: nichts bleibt übrig",
            )
            .to_string(),
        ),
        (Phase::Result, Some(r)) => Some(if r.polygon.is_empty() {
            lang.pick("Nothing is left", "Nichts bleibt übrig")
                .to_string()
        } else {
            format!(
                "{}: {} {}, {} {}",
                lang.pick("Clipped polygon", "Geclipptes Polygon"),
                r.polygon.len(),
                lang.pick("vertices", "Eckpunkte"),
                lang.pick("area", "Fläche"),
                exact_approx(&r.area)
            )
        }),
        _ => None,
    };
    // The banner and the hint first, so that no label covers them.
    if let Some(b) = &banner {
        let w = p.text_width(b, 13.0);
        labels
            .taken
            .push([0.0, 0.0, w + 24.0 * p.ppp, 28.0 * p.ppp]);
    }
    let target = match (sc.kind, sc.edit) {
        (ClipKind::Convex, EditTarget::Clip) => format!("Q{}", sc.clip_polygon.len() + 1),
        _ => format!("P{}", sc.subject.len() + 1),
    };
    let hint = format!(
        "{} {target} · {} · {}",
        lang.pick("click: add", "Klick: neuer Punkt"),
        lang.pick("drag: move", "ziehen: verschieben"),
        lang.pick("right-click: delete", "Rechtsklick: löschen"),
    );
    let hint_w = p.text_width(&hint, 11.0);
    labels.taken.push([
        p.width() - hint_w - 16.0 * p.ppp,
        p.height() - 24.0 * p.ppp,
        p.width(),
        p.height(),
    ]);

    // The inside half-plane of the current edge.
    if let Some(e) = current_edge {
        let n = e.normal.each_ref().map(f);
        let q = e.segment[0].each_ref().map(f);
        // wec(P) = −n·(P − Q) ≥ 0.
        let a = [-n[0], -n[1]];
        let c = n[0] * q[0] + n[1] * q[1];
        let inside = half_plane_in_rect(vlo, vhi, a, c);
        let px: Vec<[f32; 2]> = inside.iter().map(|m| view.to_px(*m)).collect();
        if px.len() >= 3 {
            p.fill_polygon(&px, with_alpha(pal.chosen, 0.09));
        }
        if let Some([l0, l1]) = line_in_rect(vlo, vhi, a, c) {
            p.line(
                view.to_px(l0),
                view.to_px(l1),
                with_alpha(pal.current, 0.55),
                1.5,
                Some(5.0),
            );
        }
    }

    // The clip region.
    let region_px: Vec<[f32; 2]> = match sc.kind {
        ClipKind::Window => {
            let w = sc.window.each_ref().map(f);
            [[w[0], w[1]], [w[2], w[1]], [w[2], w[3]], [w[0], w[3]]]
                .iter()
                .map(|m| view.to_px(*m))
                .collect()
        }
        ClipKind::Convex => px_of(view, sc.clip_polygon),
    };
    if region_px.len() >= 3 {
        p.fill_polygon(&region_px, with_alpha(pal.accent, 0.07));
    }
    if region_px.len() >= 2 {
        p.polyline(&region_px, true, pal.accent, 2.0, None);
    }
    let region_c = centroid(&region_px);

    // The subject polygon as given.
    let subject_px = px_of(view, sc.subject);
    let later = !matches!(phase, Phase::Setup) && frame.and_then(|fr| fr.stage).unwrap_or(0) > 0
        || phase == Phase::Result;
    if subject_px.len() >= 2 {
        if later {
            p.polyline(
                &subject_px,
                true,
                with_alpha(pal.muted, 0.8),
                1.2,
                Some(5.0),
            );
        } else {
            if subject_px.len() >= 3 {
                p.fill_polygon(&subject_px, with_alpha(pal.handle, 0.05));
            }
            p.polyline(&subject_px, true, with_alpha(pal.handle, 0.85), 1.6, None);
        }
    }

    // The stage's input list (from the second edge on it differs from P).
    if let (Some(st), true) = (stage, later && phase != Phase::Result) {
        let input_px = px_of(view, &st.input);
        if input_px.len() >= 2 {
            p.polyline(&input_px, true, with_alpha(pal.handle, 0.85), 1.6, None);
        }
    }

    // The output list so far.
    let emitted: Vec<Point> = match (phase, stage) {
        (Phase::Result, _) => Vec::new(),
        (_, Some(st)) => {
            let k = frame.map_or(0, |fr| fr.emitted).min(st.output.len());
            st.output[..k].to_vec()
        }
        _ => Vec::new(),
    };
    let out_px = px_of(view, &emitted);
    let stage_done = matches!(phase, Phase::StageEnd);
    if out_px.len() >= 2 {
        if stage_done && out_px.len() >= 3 {
            p.fill_polygon(&out_px, with_alpha(pal.chosen, 0.16));
        }
        p.polyline(&out_px, stage_done, pal.chosen, 3.2, None);
    }

    // The clipped polygon.
    if let (Phase::Result, Some(r)) = (phase, run) {
        let poly = px_of(view, &r.polygon);
        if poly.len() >= 3 {
            p.fill_polygon(&poly, with_alpha(pal.chosen, 0.32));
            p.polyline(&poly, true, pal.chosen, 3.2, None);
        }
    }

    // Edge names and outward normals.
    if let Some(r) = run {
        for (i, e) in r.edges.iter().enumerate() {
            let a = view.to_px(e.segment[0].each_ref().map(f));
            let b = view.to_px(e.segment[1].each_ref().map(f));
            let mid = [f32::midpoint(a[0], b[0]), f32::midpoint(a[1], b[1])];
            let n = e.normal.each_ref().map(f);
            // Screen y points down.
            let (nx, ny) = (n[0] as f32, -(n[1] as f32));
            let len = nx.hypot(ny).max(1e-6);
            let is_current = current_edge.is_some_and(|c| std::ptr::eq(c, e));
            let tip = [
                mid[0] + nx / len * 30.0 * p.ppp,
                mid[1] + ny / len * 30.0 * p.ppp,
            ];
            if is_current {
                p.line(a, b, pal.current, 4.5, None);
                // The outward normal, a little off the middle (the pair's arrow may cross there).
                let at = [a[0] + (b[0] - a[0]) * 0.72, a[1] + (b[1] - a[1]) * 0.72];
                let to = [
                    at[0] + nx / len * 30.0 * p.ppp,
                    at[1] + ny / len * 30.0 * p.ppp,
                ];
                p.arrow(at, to, pal.accent, 2.0);
                labels.put(
                    p,
                    [
                        to[0] + nx / len * 9.0 * p.ppp,
                        to[1] + ny / len * 9.0 * p.ppp,
                    ],
                    "n",
                    11.0,
                    pal.accent,
                    with_alpha(pal.bg, 0.8),
                    Align::Center,
                );
            } else if sc.kind == ClipKind::Convex {
                p.arrow(mid, tip, with_alpha(pal.accent, 0.45), 1.2);
            }
            if is_current {
                // At the top (or right) end of the extended edge, clear of the polygons.
                let n = e.normal.each_ref().map(f);
                let q = e.segment[0].each_ref().map(f);
                let ends = line_in_rect(vlo, vhi, [-n[0], -n[1]], n[0] * q[0] + n[1] * q[1]);
                let pos = ends.map_or(tip, |[l0, l1]| {
                    let (a, b) = if (l0[1], l0[0]) >= (l1[1], l1[0]) {
                        (l0, l1)
                    } else {
                        (l1, l0)
                    };
                    let (a, b) = (view.to_px(a), view.to_px(b));
                    let d = (b[0] - a[0]).hypot(b[1] - a[1]).max(1.0);
                    let k = 30.0 * p.ppp / d;
                    [a[0] + (b[0] - a[0]) * k, a[1] + (b[1] - a[1]) * k]
                });
                labels.put(
                    p,
                    pos,
                    &format!("{}. {}: wec = {}", i + 1, e.label, e.formula),
                    12.5,
                    pal.text,
                    with_alpha(pal.current, 0.5),
                    Align::Center,
                );
            } else {
                // The processing order; the window's edges also by name.
                let name = match sc.kind {
                    ClipKind::Window => format!("{}. {}", i + 1, e.label),
                    ClipKind::Convex => format!("{}", i + 1),
                };
                let lpos = [
                    mid[0] + nx / len * 42.0 * p.ppp,
                    mid[1] + ny / len * 42.0 * p.ppp,
                ];
                labels.put(
                    p,
                    lpos,
                    &name,
                    11.0,
                    pal.accent,
                    with_alpha(pal.bg, 0.8),
                    Align::Center,
                );
            }
        }
    }

    // The pair (S, E), its intersection I.
    if let (Phase::Pair(pi), Some(st)) = (phase, stage)
        && let Some(pair) = st.pairs.get(pi)
    {
        let s = view.to_px(pair.s.each_ref().map(f));
        let e = view.to_px(pair.e.each_ref().map(f));
        p.arrow(s, e, with_alpha(pal.current, 0.9), 2.5);
        for (name, at, w) in [("S", s, pair.wec_s.clone()), ("E", e, pair.wec_e.clone())] {
            let inside = w >= Rational::ZERO;
            p.circle(at, 9.0, pal.current, 2.5);
            labels.reserve_point(at, 10.0 * p.ppp);
            let txt = format!(
                "{name}  wec = {} ({})",
                display_exact(w),
                if inside {
                    lang.pick("in", "innen")
                } else {
                    lang.pick("out", "außen")
                }
            );
            let off = if name == "S" { -20.0 } else { 20.0 };
            labels.put(
                p,
                [at[0] + 12.0 * p.ppp, at[1] + off * p.ppp],
                &txt,
                12.0,
                pal.text,
                with_alpha(pal.bg, 0.9),
                Align::Left,
            );
        }
        if let (Some(i_pt), Some(alpha)) = (pair.intersection.clone(), pair.alpha.clone()) {
            let at = view.to_px(i_pt.each_ref().map(f));
            p.circle(at, 7.0, pal.current, 2.5);
            p.disc(at, 3.5, pal.current);
            labels.reserve_point(at, 9.0 * p.ppp);
            labels.put(
                p,
                [at[0] - 12.0 * p.ppp, at[1] - 18.0 * p.ppp],
                &format!("I = {}, α = {}", show_point(&i_pt), display_exact(alpha)),
                12.0,
                pal.text,
                with_alpha(pal.current, 0.3),
                Align::Right,
            );
        }
    }

    // A refused clip polygon: the vertex outside the line of an edge, or the repeated vertex.
    if sc.kind == ClipKind::Convex {
        let q = |i: usize| {
            sc.clip_polygon
                .get(i.wrapping_sub(1))
                .map(|p| p.each_ref().map(f))
        };
        match sc.error {
            Some(ClipError::NotConvex {
                vertex,
                edge_from,
                edge_to,
            }) => {
                if let (Some(a), Some(b), Some(v)) = (q(*edge_from), q(*edge_to), q(*vertex)) {
                    // The line through the edge: a · P + c = 0 with a ⟂ (b − a).
                    let n = [b[1] - a[1], a[0] - b[0]];
                    let c = -(n[0] * a[0] + n[1] * a[1]);
                    if let Some([l0, l1]) = line_in_rect(vlo, vhi, n, c) {
                        p.line(view.to_px(l0), view.to_px(l1), pal.ideal, 1.5, Some(5.0));
                    }
                    p.line(view.to_px(a), view.to_px(b), pal.ideal, 3.5, None);
                    let at = view.to_px(v);
                    p.circle(at, 11.0, pal.ideal, 2.5);
                    labels.put(
                        p,
                        [at[0] + 16.0 * p.ppp, at[1] + 16.0 * p.ppp],
                        &format!(
                            "Q{vertex} {} Q{edge_from}Q{edge_to}",
                            lang.pick("outside the line of", "außerhalb der Geraden durch")
                        ),
                        11.5,
                        pal.ideal,
                        with_alpha(pal.bg, 0.9),
                        Align::Left,
                    );
                }
            }
            Some(ClipError::RepeatedClipVertex { first, .. }) => {
                if let Some(v) = q(*first) {
                    p.circle(view.to_px(v), 11.0, pal.ideal, 2.5);
                }
            }
            Some(ClipError::CollinearClipPolygon) => {
                p.polyline(&region_px, true, pal.ideal, 2.5, Some(5.0));
            }
            _ => {}
        }
    }

    // Handles: the clip region's, then the subject's.
    match sc.kind {
        ClipKind::Window => {
            let w = &sc.window;
            let corners = [
                [w[0].clone(), w[1].clone()],
                [w[2].clone(), w[1].clone()],
                [w[2].clone(), w[3].clone()],
                [w[0].clone(), w[3].clone()],
            ];
            for (i, c) in corners.iter().enumerate() {
                let at = view.to_px(c.each_ref().map(f));
                p.rect(
                    [at[0] - 4.0 * p.ppp, at[1] - 4.0 * p.ppp],
                    [at[0] + 4.0 * p.ppp, at[1] + 4.0 * p.ppp],
                    pal.accent,
                );
                labels.reserve_point(at, 7.0 * p.ppp);
                if i % 2 == 0 {
                    let pos = away(at, region_c, 18.0 * p.ppp);
                    labels.put(
                        p,
                        pos,
                        &show_point(c),
                        11.0,
                        pal.accent,
                        with_alpha(pal.bg, 0.85),
                        Align::Center,
                    );
                }
            }
        }
        ClipKind::Convex => {
            for (i, at) in region_px.iter().enumerate() {
                let editing = sc.edit == EditTarget::Clip;
                p.disc(*at, 4.5, pal.accent);
                if editing {
                    p.circle(*at, 8.0, pal.accent, 1.5);
                }
                labels.reserve_point(*at, 8.0 * p.ppp);
                labels.put(
                    p,
                    away(*at, region_c, 17.0 * p.ppp),
                    &format!("Q{}", i + 1),
                    12.0,
                    pal.accent,
                    with_alpha(pal.bg, 0.85),
                    Align::Center,
                );
            }
        }
    }
    let subject_c = centroid(&subject_px);
    for (i, at) in subject_px.iter().enumerate() {
        p.disc(*at, 4.0, pal.handle);
        p.circle(*at, 7.5, pal.handle, 1.8);
        labels.reserve_point(*at, 8.0 * p.ppp);
        labels.put(
            p,
            away(*at, subject_c, 18.0 * p.ppp),
            &format!("P{}", i + 1),
            12.0,
            pal.text,
            with_alpha(pal.bg, 0.85),
            Align::Center,
        );
    }

    // The output list's numbering (and the clipped polygon's).
    let numbered: Vec<[f32; 2]> = match (phase, run) {
        (Phase::Result, Some(r)) => px_of(view, &r.polygon),
        _ => out_px.clone(),
    };
    let fg = Palette::new(false).bg;
    for (i, at) in numbered.iter().enumerate() {
        let pos = [at[0] + 11.0 * p.ppp, at[1] + 11.0 * p.ppp];
        badge(p, pos, i + 1, pal.chosen, fg);
    }

    if let Some(b) = banner {
        let color = if phase == Phase::Result {
            with_alpha(pal.chosen, 0.25)
        } else {
            with_alpha(pal.current, 0.28)
        };
        p.label(
            [10.0 * p.ppp, 16.0 * p.ppp],
            &b,
            13.0,
            pal.text,
            color,
            Align::Left,
        );
    }
    p.text(
        [p.width() - 8.0 * p.ppp, p.height() - 12.0 * p.ppp],
        &hint,
        11.0,
        pal.muted,
        Align::Right,
    );
}

impl SteppedPanel for ClipPolygonPanel {
    type Algo = ClipPolygonAlgo;
    shell_regions!(ClipPolygonPanel, ClipPolygonAlgo);
    const ID: PanelId = PanelId::ClipPolygon;
    const SALT: &'static str = "clip-polygon";

    fn task_rules(&self) -> Vec<super::practice::Rule> {
        if self.on_edge != EdgeVertex::Twice {
            return Vec::new();
        }
        vec![super::practice::Rule {
            args: vec!["--on-edge".into(), "twice".into()],
            en: "a vertex on a clip edge is written twice, as the course's loop writes it",
            de: "ein Eckpunkt auf einer Clip-Kante wird zweimal ausgegeben, wie in der Schleife des Kurses",
        }]
    }

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        let Ok(i) =
            serde_json::from_value::<PolygonClipInput>(super::practice::numbers_as_text(input))
        else {
            return false;
        };
        self.subject = i.subject;
        self.on_edge = i.on_edge;
        match i.clip {
            ClipRegion::Window(w) => {
                self.kind = ClipKind::Window;
                self.window = w;
            }
            ClipRegion::Convex(p) => {
                self.kind = ClipKind::Convex;
                self.clip_polygon = p;
            }
        }
        true
    }

    fn input(&self, _lang: Lang) -> Result<<ClipPolygonAlgo as Algorithm>::Input, String> {
        Ok(self.input())
    }
}

impl ClipPolygonPanel {
    /// The most vertices the panel's subject and clip polygon take.
    pub const MAX_VERTICES: usize = 64;

    /// Bounds a saved state to what the panel supports; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        super::bounds::len(
            &mut self.subject,
            Self::MAX_VERTICES,
            "subject",
            &mut changed,
        );
        super::bounds::len(
            &mut self.clip_polygon,
            Self::MAX_VERTICES,
            "clip_polygon",
            &mut changed,
        );
        super::bounds::rationals(
            self.subject
                .iter_mut()
                .chain(self.clip_polygon.iter_mut())
                .flatten()
                .chain(self.window.iter_mut()),
            cg_core::clip::MAX_COORD,
            "coordinates",
            &mut changed,
        );
        changed
    }
}
