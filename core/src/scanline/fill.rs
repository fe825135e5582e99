//! The traced fill: the edge table, then the scanline walk with the active edge table.

use super::fast::fill_spans_in;
use super::records::{
    ActiveEdge, DroppedEdge, EdgeRecord, EdgeUpdate, Piece, PieceKind, RowDifference, ScanlineFill,
    ScanlineRow,
};
use super::trace::build_trace;
use super::{
    MAX_COORD, MAX_TRACE_ENTRIES, MAX_TRACE_ROWS, MAX_VERTICES, Removal, Rule, ScanlineError,
    ScanlineInput,
};
use crate::rational::Rational;
use std::cmp::Ordering;

pub(super) fn check_vertices(vertices: &[[i64; 2]]) -> Result<(), ScanlineError> {
    if vertices.len() < 3 {
        return Err(ScanlineError::TooFewVertices(vertices.len()));
    }
    if vertices.len() > MAX_VERTICES {
        return Err(ScanlineError::TooManyVertices(vertices.len()));
    }
    for (i, v) in vertices.iter().enumerate() {
        // Not `c.abs()`: it overflows for i64::MIN.
        if let Some(c) = v
            .iter()
            .find(|c| c.unsigned_abs() > MAX_COORD.unsigned_abs())
        {
            return Err(ScanlineError::OutOfRange {
                vertex: i + 1,
                value: c.to_string(),
            });
        }
    }
    Ok(())
}

pub(super) fn check_colours(input: &ScanlineInput) -> Result<(), ScanlineError> {
    let Some(colours) = &input.colours else {
        return Ok(());
    };
    if colours.len() != input.vertices.len() {
        return Err(ScanlineError::ColourCount {
            expected: input.vertices.len(),
            got: colours.len(),
        });
    }
    for (i, c) in colours.iter().enumerate() {
        if c.iter().any(|v| !(0.0..=1.0).contains(v)) {
            return Err(ScanlineError::BadColour {
                vertex: i + 1,
                text: format!("{},{},{}", c[0], c[1], c[2]),
            });
        }
    }
    Ok(())
}

/// Builds the ET (sorted by `(y_min, x, Δx/Δy)`) and the list of dropped horizontal edges.
pub fn edge_table(
    vertices: &[[i64; 2]],
    colours: Option<&[[f64; 3]]>,
) -> (Vec<EdgeRecord>, Vec<DroppedEdge>) {
    let n = vertices.len();
    let mut et = Vec::with_capacity(n);
    let mut dropped = Vec::new();
    for i in 0..n {
        let (a, b) = (vertices[i], vertices[(i + 1) % n]);
        let (ca, cb) = (colours.map(|c| c[i]), colours.map(|c| c[(i + 1) % n]));
        if a[1] == b[1] {
            dropped.push(DroppedEdge {
                id: i + 1,
                from: a,
                to: b,
                colour_from: ca,
                colour_to: cb,
            });
            continue;
        }
        let (lower, upper, c_lower, c_upper) = if a[1] < b[1] {
            (a, b, ca, cb)
        } else {
            (b, a, cb, ca)
        };
        let dy = upper[1] - lower[1];
        let delta_x = upper[0] - lower[0];
        let dx = delta_x.div_euclid(dy);
        let rx = delta_x - dx * dy;
        debug_assert!((0..dy).contains(&rx));
        et.push(EdgeRecord {
            id: i + 1,
            x: lower[0],
            k: 0,
            y_min: lower[1],
            y_max: upper[1],
            dx,
            rx,
            dy,
            delta_x,
            lower,
            upper,
            colour_lower: c_lower,
            colour_upper: c_upper,
        });
    }
    et.sort_by(|a, b| {
        a.y_min
            .cmp(&b.y_min)
            .then(a.x.cmp(&b.x))
            .then(a.cmp_slope(b))
            .then(a.id.cmp(&b.id))
    });
    (et, dropped)
}

/// An AET entry during the walk: the ET index and the current x, k.
#[derive(Debug, Clone, Copy)]
pub(super) struct Active {
    edge: usize,
    x: i64,
    k: i64,
}

/// Compares two intersections `x + k/Δy` exactly.
pub(super) fn cmp_sx(ax: i64, ak: i64, ady: i64, bx: i64, bk: i64, bdy: i64) -> Ordering {
    ax.cmp(&bx)
        .then_with(|| (i128::from(ak) * i128::from(bdy)).cmp(&(i128::from(bk) * i128::from(ady))))
}

pub(super) fn cmp_active(et: &[EdgeRecord], a: &Active, b: &Active) -> Ordering {
    let (ea, eb) = (&et[a.edge], &et[b.edge]);
    cmp_sx(a.x, a.k, ea.dy, b.x, b.k, eb.dy)
        .then_with(|| ea.cmp_slope(eb))
        .then(ea.id.cmp(&eb.id))
}

pub(super) fn exact(x: i64, k: i64, dy: i64) -> Rational {
    Rational::new(
        i128::from(x) * i128::from(dy) + i128::from(k),
        i128::from(dy),
    )
    .unwrap_or(Rational::ZERO)
}

