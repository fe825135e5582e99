//! Panel 1.2: colour models. The colour is edited in any model (sliders, number fields, egui's
//! colour picker); the table of every model follows. The conversion from the edited model to a
//! chosen one runs through the chain of models and is stepped as on paper: formula, numbers
//! substituted (at the app's decimals), result. Three views: the chromaticity diagram, the RGB
//! cube and the HLS/HSV cone rendered by the core's renderer, and the matrix RGB ↔ XYZ.

mod diagram;
mod matrix;
mod paper;
mod solids;

use crate::widgets::number::{Field, FieldName, number_field};
use cg_core::Explain;
use paper::paper_ui;

use super::{Env, Panel, PanelId, presets_ui};
use crate::widgets::player::Player;
use crate::widgets::trace_view;
use cg_core::colour::{
    self, AllModels, CmykRule, ColourError, ColourInput, Conversion, GamutReport, Mat3,
    MatrixChoice, MatrixDirection, Model, OutOfGamut, RgbSpace,
};
use cg_core::i18n::text;
use cg_core::trace::format_decimal;
use cg_core::{Lang, Trace};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// What the large area of the panel shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum ColourView {
    /// The CIE 1931 chromaticity diagram.
    #[default]
    Diagram,
    /// The RGB cube and the HLS or HSV cone.
    Solids,
    /// The matrix RGB ↔ XYZ in use, editable.
    Matrix,
}

/// The cone shown beside the RGB cube.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum Cone {
    /// The HLS double cone.
    #[default]
    Hls,
    /// The HSV cone.
    Hsv,
}

/// The colour models panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct ColourPanel {
    /// The colour (in the model it is edited in, the conversion's source), the target model,
    /// the matrix and the settings.
    pub input: ColourInput,
    /// The view in the large area.
    pub view: ColourView,
    /// The cone beside the RGB cube.
    pub cone: Cone,
    /// How far the 3D views are turned by dragging: yaw and pitch in degrees.
    pub orbit: [f32; 2],
    /// Fill the chromaticity diagram with approximate colours.
    pub fill: bool,
    /// The user's own matrix, kept while a standard matrix is chosen.
    pub custom: Mat3,
    /// Whether the user's matrix maps XYZ → RGB or RGB → XYZ.
    pub custom_direction: MatrixDirection,
    /// The step shown.
    pub player: Player,
    /// Practising: the task, the student's cells and the progress.
    pub practice: super::practice::Practice,
    #[serde(skip)]
    run: Option<Result<Arc<Conversion>, ColourError>>,
    #[serde(skip)]
    run_for: Option<ColourInput>,
    /// The colour in every model (also when the conversion itself is refused).
    #[serde(skip)]
    all: AllModels,
    /// Where the colour lies in the diagram (also when the conversion is refused).
    #[serde(skip)]
    gamut: Option<GamutReport>,
    /// The space of the matrix, or why it is refused.
    #[serde(skip)]
    space: Option<Result<RgbSpace, ColourError>>,
    #[serde(skip)]
    diagram: diagram::DiagramCanvas,
    #[serde(skip)]
    solids: solids::SolidViews,
    #[serde(skip)]
    pending_step: Option<usize>,
    /// The step the hand computation last scrolled to.
    #[serde(skip)]
    followed: Option<usize>,
}

impl Default for ColourPanel {
    fn default() -> Self {
        Self {
            practice: super::practice::Practice::default(),
            input: ColourInput::default(),
            view: ColourView::Diagram,
            cone: Cone::Hls,
            orbit: [0.0, 0.0],
            fill: true,
            custom: colour::matrix::CIE_RGB_RGB_FROM_XYZ_PRINTED,
            custom_direction: MatrixDirection::XyzToRgb,
            player: Player::default(),
            run: None,
            run_for: None,
            all: AllModels::default(),
            gamut: None,
            space: None,
            diagram: diagram::DiagramCanvas::default(),
            solids: solids::SolidViews::default(),
            pending_step: None,
            followed: None,
        }
    }
}

/// The slider range of component `i` of `model` (the number field takes any number).
fn slider_range(model: Model, i: usize) -> (f64, f64, f64) {
    match (model, i) {
        (Model::Hls | Model::Hsv | Model::Hsi, 0) => (0.0, 359.0, 1.0),
        (Model::Xyz, _) | (Model::Xyy, 2) => (0.0, 1.1, 0.01),
        (Model::Xyy, _) => (0.0, 0.85, 0.001),
        _ => (0.0, 1.0, 0.01),
    }
}

