//! Cube maps (SYLLABUS 6): the face by the largest |component| `m` of the direction, then
//! `(s, t) = ½(s′/|m|, t′/|m|) + ½` with `(s′, t′)` from OpenGL's table
//!
//! | face | s′ | t′ |
//! |---|---|---|
//! | +x | −z | −y |
//! | −x | +z | −y |
//! | +y | +x | +z |
//! | −y | +x | −z |
//! | +z | +x | −y |
//! | −z | −x | −y |
//!
//! On a tie of |components| the first axis wins (x before y before z), as Mesa decides.
//!
//! **Pitfall**: a table printed for a division by the *signed* component
//! (+x (z, y), −x (−z, y), +y (x, z), −y (x, −z), +z (−x, y), −z (x, y)) gives OpenGL's `(s, t)`
//! on −x, +y and −z but `(1 − s, 1 − t)`, the face turned by 180°, on +x, −y and +z.

use super::{Filter, Image, Texel, Wrap, filtered, footprint};
use crate::rational::Rational;
use serde::{Deserialize, Serialize};

/// The six faces in OpenGL's order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Face {
    /// +x.
    PosX,
    /// −x.
    NegX,
    /// +y.
    PosY,
    /// −y.
    NegY,
    /// +z.
    PosZ,
    /// −z.
    NegZ,
}

impl Face {
    /// All faces, in OpenGL's order.
    pub const ALL: [Face; 6] = [
        Face::PosX,
        Face::NegX,
        Face::PosY,
        Face::NegY,
        Face::PosZ,
        Face::NegZ,
    ];

    /// `+x`, `-x`, … (ASCII, for the command line's result).
    pub fn name(self) -> &'static str {
        ["+x", "-x", "+y", "-y", "+z", "-z"][self as usize]
    }

    /// `+x`, `−x`, … (with the minus sign, for the views).
    pub fn label(self) -> &'static str {
        ["+x", "−x", "+y", "−y", "+z", "−z"][self as usize]
    }

    /// The axis (0, 1, 2) of the major component.
    pub fn axis(self) -> usize {
        self as usize / 2
    }

    /// Whether the major component is negative.
    pub fn negative(self) -> bool {
        self as usize % 2 == 1
    }

    /// `(s′, t′)` as `(axis, sign)` pairs of the OpenGL table.
    pub fn opengl_entries(self) -> [(usize, i32); 2] {
        match self {
            Face::PosX => [(2, -1), (1, -1)],
            Face::NegX => [(2, 1), (1, -1)],
            Face::PosY => [(0, 1), (2, 1)],
            Face::NegY => [(0, 1), (2, -1)],
            Face::PosZ => [(0, 1), (1, -1)],
            Face::NegZ => [(0, -1), (1, -1)],
        }
    }

    /// `(s′, t′)` of the printed table (meant for a division by the signed component).
    pub fn printed_entries(self) -> [(usize, i32); 2] {
        match self {
            Face::PosX => [(2, 1), (1, 1)],
            Face::NegX => [(2, -1), (1, 1)],
            Face::PosY => [(0, 1), (2, 1)],
            Face::NegY => [(0, 1), (2, -1)],
            Face::PosZ => [(0, -1), (1, 1)],
            Face::NegZ => [(0, 1), (1, 1)],
        }
    }

    /// The face of a direction (by the largest |component|, ties to the first axis).
    pub fn of(d: [f64; 3]) -> Option<Face> {
        let a = d.map(f64::abs);
        if !(a[0] > 0.0 || a[1] > 0.0 || a[2] > 0.0) || d.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let axis = if a[0] >= a[1] && a[0] >= a[2] {
            0
        } else if a[1] >= a[2] {
            1
        } else {
            2
        };
        Some(Face::ALL[2 * axis + usize::from(d[axis] < 0.0)])
    }

    /// The direction (not normalised, |major| = 1) of `(s, t)` on this face, by OpenGL's table.
    pub fn direction(self, s: f64, t: f64) -> [f64; 3] {
        let (sc, tc) = (2.0 * s - 1.0, 2.0 * t - 1.0);
        let mut d = [0.0; 3];
        d[self.axis()] = if self.negative() { -1.0 } else { 1.0 };
        let [(ax_s, sg_s), (ax_t, sg_t)] = self.opengl_entries();
        d[ax_s] = sc * f64::from(sg_s);
        d[ax_t] = tc * f64::from(sg_t);
        d
    }
}

