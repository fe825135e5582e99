//! The lesson's presets.

use super::{Light, LightKind, Material, Model, PhongInput, Term};
use glam::DVec3;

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