/// Sorts runs and joins the ones that overlap or touch.
pub(super) fn merge_runs(mut runs: Vec<[i64; 2]>) -> Vec<[i64; 2]> {
    runs.retain(|[a, b]| a <= b);
    runs.sort_unstable();
    let mut out: Vec<[i64; 2]> = Vec::with_capacity(runs.len());
    for [a, b] in runs {
        match out.last_mut() {
            Some(last) if a <= last[1] + 1 => last[1] = last[1].max(b),
            _ => out.push([a, b]),
        }
    }
    out
}

/// The runs of `a` not covered by `b` (both sorted and disjoint).
pub(super) fn subtract_runs(a: &[[i64; 2]], b: &[[i64; 2]]) -> Vec<[i64; 2]> {
    let mut out = Vec::new();
    for &[a0, a1] in a {
        let mut start = a0;
        for &[b0, b1] in b {
            if b1 < start || b0 > a1 {
                continue;
            }
            if b0 > start {
                out.push([start, b0 - 1]);
            }
            start = start.max(b1 + 1);
            if start > a1 {
                break;
            }
        }
        if start <= a1 {
            out.push([start, a1]);
        }
    }
    out
}

pub(super) fn check_size(et: &[EdgeRecord], rows: i64) -> Result<(), ScanlineError> {
    if rows > MAX_TRACE_ROWS {
        return Err(ScanlineError::TooManyRows(rows));
    }
    let entries: u64 = et.iter().map(|e| (e.dy + 1) as u64).sum();
    if entries > MAX_TRACE_ENTRIES {
        return Err(ScanlineError::TooManyEntries(entries));
    }
    Ok(())
}

/// The scanlines a run visits: from the lowest `y_min` to the highest `y_max`; a polygon whose
/// vertices all lie on one row has no ET, and only the closed rule gives it a scanline.
pub(super) fn row_range(
    vertices: &[[i64; 2]],
    et: &[EdgeRecord],
    rule: Rule,
) -> Option<std::ops::RangeInclusive<i64>> {
    match (et.first(), rule) {
        (Some(first), _) => {
            let last = et.iter().map(|e| e.y_max).max().unwrap_or(first.y_max);
            Some(first.y_min..=last)
        }
        (None, Rule::Closed) => Some(vertices[0][1]..=vertices[0][1]),
        (None, Rule::HalfOpen) => None,
    }
}

/// Fills the polygon and traces every scanline.
pub fn scanline(input: &ScanlineInput) -> Result<ScanlineFill, ScanlineError> {
    check_vertices(&input.vertices)?;
    check_colours(input)?;
    let (et, dropped) = edge_table(&input.vertices, input.colours.as_deref());
    let range = row_range(&input.vertices, &et, input.rule);
    if let Some(r) = &range {
        check_size(&et, r.end() - r.start() + 1)?;
    }

    // The correct pixels, for the teaching mode's comparison: one list of runs per scanline.
    let first_y = range.as_ref().map_or(0, |r| *r.start());
    let mut correct: Vec<Vec<[i64; 2]>> = Vec::new();
    if input.removal == Removal::AfterDrawing {
        if let Some(r) = &range {
            correct = vec![Vec::new(); (r.end() - r.start() + 1) as usize];
        }
        fill_spans_in(
            &input.vertices,
            input.rule,
            i64::MIN,
            i64::MAX,
            |y, a, b| {
                if let Some(runs) = correct.get_mut((y - first_y) as usize) {
                    runs.push([a, b]);
                }
            },
        );
    }

    let mut rows = Vec::new();
    let mut aet: Vec<Active> = Vec::new();
    let mut next = 0usize;
    for y in range.clone().into_iter().flatten() {
        let mut row = walk_row(input, &et, &dropped, &mut aet, &mut next, y);
        if input.removal == Removal::AfterDrawing {
            let want = merge_runs(
                correct
                    .get((y - first_y) as usize)
                    .cloned()
                    .unwrap_or_default(),
            );
            let got = merge_runs(row.spans.clone());
            if got != want {
                row.difference = Some(RowDifference {
                    y,
                    missing: subtract_runs(&want, &got),
                    extra: subtract_runs(&got, &want),
                });
            }
        }
        rows.push(row);
    }
    debug_assert!(aet.is_empty() && next == et.len());

    let pixel_count = rows.iter().map(ScanlineRow::pixel_count).sum();
    let differences: Vec<RowDifference> =
        rows.iter().filter_map(|r| r.difference.clone()).collect();
    let trace = build_trace(input, &et, &dropped, &rows, pixel_count, &differences);
    Ok(ScanlineFill {
        trace,
        input: input.clone(),
        edge_table: et,
        dropped,
        rows,
        pixel_count,
        differences,
    })
}

