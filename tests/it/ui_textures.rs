//! UI tests of the textures panel with `egui_kittest`: a click on a pixel of the floor follows
//! it to its texels and mip level, the sampling, mip, cube-map and perspective modes compute
//! what the core computes (the pitfall switches included), the inputs survive a restart, and
//! snapshots of every mode in both languages.

#![allow(clippy::float_cmp)]

use cg_core::Lang;
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use cg_workbench::panels::textures::{TexMode, TexOut};
use egui_kittest::Harness;

use crate::common::{app, click_at, click_radio, harness, last_step};

fn out<'a>(h: &'a Harness<'static, WorkbenchApp>) -> Option<&'a TexOut> {
    h.state().panels.textures.shell.memo.ok().map(|r| &r.out)
}

/// What the sampler did at the followed pixel of the 3D view.
fn texel(h: &Harness<'static, WorkbenchApp>) -> cg_core::render::texturing::TexelTrace {
    let Some(TexOut::Scene(s)) = out(h) else {
        panic!("no pixel trace")
    };
    s.pixel
        .texel
        .clone()
        .unwrap_or_else(|| panic!("the pixel has no texel trace"))
}

#[test]
fn clicking_the_floor_follows_a_pixel_to_its_texels() {
    let mut h = harness(app(Lang::En, PanelId::Textures));
    // The default pixel lies on the far floor: minified, λ above 3, level 0 without mip-maps.
    let tx = texel(&h);
    assert_eq!(tx.kind, "image");
    assert!(tx.lambda > 3.0, "λ = {}", tx.lambda);
    assert_eq!(tx.levels.0, 0);
    assert_eq!(tx.texels.len(), 4);
    // A click near the bottom of the picture: a near pixel, magnified (λ < 0).
    let at = h
        .state()
        .panels
        .textures
        .screen_of_pixel(100, 145)
        .unwrap_or_else(|| panic!("no picture on screen"));
    click_at(&mut h, at);
    assert_eq!(h.state().panels.textures.scene.pixel, [100, 145]);
    let near = texel(&h);
    assert!(near.lambda < 0.0, "λ = {}", near.lambda);
    // With mip-maps between levels the far pixel uses two levels.
    let p = &mut h.state_mut().panels.textures;
    p.scene.pixel = [100, 73];
    p.scene.mip = cg_core::texture::MipMode::Linear;
    h.run_steps(3);
    let far = texel(&h);
    assert_eq!(far.levels.1, far.levels.0 + 1, "{:?}", far.levels);
    assert!(far.levels.0 >= 3);
}

#[test]
fn the_hand_modes_compute_what_the_core_computes() {
    let mut h = harness(app(Lang::En, PanelId::Textures));
    click_radio(&mut h, "Sampling");
    last_step(&mut h);
    let Some(TexOut::Sample(s)) = out(&h) else {
        panic!("no sample")
    };
    assert!((s.color[0] - 0.58 * 255.0).abs() < 1e-9);
    click_radio(&mut h, "Cube map");
    let Some(TexOut::Cube(c)) = out(&h) else {
        panic!("no lookup")
    };
    assert_eq!(
        (c.face.label(), c.s.to_string(), c.t.to_string()),
        ("−z", "3/8".into(), "1/4".into())
    );
    // The pitfall on the face +x: turned by 180°.
    {
        let p = &mut h.state_mut().panels.textures;
        p.cube.direction = [4, 1, -2].map(cg_core::Rational::int).to_vec();
        p.cube.table = cg_core::texture::cube::CubeTable::Printed;
    }
    h.run_steps(3);
    let Some(TexOut::Cube(c)) = out(&h) else {
        panic!("no lookup")
    };
    assert_eq!(
        (c.s.to_string(), c.t.to_string()),
        ("1/4".into(), "5/8".into())
    );
    assert_eq!(
        (c.correct.1.to_string(), c.correct.2.to_string()),
        ("3/4".into(), "3/8".into())
    );
    click_radio(&mut h, "Perspective-correct");
    let Some(TexOut::Perspective(r)) = out(&h) else {
        panic!("no interpolation")
    };
    assert_eq!(
        (r.alpha.to_string(), r.s_affine.to_string()),
        ("1/5".into(), "1/2".into())
    );
    click_radio(&mut h, "Mip level");
    let Some(TexOut::Mip(m)) = out(&h) else {
        panic!("no level")
    };
    assert_eq!((m.level_lo, m.level_hi), (2, 3));
    assert_eq!(h.state().panels.textures.mode, TexMode::Mip);
}

#[test]
fn the_inputs_survive_a_restart() {
    let mut panel = cg_workbench::panels::textures::TexturesPanel {
        mode: TexMode::Cube,
        ..Default::default()
    };
    panel.scene.pixel = [12, 34];
    panel.persp.z2 = cg_core::Rational::int(9);
    let json = serde_json::to_string(&panel).unwrap_or_default();
    let back: cg_workbench::panels::textures::TexturesPanel =
        serde_json::from_str(&json).unwrap_or_default();
    assert_eq!(back.mode, TexMode::Cube);
    assert_eq!(back.scene.pixel, [12, 34]);
    assert_eq!(back.persp.z2, cg_core::Rational::int(9));
    // A broken saved state is bounded by sanitize.
    let mut bad = back;
    bad.scene.pixel = [9999, 0];
    bad.mip.footprint = f64::NAN;
    let changed = bad.sanitize();
    assert!(
        changed.contains(&"pixel") && changed.contains(&"mip"),
        "{changed:?}"
    );
}

#[test]
fn textures_snapshots() {
    let mut results = egui_kittest::SnapshotResults::new();
    let modes = [
        ("scene", "3D view", "3D-Ansicht"),
        ("sample", "Sampling", "Abtasten"),
        ("mip", "Mip level", "Mip-Stufe"),
        ("cube", "Cube map", "Cube-Map"),
        ("texgen", "Object-linear", "Objektlinear"),
        (
            "perspective",
            "Perspective-correct",
            "Perspektivisch korrekt",
        ),
    ];
    for (lang, tag) in [(Lang::De, "de"), (Lang::En, "en")] {
        let mut h = harness(app(lang, PanelId::Textures));
        for (name, en, de) in modes {
            click_radio(&mut h, if lang == Lang::De { de } else { en });
            last_step(&mut h);
            results.add(h.try_snapshot(format!("textures_{name}_{tag}")));
        }
    }
}

/// The teapot carries the checkerboard on its patches: a pixel on its body samples the image
/// texture (four texels, bilinear), and the view is kept as a snapshot.
#[test]
fn the_teapot_is_textured_patch_by_patch() {
    let mut h = harness(app(Lang::En, PanelId::Textures));
    let p = &mut h.state_mut().panels.textures;
    p.scene.scene = cg_workbench::panels::textures::scene::TexScene::Teapot;
    p.scene.pixel = [100, 80];
    h.run_steps(3);
    let tx = texel(&h);
    assert_eq!(tx.kind, "image");
    assert_eq!(tx.texels.len(), 4);
    assert!(tx.st.iter().all(|c| (0.0..=1.0).contains(c)), "{:?}", tx.st);
    h.try_snapshot("textures_teapot_en")
        .unwrap_or_else(|e| panic!("{e}"));
}
