//! The canvas of the ray-tracing panel: in the tracer mode the traced picture (a click picks the
//! pixel) beside a side view of the scene with the pixel's ray tree; in the other modes the 2D
//! view of the hand computation ([`super::hand`]).

use super::scenes::{PICTURE_H, PICTURE_W, Picture, TreeRun};
use super::{RaytracePanel, RtMode, RtOut, hand};
use crate::canvas::labels::{Labels, label_inside};
use crate::canvas::pixels::ShownPicture;
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use crate::panels::shell::CanvasView;
use cg_core::Lang;
use cg_core::raytrace::tracer::{RayKind, RayTreeNode, Shape};
use cg_core::render::LightKind;
use cg_core::trace::format_decimal;
use glam::Vec3;
use std::sync::Arc;
use tiny_skia::Color;

/// Where the picture and the side view go on a canvas of `size` pixels: the picture on the
/// left (or on top in a tall canvas) at the largest whole-pixel scale that fits.
pub(super) fn tracer_layout(size: [f32; 2], ppp: f32) -> ([f32; 4], [f32; 4]) {
    let gap = 12.0 * ppp;
    let caption = 62.0 * ppp;
    let (w, h) = (PICTURE_W as f32, PICTURE_H as f32);
    let wide = size[0] >= size[1] * 1.2;
    let (room_w, room_h) = if wide {
        (size[0] * 0.48, size[1] - caption - gap)
    } else {
        (size[0] - 2.0 * gap, size[1] * 0.36 - caption)
    };
    let scale = (room_w / w).min(room_h / h).max(0.5);
    let (pw, ph) = (w * scale, h * scale);
    let pic = [gap, gap, gap + pw, gap + ph];
    let side = if wide {
        [pic[2] + gap, 0.0, size[0], size[1]]
    } else {
        [0.0, pic[3] + caption, size[0], size[1]]
    };
    (pic, side)
}

impl RaytracePanel {
    pub(super) fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let (response, ppp, size) = CanvasView::allocate(ui, rect);
        let dark = ui.visuals().dark_mode;
        let picture = if self.mode == RtMode::Tracer {
            self.picture_for_switches(lang).cloned()
        } else {
            None
        };
        let (run, done, run_id) = self.shell.drawn(step);
        let picture_id = picture
            .as_ref()
            .map(|p| p.as_ref().map_or(0, |p| Arc::as_ptr(p) as usize));
        let key = hash_of(
            &(
                format!("{:?}", self.task()),
                step,
                done,
                dark,
                lang,
                run_id,
                picture_id,
            ),
            ppp.to_bits().into(),
        );
        let mode = self.mode;
        let pixel = self.pixel;
        let task = self.task();
        self.shell.canvas.show(ui, rect, key, |p| {
            let pal = Palette::new(dark);
            let out = run.as_deref().map(|r| (&r.out, &r.trace));
            match (mode, out) {
                (RtMode::Tracer, out) => {
                    let tree = match out {
                        Some((RtOut::Tracer(t), _)) => Some(&**t),
                        _ => None,
                    };
                    draw_tracer(p, picture.as_ref(), tree, pixel, step, size, &pal, lang);
                }
                (_, Some((out, trace))) => {
                    hand::draw(p, &task, out, trace, step, done, &pal, lang);
                }
                (_, None) => {}
            }
        });
        if self.mode == RtMode::Tracer {
            let (pic, _) = tracer_layout(size, ppp);
            let shown = ShownPicture::on_canvas(rect, pic, ppp, [PICTURE_W, PICTURE_H]);
            self.picture_shown = Some(shown);
            if let Some(pixel) = ShownPicture::pick(ui, &response, &[shown], false) {
                self.pixel = pixel;
            }
        }
    }

    /// The screen position of the centre of picture pixel `(x, y)` as last shown (for tests).
    pub fn screen_of_pixel(&self, x: u32, y: u32) -> Option<egui::Pos2> {
        self.picture_shown.map(|p| p.centre_of(x, y))
    }
}

/// Terms joined by spaces into lines no wider than `width` pixels at `size` points.
pub(super) fn wrap(p: &Painter, terms: &[String], size: f32, width: f32) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for t in terms {
        match lines.last_mut() {
            Some(line) if p.text_width(&format!("{line} {t}"), size) <= width => {
                line.push(' ');
                line.push_str(t);
            }
            _ => lines.push(t.clone()),
        }
    }
    lines
}

