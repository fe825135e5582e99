//! The Phong panel's picture: the sphere rendered flat, Gouraud and Phong by the core, the
//! side view of the vectors at P, their layout, and the overlays drawn on them.

use super::controls::shading_name;
use super::{
    ARROW, PhongPanel, Renders, ShownTile, TILE_BG, TileRender, TileSpot, ViewKind, ViewsLayout,
};
use crate::canvas::Tag;
use crate::canvas::{Align, Painter, Palette, hash_of, text::subscript, with_alpha};
use cg_core::Lang;
use cg_core::phong::{self, LightKind, Model, Phong, PhongInput, Term, line};
use cg_core::phong_scene::{self, LitSphere, Projector};
use cg_core::render::{Framebuffer, Renderer, Shading};
use cg_core::trace::format_decimal;
use glam::{DVec2, DVec3, Vec3};
use tiny_skia::Color;

impl PhongPanel {
    /// The views (top) and the hand computation, one line per step (below).
    pub(super) fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let avail = ui.available_rect_before_wrap();
        let ppp = ui.ctx().pixels_per_point();
        let layout = views_layout(avail.width(), avail.height(), ppp);
        let views = egui::Rect::from_min_size(avail.min, egui::vec2(avail.width(), layout.height));
        let response = ui.allocate_rect(views, egui::Sense::click());
        self.views_ui(ui, &response, views, &layout, step, lang);
        ui.add_space(6.0);
        self.sheet_ui(ui, step, lang);
    }

    pub(super) fn views_ui(
        &mut self,
        ui: &mut egui::Ui,
        response: &egui::Response,
        rect: egui::Rect,
        layout: &ViewsLayout,
        step: usize,
        lang: Lang,
    ) {
        let spots = layout.spots.as_slice();
        let ppp = ui.ctx().pixels_per_point();
        let dark = ui.visuals().dark_mode;
        // A click on a sphere (as shown in the last frame) picks P and n there.
        let sphere = self.sphere;
        let hit_at = |pos: egui::Pos2, tiles: &[ShownTile]| {
            let t = tiles.iter().find(|t| t.rect.contains(pos))?;
            let px = (pos - t.rect.min) * t.ppp;
            phong_scene::pick(&sphere?, &t.projector, f64::from(px.x), f64::from(px.y))
        };
        if response
            .hover_pos()
            .is_some_and(|pos| hit_at(pos, &self.last_tiles).is_some())
        {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Crosshair);
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
            && let (Some(hit), Some(s)) = (hit_at(pos, &self.last_tiles), sphere)
        {
            self.input = s.picked(&self.input, hit);
            let recomputed = self.shell.memo.refresh(&self.input);
            self.refit_sphere(recomputed);
        }

        let run = self.shell.memo.ok_arc();
        let sphere = self.sphere;
        // Render when the input or the layout changed.
        let key = hash_of(&(&self.input, sphere, spots), 3);
        if run.is_some() && self.renders.as_ref().is_none_or(|r| r.key != key) {
            self.renders = sphere.and_then(|s| {
                render_tiles(&mut self.renderer, &self.input, &s, spots)
                    .map(|tiles| Renders { key, tiles })
            });
        }
        let renders = if run.is_some() {
            self.renders.as_ref()
        } else {
            None
        };
        self.last_tiles = renders
            .map(|r| {
                spots
                    .iter()
                    .filter_map(|s| {
                        let ViewKind::Render(shading) = s.kind else {
                            return None;
                        };
                        let t = r.tiles.iter().find(|t| t.shading == shading)?;
                        Some(ShownTile {
                            shading,
                            rect: egui::Rect::from_min_size(
                                rect.min + egui::vec2(s.min[0] as f32, s.min[1] as f32) / ppp,
                                egui::Vec2::splat(s.size as f32 / ppp),
                            ),
                            ppp,
                            projector: t.projector,
                        })
                    })
                    .collect()
            })
            .unwrap_or_default();

        let decimals = self.decimals();
        let input = self.input.clone();
        let key = hash_of(
            &(
                &input,
                sphere,
                layout,
                step,
                dark,
                lang,
                decimals,
                run.is_some(),
            ),
            11,
        );
        self.shell.canvas.show(ui, rect, key, |p| {
            let pal = Palette::new(dark);
            match (run.as_deref(), renders, sphere) {
                (Some(run), Some(renders), Some(sphere)) => {
                    let scene = SceneOverlay {
                        run,
                        input: &input,
                        sphere,
                        step,
                        lang,
                        decimals,
                    };
                    for spot in spots {
                        match spot.kind {
                            ViewKind::Render(shading) => {
                                if let Some(tile) =
                                    renders.tiles.iter().find(|t| t.shading == shading)
                                {
                                    draw_tile(p, spot, tile, &scene);
                                }
                            }
                            ViewKind::Side => draw_side(p, spot, &scene),
                        }
                    }
                    draw_caption(p, layout, &scene, &pal);
                }
                _ => {
                    p.text(
                        [p.width() / 2.0, p.height() / 2.0],
                        lang.pick(
                            "No picture: the input is not valid (see the message above).",
                            "Kein Bild: die Eingabe ist ungültig (siehe die Meldung oben).",
                        ),
                        13.0,
                        pal.muted,
                        Align::Center,
                    );
                }
            }
        });
    }
}

