//! Textures (SYLLABUS 6): images as texels, sampling as OpenGL does it (nearest and bilinear,
//! repeat and clamp to edge per axis), mip-maps by 2×2 averaging with the level from a pixel's
//! footprint, cube maps, object-linear texture coordinates, and perspective-correct against
//! affine interpolation (SYLLABUS 7.5).
//!
//! Conventions, as OpenGL's:
//! - texel `(i, j)` is column `i` from the left and row `j` from the **bottom** of the image as
//!   it is displayed (images are flipped on load, as OpenGL programs do, so that `t = 0` is the
//!   bottom row, as OBJ's `vt` expects);
//! - texel centres lie at `((i + ½)/W, (j + ½)/H)`;
//! - `u = s·W`; nearest takes `i = ⌊u⌋`, bilinear `i₀ = ⌊u − ½⌋`, `i₁ = i₀ + 1` and
//!   `α = (u − ½) − ⌊u − ½⌋` (the same for `t`, `v`, `j` and `β`);
//! - repeat uses `s − ⌊s⌋` and then `i mod W`; clamp to edge clamps the texel index into
//!   `[0, W − 1]`;
//! - texel values are kept in 0–255 (as the image stores them), unrounded after filtering.

pub mod cube;
pub mod traces;

use crate::i18n::{Entry, Message, e};
use serde::{Deserialize, Serialize};

/// The largest texture side accepted.
pub const MAX_SIDE: u32 = 8192;

