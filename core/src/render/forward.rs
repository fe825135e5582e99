//! The forward pass: triangles drawn fragment by fragment in submission order with the
//! switches of OpenGL's fixed-function per-fragment operations (SYLLABUS 9): the stencil test,
//! the depth test, blending with the factors of `glBlendFunc`, and the depth, colour and
//! stencil writes. [`Renderer::render`](super::Renderer::render) draws its transparent items
//! with it after the opaque ones; [`Renderer::draw`](super::Renderer::draw) draws a whole scene
//! with it into a framebuffer that is not cleared (the passes of the stencil mirror).
//!
//! The opaque pass is deferred (each pixel shaded once, see [`pipeline`](super::pipeline));
//! this pass is separate code, so the opaque path has no per-fragment test for it.
//!
//! Colour precision, as OpenGL with an RGBA8 colour buffer: the fragment's colour is the
//! shader's `f32` result clamped to [0, 1] (not rounded to 8 bits first; a flat-shaded triangle
//! is the exception, its colour is computed once per triangle as RGBA8 and read back as
//! `k/255`); the destination is read from the buffer as `d/255`; the factors and the equation
//! `c = k_src·src + k_dst·dst` are evaluated in `f32`, clamped to [0, 1], and stored as
//! `⌊255·c + ½⌋` (the rounding of [`to_rgba8`](super::pipeline::to_rgba8)). The alpha channel
//! is blended with the same factors.

use super::framebuffer::{NO_FACE, Strip};
use super::pipeline::{FrameCtx, STRIP_ROWS};
use super::raster::rasterise;
use super::setup::ChunkOut;
use super::shade::fragment_colour;
use crate::blend::equation::Factor;
use serde::{Deserialize, Serialize};

/// The per-fragment switches of one forward draw (OpenGL's state for `glDrawArrays`).
#[allow(clippy::struct_excessive_bools)] // independent switches, as in OpenGL
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct DrawState {
    /// The depth test `GL_LESS` against the framebuffer's depth.
    pub depth_test: bool,
    /// Write the depth of a fragment that passed (`glDepthMask`).
    pub depth_write: bool,
    /// Write the colour (`glColorMask`, all four channels together).
    pub colour_write: bool,
    /// Blend with `(sfactor, dfactor)` (`glBlendFunc`), or overwrite.
    pub blend: Option<(Factor, Factor)>,
    /// Draw only where the stencil equals this (`glStencilFunc(GL_EQUAL, ref, 0xff)`).
    pub stencil_equal: Option<u8>,
    /// Where a fragment passes, write this into the stencil
    /// (`glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)`).
    pub stencil_write: Option<u8>,
    /// Front faces are clockwise in NDC (`glFrontFace(GL_CW)`): for a model matrix with a
    /// negative determinant, such as a reflection, which turns every triangle over.
    pub front_clockwise: bool,
}

impl DrawState {
    /// Opaque drawing: depth test and write, colour written, no blending, no stencil.
    pub const OPAQUE: DrawState = DrawState {
        depth_test: true,
        depth_write: true,
        colour_write: true,
        blend: None,
        stencil_equal: None,
        stencil_write: None,
        front_clockwise: false,
    };

    /// The transparent pass: depth test on, depth write off, blended with
    /// `SRC_ALPHA, ONE_MINUS_SRC_ALPHA`.
    pub const TRANSPARENT: DrawState = DrawState {
        depth_write: false,
        blend: Some((Factor::SrcAlpha, Factor::OneMinusSrcAlpha)),
        ..DrawState::OPAQUE
    };
}

impl Default for DrawState {
    fn default() -> Self {
        Self::OPAQUE
    }
}

/// In which order [`Renderer::render`](super::Renderer::render) draws the transparent items.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TransparentOrder {
    /// Back to front by the view depth of each item's centre (the centre of its mesh's
    /// bounding box, moved by its model matrix); items at the same depth in submission order.
    #[default]
    BackToFront,
    /// In submission order (wrong where transparent items overlap: a nearer one drawn first
    /// is not seen through the farther one, which the depth test then rejects or which is
    /// blended over it).
    Submission,
}

/// The value of factor `f` for channel `i` (OpenGL's quadruples, as [`Factor::value`]).
#[inline]
fn factor(f: Factor, i: usize, s: &[f32; 4], d: &[f32; 4]) -> f32 {
    match f {
        Factor::Zero => 0.0,
        Factor::One => 1.0,
        Factor::SrcColor => s[i],
        Factor::OneMinusSrcColor => 1.0 - s[i],
        Factor::DstColor => d[i],
        Factor::OneMinusDstColor => 1.0 - d[i],
        Factor::SrcAlpha => s[3],
        Factor::OneMinusSrcAlpha => 1.0 - s[3],
        Factor::DstAlpha => d[3],
        Factor::OneMinusDstAlpha => 1.0 - d[3],
    }
}

/// `[0, 1]`, NaN to 0.
#[inline]
// Not `clamp`: it keeps NaN.
#[allow(clippy::manual_clamp)]
fn unit(x: f32) -> f32 {
    x.max(0.0).min(1.0)
}

