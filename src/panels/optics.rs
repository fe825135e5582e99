//! Panel 2: refraction and lenses. Snell's law with total internal reflection, and the thin
//! lens with the image constructed by its three rays, each stepped as on paper.

use super::preset_picker;
use super::shell::{CanvasView, Shell, SteppedPanel, algorithms, mode_topics, shell_regions};
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use crate::widgets::controls::{checkboxes, radios};
use crate::widgets::number::{display, labelled_edit, rational_edit};
use cg_core::foundations::optics::{
    self, Lens, LensError, LensInput, Snell, SnellError, SnellInput,
};
use cg_core::trainer::Topic;
use cg_core::{Lang, Rational};
use serde::{Deserialize, Serialize};

algorithms! {
    /// Snell's law and the thin lens of the core.
    OpticsAlgo: OpticsTask => OpticsRun(OpticsOut), OpticsError, mode OpticsMode {
        /// Refraction at an interface.
        Snell ("Refraction (Snell)", "Brechung (Snellius)"),
            (SnellInput) => Snell, SnellError: optics::snell;
        /// The thin lens.
        Lens ("Thin lens", "Dünne Linse"),
            (LensInput) => Lens, LensError: optics::lens;
    }
}

/// Refractive indices to pick from: (English, German, n).
const MEDIA: [(&str, &str, f64); 4] = [
    ("air", "Luft", 1.0),
    ("water", "Wasser", 1.333),
    ("glass", "Glas", 1.5),
    ("flint glass", "Flintglas", 1.62),
];

/// The refraction-and-lenses panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct OpticsPanel {
    /// What is computed.
    pub mode: OpticsMode,
    /// The interface and the incoming angle.
    pub snell: SnellInput,
    /// The focal length and the object distance.
    pub lens: LensInput,
    /// Show where a screen at `screen` catches the rays (the blur when it is not at b).
    pub show_screen: bool,
    /// The distance of the screen behind the lens.
    pub screen: f64,
    /// Player, run, canvas.
    #[serde(flatten)]
    pub shell: Shell<OpticsAlgo>,
}

impl Default for OpticsPanel {
    fn default() -> Self {
        Self {
            mode: OpticsMode::Snell,
            snell: SnellInput::default(),
            lens: LensInput::default(),
            show_screen: false,
            screen: 5.0,
            shell: Shell::default(),
        }
    }
}

