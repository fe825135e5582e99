//! The polygon-clipping panel's canvas: the handles and their drag, the view, and the drawing
//! of the step (clip edges, the half-plane, the pair, the lists as polygons, the labels).

use super::lists::{display_exact, exact_approx};
use super::{ClipKind, ClipPolygonPanel, EditTarget, Handle, Phase, phase_of};
use crate::canvas::Tag;
use crate::canvas::geometry::{away, centroid};
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use crate::canvas::{
    geometry::{half_plane_in_rect, line_in_rect},
    grid::{fill_grid, snap, snap_step},
    labels::{Labels, badge},
    text::{f, show_point},
};
use crate::panels::shell::CanvasView;
use cg_core::clip::{ClipError, Orientation, Point, PolygonClip, ShCase, ShPair};
use cg_core::{Lang, Rational};

impl ClipPolygonPanel {
    pub(super) fn fit_bounds(&self) -> ([f64; 2], [f64; 2]) {
        let mut pts: Vec<[f64; 2]> = self.subject.iter().map(|p| p.each_ref().map(f)).collect();
        let region: Vec<[f64; 2]> = match self.kind {
            ClipKind::Window => {
                let w = self.window.each_ref().map(f);
                vec![[w[0], w[1]], [w[2], w[3]]]
            }
            ClipKind::Convex => self
                .clip_polygon
                .iter()
                .map(|p| p.each_ref().map(f))
                .collect(),
        };
        pts.extend(&region);
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in &pts {
            lo = [lo[0].min(p[0]), lo[1].min(p[1])];
            hi = [hi[0].max(p[0]), hi[1].max(p[1])];
        }
        if !lo[0].is_finite() {
            return ([-2.0, -2.0], [2.0, 2.0]);
        }
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-6);
        let pad = span * 0.12;
        ([lo[0] - pad, lo[1] - pad], [hi[0] + pad, hi[1] + pad])
    }

    /// The snapping step of canvas edits.
    pub(super) fn snap_of(&self) -> Rational {
        let (lo, hi) = self.bounds.unwrap_or_else(|| self.fit_bounds());
        snap_step((hi[0] - lo[0]).max(hi[1] - lo[1]) * 0.6)
    }

    pub(super) fn handles(&self) -> Vec<(Handle, [f64; 2])> {
        let mut out: Vec<(Handle, [f64; 2])> = Vec::new();
        match self.kind {
            ClipKind::Window => {
                let w = self.window.each_ref().map(f);
                for (i, c) in [[w[0], w[1]], [w[2], w[1]], [w[2], w[3]], [w[0], w[3]]]
                    .into_iter()
                    .enumerate()
                {
                    out.push((Handle::Corner(i), c));
                }
            }
            ClipKind::Convex => {
                for (i, q) in self.clip_polygon.iter().enumerate() {
                    out.push((Handle::Clip(i), q.each_ref().map(f)));
                }
            }
        }
        // The subject last: on a tie it wins.
        for (i, p) in self.subject.iter().enumerate() {
            out.push((Handle::Subject(i), p.each_ref().map(f)));
        }
        out
    }

    pub(super) fn move_handle(&mut self, h: Handle, to: Point) {
        match h {
            Handle::Subject(i) => {
                if let Some(p) = self.subject.get_mut(i) {
                    *p = to;
                }
            }
            Handle::Clip(i) => {
                if let Some(p) = self.clip_polygon.get_mut(i) {
                    *p = to;
                }
            }
            Handle::Corner(c) => {
                let (xi, yi) = match c {
                    0 => (0, 1),
                    1 => (2, 1),
                    2 => (2, 3),
                    _ => (0, 3),
                };
                self.window[xi] = to[0].clone();
                self.window[yi] = to[1].clone();
            }
        }
    }

    /// After an edit on the canvas: show the outcome.
    pub(super) fn edited(&mut self) {
        self.shell.show_outcome(&self.input());
    }

    pub(super) fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        // The controls may have changed the input during this frame: show its new run at the
        // step asked for.
        self.shell.memo.refresh(&self.input());
        let step = self.shell.pending_step.unwrap_or(step);
        let full = ui.available_rect_before_wrap();
        let strip_h = match (self.dragging, self.strip_h) {
            (Some(_), Some(h)) => h,
            // The canvas keeps its minimum height; the lists get the rest.
            _ => self
                .lists_height()
                .min(full.height() * 0.4)
                .min((full.height() - crate::panels::MIN_CANVAS.y).max(0.0)),
        };
        self.strip_h = Some(strip_h);
        let rect = egui::Rect::from_min_max(full.min, egui::pos2(full.max.x, full.max.y - strip_h));
        let strip = egui::Rect::from_min_max(egui::pos2(full.min.x, rect.max.y), full.max);
        let (response, ppp, size) = CanvasView::allocate(ui, rect);
        let (lo, hi) = self.bounds.unwrap_or_else(|| self.fit_bounds());
        self.bounds = Some((lo, hi));
        let view = match self.drag_view {
            Some((r0, v0)) if self.dragging.is_some() => {
                v0.offset_px((r0.min.x - rect.min.x) * ppp, (r0.min.y - rect.min.y) * ppp)
            }
            _ => View::fit(lo, hi, size, 36.0 * ppp, false),
        };
        let shown = CanvasView { rect, view, ppp };
        self.shell.last_view = Some(shown);
        let to_model = |pos: egui::Pos2| shown.model_from_ui(pos);
        let to_screen = |p: [f64; 2]| shown.ui_from_model(p);
        let handles = self.handles();
        let near = |pos: egui::Pos2| -> Option<Handle> {
            handles
                .iter()
                .map(|(h, p)| (*h, to_screen(*p).distance(pos)))
                .filter(|(_, d)| *d < 12.0)
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(h, _)| h)
        };
        let st = self.snap_of();
        let snapped = |pos: egui::Pos2| {
            let m = to_model(pos);
            [snap(m[0], st.clone()), snap(m[1], st.clone())]
        };
        if response.drag_started()
            && let Some(pos) = ui.input(|i| i.pointer.press_origin())
        {
            self.dragging = near(pos);
            self.drag_view = Some((rect, view));
        }
        if response.dragged()
            && let (Some(h), Some(pos)) = (self.dragging, response.interact_pointer_pos())
        {
            let before = self.input();
            self.move_handle(h, snapped(pos));
            if self.input() != before {
                self.edited();
            }
        }
        if response.drag_stopped() {
            self.dragging = None;
            self.drag_view = None;
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
            && near(pos).is_none()
        {
            let q = snapped(pos);
            let list = match (self.kind, self.edit) {
                (ClipKind::Convex, EditTarget::Clip) => &mut self.clip_polygon,
                _ => &mut self.subject,
            };
            if list.len() < Self::MAX_VERTICES {
                list.push(q);
            }
            self.edited();
        }
        if response.secondary_clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            match near(pos) {
                Some(Handle::Subject(i)) if i < self.subject.len() => {
                    self.subject.remove(i);
                    self.edited();
                }
                Some(Handle::Clip(i)) if i < self.clip_polygon.len() => {
                    self.clip_polygon.remove(i);
                    self.edited();
                }
                _ => {}
            }
        }
        let hover = ui.input(|i| i.pointer.hover_pos());
        let over_handle = hover.and_then(near).is_some();
        crate::canvas::edit_cursor(ui, &response, self.dragging.is_some(), over_handle);

        let dark = ui.visuals().dark_mode;
        let input = self.input();
        let key = hash_of(
            &(
                &input,
                self.edit,
                step,
                dark,
                lang,
                [view.x0, view.y_top, view.scale],
            ),
            71,
        );
        let run = self.shell.memo.ok_arc();
        let scene = Scene {
            run: run.as_deref(),
            subject: &self.subject,
            kind: self.kind,
            window: self.window.clone(),
            clip_polygon: &self.clip_polygon,
            edit: self.edit,
            step,
            lang,
            error: self.shell.memo.err(),
        };
        self.shell
            .canvas
            .show(ui, rect, key, |p| draw(p, &view, &scene, dark));

        if strip_h > 0.0 {
            ui.scope_builder(
                egui::UiBuilder::new().max_rect(strip.shrink2(egui::vec2(4.0, 2.0))),
                |ui| {
                    self.lists_ui(ui, step, lang);
                },
            );
        }
    }
}

