//! UI tests of the foundations panels with `egui_kittest`: the vector calculator (an
//! operation switched, a component typed, the plane and basis modes), refraction and the thin
//! lens (a preset with total internal reflection, a typed focal length); snapshots at the last
//! step in both languages.

// Exact values (integers and halves from exact arithmetic) are part of the contract.
#![allow(clippy::float_cmp)]

use cg_core::Lang;
use cg_core::foundations::vector::VectorValue;
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use cg_workbench::panels::optics::{OpticsMode, OpticsOut};
use cg_workbench::panels::vectors::{VectorsMode, VectorsOut};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

use crate::common::{app, click_radio, harness, last_step, type_into};

fn vector_value(h: &Harness<'static, WorkbenchApp>) -> Option<Vec<f64>> {
    match &h.state().panels.vectors.shell.memo.ok()?.out {
        VectorsOut::Vector(r) => match &r.value {
            VectorValue::Number(x) => Some(vec![x.to_f64()]),
            VectorValue::Vector(v) => {
                Some(v.iter().map(cg_core::foundations::Scalar::to_f64).collect())
            }
            VectorValue::Bool(b) => Some(vec![f64::from(u8::from(*b))]),
        },
        _ => None,
    }
}

#[test]
fn vectors_calculator_switches_operation_and_reads_typed_components() {
    let mut h = harness(app(Lang::En, PanelId::Vectors));
    // The first preset: (1, 2, 3)·(4, −5, 6) = 4 − 10 + 18 = 12.
    assert_eq!(vector_value(&h), Some(vec![12.0]));
    click_radio(&mut h, "u×v");
    // (2·6 − 3·(−5), 3·4 − 1·6, 1·(−5) − 2·4) = (27, 6, −13), by hand.
    assert_eq!(vector_value(&h), Some(vec![27.0, 6.0, -13.0]));
    // u = (0, 2, 3): (2·6 + 15, 3·4 − 0, 0 − 8) = (27, 12, −8).
    type_into(&mut h, "u x", "0");
    assert_eq!(vector_value(&h), Some(vec![27.0, 12.0, -8.0]));
    // A comma decimal and a fraction read as the same grammar: u x = 1/2.
    type_into(&mut h, "u x", "1/2");
    assert_eq!(vector_value(&h), Some(vec![27.0, 9.0, -10.5]));
    click_radio(&mut h, "Plane");
    assert_eq!(h.state().panels.vectors.mode, VectorsMode::Plane);
    let run = h.state().panels.vectors.shell.memo.ok().map(|r| &r.out);
    // The default plane p = (1, 0, 0), r₁ = e2, r₂ = e3: n = r₁×r₂ = (1, 0, 0), d = p·n̂ = 1.
    let Some(VectorsOut::Plane(pl)) = run else {
        panic!("no plane run")
    };
    let n: Vec<f64> = pl
        .normal
        .iter()
        .map(cg_core::foundations::Scalar::to_f64)
        .collect();
    assert_eq!(n, [1.0, 0.0, 0.0]);
    assert_eq!(pl.d.to_f64(), 1.0);
    click_radio(&mut h, "Change of basis");
    assert!(matches!(
        h.state().panels.vectors.shell.memo.ok().map(|r| &r.out),
        Some(VectorsOut::Basis(_))
    ));
}

#[test]
fn optics_total_internal_reflection_and_the_lens_image() {
    let mut h = harness(app(Lang::En, PanelId::Optics));
    let snell = |h: &Harness<'static, WorkbenchApp>| match h
        .state()
        .panels
        .optics
        .shell
        .memo
        .ok()
        .map(|r| &r.out)
    {
        Some(OpticsOut::Snell(s)) => Some((s.angle, s.total_internal_reflection, s.critical_angle)),
        _ => None,
    };
    // Air into water at 45°: sin θ₂ = sin 45°/1.333, θ₂ = 32.0367°.
    let (angle, tir, critical) = snell(&h).unwrap_or_else(|| panic!("no run"));
    cg_core::assert_close!(angle.unwrap_or(0.0), 32.0367, 1e-4);
    assert!(!tir && critical.is_none());
    // Flint glass into air at 60°: sin θ₂ = 1.62·sin 60° = 1.4030 > 1, θ_c = asin(1/1.62).
    type_into(&mut h, "n₁", "1.62");
    type_into(&mut h, "n₂", "1");
    type_into(&mut h, "θ₁ (°)", "60");
    let (angle, tir, critical) = snell(&h).unwrap_or_else(|| panic!("no run"));
    assert!(angle.is_none() && tir);
    cg_core::assert_close!(
        critical.unwrap_or(0.0),
        (1.0 / 1.62_f64).asin().to_degrees(),
        1e-9
    );
    click_radio(&mut h, "Thin lens");
    assert_eq!(h.state().panels.optics.mode, OpticsMode::Lens);
    // f = 2, g = 3: 1/b = 1/2 − 1/3 = 1/6, b = 6, m = −2.
    let lens = |h: &Harness<'static, WorkbenchApp>| match h
        .state()
        .panels
        .optics
        .shell
        .memo
        .ok()
        .map(|r| &r.out)
    {
        Some(OpticsOut::Lens(l)) => (
            l.image.as_ref().map(cg_core::Rational::to_f64),
            l.magnification.as_ref().map(cg_core::Rational::to_f64),
        ),
        _ => (None, None),
    };
    assert_eq!(lens(&h), (Some(6.0), Some(-2.0)));
    // In the focal plane there is no image.
    type_into(&mut h, "g", "2");
    assert_eq!(lens(&h), (None, None));
}

