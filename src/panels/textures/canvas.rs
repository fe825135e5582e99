//! The canvas of the textures panel: in the 3D view the two pictures (a click picks the pixel)
//! beside the pixel's texel neighbourhood and the mip pyramid; in the other modes the picture
//! of the hand computation.

use super::scene::{PICTURE_H, PICTURE_W, Pictures, ScenePixel};
use super::{TexMode, TexOut, TexTask, TexturesPanel};
use crate::canvas::pixels::ShownPicture;
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use crate::panels::shell::CanvasView;
use cg_core::Lang;
use cg_core::texture::cube::{CubeMap, Face};
use cg_core::texture::traces::{CubeLookup, MipLevel, Perspective, PerspectiveInput, Sampled};
use cg_core::texture::{Image, Texture};
use cg_core::trace::format_decimal;
use std::sync::Arc;
use tiny_skia::Color;

fn f(x: f64, places: usize) -> String {
    format_decimal(x, places)
}

/// The two pictures on the left (stacked), the inspector on the right.
fn scene_layout(size: [f32; 2], ppp: f32) -> ([[f32; 4]; 2], [f32; 4]) {
    let gap = 10.0 * ppp;
    let caption = 18.0 * ppp;
    let room_w = size[0] * 0.5 - 2.0 * gap;
    let room_h = (size[1] - 2.0 * gap - 2.0 * caption) / 2.0 - gap;
    let scale = (room_w / PICTURE_W as f32)
        .min(room_h / PICTURE_H as f32)
        .max(0.3);
    let (w, h) = (PICTURE_W as f32 * scale, PICTURE_H as f32 * scale);
    let a = [gap, gap + caption, gap + w, gap + caption + h];
    let b = [gap, a[3] + gap + caption, gap + w, a[3] + gap + caption + h];
    let side = [a[2] + 2.0 * gap, gap, size[0] - gap, size[1] - gap];
    ([a, b], side)
}

impl TexturesPanel {
    pub(super) fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let (response, ppp, size) = CanvasView::allocate(ui, rect);
        let dark = ui.visuals().dark_mode;
        let pictures = if self.mode == TexMode::Scene {
            self.pictures_for_switches(lang).cloned()
        } else {
            None
        };
        let (run, done, run_id) = self.shell.drawn(step);
        let picture_id = pictures
            .as_ref()
            .map(|p| p.as_ref().map_or(0, |p| Arc::as_ptr(p) as usize));
        let task = self.task();
        let key = hash_of(
            &(
                format!("{task:?}"),
                step,
                done,
                dark,
                lang,
                run_id,
                picture_id,
            ),
            ppp.to_bits().into(),
        );
        self.shell.canvas.show(ui, rect, key, |p| {
            let pal = Palette::new(dark);
            let out = run.as_deref().map(|r| &r.out);
            match (&task, out) {
                (TexTask::Scene(input), out) => {
                    let px = match out {
                        Some(TexOut::Scene(s)) => Some(&**s),
                        _ => None,
                    };
                    draw_scene(
                        p,
                        pictures.as_ref(),
                        input.pixel,
                        px,
                        done,
                        size,
                        &pal,
                        lang,
                    );
                }
                (TexTask::Sample(_), Some(TexOut::Sample(s))) => {
                    draw_sample(p, s, done, size, &pal, lang);
                }
                (TexTask::Mip(_), Some(TexOut::Mip(m))) => draw_mip(p, m, done, size, &pal, lang),
                (TexTask::Cube(_), Some(TexOut::Cube(c))) => {
                    draw_cube(p, c, done, size, &pal, lang);
                }
                (TexTask::Texgen(_), Some(TexOut::Texgen(g))) => {
                    let st = g.st.clone().map(|x| x.to_f64());
                    draw_unit_square(p, st, done, size, &pal, lang);
                }
                (TexTask::Perspective(i), Some(TexOut::Perspective(r))) => {
                    draw_perspective(p, i, r, done, size, &pal, lang);
                }
                _ => {}
            }
        });
        if self.mode == TexMode::Scene {
            let (pics, _) = scene_layout(size, ppp);
            self.pictures_shown = pics
                .iter()
                .map(|r| ShownPicture::on_canvas(rect, *r, ppp, [PICTURE_W, PICTURE_H]))
                .collect();
            if let Some(pixel) = ShownPicture::pick(ui, &response, &self.pictures_shown, true) {
                self.scene.pixel = pixel;
            }
        }
    }

    /// The screen position of the centre of picture pixel `(x, y)` in the perspective-correct
    /// picture as last shown (for tests).
    pub fn screen_of_pixel(&self, x: u32, y: u32) -> Option<egui::Pos2> {
        self.pictures_shown.first().map(|p| p.centre_of(x, y))
    }
}

