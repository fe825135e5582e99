//! The files a desktop install ships: the freedesktop entry `assets/cg-workbench.desktop` and
//! the icon PNGs in `assets/icon/` (the window uses the 256 px one).

use std::collections::HashMap;
use std::path::PathBuf;

fn asset(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("assets")
        .join(path)
}

/// The desktop entry's groups: name, then its keys and values in file order. Panics on a line
/// that is neither blank, a comment, a `[group]` nor a `key=value` inside a group.
fn parse_desktop_entry(text: &str) -> Vec<(String, Vec<(String, String)>)> {
    let mut groups: Vec<(String, Vec<(String, String)>)> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let n = n + 1;
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            assert!(!name.is_empty(), "line {n}: empty group name");
            groups.push((name.to_string(), Vec::new()));
            continue;
        }
        let (key, value) = line
            .split_once('=')
            .unwrap_or_else(|| panic!("line {n} is not key=value: {line:?}"));
        let base = key.split_once('[').map_or(key, |(b, _)| b);
        assert!(
            !base.is_empty() && base.chars().all(|c| c.is_ascii_alphanumeric() || c == '-'),
            "line {n}: bad key {key:?}"
        );
        if let Some(locale) = key.strip_prefix(base) {
            assert!(
                locale.is_empty() || (locale.starts_with('[') && locale.ends_with(']')),
                "line {n}: bad locale in {key:?}"
            );
        }
        assert_eq!(value.trim(), value, "line {n}: padded value");
        let group = groups
            .last_mut()
            .unwrap_or_else(|| panic!("line {n}: key before the first group"));
        group.1.push((key.to_string(), value.to_string()));
    }
    groups
}

#[test]
fn desktop_entry_parses_and_has_the_required_keys() {
    let text = std::fs::read_to_string(asset("cg-workbench.desktop")).expect("the entry");
    let groups = parse_desktop_entry(&text);
    assert_eq!(groups.len(), 1, "one group");
    assert_eq!(groups[0].0, "Desktop Entry");
    let mut keys: HashMap<&str, &str> = HashMap::new();
    for (k, v) in &groups[0].1 {
        assert!(keys.insert(k, v).is_none(), "{k} given twice");
    }
    for (key, value) in [
        ("Type", "Application"),
        ("Name", "cg-workbench"),
        ("Exec", "cg-workbench"),
        ("Icon", "cg-workbench"),
        ("Terminal", "false"),
    ] {
        assert_eq!(keys.get(key), Some(&value), "{key}");
    }
    for key in ["GenericName", "Comment", "Comment[de]", "Keywords"] {
        assert!(
            keys.get(key).is_some_and(|v| v.len() > 3),
            "{key} missing or empty"
        );
    }
    assert_ne!(
        keys["Comment"], keys["Comment[de]"],
        "the German comment is German"
    );
    assert!(
        keys["Comment[de]"].contains("Computergrafik"),
        "{}",
        keys["Comment[de]"]
    );
    for list in ["Categories", "Keywords", "Keywords[de]"] {
        assert!(keys[list].ends_with(';'), "{list} ends with ';'");
    }
    let categories: Vec<&str> = keys["Categories"]
        .trim_end_matches(';')
        .split(';')
        .collect();
    assert!(categories.contains(&"Education"), "{categories:?}");
}

/// The width and height a PNG's header (its IHDR chunk) gives.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert!(bytes.len() > 24, "too short for a PNG");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "first chunk");
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    (be(&bytes[16..20]), be(&bytes[20..24]))
}

#[test]
fn icon_pngs_have_the_sizes_their_names_say() {
    for size in [16, 32, 48, 64, 128, 256, 512] {
        let name = format!("icon/cg-workbench-{size}.png");
        let bytes = std::fs::read(asset(&name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(png_size(&bytes), (size, size), "{name}");
        // RGBA, so the rounded corners are transparent.
        assert_eq!(bytes[25], 6, "{name}: colour type RGBA");
    }
    let svg = std::fs::read_to_string(asset("icon/cg-workbench.svg")).expect("the SVG");
    assert!(svg.contains(r#"viewBox="0 0 256 256""#), "square viewBox");
}

#[test]
fn window_icon_decodes_with_transparent_corners() {
    // What `app::run` gives the window.
    let icon =
        eframe::icon_data::from_png_bytes(include_bytes!("../../assets/icon/cg-workbench-256.png"))
            .expect("the icon decodes");
    assert_eq!((icon.width, icon.height), (256, 256));
    assert_eq!(icon.rgba.len(), 256 * 256 * 4);
    let alpha = |x: usize, y: usize| icon.rgba[(y * 256 + x) * 4 + 3];
    assert_eq!(alpha(0, 0), 0, "corner transparent");
    assert_eq!(alpha(255, 255), 0, "corner transparent");
    assert_eq!(alpha(128, 128), 255, "centre opaque");
}
