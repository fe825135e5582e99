//! Panel 3: Phong lighting, computed by hand as in the exam. The inputs are laid out like an
//! exam sheet, every step of the computation is one line (formula, numbers, result), and the
//! core's renderer draws a sphere with exactly these lights, material and viewer: flat,
//! Gouraud and Phong shading side by side, P and the vectors n̂, l̂, v̂, r̂ drawn on it. A click on
//! the sphere takes P and n from the surface.

use super::shell::{Algorithm, Shell, SteppedPanel, algorithm};
use super::{Env, PanelId, presets_ui};
use crate::canvas::{Align, Painter, Palette, hash_of, with_alpha};
use cg_core::i18n::text;
use cg_core::phong::{self, Light, LightKind, Model, Phong, PhongError, PhongInput, Term};
use cg_core::phong_scene::{self, LitSphere, Projector};
use cg_core::render::{Framebuffer, Renderer, Shading};
use cg_core::trace::format_decimal;
use cg_core::{Format, Lang};
use glam::{DVec2, DVec3, Vec3};
use serde::{Deserialize, Serialize};
use tiny_skia::Color;

/// The most lights the sheet offers (the core takes up to [`phong::MAX_LIGHTS`]).
const SHEET_LIGHTS: usize = 4;
/// The views' background, the same in both themes so the lit sphere reads as a picture.
const TILE_BG: [f32; 3] = [0.2, 0.215, 0.255];
/// The vector arrows' length as a fraction of the sphere's radius.
const ARROW: f64 = 0.5;

/// The Phong panel.
#[derive(Default, Serialize, Deserialize)]
#[serde(default)]
pub struct PhongPanel {
    /// The exam task: P, n, V, material, lights, model and setting.
    pub input: PhongInput,
    /// Player, run, canvas (only the player is saved).
    #[serde(flatten)]
    pub shell: Shell<PhongAlgo>,
    /// The light whose inputs the sheet shows.
    pub light_tab: usize,
    /// The sphere of the 3D view, kept while P and n lie on it (so a click does not move it).
    pub sphere: Option<LitSphere>,
    /// The language and decimals of this frame.
    #[serde(skip)]
    env: Option<Env>,
    /// The renderer, keeping its buffers between frames.
    #[serde(skip)]
    renderer: Renderer,
    /// The rendered views, redone only when the input or the layout changes.
    #[serde(skip)]
    renders: Option<Renders>,
    /// Where the views were shown in the last frame.
    #[serde(skip)]
    last_tiles: Vec<ShownTile>,
    /// The step the sheet scrolls to, and for how many more frames.
    #[serde(skip)]
    scrolled_to: Option<(usize, u8)>,
    /// The format last copied and when (for a short confirmation).
    #[serde(skip)]
    copied: Option<(Format, f64)>,
}

/// One rendered view.
struct TileRender {
    shading: Shading,
    framebuffer: Framebuffer,
    projector: Projector,
}

/// The rendered views and what they were rendered for.
struct Renders {
    key: u64,
    tiles: Vec<TileRender>,
}

/// A view as shown on the screen.
#[derive(Debug, Clone, Copy)]
struct ShownTile {
    shading: Shading,
    /// Screen rectangle (points).
    rect: egui::Rect,
    /// Physical pixels per point.
    ppp: f32,
    projector: Projector,
}

/// What a view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
enum ViewKind {
    /// The sphere rendered with this shading.
    Render(Shading),
    /// The vectors at P seen from the side (drawn, not rendered).
    Side,
}

/// Where a view goes inside the canvas (pixmap pixels).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
struct TileSpot {
    kind: ViewKind,
    min: [u32; 2],
    size: u32,
}

/// The views and the box for the caption (pixmap pixels), and the canvas height (points).
#[derive(Debug, Clone, PartialEq, Serialize)]
struct ViewsLayout {
    spots: Vec<TileSpot>,
    /// `[x, y, width, height]` of the caption.
    caption: [f32; 4],
    /// True when the caption sits beside the small views (short lines).
    narrow: bool,
    height: f32,
}

fn shading_name(s: Shading, lang: Lang) -> &'static str {
    match s {
        Shading::Flat => lang.pick("Flat shading", "Flat Shading"),
        Shading::Gouraud => lang.pick("Gouraud shading", "Gouraud-Shading"),
        _ => lang.pick("Phong shading", "Phong-Shading"),
    }
}

/// Parses a number as typed: `0.5`, `0,5`, `-2/3`.
fn parse_num(s: &str) -> Option<f64> {
    let s = s.trim().replace(',', ".").replace('−', "-");
    let x = match s.split_once('/') {
        Some((a, b)) => a.trim().parse::<f64>().ok()? / b.trim().parse::<f64>().ok()?,
        None => s.parse::<f64>().ok()?,
    };
    x.is_finite().then_some(x)
}

/// How a number is shown in its field.
fn show_num(x: f64) -> String {
    format_decimal(x, 6).replace('-', "−")
}

/// A number field without a visible label (the sheet shows the name once); `name` is its
/// accessible name. Keeps what was typed while it does not parse. Returns true on a change.
fn num_edit(ui: &mut egui::Ui, id: egui::Id, value: &mut f64, name: &str, lang: Lang) -> bool {
    let mut buffer: String = ui
        .data_mut(|d| d.get_temp::<String>(id))
        .unwrap_or_else(|| show_num(*value));
    if parse_num(&buffer) != Some(*value) && !ui.memory(|m| m.has_focus(id)) {
        buffer = show_num(*value);
    }
    let parsed = parse_num(&buffer);
    let mut edit = egui::TextEdit::singleline(&mut buffer)
        .id(id)
        .desired_width(46.0)
        .align(egui::Align2::RIGHT_CENTER);
    if parsed.is_none() {
        edit = edit.text_color(ui.visuals().error_fg_color);
    }
    let resp = ui.add(edit).accessible_name(name);
    let hint = if parsed.is_none() {
        format!(
            "{name}: {}",
            lang.pick(
                "not a number (examples: 0.5, 0,5, −2/3)",
                "keine Zahl (Beispiele: 0.5, 0,5, −2/3)"
            )
        )
    } else {
        name.to_string()
    };
    resp.on_hover_text(hint);
    let mut changed = false;
    if let Some(x) = parse_num(&buffer)
        && x.to_bits() != value.to_bits()
    {
        *value = x;
        changed = true;
    }
    ui.data_mut(|d| d.insert_temp(id, buffer));
    changed
}

