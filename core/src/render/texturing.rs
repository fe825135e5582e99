//! Texturing per fragment (SYLLABUS 6, 7.5): the texture coordinates at a pixel from their
//! planes (perspective-correct as `(s/w)/(1/w)`, or affine on the screen), the level of detail
//! from the planes' screen derivatives, the sample, and the texture function.
//!
//! The derivatives are exact for the planes: with `A = s/w` and `Q = 1/w` affine on the screen,
//! `s = A/Q` has `∂s/∂x = (A_x − s·Q_x)/Q` (the same for `y` and `t`); affinely `∂s/∂x = A_x`.
//! The batch kernel and the pixel trace call the same functions on the same `f32` inputs, so
//! a traced pixel has the framebuffer's bits.

use super::pipeline::Texturing;
use super::setup::AttrPlanes;
use crate::texture::{Footprint, MaterialTexture, TexFunction, footprint, levels_for};
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};

/// The screen derivatives of a triangle's planes as [`Batch::grad`](super::light::Batch)
/// holds them: `(s/w)_x, (s/w)_y, (t/w)_x, (t/w)_y, (1/w)_x, (1/w)_y`.
#[inline]
pub(crate) fn gradients(pl: &AttrPlanes) -> [f32; 6] {
    [
        pl.uv[0][1],
        pl.uv[0][2],
        pl.uv[1][1],
        pl.uv[1][2],
        pl.inv_w[1],
        pl.inv_w[2],
    ]
}

/// `(s, t)` and `(∂s/∂x, ∂t/∂x, ∂s/∂y, ∂t/∂y)` at a fragment whose planes give `uv` and
/// `q = 1/w`, with the planes' derivatives `g`.
#[inline]
pub(crate) fn coords(uv: [f32; 2], q: f32, g: [f32; 6], affine: bool) -> ([f64; 2], [f64; 4]) {
    let g = g.map(f64::from);
    let (u0, u1) = (f64::from(uv[0]), f64::from(uv[1]));
    if affine {
        return ([u0, u1], [g[0], g[2], g[1], g[3]]);
    }
    let rq = 1.0 / f64::from(q);
    let (s, t) = (u0 * rq, u1 * rq);
    (
        [s, t],
        [
            (g[0] - s * g[4]) * rq,
            (g[2] - t * g[4]) * rq,
            (g[1] - s * g[5]) * rq,
            (g[3] - t * g[5]) * rq,
        ],
    )
}

/// What the sampler did at one fragment, for the pixel trace.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TexelTrace {
    /// The kind: `image`, `cube` or `environment`.
    pub kind: String,
    /// `(s, t)` (image) or `(s, t)` on the cube face.
    pub st: [f64; 2],
    /// The cube face (`+x`, …) of a cube or environment map.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub face: Option<String>,
    /// The direction looked up (cube: the position; environment: the reflected view vector).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub direction: Option<[f64; 3]>,
    /// `(∂s/∂x, ∂t/∂x, ∂s/∂y, ∂t/∂y)`.
    pub derivatives: [f64; 4],
    /// `λ = log₂ ρ`.
    pub lambda: f64,
    /// The mip levels used and the weight towards the coarser.
    pub levels: (usize, usize, f64),
    /// The texels of the finer level `(i, j)` and their weights.
    pub texels: Vec<([u32; 2], f64)>,
    /// The sampled colour, 0–255.
    pub colour: [f64; 4],
}

/// The texel colour (0–255) of an image texture at a fragment: the coordinates, the level of
/// detail and the sample (the hot path of a textured batch).
// Inlined by measurement: the per-lane call of a textured batch.
#[allow(clippy::inline_always)]
#[inline(always)]
pub(crate) fn image_texel(
    t: &crate::texture::Texture,
    tx: Texturing,
    uv: [f32; 2],
    q: f32,
    g: [f32; 6],
) -> [f64; 4] {
    image_texel_with(
        t,
        crate::texture::Texture::sampler_fn(&tx.sampler),
        tx,
        uv,
        q,
        g,
    )
}

/// [`image_texel`] with the sampling function chosen once (for a batch).
#[allow(clippy::inline_always)]
#[inline(always)]
pub(crate) fn image_texel_with(
    t: &crate::texture::Texture,
    f: crate::texture::SampleFn,
    tx: Texturing,
    uv: [f32; 2],
    q: f32,
    g: [f32; 6],
) -> [f64; 4] {
    let (st, d) = coords(uv, q, g, tx.affine);
    let lambda = if tx.sampler.mip == crate::texture::MipMode::Off {
        0.0
    } else {
        t.lambda(d[0], d[1], d[2], d[3])
    };
    f(t, st[0], st[1], lambda, tx.sampler.mip)
}

/// The texel colour (0–255) at a fragment; `record` receives the details.
#[allow(clippy::too_many_arguments)]
#[inline]
pub(crate) fn sample(
    tex: &MaterialTexture,
    tx: Texturing,
    uv: [f32; 2],
    q: f32,
    g: [f32; 6],
    world: Vec3,
    normal: Vec3,
    eye: Vec3,
    record: Option<&mut TexelTrace>,
) -> [f64; 4] {
    match tex {
        MaterialTexture::Image(t) => {
            let Some(r) = record else {
                return image_texel(t, tx, uv, q, g);
            };
            let (st, d) = coords(uv, q, g, tx.affine);
            let lambda = t.lambda(d[0], d[1], d[2], d[3]);
            let c = image_texel(t, tx, uv, q, g);
            {
                let levels = levels_for(lambda, t.levels.len(), tx.sampler.mip);
                let img = &t.levels[levels.0];
                let f: Footprint = footprint(
                    img,
                    st[0],
                    st[1],
                    tx.sampler.filter,
                    tx.sampler.wrap_s,
                    tx.sampler.wrap_t,
                );
                *r = TexelTrace {
                    kind: "image".into(),
                    st,
                    face: None,
                    direction: None,
                    derivatives: d,
                    lambda,
                    levels,
                    texels: f.taps(),
                    colour: c,
                };
            }
            c
        }
        MaterialTexture::Cube(c) | MaterialTexture::Environment(c) => {
            let d = if matches!(tex, MaterialTexture::Cube(_)) {
                world.as_dvec3()
            } else {
                let v = (eye - world).as_dvec3().normalize_or_zero();
                let n = normal.as_dvec3().normalize_or_zero();
                2.0 * n.dot(v) * n - v
            };
            let colour = c.sample(d.to_array());
            if let Some(r) = record {
                let look = crate::texture::cube::lookup(d.to_array());
                *r = TexelTrace {
                    kind: if matches!(tex, MaterialTexture::Cube(_)) {
                        "cube"
                    } else {
                        "environment"
                    }
                    .into(),
                    st: look.map_or([0.0; 2], |l| [l.1, l.2]),
                    face: look.map(|l| l.0.label().to_string()),
                    direction: Some(DVec3::to_array(&d)),
                    derivatives: [0.0; 4],
                    lambda: 0.0,
                    levels: (0, 0, 0.0),
                    texels: Vec::new(),
                    colour,
                };
            }
            colour
        }
    }
}

/// The texture function: `I = I_B * I_T / 255` (modulate) or `I_T / 255` (replace).
#[inline]
pub(crate) fn apply(lit: [f32; 3], c: [f64; 4], f: TexFunction) -> [f32; 3] {
    let t = [c[0], c[1], c[2]].map(|x| (x / 255.0) as f32);
    match f {
        TexFunction::Modulate => [lit[0] * t[0], lit[1] * t[1], lit[2] * t[2]],
        TexFunction::Replace => t,
    }
}