/// The views: the Phong-shaded sphere and the side view of the vectors large, the flat and the
/// Gouraud view small beside them on a wide canvas, below them on a narrow one.
pub(super) fn views_layout(width: f32, height: f32, ppp: f32) -> ViewsLayout {
    let gap = 8.0;
    // At least the canvas minimum of every panel (plus a little for the flat and Gouraud row).
    let budget = (height * 0.66).max(crate::panels::MIN_CANVAS.y + 10.0);
    let px = |x: f32| (x * ppp).round().max(1.0) as u32;
    let caption = 38.0;
    // Wide: [Phong B][side B][flat c / Gouraud c], c = (B − gap)/2, caption below.
    let big = ((width - 2.0 * gap) / 2.5).min(270.0).min(budget - caption);
    if big >= 190.0 {
        let small = (big - gap) / 2.0;
        let total = 2.0 * big + small + 2.0 * gap;
        let x0 = ((width - total) / 2.0).max(0.0);
        let x2 = x0 + 2.0 * (big + gap);
        let spot = |kind, x: f32, y: f32, size: f32| TileSpot {
            kind,
            min: [px(x), px(y)],
            size: px(size),
        };
        return ViewsLayout {
            spots: vec![
                spot(ViewKind::Render(Shading::Phong), x0, 0.0, big),
                spot(ViewKind::Side, x0 + big + gap, 0.0, big),
                spot(ViewKind::Render(Shading::Flat), x2, 0.0, small),
                spot(ViewKind::Render(Shading::Gouraud), x2, small + gap, small),
            ],
            caption: [
                x0 * ppp,
                (big + 4.0) * ppp,
                total * ppp,
                (caption - 4.0) * ppp,
            ],
            narrow: false,
            height: big + caption,
        };
    }
    // Narrow: [Phong B][side B] above, [flat c][Gouraud c][caption] below.
    let big = ((width - gap) / 2.0).clamp(60.0, 240.0);
    let small = (budget - big - gap).min(big * 0.55).max(40.0);
    let total = 2.0 * big + gap;
    let x0 = ((width - total) / 2.0).max(0.0);
    let y1 = big + gap;
    let spot = |kind, x: f32, y: f32, size: f32| TileSpot {
        kind,
        min: [px(x), px(y)],
        size: px(size),
    };
    let text_x = x0 + 2.0 * (small + gap);
    ViewsLayout {
        spots: vec![
            spot(ViewKind::Render(Shading::Phong), x0, 0.0, big),
            spot(ViewKind::Side, x0 + big + gap, 0.0, big),
            spot(ViewKind::Render(Shading::Flat), x0, y1, small),
            spot(
                ViewKind::Render(Shading::Gouraud),
                x0 + small + gap,
                y1,
                small,
            ),
        ],
        caption: [
            text_x * ppp,
            y1 * ppp,
            (x0 + total - text_x).max(0.0) * ppp,
            small * ppp,
        ],
        narrow: true,
        height: y1 + small,
    }
}

pub(super) fn render_tiles(
    renderer: &mut Renderer,
    input: &PhongInput,
    sphere: &LitSphere,
    spots: &[TileSpot],
) -> Option<Vec<TileRender>> {
    let camera = phong_scene::camera(input, sphere)?;
    let scene = phong_scene::scene(input, sphere).ok()?;
    let bg = Vec3::from_array(TILE_BG);
    spots
        .iter()
        .filter_map(|s| match s.kind {
            ViewKind::Render(shading) => Some((shading, s.size)),
            ViewKind::Side => None,
        })
        .map(|(shading, size)| {
            let mut framebuffer = Framebuffer::new(size, size).ok()?;
            let settings = phong_scene::settings(input, shading, bg);
            renderer
                .render(&scene, &camera, &settings, &mut framebuffer)
                .ok()?;
            Some(TileRender {
                shading,
                framebuffer,
                projector: Projector::new(&camera, size, size)?,
            })
        })
        .collect()
}

