//! Panel 4: transformations and hierarchies. A product of T, S and rotations applied to a
//! point (both readings drawn on a model), normals through `(M⁻¹)ᵀ` against the wrong `M·n`,
//! and the depth-first walk of a scene graph with its matrix stack.

use super::preset_picker;
use super::shell::{CanvasView, Shell, SteppedPanel, algorithms, mode_topics, shell_regions};
use crate::canvas::grid::fill_grid;
use crate::canvas::text::{subscript, superscript};
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use crate::widgets::controls::{radios, vector_row};
use cg_core::Lang;
use cg_core::Rational;
use cg_core::foundations::Scalar;
use cg_core::foundations::scene_graph::{
    self, Graph, NodeKind, SceneGraphError, SceneGraphInput, SceneWalk, StackOp,
};
use cg_core::foundations::transform::{
    self, NormalInput, NormalTransform, Reading, Transform, TransformError, TransformInput,
};
use cg_core::trainer::Topic;
use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};

algorithms! {
    /// Composed transformations, the normal matrix and the scene-graph walk of the core.
    TransformAlgo: TransformTask => TransformRun(TransformOut), TransformPanelError, mode TransformMode {
        /// A composed transformation applied to a point.
        Compose ("Product · point", "Produkt · Punkt"),
            (TransformInput) => Transform, TransformError: transform::transform;
        /// A normal through the normal matrix.
        Normal ("Normals", "Normalen"),
            (NormalInput) => NormalTransform, TransformError: transform::normal_transform;
        /// The matrix stack of a scene graph.
        SceneGraph ("Scene graph", "Szenengraph"),
            (SceneGraphInput) => SceneWalk, SceneGraphError: scene_graph::run;
    }
}

/// The transformations panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct TransformPanel {
    /// What is shown.
    pub mode: TransformMode,
    /// The product and the point.
    pub compose: TransformInput,
    /// The product and the normal.
    pub normal: NormalInput,
    /// The scene walked.
    pub scene: String,
    /// A practice task's graph, walked instead of the scene while it is set.
    pub graph: Option<Graph>,
    /// The operation after which the task asks for the stack.
    pub at: Option<usize>,
    /// Player, run, canvas.
    #[serde(flatten)]
    pub shell: Shell<TransformAlgo>,
}

impl Default for TransformPanel {
    fn default() -> Self {
        Self {
            mode: TransformMode::Compose,
            compose: TransformInput::default(),
            normal: NormalInput::default(),
            scene: "table".into(),
            graph: None,
            at: None,
            shell: Shell::default(),
        }
    }
}

fn f(s: &Scalar) -> f64 {
    s.to_f64()
}

/// `m·(x, y, z, w)` of a 4×4 matrix of the core, in the x–y plane.
fn apply_xy(m: &[Vec<Scalar>], p: [f64; 4]) -> [f64; 2] {
    let row = |r: usize| {
        m.get(r)
            .map_or(0.0, |row| row.iter().zip(p).map(|(a, b)| f(a) * b).sum())
    };
    [row(0), row(1)]
}

