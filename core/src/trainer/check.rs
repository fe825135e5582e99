//! Checking a student's cells against a trace: what counts as the same answer.
//!
//! The rules (the lesson "How tasks are checked" says them in words):
//! - a number in any equal form: `4`, `4.0`, ` 4 `, `7/3`, `14/6`, a decimal comma in a single
//!   number (`0,5`), the minus sign `−` or `-`;
//! - a decimal equals a value that is not exact in decimals when it lies within half a unit of
//!   the task's stated places (`0.67` or `0.667` for `2/3` at two places);
//! - an integer answer must be the integer;
//! - angles (hues) modulo 360°, and "undefined" where the hue is undefined (`S = 0`);
//! - tuples with or without spaces and brackets, components separated by commas (or by
//!   semicolons, then a decimal comma is allowed inside);
//! - the edges taken in or removed at a scanline in any order (a set);
//! - words and labels case-insensitively, in English or German (`E`, `NE`, `in → out`,
//!   `innen → außen`, `✓`/`ja`/`yes`).

use super::{CellRole, Topic, roles, task_tables};
use crate::export::csv_value_in;
use crate::i18n::{Lang, Message};
use crate::trace::{Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// The verdict on one cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum CellVerdict {
    /// Given in the task: nothing to check.
    Given,
    /// Left empty by the student.
    Empty,
    /// Equal to the trace's value.
    Right,
    /// Not equal.
    Wrong,
}

/// The first cell in reading order that is not right.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FirstWrong {
    /// The table's index on the sheet.
    pub table: usize,
    /// The row's index, from 0.
    pub row: usize,
    /// The column's index, from 0.
    pub column: usize,
    /// The right value, as the CSV export writes it.
    pub expected: String,
    /// What the student wrote.
    pub got: String,
    /// The step of the trace this cell belongs to, in words, and what was expected.
    pub explanation: String,
}

/// The check of one task.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TaskReport {
    /// The task's id.
    pub id: String,
    /// Every counted cell right.
    pub correct: bool,
    /// Cells counted: every asked cell, and each working cell the student filled.
    pub cells: usize,
    /// Of those, right.
    pub right: usize,
    /// The first counted cell that is not right, in reading order (tables, rows, columns).
    pub first_wrong: Option<FirstWrong>,
}

/// How a cell's value is compared.
#[allow(clippy::struct_excessive_bools)] // four independent ways of comparing
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
struct Kind {
    /// An angle in degrees: equal modulo 360°.
    angle: bool,
    /// "undefined" is right as well (the hue of a grey).
    undefined_ok: bool,
    /// A set written as a list: any order (the edges taken in or removed at a scanline).
    unordered: bool,
    /// A code or a symbol: exactly as written, case and leading zeros included (`4A` is not
    /// `4a`, the Huffman code `010` is not `10`).
    verbatim: bool,
}

fn cell_kind(topic: Topic, table: &Table, row: usize, column: usize) -> Kind {
    if matches!(topic, Topic::Rle | Topic::Huffman) {
        let key = table.columns.get(column).map_or("", |c| c.key.as_str());
        return Kind {
            verbatim: matches!(
                key,
                "symbol" | "written" | "left" | "right" | "node" | "code"
            ),
            ..Kind::default()
        };
    }
    if topic == Topic::Scanline {
        let key = table.columns.get(column).map_or("", |c| c.key.as_str());
        return Kind {
            unordered: table.id == "trace" && matches!(key, "taken_in" | "removed"),
            ..Kind::default()
        };
    }
    if topic != Topic::Color {
        return Kind::default();
    }
    let key = |k: &str| table.columns.iter().position(|c| c.key == k);
    let cell = |c: Option<usize>| {
        c.and_then(|c| table.rows.get(row).and_then(|r| r.cells.get(c)))
            .map(|v| v.format(6))
            .unwrap_or_default()
    };
    if key("value") != Some(column) {
        return Kind::default();
    }
    let quantity = cell(key("quantity"));
    let angle = quantity == "H" || quantity.starts_with("h_");
    let formula = cell(key("formula"));
    Kind {
        angle,
        undefined_ok: angle && (formula.contains("S = 0") || formula.contains("max = min")),
        ..Kind::default()
    }
}

