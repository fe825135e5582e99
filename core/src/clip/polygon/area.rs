//! Self-intersection and the covered area of a polygon: the even-odd area, exactly and in `f64`.

use crate::clip::{ClipError, Point};
use crate::rational::Rational;

/// `(b − a) × (c − a)`: positive when `a, b, c` turn left.
pub(super) fn cross(a: Point, b: Point, c: Point) -> Result<Rational, ClipError> {
    Ok(b[0]
        .checked_sub(a[0])?
        .checked_mul(c[1].checked_sub(a[1])?)?
        .checked_sub(
            b[1].checked_sub(a[1])?
                .checked_mul(c[0].checked_sub(a[0])?)?,
        )?)
}

/// Whether `p`, known to be on the line through `a` and `b`, lies on the segment `ab`.
pub(super) fn within(a: Point, b: Point, p: Point) -> bool {
    (0..2).all(|k| a[k].min(b[k]) <= p[k] && p[k] <= a[k].max(b[k]))
}

/// Whether the closed segments `ab` and `cd` have a point in common (exactly).
pub(super) fn segments_meet(a: Point, b: Point, c: Point, d: Point) -> Result<bool, ClipError> {
    let (d1, d2) = (cross(c, d, a)?, cross(c, d, b)?);
    let (d3, d4) = (cross(a, b, c)?, cross(a, b, d)?);
    let zero = Rational::ZERO;
    let opposite = |u: Rational, v: Rational| (u > zero && v < zero) || (u < zero && v > zero);
    if opposite(d1, d2) && opposite(d3, d4) {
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
    let edge = |i: usize| (poly[kept[i]], poly[kept[(i + 1) % n]]);
    for i in 0..n {
        let (a, b) = edge(i);
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            let (c, d) = edge(j);
            if segments_meet(a, b, c, d)? {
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

/// [`even_odd_area`], and whether it had to be rounded: the slabs' areas have many different
/// denominators, and where their exact sum does not fit the exact arithmetic the same sweep
/// is done in floating point and rounded to 12 decimal places.
pub(super) fn covered_area(ring: &[Point]) -> Result<(Rational, bool), ClipError> {
    match even_odd_area_exact(ring) {
        Ok(a) => Ok((a, false)),
        Err(ClipError::Arithmetic(crate::rational::RationalError::Overflow)) => {
            let f: Vec<[f64; 2]> = ring
                .iter()
                .map(|p| [p[0].to_f64(), p[1].to_f64()])
                .collect();
            let a = even_odd_area_f64(&f);
            Ok((Rational::parse(&crate::trace::format_decimal(a, 12))?, true))
        }
        Err(e) => Err(e),
    }
}

/// The sweep of [`even_odd_area`] in floating point.
pub(super) fn even_odd_area_f64(ring: &[[f64; 2]]) -> f64 {
    let n = ring.len();
    let edges: Vec<([f64; 2], [f64; 2])> = (0..n).map(|i| (ring[i], ring[(i + 1) % n])).collect();
    let mut xs: Vec<f64> = ring.iter().map(|p| p[0]).collect();
    for (i, &(a, b)) in edges.iter().enumerate() {
        for &(c, d) in &edges[i + 1..] {
            let (r, s) = ([b[0] - a[0], b[1] - a[1]], [d[0] - c[0], d[1] - c[1]]);
            let denom = r[0] * s[1] - r[1] * s[0];
            if denom == 0.0 {
                continue;
            }
            let ca = [c[0] - a[0], c[1] - a[1]];
            let t = (ca[0] * s[1] - ca[1] * s[0]) / denom;
            let u = (ca[0] * r[1] - ca[1] * r[0]) / denom;
            if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u) {
                xs.push(a[0] + t * r[0]);
            }
        }
    }
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let mut area = 0.0;
    let mut ys: Vec<f64> = Vec::new();
    for w in xs.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        let xm = f64::midpoint(x0, x1);
        ys.clear();
        for &(a, b) in &edges {
            let (lo, hi) = if a[0] <= b[0] { (a, b) } else { (b, a) };
            if lo[0] <= x0 && x1 <= hi[0] && lo[0] < hi[0] {
                ys.push(lo[1] + (hi[1] - lo[1]) * (xm - lo[0]) / (hi[0] - lo[0]));
            }
        }
        ys.sort_by(f64::total_cmp);
        let covered: f64 = ys.chunks_exact(2).map(|p| p[1] - p[0]).sum();
        area += covered * (x1 - x0);
    }
    area
}

pub(super) fn even_odd_area_exact(ring: &[Point]) -> Result<Rational, ClipError> {
    let n = ring.len();
    if n < 3 {
        return Ok(Rational::ZERO);
    }
    let edges: Vec<(Point, Point)> = (0..n).map(|i| (ring[i], ring[(i + 1) % n])).collect();
    let mut xs: Vec<Rational> = ring.iter().map(|p| p[0]).collect();
    for (i, &(a, b)) in edges.iter().enumerate() {
        for &(c, d) in &edges[i + 1..] {
            // The crossing of the two lines, where it lies on both segments.
            let denom = cross(
                [Rational::ZERO; 2],
                [b[0].checked_sub(a[0])?, b[1].checked_sub(a[1])?],
                [d[0].checked_sub(c[0])?, d[1].checked_sub(c[1])?],
            )?;
            if denom == Rational::ZERO || !segments_meet(a, b, c, d)? {
                continue;
            }
            let t = cross(a, c, d)?.checked_div(denom)?;
            xs.push(a[0].checked_add(t.checked_mul(b[0].checked_sub(a[0])?)?)?);
        }
    }
    xs.sort();
    xs.dedup();
    let two = Rational::int(2);
    let mut area = Rational::ZERO;
    let mut ys: Vec<Rational> = Vec::new();
    for w in xs.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        let xm = x0.checked_add(x1)?.checked_div(two)?;
        ys.clear();
        for &(a, b) in &edges {
            let (lo, hi) = if a[0] <= b[0] { (a, b) } else { (b, a) };
            if lo[0] <= x0 && x1 <= hi[0] && lo[0] < hi[0] {
                let slope = hi[1]
                    .checked_sub(lo[1])?
                    .checked_div(hi[0].checked_sub(lo[0])?)?;
                ys.push(lo[1].checked_add(slope.checked_mul(xm.checked_sub(lo[0])?)?)?);
            }
        }
        ys.sort();
        let mut covered = Rational::ZERO;
        for pair in ys.chunks_exact(2) {
            covered = covered.checked_add(pair[1].checked_sub(pair[0])?)?;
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
        let (a, b, c) = (poly[i], poly[(i + 1) % n], poly[(i + 2) % n]);
        let cross = b[0]
            .checked_sub(a[0])?
            .checked_mul(c[1].checked_sub(b[1])?)?
            .checked_sub(
                b[1].checked_sub(a[1])?
                    .checked_mul(c[0].checked_sub(b[0])?)?,
            )?;
        pos |= cross > Rational::ZERO;
        neg |= cross < Rational::ZERO;
    }
    Ok(pos && neg)
}
