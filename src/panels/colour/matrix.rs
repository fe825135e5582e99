//! The matrix RGB ↔ XYZ in use: the choice, both directions (the entered one editable for a
//! user's matrix), the row sums and the white check of the pitfall, the primaries and the
//! determinant.

use super::{ColourPanel, number_edit, show_value};
use crate::panels::Env;
use crate::widgets::controls::{hint_button, radios};
use cg_core::Explain;
use cg_core::colour::{self, Mat3, MatrixChoice, MatrixDirection, Model, matrix};
use cg_core::i18n::text;
use cg_core::trace::format_decimal;

/// Digits of a matrix entry: the course's 0.17697 needs five.
fn entry(x: f64, decimals: usize) -> String {
    format_decimal(x, decimals.max(6))
}
pub(super) fn matrix_ui(panel: &mut ColourPanel, ui: &mut egui::Ui, env: Env) {
    let lang = env.lang;
    let ok = ui.visuals().text_color();
    let warn = ui.visuals().warn_fg_color;
    let err = ui.visuals().error_fg_color;
    {
        ui.horizontal_wrapped(|ui| {
            ui.label(
                egui::RichText::new(lang.pick("Matrix in use:", "Verwendete Matrix:")).strong(),
            );
            let current = panel.input.matrix.name();
            let custom = MatrixChoice::Custom {
                matrix: panel.custom,
                direction: panel.custom_direction,
            };
            for (c, k) in [
                (MatrixChoice::CieRgb, "colour.space.cie_rgb"),
                (MatrixChoice::Srgb, "colour.space.srgb"),
                (MatrixChoice::SrgbLinear, "colour.space.srgb_linear"),
                (custom, "colour.space.custom"),
            ] {
                if ui.radio(current == c.name(), text(k, lang)).clicked() {
                    panel.input.matrix = c;
                }
            }
        });
        let is_custom = matches!(panel.input.matrix, MatrixChoice::Custom { .. });
        if is_custom {
            ui.horizontal_wrapped(|ui| {
                ui.label(lang.pick(
                    "The entered matrix maps",
                    "Die eingegebene Matrix bildet ab:",
                ));
                let directions = [
                    (MatrixDirection::XyzToRgb, ("XYZ → RGB", "XYZ → RGB")),
                    (MatrixDirection::RgbToXyz, ("RGB → XYZ", "RGB → XYZ")),
                ];
                radios(ui, &mut panel.custom_direction, &directions, lang);
                ui.add_space(8.0);
                let loads = [
                    (
                        ("course matrix", "Kursmatrix"),
                        (
                            "XYZ → RGB of CIE RGB as the course prints it (four decimals)",
                            "XYZ → RGB von CIE-RGB, wie der Kurs sie druckt (vier Nachkommastellen)",
                        ),
                        matrix::CIE_RGB_RGB_FROM_XYZ_PRINTED,
                    ),
                    (
                        ("misprinted matrix (pitfall)", "falsch gedruckte Matrix (Falle)"),
                        (
                            "−0.875 at row 1, column 2 and a scaled second row",
                            "−0,875 in Zeile 1, Spalte 2 und eine skalierte zweite Zeile",
                        ),
                        matrix::PITFALL_RGB_FROM_XYZ,
                    ),
                ];
                for (label, hint, m) in loads {
                    if hint_button(ui, label, hint, lang) {
                        panel.custom = m;
                        panel.custom_direction = MatrixDirection::XyzToRgb;
                    }
                }
            });
        }
        ui.add_space(6.0);
        let space = colour::resolve_space(&panel.input.matrix);
        let given: Option<(MatrixDirection, Mat3)> =
            is_custom.then_some((panel.custom_direction, panel.custom));
        {
            for dir in [MatrixDirection::XyzToRgb, MatrixDirection::RgbToXyz] {
                ui.vertical(|ui| {
                    let title = match dir {
                        MatrixDirection::XyzToRgb => "XYZ → RGB  (rgb_from_xyz)",
                        MatrixDirection::RgbToXyz => "RGB → XYZ  (xyz_from_rgb)",
                    };
                    ui.label(egui::RichText::new(title).strong().monospace());
                    let edit = given.as_ref().is_some_and(|g| g.0 == dir);
                    let shown: Option<Mat3> = match (&space, dir) {
                        (Ok(s), MatrixDirection::XyzToRgb) => Some(s.rgb_from_xyz),
                        (Ok(s), MatrixDirection::RgbToXyz) => Some(s.xyz_from_rgb),
                        _ => None,
                    };
                    egui::Grid::new(("colour-matrix-grid", dir == MatrixDirection::XyzToRgb))
                        .num_columns(4)
                        .spacing([4.0, 3.0])
                        .show(ui, |ui| {
                            for i in 0..3 {
                                for j in 0..3 {
                                    if edit {
                                        ui.horizontal(|ui| {
                                            let name = format!("m{}{}", i + 1, j + 1);
                                            let l =
                                                ui.label(egui::RichText::new(&name).small().weak());
                                            number_edit(
                                                ui,
                                                egui::Id::unique(("colour-m", i, j)),
                                                &mut panel.custom[i][j],
                                                (l.id, 72.0),
                                                space.is_err(),
                                                lang,
                                            );
                                        });
                                    } else {
                                        let s = shown.map_or_else(
                                            || "—".to_string(),
                                            |m| entry(m[i][j], env.decimals),
                                        );
                                        ui.label(
                                            egui::RichText::new(format!("{s:>10}")).monospace(),
                                        );
                                    }
                                }
                                if dir == MatrixDirection::XyzToRgb
                                    && let Some(m) = shown
                                {
                                    let sum: f64 = m[i].iter().sum();
                                    let e_white =
                                        space.as_ref().is_ok_and(|s| s.white == matrix::WHITE_E);
                                    let good = (sum - 1.0).abs() < 5e-4;
                                    let s =
                                        format!("Σ = {}", format_decimal(sum, env.decimals.max(4)));
                                    let rich = egui::RichText::new(s).monospace();
                                    ui.label(if !e_white {
                                        rich.weak()
                                    } else if good {
                                        rich.color(ok)
                                    } else {
                                        rich.color(warn).strong()
                                    });
                                } else {
                                    ui.label("");
                                }
                                ui.end_row();
                            }
                        });
                });
                ui.add_space(6.0);
            }
        }
        ui.add_space(6.0);
        match &space {
            Ok(s) => {
                let white_name = if s.white == matrix::WHITE_E {
                    "E"
                } else {
                    "D65"
                };
                let rgb = show_value(Model::Rgb, &s.white_rgb, env.decimals.max(4));
                let line = if s.white_ok {
                    format!(
                        "{} {white_name} → RGB = {rgb} = (1, 1, 1) ✓",
                        lang.pick("White", "Weiß")
                    )
                } else {
                    format!(
                            "{} {white_name} → RGB = {rgb} ≠ (1, 1, 1): {}",
                            lang.pick("White", "Weiß"),
                            lang.pick(
                                "the rows do not sum to 1, the matrix is misprinted (white comes out tinted)",
                                "die Zeilensummen sind nicht 1, die Matrix ist falsch gedruckt (Weiß wird getönt)"
                            )
                        )
                };
                ui.label(egui::RichText::new(line).strong().color(if s.white_ok {
                    ok
                } else {
                    warn
                }));
                if let Some(pr) = s.primaries {
                    let pts: Vec<String> = ["R", "G", "B"]
                        .iter()
                        .zip(pr)
                        .map(|(n, xy)| {
                            format!(
                                "{n} ({}, {})",
                                format_decimal(xy[0], env.decimals),
                                format_decimal(xy[1], env.decimals)
                            )
                        })
                        .collect();
                    ui.label(format!(
                        "{}: {}",
                        lang.pick(
                            "Primaries (the columns of RGB → XYZ as chromaticities)",
                            "Primärvalenzen (die Spalten von RGB → XYZ als Farbarten)"
                        ),
                        pts.join(", ")
                    ));
                }
                ui.label(format!(
                    "det(XYZ → RGB) = {}",
                    format_decimal(matrix::det(&s.rgb_from_xyz), env.decimals.max(4))
                ));
                if s.transfer {
                    ui.label(lang.pick(
                            "sRGB values are gamma-encoded: each channel is decoded before the matrix, C = ((C′ + 0.055)/1.055)^2.4 (C′/12.92 for C′ ≤ 0.04045).",
                            "sRGB-Werte sind gamma-kodiert: jeder Kanal wird vor der Matrix dekodiert, C = ((C′ + 0,055)/1,055)^2,4 (C′/12,92 für C′ ≤ 0,04045).",
                        ));
                }
            }
            Err(e) => {
                ui.label(
                    egui::RichText::new(format!("⚠ {}", e.message().render(lang)))
                        .strong()
                        .color(err),
                );
            }
        }
        let uses = colour::path(panel.input.from, panel.input.to)
            .windows(2)
            .any(|w| {
                matches!(
                    (w[0], w[1]),
                    (Model::Rgb, Model::Xyz) | (Model::Xyz, Model::Rgb)
                )
            });
        ui.label(
                egui::RichText::new(if uses {
                    lang.pick(
                        "The chosen conversion uses this matrix.",
                        "Die gewählte Umrechnung verwendet diese Matrix.",
                    )
                } else {
                    lang.pick(
                        "The chosen conversion does not pass RGB ↔ XYZ; the matrix places the colour in the diagram.",
                        "Die gewählte Umrechnung führt nicht über RGB ↔ XYZ; die Matrix setzt die Farbe in die Normfarbtafel.",
                    )
                })
                .weak(),
            );
        ui.add_space(8.0);
        ui.label(lang.pick(
                "RGB and XYZ are two bases of the same space: XYZ = M·RGB, and the columns of M = RGB → XYZ are the primaries in XYZ. Multiplying by (1, 1, 1) adds up each row, so white E = (1, 1, 1) gives R = G = B = 1 exactly when every row of XYZ → RGB sums to 1. Check a printed matrix that way: it takes ten seconds.",
                "RGB und XYZ sind zwei Basen desselben Raums: XYZ = M·RGB, und die Spalten von M = RGB → XYZ sind die Primärvalenzen in XYZ. Die Multiplikation mit (1, 1, 1) addiert jede Zeile, also ergibt Weiß E = (1, 1, 1) genau dann R = G = B = 1, wenn jede Zeile von XYZ → RGB die Summe 1 hat. So prüft man eine gedruckte Matrix in zehn Sekunden.",
            ));
    }
    if let MatrixChoice::Custom { .. } = panel.input.matrix {
        panel.input.matrix = MatrixChoice::Custom {
            matrix: panel.custom,
            direction: panel.custom_direction,
        };
    }
}
