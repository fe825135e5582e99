//! One trace, five renderings: aligned text, JSON, Markdown, CSV and LaTeX (booktabs).
//!
//! Every format is rendered from the same [`Trace`]; nothing is recomputed.

use crate::i18n::{Lang, text};
use crate::trace::{Table, Trace, Value};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// An export format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// An aligned plain-text table for the terminal.
    #[default]
    Text,
    /// The versioned JSON form; loads back.
    Json,
    /// GitHub-flavoured Markdown tables.
    Md,
    /// Comma-separated values (RFC 4180).
    Csv,
    /// A LaTeX booktabs tabular.
    Tex,
}

impl Format {
    /// All formats, in menu order.
    pub const ALL: [Format; 5] = [
        Format::Text,
        Format::Json,
        Format::Md,
        Format::Csv,
        Format::Tex,
    ];

    /// The usual file extension.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Text => "txt",
            Format::Json => "json",
            Format::Md => "md",
            Format::Csv => "csv",
            Format::Tex => "tex",
        }
    }

    /// A human name.
    pub fn name(self) -> &'static str {
        match self {
            Format::Text => "Text",
            Format::Json => "JSON",
            Format::Md => "Markdown",
            Format::Csv => "CSV",
            Format::Tex => "LaTeX",
        }
    }
}

/// Renders `trace` in `format`, explanations and headers in `lang`, decimals with at most
/// `decimals` places.
pub fn render(trace: &Trace, format: Format, lang: Lang, decimals: usize) -> String {
    match format {
        Format::Json => trace.to_json(),
        Format::Text => render_text(trace, lang, decimals),
        Format::Md => render_markdown(trace, lang, decimals),
        Format::Csv => render_csv(trace, lang, decimals),
        Format::Tex => render_latex(trace, lang, decimals),
    }
}

fn all_tables(trace: &Trace) -> impl Iterator<Item = &Table> {
    std::iter::once(&trace.table).chain(&trace.tables)
}

fn headers(table: &Table, lang: Lang) -> Vec<String> {
    table.columns.iter().map(|c| text(&c.label, lang)).collect()
}

fn cells(table: &Table, lang: Lang, decimals: usize) -> Vec<Vec<String>> {
    table
        .rows
        .iter()
        .map(|r| {
            r.cells
                .iter()
                .map(|v| v.format_in(decimals, lang))
                .collect()
        })
        .collect()
}

fn input_lines(trace: &Trace, lang: Lang) -> Vec<String> {
    match &trace.input {
        serde_json::Value::Object(map) => map
            .iter()
            .map(|(k, v)| format!("{}: {}", crate::trace::input_label(k, lang), compact(v)))
            .collect(),
        other => vec![compact(other)],
    }
}