/// A colour as the table writes it, three places.
pub(super) fn rgb_text(c: Vec3) -> String {
    format!(
        "({}, {}, {})",
        format_decimal(f64::from(c.x), 3),
        format_decimal(f64::from(c.y), 3),
        format_decimal(f64::from(c.z), 3)
    )
}

#[allow(clippy::too_many_arguments)]
fn draw_tracer(
    p: &mut Painter,
    picture: Option<&Result<Arc<Picture>, String>>,
    tree: Option<&TreeRun>,
    pixel: [u32; 2],
    step: usize,
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    let (pic, side) = tracer_layout(size, p.ppp);
    match picture {
        Some(Ok(picture)) => draw_picture(p, picture, pic, pixel, pal, lang),
        Some(Err(e)) => {
            p.text(
                [pic[0], pic[1] + 20.0 * p.ppp],
                e,
                12.0,
                pal.warn,
                Align::Left,
            );
        }
        None => {}
    }
    // The side view in a pixmap of its own, so that rays towards far lights stay inside.
    let (w, h) = ((side[2] - side[0]).max(1.0), (side[3] - side[1]).max(1.0));
    if let (Some(t), Some(mut local)) = (tree, Painter::new(w as u32, h as u32, p.ppp, pal.bg)) {
        draw_side_view(&mut local, t, [0.0, 0.0, w, h], step, pal, lang);
        p.paste(&local.pixmap, [side[0] as i32, side[1] as i32]);
    }
}

fn draw_picture(
    p: &mut Painter,
    picture: &Picture,
    pic: [f32; 4],
    pixel: [u32; 2],
    pal: &Palette,
    lang: Lang,
) {
    let fb = &picture.framebuffer;
    let size = tiny_skia::IntSize::from_wh(fb.width(), fb.height());
    let image = size.and_then(|s| tiny_skia::Pixmap::from_vec(fb.colour.clone(), s));
    let scale = (pic[2] - pic[0]) / fb.width() as f32;
    if let Some(image) = image {
        let paint = tiny_skia::PixmapPaint {
            quality: tiny_skia::FilterQuality::Nearest,
            ..tiny_skia::PixmapPaint::default()
        };
        p.pixmap.draw_pixmap(
            0,
            0,
            image.as_ref(),
            &paint,
            tiny_skia::Transform::from_scale(scale, scale).post_translate(pic[0], pic[1]),
            None,
        );
    }
    p.rect_outline([pic[0], pic[1]], [pic[2], pic[3]], pal.axis, 1.0);
    // The chosen pixel: its square and a cross through it.
    let (x0, y0) = (
        pic[0] + pixel[0] as f32 * scale,
        pic[1] + pixel[1] as f32 * scale,
    );
    let mark = Color::from_rgba8(255, 40, 200, 255);
    p.rect_outline(
        [x0 - 1.0, y0 - 1.0],
        [x0 + scale + 1.0, y0 + scale + 1.0],
        mark,
        2.0,
    );
    let (cx, cy) = (x0 + scale / 2.0, y0 + scale / 2.0);
    let arm = 10.0 * p.ppp;
    p.line([cx - arm - scale, cy], [cx - scale, cy], mark, 1.5, None);
    p.line([cx + scale, cy], [cx + arm + scale, cy], mark, 1.5, None);
    p.line([cx, cy - arm - scale], [cx, cy - scale], mark, 1.5, None);
    p.line([cx, cy + scale], [cx, cy + arm + scale], mark, 1.5, None);
    let s = &picture.stats;
    // The caption as terms, put into as many lines as the width needs.
    let terms = [
        format!(
            "{} {}×{},",
            lang.pick("picture", "Bild"),
            PICTURE_W,
            PICTURE_H
        ),
        format!(
            "{} ({}, {}),",
            lang.pick("pixel", "Pixel"),
            pixel[0],
            pixel[1]
        ),
        format!(
            "{}: {};",
            lang.pick("rays per pixel", "Strahlen pro Pixel"),
            picture.switches.samples
        ),
        format!(
            "{}: {} {},",
            lang.pick("rays", "Strahlen"),
            s.primary,
            lang.pick("primary", "primär")
        ),
        format!("{} {},", s.shadow, lang.pick("shadow", "Schatten")),
        format!("{} {},", s.reflected, lang.pick("reflected", "reflektiert")),
        format!(
            "{} {}",
            s.transmitted,
            lang.pick("transmitted", "transmittiert")
        ),
    ];
    // Beside the side view the caption keeps to the picture's width, below it the canvas's.
    let wide = tracer_layout([p.width(), p.height()], p.ppp).1[1] < pic[3];
    let width = if wide {
        pic[2] - pic[0] + 8.0 * p.ppp
    } else {
        p.width() - pic[0]
    };
    let lines = wrap(p, &terms, 10.5, width);
    for (k, line) in lines.iter().enumerate() {
        label_inside(
            p,
            [pic[0], pic[3] + (10.0 + 13.0 * k as f32) * p.ppp],
            line,
            pal.tag_in(pal.muted, 10.5, 0.0),
            Align::Left,
        );
    }
}

