//! The pipeline: vertex (MC → WC → VC → clip), clipping in homogeneous coordinates, the
//! divide (NDC), window-to-viewport (RC, depth in [0, 1]), back-face culling, rasterisation
//! with the z-buffer, the fragment stage and the framebuffer.
//!
//! Conventions (SYLLABUS 2, 4, 7.1, 7.5):
//! - Front faces are counter-clockwise in NDC (as OBJ); culling can be switched off.
//! - Triangles are clipped against `w±x, w±y, w±z ≥ 0` before the divide (Sutherland–Hodgman
//!   per plane; an intersection is always computed from the inside vertex, so two triangles
//!   sharing an edge get the same new vertex bit for bit).
//! - Raster coordinates: x to the right, y down, row 0 at the top; pixel `(x, y)` is sampled at
//!   its centre `(x+½, y+½)`. Vertices are snapped to 1/256 pixel and the edge functions are
//!   evaluated exactly in integers, incrementally along a row; a sample exactly on an edge is
//!   inside only for a top or left edge, so two triangles that share an edge cover each pixel
//!   once.
//! - The z-buffer is cleared to 1.0; a fragment is kept when its depth is less (`GL_LESS`).
//! - Attributes are interpolated perspective-correctly: `S/w` and `1/w` are affine on screen.
//! - Shading: unlit (the material's `k_d`), flat (one lighting per triangle at its centroid with
//!   the face normal), Gouraud (lighting per vertex, colours interpolated), Phong (normals and
//!   positions interpolated, lighting per fragment). Lighting happens in world coordinates.
//!
//! Speed: vertices are transformed once per frame; triangles are set up in parallel chunks and
//! binned into horizontal strips; each strip is rasterised and then shaded by one worker, so
//! each pixel is shaded once (deferred: the z-buffer pass records the front triangle, the
//! shading pass lights it). The result equals shading every fragment in submission order and
//! keeping the one that passes the last depth test, because shading is deterministic.

pub use super::camera::{Camera, Projection};
pub use super::forward::{DrawState, TransparentOrder, blend_rgba8};
pub use super::framebuffer::{Framebuffer, NO_FACE, SwapChain, to_rgba8};
pub use super::light::{Light, LightKind, LightTerms, lighting_kernel};
pub use super::vertex::{PLANE_NAMES, SUBPIXEL, Varying};
pub use super::workers::Workers;

use super::framebuffer::Strip;
use super::light::ShadeMaterial;
use super::mesh::{Material, Mesh};
use super::order::{MeshOrder, Order};
use super::setup::{ChunkOut, SetupTri};
use super::transform::{self, TransformError};
use super::vertex::Projected;
use super::{forward, raster, setup, shade, vertex};
use crate::Explain;
use glam::{DMat4, Mat3, Mat4, Vec3, Vec4};
use serde::{Deserialize, Serialize};

/// The largest width or height of a framebuffer.
pub const MAX_SIZE: u32 = 16384;

/// The most draw items of one scene.
pub const MAX_ITEMS: usize = 2048;

/// The most triangles of one scene.
pub const MAX_SCENE_TRIANGLES: usize = 1 << 27;

/// Rows per strip of the parallel rasteriser.
pub(crate) const STRIP_ROWS: u32 = 16;

/// Where the lighting is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Shading {
    /// No lighting: each face in its material's diffuse colour `k_d`.
    Unlit,
    /// One colour per triangle: lighting at the centroid with the face normal.
    Flat,
    /// Lighting per vertex, colours interpolated.
    Gouraud,
    /// Normals and positions interpolated, lighting per fragment.
    #[default]
    Phong,
    /// No lighting: the mesh's vertex colours (or `k_d` without them), interpolated
    /// perspective-correctly (an RGB cube).
    VertexColour,
}

/// The specular model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Reflection {
    /// `max(l̂·r̂_v, 0)^n` with `r̂_v = 2(n̂·v̂)n̂ − v̂` (equal to `max(r̂_l·v̂, 0)^n`).
    #[default]
    Phong,
    /// `max(n̂·ĥ, 0)^n` with the half vector `ĥ = (l̂+v̂)/|l̂+v̂|`.
    BlinnPhong,
}

