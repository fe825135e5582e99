//! Panel 7.1: line clipping against a window, with the outcode algorithm (Cohen–Sutherland)
//! or Liang–Barsky; the nine outcode regions, draggable endpoints, the visible part as found.

use super::presets_ui;
use super::shell::{CanvasView, Shell, SteppedPanel, algorithm, plain_input, shell_regions};
use crate::canvas::Tag;
use crate::canvas::{
    Align, Painter, Palette, View, drag_handles, hash_of, move_endpoint, with_alpha,
};
use crate::canvas::{
    grid::{fill_grid, snap, snap_step},
    labels::{label_box, label_inside, overlaps},
    text::{f, show_point},
};
use crate::widgets::controls::{rational_row, window_row};
use crate::widgets::number::display;
use cg_core::clip::{
    self, BitOrder, ClipError, Edge, LineClip, LineClipInput, LineFrame, LineMethod, LineStatus,
};
use cg_core::i18n::text;
use cg_core::{Lang, Rational};
use serde::{Deserialize, Serialize};

/// The line clipping panel.
#[derive(Default, Serialize, Deserialize)]
#[serde(default)]
pub struct ClipLinePanel {
    /// Window, endpoints, method and bit order.
    pub input: LineClipInput,
    /// Player, run, canvas (only the player is saved).
    #[serde(flatten)]
    pub shell: Shell<ClipLineAlgo>,
    /// The model region shown, kept still while dragging.
    #[serde(skip)]
    bounds: Option<([f64; 2], [f64; 2])>,
    /// The endpoint being dragged (0 = P1, 1 = P2).
    #[serde(skip)]
    dragging: Option<usize>,
}

algorithm! {
    /// Line clipping of the core (outcodes or Liang–Barsky).
    ClipLineAlgo: LineClipInput => LineClip, ClipError;
    run: clip::clip_line
}

impl ClipLinePanel {
    /// The current run, if the input is valid.
    pub fn run(&self) -> Option<&LineClip> {
        self.shell.memo.ok()
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let before = self.input.clone();
        ui.vertical(|ui| {
            // Wrapped: on a laptop screen the second point must not run off the right edge.
            ui.horizontal_wrapped(|ui| {
                let (id, window) = (egui::Id::unique("clip-line-win"), &mut self.input.window);
                window_row(ui, id, window, &["x_min", "y_min", "x_max", "y_max"], lang);
                ui.add_space(12.0);
                let ends = [("P1", ["x₁", "y₁"]), ("P2", ["x₂", "y₂"])];
                let points = [&mut self.input.from, &mut self.input.to];
                for (k, ((title, names), point)) in ends.iter().zip(points).enumerate() {
                    if k > 0 {
                        ui.add_space(8.0);
                    }
                    let id = egui::Id::unique(("clip-line-p", k));
                    rational_row(ui, title, id, point, names, lang);
                }
            });
            ui.horizontal_wrapped(|ui| {
                ui.label(lang.pick("Method:", "Verfahren:"));
                ui.radio_value(
                    &mut self.input.method,
                    LineMethod::Outcode,
                    lang.pick("Outcodes (Cohen–Sutherland)", "Outcodes (Cohen–Sutherland)"),
                );
                ui.radio_value(
                    &mut self.input.method,
                    LineMethod::LiangBarsky,
                    "Liang–Barsky",
                )
                .on_hover_text(lang.pick(
                    "The p/q table of Liang and Barsky. The course uses the name for the \
                     outcode loop with α-clipping: an exam that asks for “Liang–Barsky” wants \
                     the outcode method here.",
                    "Die p/q-Tabelle von Liang und Barsky. Der Kurs nennt die Outcode-Schleife \
                     mit α-Clipping so: eine Klausur, die „Liang–Barsky“ verlangt, meint hier \
                     das Outcode-Verfahren.",
                ));
                ui.weak(lang.pick(
                    "(the course's “Liang–Barsky” is the outcode loop)",
                    "(„Liang–Barsky“ des Kurses = Outcode-Schleife)",
                ));
                ui.add_space(12.0);
                ui.label(lang.pick("Bit order:", "Bitreihenfolge:"));
                ui.radio_value(&mut self.input.bits, BitOrder::Lrbt, "LRBT")
                    .on_hover_text(
                        lang.pick("left bit first: L R B T", "linkes Bit zuerst: L R B T"),
                    );
                ui.radio_value(&mut self.input.bits, BitOrder::Tbrl, "TBRL")
                    .on_hover_text(
                        lang.pick("left bit first: T B R L", "linkes Bit zuerst: T B R L"),
                    );
                ui.add_space(12.0);
                let presets = clip::line_presets();
                let names: Vec<String> = presets.iter().map(|(k, _)| text(k, lang)).collect();
                // A preset sets window and points: it is current whatever the method and bits.
                let current = presets.iter().position(|(_, p)| {
                    p.window == self.input.window
                        && p.from == self.input.from
                        && p.to == self.input.to
                });
                if let Some(i) = presets_ui(ui, "clip-line", &names, current, lang) {
                    // A preset sets window and points but keeps the chosen method and bits.
                    let (method, bits) = (self.input.method, self.input.bits);
                    self.input = presets[i].1.clone();
                    self.input.method = method;
                    self.input.bits = bits;
                }
            });
        });
        if self.input != before {
            self.shell.pending_step = Some(0);
            if self.dragging.is_none() {
                self.bounds = None;
            }
        }
    }

