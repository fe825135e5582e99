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

use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use glam::DVec3;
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
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            model: Model::Phong,
            drop_specular_when_unlit: true,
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
}

impl PhongInput {
    /// The model settings of this input.
    pub fn settings(&self) -> Settings {
        Settings {
            model: self.model,
            drop_specular_when_unlit: self.drop_specular_when_unlit,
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

impl PhongError {
    /// The error as a catalogue message, in German with the course terms or in English (the
    /// English text is the `Display` text).
    pub fn message(&self) -> Message {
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

/// `v` normalised by a scaled length (no overflow or underflow in the squares): `(|v|, v̂)`,
/// or `None` for the zero vector or a vector that is not finite.
pub fn normalise(v: DVec3) -> Option<(f64, DVec3)> {
    let m = v.abs().max_element();
    if !(m > 0.0 && v.is_finite()) {
        return None;
    }
    let u = v / m;
    let len_u = u.length();
    let len = len_u * m;
    len.is_finite().then_some((len, u / len_u))
}

/// `2(n̂·v̂)n̂ − v̂`: `v̂` reflected at the unit normal `n̂` (both pointing away from the surface).
pub fn reflect(v_hat: DVec3, n_hat: DVec3) -> DVec3 {
    2.0 * n_hat.dot(v_hat) * n_hat - v_hat
}

/// `n̂·l̂`, with `|n̂·l̂| <` [`GRAZING_EPS`] set to exactly 0.
pub fn cos_theta(n_hat: DVec3, l_hat: DVec3) -> f64 {
    let c = n_hat.dot(l_hat);
    if c.abs() < GRAZING_EPS { 0.0 } else { c }
}

/// The half vector `(l̂ + v̂)/|l̂ + v̂|` with `|l̂ + v̂|`, or `None` when `l̂ = −v̂`.
pub fn half_vector(l_hat: DVec3, v_hat: DVec3) -> Option<(f64, DVec3)> {
    let s = l_hat + v_hat;
    if s.length() < 1e-12 {
        return None;
    }
    normalise(s)
}

/// A spot light evaluated at one point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpotEval {
    /// `d̂₀·d̂`.
    pub cos: f64,
    /// The angle between d̂₀ and d̂ in degrees.
    pub angle_deg: f64,
    /// True when the angle is below the cut-off.
    pub inside: bool,
    /// `(d̂₀·d̂)^e` inside, 0 outside.
    pub factor: f64,
}

/// The spot factor for the unit axis `d0_hat` and the unit direction `d_hat` from the light to
/// the point: `(d̂₀·d̂)^e` when `∠(d̂₀, d̂) < cutoff` (cut-off in [0°, 90°]), else 0.
pub fn spot(d0_hat: DVec3, d_hat: DVec3, exponent: f64, cutoff_deg: f64) -> SpotEval {
    let cos = d0_hat.dot(d_hat).clamp(-1.0, 1.0);
    let angle_deg = cos.acos().to_degrees();
    let inside = angle_deg < cutoff_deg - CUTOFF_EPS_DEG;
    // Inside a cone of at most 90° the cosine is positive; the max only guards the 90° edge.
    let factor = if inside {
        cos.max(0.0).powf(exponent)
    } else {
        0.0
    };
    SpotEval {
        cos,
        angle_deg,
        inside,
        factor,
    }
}

/// The light vector at a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Incidence {
    /// `l̂`, from the point towards the light.
    pub l_hat: DVec3,
    /// The spot factor (1 for point and directional lights).
    pub spot_factor: f64,
}

/// `l̂` and the spot factor of `light` at `p`, or `None` when the light sits at `p` or a
/// direction is zero.
pub fn incidence(light: &LightKind, p: DVec3) -> Option<Incidence> {
    match *light {
        LightKind::Point { position } => Some(Incidence {
            l_hat: normalise(position - p)?.1,
            spot_factor: 1.0,
        }),
        LightKind::Directional { direction } => Some(Incidence {
            l_hat: normalise(direction)?.1,
            spot_factor: 1.0,
        }),
        LightKind::Spot {
            position,
            direction,
            exponent,
            cutoff_deg,
        } => {
            let l_hat = normalise(position - p)?.1;
            let d0_hat = normalise(direction)?.1;
            Some(Incidence {
                l_hat,
                spot_factor: spot(d0_hat, -l_hat, exponent, cutoff_deg).factor,
            })
        }
    }
}

/// The intensity of one light for unit vectors `n̂`, `l̂`, `v̂` (all pointing away from the
/// surface), without a trace: the renderer's per-vertex or per-fragment lighting.
/// `spot_factor` scales the diffuse and specular terms (1 for non-spot lights).
pub fn lighting(
    n_hat: DVec3,
    l_hat: DVec3,
    v_hat: DVec3,
    material: &Material,
    light: &Light,
    spot_factor: f64,
    settings: Settings,
) -> Components {
    let cos_t = cos_theta(n_hat, l_hat);
    let ambient = material.ambient.rgb() * light.ambient.rgb();
    let diffuse = spot_factor * cos_t.max(0.0) * (material.diffuse.rgb() * light.diffuse.rgb());
    let specular = if settings.drop_specular_when_unlit && cos_t <= 0.0 {
        DVec3::ZERO
    } else {
        let cos_a = match settings.model {
            Model::Phong => Some(l_hat.dot(reflect(v_hat, n_hat))),
            Model::BlinnPhong => half_vector(l_hat, v_hat).map(|(_, h)| n_hat.dot(h)),
        };
        match cos_a {
            Some(c) => {
                spot_factor
                    * c.max(0.0).powf(material.shininess)
                    * (material.specular.rgb() * light.specular.rgb())
            }
            None => DVec3::ZERO,
        }
    };
    Components {
        ambient,
        diffuse,
        specular,
    }
}

/// The summed intensity of `lights` at `p` with normal `n` (need not be normalised) seen from
/// `viewer`, without a trace. `None` where a vector is zero or not finite (no direction).
/// Unlike [`phong`] it does not validate the material or the lights; do that once per scene.
pub fn shade(
    p: DVec3,
    n: DVec3,
    viewer: DVec3,
    material: &Material,
    lights: &[Light],
    settings: Settings,
) -> Option<Components> {
    let (_, n_hat) = normalise(n)?;
    let (_, v_hat) = normalise(viewer - p)?;
    let mut sum = Components::default();
    for light in lights {
        let inc = incidence(&light.kind, p)?;
        sum = sum
            + lighting(
                n_hat,
                inc.l_hat,
                v_hat,
                material,
                light,
                inc.spot_factor,
                settings,
            );
    }
    Some(sum)
}

/// One light of a traced computation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LightTrace {
    /// The light's position (point and spot lights).
    pub position: Option<DVec3>,
    /// `l` before normalising.
    pub l: DVec3,
    /// `|l|`.
    pub l_len: f64,
    /// `l̂`.
    pub l_hat: DVec3,
    /// The spot's unit axis d̂₀ and its evaluation (spot lights).
    pub spot: Option<(DVec3, SpotEval)>,
    /// The factor on the diffuse and specular terms (the spot factor, else 1).
    pub factor: f64,
    /// `cos Θ = n̂·l̂`.
    pub cos_theta: f64,
    /// `r̂_l = 2(n̂·l̂)n̂ − l̂`.
    pub r_l: DVec3,
    /// The half vector (Blinn–Phong; `None` when undefined or for Phong).
    pub h: Option<DVec3>,
    /// `cos α`: `l̂·r̂_v` (Phong) or `n̂·ĥ` (Blinn–Phong); `None` when ĥ is undefined.
    pub cos_alpha: Option<f64>,
    /// `max(cos α, 0)^n` as used (0 when dropped or undefined).
    pub power: f64,
    /// True when the specular term was dropped because `n̂·l̂ ≤ 0`.
    pub specular_dropped: bool,
    /// This light's terms.
    pub terms: Components,
}

/// A traced computation: the trace and every vector a canvas draws.
#[derive(Debug, Clone, PartialEq)]
pub struct Phong {
    /// The trace.
    pub trace: Trace,
    /// P.
    pub point: DVec3,
    /// V.
    pub viewer: DVec3,
    /// `|n|`.
    pub n_len: f64,
    /// `n̂`.
    pub n_hat: DVec3,
    /// `v = V − P`.
    pub v: DVec3,
    /// `|v|`.
    pub v_len: f64,
    /// `v̂`.
    pub v_hat: DVec3,
    /// `n̂·v̂`.
    pub n_dot_v: f64,
    /// `r̂_v = 2(n̂·v̂)n̂ − v̂`.
    pub r_v: DVec3,
    /// One entry per light.
    pub lights: Vec<LightTrace>,
    /// The sum over the lights.
    pub terms: Components,
    /// `I`, unclamped.
    pub total: DVec3,
    /// `I` clamped to [0, 1].
    pub clamped: DVec3,
}

/// Pseudocode line numbers.
mod line {
    pub const NORMAL: usize = 0;
    pub const LIGHT: usize = 1;
    pub const SPOT: usize = 2;
    pub const VIEWER: usize = 3;
    pub const REFLECT: usize = 4;
    pub const HALF: usize = 5;
    pub const COS_THETA: usize = 6;
    pub const COS_ALPHA: usize = 7;
    pub const OTHER_FORM: usize = 8;
    pub const POWER: usize = 9;
    pub const AMBIENT: usize = 10;
    pub const DIFFUSE: usize = 11;
    pub const SPECULAR: usize = 12;
    pub const SUM: usize = 13;
    pub const CLAMP: usize = 14;
    pub const COUNT: usize = 15;
}

fn check_vec(what: &str, v: DVec3) -> Result<(), PhongError> {
    for x in v.to_array() {
        check_num(what, x)?;
    }
    Ok(())
}

fn check_num(what: &str, x: f64) -> Result<(), PhongError> {
    if !x.is_finite() {
        return Err(PhongError::NotFinite { what: what.into() });
    }
    if x.abs() > MAX_MAGNITUDE {
        return Err(PhongError::TooLarge {
            what: what.into(),
            value: x,
        });
    }
    Ok(())
}

fn check_term(what: &str, t: Term) -> Result<(), PhongError> {
    for x in t.values() {
        check_num(what, x)?;
        if x < 0.0 {
            return Err(PhongError::NegativeTerm {
                what: what.into(),
                value: x,
            });
        }
    }
    Ok(())
}

fn validate(input: &PhongInput) -> Result<(), PhongError> {
    check_vec("P", input.point)?;
    check_vec("n", input.normal)?;
    check_vec("V", input.viewer)?;
    let m = &input.material;
    check_term("k_a", m.ambient)?;
    check_term("k_d", m.diffuse)?;
    check_term("k_s", m.specular)?;
    check_num("n (shininess)", m.shininess)?;
    if m.shininess < 0.0 {
        return Err(PhongError::NegativeShininess(m.shininess));
    }
    if input.lights.is_empty() {
        return Err(PhongError::NoLight);
    }
    if input.lights.len() > MAX_LIGHTS {
        return Err(PhongError::TooManyLights(input.lights.len()));
    }
    for (i, light) in input.lights.iter().enumerate() {
        let j = i + 1;
        check_term(&format!("L_a of light {j}"), light.ambient)?;
        check_term(&format!("L_d of light {j}"), light.diffuse)?;
        check_term(&format!("L_s of light {j}"), light.specular)?;
        match light.kind {
            LightKind::Point { position } => check_vec(&format!("L of light {j}"), position)?,
            LightKind::Directional { direction } => {
                check_vec(&format!("direction of light {j}"), direction)?;
            }
            LightKind::Spot {
                position,
                direction,
                exponent,
                cutoff_deg,
            } => {
                check_vec(&format!("L of light {j}"), position)?;
                check_vec(&format!("spot direction of light {j}"), direction)?;
                check_num(&format!("spot exponent of light {j}"), exponent)?;
                check_num(&format!("spot cut-off of light {j}"), cutoff_deg)?;
                if exponent < 0.0 {
                    return Err(PhongError::NegativeSpotExponent {
                        light: j,
                        value: exponent,
                    });
                }
                if !(0.0..=90.0).contains(&cutoff_deg) {
                    return Err(PhongError::SpotCutoff {
                        light: j,
                        value: cutoff_deg,
                    });
                }
            }
        }
    }
    Ok(())
}

fn vv(v: DVec3) -> Value {
    Value::tuple(v.to_array())
}

/// Builds the trace: the hand computation, one step per line a student writes.
struct Sheet {
    trace: Trace,
    grey: bool,
}

impl Sheet {
    /// A colour as a number when every term is grey, else as a triple.
    fn cv(&self, c: DVec3) -> Value {
        if self.grey { Value::Num(c.x) } else { vv(c) }
    }

    /// Pushes a step and its table rows `(quantity, formula, value)`.
    fn step(
        &mut self,
        line: usize,
        light: Option<usize>,
        message: Message,
        rows: Vec<(&str, &str, Value)>,
    ) -> usize {
        let mut step = Step::new(line, message);
        for (q, _, v) in &rows {
            step = step.var(q, v.clone());
        }
        if let Some(j) = light {
            step.data.insert("light".into(), serde_json::json!(j));
        }
        let first_row = self.trace.table.rows.len();
        if !rows.is_empty() {
            step = step.row(first_row);
        }
        let s = self.trace.push(step);
        for (q, f, v) in rows {
            self.trace.table.push(
                Some(s),
                vec![
                    light.map_or(Value::None, Value::from),
                    Value::from(q),
                    Value::from(f),
                    v,
                ],
            );
        }
        s
    }
}

/// The geometry of one light at P.
struct Geo {
    position: Option<DVec3>,
    l: DVec3,
    l_len: f64,
    l_hat: DVec3,
    spot: Option<(DVec3, SpotEval)>,
}

/// Computes the lighting at P and traces every step of the hand computation.
pub fn phong(input: &PhongInput) -> Result<Phong, PhongError> {
    validate(input)?;
    let p = input.point;
    let settings = input.settings();
    let mat = &input.material;
    let grey = [mat.ambient, mat.diffuse, mat.specular]
        .into_iter()
        .chain(
            input
                .lights
                .iter()
                .flat_map(|l| [l.ambient, l.diffuse, l.specular]),
        )
        .all(Term::is_grey);

    let table = Table::new(
        "trace",
        "phong.table",
        &[
            ("light", "phong.col.light"),
            ("quantity", "phong.col.quantity"),
            ("formula", "phong.col.formula"),
            ("value", "phong.col.value"),
        ],
    );
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut trace = Trace::new("phong", "phong.title", input_json, table);
    trace.pseudocode = (0..line::COUNT)
        .map(|i| format!("phong.code.{i}"))
        .collect();
    let mut sheet = Sheet { trace, grey };

    // n̂.
    let (n_len, n_hat) = normalise(input.normal).ok_or(PhongError::ZeroNormal)?;
    sheet.step(
        line::NORMAL,
        None,
        Message::new("phong.msg.normal")
            .arg("n", vv(input.normal))
            .arg("sq", n_len * n_len)
            .arg("len", n_len)
            .arg("n_hat", vv(n_hat)),
        vec![
            ("|n|", "√(n·n)", Value::from(n_len)),
            ("n̂", "n / |n|", vv(n_hat)),
        ],
    );

    // l̂ of each light, with its spot factor.
    let mut geos = Vec::with_capacity(input.lights.len());
    for (i, light) in input.lights.iter().enumerate() {
        let j = i + 1;
        let (position, l, key, formula) = match light.kind {
            LightKind::Point { position } => (
                Some(position),
                position - p,
                "phong.msg.light_point",
                "(L − P) / |L − P|",
            ),
            LightKind::Spot { position, .. } => (
                Some(position),
                position - p,
                "phong.msg.light_spot",
                "(L − P) / |L − P|",
            ),
            LightKind::Directional { direction } => {
                (None, direction, "phong.msg.light_dir", "l / |l|")
            }
        };
        let (l_len, l_hat) = normalise(l).ok_or(match light.kind {
            LightKind::Directional { .. } => PhongError::ZeroLightDirection { light: j },
            _ => PhongError::LightAtPoint { light: j },
        })?;
        let mut msg = Message::new(key)
            .arg("j", j)
            .arg("p", vv(p))
            .arg("l", vv(l))
            .arg("sq", l_len * l_len)
            .arg("len", l_len)
            .arg("l_hat", vv(l_hat));
        if let Some(pos) = position {
            msg = msg.arg("pos", vv(pos));
        }
        sheet.step(
            line::LIGHT,
            Some(j),
            msg,
            vec![
                ("l", "L − P", vv(l)),
                ("|l|", "√(l·l)", Value::from(l_len)),
                ("l̂", formula, vv(l_hat)),
            ],
        );
        let spot_eval = if let LightKind::Spot {
            direction,
            exponent,
            cutoff_deg,
            ..
        } = light.kind
        {
            let (d0_len, d0_hat) =
                normalise(direction).ok_or(PhongError::ZeroSpotDirection { light: j })?;
            let d_hat = -l_hat;
            let s = spot(d0_hat, d_hat, exponent, cutoff_deg);
            let key = if s.inside {
                "phong.msg.spot_inside"
            } else {
                "phong.msg.spot_outside"
            };
            sheet.step(
                line::SPOT,
                Some(j),
                Message::new(key)
                    .arg("j", j)
                    .arg("d_hat", vv(d_hat))
                    .arg("d0", vv(direction))
                    .arg("d0_len", d0_len)
                    .arg("d0_hat", vv(d0_hat))
                    .arg("cos", s.cos)
                    .arg("angle", s.angle_deg)
                    .arg("cutoff", cutoff_deg)
                    .arg("e", exponent)
                    .arg("f", s.factor),
                vec![
                    ("d̂", "−l̂", vv(d_hat)),
                    ("d̂₀", "d₀ / |d₀|", vv(d0_hat)),
                    ("d̂₀·d̂", "d̂₀·d̂", Value::from(s.cos)),
                    ("∠(d̂₀, d̂)", "acos(d̂₀·d̂)", Value::from(s.angle_deg)),
                    (
                        "f",
                        if s.inside { "(d̂₀·d̂)^e" } else { "0" },
                        Value::from(s.factor),
                    ),
                ],
            );
            Some((d0_hat, s))
        } else {
            None
        };
        geos.push(Geo {
            position,
            l,
            l_len,
            l_hat,
            spot: spot_eval,
        });
    }

    // v̂.
    let v = input.viewer - p;
    let (v_len, v_hat) = normalise(v).ok_or(PhongError::ViewerAtPoint)?;
    sheet.step(
        line::VIEWER,
        None,
        Message::new("phong.msg.viewer")
            .arg("pos", vv(input.viewer))
            .arg("p", vv(p))
            .arg("v", vv(v))
            .arg("sq", v_len * v_len)
            .arg("len", v_len)
            .arg("v_hat", vv(v_hat)),
        vec![
            ("v", "V − P", vv(v)),
            ("|v|", "√(v·v)", Value::from(v_len)),
            ("v̂", "(V − P) / |V − P|", vv(v_hat)),
        ],
    );

    // r̂_v (Phong only needs it, but the canvas draws it for both).
    let n_dot_v = n_hat.dot(v_hat);
    let r_v = reflect(v_hat, n_hat);
    if settings.model == Model::Phong {
        sheet.step(
            line::REFLECT,
            None,
            Message::new("phong.msg.reflect")
                .arg("ndotv", n_dot_v)
                .arg("n_hat", vv(n_hat))
                .arg("v_hat", vv(v_hat))
                .arg("r", vv(r_v)),
            vec![
                ("n̂·v̂", "n̂·v̂", Value::from(n_dot_v)),
                ("r̂_v", "2(n̂·v̂)n̂ − v̂", vv(r_v)),
            ],
        );
    }

    let mut lights = Vec::with_capacity(geos.len());
    let mut sum = Components::default();
    for (i, (geo, light)) in geos.into_iter().zip(&input.lights).enumerate() {
        let j = i + 1;
        let l_hat = geo.l_hat;
        let factor = geo.spot.map_or(1.0, |(_, s)| s.factor);

        let h = if settings.model == Model::BlinnPhong {
            if let Some((len, h)) = half_vector(l_hat, v_hat) {
                sheet.step(
                    line::HALF,
                    Some(j),
                    Message::new("phong.msg.half")
                        .arg("j", j)
                        .arg("sum", vv(l_hat + v_hat))
                        .arg("len", len)
                        .arg("h", vv(h)),
                    vec![
                        ("l̂ + v̂", "l̂ + v̂", vv(l_hat + v_hat)),
                        ("ĥ", "(l̂ + v̂) / |l̂ + v̂|", vv(h)),
                    ],
                );
                Some(h)
            } else {
                sheet.step(
                    line::HALF,
                    Some(j),
                    Message::new("phong.msg.half_undefined").arg("j", j),
                    vec![("ĥ", "(l̂ + v̂) / |l̂ + v̂|", Value::None)],
                );
                None
            }
        } else {
            None
        };

        // cos Θ.
        let cos_t = cos_theta(n_hat, l_hat);
        let max_t = cos_t.max(0.0);
        sheet.step(
            line::COS_THETA,
            Some(j),
            Message::new(if cos_t > 0.0 {
                "phong.msg.cos_theta"
            } else {
                "phong.msg.cos_theta_back"
            })
            .arg("j", j)
            .arg("n_hat", vv(n_hat))
            .arg("l_hat", vv(l_hat))
            .arg("cos", cos_t)
            .arg("max", max_t),
            vec![
                ("cos Θ", "n̂·l̂", Value::from(cos_t)),
                ("max(cos Θ, 0)", "max(n̂·l̂, 0)", Value::from(max_t)),
            ],
        );

        // cos α, both forms for Phong.
        let r_l = reflect(l_hat, n_hat);
        let cos_a = match settings.model {
            Model::Phong => {
                let c = l_hat.dot(r_v);
                sheet.step(
                    line::COS_ALPHA,
                    Some(j),
                    Message::new("phong.msg.cos_alpha")
                        .arg("j", j)
                        .arg("l_hat", vv(l_hat))
                        .arg("r", vv(r_v))
                        .arg("cos", c),
                    vec![("cos α", "l̂·r̂_v", Value::from(c))],
                );
                let c2 = r_l.dot(v_hat);
                sheet.step(
                    line::OTHER_FORM,
                    Some(j),
                    Message::new("phong.msg.other_form")
                        .arg("j", j)
                        .arg("ndotl", n_hat.dot(l_hat))
                        .arg("n_hat", vv(n_hat))
                        .arg("l_hat", vv(l_hat))
                        .arg("v_hat", vv(v_hat))
                        .arg("r_l", vv(r_l))
                        .arg("cos2", c2)
                        .arg("cos", c),
                    vec![
                        ("r̂_l", "2(n̂·l̂)n̂ − l̂", vv(r_l)),
                        ("r̂_l·v̂", "r̂_l·v̂ = l̂·r̂_v", Value::from(c2)),
                    ],
                );
                Some(c)
            }
            Model::BlinnPhong => h.map(|h| {
                let c = n_hat.dot(h);
                sheet.step(
                    line::COS_ALPHA,
                    Some(j),
                    Message::new("phong.msg.cos_alpha_blinn")
                        .arg("j", j)
                        .arg("n_hat", vv(n_hat))
                        .arg("h", vv(h))
                        .arg("cos", c),
                    vec![("cos α", "n̂·ĥ", Value::from(c))],
                );
                c
            }),
        };

        // The power, or the dropped term.
        let n_exp = mat.shininess;
        let would_be = cos_a.map_or(0.0, |c| c.max(0.0).powf(n_exp));
        let dropped = settings.drop_specular_when_unlit && cos_t <= 0.0;
        let power = if dropped { 0.0 } else { would_be };
        if let Some(c) = cos_a {
            let (key, formula) = if dropped {
                ("phong.msg.power_dropped", "0  (n̂·l̂ ≤ 0)")
            } else {
                ("phong.msg.power", "max(cos α, 0)^n")
            };
            sheet.step(
                line::POWER,
                Some(j),
                Message::new(key)
                    .arg("j", j)
                    .arg("cos", c)
                    .arg("max", c.max(0.0))
                    .arg("n", n_exp)
                    .arg("ndotl", cos_t)
                    .arg("power", would_be),
                vec![
                    ("max(cos α, 0)", "max(cos α, 0)", Value::from(c.max(0.0))),
                    ("max(cos α, 0)^n", formula, Value::from(power)),
                ],
            );
        }

        // The three products.
        let ka = mat.ambient.rgb();
        let la = light.ambient.rgb();
        let ia = ka * la;
        sheet.step(
            line::AMBIENT,
            Some(j),
            Message::new("phong.msg.ambient")
                .arg("j", j)
                .arg("ka", sheet.cv(ka))
                .arg("la", sheet.cv(la))
                .arg("ia", sheet.cv(ia)),
            vec![("I_a", "k_a * L_a", sheet.cv(ia))],
        );
        let kd = mat.diffuse.rgb();
        let ld = light.diffuse.rgb();
        let kdld = kd * ld;
        let id = factor * max_t * kdld;
        let spot_light = geo.spot.is_some();
        sheet.step(
            line::DIFFUSE,
            Some(j),
            Message::new(if spot_light {
                "phong.msg.diffuse_spot"
            } else {
                "phong.msg.diffuse"
            })
            .arg("j", j)
            .arg("f", factor)
            .arg("max", max_t)
            .arg("kd", sheet.cv(kd))
            .arg("ld", sheet.cv(ld))
            .arg("kdld", sheet.cv(kdld))
            .arg("id", sheet.cv(id)),
            vec![
                ("k_d * L_d", "k_d * L_d", sheet.cv(kdld)),
                (
                    "I_d",
                    if spot_light {
                        "f · max(cos Θ, 0) · k_d * L_d"
                    } else {
                        "max(cos Θ, 0) · k_d * L_d"
                    },
                    sheet.cv(id),
                ),
            ],
        );
        let ks = mat.specular.rgb();
        let ls = light.specular.rgb();
        let ksls = ks * ls;
        let is = factor * power * ksls;
        sheet.step(
            line::SPECULAR,
            Some(j),
            Message::new(if spot_light {
                "phong.msg.specular_spot"
            } else {
                "phong.msg.specular"
            })
            .arg("j", j)
            .arg("f", factor)
            .arg("power", power)
            .arg("ks", sheet.cv(ks))
            .arg("ls", sheet.cv(ls))
            .arg("ksls", sheet.cv(ksls))
            .arg("is", sheet.cv(is)),
            vec![
                ("k_s * L_s", "k_s * L_s", sheet.cv(ksls)),
                (
                    "I_s",
                    if spot_light {
                        "f · max(cos α, 0)^n · k_s * L_s"
                    } else {
                        "max(cos α, 0)^n · k_s * L_s"
                    },
                    sheet.cv(is),
                ),
            ],
        );
        let terms = Components {
            ambient: ia,
            diffuse: id,
            specular: is,
        };
        sum = sum + terms;
        lights.push(LightTrace {
            position: geo.position,
            l: geo.l,
            l_len: geo.l_len,
            l_hat,
            spot: geo.spot,
            factor,
            cos_theta: cos_t,
            r_l,
            h,
            cos_alpha: cos_a,
            power,
            specular_dropped: dropped && cos_a.is_some(),
            terms,
        });
    }

    // The sum and the clamp.
    let total = sum.total();
    let clamped = sum.clamped();
    let several = input.lights.len() > 1;
    sheet.step(
        line::SUM,
        None,
        Message::new(if several {
            "phong.msg.sum_lights"
        } else {
            "phong.msg.sum"
        })
        .arg("count", input.lights.len())
        .arg("ia", sheet.cv(sum.ambient))
        .arg("id", sheet.cv(sum.diffuse))
        .arg("is", sheet.cv(sum.specular))
        .arg("total", sheet.cv(total)),
        vec![(
            "I",
            if several {
                "Σ (I_a + I_d + I_s)"
            } else {
                "I_a + I_d + I_s"
            },
            sheet.cv(total),
        )],
    );
    let changed = total != clamped;
    sheet.step(
        line::CLAMP,
        None,
        Message::new(if changed {
            "phong.msg.clamp"
        } else {
            "phong.msg.clamp_none"
        })
        .arg("total", sheet.cv(total))
        .arg("clamped", sheet.cv(clamped)),
        vec![("I'", "clamp(I, 0, 1)", sheet.cv(clamped))],
    );

    // Summary and notices.
    let mut trace = sheet.trace;
    trace.summary.push(
        Message::new("phong.sum.total")
            .arg("total", if grey { Value::Num(total.x) } else { vv(total) })
            .arg(
                "clamped",
                if grey {
                    Value::Num(clamped.x)
                } else {
                    vv(clamped)
                },
            ),
    );
    if settings.model == Model::BlinnPhong {
        trace.summary.push(Message::new("phong.sum.blinn"));
    }
    if n_dot_v < 0.0 {
        trace
            .summary
            .push(Message::new("phong.sum.viewer_behind").arg("ndotv", n_dot_v));
    }
    for (i, lt) in lights.iter().enumerate() {
        let j = i + 1;
        if lt.specular_dropped {
            trace
                .summary
                .push(Message::new("phong.sum.dropped").arg("j", j));
        } else if lt.cos_theta <= 0.0 && lt.power > 0.0 {
            trace
                .summary
                .push(Message::new("phong.sum.kept_back").arg("j", j));
        }
        if lt.spot.is_some_and(|(_, s)| !s.inside) {
            trace
                .summary
                .push(Message::new("phong.sum.spot_outside").arg("j", j));
        }
        if lt.h.is_none() && settings.model == Model::BlinnPhong {
            trace
                .summary
                .push(Message::new("phong.sum.half_undefined").arg("j", j));
        }
    }
    if mat.shininess == 0.0 {
        trace.summary.push(Message::new("phong.sum.zero_exponent"));
    }
    if changed {
        trace.summary.push(Message::new("phong.sum.clamped"));
    }
    let arr = |v: DVec3| v.to_array();
    trace.result = serde_json::json!({
        "ambient": arr(sum.ambient),
        "diffuse": arr(sum.diffuse),
        "specular": arr(sum.specular),
        "total": arr(total),
        "clamped": arr(clamped),
        "n": arr(n_hat),
        "l": arr(lights.first().map_or(DVec3::ZERO, |l| l.l_hat)),
        "v": arr(v_hat),
        "r": arr(r_v),
        "model": settings.model,
        "lights": lights.iter().map(|lt| serde_json::json!({
            "l": arr(lt.l_hat),
            "r_l": arr(lt.r_l),
            "h": lt.h.map(arr),
            "cos_theta": lt.cos_theta,
            "cos_alpha": lt.cos_alpha,
            "power": lt.power,
            "spot_factor": lt.spot.map(|(_, s)| s.factor),
            "specular_dropped": lt.specular_dropped,
            "ambient": arr(lt.terms.ambient),
            "diffuse": arr(lt.terms.diffuse),
            "specular": arr(lt.terms.specular),
        })).collect::<Vec<_>>(),
    });
    Ok(Phong {
        trace,
        point: p,
        viewer: input.viewer,
        n_len,
        n_hat,
        v,
        v_len,
        v_hat,
        n_dot_v,
        r_v,
        lights,
        terms: sum,
        total,
        clamped,
    })
}

/// Named example inputs (message key, input): typical exam tasks with small integer vectors
/// and the edge cases. Shared by the app and the lessons.
pub fn presets() -> Vec<(&'static str, PhongInput)> {
    let v = DVec3::new;
    let grey = PhongInput::default();
    let white = |kind| Light {
        kind,
        ambient: Term::Grey(1.0),
        diffuse: Term::Grey(1.0),
        specular: Term::Grey(1.0),
    };
    vec![
        ("phong.preset.exam_grey", grey.clone()),
        (
            "phong.preset.exam_rgb",
            PhongInput {
                point: DVec3::ZERO,
                normal: v(1.0, 2.0, 2.0),
                viewer: v(0.0, 0.0, 3.0),
                material: Material {
                    ambient: Term::Grey(0.1),
                    diffuse: Term::Rgb([0.9, 0.45, 0.27]),
                    specular: Term::Grey(0.5),
                    shininess: 3.0,
                },
                lights: vec![Light {
                    kind: LightKind::Point {
                        position: v(2.0, 1.0, 2.0),
                    },
                    ambient: Term::Grey(1.0),
                    diffuse: Term::Rgb([1.0, 1.0, 0.5]),
                    specular: Term::Grey(1.0),
                }],
                ..grey.clone()
            },
        ),
        (
            "phong.preset.mirror",
            PhongInput {
                viewer: v(-3.0, 0.0, 4.0),
                ..grey.clone()
            },
        ),
        (
            "phong.preset.sharp",
            PhongInput {
                viewer: v(-3.0, 0.0, 4.0),
                material: Material {
                    shininess: 50.0,
                    ..Material::default()
                },
                ..grey.clone()
            },
        ),
        (
            "phong.preset.light_behind",
            PhongInput {
                normal: v(0.0, 0.0, 1.0),
                viewer: v(4.0, 0.0, 3.0),
                lights: vec![Light::white_point(v(-24.0, 0.0, -7.0))],
                ..grey.clone()
            },
        ),
        (
            "phong.preset.spot",
            PhongInput {
                point: v(3.0, 0.0, 0.0),
                normal: v(0.0, 0.0, 1.0),
                viewer: v(3.0, 0.0, 5.0),
                lights: vec![white(LightKind::Spot {
                    position: v(0.0, 0.0, 4.0),
                    direction: v(0.0, 0.0, -2.0),
                    exponent: 2.0,
                    cutoff_deg: 45.0,
                })],
                ..grey.clone()
            },
        ),
        (
            "phong.preset.spot_outside",
            PhongInput {
                point: v(3.0, 0.0, 0.0),
                normal: v(0.0, 0.0, 1.0),
                viewer: v(3.0, 0.0, 5.0),
                lights: vec![white(LightKind::Spot {
                    position: v(0.0, 0.0, 4.0),
                    direction: v(0.0, 0.0, -2.0),
                    exponent: 2.0,
                    cutoff_deg: 30.0,
                })],
                ..grey.clone()
            },
        ),
        (
            "phong.preset.directional",
            PhongInput {
                lights: vec![white(LightKind::Directional {
                    direction: v(0.0, 0.0, 1.0),
                })],
                ..grey.clone()
            },
        ),
        (
            "phong.preset.two_lights",
            PhongInput {
                lights: vec![
                    Light::white_point(v(3.0, 0.0, 4.0)),
                    white(LightKind::Directional {
                        direction: v(0.0, 0.0, 1.0),
                    }),
                ],
                ..grey.clone()
            },
        ),
        (
            "phong.preset.blinn",
            PhongInput {
                model: Model::BlinnPhong,
                ..grey.clone()
            },
        ),
        (
            "phong.preset.viewer_behind",
            PhongInput {
                viewer: v(0.0, 4.0, -3.0),
                ..grey
            },
        ),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    // Errors (the English text is the `Display` text).
    e(
        "phong.err.zero_normal",
        "the normal n is the zero vector and has no direction",
        "die Normale n ist der Nullvektor und hat keine Richtung",
    ),
    e(
        "phong.err.light_at_point",
        "light {light} sits at the point P itself: l = L − P is the zero vector",
        "Lichtquelle {light} liegt im Punkt P selbst: l = L − P ist der Nullvektor",
    ),
    e(
        "phong.err.zero_light_direction",
        "light {light}: the direction towards the light is the zero vector",
        "Lichtquelle {light}: die Richtung zum Licht ist der Nullvektor",
    ),
    e(
        "phong.err.zero_spot_direction",
        "light {light}: the spot direction is the zero vector",
        "Lichtquelle {light}: die Spotrichtung ist der Nullvektor",
    ),
    e(
        "phong.err.viewer_at_point",
        "the viewer V sits at the point P itself: v = V − P is the zero vector",
        "der Beobachterpunkt V liegt im Punkt P selbst: v = V − P ist der Nullvektor",
    ),
    e(
        "phong.err.negative_shininess",
        "the shininess exponent n = {n} is negative; it must be at least 0",
        "der Reflexionsexponent n = {n} ist negativ; er muss mindestens 0 sein",
    ),
    e(
        "phong.err.negative_spot_exponent",
        "light {light}: the spot exponent {value} is negative; it must be at least 0",
        "Lichtquelle {light}: der Spot-Exponent {value} ist negativ; er muss mindestens 0 sein",
    ),
    e(
        "phong.err.spot_cutoff",
        "light {light}: the spot cut-off {value}° is outside [0°, 90°]",
        "Lichtquelle {light}: der Grenzwinkel {value}° liegt nicht in [0°, 90°]",
    ),
    e(
        "phong.err.not_finite",
        "{@what} is not a finite number",
        "{@what} ist keine endliche Zahl",
    ),
    e(
        "phong.err.too_large",
        "{@what} = {value} is too large; magnitudes up to {max} are accepted",
        "{@what} = {value} ist zu groß; Beträge bis {max} sind erlaubt",
    ),
    e(
        "phong.err.negative_term",
        "{@what} = {value} is negative; coefficients and intensities must be at least 0",
        "{@what} = {value} ist negativ; Reflexionsfaktoren und Intensitäten müssen mindestens 0 sein",
    ),
    e(
        "phong.err.no_light",
        "there is no light source; give at least one",
        "es gibt keine Lichtquelle; mindestens eine ist nötig",
    ),
    e(
        "phong.err.too_many_lights",
        "{n} lights given; at most {max} are accepted",
        "{n} Lichtquellen angegeben; höchstens {max} sind erlaubt",
    ),
    e(
        "phong.what.shininess",
        "n (shininess)",
        "n (Reflexionsexponent)",
    ),
    e(
        "phong.what.direction",
        "direction of light {j}",
        "die Richtung von Lichtquelle {j}",
    ),
    e(
        "phong.what.spot_direction",
        "spot direction of light {j}",
        "die Spotrichtung von Lichtquelle {j}",
    ),
    e(
        "phong.what.spot_exponent",
        "spot exponent of light {j}",
        "der Spot-Exponent von Lichtquelle {j}",
    ),
    e(
        "phong.what.spot_cutoff",
        "spot cut-off of light {j}",
        "der Grenzwinkel von Lichtquelle {j}",
    ),
    e(
        "phong.what.of_light",
        "{sym} of light {j}",
        "{sym} von Lichtquelle {j}",
    ),
    e(
        "phong.title",
        "Phong lighting (hand computation)",
        "Phong-Beleuchtung (Handrechnung)",
    ),
    e("phong.table", "Hand computation", "Handrechnung"),
    e("phong.col.light", "light", "Licht"),
    e("phong.col.quantity", "quantity", "Größe"),
    e("phong.col.formula", "formula", "Formel"),
    e("phong.col.value", "value", "Wert"),
    e("phong.code.0", "n̂ ← n / |n|", "n̂ ← n / |n|"),
    e(
        "phong.code.1",
        "for each light: l ← L − P (directional: the given direction);  l̂ ← l / |l|",
        "für jede Lichtquelle: l ← L − P (Richtungslicht: die gegebene Richtung);  l̂ ← l / |l|",
    ),
    e(
        "phong.code.2",
        "    spot: d̂ ← −l̂;  f ← (d̂₀·d̂)^e if ∠(d̂₀, d̂) < cut-off, else 0",
        "    Spot: d̂ ← −l̂;  f ← (d̂₀·d̂)^e falls ∠(d̂₀, d̂) < Grenzwinkel, sonst 0",
    ),
    e(
        "phong.code.3",
        "v ← V − P;  v̂ ← v / |v|",
        "v ← V − P;  v̂ ← v / |v|",
    ),
    e(
        "phong.code.4",
        "r̂_v ← 2(n̂·v̂)n̂ − v̂    (Phong)",
        "r̂_v ← 2(n̂·v̂)n̂ − v̂    (Phong)",
    ),
    e(
        "phong.code.5",
        "for each light:  ĥ ← (l̂ + v̂) / |l̂ + v̂|    (Blinn–Phong)",
        "für jede Lichtquelle:  ĥ ← (l̂ + v̂) / |l̂ + v̂|    (Blinn–Phong)",
    ),
    e(
        "phong.code.6",
        "for each light:  cos Θ ← n̂·l̂;  max(cos Θ, 0)",
        "für jede Lichtquelle:  cos Θ ← n̂·l̂;  max(cos Θ, 0)",
    ),
    e(
        "phong.code.7",
        "    cos α ← l̂·r̂_v    (Blinn–Phong: cos α ← n̂·ĥ)",
        "    cos α ← l̂·r̂_v    (Blinn–Phong: cos α ← n̂·ĥ)",
    ),
    e(
        "phong.code.8",
        "    other form: r̂_l ← 2(n̂·l̂)n̂ − l̂;  r̂_l·v̂ = l̂·r̂_v",
        "    andere Form: r̂_l ← 2(n̂·l̂)n̂ − l̂;  r̂_l·v̂ = l̂·r̂_v",
    ),
    e(
        "phong.code.9",
        "    if n̂·l̂ ≤ 0: specular factor ← 0, else max(cos α, 0)^n",
        "    falls n̂·l̂ ≤ 0: Glanzfaktor ← 0, sonst max(cos α, 0)^n",
    ),
    e(
        "phong.code.10",
        "    I_a ← k_a * L_a",
        "    I_a ← k_a * L_a",
    ),
    e(
        "phong.code.11",
        "    I_d ← f · max(cos Θ, 0) · k_d * L_d    (f = 1 unless a spot)",
        "    I_d ← f · max(cos Θ, 0) · k_d * L_d    (f = 1 außer beim Spot)",
    ),
    e(
        "phong.code.12",
        "    I_s ← f · max(cos α, 0)^n · k_s * L_s",
        "    I_s ← f · max(cos α, 0)^n · k_s * L_s",
    ),
    e(
        "phong.code.13",
        "I ← Σ over the lights (I_a + I_d + I_s)",
        "I ← Σ über die Lichtquellen (I_a + I_d + I_s)",
    ),
    e(
        "phong.code.14",
        "I' ← clamp(I, 0, 1) per channel",
        "I' ← I auf [0, 1] begrenzen, je Kanal",
    ),
    e(
        "phong.msg.normal",
        "Normalise the normal: |n| = √(n·n) = √{sq} = {len}; n̂ = {n} / {len} = {n_hat}.",
        "Normale normieren: |n| = √(n·n) = √{sq} = {len}; n̂ = {n} / {len} = {n_hat}.",
    ),
    e(
        "phong.msg.light_point",
        "Light {j} (point light at L = {pos}): l = L − P = {pos} − {p} = {l}; |l| = √{sq} = {len}; l̂ = {l_hat}.",
        "Lichtquelle {j} (Punktlicht in L = {pos}): l = L − P = {pos} − {p} = {l}; |l| = √{sq} = {len}; l̂ = {l_hat}.",
    ),
    e(
        "phong.msg.light_spot",
        "Light {j} (spot light at L = {pos}): l = L − P = {pos} − {p} = {l}; |l| = √{sq} = {len}; l̂ = {l_hat}.",
        "Lichtquelle {j} (Spotlicht in L = {pos}): l = L − P = {pos} − {p} = {l}; |l| = √{sq} = {len}; l̂ = {l_hat}.",
    ),
    e(
        "phong.msg.light_dir",
        "Light {j} (directional light): l = {l} points towards the light, the same at every point; |l| = √{sq} = {len}; l̂ = {l_hat}.",
        "Lichtquelle {j} (Richtungslicht): l = {l} zeigt zum Licht, an jedem Punkt gleich; |l| = √{sq} = {len}; l̂ = {l_hat}.",
    ),
    e(
        "phong.msg.spot_inside",
        "Spot {j}: d̂ = −l̂ = {d_hat} (from the light to P); d̂₀ = {d0} / {d0_len} = {d0_hat}; d̂₀·d̂ = {cos}, angle {angle}° < cut-off {cutoff}°: inside the cone, f = {cos}^{e} = {f}.",
        "Spot {j}: d̂ = −l̂ = {d_hat} (vom Licht zu P); d̂₀ = {d0} / {d0_len} = {d0_hat}; d̂₀·d̂ = {cos}, Winkel {angle}° < Grenzwinkel {cutoff}°: im Lichtkegel, f = {cos}^{e} = {f}.",
    ),
    e(
        "phong.msg.spot_outside",
        "Spot {j}: d̂ = −l̂ = {d_hat} (from the light to P); d̂₀ = {d0} / {d0_len} = {d0_hat}; d̂₀·d̂ = {cos}, angle {angle}° ≥ cut-off {cutoff}°: outside the cone, f = {f}: no diffuse or specular light from this spot.",
        "Spot {j}: d̂ = −l̂ = {d_hat} (vom Licht zu P); d̂₀ = {d0} / {d0_len} = {d0_hat}; d̂₀·d̂ = {cos}, Winkel {angle}° ≥ Grenzwinkel {cutoff}°: außerhalb des Lichtkegels, f = {f}: kein diffuses und kein spiegelndes Licht von diesem Spot.",
    ),
    e(
        "phong.msg.viewer",
        "Viewer: v = V − P = {pos} − {p} = {v}; |v| = √{sq} = {len}; v̂ = {v_hat}.",
        "Betrachter: v = V − P = {pos} − {p} = {v}; |v| = √{sq} = {len}; v̂ = {v_hat}.",
    ),
    e(
        "phong.msg.reflect",
        "Reflect v̂ at n̂: n̂·v̂ = {ndotv}; r̂_v = 2(n̂·v̂)n̂ − v̂ = 2·{ndotv}·{n_hat} − {v_hat} = {r}.",
        "v̂ an n̂ spiegeln: n̂·v̂ = {ndotv}; r̂_v = 2(n̂·v̂)n̂ − v̂ = 2·{ndotv}·{n_hat} − {v_hat} = {r}.",
    ),
    e(
        "phong.msg.half",
        "Light {j}, half vector: l̂ + v̂ = {sum}; |l̂ + v̂| = {len}; ĥ = {h}.",
        "Lichtquelle {j}, Halbvektor: l̂ + v̂ = {sum}; |l̂ + v̂| = {len}; ĥ = {h}.",
    ),
    e(
        "phong.msg.half_undefined",
        "Light {j}: l̂ = −v̂, so l̂ + v̂ = 0 and the half vector is undefined; the specular term is 0.",
        "Lichtquelle {j}: l̂ = −v̂, also l̂ + v̂ = 0 und der Halbvektor ist nicht definiert; der spiegelnde Anteil ist 0.",
    ),
    e(
        "phong.msg.cos_theta",
        "Light {j}: cos Θ = n̂·l̂ = {n_hat}·{l_hat} = {cos}; max(cos Θ, 0) = {max}.",
        "Lichtquelle {j}: cos Θ = n̂·l̂ = {n_hat}·{l_hat} = {cos}; max(cos Θ, 0) = {max}.",
    ),
    e(
        "phong.msg.cos_theta_back",
        "Light {j}: cos Θ = n̂·l̂ = {n_hat}·{l_hat} = {cos} ≤ 0: the light is behind the surface or grazes it; max(cos Θ, 0) = {max}, no diffuse light.",
        "Lichtquelle {j}: cos Θ = n̂·l̂ = {n_hat}·{l_hat} = {cos} ≤ 0: das Licht liegt hinter der Fläche oder streift sie; max(cos Θ, 0) = {max}, kein diffuses Licht.",
    ),
    e(
        "phong.msg.cos_alpha",
        "Light {j}: cos α = l̂·r̂_v = {l_hat}·{r} = {cos}.",
        "Lichtquelle {j}: cos α = l̂·r̂_v = {l_hat}·{r} = {cos}.",
    ),
    e(
        "phong.msg.cos_alpha_blinn",
        "Light {j}: cos α = n̂·ĥ = {n_hat}·{h} = {cos}.",
        "Lichtquelle {j}: cos α = n̂·ĥ = {n_hat}·{h} = {cos}.",
    ),
    e(
        "phong.msg.other_form",
        "Light {j}, the other form: r̂_l = 2(n̂·l̂)n̂ − l̂ = 2·{ndotl}·{n_hat} − {l_hat} = {r_l}; r̂_l·v̂ = {r_l}·{v_hat} = {cos2}, the same as l̂·r̂_v = {cos}.",
        "Lichtquelle {j}, die andere Form: r̂_l = 2(n̂·l̂)n̂ − l̂ = 2·{ndotl}·{n_hat} − {l_hat} = {r_l}; r̂_l·v̂ = {r_l}·{v_hat} = {cos2}, dasselbe wie l̂·r̂_v = {cos}.",
    ),
    e(
        "phong.msg.power",
        "Light {j}: max(cos α, 0)^n = max({cos}, 0)^{n} = {max}^{n} = {power}.",
        "Lichtquelle {j}: max(cos α, 0)^n = max({cos}, 0)^{n} = {max}^{n} = {power}.",
    ),
    e(
        "phong.msg.power_dropped",
        "Light {j}: n̂·l̂ = {ndotl} ≤ 0, the light is behind the surface: the specular term is dropped (setting). Without the setting max({cos}, 0)^{n} = {power} would give a highlight on the unlit side.",
        "Lichtquelle {j}: n̂·l̂ = {ndotl} ≤ 0, das Licht liegt hinter der Fläche: der spiegelnde Anteil entfällt (Einstellung). Ohne die Einstellung gäbe max({cos}, 0)^{n} = {power} ein Glanzlicht auf der unbeleuchteten Seite.",
    ),
    e(
        "phong.msg.ambient",
        "Light {j}: I_a = k_a * L_a = {ka} * {la} = {ia}.",
        "Lichtquelle {j}: I_a = k_a * L_a = {ka} * {la} = {ia}.",
    ),
    e(
        "phong.msg.diffuse",
        "Light {j}: I_d = max(cos Θ, 0) · k_d * L_d = {max} · {kd} * {ld} = {max} · {kdld} = {id}.",
        "Lichtquelle {j}: I_d = max(cos Θ, 0) · k_d * L_d = {max} · {kd} * {ld} = {max} · {kdld} = {id}.",
    ),
    e(
        "phong.msg.diffuse_spot",
        "Light {j}: I_d = f · max(cos Θ, 0) · k_d * L_d = {f} · {max} · {kd} * {ld} = {f} · {max} · {kdld} = {id}.",
        "Lichtquelle {j}: I_d = f · max(cos Θ, 0) · k_d * L_d = {f} · {max} · {kd} * {ld} = {f} · {max} · {kdld} = {id}.",
    ),
    e(
        "phong.msg.specular",
        "Light {j}: I_s = max(cos α, 0)^n · k_s * L_s = {power} · {ks} * {ls} = {power} · {ksls} = {is}.",
        "Lichtquelle {j}: I_s = max(cos α, 0)^n · k_s * L_s = {power} · {ks} * {ls} = {power} · {ksls} = {is}.",
    ),
    e(
        "phong.msg.specular_spot",
        "Light {j}: I_s = f · max(cos α, 0)^n · k_s * L_s = {f} · {power} · {ks} * {ls} = {f} · {power} · {ksls} = {is}.",
        "Lichtquelle {j}: I_s = f · max(cos α, 0)^n · k_s * L_s = {f} · {power} · {ks} * {ls} = {f} · {power} · {ksls} = {is}.",
    ),
    e(
        "phong.msg.sum",
        "Sum: I = I_a + I_d + I_s = {ia} + {id} + {is} = {total}.",
        "Summe: I = I_a + I_d + I_s = {ia} + {id} + {is} = {total}.",
    ),
    e(
        "phong.msg.sum_lights",
        "Sum over the {count} lights: I_a = {ia}, I_d = {id}, I_s = {is}; I = {ia} + {id} + {is} = {total}.",
        "Summe über die {count} Lichtquellen: I_a = {ia}, I_d = {id}, I_s = {is}; I = {ia} + {id} + {is} = {total}.",
    ),
    e(
        "phong.msg.clamp",
        "Clamp each channel to [0, 1]: {total} → {clamped}.",
        "Jeden Kanal auf [0, 1] begrenzen: {total} → {clamped}.",
    ),
    e(
        "phong.msg.clamp_none",
        "Every channel of {total} lies in [0, 1]: nothing to clamp, I' = {clamped}.",
        "Jeder Kanal von {total} liegt in [0, 1]: nichts zu begrenzen, I' = {clamped}.",
    ),
    e(
        "phong.sum.total",
        "I = {total} (unclamped), {clamped} clamped to [0, 1].",
        "I = {total} (unbegrenzt), {clamped} auf [0, 1] begrenzt.",
    ),
    e(
        "phong.sum.blinn",
        "Model: Blinn–Phong, cos α = n̂·ĥ with the half vector ĥ.",
        "Modell: Blinn–Phong, cos α = n̂·ĥ mit dem Halbvektor ĥ.",
    ),
    e(
        "phong.sum.viewer_behind",
        "n̂·v̂ = {ndotv} < 0: the viewer looks at the back of the surface; P is not visible from V.",
        "n̂·v̂ = {ndotv} < 0: der Betrachter sieht auf die Rückseite der Fläche; P ist von V aus nicht sichtbar.",
    ),
    e(
        "phong.sum.dropped",
        "Light {j}: n̂·l̂ ≤ 0, so its specular term was dropped.",
        "Lichtquelle {j}: n̂·l̂ ≤ 0, daher entfällt ihr spiegelnder Anteil.",
    ),
    e(
        "phong.sum.kept_back",
        "Light {j}: n̂·l̂ ≤ 0 but the specular term was kept (setting off): a highlight on the unlit side.",
        "Lichtquelle {j}: n̂·l̂ ≤ 0, der spiegelnde Anteil blieb aber erhalten (Einstellung aus): ein Glanzlicht auf der unbeleuchteten Seite.",
    ),
    e(
        "phong.sum.spot_outside",
        "Light {j}: P lies outside the spot's cone.",
        "Lichtquelle {j}: P liegt außerhalb des Lichtkegels.",
    ),
    e(
        "phong.sum.half_undefined",
        "Light {j}: l̂ = −v̂, the half vector is undefined; specular term 0.",
        "Lichtquelle {j}: l̂ = −v̂, der Halbvektor ist nicht definiert; spiegelnder Anteil 0.",
    ),
    e(
        "phong.sum.zero_exponent",
        "n = 0: max(cos α, 0)^0 = 1 (also 0⁰ = 1), so the specular term is k_s * L_s wherever it is not dropped.",
        "n = 0: max(cos α, 0)^0 = 1 (auch 0⁰ = 1), der spiegelnde Anteil ist also überall k_s * L_s, wo er nicht entfällt.",
    ),
    e(
        "phong.sum.clamped",
        "Channels above 1 were clamped to 1.",
        "Kanäle über 1 wurden auf 1 begrenzt.",
    ),
    e(
        "phong.preset.exam_grey",
        "Exam task: grey, one point light, n = (0, 0, 3)",
        "Klausuraufgabe: grau, ein Punktlicht, n = (0, 0, 3)",
    ),
    e(
        "phong.preset.exam_rgb",
        "Exam task: RGB, n = (1, 2, 2), thirds and ninths",
        "Klausuraufgabe: RGB, n = (1, 2, 2), Drittel und Neuntel",
    ),
    e(
        "phong.preset.mirror",
        "Viewer in the mirror direction: cos α = 1",
        "Betrachter in Spiegelrichtung: cos α = 1",
    ),
    e(
        "phong.preset.sharp",
        "Sharp highlight at P (n = 50): Gouraud shading misses it",
        "Scharfes Glanzlicht in P (n = 50): Gouraud-Shading verfehlt es",
    ),
    e(
        "phong.preset.light_behind",
        "Light behind the surface: n̂·l̂ < 0 but l̂·r̂_v > 0",
        "Licht hinter der Fläche: n̂·l̂ < 0, aber l̂·r̂_v > 0",
    ),
    e(
        "phong.preset.spot",
        "Spot light, P inside the cone",
        "Spotlicht, P im Lichtkegel",
    ),
    e(
        "phong.preset.spot_outside",
        "Spot light, P outside the cone",
        "Spotlicht, P außerhalb des Lichtkegels",
    ),
    e(
        "phong.preset.directional",
        "Directional light from straight above",
        "Richtungslicht senkrecht von oben",
    ),
    e(
        "phong.preset.two_lights",
        "Two lights, the sum exceeds 1 and is clamped",
        "Zwei Lichtquellen, die Summe übersteigt 1 und wird begrenzt",
    ),
    e(
        "phong.preset.blinn",
        "The grey exam task with Blinn–Phong",
        "Die graue Klausuraufgabe mit Blinn–Phong",
    ),
    e(
        "phong.preset.viewer_behind",
        "Viewer behind the surface (n̂·v̂ < 0)",
        "Betrachter hinter der Fläche (n̂·v̂ < 0)",
    ),
];

#[cfg(test)]
// Exact zeros (a dropped term, a spot outside its cone) are part of the contract.
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;
    use crate::i18n::Lang;

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-12, "{a} != {b} (diff {})", a - b);
    }

