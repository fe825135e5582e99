//! The 3D views: the RGB cube with a corner cut out at the colour, and the HLS double cone or
//! the HSV cone with a wedge cut out at the colour's hue, rendered by the core's renderer with
//! vertex colours. Over the picture: the edges (hidden parts dashed, found with the z-buffer),
//! the corners and hues, and the colour as a point. Dragging orbits both views.

use super::{Cone, show_value};
use crate::canvas::Tag;
use crate::canvas::motion::{Motion, resolution_text};
use crate::canvas::{Align, CanvasTexture, Painter, Palette, hash_of, with_alpha};
use cg_core::Lang;
use cg_core::colour::{AllModels, Model};
use cg_core::render::mesh::face_normal;
use cg_core::render::solids::{hls_position, hsv_position, hue_point};
use cg_core::render::transform;
use cg_core::render::{
    Camera, Framebuffer, Light, Mesh, Projection, RenderSettings, Renderer, Scene, Shading,
};
use glam::{DMat3, DMat4, DVec3, Vec3};
use serde::Serialize;
use std::collections::HashMap;
use tiny_skia::Color;

/// What the 3D views show.
#[derive(Debug, Clone, Serialize)]
pub struct SolidData {
    /// The colour in every model.
    pub all: AllModels,
    /// Its screen colour.
    pub colour: Option<[u8; 3]>,
    /// The cone beside the cube.
    pub cone: Cone,
    /// Dark theme.
    pub dark: bool,
    /// Language of the labels.
    pub lang: Lang,
    /// Decimal places of the numbers.
    pub decimals: usize,
}

/// The two views' textures, the renderer and where the views were shown.
pub struct SolidViews {
    textures: [CanvasTexture; 2],
    renderer: Renderer,
    /// The resolution of each view while it is orbited (the two share one frame's budget).
    motion: [Motion; 2],
    /// The views' widget ids: dragging either orbits both.
    ids: [Option<egui::Id>; 2],
    /// The screen rectangles of the cube and the cone in the last frame.
    pub rects: [Option<egui::Rect>; 2],
}

impl Default for SolidViews {
    fn default() -> Self {
        Self {
            textures: Default::default(),
            renderer: Renderer::default(),
            motion: [Motion::new(Motion::BUDGET / 2.0); 2],
            ids: [None; 2],
            rects: [None; 2],
        }
    }
}

/// One view: the mesh, where it stands, the camera and the marks drawn over it.
struct Solid {
    mesh: Mesh,
    world_from_model: DMat4,
    camera: Camera,
    /// The colour's point (world) and its label.
    marker: Option<(Vec3, String)>,
    /// The foot of the colour's chroma on the axis (cones).
    foot: Option<Vec3>,
    /// Labels at world points.
    labels: Vec<(Vec3, String)>,
    /// A note when the colour has no place in this solid.
    note: Option<String>,
}

/// The cube stood on its black corner: the grey diagonal becomes the y axis and red points to
/// the hue 0° (+x), so the cube shares the cones' orientation (green at 120°, blue at 240°).
fn cube_world_from_model() -> DMat4 {
    let e1 = DVec3::new(2.0, -1.0, -1.0) / 6f64.sqrt();
    let e2 = DVec3::ONE / 3f64.sqrt();
    let e3 = e1.cross(e2);
    DMat4::from_mat3(DMat3::from_cols(e1, e2, e3).transpose())
}

/// A camera on a sphere around the origin: `yaw` is the hue angle it looks from, `pitch` its
/// height in degrees; `radius` of the scene's bounding sphere.
fn orbit_camera(yaw: f32, pitch: f32, radius: f64) -> Camera {
    let fovy = 0.62_f64;
    let dist = radius / (fovy / 2.0).sin() * 1.08;
    let pitch = pitch.clamp(-80.0, 85.0).to_radians();
    let eye = hue_point(
        yaw,
        (dist as f32) * pitch.cos(),
        (dist as f32) * pitch.sin(),
    );
    Camera {
        eye: eye.as_dvec3(),
        target: DVec3::ZERO,
        up: DVec3::Y,
        projection: Projection::Perspective { fovy },
        near: (dist - radius * 1.2).max(0.1),
        far: dist + radius * 1.2,
    }
}

