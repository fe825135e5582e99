//! What differs between the desktop and the browser, in one place: the clock, the user's
//! folder, and saving a file. A web build replaces these bodies (a download instead of a file,
//! no home folder); nothing else in the app touches the file system for the window's sake or
//! reads `HOME`.

/// A monotonic instant that also works in the browser (`std::time::Instant` panics there).
pub use web_time::Instant;

/// When the program started (set by [`mark_start`] first thing in `main` or the web start).
static START: std::sync::OnceLock<Instant> = std::sync::OnceLock::new();

/// Notes the program's start, for [`since_start`]; later calls change nothing.
pub fn mark_start() {
    START.get_or_init(Instant::now);
}

/// The time since [`mark_start`] (zero when it was never called).
pub fn since_start() -> std::time::Duration {
    START.get().map(Instant::elapsed).unwrap_or_default()
}

/// A line for whoever watches the program start: the standard error on the desktop, the
/// console in the browser (eframe's web logger). The first-frame line is read by the start-up
/// measurement and by the browser test.
pub fn report(line: &str) {
    #[cfg(not(target_arch = "wasm32"))]
    eprintln!("{line}");
    #[cfg(target_arch = "wasm32")]
    log::info!("{line}");
}

/// The user's home folder, or `.` where there is none.
pub fn home_dir() -> String {
    std::env::var("HOME").unwrap_or_else(|_| ".".into())
}

/// Why a file could not be saved.
#[derive(Debug)]
pub enum SaveError {
    /// Its folder could not be created.
    Folder(std::path::PathBuf, std::io::Error),
    /// The file could not be written.
    Write(std::io::Error),
}

/// Saves `bytes` at `path`, creating its folder when it is missing.
pub fn save_file(path: &str, bytes: &[u8]) -> Result<(), SaveError> {
    let p = std::path::Path::new(path);
    if let Some(dir) = p.parent()
        && !dir.as_os_str().is_empty()
    {
        std::fs::create_dir_all(dir).map_err(|e| SaveError::Folder(dir.to_path_buf(), e))?;
    }
    std::fs::write(p, bytes).map_err(SaveError::Write)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn save_file_creates_the_folder_and_says_what_failed() {
        let root = std::env::temp_dir().join(format!("cgw-platform-{}", std::process::id()));
        let path = root.join("a/b/trace.json");
        let path = path.to_str().unwrap();
        save_file(path, b"{}").unwrap();
        assert_eq!(std::fs::read(path).unwrap(), b"{}");
        // A folder where a file stands cannot be created.
        let blocked = root.join("a/b/trace.json/inner.txt");
        assert!(matches!(
            save_file(blocked.to_str().unwrap(), b"x"),
            Err(SaveError::Folder(..))
        ));
        std::fs::remove_dir_all(&root).unwrap();
    }
}