    fn close3(a: DVec3, b: [f64; 3]) {
        for (x, y) in a.to_array().into_iter().zip(b) {
            assert!((x - y).abs() < 1e-12, "{a} != {b:?}");
        }
    }

    fn preset(key: &str) -> PhongInput {
        presets()
            .into_iter()
            .find(|(k, _)| *k == key)
            .map(|(_, i)| i)
            .expect("preset exists")
    }

    fn run(input: &PhongInput) -> Phong {
        phong(input).expect("valid input")
    }

    // Worked by hand: P = 0, n = (0,0,3), L = (3,0,4), V = (0,4,3), k = 0.1/0.5/0.4, n = 2.
    // |n| = 3, n̂ = (0,0,1); l = (3,0,4), |l| = 5, l̂ = (0.6,0,0.8); v = (0,4,3), |v| = 5,
    // v̂ = (0,0.8,0.6); n̂·v̂ = 0.6; r̂_v = 1.2·(0,0,1) − v̂ = (0,−0.8,0.6); cos Θ = 0.8;
    // cos α = l̂·r̂_v = 0.8·0.6 = 0.48; r̂_l = 1.6·(0,0,1) − l̂ = (−0.6,0,0.8), r̂_l·v̂ = 0.48;
    // 0.48² = 0.2304; I_a = 0.1, I_d = 0.8·0.5 = 0.4, I_s = 0.2304·0.4 = 0.09216;
    // I = 0.59216.
    #[test]
    fn hand_worked_grey() {
        let r = run(&preset("phong.preset.exam_grey"));
        close(r.n_len, 3.0);
        close3(r.n_hat, [0.0, 0.0, 1.0]);
        let l = &r.lights[0];
        close(l.l_len, 5.0);
        close3(l.l_hat, [0.6, 0.0, 0.8]);
        close(r.v_len, 5.0);
        close3(r.v_hat, [0.0, 0.8, 0.6]);
        close(r.n_dot_v, 0.6);
        close3(r.r_v, [0.0, -0.8, 0.6]);
        close(l.cos_theta, 0.8);
        close(l.cos_alpha.expect("phong"), 0.48);
        close3(l.r_l, [-0.6, 0.0, 0.8]);
        close(l.r_l.dot(r.v_hat), 0.48);
        close(l.power, 0.2304);
        close3(r.terms.ambient, [0.1; 3]);
        close3(r.terms.diffuse, [0.4; 3]);
        close3(r.terms.specular, [0.09216; 3]);
        close3(r.total, [0.59216; 3]);
        close3(r.clamped, [0.59216; 3]);
        // Grey input: the sheet shows scalars, not triples.
        let last = r.trace.table.rows.last().expect("rows");
        assert!(matches!(last.cells[3], Value::Num(_)));
    }