/// `name = (x, y, z)` with three fields named `name x`, `name y`, `name z`.
fn vec_edit(ui: &mut egui::Ui, salt: &str, v: &mut DVec3, name: &str, lang: Lang) -> bool {
    ui.label(egui::RichText::new(format!("{name} =")).strong());
    ui.spacing_mut().item_spacing.x = 2.0;
    ui.label("(");
    let mut a = v.to_array();
    let mut changed = false;
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        let id = egui::Id::unique(("phong-vec", salt, i));
        changed |= num_edit(ui, id, &mut a[i], &format!("{name} {axis}"), lang);
        if i < 2 {
            ui.label(",");
        }
    }
    ui.label(")");
    ui.spacing_mut().item_spacing.x = 8.0;
    if changed {
        *v = DVec3::from_array(a);
    }
    changed
}

/// `name = g` (grey) or `name = (r, g, b)`, with a switch between the two.
fn term_edit(ui: &mut egui::Ui, salt: &str, t: &mut Term, name: &str, lang: Lang) -> bool {
    ui.label(egui::RichText::new(format!("{name} =")).strong());
    let mut changed = false;
    ui.spacing_mut().item_spacing.x = 2.0;
    match t {
        Term::Grey(g) => {
            changed |= num_edit(ui, egui::Id::unique(("phong-term", salt)), g, name, lang);
        }
        Term::Rgb(c) => {
            ui.label("(");
            for (i, ch) in ["R", "G", "B"].iter().enumerate() {
                let id = egui::Id::unique(("phong-term", salt, i));
                changed |= num_edit(ui, id, &mut c[i], &format!("{name} {ch}"), lang);
                if i < 2 {
                    ui.label(",");
                }
            }
            ui.label(")");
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
enum Kind {
    Point,
    Directional,
    Spot,
}

fn kind_of(k: &LightKind) -> Kind {
    match k {
        LightKind::Point { .. } => Kind::Point,
        LightKind::Directional { .. } => Kind::Directional,
        LightKind::Spot { .. } => Kind::Spot,
    }
}

/// `kind` converted to `to`, keeping the light's direction at P: a point light at L becomes the
/// directional light `l = L − P`, a spot at L aimed at P, and back.
fn convert_kind(kind: LightKind, to: Kind, p: DVec3) -> LightKind {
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

algorithm! {
    /// The Phong computation of the core.
    PhongAlgo: PhongInput => Phong, PhongError;
    run: phong::phong
}

impl PhongPanel {
    fn lang(&self) -> Lang {
        self.env.map_or(Lang::De, |e| e.lang)
    }

    fn decimals(&self) -> usize {
        self.env.map_or(4, |e| e.decimals)
    }

    /// After a new run: refits the sphere unless P and n still lie on it.
    fn refit_sphere(&mut self, recomputed: bool) {
        if recomputed && !self.sphere.is_some_and(|s| s.holds(&self.input)) {
            self.sphere = LitSphere::fit(&self.input);
        }
    }

    /// The current run, if the input is valid.
    pub fn run(&self) -> Option<&Phong> {
        self.shell.memo.ok()
    }

    /// Why the input is invalid, in the panel's language.
    pub fn error(&self) -> Option<String> {
        self.shell
            .memo
            .err()
            .map(|e| PhongAlgo::error_text(e, self.lang()))
    }

    /// The screen position of `p_world` in the view with `shading`, as last shown (for tests).
    pub fn screen_of(&self, shading: Shading, p_world: DVec3) -> Option<egui::Pos2> {
        let t = self.last_tiles.iter().find(|t| t.shading == shading)?;
        let px = t.projector.project(p_world)?;
        Some(t.rect.min + egui::vec2(px.x as f32, px.y as f32) / t.ppp)
    }

    /// The colour of the rendered view with `shading` at P's pixel (for tests).
    pub fn pixel_at_p(&self, shading: Shading) -> Option<[u8; 4]> {
        let r = self.renders.as_ref()?;
        let t = r.tiles.iter().find(|t| t.shading == shading)?;
        pixel_at(t, self.input.point)
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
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
                        ui.label(egui::RichText::new("n =").strong());
                        num_edit(
                            ui,
                            egui::Id::unique("phong-shininess"),
                            &mut m.shininess,
                            lang.pick("n (shininess)", "n (Reflexionsexponent)"),
                            lang,
                        );
                    });
                    ui.end_row();

                    head(ui, lang.pick("Model", "Modell"));
                    ui.horizontal_wrapped(|ui| {
                        ui.radio_value(&mut self.input.model, Model::Phong, "Phong")
                            .on_hover_text("cos α = l̂·r̂_v");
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
                        ui.checkbox(
                            &mut self.input.spot_scales_ambient,
                            lang.pick("spot scales I_a too", "Spot skaliert auch I_a"),
                        )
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
    fn light_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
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
    fn light_geometry_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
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
            LightKind::Spot {
                position,
                direction,
                exponent,
                cutoff_deg,
            } => {
                vec_edit(ui, "l-pos", position, "L", lang);
                ui.add_space(6.0);
                vec_edit(ui, "l-axis", direction, "d₀", lang);
                ui.add_space(6.0);
                ui.label(egui::RichText::new("e =").strong());
                num_edit(
                    ui,
                    egui::Id::unique("phong-spot-e"),
                    exponent,
                    lang.pick("spot exponent e", "Spot-Exponent e"),
                    lang,
                );
                ui.label(egui::RichText::new("δ =").strong());
                num_edit(
                    ui,
                    egui::Id::unique("phong-spot-cutoff"),
                    cutoff_deg,
                    lang.pick("cut-off angle δ (degrees)", "Grenzwinkel δ (Grad)"),
                    lang,
                );
                ui.label("°");
            }
        }
    }

    /// The views (top) and the hand computation, one line per step (below).
    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let avail = ui.available_rect_before_wrap();
        let ppp = ui.ctx().pixels_per_point();
        let layout = views_layout(avail.width(), avail.height(), ppp);
        let views = egui::Rect::from_min_size(avail.min, egui::vec2(avail.width(), layout.height));
        let response = ui.allocate_rect(views, egui::Sense::click());
        self.views_ui(ui, &response, views, &layout, step, lang);
        ui.add_space(6.0);
        self.sheet_ui(ui, step, lang);
    }

    fn views_ui(
        &mut self,
        ui: &mut egui::Ui,
        response: &egui::Response,
        rect: egui::Rect,
        layout: &ViewsLayout,
        step: usize,
        lang: Lang,
    ) {
        let spots = layout.spots.as_slice();
        let ppp = ui.ctx().pixels_per_point();
        let dark = ui.visuals().dark_mode;
        // A click on a sphere (as shown in the last frame) picks P and n there.
        let sphere = self.sphere;
        let hit_at = |pos: egui::Pos2, tiles: &[ShownTile]| {
            let t = tiles.iter().find(|t| t.rect.contains(pos))?;
            let px = (pos - t.rect.min) * t.ppp;
            phong_scene::pick(&sphere?, &t.projector, f64::from(px.x), f64::from(px.y))
        };
        if response
            .hover_pos()
            .is_some_and(|pos| hit_at(pos, &self.last_tiles).is_some())
        {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Crosshair);
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
            && let (Some(hit), Some(s)) = (hit_at(pos, &self.last_tiles), sphere)
        {
            self.input = s.picked(&self.input, hit);
            let recomputed = self.shell.memo.refresh(&self.input);
            self.refit_sphere(recomputed);
        }

        let run = self.shell.memo.ok_arc();
        let sphere = self.sphere;
        // Render when the input or the layout changed.
        let key = hash_of(&(&self.input, sphere, spots), 3);
        if run.is_some() && self.renders.as_ref().is_none_or(|r| r.key != key) {
            self.renders = sphere.and_then(|s| {
                render_tiles(&mut self.renderer, &self.input, &s, spots)
                    .map(|tiles| Renders { key, tiles })
            });
        }
        let renders = if run.is_some() {
            self.renders.as_ref()
        } else {
            None
        };
        self.last_tiles = renders
            .map(|r| {
                spots
                    .iter()
                    .filter_map(|s| {
                        let ViewKind::Render(shading) = s.kind else {
                            return None;
                        };
                        let t = r.tiles.iter().find(|t| t.shading == shading)?;
                        Some(ShownTile {
                            shading,
                            rect: egui::Rect::from_min_size(
                                rect.min + egui::vec2(s.min[0] as f32, s.min[1] as f32) / ppp,
                                egui::Vec2::splat(s.size as f32 / ppp),
                            ),
                            ppp,
                            projector: t.projector,
                        })
                    })
                    .collect()
            })
            .unwrap_or_default();

        let decimals = self.decimals();
        let input = self.input.clone();
        let key = hash_of(
            &(
                &input,
                sphere,
                layout,
                step,
                dark,
                lang,
                decimals,
                run.is_some(),
            ),
            11,
        );
        self.shell.canvas.show(ui, rect, key, |p| {
            let pal = Palette::new(dark);
            match (run.as_deref(), renders, sphere) {
                (Some(run), Some(renders), Some(sphere)) => {
                    let scene = SceneOverlay {
                        run,
                        input: &input,
                        sphere,
                        step,
                        lang,
                        decimals,
                    };
                    for spot in spots {
                        match spot.kind {
                            ViewKind::Render(shading) => {
                                if let Some(tile) =
                                    renders.tiles.iter().find(|t| t.shading == shading)
                                {
                                    draw_tile(p, spot, tile, &scene);
                                }
                            }
                            ViewKind::Side => draw_side(p, spot, &scene),
                        }
                    }
                    draw_caption(p, layout, &scene, &pal);
                }
                _ => {
                    p.text(
                        [p.width() / 2.0, p.height() / 2.0],
                        lang.pick(
                            "No picture: the input is not valid (see the message above).",
                            "Kein Bild: die Eingabe ist ungültig (siehe die Meldung oben).",
                        ),
                        13.0,
                        pal.muted,
                        Align::Center,
                    );
                }
            }
        });
    }

    /// The hand computation: one line per step, the current one highlighted, later ones
    /// dimmed; a click on a line shows that step. Copy buttons for Markdown and LaTeX.
    fn sheet_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let decimals = self.decimals();
        let Some(run) = self.shell.memo.ok_arc() else {
            return;
        };
        let trace = &run.trace;
        let now = ui.input(|i| i.time);
        ui.horizontal(|ui| {
            ui.label(
                egui::RichText::new(
                    lang.pick("Computation, line by line", "Rechenweg, Zeile für Zeile"),
                )
                .strong()
                .size(15.0),
            );
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                for (format, name) in [(Format::Tex, "LaTeX"), (Format::Md, "Markdown")] {
                    let label = format!("📋 {name}");
                    let hover = match format {
                        Format::Tex => lang.pick(
                            "Copy the computation as a LaTeX table (booktabs)",
                            "Die Rechnung als LaTeX-Tabelle (booktabs) kopieren",
                        ),
                        _ => lang.pick(
                            "Copy the computation as Markdown: the table and every step",
                            "Die Rechnung als Markdown kopieren: Tabelle und alle Schritte",
                        ),
                    };
                    if ui.button(label).on_hover_text(hover).clicked() {
                        let out = cg_core::export::render(trace, format, lang, decimals);
                        ui.ctx().copy_text(out);
                        self.copied = Some((format, now));
                    }
                }
                if let Some((format, at)) = self.copied {
                    if now - at < 2.5 {
                        let what = if format == Format::Tex {
                            "LaTeX"
                        } else {
                            "Markdown"
                        };
                        ui.label(
                            egui::RichText::new(format!(
                                "✔ {} {what}",
                                lang.pick("copied as", "kopiert als")
                            ))
                            .color(ui.visuals().selection.bg_fill),
                        );
                        ui.ctx()
                            .request_repaint_after(std::time::Duration::from_millis(300));
                    } else {
                        self.copied = None;
                    }
                }
            });
        });
        // Keep the current line in sight for a few frames after it changed (the first frames
        // of a new layout still move the sheet).
        if self.scrolled_to.is_none_or(|(s, _)| s != step) {
            self.scrolled_to = Some((step, 4));
        }
        let scroll_now = self.scrolled_to.is_some_and(|(_, n)| n > 0);
        if let Some((_, n)) = &mut self.scrolled_to {
            *n = n.saturating_sub(1);
            if *n > 0 {
                ui.ctx().request_repaint();
            }
        }
        let hl = if ui.visuals().dark_mode {
            egui::Color32::from_rgb(70, 62, 20)
        } else {
            egui::Color32::from_rgb(255, 240, 170)
        };
        let mut jump = None;
        egui::ScrollArea::vertical()
            .id_salt("phong-sheet-lines")
            .auto_shrink([false, false])
            .animated(false)
            .show(ui, |ui| {
                for (i, s) in trace.steps.iter().enumerate() {
                    let line = s.message.render_with(lang, decimals);
                    let mut rich = egui::RichText::new(format!("{:>2}  {line}", i + 1));
                    if i == step {
                        rich = rich.strong().color(ui.visuals().strong_text_color());
                    } else if i > step {
                        rich = rich.color(ui.visuals().weak_text_color());
                    }
                    let frame = egui::Frame::new()
                        .fill(if i == step {
                            hl
                        } else {
                            egui::Color32::TRANSPARENT
                        })
                        .inner_margin(egui::Margin::symmetric(4, 1))
                        .corner_radius(3.0);
                    let r = frame
                        .show(ui, |ui| {
                            ui.set_min_width(ui.available_width());
                            ui.add(egui::Label::new(rich).wrap().sense(egui::Sense::click()))
                        })
                        .inner;
                    if r.clicked() {
                        jump = Some(i);
                    }
                    if i == step && scroll_now {
                        r.scroll_to_me(Some(egui::Align::Center));
                    }
                }
            });
        if jump.is_some() {
            self.shell.pending_step = jump;
        }
    }
}