fn world(m: &DMat4, p: Vec3) -> Vec3 {
    m.transform_point3(p.as_dvec3()).as_vec3()
}

fn cube(d: &SolidData, orbit: [f32; 2]) -> Solid {
    let lang = d.lang;
    let wfm = cube_world_from_model();
    let rgb = d.all.rgb;
    let inside = rgb.is_some_and(|c| c.iter().all(|x| (0.0..=1.0).contains(x)));
    let corner = match rgb {
        Some(c) if inside => Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32),
        _ => Vec3::ONE,
    };
    let mesh = Mesh::rgb_cube_cut(corner).unwrap_or_else(|_| Mesh::rgb_cube());
    let corners = [
        ([-1.0, -1.0, -1.0], lang.pick("black", "Schwarz")),
        ([1.0, -1.0, -1.0], "R"),
        ([-1.0, 1.0, -1.0], "G"),
        ([-1.0, -1.0, 1.0], "B"),
        ([-1.0, 1.0, 1.0], "C"),
        ([1.0, -1.0, 1.0], "M"),
        ([1.0, 1.0, -1.0], "Y"),
        ([1.0, 1.0, 1.0], lang.pick("white", "Weiß")),
    ];
    let labels = corners
        .iter()
        .map(|(p, s)| (world(&wfm, Vec3::from_array(*p)), (*s).to_string()))
        .collect();
    let marker = rgb.map(|c| {
        let p = Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32) * 2.0 - Vec3::ONE;
        (
            world(&wfm, p),
            format!("RGB {}", show_value(Model::Rgb, &c, d.decimals)),
        )
    });
    Solid {
        mesh,
        world_from_model: wfm,
        camera: orbit_camera(20.0 + orbit[0], 68.0 + orbit[1], 3f64.sqrt()),
        marker,
        foot: None,
        labels,
        note: (rgb.is_some() && !inside).then(|| {
            lang.pick(
                "RGB outside [0, 1]: the colour lies outside the cube",
                "RGB außerhalb [0, 1]: die Farbe liegt außerhalb des Würfels",
            )
            .to_string()
        }),
    }
}

fn cone(d: &SolidData, orbit: [f32; 2]) -> Solid {
    let lang = d.lang;
    let (model, value) = match d.cone {
        Cone::Hls => (Model::Hls, d.all.hls),
        Cone::Hsv => (Model::Hsv, d.all.hsv),
    };
    let hue = value.map(|v| v[0] as f32);
    let mesh = match d.cone {
        Cone::Hls => Mesh::hls_double_cone(72, hue),
        Cone::Hsv => Mesh::hsv_cone(72, hue),
    }
    .unwrap_or_else(|_| Mesh::rgb_cube());
    let (axis_name, rim_y) = match d.cone {
        Cone::Hls => ("L", 0.0),
        Cone::Hsv => ("V", 1.0),
    };
    let mut labels = vec![
        (
            Vec3::new(0.0, -1.0, 0.0),
            format!("{axis_name} = 0 ({})", lang.pick("black", "Schwarz")),
        ),
        (
            Vec3::new(0.0, 1.0, 0.0),
            format!("{axis_name} = 1 ({})", lang.pick("white", "Weiß")),
        ),
    ];
    for (k, name) in ["R", "Y", "G", "C", "B", "M"].iter().enumerate() {
        let h = 60.0 * k as f32;
        labels.push((hue_point(h, 1.2, rim_y), format!("{h}° {name}")));
    }
    let marker = value.map(|v| {
        let (h, a, b) = (v[0] as f32, v[1] as f32, v[2] as f32);
        let p = match d.cone {
            Cone::Hls => hls_position(h, a, b),
            Cone::Hsv => hsv_position(h, a, b),
        };
        (
            p,
            format!("{} {}", model.label(), show_value(model, &v, d.decimals)),
        )
    });
    let foot = marker.as_ref().map(|(p, _)| Vec3::new(0.0, p.y, 0.0));
    Solid {
        mesh,
        world_from_model: DMat4::IDENTITY,
        camera: orbit_camera(
            hue.unwrap_or(0.0) + 45.0 + orbit[0],
            // HSV: higher, so the top disc (V = 1) shows.
            if d.cone == Cone::Hsv { 32.0 } else { 22.0 } + orbit[1],
            2f64.sqrt(),
        ),
        marker,
        foot,
        labels,
        note: value.is_none().then(|| {
            lang.pick(
                "no value in this model (RGB outside [0, 1])",
                "kein Wert in diesem Modell (RGB außerhalb [0, 1])",
            )
            .to_string()
        }),
    }
}