fn paste_fb(p: &mut Painter, fb: &cg_core::render::Framebuffer, r: [f32; 4], pal: &Palette) {
    let size = tiny_skia::IntSize::from_wh(fb.width(), fb.height());
    if let Some(image) = size.and_then(|s| tiny_skia::Pixmap::from_vec(fb.colour.clone(), s)) {
        let scale = (r[2] - r[0]) / fb.width() as f32;
        let paint = tiny_skia::PixmapPaint {
            quality: tiny_skia::FilterQuality::Nearest,
            ..tiny_skia::PixmapPaint::default()
        };
        p.pixmap.draw_pixmap(
            0,
            0,
            image.as_ref(),
            &paint,
            tiny_skia::Transform::from_scale(scale, scale).post_translate(r[0], r[1]),
            None,
        );
    }
    p.rect_outline([r[0], r[1]], [r[2], r[3]], pal.axis, 1.0);
}

fn texel_colour(t: [f32; 4]) -> Color {
    Color::from_rgba8(t[0] as u8, t[1] as u8, t[2] as u8, 255)
}

/// The colours of the taps, in the order of the bilinear formula.
fn tap_colours(pal: &Palette) -> [Color; 4] {
    [pal.accent, pal.chosen, pal.current, pal.warn]
}

#[allow(clippy::too_many_arguments)]
fn draw_scene(
    p: &mut Painter,
    pictures: Option<&Result<Arc<Pictures>, String>>,
    pixel: [u32; 2],
    run: Option<&ScenePixel>,
    done: bool,
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    let ppp = p.ppp;
    let (pics, side) = scene_layout(size, ppp);
    match pictures {
        Some(Ok(pics_fb)) => {
            for (r, fb, (en, de)) in [
                (
                    pics[0],
                    &pics_fb.correct,
                    (
                        "perspective-correct: (s/w, t/w, 1/w) interpolated",
                        "perspektivisch korrekt: (s/w, t/w, 1/w) interpoliert",
                    ),
                ),
                (
                    pics[1],
                    &pics_fb.affine,
                    (
                        "affine: (s, t) interpolated on the screen",
                        "affin: (s, t) auf dem Bildschirm interpoliert",
                    ),
                ),
            ] {
                paste_fb(p, fb, r, pal);
                // The caption as long as it fits over the picture, else its first words.
                let full = lang.pick(en, de);
                let caption = if p.text_width(full, 11.0) <= r[2] - r[0] {
                    full
                } else {
                    full.split(':').next().unwrap_or(full)
                };
                p.text(
                    [r[0], r[1] - 5.0 * ppp],
                    caption,
                    11.0,
                    pal.text,
                    Align::Left,
                );
                let scale = (r[2] - r[0]) / PICTURE_W as f32;
                let (x0, y0) = (
                    r[0] + pixel[0] as f32 * scale,
                    r[1] + pixel[1] as f32 * scale,
                );
                let mark = Color::from_rgba8(255, 40, 200, 255);
                p.rect_outline(
                    [x0 - 1.5, y0 - 1.5],
                    [x0 + scale + 1.5, y0 + scale + 1.5],
                    mark,
                    2.0,
                );
            }
        }
        Some(Err(e)) => {
            p.text([pics[0][0], pics[0][1]], e, 12.0, pal.warn, Align::Left);
        }
        None => {}
    }
    let Some(run) = run else { return };
    let x = side[0];
    let mut y = side[1] + 14.0 * ppp;
    let line = |p: &mut Painter, y: &mut f32, text: &str, colour: Color| {
        p.text([x, *y], text, 12.0, colour, Align::Left);
        *y += 17.0 * ppp;
    };
    let head = format!(
        "{} ({}, {})",
        lang.pick("Pixel", "Pixel"),
        pixel[0],
        pixel[1]
    );
    line(p, &mut y, &head, pal.text);
    let Some(tx) = &run.pixel.texel else {
        let t = if run.pixel.winner.is_some() {
            lang.pick("no texture here", "hier keine Textur")
        } else {
            lang.pick("background: no fragment", "Hintergrund: kein Fragment")
        };
        line(p, &mut y, t, pal.muted);
        return;
    };
    if tx.kind != "image" {
        let d = tx.direction.unwrap_or_default();
        let what = if tx.kind == "cube" {
            lang.pick("cube map, by the position", "Cube-Map, nach der Position")
        } else {
            lang.pick(
                "environment, by r = 2(n̂·v̂)n̂ − v̂",
                "Umgebung, nach r = 2(n̂·v̂)n̂ − v̂",
            )
        };
        line(p, &mut y, what, pal.muted);
        line(
            p,
            &mut y,
            &format!("d = ({}, {}, {})", f(d[0], 3), f(d[1], 3), f(d[2], 3)),
            pal.text,
        );
        line(
            p,
            &mut y,
            &format!(
                "{} {}: (s, t) = ({}, {})",
                lang.pick("face", "Seite"),
                tx.face.clone().unwrap_or_default(),
                f(tx.st[0], 3),
                f(tx.st[1], 3)
            ),
            pal.chosen,
        );
        let cube_rect = [x, y, side[2], side[3]];
        let map = CubeMap::directions(8);
        let face = tx
            .face
            .as_deref()
            .and_then(|l| Face::ALL.into_iter().find(|f| f.label() == l));
        draw_unfolded(
            p,
            &map,
            face.map(|f| (f, tx.st[0], tx.st[1])),
            None,
            cube_rect,
            pal,
        );
        return;
    }
    line(
        p,
        &mut y,
        &format!("(s, t) = ({}, {})", f(tx.st[0], 4), f(tx.st[1], 4)),
        pal.text,
    );
    let d = tx.derivatives;
    for (axis, a, b) in [("x", d[0], d[1]), ("y", d[2], d[3])] {
        let t = format!("∂(s, t)/∂{axis} = ({}, {})", f(a, 4), f(b, 4));
        line(p, &mut y, &t, pal.muted);
    }
    let (lo, hi, w) = tx.levels;
    let lv = if lo == hi {
        format!(
            "λ = {}: {} {lo}",
            f(tx.lambda, 3),
            lang.pick("level", "Stufe")
        )
    } else {
        format!(
            "λ = {}: {} {lo} {} {hi}, {} {}",
            f(tx.lambda, 3),
            lang.pick("levels", "Stufen"),
            lang.pick("and", "und"),
            lang.pick("weight", "Gewicht"),
            f(w, 3)
        )
    };
    line(p, &mut y, &lv, pal.chosen);
    let Some(tex) = &run.texture else { return };
    let level = &tex.levels[lo.min(tex.levels.len() - 1)];
    let u = tx.st[0] - tx.st[0].floor();
    let v = tx.st[1] - tx.st[1].floor();
    let room = (side[3] - y - 100.0 * ppp).max(60.0 * ppp);
    let box_side = room.min(side[2] - x).max(60.0 * ppp);
    let r = [x, y + 4.0 * ppp, x + box_side, y + 4.0 * ppp + box_side];
    draw_texels(
        p,
        level,
        [u * f64::from(level.width), v * f64::from(level.height)],
        &tx.texels,
        r,
        6,
        done,
        pal,
    );
    let pyramid_top = r[3] + 26.0 * ppp;
    draw_pyramid(
        p,
        tex,
        (lo, hi),
        [x, pyramid_top, side[2], side[3]],
        pal,
        lang,
    );
}

