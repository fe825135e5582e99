//! Recursive ray tracing (SYLLABUS 8): at each hit the local Phong intensity with a
//! visibility `ρ_j ∈ {0, 1}` per light (a shadow ray towards the light), plus `k_s I_r` of
//! the reflected ray and `k_t I_t` of the transmitted ray (Snell's law; total internal
//! reflection sends the transmitted share along the reflected direction), down to a depth
//! limit (default 3: the primary ray and three generations below it); a ray that hits
//! nothing brings the background colour. Supersampling casts `k` jittered rays per pixel
//! (seeded, so a seed names the picture) and averages them: `k` times the cost.
//!
//! The scene is the rasteriser's [`Scene`] (its meshes, through the BVH, and its lights) with
//! analytic spheres and a checkered ground plane beside it.

use super::Ray;
use super::accel::Counts;
use super::cast::{Caster, RayCamera};
use crate::i18n::{Entry, Message, e};
use crate::render::mesh::Material;
use crate::render::pipeline::to_rgba8;
use crate::render::{
    Camera, Framebuffer, Light, LightKind, Projection, RenderError, Scene, Workers,
};
use crate::trace::{Step, Table, Trace, Value};
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};

/// How a surface passes light on besides its local Phong intensity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Surface {
    /// `k_s` of the reflected ray (a mirror's share).
    pub reflect: f32,
    /// `k_t` of the transmitted ray.
    pub transmit: f32,
    /// The refractive index of the inside (air outside is 1).
    pub ior: f32,
}

impl Default for Surface {
    fn default() -> Self {
        Self {
            reflect: 0.0,
            transmit: 0.0,
            ior: 1.0,
        }
    }
}

/// An analytic object.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Shape {
    /// A sphere.
    Sphere {
        /// Its centre.
        center: Vec3,
        /// Its radius.
        radius: f32,
    },
    /// The plane `y = height`, checkered in squares of `size` with `k_d` and `other`.
    Checker {
        /// Its height.
        height: f32,
        /// The side of a square.
        size: f32,
        /// The second colour of the squares.
        other: Vec3,
    },
}

/// An analytic object with its material.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Object {
    /// The shape.
    pub shape: Shape,
    /// The Phong material.
    pub material: Material,
    /// Reflection and transmission.
    pub surface: Surface,
}

/// What the tracer draws.
#[derive(Debug, Clone, Default)]
pub struct TraceScene {
    /// The meshes and the lights (as the rasteriser draws them).
    pub scene: Scene,
    /// Reflection and transmission of each draw item's mesh (missing: none).
    pub item_surfaces: Vec<Surface>,
    /// Spheres and planes.
    pub objects: Vec<Object>,
}

/// The names of the built-in scenes of the tracer, comma-separated: `spheres` and every
/// rasteriser scene (`render::scene::PRESET_NAMES`).
pub fn scene_names() -> String {
    std::iter::once("spheres")
        .chain(crate::render::scene::PRESET_NAMES)
        .collect::<Vec<_>>()
        .join(", ")
}

impl TraceScene {
    /// A rasteriser scene, every surface plain.
    pub fn from_scene(scene: Scene) -> Self {
        Self {
            scene,
            item_surfaces: Vec::new(),
            objects: Vec::new(),
        }
    }

