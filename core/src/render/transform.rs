//! Transformations of the course (SYLLABUS 4) as 4×4 matrices in `f64`.
//!
//! Points are columns, so a product reads right to left in world coordinates:
//! `P_WC = T · R · S · P_MC` scales first. Matrices are named by the spaces they map
//! (`world_from_model`, `view_from_world`, `clip_from_view`).
//!
//! The projections come in the course's forms and in OpenGL's:
//! - [`orthographic_course`] is `T_O` with the corrected z row `(0, 0, −2/Δz, 2z_min/Δz + 1)`,
//!   equal to [`gl_ortho`] with `z_min = −f`, `z_max = −n`;
//!   [`orthographic_course_pitfall`] is the z row as often printed, which maps
//!   `[z_min, z_max]` to `[1, 3]`.
//! - [`perspective_course`] is `T_P`, equal to `(1/n)·glFrustum(−b/2, b/2, −h/2, h/2, n, f)`;
//!   [`gl_frustum`] and [`perspective_fov`] (gluPerspective) are OpenGL's.

use crate::i18n::Message;
use glam::{DMat3, DMat4, DVec3, DVec4};
use serde::{Deserialize, Serialize};

/// Why a transformation cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TransformError {
    /// A parameter is NaN or infinite.
    #[error("{0} must be a finite number")]
    NotFinite(&'static str),
    /// A rotation axis of length zero.
    #[error("the rotation axis must not be the zero vector")]
    ZeroAxis,
    /// A matrix without inverse where one is needed.
    #[error("the matrix is singular (determinant 0), so it has no inverse")]
    Singular,
    /// Eye and target coincide.
    #[error("eye and target must differ")]
    EyeIsTarget,
    /// The up vector is parallel to the viewing direction or zero.
    #[error("the up vector must not be zero or parallel to the viewing direction")]
    UpParallel,
    /// The axes of a viewing transform are not orthonormal.
    #[error("the camera axes v_x, v_y, v_z must be orthonormal")]
    AxesNotOrthonormal,
    /// `near ≤ 0`.
    #[error("near must be greater than 0 (got {0})")]
    NearNotPositive(f64),
    /// `near ≥ far`.
    #[error("near ({near}) must be less than far ({far})")]
    NearNotBeforeFar {
        /// The near distance.
        near: f64,
        /// The far distance.
        far: f64,
    },
    /// A window of width or height zero (or negative).
    #[error("the {0} of the view volume must be greater than 0")]
    EmptyVolume(&'static str),
    /// A vertical field of view outside (0°, 180°).
    #[error("the vertical field of view must lie strictly between 0° and 180° (got {0}°)")]
    BadFov(f64),
}

impl crate::Explain for TransformError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        let m = Message::new;
        match self {
            TransformError::NotFinite(what) => {
                m("render.err.not_finite").arg("what", what_key(what))
            }
            TransformError::ZeroAxis => m("render.err.zero_axis"),
            TransformError::Singular => m("render.err.singular"),
            TransformError::EyeIsTarget => m("render.err.eye_is_target"),
            TransformError::UpParallel => m("render.err.up_parallel"),
            TransformError::AxesNotOrthonormal => m("render.err.axes"),
            TransformError::NearNotPositive(n) => {
                m("render.err.near_not_positive").arg("near", n.to_string())
            }
            TransformError::NearNotBeforeFar { near, far } => m("render.err.near_far")
                .arg("near", near.to_string())
                .arg("far", far.to_string()),
            TransformError::EmptyVolume(what) => {
                m("render.err.empty_volume").arg("what", what_key(what))
            }
            TransformError::BadFov(f) => m("render.err.fov").arg("fov", f.to_string()),
        }
    }
}

