//! Lights and the lighting: Phong or Blinn–Phong summed over the lights, for one point
//! ([`light_point`], the scalar path that the traces and Gouraud use) and for a batch of
//! pixels as structure of arrays ([`light_batch`], the Phong shading pass). Both do the same
//! operations in the same order, so they give the same bits.

// The lighting helpers are forced inline so the batch kernel vectorises and the scalar and
// batch paths compile to the same operations; whole exponents are compared exactly on purpose.
#![allow(clippy::inline_always, clippy::float_cmp)]

use super::mesh::Material;
use super::pipeline::{Reflection, RenderSettings};
use super::setup::{AttrPlanes, Attributes};
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// A light source (SYLLABUS 3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum LightKind {
    /// Light from a point.
    Point {
        /// Position in world coordinates.
        position: Vec3,
    },
    /// Parallel light travelling along `direction`.
    Directional {
        /// The direction the light travels (from the light towards the scene).
        direction: Vec3,
    },
    /// A spot: `(d̂₀·d̂)^exponent` inside the cone `angle(d̂₀, d̂) < cutoff`, else 0, with `d̂`
    /// the direction from the light to the point.
    Spot {
        /// Position in world coordinates.
        position: Vec3,
        /// The axis `d₀` of the cone.
        direction: Vec3,
        /// Half opening angle in radians.
        cutoff: f32,
        /// The exponent of the spot factor.
        exponent: f32,
    },
}

/// A light with its ambient, diffuse and specular intensities `L_a`, `L_d`, `L_s`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Light {
    /// Where the light comes from.
    pub kind: LightKind,
    /// `L_a`.
    pub ambient: Vec3,
    /// `L_d`.
    pub diffuse: Vec3,
    /// `L_s`.
    pub specular: Vec3,
}

impl Light {
    /// A white point light with `L_a = L_d = L_s = 1`.
    pub fn white_point(position: Vec3) -> Self {
        Self {
            kind: LightKind::Point { position },
            ambient: Vec3::ONE,
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
        }
    }
}

/// A material as the shaders use it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ShadeMaterial {
    pub(crate) ambient: Vec3,
    pub(crate) diffuse: Vec3,
    pub(crate) specular: Vec3,
    pub(crate) shininess: f32,
}

impl From<&Material> for ShadeMaterial {
    fn from(m: &Material) -> Self {
        Self {
            ambient: m.ambient,
            diffuse: m.diffuse,
            specular: m.specular,
            shininess: m.shininess,
        }
    }
}

/// The terms of one light at one point, for the traces.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LightTerms {
    /// `n̂`, the unit normal.
    pub n: Vec3,
    /// `l̂`, from the point to the light.
    pub l: Vec3,
    /// `v̂`, from the point to the viewer.
    pub v: Vec3,
    /// `r̂_v = 2(n̂·v̂)n̂ − v̂` (Phong) or the half vector `ĥ` (Blinn–Phong).
    pub r_or_h: Vec3,
    /// `n̂·l̂`.
    pub n_dot_l: f32,
    /// `l̂·r̂_v` (Phong) or `n̂·ĥ` (Blinn–Phong).
    pub spec_dot: f32,
    /// The spot factor (1 for point and directional lights).
    pub spot: f32,
    /// `I_a = k_a * L_a` (times the spot factor).
    pub ambient: Vec3,
    /// `I_d = max(n̂·l̂, 0) k_d * L_d`.
    pub diffuse: Vec3,
    /// `I_s = max(…, 0)^n k_s * L_s`.
    pub specular: Vec3,
}

/// Receives the lighting terms; the renderer uses [`NoRecord`], the traces keep them.
pub(crate) trait Recorder {
    fn light(&mut self, terms: &LightTerms);
}

/// Keeps nothing.
pub(crate) struct NoRecord;

impl Recorder for NoRecord {
    #[inline]
    fn light(&mut self, _: &LightTerms) {}
}

impl Recorder for Vec<LightTerms> {
    fn light(&mut self, terms: &LightTerms) {
        self.push(*terms);
    }
}

