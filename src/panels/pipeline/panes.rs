//! The pipeline panel's panes: the side pane (second view, matrices) and the trace pane.

use super::view::draw_second_view;
use super::{PipelinePanel, SideView, TraceKind, fmt};
use crate::canvas::hash_of;
use crate::panels::Env;
use crate::widgets::controls::radios;
use crate::widgets::player::Player;
use crate::widgets::trace_view;
use cg_core::i18n::text;
use cg_core::render::Projection;
use cg_core::render::transform::{self, rows};
use glam::{DMat4, DVec3};

impl PipelinePanel {
    pub(super) fn side_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        egui::ScrollArea::vertical()
            .id_salt("pipeline-side-scroll")
            .show(ui, |ui| {
                ui.add_space(4.0);
                ui.horizontal(|ui| {
                    ui.label(
                        egui::RichText::new(lang.pick("Second view", "Zweite Ansicht")).strong(),
                    );
                    let views = [
                        (SideView::Top, ("from above", "von oben")),
                        (SideView::Side, ("from the side", "von der Seite")),
                    ];
                    radios(ui, &mut self.input.side_view, &views, lang);
                });
                let width = ui.available_width();
                let (rect, _) =
                    ui.allocate_exact_size(egui::vec2(width, 250.0), egui::Sense::hover());
                let aspect = self
                    .fb
                    .as_ref()
                    .map_or(1.0, |fb| f64::from(fb.width()) / f64::from(fb.height()));
                let cam = self.input.camera();
                let dark = ui.visuals().dark_mode;
                let view = self.input.side_view;
                // The scene as built (it is rebuilt by the view, after this panel).
                let built = self.scene.as_ref().map(|s| (&s.0, s.1));
                let key = hash_of(
                    &(cam, aspect, built, view, dark, lang, self.input.headlight),
                    47,
                );
                let scene = self.scene.as_ref().map(|s| s.2.clone());
                self.side_canvas.show(ui, rect, key, |p| {
                    draw_second_view(p, scene.as_deref(), &cam, aspect, view, dark, lang);
                });
                ui.add_space(8.0);
                if self.task_trace.is_some() && !self.practice.reveals() {
                    // The matrices are the task's working: they show with the solution.
                    ui.label(egui::RichText::new(lang.pick(
                        "The matrices T_V and T_P of the task's camera are part of the working: \
                         they show here once the solution is shown, or when you explore.",
                        "Die Matrizen T_V und T_P der Kamera der Aufgabe gehören zum Rechenweg: \
                         sie erscheinen hier mit der Lösung oder beim Erkunden.",
                    ))
                    .weak());
                } else {
                    self.matrices_ui(ui, env);
                }
            });
    }

    pub(super) fn matrices_ui(&self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        let d = env.decimals;
        let Some(m) = self.matrices() else {
            return;
        };
        let cam = self.input.camera();
        let [w, h] = m.viewport;
        let aspect = f64::from(w) / f64::from(h);
        ui.label(egui::RichText::new(lang.pick("Matrices", "Matrizen")).strong());
        crate::notation::label(
            ui,
            lang.pick(
                "p_clip = T_P · T_V · M · p_MC (points are columns)",
                "p_clip = T_P · T_V · M · p_MC (Punkte als Spalten)",
            ),
            egui::RichText::weak,
        );
        ui.add_space(4.0);
        let f = cam.frame().ok();
        matrix_ui(
            ui,
            "tv",
            &format!(
                "T_V = [Aᵀ | −AᵀV]  ({})",
                lang.pick("world → viewer", "Welt → Beobachter")
            ),
            &m.view_from_world,
            d,
        );
        if let Some(f) = f {
            numbers_line(
                ui,
                &format!("V = {}   v_z = {}", vec_text(f.eye, d), vec_text(f.z, d)),
            );
        }
        ui.add_space(6.0);
        match cam.projection {
            Projection::Perspective { fovy } => {
                matrix_ui(
                    ui,
                    "tp",
                    &format!(
                        "T_P  ({})",
                        lang.pick(
                            "viewer → clip, perspective",
                            "Beobachter → Clip, perspektivisch"
                        )
                    ),
                    &m.clip_from_view,
                    d,
                );
                if let Ok((b, hh)) = transform::window_from_fov(fovy, aspect, cam.near) {
                    numbers_line(
                        ui,
                        &format!(
                            "h = 2n·tan(fovy/2) = {}   b = h·W/H = {}",
                            fmt(hh, d),
                            fmt(b, d)
                        ),
                    );
                    crate::notation::label(
                        ui,
                        &format!(
                            "T_P = (1/n)·glFrustum(−b/2, b/2, −h/2, h/2, n, f), n = {}, f = {}",
                            fmt(cam.near, d),
                            fmt(cam.far, d)
                        ),
                        |t| t.small().weak(),
                    );
                }
            }
            Projection::Orthographic { height } => {
                matrix_ui(
                    ui,
                    "to",
                    &format!(
                        "T_O  ({})",
                        lang.pick(
                            "viewer → clip, orthographic",
                            "Beobachter → Clip, orthographisch"
                        )
                    ),
                    &m.clip_from_view,
                    d,
                );
                let b = height * aspect;
                numbers_line(
                    ui,
                    &format!(
                        "x ∈ [{}, {}], y ∈ [{}, {}], z ∈ [−f, −n] = [{}, {}]",
                        fmt(-b / 2.0, d),
                        fmt(b / 2.0, d),
                        fmt(-height / 2.0, d),
                        fmt(height / 2.0, d),
                        fmt(-cam.far, d),
                        fmt(-cam.near, d)
                    ),
                );
                if let Ok(bad) = transform::orthographic_course_pitfall(
                    [-b / 2.0, b / 2.0],
                    [-height / 2.0, height / 2.0],
                    [-cam.far, -cam.near],
                ) {
                    let z = |zv: f64| transform::apply(&bad, DVec3::new(0.0, 0.0, zv)).z;
                    let warn = ui.visuals().warn_fg_color;
                    crate::notation::label(
                        ui,
                        &format!(
                            "{} (0, 0, 2/Δz, −2z_min/Δz + 1) {} z = −n ↦ {}, z = −f ↦ {}",
                            lang.pick("Pitfall: the z row", "Falle: die z-Zeile"),
                            lang.pick("would map", "bildet ab:"),
                            fmt(z(-cam.near), d),
                            fmt(z(-cam.far), d),
                        ),
                        |t| t.small().color(warn),
                    );
                }
            }
        }
        ui.add_space(6.0);
        matrix_ui(
            ui,
            "vp",
            &format!(
                "{}  ({w} × {h})",
                lang.pick(
                    "Window to viewport, NDC → RC",
                    "Window-to-Viewport-Mapping, NDC → RC"
                )
            ),
            &m.raster_from_ndc,
            d,
        );
        numbers_line(
            ui,
            &format!(
                "x_r = (x+1)/2·{w}   y_r = (1−y)/2·{h}   {} = (z+1)/2",
                lang.pick("depth", "Tiefe")
            ),
        );
    }

    pub(super) fn trace_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        ui.add_space(4.0);
        let mut player = std::mem::take(&mut self.player);
        ui.horizontal_wrapped(|ui| {
            ui.label(egui::RichText::new(lang.pick("Trace", "Trace")).strong());
            if self.task_trace.is_some() {
                ui.label(lang.pick("the task's point P", "der Punkt P der Aufgabe"));
                let len = self.shown_trace().map_or(0, |t| t.steps.len());
                player.clamp(len);
                player.tick(ui.ctx(), len);
                ui.separator();
                player.ui(ui, len, lang);
                return;
            }
            let before = self.input.trace_kind;
            let kinds = [
                (TraceKind::Vertex, ("vertex", "Eckpunkt")),
                (TraceKind::Pixel, ("pixel", "Pixel")),
            ];
            radios(ui, &mut self.input.trace_kind, &kinds, lang);
            if self.input.trace_kind != before {
                player.step = 0;
                player.playing = false;
            }
            let len = self.shown_trace().map_or(0, |t| t.steps.len());
            player.clamp(len);
            player.tick(ui.ctx(), len);
            ui.separator();
            player.ui(ui, len, lang);
        });
        ui.separator();
        self.trace_body_ui(ui, env, &mut player);
        self.player = player;
    }

    pub(super) fn trace_body_ui(&self, ui: &mut egui::Ui, env: Env, player: &mut Player) {
        let lang = env.lang;
        let step = player.step;
        let err = match self.input.trace_kind {
            _ if self.task_trace.is_some() => None,
            TraceKind::Vertex => self.vertex_trace.as_ref().and_then(|r| r.as_ref().err()),
            TraceKind::Pixel => self.pixel_trace.as_ref().and_then(|r| r.as_ref().err()),
        };
        if let Some(e) = err {
            ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {e}"));
        }
        let Some(trace) = self.shown_trace() else {
            let hint = match (self.pick, self.input.trace_kind) {
                (None, _) => lang.pick(
                    "Click on the image: the nearest vertex of the face you hit and the pixel you hit are followed through the pipeline, step by step.",
                    "Klicken Sie ins Bild: der nächste Eckpunkt des getroffenen Dreiecks und das getroffene Pixel werden Schritt für Schritt durch die Pipeline verfolgt.",
                ),
                (Some(_), TraceKind::Vertex) => lang.pick(
                    "No triangle is seen at the clicked pixel, so there is no vertex to follow; the pixel trace shows the background.",
                    "Am angeklickten Pixel ist kein Dreieck zu sehen, also gibt es keinen Eckpunkt; der Pixel-Trace zeigt den Hintergrund.",
                ),
                (Some(_), TraceKind::Pixel) => "",
            };
            ui.label(egui::RichText::new(hint).weak());
            return;
        };
        let mut jump = None;
        let left_width = (ui.available_width() * 0.42).clamp(260.0, 560.0);
        let height = ui.available_height();
        // A new pick gets fresh column widths (a table measures its columns as it goes).
        let pick = self.pick.map(|p| (p.pixel, p.vertex));
        let task = self.task_trace.is_some();
        ui.push_id(
            ("pipeline-trace", pick, self.input.trace_kind, task),
            |ui| {
                ui.horizontal_top(|ui| {
                    ui.vertical(|ui| {
                        ui.set_width(left_width);
                        egui::ScrollArea::vertical()
                            .id_salt("pipeline-trace-left")
                            .max_height(height)
                            .show(ui, |ui| {
                                ui.label(egui::RichText::new(trace.title_text(lang)).strong());
                                trace_view::explanation_ui(ui, trace, step, lang, env.decimals);
                                ui.add_space(4.0);
                                trace_view::pseudocode_ui(ui, trace, step, lang);
                                ui.add_space(4.0);
                                trace_view::variables_ui(ui, trace, step, env.decimals);
                            });
                    });
                    ui.separator();
                    egui::ScrollArea::both()
                        .id_salt("pipeline-trace-right")
                        .max_height(height)
                        .show(ui, |ui| {
                            ui.vertical(|ui| {
                                // Cells such as λ = (0.2, 0.3, 0.5) must not wrap: the table sizes
                                // its columns by what the cells use.
                                ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
                                let current_row = trace.steps.get(step).and_then(|s| s.row);
                                ui.label(
                                    egui::RichText::new(text(&trace.table.title, lang)).strong(),
                                );
                                if let Some(s) = trace_view::table_ui(
                                    ui,
                                    &trace.table,
                                    current_row,
                                    env.decimals,
                                    lang,
                                    player.playing,
                                    true,
                                ) {
                                    jump = Some(s);
                                }
                                let tables = trace
                                    .steps
                                    .get(step)
                                    .map(|s| s.tables.as_slice())
                                    .unwrap_or_default();
                                for table in tables {
                                    ui.add_space(4.0);
                                    ui.label(
                                        egui::RichText::new(text(&table.title, lang)).strong(),
                                    );
                                    trace_view::table_ui(
                                        ui,
                                        table,
                                        None,
                                        env.decimals,
                                        lang,
                                        false,
                                        true,
                                    );
                                }
                            });
                        });
                });
            },
        );
        if let Some(s) = jump {
            player.step = s;
            player.playing = false;
        }
    }
}

