//! The renderer's commands: `render`, `trace vertex` and `bench`.
//!
//! Contract: bad input (an unreadable mesh, an impossible camera such as eye = target,
//! near ≤ 0 or near ≥ far, a zero size) prints one line to stderr and exits with status 2; a
//! failed write exits with 1.

use super::input::{MAX_MESH_BYTES, MAX_MTL_BYTES, MAX_MTL_TOTAL_BYTES, read_limited};
use super::numbers::{parse_real, parse_size, parse_u32, parse_u64, parse_usize, parse_vec3};
use super::{Failure, LangArg, write_output};
use cg_core::Explain;
use cg_core::Trace;
use cg_core::render::bench::{self, BenchScene};
use cg_core::render::trace::{VertexInput, trace_vertex as core_trace_vertex};
use cg_core::render::{
    Camera, Framebuffer, Mesh, Projection, RenderSettings, Renderer, Shading, Workers, scene,
};
use cg_core::texture::{MaterialTexture, Texture};
use clap::{Args, ValueEnum};
use glam::{DMat4, DVec3, Vec3};
use std::path::{Path, PathBuf};

/// The camera flags shared by `render` and `trace vertex`.
#[derive(Debug, Args, Clone)]
pub struct CameraArgs {
    /// Perspective (`T_P`) or orthographic (`T_O`) projection.
    #[arg(long, value_enum, default_value = "perspective")]
    pub projection: ProjectionArg,
    /// The eye position V [default: 0,0,3.6]. With `render --mesh` it is in the mesh's own
    /// coordinates (the mesh is not fitted unless --fit is given).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub eye: Option<[f64; 3]>,
    /// The point looked at [default: 0,0,0]. With `render --mesh`, like --eye, in the mesh's own
    /// coordinates.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub target: Option<[f64; 3]>,
    /// Roughly up.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true, default_value = "0,1,0")]
    pub up: [f64; 3],
    /// Vertical field of view in degrees (the aspect is W/H). For the orthographic projection
    /// the view volume has the height of the perspective frustum at the target's distance.
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 45.0,
        value_parser = parse_real,
        allow_hyphen_values = true
    )]
    pub fovy: f64,
    /// Distance of the near plane (> 0).
    #[arg(
        long,
        value_name = "N",
        default_value_t = 0.1,
        value_parser = parse_real,
        allow_hyphen_values = true
    )]
    pub near: f64,
    /// Distance of the far plane (> near).
    #[arg(
        long,
        value_name = "F",
        default_value_t = 10.0,
        value_parser = parse_real,
        allow_hyphen_values = true
    )]
    pub far: f64,
}

/// `--projection`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ProjectionArg {
    /// Perspective `T_P`.
    Perspective,
    /// Orthographic `T_O`.
    Orthographic,
}

impl CameraArgs {
    fn camera(&self) -> Result<Camera, Failure> {
        for (name, x) in [
            ("--fovy", self.fovy),
            ("--near", self.near),
            ("--far", self.far),
        ] {
            if !x.is_finite() {
                return Err(Failure::refused(
                    format!("{name} must be a finite number"),
                    format!("{name} muss eine endliche Zahl sein"),
                ));
            }
        }
        let eye = DVec3::from_array(self.eye.unwrap_or([0.0, 0.0, 3.6]));
        let target = DVec3::from_array(self.target.unwrap_or([0.0; 3]));
        // The core would call an overflowing distance "eye = target".
        if !(target - eye).length().is_finite() {
            return Err(Failure::refused(
                "--eye and --target are too far apart: their distance overflows (is not a finite number)",
                "--eye und --target liegen zu weit auseinander: ihr Abstand läuft über (ist keine endliche Zahl)",
            ));
        }
        let fovy = self.fovy.to_radians();
        let projection = match self.projection {
            ProjectionArg::Perspective => Projection::Perspective { fovy },
            ProjectionArg::Orthographic => Projection::Orthographic {
                height: 2.0 * (target - eye).length() * (fovy / 2.0).tan(),
            },
        };
        let camera = Camera {
            eye,
            target,
            up: DVec3::from_array(self.up),
            projection,
            near: self.near,
            far: self.far,
        };
        // Check the camera once here so the message names the camera, not a frame.
        camera
            .view_from_world()
            .and_then(|_| camera.clip_from_view(1.0))
            .map_err(|e| Failure::core(cg_core::render::RenderError::Camera(e).message()))?;
        Ok(camera)
    }
}

