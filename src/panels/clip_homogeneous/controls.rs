//! The homogeneous-clipping panel's controls and its table of window edge coordinates.

use super::{ClipHomogeneousPanel, PrimitiveKind, ViewAxis, plane_index};
use crate::canvas::text::{show_point, subscript};
use crate::panels::presets_ui;
use crate::widgets::number::rational_edit;
use cg_core::clip::{self, BitOrder, Edge};
use cg_core::i18n::text;
use cg_core::{Lang, Rational};

impl ClipHomogeneousPanel {
    pub(super) fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let before = self.input();
        // Two columns: the clip coordinates on the left, the settings on the right.
        ui.horizontal_top(|ui| {
            let names = self.names();
            let warn = ui.visuals().warn_fg_color;
            egui::Grid::new("clip-hom-vertices")
                .spacing([5.0, 3.0])
                .show(ui, |ui| {
                    for (i, name) in names.iter().enumerate() {
                        ui.label(
                            egui::RichText::new(format!("{name} ="))
                                .strong()
                                .monospace(),
                        );
                        for (c, axis) in ["x", "y", "z", "w"].iter().enumerate() {
                            rational_edit(
                                ui,
                                egui::Id::unique(("clip-hom-v", i, c)),
                                &mut self.vertices[i][c],
                                &format!("{axis}{}", subscript(i + 1)),
                                lang,
                            );
                        }
                        if self.vertices[i][3] <= Rational::ZERO {
                            ui.label(
                                egui::RichText::new(
                                    lang.pick("w ≤ 0: behind the eye", "w ≤ 0: hinter dem Auge"),
                                )
                                .color(warn),
                            );
                        } else {
                            ui.label("");
                        }
                        ui.end_row();
                    }
                });
            ui.add_space(12.0);
            ui.separator();
            ui.vertical(|ui| {
                ui.horizontal(|ui| {
                    ui.label(egui::RichText::new(lang.pick("Primitive", "Primitiv")).strong());
                    ui.radio_value(
                        &mut self.kind,
                        PrimitiveKind::Point,
                        lang.pick("Point", "Punkt"),
                    );
                    ui.radio_value(
                        &mut self.kind,
                        PrimitiveKind::Segment,
                        lang.pick("Segment", "Strecke"),
                    );
                    ui.radio_value(
                        &mut self.kind,
                        PrimitiveKind::Triangle,
                        lang.pick("Triangle", "Dreieck"),
                    );
                });
                ui.horizontal(|ui| {
                    ui.label(lang.pick("Bit order:", "Bitreihenfolge:"));
                    ui.radio_value(&mut self.bits, BitOrder::Lrbt, "LRBTNF")
                        .on_hover_text(lang.pick("left bit first: L", "linkes Bit zuerst: L"));
                    ui.radio_value(&mut self.bits, BitOrder::Tbrl, "FNTBRL")
                        .on_hover_text(lang.pick("left bit first: F", "linkes Bit zuerst: F"));
                });
                ui.horizontal(|ui| {
                    let presets = clip::homogeneous_presets();
                    let names: Vec<String> = presets.iter().map(|(k, _)| text(k, lang)).collect();
                    let current = presets.iter().position(|(_, p)| self.shows(p));
                    if let Some(i) = presets_ui(ui, "clip-homogeneous", &names, current, lang) {
                        let bits = self.bits;
                        self.set_input(&presets[i].1);
                        self.bits = bits;
                    }
                    ui.add_space(8.0);
                    let follow = lang.pick("plane of the step", "Ebene des Schritts");
                    let shown = match self.axis {
                        ViewAxis::Follow => follow,
                        ViewAxis::X => "x–w (L, R)",
                        ViewAxis::Y => "y–w (B, T)",
                        ViewAxis::Z => "z–w (N, F)",
                    };
                    egui::ComboBox::from_label(lang.pick("left view", "linke Ansicht"))
                        .selected_text(shown)
                        .show_ui(ui, |ui| {
                            ui.selectable_value(&mut self.axis, ViewAxis::Follow, follow);
                            ui.selectable_value(&mut self.axis, ViewAxis::X, "x–w (L, R)");
                            ui.selectable_value(&mut self.axis, ViewAxis::Y, "y–w (B, T)");
                            ui.selectable_value(&mut self.axis, ViewAxis::Z, "z–w (N, F)");
                        });
                });
            });
        });
        if self.input() != before {
            self.shell.pending_step = Some(0);
            // The trace views were drawn for the old input: draw again at once.
            ui.ctx().request_repaint();
        }
    }
}

