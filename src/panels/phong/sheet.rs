//! The Phong panel's hand computation: the lines of the trace as on an exam sheet.

use super::PhongPanel;
use cg_core::{Format, Lang};

impl PhongPanel {
    /// The hand computation: one line per step, the current one highlighted, later ones
    /// dimmed; a click on a line shows that step. Copy buttons for Markdown and LaTeX.
    pub(super) fn sheet_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let decimals = self.decimals();
        let Some(run) = self.shell.memo.ok_arc() else {
            return;
        };
        let trace = &run.trace;
        let now = ui.input(|i| i.time);
        ui.horizontal(|ui| {
            ui.label(
                egui::RichText::new(
                    lang.pick("Computation, line by line", "Rechenweg, Zeile für Zeile"),
                )
                .strong()
                .size(15.0),
            );
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                for (format, name) in [(Format::Tex, "LaTeX"), (Format::Md, "Markdown")] {
                    let label = format!("📋 {name}");
                    let hover = match format {
                        Format::Tex => lang.pick(
                            "Copy the computation as a LaTeX table (booktabs)",
                            "Die Rechnung als LaTeX-Tabelle (booktabs) kopieren",
                        ),
                        _ => lang.pick(
                            "Copy the computation as Markdown: the table and every step",
                            "Die Rechnung als Markdown kopieren: Tabelle und alle Schritte",
                        ),
                    };
                    if ui.button(label).on_hover_text(hover).clicked() {
                        let out = cg_core::export::render(trace, format, lang, decimals);
                        ui.ctx().copy_text(out);
                        self.copied = Some((format, now));
                    }
                }
                if let Some((format, at)) = self.copied {
                    if now - at < 2.5 {
                        let what = if format == Format::Tex {
                            "LaTeX"
                        } else {
                            "Markdown"
                        };
                        ui.label(
                            egui::RichText::new(format!(
                                "✔ {} {what}",
                                lang.pick("copied as", "kopiert als")
                            ))
                            .color(ui.visuals().selection.bg_fill),
                        );
                        ui.ctx()
                            .request_repaint_after(std::time::Duration::from_millis(300));
                    } else {
                        self.copied = None;
                    }
                }
            });
        });
        // Keep the current line in sight for a few frames after it changed (the first frames
        // of a new layout still move the sheet).
        if self.scrolled_to.is_none_or(|(s, _)| s != step) {
            self.scrolled_to = Some((step, 4));
        }
        let scroll_now = self.scrolled_to.is_some_and(|(_, n)| n > 0);
        if let Some((_, n)) = &mut self.scrolled_to {
            *n = n.saturating_sub(1);
            if *n > 0 {
                ui.ctx().request_repaint();
            }
        }
        let hl = if ui.visuals().dark_mode {
            egui::Color32::from_rgb(70, 62, 20)
        } else {
            egui::Color32::from_rgb(255, 240, 170)
        };
        let mut jump = None;
        egui::ScrollArea::vertical()
            .id_salt("phong-sheet-lines")
            .auto_shrink([false, false])
            .animated(false)
            .show(ui, |ui| {
                for (i, s) in trace.steps.iter().enumerate() {
                    let line = s.message.render_with(lang, decimals);
                    let (strong, weak) = (
                        ui.visuals().strong_text_color(),
                        ui.visuals().weak_text_color(),
                    );
                    let written = format!("{:>2}  {line}", i + 1);
                    let rich = crate::notation::job(ui, &written, |t| match i.cmp(&step) {
                        std::cmp::Ordering::Equal => t.strong().color(strong),
                        std::cmp::Ordering::Greater => t.color(weak),
                        std::cmp::Ordering::Less => t,
                    });
                    let frame = egui::Frame::new()
                        .fill(if i == step {
                            hl
                        } else {
                            egui::Color32::TRANSPARENT
                        })
                        .inner_margin(egui::Margin::symmetric(4, 1))
                        .corner_radius(3.0);
                    let r = frame
                        .show(ui, |ui| {
                            ui.set_min_width(ui.available_width());
                            ui.add(egui::Label::new(rich).wrap().sense(egui::Sense::click()))
                        })
                        .inner;
                    // Its name is the line as written (`r̂_v`, `^2`), not the shown glyphs.
                    r.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &written));
                    if r.clicked() {
                        jump = Some(i);
                    }
                    if i == step && scroll_now {
                        r.scroll_to_me(Some(egui::Align::Center));
                    }
                }
            });
        if jump.is_some() {
            self.shell.pending_step = jump;
        }
    }
}
