//! The scanline panel's tables: the edge table, the active edge table of the scanline and the
//! events of the step, beside the canvas.

use super::{ScanlinePanel, sx_label};
use cg_core::scanline::{Removal, Rule, ScanlineFill, ScanlineRow};
use cg_core::{Lang, Message};
use egui_extras::{Column, TableBuilder};

impl ScanlinePanel {
    /// The ET, the dropped edges, the AET of the current scanline and (beside the canvas) the
    /// events of the scanline.
    pub(super) fn tables_ui(
        &self,
        ui: &mut egui::Ui,
        run: &ScanlineFill,
        step: usize,
        lang: Lang,
        with_events: bool,
    ) {
        let Some(row) = run.rows.get(step) else {
            return;
        };
        ui.vertical(|ui| {
            ui.label(
                egui::RichText::new(lang.pick("Edge table (ET)", "Kantentabelle (ET)")).strong(),
            )
            .on_hover_text(lang.pick(
                "sorted by (y_min, x, Δx/Δy); highlighted: in the AET at this scanline",
                "sortiert nach (y_min, x, Δx/Δy); hervorgehoben: in der AET dieser Scanline",
            ));
            et_table_ui(ui, run, row, lang);
            for d in &run.dropped {
                ui.label(
                    egui::RichText::new(format!(
                        "{} {}: ({}, {}) – ({}, {}), Δy = 0 → {}",
                        lang.pick("Edge", "Kante"),
                        d.id,
                        d.from[0],
                        d.from[1],
                        d.to[0],
                        d.to[1],
                        lang.pick("dropped", "verworfen")
                    ))
                    .small()
                    .weak(),
                );
            }
        });
        if with_events {
            ui.add_space(6.0);
        } else {
            ui.separator();
        }
        ui.vertical(|ui| {
            scanline_title(ui, lang.pick("AET at", "AET bei"), row.y).on_hover_text(lang.pick(
                "after taking in and removing, sorted by s_x; pairs (l, r) fill ⌈s_l⌉ … p_x(r)",
                "nach Aufnehmen und Entfernen, nach s_x sortiert; Paare (l, r) füllen ⌈s_l⌉ … p_x(r)",
            ));
            aet_table_ui(ui, run, row, self.decimals, lang, with_events);
        });
        if with_events {
            ui.add_space(6.0);
            scanline_title(
                ui,
                lang.pick("Step by step:", "Schritt für Schritt:"),
                row.y,
            );
            events_ui(ui, &run.events(step), lang);
        }
    }
}

/// How an ET row stands at the current scanline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum EdgeState {
    /// `y < y_min`: still in the ET.
    Waiting,
    /// Taken into the AET at this scanline.
    New,
    /// In the AET.
    Active,
    /// Removed at this scanline.
    Removed,
    /// Removed earlier.
    Done,
}

pub(super) fn edge_state(row: &ScanlineRow, id: usize, y_min: i64) -> EdgeState {
    let in_aet = row.aet.iter().any(|a| a.id == id);
    if row.taken_in.contains(&id) && in_aet {
        EdgeState::New
    } else if in_aet {
        EdgeState::Active
    } else if row.removed.contains(&id) {
        EdgeState::Removed
    } else if row.y < y_min {
        EdgeState::Waiting
    } else {
        EdgeState::Done
    }
}

pub(super) fn highlight(ui: &egui::Ui) -> egui::Color32 {
    if ui.visuals().dark_mode {
        egui::Color32::from_rgb(70, 62, 20)
    } else {
        egui::Color32::from_rgb(255, 240, 170)
    }
}

/// One row of a [`simple_table`].
pub(super) struct TableRow {
    /// The cells, one per column.
    cells: Vec<String>,
    /// The row's background, if highlighted.
    fill: Option<egui::Color32>,
    /// Greyed out.
    muted: bool,
    /// What hovering the row explains.
    hover: Option<String>,
    /// Shown in the error colour (an entry the teaching mode keeps too long).
    warn: bool,
}