    fn fit_bounds(&self) -> ([f64; 2], [f64; 2]) {
        let w = self.input.window.each_ref().map(f);
        let pts = [
            self.input.from.each_ref().map(f),
            self.input.to.each_ref().map(f),
        ];
        let mut lo = [w[0].min(w[2]), w[1].min(w[3])];
        let mut hi = [w[0].max(w[2]), w[1].max(w[3])];
        for p in pts {
            lo = [lo[0].min(p[0]), lo[1].min(p[1])];
            hi = [hi[0].max(p[0]), hi[1].max(p[1])];
        }
        // Room for the outer regions' labels on every side.
        let pad = ((w[2] - w[0]).abs().max((w[3] - w[1]).abs()) * 0.45).max(0.5);
        (
            [lo[0].min(w[0] - pad), lo[1].min(w[1] - pad)],
            [hi[0].max(w[2] + pad), hi[1].max(w[3] + pad)],
        )
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let (response, ppp, size) = CanvasView::allocate(ui, rect);
        let (lo, hi) = self.bounds.unwrap_or_else(|| self.fit_bounds());
        self.bounds = Some((lo, hi));
        let view = View::fit(lo, hi, size, 40.0 * ppp, false);
        let shown = CanvasView { rect, view, ppp };
        self.shell.last_view = Some(shown);
        let to_model = |pos: egui::Pos2| shown.model_from_ui(pos);
        let to_screen = |p: [f64; 2]| shown.ui_from_model(p);
        let handles = [
            self.input.from.each_ref().map(f),
            self.input.to.each_ref().map(f),
        ]
        .map(to_screen);
        if let Some((i_handle, pos)) = drag_handles(ui, &response, &mut self.dragging, &handles) {
            let m = to_model(pos);
            let w = self.input.window.each_ref().map(f);
            let st = snap_step((w[2] - w[0]).abs().max((w[3] - w[1]).abs()));
            let snapped = [snap(m[0], st.clone()), snap(m[1], st)];
            let i = &mut self.input;
            if move_endpoint(&mut i.from, &mut i.to, i_handle, snapped) {
                // Show the outcome while dragging.
                self.shell.show_outcome(&self.input);
            }
        }

        let dark = ui.visuals().dark_mode;
        let key = hash_of(&(self.input.clone(), step, dark, lang, lo, hi), 7);
        let run = self.shell.memo.ok_arc();
        let input = &self.input;
        self.shell.canvas.show(ui, rect, key, |p| {
            draw(p, &view, run.as_deref(), input, step, dark, lang);
        });
    }
}

