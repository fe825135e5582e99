//! The textures chapter against independent references (`scripts/texture_reference.py`,
//! written from OpenGL's sampling rules with numpy and exact fractions), hand-worked values and
//! properties: sampling, the mip chain, cube maps (per face, and the printed table's turn),
//! object-linear coordinates and perspective-correct interpolation.

#![allow(clippy::unwrap_used, clippy::float_cmp)]

use cg_core::Rational;
use cg_core::texture::cube::{CubeTable, Face, lookup, lookup_exact};
use cg_core::texture::traces::{
    CubeInput, MipInput, PerspectiveFormula, PerspectiveInput, SampleInput, TexgenInput,
    TextureSource, cube_map, mipmap, perspective, sample, texgen,
};
use cg_core::texture::{Filter, Image, MipMode, Sampler, Texture, Wrap, levels_for};
use proptest::prelude::*;
use serde_json::Value;

fn data() -> Value {
    serde_json::from_str(include_str!("data/texture_reference.json")).unwrap()
}

fn image(c: &Value) -> Image {
    let texels = c["texels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| {
            let v: Vec<f32> = t
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap() as f32)
                .collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect();
    Image::new(
        c["width"].as_u64().unwrap() as u32,
        c["height"].as_u64().unwrap() as u32,
        texels,
    )
    .unwrap()
}

fn q(s: &str) -> Rational {
    Rational::parse(s).unwrap()
}

