//! The scanline panel's canvas: the pixel grid, the polygon and its handles, the spans and
//! crossings of the step, the labels.

use super::{COORD_LIMIT, Edit, ScanlinePanel, sx_label, to_f};
use crate::canvas::Tag;
use crate::canvas::pixels::PixelRange;
use crate::canvas::text::subscript;
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use crate::panels::shell::CanvasView;
use cg_core::Lang;
use cg_core::scanline::{Removal, ScanlineFill, ScanlineRow};

impl ScanlinePanel {
    pub(super) fn canvas_ui(
        &mut self,
        ui: &mut egui::Ui,
        rect: egui::Rect,
        step: usize,
        lang: Lang,
    ) {
        let (response, ppp, size) = CanvasView::allocate(ui, rect);
        let (lo, hi) = self.bounds.unwrap_or_else(|| self.fit_bounds());
        self.bounds = Some((lo, hi));
        // Room for the coordinates at the left and the bottom, and for the legend lines at the
        // top (the scanline; the teaching mode; Gouraud).
        let legend_lines = if self.closed {
            1 + usize::from(self.removal == Removal::AfterDrawing) + usize::from(self.gouraud)
        } else {
            0
        };
        let top = (17.0 * legend_lines as f32 + 8.0) * ppp;
        let view = View::fit(
            [lo[0] - 0.5, lo[1] - 0.5],
            [hi[0] + 0.5, hi[1] + 0.5],
            [size[0] - 26.0 * ppp, size[1] - 18.0 * ppp - top],
            14.0 * ppp,
            false,
        )
        .offset_px(26.0 * ppp, top);
        let shown = CanvasView { rect, view, ppp };
        self.shell.last_view = Some(shown);
        let to_model = |pos: egui::Pos2| shown.model_from_ui(pos);
        let to_screen = |p: [f64; 2]| shown.ui_from_model(p);
        let snap = |pos: egui::Pos2| {
            let m = to_model(pos);
            [
                (m[0].round() as i64).clamp(-COORD_LIMIT, COORD_LIMIT),
                (m[1].round() as i64).clamp(-COORD_LIMIT, COORD_LIMIT),
            ]
        };
        let verts = self.vertices.clone();
        let near = |pos: egui::Pos2| -> Option<usize> {
            let mut best = None;
            let mut best_d = 12.0f32;
            for (i, v) in verts.iter().enumerate() {
                let d = to_screen(to_f(*v)).distance(pos);
                if d < best_d {
                    best_d = d;
                    best = Some(i);
                }
            }
            best
        };

        let mut edit = None;
        if response.drag_started()
            && let Some(pos) = ui.input(|i| i.pointer.press_origin())
        {
            self.dragging = near(pos);
        }
        if response.dragged()
            && let (Some(i), Some(pos)) = (self.dragging, response.interact_pointer_pos())
        {
            let p = snap(pos);
            if self.vertices.get(i).is_some_and(|v| *v != p) {
                self.vertices[i] = p;
                edit = Some(Edit::Canvas);
            }
        }
        if response.drag_stopped() {
            self.dragging = None;
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            match near(pos) {
                Some(0) if !self.closed && self.vertices.len() >= 3 => {
                    self.closed = true;
                    edit = Some(Edit::Restart);
                }
                Some(_) => {}
                None => {
                    self.add_vertex(snap(pos));
                    edit = Some(Edit::Canvas);
                }
            }
        }
        if response.secondary_clicked()
            && let Some(i) = response.interact_pointer_pos().and_then(near)
        {
            self.delete_vertex(i);
            edit = Some(Edit::Canvas);
        }
        if let Some(e) = edit {
            self.changed(e);
            if e == Edit::Restart {
                // Keep the grid where the polygon was clicked in.
                self.bounds = Some((lo, hi));
            }
        }
        let hover = ui
            .input(|i| i.pointer.hover_pos())
            .filter(|p| rect.contains(*p));
        let over_handle = hover.and_then(near).is_some();
        crate::canvas::edit_cursor(ui, &response, self.dragging.is_some(), over_handle);

        let dark = ui.visuals().dark_mode;
        let run = self.shell.memo.ok_arc();
        let input = self.input();
        let key = hash_of(
            &(&input, self.closed, step, dark, lang, lo, hi, self.decimals),
            4,
        );
        let scene = Scene {
            view: &view,
            run: run.as_deref(),
            step,
            vertices: &self.vertices,
            colours: self.gouraud.then_some(self.colours.as_slice()),
            closed: self.closed,
            dark,
            lang,
            decimals: self.decimals,
            top,
        };
        self.shell.canvas.show(ui, rect, key, |p| draw(p, &scene));
        if let Some(pos) = hover
            && self.dragging.is_none()
        {
            let [x, y] = snap(pos);
            let set = run
                .as_deref()
                .and_then(|r| r.row(y))
                .is_some_and(|row| row.spans.iter().any(|s| s[0] <= x && x <= s[1]));
            let state = if set {
                lang.pick("set", "gesetzt")
            } else {
                lang.pick("not set", "nicht gesetzt")
            };
            response.on_hover_text_at_pointer(format!("({x}, {y}): {state}"));
        }
    }
}

