//! Phong lighting, computed as an exam computes it by hand.
//!
//! `I = I_a + I_d + I_s`, per channel (`*` is the component-wise product):
//! `I_a = k_a * L_a`, `I_d = max(n̂·l̂, 0) · k_d * L_d`, `I_s = max(l̂·r̂_v, 0)^n · k_s * L_s` with
//! `r̂_v = 2(n̂·v̂)n̂ − v̂` the view vector reflected at the normal. `l̂` points from the surface
//! point P to the light, `v̂` from P to the viewer V. `l̂·r̂_v = r̂_l·v̂` with
//! `r̂_l = 2(n̂·l̂)n̂ − l̂`; the trace shows both forms. Blinn–Phong replaces `l̂·r̂_v` by `n̂·ĥ`
//! with the half vector `ĥ = (l̂ + v̂)/|l̂ + v̂|`.
//!
//! Settings: by default the specular term is dropped where `n̂·l̂ ≤ 0` (the light is behind the
//! surface); `|n̂·l̂| < 10⁻¹²` counts as 0. A spot light multiplies the diffuse and specular terms
//! (not the ambient one, which comes from no direction) by `f = (d̂₀·d̂)^e` when the angle between
//! its axis d̂₀ and the direction d̂ from the light to P is below the cut-off, else by 0. A point
//! within 10⁻⁹ degrees of the cone's edge counts as on it, hence outside. Several lights are
//! summed; each has its own `L_a`, `L_d`, `L_s`.
//!
//! [`phong`] traces the hand computation; [`lighting`] and [`shade`] compute the same intensity
//! without a trace, for the renderer.
//!
//! Files: this module holds the input, the settings and the errors; `lighting` the equations,
//! `trace` the traced hand computation, `presets` the lesson's inputs, `messages` the texts,
//! [`scene`] the 3D view (also at its old path `cg_core::phong_scene`).

mod lighting;
mod messages;
mod presets;
pub mod scene;
#[cfg(test)]
mod tests;
mod trace;

pub use lighting::{
    Incidence, SpotEval, cos_theta, half_vector, incidence, lighting, normalise, reflect, shade,
    spot,
};
pub use presets::presets;
pub use trace::{LightTrace, Phong, line, phong};

use crate::i18n::Message;
use glam::DVec3;
pub(crate) use messages::MESSAGES;
use serde::{Deserialize, Serialize};

/// A colour term: one number for grey, or an RGB triple.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Term {
    /// The same value in every channel.
    Grey(f64),
    /// Red, green, blue.
    Rgb([f64; 3]),
}

impl Term {
    /// The term as an RGB vector.
    pub fn rgb(self) -> DVec3 {
        match self {
            Term::Grey(g) => DVec3::splat(g),
            Term::Rgb(c) => DVec3::from_array(c),
        }
    }

    /// True for a grey term.
    pub fn is_grey(self) -> bool {
        matches!(self, Term::Grey(_))
    }

    fn values(self) -> Vec<f64> {
        match self {
            Term::Grey(g) => vec![g],
            Term::Rgb(c) => c.to_vec(),
        }
    }
}

/// The lighting model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Model {
    /// Phong: `cos α = l̂·r̂_v`.
    #[default]
    Phong,
    /// Blinn–Phong: `cos α = n̂·ĥ` with the half vector `ĥ`.
    BlinnPhong,
}

/// The material of the surface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// Ambient coefficient `k_a`.
    pub ambient: Term,
    /// Diffuse coefficient `k_d`.
    pub diffuse: Term,
    /// Specular coefficient `k_s`.
    pub specular: Term,
    /// Shininess (Phong exponent) `n ≥ 0`.
    pub shininess: f64,
}

impl Default for Material {
    fn default() -> Self {
        Self {
            ambient: Term::Grey(0.1),
            diffuse: Term::Grey(0.5),
            specular: Term::Grey(0.4),
            shininess: 2.0,
        }
    }
}

/// Where a light is and how it shines.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase")]
pub enum LightKind {
    /// A point light at `position`: `l = L − P`.
    Point {
        /// The light's position L.
        position: DVec3,
    },
    /// A directional light, infinitely far: `l` is the same at every point.
    Directional {
        /// The direction from the surface towards the light.
        direction: DVec3,
    },
    /// A spot light at `position` shining along `direction`.
    Spot {
        /// The light's position L.
        position: DVec3,
        /// The cone's axis d₀, from the light outwards.
        direction: DVec3,
        /// The spot exponent `e ≥ 0`.
        exponent: f64,
        /// The cut-off angle between the axis and the cone's edge, in degrees, in [0, 90].
        cutoff_deg: f64,
    },
}

