//! Run-length encoding with a documented format (SYLLABUS 5).
//!
//! **Format.** The text is cut into runs of one symbol. A run of 3 or more is written as its
//! length in decimal digits followed by the symbol (`AAAA → 4A`, twelve `B`s → `12B`); a run
//! of 1 or 2 is written as it is (`LL → LL`), since a count would not save anything. A digit
//! or a backslash in the data is written with a backslash in front (`5 → \5`, `\ → \\`), also
//! inside a run (`5555 → 4\5`). So an unescaped digit in the code always starts a count, and a
//! count is always followed by exactly one symbol (escaped where it is a digit or `\`): the
//! decoder reads `12\3` as "12 times the symbol 3", never as a count of 123. Encoding then
//! decoding gives every text back.

use super::{MAX_TEXT, show_symbol, show_text};
use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// The shortest run written as count and symbol.
pub const MIN_RUN: usize = 3;

/// The longest text a decode may produce (a count such as `999999999A` is refused).
pub const MAX_DECODED: usize = 100_000;

/// What to run.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct RleInput {
    /// The text to encode, or the code to decode.
    pub text: String,
    /// Decode `text` instead of encoding it.
    pub decode: bool,
}

impl Default for RleInput {
    fn default() -> Self {
        Self {
            text: "HAAAALLO".to_string(),
            decode: false,
        }
    }
}

/// Why a text cannot be coded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RleError {
    /// Nothing to code.
    #[error("the text is empty: give at least one character")]
    Empty,
    /// Longer than [`MAX_TEXT`].
    #[error("the text has {len} characters; at most {max} are traced")]
    TooLong {
        /// The characters given.
        len: usize,
        /// [`MAX_TEXT`].
        max: usize,
    },
    /// A count at the end of the code, with no symbol after it.
    #[error("the count {count} at position {pos} is not followed by a symbol")]
    CountWithoutSymbol {
        /// The count read.
        count: String,
        /// Its position (1 = the first character).
        pos: usize,
    },
    /// A backslash as the last character.
    #[error("the backslash at position {pos} escapes nothing (write \\\\ for a backslash)")]
    DanglingEscape {
        /// Its position (1 = the first character).
        pos: usize,
    },
    /// A count of 0.
    #[error("the count at position {pos} is 0; a run has at least one symbol")]
    ZeroCount {
        /// Its position.
        pos: usize,
    },
    /// The decoded text would be longer than [`MAX_DECODED`].
    #[error("the decoded text would have more than {max} characters")]
    DecodedTooLong {
        /// [`MAX_DECODED`].
        max: usize,
    },
}

impl crate::Explain for RleError {
    fn message(&self) -> Message {
        let pos = |p: &usize| i64::try_from(*p).unwrap_or(i64::MAX);
        match self {
            RleError::Empty => Message::new("storage.err.empty"),
            RleError::TooLong { len, max } => Message::new("storage.err.too_long")
                .arg("len", pos(len))
                .arg("max", pos(max)),
            RleError::CountWithoutSymbol { count, pos: p } => {
                Message::new("rle.err.count_without_symbol")
                    .arg("count", count.as_str())
                    .arg("pos", pos(p))
            }
            RleError::DanglingEscape { pos: p } => {
                Message::new("rle.err.dangling_escape").arg("pos", pos(p))
            }
            RleError::ZeroCount { pos: p } => Message::new("rle.err.zero_count").arg("pos", pos(p)),
            RleError::DecodedTooLong { max } => {
                Message::new("rle.err.decoded_too_long").arg("max", pos(max))
            }
        }
    }
}

/// One run of the text and what the code writes for it (encoding), or one token of the code
/// and what it stands for (decoding).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunPiece {
    /// The symbol.
    pub symbol: char,
    /// How many times it stands in the text.
    pub count: usize,
    /// The characters of the code.
    pub code: String,
    /// Where the run starts in the text (characters).
    pub text_start: usize,
    /// Where its code starts in the code (characters).
    pub code_start: usize,
}

/// A traced encoding or decoding.
#[derive(Debug, Clone, PartialEq)]
pub struct Rle {
    /// The trace.
    pub trace: Trace,
    /// The runs in order.
    pub pieces: Vec<RunPiece>,
    /// The text (decoded).
    pub text: String,
    /// The code (encoded).
    pub code: String,
    /// Whether this was a decoding.
    pub decode: bool,
}

impl Rle {
    /// Characters saved by the code: text length − code length (negative when it grew).
    pub fn saved(&self) -> i64 {
        count(&self.text) - count(&self.code)
    }
}