/// The colour at P's pixel of a view.
pub(super) fn pixel_at(t: &TileRender, p: DVec3) -> Option<[u8; 4]> {
    let at = t.projector.project(p)?;
    if at.x < 0.0 || at.y < 0.0 {
        return None;
    }
    t.framebuffer
        .pixel(at.x.floor() as u32, at.y.floor() as u32)
}

/// What the overlays show.
pub(super) struct SceneOverlay<'a> {
    run: &'a Phong,
    input: &'a PhongInput,
    sphere: LitSphere,
    step: usize,
    lang: Lang,
    decimals: usize,
}

impl SceneOverlay<'_> {
    /// The pseudocode line and light of step `s`.
    pub(super) fn line_of(&self, s: usize) -> (Option<usize>, Option<usize>) {
        self.run.trace.steps.get(s).map_or((None, None), |st| {
            (
                st.line,
                st.data
                    .get("light")
                    .and_then(serde_json::Value::as_u64)
                    .map(|j| j as usize),
            )
        })
    }

    /// How far the computation has got to a vector: not yet, done, or in the current step.
    pub(super) fn state(&self, line: usize, light: Option<usize>) -> Stage {
        let matches = |s: usize| {
            let (l, j) = self.line_of(s);
            l == Some(line) && (light.is_none() || j == light)
        };
        if matches(self.step) {
            Stage::Now
        } else if (0..self.step).any(matches) {
            Stage::Done
        } else {
            Stage::Later
        }
    }

    /// The light (from 0) of the current step, when the step is about an angle:
    /// `(light, Θ shown, α shown)`.
    pub(super) fn angles(&self) -> Option<(usize, bool, bool)> {
        let (line, light) = self.line_of(self.step);
        let j = light?.checked_sub(1)?;
        let theta = line == Some(line::COS_THETA);
        let alpha =
            line.is_some_and(|l| [line::COS_ALPHA, line::OTHER_FORM, line::POWER].contains(&l));
        (theta || alpha).then_some((j, theta, alpha))
    }

    /// The vectors to draw: direction, colour, name, stage, dashed.
    pub(super) fn vectors(&self, with_view: bool) -> Vec<Vector> {
        let run = self.run;
        let mut out = vec![(
            run.n_hat,
            Ink::N,
            "n̂".to_string(),
            self.state(line::NORMAL, None),
            false,
        )];
        let several = run.lights.len() > 1;
        for (j, lt) in run.lights.iter().enumerate() {
            let k = j + 1;
            let sub = if several { subscript(k) } else { String::new() };
            let mut st = self.state(line::LIGHT, Some(k));
            if self.state(line::SPOT, Some(k)) == Stage::Now {
                st = Stage::Now;
            }
            out.push((lt.l_hat, Ink::L, format!("l̂{sub}"), st, false));
            if with_view {
                if let Some(h) = lt.h {
                    out.push((
                        h,
                        Ink::H,
                        format!("ĥ{sub}"),
                        self.state(line::HALF, Some(k)),
                        false,
                    ));
                }
                if self.state(line::OTHER_FORM, Some(k)) == Stage::Now {
                    out.push((lt.r_l, Ink::R, format!("r̂_l{sub}"), Stage::Now, true));
                }
            }
        }
        if with_view {
            out.push((
                run.v_hat,
                Ink::V,
                "v̂".to_string(),
                self.state(line::VIEWER, None),
                false,
            ));
            if self.input.model == Model::Phong {
                out.push((
                    run.r_v,
                    Ink::R,
                    "r̂_v".to_string(),
                    self.state(line::REFLECT, None),
                    false,
                ));
            }
        }
        out
    }
}

/// How far the computation has got to a vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Stage {
    Later,
    Done,
    Now,
}

pub(super) fn rgb8(r: u8, g: u8, b: u8) -> Color {
    Color::from_rgba8(r, g, b, 255)
}

/// The vectors' colours on the dark views.
pub(super) struct Ink;
impl Ink {
    const N: [u8; 3] = [96, 160, 255];
    const L: [u8; 3] = [255, 196, 48];
    const V: [u8; 3] = [90, 215, 130];
    const R: [u8; 3] = [255, 98, 98];
    const H: [u8; 3] = [200, 130, 255];
    pub(super) fn c(c: [u8; 3]) -> Color {
        rgb8(c[0], c[1], c[2])
    }
}

pub(super) const WHITE: [u8; 3] = [236, 238, 244];
pub(super) const MUTED: [u8; 3] = [150, 156, 170];

pub(super) fn label_bg() -> Color {
    Color::from_rgba8(18, 20, 26, 200)
}

/// Labels placed so far on a view, to keep new ones clear of them.
pub(super) struct Labels(Vec<[f32; 2]>);

