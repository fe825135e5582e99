//! The renderer with textures: golden images (perspective-correct and affine, nearest and
//! trilinear, a cube map and an environment), the pixel trace equal to the framebuffer on every
//! textured pixel, an OBJ's `vt` and `map_Kd`, and perspective-correct coordinates checked
//! against the closed form along a receding plane.

#![allow(clippy::unwrap_used, clippy::float_cmp)]

use cg_core::render::trace::trace_pixel;
use cg_core::render::{
    Camera, DrawItem, Framebuffer, Light, Mesh, RenderSettings, Renderer, Scene, Shading,
    Texturing, Workers,
};
use cg_core::texture::cube::CubeMap;
use cg_core::texture::{Filter, Image, MaterialTexture, MipMode, Sampler, TexFunction, Texture};
use glam::{DMat4, DVec3, Vec3};
use std::sync::Arc;

fn light() -> Light {
    Light::white_point(Vec3::new(2.0, 3.0, 4.0))
}

fn textured(mut mesh: Mesh, tex: MaterialTexture) -> Mesh {
    let t = Arc::new(tex);
    for m in &mut mesh.materials {
        m.texture = Some(t.clone());
    }
    mesh
}

/// The plane [−1, 1]² turned to lie on the floor y = −0.4 and stretched 6× in depth.
fn floor_scene(tex: MaterialTexture) -> Scene {
    let plane = textured(Mesh::plane(4).unwrap(), tex);
    let world_from_model = DMat4::from_translation(DVec3::new(0.0, -0.4, -2.0))
        * DMat4::from_scale(DVec3::new(1.5, 1.0, 4.0))
        * DMat4::from_rotation_x(-std::f64::consts::FRAC_PI_2);
    Scene {
        meshes: vec![plane],
        items: vec![DrawItem {
            mesh: 0,
            world_from_model,
        }],
        lights: vec![light()],
    }
}

fn floor_camera() -> Camera {
    Camera {
        eye: DVec3::new(0.0, 0.0, 2.0),
        target: DVec3::new(0.0, -0.2, 0.0),
        ..Camera::default()
    }
}

fn settings(filter: Filter, mip: MipMode, affine: bool, function: TexFunction) -> RenderSettings {
    RenderSettings {
        shading: Shading::Phong,
        texturing: Texturing {
            sampler: Sampler {
                filter,
                mip,
                ..Sampler::default()
            },
            function,
            affine,
        },
        ..RenderSettings::default()
    }
}

fn draw(scene: &Scene, camera: &Camera, s: &RenderSettings, w: u32, h: u32) -> Framebuffer {
    let mut fb = Framebuffer::new(w, h).unwrap();
    Renderer::new(Workers::new(1))
        .render(scene, camera, s, &mut fb)
        .unwrap();
    fb
}

fn golden(name: &str, fb: &Framebuffer) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/images");
    let path = dir.join(format!("{name}.png"));
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        let file = std::fs::File::create(&path).unwrap();
        let mut enc = png::Encoder::new(std::io::BufWriter::new(file), fb.width(), fb.height());
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        enc.write_header()
            .unwrap()
            .write_image_data(&fb.colour)
            .unwrap();
        return;
    }
    let decoder = png::Decoder::new(
        std::fs::File::open(&path)
            .unwrap_or_else(|_| panic!("missing golden image {}", path.display())),
    );
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (fb.width(), fb.height()));
    let diff = buf[..info.buffer_size()]
        .chunks(4)
        .zip(fb.colour.chunks(4))
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(diff, 0, "{name}: {diff} pixels differ");
}

fn checker() -> MaterialTexture {
    MaterialTexture::Image(Texture::new(Image::checker_scaled(8, 8).unwrap()))
}

