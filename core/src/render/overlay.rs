//! What a panel draws over and beside a rendered frame: the wireframe of the faces seen, the
//! polygons that clipping left of a triangle, and the camera's view volume in world
//! coordinates.
//!
//! These use the course's `f64` matrices (`T_V`, `T_P` or `T_O`, window to viewport) like the
//! vertex trace, so a wireframe vertex sits where `trace_vertex` puts it.

use super::pipeline::{
    Camera, ClippedTriangle, Frame, Framebuffer, NO_FACE, PLANE_NAMES, Projection, RenderError,
    Scene,
};
use super::transform::{self, TransformError};
use glam::{DMat4, DVec3, DVec4};

/// The eight corners of the view volume in world coordinates: the near plane's
/// bottom-left, bottom-right, top-right, top-left, then the far plane's in the same order
/// (left, right, bottom and top as the camera sees them).
pub fn frustum_corners(camera: &Camera, aspect: f64) -> Result<[DVec3; 8], TransformError> {
    let frame = camera.frame()?;
    // Checks the parameters exactly as the renderer does.
    camera.clip_from_view(aspect)?;
    let (n, f) = (camera.near, camera.far);
    let (near_half, far_half) = match camera.projection {
        Projection::Perspective { fovy } => {
            let (b, h) = transform::window_from_fov(fovy, aspect, n)?;
            let near = [b / 2.0, h / 2.0];
            (near, [near[0] * f / n, near[1] * f / n])
        }
        Projection::Orthographic { height } => {
            let half = [height * aspect / 2.0, height / 2.0];
            (half, half)
        }
    };
    let world_from_view = frame.world_from_view();
    let corner = |half: [f64; 2], sx: f64, sy: f64, z: f64| {
        world_from_view.transform_point3(DVec3::new(sx * half[0], sy * half[1], z))
    };
    Ok([
        corner(near_half, -1.0, -1.0, -n),
        corner(near_half, 1.0, -1.0, -n),
        corner(near_half, 1.0, 1.0, -n),
        corner(near_half, -1.0, 1.0, -n),
        corner(far_half, -1.0, -1.0, -f),
        corner(far_half, 1.0, -1.0, -f),
        corner(far_half, 1.0, 1.0, -f),
        corner(far_half, -1.0, 1.0, -f),
    ])
}

/// The raster position `(x, y, depth)` of a point in clip coordinates with `w > 0`: the divide,
/// then window to viewport (`y` down, depth `(z+1)/2`).
pub fn raster_of_clip(clip: DVec4, width: u32, height: u32) -> Option<DVec3> {
    if !clip.is_finite() || clip.w <= 0.0 {
        return None;
    }
    let ndc = clip.truncate() / clip.w;
    Some(transform::raster_from_ndc(width, height).transform_point3(ndc))
}

/// Which scene faces appear in the framebuffer (index: scene face, see
/// [`Frame::face_origin`]).
pub fn visible_faces(fb: &Framebuffer, total_faces: usize) -> Vec<bool> {
    let mut seen = vec![false; total_faces];
    for &f in &fb.face {
        if f != NO_FACE
            && let Some(s) = seen.get_mut(f as usize)
        {
            *s = true;
        }
    }
    seen
}

/// The number of triangles of all draw items of a scene (the scene faces).
pub fn total_faces(scene: &Scene) -> usize {
    scene
        .items
        .iter()
        .filter_map(|it| scene.meshes.get(it.mesh))
        .map(|m| m.triangles.len())
        .sum()
}

fn clip_from_world(camera: &Camera, width: u32, height: u32) -> Result<DMat4, RenderError> {
    if width == 0 || height == 0 {
        return Err(RenderError::EmptyViewport { width, height });
    }
    let view_from_world = camera.view_from_world()?;
    let clip_from_view = camera.clip_from_view(f64::from(width) / f64::from(height))?;
    Ok(clip_from_view * view_from_world)
}

