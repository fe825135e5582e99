//! Framebuffer passes rendered by the core's 3D renderer (SYLLABUS 9): transparency in the
//! right and the wrong order with a billboard sprite, the stencil mask of a mirror in three
//! passes, motion blur with two ping-pong buffers, and antialiasing by jittered rendering and
//! accumulation.
//!
//! Every image is a frame of [`Renderer`] (Phong shading, one point light): the transparent
//! items in its blended pass ([`Renderer::render`]), the mirror's passes with
//! [`Renderer::draw`] and its [`DrawState`] (stencil, depth and colour switches), the jittered
//! and the moving frames by [`multipass`]. The renderer is deterministic, so the images are the
//! same on every machine and for any number of workers (the golden images of
//! `core/tests/passes_golden.rs`). An image shows the framebuffer's RGB (alpha 255).

use crate::i18n::{Entry, Message, e};
use crate::render::mesh::{Material, Mesh};
use crate::render::{
    Camera, DrawItem, DrawState, Framebuffer, Light, LightKind, RenderError, RenderSettings,
    Renderer, Scene, Shading, TransparentOrder, Workers, multipass, transform,
};
use crate::texture::MaterialTexture;
use crate::trace::{Step, Table, Trace, Value};
use glam::{DMat4, DVec3, Vec3};
use serde::{Deserialize, Serialize};

/// Which scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PassScene {
    /// Opaque first, transparent back to front, beside the wrong order.
    #[default]
    Transparency,
    /// The mirror: stencil mask, reflected scene inside it, the mirror and the scene.
    StencilMirror,
    /// Motion blur with two ping-pong buffers.
    MotionBlur,
    /// Antialiasing by jittered rendering and accumulation.
    Accumulation,
}

/// The scene and the image size.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct PassesInput {
    /// Which scene.
    pub scene: PassScene,
    /// Width and height of each image in pixels (16–512).
    pub size: u32,
}

impl Default for PassesInput {
    fn default() -> Self {
        Self {
            scene: PassScene::Transparency,
            size: 96,
        }
    }
}

/// Why the passes cannot be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PassesError {
    /// A size outside 16–512.
    #[error("the image size {value} lies outside 16–512")]
    Size {
        /// The value given.
        value: u32,
    },
    /// The renderer refused a pass (not expected for the built-in scenes).
    #[error("{0}")]
    Render(RenderError),
}

impl crate::Explain for PassesError {
    fn message(&self) -> Message {
        match self {
            PassesError::Size { value } => {
                Message::new("passes.err.size").arg("value", i64::from(*value))
            }
            PassesError::Render(e) => e.message(),
        }
    }
}

/// An RGBA8 image, rows first.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    /// Width and height.
    pub size: u32,
    /// `size × size × 4` bytes.
    pub rgba: Vec<u8>,
}

/// One pass: what it shows and its image.
#[derive(Debug, Clone, PartialEq)]
pub struct Pass {
    /// Its title (a catalogue key).
    pub title: &'static str,
    /// The image after the pass.
    pub image: Image,
}

/// The traced passes of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Passes {
    /// The trace: one step per pass.
    pub trace: Trace,
    /// The passes in order.
    pub passes: Vec<Pass>,
}

/// One drawn pass before it is traced: its title key, message, image and table cells.
type Drawn = (&'static str, Message, Image, [&'static str; 3]);

/// The image shown for a framebuffer's colour: its RGB with alpha 255 (the alpha channel the
/// blending wrote is not part of the picture).
fn image_of(n: u32, rgba: &[u8]) -> Image {
    let rgba = rgba
        .chunks_exact(4)
        .flat_map(|c| [c[0], c[1], c[2], 255])
        .collect();
    Image { size: n, rgba }
}

/// The stencil as an image: white where it is set, black elsewhere.
fn stencil_image(n: u32, fb: &Framebuffer) -> Image {
    let rgba = fb
        .stencil
        .iter()
        .flat_map(|&s| if s > 0 { [255; 4] } else { [0, 0, 0, 255] })
        .collect();
    Image { size: n, rgba }
}