/// A small table of text cells in the course's column order, the header first.
pub(super) fn simple_table(ui: &mut egui::Ui, id: &str, header: &[&str], rows: &[TableRow]) {
    let row_height = ui.text_style_height(&egui::TextStyle::Monospace) + 4.0;
    ui.push_id(id, |ui| {
        ui.spacing_mut().item_spacing.x = 6.0;
        let mut builder = TableBuilder::new(ui)
            .striped(false)
            .resizable(false)
            .vscroll(false)
            .sense(egui::Sense::hover())
            .cell_layout(egui::Layout::right_to_left(egui::Align::Center));
        for _ in header {
            builder = builder.column(Column::auto().at_least(18.0));
        }
        builder
            .header(row_height + 2.0, |mut h| {
                for c in header {
                    h.col(|ui| {
                        let job = crate::notation::job(ui, c, egui::RichText::strong);
                        let head = ui.add(egui::Label::new(job).extend());
                        let name = (*c).to_string();
                        head.widget_info(|| {
                            egui::WidgetInfo::labeled(egui::Role::Label, true, &name)
                        });
                    });
                }
            })
            .body(|mut body| {
                for r in rows {
                    body.row(row_height, |mut row| {
                        for cell in &r.cells {
                            row.col(|ui| {
                                if let Some(f) = r.fill {
                                    ui.painter().rect_filled(
                                        ui.max_rect().expand2(egui::vec2(3.0, 1.0)),
                                        0.0,
                                        f,
                                    );
                                }
                                let t = egui::RichText::new(cell).monospace();
                                let t = if r.warn {
                                    t.strong().color(ui.visuals().error_fg_color)
                                } else if r.muted {
                                    t.weak()
                                } else if r.fill.is_some() {
                                    t.strong()
                                } else {
                                    t
                                };
                                ui.add(egui::Label::new(t).selectable(false).extend());
                            });
                        }
                        if let Some(h) = &r.hover {
                            row.response().on_hover_text(h);
                        }
                    });
                }
            });
    });
}

/// A colour swatch and its meaning, for a table's legend.
pub(super) fn swatch(ui: &mut egui::Ui, colour: egui::Color32, meaning: &str) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(11.0, 11.0), egui::Sense::hover());
    ui.painter().rect_filled(rect, 2.0, colour);
    ui.painter().rect_stroke(
        rect,
        2.0,
        egui::Stroke::new(1.0, ui.visuals().weak_text_color()),
        egui::StrokeKind::Inside,
    );
    ui.label(egui::RichText::new(meaning).small());
}

pub(super) fn new_colour(ui: &egui::Ui) -> egui::Color32 {
    if ui.visuals().dark_mode {
        egui::Color32::from_rgb(30, 70, 45)
    } else {
        egui::Color32::from_rgb(200, 240, 205)
    }
}

pub(super) fn et_table_ui(ui: &mut egui::Ui, run: &ScanlineFill, row: &ScanlineRow, lang: Lang) {
    let hl = highlight(ui);
    let new = new_colour(ui);
    let y = row.y;
    let rows: Vec<TableRow> = run
        .edge_table
        .iter()
        .map(|e| {
            let state = edge_state(row, e.id, e.y_min);
            let (en, de, relation) = match state {
                EdgeState::Waiting => (
                    "still in the ET:",
                    "noch in der ET:",
                    format!("y_min = {} > y = {y}", e.y_min),
                ),
                EdgeState::New => (
                    "taken into the AET now:",
                    "jetzt in die AET übernommen:",
                    format!("y_min = y = {y}"),
                ),
                EdgeState::Active => (
                    "in the AET:",
                    "in der AET:",
                    format!("y_min ≤ y = {y} < y_max = {}", e.y_max),
                ),
                EdgeState::Removed => (
                    "removed now:",
                    "jetzt entfernt:",
                    format!("y_max = y = {y}"),
                ),
                EdgeState::Done => ("done:", "fertig:", format!("y_max = {} < y = {y}", e.y_max)),
            };
            let hover = format!("{} {relation}", lang.pick(en, de));
            TableRow {
                cells: vec![
                    e.id.to_string(),
                    e.x.to_string(),
                    e.k.to_string(),
                    e.y_min.to_string(),
                    e.y_max.to_string(),
                    e.dx.to_string(),
                    e.rx.to_string(),
                    e.dy.to_string(),
                ],
                fill: match state {
                    EdgeState::New => Some(new),
                    EdgeState::Active => Some(hl),
                    _ => None,
                },
                muted: matches!(state, EdgeState::Removed | EdgeState::Done),
                hover: Some(hover),
                warn: false,
            }
        })
        .collect();
    simple_table(
        ui,
        "scanline-et",
        &["ID", "x", "k", "y_min", "y_max", "dx", "rx", "Δy"],
        &rows,
    );
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 4.0;
        swatch(ui, new, lang.pick("taken in", "aufgenommen"));
        ui.add_space(4.0);
        swatch(ui, hl, lang.pick("in the AET", "in der AET"));
        ui.add_space(4.0);
        ui.label(
            egui::RichText::new(lang.pick("grey: done", "grau: fertig"))
                .small()
                .weak(),
        );
    });
}

