//! Panel 6: textures. A textured scene rendered by the core, perspective-correct beside affine,
//! with the sampler's switches; a click on a pixel follows it through the pipeline and shows
//! its texel neighbourhood, the four texels and their weights and the mip level in use. The hand
//! computations each have a mode: bilinear sampling of a checkerboard, the mip level of a
//! footprint, the cube-map face and (s, t) of a direction (the cube unfolded), object-linear
//! coordinates, and perspective-correct interpolation along an edge in a side view.

mod canvas;
pub mod scene;

use super::shell::{Shell, SteppedPanel, algorithms, mode_topics, shell_regions};
use crate::widgets::controls::{checkboxes, choice_combo, radios, rational_row};
use crate::widgets::number::{labelled_edit, rational_edit};
use cg_core::render::RenderError;
use cg_core::texture::cube::CubeTable;
use cg_core::texture::traces::{
    self, CubeInput, CubeLookup, MipInput, MipLevel, Perspective, PerspectiveFormula,
    PerspectiveInput, SampleInput, Sampled, Texgen, TexgenInput, TextureSource,
};
use cg_core::texture::{Filter, MipMode, TexFunction, TextureError, Wrap};
use cg_core::trainer::Topic;
use cg_core::{Lang, Rational};
use scene::{SceneInput, ScenePixel, TexScene};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

algorithms! {
    /// The texture computations of the core, one per mode.
    TexAlgo: TexTask => TexRun(TexOut), TexError, mode TexMode {
        /// The 3D view and the pixel followed through it.
        Scene ("3D view", "3D-Ansicht"),
            (SceneInput) => Box<ScenePixel>, RenderError: scene::scene_pixel;
        /// Sampling a checkerboard.
        Sample ("Sampling", "Abtasten"),
            (SampleInput) => Sampled, TextureError: traces::sample_builtin;
        /// The mip level of a footprint.
        Mip ("Mip level", "Mip-Stufe"), (MipInput) => MipLevel, TextureError: traces::mipmap;
        /// The cube-map lookup.
        Cube ("Cube map", "Cube-Map"), (CubeInput) => CubeLookup, TextureError: traces::cube_map;
        /// Object-linear coordinates.
        Texgen ("Object-linear", "Objektlinear"),
            (TexgenInput) => Texgen, TextureError: traces::texgen;
        /// Perspective-correct interpolation.
        Perspective ("Perspective-correct", "Perspektivisch korrekt"),
            (PerspectiveInput) => Perspective, TextureError: traces::perspective;
    }
}

const FILTERS: &[(Filter, (&str, &str))] = &[
    (Filter::Nearest, ("nearest", "nächster Nachbar")),
    (Filter::Bilinear, ("bilinear", "bilinear")),
];
const WRAPS: &[(Wrap, (&str, &str))] = &[
    (Wrap::Repeat, ("repeat", "wiederholen")),
    (Wrap::Clamp, ("clamp to edge", "am Rand festhalten")),
];
const MIPS: &[(MipMode, (&str, &str))] = &[
    (MipMode::Off, ("no mip-maps", "keine Mip-Maps")),
    (MipMode::Nearest, ("nearest level", "nächste Stufe")),
    (MipMode::Linear, ("between levels", "zwischen Stufen")),
];
const FUNCTIONS: &[(TexFunction, (&str, &str))] = &[
    (TexFunction::Modulate, ("modulate", "modulieren")),
    (TexFunction::Replace, ("replace", "ersetzen")),
];

/// The textures panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct TexturesPanel {
    /// What is shown.
    pub mode: TexMode,
    /// The 3D view's scene, switches and pixel.
    pub scene: SceneInput,
    /// Sampling: the checkerboard's size, (s, t), filter and wraps.
    pub sample: SampleInput,
    /// The mip level: the texture size and the footprint.
    pub mip: MipInput,
    /// The cube map: the direction and the table.
    pub cube: CubeInput,
    /// Object-linear coordinates: the planes and the point.
    pub texgen: TexgenInput,
    /// Perspective-correct interpolation: the depths, the values and β.
    pub persp: PerspectiveInput,
    /// Player, run, canvas.
    #[serde(flatten)]
    pub shell: Shell<TexAlgo>,
    /// The two pictures of the current switches.
    #[serde(skip)]
    pub pictures: Option<Result<Arc<scene::Pictures>, String>>,
    /// Where the pictures were last shown on screen, for clicks.
    #[serde(skip)]
    pub pictures_shown: Vec<crate::canvas::pixels::ShownPicture>,
}

impl Default for TexturesPanel {
    fn default() -> Self {
        Self {
            mode: TexMode::Scene,
            scene: SceneInput::default(),
            sample: SampleInput::default(),
            mip: MipInput::default(),
            cube: CubeInput::default(),
            texgen: TexgenInput::default(),
            persp: PerspectiveInput::default(),
            shell: Shell::default(),
            pictures: None,
            pictures_shown: Vec::new(),
        }
    }
}