/// Switches of the pipeline.
#[allow(clippy::struct_excessive_bools)] // independent switches of the pipeline, as in OpenGL
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RenderSettings {
    /// Where lighting happens.
    pub shading: Shading,
    /// Phong or Blinn–Phong specular.
    pub reflection: Reflection,
    /// Drop triangles that are clockwise on screen (back faces).
    pub cull_back_faces: bool,
    /// The z-buffer test (`GL_LESS`); off: every fragment is written, last one wins.
    pub depth_test: bool,
    /// `I_s = 0` where `n̂·l̂ ≤ 0` (SYLLABUS 3; default on).
    pub specular_only_when_lit: bool,
    /// Clear colour, RGB in [0, 1].
    pub background: Vec3,
    /// Keep the clipped triangles and their new vertices in the frame report.
    pub record_clipping: bool,
    /// How textured materials are sampled.
    #[serde(default)]
    pub texturing: Texturing,
    /// The order of the transparent items (materials with opacity below 1), drawn after the
    /// opaque ones.
    #[serde(default)]
    pub transparent_order: TransparentOrder,
}

/// How the materials' textures are applied (SYLLABUS 6, 7.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Texturing {
    /// Filter, wrap and mip-mapping.
    pub sampler: crate::texture::Sampler,
    /// Modulate (`I = I_B * I_T`) or replace.
    pub function: crate::texture::TexFunction,
    /// Interpolate `(s, t)` affinely on the screen instead of perspective-correctly (the
    /// wrong way, to show beside the right one).
    pub affine: bool,
}

impl Default for RenderSettings {
    fn default() -> Self {
        Self {
            shading: Shading::Phong,
            reflection: Reflection::Phong,
            cull_back_faces: true,
            depth_test: true,
            specular_only_when_lit: true,
            background: Vec3::new(0.2, 0.2, 0.25),
            record_clipping: false,
            texturing: Texturing::default(),
            transparent_order: TransparentOrder::BackToFront,
        }
    }
}

/// One mesh drawn with one model matrix (a root-to-leaf path of the scene graph).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DrawItem {
    /// Index into [`Scene::meshes`].
    pub mesh: usize,
    /// `world_from_model`, the CTM of the path.
    pub world_from_model: DMat4,
}

/// What is drawn: meshes, their placements and the lights.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Scene {
    /// The meshes.
    pub meshes: Vec<Mesh>,
    /// The draw items, in submission order.
    pub items: Vec<DrawItem>,
    /// The lights.
    pub lights: Vec<Light>,
}

impl Scene {
    /// One mesh with one model matrix and one light.
    pub fn single(mesh: Mesh, world_from_model: DMat4, light: Light) -> Self {
        Self {
            meshes: vec![mesh],
            items: vec![DrawItem {
                mesh: 0,
                world_from_model,
            }],
            lights: vec![light],
        }
    }
}

/// Why a frame cannot be rendered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    /// The camera or projection is impossible.
    #[error("camera: {0}")]
    Camera(#[from] TransformError),
    /// A framebuffer of width or height 0.
    #[error("the viewport must not be empty (got {width}×{height})")]
    EmptyViewport {
        /// Width asked for.
        width: u32,
        /// Height asked for.
        height: u32,
    },
    /// A framebuffer larger than [`MAX_SIZE`].
    #[error("the viewport may be at most {MAX_SIZE}×{MAX_SIZE} (got {width}×{height})")]
    ViewportTooLarge {
        /// Width asked for.
        width: u32,
        /// Height asked for.
        height: u32,
    },
    /// A draw item names a mesh that does not exist.
    #[error("draw item {item} names mesh {mesh}, but the scene has {count} meshes")]
    NoSuchMesh {
        /// The item.
        item: usize,
        /// The mesh index.
        mesh: usize,
        /// The number of meshes.
        count: usize,
    },
    /// A model matrix that is not finite or not invertible.
    #[error("draw item {item}: the model matrix {reason}")]
    BadModelMatrix {
        /// The item.
        item: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// Too many items or triangles.
    #[error(
        "the scene is too large (at most {MAX_ITEMS} items and {MAX_SCENE_TRIANGLES} triangles)"
    )]
    TooLarge,
    /// A light with NaN or infinite values.
    #[error("light {0} has a value that is NaN or infinite")]
    BadLight(usize),
    /// The memory for a framebuffer could not be had.
    #[error("not enough memory for the framebuffer ({bytes} bytes)")]
    OutOfMemory {
        /// The bytes asked for.
        bytes: u64,
    },
    /// A traced pixel outside the framebuffer.
    #[error("pixel ({x}, {y}) lies outside the {width}×{height} viewport")]
    PixelOutside {
        /// Column asked for.
        x: u32,
        /// Row asked for.
        y: u32,
        /// Viewport width.
        width: u32,
        /// Viewport height.
        height: u32,
    },
}

