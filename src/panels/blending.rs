//! Panel 9: blending and buffers. The blend equation `dst ← k_src·src + k_dst·dst` with the
//! OpenGL factors, stepped per channel; and the vertices a triangle list, strip, fan or indexed
//! buffer sends, triangle by triangle.

use super::preset_picker;
use super::shell::{CanvasView, Shell, SteppedPanel, shell_regions};
use crate::canvas::{Align, Painter, Palette, with_alpha};
use crate::widgets::controls::{any_changed, radios};
use crate::widgets::number::{int_edit, rational_edit};
use cg_core::blend::{
    self, BlendError, BlendInput, Blended, Factor, PassScene, Passes, PassesError, PassesInput,
    PrimitiveKind, Primitives, PrimitivesError, PrimitivesInput,
};
use cg_core::trainer::Topic;
use cg_core::{Lang, Rational};
use serde::{Deserialize, Serialize};
use tiny_skia::Color;

// A run holds one of the three results; they differ in size, and a run is made once per input.
#[allow(clippy::large_enum_variant)]
mod algo {
    use super::{
        BlendError, BlendInput, Blended, Passes, PassesError, PassesInput, Primitives,
        PrimitivesError, PrimitivesInput, blend,
    };
    use crate::panels::shell::algorithms;
    algorithms! {
        /// The blend equation, the vertex counts and the framebuffer passes of the core.
        BlendingAlgo: BlendingTask => BlendingRun(BlendingOut), BlendingError, mode BlendingMode {
            /// Two colours blended.
            Blend ("Blend equation", "Blending-Gleichung"),
                (BlendInput) => Blended, BlendError: blend::blend;
            /// Strips, fans and indexed buffers.
            Primitives ("Strips and fans", "Streifen und Fächer"),
                (PrimitivesInput) => Primitives, PrimitivesError: blend::primitives;
            /// Framebuffer passes: transparency order, stencil mirror, motion blur, accumulation.
            Passes ("Framebuffer passes", "Framebuffer-Durchgänge"),
                (PassesInput) => Passes, PassesError: blend::passes;
        }
    }
}
pub use algo::{BlendingAlgo, BlendingError, BlendingMode, BlendingOut, BlendingRun, BlendingTask};

/// The blending panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct BlendingPanel {
    /// What is computed.
    pub mode: BlendingMode,
    /// The colours and factors.
    pub blend: BlendInput,
    /// The primitive and its triangles.
    pub primitives: PrimitivesInput,
    /// The scene of the framebuffer passes.
    pub passes: PassesInput,
    /// Player, run, canvas.
    #[serde(flatten)]
    pub shell: Shell<BlendingAlgo>,
}

impl Default for BlendingPanel {
    fn default() -> Self {
        Self {
            mode: BlendingMode::Blend,
            blend: BlendInput::default(),
            primitives: PrimitivesInput::default(),
            passes: PassesInput::default(),
            shell: Shell::default(),
        }
    }
}

const SCENES: [(PassScene, (&str, &str)); 4] = [
    (
        PassScene::Transparency,
        ("transparency order", "Transparenz-Reihenfolge"),
    ),
    (
        PassScene::StencilMirror,
        ("stencil mirror", "Stencil-Spiegel"),
    ),
    (PassScene::MotionBlur, ("motion blur", "Bewegungsunschärfe")),
    (
        PassScene::Accumulation,
        ("accumulation AA", "Akkumulations-AA"),
    ),
];

const KINDS: [(PrimitiveKind, (&str, &str)); 4] = [
    (PrimitiveKind::List, ("list", "Liste")),
    (PrimitiveKind::Strip, ("strip", "Streifen")),
    (PrimitiveKind::Fan, ("fan", "Fächer")),
    (PrimitiveKind::Indexed, ("indexed", "indiziert")),
];