impl TransformPanel {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.vertical(|ui| self.controls_column(ui, lang));
    }

    fn controls_column(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.horizontal_wrapped(|ui| {
            radios(ui, &mut self.mode, TransformMode::CHOICES, lang);
            ui.separator();
            match self.mode {
                TransformMode::Compose => {
                    preset_picker(
                        ui,
                        "transform",
                        &transform::presets(),
                        &mut self.compose,
                        lang,
                    );
                }
                TransformMode::Normal => {
                    let presets = transform::normal_presets();
                    preset_picker(ui, "transform-normal", &presets, &mut self.normal, lang);
                }
                TransformMode::SceneGraph => {
                    ui.label(lang.pick("Scene", "Szene"));
                    for name in scene_graph::SCENES {
                        let chosen = self.graph.is_none() && self.scene == name;
                        if ui.radio(chosen, name).clicked() {
                            self.scene = name.to_string();
                            (self.graph, self.at) = (None, None);
                        }
                    }
                    if self.graph.is_some() {
                        let _ = ui.radio(true, lang.pick("the task's graph", "Graph der Aufgabe"));
                    }
                    if let Some(at) = self.at {
                        ui.weak(format!(
                            "{} {at}",
                            lang.pick("stack after operation", "Stack nach Operation")
                        ));
                    }
                }
            }
        });
        let ops_hint = lang.pick(
            "factors: T(x,y,z) S(x,y,z) Rx(°) Ry(°) Rz(°) R(ax,ay,az,°), written as the product",
            "Faktoren: T(x,y,z) S(x,y,z) Rx(°) Ry(°) Rz(°) R(ax,ay,az,°), als Produkt geschrieben",
        );
        // The product, then the point (w = 1) or vector (w = 0) it maps, or the normal.
        let compose = self.mode == TransformMode::Compose;
        let (ops, v) = match self.mode {
            TransformMode::Compose => (&mut self.compose.ops, &mut self.compose.point),
            TransformMode::Normal => (&mut self.normal.ops, &mut self.normal.normal),
            TransformMode::SceneGraph => return,
        };
        let (name, id, len, fill) = if compose {
            ("P", "transform-p", 4, Rational::ONE)
        } else {
            ("n", "transform-n", 3, Rational::ZERO)
        };
        ui.horizontal_wrapped(|ui| {
            ops_field(ui, ops, ops_hint);
            // A row of fields does not wrap by itself: start it on a new line where it would
            // run off the right edge (a 1000-point window).
            if ui.available_size_before_wrap().x < 60.0 * len as f32 + 30.0 {
                ui.end_row();
            }
            v.resize(len, fill);
            vector_row(ui, name, egui::Id::unique(id), v, lang);
            if compose {
                ui.weak(lang.pick(
                    "w = 1: a point, w = 0: a vector",
                    "w = 1: Punkt, w = 0: Vektor",
                ));
            }
        });
    }

    fn task(&self) -> TransformTask {
        match self.mode {
            TransformMode::Compose => TransformTask::Compose(self.compose.clone()),
            TransformMode::Normal => TransformTask::Normal(self.normal.clone()),
            TransformMode::SceneGraph => TransformTask::SceneGraph(SceneGraphInput {
                scene: self.scene.clone(),
                graph: self.graph.clone(),
                at: self.at,
            }),
        }
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let (_response, ppp, size) = CanvasView::allocate(ui, rect);
        let dark = ui.visuals().dark_mode;
        let (run, _, run_id) = self.shell.drawn(step);
        // The factor of this step is drawn as it acts: from the stage before to its own, over
        // half a second after a step forward.
        let readings = match run.as_deref().map(|r| &r.out) {
            Some(TransformOut::Compose(t)) => t.readings(),
            _ => Vec::new(),
        };
        let reading = readings.get(step).copied().unwrap_or(Reading::Model(0));
        // While playing, the factor has at most 80 % of a step's time.
        let player = &self.shell.player;
        let seconds = if player.playing {
            (0.8 / player.speed.max(0.1)).min(0.5)
        } else {
            0.5
        };
        let shown = ui.ctx().animate_value_with_time(
            egui::Id::unique("transform-factor-animation"),
            step as f32,
            seconds,
        );
        let behind = step as f32 - shown;
        let moved = step > 0 && readings.get(step - 1) != Some(&reading);
        let partial = if moved && (0.0..1.0).contains(&behind) {
            f64::from(1.0 - behind)
        } else {
            1.0
        };
        let frame = (partial * 64.0).round() as u8;
        let key = hash_of(&(step, dark, lang, run_id, frame), ppp.to_bits().into());
        let xy = |v: &[cg_core::Rational]| {
            let c = |i: usize| v.get(i).map_or(0.0, cg_core::Rational::to_f64);
            [c(0), c(1)]
        };
        let (start, normal_in) = (xy(&self.compose.point), xy(&self.normal.normal));
        self.shell.canvas.show(ui, rect, key, |p| {
            let pal = Palette::new(dark);
            match run.as_deref().map(|r| &r.out) {
                Some(TransformOut::Compose(t)) => {
                    draw_compose(p, t, (reading, partial), start, size, &pal, lang);
                }
                Some(TransformOut::Normal(n)) => draw_normal(p, n, normal_in, size, &pal, lang),
                Some(TransformOut::SceneGraph(w)) => {
                    let steps = run.as_deref().map_or(0, |r| r.trace.steps.len());
                    draw_walk(p, w, step, steps, &pal, lang);
                }
                None => {}
            }
        });
    }

    /// Bounds a saved state to what the controls produce; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        let limit = cg_core::clip::MAX_COORD;
        for (ops, name) in [
            (&mut self.compose.ops, "compose"),
            (&mut self.normal.ops, "normal"),
        ] {
            if ops.len() > 2000 {
                ops.truncate(0);
                changed.push(name);
            }
        }
        self.compose.point.truncate(4);
        self.normal.normal.truncate(3);
        let values = self
            .compose
            .point
            .iter_mut()
            .chain(self.normal.normal.iter_mut());
        super::bounds::rationals(values, limit, "point", &mut changed);
        let too_large = self.graph.as_ref().is_some_and(|g| g.nodes.len() > 256);
        if too_large
            || (self.graph.is_none() && !scene_graph::SCENES.contains(&self.scene.as_str()))
        {
            (self.scene, self.graph, self.at) = ("table".into(), None, None);
            changed.push("scene");
        }
        changed.dedup();
        changed
    }
}

