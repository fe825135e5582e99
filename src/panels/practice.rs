//! "Practise" in every stepped panel: a seeded task loaded into the panel, the exam's tables
//! with the cells to compute left empty and editable, and Check, Hint and Solution.
//!
//! The tasks, the cell roles and the check are the core trainer's ([`cg_core::trainer`]); the
//! task's trace is computed by running its `trace` command line, exactly as `cg-workbench exam`
//! and `check` do, so the panel, the sheet and the check agree.

use cg_core::trainer::{self, CellRole, CellVerdict, Difficulty, Topic};
use cg_core::{Lang, Trace};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// What a student has done in one topic.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct Progress {
    /// Tasks started.
    pub tried: u32,
    /// Tasks checked all right without a hint or the solution.
    pub solved_clean: u32,
    /// The seed of the last task.
    pub last_seed: Option<u64>,
}

/// The practice state of one panel (saved: the task, the student's cells, the progress).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct Practice {
    /// Practising (otherwise exploring).
    pub on: bool,
    /// The seed typed for the next task.
    pub seed: u64,
    /// The level of the next task.
    pub difficulty: Difficulty,
    /// The task's `trace` command line, when a task is set.
    pub argv: Vec<String>,
    /// The task's seed and level.
    pub task_seed: u64,
    /// The level the task was drawn at.
    pub task_difficulty: Difficulty,
    /// The student's cells, one grid per table.
    pub answers: Vec<Vec<Vec<String>>>,
    /// Hints taken.
    pub hints: u32,
    /// The solution was shown.
    pub solution_shown: bool,
    /// The progress of this topic.
    pub progress: Progress,
    /// The verdicts of the last check.
    #[serde(skip)]
    checked: Option<Vec<Vec<Vec<CellVerdict>>>>,
    /// The first wrong cell of the last check and its explanation.
    #[serde(skip)]
    first_wrong: Option<((usize, usize, usize), String)>,
    /// The task's trace (recomputed from `argv` after a restart).
    #[serde(skip)]
    trace: Option<Arc<Trace>>,
    /// Why the task could not be set.
    #[serde(skip)]
    error: Option<String>,
    /// Focus this cell next frame.
    #[serde(skip)]
    focus: Option<(usize, usize, usize)>,
    /// The rows of the main table checked right from the top: the player may show the steps
    /// up to them.
    pub solved_rows: usize,
    /// The panel's rules the task was set with (English, German).
    pub rules: Vec<[String; 2]>,
    /// The trace cut to the solved rows, for the player and the pseudocode.
    #[serde(skip)]
    partial: Option<(usize, Arc<Trace>)>,
}

/// A setting of the panel that a new task is computed and checked with (the course's own
/// procedure where it differs from the default): the `trace` arguments it adds and what it
/// means, in both languages.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rule {
    /// The arguments appended to the task's `trace` command.
    pub args: Vec<String>,
    /// What the rule means, in English.
    pub en: &'static str,
    /// What the rule means, in German.
    pub de: &'static str,
}

/// What the practice bar asks of its panel this frame.
pub enum Request {
    /// Nothing.
    None,
    /// Load this task's input (the trace's `input`) into the panel.
    Load(serde_json::Value),
}

fn replay(argv: &[String], lang: Lang) -> Result<Trace, String> {
    crate::cli::trace::replay(argv).map_err(|e| e.line(lang))
}

impl Practice {
    /// The task's trace, computed once.
    pub fn trace(&mut self, lang: Lang) -> Option<Arc<Trace>> {
        if self.trace.is_none() && !self.argv.is_empty() {
            match replay(&self.argv, lang) {
                Ok(t) => self.trace = Some(Arc::new(t)),
                Err(e) => {
                    self.error = Some(e);
                    self.argv.clear();
                }
            }
        }
        self.trace.clone()
    }

