//! Panel 7.2: window-to-viewport mapping, the window and the viewport side by side.

use super::presets_ui;
use super::shell::{CanvasView, Shell, SteppedPanel, algorithm, plain_input, shell_regions};
use crate::canvas::grid::{grid, nice_step_of, snap, snap_step};
use crate::canvas::{Align, Painter, Palette, View, drag_handles, hash_of, with_alpha};
use crate::widgets::controls::{checkboxes, hint_button, radios, rational_row, window_row};
use crate::widgets::number::{display, rational_edit};
use cg_core::i18n::text;
use cg_core::wtv::{self, Wtv, WtvError, WtvInput, YAxis};
use cg_core::{Lang, Rational};
use serde::{Deserialize, Serialize};

/// The window-to-viewport panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct WtvPanel {
    /// Window, viewport, points and settings.
    pub input: WtvInput,
    /// Player, run, canvas (only the player is saved).
    #[serde(flatten)]
    pub shell: Shell<WtvAlgo>,
    /// Draw the test circle and its image.
    pub show_circle: bool,
    #[serde(skip)]
    dragging: Option<usize>,
}

impl Default for WtvPanel {
    fn default() -> Self {
        Self {
            shell: Shell::default(),
            input: WtvInput::default(),
            show_circle: true,
            dragging: None,
        }
    }
}

algorithm! {
    /// The window-to-viewport mapping of the core.
    WtvAlgo: WtvInput => Wtv, WtvError;
    run: wtv::wtv
}

fn f(r: &Rational) -> f64 {
    r.to_f64()
}

