//! The pipeline against independent checks: a brute-force ray cast per pixel, exact coverage
//! counts for shared edges, near-plane clipping, golden images, the pixel trace, robustness.

#![allow(clippy::unwrap_used)] // tests may unwrap

use cg_core::render::mesh::{Material, Mesh};
use cg_core::render::pipeline::{
    Camera, DrawItem, Framebuffer, Light, NO_FACE, Projection, RenderError, RenderSettings,
    Renderer, Scene, Shading, Workers, render_mesh,
};
use cg_core::render::trace::trace_pixel;
use cg_core::render::transform;
use glam::{DMat4, DVec3, DVec4, Vec3};
use proptest::prelude::*;

/// An orthographic camera that maps world x, y ∈ [−1, 1] onto a square viewport.
fn ndc_camera() -> Camera {
    Camera {
        eye: DVec3::new(0.0, 0.0, 1.0),
        target: DVec3::ZERO,
        up: DVec3::Y,
        projection: Projection::Orthographic { height: 2.0 },
        near: 0.5,
        far: 1.5,
    }
}

fn unlit() -> RenderSettings {
    RenderSettings {
        shading: Shading::Unlit,
        ..RenderSettings::default()
    }
}

fn render(
    scene: &Scene,
    camera: &Camera,
    settings: &RenderSettings,
    w: u32,
    h: u32,
) -> (Framebuffer, cg_core::render::Frame) {
    let mut fb = Framebuffer::new(w, h).unwrap();
    let frame = Renderer::new(Workers::new(2))
        .render(scene, camera, settings, &mut fb)
        .unwrap();
    (fb, frame)
}