    /// Gives the student's cells the shape of the task's tables (a saved state may hold any
    /// shape: missing cells become empty, extra ones are dropped).
    fn conform(&mut self, topic: Topic, lang: Lang) {
        let Some(trace) = self.trace(lang) else {
            return;
        };
        // The colour trace is "colour"; the topic keeps the command line's spelling.
        let name = match topic {
            Topic::Color => "colour",
            t => t.name(),
        };
        if trace.algorithm != name {
            self.refuse(lang.pick(
                "the saved task belongs to another panel",
                "die gespeicherte Aufgabe gehört zu einem anderen Panel",
            ));
            return;
        }
        let tables = trainer::task_tables(topic, &trace);
        self.answers.resize_with(tables.len(), Vec::new);
        for (grid, table) in self.answers.iter_mut().zip(&tables) {
            grid.resize_with(table.rows.len(), Vec::new);
            for (row, cells) in grid.iter_mut().zip(&table.rows) {
                row.resize_with(cells.cells.len(), String::new);
            }
        }
    }

    /// The topic of the task set, if one is.
    pub fn task_topic(&self) -> Option<Topic> {
        self.argv.get(1).and_then(|name| Topic::from_name(name))
    }

    /// Drops a task its panel cannot take (an input of another shape).
    pub fn refuse_unshowable(&mut self, lang: Lang) {
        self.refuse(lang.pick(
            "this panel cannot show the task",
            "dieses Panel kann die Aufgabe nicht zeigen",
        ));
    }

    /// Drops the task with a reason shown in the bar.
    pub fn refuse(&mut self, why: &str) {
        self.error = Some(why.to_string());
        self.argv.clear();
        self.trace = None;
    }

    /// The trace as far as the student has solved it: the steps before the first row not yet
    /// checked right, the main table's rows above it, no other tables. The whole trace once
    /// the solution is shown.
    pub fn visible_trace(&mut self, lang: Lang) -> Option<Arc<Trace>> {
        let full = self.trace(lang)?;
        if self.solution_shown {
            return Some(full);
        }
        let k = self.solved_rows;
        if let Some((rows, t)) = &self.partial
            && *rows == k
        {
            return Some(Arc::clone(t));
        }
        let mut t = (*full).clone();
        t.steps = full
            .steps
            .iter()
            .take_while(|s| s.row.is_none_or(|r| r < k))
            .cloned()
            .collect();
        t.table.rows.truncate(k);
        t.tables.clear();
        t.summary.clear();
        let t = Arc::new(t);
        self.partial = Some((k, Arc::clone(&t)));
        Some(t)
    }

    /// Whether the trace views may show the task's working (only once the solution is shown).
    pub fn reveals(&self) -> bool {
        !self.on || self.argv.is_empty() || self.solution_shown
    }

    /// Draws a new task of `topic` from the typed seed, computed with the panel's `rules`.
    pub fn new_task(&mut self, topic: Topic, lang: Lang, rules: &[Rule]) -> Request {
        let mut task = trainer::task(topic, self.seed, self.difficulty);
        let mut notes = Vec::new();
        for rule in rules {
            // A rule the task already asks for (a flag of its own) is not added twice.
            if !task.argv.windows(rule.args.len()).any(|w| w == rule.args) {
                task.argv.extend(rule.args.iter().cloned());
            }
            notes.push([rule.en.to_string(), rule.de.to_string()]);
        }
        self.error = None;
        match replay(&task.argv, lang) {
            Ok(trace) => {
                self.answers = trainer::task_tables(topic, &trace)
                    .iter()
                    .enumerate()
                    .map(|(i, t)| {
                        let roles = trainer::roles(topic, i, t);
                        t.rows
                            .iter()
                            .zip(&roles)
                            .map(|(row, roles)| {
                                row.cells
                                    .iter()
                                    .zip(roles)
                                    .map(|(v, r)| {
                                        if *r == CellRole::Given {
                                            cg_core::export::csv_value(v, 4)
                                        } else {
                                            String::new()
                                        }
                                    })
                                    .collect()
                            })
                            .collect()
                    })
                    .collect();
                let input = trace.input.clone();
                self.argv = task.argv;
                self.rules = notes;
                self.task_seed = self.seed;
                self.task_difficulty = self.difficulty;
                self.trace = Some(Arc::new(trace));
                self.hints = 0;
                self.solution_shown = false;
                self.checked = None;
                self.first_wrong = None;
                self.solved_rows = 0;
                self.partial = None;
                self.progress.tried += 1;
                self.progress.last_seed = Some(self.seed);
                // The next task: the next seed, unless the student types another.
                self.seed = self.seed.wrapping_add(1);
                Request::Load(input)
            }
            Err(e) => {
                self.error = Some(e);
                Request::None
            }
        }
    }

