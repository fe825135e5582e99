//! Self-intersection and the covered area of a polygon: the even-odd area, exactly and in `f64`.

use crate::clip::{ClipError, Point};
use crate::rational::Rational;

/// `(b − a) × (c − a)`: positive when `a, b, c` turn left.
pub(super) fn cross(a: &Point, b: &Point, c: &Point) -> Result<Rational, ClipError> {
    Ok(b[0]
        .checked_sub(&a[0])?
        .checked_mul(c[1].checked_sub(&a[1])?)?
        .checked_sub(
            b[1].checked_sub(&a[1])?
                .checked_mul(c[0].checked_sub(&a[0])?)?,
        )?)
}

/// Whether `p`, known to be on the line through `a` and `b`, lies on the segment `ab`.
pub(super) fn within(a: &Point, b: &Point, p: &Point) -> bool {
    (0..2).all(|k| a[k].clone().min(b[k].clone()) <= p[k] && p[k] <= a[k].clone().max(b[k].clone()))
}

/// Whether the closed segments `ab` and `cd` have a point in common (exactly).
pub(super) fn segments_meet(a: &Point, b: &Point, c: &Point, d: &Point) -> Result<bool, ClipError> {
    let (d1, d2) = (cross(c, d, a)?, cross(c, d, b)?);
    let (d3, d4) = (cross(a, b, c)?, cross(a, b, d)?);
    let zero = Rational::ZERO;
    let opposite = |u: &Rational, v: &Rational| (u > zero && v < zero) || (u < zero && v > zero);
    if opposite(&d1, &d2) && opposite(&d3, &d4) {
        return Ok(true);
    }
    Ok((d1 == zero && within(c, d, a))
        || (d2 == zero && within(c, d, b))
        || (d3 == zero && within(a, b, c))
        || (d4 == zero && within(a, b, d)))
}

/// The first two edges of the subject that are not neighbours but share a point, as the
/// 1-based numbers of their first vertices, or `None` when the polygon does not intersect
/// itself. Repeated consecutive vertices are skipped (they make no edge).
pub fn self_intersection(poly: &[Point]) -> Result<Option<(usize, usize)>, ClipError> {
    let mut kept: Vec<usize> = Vec::with_capacity(poly.len());
    for (i, p) in poly.iter().enumerate() {
        if kept.last().is_none_or(|&k| poly[k] != *p) {
            kept.push(i);
        }
    }
    while kept.len() > 1 && poly[kept[0]] == poly[kept[kept.len() - 1]] {
        kept.pop();
    }
    let n = kept.len();
    if n < 4 {
        return Ok(None);
    }
    let edge = |i: usize| (poly[kept[i]].clone(), poly[kept[(i + 1) % n]].clone());
    for i in 0..n {
        let (a, b) = edge(i);
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            let (c, d) = edge(j);
            if segments_meet(&a, &b, &c, &d)? {
                return Ok(Some((kept[i] + 1, kept[j] + 1)));
            }
        }
    }
    Ok(None)
}

/// The area a ring covers by the even-odd rule: the points that a ray leaves through an odd
/// number of edges. For a simple ring it is the absolute signed area; for a self-intersecting
/// one it is the area of the valid polygon GEOS's `make_valid` builds (shapely's
/// `make_valid(Polygon(ring)).area`), not the signed area (a bow tie has signed area 0).
///
/// Exact: between consecutive x of the vertices and edge crossings no two edges cross, so the
/// covered length of a vertical line is linear in x there and its value at the slab's middle
/// times the slab's width is the slab's area.
pub fn even_odd_area(ring: &[Point]) -> Result<Rational, ClipError> {
    even_odd_area_exact(ring)
}

/// [`even_odd_area`], and whether it had to be rounded (never: the arithmetic is exact at any
/// size; the flag stays in the trace's result for the readers of older traces).
pub(super) fn covered_area(ring: &[Point]) -> Result<(Rational, bool), ClipError> {
    Ok((even_odd_area_exact(ring)?, false))
}

pub(super) fn even_odd_area_exact(ring: &[Point]) -> Result<Rational, ClipError> {
    let n = ring.len();
    if n < 3 {
        return Ok(Rational::ZERO);
    }
    let edges: Vec<(Point, Point)> = (0..n)
        .map(|i| (ring[i].clone(), ring[(i + 1) % n].clone()))
        .collect();
    let mut xs: Vec<Rational> = ring.iter().map(|p| p[0].clone()).collect();
    for (i, (a, b)) in edges.iter().enumerate() {
        for (c, d) in &edges[i + 1..] {
            // The crossing of the two lines, where it lies on both segments.
            let denom = cross(
                &[Rational::ZERO; 2],
                &[b[0].checked_sub(&a[0])?, b[1].checked_sub(&a[1])?],
                &[d[0].checked_sub(&c[0])?, d[1].checked_sub(&c[1])?],
            )?;
            if denom == Rational::ZERO || !segments_meet(a, b, c, d)? {
                continue;
            }
            let t = cross(a, c, d)?.checked_div(denom)?;
            xs.push(
                a[0].clone()
                    .checked_add(t.checked_mul(b[0].checked_sub(&a[0])?)?)?,
            );
        }
    }
    xs.sort();
    xs.dedup();
    let two = Rational::int(2);
    let mut area = Rational::ZERO;
    let mut ys: Vec<Rational> = Vec::new();
    for w in xs.windows(2) {
        let (x0, x1) = (w[0].clone(), w[1].clone());
        let xm = x0.checked_add(&x1)?.checked_div(&two)?;
        ys.clear();
        for (a, b) in &edges {
            let (lo, hi) = if a[0] <= b[0] { (a, b) } else { (b, a) };
            if lo[0] <= x0 && x1 <= hi[0] && lo[0] < hi[0] {
                let slope = hi[1]
                    .checked_sub(&lo[1])?
                    .checked_div(hi[0].checked_sub(&lo[0])?)?;
                ys.push(
                    lo[1]
                        .clone()
                        .checked_add(slope.checked_mul(xm.checked_sub(&lo[0])?)?)?,
                );
            }
        }
        ys.sort();
        let mut covered = Rational::ZERO;
        for pair in ys.chunks_exact(2) {
            covered = covered.checked_add(pair[1].checked_sub(&pair[0])?)?;
        }
        area = area.checked_add(covered.checked_mul(x1.checked_sub(x0)?)?)?;
    }
    Ok(area)
}

/// True when some turn of the subject goes the other way than the others.
pub(super) fn subject_is_concave(poly: &[Point]) -> Result<bool, ClipError> {
    let n = poly.len();
    let (mut pos, mut neg) = (false, false);
    for i in 0..n {
        let (a, b, c) = (
            poly[i].clone(),
            poly[(i + 1) % n].clone(),
            poly[(i + 2) % n].clone(),
        );
        let cross = b[0]
            .checked_sub(&a[0])?
            .checked_mul(c[1].checked_sub(&b[1])?)?
            .checked_sub(
                b[1].checked_sub(&a[1])?
                    .checked_mul(c[0].checked_sub(&b[0])?)?,
            )?;
        pos |= cross > Rational::ZERO;
        neg |= cross < Rational::ZERO;
    }
    Ok(pos && neg)
}
