//! Panel 1.1: vectors and planes. The vector calculator, the three forms of a plane and the
//! change of basis, each stepped as on paper, with the vectors drawn in a 3D view that the
//! student turns by dragging.

use super::preset_picker;
use super::shell::{CanvasView, Shell, SteppedPanel, algorithms, mode_topics, shell_regions};
use crate::canvas::space::{Orbit, Space};
use crate::canvas::{Painter, Palette, hash_of};
use crate::widgets::controls::{radios, titled_radios, vector_row};
use crate::widgets::number::rational_edit;
use cg_core::foundations::Scalar;
use cg_core::foundations::basis::{self, Basis, BasisError, BasisInput};
use cg_core::foundations::plane::{self, Plane, PlaneError, PlaneInput};
use cg_core::foundations::vector::{
    self, VectorError, VectorInput, VectorOp, VectorResult, VectorValue,
};
use cg_core::trainer::Topic;
use cg_core::{Lang, Rational};
use glam::DVec3;
use serde::{Deserialize, Serialize};

algorithms! {
    /// The vector calculator, the plane forms and the change of basis of the core.
    VectorsAlgo: VectorsTask => VectorsRun(VectorsOut), VectorsError, mode VectorsMode {
        /// The vector calculator.
        Vector ("Vectors", "Vektoren"),
            (VectorInput) => VectorResult, VectorError: vector::vector;
        /// The forms of a plane.
        Plane ("Plane", "Ebene"),
            (PlaneInput) => Plane, PlaneError: plane::plane;
        /// The change of basis.
        Basis ("Change of basis", "Basiswechsel"),
            (BasisInput) => Basis, BasisError: basis::basis;
    }
}

/// The vectors-and-planes panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct VectorsPanel {
    /// What is computed.
    pub mode: VectorsMode,
    /// The calculator's operation and vectors.
    pub vector: VectorInput,
    /// The plane in the form it was entered.
    pub plane: PlaneInput,
    /// The two bases.
    pub basis: BasisInput,
    /// Where the 3D view looks from.
    pub orbit: Orbit,
    /// Show the bracket pitfall of the cross product with a third vector w.
    pub pitfall: bool,
    /// The third vector of the pitfall.
    pub pitfall_w: Vec<Rational>,
    /// Player, run, canvas.
    #[serde(flatten)]
    pub shell: Shell<VectorsAlgo>,
}

impl Default for VectorsPanel {
    fn default() -> Self {
        let first = vector::presets().into_iter().next().map(|(_, i)| i);
        Self {
            mode: VectorsMode::Vector,
            vector: first.unwrap_or_default(),
            plane: PlaneInput::default(),
            basis: BasisInput::default(),
            orbit: Orbit::default(),
            pitfall: false,
            pitfall_w: [0, 1, 0].map(Rational::int).to_vec(),
            shell: Shell::default(),
        }
    }
}

/// The components a vector of the panel has (2 or 3).
fn dims_of(v: Option<&Vec<Rational>>) -> usize {
    v.map_or(3, |v| if v.len() == 2 { 2 } else { 3 })
}

/// `v` with exactly `n` components (new ones 0).
fn sized(v: &mut Vec<Rational>, n: usize) {
    v.resize(n, Rational::ZERO);
}

fn vec3(v: &[Scalar]) -> DVec3 {
    let c = |i: usize| v.get(i).map_or(0.0, Scalar::to_f64);
    DVec3::new(c(0), c(1), c(2))
}

fn vec3_exact(v: &[Rational]) -> DVec3 {
    let c = |i: usize| v.get(i).map_or(0.0, Rational::to_f64);
    DVec3::new(c(0), c(1), c(2))
}

