//! The resolution of a 3D view while its camera moves.
//!
//! Interactive viewports draw a moving view at a reduced resolution and the full one when it
//! stops. Here the scale follows from the cost of the last full-resolution frame (the core
//! render and the overlay) so that a moving frame takes about the view's budget, in steps of
//! 1/8 from 1/4 to 1, and steps down while moving if the frames still take longer. The
//! pipeline view and the colour solids use it; the hover text of each says which resolution
//! is shown ([`resolution_text`]).

use cg_core::Lang;

/// The scale of a view's moving frames.
#[derive(Debug, Clone, Copy)]
pub struct Motion {
    /// The fraction of the full width and height rendered while moving.
    scale: f32,
    /// What one moving frame of the view may take, in seconds.
    budget: f64,
}

impl Default for Motion {
    fn default() -> Self {
        Self::new(Self::BUDGET)
    }
}

impl Motion {
    /// What the core render and the overlay of one moving frame may take: painting the window
    /// in software takes about a frame of its own on the course's machines.
    pub const BUDGET: f64 = 0.008;
    /// The smallest scale.
    const MIN_SCALE: f32 = 0.25;

    /// Full resolution until a frame was measured; moving frames of `budget` seconds (views
    /// drawn side by side share [`Motion::BUDGET`]).
    pub fn new(budget: f64) -> Self {
        Self { scale: 1.0, budget }
    }

    /// The fraction of the width and height drawn while moving.
    pub fn scale(self) -> f32 {
        self.scale
    }

    /// The size rendered while moving, for a view of `full` pixels.
    pub fn size(self, full: [u32; 2]) -> [u32; 2] {
        full.map(|n| ((n as f32 * self.scale).round() as u32).clamp(1, n))
    }

    /// Notes a frame (core render and overlay) of `seconds`: a full-resolution frame sets
    /// the scale of the next motion to `√(budget / seconds)` (the cost is about proportional
    /// to the pixels); a moving frame over 1.5 × the budget steps the scale down by 1/8.
    pub fn note(&mut self, seconds: f64, moving: bool) {
        let quantised = |s: f64| ((s * 8.0).floor() / 8.0).clamp(f64::from(Self::MIN_SCALE), 1.0);
        if !moving {
            if seconds > 0.0 {
                self.scale = quantised((self.budget / seconds).sqrt()) as f32;
            }
        } else if seconds > 1.5 * self.budget {
            self.scale = (self.scale - 0.125).max(Self::MIN_SCALE);
        }
    }
}

/// The hover text's part on the resolution: `full resolution`, or `reduced while the camera
/// moves (full: W × H px)` when the image shown was drawn smaller than `full`.
pub fn resolution_text(reduced_from: Option<[u32; 2]>, lang: Lang) -> String {
    match reduced_from {
        Some([fw, fh]) => format!(
            "{} ({} {fw} × {fh} px)",
            lang.pick(
                "reduced while the camera moves",
                "verkleinert, solange sich die Kamera bewegt"
            ),
            lang.pick("full:", "voll:"),
        ),
        None => lang.pick("full resolution", "volle Auflösung").to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // The scales are multiples of 1/8, exact in f32.
    #[allow(clippy::float_cmp)]
    #[test]
    fn motion_scale_keeps_a_moving_frame_near_the_budget() {
        let mut m = Motion::default();
        assert_eq!(m.size([1000, 500]), [1000, 500]);
        // A full frame of 30 ms: √(8/30) = 0.516, so half the width and height (a quarter of
        // the pixels, 7.5 ms).
        m.note(0.030, false);
        assert_eq!(m.scale, 0.5);
        assert_eq!(m.size([1000, 501]), [500, 251]);
        // Within budget: full resolution while moving too.
        m.note(0.005, false);
        assert_eq!(m.scale, 1.0);
        // √(8/20) = 0.632: down to the step 5/8.
        m.note(0.020, false);
        assert_eq!(m.scale, 0.625);
        // A moving frame over 1.5 × the budget steps down by 1/8; one within it keeps the scale.
        m.note(0.013, true);
        assert_eq!(m.scale, 0.5);
        m.note(0.011, true);
        assert_eq!(m.scale, 0.5);
        // Never below a quarter, never a size of 0.
        m.note(10.0, false);
        assert_eq!(m.scale, 0.25);
        m.note(10.0, true);
        assert_eq!(m.scale, 0.25);
        assert_eq!(m.size([2, 3]), [1, 1]);
    }

    #[allow(clippy::float_cmp)]
    #[test]
    fn a_smaller_budget_gives_a_smaller_scale() {
        // Two views side by side, 4 ms each: a full frame of 16 ms gives √(4/16) = 1/2.
        let mut m = Motion::new(0.004);
        m.note(0.016, false);
        assert_eq!(m.scale(), 0.5);
        m.note(0.0065, true);
        assert_eq!(m.scale(), 0.375);
    }

    #[test]
    fn the_hover_text_says_which_resolution() {
        assert_eq!(resolution_text(None, Lang::En), "full resolution");
        assert_eq!(
            resolution_text(Some([573, 587]), Lang::En),
            "reduced while the camera moves (full: 573 × 587 px)"
        );
        assert_eq!(
            resolution_text(Some([573, 587]), Lang::De),
            "verkleinert, solange sich die Kamera bewegt (voll: 573 × 587 px)"
        );
    }
}