impl Explain for RenderError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> crate::Message {
        let m = crate::Message::new;
        match self {
            RenderError::Camera(e) => {
                let inner = e.message();
                m("render.err.camera")
                    .arg("inner", inner.key.as_str())
                    .args_from(&inner)
            }
            RenderError::EmptyViewport { width, height } => m("render.err.empty_viewport")
                .arg("width", i64::from(*width))
                .arg("height", i64::from(*height)),
            RenderError::ViewportTooLarge { width, height } => m("render.err.viewport_too_large")
                .arg("width", i64::from(*width))
                .arg("height", i64::from(*height))
                .arg("max", i64::from(MAX_SIZE)),
            RenderError::NoSuchMesh { item, mesh, count } => m("render.err.no_such_mesh")
                .arg("item", *item)
                .arg("mesh", *mesh)
                .arg("count", *count),
            RenderError::BadModelMatrix { item, reason } => m(if reason.contains("singular") {
                "render.err.model_singular"
            } else {
                "render.err.model_not_finite"
            })
            .arg("item", *item),
            RenderError::TooLarge => m("render.err.scene_too_large")
                .arg("items", MAX_ITEMS)
                .arg("triangles", MAX_SCENE_TRIANGLES),
            RenderError::BadLight(i) => m("render.err.bad_light").arg("i", *i),
            RenderError::OutOfMemory { bytes } => {
                m("render.err.out_of_memory").arg("bytes", bytes.to_string())
            }
            RenderError::PixelOutside {
                x,
                y,
                width,
                height,
            } => m("render.err.pixel_outside")
                .arg("x", i64::from(*x))
                .arg("y", i64::from(*y))
                .arg("width", i64::from(*width))
                .arg("height", i64::from(*height)),
        }
    }
}

/// Counts of one frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct FrameStats {
    /// Triangles submitted.
    pub triangles: usize,
    /// Triangles with a NaN or infinite clip coordinate, dropped.
    pub non_finite: usize,
    /// Triangles entirely outside one clipping plane.
    pub outside: usize,
    /// Triangles that crossed a plane and were clipped.
    pub clipped: usize,
    /// Triangles of zero area on screen (after snapping), dropped.
    pub degenerate: usize,
    /// Back faces dropped by culling.
    pub culled: usize,
    /// Triangles (after clipping) handed to the rasteriser.
    pub rasterised: usize,
    /// Samples covered, that is depth tests made.
    pub fragments: u64,
    /// Depth tests passed.
    pub depth_passed: u64,
    /// Pixels with a triangle in the final image.
    pub covered_pixels: u64,
}

impl FrameStats {
    pub(crate) fn add(&mut self, o: &FrameStats) {
        self.triangles += o.triangles;
        self.non_finite += o.non_finite;
        self.outside += o.outside;
        self.clipped += o.clipped;
        self.degenerate += o.degenerate;
        self.culled += o.culled;
        self.rasterised += o.rasterised;
        self.fragments += o.fragments;
        self.depth_passed += o.depth_passed;
        self.covered_pixels += o.covered_pixels;
    }
}

/// A triangle cut by clipping: its clip coordinates and the polygon that remained.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClippedTriangle {
    /// The scene face.
    pub face: u32,
    /// The three clip-space vertices before clipping.
    pub input: [Vec4; 3],
    /// The polygon after clipping (empty when nothing remained), in clip coordinates.
    pub output: Vec<Vec4>,
    /// The planes that cut it, as names `w+x`, `w−x`, … .
    pub planes: Vec<String>,
}

/// What one frame produced besides the pixels.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Frame {
    /// The counts.
    pub stats: FrameStats,
    /// The clipped triangles (when [`RenderSettings::record_clipping`] is on; at most 4096).
    pub clipped: Vec<ClippedTriangle>,
    /// For each draw item, the scene face number of its first triangle: face `f` of the
    /// framebuffer is triangle `f − face_base[i]` of item `i` for the largest `face_base[i] ≤ f`.
    pub face_base: Vec<u32>,
}