impl SteppedPanel for TransformPanel {
    shell_regions!(TransformPanel, TransformAlgo, Transform, "transform");

    mode_topics!(
        TransformMode::Compose => Topic::Transform,
        TransformMode::Normal => Topic::Transform,
        TransformMode::SceneGraph => Topic::SceneGraph,
    );

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        if self.topic() == Some(Topic::SceneGraph) {
            let Ok(graph) = serde_json::from_value::<Graph>(input.clone()) else {
                return false;
            };
            self.mode = TransformMode::SceneGraph;
            self.scene = input["scene"].as_str().unwrap_or("graph").to_string();
            self.at = input["at"].as_u64().and_then(|k| usize::try_from(k).ok());
            self.graph = Some(graph);
            return true;
        }
        self.mode = TransformMode::Compose;
        super::practice::load_exact(&mut self.compose, input)
    }
}

/// A line of explanation at the top left of a canvas.
fn caption(p: &mut Painter, text: &str, pal: &Palette) {
    p.label(
        [10.0 * p.ppp, 14.0 * p.ppp],
        text,
        pal.tag(11.0, 0.9),
        Align::Left,
    );
}

/// `M = …`: the product as typed, the factors' syntax on hover.
fn ops_field(ui: &mut egui::Ui, ops: &mut String, hint: &str) {
    let l = ui.label(egui::RichText::new("M =").strong());
    ui.add(egui::TextEdit::singleline(ops).desired_width(260.0))
        .labelled_by(l.id)
        .on_hover_text(hint);
    ui.add_space(10.0);
}

/// The model the product is drawn on: a small house in the x–y plane, its door at the origin.
const HOUSE: [[f64; 2]; 5] = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.5, 1.5], [0.0, 1.0]];

/// A matrix of the core (rows of scalars) in floating point.
fn dmat(m: &[Vec<Scalar>]) -> DMat4 {
    let at = |i: usize, j: usize| m.get(i).and_then(|r| r.get(j)).map_or(0.0, f);
    DMat4::from_cols_array_2d(&[0, 1, 2, 3].map(|j| [0, 1, 2, 3].map(|i| at(i, j))))
}

/// A point of the x–y plane through a matrix.
fn through(m: &DMat4, q: [f64; 2]) -> [f64; 2] {
    let r = m.transform_point3(DVec3::new(q[0], q[1], 0.0));
    [r.x, r.y]
}