/// Which table maps a direction to `(s, t)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CubeTable {
    /// OpenGL's, divided by `|m|`.
    #[default]
    Opengl,
    /// The printed table, divided by the signed `m` (the pitfall).
    Printed,
}

/// The face and `(s, t)` of a direction in floating point (the renderer's lookup).
#[inline]
pub fn lookup(d: [f64; 3]) -> Option<(Face, f64, f64)> {
    let face = Face::of(d)?;
    let m = d[face.axis()].abs();
    let [(ax_s, sg_s), (ax_t, sg_t)] = face.opengl_entries();
    let s = 0.5 * (f64::from(sg_s) * d[ax_s] / m) + 0.5;
    let t = 0.5 * (f64::from(sg_t) * d[ax_t] / m) + 0.5;
    Some((face, s, t))
}

/// The exact lookup: the face, `m`, `s′`, `t′`, `s`, `t`.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactLookup {
    /// The face.
    pub face: Face,
    /// The major component (signed).
    pub m: Rational,
    /// The divisor: `|m|` (OpenGL) or `m` (printed).
    pub divisor: Rational,
    /// `s′` from the table.
    pub sc: Rational,
    /// `t′` from the table.
    pub tc: Rational,
    /// `s = ½ s′/divisor + ½`.
    pub s: Rational,
    /// `t`.
    pub t: Rational,
}

/// The exact lookup of a direction by `table`; `None` for the zero vector.
pub fn lookup_exact(d: &[Rational; 3], table: CubeTable) -> Option<ExactLookup> {
    let a = d.clone().map(|x| x.abs());
    if a.iter().all(|x| x.signum() == 0) {
        return None;
    }
    let axis = if a[0] >= a[1] && a[0] >= a[2] {
        0
    } else if a[1] >= a[2] {
        1
    } else {
        2
    };
    let face = Face::ALL[2 * axis + usize::from(d[axis].signum() < 0)];
    let m = d[axis].clone();
    let (entries, divisor) = match table {
        CubeTable::Opengl => (face.opengl_entries(), m.abs()),
        CubeTable::Printed => (face.printed_entries(), m.clone()),
    };
    let signed = |(ax, sg): (usize, i32)| {
        if sg < 0 { -&d[ax] } else { d[ax].clone() }
    };
    let (sc, tc) = (signed(entries[0]), signed(entries[1]));
    let half = Rational::new(1, 2).unwrap_or_else(|_| Rational::int(0));
    let st = |c: &Rational| -> Rational {
        let q = c.checked_div(&divisor).unwrap_or_else(|_| Rational::int(0));
        &(&half * &q) + &half
    };
    let (s, t) = (st(&sc), st(&tc));
    Some(ExactLookup {
        face,
        m,
        divisor,
        sc,
        tc,
        s,
        t,
    })
}

/// A cube map: six square images in the order of [`Face::ALL`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CubeMap {
    /// The faces.
    pub faces: Vec<Image>,
}

impl CubeMap {
    /// A cube map of `size × size` texels per face whose texel colours are `f(direction)`
    /// (the direction of the texel centre, |major| = 1).
    pub fn from_fn(size: u32, f: impl Fn([f64; 3]) -> Texel) -> Self {
        let size = size.clamp(1, super::MAX_SIDE);
        let faces = Face::ALL
            .iter()
            .map(|&face| {
                let texels = (0..size)
                    .flat_map(|j| (0..size).map(move |i| (i, j)))
                    .map(|(i, j)| {
                        let s = (f64::from(i) + 0.5) / f64::from(size);
                        let t = (f64::from(j) + 0.5) / f64::from(size);
                        f(face.direction(s, t))
                    })
                    .collect();
                Image {
                    width: size,
                    height: size,
                    texels,
                }
            })
            .collect();
        Self { faces }
    }

