//! Casts frames of the ray-tracing bench scene (`bench --method raytrace`) in a loop, for
//! profilers: `cargo run --release -p cg-core --example ray_profile -- DISTANCE FRAMES THREADS
//! [noshadows]`. Prints the mean frame time, the rays, the triangle tests per ray and a hash of
//! the last frame (the same bits on every build that casts the same picture).

use cg_core::raytrace::cast::RayBench;
use cg_core::render::{Framebuffer, Mesh, Workers};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let distance: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(3.6);
    let frames: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(5);
    let threads: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
    let shadows = args.get(4).is_none_or(|s| s != "noshadows");
    let Ok(bench) = RayBench::new(Mesh::bench_default(), distance, shadows) else {
        return;
    };
    let Ok(mut fb) = Framebuffer::new(1024, 768) else {
        return;
    };
    let workers = Workers::new(threads);
    let start = std::time::Instant::now();
    let mut last = None;
    for _ in 0..frames {
        last = bench.frame(&mut fb, workers).ok();
    }
    let ms = start.elapsed().as_secs_f64() * 1000.0 / frames.max(1) as f64;
    let hash = fb.colour.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    });
    if let Some(s) = last {
        let rays = s.rays();
        println!(
            "{ms:.2} ms/frame (mean), {rays} rays, {:.2} Mrays/s, {:.2} tests/ray, {:.2} nodes/ray, hash {hash:016x}",
            rays as f64 / ms / 1e3,
            s.tests as f64 / rays.max(1) as f64,
            s.nodes as f64 / rays.max(1) as f64
        );
    }
}
