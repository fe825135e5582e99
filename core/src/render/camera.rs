//! The camera: look-at frame (`view_from_world`, `T_V`) and the course's projections
//! (`clip_from_view`, `T_P` or `T_O`).

use super::transform::{self, TransformError, ViewFrame};
use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};

/// The projection of a camera.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum Projection {
    /// Perspective `T_P` with a vertical field of view (radians); the aspect is W/H.
    Perspective {
        /// Vertical field of view in radians.
        fovy: f64,
    },
    /// Orthographic `T_O` with a view volume of this height (width = height·W/H).
    Orthographic {
        /// Height of the view volume in world units.
        height: f64,
    },
}

/// A camera: position, orientation, projection and the near and far distances.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    /// The eye `V`.
    pub eye: DVec3,
    /// The point looked at.
    pub target: DVec3,
    /// Roughly up.
    pub up: DVec3,
    /// Perspective or orthographic.
    pub projection: Projection,
    /// Distance of the near plane (`> 0`).
    pub near: f64,
    /// Distance of the far plane (`> near`).
    pub far: f64,
}

impl Default for Camera {
    /// The bench camera at distance 3.6: eye (0, 0, 3.6) looking along −z, fovy 0.8 rad,
    /// near 0.1, far 10.
    fn default() -> Self {
        Self {
            eye: DVec3::new(0.0, 0.0, 3.6),
            target: DVec3::ZERO,
            up: DVec3::Y,
            projection: Projection::Perspective { fovy: 0.8 },
            near: 0.1,
            far: 10.0,
        }
    }
}

impl Camera {
    /// The camera's frame (look-at).
    pub fn frame(&self) -> Result<ViewFrame, TransformError> {
        ViewFrame::look_at(self.eye, self.target, self.up)
    }

    /// `T_V`, `view_from_world`.
    pub fn view_from_world(&self) -> Result<DMat4, TransformError> {
        Ok(self.frame()?.view_from_world())
    }

    /// The projection in the course's form for `aspect = W/H`: `T_P` with
    /// `h = 2n·tan(fovy/2)`, `b = aspect·h`, or `T_O` for the box
    /// `[−b/2, b/2] × [−h/2, h/2] × [−f, −n]`.
    pub fn clip_from_view(&self, aspect: f64) -> Result<DMat4, TransformError> {
        match self.projection {
            Projection::Perspective { fovy } => {
                let (b, h) = transform::window_from_fov(fovy, aspect, self.near)?;
                transform::perspective_course(b, h, self.near, self.far)
            }
            Projection::Orthographic { height } => {
                if !(height > 0.0 && height.is_finite()) {
                    return Err(TransformError::EmptyVolume("height"));
                }
                if self.near <= 0.0 {
                    return Err(TransformError::NearNotPositive(self.near));
                }
                if self.near >= self.far || !self.far.is_finite() {
                    return Err(TransformError::NearNotBeforeFar {
                        near: self.near,
                        far: self.far,
                    });
                }
                let b = height * aspect;
                transform::orthographic_course(
                    [-b / 2.0, b / 2.0],
                    [-height / 2.0, height / 2.0],
                    [-self.far, -self.near],
                )
            }
        }
    }
}
