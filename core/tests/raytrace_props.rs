//! Property tests of the ray-tracing chapter: the slab test against interval arithmetic,
//! the BVH and the octree against brute force, and the ray cast against the rasteriser.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use cg_core::Rational;
use cg_core::raytrace::Ray;
use cg_core::raytrace::accel::{Bvh, Counts, SceneTriangles, Tri, brute_force};
use cg_core::raytrace::cast::{CastOptions, Caster};
use cg_core::raytrace::octree::Octree;
use cg_core::raytrace::slab::{SlabInput, slab};
use cg_core::render::{Framebuffer, RenderSettings, Renderer, Shading, Workers, scene};
use glam::Vec3;
use proptest::prelude::*;

/// The interval of α where the line lies in the box, by intersecting the three slabs'
/// intervals with exact rationals (an independent formulation: per axis the set
/// {α : lo ≤ V + α r ≤ hi}).
fn interval(
    lo: &[i64; 3],
    hi: &[i64; 3],
    v: &[i64; 3],
    r: &[i64; 3],
) -> Option<(Rational, Rational)> {
    let mut a: Option<Rational> = None;
    let mut b: Option<Rational> = None;
    for k in 0..3 {
        if r[k] == 0 {
            if v[k] < lo[k] || v[k] > hi[k] {
                return None;
            }
            continue;
        }
        let t1 = Rational::new(i128::from(lo[k] - v[k]), i128::from(r[k])).unwrap();
        let t2 = Rational::new(i128::from(hi[k] - v[k]), i128::from(r[k])).unwrap();
        let (n, f) = if t1 <= t2 { (t1, t2) } else { (t2, t1) };
        a = Some(a.map_or(n.clone(), |x: Rational| x.max(n)));
        b = Some(b.map_or(f.clone(), |x: Rational| x.min(f)));
    }
    Some((a.unwrap(), b.unwrap()))
}

fn ints(v: &[i64; 3]) -> Vec<Rational> {
    v.iter().map(|&x| Rational::int(x)).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn slab_matches_interval_arithmetic(
        lo in prop::array::uniform3(-5i64..5),
        ext in prop::array::uniform3(0i64..5),
        v in prop::array::uniform3(-8i64..8),
        r in prop::array::uniform3(-3i64..3),
    ) {
        prop_assume!(r != [0, 0, 0]);
        let hi = [lo[0] + ext[0], lo[1] + ext[1], lo[2] + ext[2]];
        let s = slab(&SlabInput { min: ints(&lo), max: ints(&hi), origin: ints(&v), direction: ints(&r), pitfall: false }).unwrap();
        let want = interval(&lo, &hi, &v, &r).is_some_and(|(a, b)| a <= b && b > Rational::ZERO);
        prop_assert_eq!(s.hit, want);
        if let Some((a, b)) = interval(&lo, &hi, &v, &r) {
            prop_assert_eq!(s.alpha_min, Some(a));
            prop_assert_eq!(s.alpha_max, Some(b));
        }
        // The misprinted α_max ← max never rejects a ray whose slabs all contain it somewhere.
        let p = slab(&SlabInput { min: ints(&lo), max: ints(&hi), origin: ints(&v), direction: ints(&r), pitfall: true }).unwrap();
        prop_assert_eq!(p.correct_hit, s.hit);
        if s.hit { prop_assert!(p.hit); }
    }

    #[test]
    fn bvh_and_octree_match_brute_force(
        seed in 0u64..1000,
        o in prop::array::uniform3(-3.0f32..3.0),
        d in prop::array::uniform3(-1.0f32..1.0),
    ) {
        let dir = Vec3::from_array(d);
        prop_assume!(dir.length() > 0.1);
        let tris = random_tris(seed, 200);
        let ray = Ray { origin: Vec3::from_array(o), dir };
        let bvh = Bvh::build(&tris);
        let oct = Octree::build(&tris);
        let want = brute_force(&tris, &ray, 0.0, f32::INFINITY, false);
        let mut counts = Counts::default();
        let got = bvh.closest(&ray, 0.0, f32::INFINITY, false, &mut counts);
        prop_assert_eq!(got.map(|h| h.tri), want.map(|h| h.tri));
        prop_assert_eq!(bvh.occluded(&ray, 0.0, f32::INFINITY, &mut counts), want.is_some());
        let walk = oct.trace(&ray, false, serde_json::Value::Null);
        match (walk.hit, want) {
            (Some(a), Some(w)) => prop_assert!((a - w.alpha).abs() <= 1e-5 * w.alpha.max(1.0)),
            (None, None) => {}
            (a, w) => prop_assert!(false, "octree {a:?}, brute force {w:?}"),
        }
        prop_assert_eq!(walk.hit_brute_force, want.map(|h| h.alpha));
        prop_assert_eq!(walk.tests_brute_force, 200);
    }
}

