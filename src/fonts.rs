//! Fonts: `DejaVu Sans` (`assets/fonts`, `DejaVu` licence) as the fallback after egui's own fonts, so
//! the course's symbols (→ ≤ ⌈ ⌉ ½ Δ α ₀ ↦ ✓) render everywhere, on any machine, and on the
//! canvases too. A letter with a combining hat (`n̂`) is drawn by a glyph rasterizer of its own.

/// `DejaVu Sans`.
pub const DEJAVU_SANS: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");
/// `DejaVu Sans Mono`.
pub const DEJAVU_SANS_MONO: &[u8] = include_bytes!("../assets/fonts/DejaVuSansMono.ttf");

/// Adds the fallbacks to the context's fonts.
pub fn install(ctx: &egui::Context) {
    use egui::epaint::text::{FontInsert, FontPriority, InsertFontFamily};
    for (name, data, family) in [
        ("DejaVuSans", DEJAVU_SANS, egui::FontFamily::Proportional),
        (
            "DejaVuSansMono",
            DEJAVU_SANS_MONO,
            egui::FontFamily::Monospace,
        ),
    ] {
        ctx.add_font(FontInsert::new(
            name,
            egui::FontData::from_static(data),
            vec![InsertFontFamily {
                family,
                priority: FontPriority::Lowest,
            }],
        ));
    }
    // The mono family also falls back to the proportional DejaVu for symbols Mono lacks.
    ctx.add_font(FontInsert::new(
        "DejaVuSansMonoFallback",
        egui::FontData::from_static(DEJAVU_SANS),
        vec![InsertFontFamily {
            family: egui::FontFamily::Monospace,
            priority: FontPriority::Lowest,
        }],
    ));
    ctx.add_glyph_rasterizer(hat_rasterizer());
}

/// Draws a letter with a combining circumflex, the course's unit vectors `n̂ l̂ v̂ r̂`. egui shapes
/// a cluster with the font of its base letter, which lacks U+0302, and drops the hat; this
/// draws the letter in the family's first font and centres the hat of `DejaVu Sans` above it.
fn hat_rasterizer() -> egui::epaint::text::GlyphRasterizer {
    use ab_glyph::{Font as _, FontRef, ScaleFont as _};
    use egui::epaint::text::{GlyphBitmap, GlyphRasterizer, RasterizedGlyph};
    let defaults = egui::FontDefinitions::default();
    let first = |family: &egui::FontFamily| {
        defaults
            .families
            .get(family)
            .and_then(|names| names.first())
            .and_then(|name| defaults.font_data.get(name))
            .map(|data| data.font.clone())
    };
    let proportional = first(&egui::FontFamily::Proportional);
    let monospace = first(&egui::FontFamily::Monospace);
    GlyphRasterizer::new("cg_workbench::hats", move |req| {
        let mut chars = req.cluster.chars();
        let (Some(base), Some('\u{302}'), None) = (chars.next(), chars.next(), chars.next()) else {
            return None;
        };
        if !base.is_ascii_alphabetic() {
            return None;
        }
        let mono = matches!(req.family, egui::FontFamily::Monospace);
        let (blob, hat_data) = if mono {
            (monospace.as_ref(), DEJAVU_SANS_MONO)
        } else {
            (proportional.as_ref(), DEJAVU_SANS)
        };
        let hat_font = FontRef::try_from_slice(hat_data).ok()?;
        let base_font = match blob {
            Some(b) => FontRef::try_from_slice((**b).as_ref()).ok()?,
            None => hat_font.clone(),
        };
        // egui's size is the em size; ab_glyph scales by the font's height (ascent − descent).
        let em = |f: &FontRef<'_>| {
            f.units_per_em()
                .map(|u| ab_glyph::PxScale::from(req.font_size_px * f.height_unscaled() / u))
        };
        let px = em(&base_font)?;
        let hat_px = em(&hat_font)?;
        let base_id = base_font.glyph_id(base);
        let advance = base_font.as_scaled(px).h_advance(base_id);
        let at = |x: f32, y: f32| ab_glyph::point(x, y);
        let base_outline = base_font
            .outline_glyph(base_id.with_scale_and_position(px, at(req.subpixel_offset_px, 0.0)))?;
        let bb = base_outline.px_bounds();
        let hat_id = hat_font.glyph_id('\u{302}');
        let probe = hat_font.outline_glyph(hat_id.with_scale_and_position(hat_px, at(0.0, 0.0)))?;
        let hb = probe.px_bounds();
        // Centred over the letter, and lifted above tall letters (l, d, h).
        let dx = f32::midpoint(bb.min.x, bb.max.x) - f32::midpoint(hb.min.x, hb.max.x);
        let dy = (bb.min.y - 0.06 * req.font_size_px - hb.max.y).min(0.0);
        let hat_outline =
            hat_font.outline_glyph(hat_id.with_scale_and_position(hat_px, at(dx, dy)))?;
        let hb = hat_outline.px_bounds();
        let x0 = bb.min.x.min(hb.min.x).floor();
        let y0 = bb.min.y.min(hb.min.y).floor();
        let w = (bb.max.x.max(hb.max.x) - x0).ceil() as usize + 1;
        let h = (bb.max.y.max(hb.max.y) - y0).ceil() as usize + 1;
        let mut cover = vec![0f32; w * h];
        for (outline, b) in [(&base_outline, bb), (&hat_outline, hb)] {
            let (ox, oy) = ((b.min.x - x0) as usize, (b.min.y - y0) as usize);
            outline.draw(|x, y, c| {
                let (xx, yy) = (ox + x as usize, oy + y as usize);
                if xx < w && yy < h {
                    let v = &mut cover[yy * w + xx];
                    *v = (*v + c).min(1.0);
                }
            });
        }
        let pixels = cover
            .iter()
            .map(|c| {
                let a = (c * 255.0).round() as u8;
                egui::Color32::from_rgba_premultiplied(a, a, a, a)
            })
            .collect();
        Some(RasterizedGlyph {
            bitmap: GlyphBitmap {
                image: egui::ColorImage::new([w, h], pixels),
                offset_px: egui::vec2(x0, y0),
                is_color: false,
            },
            advance_px: advance,
        })
    })
    .with_priority(egui::epaint::text::FontPriority::Highest)
}
