//! The lessons in their pane: each lesson in both languages is laid out by the app's Markdown
//! viewer at the pane's default width; no table cell or other text may reach past the pane's
//! right edge (a table that does scrolls sideways, which a student does not see at a glance)
//! and no code line may wrap (the viewer wraps code blocks, which breaks a formula's layout).
//! Snapshots of two lessons as they open.

use cg_core::Lang;
use cg_workbench::lessons::{LESSONS, lesson};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};

/// The lesson pane's default width (the app's `default_size` of the lesson panel).
const PANE: f32 = 380.0;

fn pane(md: &'static str, height: f32, wgpu: bool) -> Harness<'static> {
    // As the app shows it: code with the course's scripts as math.
    let md: &'static str = Box::leak(cg_workbench::notation::markdown_scripts(md).into_boxed_str());
    let mut cache = egui_commonmark::CommonMarkCache::default();
    let mut fonts = false;
    let mut builder = Harness::builder().with_size([PANE, height]);
    if wgpu {
        builder = builder.wgpu();
    }
    let mut h = builder.build_ui(move |ui| {
        if !fonts {
            cg_workbench::fonts::install(ui.ctx());
            ui.ctx().set_theme(egui::Theme::Light);
            fonts = true;
        }
        egui::Frame::NONE.inner_margin(8.0).show(ui, |ui| {
            cg_workbench::lessons::style_pane(ui);
            egui::ScrollArea::vertical().show(ui, |ui| {
                cg_workbench::lessons::view(ui, &mut cache, md);
            });
        });
    });
    h.run_steps(2);
    h
}

/// What reaches past the pane's right edge when `md` is laid out in it.
fn overflows(md: &'static str) -> (usize, Vec<String>) {
    // Tall enough that the whole lesson is laid out and reported.
    let h = pane(md, 12_000.0, false);
    let mut nodes = 0;
    let mut out = Vec::new();
    for node in h.query_all_by(|_| true) {
        nodes += 1;
        let Some(r) = node.accesskit_node().bounding_box() else {
            continue;
        };
        if r.width() > 0.0 && r.x1 > f64::from(PANE) + 0.5 {
            let text = node
                .value()
                .or_else(|| node.accesskit_node().label())
                .unwrap_or_default();
            out.push(format!(
                "{:.0} px wide, ends at {:.0}: {}",
                r.width(),
                r.x1,
                text.chars().take(60).collect::<String>()
            ));
        }
    }
    (nodes, out)
}

/// The code blocks (multi-line text nodes) of `md`: line count, height, text.
fn code_blocks(md: &'static str) -> Vec<(usize, f64, String)> {
    let h = pane(md, 12_000.0, false);
    h.query_all_by_role(egui::accesskit::Role::MultilineTextInput)
        .filter_map(|n| {
            let r = n.accesskit_node().bounding_box()?;
            let text = n.value().unwrap_or_default();
            Some((text.lines().count().max(1), r.height(), text))
        })
        .collect()
}

/// The code lines of `md` that the pane wraps. A block taller than its lines is a suspect
/// (a line of symbols from a fallback font is a little taller too); its lines are then laid
/// out one by one, and a line that takes two rows on its own wraps.
fn wrapped_code(md: &'static str) -> Vec<String> {
    let one = code_blocks("```\nx\n```\n");
    let two = code_blocks("```\nx\ny\n```\n");
    let (h1, h2) = (one[0].1, two[0].1);
    let row = h2 - h1;
    assert!(row > 5.0, "a code row is {row} px high");
    let mut wrapping = Vec::new();
    for (lines, height, text) in code_blocks(md) {
        if height <= h1 + (lines as f64 - 1.0) * row + row * 0.5 {
            continue;
        }
        for l in text.lines() {
            let alone: &'static str = Box::leak(format!("```\n{l}\n```\n").into_boxed_str());
            if code_blocks(alone)
                .first()
                .is_some_and(|b| b.1 > h1 + row * 0.5)
            {
                wrapping.push(format!("{l:?} ({} characters)", l.chars().count()));
            }
        }
    }
    wrapping
}

#[test]
fn every_lesson_fits_its_pane() {
    let mut all = Vec::new();
    for name in LESSONS {
        for lang in [Lang::En, Lang::De] {
            let md = lesson(name, lang).expect("the lesson exists");
            let (nodes, found) = overflows(md);
            assert!(
                nodes > 50,
                "{name}/{}: the lesson was laid out",
                lang.code()
            );
            let code = lang.code();
            all.extend(found.into_iter().map(|f| format!("{name}/{code}: {f}")));
            all.extend(
                wrapped_code(md)
                    .into_iter()
                    .map(|f| format!("{name}/{code}: code wraps: {f}")),
            );
        }
    }
    assert!(all.is_empty(), "{}", all.join("\n"));
}

/// The check sees what it is for: a table of twelve columns overflows, a long code line wraps
/// (egui's code blocks wrap instead of scrolling), the same words as a paragraph wrap as they
/// should, a short code line does not wrap.
#[test]
fn a_wide_table_or_code_line_is_caught() {
    let table = "| a | b | c | d | e | f | g | h | i | j | k | l |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n| 1/3, 2/3 | 0.25 | in → out | (1, 2) | (3, 4) | (5, 6) | (7, 8) | 1/6 | 5/6 | x_min | y_max | done |\n";
    let code =
        "    pclip ← TP · TV · M · pMC, then pNDC ← pclip / wclip, then pRC ← viewport(pNDC)\n";
    // A block with the course's scripts is drawn as math, which does not wrap: its long line
    // reaches past the pane instead, and is caught there.
    let math = "    p_clip ← T_P · T_V · M · p_MC, then p_NDC ← p_clip / w_clip, then p_RC ← viewport(p_NDC)\n";
    assert!(
        !overflows(math).1.is_empty(),
        "a long formula line is caught"
    );
    assert!(
        overflows("    q_x = s_x · p_x\n").1.is_empty(),
        "a short one is not"
    );
    let prose = "A paragraph of the same words wraps: p_clip ← T_P · T_V · M · p_MC, then p_NDC ← p_clip / w_clip, then p_RC ← viewport(p_NDC).\n";
    assert!(
        !overflows(table).1.is_empty(),
        "a 12-column table overflows"
    );
    assert!(overflows(code).1.is_empty(), "a code block wraps instead");
    assert_eq!(wrapped_code(code).len(), 1, "and its long line is found");
    assert!(wrapped_code("```\nd ← 2·Dy − Dx\n```\n").is_empty());
    assert!(overflows(prose).1.is_empty(), "a paragraph wraps");
}

#[test]
fn the_polygon_clipping_lesson_as_it_opens() {
    let md = lesson("clipping-polygons", Lang::En).expect("the lesson exists");
    pane(md, 900.0, true).snapshot("lesson_clipping-polygons_en");
}

#[test]
fn the_pipeline_lesson_as_it_opens_in_german() {
    let md = lesson("pipeline", Lang::De).expect("the lesson exists");
    pane(md, 900.0, true).snapshot("lesson_pipeline_de");
}