/// Edges where the surface bends by more than 25° (or ends): the cube's and the cut's edges,
/// the cones' rims, not the facets of a round side.
fn feature_edges(mesh: &Mesh) -> Vec<(Vec3, Vec3)> {
    let mut normals: HashMap<(u32, u32), Vec<Vec3>> = HashMap::new();
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
        let Some(n) = face_normal(a, b, c) else {
            continue;
        };
        for k in 0..3 {
            let (i, j) = (t[k], t[(k + 1) % 3]);
            normals.entry((i.min(j), i.max(j))).or_default().push(n);
        }
    }
    let cos_limit = 25f32.to_radians().cos();
    let mut out: Vec<(Vec3, Vec3)> = normals
        .into_iter()
        .filter(|(_, ns)| ns.len() != 2 || ns[0].dot(ns[1]) < cos_limit)
        .map(|((i, j), _)| (mesh.positions[i as usize], mesh.positions[j as usize]))
        .collect();
    // A stable order, so the drawing does not flicker between frames.
    out.sort_by(|a, b| {
        a.0.to_array()
            .partial_cmp(&b.0.to_array())
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(
                a.1.to_array()
                    .partial_cmp(&b.1.to_array())
                    .unwrap_or(std::cmp::Ordering::Equal),
            )
    });
    out
}

/// World → raster pixels and depth, as the renderer maps them.
struct Projector {
    raster_from_world: DMat4,
    clip_from_world: DMat4,
}

impl Projector {
    fn new(camera: &Camera, w: u32, h: u32) -> Option<Self> {
        let view_from_world = camera.view_from_world().ok()?;
        let clip_from_view = camera.clip_from_view(f64::from(w) / f64::from(h)).ok()?;
        Some(Self {
            raster_from_world: transform::raster_from_ndc(w, h),
            clip_from_world: clip_from_view * view_from_world,
        })
    }

    /// `[x, y, depth]` in raster coordinates, `None` behind the eye.
    fn at(&self, p: Vec3) -> Option<[f32; 3]> {
        let c = transform::apply(&self.clip_from_world, p.as_dvec3());
        if c.w <= 1e-9 {
            return None;
        }
        let ndc = c.truncate() / c.w;
        let r = self.raster_from_world.transform_point3(ndc);
        Some([r.x as f32, r.y as f32, r.z as f32])
    }
}

/// True when the point is not hidden by the rendered surface: its depth is at most the largest
/// depth around its pixel, plus a tolerance for points on the surface (the colour sits in the
/// notch's inner corner, the deepest point around it; hidden edges lie 0.3 units and more
/// behind, about 0.07 in depth).
fn seen(fb: &Framebuffer, q: [f32; 3]) -> bool {
    let (w, h) = (fb.width() as i64, fb.height() as i64);
    let (x, y) = (q[0].floor() as i64, q[1].floor() as i64);
    let mut deepest = 0.0_f32;
    for dy in -1..=1 {
        for dx in -1..=1 {
            let (xx, yy) = (x + dx, y + dy);
            if xx < 0 || yy < 0 || xx >= w || yy >= h {
                return true;
            }
            deepest = deepest.max(fb.depth[(yy * w + xx) as usize]);
        }
    }
    q[2] <= deepest + 0.02
}

