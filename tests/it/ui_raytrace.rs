//! UI tests of the ray-tracing panel with `egui_kittest`: a click on a pixel of the traced
//! picture shows its ray tree, point in polygon counts its crossings, the slab test's pitfall
//! switch turns a miss into the false hit, the ray–sphere roots and the plane's one root, the
//! octree's tests against brute force, the ray-tree sum, a refused input's message in both
//! languages, the inputs kept across a restart; snapshots of every mode in both languages.

// Exact values (integers and fractions from exact arithmetic) are part of the contract.
#![allow(clippy::float_cmp)]

use cg_core::Lang;
use cg_core::raytrace::tracer::RayKind;
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use cg_workbench::panels::raytrace::{RtMode, RtOut};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};

use crate::common::{app, click_at, click_radio, harness, last_step, type_into};

fn out<'a>(h: &'a Harness<'static, WorkbenchApp>) -> Option<&'a RtOut> {
    h.state().panels.raytrace.shell.memo.ok().map(|r| &r.out)
}

/// Whether some node's label or value contains `part`.
fn has(h: &Harness<'static, WorkbenchApp>, part: &str) -> bool {
    h.root().children_recursive().any(|n| {
        let node = n.accesskit_node();
        node.label().is_some_and(|l| l.contains(part))
            || node.value().is_some_and(|v| v.contains(part))
    })
}

fn q(n: i128, d: i128) -> f64 {
    n as f64 / d as f64
}

#[test]
fn clicking_a_pixel_shows_its_ray_tree() {
    let mut h = harness(app(Lang::En, PanelId::Raytrace));
    // The default pixel lies on the glass sphere (object 2, k_s = 0.1, k_t = 0.85): a
    // reflected ray onto the checkered plane, a transmitted ray that runs on inside the glass
    // down to the depth limit 3, and a shadow ray towards the one light.
    let Some(RtOut::Tracer(t)) = out(&h) else {
        panic!("no ray tree")
    };
    let root = &t.tree.root;
    let hit = root
        .hit
        .as_ref()
        .unwrap_or_else(|| panic!("the primary ray misses"));
    assert_eq!(hit.what, "#2");
    assert_eq!((hit.ks, hit.kt), (0.1, 0.85));
    assert_eq!(hit.shadows.len(), 1);
    let paths: Vec<&str> = nodes(root).iter().map(|n| n.path.as_str()).collect();
    assert_eq!(paths, ["r", "trr", "trt", "tr", "tt", "t", ""]);
    // One table row per node, leaves first, the root last.
    assert_eq!(t.trace.table.rows.len(), paths.len());
    assert!(has(&h, "transmitted"));
    // A click on the mirror sphere (object 1, k_s = 0.8): its reflected ray meets the plane.
    let at = h
        .state()
        .panels
        .raytrace
        .screen_of_pixel(56, 56)
        .unwrap_or_else(|| panic!("the picture was not shown"));
    click_at(&mut h, at);
    assert_eq!(h.state().panels.raytrace.pixel, [56, 56]);
    let Some(RtOut::Tracer(t)) = out(&h) else {
        panic!("no ray tree")
    };
    let root = &t.tree.root;
    let hit = root
        .hit
        .as_ref()
        .unwrap_or_else(|| panic!("the primary ray misses"));
    assert_eq!((hit.what.as_str(), hit.ks, hit.kt), ("#1", 0.8, 0.0));
    let reflected = &root.children[0];
    assert_eq!(reflected.kind, RayKind::Reflected);
    assert_eq!(reflected.hit.as_ref().map(|h| h.what.as_str()), Some("#0"));
    assert_eq!(t.trace.table.rows.len(), 2);
    // I = I_local + k_s I_r, channel by channel, as the tracer summed it.
    let sum = hit.local + hit.ks * reflected.intensity;
    cg_core::assert_close!(f64::from(root.intensity.x), f64::from(sum.x), 1e-6);
}

fn nodes(
    n: &cg_core::raytrace::tracer::RayTreeNode,
) -> Vec<&cg_core::raytrace::tracer::RayTreeNode> {
    let mut out: Vec<_> = n.children.iter().flat_map(nodes).collect();
    out.push(n);
    out
}

