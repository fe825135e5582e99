//! Robustness of every panel: each button, radio button, checkbox and toggle of a panel is
//! clicked once, in order, at the first and at the last step of the trace, and the panel must
//! keep drawing (a panic fails the test) and keep a valid step.

use cg_core::Lang;
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT as _, Queryable as _};

fn harness(panel: PanelId, lang: Lang) -> Harness<'static, WorkbenchApp> {
    let mut app = WorkbenchApp::default();
    app.settings.lang = lang;
    app.settings.panel = panel;
    crate::common::harness(app)
}

/// Labels that leave the panel or change the whole app; the other tests cover them.
const SKIP: &[&str] = &[
    "File",
    "Datei",
    "Step",
    "Schritt",
    "View",
    "Ansicht",
    "Help",
    "Hilfe",
    "Export",
    "DE",
    "EN",
    "Hide lesson",
    "Lektion ausblenden",
];

/// The clickable widgets now shown inside the central area, as (role, label).
fn clickables(h: &Harness<'static, WorkbenchApp>) -> Vec<(Role, String)> {
    let mut out = Vec::new();
    for role in [Role::Button, Role::RadioButton, Role::CheckBox, Role::Tab] {
        for node in h.query_all(By::new().role(role)) {
            let Some(label) = node.accesskit_node().label() else {
                continue;
            };
            // The navigation on the left switches panels: not this test's business.
            let in_nav = h
                .query_all(By::new().label(&label))
                .any(|n| n.rect().max.x < 200.0);
            if label.is_empty() || SKIP.contains(&label.as_str()) || in_nav {
                continue;
            }
            out.push((role, label));
        }
    }
    out.dedup();
    out
}

/// The player's "Step k / N" ("Schritt k / N") as (k, N), when a trace is shown.
fn shown_step(h: &Harness<'static, WorkbenchApp>) -> Option<(usize, usize)> {
    h.query_all(By::new().include_labels())
        .filter_map(|n| {
            let node = n.accesskit_node();
            node.label().or_else(|| node.value())
        })
        .find_map(|l| {
            let rest = l
                .strip_prefix("Step ")
                .or_else(|| l.strip_prefix("Schritt "))?;
            let (k, n) = rest.split_once(" / ")?;
            Some((k.trim().parse().ok()?, n.trim().parse().ok()?))
        })
}

fn monkey(panel: PanelId, lang: Lang) -> usize {
    let mut h = harness(panel, lang);
    let targets = clickables(&h);
    assert!(shown_step(&h).is_some(), "{panel:?} shows its step");
    assert!(targets.len() >= 3, "{panel:?}: only {targets:?}");
    let mut clicked = 0;
    for (k, (role, label)) in targets.iter().enumerate() {
        // Alternate between the first and the last step before each click.
        h.key_press(if k % 2 == 0 {
            egui::Key::End
        } else {
            egui::Key::Home
        });
        h.run_steps(2);
        let Some(node) = h.query_all(By::new().role(*role).label(label)).next() else {
            continue; // the previous click removed it
        };
        node.click();
        h.run_steps(4);
        clicked += 1;
        assert_eq!(h.state().settings.panel, panel, "{label} left the panel");
        // The step shown stays inside the (possibly new) trace.
        if let Some((k, n)) = shown_step(&h) {
            assert!(
                (1..=n).contains(&k),
                "{panel:?} after {label}: step {k} / {n}"
            );
        }
    }
    clicked
}

/// Opens every combo box of the panel and picks each of its entries in turn, at the last step.
fn every_choice(panel: PanelId, lang: Lang) -> usize {
    let mut h = harness(panel, lang);
    let combos: Vec<String> = h
        .query_all(By::new().role(Role::ComboBox))
        .filter_map(|n| n.accesskit_node().label())
        .filter(|l| !l.is_empty())
        .collect();
    let mut picked = 0;
    for combo in &combos {
        let open = |h: &mut Harness<'static, WorkbenchApp>| {
            h.get_by_role_and_label(Role::ComboBox, combo).click();
            h.run_steps(3);
        };
        let before: Vec<String> = h
            .query_all(By::new())
            .filter_map(|n| n.accesskit_node().label())
            .collect();
        open(&mut h);
        let entries: Vec<String> = h
            .query_all(By::new().role(Role::Button))
            .filter_map(|n| n.accesskit_node().label())
            .filter(|l| !l.is_empty() && !before.contains(l))
            .collect();
        // Close again before picking one by one.
        h.key_press(egui::Key::Escape);
        h.run_steps(2);
        for entry in &entries {
            h.key_press(egui::Key::End);
            h.run_steps(2);
            open(&mut h);
            let Some(node) = h
                .query_all(By::new().role(Role::Button).label(entry))
                .next()
            else {
                continue;
            };
            node.click();
            h.run_steps(4);
            picked += 1;
            if let Some((k, n)) = shown_step(&h) {
                assert!(
                    (1..=n).contains(&k),
                    "{panel:?} after {entry}: step {k} / {n}"
                );
            }
            assert_eq!(h.state().settings.panel, panel, "{entry} left the panel");
        }
    }
    picked
}

#[test]
fn every_preset_and_choice_of_every_panel_can_be_picked() {
    for (i, panel) in PanelId::ALL.iter().enumerate() {
        let lang = if i % 2 == 0 { Lang::De } else { Lang::En };
        let picked = every_choice(*panel, lang);
        eprintln!("{panel:?}: {picked} choices picked");
        assert!(picked >= 2, "{panel:?}: {picked} choices");
    }
}

#[test]
fn every_control_of_every_panel_can_be_clicked() {
    for (i, panel) in PanelId::ALL.iter().enumerate() {
        let lang = if i % 2 == 0 { Lang::En } else { Lang::De };
        let clicked = monkey(*panel, lang);
        eprintln!("{panel:?}: {clicked} controls clicked");
        assert!(clicked >= 3, "{panel:?}: {clicked} clicks");
    }
}