/// A copy of `mesh` with one vertex per corner of each triangle and the vertex colours dimmed
/// by a light from the viewer's upper left (by at most 28 %), so the flat faces of the unlit
/// solids tell apart. The renderer draws vertex colours without lighting; the colour's own
/// point keeps its exact colour.
fn shaded(mesh: &Mesh, world_from_model: &DMat4, camera: &Camera) -> Mesh {
    let eye = camera.eye.as_vec3().normalize_or_zero();
    let right = Vec3::Y.cross(eye).normalize_or_zero();
    let up = eye.cross(right).normalize_or_zero();
    let light_world = (eye * 0.7 + up * 0.6 - right * 0.35).normalize_or_zero();
    let light = world_from_model
        .inverse()
        .transform_vector3(light_world.as_dvec3())
        .as_vec3()
        .normalize_or_zero();
    let mut positions = Vec::with_capacity(mesh.triangles.len() * 3);
    let mut colours = Vec::with_capacity(mesh.triangles.len() * 3);
    let mut triangles = Vec::with_capacity(mesh.triangles.len());
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
        let k = face_normal(a, b, c).map_or(1.0, |n| 0.72 + 0.28 * n.dot(light).max(0.0));
        let base = positions.len() as u32;
        for &i in t {
            positions.push(mesh.positions[i as usize]);
            colours.push(mesh.colours.get(i as usize).copied().unwrap_or(Vec3::ONE) * k);
        }
        triangles.push([base, base + 1, base + 2]);
    }
    match Mesh::from_parts(positions, triangles, None, None, Vec::new()) {
        Ok(mut m) => {
            m.colours = colours;
            m
        }
        Err(_) => mesh.clone(),
    }
}

