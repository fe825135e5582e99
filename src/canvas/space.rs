//! A small 3D view for vectors, planes and transformed models: the core's camera (`T_V`, `T_P`)
//! looks at the origin from an orbit, and world points are drawn where the rasteriser would
//! put them. Points behind the eye are not drawn.

use super::{Align, Painter, Palette, Tag, with_alpha};
use cg_core::render::{Camera, Projection};
use glam::{DMat4, DVec3, DVec4};
use tiny_skia::Color;

/// Where the eye is: angles about the y axis and above the x–z plane (radians).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Orbit {
    /// About the y axis (0: the eye on the +z axis).
    pub yaw: f64,
    /// Above the x–z plane, within ±1.5.
    pub pitch: f64,
}

impl Default for Orbit {
    fn default() -> Self {
        Self {
            yaw: 0.65,
            pitch: 0.45,
        }
    }
}

impl Orbit {
    /// Turns the orbit by a drag of `d` points.
    pub fn drag(&mut self, d: egui::Vec2) {
        self.yaw -= f64::from(d.x) * 0.01;
        self.pitch = (self.pitch + f64::from(d.y) * 0.01).clamp(-1.5, 1.5);
    }
}

/// The 3D view of one canvas.
#[derive(Debug, Clone, Copy)]
pub struct Space {
    clip_from_world: DMat4,
    size: [f32; 2],
}

impl Space {
    /// A view of the ball of radius `extent` around the origin filling a canvas of `size`
    /// pixels, from `orbit`; `None` for a degenerate canvas.
    pub fn new(orbit: Orbit, extent: f64, size: [f32; 2]) -> Option<Self> {
        let extent = if extent.is_finite() && extent > 0.0 {
            extent
        } else {
            1.0
        };
        let distance = extent * 4.0;
        let (sy, cy) = orbit.yaw.sin_cos();
        let (sp, cp) = orbit.pitch.sin_cos();
        let camera = Camera {
            eye: DVec3::new(sy * cp, sp, cy * cp) * distance,
            target: DVec3::ZERO,
            up: DVec3::Y,
            projection: Projection::Perspective { fovy: 0.62 },
            near: distance * 0.05,
            far: distance * 4.0,
        };
        let aspect = f64::from(size[0]) / f64::from(size[1].max(1.0));
        let clip_from_world =
            camera.clip_from_view(aspect).ok()? * camera.view_from_world().ok()?;
        (size[0] >= 1.0 && size[1] >= 1.0).then_some(Self {
            clip_from_world,
            size,
        })
    }

    /// A world point on the canvas (pixels), or `None` behind the eye.
    pub fn to_px(&self, p: DVec3) -> Option<[f32; 2]> {
        let c: DVec4 = self.clip_from_world * p.extend(1.0);
        if c.w <= 1e-9 {
            return None;
        }
        let (x, y) = (c.x / c.w, c.y / c.w);
        Some([
            ((x + 1.0) * 0.5 * f64::from(self.size[0])) as f32,
            ((1.0 - y) * 0.5 * f64::from(self.size[1])) as f32,
        ])
    }

    /// The x, y and z axes from −`len` to `len`, labelled at their positive ends.
    pub fn axes(&self, p: &mut Painter, len: f64, pal: &Palette) {
        for (axis, name) in [(DVec3::X, "x"), (DVec3::Y, "y"), (DVec3::Z, "z")] {
            if let (Some(a), Some(b)) = (self.to_px(-axis * len), self.to_px(axis * len)) {
                p.line(a, b, pal.axis, 1.0, None);
                p.text(
                    [b[0] + 6.0 * p.ppp, b[1]],
                    name,
                    12.0,
                    pal.muted,
                    Align::Left,
                );
            }
        }
    }

    /// An arrow from `from` to `to` with a label beside its tip.
    pub fn arrow(
        &self,
        p: &mut Painter,
        (from, to): (DVec3, DVec3),
        color: Color,
        label: &str,
        pal: &Palette,
    ) {
        if let (Some(a), Some(b)) = (self.to_px(from), self.to_px(to)) {
            p.arrow(a, b, color, 2.5);
            if !label.is_empty() {
                let at = [b[0] + 8.0 * p.ppp, b[1] - 8.0 * p.ppp];
                let tag = pal.tag_in(color, 12.0, 0.85);
                super::labels::label_inside(p, at, label, tag, Align::Left);
            }
        }
    }

    /// A filled polygon of world points (at `alpha`) with its outline.
    pub fn polygon(&self, p: &mut Painter, pts: &[DVec3], color: Color, alpha: f32) {
        let px: Option<Vec<[f32; 2]>> = pts.iter().map(|q| self.to_px(*q)).collect();
        if let Some(px) = px {
            p.fill_polygon(&px, with_alpha(color, alpha));
            p.polyline(&px, true, color, 1.2, None);
        }
    }

    /// A dot at a world point with a label.
    pub fn point(&self, p: &mut Painter, at: DVec3, color: Color, tag: Tag, label: &str) {
        if let Some(q) = self.to_px(at) {
            p.disc(q, 4.0, color);
            if !label.is_empty() {
                p.label(
                    [q[0] + 8.0 * p.ppp, q[1] + 10.0 * p.ppp],
                    label,
                    tag,
                    Align::Left,
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_origin_is_in_the_middle_and_behind_the_eye_is_hidden() {
        let s = Space::new(Orbit::default(), 2.0, [400.0, 300.0]).unwrap_or_else(|| panic!());
        let o = s.to_px(DVec3::ZERO).unwrap_or_default();
        assert!(
            (o[0] - 200.0).abs() < 1e-3 && (o[1] - 150.0).abs() < 1e-3,
            "{o:?}"
        );
        // The eye sits at 4·extent along the orbit direction: a point beyond it is hidden.
        let (sy, cy) = 0.65_f64.sin_cos();
        let (sp, cp) = 0.45_f64.sin_cos();
        let behind = DVec3::new(sy * cp, sp, cy * cp) * 9.0;
        assert!(s.to_px(behind).is_none());
        // Up is up on the canvas.
        let up = s.to_px(DVec3::Y).unwrap_or_default();
        assert!(up[1] < o[1]);
        assert!(Space::new(Orbit::default(), 1.0, [0.0, 10.0]).is_none());
    }
}