fn compact(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// Display width: combining marks (the hat of `n̂`, U+0300–U+036F) take no column.
fn width(s: &str) -> usize {
    s.chars()
        .filter(|c| !('\u{300}'..='\u{36f}').contains(c))
        .count()
}

fn aligned(table: &Table, lang: Lang, decimals: usize) -> String {
    let head = headers(table, lang);
    let body = cells(table, lang, decimals);
    let mut widths: Vec<usize> = head.iter().map(|h| width(h)).collect();
    for row in &body {
        for (w, c) in widths.iter_mut().zip(row) {
            *w = (*w).max(width(c));
        }
    }
    let line = |row: &[String]| {
        let parts: Vec<String> = row
            .iter()
            .zip(&widths)
            .map(|(c, w)| format!("{}{c}", " ".repeat(w - width(c))))
            .collect();
        parts.join("  ").trim_end().to_string()
    };
    let mut out = String::new();
    let _ = writeln!(out, "{}", line(&head));
    let rule: Vec<String> = widths.iter().map(|w| "─".repeat(*w)).collect();
    let _ = writeln!(out, "{}", rule.join("  "));
    for row in &body {
        let _ = writeln!(out, "{}", line(row));
    }
    out
}

fn render_text(trace: &Trace, lang: Lang, decimals: usize) -> String {
    let mut out = String::new();
    let title = trace.title_text(lang);
    let _ = writeln!(out, "{title}\n{}", "═".repeat(width(&title)));
    let _ = writeln!(out, "{}:", text("trace.input", lang));
    for l in input_lines(trace, lang) {
        let _ = writeln!(out, "  {l}");
    }
    for table in all_tables(trace) {
        let _ = writeln!(out, "\n{}", text(&table.title, lang));
        out.push_str(&aligned(table, lang, decimals));
    }
    let _ = writeln!(out, "\n{}:", text("trace.result", lang));
    for m in &trace.summary {
        let _ = writeln!(out, "  {}", m.render_with(lang, decimals));
    }
    out
}

fn md_escape(s: &str) -> String {
    s.replace('|', "\\|")
}

fn md_table(table: &Table, lang: Lang, decimals: usize) -> String {
    let mut out = String::new();
    let head: Vec<String> = headers(table, lang).iter().map(|h| md_escape(h)).collect();
    let _ = writeln!(out, "| {} |", head.join(" | "));
    let _ = writeln!(out, "|{}|", vec!["---:"; head.len()].join("|"));
    for row in cells(table, lang, decimals) {
        let row: Vec<String> = row.iter().map(|c| md_escape(c)).collect();
        let _ = writeln!(out, "| {} |", row.join(" | "));
    }
    out
}

fn render_markdown(trace: &Trace, lang: Lang, decimals: usize) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "## {}\n", trace.title_text(lang));
    let _ = writeln!(out, "**{}:**\n", text("trace.input", lang));
    for l in input_lines(trace, lang) {
        let _ = writeln!(out, "- `{l}`");
    }
    for table in all_tables(trace) {
        let _ = writeln!(out, "\n**{}**\n", text(&table.title, lang));
        out.push_str(&md_table(table, lang, decimals));
    }
    let _ = writeln!(out, "\n**{}:**\n", text("trace.result", lang));
    for m in &trace.summary {
        let _ = writeln!(out, "- {}", md_escape(&m.render_with(lang, decimals)));
    }
    let _ = writeln!(out, "\n**{}**\n", text("trace.steps", lang));
    for (i, s) in trace.steps.iter().enumerate() {
        let _ = writeln!(
            out,
            "{}. {}",
            i + 1,
            md_escape(&s.message.render_with(lang, decimals))
        );
    }
    out
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A cell as the CSV export writes it: numbers machine-readable, fractions as decimals of six
/// places, nothing as an empty field.
pub fn csv_value(v: &Value, decimals: usize) -> String {
    csv_value_in(v, decimals, Lang::En)
}

/// [`csv_value`] with the words of a cell (see [`crate::value::cell_word`]) in `lang`.
pub fn csv_value_in(v: &Value, decimals: usize, lang: Lang) -> String {
    // Numbers stay machine-readable; fractions are written as decimals.
    match v {
        Value::None => String::new(),
        Value::Frac(_) | Value::LongFrac(_) => v.as_f64().map_or_else(String::new, |x| {
            crate::trace::format_decimal(x, decimals.max(6))
        }),
        other => other.format_in(decimals.max(6), lang),
    }
}

fn render_csv(trace: &Trace, lang: Lang, decimals: usize) -> String {
    let mut out = String::new();
    for (i, table) in all_tables(trace).enumerate() {
        if i > 0 {
            let _ = writeln!(out, "\n{}", csv_field(&text(&table.title, lang)));
        }
        let head: Vec<String> = table.columns.iter().map(|c| csv_field(&c.key)).collect();
        let _ = writeln!(out, "{}", head.join(","));
        for row in &table.rows {
            let r: Vec<String> = row
                .cells
                .iter()
                .map(|v| csv_field(&csv_value_in(v, decimals, lang)))
                .collect();
            let _ = writeln!(out, "{}", r.join(","));
        }
    }
    out
}