/// The views: the Phong-shaded sphere and the side view of the vectors large, the flat and the
/// Gouraud view small beside them on a wide canvas, below them on a narrow one.
fn views_layout(width: f32, height: f32, ppp: f32) -> ViewsLayout {
    let gap = 8.0;
    // At least the canvas minimum of every panel (plus a little for the flat and Gouraud row).
    let budget = (height * 0.66).max(super::MIN_CANVAS.y + 10.0);
    let px = |x: f32| (x * ppp).round().max(1.0) as u32;
    let caption = 38.0;
    // Wide: [Phong B][side B][flat c / Gouraud c], c = (B − gap)/2, caption below.
    let big = ((width - 2.0 * gap) / 2.5).min(270.0).min(budget - caption);
    if big >= 190.0 {
        let small = (big - gap) / 2.0;
        let total = 2.0 * big + small + 2.0 * gap;
        let x0 = ((width - total) / 2.0).max(0.0);
        let x2 = x0 + 2.0 * (big + gap);
        let spot = |kind, x: f32, y: f32, size: f32| TileSpot {
            kind,
            min: [px(x), px(y)],
            size: px(size),
        };
        return ViewsLayout {
            spots: vec![
                spot(ViewKind::Render(Shading::Phong), x0, 0.0, big),
                spot(ViewKind::Side, x0 + big + gap, 0.0, big),
                spot(ViewKind::Render(Shading::Flat), x2, 0.0, small),
                spot(ViewKind::Render(Shading::Gouraud), x2, small + gap, small),
            ],
            caption: [
                x0 * ppp,
                (big + 4.0) * ppp,
                total * ppp,
                (caption - 4.0) * ppp,
            ],
            narrow: false,
            height: big + caption,
        };
    }
    // Narrow: [Phong B][side B] above, [flat c][Gouraud c][caption] below.
    let big = ((width - gap) / 2.0).clamp(60.0, 240.0);
    let small = (budget - big - gap).min(big * 0.55).max(40.0);
    let total = 2.0 * big + gap;
    let x0 = ((width - total) / 2.0).max(0.0);
    let y1 = big + gap;
    let spot = |kind, x: f32, y: f32, size: f32| TileSpot {
        kind,
        min: [px(x), px(y)],
        size: px(size),
    };
    let text_x = x0 + 2.0 * (small + gap);
    ViewsLayout {
        spots: vec![
            spot(ViewKind::Render(Shading::Phong), x0, 0.0, big),
            spot(ViewKind::Side, x0 + big + gap, 0.0, big),
            spot(ViewKind::Render(Shading::Flat), x0, y1, small),
            spot(
                ViewKind::Render(Shading::Gouraud),
                x0 + small + gap,
                y1,
                small,
            ),
        ],
        caption: [
            text_x * ppp,
            y1 * ppp,
            (x0 + total - text_x).max(0.0) * ppp,
            small * ppp,
        ],
        narrow: true,
        height: y1 + small,
    }
}

