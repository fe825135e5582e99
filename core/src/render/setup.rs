//! Triangle setup: trivial rejection by outcodes, clipping, the divide, culling, integer edge
//! functions on the sub-pixel grid with the top-left rule, the attribute planes, and binning
//! into strips.

// The plane evaluation is forced inline so the scalar and the batch paths compile to the same
// operations.
#![allow(clippy::inline_always)]

use super::clip::{ClipVertex, MAX_CLIPPED, clip_polygon};
use super::framebuffer::to_rgba8;
use super::light::{NoRecord, light_point};
use super::order::Order;
use super::pipeline::{ClippedTriangle, FrameCtx, FrameStats, RenderError, STRIP_ROWS, Shading};
use super::raster::CHUNK_SHIFT;
use super::vertex::{
    NON_FINITE, PLANE_NAMES, Projected, RasterVertex, SUBPIXEL, Varying, to_raster,
};
use super::workers::Workers;
use glam::{Vec3, Vec4};

/// An edge function `E(px, py) = a·px + b·py + c` over pixel indices, exact in integers, in
/// units of (1/256 pixel)²; `c` includes the top-left bias.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct EdgeFn {
    pub(crate) a: i64,
    pub(crate) b: i64,
    pub(crate) c: i64,
    /// 0 for a top or left edge, −1 otherwise (a sample on the edge is then outside).
    pub(crate) bias: i64,
}

impl EdgeFn {
    /// The edge from `p` to `q`, for a triangle that lies where the function is positive.
    pub(crate) fn new(p: (i64, i64), q: (i64, i64)) -> Self {
        let dx = q.0 - p.0;
        let dy = q.1 - p.1;
        let top_left = dy < 0 || (dy == 0 && dx > 0);
        let bias = if top_left { 0 } else { -1 };
        let s = i64::from(SUBPIXEL);
        let h = s / 2;
        // E(p) = dx·(y − p.y) − dy·(x − p.x) at the sample (256·px + 128, 256·py + 128).
        Self {
            a: -dy * s,
            b: dx * s,
            c: dx * (h - p.1) - dy * (h - p.0) + bias,
            bias,
        }
    }

    #[inline]
    pub(crate) fn at(&self, px: i64, py: i64) -> i64 {
        self.a * px + self.b * py + self.c
    }
}

/// A triangle ready for the rasteriser.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct SetupTri {
    /// Edge functions; edge i is opposite vertex i, so `λ_i = (E_i − bias_i)/area`.
    pub(crate) edges: [EdgeFn; 3],
    /// Pixel bounding box, inclusive, clamped to the framebuffer.
    pub(crate) x0: u16,
    pub(crate) x1: u16,
    pub(crate) y0: u16,
    pub(crate) y1: u16,
    pub(crate) inv_area: f32,
    pub(crate) z0: f32,
    pub(crate) kz1: f32,
    pub(crate) kz2: f32,
    pub(crate) inv_w: [f32; 3],
    /// The vertices' varyings: below `EXTRA` in the frame's vertex array, else in the chunk's
    /// extra list (`r − EXTRA`).
    pub(crate) refs: [u32; 3],
    /// The scene face.
    pub(crate) face: u32,
    /// Global material index.
    pub(crate) material: u32,
    /// The flat or unlit colour.
    pub(crate) flat: [u8; 4],
    /// Clockwise on screen (a back face; only drawn with culling off).
    pub(crate) back: bool,
}

pub(crate) const EXTRA: u32 = 1 << 31;

impl SetupTri {
    /// The biased edge values at a pixel; the sample is covered when all are `≥ 0`.
    #[inline]
    pub(crate) fn edge_values(&self, px: i64, py: i64) -> [i64; 3] {
        [
            self.edges[0].at(px, py),
            self.edges[1].at(px, py),
            self.edges[2].at(px, py),
        ]
    }

    /// Depth at a pixel from its biased edge values (affine on screen).
    #[inline]
    pub(crate) fn depth(&self, e: &[i64; 3]) -> f32 {
        self.z0 + e[1] as f32 * self.kz1 + e[2] as f32 * self.kz2
    }

