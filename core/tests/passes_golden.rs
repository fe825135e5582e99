//! The framebuffer passes of the blending chapter against golden images, pixel for pixel:
//! every pass of the four scenes at 96 × 96. `UPDATE_GOLDEN=1` rewrites them (a change of
//! pixels names its reason in the commit).
#![allow(clippy::unwrap_used)]

use cg_core::blend::{PassScene, PassesInput, passes};
use std::path::Path;

fn write_png(path: &Path, size: u32, rgba: &[u8]) {
    let file = std::fs::File::create(path).unwrap();
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), size, size);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header().unwrap().write_image_data(rgba).unwrap();
}

fn read_png(path: &Path) -> Option<(u32, Vec<u8>)> {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).ok()?));
    let mut reader = decoder.read_info().ok()?;
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).ok()?;
    buf.truncate(info.buffer_size());
    Some((info.width, buf))
}

#[test]
fn every_pass_matches_its_golden_image() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/images");
    let update = std::env::var_os("UPDATE_GOLDEN").is_some();
    let mut failures = Vec::new();
    for (scene, name) in [
        (PassScene::Transparency, "transparency"),
        (PassScene::StencilMirror, "mirror"),
        (PassScene::MotionBlur, "motion_blur"),
        (PassScene::Accumulation, "accumulation"),
    ] {
        let out = passes(&PassesInput { scene, size: 96 }).unwrap();
        assert_eq!(out.trace.steps.len(), out.passes.len());
        for (k, pass) in out.passes.iter().enumerate() {
            let path = dir.join(format!("passes_{name}_{}.png", k + 1));
            if update {
                write_png(&path, pass.image.size, &pass.image.rgba);
                continue;
            }
            let Some((size, golden)) = read_png(&path) else {
                failures.push(format!("missing golden image {}", path.display()));
                continue;
            };
            let differing = golden
                .chunks(4)
                .zip(pass.image.rgba.chunks(4))
                .filter(|(a, b)| a != b)
                .count();
            if size != pass.image.size || differing > 0 {
                failures.push(format!("{}: {differing} pixels differ", path.display()));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