fn lerp(a: [f64; 2], b: [f64; 2], t: f64) -> [f64; 2] {
    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
}
fn draw(
    p: &mut Painter,
    view: &View,
    run: Option<&LineClip>,
    input: &LineClipInput,
    step: usize,
    dark: bool,
    lang: Lang,
) {
    let pal = Palette::new(dark);
    let (vlo, vhi) = fill_grid(p, view, 0.0, &pal);
    let w = input.window.each_ref().map(f);
    let frame = run.and_then(|r| r.frames.get(step));

    // The window's edges extended across the canvas divide the plane into nine regions.
    let wa = view.to_px([w[0], w[1]]);
    let wb = view.to_px([w[2], w[3]]);
    p.rect(wa, wb, with_alpha(pal.accent, 0.07));
    for x in [w[0], w[2]] {
        p.line(
            view.to_px([x, vlo[1]]),
            view.to_px([x, vhi[1]]),
            with_alpha(pal.axis, 0.9),
            1.0,
            Some(4.0),
        );
    }
    for y in [w[1], w[3]] {
        p.line(
            view.to_px([vlo[0], y]),
            view.to_px([vhi[0], y]),
            with_alpha(pal.axis, 0.9),
            1.0,
            Some(4.0),
        );
    }
    p.rect_outline(wa, wb, pal.accent, 2.0);

    // Endpoint labels with their outcodes: the higher end above, the lower below. Placed first
    // so the region labels can keep clear of them.
    let p1 = input.from.each_ref().map(f);
    let p2 = input.to.each_ref().map(f);
    let ocs = run
        .and_then(|r| r.frames.first())
        .map(|fr| [fr.oc_from, fr.oc_to]);
    let bits = input.bits;
    let p1_above = p1[1] > p2[1];
    let mut end_labels = Vec::new();
    let mut occupied = Vec::new();
    for (i, (name, q)) in [("P1", input.from.clone()), ("P2", input.to.clone())]
        .into_iter()
        .enumerate()
    {
        let at = view.to_px(q.each_ref().map(f));
        let oc = ocs.map(|o| format!("  oc = {}", o[i].bits4(bits)));
        let s = format!("{name} {}{}", show_point(&q), oc.unwrap_or_default());
        let above = (i == 0) == p1_above;
        let dy = if above { -18.0 } else { 18.0 } * p.ppp;
        let (pos, rect) = label_box(p, [at[0], at[1] + dy], &s, 12.0, Align::Center);
        let r = 10.0 * p.ppp;
        occupied.push(rect);
        occupied.push([at[0] - r, at[1] - r, at[0] + r, at[1] + r]);
        end_labels.push((at, pos, s));
    }

    if let Some(r) = run {
        let current_oc = frame.map(|fr| [fr.oc_from, fr.oc_to]);
        for region in &r.regions {
            let x0 = region.x[0].as_ref().map_or(vlo[0], f);
            let x1 = region.x[1].as_ref().map_or(vhi[0], f);
            let y0 = region.y[0].as_ref().map_or(vlo[1], f);
            let y1 = region.y[1].as_ref().map_or(vhi[1], f);
            // Outer regions: the label sits close to the window, not out at the canvas border.
            let cx = match (region.x[0].clone(), region.x[1].clone()) {
                (None, Some(b)) => f(&b) - (f(&b) - x0).min((w[2] - w[0]) * 0.3),
                (Some(a), None) => f(&a) + (x1 - f(&a)).min((w[2] - w[0]) * 0.3),
                _ => f64::midpoint(x0, x1),
            };
            let cy = match (region.y[0].clone(), region.y[1].clone()) {
                (None, Some(b)) => f(&b) - (f(&b) - y0).min((w[3] - w[1]) * 0.3),
                (Some(a), None) => f(&a) + (y1 - f(&a)).min((w[3] - w[1]) * 0.3),
                _ => f64::midpoint(y0, y1),
            };
            let holds_end = current_oc.is_some_and(|oc| oc.contains(&region.outcode));
            let inside = region.outcode.is_zero();
            let at = view.to_px([cx, cy]);
            let at = if inside {
                [at[0], (wb[1] + 14.0 * p.ppp).min(at[1])]
            } else {
                at
            };
            // Move the label out of the way of the endpoint labels.
            let step_y = 20.0 * p.ppp;
            let step_x = 40.0 * p.ppp;
            let at = [
                [0.0, 0.0],
                [0.0, step_y],
                [0.0, -step_y],
                [-step_x, 0.0],
                [step_x, 0.0],
                [0.0, 2.0 * step_y],
                [0.0, -2.0 * step_y],
            ]
            .iter()
            .map(|d| {
                label_box(
                    p,
                    [at[0] + d[0], at[1] + d[1]],
                    &region.bits,
                    13.0,
                    Align::Center,
                )
            })
            .find(|(_, rect)| !occupied.iter().any(|o| overlaps(*o, *rect)))
            .map_or(
                label_box(p, at, &region.bits, 13.0, Align::Center).0,
                |(pos, _)| pos,
            );
            p.label(
                at,
                &region.bits,
                Tag::new(
                    13.0,
                    if holds_end { pal.text } else { pal.muted },
                    with_alpha(pal.bg, if holds_end { 0.95 } else { 0.7 }),
                ),
                Align::Left,
            );
        }
        // The bit order, as a legend.
        p.text(
            [10.0 * p.ppp, 14.0 * p.ppp],
            &format!(
                "{} {}",
                lang.pick("outcode bits:", "Outcode-Bits:"),
                r.bits.letters(&Edge::WINDOW)
            ),
            12.0,
            pal.muted,
            Align::Left,
        );
    }
    // Window corners.
    let corner = |p: &mut Painter, at: [f32; 2], s: &str, align: Align, dy: f32| {
        let y = at[1] + dy * p.ppp;
        p.label([at[0], y], s, pal.tag_in(pal.muted, 11.0, 0.85), align);
    };
    corner(
        p,
        wa,
        &show_point(&[input.window[0].clone(), input.window[1].clone()]),
        Align::Right,
        12.0,
    );
    corner(
        p,
        wb,
        &show_point(&[input.window[2].clone(), input.window[3].clone()]),
        Align::Left,
        -12.0,
    );

    // The tested edge (at a trivial reject, the edges that reject).
    for edge in highlighted_edges(frame) {
        let (a, b) = match edge {
            Edge::L => ([w[0], vlo[1]], [w[0], vhi[1]]),
            Edge::R => ([w[2], vlo[1]], [w[2], vhi[1]]),
            Edge::B => ([vlo[0], w[1]], [vhi[0], w[1]]),
            _ => ([vlo[0], w[3]], [vhi[0], w[3]]),
        };
        p.line(
            view.to_px(a),
            view.to_px(b),
            with_alpha(pal.current, 0.35),
            6.0,
            None,
        );
        let (ea, eb) = match edge {
            Edge::L => ([w[0], w[1]], [w[0], w[3]]),
            Edge::R => ([w[2], w[1]], [w[2], w[3]]),
            Edge::B => ([w[0], w[1]], [w[2], w[1]]),
            _ => ([w[0], w[3]], [w[2], w[3]]),
        };
        p.line(view.to_px(ea), view.to_px(eb), pal.current, 3.5, None);
        let name = text(edge.name_key(), lang);
        let (pos, align) = match edge {
            Edge::L | Edge::R => {
                let x = view.to_px([if edge == Edge::L { w[0] } else { w[2] }, 0.0])[0];
                ([x, 34.0 * p.ppp], Align::Center)
            }
            _ => {
                let y = view.to_px([0.0, if edge == Edge::B { w[1] } else { w[3] }])[1];
                ([p.width() - 8.0 * p.ppp, y - 12.0 * p.ppp], Align::Right)
            }
        };
        label_inside(
            p,
            pos,
            &format!("{} ({name})", edge.symbol()),
            Tag::new(12.0, pal.text, with_alpha(pal.current, 0.45)),
            align,
        );
    }

    // The segment: cut-off parts dashed, the current part solid, the visible part bold.
    let status = frame.map_or(LineStatus::Open, |fr| fr.status);
    match (frame, status) {
        (_, LineStatus::Rejected) | (None, _) => {
            p.line(
                view.to_px(p1),
                view.to_px(p2),
                if status == LineStatus::Rejected {
                    pal.ideal
                } else {
                    pal.muted
                },
                2.0,
                Some(6.0),
            );
        }
        (Some(fr), _) => {
            let (a, b) = (fr.from.each_ref().map(f), fr.to.each_ref().map(f));
            p.line(view.to_px(p1), view.to_px(p2), pal.muted, 1.5, Some(6.0));
            let (color, width) = if status == LineStatus::Accepted {
                (pal.chosen, 4.0)
            } else {
                (pal.accent, 2.5)
            };
            p.line(view.to_px(a), view.to_px(b), color, width, None);
        }
    }
    // Liang–Barsky: the parameter interval on the line.
    if let Some([ai, ao]) = frame.and_then(|fr| fr.alpha_range.clone())
        && status != LineStatus::Accepted
    {
        // The labels exact, as the table gives them (1/6, not 0.1667).
        let exact = [display(&ai), display(&ao)];
        let (ai, ao) = (f(&ai), f(&ao));
        if ai <= ao {
            p.line(
                view.to_px(lerp(p1, p2, ai)),
                view.to_px(lerp(p1, p2, ao)),
                with_alpha(pal.current, 0.8),
                3.0,
                None,
            );
        }
        for ((name, t, dy), shown) in [("α_in", ai, 14.0), ("α_out", ao, -14.0)]
            .into_iter()
            .zip(exact)
        {
            let at = view.to_px(lerp(p1, p2, t));
            p.disc(at, 3.5, pal.current);
            label_inside(
                p,
                [at[0], at[1] + dy * p.ppp],
                &format!("{name} = {shown}"),
                pal.tag(11.0, 0.85),
                Align::Center,
            );
        }
    }

    // The α point of this step (outcode: the step computing α shows where it leads).
    if let (Some(r), Some(fr)) = (run, frame) {
        let alpha_here = r
            .trace
            .steps
            .get(step)
            .and_then(|s| s.data.get("alpha_exact"))
            .and_then(|a| a.as_str())
            .and_then(|a| Rational::parse(a).ok());
        let next = r.frames.get(step + 1);
        let mut marks: Vec<(usize, [Rational; 2], bool)> = Vec::new();
        for (i, q) in fr.new_points.iter().enumerate() {
            if let Some(q) = q {
                marks.push((i, q.clone(), true));
            }
        }
        if alpha_here.is_some()
            && let Some(nx) = next
        {
            for (i, q) in nx.new_points.iter().enumerate() {
                if let Some(q) = q {
                    marks.push((i, q.clone(), false));
                }
            }
        }
        for (i, q, is_new) in marks {
            let at = view.to_px(q.each_ref().map(f));
            p.circle(at, 7.0, pal.current, 2.5);
            p.disc(at, 3.5, if is_new { pal.chosen } else { pal.current });
            let name = if is_new {
                format!("P{}′ = {}", i + 1, show_point(&q))
            } else {
                format!(
                    "P(α), α = {}",
                    alpha_here.as_ref().map(display).unwrap_or_default()
                )
            };
            let dy = if i == 0 { 16.0 } else { -16.0 };
            label_inside(
                p,
                [at[0] + 10.0 * p.ppp, at[1] + dy * p.ppp],
                &name,
                pal.tag(12.0, 0.9),
                Align::Left,
            );
        }
    }

    // Endpoint handles and their labels.
    for (at, pos, s) in &end_labels {
        p.disc(*at, 4.0, pal.handle);
        p.circle(*at, 7.5, pal.handle, 2.0);
        p.label(*pos, s, pal.tag(12.0, 0.9), Align::Left);
    }
    // The clipped ends, once accepted.
    if let Some(fr) = frame
        && fr.status == LineStatus::Accepted
    {
        for q in [&fr.from, &fr.to] {
            p.disc(view.to_px(q.each_ref().map(f)), 4.5, pal.chosen);
        }
    }

    // The outcome, once known.
    let verdict = match status {
        LineStatus::Accepted => run.and_then(|r| r.frames.get(step)).map(|fr| {
            (
                format!(
                    "{} {} – {}",
                    lang.pick("visible:", "sichtbar:"),
                    show_point(&fr.from),
                    show_point(&fr.to)
                ),
                pal.chosen,
            )
        }),
        LineStatus::Rejected => Some((
            lang.pick("nothing visible", "nichts sichtbar").to_string(),
            pal.ideal,
        )),
        LineStatus::Open => None,
    };
    if let Some((s, color)) = verdict {
        p.label(
            [10.0 * p.ppp, p.height() - 16.0 * p.ppp],
            &s,
            pal.tag_in(color, 13.0, 0.9),
            Align::Left,
        );
    }
    p.text(
        [p.width() - 8.0 * p.ppp, 14.0 * p.ppp],
        lang.pick("drag P1 or P2", "P1 oder P2 ziehen"),
        11.0,
        pal.muted,
        Align::Right,
    );
}

