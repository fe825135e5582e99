//! The course's notation on screen: `x_min^W`, `Q_{i+1}`, `α_in`, `k_a` as the texts of the
//! core write them (plain text for the command line and the exports) are shown with real
//! sub- and superscripts, in the egui views ([`job`]) and on the canvases (`Painter::text`).
//!
//! The rules, so that ordinary text is left alone:
//! - `_` or `^` right after a character that is not a space starts a script;
//! - the script is `{…}` (the braces are dropped) or the letters and digits that follow, at most
//!   five (`x_min`, `I_local`; a longer word stays as it is written);
//! - a word with a second `_` (`stack_at_level`) is an identifier and stays as it is written;
//! - `^` may take a sign before digits (`M^-1`);
//! - a `_` or `^` that starts nothing (`a ^ b`, `_x`, `x_`) stays a character.

/// Where a piece of text sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shift {
    /// On the line.
    Base,
    /// Lowered, smaller.
    Sub,
    /// Raised, smaller.
    Sup,
}

/// The size of a script relative to the text around it.
pub const SCRIPT_SCALE: f32 = 0.72;

/// `text` split into pieces on the line, lowered and raised; adjacent pieces of one shift are
/// joined. Text without scripts is one base piece.
pub fn pieces(text: &str) -> Vec<(String, Shift)> {
    let chars: Vec<char> = text.chars().collect();
    let mut out: Vec<(String, Shift)> = Vec::new();
    let mut push = |s: &str, shift: Shift| {
        if s.is_empty() {
            return;
        }
        match out.last_mut() {
            Some((last, sh)) if *sh == shift => last.push_str(s),
            _ => out.push((s.to_string(), shift)),
        }
    };
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let prev = i.checked_sub(1).map(|j| chars[j]);
        if (c == '_' || c == '^') && prev.is_some_and(|p| !p.is_whitespace() && p != '_') {
            let shift = if c == '_' { Shift::Sub } else { Shift::Sup };
            if let Some((script, next)) = script_at(&chars, i + 1, c == '^') {
                push(&script, shift);
                i = next;
                continue;
            }
            if c == '_' && is_identifier_tail(&chars, i) {
                // `stack_at_level`: the rest of the word as it is written.
                let mut j = i;
                while j < chars.len() && (chars[j].is_alphanumeric() || chars[j] == '_') {
                    j += 1;
                }
                push(&chars[i..j].iter().collect::<String>(), Shift::Base);
                i = j;
                continue;
            }
        }
        let mut buf = [0u8; 4];
        push(c.encode_utf8(&mut buf), Shift::Base);
        i += 1;
    }
    out
}

/// Whether the `_` at `at` is followed by a word that has another `_` (an identifier).
fn is_identifier_tail(chars: &[char], at: usize) -> bool {
    let mut j = at + 1;
    while j < chars.len() && chars[j].is_alphanumeric() {
        j += 1;
    }
    j > at + 1 && chars.get(j) == Some(&'_')
}

/// The script that starts at `from` (after its `_` or `^`) and the index after it, if one
/// does.
fn script_at(chars: &[char], from: usize, signed: bool) -> Option<(String, usize)> {
    if chars.get(from) == Some(&'{') {
        let close = chars[from + 1..].iter().position(|&c| c == '}')? + from + 1;
        let inner: String = chars[from + 1..close].iter().collect();
        return (!inner.is_empty() && !inner.contains('{')).then_some((inner, close + 1));
    }
    let mut j = from;
    if signed
        && matches!(chars.get(j), Some('-' | '−'))
        && chars.get(j + 1).is_some_and(char::is_ascii_digit)
    {
        j += 1;
    }
    while j < chars.len()
        && (chars[j].is_alphanumeric()
            || (chars[j] == '.'
                && j > from
                && chars[j - 1].is_ascii_digit()
                && chars.get(j + 1).is_some_and(char::is_ascii_digit)))
    {
        j += 1;
    }
    let word = j - from;
    if word == 0 || word > 5 || chars.get(j) == Some(&'_') {
        return None;
    }
    Some((chars[from..j].iter().collect(), j))
}

