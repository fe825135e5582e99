//! Ray casting (SYLLABUS 8): one ray per pixel through the pixel's centre, the nearest hit.
//!
//! The rays come from the rasteriser's [`Camera`]: for a perspective camera from the eye V
//! through the centre `(x + ½, y + ½)` of each pixel on the image plane at distance 1, so that
//! α is the depth along the view direction and the near and far planes are `α ∈ [n, f]`; for
//! an orthographic one parallel to the view direction from the pixel's point on the plane of
//! the eye. With unlit shading, back-face culling (a ray ignores a triangle it sees clockwise,
//! as the rasteriser drops the triangles clockwise on screen) and the near and far planes, the
//! picture equals the rasterised one pixel for pixel except where a pixel centre lies on an
//! edge shared by two triangles (or within the rasteriser's 1/256-pixel snapping of it).
//!
//! The frame is cast in bands of 16 rows handed to the renderer's [`Workers`]; the BVH
//! ([`super::accel::Bvh`]) is built once per scene.

use super::Ray;
use super::accel::{Bvh, Counts, SceneTriangles};
use crate::render::mesh::Mesh;
use crate::render::pipeline::{NO_FACE, to_rgba8};
use crate::render::transform::window_from_fov;
use crate::render::{Camera, Framebuffer, Projection, RenderError, Scene, Workers};
use glam::{DMat4, DVec3, Vec3};

/// The rays of a camera for a raster of `width × height` pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayCamera {
    eye: Vec3,
    x: Vec3,
    y: Vec3,
    z: Vec3,
    perspective: bool,
    half_w: f32,
    half_h: f32,
    width: f32,
    height: f32,
    /// The near distance (the smallest α of a primary ray).
    pub near: f32,
    /// The far distance (the largest α).
    pub far: f32,
}

impl RayCamera {
    /// The camera's rays (the same frame and window as the rasteriser's `T_V` and `T_P`/`T_O`).
    pub fn new(camera: &Camera, width: u32, height: u32) -> Result<Self, RenderError> {
        if width == 0 || height == 0 {
            return Err(RenderError::EmptyViewport { width, height });
        }
        let frame = camera.frame()?;
        let aspect = f64::from(width) / f64::from(height);
        // Checks near, far and the fov as the rasteriser does.
        camera.clip_from_view(aspect)?;
        let (perspective, hw, hh) = match camera.projection {
            Projection::Perspective { fovy } => {
                let (b, h) = window_from_fov(fovy, aspect, camera.near)?;
                (true, b / (2.0 * camera.near), h / (2.0 * camera.near))
            }
            Projection::Orthographic { height } => (false, height * aspect / 2.0, height / 2.0),
        };
        Ok(Self {
            eye: frame.eye.as_vec3(),
            x: frame.x.as_vec3(),
            y: frame.y.as_vec3(),
            z: frame.z.as_vec3(),
            perspective,
            half_w: hw as f32,
            half_h: hh as f32,
            width: width as f32,
            height: height as f32,
            near: camera.near as f32,
            far: camera.far as f32,
        })
    }

    /// The ray through the raster point `(px, py)` (the pixel centre of `(x, y)` is
    /// `(x + ½, y + ½)`; row 0 at the top).
    #[inline]
    pub fn ray(&self, px: f32, py: f32) -> Ray {
        let nx = px / self.width * 2.0 - 1.0;
        let ny = 1.0 - py / self.height * 2.0;
        let sx = nx * self.half_w;
        let sy = ny * self.half_h;
        if self.perspective {
            Ray {
                origin: self.eye,
                dir: sx * self.x + sy * self.y - self.z,
            }
        } else {
            Ray {
                origin: self.eye + sx * self.x + sy * self.y,
                dir: -self.z,
            }
        }
    }
}

/// How a cast pixel is coloured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CastShading {
    /// The material's `k_d`, as the rasteriser's unlit shading.
    Unlit,
    /// The bench's grey `0.1 + 0.9·|n̂·l̂|·lit` with the geometric normal and a point light;
    /// with `shadows` a shadow ray from the hit towards the light (from α = 10⁻³, up to the
    /// light) makes `lit = 0.2` when it is blocked, else `lit = 1`.
    Grey {
        /// The point light.
        light: Vec3,
        /// Cast shadow rays.
        shadows: bool,
    },
}