fn count(s: &str) -> i64 {
    i64::try_from(s.chars().count()).unwrap_or(i64::MAX)
}

/// Whether `c` is written with a backslash in front.
pub fn needs_escape(c: char) -> bool {
    c.is_ascii_digit() || c == '\\'
}

/// `c` as the code writes it.
fn escaped(c: char) -> String {
    if needs_escape(c) {
        format!("\\{c}")
    } else {
        c.to_string()
    }
}

/// The code of a run of `n` symbols `c`.
fn run_code(c: char, n: usize) -> String {
    if n >= MIN_RUN {
        format!("{n}{}", escaped(c))
    } else {
        escaped(c).repeat(n)
    }
}

fn check_len(text: &str) -> Result<(), RleError> {
    let len = text.chars().count();
    if len == 0 {
        return Err(RleError::Empty);
    }
    if len > MAX_TEXT {
        return Err(RleError::TooLong { len, max: MAX_TEXT });
    }
    Ok(())
}

fn int(n: usize) -> Value {
    Value::Int(i64::try_from(n).unwrap_or(i64::MAX))
}

/// Encodes or decodes `input.text` and traces every run.
pub fn rle(input: &RleInput) -> Result<Rle, RleError> {
    check_len(&input.text)?;
    if input.decode {
        decode(input)
    } else {
        Ok(encode(input))
    }
}

fn table(decode: bool) -> Table {
    if decode {
        Table::new(
            "trace",
            "rle.table.decode",
            &[
                ("k", "k"),
                ("read", "rle.col.read"),
                ("count", "rle.col.count"),
                ("symbol", "rle.col.symbol"),
                ("written", "rle.col.output"),
            ],
        )
    } else {
        Table::new(
            "trace",
            "rle.table.encode",
            &[
                ("k", "k"),
                ("symbol", "rle.col.symbol"),
                ("count", "rle.col.count"),
                ("written", "rle.col.written"),
                ("saved", "rle.col.saved"),
            ],
        )
    }
}

fn encode(input: &RleInput) -> Rle {
    let chars: Vec<char> = input.text.chars().collect();
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut trace = Trace::new("rle", "rle.title.encode", input_json, table(false));
    trace.pseudocode = (0..5).map(|i| format!("rle.code.{i}")).collect();
    let mut pieces = Vec::new();
    let mut code = String::new();
    let mut code_len = 0usize;
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let n = chars[i..].iter().take_while(|&&d| d == c).count();
        let written = run_code(c, n);
        let k = pieces.len() + 1;
        let saved = i64::try_from(n).unwrap_or(0) - count(&written);
        let key = match (n >= MIN_RUN, needs_escape(c)) {
            (true, false) => "rle.msg.run",
            (true, true) => "rle.msg.run_escaped",
            (false, false) => "rle.msg.short",
            (false, true) => "rle.msg.short_escaped",
        };
        let line = if n >= MIN_RUN { 1 } else { 2 };
        let row = trace.table.rows.len();
        let step = Step::new(
            if needs_escape(c) { 3 } else { line },
            Message::new(key)
                .arg("k", int(k))
                .arg("n", int(n))
                .arg("symbol", show_symbol(c))
                .arg("written", show_text(&written)),
        )
        .var("c", show_symbol(c))
        .var("n", int(n))
        .var("code", show_text(&format!("{code}{written}")))
        .row(row);
        let s = trace.push(step);
        trace.table.push(
            Some(s),
            vec![
                int(k),
                Value::Text(show_symbol(c)),
                int(n),
                Value::Text(show_text(&written)),
                Value::Int(saved),
            ],
        );
        pieces.push(RunPiece {
            symbol: c,
            count: n,
            code: written.clone(),
            text_start: i,
            code_start: code_len,
        });
        code_len += written.chars().count();
        code.push_str(&written);
        i += n;
    }
    let out = Rle {
        trace,
        pieces,
        text: input.text.clone(),
        code,
        decode: false,
    };
    finish(out)
}