    /// The offset of a pixel from the bounding-box corner, for the attribute planes.
    #[inline]
    pub(crate) fn offset(&self, px: u32, py: u32) -> (f32, f32) {
        (
            (px as i32 - i32::from(self.x0)) as f32,
            (py as i32 - i32::from(self.y0)) as f32,
        )
    }

    /// Screen barycentrics `λ` and perspective-correct weights `μ_i = (λ_i/w_i)/Σ λ_j/w_j`.
    #[inline]
    pub(crate) fn weights(&self, e: &[i64; 3]) -> ([f32; 3], [f32; 3]) {
        let l = [
            (e[0] - self.edges[0].bias) as f32 * self.inv_area,
            (e[1] - self.edges[1].bias) as f32 * self.inv_area,
            (e[2] - self.edges[2].bias) as f32 * self.inv_area,
        ];
        let q = [
            l[0] * self.inv_w[0],
            l[1] * self.inv_w[1],
            l[2] * self.inv_w[2],
        ];
        let s = q[0] + q[1] + q[2];
        let k = if s > 0.0 { 1.0 / s } else { 0.0 };
        (l, [q[0] * k, q[1] * k, q[2] * k])
    }
}

/// The attributes interpolated across a triangle: `1/w` and the varyings, which are
/// interpolated perspective-correctly as `S/w` (with `1/w`, affine on screen).
///
/// One struct for every form they take, so that a new varying (texture coordinates) is one
/// field here and its place in [`Attributes::each`], [`Attributes::each_mut`] and
/// [`Attributes::from_array`]: the planes of a triangle ([`AttrPlanes`]), their part for one
/// row ([`RowPlanes`](super::light::RowPlanes)), the lanes of the batch kernel
/// ([`Batch`](super::light::Batch)) and the values at one pixel ([`eval_attributes`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Attributes<T> {
    /// `1/w` (at a pixel: `1/w` itself; the varyings are then divided by it).
    pub(crate) inv_w: T,
    /// `world/w` (Phong) or `colour/w` (Gouraud, vertex colours).
    pub(crate) world_or_colour: [T; 3],
    /// `normal/w`.
    pub(crate) normal: [T; 3],
    /// The texture coordinates: `(s, t)/w`, or `(s, t)` itself when the frame interpolates
    /// them affinely on the screen ([`Texturing::affine`](super::pipeline::Texturing)). At a
    /// pixel they stay as the plane gives them; [`texturing`](super::texturing) divides.
    pub(crate) uv: [T; 2],
}

/// The number of scalar attributes (`1/w` first).
pub(crate) const ATTRIBUTES: usize = 9;

impl<T> Attributes<T> {
    /// The attributes from the order of [`Attributes::each`].
    #[inline(always)]
    pub(crate) fn from_array(a: [T; ATTRIBUTES]) -> Self {
        let [inv_w, p0, p1, p2, n0, n1, n2, u0, u1] = a;
        Self {
            inv_w,
            world_or_colour: [p0, p1, p2],
            normal: [n0, n1, n2],
            uv: [u0, u1],
        }
    }

    /// Every scalar attribute, `1/w` first.
    #[inline(always)]
    pub(crate) fn each(&self) -> [&T; ATTRIBUTES] {
        let [p0, p1, p2] = &self.world_or_colour;
        let [n0, n1, n2] = &self.normal;
        let [u0, u1] = &self.uv;
        [&self.inv_w, p0, p1, p2, n0, n1, n2, u0, u1]
    }

    /// Every scalar attribute, `1/w` first, to write.
    #[inline(always)]
    pub(crate) fn each_mut(&mut self) -> [&mut T; ATTRIBUTES] {
        let [p0, p1, p2] = &mut self.world_or_colour;
        let [n0, n1, n2] = &mut self.normal;
        let [u0, u1] = &mut self.uv;
        [&mut self.inv_w, p0, p1, p2, n0, n1, n2, u0, u1]
    }

    /// `f` of each attribute.
    #[inline(always)]
    pub(crate) fn map<U>(&self, f: impl FnMut(&T) -> U) -> Attributes<U> {
        Attributes::from_array(self.each().map(f))
    }
}