    /// The question of the current task.
    fn question(&self, topic: Topic, lang: Lang) -> String {
        let task = trainer::task(topic, self.task_seed, self.task_difficulty);
        if !self.argv.starts_with(&task.argv) {
            return self.argv.join(" ");
        }
        let mut q = trainer::question_text(&task, lang);
        for [en, de] in &self.rules {
            let rule = lang.pick("Rule:", "Regel:");
            q = format!("{q} {rule} {}.", lang.pick(en, de));
        }
        q
    }

    /// Checks every filled cell, and finds the first one that is not right.
    pub fn check(&mut self, topic: Topic, lang: Lang) {
        let Some(trace) = self.trace(lang) else {
            return;
        };
        let tables = trainer::task_tables(topic, &trace);
        let verdicts: Vec<Vec<Vec<CellVerdict>>> = tables
            .iter()
            .enumerate()
            .map(|(i, t)| {
                trainer::check_table(
                    topic,
                    i,
                    t,
                    self.answers.get(i).map_or(&[][..], Vec::as_slice),
                )
            })
            .collect();
        let mut first = None;
        'find: for (t, grid) in verdicts.iter().enumerate() {
            for (r, row) in grid.iter().enumerate() {
                for (c, v) in row.iter().enumerate() {
                    if *v == CellVerdict::Wrong {
                        first = Some((t, r, c));
                        break 'find;
                    }
                }
            }
        }
        let all_right = first.is_none()
            && verdicts.iter().flatten().flatten().all(|v| {
                matches!(v, CellVerdict::Given | CellVerdict::Right) || *v == CellVerdict::Empty
            })
            && {
                let report = trainer::check_task("task", topic, &trace, &self.answers, lang);
                report.correct
            };
        self.first_wrong = first.map(|(t, r, c)| {
            let got = self.answers[t][r][c].clone();
            let text = trainer::check::explain(&trace, t, tables[t], r, c, &got, lang);
            ((t, r, c), text)
        });
        self.focus = first;
        // Rows of the main table whose every counted cell is right, from the top.
        self.solved_rows = verdicts.first().map_or(0, |rows| {
            rows.iter()
                .take_while(|row| {
                    row.iter()
                        .all(|v| matches!(v, CellVerdict::Given | CellVerdict::Right))
                })
                .count()
        });
        if all_right && self.hints == 0 && !self.solution_shown {
            self.progress.solved_clean += 1;
        }
        self.checked = Some(verdicts);
    }

    fn solution_cell(&mut self, topic: Topic, lang: Lang, t: usize, r: usize, c: usize) -> String {
        self.trace(lang)
            .and_then(|trace| {
                trainer::task_tables(topic, &trace)
                    .get(t)
                    .and_then(|table| table.rows.get(r))
                    .and_then(|row| row.cells.get(c))
                    .map(|v| cg_core::export::csv_value(v, 4))
            })
            .unwrap_or_default()
    }

    /// Fills the next empty asked cell in reading order.
    pub fn hint(&mut self, topic: Topic, lang: Lang) {
        let Some(trace) = self.trace(lang) else {
            return;
        };
        for (t, table) in trainer::task_tables(topic, &trace).iter().enumerate() {
            for (r, row) in trainer::roles(topic, t, table).iter().enumerate() {
                for (c, role) in row.iter().enumerate() {
                    let empty = self.answers[t][r][c].trim().is_empty();
                    if *role == CellRole::Asked && empty {
                        let v = self.solution_cell(topic, lang, t, r, c);
                        self.answers[t][r][c] = v;
                        self.hints += 1;
                        self.focus = Some((t, r, c));
                        self.checked = None;
                        return;
                    }
                }
            }
        }
    }

    /// Fills every cell.
    pub fn solution(&mut self, topic: Topic, lang: Lang) {
        let Some(trace) = self.trace(lang) else {
            return;
        };
        for (t, table) in trainer::task_tables(topic, &trace).iter().enumerate() {
            for (r, row) in table.rows.iter().enumerate() {
                for (c, v) in row.cells.iter().enumerate() {
                    self.answers[t][r][c] = cg_core::export::csv_value(v, 4);
                }
            }
        }
        self.solution_shown = true;
        self.checked = None;
        self.first_wrong = None;
    }

    /// The practice bar: the switch, and when practising the task's controls and question.
    pub fn bar_ui(
        &mut self,
        ui: &mut egui::Ui,
        topic: Topic,
        lang: Lang,
        rules: &[Rule],
    ) -> Request {
        let mut request = Request::None;
        ui.horizontal_wrapped(|ui| {
            let explore = lang.pick("Explore", "Erkunden");
            let practise = lang.pick("Practise", "Üben");
            ui.selectable_value(&mut self.on, false, explore);
            ui.selectable_value(&mut self.on, true, practise);
            if !self.on {
                return;
            }
            ui.separator();
            egui::ComboBox::from_id_salt(("practice-level", topic.name()))
                .selected_text(cg_core::i18n::text(self.difficulty.key(), lang))
                .show_ui(ui, |ui| {
                    for d in Difficulty::ALL {
                        ui.selectable_value(
                            &mut self.difficulty,
                            d,
                            cg_core::i18n::text(d.key(), lang),
                        );
                    }
                })
                .response
                .on_hover_text(lang.pick("Difficulty", "Schwierigkeit"));
            ui.label(lang.pick("Seed", "Seed"));
            ui.add(egui::DragValue::new(&mut self.seed).range(0..=999_999_999))
                .on_hover_text(lang.pick(
                    "The same seed gives the same task (share it with your class)",
                    "Derselbe Seed ergibt dieselbe Aufgabe (teilen Sie ihn mit Ihrer Gruppe)",
                ));
            if ui
                .button(lang.pick("🎲 New task", "🎲 Neue Aufgabe"))
                .clicked()
            {
                request = self.new_task(topic, lang, rules);
            }
            if !self.argv.is_empty() {
                ui.separator();
                if ui.button(lang.pick("✔ Check", "✔ Prüfen")).clicked() {
                    self.check(topic, lang);
                }
                if ui
                    .button(lang.pick("💡 Hint", "💡 Tipp"))
                    .on_hover_text(
                        lang.pick("Fills the next empty cell", "Füllt die nächste leere Zelle"),
                    )
                    .clicked()
                {
                    self.hint(topic, lang);
                }
                if ui.button(lang.pick("Solution", "Lösung")).clicked() {
                    self.solution(topic, lang);
                }
            }
            ui.separator();
            ui.weak(format!(
                "{} {} · {} {}",
                self.progress.tried,
                lang.pick("tried", "versucht"),
                self.progress.solved_clean,
                lang.pick("solved without help", "ohne Hilfe gelöst"),
            ));
        });
        if self.on {
            if let Some(e) = &self.error {
                ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {e}"));
            }
            if self.argv.is_empty() {
                ui.label(lang.pick(
                    "Choose a difficulty and a seed, then “New task”.",
                    "Wählen Sie Schwierigkeit und Seed, dann „Neue Aufgabe“.",
                ));
            } else {
                let task_label = format!(
                    "{} {} · {}: ",
                    lang.pick("Task", "Aufgabe"),
                    self.task_seed,
                    cg_core::i18n::text(self.task_difficulty.key(), lang)
                );
                ui.horizontal_wrapped(|ui| {
                    ui.strong(task_label);
                    ui.label(self.question(topic, lang));
                });
            }
        }
        request
    }

    /// The exam's tables to fill in, with the verdicts of the last check.
    pub fn sheet_ui(&mut self, ui: &mut egui::Ui, topic: Topic, lang: Lang) {
        let Some(trace) = self.trace(lang) else {
            return;
        };
        if let Some((_, text)) = &self.first_wrong {
            ui.colored_label(ui.visuals().error_fg_color, format!("✗ {text}"));
        } else if let Some(checked) = &self.checked {
            let open = checked
                .iter()
                .flatten()
                .flatten()
                .filter(|v| **v == CellVerdict::Empty)
                .count();
            let text = if open == 0 {
                lang.pick("✓ Every cell is right.", "✓ Jede Zelle stimmt.")
                    .to_string()
            } else {
                match lang {
                    Lang::En => format!("✓ Every filled cell is right; {open} still empty."),
                    Lang::De => format!("✓ Jede ausgefüllte Zelle stimmt; {open} noch leer."),
                }
            };
            ui.colored_label(egui::Color32::from_rgb(0x2e, 0x9d, 0x4f), text);
        }
        let tables = trainer::task_tables(topic, &trace);
        let focus = self.focus.take();
        let mut next_focus = None;
        egui::ScrollArea::both()
            .id_salt(("practice-sheet", topic.name()))
            .auto_shrink([false, false])
            .show(ui, |ui| {
                let mut order: Vec<(usize, usize, usize)> = Vec::new();
                let mut enter_on = None;
                for (t, table) in tables.iter().enumerate() {
                    let roles = trainer::roles(topic, t, table);
                    if t > 0 {
                        ui.add_space(6.0);
                        ui.strong(cg_core::i18n::text(&table.title, lang));
                    }
                    egui::Grid::new(("practice-grid", topic.name(), t))
                        .striped(true)
                        .spacing([6.0, 3.0])
                        .show(ui, |ui| {
                            for c in &table.columns {
                                ui.strong(cg_core::i18n::text(&c.label, lang));
                            }
                            ui.end_row();
                            for (r, row_roles) in roles.iter().enumerate() {
                                for (c, role) in row_roles.iter().enumerate() {
                                    let cell = &mut self.answers[t][r][c];
                                    if *role == CellRole::Given {
                                        ui.label(cell.as_str());
                                        continue;
                                    }
                                    let verdict = self
                                        .checked
                                        .as_ref()
                                        .and_then(|v| v.get(t)?.get(r)?.get(c).copied());
                                    let fill = match verdict {
                                        Some(CellVerdict::Right) => Some(
                                            egui::Color32::from_rgba_unmultiplied(46, 157, 79, 70),
                                        ),
                                        Some(CellVerdict::Wrong) => Some(
                                            egui::Color32::from_rgba_unmultiplied(214, 56, 56, 90),
                                        ),
                                        _ => None,
                                    };
                                    let id =
                                        egui::Id::unique(("practice-cell", topic.name(), t, r, c));
                                    let label = format!(
                                        "{}, {} {}",
                                        cg_core::i18n::text(&table.columns[c].label, lang),
                                        lang.pick("row", "Zeile"),
                                        r + 1
                                    );
                                    // As wide as the answer needs (an AET list is long).
                                    let chars =
                                        cg_core::export::csv_value(&table.rows[r].cells[c], 4)
                                            .chars()
                                            .count();
                                    let width =
                                        (chars.max(4) as f32 * 8.0 + 12.0).clamp(48.0, 240.0);
                                    // `min_size`, not only `desired_width`: a grid cell
                                    // offers the column's width of the last frame, so a
                                    // desired width alone never widens the column.
                                    let mut edit = egui::TextEdit::singleline(cell)
                                        .id(id)
                                        .desired_width(width)
                                        .min_size(egui::vec2(width, 0.0))
                                        .hint_text(if *role == CellRole::Working {
                                            "…"
                                        } else {
                                            ""
                                        });
                                    if let Some(f) = fill {
                                        edit = edit.background_color(f);
                                    }
                                    let response = ui.add(edit).on_hover_text(&label);
                                    response.widget_info(|| {
                                        egui::WidgetInfo::labeled(
                                            egui::Role::TextInput,
                                            true,
                                            &label,
                                        )
                                    });
                                    if focus == Some((t, r, c)) {
                                        response.request_focus();
                                        response.scroll_to_me(Some(egui::Align::Center));
                                    }
                                    if response.changed() {
                                        self.checked = None;
                                        self.first_wrong = None;
                                    }
                                    if response.lost_focus()
                                        && ui.input(|i| i.key_pressed(egui::Key::Enter))
                                    {
                                        enter_on = Some(order.len());
                                    }
                                    order.push((t, r, c));
                                }
                                ui.end_row();
                            }
                        });
                }
                if let Some(k) = enter_on {
                    next_focus = order.get(k + 1).copied();
                }
            });
        if next_focus.is_some() {
            self.focus = next_focus;
            ui.ctx().request_repaint();
        }
    }
}