/// One channel in [0, 1] to 0–255: `⌊255·c + ½⌋`.
#[inline]
#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
fn to_byte(c: f32) -> u8 {
    (unit(c) * 255.0 + 0.5) as u8
}

/// The RGBA8 result of blending `src` (in [0, 1] after clamping) onto the stored `dst` with
/// `(sfactor, dfactor)`, as described in the module documentation.
pub fn blend_rgba8(src: [f32; 4], dst: [u8; 4], sfactor: Factor, dfactor: Factor) -> [u8; 4] {
    let s = src.map(unit);
    let d = dst.map(|x| f32::from(x) / 255.0);
    std::array::from_fn(|i| {
        let c = s[i] * factor(sfactor, i, &s, &d) + d[i] * factor(dfactor, i, &s, &d);
        to_byte(c)
    })
}

/// The forward pass of strip `s`: every triangle binned to it, chunk by chunk and in each
/// chunk in submission order, fragment by fragment through the stencil test, the depth test,
/// the colour (blended or not), the depth and the stencil writes of `state`.
pub(crate) fn forward_pass(
    ctx: &FrameCtx<'_>,
    chunks: &[ChunkOut],
    s: &mut Strip<'_>,
    state: &DrawState,
) {
    let strip = (s.rows.start / STRIP_ROWS) as usize;
    let width = ctx.width as usize;
    let y_base = s.rows.start as usize;
    let mut fragments = 0u64;
    let mut passed = 0u64;
    let rows = s.rows.clone();
    let (colour, depth, face, stencil) =
        (&mut *s.colour, &mut *s.depth, &mut *s.face, &mut *s.stencil);
    for chunk in chunks {
        let Some(bin) = chunk.bins.get(strip) else {
            continue;
        };
        for &ti in bin {
            let ti = ti as usize;
            let tri = &chunk.tris[ti];
            let opacity = ctx
                .opacity
                .get(tri.material as usize)
                .copied()
                .unwrap_or(1.0);
            rasterise(tri, rows.clone(), |px, py, _, z| {
                fragments += 1;
                let i = (py as usize - y_base) * width + px as usize;
                if state.stencil_equal.is_some_and(|r| stencil[i] != r) {
                    return;
                }
                if state.depth_test && z >= depth[i] {
                    return;
                }
                passed += 1;
                if state.colour_write {
                    let (rgb, texel_alpha) = fragment_colour(ctx, chunk, ti, px, py);
                    let src = [rgb.x, rgb.y, rgb.z, opacity * texel_alpha];
                    let out = &mut colour[4 * i..4 * i + 4];
                    let c = match state.blend {
                        Some((sf, df)) => {
                            let dst = [out[0], out[1], out[2], out[3]];
                            blend_rgba8(src, dst, sf, df)
                        }
                        None => src.map(to_byte),
                    };
                    out.copy_from_slice(&c);
                }
                if state.depth_write {
                    depth[i] = z;
                    face[i] = tri.face;
                }
                if let Some(r) = state.stencil_write {
                    stencil[i] = r;
                }
            });
        }
    }
    s.stats.fragments += fragments;
    s.stats.depth_passed += passed;
    if state.depth_write {
        s.stats.covered_pixels = face.iter().filter(|&&f| f != NO_FACE).count() as u64;
    }
}

#[cfg(test)]
mod tests {
    use super::{Factor, blend_rgba8};
    use crate::blend::equation::{BlendInput, blend};
    use crate::rational::Rational;

    #[test]
    fn one_zero_is_the_source_and_zero_one_the_destination() {
        let src = [0.2, 0.4, 0.6, 0.5];
        let dst = [10, 20, 30, 255];
        assert_eq!(
            blend_rgba8(src, dst, Factor::One, Factor::Zero),
            [51, 102, 153, 128]
        );
        assert_eq!(blend_rgba8(src, dst, Factor::Zero, Factor::One), dst);
    }

    #[test]
    fn agrees_with_the_exact_equation_for_every_factor_pair() {
        // Colours of k/4 and destinations of k·85/255 = k/3: exact in f32 and in the rational
        // trace, so both must give the same bytes after rounding.
        let q = |n: i128, d: i128| Rational::new(n, d).unwrap_or(Rational::ZERO);
        let src = [q(1, 1), q(1, 2), q(0, 1), q(3, 4)];
        let dst = [q(0, 1), q(1, 3), q(2, 3), q(1, 1)];
        for sf in Factor::ALL {
            for df in Factor::ALL {
                let exact = blend(&BlendInput {
                    src: src.clone(),
                    dst: dst.clone(),
                    sfactor: sf,
                    dfactor: df,
                })
                .expect("exact blend")
                .color();
                let want = exact.map(|c| {
                    let x = c.to_f64() * 255.0 + 0.5;
                    x.floor() as u8
                });
                let got = blend_rgba8([1.0, 0.5, 0.0, 0.75], [0, 85, 170, 255], sf, df);
                for ch in 0..4 {
                    assert!(
                        got[ch].abs_diff(want[ch]) <= 1,
                        "{sf:?} {df:?} channel {ch}: {got:?} vs {want:?}"
                    );
                }
            }
        }
    }
}