/// What the canvas shows.
pub(super) struct Scene<'a> {
    run: Option<&'a PolygonClip>,
    subject: &'a [Point],
    kind: ClipKind,
    window: [Rational; 4],
    clip_polygon: &'a [Point],
    edit: EditTarget,
    step: usize,
    lang: Lang,
    /// Why the input is refused, to mark the offending vertices on the canvas.
    error: Option<&'a ClipError>,
}

pub(super) fn px_of(view: &View, pts: &[Point]) -> Vec<[f32; 2]> {
    pts.iter()
        .map(|p| view.to_px(p.each_ref().map(f)))
        .collect()
}

pub(super) fn case_text(pair: &ShPair<2>, lang: Lang) -> String {
    let on_edge = pair.vertex_on_edge;
    // By the course's rule the vertex on the edge is written once more, as I.
    let twice = match pair.case {
        ShCase::OutIn => pair.emitted.len() == 2,
        _ => !pair.emitted.is_empty(),
    };
    let name = match pair.case {
        ShCase::InIn => ("in → in", "innen → innen"),
        ShCase::OutIn => ("out → in", "außen → innen"),
        ShCase::InOut => ("in → out", "innen → außen"),
        ShCase::OutOut => ("out → out", "außen → außen"),
    };
    let out = match pair.case {
        ShCase::OutIn if on_edge && twice => (
            "E on the edge: output I = E, then E (course)",
            "E auf der Kante: I = E, dann E ausgeben (Kurs)",
        ),
        ShCase::InOut if on_edge && twice => (
            "S on the edge: output I = S again (course)",
            "S auf der Kante: I = S noch einmal ausgeben (Kurs)",
        ),
        ShCase::InIn => ("output E", "E ausgeben"),
        ShCase::OutIn if on_edge => (
            "E on the edge: output E once",
            "E auf der Kante: E einmal ausgeben",
        ),
        ShCase::OutIn => ("output I, E", "I, E ausgeben"),
        ShCase::InOut if on_edge => (
            "S on the edge: nothing new",
            "S auf der Kante: nichts Neues",
        ),
        ShCase::InOut => ("output I", "I ausgeben"),
        ShCase::OutOut => ("output nothing", "nichts ausgeben"),
    };
    format!("{}: {}", lang.pick(name.0, name.1), lang.pick(out.0, out.1))
}