/// The verdict on every cell of `table` (the `index`-th of a task of `topic`) for `answers`
/// (rows of cells; missing rows or cells count as empty).
pub fn check_table(
    topic: Topic,
    index: usize,
    table: &Table,
    answers: &[Vec<String>],
) -> Vec<Vec<CellVerdict>> {
    let places = topic.places();
    roles(topic, index, table)
        .iter()
        .enumerate()
        .map(|(r, row_roles)| {
            row_roles
                .iter()
                .enumerate()
                .map(|(c, role)| {
                    if *role == CellRole::Given {
                        return CellVerdict::Given;
                    }
                    let got = answers
                        .get(r)
                        .and_then(|row| row.get(c))
                        .map_or("", String::as_str);
                    if got.trim().is_empty() {
                        return CellVerdict::Empty;
                    }
                    let expected = &table.rows[r].cells[c];
                    if same(expected, got, places, cell_kind(topic, table, r, c)) {
                        CellVerdict::Right
                    } else {
                        CellVerdict::Wrong
                    }
                })
                .collect()
        })
        .collect()
}

/// Checks a student's `answers` (one grid per table of the task, in sheet order) against
/// `trace`. An empty asked cell counts as not right; `lang` is the explanation's language.
pub fn check_task(
    id: &str,
    topic: Topic,
    trace: &Trace,
    answers: &[Vec<Vec<String>>],
    lang: Lang,
) -> TaskReport {
    let mut cells = 0;
    let mut right = 0;
    let mut first_wrong = None;
    for (t, table) in task_tables(topic, trace).into_iter().enumerate() {
        let grid = answers.get(t).map_or(&[][..], Vec::as_slice);
        let verdicts = check_table(topic, t, table, grid);
        let table_roles = roles(topic, t, table);
        for (r, row) in verdicts.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                let counted = match (table_roles[r][c], v) {
                    (CellRole::Given, _) | (CellRole::Working, CellVerdict::Empty) => false,
                    (CellRole::Asked | CellRole::Working, _) => true,
                };
                if !counted {
                    continue;
                }
                cells += 1;
                if *v == CellVerdict::Right {
                    right += 1;
                } else if first_wrong.is_none() {
                    let got = grid
                        .get(r)
                        .and_then(|row| row.get(c))
                        .cloned()
                        .unwrap_or_default();
                    first_wrong = Some(first_wrong_at(trace, t, table, r, c, got, lang));
                }
            }
        }
    }
    TaskReport {
        id: id.to_string(),
        correct: right == cells,
        cells,
        right,
        first_wrong,
    }
}

/// The explanation of a wrong cell: the trace's own messages for its row (the main table's
/// rows have steps), then what was expected.
pub fn explain(
    trace: &Trace,
    table_index: usize,
    table: &Table,
    row: usize,
    column: usize,
    got: &str,
    lang: Lang,
) -> String {
    let expected = table.rows[row].cells[column].format_in(4, lang);
    let label = table
        .columns
        .get(column)
        .map(|c| crate::i18n::text(&c.label, lang))
        .unwrap_or_default();
    let steps: Vec<String> = if table_index == 0 {
        trace
            .steps
            .iter()
            .filter(|s| s.row == Some(row))
            .map(|s| s.message.render(lang))
            .collect()
    } else {
        Vec::new()
    };
    let tail = if got.trim().is_empty() {
        Message::new("trainer.check.empty")
            .arg("column", label)
            .arg("expected", expected)
    } else {
        Message::new("trainer.check.wrong")
            .arg("column", label)
            .arg("expected", expected)
            .arg("got", got.trim())
    }
    .render(lang);
    // The last three messages of the row: the computation that gives the cell comes last.
    let start = steps.len().saturating_sub(3);
    let mut text = steps[start..].join(" ");
    if !text.is_empty() {
        text.push_str(" — ");
    }
    text.push_str(&tail);
    text
}

fn first_wrong_at(
    trace: &Trace,
    t: usize,
    table: &Table,
    r: usize,
    c: usize,
    got: String,
    lang: Lang,
) -> FirstWrong {
    FirstWrong {
        table: t,
        row: r,
        column: c,
        expected: csv_value_in(&table.rows[r].cells[c], 4, lang),
        explanation: explain(trace, t, table, r, c, &got, lang),
        got,
    }
}