/// The switches of a cast.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CastOptions {
    /// Colouring.
    pub shading: CastShading,
    /// Ignore triangles seen clockwise (back faces).
    pub cull_back_faces: bool,
    /// Honour the near and far planes (`α ∈ [n, f]`); off: `α > 0`.
    pub clip_near_far: bool,
    /// The colour of a pixel whose ray hits nothing.
    pub background: Vec3,
}

impl Default for CastOptions {
    fn default() -> Self {
        Self {
            shading: CastShading::Unlit,
            cull_back_faces: true,
            clip_near_far: true,
            background: Vec3::new(0.2, 0.2, 0.25),
        }
    }
}

/// The counts of a cast frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CastStats {
    /// Primary rays.
    pub primary: u64,
    /// Shadow rays.
    pub shadow: u64,
    /// Primary rays that hit.
    pub hits: u64,
    /// Ray–triangle tests.
    pub tests: u64,
    /// BVH nodes visited.
    pub nodes: u64,
}

impl CastStats {
    /// All rays cast.
    pub fn rays(&self) -> u64 {
        self.primary + self.shadow
    }
}

/// A scene prepared for casting: its triangles in world coordinates and their BVH.
#[derive(Debug, Clone, Default)]
pub struct Caster {
    /// The triangles.
    pub triangles: SceneTriangles,
    /// Their hierarchy.
    pub bvh: Bvh,
}

/// Rows per band handed to a worker.
pub const BAND_ROWS: u32 = 16;

struct Band<'a> {
    y0: u32,
    colour: &'a mut [u8],
    depth: &'a mut [f32],
    face: &'a mut [u32],
    stats: CastStats,
}

impl Caster {
    /// Flattens the scene and builds the BVH.
    pub fn new(scene: &Scene) -> Result<Self, RenderError> {
        let triangles = SceneTriangles::from_scene(scene)?;
        let bvh = Bvh::build(&triangles.tris);
        Ok(Self { triangles, bvh })
    }

    /// The nearest hit of a primary ray (with the options' culling and range).
    pub fn primary_hit(
        &self,
        cam: &RayCamera,
        ray: &Ray,
        opts: &CastOptions,
        counts: &mut Counts,
    ) -> Option<super::accel::Hit> {
        let (t0, t1) = if opts.clip_near_far {
            (cam.near, cam.far)
        } else {
            (0.0, f32::INFINITY)
        };
        self.bvh
            .closest(ray, t0, t1, opts.cull_back_faces, counts)
            .filter(|h| !opts.clip_near_far || h.alpha >= cam.near)
    }

    /// Casts one frame into `target` (colour; the face buffer gets the scene face hit or
    /// [`NO_FACE`]; the depth buffer `α/f`, 1 for a miss).
    pub fn cast(
        &self,
        camera: &Camera,
        opts: &CastOptions,
        target: &mut Framebuffer,
        workers: Workers,
    ) -> Result<CastStats, RenderError> {
        let (w, h) = (target.width(), target.height());
        let cam = RayCamera::new(camera, w, h)?;
        let band_px = (BAND_ROWS * w) as usize;
        let mut bands: Vec<Band<'_>> = target
            .colour
            .chunks_mut(band_px * 4)
            .zip(target.depth.chunks_mut(band_px))
            .zip(target.face.chunks_mut(band_px))
            .enumerate()
            .map(|(i, ((colour, depth), face))| Band {
                y0: i as u32 * BAND_ROWS,
                colour,
                depth,
                face,
                stats: CastStats::default(),
            })
            .collect();
        let bg = to_rgba8(opts.background);
        workers.for_each(&mut bands, |band| self.cast_band(&cam, opts, w, bg, band));
        let mut s = CastStats::default();
        for b in &bands {
            s.primary += b.stats.primary;
            s.shadow += b.stats.shadow;
            s.hits += b.stats.hits;
            s.tests += b.stats.tests;
            s.nodes += b.stats.nodes;
        }
        Ok(s)
    }