/// The range a component must lie in, as the course writes it.
fn range_text(model: Model, i: usize) -> &'static str {
    match (model, i) {
        (Model::Hls | Model::Hsv | Model::Hsi, 0) => "[0°, 360°)",
        (Model::Xyz, _) | (Model::Xyy, 2) => "[0, ∞)",
        _ => "[0, 1]",
    }
}

/// An example colour of each model, for a switch when the current colour has no value there.
fn example(model: Model) -> Vec<f64> {
    match model {
        Model::Rgb => vec![0.8, 0.2, 0.4],
        Model::Cmy => vec![0.2, 0.8, 0.6],
        Model::Cmyk => vec![0.0, 0.6, 0.4, 0.2],
        Model::Hls => vec![340.0, 0.5, 0.6],
        Model::Hsv => vec![340.0, 0.75, 0.8],
        Model::Hsi => vec![330.0, 0.57, 0.47],
        Model::Xyz | Model::Xyy => vec![0.4, 0.3, 0.3],
    }
}

/// A converted value made fit for editing: ten decimals, no −0, a hue of 360° as 0°.
fn tidy(model: Model, v: &[f64]) -> Vec<f64> {
    v.iter()
        .enumerate()
        .map(|(i, x)| {
            let r = (x * 1e10).round() / 1e10;
            let r = if r == 0.0 { 0.0 } else { r };
            if model.has_hue() && i == 0 && r >= 360.0 {
                0.0
            } else {
                r
            }
        })
        .collect()
}

/// A colour in a model's own order, at `decimals` places, hues with a degree sign.
pub fn show_value(model: Model, v: &[f64], decimals: usize) -> String {
    let parts: Vec<String> = v
        .iter()
        .enumerate()
        .map(|(i, x)| {
            let s = format_decimal(*x, decimals);
            if model.has_hue() && i == 0 {
                format!("{s}°")
            } else {
                s
            }
        })
        .collect();
    format!("({})", parts.join(", "))
}

/// A number field that keeps what was typed while it does not parse (shown red, the reason on
/// hover); `flagged` marks a value the core refused. Returns true when the value changed.
pub(super) fn number_edit(
    ui: &mut egui::Ui,
    id: egui::Id,
    value: &mut f64,
    (label, width): (egui::Id, f32),
    flagged: bool,
    lang: Lang,
) -> bool {
    let field = Field {
        sized: true,
        flagged,
        ..Field::new(id, FieldName::By(label), width, lang)
    };
    number_field(ui, value, &field)
}

impl ColourPanel {
    fn update(&mut self) {
        if self.run_for.as_ref() == Some(&self.input) {
            return;
        }
        let run = colour::convert(&self.input).map(Arc::new);
        self.space = Some(colour::resolve_space(&self.input.matrix));
        self.all = match &run {
            Ok(c) => c.all.clone(),
            Err(_) => colour::all_models(&self.input),
        };
        self.gamut = match &run {
            Ok(c) => c.gamut.clone(),
            Err(_) => match (&self.space, self.all.xyz) {
                (Some(Ok(space)), Some(xyz)) => Some(colour::gamut_report(xyz, space)),
                _ => None,
            },
        };
        self.run = Some(run);
        self.run_for = Some(self.input.clone());
    }

    /// The current conversion, if the input is valid.
    pub fn run(&self) -> Option<&Conversion> {
        self.run
            .as_ref()
            .and_then(|r| r.as_ref().ok())
            .map(|r| &**r)
    }

    /// Why the conversion is refused, if it is.
    pub fn error(&self) -> Option<&ColourError> {
        self.run.as_ref().and_then(|r| r.as_ref().err())
    }

    /// The colour in every model.
    pub fn all(&self) -> &AllModels {
        &self.all
    }

    /// The screen rectangles of the two 3D views as last shown (for tests).
    pub fn solid_rects(&self) -> [Option<egui::Rect>; 2] {
        self.solids.rects
    }

    /// The screen position of chromaticity `xy` in the diagram as last shown (for tests).
    pub fn diagram_screen_of(&self, xy: [f64; 2]) -> Option<egui::Pos2> {
        self.diagram.screen_of(xy)
    }

