//! The scenes of the tracer view and the computations of the panel's modes that need more than
//! one call into the core: the ray tree of a clicked pixel, the picture, the octree walk with
//! its series over scene sizes. Every number comes from `cg_core::raytrace`.

use cg_core::Explain;
use cg_core::Message;
use cg_core::raytrace::accel::{SceneTriangles, Tri};
use cg_core::raytrace::octree::{Octree, OctreeWalk};
use cg_core::raytrace::tracer::{self, RayTree, TraceOptions, TraceScene, TraceStats, Tracer};
use cg_core::raytrace::{Ray, RayError};
use cg_core::render::mesh::Material;
use cg_core::render::{
    Camera, DrawItem, Framebuffer, Mesh, MeshError, RenderError, Scene, Workers,
};
use glam::{DMat4, Vec3};
use serde::{Deserialize, Serialize};

/// The width of the traced picture in pixels (modest, so that a change is interactive).
pub const PICTURE_W: u32 = 160;
/// Its height.
pub const PICTURE_H: u32 = 120;

/// A scene of the tracer view.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum RtScene {
    /// Spheres over a checkered plane: a mirror, a glass sphere and a red one.
    #[default]
    Spheres,
    /// The teapot mesh (through the BVH).
    Mesh,
    /// A concave polygon standing on the checkered plane beside the mirror sphere.
    Polygon,
}

impl RtScene {
    /// Every scene, with its English and German name.
    pub const ALL: [(RtScene, (&'static str, &'static str)); 3] = [
        (
            RtScene::Spheres,
            (
                "Spheres: mirror, glass, checkered plane",
                "Kugeln: Spiegel, Glas, Schachbrettebene",
            ),
        ),
        (RtScene::Mesh, ("Mesh: teapot", "Netz: Teekanne")),
        (
            RtScene::Polygon,
            ("Polygon before a mirror", "Polygon vor einem Spiegel"),
        ),
    ];
}

/// The polygon of the polygon scene (the default point-in-polygon polygon, upright in the
/// plane z = −1.5) and its triangles.
fn polygon_mesh() -> Result<Mesh, MeshError> {
    let p_world = |x: f32, y: f32| Vec3::new((x - 2.0) * 0.5 - 0.3, y * 0.5 - 1.0, -1.5);
    let positions = vec![
        p_world(0.0, 0.0),
        p_world(4.0, 0.0),
        p_world(4.0, 4.0),
        p_world(2.0, 2.0),
        p_world(0.0, 4.0),
    ];
    let material = Material {
        name: "polygon".into(),
        ambient: Vec3::new(0.18, 0.12, 0.02),
        diffuse: Vec3::new(0.95, 0.6, 0.1),
        specular: Vec3::splat(0.3),
        shininess: 16.0,
        ..Material::default()
    };
    Mesh::from_parts(
        positions,
        vec![[0, 1, 3], [1, 2, 3], [0, 3, 4]],
        None,
        None,
        vec![material],
    )
}

/// The scene and the camera that shows it.
pub fn scene_of(scene: RtScene) -> Result<(TraceScene, Camera), SceneError> {
    match scene {
        RtScene::Spheres => tracer::preset("spheres").map_err(SceneError::Ray),
        RtScene::Mesh => tracer::preset("teapot").map_err(SceneError::Ray),
        RtScene::Polygon => {
            let mut s = TraceScene::spheres();
            // The checkered plane and the mirror sphere stay; the polygon replaces the rest.
            s.objects.truncate(2);
            if let Some(mirror) = s.objects.get_mut(1) {
                mirror.shape = tracer::Shape::Sphere {
                    center: Vec3::new(1.3, -0.2, 0.2),
                    radius: 0.8,
                };
            }
            s.scene.meshes = vec![polygon_mesh().map_err(SceneError::Mesh)?];
            s.scene.items = vec![DrawItem {
                mesh: 0,
                world_from_model: DMat4::IDENTITY,
            }];
            Ok((s, TraceScene::spheres_camera()))
        }
    }
}

