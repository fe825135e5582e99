//! Panel 4.1: the 3D pipeline, live. The core's software renderer draws the scene; the student
//! orbits and zooms the camera, switches the projection, the shading, back-face culling, the
//! z-buffer view and a wireframe; a second view shows the camera and its view volume from
//! above or from the side; the matrices `T_V`, `T_P` or `T_O` and the viewport map are shown
//! with their numbers; a click on the image follows the nearest vertex of the clicked face and
//! the clicked pixel through the pipeline (vertex and pixel traces). Triangles cut by the near
//! plane are highlighted with the vertices clipping made.

use super::{Env, Panel, PanelId};
use crate::canvas::{Align, CanvasTexture, Painter, Palette, View, hash_of, with_alpha};
use crate::widgets::player::Player;
use crate::widgets::trace_view;
use cg_core::i18n::text;
use cg_core::render::overlay::{self, NearCut};
use cg_core::render::pipeline::NO_FACE;
use cg_core::render::trace::{PixelTrace, VertexInput, VertexTrace, trace_pixel, trace_vertex};
use cg_core::render::transform::{self, rows};
use cg_core::render::{
    Camera, Frame, Framebuffer, Light, LightKind, Mesh, Projection, RenderSettings, Renderer,
    Scene, Shading, scene,
};
use cg_core::trace::format_decimal;
use cg_core::{Lang, Trace};
use glam::{DMat4, DVec3, Vec3};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Perspective or orthographic.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum ProjectionKind {
    /// `T_P` with a vertical field of view.
    #[default]
    Perspective,
    /// `T_O` with a view volume of a given height.
    Orthographic,
}

/// The second view of the world.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum SideView {
    /// Looking down the y axis: x to the right, z down the screen.
    #[default]
    Top,
    /// Looking along −x: z to the right, y up.
    Side,
}

/// Which trace the bottom area shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum TraceKind {
    /// The picked vertex, MC → RC.
    #[default]
    Vertex,
    /// The clicked pixel: coverage, depth tests, shading.
    Pixel,
}

/// An orbit camera around a target: yaw about the y axis, pitch above the x–z plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Orbit {
    /// Angle about the y axis in radians (0: the eye on the +z axis).
    pub yaw: f64,
    /// Angle above the x–z plane in radians, within ±1.5.
    pub pitch: f64,
    /// Distance of the eye from the target.
    pub distance: f64,
    /// The point looked at.
    pub target: [f64; 3],
}

impl Default for Orbit {
    fn default() -> Self {
        Self {
            yaw: 0.6,
            pitch: 0.35,
            distance: 3.3,
            target: [0.0; 3],
        }
    }
}

impl Orbit {
    /// The eye `V = target + d·(cos p · sin y, sin p, cos p · cos y)`.
    pub fn eye(&self) -> DVec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        DVec3::from_array(self.target) + self.distance * DVec3::new(cp * sy, sp, cp * cy)
    }
}

/// What the student chose, persisted.
#[allow(clippy::struct_excessive_bools)] // independent view switches, as in the renderer
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PipelineInput {
    /// A built-in scene (see `scene::PRESET_NAMES`).
    pub scene: String,
    /// Grid cells per patch side of the teapot.
    pub teapot_subdivisions: u32,
    /// Perspective or orthographic.
    pub projection: ProjectionKind,
    /// Vertical field of view in degrees (perspective).
    pub fovy_deg: f64,
    /// Height of the view volume (orthographic).
    pub ortho_height: f64,
    /// Distance of the near plane.
    pub near: f64,
    /// Distance of the far plane.
    pub far: f64,
    /// Where the lighting happens.
    pub shading: Shading,
    /// Back-face culling.
    pub cull: bool,
    /// Show the z-buffer as grey instead of the colours.
    pub depth_view: bool,
    /// Draw the edges of the visible faces.
    pub wireframe: bool,
    /// Highlight the triangles cut by the near plane.
    pub near_cuts: bool,
    /// The point light moves with the camera (above and to the right of the eye) instead of
    /// staying at the scene's place in the world.
    pub headlight: bool,
    /// The camera.
    pub orbit: Orbit,
    /// The second view.
    pub side_view: SideView,
    /// The trace shown below.
    pub trace_kind: TraceKind,
}

impl Default for PipelineInput {
    fn default() -> Self {
        Self {
            scene: "teapot".into(),
            teapot_subdivisions: scene_teapot_default(),
            projection: ProjectionKind::Perspective,
            fovy_deg: 45.0,
            ortho_height: 3.0,
            near: 0.5,
            far: 20.0,
            shading: Shading::Phong,
            cull: true,
            depth_view: false,
            wireframe: false,
            near_cuts: true,
            headlight: false,
            orbit: Orbit::default(),
            side_view: SideView::Top,
            trace_kind: TraceKind::Vertex,
        }
    }
}

fn scene_teapot_default() -> u32 {
    cg_core::render::teapot::PRESET_SUBDIVISIONS
}

impl PipelineInput {
    /// The camera of the orbit and the projection inputs.
    pub fn camera(&self) -> Camera {
        Camera {
            eye: self.orbit.eye(),
            target: DVec3::from_array(self.orbit.target),
            up: DVec3::Y,
            projection: match self.projection {
                ProjectionKind::Perspective => Projection::Perspective {
                    fovy: self.fovy_deg.to_radians(),
                },
                ProjectionKind::Orthographic => Projection::Orthographic {
                    height: self.ortho_height,
                },
            },
            near: self.near,
            far: self.far,
        }
    }

    /// Where the headlight is, when it is on: a quarter of the distance above and to the right
    /// of the eye, so that highlights and shadows still show the shape.
    pub fn headlight_position(&self) -> Option<DVec3> {
        if !self.headlight {
            return None;
        }
        let eye = self.orbit.eye();
        let forward = (DVec3::from_array(self.orbit.target) - eye).normalize_or_zero();
        let right = forward.cross(DVec3::Y).normalize_or_zero();
        let up = right.cross(forward);
        Some(eye + 0.25 * self.orbit.distance * (right + up))
    }

    /// The pipeline's switches (the background follows the theme).
    pub fn settings(&self, dark: bool) -> RenderSettings {
        RenderSettings {
            shading: self.shading,
            cull_back_faces: self.cull,
            record_clipping: true,
            background: if dark {
                Vec3::new(0.12, 0.13, 0.16)
            } else {
                Vec3::new(0.86, 0.87, 0.90)
            },
            ..RenderSettings::default()
        }
    }
}

/// Where the student clicked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pick {
    /// The pixel (column, row from the top).
    pub pixel: [u32; 2],
    /// The nearest vertex of the clicked face: draw item and vertex index in its mesh.
    pub vertex: Option<(usize, u32)>,
}

/// The matrices of the current camera and viewport, as shown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Matrices {
    /// `T_V`, `view_from_world`.
    pub view_from_world: DMat4,
    /// `T_P` or `T_O`, `clip_from_view`.
    pub clip_from_view: DMat4,
    /// Window to viewport, `raster_from_ndc`.
    pub raster_from_ndc: DMat4,
    /// The viewport in pixels.
    pub viewport: [u32; 2],
}