/// `cg-workbench render`.
#[allow(clippy::struct_excessive_bools)] // command-line switches
#[derive(Debug, Args)]
#[command(group = clap::ArgGroup::new("source").required(true).args(["mesh", "scene"]))]
pub struct RenderArgs {
    /// A mesh file (.obj with its .mtl, or .off). A regular file of at most 256 MiB; each MTL
    /// file at most 16 MiB, all of them together 64 MiB. Without --eye and --target the mesh
    /// is fitted: centred on its bounding box and scaled to extent 2, seen by the default
    /// camera; with --eye or --target the camera is in the mesh's own coordinates. --fit and
    /// --no-fit choose either way explicitly.
    #[arg(long, value_name = "FILE")]
    pub mesh: Option<PathBuf>,
    /// Fit the mesh (centre it, scale it to extent 2) even when --eye or --target is given:
    /// the camera is then in the fitted coordinates.
    #[arg(long, conflicts_with = "no_fit")]
    pub fit: bool,
    /// Keep the mesh's own coordinates even without --eye and --target (the default camera
    /// at 0,0,3.6 looking at the origin).
    #[arg(long)]
    pub no_fit: bool,
    /// A built-in scene: cube, sphere, icosphere, torus, plane, table, teapot, bench.
    #[arg(long, value_name = "NAME")]
    pub scene: Option<String>,
    /// Image width in pixels (1–16384).
    #[arg(long, value_name = "W", value_parser = parse_u32)]
    pub width: u32,
    /// Image height in pixels (1–16384).
    #[arg(long, value_name = "H", value_parser = parse_u32)]
    pub height: u32,
    /// Where lighting happens.
    #[arg(long, value_enum, default_value = "phong")]
    pub shading: ShadingArg,
    /// The camera.
    #[command(flatten)]
    pub camera: CameraArgs,
    /// Clear colour, each channel in [0, 1].
    #[arg(long, value_name = "R,G,B", value_parser = parse_vec3, default_value = "0.2,0.2,0.25")]
    pub background: [f64; 3],
    /// Draw back faces too.
    #[arg(long)]
    pub no_cull: bool,
    /// The PNG to write.
    #[arg(short = 'o', long = "output", value_name = "FILE.png")]
    pub out: PathBuf,
    /// Language of the messages.
    #[arg(long, value_enum, default_value = "en")]
    pub lang: LangArg,
    /// The rasteriser, or the ray tracer (with --shading unlit a ray cast that equals the
    /// rasterised picture except on ties at shared edges; otherwise recursive ray tracing with
    /// local Phong; --scene spheres is the tracer's own scene).
    #[arg(long, value_enum, default_value = "raster")]
    pub method: MethodArg,
    /// Ray tracing: the depth limit of reflected and transmitted rays (0–16).
    #[arg(long, value_name = "N", value_parser = parse_u32, default_value_t = 3)]
    pub depth: u32,
    /// Ray tracing: rays per pixel, jittered when more than one (1–256).
    #[arg(long, value_name = "K", value_parser = parse_u32, default_value_t = 1)]
    pub samples: u32,
    /// Ray tracing: the seed of the jitter.
    #[arg(long, value_name = "S", value_parser = parse_u64, default_value_t = 0)]
    pub seed: u64,
    /// Ray tracing: cast shadow rays (visibility ρ per light).
    #[arg(long)]
    pub shadows: bool,
    /// Texturing (the rasteriser).
    #[command(flatten)]
    pub texture: super::texture::TextureFlags,
}

/// `--method`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// The software rasteriser (default).
    Raster,
    /// The ray tracer.
    Raytrace,
}

/// `--shading`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ShadingArg {
    /// Each face in its material's diffuse colour (MTL Kd), no lighting.
    Unlit,
    /// One lighting per triangle.
    Flat,
    /// Lighting per vertex, colours interpolated.
    Gouraud,
    /// Lighting per fragment.
    Phong,
}

impl RenderArgs {
    /// Whether `--mesh` is centred and scaled to extent 2: by --fit or --no-fit when given,
    /// else exactly when no camera position (--eye, --target) is given.
    pub fn fits_mesh(&self) -> bool {
        if self.fit || self.no_fit {
            return self.fit;
        }
        self.camera.eye.is_none() && self.camera.target.is_none()
    }
}

/// `cg-workbench trace vertex`.
#[derive(Debug, Args)]
pub struct VertexArgs {
    /// The point, in world coordinates.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub point: [f64; 3],
    /// The camera.
    #[command(flatten)]
    pub camera: CameraArgs,
    /// The viewport in pixels.
    #[arg(long, value_name = "W,H", value_parser = parse_size, default_value = "1024,768")]
    pub viewport: [u32; 2],
}