/// Why an image cannot be used as a texture.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TextureError {
    /// The bytes are no PNG or JPEG image the decoder reads.
    #[error("the image cannot be read: {0}")]
    Unreadable(String),
    /// Width or height 0.
    #[error("the image has no texels (width or height is 0)")]
    ZeroSize,
    /// Larger than [`MAX_SIDE`].
    #[error("the image is {width}×{height}; at most {max} texels per side are accepted", max = MAX_SIDE)]
    TooLarge {
        /// Width.
        width: u32,
        /// Height.
        height: u32,
    },
    /// A checkerboard of 0 squares or more than [`MAX_SIDE`].
    #[error("a checkerboard needs 1 to {max} squares per side, not {0}", max = MAX_SIDE)]
    CheckerSize(u64),
    /// A texture coordinate or parameter that is not a finite number.
    #[error("{0} is not a finite number")]
    NotFinite(&'static str),
    /// The cube-map direction is the zero vector.
    #[error("the direction is the zero vector: it points at no face of the cube")]
    ZeroDirection,
    /// A depth that is not positive.
    #[error("the view depth {0} must be positive")]
    Depth(&'static str),
    /// The screen parameter outside [0, 1].
    #[error("β must lie in [0, 1]")]
    Beta,
    /// The printed formula cannot be solved for α.
    #[error("the printed formula has no α for this input (it would divide by zero)")]
    PrintedUnsolvable,
    /// A texture size or footprint that is not positive.
    #[error("{0} must be positive")]
    NotPositive(&'static str),
}

impl crate::Explain for TextureError {
    fn message(&self) -> Message {
        let m = Message::new;
        match self {
            TextureError::Unreadable(why) => m("tex.err.unreadable").arg("why", why.as_str()),
            TextureError::ZeroSize => m("tex.err.zero_size"),
            TextureError::TooLarge { width, height } => m("tex.err.too_large")
                .arg("width", i64::from(*width))
                .arg("height", i64::from(*height))
                .arg("max", i64::from(MAX_SIDE)),
            TextureError::CheckerSize(n) => m("tex.err.checker")
                .arg("n", n.to_string())
                .arg("max", i64::from(MAX_SIDE)),
            TextureError::NotFinite(name) => m("tex.err.not_finite").arg("name", *name),
            TextureError::ZeroDirection => m("tex.err.zero_direction"),
            TextureError::Depth(name) => m("tex.err.depth").arg("name", *name),
            TextureError::Beta => m("tex.err.beta"),
            TextureError::PrintedUnsolvable => m("tex.err.printed"),
            TextureError::NotPositive(name) => m("tex.err.not_positive").arg("name", *name),
        }
    }
}

/// An RGBA texel, each channel in 0–255.
pub type Texel = [f32; 4];

/// One image: `width × height` texels, rows from the bottom (`texels[j·width + i]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Image {
    /// Width W.
    pub width: u32,
    /// Height H.
    pub height: u32,
    /// The texels, row `j = 0` (the bottom row) first.
    pub texels: Vec<Texel>,
}

impl Image {
    /// An image from texels given bottom row first; `None` for a size of 0 or a wrong count.
    pub fn new(width: u32, height: u32, texels: Vec<Texel>) -> Result<Self, TextureError> {
        if width == 0 || height == 0 {
            return Err(TextureError::ZeroSize);
        }
        if width > MAX_SIDE || height > MAX_SIDE {
            return Err(TextureError::TooLarge { width, height });
        }
        if texels.len() != width as usize * height as usize {
            return Err(TextureError::Unreadable(format!(
                "{} texels for {width}×{height}",
                texels.len()
            )));
        }
        Ok(Self {
            width,
            height,
            texels,
        })
    }

    /// Decodes PNG or JPEG bytes, flipped so that row 0 is the bottom row as displayed.
    pub fn decode(bytes: &[u8]) -> Result<Self, TextureError> {
        let reader = image::ImageReader::new(std::io::Cursor::new(bytes))
            .with_guessed_format()
            .map_err(|e| TextureError::Unreadable(e.to_string()))?;
        let (w, h) = reader
            .into_dimensions()
            .map_err(|e| TextureError::Unreadable(e.to_string()))?;
        if w == 0 || h == 0 {
            return Err(TextureError::ZeroSize);
        }
        if w > MAX_SIDE || h > MAX_SIDE {
            return Err(TextureError::TooLarge {
                width: w,
                height: h,
            });
        }
        let img = image::load_from_memory(bytes)
            .map_err(|e| TextureError::Unreadable(e.to_string()))?
            .to_rgba8();
        let (w, h) = img.dimensions();
        let mut texels = Vec::with_capacity(w as usize * h as usize);
        for row in (0..h).rev() {
            for col in 0..w {
                let p = img.get_pixel(col, row).0;
                texels.push(p.map(f32::from));
            }
        }
        Self::new(w, h, texels)
    }

    /// The `n × n` checkerboard: texel `(i, j)` is white when `i + j` is even, else black.
    pub fn checker(n: u64) -> Result<Self, TextureError> {
        if n == 0 || n > u64::from(MAX_SIDE) {
            return Err(TextureError::CheckerSize(n));
        }
        let n = n as u32;
        Self::checker_scaled(n, 1)
    }

    /// A checkerboard of `n × n` squares of `cell × cell` texels each.
    pub fn checker_scaled(n: u32, cell: u32) -> Result<Self, TextureError> {
        let side = n.saturating_mul(cell.max(1));
        let cell = cell.max(1);
        let texels = (0..side)
            .flat_map(|j| {
                (0..side).map(move |i| {
                    if (i / cell + j / cell).is_multiple_of(2) {
                        [255.0; 4]
                    } else {
                        [0.0, 0.0, 0.0, 255.0]
                    }
                })
            })
            .collect();
        Self::new(side, side, texels)
    }

    /// Texel `(i, j)` (indices already wrapped into range).
    #[inline]
    pub fn texel(&self, i: u32, j: u32) -> Texel {
        self.texels
            .get(j as usize * self.width as usize + i as usize)
            .copied()
            .unwrap_or([0.0; 4])
    }

    /// The next mip level: `⌊W/2⌋ × ⌊H/2⌋` (at least 1), each texel the mean of a 2×2 block
    /// (of the 2 or 1 texels left where the level below is 1 texel wide or high; an odd last
    /// column or row of the level below is not used).
    #[must_use]
    pub fn half(&self) -> Self {
        let w = (self.width / 2).max(1);
        let h = (self.height / 2).max(1);
        let mut texels = Vec::with_capacity(w as usize * h as usize);
        let xs = |i: u32| {
            if self.width == 1 {
                vec![0]
            } else {
                vec![2 * i, 2 * i + 1]
            }
        };
        let ys = |j: u32| {
            if self.height == 1 {
                vec![0]
            } else {
                vec![2 * j, 2 * j + 1]
            }
        };
        for j in 0..h {
            for i in 0..w {
                let mut sum = [0f64; 4];
                let mut count = 0.0;
                for &y in &ys(j) {
                    for &x in &xs(i) {
                        let t = self.texel(x, y);
                        for c in 0..4 {
                            sum[c] += f64::from(t[c]);
                        }
                        count += 1.0;
                    }
                }
                texels.push(sum.map(|s| (s / count) as f32));
            }
        }
        Self {
            width: w,
            height: h,
            texels,
        }
    }
}

/// `log₂ x` to within 2·10⁻⁵ for positive normal `x` (the level of detail needs no more, and
/// the library's logarithm was a tenth of a textured frame): `x = m·2^e` with `m ∈ [1, 2)`
/// from the bits, then `log₂ m = (2/ln 2)·artanh((m − 1)/(m + 1))` by its series to `t⁷`.
/// Zero, subnormals, infinities and NaN take the library's path.
#[inline]
pub fn log2_fast(x: f64) -> f64 {
    if !(x.is_normal() && x > 0.0) {
        return x.log2();
    }
    log2_series(x)
}

/// [`log2_fast`] without its test, for positive normal `x` (other values give a number that
/// means nothing): branch-free, so that a loop over lanes vectorises. The exponent goes to
/// `f64` through the bits of `2⁵² + e` (exact; AVX2 has no 64-bit integer conversion).
#[allow(clippy::inline_always)]
#[inline(always)]
pub(crate) fn log2_series(x: f64) -> f64 {
    const TWO_52: f64 = 4_503_599_627_370_496.0;
    let bits = x.to_bits();
    let e = f64::from_bits(0x4330_0000_0000_0000 | ((bits >> 52) & 0x7ff)) - TWO_52 - 1023.0;
    let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    let t = (m - 1.0) / (m + 1.0);
    let t2 = t * t;
    let series = t * (1.0 + t2 * (1.0 / 3.0 + t2 * (1.0 / 5.0 + t2 * (1.0 / 7.0))));
    e + series * (2.0 / std::f64::consts::LN_2)
}

/// How a coordinate outside [0, 1] is taken back.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Wrap {
    /// `s − ⌊s⌋`: the texture repeats (`GL_REPEAT`).
    #[default]
    Repeat,
    /// The texel index is clamped to the edge (`GL_CLAMP_TO_EDGE`).
    Clamp,
}