#[test]
fn textured_golden_images() {
    let scene = floor_scene(checker());
    let cam = floor_camera();
    for (name, s) in [
        (
            "floor_nearest",
            settings(Filter::Nearest, MipMode::Off, false, TexFunction::Replace),
        ),
        (
            "floor_trilinear",
            settings(
                Filter::Bilinear,
                MipMode::Linear,
                false,
                TexFunction::Modulate,
            ),
        ),
        (
            "floor_affine",
            settings(Filter::Nearest, MipMode::Off, true, TexFunction::Replace),
        ),
    ] {
        golden(name, &draw(&scene, &cam, &s, 96, 72));
    }
    // A cube with its direction map, and a mirror sphere in the sky.
    let cube = textured(Mesh::cube(), MaterialTexture::Cube(CubeMap::directions(32)));
    let sphere = textured(
        Mesh::uv_sphere(32, 16).unwrap(),
        MaterialTexture::Environment(CubeMap::sky(32)),
    );
    let cam = Camera {
        eye: DVec3::new(2.5, 2.0, 3.5),
        ..Camera::default()
    };
    let s = settings(Filter::Bilinear, MipMode::Off, false, TexFunction::Replace);
    for (name, mesh) in [("cube_map", cube), ("environment", sphere)] {
        let scene = Scene::single(mesh, DMat4::IDENTITY, light());
        golden(name, &draw(&scene, &cam, &s, 96, 72));
    }
}

#[test]
fn the_pixel_trace_has_the_framebuffers_bits_on_textured_pixels() {
    let scene = floor_scene(checker());
    let cam = floor_camera();
    for s in [
        settings(
            Filter::Bilinear,
            MipMode::Linear,
            false,
            TexFunction::Modulate,
        ),
        settings(
            Filter::Nearest,
            MipMode::Nearest,
            true,
            TexFunction::Replace,
        ),
        RenderSettings {
            shading: Shading::Gouraud,
            ..settings(Filter::Bilinear, MipMode::Off, false, TexFunction::Modulate)
        },
        RenderSettings {
            shading: Shading::Unlit,
            ..settings(
                Filter::Bilinear,
                MipMode::Linear,
                false,
                TexFunction::Modulate,
            )
        },
    ] {
        let fb = draw(&scene, &cam, &s, 40, 30);
        let mut textured = 0;
        for y in (0..30).step_by(3) {
            for x in (0..40).step_by(3) {
                let t = trace_pixel(&scene, &cam, &s, 40, 30, x, y).unwrap();
                assert_eq!(Some(t.colour), fb.pixel(x, y), "({x}, {y}) {s:?}");
                if let Some(tx) = &t.texel {
                    textured += 1;
                    assert_eq!(tx.kind, "image");
                    assert!(t.trace.result["texture"]["lambda"].is_number());
                }
            }
        }
        assert!(textured > 20, "{textured}");
    }
}

#[test]
fn far_floor_pixels_use_coarser_mip_levels() {
    let scene = floor_scene(checker());
    let cam = floor_camera();
    let s = settings(
        Filter::Bilinear,
        MipMode::Linear,
        false,
        TexFunction::Modulate,
    );
    let near = trace_pixel(&scene, &cam, &s, 96, 72, 48, 70).unwrap();
    let far = trace_pixel(&scene, &cam, &s, 96, 72, 48, 36).unwrap();
    let (ln, lf) = (near.texel.unwrap().lambda, far.texel.unwrap().lambda);
    assert!(lf > ln + 1.0, "near λ {ln}, far λ {lf}");
}

#[test]
fn perspective_correct_coordinates_follow_the_closed_form_and_affine_ones_do_not() {
    // The floor's centre column: the t coordinate at a pixel is the texture coordinate of the
    // 3D point seen there. Perspective-correct, t is affine in the point's depth along the
    // floor, which the ray through the pixel centre gives; affine, it is not.
    let scene = floor_scene(checker());
    let cam = floor_camera();
    let (w, h) = (96u32, 72u32);
    let mut worst = [0f64; 2];
    for (k, affine) in [false, true].into_iter().enumerate() {
        let s = settings(Filter::Nearest, MipMode::Off, affine, TexFunction::Replace);
        for y in (36..72).step_by(4) {
            let t = trace_pixel(&scene, &cam, &s, w, h, 48, y).unwrap();
            let Some(tx) = t.texel else { continue };
            let world = t.world_normal.unwrap().0;
            // The floor maps model y ∈ [−1, 1] to world z = −2 − 4y (after the turn), and
            // the plane's t = (y + 1)/2.
            let model_y = (-2.0 - f64::from(world.z)) / 4.0;
            let want_t = f64::midpoint(model_y, 1.0);
            worst[k] = worst[k].max((tx.st[1] - want_t).abs());
        }
    }
    assert!(worst[0] < 1e-4, "perspective-correct error {}", worst[0]);
    assert!(worst[1] > 1e-2, "affine error {}", worst[1]);
}