/// The stages a reading passes through, as matrices applied to the model (stage 0 is where
/// the reading starts, stage k after k factors), and the stage the reading is at.
fn stages(t: &Transform, reading: Reading) -> (Vec<DMat4>, usize) {
    let n = t.ops.len();
    match reading {
        // Left to right: the frame after F_1 · … · F_k.
        Reading::Model(k) => {
            let mut v = vec![DMat4::IDENTITY];
            v.extend(t.partial.iter().map(|m| dmat(m)));
            (v, k)
        }
        // Right to left: F_{n−k+1} · … · F_n, in world coordinates.
        Reading::World(k) => {
            let mut v = vec![DMat4::IDENTITY];
            let mut m = DMat4::IDENTITY;
            for op in t.ops.iter().rev() {
                m = dmat(&op.matrix()) * m;
                v.push(m);
            }
            (v, k.min(n))
        }
        // Undoing from M: F_k⁻¹ · … · F_1⁻¹ · M.
        Reading::Inverse(k) => {
            let mut m = dmat(&t.matrix);
            let mut v = vec![m];
            for op in &t.ops {
                let Some(inv) = op.inverse() else { break };
                m = dmat(&inv.matrix()) * m;
                v.push(m);
            }
            let last = v.len() - 1;
            (v, k.min(last))
        }
    }
}

/// The matrix of stage `k` of `reading`, its last factor only the fraction `partial` applied.
fn stage_at(t: &Transform, reading: Reading, k: usize, partial: f64) -> Option<DMat4> {
    let (v, _) = stages(t, reading);
    let full = *v.get(k)?;
    if k == 0 || partial >= 1.0 {
        return Some(full);
    }
    let before = v[k - 1];
    let n = t.ops.len();
    Some(match reading {
        Reading::Model(_) => before * t.ops.get(k - 1)?.matrix_at(partial),
        Reading::World(_) => t.ops.get(n - k)?.matrix_at(partial) * before,
        Reading::Inverse(_) => t.ops.get(k - 1)?.inverse()?.matrix_at(partial) * before,
    })
}

fn draw_compose(
    p: &mut Painter,
    t: &Transform,
    (reading, partial): (Reading, f64),
    start: [f64; 2],
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    let n = t.ops.len();
    let (all, k) = stages(t, reading);
    let now = stage_at(t, reading, k, partial).unwrap_or(DMat4::IDENTITY);
    // One view for every reading, so that stepping from one to the next does not move the grid.
    let mut every: Vec<[f64; 2]> = vec![start];
    for r in [Reading::Model(n), Reading::World(n), Reading::Inverse(n)] {
        for m in stages(t, r).0 {
            every.extend(HOUSE.iter().map(|q| through(&m, *q)));
            every.push(through(&m, [1.0, 0.0]));
            every.push(through(&m, [0.0, 1.0]));
        }
    }
    let (mut lo, mut hi) = ([-1.0_f64, -1.0], [2.0_f64, 2.0]);
    for q in &every {
        for c in 0..2 {
            lo[c] = lo[c].min(q[c]);
            hi[c] = hi[c].max(q[c]);
        }
    }
    let view = View::fit(
        [lo[0] - 0.5, lo[1] - 0.5],
        [hi[0] + 0.5, hi[1] + 0.5],
        size,
        30.0 * p.ppp,
        false,
    );
    fill_grid(p, &view, 0.0, pal);
    let house =
        |m: &DMat4| -> Vec<[f32; 2]> { HOUSE.iter().map(|q| view.to_px(through(m, *q))).collect() };
    // The stages passed, dashed; the start in the accent colour.
    for (i, m) in all.iter().enumerate().take(k) {
        let px = house(m);
        let colour = if i == 0 { pal.accent } else { pal.muted };
        p.fill_polygon(&px, with_alpha(colour, if i == 0 { 0.12 } else { 0.05 }));
        p.polyline(&px, true, colour, 1.2, (i != 0).then_some(4.0));
    }
    if matches!(reading, Reading::Model(_)) {
        // The model's own frame moves with the factors: its x and y axes after each.
        for (i, m) in all.iter().enumerate().take(k) {
            draw_frame(p, &view, m, with_alpha(pal.muted, 0.7), i);
        }
        draw_frame(p, &view, &now, pal.chosen, k);
    }
    let px = house(&now);
    p.fill_polygon(&px, with_alpha(pal.chosen, 0.3));
    p.polyline(&px, true, pal.chosen, 2.5, None);
    let label = stage_label(t, reading, k);
    p.label(
        [px[3][0], px[3][1] - 12.0 * p.ppp],
        &label,
        pal.tag_in(pal.chosen, 11.0, 0.85),
        Align::Center,
    );
    // The point: where P is at each stage (it rides along with the model).
    let p_model = through(&DMat4::IDENTITY, start);
    let path: Vec<[f32; 2]> = all
        .iter()
        .take(k)
        .map(|m| view.to_px(through(m, p_model)))
        .chain(std::iter::once(view.to_px(through(&now, p_model))))
        .collect();
    if path.len() > 1 {
        p.polyline(&path, false, pal.current, 1.5, Some(3.0));
    }
    for (i, q) in path.iter().enumerate() {
        p.disc(*q, 4.0, pal.current);
        p.text(
            [q[0] + 7.0 * p.ppp, q[1] + 12.0 * p.ppp],
            &point_name(reading, i, n),
            11.0,
            pal.current,
            Align::Left,
        );
    }
    let reading_text = match reading {
        Reading::Model(_) => lang.pick(
            "left to right: each factor acts in the model's own, already moved frame",
            "von links nach rechts: jeder Faktor wirkt im eigenen, schon bewegten Modellsystem",
        ),
        Reading::World(_) => lang.pick(
            "right to left: each factor acts in world coordinates, the last factor first",
            "von rechts nach links: jeder Faktor wirkt in Weltkoordinaten, der letzte zuerst",
        ),
        Reading::Inverse(_) => lang.pick(
            "M⁻¹ = Fₙ⁻¹·…·F₁⁻¹: the first factor is undone first",
            "M⁻¹ = Fₙ⁻¹·…·F₁⁻¹: der erste Faktor wird zuerst rückgängig gemacht",
        ),
    };
    caption(p, reading_text, pal);
}

