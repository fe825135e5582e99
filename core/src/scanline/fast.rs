//! The untraced fill: the same scheme without any trace, for large polygons.

use super::fill::{check_vertices, cmp_sx, merge_runs};
use super::{Rule, ScanlineError};
use std::cmp::Ordering;

/// An edge of the untraced walk.
#[derive(Debug, Clone, Copy)]
pub(super) struct FastEdge {
    y_min: i64,
    y_max: i64,
    x: i64,
    k: i64,
    dx: i64,
    rx: i64,
    dy: i64,
    top_x: i64,
}

/// Fills the polygon without a trace and calls `emit(y, x_left, x_right)` for every run, by
/// scanline from bottom to top and within a scanline from left to right: the same pixels as
/// [`scanline`] with [`Removal::BeforeDrawing`].
pub fn fill_spans(
    vertices: &[[i64; 2]],
    rule: Rule,
    emit: impl FnMut(i64, i64, i64),
) -> Result<(), ScanlineError> {
    check_vertices(vertices)?;
    fill_spans_in(vertices, rule, i64::MIN, i64::MAX, emit);
    Ok(())
}

/// Fills the polygon into a row-major `width × height` buffer (row y at `y · width`), clipped
/// to it, setting every pixel to `value`; returns the number of pixels set.
pub fn fill_buffer<T: Copy>(
    vertices: &[[i64; 2]],
    rule: Rule,
    width: usize,
    height: usize,
    buffer: &mut [T],
    value: T,
) -> Result<u64, ScanlineError> {
    check_vertices(vertices)?;
    let needed = width.saturating_mul(height);
    if buffer.len() < needed {
        return Err(ScanlineError::BufferSize {
            width,
            height,
            needed,
            got: buffer.len(),
        });
    }
    if width == 0 || height == 0 {
        return Ok(0);
    }
    let (w, h) = (width as i64, height as i64);
    let mut count = 0u64;
    fill_spans_in(vertices, rule, 0, h - 1, |y, a, b| {
        let (a, b) = (a.max(0), b.min(w - 1));
        if a <= b {
            let start = y as usize * width;
            buffer[start + a as usize..=start + b as usize].fill(value);
            count += (b - a + 1) as u64;
        }
    });
    Ok(count)
}

/// The untraced walk over the scanlines `y_lo ..= y_hi` (clipped to the polygon). Vertices are
/// checked by the caller.
pub(super) fn fill_spans_in(
    vertices: &[[i64; 2]],
    rule: Rule,
    y_lo: i64,
    y_hi: i64,
    mut emit: impl FnMut(i64, i64, i64),
) {
    let n = vertices.len();
    let closed = rule == Rule::Closed;
    let mut edges: Vec<FastEdge> = Vec::with_capacity(n);
    let mut horizontal: Vec<(i64, i64, i64)> = Vec::new();
    let (mut y_first, mut y_last) = (i64::MAX, i64::MIN);
    for i in 0..n {
        let (a, b) = (vertices[i], vertices[(i + 1) % n]);
        y_first = y_first.min(a[1]);
        y_last = y_last.max(a[1]);
        if a[1] == b[1] {
            if closed {
                horizontal.push((a[1], a[0].min(b[0]), a[0].max(b[0])));
            }
            continue;
        }
        let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
        let dy = hi[1] - lo[1];
        let delta_x = hi[0] - lo[0];
        let dx = delta_x.div_euclid(dy);
        edges.push(FastEdge {
            y_min: lo[1],
            y_max: hi[1],
            x: lo[0],
            k: 0,
            dx,
            rx: delta_x - dx * dy,
            dy,
            top_x: hi[0],
        });
    }
    let start = y_first.max(y_lo);
    let end = y_last.min(y_hi);
    if start > end {
        return;
    }
    // Edges that began below the first visible scanline start there, at their exact x and k.
    edges.retain(|e| e.y_max >= start);
    for e in &mut edges {
        if e.y_min < start {
            let num = (e.dx * e.dy + e.rx) * (start - e.y_min);
            e.x += num.div_euclid(e.dy);
            e.k = num.rem_euclid(e.dy);
            e.y_min = start;
        }
    }
    edges.sort_unstable_by_key(|e| e.y_min);
    horizontal.sort_unstable();
    let mut next = 0usize;
    let mut next_h = 0usize;
    let mut aet: Vec<FastEdge> = Vec::new();
    let mut runs: Vec<[i64; 2]> = Vec::new();
    for y in start..=end {
        while next < edges.len() && edges[next].y_min == y {
            aet.push(edges[next]);
            next += 1;
        }
        if aet.is_empty() && next >= edges.len() && !closed {
            break;
        }
        if closed {
            runs.clear();
            for e in aet.iter().filter(|e| e.y_max == y) {
                runs.push([e.top_x, e.top_x]);
            }
            while next_h < horizontal.len() && horizontal[next_h].0 < y {
                next_h += 1;
            }
            let mut j = next_h;
            while j < horizontal.len() && horizontal[j].0 == y {
                runs.push([horizontal[j].1, horizontal[j].2]);
                j += 1;
            }
        }
        aet.retain(|e| e.y_max != y);
        // Insertion sort: the order changes little from one scanline to the next.
        for i in 1..aet.len() {
            let mut j = i;
            while j > 0
                && cmp_sx(
                    aet[j].x,
                    aet[j].k,
                    aet[j].dy,
                    aet[j - 1].x,
                    aet[j - 1].k,
                    aet[j - 1].dy,
                ) == Ordering::Less
            {
                aet.swap(j, j - 1);
                j -= 1;
            }
        }
        if closed {
            for pair in aet.chunks_exact(2) {
                runs.push([pair[0].x + i64::from(pair[0].k > 0), pair[1].x]);
            }
            for [a, b] in merge_runs(std::mem::take(&mut runs)) {
                emit(y, a, b);
            }
        } else {
            for pair in aet.chunks_exact(2) {
                let a = pair[0].x + i64::from(pair[0].k > 0);
                let b = pair[1].x + i64::from(pair[1].k > 0) - 1;
                if a <= b {
                    emit(y, a, b);
                }
            }
        }
        for e in &mut aet {
            e.x += e.dx;
            e.k += e.rx;
            if e.k >= e.dy {
                e.x += 1;
                e.k -= e.dy;
            }
        }
    }
}
