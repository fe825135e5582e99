//! Texturing per fragment (SYLLABUS 6, 7.5): the texture coordinates at a pixel from their
//! planes (perspective-correct as `(s/w)/(1/w)`, or affine on the screen), the level of detail
//! from the planes' screen derivatives, the sample, and the texture function.
//!
//! The derivatives are exact for the planes: with `A = s/w` and `Q = 1/w` affine on the screen,
//! `s = A/Q` has `∂s/∂x = (A_x − s·Q_x)/Q` (the same for `y` and `t`); affinely `∂s/∂x = A_x`.
//! The batch kernel and the pixel trace call the same functions on the same `f32` inputs, so
//! a traced pixel has the framebuffer's bits.

use super::light::{BATCH, Batch};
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

/// Textures the lanes of a batch of one image-textured material: [`image_texel`] and
/// [`apply`] lane by lane, the same operations in the same order, arranged in three passes so
/// that the first and the last vectorise: the coordinates and `ρ²` of every lane, then lane by
/// lane the levels and the texel lookups, then the texture function.
///
/// Compiled twice with the `simd` feature, as [`light_batch`](super::light::light_batch): for
/// the baseline x86-64 and with AVX2, chosen at run time (the same bits either way).
#[cfg_attr(
    feature = "simd",
    multiversion::multiversion(targets("x86_64+avx+avx2"))
)]
pub(crate) fn image_batch(t: &crate::texture::Texture, tx: Texturing, b: &mut Batch) {
    image_batch_body(t, tx, b);
}

/// The body of [`image_batch`], inlined into each of its versions: the sampler chosen once.
#[allow(clippy::inline_always)]
#[inline(always)]
fn image_batch_body(t: &crate::texture::Texture, tx: Texturing, b: &mut Batch) {
    use crate::texture::Filter::{Bilinear, Nearest};
    use crate::texture::Wrap::{Clamp, Repeat};
    let s = &tx.sampler;
    match (s.filter, s.wrap_s, s.wrap_t, tx.affine) {
        (Bilinear, Repeat, Repeat, false) => image_batch_as::<true, true, true, false>(t, tx, b),
        (Bilinear, Repeat, Clamp, false) => image_batch_as::<true, true, false, false>(t, tx, b),
        (Bilinear, Clamp, Repeat, false) => image_batch_as::<true, false, true, false>(t, tx, b),
        (Bilinear, Clamp, Clamp, false) => image_batch_as::<true, false, false, false>(t, tx, b),
        (Nearest, Repeat, Repeat, false) => image_batch_as::<false, true, true, false>(t, tx, b),
        (Nearest, Repeat, Clamp, false) => image_batch_as::<false, true, false, false>(t, tx, b),
        (Nearest, Clamp, Repeat, false) => image_batch_as::<false, false, true, false>(t, tx, b),
        (Nearest, Clamp, Clamp, false) => image_batch_as::<false, false, false, false>(t, tx, b),
        (Bilinear, Repeat, Repeat, true) => image_batch_as::<true, true, true, true>(t, tx, b),
        (Bilinear, Repeat, Clamp, true) => image_batch_as::<true, true, false, true>(t, tx, b),
        (Bilinear, Clamp, Repeat, true) => image_batch_as::<true, false, true, true>(t, tx, b),
        (Bilinear, Clamp, Clamp, true) => image_batch_as::<true, false, false, true>(t, tx, b),
        (Nearest, Repeat, Repeat, true) => image_batch_as::<false, true, true, true>(t, tx, b),
        (Nearest, Repeat, Clamp, true) => image_batch_as::<false, true, false, true>(t, tx, b),
        (Nearest, Clamp, Repeat, true) => image_batch_as::<false, false, true, true>(t, tx, b),
        (Nearest, Clamp, Clamp, true) => image_batch_as::<false, false, false, true>(t, tx, b),
    }
}

/// The body of [`image_batch`] for one filter, wrap pair and interpolation.
#[allow(clippy::inline_always, clippy::many_single_char_names)]
#[inline(always)]
fn image_batch_as<
    const BILINEAR: bool,
    const REPEAT_S: bool,
    const REPEAT_T: bool,
    const AFFINE: bool,
