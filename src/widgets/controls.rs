//! Rows of controls the panels share: radio choices, buttons with a hint, rows of exact fields.
//! Every text comes as an English and a German pair and is picked in the reader's language.

use super::number::{Field, FieldName, FieldNumber, number_field, rational_edit};
use cg_core::{Lang, Rational};

/// A text in English and German.
pub type Both<'a> = (&'a str, &'a str);

/// Shows a widget per item with `show` and tells whether any changed. Every item is shown,
/// also after the first change (`Iterator::any` would stop there and drop the rest of the row).
pub fn any_changed<I: IntoIterator>(items: I, mut show: impl FnMut(I::Item) -> bool) -> bool {
    let mut changed = false;
    for item in items {
        changed |= show(item);
    }
    changed
}

/// One radio button per choice for `value`; true when the choice changed.
pub fn radios<T: PartialEq + Copy>(
    ui: &mut egui::Ui,
    value: &mut T,
    choices: &[(T, Both<'_>)],
    lang: Lang,
) -> bool {
    any_changed(choices, |&(choice, (en, de))| {
        ui.radio_value(value, choice, lang.pick(en, de)).changed()
    })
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

/// A label, then `drag` named by it for screen readers; the drag value's response.
pub fn labelled_drag(ui: &mut egui::Ui, label: &str, drag: egui::DragValue<'_>) -> egui::Response {
    let l = ui.label(label);
    ui.add(drag).labelled_by(l.id)
}

/// A combo box titled `title` choosing `value` among `choices`, showing the chosen one's name;
/// true when the choice changed. The choices may be of another type than the value (names of
/// scenes for a `String`).
pub fn choice_combo<V: PartialEq<C>, C: Copy + Into<V>>(
    ui: &mut egui::Ui,
    salt: &str,
    (en, de): Both<'_>,
    value: &mut V,
    choices: &[(C, Both<'_>)],
    lang: Lang,
) -> bool {
    let current = choices
        .iter()
        .find(|(c, _)| *value == *c)
        .map_or("", |(_, (en, de))| lang.pick(en, de));
    let mut changed = false;
    egui::ComboBox::new(salt, lang.pick(en, de))
        .selected_text(current)
        .show_ui(ui, |ui| {
            for &(c, (en, de)) in choices {
                if ui
                    .selectable_label(*value == c, lang.pick(en, de))
                    .clicked()
                {
                    *value = c.into();
                    changed = true;
                }
            }
        });
    changed
}

/// A button with a hint on hover; true when it was clicked.
pub fn hint_button(ui: &mut egui::Ui, (en, de): Both<'_>, hint: Both<'_>, lang: Lang) -> bool {
    ui.button(lang.pick(en, de))
        .on_hover_text(lang.pick(hint.0, hint.1))
        .clicked()
}

/// One checkbox per `(flag, label)`; true when any changed.
pub fn checkboxes(ui: &mut egui::Ui, flags: &mut [(&mut bool, Both<'_>)], lang: Lang) -> bool {
    any_changed(flags.iter_mut(), |(flag, (en, de))| {
        ui.checkbox(flag, lang.pick(en, de)).changed()
    })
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
    any_changed(values.iter_mut().zip(names).enumerate(), |(i, (v, n))| {
        rational_edit(ui, id.with(i), v, n, lang)
    })
}

/// The fields of a tuple after its opening bracket: `a, b, c)`, each shown by `edit(ui, i,
/// value)`, a comma after each but the last, the closing bracket after that. True when any
/// changed.
pub fn tuple_fields<T: FieldNumber>(
    ui: &mut egui::Ui,
    values: &mut [T],
    mut edit: impl FnMut(&mut egui::Ui, usize, &mut T) -> bool,
) -> bool {
    let n = values.len();
    any_changed(values.iter_mut().enumerate(), |(i, v)| {
        let changed = edit(ui, i, v);
        ui.label(if i + 1 < n { "," } else { ")" });
        changed
    })
}

/// The clipping window (or the world window) `x_min, y_min, x_max, y_max` under the title
/// "Window", its fields named `names`, their ids `id.with(i)`; true when any changed.
pub fn window_row(
    ui: &mut egui::Ui,
    id: egui::Id,
    window: &mut [Rational],
    names: &[&str; 4],
    lang: Lang,
) -> bool {
    rational_row(ui, lang.pick("Window", "Fenster"), id, window, names, lang)
}

/// `name = (a, b, c)`: a vector of exact fields named `name x`, `name y`, `name z` for screen
/// readers (the tuple shows the names once); their ids `id.with(i)`. True when any changed.
pub fn vector_row<T: FieldNumber>(
    ui: &mut egui::Ui,
    name: &str,
    id: egui::Id,
    values: &mut [T],
    lang: Lang,
) -> bool {
    ui.horizontal(|ui| {
        crate::notation::label(ui, &format!("{name} = ("), egui::RichText::strong);
        ui.spacing_mut().item_spacing.x = 2.0;
        tuple_fields(ui, values, |ui, i, v| {
            let axis = ["x", "y", "z", "w"].get(i).copied().unwrap_or("?");
            let label = format!("{name} {axis}");
            number_field(
                ui,
                v,
                &Field::new(id.with(i), FieldName::Hidden(&label), 44.0, lang),
            )
        })
    })
    .inner
}
