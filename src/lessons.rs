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
        ("clipping-homogeneous", Lang::En) => include_str!("../lessons/clipping-homogeneous/en.md"),
        ("clipping-homogeneous", Lang::De) => include_str!("../lessons/clipping-homogeneous/de.md"),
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
        ("optics", Lang::En) => include_str!("../lessons/optics/en.md"),
        ("optics", Lang::De) => include_str!("../lessons/optics/de.md"),
        ("vectors", Lang::En) => include_str!("../lessons/vectors/en.md"),
        ("vectors", Lang::De) => include_str!("../lessons/vectors/de.md"),
        ("viewing", Lang::En) => include_str!("../lessons/viewing/en.md"),
        ("viewing", Lang::De) => include_str!("../lessons/viewing/de.md"),
        ("shading", Lang::En) => include_str!("../lessons/shading/en.md"),
        ("shading", Lang::De) => include_str!("../lessons/shading/de.md"),
        ("raytracing", Lang::En) => include_str!("../lessons/raytracing/en.md"),
        ("raytracing", Lang::De) => include_str!("../lessons/raytracing/de.md"),
        ("textures", Lang::En) => include_str!("../lessons/textures/en.md"),
        ("textures", Lang::De) => include_str!("../lessons/textures/de.md"),
        ("storage", Lang::En) => include_str!("../lessons/storage/en.md"),
        ("storage", Lang::De) => include_str!("../lessons/storage/de.md"),
        ("blending", Lang::En) => include_str!("../lessons/blending/en.md"),
        ("blending", Lang::De) => include_str!("../lessons/blending/de.md"),
        ("practice", Lang::En) => include_str!("../lessons/practice/en.md"),
        ("practice", Lang::De) => include_str!("../lessons/practice/de.md"),
        _ => return None,
    };
    Some(text)
}

/// The Markdown of lesson `name` in `lang` as the pane shows it: its code spans and formula
/// blocks with the course's scripts as math that `notation::render_math` draws with real sub-
/// and superscripts (`x_min^W`). Worked out once per lesson and kept.
pub fn shown(name: &str, lang: Lang) -> Option<&'static str> {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    type Shown = Mutex<HashMap<(String, Lang), &'static str>>;
    static SHOWN: OnceLock<Shown> = OnceLock::new();
    let md = lesson(name, lang)?;
    let mut map = SHOWN
        .get_or_init(|| Mutex::new(HashMap::new()))
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let text = map
        .entry((name.to_string(), lang))
        // One string per lesson and language, for the whole run: a bounded leak.
        .or_insert_with(|| Box::leak(crate::notation::markdown_scripts(md).into_boxed_str()));
    Some(*text)
}

/// Shows lesson Markdown as the pane does (the course's scripts drawn by
/// `notation::render_math`); the app and the lesson tests share it.
pub fn view(ui: &mut egui::Ui, cache: &mut egui_commonmark::CommonMarkCache, md: &str) {
    egui_commonmark::CommonMarkViewer::new()
        .render_math_fn(Some(&crate::notation::render_math))
        .show(ui, cache, md);
}

/// The lesson pane's style: thin scroll bars that stay visible (a table wider than the pane
/// shows at once that it scrolls sideways), and the weak text of the boxes (conventions,
/// pitfalls, what the exam expects) dark enough to read: at least 4.5:1 against the pane in
/// both themes, where egui's default weak text (60 % of the text colour) falls below it.
pub fn style_pane(ui: &mut egui::Ui) {
    ui.spacing_mut().scroll = egui::style::ScrollStyle::thin();
    let dark = ui.visuals().dark_mode;
    ui.visuals_mut().weak_text_color = Some(if dark {
        egui::Color32::from_gray(178)
    } else {
        egui::Color32::from_gray(92)
    });
}

/// Every lesson name the app knows.
pub const LESSONS: [&str; 19] = [
    "vectors",
    "optics",
    "bresenham",
    "window-viewport",
    "clipping-lines",
    "clipping-polygons",
    "clipping-homogeneous",
    "phong",
    "scanline",
    "colour",
    "pipeline",
    "transformations",
    "viewing",
    "shading",
    "raytracing",
    "textures",
    "storage",
    "blending",
    "practice",
];

#[cfg(test)]
mod tests {
    use super::*;

    /// WCAG contrast of the (premultiplied, maybe translucent) colour `a` drawn over `b`.
    fn contrast(a: egui::Color32, b: egui::Color32) -> f32 {
        let alpha = 1.0 - f32::from(a.a()) / 255.0;
        let over = |x: u8, y: u8| (f32::from(x) + alpha * f32::from(y)).round().min(255.0) as u8;
        let a = [over(a.r(), b.r()), over(a.g(), b.g()), over(a.b(), b.b())];
        crate::canvas::contrast_ratio(a, [b.r(), b.g(), b.b()])
    }

    #[test]
    fn the_boxes_of_a_lesson_are_readable_in_both_themes() {
        for theme in [egui::Theme::Light, egui::Theme::Dark] {
            let ctx = egui::Context::default();
            ctx.set_theme(theme);
            let mut checked = false;
            let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
                let before = ui.visuals().weak_text_color();
                let fill = ui.visuals().panel_fill;
                style_pane(ui);
                let weak = ui.visuals().weak_text_color();
                let ratio = contrast(weak, fill);
                assert!(ratio >= 4.5, "{theme:?}: {ratio}");
                // egui's own weak text was the reason for this.
                assert!(contrast(before, fill) < ratio);
                checked = true;
            });
            out.textures_delta.clear();
            assert!(checked);
        }
    }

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