impl WtvPanel {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let before = self.input.clone();
        ui.vertical(|ui| {
            ui.horizontal(|ui| {
                let (id, window) = (egui::Id::unique("wtv-win"), &mut self.input.window);
                window_row(
                    ui,
                    id,
                    window,
                    &["x_min^W", "y_min^W", "x_max^W", "y_max^W"],
                    lang,
                );
            });
            ui.horizontal(|ui| {
                let names = ["x_min^V", "y_min^V", "x_max^V", "y_max^V"];
                let (id, viewport) = (egui::Id::unique("wtv-vp"), &mut self.input.viewport);
                rational_row(ui, "Viewport", id, viewport, &names, lang);
            });
            ui.horizontal_top(|ui| {
                // The title and "+ point" in a column of their own, so the grid has the row.
                ui.vertical(|ui| {
                    ui.label(egui::RichText::new(lang.pick("Points", "Punkte")).strong());
                    let hint = (
                        "Add a point at the window centre",
                        "Punkt in der Fenstermitte hinzufügen",
                    );
                    if self.input.points.len() < 12
                        && hint_button(ui, ("+ point", "+ Punkt"), hint, lang)
                    {
                        let w = &self.input.window;
                        let half = Rational::new(1, 2).unwrap_or(Rational::ONE);
                        let c = |a: Rational, b: Rational| {
                            a.checked_add(b)
                                .and_then(|s| s.checked_mul(&half))
                                .unwrap_or(a)
                        };
                        self.input
                            .points
                            .push([c(w[0].clone(), w[2].clone()), c(w[1].clone(), w[3].clone())]);
                    }
                });
                let mut remove = None;
                // The points in a grid of whole points per row (a point never breaks over two
                // lines); beyond two rows the grid scrolls, so the canvas keeps its place.
                let point_w = 212.0;
                let per_row = ((ui.available_width() / point_w).floor() as usize).max(1);
                let rows = self.input.points.len().div_ceil(per_row);
                // A point's group: the field, the group frame's margins (6 each) and stroke,
                // and the grid's gap.
                let row_h = ui.spacing().interact_size.y + 2.0 * 7.0 + 4.0;
                let points = &mut self.input.points;
                let grid = |ui: &mut egui::Ui| {
                    egui::Grid::new("wtv-points")
                        .spacing([6.0, 4.0])
                        .show(ui, |ui| {
                            for (i, p) in points.iter_mut().enumerate() {
                                ui.group(|ui| {
                                    ui.horizontal(|ui| {
                                        ui.label(format!("P{}", i + 1));
                                        let id = |k| egui::Id::unique(("wtv-p", i, k));
                                        rational_edit(ui, id(0), &mut p[0], "x", lang);
                                        rational_edit(ui, id(1), &mut p[1], "y", lang);
                                        if ui
                                            .small_button("✖")
                                            .on_hover_text(
                                                lang.pick("Remove point", "Punkt entfernen"),
                                            )
                                            .clicked()
                                        {
                                            remove = Some(i);
                                        }
                                    });
                                });
                                if (i + 1) % per_row == 0 {
                                    ui.end_row();
                                }
                            }
                        });
                };
                if rows > 2 {
                    egui::ScrollArea::vertical()
                        .id_salt("wtv-points-scroll")
                        .max_height(2.0 * row_h + 6.0)
                        .show(ui, grid);
                } else {
                    ui.vertical(grid);
                }
                if let Some(i) = remove {
                    self.input.points.remove(i);
                }
            });
            ui.horizontal_wrapped(|ui| {
                ui.label(lang.pick("Raster y axis:", "Raster-y-Achse:"));
                let axes = [
                    (YAxis::Up, ("up (maths)", "nach oben (Mathematik)")),
                    (YAxis::Down, ("down (screen)", "nach unten (Bildschirm)")),
                ];
                radios(ui, &mut self.input.y_axis, &axes, lang);
                ui.add_space(12.0);
                let letterbox = (
                    "keep aspect ratio (letterbox)",
                    "Seitenverhältnis erhalten (Letterbox)",
                );
                checkboxes(
                    ui,
                    &mut [
                        (&mut self.input.letterbox, letterbox),
                        (&mut self.show_circle, ("test circle", "Testkreis")),
                    ],
                    lang,
                );
                ui.add_space(12.0);
                let presets = wtv::presets();
                let names: Vec<String> = presets.iter().map(|(k, _)| text(k, lang)).collect();
                let current = presets.iter().position(|(_, p)| *p == self.input);
                if let Some(i) = presets_ui(ui, "wtv", &names, current, lang) {
                    self.input = presets[i].1.clone();
                }
            });
        });
        if self.input != before {
            self.shell.pending_step = Some(0);
        }
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let ppp = ui.ctx().pixels_per_point();
        // Side by side on a wide canvas, one above the other on a tall one.
        let stacked = rect.height() > rect.width();
        let half_w = if stacked {
            rect.width() * ppp
        } else {
            rect.width() * ppp / 2.0
        };
        let half_h = if stacked {
            rect.height() * ppp / 2.0
        } else {
            rect.height() * ppp
        };
        let size = [half_w, half_h];
        let w = &self.input.window;
        let (wx0, wy0, wx1, wy1) = (f(&w[0]), f(&w[1]), f(&w[2]), f(&w[3]));
        let (pad_x, pad_y) = (
            ((wx1 - wx0).abs() * 0.15).max(0.5),
            ((wy1 - wy0).abs() * 0.15).max(0.5),
        );
        let mut lo = [wx0.min(wx1) - pad_x, wy0.min(wy1) - pad_y];
        let mut hi = [wx0.max(wx1) + pad_x, wy0.max(wy1) + pad_y];
        for p in &self.input.points {
            lo = [
                lo[0].min(f(&p[0]) - pad_x * 0.5),
                lo[1].min(f(&p[1]) - pad_y * 0.5),
            ];
            hi = [
                hi[0].max(f(&p[0]) + pad_x * 0.5),
                hi[1].max(f(&p[1]) + pad_y * 0.5),
            ];
        }
        let world_view = View::fit(lo, hi, size, 36.0 * ppp, false);
        let v = &self.input.viewport;
        let (vx0, vy0, vx1, vy1) = (f(&v[0]), f(&v[1]), f(&v[2]), f(&v[3]));
        let mut vlo = [vx0.min(vx1), vy0.min(vy1)];
        let mut vhi = [vx0.max(vx1), vy0.max(vy1)];
        if let Some(run) = self.shell.memo.ok() {
            for q in &run.images {
                vlo = [vlo[0].min(f(&q[0])), vlo[1].min(f(&q[1]))];
                vhi = [vhi[0].max(f(&q[0])), vhi[1].max(f(&q[1]))];
            }
        }
        let vpad = [
            ((vhi[0] - vlo[0]) * 0.08).max(1.0),
            ((vhi[1] - vlo[1]) * 0.08).max(1.0),
        ];
        let down = self.input.y_axis == YAxis::Down;
        let device_view = View::fit(
            [vlo[0] - vpad[0], vlo[1] - vpad[1]],
            [vhi[0] + vpad[0], vhi[1] + vpad[1]],
            size,
            36.0 * ppp,
            down,
        );
        let device_view = if stacked {
            device_view.offset_px(0.0, half_h)
        } else {
            device_view.offset_px(half_w, 0.0)
        };

