//! The pipeline panel's picture: the view with orbit, zoom and picking, the overlays composed
//! on the framebuffer (depth view, wireframe, near-plane cuts, the pick, the task's point,
//! legends), and the second view of the camera and its view volume.

use super::panes::vec_text;
use super::{PipelinePanel, ProjectionKind, SideView, count};
use crate::canvas::Tag;
use crate::canvas::{Align, Painter, Palette, View, hash_of, with_alpha};
use cg_core::Lang;
use cg_core::render::overlay::{self, NearCut};
use cg_core::render::pipeline::NO_FACE;
use cg_core::render::trace::{VertexInput, trace_vertex};
use cg_core::render::{Camera, Framebuffer, LightKind, Projection, Scene};
use cg_core::trace::format_decimal;
use glam::{DMat4, DVec3};

impl PipelinePanel {
    pub(super) fn view_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let ppp = ui.ctx().pixels_per_point();
        let size = [
            ((rect.width() * ppp).round() as u32).clamp(1, 16384),
            ((rect.height() * ppp).round() as u32).clamp(1, 16384),
        ];
        self.last_view = Some((rect, ppp));

        // Orbit by dragging, zoom by scrolling, pick by clicking.
        self.dragging = response.dragged();
        if response.dragged() {
            let d = response.drag_delta();
            let o = &mut self.input.orbit;
            o.yaw -= f64::from(d.x) * 0.01;
            o.pitch = (o.pitch + f64::from(d.y) * 0.01).clamp(-1.5, 1.5);
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
        } else if response.hovered() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Crosshair);
        }
        let mut zoomed = false;
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                zoomed = true;
                let k = (-f64::from(scroll) * 0.002).exp();
                match self.input.projection {
                    ProjectionKind::Perspective => {
                        self.input.orbit.distance =
                            (self.input.orbit.distance * k).clamp(0.05, 500.0);
                    }
                    ProjectionKind::Orthographic => {
                        self.input.ortho_height = (self.input.ortho_height * k).clamp(0.01, 100.0);
                    }
                }
            }
        }
        // While the camera moves the view is drawn at a reduced resolution; one more frame
        // after the motion draws it at the full one.
        self.moving = self.dragging || zoomed;
        if self.moving {
            ui.ctx().request_repaint();
        }
        let dark = ui.visuals().dark_mode;
        let key_before = self.render_key;
        self.update(size, dark);
        let rendered = self.render_key != key_before;
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let x = ((pos.x - rect.min.x) * ppp).floor().max(0.0) as u32;
            let y = ((pos.y - rect.min.y) * ppp).floor().max(0.0) as u32;
            self.pick_at(x, y);
        }
        self.update_traces(dark);
        let start = crate::platform::Instant::now();
        if self.compose(ui, ppp, dark, lang) {
            let compose = start.elapsed();
            self.timing.compose = Some(compose);
            // The render and the overlay of a new frame choose the resolution of motion.
            if rendered && let Some((render, _)) = self.timing.render {
                self.motion
                    .note((render + compose).as_secs_f64(), self.moving);
            }
        }
        if let Some(t) = &self.texture {
            crate::canvas::paint_texture(ui, t, rect);
        }
        if let Some(text) = self.timing.text(self.renderer.workers().threads(), lang) {
            response.on_hover_text(text);
        }
    }

    /// Draws the framebuffer (or its depth) and the overlays into a pixmap and uploads it.
    /// Returns whether a new image was drawn.
    pub(super) fn compose(&mut self, ui: &egui::Ui, ppp: f32, dark: bool, lang: Lang) -> bool {
        // The reduced image while the camera moves: the overlays are drawn on it at the same
        // size on the screen (`ppp` scaled with it), the pick where it lies in it.
        let (source, scale) = match self.preview {
            Some(scale) => (self.preview_fb.as_ref(), scale),
            None => (self.fb.as_ref(), 1.0),
        };
        let ppp = ppp * scale;
        let (Some(fb), Some(scene)) = (source, self.scene.as_ref().map(|s| s.2.clone())) else {
            return false;
        };
        let scene = &*scene;
        let key = hash_of(
            &(
                self.render_key,
                self.input.depth_view,
                self.input.wireframe,
                self.input.near_cuts,
                self.pick_key,
                self.pick.map(|p| p.pixel),
                self.input.trace_kind,
                self.error.is_some(),
                self.task_point.map(|p| p.to_array().map(f64::to_bits)),
                lang,
                dark,
            ),
            43,
        );
        if self.image_key == Some(key) && self.texture.is_some() {
            return false;
        }
        let pal = Palette::new(dark);
        let Some(mut p) = Painter::new(fb.width(), fb.height(), ppp, pal.bg) else {
            return false;
        };
        let (w, h) = (fb.width(), fb.height());
        let mut depth_range = None;
        if self.error.is_none() {
            if self.input.depth_view {
                depth_range = draw_depth(&mut p, fb);
            } else {
                p.pixmap.data_mut().copy_from_slice(&fb.colour);
            }
        }
        let cam = self.input.camera();
        let frame = self.frame.as_ref();
        if self.input.wireframe && frame.is_some() {
            let visible = overlay::visible_faces(fb, overlay::total_faces(scene));
            if let Ok(edges) = overlay::wireframe(scene, &cam, w, h, &visible) {
                // A dense mesh (the 75k sphere) would cover the picture in lines: the more
                // edges per pixel, the fainter each one, down to a quarter.
                let per_pixel = edges.len() as f32 / (w as f32 * h as f32).max(1.0);
                let fade = (1.0 / (200.0 * per_pixel).max(1.0)).max(0.25);
                let alpha = |a: f32| (a * fade).round() as u8;
                let color = if self.input.depth_view || dark {
                    tiny_skia::Color::from_rgba8(90, 200, 255, alpha(200.0))
                } else {
                    tiny_skia::Color::from_rgba8(20, 40, 90, alpha(170.0))
                };
                hairlines(&mut p, &edges, color);
            }
        }
        if self.input.near_cuts
            && let Some(frame) = frame
        {
            draw_near_cuts(&mut p, &overlay::near_cuts(frame, w, h), &pal, lang);
        }
        // The pick: the pixel in a square with a cross hair, the vertex in a ring; each with a
        // dark halo so it shows on light and dark surfaces.
        if let Some(pick) = self.pick {
            let (x, y) = (
                (pick.pixel[0] as f32 + 0.5) * scale,
                (pick.pixel[1] as f32 + 0.5) * scale,
            );
            let halo = tiny_skia::Color::from_rgba8(20, 20, 24, 200);
            let (s, a, b) = (3.5 * ppp, 6.0 * ppp, 14.0 * ppp);
            for (color, width) in [(halo, 3.5), (pal.current, 1.5)] {
                p.rect_outline([x - s, y - s], [x + s, y + s], color, width);
                for (dx, dy) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
                    p.line(
                        [x + dx * a, y + dy * a],
                        [x + dx * b, y + dy * b],
                        color,
                        width,
                        None,
                    );
                }
            }
            if let Some(r) = self.vertex_trace().and_then(|t| t.raster) {
                let at = [r.x as f32 * scale, r.y as f32 * scale];
                p.circle(at, 7.0, halo, 4.5);
                p.circle(at, 7.0, pal.chosen, 2.0);
                p.disc(at, 2.0, pal.chosen);
            }
        }
        // The task's point: a diamond and its name, where the panel's camera sees it (the
        // task's table maps it to the task's own viewport).
        if let Some(point) = self.task_point {
            let seen = trace_vertex(&VertexInput {
                point,
                world_from_model: DMat4::IDENTITY,
                camera: cam,
                viewport: [w, h],
            })
            .ok()
            .and_then(|t| t.raster);
            let halo = tiny_skia::Color::from_rgba8(20, 20, 24, 200);
            let name = format!("P = {}", vec_text(point, 2));
            match seen {
                Some(r)
                    if r.x >= 0.0 && r.y >= 0.0 && r.x <= f64::from(w) && r.y <= f64::from(h) =>
                {
                    let at = [r.x as f32, r.y as f32];
                    let d = 7.0 * ppp;
                    let diamond = [
                        [at[0], at[1] - d],
                        [at[0] + d, at[1]],
                        [at[0], at[1] + d],
                        [at[0] - d, at[1]],
                        [at[0], at[1] - d],
                    ];
                    for (color, width) in [(halo, 4.5), (pal.current, 2.0)] {
                        for seg in diamond.windows(2) {
                            p.line(seg[0], seg[1], color, width, None);
                        }
                    }
                    p.disc(at, 2.0, pal.current);
                    p.label(
                        [at[0] + 11.0 * ppp, at[1] - 11.0 * ppp],
                        &name,
                        pal.tag(12.0, 0.85),
                        Align::Left,
                    );
                }
                _ => p.label(
                    [8.0 * ppp, 34.0 * ppp],
                    &format!(
                        "{name}: {}",
                        lang.pick(
                            "outside this view (clipped, or beside the window's shape)",
                            "außerhalb dieser Ansicht (geclippt oder neben dem Bildausschnitt)",
                        )
                    ),
                    pal.tag(12.0, 0.85),
                    Align::Left,
                ),
            }
        }
        // Legends.
        let muted_bg = with_alpha(pal.bg, 0.85);
        if let Some(frame) = frame {
            let st = frame.stats;
            let s = format!(
                "{} {} · {} {} · {} {} · {} {} · {} {}",
                count(st.triangles as u64),
                lang.pick("triangles", "Dreiecke"),
                count(st.culled as u64),
                lang.pick("culled", "entfernt (Culling)"),
                count(st.clipped as u64),
                lang.pick("clipped", "geclippt"),
                count(st.fragments),
                lang.pick("fragments", "Fragmente"),
                count(st.depth_passed),
                lang.pick("passed the z-test", "bestehen den z-Test"),
            );
            p.label(
                [8.0 * ppp, p.height() - 14.0 * ppp],
                &s,
                Tag::new(12.0, pal.text, muted_bg),
                Align::Left,
            );
        }
        if let Some((lo, hi)) = depth_range {
            p.label(
                [8.0 * ppp, 60.0 * ppp],
                &format!(
                    "{} {} ({}) … {} ({}), {}",
                    lang.pick("depth", "Tiefe"),
                    format_decimal(f64::from(lo), 4),
                    lang.pick("black", "schwarz"),
                    format_decimal(f64::from(hi), 4),
                    lang.pick("white", "weiß"),
                    lang.pick("stretched; background 1.0", "gestreckt; Hintergrund 1,0"),
                ),
                Tag::new(12.0, pal.text, muted_bg),
                Align::Left,
            );
        }
        p.label(
            [p.width() - 8.0 * ppp, 16.0 * ppp],
            lang.pick(
                "drag: orbit · scroll: zoom · click: trace",
                "ziehen: drehen · scrollen: zoomen · klicken: verfolgen",
            ),
            Tag::new(11.0, pal.muted, muted_bg),
            Align::Right,
        );
        let image = p.to_color_image();
        crate::canvas::upload(ui.ctx(), &mut self.texture, "pipeline-image", image);
        self.image = Some(p.pixmap);
        self.png = std::cell::OnceCell::new();
        self.image_key = Some(key);
        true
    }
}