fn render_tiles(
    renderer: &mut Renderer,
    input: &PhongInput,
    sphere: &LitSphere,
    spots: &[TileSpot],
) -> Option<Vec<TileRender>> {
    let camera = phong_scene::camera(input, sphere)?;
    let scene = phong_scene::scene(input, sphere).ok()?;
    let bg = Vec3::from_array(TILE_BG);
    spots
        .iter()
        .filter_map(|s| match s.kind {
            ViewKind::Render(shading) => Some((shading, s.size)),
            ViewKind::Side => None,
        })
        .map(|(shading, size)| {
            let mut framebuffer = Framebuffer::new(size, size).ok()?;
            let settings = phong_scene::settings(input, shading, bg);
            renderer
                .render(&scene, &camera, &settings, &mut framebuffer)
                .ok()?;
            Some(TileRender {
                shading,
                framebuffer,
                projector: Projector::new(&camera, size, size)?,
            })
        })
        .collect()
}

/// The colour at P's pixel of a view.
fn pixel_at(t: &TileRender, p: DVec3) -> Option<[u8; 4]> {
    let at = t.projector.project(p)?;
    if at.x < 0.0 || at.y < 0.0 {
        return None;
    }
    t.framebuffer
        .pixel(at.x.floor() as u32, at.y.floor() as u32)
}

/// What the overlays show.
struct SceneOverlay<'a> {
    run: &'a Phong,
    input: &'a PhongInput,
    sphere: LitSphere,
    step: usize,
    lang: Lang,
    decimals: usize,
}

impl SceneOverlay<'_> {
    /// The pseudocode line and light of step `s`.
    fn line_of(&self, s: usize) -> (Option<usize>, Option<usize>) {
        self.run.trace.steps.get(s).map_or((None, None), |st| {
            (
                st.line,
                st.data
                    .get("light")
                    .and_then(serde_json::Value::as_u64)
                    .map(|j| j as usize),
            )
        })
    }

    /// How far the computation has got to a vector: not yet, done, or in the current step.
    fn state(&self, line: usize, light: Option<usize>) -> Stage {
        let matches = |s: usize| {
            let (l, j) = self.line_of(s);
            l == Some(line) && (light.is_none() || j == light)
        };
        if matches(self.step) {
            Stage::Now
        } else if (0..self.step).any(matches) {
            Stage::Done
        } else {
            Stage::Later
        }
    }

    /// The light (from 0) of the current step, when the step is about an angle:
    /// `(light, Θ shown, α shown)`.
    fn angles(&self) -> Option<(usize, bool, bool)> {
        let (line, light) = self.line_of(self.step);
        let j = light?.checked_sub(1)?;
        let theta = line == Some(line::COS_THETA);
        let alpha =
            line.is_some_and(|l| [line::COS_ALPHA, line::OTHER_FORM, line::POWER].contains(&l));
        (theta || alpha).then_some((j, theta, alpha))
    }

    /// The vectors to draw: direction, colour, name, stage, dashed.
    fn vectors(&self, with_view: bool) -> Vec<Vector> {
        let run = self.run;
        let mut out = vec![(
            run.n_hat,
            Ink::N,
            "n̂".to_string(),
            self.state(line::NORMAL, None),
            false,
        )];
        let several = run.lights.len() > 1;
        for (j, lt) in run.lights.iter().enumerate() {
            let k = j + 1;
            let sub = if several { subscript(k) } else { String::new() };
            let mut st = self.state(line::LIGHT, Some(k));
            if self.state(line::SPOT, Some(k)) == Stage::Now {
                st = Stage::Now;
            }
            out.push((lt.l_hat, Ink::L, format!("l̂{sub}"), st, false));
            if with_view {
                if let Some(h) = lt.h {
                    out.push((
                        h,
                        Ink::H,
                        format!("ĥ{sub}"),
                        self.state(line::HALF, Some(k)),
                        false,
                    ));
                }
                if self.state(line::OTHER_FORM, Some(k)) == Stage::Now {
                    out.push((lt.r_l, Ink::R, format!("r̂_l{sub}"), Stage::Now, true));
                }
            }
        }
        if with_view {
            out.push((
                run.v_hat,
                Ink::V,
                "v̂".to_string(),
                self.state(line::VIEWER, None),
                false,
            ));
            if self.input.model == Model::Phong {
                out.push((
                    run.r_v,
                    Ink::R,
                    "r̂_v".to_string(),
                    self.state(line::REFLECT, None),
                    false,
                ));
            }
        }
        out
    }
}