fn factor_combo(ui: &mut egui::Ui, salt: &str, label: &str, f: &mut Factor) -> bool {
    let mut changed = false;
    egui::ComboBox::new(salt, label)
        .selected_text(f.name())
        .width(190.0)
        .show_ui(ui, |ui| {
            for choice in Factor::ALL {
                if ui.selectable_label(*f == choice, choice.name()).clicked() {
                    *f = choice;
                    changed = true;
                }
            }
        });
    changed
}

impl BlendingPanel {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.vertical(|ui| {
            ui.horizontal_wrapped(|ui| {
                radios(ui, &mut self.mode, BlendingMode::CHOICES, lang);
                ui.separator();
                if self.mode == BlendingMode::Blend {
                    let b = &mut self.blend;
                    preset_picker(ui, "blending-b", &blend::equation::presets(), b, lang);
                }
            });
            match self.mode {
                BlendingMode::Blend => self.blend_ui(ui, lang),
                BlendingMode::Passes => {
                    ui.horizontal_wrapped(|ui| {
                        radios(ui, &mut self.passes.scene, &SCENES, lang);
                    });
                }
                BlendingMode::Primitives => {
                    ui.horizontal_wrapped(|ui| {
                        let p = &mut self.primitives;
                        radios(ui, &mut p.kind, &KINDS, lang);
                        ui.separator();
                        int_edit(
                            ui,
                            &mut p.triangles,
                            1..=40,
                            lang.pick("triangles N", "Dreiecke N"),
                        );
                        int_edit(
                            ui,
                            &mut p.vertex_bytes,
                            1..=256,
                            lang.pick("bytes per vertex", "Byte je Ecke"),
                        );
                        int_edit(
                            ui,
                            &mut p.index_bytes,
                            1..=8,
                            lang.pick("bytes per index", "Byte je Index"),
                        );
                    });
                }
            }
        });
    }

    fn blend_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let b = &mut self.blend;
        for (colour, name, salt) in [
            (&mut b.src, lang.pick("source", "Quelle"), "src"),
            (&mut b.dst, lang.pick("destination", "Ziel"), "dst"),
        ] {
            ui.horizontal_wrapped(|ui| {
                ui.label(egui::RichText::new(name).strong());
                any_changed(colour.iter_mut().zip(["R", "G", "B", "A"]), |(v, ch)| {
                    let id = egui::Id::unique(("blending", salt, ch));
                    rational_edit(ui, id, v, &format!("{ch}_{}", &salt[..1]), lang)
                });
            });
        }
        ui.horizontal_wrapped(|ui| {
            ui.label("glBlendFunc(");
            factor_combo(ui, "blending-sfactor", "sfactor", &mut b.sfactor);
            ui.label(",");
            factor_combo(ui, "blending-dfactor", "dfactor", &mut b.dfactor);
            ui.label(")");
        });
    }

    fn task(&self) -> BlendingTask {
        match self.mode {
            BlendingMode::Blend => BlendingTask::Blend(self.blend.clone()),
            BlendingMode::Primitives => BlendingTask::Primitives(self.primitives),
            BlendingMode::Passes => BlendingTask::Passes(self.passes),
        }
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let (_response, ppp, _size) = CanvasView::allocate(ui, rect);
        let dark = ui.visuals().dark_mode;
        let (run, done, run_id) = self.shell.drawn(step);
        let key = crate::canvas::hash_of(
            &(self.mode, step, done, dark, lang, run_id),
            ppp.to_bits().into(),
        );
        self.shell.canvas.show(ui, rect, key, |p| {
            let pal = Palette::new(dark);
            match run.as_deref().map(|r| &r.out) {
                Some(BlendingOut::Blend(b)) => draw_blend(p, b, step, &pal, lang),
                Some(BlendingOut::Primitives(t)) => draw_primitives(p, t, step, &pal, lang),
                Some(BlendingOut::Passes(x)) => draw_passes(p, x, step, &pal, lang),
                None => {}
            }
        });
    }

    /// Bounds a saved state to what the controls produce; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        let b = &mut self.blend;
        let (lo, hi) = (Rational::ZERO, Rational::ONE);
        for x in b.src.iter_mut().chain(b.dst.iter_mut()) {
            let bounded = x.clone().max(lo.clone()).min(hi.clone());
            if bounded != *x {
                *x = bounded;
                changed.push("blend");
            }
        }
        let p = &mut self.primitives;
        super::bounds::int(&mut p.triangles, 1, 40, "primitives", &mut changed);
        super::bounds::int(&mut p.vertex_bytes, 1, 256, "primitives", &mut changed);
        super::bounds::int(&mut p.index_bytes, 1, 8, "primitives", &mut changed);
        super::bounds::int(&mut self.passes.size, 16, 512, "passes", &mut changed);
        changed.dedup();
        changed
    }
}