const BACK: Vec3 = Vec3::new(0.92, 0.92, 0.9);

/// A lit material of colour `diffuse` and opacity `opacity`.
fn material(diffuse: Vec3, opacity: f32) -> Material {
    Material {
        name: String::new(),
        ambient: diffuse * 0.35,
        diffuse,
        specular: Vec3::splat(0.25),
        shininess: 24.0,
        opacity,
        ..Material::default()
    }
}

/// `mesh` in one material.
fn painted(mut mesh: Mesh, m: Material) -> Mesh {
    mesh.face_material = vec![0; mesh.triangles.len()];
    mesh.vertex_material = vec![0; mesh.positions.len()];
    mesh.materials = vec![m];
    mesh
}

/// The unit square `[-1, 1]²` of the xy plane facing +z.
fn square(m: Material) -> Mesh {
    painted(Mesh::plane(1).unwrap_or_else(|_| Mesh::cube()), m)
}

/// `T(t) · S(s)`.
fn placed(t: DVec3, s: DVec3) -> DMat4 {
    DMat4::from_translation(t) * DMat4::from_scale(s)
}

/// The xy square turned into the floor y = `y` (its normal +z turned to +y).
fn floor_at(y: f64, half: f64) -> DMat4 {
    DMat4::from_translation(DVec3::new(0.0, y, 0.0))
        * transform::rotation_x(-std::f64::consts::FRAC_PI_2)
        * DMat4::from_scale(DVec3::splat(half))
}

fn light() -> Light {
    Light {
        ambient: Vec3::splat(0.6),
        ..Light::white_point(Vec3::new(2.5, 5.0, 4.5))
    }
}

fn settings() -> RenderSettings {
    RenderSettings {
        shading: Shading::Phong,
        background: BACK,
        ..RenderSettings::default()
    }
}

fn push(scene: &mut Scene, mesh: Mesh, world_from_model: DMat4) {
    scene.meshes.push(mesh);
    scene.items.push(DrawItem {
        mesh: scene.meshes.len() - 1,
        world_from_model,
    });
}

/// A soft round sprite: white, alpha `1 − r²` inside the disc of radius 1 (0 outside).
fn sprite_texture() -> Option<MaterialTexture> {
    const N: u32 = 32;
    let texels = (0..N * N)
        .map(|k| {
            let (i, j) = (f64::from(k % N), f64::from(k / N));
            let (x, y) = (
                (i + 0.5) / f64::from(N) * 2.0 - 1.0,
                (j + 0.5) / f64::from(N) * 2.0 - 1.0,
            );
            #[allow(clippy::cast_possible_truncation)]
            let a = (255.0 * (1.0 - (x * x + y * y)).max(0.0)) as f32;
            [255.0, 255.0, 255.0, a]
        })
        .collect();
    let image = crate::texture::Image::new(N, N, texels).ok()?;
    Some(MaterialTexture::Image(crate::texture::Texture::new(image)))
}

/// The camera of the transparency scene.
fn transparency_camera() -> Camera {
    Camera {
        eye: DVec3::new(0.0, 1.4, 4.6),
        target: DVec3::new(0.0, 0.7, 0.0),
        ..Camera::default()
    }
}