/// Magnification and minification within one level.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Filter {
    /// The texel the sample point falls in.
    Nearest,
    /// The four nearest texel centres, weighted by `α`, `β`.
    #[default]
    Bilinear,
}

/// Which mip levels a sample uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MipMode {
    /// Level 0 only (moiré when the texture is minified).
    #[default]
    Off,
    /// The level nearest to λ.
    Nearest,
    /// Both levels around λ, blended (with bilinear: trilinear).
    Linear,
}

/// How a texel is combined with the lit colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TexFunction {
    /// `I = I_B * I_T`, per channel.
    #[default]
    Modulate,
    /// `I = I_T`.
    Replace,
}

/// The sampler state: filter, wrap per axis, mip-mapping.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Sampler {
    /// Filter within a level.
    pub filter: Filter,
    /// Wrap of `s`.
    pub wrap_s: Wrap,
    /// Wrap of `t`.
    pub wrap_t: Wrap,
    /// Mip-mapping.
    pub mip: MipMode,
}

/// The texel index of `u` on an axis of `size` texels under `wrap` (`i` may be any integer).
#[inline]
pub fn wrap_index(i: i64, size: u32, wrap: Wrap) -> u32 {
    let n = i64::from(size.max(1));
    match wrap {
        // After `s − ⌊s⌋` the index lies in [−1, n]: one addition or subtraction, no division.
        Wrap::Repeat if (0..n).contains(&i) => i as u32,
        Wrap::Repeat if i < 0 && i >= -n => (i + n) as u32,
        Wrap::Repeat if i >= n && i < 2 * n => (i - n) as u32,
        Wrap::Repeat => i.rem_euclid(n) as u32,
        Wrap::Clamp => i.clamp(0, n - 1) as u32,
    }
}