impl OpticsPanel {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.vertical(|ui| self.controls_column(ui, lang));
    }

    fn controls_column(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.horizontal_wrapped(|ui| {
            radios(ui, &mut self.mode, OpticsMode::CHOICES, lang);
            ui.separator();
            let (s, l) = (&mut self.snell, &mut self.lens);
            match self.mode {
                OpticsMode::Snell => {
                    preset_picker(ui, "optics-s", &optics::snell_presets(), s, lang)
                }
                OpticsMode::Lens => preset_picker(ui, "optics-l", &optics::lens_presets(), l, lang),
            };
        });
        ui.horizontal_wrapped(|ui| match self.mode {
            OpticsMode::Snell => {
                let s = &mut self.snell;
                for (label, n, salt) in [("n₁", &mut s.n1, "n1"), ("n₂", &mut s.n2, "n2")] {
                    labelled_edit(ui, egui::Id::unique(("optics", salt)), n, label, lang);
                    egui::ComboBox::new(
                        ("optics-medium", salt),
                        format!("{} {label}", lang.pick("medium", "Medium")),
                    )
                    .selected_text(
                        MEDIA
                            .iter()
                            .find(|m| m.2.to_bits() == n.to_bits())
                            .map_or("…", |m| lang.pick(m.0, m.1)),
                    )
                    .width(90.0)
                    .show_ui(ui, |ui| {
                        for (en, de, value) in MEDIA {
                            let label = format!("{} ({value})", lang.pick(en, de));
                            if ui
                                .selectable_label(n.to_bits() == value.to_bits(), label)
                                .clicked()
                            {
                                *n = value;
                            }
                        }
                    });
                    ui.add_space(10.0);
                }
                labelled_edit(
                    ui,
                    egui::Id::unique("optics-angle"),
                    &mut s.angle,
                    "θ₁ (°)",
                    lang,
                );
            }
            OpticsMode::Lens => {
                let l = &mut self.lens;
                rational_edit(ui, egui::Id::unique("optics-f"), &mut l.focal, "f", lang);
                rational_edit(ui, egui::Id::unique("optics-g"), &mut l.object, "g", lang);
                ui.add_space(12.0);
                let label = ("screen at", "Schirm bei");
                checkboxes(ui, &mut [(&mut self.show_screen, label)], lang);
                if self.show_screen {
                    labelled_edit(
                        ui,
                        egui::Id::unique("optics-s"),
                        &mut self.screen,
                        "s",
                        lang,
                    );
                }
            }
        });
    }

    fn task(&self) -> OpticsTask {
        match self.mode {
            OpticsMode::Snell => OpticsTask::Snell(self.snell),
            OpticsMode::Lens => OpticsTask::Lens(self.lens.clone()),
        }
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let (_response, ppp, size) = CanvasView::allocate(ui, rect);
        let dark = ui.visuals().dark_mode;
        let (run, done, run_id) = self.shell.drawn(step);
        let task = self.task();
        let screen = self.show_screen.then_some(self.screen);
        let key = hash_of(
            &(
                format!("{task:?}"),
                screen.map(f64::to_bits),
                done,
                dark,
                lang,
                run_id,
            ),
            ppp.to_bits().into(),
        );
        self.shell.canvas.show(ui, rect, key, |p| {
            let pal = Palette::new(dark);
            match (&task, run.as_deref().map(|r| &r.out)) {
                (OpticsTask::Snell(i), Some(OpticsOut::Snell(s))) => {
                    draw_snell(p, i, s, done, size, &pal, lang);
                }
                (OpticsTask::Lens(i), out) => {
                    let lens = match out {
                        Some(OpticsOut::Lens(l)) => Some(l),
                        _ => None,
                    };
                    draw_lens(p, i, lens, screen, size, &pal, lang);
                }
                _ => {}
            }
        });
    }

    /// Bounds a saved state to what the controls produce; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        let s = &mut self.snell;
        for x in [&mut s.n1, &mut s.n2, &mut s.angle] {
            if !x.is_finite() || x.abs() > 1e6 {
                *x = 1.0;
                changed.push("snell");
            }
        }
        let limit = cg_core::clip::MAX_COORD;
        let l = &mut self.lens;
        super::bounds::rationals([&mut l.focal, &mut l.object], limit, "lens", &mut changed);
        if !self.screen.is_finite() || self.screen.abs() > 1e6 {
            self.screen = 5.0;
            changed.push("screen");
        }
        changed.dedup();
        changed
    }
}

impl SteppedPanel for OpticsPanel {
    shell_regions!(OpticsPanel, OpticsAlgo, Optics, "optics");

    mode_topics!(OpticsMode::Snell => Topic::Snell, OpticsMode::Lens => Topic::Lens);

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        let mode = match self.topic() {
            Some(Topic::Snell) => {
                super::practice::load_plain(&mut self.snell, input).then_some(OpticsMode::Snell)
            }
            Some(Topic::Lens) => {
                super::practice::load_exact(&mut self.lens, input).then_some(OpticsMode::Lens)
            }
            _ => None,
        };
        mode.map(|m| self.mode = m).is_some()
    }
}

/// A point at `len` from the origin in the direction `deg` degrees from the downward normal
/// (below the interface) or the upward one (`up`), to the right for positive angles.
fn ray_end(deg: f64, len: f64, up: bool, right: bool) -> [f64; 2] {
    let (s, c) = deg.to_radians().sin_cos();
    let x = if right { s * len } else { -s * len };
    [x, if up { c * len } else { -c * len }]
}

