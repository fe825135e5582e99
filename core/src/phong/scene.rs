//! The 3D view of the Phong hand computation (SYLLABUS 3): a sphere through the surface point P
//! whose normal at P is n, with the input's material, lit by the input's lights and seen from
//! the viewer V (the camera's eye). The renderer draws it; [`Projector`] maps the vectors of the
//! computation onto the image, and [`pick`] turns a click on the sphere into a new P and n.
//!
//! The coarse sphere is turned so that P lies in the middle of one of its triangles, the place
//! where Gouraud shading (lighting at the corners, colours interpolated) is furthest from the
//! per-fragment Phong shading: a sharp highlight at P is lost between the corners.
//!
//! Two conventions differ between the hand computation and the renderer, and are translated
//! here: a directional light is given by the direction *towards* the light in [`crate::phong`]
//! but by the direction the light *travels* in the renderer; and the renderer scales a spot's
//! ambient term by the spot factor, while the hand computation keeps `k_a * L_a` everywhere (it
//! comes from no direction). A spot's ambient part is therefore drawn by a separate light that
//! only has `L_a`.

use crate::phong::{self, LightKind as HandLightKind, PhongInput};
use crate::render::mesh::MeshError;
use crate::render::transform;
use crate::render::{
    Camera, DrawItem, Light, LightKind, Material, Mesh, Projection, Reflection, RenderSettings,
    Scene, Shading,
};
use glam::{DMat4, DQuat, DVec2, DVec3, Vec3};
use serde::{Deserialize, Serialize};

/// The sphere's radius as a fraction of `|V − P|`, rounded down to 1, 2, 2.5 or 5 × 10ᵏ. Below
/// ½, so V is always outside: `|V − C| ≥ |V − P| − r > r`.
pub const RADIUS_FRACTION: f64 = 0.4;
/// Subdivisions of the coarse icosphere: 320 triangles.
pub const COARSE_SUBDIVISIONS: u32 = 2;
/// Half the image height as a multiple of the sphere's apparent radius.
const FRAME: f64 = 1.75;

/// The sphere of the view: centre C and radius r, with `P = C + r·n̂`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LitSphere {
    /// The centre C.
    pub centre: DVec3,
    /// The radius r.
    pub radius: f64,
}

/// The largest `m·10ᵏ` with `m ∈ {1, 2, 2.5, 5}` not above `x > 0`.
fn nice_below(x: f64) -> f64 {
    let base = 10f64.powf(x.log10().floor());
    let m = x / base;
    let f = [5.0, 2.5, 2.0]
        .into_iter()
        .find(|f| m >= f - 1e-9)
        .unwrap_or(1.0);
    (f * base).min(x)
}

/// `x` rounded to `digits` decimals, without a negative zero.
fn round_to(x: f64, digits: i32) -> f64 {
    let s = 10f64.powi(digits);
    let r = (x * s).round() / s;
    if r == 0.0 { 0.0 } else { r }
}

impl LitSphere {
    /// The sphere with `P = C + r·n̂` and `r` = [`RADIUS_FRACTION`] of `|V − P|` (rounded down
    /// to a round number); `None` when n or `V − P` is zero or not finite.
    pub fn fit(input: &PhongInput) -> Option<Self> {
        let (_, n_hat) = phong::normalise(input.normal)?;
        let (d, _) = phong::normalise(input.viewer - input.point)?;
        let radius = nice_below(RADIUS_FRACTION * d);
        let centre = input.point - radius * n_hat;
        (radius > 0.0 && radius.is_finite() && centre.is_finite())
            .then_some(Self { centre, radius })
    }

    /// True when this sphere still shows `input`: P lies on it (within 1 % of r), n points
    /// along `P − C` (within 1°) and V is outside. A point picked on the sphere keeps it, so
    /// clicking does not move the picture.
    pub fn holds(&self, input: &PhongInput) -> bool {
        let (Some((_, n_hat)), Some((len, dir)), Some((dv, _))) = (
            phong::normalise(input.normal),
            phong::normalise(input.point - self.centre),
            phong::normalise(input.viewer - self.centre),
        ) else {
            return false;
        };
        self.radius > 0.0
            && (len - self.radius).abs() <= 0.01 * self.radius
            && dir.dot(n_hat) >= 1f64.to_radians().cos()
            && dv > 1.05 * self.radius
    }