/// Why a scene cannot be traced.
#[derive(Debug, Clone)]
pub enum SceneError {
    /// The ray computations refused it.
    Ray(RayError),
    /// The renderer refused it (camera, mesh, lights).
    Render(RenderError),
    /// A mesh of the scene is broken.
    Mesh(MeshError),
}

impl Explain for SceneError {
    /// The reason as a message.
    fn message(&self) -> Message {
        match self {
            SceneError::Ray(e) => e.message(),
            SceneError::Render(e) => e.message(),
            SceneError::Mesh(e) => e.message(),
        }
    }
}

/// The tracer's switches the panel offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(default)]
pub struct TraceSwitches {
    /// The scene.
    pub scene: RtScene,
    /// The depth limit.
    pub depth: u32,
    /// Shadow rays.
    pub shadows: bool,
    /// Rays per pixel of the picture (supersampling; the ray tree uses the pixel's centre).
    pub samples: u32,
}

impl Default for TraceSwitches {
    fn default() -> Self {
        Self {
            scene: RtScene::Spheres,
            depth: 3,
            shadows: true,
            samples: 1,
        }
    }
}

impl TraceSwitches {
    /// The core's options for these switches.
    pub fn options(&self) -> TraceOptions {
        TraceOptions {
            depth: self.depth,
            samples: self.samples,
            shadows: self.shadows,
            ..TraceOptions::default()
        }
    }
}

/// The input of the ray tree of a pixel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TreeInput {
    /// The tracer's switches.
    pub switches: TraceSwitches,
    /// The pixel `(x, y)` of the picture, row 0 at the top.
    pub pixel: [u32; 2],
}

/// The ray tree of a pixel, and the scene it was traced in (for the side view).
pub struct TreeRun {
    /// The core's ray tree.
    pub tree: RayTree,
    /// The trace (the tree's table of nodes).
    pub trace: cg_core::Trace,
    /// The scene traced.
    pub scene: TraceScene,
    /// Its triangles, for the side view.
    pub triangles: Vec<Tri>,
}

/// Traces the ray tree of the input's pixel.
pub fn ray_tree(input: &TreeInput) -> Result<Box<TreeRun>, SceneError> {
    let (scene, camera) = scene_of(input.switches.scene)?;
    let triangles = SceneTriangles::from_scene(&scene.scene)
        .map_err(SceneError::Render)?
        .tris;
    let t = Tracer::new(scene.clone()).map_err(SceneError::Render)?;
    let tree = t
        .ray_tree(
            &camera,
            &input.switches.options(),
            PICTURE_W,
            PICTURE_H,
            input.pixel[0],
            input.pixel[1],
        )
        .map_err(SceneError::Render)?;
    Ok(Box::new(TreeRun {
        trace: tree.trace.clone(),
        tree,
        scene,
        triangles,
    }))
}

/// A traced picture.
pub struct Picture {
    /// The switches it was traced with.
    pub switches: TraceSwitches,
    /// The colours.
    pub framebuffer: Framebuffer,
    /// The rays cast.
    pub stats: TraceStats,
}

/// Traces the picture of `switches` on the worker threads.
pub fn picture(switches: TraceSwitches) -> Result<Picture, SceneError> {
    let (scene, camera) = scene_of(switches.scene)?;
    let t = Tracer::new(scene).map_err(SceneError::Render)?;
    let mut framebuffer = Framebuffer::new(PICTURE_W, PICTURE_H).map_err(SceneError::Render)?;
    let stats = t
        .render(
            &camera,
            &switches.options(),
            &mut framebuffer,
            Workers::new(0),
        )
        .map_err(SceneError::Render)?;
    Ok(Picture {
        switches,
        framebuffer,
        stats,
    })
}