/// The LaTeX of a non-ASCII character that stands alone, or `None` when there is none.
fn tex_symbol(ch: char) -> Option<&'static str> {
    Some(match ch {
        'Δ' => "$\\Delta$",
        'α' => "$\\alpha$",
        'β' => "$\\beta$",
        'γ' => "$\\gamma$",
        'δ' => "$\\delta$",
        'ε' => "$\\varepsilon$",
        'λ' => "$\\lambda$",
        'μ' => "$\\mu$",
        'π' => "$\\pi$",
        'ρ' => "$\\rho$",
        'σ' => "$\\sigma$",
        'φ' | 'ϕ' => "$\\varphi$",
        'ω' => "$\\omega$",
        'θ' | 'Θ' => "$\\theta$",
        'Φ' => "$\\Phi$",
        'Ω' => "$\\Omega$",
        'Σ' => "$\\Sigma$",
        'Π' => "$\\Pi$",
        '½' => "$\\frac{1}{2}$",
        '→' | '↦' => "$\\to$",
        '←' => "$\\leftarrow$",
        '↔' => "$\\leftrightarrow$",
        '⇒' => "$\\Rightarrow$",
        '⇔' => "$\\Leftrightarrow$",
        '≤' => "$\\le$",
        '≥' => "$\\ge$",
        '≠' => "$\\ne$",
        '≈' => "$\\approx$",
        '≡' => "$\\equiv$",
        '±' => "$\\pm$",
        '∓' => "$\\mp$",
        '÷' => "$\\div$",
        '∈' => "$\\in$",
        '∉' => "$\\notin$",
        '∪' => "$\\cup$",
        '∩' => "$\\cap$",
        '∧' => "$\\wedge$",
        '∨' => "$\\vee$",
        '¬' => "$\\neg$",
        '∀' => "$\\forall$",
        '∃' => "$\\exists$",
        '∂' => "$\\partial$",
        '∇' => "$\\nabla$",
        '∑' => "$\\sum$",
        '∏' => "$\\prod$",
        '∫' => "$\\int$",
        '∘' => "$\\circ$",
        '⊥' => "$\\perp$",
        '∥' | '‖' => "$\\|$",
        '⟨' => "$\\langle$",
        '⟩' => "$\\rangle$",
        '⌈' => "$\\lceil$",
        '⌉' => "$\\rceil$",
        '⌊' => "$\\lfloor$",
        '⌋' => "$\\rfloor$",
        '·' | '⋅' => "$\\cdot$",
        '×' => "$\\times$",
        '∞' => "$\\infty$",
        '√' | '✓' => "$\\surd$",
        '∠' => "$\\angle$",
        '°' => "$^\\circ$",
        '′' => "$'$",
        '″' => "$''$",
        'ĥ' => "$\\hat{h}$",
        '¹' => "$^1$",
        '²' => "$^2$",
        '³' => "$^3$",
        '⁰' => "$^0$",
        '⁴' => "$^4$",
        '⁵' => "$^5$",
        '⁶' => "$^6$",
        '⁷' => "$^7$",
        '⁸' => "$^8$",
        '⁹' => "$^9$",
        '⁻' => "$^-$",
        '⁺' => "$^+$",
        'ᵀ' => "$^T$",
        '−' | '–' => "-",
        '—' => "---",
        '…' => "\\dots{}",
        '„' => ",,",
        '“' | '”' => "''",
        '‚' | '‘' | '’' => "'",
        '•' => "$\\bullet$",
        '✗' => "x",
        'ä' => "\\\"a",
        'ö' => "\\\"o",
        'ü' => "\\\"u",
        'Ä' => "\\\"A",
        'Ö' => "\\\"O",
        'Ü' => "\\\"U",
        'ß' => "\\ss{}",
        'é' => "\\'e",
        'è' => "\\`e",
        'à' => "\\`a",
        '\u{a0}' => "~",
        _ => return None,
    })
}

/// The LaTeX maths accent of a combining mark (U+0300–U+036F) on the character before it.
fn tex_accent(ch: char) -> Option<&'static str> {
    Some(match ch {
        '\u{302}' => "hat",
        '\u{304}' | '\u{305}' => "bar",
        '\u{303}' => "tilde",
        '\u{307}' => "dot",
        '\u{308}' => "ddot",
        '\u{301}' => "acute",
        '\u{300}' => "grave",
        '\u{306}' => "breve",
        '\u{30c}' => "check",
        '\u{20d7}' => "vec",
        _ => return None,
    })
}

/// LaTeX being written by [`tex_escape`].
#[derive(Default)]
struct TexOut {
    s: String,
    /// Where the last formula written here ends: one that starts there joins it
    /// (`$\hat{d}$` and `$_0$` become `$\hat{d}_0$`; `$$` would open display maths).
    math_end: Option<usize>,
}

impl TexOut {
    fn push(&mut self, piece: &str) {
        let math = piece.len() >= 2 && piece.starts_with('$') && piece.ends_with('$');
        if math && self.math_end == Some(self.s.len()) {
            self.s.pop();
            self.s.push_str(&piece[1..]);
        } else {
            self.s.push_str(piece);
        }
        if math {
            self.math_end = Some(self.s.len());
        }
    }
}

