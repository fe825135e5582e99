//! Quantisation from true colour (8 bits per channel, 24 bits) to high colour RGB565 (16 bits:
//! 5 for red, 6 for green, 5 for blue; SYLLABUS 5). Each channel keeps its top bits
//! (`R5 = R >> 3`, `G6 = G >> 2`, `B5 = B >> 3`, truncation as the hardware does), the packed
//! word is `R5 << 11 | G6 << 5 | B5` (red in the high bits), and back to 8 bits each field is
//! widened by bit replication (`R' = R5 << 3 | R5 >> 2`), so that 0 maps to 0 and 31 to 255.

use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// A true-colour pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct QuantizeInput {
    /// R, G, B in 0–255.
    pub rgb: [i64; 3],
}

impl Default for QuantizeInput {
    fn default() -> Self {
        Self {
            rgb: [200, 100, 50],
        }
    }
}

/// Why a colour cannot be quantised.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum QuantizeError {
    /// A channel outside 0–255.
    #[error("the channel {channel} = {value} lies outside 0–255")]
    Channel {
        /// R, G or B.
        channel: &'static str,
        /// The value given.
        value: i64,
    },
}

impl crate::Explain for QuantizeError {
    fn message(&self) -> Message {
        match self {
            QuantizeError::Channel { channel, value } => Message::new("quantize.err.channel")
                .arg("channel", *channel)
                .arg("value", *value),
        }
    }
}

/// A traced quantisation.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantize {
    /// The trace.
    pub trace: Trace,
    /// The fields R5, G6, B5.
    pub fields: [u16; 3],
    /// The 16-bit word.
    pub packed: u16,
    /// Back to 8 bits by bit replication.
    pub rgb: [u8; 3],
    /// Original − restored, per channel.
    pub error: [i64; 3],
}

/// The bits of each field: 5, 6, 5.
pub const BITS: [u32; 3] = [5, 6, 5];

/// A field of `bits` bits widened to 8 by repeating its top bits.
pub fn replicate(field: u16, bits: u32) -> u8 {
    let wide = (field << (8 - bits)) | (field >> (2 * bits - 8));
    u8::try_from(wide & 0xFF).unwrap_or(u8::MAX)
}

fn binary(x: u32, width: usize) -> String {
    format!("{x:0width$b}")
}

