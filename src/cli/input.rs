//! Reading the files the command line is given: every file is untrusted.
//!
//! A file is read only when it is a regular file (a FIFO would block, a device such as
//! `/dev/zero` never ends) and only up to a limit per kind of file; beyond it the file is
//! refused with one line, before more memory is taken.

use super::Failure;
use std::io::Read as _;
use std::path::Path;

/// The most bytes of a mesh file (OBJ or OFF): 256 MiB.
pub const MAX_MESH_BYTES: u64 = 256 << 20;
/// The most bytes of one MTL file: 16 MiB.
pub const MAX_MTL_BYTES: u64 = 16 << 20;
/// The most bytes of all MTL files one OBJ names together: 64 MiB.
pub const MAX_MTL_TOTAL_BYTES: u64 = 64 << 20;
/// The most bytes of a trace file (`trace --load`): 64 MiB.
pub const MAX_TRACE_BYTES: u64 = 64 << 20;

/// `bytes` in MiB for messages.
fn mib(bytes: u64) -> u64 {
    bytes >> 20
}

/// Reads `path` if it is a regular file of at most `limit` bytes. `what` names the kind of
/// file in English and German (`("mesh", "Netz")`).
pub fn read_limited(path: &Path, limit: u64, what: (&str, &str)) -> Result<Vec<u8>, Failure> {
    let (en, de) = what;
    let cannot = |e: &std::io::Error| {
        Failure::refused(
            format!("cannot read the {en} file {}: {e}", path.display()),
            format!("die {de}-Datei {} ist nicht lesbar: {e}", path.display()),
        )
    };
    let not_regular = || {
        Failure::refused(
            format!(
                "the {en} file {} is not a regular file (a device, FIFO or directory is not read)",
                path.display()
            ),
            format!(
                "die {de}-Datei {} ist keine gewöhnliche Datei (Geräte, FIFOs und Verzeichnisse werden nicht gelesen)",
                path.display()
            ),
        )
    };
    let too_large = || {
        Failure::refused(
            format!(
                "the {en} file {} is larger than {} MiB",
                path.display(),
                mib(limit)
            ),
            format!(
                "die {de}-Datei {} ist größer als {} MiB",
                path.display(),
                mib(limit)
            ),
        )
    };
    // Checked before opening: opening a FIFO blocks until a writer comes.
    let meta = std::fs::metadata(path).map_err(|e| cannot(&e))?;
    if !meta.is_file() {
        return Err(not_regular());
    }
    if meta.len() > limit {
        return Err(too_large());
    }
    let file = std::fs::File::open(path).map_err(|e| cannot(&e))?;
    // The file may have been swapped since the check, and /proc files report length 0: the
    // open handle is checked again and the read itself is bounded.
    if !file.metadata().map_err(|e| cannot(&e))?.is_file() {
        return Err(not_regular());
    }
    let mut bytes = Vec::new();
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| cannot(&e))?;
    if bytes.len() as u64 > limit {
        return Err(too_large());
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_devices_directories_and_large_files() {
        let dir = tempfile::tempdir().expect("temp dir");
        let f = dir.path().join("a.off");
        std::fs::write(&f, b"0123456789").expect("write");
        assert_eq!(
            read_limited(&f, 10, ("mesh", "Netz")).ok(),
            Some(b"0123456789".to_vec())
        );
        let line = |r: Result<Vec<u8>, Failure>| match r {
            Err(e) => e.line(cg_core::Lang::En),
            Ok(b) => format!("read {} bytes", b.len()),
        };
        assert!(line(read_limited(&f, 9, ("mesh", "Netz"))).contains("larger than 0 MiB"));
        assert!(
            line(read_limited(dir.path(), 10, ("mesh", "Netz"))).contains("not a regular file")
        );
        if Path::new("/dev/zero").exists() {
            assert!(
                line(read_limited(Path::new("/dev/zero"), 10, ("mesh", "Netz")))
                    .contains("not a regular file")
            );
        }
        assert!(
            line(read_limited(&dir.path().join("none"), 10, ("mesh", "Netz")))
                .contains("cannot read the mesh file")
        );
    }
}