/// The part of a superscript character inside a `^{…}` group, or `""` for any other.
fn superscript_tex(c: char) -> &'static str {
    match c {
        '¹' => "1",
        '²' => "2",
        '³' => "3",
        '⁰' => "0",
        '⁴' => "4",
        '⁵' => "5",
        '⁶' => "6",
        '⁷' => "7",
        '⁸' => "8",
        '⁹' => "9",
        '⁻' => "-",
        '⁺' => "+",
        'ᵀ' => "T",
        '′' => "\\prime ",
        '″' => "\\prime\\prime ",
        _ => "",
    }
}

/// Escapes text for LaTeX and turns the course's Unicode symbols into math. The result is
/// ASCII only, so it compiles with pdflatex without any input encoding declared: a character
/// without a LaTeX form is written as its code point (`U+2603`).
pub fn tex_escape(s: &str) -> String {
    let mut out = TexOut::default();
    // A run of two or more superscripts (`A⁻¹`, `B′⁻¹`) is one group `^{-1}`, `^{\prime-1}`:
    // written one by one they would be a double superscript.
    let mut sup: Vec<char> = Vec::new();
    let flush = |out: &mut TexOut, sup: &mut Vec<char>| {
        match sup.as_slice() {
            [] => {}
            [one] => {
                if let Some(t) = tex_symbol(*one) {
                    out.push(t);
                }
            }
            many => {
                let group: String = many.iter().map(|&c| superscript_tex(c)).collect();
                out.push(&format!("$^{{{group}}}$"));
            }
        }
        sup.clear();
    };
    for ch in s.chars() {
        if !superscript_tex(ch).is_empty() {
            sup.push(ch);
            continue;
        }
        flush(&mut out, &mut sup);
        match ch {
            '\\' => out.push("\\textbackslash{}"),
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => out.push(&format!("\\{ch}")),
            '~' => out.push("\\textasciitilde{}"),
            '^' => out.push("\\textasciicircum{}"),
            '<' => out.push("$<$"),
            '>' => out.push("$>$"),
            '|' => out.push("$|$"),
            '\t' | '\n' | '\r' => out.push(" "),
            c if c.is_ascii_control() => {}
            c if c.is_ascii() => out.push(c.encode_utf8(&mut [0; 4])),
            '₀'..='₉' => out.push(&format!("$_{}$", ch as u32 - '₀' as u32)),
            // A combining mark on the letter or digit before it (n̂ is `n` + U+0302, x̄ is
            // `x` + U+0304); on anything else it is left out.
            c if ('\u{300}'..='\u{36f}').contains(&c) || c == '\u{20d7}' => {
                match (out.s.pop(), tex_accent(c)) {
                    (Some(p), Some(accent)) if p.is_ascii_alphanumeric() => {
                        out.push(&format!("$\\{accent}{{{p}}}$"));
                    }
                    (Some(p), _) => out.s.push(p),
                    (None, _) => {}
                }
            }
            c => match tex_symbol(c) {
                Some(t) => out.push(t),
                None => out.push(&format!("\\texttt{{U+{:04X}}}", c as u32)),
            },
        }
    }
    flush(&mut out, &mut sup);
    out.s
}

fn tex_value(v: &Value, decimals: usize, lang: Lang) -> String {
    match v {
        Value::Frac(f) if f.den != 1 && !f.is_long() => {
            let sign = if f.num < 0 { "-" } else { "" };
            format!("${sign}\\frac{{{}}}{{{}}}$", f.num.unsigned_abs(), f.den)
        }
        Value::Int(i) if *i < 0 => format!("${i}$"),
        Value::Num(x) if *x < 0.0 => format!("${}$", v.format(decimals).replace('−', "-")),
        other => tex_escape(&other.format_in(decimals, lang)),
    }
}

