//! The Phong panel's inputs: the number, vector and RGB-term editors, the light kinds, the
//! controls grid and the light tabs.

use super::{PhongPanel, SHEET_LIGHTS};
use crate::panels::presets_ui;
use crate::widgets::controls::tuple_fields;
use crate::widgets::number::{Field, FieldName, number_field};
use cg_core::Lang;
use cg_core::i18n::text;
use cg_core::phong::{self, Light, LightKind, Model, PhongInput, Term};
use cg_core::render::Shading;
use cg_core::trace::format_decimal;
use glam::DVec3;

pub(super) fn shading_name(s: Shading, lang: Lang) -> &'static str {
    match s {
        Shading::Flat => lang.pick("Flat shading", "Flat Shading"),
        Shading::Gouraud => lang.pick("Gouraud shading", "Gouraud-Shading"),
        _ => lang.pick("Phong shading", "Phong-Shading"),
    }
}

/// How a number is shown in its field (a [`Field::show`], hence the reference).
#[allow(clippy::trivially_copy_pass_by_ref)]
pub(super) fn show_num(x: &f64) -> String {
    format_decimal(*x, 6).replace('-', "−")
}

/// A number field without a visible label (the sheet shows the name once); `name` is its
/// accessible name. Keeps what was typed while it does not parse. Returns true on a change.
pub(super) fn num_edit(
    ui: &mut egui::Ui,
    id: egui::Id,
    value: &mut f64,
    name: &str,
    lang: Lang,
) -> bool {
    let field = Field {
        show: show_num,
        ..Field::new(id, FieldName::Hidden(name), 46.0, lang)
    };
    number_field(ui, value, &field)
}

/// `symbol =` and a [`num_edit`] with the id `id` and the accessible name `name`.
pub(super) fn symbol_edit(
    ui: &mut egui::Ui,
    symbol: &str,
    id: &str,
    value: &mut f64,
    name: &str,
    lang: Lang,
) -> bool {
    crate::notation::label(ui, &format!("{symbol} ="), egui::RichText::strong);
    num_edit(ui, egui::Id::unique(id), value, name, lang)
}

/// `name = (x, y, z)` with three fields named `name x`, `name y`, `name z`.
pub(super) fn vec_edit(
    ui: &mut egui::Ui,
    salt: &str,
    v: &mut DVec3,
    name: &str,
    lang: Lang,
) -> bool {
    crate::notation::label(ui, &format!("{name} ="), egui::RichText::strong);
    ui.spacing_mut().item_spacing.x = 2.0;
    ui.label("(");
    let mut a = v.to_array();
    let changed = tuple_fields(ui, &mut a, |ui, i, x| {
        let id = egui::Id::unique(("phong-vec", salt, i));
        num_edit(ui, id, x, &format!("{name} {}", ["x", "y", "z"][i]), lang)
    });
    ui.spacing_mut().item_spacing.x = 8.0;
    if changed {
        *v = DVec3::from_array(a);
    }
    changed
}

/// `name = g` (grey) or `name = (r, g, b)`, with a switch between the two.
pub(super) fn term_edit(
    ui: &mut egui::Ui,
    salt: &str,
    t: &mut Term,
    name: &str,
    lang: Lang,
) -> bool {
    crate::notation::label(ui, &format!("{name} ="), egui::RichText::strong);
    let mut changed = false;
    ui.spacing_mut().item_spacing.x = 2.0;
    match t {
        Term::Grey(g) => {
            changed |= num_edit(ui, egui::Id::unique(("phong-term", salt)), g, name, lang);
        }
        Term::Rgb(c) => {
            ui.label("(");
            changed |= tuple_fields(ui, c, |ui, i, x| {
                let id = egui::Id::unique(("phong-term", salt, i));
                num_edit(ui, id, x, &format!("{name} {}", ["R", "G", "B"][i]), lang)
            });
        }
    }
    ui.spacing_mut().item_spacing.x = 3.0;
    let rgb = !t.is_grey();
    let toggle = ui
        .selectable_label(rgb, egui::RichText::new("RGB").small())
        .accessible_name(format!("{name} RGB"))
        .on_hover_text(lang.pick(
            "one value for every channel, or one per channel (R, G, B)",
            "ein Wert für alle Kanäle oder einer je Kanal (R, G, B)",
        ));
    if toggle.clicked() {
        *t = match *t {
            Term::Grey(g) => Term::Rgb([g; 3]),
            Term::Rgb(c) => Term::Grey(c[0]),
        };
        changed = true;
    }
    ui.spacing_mut().item_spacing.x = 8.0;
    ui.add_space(10.0);
    changed
}

