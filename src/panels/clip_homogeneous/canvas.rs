//! The homogeneous-clipping panel's canvas: the wedge −w ≤ x ≤ w in the x–w plane (or y–w,
//! z–w) with the primitive and its clipping, and the NDC square after the divide.

use super::controls::display_exact;
use super::{ClipHomogeneousPanel, planes_of};
use crate::canvas::Tag;
use crate::canvas::geometry::{away, centroid};
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use crate::canvas::{
    grid::{fill_grid, grid, nice_step},
    labels::{Labels, badge, number_list},
    text::f,
};
use cg_core::clip::{HomogeneousClip, Point4};
use cg_core::{Lang, Rational};

impl ClipHomogeneousPanel {
    pub(super) fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        // The controls may have changed the input during this frame: show its new run at the
        // step asked for.
        self.shell.memo.refresh(&self.input());
        let step = self.shell.pending_step.unwrap_or(step);
        let full = ui.available_rect_before_wrap();
        let n = self.names().len() as f32;
        let strip_h = if self.run().is_some() {
            // The canvas keeps its minimum height; the table gets the rest.
            (34.0 + 21.0 * (n + 2.0))
                .min(full.height() * 0.4)
                .min((full.height() - crate::panels::MIN_CANVAS.y).max(0.0))
        } else {
            0.0
        };
        let rect = egui::Rect::from_min_max(full.min, egui::pos2(full.max.x, full.max.y - strip_h));
        let strip = egui::Rect::from_min_max(egui::pos2(full.min.x, rect.max.y), full.max);
        ui.allocate_rect(rect, egui::Sense::hover());
        let dark = ui.visuals().dark_mode;
        let axis = self.shown_axis(step);
        let input = self.input();
        let key = hash_of(&(&input, step, axis, dark, lang), 83);
        let run = self.shell.memo.ok_arc();
        let scene = Scene {
            run: run.as_deref(),
            vertices: &self.vertices[..self.names().len()],
            names: self.names(),
            step,
            axis,
            lang,
        };
        self.shell
            .canvas
            .show(ui, rect, key, |p| draw(p, &scene, dark));
        if strip_h > 0.0 {
            ui.scope_builder(
                egui::UiBuilder::new().max_rect(strip.shrink2(egui::vec2(4.0, 2.0))),
                |ui| self.wec_ui(ui, step, lang),
            );
        }
    }
}

/// What the canvas shows.
pub(super) struct Scene<'a> {
    run: Option<&'a HomogeneousClip>,
    vertices: &'a [Point4],
    names: &'static [&'static str],
    step: usize,
    axis: usize,
    lang: Lang,
}

impl Scene<'_> {
    /// The frame of the step shown.
    fn frame(&self) -> Option<cg_core::clip::HomogeneousFrame> {
        self.run.and_then(|r| r.frames.get(self.step)).cloned()
    }
}

/// `(c, w)` of a clip-space point for the view of axis `c`.
pub(super) fn cw(p: &Point4, axis: usize) -> [f64; 2] {
    [f(&p[axis]), f(&p[3])]
}

pub(super) fn lerp4(a: &Point4, b: &Point4, t: &Rational) -> Option<Point4> {
    let mut out = a.clone();
    for i in 0..4 {
        out[i] = a[i]
            .checked_add(t.checked_mul(b[i].checked_sub(&a[i]).ok()?).ok()?)
            .ok()?;
    }
    Some(out.clone())
}