    /// Switches the model the colour is edited in, converting the colour; editing the target
    /// model turns the conversion round.
    pub fn edit_in(&mut self, model: Model) {
        let old = self.input.from;
        if model == old {
            return;
        }
        self.input.value = self
            .all
            .get(model)
            .map_or_else(|| example(model), |v| tidy(model, &v));
        if self.input.to == model {
            self.input.to = old;
        }
        self.input.from = model;
    }

    /// Sets the colour from RGB in [0, 1], converted into the model it is edited in.
    fn set_rgb(&mut self, rgb: [f64; 3]) {
        if self.input.from == Model::Rgb {
            self.input.value = rgb.to_vec();
            return;
        }
        let back = colour::convert_value(&ColourInput {
            from: Model::Rgb,
            to: self.input.from,
            value: rgb.to_vec(),
            ..self.input.clone()
        });
        if let Ok(v) = back {
            self.input.value = tidy(self.input.from, &v);
        }
    }

    /// The components the core refused (to flag their fields).
    fn flagged(&self) -> Vec<String> {
        let Some(e) = self.error() else {
            return Vec::new();
        };
        match e {
            ColourError::OutOfRange { model, .. } | ColourError::NotFinite { model, .. }
                if *model != self.input.from.label() =>
            {
                Vec::new()
            }
            _ => e
                .component()
                .map(|c| c.split(" + ").map(str::to_string).collect())
                .unwrap_or_default(),
        }
    }

