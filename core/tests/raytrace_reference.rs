//! The ray-tracing chapter against independent references: shapely's point in polygon
//! (`scripts/raytrace_reference.py`) over random polygons in random planes, numpy's ray
//! intersections, the vertex-on-axis cases and a ray tree by hand.

#![allow(clippy::unwrap_used, clippy::float_cmp)] // test helpers outside #[test] functions

use cg_core::Rational;
use cg_core::raytrace::intersect::{IntersectInput, Surface, intersect};
use cg_core::raytrace::polygon::{PolygonInput, point_in_polygon};
use cg_core::raytrace::raysum::{RayNode, RaySumInput, ray_sum};
use serde_json::Value;

fn q(x: &Value) -> Rational {
    Rational::parse(&x.to_string()).unwrap()
}

fn v3(x: &Value) -> Vec<Rational> {
    x.as_array().unwrap().iter().map(q).collect()
}

fn data() -> Value {
    serde_json::from_str(include_str!("data/raytrace_reference.json")).unwrap()
}

#[test]
fn point_in_polygon_matches_shapely() {
    let d = data();
    let cases = d["point_in_polygon"].as_array().unwrap();
    assert!(cases.len() >= 2000);
    let mut boundary = 0;
    for c in cases {
        let input = PolygonInput {
            polygon: c["polygon"].as_array().unwrap().iter().map(v3).collect(),
            point: v3(&c["point"]),
        };
        let r = point_in_polygon(&input).unwrap();
        assert_eq!(r.inside, c["covers"].as_bool().unwrap(), "{input:?}");
        assert_eq!(r.on_boundary, c["boundary"].as_bool().unwrap(), "{input:?}");
        boundary += usize::from(r.on_boundary);
        // The trace's result is the typed result.
        assert_eq!(r.trace.result["inside"], serde_json::json!(r.inside));
        assert_eq!(r.trace.result["crossings"], serde_json::json!(r.crossings));
    }
    assert!(boundary > 20, "the data must exercise the boundary");
}

fn pip(poly: &[[i64; 2]], s: [i64; 2]) -> cg_core::raytrace::polygon::PointInPolygon {
    let v = |p: [i64; 2]| vec![Rational::int(p[0]), Rational::int(p[1]), Rational::int(0)];
    point_in_polygon(&PolygonInput {
        polygon: poly.iter().map(|&p| v(p)).collect(),
        point: v(s),
    })
    .unwrap()
}