/// The model region of the clip-space view: every coordinate of every vertex (so switching
/// between x–w, y–w and z–w keeps the scale), the origin and the slice w = 1, −1 ≤ c ≤ 1.
pub(super) fn clip_space_bounds(vertices: &[Point4]) -> ([f64; 2], [f64; 2]) {
    let mut lo = [-1.0_f64, 0.0_f64];
    let mut hi = [1.0_f64, 1.0_f64];
    for v in vertices {
        for c in &v[..3] {
            lo[0] = lo[0].min(f(c));
            hi[0] = hi[0].max(f(c));
        }
        lo[1] = lo[1].min(f(&v[3]));
        hi[1] = hi[1].max(f(&v[3]));
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let pad = 0.14 * span;
    // A strip below w = 0 always shows where "behind the eye" begins.
    let below = (lo[1] - pad).min(-0.18 * span);
    ([lo[0] - pad, below], [hi[0] + pad, hi[1] + pad])
}

/// The half-width of the NDC view: the square and every vertex divided first, within reason.
pub(super) fn ndc_extent(run: Option<&HomogeneousClip>) -> f64 {
    let mut ext = 1.0_f64;
    if let Some(r) = run {
        for d in r.divided_first.iter().flatten() {
            ext = ext.max(f(&d[0]).abs()).max(f(&d[1]).abs());
        }
    }
    (ext * 1.15).clamp(1.2, 8.0)
}

/// Pixels per unit of a region shown in `size` pixels below a title of `top` pixels.
pub(super) fn fit_scale(size: [f32; 2], top: f32, margin: f32, lo: [f64; 2], hi: [f64; 2]) -> f64 {
    let w = f64::from((size[0] - 2.0 * margin).max(1.0)) / (hi[0] - lo[0]).max(1e-9);
    let h = f64::from((size[1] - top - 2.0 * margin).max(1.0)) / (hi[1] - lo[1]).max(1e-9);
    w.min(h)
}

/// Both views, side by side or one above the other, whichever shows them larger; each drawn
/// into its own pixmap so nothing spills into the other.
pub(super) fn draw(p: &mut Painter, sc: &Scene<'_>, dark: bool) {
    let pal = Palette::new(dark);
    let ppp = p.ppp;
    let (w, h) = (p.width(), p.height());
    let gap = 12.0 * ppp;
    let top = 28.0 * ppp;
    let margin = 22.0 * ppp;
    let (lo, hi) = clip_space_bounds(sc.vertices);
    let ext = ndc_extent(sc.run);
    let (nlo, nhi) = ([-ext, -ext], [ext, ext]);
    let side = [(w - gap) / 2.0, h];
    let stacked = [w, (h - gap) / 2.0];
    let score = |size: [f32; 2]| {
        fit_scale(size, top, margin, lo, hi) * fit_scale(size, top, margin, nlo, nhi)
    };
    let (size, offset) = if score(side) >= score(stacked) {
        (side, [side[0] + gap, 0.0])
    } else {
        (stacked, [0.0, stacked[1] + gap])
    };
    let (pw, ph) = (size[0].max(1.0) as u32, size[1].max(1.0) as u32);
    if let Some(mut a) = Painter::new(pw, ph, ppp, pal.bg) {
        draw_clip_space(&mut a, sc, lo, hi, &pal);
        p.paste(&a.pixmap, [0, 0]);
    }
    if let Some(mut b) = Painter::new(pw, ph, ppp, pal.bg) {
        draw_ndc(&mut b, sc, ext, &pal);
        p.paste(&b.pixmap, [offset[0] as i32, offset[1] as i32]);
    }
    let (a, b) = if offset[0] > 0.0 {
        let x = offset[0] - gap / 2.0;
        ([x, 8.0 * ppp], [x, h - 8.0 * ppp])
    } else {
        let y = offset[1] - gap / 2.0;
        ([8.0 * ppp, y], [w - 8.0 * ppp, y])
    };
    p.line(a, b, pal.axis, 1.0, None);
}

/// The clip-space view: the plane c–w with the wedge −w ≤ c ≤ w.
pub(super) fn draw_clip_space(
    p: &mut Painter,
    sc: &Scene<'_>,
    lo: [f64; 2],
    hi: [f64; 2],
    pal: &Palette,
) {
    let (lang, ppp, run, frame) = (sc.lang, p.ppp, sc.run, sc.frame());
    // The views' caption stands in a band at the top.
    let ((w, h), top) = ((p.width(), p.height()), 28.0 * ppp);
    let plane = frame.clone().and_then(|fr| fr.plane);
    let axis = sc.axis;
    let c_name = ["x", "y", "z"][axis];
    let done = frame.clone().is_some_and(|fr| fr.done);
    let view = View::fit(lo, hi, [w, h - top], 22.0 * ppp, false).offset_px(0.0, top);
    let (vlo, vhi) = fill_grid(p, &view, top, pal);
    let mut labels = Labels::new([0.0, top, w, h]);
    let origin = view.to_px([0.0, 0.0]);
    // Behind the eye.
    p.rect(
        view.to_px([vlo[0], 0.0]),
        view.to_px([vhi[0], vlo[1]]),
        with_alpha(pal.muted, 0.13),
    );
    labels.put(
        p,
        [w - 6.0 * ppp, f32::midpoint(origin[1], h)],
        lang.pick("w < 0: behind the eye", "w < 0: hinter dem Auge"),
        pal.tag_in(pal.muted, 11.0, 0.6),
        Align::Right,
    );
    // The wedge −w ≤ c ≤ w.
    let big = (vhi[1].abs() + vhi[0].abs() + vlo[0].abs()) * 2.0 + 1.0;
    p.fill_polygon(
        &[origin, view.to_px([big, big]), view.to_px([-big, big])],
        with_alpha(pal.chosen, 0.10),
    );
    let (minus_plane, plus_plane) = planes_of(axis);
    for (k, (sign, e)) in [(-1.0_f64, minus_plane), (1.0, plus_plane)]
        .into_iter()
        .enumerate()
    {
        let current = plane == Some(e);
        let color = if current { pal.current } else { pal.accent };
        p.line(
            origin,
            view.to_px([sign * big, big]),
            color,
            if current { 4.0 } else { 2.0 },
            None,
        );
        // The plane's letter where its line leaves the view …
        let t = if sign > 0.0 {
            vhi[1].min(vhi[0])
        } else {
            vhi[1].min(-vlo[0])
        } * 0.94;
        let at = view.to_px([sign * t, t]);
        labels.put(
            p,
            [at[0] - sign as f32 * 12.0 * ppp, at[1]],
            e.symbol(),
            pal.tag_in(color, 12.0, 0.85),
            Align::Center,
        );
        // … and its equation in the legend under the title.
        let s = format!(
            "{}: {} = 0  ({c_name} = {}w)",
            e.symbol(),
            e.clip_space_formula(),
            if sign < 0.0 { "−" } else { "" }
        );
        let y = top + (10.0 + 16.0 * k as f32) * ppp;
        let x = 10.0 * ppp;
        p.line(
            [x, y],
            [x + 14.0 * ppp, y],
            color,
            if current { 4.0 } else { 2.0 },
            None,
        );
        let tw = p.text_width(&s, 11.0);
        p.label(
            [x + 20.0 * ppp, y],
            &s,
            Tag::new(
                11.0,
                pal.text,
                if current {
                    with_alpha(pal.current, 0.45)
                } else {
                    with_alpha(pal.bg, 0.85)
                },
            ),
            Align::Left,
        );
        labels
            .taken
            .push([0.0, y - 8.0 * ppp, x + 24.0 * ppp + tw, y + 8.0 * ppp]);
    }
    // w = 1: where the divide puts every point, the slice −1 ≤ c ≤ 1 is the NDC range.
    p.line(
        view.to_px([vlo[0], 1.0]),
        view.to_px([vhi[0], 1.0]),
        with_alpha(pal.muted, 0.9),
        1.0,
        Some(3.0),
    );
    for c in [-1.0, 1.0] {
        let at = view.to_px([c, 1.0]);
        p.line(
            [at[0], at[1] - 4.0 * ppp],
            [at[0], at[1] + 4.0 * ppp],
            pal.muted,
            1.5,
            None,
        );
    }
    labels.put(
        p,
        [6.0 * ppp, view.to_px([0.0, 1.0])[1] - 9.0 * ppp],
        "w = 1",
        pal.tag_in(pal.muted, 10.5, 0.7),
        Align::Left,
    );
    p.text(
        [8.0 * ppp, 14.0 * ppp],
        &format!(
            "{} {c_name}–w",
            lang.pick("Clip space, plane", "Clip-Raum, Ebene")
        ),
        13.0,
        pal.text,
        Align::Left,
    );

    let names = sc.names;
    let in_px: Vec<[f32; 2]> = sc
        .vertices
        .iter()
        .map(|v| view.to_px(cw(v, axis)))
        .collect();
    let in_c = centroid(&in_px);
    for at in &in_px {
        labels.reserve_point(*at, 8.0 * ppp);
    }
    if in_px.len() >= 2 {
        p.polyline(
            &in_px,
            in_px.len() >= 3,
            with_alpha(pal.handle, 0.8),
            1.5,
            if done { Some(5.0) } else { None },
        );
    }
    let fg = Palette::new(false).bg;
    if let Some(r) = run {
        // Triangle: the stage's input list and the output so far.
        if let Some(pf) = frame.clone().and_then(|fr| fr.polygon)
            && let Some(st) = pf.stage.and_then(|s| r.stages.get(s))
        {
            let list: Vec<[f32; 2]> = st.input.iter().map(|v| view.to_px(cw(v, axis))).collect();
            if list.len() >= 2 && pf.stage.unwrap_or(0) > 0 {
                p.polyline(&list, true, with_alpha(pal.handle, 0.9), 1.6, None);
            }
            let k = pf.emitted.min(st.output.len());
            let out: Vec<[f32; 2]> = st.output[..k]
                .iter()
                .map(|v| view.to_px(cw(v, axis)))
                .collect();
            let closed = pf.pair.is_none() && k == st.output.len() && k > 0;
            if out.len() >= 3 && closed {
                p.fill_polygon(&out, with_alpha(pal.chosen, 0.18));
            }
            if out.len() >= 2 {
                p.polyline(&out, closed, pal.chosen, 3.0, None);
            }
            if let Some(pair) = pf.pair.and_then(|i| st.pairs.get(i)) {
                let s = view.to_px(cw(&pair.s, axis));
                let e = view.to_px(cw(&pair.e, axis));
                p.arrow(s, e, pal.current, 2.5);
                let formula = plane.map_or("", |e| e.clip_space_formula());
                for (name, at, wv, dy) in [
                    ("S", s, pair.wec_s.clone(), -18.0),
                    ("E", e, pair.wec_e.clone(), 18.0),
                ] {
                    p.circle(at, 9.0, pal.current, 2.5);
                    labels.reserve_point(at, 10.0 * ppp);
                    labels.put(
                        p,
                        [at[0] + 12.0 * ppp, at[1] + dy * ppp],
                        &format!("{name}: {formula} = {}", display_exact(wv)),
                        pal.tag(11.5, 0.9),
                        Align::Left,
                    );
                }
                if let (Some(ip), Some(a)) = (pair.intersection.clone(), pair.alpha.clone()) {
                    let at = view.to_px(cw(&ip, axis));
                    p.circle(at, 7.0, pal.current, 2.5);
                    p.disc(at, 3.5, pal.current);
                    labels.reserve_point(at, 9.0 * ppp);
                    labels.put(
                        p,
                        [at[0] - 10.0 * ppp, at[1] - 16.0 * ppp],
                        &format!("I, α = {}", display_exact(a)),
                        Tag::new(11.5, pal.text, with_alpha(pal.current, 0.3)),
                        Align::Right,
                    );
                }
            }
            number_list(p, &out, pal.chosen, fg);
        }
        // Segment: the parameter interval.
        if let (Some([ai, ao]), [p1, p2]) = (frame.and_then(|fr| fr.alpha_range), sc.vertices)
            && !done
            && ai <= ao
            && let (Some(a), Some(b)) = (lerp4(p1, p2, &ai), lerp4(p1, p2, &ao))
        {
            let (a, b) = (view.to_px(cw(&a, axis)), view.to_px(cw(&b, axis)));
            p.line(a, b, pal.current, 4.0, None);
            for (name, at, t, dy) in [("α_in", a, ai, 14.0), ("α_out", b, ao, -14.0)] {
                p.disc(at, 4.0, pal.current);
                labels.put(
                    p,
                    [at[0] + 10.0 * ppp, at[1] + dy * ppp],
                    &format!("{name} = {}", display_exact(t)),
                    pal.tag(11.0, 0.85),
                    Align::Left,
                );
            }
        }
        // The result, and the divide as the ray through the eye onto w = 1.
        if done && !r.clipped.is_empty() {
            let pts: Vec<[f32; 2]> = r
                .clipped
                .iter()
                .map(|c| view.to_px(cw(&c.clip, axis)))
                .collect();
            if pts.len() >= 3 {
                p.fill_polygon(&pts, with_alpha(pal.chosen, 0.3));
                p.polyline(&pts, true, pal.chosen, 3.0, None);
            } else if pts.len() == 2 {
                p.line(pts[0], pts[1], pal.chosen, 4.0, None);
            }
            for (c, at) in r.clipped.iter().zip(&pts) {
                if let Some(ndc) = &c.ndc {
                    let on_w1 = view.to_px([f(&ndc[axis]), 1.0]);
                    p.line(origin, *at, with_alpha(pal.chosen, 0.7), 1.0, Some(3.0));
                    p.disc(on_w1, 3.0, pal.chosen);
                }
            }
            number_list(p, &pts, pal.chosen, fg);
        }
    }
    // Vertices with w < 0: dividing first sends them through the eye to the other side.
    for (i, v) in sc.vertices.iter().enumerate() {
        let at = in_px[i];
        let wv = &v[3];
        if wv < Rational::ZERO {
            let c = f(&v[axis]) / f(wv);
            let to = view.to_px([c, 1.0]);
            p.line(at, origin, with_alpha(pal.warn, 0.9), 1.2, Some(4.0));
            p.line(origin, to, with_alpha(pal.warn, 0.9), 1.2, Some(4.0));
            p.circle(to, 5.0, pal.warn, 2.0);
            labels.put(
                p,
                [to[0], to[1] - 14.0 * ppp],
                &format!("{} ÷ w", names[i]),
                pal.tag_in(pal.warn, 11.0, 0.85),
                Align::Center,
            );
        }
        // A diamond, not a round handle: the vertices are typed in, not dragged.
        let r = 5.0 * ppp;
        p.fill_polygon(
            &[
                [at[0], at[1] - r],
                [at[0] + r, at[1]],
                [at[0], at[1] + r],
                [at[0] - r, at[1]],
            ],
            if wv <= Rational::ZERO {
                pal.warn
            } else {
                pal.handle
            },
        );
        labels.put(
            p,
            away(at, in_c, 16.0 * ppp),
            names[i],
            pal.tag(12.5, 0.85),
            Align::Center,
        );
    }
}

/// The view after the divide: the NDC square, x/w against y/w.
pub(super) fn draw_ndc(p: &mut Painter, sc: &Scene<'_>, ext: f64, pal: &Palette) {
    let (lang, ppp, run, frame) = (sc.lang, p.ppp, sc.run, sc.frame());
    // The views' caption stands in a band at the top.
    let ((w, h), top) = ((p.width(), p.height()), 28.0 * ppp);
    let done = frame.clone().is_some_and(|fr| fr.done);
    let view =
        View::fit([-ext, -ext], [ext, ext], [w, h - top], 22.0 * ppp, false).offset_px(0.0, top);
    let vlo = view.from_px([0.0, h]);
    let vhi = view.from_px([w, top]);
    grid(p, &view, vlo, vhi, nice_step(5.0 * ext), pal);
    let mut labels = Labels::new([0.0, top, w, h]);
    let sq = [
        view.to_px([-1.0, -1.0]),
        view.to_px([1.0, -1.0]),
        view.to_px([1.0, 1.0]),
        view.to_px([-1.0, 1.0]),
    ];
    p.fill_polygon(&sq, with_alpha(pal.accent, 0.07));
    p.polyline(&sq, true, pal.accent, 2.0, None);
    p.text(
        [8.0 * ppp, 14.0 * ppp],
        lang.pick(
            "After the divide: NDC (x/w, y/w)",
            "Nach der Division: NDC (x/w, y/w)",
        ),
        13.0,
        pal.text,
        Align::Left,
    );
    for (at, s, align) in [
        (sq[2], "(1, 1)", Align::Left),
        (sq[0], "(−1, −1)", Align::Right),
    ] {
        labels.put(
            p,
            [
                at[0] + if align == Align::Left { 4.0 } else { -4.0 } * ppp,
                at[1] + if align == Align::Left { -10.0 } else { 10.0 } * ppp,
            ],
            s,
            pal.tag_in(pal.accent, 10.5, 0.8),
            align,
        );
    }
    let Some(r) = run else {
        return;
    };
    let to = |d: &[Rational; 3]| view.to_px([f(&d[0]), f(&d[1])]);
    let fg = Palette::new(false).bg;
    // The list of this step, divided (while every w > 0).
    if !done
        && let Some(pf) = frame.and_then(|fr| fr.polygon)
        && let Some(st) = pf.stage.and_then(|s| r.stages.get(s))
    {
        let k = pf.emitted.min(st.output.len());
        let divided = |list: &[Point4]| -> Option<Vec<[f32; 2]>> {
            list.iter()
                .map(|v| {
                    (v[3] > Rational::ZERO)
                        .then(|| view.to_px([f(&v[0]) / f(&v[3]), f(&v[1]) / f(&v[3])]))
                })
                .collect()
        };
        if let Some(input) = divided(&st.input)
            && input.len() >= 2
        {
            p.polyline(&input, true, with_alpha(pal.handle, 0.7), 1.4, None);
        }
        if let Some(out) = divided(&st.output[..k]) {
            let closed = pf.pair.is_none() && k == st.output.len();
            if out.len() >= 2 {
                p.polyline(&out, closed, pal.chosen, 3.0, None);
            }
            number_list(p, &out, pal.chosen, fg);
        }
    }
    // Dividing first: right only when every w > 0.
    let any_behind = sc.vertices.iter().any(|v| v[3] <= Rational::ZERO);
    let first: Vec<[f32; 2]> = r.divided_first.iter().flatten().map(to).collect();
    let color = if any_behind { pal.warn } else { pal.muted };
    if first.len() == r.divided_first.len() && first.len() >= 2 {
        p.polyline(
            &first,
            first.len() >= 3,
            with_alpha(color, 0.9),
            1.4,
            Some(5.0),
        );
    }
    for (i, d) in r.divided_first.iter().enumerate() {
        let Some(d) = d else { continue };
        let at = to(d);
        p.circle(at, 4.5, color, 1.8);
        labels.reserve_point(at, 7.0 * ppp);
        let name = sc.names.get(i).copied().unwrap_or("?");
        let s = if r.vertices.get(i).is_some_and(|v| v[3] < Rational::ZERO) {
            format!("{name} ÷ w ({})", lang.pick("wrong", "falsch"))
        } else {
            format!("{name} ÷ w")
        };
        labels.put(
            p,
            [at[0] + 8.0 * ppp, at[1] - 12.0 * ppp],
            &s,
            pal.tag_in(color, 11.0, 0.85),
            Align::Left,
        );
    }
    if done {
        let pts: Vec<[f32; 2]> = r
            .clipped
            .iter()
            .filter_map(|c| c.ndc.clone())
            .map(|d| to(&d))
            .collect();
        if pts.len() >= 3 {
            p.fill_polygon(&pts, with_alpha(pal.chosen, 0.32));
            p.polyline(&pts, true, pal.chosen, 3.0, None);
        } else if pts.len() == 2 {
            p.line(pts[0], pts[1], pal.chosen, 4.0, None);
        }
        for (i, at) in pts.iter().enumerate() {
            p.disc(*at, 4.0, pal.chosen);
            badge(
                p,
                [at[0] + 10.0 * ppp, at[1] + 10.0 * ppp],
                i + 1,
                pal.chosen,
                fg,
            );
        }
        let verdict = if r.visible {
            format!(
                "{} {}",
                r.clipped.len(),
                lang.pick(
                    "vertices inside, divided by w",
                    "Eckpunkte innen, durch w dividiert"
                )
            )
        } else {
            lang.pick("nothing inside the view volume", "nichts im Sichtbereich")
                .to_string()
        };
        p.label(
            [8.0 * ppp, h - 14.0 * ppp],
            &verdict,
            Tag::new(
                12.5,
                pal.text,
                with_alpha(if r.visible { pal.chosen } else { pal.ideal }, 0.25),
            ),
            Align::Left,
        );
    } else {
        p.text(
            [8.0 * ppp, h - 12.0 * ppp],
            lang.pick(
                "dashed: the vertices divided without clipping",
                "gestrichelt: die Eckpunkte ohne Clipping dividiert",
            ),
            10.5,
            pal.muted,
            Align::Left,
        );
    }
}
