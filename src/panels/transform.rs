//! Panel 4: transformations and hierarchies. A product of T, S and rotations applied to a
//! point (both readings drawn on a model), normals through `(M⁻¹)ᵀ` against the wrong `M·n`,
//! and the depth-first walk of a scene graph with its matrix stack.

use super::preset_picker;
use super::shell::{CanvasView, Shell, SteppedPanel, algorithms, shell_regions};
use crate::canvas::grid::fill_grid;
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use crate::widgets::controls::{radios, vector_row};
use cg_core::Lang;
use cg_core::foundations::Scalar;
use cg_core::foundations::scene_graph::{self, NodeKind, SceneGraphError, SceneWalk, StackOp};
use cg_core::foundations::transform::{
    self, NormalInput, NormalTransform, Transform, TransformError, TransformInput,
};
use cg_core::trainer::Topic;
use serde::{Deserialize, Serialize};

algorithms! {
    /// Composed transformations, the normal matrix and the scene-graph walk of the core.
    TransformAlgo: TransformTask => TransformRun(TransformOut), TransformPanelError, mode TransformMode {
        /// A composed transformation applied to a point.
        Compose(TransformInput) => Transform, TransformError: transform::transform;
        /// A normal through the normal matrix.
        Normal(NormalInput) => NormalTransform, TransformError: transform::normal_transform;
        /// The matrix stack of a scene graph.
        SceneGraph(String) => SceneWalk, SceneGraphError: scene_graph::scene_graph;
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
            let modes = [
                (
                    TransformMode::Compose,
                    ("Product · point", "Produkt · Punkt"),
                ),
                (TransformMode::Normal, ("Normals", "Normalen")),
                (TransformMode::SceneGraph, ("Scene graph", "Szenengraph")),
            ];
            radios(ui, &mut self.mode, &modes, lang);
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
                        ui.radio_value(&mut self.scene, name.to_string(), name);
                    }
                }
            }
        });
        let ops_hint = lang.pick(
            "factors: T(x,y,z) S(x,y,z) Rx(°) Ry(°) Rz(°) R(ax,ay,az,°), written as the product",
            "Faktoren: T(x,y,z) S(x,y,z) Rx(°) Ry(°) Rz(°) R(ax,ay,az,°), als Produkt geschrieben",
        );
        match self.mode {
            TransformMode::Compose => {
                ui.horizontal_wrapped(|ui| {
                    ops_field(ui, &mut self.compose.ops, ops_hint);
                    let p = &mut self.compose.point;
                    p.resize(4, cg_core::Rational::ONE);
                    vector_row(ui, "P", egui::Id::unique("transform-p"), p, lang);
                    ui.weak(lang.pick(
                        "w = 1: a point, w = 0: a vector",
                        "w = 1: Punkt, w = 0: Vektor",
                    ));
                });
            }
            TransformMode::Normal => {
                ui.horizontal_wrapped(|ui| {
                    ops_field(ui, &mut self.normal.ops, ops_hint);
                    let n = &mut self.normal.normal;
                    n.resize(3, cg_core::Rational::ZERO);
                    vector_row(ui, "n", egui::Id::unique("transform-n"), n, lang);
                });
            }
            TransformMode::SceneGraph => {}
        }
    }

    fn task(&self) -> TransformTask {
        match self.mode {
            TransformMode::Compose => TransformTask::Compose(self.compose.clone()),
            TransformMode::Normal => TransformTask::Normal(self.normal.clone()),
            TransformMode::SceneGraph => TransformTask::SceneGraph(self.scene.clone()),
        }
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let (_response, ppp, size) = CanvasView::allocate(ui, rect);
        let dark = ui.visuals().dark_mode;
        let (run, _, run_id) = self.shell.drawn(step);
        let key = hash_of(&(step, dark, lang, run_id), ppp.to_bits().into());
        let xy = |v: &[cg_core::Rational]| {
            let c = |i: usize| v.get(i).map_or(0.0, cg_core::Rational::to_f64);
            [c(0), c(1)]
        };
        let (start, normal_in) = (xy(&self.compose.point), xy(&self.normal.normal));
        self.shell.canvas.show(ui, rect, key, |p| {
            let pal = Palette::new(dark);
            match run.as_deref().map(|r| &r.out) {
                Some(TransformOut::Compose(t)) => draw_compose(p, t, start, size, &pal, lang),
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
        if !scene_graph::SCENES.contains(&self.scene.as_str()) {
            self.scene = "table".into();
            changed.push("scene");
        }
        changed.dedup();
        changed
    }
}

impl SteppedPanel for TransformPanel {
    shell_regions!(TransformPanel, TransformAlgo, Transform, "transform");

    fn input(&self, _lang: Lang) -> Result<TransformTask, String> {
        Ok(self.task())
    }

    fn topic(&self) -> Option<Topic> {
        Some(Topic::Transform)
    }

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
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

fn draw_compose(
    p: &mut Painter,
    t: &Transform,
    start: [f64; 2],
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    // The stages of the world reading: I, F_n, F_{n−1}·F_n, …, M (right to left).
    let n = t.ops.len();
    let mut stages: Vec<(String, Vec<Vec<Scalar>>)> =
        vec![("I".into(), cg_core::foundations::identity(4))];
    for k in (0..n).rev() {
        let tail: Vec<Vec<Vec<Scalar>>> = t.ops[k..].iter().map(transform::Op::matrix).collect();
        let mut m = cg_core::foundations::identity(4);
        for fm in &tail {
            m = cg_core::foundations::mat_mul(&m, fm);
        }
        let label: Vec<String> = t.ops[k..].iter().map(transform::Op::label).collect();
        stages.push((label.join("·"), m));
    }
    let shapes: Vec<Vec<[f64; 2]>> = stages
        .iter()
        .map(|(_, m)| {
            HOUSE
                .iter()
                .map(|q| apply_xy(m, [q[0], q[1], 0.0, 1.0]))
                .collect()
        })
        .collect();
    let point = |v: &[Scalar]| [v.first().map_or(0.0, f), v.get(1).map_or(0.0, f)];
    // P itself, then the point after each factor, right to left.
    let mut path: Vec<[f64; 2]> = vec![start];
    path.extend(t.points.iter().map(|v| point(v)));
    let (mut lo, mut hi) = ([-1.0_f64, -1.0], [2.0_f64, 2.0]);
    for q in shapes.iter().flatten().chain(&path) {
        for k in 0..2 {
            lo[k] = lo[k].min(q[k]);
            hi[k] = hi[k].max(q[k]);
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
    let last = shapes.len().saturating_sub(1);
    for (i, (shape, (label, _))) in shapes.iter().zip(&stages).enumerate() {
        let px: Vec<[f32; 2]> = shape.iter().map(|q| view.to_px(*q)).collect();
        let (colour, alpha) = if i == last {
            (pal.chosen, 0.3)
        } else if i == 0 {
            (pal.accent, 0.15)
        } else {
            (pal.muted, 0.06)
        };
        p.fill_polygon(&px, with_alpha(colour, alpha));
        p.polyline(
            &px,
            true,
            colour,
            if i == last { 2.5 } else { 1.2 },
            (i != last && i != 0).then_some(4.0),
        );
        let top = px[3];
        p.label(
            [top[0], top[1] - 12.0 * p.ppp],
            label,
            pal.tag_in(colour, 11.0, 0.85),
            Align::Center,
        );
    }
    // The point after each factor, right to left, as a path.
    let pts: Vec<[f32; 2]> = path.iter().map(|q| view.to_px(*q)).collect();
    if pts.len() > 1 {
        p.polyline(&pts, false, pal.current, 1.5, Some(3.0));
    }
    for (k, q) in pts.iter().enumerate() {
        p.disc(*q, 4.0, pal.current);
        let name = if k + 1 == pts.len() {
            "P′".to_string()
        } else {
            format!("{}", k + 1)
        };
        p.text(
            [q[0] + 7.0 * p.ppp, q[1] + 12.0 * p.ppp],
            &name,
            11.0,
            pal.current,
            Align::Left,
        );
    }
    let reading = lang.pick(
        "right to left: the last factor acts first (dashed: after each factor)",
        "von rechts nach links: der letzte Faktor wirkt zuerst (gestrichelt: nach jedem Faktor)",
    );
    caption(p, reading, pal);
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
