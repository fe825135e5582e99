//! Writes the bench scene for the peer benchmark against Mesa (`scripts/mesa_bench.c`, driven
//! by `scripts/peer_bench.py`): `cargo run --release -p cg-core --example peer_scene -- OUTPUT
//! DISTANCE FRAMES [MESH] [WIDTH HEIGHT]` (MESH: an `.off` or `.obj` file, or `sphere` for the
//! built-in UV sphere, the default; 1024 × 768 unless given).
//!
//! The file holds what the renderer itself uses, so that OpenGL draws the same scene: the
//! mesh's model-space positions and vertex normals as `f32`, its triangles, and for each
//! timed frame `i` of `cg-workbench bench` the matrices `clip_from_model`, `world_from_model`
//! and the normal matrix, computed in `f64` as the renderer computes them and rounded to `f32`
//! as it rounds them; the eye, the light, the material and the clear colour. Little-endian:
//!
//! ```text
//! "CGPEER01"
//! u32 width, height, frames, vertices, triangles
//! f32 clear[4], eye[3], light[3], ambient[3], diffuse[3], specular[3], shininess
//! frames × (f32 clip_from_model[16], world_from_model[16], normal[9])   column-major
//! vertices × (f32 position[3], normal[3])
//! triangles × u32[3]
//! ```
//!
//! `ambient`, `diffuse` and `specular` are the material's terms times the light's (the white
//! light of the bench: 1), so the fragment shader is
//! `ambient + max(n·l, 0)·diffuse + max(r·l, 0)^shininess·specular` with `r = 2(n·v)n − v`.

#[path = "shared/mesh_file.rs"]
mod mesh_file;

use cg_core::render::bench::BenchScene;
use cg_core::render::{LightKind, Mesh, transform};
use glam::DMat4;
use std::io::Write;

fn mesh(arg: Option<&str>) -> Result<Mesh, String> {
    match arg {
        None | Some("sphere") => Ok(Mesh::bench_default()),
        Some(path) => mesh_file::read(path),
    }
}

fn put(out: &mut Vec<u8>, xs: &[f32]) {
    for x in xs {
        out.extend_from_slice(&x.to_le_bytes());
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: peer_scene OUTPUT DISTANCE FRAMES [MESH|sphere] [WIDTH HEIGHT]";
    let output = args.get(1).ok_or(usage)?;
    let distance: f64 = args.get(2).and_then(|s| s.parse().ok()).ok_or(usage)?;
    let frames: u32 = args.get(3).and_then(|s| s.parse().ok()).ok_or(usage)?;
    let width: u32 = args.get(5).and_then(|s| s.parse().ok()).unwrap_or(1024);
    let height: u32 = args.get(6).and_then(|s| s.parse().ok()).unwrap_or(768);
    let bench = BenchScene::new(mesh(args.get(4).map(String::as_str))?, distance);
    let m = &bench.scene.meshes[0];
    let light = bench.scene.lights[0];
    let LightKind::Point { position } = light.kind else {
        return Err("the bench light is a point light".into());
    };
    let mat = &m.materials.first().cloned().unwrap_or_default();
    let view = bench.camera.view_from_world().map_err(|e| e.to_string())?;
    let proj = bench
        .camera
        .clip_from_view(f64::from(width) / f64::from(height))
        .map_err(|e| e.to_string())?;
    let clip_from_world: DMat4 = proj * view;
    let mut out = Vec::new();
    out.extend_from_slice(b"CGPEER01");
    for n in [
        width,
        height,
        frames,
        m.positions.len() as u32,
        m.triangles.len() as u32,
    ] {
        out.extend_from_slice(&n.to_le_bytes());
    }
    put(&mut out, &bench.settings.background.extend(1.0).to_array());
    put(&mut out, &bench.camera.eye.as_vec3().to_array());
    put(&mut out, &position.to_array());
    put(&mut out, &(mat.ambient * light.ambient).to_array());
    put(&mut out, &(mat.diffuse * light.diffuse).to_array());
    put(&mut out, &(mat.specular * light.specular).to_array());
    put(&mut out, &[mat.shininess]);
    // The timed frames of `cg-workbench bench` are frames 0..FRAMES (after a warm-up frame 0).
    for i in 0..frames as usize {
        let model = bench.model(i);
        let normal = transform::normal_matrix(&model).map_err(|e| e.to_string())?;
        put(
            &mut out,
            &(clip_from_world * model).as_mat4().to_cols_array(),
        );
        put(&mut out, &model.as_mat4().to_cols_array());
        put(&mut out, &normal.as_mat3().to_cols_array());
    }
    for (p, n) in m.positions.iter().zip(&m.normals) {
        put(&mut out, &p.to_array());
        put(&mut out, &n.to_array());
    }
    for t in &m.triangles {
        for i in t {
            out.extend_from_slice(&i.to_le_bytes());
        }
    }
    std::fs::File::create(output)
        .and_then(|mut f| f.write_all(&out))
        .map_err(|e| format!("{output}: {e}"))
}

fn main() {
    if let Err(e) = run() {
        eprintln!("peer_scene: {e}");
        std::process::exit(2);
    }
}