pub(super) fn vec_text(v: DVec3, d: usize) -> String {
    format!("({}, {}, {})", fmt(v.x, d), fmt(v.y, d), fmt(v.z, d))
}

/// A 4 × 4 matrix as a grid of right-aligned numbers under its title.
pub(super) fn matrix_ui(ui: &mut egui::Ui, id: &str, title: &str, m: &DMat4, decimals: usize) {
    crate::notation::label(ui, title, |t| t.strong().small());
    egui::Frame::group(ui.style())
        .inner_margin(egui::Margin::symmetric(8, 4))
        .show(ui, |ui| {
            egui::Grid::new(("pipeline-matrix", id))
                .num_columns(4)
                .spacing([14.0, 2.0])
                .min_col_width(54.0)
                .show(ui, |ui| {
                    for r in rows(m) {
                        for x in r {
                            ui.with_layout(
                                egui::Layout::right_to_left(egui::Align::Center),
                                |ui| {
                                    ui.label(egui::RichText::new(fmt(x, decimals)).monospace());
                                },
                            );
                        }
                        ui.end_row();
                    }
                });
        });
}

/// A line of numbers under a matrix, small and in monospace.
fn numbers_line(ui: &mut egui::Ui, text: &str) {
    crate::notation::label(ui, text, |t| t.monospace().small());
}
