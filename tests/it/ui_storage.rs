//! UI tests of the image-storage and blending panels with `egui_kittest`: a typed text
//! run-length encoded and the code decoded, the Huffman mode's codes, the DCT of the example
//! block and a painted cell, the blend of the preset and the strip count; snapshots at the last
//! step in both languages.

use cg_core::Lang;
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use cg_workbench::panels::blending::BlendingOut;
use cg_workbench::panels::storage::{StorageMode, StorageOut};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

use crate::common::{app, click_radio, harness, last_step, type_into};

fn storage_out<'a>(h: &'a Harness<'static, WorkbenchApp>) -> Option<&'a StorageOut> {
    h.state().panels.storage.shell.memo.ok().map(|r| &r.out)
}

#[test]
fn rle_encodes_the_typed_text_and_decodes_it() {
    let mut h = harness(app(Lang::En, PanelId::Storage));
    let code = |h: &Harness<'static, WorkbenchApp>| match storage_out(h) {
        Some(StorageOut::Rle(r)) => Some((r.code.clone(), r.text.clone())),
        _ => None,
    };
    assert_eq!(
        code(&h),
        Some(("H4ALLO".to_string(), "HAAAALLO".to_string()))
    );
    type_into(&mut h, "Text", "AAAB5555");
    assert_eq!(code(&h).map(|c| c.0), Some("3AB4\\5".to_string()));
    h.get_by_label("decode").click();
    h.run_steps(3);
    // The same text read as a code: 3 A's is "AAA", B, then the count 5555 without a symbol.
    assert!(h.state().panels.storage.rle.decode);
    assert!(storage_out(&h).is_none());
    type_into(&mut h, "Code", "3AB4\\5");
    assert_eq!(code(&h).map(|c| c.1), Some("AAAB5555".to_string()));
}

#[test]
fn huffman_and_dct_modes() {
    let mut h = harness(app(Lang::De, PanelId::Storage));
    click_radio(&mut h, "Huffman");
    let Some(StorageOut::Huffman(hf)) = storage_out(&h) else {
        panic!("no Huffman run")
    };
    assert_eq!(hf.bits(), 23);
    assert_eq!(hf.codes[&'A'], "0");
    click_radio(&mut h, "DCT (JPEG)");
    assert_eq!(h.state().panels.storage.mode, StorageMode::Dct);
    let Some(StorageOut::Dct(d)) = storage_out(&h) else {
        panic!("no DCT run")
    };
    assert_eq!(d.zigzag[..4], [-26, -3, 0, -3]);
    // A click on the original block paints its cell with the brush (255): row 2, column 3.
    assert_eq!(h.state().panels.storage.dct.block[19], 113);
    let at = h
        .state()
        .panels
        .storage
        .dct_cell_pos(19)
        .expect("canvas shown");
    h.hover_at(at);
    h.drag_at(at);
    h.run_steps(1);
    h.drop_at(at);
    h.run_steps(3);
    assert_eq!(h.state().panels.storage.dct.block[19], 255);
    let Some(StorageOut::Dct(d)) = storage_out(&h) else {
        panic!("no DCT run")
    };
    assert_eq!(d.block[2][3], 255);
}

#[test]
fn blending_preset_and_strip_count() {
    let mut h = harness(app(Lang::En, PanelId::Blending));
    let Some(BlendingOut::Blend(b)) = h.state().panels.blending.shell.memo.ok().map(|r| &r.out)
    else {
        panic!("no blend run")
    };
    let c: Vec<f64> = b.color().iter().map(cg_core::Rational::to_f64).collect();
    assert_eq!(c, [0.75, 0.4375, 0.25, 0.8125]);
    click_radio(&mut h, "Strips and fans");
    let Some(BlendingOut::Primitives(p)) =
        h.state().panels.blending.shell.memo.ok().map(|r| &r.out)
    else {
        panic!("no primitives run")
    };
    assert_eq!(p.vertices, 8);
    click_radio(&mut h, "fan");
    click_radio(&mut h, "list");
    let Some(BlendingOut::Primitives(p)) =
        h.state().panels.blending.shell.memo.ok().map(|r| &r.out)
    else {
        panic!("no primitives run")
    };
    assert_eq!(p.vertices, 18);
    // The framebuffer passes: the transparency scene has three, the motion blur six.
    click_radio(&mut h, "Framebuffer passes");
    let passes = |h: &Harness<'static, WorkbenchApp>| match h
        .state()
        .panels
        .blending
        .shell
        .memo
        .ok()
        .map(|r| &r.out)
    {
        Some(BlendingOut::Passes(x)) => x.passes.len(),
        _ => 0,
    };
    assert_eq!(passes(&h), 3);
    click_radio(&mut h, "motion blur");
    assert_eq!(passes(&h), 6);
}

#[test]
fn storage_and_blending_snapshots() {
    let mut results = egui_kittest::SnapshotResults::new();
    for (lang, tag, rle, strips) in [
        (Lang::De, "de", "Lauflänge", "Streifen und Fächer"),
        (Lang::En, "en", "Run-length", "Strips and fans"),
    ] {
        let mut h = harness(app(lang, PanelId::Storage));
        h.key_press(egui::Key::ArrowRight);
        h.run_steps(3);
        results.add(h.try_snapshot(format!("storage_rle_{tag}")));
        click_radio(&mut h, "Huffman");
        h.key_press(egui::Key::Home);
        h.run_steps(2);
        for _ in 0..3 {
            h.key_press(egui::Key::ArrowRight);
            h.run_steps(2);
        }
        results.add(h.try_snapshot(format!("storage_huffman_{tag}")));
        // Step 10: the third symbol decoded (R, bits 111).
        for _ in 0..6 {
            h.key_press(egui::Key::ArrowRight);
            h.run_steps(2);
        }
        results.add(h.try_snapshot(format!("storage_huffman_decode_{tag}")));
        click_radio(&mut h, "DCT (JPEG)");
        last_step(&mut h);
        results.add(h.try_snapshot(format!("storage_dct_{tag}")));
        let high = if lang == Lang::De {
            "High Color"
        } else {
            "High colour"
        };
        click_radio(&mut h, high);
        last_step(&mut h);
        results.add(h.try_snapshot(format!("storage_quantize_{tag}")));
        click_radio(&mut h, rle);
        let mut h = harness(app(lang, PanelId::Blending));
        last_step(&mut h);
        results.add(h.try_snapshot(format!("blending_blend_{tag}")));
        click_radio(&mut h, strips);
        h.key_press(egui::Key::Home);
        h.run_steps(2);
        for _ in 0..3 {
            h.key_press(egui::Key::ArrowRight);
            h.run_steps(2);
        }
        results.add(h.try_snapshot(format!("blending_strip_{tag}")));
        let (passes, mirror) = if lang == Lang::De {
            ("Framebuffer-Durchgänge", "Stencil-Spiegel")
        } else {
            ("Framebuffer passes", "stencil mirror")
        };
        click_radio(&mut h, passes);
        last_step(&mut h);
        results.add(h.try_snapshot(format!("blending_transparency_{tag}")));
        click_radio(&mut h, mirror);
        last_step(&mut h);
        results.add(h.try_snapshot(format!("blending_mirror_{tag}")));
    }
}