    /// Spheres over a checkered plane: a mirror, a glass sphere and a red one; a white
    /// light at (3, 5, 4).
    pub fn spheres() -> Self {
        let mat = |d: Vec3, s: f32| Material {
            name: String::new(),
            ambient: d * 0.2,
            diffuse: d,
            specular: Vec3::splat(s),
            shininess: 32.0,
            ..Material::default()
        };
        let light = Light::white_point(Vec3::new(3.0, 5.0, 4.0));
        let light = Light {
            ambient: Vec3::splat(0.5),
            ..light
        };
        Self {
            scene: Scene {
                meshes: Vec::new(),
                items: Vec::new(),
                lights: vec![light],
            },
            item_surfaces: Vec::new(),
            objects: vec![
                Object {
                    shape: Shape::Checker {
                        height: -1.0,
                        size: 1.0,
                        other: Vec3::splat(0.15),
                    },
                    material: mat(Vec3::splat(0.9), 0.0),
                    surface: Surface::default(),
                },
                Object {
                    shape: Shape::Sphere {
                        center: Vec3::new(-1.3, 0.0, -0.5),
                        radius: 1.0,
                    },
                    material: mat(Vec3::splat(0.1), 0.8),
                    surface: Surface {
                        reflect: 0.8,
                        ..Surface::default()
                    },
                },
                Object {
                    shape: Shape::Sphere {
                        center: Vec3::new(1.2, -0.2, 0.6),
                        radius: 0.8,
                    },
                    material: mat(Vec3::splat(0.05), 0.9),
                    surface: Surface {
                        reflect: 0.1,
                        transmit: 0.85,
                        ior: 1.5,
                    },
                },
                Object {
                    shape: Shape::Sphere {
                        center: Vec3::new(0.4, -0.5, -2.5),
                        radius: 0.5,
                    },
                    material: mat(Vec3::new(0.9, 0.2, 0.15), 0.5),
                    surface: Surface::default(),
                },
            ],
        }
    }

    /// A camera that shows [`TraceScene::spheres`].
    pub fn spheres_camera() -> Camera {
        Camera {
            eye: DVec3::new(0.0, 1.0, 6.0),
            target: DVec3::new(0.0, -0.3, 0.0),
            up: DVec3::Y,
            projection: Projection::Perspective { fovy: 0.8 },
            near: 0.1,
            far: 100.0,
        }
    }
}

/// The switches of the tracer.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TraceOptions {
    /// The depth limit: generations of reflected and transmitted rays below the primary ray.
    pub depth: u32,
    /// Rays per pixel (1: through the centre; more: jittered in the pixel).
    pub samples: u32,
    /// The seed of the jitter.
    pub seed: u64,
    /// Shadow rays (off: ρ = 1 for every light).
    pub shadows: bool,
    /// Primary rays ignore back faces of meshes.
    pub cull_back_faces: bool,
    /// The colour of a ray that hits nothing.
    pub background: Vec3,
}

impl Default for TraceOptions {
    fn default() -> Self {
        Self {
            depth: 3,
            samples: 1,
            seed: 0,
            shadows: true,
            cull_back_faces: true,
            background: Vec3::new(0.2, 0.2, 0.25),
        }
    }
}

/// The most samples per pixel.
pub const MAX_SAMPLES: u32 = 256;
/// The deepest depth limit.
pub const MAX_DEPTH: u32 = 16;

/// Why a ray was cast.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RayKind {
    /// From the eye.
    Primary,
    /// Reflected at the parent's hit.
    Reflected,
    /// Transmitted (refracted) at the parent's hit.
    Transmitted,
}

/// A shadow ray of a hit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ShadowRay {
    /// The light.
    pub light: usize,
    /// Towards the light.
    pub dir: Vec3,
    /// `ρ = 0`: something lies between the point and the light.
    pub blocked: bool,
}

/// A hit of a ray of the tree.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NodeHit {
    /// α of the hit.
    pub alpha: f32,
    /// The point.
    pub point: Vec3,
    /// The unit normal, facing the ray.
    pub normal: Vec3,
    /// What was hit, in either language: `#N` (object N of the scene) or `△N` (face N of
    /// the meshes, numbered as the rasteriser numbers them).
    pub what: String,
    /// The local Phong intensity with the visibilities.
    pub local: Vec3,
    /// The shadow rays.
    pub shadows: Vec<ShadowRay>,
    /// `k_s` and `k_t`.
    pub ks: f32,
    /// See `ks`.
    pub kt: f32,
    /// The transmitted ray was totally reflected.
    pub total_internal_reflection: bool,
}

/// A ray of the tree with its children.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RayTreeNode {
    /// Why it was cast.
    pub kind: RayKind,
    /// Its path from the root (`""`, `r`, `t`, `rt`, …).
    pub path: String,
    /// Its ray.
    pub origin: Vec3,
    /// See `origin`.
    pub dir: Vec3,
    /// What it hit (`None`: the background).
    pub hit: Option<NodeHit>,
    /// The reflected and transmitted rays.
    pub children: Vec<RayTreeNode>,
    /// `I = I_local + k_s I_r + k_t I_t`.
    pub intensity: Vec3,
}