/// The depth buffer as grey, stretched from the nearest to the farthest covered depth; the
/// background (depth 1.0) is white. Returns the stretched range.
pub(super) fn draw_depth(p: &mut Painter, fb: &Framebuffer) -> Option<(f32, f32)> {
    let mut lo = f32::INFINITY;
    let mut hi = f32::NEG_INFINITY;
    for (&d, &f) in fb.depth.iter().zip(&fb.face) {
        if f != NO_FACE {
            lo = lo.min(d);
            hi = hi.max(d);
        }
    }
    let covered = lo <= hi;
    let span = if covered && hi > lo { hi - lo } else { 1.0 };
    let data = p.pixmap.data_mut();
    for (i, (&d, &f)) in fb.depth.iter().zip(&fb.face).enumerate() {
        let g = if f == NO_FACE {
            255
        } else {
            (((d - lo) / span).clamp(0.0, 1.0) * 235.0).round() as u8
        };
        data[4 * i..4 * i + 4].copy_from_slice(&[g, g, g, 255]);
    }
    covered.then_some((lo, hi))
}

/// Many one-pixel lines at once (tiny-skia's hairline path, fast for large meshes).
pub(super) fn hairlines(p: &mut Painter, edges: &[[[f32; 2]; 2]], color: tiny_skia::Color) {
    let mut pb = tiny_skia::PathBuilder::new();
    for [a, b] in edges {
        pb.move_to(a[0], a[1]);
        pb.line_to(b[0], b[1]);
    }
    let Some(path) = pb.finish() else {
        return;
    };
    let mut paint = tiny_skia::Paint::default();
    paint.set_color(color);
    paint.anti_alias = true;
    let stroke = tiny_skia::Stroke {
        width: 0.0,
        ..tiny_skia::Stroke::default()
    };
    p.pixmap.stroke_path(
        &path,
        &paint,
        &stroke,
        tiny_skia::Transform::identity(),
        None,
    );
}