fn colour_of(c: Color) -> Vec3 {
    Vec3::new(c.red(), c.green(), c.blue())
}
fn draw(p: &mut Painter, s: &Solid, renderer: &mut Renderer, d: &SolidData) {
    let pal = Palette::new(d.dark);
    let (w, h) = (p.pixmap.width(), p.pixmap.height());
    let Ok(mut fb) = Framebuffer::new(w, h) else {
        return;
    };
    let scene = Scene::single(
        shaded(&s.mesh, &s.world_from_model, &s.camera),
        s.world_from_model,
        Light::white_point(Vec3::new(4.0, 6.0, 5.0)),
    );
    let settings = RenderSettings {
        shading: Shading::VertexColour,
        background: colour_of(pal.bg),
        ..RenderSettings::default()
    };
    if renderer
        .render(&scene, &s.camera, &settings, &mut fb)
        .is_err()
    {
        return;
    }
    for (dst, src) in p
        .pixmap
        .pixels_mut()
        .iter_mut()
        .zip(fb.colour.chunks_exact(4))
    {
        if let Some(c) = tiny_skia::PremultipliedColorU8::from_rgba(src[0], src[1], src[2], 255) {
            *dst = c;
        }
    }
    let Some(proj) = Projector::new(&s.camera, w, h) else {
        return;
    };
    let ink = if d.dark {
        Color::from_rgba8(235, 235, 240, 150)
    } else {
        Color::from_rgba8(20, 20, 26, 140)
    };

    // Edges: visible parts solid, hidden parts faint and dashed.
    for (a, b) in feature_edges(&s.mesh) {
        let (a, b) = (world(&s.world_from_model, a), world(&s.world_from_model, b));
        let (Some(pa), Some(pb)) = (proj.at(a), proj.at(b)) else {
            continue;
        };
        let len = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
        let n = ((len / (4.0 * p.ppp)).ceil() as usize).clamp(1, 200);
        let pts: Vec<[f32; 3]> = (0..=n)
            .filter_map(|i| proj.at(a.lerp(b, i as f32 / n as f32)))
            .collect();
        let mut i = 0;
        while i + 1 < pts.len() {
            let mid = |k: usize| {
                let (u, v) = (pts[k], pts[k + 1]);
                [
                    f32::midpoint(u[0], v[0]),
                    f32::midpoint(u[1], v[1]),
                    f32::midpoint(u[2], v[2]),
                ]
            };
            let vis = seen(&fb, mid(i));
            let mut j = i + 1;
            while j + 1 < pts.len() && seen(&fb, mid(j)) == vis {
                j += 1;
            }
            let run: Vec<[f32; 2]> = pts[i..=j].iter().map(|q| [q[0], q[1]]).collect();
            if vis {
                p.polyline(&run, false, ink, 1.2, None);
            } else {
                p.polyline(&run, false, with_alpha(ink, 0.35), 1.0, Some(3.0));
            }
            i = j;
        }
    }

    // Corner and hue labels, pushed away from the picture's centre.
    let centre = proj
        .at(Vec3::ZERO)
        .map_or([p.width() / 2.0, p.height() / 2.0], |c| [c[0], c[1]]);
    let marker_px = s
        .marker
        .as_ref()
        .and_then(|(m, _)| proj.at(*m))
        .map(|q| [q[0], q[1]]);
    for (at, text) in &s.labels {
        let Some(q) = proj.at(*at) else {
            continue;
        };
        let vis = seen(&fb, q);
        // A hidden corner right behind the colour's point would only clutter its label.
        if !vis && marker_px.is_some_and(|m| (m[0] - q[0]).hypot(m[1] - q[1]) < 40.0 * p.ppp) {
            continue;
        }
        let (dx, dy) = (q[0] - centre[0], q[1] - centre[1]);
        let l = dx.hypot(dy).max(1.0);
        let off = 10.0 * p.ppp;
        let pos = [q[0] + dx / l * off, q[1] + dy / l * off];
        let wdt = p.text_width(text, 10.5);
        let x = crate::canvas::fit_within(pos[0], wdt / 2.0 + 3.0, p.width() - wdt / 2.0 - 3.0);
        let y = crate::canvas::fit_within(pos[1], 8.0 * p.ppp, p.height() - 8.0 * p.ppp);
        p.label(
            [x, y],
            text,
            Tag::new(
                10.5,
                if vis { pal.text } else { pal.muted },
                with_alpha(pal.bg, if vis { 0.85 } else { 0.6 }),
            ),
            Align::Center,
        );
    }
    // The colour: its chroma as a line to the axis, the point, its values.
    if let Some((m, label)) = &s.marker
        && let Some(q) = proj.at(*m)
    {
        let vis = seen(&fb, q);
        if let Some(foot) = s.foot
            && let Some(f) = proj.at(foot)
        {
            p.line([f[0], f[1]], [q[0], q[1]], pal.bg, 3.0, None);
            p.line([f[0], f[1]], [q[0], q[1]], pal.text, 1.4, Some(3.0));
            p.disc([f[0], f[1]], 2.5, pal.text);
        }
        let at = [q[0], q[1]];
        let fillc = d
            .colour
            .map_or(pal.muted, |c| Color::from_rgba8(c[0], c[1], c[2], 255));
        if vis {
            p.disc(at, 8.0, pal.bg);
            p.disc(at, 6.5, pal.text);
            p.disc(at, 5.0, fillc);
        } else {
            p.circle(at, 7.0, pal.bg, 3.0);
            p.circle(at, 7.0, pal.text, 1.5);
        }
        let s = if vis {
            label.clone()
        } else {
            format!("{label} ({})", d.lang.pick("hidden", "verdeckt"))
        };
        let wdt = p.text_width(&s, 11.0);
        let right = at[0] + 12.0 * p.ppp + wdt < p.width() - 4.0 * p.ppp;
        // Right of the point where it fits, else left of it, but never past the left edge (a
        // small view at a laptop's size cut "(hidden)" labels off there).
        let (x, align) = if right {
            (at[0] + 12.0 * p.ppp, Align::Left)
        } else {
            ((at[0] - 12.0 * p.ppp).max(wdt + 4.0 * p.ppp), Align::Right)
        };
        p.label([x, at[1] - 12.0 * p.ppp], &s, pal.tag(11.0, 0.9), align);
    }

    if let Some(n) = &s.note {
        p.label(
            [6.0 * p.ppp, p.height() - 12.0 * p.ppp],
            n,
            pal.tag_in(pal.warn, 11.0, 0.9),
            Align::Left,
        );
    }
}