/// The transparency scene: a floor, a back wall and a box (opaque); then, submitted front to
/// back, a red, a green and a blue square at 50 % and a billboard sprite, a round yellow
/// particle (a textured square facing the camera, its alpha from the texture).
fn transparency_scene(with_transparent: bool) -> Scene {
    let mut s = Scene {
        lights: vec![light()],
        ..Scene::default()
    };
    let grey = material(Vec3::new(0.6, 0.62, 0.66), 1.0);
    push(&mut s, square(grey), floor_at(0.0, 4.0));
    let wall = material(Vec3::new(0.5, 0.52, 0.6), 1.0);
    push(
        &mut s,
        square(wall),
        placed(DVec3::new(0.0, 1.5, -1.6), DVec3::new(4.0, 1.5, 1.0)),
    );
    let dark = material(Vec3::new(0.25, 0.27, 0.34), 1.0);
    push(
        &mut s,
        painted(Mesh::cube(), dark),
        placed(DVec3::new(0.75, 0.4, -0.35), DVec3::splat(0.4)) * transform::rotation_y(0.4),
    );
    if with_transparent {
        for (colour, centre) in [
            (Vec3::new(0.95, 0.1, 0.1), DVec3::new(-0.45, 0.85, 1.0)),
            (Vec3::new(0.1, 0.85, 0.2), DVec3::new(0.0, 0.65, 0.3)),
            (Vec3::new(0.1, 0.25, 0.95), DVec3::new(0.5, 0.95, -0.8)),
        ] {
            push(
                &mut s,
                square(material(colour, 0.5)),
                placed(centre, DVec3::splat(0.55)),
            );
        }
        let view = transparency_camera().view_from_world().unwrap_or_default();
        let mut sprite = material(Vec3::new(1.0, 0.85, 0.25), 0.95);
        sprite.texture = sprite_texture().map(std::sync::Arc::new);
        push(
            &mut s,
            square(sprite),
            multipass::billboard(&view, DVec3::new(-1.2, 1.55, -0.2), 0.35),
        );
    }
    s
}

fn transparency(n: u32) -> Result<Vec<Drawn>, RenderError> {
    let mut r = Renderer::new(Workers::new(0));
    let camera = transparency_camera();
    let mut fb = Framebuffer::new(n, n)?;
    let mut out = Vec::new();
    r.render(&transparency_scene(false), &camera, &settings(), &mut fb)?;
    out.push((
        "passes.t.opaque",
        Message::new("passes.msg.t.opaque"),
        image_of(n, &fb.colour),
        [
            "passes.cell.opaque",
            "passes.cell.on",
            "passes.cell.write_on",
        ],
    ));
    let scene = transparency_scene(true);
    r.render(&scene, &camera, &settings(), &mut fb)?;
    out.push((
        "passes.t.right",
        Message::new("passes.msg.t.right"),
        image_of(n, &fb.colour),
        [
            "passes.cell.back_to_front",
            "passes.cell.on",
            "passes.cell.off",
        ],
    ));
    let wrong = RenderSettings {
        transparent_order: TransparentOrder::Submission,
        ..settings()
    };
    r.render(&scene, &camera, &wrong, &mut fb)?;
    out.push((
        "passes.t.wrong",
        Message::new("passes.msg.t.wrong"),
        image_of(n, &fb.colour),
        [
            "passes.cell.front_to_back",
            "passes.cell.on",
            "passes.cell.off",
        ],
    ));
    Ok(out)
}

/// The camera of the mirror scene.
fn mirror_camera() -> Camera {
    Camera {
        eye: DVec3::new(0.0, 2.3, 3.4),
        target: DVec3::new(0.0, 0.2, 0.0),
        ..Camera::default()
    }
}

/// The objects standing on the mirror (a red box and a blue ball, near its edges so that
/// their reflections would reach past it).
fn mirror_objects(world_from_world: DMat4) -> Scene {
    let mut s = Scene {
        lights: vec![light()],
        ..Scene::default()
    };
    let red = material(Vec3::new(0.85, 0.3, 0.2), 1.0);
    push(
        &mut s,
        painted(Mesh::cube(), red),
        world_from_world
            * placed(DVec3::new(-0.6, 0.45, 0.5), DVec3::splat(0.45))
            * transform::rotation_y(0.5),
    );
    let blue = material(Vec3::new(0.2, 0.45, 0.85), 1.0);
    let ball = Mesh::uv_sphere(32, 16).unwrap_or_else(|_| Mesh::cube());
    push(
        &mut s,
        painted(ball, blue),
        world_from_world * placed(DVec3::new(0.8, 0.75, -0.5), DVec3::splat(0.5)),
    );
    // The light is reflected with the objects, so the reflection is lit as seen in the mirror.
    if let LightKind::Point { position } = &mut s.lights[0].kind {
        *position = world_from_world
            .transform_point3(position.as_dvec3())
            .as_vec3();
    }
    s
}