impl ClipHomogeneousPanel {
    /// The WEC table: one row per vertex, the current plane's column highlighted.
    pub(super) fn wec_ui(&self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let Some(run) = self.run() else {
            return;
        };
        let frame = run.frames.get(step).cloned();
        let plane = frame.and_then(|fr| fr.plane);
        // The first steps compute one vertex's WEC each.
        let vertex_step = (step < run.vertices.len()).then_some(step);
        let hl = if ui.visuals().dark_mode {
            egui::Color32::from_rgb(70, 62, 20)
        } else {
            egui::Color32::from_rgb(255, 240, 170)
        };
        let bad = ui.visuals().error_fg_color;
        let warn = ui.visuals().warn_fg_color;
        ui.separator();
        ui.label(
            egui::RichText::new(lang.pick(
                "Window edge coordinates in clip space (inside: all ≥ 0)",
                "Fensterkantenkoordinaten im Clip-Raum (innen: alle ≥ 0)",
            ))
            .strong(),
        );
        egui::ScrollArea::horizontal()
            .id_salt("clip-hom-wec")
            .show(ui, |ui| {
                egui::Grid::new("clip-hom-wec-grid")
                    .striped(true)
                    .spacing([10.0, 2.0])
                    .min_col_width(0.0)
                    .show(ui, |ui| {
                        // Two header rows: the plane, then its WEC.
                        ui.label("");
                        ui.label("");
                        for e in Edge::CLIP_SPACE {
                            let t = egui::RichText::new(e.symbol()).monospace();
                            ui.label(if plane == Some(e) {
                                t.strong().background_color(hl)
                            } else {
                                t.weak()
                            });
                        }
                        ui.label(egui::RichText::new(lang.pick("outcode", "Outcode")).weak());
                        ui.label("");
                        ui.end_row();
                        ui.label(egui::RichText::new(lang.pick("vertex", "Eckpunkt")).weak());
                        ui.label(egui::RichText::new("(x, y, z, w)").weak());
                        for e in Edge::CLIP_SPACE {
                            let t = egui::RichText::new(e.clip_space_formula()).monospace();
                            ui.label(if plane == Some(e) {
                                t.strong().background_color(hl)
                            } else {
                                t.weak()
                            });
                        }
                        ui.label(
                            egui::RichText::new(run.bits.letters(&Edge::CLIP_SPACE))
                                .monospace()
                                .weak(),
                        );
                        ui.label(egui::RichText::new(lang.pick("÷ w first", "zuerst ÷ w")).weak());
                        ui.end_row();
                        for (i, name) in self.names().iter().enumerate() {
                            let (Some(v), Some(w), Some(oc)) =
                                (run.vertices.get(i), run.wec.get(i), run.outcodes.get(i))
                            else {
                                continue;
                            };
                            let on = vertex_step == Some(i);
                            let mono = |s: String| {
                                let t = egui::RichText::new(s).monospace();
                                if on {
                                    t.strong().background_color(hl)
                                } else {
                                    t
                                }
                            };
                            ui.label(mono((*name).to_string()));
                            ui.label(mono(show_point(v)));
                            for (k, val) in w.iter().enumerate() {
                                let mut t =
                                    egui::RichText::new(display_exact(val.clone())).monospace();
                                if *val < Rational::ZERO {
                                    t = t.color(bad).strong();
                                }
                                if plane.is_some_and(|p| plane_index(p) == k) || on {
                                    t = t.background_color(hl);
                                }
                                ui.label(t);
                            }
                            ui.label(mono(oc.bits(run.bits, &Edge::CLIP_SPACE)));
                            let first = run.divided_first.get(i).cloned().flatten();
                            let cube = first.clone().is_some_and(|d| {
                                d.iter()
                                    .all(|c| *c >= -Rational::ONE && *c <= Rational::ONE)
                            });
                            let misleading = cube && !oc.is_zero();
                            let s = first.map_or_else(
                                || {
                                    lang.pick("w = 0: no divide", "w = 0: keine Division")
                                        .to_string()
                                },
                                |d| show_point(&d),
                            );
                            let t = egui::RichText::new(if misleading {
                                format!(
                                    "{s}  {}",
                                    lang.pick(
                                        "⚠ in the cube, yet outside",
                                        "⚠ im Würfel, aber außen"
                                    )
                                )
                            } else {
                                s
                            })
                            .monospace();
                            ui.label(if misleading { t.color(warn) } else { t.weak() });
                            ui.end_row();
                        }
                    });
            });
    }
}

pub(super) fn display_exact(r: Rational) -> String {
    cg_core::Value::exact(r).to_string()
}