/// `x^n`; whole exponents by repeated squaring (exact in the same way on every platform).
#[inline]
pub(crate) fn power(x: f32, n: f32) -> f32 {
    if n == n.trunc() && (0.0..=4096.0).contains(&n) {
        let mut e = n as u32;
        let mut base = x;
        let mut acc = 1.0;
        while e > 0 {
            if e & 1 == 1 {
                acc *= base;
            }
            base *= base;
            e >>= 1;
        }
        acc
    } else {
        x.powf(n)
    }
}

/// `v/|v|`, or zero where that is not finite (as glam's `normalize_or_zero`).
#[inline(always)]
fn nrm3(x: f32, y: f32, z: f32) -> (f32, f32, f32) {
    let rcp = 1.0 / (x * x + y * y + z * z).sqrt();
    // `&`, not `&&`: no branch, so the batch loops vectorise (selects per lane).
    #[allow(clippy::needless_bitwise_bool)]
    let ok = rcp.is_finite() & (rcp > 0.0);
    (
        if ok { x * rcp } else { 0.0 },
        if ok { y * rcp } else { 0.0 },
        if ok { z * rcp } else { 0.0 },
    )
}

#[inline(always)]
fn unit(v: Vec3) -> Vec3 {
    let (x, y, z) = nrm3(v.x, v.y, v.z);
    Vec3::new(x, y, z)
}

#[inline(always)]
fn dot3(a: Vec3, b: Vec3) -> f32 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// The spot factor `(d̂₀·d̂)^e` inside the cone, else 0.
#[inline(always)]
fn spot_factor(cos: f32, cos_cutoff: f32, exponent: f32) -> f32 {
    if cos > cos_cutoff {
        power(cos, exponent)
    } else {
        0.0
    }
}

/// The Phong (or Blinn–Phong) lighting of point `p` with normal `normal` in world
/// coordinates, summed over the lights, not clamped. Each term is computed as
/// `(k * L) * (factor · spot)`, in the same order as the batch kernel, so both give the same
/// bits.
#[inline(always)]
pub(crate) fn light_point<R: Recorder>(
    p: Vec3,
    normal: Vec3,
    eye: Vec3,
    mat: &ShadeMaterial,
    lights: &[Light],
    settings: &RenderSettings,
    rec: &mut R,
) -> Vec3 {
    let n = unit(normal);
    let v = unit(eye - p);
    let mut sum = Vec3::ZERO;
    for light in lights {
        let (l, spot) = match light.kind {
            LightKind::Point { position } => (unit(position - p), 1.0),
            LightKind::Directional { direction } => (unit(-direction), 1.0),
            LightKind::Spot {
                position,
                direction,
                cutoff,
                exponent,
            } => {
                let l = unit(position - p);
                let d0 = unit(direction);
                (l, spot_factor(-dot3(d0, l), cutoff.cos(), exponent))
            }
        };
        let n_dot_l = dot3(n, l);
        let (r_or_h, spec_dot) = match settings.reflection {
            Reflection::Phong => {
                let k = 2.0 * dot3(n, v);
                let r = Vec3::new(k * n.x - v.x, k * n.y - v.y, k * n.z - v.z);
                (r, dot3(l, r))
            }
            Reflection::BlinnPhong => {
                let h = unit(l + v);
                (h, dot3(n, h))
            }
        };
        let ambient = (mat.ambient * light.ambient) * spot;
        let diffuse = (mat.diffuse * light.diffuse) * (n_dot_l.max(0.0) * spot);
        let specular = if settings.specular_only_when_lit && n_dot_l <= 0.0 {
            Vec3::ZERO
        } else {
            (mat.specular * light.specular) * (power(spec_dot.max(0.0), mat.shininess) * spot)
        };
        rec.light(&LightTerms {
            n,
            l,
            v,
            r_or_h,
            n_dot_l,
            spec_dot,
            spot,
            ambient,
            diffuse,
            specular,
        });
        sum += (ambient + diffuse) + specular;
    }
    sum
}

