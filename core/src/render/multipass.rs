//! Framebuffer techniques built from several frames of the renderer (SYLLABUS 9): billboards,
//! the reflection at a mirror plane, accumulation antialiasing with jittered frames, and
//! motion blur with two ping-pong buffers. Each returns its passes one by one, so a panel can
//! show them in order.

use super::pipeline::{Camera, Framebuffer, RenderError, RenderSettings, Renderer, Scene};
use glam::{DMat4, DVec3, DVec4};

/// `world_from_model` of a billboard: the model's x and y axes along the camera's right and
/// up vectors (the first two rows of the rotation part of `view_from_world`), its z axis
/// towards the viewer, scaled by `size` and centred on `centre`. A quad in the model's xy plane
/// facing +z (as [`Mesh::plane`](super::Mesh::plane)) then always faces the camera.
pub fn billboard(view_from_world: &DMat4, centre: DVec3, size: f64) -> DMat4 {
    // The rows of the rotation part are the camera axes v_x, v_y, v_z in world coordinates.
    let r = view_from_world.transpose();
    let right = r.x_axis.truncate();
    let up = r.y_axis.truncate();
    let back = r.z_axis.truncate();
    DMat4::from_cols(
        (right * size).extend(0.0),
        (up * size).extend(0.0),
        (back * size).extend(0.0),
        centre.extend(1.0),
    )
}

/// The reflection at the plane through `point` with unit normal `normal`:
/// `x ↦ x − 2((x − p)·n̂)n̂`, as a matrix (`I − 2n̂n̂ᵀ` with the translation `2(p·n̂)n̂`). Its
/// determinant is −1, so it turns every triangle over: draw the reflected scene with
/// [`DrawState::front_clockwise`](super::DrawState::front_clockwise). `normal` need not be unit
/// length; zero gives the identity.
pub fn reflection(point: DVec3, normal: DVec3) -> DMat4 {
    let n = normal.normalize_or_zero();
    let d = 2.0 * point.dot(n);
    let col = |e: DVec3| (e - 2.0 * e.dot(n) * n).extend(0.0);
    DMat4::from_cols(
        col(DVec3::X),
        col(DVec3::Y),
        col(DVec3::Z),
        DVec4::new(d * n.x, d * n.y, d * n.z, 1.0),
    )
}

/// The jitter pattern of accumulation antialiasing: a regular `side × side` grid of sample
/// offsets inside the pixel, centred on its middle, row by row:
/// `((i + ½)/side − ½, (j + ½)/side − ½)` in pixels. One sample (`side = 1`) is the centre.
pub fn jitter_grid(side: u32) -> Vec<[f64; 2]> {
    let s = f64::from(side.max(1));
    (0..side.max(1))
        .flat_map(|j| {
            (0..side.max(1)).map(move |i| {
                [
                    (f64::from(i) + 0.5) / s - 0.5,
                    (f64::from(j) + 0.5) / s - 0.5,
                ]
            })
        })
        .collect()
}

/// One jittered frame and the accumulation after it.
#[derive(Debug, Clone, PartialEq)]
pub struct AccumStep {
    /// The offset of the frame in pixels.
    pub jitter: [f64; 2],
    /// The frame, RGBA8.
    pub frame: Vec<u8>,
    /// The average of the frames so far, RGBA8.
    pub accumulated: Vec<u8>,
}

/// Accumulation antialiasing: `scene` rendered once per jitter (by
/// [`Renderer::render_jittered`]), each frame added to an accumulation buffer. The buffer
/// keeps the exact sums of the 8-bit values (as `glAccum(GL_ACCUM, 1/k)` with enough
/// precision), and the accumulation shown after `k` frames is `⌊sum/k + ½⌋` per channel, so
/// `k` equal frames accumulate to that frame exactly.
pub fn accumulate(
    renderer: &mut Renderer,
    scene: &Scene,
    camera: &Camera,
    settings: &RenderSettings,
    (width, height): (u32, u32),
    jitters: &[[f64; 2]],
) -> Result<Vec<AccumStep>, RenderError> {
    let mut fb = Framebuffer::new(width, height)?;
    let mut sum = vec![0u32; fb.colour.len()];
    let mut out = Vec::with_capacity(jitters.len());
    for (k, &jitter) in jitters.iter().enumerate() {
        renderer.render_jittered(scene, camera, settings, jitter, &mut fb)?;
        for (s, &c) in sum.iter_mut().zip(&fb.colour) {
            *s += u32::from(c);
        }
        let n = k as u32 + 1;
        let accumulated = sum
            .iter()
            .map(|&s| u8::try_from((2 * s + n) / (2 * n)).unwrap_or(u8::MAX))
            .collect();
        out.push(AccumStep {
            jitter,
            frame: fb.colour.clone(),
            accumulated,
        });
    }
    Ok(out)
}