/// A zoomed window of `n × n` texels of `img` around `uv` (texel units), its grid, the sample
/// point and the taps with their weights.
#[allow(clippy::too_many_arguments)]
fn draw_texels(
    p: &mut Painter,
    img: &Image,
    uv: [f64; 2],
    taps: &[([u32; 2], f64)],
    r: [f32; 4],
    n: i64,
    show_weights: bool,
    pal: &Palette,
) {
    let n = n.min(i64::from(img.width.max(img.height))).max(1);
    let (cx, cy) = (uv[0].floor() as i64, uv[1].floor() as i64);
    let i0 = (cx - n / 2).clamp(0, (i64::from(img.width) - n).max(0));
    let j0 = (cy - n / 2).clamp(0, (i64::from(img.height) - n).max(0));
    let nx = n.min(i64::from(img.width));
    let ny = n.min(i64::from(img.height));
    let cell = ((r[2] - r[0]) / nx as f32).min((r[3] - r[1]) / ny as f32);
    let to_px = |i: f64, j: f64| -> [f32; 2] {
        [
            r[0] + ((i - i0 as f64) as f32) * cell,
            r[1] + ((ny as f64 - (j - j0 as f64)) as f32) * cell,
        ]
    };
    for j in j0..j0 + ny {
        for i in i0..i0 + nx {
            let a = to_px(i as f64, (j + 1) as f64);
            let b = to_px((i + 1) as f64, j as f64);
            p.rect(a, b, texel_colour(img.texel(i as u32, j as u32)));
            p.rect_outline(a, b, with_alpha(pal.grid, 0.9), 1.0);
            // The texel centre.
            let c = to_px(i as f64 + 0.5, j as f64 + 0.5);
            p.disc(c, 1.8, with_alpha(pal.muted, 0.8));
        }
    }
    let colours = tap_colours(pal);
    for (k, ([i, j], w)) in taps.iter().enumerate() {
        let (i, j) = (i64::from(*i), i64::from(*j));
        if i < i0 || i >= i0 + nx || j < j0 || j >= j0 + ny {
            continue;
        }
        let a = to_px(i as f64, (j + 1) as f64);
        let b = to_px((i + 1) as f64, j as f64);
        let c = colours[k % 4];
        p.rect_outline([a[0] + 2.0, a[1] + 2.0], [b[0] - 2.0, b[1] - 2.0], c, 3.0);
        if show_weights {
            let mid = to_px(i as f64 + 0.5, j as f64 + 0.5);
            p.label(
                [mid[0], mid[1] + 12.0 * p.ppp],
                &f(*w, 3),
                pal.tag_in(c, 11.0, 0.9),
                Align::Center,
            );
        }
    }
    if uv[0] >= i0 as f64
        && uv[0] <= (i0 + nx) as f64
        && uv[1] >= j0 as f64
        && uv[1] <= (j0 + ny) as f64
    {
        let s = to_px(uv[0], uv[1]);
        p.disc(s, 5.0, Color::from_rgba8(255, 40, 200, 255));
        p.circle(s, 5.0, pal.bg, 1.5);
    }
    let caption = format!("i = {}…{}, j = {}…{}", i0, i0 + nx - 1, j0, j0 + ny - 1);
    p.text(
        [r[0], r[1] + ny as f32 * cell + 14.0 * p.ppp],
        &caption,
        11.0,
        pal.muted,
        Align::Left,
    );
}