/// How far the computation has got to a vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Stage {
    Later,
    Done,
    Now,
}

/// Pseudocode lines of the core's trace (see `cg_core::phong`).
mod line {
    pub const NORMAL: usize = 0;
    pub const LIGHT: usize = 1;
    pub const SPOT: usize = 2;
    pub const VIEWER: usize = 3;
    pub const REFLECT: usize = 4;
    pub const HALF: usize = 5;
    pub const COS_THETA: usize = 6;
    pub const COS_ALPHA: usize = 7;
    pub const OTHER_FORM: usize = 8;
    pub const POWER: usize = 9;
}

fn rgb8(r: u8, g: u8, b: u8) -> Color {
    Color::from_rgba8(r, g, b, 255)
}

/// The vectors' colours on the dark views.
struct Ink;
impl Ink {
    const N: [u8; 3] = [96, 160, 255];
    const L: [u8; 3] = [255, 196, 48];
    const V: [u8; 3] = [90, 215, 130];
    const R: [u8; 3] = [255, 98, 98];
    const H: [u8; 3] = [200, 130, 255];
    fn c(c: [u8; 3]) -> Color {
        rgb8(c[0], c[1], c[2])
    }
}

const WHITE: [u8; 3] = [236, 238, 244];
const MUTED: [u8; 3] = [150, 156, 170];

fn label_bg() -> Color {
    Color::from_rgba8(18, 20, 26, 200)
}

/// Labels placed so far on a view, to keep new ones clear of them.
struct Labels(Vec<[f32; 2]>);

impl Labels {
    /// Draws `s` near `at`, moved down in steps until it is clear of the labels before it.
    fn put(&mut self, p: &mut Painter, at: [f32; 2], s: &str, size: f32, fg: Color) {
        let step = 15.0 * p.ppp;
        let w = p.text_width(s, size);
        let mut pos = at;
        for k in 0..6 {
            let clear = self.0.iter().all(|q| {
                (q[0] - pos[0]).abs() > (w / 2.0 + 14.0 * p.ppp) || (q[1] - pos[1]).abs() > step
            });
            if clear {
                break;
            }
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            pos = [at[0], at[1] + sign * step * (k / 2 + 1) as f32];
        }
        // Inside the view.
        let m = 4.0 * p.ppp;
        let half_h = size * p.ppp * 0.7;
        let pos = [
            pos[0].clamp(w / 2.0 + m, (p.width() - w / 2.0 - m).max(w / 2.0 + m)),
            pos[1].clamp(half_h + m, (p.height() - half_h - m).max(half_h + m)),
        ];
        self.0.push(pos);
        p.label(pos, s, size, fg, label_bg(), Align::Center);
    }
}

/// A label to draw once every arrow is drawn: position, text, size, colour.
type PendingLabel = ([f32; 2], String, f32, Color);

/// A vector to draw: direction, colour, name, stage, dashed.
type Vector = (DVec3, [u8; 3], String, Stage, bool);

/// An arrow for a vector at its stage; returns its name's label, beyond the tip.
fn vector_arrow(
    p: &mut Painter,
    from: [f32; 2],
    to: [f32; 2],
    ink: [u8; 3],
    name: &str,
    stage: Stage,
    dashed: bool,
) -> PendingLabel {
    let (alpha, width) = match stage {
        Stage::Later => (0.3, 1.4),
        Stage::Done => (0.95, 2.2),
        Stage::Now => (1.0, 3.6),
    };
    let color = with_alpha(Ink::c(ink), alpha);
    if dashed {
        p.line(from, to, color, width, Some(4.0));
        p.arrow(lerp2(from, to, 0.85), to, color, width);
    } else {
        p.arrow(from, to, color, width);
    }
    let d = [to[0] - from[0], to[1] - from[1]];
    let l = (d[0] * d[0] + d[1] * d[1]).sqrt().max(1.0);
    let at = [
        to[0] + d[0] / l * 13.0 * p.ppp,
        to[1] + d[1] / l * 13.0 * p.ppp,
    ];
    let fg = if stage == Stage::Later {
        Ink::c(MUTED)
    } else {
        Ink::c(WHITE)
    };
    let size = if stage == Stage::Now { 13.0 } else { 12.0 };
    (at, name.to_string(), size, fg)
}

/// Arrows for `vectors` from `from` (tips by `tip`), then their labels on top. Vectors with a
/// negative component along `below` (under the tangent plane) are dashed.
fn arrows(
    p: &mut Painter,
    labels: &mut Labels,
    from: [f32; 2],
    vectors: Vec<Vector>,
    tip: &dyn Fn(DVec3) -> Option<[f32; 2]>,
    all_dashed: bool,
    below: Option<DVec3>,
) {
    let mut pending = Vec::new();
    for (dir, ink, name, stage, dashed) in vectors {
        let under = below.is_some_and(|n| dir.dot(n) < -1e-9);
        if let Some(to) = tip(dir) {
            pending.push(vector_arrow(
                p,
                from,
                to,
                ink,
                &name,
                stage,
                dashed || all_dashed || under,
            ));
        }
    }
    for (at, s, size, fg) in pending {
        labels.put(p, at, &s, size, fg);
    }
}

/// Vectors with the same direction share one arrow and one label (`l̂ = r̂_v`).
fn merge_equal(vectors: Vec<Vector>) -> Vec<Vector> {
    let mut out: Vec<Vector> = Vec::new();
    for v in vectors {
        if let Some(same) = out
            .iter_mut()
            .find(|o| o.0.dot(v.0) > 0.5f64.to_radians().cos())
        {
            same.2 = format!("{} = {}", same.2, v.2);
            if v.3 == Stage::Now || (v.3 == Stage::Done && same.3 == Stage::Later) {
                same.3 = v.3;
            }
        } else {
            out.push(v);
        }
    }
    out
}