impl TexturesPanel {
    /// The computation of the current mode.
    pub fn task(&self) -> TexTask {
        match self.mode {
            TexMode::Scene => TexTask::Scene(self.scene),
            TexMode::Sample => TexTask::Sample(self.sample.clone()),
            TexMode::Mip => TexTask::Mip(self.mip.clone()),
            TexMode::Cube => TexTask::Cube(self.cube.clone()),
            TexMode::Texgen => TexTask::Texgen(self.texgen.clone()),
            TexMode::Perspective => TexTask::Perspective(self.persp.clone()),
        }
    }

    /// The pictures for the current switches, rendered when they changed.
    pub fn pictures_for_switches(
        &mut self,
        lang: Lang,
    ) -> Option<&Result<Arc<scene::Pictures>, String>> {
        let key = SceneInput {
            pixel: [0, 0],
            ..self.scene
        };
        let stale = match &self.pictures {
            Some(Ok(p)) => p.key != key,
            _ => true,
        };
        if stale {
            self.pictures = Some(
                scene::pictures(&self.scene)
                    .map(Arc::new)
                    .map_err(|e| cg_core::Explain::message(&e).render(lang)),
            );
        }
        self.pictures.as_ref()
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.vertical(|ui| {
            ui.horizontal_wrapped(|ui| {
                radios(ui, &mut self.mode, TexMode::CHOICES, lang);
            });
            ui.horizontal_wrapped(|ui| self.mode_controls(ui, lang));
        });
    }

    fn mode_controls(&mut self, ui: &mut egui::Ui, lang: Lang) {
        match self.mode {
            TexMode::Scene => {
                let s = &mut self.scene;
                choice_combo(
                    ui,
                    "tex-scene",
                    ("Scene", "Szene"),
                    &mut s.scene,
                    TexScene::CHOICES,
                    lang,
                );
                choice_combo(
                    ui,
                    "tex-filter",
                    ("Filter", "Filter"),
                    &mut s.filter,
                    FILTERS,
                    lang,
                );
                choice_combo(
                    ui,
                    "tex-mip",
                    ("Mip-maps", "Mip-Maps"),
                    &mut s.mip,
                    MIPS,
                    lang,
                );
                choice_combo(ui, "tex-wrap", ("Wrap", "Rand"), &mut s.wrap, WRAPS, lang);
                choice_combo(
                    ui,
                    "tex-function",
                    ("Texture function", "Texturfunktion"),
                    &mut s.function,
                    FUNCTIONS,
                    lang,
                );
                checkboxes(
                    ui,
                    &mut [(
                        &mut s.affine,
                        ("trace the affine picture", "affines Bild verfolgen"),
                    )],
                    lang,
                );
            }
            TexMode::Sample => {
                let s = &mut self.sample;
                let mut n = match s.texture {
                    TextureSource::Checker(n) => n,
                    TextureSource::File(_) => 4,
                };
                let drag = egui::DragValue::new(&mut n).range(1..=16).speed(0.1);
                if crate::widgets::controls::labelled_drag(
                    ui,
                    lang.pick("checkerboard N", "Schachbrett N"),
                    drag,
                )
                .changed()
                    || !matches!(s.texture, TextureSource::Checker(_))
                {
                    s.texture = TextureSource::Checker(n);
                }
                labelled_edit(ui, egui::Id::unique("tex-s"), &mut s.s, "s", lang);
                labelled_edit(ui, egui::Id::unique("tex-t"), &mut s.t, "t", lang);
                choice_combo(
                    ui,
                    "tex-sfilter",
                    ("Filter", "Filter"),
                    &mut s.filter,
                    FILTERS,
                    lang,
                );
                choice_combo(
                    ui,
                    "tex-wrap-s",
                    ("Wrap s", "Rand s"),
                    &mut s.wrap_s,
                    WRAPS,
                    lang,
                );
                choice_combo(
                    ui,
                    "tex-wrap-t",
                    ("Wrap t", "Rand t"),
                    &mut s.wrap_t,
                    WRAPS,
                    lang,
                );
            }
            TexMode::Mip => {
                let m = &mut self.mip;
                for (k, name) in [(0, "W"), (1, "H")] {
                    let drag = egui::DragValue::new(&mut m.texture_size[k])
                        .range(1..=cg_core::texture::MAX_SIDE)
                        .speed(1.0);
                    crate::widgets::controls::labelled_drag(ui, name, drag);
                }
                labelled_edit(
                    ui,
                    egui::Id::unique("tex-footprint"),
                    &mut m.footprint,
                    lang.pick("pixels P", "Pixel P"),
                    lang,
                );
            }
            TexMode::Cube => {
                let c = &mut self.cube;
                c.direction.resize(3, Rational::int(0));
                rational_row(
                    ui,
                    lang.pick("Direction", "Richtung"),
                    egui::Id::unique("tex-dir"),
                    &mut c.direction,
                    &["x", "y", "z"],
                    lang,
                );
                let mut printed = c.table == CubeTable::Printed;
                if checkboxes(
                    ui,
                    &mut [(
                        &mut printed,
                        (
                            "pitfall: printed table, signed m",
                            "Falle: abgedruckte Tabelle, m mit Vorzeichen",
                        ),
                    )],
                    lang,
                ) {
                    c.table = if printed {
                        CubeTable::Printed
                    } else {
                        CubeTable::Opengl
                    };
                }
            }
            TexMode::Texgen => {
                let g = &mut self.texgen;
                g.plane_s.resize(4, Rational::int(0));
                g.plane_t.resize(4, Rational::int(0));
                g.point.resize(3, Rational::int(0));
                let names = ["a", "b", "c", "d"];
                rational_row(
                    ui,
                    "s:",
                    egui::Id::unique("tex-ps"),
                    &mut g.plane_s,
                    &names,
                    lang,
                );
                rational_row(
                    ui,
                    "t:",
                    egui::Id::unique("tex-pt"),
                    &mut g.plane_t,
                    &names,
                    lang,
                );
                rational_row(
                    ui,
                    "P",
                    egui::Id::unique("tex-p"),
                    &mut g.point,
                    &["x", "y", "z"],
                    lang,
                );
            }
            TexMode::Perspective => {
                let p = &mut self.persp;
                for (v, name, salt) in [
                    (&mut p.z1, "z₁", "z1"),
                    (&mut p.z2, "z₂", "z2"),
                    (&mut p.s1, "S₁", "s1"),
                    (&mut p.s2, "S₂", "s2"),
                    (&mut p.beta, "β", "beta"),
                ] {
                    rational_edit(ui, egui::Id::unique(("tex-persp", salt)), v, name, lang);
                }
                let mut printed = p.formula == PerspectiveFormula::Printed;
                if checkboxes(
                    ui,
                    &mut [(
                        &mut printed,
                        (
                            "pitfall: the extra division by α·z₂",
                            "Falle: die zusätzliche Division durch α·z₂",
                        ),
                    )],
                    lang,
                ) {
                    p.formula = if printed {
                        PerspectiveFormula::Printed
                    } else {
                        PerspectiveFormula::Correct
                    };
                }
            }
        }
    }