// ---------------------------------------------------------------------------------------------
// Equal forms

/// Whether `got` is an equal form of `expected`.
fn same(expected: &Value, got: &str, places: u32, kind: Kind) -> bool {
    let got = normalise_minus(got.trim());
    if kind.undefined_ok && is_undefined(&got) {
        return true;
    }
    if kind.verbatim
        && let Value::Text(t) = expected
    {
        return t.trim() == got.trim();
    }
    if kind.unordered
        && let Value::Text(t) = expected
    {
        let set = |s: &str| {
            let mut parts: Vec<String> = s
                .split([',', ';', ' '])
                .map(str::trim)
                .filter(|p| !p.is_empty())
                .map(str::to_string)
                .collect();
            parts.sort();
            parts
        };
        return set(t) == set(&got) || (is_dash(t) && is_dash(&got));
    }
    match expected {
        Value::None => is_dash(&got),
        Value::Bool(b) => truth(&got) == Some(*b),
        Value::Int(i) => number(&got).is_some_and(|x| exact_eq(x, *i as f64)),
        Value::Frac(_) | Value::LongFrac(_) | Value::Num(_) => {
            let Some(want) = expected.as_f64() else {
                return false;
            };
            number(&got).is_some_and(|x| close(x, want, places, kind.angle))
        }
        Value::List(items) => {
            let parts = components(&got);
            parts.len() == items.len()
                && items
                    .iter()
                    .zip(&parts)
                    .all(|(item, part)| same(item, part, places, Kind::default()))
        }
        // A word of the catalogue is right in either language.
        Value::Text(t) => match (
            crate::value::cell_word(t, Lang::En),
            crate::value::cell_word(t, Lang::De),
        ) {
            (Some(en), Some(de)) => same_text(en, &got, places) || same_text(de, &got, places),
            _ => same_text(t, &got, places),
        },
        Value::Formula(f) => same_text(&f.render(crate::value::Formula::DECIMALS), &got, places),
    }
}

fn normalise_minus(s: &str) -> String {
    s.replace(['−', '–'], "-")
}

fn is_dash(s: &str) -> bool {
    matches!(s.trim(), "" | "-" | "—")
}

fn is_undefined(s: &str) -> bool {
    matches!(
        s.trim().to_lowercase().as_str(),
        "undefined" | "undef" | "undefiniert" | "unbestimmt" | "-" | "—" | "?"
    )
}

fn truth(s: &str) -> Option<bool> {
    match s.trim().to_lowercase().as_str() {
        "true" | "yes" | "ja" | "wahr" | "✓" | "y" | "j" => Some(true),
        "false" | "no" | "nein" | "falsch" | "✗" | "n" => Some(false),
        _ => None,
    }
}

/// A number: an integer, a decimal (point, or a comma when it is the only separator), a
/// fraction `a/b` of those.
fn number(s: &str) -> Option<f64> {
    let s = s.trim();
    if let Some((a, b)) = s.split_once('/') {
        let (a, b) = (number(a)?, number(b)?);
        return (b != 0.0).then(|| a / b).filter(|x| x.is_finite());
    }
    let s = if s.contains('.') {
        s.to_string()
    } else {
        s.replacen(',', ".", 1)
    };
    let s = s.strip_prefix('+').unwrap_or(&s);
    if s.is_empty()
        || !s
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | 'e' | 'E'))
    {
        return None;
    }
    s.parse::<f64>().ok().filter(|x| x.is_finite())
}

fn exact_eq(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs().max(1.0)
}

fn close(got: f64, want: f64, places: u32, angle: bool) -> bool {
    let diff = if angle {
        let d = (got - want).rem_euclid(360.0);
        d.min(360.0 - d)
    } else {
        (got - want).abs()
    };
    if diff <= 1e-9 * want.abs().max(1.0) {
        return true;
    }
    places > 0 && diff <= 0.5 * 10f64.powi(-(places as i32)) + 1e-12
}

