//! The 3D view of the textures panel: a textured scene rendered by the core twice (texture
//! coordinates perspective-correct and affine), and the pixel trace of the chosen pixel with
//! what the sampler did there.

use cg_core::render::trace::{PixelTrace, trace_pixel};
use cg_core::render::{
    Camera, DrawItem, Framebuffer, Light, Mesh, RenderError, RenderSettings, Renderer, Scene,
    Shading, Texturing, Workers,
};
use cg_core::texture::cube::CubeMap;
use cg_core::texture::{
    Filter, Image, MaterialTexture, MipMode, Sampler, TexFunction, Texture, Wrap,
};
use glam::{DMat4, DVec3, Vec3};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The size of the rendered pictures.
pub const PICTURE_W: u32 = 200;
/// The height of the rendered pictures.
pub const PICTURE_H: u32 = 150;

/// The scenes of the 3D view.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum TexScene {
    /// A checkered floor receding to the horizon (moiré without mip-maps).
    #[default]
    Floor,
    /// A checkered sphere (texture coordinates from longitude and latitude).
    Sphere,
    /// A cube with a cube map of its own directions.
    CubeMap,
    /// A mirror sphere in a sky: environment mapping.
    Mirror,
    /// Newell's teapot, the checkerboard once on each of its 32 Bézier patches.
    Teapot,
}

impl TexScene {
    /// The scenes with their English and German names.
    pub const CHOICES: &'static [(TexScene, (&'static str, &'static str))] = &[
        (TexScene::Floor, ("Floor", "Boden")),
        (TexScene::Sphere, ("Sphere", "Kugel")),
        (TexScene::Teapot, ("Utah teapot", "Utah-Teapot")),
        (TexScene::CubeMap, ("Cube map", "Cube-Map")),
        (TexScene::Mirror, ("Mirror sphere", "Spiegelkugel")),
    ];
}

/// The switches of the 3D view and the pixel followed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(default)]
pub struct SceneInput {
    /// The scene.
    pub scene: TexScene,
    /// Nearest or bilinear.
    pub filter: Filter,
    /// Mip-mapping.
    pub mip: MipMode,
    /// Wrap of both axes.
    pub wrap: Wrap,
    /// Interpolate affinely (the picture traced; both are drawn).
    pub affine: bool,
    /// Modulate or replace.
    pub function: TexFunction,
    /// The pixel followed (in the picture).
    pub pixel: [u32; 2],
}

impl Default for SceneInput {
    fn default() -> Self {
        Self {
            scene: TexScene::Floor,
            filter: Filter::Bilinear,
            mip: MipMode::Off,
            wrap: Wrap::Repeat,
            affine: false,
            function: TexFunction::Modulate,
            pixel: [100, 73],
        }
    }
}

impl SceneInput {
    /// The render settings (perspective-correct or affine as asked).
    pub fn settings(&self, affine: bool) -> RenderSettings {
        RenderSettings {
            shading: Shading::Phong,
            background: Vec3::new(0.12, 0.13, 0.16),
            texturing: Texturing {
                sampler: Sampler {
                    filter: self.filter,
                    wrap_s: self.wrap,
                    wrap_t: self.wrap,
                    mip: self.mip,
                },
                function: self.function,
                affine,
            },
            ..RenderSettings::default()
        }
    }
}

/// The checkerboard of the floor and the sphere: 8 × 8 squares of 16 texels (128 × 128).
pub fn checker_texture() -> Arc<Texture> {
    Arc::new(Texture::new(
        Image::checker_scaled(8, 16).unwrap_or_else(|_| fallback_image()),
    ))
}

fn fallback_image() -> Image {
    Image {
        width: 1,
        height: 1,
        texels: vec![[255.0; 4]],
    }
}

fn with_texture(mut mesh: Mesh, tex: MaterialTexture) -> Mesh {
    let t = Arc::new(tex);
    for m in &mut mesh.materials {
        m.texture = Some(t.clone());
        m.diffuse = Vec3::ONE;
        m.ambient = Vec3::splat(0.25);
        m.specular = Vec3::splat(0.25);
    }
    mesh
}

