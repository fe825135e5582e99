//! Difference coding of a sequence (SYLLABUS 5): the first value, then each value minus the
//! one before. Neighbouring pixels of a photograph differ little, so the differences are small
//! numbers that a following code (Huffman, run-length) stores in fewer bits; decoding adds
//! them up again (a running sum), losslessly.

use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// The most values traced.
pub const MAX_VALUES: usize = 1024;

/// The largest magnitude of a value (differences stay exact in `i64`).
pub const MAX_VALUE: i64 = 1_000_000_000;

/// The sequence.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct DiffInput {
    /// The values, in order.
    pub values: Vec<i64>,
}

impl Default for DiffInput {
    fn default() -> Self {
        Self {
            values: vec![100, 102, 103, 103, 101, 98, 98, 99],
        }
    }
}

/// Why a sequence cannot be coded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DiffError {
    /// No values.
    #[error("the sequence is empty: give at least one value")]
    Empty,
    /// More than [`MAX_VALUES`].
    #[error("the sequence has {len} values; at most {max} are traced")]
    TooLong {
        /// The values given.
        len: usize,
        /// [`MAX_VALUES`].
        max: usize,
    },
    /// A value beyond ±[`MAX_VALUE`].
    #[error("the value {value} lies beyond ±{max}")]
    TooLarge {
        /// The value.
        value: i64,
        /// [`MAX_VALUE`].
        max: i64,
    },
}

impl crate::Explain for DiffError {
    fn message(&self) -> Message {
        let n = |x: usize| i64::try_from(x).unwrap_or(i64::MAX);
        match self {
            DiffError::Empty => Message::new("diff.err.empty"),
            DiffError::TooLong { len, max } => Message::new("diff.err.too_long")
                .arg("len", n(*len))
                .arg("max", n(*max)),
            DiffError::TooLarge { value, max } => Message::new("diff.err.too_large")
                .arg("value", *value)
                .arg("max", *max),
        }
    }
}

/// A traced difference coding.
#[derive(Debug, Clone, PartialEq)]
pub struct Diff {
    /// The trace.
    pub trace: Trace,
    /// The values.
    pub values: Vec<i64>,
    /// The code: the first value, then the differences.
    pub encoded: Vec<i64>,
}

/// The bits of a signed integer in two's complement that holds every value of `lo..=hi`.
pub fn signed_bits(lo: i64, hi: i64) -> u32 {
    let mut b = 1;
    while b < 64 && !(lo >= -(1i64 << (b - 1)) && hi < (1i64 << (b - 1))) {
        b += 1;
    }
    b
}

/// Codes the sequence and traces every difference and its decoding.
pub fn diff(input: &DiffInput) -> Result<Diff, DiffError> {
    let v = &input.values;
    if v.is_empty() {
        return Err(DiffError::Empty);
    }
    if v.len() > MAX_VALUES {
        return Err(DiffError::TooLong {
            len: v.len(),
            max: MAX_VALUES,
        });
    }
    if let Some(&value) = v.iter().find(|x| x.abs() > MAX_VALUE) {
        return Err(DiffError::TooLarge {
            value,
            max: MAX_VALUE,
        });
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "diff.table",
        &[
            ("i", "i"),
            ("value", "diff.col.value"),
            ("difference", "diff.col.difference"),
            ("decoded", "diff.col.decoded"),
        ],
    );
    let mut trace = Trace::new("diff-coding", "diff.title", input_json, table);
    trace.pseudocode = (0..4).map(|i| format!("diff.code.{i}")).collect();
    let mut encoded = Vec::with_capacity(v.len());
    for (i, &x) in v.iter().enumerate() {
        let (d, msg) = if i == 0 {
            (x, Message::new("diff.msg.first").arg("value", x))
        } else {
            let d = x - v[i - 1];
            (
                d,
                Message::new("diff.msg.difference")
                    .arg("i", i64::try_from(i).unwrap_or(0))
                    .arg("value", x)
                    .arg("before", v[i - 1])
                    .arg("d", d),
            )
        };
        encoded.push(d);
        let row = trace.table.rows.len();
        let s = trace.push(
            Step::new(usize::from(i > 0), msg)
                .var("x", x)
                .var("d", d)
                .row(row),
        );
        trace.table.push(
            Some(s),
            vec![
                Value::Int(i64::try_from(i).unwrap_or(0)),
                Value::Int(x),
                Value::Int(d),
                Value::Int(x),
            ],
        );
    }
    let (lo, hi) = (
        v.iter().copied().min().unwrap_or(0),
        v.iter().copied().max().unwrap_or(0),
    );
    let rest = &encoded[1..];
    let (dlo, dhi) = (
        rest.iter().copied().min().unwrap_or(0),
        rest.iter().copied().max().unwrap_or(0),
    );
    let (vb, db) = (signed_bits(lo.min(0), hi), signed_bits(dlo, dhi));
    trace.push(Step::new(
        2,
        Message::new("diff.msg.range")
            .arg("lo", lo)
            .arg("hi", hi)
            .arg("dlo", dlo)
            .arg("dhi", dhi)
            .arg("vbits", i64::from(vb))
            .arg("dbits", i64::from(db)),
    ));
    trace.push(Step::new(3, Message::new("diff.msg.decode")));
    let text: Vec<String> = encoded.iter().map(i64::to_string).collect();
    trace
        .summary
        .push(Message::new("diff.sum").arg("value", text.join(" ")));
    trace.result = serde_json::json!({
        "encoded": encoded,
        "decoded": v,
        "value_bits": vb,
        "difference_bits": db,
    });
    Ok(Diff {
        trace,
        values: v.clone(),
        encoded,
    })
}