/// `cg-workbench bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// A mesh file (.obj or .off); without it, a built-in UV sphere of 75 264 triangles. The
    /// same limits as for `render --mesh`.
    #[arg(long, value_name = "FILE")]
    pub mesh: Option<PathBuf>,
    /// Frame width (1–16384).
    #[arg(long, default_value_t = 1024, value_parser = parse_u32)]
    pub width: u32,
    /// Frame height (1–16384).
    #[arg(long, default_value_t = 768, value_parser = parse_u32)]
    pub height: u32,
    /// Frames to time (1–10000; all frames of one run cover at most 2^31 pixels and draw at
    /// most 2^31 triangles).
    #[arg(long, default_value_t = 60, value_parser = parse_u64)]
    pub frames: u64,
    /// Distance of the eye from the mesh's centre (above 0.1, at most 1e6).
    #[arg(long, default_value_t = 3.6, value_parser = parse_real, allow_hyphen_values = true)]
    pub distance: f64,
    /// Worker threads (0: one per core; at most 256).
    #[arg(long, default_value_t = 0, value_parser = parse_usize)]
    pub threads: usize,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: BenchFormat,
    /// Language of the messages.
    #[arg(long, value_enum, default_value = "en")]
    pub lang: LangArg,
    /// The rasteriser's bench scene, or ray casting the mesh (not rotated) with one primary
    /// ray per pixel centre and the grey 0.1 + 0.9·|n·l|·lit.
    #[arg(long, value_enum, default_value = "raster")]
    pub method: MethodArg,
    /// Ray casting: a shadow ray per hit towards the light (lit = 0.2 where blocked).
    #[arg(long)]
    pub shadows: bool,
    /// Texturing: the bench frame with the texture, and the untextured frame measured in the
    /// same run as its baseline.
    #[command(flatten)]
    pub texture: super::texture::TextureFlags,
}

/// The most frames `bench` times.
pub const MAX_FRAMES: u64 = 10_000;
/// The most pixels all timed frames of one `bench` run cover together (2^31): 10 000 frames of
/// 464 × 464, or 8 frames of 16384 × 16384.
pub const MAX_BENCH_PIXELS: u64 = 1 << 31;
/// The most triangles all timed frames of one `bench` run draw together (2^31): 10 000 frames
/// of the built-in sphere, or 32 frames of a mesh of 2^26 triangles.
pub const MAX_BENCH_TRIANGLES: u64 = 1 << 31;
/// The farthest eye of `bench --distance` (the mesh has extent 2).
pub const MAX_DISTANCE: f64 = 1e6;
/// The most worker threads of `bench --threads`.
pub const MAX_THREADS: usize = 256;

/// `bench --format`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum BenchFormat {
    /// Lines of text.
    Text,
    /// One JSON object.
    Json,
}

/// Reads a mesh file: OBJ (with the MTL files it names, beside it) or OFF. Every file is
/// read with a size limit and only when it is a regular file (see [`super::input`]).
pub fn load_mesh(path: &Path) -> Result<Mesh, Failure> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if !matches!(ext.as_deref(), Some("obj" | "off")) {
        return Err(Failure::refused(
            format!("{}: unknown mesh format (use .obj or .off)", path.display()),
            format!(
                "{}: unbekanntes Netzformat (.obj oder .off verwenden)",
                path.display()
            ),
        ));
    }
    let bytes = read_limited(path, MAX_MESH_BYTES, ("mesh", "Netz"))?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let mesh = if ext.as_deref() == Some("obj") {
        // A missing MTL file gives the default material, as before; one that is no regular
        // file or too large is refused. The OBJ may name many: together they are bounded too.
        let mut refused = None;
        let mut budget = MAX_MTL_TOTAL_BYTES;
        let mut load_mtl = |name: &str| {
            if refused.is_some() {
                return None;
            }
            let mtl = dir.join(name);
            if !mtl.exists() {
                return None;
            }
            match read_limited(&mtl, MAX_MTL_BYTES.min(budget), ("MTL", "MTL")) {
                Ok(b) => {
                    budget -= b.len() as u64;
                    Some(b)
                }
                Err(e) => {
                    refused = Some(e);
                    None
                }
            }
        };
        let mesh = Mesh::from_obj(&bytes, &mut load_mtl);
        if let Some(e) = refused {
            return Err(e);
        }
        let mut mesh = mesh.map_err(|e| Failure::mesh(path, &e))?;
        load_diffuse_maps(&mut mesh, &dir)?;
        Ok(mesh)
    } else {
        Mesh::from_off(&String::from_utf8_lossy(&bytes))
    };
    mesh.map_err(|e| Failure::mesh(path, &e))
}