fn mesh(positions: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Mesh {
    Mesh::from_parts(positions, triangles, None, None, Vec::new()).unwrap()
}

fn light() -> Light {
    Light::white_point(Vec3::new(3.0, 3.0, 3.0))
}

// ---------------------------------------------------------------------------------------------
// Coverage: the top-left rule

/// Pixel centres of a 8×8 frame sit at raster k + ½, i.e. NDC (k + ½)/4 − 1.
fn centre(k: i32) -> f32 {
    (k as f32 + 0.5) / 4.0 - 1.0
}

#[test]
fn top_left_rule_hand_worked() {
    // A right triangle whose vertices are pixel centres (1,1), (5,1), (1,5) in raster (y down).
    // NDC y is up: raster row r ↦ ndc y = 1 − (r + ½)/4.
    let p = |c: i32, r: i32| Vec3::new(centre(c), -centre(r), 0.0);
    // Counter-clockwise in NDC: (1,1) → (1,5) → (5,1) in raster is CCW with y up.
    let m = mesh(vec![p(1, 1), p(1, 5), p(5, 1)], vec![[0, 1, 2]]);
    let scene = Scene::single(m, DMat4::IDENTITY, light());
    let (fb, frame) = render(&scene, &ndc_camera(), &unlit(), 8, 8);
    let covered: Vec<(u32, u32)> = (0..8)
        .flat_map(|y| (0..8).map(move |x| (x, y)))
        .filter(|&(x, y)| fb.face[(y * 8 + x) as usize] != NO_FACE)
        .collect();
    // Top edge (row 1) and left edge (column 1) are in; the hypotenuse x + y = 6 is out.
    let mut expect = Vec::new();
    for y in 1..=5u32 {
        for x in 1..=5u32 {
            if x + y < 6 {
                expect.push((x, y));
            }
        }
    }
    assert_eq!(covered, expect);
    assert_eq!(frame.stats.fragments, 10);
}

fn grid_mesh(n: usize, offsets: &[(f32, f32)], pixel_snap: bool) -> Mesh {
    // An n×n grid over [−0.8, 0.8]² whose interior vertices move by `offsets` (in cells).
    let mut positions = Vec::new();
    let cell = 1.6 / n as f32;
    for j in 0..=n {
        for i in 0..=n {
            let mut x = -0.8 + cell * i as f32;
            let mut y = -0.8 + cell * j as f32;
            if i > 0 && i < n && j > 0 && j < n {
                let (dx, dy) = offsets[(j * (n + 1) + i) % offsets.len()];
                x += dx * cell;
                y += dy * cell;
                if pixel_snap {
                    // Onto the nearest pixel centre of a 64-pixel frame: many samples on edges.
                    let k = ((x + 1.0) * 32.0 - 0.5).round();
                    x = (k + 0.5) / 32.0 - 1.0;
                    let k = ((y + 1.0) * 32.0 - 0.5).round();
                    y = (k + 0.5) / 32.0 - 1.0;
                }
            }
            positions.push(Vec3::new(x, y, 0.0));
        }
    }
    let row = (n + 1) as u32;
    let mut tris = Vec::new();
    for j in 0..n as u32 {
        for i in 0..n as u32 {
            let a = j * row + i;
            tris.push([a, a + 1, a + row + 1]);
            tris.push([a, a + row + 1, a + row]);
        }
    }
    mesh(positions, tris)
}

/// Pixel centres of a 64×64 frame inside [−0.8, 0.8]²: raster 6.4 … 57.6, so columns 6..=57.
const INSIDE: u64 = 52 * 52;

fn assert_each_pixel_once(m: Mesh) {
    let scene = Scene::single(m, DMat4::IDENTITY, light());
    let settings = RenderSettings {
        depth_test: false,
        ..unlit()
    };
    let (_, frame) = render(&scene, &ndc_camera(), &settings, 64, 64);
    // No pixel twice (fragments = covered pixels) and no hole (all centres of the square).
    assert_eq!(frame.stats.fragments, frame.stats.covered_pixels);
    assert_eq!(frame.stats.covered_pixels, INSIDE);
}

#[test]
fn shared_edges_cover_each_pixel_once() {
    assert_each_pixel_once(grid_mesh(8, &[(0.0, 0.0)], false));
    assert_each_pixel_once(grid_mesh(8, &[(0.0, 0.0)], true));
    // A fan around a centre vertex that lies exactly on a pixel centre.
    let c = Vec3::new(0.5 / 32.0, 0.5 / 32.0, 0.0);
    let corners = [(-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)];
    let mut pos = vec![c];
    for &(x, y) in &corners {
        pos.push(Vec3::new(x, y, 0.0));
    }
    let tris = (0..4u32).map(|i| [0, 1 + i, 1 + (i + 1) % 4]).collect();
    assert_each_pixel_once(mesh(pos, tris));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn perturbed_grids_cover_each_pixel_once(
        offsets in proptest::collection::vec((-0.3f32..0.3, -0.3f32..0.3), 49),
        n in 2usize..7,
        snap in any::<bool>(),
    ) {
        let m = grid_mesh(n, &offsets, snap);
        // Offsets of up to 0.3 cells, and snapping to pixel centres, can turn a thin triangle
        // over; then it overlaps its neighbours and covering each pixel once is not expected.
        prop_assume!(m.triangles.iter().all(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize].truncate());
            (b - a).perp_dot(c - a) > 1e-3
        }));
        assert_each_pixel_once(m);
    }
}

// ---------------------------------------------------------------------------------------------
// Visibility: an independent ray cast

/// Möller–Trumbore in f64; returns t for front faces (counter-clockwise towards the ray).
fn ray_hit(o: DVec3, d: DVec3, a: DVec3, b: DVec3, c: DVec3) -> Option<f64> {
    let e1 = b - a;
    let e2 = c - a;
    let p = d.cross(e2);
    let det = e1.dot(p);
    // det = −d·(e1 × e2): positive when the ray meets the counter-clockwise front.
    if det <= 1e-15 {
        return None; // back face or parallel
    }
    let inv = 1.0 / det;
    let s = o - a;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = d.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    Some(e2.dot(q) * inv)
}