/// The components of a tuple as the student wrote it: one pair of outer brackets taken off,
/// split at the separators outside inner brackets.
fn components(s: &str) -> Vec<String> {
    let t = s.trim();
    let inner = match (t.chars().next(), t.chars().last()) {
        (Some('('), Some(')')) | (Some('['), Some(']')) | (Some('{'), Some('}'))
            if t.len() >= 2 =>
        {
            &t[1..t.len() - 1]
        }
        _ => t,
    };
    if inner.trim().is_empty() {
        return Vec::new();
    }
    let sep = if inner.contains(';') { ';' } else { ',' };
    let mut parts = Vec::new();
    let mut depth = 0i32;
    let mut current = String::new();
    for c in inner.chars() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            _ => {}
        }
        if c == sep && depth == 0 {
            parts.push(current.trim().to_string());
            current.clear();
        } else {
            current.push(c);
        }
    }
    parts.push(current.trim().to_string());
    parts
}

/// A word of a label in one form for both languages.
fn canonical_word(w: &str) -> String {
    match w {
        "inside" | "innen" | "drinnen" | "drin" => "in".into(),
        "outside" | "außen" | "aussen" | "draußen" => "out".into(),
        "yes" | "ja" | "true" | "wahr" => "✓".into(),
        "no" | "nein" | "false" | "falsch" => "✗".into(),
        other => other.to_string(),
    }
}

#[derive(Debug, PartialEq)]
enum Token {
    Number(f64),
    Word(String),
    Symbol(char),
}

fn tokens(s: &str) -> Vec<Token> {
    let s = normalise_minus(s)
        .to_lowercase()
        .replace("->", "→")
        .replace("<-", "←")
        .replace("=>", "⇒")
        .replace(":=", "≔")
        .replace(['·', '⋅', '×'], "*");
    let chars: Vec<char> = s.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit()
            || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit))
        {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                i += 1;
            }
            let text: String = chars[start..i].iter().collect();
            out.push(text.parse::<f64>().map_or(Token::Word(text), Token::Number));
        } else if c.is_alphabetic() || c == '_' || c == '′' || c == '\'' {
            let start = i;
            while i < chars.len()
                && (chars[i].is_alphanumeric() || matches!(chars[i], '_' | '′' | '\''))
            {
                i += 1;
            }
            let w: String = chars[start..i].iter().collect();
            out.push(Token::Word(canonical_word(&w)));
        } else if matches!(c, '✓' | '✗') {
            // A tick is a word: "ja", "yes" and "✓" are one answer.
            out.push(Token::Word(c.to_string()));
            i += 1;
        } else {
            out.push(Token::Symbol(c));
            i += 1;
        }
    }
    out
}