/// The segment `a → b` (clip coordinates) cut to the half-space in front of the near plane,
/// `w + z ≥ 0` (and `w > 0`), in raster coordinates.
fn segment_in_front(a: DVec4, b: DVec4, width: u32, height: u32) -> Option<[[f32; 2]; 2]> {
    let da = a.w + a.z;
    let db = b.w + b.z;
    if da < 0.0 && db < 0.0 {
        return None;
    }
    let cut = |p: DVec4, q: DVec4, dp: f64, dq: f64| p + (q - p) * (dp / (dp - dq));
    let (a, b) = match (da >= 0.0, db >= 0.0) {
        (true, true) => (a, b),
        (true, false) => (a, cut(a, b, da, db)),
        _ => (cut(b, a, db, da), b),
    };
    let ra = raster_of_clip(a, width, height)?;
    let rb = raster_of_clip(b, width, height)?;
    Some([[ra.x as f32, ra.y as f32], [rb.x as f32, rb.y as f32]])
}

/// The edges of the faces flagged in `visible` (see [`visible_faces`]), each shared edge once,
/// cut at the near plane, in raster coordinates of a `width × height` frame.
pub fn wireframe(
    scene: &Scene,
    camera: &Camera,
    width: u32,
    height: u32,
    visible: &[bool],
) -> Result<Vec<[[f32; 2]; 2]>, RenderError> {
    let clip_from_world = clip_from_world(camera, width, height)?;
    let mut out = Vec::new();
    let mut face = 0usize;
    let mut keys: Vec<u64> = Vec::new();
    for it in &scene.items {
        let Some(mesh) = scene.meshes.get(it.mesh) else {
            continue;
        };
        let first = face;
        face += mesh.triangles.len();
        let shown = visible.get(first..face).unwrap_or_default();
        if !shown.iter().any(|&v| v) {
            continue;
        }
        keys.clear();
        for (t, tri) in mesh.triangles.iter().enumerate() {
            if shown.get(t).copied().unwrap_or(false) {
                for e in 0..3 {
                    let (a, b) = (tri[e], tri[(e + 1) % 3]);
                    keys.push((u64::from(a.min(b)) << 32) | u64::from(a.max(b)));
                }
            }
        }
        keys.sort_unstable();
        keys.dedup();
        let clip_from_model = clip_from_world * it.world_from_model;
        let clip = |i: u32| {
            let p = mesh.positions[i as usize].as_dvec3();
            clip_from_model * p.extend(1.0)
        };
        for &k in &keys {
            let (a, b) = ((k >> 32) as u32, k as u32);
            if let Some(s) = segment_in_front(clip(a), clip(b), width, height) {
                out.push(s);
            }
        }
    }
    Ok(out)
}