/// The pipeline panel.
#[derive(Default, Serialize, Deserialize)]
#[serde(default)]
pub struct PipelinePanel {
    /// The inputs.
    pub input: PipelineInput,
    /// The step of the shown trace.
    pub player: Player,
    #[serde(skip)]
    scene: Option<(String, u32, Arc<Scene>)>,
    /// The lights of the scene as built, for switching the headlight off again.
    #[serde(skip)]
    base_lights: Vec<Light>,
    #[serde(skip)]
    renderer: Renderer,
    #[serde(skip)]
    fb: Option<Framebuffer>,
    #[serde(skip)]
    frame: Option<Frame>,
    /// How long the last core render and the last overlay composition took, for the view's
    /// hover text.
    #[serde(skip)]
    timing: Timing,
    #[serde(skip)]
    error: Option<String>,
    #[serde(skip)]
    render_key: Option<u64>,
    #[serde(skip)]
    image_key: Option<u64>,
    #[serde(skip)]
    texture: Option<egui::TextureHandle>,
    #[serde(skip)]
    image: Option<tiny_skia::Pixmap>,
    #[serde(skip)]
    png: std::cell::OnceCell<Option<Vec<u8>>>,
    #[serde(skip)]
    pick: Option<Pick>,
    #[serde(skip)]
    pick_key: Option<u64>,
    #[serde(skip)]
    vertex_trace: Option<Result<VertexTrace, String>>,
    #[serde(skip)]
    pixel_trace: Option<Result<PixelTrace, String>>,
    #[serde(skip)]
    side_canvas: CanvasTexture,
    #[serde(skip)]
    last_view: Option<(egui::Rect, f32)>,
    #[serde(skip)]
    dragging: bool,
    /// Practising: a vertex task (`T_V`, `T_P` and the viewport by hand) and the student's cells.
    pub practice: super::practice::Practice,
    /// The task's trace as far as the student may see it (all of it once the solution is
    /// shown), refreshed every frame while a task is set.
    #[serde(skip)]
    task_trace: Option<Arc<Trace>>,
    /// The task's point in world coordinates.
    #[serde(skip)]
    task_point: Option<DVec3>,
}

fn fmt(x: f64, decimals: usize) -> String {
    format_decimal(x, decimals)
}

/// A count with thin spaces between thousands, as the course writes them.
fn count(n: u64) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push('\u{202f}');
        }
        out.push(c);
    }
    out
}

/// Wall-clock times of the view's last frame: the core render (with the image size) and the
/// overlay drawn on it; and, while the view changes from frame to frame (orbiting, zooming),
/// how many frames per second it gets.
#[derive(Debug, Clone, Default)]
struct Timing {
    render: Option<(std::time::Duration, [u32; 2])>,
    compose: Option<std::time::Duration>,
    /// When the renders of the current run of consecutive frames ended (at most one second).
    run: std::collections::VecDeque<crate::platform::Instant>,
    /// Frames per second of the last run of at least [`Timing::MIN_RUN`] frames.
    rate: Option<f64>,
}

impl Timing {
    /// Renders further apart than this end a run.
    const GAP: std::time::Duration = std::time::Duration::from_millis(250);
    /// Frames a run needs before its rate is told.
    const MIN_RUN: usize = 10;

    /// Notes a render that ended at `now`.
    fn note_render(&mut self, now: crate::platform::Instant) {
        if self
            .run
            .back()
            .is_some_and(|&last| now.saturating_duration_since(last) > Self::GAP)
        {
            self.run.clear();
        }
        self.run.push_back(now);
        while self
            .run
            .front()
            .is_some_and(|&first| now.saturating_duration_since(first).as_secs_f64() > 1.0)
        {
            self.run.pop_front();
        }
        if let (Some(&first), true) = (self.run.front(), self.run.len() >= Self::MIN_RUN) {
            let span = now.saturating_duration_since(first).as_secs_f64();
            if span > 0.0 {
                self.rate = Some((self.run.len() - 1) as f64 / span);
            }
        }
    }

    /// The hover text, e.g. "core render 6.1 ms for 1015 × 540 px on 2 threads, overlay 1.2 ms".
    fn text(&self, threads: usize, lang: Lang) -> Option<String> {
        let (render, [w, h]) = self.render?;
        let ms = |d: std::time::Duration| format_decimal(d.as_secs_f64() * 1000.0, 1);
        let mut s = format!(
            "{} {} ms {} {w} × {h} px {} {threads} {}",
            lang.pick("core render", "Rendern im Kern"),
            ms(render),
            lang.pick("for", "für"),
            lang.pick("on", "mit"),
            lang.pick(
                if threads == 1 { "thread" } else { "threads" },
                if threads == 1 { "Thread" } else { "Threads" }
            ),
        );
        if let Some(c) = self.compose {
            s = format!("{s}, {} {} ms", lang.pick("overlay", "Overlay"), ms(c));
        }
        if let Some(rate) = self.rate {
            s = format!(
                "{s}; {} {} {}",
                lang.pick("last in motion:", "zuletzt in Bewegung:"),
                format_decimal(rate, 0),
                lang.pick("frames/s", "Bilder/s")
            );
        }
        Some(s)
    }
}

impl PipelinePanel {
    /// The framebuffer last rendered.
    pub fn framebuffer(&self) -> Option<&Framebuffer> {
        self.fb.as_ref()
    }

    /// The report of the last frame.
    pub fn frame(&self) -> Option<&Frame> {
        self.frame.as_ref()
    }

    /// Why the last frame could not be rendered.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// The current pick.
    pub fn pick(&self) -> Option<Pick> {
        self.pick
    }

    /// The trace of the picked vertex.
    pub fn vertex_trace(&self) -> Option<&VertexTrace> {
        self.vertex_trace.as_ref().and_then(|r| r.as_ref().ok())
    }

    /// The trace of the clicked pixel.
    pub fn pixel_trace(&self) -> Option<&PixelTrace> {
        self.pixel_trace.as_ref().and_then(|r| r.as_ref().ok())
    }

    /// The scene drawn.
    pub fn scene(&self) -> Option<&Scene> {
        self.scene.as_ref().map(|s| &*s.2)
    }

    /// The matrices for the current camera and the last viewport.
    pub fn matrices(&self) -> Option<Matrices> {
        let fb = self.fb.as_ref()?;
        let (w, h) = (fb.width(), fb.height());
        let cam = self.input.camera();
        Some(Matrices {
            view_from_world: cam.view_from_world().ok()?,
            clip_from_view: cam.clip_from_view(f64::from(w) / f64::from(h)).ok()?,
            raster_from_ndc: transform::raster_from_ndc(w, h),
            viewport: [w, h],
        })
    }

    /// The screen position (points) of the centre of pixel `(x, y)` of the image.
    pub fn screen_of_pixel(&self, x: f64, y: f64) -> Option<egui::Pos2> {
        let (rect, ppp) = self.last_view?;
        Some(egui::pos2(
            rect.min.x + (x as f32 + 0.5) / ppp,
            rect.min.y + (y as f32 + 0.5) / ppp,
        ))
    }

