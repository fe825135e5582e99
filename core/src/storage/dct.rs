//! The DCT of an 8×8 block as in baseline JPEG (SYLLABUS 5).
//!
//! The block (rows first, values 0–255) is shifted to −128…127 and transformed by the
//! orthonormal two-dimensional DCT-II,
//! `F(u,v) = ¼ C(u) C(v) Σ_y Σ_x f(y,x) cos((2y+1)uπ/16) cos((2x+1)vπ/16)` with `C(0) = 1/√2`,
//! `C(k) = 1` otherwise (u the row's frequency, downwards; v the column's, to the right). Each
//! coefficient is divided by the JPEG luminance table scaled to the quality q by the IJG
//! formula `S = q < 50 ? ⌊5000/q⌋ : 200 − 2q`, entry `clamp(⌊(S·T + 50)/100⌋, 1, 255)`, and
//! rounded half away from zero. The 64 quantised values are read in the zig-zag order, the
//! zeros at the end are one end-of-block; the block is rebuilt by multiplying back, the inverse
//! DCT, adding 128 and rounding to 0–255.

use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// The JPEG luminance quantisation table (ITU T.81, Annex K.1), rows first.
pub const LUMINANCE: [[u16; 8]; 8] = [
    [16, 11, 10, 16, 24, 40, 51, 61],
    [12, 12, 14, 19, 26, 58, 60, 55],
    [14, 13, 16, 24, 40, 57, 69, 56],
    [14, 17, 22, 29, 51, 87, 80, 62],
    [18, 22, 37, 56, 68, 109, 103, 77],
    [24, 35, 55, 64, 81, 104, 113, 92],
    [49, 64, 78, 87, 103, 121, 120, 101],
    [72, 92, 95, 98, 112, 100, 103, 99],
];

/// The zig-zag order: the k-th value read is the coefficient (row, column) `ZIGZAG[k]`.
pub const ZIGZAG: [(usize, usize); 64] = zigzag();

const fn zigzag() -> [(usize, usize); 64] {
    let mut out = [(0, 0); 64];
    let (mut r, mut c) = (0usize, 0usize);
    let mut k = 0;
    while k < 64 {
        out[k] = (r, c);
        k += 1;
        if (r + c) % 2 == 0 {
            // Up and to the right.
            if c == 7 {
                r += 1;
            } else if r == 0 {
                c += 1;
            } else {
                r -= 1;
                c += 1;
            }
        } else if r == 7 {
            c += 1;
        } else if c == 0 {
            r += 1;
        } else {
            r += 1;
            c -= 1;
        }
    }
    out
}

/// An 8×8 block and the quality.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct DctInput {
    /// 64 values 0–255, rows first.
    pub block: Vec<i64>,
    /// The JPEG quality 1–100 (50: the table as printed).
    pub quality: i64,
}

/// The block of the JPEG examples (a detail of a photograph).
pub const EXAMPLE: [i64; 64] = [
    52, 55, 61, 66, 70, 61, 64, 73, 63, 59, 55, 90, 109, 85, 69, 72, 62, 59, 68, 113, 144, 104, 66,
    73, 63, 58, 71, 122, 154, 106, 70, 69, 67, 61, 68, 104, 126, 88, 68, 70, 79, 65, 60, 70, 77,
    68, 58, 75, 85, 71, 64, 59, 55, 61, 65, 83, 87, 79, 69, 68, 65, 76, 78, 94,
];

impl Default for DctInput {
    fn default() -> Self {
        Self {
            block: EXAMPLE.to_vec(),
            quality: 50,
        }
    }
}