/// The mip pyramid: each level as a square of decreasing size, the levels in use outlined.
fn draw_pyramid(
    p: &mut Painter,
    tex: &Texture,
    used: (usize, usize),
    r: [f32; 4],
    pal: &Palette,
    lang: Lang,
) {
    let ppp = p.ppp;
    let top = r[1] + 14.0 * ppp;
    // Too little room below the texels (a small window): no pyramid rather than a smudge.
    if r[3] - top < 40.0 * ppp {
        return;
    }
    p.text(
        [r[0], r[1] + 6.0 * ppp],
        lang.pick("mip pyramid", "Mip-Pyramide"),
        11.0,
        pal.muted,
        Align::Left,
    );
    let avail = (r[3] - top - 16.0 * ppp).max(8.0);
    let mut x = r[0];
    let mut side = avail.min(64.0 * ppp);
    for (l, img) in tex.levels.iter().enumerate() {
        if x + side > r[2] || side < 2.0 {
            break;
        }
        let (a, b) = ([x, top], [x + side, top + side]);
        // The level drawn texel by texel, at most 32 across.
        // At most 32 texels across, and none thinner than 2 pixels (tiny-skia's anti-aliased
        // fill asserts on slivers).
        let n = img.width.min(32).min((side / 2.0).max(1.0) as u32).max(1);
        let step = img.width.div_ceil(n).max(1);
        let cell = side / (img.width / step).max(1) as f32;
        for jj in 0..(img.height / step).max(1) {
            for ii in 0..(img.width / step).max(1) {
                let t = img.texel(ii * step, jj * step);
                let y1 = top + side - (jj as f32 + 1.0) * cell;
                p.rect(
                    [x + ii as f32 * cell, y1],
                    [x + (ii as f32 + 1.0) * cell, y1 + cell],
                    texel_colour(t),
                );
            }
        }
        let on = l == used.0 || l == used.1;
        p.rect_outline(
            a,
            b,
            if on { pal.chosen } else { pal.axis },
            if on { 3.0 } else { 1.0 },
        );
        p.text(
            [x + side / 2.0, top + side + 12.0 * ppp],
            &l.to_string(),
            10.0,
            if on { pal.chosen } else { pal.muted },
            Align::Center,
        );
        x += side + 6.0 * ppp;
        side *= 0.5;
    }
}