/// Loads the `map_Kd` image of every material (beside the OBJ, PNG or JPEG, at most
/// [`super::texture::MAX_IMAGE_BYTES`]), each file once; one that is missing or unreadable is
/// refused in one line.
fn load_diffuse_maps(mesh: &mut Mesh, dir: &Path) -> Result<(), Failure> {
    let mut loaded: std::collections::HashMap<String, std::sync::Arc<MaterialTexture>> =
        std::collections::HashMap::new();
    for m in &mut mesh.materials {
        let Some(name) = m.diffuse_map.clone() else {
            continue;
        };
        if let Some(t) = loaded.get(&name) {
            m.texture = Some(t.clone());
            continue;
        }
        let img = super::texture::load_image(&dir.join(&name))?;
        let t = std::sync::Arc::new(MaterialTexture::Image(Texture::new(img)));
        loaded.insert(name, t.clone());
        m.texture = Some(t);
    }
    Ok(())
}

/// Puts the texture of `--texture` on every material of `scene` (replacing a `map_Kd`).
fn apply_texture_flag(
    scene: &mut cg_core::render::Scene,
    flags: &super::texture::TextureFlags,
) -> Result<(), Failure> {
    if let Some(img) = flags.image()? {
        let t = std::sync::Arc::new(MaterialTexture::Image(Texture::new(img)));
        for mesh in &mut scene.meshes {
            for m in &mut mesh.materials {
                m.texture = Some(t.clone());
            }
        }
    }
    Ok(())
}

/// Checks a framebuffer size of the command line: 1..=[`cg_core::render::MAX_SIZE`] each way.
fn check_size(width: u32, height: u32) -> Result<(), Failure> {
    let max = cg_core::render::pipeline::MAX_SIZE;
    for (en, de, v) in [
        ("--width", "--width", width),
        ("--height", "--height", height),
    ] {
        if !(1..=max).contains(&v) {
            return Err(Failure::refused(
                format!("{en} must be 1–{max} pixels, got {v}"),
                format!("{de} muss 1–{max} Pixel sein, nicht {v}"),
            ));
        }
    }
    Ok(())
}

/// A framebuffer, allocated fallibly: when memory is short the user gets one line.
fn framebuffer(width: u32, height: u32) -> Result<Framebuffer, Failure> {
    check_size(width, height)?;
    Framebuffer::new(width, height).map_err(|e| match e {
        cg_core::render::RenderError::OutOfMemory { bytes } => Failure::refused(
            format!(
                "not enough memory for a {width}×{height} image ({} MiB)",
                bytes >> 20
            ),
            format!(
                "zu wenig Speicher für ein Bild von {width}×{height} ({} MiB)",
                bytes >> 20
            ),
        ),
        other => Failure::core(other.message()),
    })
}

/// A number for a message: as written where short, in exponent form where large (1e300,
/// not 301 digits).
fn short(x: f64) -> String {
    if x.abs() >= 1e15 {
        format!("{x:e}")
    } else {
        x.to_string()
    }
}