    /// The top row: the model the colour is edited in, the target model, the path.
    fn controls_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        ui.horizontal_wrapped(|ui| {
            ui.label(egui::RichText::new(lang.pick("Colour in", "Farbe in")).strong());
            for m in Model::ALL {
                if ui
                    .selectable_label(self.input.from == m, m.label())
                    .on_hover_text(lang.pick(
                        "edit the colour in this model; the conversion starts here",
                        "die Farbe in diesem Modell bearbeiten; die Umrechnung beginnt hier",
                    ))
                    .clicked()
                {
                    self.edit_in(m);
                }
            }
            ui.add_space(8.0);
            let l =
                ui.label(egui::RichText::new(lang.pick("convert to", "umrechnen nach")).strong());
            egui::ComboBox::from_id_salt("colour-to")
                .selected_text(self.input.to.label())
                .width(70.0)
                .show_ui(ui, |ui| {
                    for m in Model::ALL {
                        ui.selectable_value(&mut self.input.to, m, m.label());
                    }
                })
                .response
                .labelled_by(l.id);
            ui.add_space(8.0);
            let chain: Vec<&str> = colour::path(self.input.from, self.input.to)
                .iter()
                .map(|m| m.label())
                .collect();
            ui.label(
                egui::RichText::new(format!(
                    "{}: {}",
                    lang.pick("path", "Weg"),
                    chain.join(" → ")
                ))
                .monospace()
                .strong(),
            );
        });
    }

    /// The left column: the colour's components, the settings, the presets, the swatches, the
    /// colour in every model and its place in the diagram.
    fn inputs_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        self.sliders_ui(ui, env);
        ui.add_space(4.0);
        self.options_ui(ui, lang);
        let presets = colour::presets();
        let names: Vec<String> = presets.iter().map(|(k, _)| text(k, lang)).collect();
        ui.horizontal(|ui| {
            let current = presets.iter().position(|(_, p)| *p == self.input);
            if let Some(i) = presets_ui(ui, "colour", &names, current, lang) {
                self.input = presets[i].1.clone();
                if let MatrixChoice::Custom { matrix, direction } = self.input.matrix {
                    self.custom = matrix;
                    self.custom_direction = direction;
                }
                self.cone = if self.input.from == Model::Hsv || self.input.to == Model::Hsv {
                    Cone::Hsv
                } else {
                    Cone::Hls
                };
            }
        });
        ui.separator();
        self.swatches_ui(ui, env);
        ui.separator();
        self.models_ui(ui, env);
        ui.separator();
        self.gamut_ui(ui, env);
    }

    fn sliders_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let from = self.input.from;
        let flagged = self.flagged();
        let grey_hue = match from {
            Model::Hls => self.input.value.get(2) == Some(&0.0),
            Model::Hsv | Model::Hsi => self.input.value.get(1) == Some(&0.0),
            _ => false,
        };
        if self.input.value.len() != from.arity() {
            self.input.value = example(from);
        }
        egui::Grid::new("colour-sliders")
            .num_columns(4)
            .spacing([6.0, 3.0])
            .show(ui, |ui| {
                for (i, c) in from.components().iter().enumerate() {
                    let name = ui.label(egui::RichText::new(*c).strong().monospace());
                    let (lo, hi, step) = slider_range(from, i);
                    let mut v = self.input.value[i];
                    let slider = egui::Slider::new(&mut v, lo..=hi)
                        .show_value(false)
                        .step_by(step)
                        .clamping(egui::SliderClamping::Never);
                    if ui
                        .add_sized([170.0, 18.0], slider)
                        .labelled_by(name.id)
                        .changed()
                    {
                        self.input.value[i] = tidy(from, &[v])[0];
                    }
                    number_edit(
                        ui,
                        egui::Id::unique(("colour-value", from.name(), i)),
                        &mut self.input.value[i],
                        (name.id, 76.0),
                        flagged.iter().any(|f| f == c),
                        env.lang,
                    );
                    let mut hint = range_text(from, i).to_string();
                    if grey_hue && i == 0 {
                        hint = env
                            .lang
                            .pick("no effect: S = 0 (grey)", "ohne Wirkung: S = 0 (Grau)")
                            .to_string();
                    }
                    ui.label(egui::RichText::new(hint).small().weak());
                    ui.end_row();
                }
            });
    }

    fn options_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.horizontal(|ui| {
            let l = ui.label(lang.pick("Matrix", "Matrix"));
            let current = self.input.matrix;
            let choices = [
                (MatrixChoice::CieRgb, "colour.space.cie_rgb"),
                (MatrixChoice::Srgb, "colour.space.srgb"),
                (MatrixChoice::SrgbLinear, "colour.space.srgb_linear"),
                (
                    MatrixChoice::Custom {
                        matrix: self.custom,
                        direction: self.custom_direction,
                    },
                    "colour.space.custom",
                ),
            ];
            let selected = choices
                .iter()
                .find(|(c, _)| c.name() == current.name())
                .map_or_else(String::new, |(_, k)| text(k, lang));
            egui::ComboBox::from_id_salt("colour-matrix")
                .selected_text(selected)
                .width(230.0)
                .show_ui(ui, |ui| {
                    for (c, k) in choices {
                        if ui
                            .selectable_label(current.name() == c.name(), text(k, lang))
                            .clicked()
                        {
                            self.input.matrix = c;
                        }
                    }
                })
                .response
                .labelled_by(l.id);
        });
        let uses_cmyk = self.input.from == Model::Cmyk || self.input.to == Model::Cmyk;
        ui.horizontal(|ui| {
            if uses_cmyk {
                ui.label("K:");
                ui.radio_value(&mut self.input.cmyk, CmykRule::Subtract, "C − K")
                    .on_hover_text(lang.pick(
                        "subtract (Foley): C′ = C − K",
                        "abziehen (Foley): C′ = C − K",
                    ));
                ui.radio_value(
                    &mut self.input.cmyk,
                    CmykRule::Normalised,
                    "(C − K)/(1 − K)",
                )
                .on_hover_text(lang.pick(
                    "normalised (most software)",
                    "normiert (die meisten Programme)",
                ));
            }
        });
        ui.horizontal(|ui| {
            let mut clip = self.input.out_of_gamut == OutOfGamut::Clip;
            if ui
                .checkbox(
                    &mut clip,
                    lang.pick(
                        "clip RGB outside [0, 1]",
                        "RGB außerhalb [0, 1] abschneiden",
                    ),
                )
                .changed()
            {
                self.input.out_of_gamut = if clip {
                    OutOfGamut::Clip
                } else {
                    OutOfGamut::Refuse
                };
            }
        });
    }

    fn swatches_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        let run = self.run();
        let display = run.and_then(|c| c.display);
        let complement = run.and_then(|c| c.complement_display);
        let clipped = run.is_some_and(|c| c.display_clipped);
        let rgb = self.all.rgb;
        let mut picked = None;
        ui.horizontal_top(|ui| {
            for (title, colour, note) in [
                (lang.pick("colour", "Farbe"), display, String::new()),
                (
                    lang.pick("complement", "Komplementärfarbe"),
                    complement,
                    "(1 − R, 1 − G, 1 − B)".to_string(),
                ),
            ] {
                ui.vertical(|ui| {
                    ui.label(egui::RichText::new(title).small());
                    swatch(ui, colour, egui::vec2(74.0, 46.0));
                    if !note.is_empty() {
                        ui.label(egui::RichText::new(note).small().weak());
                    }
                });
            }
            ui.vertical(|ui| {
                ui.add_space(12.0);
                if let Some(v) = self.all.rgb255
                    && rgb.is_some_and(|c| c.iter().all(|x| (0.0..=1.0).contains(x)))
                {
                    ui.label(
                        egui::RichText::new(format!("RGB·255 = ({}, {}, {})", v[0], v[1], v[2]))
                            .monospace()
                            .small(),
                    );
                    ui.label(
                        egui::RichText::new(format!("#{:02X}{:02X}{:02X}", v[0], v[1], v[2]))
                            .monospace()
                            .small(),
                    );
                }
                if clipped {
                    ui.label(
                        egui::RichText::new(lang.pick(
                            "shown clipped (beyond the screen)",
                            "abgeschnitten gezeigt (jenseits des Bildschirms)",
                        ))
                        .small()
                        .color(ui.visuals().warn_fg_color),
                    );
                }
                ui.horizontal(|ui| {
                    let l =
                        ui.label(egui::RichText::new(lang.pick("picker", "Farbwähler")).small());
                    let mut bytes = self
                        .all
                        .rgb255
                        .map_or([128, 128, 128], |v| v.map(|c| c.clamp(0, 255) as u8));
                    let resp = egui::color_picker::color_edit_button_srgb(ui, &mut bytes)
                        .labelled_by(l.id)
                        .on_hover_text(lang.pick(
                            "egui's colour picker: sets R, G, B = value/255",
                            "egui-Farbwähler: setzt R, G, B = Wert/255",
                        ));
                    if resp.changed() {
                        picked = Some(bytes.map(|b| f64::from(b) / 255.0));
                    }
                });
            });
        });
        if let Some(rgb) = picked {
            self.set_rgb(rgb);
        }
    }

    fn models_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        ui.vertical(|ui| {
            ui.label(egui::RichText::new(text("colour.models", lang)).strong());
            egui::Grid::new("colour-models")
                .num_columns(3)
                .spacing([10.0, 1.0])
                .striped(true)
                .show(ui, |ui| {
                    for m in Model::ALL {
                        let mark = if m == self.input.from {
                            "✎ "
                        } else if m == self.input.to {
                            "→ "
                        } else {
                            "   "
                        };
                        let name = egui::RichText::new(format!("{mark}{}", m.label())).monospace();
                        ui.label(if m == self.input.from || m == self.input.to {
                            name.strong()
                        } else {
                            name
                        });
                        ui.label(
                            egui::RichText::new(m.components().join(", "))
                                .monospace()
                                .weak(),
                        );
                        if let Some(v) = self.all.get(m) {
                            let mut s = show_value(m, &v, env.decimals);
                            if m.has_hue() && self.all.hue_undefined {
                                s.push_str(lang.pick("  H undefined", "  H undefiniert"));
                            }
                            ui.label(egui::RichText::new(s).monospace());
                        } else {
                            let why = if self.all.rgb.is_some() {
                                lang.pick("— (RGB outside [0, 1])", "— (RGB außerhalb [0, 1])")
                            } else {
                                "—"
                            };
                            ui.label(egui::RichText::new(why).weak());
                        }
                        ui.end_row();
                    }
                });
            if self.all.hue_undefined {
                ui.label(
                    egui::RichText::new(lang.pick(
                        "grey: the hue H is undefined; computed with H = 0",
                        "Grau: der Farbton H ist undefiniert; gerechnet mit H = 0",
                    ))
                    .small()
                    .color(ui.visuals().warn_fg_color),
                );
            }
        });
    }

    /// The panel's layout: the colour's controls on top; the steps of the conversion at the
    /// bottom (the player, the hand computation, the explanation and the pseudocode); the views
    /// in the middle, as wide as the panel (the diagram needs the room the shared layout gives
    /// its side pane).
    fn layout_ui(
        &mut self,
        ui: &mut egui::Ui,
        env: Env,
        trace: Option<&Trace>,
        error: Option<&str>,
        player: &mut Player,
    ) {
        let lang = env.lang;
        let len = trace.map_or(0, |t| t.steps.len());
        player.clamp(len);
        player.tick(ui.ctx(), len);
        let step = player.step;
        let before = (self.input.from, self.input.to);
        egui::Panel::top("colour-controls").show(ui, |ui| {
            ui.add_space(4.0);
            self.controls_ui(ui, env);
            if let Some(e) = error {
                ui.add_space(2.0);
                ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {e}"));
            }
            ui.add_space(4.0);
        });
        let mut jump = None;
        let room = ui.available_rect_before_wrap().size();
        let range = crate::panels::bottom_range(room.y, 140.0);
        crate::panels::sized_panel(
            egui::Panel::bottom("colour-steps"),
            270.0_f32.min(room.y * 0.36),
            range,
        )
        .show(ui, |ui| {
            ui.add_space(4.0);
            ui.horizontal_wrapped(|ui| player.ui(ui, len, lang));
            ui.separator();
            let Some(t) = trace else {
                return;
            };
            // The trace column as in every panel: explanation, pseudocode, variables, result,
            // in that order, wide enough that a pseudocode line reads as one line.
            let width = ui.available_width();
            egui::Panel::right("colour-explain")
                .resizable(true)
                .default_size((width * 0.46).clamp(240.0, 560.0))
                .min_size(200.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical()
                        .id_salt("colour-explain-scroll")
                        .show(ui, |ui| {
                            ui.label(
                                egui::RichText::new(lang.pick("Explanation", "Erklärung")).strong(),
                            );
                            trace_view::explanation_ui(ui, t, step, lang, env.decimals);
                            ui.add_space(4.0);
                            ui.label(
                                egui::RichText::new(lang.pick("Pseudocode", "Pseudocode")).strong(),
                            );
                            trace_view::pseudocode_ui(ui, t, step, lang);
                            if t.steps.get(step).is_some_and(|s| !s.vars.is_empty()) {
                                ui.add_space(4.0);
                                ui.label(
                                    egui::RichText::new(lang.pick("Variables", "Variablen"))
                                        .strong(),
                                );
                                trace_view::variables_in_ui(ui, t, step, env.decimals, Some(lang));
                            }
                            if !t.summary.is_empty() {
                                ui.add_space(4.0);
                                ui.label(
                                    egui::RichText::new(lang.pick("Result", "Ergebnis")).strong(),
                                );
                                for m in &t.summary {
                                    crate::notation::label(
                                        ui,
                                        &format!("• {}", m.render_with(lang, env.decimals)),
                                        |t| t,
                                    );
                                }
                            }
                        });
                });
            egui::CentralPanel::default().show(ui, |ui| {
                ui.label(egui::RichText::new(text(&t.table.title, lang)).strong());
                let current = t.steps.get(step).and_then(|s| s.row);
                // Follow the current line while playing and after a step by key or button
                // (not after a click on a line, which is in view already).
                let follow = player.playing || self.followed != Some(step);
                self.followed = Some(step);
                jump = paper_ui(ui, t, current, env, follow);
            });
        });
        if let Some(s) = jump {
            player.step = s;
            player.playing = false;
        }
        let range = crate::panels::side_range(room.x, 300.0);
        crate::panels::sized_panel(egui::Panel::left("colour-inputs"), 350.0, range).show(
            ui,
            |ui| {
                egui::ScrollArea::vertical()
                    .id_salt("colour-inputs-scroll")
                    .show(ui, |ui| {
                        ui.add_space(4.0);
                        self.inputs_ui(ui, env);
                    });
            },
        );
        egui::CentralPanel::default().show(ui, |ui| self.canvas_ui(ui, env));
        if (self.input.from, self.input.to) != before {
            self.pending_step = Some(0);
            if self.input.from == Model::Hsv {
                self.cone = Cone::Hsv;
            } else if self.input.from == Model::Hls {
                self.cone = Cone::Hls;
            }
        }
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        // Wrapped, so a narrow window does not widen the canvas beyond the panel.
        ui.horizontal_wrapped(|ui| {
            for (v, en, de) in [
                (ColourView::Diagram, "Chromaticity diagram", "Normfarbtafel"),
                (ColourView::Solids, "Cube and cone", "Würfel und Kegel"),
                (ColourView::Matrix, "Matrix RGB ↔ XYZ", "Matrix RGB ↔ XYZ"),
            ] {
                ui.selectable_value(&mut self.view, v, lang.pick(en, de));
            }
            ui.add_space(6.0);
            match self.view {
                ColourView::Diagram => {
                    ui.checkbox(&mut self.fill, lang.pick("colour fill", "Farbfüllung"))
                        .on_hover_text(lang.pick(
                            "approximate colours inside the locus (the screen shows sRGB only)",
                            "ungefähre Farben im Spektralfarbenzug (der Bildschirm zeigt nur sRGB)",
                        ));
                }
                ColourView::Solids => {
                    ui.radio_value(&mut self.cone, Cone::Hls, "HLS");
                    ui.radio_value(&mut self.cone, Cone::Hsv, "HSV");
                }
                ColourView::Matrix => {}
            }
        });
        ui.add_space(2.0);
        match self.view {
            ColourView::Diagram => {
                let data = diagram::DiagramData {
                    xy: self.gamut.as_ref().and_then(|g| g.xy),
                    colour: self.run().and_then(|c| c.display),
                    space: self.space.as_ref().and_then(|s| s.as_ref().ok()).cloned(),
                    fill: self.fill,
                    dark: ui.visuals().dark_mode,
                    lang,
                    decimals: env.decimals,
                };
                self.diagram.ui(ui, &data);
            }
            ColourView::Solids => {
                let data = solids::SolidData {
                    all: self.all.clone(),
                    colour: self.run().and_then(|c| c.display),
                    cone: self.cone,
                    dark: ui.visuals().dark_mode,
                    lang,
                    decimals: env.decimals,
                };
                self.solids.ui(ui, &data, &mut self.orbit);
            }
            ColourView::Matrix => {
                egui::ScrollArea::vertical()
                    .id_salt("colour-matrix-scroll")
                    .show(ui, |ui| matrix::matrix_ui(self, ui, env));
            }
        }
    }

    /// Where the colour lies: its chromaticity and the gamut tests of CIE RGB and sRGB.
    fn gamut_ui(&self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        let d = env.decimals;
        ui.label(
            egui::RichText::new(lang.pick(
                "The colour in the diagram",
                "Die Farbe in der Normfarbtafel",
            ))
            .strong(),
        );
        let Some(g) = &self.gamut else {
            ui.label(lang.pick("— (no valid colour)", "— (keine gültige Farbe)"));
            return;
        };
        match (g.xy, self.all.xyy) {
            (Some(xy), Some(v)) => {
                ui.label(
                    egui::RichText::new(format!(
                        "(x, y) = ({}, {}),  Y = {}",
                        format_decimal(xy[0], d),
                        format_decimal(xy[1], d),
                        format_decimal(v[2], d)
                    ))
                    .monospace(),
                );
            }
            _ => {
                ui.label(lang.pick(
                    "black: X + Y + Z = 0 has no chromaticity",
                    "Schwarz: X + Y + Z = 0 hat keine Farbart",
                ));
            }
        }
        if let Some(inside) = g.inside_locus {
            let (s, c) = if inside {
                (
                    lang.pick(
                        "inside the spectral locus: a real colour",
                        "im Spektralfarbenzug: eine reale Farbe",
                    ),
                    ui.visuals().text_color(),
                )
            } else {
                (
                    lang.pick(
                        "outside the spectral locus: not a real colour",
                        "außerhalb des Spektralfarbenzugs: keine reale Farbe",
                    ),
                    ui.visuals().warn_fg_color,
                )
            };
            ui.colored_label(c, s);
        }
        egui::Grid::new("colour-gamut")
            .num_columns(3)
            .spacing([10.0, 2.0])
            .show(ui, |ui| {
                ui.label(egui::RichText::new(lang.pick("space", "Raum")).weak());
                ui.label(
                    egui::RichText::new(lang.pick("weights R, G, B", "Gewichte R, G, B")).weak(),
                );
                ui.label(egui::RichText::new(lang.pick("gamut", "Gamut")).weak());
                ui.end_row();
                for (name, t) in [("CIE RGB", &g.cie_rgb), ("sRGB", &g.srgb)] {
                    ui.label(name);
                    ui.label(
                        egui::RichText::new(show_value(Model::Rgb, &t.weights, d)).monospace(),
                    );
                    let pick = |flags: [bool; 3]| -> Vec<&str> {
                        ["R", "G", "B"]
                            .iter()
                            .zip(flags)
                            .filter_map(|(n, b)| b.then_some(*n))
                            .collect()
                    };
                    let (verdict, warn) = if t.inside {
                        (lang.pick("inside", "innerhalb").to_string(), false)
                    } else if t.negative.iter().any(|b| *b) {
                        (
                            format!(
                                "{}: {} < 0",
                                lang.pick("outside", "außerhalb"),
                                pick(t.negative).join(", ")
                            ),
                            true,
                        )
                    } else {
                        (
                            format!(
                                "{}: {} > 1",
                                lang.pick("too bright", "zu hell"),
                                pick(t.above_one).join(", ")
                            ),
                            true,
                        )
                    };
                    if warn {
                        ui.colored_label(ui.visuals().warn_fg_color, verdict);
                    } else {
                        ui.label(verdict);
                    }
                    ui.end_row();
                }
            });
    }
}