    /// The bilinear sample (clamped to each face's edge) in direction `d`, 0–255.
    #[inline]
    pub fn sample(&self, d: [f64; 3]) -> [f64; 4] {
        let Some((face, s, t)) = lookup(d) else {
            return [0.0, 0.0, 0.0, 255.0];
        };
        let Some(img) = self.faces.get(face as usize) else {
            return [0.0, 0.0, 0.0, 255.0];
        };
        let f = footprint(img, s, t, Filter::Bilinear, Wrap::Clamp, Wrap::Clamp);
        filtered(img, &f)
    }

    /// The cube map that shows its own directions: each face tinted by the direction as a
    /// colour (`½d + ½`) with a grid of 8 × 8 cells and a dark border, so that the faces'
    /// orientation and their seams are visible.
    pub fn directions(size: u32) -> Self {
        Self::from_fn(size, |d| {
            let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt().max(1e-12);
            let mut c = d.map(|x| (0.5 * x / len + 0.5) * 255.0);
            let face = Face::of(d).unwrap_or(Face::PosX);
            let [(ax_s, _), (ax_t, _)] = face.opengl_entries();
            let grid = |x: f64| {
                let f = ((x + 1.0) * 4.0).fract();
                !(0.06..=0.94).contains(&f)
            };
            let edge = |x: f64| x.abs() > 0.97;
            if edge(d[ax_s]) || edge(d[ax_t]) {
                c = [40.0, 40.0, 40.0];
            } else if grid(d[ax_s]) || grid(d[ax_t]) {
                c = c.map(|x| x * 0.75);
            }
            [c[0] as f32, c[1] as f32, c[2] as f32, 255.0]
        })
    }

    /// A sky over a checkered ground with a sun, for environment mapping.
    pub fn sky(size: u32) -> Self {
        Self::from_fn(size, |d| {
            let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt().max(1e-12);
            let n = d.map(|x| x / len);
            let sun = [0.45f64, 0.6, -0.66];
            let sl = (sun[0] * sun[0] + sun[1] * sun[1] + sun[2] * sun[2]).sqrt();
            let cos_sun = (n[0] * sun[0] + n[1] * sun[1] + n[2] * sun[2]) / sl;
            let c: [f64; 3] = if cos_sun > 0.995 {
                [255.0, 244.0, 200.0]
            } else if n[1] >= 0.0 {
                let h = n[1].powf(0.6);
                [200.0 - 150.0 * h, 220.0 - 110.0 * h, 245.0 - 25.0 * h]
            } else {
                // The ground plane y = −1 seen from the centre, checkered in squares of ½.
                let k = -1.0 / n[1];
                let (x, z) = (n[0] * k, n[2] * k);
                let dark = ((x * 2.0).floor() + (z * 2.0).floor()).rem_euclid(2.0) < 1.0;
                let fade = (-n[1]).powf(0.4);
                let base = if dark { 70.0 } else { 190.0 };
                let haze = 170.0;
                let v = haze + (base - haze) * fade;
                [v, v * 0.97, v * 0.9]
            };
            [c[0] as f32, c[1] as f32, c[2] as f32, 255.0]
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_face_direction_maps_back_to_its_face_and_coordinates() {
        for face in Face::ALL {
            for (s, t) in [(0.25, 0.75), (0.5, 0.5), (0.9, 0.1)] {
                let d = face.direction(s, t);
                let (f, s2, t2) = lookup(d).expect("a direction");
                assert_eq!(f, face);
                assert!((s2 - s).abs() < 1e-12 && (t2 - t).abs() < 1e-12, "{face:?}");
            }
        }
    }
}
