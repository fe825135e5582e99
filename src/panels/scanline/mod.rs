//! Panel 7.4: scanline polygon fill with the edge table (ET) and the active edge table (AET).
//!
//! The polygon is edited on the pixel grid (click adds a vertex, drag moves one, right click
//! deletes one) or in the vertex list; the player walks the scanlines from bottom to top. The
//! canvas fills the rows up to the current one, marks the current scanline with its exact
//! intersections `s_x = x + k/Δy` and labels every edge by its ID; beside it the ET and the AET
//! of the current scanline, in the course's column order.

use super::Env;
use super::shell::{Shell, SteppedPanel, algorithm, shell_regions};
use cg_core::Lang;
use cg_core::scanline::{
    self, ActiveEdge, Removal, Rule, ScanlineError, ScanlineFill, ScanlineInput,
};
use serde::{Deserialize, Serialize};

mod canvas;
mod controls;
mod tables;

/// The largest coordinate the vertex fields accept.
const COORD_LIMIT: i64 = 500;

/// Colours given to new vertices in Gouraud mode, in turn.
const VERTEX_COLOURS: [[f64; 3]; 8] = [
    [0.9, 0.1, 0.1],
    [0.1, 0.75, 0.2],
    [0.15, 0.3, 0.95],
    [0.95, 0.85, 0.1],
    [0.1, 0.8, 0.85],
    [0.85, 0.2, 0.8],
    [1.0, 1.0, 1.0],
    [0.0, 0.0, 0.0],
];

/// The scanline fill panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct ScanlinePanel {
    /// Player, run, canvas (only the player is saved).
    #[serde(flatten)]
    pub shell: Shell<ScanlineAlgo>,
    /// The vertices `P1, P2, …`; the last edge runs back to `P1`.
    pub vertices: Vec<[i64; 2]>,
    /// False while a new polygon is being clicked in: nothing is filled until it is closed.
    pub closed: bool,
    /// Which pixels count as filled.
    pub rule: Rule,
    /// When the edges with `y_max = y` leave the AET (after drawing: the teaching mode).
    pub removal: Removal,
    /// Interpolate the vertex colours (Gouraud).
    pub gouraud: bool,
    /// One colour per vertex (kept in step with `vertices`), used when `gouraud` is on.
    pub colours: Vec<[f64; 3]>,
    /// The grid region shown, kept still while editing on the canvas.
    #[serde(skip)]
    bounds: Option<([f64; 2], [f64; 2])>,
    /// The vertex being dragged.
    #[serde(skip)]
    dragging: Option<usize>,
    /// Decimal places of shown decimals (from the app settings).
    #[serde(skip)]
    decimals: usize,
    /// The UI language (from the app settings), for the messages of invalid input.
    #[serde(skip)]
    lang: Lang,
    /// The width of a vertex in the list, as last drawn (a vertex never breaks across rows).
    #[serde(skip)]
    chip_width: f32,
}

impl Default for ScanlinePanel {
    fn default() -> Self {
        let input = ScanlineInput::default();
        let n = input.vertices.len();
        Self {
            shell: Shell::default(),
            vertices: input.vertices,
            closed: true,
            rule: input.rule,
            removal: input.removal,
            gouraud: false,
            colours: default_colours(n),
            bounds: None,
            dragging: None,
            decimals: 4,
            lang: Lang::De,
            chip_width: 180.0,
        }
    }
}

fn default_colours(n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|i| VERTEX_COLOURS[i % VERTEX_COLOURS.len()])
        .collect()
}

/// `s_x` as the course writes it and as a decimal: `2 + 2/6 ≈ 2.333`, `9 + 2/4 = 9.5`, `6`.
fn sx_label(a: &ActiveEdge, decimals: usize) -> String {
    let exact = a.sx_text();
    if a.k == 0 {
        return exact;
    }
    match a.sx.terminating_decimal(decimals.max(1)) {
        Some(d) => format!("{exact} = {d}"),
        None => format!(
            "{exact} ≈ {}",
            cg_core::trace::format_decimal(a.sx.to_f64(), decimals.clamp(1, 3))
        ),
    }
}