/// The running sum of a difference code: the values back.
pub fn undiff(encoded: &[i64]) -> Vec<i64> {
    encoded
        .iter()
        .scan(0i64, |acc, &d| {
            *acc += d;
            Some(*acc)
        })
        .collect()
}

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, DiffInput)> {
    vec![
        ("diff.preset.row", DiffInput::default()),
        (
            "diff.preset.ramp",
            DiffInput {
                values: vec![10, 20, 30, 40, 50, 60, 70, 80],
            },
        ),
        (
            "diff.preset.edge",
            DiffInput {
                values: vec![12, 12, 13, 12, 200, 201, 201, 200],
            },
        ),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e("diff.title", "Difference coding", "Differenzkodierung"),
    e("diff.table", "Differences", "Differenzen"),
    e("diff.col.value", "value", "Wert"),
    e("diff.col.difference", "code", "Code"),
    e("diff.col.decoded", "decoded", "dekodiert"),
    e(
        "diff.err.empty",
        "the sequence is empty: give at least one value",
        "die Folge ist leer: mindestens einen Wert angeben",
    ),
    e(
        "diff.err.too_long",
        "the sequence has {len} values; at most {max} are traced",
        "die Folge hat {len} Werte; höchstens {max} sind erlaubt",
    ),
    e(
        "diff.err.too_large",
        "the value {value} lies beyond ±{max}",
        "der Wert {value} liegt jenseits von ±{max}",
    ),
    e(
        "diff.code.0",
        "d₀ ← x₀ (the first value as it is)",
        "d₀ ← x₀ (der erste Wert, wie er ist)",
    ),
    e(
        "diff.code.1",
        "for i = 1 … n−1: dᵢ ← xᵢ − xᵢ₋₁",
        "für i = 1 … n−1: dᵢ ← xᵢ − xᵢ₋₁",
    ),
    e(
        "diff.code.2",
        "compare the range of the values with the range of the differences",
        "vergleiche den Wertebereich der Werte mit dem der Differenzen",
    ),
    e(
        "diff.code.3",
        "decode: x₀ ← d₀, xᵢ ← xᵢ₋₁ + dᵢ",
        "dekodiere: x₀ ← d₀, xᵢ ← xᵢ₋₁ + dᵢ",
    ),
    e(
        "diff.msg.first",
        "The first value is stored as it is: d₀ = {value}.",
        "Der erste Wert wird unverändert gespeichert: d₀ = {value}.",
    ),
    e(
        "diff.msg.difference",
        "d{i} = x{i} − x before = {value} − {before} = {d}.",
        "d{i} = x{i} − Vorgänger = {value} − {before} = {d}.",
    ),
    e(
        "diff.msg.range",
        "The values lie in [{lo}, {hi}] ({vbits} bits each as signed integers), the differences after the first in [{dlo}, {dhi}] ({dbits} bits): small numbers that a Huffman or run-length code stores compactly.",
        "Die Werte liegen in [{lo}, {hi}] ({vbits} Bits je Wert als vorzeichenbehaftete Ganzzahl), die Differenzen nach dem ersten in [{dlo}, {dhi}] ({dbits} Bits): kleine Zahlen, die ein Huffman- oder Lauflängencode kompakt speichert.",
    ),
    e(
        "diff.msg.decode",
        "Decoding adds the differences up (a running sum) and gives every value back exactly: difference coding is lossless.",
        "Beim Dekodieren werden die Differenzen aufsummiert (laufende Summe); jeder Wert kommt exakt zurück: die Differenzkodierung ist verlustfrei.",
    ),
    e("diff.sum", "code {value}", "Code {value}"),
    e(
        "diff.preset.row",
        "A row of a photograph",
        "Eine Zeile eines Fotos",
    ),
    e("diff.preset.ramp", "A ramp", "Eine Rampe"),
    e(
        "diff.preset.edge",
        "An edge: one large difference",
        "Eine Kante: eine große Differenz",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn by_hand() {
        let d = diff(&DiffInput::default()).unwrap();
        assert_eq!(d.encoded, vec![100, 2, 1, 0, -2, -3, 0, 1]);
        assert_eq!(undiff(&d.encoded), d.values);
        assert_eq!(signed_bits(-3, 2), 3);
        assert_eq!(signed_bits(0, 103), 8);
        assert_eq!(signed_bits(-4, 3), 3);
        assert_eq!(signed_bits(0, 0), 1);
    }
}