/// The product a stage has applied: `F_1·…·F_k` (model), `F_{n−k+1}·…·F_n` (world),
/// `F_k⁻¹·…·F_1⁻¹·M` (undoing).
fn stage_label(t: &Transform, reading: Reading, k: usize) -> String {
    let n = t.ops.len();
    let labels: Vec<String> = t.ops.iter().map(transform::Op::label).collect();
    match reading {
        Reading::Model(0) | Reading::World(0) => "I".into(),
        Reading::Model(k) => labels[..k.min(n)].join("·"),
        Reading::World(k) => labels[n - k.min(n)..].join("·"),
        Reading::Inverse(_) => {
            let undone: Vec<String> = labels[..k.min(n)]
                .iter()
                .rev()
                .map(|l| format!("{l}⁻¹"))
                .collect();
            undone
                .into_iter()
                .chain(["M".to_string()])
                .collect::<Vec<_>>()
                .join("·")
        }
    }
}

/// The name of the point at stage `i`: P, P¹, P², … with P′ at the end (world reading), P,
/// M₁·P, M₂·P, … (model reading); P′, then Pⁿ⁻¹, …, P¹ back to P when undoing.
fn point_name(reading: Reading, i: usize, n: usize) -> String {
    match reading {
        Reading::Inverse(_) if i == 0 => "P′".into(),
        Reading::Inverse(_) if i == n => "P".into(),
        // Undoing F_1 from P′ = Pⁿ gives F_2·…·F_n·P = Pⁿ⁻¹: the way back retraces the world
        // reading.
        Reading::Inverse(_) => format!("P{}", superscript(n - i)),
        _ if i == 0 => "P".into(),
        _ if i == n => "P′".into(),
        // Left to right, P rides with the frame: M_k·P = F_1·…·F_k·P, not the table's Pᵏ.
        Reading::Model(_) => format!("M{}·P", subscript(i)),
        Reading::World(_) => format!("P{}", superscript(i)),
    }
}

/// The x and y axes of a frame (the images of the unit vectors at the image of the origin).
fn draw_frame(p: &mut Painter, view: &View, m: &DMat4, colour: tiny_skia::Color, index: usize) {
    let o = view.to_px(through(m, [0.0, 0.0]));
    for (axis, letter) in [([1.0, 0.0], "x"), ([0.0, 1.0], "y")] {
        let tip = view.to_px(through(m, axis));
        p.arrow(o, tip, colour, 2.0);
        p.text(
            [tip[0] + 4.0 * p.ppp, tip[1] - 4.0 * p.ppp],
            &format!("{letter}{}", subscript(index)),
            11.0,
            colour,
            Align::Left,
        );
    }
}