/// Pixels lit together by [`light_batch`], as structure of arrays so the loops vectorise.
pub(crate) const BATCH: usize = 128;

pub(crate) struct Batch {
    pub(crate) n: usize,
    pub(crate) material: u32,
    /// Runs of consecutive pixels in the order they were found, written when the batch is
    /// flushed: `(first pixel, first lane, length)`; lane [`BACKGROUND_RUN`] for a run of
    /// background pixels.
    pub(crate) runs: [(u32, u32, u32); RUNS],
    pub(crate) n_runs: usize,
    /// The planes' values per lane (`1/w`, world/w, normal/w), with `PAD` spare lanes so
    /// that runs are written in whole blocks of `PAD` lanes.
    pub(crate) lanes: Attributes<[f32; LANES]>,
    /// For textured batches only: per lane the screen derivatives of the triangle's planes
    /// `(s/w)_x, (s/w)_y, (t/w)_x, (t/w)_y, (1/w)_x, (1/w)_y` (constant along a run), from
    /// which the texture's level of detail follows.
    pub(crate) grad: [[f32; LANES]; 6],
    pub(crate) out: [[f32; BATCH]; 3],
}

/// Lanes written at once by [`Batch::push_run`] (a run's last block may spill into the
/// following lanes, which the next run overwrites or nothing reads).
pub(crate) const PAD: usize = 8;

pub(crate) const LANES: usize = BATCH + PAD;

/// Runs a batch holds (pixel runs use a lane or more; background runs use none).
const RUNS: usize = 2 * BATCH;

/// The lane of a background run.
pub(crate) const BACKGROUND_RUN: u32 = u32::MAX;

/// `0, 1, 2, …` as `f32` (exact).
const IOTA: [f32; LANES] = {
    let mut a = [0.0; LANES];
    let mut i = 0;
    while i < LANES {
        #[allow(clippy::cast_precision_loss)]
        {
            a[i] = i as f32;
        }
        i += 1;
    }
    a
};

impl Batch {
    pub(crate) fn new() -> Self {
        Self {
            n: 0,
            material: u32::MAX,
            runs: [(0, 0, 0); RUNS],
            n_runs: 0,
            lanes: Attributes {
                inv_w: [1.0; LANES],
                world_or_colour: [[0.0; LANES]; 3],
                normal: [[0.0; LANES]; 3],
                uv: [[0.0; LANES]; 2],
            },
            grad: [[0.0; LANES]; 6],
            out: [[0.0; BATCH]; 3],
        }
    }

    /// Room left in the batch.
    #[inline]
    pub(crate) fn room(&self) -> usize {
        BATCH - self.n
    }

    /// Whether the run list is full (flush before adding a run).
    #[inline]
    pub(crate) fn runs_full(&self) -> bool {
        self.n_runs == RUNS
    }

    /// Adds a run of `len` background pixels from pixel index `target`.
    #[inline]
    pub(crate) fn push_background(&mut self, target: u32, len: usize) {
        #[allow(clippy::cast_possible_truncation)]
        {
            self.runs[self.n_runs] = (target, BACKGROUND_RUN, len as u32);
        }
        self.n_runs += 1;
    }

    /// Adds `len ≤ room()` consecutive pixels of one triangle on one row, the first at pixel
    /// index `target` and column offset `dx0` from the triangle's corner, given the row part
    /// `a + b_y·dy` of each plane ([`RowPlanes`]). Each lane gets the planes' values
    /// (still divided by w) by the same operations as [`eval_plane`], so the same bits; the
    /// loops run over whole lanes and vectorise.
    #[inline]
    pub(crate) fn push_run(&mut self, target: u32, row: &RowPlanes, dx0: i32, len: usize) {
        let n = self.n;
        #[allow(clippy::cast_possible_truncation)]
        {
            self.runs[self.n_runs] = (target, n as u32, len as u32);
        }
        self.n_runs += 1;
        // `(dx0 + k) as f32` as the sum of two exact integers in f32: the same value.
        #[allow(clippy::cast_precision_loss)]
        let x0 = dx0 as f32;
        let mut lanes = self.lanes.each_mut();
        let (base, bx) = (row.base.each(), row.bx.each());
        for o in (0..len).step_by(PAD) {
            let k = &IOTA[o..o + PAD];
            for ((dst, &a), &b) in lanes.iter_mut().zip(base).zip(bx) {
                for (d, &k) in dst[n + o..n + o + PAD].iter_mut().zip(k) {
                    *d = a + b * (x0 + k);
                }
            }
        }
        self.n += len;
    }
}