/// A pixel's ray tree with its trace.
#[derive(Debug, Clone, PartialEq)]
pub struct RayTree {
    /// The root (the primary ray).
    pub root: RayTreeNode,
    /// The trace: the nodes' sums, leaves first.
    pub trace: Trace,
}

/// The counts of a traced frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct TraceStats {
    /// Primary rays.
    pub primary: u64,
    /// Shadow rays.
    pub shadow: u64,
    /// Reflected rays.
    pub reflected: u64,
    /// Transmitted rays.
    pub transmitted: u64,
    /// Rays that hit nothing (the background).
    pub misses: u64,
}

impl TraceStats {
    fn add(&mut self, o: &TraceStats) {
        self.primary += o.primary;
        self.shadow += o.shadow;
        self.reflected += o.reflected;
        self.transmitted += o.transmitted;
        self.misses += o.misses;
    }
}

struct SurfaceHit {
    alpha: f32,
    point: Vec3,
    /// Outward unit normal.
    normal: Vec3,
    material: Material,
    surface: Surface,
    what: String,
}

/// A prepared scene.
#[derive(Debug, Clone)]
pub struct Tracer {
    scene: TraceScene,
    caster: Caster,
    /// The first triangle of each draw item in the caster's order.
    item_base: Vec<u32>,
}

const EPS: f32 = 1e-3;

fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn unit(z: u64) -> f32 {
    (z >> 40) as f32 / (1u64 << 24) as f32
}

impl Tracer {
    /// Prepares the scene (the meshes' BVH).
    pub fn new(scene: TraceScene) -> Result<Self, RenderError> {
        let caster = Caster::new(&scene.scene)?;
        let mut item_base = Vec::new();
        let mut n = 0u32;
        for it in &scene.scene.items {
            item_base.push(n);
            n += scene
                .scene
                .meshes
                .get(it.mesh)
                .map_or(0, |m| m.triangles.len() as u32);
        }
        for (i, l) in scene.scene.lights.iter().enumerate() {
            let ok = match l.kind {
                LightKind::Point { position } => position.is_finite(),
                LightKind::Directional { direction } => direction.is_finite(),
                LightKind::Spot {
                    position,
                    direction,
                    ..
                } => position.is_finite() && direction.is_finite(),
            };
            if !ok {
                return Err(RenderError::BadLight(i));
            }
        }
        Ok(Self {
            scene,
            caster,
            item_base,
        })
    }