/// The catalogue key of a quantity named in an error, or the name itself.
fn what_key(what: &'static str) -> &'static str {
    match what {
        "the matrix" => "render.what.matrix",
        "near" => "render.what.near",
        "far" => "render.what.far",
        "the angle" => "render.what.angle",
        "a camera axis" => "render.what.camera_axis",
        "the eye" => "render.what.eye",
        "the target" => "render.what.target",
        "the up vector" => "render.what.up",
        "the rotation axis" => "render.what.rotation_axis",
        "the point" => "render.what.point",
        "width" => "render.what.width",
        "height" => "render.what.height",
        "the jitter" => "render.what.jitter",
        "depth" => "render.what.depth",
        "aspect ratio" => "render.what.aspect",
        other => other,
    }
}

fn finite(name: &'static str, x: f64) -> Result<f64, TransformError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(TransformError::NotFinite(name))
    }
}

fn finite3(name: &'static str, v: DVec3) -> Result<DVec3, TransformError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(TransformError::NotFinite(name))
    }
}

/// A matrix from its rows (as written on paper).
pub fn from_rows(rows: [[f64; 4]; 4]) -> DMat4 {
    DMat4::from_cols_array_2d(&rows).transpose()
}

/// The rows of a matrix (as written on paper).
pub fn rows(m: &DMat4) -> [[f64; 4]; 4] {
    m.transpose().to_cols_array_2d()
}

/// Translation `T(t)`; its inverse is `T(−t)`.
pub fn translation(t: DVec3) -> DMat4 {
    DMat4::from_translation(t)
}

/// Scaling `S(s)`; its inverse is `S(1/s)` where no factor is 0.
pub fn scaling(s: DVec3) -> DMat4 {
    DMat4::from_scale(s)
}