/// A colour swatch (a hatched grey box when there is no colour).
fn swatch(ui: &mut egui::Ui, colour: Option<[u8; 3]>, size: egui::Vec2) {
    let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
    let p = ui.painter();
    let stroke = egui::Stroke::new(1.0, ui.visuals().widgets.noninteractive.bg_stroke.color);
    if let Some(c) = colour {
        p.rect_filled(rect, 4.0, egui::Color32::from_rgb(c[0], c[1], c[2]));
    } else {
        p.rect_filled(rect, 4.0, ui.visuals().faint_bg_color);
        p.line_segment([rect.left_bottom(), rect.right_top()], stroke);
    }
    p.rect_stroke(rect, 4.0, stroke, egui::StrokeKind::Inside);
}

impl ColourPanel {
    /// Sets the input to a practice task's (the `input` of its trace).
    fn load_task(&mut self, input: &serde_json::Value, lang: Lang) {
        match serde_json::from_value::<ColourInput>(input.clone()) {
            Ok(i) => {
                if let cg_core::colour::MatrixChoice::Custom { matrix, direction } = i.matrix {
                    self.custom = matrix;
                    self.custom_direction = direction;
                }
                self.input = i;
            }
            Err(_) => self.practice.refuse_unshowable(lang),
        }
    }
}