impl SteppedPanel for BlendingPanel {
    shell_regions!(BlendingPanel, BlendingAlgo, Blending, "blending");

    fn input(&self, _lang: Lang) -> Result<BlendingTask, String> {
        Ok(self.task())
    }

    fn topic(&self) -> Option<Topic> {
        let set = self.shell.practice.task_topic();
        if let Some(t) = set.filter(|t| [Topic::Blend, Topic::Primitives].contains(t)) {
            return Some(t);
        }
        Some(match self.mode {
            BlendingMode::Blend | BlendingMode::Passes => Topic::Blend,
            BlendingMode::Primitives => Topic::Primitives,
        })
    }

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        let mode = match self.topic() {
            Some(Topic::Blend) => {
                super::practice::load_exact(&mut self.blend, input).then_some(BlendingMode::Blend)
            }
            Some(Topic::Primitives) => super::practice::load_plain(&mut self.primitives, input)
                .then_some(BlendingMode::Primitives),
            _ => None,
        };
        mode.map(|m| self.mode = m).is_some()
    }
}

fn rgba(c: &[Rational; 4]) -> [f32; 4] {
    std::array::from_fn(|i| c[i].to_f64() as f32)
}

fn colour(c: [f32; 4], alpha: f32) -> Color {
    Color::from_rgba(
        c[0].clamp(0.0, 1.0),
        c[1].clamp(0.0, 1.0),
        c[2].clamp(0.0, 1.0),
        alpha.clamp(0.0, 1.0),
    )
    .unwrap_or(Color::BLACK)
}

/// A checkerboard behind a swatch, so that a translucent colour shows that it is one.
fn checker(p: &mut Painter, a: [f32; 2], size: f32) {
    let n = 6;
    let s = size / n as f32;
    for r in 0..n {
        for c in 0..n {
            let g = if (r + c) % 2 == 0 { 200 } else { 150 };
            let x = a[0] + c as f32 * s;
            let y = a[1] + r as f32 * s;
            p.rect([x, y], [x + s, y + s], Color::from_rgba8(g, g, g, 255));
        }
    }
}

fn num(r: &Rational) -> String {
    crate::widgets::number::display(r)
}