/// The practice frame of a panel: the bar at the top and, with a task set, the sheet at the
/// bottom; the panel's own views go in between. Returns the input of a task just drawn, for
/// the panel to load.
pub fn frame_ui(
    ui: &mut egui::Ui,
    salt: &str,
    topic: Topic,
    lang: Lang,
    practice: &mut Practice,
    rules: &[Rule],
) -> Option<serde_json::Value> {
    practice.conform(topic, lang);
    let request = egui::Panel::top(format!("{salt}-practice"))
        .show(ui, |ui| {
            ui.add_space(3.0);
            let r = practice.bar_ui(ui, topic, lang, rules);
            ui.add_space(2.0);
            r
        })
        .inner;
    if practice.on && !practice.argv.is_empty() {
        let room = ui.available_rect_before_wrap().height();
        egui::Panel::bottom(format!("{salt}-practice-sheet"))
            .resizable(true)
            .default_size((room * 0.34).clamp(120.0, 320.0))
            .size_range(80.0..=(room * 0.6).max(100.0))
            .show(ui, |ui| {
                ui.add_space(3.0);
                practice.sheet_ui(ui, topic, lang);
            });
    }
    match request {
        Request::Load(input) => Some(input),
        Request::None => None,
    }
}

/// The topic a panel practises.
pub fn topic_of(id: super::PanelId) -> Option<Topic> {
    use super::PanelId;
    Some(match id {
        PanelId::Bresenham => Topic::Bresenham,
        PanelId::Scanline => Topic::Scanline,
        PanelId::ClipLine => Topic::ClipLine,
        PanelId::ClipPolygon => Topic::ClipPolygon,
        PanelId::ClipHomogeneous => Topic::ClipHomogeneous,
        PanelId::Wtv => Topic::Wtv,
        PanelId::Phong => Topic::Phong,
        PanelId::Colour => Topic::Color,
        PanelId::Pipeline => Topic::Vertex,
        PanelId::Vectors => Topic::Vector,
        PanelId::Optics => Topic::Snell,
        PanelId::Transform => Topic::Transform,
        PanelId::Raytrace => Topic::RayTree,
        PanelId::Textures => Topic::Texture,
        PanelId::Storage => Topic::Rle,
        PanelId::Blending => Topic::Blend,
    })
}

