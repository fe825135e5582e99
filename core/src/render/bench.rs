//! The bench scene of the issue, shared by the `bench` command and the criterion bench.
//!
//! The mesh is centred on its bounding box and scaled so its largest extent is 2; perspective
//! with vertical fov 0.8 rad, aspect W/H, near 0.1, far 10; the eye at (0, 0, distance) looking
//! along −z; frame i rotates the model about y by 0.02·(i+10) rad; a white point light at
//! (3, 3, 3); per-fragment Phong with `0.1 + max(n·l,0)·(0.8,0.6,0.5) + max(r·v,0)^32·0.5`
//! (the default material, ambient, diffuse and specular light 1, no `n·l > 0` condition on the
//! specular term, as in that formula); back-face culling; depth test; clear colour
//! (0.2, 0.2, 0.25). Each frame ends with the RGBA8 colour buffer in memory.

use super::mesh::{Material, Mesh};
use super::pipeline::{
    Camera, Frame, Framebuffer, Light, Projection, Reflection, RenderError, RenderSettings,
    Renderer, Scene, Shading,
};
use super::transform;
use glam::{DMat4, DVec3, Vec3};

/// The bench scene at one distance.
#[derive(Debug, Clone)]
pub struct BenchScene {
    /// The scene (one item whose matrix changes per frame).
    pub scene: Scene,
    /// The fitting `S · T` of the mesh.
    pub fit: DMat4,
    /// The camera.
    pub camera: Camera,
    /// The settings.
    pub settings: RenderSettings,
}

impl BenchScene {
    /// The bench scene for `mesh` with the eye at distance `distance`.
    pub fn new(mut mesh: Mesh, distance: f64) -> Self {
        for m in &mut mesh.materials {
            *m = Material::default();
        }
        let fit = mesh.fit_to_extent_2();
        let scene = Scene::single(mesh, fit, Light::white_point(Vec3::new(3.0, 3.0, 3.0)));
        let camera = Camera {
            eye: DVec3::new(0.0, 0.0, distance),
            target: DVec3::new(0.0, 0.0, distance - 1.0),
            up: DVec3::Y,
            projection: Projection::Perspective { fovy: 0.8 },
            near: 0.1,
            far: 10.0,
        };
        let settings = RenderSettings {
            shading: Shading::Phong,
            reflection: Reflection::Phong,
            cull_back_faces: true,
            depth_test: true,
            specular_only_when_lit: false,
            background: Vec3::new(0.2, 0.2, 0.25),
            record_clipping: false,
            texturing: crate::render::Texturing::default(),
            transparent_order: crate::render::TransparentOrder::BackToFront,
        };
        Self {
            scene,
            fit,
            camera,
            settings,
        }
    }

    /// Textures every material with `texture`, sampled as `texturing` says (the mesh's texture
    /// coordinates; the built-in sphere has them).
    pub fn set_texture(
        &mut self,
        texture: crate::texture::MaterialTexture,
        texturing: super::pipeline::Texturing,
    ) {
        let t = std::sync::Arc::new(texture);
        for mesh in &mut self.scene.meshes {
            for m in &mut mesh.materials {
                m.texture = Some(t.clone());
            }
        }
        self.settings.texturing = texturing;
    }

    /// `world_from_model` of frame `i`: `R_y(0.02·(i+10)) · fit`.
    pub fn model(&self, i: usize) -> DMat4 {
        transform::rotation_y(0.02 * (i as f64 + 10.0)) * self.fit
    }

    /// Renders frame `i` into `target`.
    pub fn render(
        &mut self,
        renderer: &mut Renderer,
        i: usize,
        target: &mut Framebuffer,
    ) -> Result<Frame, RenderError> {
        self.scene.items[0].world_from_model = self.model(i);
        renderer.render(&self.scene, &self.camera, &self.settings, target)
    }

    /// The number of triangles drawn per frame.
    pub fn triangles(&self) -> usize {
        self.scene.meshes.iter().map(|m| m.triangles.len()).sum()
    }
}

/// The baseline of the bench: clearing the framebuffer (colour and depth), the least any
/// frame costs.
pub fn clear(target: &mut Framebuffer, background: Vec3) {
    let c = super::pipeline::to_rgba8(background);
    for px in target.colour.chunks_exact_mut(4) {
        px.copy_from_slice(&c);
    }
    target.depth.fill(1.0);
}

/// Pixels whose colour differs from the clear colour.
pub fn covered_pixels(target: &Framebuffer, background: Vec3) -> u64 {
    let c = super::pipeline::to_rgba8(background);
    target
        .colour
        .chunks_exact(4)
        .filter(|px| *px != c.as_slice())
        .count() as u64
}