impl Frame {
    /// The draw item and the triangle within its mesh of a scene face.
    pub fn face_origin(&self, face: u32) -> Option<(usize, usize)> {
        if face == NO_FACE {
            return None;
        }
        let i = self
            .face_base
            .partition_point(|&b| b <= face)
            .checked_sub(1)?;
        Some((i, (face - self.face_base[i]) as usize))
    }
}

/// The matrices of one draw item, in `f32` as the pipeline uses them.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ItemMatrices {
    pub(crate) world_from_model: Mat4,
    pub(crate) clip_from_model: Mat4,
    pub(crate) normal: Mat3,
}

/// Everything constant during one frame.
pub(crate) struct FrameCtx<'a> {
    pub(crate) scene: &'a Scene,
    pub(crate) settings: RenderSettings,
    pub(crate) width: u32,
    pub(crate) height: u32,
    pub(crate) eye: Vec3,
    pub(crate) items: Vec<ItemMatrices>,
    /// First vertex of each item in the frame's vertex arrays.
    pub(crate) vertex_base: Vec<usize>,
    /// First scene face of each item.
    pub(crate) face_base: Vec<u32>,
    /// First material of each mesh in `materials`.
    pub(crate) material_base: Vec<u32>,
    pub(crate) materials: Vec<ShadeMaterial>,
    /// The texture of each entry of `materials`.
    pub(crate) textures: Vec<Option<&'a crate::texture::MaterialTexture>>,
    /// Whether any material is textured (then every shading builds the attribute planes).
    pub(crate) textured: bool,
    pub(crate) background: [u8; 4],
    /// The opacity of each entry of `materials`.
    pub(crate) opacity: Vec<f32>,
    /// Front faces are clockwise ([`DrawState::front_clockwise`]).
    pub(crate) front_clockwise: bool,
    /// `view_from_world`, for the depth order of transparent items.
    pub(crate) view_from_world: DMat4,
}

impl<'a> FrameCtx<'a> {
    pub(crate) fn new(
        scene: &'a Scene,
        camera: &Camera,
        settings: &RenderSettings,
        width: u32,
        height: u32,
    ) -> Result<Self, RenderError> {
        Self::jittered(scene, camera, settings, width, height, [0.0; 2])
    }