pub(super) fn draw(p: &mut Painter, view: &View, sc: &Scene<'_>, dark: bool) {
    let pal = Palette::new(dark);
    let lang = sc.lang;
    let (vlo, vhi) = fill_grid(p, view, 0.0, &pal);
    let area = [0.0, 0.0, p.width(), p.height()];
    let mut labels = Labels::new(area);
    // Every handle first, so that no label covers one.
    for q in sc.subject.iter().chain(match sc.kind {
        ClipKind::Window => &[][..],
        ClipKind::Convex => sc.clip_polygon,
    }) {
        labels.reserve_point(view.to_px(q.each_ref().map(f)), 9.0 * p.ppp);
    }
    let run = sc.run;
    let phase = run.map_or(Phase::Setup, |r| phase_of(r, sc.step));
    let frame = run.and_then(|r| r.frames.get(sc.step)).copied();
    let stage = run.and_then(|r| frame.and_then(|fr| fr.stage).and_then(|s| r.stages.get(s)));
    let current_edge = match phase {
        Phase::Setup | Phase::Result | Phase::Empty => None,
        _ => stage.and_then(|st| run.and_then(|r| r.edges.get(st.edge))),
    };

    // The banner: edge, pair and case.
    let banner = match (phase, run) {
        (Phase::Setup, Some(r)) => Some(match (sc.kind, r.orientation) {
            (ClipKind::Window, _) => lang
                .pick(
                    "Window: the edges L, R, B, T are processed in this order",
                    "Fenster: die Kanten L, R, B, T werden in dieser Reihenfolge bearbeitet",
                )
                .to_string(),
            (_, Some(Orientation::Clockwise)) => lang
                .pick(
                    "Q is clockwise: outward normals n_i = (−Δy, Δx)",
                    "Q läuft im Uhrzeigersinn: Normalen nach außen n_i = (−Δy, Δx)",
                )
                .to_string(),
            _ => lang
                .pick(
                    "Q is counter-clockwise: outward normals n_i = (Δy, −Δx)",
                    "Q läuft gegen den Uhrzeigersinn: Normalen nach außen n_i = (Δy, −Δx)",
                )
                .to_string(),
        }),
        (Phase::StageStart, Some(r)) => stage.map(|st| {
            format!(
                "{} {}: {} {}",
                lang.pick("Clip edge", "Clip-Kante"),
                r.edges[st.edge].label,
                st.input.len(),
                lang.pick(
                    "vertices in the input list",
                    "Eckpunkte in der Eingabeliste"
                ),
            )
        }),
        (Phase::Pair(pi), Some(r)) => stage.and_then(|st| {
            st.pairs.get(pi).map(|pair| {
                format!(
                    "{} · {} {}/{} · {}",
                    r.edges[st.edge].label,
                    lang.pick("pair", "Paar"),
                    pi + 1,
                    st.pairs.len(),
                    case_text(pair, lang)
                )
            })
        }),
        (Phase::StageEnd, Some(r)) => stage.map(|st| {
            format!(
                "{} {}: {} {}",
                lang.pick("Output list of", "Ausgabeliste von"),
                r.edges[st.edge].label,
                st.output.len(),
                lang.pick("vertices", "Eckpunkte")
            )
        }),
        (Phase::Empty, _) => Some(
            lang.pick(
                "The list is empty: nothing is left",
                "Die Liste ist leer: nichts bleibt übrig",
            )
            .to_string(),
        ),
        (Phase::Result, Some(r)) => Some(if r.polygon.is_empty() {
            lang.pick("Nothing is left", "Nichts bleibt übrig")
                .to_string()
        } else {
            format!(
                "{}: {} {}, {} {}",
                lang.pick("Clipped polygon", "Geclipptes Polygon"),
                r.polygon.len(),
                lang.pick("vertices", "Eckpunkte"),
                lang.pick("area", "Fläche"),
                exact_approx(&r.area)
            )
        }),
        _ => None,
    };
    // The banner and the hint first, so that no label covers them.
    if let Some(b) = &banner {
        let w = p.text_width(b, 13.0);
        labels
            .taken
            .push([0.0, 0.0, w + 24.0 * p.ppp, 28.0 * p.ppp]);
        p.reserve_label([10.0 * p.ppp, 16.0 * p.ppp], b, 13.0, Align::Left);
    }
    let target = match (sc.kind, sc.edit) {
        (ClipKind::Convex, EditTarget::Clip) => format!("Q{}", sc.clip_polygon.len() + 1),
        _ => format!("P{}", sc.subject.len() + 1),
    };
    let hint = format!(
        "{} {target} · {} · {}",
        lang.pick("click: add", "Klick: neuer Punkt"),
        lang.pick("drag: move", "ziehen: verschieben"),
        lang.pick("right-click: delete", "Rechtsklick: löschen"),
    );
    let hint_w = p.text_width(&hint, 11.0);
    labels.taken.push([
        p.width() - hint_w - 16.0 * p.ppp,
        p.height() - 24.0 * p.ppp,
        p.width(),
        p.height(),
    ]);

    // The inside half-plane of the current edge.
    if let Some(e) = current_edge {
        let n = e.normal.each_ref().map(f);
        let q = e.segment[0].each_ref().map(f);
        // wec(P) = −n·(P − Q) ≥ 0.
        let a = [-n[0], -n[1]];
        let c = n[0] * q[0] + n[1] * q[1];
        let inside = half_plane_in_rect(vlo, vhi, a, c);
        let px: Vec<[f32; 2]> = inside.iter().map(|m| view.to_px(*m)).collect();
        if px.len() >= 3 {
            p.fill_polygon(&px, with_alpha(pal.chosen, 0.09));
        }
        if let Some([l0, l1]) = line_in_rect(vlo, vhi, a, c) {
            p.line(
                view.to_px(l0),
                view.to_px(l1),
                with_alpha(pal.current, 0.55),
                1.5,
                Some(5.0),
            );
        }
    }

    // The clip region.
    let region_px: Vec<[f32; 2]> = match sc.kind {
        ClipKind::Window => {
            let w = sc.window.each_ref().map(f);
            [[w[0], w[1]], [w[2], w[1]], [w[2], w[3]], [w[0], w[3]]]
                .iter()
                .map(|m| view.to_px(*m))
                .collect()
        }
        ClipKind::Convex => px_of(view, sc.clip_polygon),
    };
    if region_px.len() >= 3 {
        p.fill_polygon(&region_px, with_alpha(pal.accent, 0.07));
    }
    if region_px.len() >= 2 {
        p.polyline(&region_px, true, pal.accent, 2.0, None);
    }
    let region_c = centroid(&region_px);

    // The subject polygon as given.
    let subject_px = px_of(view, sc.subject);
    let later = !matches!(phase, Phase::Setup) && frame.and_then(|fr| fr.stage).unwrap_or(0) > 0
        || phase == Phase::Result;
    if subject_px.len() >= 2 {
        if later {
            p.polyline(
                &subject_px,
                true,
                with_alpha(pal.muted, 0.8),
                1.2,
                Some(5.0),
            );
        } else {
            if subject_px.len() >= 3 {
                p.fill_polygon(&subject_px, with_alpha(pal.handle, 0.05));
            }
            p.polyline(&subject_px, true, with_alpha(pal.handle, 0.85), 1.6, None);
        }
    }

    // The stage's input list (from the second edge on it differs from P).
    if let (Some(st), true) = (stage, later && phase != Phase::Result) {
        let input_px = px_of(view, &st.input);
        if input_px.len() >= 2 {
            p.polyline(&input_px, true, with_alpha(pal.handle, 0.85), 1.6, None);
        }
    }

    // The output list so far.
    let emitted: Vec<Point> = match (phase, stage) {
        (Phase::Result, _) => Vec::new(),
        (_, Some(st)) => {
            let k = frame.map_or(0, |fr| fr.emitted).min(st.output.len());
            st.output[..k].to_vec()
        }
        _ => Vec::new(),
    };
    let out_px = px_of(view, &emitted);
    let stage_done = matches!(phase, Phase::StageEnd);
    if out_px.len() >= 2 {
        if stage_done && out_px.len() >= 3 {
            p.fill_polygon(&out_px, with_alpha(pal.chosen, 0.16));
        }
        p.polyline(&out_px, stage_done, pal.chosen, 3.2, None);
    }

    // The clipped polygon.
    if let (Phase::Result, Some(r)) = (phase, run) {
        let poly = px_of(view, &r.polygon);
        if poly.len() >= 3 {
            p.fill_polygon(&poly, with_alpha(pal.chosen, 0.32));
            p.polyline(&poly, true, pal.chosen, 3.2, None);
        }
    }

    // Edge names and outward normals.
    if let Some(r) = run {
        for (i, e) in r.edges.iter().enumerate() {
            let a = view.to_px(e.segment[0].each_ref().map(f));
            let b = view.to_px(e.segment[1].each_ref().map(f));
            let mid = [f32::midpoint(a[0], b[0]), f32::midpoint(a[1], b[1])];
            let n = e.normal.each_ref().map(f);
            // Screen y points down.
            let (nx, ny) = (n[0] as f32, -(n[1] as f32));
            let len = nx.hypot(ny).max(1e-6);
            let is_current = current_edge.is_some_and(|c| std::ptr::eq(c, e));
            let tip = [
                mid[0] + nx / len * 30.0 * p.ppp,
                mid[1] + ny / len * 30.0 * p.ppp,
            ];
            if is_current {
                p.line(a, b, pal.current, 4.5, None);
                // The outward normal, a little off the middle (the pair's arrow may cross there).
                let at = [a[0] + (b[0] - a[0]) * 0.72, a[1] + (b[1] - a[1]) * 0.72];
                let to = [
                    at[0] + nx / len * 30.0 * p.ppp,
                    at[1] + ny / len * 30.0 * p.ppp,
                ];
                p.arrow(at, to, pal.accent, 2.0);
                labels.put(
                    p,
                    [
                        to[0] + nx / len * 9.0 * p.ppp,
                        to[1] + ny / len * 9.0 * p.ppp,
                    ],
                    "n",
                    pal.tag_in(pal.accent, 11.0, 0.8),
                    Align::Center,
                );
            } else if sc.kind == ClipKind::Convex {
                p.arrow(mid, tip, with_alpha(pal.accent, 0.45), 1.2);
            }
            if is_current {
                // At the top (or right) end of the extended edge, clear of the polygons.
                let n = e.normal.each_ref().map(f);
                let q = e.segment[0].each_ref().map(f);
                let ends = line_in_rect(vlo, vhi, [-n[0], -n[1]], n[0] * q[0] + n[1] * q[1]);
                let pos = ends.map_or(tip, |[l0, l1]| {
                    let (a, b) = if (l0[1], l0[0]) >= (l1[1], l1[0]) {
                        (l0, l1)
                    } else {
                        (l1, l0)
                    };
                    let (a, b) = (view.to_px(a), view.to_px(b));
                    let d = (b[0] - a[0]).hypot(b[1] - a[1]).max(1.0);
                    let k = 30.0 * p.ppp / d;
                    [a[0] + (b[0] - a[0]) * k, a[1] + (b[1] - a[1]) * k]
                });
                labels.put(
                    p,
                    pos,
                    &format!("{}. {}: wec = {}", i + 1, e.label, e.formula),
                    Tag::new(12.5, pal.text, with_alpha(pal.current, 0.5)),
                    Align::Center,
                );
            } else {
                // The processing order; the window's edges also by name.
                let name = match sc.kind {
                    ClipKind::Window => format!("{}. {}", i + 1, e.label),
                    ClipKind::Convex => format!("{}", i + 1),
                };
                let lpos = [
                    mid[0] + nx / len * 42.0 * p.ppp,
                    mid[1] + ny / len * 42.0 * p.ppp,
                ];
                labels.put(
                    p,
                    lpos,
                    &name,
                    pal.tag_in(pal.accent, 11.0, 0.8),
                    Align::Center,
                );
            }
        }
    }

    // The pair (S, E), its intersection I.
    if let (Phase::Pair(pi), Some(st)) = (phase, stage)
        && let Some(pair) = st.pairs.get(pi)
    {
        let s = view.to_px(pair.s.each_ref().map(f));
        let e = view.to_px(pair.e.each_ref().map(f));
        p.arrow(s, e, with_alpha(pal.current, 0.9), 2.5);
        for (name, at, w) in [("S", s, pair.wec_s.clone()), ("E", e, pair.wec_e.clone())] {
            let inside = w >= Rational::ZERO;
            p.circle(at, 9.0, pal.current, 2.5);
            labels.reserve_point(at, 10.0 * p.ppp);
            let txt = format!(
                "{name}  wec = {} ({})",
                display_exact(w),
                if inside {
                    lang.pick("in", "innen")
                } else {
                    lang.pick("out", "außen")
                }
            );
            let off = if name == "S" { -20.0 } else { 20.0 };
            labels.put(
                p,
                [at[0] + 12.0 * p.ppp, at[1] + off * p.ppp],
                &txt,
                pal.tag(12.0, 0.9),
                Align::Left,
            );
        }
        if let (Some(i_pt), Some(alpha)) = (pair.intersection.clone(), pair.alpha.clone()) {
            let at = view.to_px(i_pt.each_ref().map(f));
            p.circle(at, 7.0, pal.current, 2.5);
            p.disc(at, 3.5, pal.current);
            labels.reserve_point(at, 9.0 * p.ppp);
            labels.put(
                p,
                [at[0] - 12.0 * p.ppp, at[1] - 18.0 * p.ppp],
                &format!("I = {}, α = {}", show_point(&i_pt), display_exact(alpha)),
                Tag::new(12.0, pal.text, with_alpha(pal.current, 0.3)),
                Align::Right,
            );
        }
    }

    // A refused clip polygon: the vertex outside the line of an edge, or the repeated vertex.
    if sc.kind == ClipKind::Convex {
        let q = |i: usize| {
            sc.clip_polygon
                .get(i.wrapping_sub(1))
                .map(|p| p.each_ref().map(f))
        };
        match sc.error {
            Some(ClipError::NotConvex {
                vertex,
                edge_from,
                edge_to,
            }) => {
                if let (Some(a), Some(b), Some(v)) = (q(*edge_from), q(*edge_to), q(*vertex)) {
                    // The line through the edge: a · P + c = 0 with a ⟂ (b − a).
                    let n = [b[1] - a[1], a[0] - b[0]];
                    let c = -(n[0] * a[0] + n[1] * a[1]);
                    if let Some([l0, l1]) = line_in_rect(vlo, vhi, n, c) {
                        p.line(view.to_px(l0), view.to_px(l1), pal.ideal, 1.5, Some(5.0));
                    }
                    p.line(view.to_px(a), view.to_px(b), pal.ideal, 3.5, None);
                    let at = view.to_px(v);
                    p.circle(at, 11.0, pal.ideal, 2.5);
                    labels.put(
                        p,
                        [at[0] + 16.0 * p.ppp, at[1] + 16.0 * p.ppp],
                        &format!(
                            "Q{vertex} {} Q{edge_from}Q{edge_to}",
                            lang.pick("outside the line of", "außerhalb der Geraden durch")
                        ),
                        pal.tag_in(pal.ideal, 11.5, 0.9),
                        Align::Left,
                    );
                }
            }
            Some(ClipError::RepeatedClipVertex { first, .. }) => {
                if let Some(v) = q(*first) {
                    p.circle(view.to_px(v), 11.0, pal.ideal, 2.5);
                }
            }
            Some(ClipError::CollinearClipPolygon) => {
                p.polyline(&region_px, true, pal.ideal, 2.5, Some(5.0));
            }
            _ => {}
        }
    }

    // Handles: the clip region's, then the subject's.
    match sc.kind {
        ClipKind::Window => {
            let w = &sc.window;
            let corners = [
                [w[0].clone(), w[1].clone()],
                [w[2].clone(), w[1].clone()],
                [w[2].clone(), w[3].clone()],
                [w[0].clone(), w[3].clone()],
            ];
            for (i, c) in corners.iter().enumerate() {
                let at = view.to_px(c.each_ref().map(f));
                p.rect(
                    [at[0] - 4.0 * p.ppp, at[1] - 4.0 * p.ppp],
                    [at[0] + 4.0 * p.ppp, at[1] + 4.0 * p.ppp],
                    pal.accent,
                );
                labels.reserve_point(at, 7.0 * p.ppp);
                if i % 2 == 0 {
                    let pos = away(at, region_c, 18.0 * p.ppp);
                    labels.put(
                        p,
                        pos,
                        &show_point(c),
                        pal.tag_in(pal.accent, 11.0, 0.85),
                        Align::Center,
                    );
                }
            }
        }
        ClipKind::Convex => {
            for (i, at) in region_px.iter().enumerate() {
                let editing = sc.edit == EditTarget::Clip;
                p.disc(*at, 4.5, pal.accent);
                if editing {
                    p.circle(*at, 8.0, pal.accent, 1.5);
                }
                labels.reserve_point(*at, 8.0 * p.ppp);
                labels.put(
                    p,
                    away(*at, region_c, 17.0 * p.ppp),
                    &format!("Q{}", i + 1),
                    pal.tag_in(pal.accent, 12.0, 0.85),
                    Align::Center,
                );
            }
        }
    }
    let subject_c = centroid(&subject_px);
    for (i, at) in subject_px.iter().enumerate() {
        p.disc(*at, 4.0, pal.handle);
        p.circle(*at, 7.5, pal.handle, 1.8);
        labels.reserve_point(*at, 8.0 * p.ppp);
        labels.put(
            p,
            away(*at, subject_c, 18.0 * p.ppp),
            &format!("P{}", i + 1),
            pal.tag(12.0, 0.85),
            Align::Center,
        );
    }

    // The output list's numbering (and the clipped polygon's).
    let numbered: Vec<[f32; 2]> = match (phase, run) {
        (Phase::Result, Some(r)) => px_of(view, &r.polygon),
        _ => out_px.clone(),
    };
    let fg = Palette::new(false).bg;
    for (i, at) in numbered.iter().enumerate() {
        let pos = [at[0] + 11.0 * p.ppp, at[1] + 11.0 * p.ppp];
        badge(p, pos, i + 1, pal.chosen, fg);
    }

    if let Some(b) = banner {
        let color = if phase == Phase::Result {
            with_alpha(pal.chosen, 0.25)
        } else {
            with_alpha(pal.current, 0.28)
        };
        p.label(
            [10.0 * p.ppp, 16.0 * p.ppp],
            &b,
            Tag::new(13.0, pal.text, color),
            Align::Left,
        );
    }
    p.text(
        [p.width() - 8.0 * p.ppp, p.height() - 12.0 * p.ppp],
        &hint,
        11.0,
        pal.muted,
        Align::Right,
    );
}
