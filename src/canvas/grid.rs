//! The model grid: nice steps, snapping of dragged handles, grid lines.

use super::{Painter, Palette, View};
use cg_core::Rational;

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
    nice_step_of(span, 10.0)
}

/// A grid step of about `span / parts`: 1, 2 or 5 times a power of ten.
pub fn nice_step_of(span: f64, parts: f64) -> f64 {
    let raw = (span / parts).max(1e-9);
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

/// Grid lines at a [`nice_step`] over the whole canvas below `top` pixels; returns the model
/// rectangle shown there, its lower-left and upper-right corner.
pub fn fill_grid(p: &mut Painter, view: &View, top: f32, pal: &Palette) -> ([f64; 2], [f64; 2]) {
    let vlo = view.from_px([0.0, p.height()]);
    let vhi = view.from_px([p.width(), top]);
    grid(
        p,
        view,
        vlo,
        vhi,
        nice_step((vhi[0] - vlo[0]).max(vhi[1] - vlo[1])),
        pal,
    );
    (vlo, vhi)
}

/// Grid lines every `step` over the model rectangle `lo`–`hi`, the axes darker.
pub fn grid(p: &mut Painter, view: &View, lo: [f64; 2], hi: [f64; 2], step: f64, pal: &Palette) {
    if step <= 0.0 {
        return;
    }
    // Vertical lines (axis 0), then horizontal ones (axis 1).
    for axis in 0..2 {
        let i0 = (lo[axis] / step).ceil() as i64;
        let i1 = (hi[axis] / step).floor() as i64;
        for i in i0..=i1.min(i0 + 400) {
            let c = i as f64 * step;
            let color = if i == 0 { pal.axis } else { pal.grid };
            let (a, b) = if axis == 0 {
                ([c, lo[1]], [c, hi[1]])
            } else {
                ([lo[0], c], [hi[0], c])
            };
            p.line(view.to_px(a), view.to_px(b), color, 1.0, None);
        }
    }
}
