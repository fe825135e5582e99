//! The lighting equations (SYLLABUS 3) in `f64`: unit vectors, the mirror direction, the half
//! vector, the spot factor, the incidence of each kind of light, and the sum over the lights.

use super::{CUTOFF_EPS_DEG, Components, GRAZING_EPS, Light, LightKind, Material, Model, Settings};
use glam::DVec3;
use serde::{Deserialize, Serialize};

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
    let ambient = if settings.spot_scales_ambient {
        spot_factor * (material.ambient.rgb() * light.ambient.rgb())
    } else {
        material.ambient.rgb() * light.ambient.rgb()
    };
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