fn draw_normal(
    p: &mut Painter,
    n: &NormalTransform,
    normal_in: [f64; 2],
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    // In the x–y plane: the surface through the origin perpendicular to n, before and after M.
    let good = [
        n.normal.first().map_or(0.0, f),
        n.normal.get(1).map_or(0.0, f),
    ];
    let wrong = [
        n.wrong.first().map_or(0.0, f),
        n.wrong.get(1).map_or(0.0, f),
    ];
    let unit = |v: [f64; 2]| {
        let l = v[0].hypot(v[1]);
        if l > 1e-12 {
            [v[0] / l, v[1] / l]
        } else {
            [0.0, 0.0]
        }
    };
    // The surface direction t ⊥ n, and its image A·t.
    let t = [-normal_in[1], normal_in[0]];
    let at = apply_xy(&n.matrix, [t[0], t[1], 0.0, 0.0]);
    let view = View::fit([-2.5, -2.5], [2.5, 2.5], size, 30.0 * p.ppp, false);
    fill_grid(p, &view, 0.0, pal);
    let o = view.to_px([0.0, 0.0]);
    let seg = |p: &mut Painter, d: [f64; 2], colour, width| {
        let d = unit(d);
        p.line(
            view.to_px([-2.2 * d[0], -2.2 * d[1]]),
            view.to_px([2.2 * d[0], 2.2 * d[1]]),
            colour,
            width,
            None,
        );
    };
    seg(p, t, with_alpha(pal.accent, 0.6), 2.0);
    seg(p, at, pal.chosen, 3.0);
    let arrow = |p: &mut Painter, d: [f64; 2], colour, label: &str| {
        let d = unit(d);
        let tip = view.to_px([1.6 * d[0], 1.6 * d[1]]);
        p.arrow(o, tip, colour, 2.5);
        p.label(
            [tip[0] + 6.0 * p.ppp, tip[1] - 8.0 * p.ppp],
            label,
            pal.tag_in(colour, 12.0, 0.9),
            Align::Left,
        );
    };
    arrow(p, normal_in, pal.accent, "n");
    arrow(p, good, pal.chosen, "n′ = (M⁻¹)ᵀ n");
    arrow(p, wrong, pal.warn, lang.pick("M·n (wrong)", "M·n (falsch)"));
    let note = lang.pick(
        "the surface after M (green) is perpendicular to n′, not to M·n",
        "die Fläche nach M (grün) steht senkrecht auf n′, nicht auf M·n",
    );
    caption(p, note, pal);
}