    // Worked by hand: n = (1,2,2), L − P = (2,1,2), V − P = (0,0,3), all of length 3:
    // n̂ = (1,2,2)/3, l̂ = (2,1,2)/3, v̂ = (0,0,1). n̂·l̂ = (2+2+4)/9 = 8/9, n̂·v̂ = 2/3,
    // r̂_v = (4/3)n̂ − v̂ = (4/9, 8/9, −1/9), cos α = (8+8−2)/27 = 14/27;
    // r̂_l = (16/9)n̂ − l̂ = (−2/27, 23/27, 14/27), r̂_l·v̂ = 14/27.
    // k_d * L_d = (0.9, 0.45, 0.27) * (1, 1, 0.5) = (0.9, 0.45, 0.135), I_d = 8/9 of it =
    // (0.8, 0.4, 0.12); (14/27)³ = 2744/19683, I_s = 0.5 · that = 1372/19683 ≈ 0.069705;
    // I = (0.1 + 0.8, 0.1 + 0.4, 0.1 + 0.12) + 1372/19683.
    #[test]
    fn hand_worked_rgb() {
        let r = run(&preset("phong.preset.exam_rgb"));
        close3(r.n_hat, [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0]);
        let l = &r.lights[0];
        close3(l.l_hat, [2.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0]);
        close(l.cos_theta, 8.0 / 9.0);
        close(r.n_dot_v, 2.0 / 3.0);
        close3(r.r_v, [4.0 / 9.0, 8.0 / 9.0, -1.0 / 9.0]);
        close(l.cos_alpha.expect("phong"), 14.0 / 27.0);
        close3(l.r_l, [-2.0 / 27.0, 23.0 / 27.0, 14.0 / 27.0]);
        close(l.power, 2744.0 / 19683.0);
        close3(r.terms.diffuse, [0.8, 0.4, 0.12]);
        let s = 1372.0 / 19683.0;
        close3(r.terms.specular, [s, s, s]);
        close3(r.total, [0.9 + s, 0.5 + s, 0.22 + s]);
        // RGB input: the sheet shows triples.
        let last = r.trace.table.rows.last().expect("rows");
        assert!(matches!(last.cells[3], Value::List(_)));
    }