/// The coordinate after the repeat rule `s − ⌊s⌋` (unchanged for clamp).
#[inline]
pub fn wrap_coord(s: f64, wrap: Wrap) -> f64 {
    match wrap {
        Wrap::Repeat => fract(s),
        Wrap::Clamp => s,
    }
}

/// `x − ⌊x⌋` (for |x| < 2⁵³, where every f64 beyond is whole anyway; NaN and infinities
/// give 0). The result lies in [0, 1]: it is 1 for a tiny negative `x`.
#[inline]
fn fract(x: f64) -> f64 {
    if x.abs() < 9.0e15 { x - x.floor() } else { 0.0 }
}

/// Where one sample within a level lands: up to four texels and their weights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Footprint {
    /// `u = s'·W`, `v = t'·H` (after the repeat rule).
    pub uv: [f64; 2],
    /// The texel columns `i₀, i₁` (equal for nearest).
    pub i: [u32; 2],
    /// The texel rows `j₀, j₁`.
    pub j: [u32; 2],
    /// `α`, `β` (0 for nearest).
    pub alpha: f64,
    /// `β`.
    pub beta: f64,
    /// Nearest (one texel) or bilinear (four).
    pub filter: Filter,
}

impl Footprint {
    /// The texels used, with their weights, in the order of the bilinear formula:
    /// `B_ij, B_i+1,j, B_i,j+1, B_i+1,j+1`.
    pub fn taps(&self) -> Vec<([u32; 2], f64)> {
        match self.filter {
            Filter::Nearest => vec![([self.i[0], self.j[0]], 1.0)],
            Filter::Bilinear => {
                let (a, b) = (self.alpha, self.beta);
                vec![
                    ([self.i[0], self.j[0]], (1.0 - a) * (1.0 - b)),
                    ([self.i[1], self.j[0]], a * (1.0 - b)),
                    ([self.i[0], self.j[1]], (1.0 - a) * b),
                    ([self.i[1], self.j[1]], a * b),
                ]
            }
        }
    }
}

/// One axis of a sample: the texel indices `(i₀, i₁)` and the weight `α` of `i₁` (nearest:
/// `i₀ = i₁`, `α = 0`), and `u = s′·W`.
// Inlined by measurement (the renderer's texel lookup).
#[allow(clippy::inline_always)]
#[inline(always)]
fn axis(s: f64, size: u32, wrap: Wrap, filter: Filter) -> (u32, u32, f64, f64) {
    let u = wrap_coord(s, wrap) * f64::from(size);
    let (i0, i1, alpha) = axis_wrapped(u, size, wrap, filter);
    (i0, i1, alpha, u)
}

/// [`axis`] after the repeat rule, from `u = s′·W`: the integer part of [`wrap_index`] for the
/// values that can reach it. After the repeat rule `u` lies in [0, W], so `⌊u − ½⌋` lies in
/// [−1, W − 1] and `⌊u⌋` in [0, W]: one texel beyond either edge, taken back by one addition.
/// For clamp-to-edge, `⌊u⌋` is clamped in `f64` first (to the same texel); NaN gives texel 0.
/// In `i32`, without saturating arithmetic: the same texels as [`wrap_index`], in fewer
/// instructions (the renderer's texel lookup).
#[allow(clippy::inline_always, clippy::cast_possible_truncation)]
#[inline(always)]
fn axis_wrapped(u: f64, size: u32, wrap: Wrap, filter: Filter) -> (u32, u32, f64) {
    let n = size.max(1) as i32;
    let last = f64::from(n - 1);
    let take = |i: i32| -> u32 {
        match wrap {
            Wrap::Repeat => {
                let i = if i < 0 { i + n } else { i };
                (if i >= n { i - n } else { i }) as u32
            }
            Wrap::Clamp => i.clamp(0, n - 1) as u32,
        }
    };
    match filter {
        Filter::Nearest => {
            let fl = u.floor();
            let i = match wrap {
                Wrap::Repeat => fl as i32,
                Wrap::Clamp => fl.clamp(0.0, last) as i32,
            };
            let i = take(i);
            (i, i, 0.0)
        }
        Filter::Bilinear => {
            let f = u - 0.5;
            let fl = f.floor();
            let i0 = match wrap {
                Wrap::Repeat => fl as i32,
                Wrap::Clamp => fl.clamp(-1.0, last + 1.0) as i32,
            };
            (take(i0), take(i0 + 1), f - fl)
        }
    }
}