fn finish(mut out: Rle) -> Rle {
    let (text_len, code_len) = (count(&out.text), count(&out.code));
    let saved = out.saved();
    let percent = if text_len > 0 {
        (saved as f64) * 100.0 / (text_len as f64)
    } else {
        0.0
    };
    let percent = (percent * 10.0).round() / 10.0;
    let key = if saved > 0 {
        "rle.msg.compare_saved"
    } else {
        "rle.msg.compare_grew"
    };
    out.trace.push(
        Step::new(
            4,
            Message::new(key)
                .arg("text_len", text_len)
                .arg("code_len", code_len)
                .arg("saved", saved)
                .arg("grew", -saved)
                .arg("percent", percent),
        )
        .var("text", text_len)
        .var("code", code_len)
        .var("saved", saved),
    );
    let shown = if out.decode { &out.text } else { &out.code };
    out.trace.summary.push(
        Message::new(if out.decode {
            "rle.sum.decoded"
        } else {
            "rle.sum.encoded"
        })
        .arg("value", show_text(shown))
        .arg("saved", saved),
    );
    let mut result = serde_json::json!({
        "text_length": text_len,
        "code_length": code_len,
        "saved": saved,
    });
    let key = if out.decode { "decoded" } else { "encoded" };
    result[key] = serde_json::json!(shown);
    out.trace.result = result;
    out
}

