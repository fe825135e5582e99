//! The single conversions ("legs") between two neighbouring models, each stepped as on paper:
//! the formula, the numbers substituted, the result.
//!
//! Every leg writes its pseudocode block into the trace and one step (and one row of the trace
//! table) per quantity a student writes down. The same code runs for the panel's other models,
//! so the traced and the untraced numbers can never disagree.

mod cie;
mod cmyk;
mod hue;
#[cfg(test)]
mod tests;

use crate::colour::matrix::RgbSpace;
use crate::colour::{CmykRule, Model};
use crate::i18n::Message;
use crate::trace::{Step, Table, Trace, Value};
use crate::value::Formula;
pub(super) use cie::{entry_names, matrix_tables};
use cie::{rgb_to_xyz, xyy_to_xyz, xyz_to_rgb, xyz_to_xyy};
use cmyk::{cmy_to_cmyk, cmy_to_rgb, cmyk_to_cmy, cmyk_to_rgb, rgb_to_cmy, rgb_to_cmyk};
use hue::{hls_to_rgb, hsi_to_rgb, hsv_to_rgb, rgb_to_hls, rgb_to_hsi, rgb_to_hsv};

/// Values within this distance of a bound of [0, 1] are rounding noise and snap to the bound.
pub(crate) const SNAP: f64 = 1e-9;

/// What a leg produced.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LegOut {
    /// The value in the target model's order.
    pub value: Vec<f64>,
    /// The hue of the result is undefined (grey or black); it was computed with 0.
    pub hue_undefined: bool,
    /// The chromaticity of the result is undefined (black); the white point was used.
    pub chromaticity_undefined: bool,
}

impl LegOut {
    fn plain(value: Vec<f64>) -> Self {
        Self {
            value,
            hue_undefined: false,
            chromaticity_undefined: false,
        }
    }
}

/// Builds the trace: pseudocode blocks, steps and the rows of the trace table.
pub(crate) struct Tracer {
    /// The trace being written.
    pub trace: Trace,
    /// Index of the current leg.
    pub leg: usize,
    label: String,
    base: usize,
}

/// The decimals of the trace's own texts (messages and the substituted column).
pub(crate) const DECIMALS: usize = Formula::DECIMALS;

/// The formula with the braces of its operands removed: `({max} + {min})/2` → `(max + min)/2`.
fn strip(template: &str) -> String {
    template.replace(['{', '}'], "")
}

/// The formula with the numbers substituted at the trace's places.
fn substitute(template: &str, args: &[(&str, f64)]) -> String {
    crate::value::substitute(template, args, DECIMALS)
}

/// The formula of `template` over `args`: the whole equation `q = … = value` when `q` is
/// given, the substituted formula alone when not.
pub(crate) fn formula(
    q: Option<&str>,
    template: &str,
    args: &[(&str, f64)],
    value: f64,
) -> Formula {
    Formula {
        quantity: q.map(str::to_string),
        template: template.to_string(),
        operands: args.iter().map(|(n, x)| ((*n).to_string(), *x)).collect(),
        value,
    }
}

impl Tracer {
    /// A tracer for a run with the given input.
    pub fn new(input: serde_json::Value) -> Self {
        let table = Table::new(
            "trace",
            "colour.table",
            &[
                ("leg", "colour.col.leg"),
                ("quantity", "colour.col.quantity"),
                ("formula", "colour.col.formula"),
                ("substituted", "colour.col.substituted"),
                ("value", "colour.col.value"),
            ],
        );
        let trace = Trace::new("colour", "colour.title", input, table);
        Self {
            trace,
            leg: 0,
            label: String::new(),
            base: 0,
        }
    }

    /// Starts a pseudocode block (one leg, or the input check) labelled `label`.
    pub fn block(&mut self, label: String, lines: &[&str]) {
        self.base = self.trace.pseudocode.len();
        self.trace
            .pseudocode
            .extend(lines.iter().map(|s| (*s).to_string()));
        self.label = label;
    }

    /// Appends a step with a row of the trace table.
    pub fn push(
        &mut self,
        line: Option<usize>,
        message: Message,
        q: &str,
        formula: &str,
        subst: &str,
        value: Value,
    ) {
        self.push_value(line, message, q, formula, Value::from(subst), value);
    }