    /// [`FrameCtx::new`] with the image moved by `jitter` pixels (x to the right, y down):
    /// `clip_from_view` is multiplied from the left by the translation of NDC by
    /// `(2·j_x/W, −2·j_y/H)`, which moves a clip point by that times `w`.
    pub(crate) fn jittered(
        scene: &'a Scene,
        camera: &Camera,
        settings: &RenderSettings,
        width: u32,
        height: u32,
        jitter: [f64; 2],
    ) -> Result<Self, RenderError> {
        if width == 0 || height == 0 {
            return Err(RenderError::EmptyViewport { width, height });
        }
        if width > MAX_SIZE || height > MAX_SIZE {
            return Err(RenderError::ViewportTooLarge { width, height });
        }
        if scene.items.len() > MAX_ITEMS {
            return Err(RenderError::TooLarge);
        }
        for (i, l) in scene.lights.iter().enumerate() {
            let ok = match l.kind {
                LightKind::Point { position } => position.is_finite(),
                LightKind::Directional { direction } => direction.is_finite(),
                LightKind::Spot {
                    position,
                    direction,
                    cutoff,
                    exponent,
                } => {
                    position.is_finite()
                        && direction.is_finite()
                        && cutoff.is_finite()
                        && exponent.is_finite()
                }
            };
            if !(ok && l.ambient.is_finite() && l.diffuse.is_finite() && l.specular.is_finite()) {
                return Err(RenderError::BadLight(i));
            }
        }
        let view_from_world = camera.view_from_world()?;
        let mut clip_from_view = camera.clip_from_view(f64::from(width) / f64::from(height))?;
        if !jitter.iter().all(|j| j.is_finite()) {
            return Err(RenderError::Camera(TransformError::NotFinite("the jitter")));
        }
        if jitter.iter().any(|&j| j != 0.0) {
            let ndc = glam::DVec3::new(
                2.0 * jitter[0] / f64::from(width),
                -2.0 * jitter[1] / f64::from(height),
                0.0,
            );
            clip_from_view = DMat4::from_translation(ndc) * clip_from_view;
        }
        let clip_from_world = clip_from_view * view_from_world;
        let mut items = Vec::with_capacity(scene.items.len());
        let mut vertex_base = Vec::with_capacity(scene.items.len() + 1);
        let mut face_base = Vec::with_capacity(scene.items.len());
        let mut nv = 0usize;
        let mut nf = 0usize;
        for (i, item) in scene.items.iter().enumerate() {
            let Some(mesh) = scene.meshes.get(item.mesh) else {
                return Err(RenderError::NoSuchMesh {
                    item: i,
                    mesh: item.mesh,
                    count: scene.meshes.len(),
                });
            };
            let m = item.world_from_model;
            if !m.is_finite() {
                return Err(RenderError::BadModelMatrix {
                    item: i,
                    reason: "has a NaN or infinite entry",
                });
            }
            let normal = transform::normal_matrix(&m).map_err(|_| RenderError::BadModelMatrix {
                item: i,
                reason: "is singular, so normals cannot be transformed",
            })?;
            items.push(ItemMatrices {
                world_from_model: m.as_mat4(),
                clip_from_model: (clip_from_world * m).as_mat4(),
                normal: normal.as_mat3(),
            });
            vertex_base.push(nv);
            face_base.push(nf as u32);
            nv += mesh.positions.len();
            nf += mesh.triangles.len();
            if nf > MAX_SCENE_TRIANGLES {
                return Err(RenderError::TooLarge);
            }
        }
        vertex_base.push(nv);
        let mut material_base = Vec::with_capacity(scene.meshes.len());
        let mut materials = Vec::new();
        let mut textures = Vec::new();
        for mesh in &scene.meshes {
            material_base.push(materials.len() as u32);
            materials.extend(mesh.materials.iter().map(ShadeMaterial::from));
            textures.extend(mesh.materials.iter().map(|m| m.texture.as_deref()));
            if mesh.materials.is_empty() {
                materials.push(ShadeMaterial::from(&Material::default()));
                textures.push(None);
            }
        }
        let textured = textures.iter().any(Option::is_some);
        let opacity = scene
            .meshes
            .iter()
            .flat_map(|mesh| {
                let own = mesh.materials.iter().map(|m| m.opacity);
                let fallback = mesh.materials.is_empty().then_some(1.0);
                own.chain(fallback)
            })
            .collect();
        Ok(Self {
            scene,
            settings: *settings,
            width,
            height,
            eye: camera.eye.as_vec3(),
            items,
            vertex_base,
            face_base,
            material_base,
            materials,
            textures,
            textured,
            background: to_rgba8(settings.background),
            opacity,
            front_clockwise: false,
            view_from_world,
        })
    }

    /// Whether draw item `i` is transparent: some material of its mesh has an opacity below 1
    /// (NaN counts as opaque).
    pub(crate) fn transparent(&self, i: usize) -> bool {
        let mesh = self.scene.items[i].mesh;
        let n = self.scene.meshes[mesh].materials.len().max(1);
        let base = self.material_base[mesh] as usize;
        self.opacity[base..base + n].iter().any(|&a| a < 1.0)
    }

    /// The draw order of the frame: the opaque items in submission order, then the
    /// transparent ones in `settings.transparent_order`; and the number of opaque ones.
    pub(crate) fn draw_order(&self) -> (Vec<usize>, usize) {
        let n = self.scene.items.len();
        let (mut order, mut transparent): (Vec<usize>, Vec<usize>) =
            (0..n).partition(|&i| !self.transparent(i));
        let opaque = order.len();
        if self.settings.transparent_order == TransparentOrder::BackToFront {
            // Farthest first: the most negative view z. The sort is stable.
            let depth = |i: usize| {
                let item = &self.scene.items[i];
                let (lo, hi) = self.scene.meshes[item.mesh].bounds();
                let centre = ((lo + hi) * 0.5).as_dvec3();
                let world = item.world_from_model.transform_point3(centre);
                self.view_from_world.transform_point3(world).z
            };
            let mut keyed: Vec<(f64, usize)> = transparent.iter().map(|&i| (depth(i), i)).collect();
            keyed.sort_by(|a, b| a.0.total_cmp(&b.0));
            transparent = keyed.into_iter().map(|(_, i)| i).collect();
        }
        order.extend(transparent);
        (order, opaque)
    }