#[test]
fn point_in_polygon_counts_the_crossings() {
    let mut h = harness(app(Lang::En, PanelId::Raytrace));
    click_radio(&mut h, "Point in polygon");
    assert_eq!(h.state().panels.raytrace.mode, RtMode::PointInPolygon);
    // The concave pentagon and S = (1, 2, 0): P1P2 is a sure hit, the notch vertex P3 = (1, 0)
    // after the move has neighbours with y = 2 and y = 2 and counts nothing: one crossing.
    let Some(RtOut::PointInPolygon(r)) = out(&h) else {
        panic!("no run")
    };
    assert_eq!((r.crossings, r.inside, r.dropped_axis), (1, true, 2));
    assert_eq!(r.vertices.len(), 1);
    assert!(!r.vertices[0].counted);
    // S = (5, 2, 0) lies right of the polygon: no crossing.
    type_into(&mut h, "S x", "5");
    let Some(RtOut::PointInPolygon(r)) = out(&h) else {
        panic!("no run")
    };
    assert_eq!((r.crossings, r.inside), (0, false));
}

#[test]
fn the_pitfall_switch_turns_the_slab_miss_into_a_false_hit() {
    let mut h = harness(app(Lang::En, PanelId::Raytrace));
    click_radio(&mut h, "Slab test");
    let slab = |h: &Harness<'static, WorkbenchApp>| match out(h) {
        Some(RtOut::Slab(s)) => (
            s.hit,
            s.correct_hit,
            s.alpha_min.as_ref().map(cg_core::Rational::to_f64),
            s.alpha_max.as_ref().map(cg_core::Rational::to_f64),
        ),
        _ => panic!("no slab run"),
    };
    // Box (1,1,1)–(3,3,3), V = (0, 0, 2), r = (1, 2, 0): x [1, 3], y [1/2, 3/2], z skipped.
    assert_eq!(slab(&h), (true, true, Some(1.0), Some(1.5)));
    // r = (1, 4, 0): y [1/4, 3/4], α_min = 1 > α_max = 3/4: a miss.
    type_into(&mut h, "r y", "4");
    assert_eq!(slab(&h), (false, false, Some(1.0), Some(q(3, 4))));
    h.get_by_label("pitfall: α_max ← max{…} (misprinted)")
        .click();
    h.run_steps(3);
    // α_max ← max{3, 3/4} = 3 ≥ α_min: the false hit, the correct answer still a miss.
    assert_eq!(slab(&h), (true, false, Some(1.0), Some(3.0)));
    last_step(&mut h);
    assert!(has(&h, "3/4"));
}

#[test]
fn the_sphere_has_two_roots_and_the_plane_one() {
    let mut h = harness(app(Lang::En, PanelId::Raytrace));
    click_radio(&mut h, "Intersection");
    let roots = |h: &Harness<'static, WorkbenchApp>| match out(h) {
        Some(RtOut::Intersect(r)) => (
            r.alphas
                .iter()
                .map(cg_core::foundations::Scalar::to_f64)
                .collect::<Vec<_>>(),
            r.hit.as_ref().map(cg_core::foundations::Scalar::to_f64),
        ),
        _ => panic!("no intersection"),
    };
    // a = 1, b = −10, c = 16, b² − 4ac = 36: α = 2 and 8, the hit at 2.
    assert_eq!(roots(&h), (vec![2.0, 8.0], Some(2.0)));
    // V at the centre: −3 and 3, only 3 lies in front.
    type_into(&mut h, "V z", "-5");
    assert_eq!(roots(&h), (vec![-3.0, 3.0], Some(3.0)));
    click_radio(&mut h, "plane");
    // The plane y = 0 keeps the ray: r = (0, 0, −1) runs parallel to it, n·r = 0, no root.
    assert_eq!(roots(&h), (vec![], None));
    // V = (0, 1, −5), r = (0, −1, −1): α = n·(P − V)/(n·r) = −1/−1 = 1.
    type_into(&mut h, "V y", "1");
    type_into(&mut h, "r y", "-1");
    assert_eq!(roots(&h), (vec![1.0], Some(1.0)));
}