fn render_latex(trace: &Trace, lang: Lang, decimals: usize) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "% {} -- cg-workbench trace (requires \\usepackage{{booktabs}})",
        tex_escape(&trace.title_text(lang))
    );
    for table in all_tables(trace) {
        let _ = writeln!(out, "% {}", tex_escape(&text(&table.title, lang)));
        let _ = writeln!(
            out,
            "\\begin{{tabular}}{{{}}}",
            "r".repeat(table.columns.len())
        );
        let _ = writeln!(out, "\\toprule");
        let head: Vec<String> = headers(table, lang).iter().map(|h| tex_escape(h)).collect();
        let _ = writeln!(out, "{} \\\\", head.join(" & "));
        let _ = writeln!(out, "\\midrule");
        for row in &table.rows {
            let r: Vec<String> = row
                .cells
                .iter()
                .map(|v| tex_value(v, decimals, lang))
                .collect();
            let _ = writeln!(out, "{} \\\\", r.join(" & "));
        }
        let _ = writeln!(out, "\\bottomrule\n\\end{{tabular}}\n");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Message;
    use crate::rational::Rational;

    #[test]
    fn runs_of_superscripts_are_one_group() {
        assert_eq!(tex_escape("A⁻¹"), "A$^{-1}$");
        assert_eq!(tex_escape("B′⁻¹ · b₁"), "B$^{\\prime -1}$ $\\cdot$ b$_1$");
        assert_eq!(tex_escape("(A⁻¹)ᵀ"), "(A$^{-1}$)$^T$");
        // A single superscript is written as before.
        assert_eq!(tex_escape("x² b′"), "x$^2$ b$'$");
    }
    use crate::trace::{Step, Table};

    fn sample() -> Trace {
        let mut table = Table::new(
            "trace",
            "trace.table",
            &[("x", "x"), ("d", "d"), ("note", "trace.explanation")],
        );
        table.push(
            Some(0),
            vec![
                Value::Int(0),
                Value::Int(-3),
                Value::Text("a, \"b\" | c".into()),
            ],
        );
        table.push(
            Some(1),
            vec![
                Value::Int(1),
                Value::from(Rational::new(-1, 2).unwrap()),
                Value::None,
            ],
        );
        let mut t = Trace::new(
            "demo",
            "trace.table",
            serde_json::json!({"from": [0, 0]}),
            table,
        );
        t.pseudocode.push("trace.line".into());
        t.push(Step::new(0, Message::new("trace.step").arg("n", 1i64)).row(0));
        t.summary.push(Message::new("trace.result"));
        t
    }

    #[test]
    fn text_is_aligned() {
        let s = render(&sample(), Format::Text, Lang::En, 3);
        let lines: Vec<&str> = s.lines().collect();
        let head = lines
            .iter()
            .position(|l| l.trim_start().starts_with('x'))
            .unwrap();
        assert_eq!(lines[head], "x     d  Explanation");
        assert_eq!(lines[head + 2], "0    -3   a, \"b\" | c");
        assert_eq!(lines[head + 3], "1  -1/2            —");
    }

    #[test]
    fn markdown_escapes_pipes() {
        let s = render(&sample(), Format::Md, Lang::De, 3);
        assert!(s.contains("| x | d | Erklärung |"), "{s}");
        assert!(s.contains("| 0 | -3 | a, \"b\" \\| c |"), "{s}");
        assert!(s.contains("1. Schritt 1"), "{s}");
    }

    #[test]
    fn csv_quotes_and_writes_fractions_as_decimals() {
        let s = render(&sample(), Format::Csv, Lang::En, 3);
        assert_eq!(s, "x,d,note\n0,-3,\"a, \"\"b\"\" | c\"\n1,-0.5,\n");
    }

    #[test]
    fn latex_is_booktabs() {
        let s = render(&sample(), Format::Tex, Lang::En, 3);
        assert!(
            s.contains("\\begin{tabular}{rrr}\n\\toprule\nx & d & Explanation \\\\\n\\midrule\n"),
            "{s}"
        );
        assert!(s.contains("1 & $-\\frac{1}{2}$ & --- \\\\"), "{s}");
        assert!(s.contains("\\bottomrule\n\\end{tabular}"), "{s}");
        assert_eq!(tex_escape("Δy_1 & 50%"), "$\\Delta$y\\_1 \\& 50\\%");
        assert_eq!(tex_escape("n̂·l̂ ≤ 0"), "$\\hat{n}\\cdot\\hat{l}$ $\\le$ 0");
        assert_eq!(tex_escape("d̂₀ |n|"), "$\\hat{d}_0$ $|$n$|$");
        assert_eq!(tex_escape("ĥ, 30°"), "$\\hat{h}$, 30$^\\circ$");
    }

    #[test]
    fn combining_hats_take_no_column() {
        assert_eq!(width("n̂·l̂"), 3);
        assert_eq!(width("r̂_v"), 3);
    }

    #[test]
    fn json_loads_back() {
        let t = sample();
        let back = Trace::from_json(&render(&t, Format::Json, Lang::En, 3)).unwrap();
        assert_eq!(back, t);
    }
}