/// Lesson Markdown with the course's scripts made math that [`render_math`] shows: a code
/// span with scripts (`` `x_min^W` ``) becomes inline math (`$x_min^W$`), a code block (fenced
/// or indented) with scripts becomes display math, its lines kept (each starts with a no-break
/// space, its indentation in no-break spaces, so Markdown leaves them as they are). Text
/// outside code stays: there `_` is Markdown's own emphasis. Code with a `$` stays code.
pub fn markdown_scripts(md: &str) -> String {
    let lines: Vec<&str> = md.split_inclusive('\n').collect();
    let mut out = String::with_capacity(md.len() + 64);
    let mut i = 0;
    let mut after_blank = true;
    let mut in_list = false;
    while i < lines.len() {
        let line = lines[i];
        // A fenced block: up to its closing fence.
        if line.trim_start().starts_with("```") {
            let end = (i + 1..lines.len())
                .find(|&j| lines[j].trim_start().starts_with("```"))
                .unwrap_or(lines.len());
            let body: Vec<&str> = lines[i + 1..end]
                .iter()
                .map(|l| l.trim_end_matches('\n'))
                .collect();
            let close = (end + 1).min(lines.len());
            block(&mut out, &body, &lines[i..close]);
            i = close;
            after_blank = false;
            continue;
        }
        // An indented block: lines of four spaces after a blank line (or the start), not
        // inside a list item (there it is the item's code and stays as it is).
        if after_blank && !in_list && line.starts_with("    ") && !line.trim().is_empty() {
            let mut end = i;
            while end < lines.len()
                && (lines[end].starts_with("    ") || lines[end].trim().is_empty())
            {
                end += 1;
            }
            // Trailing blank lines belong after the block.
            while end > i && lines[end - 1].trim().is_empty() {
                end -= 1;
            }
            let body: Vec<&str> = lines[i..end]
                .iter()
                .map(|l| {
                    l.trim_end_matches('\n')
                        .strip_prefix("    ")
                        .unwrap_or(l.trim())
                })
                .collect();
            block(&mut out, &body, &lines[i..end]);
            i = end;
            after_blank = false;
            continue;
        }
        after_blank = line.trim().is_empty();
        if !after_blank {
            let t = line.trim_start();
            let marker = t.starts_with("- ")
                || t.starts_with("* ")
                || t.split_once(". ")
                    .is_some_and(|(n, _)| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()));
            in_list = marker || (in_list && line.starts_with("  "));
        }
        // Odd parts lie between backticks: a span with scripts becomes math, its two
        // backticks dollars.
        let parts: Vec<&str> = line.split('`').collect();
        let math = |k: usize| {
            let p = parts.get(k).copied().unwrap_or("");
            k % 2 == 1 && has_scripts(p) && !p.contains('$') && p.trim() == p
        };
        for (k, part) in parts.iter().enumerate() {
            if k > 0 {
                // The mark before `part`: it opens span k or closes span k − 1.
                out.push(if math(k) || math(k - 1) { '$' } else { '`' });
            }
            out.push_str(part);
        }
        i += 1;
    }
    out
}

/// A code block's `body` as display math when it has scripts, else its `original` lines.
fn block(out: &mut String, body: &[&str], original: &[&str]) {
    if block_has_scripts(body) {
        display_math(out, body);
    } else {
        out.extend(original.iter().copied());
    }
}

fn block_has_scripts(body: &[&str]) -> bool {
    body.iter().any(|l| has_scripts(l)) && !body.iter().any(|l| l.contains('$') || l.contains('`'))
}

/// A block's lines as display math, each line after a no-break space, leading spaces as
/// no-break spaces, blank lines as one no-break space.
fn display_math(out: &mut String, body: &[&str]) {
    out.push_str("$$\n");
    for l in body {
        let rest = l.trim_start_matches(' ');
        let indent = l.len() - rest.len();
        out.push('\u{a0}');
        out.extend(std::iter::repeat_n('\u{a0}', indent));
        out.push_str(rest.trim_end());
        out.push('\n');
    }
    out.push_str("$$\n\n");
}

