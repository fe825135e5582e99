//! The polygon-clipping panel's lists below the canvas: the input and output lists of the
//! stage, the clip edges, exact numbers shown as fractions.

use super::{ClipPolygonPanel, Phase, phase_of};
use crate::canvas::text::show_point;
use cg_core::clip::{Point, ShEmit};
use cg_core::{Lang, Rational};

impl ClipPolygonPanel {
    /// The height of the lists strip below the canvas: the longest list of the run, so that
    /// stepping does not move the canvas.
    pub(super) fn lists_height(&self) -> f32 {
        let Some(r) = self.run() else {
            return 0.0;
        };
        let rows = r
            .stages
            .iter()
            .map(|s| s.input.len().max(s.output.len()))
            .chain([r.subject.len(), r.polygon.len(), r.edges.len() + 1])
            .max()
            .unwrap_or(0);
        50.0 + 20.0 * (rows.clamp(3, 9) as f32 + 1.0)
    }

    /// The input list (with wec against the current edge) and the output list so far.
    pub(super) fn lists_ui(&self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let Some(run) = self.run() else {
            return;
        };
        let phase = phase_of(run, step);
        let frame = run.frames.get(step).copied();
        let stage = frame
            .and_then(|fr| fr.stage)
            .and_then(|s| run.stages.get(s));
        let hl = if ui.visuals().dark_mode {
            egui::Color32::from_rgb(70, 62, 20)
        } else {
            egui::Color32::from_rgb(255, 240, 170)
        };
        let bad = ui.visuals().error_fg_color;
        let good = if ui.visuals().dark_mode {
            egui::Color32::from_rgb(90, 210, 130)
        } else {
            egui::Color32::from_rgb(20, 130, 60)
        };
        let mono = |s: String| egui::RichText::new(s).monospace();
        let cell = |ui: &mut egui::Ui, s: egui::RichText, on: bool| {
            let s = if on {
                s.strong().background_color(hl)
            } else {
                s
            };
            ui.label(s);
        };
        ui.separator();
        egui::ScrollArea::both()
            .id_salt("clip-poly-lists")
            .auto_shrink([false, false])
            .show(ui, |ui| {
                // The clip edges' table beside P needs about 560 points; narrower, it goes
                // below P (and the strip scrolls) instead of being cut at the right.
                let setup = matches!((phase, stage), (Phase::Setup, _) | (_, None));
                let wide = !setup || ui.available_width() >= 560.0;
                let layout = if wide {
                    egui::Layout::left_to_right(egui::Align::Min)
                } else {
                    egui::Layout::top_down(egui::Align::Min)
                };
                ui.with_layout(layout, |ui| match (phase, stage) {
                    (Phase::Setup, _) | (_, None) => {
                        ui.vertical(|ui| {
                            ui.label(
                                egui::RichText::new(lang.pick(
                                    "Polygon P = the first input list",
                                    "Polygon P = die erste Eingabeliste",
                                ))
                                .strong(),
                            );
                            egui::Grid::new("clip-poly-subject")
                                .striped(true)
                                .show(ui, |ui| {
                                    for (i, p) in run.subject.iter().enumerate() {
                                        ui.label(mono(format!("P{}", i + 1)));
                                        ui.label(mono(show_point(p)));
                                        ui.end_row();
                                    }
                                });
                        });
                        ui.separator();
                        // The clip edges in processing order, with their outward normals.
                        ui.vertical(|ui| {
                            ui.label(
                                egui::RichText::new(lang.pick(
                                    "Clip edges, in this order",
                                    "Clip-Kanten, in dieser Reihenfolge",
                                ))
                                .strong(),
                            );
                            egui::Grid::new("clip-poly-edges")
                                .striped(true)
                                .spacing([10.0, 2.0])
                                .min_col_width(0.0)
                                .show(ui, |ui| {
                                    for h in [
                                        "",
                                        lang.pick("from", "von"),
                                        lang.pick("to", "bis"),
                                        "n",
                                        "wec(P)",
                                    ] {
                                        ui.label(egui::RichText::new(h).weak());
                                    }
                                    ui.end_row();
                                    for e in &run.edges {
                                        ui.label(egui::RichText::new(&e.label).strong());
                                        ui.label(mono(show_point(&e.segment[0])));
                                        ui.label(mono(show_point(&e.segment[1])));
                                        ui.label(mono(show_point(&e.normal)));
                                        ui.label(mono(e.formula.clone()));
                                        ui.end_row();
                                    }
                                });
                        });
                    }
                    (Phase::Result, Some(last)) => {
                        list_grid(
                            ui,
                            "clip-poly-last",
                            lang.pick("last output list", "letzte Ausgabeliste"),
                            &last.output,
                        );
                        ui.separator();
                        list_grid(
                            ui,
                            "clip-poly-result",
                            &format!(
                                "{} (A = {})",
                                lang.pick("clipped polygon", "geclipptes Polygon"),
                                exact_approx(&run.area)
                            ),
                            &run.polygon,
                        );
                    }
                    (_, Some(st)) => {
                        let edge = &run.edges[st.edge];
                        let n = st.input.len();
                        let pair = match phase {
                            Phase::Pair(p) => Some(p),
                            _ => None,
                        };
                        let (s_idx, e_idx) =
                            pair.map_or((None, None), |p| (Some((p + n - 1) % n), Some(p)));
                        ui.vertical(|ui| {
                            ui.add(
                                egui::Label::new(
                                    egui::RichText::new(format!(
                                        "{} {}",
                                        lang.pick("Input list of", "Eingabeliste von"),
                                        edge.label,
                                    ))
                                    .strong(),
                                )
                                .extend(),
                            );
                            ui.add(
                                egui::Label::new(
                                    egui::RichText::new(format!("wec = {}", edge.formula))
                                        .monospace()
                                        .weak(),
                                )
                                .extend(),
                            );
                            egui::Grid::new("clip-poly-input")
                                .striped(true)
                                .spacing([10.0, 2.0])
                                .min_col_width(0.0)
                                .show(ui, |ui| {
                                    for h in ["i", lang.pick("vertex", "Eckpunkt"), "wec", ""] {
                                        ui.label(egui::RichText::new(h).weak());
                                    }
                                    ui.end_row();
                                    for (i, v) in st.input.iter().enumerate() {
                                        let on = s_idx == Some(i) || e_idx == Some(i);
                                        let w = st.pairs.get(i).map(|p| p.wec_e.clone());
                                        cell(ui, mono((i + 1).to_string()), on);
                                        cell(ui, mono(show_point(v)), on);
                                        let ws = w.clone().map(display_exact).unwrap_or_default();
                                        let inside = w.is_some_and(|w| w >= Rational::ZERO);
                                        ui.label(mono(ws).color(if inside { good } else { bad }));
                                        let role = match (s_idx == Some(i), e_idx == Some(i)) {
                                            (true, true) => "S = E",
                                            (true, false) => "S",
                                            (false, true) => "E",
                                            _ => "",
                                        };
                                        ui.label(egui::RichText::new(role).strong());
                                        ui.end_row();
                                    }
                                });
                        });
                        ui.separator();
                        // The output so far, each with the pair that wrote it.
                        let shown = frame.map_or(0, |fr| fr.emitted);
                        let mut rows = Vec::new();
                        for (pi, p) in st.pairs.iter().enumerate() {
                            for (k, q) in &p.emitted {
                                rows.push((pi, *k, q.clone()));
                            }
                        }
                        ui.vertical(|ui| {
                            ui.add(
                                egui::Label::new(
                                    egui::RichText::new(format!(
                                        "{} {} ({} / {})",
                                        lang.pick("Output list of", "Ausgabeliste von"),
                                        edge.label,
                                        shown.min(rows.len()),
                                        rows.len()
                                    ))
                                    .strong(),
                                )
                                .extend(),
                            );
                            if shown == 0 {
                                ui.label(
                                    egui::RichText::new(lang.pick("(empty so far)", "(noch leer)"))
                                        .weak(),
                                );
                            }
                            egui::Grid::new("clip-poly-output")
                                .striped(true)
                                .spacing([10.0, 2.0])
                                .min_col_width(0.0)
                                .show(ui, |ui| {
                                    if shown > 0 {
                                        for h in
                                            ["i", "", lang.pick("vertex", "Eckpunkt"), "(S, E)"]
                                        {
                                            ui.label(egui::RichText::new(h).weak());
                                        }
                                        ui.end_row();
                                    }
                                    for (i, (pi, k, q)) in rows.iter().enumerate().take(shown) {
                                        let on = pair == Some(*pi);
                                        // Which point, and the pair (S, E) by input index.
                                        cell(ui, mono((i + 1).to_string()), on);
                                        ui.label(
                                            mono(
                                                match k {
                                                    ShEmit::I => "I",
                                                    ShEmit::E => "E",
                                                }
                                                .to_string(),
                                            )
                                            .strong(),
                                        );
                                        cell(ui, mono(show_point(q)), on);
                                        let s = (pi + n - 1) % n + 1;
                                        ui.label(mono(format!("({s}, {})", pi + 1)).weak());
                                        ui.end_row();
                                    }
                                });
                        });
                    }
                });
            });
    }
}

pub(super) fn display_exact(r: Rational) -> String {
    cg_core::Value::exact(r).to_string()
}

/// An exact number, with its decimal where the fraction does not terminate.
pub(super) fn exact_approx(r: &Rational) -> String {
    let exact = display_exact(r.clone());
    if exact.contains('/') {
        format!("{exact} ≈ {}", cg_core::Value::Num(r.to_f64()).format(4))
    } else {
        exact
    }
}

pub(super) fn list_grid(ui: &mut egui::Ui, id: &str, title: &str, pts: &[Point]) {
    ui.vertical(|ui| {
        ui.add(egui::Label::new(egui::RichText::new(title).strong()).extend());
        egui::Grid::new(id)
            .striped(true)
            .spacing([10.0, 2.0])
            .min_col_width(0.0)
            .show(ui, |ui| {
                for (i, p) in pts.iter().enumerate() {
                    ui.label(egui::RichText::new((i + 1).to_string()).monospace());
                    ui.label(egui::RichText::new(show_point(p)).monospace());
                    ui.end_row();
                }
            });
    });
}