/// An affine function on screen, relative to the triangle's bounding-box corner `(x0, y0)`:
/// `[a, b_x, b_y]`, evaluated as `(a + b_y·dy) + b_x·dx`.
pub(crate) type Plane = [f32; 3];

/// The attribute planes of a triangle.
pub(crate) type AttrPlanes = Attributes<Plane>;

/// Evaluates a plane at offset `(dx, dy)` from the corner.
#[inline(always)]
pub(crate) fn eval_plane(p: &Plane, dx: f32, dy: f32) -> f32 {
    (p[0] + p[2] * dy) + p[1] * dx
}

/// The perspective-correct values at offset `(dx, dy)`: `1/w`, and each varying as
/// `(S/w)·(1/(1/w))`; the texture coordinates as their planes give them (see
/// [`Attributes::uv`]).
#[inline(always)]
pub(crate) fn eval_attributes(pl: &AttrPlanes, dx: f32, dy: f32) -> Attributes<f32> {
    let q = eval_plane(&pl.inv_w, dx, dy);
    let rq = 1.0 / q;
    let varying = |p: &Plane| eval_plane(p, dx, dy) * rq;
    Attributes {
        inv_w: q,
        world_or_colour: pl.world_or_colour.each_ref().map(varying),
        normal: pl.normal.each_ref().map(varying),
        uv: pl.uv.each_ref().map(|p| eval_plane(p, dx, dy)),
    }
}

impl Attributes<f32> {
    /// The world position or colour (at a pixel, after [`eval_attributes`]).
    pub(crate) fn world_or_colour(&self) -> Vec3 {
        Vec3::from_array(self.world_or_colour)
    }

    /// The normal (at a pixel, after [`eval_attributes`]).
    pub(crate) fn normal(&self) -> Vec3 {
        Vec3::from_array(self.normal)
    }
}

/// The output of setting up one chunk of triangles.
#[derive(Debug, Default)]
pub(crate) struct ChunkOut {
    pub(crate) item: usize,
    pub(crate) start: usize,
    pub(crate) end: usize,
    pub(crate) tris: Vec<SetupTri>,
    /// Attribute planes of each triangle (Gouraud and Phong only), parallel to `tris`.
    pub(crate) planes: Vec<AttrPlanes>,
    pub(crate) extra: Vec<Varying>,
    /// For each strip, the indices into `tris` that touch it, in order.
    pub(crate) bins: Vec<Vec<u32>>,
    pub(crate) stats: FrameStats,
    pub(crate) clipped: Vec<ClippedTriangle>,
    /// The chunk's triangles were set up in the order of [`order`](super::order), not in
    /// submission order: the raster pass sorts them back by face.
    pub(crate) permuted: bool,
    /// Scratch of [`reject`], kept for its memory.
    survivors: Vec<u32>,
}

impl ChunkOut {
    pub(crate) fn reset(&mut self, strips: usize) {
        self.tris.clear();
        self.planes.clear();
        self.extra.clear();
        self.bins.resize_with(strips, Vec::new);
        for b in &mut self.bins {
            b.clear();
        }
        self.stats = FrameStats::default();
        self.clipped.clear();
        self.permuted = false;
    }
}

/// What the pixel trace learns about a triangle while it is set up.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub(crate) enum SetupFate {
    #[default]
    Drawn,
    NonFinite,
    Outside,
    Degenerate,
    Culled,
}