/// Where `(s, t)` lands in `img`.
#[inline]
pub fn footprint(
    img: &Image,
    s: f64,
    t: f64,
    filter: Filter,
    wrap_s: Wrap,
    wrap_t: Wrap,
) -> Footprint {
    let (i0, i1, alpha, u) = axis(s, img.width, wrap_s, filter);
    let (j0, j1, beta, v) = axis(t, img.height, wrap_t, filter);
    Footprint {
        uv: [u, v],
        i: [i0, i1],
        j: [j0, j1],
        alpha,
        beta,
        filter,
    }
}

/// The filtered colour at `(s′, t′)` (after the repeat rule) in one level, for the renderer:
/// the texel indices of [`footprint`], the four texels blended as four-lane `f32` vectors (the
/// trace's [`filtered`] computes the same sum in `f64`; they differ below 10⁻⁴ of a level).
#[allow(clippy::inline_always)]
#[inline(always)]
fn level_sample(img: &Image, s: f64, t: f64, sampler: &Sampler) -> glam::Vec4 {
    let u = s * f64::from(img.width);
    let v = t * f64::from(img.height);
    let (i0, i1, a) = axis_wrapped(u, img.width, sampler.wrap_s, sampler.filter);
    let (j0, j1, b) = axis_wrapped(v, img.height, sampler.wrap_t, sampler.filter);
    let w = img.width as usize;
    let get = |i: u32, j: u32| {
        glam::Vec4::from_array(
            img.texels
                .get(j as usize * w + i as usize)
                .copied()
                .unwrap_or([0.0; 4]),
        )
    };
    match sampler.filter {
        Filter::Nearest => get(i0, j0),
        Filter::Bilinear => {
            let (a, b) = (a as f32, b as f32);
            let (b00, b10, b01, b11) = (get(i0, j0), get(i1, j0), get(i0, j1), get(i1, j1));
            b00 * ((1.0 - a) * (1.0 - b))
                + b10 * (a * (1.0 - b))
                + b01 * ((1.0 - a) * b)
                + b11 * (a * b)
        }
    }
}

/// The filtered colour of a footprint (0–255 per channel, unrounded).
#[inline]
pub fn filtered(img: &Image, f: &Footprint) -> [f64; 4] {
    let get = |i: u32, j: u32| img.texel(i, j).map(f64::from);
    match f.filter {
        Filter::Nearest => get(f.i[0], f.j[0]),
        Filter::Bilinear => {
            let (a, b) = (f.alpha, f.beta);
            let (b00, b10, b01, b11) = (
                get(f.i[0], f.j[0]),
                get(f.i[1], f.j[0]),
                get(f.i[0], f.j[1]),
                get(f.i[1], f.j[1]),
            );
            std::array::from_fn(|c| {
                (1.0 - a) * (1.0 - b) * b00[c]
                    + a * (1.0 - b) * b10[c]
                    + (1.0 - a) * b * b01[c]
                    + a * b * b11[c]
            })
        }
    }
}

