//! Scanline polygon fill with the edge table (ET) and the active edge table (AET), in the
//! course's integer-incremental form.
//!
//! Every non-horizontal edge becomes a record `ID, x, k, y_min, y_max, dx, rx, Δy`: x is the
//! integer part of the edge's x at the current scanline and k the numerator of its fractional
//! part, so the exact intersection is `s_x = x + k/Δy` with `0 ≤ k < Δy`. With floor division
//! `dx = ⌊Δx/Δy⌋` and `rx = Δx − dx·Δy`, so `0 ≤ rx < Δy` also when Δx < 0. Horizontal edges
//! (Δy = 0, also zero-length edges of repeated vertices) are dropped and reported. The ET is
//! sorted by `(y_min, x, Δx/Δy)`.
//!
//! Per scanline y: move the ET edges with `y_min = y` into the AET; remove the edges with
//! `y_max = y` *before* drawing; sort the AET by `s_x` (ties by `Δx/Δy`); fill each pair from
//! `⌈s_l⌉` to `⌈s_r⌉ − 1`; then `y += 1` and update every edge by one of two cases: if
//! `k + rx < Δy` then `x += dx, k += rx`, else `x += dx + 1, k += rx − Δy`. All arithmetic is
//! exact integer arithmetic.
//!
//! This half-open rule fills exactly the integer pixels that the even-odd crossing test puts
//! inside (an edge counts for row y when `y_min ≤ y < y_max`; a pixel is inside when an odd
//! number of crossings lie strictly right of it). The [`Rule::Closed`] setting fills every
//! integer pixel inside or on the boundary: the pair spans become `⌈s_l⌉ … ⌊s_r⌋`, and the top
//! vertices of removed edges and the horizontal edges on the row are added, because closed pair
//! spans alone miss them.
//!
//! The teaching mode [`Removal::AfterDrawing`] reproduces the wrong loop order of some notes:
//! the edges that end at y are still active while y is drawn, so a vertex counts twice. The run
//! flags every scanline where that changes the pixels and shows the difference.
//!
//! Optional per-vertex colours are interpolated along the edges and then along each span
//! (Gouraud), in the same scanline walk.
//!
//! [`fill_spans`] and [`fill_buffer`] are the same scheme without any trace, for large polygons.
//!
//! Files: this module holds the input and the errors; `records` the typed result, `fill` the
//! edge table and the scanline walk, `trace` the trace of a run, `fast` the untraced fill,
//! `presets` and `messages`.

mod fast;
mod fill;
mod messages;
mod presets;
mod records;
#[cfg(test)]
mod tests;
mod trace;

pub use fast::{fill_buffer, fill_spans};
pub use fill::{edge_table, scanline};
pub use presets::presets;
pub use records::{
    ActiveEdge, DroppedEdge, EdgeRecord, EdgeUpdate, Piece, PieceKind, RowDifference, ScanlineFill,
    ScanlineRow,
};

use crate::i18n::Message;
use crate::rational::Rational;
pub(crate) use messages::MESSAGES;
use serde::{Deserialize, Serialize};

/// Which integer pixels count as filled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Rule {
    /// The course's rule: spans `⌈s_l⌉ … ⌈s_r⌉ − 1`, the even-odd interior, half-open in x and y.
    #[default]
    HalfOpen,
    /// Every integer pixel inside or on the boundary (as scikit-image's `draw.polygon` for
    /// polygons whose boundary does not run over itself).
    Closed,
}

/// When the edges with `y_max = y` leave the AET.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Removal {
    /// Before drawing scanline y (correct).
    #[default]
    BeforeDrawing,
    /// After drawing scanline y: the wrong order of some notes, kept as a teaching mode.
    AfterDrawing,
}

/// The input of one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScanlineInput {
    /// The vertices `P1, P2, …` in order; the polygon closes from the last back to the first.
    pub vertices: Vec<[i64; 2]>,
    /// Which pixels count as filled.
    #[serde(default)]
    pub rule: Rule,
    /// When ending edges leave the AET.
    #[serde(default)]
    pub removal: Removal,
    /// An optional RGB colour (components in `[0, 1]`) per vertex, for Gouraud interpolation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colours: Option<Vec<[f64; 3]>>,
}