    fn shown_trace(&self) -> Option<&Trace> {
        if let Some(t) = &self.task_trace {
            return Some(t);
        }
        match self.input.trace_kind {
            TraceKind::Vertex => self.vertex_trace().map(|t| &t.trace),
            TraceKind::Pixel => self.pixel_trace().map(|t| &t.trace),
        }
    }

    /// The scene of the inputs, built once per choice.
    fn ensure_scene(&mut self) -> Result<Arc<Scene>, String> {
        let name = self.input.scene.clone();
        let subdiv = self.input.teapot_subdivisions;
        if let Some((n, s, sc)) = &self.scene
            && *n == name
            && (*s == subdiv || name != "teapot")
        {
            return Ok(sc.clone());
        }
        let built = if name == "teapot" {
            let mesh = Mesh::teapot(subdiv).map_err(|e| e.to_string())?;
            let fit = mesh.fit_to_extent_2();
            Scene::single(mesh, fit, scene::default_light())
        } else {
            scene::preset_scene(&name).map_err(|e| e.to_string())?
        };
        self.base_lights.clone_from(&built.lights);
        let sc = Arc::new(built);
        self.scene = Some((name, subdiv, sc.clone()));
        self.pick = None;
        self.vertex_trace = None;
        self.pixel_trace = None;
        Ok(sc)
    }

    /// Puts the lights where the switches say (the headlight follows the camera) and returns
    /// the scene to render. The scene is changed in place: nothing else holds it between
    /// frames, so its meshes are not copied.
    fn place_lights(&mut self) -> Option<Arc<Scene>> {
        let want = match self.input.headlight_position() {
            Some(at) => vec![Light::white_point(at.as_vec3())],
            None => self.base_lights.clone(),
        };
        let (_, _, sc) = self.scene.as_mut()?;
        if sc.lights != want {
            Arc::make_mut(sc).lights = want;
        }
        Some(sc.clone())
    }

    /// Renders when the scene, camera, settings or size changed.
    fn update(&mut self, size: [u32; 2], dark: bool) {
        let cam = self.input.camera();
        let settings = self.input.settings(dark);
        let key = hash_of(
            &(
                &self.input.scene,
                self.input.teapot_subdivisions,
                cam,
                settings,
                size,
                self.input.headlight,
            ),
            41,
        );
        if self.render_key == Some(key) {
            return;
        }
        self.render_key = Some(key);
        if let Err(e) = self.ensure_scene() {
            self.error = Some(e);
            return;
        }
        let Some(scene) = self.place_lights() else {
            return;
        };
        let fresh = self
            .fb
            .as_ref()
            .is_none_or(|fb| [fb.width(), fb.height()] != size);
        if fresh {
            // A picked pixel keeps its place in the image when the view is resized.
            if let (Some(pick), Some(old)) = (self.pick.as_mut(), self.fb.as_ref()) {
                for k in 0..2 {
                    let (from, to) = ([old.width(), old.height()][k], size[k]);
                    pick.pixel[k] = ((u64::from(pick.pixel[k]) * u64::from(to)
                        / u64::from(from.max(1))) as u32)
                        .min(to - 1);
                }
            }
            match Framebuffer::new(size[0], size[1]) {
                Ok(fb) => self.fb = Some(fb),
                Err(e) => {
                    self.error = Some(e.to_string());
                    return;
                }
            }
        }
        let Some(fb) = self.fb.as_mut() else {
            return;
        };
        let start = crate::platform::Instant::now();
        let result = self.renderer.render(&scene, &cam, &settings, fb);
        self.timing.render = Some((start.elapsed(), size));
        self.timing.note_render(crate::platform::Instant::now());
        match result {
            Ok(frame) => {
                self.frame = Some(frame);
                self.error = None;
            }
            Err(e) => {
                self.frame = None;
                self.error = Some(e.to_string());
            }
        }
    }

    /// Recomputes the traces of the pick for the current camera (the pixel trace only when
    /// the camera is not being dragged: it re-runs the whole frame for one pixel).
    fn update_traces(&mut self, dark: bool) {
        let (Some(pick), Some(fb), Some(scene)) = (
            self.pick,
            self.fb.as_ref(),
            self.scene.as_ref().map(|s| s.2.clone()),
        ) else {
            return;
        };
        let scene = &*scene;
        let key = hash_of(&(pick.pixel, pick.vertex), self.render_key.unwrap_or(0));
        if self.pick_key == Some(key) || self.dragging {
            return;
        }
        let (w, h) = (fb.width(), fb.height());
        let cam = self.input.camera();
        let settings = self.input.settings(dark);
        self.vertex_trace = pick.vertex.and_then(|(item, v)| {
            let it = scene.items.get(item)?;
            let p = scene.meshes.get(it.mesh)?.positions.get(v as usize)?;
            Some(
                trace_vertex(&VertexInput {
                    point: p.as_dvec3(),
                    world_from_model: it.world_from_model,
                    camera: cam,
                    viewport: [w, h],
                })
                .map_err(|e| e.to_string()),
            )
        });
        self.pixel_trace = Some(
            trace_pixel(scene, &cam, &settings, w, h, pick.pixel[0], pick.pixel[1])
                .map_err(|e| e.to_string()),
        );
        self.pick_key = Some(key);
        self.image_key = None;
    }

    /// A click on pixel `(x, y)`: the pixel, and the nearest vertex of the face seen there.
    fn pick_at(&mut self, x: u32, y: u32) {
        let (Some(fb), Some(frame), Some(scene)) = (
            self.fb.as_ref(),
            self.frame.as_ref(),
            self.scene.as_ref().map(|s| s.2.clone()),
        ) else {
            return;
        };
        let scene = &*scene;
        let (w, h) = (fb.width(), fb.height());
        if x >= w || y >= h {
            return;
        }
        let face = fb.face[y as usize * w as usize + x as usize];
        let vertex = frame.face_origin(face).and_then(|(item, tri)| {
            overlay::nearest_vertex(
                scene,
                &self.input.camera(),
                w,
                h,
                item,
                tri,
                [f64::from(x) + 0.5, f64::from(y) + 0.5],
            )
            .ok()
            .flatten()
            .map(|v| (item, v))
        });
        self.pick = Some(Pick {
            pixel: [x, y],
            vertex,
        });
        self.pick_key = None;
        self.player.step = 0;
        self.player.playing = false;
        if face == NO_FACE {
            self.input.trace_kind = TraceKind::Pixel;
        }
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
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
            ui.checkbox(
                &mut self.input.cull,
                lang.pick("back-face culling", "Back-Face-Culling"),
            );
            ui.checkbox(
                &mut self.input.depth_view,
                lang.pick("z-buffer as grey", "z-Buffer als Grauwert"),
            );
            ui.checkbox(
                &mut self.input.wireframe,
                lang.pick("wireframe", "Drahtgitter"),
            );
            ui.checkbox(
                &mut self.input.near_cuts,
                lang.pick("near-plane cuts", "Schnitte an der Near-Ebene"),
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

    fn scene_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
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
            let l = ui.label(lang.pick("grid", "Raster"));
            ui.add(
                egui::DragValue::new(&mut self.input.teapot_subdivisions)
                    .range(1..=32)
                    .speed(0.1),
            )
            .labelled_by(l.id)
            .on_hover_text(lang.pick(
                "patch grid: n × n cells per Bézier patch, 32·2n² − 8n triangles",
                "Patch-Raster: n × n Zellen je Bézier-Fläche, 32·2n² − 8n Dreiecke",
            ));
        }
    }

