//! The CIE 1931 chromaticity diagram: the spectral locus with wavelength ticks, the purple line,
//! the gamut triangles of CIE RGB, sRGB and a user's matrix, the region where CIE RGB needs a
//! negative weight (hatched), an approximate colour fill and the current colour.

use crate::canvas::Tag;
use crate::canvas::{Align, CanvasTexture, Painter, Palette, View, hash_of, with_alpha};
use cg_core::Lang;
use cg_core::colour::spectral::{self, GamutTriangle};
use cg_core::colour::{RgbSpace, matrix};
use cg_core::trace::format_decimal;
use serde::Serialize;
use tiny_skia::{
    Color, FillRule, Mask, Paint, PathBuilder, Pixmap, PixmapPaint, Stroke, Transform,
};

/// What the diagram shows.
#[derive(Debug, Clone, Serialize)]
pub struct DiagramData {
    /// The colour's chromaticity (none for black or an invalid input).
    pub xy: Option<[f64; 2]>,
    /// Its screen colour.
    pub colour: Option<[u8; 3]>,
    /// The RGB space in use (a user's matrix adds its triangle).
    pub space: Option<RgbSpace>,
    /// Fill the locus with approximate colours.
    pub fill: bool,
    /// Dark theme.
    pub dark: bool,
    /// Language of the labels.
    pub lang: Lang,
    /// Decimal places of the numbers.
    pub decimals: usize,
}

/// The diagram's texture, its cached colour fill and its last placement.
#[derive(Default)]
pub struct DiagramCanvas {
    texture: CanvasTexture,
    fill: Option<(u64, Pixmap)>,
    last_view: Option<(egui::Rect, View, f32)>,
}

/// The model region shown: the whole horseshoe with room for the labels.
const LO: [f64; 2] = [-0.03, -0.06];
const HI: [f64; 2] = [0.80, 0.875];

/// The wavelengths with a tick, and those with a label too.
const TICKS: [f64; 21] = [
    380.0, 450.0, 460.0, 470.0, 480.0, 490.0, 500.0, 510.0, 520.0, 530.0, 540.0, 550.0, 560.0,
    570.0, 580.0, 590.0, 600.0, 610.0, 620.0, 640.0, 700.0,
];
const LABELLED: [f64; 15] = [
    470.0, 480.0, 490.0, 500.0, 510.0, 520.0, 530.0, 540.0, 550.0, 560.0, 570.0, 580.0, 590.0,
    600.0, 620.0,
];

fn rgb(r: u8, g: u8, b: u8) -> Color {
    Color::from_rgba8(r, g, b, 255)
}

fn paint(c: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(c);
    p.anti_alias = true;
    p
}

fn path_of(pts: &[[f32; 2]], close: bool) -> Option<tiny_skia::Path> {
    let mut pb = crate::canvas::path_through(pts);
    if close {
        pb.close();
    }
    pb.finish()
}

impl DiagramCanvas {
    /// The diagram filling the rest of `ui`.
    pub fn ui(&mut self, ui: &mut egui::Ui, data: &DiagramData) {
        let rect = ui.available_rect_before_wrap();
        ui.allocate_rect(rect, egui::Sense::hover());
        let ppp = ui.ctx().pixels_per_point();
        let size = [rect.width() * ppp, rect.height() * ppp];
        let view = View::fit(LO, HI, size, 8.0 * ppp, false);
        self.last_view = Some((rect, view, ppp));
        let key = hash_of(data, 0x00C0_10A5);
        let fill = &mut self.fill;
        self.texture
            .show(ui, rect, key, |p| draw(p, &view, data, fill));
    }

    /// The screen position of `xy` in the last frame.
    pub fn screen_of(&self, xy: [f64; 2]) -> Option<egui::Pos2> {
        let (rect, view, ppp) = self.last_view?;
        let px = view.to_px(xy);
        Some(egui::pos2(
            rect.min.x + px[0] / ppp,
            rect.min.y + px[1] / ppp,
        ))
    }

    /// The diagram as last drawn, PNG-encoded.
    pub fn png(&self) -> Option<&[u8]> {
        self.texture.last_png()
    }
}