/// Why a block cannot be transformed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DctError {
    /// Not 64 values.
    #[error("a block has 64 values (8 rows of 8), got {got}")]
    Size {
        /// The count given.
        got: usize,
    },
    /// A value outside 0–255.
    #[error("the value {value} at row {row}, column {col} lies outside 0–255")]
    Value {
        /// The value.
        value: i64,
        /// Its row (1–8).
        row: usize,
        /// Its column (1–8).
        col: usize,
    },
    /// A quality outside 1–100.
    #[error("the quality {value} lies outside 1–100")]
    Quality {
        /// The value given.
        value: i64,
    },
}

impl crate::Explain for DctError {
    fn message(&self) -> Message {
        let n = |x: usize| i64::try_from(x).unwrap_or(i64::MAX);
        match self {
            DctError::Size { got } => Message::new("dct.err.size").arg("got", n(*got)),
            DctError::Value { value, row, col } => Message::new("dct.err.value")
                .arg("value", *value)
                .arg("row", n(*row))
                .arg("col", n(*col)),
            DctError::Quality { value } => Message::new("dct.err.quality").arg("value", *value),
        }
    }
}

/// An 8×8 matrix of decimals.
pub type Block = [[f64; 8]; 8];

/// A traced block.
#[derive(Debug, Clone, PartialEq)]
pub struct Dct {
    /// The trace.
    pub trace: Trace,
    /// The block as given.
    pub block: [[i64; 8]; 8],
    /// The coefficients F(u, v).
    pub coefficients: Block,
    /// The scaled quantisation table.
    pub table: [[i64; 8]; 8],
    /// The quantised coefficients.
    pub quantized: [[i64; 8]; 8],
    /// The quantised values in zig-zag order.
    pub zigzag: [i64; 64],
    /// The zig-zag index of the last value that is not 0, `None` when all are 0.
    pub last_nonzero: Option<usize>,
    /// The block rebuilt.
    pub reconstructed: [[i64; 8]; 8],
}

impl Dct {
    /// The largest |original − rebuilt|.
    pub fn max_error(&self) -> i64 {
        let mut m = 0;
        for y in 0..8 {
            for x in 0..8 {
                m = m.max((self.block[y][x] - self.reconstructed[y][x]).abs());
            }
        }
        m
    }

    /// The mean squared error over the block.
    pub fn mse(&self) -> f64 {
        let mut s = 0i64;
        for y in 0..8 {
            for x in 0..8 {
                let d = self.block[y][x] - self.reconstructed[y][x];
                s += d * d;
            }
        }
        s as f64 / 64.0
    }

    /// The quantised values that are not 0.
    pub fn nonzero(&self) -> usize {
        self.zigzag.iter().filter(|&&q| q != 0).count()
    }
}

/// The IJG scale of quality `q` (1–100): `q < 50 ? ⌊5000/q⌋ : 200 − 2q`.
pub fn quality_scale(q: i64) -> i64 {
    if q < 50 { 5000 / q } else { 200 - 2 * q }
}

/// The luminance table at quality `q`.
pub fn scaled_table(q: i64) -> [[i64; 8]; 8] {
    let s = quality_scale(q);
    let mut t = [[0i64; 8]; 8];
    for (row, base) in t.iter_mut().zip(&LUMINANCE) {
        for (cell, &b) in row.iter_mut().zip(base) {
            *cell = ((s * i64::from(b) + 50) / 100).clamp(1, 255);
        }
    }
    t
}

fn c(k: usize) -> f64 {
    if k == 0 {
        std::f64::consts::FRAC_1_SQRT_2
    } else {
        1.0
    }
}

fn cos_table() -> Block {
    let mut t = [[0.0; 8]; 8];
    for (x, row) in t.iter_mut().enumerate() {
        for (u, cell) in row.iter_mut().enumerate() {
            *cell = (((2 * x + 1) * u) as f64 * std::f64::consts::PI / 16.0).cos();
        }
    }
    t
}