/// Rotation about the x axis by `angle` radians (counter-clockwise looking down the axis at
/// the origin): rows `(1,0,0), (0,cos,−sin), (0,sin,cos)`.
pub fn rotation_x(angle: f64) -> DMat4 {
    let (s, c) = angle.sin_cos();
    from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, c, -s, 0.0],
        [0.0, s, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// Rotation about the y axis: rows `(cos,0,sin), (0,1,0), (−sin,0,cos)`.
pub fn rotation_y(angle: f64) -> DMat4 {
    let (s, c) = angle.sin_cos();
    from_rows([
        [c, 0.0, s, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [-s, 0.0, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// Rotation about the z axis: rows `(cos,−sin,0), (sin,cos,0), (0,0,1)`.
pub fn rotation_z(angle: f64) -> DMat4 {
    let (s, c) = angle.sin_cos();
    from_rows([
        [c, -s, 0.0, 0.0],
        [s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// Rotation about the axis through the origin along `axis` (need not be unit length) by
/// `angle` radians, Rodrigues' formula `cos·I + (1−cos)·a aᵀ + sin·[a]ₓ` (as glRotate).
pub fn rotation_axis(axis: DVec3, angle: f64) -> Result<DMat4, TransformError> {
    finite3("the rotation axis", axis)?;
    finite("the angle", angle)?;
    let len = axis.length();
    if len == 0.0 || !len.is_finite() {
        return Err(TransformError::ZeroAxis);
    }
    let a = axis / len;
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    Ok(from_rows([
        [
            t * a.x * a.x + c,
            t * a.x * a.y - s * a.z,
            t * a.x * a.z + s * a.y,
            0.0,
        ],
        [
            t * a.x * a.y + s * a.z,
            t * a.y * a.y + c,
            t * a.y * a.z - s * a.x,
            0.0,
        ],
        [
            t * a.x * a.z - s * a.y,
            t * a.y * a.z + s * a.x,
            t * a.z * a.z + c,
            0.0,
        ],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// Composes transformations given in the order they act on a point, read in world
/// coordinates: `[S, R, T]` gives `T · R · S`.
pub fn compose_world_order(steps: &[DMat4]) -> DMat4 {
    steps.iter().fold(DMat4::IDENTITY, |acc, m| *m * acc)
}

/// Composes transformations read in model (local) coordinates, left to right, as a matrix
/// stack multiplies from the right: `[T, R, S]` gives `T · R · S`.
pub fn compose_model_order(steps: &[DMat4]) -> DMat4 {
    steps.iter().fold(DMat4::IDENTITY, |acc, m| acc * *m)
}

/// The normal matrix `(M⁻¹)ᵀ` of the upper 3×3 part of `m`: normals transform with it, so
/// they stay perpendicular to the surface under non-uniform scaling.
pub fn normal_matrix(m: &DMat4) -> Result<DMat3, TransformError> {
    let a = DMat3::from_mat4(*m);
    let det = a.determinant();
    if !det.is_finite() {
        return Err(TransformError::NotFinite("the matrix"));
    }
    if det.abs() < 1e-300 {
        return Err(TransformError::Singular);
    }
    Ok(a.inverse().transpose())
}

/// The camera's frame: position `V` and its axes in world coordinates. The viewer looks
/// along `−v_z`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ViewFrame {
    /// The eye position `V`.
    pub eye: DVec3,
    /// `v_x`, pointing right on the screen.
    pub x: DVec3,
    /// `v_y`, pointing up on the screen.
    pub y: DVec3,
    /// `v_z`, pointing back towards the viewer.
    pub z: DVec3,
}

impl ViewFrame {
    /// The frame of a camera at `eye` looking at `target` with `up` pointing roughly up:
    /// `v_z = (eye − target)/|…|`, `v_x = (up × v_z)/|…|`, `v_y = v_z × v_x`.
    pub fn look_at(eye: DVec3, target: DVec3, up: DVec3) -> Result<Self, TransformError> {
        finite3("the eye", eye)?;
        finite3("the target", target)?;
        finite3("the up vector", up)?;
        let back = eye - target;
        let len = back.length();
        if len == 0.0 || !len.is_finite() || len < 1e-12 * eye.length().max(target.length()) {
            return Err(TransformError::EyeIsTarget);
        }
        let z = back / len;
        let side = up.cross(z);
        let up_len = up.length();
        if up_len == 0.0 || side.length() <= 1e-9 * up_len {
            return Err(TransformError::UpParallel);
        }
        let x = side.normalize();
        let y = z.cross(x);
        Ok(Self { eye, x, y, z })
    }

    /// A frame from given axes; they must be orthonormal and right-handed within `1e-9`.
    pub fn from_axes(eye: DVec3, x: DVec3, y: DVec3, z: DVec3) -> Result<Self, TransformError> {
        finite3("the eye", eye)?;
        for v in [x, y, z] {
            finite3("a camera axis", v)?;
        }
        let tol = 1e-9;
        let unit = |v: DVec3| (v.length() - 1.0).abs() < tol;
        if !(unit(x) && unit(y) && unit(z))
            || x.dot(y).abs() > tol
            || y.dot(z).abs() > tol
            || x.dot(z).abs() > tol
            || (x.cross(y) - z).length() > tol
        {
            return Err(TransformError::AxesNotOrthonormal);
        }
        Ok(Self { eye, x, y, z })
    }

    /// `A = (v_x | v_y | v_z)`, the axes as columns.
    pub fn axes(&self) -> DMat3 {
        DMat3::from_cols(self.x, self.y, self.z)
    }

    /// The viewing transform `T_V = [Aᵀ | −Aᵀ V]` (`view_from_world`).
    pub fn view_from_world(&self) -> DMat4 {
        let at = self.axes().transpose();
        let t = -(at * self.eye);
        DMat4::from_cols(
            at.x_axis.extend(0.0),
            at.y_axis.extend(0.0),
            at.z_axis.extend(0.0),
            t.extend(1.0),
        )
    }

    /// The inverse `T_V⁻¹ = [A | V]` (`world_from_view`).
    pub fn world_from_view(&self) -> DMat4 {
        DMat4::from_cols(
            self.x.extend(0.0),
            self.y.extend(0.0),
            self.z.extend(0.0),
            self.eye.extend(1.0),
        )
    }
}

fn check_near_far(near: f64, far: f64) -> Result<(), TransformError> {
    finite("near", near)?;
    finite("far", far)?;
    if near <= 0.0 {
        return Err(TransformError::NearNotPositive(near));
    }
    if near >= far {
        return Err(TransformError::NearNotBeforeFar { near, far });
    }
    Ok(())
}

fn check_extent(name: &'static str, lo: f64, hi: f64) -> Result<f64, TransformError> {
    finite(name, lo)?;
    finite(name, hi)?;
    let d = hi - lo;
    if d > 0.0 && d.is_finite() {
        Ok(d)
    } else {
        Err(TransformError::EmptyVolume(name))
    }
}

/// The course's orthographic `T_O` for the box `[x_min,x_max]×[y_min,y_max]×[z_min,z_max]` in
/// view coordinates, with the corrected z row: `z_max ↦ −1` (near), `z_min ↦ +1` (far).
pub fn orthographic_course(x: [f64; 2], y: [f64; 2], z: [f64; 2]) -> Result<DMat4, TransformError> {
    let dx = check_extent("width", x[0], x[1])?;
    let dy = check_extent("height", y[0], y[1])?;
    let dz = check_extent("depth", z[0], z[1])?;
    Ok(from_rows([
        [2.0 / dx, 0.0, 0.0, -2.0 * x[0] / dx - 1.0],
        [0.0, 2.0 / dy, 0.0, -2.0 * y[0] / dy - 1.0],
        [0.0, 0.0, -2.0 / dz, 2.0 * z[0] / dz + 1.0],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// **Pitfall**: `T_O` with the z row as often printed, `(0, 0, 2/Δz, −2z_min/Δz + 1)`. It maps
/// `[z_min, z_max]` to `[1, 3]`, outside the NDC cube. Kept only to show what goes wrong.
pub fn orthographic_course_pitfall(
    x: [f64; 2],
    y: [f64; 2],
    z: [f64; 2],
) -> Result<DMat4, TransformError> {
    let mut m = orthographic_course(x, y, z)?;
    let dz = z[1] - z[0];
    m.z_axis.z = 2.0 / dz;
    m.w_axis.z = -2.0 * z[0] / dz + 1.0;
    Ok(m)
}

/// glOrtho(l, r, b, t, n, f): rows `(2/(r−l), 0, 0, −(r+l)/(r−l))`, likewise y,
/// `(0, 0, −2/(f−n), −(f+n)/(f−n))`.
pub fn gl_ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<DMat4, TransformError> {
    let dx = check_extent("width", l, r)?;
    let dy = check_extent("height", b, t)?;
    let dz = check_extent("depth", n, f)?;
    Ok(from_rows([
        [2.0 / dx, 0.0, 0.0, -(r + l) / dx],
        [0.0, 2.0 / dy, 0.0, -(t + b) / dy],
        [0.0, 0.0, -2.0 / dz, -(f + n) / dz],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// The course's perspective `T_P` for a window of width `b` and height `h` on the near plane
/// `z = −n`, far plane `z = −f` (`0 < n < f`):
/// `[[2/b,0,0,0],[0,2/h,0,0],[0,0,(n+f)/(n(n−f)),2f/(n−f)],[0,0,−1/n,0]]`.
pub fn perspective_course(b: f64, h: f64, n: f64, f: f64) -> Result<DMat4, TransformError> {
    check_near_far(n, f)?;
    check_extent("width", 0.0, b)?;
    check_extent("height", 0.0, h)?;
    Ok(from_rows([
        [2.0 / b, 0.0, 0.0, 0.0],
        [0.0, 2.0 / h, 0.0, 0.0],
        [0.0, 0.0, (n + f) / (n * (n - f)), 2.0 * f / (n - f)],
        [0.0, 0.0, -1.0 / n, 0.0],
    ]))
}

/// glFrustum(l, r, b, t, n, f): rows `(2n/(r−l), 0, (r+l)/(r−l), 0)`,
/// `(0, 2n/(t−b), (t+b)/(t−b), 0)`, `(0, 0, −(f+n)/(f−n), −2fn/(f−n))`, `(0, 0, −1, 0)`.
pub fn gl_frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<DMat4, TransformError> {
    check_near_far(n, f)?;
    let dx = check_extent("width", l, r)?;
    let dy = check_extent("height", b, t)?;
    let dz = f - n;
    Ok(from_rows([
        [2.0 * n / dx, 0.0, (r + l) / dx, 0.0],
        [0.0, 2.0 * n / dy, (t + b) / dy, 0.0],
        [0.0, 0.0, -(f + n) / dz, -2.0 * f * n / dz],
        [0.0, 0.0, -1.0, 0.0],
    ]))
}

/// gluPerspective(fovy, aspect, n, f) with `fovy` in radians: `c = cot(fovy/2)`, rows
/// `(c/aspect, 0, 0, 0)`, `(0, c, 0, 0)`, `(0, 0, (f+n)/(n−f), 2fn/(n−f))`, `(0, 0, −1, 0)`.
pub fn perspective_fov(fovy: f64, aspect: f64, n: f64, f: f64) -> Result<DMat4, TransformError> {
    check_fov(fovy)?;
    check_near_far(n, f)?;
    if !(aspect > 0.0 && aspect.is_finite()) {
        return Err(TransformError::EmptyVolume("aspect ratio"));
    }
    let c = 1.0 / (fovy / 2.0).tan();
    Ok(from_rows([
        [c / aspect, 0.0, 0.0, 0.0],
        [0.0, c, 0.0, 0.0],
        [0.0, 0.0, (f + n) / (n - f), 2.0 * f * n / (n - f)],
        [0.0, 0.0, -1.0, 0.0],
    ]))
}

fn check_fov(fovy: f64) -> Result<(), TransformError> {
    if !(fovy > 0.0 && fovy < std::f64::consts::PI) {
        return Err(TransformError::BadFov(fovy.to_degrees()));
    }
    Ok(())
}

/// The near-plane window `(b, h)` of a vertical field of view: `h = 2n·tan(fovy/2)`,
/// `b = aspect·h`.
pub fn window_from_fov(fovy: f64, aspect: f64, n: f64) -> Result<(f64, f64), TransformError> {
    check_fov(fovy)?;
    if !(aspect > 0.0 && aspect.is_finite()) {
        return Err(TransformError::EmptyVolume("aspect ratio"));
    }
    let h = 2.0 * n * (fovy / 2.0).tan();
    Ok((aspect * h, h))
}

/// Window-to-viewport for a raster of `width × height` pixels with row 0 at the top:
/// `x_r = (x+1)/2·W`, `y_r = (1−y)/2·H`, depth `(z+1)/2 ∈ [0, 1]`.
pub fn raster_from_ndc(width: u32, height: u32) -> DMat4 {
    let w = f64::from(width);
    let h = f64::from(height);
    from_rows([
        [w / 2.0, 0.0, 0.0, w / 2.0],
        [0.0, -h / 2.0, 0.0, h / 2.0],
        [0.0, 0.0, 0.5, 0.5],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// Applies a homogeneous matrix to a point (`w = 1`), without dividing.
pub fn apply(m: &DMat4, p: DVec3) -> DVec4 {
    *m * p.extend(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn close(a: DMat4, b: DMat4) -> bool {
        a.abs_diff_eq(b, 1e-12)
    }

    #[test]
    fn rotations_turn_axes_counter_clockwise() {
        let p = rotation_z(FRAC_PI_2).transform_point3(DVec3::X);
        assert!(p.abs_diff_eq(DVec3::Y, 1e-15));
        let p = rotation_x(FRAC_PI_2).transform_point3(DVec3::Y);
        assert!(p.abs_diff_eq(DVec3::Z, 1e-15));
        let p = rotation_y(FRAC_PI_2).transform_point3(DVec3::Z);
        assert!(p.abs_diff_eq(DVec3::X, 1e-15));
        for (axis, m) in [
            (DVec3::X, rotation_x(0.3)),
            (DVec3::Y, rotation_y(0.3)),
            (DVec3::Z, rotation_z(0.3)),
        ] {
            assert!(close(rotation_axis(axis * 2.0, 0.3).unwrap(), m));
        }
        assert_eq!(
            rotation_axis(DVec3::ZERO, 1.0),
            Err(TransformError::ZeroAxis)
        );
    }

    #[test]
    fn world_and_model_order_agree() {
        let s = scaling(DVec3::new(2.0, 1.0, 1.0));
        let r = rotation_z(FRAC_PI_2);
        let t = translation(DVec3::new(5.0, 0.0, 0.0));
        let world = compose_world_order(&[s, r, t]);
        let model = compose_model_order(&[t, r, s]);
        assert!(close(world, model));
        // (1,0,0) scaled to (2,0,0), rotated to (0,2,0), moved to (5,2,0).
        let p = world.transform_point3(DVec3::X);
        assert!(p.abs_diff_eq(DVec3::new(5.0, 2.0, 0.0), 1e-12));
    }

    #[test]
    fn normal_matrix_keeps_normals_perpendicular() {
        // Scaling x by 2: the plane x = y (normal (1,−1,0)) becomes x = 2y, normal (1,−2,0).
        let m = scaling(DVec3::new(2.0, 1.0, 1.0));
        let n = normal_matrix(&m).unwrap() * DVec3::new(1.0, -1.0, 0.0);
        assert!(n.abs_diff_eq(DVec3::new(0.5, -1.0, 0.0), 1e-15));
        assert_eq!(
            normal_matrix(&scaling(DVec3::new(1.0, 0.0, 1.0))),
            Err(TransformError::Singular)
        );
    }

    #[test]
    fn view_transform_and_inverse() {
        let f = ViewFrame::look_at(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y).unwrap();
        assert!(close(
            f.view_from_world(),
            translation(DVec3::new(0.0, 0.0, -5.0))
        ));
        assert!(close(
            f.view_from_world() * f.world_from_view(),
            DMat4::IDENTITY
        ));
        assert_eq!(
            ViewFrame::look_at(DVec3::ONE, DVec3::ONE, DVec3::Y),
            Err(TransformError::EyeIsTarget)
        );
        assert_eq!(
            ViewFrame::look_at(DVec3::Y, DVec3::ZERO, DVec3::Y),
            Err(TransformError::UpParallel)
        );
        let g = ViewFrame::from_axes(f.eye, f.x, f.y, f.z).unwrap();
        assert_eq!(g, f);
        assert_eq!(
            ViewFrame::from_axes(f.eye, f.x, f.y, -f.z),
            Err(TransformError::AxesNotOrthonormal)
        );
    }

    #[test]
    fn orthographic_z_row_and_pitfall() {
        // n = 1, f = 3: z_min = −3, z_max = −1.
        let good = orthographic_course([-1.0, 1.0], [-1.0, 1.0], [-3.0, -1.0]).unwrap();
        let z = |m: &DMat4, zv: f64| apply(m, DVec3::new(0.0, 0.0, zv)).z;
        assert!((z(&good, -1.0) + 1.0).abs() < 1e-15);
        assert!((z(&good, -3.0) - 1.0).abs() < 1e-15);
        let bad = orthographic_course_pitfall([-1.0, 1.0], [-1.0, 1.0], [-3.0, -1.0]).unwrap();
        assert!((z(&bad, -3.0) - 1.0).abs() < 1e-15);
        assert!((z(&bad, -1.0) - 3.0).abs() < 1e-15);
        assert!(close(
            good,
            gl_ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0).unwrap()
        ));
    }

    #[test]
    fn perspective_maps_near_and_far() {
        let tp = perspective_course(2.0, 1.5, 0.5, 4.0).unwrap();
        let ndc = |zv: f64| {
            let c = apply(&tp, DVec3::new(0.0, 0.0, zv));
            c.z / c.w
        };
        assert!((ndc(-0.5) + 1.0).abs() < 1e-14);
        assert!((ndc(-4.0) - 1.0).abs() < 1e-14);
        assert_eq!(
            perspective_course(1.0, 1.0, 0.0, 1.0),
            Err(TransformError::NearNotPositive(0.0))
        );
        assert_eq!(
            perspective_course(1.0, 1.0, 2.0, 1.0),
            Err(TransformError::NearNotBeforeFar {
                near: 2.0,
                far: 1.0
            })
        );
    }
}