    // V in the mirror direction of L: r̂_v = l̂, cos α = 1, I_s = k_s L_s = 0.4, I = 0.9.
    // Blinn–Phong agrees here: ĥ = (l̂ + v̂)/|l̂ + v̂| = (0, 0, 1.6)/1.6 = n̂.
    #[test]
    fn mirror_direction() {
        let input = preset("phong.preset.mirror");
        let r = run(&input);
        close3(r.r_v, [0.6, 0.0, 0.8]);
        close(r.lights[0].cos_alpha.expect("phong"), 1.0);
        close3(r.total, [0.9; 3]);
        let b = run(&PhongInput {
            model: Model::BlinnPhong,
            ..input
        });
        close3(b.lights[0].h.expect("defined"), [0.0, 0.0, 1.0]);
        close3(b.total, [0.9; 3]);
        // cos α = 1 and 1⁵⁰ = 1: the sharp preset has the same I, but its highlight is narrow.
        let sharp = run(&preset("phong.preset.sharp"));
        close(sharp.lights[0].power, 1.0);
        close3(sharp.total, [0.9; 3]);
    }

    // l̂ = (−24,0,−7)/25 = (−0.96,0,−0.28), v̂ = (0.8,0,0.6), r̂_v = (−0.8,0,0.6):
    // cos Θ = −0.28 ≤ 0 but cos α = 0.768 − 0.168 = 0.6. With the setting (default) I_s = 0
    // and I = I_a = 0.1; without it I_s = 0.6²·0.4 = 0.144, a highlight on the unlit side.
    #[test]
    fn light_behind_drops_specular() {
        let input = preset("phong.preset.light_behind");
        let r = run(&input);
        let l = &r.lights[0];
        close(l.cos_theta, -0.28);
        close(l.cos_alpha.expect("phong"), 0.6);
        assert!(l.specular_dropped);
        close3(r.terms.diffuse, [0.0; 3]);
        close3(r.terms.specular, [0.0; 3]);
        close3(r.total, [0.1; 3]);
        assert!(r.trace.summary.iter().any(|m| m.key == "phong.sum.dropped"));
        let kept = run(&PhongInput {
            drop_specular_when_unlit: false,
            ..input
        });
        assert!(!kept.lights[0].specular_dropped);
        close3(kept.terms.specular, [0.144; 3]);
        close3(kept.total, [0.244; 3]);
        assert!(
            kept.trace
                .summary
                .iter()
                .any(|m| m.key == "phong.sum.kept_back")
        );
    }