/// The scene, its camera and (for image textures) the texture.
pub fn scene_of(which: TexScene) -> (Scene, Camera, Option<Arc<Texture>>) {
    let light = Light::white_point(Vec3::new(2.0, 4.0, 3.0));
    let checker = checker_texture();
    match which {
        TexScene::Floor => {
            let plane = Mesh::plane(8).unwrap_or_else(|_| Mesh::cube());
            let mut plane = with_texture(plane, MaterialTexture::Image((*checker).clone()));
            // Four repeats of the board in each direction.
            for t in &mut plane.uvs {
                *t *= 4.0;
            }
            let world_from_model = DMat4::from_translation(DVec3::new(0.0, -0.5, -9.0))
                * DMat4::from_scale(DVec3::new(4.0, 1.0, 10.0))
                * DMat4::from_rotation_x(-std::f64::consts::FRAC_PI_2);
            let scene = Scene {
                meshes: vec![plane],
                items: vec![DrawItem {
                    mesh: 0,
                    world_from_model,
                }],
                lights: vec![Light::white_point(Vec3::new(0.0, 3.0, 2.0))],
            };
            let camera = Camera {
                eye: DVec3::new(0.0, 0.0, 1.0),
                target: DVec3::new(0.0, -0.15, -1.0),
                far: 40.0,
                ..Camera::default()
            };
            (scene, camera, Some(checker))
        }
        TexScene::Sphere => {
            let sphere = Mesh::uv_sphere(48, 24).unwrap_or_else(|_| Mesh::cube());
            let sphere = with_texture(sphere, MaterialTexture::Image((*checker).clone()));
            let camera = Camera {
                eye: DVec3::new(0.0, 0.8, 3.0),
                ..Camera::default()
            };
            (
                Scene::single(sphere, DMat4::IDENTITY, light),
                camera,
                Some(checker),
            )
        }
        TexScene::Teapot => {
            let teapot = Mesh::teapot_textured(8).unwrap_or_else(|_| Mesh::cube());
            let teapot = with_texture(teapot, MaterialTexture::Image((*checker).clone()));
            // Scaled to the height of the sphere, centred on the origin.
            let world_from_model = DMat4::from_scale(DVec3::splat(0.42))
                * DMat4::from_translation(DVec3::new(-0.2, -1.5, 0.0));
            let camera = Camera {
                eye: DVec3::new(1.2, 1.3, 3.0),
                ..Camera::default()
            };
            (
                Scene::single(teapot, world_from_model, light),
                camera,
                Some(checker),
            )
        }
        TexScene::CubeMap => {
            let cube = with_texture(Mesh::cube(), MaterialTexture::Cube(CubeMap::directions(32)));
            let camera = Camera {
                eye: DVec3::new(2.6, 2.0, 3.4),
                ..Camera::default()
            };
            (Scene::single(cube, DMat4::IDENTITY, light), camera, None)
        }
        TexScene::Mirror => {
            let sphere = Mesh::uv_sphere(48, 24).unwrap_or_else(|_| Mesh::cube());
            let sphere = with_texture(sphere, MaterialTexture::Environment(CubeMap::sky(48)));
            let camera = Camera {
                eye: DVec3::new(0.0, 0.6, 3.2),
                ..Camera::default()
            };
            (Scene::single(sphere, DMat4::IDENTITY, light), camera, None)
        }
    }
}

/// The two pictures of a scene: perspective-correct and affine.
pub struct Pictures {
    /// The switches they were drawn with (the pixel aside).
    pub key: SceneInput,
    /// Perspective-correct.
    pub correct: Framebuffer,
    /// Affine.
    pub affine: Framebuffer,
}

/// Renders both pictures.
pub fn pictures(input: &SceneInput) -> Result<Pictures, RenderError> {
    let (scene, camera, _) = scene_of(input.scene);
    let mut renderer = Renderer::new(Workers::new(1));
    let mut draw = |affine: bool| -> Result<Framebuffer, RenderError> {
        let mut fb = Framebuffer::new(PICTURE_W, PICTURE_H)?;
        renderer.render(&scene, &camera, &input.settings(affine), &mut fb)?;
        Ok(fb)
    };
    Ok(Pictures {
        key: SceneInput {
            pixel: [0, 0],
            ..*input
        },
        correct: draw(false)?,
        affine: draw(true)?,
    })
}

/// The pixel trace of the chosen pixel, and the texture it sampled.
pub struct ScenePixel {
    /// The trace (the pixel through the pipeline, the texture's steps before the write).
    pub trace: cg_core::Trace,
    /// The core's pixel trace.
    pub pixel: PixelTrace,
    /// The image texture of the scene, if any.
    pub texture: Option<Arc<Texture>>,
}

/// Follows the input's pixel through the pipeline (as the picture of its interpolation).
pub fn scene_pixel(input: &SceneInput) -> Result<Box<ScenePixel>, RenderError> {
    let (scene, camera, texture) = scene_of(input.scene);
    let [x, y] = input.pixel;
    let pixel = trace_pixel(
        &scene,
        &camera,
        &input.settings(input.affine),
        PICTURE_W,
        PICTURE_H,
        x.min(PICTURE_W - 1),
        y.min(PICTURE_H - 1),
    )?;
    Ok(Box::new(ScenePixel {
        trace: pixel.trace.clone(),
        pixel,
        texture,
    }))
}
