//! Rasterisation: the exact span of every row of a triangle from its integer edge functions,
//! and the z-buffer pass of a strip, which records the front triangle of each pixel.

use super::framebuffer::Strip;
use super::pipeline::{FrameCtx, STRIP_ROWS};
use super::setup::{ChunkOut, SetupTri};

/// Packs a chunk and a triangle index into the visibility buffer's id.
pub(crate) const CHUNK_SHIFT: u32 = 20;

pub(crate) const TRI_MASK: u32 = (1 << CHUNK_SHIFT) - 1;

/// Calls `visit(px, py, e, z)` for every covered pixel of `tri` in rows `rows`, in row order,
/// left to right, with the exact (biased) edge values and the depth. The depth is computed
/// exactly from the edge values at the first pixel of each row's span and then stepped by
/// `∂z/∂x` (the pixel trace calls this same function, so it sees the same depths).
#[allow(clippy::inline_always)]
#[inline(always)]
pub(crate) fn rasterise(
    tri: &SetupTri,
    rows: std::ops::Range<u32>,
    mut visit: impl FnMut(u32, u32, &[i64; 3], f32),
) {
    let y0 = u32::from(tri.y0).max(rows.start);
    let y1 = u32::from(tri.y1).min(rows.end.saturating_sub(1));
    if y0 > y1 {
        return;
    }
    let (x0, x1) = (i64::from(tri.x0), i64::from(tri.x1));
    let dzdx = tri.edges[1].a as f32 * tri.kz1 + tri.edges[2].a as f32 * tri.kz2;
    // Half-open ranges: `RangeInclusive` costs an extra check per step in these hot loops.
    // The exact span of each row where every edge function is ≥ 0, so no test per pixel. With
    // r = b·y + c and d = |a|, edge i holds F = ⌊r/d⌋ (r − d·F in `rem`), stepped from row to
    // row by ⌊b/d⌋ and b mod d: the span is x ≥ −F where a > 0, x ≤ F where a < 0; where
    // a = 0 the row is in or out as a whole (r ≥ 0, r kept in `rem`).
    let mut floor = [0i64; 3];
    let mut rem = [0i64; 3];
    let mut step = [(0i64, 0i64); 3];
    let mut d = [0i64; 3];
    for (i, e) in tri.edges.iter().enumerate() {
        let r = e.b * i64::from(y0) + e.c;
        if e.a == 0 {
            rem[i] = r;
            step[i] = (0, e.b);
        } else {
            d[i] = e.a.abs();
            floor[i] = floor_div(r, d[i]);
            rem[i] = r - d[i] * floor[i];
            let q = floor_div(e.b, d[i]);
            step[i] = (q, e.b - d[i] * q);
        }
    }
    // Half-open ranges: `RangeInclusive` costs an extra check per step in these hot loops.
    #[allow(clippy::range_plus_one)]
    for py in y0..y1 + 1 {
        let py64 = i64::from(py);
        let (mut lo, mut hi) = (x0, x1);
        for i in 0..3 {
            let a = tri.edges[i].a;
            if a > 0 {
                lo = lo.max(-floor[i]);
            } else if a < 0 {
                hi = hi.min(floor[i]);
            } else if rem[i] < 0 {
                lo = 1;
                hi = 0;
            }
            floor[i] += step[i].0;
            rem[i] += step[i].1;
            if d[i] > 0 && rem[i] >= d[i] {
                rem[i] -= d[i];
                floor[i] += 1;
            }
        }
        if lo > hi {
            continue;
        }
        let mut e = tri.edge_values(lo, py64);
        let mut z = tri.depth(&e);
        #[allow(clippy::range_plus_one)]
        for px in lo..hi + 1 {
            visit(px as u32, py, &e, z);
            e[0] += tri.edges[0].a;
            e[1] += tri.edges[1].a;
            e[2] += tri.edges[2].a;
            z += dzdx;
        }
    }
}