/// The distance in pixels from `(px, py)` to the nearest edge of a projected triangle.
fn edge_distance(p: (f64, f64), tri: [(f64, f64); 3]) -> f64 {
    let mut best = f64::INFINITY;
    for i in 0..3 {
        let (a, b) = (tri[i], tri[(i + 1) % 3]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len2 = dx * dx + dy * dy;
        let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0);
        let (qx, qy) = (a.0 + t * dx, a.1 + t * dy);
        best = best.min(((p.0 - qx).powi(2) + (p.1 - qy).powi(2)).sqrt());
    }
    best
}

fn ray_cast_agrees(scene: &Scene, camera: &Camera, w: u32, h: u32) {
    let (fb, frame) = render(scene, camera, &unlit(), w, h);
    let view = camera.view_from_world().unwrap();
    let proj = camera.clip_from_view(f64::from(w) / f64::from(h)).unwrap();
    let clip_from_world = proj * view;
    let world_from_clip = clip_from_world.inverse();
    let raster = transform::raster_from_ndc(w, h);
    // All triangles in world coordinates, with their face numbers.
    let mut tris = Vec::new();
    for (i, item) in scene.items.iter().enumerate() {
        let m = &scene.meshes[item.mesh];
        for (t, tri) in m.triangles.iter().enumerate() {
            let v = tri.map(|k| {
                item.world_from_model
                    .transform_point3(m.positions[k as usize].as_dvec3())
            });
            tris.push((frame.face_base[i] + t as u32, v));
        }
    }
    let project = |p: DVec3| {
        let c = clip_from_world * p.extend(1.0);
        let r = raster.transform_point3(c.truncate() / c.w);
        (r.x, r.y)
    };
    let mut disagree = 0;
    for y in 0..h {
        for x in 0..w {
            let ndc_x = (f64::from(x) + 0.5) / f64::from(w) * 2.0 - 1.0;
            let ndc_y = 1.0 - (f64::from(y) + 0.5) / f64::from(h) * 2.0;
            let unproject = |z: f64| {
                let p = world_from_clip * DVec4::new(ndc_x, ndc_y, z, 1.0);
                p.truncate() / p.w
            };
            let (near, far) = (unproject(-1.0), unproject(1.0));
            let dir = far - near;
            // t ∈ [0, 1] spans the view volume from the near to the far plane.
            let mut best: Option<(f64, u32)> = None;
            for (face, [a, b, c]) in &tris {
                if let Some(t) = ray_hit(near, dir, *a, *b, *c)
                    && (0.0..=1.0).contains(&t)
                    && best.is_none_or(|(bt, _)| t < bt)
                {
                    best = Some((t, *face));
                }
            }
            let expect = best.map_or(NO_FACE, |(_, f)| f);
            let got = fb.face[(y * w + x) as usize];
            if got != expect {
                // Only allowed where the centre lies on an edge up to the 1/256-pixel snapping.
                let centre = (f64::from(x) + 0.5, f64::from(y) + 0.5);
                let near_edge = [expect, got].iter().filter(|&&f| f != NO_FACE).any(|&f| {
                    let (_, v) = tris.iter().find(|(g, _)| *g == f).unwrap();
                    edge_distance(centre, v.map(project)) < 0.01
                });
                assert!(
                    near_edge,
                    "pixel ({x}, {y}): z-buffer says {got}, ray cast says {expect}"
                );
                disagree += 1;
            }
        }
    }
    assert!(
        disagree <= (w * h / 200) as usize,
        "{disagree} pixels disagree"
    );
}

#[test]
fn z_buffer_names_the_same_front_triangle_as_a_ray_cast() {
    let torus = Mesh::torus(1.0, 0.45, 24, 12).unwrap();
    let cube = Mesh::cube();
    let scene = Scene {
        meshes: vec![torus, cube],
        items: vec![
            DrawItem {
                mesh: 0,
                world_from_model: transform::rotation_x(0.9),
            },
            DrawItem {
                mesh: 1,
                world_from_model: transform::translation(DVec3::new(0.3, 0.2, -0.4))
                    * transform::scaling(DVec3::splat(0.45)),
            },
        ],
        lights: vec![light()],
    };
    let camera = Camera {
        eye: DVec3::new(0.8, 1.2, 3.0),
        ..Camera::default()
    };
    ray_cast_agrees(&scene, &camera, 96, 72);
    // The same with the eye so close that the near plane cuts the torus.
    let close = Camera {
        eye: DVec3::new(0.0, 0.2, 1.0),
        target: DVec3::new(0.0, 0.0, -1.0),
        near: 0.6,
        ..Camera::default()
    };
    ray_cast_agrees(&scene, &close, 64, 48);
}