/// The mirror: the floor square y = 0, light blue glass at 35 %.
fn mirror_glass() -> Scene {
    let mut s = Scene {
        lights: vec![light()],
        ..Scene::default()
    };
    push(
        &mut s,
        square(material(Vec3::new(0.7, 0.85, 1.0), 0.35)),
        floor_at(0.0, 1.2),
    );
    s
}

fn mirror(n: u32) -> Result<Vec<Drawn>, RenderError> {
    let mut r = Renderer::new(Workers::new(0));
    let camera = mirror_camera();
    let settings = settings();
    let mut fb = Framebuffer::new(n, n)?;
    fb.clear(BACK);
    let mut out = Vec::new();
    let mask = DrawState {
        colour_write: false,
        depth_write: false,
        stencil_write: Some(1),
        ..DrawState::OPAQUE
    };
    r.draw(&mirror_glass(), &camera, &settings, &mask, &mut fb)?;
    out.push((
        "passes.m.stencil",
        Message::new("passes.msg.m.stencil"),
        stencil_image(n, &fb),
        [
            "passes.cell.mirror",
            "passes.cell.off",
            "passes.cell.write1",
        ],
    ));
    let inside = DrawState {
        stencil_equal: Some(1),
        front_clockwise: true,
        ..DrawState::OPAQUE
    };
    let flip = multipass::reflection(DVec3::ZERO, DVec3::Y);
    r.draw(&mirror_objects(flip), &camera, &settings, &inside, &mut fb)?;
    out.push((
        "passes.m.reflected",
        Message::new("passes.msg.m.reflected"),
        image_of(n, &fb.colour),
        [
            "passes.cell.reflected",
            "passes.cell.on",
            "passes.cell.equal1",
        ],
    ));
    // The glass lies in front of the reflection (which is below the floor), so the depth
    // test keeps it; like every transparent surface it does not write its depth. The objects
    // above the floor are nearer than their reflections, so they pass the test after it.
    r.draw(
        &mirror_glass(),
        &camera,
        &settings,
        &DrawState::TRANSPARENT,
        &mut fb,
    )?;
    let objects = mirror_objects(DMat4::IDENTITY);
    r.draw(&objects, &camera, &settings, &DrawState::OPAQUE, &mut fb)?;
    out.push((
        "passes.m.final",
        Message::new("passes.msg.m.final"),
        image_of(n, &fb.colour),
        [
            "passes.cell.glass_scene",
            "passes.cell.on",
            "passes.cell.off",
        ],
    ));
    Ok(out)
}

/// The weight of the new frame in motion blur.
const BLUR_WEIGHT: f32 = 0.5;

fn motion_blur(n: u32) -> Result<Vec<Drawn>, RenderError> {
    const FRAMES: u32 = 6;
    let camera = Camera {
        eye: DVec3::new(0.0, 1.2, 4.2),
        target: DVec3::new(0.0, 0.3, 0.0),
        ..Camera::default()
    };
    let scenes: Vec<Scene> = (0..FRAMES)
        .map(|k| {
            let t = f64::from(k);
            let mut s = Scene {
                lights: vec![light()],
                ..Scene::default()
            };
            push(
                &mut s,
                square(material(Vec3::new(0.6, 0.62, 0.66), 1.0)),
                floor_at(-0.4, 5.0),
            );
            let cube = painted(Mesh::cube(), material(Vec3::new(0.85, 0.3, 0.2), 1.0));
            push(
                &mut s,
                cube,
                placed(DVec3::new(-1.25 + 0.5 * t, 0.3, 0.0), DVec3::splat(0.35))
                    * transform::rotation_y(0.35 * t),
            );
            s
        })
        .collect();
    let mut r = Renderer::new(Workers::new(0));
    let steps = multipass::motion_blur(&mut r, &scenes, &camera, &settings(), (n, n), BLUR_WEIGHT)?;
    Ok(steps
        .iter()
        .enumerate()
        .map(|(k, st)| {
            let (into, from) = if st.written == 0 {
                ("A", "B")
            } else {
                ("B", "A")
            };
            (
                "passes.b.frame",
                Message::new(if k == 0 {
                    "passes.msg.b.first"
                } else {
                    "passes.msg.b.frame"
                })
                .arg("k", i64::try_from(k + 1).unwrap_or(0))
                .arg("into", into)
                .arg("from", from),
                image_of(n, &st.accumulated),
                ["passes.cell.frame", "passes.cell.half", "passes.cell.swap"],
            )
        })
        .collect())
}

