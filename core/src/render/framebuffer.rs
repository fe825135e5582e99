//! The framebuffer: colour (RGBA8), depth, stencil and the face seen at each pixel; double
//! buffering;
//! the conversion of colours to RGBA8; the strips the workers draw.

// The channel conversion is forced inline so the packing loop of the shading pass vectorises.
#![allow(clippy::inline_always)]

use super::light::PAD;
use super::pipeline::{FrameStats, MAX_SIZE, RenderError};
use glam::Vec3;

/// No triangle covers this pixel.
pub const NO_FACE: u32 = u32::MAX;

/// Colour (RGBA8, row 0 at the top) and depth of one image, plus the face seen at each pixel.
#[derive(Debug, Clone, PartialEq)]
pub struct Framebuffer {
    width: u32,
    height: u32,
    /// RGBA8 colours, `4·width·height` bytes, row by row from the top.
    pub colour: Vec<u8>,
    /// Depth in [0, 1] per pixel (1.0 where nothing was drawn).
    pub depth: Vec<f32>,
    /// The scene face (see [`Frame::face_origin`]) seen at each pixel, or [`NO_FACE`].
    pub face: Vec<u32>,
    /// The stencil (8 bits per pixel, 0 after [`Framebuffer::new`] and
    /// [`Framebuffer::clear`]). [`Renderer::render`](super::Renderer::render) neither tests
    /// nor writes it; [`Renderer::draw`](super::Renderer::draw) does as its state says.
    pub stencil: Vec<u8>,
}

impl Framebuffer {
    /// A framebuffer of `width × height`; both must be 1..=[`MAX_SIZE`]. Its memory is
    /// allocated fallibly: when it cannot be had, [`RenderError::OutOfMemory`].
    pub fn new(width: u32, height: u32) -> Result<Self, RenderError> {
        if width == 0 || height == 0 {
            return Err(RenderError::EmptyViewport { width, height });
        }
        if width > MAX_SIZE || height > MAX_SIZE {
            return Err(RenderError::ViewportTooLarge { width, height });
        }
        let n = width as usize * height as usize;
        // Allocated fallibly: a large image where memory is short is an error, not an abort.
        let bytes = (n as u64) * (4 + 4 + 4 + 1);
        let oom = |_| RenderError::OutOfMemory { bytes };
        let mut colour = Vec::new();
        colour.try_reserve_exact(4 * n).map_err(oom)?;
        colour.resize(4 * n, 0);
        let mut depth = Vec::new();
        depth.try_reserve_exact(n).map_err(oom)?;
        depth.resize(n, 1.0);
        let mut face = Vec::new();
        face.try_reserve_exact(n).map_err(oom)?;
        face.resize(n, NO_FACE);
        let mut stencil = Vec::new();
        stencil.try_reserve_exact(n).map_err(oom)?;
        stencil.resize(n, 0);
        Ok(Self {
            width,
            height,
            colour,
            depth,
            face,
            stencil,
        })
    }