// ---------------------------------------------------------------------------------------------
// Clipping

#[test]
fn triangle_crossing_the_near_plane_is_clipped_in_homogeneous_coordinates() {
    // A big triangle in the plane y = −0.1 from behind the eye (z = +2) to far in front; at
    // the near plane (distance 0.5) the frustum reaches down to y = −0.5·tan(0.4) ≈ −0.21.
    let m = mesh(
        vec![
            Vec3::new(-0.1, -0.1, 2.0),
            Vec3::new(0.1, -0.1, 2.0),
            Vec3::new(0.0, -0.1, -4.0),
        ],
        vec![[0, 1, 2]],
    );
    let scene = Scene::single(m, DMat4::IDENTITY, light());
    let camera = Camera {
        eye: DVec3::ZERO,
        target: DVec3::new(0.0, 0.0, -1.0),
        near: 0.5,
        far: 10.0,
        ..Camera::default()
    };
    let settings = RenderSettings {
        record_clipping: true,
        cull_back_faces: false,
        ..unlit()
    };
    let (_, frame) = render(&scene, &camera, &settings, 64, 48);
    assert_eq!(frame.stats.clipped, 1);
    let c = &frame.clipped[0];
    assert!(c.planes.contains(&"w+z".to_string()));
    // The vertices behind the eye have w < 0 before clipping and none after.
    assert!(c.input[0].w < 0.0 && c.input[1].w < 0.0);
    assert!(c.output.iter().all(|v| v.w > 0.0));
    // New vertices lie on the near plane w + z = 0 (those cut by it).
    let on_near = c.output.iter().filter(|v| (v.w + v.z).abs() < 1e-5).count();
    assert!(on_near >= 2, "{:?}", c.output);
    // Every output vertex is inside all six planes.
    for v in &c.output {
        for d in [
            v.w + v.x,
            v.w - v.x,
            v.w + v.y,
            v.w - v.y,
            v.w + v.z,
            v.w - v.z,
        ] {
            assert!(d >= -1e-5, "{v:?}");
        }
    }
    ray_cast_agrees(&scene, &camera, 64, 48);
}

// ---------------------------------------------------------------------------------------------
// The pixel trace reproduces the framebuffer

