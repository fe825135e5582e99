//! Labels that stay inside the canvas and keep clear of each other, and numbered badges.

use super::{Align, Painter, Tag};

/// Where a label kept inside `area` (`[x_min, y_min, x_max, y_max]` in pixels) goes: its left
/// anchor and its box.
pub fn label_box_in(
    p: &Painter,
    area: [f32; 4],
    pos: [f32; 2],
    s: &str,
    size: f32,
    align: Align,
) -> ([f32; 2], [f32; 4]) {
    let size = size.max(super::MIN_TEXT_SIZE);
    let w = p.text_width(s, size);
    let margin = 6.0 * p.ppp;
    let pad = 3.0 * p.ppp;
    let h = size * p.ppp * 1.35;
    let left = match align {
        Align::Left => pos[0],
        Align::Center => pos[0] - w / 2.0,
        Align::Right => pos[0] - w,
    };
    let left = left.min(area[2] - w - margin).max(area[0] + margin);
    let y = pos[1].min(area[3] - h).max(area[1] + h);
    (
        [left, y],
        [left - pad, y - h / 2.0, left + w + pad, y + h / 2.0],
    )
}

/// Where a label kept inside the whole canvas goes: its left anchor and its box.
pub fn label_box(
    p: &Painter,
    pos: [f32; 2],
    s: &str,
    size: f32,
    align: Align,
) -> ([f32; 2], [f32; 4]) {
    label_box_in(p, [0.0, 0.0, p.width(), p.height()], pos, s, size, align)
}

/// A label kept inside the whole canvas.
pub fn label_inside(p: &mut Painter, pos: [f32; 2], s: &str, tag: Tag, align: Align) {
    let (at, _) = label_box(p, pos, s, tag.size, align);
    p.label(at, s, tag, Align::Left);
}

/// True when two boxes overlap.
pub fn overlaps(a: [f32; 4], b: [f32; 4]) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// Labels that keep clear of each other: each new label tries a few positions around its
/// anchor and takes the first free one.
pub struct Labels {
    /// The area labels must stay in.
    pub area: [f32; 4],
    /// Boxes already taken.
    pub taken: Vec<[f32; 4]>,
}

impl Labels {
    /// Labels inside `area`.
    pub fn new(area: [f32; 4]) -> Self {
        Self {
            area,
            taken: Vec::new(),
        }
    }

    /// Marks a box around a point (a handle) as taken.
    pub fn reserve_point(&mut self, at: [f32; 2], r: f32) {
        self.taken
            .push([at[0] - r, at[1] - r, at[0] + r, at[1] + r]);
    }

    /// Draws a label near `pos`, moved out of the way of earlier labels.
    pub fn put(&mut self, p: &mut Painter, pos: [f32; 2], s: &str, tag: Tag, align: Align) {
        let size = tag.size;
        let dy = size * p.ppp * 1.5;
        let dx = size * p.ppp * 3.0;
        let tries = [
            [0.0, 0.0],
            [0.0, -dy],
            [0.0, dy],
            [dx, 0.0],
            [-dx, 0.0],
            [0.0, -2.0 * dy],
            [0.0, 2.0 * dy],
            [dx, -dy],
            [-dx, dy],
        ];
        let first = label_box_in(p, self.area, pos, s, size, align);
        let (at, rect) = tries
            .iter()
            .map(|d| label_box_in(p, self.area, [pos[0] + d[0], pos[1] + d[1]], s, size, align))
            .find(|(_, r)| !self.taken.iter().any(|t| overlaps(*t, *r)))
            .unwrap_or(first);
        self.taken.push(rect);
        p.label(at, s, tag, Align::Left);
    }
}

/// A numbered disc (the output list's numbering).
pub fn badge(
    p: &mut Painter,
    at: [f32; 2],
    n: usize,
    fill: tiny_skia::Color,
    fg: tiny_skia::Color,
) {
    let s = n.to_string();
    let r = if s.len() > 1 { 9.0 } else { 7.5 };
    p.disc(at, r, fill);
    p.text(at, &s, 10.0, fg, Align::Center);
}

/// Numbers the points of an output list 1, 2, … with badges below right of each.
pub fn number_list(
    p: &mut Painter,
    pts: &[[f32; 2]],
    fill: tiny_skia::Color,
    fg: tiny_skia::Color,
) {
    let d = 10.0 * p.ppp;
    for (i, at) in pts.iter().enumerate() {
        badge(p, [at[0] + d, at[1] + d], i + 1, fill, fg);
    }
}