impl Panel for ColourPanel {
    fn id(&self) -> PanelId {
        PanelId::Colour
    }

    fn practising(&self) -> bool {
        self.practice.on
    }

    fn trace(&self) -> Option<&Trace> {
        self.run().map(|c| &c.trace)
    }

    fn player(&mut self) -> &mut Player {
        &mut self.player
    }

    fn ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let topic = cg_core::trainer::Topic::Color;
        if let Some(input) =
            super::practice::frame_ui(ui, "colour", topic, env.lang, &mut self.practice, &[])
        {
            self.load_task(&input, env.lang);
        }
        self.update();
        let error = self
            .error()
            .map(|e| e.message().render_with(env.lang, env.decimals));
        // The run's own trace: its formulas print at the reader's decimals.
        let run = self.run.as_ref().and_then(|r| r.as_ref().ok()).cloned();
        let before = self.input.clone();
        let mut player = std::mem::take(&mut self.player);
        // While practising, the trace reaches as far as the student has solved.
        let partial = if self.practice.reveals() {
            None
        } else {
            self.practice.visible_trace(env.lang)
        };
        let trace = match &partial {
            Some(t) => Some(&**t),
            None => run.as_ref().map(|c| &c.trace),
        };
        self.layout_ui(ui, env, trace, error.as_deref(), &mut player);
        if let Some(s) = self.pending_step.take() {
            player.step = s;
            player.playing = false;
        }
        self.player = player;
        if self.input != before {
            self.update();
            ui.ctx().request_repaint();
        }
    }

    fn canvas_png(&self) -> Option<&[u8]> {
        match self.view {
            ColourView::Solids => self.solids.png(),
            _ => self.diagram.png(),
        }
    }
}

impl ColourPanel {
    /// Bounds a saved state to what the controls produce; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        use crate::panels::bounds;
        let mut changed = self.player.sanitize();
        let d = ColourPanel::default();
        bounds::len(&mut self.input.value, 4, "input.value", &mut changed);
        for v in &mut self.input.value {
            bounds::float(v, -1e6, 1e6, 0.0, "input.value", &mut changed);
        }
        bounds::float32(
            &mut self.orbit[0],
            -1e6,
            1e6,
            d.orbit[0],
            "orbit",
            &mut changed,
        );
        bounds::float32(
            &mut self.orbit[1],
            -60.0,
            40.0,
            d.orbit[1],
            "orbit",
            &mut changed,
        );
        if !self
            .custom
            .iter()
            .flatten()
            .all(|x| x.is_finite() && x.abs() <= 1e6)
        {
            self.custom = d.custom;
            changed.push("custom");
        }
        changed.dedup();
        changed
    }
}