impl VectorsPanel {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.vertical(|ui| self.controls_column(ui, lang));
    }

    fn controls_column(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.horizontal_wrapped(|ui| {
            radios(ui, &mut self.mode, VectorsMode::CHOICES, lang);
            ui.separator();
            self.presets_ui(ui, lang);
        });
        match self.mode {
            VectorsMode::Vector => self.vector_ui(ui, lang),
            VectorsMode::Plane => self.plane_ui(ui, lang),
            VectorsMode::Basis => self.basis_ui(ui, lang),
        }
    }

    fn presets_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let (v, p, b) = (&mut self.vector, &mut self.plane, &mut self.basis);
        match self.mode {
            VectorsMode::Vector => preset_picker(ui, "vectors-v", &vector::presets(), v, lang),
            VectorsMode::Plane => preset_picker(ui, "vectors-p", &plane::presets(), p, lang),
            VectorsMode::Basis => preset_picker(ui, "vectors-b", &basis::presets(), b, lang),
        };
    }

    fn vector_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let input = &mut self.vector;
        let mut dims = dims_of(input.u.as_ref().or(input.v.as_ref()));
        ui.horizontal_wrapped(|ui| {
            let ops = [
                (VectorOp::Dot, ("u·v", "u·v")),
                (VectorOp::Cross, ("u×v", "u×v")),
                (VectorOp::Angle, ("angle", "Winkel")),
                (VectorOp::Area, ("area |u×v|", "Fläche |u×v|")),
                (VectorOp::Norm, ("|u|", "|u|")),
                (VectorOp::Normalize, ("u/|u|", "u/|u|")),
                (VectorOp::Project, ("projection", "Projektion")),
                (VectorOp::Reflect, ("reflection", "Spiegelung")),
                (VectorOp::Independent, ("independent?", "unabhängig?")),
            ];
            titled_radios(ui, ("Operation", "Operation"), &mut input.op, &ops, lang);
            ui.separator();
            let dim_choices = [(2, ("2D", "2D")), (3, ("3D", "3D"))];
            radios(ui, &mut dims, &dim_choices, lang);
        });
        let names = input.op.operands();
        ui.horizontal_wrapped(|ui| {
            for name in names {
                let slot = match *name {
                    "u" => &mut input.u,
                    "v" => &mut input.v,
                    "w" => &mut input.w,
                    _ => &mut input.n,
                };
                let v = slot.get_or_insert_with(Vec::new);
                sized(v, dims);
                vector_row(ui, name, egui::Id::unique(("vectors-v", *name)), v, lang);
                ui.add_space(10.0);
            }
        });
        if input.op == VectorOp::Cross && dims == 3 {
            self.pitfall_ui(ui, lang);
        }
        let input = &mut self.vector;
        // Operands the operation does not take are dropped, so the input says what is used.
        for (name, slot) in [
            ("u", &mut input.u),
            ("v", &mut input.v),
            ("w", &mut input.w),
            ("n", &mut input.n),
        ] {
            if !names.contains(&name) {
                *slot = None;
            } else if let Some(v) = slot {
                sized(v, dims);
            }
        }
    }

    /// The pitfall "(u×v)×w = u×(v×w) iff u = w": both brackets for a w of the student's,
    /// and their difference, which is always (w×u)×v.
    fn pitfall_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.horizontal_wrapped(|ui| {
            let label = (
                "pitfall: (u×v)×w against u×(v×w)",
                "Falle: (u×v)×w gegen u×(v×w)",
            );
            crate::widgets::controls::checkboxes(ui, &mut [(&mut self.pitfall, label)], lang);
            if !self.pitfall {
                return;
            }
            self.pitfall_w.resize(3, Rational::ZERO);
            vector_row(
                ui,
                "w",
                egui::Id::unique("vectors-pitfall-w"),
                &mut self.pitfall_w,
                lang,
            );
            let three = |v: Option<&Vec<Rational>>| -> Option<[Rational; 3]> {
                let v = v?;
                Some([v.first()?.clone(), v.get(1)?.clone(), v.get(2)?.clone()])
            };
            let (Some(u), Some(v), Some(w)) = (
                three(self.vector.u.as_ref()),
                three(self.vector.v.as_ref()),
                three(Some(&self.pitfall_w)),
            ) else {
                return;
            };
            let r = vector::cross_pitfall(&u, &v, &w);
            let show = |x: &[Scalar]| cg_core::foundations::vec_text(x);
            let same = r.left == r.right;
            ui.label(format!(
                "(u×v)×w = {}   u×(v×w) = {}   {} = (w×u)×v = {}",
                show(&r.left),
                show(&r.right),
                lang.pick("difference", "Differenz"),
                show(&r.difference),
            ));
            let verdict = if same {
                lang.pick("equal here", "hier gleich")
            } else {
                lang.pick(
                    "not equal: the brackets matter (equal only if u ∥ w, or v ⊥ u and v ⊥ w)",
                    "ungleich: die Klammern zählen (gleich nur, wenn u ∥ w oder v ⊥ u und v ⊥ w)",
                )
            };
            ui.weak(verdict);
        });
    }

    fn plane_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        #[derive(Clone, Copy, PartialEq)]
        enum Form {
            Parametric,
            PointNormal,
            NormalDistance,
        }
        let mut form = match self.plane {
            PlaneInput::Parametric { .. } => Form::Parametric,
            PlaneInput::PointNormal { .. } => Form::PointNormal,
            PlaneInput::NormalDistance { .. } => Form::NormalDistance,
        };
        ui.horizontal_wrapped(|ui| {
            let forms = [
                (Form::Parametric, ("p + λ₁r₁ + λ₂r₂", "p + λ₁r₁ + λ₂r₂")),
                (Form::PointNormal, ("n·(x − p) = 0", "n·(x − p) = 0")),
                (Form::NormalDistance, ("n·x = d", "n·x = d")),
            ];
            titled_radios(ui, ("Given", "Gegeben"), &mut form, &forms, lang);
        });
        let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
        let changed_form = match (&self.plane, form) {
            (PlaneInput::Parametric { .. }, Form::Parametric)
            | (PlaneInput::PointNormal { .. }, Form::PointNormal)
            | (PlaneInput::NormalDistance { .. }, Form::NormalDistance) => None,
            (_, Form::Parametric) => Some(PlaneInput::default()),
            (_, Form::PointNormal) => Some(PlaneInput::PointNormal {
                point: v([1, 0, 0]),
                normal: v([1, 0, 0]),
            }),
            (_, Form::NormalDistance) => Some(PlaneInput::NormalDistance {
                normal: v([0, 0, 1]),
                d: Rational::int(2),
            }),
        };
        if let Some(p) = changed_form {
            self.plane = p;
        }
        ui.horizontal_wrapped(|ui| {
            let row = |ui: &mut egui::Ui, name: &str, v: &mut Vec<Rational>| {
                sized(v, 3);
                let id = egui::Id::unique(("vectors-plane", name.to_string()));
                vector_row(ui, name, id, v, lang);
                ui.add_space(10.0);
            };
            match &mut self.plane {
                PlaneInput::Parametric { point, r1, r2 } => {
                    row(ui, "p", point);
                    row(ui, "r₁", r1);
                    row(ui, "r₂", r2);
                }
                PlaneInput::PointNormal { point, normal } => {
                    row(ui, "p", point);
                    row(ui, "n", normal);
                }
                PlaneInput::NormalDistance { normal, d } => {
                    row(ui, "n", normal);
                    rational_edit(ui, egui::Id::unique("vectors-plane-d"), d, "d", lang);
                }
            }
        });
    }

    fn basis_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let b = &mut self.basis;
        let mut dims = if b.from.len() == 2 { 2 } else { 3 };
        ui.horizontal_wrapped(|ui| {
            ui.label(lang.pick(
                "B written in the standard basis, B′ likewise:",
                "B in der Standardbasis, B′ ebenso:",
            ));
            let dim_choices = [(2, ("2D", "2D")), (3, ("3D", "3D"))];
            radios(ui, &mut dims, &dim_choices, lang);
        });
        for (prime, vectors) in [("", &mut b.from), ("′", &mut b.to)] {
            vectors.resize_with(dims, Vec::new);
            for (k, v) in vectors.iter_mut().enumerate() {
                if v.is_empty() {
                    v.resize(dims, Rational::ZERO);
                    if let Some(c) = v.get_mut(k) {
                        *c = Rational::ONE;
                    }
                }
                sized(v, dims);
            }
            ui.horizontal_wrapped(|ui| {
                for (k, v) in vectors.iter_mut().enumerate() {
                    let name = format!("b{prime}{}", crate::canvas::text::subscript(k + 1));
                    let id = egui::Id::unique(("vectors-basis", prime, k));
                    vector_row(ui, &name, id, v, lang);
                    ui.add_space(10.0);
                }
            });
        }
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let (response, ppp, size) = CanvasView::allocate(ui, rect);
        if response.dragged() {
            self.orbit.drag(response.drag_delta());
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
        } else if response.hovered() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
        }
        let dark = ui.visuals().dark_mode;
        let (run, done, run_id) = self.shell.drawn(step);
        let task = self.task();
        let orbit = self.orbit;
        let key = hash_of(
            &(format!("{task:?}"), orbit, done, dark, lang, run_id),
            ppp.to_bits().into(),
        );
        self.shell.canvas.show(ui, rect, key, |p| {
            draw(p, &task, run.as_deref(), done, orbit, size, dark, lang);
        });
    }

    /// The computation of the current mode.
    fn task(&self) -> VectorsTask {
        match self.mode {
            VectorsMode::Vector => VectorsTask::Vector(self.vector.clone()),
            VectorsMode::Plane => VectorsTask::Plane(self.plane.clone()),
            VectorsMode::Basis => VectorsTask::Basis(self.basis.clone()),
        }
    }

    /// Bounds a saved state to what the controls produce; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        let limit = cg_core::clip::MAX_COORD;
        let vectors = [
            &mut self.vector.u,
            &mut self.vector.v,
            &mut self.vector.w,
            &mut self.vector.n,
        ];
        for v in vectors.into_iter().flatten() {
            if v.len() > 3 {
                v.truncate(3);
                changed.push("vector");
            }
            super::bounds::rationals(v.iter_mut(), limit, "vector", &mut changed);
        }
        for list in [&mut self.basis.from, &mut self.basis.to] {
            if list.len() > 3 {
                list.truncate(3);
                changed.push("basis");
            }
            for v in list.iter_mut() {
                v.truncate(3);
                super::bounds::rationals(v.iter_mut(), limit, "basis", &mut changed);
            }
        }
        let plane: Vec<&mut Vec<Rational>> = match &mut self.plane {
            PlaneInput::Parametric { point, r1, r2 } => vec![point, r1, r2],
            PlaneInput::PointNormal { point, normal } => vec![point, normal],
            PlaneInput::NormalDistance { normal, .. } => vec![normal],
        };
        for v in plane {
            v.truncate(3);
            super::bounds::rationals(v.iter_mut(), limit, "plane", &mut changed);
        }
        if let PlaneInput::NormalDistance { d, .. } = &mut self.plane {
            super::bounds::rationals(std::iter::once(d), limit, "plane", &mut changed);
        }
        if !(self.orbit.yaw.is_finite() && self.orbit.pitch.abs() <= 1.5) {
            self.orbit = Orbit::default();
            changed.push("orbit");
        }
        changed.dedup();
        changed
    }
}