/// Runs `render`.
pub fn run_render(a: &RenderArgs) -> Result<(), Failure> {
    if let Some(c) = a.background.iter().find(|c| !(0.0..=1.0).contains(*c)) {
        return Err(Failure::refused(
            format!(
                "--background: each channel must lie in [0, 1], got {}",
                short(*c)
            ),
            format!(
                "--background: jeder Kanal muss in [0, 1] liegen, nicht {}",
                short(*c)
            ),
        ));
    }
    if a.method == MethodArg::Raytrace {
        use cg_core::raytrace::tracer::{MAX_DEPTH, MAX_SAMPLES};
        in_range("--depth", a.depth, 0, MAX_DEPTH)?;
        in_range("--samples", a.samples, 1, MAX_SAMPLES)?;
    }
    let mut camera = a.camera.camera()?;
    let mut fb = framebuffer(a.width, a.height)?;
    if a.method == MethodArg::Raytrace && a.scene.as_deref() == Some("spheres") {
        if a.camera.eye.is_none() && a.camera.target.is_none() {
            camera = cg_core::raytrace::tracer::TraceScene::spheres_camera();
        }
        let tracer = cg_core::raytrace::tracer::Tracer::new(
            cg_core::raytrace::tracer::TraceScene::spheres(),
        )
        .map_err(Failure::explained)?;
        tracer
            .render(&camera, &trace_options(a), &mut fb, Workers::new(0))
            .map_err(Failure::explained)?;
        return write_png(&a.out, &fb);
    }
    let mut scene = match (&a.mesh, &a.scene) {
        (Some(path), _) => {
            let mesh = load_mesh(path)?;
            let world_from_model = if a.fits_mesh() {
                mesh.fit_to_extent_2()
            } else {
                DMat4::IDENTITY
            };
            cg_core::render::Scene::single(mesh, world_from_model, scene::default_light())
        }
        (None, Some(_)) if a.fit || a.no_fit => {
            return Err(Failure::refused(
                "--fit and --no-fit apply to --mesh only (a --scene has its own coordinates)",
                "--fit und --no-fit gelten nur für --mesh (eine --scene hat eigene Koordinaten)",
            ));
        }
        (None, Some(name)) => scene::preset_scene(name).map_err(Failure::explained)?,
        (None, None) => {
            return Err(Failure::refused(
                "give --mesh FILE or --scene NAME",
                "--mesh DATEI oder --scene NAME angeben",
            ));
        }
    };
    let settings = RenderSettings {
        shading: match a.shading {
            ShadingArg::Unlit => Shading::Unlit,
            ShadingArg::Flat => Shading::Flat,
            ShadingArg::Gouraud => Shading::Gouraud,
            ShadingArg::Phong => Shading::Phong,
        },
        cull_back_faces: !a.no_cull,
        background: DVec3::from_array(a.background).as_vec3(),
        texturing: cg_core::render::Texturing {
            sampler: a.texture.sampler(),
            affine: a.texture.affine,
            ..cg_core::render::Texturing::default()
        },
        ..RenderSettings::default()
    };
    apply_texture_flag(&mut scene, &a.texture)?;
    if a.method == MethodArg::Raytrace {
        use cg_core::raytrace::{cast, tracer};
        if settings.shading == Shading::Unlit {
            let opts = cast::CastOptions {
                shading: cast::CastShading::Unlit,
                cull_back_faces: settings.cull_back_faces,
                clip_near_far: true,
                background: settings.background,
            };
            cast::Caster::new(&scene)
                .and_then(|c| c.cast(&camera, &opts, &mut fb, Workers::new(0)))
                .map_err(Failure::explained)?;
        } else {
            tracer::Tracer::new(tracer::TraceScene::from_scene(scene))
                .and_then(|t| t.render(&camera, &trace_options(a), &mut fb, Workers::new(0)))
                .map_err(Failure::explained)?;
        }
        return write_png(&a.out, &fb);
    }
    Renderer::new(Workers::new(0))
        .render(&scene, &camera, &settings, &mut fb)
        .map_err(Failure::explained)?;
    write_png(&a.out, &fb)?;
    Ok(())
}

/// The tracer's switches from `render`'s flags.
fn trace_options(a: &RenderArgs) -> cg_core::raytrace::tracer::TraceOptions {
    cg_core::raytrace::tracer::TraceOptions {
        depth: a.depth,
        samples: a.samples,
        seed: a.seed,
        shadows: a.shadows,
        cull_back_faces: !a.no_cull,
        background: DVec3::from_array(a.background).as_vec3(),
    }
}

/// Writes the colour buffer as an RGBA PNG, row by row: no copy of the image is made (a
/// 16384² image is 1 GiB).
fn write_png(path: &Path, fb: &Framebuffer) -> Result<(), Failure> {
    use std::io::Write as _;
    let cannot = |e: &dyn std::fmt::Display| {
        Failure::Other(anyhow::anyhow!("cannot write {}: {e}", path.display()))
    };
    let file = std::fs::File::create(path).map_err(|e| cannot(&e))?;
    let mut out = std::io::BufWriter::new(file);
    let mut encoder = png::Encoder::new(&mut out, fb.width(), fb.height());
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| cannot(&e))?;
    let mut stream = writer.stream_writer().map_err(|e| cannot(&e))?;
    stream.write_all(&fb.colour).map_err(|e| cannot(&e))?;
    stream.finish().map_err(|e| cannot(&e))?;
    writer.finish().map_err(|e| cannot(&e))?;
    out.flush().map_err(|e| cannot(&e))?;
    Ok(())
}

/// Runs `trace vertex`.
pub fn trace_vertex(a: &VertexArgs) -> Result<Trace, Failure> {
    let input = VertexInput {
        point: DVec3::from_array(a.point),
        world_from_model: DMat4::IDENTITY,
        camera: a.camera.camera()?,
        viewport: a.viewport,
    };
    core_trace_vertex(&input)
        .map(|t| t.trace)
        .map_err(Failure::explained)
}