    pub(crate) fn material(&self, mesh: usize, local: u32) -> &ShadeMaterial {
        let i = self.material_base[mesh] + local;
        &self.materials[(i as usize).min(self.materials.len() - 1)]
    }
}

thread_local! {
    /// Each worker's front-triangle buffer for the strip it draws (small enough to stay in
    /// its cache; the depth pass writes the framebuffer's depth of the strip directly), and
    /// the scratch of the sorted raster pass.
    #[allow(clippy::type_complexity)]
    static STRIP_SCRATCH: std::cell::RefCell<(Vec<u32>, (Vec<u64>, Vec<(u32, SetupTri)>))> =
        const { std::cell::RefCell::new((Vec::new(), (Vec::new(), Vec::new()))) };
}

/// The software renderer. It keeps its scratch buffers between frames; one instance renders
/// one frame at a time.
#[derive(Debug)]
pub struct Renderer {
    workers: Workers,
    /// The vertex stage's output, one per vertex of the frame.
    proj: Vec<Projected>,
    clip: Vec<Vec4>,
    vary: Vec<Varying>,
    /// The setup's output, one per chunk of triangles.
    chunks: Vec<ChunkOut>,
    /// The setup order of each mesh of the last scene.
    orders: Vec<MeshOrder>,
}

impl Default for Renderer {
    fn default() -> Self {
        Self::new(Workers::new(0))
    }
}

impl Renderer {
    /// A renderer using `workers`.
    pub fn new(workers: Workers) -> Self {
        Self {
            workers,
            proj: Vec::new(),
            clip: Vec::new(),
            vary: Vec::new(),
            chunks: Vec::new(),
            orders: Vec::new(),
        }
    }

    /// The workers used.
    pub fn workers(&self) -> Workers {
        self.workers
    }

    /// Renders `scene` seen by `camera` into `target` (its size is the viewport). The colour,
    /// depth and face buffers are cleared first. Errors leave `target` untouched.
    ///
    /// The stages, each handed out to the workers: the vertex stage (every vertex once), the
    /// setup of the triangles in chunks (rejection, clipping, divide, culling, edge functions,
    /// attribute planes, binning into strips), then strip by strip the raster pass (z-buffer)
    /// and the shading pass (each pixel once) into the framebuffer.
    ///
    /// Transparent items (a material with opacity below 1) are drawn after the opaque ones in
    /// a forward pass ([`DrawState::TRANSPARENT`]: depth test on, depth write off, blended with
    /// `SRC_ALPHA, ONE_MINUS_SRC_ALPHA`), in the order of
    /// [`RenderSettings::transparent_order`]. Without them the frame is the opaque pass alone.
    /// The stencil is left as it is.
    pub fn render(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        settings: &RenderSettings,
        target: &mut Framebuffer,
    ) -> Result<Frame, RenderError> {
        self.render_jittered(scene, camera, settings, [0.0; 2], target)
    }

    /// [`Renderer::render`] with the image moved by `jitter` pixels (x to the right, y down)
    /// by a translation after the projection (the jittered frames of accumulation
    /// antialiasing). A jitter that is not finite is an error.
    pub fn render_jittered(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        settings: &RenderSettings,
        jitter: [f64; 2],
        target: &mut Framebuffer,
    ) -> Result<Frame, RenderError> {
        let (w, h) = (target.width(), target.height());
        let ctx = FrameCtx::jittered(scene, camera, settings, w, h, jitter)?;
        let (order, opaque) = ctx.draw_order();
        // The opaque items of large scattered meshes are set up in a spatial order (not
        // while the clipped triangles are recorded, whose list follows the setup).
        self.orders
            .resize_with(scene.meshes.len(), MeshOrder::default);
        let mut permuted = vec![false; scene.meshes.len()];
        if !settings.record_clipping {
            for &i in &order[..opaque] {
                permuted[scene.items[i].mesh] = true;
            }
        }
        let mesh_orders: Vec<Option<Order<'_>>> = self
            .orders
            .iter_mut()
            .zip(&scene.meshes)
            .zip(&permuted)
            .map(|((o, mesh), &p)| if p { o.update(mesh) } else { None })
            .collect();
        let mut item_orders = vec![None; scene.items.len()];
        for &i in &order[..opaque] {
            item_orders[i] = mesh_orders[scene.items[i].mesh];
        }
        vertex::run(
            &ctx,
            self.workers,
            &item_orders,
            &mut self.proj,
            &mut self.clip,
            &mut self.vary,
        );
        let split = setup::run(
            &ctx,
            self.workers,
            &self.proj,
            &self.clip,
            &self.vary,
            &order,
            opaque,
            &item_orders,
            &mut self.chunks,
        )?;
        let mut strips = Strip::split(target, STRIP_ROWS);
        let (ctx, chunks) = (&ctx, &self.chunks);
        let (solid, blended) = chunks.split_at(split.min(chunks.len()));
        if blended.is_empty() {
            self.workers
                .for_each(&mut strips, |s| draw_strip(ctx, chunks, s));
        } else {
            self.workers.for_each(&mut strips, |s| {
                draw_strip(ctx, solid, s);
                forward::forward_pass(ctx, blended, s, &DrawState::TRANSPARENT);
            });
        }
        Ok(frame_report(ctx, chunks, &strips))
    }