/// Everything the canvas shows.
pub(super) struct Scene<'a> {
    view: &'a View,
    run: Option<&'a ScanlineFill>,
    step: usize,
    vertices: &'a [[i64; 2]],
    colours: Option<&'a [[f64; 3]]>,
    closed: bool,
    dark: bool,
    lang: Lang,
    decimals: usize,
    /// Pixmap rows kept free at the top for the legend.
    top: f32,
}

pub(super) fn rgb_colour(c: [f64; 3]) -> tiny_skia::Color {
    let u = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    tiny_skia::Color::from_rgba8(u(c[0]), u(c[1]), u(c[2]), 255)
}

pub(super) fn overlaps(a: [f32; 4], b: [f32; 4]) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// The box of a label drawn with [`Painter::label`] at `pos` (left aligned).
pub(super) fn label_rect(p: &Painter, pos: [f32; 2], s: &str, size: f32) -> [f32; 4] {
    let w = p.text_width(s, size);
    let h = size * p.ppp * 1.35;
    let pad = 3.0 * p.ppp;
    [
        pos[0] - pad,
        pos[1] - h / 2.0,
        pos[0] + w + pad,
        pos[1] + h / 2.0,
    ]
}

/// Keeps a left-aligned label of width `w` inside the pixmap.
pub(super) fn clamp_x(p: &Painter, x: f32, w: f32) -> f32 {
    x.min(p.width() - w - 6.0 * p.ppp).max(30.0 * p.ppp)
}

