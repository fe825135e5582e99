//! The lesson texts, compiled in (the web build has no file system).

use cg_core::Lang;

/// The Markdown of lesson `name` in `lang`, if it exists.
pub fn lesson(name: &str, lang: Lang) -> Option<&'static str> {
    let text = match (name, lang) {
        ("bresenham", Lang::En) => include_str!("../lessons/bresenham/en.md"),
        ("bresenham", Lang::De) => include_str!("../lessons/bresenham/de.md"),
        ("window-viewport", Lang::En) => include_str!("../lessons/window-viewport/en.md"),
        ("window-viewport", Lang::De) => include_str!("../lessons/window-viewport/de.md"),
        ("clipping-lines", Lang::En) => include_str!("../lessons/clipping-lines/en.md"),
        ("clipping-lines", Lang::De) => include_str!("../lessons/clipping-lines/de.md"),
        ("clipping-polygons", Lang::En) => include_str!("../lessons/clipping-polygons/en.md"),
        ("clipping-polygons", Lang::De) => include_str!("../lessons/clipping-polygons/de.md"),
        ("phong", Lang::En) => include_str!("../lessons/phong/en.md"),
        ("phong", Lang::De) => include_str!("../lessons/phong/de.md"),
        ("scanline", Lang::En) => include_str!("../lessons/scanline/en.md"),
        ("scanline", Lang::De) => include_str!("../lessons/scanline/de.md"),
        ("colour", Lang::En) => include_str!("../lessons/colour/en.md"),
        ("colour", Lang::De) => include_str!("../lessons/colour/de.md"),
        ("pipeline", Lang::En) => include_str!("../lessons/pipeline/en.md"),
        ("pipeline", Lang::De) => include_str!("../lessons/pipeline/de.md"),
        ("transformations", Lang::En) => include_str!("../lessons/transformations/en.md"),
        ("transformations", Lang::De) => include_str!("../lessons/transformations/de.md"),
        ("viewing", Lang::En) => include_str!("../lessons/viewing/en.md"),
        ("viewing", Lang::De) => include_str!("../lessons/viewing/de.md"),
        ("shading", Lang::En) => include_str!("../lessons/shading/en.md"),
        ("shading", Lang::De) => include_str!("../lessons/shading/de.md"),
        ("practice", Lang::En) => include_str!("../lessons/practice/en.md"),
        ("practice", Lang::De) => include_str!("../lessons/practice/de.md"),
        _ => return None,
    };
    Some(text)
}

/// Every lesson name the app knows.
pub const LESSONS: [&str; 12] = [
    "bresenham",
    "window-viewport",
    "clipping-lines",
    "clipping-polygons",
    "phong",
    "scanline",
    "colour",
    "pipeline",
    "transformations",
    "viewing",
    "shading",
    "practice",
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_lesson_exists_in_both_languages() {
        for name in LESSONS {
            for lang in [Lang::En, Lang::De] {
                let text = lesson(name, lang).unwrap_or_default();
                assert!(text.starts_with("# "), "{name}/{}: no title", lang.code());
                assert!(text.len() > 1500, "{name}/{} is too short", lang.code());
            }
        }
    }
}