#[test]
fn pixel_trace_matches_the_framebuffer_in_every_shading_model() {
    let scene = Scene {
        meshes: vec![Mesh::uv_sphere(16, 8).unwrap(), Mesh::cube()],
        items: vec![
            DrawItem {
                mesh: 0,
                world_from_model: DMat4::IDENTITY,
            },
            DrawItem {
                mesh: 1,
                world_from_model: transform::translation(DVec3::new(0.6, 0.0, 0.5))
                    * transform::scaling(DVec3::splat(0.4)),
            },
        ],
        lights: vec![
            light(),
            Light {
                kind: cg_core::render::LightKind::Spot {
                    position: Vec3::new(-2.0, 1.0, 2.0),
                    direction: Vec3::new(1.0, -0.5, -1.0),
                    cutoff: 0.4,
                    exponent: 3.0,
                },
                ambient: Vec3::ZERO,
                diffuse: Vec3::new(0.3, 0.3, 0.8),
                specular: Vec3::splat(0.5),
            },
            Light {
                kind: cg_core::render::LightKind::Directional {
                    direction: Vec3::new(0.0, -1.0, -0.2),
                },
                ambient: Vec3::ZERO,
                diffuse: Vec3::splat(0.2),
                specular: Vec3::ZERO,
            },
        ],
    };
    let camera = Camera {
        eye: DVec3::new(0.5, 0.8, 3.0),
        ..Camera::default()
    };
    for shading in [
        Shading::Unlit,
        Shading::Flat,
        Shading::Gouraud,
        Shading::Phong,
        Shading::VertexColour,
    ] {
        for reflection in [
            cg_core::render::Reflection::Phong,
            cg_core::render::Reflection::BlinnPhong,
        ] {
            let settings = RenderSettings {
                shading,
                reflection,
                ..RenderSettings::default()
            };
            let (fb, _) = render(&scene, &camera, &settings, 48, 36);
            for (x, y) in [
                (24, 18),
                (30, 18),
                (10, 10),
                (0, 0),
                (20, 25),
                (33, 12),
                (26, 20),
            ] {
                let t = trace_pixel(&scene, &camera, &settings, 48, 36, x, y).unwrap();
                let i = (y * 48 + x) as usize;
                assert_eq!(
                    Some(t.colour),
                    fb.pixel(x, y),
                    "{shading:?} {reflection:?} ({x}, {y})"
                );
                assert_eq!(t.depth.to_bits(), fb.depth[i].to_bits());
                let face = t.winner.map_or(NO_FACE, |w| t.fragments[w].face);
                assert_eq!(face, fb.face[i]);
                if shading == Shading::Phong && face != NO_FACE {
                    assert_eq!(t.lights.len(), 3);
                }
            }
        }
    }
    // Per-fragment Phong shades runs of pixels in batches and writes them in blocks of eight:
    // every pixel of a frame whose width is not a multiple of eight, against its own trace.
    for reflection in [
        cg_core::render::Reflection::Phong,
        cg_core::render::Reflection::BlinnPhong,
    ] {
        let settings = RenderSettings {
            shading: Shading::Phong,
            reflection,
            ..RenderSettings::default()
        };
        let (w, h) = (45, 37);
        let (fb, _) = render(&scene, &camera, &settings, w, h);
        let mut lit = 0;
        for y in 0..h {
            for x in 0..w {
                let t = trace_pixel(&scene, &camera, &settings, w, h, x, y).unwrap();
                assert_eq!(Some(t.colour), fb.pixel(x, y), "{reflection:?} ({x}, {y})");
                let face = t.winner.map_or(NO_FACE, |w| t.fragments[w].face);
                assert_eq!(face, fb.face[(y * w + x) as usize]);
                lit += usize::from(face != NO_FACE);
            }
        }
        assert!(lit > 300 && lit < 45 * 37 - 300, "{lit}");
    }
    // Behind the cube the sphere's fragment fails the depth test.
    let settings = RenderSettings {
        cull_back_faces: false,
        ..RenderSettings::default()
    };
    let (fb, _) = render(&scene, &camera, &settings, 48, 36);
    let mut saw_fail = false;
    for y in 0..36 {
        for x in 0..48 {
            let t = trace_pixel(&scene, &camera, &settings, 48, 36, x, y).unwrap();
            assert_eq!(Some(t.colour), fb.pixel(x, y));
            saw_fail |= t.fragments.iter().any(|f| !f.passed);
            for f in &t.fragments {
                assert_eq!(f.passed, f.depth < f.depth_before);
            }
        }
    }
    assert!(saw_fail);
}