impl Default for ScanlineInput {
    fn default() -> Self {
        Self::polygon(EXAM_POLYGON.to_vec())
    }
}

impl ScanlineInput {
    /// The polygon with the default settings and no colours.
    pub fn polygon(vertices: Vec<[i64; 2]>) -> Self {
        Self {
            vertices,
            rule: Rule::HalfOpen,
            removal: Removal::BeforeDrawing,
            colours: None,
        }
    }
}

/// The exam polygon of the presets and the lesson (a horizontal edge, Δx < 0, a reflex vertex).
pub const EXAM_POLYGON: [[i64; 2]; 5] = [[2, 1], [8, 1], [11, 5], [6, 3], [3, 7]];

/// The quad of the pitfall: removing after drawing fills only part of row 6.
pub const PITFALL_QUAD: [[i64; 2]; 4] = [[6, 1], [16, 6], [11, 11], [1, 6]];

/// The largest coordinate magnitude accepted.
pub const MAX_COORD: i64 = 1_000_000;

/// The most vertices accepted.
pub const MAX_VERTICES: usize = 100_000;

/// The most scanlines a trace holds.
pub const MAX_TRACE_ROWS: i64 = 10_000;

/// The most AET entries (summed over all scanlines) a trace holds.
pub const MAX_TRACE_ENTRIES: u64 = 200_000;

/// The most pixels listed one by one in a trace's result; beyond, only the spans describe them.
pub const MAX_LISTED_PIXELS: u64 = 1_000_000;

/// Why a polygon cannot be filled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScanlineError {
    /// Fewer than three vertices.
    #[error("a polygon needs at least 3 vertices, got {0}")]
    TooFewVertices(usize),
    /// More than [`MAX_VERTICES`] vertices.
    #[error("at most {MAX_VERTICES} vertices are accepted, got {0}")]
    TooManyVertices(usize),
    /// A coordinate outside ±[`MAX_COORD`].
    #[error("vertex {vertex}: coordinate {value} is outside the range ±{MAX_COORD}")]
    OutOfRange {
        /// The vertex number, from 1.
        vertex: usize,
        /// The coordinate.
        value: String,
    },
    /// A coordinate that is a number but not an integer.
    #[error(
        "vertex {vertex}: coordinate '{text}' is not an integer; the scanline fill takes integer vertices"
    )]
    NotInteger {
        /// The vertex number, from 1.
        vertex: usize,
        /// The coordinate as written.
        text: String,
    },
    /// A vertex that is not of the form `X,Y` with two numbers.
    #[error("vertex {vertex}: '{text}' is not of the form X,Y with two integers")]
    Malformed {
        /// The vertex number, from 1.
        vertex: usize,
        /// The vertex as written.
        text: String,
    },
    /// The number of colours differs from the number of vertices.
    #[error("{got} colours given for {expected} vertices")]
    ColourCount {
        /// The number of vertices.
        expected: usize,
        /// The number of colours.
        got: usize,
    },
    /// A colour that is not three numbers in `[0, 1]`.
    #[error("colour {vertex}: '{text}' is not three numbers R,G,B in [0, 1]")]
    BadColour {
        /// The vertex number, from 1.
        vertex: usize,
        /// The colour as written.
        text: String,
    },
    /// Too many scanlines to trace.
    #[error(
        "the polygon spans {0} scanlines; a trace holds at most {MAX_TRACE_ROWS} (the untraced fill takes any size)"
    )]
    TooManyRows(i64),
    /// Too many AET entries to trace.
    #[error(
        "the trace would hold {0} AET entries; at most {MAX_TRACE_ENTRIES} (the untraced fill takes any size)"
    )]
    TooManyEntries(u64),
    /// A pixel buffer smaller than `width · height`.
    #[error("the pixel buffer holds {got} pixels, {width}×{height} needs {needed}")]
    BufferSize {
        /// Width asked for.
        width: usize,
        /// Height asked for.
        height: usize,
        /// `width · height`.
        needed: usize,
        /// The buffer's length.
        got: usize,
    },
}

