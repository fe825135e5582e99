//! Newell's teapot (the Utah teapot, 1975): 32 bicubic Bézier patches over 306 control points,
//! tessellated into a triangle mesh.
//!
//! A patch with control points `P_ij` (row `i`, column `j` of its 4 × 4 grid) is the surface
//! `P(u, v) = Σ_i Σ_j B_i(u) B_j(v) P_ij` with the cubic Bernstein polynomials
//! `B_0 = (1−t)³, B_1 = 3t(1−t)², B_2 = 3t²(1−t), B_3 = t³`. Each patch is sampled on an
//! `n × n` grid of `(u, v)` cells, two triangles per cell; vertices that the patches share
//! along their borders are welded, triangles that collapse at a pole (the lid's knob, the
//! bottom's centre) are dropped, and the vertex normals are the averaged face normals.
//!
//! The data (`core/data/newell_teapot.txt`, see `core/data/README.md`) has z up; the mesh turns it
//! into the renderer's frame with y up, `(x, y, z) ↦ (x, z, −y)`, so the spout points along +x.
//! The teapot is open where Newell left it open: the lid sits loosely in the body, and the
//! handle and spout are tubes pushed into the body.

use super::mesh::{Mesh, MeshError};
use glam::{DVec3, Vec2, Vec3};
use std::collections::HashMap;

/// The data file, compiled in.
const DATA: &str = include_str!("../../data/newell_teapot.txt");

/// The most grid cells per patch side of [`Mesh::teapot`].
pub const MAX_SUBDIVISIONS: u32 = 64;

/// The subdivisions of the built-in teapot scene.
pub const PRESET_SUBDIVISIONS: u32 = 10;

/// Bicubic Bézier patches over shared control points.
#[derive(Debug, Clone, PartialEq)]
pub struct BezierPatches {
    /// The control points, as in the file (z up).
    pub points: Vec<DVec3>,
    /// Each patch: 16 indices into `points`, row by row of the 4 × 4 grid (0-based).
    pub patches: Vec<[usize; 16]>,
}

fn parse_error(message: String) -> MeshError {
    // The teapot's data is compiled in, not read from the user: one text serves both languages.
    MeshError::parse_text("Bezier patches", message)
}

impl BezierPatches {
    /// Parses the classic teapot format: the number of patches, one line of 16 comma-separated
    /// 1-based indices per patch, the number of points, one line `x,y,z` per point. Empty lines
    /// and lines starting with `#` are skipped.
    pub fn parse(text: &str) -> Result<Self, MeshError> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let mut next = |what: &str| {
            lines
                .next()
                .ok_or_else(|| parse_error(format!("the file ends before {what}")))
        };
        let (n, l) = next("the number of patches")?;
        let np = l
            .parse::<usize>()
            .map_err(|_| parse_error(format!("line {n}: expected the number of patches")))?;
        if np == 0 || np > 4096 {
            return Err(parse_error(format!("{np} patches (expected 1–4096)")));
        }
        let mut raw = Vec::with_capacity(np);
        for _ in 0..np {
            let (n, l) = next("all patches")?;
            let idx: Vec<usize> = l
                .split(',')
                .map(|s| s.trim().parse::<usize>())
                .collect::<Result<_, _>>()
                .map_err(|_| parse_error(format!("line {n}: expected 16 indices")))?;
            let Ok(idx) = <[usize; 16]>::try_from(idx) else {
                return Err(parse_error(format!("line {n}: expected 16 indices")));
            };
            raw.push((n, idx));
        }
        let (n, l) = next("the number of points")?;
        let npts = l
            .parse::<usize>()
            .map_err(|_| parse_error(format!("line {n}: expected the number of points")))?;
        if npts > 1 << 20 {
            return Err(MeshError::TooLarge);
        }
        let mut points = Vec::with_capacity(npts);
        for k in 0..npts {
            let (n, l) = next("all points")?;
            let c: Vec<f64> = l
                .split(',')
                .map(|s| s.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| parse_error(format!("line {n}: expected x,y,z")))?;
            let [x, y, z] = c[..] else {
                return Err(parse_error(format!("line {n}: expected x,y,z")));
            };
            let p = DVec3::new(x, y, z);
            if !p.is_finite() {
                return Err(MeshError::NotFinite(k));
            }
            points.push(p);
        }
        let mut patches = Vec::with_capacity(np);
        for (face, (n, idx)) in raw.into_iter().enumerate() {
            let mut zero_based = [0usize; 16];
            for (z, &i) in zero_based.iter_mut().zip(&idx) {
                if i == 0 || i > points.len() {
                    return Err(if i == 0 {
                        parse_error(format!("line {n}: indices start at 1"))
                    } else {
                        MeshError::IndexOutOfRange {
                            face,
                            index: i as u64,
                            count: points.len(),
                        }
                    });
                }
                *z = i - 1;
            }
            patches.push(zero_based);
        }
        Ok(Self { points, patches })
    }

    /// Newell's teapot, from the compiled-in data file.
    pub fn newell_teapot() -> Result<Self, MeshError> {
        Self::parse(DATA)
    }

    /// The 16 control points of patch `k`.
    pub fn control_points(&self, k: usize) -> Option<[DVec3; 16]> {
        let idx = self.patches.get(k)?;
        Some(idx.map(|i| self.points[i]))
    }
}