    /// The decimals a picked point is rounded to: 2 for r ≥ 1, one more per factor 10 below,
    /// so the rounded point stays within 1 % of r on the sphere.
    pub fn pick_decimals(&self) -> i32 {
        (2 - self.radius.log10().floor() as i32).clamp(2, 9)
    }

    /// `input` with P and n taken from the point `hit` on the sphere: P rounded to
    /// [`Self::pick_decimals`], n the unit normal `(hit − C)/r` rounded to two decimals.
    pub fn picked(&self, input: &PhongInput, hit: DVec3) -> PhongInput {
        let digits = self.pick_decimals();
        // The unit normal of the sphere at the hit, not rounded: rounded components would
        // give |n| ≠ 1 ((0.58, 0.58, 0.58) has length 1.0046), and the lighting assumes a unit n.
        let n = (hit - self.centre).normalize_or_zero();
        PhongInput {
            point: DVec3::from_array(hit.to_array().map(|x| round_to(x, digits))),
            normal: if n == DVec3::ZERO { input.normal } else { n },
            ..input.clone()
        }
    }
}

/// The camera of the view: the eye at V looking at the sphere's centre, z up (y when looking
/// along z), the sphere filling a bit more than half the image height (room for the arrows).
pub fn camera(input: &PhongInput, sphere: &LitSphere) -> Option<Camera> {
    let (dist, dir) = phong::normalise(input.viewer - sphere.centre)?;
    if dist <= sphere.radius {
        return None;
    }
    let up = if dir.z.abs() > 0.999 {
        DVec3::Y
    } else {
        DVec3::Z
    };
    let s = sphere.radius / dist;
    let tan_half = FRAME * s / (1.0 - s * s).sqrt();
    Some(Camera {
        eye: input.viewer,
        target: sphere.centre,
        up,
        projection: Projection::Perspective {
            fovy: 2.0 * tan_half.atan(),
        },
        near: 0.25 * (dist - sphere.radius),
        far: dist + 2.0 * sphere.radius,
    })
}

fn rgb(t: phong::Term) -> Vec3 {
    t.rgb().as_vec3()
}

/// The input's material for the renderer.
pub fn material(input: &PhongInput) -> Material {
    let m = &input.material;
    Material {
        name: "phong".into(),
        ambient: rgb(m.ambient),
        diffuse: rgb(m.diffuse),
        specular: rgb(m.specular),
        shininess: m.shininess as f32,
        ..Material::default()
    }
}

/// The input's lights for the renderer (see the module notes: a directional light's direction
/// is reversed, a spot's ambient part is a light of its own).
pub fn lights(input: &PhongInput) -> Vec<Light> {
    let mut out = Vec::with_capacity(input.lights.len() + 1);
    for l in &input.lights {
        let (ambient, diffuse, specular) = (rgb(l.ambient), rgb(l.diffuse), rgb(l.specular));
        match l.kind {
            HandLightKind::Point { position } => out.push(Light {
                kind: LightKind::Point {
                    position: position.as_vec3(),
                },
                ambient,
                diffuse,
                specular,
            }),
            HandLightKind::Directional { direction } => out.push(Light {
                kind: LightKind::Directional {
                    direction: (-direction).as_vec3(),
                },
                ambient,
                diffuse,
                specular,
            }),
            HandLightKind::Spot {
                position,
                direction,
                exponent,
                cutoff_deg,
            } => {
                out.push(Light {
                    kind: LightKind::Spot {
                        position: position.as_vec3(),
                        direction: direction.as_vec3(),
                        cutoff: cutoff_deg.to_radians() as f32,
                        exponent: exponent as f32,
                    },
                    ambient: Vec3::ZERO,
                    diffuse,
                    specular,
                });
                out.push(Light {
                    kind: LightKind::Directional {
                        direction: Vec3::NEG_Z,
                    },
                    ambient,
                    diffuse: Vec3::ZERO,
                    specular: Vec3::ZERO,
                });
            }
        }
    }
    out
}

/// The render settings of the view for `shading`: the input's model and specular setting,
/// back faces culled, the z-buffer on.
pub fn settings(input: &PhongInput, shading: Shading, background: Vec3) -> RenderSettings {
    RenderSettings {
        shading,
        reflection: match input.model {
            phong::Model::Phong => Reflection::Phong,
            phong::Model::BlinnPhong => Reflection::BlinnPhong,
        },
        cull_back_faces: true,
        depth_test: true,
        specular_only_when_lit: input.drop_specular_when_unlit,
        background,
        record_clipping: false,
        texturing: crate::render::Texturing::default(),
        transparent_order: crate::render::TransparentOrder::BackToFront,
    }
}