    // Grazing light (n̂·l̂ = 0 exactly) counts as unlit: no diffuse, specular dropped.
    #[test]
    fn grazing_light_is_unlit() {
        let input = PhongInput {
            normal: DVec3::Z,
            viewer: DVec3::new(-1.0, 0.0, 1.0),
            lights: vec![Light::white_point(DVec3::new(5.0, 0.0, 0.0))],
            ..PhongInput::default()
        };
        let r = run(&input);
        assert_eq!(r.lights[0].cos_theta, 0.0);
        assert!(r.lights[0].specular_dropped);
        close3(r.total, [0.1; 3]);
        // With n̂ = (1,2,2)/3 and l̂ ⟂ n̂ the rounded dot product is snapped to 0 as well.
        let tilted = PhongInput {
            normal: DVec3::new(1.0, 2.0, 2.0),
            lights: vec![Light::white_point(DVec3::new(2.0, -1.0, 0.0))],
            ..input
        };
        assert_eq!(run(&tilted).lights[0].cos_theta, 0.0);
    }

    // Spot at L = (0,0,4) with axis (0,0,−2), e = 2, P = (3,0,0): d̂ = (0.6,0,−0.8), d̂₀ =
    // (0,0,−1), d̂₀·d̂ = 0.8, angle = acos 0.8 ≈ 36.87°. Cut-off 45°: inside, f = 0.64;
    // cos Θ = 0.8, v̂ = n̂ so r̂_v = n̂ and cos α = 0.8; I_d = 0.64·0.8·0.5 = 0.256,
    // I_s = 0.64·0.64·0.4 = 0.16384, I = 0.1 + 0.256 + 0.16384 = 0.51984.
    // Cut-off 30°: outside, f = 0, I = I_a = 0.1.
    #[test]
    fn spot_inside_and_outside() {
        let r = run(&preset("phong.preset.spot"));
        let (d0, s) = r.lights[0].spot.expect("spot");
        close3(d0, [0.0, 0.0, -1.0]);
        close(s.cos, 0.8);
        close(s.angle_deg, 0.8f64.acos().to_degrees());
        assert!(s.inside);
        close(s.factor, 0.64);
        close3(r.terms.diffuse, [0.256; 3]);
        close3(r.terms.specular, [0.16384; 3]);
        close3(r.total, [0.51984; 3]);
        let o = run(&preset("phong.preset.spot_outside"));
        let (_, s) = o.lights[0].spot.expect("spot");
        assert!(!s.inside);
        assert_eq!(s.factor, 0.0);
        close3(o.total, [0.1; 3]);
    }