fn same_text(expected: &str, got: &str, places: u32) -> bool {
    let e = expected.trim();
    if is_dash(e) {
        return is_dash(got);
    }
    // A bit string such as an outcode keeps its leading zeros: 0100 is not 100.
    let bits = e.len() > 1 && e.starts_with('0') && e.bytes().all(|b| b.is_ascii_digit());
    if bits {
        return e == got.trim();
    }
    if let (Some(a), Some(b)) = (number(e), number(got)) {
        return close(b, a, places, false);
    }
    let (a, b) = (tokens(e), tokens(got));
    a.len() == b.len()
        && a.iter().zip(&b).all(|(x, y)| match (x, y) {
            (Token::Number(p), Token::Number(q)) => close(*q, *p, places, false),
            _ => x == y,
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[allow(clippy::needless_pass_by_value)] // the cases read better with values
    fn ok(v: Value, got: &str, places: u32) -> bool {
        same(&v, got, places, Kind::default())
    }

    #[test]
    fn equal_forms_of_numbers() {
        assert!(ok(Value::Int(4), "4", 0));
        assert!(ok(Value::Int(4), " 4 ", 0));
        assert!(ok(Value::Int(4), "4.0", 0));
        assert!(ok(Value::Int(4), "8/2", 0));
        assert!(ok(Value::Int(-4), "−4", 0));
        assert!(!ok(Value::Int(4), "-4", 0));
        assert!(!ok(Value::Int(4), "4.01", 2));
        let seven_thirds = Value::Frac(crate::value::Frac { num: 7, den: 3 });
        assert!(ok(seven_thirds.clone(), "7/3", 0));
        assert!(ok(seven_thirds.clone(), "14/6", 0));
        assert!(!ok(seven_thirds.clone(), "2.33", 0));
        assert!(ok(seven_thirds.clone(), "2.33", 2));
        assert!(ok(seven_thirds.clone(), "2.333", 2));
        assert!(!ok(seven_thirds, "2.32", 2));
        assert!(ok(Value::Num(0.5), "0,5", 2));
        assert!(ok(Value::Num(2.0 / 3.0), "0.67", 2));
        assert!(ok(Value::Num(2.0 / 3.0), "2/3", 2));
        assert!(!ok(Value::Num(2.0 / 3.0), "0.66", 2));
        assert!(!ok(Value::Num(0.5), "", 2));
        assert!(!ok(Value::Num(0.5), "x", 2));
    }

    #[test]
    fn tuples_and_labels() {
        let p = Value::tuple([Value::Num(0.0), Value::Num(4.25)]);
        assert!(ok(p.clone(), "(0, 4.25)", 2));
        assert!(ok(p.clone(), "0,4.25", 2));
        assert!(ok(p.clone(), "(0; 4,25)", 2));
        assert!(!ok(p.clone(), "(4.25, 0)", 2));
        assert!(!ok(p, "(0, 4.25, 1)", 2));
        // A list of texts holding tuples: split at the top level only.
        let out = Value::List(vec![
            Value::Text("I = (2, 3)".into()),
            Value::Text("E = (4, -1)".into()),
        ]);
        assert!(ok(out.clone(), "(I = (2, 3), E = (4, -1))", 2));
        assert!(ok(out.clone(), "(i=(2,3), e=(4,-1))", 2));
        assert!(!ok(out, "(E = (4, -1), I = (2, 3))", 2));
        assert!(ok(Value::Text("NE".into()), "ne", 0));
        assert!(ok(Value::Text("in → out".into()), "innen -> außen", 0));
        assert!(ok(Value::Text("in → out".into()), "IN→OUT", 0));
        assert!(!ok(Value::Text("in → out".into()), "out → in", 0));
        assert!(ok(Value::Text("✓".into()), "ja", 0));
        assert!(ok(Value::Text("4, 1".into()), "4,1", 0));
        assert!(!ok(Value::Text("4, 1".into()), "1, 4", 0));
        assert!(ok(Value::Text("[2, 7]".into()), "[2,7]", 0));
        assert!(ok(Value::Text("1000".into()), "1000", 0));
        assert!(!ok(Value::Text("1000".into()), "0100", 0));
        assert!(ok(Value::Text("0100".into()), "0100", 0));
        assert!(ok(Value::Bool(true), "yes", 0));
    }

    #[test]
    fn outcodes_keep_their_leading_zeros() {
        // An outcode is a bit string, not a number: 0100 ≠ 100.
        assert!(!ok(Value::Text("0100".into()), "100", 0));
    }

    #[test]
    fn codes_are_compared_verbatim() {
        let code = Kind {
            verbatim: true,
            ..Kind::default()
        };
        assert!(same(&Value::Text("010".into()), " 010 ", 0, code));
        assert!(!same(&Value::Text("010".into()), "10", 0, code));
        assert!(!same(&Value::Text("4A".into()), "4a", 0, code));
        assert!(same(&Value::Text("4\\5".into()), "4\\5", 0, code));
        // Without the kind a leading zero would be dropped as a number's.
        assert!(same(&Value::Text("10".into()), "010", 0, Kind::default()));
    }

    #[test]
    fn angles_and_undefined_hue() {
        let angle = Kind {
            angle: true,
            ..Kind::default()
        };
        assert!(same(&Value::Num(330.0), "-30", 3, angle));
        assert!(same(&Value::Num(0.0), "360", 3, angle));
        assert!(!same(&Value::Num(0.0), "undefined", 3, angle));
        let grey = Kind {
            angle: true,
            undefined_ok: true,
            ..Kind::default()
        };
        let set = Kind {
            unordered: true,
            ..Kind::default()
        };
        assert!(same(&Value::Text("5, 1".into()), "1,5", 0, set));
        assert!(!same(&Value::Text("5, 1".into()), "1", 0, set));
        assert!(same(&Value::Text("—".into()), "-", 0, set));
        assert!(same(&Value::Num(0.0), "undefined", 3, grey));
        assert!(same(&Value::Num(0.0), "undefiniert", 3, grey));
    }
}