impl Labels {
    /// Draws `s` near `at`, moved down in steps until it is clear of the labels before it.
    pub(super) fn put(&mut self, p: &mut Painter, at: [f32; 2], s: &str, size: f32, fg: Color) {
        let step = 15.0 * p.ppp;
        let w = p.text_width(s, size);
        let mut pos = at;
        for k in 0..6 {
            let clear = self.0.iter().all(|q| {
                (q[0] - pos[0]).abs() > (w / 2.0 + 14.0 * p.ppp) || (q[1] - pos[1]).abs() > step
            });
            if clear {
                break;
            }
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            pos = [at[0], at[1] + sign * step * (k / 2 + 1) as f32];
        }
        // Inside the view.
        let m = 4.0 * p.ppp;
        let half_h = size * p.ppp * 0.7;
        let pos = [
            pos[0].clamp(w / 2.0 + m, (p.width() - w / 2.0 - m).max(w / 2.0 + m)),
            pos[1].clamp(half_h + m, (p.height() - half_h - m).max(half_h + m)),
        ];
        self.0.push(pos);
        p.label(pos, s, Tag::new(size, fg, label_bg()), Align::Center);
    }
}

/// A label to draw once every arrow is drawn: position, text, size, colour.
pub(super) type PendingLabel = ([f32; 2], String, f32, Color);

/// A vector to draw: direction, colour, name, stage, dashed.
pub(super) type Vector = (DVec3, [u8; 3], String, Stage, bool);

/// An arrow for a vector at its stage; returns its name's label, beyond the tip.
pub(super) fn vector_arrow(
    p: &mut Painter,
    from: [f32; 2],
    to: [f32; 2],
    ink: [u8; 3],
    name: &str,
    stage: Stage,
    dashed: bool,
) -> PendingLabel {
    let (alpha, width) = match stage {
        Stage::Later => (0.3, 1.4),
        Stage::Done => (0.95, 2.2),
        Stage::Now => (1.0, 3.6),
    };
    let color = with_alpha(Ink::c(ink), alpha);
    if dashed {
        p.line(from, to, color, width, Some(4.0));
        p.arrow(lerp2(from, to, 0.85), to, color, width);
    } else {
        p.arrow(from, to, color, width);
    }
    let d = [to[0] - from[0], to[1] - from[1]];
    let l = (d[0] * d[0] + d[1] * d[1]).sqrt().max(1.0);
    let at = [
        to[0] + d[0] / l * 13.0 * p.ppp,
        to[1] + d[1] / l * 13.0 * p.ppp,
    ];
    let fg = if stage == Stage::Later {
        Ink::c(MUTED)
    } else {
        Ink::c(WHITE)
    };
    let size = if stage == Stage::Now { 13.0 } else { 12.0 };
    (at, name.to_string(), size, fg)
}

/// Arrows for `vectors` from `from` (tips by `tip`), then their labels on top. Vectors with a
/// negative component along `below` (under the tangent plane) are dashed.
pub(super) fn arrows(
    p: &mut Painter,
    labels: &mut Labels,
    from: [f32; 2],
    vectors: Vec<Vector>,
    tip: &dyn Fn(DVec3) -> Option<[f32; 2]>,
    all_dashed: bool,
    below: Option<DVec3>,
) {
    let mut pending = Vec::new();
    for (dir, ink, name, stage, dashed) in vectors {
        let under = below.is_some_and(|n| dir.dot(n) < -1e-9);
        if let Some(to) = tip(dir) {
            pending.push(vector_arrow(
                p,
                from,
                to,
                ink,
                &name,
                stage,
                dashed || all_dashed || under,
            ));
        }
    }
    for (at, s, size, fg) in pending {
        labels.put(p, at, &s, size, fg);
    }
}

/// Vectors with the same direction share one arrow and one label (`l̂ = r̂_v`).
pub(super) fn merge_equal(vectors: Vec<Vector>) -> Vec<Vector> {
    let mut out: Vec<Vector> = Vec::new();
    for v in vectors {
        if let Some(same) = out
            .iter_mut()
            .find(|o| o.0.dot(v.0) > 0.5f64.to_radians().cos())
        {
            same.2 = format!("{} = {}", same.2, v.2);
            if v.3 == Stage::Now || (v.3 == Stage::Done && same.3 == Stage::Later) {
                same.3 = v.3;
            }
        } else {
            out.push(v);
        }
    }
    out
}

/// Draws one rendered view into its own pixmap (so the overlay stays inside) and puts it in
/// place.
pub(super) fn draw_tile(
    p: &mut Painter,
    spot: &TileSpot,
    tile: &TileRender,
    sc: &SceneOverlay<'_>,
) {
    let Some(mut local) = Painter::new(spot.size, spot.size, p.ppp, Color::BLACK) else {
        return;
    };
    blit(&mut local, &tile.framebuffer, 0, 0);
    overlay(&mut local, tile, sc);
    put(p, &local, spot);
}

