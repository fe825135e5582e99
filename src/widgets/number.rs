//! Number editors that never lose what the user typed: the text stays while it does not parse,
//! with a red frame and the reason on hover.

use cg_core::Rational;

/// An exact number field: accepts `-1.25`, `2/3`. Returns true when the value changed.
pub fn rational_edit(ui: &mut egui::Ui, id: egui::Id, value: &mut Rational, label: &str) -> bool {
    let mut buffer: String = ui
        .data_mut(|d| d.get_temp::<String>(id))
        .unwrap_or_else(|| display(value));
    // Keep the buffer in step with changes from elsewhere (drags, presets).
    if Rational::parse(&buffer).ok() != Some(value.clone()) && !ui.memory(|m| m.has_focus(id)) {
        buffer = display(value);
    }
    let parsed = Rational::parse(&buffer);
    let bad = parsed.is_err();
    let edit = egui::TextEdit::singleline(&mut buffer)
        .id(id)
        .desired_width(52.0)
        .align(egui::Align2::RIGHT_CENTER);
    let edit = if bad {
        edit.text_color(ui.visuals().error_fg_color)
    } else {
        edit
    };
    let name = ui.label(label);
    let resp = ui.add(edit).labelled_by(name.id);
    if let Err(e) = &parsed {
        resp.on_hover_text(format!("{label}: {e}"));
    }
    let mut changed = false;
    if let Ok(r) = Rational::parse(&buffer)
        && r != *value
    {
        *value = r;
        changed = true;
    }
    ui.data_mut(|d| d.insert_temp(id, buffer));
    changed
}

/// How a rational is shown in an editor: the decimal if it terminates, else the fraction.
pub fn display(r: &Rational) -> String {
    r.terminating_decimal(6).unwrap_or_else(|| r.to_string())
}

/// An integer field with drag support.
pub fn int_edit(
    ui: &mut egui::Ui,
    value: &mut i64,
    range: std::ops::RangeInclusive<i64>,
    label: &str,
) -> bool {
    let name = ui.label(label);
    ui.add(egui::DragValue::new(value).range(range).speed(0.1))
        .labelled_by(name.id)
        .changed()
}