/// The distance from `p` to the segment `a b`.
fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (qx, qy) = (a[0] + t * dx, a[1] + t * dy);
    ((p[0] - qx).powi(2) + (p[1] - qy).powi(2)).sqrt()
}

fn to_f(p: [i64; 2]) -> [f64; 2] {
    [p[0] as f64, p[1] as f64]
}

/// What the user did to the polygon this frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Edit {
    /// A field, a setting or a button: stay on the step shown.
    Form,
    /// A preset or a new polygon: start at the first scanline.
    Restart,
    /// On the canvas: show the whole fill.
    Canvas,
}

algorithm! {
    /// The scanline fill of the core.
    ScanlineAlgo: ScanlineInput => ScanlineFill, ScanlineError;
    run: scanline::scanline
}

impl ScanlinePanel {
    /// The input of the core for the current settings.
    pub fn input(&self) -> ScanlineInput {
        ScanlineInput {
            vertices: self.vertices.clone(),
            rule: self.rule,
            removal: self.removal,
            colours: self.gouraud.then(|| self.colours.clone()),
        }
    }

    /// The current run, if the polygon is closed and valid.
    pub fn run(&self) -> Option<&ScanlineFill> {
        self.shell.memo.ok()
    }

    /// The screen position of grid point `p` in the last frame (for tests).
    pub fn screen_of(&self, p: [i64; 2]) -> Option<egui::Pos2> {
        self.shell.screen_of(to_f(p))
    }

    /// Loads preset `i` of the core: its polygon, its colours (which turn Gouraud on) and the
    /// teaching mode if it asks for it; the rule stays as chosen.
    pub fn load_preset(&mut self, i: usize) {
        let presets = scanline::presets();
        let Some((_, input)) = presets.get(i) else {
            return;
        };
        self.vertices.clone_from(&input.vertices);
        self.closed = true;
        if input.removal == Removal::AfterDrawing {
            self.removal = Removal::AfterDrawing;
        }
        match &input.colours {
            Some(c) => {
                self.colours.clone_from(c);
                self.gouraud = true;
            }
            None => self.colours = default_colours(self.vertices.len()),
        }
        self.bounds = None;
        self.shell.pending_step = Some(0);
    }

    /// Adds a vertex at `p`: appended while drawing a new polygon, else inserted into the
    /// nearest edge (with the mean colour of its ends).
    pub fn add_vertex(&mut self, p: [i64; 2]) {
        let n = self.vertices.len();
        if n >= Self::MAX_VERTICES {
            return;
        }
        if !self.closed || n < 2 {
            self.vertices.push(p);
            self.colours.push(VERTEX_COLOURS[n % VERTEX_COLOURS.len()]);
            return;
        }
        let q = to_f(p);
        let mut best = (f64::INFINITY, n - 1);
        for i in 0..n {
            let d = segment_distance(q, to_f(self.vertices[i]), to_f(self.vertices[(i + 1) % n]));
            if d < best.0 - 1e-9 {
                best = (d, i);
            }
        }
        let i = best.1;
        let (ca, cb) = (
            self.colours.get(i).copied().unwrap_or([1.0; 3]),
            self.colours.get((i + 1) % n).copied().unwrap_or([1.0; 3]),
        );
        self.vertices.insert(i + 1, p);
        let mean = [0, 1, 2].map(|c| f64::midpoint(ca[c], cb[c]));
        self.colours.insert((i + 1).min(self.colours.len()), mean);
    }

    /// Deletes vertex `i`.
    pub fn delete_vertex(&mut self, i: usize) {
        if i < self.vertices.len() {
            self.vertices.remove(i);
        }
        if i < self.colours.len() {
            self.colours.remove(i);
        }
    }