/// An arc of `r` pixels around `at` from angle `a0` to `a1` (radians, canvas orientation).
fn arc(p: &mut Painter, at: [f32; 2], r: f32, (a0, a1): (f32, f32), colour: tiny_skia::Color) {
    let n = 24;
    let pts: Vec<[f32; 2]> = (0..=n)
        .map(|k| {
            let a = a0 + (a1 - a0) * k as f32 / n as f32;
            [at[0] + r * a.cos(), at[1] + r * a.sin()]
        })
        .collect();
    p.polyline(&pts, false, colour, 1.5, None);
}

fn draw_snell(
    p: &mut Painter,
    input: &SnellInput,
    s: &Snell,
    done: bool,
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    let view = View::fit([-1.2, -1.0], [1.2, 1.0], size, 24.0 * p.ppp, false);
    let o = view.to_px([0.0, 0.0]);
    // The two media: the lower one shaded by its index.
    let (lo, hi) = (view.to_px([-1.3, -1.1]), view.to_px([1.3, 0.0]));
    let density = ((input.n2 - 1.0) / 1.0).clamp(0.05, 0.6) as f32;
    p.rect(
        [lo[0], hi[1]],
        [hi[0], lo[1]],
        with_alpha(pal.candidate, density * 0.5),
    );
    let upper = ((input.n1 - 1.0) / 1.0).clamp(0.0, 0.6) as f32;
    let (tl, tr) = (view.to_px([-1.3, 1.1]), view.to_px([1.3, 0.0]));
    p.rect(
        [tl[0], tl[1]],
        [tr[0], tr[1]],
        with_alpha(pal.candidate, upper * 0.5),
    );
    p.line(
        view.to_px([-1.3, 0.0]),
        view.to_px([1.3, 0.0]),
        pal.axis,
        1.5,
        None,
    );
    p.line(
        view.to_px([0.0, -1.0]),
        view.to_px([0.0, 1.0]),
        pal.muted,
        1.0,
        Some(4.0),
    );
    let n1 = format!("n₁ = {}", cg_core::trace::format_decimal(input.n1, 4));
    let n2 = format!("n₂ = {}", cg_core::trace::format_decimal(input.n2, 4));
    let left = view.to_px([-1.15, 0.9]);
    p.text(left, &n1, 13.0, pal.text, Align::Left);
    let left2 = view.to_px([-1.15, -0.9]);
    p.text(left2, &n2, 13.0, pal.text, Align::Left);
    p.text(
        view.to_px([0.03, 0.95]),
        lang.pick("normal", "Normale"),
        11.0,
        pal.muted,
        Align::Left,
    );
    // The incoming ray from the upper left.
    let from = view.to_px(ray_end(input.angle, 1.0, true, false));
    p.arrow(from, o, pal.accent, 2.5);
    let up = -std::f32::consts::FRAC_PI_2;
    let a1 = input.angle.to_radians() as f32;
    arc(p, o, 46.0 * p.ppp, (up - a1, up), pal.accent);
    let t1 = format!("θ₁ = {}°", cg_core::trace::format_decimal(input.angle, 2));
    let at1 = view.to_px(ray_end(input.angle * 0.5, 0.42, true, false));
    p.label(at1, &t1, pal.tag_in(pal.accent, 12.0, 0.85), Align::Right);
    // The critical angle, when there is one.
    if let Some(c) = s.critical_angle {
        let a = view.to_px(ray_end(c, 1.0, true, false));
        p.line(a, o, with_alpha(pal.warn, 0.8), 1.2, Some(5.0));
        let t = format!("θ_c = {}°", cg_core::trace::format_decimal(c, 2));
        p.label(
            [a[0] + 6.0 * p.ppp, a[1] + 12.0 * p.ppp],
            &t,
            pal.tag_in(pal.warn, 11.0, 0.85),
            Align::Left,
        );
    }
    if !done {
        return;
    }
    if let Some(t2) = s.angle {
        {
            let to = view.to_px(ray_end(t2, 1.0, false, true));
            p.arrow(o, to, pal.chosen, 2.5);
            let down = std::f32::consts::FRAC_PI_2;
            let a2 = t2.to_radians() as f32;
            arc(p, o, 46.0 * p.ppp, (down - a2, down), pal.chosen);
            let t = format!("θ₂ = {}°", cg_core::trace::format_decimal(t2, 2));
            let at = view.to_px(ray_end(t2 * 0.5, 0.42, false, true));
            p.label(at, &t, pal.tag_in(pal.chosen, 12.0, 0.85), Align::Left);
        }
    } else {
        {
            // Total internal reflection: the ray goes back at the same angle.
            let to = view.to_px(ray_end(input.angle, 1.0, true, true));
            p.arrow(o, to, pal.warn, 2.5);
            let t = lang.pick("total internal reflection", "Totalreflexion");
            p.label(
                [to[0] - 4.0 * p.ppp, to[1] + 16.0 * p.ppp],
                t,
                pal.tag_in(pal.warn, 12.0, 0.9),
                Align::Right,
            );
        }
    }
}