/// Below this magnitude an `i64` converts to `f64` exactly, and the quotient of two such
/// numbers, rounded once, lies on the same side of every integer as the exact one (a
/// non-integer quotient n/d is at least 1/d from the next integer, the rounding error is
/// below |n/d|·2⁻⁵³ < 1/d); so floor and ceil of the `f64` quotient are exact.
const EXACT_F64: i64 = 1 << 52;

/// `⌊n/d⌋` for `d > 0`, by one `f64` division where that is exact (see [`EXACT_F64`]).
#[inline]
fn floor_div(n: i64, d: i64) -> i64 {
    if n.abs() < EXACT_F64 && d < EXACT_F64 {
        #[allow(clippy::cast_precision_loss, clippy::cast_possible_truncation)]
        {
            let q = n as f64 / d as f64;
            let t = q as i64;
            t - i64::from((t as f64) > q)
        }
    } else {
        n.div_euclid(d)
    }
}

#[cfg(test)]
mod div_tests {
    use super::floor_div;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn float_division_rounds_as_the_integer_one(n in -(1i64 << 45)..(1i64 << 45), d in 1i64..(1 << 30)) {
            prop_assert_eq!(floor_div(n, d), n.div_euclid(d));
        }

        #[test]
        fn near_integer_quotients(k in -(1i64 << 20)..(1i64 << 20), d in 1i64..(1 << 30), j in -2i64..=2) {
            let n = k * d + j;
            prop_assert_eq!(floor_div(n, d), n.div_euclid(d));
        }
    }

    #[test]
    fn huge_values_take_the_integer_path() {
        let n = i64::MAX / 3;
        assert_eq!(floor_div(n, 7), n.div_euclid(7));
        assert_eq!(floor_div(-n, 7), (-n).div_euclid(7));
        assert_eq!(floor_div(-6, 3), -2);
        assert_eq!(floor_div(-7, 3), -3);
        assert_eq!(floor_div(7, 3), 2);
    }
}

/// The z-buffer pass of strip `s`: rasterises every triangle binned to it, in submission
/// order, into the strip's depth buffer `depth_buf` (cleared to 1) and records the front
/// triangle of each pixel in `ids_buf` (cleared to [`NO_FACE`]) as chunk and triangle index.
/// Where a chunk was set up out of submission order ([`ChunkOut::permuted`]), the strip's
/// triangles are first copied and sorted by face (`sorted` is the scratch), which is
/// submission order:
/// the faces of the opaque items grow with the item, a clipped triangle's pieces share its
/// face and follow each other in their chunk.
// Inlined by measurement: as a call it costs instructions per frame (docs/design.md).
#[allow(clippy::inline_always)]
#[inline(always)]
pub(crate) fn depth_pass(
    ctx: &FrameCtx<'_>,
    chunks: &[ChunkOut],
    s: &mut Strip<'_>,
    depth_buf: &mut [f32],
    ids_buf: &mut [u32],
    sorted: &mut (Vec<u64>, Vec<(u32, SetupTri)>),
) {
    let strip = (s.rows.start / STRIP_ROWS) as usize;
    let width = ctx.width as usize;
    let y_base = s.rows.start as usize;
    let depth_test = ctx.settings.depth_test;
    let mut fragments = 0u64;
    let mut passed = 0u64;
    let rows = s.rows.clone();
    let mut draw = |id: u32, tri: &SetupTri| {
        let depth = &mut *depth_buf;
        let ids = &mut *ids_buf;
        rasterise(tri, rows.clone(), |px, py, _, z| {
            fragments += 1;
            let i = (py as usize - y_base) * width + px as usize;
            if !depth_test {
                ids[i] = id;
                passed += 1;
            } else if z < depth[i] {
                depth[i] = z;
                ids[i] = id;
                passed += 1;
            }
        });
    };
    if chunks.iter().any(|c| c.permuted) {
        // The strip's triangles are copied in the order of the chunks (which is near memory
        // order) and then drawn from the copy in the order of their faces.
        let (keys, local) = sorted;
        keys.clear();
        local.clear();
        for (ci, chunk) in chunks.iter().enumerate() {
            let Some(bin) = chunk.bins.get(strip) else {
                continue;
            };
            for &ti in bin {
                let tri = &chunk.tris[ti as usize];
                keys.push((u64::from(tri.face) << 32) | local.len() as u64);
                local.push((((ci as u32) << CHUNK_SHIFT) | ti, *tri));
            }
        }
        keys.sort_unstable();
        for &key in keys.iter() {
            #[allow(clippy::cast_possible_truncation)]
            let (id, tri) = &local[key as u32 as usize];
            draw(*id, tri);
        }
    } else {
        for (ci, chunk) in chunks.iter().enumerate() {
            let Some(bin) = chunk.bins.get(strip) else {
                continue;
            };
            for &ti in bin {
                draw(((ci as u32) << CHUNK_SHIFT) | ti, &chunk.tris[ti as usize]);
            }
        }
    }
    s.stats.fragments = fragments;
    s.stats.depth_passed = passed;
}