#[test]
fn an_obj_with_texture_coordinates_and_a_diffuse_map() {
    let obj = b"mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl tex\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
    let mtl = b"newmtl tex\nKd 1 1 1\nmap_Kd wood.png\n".to_vec();
    let m = Mesh::from_obj(obj, &mut |_| Some(mtl.clone())).unwrap();
    assert_eq!(m.materials[0].diffuse_map.as_deref(), Some("wood.png"));
    assert_eq!(m.uvs.len(), 4);
    let by_position: Vec<(f32, f32, f32, f32)> = m
        .positions
        .iter()
        .zip(&m.uvs)
        .map(|(p, t)| (p.x, p.y, t.x, t.y))
        .collect();
    for (x, y, s, t) in by_position {
        assert_eq!((f32::midpoint(x, 1.0), f32::midpoint(y, 1.0)), (s, t));
    }
}

#[test]
fn procedural_meshes_carry_texture_coordinates() {
    for m in [
        Mesh::cube(),
        Mesh::uv_sphere(8, 4).unwrap(),
        Mesh::torus(1.0, 0.3, 8, 6).unwrap(),
        Mesh::plane(3).unwrap(),
    ] {
        assert_eq!(m.uvs.len(), m.positions.len());
        assert!(
            m.uvs
                .iter()
                .all(|t| (0.0..=1.0).contains(&t.x) && (0.0..=1.0).contains(&t.y))
        );
    }
    // The sphere's north pole row is t = 1, the south pole t = 0.
    let s = Mesh::uv_sphere(8, 4).unwrap();
    assert_eq!((s.positions[0].y, s.uvs[0].y), (1.0, 1.0));
}

/// The scene of `scripts/mesa_texture_reference.py`, rendered by the workbench, and Mesa's
/// picture of it (top row first).
fn mesa_floor(filter: Filter) -> (Framebuffer, Vec<u8>) {
    let d: serde_json::Value = serde_json::from_str(include_str!("data/mesa_floor.json")).unwrap();
    let v3 = |v: &serde_json::Value| {
        let a: Vec<f64> = serde_json::from_value(v.clone()).unwrap();
        DVec3::new(a[0], a[1], a[2])
    };
    let positions: Vec<[f32; 3]> = serde_json::from_value(d["positions"].clone()).unwrap();
    let uvs: Vec<[f32; 2]> = serde_json::from_value(d["uvs"].clone()).unwrap();
    let triangles: Vec<[u32; 3]> = serde_json::from_value(d["triangles"].clone()).unwrap();
    let texels: Vec<[f32; 4]> =
        serde_json::from_value(d["texels_bottom_row_first"].clone()).unwrap();
    let n = d["texture_size"].as_u64().unwrap() as u32;
    let mut mesh = Mesh::from_parts(
        positions.iter().map(|p| Vec3::from_array(*p)).collect(),
        triangles,
        None,
        None,
        Vec::new(),
    )
    .unwrap();
    mesh.uvs = uvs.iter().map(|t| glam::Vec2::from_array(*t)).collect();
    let tex = MaterialTexture::Image(Texture::new(Image::new(n, n, texels).unwrap()));
    let scene = Scene::single(textured(mesh, tex), DMat4::IDENTITY, light());
    let camera = Camera {
        eye: v3(&d["eye"]),
        target: v3(&d["target"]),
        up: v3(&d["up"]),
        projection: cg_core::render::Projection::Perspective {
            fovy: d["fovy"].as_f64().unwrap(),
        },
        near: d["near"].as_f64().unwrap(),
        far: d["far"].as_f64().unwrap(),
    };
    let clear = v3(&d["clear"]).as_vec3();
    let s = RenderSettings {
        background: clear,
        ..settings(filter, MipMode::Off, false, TexFunction::Replace)
    };
    let (w, h) = (
        d["width"].as_u64().unwrap() as u32,
        d["height"].as_u64().unwrap() as u32,
    );
    let fb = draw(&scene, &camera, &s, w, h);
    let name = match filter {
        Filter::Nearest => "mesa_floor_nearest",
        Filter::Bilinear => "mesa_floor_linear",
    };
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/images")
        .join(format!("{name}.png"));
    let mut reader = png::Decoder::new(std::fs::File::open(path).unwrap())
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (w, h));
    assert_eq!(info.color_type, png::ColorType::Rgba);
    buf.truncate(info.buffer_size());
    (fb, buf)
}