fn draw_sample(
    p: &mut Painter,
    s: &Sampled,
    done: bool,
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    let ppp = p.ppp;
    let input: cg_core::texture::traces::SampleInput =
        serde_json::from_value(s.trace.input.clone()).unwrap_or_default();
    let n = match input.texture {
        cg_core::texture::traces::TextureSource::Checker(n) => n.clamp(1, 16) as u32,
        cg_core::texture::traces::TextureSource::File(_) => 4,
    };
    let Ok(img) = Image::checker(u64::from(n)) else {
        return;
    };
    let margin = 30.0 * ppp;
    let side = (size[0] * 0.62 - 2.0 * margin)
        .min(size[1] - 2.0 * margin - 20.0 * ppp)
        .max(60.0);
    let r = [margin, margin, margin + side, margin + side];
    let fp = &s.footprint;
    let taps = fp.taps();
    draw_texels(
        p,
        &img,
        fp.uv,
        if done { &taps } else { &[] },
        r,
        i64::from(n),
        done,
        pal,
    );
    // s and t axes.
    p.text(
        [r[0], r[3] + 28.0 * ppp],
        "s′ = 0",
        11.0,
        pal.muted,
        Align::Left,
    );
    p.text(
        [r[2], r[3] + 28.0 * ppp],
        "1",
        11.0,
        pal.muted,
        Align::Right,
    );
    p.text(
        [r[0] - 6.0 * ppp, r[1] + 4.0 * ppp],
        "t′ = 1",
        11.0,
        pal.muted,
        Align::Right,
    );
    let x = r[2] + 24.0 * ppp;
    let mut y = r[1] + 10.0 * ppp;
    let mut put = |p: &mut Painter, t: &str, c: Color| {
        p.text([x, y], t, 12.0, c, Align::Left);
        y += 18.0 * ppp;
    };
    put(
        p,
        &format!("(s, t) = ({}, {})", f(input.s, 4), f(input.t, 4)),
        pal.text,
    );
    put(
        p,
        &format!(
            "(s′, t′) = ({}, {})",
            f(s.st_wrapped[0], 4),
            f(s.st_wrapped[1], 4)
        ),
        pal.text,
    );
    put(
        p,
        &format!("(u, v) = ({}, {})", f(fp.uv[0], 4), f(fp.uv[1], 4)),
        pal.text,
    );
    if !done {
        return;
    }
    if fp.filter == cg_core::texture::Filter::Bilinear {
        put(
            p,
            &format!("α = {}, β = {}", f(fp.alpha, 4), f(fp.beta, 4)),
            pal.chosen,
        );
    }
    let colours = tap_colours(pal);
    let names = ["(1−α)(1−β)", "α(1−β)", "(1−α)β", "αβ"];
    for (k, ([i, j], w)) in taps.iter().enumerate() {
        let name = if taps.len() == 1 { "1" } else { names[k] };
        put(
            p,
            &format!("({i}, {j}): {name} = {}", f(*w, 4)),
            colours[k % 4],
        );
    }
    let c = s.color;
    put(
        p,
        &format!(
            "C = ({}, {}, {}, {})",
            f(c[0], 3),
            f(c[1], 3),
            f(c[2], 3),
            f(c[3], 3)
        ),
        pal.text,
    );
    p.rect(
        [x, y - 6.0 * ppp],
        [x + 60.0 * ppp, y + 30.0 * ppp],
        Color::from_rgba8(c[0] as u8, c[1] as u8, c[2] as u8, 255),
    );
    p.rect_outline(
        [x, y - 6.0 * ppp],
        [x + 60.0 * ppp, y + 30.0 * ppp],
        pal.axis,
        1.0,
    );
    let _ = lang;
}