/// The edges the canvas highlights at a step: the edge tested, or at a trivial reject the
/// edges both ends lie outside of (the common bits of the outcodes: a reject by the T bit
/// highlights T, not the edge L the test was made at).
fn highlighted_edges(frame: Option<&LineFrame>) -> Vec<Edge> {
    let common: Vec<Edge> = frame
        .filter(|fr| fr.status == LineStatus::Rejected)
        .map(|fr| {
            Edge::WINDOW
                .into_iter()
                .filter(|e| fr.oc_from.has(*e) && fr.oc_to.has(*e))
                .collect()
        })
        .unwrap_or_default();
    if common.is_empty() {
        frame.and_then(|fr| fr.edge).into_iter().collect()
    } else {
        common
    }
}

impl SteppedPanel for ClipLinePanel {
    shell_regions!(ClipLinePanel, ClipLineAlgo, ClipLine, "clip-line");

    plain_input!(load_exact);
}

impl ClipLinePanel {
    /// Bounds a saved state to the core's coordinate range; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        super::bounds::rationals(
            self.input
                .window
                .iter_mut()
                .chain(self.input.from.iter_mut())
                .chain(self.input.to.iter_mut()),
            cg_core::clip::MAX_COORD,
            "input",
            &mut changed,
        );
        changed
    }
}