/// Shows the math that [`markdown_scripts`] made: inline as code with its scripts, display as
/// a code block of such lines with a button that copies the block as it is written.
pub fn render_math(ui: &mut egui::Ui, tex: &str, inline: bool) {
    if inline {
        label(ui, tex, egui::RichText::code);
        return;
    }
    let lines: Vec<String> = tex
        .trim_matches('\n')
        .lines()
        .map(|l| l.strip_prefix('\u{a0}').unwrap_or(l).replace('\u{a0}', " "))
        .collect();
    ui.end_row();
    egui::Frame::group(ui.style())
        .fill(ui.visuals().code_bg_color)
        .show(ui, |ui| {
            ui.set_width(ui.available_width());
            ui.horizontal_top(|ui| {
                ui.vertical(|ui| {
                    ui.spacing_mut().item_spacing.y = 1.0;
                    // A formula's lines keep their layout: they never wrap.
                    ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
                    for l in &lines {
                        let shown = if l.trim().is_empty() { " " } else { l.as_str() };
                        label(ui, shown, egui::RichText::monospace);
                    }
                });
                ui.with_layout(egui::Layout::right_to_left(egui::Align::TOP), |ui| {
                    let copy = ui
                        .small_button("📋")
                        .on_hover_text("Copy")
                        .accessible_name("Copy");
                    if copy.clicked() {
                        ui.ctx().copy_text(lines.join("\n"));
                    }
                });
            });
        });
}

/// Whether `text` has any script (a view can keep the plain path for plain text).
pub fn has_scripts(text: &str) -> bool {
    (text.contains('_') || text.contains('^'))
        && pieces(text).iter().any(|(_, s)| *s != Shift::Base)
}

/// The text as it reads without the script marks (`x_min^W` → `xminW`); for tests and for
/// measuring.
pub fn plain(text: &str) -> String {
    pieces(text).into_iter().map(|(s, _)| s).collect()
}

/// `text` as an egui layout job: each piece styled by `style` (monospace, strong, a colour),
/// the scripts smaller and lowered or raised.
pub fn job(
    ui: &egui::Ui,
    text: &str,
    style: impl Fn(egui::RichText) -> egui::RichText,
) -> egui::text::LayoutJob {
    let valign = ui.text_valign();
    let mut job = egui::text::LayoutJob::default();
    let size = egui::WidgetText::from(style(egui::RichText::new(" ")))
        .into_layout_job(ui.style(), egui::FontSelection::Default, valign)
        .sections
        .first()
        .map_or(14.0, |s| s.format.font_id.size);
    for (s, shift) in pieces(text) {
        let rich = style(egui::RichText::new(s));
        let (rich, align) = match shift {
            Shift::Base => (rich, valign),
            Shift::Sub => (rich.size(size * SCRIPT_SCALE), egui::Align::BOTTOM),
            Shift::Sup => (rich.size(size * SCRIPT_SCALE), egui::Align::TOP),
        };
        rich.append_to(&mut job, ui.style(), egui::FontSelection::Default, align);
    }
    job
}

/// The first matrix written as nested brackets in `text`, `[[1, 0, 2], [0, 1, 3]]`: the text
/// before it, its rows of cells and the text after it. Rows of unequal length are no matrix.
pub fn split_matrix(text: &str) -> Option<(&str, Vec<Vec<String>>, &str)> {
    let start = text.find("[[")?;
    let end = text[start..].find("]]")? + start;
    let inner = &text[start + 2..end];
    let rows: Vec<Vec<String>> = inner
        .split("], [")
        .map(|row| row.split(", ").map(|c| c.trim().to_string()).collect())
        .collect();
    let width = rows.first().map_or(0, Vec::len);
    let ok = rows.len() >= 2
        && width >= 2
        && rows
            .iter()
            .all(|r| r.len() == width && r.iter().all(|c| !c.is_empty() && !c.contains('[')));
    ok.then(|| (&text[..start], rows, &text[end + 2..]))
}