    /// Bounds a saved state to what the controls produce; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        let [x, y] = &mut self.scene.pixel;
        if *x >= scene::PICTURE_W || *y >= scene::PICTURE_H {
            self.scene.pixel = SceneInput::default().pixel;
            changed.push("pixel");
        }
        let s = &mut self.sample;
        if !matches!(s.texture, TextureSource::Checker(1..=16)) {
            s.texture = TextureSource::Checker(4);
            changed.push("sample");
        }
        for v in [&mut s.s, &mut s.t] {
            if !v.is_finite() || v.abs() > 1e6 {
                *v = 0.5;
                changed.push("sample");
            }
        }
        let m = &mut self.mip;
        if m.texture_size
            .iter()
            .any(|&v| v == 0 || v > cg_core::texture::MAX_SIDE)
            || !m.footprint.is_finite()
            || m.footprint <= 0.0
            || m.footprint > 1e9
        {
            *m = MipInput::default();
            changed.push("mip");
        }
        let limit = cg_core::clip::MAX_COORD;
        let c = &mut self.cube;
        c.direction.resize(3, Rational::int(0));
        super::bounds::rationals(c.direction.iter_mut(), limit, "cube", &mut changed);
        let g = &mut self.texgen;
        g.plane_s.resize(4, Rational::int(0));
        g.plane_t.resize(4, Rational::int(0));
        g.point.resize(3, Rational::int(0));
        super::bounds::rationals(
            g.plane_s
                .iter_mut()
                .chain(g.plane_t.iter_mut())
                .chain(g.point.iter_mut()),
            limit,
            "texgen",
            &mut changed,
        );
        let p = &mut self.persp;
        super::bounds::rationals(
            [&mut p.z1, &mut p.z2, &mut p.s1, &mut p.s2, &mut p.beta],
            limit,
            "perspective",
            &mut changed,
        );
        changed.dedup();
        changed
    }
}

impl SteppedPanel for TexturesPanel {
    shell_regions!(TexturesPanel, TexAlgo, Textures, "textures");

    // The 3D view and object-linear coordinates have no task of their own: the practice bar
    // offers bilinear sampling there.
    mode_topics!(
        TexMode::Scene => Topic::Texture,
        TexMode::Sample => Topic::Texture,
        TexMode::Mip => Topic::Mipmap,
        TexMode::Cube => Topic::CubeMap,
        TexMode::Texgen => Topic::Texture,
        TexMode::Perspective => Topic::Perspective,
    );

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        use super::practice::{load_exact, load_plain};
        let mode = match self.topic() {
            Some(Topic::Texture) => load_plain(&mut self.sample, input).then_some(TexMode::Sample),
            Some(Topic::Mipmap) => load_plain(&mut self.mip, input).then_some(TexMode::Mip),
            Some(Topic::CubeMap) => load_exact(&mut self.cube, input).then_some(TexMode::Cube),
            Some(Topic::Perspective) => {
                load_exact(&mut self.persp, input).then_some(TexMode::Perspective)
            }
            _ => None,
        };
        mode.map(|m| self.mode = m).is_some()
    }
}