        let shown = CanvasView {
            rect,
            view: world_view,
            ppp,
        };
        self.shell.last_view = Some(shown);
        let handles: Vec<egui::Pos2> = self
            .input
            .points
            .iter()
            .map(|p| shown.ui_from_model([f(&p[0]), f(&p[1])]))
            .collect();
        if let Some((i, pos)) = drag_handles(ui, &response, &mut self.dragging, &handles) {
            let m = shown.model_from_ui(pos);
            let st = snap_step((wx1 - wx0).abs().max((wy1 - wy0).abs()));
            let snapped = [snap(m[0], st.clone()), snap(m[1], st)];
            if let Some(p) = self.input.points.get_mut(i)
                && *p != snapped
            {
                *p = snapped;
                self.shell.memo.refresh(&self.input);
                // Show the step of the point being dragged.
                self.shell.pending_step = self
                    .shell
                    .memo
                    .ok()
                    .and_then(|r| r.trace.steps.iter().position(|s| s.row == Some(i)));
            }
        }

        let dark = ui.visuals().dark_mode;
        let key = hash_of(
            &(&self.input, step, dark, lang, self.show_circle, stacked),
            1,
        );
        let run = self.shell.memo.ok_arc();
        let input = self.input.clone();
        let show_circle = self.show_circle;
        self.shell.canvas.show(ui, rect, key, |p| {
            draw(
                p,
                &world_view,
                &device_view,
                run.as_deref(),
                &input,
                step,
                show_circle,
                stacked,
                dark,
                lang,
            );
        });
    }
}

/// The two corners of a rectangle `[x_min, y_min, x_max, y_max]` drawn from `a` to `b`,
/// labelled with their coordinates, the first `dy` points below its corner, the second above.
fn corner_labels(
    p: &mut Painter,
    [a, b]: [[f32; 2]; 2],
    r: &[Rational; 4],
    dy: f32,
    pal: &Palette,
) {
    for (at, (x, y), align, dy) in [
        (a, (&r[0], &r[1]), Align::Left, dy),
        (b, (&r[2], &r[3]), Align::Right, -dy),
    ] {
        let text = format!("({}, {})", display(x), display(y));
        let tag = pal.tag_in(pal.muted, 11.0, 0.85);
        p.label([at[0], at[1] + dy * p.ppp], &text, tag, align);
    }
}