/// The cubic Bernstein polynomials at `t`.
pub fn bernstein(t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t]
}

/// The point `P(u, v) = Σ_i Σ_j B_i(u) B_j(v) P_ij` of a bicubic patch (row `i` of the grid
/// goes with `u`, column `j` with `v`).
pub fn patch_point(control: &[DVec3; 16], u: f64, v: f64) -> DVec3 {
    let bu = bernstein(u);
    let bv = bernstein(v);
    let mut p = DVec3::ZERO;
    for (i, wu) in bu.iter().enumerate() {
        let mut row = DVec3::ZERO;
        for (j, wv) in bv.iter().enumerate() {
            row += *wv * control[4 * i + j];
        }
        p += *wu * row;
    }
    p
}

/// The data's z-up point in the renderer's y-up frame: `(x, y, z) ↦ (x, z, −y)`, a rotation
/// by −90° about x (it keeps the orientation of the faces).
fn y_up(p: DVec3) -> Vec3 {
    Vec3::new(p.x as f32, p.z as f32, -p.y as f32)
}

/// The patches' grid points and triangles before any mesh is built: the welded positions,
/// per grid point (patch by patch, rows `u`, columns `v`) its welded vertex and `(u, v)`, and
/// the triangles as indices into the grid points, collapsed ones (two corners welded into one
/// vertex) dropped.
struct Tessellation {
    positions: Vec<Vec3>,
    points: Vec<(u32, f64, f64)>,
    triangles: Vec<[usize; 3]>,
}

/// Tessellates every patch into `n × n` grid cells of two triangles each.
fn tessellate(patches: &BezierPatches, n: usize) -> Tessellation {
    let mut positions: Vec<Vec3> = Vec::new();
    let mut weld: HashMap<[i64; 3], u32> = HashMap::new();
    let mut points = Vec::with_capacity(patches.patches.len() * (n + 1) * (n + 1));
    let mut triangles = Vec::with_capacity(patches.patches.len() * 2 * n * n);
    for k in 0..patches.patches.len() {
        let Some(control) = patches.control_points(k) else {
            continue;
        };
        let first = points.len();
        for i in 0..=n {
            for j in 0..=n {
                let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                let p = y_up(patch_point(&control, u, v));
                // Points on a shared border are computed from the same control points with
                // the same weights; the key only absorbs a last-bit difference.
                let key = p.to_array().map(|c| (f64::from(c) * 1e6).round() as i64);
                let id = *weld.entry(key).or_insert_with(|| {
                    positions.push(p);
                    (positions.len() - 1) as u32
                });
                points.push((id, u, v));
            }
        }
        let at = |i: usize, j: usize| first + i * (n + 1) + j;
        for i in 0..n {
            for j in 0..n {
                let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
                for t in [[a, d, c], [a, c, b]] {
                    let w = t.map(|q| points[q].0);
                    if w[0] != w[1] && w[1] != w[2] && w[0] != w[2] {
                        triangles.push(t);
                    }
                }
            }
        }
    }
    Tessellation {
        positions,
        points,
        triangles,
    }
}