/// Replaces `slot` by a task's input (its trace's `input`); `false`, and `slot` kept, when the
/// input is not of the panel's kind.
pub fn load_plain<T: serde::de::DeserializeOwned>(slot: &mut T, input: &serde_json::Value) -> bool {
    match serde_json::from_value(input.clone()) {
        Ok(i) => {
            *slot = i;
            true
        }
        Err(_) => false,
    }
}

/// [`load_plain`] for an input of exact numbers, read back from the trace's decimals
/// ([`numbers_as_text`]).
pub fn load_exact<T: serde::de::DeserializeOwned>(slot: &mut T, input: &serde_json::Value) -> bool {
    load_plain(slot, &numbers_as_text(input))
}

/// A trace's `input` with every number written as text, for inputs of exact numbers: the
/// trace shows them as decimals, a [`cg_core::Rational`] reads them back from text (the
/// generators' numbers are integers and halves, exact in both).
pub fn numbers_as_text(v: &serde_json::Value) -> serde_json::Value {
    use serde_json::Value;
    match v {
        Value::Number(n) => Value::String(
            n.as_i64()
                .map(|i| i.to_string())
                .or_else(|| n.as_f64().map(|x| format!("{x}")))
                .unwrap_or_else(|| n.to_string()),
        ),
        Value::Array(items) => Value::Array(items.iter().map(numbers_as_text).collect()),
        Value::Object(map) => Value::Object(
            map.iter()
                .map(|(k, v)| (k.clone(), numbers_as_text(v)))
                .collect(),
        ),
        other => other.clone(),
    }
}
