//! Traces of the pipeline: one vertex through every space, one pixel through every test.
//!
//! The vertex trace works in `f64` with the course's matrices: `p_world = M·p_model`,
//! `p_view = T_V·p_world`, `p_clip = T_P·p_view` (or `T_O`), the six clip tests, the divide
//! `p_ndc = p_clip/w` and window-to-viewport `p_raster`.
//!
//! The pixel trace re-runs the renderer's own stages (same `f32` matrices, same clipping,
//! same integer edge functions, same depth steps, same shading) for one pixel, so its numbers
//! are the ones that produced the framebuffer: every triangle that covers the pixel centre,
//! its barycentrics and depth, each `GL_LESS` test and its outcome, and the lighting of the
//! front triangle.

use super::pipeline::{
    self, Camera, FrameCtx, LightTerms, NO_FACE, RenderError, RenderSettings, Scene, Shading,
    Varying,
};
use super::setup::{self, ChunkOut, SetupFate};
use super::texturing::TexelTrace;
use super::transform::{self, rows};
use super::vertex::{self, Projected};
use super::{Projection, light, raster, shade};
use crate::i18n::Message;
use crate::trace::{Step, Table, Trace, Value};
use glam::{DMat4, DVec3, DVec4, Vec3};
use serde::{Deserialize, Serialize};

/// The input of a vertex trace.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VertexInput {
    /// The point in model coordinates.
    pub point: DVec3,
    /// `world_from_model` (identity: the point is given in world coordinates).
    pub world_from_model: DMat4,
    /// The camera.
    pub camera: Camera,
    /// The viewport size in pixels.
    pub viewport: [u32; 2],
}

impl Default for VertexInput {
    fn default() -> Self {
        Self {
            point: DVec3::new(1.0, 1.0, 1.0),
            world_from_model: DMat4::IDENTITY,
            camera: Camera::default(),
            viewport: [1024, 768],
        }
    }
}

/// A vertex followed through every space.
#[derive(Debug, Clone, PartialEq)]
pub struct VertexTrace {
    /// The trace.
    pub trace: Trace,
    /// `p_world`.
    pub world: DVec3,
    /// `p_view`.
    pub view: DVec3,
    /// `p_clip`.
    pub clip: DVec4,
    /// The six clip values `w+x, w−x, w+y, w−y, w+z, w−z`.
    pub clip_tests: [f64; 6],
    /// `p_ndc`, where `w ≠ 0`.
    pub ndc: Option<DVec3>,
    /// `p_raster` (x, y in pixels with y down, depth in [0, 1]), where `w ≠ 0`.
    pub raster: Option<DVec3>,
    /// `T_V`.
    pub view_from_world: DMat4,
    /// `T_P` or `T_O`.
    pub clip_from_view: DMat4,
    /// Window-to-viewport.
    pub raster_from_ndc: DMat4,
}

fn matrix_table(id: &str, title: &str, m: &DMat4) -> Table {
    let mut t = Table::new(
        id,
        title,
        &[("c0", "·"), ("c1", "·"), ("c2", "·"), ("c3", "·")],
    );
    for r in rows(m) {
        t.push(None, r.iter().map(|x| Value::from(*x)).collect());
    }
    t
}

fn v3(v: DVec3) -> Value {
    Value::tuple([v.x, v.y, v.z])
}

fn v4(v: DVec4) -> Value {
    Value::tuple([v.x, v.y, v.z, v.w])
}

fn rows_json(m: &DMat4) -> serde_json::Value {
    serde_json::json!(rows(m))
}

