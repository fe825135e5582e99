//! Ray–scene queries, in rays per second (criterion's "elem/s"): the nearest hit of 4096 rays
//! from the bench camera's eye through a grid over the model, by the SAH BVH, the octree and,
//! as the baseline measured in the same run, brute force over every triangle. The brute force
//! runs on a 1280-triangle icosphere (on the 75 264-triangle bench sphere one frame would take
//! minutes); the BVH and the octree run on both meshes, so the ratios compare like with like.
//! The BVH build of the bench sphere is timed too.
//!
//! Run: `cargo bench -p cg-core --bench raytrace`.

// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use cg_core::raytrace::Ray;
use cg_core::raytrace::accel::{Bvh, Counts, SceneTriangles, brute_force};
use cg_core::raytrace::octree::Octree;
use cg_core::render::{Mesh, Scene, scene};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use std::hint::black_box;

/// The triangles of `mesh` fitted to extent 2, as the bench scene places them.
fn triangles(mesh: Mesh) -> SceneTriangles {
    let fit = mesh.fit_to_extent_2();
    let s = Scene::single(mesh, fit, scene::default_light());
    SceneTriangles::from_scene(&s).expect("the mesh is valid")
}

/// 64 × 64 rays from (0, 0, 3.6) through a grid over [−1.2, 1.2]² in the plane z = 0.
fn rays() -> Vec<Ray> {
    let eye = Vec3::new(0.0, 0.0, 3.6);
    (0..64 * 64)
        .map(|i| {
            let (x, y) = ((i % 64) as f32, (i / 64) as f32);
            let p = Vec3::new(
                -1.2 + 2.4 * (x + 0.5) / 64.0,
                -1.2 + 2.4 * (y + 0.5) / 64.0,
                0.0,
            );
            Ray {
                origin: eye,
                dir: p - eye,
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let rays = rays();
    let small = triangles(Mesh::icosphere(3).expect("an icosphere"));
    let large = triangles(Mesh::bench_default());
    let mut group = c.benchmark_group("nearest_hit");
    group.throughput(Throughput::Elements(rays.len() as u64));
    group.bench_function("brute_force_1280", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|r| {
                    brute_force(&small.tris, black_box(r), 0.0, f32::INFINITY, true).is_some()
                })
                .count()
        });
    });
    for (name, tris) in [("1280", &small), ("75264", &large)] {
        let bvh = Bvh::build(&tris.tris);
        group.bench_function(format!("bvh_{name}"), |b| {
            b.iter(|| {
                let mut counts = Counts::default();
                rays.iter()
                    .filter(|r| {
                        bvh.closest(black_box(r), 0.0, f32::INFINITY, true, &mut counts)
                            .is_some()
                    })
                    .count()
            });
        });
        let octree = Octree::build(&tris.tris);
        group.bench_function(format!("octree_{name}"), |b| {
            b.iter(|| {
                let mut visits = Vec::new();
                rays.iter()
                    .filter(|r| {
                        visits.clear();
                        octree
                            .closest(black_box(r), 0.0, f32::INFINITY, true, &mut visits)
                            .is_some()
                    })
                    .count()
            });
        });
    }
    group.finish();
    let mut build = c.benchmark_group("bvh_build");
    build.sample_size(10);
    build.throughput(Throughput::Elements(large.tris.len() as u64));
    build.bench_function("sah_binned_75264", |b| {
        b.iter(|| Bvh::build(black_box(&large.tris)));
    });
    build.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