    /// Draws `scene` into `target` without clearing it, every item in submission order in
    /// one forward pass with the per-fragment switches of `state` (stencil test and write,
    /// depth test and write, colour write, blending, the front-face winding), fragment by
    /// fragment as OpenGL does. `settings` gives the shading; its depth test, its culling and
    /// its transparent order are not used (`state` and the submission order decide), except
    /// that culling is on when `settings.cull_back_faces` is. Errors leave `target` untouched.
    pub fn draw(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        settings: &RenderSettings,
        state: &DrawState,
        target: &mut Framebuffer,
    ) -> Result<Frame, RenderError> {
        let (w, h) = (target.width(), target.height());
        let mut ctx = FrameCtx::new(scene, camera, settings, w, h)?;
        ctx.front_clockwise = state.front_clockwise;
        let order: Vec<usize> = (0..scene.items.len()).collect();
        vertex::run(
            &ctx,
            self.workers,
            &[],
            &mut self.proj,
            &mut self.clip,
            &mut self.vary,
        );
        setup::run(
            &ctx,
            self.workers,
            &self.proj,
            &self.clip,
            &self.vary,
            &order,
            order.len(),
            &[],
            &mut self.chunks,
        )?;
        let mut strips = Strip::split(target, STRIP_ROWS);
        let (ctx, chunks) = (&ctx, &self.chunks);
        self.workers.for_each(&mut strips, |s| {
            forward::forward_pass(ctx, chunks, s, state);
        });
        Ok(frame_report(ctx, chunks, &strips))
    }
}

/// Raster and shade one strip: the z-buffer pass (into the strip's depth) records the front
/// triangle of every pixel, the shading pass shades each pixel once.
fn draw_strip(ctx: &FrameCtx<'_>, chunks: &[ChunkOut], s: &mut Strip<'_>) {
    STRIP_SCRATCH.with_borrow_mut(|(ids, sorted)| {
        ids.clear();
        ids.resize(s.depth.len(), NO_FACE);
        let depth = std::mem::take(&mut s.depth);
        depth.fill(1.0);
        raster::depth_pass(ctx, chunks, s, depth, ids, sorted);
        s.depth = depth;
        shade::shade_pass(ctx, chunks, s, ids);
    });
}

/// The counts of the chunks and strips and the clipped triangles of the frame.
fn frame_report(ctx: &FrameCtx<'_>, chunks: &[ChunkOut], strips: &[Strip<'_>]) -> Frame {
    let mut stats = FrameStats::default();
    let mut clipped = Vec::new();
    for c in chunks {
        stats.add(&c.stats);
        clipped.extend(c.clipped.iter().cloned());
    }
    for s in strips {
        stats.add(&s.stats);
    }
    clipped.truncate(4096);
    Frame {
        stats,
        clipped,
        face_base: ctx.face_base.clone(),
    }
}

/// Renders one mesh with one model matrix and a white point light into a new RGBA8
/// framebuffer: the small entry point for panels (a Phong sphere, an RGB cube).
pub fn render_mesh(
    mesh: &Mesh,
    world_from_model: DMat4,
    light: Light,
    camera: &Camera,
    settings: &RenderSettings,
    width: u32,
    height: u32,
) -> Result<Framebuffer, RenderError> {
    let mut fb = Framebuffer::new(width, height)?;
    let scene = Scene::single(mesh.clone(), world_from_model, light);
    Renderer::new(Workers::new(0)).render(&scene, camera, settings, &mut fb)?;
    Ok(fb)
}