/// Follows one vertex from model to raster coordinates.
pub fn trace_vertex(input: &VertexInput) -> Result<VertexTrace, RenderError> {
    let [w, h] = input.viewport;
    if w == 0 || h == 0 {
        return Err(RenderError::EmptyViewport {
            width: w,
            height: h,
        });
    }
    if w > pipeline::MAX_SIZE || h > pipeline::MAX_SIZE {
        return Err(RenderError::ViewportTooLarge {
            width: w,
            height: h,
        });
    }
    if !input.point.is_finite() {
        return Err(RenderError::Camera(transform::TransformError::NotFinite(
            "the point",
        )));
    }
    if !input.world_from_model.is_finite() {
        return Err(RenderError::BadModelMatrix {
            item: 0,
            reason: "has a NaN or infinite entry",
        });
    }
    let cam = &input.camera;
    let frame = cam.frame()?;
    let view_from_world = frame.view_from_world();
    let clip_from_view = cam.clip_from_view(f64::from(w) / f64::from(h))?;
    let raster_from_ndc = transform::raster_from_ndc(w, h);
    let p_model = input.point;
    let world4 = input.world_from_model * p_model.extend(1.0);
    let world = world4.truncate() / world4.w;
    let view = view_from_world.transform_point3(world);
    let clip = clip_from_view * view.extend(1.0);
    let tests = [
        clip.w + clip.x,
        clip.w - clip.x,
        clip.w + clip.y,
        clip.w - clip.y,
        clip.w + clip.z,
        clip.w - clip.z,
    ];
    let inside = tests.iter().all(|t| *t >= 0.0);
    let ndc = (clip.w != 0.0).then(|| clip.truncate() / clip.w);
    let raster = ndc.map(|n| raster_from_ndc.transform_point3(n));

    let table = Table::new(
        "trace",
        "render.vertex.table",
        &[
            ("space", "render.vertex.col.space"),
            ("x", "x"),
            ("y", "y"),
            ("z", "z"),
            ("w", "w"),
        ],
    );
    let input_json = serde_json::json!({
        "point": p_model.to_array(),
        "world_from_model": rows_json(&input.world_from_model),
        "camera": cam,
        "viewport": input.viewport,
    });
    let mut trace = Trace::new("vertex", "render.vertex.title", input_json, table);
    trace.pseudocode = (0..6).map(|i| format!("render.vertex.code.{i}")).collect();
    let row = |trace: &mut Trace,
               line: usize,
               msg: Message,
               space: &str,
               p: DVec4,
               m: Option<(&str, &str, &DMat4)>| {
        let r = trace.table.rows.len();
        let mut step = Step::new(line, msg).row(r).var(space, v4(p));
        if let Some((id, title, m)) = m {
            step.tables.push(matrix_table(id, title, m));
        }
        let s = trace.push(step);
        trace.table.push(
            Some(s),
            vec![
                Value::from(space),
                Value::from(p.x),
                Value::from(p.y),
                Value::from(p.z),
                Value::from(p.w),
            ],
        );
    };
    row(
        &mut trace,
        0,
        Message::new("render.vertex.msg.model").arg("p", v3(p_model)),
        "MC",
        p_model.extend(1.0),
        None,
    );
    row(
        &mut trace,
        1,
        Message::new("render.vertex.msg.world").arg("p", v3(world)),
        "WC",
        world.extend(1.0),
        Some((
            "world_from_model",
            "render.vertex.m.world",
            &input.world_from_model,
        )),
    );
    row(
        &mut trace,
        2,
        Message::new("render.vertex.msg.view")
            .arg("eye", v3(frame.eye))
            .arg("vx", v3(frame.x))
            .arg("vy", v3(frame.y))
            .arg("vz", v3(frame.z))
            .arg("p", v3(view)),
        "VC",
        view.extend(1.0),
        Some(("view_from_world", "render.vertex.m.view", &view_from_world)),
    );
    let proj_key = match cam.projection {
        pipeline::Projection::Perspective { .. } => "render.vertex.msg.clip_persp",
        pipeline::Projection::Orthographic { .. } => "render.vertex.msg.clip_ortho",
    };
    row(
        &mut trace,
        3,
        Message::new(proj_key).arg("p", v4(clip)),
        "clip",
        clip,
        Some(("clip_from_view", "render.vertex.m.clip", &clip_from_view)),
    );
    let names = pipeline::PLANE_NAMES;
    let mut test_step = Step::new(
        4,
        Message::new(if inside {
            "render.vertex.msg.inside"
        } else {
            "render.vertex.msg.outside"
        })
        .arg(
            "planes",
            names
                .iter()
                .zip(&tests)
                .filter(|(_, t)| **t < 0.0)
                .map(|(n, _)| *n)
                .collect::<Vec<_>>()
                .join(", "),
        ),
    );
    for (n, t) in names.iter().zip(&tests) {
        test_step = test_step.var(n, *t);
    }
    trace.push(test_step);
    match (ndc, raster) {
        (Some(n), Some(r)) => {
            let key = if clip.w < 0.0 {
                "render.vertex.msg.ndc_behind"
            } else {
                "render.vertex.msg.ndc"
            };
            row(
                &mut trace,
                4,
                Message::new(key).arg("w", clip.w).arg("p", v3(n)),
                "NDC",
                n.extend(1.0),
                None,
            );
            row(
                &mut trace,
                5,
                Message::new("render.vertex.msg.raster")
                    .arg("w", i64::from(w))
                    .arg("h", i64::from(h))
                    .arg("p", v3(r)),
                "RC",
                r.extend(1.0),
                Some((
                    "raster_from_ndc",
                    "render.vertex.m.raster",
                    &raster_from_ndc,
                )),
            );
        }
        _ => {
            trace.push(Step::new(4, Message::new("render.vertex.msg.w_zero")));
        }
    }
    trace.result = serde_json::json!({
        "world": world.to_array(),
        "view": view.to_array(),
        "clip": clip.to_array(),
        "clip_tests": names.iter().zip(&tests).map(|(n, t)| (n.to_string(), serde_json::json!(t))).collect::<serde_json::Map<_, _>>(),
        "inside": inside,
        "ndc": ndc.map(|v| v.to_array()),
        "raster": raster.map(|v| v.to_array()),
        "view_from_world": rows_json(&view_from_world),
        "clip_from_view": rows_json(&clip_from_view),
        "raster_from_ndc": rows_json(&raster_from_ndc),
    });
    Ok(VertexTrace {
        trace,
        world,
        view,
        clip,
        clip_tests: tests,
        ndc,
        raster,
        view_from_world,
        clip_from_view,
        raster_from_ndc,
    })
}

