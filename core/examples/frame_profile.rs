//! Renders frames of the bench scene in a loop, for profilers (`valgrind --tool=callgrind`,
//! `perf`): `cargo run --release -p cg-core --example frame_profile -- DISTANCE FRAMES THREADS
//! [TEXTURE [CELL]]` with TEXTURE `none` (default), `bilinear`, `mip-nearest` (bilinear on the
//! nearest mip level) or `trilinear`, on the 8×8 checkerboard of CELL-texel squares (default 32,
//! the bench's texture). With `MESH=FILE` (an `.off` or `.obj` file) the bench scene draws that
//! mesh instead of the built-in sphere, fitted and lit the same way (the scanned meshes of the
//! peer benchmark, `scripts/peer_bench.py`).

#[path = "shared/mesh_file.rs"]
mod mesh_file;

use cg_core::render::bench::BenchScene;
use cg_core::render::{Framebuffer, Mesh, Renderer, Texturing, Workers};
use cg_core::texture::{Filter, Image, MaterialTexture, MipMode, Sampler, Texture};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let distance: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(3.6);
    let frames: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(20);
    let threads: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
    let mesh = match std::env::var("MESH") {
        Ok(path) => match mesh_file::read(&path) {
            Ok(m) => m,
            Err(e) => {
                eprintln!("frame_profile: {e}");
                return;
            }
        },
        Err(_) => Mesh::bench_default(),
    };
    let mut scene = BenchScene::new(mesh, distance);
    let mip = match args.get(4).map(String::as_str) {
        Some("bilinear") => Some(MipMode::Off),
        Some("mip-nearest") => Some(MipMode::Nearest),
        Some("trilinear") => Some(MipMode::Linear),
        _ => None,
    };
    let cell: u32 = args.get(5).and_then(|s| s.parse().ok()).unwrap_or(32);
    if let (Some(mip), Ok(img)) = (mip, Image::checker_scaled(8, cell)) {
        scene.set_texture(
            MaterialTexture::Image(Texture::new(img)),
            Texturing {
                sampler: Sampler {
                    filter: Filter::Bilinear,
                    mip,
                    ..Sampler::default()
                },
                ..Texturing::default()
            },
        );
    }
    let mut renderer = Renderer::new(Workers::new(threads));
    let Ok(mut fb) = Framebuffer::new(1024, 768) else {
        return;
    };
    let mut covered = 0;
    let start = std::time::Instant::now();
    for i in 0..frames {
        if let Ok(f) = scene.render(&mut renderer, i, &mut fb) {
            covered = f.stats.covered_pixels;
        }
    }
    let ms = start.elapsed().as_secs_f64() * 1000.0 / frames as f64;
    // FNV-1a of the last frame's colour buffer: the same bits on every build and machine.
    let hash = fb.colour.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    });
    println!(
        "distance {distance}: {ms:.2} ms/frame (mean), covered {covered}, colour hash {hash:016x}"
    );
}