#[test]
fn interpolation_is_perspective_correct() {
    // A plane seen at a grazing angle: the interpolated world position at a pixel must be
    // where the pixel's ray meets the plane (affine interpolation would miss it).
    let m = mesh(
        vec![
            Vec3::new(-2.0, -1.0, 1.0),
            Vec3::new(2.0, -1.0, 1.0),
            Vec3::new(0.0, -1.0, -9.0),
        ],
        vec![[0, 1, 2]],
    );
    let scene = Scene::single(m, DMat4::IDENTITY, light());
    let camera = Camera {
        eye: DVec3::new(0.0, 0.0, 2.0),
        target: DVec3::new(0.0, -0.3, 0.0),
        ..Camera::default()
    };
    let settings = RenderSettings::default();
    let (w, h) = (64, 48);
    let view = camera.view_from_world().unwrap();
    let proj = camera.clip_from_view(f64::from(w) / f64::from(h)).unwrap();
    let inv = (proj * view).inverse();
    let mut checked = 0;
    for (x, y) in [(32, 30), (32, 40), (20, 35), (40, 26), (32, 25)] {
        let t = trace_pixel(&scene, &camera, &settings, w, h, x, y).unwrap();
        let Some((world, _)) = t.world_normal else {
            continue;
        };
        let ndc_x = (f64::from(x) + 0.5) / f64::from(w) * 2.0 - 1.0;
        let ndc_y = 1.0 - (f64::from(y) + 0.5) / f64::from(h) * 2.0;
        let p = |z: f64| {
            let p = inv * DVec4::new(ndc_x, ndc_y, z, 1.0);
            p.truncate() / p.w
        };
        let (a, b) = (p(-1.0), p(1.0));
        let s = (-1.0 - a.y) / (b.y - a.y);
        let hit = a + (b - a) * s;
        assert!((world.as_dvec3() - hit).length() < 2e-3, "{world} vs {hit}");
        checked += 1;
    }
    assert!(checked >= 4);
}

// ---------------------------------------------------------------------------------------------
// Robustness

#[test]
fn robust_against_bad_geometry_and_cameras() {
    // Degenerate triangles: repeated indices and collinear points.
    let m = mesh(
        vec![Vec3::ZERO, Vec3::X * 0.5, Vec3::X, Vec3::Y * 0.5],
        vec![[0, 0, 1], [0, 1, 2], [0, 1, 3]],
    );
    let scene = Scene::single(m, DMat4::IDENTITY, light());
    let (_, frame) = render(&scene, &ndc_camera(), &unlit(), 32, 32);
    assert_eq!(frame.stats.degenerate, 2);
    assert!(frame.stats.covered_pixels > 0);

    // NaN and infinite coordinates: refused when a mesh is built, skipped when forced in.
    assert!(
        Mesh::from_parts(
            vec![Vec3::NAN, Vec3::X, Vec3::Y],
            vec![[0, 1, 2]],
            None,
            None,
            Vec::new()
        )
        .is_err()
    );
    let mut bad = Mesh::cube();
    bad.positions[0] = Vec3::new(f32::NAN, 0.0, 0.0);
    bad.positions[5] = Vec3::new(f32::INFINITY, 0.0, 0.0);
    let scene = Scene::single(bad, DMat4::IDENTITY, light());
    let (_, frame) = render(&scene, &Camera::default(), &unlit(), 32, 32);
    assert!(frame.stats.non_finite >= 2);
    let mut inf_model = Scene::single(Mesh::cube(), DMat4::IDENTITY, light());
    inf_model.items[0].world_from_model.x_axis.x = f64::INFINITY;
    let mut fb = Framebuffer::new(8, 8).unwrap();
    assert!(matches!(
        Renderer::new(Workers::single()).render(&inf_model, &Camera::default(), &unlit(), &mut fb),
        Err(RenderError::BadModelMatrix { .. })
    ));

    // Everything behind the eye (w < 0): nothing drawn, no panic.
    let behind = Camera {
        eye: DVec3::new(0.0, 0.0, 3.0),
        target: DVec3::new(0.0, 0.0, 6.0),
        ..Camera::default()
    };
    let scene = Scene::single(Mesh::cube(), DMat4::IDENTITY, light());
    let (_, frame) = render(&scene, &behind, &unlit(), 32, 32);
    assert_eq!(frame.stats.covered_pixels, 0);
    assert_eq!(frame.stats.outside, 12);

    // The camera inside a cube: culled from inside, every pixel covered without culling.
    let inside = Camera {
        eye: DVec3::new(0.1, 0.2, 0.3),
        ..Camera::default()
    };
    let (_, frame) = render(&scene, &inside, &unlit(), 32, 24);
    assert_eq!(frame.stats.covered_pixels, 0);
    let no_cull = RenderSettings {
        cull_back_faces: false,
        ..unlit()
    };
    let (_, frame) = render(&scene, &inside, &no_cull, 32, 24);
    assert_eq!(frame.stats.covered_pixels, 32 * 24);

    // Huge coordinates.
    let scene = Scene::single(
        mesh(
            vec![
                Vec3::splat(-1e30),
                Vec3::new(1e30, -1e30, 0.0),
                Vec3::new(0.0, 1e30, -1e30),
            ],
            vec![[0, 1, 2]],
        ),
        DMat4::IDENTITY,
        light(),
    );
    let _ = render(
        &scene,
        &Camera::default(),
        &RenderSettings::default(),
        16,
        16,
    );

    // Zero-size viewports and impossible cameras are errors.
    assert!(matches!(
        Framebuffer::new(0, 10),
        Err(RenderError::EmptyViewport { .. })
    ));
    assert!(
        render_mesh(
            &Mesh::cube(),
            DMat4::IDENTITY,
            light(),
            &Camera::default(),
            &unlit(),
            10,
            0
        )
        .is_err()
    );
    for cam in [
        Camera {
            target: Camera::default().eye,
            ..Camera::default()
        },
        Camera {
            near: 0.0,
            ..Camera::default()
        },
        Camera {
            near: 10.0,
            far: 1.0,
            ..Camera::default()
        },
        Camera {
            up: DVec3::Z,
            ..Camera::default()
        },
        Camera {
            projection: Projection::Perspective { fovy: 0.0 },
            ..Camera::default()
        },
    ] {
        assert!(matches!(
            render_mesh(
                &Mesh::cube(),
                DMat4::IDENTITY,
                light(),
                &cam,
                &unlit(),
                10,
                10
            ),
            Err(RenderError::Camera(_))
        ));
    }
    // A traced pixel outside the frame.
    let s = Scene::single(Mesh::cube(), DMat4::IDENTITY, light());
    assert!(matches!(
        trace_pixel(&s, &Camera::default(), &unlit(), 8, 8, 8, 0),
        Err(RenderError::PixelOutside { x: 8, .. })
    ));
    // A draw item naming a mesh that does not exist.
    let mut s = Scene::single(Mesh::cube(), DMat4::IDENTITY, light());
    s.items[0].mesh = 4;
    let mut fb = Framebuffer::new(8, 8).unwrap();
    assert!(matches!(
        Renderer::default().render(&s, &Camera::default(), &unlit(), &mut fb),
        Err(RenderError::NoSuchMesh { .. })
    ));
}