/// Draws one rendered view into its own pixmap (so the overlay stays inside) and puts it in
/// place.
fn draw_tile(p: &mut Painter, spot: &TileSpot, tile: &TileRender, sc: &SceneOverlay<'_>) {
    let Some(mut local) = Painter::new(spot.size, spot.size, p.ppp, Color::BLACK) else {
        return;
    };
    blit(&mut local, &tile.framebuffer, 0, 0);
    overlay(&mut local, tile, sc);
    put(p, &local, spot);
}

fn put(p: &mut Painter, local: &Painter, spot: &TileSpot) {
    p.pixmap.draw_pixmap(
        spot.min[0] as i32,
        spot.min[1] as i32,
        local.pixmap.as_ref(),
        &tiny_skia::PixmapPaint::default(),
        tiny_skia::Transform::identity(),
        None,
    );
}

/// P, n̂ and l̂, the lights and the labels on a rendered view. Seen from V, v̂ points at the eye
/// and `r̂_v` lies on the line of n̂: those are drawn in the side view.
fn overlay(p: &mut Painter, tile: &TileRender, sc: &SceneOverlay<'_>) {
    let size = p.width();
    let pp = p.ppp;
    let proj = &tile.projector;
    let run = sc.run;
    let lang = sc.lang;
    let white = Ink::c(WHITE);
    let to_px = |v: DVec2| [v.x as f32, v.y as f32];
    let main = tile.shading == Shading::Phong;
    let mut labels = Labels(Vec::new());
    let visible = run.n_dot_v > 0.0;

    if main {
        // Lights with a position, and a spot's axis.
        for (j, (lt, light)) in run.lights.iter().zip(&sc.input.lights).enumerate() {
            let Some(pos) = lt.position else { continue };
            let Some(at) = proj.project(pos).map(to_px) else {
                continue;
            };
            if let LightKind::Spot { direction, .. } = light.kind {
                let reach = (run.point - pos).length() * 1.15;
                if let Some((_, d)) = phong::normalise(direction)
                    && let Some(end) = proj.project(pos + reach * d).map(to_px)
                {
                    p.line(at, end, with_alpha(Ink::c(Ink::L), 0.7), 1.2, Some(5.0));
                }
            }
            if at[0] > -20.0 && at[1] > -20.0 && at[0] < size + 20.0 && at[1] < size + 20.0 {
                sun(p, at, Ink::c(Ink::L));
                let name = if run.lights.len() > 1 {
                    format!("L{}", subscript(j + 1))
                } else {
                    "L".into()
                };
                labels.put(
                    p,
                    [at[0] + 16.0 * pp, at[1] - 12.0 * pp],
                    &name,
                    12.0,
                    white,
                );
            }
        }
    }

    let Some(p_at) = proj.project(run.point).map(to_px) else {
        return;
    };
    labels.0.push(p_at);
    if main {
        let len = ARROW * sc.sphere.radius;
        if let Some((j, theta, _)) = sc.angles()
            && theta
            && let Some(lt) = run.lights.get(j)
        {
            let project = |q: DVec3| proj.project(q).map(to_px);
            arc(
                p,
                &mut labels,
                &project,
                run.point,
                run.n_hat,
                lt.l_hat,
                0.45 * len,
                "Θ",
                Ink::c(Ink::L),
            );
        }
        let tip = |dir: DVec3| proj.project(run.point + len * dir).map(to_px);
        arrows(
            p,
            &mut labels,
            p_at,
            merge_equal(sc.vectors(false)),
            &tip,
            !visible,
            None,
        );
        // v̂ points at the eye: seen end-on, a ring around P.
        let stage = sc.state(line::VIEWER, None);
        let (alpha, width) = match stage {
            Stage::Later => (0.3, 1.2),
            Stage::Done => (0.95, 2.0),
            Stage::Now => (1.0, 3.0),
        };
        p.circle(p_at, 8.0, with_alpha(Ink::c(Ink::V), alpha), width);
        labels.put(
            p,
            [p_at[0] - 20.0 * pp, p_at[1] + 16.0 * pp],
            "v̂",
            11.0,
            if stage == Stage::Later {
                Ink::c(MUTED)
            } else {
                white
            },
        );
    }

    // P itself.
    if visible {
        p.disc(p_at, 4.0, white);
        p.circle(p_at, 4.0, rgb8(20, 20, 26), 1.2);
    } else {
        p.circle(p_at, 5.0, white, 1.5);
    }
    let name = if visible {
        "P".to_string()
    } else {
        lang.pick("P (far side, n̂·v̂ < 0)", "P (Rückseite, n̂·v̂ < 0)")
            .to_string()
    };
    p.label(
        [p_at[0] + 9.0 * pp, p_at[1] - 10.0 * pp],
        &name,
        12.0,
        white,
        label_bg(),
        Align::Left,
    );

    // The title and the value at P's pixel.
    let title = if size > 150.0 * pp {
        shading_name(tile.shading, lang)
    } else {
        match tile.shading {
            Shading::Flat => "Flat",
            Shading::Gouraud => "Gouraud",
            _ => "Phong",
        }
    };
    p.label(
        [6.0 * pp, 11.0 * pp],
        title,
        if main { 12.5 } else { 11.0 },
        white,
        label_bg(),
        Align::Left,
    );
    if visible && let Some(px) = pixel_at(tile, run.point) {
        // The triple with fewer decimals on a small view, or nothing when even that is too wide.
        let fits = |s: &String| p.text_width(s, 11.0) <= size - 12.0 * pp;
        if let Some(s) = [3, 2]
            .into_iter()
            .map(|d| format!("P: {}", pixel_text(px, sc.input, d)))
            .find(fits)
        {
            p.label(
                [6.0 * pp, size - 10.0 * pp],
                &s,
                11.0,
                white,
                label_bg(),
                Align::Left,
            );
        }
    }
    if main {
        p.text(
            [size - 6.0 * pp, 11.0 * pp],
            lang.pick("click: new P", "Klick: neues P"),
            10.5,
            Ink::c(MUTED),
            Align::Right,
        );
    }
}

/// A pixel as the sheet shows intensities: one number for grey, else a triple.
fn pixel_text(px: [u8; 4], input: &PhongInput, decimals: usize) -> String {
    let v = |c: u8| format_decimal(f64::from(c) / 255.0, decimals);
    if all_grey(input) {
        v(px[0])
    } else {
        format!("({}, {}, {})", v(px[0]), v(px[1]), v(px[2]))
    }
}

/// The vectors at P seen from the side: orthographic, from a little above the tangent plane,
/// turned so that l̂ points right and v̂ left. The textbook figure with true angles, which the
/// view from V cannot show.
fn draw_side(p: &mut Painter, spot: &TileSpot, sc: &SceneOverlay<'_>) {
    let bg = TILE_BG.map(|c| (c * 255.0).round() as u8);
    let Some(mut q) = Painter::new(spot.size, spot.size, p.ppp, rgb8(bg[0], bg[1], bg[2])) else {
        return;
    };
    side(&mut q, sc);
    put(p, &q, spot);
}