/// The approximate colours inside the locus, cached for the canvas size and theme.
fn fill_colours(
    p: &mut Painter,
    view: &View,
    locus: &[[f32; 2]],
    bg: Color,
    cache: &mut Option<(u64, Pixmap)>,
) {
    let (w, h) = (p.pixmap.width(), p.pixmap.height());
    let key = hash_of(&(w, h, view.scale, view.x0, view.y_top, bg.red()), 1);
    if cache.as_ref().map(|c| c.0) != Some(key) {
        let (Some(mut img), Some(mut mask), Some(mut out)) =
            (Pixmap::new(w, h), Mask::new(w, h), Pixmap::new(w, h))
        else {
            return;
        };
        let (x0, x1) = locus
            .iter()
            .fold((f32::MAX, f32::MIN), |(a, b), q| (a.min(q[0]), b.max(q[0])));
        let (y0, y1) = locus
            .iter()
            .fold((f32::MAX, f32::MIN), |(a, b), q| (a.min(q[1]), b.max(q[1])));
        let clampx = |v: f32| (v.max(0.0) as u32).min(w);
        let clampy = |v: f32| (v.max(0.0) as u32).min(h);
        let bgc = bg.to_color_u8();
        let mix = |c: u8, b: u8| (f32::from(c) * 0.82 + f32::from(b) * 0.18).round() as u8;
        let pixels = img.pixels_mut();
        for y in clampy(y0)..clampy(y1 + 1.0) {
            for x in clampx(x0)..clampx(x1 + 1.0) {
                let xy = view.from_px([x as f32 + 0.5, y as f32 + 0.5]);
                if let Some(c) = spectral::approx_screen_colour(xy)
                    && let Some(px) = tiny_skia::PremultipliedColorU8::from_rgba(
                        mix(c[0], bgc.red()),
                        mix(c[1], bgc.green()),
                        mix(c[2], bgc.blue()),
                        255,
                    )
                {
                    pixels[(y * w + x) as usize] = px;
                }
            }
        }
        if let Some(path) = path_of(locus, true) {
            mask.fill_path(&path, FillRule::Winding, true, Transform::identity());
        }
        out.draw_pixmap(
            0,
            0,
            img.as_ref(),
            &PixmapPaint::default(),
            Transform::identity(),
            Some(&mask),
        );
        *cache = Some((key, out));
    }
    if let Some((_, out)) = cache {
        p.paste(out, [0, 0]);
    }
}

/// Hatches the part of the locus outside the triangle `tri` (even-odd: locus minus triangle).
fn hatch_outside(p: &mut Painter, locus: &[[f32; 2]], tri: &[[f32; 2]; 3], colour: Color) {
    let (w, h) = (p.pixmap.width(), p.pixmap.height());
    let Some(mut mask) = Mask::new(w, h) else {
        return;
    };
    let mut pb = crate::canvas::path_through(locus);
    pb.close();
    pb.move_to(tri[0][0], tri[0][1]);
    pb.line_to(tri[1][0], tri[1][1]);
    pb.line_to(tri[2][0], tri[2][1]);
    pb.close();
    let Some(region) = pb.finish() else {
        return;
    };
    mask.fill_path(&region, FillRule::EvenOdd, true, Transform::identity());
    let step = 7.0 * p.ppp;
    let (wf, hf) = (w as f32, h as f32);
    let mut lines = PathBuilder::new();
    let mut c = -hf;
    while c < wf {
        lines.move_to(c, hf);
        lines.line_to(c + hf, 0.0);
        c += step;
    }
    if let Some(lines) = lines.finish() {
        let stroke = Stroke {
            width: 1.0 * p.ppp,
            ..Stroke::default()
        };
        p.pixmap.stroke_path(
            &lines,
            &paint(colour),
            &stroke,
            Transform::identity(),
            Some(&mask),
        );
    }
}

/// The unit outward normal of the locus at `nm` in pixels (away from white E).
fn outward(view: &View, nm: f64) -> Option<[f32; 2]> {
    let a = view.to_px(spectral::wavelength_xy((nm - 2.0).max(spectral::NM_MIN))?);
    let b = view.to_px(spectral::wavelength_xy((nm + 2.0).min(spectral::NM_MAX))?);
    let at = view.to_px(spectral::wavelength_xy(nm)?);
    let e = view.to_px(matrix::WHITE_E);
    let (tx, ty) = (b[0] - a[0], b[1] - a[1]);
    let len = tx.hypot(ty);
    if len <= 0.0 {
        return None;
    }
    let mut n = [ty / len, -tx / len];
    if n[0] * (at[0] - e[0]) + n[1] * (at[1] - e[1]) < 0.0 {
        n = [-n[0], -n[1]];
    }
    Some(n)
}