impl Mesh {
    /// Tessellates bicubic Bézier patches into a mesh with `subdivisions` (1–64) grid cells per
    /// patch side: shared border vertices are welded, collapsed triangles dropped, normals
    /// averaged from the faces. The triangles are counter-clockwise seen from the side the
    /// teapot's patches face, which is `∂P/∂v × ∂P/∂u` (Newell's patches are oriented with
    /// `∂P/∂u × ∂P/∂v` pointing inwards).
    pub fn from_bezier_patches(
        patches: &BezierPatches,
        subdivisions: u32,
    ) -> Result<Self, MeshError> {
        if !(1..=MAX_SUBDIVISIONS).contains(&subdivisions) {
            return Err(MeshError::BadParameter(
                crate::i18n::Message::new("render.mesh.err.teapot")
                    .arg("max", i64::from(MAX_SUBDIVISIONS))
                    .arg("n", i64::from(subdivisions)),
            ));
        }
        let t = tessellate(patches, subdivisions as usize);
        let triangles = t
            .triangles
            .iter()
            .map(|tri| tri.map(|k| t.points[k].0))
            .collect();
        Self::from_parts(t.positions, triangles, None, None, Vec::new())
    }

    /// [`Mesh::from_bezier_patches`] with texture coordinates: every patch carries the whole
    /// texture, `(s, t) = (v, 1 − u)` of its parameters (the patch's rows run down the
    /// teapot, so `t` grows upwards). Where patches meet, a point has a different `(s, t)` on
    /// each side, so the vertices are not welded there; each copy keeps the normal of the
    /// welded mesh, so the shading is the welded mesh's (no seams of light), and the
    /// positions and triangles are the same, patch by patch.
    pub fn from_bezier_patches_textured(
        patches: &BezierPatches,
        subdivisions: u32,
    ) -> Result<Self, MeshError> {
        let welded = Self::from_bezier_patches(patches, subdivisions)?;
        // The same tessellation, its points not welded: one vertex per patch grid point.
        let t = tessellate(patches, subdivisions as usize);
        let positions = t
            .points
            .iter()
            .map(|p| welded.positions[p.0 as usize])
            .collect();
        let normals = t
            .points
            .iter()
            .map(|p| welded.normals[p.0 as usize])
            .collect();
        let uvs = t
            .points
            .iter()
            .map(|p| Vec2::new(p.2 as f32, (1.0 - p.1) as f32))
            .collect();
        let triangles = t
            .triangles
            .iter()
            .map(|tri| tri.map(|k| k as u32))
            .collect();
        let mut mesh = Self::from_parts(positions, triangles, None, None, Vec::new())?;
        // The welded normals, as they are (not normalised again: the same bits).
        mesh.normals = normals;
        mesh.uvs = uvs;
        Ok(mesh)
    }

    /// [`Mesh::teapot`] with texture coordinates per patch
    /// ([`Mesh::from_bezier_patches_textured`]).
    pub fn teapot_textured(subdivisions: u32) -> Result<Self, MeshError> {
        Self::from_bezier_patches_textured(&BezierPatches::newell_teapot()?, subdivisions)
    }