/// A legend entry: the colour, the name and the dash of its line.
type LegendItem = (Color, &'static str, Option<f32>);

fn legend_items(pal: &Palette, lang: Lang) -> [LegendItem; 5] {
    [
        (pal.accent, lang.pick("primary", "primär"), None),
        (pal.chosen, lang.pick("reflected", "reflektiert"), None),
        (
            ray_colour(RayKind::Transmitted, pal),
            lang.pick("transmitted", "transmittiert"),
            None,
        ),
        (
            pal.muted,
            lang.pick("shadow ray, ρ = 1", "Schattenstrahl, ρ = 1"),
            Some(4.0),
        ),
        (
            pal.ideal,
            lang.pick(
                "shadow ray, blocked: ρ = 0",
                "Schattenstrahl, verdeckt: ρ = 0",
            ),
            Some(4.0),
        ),
    ]
}

/// Where the legend's entries go at the bottom of `area`, in rows that fit its width; and
/// the number of rows.
fn legend_layout(p: &Painter, items: &[LegendItem], area: [f32; 4]) -> (Vec<[f32; 2]>, usize) {
    let left = area[0] + 6.0 * p.ppp;
    let mut spots = Vec::new();
    let (mut x, mut row) = (left, 0usize);
    for (_, name, _) in items {
        let w = 34.0 * p.ppp + p.text_width(name, 10.5);
        if x + w > area[2] && x > left {
            x = left;
            row += 1;
        }
        spots.push([x, row as f32]);
        x += w;
    }
    let rows = row + 1;
    let y0 = area[3] - (rows as f32 * 15.0 - 4.0) * p.ppp;
    for s in &mut spots {
        s[1] = y0 + s[1] * 15.0 * p.ppp;
    }
    (spots, rows)
}

/// The colours of the rays by kind.
fn ray_colour(kind: RayKind, pal: &Palette) -> Color {
    match kind {
        RayKind::Primary => pal.accent,
        RayKind::Reflected => pal.chosen,
        RayKind::Transmitted => Color::from_rgba8(150, 70, 210, 255),
    }
}

/// The nodes of a tree in the order of the trace's rows: children before their parent.
fn post_order<'a>(n: &'a RayTreeNode, out: &mut Vec<&'a RayTreeNode>) {
    for c in &n.children {
        post_order(c, out);
    }
    out.push(n);
}

fn node_name(n: &RayTreeNode) -> String {
    if n.path.is_empty() {
        "I".to_string()
    } else {
        format!("I_{}", n.path)
    }
}