/// The levels a sample at `λ` uses: `(lower, upper, weight towards upper)`.
///
/// Magnification (`λ ≤ 0`) uses level 0; beyond the last level, the last. `Nearest` picks the
/// level nearest to λ (`⌈λ + ½⌉ − 1`, ties to the finer level, as OpenGL).
pub fn levels_for(lambda: f64, count: usize, mip: MipMode) -> (usize, usize, f64) {
    let last = count.saturating_sub(1);
    if mip == MipMode::Off || lambda.is_nan() || lambda <= 0.0 {
        return (0, 0, 0.0);
    }
    match mip {
        MipMode::Off => (0, 0, 0.0),
        MipMode::Nearest => {
            let l = if lambda <= 0.5 {
                0
            } else {
                ((lambda + 0.5).ceil() - 1.0) as usize
            };
            (l.min(last), l.min(last), 0.0)
        }
        MipMode::Linear => {
            let lo = lambda.floor();
            if lo as usize >= last {
                return (last, last, 0.0);
            }
            let lo = lo as usize;
            (lo, lo + 1, lambda - lambda.floor())
        }
    }
}

/// A texture: its image and (when built) the mip chain down to 1×1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Texture {
    /// Level 0 first, each half the one before.
    pub levels: Vec<Image>,
}

impl Texture {
    /// The texture of `image` with its whole mip chain.
    pub fn new(image: Image) -> Self {
        let mut levels = vec![image];
        while let Some(last) = levels.last() {
            if last.width == 1 && last.height == 1 {
                break;
            }
            let next = last.half();
            levels.push(next);
        }
        Self { levels }
    }

    /// Level 0.
    pub fn base(&self) -> &Image {
        &self.levels[0]
    }

    /// `λ = log₂ ρ` for a pixel whose derivatives are `(∂s/∂x, ∂t/∂x)` and `(∂s/∂y, ∂t/∂y)`:
    /// `ρ = max(|(∂u/∂x, ∂v/∂x)|, |(∂u/∂y, ∂v/∂y)|)` with `u = s·W`, `v = t·H`.
    pub fn lambda(&self, ds_dx: f64, dt_dx: f64, ds_dy: f64, dt_dy: f64) -> f64 {
        let (w, h) = (f64::from(self.base().width), f64::from(self.base().height));
        let (a, b, c, d) = (ds_dx * w, dt_dx * h, ds_dy * w, dt_dy * h);
        // log₂ ρ = ½ log₂ ρ², without the square roots.
        let rho2 = (a * a + b * b).max(c * c + d * d);
        0.5 * log2_fast(rho2)
    }

    /// The sampled colour (0–255 per channel) at `(s, t)` and level-of-detail `λ`.
    #[inline]
    pub fn sample(&self, s: f64, t: f64, lambda: f64, sampler: &Sampler) -> [f64; 4] {
        (Self::sampler_fn(sampler))(self, s, t, lambda, sampler.mip)
    }

    /// [`Texture::sample`] compiled for one filter and wrap: chosen once per batch of
    /// fragments, so that the per-texel work has no branches on the sampler (the same
    /// operations, so the same bits).
    pub fn sampler_fn(sampler: &Sampler) -> SampleFn {
        use Filter::{Bilinear, Nearest};
        use Wrap::{Clamp, Repeat};
        match (sampler.filter, sampler.wrap_s, sampler.wrap_t) {
            (Bilinear, Repeat, Repeat) => Self::sample_as::<true, true, true>,
            (Bilinear, Repeat, Clamp) => Self::sample_as::<true, true, false>,
            (Bilinear, Clamp, Repeat) => Self::sample_as::<true, false, true>,
            (Bilinear, Clamp, Clamp) => Self::sample_as::<true, false, false>,
            (Nearest, Repeat, Repeat) => Self::sample_as::<false, true, true>,
            (Nearest, Repeat, Clamp) => Self::sample_as::<false, true, false>,
            (Nearest, Clamp, Repeat) => Self::sample_as::<false, false, true>,
            (Nearest, Clamp, Clamp) => Self::sample_as::<false, false, false>,
        }
    }

    fn sample_as<const BILINEAR: bool, const REPEAT_S: bool, const REPEAT_T: bool>(
        &self,
        s: f64,
        t: f64,
        lambda: f64,
        mip: MipMode,
    ) -> [f64; 4] {
        self.sample_levels::<BILINEAR, REPEAT_S, REPEAT_T>(s, t, lambda, mip)
            .to_array()
            .map(f64::from)
    }

