//! Canvases drawn with tiny-skia into a pixmap that becomes an egui texture.
//!
//! Everything on a canvas, labels included, is drawn into the pixmap, so the PNG export shows
//! exactly what the window shows. [`View`] maps model coordinates to pixmap pixels and back.

pub mod geometry;
pub mod grid;
pub mod labels;
pub mod motion;
pub mod pixels;
pub mod space;
pub mod text;

use ab_glyph::{Font as _, FontRef, ScaleFont as _};
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Stroke, Transform};

/// Colours of a canvas, for the light or the dark theme.
#[derive(Debug, Clone, Copy)]
pub struct Palette {
    /// Background.
    pub bg: Color,
    /// Fine grid lines.
    pub grid: Color,
    /// Axes and major lines.
    pub axis: Color,
    /// Text.
    pub text: Color,
    /// Muted text.
    pub muted: Color,
    /// The main accent (plotted pixels, mapped points).
    pub accent: Color,
    /// The current element.
    pub current: Color,
    /// The ideal geometry (the true line, the window).
    pub ideal: Color,
    /// Candidates and secondary marks.
    pub candidate: Color,
    /// The chosen candidate.
    pub chosen: Color,
    /// Handles that can be dragged.
    pub handle: Color,
    /// Warnings (distortion, outside).
    pub warn: Color,
}

fn rgb(r: u8, g: u8, b: u8) -> Color {
    Color::from_rgba8(r, g, b, 255)
}

/// How a label looks: its text size, text colour and the box behind it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tag {
    /// Text size in points.
    pub size: f32,
    /// Text colour.
    pub fg: Color,
    /// The box behind the text.
    pub bg: Color,
}

impl Tag {
    /// A label of `size` in `fg` on `bg`.
    pub fn new(size: f32, fg: Color, bg: Color) -> Self {
        Self { size, fg, bg }
    }
}

impl Palette {
    /// A label in the text colour on the background at `alpha`.
    pub fn tag(&self, size: f32, alpha: f32) -> Tag {
        self.tag_in(self.text, size, alpha)
    }

    /// A label in `fg` on the background at `alpha`.
    pub fn tag_in(&self, fg: Color, size: f32, alpha: f32) -> Tag {
        Tag::new(size, fg, with_alpha(self.bg, alpha))
    }

    /// The palette of the theme.
    pub fn new(dark: bool) -> Self {
        if dark {
            Self {
                bg: rgb(27, 29, 34),
                grid: rgb(52, 56, 64),
                axis: rgb(110, 116, 128),
                text: rgb(220, 222, 228),
                muted: rgb(140, 146, 158),
                accent: rgb(64, 140, 230),
                current: rgb(255, 196, 60),
                ideal: rgb(235, 90, 90),
                candidate: rgb(120, 200, 140),
                chosen: rgb(60, 220, 120),
                handle: rgb(240, 240, 245),
                warn: rgb(250, 150, 60),
            }
        } else {
            Self {
                bg: rgb(252, 252, 250),
                grid: rgb(222, 224, 228),
                axis: rgb(150, 154, 162),
                text: rgb(30, 32, 38),
                muted: rgb(110, 114, 124),
                accent: rgb(40, 110, 210),
                current: rgb(245, 166, 20),
                ideal: rgb(210, 40, 40),
                candidate: rgb(40, 150, 80),
                chosen: rgb(20, 170, 70),
                handle: rgb(30, 30, 36),
                warn: rgb(220, 110, 20),
            }
        }
    }
}

/// Maps a model rectangle onto a pixmap with one scale for both axes (no distortion).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Pixmap pixels per model unit.
    pub scale: f64,
    /// Model coordinates of the pixmap's left edge.
    pub x0: f64,
    /// Model coordinates of the pixmap's top edge (y grows up in the model).
    pub y_top: f64,
    /// True when the model's y axis points down (screen coordinates).
    pub y_down: bool,
}

impl View {
    /// Fits `[min, max]` into `size` pixels with `margin` pixels around, centred.
    pub fn fit(min: [f64; 2], max: [f64; 2], size: [f32; 2], margin: f32, y_down: bool) -> Self {
        let w = (max[0] - min[0]).max(1e-9);
        let h = (max[1] - min[1]).max(1e-9);
        let avail_w = f64::from((size[0] - 2.0 * margin).max(1.0));
        let avail_h = f64::from((size[1] - 2.0 * margin).max(1.0));
        let scale = (avail_w / w).min(avail_h / h);
        let pad_x = (f64::from(size[0]) - w * scale) / 2.0;
        let pad_y = (f64::from(size[1]) - h * scale) / 2.0;
        let x0 = min[0] - pad_x / scale;
        let y_top = if y_down {
            min[1] - pad_y / scale
        } else {
            max[1] + pad_y / scale
        };
        Self {
            scale,
            x0,
            y_top,
            y_down,
        }
    }

    /// Model → pixmap pixels.
    pub fn to_px(&self, p: [f64; 2]) -> [f32; 2] {
        let x = (p[0] - self.x0) * self.scale;
        let y = if self.y_down {
            (p[1] - self.y_top) * self.scale
        } else {
            (self.y_top - p[1]) * self.scale
        };
        [x as f32, y as f32]
    }

    /// Pixmap pixels → model.
    pub fn from_px(&self, px: [f32; 2]) -> [f64; 2] {
        let x = self.x0 + f64::from(px[0]) / self.scale;
        let y = if self.y_down {
            self.y_top + f64::from(px[1]) / self.scale
        } else {
            self.y_top - f64::from(px[1]) / self.scale
        };
        [x, y]
    }