fn draw_lens(
    p: &mut Painter,
    input: &LensInput,
    lens: Option<&Lens>,
    screen: Option<f64>,
    size: [f32; 2],
    pal: &Palette,
    lang: Lang,
) {
    let f = input.focal.to_f64();
    let g = input.object.to_f64();
    let b = lens.and_then(|l| l.image.as_ref()).map(Rational::to_f64);
    let m = lens
        .and_then(|l| l.magnification.as_ref())
        .map(Rational::to_f64);
    // The object has height 1; the image −m·… is m times it.
    let height = 1.0;
    let img_h = m.map(|m| m * height);
    let mut x_lo = -(g.abs().max(f.abs()) * 1.25).max(2.0);
    let mut x_hi = (f.abs() * 1.6).max(2.0);
    if let Some(b) = b {
        x_lo = x_lo.min(b * 1.15);
        x_hi = x_hi.max(b * 1.15);
    }
    if let Some(s) = screen {
        x_hi = x_hi.max(s * 1.1);
    }
    let y_ext = img_h.map_or(1.6, |h| h.abs().max(1.0) * 1.4).min(20.0);
    let view = View::fit([x_lo, -y_ext], [x_hi, y_ext], size, 24.0 * p.ppp, false);
    let px = |x: f64, y: f64| view.to_px([x, y]);
    // The optical axis and the lens.
    p.line(px(x_lo, 0.0), px(x_hi, 0.0), pal.axis, 1.2, None);
    let lens_h = y_ext * 0.85;
    let lens_colour = pal.muted;
    p.line(px(0.0, -lens_h), px(0.0, lens_h), lens_colour, 3.0, None);
    p.arrow(px(0.0, lens_h * 0.9), px(0.0, lens_h), lens_colour, 3.0);
    p.arrow(px(0.0, -lens_h * 0.9), px(0.0, -lens_h), lens_colour, 3.0);
    for (x, name) in [(-f, "F"), (f, "F′")] {
        p.disc(px(x, 0.0), 3.5, pal.text);
        let at = px(x, 0.0);
        p.text(
            [at[0], at[1] + 14.0 * p.ppp],
            name,
            12.0,
            pal.text,
            Align::Center,
        );
    }
    // The object: an arrow at −g of height 1.
    let tip = (-g, height);
    p.arrow(px(-g, 0.0), px(tip.0, tip.1), pal.accent, 3.0);
    let g_text = format!("g = {}", display(&input.object));
    let under = px(-g, 0.0);
    p.text(
        [under[0], under[1] + 14.0 * p.ppp],
        &g_text,
        12.0,
        pal.accent,
        Align::Center,
    );
    let Some(b) = b else {
        // In the focal plane the rays leave parallel: no image.
        let t = lang.pick(
            "object in the focal plane: the rays leave parallel, no image",
            "Gegenstand in der Brennebene: die Strahlen laufen parallel, kein Bild",
        );
        p.label(
            px(x_lo * 0.95, -y_ext * 0.85),
            t,
            pal.tag_in(pal.warn, 12.0, 0.9),
            Align::Left,
        );
        // The parallel ray bends through F′, the central ray goes straight: both with slope
        // −1/f, so they never meet.
        let rays = [
            [tip, (0.0, tip.1), (x_hi, tip.1 - x_hi / f)],
            [tip, (0.0, 0.0), (x_hi, -x_hi / g)],
        ];
        for ray in rays {
            let pts: Vec<[f32; 2]> = ray.iter().map(|q| px(q.0, q.1)).collect();
            p.polyline(&pts, false, with_alpha(pal.ideal, 0.8), 1.5, None);
        }
        return;
    };
    let h = img_h.unwrap_or(0.0);
    let image = (b, h);
    let rays = [
        // Parallel to the axis, then through F′.
        [(tip.0, tip.1), (0.0, tip.1), image],
        // Through the centre, straight on.
        [(tip.0, tip.1), (0.0, 0.0), image],
        // Through F, then parallel to the axis.
        [(tip.0, tip.1), (0.0, h), image],
    ];
    let colours = [pal.ideal, pal.current, pal.chosen];
    let real = b > 0.0;
    for (ray, colour) in rays.iter().zip(colours) {
        let pts: Vec<[f32; 2]> = ray[..2].iter().map(|q| px(q.0, q.1)).collect();
        p.polyline(&pts, false, colour, 1.8, None);
        if real {
            p.line(
                px(ray[1].0, ray[1].1),
                px(image.0, image.1),
                colour,
                1.8,
                None,
            );
        } else {
            // A virtual image: the rays diverge; their backward extensions meet at the image.
            let (dx, dy) = (ray[1].0 - image.0, ray[1].1 - image.1);
            let far = (ray[1].0 + dx * 2.0, ray[1].1 + dy * 2.0);
            p.line(px(ray[1].0, ray[1].1), px(far.0, far.1), colour, 1.8, None);
            p.line(
                px(ray[1].0, ray[1].1),
                px(image.0, image.1),
                with_alpha(colour, 0.6),
                1.2,
                Some(4.0),
            );
        }
    }
    let img_colour = if real {
        pal.chosen
    } else {
        with_alpha(pal.chosen, 0.6)
    };
    p.arrow(px(b, 0.0), px(image.0, image.1), img_colour, 3.0);
    let b_text = format!(
        "b = {}{}",
        lens.and_then(|l| l.image.as_ref())
            .map_or_else(String::new, display),
        if real {
            ""
        } else {
            lang.pick(" (virtual)", " (virtuell)")
        }
    );
    let at = px(b, 0.0);
    p.text(
        [
            at[0],
            at[1] - 10.0 * p.ppp * h.signum() as f32 - 4.0 * p.ppp,
        ],
        &b_text,
        12.0,
        pal.chosen,
        Align::Center,
    );
    if let Some(m) = lens.and_then(|l| l.magnification.as_ref()) {
        let t = format!("m = −b/g = {}", display(m));
        p.label(
            px(x_lo * 0.95, -y_ext * 0.85),
            &t,
            pal.tag(12.0, 0.9),
            Align::Left,
        );
    }
    // A screen elsewhere than b catches a disc instead of a point: the blur.
    if let Some(s) = screen.filter(|s| *s > 0.0 && real) {
        p.line(px(s, -lens_h), px(s, lens_h), pal.muted, 2.0, Some(6.0));
        let ys: Vec<f64> = rays
            .iter()
            .map(|r| {
                let (a, c) = (r[1], image);
                a.1 + (c.1 - a.1) * (s - a.0) / (c.0 - a.0)
            })
            .collect();
        let (lo, hi) = ys
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), y| (l.min(*y), h.max(*y)));
        p.line(px(s, lo), px(s, hi), pal.warn, 4.0, None);
        let t = if (s - b).abs() < 1e-9 {
            lang.pick("sharp", "scharf").to_string()
        } else {
            format!(
                "{} {}",
                lang.pick("blur", "Unschärfe"),
                cg_core::trace::format_decimal(hi - lo, 2)
            )
        };
        let at = px(s, hi);
        p.label(
            [at[0] + 6.0 * p.ppp, at[1] - 10.0 * p.ppp],
            &t,
            pal.tag_in(pal.warn, 11.0, 0.9),
            Align::Left,
        );
    }
}
