//! The fragment stage: the colour of a covered pixel (unlit, flat, Gouraud, vertex colours
//! or Phong), and the shading pass of a strip, which shades each pixel once.

use super::framebuffer::{NO_FACE, Strip, channel32, fill_run, put_run, to_rgba8};
use super::light::{
    BACKGROUND_RUN, BATCH, Batch, LANES, NoRecord, PAD, Recorder, RowPlanes, light_batch,
    light_point,
};
use super::pipeline::{FrameCtx, Shading};
use super::raster::{CHUNK_SHIFT, TRI_MASK};
use super::setup::{ChunkOut, eval_attributes};
use super::texturing::{self, TexelTrace};
use glam::Vec3;

/// Shades one covered pixel `(px, py)` of triangle `ti` of `chunk`.
#[inline]
pub(crate) fn shade_fragment<R: Recorder>(
    ctx: &FrameCtx<'_>,
    chunk: &ChunkOut,
    ti: usize,
    px: u32,
    py: u32,
    rec: &mut R,
) -> [u8; 4] {
    shade_fragment_traced(ctx, chunk, ti, px, py, rec, None)
}

/// [`shade_fragment`], also recording what the texture sampler did.
#[inline]
pub(crate) fn shade_fragment_traced<R: Recorder>(
    ctx: &FrameCtx<'_>,
    chunk: &ChunkOut,
    ti: usize,
    px: u32,
    py: u32,
    rec: &mut R,
    texel: Option<&mut TexelTrace>,
) -> [u8; 4] {
    let tri = &chunk.tris[ti];
    let textured = ctx
        .textures
        .get(tri.material as usize)
        .copied()
        .flatten()
        .is_some();
    if !textured && matches!(ctx.settings.shading, Shading::Unlit | Shading::Flat) {
        return tri.flat;
    }
    to_rgba8(fragment_colour_traced(ctx, chunk, ti, px, py, rec, texel).0)
}

/// The colour of a covered pixel before it is clamped and rounded to RGBA8, and the texel's
/// alpha (1 without a texture): the source colour of the forward pass. Unlit it is `k_d`,
/// flat the triangle's RGBA8 colour read back as `k/255`.
#[inline]
pub(crate) fn fragment_colour(
    ctx: &FrameCtx<'_>,
    chunk: &ChunkOut,
    ti: usize,
    px: u32,
    py: u32,
) -> (Vec3, f32) {
    fragment_colour_traced(ctx, chunk, ti, px, py, &mut NoRecord, None)
}

#[inline]
fn fragment_colour_traced<R: Recorder>(
    ctx: &FrameCtx<'_>,
    chunk: &ChunkOut,
    ti: usize,
    px: u32,
    py: u32,
    rec: &mut R,
    texel: Option<&mut TexelTrace>,
) -> (Vec3, f32) {
    let tri = &chunk.tris[ti];
    let texture = ctx.textures.get(tri.material as usize).copied().flatten();
    let mat = || &ctx.materials[(tri.material as usize).min(ctx.materials.len() - 1)];
    let flat = || {
        Vec3::from_array(
            tri.flat.map(|c| f32::from(c) / 255.0)[..3]
                .try_into()
                .unwrap_or([0.0; 3]),
        )
    };
    let Some(tex) = texture else {
        let c = match ctx.settings.shading {
            Shading::Unlit => mat().diffuse,
            Shading::Flat => flat(),
            Shading::Gouraud | Shading::VertexColour => {
                let (dx, dy) = tri.offset(px, py);
                eval_attributes(&chunk.planes[ti], dx, dy).world_or_colour()
            }
            Shading::Phong => {
                let (dx, dy) = tri.offset(px, py);
                let at = eval_attributes(&chunk.planes[ti], dx, dy);
                let (world, normal) = (at.world_or_colour(), at.normal());
                light_point(
                    world,
                    normal,
                    ctx.eye,
                    mat(),
                    &ctx.scene.lights,
                    &ctx.settings,
                    rec,
                )
            }
        };
        return (c, 1.0);
    };
    let (dx, dy) = tri.offset(px, py);
    let pl = &chunk.planes[ti];
    let at = eval_attributes(pl, dx, dy);
    let (world, normal) = (at.world_or_colour(), at.normal());
    let lit: Vec3 = match ctx.settings.shading {
        Shading::Unlit | Shading::Flat => flat(),
        Shading::Gouraud | Shading::VertexColour => world,
        Shading::Phong => light_point(
            world,
            normal,
            ctx.eye,
            mat(),
            &ctx.scene.lights,
            &ctx.settings,
            rec,
        ),
    };
    let c = texturing::sample(
        tex,
        ctx.settings.texturing,
        at.uv,
        at.inv_w,
        texturing::gradients(pl),
        world,
        normal,
        ctx.eye,
        texel,
    );
    let rgb = Vec3::from_array(texturing::apply(
        lit.to_array(),
        c,
        ctx.settings.texturing.function,
    ));
    #[allow(clippy::cast_possible_truncation)]
    (rgb, (c[3] / 255.0) as f32)
}

