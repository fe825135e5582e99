//! Number editors that never lose what the user typed: the text stays while it does not parse,
//! shown red with the reason on hover.
//!
//! One field, [`number_field`], edits any [`FieldNumber`]: exact numbers ([`Rational`]) and
//! decimals (`f64`). Both read the same grammar: integers, decimals with a point or a comma,
//! fractions `a/b`, a leading `−` or `-`.

use cg_core::trace::format_decimal;
use cg_core::{Lang, Rational};

/// Why a field's text is not a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldError {
    /// Not a number of the grammar.
    NotANumber,
    /// A fraction with denominator zero.
    DivisionByZero,
}

impl FieldError {
    /// The reason, in `lang`.
    pub fn text(self, lang: Lang) -> &'static str {
        match self {
            FieldError::NotANumber => lang.pick(
                "not a number (examples: 0.5, 0,5, −2/3)",
                "keine Zahl (Beispiele: 0.5, 0,5, −2/3)",
            ),
            FieldError::DivisionByZero => lang.pick("division by zero", "Division durch null"),
        }
    }
}

/// A number a field edits: how it reads from text and how it is shown.
pub trait FieldNumber: Sized {
    /// The number typed, or why it is not one.
    fn parse_field(text: &str) -> Result<Self, FieldError>;
    /// The number as the field shows it.
    fn show_field(&self) -> String;
    /// True when `other` is this very number (a typed text that reads as it is kept).
    fn same(&self, other: &Self) -> bool;
}

/// The field's text with the typographic minus and the decimal comma read as ASCII.
fn normalised(text: &str) -> String {
    text.trim().replace('−', "-").replace(',', ".")
}

impl FieldNumber for Rational {
    fn parse_field(text: &str) -> Result<Self, FieldError> {
        Rational::parse(&normalised(text)).map_err(|e| match e {
            cg_core::rational::RationalError::DivisionByZero => FieldError::DivisionByZero,
            _ => FieldError::NotANumber,
        })
    }

    fn show_field(&self) -> String {
        display(self)
    }

    fn same(&self, other: &Self) -> bool {
        self == other
    }
}

impl FieldNumber for f64 {
    fn parse_field(text: &str) -> Result<Self, FieldError> {
        let t = normalised(text);
        let t = t.trim_end_matches('°').trim();
        let x = match t.split_once('/') {
            Some((a, b)) => {
                let (a, b) = (a.trim().parse::<f64>(), b.trim().parse::<f64>());
                let (Ok(a), Ok(b)) = (a, b) else {
                    return Err(FieldError::NotANumber);
                };
                if b == 0.0 {
                    return Err(FieldError::DivisionByZero);
                }
                a / b
            }
            None => t.parse::<f64>().map_err(|_| FieldError::NotANumber)?,
        };
        if x.is_finite() {
            Ok(x)
        } else {
            Err(FieldError::NotANumber)
        }
    }

    fn show_field(&self) -> String {
        // `1/3` as written, not 0.333333 (which would not read back as 1/3).
        cg_core::value::small_fraction(*self, 6).unwrap_or_else(|| format_decimal(*self, 6))
    }

    fn same(&self, other: &Self) -> bool {
        self.to_bits() == other.to_bits()
    }
}

/// How a field is named for the reader and for screen readers.
#[derive(Debug, Clone, Copy)]
pub enum FieldName<'a> {
    /// A label drawn before the field.
    Shown(&'a str),
    /// No label drawn (a table or a sheet names the field); the accessible name, also shown on
    /// hover.
    Hidden(&'a str),
    /// Named by a widget drawn elsewhere.
    By(egui::Id),
}

/// The look of a number field.
pub struct Field<'a, T> {
    /// Where the typed text is kept between frames.
    pub id: egui::Id,
    /// Its name.
    pub name: FieldName<'a>,
    /// Its width in points.
    pub width: f32,
    /// Whether it takes exactly `width` and the interaction height (in a table cell).
    pub sized: bool,
    /// Marks a value the core refused: red text and a red frame.
    pub flagged: bool,
    /// How the value is written into the field.
    pub show: fn(&T) -> String,
    /// The language of the hover text.
    pub lang: Lang,
}

impl<'a, T: FieldNumber> Field<'a, T> {
    /// A field of `width` points named `name`, shown as the number shows itself.
    pub fn new(id: egui::Id, name: FieldName<'a>, width: f32, lang: Lang) -> Self {
        Self {
            id,
            name,
            width,
            sized: false,
            flagged: false,
            show: T::show_field,
            lang,
        }
    }
}