#[test]
fn foundations_snapshots() {
    let mut results = egui_kittest::SnapshotResults::new();
    for (lang, tag) in [(Lang::De, "de"), (Lang::En, "en")] {
        let mut h = harness(app(lang, PanelId::Vectors));
        click_radio(&mut h, "u×v");
        last_step(&mut h);
        results.add(h.try_snapshot(format!("vectors_cross_{tag}")));
        let mut h = harness(app(lang, PanelId::Optics));
        last_step(&mut h);
        results.add(h.try_snapshot(format!("optics_snell_{tag}")));
        let lens = if lang == Lang::De {
            "Dünne Linse"
        } else {
            "Thin lens"
        };
        click_radio(&mut h, lens);
        last_step(&mut h);
        results.add(h.try_snapshot(format!("optics_lens_{tag}")));
    }
}

#[test]
fn transform_product_normals_and_the_scene_graph() {
    use cg_workbench::panels::transform::{TransformMode, TransformOut};
    let mut h = harness(app(Lang::En, PanelId::Transform));
    let out = |h: &Harness<'static, WorkbenchApp>| {
        h.state()
            .panels
            .transform
            .shell
            .memo
            .ok()
            .map(|r| match &r.out {
                TransformOut::Compose(t) => t
                    .point
                    .iter()
                    .map(cg_core::foundations::Scalar::to_f64)
                    .collect(),
                TransformOut::Normal(n) => n
                    .normal
                    .iter()
                    .chain(&n.wrong)
                    .map(cg_core::foundations::Scalar::to_f64)
                    .collect(),
                TransformOut::SceneGraph(w) => vec![w.draws.len() as f64],
            })
            .unwrap_or_default()
    };
    // T(2,0,0)·Rz(90)·S(2,2,2)·(1, 0, 0, 1): S gives (2, 0, 0), Rz(90) (0, 2, 0), T (2, 2, 0).
    assert_eq!(out(&h), vec![2.0, 2.0, 0.0, 1.0]);
    // A vector (w = 0) is not moved by T: (0, 2, 0, 0).
    type_into(&mut h, "P w", "0");
    assert_eq!(out(&h), vec![0.0, 2.0, 0.0, 0.0]);
    click_radio(&mut h, "Normals");
    assert_eq!(h.state().panels.transform.mode, TransformMode::Normal);
    // S(2,1,1), n = (1, 1, 0): (A⁻¹)ᵀ n = (1/2, 1, 0); the wrong A·n = (2, 1, 0).
    assert_eq!(out(&h), vec![0.5, 1.0, 0.0, 2.0, 1.0, 0.0]);
    click_radio(&mut h, "Scene graph");
    // The table: a top and four legs sharing one leg node, five primitives.
    assert_eq!(out(&h), vec![5.0]);
}

#[test]
fn transform_snapshots() {
    let mut results = egui_kittest::SnapshotResults::new();
    for (lang, tag, normals, graph) in [
        (Lang::De, "de", "Normalen", "Szenengraph"),
        (Lang::En, "en", "Normals", "Scene graph"),
    ] {
        let mut h = harness(app(lang, PanelId::Transform));
        last_step(&mut h);
        results.add(h.try_snapshot(format!("transform_compose_{tag}")));
        // Step 4: the left-to-right reading, the model's frame after T·Rz·S; step 7: the
        // right-to-left reading after all three factors (each factor animated, then settled).
        h.key_press(egui::Key::Home);
        h.run_steps(2);
        for (step, name) in [(4, "model"), (7, "world")] {
            while h.state().panels.transform.shell.player.step + 1 < step {
                h.key_press(egui::Key::ArrowRight);
                h.run_steps(2);
            }
            h.run_steps(40);
            results.add(h.try_snapshot(format!("transform_{name}_reading_{tag}")));
        }
        click_radio(&mut h, normals);
        last_step(&mut h);
        results.add(h.try_snapshot(format!("transform_normals_{tag}")));
        click_radio(&mut h, graph);
        for _ in 0..9 {
            h.key_press(egui::Key::ArrowRight);
            h.run_steps(1);
        }
        h.run_steps(3);
        results.add(h.try_snapshot(format!("transform_scene_graph_{tag}")));
    }
}

#[test]
fn the_cross_product_pitfall_shows_both_brackets() {
    use egui_kittest::kittest::NodeT as _;
    let mut h = harness(app(Lang::En, PanelId::Vectors));
    click_radio(&mut h, "u×v");
    h.get_by_label("pitfall: (u×v)×w against u×(v×w)").click();
    h.run_steps(3);
    // The syllabus' counterexample u = e1, v = e3, w = e2: both sides are 0 though u ≠ w.
    for (name, text) in [
        ("u y", "0"),
        ("u z", "0"),
        ("v x", "0"),
        ("v y", "0"),
        ("v z", "1"),
    ] {
        type_into(&mut h, name, text);
    }
    let has = |h: &Harness<'static, WorkbenchApp>, part: &str| {
        h.root().children_recursive().any(|n| {
            let node = n.accesskit_node();
            node.label().is_some_and(|l| l.contains(part))
                || node.value().is_some_and(|v| v.contains(part))
        })
    };
    assert!(has(&h, "(u×v)×w = (0, 0, 0)   u×(v×w) = (0, 0, 0)"));
    assert!(has(&h, "equal here"));
    // u = (1, 2, 3), v = (0, 0, 1), w = e2: (u×v)×w = (2, −1, 0)×e2 = (0, 0, 2) and
    // u×(v×w) = u×(−1, 0, 0) = (0, −3, 2); the difference (0, −3, 0) = (w×u)×v.
    type_into(&mut h, "u y", "2");
    type_into(&mut h, "u z", "3");
    assert!(has(&h, "(u×v)×w = (0, 0, 2)   u×(v×w) = (0, -3, 2)"));
    assert!(has(&h, "= (w×u)×v = (0, -3, 0)"));
}