/// The vertex of triangle `triangle` of draw item `item` whose raster position lies nearest to
/// `at` (raster coordinates); vertices behind the eye do not count.
pub fn nearest_vertex(
    scene: &Scene,
    camera: &Camera,
    width: u32,
    height: u32,
    item: usize,
    triangle: usize,
    at: [f64; 2],
) -> Result<Option<u32>, RenderError> {
    let clip_from_world = clip_from_world(camera, width, height)?;
    let Some(it) = scene.items.get(item) else {
        return Ok(None);
    };
    let Some(tri) = scene
        .meshes
        .get(it.mesh)
        .and_then(|m| m.triangles.get(triangle).map(|t| (m, *t)))
    else {
        return Ok(None);
    };
    let (mesh, tri) = tri;
    let m = clip_from_world * it.world_from_model;
    let best = tri
        .iter()
        .filter_map(|&i| {
            let c = m * mesh.positions[i as usize].as_dvec3().extend(1.0);
            let r = raster_of_clip(c, width, height)?;
            Some((i, (r.x - at[0]).hypot(r.y - at[1])))
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i);
    Ok(best)
}

/// A triangle cut by the near plane, ready to draw.
#[derive(Debug, Clone, PartialEq)]
pub struct NearCut {
    /// The scene face.
    pub face: u32,
    /// The polygon that remained, in raster coordinates `(x, y, depth)`.
    pub polygon: Vec<DVec3>,
    /// Which of the polygon's vertices clipping made (they lie on a clipping plane).
    pub new_vertex: Vec<bool>,
}

/// The triangles of `frame.clipped` that lay partly in front of the near plane (`w+z < 0` at
/// one of their vertices), with the polygons that clipping left of them in raster
/// coordinates. A vertex is new when it equals none of the triangle's own vertices.
pub fn near_cuts(frame: &Frame, width: u32, height: u32) -> Vec<NearCut> {
    let near = PLANE_NAMES[4];
    frame
        .clipped
        .iter()
        .filter(|c| c.planes.iter().any(|p| p == near))
        .filter_map(|c: &ClippedTriangle| {
            let mut polygon = Vec::with_capacity(c.output.len());
            let mut new_vertex = Vec::with_capacity(c.output.len());
            for v in &c.output {
                polygon.push(raster_of_clip(v.as_dvec4(), width, height)?);
                new_vertex.push(!c.input.contains(v));
            }
            (polygon.len() >= 3).then_some(NearCut {
                face: c.face,
                polygon,
                new_vertex,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::pipeline::{RenderSettings, Renderer, Workers};
    use crate::render::trace::{VertexInput, trace_vertex};
    use crate::render::{Light, Mesh};
    use glam::{Vec3, Vec4};

    /// The clip coordinates of a point, as the pipeline's `f32` stage sees them.
    fn clip_f32(m: DMat4, p: DVec3) -> Vec4 {
        (m * p.extend(1.0)).as_vec4()
    }

    fn camera(projection: Projection) -> Camera {
        Camera {
            eye: DVec3::new(1.0, 2.0, 5.0),
            target: DVec3::new(0.0, 0.5, 0.0),
            up: DVec3::Y,
            projection,
            near: 0.5,
            far: 8.0,
        }
    }

    /// The corners are defined by `T_P·T_V` (or `T_O·T_V`) mapping them onto the corners of
    /// the NDC cube: near bottom-left ↦ (−1, −1, −1), far top-right ↦ (1, 1, 1).
    #[test]
    fn frustum_corners_map_to_the_ndc_cube() {
        for projection in [
            Projection::Perspective { fovy: 0.9 },
            Projection::Orthographic { height: 3.0 },
        ] {
            let cam = camera(projection);
            let aspect = 1.5;
            let corners = frustum_corners(&cam, aspect).unwrap();
            let m = cam.clip_from_view(aspect).unwrap() * cam.view_from_world().unwrap();
            let expect = [
                [-1.0, -1.0, -1.0],
                [1.0, -1.0, -1.0],
                [1.0, 1.0, -1.0],
                [-1.0, 1.0, -1.0],
                [-1.0, -1.0, 1.0],
                [1.0, -1.0, 1.0],
                [1.0, 1.0, 1.0],
                [-1.0, 1.0, 1.0],
            ];
            for (c, e) in corners.iter().zip(expect) {
                let clip = m * c.extend(1.0);
                let ndc = clip.truncate() / clip.w;
                assert!(ndc.abs_diff_eq(DVec3::from_array(e), 1e-9), "{ndc} ≠ {e:?}");
            }
        }
        let mut bad = camera(Projection::Perspective { fovy: 0.9 });
        bad.near = 9.0;
        assert!(frustum_corners(&bad, 1.0).is_err());
    }

    #[test]
    fn wireframe_vertices_sit_where_the_vertex_trace_puts_them() {
        let cam = Camera::default();
        let scene = Scene::single(
            Mesh::cube(),
            DMat4::from_scale(DVec3::splat(0.5)),
            Light::white_point(Vec3::ONE),
        );
        // Only the front face (+z: triangles 8 and 9 of the cube) is flagged.
        let mut visible = vec![false; 12];
        visible[8] = true;
        visible[9] = true;
        let edges = wireframe(&scene, &cam, 200, 100, &visible).unwrap();
        // A square and its diagonal.
        assert_eq!(edges.len(), 5);
        let corner = trace_vertex(&VertexInput {
            point: DVec3::new(1.0, 1.0, 1.0),
            world_from_model: scene.items[0].world_from_model,
            camera: cam,
            viewport: [200, 100],
        })
        .unwrap()
        .raster
        .unwrap();
        let hits = edges
            .iter()
            .flatten()
            .filter(|p| (f64::from(p[0]) - corner.x).abs() < 1e-3)
            .filter(|p| (f64::from(p[1]) - corner.y).abs() < 1e-3)
            .count();
        // The corner (1, 1, 1) ends the top edge, the right edge and maybe the diagonal.
        assert!(hits >= 2, "{edges:?} vs {corner}");
    }

    #[test]
    fn an_edge_through_the_near_plane_ends_on_it() {
        let (w, h) = (100, 100);
        let cam = Camera::default();
        let m = clip_from_world(&cam, w, h).unwrap();
        // From the origin (in front) to behind the eye.
        let a = m * DVec4::new(0.0, 0.0, 0.0, 1.0);
        let b = m * DVec4::new(0.2, 0.0, 5.0, 1.0);
        let s = segment_in_front(a, b, w, h).unwrap();
        // The cut point has depth 0: it lies on the near plane z_VC = −n = −0.1, at
        // z_WC = 3.5, x = 0.2·3.5/5 = 0.14 → x_NDC = 0.14/(b/2) with b = h = 2n·tan(0.4).
        let half = 0.1 * 0.4f64.tan();
        let x_raster = f64::midpoint(0.14 / half, 1.0) * 100.0;
        assert!(
            (f64::from(s[1][0]) - x_raster).abs() < 1e-3,
            "{s:?} {x_raster}"
        );
        assert!(segment_in_front(b, b, w, h).is_none());
        // The f32 clip coordinates agree with the f64 ones used here.
        let c = clip_f32(m, DVec3::ZERO);
        assert!((f64::from(c.w) - a.w).abs() < 1e-5);
    }

    #[test]
    fn near_cuts_report_the_new_vertices() {
        // Eye at distance 1 from a quad of size 2 pushed through the near plane.
        let cam = Camera {
            eye: DVec3::new(0.0, 0.0, 1.0),
            near: 0.5,
            ..Camera::default()
        };
        let tilted = transform::rotation_x(1.2);
        let scene = Scene::single(Mesh::plane(1).unwrap(), tilted, Light::white_point(Vec3::Z));
        let settings = RenderSettings {
            record_clipping: true,
            cull_back_faces: false,
            ..RenderSettings::default()
        };
        let mut fb = Framebuffer::new(80, 60).unwrap();
        let frame = Renderer::new(Workers::single())
            .render(&scene, &cam, &settings, &mut fb)
            .unwrap();
        let cuts = near_cuts(&frame, 80, 60);
        assert!(!cuts.is_empty());
        // New vertices lie on a clipping plane: those on the near plane have depth 0 (others
        // may lie on a side of the view volume, a pixel column or row at its border).
        let mut on_near = 0;
        for c in &cuts {
            assert_eq!(c.polygon.len(), c.new_vertex.len());
            for (p, new) in c.polygon.iter().zip(&c.new_vertex) {
                let on_side = p.x.abs() < 1e-3
                    || (p.x - 80.0).abs() < 1e-3
                    || p.y.abs() < 1e-3
                    || (p.y - 60.0).abs() < 1e-3;
                if *new {
                    assert!(p.z.abs() < 1e-5 || on_side, "{c:?}");
                    on_near += usize::from(p.z.abs() < 1e-5);
                }
            }
        }
        assert!(on_near >= 2, "{cuts:?}");
        let seen = visible_faces(&fb, total_faces(&scene));
        assert_eq!(seen.len(), 2);
        assert!(seen.iter().any(|&s| s));
    }

    #[test]
    fn nearest_vertex_of_a_face() {
        let cam = Camera::default();
        let scene = Scene::single(Mesh::cube(), DMat4::IDENTITY, Light::white_point(Vec3::ONE));
        // Triangle 8 lies on the +z face; its second vertex is the corner (1, 1, 1).
        let tri = scene.meshes[0].triangles[8];
        let p = scene.meshes[0].positions[tri[1] as usize];
        assert_eq!(p, Vec3::ONE);
        let r = trace_vertex(&VertexInput {
            point: p.as_dvec3(),
            camera: cam,
            viewport: [120, 90],
            ..VertexInput::default()
        })
        .unwrap()
        .raster
        .unwrap();
        let got = nearest_vertex(&scene, &cam, 120, 90, 0, 8, [r.x + 2.0, r.y - 1.0]).unwrap();
        assert_eq!(got, Some(tri[1]));
        assert_eq!(
            nearest_vertex(&scene, &cam, 120, 90, 3, 0, [0.0, 0.0]).unwrap(),
            None
        );
    }
}