    fn cast_band(
        &self,
        cam: &RayCamera,
        opts: &CastOptions,
        w: u32,
        bg: [u8; 4],
        band: &mut Band<'_>,
    ) {
        let mut counts = Counts::default();
        let rows = band.face.len() / w as usize;
        for r in 0..rows {
            let y = band.y0 + r as u32;
            for x in 0..w {
                let i = r * w as usize + x as usize;
                let ray = cam.ray(x as f32 + 0.5, y as f32 + 0.5);
                band.stats.primary += 1;
                let hit = self.primary_hit(cam, &ray, opts, &mut counts);
                let px = &mut band.colour[i * 4..i * 4 + 4];
                match hit {
                    None => {
                        px.copy_from_slice(&bg);
                        band.depth[i] = 1.0;
                        band.face[i] = NO_FACE;
                    }
                    Some(hit) => {
                        band.stats.hits += 1;
                        let t = hit.tri as usize;
                        band.face[i] = self.triangles.face[t];
                        band.depth[i] = hit.alpha / cam.far;
                        let c = match opts.shading {
                            CastShading::Unlit => self.triangles.diffuse[t],
                            CastShading::Grey { light, shadows } => {
                                let p = ray.at(hit.alpha);
                                let n = self.triangles.tris[t].normal().normalize_or_zero();
                                let to_light = light - p;
                                let dist = to_light.length();
                                let l = to_light / dist;
                                let mut lit = 1.0;
                                if shadows {
                                    band.stats.shadow += 1;
                                    let sr = Ray { origin: p, dir: l };
                                    if self.bvh.occluded(&sr, 1e-3, dist, &mut counts) {
                                        lit = 0.2;
                                    }
                                }
                                Vec3::splat(0.1 + 0.9 * n.dot(l).abs() * lit)
                            }
                        };
                        px.copy_from_slice(&to_rgba8(c));
                    }
                }
            }
        }
        band.stats.tests += counts.tests;
        band.stats.nodes += counts.nodes;
    }
}

/// The ray-casting bench scene of `bench --method raytrace`: the mesh centred and scaled to
/// extent 2 (not rotated), the eye at (0, 0, distance) looking along −z, vertical fov 0.8 rad,
/// a point light at (3, 3, 3), the grey shading of [`CastShading::Grey`], back faces culled,
/// α > 0 (no near and far planes).
#[derive(Debug, Clone)]
pub struct RayBench {
    /// The prepared scene.
    pub caster: Caster,
    /// The camera.
    pub camera: Camera,
    /// The options.
    pub options: CastOptions,
}

impl RayBench {
    /// The bench for `mesh` at `distance`, with or without shadow rays.
    pub fn new(mut mesh: Mesh, distance: f64, shadows: bool) -> Result<Self, RenderError> {
        for m in &mut mesh.materials {
            *m = crate::render::Material::default();
        }
        let fit: DMat4 = mesh.fit_to_extent_2();
        let light = Vec3::new(3.0, 3.0, 3.0);
        let scene = Scene::single(mesh, fit, crate::render::Light::white_point(light));
        let caster = Caster::new(&scene)?;
        let camera = Camera {
            eye: DVec3::new(0.0, 0.0, distance),
            target: DVec3::new(0.0, 0.0, distance - 1.0),
            up: DVec3::Y,
            projection: Projection::Perspective { fovy: 0.8 },
            near: 0.1,
            far: 10.0,
        };
        Ok(Self {
            caster,
            camera,
            options: CastOptions {
                shading: CastShading::Grey { light, shadows },
                cull_back_faces: true,
                clip_near_far: false,
                background: Vec3::new(0.2, 0.2, 0.25),
            },
        })
    }

    /// Casts one frame.
    pub fn frame(
        &self,
        target: &mut Framebuffer,
        workers: Workers,
    ) -> Result<CastStats, RenderError> {
        self.caster
            .cast(&self.camera, &self.options, target, workers)
    }
}