pub(super) fn put(p: &mut Painter, local: &Painter, spot: &TileSpot) {
    p.paste(&local.pixmap, [spot.min[0] as i32, spot.min[1] as i32]);
}

/// P, n̂ and l̂, the lights and the labels on a rendered view. Seen from V, v̂ points at the eye
/// and `r̂_v` lies on the line of n̂: those are drawn in the side view.
pub(super) fn overlay(p: &mut Painter, tile: &TileRender, sc: &SceneOverlay<'_>) {
    let size = p.width();
    let pp = p.ppp;
    let proj = &tile.projector;
    let run = sc.run;
    let lang = sc.lang;
    let white = Ink::c(WHITE);
    let to_px = |v: DVec2| [v.x as f32, v.y as f32];
    let main = tile.shading == Shading::Phong;
    let mut labels = Labels(Vec::new());
    let visible = run.n_dot_v > 0.0;
    // The title and the value at P's pixel are drawn last, over everything; their places are
    // kept from the start, so the other labels keep clear of them.
    let title = if size > 150.0 * pp {
        shading_name(tile.shading, lang)
    } else {
        match tile.shading {
            Shading::Flat => "Flat",
            Shading::Gouraud => "Gouraud",
            _ => "Phong",
        }
    };
    let title_size = if main { 12.5 } else { 11.0 };
    // A tile too small for its name takes the name's first letters ("Gour." in 46 px).
    let title = if p.text_width(title, title_size) > size - 10.0 * pp && title.len() > 5 {
        match tile.shading {
            Shading::Gouraud => "Gour.",
            _ => title,
        }
    } else {
        title
    };
    p.reserve_label([6.0 * pp, 11.0 * pp], title, title_size, Align::Left);
    let caption = if visible && let Some(px) = pixel_at(tile, run.point) {
        // The triple with fewer decimals on a small view, or nothing when even that is too wide.
        let fits = |s: &String| p.text_width(s, 11.0) <= size - 12.0 * pp;
        [3, 2]
            .into_iter()
            .map(|d| format!("P: {}", pixel_text(px, sc.input, d)))
            .find(fits)
    } else {
        None
    };
    if let Some(s) = &caption {
        p.reserve_label([6.0 * pp, size - 10.0 * pp], s, 11.0, Align::Left);
    }

    if main {
        // Lights with a position, and a spot's axis.
        for (j, (lt, light)) in run.lights.iter().zip(&sc.input.lights).enumerate() {
            let Some(pos) = lt.position else { continue };
            let Some(at) = proj.project(pos).map(to_px) else {
                continue;
            };
            if let LightKind::Spot { direction, .. } = light.kind {
                let reach = (run.point - pos).length() * 1.15;
                if let Some((_, d)) = phong::normalise(direction)
                    && let Some(end) = proj.project(pos + reach * d).map(to_px)
                {
                    p.line(at, end, with_alpha(Ink::c(Ink::L), 0.7), 1.2, Some(5.0));
                }
            }
            if at[0] > -20.0 && at[1] > -20.0 && at[0] < size + 20.0 && at[1] < size + 20.0 {
                sun(p, at, Ink::c(Ink::L));
                let name = if run.lights.len() > 1 {
                    format!("L{}", subscript(j + 1))
                } else {
                    "L".into()
                };
                labels.put(
                    p,
                    [at[0] + 16.0 * pp, at[1] - 12.0 * pp],
                    &name,
                    12.0,
                    white,
                );
            }
        }
    }

    let Some(p_at) = proj.project(run.point).map(to_px) else {
        return;
    };
    labels.0.push(p_at);
    if main {
        let len = ARROW * sc.sphere.radius;
        if let Some((j, theta, _)) = sc.angles()
            && theta
            && let Some(lt) = run.lights.get(j)
        {
            let project = |q: DVec3| proj.project(q).map(to_px);
            arc(
                p,
                &mut labels,
                &project,
                run.point,
                run.n_hat,
                lt.l_hat,
                0.45 * len,
                "Θ",
                Ink::c(Ink::L),
            );
        }
        let tip = |dir: DVec3| proj.project(run.point + len * dir).map(to_px);
        arrows(
            p,
            &mut labels,
            p_at,
            merge_equal(sc.vectors(false)),
            &tip,
            !visible,
            None,
        );
        // v̂ points at the eye: seen end-on, a ring around P.
        let stage = sc.state(line::VIEWER, None);
        let (alpha, width) = match stage {
            Stage::Later => (0.3, 1.2),
            Stage::Done => (0.95, 2.0),
            Stage::Now => (1.0, 3.0),
        };
        p.circle(p_at, 8.0, with_alpha(Ink::c(Ink::V), alpha), width);
        labels.put(
            p,
            [p_at[0] - 20.0 * pp, p_at[1] + 16.0 * pp],
            "v̂",
            11.0,
            if stage == Stage::Later {
                Ink::c(MUTED)
            } else {
                white
            },
        );
    }

    // P itself.
    if visible {
        p.disc(p_at, 4.0, white);
        p.circle(p_at, 4.0, rgb8(20, 20, 26), 1.2);
    } else {
        p.circle(p_at, 5.0, white, 1.5);
    }
    let name = if visible {
        "P".to_string()
    } else {
        lang.pick("P (far side, n̂·v̂ < 0)", "P (Rückseite, n̂·v̂ < 0)")
            .to_string()
    };
    // A thumbnail has no room for the name beside its title and value: its disc is P.
    if main || size > 150.0 * pp {
        p.label(
            [p_at[0] + 9.0 * pp, p_at[1] - 10.0 * pp],
            &name,
            Tag::new(12.0, white, label_bg()),
            Align::Left,
        );
    }

    // The title and the value at P's pixel.
    p.label(
        [6.0 * pp, 11.0 * pp],
        title,
        Tag::new(title_size, white, label_bg()),
        Align::Left,
    );
    if let Some(s) = &caption {
        p.label(
            [6.0 * pp, size - 10.0 * pp],
            s,
            Tag::new(11.0, white, label_bg()),
            Align::Left,
        );
    }
    if main {
        p.text(
            [size - 6.0 * pp, 11.0 * pp],
            lang.pick("click: new P", "Klick: neues P"),
            10.5,
            Ink::c(MUTED),
            Align::Right,
        );
    }
}