#[test]
fn vertex_on_the_axis_by_hand() {
    // S = (1, 0). The vertex (3, 0) lies on the positive x axis with neighbours y = −2 and 2:
    // the signs differ, it counts once; the edges at it count nothing themselves.
    let r = pip(&[[0, 0], [4, -2], [3, 0], [4, 2]], [1, 0]);
    assert_eq!((r.inside, r.crossings, r.on_boundary), (true, 1, false));
    assert_eq!(r.vertices.len(), 2); // (3,0) and (0,0) → moved (−1, 0) on the negative axis
    assert!(r.vertices.iter().any(|v| v.first == 2 && v.counted));
    assert!(
        r.vertices
            .iter()
            .any(|v| v.first == 0 && !v.counted && !v.positive)
    );
    // A vertex touching the axis from one side: neighbours' y of the same sign, no count.
    let r = pip(&[[0, -2], [4, -2], [3, 0], [6, 2], [0, 2]], [5, 0]);
    // S = (5, 0) lies to the right of the vertex (3, 0)? No: moved (−2, 0) is on the negative
    // axis, and the edge (6,2)→(0,2) etc. are above: S is outside.
    assert!(!r.inside);
    let r = pip(&[[0, -2], [4, -2], [3, 0], [4, 2], [0, 2]], [1, 0]);
    assert_eq!((r.inside, r.crossings), (true, 1));
    // A notch touching the axis: (3,0) with neighbours (4, 2) and (4, 2)… same sign: 0 or 2.
    let r = pip(
        &[[0, -3], [6, -3], [6, 3], [4, 3], [3, 0], [2, 3], [0, 3]],
        [1, 0],
    );
    assert!(r.inside);
    assert!(
        r.vertices
            .iter()
            .any(|v| v.first == 4 && !v.counted && v.positive)
    );
    // A run of vertices on the axis: (2,0) and (3,0) with the neighbours (0,−2) and (4,2):
    // looked past, the signs differ, one crossing.
    let r = pip(&[[0, -2], [2, 0], [3, 0], [4, 2], [0, 2]], [1, 0]);
    assert_eq!((r.inside, r.crossings), (true, 1));
    assert!(
        r.vertices
            .iter()
            .any(|v| v.first == 1 && v.last == 2 && v.counted)
    );
    // The same run with both neighbours below: no crossing, outside.
    let r = pip(&[[0, -2], [2, 0], [3, 0], [4, -2], [6, 4], [-1, 4]], [1, 0]);
    assert!(
        r.vertices
            .iter()
            .any(|v| v.first == 1 && v.last == 2 && !v.counted)
    );
    // S on an edge and on a vertex.
    assert!(pip(&[[0, 0], [4, 0], [0, 4]], [2, 0]).on_boundary);
    assert!(pip(&[[0, 0], [4, 0], [0, 4]], [0, 0]).on_boundary);
    // Degenerate input.
    let line = PolygonInput {
        polygon: vec![
            vec![Rational::int(0); 3],
            vec![Rational::int(1); 3],
            vec![Rational::int(2); 3],
        ],
        point: vec![Rational::int(0); 3],
    };
    assert!(point_in_polygon(&line).is_err());
}

#[test]
fn dropped_axis_is_the_dominant_one() {
    // The plane x + 2y + 3z = 1·…: n ∥ (6, 3, 2)·k, the largest |n_k| is x's.
    let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
    let r = point_in_polygon(&PolygonInput {
        polygon: vec![v([1, 0, 0]), v([0, 2, 0]), v([0, 0, 3])],
        point: v([1, 1, 1]),
    })
    .unwrap();
    assert_eq!(r.dropped_axis, 0);
    assert_eq!(r.trace.result["dropped_axis"], "x");
}

#[test]
fn intersections_match_numpy() {
    let d = data();
    for c in d["rays"].as_array().unwrap() {
        let surface = match c["kind"].as_str().unwrap() {
            "sphere" => Surface::Sphere {
                center: v3(&c["center"]),
                radius: q(&c["radius"]),
            },
            "plane" => Surface::Plane {
                point: v3(&c["point"]),
                normal: v3(&c["normal"]),
            },
            _ => Surface::Triangle {
                vertices: c["vertices"].as_array().unwrap().iter().map(v3).collect(),
            },
        };
        let input = IntersectInput {
            origin: v3(&c["origin"]),
            direction: v3(&c["direction"]),
            surface,
        };
        let r = intersect(&input).unwrap();
        let want: Vec<f64> = c["alphas"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_f64().unwrap())
            .collect();
        let got: Vec<f64> = r
            .alphas
            .iter()
            .map(cg_core::foundations::Scalar::to_f64)
            .collect();
        assert_eq!(got.len(), want.len(), "{input:?}: {got:?} vs {want:?}");
        for (g, w) in got.iter().zip(&want) {
            cg_core::assert_close!(*g, *w, 1e-9, "{input:?}: {got:?} vs {want:?}");
        }
        let hit = want.iter().copied().find(|&a| a > 0.0);
        assert_eq!(
            r.hit
                .as_ref()
                .map(cg_core::foundations::Scalar::to_f64)
                .is_some(),
            hit.is_some()
        );
    }
}