fn accumulation(n: u32) -> Result<Vec<Drawn>, RenderError> {
    let camera = Camera {
        eye: DVec3::new(0.0, 0.0, 4.0),
        ..Camera::default()
    };
    let mut s = Scene {
        lights: vec![light()],
        ..Scene::default()
    };
    push(
        &mut s,
        painted(Mesh::cube(), material(Vec3::new(0.2, 0.35, 0.8), 1.0)),
        transform::rotation_z(0.35)
            * transform::rotation_x(0.5)
            * DMat4::from_scale(DVec3::splat(0.7)),
    );
    let mut r = Renderer::new(Workers::new(0));
    let mut out = Vec::new();
    for (side, key) in [
        (1u32, "passes.cell.k1"),
        (2, "passes.cell.k4"),
        (4, "passes.cell.k16"),
    ] {
        let jitters = multipass::jitter_grid(side);
        let steps = multipass::accumulate(&mut r, &s, &camera, &settings(), (n, n), &jitters)?;
        let last = steps.last().map_or(&[][..], |st| st.accumulated.as_slice());
        out.push((
            "passes.a.k",
            Message::new("passes.msg.a.k").arg("k", i64::from(side * side)),
            image_of(n, last),
            [key, "passes.cell.jitter", "passes.cell.weight"],
        ));
    }
    Ok(out)
}