    /// Turns the polygon by 90° counter-clockwise about an integer point near its centre.
    fn rotate(&mut self) {
        let (Some(x0), Some(x1), Some(y0), Some(y1)) = (
            self.vertices.iter().map(|v| v[0]).min(),
            self.vertices.iter().map(|v| v[0]).max(),
            self.vertices.iter().map(|v| v[1]).min(),
            self.vertices.iter().map(|v| v[1]).max(),
        ) else {
            return;
        };
        let (cx, cy) = ((x0 + x1).div_euclid(2), (y0 + y1).div_euclid(2));
        for v in &mut self.vertices {
            *v = [cx - (v[1] - cy), cy + (v[0] - cx)];
        }
    }
    /// After an edit: recompute, pick the step to show, refit the grid when needed.
    fn changed(&mut self, edit: Edit) {
        if edit == Edit::Restart {
            self.bounds = None;
        }
        let _ = SteppedPanel::refresh(self, self.lang);
        match edit {
            Edit::Restart => self.shell.pending_step = Some(0),
            Edit::Canvas => self.shell.pending_step = self.shell.last_step(),
            Edit::Form => {}
        }
        // A vertex typed outside the grid shown: fit the grid again (not while dragging).
        if self.dragging.is_none()
            && let Some((lo, hi)) = self.bounds
            && self.vertices.iter().any(|v| {
                (v[0] as f64) < lo[0]
                    || (v[0] as f64) > hi[0]
                    || (v[1] as f64) < lo[1]
                    || (v[1] as f64) > hi[1]
            })
        {
            self.bounds = None;
        }
    }

    fn fit_bounds(&self) -> ([f64; 2], [f64; 2]) {
        let xs = self.vertices.iter().map(|v| v[0]);
        let ys = self.vertices.iter().map(|v| v[1]);
        let polygon = match (xs.clone().min(), xs.max(), ys.clone().min(), ys.max()) {
            (Some(x0), Some(x1), Some(y0), Some(y1)) => {
                ([x0 as f64, y0 as f64], [x1 as f64, y1 as f64])
            }
            _ => ([0.0, 0.0], [16.0, 12.0]),
        };
        // At least a 13 × 10 grid, one cell of margin.
        crate::canvas::pixels::grown_bounds(polygon, [12.0, 9.0])
    }

    /// The central region: the canvas, and the ET and AET beside or below it.
    fn central_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let full = ui.available_rect_before_wrap();
        let run = self.shell.memo.ok_arc();
        let side = full.width() >= 860.0;
        let (canvas_rect, tables_rect) = if side {
            let w = 390.0f32.min(full.width() * 0.45);
            let (c, t) = full.split_left_right_at_x(full.max.x - w);
            (c, t.shrink2(egui::vec2(6.0, 0.0)))
        } else {
            // Title, header, the rows, and the lines under the tables (legend, dropped edges;
            // spans).
            let want = run.as_ref().map_or(0.0, |r| {
                let (aet, removed) = r
                    .rows
                    .get(step)
                    .map_or((0, 0), |row| (row.aet.len(), row.removed.len()));
                let et = r.edge_table.len() as f32 + 1.0 + 0.85 * r.dropped.len() as f32;
                let aet = (aet.max(1) + usize::from(removed > 0)) as f32 + 1.0;
                let line = ui.text_style_height(&egui::TextStyle::Monospace) + 4.0;
                30.0 + line * (1.0 + et.max(aet)) + 14.0
            });
            // The canvas keeps its minimum height; the tables scroll in what is left.
            let h = want
                .min(full.height() * 0.42)
                .min((full.height() - super::MIN_CANVAS.y).max(0.0));
            let (c, t) = full.split_top_bottom_at_y(full.max.y - h);
            (c, t.shrink2(egui::vec2(0.0, 2.0)))
        };
        let mut canvas_ui = ui.new_child(egui::UiBuilder::new().max_rect(canvas_rect));
        self.canvas_ui(&mut canvas_ui, canvas_rect, step, lang);
        if let Some(r) = run
            && tables_rect.height() > 20.0
        {
            let mut t = ui.new_child(
                egui::UiBuilder::new()
                    .max_rect(tables_rect)
                    .layout(egui::Layout::top_down(egui::Align::Min)),
            );
            egui::ScrollArea::both()
                .id_salt("scanline-tables")
                .auto_shrink([false, false])
                .show(&mut t, |ui| {
                    if side {
                        self.tables_ui(ui, &r, step, lang, true);
                    } else {
                        ui.horizontal_top(|ui| self.tables_ui(ui, &r, step, lang, false));
                    }
                });
        }
        ui.advance_cursor_after_rect(full);
    }
}

