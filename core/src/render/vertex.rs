//! The vertex stage: every vertex once, from model coordinates to clip coordinates, its
//! outcode against the six clipping planes, and (inside) the divide and window-to-viewport to
//! a snapped raster position; the varyings in world coordinates.

use super::light::{NoRecord, light_point};
use super::mesh::Mesh;
use super::order::Order;
use super::pipeline::{FrameCtx, Shading};
use super::workers::Workers;
use glam::{Vec2, Vec3, Vec4};
use serde::{Deserialize, Serialize};

/// Sub-pixel precision: vertices are snapped to `1/SUBPIXEL` of a pixel.
pub const SUBPIXEL: i32 = 256;

/// A vertex after the vertex stage: its outcode and (when inside) its snapped raster
/// position. Its clip coordinates are kept apart (only clipping reads them), so that the
/// setup, which gathers three of these per triangle in the mesh's order, reads 20 bytes per
/// vertex and not 48.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Projected {
    /// Bit k set when plane k (`w+x, w−x, w+y, w−y, w+z, w−z`) is negative; bit 6: non-finite.
    pub(crate) outcode: u8,
    pub(crate) raster: RasterVertex,
}

/// A vertex on screen: snapped position (1/256 pixel), depth in [0, 1] and `1/w`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct RasterVertex {
    pub(crate) x: i32,
    pub(crate) y: i32,
    pub(crate) z: f32,
    pub(crate) inv_w: f32,
}

/// The values interpolated across a triangle.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Varying {
    /// Position in world coordinates.
    pub world: Vec3,
    /// Normal in world coordinates (unit at the vertices).
    pub normal: Vec3,
    /// Colour from per-vertex lighting (Gouraud) or the material's `k_d`.
    pub colour: Vec3,
    /// Texture coordinates `(s, t)` (`(0, 0)` for a mesh without them).
    #[serde(default)]
    pub uv: Vec2,
}

pub(crate) const NON_FINITE: u8 = 1 << 6;

/// The names of the clipping planes, in outcode bit order.
pub const PLANE_NAMES: [&str; 6] = ["w+x", "w−x", "w+y", "w−y", "w+z", "w−z"];

#[inline]
pub(crate) fn plane_distances(c: Vec4) -> [f32; 6] {
    [
        c.w + c.x,
        c.w - c.x,
        c.w + c.y,
        c.w - c.y,
        c.w + c.z,
        c.w - c.z,
    ]
}

#[inline]
pub(crate) fn outcode(c: Vec4) -> u8 {
    if !c.is_finite() {
        return NON_FINITE;
    }
    let d = plane_distances(c);
    let mut code = 0u8;
    for (k, dk) in d.iter().enumerate() {
        if *dk < 0.0 {
            code |= 1 << k;
        }
    }
    code
}

/// `x.round() as i32` (half away from zero) for `|x| < 2^23`, without the library call that
/// `round` is on the baseline x86-64: the truncation `t` is exact, so is `x − t` (both have
/// the same sign and `|t| ≤ |x| < 2|t|` or `t = 0`), and the fraction decides. NaN gives 0 as
/// the cast does.
#[inline]
pub(crate) fn round_to_int(x: f32) -> i32 {
    #[allow(clippy::cast_possible_truncation)]
    let t = x as i32;
    #[allow(clippy::cast_precision_loss)]
    let f = x - t as f32;
    t + i32::from(f >= 0.5) - i32::from(f <= -0.5)
}

/// The divide and window-to-viewport of a clip-space point inside the frustum.
#[inline]
pub(crate) fn to_raster(c: Vec4, width: u32, height: u32) -> RasterVertex {
    let inv_w = 1.0 / c.w;
    let ndc = c.truncate() * inv_w;
    let xr = (ndc.x + 1.0) * 0.5 * width as f32;
    let yr = (1.0 - ndc.y) * 0.5 * height as f32;
    let s = SUBPIXEL as f32;
    // Clipping keeps points inside; the clamp only guards rounding at the border.
    let lim_x = (width as f32 + 1.0) * s;
    let lim_y = (height as f32 + 1.0) * s;
    RasterVertex {
        x: round_to_int((xr * s).clamp(-s, lim_x)),
        y: round_to_int((yr * s).clamp(-s, lim_y)),
        z: ((ndc.z + 1.0) * 0.5).clamp(0.0, 1.0),
        inv_w,
    }
}

/// The vertex stage of one vertex.
// Inlined by measurement: as a call it costs instructions per frame (docs/design.md).
#[allow(clippy::inline_always)]
#[inline(always)]
pub(crate) fn vertex_stage(
    ctx: &FrameCtx<'_>,
    item: usize,
    mesh: &Mesh,
    v: usize,
) -> (Projected, Vec4, Varying) {
    vertex_stage_of(ctx, item, mesh, v, [mesh.positions[v], mesh.normals[v]])
}