    /// Shifts the view by `dx, dy` pixmap pixels.
    #[must_use]
    pub fn offset_px(mut self, dx: f32, dy: f32) -> Self {
        self.x0 -= f64::from(dx) / self.scale;
        if self.y_down {
            self.y_top -= f64::from(dy) / self.scale;
        } else {
            self.y_top += f64::from(dy) / self.scale;
        }
        self
    }
}

/// Horizontal text anchor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Align {
    /// The text starts at the point.
    Left,
    /// The text is centred on the point.
    Center,
    /// The text ends at the point.
    Right,
}

/// A pixmap with drawing helpers in pixel coordinates.
pub struct Painter {
    /// The pixmap drawn into.
    pub pixmap: Pixmap,
    /// Physical pixels per logical point (text and line widths scale with it).
    pub ppp: f32,
    font: Option<FontRef<'static>>,
    /// The boxes of the labels drawn so far ([`Painter::label`] keeps new ones clear of them).
    placed: Vec<[f32; 4]>,
    /// Boxes reserved before the labels they belong to are drawn ([`Painter::reserve_label`]).
    reserved: Vec<[f32; 4]>,
}

thread_local! {
    /// The labels that found no free place on the canvases painted on this thread since the
    /// last [`take_label_collisions`] (for the tests of the label placer).
    static COLLISIONS: std::cell::RefCell<Vec<String>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// The texts of the labels that had to overlap an earlier label (no free place near their
/// anchor) on canvases painted on this thread, since the last call.
pub fn take_label_collisions() -> Vec<String> {
    COLLISIONS.with_borrow_mut(std::mem::take)
}

fn paint(color: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(color);
    p.anti_alias = true;
    p
}

impl Painter {
    /// A pixmap of `w × h` pixels filled with `bg`; `None` for a zero size.
    pub fn new(w: u32, h: u32, ppp: f32, bg: Color) -> Option<Self> {
        let mut pixmap = Pixmap::new(w, h)?;
        pixmap.fill(bg);
        let font = FontRef::try_from_slice(crate::fonts::DEJAVU_SANS).ok();
        Some(Self {
            pixmap,
            ppp,
            font,
            placed: Vec::new(),
            reserved: Vec::new(),
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> f32 {
        self.pixmap.width() as f32
    }

    /// Height in pixels.
    pub fn height(&self) -> f32 {
        self.pixmap.height() as f32
    }

    /// Fills an axis-aligned rectangle given by two corners.
    ///
    /// The rectangle is cut to the pixmap first: tiny-skia's anti-aliased fill trips over
    /// rectangles that reach far outside it (a debug assertion in its hairline blitter), and
    /// what lies outside is not drawn anyway.
    pub fn rect(&mut self, a: [f32; 2], b: [f32; 2], color: Color) {
        let (x, y) = (a[0].min(b[0]), a[1].min(b[1]));
        let (w, h) = ((a[0] - b[0]).abs(), (a[1] - b[1]).abs());
        let (w, h) = (w.max(0.5), h.max(0.5));
        let (x0, y0) = (x.max(0.0), y.max(0.0));
        let (x1, y1) = ((x + w).min(self.width()), (y + h).min(self.height()));
        if !(x1 > x0 && y1 > y0) {
            return;
        }
        if let Some(r) = tiny_skia::Rect::from_ltrb(x0, y0, x1, y1) {
            self.pixmap
                .fill_rect(r, &paint(color), Transform::identity(), None);
        }
    }

    /// Strokes a rectangle outline given by two corners.
    pub fn rect_outline(&mut self, a: [f32; 2], b: [f32; 2], color: Color, width: f32) {
        let (x, y) = (a[0].min(b[0]), a[1].min(b[1]));
        let (w, h) = ((a[0] - b[0]).abs(), (a[1] - b[1]).abs());
        if let Some(r) = tiny_skia::Rect::from_xywh(x, y, w.max(0.5), h.max(0.5)) {
            let path = PathBuilder::from_rect(r);
            self.stroke_path(&path, color, width, None);
        }
    }

    fn stroke_path(&mut self, path: &tiny_skia::Path, color: Color, width: f32, dash: Option<f32>) {
        let mut stroke = Stroke {
            width: width * self.ppp,
            ..Stroke::default()
        };
        if let Some(d) = dash {
            stroke.dash = tiny_skia::StrokeDash::new(vec![d * self.ppp, d * self.ppp], 0.0);
        }
        self.pixmap
            .stroke_path(path, &paint(color), &stroke, Transform::identity(), None);
    }

    /// A line segment `width` points wide, optionally dashed.
    pub fn line(&mut self, a: [f32; 2], b: [f32; 2], color: Color, width: f32, dash: Option<f32>) {
        let mut pb = PathBuilder::new();
        pb.move_to(a[0], a[1]);
        pb.line_to(b[0], b[1]);
        if let Some(path) = pb.finish() {
            self.stroke_path(&path, color, width, dash);
        }
    }

    /// A closed or open polyline.
    pub fn polyline(
        &mut self,
        pts: &[[f32; 2]],
        closed: bool,
        color: Color,
        width: f32,
        dash: Option<f32>,
    ) {
        let mut pb = path_through(pts);
        if closed {
            pb.close();
        }
        if let Some(path) = pb.finish() {
            self.stroke_path(&path, color, width, dash);
        }
    }

    /// A filled polygon (even-odd).
    pub fn fill_polygon(&mut self, pts: &[[f32; 2]], color: Color) {
        let mut pb = path_through(pts);
        pb.close();
        if let Some(path) = pb.finish() {
            self.pixmap.fill_path(
                &path,
                &paint(color),
                FillRule::EvenOdd,
                Transform::identity(),
                None,
            );
        }
    }

    /// Draws the pixmap `other` (a canvas of its own, e.g. an inset view) with its top left
    /// corner at pixel `at`.
    pub fn paste(&mut self, other: &tiny_skia::Pixmap, at: [i32; 2]) {
        self.pixmap.draw_pixmap(
            at[0],
            at[1],
            other.as_ref(),
            &tiny_skia::PixmapPaint::default(),
            tiny_skia::Transform::identity(),
            None,
        );
    }

    /// A filled disc of radius `r` points.
    pub fn disc(&mut self, c: [f32; 2], r: f32, color: Color) {
        if let Some(path) = PathBuilder::from_circle(c[0], c[1], r * self.ppp) {
            self.pixmap.fill_path(
                &path,
                &paint(color),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    /// A circle outline of radius `r` points.
    pub fn circle(&mut self, c: [f32; 2], r: f32, color: Color, width: f32) {
        if let Some(path) = PathBuilder::from_circle(c[0], c[1], r * self.ppp) {
            self.stroke_path(&path, color, width, None);
        }
    }

    /// An arrow from `a` to `b` with a head.
    pub fn arrow(&mut self, a: [f32; 2], b: [f32; 2], color: Color, width: f32) {
        self.line(a, b, color, width, None);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = (dx * dx + dy * dy).sqrt();
        if len < 1.0 {
            return;
        }
        let (ux, uy) = (dx / len, dy / len);
        let head = 9.0 * self.ppp;
        let p1 = [
            b[0] - ux * head - uy * head * 0.5,
            b[1] - uy * head + ux * head * 0.5,
        ];
        let p2 = [
            b[0] - ux * head + uy * head * 0.5,
            b[1] - uy * head - ux * head * 0.5,
        ];
        self.fill_polygon(&[b, p1, p2], color);
    }

    /// Width of `text` at `size` points (at least [`MIN_TEXT_SIZE`]), in pixels.
    pub fn text_width(&self, text: &str, size: f32) -> f32 {
        self.fitted_width(text, size.max(MIN_TEXT_SIZE))
    }

    /// Width of `text` at exactly `size` points, in pixels (see [`Painter::fitted_text`]).
    pub fn fitted_width(&self, text: &str, size: f32) -> f32 {
        let Some(font) = &self.font else {
            return 0.0;
        };
        let px = size * self.ppp;
        crate::notation::pieces(text)
            .iter()
            .map(|(s, shift)| {
                let scaled = font.as_scaled(script_px(px, *shift));
                s.chars()
                    .map(|c| scaled.h_advance(font.glyph_id(c)))
                    .sum::<f32>()
            })
            .sum()
    }

    /// Draws `text` at `size` points, at least [`MIN_TEXT_SIZE`]; `pos` is the anchor on the
    /// text's vertical centre.
    pub fn text(&mut self, pos: [f32; 2], text: &str, size: f32, color: Color, align: Align) {
        self.fitted_text(pos, text, size.max(MIN_TEXT_SIZE), color, align);
    }

    /// [`Painter::text`] at exactly `size` points, also below [`MIN_TEXT_SIZE`]: for numbers
    /// that must fit a cell (pixel coordinates along a grid, the values in a pixel block),
    /// whose size follows the cell.
    pub fn fitted_text(
        &mut self,
        pos: [f32; 2],
        text: &str,
        size: f32,
        color: Color,
        align: Align,
    ) {
        let Some(font) = self.font.clone() else {
            return;
        };
        let px = size * self.ppp;
        let scaled = font.as_scaled(px);
        let w = self.fitted_width(text, size);
        let mut x = match align {
            Align::Left => pos[0],
            Align::Center => pos[0] - w / 2.0,
            Align::Right => pos[0] - w,
        };
        let baseline = pos[1] + f32::midpoint(scaled.ascent(), scaled.descent());
        let c = color.to_color_u8();
        for (piece, shift) in crate::notation::pieces(text) {
            let spx = script_px(px, shift);
            let dy = match shift {
                crate::notation::Shift::Base => 0.0,
                crate::notation::Shift::Sub => 0.22 * px,
                crate::notation::Shift::Sup => -0.38 * px,
            };
            x = self.glyph_run(&font, &piece, spx, [x, baseline + dy], c);
        }
    }

    /// Draws the characters of `text` at `px` pixels from `at` (the start on the baseline);
    /// returns the x after the last.
    fn glyph_run(
        &mut self,
        font: &FontRef<'static>,
        text: &str,
        px: f32,
        at: [f32; 2],
        c: tiny_skia::ColorU8,
    ) -> f32 {
        let scaled = font.as_scaled(px);
        let [mut x, baseline] = at;
        let (pw, ph) = (self.pixmap.width() as i64, self.pixmap.height() as i64);
        let mut prev: Option<ab_glyph::Rect> = None;
        for ch in text.chars() {
            let id = font.glyph_id(ch);
            let mut glyph = id.with_scale_and_position(px, ab_glyph::point(x, baseline));
            x += scaled.h_advance(id);
            // A combining hat (n̂): centred over the letter before it, above tall letters.
            if ch == '\u{302}'
                && let (Some(pb), Some(o)) = (prev, font.outline_glyph(glyph.clone()))
            {
                let hb = o.px_bounds();
                let dx = (pb.min.x + pb.max.x - hb.min.x - hb.max.x) / 2.0;
                let dy = (pb.min.y - 0.06 * px - hb.max.y).min(0.0);
                glyph.position = ab_glyph::point(glyph.position.x + dx, glyph.position.y + dy);
            }
            let Some(outline) = font.outline_glyph(glyph) else {
                continue;
            };
            let bounds = outline.px_bounds();
            prev = Some(bounds);
            let data = self.pixmap.pixels_mut();
            outline.draw(|gx, gy, cov| {
                let xx = bounds.min.x as i64 + i64::from(gx);
                let yy = bounds.min.y as i64 + i64::from(gy);
                if xx < 0 || yy < 0 || xx >= pw || yy >= ph {
                    return;
                }
                let idx = (yy * pw + xx) as usize;
                let a = (cov.clamp(0.0, 1.0) * f32::from(c.alpha()) / 255.0).clamp(0.0, 1.0);
                let dst = data[idx];
                let blend = |s: u8, d: u8| -> u8 {
                    (f32::from(s) * a + f32::from(d) * (1.0 - a)).round() as u8
                };
                let out_a = (a * 255.0 + f32::from(dst.alpha()) * (1.0 - a)).round() as u8;
                if let Some(p) = tiny_skia::PremultipliedColorU8::from_rgba(
                    blend(c.red(), dst.red()).min(out_a),
                    blend(c.green(), dst.green()).min(out_a),
                    blend(c.blue(), dst.blue()).min(out_a),
                    out_a,
                ) {
                    data[idx] = p;
                }
            });
        }
        x
    }

    /// Text on a rounded background box, for labels that must stay readable.
    pub fn label(&mut self, pos: [f32; 2], text: &str, tag: Tag, align: Align) {
        let Tag { size, fg, bg } = tag;
        let size = size.max(MIN_TEXT_SIZE);
        let w = self.text_width(text, size);
        let h = size * self.ppp * 1.35;
        let wanted = self.label_rect(pos, text, size, align);
        // The same arguments give the same box, bit for bit.
        #[allow(clippy::float_cmp)]
        let reserved = self.reserved.iter().position(|r| *r == wanted);
        if let Some(i) = reserved {
            // Its place was kept for it (it is in `placed` already).
            self.reserved.swap_remove(i);
            self.rect([wanted[0], wanted[1]], [wanted[2], wanted[3]], bg);
            self.text(pos, text, size, fg, align);
            return;
        }
        let (dx, dy, slid) = self.free_place(wanted, text);
        let b = [
            wanted[0] + dx,
            wanted[1] + dy,
            wanted[2] + dx,
            wanted[3] + dy,
        ];
        if !slid && (dx.abs() > w.min(2.0 * h) * 0.5 || dy.abs() > 0.75 * h) {
            // Moved well away from where it was asked for: a leader line from the anchor to
            // the nearest point of the box.
            let near = [pos[0].clamp(b[0], b[2]), pos[1].clamp(b[1], b[3])];
            let lead = Color::from_rgba(fg.red(), fg.green(), fg.blue(), 0.55).unwrap_or(fg);
            self.line(pos, near, lead, 0.8, None);
        }
        self.placed.push(b);
        self.rect([b[0], b[1]], [b[2], b[3]], bg);
        self.text([pos[0] + dx, pos[1] + dy], text, size, fg, align);
    }

    /// The box of a label as [`Painter::label`] draws it where it is asked for.
    fn label_rect(&self, pos: [f32; 2], text: &str, size: f32, align: Align) -> [f32; 4] {
        let size = size.max(MIN_TEXT_SIZE);
        let w = self.text_width(text, size);
        let h = size * self.ppp * 1.35;
        let pad = 3.0 * self.ppp;
        let x = match align {
            Align::Left => pos[0],
            Align::Center => pos[0] - w / 2.0,
            Align::Right => pos[0] - w,
        };
        [x - pad, pos[1] - h / 2.0, x + w + pad, pos[1] + h / 2.0]
    }

    /// Keeps the place of a label drawn later with the same arguments (a title or caption
    /// drawn over the picture at the end): the labels drawn before it keep clear of it.
    pub fn reserve_label(&mut self, pos: [f32; 2], text: &str, size: f32, align: Align) {
        let b = self.label_rect(pos, text, size, align);
        self.placed.push(b);
        self.reserved.push(b);
    }

    /// The shift that puts the label box `b` inside the canvas and clear of the labels drawn
    /// before: the box where it is asked for, else the first free of 32 places around it
    /// (one, two, three and four box heights away in eight directions); when all are taken,
    /// where it was asked for (recorded for [`take_label_collisions`]). A title or caption at
    /// the canvas's edge first slides along that edge. The flag says whether the label stayed
    /// where it was asked for or slid (no leader line).
    fn free_place(&self, b: [f32; 4], text: &str) -> (f32, f32, bool) {
        let (w, h) = (b[2] - b[0], b[3] - b[1]);
        let (cw, ch) = (self.width(), self.height());
        // Inside the canvas where it fits.
        let inside = |x0: f32, y0: f32| -> (f32, f32) {
            let x = if w < cw { x0.clamp(0.0, cw - w) } else { x0 };
            let y = if h < ch { y0.clamp(0.0, ch - h) } else { y0 };
            (x, y)
        };
        // Boxes that only touch (the lines of a paragraph, a label on a border) are clear.
        let e = 2.0 * self.ppp;
        let free = |x: f32, y: f32| {
            let r = [x + e, y + e, x + w - e, y + h - e];
            !self.placed.iter().any(|t| labels::overlaps(*t, r))
        };
        let (x0, y0) = inside(b[0], b[1]);
        if free(x0, y0) {
            return (x0 - b[0], y0 - b[1], true);
        }
        let step_x = (w * 0.5).min(3.0 * h) + 2.0 * self.ppp;
        let step_y = h + 2.0 * self.ppp;
        // A title or caption at the canvas's edge slides along its edge first.
        let edge = 10.0 * self.ppp;
        let (top_or_bottom, side) = (
            y0 < edge || y0 + h > ch - edge,
            x0 < edge || x0 + w > cw - edge,
        );
        if top_or_bottom || side {
            for k in 1..=8 {
                let k = k as f32;
                for u in [1.0, -1.0] {
                    let (x, y) = if top_or_bottom {
                        inside(x0 + u * k * step_x, y0)
                    } else {
                        inside(x0, y0 + u * k * step_y)
                    };
                    if free(x, y) {
                        return (x - b[0], y - b[1], true);
                    }
                }
            }
        }
        for k in 1..=4 {
            let k = k as f32;
            for (ux, uy) in [
                (0.0, -1.0),
                (0.0, 1.0),
                (1.0, 0.0),
                (-1.0, 0.0),
                (1.0, -1.0),
                (-1.0, -1.0),
                (1.0, 1.0),
                (-1.0, 1.0),
            ] {
                let (x, y) = inside(b[0] + ux * k * step_x, b[1] + uy * k * step_y);
                if free(x, y) {
                    return (x - b[0], y - b[1], false);
                }
            }
        }
        COLLISIONS.with_borrow_mut(|c| c.push(text.to_string()));
        (x0 - b[0], y0 - b[1], true)
    }

    /// The pixmap as an egui image.
    pub fn to_color_image(&self) -> egui::ColorImage {
        egui::ColorImage::from_rgba_premultiplied(
            [self.pixmap.width() as usize, self.pixmap.height() as usize],
            self.pixmap.data(),
        )
    }
}

/// How near (points) the pointer must come to a draggable handle to grab it.
pub const HANDLE_RADIUS: f32 = 14.0;

/// The handle under `pos`: the nearest of `handles` (screen points) closer than
/// [`HANDLE_RADIUS`].
pub fn nearest_handle(handles: &[egui::Pos2], pos: egui::Pos2) -> Option<usize> {
    let mut best = None;
    let mut best_d = HANDLE_RADIUS;
    for (i, h) in handles.iter().enumerate() {
        let d = h.distance(pos);
        if d < best_d {
            best_d = d;
            best = Some(i);
        }
    }
    best
}

/// One frame of dragging the `handles` (screen points) of a canvas: a press on a handle starts
/// dragging it, a release ends it, the cursor shows grab and grabbing. Returns the handle being
/// dragged and where the pointer is, while it moves.
pub fn drag_handles(
    ui: &egui::Ui,
    response: &egui::Response,
    dragging: &mut Option<usize>,
    handles: &[egui::Pos2],
) -> Option<(usize, egui::Pos2)> {
    if response.drag_started()
        && let Some(pos) = ui.input(|i| i.pointer.press_origin())
    {
        *dragging = nearest_handle(handles, pos);
    }
    let moved = if response.dragged()
        && let (Some(i), Some(pos)) = (*dragging, response.interact_pointer_pos())
    {
        Some((i, pos))
    } else {
        None
    };
    if response.drag_stopped() {
        *dragging = None;
    }
    let hover = ui.input(|i| i.pointer.hover_pos());
    let over = hover.and_then(|p| nearest_handle(handles, p)).is_some();
    handle_cursor(ui, response, dragging.is_some(), over, None);
    moved
}

/// [`handle_cursor`] for a canvas a click edits: the crosshair away from the handles.
pub fn edit_cursor(ui: &egui::Ui, response: &egui::Response, dragging: bool, over_handle: bool) {
    handle_cursor(
        ui,
        response,
        dragging,
        over_handle,
        Some(egui::CursorIcon::Crosshair),
    );
}

/// The cursor over a canvas with handles, while the pointer is on it: grabbing while a handle
/// is dragged, grab over a handle, else `idle` (or egui's default).
pub fn handle_cursor(
    ui: &egui::Ui,
    response: &egui::Response,
    dragging: bool,
    over_handle: bool,
    idle: Option<egui::CursorIcon>,
) {
    if !response.hovered() {
        return;
    }
    let icon = if dragging {
        Some(egui::CursorIcon::Grabbing)
    } else if over_handle {
        Some(egui::CursorIcon::Grab)
    } else {
        idle
    };
    if let Some(icon) = icon {
        ui.ctx().set_cursor_icon(icon);
    }
}

/// Moves endpoint `handle` of a segment (0: `from`, else `to`) to `p`; true when it moved.
pub fn move_endpoint<T: PartialEq>(from: &mut T, to: &mut T, handle: usize, p: T) -> bool {
    let target = if handle == 0 { from } else { to };
    if *target == p {
        return false;
    }
    *target = p;
    true
}

/// `v` kept inside `[lo, hi]`; when the space is too small for the range (`lo > hi`, a label
/// wider than a tiny canvas) the middle of the two. Never panics, unlike `f32::clamp`; a NaN
/// bound or value gives the other bound or `lo`.
pub fn fit_within(v: f32, lo: f32, hi: f32) -> f32 {
    if lo > hi {
        return f32::midpoint(lo, hi);
    }
    if v.is_nan() {
        return lo;
    }
    v.max(lo).min(hi)
}

/// A colour with a new alpha.
pub fn with_alpha(c: Color, a: f32) -> Color {
    let mut c = c;
    c.apply_opacity(a);
    c
}

/// A texture kept between frames and redrawn only when its key changes.
#[derive(Default)]
pub struct CanvasTexture {
    texture: Option<egui::TextureHandle>,
    key: u64,
    /// The last pixmap drawn, for the PNG export.
    pixmap: Option<tiny_skia::Pixmap>,
    /// Its PNG, encoded when first asked for (not on every redraw of a drag).
    png: std::cell::OnceCell<Option<Vec<u8>>>,
}

impl CanvasTexture {
    /// The PNG of the last pixmap drawn (encoded once per drawing, when first asked for).
    pub fn last_png(&self) -> Option<&[u8]> {
        self.png
            .get_or_init(|| self.pixmap.as_ref().and_then(|p| p.encode_png().ok()))
            .as_deref()
    }

    /// Shows the canvas in `rect`, redrawing through `draw` when `key` (a hash of everything
    /// drawn) changed.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        rect: egui::Rect,
        key: u64,
        draw: impl FnOnce(&mut Painter),
    ) {
        let ppp = ui.ctx().pixels_per_point();
        self.draw_at(ui, rect, key, ppp, draw);
        if let Some(t) = &self.texture {
            paint_texture(ui, t, rect);
        }
    }

    /// [`CanvasTexture::show`] for a 3D view whose camera may move: while `moving`, drawn at
    /// the reduced resolution of `motion` (the pixels per point scaled with it, so that the
    /// overlays keep their size on the screen) and stretched to `rect`; at the full one again
    /// once the motion stops. Every drawing is timed for `motion`. Returns the full size in
    /// pixels when the image shown is reduced (for the hover text,
    /// [`motion::resolution_text`]).
    pub fn show_moving(
        &mut self,
        ui: &mut egui::Ui,
        rect: egui::Rect,
        key: u64,
        motion: &mut motion::Motion,
        moving: bool,
        draw: impl FnOnce(&mut Painter),
    ) -> Option<[u32; 2]> {
        let ppp = ui.ctx().pixels_per_point();
        let full = pixel_size(rect, ppp);
        let scale = if moving { motion.scale() } else { 1.0 };
        let start = crate::platform::Instant::now();
        if self.draw_at(ui, rect, key, ppp * scale, draw) {
            motion.note(start.elapsed().as_secs_f64(), moving);
        }
        if moving {
            // One more frame after the motion draws the full resolution.
            ui.ctx().request_repaint();
        }
        if let Some(t) = &self.texture {
            paint_texture(ui, t, rect);
        }
        let shown = self.texture.as_ref().map(egui::TextureHandle::size);
        shown
            .is_some_and(|[w, h]| [w as u32, h as u32] != full)
            .then_some(full)
    }

    /// Redraws at `ppp` pixels per point when `key` or the size changed; whether it drew.
    fn draw_at(
        &mut self,
        ui: &egui::Ui,
        rect: egui::Rect,
        key: u64,
        ppp: f32,
        draw: impl FnOnce(&mut Painter),
    ) -> bool {
        let [w, h] = pixel_size(rect, ppp);
        let full_key = key ^ (u64::from(w) << 40) ^ (u64::from(h) << 20) ^ u64::from(ppp.to_bits());
        if self.texture.is_some() && full_key == self.key {
            return false;
        }
        let dark = ui.visuals().dark_mode;
        let Some(mut painter) = Painter::new(w, h, ppp, Palette::new(dark).bg) else {
            return false;
        };
        draw(&mut painter);
        let image = painter.to_color_image();
        self.pixmap = Some(painter.pixmap);
        self.png = std::cell::OnceCell::new();
        upload(ui.ctx(), &mut self.texture, "canvas", image);
        self.key = full_key;
        true
    }
}

/// A stable hash of anything serialisable, for [`CanvasTexture`] keys.
pub fn hash_of<T: serde::Serialize>(value: &T, extra: u64) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    serde_json::to_string(value)
        .unwrap_or_default()
        .hash(&mut h);
    extra.hash(&mut h);
    h.finish()
}

/// Puts `image` into the texture in `slot`: in place when its size is unchanged (replacing the
/// whole image makes the painter allocate a new GPU texture every frame, which a software
/// renderer such as lavapipe pays for on every frame of a drag), else as a new texture.
pub fn upload(
    ctx: &egui::Context,
    slot: &mut Option<egui::TextureHandle>,
    name: &str,
    image: egui::ColorImage,
) {
    let options = egui::TextureOptions::NEAREST;
    match slot {
        Some(t) if t.size() == image.size => t.set_partial([0, 0], image, options),
        Some(t) => t.set(image, options),
        None => *slot = Some(ctx.load_texture(name, image, options)),
    }
}

/// `rect` moved to the nearest whole pixel and sized `size` pixels, when `size` is its size in
/// pixels give or take one; any other `rect` (a texture shown scaled) unchanged.
pub fn on_whole_pixels(rect: egui::Rect, size: [usize; 2], ppp: f32) -> egui::Rect {
    let [w, h] = size.map(|n| n as f32);
    let fits = (rect.width() * ppp - w).abs() <= 1.0 && (rect.height() * ppp - h).abs() <= 1.0;
    if !fits || ppp <= 0.0 {
        return rect;
    }
    let min = egui::pos2(
        (rect.min.x * ppp).round() / ppp,
        (rect.min.y * ppp).round() / ppp,
    );
    egui::Rect::from_min_size(min, egui::vec2(w / ppp, h / ppp))
}

/// The size in pixels of `rect` at `ppp` pixels per point (at least 1 × 1).
fn pixel_size(rect: egui::Rect, ppp: f32) -> [u32; 2] {
    [rect.width(), rect.height()].map(|x| (x * ppp).round().max(1.0) as u32)
}

/// A path builder that has moved to the first point and drawn lines to the others.
pub fn path_through(pts: &[[f32; 2]]) -> PathBuilder {
    let mut pb = PathBuilder::new();
    for (i, p) in pts.iter().enumerate() {
        if i == 0 {
            pb.move_to(p[0], p[1]);
        } else {
            pb.line_to(p[0], p[1]);
        }
    }
    pb
}

/// Paints a whole texture over `rect`. A texture of `rect`'s size in pixels (give or take the
/// rounding of a fractional size) is placed on whole pixels, one texel on one pixel: the texel
/// centres meet the pixel centres, so that nearest sampling picks each texel exactly once and
/// the picture is crisp and the same on every rasterizer. At a fractional position a texel
/// centre can lie on a pixel's edge, where rasterizers differ by their rounding (llvmpipe on
/// another CPU picked the neighbouring texel along whole grid lines).
pub fn paint_texture(ui: &egui::Ui, texture: &egui::TextureHandle, rect: egui::Rect) {
    ui.painter().image(
        texture.id(),
        on_whole_pixels(rect, texture.size(), ui.ctx().pixels_per_point()),
        egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
        egui::Color32::WHITE,
    );
}

/// The smallest text on a canvas, in points: the body size (12.5) one step down, so that
/// hints, legends and tags stay readable. Numbers fitted to a cell may be smaller
/// ([`Painter::fitted_text`]).
pub const MIN_TEXT_SIZE: f32 = 11.0;

/// WCAG's contrast ratio of two opaque sRGB colours, from 1:1 to 21:1 (the lesson pane's and
/// the canvases' readability tests).
pub fn contrast_ratio(a: [u8; 3], b: [u8; 3]) -> f32 {
    let lum = |c: [u8; 3]| {
        let ch = |v: u8| {
            let v = f32::from(v) / 255.0;
            if v <= 0.040_45 {
                v / 12.92
            } else {
                ((v + 0.055) / 1.055).powf(2.4)
            }
        };
        0.2126 * ch(c[0]) + 0.7152 * ch(c[1]) + 0.0722 * ch(c[2])
    };
    let (x, y) = (lum(a), lum(b));
    (x.max(y) + 0.05) / (x.min(y) + 0.05)
}

/// The pixel size of a piece of text of `px` pixels in the course's notation.
fn script_px(px: f32, shift: crate::notation::Shift) -> f32 {
    if shift == crate::notation::Shift::Base {
        px
    } else {
        px * crate::notation::SCRIPT_SCALE
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn contrast(a: Color, b: Color) -> f32 {
        let c = |c: Color| {
            let u = c.to_color_u8();
            [u.red(), u.green(), u.blue()]
        };
        contrast_ratio(c(a), c(b))
    }

    #[test]
    fn canvas_text_is_at_least_the_minimum_size_unless_fitted() {
        let p = Painter::new(200, 100, 1.0, rgb(255, 255, 255)).expect("a pixmap");
        let at = |size: f32| p.text_width("drag P0 or P1", size);
        assert!(at(8.0) > 0.0);
        assert!((at(8.0) - at(MIN_TEXT_SIZE)).abs() < 1e-3);
        assert!(p.fitted_width("drag P0 or P1", 8.0) < at(8.0) * 0.8);
        assert!(at(14.0) > at(MIN_TEXT_SIZE));
        // Scripts are smaller: x_min is narrower than xmin.
        assert!(p.text_width("x_min", 12.0) < p.text_width("xmin", 12.0));
    }

    #[test]
    fn canvas_text_reads_at_4_5_to_1_in_both_themes() {
        for dark in [false, true] {
            let pal = Palette::new(dark);
            for (name, c) in [("text", pal.text), ("muted", pal.muted)] {
                let r = contrast(c, pal.bg);
                assert!(r >= 4.5, "dark {dark}: {name} {r:.2}:1");
            }
        }
        // The check itself: black on white is 21:1, mid grey on white about 4:1.
        assert!((contrast(rgb(0, 0, 0), rgb(255, 255, 255)) - 21.0).abs() < 0.01);
        assert!(contrast(rgb(128, 128, 128), rgb(255, 255, 255)) < 4.5);
    }

    #[test]
    fn textures_of_their_rects_size_land_on_whole_pixels() {
        let r = |x0: f32, y0: f32, x1: f32, y1: f32| {
            egui::Rect::from_min_max(egui::pos2(x0, y0), egui::pos2(x1, y1))
        };
        // 1.5 pixels per point: x = 100.3 pt is pixel 150.45, moved to pixel 150; y = 20.9 pt
        // is pixel 31.35, moved to pixel 31.
        let shown = on_whole_pixels(r(100.3, 20.9, 300.3, 120.9), [300, 150], 1.5);
        let px = |v: f32| v * 1.5;
        assert!((px(shown.min.x) - 150.0).abs() < 1e-4, "{shown:?}");
        assert!((px(shown.min.y) - 31.0).abs() < 1e-4, "{shown:?}");
        assert!((px(shown.width()) - 300.0).abs() < 1e-4, "{shown:?}");
        assert!((px(shown.height()) - 150.0).abs() < 1e-4, "{shown:?}");
        // A size rounded from 200.4 pixels keeps its 200 texels on 200 pixels.
        let shown = on_whole_pixels(r(10.5, 0.0, 210.9, 50.0), [200, 50], 1.0);
        assert_eq!(shown, r(11.0, 0.0, 211.0, 50.0));
        // A texture shown scaled (a 16 × 16 texture over 160 points) keeps its rectangle.
        let scaled = r(10.25, 10.25, 170.25, 170.25);
        assert_eq!(on_whole_pixels(scaled, [16, 16], 1.0), scaled);
        assert_eq!(on_whole_pixels(scaled, [160, 160], 0.0), scaled);
    }

    #[test]
    fn fit_within_never_panics_and_clamps() {
        let same = |a: f32, b: f32| a.to_bits() == b.to_bits();
        assert!(same(fit_within(5.0, 0.0, 10.0), 5.0));
        assert!(same(fit_within(-1.0, 0.0, 10.0), 0.0));
        assert!(same(fit_within(11.0, 0.0, 10.0), 10.0));
        // The crash of the scanline panel: min 10, max 7.
        assert!(same(fit_within(3.0, 10.0, 7.0), 8.5));
        assert!(same(fit_within(f32::NAN, 1.0, 2.0), 1.0));
    }

    /// A moving view is drawn at the reduced size of its motion and says so; once it stops,
    /// the same key is drawn again at the full size.
    #[test]
    fn a_moving_canvas_is_drawn_smaller_until_it_stops() {
        let ctx = egui::Context::default();
        let mut canvas = CanvasTexture::default();
        let mut motion = motion::Motion::default();
        // A full frame of 1 s: the next motion is drawn at the smallest scale, 1/4.
        motion.note(1.0, false);
        let mut sizes = Vec::new();
        let mut frame = |canvas: &mut CanvasTexture, moving: bool| {
            let mut reduced = None;
            let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
                let rect = egui::Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(80.0, 40.0));
                reduced = canvas.show_moving(ui, rect, 7, &mut motion, moving, |p| {
                    sizes.push([p.pixmap.width(), p.pixmap.height()]);
                });
            });
            out.textures_delta.clear();
            reduced
        };
        assert_eq!(frame(&mut canvas, true), Some([80, 40]));
        assert_eq!(frame(&mut canvas, true), Some([80, 40]));
        assert_eq!(frame(&mut canvas, false), None);
        assert_eq!(frame(&mut canvas, false), None);
        assert_eq!(
            sizes,
            vec![[20, 10], [80, 40]],
            "drawn once moving, once stopped"
        );
    }

    /// The export PNG is encoded only when asked for, from the last drawing, and again after a
    /// redraw; the texture is updated in place while its size stays.
    #[test]
    fn canvas_png_is_the_last_drawing_encoded_on_demand() {
        let ctx = egui::Context::default();
        let mut canvas = CanvasTexture::default();
        let mut draws = 0;
        let frame = |canvas: &mut CanvasTexture, key: u64, draws: &mut u32| {
            let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
                let rect = egui::Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(40.0, 30.0));
                canvas.show(ui, rect, key, |_| *draws += 1);
            });
            out.textures_delta.clear();
        };
        assert!(canvas.last_png().is_none());
        frame(&mut canvas, 1, &mut draws);
        frame(&mut canvas, 1, &mut draws);
        assert_eq!(draws, 1, "an unchanged key draws nothing");
        let png = canvas.last_png().expect("a png").to_vec();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        // Width and height in the IHDR chunk: 40 × 30 points at one pixel per point.
        assert_eq!(u32::from_be_bytes([png[16], png[17], png[18], png[19]]), 40);
        assert_eq!(u32::from_be_bytes([png[20], png[21], png[22], png[23]]), 30);
        let id = canvas.texture.as_ref().map(egui::TextureHandle::id);
        frame(&mut canvas, 2, &mut draws);
        assert_eq!(draws, 2);
        assert_eq!(canvas.texture.as_ref().map(egui::TextureHandle::id), id);
        assert!(canvas.last_png().is_some());
    }

    #[test]
    fn view_round_trips() {
        let v = View::fit([-1.0, -1.0], [3.0, 2.0], [400.0, 300.0], 10.0, false);
        let p = [2.0, 1.5];
        let back = v.from_px(v.to_px(p));
        assert!((back[0] - p[0]).abs() < 1e-4 && (back[1] - p[1]).abs() < 1e-4);
        // y up: a larger y is higher on screen.
        assert!(v.to_px([0.0, 2.0])[1] < v.to_px([0.0, 0.0])[1]);
        let d = View::fit([0.0, 0.0], [10.0, 10.0], [100.0, 100.0], 0.0, true);
        assert!(d.to_px([0.0, 10.0])[1] > d.to_px([0.0, 0.0])[1]);
    }

    #[test]
    fn text_is_drawn() {
        let mut p = Painter::new(60, 20, 1.0, Color::WHITE).unwrap();
        p.text([2.0, 10.0], "NE", 14.0, Color::BLACK, Align::Left);
        let dark = p.pixmap.pixels().iter().filter(|c| c.red() < 128).count();
        assert!(dark > 10, "glyph pixels drawn: {dark}");
    }
}