impl SteppedPanel for ScanlinePanel {
    shell_regions!(access ScanlineAlgo, Scanline, "scanline");

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        let Ok(i) = serde_json::from_value::<cg_core::scanline::ScanlineInput>(input.clone())
        else {
            return false;
        };
        self.vertices = i.vertices;
        self.rule = i.rule;
        self.removal = i.removal;
        self.gouraud = false;
        self.closed = true;
        true
    }

    fn task_rules(&self) -> Vec<super::practice::Rule> {
        if self.removal != Removal::AfterDrawing {
            return Vec::new();
        }
        vec![super::practice::Rule {
            args: vec!["--remove-after-drawing".into()],
            en: "the edges with y_max = y are removed after drawing scanline y, as in the course's loop",
            de: "die Kanten mit y_max = y werden nach dem Zeichnen der Scanline y entfernt, wie in der Schleife des Kurses",
        }]
    }

    fn input(&self, lang: Lang) -> Result<ScanlineInput, String> {
        if !self.closed {
            return Err(format!(
                "{} ({} {})",
                lang.pick(
                    "The polygon is open: click its vertices on the grid, then click P₁ or “Close polygon”",
                    "Das Polygon ist offen: Eckpunkte auf das Raster klicken, dann P₁ oder „Polygon schließen“ klicken",
                ),
                self.vertices.len(),
                lang.pick("vertices so far", "Eckpunkte bisher"),
            ));
        }
        Ok(self.input())
    }

    /// Keeps one colour per vertex (a vertex added or removed elsewhere).
    fn before_run(&mut self) {
        if self.colours.len() != self.vertices.len() {
            let n = self.vertices.len();
            let mut c = std::mem::take(&mut self.colours);
            c.truncate(n);
            let start = c.len();
            c.extend(default_colours(n).into_iter().skip(start));
            self.colours = c;
        }
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        self.decimals = env.decimals;
        self.lang = env.lang;
        ScanlinePanel::controls_ui(self, ui, env.lang);
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, env: Env) {
        ScanlinePanel::central_ui(self, ui, step, env.lang);
    }
}

impl ScanlinePanel {
    /// The most vertices the panel takes (its controls add no more): every vertex is labelled
    /// on the canvas and has a row in the vertex list.
    pub const MAX_VERTICES: usize = 64;

    /// Bounds a saved state to what the panel supports; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        super::bounds::len(
            &mut self.vertices,
            Self::MAX_VERTICES,
            "vertices",
            &mut changed,
        );
        for v in &mut self.vertices {
            for c in v.iter_mut() {
                super::bounds::int(c, -COORD_LIMIT, COORD_LIMIT, "vertices", &mut changed);
            }
        }
        super::bounds::len(
            &mut self.colours,
            Self::MAX_VERTICES,
            "colours",
            &mut changed,
        );
        for c in self.colours.iter_mut().flatten() {
            super::bounds::float(c, 0.0, 1.0, 0.5, "colours", &mut changed);
        }
        changed.dedup();
        changed
    }
}