fn decode(input: &RleInput) -> Result<Rle, RleError> {
    let chars: Vec<char> = input.text.chars().collect();
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut trace = Trace::new("rle", "rle.title.decode", input_json, table(true));
    trace.pseudocode = (0..5).map(|i| format!("rle.decode.code.{i}")).collect();
    let mut pieces = Vec::new();
    let mut text = String::new();
    let mut text_len = 0usize;
    let mut i = 0;
    while i < chars.len() {
        let start = i;
        let (n, symbol, line, key) = if chars[i].is_ascii_digit() {
            let digits: String = chars[i..]
                .iter()
                .take_while(|c| c.is_ascii_digit())
                .collect();
            i += digits.chars().count();
            let too_long = RleError::DecodedTooLong { max: MAX_DECODED };
            let n: usize = if digits.len() > 9 {
                return Err(too_long);
            } else {
                digits.parse().map_err(|_| too_long.clone())?
            };
            if n == 0 {
                return Err(RleError::ZeroCount { pos: start + 1 });
            }
            let symbol = match chars.get(i) {
                Some('\\') => {
                    let Some(&c) = chars.get(i + 1) else {
                        return Err(RleError::DanglingEscape { pos: i + 1 });
                    };
                    i += 2;
                    c
                }
                Some(&c) => {
                    i += 1;
                    c
                }
                None => {
                    return Err(RleError::CountWithoutSymbol {
                        count: digits,
                        pos: start + 1,
                    });
                }
            };
            (n, symbol, 1, "rle.msg.decode_run")
        } else if chars[i] == '\\' {
            let Some(&c) = chars.get(i + 1) else {
                return Err(RleError::DanglingEscape { pos: i + 1 });
            };
            i += 2;
            (1, c, 2, "rle.msg.decode_escaped")
        } else {
            i += 1;
            (1, chars[start], 3, "rle.msg.decode_plain")
        };
        if text_len + n > MAX_DECODED {
            return Err(RleError::DecodedTooLong { max: MAX_DECODED });
        }
        let read: String = chars[start..i].iter().collect();
        let written: String = std::iter::repeat_n(symbol, n).collect();
        let k = pieces.len() + 1;
        let row = trace.table.rows.len();
        let shown_written = if n > 12 {
            format!("{}… ({n})", show_text(&written[..symbol.len_utf8() * 3]))
        } else {
            show_text(&written)
        };
        let s = trace.push(
            Step::new(
                line,
                Message::new(key)
                    .arg("k", int(k))
                    .arg("read", show_text(&read))
                    .arg("n", int(n))
                    .arg("symbol", show_symbol(symbol)),
            )
            .var("n", int(n))
            .var("c", show_symbol(symbol))
            .row(row),
        );
        trace.table.push(
            Some(s),
            vec![
                int(k),
                Value::Text(show_text(&read)),
                int(n),
                Value::Text(show_symbol(symbol)),
                Value::Text(shown_written),
            ],
        );
        pieces.push(RunPiece {
            symbol,
            count: n,
            code: read,
            text_start: text_len,
            code_start: start,
        });
        text_len += n;
        text.push_str(&written);
    }
    let out = Rle {
        trace,
        pieces,
        text,
        code: input.text.clone(),
        decode: true,
    };
    Ok(finish(out))
}

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, RleInput)> {
    let enc = |t: &str| RleInput {
        text: t.to_string(),
        decode: false,
    };
    vec![
        ("rle.preset.hallo", RleInput::default()),
        ("rle.preset.row", enc("WWWWWWWWWWWWBWWWWWWWWWWWWBBB")),
        ("rle.preset.digits", enc("A5555B11C")),
        ("rle.preset.short", enc("ABBA")),
        (
            "rle.preset.decode",
            RleInput {
                text: "H4ALLO".to_string(),
                decode: true,
            },
        ),
        (
            "rle.preset.decode_digits",
            RleInput {
                text: "A4\\5B\\1\\1C".to_string(),
                decode: true,
            },
        ),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "rle.title.encode",
        "Run-length encoding",
        "Lauflängenkodierung",
    ),
    e(
        "rle.title.decode",
        "Run-length decoding",
        "Lauflängendekodierung",
    ),
    e("rle.table.encode", "Runs", "Läufe"),
    e(
        "rle.table.decode",
        "Tokens of the code",
        "Bausteine des Codes",
    ),
    e("rle.col.symbol", "symbol", "Symbol"),
    e("rle.col.count", "count", "Anzahl"),
    e("rle.col.written", "written", "geschrieben"),
    e("rle.col.saved", "saved", "gespart"),
    e("rle.col.read", "read", "gelesen"),
    e("rle.col.output", "output", "Ausgabe"),
    e(
        "rle.err.count_without_symbol",
        "the count {count} at position {pos} is not followed by a symbol",
        "auf die Anzahl {count} an Position {pos} folgt kein Symbol",
    ),
    e(
        "rle.err.dangling_escape",
        "the backslash at position {pos} escapes nothing (write \\\\ for a backslash)",
        "der Backslash an Position {pos} maskiert nichts (für einen Backslash \\\\ schreiben)",
    ),
    e(
        "rle.err.zero_count",
        "the count at position {pos} is 0; a run has at least one symbol",
        "die Anzahl an Position {pos} ist 0; ein Lauf hat mindestens ein Symbol",
    ),
    e(
        "rle.err.decoded_too_long",
        "the decoded text would have more than {max} characters",
        "der dekodierte Text hätte mehr als {max} Zeichen",
    ),
    e(
        "rle.code.0",
        "for each run of one symbol c, n times in a row (left to right):",
        "für jeden Lauf eines Symbols c, n-mal hintereinander (von links nach rechts):",
    ),
    e(
        "rle.code.1",
        "  if n ≥ 3: write the count n, then c",
        "  falls n ≥ 3: schreibe die Anzahl n, dann c",
    ),
    e(
        "rle.code.2",
        "  else: write c n times (1 or 2)",
        "  sonst: schreibe c n-mal (1 oder 2)",
    ),
    e(
        "rle.code.3",
        "  a digit or \\ as c is written \\c (escaped)",
        "  eine Ziffer oder \\ als c wird als \\c geschrieben (maskiert)",
    ),
    e(
        "rle.code.4",
        "compare the lengths of the text and the code",
        "vergleiche die Längen von Text und Code",
    ),
    e(
        "rle.decode.code.0",
        "read the code from left to right:",
        "lies den Code von links nach rechts:",
    ),
    e(
        "rle.decode.code.1",
        "  digits: the count n; the next symbol c (after \\ if escaped): write c n times",
        "  Ziffern: die Anzahl n; das nächste Symbol c (nach \\, falls maskiert): schreibe c n-mal",
    ),
    e(
        "rle.decode.code.2",
        "  \\c: the symbol c itself, once",
        "  \\c: das Symbol c selbst, einmal",
    ),
    e(
        "rle.decode.code.3",
        "  any other symbol: write it once",
        "  jedes andere Symbol: schreibe es einmal",
    ),
    e(
        "rle.decode.code.4",
        "compare the lengths of the text and the code",
        "vergleiche die Längen von Text und Code",
    ),
    e(
        "rle.msg.run",
        "Run {k}: '{symbol}' {n} times. A run of 3 or more is written as count and symbol: {written}.",
        "Lauf {k}: '{symbol}' {n}-mal. Ein Lauf von 3 oder mehr wird als Anzahl und Symbol geschrieben: {written}.",
    ),
    e(
        "rle.msg.run_escaped",
        "Run {k}: '{symbol}' {n} times: count and symbol, the symbol escaped with \\ so that it is not read as part of the count: {written}.",
        "Lauf {k}: '{symbol}' {n}-mal: Anzahl und Symbol, das Symbol mit \\ maskiert, damit es nicht als Teil der Anzahl gelesen wird: {written}.",
    ),
    e(
        "rle.msg.short",
        "Run {k}: '{symbol}' {n} time(s). Shorter than 3: a count would save nothing, so the symbol is written as it is: {written}.",
        "Lauf {k}: '{symbol}' {n}-mal. Kürzer als 3: eine Anzahl spart nichts, also wird das Symbol so geschrieben: {written}.",
    ),
    e(
        "rle.msg.short_escaped",
        "Run {k}: '{symbol}' {n} time(s). A digit in the data is escaped with \\, else the decoder would read it as a count: {written}.",
        "Lauf {k}: '{symbol}' {n}-mal. Eine Ziffer in den Daten wird mit \\ maskiert, sonst läse der Decoder sie als Anzahl: {written}.",
    ),
    e(
        "rle.msg.decode_run",
        "Token {k}: '{read}' starts with digits, a count: '{symbol}' {n} times.",
        "Baustein {k}: '{read}' beginnt mit Ziffern, einer Anzahl: '{symbol}' {n}-mal.",
    ),
    e(
        "rle.msg.decode_escaped",
        "Token {k}: '{read}' is an escaped symbol: '{symbol}' once (a digit, not a count).",
        "Baustein {k}: '{read}' ist ein maskiertes Symbol: '{symbol}' einmal (eine Ziffer, keine Anzahl).",
    ),
    e(
        "rle.msg.decode_plain",
        "Token {k}: '{read}' is a plain symbol: written once.",
        "Baustein {k}: '{read}' ist ein gewöhnliches Symbol: einmal geschrieben.",
    ),
    e(
        "rle.msg.compare_saved",
        "The text has {text_len} characters, the code {code_len}: {saved} saved ({percent} %).",
        "Der Text hat {text_len} Zeichen, der Code {code_len}: {saved} gespart ({percent} %).",
    ),
    e(
        "rle.msg.compare_grew",
        "The text has {text_len} characters, the code {code_len}: the code is {grew} longer. Run-length encoding pays only where symbols repeat.",
        "Der Text hat {text_len} Zeichen, der Code {code_len}: der Code ist {grew} länger. Lauflängenkodierung lohnt nur, wo sich Symbole wiederholen.",
    ),
    e(
        "rle.sum.encoded",
        "code {value} ({saved} characters saved)",
        "Code {value} ({saved} Zeichen gespart)",
    ),
    e("rle.sum.decoded", "text {value}", "Text {value}"),
    e("rle.preset.hallo", "HAAAALLO", "HAAAALLO"),
    e(
        "rle.preset.row",
        "A row of a black-and-white image",
        "Eine Zeile eines Schwarz-Weiß-Bildes",
    ),
    e(
        "rle.preset.digits",
        "Digits in the data (escaped)",
        "Ziffern in den Daten (maskiert)",
    ),
    e(
        "rle.preset.short",
        "No run of 3: nothing saved",
        "Kein Lauf von 3: nichts gespart",
    ),
    e("rle.preset.decode", "Decode H4ALLO", "H4ALLO dekodieren"),
    e(
        "rle.preset.decode_digits",
        "Decode a code with escaped digits",
        "Einen Code mit maskierten Ziffern dekodieren",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn enc(t: &str) -> String {
        rle(&RleInput {
            text: t.into(),
            decode: false,
        })
        .unwrap()
        .code
    }

    fn dec(t: &str) -> Result<String, RleError> {
        rle(&RleInput {
            text: t.into(),
            decode: true,
        })
        .map(|r| r.text)
    }

    #[test]
    fn the_course_example_and_escapes_by_hand() {
        assert_eq!(enc("HAAAALLO"), "H4ALLO");
        assert_eq!(enc("AAA"), "3A");
        assert_eq!(enc("AA"), "AA");
        assert_eq!(enc("A5555B11C"), "A4\\5B\\1\\1C");
        assert_eq!(enc("BBBBBBBBBBBB"), "12B");
        assert_eq!(enc("\\\\\\"), "3\\\\");
        assert_eq!(dec("H4ALLO").unwrap(), "HAAAALLO");
        assert_eq!(dec("12\\3").unwrap(), "333333333333");
        assert_eq!(dec("2A").unwrap(), "AA");
        assert_eq!(
            dec("A4"),
            Err(RleError::CountWithoutSymbol {
                count: "4".into(),
                pos: 2
            })
        );
        assert_eq!(dec("A\\"), Err(RleError::DanglingEscape { pos: 2 }));
        assert_eq!(dec("0A"), Err(RleError::ZeroCount { pos: 1 }));
        assert_eq!(
            dec("999999999A"),
            Err(RleError::DecodedTooLong { max: MAX_DECODED })
        );
        assert_eq!(dec(""), Err(RleError::Empty));
    }

    #[test]
    fn the_trace_counts_what_was_saved() {
        let r = rle(&RleInput::default()).unwrap();
        assert_eq!(r.saved(), 2);
        assert_eq!(r.trace.table.rows.len(), 4);
        assert_eq!(r.trace.result["encoded"], "H4ALLO");
        assert_eq!(r.trace.result["saved"], 2);
        assert_eq!(r.trace.table.rows[1].cells[3], Value::Text("4A".into()));
    }
}
