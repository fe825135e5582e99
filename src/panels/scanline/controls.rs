//! The scanline panel's controls: the vertex list, the rules and switches, the presets.

use super::{COORD_LIMIT, Edit, ScanlinePanel, VERTEX_COLOURS};
use crate::canvas::text::subscript;
use crate::panels::presets_ui;
use crate::widgets::controls::{hint_button, labelled_drag};
use cg_core::Lang;
use cg_core::i18n::text;
use cg_core::scanline::{self, Removal, Rule};

impl ScanlinePanel {
    pub(super) fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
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
                        let name = ui.label(egui::RichText::new(format!("P{}", subscript(n))).strong());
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
                            labelled_drag(
                                ui,
                                letter,
                                egui::DragValue::new(&mut v[axis])
                                    .range(-COORD_LIMIT..=COORD_LIMIT)
                                    .speed(0.1),
                            );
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
                let hint = (
                    "start a new polygon: click its vertices on the grid, then close it",
                    "neues Polygon: Eckpunkte auf das Raster klicken, dann schließen",
                );
                if hint_button(ui, ("Clear", "Leeren"), hint, lang) {
                    self.vertices.clear();
                    self.colours.clear();
                    self.closed = false;
                    edit = Some(Edit::Restart);
                }
                let hint = (
                    "turn the polygon by 90° (with its colours): does the fill turn with it?",
                    "Polygon um 90° drehen (mit seinen Farben): dreht sich die Füllung mit?",
                );
                if hint_button(ui, ("⟲ 90°", "⟲ 90°"), hint, lang)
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
}
