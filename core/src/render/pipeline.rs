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

// The lighting helpers are forced inline so the batch kernel vectorises and the scalar and
// batch paths compile to the same operations; whole exponents are compared exactly on purpose.
#![allow(clippy::inline_always, clippy::float_cmp)]

use super::mesh::{Material, Mesh};
use super::transform::{self, TransformError, ViewFrame};
use glam::{DMat4, DVec3, Mat3, Mat4, Vec3, Vec4};
use serde::{Deserialize, Serialize};

/// The largest width or height of a framebuffer.
pub const MAX_SIZE: u32 = 16384;
/// The most draw items of one scene.
pub const MAX_ITEMS: usize = 2048;
/// The most triangles of one scene.
pub const MAX_SCENE_TRIANGLES: usize = 1 << 27;
/// Sub-pixel precision: vertices are snapped to `1/SUBPIXEL` of a pixel.
pub const SUBPIXEL: i32 = 256;
/// Rows per strip of the parallel rasteriser.
const STRIP_ROWS: u32 = 16;
/// No triangle covers this pixel.
pub const NO_FACE: u32 = u32::MAX;

// ---------------------------------------------------------------------------------------------
// Workers

/// The one threading abstraction: a fixed number of workers, or a single thread (always on
/// targets without threads). Work items go one at a time to a thread pool kept for the whole
/// program ([`Workers::for_each`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Workers {
    threads: usize,
}

impl Workers {
    /// `threads` workers; 0 means one per available core.
    pub fn new(threads: usize) -> Self {
        let threads = if threads == 0 {
            std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
        } else {
            threads
        };
        Self {
            threads: threads.clamp(1, 256),
        }
    }

    /// Everything on the calling thread.
    pub fn single() -> Self {
        Self { threads: 1 }
    }

    /// The number of workers.
    pub fn threads(&self) -> usize {
        self.threads
    }

    /// Calls `f` once for every item. With one worker (or one item) it runs on the calling
    /// thread; otherwise the items go one by one to a pool of `threads` threads that lives as
    /// long as the program (so the workers' caches and scratch buffers stay warm from frame to
    /// frame). If the pool cannot be started, the calling thread does the work.
    ///
    /// Without the `parallel` feature the calling thread does all the work.
    pub fn for_each<T: Send>(&self, items: &mut [T], f: impl Fn(&mut T) + Sync) {
        #[cfg(feature = "parallel")]
        {
            use rayon::prelude::*;
            if self.threads > 1
                && items.len() > 1
                && let Some(pool) = pool(self.threads)
            {
                let f = &f;
                pool.install(|| items.par_iter_mut().with_max_len(1).for_each(f));
                return;
            }
        }
        items.iter_mut().for_each(f);
    }
}

/// The thread pool with `threads` threads, started on first use.
#[cfg(feature = "parallel")]
fn pool(threads: usize) -> Option<std::sync::Arc<rayon::ThreadPool>> {
    use std::sync::Mutex;
    static POOLS: Mutex<Vec<(usize, std::sync::Arc<rayon::ThreadPool>)>> = Mutex::new(Vec::new());
    let mut pools = POOLS.lock().ok()?;
    if let Some((_, p)) = pools.iter().find(|(n, _)| *n == threads) {
        return Some(p.clone());
    }
    let p = std::sync::Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("cg-render-{i}"))
            .build()
            .ok()?,
    );
    pools.push((threads, p.clone()));
    Some(p)
}

// ---------------------------------------------------------------------------------------------
// Scene description

/// The projection of a camera.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum Projection {
    /// Perspective `T_P` with a vertical field of view (radians); the aspect is W/H.
    Perspective {
        /// Vertical field of view in radians.
        fovy: f64,
    },
    /// Orthographic `T_O` with a view volume of this height (width = height·W/H).
    Orthographic {
        /// Height of the view volume in world units.
        height: f64,
    },
}

/// A camera: position, orientation, projection and the near and far distances.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    /// The eye `V`.
    pub eye: DVec3,
    /// The point looked at.
    pub target: DVec3,
    /// Roughly up.
    pub up: DVec3,
    /// Perspective or orthographic.
    pub projection: Projection,
    /// Distance of the near plane (`> 0`).
    pub near: f64,
    /// Distance of the far plane (`> near`).
    pub far: f64,
}

impl Default for Camera {
    /// The bench camera at distance 3.6: eye (0, 0, 3.6) looking along −z, fovy 0.8 rad,
    /// near 0.1, far 10.
    fn default() -> Self {
        Self {
            eye: DVec3::new(0.0, 0.0, 3.6),
            target: DVec3::ZERO,
            up: DVec3::Y,
            projection: Projection::Perspective { fovy: 0.8 },
            near: 0.1,
            far: 10.0,
        }
    }
}

impl Camera {
    /// The camera's frame (look-at).
    pub fn frame(&self) -> Result<ViewFrame, TransformError> {
        ViewFrame::look_at(self.eye, self.target, self.up)
    }

    /// `T_V`, `view_from_world`.
    pub fn view_from_world(&self) -> Result<DMat4, TransformError> {
        Ok(self.frame()?.view_from_world())
    }

    /// The projection in the course's form for `aspect = W/H`: `T_P` with
    /// `h = 2n·tan(fovy/2)`, `b = aspect·h`, or `T_O` for the box
    /// `[−b/2, b/2] × [−h/2, h/2] × [−f, −n]`.
    pub fn clip_from_view(&self, aspect: f64) -> Result<DMat4, TransformError> {
        match self.projection {
            Projection::Perspective { fovy } => {
                let (b, h) = transform::window_from_fov(fovy, aspect, self.near)?;
                transform::perspective_course(b, h, self.near, self.far)
            }
            Projection::Orthographic { height } => {
                if !(height > 0.0 && height.is_finite()) {
                    return Err(TransformError::EmptyVolume("height"));
                }
                if self.near <= 0.0 {
                    return Err(TransformError::NearNotPositive(self.near));
                }
                if self.near >= self.far || !self.far.is_finite() {
                    return Err(TransformError::NearNotBeforeFar {
                        near: self.near,
                        far: self.far,
                    });
                }
                let b = height * aspect;
                transform::orthographic_course(
                    [-b / 2.0, b / 2.0],
                    [-height / 2.0, height / 2.0],
                    [-self.far, -self.near],
                )
            }
        }
    }
}

/// A light source (SYLLABUS 3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum LightKind {
    /// Light from a point.
    Point {
        /// Position in world coordinates.
        position: Vec3,
    },
    /// Parallel light travelling along `direction`.
    Directional {
        /// The direction the light travels (from the light towards the scene).
        direction: Vec3,
    },
    /// A spot: `(d̂₀·d̂)^exponent` inside the cone `angle(d̂₀, d̂) < cutoff`, else 0, with `d̂`
    /// the direction from the light to the point.
    Spot {
        /// Position in world coordinates.
        position: Vec3,
        /// The axis `d₀` of the cone.
        direction: Vec3,
        /// Half opening angle in radians.
        cutoff: f32,
        /// The exponent of the spot factor.
        exponent: f32,
    },
}

/// A light with its ambient, diffuse and specular intensities `L_a`, `L_d`, `L_s`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Light {
    /// Where the light comes from.
    pub kind: LightKind,
    /// `L_a`.
    pub ambient: Vec3,
    /// `L_d`.
    pub diffuse: Vec3,
    /// `L_s`.
    pub specular: Vec3,
}

impl Light {
    /// A white point light with `L_a = L_d = L_s = 1`.
    pub fn white_point(position: Vec3) -> Self {
        Self {
            kind: LightKind::Point { position },
            ambient: Vec3::ONE,
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
        }
    }
}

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