#[test]
fn threads_do_not_change_the_image() {
    let scene = Scene::single(
        Mesh::torus(1.0, 0.4, 48, 24).unwrap(),
        transform::rotation_x(1.0),
        light(),
    );
    let camera = Camera {
        eye: DVec3::new(0.3, 1.0, 2.2),
        ..Camera::default()
    };
    let settings = RenderSettings::default();
    let mut a = Framebuffer::new(200, 150).unwrap();
    let mut b = Framebuffer::new(200, 150).unwrap();
    Renderer::new(Workers::single())
        .render(&scene, &camera, &settings, &mut a)
        .unwrap();
    Renderer::new(Workers::new(5))
        .render(&scene, &camera, &settings, &mut b)
        .unwrap();
    assert_eq!(a, b);
}

// ---------------------------------------------------------------------------------------------
// Golden images

fn read_png(path: &std::path::Path) -> Option<(u32, u32, Vec<u8>)> {
    let file = std::fs::File::open(path).ok()?;
    let decoder = png::Decoder::new(std::io::BufReader::new(file));
    let mut reader = decoder.read_info().ok()?;
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).ok()?;
    buf.truncate(info.buffer_size());
    Some((info.width, info.height, buf))
}

fn write_png(path: &std::path::Path, fb: &Framebuffer) {
    let file = std::fs::File::create(path).unwrap();
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), fb.width(), fb.height());
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header()
        .unwrap()
        .write_image_data(&fb.colour)
        .unwrap();
}