/// The shading pass of strip `s`, after [`depth_pass`](super::raster::depth_pass): every pixel
/// once, from its front triangle in `ids_buf` (or the background), into the strip's colour and
/// face buffers.
// Inlined by measurement: as a call it costs instructions per frame (docs/design.md).
#[allow(clippy::inline_always)]
#[inline(always)]
pub(crate) fn shade_pass(
    ctx: &FrameCtx<'_>,
    chunks: &[ChunkOut],
    s: &mut Strip<'_>,
    ids_buf: &[u32],
) {
    let width = ctx.width as usize;
    // Each pixel once, run by run (a run: consecutive pixels of one row with the
    // same front triangle). Phong lights batches of pixels of one material.
    let mut covered = 0u64;
    let phong = ctx.settings.shading == Shading::Phong;
    let mut batch = Batch::new();
    let background = [ctx.background; PAD];
    let flush = |batch: &mut Batch, colour: &mut [u8]| {
        let mut rgba = [[0u8; 4]; LANES];
        if batch.n > 0 {
            let mat = &ctx.materials[(batch.material as usize).min(ctx.materials.len() - 1)];
            light_batch(batch, ctx.eye, mat, &ctx.scene.lights, &ctx.settings);
            if let Some(tex) = ctx.textures.get(batch.material as usize).copied().flatten() {
                texture_batch(ctx, batch, tex);
            }
            // Packed as RGBA8 in a loop that vectorises (each channel as `channel` gives it).
            for (k, px) in rgba[..BATCH].iter_mut().enumerate() {
                *px = (channel32(batch.out[0][k])
                    | (channel32(batch.out[1][k]) << 8)
                    | (channel32(batch.out[2][k]) << 16)
                    | 0xff00_0000)
                    .to_le_bytes();
            }
        }
        // The runs in the order they were found, each in whole blocks of PAD pixels: a block
        // that spills past its run is overwritten by the runs that follow.
        for &(target, lane, len) in &batch.runs[..batch.n_runs] {
            let (t, len) = (target as usize, len as usize);
            if lane == BACKGROUND_RUN {
                put_run(colour, t, len, |_| &background);
            } else {
                let l = lane as usize;
                put_run(colour, t, len, |o| {
                    let lanes = &rgba[l + o..l + o + PAD];
                    lanes.try_into().unwrap_or(&background)
                });
            }
        }
        batch.n = 0;
        batch.n_runs = 0;
    };
    for py in s.rows.clone() {
        let base = (py - s.rows.start) as usize * width;
        let mut px = 0;
        while px < width {
            let id = ids_buf[base + px];
            let run = ids_buf[base + px + 1..base + width]
                .iter()
                .position(|&j| j != id)
                .map_or(width - px, |k| k + 1);
            let a = base + px;
            if phong && batch.runs_full() {
                flush(&mut batch, s.colour);
            }
            if id == NO_FACE {
                if phong {
                    #[allow(clippy::cast_possible_truncation)]
                    batch.push_background(a as u32, run);
                } else {
                    for c in s.colour[4 * a..4 * (a + run)].chunks_exact_mut(4) {
                        c.copy_from_slice(&ctx.background);
                    }
                }
                fill_run(s.face, a, run, NO_FACE);
                px += run;
                continue;
            }
            covered += run as u64;
            let chunk = &chunks[(id >> CHUNK_SHIFT) as usize];
            let ti = (id & TRI_MASK) as usize;
            let tri = &chunk.tris[ti];
            fill_run(s.face, a, run, tri.face);
            #[allow(clippy::cast_possible_truncation, clippy::cast_possible_wrap)]
            let (px32, py32) = (px as u32, py);
            if phong {
                if batch.material != tri.material {
                    flush(&mut batch, s.colour);
                    batch.material = tri.material;
                }
                let (_, dy) = tri.offset(px32, py32);
                let row = RowPlanes::new(&chunk.planes[ti], dy);
                let grad = ctx
                    .textures
                    .get(tri.material as usize)
                    .copied()
                    .flatten()
                    .map(|_| texturing::gradients(&chunk.planes[ti]));
                #[allow(clippy::cast_possible_wrap)]
                let dx0 = px32 as i32 - i32::from(tri.x0);
                let mut done = 0;
                while done < run {
                    let take = (run - done).min(batch.room());
                    if let Some(g) = grad {
                        batch.push_gradients(g, take);
                    }
                    #[allow(clippy::cast_possible_truncation, clippy::cast_possible_wrap)]
                    batch.push_run((a + done) as u32, &row, dx0 + done as i32, take);
                    done += take;
                    if batch.room() == 0 || batch.runs_full() {
                        flush(&mut batch, s.colour);
                    }
                }
            } else {
                for k in 0..run {
                    #[allow(clippy::cast_possible_truncation)]
                    let c = shade_fragment(ctx, chunk, ti, px32 + k as u32, py32, &mut NoRecord);
                    s.colour[4 * (a + k)..4 * (a + k) + 4].copy_from_slice(&c);
                }
            }
            px += run;
        }
    }
    flush(&mut batch, s.colour);
    s.stats.covered_pixels = covered;
}