impl Batch {
    /// Writes the plane derivatives `g` ([`Batch::grad`]) for the `len` lanes of the run
    /// that [`Batch::push_run`] is about to add.
    #[inline]
    pub(crate) fn push_gradients(&mut self, g: [f32; 6], len: usize) {
        let n = self.n;
        for (lane, &v) in self.grad.iter_mut().zip(&g) {
            lane[n..n + len].fill(v);
        }
    }
}

/// The attribute planes of one triangle on one row: `a + b_y·dy` computed once for the run of
/// pixels of the triangle on that row, and `b_x`.
#[derive(Clone, Copy)]
pub(crate) struct RowPlanes {
    base: Attributes<f32>,
    bx: Attributes<f32>,
}

impl RowPlanes {
    #[inline]
    pub(crate) fn new(pl: &AttrPlanes, dy: f32) -> Self {
        Self {
            base: pl.map(|p| p[0] + p[2] * dy),
            bx: pl.map(|p| p[1]),
        }
    }
}

/// [`light_point`] for a batch of pixels: the same operations in the same order, lane by lane.
///
/// Compiled twice with the `simd` feature: for the baseline x86-64 (SSE2, four lanes per
/// instruction) and with AVX2 (eight lanes), chosen once at run time by the CPU's features
/// (`multiversion`); without the feature only the baseline. The
/// operations are the same IEEE operations either way (Rust never fuses a multiply and an add
/// on its own), so both give the same bits; a test compares them.
#[cfg_attr(
    feature = "simd",
    multiversion::multiversion(targets("x86_64+avx+avx2"))
)]
pub(crate) fn light_batch(
    b: &mut Batch,
    eye: Vec3,
    mat: &ShadeMaterial,
    lights: &[Light],
    settings: &RenderSettings,
) {
    light_batch_body(b, eye, mat, lights, settings);
}

/// Which version of the Phong batch kernel (`light_batch`) runs on this CPU: `"avx2"` or
/// `"baseline"` (the same bits either way), for benchmark reports.
pub fn lighting_kernel() -> &'static str {
    #[cfg(all(feature = "simd", target_arch = "x86_64"))]
    {
        if std::arch::is_x86_feature_detected!("avx") && std::arch::is_x86_feature_detected!("avx2")
        {
            return "avx2";
        }
    }
    "baseline"
}