    // P = (4,0,0) under a spot at (0,0,4) pointing down: the angle is exactly 45°.
    // A cut-off of 45° puts P on the edge, which counts as outside; 45.001° is inside with
    // f = (1/√2)^e; 44.999° is outside.
    #[test]
    fn spot_cutoff_boundary() {
        let at = |cutoff: f64| {
            let input = PhongInput {
                point: DVec3::new(4.0, 0.0, 0.0),
                normal: DVec3::Z,
                viewer: DVec3::new(4.0, 0.0, 4.0),
                lights: vec![Light {
                    kind: LightKind::Spot {
                        position: DVec3::new(0.0, 0.0, 4.0),
                        direction: DVec3::NEG_Z,
                        exponent: 4.0,
                        cutoff_deg: cutoff,
                    },
                    ..Light::white_point(DVec3::ZERO)
                }],
                ..PhongInput::default()
            };
            run(&input).lights[0].spot.expect("spot").1
        };
        let edge = at(45.0);
        close(edge.angle_deg, 45.0);
        assert!(!edge.inside);
        assert_eq!(edge.factor, 0.0);
        let wider = at(45.001);
        assert!(wider.inside);
        close(wider.factor, 0.25);
        assert!(!at(44.999).inside);
        // Straight below the spot the angle is 0: a cut-off of 0° still excludes it.
        let axis = spot(DVec3::NEG_Z, DVec3::NEG_Z, 1.0, 0.0);
        assert!(!axis.inside);
        let axis = spot(DVec3::NEG_Z, DVec3::NEG_Z, 1.0, 1e-6);
        assert!(axis.inside);
        close(axis.factor, 1.0);
    }

