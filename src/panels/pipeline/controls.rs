//! The pipeline panel's controls: the scene, the projection, the shading and view switches.

use super::{Orbit, PipelinePanel, ProjectionKind};
use crate::widgets::controls::{checkboxes, labelled_drag, titled_radios};
use cg_core::Lang;
use cg_core::i18n::text;
use cg_core::render::{Shading, scene};

impl PipelinePanel {
    pub(super) fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let before = self.input.clone();
        ui.horizontal_wrapped(|ui| {
            self.scene_ui(ui, lang);
            ui.separator();
            self.projection_ui(ui, lang);
        });
        ui.horizontal_wrapped(|ui| {
            ui.label(egui::RichText::new(lang.pick("Shading", "Schattierung")).strong());
            for (s, en, de) in [
                (Shading::Unlit, "unlit", "unbeleuchtet"),
                (Shading::Flat, "flat", "flach"),
                (Shading::Gouraud, "Gouraud", "Gouraud"),
                (Shading::Phong, "Phong", "Phong"),
            ] {
                ui.radio_value(&mut self.input.shading, s, lang.pick(en, de));
            }
            ui.separator();
            let i = &mut self.input;
            checkboxes(
                ui,
                &mut [
                    (&mut i.cull, ("back-face culling", "Back-Face-Culling")),
                    (
                        &mut i.depth_view,
                        ("z-buffer as grey", "z-Buffer als Grauwert"),
                    ),
                    (&mut i.wireframe, ("wireframe", "Drahtgitter")),
                    (
                        &mut i.near_cuts,
                        ("near-plane cuts", "Schnitte an der Near-Ebene"),
                    ),
                ],
                lang,
            );
            ui.checkbox(
                &mut self.input.headlight,
                lang.pick("light at the camera", "Licht an der Kamera"),
            )
            .on_hover_text(lang.pick(
                "The point light moves with the camera, so the side you look at is lit. Off: \
                 the light stays at (3, 3, 3) in the world.",
                "Die Punktlichtquelle bewegt sich mit der Kamera, die betrachtete Seite ist \
                 beleuchtet. Aus: das Licht bleibt in der Welt bei (3, 3, 3).",
            ));
            ui.separator();
            if ui
                .button(lang.pick("Reset camera", "Kamera zurücksetzen"))
                .clicked()
            {
                self.input.orbit = Orbit::default();
            }
        });
        if self.input.scene != before.scene {
            self.input.orbit = Orbit::default();
        }
    }

    pub(super) fn scene_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let presets = scene::presets();
        let current = presets
            .iter()
            .find(|(_, n)| *n == self.input.scene)
            .map_or_else(|| self.input.scene.clone(), |(k, _)| text(k, lang));
        let l = ui.label(egui::RichText::new(lang.pick("Scene", "Szene")).strong());
        egui::ComboBox::from_id_salt("pipeline-scene")
            .selected_text(current)
            .width(190.0)
            .show_ui(ui, |ui| {
                for (k, n) in &presets {
                    ui.selectable_value(&mut self.input.scene, (*n).to_string(), text(k, lang));
                }
            })
            .response
            .labelled_by(l.id);
        if self.input.scene == "teapot" {
            // Not "n": that is the near plane's distance in the projection's row.
            labelled_drag(
                ui,
                lang.pick("grid", "Raster"),
                egui::DragValue::new(&mut self.input.teapot_subdivisions)
                    .range(1..=32)
                    .speed(0.1),
            )
            .on_hover_text(lang.pick(
                "patch grid: n × n cells per Bézier patch, 32·2n² − 8n triangles",
                "Patch-Raster: n × n Zellen je Bézier-Fläche, 32·2n² − 8n Dreiecke",
            ));
        }
    }

    pub(super) fn projection_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let kinds = [
            (
                ProjectionKind::Perspective,
                ("Perspective", "Perspektivisch"),
            ),
            (
                ProjectionKind::Orthographic,
                ("Orthographic", "Orthographisch"),
            ),
        ];
        titled_radios(
            ui,
            ("Projection", "Projektion"),
            &mut self.input.projection,
            &kinds,
            lang,
        );
        match self.input.projection {
            ProjectionKind::Perspective => {
                labelled_drag(
                    ui,
                    "fovy",
                    egui::DragValue::new(&mut self.input.fovy_deg)
                        .range(1.0..=170.0)
                        .speed(0.5)
                        .suffix("°")
                        .max_decimals(1),
                );
            }
            ProjectionKind::Orthographic => {
                labelled_drag(
                    ui,
                    lang.pick("height", "Höhe"),
                    egui::DragValue::new(&mut self.input.ortho_height)
                        .range(0.01..=100.0)
                        .speed(0.02)
                        .max_decimals(3),
                );
            }
        }
        let planes = [
            (
                "n",
                &mut self.input.near,
                0.01,
                ("distance of the near plane", "Abstand der Near-Ebene"),
            ),
            (
                "f",
                &mut self.input.far,
                0.05,
                ("distance of the far plane", "Abstand der Far-Ebene"),
            ),
        ];
        for (name, distance, speed, (en, de)) in planes {
            let drag = egui::DragValue::new(distance)
                .range(0.001..=1000.0)
                .speed(speed)
                .max_decimals(3);
            labelled_drag(ui, name, drag).on_hover_text(lang.pick(en, de));
        }
    }
}
