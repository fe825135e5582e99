//! Drawing and editing helpers shared by the clipping panels (and the snapping of dragged handles
//! by the window-to-viewport panel).

use crate::canvas::{Align, Painter, Palette, View};
use crate::widgets::number::display;
use cg_core::Rational;

/// A rational as a float, for drawing only.
pub fn f(r: &Rational) -> f64 {
    r.to_f64()
}

/// A point of any dimension as `(a, b, ...)`, decimals where they terminate.
pub fn show_point(p: &[Rational]) -> String {
    let parts: Vec<String> = p.iter().map(display).collect();
    format!("({})", parts.join(", "))
}

/// `n` written with subscript digits: `12` → `₁₂`.
pub fn subscript(n: usize) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '0' => '₀',
            '1' => '₁',
            '2' => '₂',
            '3' => '₃',
            '4' => '₄',
            '5' => '₅',
            '6' => '₆',
            '7' => '₇',
            '8' => '₈',
            _ => '₉',
        })
        .collect()
}

/// A "nice" snapping step for a span: 1, 0.5, 0.25, 0.1, ... of about a twentieth.
pub fn snap_step(span: f64) -> Rational {
    let target = span / 20.0;
    let mut best = Rational::ONE;
    for (num, den) in [
        (100, 1),
        (50, 1),
        (25, 1),
        (10, 1),
        (5, 1),
        (1, 1),
        (1, 2),
        (1, 4),
        (1, 10),
        (1, 20),
        (1, 100),
    ] {
        let r = Rational::new(num, den).unwrap_or(Rational::ONE);
        best = r.clone();
        if r.to_f64() <= target * 1.5 {
            break;
        }
    }
    best
}

/// `x` rounded to a multiple of `step`, exactly.
pub fn snap(x: f64, step: Rational) -> Rational {
    let n = (x / step.to_f64()).round() as i128;
    Rational::new(n, 1)
        .and_then(|n| n.checked_mul(step))
        .unwrap_or(Rational::ZERO)
}

/// A grid step of about a tenth of `span`: 1, 2 or 5 times a power of ten.
pub fn nice_step(span: f64) -> f64 {
    let raw = (span / 10.0).max(1e-9);
    let mag = 10f64.powf(raw.log10().floor());
    let n = raw / mag;
    let k = if n < 1.5 {
        1.0
    } else if n < 3.5 {
        2.0
    } else if n < 7.5 {
        5.0
    } else {
        10.0
    };
    k * mag
}

/// Grid lines every `step` over the model rectangle `lo`–`hi`, the axes darker.
pub fn grid(p: &mut Painter, view: &View, lo: [f64; 2], hi: [f64; 2], step: f64, pal: &Palette) {
    if step <= 0.0 {
        return;
    }
    let i0 = (lo[0] / step).ceil() as i64;
    let i1 = (hi[0] / step).floor() as i64;
    for i in i0..=i1.min(i0 + 400) {
        let x = i as f64 * step;
        let color = if i == 0 { pal.axis } else { pal.grid };
        p.line(
            view.to_px([x, lo[1]]),
            view.to_px([x, hi[1]]),
            color,
            1.0,
            None,
        );
    }
    let j0 = (lo[1] / step).ceil() as i64;
    let j1 = (hi[1] / step).floor() as i64;
    for j in j0..=j1.min(j0 + 400) {
        let y = j as f64 * step;
        let color = if j == 0 { pal.axis } else { pal.grid };
        p.line(
            view.to_px([lo[0], y]),
            view.to_px([hi[0], y]),
            color,
            1.0,
            None,
        );
    }
}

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
    #[allow(clippy::too_many_arguments)]
    pub fn put(
        &mut self,
        p: &mut Painter,
        pos: [f32; 2],
        s: &str,
        size: f32,
        fg: tiny_skia::Color,
        bg: tiny_skia::Color,
        align: Align,
    ) {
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
        p.label(at, s, size, fg, bg, Align::Left);
    }
}

/// The part of the rectangle `lo`–`hi` where `a · p + c ≥ 0` (a half-plane), as a polygon.
pub fn half_plane_in_rect(lo: [f64; 2], hi: [f64; 2], a: [f64; 2], c: f64) -> Vec<[f64; 2]> {
    let rect = [
        [lo[0], lo[1]],
        [hi[0], lo[1]],
        [hi[0], hi[1]],
        [lo[0], hi[1]],
    ];
    let val = |p: [f64; 2]| a[0] * p[0] + a[1] * p[1] + c;
    let mut out = Vec::with_capacity(6);
    for i in 0..4 {
        let s = rect[(i + 3) % 4];
        let e = rect[i];
        let (vs, ve) = (val(s), val(e));
        if (vs >= 0.0) != (ve >= 0.0) {
            let t = vs / (vs - ve);
            out.push([s[0] + t * (e[0] - s[0]), s[1] + t * (e[1] - s[1])]);
        }
        if ve >= 0.0 {
            out.push(e);
        }
    }
    out
}

/// The two points where the line `a · p + c = 0` leaves the rectangle `lo`–`hi`.
pub fn line_in_rect(lo: [f64; 2], hi: [f64; 2], a: [f64; 2], c: f64) -> Option<[[f64; 2]; 2]> {
    let mut pts = Vec::with_capacity(4);
    if a[1].abs() > 1e-12 {
        for x in [lo[0], hi[0]] {
            let y = -(a[0] * x + c) / a[1];
            if (lo[1]..=hi[1]).contains(&y) {
                pts.push([x, y]);
            }
        }
    }
    if a[0].abs() > 1e-12 {
        for y in [lo[1], hi[1]] {
            let x = -(a[1] * y + c) / a[0];
            if (lo[0]..=hi[0]).contains(&x) {
                pts.push([x, y]);
            }
        }
    }
    let first = *pts.first()?;
    let far = pts.iter().copied().max_by(|p, q| {
        let d = |r: &[f64; 2]| (r[0] - first[0]).hypot(r[1] - first[1]);
        d(p).total_cmp(&d(q))
    })?;
    Some([first, far])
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_plane_and_line_in_rect() {
        // x ≤ 1 in [−2, 2]²: wec = 1 − x.
        let poly = half_plane_in_rect([-2.0, -2.0], [2.0, 2.0], [-1.0, 0.0], 1.0);
        let area2: f64 = (0..poly.len())
            .map(|i| {
                let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
                p[0] * q[1] - q[0] * p[1]
            })
            .sum();
        assert!((area2.abs() / 2.0 - 12.0).abs() < 1e-9);
        let [a, b] = line_in_rect([-2.0, -2.0], [2.0, 2.0], [-1.0, 0.0], 1.0).unwrap_or_default();
        assert!((a[0] - 1.0).abs() < 1e-12 && (b[0] - 1.0).abs() < 1e-12);
        assert!((a[1] - b[1]).abs() > 3.9);
        assert_eq!(subscript(12), "₁₂");
    }
}