/// Compares with `core/tests/images/NAME.png` pixel for pixel; `UPDATE_GOLDEN=1` rewrites it.
fn golden(name: &str, fb: &Framebuffer) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/images");
    let path = dir.join(format!("{name}.png"));
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(&dir).unwrap();
        write_png(&path, fb);
        return;
    }
    let (w, h, data) =
        read_png(&path).unwrap_or_else(|| panic!("missing golden image {}", path.display()));
    assert_eq!((w, h), (fb.width(), fb.height()), "{name}: size");
    let diff = data
        .chunks(4)
        .zip(fb.colour.chunks(4))
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(
        diff,
        0,
        "{name}: {diff} pixels differ from {}",
        path.display()
    );
}

#[test]
fn golden_images() {
    let camera = Camera {
        eye: DVec3::new(2.0, 1.5, 3.0),
        ..Camera::default()
    };
    let cases: Vec<(&str, Mesh, Shading)> = vec![
        ("cube_unlit", Mesh::cube(), Shading::Unlit),
        ("cube_flat", Mesh::cube(), Shading::Flat),
        (
            "sphere_gouraud",
            Mesh::uv_sphere(24, 12).unwrap(),
            Shading::Gouraud,
        ),
        (
            "sphere_phong",
            Mesh::uv_sphere(24, 12).unwrap(),
            Shading::Phong,
        ),
        (
            "torus_phong",
            Mesh::torus(1.0, 0.4, 32, 16).unwrap(),
            Shading::Phong,
        ),
    ];
    for (name, m, shading) in cases {
        let settings = RenderSettings {
            shading,
            ..RenderSettings::default()
        };
        let fit = m.fit_to_extent_2();
        let fb = render_mesh(&m, fit, light(), &camera, &settings, 96, 72).unwrap();
        golden(name, &fb);
    }
    // The RGB cube with interpolated vertex colours: the corner (1,1,1) is white.
    let cube = Mesh::rgb_cube();
    let settings = RenderSettings {
        shading: Shading::VertexColour,
        ..RenderSettings::default()
    };
    let fb = render_mesh(&cube, DMat4::IDENTITY, light(), &camera, &settings, 96, 72).unwrap();
    golden("rgb_cube", &fb);
    // Materials from an OBJ: two faces, unlit in their Kd.
    let obj = b"mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nusemtl red\nf 1 2 3\nusemtl green\nf 1 3 4\n";
    let mtl = b"newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 1 0\n".to_vec();
    let m = Mesh::from_obj(obj, &mut |_| Some(mtl.clone())).unwrap();
    let fb = render_mesh(
        &m,
        DMat4::IDENTITY,
        light(),
        &ndc_camera(),
        &unlit(),
        16,
        16,
    )
    .unwrap();
    golden("obj_unlit", &fb);
    assert_eq!(fb.pixel(12, 12), Some([255, 0, 0, 255]));
    assert_eq!(fb.pixel(3, 3), Some([0, 255, 0, 255]));
    let _ = Material::default();
}

/// The pixel trace names the interpolation of the projection in force: perspective-correct
/// for `T_P`, plain affine for `T_O` (every w is 1).
#[test]
fn the_pixel_trace_names_the_interpolation_of_its_projection() {
    let scene = cg_core::render::scene::preset_scene("sphere").unwrap();
    let settings = RenderSettings {
        shading: Shading::Phong,
        ..RenderSettings::default()
    };
    let perspective = Camera {
        eye: DVec3::new(0.0, 0.0, 4.0),
        ..Camera::default()
    };
    let orthographic = Camera {
        projection: Projection::Orthographic { height: 3.0 },
        ..perspective
    };
    for (camera, key) in [
        (perspective, "render.pixel.msg.interp"),
        (orthographic, "render.pixel.msg.interp_ortho"),
    ] {
        let t = trace_pixel(&scene, &camera, &settings, 32, 32, 16, 16).unwrap();
        let keys: Vec<&str> = t
            .trace
            .steps
            .iter()
            .map(|s| s.message.key.as_str())
            .collect();
        assert!(keys.contains(&key), "{key} in {keys:?}");
    }
}