    fn nearest(&self, ray: &Ray, t_min: f32, t_max: f32, cull: bool) -> Option<SurfaceHit> {
        let mut counts = Counts::default();
        let mut best: Option<SurfaceHit> = None;
        let mut t_best = t_max;
        if let Some(h) = self
            .caster
            .bvh
            .closest(ray, t_min, t_best, cull, &mut counts)
        {
            t_best = h.alpha;
            let t = h.tri as usize;
            let item = self
                .item_base
                .partition_point(|&b| b <= h.tri)
                .saturating_sub(1);
            let mesh = self
                .scene
                .scene
                .items
                .get(item)
                .and_then(|it| self.scene.scene.meshes.get(it.mesh));
            let material = mesh
                .and_then(|m| {
                    let local = t - self.item_base[item] as usize;
                    let mi = m.face_material.get(local).copied().unwrap_or(0) as usize;
                    m.materials.get(mi).or(m.materials.last()).cloned()
                })
                .unwrap_or_default();
            best = Some(SurfaceHit {
                alpha: h.alpha,
                point: ray.at(h.alpha),
                normal: self.caster.triangles.tris[t].normal().normalize_or_zero(),
                material,
                surface: self
                    .scene
                    .item_surfaces
                    .get(item)
                    .copied()
                    .unwrap_or_default(),
                what: format!("△{}", self.caster.triangles.face[t]),
            });
        }
        for (k, o) in self.scene.objects.iter().enumerate() {
            let hit = match o.shape {
                Shape::Sphere { center, radius } => {
                    let oc = ray.origin - center;
                    let a = ray.dir.dot(ray.dir);
                    let b = 2.0 * ray.dir.dot(oc);
                    let c = oc.dot(oc) - radius * radius;
                    let disc = b * b - 4.0 * a * c;
                    if disc < 0.0 {
                        None
                    } else {
                        let s = disc.sqrt();
                        let (a1, a2) = ((-b - s) / (2.0 * a), (-b + s) / (2.0 * a));
                        [a1, a2]
                            .into_iter()
                            .find(|&t| t > t_min && t < t_best)
                            .map(|t| {
                                let p = ray.at(t);
                                (t, p, (p - center) / radius, o.material.diffuse)
                            })
                    }
                }
                Shape::Checker {
                    height,
                    size,
                    other,
                } => {
                    if ray.dir.y == 0.0 {
                        None
                    } else {
                        let t = (height - ray.origin.y) / ray.dir.y;
                        (t > t_min && t < t_best).then(|| {
                            let p = ray.at(t);
                            let parity = ((p.x / size).floor() + (p.z / size).floor()) as i64;
                            let kd = if parity.rem_euclid(2) == 0 {
                                o.material.diffuse
                            } else {
                                other
                            };
                            (t, p, Vec3::Y, kd)
                        })
                    }
                }
            };
            if let Some((t, p, n, kd)) = hit {
                t_best = t;
                let mut material = o.material.clone();
                material.diffuse = kd;
                best = Some(SurfaceHit {
                    alpha: t,
                    point: p,
                    normal: n,
                    material,
                    surface: o.surface,
                    what: format!("#{k}"),
                });
            }
        }
        best
    }

    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        let mut counts = Counts::default();
        self.nearest_any(ray, t_max, &mut counts)
    }

    fn nearest_any(&self, ray: &Ray, t_max: f32, counts: &mut Counts) -> bool {
        if self.caster.bvh.occluded(ray, EPS, t_max, counts) {
            return true;
        }
        if self.scene.objects.is_empty() {
            return false;
        }
        self.nearest(ray, EPS, t_max, false).is_some()
    }

    /// The local Phong intensity at a hit: `Σ_j k_a L_a + ρ_j (k_d L_d max(n̂·l̂, 0) +
    /// k_s L_s max(r̂·v̂, 0)^n)`, the specular term only where `n̂·l̂ > 0`.
    fn local(
        &self,
        h: &SurfaceHit,
        n: Vec3,
        view: Vec3,
        opts: &TraceOptions,
        stats: &mut TraceStats,
        shadows: Option<&mut Vec<ShadowRay>>,
    ) -> Vec3 {
        let m = &h.material;
        let mut sum = Vec3::ZERO;
        let mut record = Vec::new();
        for (j, light) in self.scene.scene.lights.iter().enumerate() {
            sum += m.ambient * light.ambient;
            let (l, dist) = match light.kind {
                LightKind::Point { position } | LightKind::Spot { position, .. } => {
                    let d = position - h.point;
                    (d.normalize_or_zero(), d.length())
                }
                LightKind::Directional { direction } => {
                    (-direction.normalize_or_zero(), f32::INFINITY)
                }
            };
            let ndl = n.dot(l);
            if ndl <= 0.0 {
                continue;
            }
            let mut blocked = false;
            if opts.shadows {
                stats.shadow += 1;
                blocked = self.occluded(
                    &Ray {
                        origin: h.point,
                        dir: l,
                    },
                    dist,
                );
                record.push(ShadowRay {
                    light: j,
                    dir: l,
                    blocked,
                });
            }
            if blocked {
                continue;
            }
            let r = 2.0 * ndl * n - l;
            let spec = r.dot(view).max(0.0).powf(m.shininess);
            sum += m.diffuse * light.diffuse * ndl + m.specular * light.specular * spec;
        }
        if let Some(s) = shadows {
            *s = record;
        }
        sum
    }

    /// Traces one ray; with `tree` the node is built.
    #[allow(clippy::too_many_arguments)]
    fn trace_ray(
        &self,
        ray: &Ray,
        kind: RayKind,
        path: &str,
        depth: u32,
        opts: &TraceOptions,
        stats: &mut TraceStats,
        tree: bool,
    ) -> (Vec3, Option<RayTreeNode>) {
        let cull = kind == RayKind::Primary && opts.cull_back_faces;
        let t_min = if kind == RayKind::Primary { 0.0 } else { EPS };
        let Some(h) = self.nearest(ray, t_min, f32::INFINITY, cull) else {
            stats.misses += 1;
            let node = tree.then(|| RayTreeNode {
                kind,
                path: path.to_string(),
                origin: ray.origin,
                dir: ray.dir,
                hit: None,
                children: Vec::new(),
                intensity: opts.background,
            });
            return (opts.background, node);
        };
        let d = ray.dir.normalize_or_zero();
        let entering = d.dot(h.normal) < 0.0;
        let n = if entering { h.normal } else { -h.normal };
        let mut shadows = Vec::new();
        let local = self.local(&h, n, -d, opts, stats, tree.then_some(&mut shadows));
        let mut sum = local;
        let mut children = Vec::new();
        let mut tir = false;
        let (ks, kt) = (h.surface.reflect, h.surface.transmit);
        if depth < opts.depth {
            let refl = d - 2.0 * d.dot(n) * n;
            if ks > 0.0 {
                stats.reflected += 1;
                let (c, node) = self.trace_ray(
                    &Ray {
                        origin: h.point,
                        dir: refl,
                    },
                    RayKind::Reflected,
                    &format!("{path}r"),
                    depth + 1,
                    opts,
                    stats,
                    tree,
                );
                sum += ks * c;
                children.extend(node);
            }
            if kt > 0.0 {
                let eta = if entering {
                    1.0 / h.surface.ior
                } else {
                    h.surface.ior
                };
                let cos_i = -d.dot(n);
                let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
                let dir = if k < 0.0 {
                    tir = true;
                    refl
                } else {
                    eta * d + (eta * cos_i - k.sqrt()) * n
                };
                stats.transmitted += 1;
                let (c, node) = self.trace_ray(
                    &Ray {
                        origin: h.point,
                        dir,
                    },
                    RayKind::Transmitted,
                    &format!("{path}t"),
                    depth + 1,
                    opts,
                    stats,
                    tree,
                );
                sum += kt * c;
                children.extend(node);
            }
        }
        let node = tree.then(|| RayTreeNode {
            kind,
            path: path.to_string(),
            origin: ray.origin,
            dir: ray.dir,
            hit: Some(NodeHit {
                alpha: h.alpha,
                point: h.point,
                normal: n,
                what: h.what.clone(),
                local,
                shadows,
                ks,
                kt,
                total_internal_reflection: tir,
            }),
            children,
            intensity: sum,
        });
        (sum, node)
    }

    /// The colour of pixel `(x, y)`: one ray through its centre, or `samples` jittered rays.
    fn pixel(
        &self,
        cam: &RayCamera,
        x: u32,
        y: u32,
        w: u32,
        opts: &TraceOptions,
        stats: &mut TraceStats,
    ) -> Vec3 {
        let k = opts.samples.max(1);
        if k == 1 {
            stats.primary += 1;
            let ray = cam.ray(x as f32 + 0.5, y as f32 + 0.5);
            return self
                .trace_ray(&ray, RayKind::Primary, "", 0, opts, stats, false)
                .0;
        }
        let mut z = splitmix(opts.seed ^ splitmix(u64::from(y) * u64::from(w) + u64::from(x)));
        let mut sum = Vec3::ZERO;
        for _ in 0..k {
            z = splitmix(z);
            let (jx, jy) = (unit(z), unit(splitmix(z ^ 0x5555)));
            stats.primary += 1;
            let ray = cam.ray(x as f32 + jx, y as f32 + jy);
            sum += self
                .trace_ray(&ray, RayKind::Primary, "", 0, opts, stats, false)
                .0;
        }
        sum / k as f32
    }

    /// Renders a frame in bands of rows over the workers.
    pub fn render(
        &self,
        camera: &Camera,
        opts: &TraceOptions,
        target: &mut Framebuffer,
        workers: Workers,
    ) -> Result<TraceStats, RenderError> {
        let (w, h) = (target.width(), target.height());
        let cam = RayCamera::new(camera, w, h)?;
        let rows = 8u32;
        let mut bands: Vec<(u32, &mut [u8], TraceStats)> = target
            .colour
            .chunks_mut((rows * w * 4) as usize)
            .enumerate()
            .map(|(i, c)| (i as u32 * rows, c, TraceStats::default()))
            .collect();
        let opts = TraceOptions {
            samples: opts.samples.clamp(1, MAX_SAMPLES),
            depth: opts.depth.min(MAX_DEPTH),
            ..*opts
        };
        workers.for_each(&mut bands, |(y0, colour, stats)| {
            for (i, px) in colour.chunks_exact_mut(4).enumerate() {
                let (x, y) = (i as u32 % w, *y0 + i as u32 / w);
                let c = self.pixel(&cam, x, y, w, &opts, stats);
                px.copy_from_slice(&to_rgba8(c));
            }
        });
        let mut s = TraceStats::default();
        for b in &bands {
            s.add(&b.2);
        }
        Ok(s)
    }

    /// The ray tree of pixel `(x, y)` of a `width × height` frame (through its centre).
    pub fn ray_tree(
        &self,
        camera: &Camera,
        opts: &TraceOptions,
        width: u32,
        height: u32,
        x: u32,
        y: u32,
    ) -> Result<RayTree, RenderError> {
        if x >= width || y >= height {
            return Err(RenderError::PixelOutside {
                x,
                y,
                width,
                height,
            });
        }
        let cam = RayCamera::new(camera, width, height)?;
        let opts = TraceOptions {
            depth: opts.depth.min(MAX_DEPTH),
            ..*opts
        };
        let ray = cam.ray(x as f32 + 0.5, y as f32 + 0.5);
        let mut stats = TraceStats::default();
        let (_, node) = self.trace_ray(&ray, RayKind::Primary, "", 0, &opts, &mut stats, true);
        let root = node.unwrap_or(RayTreeNode {
            kind: RayKind::Primary,
            path: String::new(),
            origin: ray.origin,
            dir: ray.dir,
            hit: None,
            children: Vec::new(),
            intensity: opts.background,
        });
        let trace = tree_trace(&root, x, y, &opts);
        Ok(RayTree { root, trace })
    }
}