/// The body of [`light_batch`], inlined into each of its versions.
#[inline(always)]
fn light_batch_body(
    b: &mut Batch,
    eye: Vec3,
    mat: &ShadeMaterial,
    lights: &[Light],
    settings: &RenderSettings,
) {
    let mut nx = [0f32; BATCH];
    let mut ny = [0f32; BATCH];
    let mut nz = [0f32; BATCH];
    let mut vx = [0f32; BATCH];
    let mut vy = [0f32; BATCH];
    let mut vz = [0f32; BATCH];
    for i in 0..BATCH {
        let rq = 1.0 / b.lanes.inv_w[i];
        for c in 0..3 {
            b.lanes.world_or_colour[c][i] *= rq;
        }
        let nw = &b.lanes.normal;
        (nx[i], ny[i], nz[i]) = nrm3(nw[0][i] * rq, nw[1][i] * rq, nw[2][i] * rq);
        let p = &b.lanes.world_or_colour;
        (vx[i], vy[i], vz[i]) = nrm3(eye.x - p[0][i], eye.y - p[1][i], eye.z - p[2][i]);
    }
    b.out = [[0.0; BATCH]; 3];
    let p = &b.lanes.world_or_colour;
    let mut ndl = [0f32; BATCH];
    let mut sd = [0f32; BATCH];
    let mut spot = [1f32; BATCH];
    for light in lights {
        let mut lx = [0f32; BATCH];
        let mut ly = [0f32; BATCH];
        let mut lz = [0f32; BATCH];
        match light.kind {
            LightKind::Point { position } => {
                for i in 0..BATCH {
                    (lx[i], ly[i], lz[i]) = nrm3(
                        position.x - p[0][i],
                        position.y - p[1][i],
                        position.z - p[2][i],
                    );
                }
                spot = [1.0; BATCH];
            }
            LightKind::Directional { direction } => {
                let l = unit(-direction);
                lx = [l.x; BATCH];
                ly = [l.y; BATCH];
                lz = [l.z; BATCH];
                spot = [1.0; BATCH];
            }
            LightKind::Spot {
                position,
                direction,
                cutoff,
                exponent,
            } => {
                let d0 = unit(direction);
                let cc = cutoff.cos();
                for i in 0..BATCH {
                    (lx[i], ly[i], lz[i]) = nrm3(
                        position.x - p[0][i],
                        position.y - p[1][i],
                        position.z - p[2][i],
                    );
                    let cos = -(d0.x * lx[i] + d0.y * ly[i] + d0.z * lz[i]);
                    spot[i] = spot_factor(cos, cc, exponent);
                }
            }
        }
        match settings.reflection {
            Reflection::Phong => {
                for i in 0..BATCH {
                    ndl[i] = nx[i] * lx[i] + ny[i] * ly[i] + nz[i] * lz[i];
                    let k = 2.0 * (nx[i] * vx[i] + ny[i] * vy[i] + nz[i] * vz[i]);
                    let (rx, ry, rz) = (k * nx[i] - vx[i], k * ny[i] - vy[i], k * nz[i] - vz[i]);
                    sd[i] = (lx[i] * rx + ly[i] * ry + lz[i] * rz).max(0.0);
                }
            }
            Reflection::BlinnPhong => {
                for i in 0..BATCH {
                    ndl[i] = nx[i] * lx[i] + ny[i] * ly[i] + nz[i] * lz[i];
                    let (hx, hy, hz) = nrm3(lx[i] + vx[i], ly[i] + vy[i], lz[i] + vz[i]);
                    sd[i] = (nx[i] * hx + ny[i] * hy + nz[i] * hz).max(0.0);
                }
            }
        }
        // power(sd, n) lane by lane, with the same squarings as the scalar version.
        let shin = mat.shininess;
        if shin == shin.trunc() && (0.0..=4096.0).contains(&shin) {
            // Eight lanes at a time, kept in registers through all the squarings.
            for block in sd.chunks_exact_mut(8) {
                let mut x = [0f32; 8];
                x.copy_from_slice(block);
                let mut acc = [1f32; 8];
                let mut e = shin as u32;
                while e > 0 {
                    if e & 1 == 1 {
                        for j in 0..8 {
                            acc[j] *= x[j];
                        }
                    }
                    for v in &mut x {
                        *v *= *v;
                    }
                    e >>= 1;
                }
                block.copy_from_slice(&acc);
            }
        } else {
            for s in &mut sd {
                *s = s.powf(shin);
            }
        }
        let ka = mat.ambient * light.ambient;
        let kd = mat.diffuse * light.diffuse;
        let ks = mat.specular * light.specular;
        let only_lit = settings.specular_only_when_lit;
        for i in 0..BATCH {
            let s = spot[i];
            let fd = ndl[i].max(0.0) * s;
            let fs = if only_lit && ndl[i] <= 0.0 {
                0.0
            } else {
                sd[i] * s
            };
            b.out[0][i] += (ka.x * s + kd.x * fd) + ks.x * fs;
            b.out[1][i] += (ka.y * s + kd.y * fd) + ks.y * fs;
            b.out[2][i] += (ka.z * s + kd.z * fd) + ks.z * fs;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{
        BATCH, Batch, Light, LightKind, NoRecord, ShadeMaterial, light_batch, light_batch_body,
        light_point,
    };
    use crate::render::pipeline::{Reflection, RenderSettings};
    use glam::Vec3;
    use proptest::prelude::*;

    fn light_strategy() -> impl Strategy<Value = Light> {
        let v = || proptest::array::uniform3(-4.0f32..4.0).prop_map(Vec3::from_array);
        let c = || proptest::array::uniform3(0.0f32..1.0).prop_map(Vec3::from_array);
        let kind = prop_oneof![
            v().prop_map(|position| LightKind::Point { position }),
            v().prop_map(|direction| LightKind::Directional { direction }),
            (v(), v(), 0.05f32..1.5, 0.0f32..8.0).prop_map(
                |(position, direction, cutoff, exponent)| {
                    LightKind::Spot {
                        position,
                        direction,
                        cutoff,
                        exponent,
                    }
                }
            ),
        ];
        (kind, c(), c(), c()).prop_map(|(kind, ambient, diffuse, specular)| Light {
            kind,
            ambient,
            diffuse,
            specular,
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// The batch kernel, as dispatched on this CPU (AVX2 where it has it) and as compiled
        /// for the baseline, gives the same bits as the scalar lighting of each pixel.
        #[test]
        fn batch_lighting_equals_the_scalar_lighting_on_every_path(
            q in proptest::collection::vec(0.05f32..20.0, BATCH),
            pw in proptest::collection::vec(proptest::array::uniform3(-3.0f32..3.0), BATCH),
            nw in proptest::collection::vec(proptest::array::uniform3(-3.0f32..3.0), BATCH),
            zero_normal in proptest::collection::vec(any::<bool>(), BATCH),
            lights in proptest::collection::vec(light_strategy(), 1..4),
            shininess in prop_oneof![Just(32.0f32), Just(1.0), Just(0.0), Just(5.0), Just(128.0), 0.5f32..60.0],
            blinn in any::<bool>(),
            only_lit in any::<bool>(),
        ) {
            let mut b = Batch::new();
            for i in 0..BATCH {
                b.lanes.inv_w[i] = q[i];
                for c in 0..3 {
                    b.lanes.world_or_colour[c][i] = pw[i][c];
                    b.lanes.normal[c][i] = if zero_normal[i] && i % 7 == 0 { 0.0 } else { nw[i][c] };
                }
            }
            let mat = ShadeMaterial {
                ambient: Vec3::new(0.2, 0.1, 0.3),
                diffuse: Vec3::new(0.8, 0.6, 0.5),
                specular: Vec3::splat(0.5),
                shininess,
            };
            let settings = RenderSettings {
                reflection: if blinn { Reflection::BlinnPhong } else { Reflection::Phong },
                specular_only_when_lit: only_lit,
                ..RenderSettings::default()
            };
            let eye = Vec3::new(0.3, 0.5, 3.6);
            let input = b.lanes;
            light_batch(&mut b, eye, &mat, &lights, &settings);
            let mut base = Batch::new();
            base.lanes = input;
            light_batch_body(&mut base, eye, &mat, &lights, &settings);
            for i in 0..BATCH {
                let rq = 1.0 / input.inv_w[i];
                let p = Vec3::from_array(input.world_or_colour.map(|c| c[i] * rq));
                let n = Vec3::from_array(input.normal.map(|c| c[i] * rq));
                let want = light_point(p, n, eye, &mat, &lights, &settings, &mut NoRecord);
                for c in 0..3 {
                    prop_assert_eq!(b.out[c][i].to_bits(), want[c].to_bits(), "lane {} channel {}", i, c);
                    prop_assert_eq!(base.out[c][i].to_bits(), want[c].to_bits(), "lane {} channel {}", i, c);
                }
            }
        }
    }
}