#[cfg(test)]
mod tests {
    use super::rasterise;
    use crate::render::setup::{EdgeFn, SetupTri};
    use crate::render::vertex::SUBPIXEL;
    use proptest::prelude::*;

    /// A triangle from subpixel vertices (ordered so that it has positive area), with a
    /// bounding box of `bx × by` pixels from the origin, as `push_setup` orders it.
    fn tri(mut q: [(i64, i64); 3], bx: u16, by: u16) -> Option<SetupTri> {
        let area = (q[1].0 - q[0].0) * (q[2].1 - q[0].1) - (q[2].0 - q[0].0) * (q[1].1 - q[0].1);
        if area == 0 {
            return None;
        }
        if area < 0 {
            q.swap(1, 2);
        }
        Some(SetupTri {
            edges: [
                EdgeFn::new(q[1], q[2]),
                EdgeFn::new(q[2], q[0]),
                EdgeFn::new(q[0], q[1]),
            ],
            x0: 0,
            x1: bx - 1,
            y0: 0,
            y1: by - 1,
            ..SetupTri::default()
        })
    }

    proptest! {
        /// The spans stepped row by row are exactly the pixels where every edge function is
        /// ≥ 0, for any rows range (strips), thin, steep and horizontal edges included.
        #[test]
        fn row_spans_are_the_covered_pixels(
            v in proptest::array::uniform3((0i64..48 * 256, 0i64..40 * 256)),
            snap in proptest::array::uniform3(0usize..3),
            rows in 0u32..40,
            len in 1u32..40,
        ) {
            let s = i64::from(SUBPIXEL);
            // Some vertices snapped to pixel centres and shared rows: edges through samples.
            let mut q = v;
            for (k, p) in q.iter_mut().enumerate() {
                if snap[k] == 1 {
                    *p = ((p.0 / s) * s + s / 2, (p.1 / s) * s + s / 2);
                } else if snap[k] == 2 {
                    p.1 = q_row(v[0].1, s);
                }
            }
            let Some(t) = tri(q, 48, 40) else { return Ok(()) };
            let range = rows..(rows + len).min(40);
            let mut got = Vec::new();
            rasterise(&t, range.clone(), |x, y, e, _| {
                assert_eq!(*e, t.edge_values(i64::from(x), i64::from(y)));
                got.push((x, y));
            });
            let mut want = Vec::new();
            for y in range {
                for x in 0..48u32 {
                    let e = t.edge_values(i64::from(x), i64::from(y));
                    if e.iter().all(|&v| v >= 0) {
                        want.push((x, y));
                    }
                }
            }
            prop_assert_eq!(got, want);
        }
    }

    fn q_row(y: i64, s: i64) -> i64 {
        (y / s) * s + s / 2
    }
}
