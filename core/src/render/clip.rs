//! Clipping in homogeneous coordinates: Sutherland–Hodgman against the planes
//! `w±x, w±y, w±z ≥ 0`, before the divide.

use super::vertex::{Varying, plane_distances};
use glam::Vec4;

/// A vertex during clipping.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct ClipVertex {
    pub(crate) clip: Vec4,
    pub(crate) vary: Varying,
}

fn lerp_vertex(a: &ClipVertex, b: &ClipVertex, t: f32) -> ClipVertex {
    ClipVertex {
        clip: a.clip + (b.clip - a.clip) * t,
        vary: Varying {
            world: a.vary.world + (b.vary.world - a.vary.world) * t,
            normal: a.vary.normal + (b.vary.normal - a.vary.normal) * t,
            colour: a.vary.colour + (b.vary.colour - a.vary.colour) * t,
            uv: a.vary.uv + (b.vary.uv - a.vary.uv) * t,
        },
    }
}

/// The most vertices a triangle clipped by six planes can have.
pub(crate) const MAX_CLIPPED: usize = 9;

/// Sutherland–Hodgman against the planes in `planes` (outcode bits), in homogeneous
/// coordinates. Returns the number of vertices left in `poly`.
pub(crate) fn clip_polygon(
    poly: &mut [ClipVertex; MAX_CLIPPED],
    mut n: usize,
    planes: u8,
) -> usize {
    let mut out = [ClipVertex::default(); MAX_CLIPPED];
    for k in 0..6 {
        if planes & (1 << k) == 0 || n == 0 {
            continue;
        }
        let d = |v: &ClipVertex| plane_distances(v.clip)[k];
        let mut m = 0;
        for i in 0..n {
            let s = &poly[i];
            let e = &poly[(i + 1) % n];
            let (ds, de) = (d(s), d(e));
            let (s_in, e_in) = (ds >= 0.0, de >= 0.0);
            if s_in != e_in && m < MAX_CLIPPED {
                // Always from the inside vertex towards the outside one, so that a shared edge
                // is cut at the same point by both of its triangles.
                let (a, b, da, db) = if s_in { (s, e, ds, de) } else { (e, s, de, ds) };
                let t = da / (da - db);
                let mut p = lerp_vertex(a, b, t);
                // Put the new vertex exactly onto the plane.
                let c = &mut p.clip;
                match k {
                    0 => c.x = -c.w,
                    1 => c.x = c.w,
                    2 => c.y = -c.w,
                    3 => c.y = c.w,
                    4 => c.z = -c.w,
                    _ => c.z = c.w,
                }
                out[m] = p;
                m += 1;
            }
            if e_in && m < MAX_CLIPPED {
                out[m] = *e;
                m += 1;
            }
        }
        poly[..m].copy_from_slice(&out[..m]);
        n = m;
    }
    n
}