/// The light kinds the sheet offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Kind {
    Point,
    Directional,
    Spot,
}

pub(super) fn kind_of(k: &LightKind) -> Kind {
    match k {
        LightKind::Point { .. } => Kind::Point,
        LightKind::Directional { .. } => Kind::Directional,
        LightKind::Spot { .. } => Kind::Spot,
    }
}

/// `kind` converted to `to`, keeping the light's direction at P: a point light at L becomes the
/// directional light `l = L − P`, a spot at L aimed at P, and back.
pub(super) fn convert_kind(kind: LightKind, to: Kind, p: DVec3) -> LightKind {
    let position = match kind {
        LightKind::Point { position } | LightKind::Spot { position, .. } => position,
        LightKind::Directional { direction } => p + direction,
    };
    match to {
        Kind::Point => LightKind::Point { position },
        Kind::Directional => LightKind::Directional {
            direction: position - p,
        },
        Kind::Spot => match kind {
            LightKind::Spot { .. } => kind,
            _ => LightKind::Spot {
                position,
                direction: p - position,
                exponent: 2.0,
                cutoff_deg: 30.0,
            },
        },
    }
}

impl PhongPanel {
    pub(super) fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let before = self.input.clone();
        let mut preset = None;
        ui.vertical(|ui| {
            egui::Grid::new("phong-sheet")
                .num_columns(2)
                .spacing([14.0, 5.0])
                .show(ui, |ui| {
                    let head = |ui: &mut egui::Ui, s: &str| {
                        ui.label(
                            egui::RichText::new(s)
                                .strong()
                                .color(ui.visuals().weak_text_color()),
                        );
                    };
                    head(ui, lang.pick("Surface, viewer", "Fläche, Beobachter"));
                    ui.horizontal(|ui| {
                        vec_edit(ui, "p", &mut self.input.point, "P", lang);
                        ui.add_space(10.0);
                        vec_edit(ui, "n", &mut self.input.normal, "n", lang);
                        ui.add_space(10.0);
                        vec_edit(ui, "v", &mut self.input.viewer, "V", lang);
                    });
                    ui.end_row();

                    head(ui, lang.pick("Light", "Lichtquelle"));
                    ui.horizontal(|ui| self.light_ui(ui, lang));
                    ui.end_row();
                    if self.shows_spot() {
                        head(ui, "Spot");
                        ui.horizontal(|ui| self.spot_ui(ui, lang));
                        ui.end_row();
                    }

                    head(ui, lang.pick("Intensities", "Intensitäten"));
                    ui.horizontal(|ui| {
                        let j = self.light_tab;
                        if let Some(l) = self.input.lights.get_mut(j) {
                            term_edit(ui, "la", &mut l.ambient, "L_a", lang);
                            term_edit(ui, "ld", &mut l.diffuse, "L_d", lang);
                            term_edit(ui, "ls", &mut l.specular, "L_s", lang);
                        }
                    });
                    ui.end_row();

                    head(ui, lang.pick("Material", "Material"));
                    ui.horizontal(|ui| {
                        let m = &mut self.input.material;
                        term_edit(ui, "ka", &mut m.ambient, "k_a", lang);
                        term_edit(ui, "kd", &mut m.diffuse, "k_d", lang);
                        term_edit(ui, "ks", &mut m.specular, "k_s", lang);
                        symbol_edit(
                            ui,
                            "n",
                            "phong-shininess",
                            &mut m.shininess,
                            lang.pick("n (shininess)", "n (Reflexionsexponent)"),
                            lang,
                        );
                    });
                    ui.end_row();

                    head(ui, lang.pick("Model", "Modell"));
                    ui.horizontal_wrapped(|ui| {
                        ui.radio_value(&mut self.input.model, Model::Phong, "Phong")
                            .on_hover_text(crate::notation::widget_text(ui, "cos α = l̂·r̂_v"));
                        ui.radio_value(&mut self.input.model, Model::BlinnPhong, "Blinn–Phong")
                            .on_hover_text("cos α = n̂·ĥ");
                        ui.add_space(10.0);
                        ui.checkbox(
                            &mut self.input.drop_specular_when_unlit,
                            lang.pick("no highlight where n̂·l̂ ≤ 0", "kein Glanzlicht, wo n̂·l̂ ≤ 0"),
                        )
                        .on_hover_text(lang.pick(
                            "I_s = 0 where the light is behind the surface (default). The \
                             course's formula keeps the term: switch this off for the exam's \
                             answer.",
                            "I_s = 0, wo das Licht hinter der Fläche liegt (Standard). Die \
                             Formel des Kurses behält den Term: für die Antwort der Klausur \
                             ausschalten.",
                        ));
                        let spot = crate::notation::widget_text(
                            ui,
                            lang.pick("spot scales I_a too", "Spot skaliert auch I_a"),
                        );
                        ui.checkbox(&mut self.input.spot_scales_ambient, spot)
                            .on_hover_text(lang.pick(
                            "The course's convention: a spot light's factor f scales the whole \
                             light, the ambient term included. Off (default): f scales only the \
                             diffuse and specular terms, as OpenGL does.",
                            "Konvention des Kurses: der Faktor f eines Spots skaliert das ganze \
                             Licht, auch den ambienten Term. Aus (Standard): f skaliert nur den \
                             diffusen und den spiegelnden Term, wie OpenGL.",
                        ));
                        ui.add_space(10.0);
                        let presets = phong::presets();
                        let names: Vec<String> =
                            presets.iter().map(|(k, _)| text(k, lang)).collect();
                        // The spot convention is a setting, not part of a preset.
                        let current = presets.iter().position(|(_, p)| {
                            PhongInput {
                                spot_scales_ambient: self.input.spot_scales_ambient,
                                ..p.clone()
                            } == self.input
                        });
                        preset = presets_ui(ui, "phong", &names, current, lang)
                            .and_then(|i| presets.into_iter().nth(i))
                            .map(|(_, input)| input);
                    });
                    ui.end_row();
                });
        });
        if let Some(p) = preset {
            let spot_scales_ambient = self.input.spot_scales_ambient;
            self.input = PhongInput {
                spot_scales_ambient,
                ..p
            };
            self.light_tab = 0;
            self.shell.pending_step = Some(0);
        } else if self.input != before {
            // Keep the step: the same line of the new computation shows what changed.
            self.light_tab = self
                .light_tab
                .min(self.input.lights.len().saturating_sub(1));
        }
    }

    /// The light tabs, the kind and the geometry of the light shown, and buttons to add or
    /// remove a light.
    pub(super) fn light_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let n = self.input.lights.len();
        self.light_tab = self.light_tab.min(n.saturating_sub(1));
        if n > 1 {
            for j in 0..n {
                let name = format!("{} {}", lang.pick("Light", "Lichtquelle"), j + 1);
                ui.selectable_value(&mut self.light_tab, j, format!("{}", j + 1))
                    .accessible_name(&name)
                    .on_hover_text(name);
            }
            ui.add_space(8.0);
        }
        self.light_geometry_ui(ui, lang);
        ui.add_space(10.0);
        if n < SHEET_LIGHTS
            && ui
                .small_button(lang.pick("+ light", "+ Licht"))
                .on_hover_text(lang.pick(
                    "add a light (the terms of all lights are summed)",
                    "Lichtquelle hinzufügen (die Anteile aller Lichtquellen werden summiert)",
                ))
                .clicked()
        {
            self.input.lights.push(Light {
                kind: LightKind::Directional {
                    direction: DVec3::Z,
                },
                ..Light::white_point(DVec3::ZERO)
            });
            self.light_tab = self.input.lights.len() - 1;
        }
        if n > 1
            && ui
                .small_button("−")
                .on_hover_text(lang.pick("remove this light", "diese Lichtquelle entfernen"))
                .clicked()
        {
            self.input.lights.remove(self.light_tab);
            self.light_tab = self.light_tab.min(self.input.lights.len() - 1);
        }
    }

    /// The kind and the geometry of the light shown.
    pub(super) fn light_geometry_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let p = self.input.point;
        let j = self.light_tab;
        let Some(light) = self.input.lights.get_mut(j) else {
            ui.label(lang.pick(
                "no light: add one with “+ light”",
                "keine Lichtquelle: mit „+ Licht“ hinzufügen",
            ));
            return;
        };
        let mut kind = kind_of(&light.kind);
        let before = kind;
        ui.radio_value(&mut kind, Kind::Point, lang.pick("point", "Punktlicht"));
        ui.radio_value(
            &mut kind,
            Kind::Directional,
            lang.pick("directional", "Richtungslicht"),
        );
        ui.radio_value(&mut kind, Kind::Spot, lang.pick("spot", "Spotlicht"));
        if kind != before {
            light.kind = convert_kind(light.kind, kind, p);
        }
        ui.add_space(10.0);
        match &mut light.kind {
            LightKind::Point { position } => {
                vec_edit(ui, "l-pos", position, "L", lang);
            }
            LightKind::Directional { direction } => {
                vec_edit(ui, "l-dir", direction, "l", lang);
                ui.label(
                    egui::RichText::new(lang.pick("(towards the light)", "(zum Licht hin)")).weak(),
                );
            }
            LightKind::Spot { position, .. } => {
                // The spot's axis, exponent and cut-off have a row of their own (`spot_ui`):
                // on one row they pushed δ and “+ light” off the panel's right edge.
                vec_edit(ui, "l-pos", position, "L", lang);
            }
        }
    }

    /// Whether the light shown is a spot light (its parameters get a row of their own).
    pub(super) fn shows_spot(&self) -> bool {
        self.input
            .lights
            .get(self.light_tab)
            .is_some_and(|l| matches!(l.kind, LightKind::Spot { .. }))
    }

    /// The axis, the exponent and the cut-off angle of the spot light shown.
    pub(super) fn spot_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let Some(light) = self.input.lights.get_mut(self.light_tab) else {
            return;
        };
        match &mut light.kind {
            LightKind::Point { .. } | LightKind::Directional { .. } => {}
            LightKind::Spot {
                direction,
                exponent,
                cutoff_deg,
                ..
            } => {
                vec_edit(ui, "l-axis", direction, "d₀", lang);
                ui.add_space(6.0);
                symbol_edit(
                    ui,
                    "e",
                    "phong-spot-e",
                    exponent,
                    lang.pick("spot exponent e", "Spot-Exponent e"),
                    lang,
                );
                symbol_edit(
                    ui,
                    "δ",
                    "phong-spot-cutoff",
                    cutoff_deg,
                    lang.pick("cut-off angle δ (degrees)", "Grenzwinkel δ (Grad)"),
                    lang,
                );
                ui.label("°");
            }
        }
    }
}