/// Nearest filtering against real OpenGL: every pixel is one texel (the texture function is
/// replace and the 256 texels are distinct), so a pixel that differs has picked a neighbouring
/// texel across a texel boundary, or lies on the floor's outline (coverage).
#[test]
fn matches_mesa_with_nearest_filtering() {
    let (fb, mesa) = mesa_floor(Filter::Nearest);
    let (w, h) = (fb.width() as usize, fb.height() as usize);
    let bg = fb.colour[..4].to_vec();
    assert_eq!(&mesa[..4], &bg[..], "the clear colour");
    let (mut covered, mut same, mut coverage_differs, mut neighbour) = (0, 0, 0, 0);
    for y in 0..h {
        for x in 0..w {
            let k = 4 * (y * w + x);
            let (ours, theirs) = (&fb.colour[k..k + 4], &mesa[k..k + 4]);
            if theirs != &bg[..] {
                covered += 1;
            }
            if ours == theirs {
                same += 1;
                continue;
            }
            if ours == &bg[..] || theirs == &bg[..] {
                coverage_differs += 1;
                continue;
            }
            // Mesa's texel is within one pixel of this one in our picture.
            let near = (y.saturating_sub(1)..(y + 2).min(h)).any(|yy| {
                (x.saturating_sub(1)..(x + 2).min(w)).any(|xx| {
                    let kk = 4 * (yy * w + xx);
                    &fb.colour[kk..kk + 4] == theirs
                })
            });
            assert!(near, "({x}, {y}): ours {ours:?}, Mesa {theirs:?}");
            neighbour += 1;
        }
    }
    eprintln!(
        "nearest: {covered} covered by Mesa, {same} of {} pixels equal, {neighbour} a neighbouring texel, {coverage_differs} coverage",
        w * h
    );
    assert!(covered > w * h / 3, "{covered}");
    // Measured when the reference was made: all 76 800 pixels equal. A texel boundary or an
    // outline pixel may move with a change of rounding, but not more than one in a thousand.
    assert!(
        coverage_differs * 1000 <= covered,
        "{coverage_differs} of {covered}"
    );
    assert!(neighbour * 1000 <= covered, "{neighbour} of {covered}");
}

/// Bilinear filtering against real OpenGL: llvmpipe blends with weights of 8 bits, so the
/// channels agree to within a few steps of 255 (measured: at most 2 on every pixel).
#[test]
fn matches_mesa_with_linear_filtering() {
    let (fb, mesa) = mesa_floor(Filter::Bilinear);
    let bg = fb.colour[..4].to_vec();
    let (mut covered, mut worst, mut off) = (0, 0, 0);
    for (ours, theirs) in fb.colour.chunks(4).zip(mesa.chunks(4)) {
        if theirs == &bg[..] || ours == &bg[..] {
            continue;
        }
        covered += 1;
        let d = ours
            .iter()
            .zip(theirs)
            .map(|(a, b)| a.abs_diff(*b))
            .max()
            .unwrap();
        worst = worst.max(d);
        if d > 2 {
            off += 1;
        }
    }
    eprintln!("linear: {covered} covered, {off} differ by more than 2, worst {worst}");
    assert!(covered > 20_000, "{covered}");
    assert!(off * 1000 <= covered, "{off} of {covered}");
    assert!(worst <= 4, "{worst}");
}