/// Draws the passes of `input.scene` and traces each one.
pub fn passes(input: &PassesInput) -> Result<Passes, PassesError> {
    if !(16..=512).contains(&input.size) {
        return Err(PassesError::Size { value: input.size });
    }
    let n = input.size;
    let (title, drawn) = match input.scene {
        PassScene::Transparency => ("passes.title.transparency", transparency(n)),
        PassScene::StencilMirror => ("passes.title.mirror", mirror(n)),
        PassScene::MotionBlur => ("passes.title.blur", motion_blur(n)),
        PassScene::Accumulation => ("passes.title.accumulation", accumulation(n)),
    };
    let drawn = drawn.map_err(PassesError::Render)?;
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "passes.table",
        &[
            ("pass", "passes.col.pass"),
            ("drawn", "passes.col.drawn"),
            ("a", "passes.col.a"),
            ("b", "passes.col.b"),
        ],
    );
    let mut trace = Trace::new("passes", title, input_json, table);
    trace.pseudocode = vec!["passes.code.0".to_string()];
    let mut out = Vec::new();
    for (i, (key, message, image, cells)) in drawn.into_iter().enumerate() {
        let row = trace.table.rows.len();
        let s = trace.push(Step::new(0, message).row(row));
        trace.table.push(
            Some(s),
            vec![
                Value::Int(i64::try_from(i + 1).unwrap_or(0)),
                Value::from(cells[0]),
                Value::from(cells[1]),
                Value::from(cells[2]),
            ],
        );
        out.push(Pass { title: key, image });
    }
    trace.result = serde_json::json!({ "passes": out.len() });
    Ok(Passes { trace, passes: out })
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "passes.title.transparency",
        "Transparency: the drawing order",
        "Transparenz: die Zeichenreihenfolge",
    ),
    e(
        "passes.title.mirror",
        "A mirror with the stencil buffer",
        "Ein Spiegel mit dem Stencil-Puffer",
    ),
    e(
        "passes.title.blur",
        "Motion blur with two ping-pong buffers",
        "Bewegungsunschärfe mit zwei Ping-Pong-Puffern",
    ),
    e(
        "passes.title.accumulation",
        "Antialiasing by accumulation",
        "Antialiasing durch Akkumulation",
    ),
    e(
        "passes.err.size",
        "the image size {value} lies outside 16–512",
        "die Bildgröße {value} liegt außerhalb von 16–512",
    ),
    e("passes.table", "Passes", "Durchgänge"),
    e("passes.col.pass", "pass", "Durchgang"),
    e("passes.col.drawn", "drawn", "gezeichnet"),
    e("passes.col.a", "setting", "Einstellung"),
    e("passes.col.b", "buffer", "Puffer"),
    e(
        "passes.code.0",
        "one pass: draw into the framebuffer with the settings of the row",
        "ein Durchgang: mit den Einstellungen der Zeile in den Framebuffer zeichnen",
    ),
    e("passes.t.opaque", "opaque", "deckend"),
    e("passes.t.right", "right order", "richtige Reihenfolge"),
    e("passes.t.wrong", "wrong order", "falsche Reihenfolge"),
    e("passes.m.stencil", "stencil mask", "Stencil-Maske"),
    e("passes.m.reflected", "reflection", "Spiegelbild"),
    e(
        "passes.m.final",
        "3: mirror and scene",
        "3: Spiegel und Szene",
    ),
    e("passes.b.frame", "frame", "Bild"),
    e("passes.a.k", "samples", "Abtastwerte"),
    e(
        "passes.cell.opaque",
        "floor, wall and box (opaque)",
        "Boden, Wand und Kiste (deckend)",
    ),
    e("passes.cell.write_on", "depth writes on", "Tiefe schreiben"),
    e("passes.cell.on", "depth test on", "Tiefentest an"),
    e(
        "passes.cell.off",
        "depth writes off",
        "Tiefe nicht schreiben",
    ),
    e(
        "passes.cell.back_to_front",
        "transparent, back to front",
        "transparent, von hinten nach vorn",
    ),
    e(
        "passes.cell.front_to_back",
        "transparent in submission order, front to back",
        "transparent in Abgabereihenfolge, von vorn nach hinten",
    ),
    e(
        "passes.cell.mirror",
        "the mirror, no colour",
        "der Spiegel, keine Farbe",
    ),
    e("passes.cell.write1", "stencil ← 1", "Stencil ← 1"),
    e(
        "passes.cell.reflected",
        "the scene reflected",
        "die gespiegelte Szene",
    ),
    e(
        "passes.cell.equal1",
        "only where stencil = 1",
        "nur wo Stencil = 1",
    ),
    e(
        "passes.cell.glass_scene",
        "the glass blended, the scene",
        "das Glas gemischt, die Szene",
    ),
    e(
        "passes.cell.frame",
        "the frame at its time",
        "das Bild zu seiner Zeit",
    ),
    e(
        "passes.cell.half",
        "new = ½ frame + ½ old",
        "neu = ½ Bild + ½ alt",
    ),
    e("passes.cell.swap", "swap A and B", "A und B tauschen"),
    e(
        "passes.cell.k1",
        "1 sample per pixel",
        "1 Abtastwert je Pixel",
    ),
    e(
        "passes.cell.k4",
        "4 jittered samples",
        "4 verschobene Abtastwerte",
    ),
    e(
        "passes.cell.k16",
        "16 jittered samples",
        "16 verschobene Abtastwerte",
    ),
    e(
        "passes.cell.jitter",
        "projection moved < 1 pixel",
        "Projektion um < 1 Pixel verschoben",
    ),
    e(
        "passes.cell.weight",
        "each added with weight 1/k",
        "jedes mit Gewicht 1/k addiert",
    ),
    e(
        "passes.msg.t.opaque",
        "Pass 1: the opaque wall and box, with the depth test and depth writes on.",
        "Durchgang 1: die deckende Wand und die Kiste, mit Tiefentest und Schreiben der Tiefe.",
    ),
    e(
        "passes.msg.t.right",
        "Pass 2: the transparent squares (50 %) and the billboard sprite, sorted back to front by the view depth of their centres (blue, green, red), blended with SRC_ALPHA, ONE_MINUS_SRC_ALPHA; the depth test on (the box hides the blue one's lower part), depth writes off. Every square shows through the one in front. The sprite is a square that always faces the camera, its alpha from a round texture.",
        "Durchgang 2: die transparenten Quadrate (50 %) und das Billboard-Sprite, von hinten nach vorn nach der Sichttiefe ihrer Mittelpunkte sortiert (blau, grün, rot), gemischt mit SRC_ALPHA, ONE_MINUS_SRC_ALPHA; Tiefentest an (die Kiste verdeckt den unteren Teil des blauen), Tiefe nicht schreiben. Jedes Quadrat scheint durch das vordere hindurch. Das Sprite ist ein Quadrat, das immer zur Kamera zeigt, sein Alpha aus einer runden Textur.",
    ),
    e(
        "passes.msg.t.wrong",
        "The wrong order: the same pass with the transparent squares in submission order, front to back (red, green, blue). Where they overlap the farther one is blended last and looks as if it were in front: the blending operator is not commutative.",
        "Die falsche Reihenfolge: derselbe Durchgang mit den transparenten Quadraten in Abgabereihenfolge, von vorn nach hinten (rot, grün, blau). Wo sie sich überlappen, wird das hintere zuletzt gemischt und wirkt, als läge es vorn: der Mischoperator ist nicht kommutativ.",
    ),
    e(
        "passes.msg.m.stencil",
        "Pass 1: the mirror is drawn into the stencil buffer only (colour and depth writes off): 1 inside the mirror, 0 elsewhere (white and black here).",
        "Durchgang 1: der Spiegel wird nur in den Stencil-Puffer gezeichnet (ohne Farbe und Tiefe): 1 im Spiegel, sonst 0 (hier weiß und schwarz).",
    ),
    e(
        "passes.msg.m.reflected",
        "Pass 2: the scene reflected at the mirror's plane y = 0 (model matrices times the reflection, the light reflected too, front faces clockwise because the reflection turns every triangle over), drawn only where the stencil is 1: the reflection does not spill out of the mirror.",
        "Durchgang 2: die an der Spiegelebene y = 0 gespiegelte Szene (Modellmatrizen mal Spiegelung, das Licht mitgespiegelt, Vorderseiten im Uhrzeigersinn, weil die Spiegelung jedes Dreieck umdreht), nur gezeichnet, wo der Stencil 1 ist: das Spiegelbild reicht nicht über den Spiegel hinaus.",
    ),
    e(
        "passes.msg.m.final",
        "Pass 3: the mirror's glass (35 %) blended over the reflection, then the scene itself, opaque.",
        "Durchgang 3: das Glas des Spiegels (35 %) über das Spiegelbild gemischt, dann die Szene selbst, deckend.",
    ),
    e(
        "passes.msg.b.first",
        "Frame 1: the moving cube rendered at its time and copied into {into}; both buffers start as this frame.",
        "Bild 1: der bewegte Würfel zu seiner Zeit gerendert und nach {into} kopiert; beide Puffer beginnen mit diesem Bild.",
    ),
    e(
        "passes.msg.b.frame",
        "Frame {k}: the moving cube rendered at its time, blended into {into} as ½ frame + ½ of {from} (the result so far); then A and B swap. Older frames fade by half each time.",
        "Bild {k}: der bewegte Würfel zu seiner Zeit gerendert und in {into} als ½ Bild + ½ von {from} (dem bisherigen Ergebnis) gemischt; dann tauschen A und B. Ältere Bilder verblassen jedes Mal um die Hälfte.",
    ),
    e(
        "passes.msg.a.k",
        "{k} sample(s) per pixel: the cube rendered {k} times with the projection moved by less than a pixel (a regular grid of offsets inside the pixel), the images added with weight 1/{k}. Edge pixels get in-between colours; with one sample they are all or nothing (jagged).",
        "{k} Abtastwert(e) je Pixel: der Würfel {k}-mal mit um weniger als ein Pixel verschobener Projektion gerendert (ein regelmäßiges Gitter von Versätzen im Pixel), die Bilder mit Gewicht 1/{k} addiert. Kantenpixel bekommen Zwischenfarben; mit einem Abtastwert sind sie ganz oder gar nicht (treppig).",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Explain;
    use crate::render::pipeline::to_rgba8;

    fn pixel(img: &Image, x: u32, y: u32) -> [u8; 3] {
        let k = ((y * img.size + x) * 4) as usize;
        [img.rgba[k], img.rgba[k + 1], img.rgba[k + 2]]
    }

    #[test]
    fn every_scene_has_its_passes_and_bad_sizes_are_refused() {
        for (scene, count) in [
            (PassScene::Transparency, 3),
            (PassScene::StencilMirror, 3),
            (PassScene::MotionBlur, 6),
            (PassScene::Accumulation, 3),
        ] {
            let p = passes(&PassesInput { scene, size: 32 }).unwrap();
            assert_eq!(p.passes.len(), count, "{scene:?}");
            assert_eq!(p.trace.steps.len(), count, "{scene:?}");
            for pass in &p.passes {
                assert_eq!(pass.image.rgba.len(), 32 * 32 * 4);
                assert!(pass.image.rgba.chunks(4).all(|c| c[3] == 255));
            }
        }
        for size in [8, 600] {
            let e = passes(&PassesInput {
                size,
                ..PassesInput::default()
            })
            .unwrap_err();
            assert_eq!(e.message().key, "passes.err.size");
        }
    }

    #[test]
    fn the_orders_differ_only_where_transparent_squares_overlap() {
        let p = passes(&PassesInput::default()).unwrap();
        let (opaque, right, wrong) = (&p.passes[0].image, &p.passes[1].image, &p.passes[2].image);
        let differ = |a: &Image, b: &Image| {
            a.rgba
                .chunks(4)
                .zip(b.rgba.chunks(4))
                .filter(|(x, y)| x != y)
                .count()
        };
        assert!(differ(opaque, right) > 500);
        let d = differ(right, wrong);
        assert!(d > 20 && d < 2000, "{d}");
    }

    #[test]
    fn the_reflection_stays_inside_the_stencil() {
        let p = passes(&PassesInput {
            scene: PassScene::StencilMirror,
            size: 64,
        })
        .unwrap();
        let (stencil, reflected) = (&p.passes[0].image, &p.passes[1].image);
        let back = to_rgba8(BACK);
        let mut inside_drawn = 0;
        for y in 0..64 {
            for x in 0..64 {
                let c = pixel(reflected, x, y);
                if pixel(stencil, x, y) == [0, 0, 0] {
                    assert_eq!(c, [back[0], back[1], back[2]], "({x}, {y})");
                } else if c != [back[0], back[1], back[2]] {
                    inside_drawn += 1;
                }
            }
        }
        assert!(inside_drawn > 100, "{inside_drawn}");
    }

    #[test]
    fn accumulation_softens_edges() {
        let a = passes(&PassesInput {
            scene: PassScene::Accumulation,
            size: 64,
        })
        .unwrap();
        let distinct = |img: &Image| {
            let mut v: Vec<[u8; 4]> = img
                .rgba
                .chunks(4)
                .map(|c| [c[0], c[1], c[2], c[3]])
                .collect();
            v.sort_unstable();
            v.dedup();
            v.len()
        };
        assert!(distinct(&a.passes[2].image) > distinct(&a.passes[0].image));
    }
}
