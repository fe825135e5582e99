//! The controls of the ray-tracing panel: the mode, and per mode its presets and inputs.

use super::scenes::{OCTREE_SCENES, PICTURE_H, PICTURE_W, RtScene};
use super::{RaytracePanel, RtMode};
use crate::panels::preset_picker;
use crate::widgets::controls::{
    Both, checkboxes, choice_combo, hint_button, radios, titled_radios, vector_row,
};
use crate::widgets::number::{Field, FieldName, int_edit, number_field, rational_edit};
use cg_core::raytrace::intersect::{self, Surface};
use cg_core::raytrace::raysum::RayNode;
use cg_core::raytrace::{polygon, slab};
use cg_core::{Lang, Rational};

/// The deepest depth limit the panel offers.
pub const MAX_DEPTH_SHOWN: u32 = 8;
/// The most vertices of the point-in-polygon input.
pub const MAX_POLYGON: usize = 16;
/// The most nodes of the ray-tree sum.
pub const MAX_NODES: usize = 16;

/// The triangle of the intersection preset.
pub fn default_triangle() -> Vec<Vec<Rational>> {
    let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
    vec![v([0, 0, 0]), v([4, 0, 0]), v([0, 4, 0])]
}

/// Which kind of surface the intersection has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Sphere,
    Plane,
    Triangle,
}

fn kind_of(s: &Surface) -> Kind {
    match s {
        Surface::Plane { .. } => Kind::Plane,
        Surface::Triangle { .. } | Surface::Polygon { .. } => Kind::Triangle,
        Surface::Sphere { .. } | Surface::Quadric { .. } => Kind::Sphere,
    }
}

/// A preset's surface of `kind` (the first preset with one).
fn surface_of(kind: Kind) -> Surface {
    intersect::presets()
        .into_iter()
        .map(|(_, i)| i.surface)
        .find(|s| kind_of(s) == kind)
        .unwrap_or_else(|| intersect::IntersectInput::default().surface)
}

/// Rows of `name = (x, y, z)` fields, as many to a row as fit (a row of fields does not wrap
/// by itself); a vector's fields have the ids `(salt, name)`.
fn vector_rows<'a>(
    ui: &mut egui::Ui,
    salt: &str,
    rows: impl IntoIterator<Item = (String, &'a mut Vec<Rational>)>,
    lang: Lang,
) {
    let per_row = ((ui.available_width() / 190.0).floor() as usize).max(1);
    let mut rows = rows.into_iter().peekable();
    while rows.peek().is_some() {
        ui.horizontal(|ui| {
            for (name, v) in rows.by_ref().take(per_row) {
                vector_row(ui, &name, egui::Id::unique((salt, &name)), v, lang);
                ui.add_space(6.0);
            }
        });
    }
}

/// `+` and `−` buttons for a list; returns +1, −1 or 0.
fn grow_shrink(
    ui: &mut egui::Ui,
    (en, de): Both<'_>,
    (len, min, max): (usize, usize, usize),
    lang: Lang,
) -> i32 {
    let mut d = 0;
    let (add_en, add_de) = (format!("+ {en}"), format!("+ {de}"));
    let (remove_en, remove_de) = (format!("− {en}"), format!("− {de}"));
    // One group, so that a wrapped row moves both buttons to the next line.
    ui.horizontal(|ui| {
        ui.add_enabled_ui(len < max, |ui| {
            let hint = ("Append one at the end", "Eins am Ende anfügen");
            if hint_button(ui, (&add_en, &add_de), hint, lang) {
                d = 1;
            }
        });
        ui.add_enabled_ui(len > min, |ui| {
            let hint = ("Remove the last one", "Das letzte entfernen");
            if hint_button(ui, (&remove_en, &remove_de), hint, lang) {
                d = -1;
            }
        });
    });
    d
}

