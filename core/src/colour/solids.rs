//! The colour solids as meshes with vertex colours: the RGB cube with a corner cut out, the HLS
//! double cone and the HSV cone, each optionally with a wedge cut out so the plane of one hue
//! shows.
//!
//! Coordinates: the cube is `[−1,1]³` with `RGB = (p + 1)/2`. The cones stand on the y axis
//! (`y = 2L − 1` or `y = 2V − 1`) with the hue as the angle around it, `p = (r·cos H, y,
//! −r·sin H)`: seen from above (+y) the hues run counter-clockwise, red at +x. The radius is the
//! chroma: `r = S·(1 − |2L − 1|)` for HLS, `r = S·V` for HSV. Every face of these solids is a
//! plane on which the colour is an affine function of the position (the sides of the cones only
//! between the corners of the hue function at multiples of 60°, which are always vertices), so
//! interpolating the vertex colours reproduces the model's colours.

use crate::render::mesh::{Mesh, MeshError, face_normal};
use glam::Vec3;

/// The wedge removed by a cut, in degrees: from the hue `H` counter-clockwise to `H + 90°`.
pub const CUT_SPAN: f32 = 90.0;

/// The pure hue `h` (degrees, any real) as RGB: HLS `(h, 0.5, 1)`, HSV `(h, 1, 1)`.
pub fn hue_rgb(h: f32) -> Vec3 {
    let h = h.rem_euclid(360.0) / 60.0;
    let f = |n: f32| {
        // The distance to the channel's centre on the hexagon, 0..3 sectors.
        let k = (n + h).rem_euclid(6.0);
        1.0 - (k.min(4.0 - k).clamp(0.0, 1.0))
    };
    Vec3::new(f(5.0), f(3.0), f(1.0))
}

/// The point at hue `h` (degrees), radius `r` and height `y`.
pub fn hue_point(h: f32, r: f32, y: f32) -> Vec3 {
    let a = h.to_radians();
    Vec3::new(r * a.cos(), y, -r * a.sin())
}

/// The position of HLS `(h°, l, s)` in [`Mesh::hls_double_cone`].
pub fn hls_position(h: f32, l: f32, s: f32) -> Vec3 {
    hue_point(h, s * (1.0 - (2.0 * l - 1.0).abs()), 2.0 * l - 1.0)
}

/// The position of HSV `(h°, s, v)` in [`Mesh::hsv_cone`].
pub fn hsv_position(h: f32, s: f32, v: f32) -> Vec3 {
    hue_point(h, s * v, 2.0 * v - 1.0)
}

/// The rim angles of a full turn (`cut = None`, the last angle left out because it closes onto
/// the first) or of the arc that a cut at `H` leaves, `H + 90° … H + 360°`: at most `360/segments`
/// apart, and every multiple of 60° in between included.
fn rim_angles(segments: u32, cut: Option<f32>) -> Vec<f32> {
    let step = 360.0 / segments as f32;
    let (start, end) = match cut {
        Some(h) => {
            let h = h.rem_euclid(360.0);
            (h + CUT_SPAN, h + 360.0)
        }
        None => (0.0, 360.0),
    };
    let mut breaks = vec![start];
    let mut k = (start / 60.0).floor() + 1.0;
    while k * 60.0 < end - 1e-3 {
        if k * 60.0 > start + 1e-3 {
            breaks.push(k * 60.0);
        }
        k += 1.0;
    }
    breaks.push(end);
    let mut out = Vec::new();
    for w in breaks.windows(2) {
        let n = ((w[1] - w[0]) / step).ceil().max(1.0) as u32;
        for i in 0..n {
            out.push(w[0] + (w[1] - w[0]) * i as f32 / n as f32);
        }
    }
    if cut.is_some() {
        out.push(end);
    }
    out
}

