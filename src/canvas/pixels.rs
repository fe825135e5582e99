//! The pixel raster of the Bresenham and scanline canvases: pixel (x, y) is the unit square
//! around the integer point, drawn with its cell borders, its centre and its coordinates.

use super::{Align, Painter, View};
use tiny_skia::Color;

/// The model rectangle `lo`–`hi` of whole pixels grown to at least `min_span` pixels a side
/// (centred, on whole pixels) and by one pixel of margin around.
pub fn grown_bounds(
    (mut lo, mut hi): ([f64; 2], [f64; 2]),
    min_span: [f64; 2],
) -> ([f64; 2], [f64; 2]) {
    for axis in 0..2 {
        let span = hi[axis] - lo[axis];
        if span < min_span[axis] {
            let pad = (min_span[axis] - span) / 2.0;
            lo[axis] -= pad.floor();
            hi[axis] += pad.ceil();
        }
        lo[axis] -= 1.0;
        hi[axis] += 1.0;
    }
    (lo, hi)
}

/// The pixels wholly inside a part of the canvas.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelRange {
    /// The first and last visible column.
    pub x_lo: i64,
    /// The last visible column.
    pub x_hi: i64,
    /// The first visible row.
    pub y_lo: i64,
    /// The last visible row.
    pub y_hi: i64,
}

impl PixelRange {
    /// The pixels inside the pixmap rectangle from `top_left` to `bottom_right` (pixels).
    pub fn visible(view: &View, top_left: [f32; 2], bottom_right: [f32; 2]) -> Self {
        let top_left = view.from_px(top_left);
        let bottom_right = view.from_px(bottom_right);
        Self {
            x_lo: (top_left[0] + 0.5).ceil() as i64,
            x_hi: (bottom_right[0] - 0.5).floor() as i64,
            y_lo: (bottom_right[1] + 0.5).ceil() as i64,
            y_hi: (top_left[1] - 0.5).floor() as i64,
        }
    }

    /// The borders of every cell.
    pub fn cell_borders(&self, p: &mut Painter, view: &View, color: Color) {
        let (x_lo, x_hi, y_lo, y_hi) = (self.x_lo, self.x_hi, self.y_lo, self.y_hi);
        for x in x_lo..=x_hi + 1 {
            let a = view.to_px([x as f64 - 0.5, y_lo as f64 - 0.5]);
            let b = view.to_px([x as f64 - 0.5, y_hi as f64 + 0.5]);
            p.line(a, b, color, 1.0, None);
        }
        for y in y_lo..=y_hi + 1 {
            let a = view.to_px([x_lo as f64 - 0.5, y as f64 - 0.5]);
            let b = view.to_px([x_hi as f64 + 0.5, y as f64 - 0.5]);
            p.line(a, b, color, 1.0, None);
        }
    }

    /// A dot of radius `r` at every pixel centre.
    pub fn centres(&self, p: &mut Painter, view: &View, r: f32, color: Color) {
        for x in self.x_lo..=self.x_hi {
            for y in self.y_lo..=self.y_hi {
                p.disc(view.to_px([x as f64, y as f64]), r, color);
            }
        }
    }

    /// Every `every`-th column's number below the raster, `dy` pixels under its bottom edge.
    pub fn column_numbers(
        &self,
        p: &mut Painter,
        view: &View,
        every: i64,
        (size, dy): (f32, f32),
        color: Color,
    ) {
        for x in self.x_lo..=self.x_hi {
            if x % every == 0 {
                let at = view.to_px([x as f64, self.y_lo as f64 - 0.5]);
                p.fitted_text(
                    [at[0], at[1] + dy],
                    &x.to_string(),
                    size,
                    color,
                    Align::Center,
                );
            }
        }
    }
}

/// A rendered picture of `size` pixels as last shown on screen in `rect` (points): which
/// picture pixel lies under a screen point, and where a picture pixel's centre is on screen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShownPicture {
    /// Where the picture was drawn, in points.
    pub rect: egui::Rect,
    /// The picture's width and height in pixels.
    pub size: [u32; 2],
}

impl ShownPicture {
    /// The picture drawn at `px` (canvas pixels `[x0, y0, x1, y1]`) on a canvas shown at
    /// `canvas` (points) with `ppp` pixels per point.
    pub fn on_canvas(canvas: egui::Rect, px: [f32; 4], ppp: f32, size: [u32; 2]) -> Self {
        Self {
            rect: egui::Rect::from_min_max(
                canvas.min + egui::vec2(px[0], px[1]) / ppp,
                canvas.min + egui::vec2(px[2], px[3]) / ppp,
            ),
            size,
        }
    }

    /// The picture pixel under the screen point `pos`, if it lies on the picture.
    pub fn pixel_at(&self, pos: egui::Pos2) -> Option<[u32; 2]> {
        let r = self.rect;
        r.contains(pos).then(|| {
            let f = [
                (pos.x - r.min.x) / r.width(),
                (pos.y - r.min.y) / r.height(),
            ];
            std::array::from_fn(|k| ((f[k] * self.size[k] as f32) as u32).min(self.size[k] - 1))
        })
    }

    /// The screen position of the centre of picture pixel `(x, y)`.
    pub fn centre_of(&self, x: u32, y: u32) -> egui::Pos2 {
        let r = self.rect;
        egui::pos2(
            r.min.x + (x as f32 + 0.5) / self.size[0] as f32 * r.width(),
            r.min.y + (y as f32 + 0.5) / self.size[1] as f32 * r.height(),
        )
    }

    /// The pixel of any of `pictures` that the pointer presses (a click, or a drag when
    /// `drag`), with a crosshair cursor over them.
    pub fn pick(
        ui: &egui::Ui,
        response: &egui::Response,
        pictures: &[ShownPicture],
        drag: bool,
    ) -> Option<[u32; 2]> {
        let over = |p: egui::Pos2| pictures.iter().find_map(|s| s.pixel_at(p));
        if response.hovered() && ui.ctx().pointer_hover_pos().and_then(over).is_some() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Crosshair);
        }
        let pressed = response.clicked() || (drag && response.dragged());
        let pixel = response
            .interact_pointer_pos()
            .filter(|_| pressed)
            .and_then(over);
        if pixel.is_some() {
            ui.ctx().request_repaint();
        }
        pixel
    }
}