    // Directional light (0,0,1): cos Θ = 1, cos α = l̂·r̂_v = 0.6, I_s = 0.36·0.4 = 0.144,
    // I = 0.1 + 0.5 + 0.144 = 0.744. With the point light of the grey task (0.59216) the sum
    // is 1.33616, clamped to 1.
    #[test]
    fn directional_and_two_lights() {
        let d = run(&preset("phong.preset.directional"));
        close3(d.total, [0.744; 3]);
        let two = run(&preset("phong.preset.two_lights"));
        close3(two.terms.ambient, [0.2; 3]);
        close3(two.total, [1.33616; 3]);
        close3(two.clamped, [1.0; 3]);
        assert!(
            two.trace
                .summary
                .iter()
                .any(|m| m.key == "phong.sum.clamped")
        );
    }

    // Blinn–Phong on the grey task: l̂ + v̂ = (0.6, 0.8, 1.4), |l̂ + v̂|² = 2.96,
    // n̂·ĥ = 1.4/√2.96, (n̂·ĥ)² = 1.96/2.96, I_s = 0.4·1.96/2.96.
    #[test]
    fn blinn_phong_hand_worked() {
        let r = run(&preset("phong.preset.blinn"));
        let l = &r.lights[0];
        close(l.cos_alpha.expect("defined"), 1.4 / 2.96f64.sqrt());
        close(l.power, 1.96 / 2.96);
        close3(r.terms.specular, [0.4 * 1.96 / 2.96; 3]);
        assert!(
            r.trace
                .steps
                .iter()
                .all(|s| s.message.key != "phong.msg.reflect")
        );
    }

    // l̂ = −v̂: no half vector, the specular term is 0 (not NaN).
    #[test]
    fn blinn_half_vector_undefined() {
        let input = PhongInput {
            normal: DVec3::Z,
            viewer: DVec3::new(-3.0, 0.0, -4.0),
            model: Model::BlinnPhong,
            drop_specular_when_unlit: false,
            ..PhongInput::default()
        };
        let r = run(&input);
        assert_eq!(r.lights[0].h, None);
        assert_eq!(r.lights[0].cos_alpha, None);
        close3(r.terms.specular, [0.0; 3]);
        assert!(r.total.is_finite());
    }

    // V = (0,4,−3): v̂ = (0,0.8,−0.6), n̂·v̂ = −0.6 < 0, r̂_v = (0,−0.8,−0.6),
    // cos α = −0.48 → 0; I = 0.1 + 0.4 = 0.5, with a notice.
    #[test]
    fn viewer_behind() {
        let r = run(&preset("phong.preset.viewer_behind"));
        close(r.n_dot_v, -0.6);
        close(r.lights[0].cos_alpha.expect("phong"), -0.48);
        close3(r.total, [0.5; 3]);
        assert!(
            r.trace
                .summary
                .iter()
                .any(|m| m.key == "phong.sum.viewer_behind")
        );
    }

    // Pitfall: the power before the max. (−0.48)² = 0.2304 would give a highlight where
    // cos α < 0; max first gives 0.
    #[test]
    fn max_before_power() {
        let r = run(&preset("phong.preset.viewer_behind"));
        assert_eq!(r.lights[0].power, 0.0);
        assert!((-0.48f64).powi(2) > 0.2);
    }