/// The AET of `row`; `with_pairs` adds a column naming each entry's pair and end (the tint
/// shows the pairs anyway, the hover text explains).
pub(super) fn aet_table_ui(
    ui: &mut egui::Ui,
    run: &ScanlineFill,
    row: &ScanlineRow,
    decimals: usize,
    lang: Lang,
    with_pairs: bool,
) {
    if row.aet.is_empty() {
        ui.label(egui::RichText::new(lang.pick("(empty)", "(leer)")).weak());
    }
    let tints = if ui.visuals().dark_mode {
        [
            egui::Color32::from_rgb(70, 62, 20),
            egui::Color32::from_rgb(40, 55, 80),
        ]
    } else {
        [
            egui::Color32::from_rgb(255, 240, 170),
            egui::Color32::from_rgb(215, 230, 250),
        ]
    };
    let after = run.input.removal == Removal::AfterDrawing;
    let mut rows: Vec<TableRow> = row
        .aet
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let paired = a.px.is_some();
            let (end, hover) = if !paired {
                (
                    "—".to_string(),
                    lang.pick(
                        "an odd number of intersections: no partner",
                        "ungerade Anzahl von Schnittpunkten: kein Partner",
                    )
                    .to_string(),
                )
            } else if i % 2 == 0 {
                (
                    format!("{} l", i / 2 + 1),
                    format!(
                        "{} {}: p_x = ⌈s_x⌉",
                        lang.pick("left end of pair", "linkes Ende von Paar"),
                        i / 2 + 1
                    ),
                )
            } else {
                let rule = match run.input.rule {
                    Rule::HalfOpen => "⌈s_x⌉ − 1",
                    Rule::Closed => "⌊s_x⌋",
                };
                (
                    format!("{} r", i / 2 + 1),
                    format!(
                        "{} {}: p_x = {rule}",
                        lang.pick("right end of pair", "rechtes Ende von Paar"),
                        i / 2 + 1
                    ),
                )
            };
            let late = after && row.removed.contains(&a.id);
            let hover = if late {
                format!(
                    "{hover}; {}",
                    lang.pick(
                        "y_max = y: should have been removed before drawing",
                        "y_max = y: hätte vor dem Zeichnen entfernt werden müssen"
                    )
                )
            } else {
                hover
            };
            let hover = format!("s_x = {}; {hover}", sx_label(a, decimals));
            TableRow {
                cells: vec![
                    a.id.to_string(),
                    a.x.to_string(),
                    a.k.to_string(),
                    // A space keeps the exact s_x clear of k, both right-aligned. Beside the
                    // canvas there is room for the decimal too; below it, it is in the hover.
                    if with_pairs {
                        format!(" {}", sx_label(a, decimals))
                    } else {
                        format!(" {}", a.sx_text())
                    },
                    a.px.map_or_else(|| "—".to_string(), |p| p.to_string()),
                    if late { format!("{end} !") } else { end },
                ],
                fill: paired.then_some(tints[(i / 2) % 2]),
                muted: false,
                hover: Some(hover),
                warn: late,
            }
        })
        .collect();
    if !with_pairs {
        for r in &mut rows {
            r.cells.truncate(5);
        }
    }
    let mut header = vec!["ID", "x", "k", "s_x = x + k/Δy", "p_x"];
    if with_pairs {
        header.push(lang.pick("pair", "Paar"));
    }
    if !rows.is_empty() {
        simple_table(ui, "scanline-aet", &header, &rows);
    }
    if !after && !row.removed.is_empty() {
        let ids: Vec<String> = row.removed.iter().map(ToString::to_string).collect();
        ui.label(
            egui::RichText::new(format!(
                "{} {} (y_max = {})",
                lang.pick("removed before drawing:", "vor dem Zeichnen entfernt:"),
                ids.join(", "),
                row.y
            ))
            .weak(),
        )
        .on_hover_text(lang.pick(
            "their top vertex is the bottom end of the next edge: it counts once",
            "ihr oberer Endpunkt ist das untere Ende der nächsten Kante: er zählt einmal",
        ));
    }
    let spans: Vec<String> = row
        .spans
        .iter()
        .map(|[a, b]| {
            if a == b {
                format!("[{a}]")
            } else {
                format!("[{a}, {b}]")
            }
        })
        .collect();
    ui.label(format!(
        "{} {}  ({} {})",
        lang.pick("spans:", "Spans:"),
        if spans.is_empty() {
            "—".to_string()
        } else {
            spans.join(" ")
        },
        row.pixel_count(),
        lang.pick("pixels", "Pixel")
    ));
}

pub(super) fn events_ui(ui: &mut egui::Ui, events: &[(usize, Message)], lang: Lang) {
    egui::Grid::new("scanline-events")
        .num_columns(2)
        .spacing([6.0, 3.0])
        .striped(true)
        .show(ui, |ui| {
            for (line, m) in events {
                ui.label(
                    egui::RichText::new(format!("{:>2}", line + 1))
                        .monospace()
                        .weak(),
                );
                ui.add(egui::Label::new(m.render(lang)).wrap());
                ui.end_row();
            }
        });
}

/// `title y = Y` in bold, over a scanline's table or its events.
fn scanline_title(ui: &mut egui::Ui, title: &str, y: i64) -> egui::Response {
    ui.label(egui::RichText::new(format!("{title} y = {y}")).strong())
}