fn check(segments: u32, cut: Option<f32>) -> Result<(), MeshError> {
    if !(6..=720).contains(&segments) {
        return Err(MeshError::BadParameter(crate::i18n::Message::new(
            "render.mesh.err.cone",
        )));
    }
    if cut.is_some_and(|h| !h.is_finite()) {
        return Err(MeshError::BadParameter(crate::i18n::Message::new(
            "render.mesh.err.cut_hue",
        )));
    }
    Ok(())
}

/// Collects triangles, turning each so its normal points along the given outward direction.
struct Builder {
    positions: Vec<Vec3>,
    colours: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
}

impl Builder {
    fn new() -> Self {
        Self {
            positions: Vec::new(),
            colours: Vec::new(),
            triangles: Vec::new(),
        }
    }

    fn vertex(&mut self, p: Vec3, colour: Vec3) -> u32 {
        self.positions.push(p);
        self.colours.push(colour);
        (self.positions.len() - 1) as u32
    }

    /// The vertex at `p`, shared with an earlier one at exactly the same place.
    fn shared(&mut self, p: Vec3, colour: Vec3) -> u32 {
        match self.positions.iter().position(|q| *q == p) {
            Some(i) => i as u32,
            None => self.vertex(p, colour),
        }
    }

    /// Adds the triangle, counter-clockwise seen from the side `outward` points to; a
    /// degenerate triangle is left out.
    fn triangle(&mut self, t: [u32; 3], outward: Vec3) {
        let [a, b, c] = t.map(|i| self.positions[i as usize]);
        let Some(n) = face_normal(a, b, c) else {
            return;
        };
        self.triangles.push(if n.dot(outward) >= 0.0 {
            t
        } else {
            [t[0], t[2], t[1]]
        });
    }

    fn finish(self) -> Result<Mesh, MeshError> {
        let mut mesh = Mesh::from_parts(self.positions, self.triangles, None, None, Vec::new())?;
        mesh.colours = self.colours;
        Ok(mesh)
    }
}

/// The radial direction of a triangle's centroid (outward for the sides of a cone).
fn radial(b: &Builder, t: [u32; 3]) -> Vec3 {
    let g = t
        .iter()
        .map(|&i| b.positions[i as usize])
        .fold(Vec3::ZERO, |s, p| s + p);
    Vec3::new(g.x, 0.0, g.z)
}

impl Mesh {
    /// The HLS double cone (Foley): black at the bottom apex `(0, −1, 0)`, white at the top
    /// `(0, 1, 0)`, the pure hues on the rim at `y = 0` (L = 0.5), S = 1 on the surface.
    /// `segments` (6–720) sets the rim's resolution; `cut = Some(H)` removes the wedge from hue
    /// `H` to `H + 90°`, so the triangle black–white–hue of `H` (every HLS colour of that hue)
    /// is a face.
    pub fn hls_double_cone(segments: u32, cut: Option<f32>) -> Result<Self, MeshError> {
        check(segments, cut)?;
        let angles = rim_angles(segments, cut);
        let mut b = Builder::new();
        let bottom = b.vertex(Vec3::new(0.0, -1.0, 0.0), Vec3::ZERO);
        let top = b.vertex(Vec3::new(0.0, 1.0, 0.0), Vec3::ONE);
        let rim: Vec<u32> = angles
            .iter()
            .map(|&h| b.vertex(hue_point(h, 1.0, 0.0), hue_rgb(h)))
            .collect();
        let n = rim.len();
        let edges = if cut.is_some() { n - 1 } else { n };
        for i in 0..edges {
            let (r0, r1) = (rim[i], rim[(i + 1) % n]);
            for apex in [bottom, top] {
                let t = [apex, r0, r1];
                let out = radial(&b, t);
                b.triangle(t, out);
            }
        }
        if let Some(h) = cut {
            let mid = hue_point(h + CUT_SPAN / 2.0, 1.0, 0.0);
            for r in [rim[0], rim[n - 1]] {
                b.triangle([bottom, top, r], mid);
            }
        }
        b.finish()
    }

