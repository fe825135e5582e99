//! The mesh file of the profiling examples (`frame_profile`, `peer_scene`): an `.off` or `.obj`
//! file (an OBJ without its MTL files), read whole.

use cg_core::render::Mesh;

/// The mesh in the file at `path`, or what went wrong, naming the file.
pub fn read(path: &str) -> Result<Mesh, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{path}: {e}"))?;
    let off = std::path::Path::new(path)
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("off"));
    let m = if off {
        Mesh::from_off(&String::from_utf8_lossy(&bytes))
    } else {
        Mesh::from_obj(&bytes, &mut |_| None)
    };
    m.map_err(|e| format!("{path}: {e}"))
}