impl RaytracePanel {
    pub(super) fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.vertical(|ui| self.controls_column(ui, lang));
    }

    fn controls_column(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.horizontal_wrapped(|ui| {
            radios(ui, &mut self.mode, RtMode::CHOICES, lang);
        });
        match self.mode {
            RtMode::Tracer => self.tracer_ui(ui, lang),
            RtMode::PointInPolygon => self.pip_ui(ui, lang),
            RtMode::Slab => self.slab_ui(ui, lang),
            RtMode::Intersect => self.intersect_ui(ui, lang),
            RtMode::Octree => self.octree_ui(ui, lang),
            RtMode::RaySum => self.sum_ui(ui, lang),
        }
    }

    fn tracer_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let s = &mut self.switches;
        ui.horizontal_wrapped(|ui| {
            let title = ("Scene", "Szene");
            choice_combo(
                ui,
                "raytrace-scene",
                title,
                &mut s.scene,
                &RtScene::ALL,
                lang,
            );
            ui.separator();
            int_edit(
                ui,
                &mut s.depth,
                0..=MAX_DEPTH_SHOWN,
                lang.pick("depth limit", "Rekursionstiefe"),
            );
            checkboxes(
                ui,
                &mut [(&mut s.shadows, ("shadow rays", "Schattenstrahlen"))],
                lang,
            );
            ui.separator();
            let samples = [(1, ("1", "1")), (4, ("4", "4")), (16, ("16", "16"))];
            titled_radios(
                ui,
                ("rays per pixel:", "Strahlen pro Pixel:"),
                &mut s.samples,
                &samples,
                lang,
            );
        });
        ui.horizontal_wrapped(|ui| {
            ui.label(lang.pick(
                "Click a pixel of the picture for its ray tree.",
                "Ein Pixel im Bild anklicken: sein Strahlbaum.",
            ));
            int_edit(
                ui,
                &mut self.pixel[0],
                0..=PICTURE_W - 1,
                lang.pick("pixel x", "Pixel x"),
            );
            int_edit(
                ui,
                &mut self.pixel[1],
                0..=PICTURE_H - 1,
                lang.pick("pixel y", "Pixel y"),
            );
        });
    }

    fn pip_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let input = &mut self.pip;
        ui.horizontal_wrapped(|ui| {
            preset_picker(ui, "raytrace-pip", &polygon::presets(), input, lang);
            ui.separator();
            vector_row(
                ui,
                "S",
                egui::Id::unique("rt-pip-s"),
                &mut input.point,
                lang,
            );
            ui.separator();
            let what = ("vertex", "Ecke");
            match grow_shrink(ui, what, (input.polygon.len(), 3, MAX_POLYGON), lang) {
                1 => {
                    let last = input.polygon.last().cloned().unwrap_or_default();
                    input.polygon.push(last);
                }
                -1 => {
                    input.polygon.pop();
                }
                _ => {}
            }
        });
        let rows = input.polygon.iter_mut().enumerate();
        vector_rows(ui, "rt-pip", rows.map(|(i, p)| (format!("P{i}"), p)), lang);
    }

    fn slab_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let input = &mut self.slab;
        ui.horizontal_wrapped(|ui| {
            preset_picker(ui, "raytrace-slab", &slab::presets(), input, lang);
            ui.separator();
            let pitfall = lang.pick(
                "pitfall: α_max ← max{…} (misprinted)",
                "Falle: α_max ← max{…} (Druckfehler)",
            );
            ui.checkbox(&mut input.pitfall, pitfall);
        });
        let rows = [
            ("min", &mut input.min),
            ("max", &mut input.max),
            ("V", &mut input.origin),
            ("r", &mut input.direction),
        ];
        vector_rows(ui, "rt-slab", rows.map(|(n, v)| (n.to_string(), v)), lang);
    }

    fn intersect_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let input = &mut self.intersect;
        ui.horizontal_wrapped(|ui| {
            preset_picker(ui, "raytrace-isect", &intersect::presets(), input, lang);
            ui.separator();
            let mut kind = kind_of(&input.surface);
            let kinds = [
                (Kind::Sphere, ("sphere", "Kugel")),
                (Kind::Plane, ("plane", "Ebene")),
                (Kind::Triangle, ("triangle", "Dreieck")),
            ];
            if radios(ui, &mut kind, &kinds, lang) {
                input.surface = surface_of(kind);
            }
        });
        let mut rows = vec![
            ("V".to_string(), &mut input.origin),
            ("r".to_string(), &mut input.direction),
        ];
        let mut radius = None;
        match &mut input.surface {
            Surface::Sphere { center, radius: r } => {
                rows.push(("C".into(), center));
                radius = Some(r);
            }
            Surface::Plane { point, normal } => {
                rows.push(("P".into(), point));
                rows.push(("n".into(), normal));
            }
            Surface::Triangle { vertices } | Surface::Polygon { vertices } => {
                for (i, v) in vertices.iter_mut().enumerate() {
                    let name = ["A", "B", "C"]
                        .get(i)
                        .map_or_else(|| format!("P{i}"), |s| (*s).to_string());
                    rows.push((name, v));
                }
            }
            Surface::Quadric { .. } => {}
        }
        vector_rows(ui, "rt-isect", rows, lang);
        if let Some(r) = radius {
            ui.horizontal(|ui| {
                rational_edit(ui, egui::Id::unique("rt-isect-radius"), r, "R", lang);
            });
        }
    }

    fn octree_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let input = &mut self.octree;
        ui.horizontal_wrapped(|ui| {
            let title = ("Scene", "Szene");
            choice_combo(
                ui,
                "raytrace-octree-scene",
                title,
                &mut input.scene,
                &OCTREE_SCENES,
                lang,
            );
            ui.separator();
            vector_row(
                ui,
                "V",
                egui::Id::unique("rt-oct-v"),
                &mut input.origin,
                lang,
            );
            ui.add_space(6.0);
            vector_row(
                ui,
                "r",
                egui::Id::unique("rt-oct-r"),
                &mut input.direction,
                lang,
            );
        });
    }

    fn sum_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let input = &mut self.sum;
        ui.horizontal_wrapped(|ui| {
            let what = ("node", "Knoten");
            match grow_shrink(ui, what, (input.nodes.len(), 1, MAX_NODES), lang) {
                1 => input.nodes.push(RayNode {
                    path: String::new(),
                    local: Rational::ZERO,
                    ks: Rational::ZERO,
                    kt: Rational::ZERO,
                }),
                -1 => {
                    input.nodes.pop();
                }
                _ => {}
            }
            ui.separator();
            rational_edit(
                ui,
                egui::Id::unique("rt-sum-bg"),
                &mut input.background,
                lang.pick("background", "Hintergrund"),
                lang,
            );
            ui.label(lang.pick(
                "path: empty for the primary ray's hit, r reflected, t transmitted (rt, tr, …)",
                "Pfad: leer für den Treffer des Primärstrahls, r reflektiert, t transmittiert (rt, tr, …)",
            ));
        });
        ui.horizontal_wrapped(|ui| {
            for (i, n) in input.nodes.iter_mut().enumerate() {
                ui.horizontal(|ui| {
                    ui.spacing_mut().item_spacing.x = 3.0;
                    let path_name = format!(
                        "{} {} {}",
                        lang.pick("node", "Knoten"),
                        i + 1,
                        lang.pick("path", "Pfad")
                    );
                    ui.label(egui::RichText::new(format!("{}:", i + 1)).strong());
                    ui.add(
                        egui::TextEdit::singleline(&mut n.path)
                            .id(egui::Id::unique(("rt-sum-path", i)))
                            .desired_width(34.0)
                            .char_limit(cg_core::raytrace::MAX_TREE_DEPTH + 1),
                    )
                    .accessible_name(path_name.as_str())
                    .on_hover_text(path_name.as_str());
                    for (k, (label, v)) in [
                        ("I_local", &mut n.local),
                        ("k_s", &mut n.ks),
                        ("k_t", &mut n.kt),
                    ]
                    .into_iter()
                    .enumerate()
                    {
                        ui.label(label);
                        let name = format!("{} {} {label}", lang.pick("node", "Knoten"), i + 1);
                        let field = Field::new(
                            egui::Id::unique(("rt-sum", i, k)),
                            FieldName::Hidden(&name),
                            40.0,
                            lang,
                        );
                        number_field(ui, v, &field);
                    }
                });
                ui.add_space(10.0);
            }
        });
    }
}