fn random_tris(seed: u64, n: usize) -> Vec<Tri> {
    let mut z = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = move || {
        z ^= z << 13;
        z ^= z >> 7;
        z ^= z << 17;
        (z >> 40) as f32 / (1u64 << 24) as f32 * 4.0 - 2.0
    };
    (0..n)
        .map(|_| {
            let c = Vec3::new(next(), next(), next());
            let e1 = Vec3::new(next(), next(), next()) * 0.3;
            let e2 = Vec3::new(next(), next(), next()) * 0.3;
            Tri::new(c, c + e1, c + e2)
        })
        .collect()
}

#[test]
fn octree_and_bvh_test_fewer_triangles_than_brute_force() {
    let sc = scene::preset_scene("bench").unwrap();
    let tris = SceneTriangles::from_scene(&sc).unwrap();
    let oct = Octree::build(&tris.tris);
    let bvh = Bvh::build(&tris.tris);
    let ray = Ray {
        origin: Vec3::new(0.1, 0.2, 5.0),
        dir: Vec3::new(0.0, 0.0, -1.0),
    };
    let walk = oct.trace(&ray, false, serde_json::Value::Null);
    assert!(walk.hit.is_some());
    assert!(
        walk.tests * 100 < walk.tests_brute_force,
        "{} vs {}",
        walk.tests,
        walk.tests_brute_force
    );
    let mut counts = Counts::default();
    let h = bvh
        .closest(&ray, 0.0, f32::INFINITY, false, &mut counts)
        .unwrap();
    assert!((h.alpha - walk.hit.unwrap()).abs() < 1e-5);
    assert!(counts.tests < 64, "{counts:?}");
}

/// Pixels of the ray-cast unlit picture that differ from the rasterised one, each checked to
/// lie on an edge tie: its ray cast a sixty-fourth of a pixel aside changes the face.
fn compare_with_raster(name: &str, width: u32, height: u32, cull: bool) {
    let sc = scene::preset_scene(name).unwrap();
    let camera = cg_core::render::Camera::default();
    let settings = RenderSettings {
        shading: Shading::Unlit,
        cull_back_faces: cull,
        ..RenderSettings::default()
    };
    let mut raster = Framebuffer::new(width, height).unwrap();
    Renderer::new(Workers::single())
        .render(&sc, &camera, &settings, &mut raster)
        .unwrap();
    let caster = Caster::new(&sc).unwrap();
    let opts = CastOptions {
        cull_back_faces: cull,
        background: settings.background,
        ..CastOptions::default()
    };
    let mut cast = Framebuffer::new(width, height).unwrap();
    caster
        .cast(&camera, &opts, &mut cast, Workers::new(2))
        .unwrap();
    let cam = cg_core::raytrace::cast::RayCamera::new(&camera, width, height).unwrap();
    let mut differ = 0;
    let mut covered = 0;
    for y in 0..height {
        for x in 0..width {
            let i = (y * width + x) as usize;
            covered += usize::from(cast.face[i] != cg_core::render::pipeline::NO_FACE);
            if raster.colour[i * 4..i * 4 + 4] == cast.colour[i * 4..i * 4 + 4] {
                continue;
            }
            differ += 1;
            let face_at = |dx: f32, dy: f32| {
                let ray = cam.ray(x as f32 + 0.5 + dx, y as f32 + 0.5 + dy);
                caster
                    .primary_hit(&cam, &ray, &opts, &mut Counts::default())
                    .map(|h| h.tri)
            };
            let here = face_at(0.0, 0.0);
            let s = 1.0 / 64.0;
            let tie = [(s, 0.0), (-s, 0.0), (0.0, s), (0.0, -s)]
                .iter()
                .any(|&(dx, dy)| face_at(dx, dy) != here);
            assert!(tie, "{name}: pixel ({x}, {y}) differs and is no edge tie");
        }
    }
    assert!(
        covered > (width * height / 30) as usize,
        "{name}: the scene must cover the picture"
    );
    assert!(
        differ * 100 < covered,
        "{name}: {differ} of {covered} pixels differ"
    );
}

#[test]
fn ray_cast_equals_the_rasteriser_except_edge_ties() {
    compare_with_raster("icosphere", 160, 120, true);
    compare_with_raster("torus", 160, 120, true);
    compare_with_raster("cube", 97, 61, false);
    compare_with_raster("teapot", 128, 96, true);
}