impl RenderError {
    /// The error as a catalogue message (the English text is the `Display` text).
    pub fn message(&self) -> crate::Message {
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

// ---------------------------------------------------------------------------------------------
// Framebuffer

/// Colour (RGBA8, row 0 at the top) and depth of one image, plus the face seen at each pixel.
#[derive(Debug, Clone, PartialEq)]
pub struct Framebuffer {
    width: u32,
    height: u32,
    /// RGBA8 colours, `4·width·height` bytes, row by row from the top.
    pub colour: Vec<u8>,
    /// Depth in [0, 1] per pixel (1.0 where nothing was drawn).
    pub depth: Vec<f32>,
    /// The scene face (see [`Frame::face_origin`]) seen at each pixel, or [`NO_FACE`].
    pub face: Vec<u32>,
}

impl Framebuffer {
    /// A framebuffer of `width × height`; both must be 1..=[`MAX_SIZE`]. Its memory is
    /// allocated fallibly: when it cannot be had, [`RenderError::OutOfMemory`].
    pub fn new(width: u32, height: u32) -> Result<Self, RenderError> {
        if width == 0 || height == 0 {
            return Err(RenderError::EmptyViewport { width, height });
        }
        if width > MAX_SIZE || height > MAX_SIZE {
            return Err(RenderError::ViewportTooLarge { width, height });
        }
        let n = width as usize * height as usize;
        // Allocated fallibly: a large image where memory is short is an error, not an abort.
        let bytes = (n as u64) * (4 + 4 + 4);
        let oom = |_| RenderError::OutOfMemory { bytes };
        let mut colour = Vec::new();
        colour.try_reserve_exact(4 * n).map_err(oom)?;
        colour.resize(4 * n, 0);
        let mut depth = Vec::new();
        depth.try_reserve_exact(n).map_err(oom)?;
        depth.resize(n, 1.0);
        let mut face = Vec::new();
        face.try_reserve_exact(n).map_err(oom)?;
        face.resize(n, NO_FACE);
        Ok(Self {
            width,
            height,
            colour,
            depth,
            face,
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The colour at pixel `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = 4 * (y as usize * self.width as usize + x as usize);
        Some([
            self.colour[i],
            self.colour[i + 1],
            self.colour[i + 2],
            self.colour[i + 3],
        ])
    }
}

/// Double buffering: the pipeline draws into the back buffer while the front one is shown;
/// [`SwapChain::swap`] exchanges them.
#[derive(Debug, Clone, PartialEq)]
pub struct SwapChain {
    front: Framebuffer,
    back: Framebuffer,
}

impl SwapChain {
    /// Two framebuffers of `width × height`.
    pub fn new(width: u32, height: u32) -> Result<Self, RenderError> {
        Ok(Self {
            front: Framebuffer::new(width, height)?,
            back: Framebuffer::new(width, height)?,
        })
    }

    /// The buffer being shown.
    pub fn front(&self) -> &Framebuffer {
        &self.front
    }

    /// The buffer being drawn.
    pub fn back_mut(&mut self) -> &mut Framebuffer {
        &mut self.back
    }

    /// Shows the back buffer.
    pub fn swap(&mut self) {
        std::mem::swap(&mut self.front, &mut self.back);
    }
}

// ---------------------------------------------------------------------------------------------
// Frame results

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
    fn add(&mut self, o: &FrameStats) {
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

// ---------------------------------------------------------------------------------------------
// Per-frame constants

/// A material as the shaders use it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ShadeMaterial {
    pub(crate) ambient: Vec3,
    pub(crate) diffuse: Vec3,
    pub(crate) specular: Vec3,
    pub(crate) shininess: f32,
}

impl From<&Material> for ShadeMaterial {
    fn from(m: &Material) -> Self {
        Self {
            ambient: m.ambient,
            diffuse: m.diffuse,
            specular: m.specular,
            shininess: m.shininess,
        }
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
    pub(crate) background: [u8; 4],
}

impl<'a> FrameCtx<'a> {
    pub(crate) fn new(
        scene: &'a Scene,
        camera: &Camera,
        settings: &RenderSettings,
        width: u32,
        height: u32,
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
        let clip_from_view = camera.clip_from_view(f64::from(width) / f64::from(height))?;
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
        for mesh in &scene.meshes {
            material_base.push(materials.len() as u32);
            materials.extend(mesh.materials.iter().map(ShadeMaterial::from));
            if mesh.materials.is_empty() {
                materials.push(ShadeMaterial::from(&Material::default()));
            }
        }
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
            background: to_rgba8(settings.background),
        })
    }

    pub(crate) fn material(&self, mesh: usize, local: u32) -> &ShadeMaterial {
        let i = self.material_base[mesh] + local;
        &self.materials[(i as usize).min(self.materials.len() - 1)]
    }
}

/// Converts a colour in [0, 1] to RGBA8 (clamped, rounded, opaque).
pub fn to_rgba8(c: Vec3) -> [u8; 4] {
    [channel(c.x), channel(c.y), channel(c.z), 255]
}

/// One channel in [0, 1] to 0–255; NaN gives 0 (the cast saturates and maps NaN to 0).
#[inline(always)]
fn channel(x: f32) -> u8 {
    // Through i32: the saturating float-to-i32 cast vectorises, the one to u8 does not. The
    // value is in [0.5, 255.5] (or NaN, which both casts map to 0), so the result is the same.
    (x.clamp(0.0, 1.0) * 255.0 + 0.5) as i32 as u8
}

/// [`channel`] widened to `u32`, for packing pixels four bytes at a time.
#[inline(always)]
// Not `clamp`: it keeps NaN, which the bit trick below must not see.
#[allow(clippy::manual_clamp)]
fn channel32(x: f32) -> u32 {
    const MAGIC: f32 = 8_388_608.0;
    // `max` and `min` take the number when one side is NaN, so NaN becomes 0 as in `channel`.
    let y = x.max(0.0).min(1.0) * 255.0 + 0.5;
    // trunc(y) for y in [0.5, 255.5] without the saturating cast, which does not vectorise:
    // y + 2^23 lies in [2^23, 2^24), where the spacing is 1, so the sum is y rounded to the
    // nearest integer, whose value sits in the low mantissa bits; one less where that
    // rounded up. Every step is exact.
    let t = y + MAGIC;
    let rounded = t.to_bits().wrapping_sub(MAGIC.to_bits());
    rounded.wrapping_sub(u32::from(t - MAGIC > y))
}

// ---------------------------------------------------------------------------------------------
// Lighting

/// The terms of one light at one point, for the traces.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LightTerms {
    /// `n̂`, the unit normal.
    pub n: Vec3,
    /// `l̂`, from the point to the light.
    pub l: Vec3,
    /// `v̂`, from the point to the viewer.
    pub v: Vec3,
    /// `r̂_v = 2(n̂·v̂)n̂ − v̂` (Phong) or the half vector `ĥ` (Blinn–Phong).
    pub r_or_h: Vec3,
    /// `n̂·l̂`.
    pub n_dot_l: f32,
    /// `l̂·r̂_v` (Phong) or `n̂·ĥ` (Blinn–Phong).
    pub spec_dot: f32,
    /// The spot factor (1 for point and directional lights).
    pub spot: f32,
    /// `I_a = k_a * L_a` (times the spot factor).
    pub ambient: Vec3,
    /// `I_d = max(n̂·l̂, 0) k_d * L_d`.
    pub diffuse: Vec3,
    /// `I_s = max(…, 0)^n k_s * L_s`.
    pub specular: Vec3,
}

/// Receives the lighting terms; the renderer uses [`NoRecord`], the traces keep them.
pub(crate) trait Recorder {
    fn light(&mut self, terms: &LightTerms);
}

/// Keeps nothing.
pub(crate) struct NoRecord;

impl Recorder for NoRecord {
    #[inline]
    fn light(&mut self, _: &LightTerms) {}
}

impl Recorder for Vec<LightTerms> {
    fn light(&mut self, terms: &LightTerms) {
        self.push(*terms);
    }
}

/// `x^n`; whole exponents by repeated squaring (exact in the same way on every platform).
#[inline]
pub(crate) fn power(x: f32, n: f32) -> f32 {
    if n == n.trunc() && (0.0..=4096.0).contains(&n) {
        let mut e = n as u32;
        let mut base = x;
        let mut acc = 1.0;
        while e > 0 {
            if e & 1 == 1 {
                acc *= base;
            }
            base *= base;
            e >>= 1;
        }
        acc
    } else {
        x.powf(n)
    }
}

/// `v/|v|`, or zero where that is not finite (as glam's `normalize_or_zero`).
#[inline(always)]
fn nrm3(x: f32, y: f32, z: f32) -> (f32, f32, f32) {
    let rcp = 1.0 / (x * x + y * y + z * z).sqrt();
    // `&`, not `&&`: no branch, so the batch loops vectorise (selects per lane).
    #[allow(clippy::needless_bitwise_bool)]
    let ok = rcp.is_finite() & (rcp > 0.0);
    (
        if ok { x * rcp } else { 0.0 },
        if ok { y * rcp } else { 0.0 },
        if ok { z * rcp } else { 0.0 },
    )
}

#[inline(always)]
fn unit(v: Vec3) -> Vec3 {
    let (x, y, z) = nrm3(v.x, v.y, v.z);
    Vec3::new(x, y, z)
}

#[inline(always)]
fn dot3(a: Vec3, b: Vec3) -> f32 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// The spot factor `(d̂₀·d̂)^e` inside the cone, else 0.
#[inline(always)]
fn spot_factor(cos: f32, cos_cutoff: f32, exponent: f32) -> f32 {
    if cos > cos_cutoff {
        power(cos, exponent)
    } else {
        0.0
    }
}

/// The Phong (or Blinn–Phong) lighting of point `p` with normal `normal` in world
/// coordinates, summed over the lights, not clamped. Each term is computed as
/// `(k * L) * (factor · spot)`, in the same order as the batch kernel, so both give the same
/// bits.
#[inline(always)]
pub(crate) fn light_point<R: Recorder>(
    p: Vec3,
    normal: Vec3,
    eye: Vec3,
    mat: &ShadeMaterial,
    lights: &[Light],
    settings: &RenderSettings,
    rec: &mut R,
) -> Vec3 {
    let n = unit(normal);
    let v = unit(eye - p);
    let mut sum = Vec3::ZERO;
    for light in lights {
        let (l, spot) = match light.kind {
            LightKind::Point { position } => (unit(position - p), 1.0),
            LightKind::Directional { direction } => (unit(-direction), 1.0),
            LightKind::Spot {
                position,
                direction,
                cutoff,
                exponent,
            } => {
                let l = unit(position - p);
                let d0 = unit(direction);
                (l, spot_factor(-dot3(d0, l), cutoff.cos(), exponent))
            }
        };
        let n_dot_l = dot3(n, l);
        let (r_or_h, spec_dot) = match settings.reflection {
            Reflection::Phong => {
                let k = 2.0 * dot3(n, v);
                let r = Vec3::new(k * n.x - v.x, k * n.y - v.y, k * n.z - v.z);
                (r, dot3(l, r))
            }
            Reflection::BlinnPhong => {
                let h = unit(l + v);
                (h, dot3(n, h))
            }
        };
        let ambient = (mat.ambient * light.ambient) * spot;
        let diffuse = (mat.diffuse * light.diffuse) * (n_dot_l.max(0.0) * spot);
        let specular = if settings.specular_only_when_lit && n_dot_l <= 0.0 {
            Vec3::ZERO
        } else {
            (mat.specular * light.specular) * (power(spec_dot.max(0.0), mat.shininess) * spot)
        };
        rec.light(&LightTerms {
            n,
            l,
            v,
            r_or_h,
            n_dot_l,
            spec_dot,
            spot,
            ambient,
            diffuse,
            specular,
        });
        sum += (ambient + diffuse) + specular;
    }
    sum
}

/// Pixels lit together by [`light_batch`], as structure of arrays so the loops vectorise.
pub(crate) const BATCH: usize = 128;

pub(crate) struct Batch {
    pub(crate) n: usize,
    pub(crate) material: u32,
    /// Runs of consecutive pixels in the order they were found, written when the batch is
    /// flushed: `(first pixel, first lane, length)`; lane [`BACKGROUND_RUN`] for a run of
    /// background pixels.
    runs: [(u32, u32, u32); RUNS],
    n_runs: usize,
    /// The planes' values per lane (`1/w`, position/w, normal/w), with `PAD` spare lanes so
    /// that runs are written in whole blocks of `PAD` lanes.
    pub(crate) q: [f32; LANES],
    pub(crate) p: [[f32; LANES]; 3],
    pub(crate) nrm: [[f32; LANES]; 3],
    pub(crate) out: [[f32; BATCH]; 3],
}

/// Lanes written at once by [`Batch::push_run`] (a run's last block may spill into the
/// following lanes, which the next run overwrites or nothing reads).
const PAD: usize = 8;
const LANES: usize = BATCH + PAD;
/// Runs a batch holds (pixel runs use a lane or more; background runs use none).
const RUNS: usize = 2 * BATCH;
/// The lane of a background run.
const BACKGROUND_RUN: u32 = u32::MAX;

/// `0, 1, 2, …` as `f32` (exact).
const IOTA: [f32; LANES] = {
    let mut a = [0.0; LANES];
    let mut i = 0;
    while i < LANES {
        #[allow(clippy::cast_precision_loss)]
        {
            a[i] = i as f32;
        }
        i += 1;
    }
    a
};

impl Batch {
    pub(crate) fn new() -> Self {
        Self {
            n: 0,
            material: u32::MAX,
            runs: [(0, 0, 0); RUNS],
            n_runs: 0,
            q: [1.0; LANES],
            p: [[0.0; LANES]; 3],
            nrm: [[0.0; LANES]; 3],
            out: [[0.0; BATCH]; 3],
        }
    }

    /// Room left in the batch.
    #[inline]
    pub(crate) fn room(&self) -> usize {
        BATCH - self.n
    }

    /// Whether the run list is full (flush before adding a run).
    #[inline]
    fn runs_full(&self) -> bool {
        self.n_runs == RUNS
    }

    /// Adds a run of `len` background pixels from pixel index `target`.
    #[inline]
    fn push_background(&mut self, target: u32, len: usize) {
        #[allow(clippy::cast_possible_truncation)]
        {
            self.runs[self.n_runs] = (target, BACKGROUND_RUN, len as u32);
        }
        self.n_runs += 1;
    }

    /// Adds `len ≤ room()` consecutive pixels of one triangle on one row, the first at pixel
    /// index `target` and column offset `dx0` from the triangle's corner, given the row part
    /// `row[c] = a + b_y·dy` of each plane ([`RowPlanes`]). Each lane gets the planes' values
    /// (still divided by w) by the same operations as [`eval_plane`], so the same bits; the
    /// loops run over whole lanes and vectorise.
    #[inline]
    pub(crate) fn push_run(&mut self, target: u32, row: &RowPlanes, dx0: i32, len: usize) {
        let n = self.n;
        #[allow(clippy::cast_possible_truncation)]
        {
            self.runs[self.n_runs] = (target, n as u32, len as u32);
        }
        self.n_runs += 1;
        // `(dx0 + k) as f32` as the sum of two exact integers in f32: the same value.
        #[allow(clippy::cast_precision_loss)]
        let x0 = dx0 as f32;
        let [p0, p1, p2] = &mut self.p;
        let [n0, n1, n2] = &mut self.nrm;
        let mut planes = [&mut self.q, p0, p1, p2, n0, n1, n2];
        for o in (0..len).step_by(PAD) {
            let k = &IOTA[o..o + PAD];
            for (c, dst) in planes.iter_mut().enumerate() {
                let (a, b) = (row.base[c], row.bx[c]);
                for (d, &k) in dst[n + o..n + o + PAD].iter_mut().zip(k) {
                    *d = a + b * (x0 + k);
                }
            }
        }
        self.n += len;
    }
}

/// The attribute planes of one triangle on one row: `a + b_y·dy` computed once for the run of
/// pixels of the triangle on that row, and `b_x`.
#[derive(Clone, Copy)]
pub(crate) struct RowPlanes {
    base: [f32; 7],
    bx: [f32; 7],
}

impl RowPlanes {
    #[inline]
    pub(crate) fn new(pl: &AttrPlanes, dy: f32) -> Self {
        Self {
            base: pl.map(|p| p[0] + p[2] * dy),
            bx: pl.map(|p| p[1]),
        }
    }
}

/// [`light_point`] for a batch of pixels: the same operations in the same order, lane by lane.
///
/// Compiled twice with the `simd` feature: for the baseline x86-64 (SSE2, four lanes per
/// instruction) and with AVX2 (eight lanes), chosen once at run time by the CPU's features
/// (`multiversion`); without the feature only the baseline. The
/// operations are the same IEEE operations either way (Rust never fuses a multiply and an add
/// on its own), so both give the same bits; a test compares them.
#[cfg_attr(
    feature = "simd",
    multiversion::multiversion(targets("x86_64+avx+avx2"))
)]
pub(crate) fn light_batch(
    b: &mut Batch,
    eye: Vec3,
    mat: &ShadeMaterial,
    lights: &[Light],
    settings: &RenderSettings,
) {
    light_batch_body(b, eye, mat, lights, settings);
}

/// Which version of the Phong batch kernel (`light_batch`) runs on this CPU: `"avx2"` or
/// `"baseline"` (the same bits either way), for benchmark reports.
pub fn lighting_kernel() -> &'static str {
    #[cfg(all(feature = "simd", target_arch = "x86_64"))]
    {
        if std::arch::is_x86_feature_detected!("avx") && std::arch::is_x86_feature_detected!("avx2")
        {
            return "avx2";
        }
    }
    "baseline"
}

/// The body of [`light_batch`], inlined into each of its versions.
#[inline(always)]
fn light_batch_body(
    b: &mut Batch,
    eye: Vec3,
    mat: &ShadeMaterial,
    lights: &[Light],
    settings: &RenderSettings,
) {
    let mut nx = [0f32; BATCH];
    let mut ny = [0f32; BATCH];
    let mut nz = [0f32; BATCH];
    let mut vx = [0f32; BATCH];
    let mut vy = [0f32; BATCH];
    let mut vz = [0f32; BATCH];
    for i in 0..BATCH {
        let rq = 1.0 / b.q[i];
        for c in 0..3 {
            b.p[c][i] *= rq;
        }
        (nx[i], ny[i], nz[i]) = nrm3(b.nrm[0][i] * rq, b.nrm[1][i] * rq, b.nrm[2][i] * rq);
        (vx[i], vy[i], vz[i]) = nrm3(eye.x - b.p[0][i], eye.y - b.p[1][i], eye.z - b.p[2][i]);
    }
    b.out = [[0.0; BATCH]; 3];
    let mut ndl = [0f32; BATCH];
    let mut sd = [0f32; BATCH];
    let mut spot = [1f32; BATCH];
    for light in lights {
        let mut lx = [0f32; BATCH];
        let mut ly = [0f32; BATCH];
        let mut lz = [0f32; BATCH];
        match light.kind {
            LightKind::Point { position } => {
                for i in 0..BATCH {
                    (lx[i], ly[i], lz[i]) = nrm3(
                        position.x - b.p[0][i],
                        position.y - b.p[1][i],
                        position.z - b.p[2][i],
                    );
                }
                spot = [1.0; BATCH];
            }
            LightKind::Directional { direction } => {
                let l = unit(-direction);
                lx = [l.x; BATCH];
                ly = [l.y; BATCH];
                lz = [l.z; BATCH];
                spot = [1.0; BATCH];
            }
            LightKind::Spot {
                position,
                direction,
                cutoff,
                exponent,
            } => {
                let d0 = unit(direction);
                let cc = cutoff.cos();
                for i in 0..BATCH {
                    (lx[i], ly[i], lz[i]) = nrm3(
                        position.x - b.p[0][i],
                        position.y - b.p[1][i],
                        position.z - b.p[2][i],
                    );
                    let cos = -(d0.x * lx[i] + d0.y * ly[i] + d0.z * lz[i]);
                    spot[i] = spot_factor(cos, cc, exponent);
                }
            }
        }
        match settings.reflection {
            Reflection::Phong => {
                for i in 0..BATCH {
                    ndl[i] = nx[i] * lx[i] + ny[i] * ly[i] + nz[i] * lz[i];
                    let k = 2.0 * (nx[i] * vx[i] + ny[i] * vy[i] + nz[i] * vz[i]);
                    let (rx, ry, rz) = (k * nx[i] - vx[i], k * ny[i] - vy[i], k * nz[i] - vz[i]);
                    sd[i] = (lx[i] * rx + ly[i] * ry + lz[i] * rz).max(0.0);
                }
            }
            Reflection::BlinnPhong => {
                for i in 0..BATCH {
                    ndl[i] = nx[i] * lx[i] + ny[i] * ly[i] + nz[i] * lz[i];
                    let (hx, hy, hz) = nrm3(lx[i] + vx[i], ly[i] + vy[i], lz[i] + vz[i]);
                    sd[i] = (nx[i] * hx + ny[i] * hy + nz[i] * hz).max(0.0);
                }
            }
        }
        // power(sd, n) lane by lane, with the same squarings as the scalar version.
        let shin = mat.shininess;
        if shin == shin.trunc() && (0.0..=4096.0).contains(&shin) {
            // Eight lanes at a time, kept in registers through all the squarings.
            for block in sd.chunks_exact_mut(8) {
                let mut x = [0f32; 8];
                x.copy_from_slice(block);
                let mut acc = [1f32; 8];
                let mut e = shin as u32;
                while e > 0 {
                    if e & 1 == 1 {
                        for j in 0..8 {
                            acc[j] *= x[j];
                        }
                    }
                    for v in &mut x {
                        *v *= *v;
                    }
                    e >>= 1;
                }
                block.copy_from_slice(&acc);
            }
        } else {
            for s in &mut sd {
                *s = s.powf(shin);
            }
        }
        let ka = mat.ambient * light.ambient;
        let kd = mat.diffuse * light.diffuse;
        let ks = mat.specular * light.specular;
        let only_lit = settings.specular_only_when_lit;
        for i in 0..BATCH {
            let s = spot[i];
            let fd = ndl[i].max(0.0) * s;
            let fs = if only_lit && ndl[i] <= 0.0 {
                0.0
            } else {
                sd[i] * s
            };
            b.out[0][i] += (ka.x * s + kd.x * fd) + ks.x * fs;
            b.out[1][i] += (ka.y * s + kd.y * fd) + ks.y * fs;
            b.out[2][i] += (ka.z * s + kd.z * fd) + ks.z * fs;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Vertex stage

/// A vertex after the vertex stage: clip coordinates, its outcode, and (when inside) its
/// snapped raster position.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Projected {
    pub(crate) clip: Vec4,
    /// Bit k set when plane k (`w+x, w−x, w+y, w−y, w+z, w−z`) is negative; bit 6: non-finite.
    pub(crate) outcode: u8,
    pub(crate) raster: RasterVertex,
}

/// A vertex on screen: snapped position (1/256 pixel), depth in [0, 1] and `1/w`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct RasterVertex {
    pub(crate) x: i32,
    pub(crate) y: i32,
    pub(crate) z: f32,
    pub(crate) inv_w: f32,
}

/// The values interpolated across a triangle.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Varying {
    /// Position in world coordinates.
    pub world: Vec3,
    /// Normal in world coordinates (unit at the vertices).
    pub normal: Vec3,
    /// Colour from per-vertex lighting (Gouraud) or the material's `k_d`.
    pub colour: Vec3,
}

const NON_FINITE: u8 = 1 << 6;

/// The names of the clipping planes, in outcode bit order.
pub const PLANE_NAMES: [&str; 6] = ["w+x", "w−x", "w+y", "w−y", "w+z", "w−z"];

#[inline]
pub(crate) fn plane_distances(c: Vec4) -> [f32; 6] {
    [
        c.w + c.x,
        c.w - c.x,
        c.w + c.y,
        c.w - c.y,
        c.w + c.z,
        c.w - c.z,
    ]
}

#[inline]
pub(crate) fn outcode(c: Vec4) -> u8 {
    if !c.is_finite() {
        return NON_FINITE;
    }
    let d = plane_distances(c);
    let mut code = 0u8;
    for (k, dk) in d.iter().enumerate() {
        if *dk < 0.0 {
            code |= 1 << k;
        }
    }
    code
}

/// The divide and window-to-viewport of a clip-space point inside the frustum.
#[inline]
pub(crate) fn to_raster(c: Vec4, width: u32, height: u32) -> RasterVertex {
    let inv_w = 1.0 / c.w;
    let ndc = c.truncate() * inv_w;
    let xr = (ndc.x + 1.0) * 0.5 * width as f32;
    let yr = (1.0 - ndc.y) * 0.5 * height as f32;
    let s = SUBPIXEL as f32;
    // Clipping keeps points inside; the clamp only guards rounding at the border.
    let lim_x = (width as f32 + 1.0) * s;
    let lim_y = (height as f32 + 1.0) * s;
    RasterVertex {
        x: (xr * s).round().clamp(-s, lim_x) as i32,
        y: (yr * s).round().clamp(-s, lim_y) as i32,
        z: ((ndc.z + 1.0) * 0.5).clamp(0.0, 1.0),
        inv_w,
    }
}

/// The vertex stage of one vertex.
#[inline]
pub(crate) fn vertex_stage(
    ctx: &FrameCtx<'_>,
    item: usize,
    mesh: &Mesh,
    v: usize,
) -> (Projected, Varying) {
    let m = &ctx.items[item];
    let p = mesh.positions[v];
    let clip = m.clip_from_model * p.extend(1.0);
    let world = m.world_from_model.transform_point3(p);
    let normal = (m.normal * mesh.normals[v]).normalize_or_zero();
    let code = outcode(clip);
    let raster = if code == 0 {
        to_raster(clip, ctx.width, ctx.height)
    } else {
        RasterVertex::default()
    };
    let mat_local = mesh.vertex_material.get(v).copied().unwrap_or(0);
    let mat = ctx.material(ctx.scene.items[item].mesh, mat_local);
    let colour = if ctx.settings.shading == Shading::VertexColour {
        mesh.colours.get(v).copied().unwrap_or(mat.diffuse)
    } else if ctx.settings.shading == Shading::Gouraud {
        light_point(
            world,
            normal,
            ctx.eye,
            mat,
            &ctx.scene.lights,
            &ctx.settings,
            &mut NoRecord,
        )
    } else {
        mat.diffuse
    };
    (
        Projected {
            clip,
            outcode: code,
            raster,
        },
        Varying {
            world,
            normal,
            colour,
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Clipping

/// A vertex during clipping.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct ClipVertex {
    pub(crate) clip: Vec4,
    pub(crate) vary: Varying,
}

fn lerp_vertex(a: &ClipVertex, b: &ClipVertex, t: f32) -> ClipVertex {
    ClipVertex {
        clip: a.clip + (b.clip - a.clip) * t,
        vary: Varying {
            world: a.vary.world + (b.vary.world - a.vary.world) * t,
            normal: a.vary.normal + (b.vary.normal - a.vary.normal) * t,
            colour: a.vary.colour + (b.vary.colour - a.vary.colour) * t,
        },
    }
}

/// The most vertices a triangle clipped by six planes can have.
pub(crate) const MAX_CLIPPED: usize = 9;

/// Sutherland–Hodgman against the planes in `planes` (outcode bits), in homogeneous
/// coordinates. Returns the number of vertices left in `poly`.
pub(crate) fn clip_polygon(
    poly: &mut [ClipVertex; MAX_CLIPPED],
    mut n: usize,
    planes: u8,
) -> usize {
    let mut out = [ClipVertex::default(); MAX_CLIPPED];
    for k in 0..6 {
        if planes & (1 << k) == 0 || n == 0 {
            continue;
        }
        let d = |v: &ClipVertex| plane_distances(v.clip)[k];
        let mut m = 0;
        for i in 0..n {
            let s = &poly[i];
            let e = &poly[(i + 1) % n];
            let (ds, de) = (d(s), d(e));
            let (s_in, e_in) = (ds >= 0.0, de >= 0.0);
            if s_in != e_in && m < MAX_CLIPPED {
                // Always from the inside vertex towards the outside one, so that a shared edge
                // is cut at the same point by both of its triangles.
                let (a, b, da, db) = if s_in { (s, e, ds, de) } else { (e, s, de, ds) };
                let t = da / (da - db);
                let mut p = lerp_vertex(a, b, t);
                // Put the new vertex exactly onto the plane.
                let c = &mut p.clip;
                match k {
                    0 => c.x = -c.w,
                    1 => c.x = c.w,
                    2 => c.y = -c.w,
                    3 => c.y = c.w,
                    4 => c.z = -c.w,
                    _ => c.z = c.w,
                }
                out[m] = p;
                m += 1;
            }
            if e_in && m < MAX_CLIPPED {
                out[m] = *e;
                m += 1;
            }
        }
        poly[..m].copy_from_slice(&out[..m]);
        n = m;
    }
    n
}

// ---------------------------------------------------------------------------------------------
// Triangle setup

/// An edge function `E(px, py) = a·px + b·py + c` over pixel indices, exact in integers, in
/// units of (1/256 pixel)²; `c` includes the top-left bias.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct EdgeFn {
    pub(crate) a: i64,
    pub(crate) b: i64,
    pub(crate) c: i64,
    /// 0 for a top or left edge, −1 otherwise (a sample on the edge is then outside).
    pub(crate) bias: i64,
}

impl EdgeFn {
    /// The edge from `p` to `q`, for a triangle that lies where the function is positive.
    fn new(p: (i64, i64), q: (i64, i64)) -> Self {
        let dx = q.0 - p.0;
        let dy = q.1 - p.1;
        let top_left = dy < 0 || (dy == 0 && dx > 0);
        let bias = if top_left { 0 } else { -1 };
        let s = i64::from(SUBPIXEL);
        let h = s / 2;
        // E(p) = dx·(y − p.y) − dy·(x − p.x) at the sample (256·px + 128, 256·py + 128).
        Self {
            a: -dy * s,
            b: dx * s,
            c: dx * (h - p.1) - dy * (h - p.0) + bias,
            bias,
        }
    }

    #[inline]
    pub(crate) fn at(&self, px: i64, py: i64) -> i64 {
        self.a * px + self.b * py + self.c
    }
}

/// A triangle ready for the rasteriser.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct SetupTri {
    /// Edge functions; edge i is opposite vertex i, so `λ_i = (E_i − bias_i)/area`.
    pub(crate) edges: [EdgeFn; 3],
    /// Pixel bounding box, inclusive, clamped to the framebuffer.
    pub(crate) x0: u16,
    pub(crate) x1: u16,
    pub(crate) y0: u16,
    pub(crate) y1: u16,
    pub(crate) inv_area: f32,
    pub(crate) z0: f32,
    pub(crate) kz1: f32,
    pub(crate) kz2: f32,
    pub(crate) inv_w: [f32; 3],
    /// The vertices' varyings: below `EXTRA` in the frame's vertex array, else in the chunk's
    /// extra list (`r − EXTRA`).
    pub(crate) refs: [u32; 3],
    /// The scene face.
    pub(crate) face: u32,
    /// Global material index.
    pub(crate) material: u32,
    /// The flat or unlit colour.
    pub(crate) flat: [u8; 4],
    /// Clockwise on screen (a back face; only drawn with culling off).
    pub(crate) back: bool,
}

pub(crate) const EXTRA: u32 = 1 << 31;

impl SetupTri {
    /// The biased edge values at a pixel; the sample is covered when all are `≥ 0`.
    #[inline]
    pub(crate) fn edge_values(&self, px: i64, py: i64) -> [i64; 3] {
        [
            self.edges[0].at(px, py),
            self.edges[1].at(px, py),
            self.edges[2].at(px, py),
        ]
    }

    /// Depth at a pixel from its biased edge values (affine on screen).
    #[inline]
    pub(crate) fn depth(&self, e: &[i64; 3]) -> f32 {
        self.z0 + e[1] as f32 * self.kz1 + e[2] as f32 * self.kz2
    }

    /// The offset of a pixel from the bounding-box corner, for the attribute planes.
    #[inline]
    pub(crate) fn offset(&self, px: u32, py: u32) -> (f32, f32) {
        (
            (px as i32 - i32::from(self.x0)) as f32,
            (py as i32 - i32::from(self.y0)) as f32,
        )
    }

    /// Screen barycentrics `λ` and perspective-correct weights `μ_i = (λ_i/w_i)/Σ λ_j/w_j`.
    #[inline]
    pub(crate) fn weights(&self, e: &[i64; 3]) -> ([f32; 3], [f32; 3]) {
        let l = [
            (e[0] - self.edges[0].bias) as f32 * self.inv_area,
            (e[1] - self.edges[1].bias) as f32 * self.inv_area,
            (e[2] - self.edges[2].bias) as f32 * self.inv_area,
        ];
        let q = [
            l[0] * self.inv_w[0],
            l[1] * self.inv_w[1],
            l[2] * self.inv_w[2],
        ];
        let s = q[0] + q[1] + q[2];
        let k = if s > 0.0 { 1.0 / s } else { 0.0 };
        (l, [q[0] * k, q[1] * k, q[2] * k])
    }
}

/// Affine functions on screen, relative to the triangle's bounding-box corner `(x0, y0)`:
/// plane 0 is `1/w`, planes 1–3 `world/w` (Phong) or `colour/w` (Gouraud), planes 4–6
/// `normal/w`. Each is `[a, b_x, b_y]`, evaluated as `(a + b_y·dy) + b_x·dx`.
pub(crate) type AttrPlanes = [[f32; 3]; 7];

/// Evaluates a plane at offset `(dx, dy)` from the corner.
#[inline(always)]
pub(crate) fn eval_plane(p: &[f32; 3], dx: f32, dy: f32) -> f32 {
    (p[0] + p[2] * dy) + p[1] * dx
}

/// The perspective-correct values at offset `(dx, dy)`: `(1/w, first, second)` with
/// `first = (world or colour)`, `second = normal`, each as `(S/w)·(1/(1/w))`.
#[inline(always)]
pub(crate) fn eval_attributes(pl: &AttrPlanes, dx: f32, dy: f32) -> (f32, Vec3, Vec3) {
    let q = eval_plane(&pl[0], dx, dy);
    let rq = 1.0 / q;
    let a = Vec3::new(
        eval_plane(&pl[1], dx, dy) * rq,
        eval_plane(&pl[2], dx, dy) * rq,
        eval_plane(&pl[3], dx, dy) * rq,
    );
    let b = Vec3::new(
        eval_plane(&pl[4], dx, dy) * rq,
        eval_plane(&pl[5], dx, dy) * rq,
        eval_plane(&pl[6], dx, dy) * rq,
    );
    (q, a, b)
}

/// The output of setting up one chunk of triangles.
#[derive(Debug, Default)]
pub(crate) struct ChunkOut {
    pub(crate) item: usize,
    pub(crate) start: usize,
    pub(crate) end: usize,
    pub(crate) tris: Vec<SetupTri>,
    /// Attribute planes of each triangle (Gouraud and Phong only), parallel to `tris`.
    pub(crate) planes: Vec<AttrPlanes>,
    pub(crate) extra: Vec<Varying>,
    /// For each strip, the indices into `tris` that touch it, in order.
    pub(crate) bins: Vec<Vec<u32>>,
    pub(crate) stats: FrameStats,
    pub(crate) clipped: Vec<ClippedTriangle>,
}

impl ChunkOut {
    pub(crate) fn reset(&mut self, strips: usize) {
        self.tris.clear();
        self.planes.clear();
        self.extra.clear();
        self.bins.resize_with(strips, Vec::new);
        for b in &mut self.bins {
            b.clear();
        }
        self.stats = FrameStats::default();
        self.clipped.clear();
    }
}

/// What the pixel trace learns about a triangle while it is set up.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub(crate) enum SetupFate {
    #[default]
    Drawn,
    NonFinite,
    Outside,
    Degenerate,
    Culled,
}

/// Sets up one triangle (index `t` of the item's mesh): rejection, clipping, divide,
/// culling, edge functions; pushes the resulting triangles onto `out`. Returns the fate of
/// the input triangle and whether it was clipped.
pub(crate) fn setup_triangle(
    ctx: &FrameCtx<'_>,
    item: usize,
    t: usize,
    proj: &[Projected],
    vary: &[Varying],
    out: &mut ChunkOut,
    strip_rows: u32,
) -> (SetupFate, bool) {
    let mesh_index = ctx.scene.items[item].mesh;
    let mesh = &ctx.scene.meshes[mesh_index];
    let base = ctx.vertex_base[item];
    let tri = mesh.triangles[t];
    let gi = tri.map(|i| base + i as usize);
    let p = gi.map(|i| &proj[i]);
    let face = ctx.face_base[item] + t as u32;
    let material = ctx.material_base[mesh_index] + mesh.face_material.get(t).copied().unwrap_or(0);
    out.stats.triangles += 1;
    let or = p[0].outcode | p[1].outcode | p[2].outcode;
    if or & NON_FINITE != 0 {
        out.stats.non_finite += 1;
        return (SetupFate::NonFinite, false);
    }
    if p[0].outcode & p[1].outcode & p[2].outcode != 0 {
        out.stats.outside += 1;
        return (SetupFate::Outside, false);
    }
    let flat = |ctx: &FrameCtx<'_>| -> [u8; 4] {
        let mat = &ctx.materials[(material as usize).min(ctx.materials.len() - 1)];
        match ctx.settings.shading {
            Shading::Flat => {
                let w = gi.map(|i| vary[i].world);
                let n = (w[1] - w[0]).cross(w[2] - w[0]);
                let centroid = (w[0] + w[1] + w[2]) / 3.0;
                to_rgba8(light_point(
                    centroid,
                    n,
                    ctx.eye,
                    mat,
                    &ctx.scene.lights,
                    &ctx.settings,
                    &mut NoRecord,
                ))
            }
            _ => to_rgba8(mat.diffuse),
        }
    };
    if or == 0 {
        let r = p.map(|q| q.raster);
        let refs = gi.map(|i| i as u32);
        let vs = gi.map(|i| &vary[i]);
        let fate = push_setup(ctx, r, vs, refs, face, material, &flat, out, strip_rows);
        return (fate, false);
    }
    // Clip in homogeneous coordinates.
    out.stats.clipped += 1;
    let mut poly = [ClipVertex::default(); MAX_CLIPPED];
    for k in 0..3 {
        poly[k] = ClipVertex {
            clip: p[k].clip,
            vary: vary[gi[k]],
        };
    }
    let n = clip_polygon(&mut poly, 3, or);
    if ctx.settings.record_clipping && out.clipped.len() < 4096 {
        out.clipped.push(ClippedTriangle {
            face,
            input: [p[0].clip, p[1].clip, p[2].clip],
            output: poly[..n].iter().map(|v| v.clip).collect(),
            planes: (0..6)
                .filter(|k| or & (1 << k) != 0)
                .map(|k| PLANE_NAMES[k].to_string())
                .collect(),
        });
    }
    if n < 3 {
        out.stats.outside += 1;
        return (SetupFate::Outside, true);
    }
    if poly[..n]
        .iter()
        .any(|v| v.clip.w.is_nan() || v.clip.w <= 1e-30)
    {
        out.stats.degenerate += 1;
        return (SetupFate::Degenerate, true);
    }
    // New vertices go to the chunk's extra list; the polygon is drawn as a fan.
    let first = out.extra.len() as u32 + EXTRA;
    let mut raster = [RasterVertex::default(); MAX_CLIPPED];
    for (r, v) in raster.iter_mut().zip(&poly[..n]) {
        *r = to_raster(v.clip, ctx.width, ctx.height);
    }
    out.extra.extend(poly[..n].iter().map(|v| v.vary));
    let mut any = SetupFate::Degenerate;
    let mut culled = 0;
    let before = out.stats;
    for j in 1..n - 1 {
        let refs = [first, first + j as u32, first + j as u32 + 1];
        match push_setup(
            ctx,
            [raster[0], raster[j], raster[j + 1]],
            [&poly[0].vary, &poly[j].vary, &poly[j + 1].vary],
            refs,
            face,
            material,
            &flat,
            out,
            strip_rows,
        ) {
            SetupFate::Drawn => any = SetupFate::Drawn,
            SetupFate::Culled => culled += 1,
            _ => {}
        }
    }
    // Count the input triangle once.
    out.stats.culled = before.culled;
    out.stats.degenerate = before.degenerate;
    let fate = match any {
        SetupFate::Drawn => SetupFate::Drawn,
        _ if culled > 0 => SetupFate::Culled,
        _ => SetupFate::Degenerate,
    };
    match fate {
        SetupFate::Culled => out.stats.culled += 1,
        SetupFate::Degenerate => out.stats.degenerate += 1,
        _ => {}
    }
    (fate, true)
}

#[allow(clippy::too_many_arguments)]
fn push_setup(
    ctx: &FrameCtx<'_>,
    r: [RasterVertex; 3],
    vs: [&Varying; 3],
    refs: [u32; 3],
    face: u32,
    material: u32,
    flat: &dyn Fn(&FrameCtx<'_>) -> [u8; 4],
    out: &mut ChunkOut,
    strip_rows: u32,
) -> SetupFate {
    let pt = r.map(|v| (i64::from(v.x), i64::from(v.y)));
    // Twice the signed area on the y-down raster: negative for counter-clockwise in NDC.
    let area =
        (pt[1].0 - pt[0].0) * (pt[2].1 - pt[0].1) - (pt[2].0 - pt[0].0) * (pt[1].1 - pt[0].1);
    if area == 0 {
        out.stats.degenerate += 1;
        return SetupFate::Degenerate;
    }
    let back = area > 0;
    if back && ctx.settings.cull_back_faces {
        out.stats.culled += 1;
        return SetupFate::Culled;
    }
    // Order the vertices so the triangle lies where the edge functions are positive.
    let (order, area) = if area > 0 {
        ([0, 1, 2], area)
    } else {
        ([0, 2, 1], -area)
    };
    let v = order.map(|i| r[i]);
    let q = order.map(|i| pt[i]);
    let refs = order.map(|i| refs[i]);
    let edges = [
        EdgeFn::new(q[1], q[2]),
        EdgeFn::new(q[2], q[0]),
        EdgeFn::new(q[0], q[1]),
    ];
    let s = i64::from(SUBPIXEL);
    let h = s / 2;
    let min_x = q.iter().map(|p| p.0).min().unwrap_or(0);
    let max_x = q.iter().map(|p| p.0).max().unwrap_or(0);
    let min_y = q.iter().map(|p| p.1).min().unwrap_or(0);
    let max_y = q.iter().map(|p| p.1).max().unwrap_or(0);
    // Pixels whose centre 256·p + 128 lies in [min, max].
    let px0 = (min_x - h + s - 1).div_euclid(s).max(0);
    let px1 = (max_x - h).div_euclid(s).min(i64::from(ctx.width) - 1);
    let py0 = (min_y - h + s - 1).div_euclid(s).max(0);
    let py1 = (max_y - h).div_euclid(s).min(i64::from(ctx.height) - 1);
    if px0 > px1 || py0 > py1 {
        // Covers no sample centre; not an error, just nothing to draw.
        out.stats.rasterised += 1;
        return SetupFate::Drawn;
    }
    let inv_area_f64 = 1.0 / area as f64;
    let tri = SetupTri {
        edges,
        x0: px0 as u16,
        x1: px1 as u16,
        y0: py0 as u16,
        y1: py1 as u16,
        inv_area: inv_area_f64 as f32,
        z0: v[0].z,
        kz1: (f64::from(v[1].z - v[0].z) * inv_area_f64) as f32,
        kz2: (f64::from(v[2].z - v[0].z) * inv_area_f64) as f32,
        inv_w: v.map(|x| x.inv_w),
        refs,
        face,
        material,
        flat: flat(ctx),
        back,
    };
    let index = out.tris.len() as u32;
    match ctx.settings.shading {
        Shading::Phong | Shading::Gouraud | Shading::VertexColour => {
            let vs = order.map(|i| vs[i]);
            let mut pl = [[0f32; 3]; 7];
            let e0 = tri.edge_values(px0, py0);
            let lam0: [f64; 3] =
                std::array::from_fn(|i| (e0[i] - edges[i].bias) as f64 * inv_area_f64);
            let mut plane = |k: usize, q: [f64; 3]| {
                let mut p = [0f64; 3];
                for i in 0..3 {
                    p[0] += q[i] * lam0[i];
                    p[1] += q[i] * edges[i].a as f64 * inv_area_f64;
                    p[2] += q[i] * edges[i].b as f64 * inv_area_f64;
                }
                pl[k] = p.map(|x| x as f32);
            };
            let iw = v.map(|x| f64::from(x.inv_w));
            plane(0, iw);
            let first = |i: usize| {
                if ctx.settings.shading == Shading::Phong {
                    vs[i].world
                } else {
                    vs[i].colour
                }
            };
            for c in 0..3 {
                plane(
                    1 + c,
                    std::array::from_fn(|i| f64::from(first(i)[c]) * iw[i]),
                );
                plane(
                    4 + c,
                    std::array::from_fn(|i| f64::from(vs[i].normal[c]) * iw[i]),
                );
            }
            out.planes.push(pl);
        }
        _ => {}
    }
    out.tris.push(tri);
    out.stats.rasterised += 1;
    let (s0, s1) = (py0 as u32 / strip_rows, py1 as u32 / strip_rows);
    for strip in s0..=s1 {
        if let Some(bin) = out.bins.get_mut(strip as usize) {
            bin.push(index);
        }
    }
    SetupFate::Drawn
}

// ---------------------------------------------------------------------------------------------
// Rasterisation and fragments

/// Packs a chunk and a triangle index into the visibility buffer's id.
const CHUNK_SHIFT: u32 = 20;
const TRI_MASK: u32 = (1 << CHUNK_SHIFT) - 1;

/// Calls `visit(px, py, e, z)` for every covered pixel of `tri` in rows `rows`, in row order,
/// left to right, with the exact (biased) edge values and the depth. The depth is computed
/// exactly from the edge values at the first pixel of each row's span and then stepped by
/// `∂z/∂x` (the pixel trace calls this same function, so it sees the same depths).
#[inline]
pub(crate) fn rasterise(
    tri: &SetupTri,
    rows: std::ops::Range<u32>,
    mut visit: impl FnMut(u32, u32, &[i64; 3], f32),
) {
    let y0 = u32::from(tri.y0).max(rows.start);
    let y1 = u32::from(tri.y1).min(rows.end.saturating_sub(1));
    if y0 > y1 {
        return;
    }
    let (x0, x1) = (i64::from(tri.x0), i64::from(tri.x1));
    let dzdx = tri.edges[1].a as f32 * tri.kz1 + tri.edges[2].a as f32 * tri.kz2;
    // Half-open ranges: `RangeInclusive` costs an extra check per step in these hot loops.
    // The exact span of each row where every edge function is ≥ 0, so no test per pixel. With
    // r = b·y + c and d = |a|, edge i holds F = ⌊r/d⌋ (r − d·F in `rem`), stepped from row to
    // row by ⌊b/d⌋ and b mod d: the span is x ≥ −F where a > 0, x ≤ F where a < 0; where
    // a = 0 the row is in or out as a whole (r ≥ 0, r kept in `rem`).
    let mut floor = [0i64; 3];
    let mut rem = [0i64; 3];
    let mut step = [(0i64, 0i64); 3];
    let mut d = [0i64; 3];
    for (i, e) in tri.edges.iter().enumerate() {
        let r = e.b * i64::from(y0) + e.c;
        if e.a == 0 {
            rem[i] = r;
            step[i] = (0, e.b);
        } else {
            d[i] = e.a.abs();
            floor[i] = floor_div(r, d[i]);
            rem[i] = r - d[i] * floor[i];
            let q = floor_div(e.b, d[i]);
            step[i] = (q, e.b - d[i] * q);
        }
    }
    // Half-open ranges: `RangeInclusive` costs an extra check per step in these hot loops.
    #[allow(clippy::range_plus_one)]
    for py in y0..y1 + 1 {
        let py64 = i64::from(py);
        let (mut lo, mut hi) = (x0, x1);
        for i in 0..3 {
            let a = tri.edges[i].a;
            if a > 0 {
                lo = lo.max(-floor[i]);
            } else if a < 0 {
                hi = hi.min(floor[i]);
            } else if rem[i] < 0 {
                lo = 1;
                hi = 0;
            }
            floor[i] += step[i].0;
            rem[i] += step[i].1;
            if d[i] > 0 && rem[i] >= d[i] {
                rem[i] -= d[i];
                floor[i] += 1;
            }
        }
        if lo > hi {
            continue;
        }
        let mut e = tri.edge_values(lo, py64);
        let mut z = tri.depth(&e);
        #[allow(clippy::range_plus_one)]
        for px in lo..hi + 1 {
            visit(px as u32, py, &e, z);
            e[0] += tri.edges[0].a;
            e[1] += tri.edges[1].a;
            e[2] += tri.edges[2].a;
            z += dzdx;
        }
    }
}

/// Below this magnitude an `i64` converts to `f64` exactly, and the quotient of two such
/// numbers, rounded once, lies on the same side of every integer as the exact one (a
/// non-integer quotient n/d is at least 1/d from the next integer, the rounding error is
/// below |n/d|·2⁻⁵³ < 1/d); so floor and ceil of the `f64` quotient are exact.
const EXACT_F64: i64 = 1 << 52;

/// `⌊n/d⌋` for `d > 0`, by one `f64` division where that is exact (see [`EXACT_F64`]).
#[inline]
fn floor_div(n: i64, d: i64) -> i64 {
    if n.abs() < EXACT_F64 && d < EXACT_F64 {
        #[allow(clippy::cast_precision_loss, clippy::cast_possible_truncation)]
        {
            let q = n as f64 / d as f64;
            let t = q as i64;
            t - i64::from((t as f64) > q)
        }
    } else {
        n.div_euclid(d)
    }
}

#[cfg(test)]
mod div_tests {
    use super::floor_div;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn float_division_rounds_as_the_integer_one(n in -(1i64 << 45)..(1i64 << 45), d in 1i64..(1 << 30)) {
            prop_assert_eq!(floor_div(n, d), n.div_euclid(d));
        }

        #[test]
        fn near_integer_quotients(k in -(1i64 << 20)..(1i64 << 20), d in 1i64..(1 << 30), j in -2i64..=2) {
            let n = k * d + j;
            prop_assert_eq!(floor_div(n, d), n.div_euclid(d));
        }
    }

    #[test]
    fn huge_values_take_the_integer_path() {
        let n = i64::MAX / 3;
        assert_eq!(floor_div(n, 7), n.div_euclid(7));
        assert_eq!(floor_div(-n, 7), (-n).div_euclid(7));
        assert_eq!(floor_div(-6, 3), -2);
        assert_eq!(floor_div(-7, 3), -3);
        assert_eq!(floor_div(7, 3), 2);
    }
}

/// Shades one covered pixel `(px, py)` of triangle `ti` of `chunk`.
#[inline]
pub(crate) fn shade_fragment<R: Recorder>(
    ctx: &FrameCtx<'_>,
    chunk: &ChunkOut,
    ti: usize,
    px: u32,
    py: u32,
    rec: &mut R,
) -> [u8; 4] {
    let tri = &chunk.tris[ti];
    match ctx.settings.shading {
        Shading::Unlit | Shading::Flat => tri.flat,
        Shading::Gouraud | Shading::VertexColour => {
            let (dx, dy) = tri.offset(px, py);
            let (_, colour, _) = eval_attributes(&chunk.planes[ti], dx, dy);
            to_rgba8(colour)
        }
        Shading::Phong => {
            let (dx, dy) = tri.offset(px, py);
            let (_, world, normal) = eval_attributes(&chunk.planes[ti], dx, dy);
            let mat = &ctx.materials[(tri.material as usize).min(ctx.materials.len() - 1)];
            to_rgba8(light_point(
                world,
                normal,
                ctx.eye,
                mat,
                &ctx.scene.lights,
                &ctx.settings,
                rec,
            ))
        }
    }
}

/// One strip of the framebuffer, owned by one worker while it is drawn.
struct Strip<'a> {
    rows: std::ops::Range<u32>,
    colour: &'a mut [u8],
    depth: &'a mut [f32],
    face: &'a mut [u32],
    stats: FrameStats,
}

thread_local! {
    /// Each worker's depth and front-triangle buffers for the strip it draws: small enough to
    /// stay in its cache, so the raster pass does not stream the whole frame's buffers through
    /// memory. The depth is copied to the framebuffer when the strip is done.
    static STRIP_SCRATCH: std::cell::RefCell<(Vec<f32>, Vec<u32>)> =
        const { std::cell::RefCell::new((Vec::new(), Vec::new())) };
}

// ---------------------------------------------------------------------------------------------
// The renderer

/// The software renderer. It keeps its scratch buffers between frames; one instance renders
/// one frame at a time.
#[derive(Debug)]
pub struct Renderer {
    workers: Workers,
    proj: Vec<Projected>,
    vary: Vec<Varying>,
    chunks: Vec<ChunkOut>,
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
            vary: Vec::new(),
            chunks: Vec::new(),
        }
    }

    /// The workers used.
    pub fn workers(&self) -> Workers {
        self.workers
    }

    /// Renders `scene` seen by `camera` into `target` (its size is the viewport). The colour,
    /// depth and face buffers are cleared first. Errors leave `target` untouched.
    pub fn render(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        settings: &RenderSettings,
        target: &mut Framebuffer,
    ) -> Result<Frame, RenderError> {
        let (width, height) = (target.width, target.height);
        let ctx = FrameCtx::new(scene, camera, settings, width, height)?;
        let workers = self.workers;

        // Vertex stage: every vertex once.
        let nv = ctx.vertex_base.last().copied().unwrap_or(0);
        self.proj.resize(nv, Projected::default());
        self.vary.resize(nv, Varying::default());
        {
            let mut tasks = Vec::new();
            let mut proj: &mut [Projected] = &mut self.proj;
            let mut vary: &mut [Varying] = &mut self.vary;
            for (item, it) in scene.items.iter().enumerate() {
                let count = scene.meshes[it.mesh].positions.len();
                let mut start = 0;
                while start < count {
                    let len = (count - start).min(8192);
                    let (p, prest) = std::mem::take(&mut proj).split_at_mut(len);
                    let (v, vrest) = std::mem::take(&mut vary).split_at_mut(len);
                    proj = prest;
                    vary = vrest;
                    tasks.push((item, start, p, v));
                    start += len;
                }
            }
            let ctx = &ctx;
            workers.for_each(&mut tasks, |(item, start, p, v)| {
                let mesh = &ctx.scene.meshes[ctx.scene.items[*item].mesh];
                for (k, (po, vo)) in p.iter_mut().zip(v.iter_mut()).enumerate() {
                    (*po, *vo) = vertex_stage(ctx, *item, mesh, *start + k);
                }
            });
        }

        // Triangle setup in chunks.
        let strips = height.div_ceil(STRIP_ROWS) as usize;
        let total: usize = scene
            .items
            .iter()
            .map(|it| scene.meshes[it.mesh].triangles.len())
            .sum();
        let chunk_size = (total / 2048 + 1).max(2048);
        let mut n_chunks = 0;
        for (item, it) in scene.items.iter().enumerate() {
            let count = scene.meshes[it.mesh].triangles.len();
            let mut start = 0;
            while start < count {
                let end = (start + chunk_size).min(count);
                if self.chunks.len() <= n_chunks {
                    self.chunks.push(ChunkOut::default());
                }
                let c = &mut self.chunks[n_chunks];
                c.reset(strips);
                (c.item, c.start, c.end) = (item, start, end);
                n_chunks += 1;
                start = end;
            }
        }
        if n_chunks >= (1 << (32 - CHUNK_SHIFT)) {
            return Err(RenderError::TooLarge);
        }
        self.chunks.truncate(n_chunks.max(1));
        if n_chunks == 0 {
            self.chunks.clear();
        }
        {
            let ctx = &ctx;
            let proj = &self.proj;
            let vary = &self.vary;
            workers.for_each(&mut self.chunks, |c| {
                for t in c.start..c.end {
                    setup_triangle(ctx, c.item, t, proj, vary, c, STRIP_ROWS);
                }
            });
        }

        // Raster and shade, strip by strip.
        let row = width as usize;
        let rows = STRIP_ROWS as usize;
        let mut strip_tasks: Vec<Strip<'_>> = target
            .colour
            .chunks_mut(4 * row * rows)
            .zip(target.depth.chunks_mut(row * rows))
            .zip(target.face.chunks_mut(row * rows))
            .enumerate()
            .map(|(i, ((colour, depth), face))| {
                let y0 = i as u32 * STRIP_ROWS;
                Strip {
                    rows: y0..(y0 + STRIP_ROWS).min(height),
                    colour,
                    depth,
                    face,
                    stats: FrameStats::default(),
                }
            })
            .collect();
        {
            let ctx = &ctx;
            let chunks = &self.chunks;
            workers.for_each(&mut strip_tasks, |s| draw_strip(ctx, chunks, s));
        }
        let mut stats = FrameStats::default();
        let mut clipped = Vec::new();
        for c in &self.chunks {
            stats.add(&c.stats);
            clipped.extend(c.clipped.iter().cloned());
        }
        for s in &strip_tasks {
            stats.add(&s.stats);
        }
        clipped.truncate(4096);
        Ok(Frame {
            stats,
            clipped,
            face_base: ctx.face_base.clone(),
        })
    }
}

/// Writes `len` pixels from pixel `t` of `colour` (RGBA8) in whole blocks of `PAD` pixels,
/// block `o` (its first pixel's offset in the run) from `block(o)`; exactly `len` pixels where
/// a last block would pass the end of the buffer.
#[inline]
fn put_run<'b>(
    colour: &mut [u8],
    t: usize,
    len: usize,
    block: impl Fn(usize) -> &'b [[u8; 4]; PAD],
) {
    if 4 * (t + len.div_ceil(PAD) * PAD) <= colour.len() {
        for o in (0..len).step_by(PAD) {
            let d = 4 * (t + o);
            colour[d..d + 4 * PAD].copy_from_slice(block(o).as_flattened());
        }
    } else {
        for k in 0..len {
            let src = block(k - k % PAD)[k % PAD];
            colour[4 * (t + k)..4 * (t + k) + 4].copy_from_slice(&src);
        }
    }
}

/// `buf[a..a + len].fill(v)` in whole blocks of `PAD` (spilling past the run, as [`put_run`]).
#[inline]
fn fill_run(buf: &mut [u32], a: usize, len: usize, v: u32) {
    if a + len.div_ceil(PAD) * PAD <= buf.len() {
        for o in (0..len).step_by(PAD) {
            buf[a + o..a + o + PAD].fill(v);
        }
    } else {
        buf[a..a + len].fill(v);
    }
}

fn draw_strip(ctx: &FrameCtx<'_>, chunks: &[ChunkOut], s: &mut Strip<'_>) {
    STRIP_SCRATCH.with_borrow_mut(|(depth, ids)| {
        let n = s.depth.len();
        depth.clear();
        depth.resize(n, 1.0);
        ids.clear();
        ids.resize(n, NO_FACE);
        draw_strip_in(ctx, chunks, s, depth, ids);
        s.depth.copy_from_slice(depth);
    });
}

/// [`draw_strip`] with the strip's depth buffer `depth_buf` (cleared to 1) and front
/// triangles `ids` (cleared to [`NO_FACE`]).
fn draw_strip_in(
    ctx: &FrameCtx<'_>,
    chunks: &[ChunkOut],
    s: &mut Strip<'_>,
    depth_buf: &mut [f32],
    ids_buf: &mut [u32],
) {
    let strip = (s.rows.start / STRIP_ROWS) as usize;
    let width = ctx.width as usize;
    let y_base = s.rows.start as usize;
    let depth_test = ctx.settings.depth_test;
    let mut fragments = 0u64;
    let mut passed = 0u64;
    for (ci, chunk) in chunks.iter().enumerate() {
        let Some(bin) = chunk.bins.get(strip) else {
            continue;
        };
        for &ti in bin {
            let tri = &chunk.tris[ti as usize];
            let id = ((ci as u32) << CHUNK_SHIFT) | ti;
            let depth = &mut *depth_buf;
            let ids = &mut *ids_buf;
            rasterise(tri, s.rows.clone(), |px, py, _, z| {
                fragments += 1;
                let i = (py as usize - y_base) * width + px as usize;
                if !depth_test {
                    ids[i] = id;
                    passed += 1;
                } else if z < depth[i] {
                    depth[i] = z;
                    ids[i] = id;
                    passed += 1;
                }
            });
        }
    }
    // Shading pass: each pixel once, run by run (a run: consecutive pixels of one row with the
    // same front triangle). Phong lights batches of pixels of one material.
    let mut covered = 0u64;
    let phong = ctx.settings.shading == Shading::Phong;
    let mut batch = Batch::new();
    let background = [ctx.background; PAD];
    let flush = |batch: &mut Batch, colour: &mut [u8]| {
        let mut rgba = [[0u8; 4]; LANES];
        if batch.n > 0 {
            let mat = &ctx.materials[(batch.material as usize).min(ctx.materials.len() - 1)];
            light_batch(batch, ctx.eye, mat, &ctx.scene.lights, &ctx.settings);
            // Packed as RGBA8 in a loop that vectorises (each channel as `channel` gives it).
            for (k, px) in rgba[..BATCH].iter_mut().enumerate() {
                *px = (channel32(batch.out[0][k])
                    | (channel32(batch.out[1][k]) << 8)
                    | (channel32(batch.out[2][k]) << 16)
                    | 0xff00_0000)
                    .to_le_bytes();
            }
        }
        // The runs in the order they were found, each in whole blocks of PAD pixels: a block
        // that spills past its run is overwritten by the runs that follow.
        for &(target, lane, len) in &batch.runs[..batch.n_runs] {
            let (t, len) = (target as usize, len as usize);
            if lane == BACKGROUND_RUN {
                put_run(colour, t, len, |_| &background);
            } else {
                let l = lane as usize;
                put_run(colour, t, len, |o| {
                    let lanes = &rgba[l + o..l + o + PAD];
                    lanes.try_into().unwrap_or(&background)
                });
            }
        }
        batch.n = 0;
        batch.n_runs = 0;
    };
    for py in s.rows.clone() {
        let base = (py - s.rows.start) as usize * width;
        let mut px = 0;
        while px < width {
            let id = ids_buf[base + px];
            let run = ids_buf[base + px + 1..base + width]
                .iter()
                .position(|&j| j != id)
                .map_or(width - px, |k| k + 1);
            let a = base + px;
            if phong && batch.runs_full() {
                flush(&mut batch, s.colour);
            }
            if id == NO_FACE {
                if phong {
                    #[allow(clippy::cast_possible_truncation)]
                    batch.push_background(a as u32, run);
                } else {
                    for c in s.colour[4 * a..4 * (a + run)].chunks_exact_mut(4) {
                        c.copy_from_slice(&ctx.background);
                    }
                }
                fill_run(s.face, a, run, NO_FACE);
                px += run;
                continue;
            }
            covered += run as u64;
            let chunk = &chunks[(id >> CHUNK_SHIFT) as usize];
            let ti = (id & TRI_MASK) as usize;
            let tri = &chunk.tris[ti];
            fill_run(s.face, a, run, tri.face);
            #[allow(clippy::cast_possible_truncation, clippy::cast_possible_wrap)]
            let (px32, py32) = (px as u32, py);
            if phong {
                if batch.material != tri.material {
                    flush(&mut batch, s.colour);
                    batch.material = tri.material;
                }
                let (_, dy) = tri.offset(px32, py32);
                let row = RowPlanes::new(&chunk.planes[ti], dy);
                #[allow(clippy::cast_possible_wrap)]
                let dx0 = px32 as i32 - i32::from(tri.x0);
                let mut done = 0;
                while done < run {
                    let take = (run - done).min(batch.room());
                    #[allow(clippy::cast_possible_truncation, clippy::cast_possible_wrap)]
                    batch.push_run((a + done) as u32, &row, dx0 + done as i32, take);
                    done += take;
                    if batch.room() == 0 || batch.runs_full() {
                        flush(&mut batch, s.colour);
                    }
                }
            } else {
                for k in 0..run {
                    #[allow(clippy::cast_possible_truncation)]
                    let c = shade_fragment(ctx, chunk, ti, px32 + k as u32, py32, &mut NoRecord);
                    s.colour[4 * (a + k)..4 * (a + k) + 4].copy_from_slice(&c);
                }
            }
            px += run;
        }
    }
    flush(&mut batch, s.colour);
    s.stats.fragments = fragments;
    s.stats.depth_passed = passed;
    s.stats.covered_pixels = covered;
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

#[cfg(test)]
mod tests {
    use super::{
        BATCH, Batch, EdgeFn, Light, LightKind, NoRecord, Reflection, RenderSettings, SUBPIXEL,
        SetupTri, ShadeMaterial, channel, channel32, light_batch, light_batch_body, light_point,
        rasterise,
    };
    use glam::Vec3;
    use proptest::prelude::*;

    /// A triangle from subpixel vertices (ordered so that it has positive area), with a
    /// bounding box of `bx × by` pixels from the origin, as `push_setup` orders it.
    fn tri(mut q: [(i64, i64); 3], bx: u16, by: u16) -> Option<SetupTri> {
        let area = (q[1].0 - q[0].0) * (q[2].1 - q[0].1) - (q[2].0 - q[0].0) * (q[1].1 - q[0].1);
        if area == 0 {
            return None;
        }
        if area < 0 {
            q.swap(1, 2);
        }
        Some(SetupTri {
            edges: [
                EdgeFn::new(q[1], q[2]),
                EdgeFn::new(q[2], q[0]),
                EdgeFn::new(q[0], q[1]),
            ],
            x0: 0,
            x1: bx - 1,
            y0: 0,
            y1: by - 1,
            ..SetupTri::default()
        })
    }

    proptest! {
        /// The spans stepped row by row are exactly the pixels where every edge function is
        /// ≥ 0, for any rows range (strips), thin, steep and horizontal edges included.
        #[test]
        fn row_spans_are_the_covered_pixels(
            v in proptest::array::uniform3((0i64..48 * 256, 0i64..40 * 256)),
            snap in proptest::array::uniform3(0usize..3),
            rows in 0u32..40,
            len in 1u32..40,
        ) {
            let s = i64::from(SUBPIXEL);
            // Some vertices snapped to pixel centres and shared rows: edges through samples.
            let mut q = v;
            for (k, p) in q.iter_mut().enumerate() {
                if snap[k] == 1 {
                    *p = ((p.0 / s) * s + s / 2, (p.1 / s) * s + s / 2);
                } else if snap[k] == 2 {
                    p.1 = q_row(v[0].1, s);
                }
            }
            let Some(t) = tri(q, 48, 40) else { return Ok(()) };
            let range = rows..(rows + len).min(40);
            let mut got = Vec::new();
            rasterise(&t, range.clone(), |x, y, e, _| {
                assert_eq!(*e, t.edge_values(i64::from(x), i64::from(y)));
                got.push((x, y));
            });
            let mut want = Vec::new();
            for y in range {
                for x in 0..48u32 {
                    let e = t.edge_values(i64::from(x), i64::from(y));
                    if e.iter().all(|&v| v >= 0) {
                        want.push((x, y));
                    }
                }
            }
            prop_assert_eq!(got, want);
        }
    }

    fn light_strategy() -> impl Strategy<Value = Light> {
        let v = || proptest::array::uniform3(-4.0f32..4.0).prop_map(Vec3::from_array);
        let c = || proptest::array::uniform3(0.0f32..1.0).prop_map(Vec3::from_array);
        let kind = prop_oneof![
            v().prop_map(|position| LightKind::Point { position }),
            v().prop_map(|direction| LightKind::Directional { direction }),
            (v(), v(), 0.05f32..1.5, 0.0f32..8.0).prop_map(
                |(position, direction, cutoff, exponent)| {
                    LightKind::Spot {
                        position,
                        direction,
                        cutoff,
                        exponent,
                    }
                }
            ),
        ];
        (kind, c(), c(), c()).prop_map(|(kind, ambient, diffuse, specular)| Light {
            kind,
            ambient,
            diffuse,
            specular,
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// The batch kernel, as dispatched on this CPU (AVX2 where it has it) and as compiled
        /// for the baseline, gives the same bits as the scalar lighting of each pixel.
        #[test]
        fn batch_lighting_equals_the_scalar_lighting_on_every_path(
            q in proptest::collection::vec(0.05f32..20.0, BATCH),
            pw in proptest::collection::vec(proptest::array::uniform3(-3.0f32..3.0), BATCH),
            nw in proptest::collection::vec(proptest::array::uniform3(-3.0f32..3.0), BATCH),
            zero_normal in proptest::collection::vec(any::<bool>(), BATCH),
            lights in proptest::collection::vec(light_strategy(), 1..4),
            shininess in prop_oneof![Just(32.0f32), Just(1.0), Just(0.0), Just(5.0), Just(128.0), 0.5f32..60.0],
            blinn in any::<bool>(),
            only_lit in any::<bool>(),
        ) {
            let mut b = Batch::new();
            for i in 0..BATCH {
                b.q[i] = q[i];
                for c in 0..3 {
                    b.p[c][i] = pw[i][c];
                    b.nrm[c][i] = if zero_normal[i] && i % 7 == 0 { 0.0 } else { nw[i][c] };
                }
            }
            let mat = ShadeMaterial {
                ambient: Vec3::new(0.2, 0.1, 0.3),
                diffuse: Vec3::new(0.8, 0.6, 0.5),
                specular: Vec3::splat(0.5),
                shininess,
            };
            let settings = RenderSettings {
                reflection: if blinn { Reflection::BlinnPhong } else { Reflection::Phong },
                specular_only_when_lit: only_lit,
                ..RenderSettings::default()
            };
            let eye = Vec3::new(0.3, 0.5, 3.6);
            let input = (b.q, b.p, b.nrm);
            light_batch(&mut b, eye, &mat, &lights, &settings);
            let mut base = Batch::new();
            (base.q, base.p, base.nrm) = input;
            light_batch_body(&mut base, eye, &mat, &lights, &settings);
            for i in 0..BATCH {
                let rq = 1.0 / input.0[i];
                let p = Vec3::new(input.1[0][i] * rq, input.1[1][i] * rq, input.1[2][i] * rq);
                let n = Vec3::new(input.2[0][i] * rq, input.2[1][i] * rq, input.2[2][i] * rq);
                let want = light_point(p, n, eye, &mat, &lights, &settings, &mut NoRecord);
                for c in 0..3 {
                    prop_assert_eq!(b.out[c][i].to_bits(), want[c].to_bits(), "lane {} channel {}", i, c);
                    prop_assert_eq!(base.out[c][i].to_bits(), want[c].to_bits(), "lane {} channel {}", i, c);
                }
            }
        }
    }

    fn q_row(y: i64, s: i64) -> i64 {
        (y / s) * s + s / 2
    }

    #[test]
    fn packed_channel_equals_the_saturating_cast() {
        // Every f32 between −0.5 and 1.5 at a stride, the exact ties k/255 ± 0.5/255 around
        // every level, and the special values.
        let mut xs: Vec<f32> = vec![f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 0.0, 1.0];
        let (lo, hi) = ((-0.5f32).to_bits(), 1.5f32.to_bits());
        xs.extend((0..hi).step_by(97).map(f32::from_bits));
        xs.extend((0x8000_0000..lo).step_by(997).map(f32::from_bits));
        for k in 0..=255 {
            let t = (k as f32 + 0.5) / 255.0;
            for b in t.to_bits() - 4..=t.to_bits() + 4 {
                xs.push(f32::from_bits(b));
            }
        }
        for x in xs {
            assert_eq!(channel32(x), u32::from(channel(x)), "x = {x:e}");
        }
    }
}