/// A matrix with brackets, its cells right-aligned in columns.
pub fn matrix(
    ui: &mut egui::Ui,
    rows: &[Vec<String>],
    style: impl Fn(egui::RichText) -> egui::RichText,
) {
    let galleys: Vec<Vec<std::sync::Arc<egui::Galley>>> = rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|c| {
                    egui::WidgetText::from(style(egui::RichText::new(c))).into_galley(
                        ui,
                        Some(egui::TextWrapMode::Extend),
                        f32::INFINITY,
                        egui::FontSelection::Default,
                    )
                })
                .collect()
        })
        .collect();
    let cols = rows.first().map_or(0, Vec::len);
    let widths: Vec<f32> = (0..cols)
        .map(|j| galleys.iter().map(|r| r[j].size().x).fold(0.0, f32::max))
        .collect();
    let row_h = galleys
        .iter()
        .flatten()
        .map(|g| g.size().y)
        .fold(0.0, f32::max);
    let (gap, pad) = (12.0, 6.0);
    let w = widths.iter().sum::<f32>() + gap * (cols.saturating_sub(1)) as f32 + 2.0 * pad;
    let h = row_h * rows.len() as f32 + 4.0;
    let (rect, response) = ui.allocate_exact_size(egui::vec2(w, h), egui::Sense::hover());
    let color = ui.visuals().text_color();
    let painter = ui.painter_at(rect.expand(2.0));
    let stroke = egui::Stroke::new(1.2, color);
    let arm = 4.0;
    for (x, dir) in [(rect.left() + 1.0, 1.0), (rect.right() - 1.0, -1.0)] {
        painter.line(
            vec![
                egui::pos2(x + dir * arm, rect.top()),
                egui::pos2(x, rect.top()),
                egui::pos2(x, rect.bottom()),
                egui::pos2(x + dir * arm, rect.bottom()),
            ],
            stroke,
        );
    }
    for (i, r) in galleys.into_iter().enumerate() {
        let mut x = rect.left() + pad;
        for (j, g) in r.into_iter().enumerate() {
            let right = x + widths[j];
            let top = rect.top() + 2.0 + row_h * i as f32;
            painter.galley(egui::pos2(right - g.size().x, top), g, color);
            x = right + gap;
        }
    }
    let name = rows
        .iter()
        .map(|r| r.join(", "))
        .collect::<Vec<_>>()
        .join("; ");
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &name));
}

/// `text` as a widget text in the course's notation, for checkboxes, radios and hover texts.
pub fn widget_text(ui: &egui::Ui, text: &str) -> egui::WidgetText {
    if has_scripts(text) {
        job(ui, text, |t| t).into()
    } else {
        text.into()
    }
}

/// A label of `text` in the course's notation (a matrix in it as a matrix); its accessible
/// name is the text as written.
pub fn label(
    ui: &mut egui::Ui,
    text: &str,
    style: impl Fn(egui::RichText) -> egui::RichText,
) -> egui::Response {
    label_dyn(ui, text, &style)
}

