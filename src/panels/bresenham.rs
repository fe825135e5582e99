//! Panel 7.3: midpoint / Bresenham line rasterisation on a pixel grid with draggable endpoints.

use super::presets_ui;
use super::shell::{CanvasView, Shell, SteppedPanel, algorithm, shell_regions};
use crate::canvas::pixels::{PixelRange, grown_bounds};
use crate::canvas::{
    Align, Painter, Palette, View, drag_handles, hash_of, move_endpoint, with_alpha,
};
use crate::widgets::number::int_edit;
use cg_core::Lang;
use cg_core::bresenham::{self, Bresenham, BresenhamError, BresenhamInput, Ties};
use cg_core::i18n::text;
use serde::{Deserialize, Serialize};

/// The Bresenham panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct BresenhamPanel {
    /// The line the user entered.
    pub input: BresenhamInput,
    /// Player, run, canvas (only the player is saved).
    #[serde(flatten)]
    pub shell: Shell<BresenhamAlgo>,
    /// Draw the ideal line.
    pub show_ideal: bool,
    /// Draw the pixel centres.
    pub show_centres: bool,
    /// The grid region shown, kept still while dragging.
    #[serde(skip)]
    bounds: Option<([f64; 2], [f64; 2])>,
    /// The endpoint being dragged (0 = start, 1 = end).
    #[serde(skip)]
    dragging: Option<usize>,
}

impl Default for BresenhamPanel {
    fn default() -> Self {
        Self {
            input: BresenhamInput::default(),
            shell: Shell::default(),
            show_ideal: true,
            show_centres: true,
            bounds: None,
            dragging: None,
        }
    }
}

algorithm! {
    /// The midpoint algorithm of the core.
    BresenhamAlgo: BresenhamInput => Bresenham, BresenhamError;
    run: bresenham::bresenham
}

impl BresenhamPanel {
    /// The current run, if valid.
    pub fn run(&self) -> Option<&Bresenham> {
        self.shell.run()
    }

    /// The screen position of grid point `p` in the last frame (for tests and tooltips).
    pub fn screen_of(&self, p: [i64; 2]) -> Option<egui::Pos2> {
        self.shell.screen_of([p[0] as f64, p[1] as f64])
    }

    fn controls(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let before = self.input;
        let r = -999..=999;
        ui.label(egui::RichText::new("P₀").strong());
        int_edit(ui, &mut self.input.from[0], r.clone(), "x₀");
        int_edit(ui, &mut self.input.from[1], r.clone(), "y₀");
        ui.add_space(8.0);
        ui.label(egui::RichText::new("P₁").strong());
        int_edit(ui, &mut self.input.to[0], r.clone(), "x₁");
        int_edit(ui, &mut self.input.to[1], r, "y₁");
        ui.add_space(8.0);
        ui.label(lang.pick("Tie d = 0:", "Grenzfall d = 0:"));
        ui.radio_value(&mut self.input.ties, Ties::Ne, "NE")
            .on_hover_text(lang.pick(
                "d ≥ 0 steps NE (course rule)",
                "d ≥ 0 geht nach NE (Kursregel)",
            ));
        ui.radio_value(&mut self.input.ties, Ties::E, "E")
            .on_hover_text(lang.pick("d ≤ 0 steps E (Foley)", "d ≤ 0 geht nach E (Foley)"));
        ui.add_space(8.0);
        let presets = bresenham::presets();
        let names: Vec<String> = presets.iter().map(|(k, _)| text(k, lang)).collect();
        let current = presets.iter().position(|(_, p)| *p == self.input);
        if let Some(i) = presets_ui(ui, "bresenham", &names, current, lang) {
            self.input = presets[i].1;
            self.bounds = None;
        }
        ui.add_space(8.0);
        ui.checkbox(
            &mut self.show_ideal,
            lang.pick("ideal line", "ideale Linie"),
        );
        ui.checkbox(
            &mut self.show_centres,
            lang.pick("pixel centres", "Pixelmitten"),
        );
        if self.input != before {
            self.shell.pending_step = Some(0);
            if self.dragging.is_none() {
                self.bounds = None;
            }
        }
    }