impl SteppedPanel for VectorsPanel {
    shell_regions!(VectorsPanel, VectorsAlgo, Vectors, "vectors");

    mode_topics!(VectorsMode::Vector => Topic::Vector, VectorsMode::Plane => Topic::Plane, VectorsMode::Basis => Topic::Basis);

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        use super::practice::load_exact;
        let mode = match self.topic() {
            Some(Topic::Vector) => {
                load_exact(&mut self.vector, input).then_some(VectorsMode::Vector)
            }
            Some(Topic::Plane) => load_exact(&mut self.plane, input).then_some(VectorsMode::Plane),
            Some(Topic::Basis) => load_exact(&mut self.basis, input).then_some(VectorsMode::Basis),
            _ => None,
        };
        mode.map(|m| self.mode = m).is_some()
    }
}

#[allow(clippy::too_many_arguments)]
fn draw(
    p: &mut Painter,
    task: &VectorsTask,
    run: Option<&VectorsRun>,
    done: bool,
    orbit: Orbit,
    size: [f32; 2],
    dark: bool,
    lang: Lang,
) {
    let pal = Palette::new(dark);
    // What to draw: arrows from the origin (or a point), and polygons.
    let mut arrows: Vec<(DVec3, DVec3, tiny_skia::Color, String)> = Vec::new();
    let mut patches: Vec<(Vec<DVec3>, tiny_skia::Color)> = Vec::new();
    let o = DVec3::ZERO;
    match task {
        VectorsTask::Vector(i) => {
            let colours = [pal.accent, pal.candidate, pal.ideal, pal.ideal];
            for ((name, v), colour) in [("u", &i.u), ("v", &i.v), ("w", &i.w), ("n", &i.n)]
                .into_iter()
                .zip(colours)
            {
                if let Some(v) = v {
                    arrows.push((o, vec3_exact(v), colour, name.to_string()));
                }
            }
            if let (VectorOp::Cross | VectorOp::Area, Some(u), Some(v)) = (i.op, &i.u, &i.v) {
                let (u, v) = (vec3_exact(u), vec3_exact(v));
                patches.push((vec![o, u, u + v, v], pal.accent));
            }
            if done
                && let Some(VectorsOut::Vector(r)) = run.map(|r| &r.out)
                && let VectorValue::Vector(x) = &r.value
            {
                {
                    let name = match i.op {
                        VectorOp::Cross => "u×v",
                        VectorOp::Normalize => "û",
                        VectorOp::Project => "(v·n̂)n̂",
                        VectorOp::Reflect => "r",
                        _ => "",
                    };
                    arrows.push((o, vec3(x), pal.chosen, name.to_string()));
                }
            }
        }
        VectorsTask::Plane(_) | VectorsTask::Basis(_) => {}
    }
    let mut extent: f64 = 1.0;
    if let Some(VectorsOut::Plane(pl)) = run.map(|r| &r.out) {
        let point = vec3(&pl.point);
        let [r1, r2] = [vec3(&pl.directions[0]), vec3(&pl.directions[1])];
        let s = (r1.length().max(r2.length())).max(1e-9);
        let k = (point.length().max(1.0) * 1.2) / s;
        let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .map(|(a, b)| point + r1 * (a * k) + r2 * (b * k))
            .to_vec();
        patches.push((corners, pal.candidate));
        arrows.push((o, point, pal.accent, "p".into()));
        arrows.push((point, point + r1, pal.ideal, "r₁".into()));
        arrows.push((point, point + r2, pal.ideal, "r₂".into()));
        if done {
            let n = vec3(&pl.unit_normal);
            arrows.push((point, point + n, pal.chosen, "n̂".into()));
            // The distance d along n̂ from the origin: the foot of the perpendicular.
            let foot = n * pl.d.to_f64();
            arrows.push((o, foot, pal.current, "d·n̂".into()));
        }
    }
    if let VectorsTask::Basis(b) = task {
        for (vectors, colour, prime) in [(&b.from, pal.accent, ""), (&b.to, pal.candidate, "′")] {
            for (k, v) in vectors.iter().enumerate() {
                let name = format!("b{prime}{}", crate::canvas::text::subscript(k + 1));
                arrows.push((o, vec3_exact(v), colour, name));
            }
        }
    }
    for (a, b, _, _) in &arrows {
        extent = extent.max(a.length()).max(b.length());
    }
    for (pts, _) in &patches {
        for q in pts {
            extent = extent.max(q.length());
        }
    }
    let Some(space) = Space::new(orbit, extent, size) else {
        return;
    };
    space.axes(p, extent * 1.15, &pal);
    for (pts, colour) in &patches {
        space.polygon(p, pts, *colour, 0.18);
    }
    for (a, b, colour, name) in &arrows {
        space.arrow(p, (*a, *b), *colour, name, &pal);
    }
    let hint = lang.pick("drag to turn the view", "Ziehen dreht die Ansicht");
    p.text(
        [10.0 * p.ppp, p.height() - 12.0 * p.ppp],
        hint,
        11.0,
        pal.muted,
        crate::canvas::Align::Left,
    );
}