/// The unit icosphere with `subdivisions`, turned so that the centre of its middle triangle
/// points along `n̂`, then scaled and moved onto the sphere: the mesh (with the input's material)
/// and `world_from_model`.
pub fn sphere_mesh(
    input: &PhongInput,
    sphere: &LitSphere,
    subdivisions: u32,
) -> Result<(Mesh, DMat4), MeshError> {
    let mut mesh = Mesh::icosphere(subdivisions)?;
    mesh.materials = vec![material(input)];
    let n_hat = phong::normalise(input.normal).map_or(DVec3::Z, |(_, n)| n);
    // Triangle 4ᵏ − 1 is the middle one of the middle one … of the first face: its corners lie
    // symmetric about its centre, so the normals interpolated there point along n̂.
    let middle = 4usize.pow(subdivisions.min(7)) - 1;
    let face = mesh
        .triangles
        .get(middle)
        .or(mesh.triangles.first())
        .copied()
        .unwrap_or([0, 0, 0]);
    let centroid: DVec3 = face
        .iter()
        .map(|&i| mesh.positions[i as usize].as_dvec3())
        .sum();
    let turn = phong::normalise(centroid)
        .map_or(DQuat::IDENTITY, |(_, c)| DQuat::from_rotation_arc(c, n_hat));
    let world_from_model =
        DMat4::from_scale_rotation_translation(DVec3::splat(sphere.radius), turn, sphere.centre);
    Ok((mesh, world_from_model))
}

/// The scene of the view: the coarse sphere and the input's lights.
pub fn scene(input: &PhongInput, sphere: &LitSphere) -> Result<Scene, MeshError> {
    scene_with(input, sphere, COARSE_SUBDIVISIONS)
}

/// The scene with a sphere of `subdivisions`.
pub fn scene_with(
    input: &PhongInput,
    sphere: &LitSphere,
    subdivisions: u32,
) -> Result<Scene, MeshError> {
    let (mesh, world_from_model) = sphere_mesh(input, sphere, subdivisions)?;
    Ok(Scene {
        meshes: vec![mesh],
        items: vec![DrawItem {
            mesh: 0,
            world_from_model,
        }],
        lights: lights(input),
    })
}

/// World points to raster coordinates of one image (row 0 at the top, pixel centres at `+½`),
/// with the camera's `raster_from_ndc · clip_from_view · view_from_world`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projector {
    /// `raster_from_ndc · clip_from_view · view_from_world` (divide by w afterwards).
    pub raster_from_world: DMat4,
    /// The eye.
    pub eye: DVec3,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

impl Projector {
    /// The projector of `camera` for a `width × height` image.
    pub fn new(camera: &Camera, width: u32, height: u32) -> Option<Self> {
        if width == 0 || height == 0 {
            return None;
        }
        let view_from_world = camera.view_from_world().ok()?;
        let clip_from_view = camera
            .clip_from_view(f64::from(width) / f64::from(height))
            .ok()?;
        Some(Self {
            raster_from_world: transform::raster_from_ndc(width, height)
                * clip_from_view
                * view_from_world,
            eye: camera.eye,
            width,
            height,
        })
    }

    /// The raster position of `p_world`; `None` behind the eye or in its plane.
    pub fn project(&self, p_world: DVec3) -> Option<DVec2> {
        let h = transform::apply(&self.raster_from_world, p_world);
        (h.w > 1e-12 && h.is_finite()).then(|| DVec2::new(h.x / h.w, h.y / h.w))
    }

    /// The ray from the eye through raster position `(x, y)`: origin and unit direction.
    pub fn ray(&self, x: f64, y: f64) -> Option<(DVec3, DVec3)> {
        let world_from_raster = self.raster_from_world.inverse();
        let far = world_from_raster * glam::DVec4::new(x, y, 1.0, 1.0);
        if far.w.abs() < 1e-300 || !far.is_finite() {
            return None;
        }
        let far = far.truncate() / far.w;
        let (_, dir) = phong::normalise(far - self.eye)?;
        Some((self.eye, dir))
    }
}