/// One frame of motion blur and the buffer it was blended into.
#[derive(Debug, Clone, PartialEq)]
pub struct BlurStep {
    /// The frame at its time, RGBA8.
    pub frame: Vec<u8>,
    /// Which buffer was written: 0 for A, 1 for B (the other one was read).
    pub written: usize,
    /// The written buffer after the blend, RGBA8.
    pub accumulated: Vec<u8>,
}

/// `new = (1 − w)·old + w·frame` per 8-bit channel, in `f32` from the stored bytes and
/// rounded as `⌊255·c + ½⌋` (the RGBA8 target of a blending pass).
pub fn blend_into(old: &[u8], frame: &[u8], w: f32) -> Vec<u8> {
    old.iter()
        .zip(frame)
        .map(|(&o, &f)| {
            let c = (1.0 - w) * (f32::from(o) / 255.0) + w * (f32::from(f) / 255.0);
            // Not `clamp`: it keeps NaN.
            #[allow(
                clippy::cast_possible_truncation,
                clippy::cast_sign_loss,
                clippy::manual_clamp
            )]
            let b = (c.max(0.0).min(1.0) * 255.0 + 0.5) as u8;
            b
        })
        .collect()
}

/// Motion blur with two ping-pong buffers A and B: frame `k` of `scenes` (the moving object at
/// successive times) is rendered and blended into one buffer from the other,
/// `acc_new = (1 − w)·acc_old + w·frame` ([`blend_into`]); then the two swap roles. The first
/// frame is copied (the buffers start as it). An older frame's weight shrinks by `1 − w` with
/// every new one, so the trail fades.
pub fn motion_blur(
    renderer: &mut Renderer,
    scenes: &[Scene],
    camera: &Camera,
    settings: &RenderSettings,
    (width, height): (u32, u32),
    w: f32,
) -> Result<Vec<BlurStep>, RenderError> {
    let mut fb = Framebuffer::new(width, height)?;
    let mut buffers: [Vec<u8>; 2] = [Vec::new(), Vec::new()];
    let mut out = Vec::with_capacity(scenes.len());
    for (k, scene) in scenes.iter().enumerate() {
        renderer.render(scene, camera, settings, &mut fb)?;
        let (written, read) = (k % 2, 1 - k % 2);
        buffers[written] = if k == 0 {
            fb.colour.clone()
        } else {
            blend_into(&buffers[read], &fb.colour, w)
        };
        out.push(BlurStep {
            frame: fb.colour.clone(),
            written,
            accumulated: buffers[written].clone(),
        });
    }
    Ok(out)
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values on purpose
mod tests {
    use super::{billboard, blend_into, jitter_grid, reflection};
    use glam::{DMat4, DVec3};

    #[test]
    fn the_jitter_grid_is_centred_in_the_pixel() {
        assert_eq!(jitter_grid(1), vec![[0.0, 0.0]]);
        assert_eq!(
            jitter_grid(2),
            vec![[-0.25, -0.25], [0.25, -0.25], [-0.25, 0.25], [0.25, 0.25]]
        );
        let g = jitter_grid(4);
        assert_eq!(g.len(), 16);
        assert_eq!(g[5], [-0.125, -0.125]);
    }

    #[test]
    fn reflection_at_the_floor_flips_y_and_keeps_the_plane() {
        let m = reflection(DVec3::new(0.0, 1.0, 0.0), DVec3::new(0.0, 2.0, 0.0));
        let p = m.transform_point3(DVec3::new(0.3, 3.0, -2.0));
        assert_eq!(p, DVec3::new(0.3, -1.0, -2.0));
        assert_eq!(m.determinant(), -1.0);
        assert_eq!(reflection(DVec3::ONE, DVec3::ZERO), DMat4::IDENTITY);
    }

    #[test]
    fn a_billboard_faces_the_camera() {
        let view = DMat4::look_at_rh(DVec3::new(3.0, 2.0, 4.0), DVec3::ZERO, DVec3::Y);
        let m = billboard(&view, DVec3::new(0.5, 0.0, 0.0), 2.0);
        // The quad's normal +z, in view coordinates, points at the viewer (+z); its x axis
        // along the screen's x.
        let normal = (view * m).transform_vector3(DVec3::Z);
        let x = (view * m).transform_vector3(DVec3::X);
        assert!(
            (normal - DVec3::new(0.0, 0.0, 2.0)).length() < 1e-12,
            "{normal}"
        );
        assert!((x - DVec3::new(2.0, 0.0, 0.0)).length() < 1e-12, "{x}");
        assert_eq!(m.transform_point3(DVec3::ZERO), DVec3::new(0.5, 0.0, 0.0));
    }

    #[test]
    fn blending_into_the_buffer_rounds_half_up() {
        // ½·0 + ½·255 = 127.5 → 128; ½·100 + ½·101 = 100.5 → 101.
        assert_eq!(blend_into(&[0, 100], &[255, 101], 0.5), vec![128, 101]);
        assert_eq!(blend_into(&[7], &[200], 0.0), vec![7]);
        assert_eq!(blend_into(&[7], &[200], 1.0), vec![200]);
    }
}