/// One triangle that covers the traced pixel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PixelFragment {
    /// The scene face.
    pub face: u32,
    /// The draw item.
    pub item: usize,
    /// The triangle within the item's mesh.
    pub triangle: usize,
    /// Whether the triangle was clipped first (then this is a piece of it).
    pub clipped: bool,
    /// A back face (drawn because culling is off).
    pub back: bool,
    /// Screen barycentrics `λ` at the pixel centre.
    pub lambda: [f32; 3],
    /// Depth of the fragment in [0, 1].
    pub depth: f32,
    /// The z-buffer value before the test.
    pub depth_before: f32,
    /// Outcome of `depth < depth_before` (always true with the test off).
    pub passed: bool,
}

/// One pixel followed through rasterisation, depth tests and shading.
#[derive(Debug, Clone, PartialEq)]
pub struct PixelTrace {
    /// The trace.
    pub trace: Trace,
    /// The covering fragments in submission order.
    pub fragments: Vec<PixelFragment>,
    /// The fragment that was kept (index into `fragments`).
    pub winner: Option<usize>,
    /// The final colour.
    pub colour: [u8; 4],
    /// The final depth.
    pub depth: f32,
    /// The interpolated world position and normal of the winner (Phong), if any.
    pub world_normal: Option<(Vec3, Vec3)>,
    /// The lighting terms of the shading (per light), if the model lights.
    pub lights: Vec<LightTerms>,
    /// Triangles culled as back faces in the whole frame.
    pub culled: usize,
    /// What the texture sampler did, when the winner's material is textured.
    pub texel: Option<TexelTrace>,
}