#[test]
fn a_refused_input_shows_its_message_in_both_languages() {
    for (lang, sphere, text) in [
        (
            Lang::En,
            "Intersection",
            "the sphere's radius must be greater than 0",
        ),
        (
            Lang::De,
            "Schnittpunkt",
            "der Radius der Kugel muss größer als 0 sein",
        ),
    ] {
        let mut h = harness(app(lang, PanelId::Raytrace));
        click_radio(&mut h, sphere);
        type_into(&mut h, "R", "0");
        assert!(has(&h, text), "{lang:?}: no message");
        assert!(out(&h).is_none());
        // Text that is no number is kept in the field and changes nothing.
        type_into(&mut h, "R", "drei");
        assert!(has(&h, text));
    }
    // The zero direction of the octree's ray.
    let mut h = harness(app(Lang::En, PanelId::Raytrace));
    click_radio(&mut h, "Octree");
    for axis in ["r x", "r y", "r z"] {
        type_into(&mut h, axis, "0");
    }
    assert!(has(&h, "the direction r is the zero vector"));
}

#[test]
fn the_octree_tests_fewer_triangles_than_brute_force() {
    let mut h = harness(app(Lang::En, PanelId::Raytrace));
    click_radio(&mut h, "Octree");
    let Some(RtOut::Octree(r)) = out(&h) else {
        panic!("no octree run")
    };
    assert!(r.walk.hit.is_some());
    assert_eq!(r.walk.hit, r.walk.hit_brute_force);
    assert_eq!(r.walk.tests_brute_force, r.triangles.len());
    assert!(
        r.walk.tests < r.walk.tests_brute_force / 4,
        "{}",
        r.walk.tests
    );
    let sizes: Vec<usize> = r.series.iter().map(|s| s.brute_force).collect();
    assert_eq!(sizes, [20, 80, 320, 1280, 5120]);
    assert!(r.series.iter().all(|s| s.octree <= s.brute_force));
}

#[test]
fn the_ray_tree_sum_is_seven_eighths() {
    let mut h = harness(app(Lang::En, PanelId::Raytrace));
    click_radio(&mut h, "Ray-tree sum");
    let Some(RtOut::RaySum(r)) = out(&h) else {
        panic!("no sum")
    };
    // I_t = 3/5, I_r = 2/5 + 1/2·1/10 = 9/20, I = 1/2 + 1/2·9/20 + 1/4·3/5 = 7/8.
    assert_eq!(r.intensity.to_f64(), 0.875);
    // The background 0: I_r = 2/5, I = 1/2 + 1/5 + 3/20 = 17/20.
    type_into(&mut h, "background", "0");
    let Some(RtOut::RaySum(r)) = out(&h) else {
        panic!("no sum")
    };
    assert_eq!(r.intensity.to_f64(), q(17, 20));
}

#[test]
fn the_inputs_survive_a_restart() {
    let mut h = harness(app(Lang::En, PanelId::Raytrace));
    click_radio(&mut h, "Slab test");
    type_into(&mut h, "r y", "4");
    h.get_by_label("pitfall: α_max ← max{…} (misprinted)")
        .click();
    h.run_steps(3);
    let text = h.state().state_text();
    let back = WorkbenchApp::from_state_text(Some(&text));
    let p = &back.panels.raytrace;
    assert_eq!(p.mode, RtMode::Slab);
    assert!(p.slab.pitfall);
    assert_eq!(p.slab.direction[1].to_f64(), 4.0);
}

#[test]
fn raytrace_snapshots() {
    let mut results = egui_kittest::SnapshotResults::new();
    let modes = [
        ("tracer", "Ray tracer", "Raytracer"),
        ("pip", "Point in polygon", "Punkt im Polygon"),
        ("slab", "Slab test", "Slab-Test"),
        ("intersect", "Intersection", "Schnittpunkt"),
        ("octree", "Octree", "Octree"),
        ("sum", "Ray-tree sum", "Strahlbaum-Summe"),
    ];
    for (lang, tag) in [(Lang::De, "de"), (Lang::En, "en")] {
        let mut h = harness(app(lang, PanelId::Raytrace));
        for (name, en, de) in modes {
            click_radio(&mut h, if lang == Lang::De { de } else { en });
            last_step(&mut h);
            results.add(h.try_snapshot(format!("raytrace_{name}_{tag}")));
        }
    }
}