/// Where the vertex names go: outward from the centre if that is free, else above, below,
/// right or left of the vertex; kept inside the pixmap; left anchors. `placed` gains them.
pub(super) fn vertex_labels(
    p: &Painter,
    pts: &[[f32; 2]],
    vertices: &[[i64; 2]],
    centroid: [f32; 2],
    placed: &mut Vec<[f32; 4]>,
) -> Vec<([f32; 2], String)> {
    let size = 11.0;
    let mut out = Vec::with_capacity(pts.len());
    for (i, (q, v)) in pts.iter().zip(vertices).enumerate() {
        let (dx, dy) = (q[0] - centroid[0], q[1] - centroid[1]);
        let len = (dx * dx + dy * dy).sqrt().max(1e-3);
        let (ux, uy) = (dx / len, dy / len);
        let t = format!("P{} ({}, {})", subscript(i + 1), v[0], v[1]);
        let w = p.text_width(&t, size);
        let gap = 15.0 * p.ppp;
        let outward = {
            let at = [q[0] + ux * gap, q[1] + uy * gap];
            let x = if ux < -0.35 {
                at[0] - w
            } else if ux > 0.35 {
                at[0]
            } else {
                at[0] - w / 2.0
            };
            [x, at[1]]
        };
        let candidates = [
            outward,
            [q[0] - w / 2.0, q[1] - gap],
            [q[0] - w / 2.0, q[1] + gap],
            [q[0] + gap, q[1]],
            [q[0] - gap - w, q[1]],
        ];
        let fit = |c: [f32; 2]| {
            [
                clamp_x(p, c[0], w),
                crate::canvas::fit_within(c[1], 10.0 * p.ppp, p.height() - 10.0 * p.ppp),
            ]
        };
        let pos = candidates
            .into_iter()
            .map(fit)
            .find(|c| {
                let r = label_rect(p, *c, &t, size);
                !placed.iter().any(|o| overlaps(*o, r))
            })
            .unwrap_or_else(|| fit(outward));
        placed.push(label_rect(p, pos, &t, size));
        out.push((pos, t));
    }
    out
}
pub(super) fn draw(p: &mut Painter, s: &Scene) {
    let pal = Palette::new(s.dark);
    let view = s.view;
    let lang = s.lang;
    let cell = view.scale as f32;
    let band_left = 26.0 * p.ppp;
    let band_bottom = 18.0 * p.ppp;
    let px = PixelRange::visible(
        view,
        [band_left, s.top],
        [p.width(), p.height() - band_bottom],
    );
    let PixelRange {
        x_lo,
        x_hi,
        y_lo,
        y_hi,
    } = px;
    let cell_rect = |x: i64, y: i64| {
        (
            view.to_px([x as f64 - 0.5, y as f64 - 0.5]),
            view.to_px([x as f64 + 0.5, y as f64 + 0.5]),
        )
    };
    let row = s.run.and_then(|r| r.rows.get(s.step));
    let current_y = row.map(|r| r.y);
    // The legend is drawn last, over the grid; its places are kept from the start, so the
    // vertex labels keep clear of it.
    let legend = legend_lines(s, &pal, current_y, row);
    for (k, (t, _)) in legend.iter().enumerate() {
        p.reserve_label(
            [band_left + 4.0 * p.ppp, legend_y(p, k)],
            t,
            11.0,
            Align::Left,
        );
    }

    // The pixels set so far: the rows below the current one, then the current one.
    if let Some(r) = s.run {
        for (i, rw) in r.rows.iter().enumerate().take(s.step + 1) {
            if rw.y < y_lo - 1 || rw.y > y_hi + 1 {
                continue;
            }
            let is_current = i == s.step;
            for &[a, b] in &rw.spans {
                for x in a.max(x_lo - 1)..=b.min(x_hi + 1) {
                    let (c0, c1) = cell_rect(x, rw.y);
                    let colour = match (s.colours.is_some(), is_current) {
                        (true, _) => r.colour_at(x, rw.y).map_or(pal.accent, rgb_colour),
                        (false, true) => with_alpha(pal.current, 0.9),
                        (false, false) => with_alpha(pal.accent, 0.55),
                    };
                    p.rect(c0, c1, colour);
                }
            }
            if is_current && s.colours.is_some() {
                for &[a, b] in &rw.spans {
                    let (c0, _) = cell_rect(a, rw.y);
                    let (_, c1) = cell_rect(b, rw.y);
                    p.rect_outline(c0, c1, pal.current, 2.5);
                }
            }
            // The teaching mode: what the correct order would set differently.
            if let Some(d) = &rw.difference {
                for &[a, b] in &d.missing {
                    for x in a.max(x_lo - 1)..=b.min(x_hi + 1) {
                        let (c0, c1) = cell_rect(x, rw.y);
                        p.rect(c0, c1, with_alpha(pal.ideal, 0.18));
                        let inset = 3.0 * p.ppp;
                        p.rect_outline(
                            [c0[0] + inset, c0[1] - inset],
                            [c1[0] - inset, c1[1] + inset],
                            pal.ideal,
                            1.5,
                        );
                    }
                }
                for &[a, b] in &d.extra {
                    for x in a.max(x_lo - 1)..=b.min(x_hi + 1) {
                        let (c0, c1) = cell_rect(x, rw.y);
                        p.line(c0, c1, pal.ideal, 2.0, None);
                        p.line([c0[0], c1[1]], [c1[0], c0[1]], pal.ideal, 2.0, None);
                    }
                }
            }
        }
    }

    // The current scanline as a band.
    if let Some(y) = current_y {
        let a = view.to_px([x_lo as f64 - 0.5, y as f64 - 0.5]);
        let b = view.to_px([x_hi as f64 + 0.5, y as f64 + 0.5]);
        p.rect(a, b, with_alpha(pal.current, 0.12));
    }

    // Grid lines on the cell borders, pixel centres, coordinates.
    if cell >= 4.0 * p.ppp {
        px.cell_borders(p, view, pal.grid);
    }
    if cell >= 12.0 * p.ppp {
        px.centres(p, view, 1.2, with_alpha(pal.axis, 0.6));
    }
    let every = [1, 2, 5, 10, 20, 50, 100]
        .into_iter()
        .find(|e| cell * *e as f32 >= 16.0 * p.ppp)
        .unwrap_or(200);
    let label_size = 11.0_f32.min(cell / p.ppp * 0.55).max(8.0);
    // Label boxes drawn so far, for the labels placed later to keep clear of.
    let mut placed: Vec<[f32; 4]> = Vec::new();
    let flagged: Vec<i64> = s
        .run
        .map(|r| r.differences.iter().map(|d| d.y).collect())
        .unwrap_or_default();
    px.column_numbers(p, view, every, (label_size, 9.0 * p.ppp), pal.muted);
    for y in y_lo..=y_hi {
        let at = view.to_px([x_lo as f64 - 0.5, y as f64]);
        let pos = [at[0] - 5.0 * p.ppp, at[1]];
        if Some(y) == current_y {
            let t = y.to_string();
            let w = p.text_width(&t, label_size + 1.0);
            p.label(
                [pos[0] - w, pos[1]],
                &t,
                Tag::new(label_size + 1.0, pal.text, with_alpha(pal.current, 0.8)),
                Align::Left,
            );
            placed.push(label_rect(p, [pos[0] - w, pos[1]], &t, label_size + 1.0));
        } else if flagged.contains(&y) {
            p.fitted_text(pos, &format!("!{y}"), label_size, pal.ideal, Align::Right);
        } else if y % every == 0 {
            p.fitted_text(pos, &y.to_string(), label_size, pal.muted, Align::Right);
        }
    }

    // The polygon: edges labelled by their ID, dropped ones dashed.
    let n = s.vertices.len();
    let pts: Vec<[f32; 2]> = s.vertices.iter().map(|v| view.to_px(to_f(*v))).collect();
    let centroid = if n == 0 {
        [0.0, 0.0]
    } else {
        let sx: f32 = pts.iter().map(|q| q[0]).sum();
        let sy: f32 = pts.iter().map(|q| q[1]).sum();
        [sx / n as f32, sy / n as f32]
    };
    let active: Vec<usize> = row
        .map(|r| r.aet.iter().map(|a| a.id).collect())
        .unwrap_or_default();
    let edges = if s.closed { n } else { n.saturating_sub(1) };
    let mut edge_tags = Vec::new();
    for i in 0..edges {
        let (a, b) = (pts[i], pts[(i + 1) % n]);
        let id = i + 1;
        let horizontal = s.vertices[i][1] == s.vertices[(i + 1) % n][1];
        let is_active = active.contains(&id);
        let (colour, width, dash) = if horizontal {
            (pal.muted, 1.6, Some(5.0))
        } else if is_active {
            (pal.ideal, 2.6, None)
        } else {
            (with_alpha(pal.ideal, 0.75), 1.6, None)
        };
        p.line(a, b, colour, width, dash);
        // The tag sits beside the edge, away from the polygon's centre and off the current
        // scanline (where the intersection label goes).
        let (ya, yb) = (s.vertices[i][1] as f64, s.vertices[(i + 1) % n][1] as f64);
        let t = [0.5f32, 0.3, 0.7, 0.2, 0.8]
            .into_iter()
            .find(|t| {
                current_y.is_none_or(|y| (ya + (yb - ya) * f64::from(*t) - y as f64).abs() >= 0.8)
            })
            .unwrap_or(0.5);
        let mid = [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = (dx * dx + dy * dy).sqrt().max(1e-3);
        let mut normal = [-dy / len, dx / len];
        if (mid[0] - centroid[0]) * normal[0] + (mid[1] - centroid[1]) * normal[1] < 0.0 {
            normal = [-normal[0], -normal[1]];
        }
        // A horizontal edge lies on a row of pixels: its tag goes to the next row out.
        let off = if horizontal {
            (cell * 0.9).max(12.0 * p.ppp)
        } else {
            12.0 * p.ppp
        };
        let at = [mid[0] + normal[0] * off, mid[1] + normal[1] * off];
        edge_tags.push((id, at, horizontal, is_active));
    }
    if !s.closed && n >= 2 {
        // The edge that closing would add.
        p.line(
            pts[n - 1],
            pts[0],
            with_alpha(pal.muted, 0.8),
            1.2,
            Some(3.0),
        );
    }
    for (id, at, horizontal, is_active) in edge_tags {
        let t = if horizontal {
            format!("{id} {}", lang.pick("dropped", "verworfen"))
        } else {
            id.to_string()
        };
        let size = 11.0;
        let w = p.text_width(&t, size);
        let pos = [at[0] - w / 2.0, at[1]];
        let (fg, bg) = if horizontal {
            (pal.muted, with_alpha(pal.bg, 0.9))
        } else if is_active {
            (pal.bg, pal.ideal)
        } else {
            (pal.ideal, with_alpha(pal.bg, 0.92))
        };
        p.label(pos, &t, Tag::new(size, fg, bg), Align::Left);
        placed.push(label_rect(p, pos, &t, size));
    }

    // Vertex handles and names: drawn last, placed before the intersection labels keep clear.
    for (i, q) in pts.iter().enumerate() {
        if let Some(c) = s.colours.and_then(|c| c.get(i)) {
            p.disc(*q, 6.0, rgb_colour(*c));
        }
    }
    for q in &pts {
        let r = 8.0 * p.ppp;
        placed.push([q[0] - r, q[1] - r, q[0] + r, q[1] + r]);
    }
    // Vertex names keep off the current scanline's pixels.
    let band = current_y.map(|y| {
        let a = view.to_px([x_lo as f64 - 0.5, y as f64 + 0.45]);
        let b = view.to_px([x_hi as f64 + 0.5, y as f64 - 0.45]);
        [a[0], a[1], b[0], b[1]]
    });
    let band_at = placed.len();
    placed.extend(band);
    let vertex_labels = vertex_labels(p, &pts, s.vertices, centroid, &mut placed);

    // The intersection labels sit beside the scanline, never on it: the band can go.
    if band.is_some() {
        placed.remove(band_at);
    }

    // The current scanline and its intersections s_x.
    if let (Some(rw), Some(y)) = (row, current_y) {
        let a = view.to_px([x_lo as f64 - 0.5, y as f64]);
        let b = view.to_px([x_hi as f64 + 0.5, y as f64]);
        p.line(a, b, pal.current, 2.0, None);
        let size = 11.0;
        let step_y = 17.0 * p.ppp;
        for (i, e) in rw.aet.iter().enumerate() {
            let at = view.to_px([e.sx.to_f64(), y as f64]);
            p.disc(at, 4.0, pal.text);
            p.disc(at, 2.6, pal.current);
            let t = format!("s{} = {}", subscript(e.id), sx_label(e, s.decimals));
            let w = p.text_width(&t, size);
            let x = clamp_x(p, at[0] - w / 2.0, w);
            // Left ends above the scanline, right ends below; further out where labels meet.
            let above = i % 2 == 0;
            let side = if above { -1.0 } else { 1.0 };
            let pos = [side, -side]
                .into_iter()
                .flat_map(|dir| (1..=3).map(move |level| dir * level as f32))
                .map(|k| [x, at[1] + step_y * k])
                .find(|pos| {
                    let r = label_rect(p, *pos, &t, size);
                    !placed.iter().any(|o| overlaps(*o, r))
                })
                .unwrap_or([x, at[1] + step_y * side]);
            let up = pos[1] < at[1];
            p.line(
                at,
                [at[0], pos[1] + if up { 7.0 } else { -7.0 } * p.ppp],
                with_alpha(pal.text, 0.5),
                1.0,
                None,
            );
            p.label(pos, &t, pal.tag(size, 0.92), Align::Left);
            placed.push(label_rect(p, pos, &t, size));
        }
    }

    for (q, (pos, t)) in pts.iter().zip(&vertex_labels) {
        p.circle(*q, 6.5, pal.handle, 2.0);
        p.label(*pos, t, pal.tag(11.0, 0.85), Align::Left);
    }

    // Hints and legend.
    let hint = if s.closed {
        lang.pick(
            "click: add a vertex · drag: move · right click: delete",
            "Klick: Eckpunkt einfügen · Ziehen: verschieben · Rechtsklick: löschen",
        )
    } else {
        lang.pick(
            "click the vertices one after another; click P₁ or “Close polygon” to fill",
            "Eckpunkte nacheinander anklicken; P₁ oder „Polygon schließen“ klicken zum Füllen",
        )
    };
    p.label(
        [p.width() - 6.0 * p.ppp, 10.0 * p.ppp],
        hint,
        pal.tag_in(pal.muted, 10.5, 0.85),
        Align::Right,
    );
    for (k, (t, colour)) in legend.iter().enumerate() {
        p.label(
            [band_left + 4.0 * p.ppp, legend_y(p, k)],
            t,
            pal.tag_in(*colour, 11.0, 0.88),
            Align::Left,
        );
    }
}

/// The legend's lines above the grid: the current scanline's count, the teaching mode, the
/// Gouraud note.
fn legend_lines(
    s: &Scene,
    pal: &Palette,
    current_y: Option<i64>,
    row: Option<&ScanlineRow>,
) -> Vec<(String, tiny_skia::Color)> {
    let lang = s.lang;
    let mut legend: Vec<(String, tiny_skia::Color)> = Vec::new();
    let Some(r) = s.run else {
        return legend;
    };
    if let Some(y) = current_y {
        legend.push((
            format!(
                "y = {y}: {} {}",
                row.map_or(0, ScanlineRow::pixel_count),
                lang.pick("pixels on this scanline", "Pixel auf dieser Scanline")
            ),
            pal.text,
        ));
    }
    if r.input.removal == Removal::AfterDrawing {
        let t = if r.differences.is_empty() {
            lang.pick(
                "teaching mode: removing after drawing gives the same pixels here",
                "Lehrmodus: Entfernen nach dem Zeichnen ergibt hier dieselben Pixel",
            )
            .to_string()
        } else {
            let ys: Vec<String> = r.differences.iter().map(|d| d.y.to_string()).collect();
            format!(
                "{} y = {}   □ {}   ✕ {}",
                lang.pick("teaching mode: wrong on", "Lehrmodus: falsch bei"),
                ys.join(", "),
                lang.pick("missing", "fehlt"),
                lang.pick("extra", "zu viel")
            )
        };
        legend.push((t, pal.ideal));
    }
    if s.colours.is_some() {
        legend.push((
            lang.pick(
                "Gouraud along the edges, then the scanline · try ⟲ 90° on a quad",
                "Gouraud entlang der Kanten, dann der Scanline · ⟲ 90° an einem Viereck",
            )
            .to_string(),
            pal.muted,
        ));
    }
    legend
}

/// The height of legend line `k`.
fn legend_y(p: &Painter, k: usize) -> f32 {
    (26.0 + 17.0 * k as f32) * p.ppp
}