    /// Newell's teapot with `subdivisions` (1–64) grid cells per patch side:
    /// `32·2n² − 8n` triangles (the eight patches of the lid's knob and of the bottom meet
    /// in a pole, where `n` triangles each collapse). Y up, spout along +x, the bottom at
    /// `y = 0`, the knob's top at `y = 3.15`.
    pub fn teapot(subdivisions: u32) -> Result<Self, MeshError> {
        Self::from_bezier_patches(&BezierPatches::newell_teapot()?, subdivisions)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::mesh::face_normal;

    #[test]
    fn data_has_32_patches_over_306_points() {
        let p = BezierPatches::newell_teapot().unwrap();
        assert_eq!(p.patches.len(), 32);
        assert_eq!(p.points.len(), 306);
        // The rim's first corner and the bottom's pole, as in Newell's table.
        assert_eq!(p.points[0], DVec3::new(1.4, 0.0, 2.4));
        assert_eq!(p.points[269], DVec3::ZERO);
        assert_eq!(p.patches[28][..4], [269; 4]);
    }

    #[test]
    fn bernstein_is_a_partition_of_unity_and_interpolates_corners() {
        for k in 0..=10 {
            let t = f64::from(k) / 10.0;
            assert!((bernstein(t).iter().sum::<f64>() - 1.0).abs() < 1e-15);
        }
        let c: [DVec3; 16] = std::array::from_fn(|k| DVec3::new(k as f64, (k * k) as f64, 1.0));
        assert_eq!(patch_point(&c, 0.0, 0.0), c[0]);
        assert_eq!(patch_point(&c, 0.0, 1.0), c[3]);
        assert_eq!(patch_point(&c, 1.0, 0.0), c[12]);
        assert_eq!(patch_point(&c, 1.0, 1.0), c[15]);
        // At (½, ½) every weight is B_i(½)·B_j(½) with B(½) = (1, 3, 3, 1)/8.
        let w = [1.0, 3.0, 3.0, 1.0];
        let mut expect = DVec3::ZERO;
        for i in 0..4 {
            for j in 0..4 {
                expect += w[i] * w[j] / 64.0 * c[4 * i + j];
            }
        }
        assert!(patch_point(&c, 0.5, 0.5).abs_diff_eq(expect, 1e-12));
    }

    fn edge_uses(mesh: &Mesh) -> HashMap<(u32, u32), usize> {
        let mut uses = HashMap::new();
        for t in &mesh.triangles {
            for e in 0..3 {
                let (a, b) = (t[e], t[(e + 1) % 3]);
                *uses.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        uses
    }

    #[test]
    fn counts_and_open_borders() {
        // With n = 1 the two halves of the spout and of the handle are one quad each and
        // coincide; from n = 2 on the tubes are tubes.
        assert_eq!(Mesh::teapot(1).unwrap().triangles.len(), 64 - 8);
        for n in [2u32, 4, 8] {
            let m = Mesh::teapot(n).unwrap();
            let n = n as usize;
            assert_eq!(m.triangles.len(), 32 * 2 * n * n - 8 * n, "n = {n}");
            let uses = edge_uses(&m);
            // No edge is shared by more than two triangles.
            let over: Vec<_> = uses
                .iter()
                .filter(|(_, u)| **u > 2)
                .map(|(e, u)| (m.positions[e.0 as usize], m.positions[e.1 as usize], *u))
                .collect();
            assert!(over.is_empty(), "n = {n}: {over:?}");
            // Open borders: the body's opening (4 patches), the lid's lower edge (4), both ends
            // of the handle (2 + 2) and of the spout (2 + 2), n edges per patch side.
            let border = uses.values().filter(|&&u| u == 1).count();
            assert_eq!(border, 16 * n, "n = {n}");
        }
    }

    #[test]
    fn faces_point_outwards() {
        let m = Mesh::teapot(8).unwrap();
        let mut outward = 0;
        let mut body = 0;
        for t in &m.triangles {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            let g = (a + b + c) / 3.0;
            // The body between the bottom and the rim, away from handle and spout.
            if g.x.abs() > 1.2 || !(0.2..2.3).contains(&g.y) {
                continue;
            }
            let Some(n) = face_normal(a, b, c) else {
                continue;
            };
            body += 1;
            if n.dot(Vec3::new(g.x, 0.0, g.z)) > 0.0 {
                outward += 1;
            }
        }
        assert!(body > 200);
        assert_eq!(outward, body);
        // The knob's top faces up, the bottom faces down.
        let top = m
            .positions
            .iter()
            .position(|p| p.abs_diff_eq(Vec3::new(0.0, 3.15, 0.0), 1e-6))
            .unwrap();
        assert!(m.normals[top].abs_diff_eq(Vec3::Y, 1e-3));
        let bottom = m.positions.iter().position(|p| *p == Vec3::ZERO).unwrap();
        assert!(m.normals[bottom].abs_diff_eq(-Vec3::Y, 1e-3));
    }

    /// The textured teapot is the welded one triangle by triangle (positions and normals),
    /// with each patch's (s, t) spanning [0, 1]² and no triangle stretched across a seam; an
    /// untextured picture of it has the welded teapot's exact bits.
    #[test]
    fn textured_teapot_is_the_welded_one_with_patch_coordinates() {
        use crate::render::{Camera, Framebuffer, Light, RenderSettings, Renderer, Scene, Workers};
        let n = 6;
        let welded = Mesh::teapot(n).unwrap();
        let tex = Mesh::teapot_textured(n).unwrap();
        assert_eq!(tex.triangles.len(), welded.triangles.len());
        assert_eq!(tex.uvs.len(), tex.positions.len());
        assert_eq!(tex.positions.len(), 32 * (n as usize + 1).pow(2));
        for (a, b) in tex.triangles.iter().zip(&welded.triangles) {
            for k in 0..3 {
                let (ta, wb) = (a[k] as usize, b[k] as usize);
                assert_eq!(tex.positions[ta], welded.positions[wb]);
                assert_eq!(
                    tex.normals[ta].to_array().map(f32::to_bits),
                    welded.normals[wb].to_array().map(f32::to_bits)
                );
            }
            let uv = a.map(|i| tex.uvs[i as usize]);
            for (p, q) in [(0, 1), (1, 2), (0, 2)] {
                let d = (uv[p] - uv[q]).abs();
                assert!(d.max_element() <= 1.0 / n as f32 + 1e-6, "{uv:?}");
            }
        }
        assert!(
            tex.uvs
                .iter()
                .all(|t| (0.0..=1.0).contains(&t.x) && (0.0..=1.0).contains(&t.y))
        );
        let camera = Camera {
            eye: glam::DVec3::new(4.0, 5.0, 7.0),
            target: glam::DVec3::new(0.0, 1.4, 0.0),
            ..Camera::default()
        };
        let draw = |m: &Mesh| {
            let mut fb = Framebuffer::new(64, 48).unwrap();
            let scene = Scene::single(
                m.clone(),
                glam::DMat4::IDENTITY,
                Light::white_point(Vec3::new(3.0, 6.0, 4.0)),
            );
            Renderer::new(Workers::new(1))
                .render(&scene, &camera, &RenderSettings::default(), &mut fb)
                .unwrap();
            fb.colour
        };
        let (a, b) = (draw(&welded), draw(&tex));
        assert!(a.chunks(4).filter(|p| p[0] != a[0]).count() > 500);
        assert_eq!(a, b);
    }

    #[test]
    fn mirror_symmetric_about_the_spout_plane() {
        let m = Mesh::teapot(6).unwrap();
        let key = |p: Vec3| p.to_array().map(|c| (f64::from(c) * 1e5).round() as i64);
        let all: std::collections::HashSet<_> = m.positions.iter().map(|p| key(*p)).collect();
        for p in &m.positions {
            assert!(
                all.contains(&key(Vec3::new(p.x, p.y, -p.z))),
                "no mirror image of {p}"
            );
        }
    }

    /// Bounds against `scripts/teapot_bounds.py`, which evaluates the patches with
    /// de Casteljau's algorithm: the grid vertices for n = 8 and 16, and the surface itself
    /// (spout tip x = 3.4340751255) approached with n = 64.
    #[test]
    fn bounds_match_the_reference() {
        let close = |a: Vec3, b: [f64; 3], tol: f64| {
            a.to_array()
                .iter()
                .zip(b)
                .all(|(x, y)| (f64::from(*x) - y).abs() < tol)
        };
        for (n, x_max) in [(8, 3.433_154_296_875), (16, 3.433_514_404_296_875)] {
            let (lo, hi) = Mesh::teapot(n).unwrap().bounds();
            assert!(close(lo, [-3.0, 0.0, -2.0], 1e-6), "n = {n}: {lo}");
            assert!(close(hi, [x_max, 3.15, 2.0], 1e-6), "n = {n}: {hi}");
        }
        let (_, hi) = Mesh::teapot(64).unwrap().bounds();
        assert!((f64::from(hi.x) - 3.434_075_125_5).abs() < 5e-5, "{hi}");
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(matches!(Mesh::teapot(0), Err(MeshError::BadParameter(_))));
        assert!(matches!(Mesh::teapot(65), Err(MeshError::BadParameter(_))));
        assert!(BezierPatches::parse("").is_err());
        assert!(BezierPatches::parse("1\n1,2,3\n1\n0,0,0\n").is_err());
        let one = "1\n1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,2\n1\n0,0,0\n";
        assert!(matches!(
            BezierPatches::parse(one),
            Err(MeshError::IndexOutOfRange { index: 2, .. })
        ));
        let zero = "1\n0,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1\n1\n0,0,0\n";
        assert!(BezierPatches::parse(zero).is_err());
        let nan = "1\n1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1\n1\nnan,0,0\n";
        assert_eq!(BezierPatches::parse(nan), Err(MeshError::NotFinite(0)));
        // A flat patch: 2n² triangles on the unit square, none collapsed.
        let mut text = String::from("1\n1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16\n16\n");
        for i in 0..4 {
            for j in 0..4 {
                let (x, y) = (f64::from(i) / 3.0, f64::from(j) / 3.0);
                std::fmt::Write::write_fmt(&mut text, format_args!("{x},{y},0\n")).unwrap();
            }
        }
        let p = BezierPatches::parse(&text).unwrap();
        let m = Mesh::from_bezier_patches(&p, 3).unwrap();
        assert_eq!(m.triangles.len(), 18);
        assert_eq!(m.positions.len(), 16);
    }
}
