//! The colour panel's conversion written out as on paper: one line per step of the trace.

use crate::panels::Env;
use cg_core::Trace;
use cg_core::colour;

/// One row of the hand computation as a line on paper: `q = formula = numbers = value` for a
/// computed quantity (at `decimals` places), `q = value  (reason)` for a decision or a fact.
pub(super) fn paper_line(trace: &Trace, row: &cg_core::trace::Row, decimals: usize) -> String {
    if let Some(eq) = row
        .step
        .and_then(|s| trace.steps.get(s))
        .and_then(|s| colour::equation(s, decimals))
    {
        return eq;
    }
    let cell = |i: usize| {
        row.cells
            .get(i)
            .map(|c| c.format(decimals))
            .unwrap_or_default()
    };
    let (q, formula, subst, value) = (cell(1), cell(2), cell(3), cell(4));
    if subst.is_empty() {
        if formula.is_empty() {
            format!("{q} = {value}")
        } else {
            format!("{q} = {value}    ({formula})")
        }
    } else {
        let mut parts = vec![q];
        for p in [formula, subst, value] {
            if !p.is_empty() && parts.last() != Some(&p) {
                parts.push(p);
            }
        }
        parts.join(" = ")
    }
}

/// The hand computation as on paper: a heading per conversion, one equation per line, the
/// current step highlighted; a click on a line jumps to its step.
pub(super) fn paper_ui(
    ui: &mut egui::Ui,
    trace: &Trace,
    current_row: Option<usize>,
    env: Env,
    follow: bool,
) -> Option<usize> {
    let mut jump = None;
    let hl = if ui.visuals().dark_mode {
        egui::Color32::from_rgb(70, 62, 20)
    } else {
        egui::Color32::from_rgb(255, 240, 170)
    };
    egui::ScrollArea::vertical()
        .id_salt("colour-paper")
        .auto_shrink([false, false])
        .show(ui, |ui| {
            let mut leg: Option<String> = None;
            for (i, row) in trace.table.rows.iter().enumerate() {
                let name = row.cells.first().map(|c| c.format(4)).unwrap_or_default();
                if leg.as_deref() != Some(name.as_str()) {
                    let heading = if name.contains('→') {
                        name.clone()
                    } else {
                        format!("{}: {name}", env.lang.pick("Input", "Eingabe"))
                    };
                    ui.add_space(2.0);
                    ui.label(egui::RichText::new(heading).strong());
                    leg = Some(name);
                }
                let current = current_row == Some(i);
                let line = egui::RichText::new(paper_line(trace, row, env.decimals)).monospace();
                let resp = egui::Frame::new()
                    .fill(if current {
                        hl
                    } else {
                        egui::Color32::TRANSPARENT
                    })
                    .inner_margin(egui::Margin::symmetric(10, 1))
                    .corner_radius(3.0)
                    .show(ui, |ui| {
                        ui.set_min_width(ui.available_width());
                        ui.add(
                            egui::Label::new(if current { line.strong() } else { line })
                                .selectable(false)
                                .sense(egui::Sense::click()),
                        )
                    })
                    .inner;
                if resp.clicked() {
                    jump = row.step;
                }
                if current && follow {
                    resp.scroll_to_me(Some(egui::Align::Center));
                }
            }
            // The result step has no line of its own: show the end.
            if follow && current_row.is_none() {
                ui.scroll_to_cursor(Some(egui::Align::BOTTOM));
            }
        });
    jump
}
