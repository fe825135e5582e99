//! Transparency, blending, the stencil and accumulation in the 3D renderer, against the OpenGL
//! blend equation computed by hand: `c = A_s·src + (1 − A_s)·dst` per channel (alpha too),
//! with the destination read from the RGBA8 buffer as `d/255` and the result stored as
//! `⌊255·c + ½⌋`.
#![allow(clippy::unwrap_used, clippy::float_cmp)] // tests may unwrap and compare exactly

use cg_core::blend::equation::Factor;
use cg_core::render::multipass::{accumulate, jitter_grid};
use cg_core::render::{
    Camera, DrawItem, DrawState, Framebuffer, Light, Material, Mesh, Projection, RenderSettings,
    Renderer, Scene, Shading, TransparentOrder, Workers,
};
use glam::{DMat4, DVec3, Vec3};
use proptest::prelude::*;

/// A square in the plane z = `z`, `[-s, s]²` around `(x, y)`, facing +z.
fn quad(x: f64, y: f64, z: f64, s: f64) -> DMat4 {
    DMat4::from_translation(DVec3::new(x, y, z)) * DMat4::from_scale(DVec3::splat(s))
}

fn coloured(diffuse: Vec3, opacity: f32) -> Mesh {
    let mut m = Mesh::plane(1).unwrap();
    m.materials = vec![Material {
        diffuse,
        opacity,
        ..Material::default()
    }];
    m
}

/// Looking down −z from z = 5, orthographic, 4 units high: pixel (x, y) of a 64 × 64 image
/// is the point ((x + ½)/16 − 2, 2 − (y + ½)/16).
fn camera() -> Camera {
    Camera {
        eye: DVec3::new(0.0, 0.0, 5.0),
        projection: Projection::Orthographic { height: 4.0 },
        ..Camera::default()
    }
}

fn unlit() -> RenderSettings {
    RenderSettings {
        shading: Shading::Unlit,
        background: Vec3::ZERO,
        ..RenderSettings::default()
    }
}

fn scene(items: Vec<(Mesh, DMat4)>) -> Scene {
    let mut s = Scene {
        lights: vec![Light::white_point(Vec3::new(2.0, 3.0, 6.0))],
        ..Scene::default()
    };
    for (i, (mesh, m)) in items.into_iter().enumerate() {
        s.meshes.push(mesh);
        s.items.push(DrawItem {
            mesh: i,
            world_from_model: m,
        });
    }
    s
}

fn render(scene: &Scene, settings: &RenderSettings, workers: usize) -> Framebuffer {
    let mut fb = Framebuffer::new(64, 64).unwrap();
    Renderer::new(Workers::new(workers))
        .render(scene, &camera(), settings, &mut fb)
        .unwrap();
    fb
}

/// The OpenGL equation by hand, in `f64`: `SRC_ALPHA, ONE_MINUS_SRC_ALPHA` on an RGBA8 target.
fn gl_over(src: [f64; 4], dst: [u8; 4]) -> [u8; 4] {
    let a = src[3];
    std::array::from_fn(|i| {
        let d = f64::from(dst[i]) / 255.0;
        let c = (a * src[i] + (1.0 - a) * d).clamp(0.0, 1.0);
        (255.0 * c + 0.5).floor() as u8
    })
}

#[test]
fn half_transparent_blue_over_opaque_red() {
    // Red opaque at z = 0 on the left half; blue at 50 % at z = 0.5 over the middle.
    let s = scene(vec![
        (coloured(Vec3::Z, 0.5), quad(0.0, 0.0, 0.5, 1.0)),
        (coloured(Vec3::X, 1.0), quad(-1.0, 0.0, 0.0, 1.0)),
    ]);
    let fb = render(&s, &unlit(), 1);
    // Pixel (28, 32) is the point (−0.22, −0.03): red behind blue.
    // R = ½·0 + ½·1 = ½ → ⌊127.5 + ½⌋ = 128; G = 0; B = ½·1 + ½·0 → 128;
    // A = ½·½ + ½·1 = ¾ → ⌊191.25 + ½⌋ = 191.
    assert_eq!(fb.pixel(28, 32), Some([128, 0, 128, 191]));
    assert_eq!(
        fb.pixel(28, 32),
        Some(gl_over([0.0, 0.0, 1.0, 0.5], [255, 0, 0, 255]))
    );
    // Pixel (40, 32), the point (0.53, −0.03): blue over the black background.
    assert_eq!(fb.pixel(40, 32), Some([0, 0, 128, 191]));
    // Pixel (4, 32), the point (−1.72, −0.03): red alone, opaque.
    assert_eq!(fb.pixel(4, 32), Some([255, 0, 0, 255]));
    // The depth is the opaque one's (depth writes off in the transparent pass): at (40, 32)
    // nothing opaque, so still the clear value.
    assert_eq!(fb.depth[32 * 64 + 40], 1.0);
    assert!(fb.depth[32 * 64 + 28] < 1.0);
}