>(
    t: &crate::texture::Texture,
    tx: Texturing,
    b: &mut Batch,
) {
    use crate::texture::{MipMode, log2_series};
    let n = b.n.min(BATCH);
    let mip = tx.sampler.mip;
    let base = t.base();
    let (w, h) = (f64::from(base.width), f64::from(base.height));
    let mut s = [0f64; BATCH];
    let mut tt = [0f64; BATCH];
    let mut rho2 = [0f64; BATCH];
    // Pass 1, every lane: `coords` and the `ρ²` of `Texture::lambda`.
    let l = &b.lanes;
    let [g0, g1, g2, g3, g4, g5] = &b.grad;
    for i in 0..BATCH {
        let g = [g0[i], g1[i], g2[i], g3[i], g4[i], g5[i]].map(f64::from);
        let (u0, u1) = (f64::from(l.uv[0][i]), f64::from(l.uv[1][i]));
        let d = if AFFINE {
            s[i] = u0;
            tt[i] = u1;
            [g[0], g[2], g[1], g[3]]
        } else {
            let rq = 1.0 / f64::from(l.inv_w[i]);
            let (si, ti) = (u0 * rq, u1 * rq);
            s[i] = si;
            tt[i] = ti;
            [
                (g[0] - si * g[4]) * rq,
                (g[2] - ti * g[4]) * rq,
                (g[1] - si * g[5]) * rq,
                (g[3] - ti * g[5]) * rq,
            ]
        };
        let (a, bb, c, dd) = (d[0] * w, d[1] * h, d[2] * w, d[3] * h);
        rho2[i] = (a * a + bb * bb).max(c * c + dd * dd);
    }
    let mut lambda = [0f64; BATCH];
    if mip != MipMode::Off {
        for i in 0..BATCH {
            lambda[i] = 0.5 * log2_series(rho2[i]);
        }
    }
    // Pass 2, lane by lane: the levels and the texels (`Texture::sample_as`).
    let mut colour = [[0f32; BATCH]; 3];
    for i in 0..n {
        let mut lam = lambda[i];
        if mip != MipMode::Off && !(rho2[i].is_normal() && rho2[i] > 0.0) {
            lam = 0.5 * rho2[i].log2();
        }
        let c = t.sample_levels::<BILINEAR, REPEAT_S, REPEAT_T>(s[i], tt[i], lam, mip);
        for (out, v) in colour.iter_mut().zip(c.to_array()) {
            out[i] = v;
        }
    }
    // Pass 3, every lane: the texture function (`apply`).
    match tx.function {
        crate::texture::TexFunction::Modulate => {
            for (out, c) in b.out.iter_mut().zip(&colour) {
                for i in 0..BATCH {
                    out[i] *= (f64::from(c[i]) / 255.0) as f32;
                }
            }
        }
        crate::texture::TexFunction::Replace => {
            for (out, c) in b.out.iter_mut().zip(&colour) {
                for i in 0..BATCH {
                    out[i] = (f64::from(c[i]) / 255.0) as f32;
                }
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // lanes and channels index several arrays at once
mod tests {
    use super::{BATCH, Batch, Texturing, apply, image_batch, image_batch_body, image_texel};
    use crate::texture::{Filter, Image, MipMode, Sampler, TexFunction, Texture, Wrap};
    use proptest::prelude::*;

    fn texture() -> Texture {
        // 12×10: odd mip levels (6×5, 3×2, 1×1) and distinct texels.
        let texels = (0..120u16)
            .map(|k| {
                let k = f32::from(k);
                [k * 2.0, 255.0 - k, (k * 7.0) % 256.0, 255.0]
            })
            .collect();
        Texture::new(Image::new(12, 10, texels).unwrap())
    }

    fn sampler() -> impl Strategy<Value = Texturing> {
        let filter = prop_oneof![Just(Filter::Nearest), Just(Filter::Bilinear)];
        let wrap = || prop_oneof![Just(Wrap::Repeat), Just(Wrap::Clamp)];
        let mip = prop_oneof![
            Just(MipMode::Off),
            Just(MipMode::Nearest),
            Just(MipMode::Linear)
        ];
        let function = prop_oneof![Just(TexFunction::Modulate), Just(TexFunction::Replace)];
        (filter, wrap(), wrap(), mip, function, any::<bool>()).prop_map(
            |(filter, wrap_s, wrap_t, mip, function, affine)| Texturing {
                sampler: Sampler {
                    filter,
                    wrap_s,
                    wrap_t,
                    mip,
                },
                function,
                affine,
            },
        )
    }

    fn special(i: usize) -> Option<f32> {
        [0.0, -0.0, 1.0e30, -1.0e30, f32::NAN, f32::INFINITY, 1.0e-30]
            .get(i / 13)
            .copied()
            .filter(|_| i % 13 == 5)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// The textured batch, as dispatched on this CPU (AVX2 where it has it) and as compiled
        /// for the baseline, gives the same bits as the per-fragment path (`image_texel` and
        /// `apply`) on every lane, extreme and non-finite coordinates and derivatives included.
        #[test]
        fn textured_batch_equals_the_fragment_path_on_every_path(
            uv in proptest::collection::vec(proptest::array::uniform2(-4.0f32..4.0), BATCH),
            q in proptest::collection::vec(0.05f32..20.0, BATCH),
            grad in proptest::collection::vec(proptest::array::uniform6(-0.5f32..0.5), BATCH),
            lit in proptest::collection::vec(proptest::array::uniform3(0.0f32..1.0), BATCH),
            n in 1..=BATCH,
            tx in sampler(),
        ) {
            let t = texture();
            let mut b = Batch::new();
            b.n = n;
            for i in 0..BATCH {
                b.lanes.inv_w[i] = q[i];
                b.lanes.uv[0][i] = special(i).unwrap_or(uv[i][0]);
                b.lanes.uv[1][i] = uv[i][1];
                for k in 0..6 {
                    b.grad[k][i] = if i % 11 == 3 { 0.0 } else { special(i + 1).unwrap_or(grad[i][k]) };
                }
                for c in 0..3 {
                    b.out[c][i] = lit[i][c];
                }
            }
            let (lanes, grads, out) = (b.lanes, b.grad, b.out);
            image_batch(&t, tx, &mut b);
            let mut base = Batch::new();
            base.n = n;
            (base.lanes, base.grad, base.out) = (lanes, grads, out);
            image_batch_body(&t, tx, &mut base);
            for i in 0..n {
                let g = std::array::from_fn(|k| grads[k][i]);
                let c = image_texel(&t, tx, [lanes.uv[0][i], lanes.uv[1][i]], lanes.inv_w[i], g);
                let want = apply([out[0][i], out[1][i], out[2][i]], c, tx.function);
                for ch in 0..3 {
                    prop_assert_eq!(b.out[ch][i].to_bits(), want[ch].to_bits(), "lane {} channel {}", i, ch);
                    prop_assert_eq!(base.out[ch][i].to_bits(), want[ch].to_bits(), "lane {} channel {}", i, ch);
                }
            }
        }
    }
}
