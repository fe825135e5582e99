//! Views of a trace: the pseudocode with the current line, the variables, the explanation and
//! the trace tables with the current row highlighted (a click on a row jumps there).

use cg_core::Lang;
use cg_core::i18n::text;
use cg_core::trace::{Table, Trace};
use egui_extras::{Column, TableBuilder};

/// Colours shared by the trace views.
fn highlight(ui: &egui::Ui) -> egui::Color32 {
    if ui.visuals().dark_mode {
        egui::Color32::from_rgb(70, 62, 20)
    } else {
        egui::Color32::from_rgb(255, 240, 170)
    }
}

/// The pseudocode, with the line of `step` highlighted.
pub fn pseudocode_ui(ui: &mut egui::Ui, trace: &Trace, step: usize, lang: Lang) {
    // A step without a line of its own (a result) keeps the last line reached highlighted.
    let current = trace
        .steps
        .get(..=step.min(trace.steps.len().saturating_sub(1)))
        .and_then(|done| done.iter().rev().find_map(|s| s.line));
    count_current(ui, None, false);
    let hl = highlight(ui);
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.set_min_width(ui.available_width());
        for (i, key) in trace.pseudocode.iter().enumerate() {
            let line = text(key, lang);
            let is_current = current == Some(i);
            // A hanging indent: the number and the line's own indentation in one column, the
            // code beside it, so a wrapped line continues under its code, not at column 0.
            let code = line.trim_start();
            let indent = line.len() - code.len();
            let style = |t: egui::RichText| {
                let rich = t.monospace();
                if is_current { rich.strong() } else { rich }
            };
            let head = style(egui::RichText::new(format!(
                "{:>2}  {}",
                i + 1,
                " ".repeat(indent)
            )));
            let rich = crate::notation::job(ui, code, style);
            let frame = egui::Frame::new()
                .fill(if is_current {
                    hl
                } else {
                    egui::Color32::TRANSPARENT
                })
                .inner_margin(egui::Margin::symmetric(4, 1))
                .corner_radius(3.0);
            let shown = frame.show(ui, |ui| {
                ui.set_min_width(ui.available_width());
                ui.horizontal_top(|ui| {
                    ui.spacing_mut().item_spacing.x = 0.0;
                    ui.label(head);
                    ui.add(egui::Label::new(rich).wrap());
                });
            });
            // The current line comes into view whenever it changes (not only while playing).
            if is_current {
                count_current(
                    ui,
                    Some(true),
                    in_view(ui).contains_rect(shown.response.rect),
                );
                if changed(ui, ("pseudocode-line", &trace.algorithm), Some(i)) {
                    shown.response.scroll_to_me(Some(egui::Align::Center));
                }
            }
        }
    });
}

/// What the trace views of the last pass showed of the current step: how many current
/// pseudocode lines and table rows there were, and how many of them lay wholly inside their
/// view (not scrolled out, not clipped). For tests of "where am I".
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CurrentShown {
    /// The pass these counts belong to.
    pub pass: u64,
    /// Current pseudocode lines drawn, and how many of them were in view.
    pub lines: (usize, usize),
    /// Tables with a current row, and how many showed it in view.
    pub rows: (usize, usize),
}

fn current_shown_id() -> egui::Id {
    egui::Id::unique("trace-view-current-shown")
}

/// The counts of [`CurrentShown`] of the last pass that drew a trace view.
pub fn current_shown(ctx: &egui::Context) -> Option<CurrentShown> {
    ctx.data(|d| d.get_temp(current_shown_id()))
}

/// What of `ui` can be seen: its clip rect within the window.
fn in_view(ui: &egui::Ui) -> egui::Rect {
    ui.clip_rect().intersect(ui.ctx().content_rect())
}

/// Counts one current line (`Some(true)`) or row (`Some(false)`) of this pass, in view or not;
/// `None` only marks that a trace view was drawn in this pass (so a pass without a current
/// line does not leave the counts of an earlier one).
fn count_current(ui: &egui::Ui, line: Option<bool>, in_view: bool) {
    let pass = ui.ctx().cumulative_pass_nr();
    ui.ctx().data_mut(|d| {
        let c: &mut CurrentShown = d.get_temp_mut_or_default(current_shown_id());
        if c.pass != pass {
            *c = CurrentShown {
                pass,
                ..CurrentShown::default()
            };
        }
        let Some(line) = line else {
            return;
        };
        let slot = if line { &mut c.lines } else { &mut c.rows };
        slot.0 += 1;
        slot.1 += usize::from(in_view);
    });
}

/// Whether `value` differs from what it was the last time this was asked for `key` (true the
/// first time): a view scrolls to its current row or line once per change.
fn changed<T: Clone + PartialEq + Send + Sync + 'static>(
    ui: &egui::Ui,
    key: impl std::hash::Hash + std::fmt::Debug,
    value: T,
) -> bool {
    let id = egui::Id::unique(("trace-view-last", key));
    let last: Option<T> = ui.data(|d| d.get_temp(id));
    if last.as_ref() == Some(&value) {
        return false;
    }
    ui.data_mut(|d| d.insert_temp(id, value));
    true
}

/// The explanation of the current step, decimals with at most `decimals` places.
pub fn explanation_ui(ui: &mut egui::Ui, trace: &Trace, step: usize, lang: Lang, decimals: usize) {
    let Some(s) = trace.steps.get(step) else {
        return;
    };
    egui::Frame::group(ui.style())
        .fill(ui.visuals().faint_bg_color)
        .show(ui, |ui| {
            ui.set_min_width(ui.available_width());
            crate::notation::label(ui, &s.message.render_with(lang, decimals), |t| t.size(15.0));
        });
}