impl crate::Explain for ScanlineError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        let m = Message::new;
        match self {
            ScanlineError::TooFewVertices(n) => m("scanline.err.too_few").arg("n", *n),
            ScanlineError::TooManyVertices(n) => m("scanline.err.too_many")
                .arg("n", *n)
                .arg("max", MAX_VERTICES),
            ScanlineError::OutOfRange { vertex, value } => m("scanline.err.out_of_range")
                .arg("vertex", *vertex)
                .arg("value", value.as_str())
                .arg("max", MAX_COORD),
            ScanlineError::NotInteger { vertex, text } => m("scanline.err.not_integer")
                .arg("vertex", *vertex)
                .arg("text", text.as_str()),
            ScanlineError::Malformed { vertex, text } => m("scanline.err.malformed")
                .arg("vertex", *vertex)
                .arg("text", text.as_str()),
            ScanlineError::ColourCount { expected, got } => m("scanline.err.colour_count")
                .arg("expected", *expected)
                .arg("got", *got),
            ScanlineError::BadColour { vertex, text } => m("scanline.err.bad_colour")
                .arg("vertex", *vertex)
                .arg("text", text.as_str()),
            ScanlineError::TooManyRows(n) => m("scanline.err.too_many_rows")
                .arg("n", *n)
                .arg("max", MAX_TRACE_ROWS),
            ScanlineError::TooManyEntries(n) => m("scanline.err.too_many_entries")
                .arg("n", *n as i64)
                .arg("max", MAX_TRACE_ENTRIES as i64),
            ScanlineError::BufferSize {
                width,
                height,
                needed,
                got,
            } => m("scanline.err.buffer_size")
                .arg("width", *width)
                .arg("height", *height)
                .arg("needed", *needed)
                .arg("got", *got),
        }
    }
}

/// Parses vertices written `X,Y X,Y …` (separated by spaces or `;`, parentheses allowed).
pub fn parse_polygon(text: &str) -> Result<Vec<[i64; 2]>, ScanlineError> {
    let items = split_items(text);
    let mut out = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        let vertex = i + 1;
        let parts: Vec<&str> = item.split(',').collect();
        if parts.len() != 2 || parts.iter().any(|p| p.trim().is_empty()) {
            return Err(ScanlineError::Malformed {
                vertex,
                text: item.clone(),
            });
        }
        let mut xy = [0i64; 2];
        for (slot, part) in xy.iter_mut().zip(&parts) {
            let part = part.trim();
            let r = Rational::parse(part).map_err(|_| ScanlineError::Malformed {
                vertex,
                text: item.clone(),
            })?;
            if !r.is_integer() {
                return Err(ScanlineError::NotInteger {
                    vertex,
                    text: part.to_string(),
                });
            }
            *slot = r
                .to_i64_parts()
                .map(|(num, _)| num)
                .filter(|v| v.unsigned_abs() <= MAX_COORD.unsigned_abs())
                .ok_or_else(|| ScanlineError::OutOfRange {
                    vertex,
                    value: part.to_string(),
                })?;
        }
        out.push(xy);
    }
    Ok(out)
}

/// Parses colours written `R,G,B R,G,B …`, one per vertex, components in `[0, 1]`.
pub fn parse_colours(text: &str) -> Result<Vec<[f64; 3]>, ScanlineError> {
    let mut out = Vec::new();
    for (i, item) in split_items(text).iter().enumerate() {
        let bad = || ScanlineError::BadColour {
            vertex: i + 1,
            text: item.clone(),
        };
        let parts: Vec<&str> = item.split(',').collect();
        if parts.len() != 3 {
            return Err(bad());
        }
        let mut c = [0.0; 3];
        for (slot, part) in c.iter_mut().zip(&parts) {
            let v = Rational::parse(part).map_err(|_| bad())?.to_f64();
            if !(0.0..=1.0).contains(&v) {
                return Err(bad());
            }
            *slot = v;
        }
        out.push(c);
    }
    Ok(out)
}

/// Splits `1,2 3, 4;(5,6)` into `["1,2", "3,4", "5,6"]`.
fn split_items(text: &str) -> Vec<String> {
    let mut items: Vec<String> = Vec::new();
    let tokens = text
        .split(|c: char| c.is_whitespace() || matches!(c, ';' | '(' | ')'))
        .filter(|t| !t.is_empty());
    for tok in tokens {
        match items.last_mut() {
            Some(last) if last.ends_with(',') || tok.starts_with(',') => last.push_str(tok),
            _ => items.push(tok.to_string()),
        }
    }
    items
}