/// Textures the lit lanes of a batch of one textured material (after
/// [`light_batch`], which left the world positions divided in `lanes.world_or_colour`): the
/// same operations as [`shade_fragment_traced`] lane by lane.
#[inline(never)]
fn texture_batch(ctx: &FrameCtx<'_>, b: &mut Batch, tex: &crate::texture::MaterialTexture) {
    let tx = ctx.settings.texturing;
    if let crate::texture::MaterialTexture::Image(t) = tex {
        texturing::image_batch(t, tx, b);
        return;
    }
    for i in 0..b.n {
        let q = b.lanes.inv_w[i];
        let rq = 1.0 / q;
        let l = &b.lanes;
        let world = Vec3::new(
            l.world_or_colour[0][i],
            l.world_or_colour[1][i],
            l.world_or_colour[2][i],
        );
        let normal = Vec3::new(
            l.normal[0][i] * rq,
            l.normal[1][i] * rq,
            l.normal[2][i] * rq,
        );
        let g = std::array::from_fn(|k| b.grad[k][i]);
        let c = texturing::sample(
            tex,
            tx,
            [l.uv[0][i], l.uv[1][i]],
            q,
            g,
            world,
            normal,
            ctx.eye,
            None,
        );
        let lit = [b.out[0][i], b.out[1][i], b.out[2][i]];
        let o = texturing::apply(lit, c, tx.function);
        for (out, v) in b.out.iter_mut().zip(o) {
            out[i] = v;
        }
    }
}