fn colour(c: Vec3) -> Value {
    Value::List(vec![
        Value::from(f64::from(c.x)),
        Value::from(f64::from(c.y)),
        Value::from(f64::from(c.z)),
    ])
}

fn flatten<'a>(n: &'a RayTreeNode, out: &mut Vec<&'a RayTreeNode>) {
    for c in &n.children {
        flatten(c, out);
    }
    out.push(n);
}

/// The trace of a ray tree: one row per node, children before their parent.
fn tree_trace(root: &RayTreeNode, x: u32, y: u32, opts: &TraceOptions) -> Trace {
    let table = Table::new(
        "trace",
        "rtree.table",
        &[
            ("node", "rsum.col.node"),
            ("kind", "rtree.col.kind"),
            ("alpha", "α"),
            ("hit", "rtree.col.hit"),
            ("shadow", "ρ"),
            ("local", "I_local"),
            ("ks", "k_s"),
            ("ir", "I_r"),
            ("kt", "k_t"),
            ("it", "I_t"),
            ("i", "I"),
        ],
    );
    let input = serde_json::json!({"pixel": [x, y], "depth": opts.depth, "shadows": opts.shadows});
    let mut trace = Trace::new("ray-tree", "rtree.title", input, table);
    trace.pseudocode = (0..3).map(|i| format!("rsum.code.{i}")).collect();
    let mut nodes = Vec::new();
    flatten(root, &mut nodes);
    for n in nodes {
        let name = if n.path.is_empty() {
            "I".to_string()
        } else {
            format!("I_{}", n.path)
        };
        // Words of the catalogue, shown in the table's language.
        let kind = match n.kind {
            RayKind::Primary => "rtree.cell.primary",
            RayKind::Reflected => "rtree.cell.reflected",
            RayKind::Transmitted => "rtree.cell.transmitted",
        };
        let child = |c: char| {
            n.children
                .iter()
                .find(|k| k.path.ends_with(c) && k.path.len() == n.path.len() + 1)
                .map(|k| k.intensity)
        };
        let row = trace.table.rows.len();
        let cells = match &n.hit {
            None => vec![
                Value::from(name.as_str()),
                Value::from(kind),
                Value::from("—"),
                Value::from("rtree.cell.background"),
                Value::from("—"),
                Value::from("—"),
                Value::from("—"),
                Value::from("—"),
                Value::from("—"),
                Value::from("—"),
                colour(n.intensity),
            ],
            Some(h) => {
                let rho: Vec<String> = h
                    .shadows
                    .iter()
                    .map(|s| if s.blocked { "0" } else { "1" }.to_string())
                    .collect();
                let opt = |v: Option<Vec3>, k: f32| match v {
                    Some(c) => colour(c),
                    None if k > 0.0 => Value::from("—"),
                    None => Value::from("—"),
                };
                vec![
                    Value::from(name.as_str()),
                    Value::from(kind),
                    Value::from(f64::from(h.alpha)),
                    Value::from(h.what.as_str()),
                    Value::from(rho.join(" ")),
                    colour(h.local),
                    Value::from(f64::from(h.ks)),
                    opt(child('r'), h.ks),
                    Value::from(f64::from(h.kt)),
                    opt(child('t'), h.kt),
                    colour(n.intensity),
                ]
            }
        };
        let msg = match &n.hit {
            None => Message::new("rtree.msg.miss").arg("name", name.as_str()),
            Some(h) => Message::new(if h.total_internal_reflection {
                "rtree.msg.tir"
            } else {
                "rtree.msg.node"
            })
            .arg("name", name.as_str())
            .arg("alpha", f64::from(h.alpha))
            .arg("what", h.what.as_str())
            .arg("value", colour(n.intensity)),
        };
        let s = trace.push(Step::new(1, msg).var(&name, colour(n.intensity)).row(row));
        trace.table.push(Some(s), cells);
    }
    let msg = Message::new("rsum.msg.result").arg("value", colour(root.intensity));
    trace.push(Step::new(2, msg.clone()));
    trace.summary.push(msg);
    trace.result = serde_json::json!({
        "intensity": root.intensity.to_array(),
        "rgba8": to_rgba8(root.intensity),
    });
    trace
}