#[test]
fn sphere_by_hand() {
    // V = 0, r = (0,0,−1), C = (0,0,−5), R = 3: a = 1, b = 10, c = 16, Δ = 36, α = 2 and 8.
    let r = intersect(&IntersectInput::default()).unwrap();
    let exact: Vec<String> = r
        .alphas
        .iter()
        .map(|a| a.exact().unwrap().to_string())
        .collect();
    assert_eq!(exact, ["2", "8"]);
    assert_eq!(r.hit.unwrap().to_f64(), 2.0);
    assert_eq!(r.trace.result["point"], serde_json::json!([0.0, 0.0, -2.0]));
}

#[test]
fn ray_tree_sum_by_hand() {
    // I_r = 2/5 + 1/2·(background 1/10) = 9/20, I_t = 3/5,
    // I = 1/2 + 1/2·9/20 + 1/4·3/5 = 7/8.
    let r = ray_sum(&RaySumInput::default()).unwrap();
    assert_eq!(r.intensity, Rational::new(7, 8).unwrap());
    let ir = r.sums.iter().find(|s| s.path == "r").unwrap();
    assert_eq!(ir.intensity, Rational::new(9, 20).unwrap());
    assert_eq!(r.sums.last().unwrap().path, "");
    // A node whose parent is missing is refused.
    let bad = RaySumInput {
        nodes: vec![RayNode {
            path: "rr".into(),
            local: Rational::ONE,
            ks: Rational::ZERO,
            kt: Rational::ZERO,
        }],
        background: Rational::ZERO,
    };
    assert!(ray_sum(&bad).is_err());
}