/// One light source with its intensities.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Light {
    /// Kind and geometry.
    pub kind: LightKind,
    /// Ambient intensity `L_a`.
    pub ambient: Term,
    /// Diffuse intensity `L_d`.
    pub diffuse: Term,
    /// Specular intensity `L_s`.
    pub specular: Term,
}

impl Light {
    /// A white point light at `position`, all intensities 1.
    pub fn white_point(position: DVec3) -> Self {
        Self {
            kind: LightKind::Point { position },
            ambient: Term::Grey(1.0),
            diffuse: Term::Grey(1.0),
            specular: Term::Grey(1.0),
        }
    }
}

/// The model settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Settings {
    /// Phong or Blinn–Phong.
    pub model: Model,
    /// Drop the specular term where `n̂·l̂ ≤ 0` (default on).
    pub drop_specular_when_unlit: bool,
    /// A spot factor scales the whole light, the ambient term included (the course's
    /// convention); default off: only the diffuse and specular terms.
    pub spot_scales_ambient: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            model: Model::Phong,
            drop_specular_when_unlit: true,
            spot_scales_ambient: false,
        }
    }
}

fn yes() -> bool {
    true
}

/// The input of one hand computation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhongInput {
    /// The surface point P.
    pub point: DVec3,
    /// The surface normal n at P (need not be normalised).
    pub normal: DVec3,
    /// The viewer's position V.
    pub viewer: DVec3,
    /// The material.
    pub material: Material,
    /// The lights, summed.
    pub lights: Vec<Light>,
    /// Phong or Blinn–Phong.
    #[serde(default)]
    pub model: Model,
    /// Drop the specular term where `n̂·l̂ ≤ 0`.
    #[serde(default = "yes")]
    pub drop_specular_when_unlit: bool,
    /// A spot factor scales the ambient term too (the course's convention).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub spot_scales_ambient: bool,
}

impl PhongInput {
    /// The model settings of this input.
    pub fn settings(&self) -> Settings {
        Settings {
            model: self.model,
            drop_specular_when_unlit: self.drop_specular_when_unlit,
            spot_scales_ambient: self.spot_scales_ambient,
        }
    }
}

impl Default for PhongInput {
    /// The grey exam task of the presets.
    fn default() -> Self {
        Self {
            point: DVec3::ZERO,
            normal: DVec3::new(0.0, 0.0, 3.0),
            viewer: DVec3::new(0.0, 4.0, 3.0),
            material: Material::default(),
            lights: vec![Light::white_point(DVec3::new(3.0, 0.0, 4.0))],
            model: Model::Phong,
            drop_specular_when_unlit: true,
            spot_scales_ambient: false,
        }
    }
}

/// The most lights of one computation.
pub const MAX_LIGHTS: usize = 16;

/// The largest magnitude accepted for a coordinate, a coefficient or an intensity.
pub const MAX_MAGNITUDE: f64 = 1e15;

/// `|n̂·l̂|` below this counts as 0 (grazing light).
pub const GRAZING_EPS: f64 = 1e-12;

/// A point within this many degrees of a spot's cone edge counts as on the edge (outside).
pub const CUTOFF_EPS_DEG: f64 = 1e-9;

/// Why a computation is impossible.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PhongError {
    /// `n = 0`.
    #[error("the normal n is the zero vector and has no direction")]
    ZeroNormal,
    /// A point or spot light at P.
    #[error("light {light} sits at the point P itself: l = L − P is the zero vector")]
    LightAtPoint {
        /// The light's number, from 1.
        light: usize,
    },
    /// A directional light with direction 0.
    #[error("light {light}: the direction towards the light is the zero vector")]
    ZeroLightDirection {
        /// The light's number, from 1.
        light: usize,
    },
    /// A spot with axis 0.
    #[error("light {light}: the spot direction is the zero vector")]
    ZeroSpotDirection {
        /// The light's number, from 1.
        light: usize,
    },
    /// `V = P`.
    #[error("the viewer V sits at the point P itself: v = V − P is the zero vector")]
    ViewerAtPoint,
    /// `n < 0`.
    #[error("the shininess exponent n = {0} is negative; it must be at least 0")]
    NegativeShininess(f64),
    /// A spot exponent below 0.
    #[error("light {light}: the spot exponent {value} is negative; it must be at least 0")]
    NegativeSpotExponent {
        /// The light's number, from 1.
        light: usize,
        /// The exponent given.
        value: f64,
    },
    /// A cut-off outside [0°, 90°].
    #[error("light {light}: the spot cut-off {value}° is outside [0°, 90°]")]
    SpotCutoff {
        /// The light's number, from 1.
        light: usize,
        /// The cut-off given.
        value: f64,
    },
    /// NaN or an infinity.
    #[error("{what} is not a finite number")]
    NotFinite {
        /// Which input.
        what: String,
    },
    /// A magnitude above [`MAX_MAGNITUDE`].
    #[error("{what} = {value} is too large; magnitudes up to {MAX_MAGNITUDE:e} are accepted")]
    TooLarge {
        /// Which input.
        what: String,
        /// The value given.
        value: f64,
    },
    /// A negative coefficient or intensity.
    #[error("{what} = {value} is negative; coefficients and intensities must be at least 0")]
    NegativeTerm {
        /// Which input.
        what: String,
        /// The value given.
        value: f64,
    },
    /// No light at all.
    #[error("there is no light source; give at least one")]
    NoLight,
    /// More than [`MAX_LIGHTS`].
    #[error("{0} lights given; at most {MAX_LIGHTS} are accepted")]
    TooManyLights(usize),
}