    fn projection_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.label(egui::RichText::new(lang.pick("Projection", "Projektion")).strong());
        ui.radio_value(
            &mut self.input.projection,
            ProjectionKind::Perspective,
            lang.pick("Perspective", "Perspektivisch"),
        );
        ui.radio_value(
            &mut self.input.projection,
            ProjectionKind::Orthographic,
            lang.pick("Orthographic", "Orthographisch"),
        );
        match self.input.projection {
            ProjectionKind::Perspective => {
                let l = ui.label("fovy");
                ui.add(
                    egui::DragValue::new(&mut self.input.fovy_deg)
                        .range(1.0..=170.0)
                        .speed(0.5)
                        .suffix("°")
                        .max_decimals(1),
                )
                .labelled_by(l.id);
            }
            ProjectionKind::Orthographic => {
                let l = ui.label(lang.pick("height", "Höhe"));
                ui.add(
                    egui::DragValue::new(&mut self.input.ortho_height)
                        .range(0.01..=100.0)
                        .speed(0.02)
                        .max_decimals(3),
                )
                .labelled_by(l.id);
            }
        }
        let l = ui.label("n");
        ui.add(
            egui::DragValue::new(&mut self.input.near)
                .range(0.001..=1000.0)
                .speed(0.01)
                .max_decimals(3),
        )
        .labelled_by(l.id)
        .on_hover_text(lang.pick("distance of the near plane", "Abstand der Near-Ebene"));
        let l = ui.label("f");
        ui.add(
            egui::DragValue::new(&mut self.input.far)
                .range(0.001..=1000.0)
                .speed(0.05)
                .max_decimals(3),
        )
        .labelled_by(l.id)
        .on_hover_text(lang.pick("distance of the far plane", "Abstand der Far-Ebene"));
    }

    fn view_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let ppp = ui.ctx().pixels_per_point();
        let size = [
            ((rect.width() * ppp).round() as u32).clamp(1, 16384),
            ((rect.height() * ppp).round() as u32).clamp(1, 16384),
        ];
        self.last_view = Some((rect, ppp));

        // Orbit by dragging, zoom by scrolling, pick by clicking.
        self.dragging = response.dragged();
        if response.dragged() {
            let d = response.drag_delta();
            let o = &mut self.input.orbit;
            o.yaw -= f64::from(d.x) * 0.01;
            o.pitch = (o.pitch + f64::from(d.y) * 0.01).clamp(-1.5, 1.5);
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
        } else if response.hovered() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Crosshair);
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                let k = (-f64::from(scroll) * 0.002).exp();
                match self.input.projection {
                    ProjectionKind::Perspective => {
                        self.input.orbit.distance =
                            (self.input.orbit.distance * k).clamp(0.05, 500.0);
                    }
                    ProjectionKind::Orthographic => {
                        self.input.ortho_height = (self.input.ortho_height * k).clamp(0.01, 100.0);
                    }
                }
            }
        }
        let dark = ui.visuals().dark_mode;
        self.update(size, dark);
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let x = ((pos.x - rect.min.x) * ppp).floor().max(0.0) as u32;
            let y = ((pos.y - rect.min.y) * ppp).floor().max(0.0) as u32;
            self.pick_at(x, y);
        }
        self.update_traces(dark);
        let start = crate::platform::Instant::now();
        if self.compose(ui, ppp, dark, lang) {
            self.timing.compose = Some(start.elapsed());
        }
        if let Some(t) = &self.texture {
            ui.painter().image(
                t.id(),
                rect,
                egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                egui::Color32::WHITE,
            );
        }
        if let Some(text) = self.timing.text(self.renderer.workers().threads(), lang) {
            response.on_hover_text(text);
        }
    }

    /// Draws the framebuffer (or its depth) and the overlays into a pixmap and uploads it.
    /// Returns whether a new image was drawn.
    fn compose(&mut self, ui: &egui::Ui, ppp: f32, dark: bool, lang: Lang) -> bool {
        let (Some(fb), Some(scene)) = (self.fb.as_ref(), self.scene.as_ref().map(|s| s.2.clone()))
        else {
            return false;
        };
        let scene = &*scene;
        let key = hash_of(
            &(
                self.render_key,
                self.input.depth_view,
                self.input.wireframe,
                self.input.near_cuts,
                self.pick_key,
                self.pick.map(|p| p.pixel),
                self.input.trace_kind,
                self.error.is_some(),
                self.task_point.map(|p| p.to_array().map(f64::to_bits)),
                lang,
                dark,
            ),
            43,
        );
        if self.image_key == Some(key) && self.texture.is_some() {
            return false;
        }
        let pal = Palette::new(dark);
        let Some(mut p) = Painter::new(fb.width(), fb.height(), ppp, pal.bg) else {
            return false;
        };
        let (w, h) = (fb.width(), fb.height());
        let mut depth_range = None;
        if self.error.is_none() {
            if self.input.depth_view {
                depth_range = draw_depth(&mut p, fb);
            } else {
                p.pixmap.data_mut().copy_from_slice(&fb.colour);
            }
        }
        let cam = self.input.camera();
        let frame = self.frame.as_ref();
        if self.input.wireframe && frame.is_some() {
            let visible = overlay::visible_faces(fb, overlay::total_faces(scene));
            if let Ok(edges) = overlay::wireframe(scene, &cam, w, h, &visible) {
                let color = if self.input.depth_view || dark {
                    tiny_skia::Color::from_rgba8(90, 200, 255, 200)
                } else {
                    tiny_skia::Color::from_rgba8(20, 40, 90, 170)
                };
                hairlines(&mut p, &edges, color);
            }
        }
        if self.input.near_cuts
            && let Some(frame) = frame
        {
            draw_near_cuts(&mut p, &overlay::near_cuts(frame, w, h), &pal, lang);
        }
        // The pick: the pixel in a square with a cross hair, the vertex in a ring; each with a
        // dark halo so it shows on light and dark surfaces.
        if let Some(pick) = self.pick {
            let (x, y) = (pick.pixel[0] as f32 + 0.5, pick.pixel[1] as f32 + 0.5);
            let halo = tiny_skia::Color::from_rgba8(20, 20, 24, 200);
            let (s, a, b) = (3.5 * ppp, 6.0 * ppp, 14.0 * ppp);
            for (color, width) in [(halo, 3.5), (pal.current, 1.5)] {
                p.rect_outline([x - s, y - s], [x + s, y + s], color, width);
                for (dx, dy) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
                    p.line(
                        [x + dx * a, y + dy * a],
                        [x + dx * b, y + dy * b],
                        color,
                        width,
                        None,
                    );
                }
            }
            if let Some(r) = self.vertex_trace().and_then(|t| t.raster) {
                let at = [r.x as f32, r.y as f32];
                p.circle(at, 7.0, halo, 4.5);
                p.circle(at, 7.0, pal.chosen, 2.0);
                p.disc(at, 2.0, pal.chosen);
            }
        }
        // The task's point: a diamond and its name, where the panel's camera sees it (the
        // task's table maps it to the task's own viewport).
        if let Some(point) = self.task_point {
            let seen = trace_vertex(&VertexInput {
                point,
                world_from_model: DMat4::IDENTITY,
                camera: cam,
                viewport: [w, h],
            })
            .ok()
            .and_then(|t| t.raster);
            let halo = tiny_skia::Color::from_rgba8(20, 20, 24, 200);
            let name = format!("P = {}", vec_text(point, 2));
            match seen {
                Some(r)
                    if r.x >= 0.0 && r.y >= 0.0 && r.x <= f64::from(w) && r.y <= f64::from(h) =>
                {
                    let at = [r.x as f32, r.y as f32];
                    let d = 7.0 * ppp;
                    let diamond = [
                        [at[0], at[1] - d],
                        [at[0] + d, at[1]],
                        [at[0], at[1] + d],
                        [at[0] - d, at[1]],
                        [at[0], at[1] - d],
                    ];
                    for (color, width) in [(halo, 4.5), (pal.current, 2.0)] {
                        for seg in diamond.windows(2) {
                            p.line(seg[0], seg[1], color, width, None);
                        }
                    }
                    p.disc(at, 2.0, pal.current);
                    p.label(
                        [at[0] + 11.0 * ppp, at[1] - 11.0 * ppp],
                        &name,
                        12.0,
                        pal.text,
                        with_alpha(pal.bg, 0.85),
                        Align::Left,
                    );
                }
                _ => p.label(
                    [8.0 * ppp, 34.0 * ppp],
                    &format!(
                        "{name}: {}",
                        lang.pick(
                            "outside this view (clipped, or beside the window's shape)",
                            "außerhalb dieser Ansicht (geclippt oder neben dem Bildausschnitt)",
                        )
                    ),
                    12.0,
                    pal.text,
                    with_alpha(pal.bg, 0.85),
                    Align::Left,
                ),
            }
        }
        // Legends.
        let muted_bg = with_alpha(pal.bg, 0.85);
        if let Some(frame) = frame {
            let st = frame.stats;
            let s = format!(
                "{} {} · {} {} · {} {} · {} {} · {} {}",
                count(st.triangles as u64),
                lang.pick("triangles", "Dreiecke"),
                count(st.culled as u64),
                lang.pick("culled", "entfernt (Culling)"),
                count(st.clipped as u64),
                lang.pick("clipped", "geclippt"),
                count(st.fragments),
                lang.pick("fragments", "Fragmente"),
                count(st.depth_passed),
                lang.pick("passed the z-test", "bestehen den z-Test"),
            );
            p.label(
                [8.0 * ppp, p.height() - 14.0 * ppp],
                &s,
                12.0,
                pal.text,
                muted_bg,
                Align::Left,
            );
        }
        if let Some((lo, hi)) = depth_range {
            p.label(
                [8.0 * ppp, 60.0 * ppp],
                &format!(
                    "{} {} ({}) … {} ({}), {}",
                    lang.pick("depth", "Tiefe"),
                    format_decimal(f64::from(lo), 4),
                    lang.pick("black", "schwarz"),
                    format_decimal(f64::from(hi), 4),
                    lang.pick("white", "weiß"),
                    lang.pick("stretched; background 1.0", "gestreckt; Hintergrund 1,0"),
                ),
                12.0,
                pal.text,
                muted_bg,
                Align::Left,
            );
        }
        p.label(
            [p.width() - 8.0 * ppp, 16.0 * ppp],
            lang.pick(
                "drag: orbit · scroll: zoom · click: trace",
                "ziehen: drehen · scrollen: zoomen · klicken: verfolgen",
            ),
            11.0,
            pal.muted,
            muted_bg,
            Align::Right,
        );
        let image = p.to_color_image();
        crate::canvas::upload(ui.ctx(), &mut self.texture, "pipeline-image", image);
        self.image = Some(p.pixmap);
        self.png = std::cell::OnceCell::new();
        self.image_key = Some(key);
        true
    }

    fn side_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        egui::ScrollArea::vertical()
            .id_salt("pipeline-side-scroll")
            .show(ui, |ui| {
                ui.add_space(4.0);
                ui.horizontal(|ui| {
                    ui.label(
                        egui::RichText::new(lang.pick("Second view", "Zweite Ansicht")).strong(),
                    );
                    ui.radio_value(
                        &mut self.input.side_view,
                        SideView::Top,
                        lang.pick("from above", "von oben"),
                    );
                    ui.radio_value(
                        &mut self.input.side_view,
                        SideView::Side,
                        lang.pick("from the side", "von der Seite"),
                    );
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

    fn matrices_ui(&self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        let d = env.decimals;
        let Some(m) = self.matrices() else {
            return;
        };
        let cam = self.input.camera();
        let [w, h] = m.viewport;
        let aspect = f64::from(w) / f64::from(h);
        ui.label(egui::RichText::new(lang.pick("Matrices", "Matrizen")).strong());
        ui.label(
            egui::RichText::new(lang.pick(
                "p_clip = T_P · T_V · M · p_MC (points are columns)",
                "p_clip = T_P · T_V · M · p_MC (Punkte als Spalten)",
            ))
            .weak(),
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
            ui.label(
                egui::RichText::new(format!(
                    "V = {}   v_z = {}",
                    vec_text(f.eye, d),
                    vec_text(f.z, d)
                ))
                .monospace()
                .small(),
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
                    ui.label(
                        egui::RichText::new(format!(
                            "h = 2n·tan(fovy/2) = {}   b = h·W/H = {}",
                            fmt(hh, d),
                            fmt(b, d)
                        ))
                        .monospace()
                        .small(),
                    );
                    ui.label(
                        egui::RichText::new(format!(
                            "T_P = (1/n)·glFrustum(−b/2, b/2, −h/2, h/2, n, f), n = {}, f = {}",
                            fmt(cam.near, d),
                            fmt(cam.far, d)
                        ))
                        .small()
                        .weak(),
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
                ui.label(
                    egui::RichText::new(format!(
                        "x ∈ [{}, {}], y ∈ [{}, {}], z ∈ [−f, −n] = [{}, {}]",
                        fmt(-b / 2.0, d),
                        fmt(b / 2.0, d),
                        fmt(-height / 2.0, d),
                        fmt(height / 2.0, d),
                        fmt(-cam.far, d),
                        fmt(-cam.near, d)
                    ))
                    .monospace()
                    .small(),
                );
                if let Ok(bad) = transform::orthographic_course_pitfall(
                    [-b / 2.0, b / 2.0],
                    [-height / 2.0, height / 2.0],
                    [-cam.far, -cam.near],
                ) {
                    let z = |zv: f64| transform::apply(&bad, DVec3::new(0.0, 0.0, zv)).z;
                    ui.label(
                        egui::RichText::new(format!(
                            "{} (0, 0, 2/Δz, −2z_min/Δz + 1) {} z = −n ↦ {}, z = −f ↦ {}",
                            lang.pick("Pitfall: the z row", "Falle: die z-Zeile"),
                            lang.pick("would map", "bildet ab:"),
                            fmt(z(-cam.near), d),
                            fmt(z(-cam.far), d),
                        ))
                        .small()
                        .color(ui.visuals().warn_fg_color),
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
        ui.label(
            egui::RichText::new(format!(
                "x_r = (x+1)/2·{w}   y_r = (1−y)/2·{h}   {} = (z+1)/2",
                lang.pick("depth", "Tiefe")
            ))
            .monospace()
            .small(),
        );
    }

    fn trace_ui(&mut self, ui: &mut egui::Ui, env: Env) {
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
            ui.radio_value(
                &mut self.input.trace_kind,
                TraceKind::Vertex,
                lang.pick("vertex", "Eckpunkt"),
            );
            ui.radio_value(
                &mut self.input.trace_kind,
                TraceKind::Pixel,
                lang.pick("pixel", "Pixel"),
            );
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

    fn trace_body_ui(&self, ui: &mut egui::Ui, env: Env, player: &mut Player) {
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

fn vec_text(v: DVec3, d: usize) -> String {
    format!("({}, {}, {})", fmt(v.x, d), fmt(v.y, d), fmt(v.z, d))
}

/// A 4 × 4 matrix as a grid of right-aligned numbers under its title.
fn matrix_ui(ui: &mut egui::Ui, id: &str, title: &str, m: &DMat4, decimals: usize) {
    ui.label(egui::RichText::new(title).strong().small());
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

/// The depth buffer as grey, stretched from the nearest to the farthest covered depth; the
/// background (depth 1.0) is white. Returns the stretched range.
fn draw_depth(p: &mut Painter, fb: &Framebuffer) -> Option<(f32, f32)> {
    let mut lo = f32::INFINITY;
    let mut hi = f32::NEG_INFINITY;
    for (&d, &f) in fb.depth.iter().zip(&fb.face) {
        if f != NO_FACE {
            lo = lo.min(d);
            hi = hi.max(d);
        }
    }
    let covered = lo <= hi;
    let span = if covered && hi > lo { hi - lo } else { 1.0 };
    let data = p.pixmap.data_mut();
    for (i, (&d, &f)) in fb.depth.iter().zip(&fb.face).enumerate() {
        let g = if f == NO_FACE {
            255
        } else {
            (((d - lo) / span).clamp(0.0, 1.0) * 235.0).round() as u8
        };
        data[4 * i..4 * i + 4].copy_from_slice(&[g, g, g, 255]);
    }
    covered.then_some((lo, hi))
}

/// Many one-pixel lines at once (tiny-skia's hairline path, fast for large meshes).
fn hairlines(p: &mut Painter, edges: &[[[f32; 2]; 2]], color: tiny_skia::Color) {
    let mut pb = tiny_skia::PathBuilder::new();
    for [a, b] in edges {
        pb.move_to(a[0], a[1]);
        pb.line_to(b[0], b[1]);
    }
    let Some(path) = pb.finish() else {
        return;
    };
    let mut paint = tiny_skia::Paint::default();
    paint.set_color(color);
    paint.anti_alias = true;
    let stroke = tiny_skia::Stroke {
        width: 0.0,
        ..tiny_skia::Stroke::default()
    };
    p.pixmap.stroke_path(
        &path,
        &paint,
        &stroke,
        tiny_skia::Transform::identity(),
        None,
    );
}

/// Single-pixel dots blended straight into the pixmap (many of them, and tiny-skia's
/// anti-aliased rectangles misbehave below two pixels).
fn dots_px(p: &mut Painter, pts: &[[f32; 2]], color: tiny_skia::Color) {
    let c = color.premultiply().to_color_u8();
    let keep = 255 - u32::from(c.alpha());
    let (w, h) = (p.pixmap.width() as i64, p.pixmap.height() as i64);
    let data = p.pixmap.pixels_mut();
    let over = |s: u8, d: u8| (u32::from(s) + u32::from(d) * keep / 255).min(255) as u8;
    for q in pts {
        let (x, y) = (q[0].floor() as i64, q[1].floor() as i64);
        if x < 0 || y < 0 || x >= w || y >= h {
            continue;
        }
        let i = (y * w + x) as usize;
        let d = data[i];
        if let Some(px) = tiny_skia::PremultipliedColorU8::from_rgba(
            over(c.red(), d.red()),
            over(c.green(), d.green()),
            over(c.blue(), d.blue()),
            over(c.alpha(), d.alpha()),
        ) {
            data[i] = px;
        }
    }
}

fn draw_near_cuts(p: &mut Painter, cuts: &[NearCut], pal: &Palette, lang: Lang) {
    if cuts.is_empty() {
        return;
    }
    let fill = with_alpha(pal.warn, 0.35);
    for c in cuts {
        let pts: Vec<[f32; 2]> = c.polygon.iter().map(|v| [v.x as f32, v.y as f32]).collect();
        p.fill_polygon(&pts, fill);
        p.polyline(&pts, true, pal.warn, 1.2, None);
    }
    // The new vertices on top.
    for c in cuts {
        for (v, new) in c.polygon.iter().zip(&c.new_vertex) {
            if *new {
                p.disc([v.x as f32, v.y as f32], 2.5, pal.ideal);
            }
        }
    }
    let new: usize = cuts
        .iter()
        .map(|c| c.new_vertex.iter().filter(|n| **n).count())
        .sum();
    p.label(
        [8.0 * p.ppp, 38.0 * p.ppp],
        &format!(
            "{} {} · {} {}",
            count(cuts.len() as u64),
            lang.pick(
                "triangles cut by the near plane",
                "Dreiecke an der Near-Ebene geschnitten"
            ),
            count(new as u64),
            lang.pick("new vertices (red)", "neue Eckpunkte (rot)"),
        ),
        12.0,
        pal.text,
        with_alpha(pal.bg, 0.85),
        Align::Left,
    );
}

/// The world seen from above (x right, z down) or from the side (z right, y up): the scene
/// as a cloud of vertices, the eye, its viewing direction and the view volume.
fn draw_second_view(
    p: &mut Painter,
    scene: Option<&Scene>,
    cam: &Camera,
    aspect: f64,
    view: SideView,
    dark: bool,
    lang: Lang,
) {
    let pal = Palette::new(dark);
    let to2 = |v: DVec3| match view {
        SideView::Top => [v.x, v.z],
        SideView::Side => [v.z, v.y],
    };
    let y_down = view == SideView::Top;
    // Points of the scene (at most about 6000).
    let mut pts: Vec<[f64; 2]> = Vec::new();
    if let Some(s) = scene {
        let total: usize = s
            .items
            .iter()
            .filter_map(|it| s.meshes.get(it.mesh))
            .map(|m| m.positions.len())
            .sum();
        let stride = (total / 6000).max(1);
        for it in &s.items {
            if let Some(m) = s.meshes.get(it.mesh) {
                for q in m.positions.iter().step_by(stride) {
                    pts.push(to2(it.world_from_model.transform_point3(q.as_dvec3())));
                }
            }
        }
    }
    // Lights with a place (point and spot lights).
    let lights: Vec<[f64; 2]> = scene
        .map(|s| {
            s.lights
                .iter()
                .filter_map(|l| match l.kind {
                    LightKind::Point { position } | LightKind::Spot { position, .. } => {
                        Some(to2(position.as_dvec3()))
                    }
                    LightKind::Directional { .. } => None,
                })
                .collect()
        })
        .unwrap_or_default();
    let corners = overlay::frustum_corners(cam, aspect).ok();
    let eye = to2(cam.eye);
    let mut lo = [eye[0], eye[1]];
    let mut hi = lo;
    let mut grow = |q: [f64; 2]| {
        lo = [lo[0].min(q[0]), lo[1].min(q[1])];
        hi = [hi[0].max(q[0]), hi[1].max(q[1])];
    };
    for q in pts.iter().chain(&lights) {
        grow(*q);
    }
    if let Some(c) = &corners {
        for q in &c[..4] {
            grow(to2(*q));
        }
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-3);
    let pad = span * 0.12;
    let v = View::fit(
        [lo[0] - pad, lo[1] - pad],
        [hi[0] + pad, hi[1] + pad],
        [p.width(), p.height()],
        12.0 * p.ppp,
        y_down,
    );
    // Axes through the origin.
    let far = span * 10.0;
    p.line(
        v.to_px([-far, 0.0]),
        v.to_px([far, 0.0]),
        pal.grid,
        1.0,
        None,
    );
    p.line(
        v.to_px([0.0, -far]),
        v.to_px([0.0, far]),
        pal.grid,
        1.0,
        None,
    );
    let (ha, va) = match view {
        SideView::Top => ("x", "z"),
        SideView::Side => ("z", "y"),
    };
    let right = v.from_px([p.width() - 14.0 * p.ppp, 0.0])[0];
    p.text(
        [
            v.to_px([right, 0.0])[0],
            v.to_px([0.0, 0.0])[1] - 9.0 * p.ppp,
        ],
        ha,
        11.0,
        pal.muted,
        Align::Center,
    );
    let edge_y = if y_down {
        v.from_px([0.0, p.height() - 10.0 * p.ppp])[1]
    } else {
        v.from_px([0.0, 10.0 * p.ppp])[1]
    };
    p.text(
        [
            v.to_px([0.0, 0.0])[0] + 9.0 * p.ppp,
            v.to_px([0.0, edge_y])[1],
        ],
        va,
        11.0,
        pal.muted,
        Align::Center,
    );
    // The view volume.
    if let Some(c) = corners {
        let q: Vec<[f32; 2]> = c.iter().map(|x| v.to_px(to2(*x))).collect();
        for (a, b, cc, d) in [
            (0, 1, 5, 4),
            (1, 2, 6, 5),
            (2, 3, 7, 6),
            (3, 0, 4, 7),
            (4, 5, 6, 7),
            (0, 1, 2, 3),
        ] {
            p.fill_polygon(&[q[a], q[b], q[cc], q[d]], with_alpha(pal.accent, 0.05));
        }
        for k in 0..4 {
            p.line(q[k], q[k + 4], with_alpha(pal.accent, 0.8), 1.2, None);
            p.line(
                q[k + 4],
                q[4 + (k + 1) % 4],
                with_alpha(pal.accent, 0.8),
                1.2,
                None,
            );
        }
        for k in 0..4 {
            p.line(q[k], q[(k + 1) % 4], pal.warn, 2.0, None);
            if matches!(cam.projection, Projection::Perspective { .. }) {
                p.line(
                    v.to_px(eye),
                    q[k],
                    with_alpha(pal.muted, 0.7),
                    1.0,
                    Some(3.0),
                );
            }
        }
        let near_mid = v.to_px(to2((c[0] + c[1] + c[2] + c[3]) / 4.0));
        p.label(
            [near_mid[0] + 8.0 * p.ppp, near_mid[1] - 10.0 * p.ppp],
            lang.pick("near plane", "Near-Ebene"),
            10.0,
            pal.warn,
            with_alpha(pal.bg, 0.8),
            Align::Left,
        );
    }
    // The scene.
    let dots: Vec<[f32; 2]> = pts.iter().map(|q| v.to_px(*q)).collect();
    dots_px(p, &dots, with_alpha(pal.text, 0.6));
    // The eye and −v_z.
    if let Ok(f) = cam.frame() {
        let dir = -f.z;
        let len = span * 0.25;
        let tip = to2(cam.eye + dir * len);
        p.arrow(v.to_px(eye), v.to_px(tip), pal.current, 2.0);
    }
    // The lights as small suns.
    let sun = tiny_skia::Color::from_rgba8(236, 178, 20, 255);
    for q in &lights {
        let at = v.to_px(*q);
        for k in 0..8 {
            let a = k as f32 * std::f32::consts::FRAC_PI_4;
            let (sa, ca) = a.sin_cos();
            let r = |d: f32| [at[0] + ca * d * p.ppp, at[1] + sa * d * p.ppp];
            p.line(r(7.0), r(11.0), sun, 1.5, None);
        }
        p.disc(at, 5.0, sun);
        p.label(
            [at[0] + 13.0 * p.ppp, at[1] - 9.0 * p.ppp],
            lang.pick("light", "Licht"),
            11.0,
            pal.text,
            with_alpha(pal.bg, 0.8),
            Align::Left,
        );
    }
    p.disc(v.to_px(eye), 5.0, pal.ideal);
    p.label(
        {
            let e = v.to_px(eye);
            [e[0] + 9.0 * p.ppp, e[1] + 10.0 * p.ppp]
        },
        lang.pick("eye V", "Beobachterpunkt V"),
        11.0,
        pal.text,
        with_alpha(pal.bg, 0.8),
        Align::Left,
    );
    p.text(
        [8.0 * p.ppp, 10.0 * p.ppp],
        match view {
            SideView::Top => lang.pick("world from above (y up)", "Welt von oben (y nach oben)"),
            SideView::Side => lang.pick("world from the side (+x)", "Welt von der Seite (+x)"),
        },
        11.0,
        pal.muted,
        Align::Left,
    );
}

impl Panel for PipelinePanel {
    fn id(&self) -> PanelId {
        PanelId::Pipeline
    }

    fn trace(&self) -> Option<&Trace> {
        self.shown_trace()
    }

    fn player(&mut self) -> &mut Player {
        &mut self.player
    }

    fn practising(&self) -> bool {
        self.practice.on
    }

    fn ui(&mut self, ui: &mut egui::Ui, env: Env) {
        let lang = env.lang;
        let topic = cg_core::trainer::Topic::Vertex;
        if let Some(input) =
            super::practice::frame_ui(ui, "pipeline", topic, lang, &mut self.practice, &[])
        {
            self.load_task(&input, lang);
        }
        self.refresh_task(lang);
        egui::Panel::top("pipeline-controls").show(ui, |ui| {
            ui.add_space(4.0);
            self.controls_ui(ui, lang);
            if let Some(e) = &self.error {
                ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {e}"));
            }
            ui.add_space(4.0);
        });
        // The minimum keeps the panel from shrinking to a short hint before the first pick;
        // the maximum keeps the view its room in a small window.
        let room = ui.available_rect_before_wrap().size();
        let range = super::bottom_range(room.y, 230.0);
        egui::Panel::bottom("pipeline-trace")
            .resizable(true)
            .default_size(250.0_f32.clamp(range.min, range.max))
            .size_range(range)
            .show(ui, |ui| self.trace_ui(ui, env));
        let range = super::side_range(room.x, 260.0);
        egui::Panel::right("pipeline-side")
            .resizable(true)
            .default_size(330.0_f32.clamp(range.min, range.max))
            .size_range(range)
            .show(ui, |ui| self.side_ui(ui, env));
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| self.view_ui(ui, lang));
    }

    fn canvas_png(&self) -> Option<&[u8]> {
        self.png
            .get_or_init(|| self.image.as_ref().and_then(|p| p.encode_png().ok()))
            .as_deref()
    }
}

impl PipelinePanel {
    /// Sets the camera to a vertex task's (the `input` of its trace: the point in world
    /// coordinates, the camera, the viewport) and shows the task's trace.
    fn load_task(&mut self, input: &serde_json::Value, lang: Lang) {
        let camera = serde_json::from_value::<Camera>(input["camera"].clone());
        let point = serde_json::from_value::<[f64; 3]>(input["point"].clone());
        let (Ok(camera), Ok(point)) = (camera, point) else {
            self.practice.refuse(lang.pick(
                "this panel cannot show the task",
                "dieses Panel kann die Aufgabe nicht zeigen",
            ));
            return;
        };
        let i = &mut self.input;
        let offset = camera.eye - camera.target;
        let distance = offset.length();
        if distance > 0.0 {
            i.orbit = Orbit {
                yaw: offset.x.atan2(offset.z),
                pitch: (offset.y / distance).clamp(-1.0, 1.0).asin(),
                distance,
                target: camera.target.to_array(),
            };
        }
        match camera.projection {
            Projection::Perspective { fovy } => {
                i.projection = ProjectionKind::Perspective;
                i.fovy_deg = fovy.to_degrees();
            }
            Projection::Orthographic { height } => {
                i.projection = ProjectionKind::Orthographic;
                i.ortho_height = height;
            }
        }
        i.near = camera.near;
        i.far = camera.far;
        i.trace_kind = TraceKind::Vertex;
        self.player.step = 0;
        self.player.playing = false;
        self.task_point = Some(DVec3::from_array(point));
    }

    /// The task's trace for the views (cut to the rows solved unless the solution is shown)
    /// and its point, or none when no task is set.
    fn refresh_task(&mut self, lang: Lang) {
        let set = self.practice.on && !self.practice.argv.is_empty();
        let trace = if !set {
            None
        } else if self.practice.reveals() {
            self.practice.trace(lang)
        } else {
            self.practice.visible_trace(lang)
        };
        if trace.is_some() && self.task_point.is_none() {
            // After a restart: the point comes back from the task's own trace.
            self.task_point = self
                .practice
                .trace(lang)
                .and_then(|t| serde_json::from_value::<[f64; 3]>(t.input["point"].clone()).ok())
                .map(DVec3::from_array);
        }
        if trace.is_none() {
            self.task_point = None;
        }
        let changed = match (&trace, &self.task_trace) {
            (Some(a), Some(b)) => !Arc::ptr_eq(a, b),
            (None, None) => false,
            _ => true,
        };
        if changed {
            self.image_key = None;
        }
        self.task_trace = trace;
    }

    /// Bounds a saved state to what the controls produce; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        use super::bounds;
        let mut changed = self.player.sanitize();
        let d = PipelineInput::default();
        let i = &mut self.input;
        if !cg_core::render::scene::PRESET_NAMES.contains(&i.scene.as_str()) {
            i.scene = d.scene;
            changed.push("input.scene");
        }
        bounds::int(
            &mut i.teapot_subdivisions,
            1,
            32,
            "input.teapot_subdivisions",
            &mut changed,
        );
        bounds::float(
            &mut i.fovy_deg,
            1.0,
            170.0,
            d.fovy_deg,
            "input.fovy_deg",
            &mut changed,
        );
        bounds::float(
            &mut i.ortho_height,
            0.01,
            100.0,
            d.ortho_height,
            "input.ortho_height",
            &mut changed,
        );
        bounds::float(
            &mut i.near,
            0.001,
            1000.0,
            d.near,
            "input.near",
            &mut changed,
        );
        bounds::float(&mut i.far, 0.001, 1000.0, d.far, "input.far", &mut changed);
        let o = &mut i.orbit;
        bounds::float(
            &mut o.yaw,
            -1e6,
            1e6,
            d.orbit.yaw,
            "input.orbit",
            &mut changed,
        );
        bounds::float(
            &mut o.pitch,
            -1.5,
            1.5,
            d.orbit.pitch,
            "input.orbit",
            &mut changed,
        );
        bounds::float(
            &mut o.distance,
            0.05,
            500.0,
            d.orbit.distance,
            "input.orbit",
            &mut changed,
        );
        for (t, dt) in o.target.iter_mut().zip(d.orbit.target) {
            bounds::float(t, -1000.0, 1000.0, dt, "input.orbit", &mut changed);
        }
        changed.dedup();
        changed
    }
}

#[cfg(test)]
mod tests {
    use super::Timing;
    use cg_core::Lang;
    use std::time::{Duration, Instant};

    #[test]
    fn timing_tells_the_frame_rate_of_the_last_run() {
        let mut t = Timing {
            render: Some((Duration::from_micros(6_900), [573, 587])),
            ..Timing::default()
        };
        let t0 = Instant::now();
        // Nine frames are too few to tell a rate.
        for k in 0..9 {
            t.note_render(t0 + Duration::from_millis(20 * k));
        }
        assert_eq!(t.rate, None);
        // Thirty frames 20 ms apart: 50 per second.
        for k in 9..30 {
            t.note_render(t0 + Duration::from_millis(20 * k));
        }
        let rate = t.rate.expect("a rate");
        assert!((rate - 50.0).abs() < 1e-9, "{rate}");
        // A pause ends the run; a short run afterwards keeps the last rate.
        for k in 0..3 {
            t.note_render(t0 + Duration::from_millis(2_000 + 10 * k));
        }
        assert!((t.rate.expect("kept") - 50.0).abs() < 1e-9);
        // A long run at 100 per second: only its last second counts.
        for k in 0..300 {
            t.note_render(t0 + Duration::from_millis(5_000 + 10 * k));
        }
        let rate = t.rate.expect("a rate");
        assert!((rate - 100.0).abs() < 1e-6, "{rate}");
        let en = t.text(2, Lang::En).expect("a text");
        assert_eq!(
            en,
            "core render 6.9 ms for 573 × 587 px on 2 threads; last in motion: 100 frames/s"
        );
        let de = t.text(2, Lang::De).expect("a text");
        assert!(de.ends_with("zuletzt in Bewegung: 100 Bilder/s"), "{de}");
    }
}