/// User plus system CPU time of this process (all threads) from `/proc/self/stat`, where the
/// platform has it (clock ticks of 1/100 s).
fn process_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let after_name = stat.rsplit(')').next()?;
    let fields: Vec<&str> = after_name.split_whitespace().collect();
    let utime: f64 = fields.get(11)?.parse().ok()?;
    let stime: f64 = fields.get(12)?.parse().ok()?;
    Some((utime + stime) / 100.0)
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[i.min(sorted.len() - 1)]
}

/// Runs `bench`.
pub fn run_bench(a: &BenchArgs) -> Result<(), Failure> {
    if !(1..=MAX_FRAMES).contains(&a.frames) {
        return Err(Failure::refused(
            format!("--frames must be 1–{MAX_FRAMES}, got {}", a.frames),
            format!("--frames muss 1–{MAX_FRAMES} sein, nicht {}", a.frames),
        ));
    }
    check_size(a.width, a.height)?;
    let pixels = a.frames * u64::from(a.width) * u64::from(a.height);
    if pixels > MAX_BENCH_PIXELS {
        return Err(Failure::refused(
            format!(
                "--frames × --width × --height must be at most {MAX_BENCH_PIXELS} pixels, got {pixels}"
            ),
            format!(
                "--frames × --width × --height darf höchstens {MAX_BENCH_PIXELS} Pixel sein, nicht {pixels}"
            ),
        ));
    }
    if a.threads > MAX_THREADS {
        return Err(Failure::refused(
            format!("--threads must be 0–{MAX_THREADS}, got {}", a.threads),
            format!("--threads muss 0–{MAX_THREADS} sein, nicht {}", a.threads),
        ));
    }
    // At most MAX_FRAMES, so the timings below are small.
    let frames = a.frames as usize;
    if !(a.distance.is_finite() && a.distance > 0.1) {
        return Err(Failure::refused(
            "--distance must be a finite number greater than the near distance 0.1",
            "--distance muss eine endliche Zahl größer als der near-Abstand 0.1 sein",
        ));
    }
    if a.distance > MAX_DISTANCE {
        return Err(Failure::refused(
            format!(
                "--distance must be at most {MAX_DISTANCE} (the mesh has extent 2), got {}",
                short(a.distance)
            ),
            format!(
                "--distance darf höchstens {MAX_DISTANCE} sein (das Netz hat die Ausdehnung 2), nicht {}",
                short(a.distance)
            ),
        ));
    }
    let mesh = match &a.mesh {
        Some(p) => load_mesh(p)?,
        None => Mesh::bench_default(),
    };
    let work = mesh.triangles.len() as u64 * a.frames;
    if work > MAX_BENCH_TRIANGLES {
        return Err(Failure::refused(
            format!(
                "--frames × the mesh's {} triangles must be at most {MAX_BENCH_TRIANGLES}, got {work}",
                mesh.triangles.len()
            ),
            format!(
                "--frames × die {} Dreiecke des Netzes darf höchstens {MAX_BENCH_TRIANGLES} sein, nicht {work}",
                mesh.triangles.len()
            ),
        ));
    }
    let mut fb = framebuffer(a.width, a.height)?;
    if a.method == MethodArg::Raytrace {
        return run_ray_bench(a, mesh, frames, &mut fb);
    }
    let plain_scene = BenchScene::new(mesh, a.distance);
    let mut bench_scene = plain_scene.clone();
    let textured = match a.texture.image()? {
        Some(img) => {
            bench_scene.set_texture(
                MaterialTexture::Image(Texture::new(img)),
                cg_core::render::Texturing {
                    sampler: a.texture.sampler(),
                    affine: a.texture.affine,
                    ..cg_core::render::Texturing::default()
                },
            );
            true
        }
        None => false,
    };
    let mut renderer = Renderer::new(Workers::new(a.threads));
    let background = Vec3::new(0.2, 0.2, 0.25);
    // Warm up the scratch buffers, then time.
    bench_scene
        .render(&mut renderer, 0, &mut fb)
        .map_err(Failure::explained)?;
    let mut frame_ms = Vec::with_capacity(frames);
    let mut last = None;
    let cpu_start = process_cpu_seconds();
    for i in 0..frames {
        let t = std::time::Instant::now();
        let frame = bench_scene
            .render(&mut renderer, i, &mut fb)
            .map_err(Failure::explained)?;
        frame_ms.push(t.elapsed().as_secs_f64() * 1e3);
        last = Some(frame);
    }
    let cpu_ms_per_frame = cpu_start
        .zip(process_cpu_seconds())
        .map(|(s, e)| (e - s) * 1e3 / frames as f64);
    let covered = bench::covered_pixels(&fb, background);
    let mut clear_ms = Vec::with_capacity(frames);
    for _ in 0..frames {
        let t = std::time::Instant::now();
        bench::clear(&mut fb, background);
        std::hint::black_box(&fb.colour);
        clear_ms.push(t.elapsed().as_secs_f64() * 1e3);
    }
    // With a texture, the untextured frames of the same run are the baseline of its cost:
    // interleaved with textured ones so that both see the same load on the machine.
    let mut plain_ms = Vec::new();
    if textured {
        let mut plain = plain_scene;
        let mut textured_ms = Vec::with_capacity(frames);
        for i in 0..frames {
            let t = std::time::Instant::now();
            plain
                .render(&mut renderer, i, &mut fb)
                .map_err(Failure::explained)?;
            plain_ms.push(t.elapsed().as_secs_f64() * 1e3);
            let t = std::time::Instant::now();
            bench_scene
                .render(&mut renderer, i, &mut fb)
                .map_err(Failure::explained)?;
            textured_ms.push(t.elapsed().as_secs_f64() * 1e3);
        }
        frame_ms.extend(textured_ms);
        plain_ms.sort_by(f64::total_cmp);
    }
    frame_ms.sort_by(f64::total_cmp);
    clear_ms.sort_by(f64::total_cmp);
    let p50 = percentile(&frame_ms, 0.5);
    let clear_p50 = percentile(&clear_ms, 0.5);
    let untextured_p50 = textured.then(|| percentile(&plain_ms, 0.5));
    let triangles = bench_scene.triangles();
    let pixels = u64::from(a.width) * u64::from(a.height);
    let stats = last.map(|f| f.stats).unwrap_or_default();
    let load = std::fs::read_to_string("/proc/loadavg").ok().and_then(|s| {
        s.split_whitespace()
            .next()
            .and_then(|x| x.parse::<f64>().ok())
    });
    let report = serde_json::json!({
        "p50_ms": p50,
        "min_ms": frame_ms.first().copied().unwrap_or(f64::NAN),
        "p90_ms": percentile(&frame_ms, 0.9),
        "frames": a.frames,
        "triangles": triangles,
        "covered_pixels": covered,
        "threads": renderer.workers().threads(),
        "width": a.width,
        "height": a.height,
        "distance": a.distance,
        "mtriangles_per_s": triangles as f64 / (p50 / 1e3) / 1e6,
        "mpixels_per_s": pixels as f64 / (p50 / 1e3) / 1e6,
        "baseline_clear_p50_ms": clear_p50,
        "ratio_to_clear": p50 / clear_p50,
        "rasterised_triangles": stats.rasterised,
        "culled_triangles": stats.culled,
        "clipped_triangles": stats.clipped,
        "fragments": stats.fragments,
        "cpu_ms_per_frame": cpu_ms_per_frame,
        "load_average_1min": load,
        "lighting_kernel": cg_core::render::lighting_kernel(),
        "textured": textured,
        "untextured_p50_ms": untextured_p50,
        "ratio_to_untextured": untextured_p50.map(|u| p50 / u),
    });
    let text = match a.format {
        BenchFormat::Json => serde_json::to_string_pretty(&report).unwrap_or_default(),
        BenchFormat::Text => format!(
            "bench scene: {triangles} triangles, {}×{} pixels, distance {}, {} frames, {} threads\n\
             frame p50 {p50:.2} ms, min {:.2} ms, p90 {:.2} ms\n\
             {:.1} Mtriangles/s, {:.1} Mpixels/s, {covered} covered pixels\n\
             baseline (clear the framebuffer) p50 {clear_p50:.3} ms; a frame costs {:.1} clears\n\
             CPU time {} ms per frame (all threads); load average {}; lighting kernel {}",
            a.width,
            a.height,
            a.distance,
            a.frames,
            renderer.workers().threads(),
            frame_ms.first().copied().unwrap_or(f64::NAN),
            percentile(&frame_ms, 0.9),
            triangles as f64 / (p50 / 1e3) / 1e6,
            pixels as f64 / (p50 / 1e3) / 1e6,
            p50 / clear_p50,
            cpu_ms_per_frame.map_or("unknown".to_string(), |c| format!("{c:.2}")),
            load.map_or("unknown".to_string(), |l| format!("{l:.2}")),
            cg_core::render::lighting_kernel(),
        ) + &untextured_p50.map_or(String::new(), |u| {
            format!(
                "\ntextured: untextured frame p50 {u:.2} ms in the same run; the texture costs {:.2}× the untextured frame",
                p50 / u
            )
        }),
    };
    write_output(None, &text)?;
    Ok(())
}