/// A label whose box sits `gap` pixels beyond `at` along the unit direction `n`.
#[allow(clippy::too_many_arguments)]
fn label_beyond(
    p: &mut Painter,
    at: [f32; 2],
    n: [f32; 2],
    gap: f32,
    s: &str,
    size: f32,
    fg: Color,
    bg: Color,
) {
    let w = p.text_width(s, size);
    let h = size * p.ppp * 1.2;
    let reach = gap * p.ppp + n[0].abs() * w / 2.0 + n[1].abs() * h / 2.0;
    let c = [at[0] + n[0] * reach, at[1] + n[1] * reach];
    p.label(c, s, Tag::new(size, fg, bg), Align::Center);
}

/// A white point's cross, on a halo of `halo` so that it stays visible over the pale fill near
/// the white point in either theme.
fn cross(p: &mut Painter, at: [f32; 2], colour: Color, halo: Color) {
    let r = 4.5 * p.ppp;
    for (c, w) in [(halo, 4.0), (colour, 1.6)] {
        p.line([at[0] - r, at[1]], [at[0] + r, at[1]], c, w, None);
        p.line([at[0], at[1] - r], [at[0], at[1] + r], c, w, None);
    }
}

/// The style of a triangle: colour, width, dash, legend text.
fn triangle_style(name: &str, pal: &Palette, lang: Lang) -> (Color, Option<f32>, String) {
    match name {
        "cie-rgb" => (
            pal.text,
            None,
            lang.pick("CIE 1931 RGB (white E)", "CIE-1931-RGB (Weißpunkt E)")
                .into(),
        ),
        "srgb" | "srgb-linear" => (
            pal.accent,
            Some(5.0),
            lang.pick("sRGB (white D65)", "sRGB (Weißpunkt D65)").into(),
        ),
        _ => (
            pal.warn,
            Some(2.0),
            lang.pick("own matrix", "eigene Matrix").into(),
        ),
    }
}
fn draw(p: &mut Painter, view: &View, d: &DiagramData, fill: &mut Option<(u64, Pixmap)>) {
    let pal = Palette::new(d.dark);
    let lang = d.lang;
    let px = |xy: [f64; 2]| view.to_px(xy);

    // Grid with the axes.
    for i in 0..=8 {
        let x = f64::from(i) / 10.0;
        let c = if i == 0 { pal.axis } else { pal.grid };
        p.line(px([x, 0.0]), px([x, 0.85]), c, 1.0, None);
        let at = px([x, 0.0]);
        p.text(
            [at[0], at[1] + 11.0 * p.ppp],
            &format_decimal(x, 1),
            10.0,
            pal.muted,
            Align::Center,
        );
    }
    for j in 0..=8 {
        let y = f64::from(j) / 10.0;
        let c = if j == 0 { pal.axis } else { pal.grid };
        p.line(px([0.0, y]), px([0.8, y]), c, 1.0, None);
        if j > 0 {
            let at = px([0.0, y]);
            p.text(
                [at[0] - 4.0 * p.ppp, at[1]],
                &format_decimal(y, 1),
                10.0,
                pal.muted,
                Align::Right,
            );
        }
    }
    let xe = px([0.8, 0.0]);
    p.text(
        [xe[0] + 2.0 * p.ppp, xe[1] - 9.0 * p.ppp],
        "x",
        13.0,
        pal.text,
        Align::Right,
    );
    let ye = px([0.0, 0.85]);
    p.text(
        [ye[0] + 5.0 * p.ppp, ye[1]],
        "y",
        13.0,
        pal.text,
        Align::Left,
    );

    let locus: Vec<[f32; 2]> = spectral::spectral_locus()
        .iter()
        .map(|l| px(l.xy))
        .collect();
    if d.fill {
        fill_colours(p, view, &locus, pal.bg, fill);
    } else {
        p.fill_polygon(&locus, with_alpha(pal.accent, 0.05));
    }
    let triangles: Vec<GamutTriangle> = {
        let mut t = spectral::standard_triangles();
        if let Some(s) = &d.space
            && s.name == "custom"
            && let Some(tri) = GamutTriangle::of(s)
        {
            t.push(tri);
        }
        t
    };
    let cie = triangles.iter().find(|t| t.name == "cie-rgb");
    let hatch_colour = if d.dark {
        with_alpha(rgb(10, 10, 14), 0.55)
    } else {
        with_alpha(rgb(40, 40, 48), 0.45)
    };
    if let Some(t) = cie {
        hatch_outside(p, &locus, &t.primaries.map(px), hatch_colour);
    }

    // The locus, the purple line, the ticks.
    p.polyline(&locus, false, pal.text, 1.8, None);
    let purple = rgb(160, 60, 175);
    if let (Some(a), Some(b)) = (locus.first(), locus.last()) {
        p.line(*a, *b, purple, 1.8, Some(5.0));
        // The label below the line's middle, outside the locus.
        let mid = [f32::midpoint(a[0], b[0]), f32::midpoint(a[1], b[1])];
        let (tx, ty) = (b[0] - a[0], b[1] - a[1]);
        let l = tx.hypot(ty).max(1.0);
        let mut n = [ty / l, -tx / l];
        let e = px(matrix::WHITE_E);
        if n[0] * (mid[0] - e[0]) + n[1] * (mid[1] - e[1]) < 0.0 {
            n = [-n[0], -n[1]];
        }
        label_beyond(
            p,
            mid,
            n,
            4.0,
            lang.pick("purple line", "Purpurgerade"),
            11.0,
            purple,
            with_alpha(pal.bg, 0.0),
        );
    }
    for nm in TICKS {
        let (Some(xy), Some(n)) = (spectral::wavelength_xy(nm), outward(view, nm)) else {
            continue;
        };
        let at = px(xy);
        let len = 6.0 * p.ppp;
        p.line(
            at,
            [at[0] + n[0] * len, at[1] + n[1] * len],
            pal.text,
            1.2,
            None,
        );
        if LABELLED.contains(&nm) {
            label_beyond(
                p,
                at,
                n,
                8.0,
                &format!("{nm}"),
                10.0,
                pal.text,
                with_alpha(pal.bg, 0.0),
            );
        }
    }

    // Gamut triangles and white points.
    for t in &triangles {
        let (colour, dash, _) = triangle_style(t.name, &pal, lang);
        let pts = t.primaries.map(px);
        p.polyline(&pts, true, with_alpha(pal.bg, 0.7), 3.6, None);
        p.polyline(&pts, true, colour, 1.8, dash);
        if t.name == "cie-rgb" {
            // R below its corner (the 700 nm end), G to the left (the ticks are outside),
            // B to the left (470 nm is labelled higher up, 460 nm not at all).
            let dirs = [[0.0, 1.0], [-1.0, 0.0], [-1.0, 0.15]];
            for ((q, name), n) in pts
                .iter()
                .zip(["R 700 nm", "G 546.1 nm", "B 435.8 nm"])
                .zip(dirs)
            {
                p.disc(*q, 3.0, colour);
                label_beyond(
                    p,
                    *q,
                    n,
                    7.0,
                    name,
                    11.0,
                    pal.text,
                    with_alpha(pal.bg, 0.85),
                );
            }
        }
    }
    let e = px(matrix::WHITE_E);
    let halo = with_alpha(
        if d.dark {
            rgb(0, 0, 0)
        } else {
            rgb(255, 255, 255)
        },
        0.8,
    );
    cross(p, e, if d.dark { rgb(20, 20, 24) } else { pal.text }, halo);
    p.label(
        [e[0] + 6.0 * p.ppp, e[1] + 10.0 * p.ppp],
        "E",
        pal.tag(11.0, 0.75),
        Align::Left,
    );
    let d65 = px(matrix::D65);
    cross(p, d65, pal.accent, halo);
    p.label(
        [d65[0] - 6.0 * p.ppp, d65[1] - 9.0 * p.ppp],
        "D65",
        pal.tag_in(pal.accent, 11.0, 0.75),
        Align::Right,
    );
    // The region where CIE RGB needs R < 0 is the large one left of the G–B side; the
    // spectral colours there are those with r̄ < 0.
    let r_neg = px([0.115, 0.42]);
    p.label(r_neg, "R < 0", pal.tag(12.0, 0.85), Align::Center);
    if let Some([from, to]) = spectral::negative_ranges()[0].first() {
        p.label(
            [r_neg[0], r_neg[1] + 17.0 * p.ppp],
            &format!("r(λ) < 0: {from}–{to} nm"),
            pal.tag(10.0, 0.85),
            Align::Center,
        );
    }

    // The current colour.
    match d.xy {
        Some(xy) => {
            let at = px(xy);
            let fillc = d.colour.map_or(pal.muted, |c| rgb(c[0], c[1], c[2]));
            // A swatch square, not a round handle: the point follows the input, it is not
            // dragged.
            let (o, i) = (8.0 * p.ppp, 6.0 * p.ppp);
            p.rect([at[0] - o, at[1] - o], [at[0] + o, at[1] + o], pal.bg);
            p.rect(
                [at[0] - i - 1.5 * p.ppp, at[1] - i - 1.5 * p.ppp],
                [at[0] + i + 1.5 * p.ppp, at[1] + i + 1.5 * p.ppp],
                pal.text,
            );
            p.rect([at[0] - i, at[1] - i], [at[0] + i, at[1] + i], fillc);
            let s = format!(
                "(x, y) = ({}, {})",
                format_decimal(xy[0], d.decimals),
                format_decimal(xy[1], d.decimals)
            );
            let right = at[0] + p.text_width(&s, 12.0) + 20.0 * p.ppp < p.width();
            let (pos, align) = if right {
                ([at[0] + 12.0 * p.ppp, at[1] - 12.0 * p.ppp], Align::Left)
            } else {
                ([at[0] - 12.0 * p.ppp, at[1] - 12.0 * p.ppp], Align::Right)
            };
            p.label(pos, &s, pal.tag(12.0, 0.9), align);
        }
        None => {
            p.label(
                [10.0 * p.ppp, p.height() - 14.0 * p.ppp],
                lang.pick(
                    "no chromaticity: black (X + Y + Z = 0) or an invalid input",
                    "keine Farbart: Schwarz (X + Y + Z = 0) oder eine ungültige Eingabe",
                ),
                pal.tag_in(pal.warn, 12.0, 0.9),
                Align::Left,
            );
        }
    }

    // Legend, top right.
    let mut rows: Vec<(LegendMark, String)> = triangles
        .iter()
        .map(|t| {
            let (c, dash, s) = triangle_style(t.name, &pal, lang);
            (LegendMark::Line(c, dash), s)
        })
        .collect();
    rows.push((
        LegendMark::Line(pal.text, None),
        lang.pick("spectral locus, nm", "Spektralfarbenzug, nm")
            .into(),
    ));
    rows.push((
        // On the legend's own background the hatch of the dark theme (near black) would
        // vanish: there it is drawn in the text colour.
        LegendMark::Hatch(if d.dark {
            with_alpha(pal.text, 0.75)
        } else {
            hatch_colour
        }),
        lang.pick("a CIE RGB weight < 0", "ein CIE-RGB-Gewicht < 0")
            .into(),
    ));
    let size = 10.5;
    let line_h = 17.0 * p.ppp;
    let sw = 26.0 * p.ppp;
    let wmax = rows
        .iter()
        .map(|(_, s)| p.text_width(s, size))
        .fold(0.0, f32::max);
    let pad = 6.0 * p.ppp;
    let bw = wmax + sw + 3.0 * pad;
    let bh = rows.len() as f32 * line_h + pad;
    let x0 = p.width() - bw - 6.0 * p.ppp;
    let y0 = 6.0 * p.ppp;
    p.rect([x0, y0], [x0 + bw, y0 + bh], with_alpha(pal.bg, 0.92));
    p.rect_outline([x0, y0], [x0 + bw, y0 + bh], pal.grid, 1.0);
    for (i, (mark, s)) in rows.iter().enumerate() {
        let cy = y0 + pad / 2.0 + line_h * (i as f32 + 0.5);
        let a = [x0 + pad, cy];
        let b = [x0 + pad + sw, cy];
        match mark {
            LegendMark::Line(c, dash) => p.line(a, b, *c, 2.0, *dash),
            LegendMark::Hatch(c) => {
                let h = 5.0 * p.ppp;
                for k in 0..5 {
                    let x = a[0] + k as f32 * 6.0 * p.ppp;
                    p.line([x, cy + h], [x + 2.0 * h, cy - h], *c, 1.0, None);
                }
            }
        }
        p.text([b[0] + pad, cy], s, size, pal.text, Align::Left);
    }
}

enum LegendMark {
    Line(Color, Option<f32>),
    Hatch(Color),
}