/// The variables of the current step as a grid `name = value`.
pub fn variables_ui(ui: &mut egui::Ui, trace: &Trace, step: usize, decimals: usize) {
    variables_in_ui(ui, trace, step, decimals, None);
}

/// [`variables_ui`] with the names that are message keys (`scanline.var.pixels`) in `lang`.
pub fn variables_in_ui(
    ui: &mut egui::Ui,
    trace: &Trace,
    step: usize,
    decimals: usize,
    lang: Option<Lang>,
) {
    let Some(s) = trace.steps.get(step) else {
        return;
    };
    let prev = step.checked_sub(1).and_then(|p| trace.steps.get(p));
    // Long values (lists of points) wrap inside the panel.
    let width = (ui.available_width() - 90.0).max(120.0);
    egui::Grid::new("vars")
        .num_columns(2)
        .spacing([12.0, 4.0])
        .max_col_width(width)
        .striped(true)
        .show(ui, |ui| {
            for v in &s.vars {
                let changed = prev.and_then(|p| p.get(&v.name)) != Some(&v.value);
                let name = lang.map_or_else(|| v.name.clone(), |l| text(&v.name, l));
                crate::notation::label(ui, &name, egui::RichText::monospace);
                let value = egui::RichText::new(v.value.format(decimals)).monospace();
                ui.add(
                    egui::Label::new(if changed {
                        value.strong().color(ui.visuals().warn_fg_color)
                    } else {
                        value
                    })
                    .wrap(),
                );
                ui.end_row();
            }
        });
}

/// A trace table; highlights `current_row`, returns the step of a clicked row. It fills the
/// width that is left only when `fill` is set (a table with others beside it keeps its own
/// width, so they stay in view).
pub fn table_ui(
    ui: &mut egui::Ui,
    table: &Table,
    current_row: Option<usize>,
    decimals: usize,
    lang: Lang,
    scroll_to_current: bool,
    fill: bool,
) -> Option<usize> {
    let mut clicked = None;
    let hl = highlight(ui);
    let row_height = ui.text_style_height(&egui::TextStyle::Monospace) + 6.0;
    count_current(ui, None, false);
    let current_row_drawn = std::cell::Cell::new(None);
    ui.push_id(&table.id, |ui| {
        let moved = changed(ui, ("table-row", &table.id, &table.title), current_row);
        // Right-aligned columns need a wider gap than egui's 8 px, or a list of edges and the
        // next column's numbers run together.
        ui.spacing_mut().item_spacing.x = 14.0;
        let mut builder = TableBuilder::new(ui)
            .striped(true)
            .resizable(false)
            .sense(egui::Sense::click())
            .cell_layout(egui::Layout::right_to_left(egui::Align::Center))
            .min_scrolled_height(60.0);
        for _ in &table.columns {
            builder = builder.column(Column::auto().at_least(36.0));
        }
        builder = builder.column(if fill {
            Column::remainder()
        } else {
            Column::exact(0.0)
        });
        // While playing, and once whenever the current row changes (End, →, a click, a new
        // input), the current row is scrolled into view.
        if let (true, Some(r)) = (scroll_to_current || moved, current_row) {
            builder = builder.scroll_to_row(r, Some(egui::Align::Center));
        }
        builder
            .header(row_height + 2.0, |mut header| {
                for c in &table.columns {
                    header.col(|ui| {
                        let head = crate::notation::label(
                            ui,
                            &text(&c.label, lang),
                            egui::RichText::strong,
                        );
                        // A column that needs words of explanation has them on hover.
                        if let Some(hint) = cg_core::i18n::entry(&format!("{}.hint", c.label)) {
                            head.on_hover_text(lang.pick(hint.en, hint.de));
                        }
                    });
                }
                header.col(|_| {});
            })
            .body(|body| {
                body.rows(row_height, table.rows.len(), |mut row| {
                    let i = row.index();
                    let is_current = current_row == Some(i);
                    for cell in &table.rows[i].cells {
                        row.col(|ui| {
                            if is_current {
                                ui.painter().rect_filled(
                                    ui.max_rect().expand2(egui::vec2(7.0, 2.0)),
                                    0.0,
                                    hl,
                                );
                            }
                            let t =
                                crate::notation::job(ui, &cell.format_in(decimals, lang), |t| {
                                    if is_current {
                                        t.monospace().strong()
                                    } else {
                                        t.monospace()
                                    }
                                });
                            // Not selectable: a click belongs to the row (jump to its step).
                            ui.add(egui::Label::new(t).selectable(false));
                        });
                    }
                    row.col(|ui| {
                        if is_current {
                            // The row is laid out only when it is near the view: counted as
                            // in view when its rect lies inside the body's clip rect.
                            let r = ui.max_rect();
                            let clip = in_view(ui);
                            let in_view =
                                r.top() >= clip.top() - 0.5 && r.bottom() <= clip.bottom() + 0.5;
                            current_row_drawn.set(Some(in_view));
                        }
                    });
                    if row.response().clicked() {
                        clicked = table.rows[i].step;
                    }
                });
            });
        if current_row.is_some_and(|r| r < table.rows.len()) {
            count_current(ui, Some(false), current_row_drawn.get() == Some(true));
        }
    });
    clicked
}