    /// The HSV cone: black at the apex `(0, −1, 0)`, the top disc at `y = 1` (V = 1) with white
    /// in its centre and the pure hues on its rim. `segments` and `cut` as for
    /// [`Mesh::hls_double_cone`]; a cut shows the triangle black–white–hue of `H`.
    pub fn hsv_cone(segments: u32, cut: Option<f32>) -> Result<Self, MeshError> {
        check(segments, cut)?;
        let angles = rim_angles(segments, cut);
        let mut b = Builder::new();
        let apex = b.vertex(Vec3::new(0.0, -1.0, 0.0), Vec3::ZERO);
        let centre = b.vertex(Vec3::new(0.0, 1.0, 0.0), Vec3::ONE);
        let rim: Vec<u32> = angles
            .iter()
            .map(|&h| b.vertex(hue_point(h, 1.0, 1.0), hue_rgb(h)))
            .collect();
        let n = rim.len();
        let edges = if cut.is_some() { n - 1 } else { n };
        for i in 0..edges {
            let (r0, r1) = (rim[i], rim[(i + 1) % n]);
            let side = [apex, r0, r1];
            let out = radial(&b, side);
            b.triangle(side, out);
            b.triangle([centre, r0, r1], Vec3::Y);
        }
        if let Some(h) = cut {
            let mid = hue_point(h + CUT_SPAN / 2.0, 1.0, 0.0);
            for r in [rim[0], rim[n - 1]] {
                b.triangle([apex, centre, r], mid);
            }
        }
        b.finish()
    }