fn side(p: &mut Painter, sc: &SceneOverlay<'_>) {
    let run = sc.run;
    let lang = sc.lang;
    let size = p.width();
    let pp = p.ppp;
    let n = run.n_hat;
    // The parts of l̂ and v̂ along the tangent plane, weighted by their length: the longer one
    // decides more of the direction, so neither points at the camera.
    let tangential = |u: DVec3| u - u.dot(n) * n;
    let any_perp = || {
        let a = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
        phong::normalise(tangential(a)).map_or(DVec3::X, |(_, t)| t)
    };
    let tl = run
        .lights
        .first()
        .map_or(DVec3::ZERO, |l| tangential(l.l_hat));
    let tv = tangential(run.v_hat);
    let right = phong::normalise(tl - tv)
        .or_else(|| phong::normalise(tl))
        .map_or_else(any_perp, |(_, r)| r);
    let fwd = n.cross(right);
    let tilt = 20f64.to_radians();
    let up = tilt.sin() * fwd + tilt.cos() * n;
    let unit = f64::from(size) * 0.33;
    let origin = [size * 0.5, size * 0.64];
    let to_px = |u: DVec3| {
        [
            origin[0] + (unit * u.dot(right)) as f32,
            origin[1] - (unit * u.dot(up)) as f32,
        ]
    };
    let pt = |q: DVec3| Some(to_px(q - run.point));

    // The tangent plane at P, seen slightly from above.
    let plane: Vec<[f32; 2]> = (0..48)
        .map(|i| {
            let a = f64::from(i) / 48.0 * std::f64::consts::TAU;
            to_px(1.3 * (a.cos() * right + a.sin() * fwd))
        })
        .collect();
    p.fill_polygon(&plane, Color::from_rgba8(150, 160, 185, 46));
    p.polyline(
        &plane,
        true,
        Color::from_rgba8(150, 160, 185, 150),
        1.0,
        None,
    );
    let at = to_px(-1.3 * fwd);
    p.text(
        [at[0], at[1] + 9.0 * pp],
        lang.pick("tangent plane at P", "Tangentialebene in P"),
        10.0,
        Ink::c(MUTED),
        Align::Center,
    );

    let mut labels = Labels(vec![origin]);
    // The angles of the current step, and the mirror at the reflection step.
    if let Some((j, theta, alpha)) = sc.angles()
        && let Some(lt) = run.lights.get(j)
    {
        if theta {
            arc(
                p,
                &mut labels,
                &pt,
                run.point,
                n,
                lt.l_hat,
                0.42,
                "Θ",
                Ink::c(Ink::L),
            );
        }
        if alpha {
            match (sc.input.model, lt.h) {
                (Model::BlinnPhong, Some(h)) => {
                    arc(
                        p,
                        &mut labels,
                        &pt,
                        run.point,
                        n,
                        h,
                        0.42,
                        "α",
                        Ink::c(Ink::H),
                    );
                }
                _ => arc(
                    p,
                    &mut labels,
                    &pt,
                    run.point,
                    lt.l_hat,
                    run.r_v,
                    0.55,
                    "α",
                    Ink::c(Ink::R),
                ),
            }
        }
    }
    if sc.state(line::REFLECT, None) == Stage::Now {
        arc(
            p,
            &mut labels,
            &pt,
            run.point,
            n,
            run.v_hat,
            0.38,
            "",
            Ink::c(Ink::V),
        );
        arc(
            p,
            &mut labels,
            &pt,
            run.point,
            n,
            run.r_v,
            0.38,
            "",
            Ink::c(Ink::R),
        );
    }
    let tip = |dir: DVec3| Some(to_px(dir));
    arrows(
        p,
        &mut labels,
        origin,
        merge_equal(sc.vectors(true)),
        &tip,
        false,
        Some(n),
    );
    p.disc(origin, 4.0, Ink::c(WHITE));
    p.circle(origin, 4.0, rgb8(20, 20, 26), 1.2);
    p.label(
        [origin[0] + 8.0 * pp, origin[1] + 12.0 * pp],
        "P",
        12.0,
        Ink::c(WHITE),
        label_bg(),
        Align::Left,
    );
    p.label(
        [6.0 * pp, 11.0 * pp],
        lang.pick(
            "Vectors at P, from the side",
            "Vektoren in P, von der Seite",
        ),
        if size > 150.0 * pp { 12.5 } else { 11.0 },
        Ink::c(WHITE),
        label_bg(),
        Align::Left,
    );
}

/// True when every coefficient and intensity is one grey value (the sheet shows numbers, not
/// triples).
fn all_grey(input: &PhongInput) -> bool {
    let m = &input.material;
    [m.ambient, m.diffuse, m.specular]
        .into_iter()
        .chain(
            input
                .lights
                .iter()
                .flat_map(|l| [l.ambient, l.diffuse, l.specular]),
        )
        .all(Term::is_grey)
}

/// The caption: the hand computation's result, the pixels at P and what the picture is.
fn draw_caption(p: &mut Painter, layout: &ViewsLayout, sc: &SceneOverlay<'_>, pal: &Palette) {
    let d = sc.decimals;
    let v = |x: f64| format_decimal(x, d).replace('-', "−");
    let c = sc.run.clamped;
    let value = if all_grey(sc.input) {
        v(c.x)
    } else {
        format!("({}, {}, {})", v(c.x), v(c.y), v(c.z))
    };
    let lang = sc.lang;
    let s = sc.sphere;
    let centre = s.centre.to_array().map(v);
    let hand = format!(
        "{} I' = {value}",
        lang.pick("hand computation:", "Handrechnung:")
    );
    let sphere = format!(
        "{} C = ({}, {}, {}), r = {}",
        lang.pick("sphere", "Kugel"),
        centre[0],
        centre[1],
        centre[2],
        v(s.radius)
    );
    let camera = lang.pick("camera at V", "Kamera in V");
    let hint = lang.pick(
        "Gouraud: light at the corners only",
        "Gouraud: Licht nur an den Ecken",
    );
    // Why a view's "P:" differs a little from the hand computation.
    let pixel = lang.pick(
        "P: the pixel there, 8 bit, normal from the mesh",
        "P: das Pixel dort, 8 Bit, Normale vom Netz",
    );
    let [x, y, w, h] = layout.caption;
    let pp = p.ppp;
    if layout.narrow {
        // Long values (RGB) on a line of their own.
        let head = lang.pick("hand computation:", "Handrechnung:");
        let split = p.text_width(&hand, 12.0) > w - 6.0 * pp;
        let value_line = format!("I' = {value}");
        let mut lines = vec![(hand.as_str(), 12.0, pal.text)];
        if split {
            lines = vec![
                (head, 12.0, pal.text),
                (value_line.as_str(), 12.0, pal.text),
            ];
        }
        lines.extend([
            (sphere.as_str(), 10.5, pal.muted),
            (camera, 10.5, pal.muted),
            (hint, 10.5, pal.muted),
            (pixel, 10.5, pal.muted),
        ]);
        let step = 16.0 * pp;
        let top = y + (h - step * lines.len() as f32) / 2.0 + step / 2.0;
        for (i, (s, size, color)) in lines.iter().enumerate() {
            p.text(
                [x + 4.0 * pp, top + i as f32 * step],
                s,
                *size,
                *color,
                Align::Left,
            );
        }
    } else {
        let cx = x + w / 2.0;
        p.text([cx, y + h * 0.25], &hand, 12.5, pal.text, Align::Center);
        p.text(
            [cx, y + h * 0.6],
            &format!("{sphere}  ·  {camera}  ·  {hint}"),
            10.5,
            pal.muted,
            Align::Center,
        );
        p.text([cx, y + h * 0.85], pixel, 10.5, pal.muted, Align::Center);
    }
}