impl SolidViews {
    /// The cube and the cone side by side.
    pub fn ui(&mut self, ui: &mut egui::Ui, d: &SolidData, orbit: &mut [f32; 2]) {
        let lang = d.lang;
        let avail = ui.available_size();
        let side = ((avail.x - 16.0) / 2.0)
            .min(avail.y - 92.0)
            .clamp(140.0, 400.0)
            .floor();
        let cone_text = match d.cone {
            Cone::Hls => (
                lang.pick(
                    "HLS double cone, cut at the hue H",
                    "HLS-Doppelkegel, aufgeschnitten beim Farbton H",
                ),
                lang.pick(
                    "The wedge from H to H + 90° is cut away: the cut face holds every colour of the hue H, L up the axis, S outward (S = 1 on the surface, a pure hue only at L = 0.5).",
                    "Der Keil von H bis H + 90° ist herausgeschnitten: die Schnittfläche enthält alle Farben des Farbtons H, L entlang der Achse, S nach außen (S = 1 auf der Oberfläche, ein reiner Farbton nur bei L = 0,5).",
                ),
            ),
            Cone::Hsv => (
                lang.pick(
                    "HSV cone, cut at the hue H",
                    "HSV-Kegel, aufgeschnitten beim Farbton H",
                ),
                lang.pick(
                    "The wedge from H to H + 90° is cut away: the cut face holds every colour of the hue H, V up the axis, S outward; the top disc is V = 1.",
                    "Der Keil von H bis H + 90° ist herausgeschnitten: die Schnittfläche enthält alle Farben des Farbtons H, V entlang der Achse, S nach außen; die Deckfläche ist V = 1.",
                ),
            ),
        };
        let captions = [
            (
                lang.pick(
                    "RGB cube, a corner cut out at the colour",
                    "RGB-Würfel, an der Farbe eine Ecke herausgeschnitten",
                ),
                lang.pick(
                    "Stood on its black corner (the grey axis vertical, as in the cones). The inner corner of the notch is the colour: R, G, B are its distances from the black faces.",
                    "Auf die schwarze Ecke gestellt (die Grauachse senkrecht, wie bei den Kegeln). Die innere Ecke der Kerbe ist die Farbe: R, G, B sind ihre Abstände von den schwarzen Flächen.",
                ),
            ),
            cone_text,
        ];
        let dragged = ui.ctx().dragged_id();
        let moving = dragged.is_some() && self.ids.contains(&dragged);
        ui.horizontal_top(|ui| {
            for (k, (title, note)) in captions.iter().enumerate() {
                ui.vertical(|ui| {
                    ui.set_width(side);
                    ui.label(egui::RichText::new(*title).strong());
                    let (rect, resp) =
                        ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::drag());
                    if resp.dragged() {
                        let delta = resp.drag_delta();
                        orbit[0] -= delta.x * 0.5;
                        orbit[1] = (orbit[1] + delta.y * 0.4).clamp(-60.0, 40.0);
                    }
                    if resp.double_clicked() {
                        *orbit = [0.0, 0.0];
                    }
                    if resp.hovered() {
                        ui.ctx().set_cursor_icon(if resp.dragged() {
                            egui::CursorIcon::Grabbing
                        } else {
                            egui::CursorIcon::Grab
                        });
                    }
                    self.rects[k] = Some(rect);
                    self.ids[k] = Some(resp.id);
                    let solid = if k == 0 {
                        cube(d, *orbit)
                    } else {
                        cone(d, *orbit)
                    };
                    let key = hash_of(&(k, d, *orbit), 0x50_11D5);
                    let renderer = &mut self.renderer;
                    // Orbiting draws both views at a reduced resolution, the full one after.
                    let reduced = self.textures[k].show_moving(
                        ui,
                        rect,
                        key,
                        &mut self.motion[k],
                        moving || resp.dragged(),
                        |p| draw(p, &solid, renderer, d),
                    );
                    resp.on_hover_text(resolution_text(reduced, lang));
                    ui.label(egui::RichText::new(*note).small());
                    ui.label(
                        egui::RichText::new(lang.pick(
                            "Drag to orbit, double-click to reset.",
                            "Ziehen zum Drehen, Doppelklick stellt zurück.",
                        ))
                        .small()
                        .weak(),
                    );
                });
                if k == 0 {
                    ui.add_space(8.0);
                }
            }
        });
    }

    /// The cube as last drawn, PNG-encoded.
    pub fn png(&self) -> Option<&[u8]> {
        self.textures[0].last_png()
    }
}