/// The blend: the three colours as swatches in a row (the source over a checkerboard, so that
/// its alpha shows), and per channel the two products stacked under the line at 1 where the
/// sum is clamped.
fn draw_blend(p: &mut Painter, b: &Blended, step: usize, pal: &Palette, lang: Lang) {
    let m = 20.0 * p.ppp;
    let gap = 16.0 * p.ppp;
    let input: BlendInput = serde_json::from_value(b.trace.input.clone()).unwrap_or_default();
    let (src, dst) = (rgba(&input.src), rgba(&input.dst));
    let out = rgba(&b.color());
    let sw = ((p.width() - 2.0 * m - 2.0 * gap) / 3.0)
        .min(p.height() * 0.22)
        .clamp(24.0 * p.ppp, 110.0 * p.ppp);
    let swatches = [
        (lang.pick("source", "Quelle"), src, src[3]),
        (lang.pick("destination", "Ziel"), dst, dst[3]),
        // The framebuffer's colour as it is shown (its alpha is only stored).
        (lang.pick("result", "Ergebnis"), out, 1.0),
    ];
    let y = m + 14.0 * p.ppp;
    let values = |c: [f32; 4]| {
        let v: Vec<String> = c
            .iter()
            .map(|x| cg_core::trace::format_decimal(f64::from(*x), 4))
            .collect();
        format!("({})", v.join(", "))
    };
    for (i, (name, c, a)) in swatches.into_iter().enumerate() {
        let x = m + i as f32 * (sw + gap);
        p.text([x, y - 8.0 * p.ppp], name, 12.0, pal.text, Align::Left);
        if i == 2 && step < 4 {
            p.rect_outline([x, y], [x + sw, y + sw], pal.grid, 1.0);
            continue;
        }
        checker(p, [x, y], sw);
        p.rect([x, y], [x + sw, y + sw], colour(c, a));
        p.rect_outline([x, y], [x + sw, y + sw], pal.grid, 1.0);
        p.text(
            [x, y + sw + 10.0 * p.ppp],
            &values(c),
            10.0,
            pal.muted,
            Align::Left,
        );
    }
    // The bars, one column per channel.
    let top = y + sw + 34.0 * p.ppp;
    p.text(
        [m, top],
        &format!(
            "k_src = {}, k_dst = {}",
            input.sfactor.name(),
            input.dfactor.name()
        ),
        11.0,
        pal.text,
        Align::Left,
    );
    let bottom = p.height() - m - 36.0 * p.ppp;
    let scale = ((bottom - top - 40.0 * p.ppp) / 2.0).max(10.0);
    let one = bottom - scale;
    let (x0, w) = (m, p.width() - 2.0 * m);
    let col = w / 4.0;
    p.line([x0, one], [x0 + w, one], pal.warn, 1.0, Some(5.0));
    p.text(
        [x0 + w, one - 8.0 * p.ppp],
        "1",
        11.0,
        pal.warn,
        Align::Right,
    );
    p.line([x0, bottom], [x0 + w, bottom], pal.axis, 1.0, None);
    let channel_colour = [
        Color::from_rgba8(220, 60, 60, 255),
        Color::from_rgba8(50, 170, 70, 255),
        Color::from_rgba8(60, 110, 230, 255),
        pal.muted,
    ];
    for (i, ch) in b.channels.iter().enumerate() {
        let x = x0 + i as f32 * col + col * 0.25;
        let bw = col * 0.5;
        let cx = x + bw / 2.0;
        p.text(
            [cx, bottom + 12.0 * p.ppp],
            ["R", "G", "B", "A"][i],
            13.0,
            pal.text,
            Align::Center,
        );
        // Step 0 names the factors, steps 1–4 the channels R, G, B, A.
        if step < i + 1 {
            continue;
        }
        let s_h = ch.src_term.to_f64() as f32 * scale;
        let d_h = ch.dst_term.to_f64() as f32 * scale;
        let current = step == i + 1;
        let a = if current { 0.85 } else { 0.5 };
        p.rect(
            [x, bottom - s_h],
            [x + bw, bottom],
            with_alpha(channel_colour[i], a),
        );
        p.rect(
            [x, bottom - s_h - d_h],
            [x + bw, bottom - s_h],
            with_alpha(channel_colour[i], a * 0.4),
        );
        let width = if current { 1.5 } else { 0.8 };
        p.rect_outline([x, bottom - s_h - d_h], [x + bw, bottom], pal.text, width);
        let terms = format!(
            "{}·{} + {}·{}",
            num(&ch.k_src),
            num(&input.src[i]),
            num(&ch.k_dst),
            num(&input.dst[i])
        );
        p.text(
            [cx, bottom + 27.0 * p.ppp],
            &terms,
            9.0,
            pal.muted,
            Align::Center,
        );
        let result = if ch.sum > Rational::ONE {
            format!("{} → 1", num(&ch.sum))
        } else {
            num(&ch.value)
        };
        p.label(
            [cx, (bottom - s_h - d_h).min(one) - 12.0 * p.ppp],
            &result,
            pal.tag(12.0, 0.85),
            Align::Center,
        );
    }
}