fn draw_walk(p: &mut Painter, w: &SceneWalk, step: usize, steps: usize, pal: &Palette, lang: Lang) {
    // Step k of the trace is operation k of the walk (the last step is the summary).
    let offset = steps.saturating_sub(1).saturating_sub(w.ops.len());
    let done_ops = (step + 1).saturating_sub(offset).min(w.ops.len());
    let current = done_ops.checked_sub(1).and_then(|k| w.ops.get(k));
    let current_node = current.map(|(op, _)| match op {
        StackOp::Push { node }
        | StackOp::Multiply { node, .. }
        | StackOp::Draw { node }
        | StackOp::Pop { node } => *node,
    });
    // The graph: nodes in rows by depth (first appearance), edges to children.
    let g = &w.graph;
    let mut depth = vec![usize::MAX; g.nodes.len()];
    let mut order = vec![g.root];
    if let Some(d) = depth.get_mut(g.root) {
        *d = 0;
    }
    let mut i = 0;
    while i < order.len() {
        let n = order[i];
        for &c in &g.nodes[n].children {
            if c < depth.len() && depth[c] == usize::MAX {
                depth[c] = depth[n] + 1;
                order.push(c);
            }
        }
        i += 1;
    }
    let levels = depth
        .iter()
        .filter(|d| **d != usize::MAX)
        .max()
        .copied()
        .unwrap_or(0)
        + 1;
    let graph_w = p.width() * 0.62;
    let row_h = (p.height() - 40.0 * p.ppp) / levels as f32;
    let mut pos = vec![[0.0_f32; 2]; g.nodes.len()];
    for level in 0..levels {
        let at_level: Vec<usize> = order
            .iter()
            .copied()
            .filter(|n| depth[*n] == level)
            .collect();
        for (k, n) in at_level.iter().enumerate() {
            let x = graph_w * (k as f32 + 0.5) / at_level.len() as f32;
            let y = 30.0 * p.ppp + row_h * (level as f32 + 0.5);
            pos[*n] = [x, y];
        }
    }
    for (n, node) in g.nodes.iter().enumerate() {
        for &c in &node.children {
            if c < pos.len() && depth[n] != usize::MAX {
                p.arrow(
                    pos[n],
                    [pos[c][0], pos[c][1] - 12.0 * p.ppp],
                    pal.muted,
                    1.2,
                );
            }
        }
    }
    for (n, node) in g.nodes.iter().enumerate() {
        if depth[n] == usize::MAX {
            continue;
        }
        let text = match &node.kind {
            NodeKind::Primitive { shape } if *shape != node.name => {
                format!("{} ({shape})", node.name)
            }
            _ => node.name.clone(),
        };
        let colour = match node.kind {
            NodeKind::Primitive { .. } => pal.chosen,
            NodeKind::Transform { .. } => pal.accent,
            NodeKind::Group => pal.text,
        };
        let bg = if Some(n) == current_node {
            with_alpha(pal.current, 0.45)
        } else {
            with_alpha(pal.bg, 0.92)
        };
        p.label(
            pos[n],
            &text,
            crate::canvas::Tag::new(11.0, colour, bg),
            Align::Center,
        );
    }
    // The stack beside it, bottom first; the top is the CTM.
    let x0 = graph_w + 16.0 * p.ppp;
    p.text(
        [x0, 18.0 * p.ppp],
        lang.pick("matrix stack (top = CTM)", "Matrixstapel (oben = CTM)"),
        12.0,
        pal.text,
        Align::Left,
    );
    // The transform nodes' products, listed once (the graph names the nodes).
    let mut y = 58.0 * p.ppp;
    for node in &g.nodes {
        if let NodeKind::Transform { ops } = &node.kind {
            let line = format!("{} = {ops}", node.name);
            p.text([x0, y], &line, 10.5, pal.accent, Align::Left);
            y += 15.0 * p.ppp;
        }
    }
    if let Some((op, stack)) = current {
        let what = match op {
            StackOp::Push { .. } => "push",
            StackOp::Multiply { .. } => "CTM ← CTM · M",
            StackOp::Draw { .. } => lang.pick("draw", "zeichnen"),
            StackOp::Pop { .. } => "pop",
        };
        p.text([x0, 36.0 * p.ppp], what, 12.0, pal.current, Align::Left);
        let box_h = 20.0 * p.ppp;
        for (k, m) in stack.iter().enumerate() {
            let y = p.height() - 20.0 * p.ppp - (k as f32 + 1.0) * (box_h + 4.0 * p.ppp);
            let top = k + 1 == stack.len();
            let translate: Vec<String> = (0..3)
                .map(|r| {
                    m.get(r)
                        .and_then(|row| row.get(3))
                        .map_or_else(String::new, Scalar::text)
                })
                .collect();
            let t = format!("[{k}] t = ({})", translate.join(", "));
            let colour = if top { pal.current } else { pal.muted };
            p.rect_outline(
                [x0, y],
                [p.width() - 8.0 * p.ppp, y + box_h],
                colour,
                if top { 2.0 } else { 1.0 },
            );
            p.text(
                [x0 + 6.0 * p.ppp, y + box_h / 2.0],
                &t,
                11.0,
                pal.text,
                Align::Left,
            );
        }
    }
    let drawn = w.draws.len();
    let note = format!(
        "{} {drawn} {}",
        lang.pick("the walk draws", "der Durchlauf zeichnet"),
        lang.pick(
            "primitives: each root-to-leaf path once",
            "Primitive: jeden Pfad von der Wurzel zum Blatt einmal"
        ),
    );
    p.text(
        [10.0 * p.ppp, p.height() - 10.0 * p.ppp],
        &note,
        11.0,
        pal.muted,
        Align::Left,
    );
}