/// Sets up one triangle (index `t` of the item's mesh, its vertices `tri`): rejection, clipping, divide,
/// culling, edge functions; pushes the resulting triangles onto `out`. Returns the fate of
/// the input triangle and whether it was clipped.
#[allow(clippy::too_many_arguments)]
pub(crate) fn setup_triangle(
    ctx: &FrameCtx<'_>,
    item: usize,
    (t, tri): (usize, [u32; 3]),
    proj: &[Projected],
    clip: &[Vec4],
    vary: &[Varying],
    out: &mut ChunkOut,
    strip_rows: u32,
) -> (SetupFate, bool) {
    let mesh_index = ctx.scene.items[item].mesh;
    let mesh = &ctx.scene.meshes[mesh_index];
    let base = ctx.vertex_base[item];
    let gi = tri.map(|i| base + i as usize);
    let p = gi.map(|i| &proj[i]);
    let face = ctx.face_base[item] + t as u32;
    let material = ctx.material_base[mesh_index] + mesh.face_material.get(t).copied().unwrap_or(0);
    out.stats.triangles += 1;
    let or = p[0].outcode | p[1].outcode | p[2].outcode;
    if or & NON_FINITE != 0 {
        out.stats.non_finite += 1;
        return (SetupFate::NonFinite, false);
    }
    if p[0].outcode & p[1].outcode & p[2].outcode != 0 {
        out.stats.outside += 1;
        return (SetupFate::Outside, false);
    }
    let flat = |ctx: &FrameCtx<'_>| -> [u8; 4] {
        let mat = &ctx.materials[(material as usize).min(ctx.materials.len() - 1)];
        match ctx.settings.shading {
            Shading::Flat => {
                let w = gi.map(|i| vary[i].world);
                let n = (w[1] - w[0]).cross(w[2] - w[0]);
                let centroid = (w[0] + w[1] + w[2]) / 3.0;
                to_rgba8(light_point(
                    centroid,
                    n,
                    ctx.eye,
                    mat,
                    &ctx.scene.lights,
                    &ctx.settings,
                    &mut NoRecord,
                ))
            }
            _ => to_rgba8(mat.diffuse),
        }
    };
    if or == 0 {
        let r = p.map(|q| q.raster);
        let refs = gi.map(|i| i as u32);
        let vs = gi.map(|i| &vary[i]);
        let fate = push_setup(ctx, r, vs, refs, face, material, &flat, out, strip_rows);
        return (fate, false);
    }
    // Clip in homogeneous coordinates.
    out.stats.clipped += 1;
    let mut poly = [ClipVertex::default(); MAX_CLIPPED];
    for k in 0..3 {
        poly[k] = ClipVertex {
            clip: clip[gi[k]],
            vary: vary[gi[k]],
        };
    }
    let n = clip_polygon(&mut poly, 3, or);
    if ctx.settings.record_clipping && out.clipped.len() < 4096 {
        out.clipped.push(ClippedTriangle {
            face,
            input: gi.map(|i| clip[i]),
            output: poly[..n].iter().map(|v| v.clip).collect(),
            planes: (0..6)
                .filter(|k| or & (1 << k) != 0)
                .map(|k| PLANE_NAMES[k].to_string())
                .collect(),
        });
    }
    if n < 3 {
        out.stats.outside += 1;
        return (SetupFate::Outside, true);
    }
    if poly[..n]
        .iter()
        .any(|v| v.clip.w.is_nan() || v.clip.w <= 1e-30)
    {
        out.stats.degenerate += 1;
        return (SetupFate::Degenerate, true);
    }
    // New vertices go to the chunk's extra list; the polygon is drawn as a fan.
    let first = out.extra.len() as u32 + EXTRA;
    let mut raster = [RasterVertex::default(); MAX_CLIPPED];
    for (r, v) in raster.iter_mut().zip(&poly[..n]) {
        *r = to_raster(v.clip, ctx.width, ctx.height);
    }
    out.extra.extend(poly[..n].iter().map(|v| v.vary));
    let mut any = SetupFate::Degenerate;
    let mut culled = 0;
    let before = out.stats;
    for j in 1..n - 1 {
        let refs = [first, first + j as u32, first + j as u32 + 1];
        match push_setup(
            ctx,
            [raster[0], raster[j], raster[j + 1]],
            [&poly[0].vary, &poly[j].vary, &poly[j + 1].vary],
            refs,
            face,
            material,
            &flat,
            out,
            strip_rows,
        ) {
            SetupFate::Drawn => any = SetupFate::Drawn,
            SetupFate::Culled => culled += 1,
            _ => {}
        }
    }
    // Count the input triangle once.
    out.stats.culled = before.culled;
    out.stats.degenerate = before.degenerate;
    let fate = match any {
        SetupFate::Drawn => SetupFate::Drawn,
        _ if culled > 0 => SetupFate::Culled,
        _ => SetupFate::Degenerate,
    };
    match fate {
        SetupFate::Culled => out.stats.culled += 1,
        SetupFate::Degenerate => out.stats.degenerate += 1,
        _ => {}
    }
    (fate, true)
}

