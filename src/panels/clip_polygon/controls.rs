//! The polygon-clipping panel's controls: the clip region, the course's rule, the presets,
//! the window and the vertex lists.

use super::{ClipKind, ClipPolygonPanel, EditTarget};
use crate::canvas::text::subscript;
use crate::panels::presets_ui;
use crate::widgets::controls::{hint_button, radios, titled_radios, window_row};
use crate::widgets::number::rational_edit;
use cg_core::Lang;
use cg_core::clip::{self, ClipRegion, EdgeVertex, Point};
use cg_core::i18n::text;

impl ClipPolygonPanel {
    pub(super) fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let before = self.input();
        ui.vertical(|ui| {
            ui.horizontal_wrapped(|ui| {
                let kinds = [
                    (
                        ClipKind::Window,
                        ("Window (L, R, B, T)", "Fenster (L, R, B, T)"),
                    ),
                    (
                        ClipKind::Convex,
                        ("Convex clip polygon Q", "Konvexes Clip-Polygon Q"),
                    ),
                ];
                let title = ("Clip region", "Clip-Bereich");
                titled_radios(ui, title, &mut self.kind, &kinds, lang);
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
                    self.set_input(presets[i].1.clone());
                    self.edit = EditTarget::Subject;
                }
            });
            ui.horizontal_wrapped(|ui| match self.kind {
                ClipKind::Window => {
                    let (id, window) = (egui::Id::unique("clip-poly-win"), &mut self.window);
                    window_row(ui, id, window, &["x_min", "y_min", "x_max", "y_max"], lang);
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
                    let targets = [
                        (EditTarget::Subject, ("polygon P", "Polygon P")),
                        (EditTarget::Clip, ("clip polygon Q", "Clip-Polygon Q")),
                    ];
                    radios(ui, &mut self.edit, &targets, lang);
                    ui.add_space(8.0);
                    let hint = (
                        "Reverse the vertex order of Q: the result stays the same",
                        "Reihenfolge der Eckpunkte von Q umkehren: das Ergebnis bleibt gleich",
                    );
                    if hint_button(ui, ("⇄ Reverse Q", "⇄ Q umkehren"), hint, lang) {
                        self.clip_polygon.reverse();
                    }
                    // The orientation itself is the canvas's banner ("Q is counter-clockwise:
                    // outward normals n_i = ..."); here only how it is found.
                    ui.add_space(8.0);
                    ui.label(
                        egui::RichText::new(lang.pick(
                            "either vertex order: found from the signed area",
                            "beide Reihenfolgen: aus der orientierten Fläche bestimmt",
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
}

/// The coordinates of a polygon as a table: one column per vertex, rows x, y and delete.
pub(super) fn vertex_grid(ui: &mut egui::Ui, name: &str, pts: &mut Vec<Point>, lang: Lang) {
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
                                lang,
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