/// [`vertex_stage`] of vertex `v` with its position and normal given.
#[allow(clippy::inline_always)]
#[inline(always)]
fn vertex_stage_of(
    ctx: &FrameCtx<'_>,
    item: usize,
    mesh: &Mesh,
    v: usize,
    [p, n]: [Vec3; 2],
) -> (Projected, Vec4, Varying) {
    let m = &ctx.items[item];
    let clip = m.clip_from_model * p.extend(1.0);
    let world = m.world_from_model.transform_point3(p);
    let normal = (m.normal * n).normalize_or_zero();
    let code = outcode(clip);
    let raster = if code == 0 {
        to_raster(clip, ctx.width, ctx.height)
    } else {
        RasterVertex::default()
    };
    let mat_local = mesh.vertex_material.get(v).copied().unwrap_or(0);
    let mat = ctx.material(ctx.scene.items[item].mesh, mat_local);
    let colour = if ctx.settings.shading == Shading::VertexColour {
        mesh.colours.get(v).copied().unwrap_or(mat.diffuse)
    } else if ctx.settings.shading == Shading::Gouraud {
        light_point(
            world,
            normal,
            ctx.eye,
            mat,
            &ctx.scene.lights,
            &ctx.settings,
            &mut NoRecord,
        )
    } else {
        mat.diffuse
    };
    (
        Projected {
            outcode: code,
            raster,
        },
        clip,
        Varying {
            world,
            normal,
            colour,
            uv: mesh.uvs.get(v).copied().unwrap_or(Vec2::ZERO),
        },
    )
}

/// The vertex stage of the frame: every vertex of every draw item once, in tasks of 8192
/// vertices, into `proj`, `clip` and `vary` (one entry per vertex, items one after another).
/// An item with an order (its mesh's setup [`order`](super::order)) has its vertices in that
/// order: entry `s` of the item is vertex `slots[s]`, read from the order's copy of the
/// positions and normals.
pub(crate) fn run(
    ctx: &FrameCtx<'_>,
    workers: Workers,
    slots: &[Option<Order<'_>>],
    proj: &mut Vec<Projected>,
    clip: &mut Vec<Vec4>,
    vary: &mut Vec<Varying>,
) {
    let scene = ctx.scene;
    let nv = ctx.vertex_base.last().copied().unwrap_or(0);
    proj.resize(nv, Projected::default());
    clip.resize(nv, Vec4::ZERO);
    vary.resize(nv, Varying::default());
    let mut tasks = Vec::new();
    let mut proj: &mut [Projected] = proj;
    let mut clip: &mut [Vec4] = clip;
    let mut vary: &mut [Varying] = vary;
    for (item, it) in scene.items.iter().enumerate() {
        let count = scene.meshes[it.mesh].positions.len();
        let mut start = 0;
        while start < count {
            let len = (count - start).min(8192);
            let (p, prest) = std::mem::take(&mut proj).split_at_mut(len);
            let (c, crest) = std::mem::take(&mut clip).split_at_mut(len);
            let (v, vrest) = std::mem::take(&mut vary).split_at_mut(len);
            proj = prest;
            clip = crest;
            vary = vrest;
            tasks.push((item, start, p, c, v));
            start += len;
        }
    }
    workers.for_each(&mut tasks, |(item, start, p, c, v)| {
        let mesh = &ctx.scene.meshes[ctx.scene.items[*item].mesh];
        let out = p.iter_mut().zip(c.iter_mut()).zip(v.iter_mut());
        match slots.get(*item).copied().flatten() {
            Some(order) => {
                let slots = order.slots[*start..].iter().zip(&order.vertices[*start..]);
                for ((&vertex, &pn), ((po, co), vo)) in slots.zip(out) {
                    (*po, *co, *vo) = vertex_stage_of(ctx, *item, mesh, vertex as usize, pn);
                }
            }
            None => {
                for (k, ((po, co), vo)) in out.enumerate() {
                    (*po, *co, *vo) = vertex_stage(ctx, *item, mesh, *start + k);
                }
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::round_to_int;
    use proptest::prelude::*;

    #[test]
    fn rounds_half_away_from_zero() {
        for (x, r) in [
            (0.5, 1),
            (-0.5, -1),
            (1.5, 2),
            (2.5, 3),
            (-2.5, -3),
            (0.499_999_97, 0),
            (-0.499_999_97, 0),
            (4_194_303.5, 4_194_304),
            (8_388_607.0, 8_388_607),
            (-8_388_607.0, -8_388_607),
            (f32::NAN, 0),
        ] {
            assert_eq!(round_to_int(x), r, "{x}");
        }
    }

    proptest! {
        #[test]
        fn equals_the_library_round(x in -8_388_607.0f32..8_388_607.0) {
            #[allow(clippy::cast_possible_truncation)]
            let want = x.round() as i32;
            prop_assert_eq!(round_to_int(x), want);
        }

        #[test]
        fn equals_the_library_round_near_halves(k in -4_000_000i32..4_000_000, d in -2i32..=2) {
            #[allow(clippy::cast_precision_loss)]
            let x = f32::from_bits(((k as f32 + 0.5).to_bits() as i32 + d) as u32);
            #[allow(clippy::cast_possible_truncation)]
            let want = x.round() as i32;
            prop_assert_eq!(round_to_int(x), want);
        }
    }
}