/// The orthonormal 2D DCT-II of `f`.
pub fn forward(f: &Block) -> Block {
    let cos = cos_table();
    let mut out = [[0.0; 8]; 8];
    for (u, row) in out.iter_mut().enumerate() {
        for (v, cell) in row.iter_mut().enumerate() {
            let mut s = 0.0;
            for (y, frow) in f.iter().enumerate() {
                for (x, &fx) in frow.iter().enumerate() {
                    s += fx * cos[y][u] * cos[x][v];
                }
            }
            *cell = 0.25 * c(u) * c(v) * s;
        }
    }
    out
}

/// The inverse of [`forward`] (DCT-III).
pub fn inverse(coef: &Block) -> Block {
    let cos = cos_table();
    let mut out = [[0.0; 8]; 8];
    for (y, row) in out.iter_mut().enumerate() {
        for (x, cell) in row.iter_mut().enumerate() {
            let mut s = 0.0;
            for (u, crow) in coef.iter().enumerate() {
                for (v, &cv) in crow.iter().enumerate() {
                    s += c(u) * c(v) * cv * cos[y][u] * cos[x][v];
                }
            }
            *cell = 0.25 * s;
        }
    }
    out
}

/// Rounds half away from zero; a value within 1e-9 of a half counts as the half (the exact
/// value of a DC coefficient is a multiple of 1/8, which floating point misses by a few ulp).
pub fn round_half_away(x: f64) -> i64 {
    let twice = 2.0 * x;
    let snapped = if (twice - twice.round()).abs() < 1e-9 {
        twice.round() / 2.0
    } else {
        x
    };
    snapped.round() as i64
}

/// A value for a table cell: 2 places, a tiny residue shown as 0.
fn dec(x: f64) -> Value {
    let r = (x * 100.0).round() / 100.0;
    Value::Num(if r == 0.0 { 0.0 } else { r })
}

fn matrix_table<T: Copy>(
    id: &str,
    title: &str,
    m: &[[T; 8]; 8],
    cell: impl Fn(T) -> Value,
) -> Table {
    let cols: Vec<(String, String)> = (0..8).map(|j| (format!("c{j}"), j.to_string())).collect();
    let cols: Vec<(&str, &str)> = std::iter::once(("row", "·"))
        .chain(cols.iter().map(|(k, l)| (k.as_str(), l.as_str())))
        .collect();
    let mut t = Table::new(id, title, &cols);
    for (i, row) in m.iter().enumerate() {
        let mut cells = vec![Value::Int(i64::try_from(i).unwrap_or(0))];
        cells.extend(row.iter().map(|&x| cell(x)));
        t.push(None, cells);
    }
    t
}

