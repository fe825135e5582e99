//! Rows of controls the panels share: radio choices, buttons with a hint, rows of exact fields.
//! Every text comes as an English and a German pair and is picked in the reader's language.

use super::number::{Field, FieldName, number_field, rational_edit};
use cg_core::{Lang, Rational};

/// A text in English and German.
pub type Both<'a> = (&'a str, &'a str);

/// One radio button per choice for `value`; true when the choice changed.
pub fn radios<T: PartialEq + Copy>(
    ui: &mut egui::Ui,
    value: &mut T,
    choices: &[(T, Both<'_>)],
    lang: Lang,
) -> bool {
    let mut changed = false;
    for &(choice, (en, de)) in choices {
        changed |= ui.radio_value(value, choice, lang.pick(en, de)).changed();
    }
    changed
}

/// A strong title, then [`radios`] for `value`; true when the choice changed.
pub fn titled_radios<T: PartialEq + Copy>(
    ui: &mut egui::Ui,
    (en, de): Both<'_>,
    value: &mut T,
    choices: &[(T, Both<'_>)],
    lang: Lang,
) -> bool {
    ui.label(egui::RichText::new(lang.pick(en, de)).strong());
    radios(ui, value, choices, lang)
}

/// A button with a hint on hover; true when it was clicked.
pub fn hint_button(ui: &mut egui::Ui, (en, de): Both<'_>, hint: Both<'_>, lang: Lang) -> bool {
    ui.button(lang.pick(en, de))
        .on_hover_text(lang.pick(hint.0, hint.1))
        .clicked()
}

/// One checkbox per `(flag, label)`; true when any changed.
pub fn checkboxes(ui: &mut egui::Ui, flags: &mut [(&mut bool, Both<'_>)], lang: Lang) -> bool {
    let mut changed = false;
    for (flag, (en, de)) in flags.iter_mut() {
        changed |= ui.checkbox(flag, lang.pick(en, de)).changed();
    }
    changed
}

/// A strong label and an exact field per value, named by `names`, their ids `id.with(i)`;
/// true when any changed.
pub fn rational_row(
    ui: &mut egui::Ui,
    title: &str,
    id: egui::Id,
    values: &mut [Rational],
    names: &[&str],
    lang: Lang,
) -> bool {
    ui.label(egui::RichText::new(title).strong());
    let mut changed = false;
    for (i, (v, n)) in values.iter_mut().zip(names).enumerate() {
        changed |= rational_edit(ui, id.with(i), v, n, lang);
    }
    changed
}

/// `name = (a, b, c)`: a vector of exact fields named `name x`, `name y`, `name z` for screen
/// readers (the tuple shows the names once); their ids `id.with(i)`. True when any changed.
pub fn vector_row(
    ui: &mut egui::Ui,
    name: &str,
    id: egui::Id,
    values: &mut [Rational],
    lang: Lang,
) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label(egui::RichText::new(format!("{name} = (")).strong());
        ui.spacing_mut().item_spacing.x = 2.0;
        let n = values.len();
        for (i, v) in values.iter_mut().enumerate() {
            let axis = ["x", "y", "z", "w"].get(i).copied().unwrap_or("?");
            let label = format!("{name} {axis}");
            let field = Field::new(id.with(i), FieldName::Hidden(&label), 44.0, lang);
            changed |= number_field(ui, v, &field);
            ui.label(if i + 1 < n { "," } else { ")" });
        }
    });
    changed
}
