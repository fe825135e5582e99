//! Plane geometry for drawing: half-planes and lines cut to a rectangle, label offsets.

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

/// The mean of points in pixels (the origin for none).
pub fn centroid(pts: &[[f32; 2]]) -> [f32; 2] {
    let n = pts.len().max(1) as f32;
    let s = pts
        .iter()
        .fold([0.0, 0.0], |a, p| [a[0] + p[0], a[1] + p[1]]);
    [s[0] / n, s[1] / n]
}

/// A point `d` pixels from `at`, away from `from` (straight up when the two coincide).
pub fn away(at: [f32; 2], from: [f32; 2], d: f32) -> [f32; 2] {
    let (dx, dy) = (at[0] - from[0], at[1] - from[1]);
    let len = dx.hypot(dy);
    if len < 1e-3 {
        return [at[0], at[1] - d];
    }
    [at[0] + dx / len * d, at[1] + dy / len * d]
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
    }
}