    fn fit_bounds(&self) -> ([f64; 2], [f64; 2]) {
        let [x0, y0] = self.input.from;
        let [x1, y1] = self.input.to;
        let line = (
            [x0.min(x1) as f64, y0.min(y1) as f64],
            [x0.max(x1) as f64, y0.max(y1) as f64],
        );
        // At least a 14 × 9 grid, one cell of margin.
        grown_bounds(line, [8.0, 6.0])
    }

    fn canvas(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let (response, ppp, size) = CanvasView::allocate(ui, rect);
        let (lo, hi) = self.bounds.unwrap_or_else(|| self.fit_bounds());
        self.bounds = Some((lo, hi));
        let view = View::fit(
            [lo[0] - 0.5, lo[1] - 0.5],
            [hi[0] + 0.5, hi[1] + 0.5],
            size,
            28.0 * ppp,
            false,
        );
        let shown = CanvasView { rect, view, ppp };
        self.shell.last_view = Some(shown);
        let to_model = |pos: egui::Pos2| shown.model_from_ui(pos);
        let to_screen = |p: [f64; 2]| shown.ui_from_model(p);

        // Dragging an endpoint snaps it to the nearest pixel.
        let handles =
            [self.input.from, self.input.to].map(|e| to_screen([e[0] as f64, e[1] as f64]));
        if let Some((i_handle, pos)) = drag_handles(ui, &response, &mut self.dragging, &handles) {
            let m = to_model(pos);
            let snapped = [m[0].round() as i64, m[1].round() as i64];
            let i = &mut self.input;
            if move_endpoint(&mut i.from, &mut i.to, i_handle, snapped) {
                // Show the whole line while dragging.
                self.shell.show_outcome(&self.input);
            }
        }
        let hover_cell = ui
            .input(|i| i.pointer.hover_pos())
            .filter(|p| rect.contains(*p))
            .map(|p| {
                let m = to_model(p);
                [m[0].round() as i64, m[1].round() as i64]
            });

        let dark = ui.visuals().dark_mode;
        let key = hash_of(
            &(
                self.input,
                step,
                self.show_ideal,
                self.show_centres,
                dark,
                lo,
                hi,
                lang,
            ),
            0,
        );
        let run = self.shell.memo.ok_arc();
        let run = run.as_deref();
        let (show_ideal, show_centres, input) = (self.show_ideal, self.show_centres, self.input);
        self.shell.canvas.show(ui, rect, key, |p| {
            draw(
                p,
                &view,
                run,
                step,
                &input,
                show_ideal,
                show_centres,
                dark,
                lang,
            );
        });
        if let Some(c) = hover_cell {
            let [cx, cy] = c;
            response.on_hover_text_at_pointer(format!("({cx}, {cy})"));
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn draw(
    p: &mut Painter,
    view: &View,
    run: Option<&Bresenham>,
    step: usize,
    input: &BresenhamInput,
    show_ideal: bool,
    show_centres: bool,
    dark: bool,
    lang: Lang,
) {
    let pal = Palette::new(dark);
    let cell = view.scale as f32;
    // The grid fills the canvas; a band at the left and the bottom holds the coordinates.
    let band_left = 30.0 * p.ppp;
    let band_bottom = 22.0 * p.ppp;
    let px = PixelRange::visible(
        view,
        [band_left, 0.0],
        [p.width(), p.height() - band_bottom],
    );
    let PixelRange {
        x_lo, y_lo, y_hi, ..
    } = px;
    // Cells: pixel (x, y) is the square around the integer point.
    let frame = run.and_then(|r| r.frames.get(step)).copied();
    let plotted = frame.map_or(0, |f| f.plotted);
    if let Some(r) = run {
        for (i, px) in r.plot_order.iter().take(plotted).enumerate() {
            let a = view.to_px([px[0] as f64 - 0.5, px[1] as f64 - 0.5]);
            let b = view.to_px([px[0] as f64 + 0.5, px[1] as f64 + 0.5]);
            let color = if i + 1 == plotted {
                pal.current
            } else {
                with_alpha(pal.accent, 0.85)
            };
            p.rect(a, b, color);
        }
    }
    // Grid lines on the cell borders.
    px.cell_borders(p, view, pal.grid);
    // Coordinates along the bottom and the left.
    let every = if cell < 18.0 * p.ppp { 5 } else { 1 };
    let label_size = 11.0_f32.min(cell / p.ppp * 0.55).max(8.0);
    px.column_numbers(p, view, every, (label_size, 10.0 * p.ppp), pal.muted);
    for y in y_lo..=y_hi {
        if y % every == 0 {
            let at = view.to_px([x_lo as f64 - 0.5, y as f64]);
            p.fitted_text(
                [at[0] - 6.0 * p.ppp, at[1]],
                &y.to_string(),
                label_size,
                pal.muted,
                Align::Right,
            );
        }
    }
    if show_centres {
        px.centres(p, view, 1.3, with_alpha(pal.axis, 0.7));
    }
    let from = [input.from[0] as f64, input.from[1] as f64];
    let to = [input.to[0] as f64, input.to[1] as f64];
    if show_ideal {
        p.line(view.to_px(from), view.to_px(to), pal.ideal, 2.0, None);
    }
    // Endpoint handles, labelled on the side away from the line.
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let len = (dx * dx + dy * dy).sqrt().max(1e-9);
    let dir = if len < 1e-6 {
        [1.0, 1.0]
    } else {
        [dx / len, dy / len]
    };
    for (name, q, sign) in [("P₀", from, -1.0), ("P₁", to, 1.0)] {
        let at = view.to_px(q);
        p.circle(at, 7.0, pal.handle, 2.0);
        let text = format!("{name} ({}, {})", q[0], q[1]);
        let off = 0.9 * sign;
        let anchor = view.to_px([q[0] + dir[0] * off, q[1] + dir[1] * off]);
        let align = if dir[0] * sign < -0.3 {
            Align::Right
        } else if dir[0] * sign > 0.3 {
            Align::Left
        } else {
            Align::Center
        };
        p.label(anchor, &text, pal.tag(12.0, 0.85), align);
    }
    if let Some(f) = frame {
        if let Some(cands) = f.candidates {
            for (i, c) in cands.iter().enumerate() {
                let a = view.to_px([c[0] as f64 - 0.5, c[1] as f64 - 0.5]);
                let b = view.to_px([c[0] as f64 + 0.5, c[1] as f64 + 0.5]);
                let chosen = f.chosen == Some(i);
                let (color, width) = if chosen {
                    (pal.chosen, 3.5)
                } else {
                    (pal.candidate, 1.8)
                };
                let inset = 2.0 * p.ppp;
                p.rect_outline(
                    [a[0] + inset, a[1] - inset],
                    [b[0] - inset, b[1] + inset],
                    color,
                    width,
                );
                let name = if i == 0 { "E" } else { "NE" };
                let centre = view.to_px([c[0] as f64, c[1] as f64]);
                p.label(centre, name, pal.tag(12.0, 0.8), Align::Center);
            }
        }
        if let Some(m) = f.midpoint {
            let at = view.to_px(m);
            p.disc(at, 4.5, pal.ideal);
            p.circle(at, 4.5, pal.bg, 1.5);
            p.label(
                [at[0] + 8.0 * p.ppp, at[1]],
                "M",
                pal.tag_in(pal.ideal, 12.0, 0.8),
                Align::Left,
            );
        }
    }
    let hint = lang.pick("drag P₀ or P₁", "P₀ oder P₁ ziehen");
    p.text(
        [p.width() - 8.0 * p.ppp, 12.0 * p.ppp],
        hint,
        11.0,
        pal.muted,
        Align::Right,
    );
}

impl SteppedPanel for BresenhamPanel {
    shell_regions!(
        BresenhamPanel,
        BresenhamAlgo,
        Bresenham,
        "bresenham",
        controls,
        canvas
    );

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        crate::panels::practice::load_plain(&mut self.input, input)
    }

    fn input(&self, _lang: Lang) -> Result<BresenhamInput, String> {
        Ok(self.input)
    }
}

impl BresenhamPanel {
    /// Bounds a saved state to what the controls produce; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        for v in [&mut self.input.from, &mut self.input.to] {
            for c in v.iter_mut() {
                super::bounds::int(c, -999, 999, "input", &mut changed);
            }
        }
        changed.dedup();
        changed
    }
}