/// One scanline of the traced walk; `aet` and `next` (the first ET edge not yet taken in) carry
/// over to the next scanline.
pub(super) fn walk_row(
    input: &ScanlineInput,
    et: &[EdgeRecord],
    dropped: &[DroppedEdge],
    aet: &mut Vec<Active>,
    next: &mut usize,
    y: i64,
) -> ScanlineRow {
    let entry = |a: &Active, px: Option<i64>| {
        let edge = &et[a.edge];
        ActiveEdge {
            id: edge.id,
            x: a.x,
            k: a.k,
            dy: edge.dy,
            sx: exact(a.x, a.k, edge.dy),
            px,
            colour: edge.colour_at(y),
        }
    };

    let mut taken_in = Vec::new();
    while *next < et.len() && et[*next].y_min == y {
        let edge = &et[*next];
        aet.push(Active {
            edge: *next,
            x: edge.x,
            k: 0,
        });
        taken_in.push(edge.id);
        *next += 1;
    }
    let mut removed = Vec::new();
    let mut tops: Vec<usize> = Vec::new();
    if input.removal == Removal::BeforeDrawing {
        aet.retain(|a| {
            let ends = et[a.edge].y_max == y;
            if ends {
                removed.push(et[a.edge].id);
                tops.push(a.edge);
            }
            !ends
        });
    } else {
        tops.extend(aet.iter().filter(|a| et[a.edge].y_max == y).map(|a| a.edge));
    }
    let aet_unsorted: Vec<ActiveEdge> = aet.iter().map(|a| entry(a, None)).collect();
    aet.sort_by(|a, b| cmp_active(et, a, b));

    // Pairs.
    let closed = input.rule == Rule::Closed;
    let mut pieces = Vec::new();
    let mut px = vec![None; aet.len()];
    for (i, pair) in aet.chunks_exact(2).enumerate() {
        let (l, r) = (&pair[0], &pair[1]);
        let x_left = l.x + i64::from(l.k > 0);
        let x_right = if closed {
            r.x
        } else {
            r.x + i64::from(r.k > 0) - 1
        };
        px[2 * i] = Some(x_left);
        px[2 * i + 1] = Some(x_right);
        let (el, er) = (&et[l.edge], &et[r.edge]);
        pieces.push(Piece {
            kind: PieceKind::Pair,
            left: el.id,
            right: er.id,
            s_left: exact(l.x, l.k, el.dy),
            s_right: exact(r.x, r.k, er.dy),
            x_left,
            x_right,
            colour_left: el.colour_at(y),
            colour_right: er.colour_at(y),
        });
    }
    let unpaired = (aet.len() % 2 == 1)
        .then(|| aet.last().map(|a| et[a.edge].id))
        .flatten();
    let aet_sorted: Vec<ActiveEdge> = aet.iter().zip(&px).map(|(a, p)| entry(a, *p)).collect();

    // The closed rule's own boundary pixels.
    if closed {
        for &t in &tops {
            let edge = &et[t];
            let x = edge.upper[0];
            pieces.push(Piece {
                kind: PieceKind::TopVertex,
                left: edge.id,
                right: edge.id,
                s_left: Rational::int(x),
                s_right: Rational::int(x),
                x_left: x,
                x_right: x,
                colour_left: edge.colour_upper,
                colour_right: edge.colour_upper,
            });
        }
        for d in dropped.iter().filter(|d| d.from[1] == y) {
            let (a, b, ca, cb) = if d.from[0] <= d.to[0] {
                (d.from[0], d.to[0], d.colour_from, d.colour_to)
            } else {
                (d.to[0], d.from[0], d.colour_to, d.colour_from)
            };
            pieces.push(Piece {
                kind: PieceKind::Horizontal,
                left: d.id,
                right: d.id,
                s_left: Rational::int(a),
                s_right: Rational::int(b),
                x_left: a,
                x_right: b,
                colour_left: ca,
                colour_right: cb,
            });
        }
    }
    let spans = if closed {
        merge_runs(pieces.iter().map(|p| [p.x_left, p.x_right]).collect())
    } else {
        pieces
            .iter()
            .filter(|p| !p.is_empty())
            .map(|p| [p.x_left, p.x_right])
            .collect()
    };

    if input.removal == Removal::AfterDrawing {
        aet.retain(|a| {
            let ends = et[a.edge].y_max == y;
            if ends {
                removed.push(et[a.edge].id);
            }
            !ends
        });
    }

    // Updates for y + 1: the two cases.
    let mut updates = Vec::with_capacity(aet.len());
    for a in aet.iter_mut() {
        let edge = &et[a.edge];
        let (x_before, k_before) = (a.x, a.k);
        let carry = a.k + edge.rx >= edge.dy;
        if carry {
            a.x += edge.dx + 1;
            a.k += edge.rx - edge.dy;
        } else {
            a.x += edge.dx;
            a.k += edge.rx;
        }
        debug_assert!((0..edge.dy).contains(&a.k));
        updates.push(EdgeUpdate {
            id: edge.id,
            carry,
            x_before,
            k_before,
            x: a.x,
            k: a.k,
        });
    }

    ScanlineRow {
        y,
        taken_in,
        removed,
        aet_unsorted,
        aet: aet_sorted,
        pieces,
        spans,
        unpaired,
        updates,
        difference: None,
    }
}