/// A pixel as the sheet shows intensities: one number for grey, else a triple.
pub(super) fn pixel_text(px: [u8; 4], input: &PhongInput, decimals: usize) -> String {
    let v = |c: u8| format_decimal(f64::from(c) / 255.0, decimals);
    if all_grey(input) {
        v(px[0])
    } else {
        format!("({}, {}, {})", v(px[0]), v(px[1]), v(px[2]))
    }
}

/// The vectors at P seen from the side: orthographic, from a little above the tangent plane,
/// turned so that l̂ points right and v̂ left. The textbook figure with true angles, which the
/// view from V cannot show.
pub(super) fn draw_side(p: &mut Painter, spot: &TileSpot, sc: &SceneOverlay<'_>) {
    let bg = TILE_BG.map(|c| (c * 255.0).round() as u8);
    let Some(mut q) = Painter::new(spot.size, spot.size, p.ppp, rgb8(bg[0], bg[1], bg[2])) else {
        return;
    };
    side(&mut q, sc);
    put(p, &q, spot);
}

pub(super) fn side(p: &mut Painter, sc: &SceneOverlay<'_>) {
    let run = sc.run;
    let lang = sc.lang;
    let size = p.width();
    let pp = p.ppp;
    let n = run.n_hat;
    // The parts of l̂ and v̂ along the tangent plane, weighted by their length: the longer one
    // decides more of the direction, so neither points at the camera.
    let tangential = |u: DVec3| u - u.dot(n) * n;
    let any_perp = || {
        let a = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
        phong::normalise(tangential(a)).map_or(DVec3::X, |(_, t)| t)
    };
    let tl = run
        .lights
        .first()
        .map_or(DVec3::ZERO, |l| tangential(l.l_hat));
    let tv = tangential(run.v_hat);
    let right = phong::normalise(tl - tv)
        .or_else(|| phong::normalise(tl))
        .map_or_else(any_perp, |(_, r)| r);
    let fwd = n.cross(right);
    let tilt = 20f64.to_radians();
    let up = tilt.sin() * fwd + tilt.cos() * n;
    let unit = f64::from(size) * 0.33;
    let origin = [size * 0.5, size * 0.64];
    let to_px = |u: DVec3| {
        [
            origin[0] + (unit * u.dot(right)) as f32,
            origin[1] - (unit * u.dot(up)) as f32,
        ]
    };
    let pt = |q: DVec3| Some(to_px(q - run.point));

    // The tangent plane at P, seen slightly from above.
    let plane: Vec<[f32; 2]> = (0..48)
        .map(|i| {
            let a = f64::from(i) / 48.0 * std::f64::consts::TAU;
            to_px(1.3 * (a.cos() * right + a.sin() * fwd))
        })
        .collect();
    p.fill_polygon(&plane, Color::from_rgba8(150, 160, 185, 46));
    p.polyline(
        &plane,
        true,
        Color::from_rgba8(150, 160, 185, 150),
        1.0,
        None,
    );
    let at = to_px(-1.3 * fwd);
    p.text(
        [at[0], at[1] + 9.0 * pp],
        lang.pick("tangent plane at P", "Tangentialebene in P"),
        10.0,
        Ink::c(MUTED),
        Align::Center,
    );

    let mut labels = Labels(vec![origin]);
    // The angles of the current step, and the mirror at the reflection step.
    if let Some((j, theta, alpha)) = sc.angles()
        && let Some(lt) = run.lights.get(j)
    {
        if theta {
            arc(
                p,
                &mut labels,
                &pt,
                run.point,
                n,
                lt.l_hat,
                0.42,
                "Θ",
                Ink::c(Ink::L),
            );
        }
        if alpha {
            match (sc.input.model, lt.h) {
                (Model::BlinnPhong, Some(h)) => {
                    arc(
                        p,
                        &mut labels,
                        &pt,
                        run.point,
                        n,
                        h,
                        0.42,
                        "α",
                        Ink::c(Ink::H),
                    );
                }
                _ => arc(
                    p,
                    &mut labels,
                    &pt,
                    run.point,
                    lt.l_hat,
                    run.r_v,
                    0.55,
                    "α",
                    Ink::c(Ink::R),
                ),
            }
        }
    }
    if sc.state(line::REFLECT, None) == Stage::Now {
        arc(
            p,
            &mut labels,
            &pt,
            run.point,
            n,
            run.v_hat,
            0.38,
            "",
            Ink::c(Ink::V),
        );
        arc(
            p,
            &mut labels,
            &pt,
            run.point,
            n,
            run.r_v,
            0.38,
            "",
            Ink::c(Ink::R),
        );
    }
    let tip = |dir: DVec3| Some(to_px(dir));
    arrows(
        p,
        &mut labels,
        origin,
        merge_equal(sc.vectors(true)),
        &tip,
        false,
        Some(n),
    );
    p.disc(origin, 4.0, Ink::c(WHITE));
    p.circle(origin, 4.0, rgb8(20, 20, 26), 1.2);
    p.label(
        [origin[0] + 8.0 * pp, origin[1] + 12.0 * pp],
        "P",
        Tag::new(12.0, Ink::c(WHITE), label_bg()),
        Align::Left,
    );
    p.label(
        [6.0 * pp, 11.0 * pp],
        lang.pick(
            "Vectors at P, from the side",
            "Vektoren in P, von der Seite",
        ),
        Tag::new(
            if size > 150.0 * pp { 12.5 } else { 11.0 },
            Ink::c(WHITE),
            label_bg(),
        ),
        Align::Left,
    );
}