/// Follows pixel `(x, y)` of a `width × height` frame through the pipeline.
pub fn trace_pixel(
    scene: &Scene,
    camera: &Camera,
    settings: &RenderSettings,
    width: u32,
    height: u32,
    x: u32,
    y: u32,
) -> Result<PixelTrace, RenderError> {
    let ctx = FrameCtx::new(scene, camera, settings, width, height)?;
    if x >= width || y >= height {
        return Err(RenderError::PixelOutside {
            x,
            y,
            width,
            height,
        });
    }
    let nv = ctx.vertex_base.last().copied().unwrap_or(0);
    let mut proj = vec![Projected::default(); nv];
    let mut clip = vec![glam::Vec4::ZERO; nv];
    let mut vary = vec![Varying::default(); nv];
    for (item, it) in scene.items.iter().enumerate() {
        let mesh = &scene.meshes[it.mesh];
        for v in 0..mesh.positions.len() {
            let (p, c, a) = vertex::vertex_stage(&ctx, item, mesh, v);
            proj[ctx.vertex_base[item] + v] = p;
            clip[ctx.vertex_base[item] + v] = c;
            vary[ctx.vertex_base[item] + v] = a;
        }
    }
    let mut fragments = Vec::new();
    let mut depth = 1.0f32;
    let mut winner: Option<(usize, ChunkOut, usize)> = None;
    let mut culled = 0;
    let mut out = ChunkOut::default();
    for (item, it) in scene.items.iter().enumerate() {
        for t in 0..scene.meshes[it.mesh].triangles.len() {
            out.reset(1);
            let (fate, clipped) = setup::setup_triangle(
                &ctx,
                item,
                (t, scene.meshes[it.mesh].triangles[t]),
                &proj,
                &clip,
                &vary,
                &mut out,
                u32::MAX,
            );
            if fate == SetupFate::Culled {
                culled += 1;
            }
            for ti in 0..out.tris.len() {
                let tri = out.tris[ti];
                if x < u32::from(tri.x0)
                    || x > u32::from(tri.x1)
                    || y < u32::from(tri.y0)
                    || y > u32::from(tri.y1)
                {
                    continue;
                }
                let mut hit = None;
                raster::rasterise(&tri, y..y + 1, |px, _, e, z| {
                    if px == x {
                        hit = Some((*e, z));
                    }
                });
                let Some((e, z)) = hit else { continue };
                let (lambda, _) = tri.weights(&e);
                let passed = !settings.depth_test || z < depth;
                fragments.push(PixelFragment {
                    face: tri.face,
                    item,
                    triangle: t,
                    clipped,
                    back: tri.back,
                    lambda,
                    depth: z,
                    depth_before: depth,
                    passed,
                });
                if passed {
                    if settings.depth_test {
                        depth = z;
                    }
                    let mut keep = ChunkOut::default();
                    keep.tris.push(tri);
                    if let Some(pl) = out.planes.get(ti) {
                        keep.planes.push(*pl);
                    }
                    winner = Some((fragments.len() - 1, keep, item));
                }
            }
        }
    }
    // Shade the front fragment exactly as the renderer does.
    let mut lights = Vec::new();
    let mut world_normal = None;
    let mut texel = None;
    let colour = match &winner {
        None => ctx.background,
        Some((fi, keep, item)) => {
            let tri = &keep.tris[0];
            match settings.shading {
                Shading::Phong => {
                    let (dx, dy) = tri.offset(x, y);
                    let at = setup::eval_attributes(&keep.planes[0], dx, dy);
                    world_normal = Some((at.world_or_colour(), at.normal()));
                }
                Shading::Flat => {
                    // Recompute the flat lighting with the recorder to show its terms.
                    let mesh = &scene.meshes[scene.items[*item].mesh];
                    let t = fragments[*fi].triangle;
                    let base = ctx.vertex_base[*item];
                    let w = mesh.triangles[t].map(|i| vary[base + i as usize].world);
                    let n = (w[1] - w[0]).cross(w[2] - w[0]);
                    let c = (w[0] + w[1] + w[2]) / 3.0;
                    let mat = &ctx.materials[(tri.material as usize).min(ctx.materials.len() - 1)];
                    light::light_point(c, n, ctx.eye, mat, &scene.lights, settings, &mut lights);
                    world_normal = Some((c, n));
                }
                _ => {}
            }
            let mut t = TexelTrace::default();
            let c = shade::shade_fragment_traced(&ctx, keep, 0, x, y, &mut lights, Some(&mut t));
            if !t.kind.is_empty() {
                texel = Some(t);
            }
            c
        }
    };
    let win_index = winner.as_ref().map(|(i, _, _)| *i);
    let trace = pixel_trace_record(
        settings,
        (x, y),
        &fragments,
        win_index,
        colour,
        depth,
        world_normal,
        &lights,
        culled,
        matches!(camera.projection, Projection::Orthographic { .. }),
    );
    let mut trace = trace;
    if let Some(t) = &texel {
        texel_steps(&mut trace, t, settings);
    }
    Ok(PixelTrace {
        trace,
        fragments,
        winner: win_index,
        colour,
        depth,
        world_normal,
        lights,
        culled,
        texel,
    })
}