/// Copies a framebuffer into the pixmap at `(x0, y0)` (opaque, so premultiplied as it is).
fn blit(p: &mut Painter, fb: &Framebuffer, x0: u32, y0: u32) {
    let pw = p.pixmap.width();
    let ph = p.pixmap.height();
    let (w, h) = (fb.width(), fb.height());
    let data = p.pixmap.data_mut();
    for y in 0..h {
        let ty = y0 + y;
        if ty >= ph {
            break;
        }
        let cols = w.min(pw.saturating_sub(x0));
        let src = (y * w * 4) as usize;
        let dst = ((ty * pw + x0) * 4) as usize;
        let n = (cols * 4) as usize;
        if let (Some(s), Some(d)) = (fb.colour.get(src..src + n), data.get_mut(dst..dst + n)) {
            d.copy_from_slice(s);
        }
    }
}

fn lerp2(a: [f32; 2], b: [f32; 2], t: f32) -> [f32; 2] {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
}

fn subscript(n: usize) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '0' => '₀',
            '1' => '₁',
            '2' => '₂',
            '3' => '₃',
            '4' => '₄',
            '5' => '₅',
            '6' => '₆',
            '7' => '₇',
            '8' => '₈',
            _ => '₉',
        })
        .collect()
}

/// A small sun: a disc with rays.
fn sun(p: &mut Painter, at: [f32; 2], color: Color) {
    p.disc(at, 5.0, color);
    let pp = p.ppp;
    for k in 0..8 {
        let a = k as f32 * std::f32::consts::FRAC_PI_4;
        let (s, c) = a.sin_cos();
        p.line(
            [at[0] + c * 7.5 * pp, at[1] + s * 7.5 * pp],
            [at[0] + c * 11.0 * pp, at[1] + s * 11.0 * pp],
            color,
            1.5,
            None,
        );
    }
}

/// The arc of the angle between the unit vectors `a` and `b` at `p` (radius `rho`, world
/// units), labelled `name = …°` unless `name` is empty.
#[allow(clippy::too_many_arguments)]
fn arc(
    painter: &mut Painter,
    labels: &mut Labels,
    project: &dyn Fn(DVec3) -> Option<[f32; 2]>,
    p: DVec3,
    a: DVec3,
    b: DVec3,
    rho: f64,
    name: &str,
    color: Color,
) {
    let w = a.dot(b).clamp(-1.0, 1.0).acos();
    if w < 1e-3 {
        return;
    }
    let sin = w.sin();
    let at = |t: f64| {
        let d = if sin < 1e-6 {
            a
        } else {
            (((1.0 - t) * w).sin() * a + (t * w).sin() * b) / sin
        };
        project(p + rho * d)
    };
    let pts: Vec<[f32; 2]> = (0..=24).filter_map(|i| at(f64::from(i) / 24.0)).collect();
    painter.polyline(&pts, false, color, 2.0, None);
    if name.is_empty() {
        return;
    }
    if let (Some(mid), Some(c)) = (at(0.5), project(p)) {
        let d = [mid[0] - c[0], mid[1] - c[1]];
        let l = (d[0] * d[0] + d[1] * d[1]).sqrt().max(1.0);
        let pos = [
            mid[0] + d[0] / l * 18.0 * painter.ppp,
            mid[1] + d[1] / l * 18.0 * painter.ppp,
        ];
        let s = format!("{name} = {}°", format_decimal(w.to_degrees(), 1));
        labels.put(painter, pos, &s, 12.0, Ink::c(WHITE));
    }
}

impl SteppedPanel for PhongPanel {
    type Algo = PhongAlgo;

    fn shell(&self) -> &Shell<PhongAlgo> {
        &self.shell
    }

    fn shell_mut(&mut self) -> &mut Shell<PhongAlgo> {
        &mut self.shell
    }
    const ID: PanelId = PanelId::Phong;
    const SALT: &'static str = "phong";

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        match serde_json::from_value(input.clone()) {
            Ok(i) => {
                self.input = i;
                true
            }
            Err(_) => false,
        }
    }

    fn task_rules(&self) -> Vec<super::practice::Rule> {
        if self.input.drop_specular_when_unlit {
            return Vec::new();
        }
        vec![super::practice::Rule {
            args: vec!["--keep-unlit-specular".into()],
            en: "the specular term is kept where n̂·l̂ ≤ 0, as the course's formula does",
            de: "der spiegelnde Term bleibt auch bei n̂·l̂ ≤ 0, wie in der Formel des Kurses",
        }]
    }

    fn input(&self, _lang: Lang) -> Result<<PhongAlgo as Algorithm>::Input, String> {
        Ok(self.input.clone())
    }

    fn after_run(&mut self, recomputed: bool) {
        self.refit_sphere(recomputed);
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        self.env = Some(env);
        PhongPanel::controls_ui(self, ui, env.lang);
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, env: Env) {
        PhongPanel::canvas_ui(self, ui, step, env.lang);
    }
}

impl PhongPanel {
    /// Bounds a saved state to what the controls produce (one to four lights, a tab that
    /// exists); returns the fields changed. The numbers themselves the core checks.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        use super::bounds;
        let mut changed = self.shell.player.sanitize();
        bounds::len(
            &mut self.input.lights,
            SHEET_LIGHTS,
            "input.lights",
            &mut changed,
        );
        bounds::at_least(
            &mut self.input.lights,
            1,
            || PhongInput::default().lights,
            "input.lights",
            &mut changed,
        );
        bounds::int(
            &mut self.light_tab,
            0,
            self.input.lights.len().saturating_sub(1),
            "light_tab",
            &mut changed,
        );
        changed.dedup();
        changed
    }
}