/// The triangles of a list, strip, fan or indexed buffer up to the step's, the vertices
/// numbered in the order sent, the new vertex of the step's triangle marked.
fn draw_primitives(p: &mut Painter, t: &Primitives, step: usize, pal: &Palette, lang: Lang) {
    let m = 30.0 * p.ppp;
    let input: PrimitivesInput = serde_json::from_value(t.trace.input.clone()).unwrap_or_default();
    let n = t.triangles.len();
    let upto = (step + 1).min(n);
    let all = step >= n;
    let (w, h) = (p.width() - 2.0 * m, p.height() - 2.0 * m - 60.0 * p.ppp);
    // Vertex positions.
    let band = |v: u32| -> [f32; 2] {
        let cols = (n as f32 + 2.0) * 0.5;
        let dx = w / cols.max(1.0);
        let upper = !v.is_multiple_of(2);
        let x = m + dx * (v / 2) as f32 + if upper { dx * 0.5 } else { 0.0 };
        let y = m + if upper { h * 0.15 } else { h * 0.8 };
        [x, y]
    };
    let centre = [m + w / 2.0, m + h * 0.92];
    let fan = |v: u32| -> [f32; 2] {
        if v == 0 {
            return centre;
        }
        let a = std::f32::consts::PI * (1.0 - (v - 1) as f32 / n.max(1) as f32);
        let r = (w / 2.0).min(h * 0.85);
        [centre[0] + r * a.cos(), centre[1] - r * a.sin()]
    };
    let list = |v: u32| -> [f32; 2] {
        // Triangle k's own copies of the band's corners, pushed apart a little.
        let k = v / 3;
        let corner = match (k % 2, v % 3) {
            (0, 0) => k,
            (0, 1) => k + 1,
            (0, _) => k + 2,
            (_, 0) => k + 1,
            (_, 1) => k,
            _ => k + 2,
        };
        let c = band(corner);
        let tri = [band(k), band(k + 1), band(k + 2)];
        let cx = (tri[0][0] + tri[1][0] + tri[2][0]) / 3.0;
        let cy = (tri[0][1] + tri[1][1] + tri[2][1]) / 3.0;
        [c[0] + (cx - c[0]) * 0.12, c[1] + (cy - c[1]) * 0.12]
    };
    let at = |v: u32| match input.kind {
        PrimitiveKind::Fan => fan(v),
        PrimitiveKind::List => list(v),
        _ => band(v),
    };
    for (k, tri) in t.triangles.iter().enumerate().take(upto) {
        let pts: Vec<[f32; 2]> = tri.iter().map(|&v| at(v)).collect();
        let current = !all && k + 1 == upto;
        let fill = if current {
            with_alpha(pal.current, 0.45)
        } else {
            with_alpha(pal.candidate, 0.18 + 0.12 * (k % 2) as f32)
        };
        p.fill_polygon(&pts, fill);
        p.polyline(&pts, true, pal.text, 1.2, None);
        let cx = pts.iter().map(|q| q[0]).sum::<f32>() / 3.0;
        let cy = pts.iter().map(|q| q[1]).sum::<f32>() / 3.0;
        p.text(
            [cx, cy],
            &format!("{}", k + 1),
            11.0,
            pal.muted,
            Align::Center,
        );
    }
    let max_vertex = t.triangles[..upto]
        .iter()
        .flatten()
        .copied()
        .max()
        .unwrap_or(0);
    let newest: Vec<u32> = if all || upto == 0 {
        Vec::new()
    } else {
        match input.kind {
            PrimitiveKind::List | PrimitiveKind::Indexed => t.triangles[upto - 1].to_vec(),
            _ if upto == 1 => t.triangles[0].to_vec(),
            _ => vec![max_vertex],
        }
    };
    for v in 0..=max_vertex {
        let c = at(v);
        let new = newest.contains(&v);
        p.disc(c, 5.0 * p.ppp, if new { pal.current } else { pal.accent });
        // Labels away from the triangles: below the lower vertices, above the upper ones.
        let below = c[1] > m + h * 0.5;
        let dy = if below { 14.0 } else { -14.0 } * p.ppp;
        p.label(
            [c[0], c[1] + dy],
            &format!("v{v}"),
            pal.tag(11.0, 0.8),
            Align::Center,
        );
    }
    // The count.
    let y = p.height() - m;
    let sent = match input.kind {
        PrimitiveKind::List | PrimitiveKind::Indexed => 3 * upto,
        _ => upto + 2,
    };
    let text = match input.kind {
        PrimitiveKind::Indexed => format!(
            "{}: {} {}, {} {} ({} {})",
            lang.pick("indexed", "indiziert"),
            t.vertices,
            lang.pick("vertices stored once", "Ecken einmal gespeichert"),
            sent,
            lang.pick("indices so far", "Indizes bisher"),
            3 * n,
            lang.pick("as a list", "als Liste")
        ),
        _ => format!(
            "{} {sent} · {} {}",
            lang.pick("vertices sent so far:", "bisher gesendete Ecken:"),
            lang.pick("a list needs", "eine Liste braucht"),
            3 * upto
        ),
    };
    p.text([m, y], &text, 13.0, pal.text, Align::Left);
}