/// The most samples of a bounding box that [`push_setup`] tests one by one before it sets
/// up the planes.
const SMALL_BOX: i64 = 4;

/// Whether a triangle whose samples lie in the pixel box `[px0, px1] × [py0, py1]` covers one
/// of them, by the rasteriser's own test (all three edge functions `≥ 0`); a box of more
/// than [`SMALL_BOX`] samples counts as covered without a test. Many triangles of a scanned
/// mesh are smaller than a pixel, and most of those cover no sample: they need no planes.
#[inline]
fn covers_a_sample(edges: &[EdgeFn; 3], px0: i64, px1: i64, py0: i64, py1: i64) -> bool {
    if (px1 - px0 + 1) * (py1 - py0 + 1) > SMALL_BOX {
        return true;
    }
    (py0..=py1).any(|py| (px0..=px1).any(|px| edges.iter().all(|e| e.at(px, py) >= 0)))
}

#[allow(clippy::too_many_arguments)]
fn push_setup(
    ctx: &FrameCtx<'_>,
    r: [RasterVertex; 3],
    vs: [&Varying; 3],
    refs: [u32; 3],
    face: u32,
    material: u32,
    flat: &dyn Fn(&FrameCtx<'_>) -> [u8; 4],
    out: &mut ChunkOut,
    strip_rows: u32,
) -> SetupFate {
    let pt = r.map(|v| (i64::from(v.x), i64::from(v.y)));
    // Twice the signed area on the y-down raster: negative for counter-clockwise in NDC.
    let area =
        (pt[1].0 - pt[0].0) * (pt[2].1 - pt[0].1) - (pt[2].0 - pt[0].0) * (pt[1].1 - pt[0].1);
    if area == 0 {
        out.stats.degenerate += 1;
        return SetupFate::Degenerate;
    }
    // Clockwise front faces (a mirrored model matrix) swap front and back.
    let back = (area > 0) != ctx.front_clockwise;
    if back && ctx.settings.cull_back_faces {
        out.stats.culled += 1;
        return SetupFate::Culled;
    }
    // Order the vertices so the triangle lies where the edge functions are positive.
    let (order, area) = if area > 0 {
        ([0, 1, 2], area)
    } else {
        ([0, 2, 1], -area)
    };
    let v = order.map(|i| r[i]);
    let q = order.map(|i| pt[i]);
    let refs = order.map(|i| refs[i]);
    let edges = [
        EdgeFn::new(q[1], q[2]),
        EdgeFn::new(q[2], q[0]),
        EdgeFn::new(q[0], q[1]),
    ];
    let s = i64::from(SUBPIXEL);
    let h = s / 2;
    let min_x = q.iter().map(|p| p.0).min().unwrap_or(0);
    let max_x = q.iter().map(|p| p.0).max().unwrap_or(0);
    let min_y = q.iter().map(|p| p.1).min().unwrap_or(0);
    let max_y = q.iter().map(|p| p.1).max().unwrap_or(0);
    // Pixels whose centre 256·p + 128 lies in [min, max].
    let px0 = (min_x - h + s - 1).div_euclid(s).max(0);
    let px1 = (max_x - h).div_euclid(s).min(i64::from(ctx.width) - 1);
    let py0 = (min_y - h + s - 1).div_euclid(s).max(0);
    let py1 = (max_y - h).div_euclid(s).min(i64::from(ctx.height) - 1);
    if px0 > px1 || py0 > py1 || !covers_a_sample(&edges, px0, px1, py0, py1) {
        // Covers no sample centre; not an error, just nothing to draw.
        out.stats.rasterised += 1;
        return SetupFate::Drawn;
    }
    let inv_area_f64 = 1.0 / area as f64;
    let tri = SetupTri {
        edges,
        x0: px0 as u16,
        x1: px1 as u16,
        y0: py0 as u16,
        y1: py1 as u16,
        inv_area: inv_area_f64 as f32,
        z0: v[0].z,
        kz1: (f64::from(v[1].z - v[0].z) * inv_area_f64) as f32,
        kz2: (f64::from(v[2].z - v[0].z) * inv_area_f64) as f32,
        inv_w: v.map(|x| x.inv_w),
        refs,
        face,
        material,
        flat: flat(ctx),
        back,
    };
    let index = out.tris.len() as u32;
    let planes = match ctx.settings.shading {
        Shading::Phong | Shading::Gouraud | Shading::VertexColour => true,
        Shading::Unlit | Shading::Flat => ctx.textured,
    };
    if planes {
        {
            let vs = order.map(|i| vs[i]);
            let e0 = tri.edge_values(px0, py0);
            let lam0: [f64; 3] =
                std::array::from_fn(|i| (e0[i] - edges[i].bias) as f64 * inv_area_f64);
            // The plane through the values `q` at the three vertices, in f64.
            let plane = |q: [f64; 3]| -> Plane {
                let mut p = [0f64; 3];
                for i in 0..3 {
                    p[0] += q[i] * lam0[i];
                    p[1] += q[i] * edges[i].a as f64 * inv_area_f64;
                    p[2] += q[i] * edges[i].b as f64 * inv_area_f64;
                }
                p.map(|x| x as f32)
            };
            // The attributes over w at each vertex.
            let at: [Attributes<f64>; 3] = std::array::from_fn(|i| {
                let iw = f64::from(v[i].inv_w);
                let first = if ctx.settings.shading == Shading::Phong {
                    vs[i].world
                } else {
                    vs[i].colour
                };
                let uw = if ctx.settings.texturing.affine {
                    1.0
                } else {
                    iw
                };
                Attributes {
                    inv_w: iw,
                    world_or_colour: first.to_array().map(|x| f64::from(x) * iw),
                    normal: vs[i].normal.to_array().map(|x| f64::from(x) * iw),
                    uv: vs[i].uv.to_array().map(|x| f64::from(x) * uw),
                }
            });
            let [a0, a1, a2] = at.each_ref().map(Attributes::each);
            out.planes
                .push(Attributes::from_array(std::array::from_fn(|k| {
                    plane([*a0[k], *a1[k], *a2[k]])
                })));
        }
    }
    out.tris.push(tri);
    out.stats.rasterised += 1;
    let (s0, s1) = (py0 as u32 / strip_rows, py1 as u32 / strip_rows);
    for strip in s0..=s1 {
        if let Some(bin) = out.bins.get_mut(strip as usize) {
            bin.push(index);
        }
    }
    SetupFate::Drawn
}

/// The first look at a chunk's triangles: the rejections of [`setup_triangle`] that need
/// only the outcodes and the snapped positions (non-finite, outside one plane, zero area,
/// back faces), counted as it counts them. `source` holds the chunk's triangles in the order
/// they are set up. Returns the positions in `source` of the triangles left (those to clip
/// among them), for `setup_triangle`.
///
/// A loop of its own because of the memory: it gathers three small vertices per triangle,
/// and in a scanned mesh, whose consecutive triangles lie anywhere, each gather is a cache
/// miss. Iterations that depend on nothing but their own loads let the processor wait for
/// many misses at once, which the long body of `setup_triangle` does not.
fn reject<S>(
    ctx: &FrameCtx<'_>,
    c: &mut ChunkOut,
    proj: &[Projected],
    source: &[S],
    vertices: impl Fn(&S) -> [u32; 3],
) -> Vec<u32> {
    let base = ctx.vertex_base[c.item];
    let cull = ctx.settings.cull_back_faces;
    let front_clockwise = ctx.front_clockwise;
    let mut survivors = std::mem::take(&mut c.survivors);
    survivors.clear();
    let stats = &mut c.stats;
    for (k, e) in source.iter().enumerate() {
        let p = vertices(e).map(|i| &proj[base + i as usize]);
        let or = p[0].outcode | p[1].outcode | p[2].outcode;
        if or == 0 {
            let pt = p.map(|q| (i64::from(q.raster.x), i64::from(q.raster.y)));
            let area = (pt[1].0 - pt[0].0) * (pt[2].1 - pt[0].1)
                - (pt[2].0 - pt[0].0) * (pt[1].1 - pt[0].1);
            if area == 0 {
                stats.triangles += 1;
                stats.degenerate += 1;
                continue;
            }
            if cull && ((area > 0) != front_clockwise) {
                stats.triangles += 1;
                stats.culled += 1;
                continue;
            }
        } else if or & NON_FINITE != 0 {
            stats.triangles += 1;
            stats.non_finite += 1;
            continue;
        } else if p[0].outcode & p[1].outcode & p[2].outcode != 0 {
            stats.triangles += 1;
            stats.outside += 1;
            continue;
        }
        survivors.push(k as u32);
    }
    survivors
}

/// The setup of the frame: the triangles of the draw items in `order` in chunks of about 2048
/// (more for very large scenes, at most 2^12 chunks), each chunk set up by one worker into
/// `chunks` (kept from frame to frame for their buffers). Returns the number of chunks of the
/// first `split` items of `order` (the opaque ones; the chunks after them are the transparent
/// items'). `orders[item]`, where given, is the order in which an item's triangles are set up
/// ([`order`](super::order); only for opaque items drawn by the deferred passes).
#[allow(clippy::too_many_arguments)]
pub(crate) fn run(
    ctx: &FrameCtx<'_>,
    workers: Workers,
    proj: &[Projected],
    clip: &[Vec4],
    vary: &[Varying],
    order: &[usize],
    split: usize,
    orders: &[Option<Order<'_>>],
    chunks: &mut Vec<ChunkOut>,
) -> Result<usize, RenderError> {
    let scene = ctx.scene;
    let strips = ctx.height.div_ceil(STRIP_ROWS) as usize;
    let total: usize = scene
        .items
        .iter()
        .map(|it| scene.meshes[it.mesh].triangles.len())
        .sum();
    let chunk_size = (total / 2048 + 1).max(2048);
    let mut n_chunks = 0;
    let mut split_chunks = 0;
    for (k, &item) in order.iter().enumerate() {
        if k == split {
            split_chunks = n_chunks;
        }
        let count = scene.meshes[scene.items[item].mesh].triangles.len();
        let mut start = 0;
        while start < count {
            let end = (start + chunk_size).min(count);
            if chunks.len() <= n_chunks {
                chunks.push(ChunkOut::default());
            }
            let c = &mut chunks[n_chunks];
            c.reset(strips);
            (c.item, c.start, c.end) = (item, start, end);
            n_chunks += 1;
            start = end;
        }
    }
    if split >= order.len() {
        split_chunks = n_chunks;
    }
    if n_chunks >= (1 << (32 - CHUNK_SHIFT)) {
        return Err(RenderError::TooLarge);
    }
    chunks.truncate(n_chunks.max(1));
    if n_chunks == 0 {
        chunks.clear();
    }
    workers.for_each(chunks, |c| {
        let (item, start, end) = (c.item, c.start, c.end);
        let survivors = if let Some(order) = orders.get(item).copied().flatten() {
            // A mesh set up in the order of `order`: the raster pass sorts each strip's
            // triangles by face.
            let source = &order.triangles[start..end];
            let survivors = reject(ctx, c, proj, source, |e| e.1);
            for &k in &survivors {
                let (t, tri) = source[k as usize];
                setup_triangle(
                    ctx,
                    item,
                    (t as usize, tri),
                    proj,
                    clip,
                    vary,
                    c,
                    STRIP_ROWS,
                );
            }
            c.permuted = true;
            survivors
        } else {
            let mesh = &ctx.scene.meshes[ctx.scene.items[item].mesh];
            let source = &mesh.triangles[start..end];
            let survivors = reject(ctx, c, proj, source, |t| *t);
            for &k in &survivors {
                let k = k as usize;
                setup_triangle(
                    ctx,
                    item,
                    (start + k, source[k]),
                    proj,
                    clip,
                    vary,
                    c,
                    STRIP_ROWS,
                );
            }
            survivors
        };
        c.survivors = survivors;
    });
    Ok(split_chunks)
}