/// True when every coefficient and intensity is one grey value (the sheet shows numbers, not
/// triples).
pub(super) fn all_grey(input: &PhongInput) -> bool {
    let m = &input.material;
    [m.ambient, m.diffuse, m.specular]
        .into_iter()
        .chain(
            input
                .lights
                .iter()
                .flat_map(|l| [l.ambient, l.diffuse, l.specular]),
        )
        .all(Term::is_grey)
}

/// The caption: the hand computation's result, the pixels at P and what the picture is.
pub(super) fn draw_caption(
    p: &mut Painter,
    layout: &ViewsLayout,
    sc: &SceneOverlay<'_>,
    pal: &Palette,
) {
    let d = sc.decimals;
    let v = |x: f64| format_decimal(x, d).replace('-', "−");
    let c = sc.run.clamped;
    let value = if all_grey(sc.input) {
        v(c.x)
    } else {
        format!("({}, {}, {})", v(c.x), v(c.y), v(c.z))
    };
    let lang = sc.lang;
    let s = sc.sphere;
    let centre = s.centre.to_array().map(v);
    let hand = format!(
        "{} I' = {value}",
        lang.pick("hand computation:", "Handrechnung:")
    );
    let sphere = format!(
        "{} C = ({}, {}, {}), r = {}",
        lang.pick("sphere", "Kugel"),
        centre[0],
        centre[1],
        centre[2],
        v(s.radius)
    );
    let camera = lang.pick("camera at V", "Kamera in V");
    let hint = lang.pick(
        "Gouraud: light at the corners only",
        "Gouraud: Licht nur an den Ecken",
    );
    // Why a view's "P:" differs a little from the hand computation.
    let pixel = lang.pick(
        "P: the pixel there, 8 bit, normal from the mesh",
        "P: das Pixel dort, 8 Bit, Normale vom Netz",
    );
    let [x, y, w, h] = layout.caption;
    let pp = p.ppp;
    if layout.narrow {
        // Long values (RGB) on a line of their own.
        let head = lang.pick("hand computation:", "Handrechnung:");
        let split = p.text_width(&hand, 12.0) > w - 6.0 * pp;
        let value_line = format!("I' = {value}");
        let mut lines = vec![(hand.as_str(), 12.0, pal.text)];
        if split {
            lines = vec![
                (head, 12.0, pal.text),
                (value_line.as_str(), 12.0, pal.text),
            ];
        }
        lines.extend([
            (sphere.as_str(), 10.5, pal.muted),
            (camera, 10.5, pal.muted),
            (hint, 10.5, pal.muted),
            (pixel, 10.5, pal.muted),
        ]);
        // As many lines as the caption's box holds (the muted ones at the end go first):
        // they never run up into the views above.
        let step = 16.0 * pp;
        let fit = ((h / step).floor() as usize).max(1);
        lines.truncate(fit);
        let top = y + (h - step * lines.len() as f32) / 2.0 + step / 2.0;
        for (i, (s, size, color)) in lines.iter().enumerate() {
            p.text(
                [x + 4.0 * pp, top + i as f32 * step],
                s,
                *size,
                *color,
                Align::Left,
            );
        }
    } else {
        let cx = x + w / 2.0;
        p.text([cx, y + h * 0.25], &hand, 12.5, pal.text, Align::Center);
        p.text(
            [cx, y + h * 0.6],
            &format!("{sphere}  ·  {camera}  ·  {hint}"),
            10.5,
            pal.muted,
            Align::Center,
        );
        p.text([cx, y + h * 0.85], pixel, 10.5, pal.muted, Align::Center);
    }
}