/// Quantises `input.rgb` to RGB565 and back, and traces every channel.
pub fn quantize(input: &QuantizeInput) -> Result<Quantize, QuantizeError> {
    const NAMES: [&str; 3] = ["R", "G", "B"];
    let mut c8 = [0u8; 3];
    for (i, &v) in input.rgb.iter().enumerate() {
        c8[i] = u8::try_from(v).map_err(|_| QuantizeError::Channel {
            channel: NAMES[i],
            value: v,
        })?;
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "quantize.table",
        &[
            ("channel", "quantize.col.channel"),
            ("value", "quantize.col.value"),
            ("binary", "quantize.col.binary"),
            ("field", "quantize.col.field"),
            ("field_binary", "quantize.col.field_binary"),
            ("restored", "quantize.col.restored"),
            ("error", "quantize.col.error"),
        ],
    );
    let mut trace = Trace::new("quantize", "quantize.title", input_json, table);
    trace.pseudocode = (0..4).map(|i| format!("quantize.code.{i}")).collect();
    let mut fields = [0u16; 3];
    let mut back = [0u8; 3];
    let mut error = [0i64; 3];
    for i in 0..3 {
        let bits = BITS[i];
        let f = u16::from(c8[i]) >> (8 - bits);
        let r = replicate(f, bits);
        fields[i] = f;
        back[i] = r;
        error[i] = i64::from(c8[i]) - i64::from(r);
        let row = trace.table.rows.len();
        let width = bits as usize;
        let s = trace.push(
            Step::new(
                0,
                Message::new("quantize.msg.channel")
                    .arg("channel", NAMES[i])
                    .arg("value", i64::from(c8[i]))
                    .arg("binary", binary(u32::from(c8[i]), 8))
                    .arg("bits", i64::from(bits))
                    .arg("shift", i64::from(8 - bits))
                    .arg("field", i64::from(f))
                    .arg("field_binary", binary(u32::from(f), width))
                    .arg("restored", i64::from(r))
                    .arg("error", error[i]),
            )
            .var(&format!("{}{bits}", NAMES[i]), i64::from(f))
            .var(&format!("{}′", NAMES[i]), i64::from(r))
            .row(row),
        );
        trace.table.push(
            Some(s),
            vec![
                Value::from(NAMES[i]),
                Value::Int(i64::from(c8[i])),
                Value::Text(binary(u32::from(c8[i]), 8)),
                Value::Int(i64::from(f)),
                Value::Text(binary(u32::from(f), width)),
                Value::Int(i64::from(r)),
                Value::Int(error[i]),
            ],
        );
    }
    let packed = (fields[0] << 11) | (fields[1] << 5) | fields[2];
    trace.push(
        Step::new(
            1,
            Message::new("quantize.msg.packed")
                .arg("r", i64::from(fields[0]))
                .arg("g", i64::from(fields[1]))
                .arg("b", i64::from(fields[2]))
                .arg("packed", i64::from(packed))
                .arg("hex", format!("0x{packed:04X}"))
                .arg("binary", {
                    let b = binary(u32::from(packed), 16);
                    format!("{} {} {}", &b[..5], &b[5..11], &b[11..])
                }),
        )
        .var("packed", i64::from(packed)),
    );
    trace.push(Step::new(2, Message::new("quantize.msg.replicate")));
    let sq: i64 = error.iter().map(|e| e * e).sum();
    trace.push(Step::new(
        3,
        Message::new("quantize.msg.error")
            .arg("er", error[0])
            .arg("eg", error[1])
            .arg("eb", error[2])
            .arg("sq", sq),
    ));
    trace.summary.push(
        Message::new("quantize.sum")
            .arg("packed", i64::from(packed))
            .arg("hex", format!("0x{packed:04X}"))
            .arg(
                "rgb",
                Value::tuple(back.iter().map(|&c| i64::from(c)).collect::<Vec<_>>()),
            ),
    );
    trace.result = serde_json::json!({
        "packed": packed,
        "fields": fields,
        "rgb": back,
        "error": error,
    });
    Ok(Quantize {
        trace,
        fields,
        packed,
        rgb: back,
        error,
    })
}

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, QuantizeInput)> {
    let q = |r, g, b| QuantizeInput { rgb: [r, g, b] };
    vec![
        ("quantize.preset.orange", QuantizeInput::default()),
        ("quantize.preset.white", q(255, 255, 255)),
        ("quantize.preset.grey", q(127, 127, 127)),
        ("quantize.preset.worst", q(7, 3, 7)),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "quantize.title",
        "True colour to high colour (RGB565)",
        "True Color nach High Color (RGB565)",
    ),
    e("quantize.table", "Channels", "Kanäle"),
    e("quantize.col.channel", "channel", "Kanal"),
    e("quantize.col.value", "8 bits", "8 Bit"),
    e("quantize.col.binary", "binary", "binär"),
    e("quantize.col.field", "field", "Feld"),
    e("quantize.col.field_binary", "field binary", "Feld binär"),
    e("quantize.col.restored", "restored", "zurück"),
    e("quantize.col.error", "error", "Fehler"),
    e(
        "quantize.err.channel",
        "the channel {channel} = {value} lies outside 0–255",
        "der Kanal {channel} = {value} liegt außerhalb von 0–255",
    ),
    e(
        "quantize.code.0",
        "R5 ← R >> 3, G6 ← G >> 2, B5 ← B >> 3 (keep the top bits)",
        "R5 ← R >> 3, G6 ← G >> 2, B5 ← B >> 3 (die oberen Bits behalten)",
    ),
    e(
        "quantize.code.1",
        "packed ← R5 << 11 | G6 << 5 | B5 (red in the high bits)",
        "gepackt ← R5 << 11 | G6 << 5 | B5 (Rot in den hohen Bits)",
    ),
    e(
        "quantize.code.2",
        "back: R′ ← R5 << 3 | R5 >> 2, G′ ← G6 << 2 | G6 >> 4, B′ likewise",
        "zurück: R′ ← R5 << 3 | R5 >> 2, G′ ← G6 << 2 | G6 >> 4, B′ ebenso",
    ),
    e(
        "quantize.code.3",
        "error ← original − restored",
        "Fehler ← Original − zurückgewonnen",
    ),
    e(
        "quantize.msg.channel",
        "{channel} = {value} = {binary}₂: keep the top {bits} bits (shift right by {shift}): {field} = {field_binary}₂. Back by repeating the top bits: {restored}; error {error}.",
        "{channel} = {value} = {binary}₂: die oberen {bits} Bits behalten (um {shift} nach rechts schieben): {field} = {field_binary}₂. Zurück durch Wiederholen der oberen Bits: {restored}; Fehler {error}.",
    ),
    e(
        "quantize.msg.packed",
        "The 16-bit word: R5 = {r}, G6 = {g}, B5 = {b} side by side, {binary}₂ = {packed} = {hex}. Green gets the sixth bit because the eye tells shades of green apart best.",
        "Das 16-Bit-Wort: R5 = {r}, G6 = {g}, B5 = {b} nebeneinander, {binary}₂ = {packed} = {hex}. Grün bekommt das sechste Bit, weil das Auge Grüntöne am feinsten unterscheidet.",
    ),
    e(
        "quantize.msg.replicate",
        "Bit replication fills the missing low bits with the field's top bits: 0 stays 0 and the largest field (31 or 63) becomes 255, so black and white survive; appending zeros instead would make white 248.",
        "Die Bitwiederholung füllt die fehlenden unteren Bits mit den oberen Bits des Felds: 0 bleibt 0, und das größte Feld (31 oder 63) wird 255, Schwarz und Weiß bleiben also erhalten; mit angehängten Nullen würde Weiß zu 248.",
    ),
    e(
        "quantize.msg.error",
        "The error per channel: ({er}, {eg}, {eb}), squared and summed {sq}. At most 7 for red and blue, 3 for green: 65 536 colours instead of 16.7 million.",
        "Der Fehler je Kanal: ({er}, {eg}, {eb}), quadriert und summiert {sq}. Höchstens 7 für Rot und Blau, 3 für Grün: 65 536 Farben statt 16,7 Millionen.",
    ),
    e(
        "quantize.sum",
        "packed {packed} ({hex}), back {rgb}",
        "gepackt {packed} ({hex}), zurück {rgb}",
    ),
    e("quantize.preset.orange", "An orange", "Ein Orange"),
    e("quantize.preset.white", "White", "Weiß"),
    e("quantize.preset.grey", "Middle grey", "Mittleres Grau"),
    e(
        "quantize.preset.worst",
        "The largest error",
        "Der größte Fehler",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn by_hand() {
        // 200 = 11001000 → 11001 = 25 → 11001110 = 206; 100 = 01100100 → 011001 = 25 →
        // 01100101 = 101; 50 = 00110010 → 00110 = 6 → 00110001 = 49.
        let q = quantize(&QuantizeInput::default()).unwrap();
        assert_eq!(q.fields, [25, 25, 6]);
        assert_eq!(q.packed, (25 << 11) | (25 << 5) | 6);
        assert_eq!(q.rgb, [206, 101, 49]);
        assert_eq!(q.error, [-6, -1, 1]);
        let w = quantize(&QuantizeInput {
            rgb: [255, 255, 255],
        })
        .unwrap();
        assert_eq!((w.packed, w.rgb), (0xFFFF, [255, 255, 255]));
        assert!(quantize(&QuantizeInput { rgb: [256, 0, 0] }).is_err());
    }
}