fn label_dyn(
    ui: &mut egui::Ui,
    text: &str,
    style: &dyn Fn(egui::RichText) -> egui::RichText,
) -> egui::Response {
    if let Some((before, rows, after)) = split_matrix(text) {
        let layout = egui::Layout::left_to_right(egui::Align::Center).with_main_wrap(true);
        return ui
            .with_layout(layout, |ui| {
                let before = before.trim_end();
                if !before.is_empty() {
                    label_dyn(ui, before, style);
                }
                matrix(ui, &rows, style);
                if !after.trim().is_empty() {
                    label_dyn(ui, after.trim_start(), style);
                }
            })
            .response;
    }
    if has_scripts(text) {
        let job = job(ui, text, style);
        let response = ui.label(job);
        let name = text.to_string();
        response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &name));
        response
    } else {
        ui.label(style(egui::RichText::new(text)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Shift::{Base, Sub, Sup};

    fn p(text: &str) -> Vec<(String, Shift)> {
        pieces(text)
    }
    fn v(items: &[(&str, Shift)]) -> Vec<(String, Shift)> {
        items
            .iter()
            .map(|(s, sh)| ((*s).to_string(), *sh))
            .collect()
    }

    #[test]
    fn the_course_symbols() {
        assert_eq!(p("x_min^W"), v(&[("x", Base), ("min", Sub), ("W", Sup)]));
        assert_eq!(p("Q_{i+1}"), v(&[("Q", Base), ("i+1", Sub)]));
        assert_eq!(
            p("Q_i Q_{i+1}"),
            v(&[("Q", Base), ("i", Sub), (" Q", Base), ("i+1", Sub)])
        );
        assert_eq!(
            p("α_in ← 0"),
            v(&[("α", Base), ("in", Sub), (" ← 0", Base)])
        );
        assert_eq!(p("r̂_v"), v(&[("r̂", Base), ("v", Sub)]));
        assert_eq!(
            p("q_k/p_k"),
            v(&[("q", Base), ("k", Sub), ("/p", Base), ("k", Sub)])
        );
        assert_eq!(p("M^-1"), v(&[("M", Base), ("-1", Sup)]));
        assert_eq!(p("2^23"), v(&[("2", Base), ("23", Sup)]));
        assert_eq!(p("x)^2.4 "), v(&[("x)", Base), ("2.4", Sup), (" ", Base)]));
        assert_eq!(
            p("x^2. Then"),
            v(&[("x", Base), ("2", Sup), (". Then", Base)])
        );
        assert_eq!(
            p("p_clip = T_P · p_MC"),
            v(&[
                ("p", Base),
                ("clip", Sub),
                (" = T", Base),
                ("P", Sub),
                (" · p", Base),
                ("MC", Sub)
            ])
        );
    }

    #[test]
    fn ordinary_text_is_left_alone() {
        for s in [
            "a ^ b",
            "_x",
            "x_",
            "x^",
            "stack_at_level",
            "light_source",
            "x_{",
            "x_{}",
            "snake_case_name here",
            "(x, y) → (u, v)",
            "",
        ] {
            assert_eq!(plain(s), s, "{s}");
            assert!(!has_scripts(s), "{s}");
        }
        assert_eq!(p("stack_at_level"), v(&[("stack_at_level", Base)]));
    }

    #[test]
    fn matrices_are_found() {
        let (before, rows, after) =
            split_matrix("M = [[100, 0, 1/2], [0, −100, 300], [0, 0, 1]]: scale").unwrap();
        assert_eq!(before, "M = ");
        assert_eq!(
            rows,
            vec![
                vec!["100", "0", "1/2"],
                vec!["0", "−100", "300"],
                vec!["0", "0", "1"]
            ]
        );
        assert_eq!(after, ": scale");
        assert_eq!(split_matrix("[[1, 2], [3]]"), None);
        assert_eq!(split_matrix("[[1, 2]]"), None);
        assert_eq!(split_matrix("a [b] c"), None);
        assert_eq!(split_matrix("[[1, 2], [3, 4]"), None);
    }

    #[test]
    fn lesson_code_with_scripts_becomes_math() {
        assert_eq!(
            markdown_scripts("_emph_ and `x_min`, `code` and `a_b c`\n"),
            "_emph_ and $x_min$, `code` and $a_b c$\n"
        );
        assert_eq!(
            markdown_scripts("`$M_x` and ` x_a`\n"),
            "`$M_x` and ` x_a`\n"
        );
        assert_eq!(
            markdown_scripts("Text:\n\n    q_x = s_x\n      + 1\n\n    y\nAfter\n"),
            "Text:\n\n$$\n\u{a0}q_x = s_x\n\u{a0}\u{a0}\u{a0}+ 1\n\u{a0}\n\u{a0}y\n$$\n\nAfter\n"
        );
        assert_eq!(markdown_scripts("```\nM=$M_x\n```\n"), "```\nM=$M_x\n```\n");
        assert_eq!(
            markdown_scripts("```\nplain\n```\nx\n"),
            "```\nplain\n```\nx\n"
        );
        assert_eq!(
            markdown_scripts("```text\nk_a\n```\n"),
            "$$\n\u{a0}k_a\n$$\n\n"
        );
        // A list item's continuation is no code block, nor is an item's own code block.
        assert_eq!(
            markdown_scripts("- item\n    x_min\n"),
            "- item\n    x_min\n"
        );
        assert_eq!(
            markdown_scripts("- item\n  more:\n\n      T_P = x_a\n\n  end\n"),
            "- item\n  more:\n\n      T_P = x_a\n\n  end\n"
        );
    }

    #[test]
    fn plain_drops_only_the_marks() {
        assert_eq!(plain("x_min^W − x_min^V"), "xminW − xminV");
        assert_eq!(plain("Q_{i+1}"), "Qi+1");
    }
}