/// The side view: the scene seen from the side of the camera's viewing direction (world y
/// up), with every ray of the tree.
fn draw_side_view(
    p: &mut Painter,
    run: &TreeRun,
    area: [f32; 4],
    step: usize,
    pal: &Palette,
    lang: Lang,
) {
    let root = &run.tree.root;
    let eye = root.origin;
    let f = Vec3::new(root.dir.x, 0.0, root.dir.z);
    let forward = if f.length() > 1e-6 {
        f.normalize()
    } else {
        Vec3::NEG_Z
    };
    let side = |q: Vec3| -> [f64; 2] { [f64::from((q - eye).dot(forward)), f64::from(q.y)] };
    // What the view must show: the hits and the ends of the secondary rays, and the spheres
    // that were hit (the primary ray comes in from the eye on the left; far lights are off
    // the view, their shadow rays point at them).
    let mut nodes = Vec::new();
    post_order(root, &mut nodes);
    let hits: Vec<Vec3> = nodes
        .iter()
        .filter_map(|n| n.hit.as_ref().map(|h| h.point))
        .collect();
    // Zoomed on the first hit: hits further away lie off the view, their rays run out of it.
    let first = root.hit.as_ref().map_or(root.origin, |h| h.point);
    let zoom = run
        .scene
        .objects
        .iter()
        .filter_map(|o| match o.shape {
            Shape::Sphere { center, radius }
                if ((first - center).length() - radius).abs() < 1e-2 =>
            {
                Some(radius * 3.0)
            }
            _ => None,
        })
        .fold(2.5_f32, f32::max);
    let near = |q: Vec3| (q - first).length() <= zoom;
    let miss_len = zoom * 0.6;
    let end_of = |n: &RayTreeNode| -> Vec3 {
        n.hit.as_ref().map_or_else(
            || n.origin + n.dir.normalize_or_zero() * miss_len,
            |h| h.point,
        )
    };
    let mut lo = [f64::MAX, f64::MAX];
    let mut hi = [f64::MIN, f64::MIN];
    let mut grow = |q: [f64; 2]| {
        lo = [lo[0].min(q[0]), lo[1].min(q[1])];
        hi = [hi[0].max(q[0]), hi[1].max(q[1])];
    };
    for n in &nodes {
        let end = end_of(n);
        if n.kind != RayKind::Primary && near(end) {
            grow(side(end));
        }
        if n.kind != RayKind::Primary && near(n.origin) {
            grow(side(n.origin));
        }
    }
    grow(side(first));
    if root.hit.is_none() {
        grow(side(root.origin));
    }
    let lights: Vec<Option<Vec3>> = run
        .scene
        .scene
        .lights
        .iter()
        .map(|l| match l.kind {
            LightKind::Point { position } | LightKind::Spot { position, .. } => Some(position),
            LightKind::Directional { .. } => None,
        })
        .collect();
    for o in &run.scene.objects {
        if let Shape::Sphere { center, radius } = o.shape {
            let on_it = hits
                .iter()
                .any(|h| near(*h) && ((*h - center).length() - radius).abs() < 1e-2);
            if on_it {
                let c = side(center);
                let r = f64::from(radius);
                grow([c[0] - r, c[1] - r]);
                grow([c[0] + r, c[1] + r]);
            }
        }
    }
    if !(lo[0].is_finite() && hi[0].is_finite()) {
        return;
    }
    let pad = 0.1 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1.0);
    let (lo, hi) = ([lo[0] - pad, lo[1] - pad], [hi[0] + pad, hi[1] + pad]);
    // The title and the tree's sum, in as many lines as the width needs.
    let mut terms = vec![format!(
        "I = I_{} + k_s I_r + k_t I_t",
        lang.pick("local", "lokal")
    )];
    match &root.hit {
        Some(hit) => {
            let child = |c: char| {
                root.children
                    .iter()
                    .find(|k| k.path.len() == 1 && k.path.ends_with(c))
                    .map(|k| k.intensity)
            };
            terms.push(format!("= {}", rgb_text(hit.local)));
            for (k, c) in [(hit.ks, 'r'), (hit.kt, 't')] {
                if k > 0.0 {
                    let i = child(c).map_or_else(|| "—".into(), rgb_text);
                    terms.push(format!("+ {}·{i}", format_decimal(f64::from(k), 3)));
                }
            }
            terms.push(format!("= {}", rgb_text(root.intensity)));
        }
        None => terms.push(format!(
            "= {} {}",
            rgb_text(root.intensity),
            lang.pick("(background)", "(Hintergrund)")
        )),
    }
    let mut header = vec![
        lang.pick("Side view of the ray tree", "Seitenansicht des Strahlbaums")
            .to_string(),
    ];
    header.extend(wrap(p, &terms, 11.0, area[2] - area[0] - 8.0 * p.ppp));
    let legend = legend_items(pal, lang);
    let (spots, rows) = legend_layout(p, &legend, area);
    let top = (8.0 + 15.0 * header.len() as f32) * p.ppp;
    let bottom = (10.0 + 15.0 * rows as f32) * p.ppp;
    let w = area[2] - area[0];
    let h = (area[3] - area[1] - top - bottom).max(10.0);
    let view = View::fit(lo, hi, [w, h], 14.0 * p.ppp, false).offset_px(area[0], area[1] + top);
    let px = |q: Vec3| view.to_px(side(q));
    // The scene: the triangles faintly, the checkered plane, the spheres.
    let faint = with_alpha(pal.muted, 0.10);
    let cap = run.triangles.len().min(20_000);
    for t in &run.triangles[..cap] {
        let a = t.v0;
        p.fill_polygon(&[px(a), px(a + t.e1), px(a + t.e2)], faint);
    }
    for o in &run.scene.objects {
        match o.shape {
            Shape::Checker { height, .. } => {
                let y = view.to_px([0.0, f64::from(height)])[1];
                p.line([area[0], y], [area[2], y], pal.axis, 2.0, None);
                p.text(
                    [area[0] + 6.0 * p.ppp, y + 10.0 * p.ppp],
                    lang.pick("checkered plane", "Schachbrettebene"),
                    10.5,
                    pal.muted,
                    Align::Left,
                );
            }
            Shape::Sphere { center, radius } => {
                let c = px(center);
                let r = (f64::from(radius) * view.scale) as f32 / p.ppp;
                let glass = o.surface.transmit > 0.0;
                let mirror = o.surface.reflect >= 0.5;
                let fill = if glass {
                    with_alpha(Color::from_rgba8(150, 70, 210, 255), 0.10)
                } else {
                    let d = o.material.diffuse;
                    Color::from_rgba8(
                        (d.x * 255.0) as u8,
                        (d.y * 255.0) as u8,
                        (d.z * 255.0) as u8,
                        40,
                    )
                };
                p.disc(c, r, fill);
                p.circle(c, r, pal.axis, 1.2);
                let what = if glass {
                    lang.pick("glass", "Glas")
                } else if mirror {
                    lang.pick("mirror", "Spiegel")
                } else {
                    ""
                };
                if !what.is_empty() {
                    p.text(
                        [c[0], c[1] + r * p.ppp + 10.0 * p.ppp],
                        what,
                        10.5,
                        pal.muted,
                        Align::Center,
                    );
                }
            }
        }
    }
    for l in lights.iter().flatten() {
        let c = px(*l);
        p.disc(c, 6.0, pal.current);
        p.text(
            [c[0] + 9.0 * p.ppp, c[1]],
            lang.pick("light", "Licht"),
            10.5,
            pal.muted,
            Align::Left,
        );
    }
    // The rays, the current step's node highlighted.
    let current = step.min(nodes.len().saturating_sub(1));
    let mut labels = Labels::new(area);
    for (i, n) in nodes.iter().enumerate() {
        let colour = ray_colour(n.kind, pal);
        let (a, b) = (px(n.origin), px(end_of(n)));
        let width = if i == current { 3.5 } else { 2.0 };
        let shown = b[0] >= area[0] && b[0] <= area[2] && b[1] >= area[1] && b[1] <= area[3];
        if let Some(hit) = &n.hit {
            p.arrow(a, b, colour, width);
            for s in &hit.shadows {
                let to = lights
                    .get(s.light)
                    .copied()
                    .flatten()
                    .unwrap_or(hit.point + s.dir.normalize_or_zero() * miss_len);
                let c = if s.blocked { pal.ideal } else { pal.muted };
                p.line(b, px(to), with_alpha(c, 0.9), 1.3, Some(4.0));
            }
            p.disc(b, 4.0, colour);
            if !shown {
                continue;
            }
            let text = format!(
                "{}: α = {}",
                node_name(n),
                format_decimal(f64::from(hit.alpha), 3)
            );
            labels.reserve_point(b, 5.0 * p.ppp);
            labels.put(
                p,
                [b[0] + 8.0 * p.ppp, b[1] - 10.0 * p.ppp],
                &text,
                pal.tag_in(colour, 11.0, 0.85),
                Align::Left,
            );
        } else {
            p.line(a, b, colour, width, Some(6.0));
            if !shown {
                continue;
            }
            labels.put(
                p,
                [b[0] + 6.0 * p.ppp, b[1]],
                &format!(
                    "{}: {}",
                    node_name(n),
                    lang.pick("background", "Hintergrund")
                ),
                pal.tag_in(colour, 11.0, 0.85),
                Align::Left,
            );
        }
        if i == current {
            p.circle(b, 8.0, pal.current, 2.0);
        }
    }
    for (k, line) in header.iter().enumerate() {
        let tag = if k == 0 {
            pal.tag(12.0, 0.85)
        } else {
            pal.tag(11.0, 0.85)
        };
        label_inside(
            p,
            [
                area[0] + 4.0 * p.ppp,
                area[1] + (12.0 + 15.0 * k as f32) * p.ppp,
            ],
            line,
            tag,
            Align::Left,
        );
    }
    // The legend.
    for ((c, name, dash), at) in legend.iter().zip(spots) {
        p.line(at, [at[0] + 18.0 * p.ppp, at[1]], *c, 2.0, *dash);
        p.text(
            [at[0] + 22.0 * p.ppp, at[1]],
            name,
            10.5,
            pal.text,
            Align::Left,
        );
    }
}