fn draw_mip(p: &mut Painter, m: &MipLevel, done: bool, size: [f32; 2], pal: &Palette, lang: Lang) {
    let ppp = p.ppp;
    let margin = 24.0 * ppp;
    let base = (size[1] * 0.55).min(size[0] * 0.4);
    let mut x = margin;
    let top = margin + 20.0 * ppp;
    let [w0, h0] = m.sizes[0];
    for (l, [w, h]) in m.sizes.iter().enumerate() {
        let sw = base * *w as f32 / w0 as f32;
        let sh = base * *h as f32 / w0.max(h0) as f32;
        if x + sw.max(4.0) > size[0] - margin {
            break;
        }
        let used = done && (l == m.level_lo || l == m.level_hi);
        let a = [x, top + base - sh];
        let b = [x + sw.max(2.0), top + base];
        p.rect(
            a,
            b,
            with_alpha(pal.candidate, if used { 0.55 } else { 0.18 }),
        );
        p.rect_outline(
            a,
            b,
            if used { pal.chosen } else { pal.axis },
            if used { 3.0 } else { 1.0 },
        );
        p.text(
            [x, top + base + 16.0 * ppp],
            &l.to_string(),
            11.0,
            pal.text,
            Align::Left,
        );
        if sw > 28.0 * ppp {
            p.text(
                [x, top + base + 30.0 * ppp],
                &format!("{w}×{h}"),
                10.0,
                pal.muted,
                Align::Left,
            );
        }
        x += sw.max(2.0) + 8.0 * ppp;
    }
    // λ on a ruler of the levels.
    let ry = top + base + 70.0 * ppp;
    let (rx0, rx1) = (margin, size[0] - margin);
    let last = (m.sizes.len() - 1) as f64;
    let to_x = |l: f64| rx0 + (rx1 - rx0) * ((l + 1.0) / (last + 2.0)) as f32;
    p.line([rx0, ry], [rx1, ry], pal.axis, 1.5, None);
    for l in 0..m.sizes.len() {
        let xx = to_x(l as f64);
        p.line(
            [xx, ry - 5.0 * ppp],
            [xx, ry + 5.0 * ppp],
            pal.axis,
            1.5,
            None,
        );
        p.text(
            [xx, ry + 18.0 * ppp],
            &l.to_string(),
            11.0,
            pal.muted,
            Align::Center,
        );
    }
    p.text([rx0, ry - 14.0 * ppp], "λ", 12.0, pal.text, Align::Left);
    if !done {
        return;
    }
    let lx = to_x(m.lambda.clamp(-1.0, last + 1.0));
    p.disc([lx, ry], 6.0, pal.chosen);
    let t = format!(
        "λ = log₂ ρ = {}: {} {} / {} (w = {})",
        f(m.lambda, 3),
        lang.pick("levels", "Stufen"),
        m.level_lo,
        m.level_hi,
        f(m.weight, 3)
    );
    p.label(
        [lx, ry - 22.0 * ppp],
        &t,
        pal.tag_in(pal.chosen, 12.0, 0.9),
        Align::Center,
    );
}

/// The cube unfolded as a cross (−x, +z, +x, −z in a row, +y above and −y below +z), each
/// face drawn from `map`; the hit face outlined with its (s, t), and a second point (the
/// correct one beside the pitfall's).
fn draw_unfolded(
    p: &mut Painter,
    map: &CubeMap,
    hit: Option<(Face, f64, f64)>,
    other: Option<(Face, f64, f64)>,
    r: [f32; 4],
    pal: &Palette,
) {
    let ppp = p.ppp;
    let cell = ((r[2] - r[0]) / 4.0)
        .min((r[3] - r[1] - 10.0 * ppp) / 3.0)
        .max(10.0);
    // (face, column, row) of the cross.
    let places = [
        (Face::NegX, 0, 1),
        (Face::PosZ, 1, 1),
        (Face::PosX, 2, 1),
        (Face::NegZ, 3, 1),
        (Face::PosY, 1, 0),
        (Face::NegY, 1, 2),
    ];
    // Each face is drawn as seen from inside the cube looking along its axis, with t up as
    // the table defines it; the OpenGL faces then meet at their edges in the cross.
    for (face, col, row) in places {
        let (x0, y0) = (r[0] + col as f32 * cell, r[1] + row as f32 * cell);
        let img = &map.faces[face as usize];
        let n = img.width;
        // Whole texels of at least 2 pixels (tiny-skia asserts on slivers).
        let step = if cell / n as f32 >= 2.0 { 1 } else { n };
        let c = cell / (n / step) as f32;
        for j in (0..n).step_by(step as usize) {
            for i in (0..n).step_by(step as usize) {
                // The cross shows the outside view: s runs right, t runs down (OpenGL's
                // faces have t pointing down the image as seen from the centre).
                let t = img.texel((i + step / 2).min(n - 1), (j + step / 2).min(n - 1));
                let (xa, ya) = (x0 + (i / step) as f32 * c, y0 + (j / step) as f32 * c);
                p.rect([xa, ya], [xa + c, ya + c], texel_colour(t));
            }
        }
        let on = hit.is_some_and(|h| h.0 == face);
        p.rect_outline(
            [x0, y0],
            [x0 + cell, y0 + cell],
            if on { pal.chosen } else { pal.axis },
            if on { 3.0 } else { 1.0 },
        );
        p.label(
            [x0 + cell / 2.0, y0 + cell / 2.0],
            face.label(),
            pal.tag(12.0, 0.75),
            Align::Center,
        );
        let mark = |p: &mut Painter, (fc, s, t): (Face, f64, f64), colour: Color| {
            if fc == face {
                let q = [x0 + s as f32 * cell, y0 + t as f32 * cell];
                p.disc(q, 5.0, colour);
                p.circle(q, 5.0, pal.bg, 1.5);
            }
        };
        if let Some(h) = hit {
            mark(p, h, Color::from_rgba8(255, 40, 200, 255));
        }
        if let Some(o) = other {
            mark(p, o, pal.ideal);
        }
    }
}