/// Transforms, quantises and rebuilds the block, and traces every stage.
pub fn dct(input: &DctInput) -> Result<Dct, DctError> {
    if input.block.len() != 64 {
        return Err(DctError::Size {
            got: input.block.len(),
        });
    }
    if !(1..=100).contains(&input.quality) {
        return Err(DctError::Quality {
            value: input.quality,
        });
    }
    let mut block = [[0i64; 8]; 8];
    for (i, &v) in input.block.iter().enumerate() {
        if !(0..=255).contains(&v) {
            return Err(DctError::Value {
                value: v,
                row: i / 8 + 1,
                col: i % 8 + 1,
            });
        }
        block[i / 8][i % 8] = v;
    }
    let q = input.quality;
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let main = Table::new(
        "trace",
        "dct.table.zigzag",
        &[
            ("k", "k"),
            ("uv", "(u, v)"),
            ("f", "F(u,v)"),
            ("q", "Q(u,v)"),
            ("ratio", "F/Q"),
            ("quantized", "dct.col.quantized"),
        ],
    );
    let mut trace = Trace::new("dct", "dct.title", input_json, main);
    trace.pseudocode = (0..7).map(|i| format!("dct.code.{i}")).collect();

    // 1. Level shift.
    let mut shifted = [[0.0; 8]; 8];
    for y in 0..8 {
        for x in 0..8 {
            shifted[y][x] = (block[y][x] - 128) as f64;
        }
    }
    let mut s = Step::new(0, Message::new("dct.msg.shift"));
    s.tables
        .push(matrix_table("block", "dct.table.block", &block, Value::Int));
    s.tables
        .push(matrix_table("shifted", "dct.table.shifted", &shifted, dec));
    trace.push(s);

    // 2. The DCT.
    let coefficients = forward(&shifted);
    let dc = coefficients[0][0];
    let mut s = Step::new(
        1,
        Message::new("dct.msg.forward")
            .arg("dc", dec(dc))
            .arg("mean", dec(dc / 8.0 + 128.0)),
    );
    let coef_table = matrix_table("coefficients", "dct.table.coefficients", &coefficients, dec);
    s.tables.push(coef_table.clone());
    trace.push(s);

    // 3. The table at quality q.
    let table = scaled_table(q);
    let mut s = Step::new(
        2,
        Message::new("dct.msg.table")
            .arg("q", q)
            .arg("s", quality_scale(q)),
    );
    s.tables.push(matrix_table(
        "qtable",
        "dct.table.qtable",
        &table,
        Value::Int,
    ));
    trace.push(s);

    // 4. Quantisation, in zig-zag order (one row each).
    let mut quantized = [[0i64; 8]; 8];
    let mut zz = [0i64; 64];
    for (k, &(u, v)) in ZIGZAG.iter().enumerate() {
        let ratio = coefficients[u][v] / table[u][v] as f64;
        let qv = round_half_away(ratio);
        quantized[u][v] = qv;
        zz[k] = qv;
        trace.table.push(
            None,
            vec![
                Value::Int(i64::try_from(k).unwrap_or(0)),
                Value::tuple([i64::try_from(u).unwrap_or(0), i64::try_from(v).unwrap_or(0)]),
                dec(coefficients[u][v]),
                Value::Int(table[u][v]),
                dec(ratio),
                Value::Int(qv),
            ],
        );
    }
    let nonzero = zz.iter().filter(|&&x| x != 0).count();
    let mut s = Step::new(
        3,
        Message::new("dct.msg.quantize")
            .arg("nonzero", i64::try_from(nonzero).unwrap_or(0))
            .arg("dc", dec(dc))
            .arg("qdc", table[0][0])
            .arg("dcq", quantized[0][0]),
    )
    .row(0);
    s.tables.push(matrix_table(
        "quantized",
        "dct.table.quantized",
        &quantized,
        Value::Int,
    ));
    trace.push(s);

    // 5. Zig-zag and the zeros at the end.
    let last_nonzero = zz.iter().rposition(|&x| x != 0);
    let trailing = last_nonzero.map_or(64, |l| 63 - l);
    let until = last_nonzero.map_or(0, |l| l + 1);
    let shown: Vec<String> = zz[..until].iter().map(i64::to_string).collect();
    // The AC values as (zeros before, value) pairs, then EOB.
    let mut pairs = Vec::new();
    let mut run = 0;
    for &x in &zz[1..until.max(1)] {
        if x == 0 {
            run += 1;
        } else {
            pairs.push(format!("({run}, {x})"));
            run = 0;
        }
    }
    pairs.push("EOB".to_string());
    trace.push(
        Step::new(
            4,
            Message::new("dct.msg.zigzag")
                .arg("values", shown.join(" "))
                .arg("trailing", i64::try_from(trailing).unwrap_or(0))
                .arg("pairs", pairs.join(" ")),
        )
        .row(last_nonzero.unwrap_or(0))
        .var("EOB", i64::try_from(trailing).unwrap_or(0)),
    );

    // 6. Rebuilt.
    let mut dequant = [[0.0; 8]; 8];
    for u in 0..8 {
        for v in 0..8 {
            dequant[u][v] = (quantized[u][v] * table[u][v]) as f64;
        }
    }
    let back = inverse(&dequant);
    let mut reconstructed = [[0i64; 8]; 8];
    let mut error = [[0i64; 8]; 8];
    for y in 0..8 {
        for x in 0..8 {
            reconstructed[y][x] = round_half_away(back[y][x] + 128.0).clamp(0, 255);
            error[y][x] = block[y][x] - reconstructed[y][x];
        }
    }
    let mut s = Step::new(5, Message::new("dct.msg.reconstruct"));
    s.tables.push(matrix_table(
        "dequantized",
        "dct.table.dequantized",
        &dequant,
        dec,
    ));
    s.tables.push(matrix_table(
        "reconstructed",
        "dct.table.reconstructed",
        &reconstructed,
        Value::Int,
    ));
    trace.push(s);

    let out = Dct {
        trace,
        block,
        coefficients,
        table,
        quantized,
        zigzag: zz,
        last_nonzero,
        reconstructed,
    };
    let (max_error, mse) = (out.max_error(), out.mse());
    let mut trace = out.trace.clone();
    let mut s = Step::new(
        6,
        Message::new("dct.msg.error")
            .arg("max", max_error)
            .arg("mse", dec(mse))
            .arg("nonzero", i64::try_from(nonzero).unwrap_or(0)),
    );
    s.tables
        .push(matrix_table("error", "dct.table.error", &error, Value::Int));
    trace.push(s);
    trace.tables.push(coef_table);
    trace.summary.push(
        Message::new("dct.sum")
            .arg("nonzero", i64::try_from(nonzero).unwrap_or(0))
            .arg("max", max_error),
    );
    let rows =
        |m: &[[i64; 8]; 8]| serde_json::json!(m.iter().map(|r| r.to_vec()).collect::<Vec<_>>());
    trace.result = serde_json::json!({
        "coefficients": coefficients.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
        "table": rows(&table),
        "quantized": rows(&quantized),
        "zigzag": zz.to_vec(),
        "eob_zeros": trailing,
        "reconstructed": rows(&reconstructed),
        "max_error": max_error,
        "mse": mse,
    });
    Ok(Dct { trace, ..out })
}