#[test]
fn sampling_matches_the_opengl_rules_of_the_reference_script() {
    let d = data();
    let cases = d["samples"].as_array().unwrap();
    assert!(cases.len() >= 100);
    let mut bilinear = 0;
    for c in cases {
        let img = image(c);
        let wrap = |w: &Value| match w.as_str().unwrap() {
            "repeat" => Wrap::Repeat,
            _ => Wrap::Clamp,
        };
        let filter = match c["filter"].as_str().unwrap() {
            "nearest" => Filter::Nearest,
            _ => Filter::Bilinear,
        };
        bilinear += usize::from(filter == Filter::Bilinear);
        let input = SampleInput {
            texture: TextureSource::File("reference".into()),
            s: c["s"].as_f64().unwrap(),
            t: c["t"].as_f64().unwrap(),
            filter,
            wrap_s: wrap(&c["wrap_s"]),
            wrap_t: wrap(&c["wrap_t"]),
        };
        let r = sample(&input, &img).unwrap();
        let want: Vec<f64> = c["color"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        for k in 0..4 {
            assert!(
                (r.color[k] - want[k]).abs() < 1e-9,
                "{input:?}: {:?} vs {want:?}",
                r.color
            );
        }
        let taps: Vec<[u32; 2]> = r.footprint.taps().iter().map(|t| t.0).collect();
        let want_taps: Vec<[u32; 2]> = c["taps"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| [t[0].as_u64().unwrap() as u32, t[1].as_u64().unwrap() as u32])
            .collect();
        assert_eq!(taps, want_taps, "{input:?}");
        // The trace's result names the same texels and weights.
        let weights = r.trace.result["weights"].as_array().unwrap();
        for (w, want) in weights.iter().zip(c["weights"].as_array().unwrap()) {
            assert!((w.as_f64().unwrap() - want.as_f64().unwrap()).abs() < 1e-12);
        }
    }
    assert!(bilinear > 30 && bilinear < cases.len() - 30);
}

#[test]
fn the_checkerboard_by_hand() {
    // 4 × 4 board: texel (0, 0) white, (1, 0) black. At (s, t) = (0.3, 0.45): u = 1.2,
    // v = 1.8; bilinear i₀ = ⌊0.7⌋ = 0, α = 0.7, j₀ = ⌊1.3⌋ = 1, β = 0.3.
    let img = Image::checker(4).unwrap();
    assert_eq!(img.texel(0, 0), [255.0; 4]);
    assert_eq!(img.texel(1, 0), [0.0, 0.0, 0.0, 255.0]);
    let r = sample(&SampleInput::default(), &img).unwrap();
    assert!((r.footprint.alpha - 0.7).abs() < 1e-12);
    assert!((r.footprint.beta - 0.3).abs() < 1e-12);
    assert_eq!((r.footprint.i, r.footprint.j), ([0, 1], [1, 2]));
    // Texels (0,1) black, (1,1) white, (0,2) white, (1,2) black:
    // white weight α(1−β) + (1−α)β = 0.49 + 0.09 = 0.58.
    let white = 0.7 * 0.7 + 0.3 * 0.3;
    for k in 0..3 {
        assert!((r.color[k] - 255.0 * white).abs() < 1e-9, "{:?}", r.color);
    }
    assert!((r.color[3] - 255.0).abs() < 1e-9);
    // Nearest: texel (⌊1.2⌋, ⌊1.8⌋) = (1, 1), white.
    let n = sample(
        &SampleInput {
            filter: Filter::Nearest,
            ..SampleInput::default()
        },
        &img,
    )
    .unwrap();
    assert_eq!(n.color, [255.0; 4]);
    // s = 1 under repeat is s = 0; under clamp the last column.
    let edge = |wrap| {
        sample(
            &SampleInput {
                s: 1.0,
                t: 0.1,
                filter: Filter::Nearest,
                wrap_s: wrap,
                ..SampleInput::default()
            },
            &img,
        )
        .unwrap()
        .footprint
        .i[0]
    };
    assert_eq!(edge(Wrap::Repeat), 0);
    assert_eq!(edge(Wrap::Clamp), 3);
}

#[test]
fn mip_chains_match_numpy_block_means() {
    let d = data();
    for c in d["mip"].as_array().unwrap() {
        let tex = Texture::new(image(c));
        let levels = c["levels"].as_array().unwrap();
        assert_eq!(tex.levels.len(), levels.len());
        for (got, want) in tex.levels.iter().zip(levels) {
            let want = image(want);
            assert_eq!((got.width, got.height), (want.width, want.height));
            for (a, b) in got.texels.iter().zip(&want.texels) {
                for k in 0..4 {
                    assert!((a[k] - b[k]).abs() < 1e-3, "{a:?} vs {b:?}");
                }
            }
        }
    }
}

#[test]
fn the_mip_level_of_a_footprint() {
    // 256 texels over 40 pixels: ρ = 6.4, λ = log₂ 6.4 = 2.678…, levels 2 and 3.
    let r = mipmap(&MipInput::default()).unwrap();
    assert!((r.lambda - 6.4f64.log2()).abs() < 1e-12);
    assert_eq!((r.level_lo, r.level_hi), (2, 3));
    assert!((r.weight - (6.4f64.log2() - 2.0)).abs() < 1e-12);
    assert_eq!(r.sizes.len(), 9);
    assert_eq!(r.sizes[8], [1, 1]);
    // Magnification: level 0.
    let m = mipmap(&MipInput {
        texture_size: [64, 32],
        footprint: 200.0,
    })
    .unwrap();
    assert_eq!((m.level_lo, m.level_hi, m.weight), (0, 0, 0.0));
    assert_eq!(
        m.sizes,
        vec![[64, 32], [32, 16], [16, 8], [8, 4], [4, 2], [2, 1], [1, 1]]
    );
    // Beyond the last level.
    let far = mipmap(&MipInput {
        texture_size: [8, 8],
        footprint: 0.25,
    })
    .unwrap();
    assert_eq!((far.level_lo, far.level_hi), (3, 3));
    // Exactly a power of two: one level, weight 0.
    let exact = mipmap(&MipInput {
        texture_size: [256, 256],
        footprint: 64.0,
    })
    .unwrap();
    assert_eq!((exact.level_lo, exact.level_hi, exact.weight), (2, 3, 0.0));
    assert_eq!(levels_for(2.0, 9, MipMode::Nearest).0, 2);
    assert_eq!(levels_for(2.5, 9, MipMode::Nearest).0, 2);
    assert_eq!(levels_for(2.51, 9, MipMode::Nearest).0, 3);
    assert!(
        mipmap(&MipInput {
            texture_size: [0, 4],
            footprint: 1.0
        })
        .is_err()
    );
    assert!(
        mipmap(&MipInput {
            texture_size: [4, 4],
            footprint: 0.0
        })
        .is_err()
    );
}

#[test]
fn trilinear_blends_the_two_levels() {
    // A 2 × 2 texture: level 0 black and white texels, level 1 their mean.
    let img = Image::new(2, 2, vec![[0.0; 4], [255.0; 4], [255.0; 4], [0.0; 4]]).unwrap();
    let tex = Texture::new(img);
    assert_eq!(tex.levels[1].texels, vec![[127.5; 4]]);
    let sampler = Sampler {
        filter: Filter::Nearest,
        wrap_s: Wrap::Repeat,
        wrap_t: Wrap::Repeat,
        mip: MipMode::Linear,
    };
    // At texel (0, 0) (black), λ = 0.25: ¾ of black and ¼ of the mean.
    let c = tex.sample(0.25, 0.25, 0.25, &sampler);
    assert!((c[0] - 0.25 * 127.5).abs() < 1e-4);
    let off = tex.sample(
        0.25,
        0.25,
        0.25,
        &Sampler {
            mip: MipMode::Off,
            ..sampler
        },
    );
    assert_eq!(off[0], 0.0);
}

#[test]
fn cube_map_lookups_match_the_opengl_table_of_the_reference_script() {
    let d = data();
    let cases = d["cube"].as_array().unwrap();
    let mut faces = std::collections::BTreeSet::new();
    for c in cases {
        let dir: Vec<Rational> = c["direction"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| Rational::int(x.as_i64().unwrap()))
            .collect();
        let r = cube_map(&CubeInput {
            direction: dir.clone(),
            table: CubeTable::Opengl,
        })
        .unwrap();
        assert_eq!(r.face.name(), c["face"].as_str().unwrap(), "{dir:?}");
        assert_eq!(r.s, q(c["s"].as_str().unwrap()), "{dir:?}");
        assert_eq!(r.t, q(c["t"].as_str().unwrap()), "{dir:?}");
        assert_eq!(r.trace.result["face"], c["face"]);
        faces.insert(r.face.name());
        // The floating-point lookup of the renderer agrees.
        let df = [0, 1, 2].map(|k| dir[k].to_f64());
        let (f, s, t) = lookup(df).unwrap();
        assert_eq!(f, r.face);
        assert!((s - r.s.to_f64()).abs() < 1e-12 && (t - r.t.to_f64()).abs() < 1e-12);
    }
    assert_eq!(faces.len(), 6, "every face is exercised");
}

#[test]
fn each_face_by_hand_and_the_printed_table_turns_three_faces() {
    // Directions with |major| = 2 and the other components (1, −1/2) in the table's order.
    let r = |x: i64| Rational::int(x);
    let cases: [(Face, [i64; 3]); 6] = [
        (Face::PosX, [4, 1, -2]),
        (Face::NegX, [-4, 1, -2]),
        (Face::PosY, [1, 4, -2]),
        (Face::NegY, [1, -4, -2]),
        (Face::PosZ, [1, -2, 4]),
        (Face::NegZ, [1, -2, -4]),
    ];
    // OpenGL's (s, t) worked by hand from the table, m = ±4:
    // +x: s′ = −z = 2, t′ = −y = −1 → (3/4, 3/8); −x: s′ = z = −2, t′ = −1 → (1/4, 3/8);
    // +y: (x, z) = (1, −2) → (5/8, 1/4); −y: (x, −z) = (1, 2) → (5/8, 3/4);
    // +z: (x, −y) = (1, 2) → (5/8, 3/4); −z: (−x, −y) = (−1, 2) → (3/8, 3/4).
    let want = [
        ("3/4", "3/8"),
        ("1/4", "3/8"),
        ("5/8", "1/4"),
        ("5/8", "3/4"),
        ("5/8", "3/4"),
        ("3/8", "3/4"),
    ];
    for ((face, d), (s, t)) in cases.into_iter().zip(want) {
        let d3 = d.map(r);
        let gl = lookup_exact(&d3, CubeTable::Opengl).unwrap();
        assert_eq!(gl.face, face);
        assert_eq!((gl.s.clone(), gl.t.clone()), (q(s), q(t)), "{face:?}");
        let printed = lookup_exact(&d3, CubeTable::Printed).unwrap();
        let one = Rational::int(1);
        let turned = matches!(face, Face::PosX | Face::NegY | Face::PosZ);
        if turned {
            assert_eq!(printed.s, &one - &gl.s, "{face:?}");
            assert_eq!(printed.t, &one - &gl.t, "{face:?}");
        } else {
            assert_eq!((printed.s, printed.t), (gl.s, gl.t), "{face:?}");
        }
    }
    assert!(
        cube_map(&CubeInput {
            direction: vec![r(0), r(0), r(0)],
            table: CubeTable::Opengl
        })
        .is_err()
    );
    // Ties go to x, then y.
    assert_eq!(Face::of([1.0, 1.0, 1.0]), Some(Face::PosX));
    assert_eq!(Face::of([0.0, -1.0, 1.0]), Some(Face::NegY));
}

#[test]
fn object_linear_coordinates_by_hand() {
    // s = x/4 + 1/2 at P = (2, 1, 3): 1; t = z = 3, a distance since (0, 0, 1) is a unit.
    let r = texgen(&TexgenInput::default()).unwrap();
    assert_eq!(r.st, [Rational::int(1), Rational::int(3)]);
    assert_eq!(r.trace.result["st"], serde_json::json!([1.0, 3.0]));
    let msgs: Vec<&str> = r
        .trace
        .steps
        .iter()
        .map(|s| s.message.key.as_str())
        .collect();
    assert!(msgs.contains(&"tex.gen.msg.value") && msgs.contains(&"tex.gen.msg.distance"));
}

#[test]
fn perspective_correct_interpolation_matches_the_reference() {
    let d = data();
    for c in d["perspective"].as_array().unwrap() {
        let input = PerspectiveInput {
            z1: q(c["z1"].as_str().unwrap()),
            z2: q(c["z2"].as_str().unwrap()),
            s1: q(c["s1"].as_str().unwrap()),
            s2: q(c["s2"].as_str().unwrap()),
            beta: q(c["beta"].as_str().unwrap()),
            formula: PerspectiveFormula::Correct,
        };
        let r = perspective(&input).unwrap();
        assert_eq!(r.alpha, q(c["alpha"].as_str().unwrap()), "{input:?}");
        assert_eq!(r.s, q(c["s"].as_str().unwrap()), "{input:?}");
        assert_eq!(r.s_affine, q(c["s_affine"].as_str().unwrap()), "{input:?}");
    }
}

#[test]
fn the_printed_perspective_formula_is_wrong() {
    // z₁ = 1, z₂ = 4, β = ½: correct α = (½·1)/(½·4 + ½·1) = 1/5, S = 1/5 for S from 0 to 1,
    // affine ½. The printed form gives α = (2 − 1)/3 = 1/3.
    let input = PerspectiveInput::default();
    let r = perspective(&input).unwrap();
    assert_eq!(r.alpha, q("1/5"));
    assert_eq!(r.s, q("1/5"));
    assert_eq!(r.s_affine, q("1/2"));
    let p = perspective(&PerspectiveInput {
        formula: PerspectiveFormula::Printed,
        ..input.clone()
    })
    .unwrap();
    assert_eq!(p.alpha, q("1/3"));
    assert_eq!(p.correct_alpha, q("1/5"));
    // At β = 0 the printed form divides by zero.
    assert!(
        perspective(&PerspectiveInput {
            beta: Rational::int(0),
            formula: PerspectiveFormula::Printed,
            ..input.clone()
        })
        .is_err()
    );
    assert!(
        perspective(&PerspectiveInput {
            z1: Rational::int(0),
            ..input
        })
        .is_err()
    );
}

proptest! {
    #[test]
    fn the_fast_logarithm_is_within_its_bound(x in 1e-12f64..1e12) {
        prop_assert!((cg_core::texture::log2_fast(x) - x.log2()).abs() < 2e-5);
    }

    #[test]
    fn bilinear_weights_sum_to_one_and_stay_within_the_texels(
        w in 1u32..9, h in 1u32..9, s in -3.0f64..4.0, t in -3.0f64..4.0,
        ws in prop::bool::ANY, wt in prop::bool::ANY, seed in 0u64..1000,
    ) {
        let texels = (0..w * h)
            .map(|k| {
                let v = ((u64::from(k) * 37 + seed * 11) % 256) as f32;
                [v, 255.0 - v, v / 2.0, 255.0]
            })
            .collect();
        let img = Image::new(w, h, texels).unwrap();
        let wrap = |b| if b { Wrap::Repeat } else { Wrap::Clamp };
        let input = SampleInput {
            texture: TextureSource::Checker(1),
            s, t,
            filter: Filter::Bilinear,
            wrap_s: wrap(ws),
            wrap_t: wrap(wt),
        };
        let r = sample(&input, &img).unwrap();
        let taps = r.footprint.taps();
        let sum: f64 = taps.iter().map(|t| t.1).sum();
        prop_assert!((sum - 1.0).abs() < 1e-12);
        for ([i, j], wgt) in &taps {
            prop_assert!(*i < w && *j < h && *wgt >= 0.0);
        }
        let (lo, hi) = img.texels.iter().fold((f32::MAX, f32::MIN), |(a, b), t| (a.min(t[0]), b.max(t[0])));
        prop_assert!(r.color[0] >= f64::from(lo) - 1e-9 && r.color[0] <= f64::from(hi) + 1e-9);
    }

    #[test]
    fn repeat_is_periodic(s in -3.0f64..3.0, t in -3.0f64..3.0, k in -3i32..4) {
        let img = Image::checker(5).unwrap();
        let a = Texture::new(img.clone()).sample(s, t, 0.0, &Sampler::default());
        let b = Texture::new(img).sample(s + f64::from(k), t - f64::from(k), 0.0, &Sampler::default());
        for c in 0..4 {
            prop_assert!((a[c] - b[c]).abs() < 1e-3);
        }
    }
}