/// The meshes of the octree mode, each fitted to extent 2 around the origin.
pub const OCTREE_SCENES: [(&str, (&str, &str)); 4] = [
    ("icosphere", ("icosphere", "Ikosaederkugel")),
    ("torus", ("torus", "Torus")),
    ("teapot", ("teapot", "Teekanne")),
    ("table", ("table (scene graph)", "Tisch (Szenengraph)")),
];

/// The input of the octree mode: a built-in scene and a ray.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct OctreeInput {
    /// The scene's name (see [`OCTREE_SCENES`]).
    pub scene: String,
    /// The ray's origin V.
    pub origin: [f64; 3],
    /// The ray's direction r.
    pub direction: [f64; 3],
}

impl Default for OctreeInput {
    fn default() -> Self {
        Self {
            scene: "torus".into(),
            origin: [-3.0, 0.2, 0.5],
            direction: [1.0, 0.0, -0.1],
        }
    }
}

/// One point of the series: the tests of one ray against scenes of growing size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SizePoint {
    /// Triangles of the scene.
    pub triangles: usize,
    /// Ray–triangle tests of the octree walk.
    pub octree: usize,
    /// Of brute force.
    pub brute_force: usize,
}

/// The octree walk of the input's ray, its scene, and the series over icospheres of growing
/// subdivision.
pub struct OctreeRun {
    /// The walk.
    pub walk: OctreeWalk,
    /// The trace of the walk.
    pub trace: cg_core::Trace,
    /// The scene's triangles.
    pub triangles: Vec<Tri>,
    /// The octree's cells.
    pub cells: usize,
    /// Tests against scene size (icospheres of 20 · 4^k triangles).
    pub series: Vec<SizePoint>,
}

fn ray_of(input: &OctreeInput) -> Result<Ray, SceneError> {
    let dir = glam::DVec3::from_array(input.direction);
    let origin = glam::DVec3::from_array(input.origin);
    if !dir.is_finite() || !origin.is_finite() {
        return Err(SceneError::Ray(RayError::NotFinite("V, r")));
    }
    if dir == glam::DVec3::ZERO {
        return Err(SceneError::Ray(RayError::ZeroDirection));
    }
    Ok(Ray {
        origin: origin.as_vec3(),
        dir: dir.as_vec3(),
    })
}

fn triangles_of(scene: &Scene) -> Result<Vec<Tri>, SceneError> {
    Ok(SceneTriangles::from_scene(scene)
        .map_err(SceneError::Render)?
        .tris)
}

/// The subdivisions of the icospheres of the series.
pub const SERIES_LEVELS: [u32; 5] = [0, 1, 2, 3, 4];

/// Walks the octree of the input's scene along its ray.
pub fn octree_walk(input: &OctreeInput) -> Result<Box<OctreeRun>, SceneError> {
    let ray = ray_of(input)?;
    let scene = cg_core::render::scene::preset_scene(&input.scene)
        .map_err(|_| SceneError::Ray(RayError::UnknownScene(input.scene.clone())))?;
    let triangles = triangles_of(&scene)?;
    let tree = Octree::build(&triangles);
    let json = serde_json::json!({
        "scene": input.scene,
        "origin": input.origin,
        "direction": input.direction,
    });
    let walk = tree.trace(&ray, false, json);
    let mut series = Vec::new();
    for level in SERIES_LEVELS {
        let Ok(mesh) = Mesh::icosphere(level) else {
            continue;
        };
        let fit = mesh.fit_to_extent_2();
        let s = Scene::single(mesh, fit, cg_core::render::scene::default_light());
        let tris = triangles_of(&s)?;
        let w = Octree::build(&tris).trace(&ray, false, serde_json::Value::Null);
        series.push(SizePoint {
            triangles: tris.len(),
            octree: w.tests,
            brute_force: w.tests_brute_force,
        });
    }
    Ok(Box::new(OctreeRun {
        trace: walk.trace.clone(),
        cells: tree.cell_count(),
        walk,
        triangles,
        series,
    }))
}