#[allow(clippy::too_many_arguments)]
fn draw(
    p: &mut Painter,
    world: &View,
    device: &View,
    run: Option<&Wtv>,
    input: &WtvInput,
    step: usize,
    show_circle: bool,
    stacked: bool,
    dark: bool,
    lang: Lang,
) {
    let pal = Palette::new(dark);
    // The second half's origin in pixels: right of the first, or below it.
    let (second_x, second_y) = if stacked {
        (0.0, p.height() / 2.0)
    } else {
        (p.width() / 2.0, 0.0)
    };
    let (first_w, first_h) = if stacked {
        (p.width(), p.height() / 2.0)
    } else {
        (p.width() / 2.0, p.height())
    };
    // First half: the world with the window.
    let wlo = world.from_px([0.0, first_h]);
    let whi = world.from_px([first_w, 0.0]);
    let w = input.window.each_ref().map(f);
    grid(
        p,
        world,
        wlo,
        whi,
        nice_step_of((whi[0] - wlo[0]).max(whi[1] - wlo[1]), 8.0),
        &pal,
    );
    let wa = world.to_px([w[0], w[1]]);
    let wb = world.to_px([w[2], w[3]]);
    p.rect(wa, wb, with_alpha(pal.accent, 0.08));
    p.rect_outline(wa, wb, pal.accent, 2.0);
    corner_labels(p, [wa, wb], &input.window, 12.0, &pal);
    p.text(
        [12.0 * p.ppp, 14.0 * p.ppp],
        lang.pick("Window (world coordinates)", "Fenster (Weltkoordinaten)"),
        13.0,
        pal.text,
        Align::Left,
    );

    // Second half: the device with the viewport.
    p.rect(
        [second_x, second_y],
        [p.width(), p.height()],
        with_alpha(pal.grid, 0.25),
    );
    if stacked {
        p.line([0.0, second_y], [p.width(), second_y], pal.axis, 1.0, None);
    } else {
        p.line([second_x, 0.0], [second_x, p.height()], pal.axis, 1.0, None);
    }
    let v = input.viewport.each_ref().map(f);
    let va = device.to_px([v[0], v[1]]);
    let vb = device.to_px([v[2], v[3]]);
    p.rect(va, vb, pal.bg);
    p.rect_outline(va, vb, pal.candidate, 2.0);
    let dy = if input.y_axis == YAxis::Down {
        -12.0
    } else {
        12.0
    };
    corner_labels(p, [va, vb], &input.viewport, dy, &pal);
    let title = match input.y_axis {
        YAxis::Up => lang.pick("Viewport (device, y up)", "Viewport (Gerät, y nach oben)"),
        YAxis::Down => lang.pick(
            "Viewport (device, y down)",
            "Viewport (Gerät, y nach unten)",
        ),
    };
    p.text(
        [second_x + 12.0 * p.ppp, second_y + 14.0 * p.ppp],
        title,
        13.0,
        pal.text,
        Align::Left,
    );
    // The y axis direction arrow at the viewport's origin corner.
    let origin = device.to_px([v[0], v[1]]);
    let up = device.to_px([v[0], v[1] + (v[3] - v[1]) * 0.25]);
    p.arrow(origin, up, pal.muted, 1.5);
    let right = device.to_px([v[0] + (v[2] - v[0]) * 0.2, v[1]]);
    p.arrow(origin, right, pal.muted, 1.5);

    let current_row = run
        .and_then(|r| r.trace.steps.get(step))
        .and_then(|s| s.row);
    let shown = current_row.map_or(
        if run.is_some() && step + 1 >= run.map_or(0, |r| r.trace.steps.len()) {
            usize::MAX
        } else {
            0
        },
        |r| r + 1,
    );
    if let Some(r) = run {
        let m = r
            .viewport_from_window
            .each_ref()
            .map(|row| row.each_ref().map(f));
        let map = |q: [f64; 2]| [m[0][0] * q[0] + m[0][2], m[1][1] * q[1] + m[1][2]];
        let ir = r.image_rect.each_ref().map(f);
        if input.letterbox {
            let a = device.to_px([ir[0], ir[1]]);
            let b = device.to_px([ir[2], ir[3]]);
            p.rect_outline(a, b, pal.accent, 1.5);
        }
        // The window's outline and test circle, mapped: a circle becomes an ellipse when the
        // aspect ratios differ.
        let wrect = [[w[0], w[1]], [w[2], w[1]], [w[2], w[3]], [w[0], w[3]]];
        let dev: Vec<[f32; 2]> = wrect.iter().map(|q| device.to_px(map(*q))).collect();
        p.polyline(&dev, true, with_alpha(pal.accent, 0.7), 1.5, Some(4.0));
        if show_circle {
            let c = [f64::midpoint(w[0], w[2]), f64::midpoint(w[1], w[3])];
            let rad = ((w[2] - w[0]).min(w[3] - w[1])) * 0.35;
            let circle: Vec<[f64; 2]> = (0..64)
                .map(|k| {
                    let t = k as f64 / 64.0 * std::f64::consts::TAU;
                    [c[0] + rad * t.cos(), c[1] + rad * t.sin()]
                })
                .collect();
            let wc: Vec<[f32; 2]> = circle.iter().map(|q| world.to_px(*q)).collect();
            p.polyline(&wc, true, with_alpha(pal.warn, 0.8), 1.5, None);
            let dc: Vec<[f32; 2]> = circle.iter().map(|q| device.to_px(map(*q))).collect();
            p.polyline(&dc, true, with_alpha(pal.warn, 0.8), 1.5, None);
        }
        // Polygon through the points, and its image.
        if input.points.len() >= 3 {
            for (points, frame) in [(&input.points, &world), (&r.images, &device)] {
                let px: Vec<[f32; 2]> = points
                    .iter()
                    .map(|q| frame.to_px(q.each_ref().map(f)))
                    .collect();
                p.polyline(&px, true, with_alpha(pal.text, 0.35), 1.2, None);
            }
        }
        for (i, (pt, q)) in input.points.iter().zip(&r.images).enumerate() {
            let is_current = current_row == Some(i);
            let mapped = i < shown;
            let color = if is_current { pal.current } else { pal.accent };
            let a = world.to_px(pt.each_ref().map(f));
            p.disc(a, if is_current { 6.0 } else { 4.5 }, color);
            p.circle(a, 7.5, pal.handle, 1.2);
            // A point's name and coordinates, above right of it.
            let name = |p: &mut Painter, at: [f32; 2], n: &str, c: &[Rational; 2]| {
                let text = format!("{n}{} ({}, {})", i + 1, display(&c[0]), display(&c[1]));
                let pos = [at[0] + 9.0 * p.ppp, at[1] - 11.0 * p.ppp];
                p.label(pos, &text, pal.tag(11.0, 0.85), Align::Left);
            };
            name(p, a, "P", pt);
            if mapped {
                let b = device.to_px(q.each_ref().map(f));
                p.disc(b, if is_current { 6.0 } else { 4.5 }, color);
                name(p, b, "Q", q);
                if is_current {
                    p.line(a, b, with_alpha(pal.current, 0.6), 1.5, Some(5.0));
                }
            }
        }
        if !r.aspect_equal && !input.letterbox {
            let msg = lang.pick(
                "aspect ratios differ: distorted",
                "Seitenverhältnisse verschieden: verzerrt",
            );
            p.label(
                [p.width() - 10.0 * p.ppp, p.height() - 14.0 * p.ppp],
                msg,
                pal.tag_in(pal.warn, 12.0, 0.9),
                Align::Right,
            );
        }
    }
}

impl SteppedPanel for WtvPanel {
    shell_regions!(WtvPanel, WtvAlgo, Wtv, "wtv");

    plain_input!(load_exact);
}

impl WtvPanel {
    /// The most points the panel takes (its controls add no more).
    pub const MAX_POINTS: usize = 12;

    /// Bounds a saved state to what the panel supports; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        super::bounds::len(
            &mut self.input.points,
            Self::MAX_POINTS,
            "input.points",
            &mut changed,
        );
        let limit = cg_core::clip::MAX_COORD;
        super::bounds::rationals(
            self.input
                .window
                .iter_mut()
                .chain(self.input.viewport.iter_mut())
                .chain(self.input.points.iter_mut().flatten()),
            limit,
            "input",
            &mut changed,
        );
        changed
    }
}