    // The lesson's pitfalls: the wrong value next to the one the trace gives.
    #[test]
    fn lesson_pitfalls() {
        let r = run(&preset("phong.preset.exam_grey"));
        let lt = &r.lights[0];
        // Not normalised: n·l̂ = 2.4 with n = (0,0,3), a "cosine" above 1.
        close(DVec3::new(0.0, 0.0, 3.0).dot(lt.l_hat), 2.4);
        close(lt.cos_theta, 0.8);
        // l the wrong way round (P − L): the lit point turns dark.
        let (_, wrong_l) = normalise(-lt.l).expect("non-zero");
        close(r.n_hat.dot(wrong_l), -0.8);
        // The shader-style reflect(v̂, n̂) = v̂ − 2(n̂·v̂)n̂ is −r̂_v: the highlight vanishes.
        let shader = r.v_hat - 2.0 * r.n_hat.dot(r.v_hat) * r.n_hat;
        close3(shader, [0.0, 0.8, -0.6]);
        close(lt.l_hat.dot(shader), -0.48);
        close(lt.cos_alpha.expect("phong"), 0.48);
        // Spot factor with l̂ instead of d̂ = −l̂: 143° and "outside".
        let s = run(&preset("phong.preset.spot"));
        let (d0, right) = s.lights[0].spot.expect("spot");
        let wrong = spot(d0, s.lights[0].l_hat, 2.0, 45.0);
        assert!(right.inside && !wrong.inside);
        close(wrong.cos, -0.8);
        close(wrong.angle_deg, 180.0 - 0.8f64.acos().to_degrees());
        // Component-wise, not a dot product: k_d * L_d is a colour.
        let rgb = run(&preset("phong.preset.exam_rgb"));
        let row = rgb
            .trace
            .table
            .rows
            .iter()
            .find(|row| row.cells[1] == Value::from("k_d * L_d"))
            .expect("product row");
        assert_eq!(row.cells[3], Value::tuple([0.9, 0.45, 0.135]));
    }

    // n = 0: 0⁰ = 1, so I_s = k_s L_s.
    #[test]
    fn zero_exponent() {
        let mut input = preset("phong.preset.viewer_behind");
        input.material.shininess = 0.0;
        let r = run(&input);
        close3(r.terms.specular, [0.4; 3]);
        assert!(
            r.trace
                .summary
                .iter()
                .any(|m| m.key == "phong.sum.zero_exponent")
        );
    }

    #[test]
    fn errors_are_clear() {
        let base = PhongInput::default();
        let err = |i: PhongInput| phong(&i).expect_err("invalid").to_string();
        assert_eq!(
            err(PhongInput {
                normal: DVec3::ZERO,
                ..base.clone()
            }),
            "the normal n is the zero vector and has no direction"
        );
        assert_eq!(
            err(PhongInput {
                lights: vec![Light::white_point(DVec3::ZERO)],
                ..base.clone()
            }),
            "light 1 sits at the point P itself: l = L − P is the zero vector"
        );
        assert_eq!(
            err(PhongInput {
                viewer: DVec3::ZERO,
                ..base.clone()
            }),
            "the viewer V sits at the point P itself: v = V − P is the zero vector"
        );
        let mut neg = base.clone();
        neg.material.shininess = -1.0;
        assert_eq!(
            err(neg),
            "the shininess exponent n = -1 is negative; it must be at least 0"
        );
        let mut dir = base.clone();
        dir.lights.push(Light {
            kind: LightKind::Directional {
                direction: DVec3::ZERO,
            },
            ..Light::white_point(DVec3::ZERO)
        });
        assert_eq!(
            err(dir),
            "light 2: the direction towards the light is the zero vector"
        );
        let spot_with = |direction: DVec3, exponent: f64, cutoff_deg: f64| PhongInput {
            lights: vec![Light {
                kind: LightKind::Spot {
                    position: DVec3::new(0.0, 0.0, 4.0),
                    direction,
                    exponent,
                    cutoff_deg,
                },
                ..Light::white_point(DVec3::ZERO)
            }],
            ..PhongInput::default()
        };
        assert_eq!(
            err(spot_with(DVec3::ZERO, 1.0, 30.0)),
            "light 1: the spot direction is the zero vector"
        );
        assert_eq!(
            err(spot_with(DVec3::NEG_Z, -2.0, 30.0)),
            "light 1: the spot exponent -2 is negative; it must be at least 0"
        );
        assert_eq!(
            err(spot_with(DVec3::NEG_Z, 1.0, 95.0)),
            "light 1: the spot cut-off 95° is outside [0°, 90°]"
        );
        assert_eq!(
            err(PhongInput {
                point: DVec3::new(f64::NAN, 0.0, 0.0),
                ..base.clone()
            }),
            "P is not a finite number"
        );
        assert_eq!(
            err(PhongInput {
                viewer: DVec3::new(0.0, 2e15, 0.0),
                ..base.clone()
            }),
            "V = 2000000000000000 is too large; magnitudes up to 1e15 are accepted"
        );
        let mut k = base.clone();
        k.material.diffuse = Term::Rgb([0.5, -0.1, 0.5]);
        assert_eq!(
            err(k),
            "k_d = -0.1 is negative; coefficients and intensities must be at least 0"
        );
        assert_eq!(
            err(PhongInput {
                lights: vec![],
                ..base.clone()
            }),
            "there is no light source; give at least one"
        );
        assert_eq!(
            err(PhongInput {
                lights: vec![Light::white_point(DVec3::ONE); MAX_LIGHTS + 1],
                ..base
            }),
            "17 lights given; at most 16 are accepted"
        );
    }

    // Tiny and large (but accepted) vectors normalise without underflow or overflow.
    #[test]
    fn errors_in_german() {
        let bad = PhongInput {
            normal: DVec3::ZERO,
            ..PhongInput::default()
        };
        let e = phong(&bad).expect_err("invalid");
        assert_eq!(e.message().render(Lang::En), e.to_string());
        assert_eq!(
            e.message().render(Lang::De),
            "die Normale n ist der Nullvektor und hat keine Richtung"
        );
        let mut neg = PhongInput::default();
        neg.lights[0].diffuse = Term::Grey(-1.0);
        let e = phong(&neg).expect_err("invalid");
        assert_eq!(
            e.message().render(Lang::De),
            "L_d von Lichtquelle 1 = -1 ist negativ; Reflexionsfaktoren und Intensitäten müssen mindestens 0 sein"
        );
        let mut spot = preset("phong.preset.spot");
        if let LightKind::Spot { exponent, .. } = &mut spot.lights[0].kind {
            *exponent = f64::NAN;
        }
        let e = phong(&spot).expect_err("invalid");
        assert_eq!(
            e.message().render(Lang::De),
            "der Spot-Exponent von Lichtquelle 1 ist keine endliche Zahl"
        );
    }

    #[test]
    fn extreme_magnitudes_stay_finite() {
        let input = PhongInput {
            normal: DVec3::new(0.0, 0.0, 1e-300),
            viewer: DVec3::new(0.0, 4e14, 3e14),
            lights: vec![Light::white_point(DVec3::new(3e-200, 0.0, 4e-200))],
            ..PhongInput::default()
        };
        let r = run(&input);
        close3(r.n_hat, [0.0, 0.0, 1.0]);
        close3(r.lights[0].l_hat, [0.6, 0.0, 0.8]);
        close3(r.total, [0.59216; 3]);
    }

    // The trace's steps read as the hand computation.
    #[test]
    fn steps_read_as_on_paper() {
        let r = run(&preset("phong.preset.exam_grey"));
        let lines: Vec<String> = r
            .trace
            .steps
            .iter()
            .map(|s| s.message.render_with(Lang::En, 4))
            .collect();
        assert_eq!(
            lines[0],
            "Normalise the normal: |n| = √(n·n) = √9 = 3; n̂ = (0, 0, 3) / 3 = (0, 0, 1)."
        );
        assert!(lines.contains(
            &"Reflect v̂ at n̂: n̂·v̂ = 0.6; r̂_v = 2(n̂·v̂)n̂ − v̂ = 2·0.6·(0, 0, 1) − (0, 0.8, 0.6) = (0, -0.8, 0.6).".to_string()
        ));
        assert!(
            lines.contains(
                &"Light 1: max(cos α, 0)^n = max(0.48, 0)^2 = 0.48^2 = 0.2304.".to_string()
            )
        );
        assert!(lines.contains(
            &"Light 1: I_s = max(cos α, 0)^n · k_s * L_s = 0.2304 · 0.4 * 1 = 0.2304 · 0.4 = 0.0922.".to_string()
        ));
        // The number of decimals is the reader's choice.
        let specular = r
            .trace
            .steps
            .iter()
            .find(|s| s.message.key == "phong.msg.specular")
            .expect("specular step");
        assert_eq!(
            specular.message.render_with(Lang::De, 5),
            "Lichtquelle 1: I_s = max(cos α, 0)^n · k_s * L_s = 0.2304 · 0.4 * 1 = 0.2304 · 0.4 = 0.09216."
        );
        assert_eq!(
            lines.last().map(String::as_str),
            Some("Every channel of 0.5922 lies in [0, 1]: nothing to clamp, I' = 0.5922.")
        );
        // Every step and table row are in order and linked.
        for (i, row) in r.trace.table.rows.iter().enumerate() {
            let s = row.step.expect("linked");
            assert!(r.trace.steps[s].row.is_some_and(|first| first <= i));
        }
    }

    // Every message of every preset's trace has English and German text.
    #[test]
    fn every_key_is_in_the_catalogue() {
        for (key, input) in presets() {
            assert_ne!(crate::i18n::text(key, Lang::De), key);
            let mut variants = vec![input.clone()];
            variants.push(PhongInput {
                model: Model::BlinnPhong,
                drop_specular_when_unlit: false,
                ..input
            });
            for v in variants {
                let r = run(&v);
                let keys = r
                    .trace
                    .steps
                    .iter()
                    .map(|s| &s.message)
                    .chain(&r.trace.summary)
                    .map(|m| m.key.clone())
                    .chain(r.trace.pseudocode.iter().cloned())
                    .chain(r.trace.table.columns.iter().map(|c| c.label.clone()));
                for k in keys {
                    for lang in [Lang::En, Lang::De] {
                        assert!(
                            crate::i18n::template(&k, lang).is_some(),
                            "{k} missing in {lang:?}"
                        );
                    }
                }
                // serde_json without `float_roundtrip` may change the last bit of a decimal,
                // so compare the structure.
                let back = Trace::from_json(&r.trace.to_json()).expect("loads back");
                assert_eq!(back.steps.len(), r.trace.steps.len());
                assert_eq!(back.table.rows.len(), r.trace.table.rows.len());
            }
        }
    }
}