/// The texture's steps: the coordinates, the level and the texels, inserted before the write.
fn texel_steps(trace: &mut Trace, t: &TexelTrace, settings: &RenderSettings) {
    let write = trace.steps.pop();
    let pair = |a: f64, b: f64| Value::tuple([a, b]);
    let msg = if t.kind == "image" {
        Message::new(if settings.texturing.affine {
            "render.pixel.msg.tex_affine"
        } else {
            "render.pixel.msg.tex"
        })
        .arg("s", t.st[0])
        .arg("t", t.st[1])
        .arg("lambda", t.lambda)
        .arg("lo", t.levels.0)
        .arg("hi", t.levels.1)
        .arg("w", t.levels.2)
    } else {
        Message::new("render.pixel.msg.tex_cube")
            .arg("d", Value::tuple(t.direction.unwrap_or_default()))
            .arg("face", t.face.clone().unwrap_or_default())
            .arg("s", t.st[0])
            .arg("t", t.st[1])
    };
    trace.push(
        Step::new(3, msg)
            .var("(s, t)", pair(t.st[0], t.st[1]))
            .var("λ", t.lambda)
            .var("texel", Value::tuple(t.colour)),
    );
    for ([i, j], w) in &t.texels {
        trace.push(Step::new(
            3,
            Message::new("render.pixel.msg.texel")
                .arg("i", i64::from(*i))
                .arg("j", i64::from(*j))
                .arg("w", *w),
        ));
    }
    if let Some(w) = write {
        trace.push(w);
    }
    if let Some(obj) = trace.result.as_object_mut() {
        obj.insert(
            "texture".into(),
            serde_json::to_value(t).unwrap_or_default(),
        );
    }
}

fn vec3(v: Vec3) -> Value {
    Value::tuple([f64::from(v.x), f64::from(v.y), f64::from(v.z)])
}