/// Single-pixel dots blended straight into the pixmap (many of them, and tiny-skia's
/// anti-aliased rectangles misbehave below two pixels).
pub(super) fn dots_px(p: &mut Painter, pts: &[[f32; 2]], color: tiny_skia::Color) {
    let c = color.premultiply().to_color_u8();
    let keep = 255 - u32::from(c.alpha());
    let (w, h) = (p.pixmap.width() as i64, p.pixmap.height() as i64);
    let data = p.pixmap.pixels_mut();
    let over = |s: u8, d: u8| (u32::from(s) + u32::from(d) * keep / 255).min(255) as u8;
    for q in pts {
        let (x, y) = (q[0].floor() as i64, q[1].floor() as i64);
        if x < 0 || y < 0 || x >= w || y >= h {
            continue;
        }
        let i = (y * w + x) as usize;
        let d = data[i];
        if let Some(px) = tiny_skia::PremultipliedColorU8::from_rgba(
            over(c.red(), d.red()),
            over(c.green(), d.green()),
            over(c.blue(), d.blue()),
            over(c.alpha(), d.alpha()),
        ) {
            data[i] = px;
        }
    }
}

pub(super) fn draw_near_cuts(p: &mut Painter, cuts: &[NearCut], pal: &Palette, lang: Lang) {
    if cuts.is_empty() {
        return;
    }
    let fill = with_alpha(pal.warn, 0.35);
    for c in cuts {
        let pts: Vec<[f32; 2]> = c.polygon.iter().map(|v| [v.x as f32, v.y as f32]).collect();
        p.fill_polygon(&pts, fill);
        p.polyline(&pts, true, pal.warn, 1.2, None);
    }
    // The new vertices on top.
    for c in cuts {
        for (v, new) in c.polygon.iter().zip(&c.new_vertex) {
            if *new {
                p.disc([v.x as f32, v.y as f32], 2.5, pal.ideal);
            }
        }
    }
    let new: usize = cuts
        .iter()
        .map(|c| c.new_vertex.iter().filter(|n| **n).count())
        .sum();
    p.label(
        [8.0 * p.ppp, 38.0 * p.ppp],
        &format!(
            "{} {} · {} {}",
            count(cuts.len() as u64),
            lang.pick(
                "triangles cut by the near plane",
                "Dreiecke an der Near-Ebene geschnitten"
            ),
            count(new as u64),
            lang.pick("new vertices (red)", "neue Eckpunkte (rot)"),
        ),
        pal.tag(12.0, 0.85),
        Align::Left,
    );
}