/// The passes side by side, up to the step's (the later ones as empty frames), each scaled
/// to the largest square that fits (nearest neighbour, so that its pixels stay sharp).
fn draw_passes(p: &mut Painter, x: &Passes, step: usize, pal: &Palette, lang: Lang) {
    let m = 16.0 * p.ppp;
    let gap = 14.0 * p.ppp;
    let head = 20.0 * p.ppp;
    let count = x.passes.len().max(1);
    // The number of columns that gives the largest images.
    let side_for = |cols: usize| {
        let rows = count.div_ceil(cols);
        let w = (p.width() - 2.0 * m - (cols as f32 - 1.0) * gap) / cols as f32;
        let h = (p.height() - 2.0 * m - rows as f32 * (head + gap)) / rows as f32;
        w.min(h).floor()
    };
    let cols = (1..=count)
        .max_by(|&a, &b| side_for(a).total_cmp(&side_for(b)))
        .unwrap_or(1);
    let side = side_for(cols).max(8.0);
    for (k, pass) in x.passes.iter().enumerate() {
        let (c, r) = ((k % cols) as f32, (k / cols) as f32);
        let x0 = m + c * (side + gap);
        let y0 = m + r * (side + head + gap) + head;
        let title = format!("{}. {}", k + 1, cg_core::i18n::text(pass.title, lang));
        let current = k == step;
        p.text(
            [x0, y0 - 10.0 * p.ppp],
            &title,
            12.0,
            if current { pal.accent } else { pal.text },
            Align::Left,
        );
        if k > step {
            p.rect_outline([x0, y0], [x0 + side, y0 + side], pal.grid, 1.0);
            continue;
        }
        if let Some(pixmap) = scaled_pixmap(&pass.image, side as u32) {
            p.paste(&pixmap, [x0.round() as i32, y0.round() as i32]);
        }
        let frame = if current { pal.accent } else { pal.grid };
        let width = if current { 2.0 } else { 1.0 };
        p.rect_outline([x0, y0], [x0 + side, y0 + side], frame, width);
    }
}

/// An image of the core as a pixmap of `side × side` pixels, by nearest neighbour.
fn scaled_pixmap(img: &blend::passes::Image, side: u32) -> Option<tiny_skia::Pixmap> {
    let n = u64::from(img.size);
    let mut pm = tiny_skia::Pixmap::new(side, side)?;
    let data = pm.data_mut();
    let side64 = u64::from(side);
    for y in 0..side64 {
        for x in 0..side64 {
            let (sx, sy) = (x * n / side64, y * n / side64);
            let src = usize::try_from((sy * n + sx) * 4).ok()?;
            let dst = usize::try_from((y * side64 + x) * 4).ok()?;
            // Opaque pixels: premultiplied equals straight.
            data[dst..dst + 4].copy_from_slice(img.rgba.get(src..src + 4)?);
        }
    }
    Some(pm)
}