// The recursive tracer's ray tree on a scene small enough to work by hand: a mirror sphere
// in front of a diffuse floor, one white point light.
//
// - Sphere C = (0, 0, 0), R = 1: k_a = 0.1, k_d = 0, k_s(Phong) = 0.8, n = 32, mirror
//   k_s = 0.8. Floor y = −2 (one colour): k_a = 0.2, k_d = 0.6, no highlight, no mirror.
//   Light at L = (0, 2, 3) with L_a = 0.5, L_d = L_s = 1.
// - The eye E = (0, 4, 5) looks at (0, 0, 1); the one pixel of a 1 × 1 frame is cast
//   through the centre, d = (0, −1, −1)/√2. |E + s·d̃ − C|² = 1 with d̃ = (0, −1, −1) gives
//   2(s − 4)(s − 5) = 0: the first hit is P = (0, 0, 1), n = (0, 0, 1).
// - At P: l = (L − P)/|L − P| = (0, 1, 1)/√2, n·l = 1/√2 > 0, the shadow ray leaves the
//   sphere and passes nothing (ρ = 1); k_d = 0, and the highlight's r_l = 2(n·l)n − l =
//   (0, −1, 1)/√2 is perpendicular to v = −d = (0, 1, 1)/√2, so (r_l·v)^32 = 0:
//   I_local = k_a L_a = 0.1 · 0.5 = 0.05.
// - The reflected ray r = d − 2(d·n)n = (0, −1, 1)/√2 from P meets the floor y = −2 at
//   Q = (0, −2, 3) (α = 2√2 ≈ 2.828). Its normal (0, 1, 0); the light lies straight above
//   Q: l = (0, 1, 0), n·l = 1, and the shadow ray x = 0, z = 3, y ∈ [−2, 2] keeps a distance
//   ≥ 3 from C (ρ = 1): I_r = 0.2 · 0.5 + 0.6 · 1 · 1 = 0.7, a leaf (k_s = k_t = 0).
// - I = I_local + k_s I_r = 0.05 + 0.8 · 0.7 = 0.61. With the depth limit 0 the reflected
//   ray is not cast: I = 0.05.
#[test]
fn tracer_ray_tree_by_hand() {
    use cg_core::raytrace::tracer::{
        Object, RayKind, Shape, Surface as TraceSurface, TraceOptions, TraceScene, Tracer,
    };
    use cg_core::render::mesh::Material;
    use cg_core::render::{Camera, Light, LightKind, Projection, Scene};
    use glam::{DVec3, Vec3};

    let grey = |a: f32, d: f32, s: f32| Material {
        name: String::new(),
        ambient: Vec3::splat(a),
        diffuse: Vec3::splat(d),
        specular: Vec3::splat(s),
        shininess: 32.0,
        ..Material::default()
    };
    let scene = TraceScene {
        scene: Scene {
            meshes: Vec::new(),
            items: Vec::new(),
            lights: vec![Light {
                kind: LightKind::Point {
                    position: Vec3::new(0.0, 2.0, 3.0),
                },
                ambient: Vec3::splat(0.5),
                diffuse: Vec3::ONE,
                specular: Vec3::ONE,
            }],
        },
        item_surfaces: Vec::new(),
        objects: vec![
            Object {
                shape: Shape::Sphere {
                    center: Vec3::ZERO,
                    radius: 1.0,
                },
                material: grey(0.1, 0.0, 0.8),
                surface: TraceSurface {
                    reflect: 0.8,
                    ..TraceSurface::default()
                },
            },
            Object {
                shape: Shape::Checker {
                    height: -2.0,
                    size: 1.0,
                    other: Vec3::splat(0.6),
                },
                material: grey(0.2, 0.6, 0.0),
                surface: TraceSurface::default(),
            },
        ],
    };
    let camera = Camera {
        eye: DVec3::new(0.0, 4.0, 5.0),
        target: DVec3::new(0.0, 0.0, 1.0),
        up: DVec3::Y,
        projection: Projection::Perspective { fovy: 0.5 },
        near: 0.1,
        far: 100.0,
    };
    let tracer = Tracer::new(scene).unwrap();
    let opts = TraceOptions {
        background: Vec3::splat(0.3),
        ..TraceOptions::default()
    };
    let close = |a: Vec3, b: f32| (a - Vec3::splat(b)).abs().max_element() < 1e-4;
    let tree = tracer.ray_tree(&camera, &opts, 1, 1, 0, 0).unwrap();
    let root = &tree.root;
    let hit = root.hit.as_ref().unwrap();
    assert_eq!(hit.what, "#0");
    assert!(
        (hit.alpha - 4.0 * 2f32.sqrt()).abs() < 1e-4,
        "{}",
        hit.alpha
    );
    assert!((hit.point - Vec3::new(0.0, 0.0, 1.0)).length() < 1e-4);
    assert!(hit.shadows.iter().all(|s| !s.blocked));
    assert!(close(hit.local, 0.05), "{:?}", hit.local);
    assert_eq!(root.children.len(), 1);
    let r = &root.children[0];
    assert_eq!((r.kind, r.path.as_str()), (RayKind::Reflected, "r"));
    let rh = r.hit.as_ref().unwrap();
    assert_eq!(rh.what, "#1");
    assert!((rh.alpha - 2.0 * 2f32.sqrt()).abs() < 1e-3, "{}", rh.alpha);
    assert!((rh.point - Vec3::new(0.0, -2.0, 3.0)).length() < 1e-3);
    assert!(rh.shadows.iter().all(|s| !s.blocked));
    assert!(r.children.is_empty());
    assert!(close(r.intensity, 0.7), "{:?}", r.intensity);
    assert!(close(root.intensity, 0.61), "{:?}", root.intensity);
    // The trace: leaves first, I_r then I; its result is I.
    assert_eq!(tree.trace.table.rows.len(), 2);
    assert_eq!(tree.trace.table.rows[1].cells[0], cg_core::Value::from("I"));
    let i = tree.trace.result["intensity"].as_array().unwrap();
    assert!(i.iter().all(|c| (c.as_f64().unwrap() - 0.61).abs() < 1e-4));

    // No generation below the primary ray: the local intensity alone.
    let flat = tracer
        .ray_tree(&camera, &TraceOptions { depth: 0, ..opts }, 1, 1, 0, 0)
        .unwrap();
    assert!(flat.root.children.is_empty());
    assert!(
        close(flat.root.intensity, 0.05),
        "{:?}",
        flat.root.intensity
    );
}