/// Copies a framebuffer into the pixmap at `(x0, y0)` (opaque, so premultiplied as it is).
pub(super) fn blit(p: &mut Painter, fb: &Framebuffer, x0: u32, y0: u32) {
    let pw = p.pixmap.width();
    let ph = p.pixmap.height();
    let (w, h) = (fb.width(), fb.height());
    let data = p.pixmap.data_mut();
    for y in 0..h {
        let ty = y0 + y;
        if ty >= ph {
            break;
        }
        let cols = w.min(pw.saturating_sub(x0));
        let src = (y * w * 4) as usize;
        let dst = ((ty * pw + x0) * 4) as usize;
        let n = (cols * 4) as usize;
        if let (Some(s), Some(d)) = (fb.colour.get(src..src + n), data.get_mut(dst..dst + n)) {
            d.copy_from_slice(s);
        }
    }
}

pub(super) fn lerp2(a: [f32; 2], b: [f32; 2], t: f32) -> [f32; 2] {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
}

/// A small sun: a disc with rays.
pub(super) fn sun(p: &mut Painter, at: [f32; 2], color: Color) {
    p.disc(at, 5.0, color);
    let pp = p.ppp;
    for k in 0..8 {
        let a = k as f32 * std::f32::consts::FRAC_PI_4;
        let (s, c) = a.sin_cos();
        p.line(
            [at[0] + c * 7.5 * pp, at[1] + s * 7.5 * pp],
            [at[0] + c * 11.0 * pp, at[1] + s * 11.0 * pp],
            color,
            1.5,
            None,
        );
    }
}

/// The arc of the angle between the unit vectors `a` and `b` at `p` (radius `rho`, world
/// units), labelled `name = …°` unless `name` is empty.
#[allow(clippy::too_many_arguments)]
pub(super) fn arc(
    painter: &mut Painter,
    labels: &mut Labels,
    project: &dyn Fn(DVec3) -> Option<[f32; 2]>,
    p: DVec3,
    a: DVec3,
    b: DVec3,
    rho: f64,
    name: &str,
    color: Color,
) {
    let w = a.dot(b).clamp(-1.0, 1.0).acos();
    if w < 1e-3 {
        return;
    }
    let sin = w.sin();
    let at = |t: f64| {
        let d = if sin < 1e-6 {
            a
        } else {
            (((1.0 - t) * w).sin() * a + (t * w).sin() * b) / sin
        };
        project(p + rho * d)
    };
    let pts: Vec<[f32; 2]> = (0..=24).filter_map(|i| at(f64::from(i) / 24.0)).collect();
    painter.polyline(&pts, false, color, 2.0, None);
    if name.is_empty() {
        return;
    }
    if let (Some(mid), Some(c)) = (at(0.5), project(p)) {
        let d = [mid[0] - c[0], mid[1] - c[1]];
        let l = (d[0] * d[0] + d[1] * d[1]).sqrt().max(1.0);
        let pos = [
            mid[0] + d[0] / l * 18.0 * painter.ppp,
            mid[1] + d[1] / l * 18.0 * painter.ppp,
        ];
        let s = format!("{name} = {}°", format_decimal(w.to_degrees(), 1));
        labels.put(painter, pos, &s, 12.0, Ink::c(WHITE));
    }
}