fn draw_cube(
    p: &mut Painter,
    c: &CubeLookup,
    done: bool,
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    let ppp = p.ppp;
    let map = CubeMap::directions(8);
    let r = [
        16.0 * ppp,
        16.0 * ppp,
        size[0] - 16.0 * ppp,
        size[1] - 40.0 * ppp,
    ];
    let hit = done.then(|| (c.face, c.s.to_f64(), c.t.to_f64()));
    let other = (done && (c.correct.1 != c.s || c.correct.2 != c.t))
        .then(|| (c.correct.0, c.correct.1.to_f64(), c.correct.2.to_f64()));
    draw_unfolded(p, &map, hit, other, r, pal);
    let text = if done {
        let mut t = format!(
            "{} {}: (s, t) = ({}, {})",
            lang.pick("face", "Seite"),
            c.face.label(),
            c.s,
            c.t
        );
        if other.is_some() {
            use std::fmt::Write as _;
            let _ = write!(
                t,
                "  —  OpenGL: ({}, {}) {}",
                c.correct.1,
                c.correct.2,
                lang.pick("(turned by 180°)", "(um 180° gedreht)")
            );
        }
        t
    } else {
        lang.pick(
            "the face by the largest |component|",
            "die Seite nach der betragsgrößten Komponente",
        )
        .to_string()
    };
    p.text(
        [r[0], size[1] - 14.0 * ppp],
        &text,
        12.0,
        pal.text,
        Align::Left,
    );
}

/// The unit square of texture space with a checkerboard, the point `(s, t)` and (outside)
/// where repeat takes it.
fn draw_unit_square(
    p: &mut Painter,
    st: [f64; 2],
    done: bool,
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    let lo = [st[0].min(0.0).floor() - 0.25, st[1].min(0.0).floor() - 0.25];
    let hi = [st[0].max(1.0).ceil() + 0.25, st[1].max(1.0).ceil() + 0.25];
    let view = View::fit(lo, hi, size, 30.0 * p.ppp, false);
    for j in 0..8 {
        for i in 0..8 {
            let (a, b) = (
                view.to_px([f64::from(i) / 8.0, f64::from(j + 1) / 8.0]),
                view.to_px([f64::from(i + 1) / 8.0, f64::from(j) / 8.0]),
            );
            let c = if (i + j) % 2 == 0 {
                Color::WHITE
            } else {
                Color::from_rgba8(40, 40, 40, 255)
            };
            p.rect(a, b, with_alpha(c, 0.8));
        }
    }
    p.rect_outline(
        view.to_px([0.0, 1.0]),
        view.to_px([1.0, 0.0]),
        pal.axis,
        1.5,
    );
    p.text(
        view.to_px([0.0, -0.08]),
        "0",
        11.0,
        pal.muted,
        Align::Center,
    );
    p.text(
        view.to_px([1.0, -0.08]),
        "s = 1",
        11.0,
        pal.muted,
        Align::Center,
    );
    p.text(
        view.to_px([-0.05, 1.0]),
        "t = 1",
        11.0,
        pal.muted,
        Align::Right,
    );
    if !done {
        return;
    }
    let at = view.to_px(st);
    p.disc(at, 6.0, Color::from_rgba8(255, 40, 200, 255));
    p.label(
        [at[0] + 8.0 * p.ppp, at[1] - 12.0 * p.ppp],
        &format!("(s, t) = ({}, {})", f(st[0], 3), f(st[1], 3)),
        pal.tag(12.0, 0.9),
        Align::Left,
    );
    let w = [st[0] - st[0].floor(), st[1] - st[1].floor()];
    if w[0].to_bits() != st[0].to_bits() || w[1].to_bits() != st[1].to_bits() {
        let q = view.to_px(w);
        p.line(at, q, pal.muted, 1.2, Some(4.0));
        p.disc(q, 4.0, pal.chosen);
        p.label(
            [q[0] + 8.0 * p.ppp, q[1] + 12.0 * p.ppp],
            &format!(
                "{} ({}, {})",
                lang.pick("repeat:", "wiederholt:"),
                f(w[0], 3),
                f(w[1], 3)
            ),
            pal.tag_in(pal.chosen, 11.0, 0.9),
            Align::Left,
        );
    }
}

