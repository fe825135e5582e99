//! Panel 4.1: the 3D pipeline, live. The core's software renderer draws the scene; the student
//! orbits and zooms the camera, switches the projection, the shading, back-face culling, the
//! z-buffer view and a wireframe; a second view shows the camera and its view volume from
//! above or from the side; the matrices `T_V`, `T_P` or `T_O` and the viewport map are shown
//! with their numbers; a click on the image follows the nearest vertex of the clicked face and
//! the clicked pixel through the pipeline (vertex and pixel traces). Triangles cut by the near
//! plane are highlighted with the vertices clipping made.

use super::{Env, Panel, PanelId};
use crate::canvas::motion::{Motion, resolution_text};
use crate::canvas::{CanvasTexture, hash_of};
use crate::widgets::player::Player;
use cg_core::render::overlay::{self};
use cg_core::render::pipeline::NO_FACE;
use cg_core::render::trace::{PixelTrace, VertexInput, VertexTrace, trace_pixel, trace_vertex};
use cg_core::render::transform::{self};
use cg_core::render::{
    Camera, Frame, Framebuffer, Light, Mesh, Projection, RenderSettings, Renderer, Scene, Shading,
    scene,
};
use cg_core::trace::format_decimal;
use cg_core::{Lang, Trace};
use glam::{DMat4, DVec3, Vec3};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

mod controls;
mod panes;
mod view;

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
    /// The camera moved this frame (dragged or zoomed): the view is rendered at the reduced
    /// size of `motion` into `preview_fb`, and the full size once the motion stops.
    #[serde(skip)]
    moving: bool,
    #[serde(skip)]
    motion: Motion,
    /// The framebuffer of the reduced frames drawn while the camera moves.
    #[serde(skip)]
    preview_fb: Option<Framebuffer>,
    /// The image shown is the reduced one of `preview_fb`, at this fraction of the full size.
    #[serde(skip)]
    preview: Option<f32>,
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
    /// The full size, when the last render was reduced because the camera moved.
    reduced_from: Option<[u32; 2]>,
    /// The size of the last render while the camera moved.
    motion_size: Option<[u32; 2]>,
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
        s = format!("{s}; {}", resolution_text(self.reduced_from, lang));
        if let Some(rate) = self.rate {
            s = format!(
                "{s}; {} {} {}",
                lang.pick("last in motion:", "zuletzt in Bewegung:"),
                format_decimal(rate, 0),
                lang.pick("frames/s", "Bilder/s")
            );
            if let Some([mw, mh]) = self.motion_size {
                s = format!("{s} {} {mw} × {mh} px", lang.pick("at", "bei"));
            }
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

    /// Renders when the scene, camera, settings or size changed; while the camera moves, at
    /// the reduced size of [`Motion`] into `preview_fb`.
    fn update(&mut self, size: [u32; 2], dark: bool) {
        let full = size;
        let size = if self.moving {
            self.motion.size(full)
        } else {
            full
        };
        let reduced = size != full;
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
        let target = if reduced {
            &mut self.preview_fb
        } else {
            &mut self.fb
        };
        let fresh = target
            .as_ref()
            .is_none_or(|fb| [fb.width(), fb.height()] != size);
        if fresh && reduced {
            match Framebuffer::new(size[0], size[1]) {
                Ok(fb) => self.preview_fb = Some(fb),
                Err(e) => {
                    self.error = Some(e.to_string());
                    return;
                }
            }
        } else if fresh {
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
        let target = if reduced {
            self.preview_fb.as_mut()
        } else {
            self.fb.as_mut()
        };
        let Some(fb) = target else {
            return;
        };
        let start = crate::platform::Instant::now();
        let result = self.renderer.render(&scene, &cam, &settings, fb);
        self.timing.render = Some((start.elapsed(), size));
        self.timing.note_render(crate::platform::Instant::now());
        self.timing.reduced_from = reduced.then_some(full);
        if self.moving {
            self.timing.motion_size = Some(size);
        }
        self.preview = reduced.then(|| size[0] as f32 / full[0] as f32);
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
        if self.pick_key == Some(key) || self.dragging || self.moving {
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
        let (bottom, right) = (
            super::bottom_range(room.y, 230.0),
            super::side_range(room.x, 260.0),
        );
        super::sized_panel(egui::Panel::bottom("pipeline-trace"), 250.0, bottom)
            .show(ui, |ui| self.trace_ui(ui, env));
        super::sized_panel(egui::Panel::right("pipeline-side"), 330.0, right)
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
            self.practice.refuse_unshowable(lang);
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
            "core render 6.9 ms for 573 × 587 px on 2 threads; full resolution; last in motion: 100 frames/s"
        );
        let de = t.text(2, Lang::De).expect("a text");
        assert!(de.ends_with("zuletzt in Bewegung: 100 Bilder/s"), "{de}");
        assert!(de.contains("; volle Auflösung;"), "{de}");
    }

    #[test]
    fn timing_tells_a_reduced_frame() {
        let t = Timing {
            render: Some((Duration::from_micros(2_100), [287, 294])),
            reduced_from: Some([573, 587]),
            rate: Some(60.0),
            motion_size: Some([287, 294]),
            ..Timing::default()
        };
        assert_eq!(
            t.text(2, Lang::En).expect("a text"),
            "core render 2.1 ms for 287 × 294 px on 2 threads; reduced while the camera moves \
             (full: 573 × 587 px); last in motion: 60 frames/s at 287 × 294 px"
        );
        let de = t.text(2, Lang::De).expect("a text");
        assert!(
            de.contains("; verkleinert, solange sich die Kamera bewegt (voll: 573 × 587 px);"),
            "{de}"
        );
        assert!(
            de.ends_with("zuletzt in Bewegung: 60 Bilder/s bei 287 × 294 px"),
            "{de}"
        );
    }
}