#[allow(clippy::too_many_arguments)]
fn pixel_trace_record(
    settings: &RenderSettings,
    (x, y): (u32, u32),
    fragments: &[PixelFragment],
    winner: Option<usize>,
    colour: [u8; 4],
    depth: f32,
    world_normal: Option<(Vec3, Vec3)>,
    lights: &[LightTerms],
    culled: usize,
    orthographic: bool,
) -> Trace {
    let table = Table::new(
        "trace",
        "render.pixel.table",
        &[
            ("face", "render.pixel.col.face"),
            ("lambda", "λ"),
            ("z", "z"),
            ("depth_before", "render.pixel.col.zbuf"),
            ("passed", "render.pixel.col.passed"),
        ],
    );
    let input = serde_json::json!({ "pixel": [x, y], "settings": settings });
    let mut trace = Trace::new("pixel", "render.pixel.title", input, table);
    trace.pseudocode = (0..5).map(|i| format!("render.pixel.code.{i}")).collect();
    trace.push(
        Step::new(
            0,
            Message::new("render.pixel.msg.clear")
                .arg("x", i64::from(x))
                .arg("y", i64::from(y))
                .arg("cx", f64::from(x) + 0.5)
                .arg("cy", f64::from(y) + 0.5),
        )
        .var("depth", 1.0),
    );
    for f in fragments {
        let r = trace.table.rows.len();
        let lam = Value::tuple(f.lambda.map(f64::from));
        let key = match (settings.depth_test, f.passed) {
            (false, _) => "render.pixel.msg.no_test",
            (true, true) => "render.pixel.msg.pass",
            (true, false) => "render.pixel.msg.fail",
        };
        let s = trace.push(
            Step::new(
                2,
                Message::new(key)
                    .arg("face", i64::from(f.face))
                    .arg("z", f64::from(f.depth))
                    .arg("zbuf", f64::from(f.depth_before)),
            )
            .row(r)
            .var("λ", lam.clone())
            .var("z", f64::from(f.depth))
            .var("depth", f64::from(f.depth_before)),
        );
        trace.table.push(
            Some(s),
            vec![
                Value::from(i64::from(f.face)),
                lam,
                Value::from(f64::from(f.depth)),
                Value::from(f64::from(f.depth_before)),
                Value::from(if f.passed { "✓" } else { "✗" }),
            ],
        );
    }
    if let Some((w, n)) = world_normal {
        trace.push(
            Step::new(
                3,
                Message::new(if orthographic {
                    // w = 1 for every vertex: the perspective-correct weights are the affine ones.
                    "render.pixel.msg.interp_ortho"
                } else {
                    "render.pixel.msg.interp"
                }),
            )
            .var("P", vec3(w))
            .var("n", vec3(n)),
        );
    }
    for (i, t) in lights.iter().enumerate() {
        trace.push(
            Step::new(
                3,
                Message::new("render.pixel.msg.light")
                    .arg("i", i + 1)
                    .arg("ndl", f64::from(t.n_dot_l))
                    .arg("sd", f64::from(t.spec_dot)),
            )
            .var("n̂", vec3(t.n))
            .var("l̂", vec3(t.l))
            .var("v̂", vec3(t.v))
            .var("r̂_v/ĥ", vec3(t.r_or_h))
            .var("n̂·l̂", f64::from(t.n_dot_l))
            .var("spot", f64::from(t.spot))
            .var("I_a", vec3(t.ambient))
            .var("I_d", vec3(t.diffuse))
            .var("I_s", vec3(t.specular)),
        );
    }
    let rgba = Value::tuple(colour.map(i64::from));
    trace.push(
        Step::new(
            4,
            Message::new(if winner.is_some() {
                "render.pixel.msg.write"
            } else {
                "render.pixel.msg.empty"
            })
            .arg("rgba", rgba.clone())
            .arg("depth", f64::from(depth)),
        )
        .var("RGBA", rgba),
    );
    let face = winner.map_or(NO_FACE, |i| fragments[i].face);
    trace.result = serde_json::json!({
        "pixel": [x, y],
        "fragments": fragments,
        "face": (face != NO_FACE).then_some(face),
        "colour": colour,
        "depth": depth,
        "world": world_normal.map(|(w, _)| w.to_array()),
        "normal": world_normal.map(|(_, n)| n.to_array()),
        "lights": lights,
        "culled_in_frame": culled,
    });
    trace
}