/// The first point where the ray through raster position `(x, y)` meets the sphere, if any.
pub fn pick(sphere: &LitSphere, projector: &Projector, x: f64, y: f64) -> Option<DVec3> {
    let (o, d) = projector.ray(x, y)?;
    let oc = o - sphere.centre;
    let b = d.dot(oc);
    let c = oc.length_squared() - sphere.radius * sphere.radius;
    let disc = b * b - c;
    if disc < 0.0 {
        return None;
    }
    let t = -b - disc.sqrt();
    (t > 0.0).then(|| o + t * d)
}

#[cfg(test)]
// Round radii and centres are exact by construction.
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;
    use crate::render::{Framebuffer, Renderer, Workers};

    fn preset(key: &str) -> PhongInput {
        phong::presets()
            .into_iter()
            .find(|(k, _)| *k == key)
            .map(|(_, i)| i)
            .expect("preset exists")
    }

    /// Renders `input` at `size²` and returns the grey value (channel 0) at P's pixel, in [0, 1].
    fn value_at_p(input: &PhongInput, shading: Shading, subdivisions: u32, size: u32) -> [f64; 3] {
        let sphere = LitSphere::fit(input).expect("sphere");
        let cam = camera(input, &sphere).expect("camera");
        let scene = scene_with(input, &sphere, subdivisions).expect("scene");
        let mut fb = Framebuffer::new(size, size).expect("framebuffer");
        Renderer::new(Workers::single())
            .render(&scene, &cam, &settings(input, shading, Vec3::ZERO), &mut fb)
            .expect("render");
        let proj = Projector::new(&cam, size, size).expect("projector");
        let at = proj.project(input.point).expect("P in front");
        let px = fb
            .pixel(at.x.floor() as u32, at.y.floor() as u32)
            .expect("inside");
        [0, 1, 2].map(|i| f64::from(px[i]) / 255.0)
    }

    #[test]
    fn nice_radius_keeps_the_viewer_outside() {
        assert_eq!(nice_below(2.0), 2.0);
        assert_eq!(nice_below(1.99), 1.0);
        assert_eq!(nice_below(0.4 * 7.0), 2.5);
        assert_eq!(nice_below(0.037), 0.025);
        assert_eq!(nice_below(60.0), 50.0);
        // The grey exam task: |V − P| = 5, r = 2, C = P − 2·n̂ = (0, 0, −2).
        let input = PhongInput::default();
        let s = LitSphere::fit(&input).expect("sphere");
        assert_eq!(s.radius, 2.0);
        assert_eq!(s.centre, DVec3::new(0.0, 0.0, -2.0));
        assert!(s.holds(&input));
        // Every preset: P on the sphere, n̂ along P − C, V outside.
        for (key, input) in phong::presets() {
            let s = LitSphere::fit(&input).expect(key);
            assert!(s.holds(&input), "{key}");
            assert!((input.viewer - s.centre).length() > 1.5 * s.radius, "{key}");
        }
        assert!(
            LitSphere::fit(&PhongInput {
                normal: DVec3::ZERO,
                ..PhongInput::default()
            })
            .is_none()
        );
    }

    #[test]
    fn projection_and_pick_round_trip() {
        let input = PhongInput::default();
        let s = LitSphere::fit(&input).expect("sphere");
        let cam = camera(&input, &s).expect("camera");
        let proj = Projector::new(&cam, 260, 200).expect("projector");
        // The centre is looked at: the middle of the image.
        let c = proj.project(s.centre).expect("in front");
        assert!(
            (c.x - 130.0).abs() < 1e-9 && (c.y - 100.0).abs() < 1e-9,
            "{c}"
        );
        // z is up: P = C + 2z lies above the centre.
        let p = proj.project(input.point).expect("in front");
        assert!(p.y < c.y, "{p} {c}");
        // Picking P's pixel gives P back (it faces the viewer: n̂·v̂ = 0.6 > 0).
        let hit = pick(&s, &proj, p.x, p.y).expect("hit");
        assert!(hit.abs_diff_eq(input.point, 1e-9), "{hit}");
        // A pixel beside the sphere misses it.
        assert!(pick(&s, &proj, 2.0, 2.0).is_none());
    }

    #[test]
    fn a_picked_point_stays_on_the_sphere() {
        let input = PhongInput::default();
        let s = LitSphere::fit(&input).expect("sphere");
        let cam = camera(&input, &s).expect("camera");
        let proj = Projector::new(&cam, 260, 260).expect("projector");
        let c = proj.project(s.centre).expect("in front");
        let hit = pick(&s, &proj, c.x + 30.0, c.y - 20.0).expect("hit");
        assert!(((hit - s.centre).length() - 2.0).abs() < 1e-9);
        let picked = s.picked(&input, hit);
        // Two decimals for r = 2; n is the unit normal at the hit, not rounded.
        for x in picked.point.to_array() {
            assert!((x * 100.0 - (x * 100.0).round()).abs() < 1e-9, "{x}");
        }
        assert!(
            (picked.normal.length() - 1.0).abs() < 1e-12,
            "{}",
            picked.normal.length()
        );
        assert!((picked.normal - (hit - s.centre) / 2.0).length() < 1e-12);
        assert!(s.holds(&picked), "{picked:?}");
        assert_eq!(picked.viewer, input.viewer);
        assert_eq!(picked.lights, input.lights);
        // The camera does not move for the new point: the picture stays.
        assert_eq!(camera(&picked, &s), Some(cam));
        // A small sphere rounds to more decimals.
        let small = LitSphere {
            centre: DVec3::ZERO,
            radius: 0.02,
        };
        assert_eq!(small.pick_decimals(), 4);
    }

    // The pixel at P of the rendered view against the hand computation: grey exam task
    // I = 0.59216 (worked by hand in `phong::tests`), 151/255.
    #[test]
    fn the_picture_at_p_is_the_hand_computation() {
        let input = PhongInput::default();
        let fine = value_at_p(&input, Shading::Phong, 5, 301);
        assert!((fine[0] - 0.59216).abs() < 0.006, "{fine:?}");
        // The coarse sphere has P in the middle of a triangle whose interpolated normal is n̂.
        let coarse = value_at_p(&input, Shading::Phong, COARSE_SUBDIVISIONS, 260);
        assert!((coarse[0] - 0.59216).abs() < 0.02, "{coarse:?}");
        // Every preset that faces the viewer, with the hand computation's clamped value.
        for (key, input) in phong::presets() {
            let hand = phong::phong(&input).expect("valid");
            if hand.n_dot_v <= 0.0 {
                continue;
            }
            let got = value_at_p(&input, Shading::Phong, 5, 301);
            for ch in 0..3 {
                assert!(
                    (got[ch] - hand.clamped[ch]).abs() < 0.012,
                    "{key}: {got:?} vs {:?}",
                    hand.clamped
                );
            }
        }
    }

    #[test]
    fn directional_lights_and_spots_match_the_hand_conventions() {
        // Directional light from straight above: l̂ = (0, 0, 1) towards the light.
        let dir = preset("phong.preset.directional");
        let hand = phong::phong(&dir).expect("valid").clamped.x;
        let got = value_at_p(&dir, Shading::Phong, 5, 301)[0];
        assert!((got - hand).abs() < 0.012, "{got} vs {hand}");
        // A spot missing P leaves the ambient term 0.1, as on paper.
        let outside = preset("phong.preset.spot_outside");
        let got = value_at_p(&outside, Shading::Phong, 5, 301)[0];
        assert!((got - 0.1).abs() < 0.005, "{got}");
        assert_eq!(lights(&outside).len(), 2);
        assert_eq!(lights(&outside)[0].ambient, Vec3::ZERO);
    }

    // Viewer in the mirror direction with n = 50: cos α = 1 at P, I = 0.1 + 0.4 + 0.4 = 0.9.
    // Gouraud lights only the triangle's corners, about 9° from P, where r̂_v has turned by
    // about 18° and (cos 18°)⁵⁰ ≈ 0.08: the highlight at P is lost, about 0.5 is left.
    #[test]
    fn gouraud_misses_a_sharp_highlight_at_p() {
        let sharp = preset("phong.preset.sharp");
        let hand = phong::phong(&sharp).expect("valid").clamped.x;
        assert!((hand - 0.9).abs() < 1e-12);
        let phong_px = value_at_p(&sharp, Shading::Phong, COARSE_SUBDIVISIONS, 260)[0];
        let gouraud = value_at_p(&sharp, Shading::Gouraud, COARSE_SUBDIVISIONS, 260)[0];
        assert!((phong_px - hand).abs() < 0.03, "{phong_px}");
        assert!(gouraud < hand - 0.3, "{gouraud}");
    }
}