/// A number field: the value replaced when the text reads as another number; the text kept
/// (red, the reason on hover) while it does not read. Returns true when the value changed.
pub fn number_field<T: FieldNumber>(
    ui: &mut egui::Ui,
    value: &mut T,
    field: &Field<'_, T>,
) -> bool {
    let id = field.id;
    let mut buffer: String = ui
        .data_mut(|d| d.get_temp::<String>(id))
        .unwrap_or_else(|| (field.show)(value));
    // Keep the buffer in step with changes from elsewhere (drags, presets).
    let in_step = T::parse_field(&buffer).is_ok_and(|x| x.same(value));
    if !in_step && !ui.memory(|m| m.has_focus(id)) {
        buffer = (field.show)(value);
    }
    let parsed = T::parse_field(&buffer);
    let mut edit = egui::TextEdit::singleline(&mut buffer)
        .id(id)
        .desired_width(field.width)
        .align(egui::Align2::RIGHT_CENTER);
    if parsed.is_err() || field.flagged {
        edit = edit.text_color(ui.visuals().error_fg_color);
    }
    let (resp, name) = match field.name {
        FieldName::Shown(label) => {
            // `x_min^W` with its scripts; the label's name is the text as written.
            let label_id = crate::notation::label(ui, label, |t| t).id;
            (ui.add(edit).labelled_by(label_id), Some(label))
        }
        FieldName::Hidden(name) => (ui.add(edit).accessible_name(name), Some(name)),
        FieldName::By(label_id) => {
            let resp = if field.sized {
                ui.add_sized([field.width, ui.spacing().interact_size.y], edit)
            } else {
                ui.add(edit)
            };
            (resp.labelled_by(label_id), None)
        }
    };
    if field.flagged {
        ui.painter().rect_stroke(
            resp.rect.expand(1.0),
            3.0,
            egui::Stroke::new(1.5, ui.visuals().error_fg_color),
            egui::StrokeKind::Outside,
        );
    }
    match (&parsed, name) {
        (Err(e), Some(name)) => {
            resp.on_hover_text(format!("{name}: {}", e.text(field.lang)));
        }
        (Err(e), None) => {
            resp.on_hover_text(e.text(field.lang));
        }
        (Ok(_), Some(name)) if matches!(field.name, FieldName::Hidden(_)) => {
            resp.on_hover_text(name);
        }
        _ => {}
    }
    let mut changed = false;
    if let Ok(x) = parsed
        && !x.same(value)
    {
        *value = x;
        changed = true;
    }
    ui.data_mut(|d| d.insert_temp(id, buffer));
    changed
}

/// A number field with its label before it: exact numbers accept `-1.25`, `0,5`, `2/3`,
/// decimals `1.333`, `1,333`, `4/3`. Returns true when the value changed.
pub fn labelled_edit<T: FieldNumber>(
    ui: &mut egui::Ui,
    id: egui::Id,
    value: &mut T,
    label: &str,
    lang: Lang,
) -> bool {
    number_field(
        ui,
        value,
        &Field::new(id, FieldName::Shown(label), 52.0, lang),
    )
}

/// [`labelled_edit`] of an exact number.
pub fn rational_edit(
    ui: &mut egui::Ui,
    id: egui::Id,
    value: &mut Rational,
    label: &str,
    lang: Lang,
) -> bool {
    labelled_edit(ui, id, value, label, lang)
}

/// How a rational is shown in an editor: the decimal if it terminates, else the fraction.
pub fn display(r: &Rational) -> String {
    r.terminating_decimal(6).unwrap_or_else(|| r.to_string())
}

/// An integer field with drag support within `range`, named by a label before it.
pub fn int_edit<T: egui::emath::Numeric>(
    ui: &mut egui::Ui,
    value: &mut T,
    range: std::ops::RangeInclusive<T>,
    label: &str,
) -> bool {
    let drag = egui::DragValue::new(value).range(range).speed(0.1);
    super::controls::labelled_drag(ui, label, drag).changed()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_grammar_for_exact_and_decimal_fields() {
        for (text, x) in [
            ("0.5", 0.5),
            ("0,5", 0.5),
            ("−2/3", -2.0 / 3.0),
            (" 3 ", 3.0),
            ("-1.25", -1.25),
        ] {
            assert_eq!(f64::parse_field(text), Ok(x), "{text}");
            let r = Rational::parse_field(text).map(|r| r.to_f64());
            assert_eq!(r, Ok(x), "{text}");
        }
        assert_eq!(f64::parse_field("120°"), Ok(120.0));
        for bad in ["", "a", "1/", "1..2", "inf", "NaN"] {
            assert_eq!(f64::parse_field(bad), Err(FieldError::NotANumber), "{bad}");
            assert!(Rational::parse_field(bad).is_err(), "{bad}");
        }
        assert_eq!(f64::parse_field("1/0"), Err(FieldError::DivisionByZero));
        assert_eq!(
            Rational::parse_field("1/0"),
            Err(FieldError::DivisionByZero)
        );
        assert!(0.0_f64.same(&0.0) && !0.0_f64.same(&-0.0));
    }
}