#[test]
fn opaque_items_in_front_hide_transparent_ones_behind() {
    // Blue at 50 % behind an opaque red square: the depth test rejects it.
    let s = scene(vec![
        (coloured(Vec3::Z, 0.5), quad(0.0, 0.0, -0.5, 1.0)),
        (coloured(Vec3::X, 1.0), quad(0.0, 0.0, 0.0, 1.0)),
    ]);
    let fb = render(&s, &unlit(), 1);
    assert_eq!(fb.pixel(32, 32), Some([255, 0, 0, 255]));
}

/// Green at 50 % at z = 0.2 and blue at 50 % at z = 0.5 overlapping at the centre, submitted
/// nearest first.
fn two_transparent() -> Scene {
    scene(vec![
        (coloured(Vec3::Z, 0.5), quad(0.3, 0.0, 0.5, 1.0)),
        (coloured(Vec3::Y, 0.5), quad(-0.3, 0.0, 0.2, 1.0)),
    ])
}

#[test]
fn sorted_back_to_front_is_the_hand_computed_order_and_differs_from_submission() {
    let s = two_transparent();
    let sorted = render(&s, &unlit(), 1);
    let submitted = render(
        &s,
        &RenderSettings {
            transparent_order: TransparentOrder::Submission,
            ..unlit()
        },
        1,
    );
    let bg = [0, 0, 0, 255];
    // Back to front: green over the background, then blue over that.
    let green = gl_over([0.0, 1.0, 0.0, 0.5], bg);
    let right = gl_over([0.0, 0.0, 1.0, 0.5], green);
    assert_eq!(green, [0, 128, 0, 191]);
    // G = ½·(128/255) = 0.25098… → ⌊64.0 + ½⌋ = 64; A = ¼ + ½·191/255 → 159.
    assert_eq!(right, [0, 64, 128, 159]);
    assert_eq!(sorted.pixel(32, 32), Some(right));
    // Submission order: blue first, then green over it — green looks nearer.
    let wrong = gl_over([0.0, 1.0, 0.0, 0.5], gl_over([0.0, 0.0, 1.0, 0.5], bg));
    assert_eq!(wrong, [0, 128, 64, 159]);
    assert_eq!(submitted.pixel(32, 32), Some(wrong));
    // Where only one of them is, the order does not matter.
    // Pixel (47, 32), the point (1.0, −0.03), is inside blue alone.
    assert_eq!(sorted.pixel(47, 32), submitted.pixel(47, 32));
    assert_eq!(sorted.pixel(47, 32), Some([0, 0, 128, 191]));
}

#[test]
fn one_zero_blending_and_opaque_forward_drawing_equal_the_opaque_renderer() {
    let settings = RenderSettings::default();
    let s = scene(vec![
        (Mesh::uv_sphere(24, 12).unwrap(), DMat4::IDENTITY),
        (Mesh::cube(), quad(1.0, 0.5, -1.0, 0.7)),
    ]);
    let camera = Camera {
        eye: DVec3::new(1.0, 1.5, 4.0),
        ..Camera::default()
    };
    let mut want = Framebuffer::new(80, 60).unwrap();
    let mut r = Renderer::new(Workers::new(2));
    r.render(&s, &camera, &settings, &mut want).unwrap();
    for blend in [None, Some((Factor::One, Factor::Zero))] {
        let mut got = Framebuffer::new(80, 60).unwrap();
        got.clear(settings.background);
        let state = DrawState {
            blend,
            ..DrawState::OPAQUE
        };
        r.draw(&s, &camera, &settings, &state, &mut got).unwrap();
        assert_eq!(got.colour, want.colour, "{blend:?}");
        assert_eq!(got.depth, want.depth, "{blend:?}");
        assert_eq!(got.face, want.face, "{blend:?}");
    }
}

#[test]
fn the_stencil_limits_drawing_and_is_written_where_fragments_pass() {
    let s = scene(vec![(coloured(Vec3::X, 1.0), quad(-1.0, 0.0, 0.0, 1.0))]);
    let settings = unlit();
    let mut fb = Framebuffer::new(64, 64).unwrap();
    fb.clear(Vec3::ZERO);
    let mut r = Renderer::new(Workers::new(2));
    // Pass 1: the left square into the stencil only.
    let mask = DrawState {
        colour_write: false,
        depth_write: false,
        stencil_write: Some(1),
        ..DrawState::OPAQUE
    };
    r.draw(&s, &camera(), &settings, &mask, &mut fb).unwrap();
    assert!(fb.colour.chunks(4).all(|c| c == [0, 0, 0, 255]));
    assert!(fb.depth.iter().all(|&d| d == 1.0));
    assert_eq!(fb.stencil[32 * 64 + 4], 1);
    assert_eq!(fb.stencil[32 * 64 + 40], 0);
    // Pass 2: a large green square only where the stencil is 1.
    let big = scene(vec![(coloured(Vec3::Y, 1.0), quad(0.0, 0.0, 0.0, 2.5))]);
    let inside = DrawState {
        stencil_equal: Some(1),
        ..DrawState::OPAQUE
    };
    r.draw(&big, &camera(), &settings, &inside, &mut fb)
        .unwrap();
    for i in 0..64 * 64 {
        let c = &fb.colour[4 * i..4 * i + 4];
        if fb.stencil[i] == 1 {
            assert_eq!(c, [0, 255, 0, 255], "pixel {i}");
        } else {
            assert_eq!(c, [0, 0, 0, 255], "pixel {i}");
        }
    }
}

