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

/// The time since [`mark_start`] (zero when it was never called); in the browser the time since
/// the page began to load (`performance.now()`), which includes fetching and compiling the
/// module.
pub fn since_start() -> std::time::Duration {
    #[cfg(target_arch = "wasm32")]
    if let Some(ms) = web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
    {
        return std::time::Duration::from_secs_f64(ms.max(0.0) / 1e3);
    }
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
    /// The browser refused the download (its message).
    Browser(String),
}

/// The last part of `path`: the name a browser download gets.
pub fn file_name(path: &str) -> &str {
    let name = path.rsplit(['/', '\\']).next().unwrap_or(path);
    if name.is_empty() {
        "cg-workbench"
    } else {
        name
    }
}

/// Offers `bytes` as a download named after the last part of `path` (the browser has no file
/// system to write into; it asks or saves into the user's download folder).
#[cfg(target_arch = "wasm32")]
pub fn save_file(path: &str, bytes: &[u8]) -> Result<(), SaveError> {
    use wasm_bindgen::JsCast as _;
    let fail = |e: wasm_bindgen::JsValue| SaveError::Browser(format!("{e:?}"));
    let window = web_sys::window().ok_or_else(|| SaveError::Browser("no window".into()))?;
    let document = window
        .document()
        .ok_or_else(|| SaveError::Browser("no document".into()))?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("application/octet-stream");
    let blob =
        web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).map_err(fail)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
    let anchor = document
        .create_element("a")
        .map_err(fail)?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|e| fail(e.into()))?;
    anchor.set_href(&url);
    anchor.set_download(file_name(path));
    anchor.click();
    web_sys::Url::revoke_object_url(&url).map_err(fail)?;
    Ok(())
}

/// Saves `bytes` at `path`, creating its folder when it is missing.
#[cfg(not(target_arch = "wasm32"))]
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
    fn a_download_is_named_after_the_paths_last_part() {
        assert_eq!(
            file_name("/home/a/cg-workbench/bresenham.md"),
            "bresenham.md"
        );
        assert_eq!(file_name("C:\\Users\\a\\trace.csv"), "trace.csv");
        assert_eq!(file_name("trace.json"), "trace.json");
        assert_eq!(file_name("/home/a/"), "cg-workbench");
    }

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