/// The side view of perspective-correct interpolation: the eye at the origin, the screen at
/// depth 1, the edge from depth z₁ to z₂; the point at β on the screen, its ray meeting the
/// edge at α, and the affine guess at β on the edge.
fn draw_perspective(
    p: &mut Painter,
    input: &PerspectiveInput,
    r: &Perspective,
    done: bool,
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    let ppp = p.ppp;
    let (z1, z2) = (input.z1.to_f64(), input.z2.to_f64());
    // The edge runs from height +1 at z₁ to −1 at z₂ (the heights do not matter for α).
    let (p1, p2) = ([z1, 1.0], [z2, -1.0]);
    let zmax = z1.max(z2) * 1.1;
    let view = View::fit([-0.3, -1.4], [zmax, 1.4], size, 34.0 * ppp, false);
    let eye = view.to_px([0.0, 0.0]);
    p.disc(eye, 5.0, pal.text);
    p.text(
        [eye[0], eye[1] + 18.0 * ppp],
        lang.pick("eye", "Auge"),
        11.0,
        pal.muted,
        Align::Center,
    );
    // The screen at depth 1.
    p.line(
        view.to_px([1.0, -1.3]),
        view.to_px([1.0, 1.3]),
        pal.axis,
        2.0,
        None,
    );
    p.text(
        view.to_px([1.0, 1.35]),
        lang.pick("screen", "Bildschirm"),
        11.0,
        pal.muted,
        Align::Center,
    );
    // The edge and its end points.
    p.line(view.to_px(p1), view.to_px(p2), pal.accent, 2.5, None);
    p.disc(view.to_px(p1), 4.0, pal.accent);
    p.disc(view.to_px(p2), 4.0, pal.accent);
    p.text(
        view.to_px([z1, 1.12]),
        &format!("P₁ (z₁ = {}, S₁ = {})", input.z1, input.s1),
        11.0,
        pal.accent,
        Align::Center,
    );
    p.text(
        view.to_px([z2, -1.2]),
        &format!("P₂ (z₂ = {}, S₂ = {})", input.z2, input.s2),
        11.0,
        pal.accent,
        Align::Center,
    );
    // The projections onto the screen.
    let s1 = [1.0, p1[1] / z1];
    let s2 = [1.0, p2[1] / z2];
    for (a, b) in [(p1, s1), (p2, s2)] {
        p.line(
            eye,
            view.to_px(a),
            with_alpha(pal.muted, 0.6),
            1.0,
            Some(4.0),
        );
        p.disc(view.to_px(b), 3.0, pal.muted);
    }
    let beta = input.beta.to_f64();
    let sb = [1.0, (1.0 - beta) * s1[1] + beta * s2[1]];
    p.disc(view.to_px(sb), 5.0, Color::from_rgba8(255, 40, 200, 255));
    p.label(
        [view.to_px(sb)[0] - 8.0 * ppp, view.to_px(sb)[1]],
        &format!("β = {}", input.beta),
        pal.tag(11.0, 0.9),
        Align::Right,
    );
    if !done {
        return;
    }
    let alpha = r.correct_alpha.to_f64();
    let hit = [
        p1[0] + alpha * (p2[0] - p1[0]),
        p1[1] + alpha * (p2[1] - p1[1]),
    ];
    // The ray through the screen point, on to the edge.
    p.line(eye, view.to_px(hit), pal.chosen, 1.8, None);
    p.disc(view.to_px(hit), 6.0, pal.chosen);
    p.label(
        [
            view.to_px(hit)[0] + 10.0 * ppp,
            view.to_px(hit)[1] - 10.0 * ppp,
        ],
        &format!("α = {}, S = {}", r.correct_alpha, {
            let one = cg_core::Rational::int(1);
            let oa = &one - &r.correct_alpha;
            &(&oa * &input.s1) + &(&r.correct_alpha * &input.s2)
        }),
        pal.tag_in(pal.chosen, 12.0, 0.9),
        Align::Left,
    );
    let aff = [
        p1[0] + beta * (p2[0] - p1[0]),
        p1[1] + beta * (p2[1] - p1[1]),
    ];
    p.disc(view.to_px(aff), 5.0, pal.warn);
    p.label(
        [
            view.to_px(aff)[0] + 10.0 * ppp,
            view.to_px(aff)[1] + 14.0 * ppp,
        ],
        &format!("{} S = {}", lang.pick("affine:", "affin:"), r.s_affine),
        pal.tag_in(pal.warn, 11.0, 0.9),
        Align::Left,
    );
    if r.alpha != r.correct_alpha {
        p.text(
            [20.0 * ppp, size[1] - 16.0 * ppp],
            &format!(
                "{} α = {} ≠ {}",
                lang.pick(
                    "Pitfall: the printed formula gives",
                    "Falle: die abgedruckte Formel ergibt"
                ),
                r.alpha,
                r.correct_alpha
            ),
            12.0,
            pal.warn,
            Align::Left,
        );
    }
}