/// A built-in scene and the camera that shows it: `spheres` or a rasteriser scene
/// (with the rasteriser's default camera).
pub fn preset(name: &str) -> Result<(TraceScene, Camera), super::RayError> {
    if name == "spheres" {
        return Ok((TraceScene::spheres(), TraceScene::spheres_camera()));
    }
    let scene = crate::render::scene::preset_scene(name)
        .map_err(|_| super::RayError::UnknownScene(name.to_string()))?;
    Ok((TraceScene::from_scene(scene), Camera::default()))
}

/// The texts of the tracer.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "rtree.title",
        "Ray tree of a pixel",
        "Strahlbaum eines Pixels",
    ),
    e(
        "rtree.table",
        "Rays, leaves first",
        "Strahlen, Blätter zuerst",
    ),
    e("rtree.col.kind", "ray", "Strahl"),
    e("rtree.col.hit", "hit", "Treffer"),
    // The words of the table's cells.
    e("rtree.cell.primary", "primary", "primär"),
    e("rtree.cell.reflected", "reflected", "reflektiert"),
    e("rtree.cell.transmitted", "transmitted", "transmittiert"),
    e("rtree.cell.background", "background", "Hintergrund"),
    e(
        "rtree.msg.node",
        "{name}: hit {what} at α = {alpha}; I = I_local + k_s I_r + k_t I_t = {value}",
        "{name}: Treffer {what} bei α = {alpha}; I = I_lokal + k_s I_r + k_t I_t = {value}",
    ),
    e(
        "rtree.msg.tir",
        "{name}: hit {what} at α = {alpha}; total internal reflection: the transmitted share follows the reflected direction; I = {value}",
        "{name}: Treffer {what} bei α = {alpha}; Totalreflexion: der transmittierte Anteil folgt der Reflexionsrichtung; I = {value}",
    ),
    e(
        "rtree.msg.miss",
        "{name}: the ray hits nothing: the background colour.",
        "{name}: der Strahl trifft nichts: die Hintergrundfarbe.",
    ),
];