    /// The body of [`Texture::sample`] for one filter and wrap pair, in `f32` (the renderer's
    /// batch and the trace both end here).
    #[allow(clippy::inline_always)]
    #[inline(always)]
    pub(crate) fn sample_levels<
        const BILINEAR: bool,
        const REPEAT_S: bool,
        const REPEAT_T: bool,
    >(
        &self,
        s: f64,
        t: f64,
        lambda: f64,
        mip: MipMode,
    ) -> glam::Vec4 {
        let wrap = |repeat: bool| if repeat { Wrap::Repeat } else { Wrap::Clamp };
        let sampler = Sampler {
            filter: if BILINEAR {
                Filter::Bilinear
            } else {
                Filter::Nearest
            },
            wrap_s: wrap(REPEAT_S),
            wrap_t: wrap(REPEAT_T),
            mip,
        };
        let (lo, hi, w) = levels_for(lambda, self.levels.len(), mip);
        // The repeat rule once for both levels.
        let (s, t) = (wrap_coord(s, sampler.wrap_s), wrap_coord(t, sampler.wrap_t));
        let at = |l: usize| level_sample(&self.levels[l], s, t, &sampler);
        let a = at(lo);
        if hi == lo || w == 0.0 {
            return a;
        }
        let b = at(hi);
        let w = w as f32;
        a * (1.0 - w) + b * w
    }
}

/// A sampling function of [`Texture::sampler_fn`]: `(texture, s, t, λ, mip-mapping)`.
pub type SampleFn = fn(&Texture, f64, f64, f64, MipMode) -> [f64; 4];

/// A texture as a material carries it.
#[derive(Debug, Clone, PartialEq)]
pub enum MaterialTexture {
    /// An image addressed by the mesh's texture coordinates.
    Image(Texture),
    /// A cube map addressed by the fragment's world position as a direction (an object at the
    /// origin, such as the cube of the textures panel).
    Cube(cube::CubeMap),
    /// An environment: the cube map addressed by the reflected view vector
    /// `r = 2(n̂·v̂)n̂ − v̂` (a mirror; the environment is infinitely far).
    Environment(cube::CubeMap),
}

/// The texts of the textures chapter.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "tex.err.unreadable",
        "the image cannot be read: {why}",
        "das Bild ist nicht lesbar: {why}",
    ),
    e(
        "tex.err.zero_size",
        "the image has no texels (width or height is 0)",
        "das Bild hat keine Texel (Breite oder Höhe ist 0)",
    ),
    e(
        "tex.err.too_large",
        "the image is {width}×{height}; at most {max} texels per side are accepted",
        "das Bild ist {width}×{height} groß; höchstens {max} Texel je Seite sind erlaubt",
    ),
    e(
        "tex.err.checker",
        "a checkerboard needs 1 to {max} squares per side, not {n}",
        "ein Schachbrett braucht 1 bis {max} Felder je Seite, nicht {n}",
    ),
    e(
        "tex.err.not_finite",
        "{name} is not a finite number",
        "{name} ist keine endliche Zahl",
    ),
    e(
        "tex.err.zero_direction",
        "the direction is the zero vector: it points at no face of the cube",
        "die Richtung ist der Nullvektor: sie zeigt auf keine Seite des Würfels",
    ),
    e(
        "tex.err.depth",
        "the view depth {name} must be positive",
        "die Tiefe {name} muss positiv sein",
    ),
    e(
        "tex.err.beta",
        "β must lie in [0, 1]",
        "β muss in [0, 1] liegen",
    ),
    e(
        "tex.err.printed",
        "the printed formula has no α for this input (it would divide by zero)",
        "die abgedruckte Formel hat für diese Eingabe kein α (sie würde durch null teilen)",
    ),
    e(
        "tex.err.not_positive",
        "{name} must be positive",
        "{name} muss positiv sein",
    ),
];