    /// `glClear` of every buffer: colour to `background` (opaque), depth to 1, stencil to 0,
    /// no face.
    pub fn clear(&mut self, background: Vec3) {
        let c = to_rgba8(background);
        for px in self.colour.chunks_exact_mut(4) {
            px.copy_from_slice(&c);
        }
        self.depth.fill(1.0);
        self.stencil.fill(0);
        self.face.fill(NO_FACE);
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The colour at pixel `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = 4 * (y as usize * self.width as usize + x as usize);
        Some([
            self.colour[i],
            self.colour[i + 1],
            self.colour[i + 2],
            self.colour[i + 3],
        ])
    }
}

/// Double buffering: the pipeline draws into the back buffer while the front one is shown;
/// [`SwapChain::swap`] exchanges them.
#[derive(Debug, Clone, PartialEq)]
pub struct SwapChain {
    front: Framebuffer,
    back: Framebuffer,
}

impl SwapChain {
    /// Two framebuffers of `width × height`.
    pub fn new(width: u32, height: u32) -> Result<Self, RenderError> {
        Ok(Self {
            front: Framebuffer::new(width, height)?,
            back: Framebuffer::new(width, height)?,
        })
    }

    /// The buffer being shown.
    pub fn front(&self) -> &Framebuffer {
        &self.front
    }

    /// The buffer being drawn.
    pub fn back_mut(&mut self) -> &mut Framebuffer {
        &mut self.back
    }

    /// Shows the back buffer.
    pub fn swap(&mut self) {
        std::mem::swap(&mut self.front, &mut self.back);
    }
}

/// Converts a colour in [0, 1] to RGBA8 (clamped, rounded, opaque).
pub fn to_rgba8(c: Vec3) -> [u8; 4] {
    [channel(c.x), channel(c.y), channel(c.z), 255]
}

/// One channel in [0, 1] to 0–255; NaN gives 0 (the cast saturates and maps NaN to 0).
#[inline(always)]
fn channel(x: f32) -> u8 {
    // Through i32: the saturating float-to-i32 cast vectorises, the one to u8 does not. The
    // value is in [0.5, 255.5] (or NaN, which both casts map to 0), so the result is the same.
    (x.clamp(0.0, 1.0) * 255.0 + 0.5) as i32 as u8
}

/// [`channel`] widened to `u32`, for packing pixels four bytes at a time.
#[inline(always)]
// Not `clamp`: it keeps NaN, which the bit trick below must not see.
#[allow(clippy::manual_clamp)]
pub(crate) fn channel32(x: f32) -> u32 {
    const MAGIC: f32 = 8_388_608.0;
    // `max` and `min` take the number when one side is NaN, so NaN becomes 0 as in `channel`.
    let y = x.max(0.0).min(1.0) * 255.0 + 0.5;
    // trunc(y) for y in [0.5, 255.5] without the saturating cast, which does not vectorise:
    // y + 2^23 lies in [2^23, 2^24), where the spacing is 1, so the sum is y rounded to the
    // nearest integer, whose value sits in the low mantissa bits; one less where that
    // rounded up. Every step is exact.
    let t = y + MAGIC;
    let rounded = t.to_bits().wrapping_sub(MAGIC.to_bits());
    rounded.wrapping_sub(u32::from(t - MAGIC > y))
}

/// One strip of the framebuffer, owned by one worker while it is drawn.
pub(crate) struct Strip<'a> {
    pub(crate) rows: std::ops::Range<u32>,
    pub(crate) colour: &'a mut [u8],
    pub(crate) depth: &'a mut [f32],
    pub(crate) face: &'a mut [u32],
    pub(crate) stencil: &'a mut [u8],
    pub(crate) stats: FrameStats,
}

impl<'a> Strip<'a> {
    /// `target` cut into strips of `rows` rows (the last one may be shorter).
    pub(crate) fn split(target: &'a mut Framebuffer, rows: u32) -> Vec<Self> {
        let height = target.height;
        let row = target.width as usize;
        let n = rows as usize;
        target
            .colour
            .chunks_mut(4 * row * n)
            .zip(target.depth.chunks_mut(row * n))
            .zip(target.face.chunks_mut(row * n))
            .zip(target.stencil.chunks_mut(row * n))
            .enumerate()
            .map(|(i, (((colour, depth), face), stencil))| {
                let y0 = i as u32 * rows;
                Strip {
                    rows: y0..(y0 + rows).min(height),
                    colour,
                    depth,
                    face,
                    stencil,
                    stats: FrameStats::default(),
                }
            })
            .collect()
    }
}

/// Writes `len` pixels from pixel `t` of `colour` (RGBA8) in whole blocks of `PAD` pixels,
/// block `o` (its first pixel's offset in the run) from `block(o)`; exactly `len` pixels where
/// a last block would pass the end of the buffer.
#[inline]
pub(crate) fn put_run<'b>(
    colour: &mut [u8],
    t: usize,
    len: usize,
    block: impl Fn(usize) -> &'b [[u8; 4]; PAD],
) {
    if 4 * (t + len.div_ceil(PAD) * PAD) <= colour.len() {
        for o in (0..len).step_by(PAD) {
            let d = 4 * (t + o);
            colour[d..d + 4 * PAD].copy_from_slice(block(o).as_flattened());
        }
    } else {
        for k in 0..len {
            let src = block(k - k % PAD)[k % PAD];
            colour[4 * (t + k)..4 * (t + k) + 4].copy_from_slice(&src);
        }
    }
}

/// `buf[a..a + len].fill(v)` in whole blocks of `PAD` (spilling past the run, as [`put_run`]).
#[inline]
pub(crate) fn fill_run(buf: &mut [u32], a: usize, len: usize, v: u32) {
    if a + len.div_ceil(PAD) * PAD <= buf.len() {
        for o in (0..len).step_by(PAD) {
            buf[a + o..a + o + PAD].fill(v);
        }
    } else {
        buf[a..a + len].fill(v);
    }
}

#[cfg(test)]
mod tests {
    use super::{channel, channel32};

    #[test]
    fn packed_channel_equals_the_saturating_cast() {
        // Every f32 between −0.5 and 1.5 at a stride, the exact ties k/255 ± 0.5/255 around
        // every level, and the special values.
        let mut xs: Vec<f32> = vec![f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 0.0, 1.0];
        let (lo, hi) = ((-0.5f32).to_bits(), 1.5f32.to_bits());
        xs.extend((0..hi).step_by(97).map(f32::from_bits));
        xs.extend((0x8000_0000..lo).step_by(997).map(f32::from_bits));
        for k in 0..=255 {
            let t = (k as f32 + 0.5) / 255.0;
            for b in t.to_bits() - 4..=t.to_bits() + 4 {
                xs.push(f32::from_bits(b));
            }
        }
        for x in xs {
            assert_eq!(channel32(x), u32::from(channel(x)), "x = {x:e}");
        }
    }
}