    /// [`Tracer::push`] with the substituted formula as a value (a [`Formula`] that prints at
    /// the reader's decimals).
    fn push_value(
        &mut self,
        line: Option<usize>,
        message: Message,
        q: &str,
        formula: &str,
        subst: Value,
        value: Value,
    ) {
        let row = self.trace.table.rows.len();
        let mut step = Step {
            line: line.map(|l| self.base + l),
            message,
            ..Step::default()
        }
        .var(q, value.clone())
        .row(row);
        step.data.insert("leg".into(), serde_json::json!(self.leg));
        step.data.insert("quantity".into(), serde_json::json!(q));
        step.data.insert(
            "value".into(),
            serde_json::to_value(&value).unwrap_or(serde_json::Value::Null),
        );
        let s = self.trace.push(step);
        self.trace.table.push(
            Some(s),
            vec![
                Value::from(self.label.clone()),
                Value::from(q),
                Value::from(formula),
                subst,
                value,
            ],
        );
    }

    /// A computed quantity: `q = template(symbols) = template(numbers) = value`. The message
    /// `msg` gets the argument `eq` with that equation.
    pub fn calc(
        &mut self,
        line: usize,
        msg: Message,
        q: &str,
        template: &str,
        args: &[(&str, f64)],
        value: f64,
    ) -> f64 {
        let eq = formula(Some(q), template, args, value);
        let subst = formula(None, template, args, value);
        self.push_value(
            Some(line),
            msg.arg("eq", Value::Formula(Box::new(eq))),
            q,
            &strip(template),
            Value::Formula(Box::new(subst)),
            Value::from(value),
        );
        // The template and the operands, so a view can print the numbers at other decimals.
        if let Some(step) = self.trace.steps.last_mut() {
            step.data
                .insert("template".into(), serde_json::json!(template));
            let ops: Vec<serde_json::Value> = args
                .iter()
                .map(|(n, v)| serde_json::json!([n, v]))
                .collect();
            step.data
                .insert("operands".into(), serde_json::Value::Array(ops));
        }
        value
    }

    /// A decision or a fact: `q` takes `value` for the reason `formula`.
    pub fn fact(&mut self, line: usize, msg: Message, q: &str, formula: &str, value: Value) {
        self.push(Some(line), msg, q, formula, "", value);
    }

    /// Attaches a table to the last step.
    pub fn attach(&mut self, table: Table) {
        if let Some(s) = self.trace.steps.last_mut() {
            s.tables.push(table);
        }
    }
}

fn m(key: &str) -> Message {
    Message::new(key)
}

/// `(a, b, c)` as a tuple value.
pub(crate) fn tuple(v: &[f64]) -> Value {
    Value::tuple(v.iter().copied())
}

fn max3(v: [f64; 3]) -> f64 {
    v[0].max(v[1]).max(v[2])
}

fn min3(v: [f64; 3]) -> f64 {
    v[0].min(v[1]).min(v[2])
}

fn rgb3(v: &[f64]) -> [f64; 3] {
    [v[0], v[1], v[2]]
}

/// Snaps values within [`SNAP`] of 0 or 1 onto the bound and turns −0 into 0.
pub(crate) fn snap(x: f64) -> f64 {
    if x.abs() <= SNAP {
        0.0
    } else if (x - 1.0).abs() <= SNAP {
        1.0
    } else {
        x
    }
}

/// Runs the leg `from → to`. The caller guarantees that the pair is an edge of the model graph.
pub(crate) fn leg(
    t: &mut Tracer,
    from: Model,
    to: Model,
    v: &[f64],
    space: &RgbSpace,
    rule: CmykRule,
) -> LegOut {
    use Model::{Cmy, Cmyk, Hls, Hsi, Hsv, Rgb, Xyy, Xyz};
    match (from, to) {
        (Rgb, Cmy) => rgb_to_cmy(t, v),
        (Cmy, Rgb) => cmy_to_rgb(t, v),
        (Rgb, Cmyk) => rgb_to_cmyk(t, v, rule),
        (Cmyk, Rgb) => cmyk_to_rgb(t, v, rule),
        (Cmy, Cmyk) => cmy_to_cmyk(t, v, rule),
        (Cmyk, Cmy) => cmyk_to_cmy(t, v, rule),
        (Rgb, Hls) => rgb_to_hls(t, v),
        (Hls, Rgb) => hls_to_rgb(t, v),
        (Rgb, Hsv) => rgb_to_hsv(t, v),
        (Hsv, Rgb) => hsv_to_rgb(t, v),
        (Rgb, Hsi) => rgb_to_hsi(t, v),
        (Hsi, Rgb) => hsi_to_rgb(t, v),
        (Rgb, Xyz) => rgb_to_xyz(t, v, space),
        (Xyz, Rgb) => xyz_to_rgb(t, v, space),
        (Xyz, Xyy) => xyz_to_xyy(t, v, space.white),
        (Xyy, Xyz) => xyy_to_xyz(t, v),
        _ => LegOut::plain(v.to_vec()),
    }
}