#[test]
fn accumulating_identical_frames_gives_the_frame() {
    let s = scene(vec![(Mesh::uv_sphere(16, 8).unwrap(), DMat4::IDENTITY)]);
    let mut r = Renderer::new(Workers::new(2));
    let steps = accumulate(
        &mut r,
        &s,
        &Camera::default(),
        &RenderSettings::default(),
        (48, 40),
        &[[0.0; 2]; 5],
    )
    .unwrap();
    assert_eq!(steps.len(), 5);
    for st in &steps {
        assert_eq!(st.accumulated, steps[0].frame);
    }
}

#[test]
fn jittered_accumulation_softens_an_edge() {
    // The red square's left edge at x = −1.025 lies at 15.6 pixels: of pixel 15's samples at
    // 15.25 and 15.75 (jitter ±¼) one is inside, so the average is about half red.
    let s = scene(vec![(coloured(Vec3::X, 1.0), quad(0.0, 0.0, 0.0, 1.025))]);
    let mut r = Renderer::new(Workers::new(1));
    let steps = accumulate(&mut r, &s, &camera(), &unlit(), (64, 64), &jitter_grid(2)).unwrap();
    let last = &steps[3].accumulated;
    let red = |img: &[u8], x: usize| img[4 * (32 * 64 + x)];
    // Single frames: every pixel all or nothing.
    for st in &steps {
        assert!((0..64).all(|x| matches!(red(&st.frame, x), 0 | 255)));
    }
    // The average: some pixel on the edge in between.
    assert_eq!(red(last, 15), 128);
    assert_eq!(red(last, 16), 255);
    assert_eq!(red(last, 14), 0);
    assert_eq!(red(last, 32), 255);
    assert_eq!(red(last, 2), 0);
}

#[test]
fn a_jitter_that_is_not_finite_is_an_error() {
    let s = two_transparent();
    let mut fb = Framebuffer::new(8, 8).unwrap();
    let e = Renderer::new(Workers::single())
        .render_jittered(&s, &camera(), &unlit(), [f64::NAN, 0.0], &mut fb)
        .unwrap_err();
    assert!(e.to_string().contains("jitter"), "{e}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// One and two workers give the same pixels with transparent items in any placement.
    #[test]
    fn workers_do_not_change_transparent_frames(
        q in proptest::collection::vec((-1.5f64..1.5, -1.5f64..1.5, -1.0f64..1.0, 0.2f64..1.2, 0.05f32..0.95), 1..5),
        phong in any::<bool>(),
        order in any::<bool>(),
    ) {
        let colours = [Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(1.0, 1.0, 0.0), Vec3::ONE];
        let mut items: Vec<(Mesh, DMat4)> = q
            .iter()
            .enumerate()
            .map(|(i, &(x, y, z, s, a))| (coloured(colours[i], a), quad(x, y, z, s)))
            .collect();
        items.push((Mesh::uv_sphere(12, 6).unwrap(), DMat4::from_scale(DVec3::splat(0.8))));
        let s = scene(items);
        let settings = RenderSettings {
            shading: if phong { Shading::Phong } else { Shading::Unlit },
            transparent_order: if order { TransparentOrder::BackToFront } else { TransparentOrder::Submission },
            ..RenderSettings::default()
        };
        let one = render(&s, &settings, 1);
        let two = render(&s, &settings, 2);
        prop_assert_eq!(&one.colour, &two.colour);
        prop_assert_eq!(&one.depth, &two.depth);
    }
}

#[test]
fn a_saved_material_without_opacity_loads_opaque() {
    let mut json = serde_json::to_value(Material {
        opacity: 0.25,
        ..Material::default()
    })
    .unwrap();
    assert_eq!(json["opacity"], 0.25);
    json.as_object_mut().unwrap().remove("opacity");
    let m: Material = serde_json::from_value(json).unwrap();
    assert_eq!(m.opacity, 1.0);
    assert_eq!(m, Material::default());
}

#[test]
fn a_nan_opacity_counts_as_opaque() {
    // NaN < 1 is false: the item stays in the opaque pass and is drawn as opaque red.
    let s = scene(vec![(
        coloured(Vec3::X, f32::NAN),
        quad(0.0, 0.0, 0.0, 1.0),
    )]);
    let fb = render(&s, &unlit(), 2);
    assert_eq!(fb.pixel(32, 32), Some([255, 0, 0, 255]));
}