/// Named example blocks: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, DctInput)> {
    let mk = |f: &dyn Fn(usize, usize) -> i64| DctInput {
        block: (0..64).map(|i| f(i / 8, i % 8)).collect(),
        quality: 50,
    };
    vec![
        ("dct.preset.photo", DctInput::default()),
        ("dct.preset.flat", mk(&|_, _| 128)),
        (
            "dct.preset.ramp",
            mk(&|_, x| i64::try_from(64 + 16 * x).unwrap_or(0)),
        ),
        ("dct.preset.edge", mk(&|_, x| if x < 4 { 40 } else { 210 })),
        (
            "dct.preset.checker",
            mk(&|y, x| if (x + y) % 2 == 0 { 255 } else { 0 }),
        ),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "dct.title",
        "DCT of an 8×8 block (JPEG)",
        "DCT eines 8×8-Blocks (JPEG)",
    ),
    e(
        "dct.table.zigzag",
        "Quantisation in zig-zag order",
        "Quantisierung in Zickzack-Reihenfolge",
    ),
    e("dct.col.quantized", "quantised", "quantisiert"),
    e("dct.table.block", "Block f(y, x)", "Block f(y, x)"),
    e("dct.table.shifted", "f − 128", "f − 128"),
    e(
        "dct.table.coefficients",
        "Coefficients F(u, v)",
        "Koeffizienten F(u, v)",
    ),
    e(
        "dct.table.qtable",
        "Quantisation table Q(u, v)",
        "Quantisierungstabelle Q(u, v)",
    ),
    e(
        "dct.table.quantized",
        "Quantised round(F/Q)",
        "Quantisiert round(F/Q)",
    ),
    e(
        "dct.table.dequantized",
        "Multiplied back F′ = q·Q",
        "Zurückmultipliziert F′ = q·Q",
    ),
    e(
        "dct.table.reconstructed",
        "Rebuilt block",
        "Rekonstruierter Block",
    ),
    e("dct.table.error", "Error f − f′", "Fehler f − f′"),
    e(
        "dct.err.size",
        "a block has 64 values (8 rows of 8), got {got}",
        "ein Block hat 64 Werte (8 Zeilen zu 8), angegeben sind {got}",
    ),
    e(
        "dct.err.value",
        "the value {value} at row {row}, column {col} lies outside 0–255",
        "der Wert {value} in Zeile {row}, Spalte {col} liegt außerhalb von 0–255",
    ),
    e(
        "dct.err.quality",
        "the quality {value} lies outside 1–100",
        "die Qualität {value} liegt außerhalb von 1–100",
    ),
    e(
        "dct.code.0",
        "f ← block − 128 (values around 0)",
        "f ← Block − 128 (Werte um 0)",
    ),
    e(
        "dct.code.1",
        "F(u,v) ← ¼ C(u) C(v) Σ_y Σ_x f(y,x) cos((2y+1)uπ/16) cos((2x+1)vπ/16)",
        "F(u,v) ← ¼ C(u) C(v) Σ_y Σ_x f(y,x) cos((2y+1)uπ/16) cos((2x+1)vπ/16)",
    ),
    e(
        "dct.code.2",
        "Q ← luminance table scaled to quality q: S = q<50 ? ⌊5000/q⌋ : 200−2q; ⌊(S·T+50)/100⌋ in [1, 255]",
        "Q ← Luminanztabelle, skaliert auf Qualität q: S = q<50 ? ⌊5000/q⌋ : 200−2q; ⌊(S·T+50)/100⌋ in [1, 255]",
    ),
    e(
        "dct.code.3",
        "quantise: F_q(u,v) ← round(F(u,v) / Q(u,v)) (halves away from 0)",
        "quantisiere: F_q(u,v) ← round(F(u,v) / Q(u,v)) (Hälften von 0 weg)",
    ),
    e(
        "dct.code.4",
        "read in zig-zag order; the zeros at the end are one EOB",
        "in Zickzack-Reihenfolge lesen; die Nullen am Ende sind ein EOB",
    ),
    e(
        "dct.code.5",
        "rebuild: F′ ← F_q · Q, inverse DCT, + 128, round to [0, 255]",
        "rekonstruiere: F′ ← F_q · Q, inverse DCT, + 128, auf [0, 255] runden",
    ),
    e(
        "dct.code.6",
        "error ← block − rebuilt",
        "Fehler ← Block − rekonstruiert",
    ),
    e(
        "dct.msg.shift",
        "Subtract 128 from every value, so that the values lie around 0 (−128 … 127) and the DC coefficient stays small.",
        "Von jedem Wert 128 abziehen, damit die Werte um 0 liegen (−128 … 127) und der DC-Koeffizient klein bleibt.",
    ),
    e(
        "dct.msg.forward",
        "The DCT writes the block as a sum of 64 cosine patterns. F(0,0) = {dc} is the DC coefficient, 8 times the mean (the mean brightness is {mean}); towards the lower right the patterns get finer and the coefficients of a smooth block small.",
        "Die DCT schreibt den Block als Summe von 64 Kosinusmustern. F(0,0) = {dc} ist der DC-Koeffizient, das 8-Fache des Mittelwerts (mittlere Helligkeit {mean}); nach rechts unten werden die Muster feiner und die Koeffizienten eines glatten Blocks klein.",
    ),
    e(
        "dct.msg.table",
        "The luminance table at quality {q}: scale S = {s} %. Fine patterns get large divisors, because the eye sees them least.",
        "Die Luminanztabelle bei Qualität {q}: Skalierung S = {s} %. Feine Muster bekommen große Teiler, weil das Auge sie am wenigsten sieht.",
    ),
    e(
        "dct.msg.quantize",
        "Each coefficient divided by its table entry and rounded (for example F(0,0) = {dc} / {qdc} → {dcq}): {nonzero} of 64 values stay non-zero. This rounding is where JPEG loses information.",
        "Jeder Koeffizient durch seinen Tabelleneintrag geteilt und gerundet (zum Beispiel F(0,0) = {dc} / {qdc} → {dcq}): {nonzero} von 64 Werten bleiben ungleich null. Bei diesem Runden verliert JPEG Information.",
    ),
    e(
        "dct.msg.zigzag",
        "In zig-zag order (low frequencies first): {values}, then {trailing} zeros, coded as one end-of-block. The AC values as (zeros before, value): {pairs}.",
        "In Zickzack-Reihenfolge (tiefe Frequenzen zuerst): {values}, dann {trailing} Nullen, kodiert als ein End-of-Block. Die AC-Werte als (Nullen davor, Wert): {pairs}.",
    ),
    e(
        "dct.msg.reconstruct",
        "The decoder multiplies back by the table, applies the inverse DCT and adds 128.",
        "Der Decoder multipliziert mit der Tabelle zurück, wendet die inverse DCT an und addiert 128.",
    ),
    e(
        "dct.msg.error",
        "The largest error is {max}, the mean squared error {mse}, from {nonzero} non-zero values instead of 64.",
        "Der größte Fehler ist {max}, der mittlere quadratische Fehler {mse}, aus {nonzero} Werten ungleich null statt 64.",
    ),
    e(
        "dct.sum",
        "{nonzero} non-zero values, largest error {max}",
        "{nonzero} Werte ungleich null, größter Fehler {max}",
    ),
    e(
        "dct.preset.photo",
        "A block of a photograph",
        "Ein Block eines Fotos",
    ),
    e("dct.preset.flat", "A flat grey", "Ein gleichmäßiges Grau"),
    e(
        "dct.preset.ramp",
        "A ramp to the right",
        "Eine Rampe nach rechts",
    ),
    e("dct.preset.edge", "A hard edge", "Eine harte Kante"),
    e(
        "dct.preset.checker",
        "A checkerboard (the finest pattern)",
        "Ein Schachbrett (das feinste Muster)",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zigzag_starts_and_ends_as_in_jpeg() {
        assert_eq!(
            &ZIGZAG[..6],
            &[(0, 0), (0, 1), (1, 0), (2, 0), (1, 1), (0, 2)]
        );
        assert_eq!(ZIGZAG[63], (7, 7));
        let mut seen = [false; 64];
        for (r, c) in ZIGZAG {
            seen[r * 8 + c] = true;
        }
        assert!(seen.iter().all(|&s| s));
    }

    #[test]
    fn quality_scaling_by_hand() {
        assert_eq!(scaled_table(50), LUMINANCE.map(|r| r.map(i64::from)));
        assert_eq!(scaled_table(100), [[1; 8]; 8]);
        // q = 10: S = 500; 16 → (8000 + 50)/100 = 80.
        assert_eq!(scaled_table(10)[0][0], 80);
        assert_eq!(scaled_table(1)[7][7], 255);
    }

    #[test]
    fn flat_block_has_only_dc() {
        let d = dct(&DctInput {
            block: vec![200; 64],
            quality: 50,
        })
        .unwrap();
        // F(0,0) = 8·72 = 576; 576/16 = 36.
        assert!((d.coefficients[0][0] - 576.0).abs() < 1e-9);
        assert_eq!(d.zigzag[0], 36);
        assert_eq!(d.nonzero(), 1);
        assert_eq!(d.reconstructed, [[200; 8]; 8]);
        assert_eq!(round_half_away(2.5), 3);
        assert_eq!(round_half_away(-2.5), -3);
        assert_eq!(round_half_away(2.499_999_999_999_9), 3);
    }
}