    /// The RGB cube `[−1,1]³` (colours `(p + 1)/2`) with the box from the colour `corner`
    /// (RGB in [0, 1]) to white cut out, so `corner` is the inner corner of the notch, seen from
    /// the white side. With a channel of 1 nothing is cut, nor for black (the box would be the
    /// whole cube). Faces are split on the grid of the corner's coordinates, so neighbouring
    /// faces share their vertices (no T-junctions).
    pub fn rgb_cube_cut(corner: Vec3) -> Result<Self, MeshError> {
        if !corner.is_finite() {
            return Err(MeshError::BadParameter(crate::i18n::Message::new(
                "render.mesh.err.cut_corner",
            )));
        }
        let q = (corner.clamp(Vec3::ZERO, Vec3::ONE)) * 2.0 - Vec3::ONE;
        let removed = q.max_element() < 1.0 && q != Vec3::NEG_ONE;
        let mut b = Builder::new();
        let mut quad = |axis: usize, at: f32, u: [f32; 2], v: [f32; 2], sign: f32| {
            if u[0] >= u[1] || v[0] >= v[1] {
                return;
            }
            let (ua, va) = ((axis + 1) % 3, (axis + 2) % 3);
            let corner_at = |s: f32, t: f32| {
                let mut p = Vec3::ZERO;
                p[axis] = at;
                p[ua] = s;
                p[va] = t;
                p
            };
            let ids = [(u[0], v[0]), (u[1], v[0]), (u[1], v[1]), (u[0], v[1])].map(|(s, t)| {
                let p = corner_at(s, t);
                b.shared(p, (p + Vec3::ONE) * 0.5)
            });
            let mut out = Vec3::ZERO;
            out[axis] = sign;
            b.triangle([ids[0], ids[1], ids[2]], out);
            b.triangle([ids[0], ids[2], ids[3]], out);
        };
        for axis in 0..3 {
            let (ua, va) = ((axis + 1) % 3, (axis + 2) % 3);
            let (qu, qv) = (q[ua], q[va]);
            let cells = [
                ([-1.0, qu], [-1.0, qv], false),
                ([qu, 1.0], [-1.0, qv], false),
                ([-1.0, qu], [qv, 1.0], false),
                ([qu, 1.0], [qv, 1.0], true),
            ];
            // A channel of 0 lets the notch run through the whole cube.
            let through = q[axis] <= -1.0;
            for (u, v, in_notch) in cells {
                if !(removed && in_notch && through) {
                    quad(axis, -1.0, u, v, -1.0);
                }
                if !(removed && in_notch) {
                    quad(axis, 1.0, u, v, 1.0);
                }
            }
            if removed && !through {
                quad(axis, q[axis], [qu, 1.0], [qv, 1.0], 1.0);
            }
        }
        b.finish()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::colour::{ColourInput, Model, convert_value};
    use std::collections::HashMap;

    /// Every edge is used once in each direction: the surface is closed and consistently
    /// oriented.
    fn assert_closed(m: &Mesh) {
        let mut count: HashMap<(u32, u32), i32> = HashMap::new();
        for t in &m.triangles {
            for k in 0..3 {
                *count.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            }
        }
        for (&(a, b), &c) in &count {
            assert_eq!(c, 1, "edge {a}→{b} used {c} times");
            assert_eq!(count.get(&(b, a)), Some(&1), "edge {a}→{b} has no twin");
        }
    }

    /// The signed volume by the divergence theorem (positive when the faces point outward).
    fn volume(m: &Mesh) -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize].as_dvec3());
                a.dot(b.cross(c)) / 6.0
            })
            .sum()
    }

    /// The colour of a model at its values, through the traced conversion of the colour module.
    fn rgb_of(model: Model, value: [f64; 3]) -> Vec3 {
        let v = convert_value(&ColourInput {
            from: model,
            to: Model::Rgb,
            value: value.to_vec(),
            ..ColourInput::default()
        })
        .unwrap();
        Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32)
    }

    fn hue_of(p: Vec3) -> f64 {
        f64::from((-p.z).atan2(p.x).to_degrees()).rem_euclid(360.0) % 360.0
    }

    #[test]
    fn hue_function_matches_the_conversions() {
        for k in 0..72 {
            let h = k as f32 * 5.0;
            let want = rgb_of(Model::Hls, [f64::from(h), 0.5, 1.0]);
            assert!(hue_rgb(h).abs_diff_eq(want, 1e-6), "{h}: {:?}", hue_rgb(h));
        }
        assert_eq!(hue_rgb(0.0), Vec3::X);
        assert_eq!(hue_rgb(120.0), Vec3::Y);
        assert_eq!(hue_rgb(240.0), Vec3::Z);
        assert!(hue_rgb(-20.0).abs_diff_eq(hue_rgb(340.0), 1e-6));
    }

    #[test]
    fn hls_cone_colours_are_the_hls_colours() {
        for cut in [None, Some(340.0), Some(0.0), Some(95.5)] {
            let m = Mesh::hls_double_cone(48, cut).unwrap();
            assert_closed(&m);
            for (p, c) in m.positions.iter().zip(&m.colours) {
                let l = f64::from(p.y + 1.0) / 2.0;
                let r = f64::from(Vec3::new(p.x, 0.0, p.z).length());
                let width = 1.0 - (2.0 * l - 1.0).abs();
                let s = if width > 0.0 { r / width } else { 0.0 };
                let want = rgb_of(Model::Hls, [hue_of(*p), l, s]);
                assert!(c.abs_diff_eq(want, 1e-5), "{p:?}: {c:?} vs {want:?}");
            }
            // Two cones of height 1 over the rim polygon (a quarter less with the wedge cut).
            let full = 2.0 / 3.0 * std::f64::consts::PI;
            let want = if cut.is_some() { 0.75 * full } else { full };
            let v = volume(&m);
            assert!(
                v > 0.0 && (v - want).abs() < 0.01 * want,
                "volume {v} vs {want}"
            );
        }
        // The cut at H = 340° leaves the plane of that hue: the rim vertex at 340°.
        let m = Mesh::hls_double_cone(48, Some(340.0)).unwrap();
        let at = hue_point(340.0, 1.0, 0.0);
        let rim = m.positions.iter().position(|p| p.abs_diff_eq(at, 1e-5));
        assert!(rim.is_some_and(|i| m.colours[i].abs_diff_eq(hue_rgb(340.0), 1e-6)));
    }

    #[test]
    fn hsv_cone_colours_are_the_hsv_colours() {
        for cut in [None, Some(150.0), Some(359.0)] {
            let m = Mesh::hsv_cone(36, cut).unwrap();
            assert_closed(&m);
            for (p, c) in m.positions.iter().zip(&m.colours) {
                let v = f64::from(p.y + 1.0) / 2.0;
                let r = f64::from(Vec3::new(p.x, 0.0, p.z).length());
                let s = if v > 0.0 { r / v } else { 0.0 };
                let want = rgb_of(Model::Hsv, [hue_of(*p), s, v]);
                assert!(c.abs_diff_eq(want, 1e-5), "{p:?}: {c:?} vs {want:?}");
            }
            let full = 2.0 / 3.0 * std::f64::consts::PI;
            let want = if cut.is_some() { 0.75 * full } else { full };
            let v = volume(&m);
            assert!(
                v > 0.0 && (v - want).abs() < 0.01 * want,
                "volume {v} vs {want}"
            );
        }
    }

    #[test]
    fn rim_includes_the_corners_of_the_hue_function() {
        let a = rim_angles(8, Some(10.0));
        assert!((a[0] - 100.0).abs() < 1e-4 && (a[a.len() - 1] - 370.0).abs() < 1e-4);
        for k in [120.0, 180.0, 240.0, 300.0, 360.0] {
            assert!(
                a.iter().any(|x| (x - k).abs() < 1e-4),
                "{k} missing in {a:?}"
            );
        }
        assert!(
            a.windows(2)
                .all(|w| w[1] > w[0] && w[1] - w[0] <= 45.0 + 1e-3)
        );
        let full = rim_angles(12, None);
        assert_eq!(full.len(), 12);
        assert!(Mesh::hsv_cone(3, None).is_err());
        assert!(Mesh::hls_double_cone(48, Some(f32::NAN)).is_err());
    }

    #[test]
    fn cube_with_a_corner_cut_out() {
        for corner in [
            Vec3::new(0.8, 0.2, 0.4),
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(0.5, 0.5, 0.5),
            Vec3::new(1.0, 0.3, 0.3),
            Vec3::new(0.0, 0.5, 0.5),
            Vec3::new(0.0, 0.0, 0.5),
            Vec3::ONE,
        ] {
            let m = Mesh::rgb_cube_cut(corner).unwrap();
            assert_closed(&m);
            let q = corner * 2.0 - Vec3::ONE;
            let notch = f64::from((1.0 - q.x) * (1.0 - q.y) * (1.0 - q.z));
            let want = if corner.max_element() < 1.0 && corner != Vec3::ZERO {
                8.0 - notch
            } else {
                8.0
            };
            assert!(
                (volume(&m) - want).abs() < 1e-5,
                "{corner:?}: {}",
                volume(&m)
            );
            for (p, c) in m.positions.iter().zip(&m.colours) {
                assert!(c.abs_diff_eq((*p + Vec3::ONE) * 0.5, 1e-6));
            }
            // The corner is a vertex of the notch.
            if corner.max_element() < 1.0 {
                assert!(m.positions.iter().any(|p| p.abs_diff_eq(q, 1e-6)));
            }
        }
        // Nothing cut: the 6 faces as 2 triangles each (cells of zero size left out).
        assert_eq!(Mesh::rgb_cube_cut(Vec3::ONE).unwrap().triangles.len(), 12);
        assert_eq!(Mesh::rgb_cube_cut(Vec3::ZERO).unwrap().triangles.len(), 12);
        assert!(Mesh::rgb_cube_cut(Vec3::splat(f32::NAN)).is_err());
    }
}