/// Runs `bench --method raytrace`: the ray-cast bench scene, with the rasteriser's bench frame
/// of the same mesh measured in the same run as the baseline.
fn run_ray_bench(
    a: &BenchArgs,
    mesh: Mesh,
    frames: usize,
    fb: &mut Framebuffer,
) -> Result<(), Failure> {
    use cg_core::raytrace::cast::RayBench;
    let workers = Workers::new(a.threads);
    let build = std::time::Instant::now();
    let rb = RayBench::new(mesh.clone(), a.distance, a.shadows).map_err(Failure::explained)?;
    let build_ms = build.elapsed().as_secs_f64() * 1e3;
    let mut stats = rb.frame(fb, workers).map_err(Failure::explained)?;
    let mut frame_ms = Vec::with_capacity(frames);
    for _ in 0..frames {
        let t = std::time::Instant::now();
        stats = rb.frame(fb, workers).map_err(Failure::explained)?;
        frame_ms.push(t.elapsed().as_secs_f64() * 1e3);
    }
    // The baseline: the rasteriser's bench frame of the same mesh, size and distance.
    let mut bench_scene = BenchScene::new(mesh, a.distance);
    let mut renderer = Renderer::new(workers);
    let mut raster_ms = Vec::with_capacity(frames);
    for i in 0..=frames {
        let t = std::time::Instant::now();
        bench_scene
            .render(&mut renderer, i, fb)
            .map_err(Failure::explained)?;
        if i > 0 {
            raster_ms.push(t.elapsed().as_secs_f64() * 1e3);
        }
    }
    frame_ms.sort_by(f64::total_cmp);
    raster_ms.sort_by(f64::total_cmp);
    let p50 = percentile(&frame_ms, 0.5);
    let raster_p50 = percentile(&raster_ms, 0.5);
    let rays = stats.rays();
    let mrays = rays as f64 / (p50 / 1e3) / 1e6;
    let report = serde_json::json!({
        "method": "raytrace",
        "p50_ms": p50,
        "min_ms": frame_ms.first().copied().unwrap_or(f64::NAN),
        "p90_ms": percentile(&frame_ms, 0.9),
        "frames": a.frames,
        "width": a.width,
        "height": a.height,
        "distance": a.distance,
        "shadows": a.shadows,
        "rays_per_frame": rays,
        "primary_rays": stats.primary,
        "shadow_rays": stats.shadow,
        "hits": stats.hits,
        "mrays_per_s": mrays,
        "threads": workers.threads(),
        "accel": "bvh-sah-binned",
        "bvh_nodes": rb.caster.bvh.node_count(),
        "bvh_build_ms": build_ms,
        "triangle_tests_per_ray": stats.tests as f64 / rays.max(1) as f64,
        "triangles": rb.caster.triangles.tris.len(),
        "baseline_raster_p50_ms": raster_p50,
        "ratio_to_raster": p50 / raster_p50,
    });
    let text = match a.format {
        BenchFormat::Json => serde_json::to_string_pretty(&report).unwrap_or_default(),
        BenchFormat::Text => format!(
            "ray-cast bench: {} triangles, {}×{} pixels, distance {}, {} frames, {} threads, shadows {}\n\
             frame p50 {p50:.2} ms, min {:.2} ms; {rays} rays per frame ({} hits), {mrays:.2} Mrays/s\n\
             baseline (the rasterised bench frame) p50 {raster_p50:.2} ms; a ray-cast frame costs {:.2} raster frames",
            rb.caster.triangles.tris.len(),
            a.width,
            a.height,
            a.distance,
            a.frames,
            workers.threads(),
            a.shadows,
            frame_ms.first().copied().unwrap_or(f64::NAN),
            stats.hits,
            p50 / raster_p50,
        ),
    };
    write_output(None, &text)?;
    Ok(())
}

/// `value` of `flag` within `lo`–`hi`, or the one-line refusal in both languages.
fn in_range<T: PartialOrd + Copy + std::fmt::Display>(
    flag: &str,
    value: T,
    lo: T,
    hi: T,
) -> Result<(), Failure> {
    if (lo..=hi).contains(&value) {
        return Ok(());
    }
    Err(Failure::refused(
        format!("{flag} must be {lo}–{hi}, got {value}"),
        format!("{flag} muss {lo}–{hi} sein, nicht {value}"),
    ))
}