/// The world seen from above (x right, z down) or from the side (z right, y up): the scene
/// as a cloud of vertices, the eye, its viewing direction and the view volume.
pub(super) fn draw_second_view(
    p: &mut Painter,
    scene: Option<&Scene>,
    cam: &Camera,
    aspect: f64,
    view: SideView,
    dark: bool,
    lang: Lang,
) {
    let pal = Palette::new(dark);
    let to2 = |v: DVec3| match view {
        SideView::Top => [v.x, v.z],
        SideView::Side => [v.z, v.y],
    };
    let y_down = view == SideView::Top;
    // Points of the scene (at most about 6000).
    let mut pts: Vec<[f64; 2]> = Vec::new();
    if let Some(s) = scene {
        let total: usize = s
            .items
            .iter()
            .filter_map(|it| s.meshes.get(it.mesh))
            .map(|m| m.positions.len())
            .sum();
        let stride = (total / 6000).max(1);
        for it in &s.items {
            if let Some(m) = s.meshes.get(it.mesh) {
                for q in m.positions.iter().step_by(stride) {
                    pts.push(to2(it.world_from_model.transform_point3(q.as_dvec3())));
                }
            }
        }
    }
    // Lights with a place (point and spot lights).
    let lights: Vec<[f64; 2]> = scene
        .map(|s| {
            s.lights
                .iter()
                .filter_map(|l| match l.kind {
                    LightKind::Point { position } | LightKind::Spot { position, .. } => {
                        Some(to2(position.as_dvec3()))
                    }
                    LightKind::Directional { .. } => None,
                })
                .collect()
        })
        .unwrap_or_default();
    let corners = overlay::frustum_corners(cam, aspect).ok();
    let eye = to2(cam.eye);
    let mut lo = [eye[0], eye[1]];
    let mut hi = lo;
    let mut grow = |q: [f64; 2]| {
        lo = [lo[0].min(q[0]), lo[1].min(q[1])];
        hi = [hi[0].max(q[0]), hi[1].max(q[1])];
    };
    for q in pts.iter().chain(&lights) {
        grow(*q);
    }
    if let Some(c) = &corners {
        for q in &c[..4] {
            grow(to2(*q));
        }
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-3);
    let pad = span * 0.12;
    let v = View::fit(
        [lo[0] - pad, lo[1] - pad],
        [hi[0] + pad, hi[1] + pad],
        [p.width(), p.height()],
        12.0 * p.ppp,
        y_down,
    );
    // Axes through the origin.
    let far = span * 10.0;
    p.line(
        v.to_px([-far, 0.0]),
        v.to_px([far, 0.0]),
        pal.grid,
        1.0,
        None,
    );
    p.line(
        v.to_px([0.0, -far]),
        v.to_px([0.0, far]),
        pal.grid,
        1.0,
        None,
    );
    let (ha, va) = match view {
        SideView::Top => ("x", "z"),
        SideView::Side => ("z", "y"),
    };
    let right = v.from_px([p.width() - 14.0 * p.ppp, 0.0])[0];
    p.text(
        [
            v.to_px([right, 0.0])[0],
            v.to_px([0.0, 0.0])[1] - 9.0 * p.ppp,
        ],
        ha,
        11.0,
        pal.muted,
        Align::Center,
    );
    let edge_y = if y_down {
        v.from_px([0.0, p.height() - 10.0 * p.ppp])[1]
    } else {
        v.from_px([0.0, 10.0 * p.ppp])[1]
    };
    p.text(
        [
            v.to_px([0.0, 0.0])[0] + 9.0 * p.ppp,
            v.to_px([0.0, edge_y])[1],
        ],
        va,
        11.0,
        pal.muted,
        Align::Center,
    );
    // The view volume.
    if let Some(c) = corners {
        let q: Vec<[f32; 2]> = c.iter().map(|x| v.to_px(to2(*x))).collect();
        for (a, b, cc, d) in [
            (0, 1, 5, 4),
            (1, 2, 6, 5),
            (2, 3, 7, 6),
            (3, 0, 4, 7),
            (4, 5, 6, 7),
            (0, 1, 2, 3),
        ] {
            p.fill_polygon(&[q[a], q[b], q[cc], q[d]], with_alpha(pal.accent, 0.05));
        }
        for k in 0..4 {
            p.line(q[k], q[k + 4], with_alpha(pal.accent, 0.8), 1.2, None);
            p.line(
                q[k + 4],
                q[4 + (k + 1) % 4],
                with_alpha(pal.accent, 0.8),
                1.2,
                None,
            );
        }
        for k in 0..4 {
            p.line(q[k], q[(k + 1) % 4], pal.warn, 2.0, None);
            if matches!(cam.projection, Projection::Perspective { .. }) {
                p.line(
                    v.to_px(eye),
                    q[k],
                    with_alpha(pal.muted, 0.7),
                    1.0,
                    Some(3.0),
                );
            }
        }
        let near_mid = v.to_px(to2((c[0] + c[1] + c[2] + c[3]) / 4.0));
        p.label(
            [near_mid[0] + 8.0 * p.ppp, near_mid[1] - 10.0 * p.ppp],
            lang.pick("near plane", "Near-Ebene"),
            pal.tag_in(pal.warn, 10.0, 0.8),
            Align::Left,
        );
    }
    // The scene.
    let dots: Vec<[f32; 2]> = pts.iter().map(|q| v.to_px(*q)).collect();
    dots_px(p, &dots, with_alpha(pal.text, 0.6));
    // The eye and −v_z.
    if let Ok(f) = cam.frame() {
        let dir = -f.z;
        let len = span * 0.25;
        let tip = to2(cam.eye + dir * len);
        p.arrow(v.to_px(eye), v.to_px(tip), pal.current, 2.0);
    }
    // The lights as small suns.
    let sun = tiny_skia::Color::from_rgba8(236, 178, 20, 255);
    for q in &lights {
        let at = v.to_px(*q);
        for k in 0..8 {
            let a = k as f32 * std::f32::consts::FRAC_PI_4;
            let (sa, ca) = a.sin_cos();
            let r = |d: f32| [at[0] + ca * d * p.ppp, at[1] + sa * d * p.ppp];
            p.line(r(7.0), r(11.0), sun, 1.5, None);
        }
        p.disc(at, 5.0, sun);
        p.label(
            [at[0] + 13.0 * p.ppp, at[1] - 9.0 * p.ppp],
            lang.pick("light", "Licht"),
            pal.tag(11.0, 0.8),
            Align::Left,
        );
    }
    p.disc(v.to_px(eye), 5.0, pal.ideal);
    p.label(
        {
            let e = v.to_px(eye);
            [e[0] + 9.0 * p.ppp, e[1] + 10.0 * p.ppp]
        },
        lang.pick("eye V", "Beobachterpunkt V"),
        pal.tag(11.0, 0.8),
        Align::Left,
    );
    p.text(
        [8.0 * p.ppp, 10.0 * p.ppp],
        match view {
            SideView::Top => lang.pick("world from above (y up)", "Welt von oben (y nach oben)"),
            SideView::Side => lang.pick("world from the side (+x)", "Welt von der Seite (+x)"),
        },
        11.0,
        pal.muted,
        Align::Left,
    );
}