impl crate::Explain for PhongError {
    /// The error as a catalogue message, in German with the course terms or in English (the
    /// English text is the `Display` text).
    fn message(&self) -> Message {
        let m = Message::new;
        match self {
            PhongError::ZeroNormal => m("phong.err.zero_normal"),
            PhongError::LightAtPoint { light } => {
                m("phong.err.light_at_point").arg("light", *light)
            }
            PhongError::ZeroLightDirection { light } => {
                m("phong.err.zero_light_direction").arg("light", *light)
            }
            PhongError::ZeroSpotDirection { light } => {
                m("phong.err.zero_spot_direction").arg("light", *light)
            }
            PhongError::ViewerAtPoint => m("phong.err.viewer_at_point"),
            PhongError::NegativeShininess(n) => {
                m("phong.err.negative_shininess").arg("n", n.to_string())
            }
            PhongError::NegativeSpotExponent { light, value } => {
                m("phong.err.negative_spot_exponent")
                    .arg("light", *light)
                    .arg("value", value.to_string())
            }
            PhongError::SpotCutoff { light, value } => m("phong.err.spot_cutoff")
                .arg("light", *light)
                .arg("value", value.to_string()),
            PhongError::NotFinite { what } => with_what(m("phong.err.not_finite"), what),
            PhongError::TooLarge { what, value } => with_what(m("phong.err.too_large"), what)
                .arg("value", value.to_string())
                .arg("max", format!("{MAX_MAGNITUDE:e}")),
            PhongError::NegativeTerm { what, value } => {
                with_what(m("phong.err.negative_term"), what).arg("value", value.to_string())
            }
            PhongError::NoLight => m("phong.err.no_light"),
            PhongError::TooManyLights(n) => m("phong.err.too_many_lights")
                .arg("n", *n)
                .arg("max", MAX_LIGHTS),
        }
    }
}

/// `message` with the input named in an error (`"L_a of light 2"`) as the phrase `{@what}`:
/// a catalogue key where the name has a German form, the symbol itself otherwise.
fn with_what(message: Message, what: &str) -> Message {
    let (name, light) = match what.split_once(" of light ") {
        Some((name, j)) => (name, j.parse::<i64>().ok()),
        None => (what, None),
    };
    let key = match (name, light) {
        ("n (shininess)", _) => "phong.what.shininess",
        ("direction", Some(_)) => "phong.what.direction",
        ("spot direction", Some(_)) => "phong.what.spot_direction",
        ("spot exponent", Some(_)) => "phong.what.spot_exponent",
        ("spot cut-off", Some(_)) => "phong.what.spot_cutoff",
        (_, Some(_)) => "phong.what.of_light",
        (_, None) => return message.arg("what", what),
    };
    let message = message.arg("what", key).arg("sym", name);
    match light {
        Some(j) => message.arg("j", j),
        None => message,
    }
}

/// The three terms of one light or of a sum of lights, each per channel.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Components {
    /// `I_a`.
    pub ambient: DVec3,
    /// `I_d`.
    pub diffuse: DVec3,
    /// `I_s`.
    pub specular: DVec3,
}

impl Components {
    /// `I_a + I_d + I_s`, unclamped.
    pub fn total(&self) -> DVec3 {
        self.ambient + self.diffuse + self.specular
    }

    /// The total clamped to [0, 1] per channel.
    pub fn clamped(&self) -> DVec3 {
        self.total().clamp(DVec3::ZERO, DVec3::ONE)
    }
}

impl std::ops::Add for Components {
    type Output = Components;
    fn add(self, rhs: Self) -> Self {
        Self {
            ambient: self.ambient + rhs.ambient,
            diffuse: self.diffuse + rhs.diffuse,
            specular: self.specular + rhs.specular,
        }
    }
}