#[cfg(test)]
mod tests {
    use super::highlighted_edges;
    use cg_core::Rational;
    use cg_core::clip::line::{LineClipInput, LineStatus, clip_line};
    use cg_core::clip::{Edge, Window};

    /// A line above the window is rejected at the first edge visited (L) by its T bits: the
    /// canvas highlights T there; an accepted or open step keeps its tested edge.
    #[test]
    fn a_trivial_reject_highlights_the_rejecting_edge() {
        let q = |s: &str| Rational::parse(s).unwrap_or_else(|e| panic!("{e:?}"));
        let input = LineClipInput {
            window: Window::NDC.rect(),
            from: [q("-0.5"), q("2")],
            to: [q("0.5"), q("3")],
            ..LineClipInput::default()
        };
        let run = clip_line(&input).unwrap_or_else(|e| panic!("{e:?}"));
        let reject = run
            .frames
            .iter()
            .find(|f| f.status == LineStatus::Rejected)
            .unwrap_or_else(|| panic!("no reject"));
        assert_eq!(reject.edge, Some(Edge::L));
        assert_eq!(highlighted_edges(Some(reject)), vec![Edge::T]);
        let open = LineClipInput::default();
        let run = clip_line(&open).unwrap_or_else(|e| panic!("{e:?}"));
        for f in run
            .frames
            .iter()
            .filter(|f| f.status != LineStatus::Rejected)
        {
            assert_eq!(
                highlighted_edges(Some(f)),
                f.edge.into_iter().collect::<Vec<_>>()
            );
        }
    }
}
