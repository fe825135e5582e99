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

use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;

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

impl ScanlineError {
    /// The error as a catalogue message (the English text is the `Display` text).
    pub fn message(&self) -> Message {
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
            *slot = i64::try_from(r.num)
                .ok()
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

/// An ET record: an edge from its lower to its upper vertex.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EdgeRecord {
    /// The edge's number: edge i runs from vertex `P_i` to `P_{i+1}` (the last back to `P1`).
    pub id: usize,
    /// The integer x at `y_min` (the lower vertex's x).
    pub x: i64,
    /// The numerator of the fraction at `y_min`: 0.
    pub k: i64,
    /// The lower y.
    pub y_min: i64,
    /// The upper y.
    pub y_max: i64,
    /// `⌊Δx/Δy⌋`.
    pub dx: i64,
    /// `Δx − dx·Δy`, `0 ≤ rx < Δy`.
    pub rx: i64,
    /// `y_max − y_min > 0`.
    pub dy: i64,
    /// `Δx`: upper x minus lower x.
    pub delta_x: i64,
    /// The lower vertex.
    pub lower: [i64; 2],
    /// The upper vertex.
    pub upper: [i64; 2],
    /// The colour at the lower vertex (Gouraud).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colour_lower: Option<[f64; 3]>,
    /// The colour at the upper vertex (Gouraud).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colour_upper: Option<[f64; 3]>,
}

impl EdgeRecord {
    /// Compares the slopes `Δx/Δy` exactly.
    fn cmp_slope(&self, other: &Self) -> Ordering {
        (i128::from(self.delta_x) * i128::from(other.dy))
            .cmp(&(i128::from(other.delta_x) * i128::from(self.dy)))
    }

    /// The edge's colour at row y (linear from the lower to the upper vertex).
    fn colour_at(&self, y: i64) -> Option<[f64; 3]> {
        let (lo, hi) = (self.colour_lower?, self.colour_upper?);
        let t = (y - self.y_min) as f64 / self.dy as f64;
        Some(lerp(lo, hi, t))
    }
}

/// An edge dropped from the ET: horizontal (Δy = 0), or of length zero.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DroppedEdge {
    /// The edge's number.
    pub id: usize,
    /// Its first vertex.
    pub from: [i64; 2],
    /// Its second vertex.
    pub to: [i64; 2],
    /// The colour at `from` (Gouraud).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colour_from: Option<[f64; 3]>,
    /// The colour at `to` (Gouraud).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colour_to: Option<[f64; 3]>,
}

/// An AET entry at one scanline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActiveEdge {
    /// The edge's number.
    pub id: usize,
    /// Integer part of the intersection.
    pub x: i64,
    /// Numerator of the fractional part, `0 ≤ k < Δy`.
    pub k: i64,
    /// The edge's Δy (the denominator of k).
    pub dy: i64,
    /// The exact intersection `s_x = x + k/Δy`.
    pub sx: Rational,
    /// The pixel this intersection gives: `⌈s_x⌉` for a left end, `⌈s_x⌉ − 1` (closed rule:
    /// `⌊s_x⌋`) for a right end; none before sorting and for an unpaired entry.
    pub px: Option<i64>,
    /// The edge's colour at this scanline (Gouraud).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colour: Option<[f64; 3]>,
}

impl ActiveEdge {
    /// `s_x` as the course writes it: `x + k/Δy` (just `x` when k = 0).
    pub fn sx_text(&self) -> String {
        sx_text(self.x, self.k, self.dy)
    }
}

fn sx_text(x: i64, k: i64, dy: i64) -> String {
    if k == 0 {
        x.to_string()
    } else {
        format!("{x} + {k}/{dy}")
    }
}

/// Where a filled run of one scanline comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PieceKind {
    /// Between a pair of AET intersections.
    Pair,
    /// Closed rule: the top vertex of an edge removed at this scanline.
    TopVertex,
    /// Closed rule: a horizontal edge lying on this scanline.
    Horizontal,
}

/// One run of pixels a scanline sets, with what bounds it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Piece {
    /// Where it comes from.
    pub kind: PieceKind,
    /// The left edge's number (for a top vertex or horizontal edge: that edge).
    pub left: usize,
    /// The right edge's number.
    pub right: usize,
    /// Exact left end.
    pub s_left: Rational,
    /// Exact right end.
    pub s_right: Rational,
    /// First pixel.
    pub x_left: i64,
    /// Last pixel; `x_right < x_left` is an empty span.
    pub x_right: i64,
    /// Colour at `s_left` (Gouraud).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colour_left: Option<[f64; 3]>,
    /// Colour at `s_right` (Gouraud).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colour_right: Option<[f64; 3]>,
}

impl Piece {
    /// True when the run has no pixel.
    pub fn is_empty(&self) -> bool {
        self.x_right < self.x_left
    }

    /// The Gouraud colour at pixel x of this run: linear from `s_left` to `s_right`.
    pub fn colour_at(&self, x: i64) -> Option<[f64; 3]> {
        let (l, r) = (self.colour_left?, self.colour_right?);
        let width = self.s_right.to_f64() - self.s_left.to_f64();
        if width <= 0.0 {
            return Some(l);
        }
        let t = ((x as f64 - self.s_left.to_f64()) / width).clamp(0.0, 1.0);
        Some(lerp(l, r, t))
    }
}

/// The update of one AET edge at the end of a scanline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct EdgeUpdate {
    /// The edge's number.
    pub id: usize,
    /// `k + rx ≥ Δy`: the second case (x grows by `dx + 1`).
    pub carry: bool,
    /// x before.
    pub x_before: i64,
    /// k before.
    pub k_before: i64,
    /// x after.
    pub x: i64,
    /// k after.
    pub k: i64,
}

/// Where the teaching mode's pixels differ from the correct ones on one scanline.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RowDifference {
    /// The scanline.
    pub y: i64,
    /// Runs the correct order fills and the wrong one misses.
    pub missing: Vec<[i64; 2]>,
    /// Runs the wrong order fills and the correct one does not.
    pub extra: Vec<[i64; 2]>,
}

/// Everything that happens on one scanline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScanlineRow {
    /// The scanline.
    pub y: i64,
    /// The edges moved from the ET into the AET.
    pub taken_in: Vec<usize>,
    /// The edges removed (`y_max = y`), before drawing or, in the teaching mode, after.
    pub removed: Vec<usize>,
    /// The AET after taking in and removing, before sorting.
    pub aet_unsorted: Vec<ActiveEdge>,
    /// The AET sorted by `s_x`, with each entry's pixel.
    pub aet: Vec<ActiveEdge>,
    /// The runs set: the pairs (empty ones too), then the closed rule's additions.
    pub pieces: Vec<Piece>,
    /// The pixels set, as runs `[x_left, x_right]`: the non-empty pair spans (closed rule: the
    /// maximal runs of the union).
    pub spans: Vec<[i64; 2]>,
    /// The AET edge left without a partner (an odd number of intersections).
    pub unpaired: Option<usize>,
    /// The updates of x and k for the next scanline.
    pub updates: Vec<EdgeUpdate>,
    /// Teaching mode: how this scanline differs from the correct one (none when it does not).
    pub difference: Option<RowDifference>,
}

impl ScanlineRow {
    /// The number of pixels set.
    pub fn pixel_count(&self) -> u64 {
        span_pixels(&self.spans)
    }
}

/// A traced fill.
#[derive(Debug, Clone, PartialEq)]
pub struct ScanlineFill {
    /// The trace: one step per scanline.
    pub trace: Trace,
    /// The input.
    pub input: ScanlineInput,
    /// The ET, sorted by `(y_min, x, Δx/Δy)`.
    pub edge_table: Vec<EdgeRecord>,
    /// The dropped edges.
    pub dropped: Vec<DroppedEdge>,
    /// One entry per scanline, bottom to top.
    pub rows: Vec<ScanlineRow>,
    /// The number of pixels set.
    pub pixel_count: u64,
    /// Teaching mode: the scanlines that differ from the correct order.
    pub differences: Vec<RowDifference>,
}

impl ScanlineFill {
    /// Every pixel set, sorted by y, then x.
    pub fn pixels(&self) -> impl Iterator<Item = [i64; 2]> + '_ {
        self.rows.iter().flat_map(|r| {
            r.spans
                .iter()
                .flat_map(move |&[a, b]| (a..=b).map(move |x| [x, r.y]))
        })
    }

    /// The row of scanline y.
    pub fn row(&self, y: i64) -> Option<&ScanlineRow> {
        let first = self.rows.first()?.y;
        let i = usize::try_from(y.checked_sub(first)?).ok()?;
        self.rows.get(i)
    }

    /// The events of the scanline at index `row` of [`ScanlineFill::rows`] in the order the
    /// loop runs them (take in, remove, sort, each pair, next row, each update), each with its
    /// pseudocode line (0-based, as [`Step::line`]); empty for an index past the end.
    pub fn events(&self, row: usize) -> Vec<(usize, Message)> {
        let Some(r) = self.rows.get(row) else {
            return Vec::new();
        };
        let (_, lines) = pseudocode(&self.input);
        row_events(&self.input, &self.edge_table, r, lines)
    }

    /// The Gouraud colour of pixel `(x, y)`; none when the pixel is not set or there are no
    /// colours.
    pub fn colour_at(&self, x: i64, y: i64) -> Option<[f64; 3]> {
        let row = self.row(y)?;
        row.pieces
            .iter()
            .find(|p| p.x_left <= x && x <= p.x_right)
            .and_then(|p| p.colour_at(x))
    }
}

fn lerp(a: [f64; 3], b: [f64; 3], t: f64) -> [f64; 3] {
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
    ]
}

fn span_pixels(spans: &[[i64; 2]]) -> u64 {
    spans.iter().map(|[a, b]| (b - a + 1).max(0) as u64).sum()
}

fn check_vertices(vertices: &[[i64; 2]]) -> Result<(), ScanlineError> {
    if vertices.len() < 3 {
        return Err(ScanlineError::TooFewVertices(vertices.len()));
    }
    if vertices.len() > MAX_VERTICES {
        return Err(ScanlineError::TooManyVertices(vertices.len()));
    }
    for (i, v) in vertices.iter().enumerate() {
        // Not `c.abs()`: it overflows for i64::MIN.
        if let Some(c) = v
            .iter()
            .find(|c| c.unsigned_abs() > MAX_COORD.unsigned_abs())
        {
            return Err(ScanlineError::OutOfRange {
                vertex: i + 1,
                value: c.to_string(),
            });
        }
    }
    Ok(())
}

fn check_colours(input: &ScanlineInput) -> Result<(), ScanlineError> {
    let Some(colours) = &input.colours else {
        return Ok(());
    };
    if colours.len() != input.vertices.len() {
        return Err(ScanlineError::ColourCount {
            expected: input.vertices.len(),
            got: colours.len(),
        });
    }
    for (i, c) in colours.iter().enumerate() {
        if c.iter().any(|v| !(0.0..=1.0).contains(v)) {
            return Err(ScanlineError::BadColour {
                vertex: i + 1,
                text: format!("{},{},{}", c[0], c[1], c[2]),
            });
        }
    }
    Ok(())
}

/// Builds the ET (sorted by `(y_min, x, Δx/Δy)`) and the list of dropped horizontal edges.
pub fn edge_table(
    vertices: &[[i64; 2]],
    colours: Option<&[[f64; 3]]>,
) -> (Vec<EdgeRecord>, Vec<DroppedEdge>) {
    let n = vertices.len();
    let mut et = Vec::with_capacity(n);
    let mut dropped = Vec::new();
    for i in 0..n {
        let (a, b) = (vertices[i], vertices[(i + 1) % n]);
        let (ca, cb) = (colours.map(|c| c[i]), colours.map(|c| c[(i + 1) % n]));
        if a[1] == b[1] {
            dropped.push(DroppedEdge {
                id: i + 1,
                from: a,
                to: b,
                colour_from: ca,
                colour_to: cb,
            });
            continue;
        }
        let (lower, upper, c_lower, c_upper) = if a[1] < b[1] {
            (a, b, ca, cb)
        } else {
            (b, a, cb, ca)
        };
        let dy = upper[1] - lower[1];
        let delta_x = upper[0] - lower[0];
        let dx = delta_x.div_euclid(dy);
        let rx = delta_x - dx * dy;
        debug_assert!((0..dy).contains(&rx));
        et.push(EdgeRecord {
            id: i + 1,
            x: lower[0],
            k: 0,
            y_min: lower[1],
            y_max: upper[1],
            dx,
            rx,
            dy,
            delta_x,
            lower,
            upper,
            colour_lower: c_lower,
            colour_upper: c_upper,
        });
    }
    et.sort_by(|a, b| {
        a.y_min
            .cmp(&b.y_min)
            .then(a.x.cmp(&b.x))
            .then(a.cmp_slope(b))
            .then(a.id.cmp(&b.id))
    });
    (et, dropped)
}

/// An AET entry during the walk: the ET index and the current x, k.
#[derive(Debug, Clone, Copy)]
struct Active {
    edge: usize,
    x: i64,
    k: i64,
}

/// Compares two intersections `x + k/Δy` exactly.
fn cmp_sx(ax: i64, ak: i64, ady: i64, bx: i64, bk: i64, bdy: i64) -> Ordering {
    ax.cmp(&bx)
        .then_with(|| (i128::from(ak) * i128::from(bdy)).cmp(&(i128::from(bk) * i128::from(ady))))
}

fn cmp_active(et: &[EdgeRecord], a: &Active, b: &Active) -> Ordering {
    let (ea, eb) = (&et[a.edge], &et[b.edge]);
    cmp_sx(a.x, a.k, ea.dy, b.x, b.k, eb.dy)
        .then_with(|| ea.cmp_slope(eb))
        .then(ea.id.cmp(&eb.id))
}

fn exact(x: i64, k: i64, dy: i64) -> Rational {
    Rational::new(
        i128::from(x) * i128::from(dy) + i128::from(k),
        i128::from(dy),
    )
    .unwrap_or(Rational::ZERO)
}

/// Sorts runs and joins the ones that overlap or touch.
fn merge_runs(mut runs: Vec<[i64; 2]>) -> Vec<[i64; 2]> {
    runs.retain(|[a, b]| a <= b);
    runs.sort_unstable();
    let mut out: Vec<[i64; 2]> = Vec::with_capacity(runs.len());
    for [a, b] in runs {
        match out.last_mut() {
            Some(last) if a <= last[1] + 1 => last[1] = last[1].max(b),
            _ => out.push([a, b]),
        }
    }
    out
}

/// The runs of `a` not covered by `b` (both sorted and disjoint).
fn subtract_runs(a: &[[i64; 2]], b: &[[i64; 2]]) -> Vec<[i64; 2]> {
    let mut out = Vec::new();
    for &[a0, a1] in a {
        let mut start = a0;
        for &[b0, b1] in b {
            if b1 < start || b0 > a1 {
                continue;
            }
            if b0 > start {
                out.push([start, b0 - 1]);
            }
            start = start.max(b1 + 1);
            if start > a1 {
                break;
            }
        }
        if start <= a1 {
            out.push([start, a1]);
        }
    }
    out
}

fn check_size(et: &[EdgeRecord], rows: i64) -> Result<(), ScanlineError> {
    if rows > MAX_TRACE_ROWS {
        return Err(ScanlineError::TooManyRows(rows));
    }
    let entries: u64 = et.iter().map(|e| (e.dy + 1) as u64).sum();
    if entries > MAX_TRACE_ENTRIES {
        return Err(ScanlineError::TooManyEntries(entries));
    }
    Ok(())
}

/// The scanlines a run visits: from the lowest `y_min` to the highest `y_max`; a polygon whose
/// vertices all lie on one row has no ET, and only the closed rule gives it a scanline.
fn row_range(
    vertices: &[[i64; 2]],
    et: &[EdgeRecord],
    rule: Rule,
) -> Option<std::ops::RangeInclusive<i64>> {
    match (et.first(), rule) {
        (Some(first), _) => {
            let last = et.iter().map(|e| e.y_max).max().unwrap_or(first.y_max);
            Some(first.y_min..=last)
        }
        (None, Rule::Closed) => Some(vertices[0][1]..=vertices[0][1]),
        (None, Rule::HalfOpen) => None,
    }
}

/// Fills the polygon and traces every scanline.
pub fn scanline(input: &ScanlineInput) -> Result<ScanlineFill, ScanlineError> {
    check_vertices(&input.vertices)?;
    check_colours(input)?;
    let (et, dropped) = edge_table(&input.vertices, input.colours.as_deref());
    let range = row_range(&input.vertices, &et, input.rule);
    if let Some(r) = &range {
        check_size(&et, r.end() - r.start() + 1)?;
    }

    // The correct pixels, for the teaching mode's comparison: one list of runs per scanline.
    let first_y = range.as_ref().map_or(0, |r| *r.start());
    let mut correct: Vec<Vec<[i64; 2]>> = Vec::new();
    if input.removal == Removal::AfterDrawing {
        if let Some(r) = &range {
            correct = vec![Vec::new(); (r.end() - r.start() + 1) as usize];
        }
        fill_spans_in(
            &input.vertices,
            input.rule,
            i64::MIN,
            i64::MAX,
            |y, a, b| {
                if let Some(runs) = correct.get_mut((y - first_y) as usize) {
                    runs.push([a, b]);
                }
            },
        );
    }

    let mut rows = Vec::new();
    let mut aet: Vec<Active> = Vec::new();
    let mut next = 0usize;
    for y in range.clone().into_iter().flatten() {
        let mut row = walk_row(input, &et, &dropped, &mut aet, &mut next, y);
        if input.removal == Removal::AfterDrawing {
            let want = merge_runs(
                correct
                    .get((y - first_y) as usize)
                    .cloned()
                    .unwrap_or_default(),
            );
            let got = merge_runs(row.spans.clone());
            if got != want {
                row.difference = Some(RowDifference {
                    y,
                    missing: subtract_runs(&want, &got),
                    extra: subtract_runs(&got, &want),
                });
            }
        }
        rows.push(row);
    }
    debug_assert!(aet.is_empty() && next == et.len());

    let pixel_count = rows.iter().map(ScanlineRow::pixel_count).sum();
    let differences: Vec<RowDifference> =
        rows.iter().filter_map(|r| r.difference.clone()).collect();
    let trace = build_trace(input, &et, &dropped, &rows, pixel_count, &differences);
    Ok(ScanlineFill {
        trace,
        input: input.clone(),
        edge_table: et,
        dropped,
        rows,
        pixel_count,
        differences,
    })
}

/// One scanline of the traced walk; `aet` and `next` (the first ET edge not yet taken in) carry
/// over to the next scanline.
fn walk_row(
    input: &ScanlineInput,
    et: &[EdgeRecord],
    dropped: &[DroppedEdge],
    aet: &mut Vec<Active>,
    next: &mut usize,
    y: i64,
) -> ScanlineRow {
    let entry = |a: &Active, px: Option<i64>| {
        let edge = &et[a.edge];
        ActiveEdge {
            id: edge.id,
            x: a.x,
            k: a.k,
            dy: edge.dy,
            sx: exact(a.x, a.k, edge.dy),
            px,
            colour: edge.colour_at(y),
        }
    };

    let mut taken_in = Vec::new();
    while *next < et.len() && et[*next].y_min == y {
        let edge = &et[*next];
        aet.push(Active {
            edge: *next,
            x: edge.x,
            k: 0,
        });
        taken_in.push(edge.id);
        *next += 1;
    }
    let mut removed = Vec::new();
    let mut tops: Vec<usize> = Vec::new();
    if input.removal == Removal::BeforeDrawing {
        aet.retain(|a| {
            let ends = et[a.edge].y_max == y;
            if ends {
                removed.push(et[a.edge].id);
                tops.push(a.edge);
            }
            !ends
        });
    } else {
        tops.extend(aet.iter().filter(|a| et[a.edge].y_max == y).map(|a| a.edge));
    }
    let aet_unsorted: Vec<ActiveEdge> = aet.iter().map(|a| entry(a, None)).collect();
    aet.sort_by(|a, b| cmp_active(et, a, b));

    // Pairs.
    let closed = input.rule == Rule::Closed;
    let mut pieces = Vec::new();
    let mut px = vec![None; aet.len()];
    for (i, pair) in aet.chunks_exact(2).enumerate() {
        let (l, r) = (&pair[0], &pair[1]);
        let x_left = l.x + i64::from(l.k > 0);
        let x_right = if closed {
            r.x
        } else {
            r.x + i64::from(r.k > 0) - 1
        };
        px[2 * i] = Some(x_left);
        px[2 * i + 1] = Some(x_right);
        let (el, er) = (&et[l.edge], &et[r.edge]);
        pieces.push(Piece {
            kind: PieceKind::Pair,
            left: el.id,
            right: er.id,
            s_left: exact(l.x, l.k, el.dy),
            s_right: exact(r.x, r.k, er.dy),
            x_left,
            x_right,
            colour_left: el.colour_at(y),
            colour_right: er.colour_at(y),
        });
    }
    let unpaired = (aet.len() % 2 == 1)
        .then(|| aet.last().map(|a| et[a.edge].id))
        .flatten();
    let aet_sorted: Vec<ActiveEdge> = aet.iter().zip(&px).map(|(a, p)| entry(a, *p)).collect();

    // The closed rule's own boundary pixels.
    if closed {
        for &t in &tops {
            let edge = &et[t];
            let x = edge.upper[0];
            pieces.push(Piece {
                kind: PieceKind::TopVertex,
                left: edge.id,
                right: edge.id,
                s_left: Rational::int(x),
                s_right: Rational::int(x),
                x_left: x,
                x_right: x,
                colour_left: edge.colour_upper,
                colour_right: edge.colour_upper,
            });
        }
        for d in dropped.iter().filter(|d| d.from[1] == y) {
            let (a, b, ca, cb) = if d.from[0] <= d.to[0] {
                (d.from[0], d.to[0], d.colour_from, d.colour_to)
            } else {
                (d.to[0], d.from[0], d.colour_to, d.colour_from)
            };
            pieces.push(Piece {
                kind: PieceKind::Horizontal,
                left: d.id,
                right: d.id,
                s_left: Rational::int(a),
                s_right: Rational::int(b),
                x_left: a,
                x_right: b,
                colour_left: ca,
                colour_right: cb,
            });
        }
    }
    let spans = if closed {
        merge_runs(pieces.iter().map(|p| [p.x_left, p.x_right]).collect())
    } else {
        pieces
            .iter()
            .filter(|p| !p.is_empty())
            .map(|p| [p.x_left, p.x_right])
            .collect()
    };

    if input.removal == Removal::AfterDrawing {
        aet.retain(|a| {
            let ends = et[a.edge].y_max == y;
            if ends {
                removed.push(et[a.edge].id);
            }
            !ends
        });
    }

    // Updates for y + 1: the two cases.
    let mut updates = Vec::with_capacity(aet.len());
    for a in aet.iter_mut() {
        let edge = &et[a.edge];
        let (x_before, k_before) = (a.x, a.k);
        let carry = a.k + edge.rx >= edge.dy;
        if carry {
            a.x += edge.dx + 1;
            a.k += edge.rx - edge.dy;
        } else {
            a.x += edge.dx;
            a.k += edge.rx;
        }
        debug_assert!((0..edge.dy).contains(&a.k));
        updates.push(EdgeUpdate {
            id: edge.id,
            carry,
            x_before,
            k_before,
            x: a.x,
            k: a.k,
        });
    }

    ScanlineRow {
        y,
        taken_in,
        removed,
        aet_unsorted,
        aet: aet_sorted,
        pieces,
        spans,
        unpaired,
        updates,
        difference: None,
    }
}

/// Pseudocode line numbers, which depend on the removal order.
#[derive(Debug, Clone, Copy)]
struct Lines {
    take_in: usize,
    remove: usize,
    sort: usize,
    fill: usize,
    next: usize,
    case_a: usize,
    case_b: usize,
}

fn pseudocode(input: &ScanlineInput) -> (Vec<String>, Lines) {
    let fill = match input.rule {
        Rule::HalfOpen => "scanline.code.fill",
        Rule::Closed => "scanline.code.fill_closed",
    };
    let mut keys = vec![
        "scanline.code.et",
        "scanline.code.sort_et",
        "scanline.code.init",
        "scanline.code.loop",
        "scanline.code.take_in",
    ];
    let lines = match input.removal {
        Removal::BeforeDrawing => {
            keys.extend(["scanline.code.remove", "scanline.code.sort", fill]);
            Lines {
                take_in: 4,
                remove: 5,
                sort: 6,
                fill: 7,
                next: 8,
                case_a: 9,
                case_b: 10,
            }
        }
        Removal::AfterDrawing => {
            keys.extend(["scanline.code.sort", fill, "scanline.code.remove_after"]);
            Lines {
                take_in: 4,
                sort: 5,
                fill: 6,
                remove: 7,
                next: 8,
                case_a: 9,
                case_b: 10,
            }
        }
    };
    keys.extend([
        "scanline.code.next",
        "scanline.code.case_a",
        "scanline.code.case_b",
    ]);
    (keys.into_iter().map(String::from).collect(), lines)
}

fn ids_value(ids: &[usize]) -> Value {
    if ids.is_empty() {
        Value::Text("—".into())
    } else {
        Value::Text(
            ids.iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", "),
        )
    }
}

fn runs_value(runs: &[[i64; 2]]) -> Value {
    if runs.is_empty() {
        Value::Text("—".into())
    } else {
        Value::Text(
            runs.iter()
                .map(|[a, b]| {
                    if a == b {
                        format!("[{a}]")
                    } else {
                        format!("[{a}, {b}]")
                    }
                })
                .collect::<Vec<_>>()
                .join(" "),
        )
    }
}

fn intersections_value(aet: &[ActiveEdge]) -> Value {
    if aet.is_empty() {
        return Value::Text("—".into());
    }
    Value::Text(
        aet.iter()
            .map(|a| match a.px {
                Some(p) => format!("{} → {p}", a.sx_text()),
                None => a.sx_text(),
            })
            .collect::<Vec<_>>()
            .join("; "),
    )
}

fn colour_value(c: Option<[f64; 3]>) -> Value {
    c.map_or(Value::None, |c| Value::tuple(c.map(Value::Num)))
}

fn aet_json(aet: &[ActiveEdge]) -> serde_json::Value {
    serde_json::Value::Array(
        aet.iter()
            .map(|a| {
                let mut m = serde_json::json!({
                    "id": a.id,
                    "x": a.x,
                    "k": a.k,
                    "sx": a.sx.to_f64(),
                    "px": a.px,
                    "dy": a.dy,
                    "sx_exact": a.sx_text(),
                });
                if let (Some(c), Some(obj)) = (a.colour, m.as_object_mut()) {
                    obj.insert("colour".into(), serde_json::json!(c));
                }
                m
            })
            .collect(),
    )
}

fn aet_table(id: &str, title: &str, aet: &[ActiveEdge], with_px: bool, gouraud: bool) -> Table {
    let mut cols = vec![
        ("id", "ID"),
        ("x", "x"),
        ("k", "k"),
        ("sx", "s_x = x + k/Δy"),
        ("sx_dec", "scanline.col.sx_dec"),
    ];
    if with_px {
        cols.push(("px", "p_x"));
    }
    if gouraud {
        cols.push(("colour", "scanline.col.colour"));
    }
    let mut t = Table::new(id, title, &cols);
    for a in aet {
        let mut cells = vec![
            Value::from(a.id),
            Value::from(a.x),
            Value::from(a.k),
            Value::Text(a.sx_text()),
            Value::Num(a.sx.to_f64()),
        ];
        if with_px {
            cells.push(Value::from(a.px));
        }
        if gouraud {
            cells.push(colour_value(a.colour));
        }
        t.push(None, cells);
    }
    t
}

/// The events of one scanline in order, each with its pseudocode line, for a step player.
fn row_events(
    input: &ScanlineInput,
    et: &[EdgeRecord],
    row: &ScanlineRow,
    lines: Lines,
) -> Vec<(usize, Message)> {
    let y = row.y;
    let mut ev = Vec::new();
    ev.push((
        lines.take_in,
        if row.taken_in.is_empty() {
            Message::new("scanline.ev.take_none").arg("y", y)
        } else {
            Message::new("scanline.ev.take_in")
                .arg("ids", ids_value(&row.taken_in))
                .arg("y", y)
        },
    ));
    let remove = if row.removed.is_empty() {
        Message::new("scanline.ev.remove_none").arg("y", y)
    } else {
        Message::new(match input.removal {
            Removal::BeforeDrawing => "scanline.ev.remove",
            Removal::AfterDrawing => "scanline.ev.remove_after",
        })
        .arg("ids", ids_value(&row.removed))
        .arg("y", y)
    };
    if input.removal == Removal::BeforeDrawing {
        ev.push((lines.remove, remove.clone()));
    }
    let order: Vec<usize> = row.aet.iter().map(|a| a.id).collect();
    ev.push((
        lines.sort,
        Message::new("scanline.ev.sort")
            .arg("aet", ids_value(&order))
            .arg("sx", intersections_value(&row.aet_unsorted)),
    ));
    let mut pair = 0usize;
    for p in &row.pieces {
        // A pair's ends as the course writes them, x + k/Δy; other pieces end at integers.
        let (sl, sr) = if p.kind == PieceKind::Pair {
            pair += 1;
            (
                row.aet.get(2 * pair - 2).map(ActiveEdge::sx_text),
                row.aet.get(2 * pair - 1).map(ActiveEdge::sx_text),
            )
        } else {
            (None, None)
        };
        let key = match (p.kind, input.rule, p.is_empty()) {
            (PieceKind::Pair, Rule::HalfOpen, false) => "scanline.ev.span",
            (PieceKind::Pair, Rule::HalfOpen, true) => "scanline.ev.span_empty",
            (PieceKind::Pair, Rule::Closed, false) => "scanline.ev.span_closed",
            (PieceKind::Pair, Rule::Closed, true) => "scanline.ev.span_closed_empty",
            (PieceKind::TopVertex, _, _) => "scanline.ev.top",
            (PieceKind::Horizontal, _, _) => "scanline.ev.horizontal",
        };
        ev.push((
            lines.fill,
            Message::new(key)
                .arg("l", p.left)
                .arg("r", p.right)
                .arg("sl", sl.map_or_else(|| Value::exact(p.s_left), Value::Text))
                .arg(
                    "sr",
                    sr.map_or_else(|| Value::exact(p.s_right), Value::Text),
                )
                .arg("xl", p.x_left)
                .arg("xr", p.x_right)
                .arg("id", p.left)
                .arg("x", p.x_left),
        ));
    }
    if let Some(id) = row.unpaired {
        ev.push((
            lines.fill,
            Message::new("scanline.ev.unpaired").arg("id", id),
        ));
    }
    if let Some(d) = &row.difference {
        ev.push((
            lines.fill,
            Message::new("scanline.ev.wrong")
                .arg("missing", runs_value(&d.missing))
                .arg("extra", runs_value(&d.extra)),
        ));
    }
    if input.removal == Removal::AfterDrawing {
        ev.push((lines.remove, remove));
    }
    if row.updates.is_empty() {
        ev.push((lines.next, Message::new("scanline.ev.done").arg("y", y)));
    } else {
        ev.push((lines.next, Message::new("scanline.ev.next").arg("y", y + 1)));
    }
    for u in &row.updates {
        let Some(edge) = et.iter().find(|e| e.id == u.id) else {
            continue;
        };
        let (line, key) = if u.carry {
            (lines.case_b, "scanline.ev.update_b")
        } else {
            (lines.case_a, "scanline.ev.update_a")
        };
        ev.push((
            line,
            Message::new(key)
                .arg("id", u.id)
                .arg("k0", u.k_before)
                .arg("rx", edge.rx)
                .arg("sum", u.k_before + edge.rx)
                .arg("dy", edge.dy)
                .arg("x0", u.x_before)
                .arg("dx", edge.dx)
                .arg("x", u.x)
                .arg("k", u.k),
        ));
    }
    ev
}

fn build_trace(
    input: &ScanlineInput,
    et: &[EdgeRecord],
    dropped: &[DroppedEdge],
    rows: &[ScanlineRow],
    pixel_count: u64,
    differences: &[RowDifference],
) -> Trace {
    let gouraud = input.colours.is_some();
    let wrong_mode = input.removal == Removal::AfterDrawing;
    let mut columns = vec![
        ("y", "y"),
        ("taken_in", "scanline.col.taken_in"),
        ("removed", "scanline.col.removed"),
        ("aet", "scanline.col.aet"),
        ("intersections", "scanline.col.intersections"),
        ("spans", "scanline.col.spans"),
        ("pixels", "scanline.col.pixels"),
    ];
    if wrong_mode {
        columns.push(("difference", "scanline.col.difference"));
    }
    let table = Table::new("trace", "scanline.table", &columns);
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut trace = Trace::new("scanline", "scanline.title", input_json, table);
    let (code, lines) = pseudocode(input);
    trace.pseudocode = code;

    // The ET, the dropped edges, and the AET of every scanline: the tables a student writes.
    let mut et_table = Table::new(
        "edge_table",
        "scanline.et",
        &[
            ("id", "ID"),
            ("x", "x"),
            ("k", "k"),
            ("ymin", "y_min"),
            ("ymax", "y_max"),
            ("dx", "dx"),
            ("rx", "rx"),
            ("dy", "Δy"),
        ],
    );
    for e in et {
        et_table.push(
            None,
            vec![
                Value::from(e.id),
                Value::from(e.x),
                Value::from(e.k),
                Value::from(e.y_min),
                Value::from(e.y_max),
                Value::from(e.dx),
                Value::from(e.rx),
                Value::from(e.dy),
            ],
        );
    }
    trace.tables.push(et_table);
    if !dropped.is_empty() {
        let mut t = Table::new(
            "dropped_edges",
            "scanline.dropped",
            &[
                ("id", "ID"),
                ("from", "scanline.col.from"),
                ("to", "scanline.col.to"),
            ],
        );
        for d in dropped {
            t.push(
                None,
                vec![Value::from(d.id), Value::tuple(d.from), Value::tuple(d.to)],
            );
        }
        trace.tables.push(t);
    }
    let mut aet_all_cols = vec![
        ("y", "y"),
        ("id", "ID"),
        ("x", "x"),
        ("k", "k"),
        ("sx", "s_x = x + k/Δy"),
        ("sx_dec", "scanline.col.sx_dec"),
        ("px", "p_x"),
    ];
    if gouraud {
        aet_all_cols.push(("colour", "scanline.col.colour"));
    }
    let mut aet_all = Table::new("aet", "scanline.aet", &aet_all_cols);

    for (i, row) in rows.iter().enumerate() {
        let order: Vec<usize> = row.aet.iter().map(|a| a.id).collect();
        let mut cells = vec![
            Value::from(row.y),
            ids_value(&row.taken_in),
            ids_value(&row.removed),
            ids_value(&order),
            intersections_value(&row.aet),
            runs_value(&row.spans),
            Value::Int(row.pixel_count() as i64),
        ];
        if wrong_mode {
            cells.push(match &row.difference {
                None => Value::Text("—".into()),
                Some(d) => {
                    let mut parts = Vec::new();
                    if !d.missing.is_empty() {
                        parts.push(format!("−{}", runs_value(&d.missing)));
                    }
                    if !d.extra.is_empty() {
                        parts.push(format!("+{}", runs_value(&d.extra)));
                    }
                    Value::Text(parts.join(" "))
                }
            });
        }
        trace.table.push(Some(i), cells);
        for a in &row.aet {
            let mut cells = vec![
                Value::from(row.y),
                Value::from(a.id),
                Value::from(a.x),
                Value::from(a.k),
                Value::Text(a.sx_text()),
                Value::Num(a.sx.to_f64()),
                Value::from(a.px),
            ];
            if gouraud {
                cells.push(colour_value(a.colour));
            }
            aet_all.push(Some(i), cells);
        }

        let key = match (wrong_mode, row.difference.is_some()) {
            (false, _) => "scanline.msg.row",
            (true, false) => "scanline.msg.row_after",
            (true, true) => "scanline.msg.row_after_wrong",
        };
        let (missing, extra) = row
            .difference
            .as_ref()
            .map_or((Value::None, Value::None), |d| {
                (runs_value(&d.missing), runs_value(&d.extra))
            });
        let message = Message::new(key)
            .arg("y", row.y)
            .arg("taken", ids_value(&row.taken_in))
            .arg("removed", ids_value(&row.removed))
            .arg("aet", ids_value(&order))
            .arg("spans", runs_value(&row.spans))
            .arg("pixels", row.pixel_count() as i64)
            .arg("missing", missing)
            .arg("extra", extra);
        let mut step = Step::new(lines.fill, message)
            .var("y", row.y)
            .var("|AET|", row.aet.len())
            .var("scanline.var.pixels", row.pixel_count() as i64)
            .row(i);
        step.tables.push(aet_table(
            "aet_before",
            "scanline.aet_before",
            &row.aet_unsorted,
            false,
            gouraud,
        ));
        step.tables.push(aet_table(
            "aet",
            "scanline.aet_sorted",
            &row.aet,
            true,
            gouraud,
        ));
        let mut updates = Table::new(
            "updates",
            "scanline.updates",
            &[
                ("id", "ID"),
                ("test", "k + rx < Δy?"),
                ("case", "scanline.col.case"),
                ("x", "x"),
                ("k", "k"),
            ],
        );
        for u in &row.updates {
            let rx = et.iter().find(|e| e.id == u.id).map_or(0, |e| e.rx);
            let dy = et.iter().find(|e| e.id == u.id).map_or(0, |e| e.dy);
            updates.push(
                None,
                vec![
                    Value::from(u.id),
                    Value::Text(format!(
                        "{} + {rx} = {} {} {dy}",
                        u.k_before,
                        u.k_before + rx,
                        if u.carry { "≥" } else { "<" }
                    )),
                    Value::Text(if u.carry { "x + dx + 1" } else { "x + dx" }.into()),
                    Value::from(u.x),
                    Value::from(u.k),
                ],
            );
        }
        step.tables.push(updates);

        let events: Vec<serde_json::Value> = row_events(input, et, row, lines)
            .into_iter()
            .map(|(line, m)| serde_json::json!({ "line": line, "message": m }))
            .collect();
        let d = &mut step.data;
        d.insert("y".into(), row.y.into());
        d.insert("aet".into(), aet_json(&row.aet));
        d.insert("spans".into(), serde_json::json!(row.spans));
        d.insert("taken_in".into(), serde_json::json!(row.taken_in));
        d.insert("removed".into(), serde_json::json!(row.removed));
        d.insert("aet_unsorted".into(), aet_json(&row.aet_unsorted));
        d.insert(
            "pieces".into(),
            serde_json::to_value(&row.pieces).unwrap_or_default(),
        );
        d.insert("unpaired".into(), serde_json::json!(row.unpaired));
        d.insert(
            "updates".into(),
            serde_json::to_value(&row.updates).unwrap_or_default(),
        );
        d.insert("pixel_count".into(), row.pixel_count().into());
        if let Some(diff) = &row.difference {
            d.insert(
                "difference".into(),
                serde_json::to_value(diff).unwrap_or_default(),
            );
        }
        d.insert("events".into(), serde_json::Value::Array(events));
        trace.push(step);
    }
    trace.tables.push(aet_all);

    // Summary and result.
    let sum_key = match input.rule {
        Rule::HalfOpen => "scanline.sum.pixels_half_open",
        Rule::Closed => "scanline.sum.pixels_closed",
    };
    trace.summary.push(
        Message::new(sum_key)
            .arg("n", pixel_count as i64)
            .arg("rows", rows.len()),
    );
    if !dropped.is_empty() {
        let ids: Vec<usize> = dropped.iter().map(|d| d.id).collect();
        trace
            .summary
            .push(Message::new("scanline.sum.dropped").arg("ids", ids_value(&ids)));
    }
    if wrong_mode {
        if differences.is_empty() {
            trace.summary.push(Message::new("scanline.sum.after_same"));
        } else {
            let ys: Vec<String> = differences.iter().map(|d| d.y.to_string()).collect();
            trace.summary.push(
                Message::new("scanline.sum.after_wrong")
                    .arg("n", differences.len())
                    .arg("ys", ys.join(", ")),
            );
        }
    }
    if gouraud {
        trace.summary.push(Message::new("scanline.sum.gouraud"));
    }
    let listed = pixel_count <= MAX_LISTED_PIXELS;
    if !listed {
        trace
            .summary
            .push(Message::new("scanline.sum.omitted").arg("n", pixel_count as i64));
    }
    let mut result = serde_json::Map::new();
    if listed {
        let pixels: Vec<[i64; 2]> = rows
            .iter()
            .flat_map(|r| {
                r.spans
                    .iter()
                    .flat_map(move |&[a, b]| (a..=b).map(move |x| [x, r.y]))
            })
            .collect();
        result.insert("pixels".into(), serde_json::json!(pixels));
    }
    result.insert("pixels_listed".into(), listed.into());
    result.insert("pixel_count".into(), pixel_count.into());
    result.insert(
        "edge_table".into(),
        serde_json::Value::Array(
            et.iter()
                .map(|e| {
                    serde_json::json!({
                        "id": e.id, "x": e.x, "k": e.k, "ymin": e.y_min, "ymax": e.y_max,
                        "dx": e.dx, "rx": e.rx, "dy": e.dy,
                    })
                })
                .collect(),
        ),
    );
    result.insert(
        "dropped_edges".into(),
        serde_json::Value::Array(
            dropped
                .iter()
                .map(|d| serde_json::json!({ "id": d.id, "from": d.from, "to": d.to }))
                .collect(),
        ),
    );
    result.insert(
        "rule".into(),
        serde_json::to_value(input.rule).unwrap_or_default(),
    );
    result.insert(
        "removal".into(),
        serde_json::to_value(input.removal).unwrap_or_default(),
    );
    result.insert("scanlines".into(), rows.len().into());
    result.insert(
        "wrong_scanlines".into(),
        serde_json::to_value(differences).unwrap_or_default(),
    );
    trace.result = serde_json::Value::Object(result);
    trace
}

// ---------------------------------------------------------------------------------------------
// The untraced fill.

/// An edge of the untraced walk.
#[derive(Debug, Clone, Copy)]
struct FastEdge {
    y_min: i64,
    y_max: i64,
    x: i64,
    k: i64,
    dx: i64,
    rx: i64,
    dy: i64,
    top_x: i64,
}

/// Fills the polygon without a trace and calls `emit(y, x_left, x_right)` for every run, by
/// scanline from bottom to top and within a scanline from left to right: the same pixels as
/// [`scanline`] with [`Removal::BeforeDrawing`].
pub fn fill_spans(
    vertices: &[[i64; 2]],
    rule: Rule,
    emit: impl FnMut(i64, i64, i64),
) -> Result<(), ScanlineError> {
    check_vertices(vertices)?;
    fill_spans_in(vertices, rule, i64::MIN, i64::MAX, emit);
    Ok(())
}

/// Fills the polygon into a row-major `width × height` buffer (row y at `y · width`), clipped
/// to it, setting every pixel to `value`; returns the number of pixels set.
pub fn fill_buffer<T: Copy>(
    vertices: &[[i64; 2]],
    rule: Rule,
    width: usize,
    height: usize,
    buffer: &mut [T],
    value: T,
) -> Result<u64, ScanlineError> {
    check_vertices(vertices)?;
    let needed = width.saturating_mul(height);
    if buffer.len() < needed {
        return Err(ScanlineError::BufferSize {
            width,
            height,
            needed,
            got: buffer.len(),
        });
    }
    if width == 0 || height == 0 {
        return Ok(0);
    }
    let (w, h) = (width as i64, height as i64);
    let mut count = 0u64;
    fill_spans_in(vertices, rule, 0, h - 1, |y, a, b| {
        let (a, b) = (a.max(0), b.min(w - 1));
        if a <= b {
            let start = y as usize * width;
            buffer[start + a as usize..=start + b as usize].fill(value);
            count += (b - a + 1) as u64;
        }
    });
    Ok(count)
}

/// The untraced walk over the scanlines `y_lo ..= y_hi` (clipped to the polygon). Vertices are
/// checked by the caller.
fn fill_spans_in(
    vertices: &[[i64; 2]],
    rule: Rule,
    y_lo: i64,
    y_hi: i64,
    mut emit: impl FnMut(i64, i64, i64),
) {
    let n = vertices.len();
    let closed = rule == Rule::Closed;
    let mut edges: Vec<FastEdge> = Vec::with_capacity(n);
    let mut horizontal: Vec<(i64, i64, i64)> = Vec::new();
    let (mut y_first, mut y_last) = (i64::MAX, i64::MIN);
    for i in 0..n {
        let (a, b) = (vertices[i], vertices[(i + 1) % n]);
        y_first = y_first.min(a[1]);
        y_last = y_last.max(a[1]);
        if a[1] == b[1] {
            if closed {
                horizontal.push((a[1], a[0].min(b[0]), a[0].max(b[0])));
            }
            continue;
        }
        let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
        let dy = hi[1] - lo[1];
        let delta_x = hi[0] - lo[0];
        let dx = delta_x.div_euclid(dy);
        edges.push(FastEdge {
            y_min: lo[1],
            y_max: hi[1],
            x: lo[0],
            k: 0,
            dx,
            rx: delta_x - dx * dy,
            dy,
            top_x: hi[0],
        });
    }
    let start = y_first.max(y_lo);
    let end = y_last.min(y_hi);
    if start > end {
        return;
    }
    // Edges that began below the first visible scanline start there, at their exact x and k.
    edges.retain(|e| e.y_max >= start);
    for e in &mut edges {
        if e.y_min < start {
            let num = (e.dx * e.dy + e.rx) * (start - e.y_min);
            e.x += num.div_euclid(e.dy);
            e.k = num.rem_euclid(e.dy);
            e.y_min = start;
        }
    }
    edges.sort_unstable_by_key(|e| e.y_min);
    horizontal.sort_unstable();
    let mut next = 0usize;
    let mut next_h = 0usize;
    let mut aet: Vec<FastEdge> = Vec::new();
    let mut runs: Vec<[i64; 2]> = Vec::new();
    for y in start..=end {
        while next < edges.len() && edges[next].y_min == y {
            aet.push(edges[next]);
            next += 1;
        }
        if aet.is_empty() && next >= edges.len() && !closed {
            break;
        }
        if closed {
            runs.clear();
            for e in aet.iter().filter(|e| e.y_max == y) {
                runs.push([e.top_x, e.top_x]);
            }
            while next_h < horizontal.len() && horizontal[next_h].0 < y {
                next_h += 1;
            }
            let mut j = next_h;
            while j < horizontal.len() && horizontal[j].0 == y {
                runs.push([horizontal[j].1, horizontal[j].2]);
                j += 1;
            }
        }
        aet.retain(|e| e.y_max != y);
        // Insertion sort: the order changes little from one scanline to the next.
        for i in 1..aet.len() {
            let mut j = i;
            while j > 0
                && cmp_sx(
                    aet[j].x,
                    aet[j].k,
                    aet[j].dy,
                    aet[j - 1].x,
                    aet[j - 1].k,
                    aet[j - 1].dy,
                ) == Ordering::Less
            {
                aet.swap(j, j - 1);
                j -= 1;
            }
        }
        if closed {
            for pair in aet.chunks_exact(2) {
                runs.push([pair[0].x + i64::from(pair[0].k > 0), pair[1].x]);
            }
            for [a, b] in merge_runs(std::mem::take(&mut runs)) {
                emit(y, a, b);
            }
        } else {
            for pair in aet.chunks_exact(2) {
                let a = pair[0].x + i64::from(pair[0].k > 0);
                let b = pair[1].x + i64::from(pair[1].k > 0) - 1;
                if a <= b {
                    emit(y, a, b);
                }
            }
        }
        for e in &mut aet {
            e.x += e.dx;
            e.k += e.rx;
            if e.k >= e.dy {
                e.x += 1;
                e.k -= e.dy;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Presets.

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, ScanlineInput)> {
    let p = |v: &[[i64; 2]]| ScanlineInput::polygon(v.to_vec());
    let mut pitfall = p(&PITFALL_QUAD);
    pitfall.removal = Removal::AfterDrawing;
    let mut gouraud_triangle = p(&[[2, 1], [17, 4], [7, 14]]);
    gouraud_triangle.colours = Some(vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let mut gouraud_quad = p(&[[1, 1], [13, 1], [13, 13], [1, 13]]);
    gouraud_quad.colours = Some(vec![
        [0.0, 0.0, 0.0],
        [1.0, 1.0, 1.0],
        [0.0, 0.0, 0.0],
        [1.0, 1.0, 1.0],
    ]);
    // The same corner colours on the square turned by 45°: the centre row comes out white
    // instead of grey, because the interpolation follows the scanlines.
    let mut gouraud_diamond = p(&[[7, 1], [13, 7], [7, 13], [1, 7]]);
    gouraud_diamond.colours.clone_from(&gouraud_quad.colours);
    vec![
        ("scanline.preset.exam", p(&EXAM_POLYGON)),
        ("scanline.preset.triangle", p(&[[2, 1], [12, 4], [5, 10]])),
        (
            "scanline.preset.concave",
            p(&[[1, 1], [10, 3], [14, 12], [8, 7], [2, 11]]),
        ),
        (
            "scanline.preset.star",
            p(&[[10, 1], [15, 17], [2, 7], [18, 7], [5, 17]]),
        ),
        (
            "scanline.preset.self_intersecting",
            p(&[[1, 1], [11, 9], [11, 1], [1, 9]]),
        ),
        (
            "scanline.preset.horizontal",
            p(&[[2, 1], [12, 1], [12, 4], [7, 4], [5, 8], [2, 8]]),
        ),
        (
            "scanline.preset.vertex_on_scanline",
            p(&[[3, 1], [9, 2], [7, 5], [10, 8], [2, 6]]),
        ),
        ("scanline.preset.pitfall", pitfall),
        ("scanline.preset.gouraud_triangle", gouraud_triangle),
        ("scanline.preset.gouraud_quad", gouraud_quad),
        ("scanline.preset.gouraud_diamond", gouraud_diamond),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "scanline.err.too_few",
        "a polygon needs at least 3 vertices, got {n}",
        "ein Polygon braucht mindestens 3 Eckpunkte, angegeben sind {n}",
    ),
    e(
        "scanline.err.too_many",
        "at most {max} vertices are accepted, got {n}",
        "höchstens {max} Eckpunkte sind erlaubt, angegeben sind {n}",
    ),
    e(
        "scanline.err.out_of_range",
        "vertex {vertex}: coordinate {value} is outside the range ±{max}",
        "Eckpunkt {vertex}: die Koordinate {value} liegt außerhalb des Bereichs ±{max}",
    ),
    e(
        "scanline.err.not_integer",
        "vertex {vertex}: coordinate '{text}' is not an integer; the scanline fill takes integer vertices",
        "Eckpunkt {vertex}: die Koordinate '{text}' ist keine ganze Zahl; die Scanline-Füllung nimmt ganzzahlige Eckpunkte",
    ),
    e(
        "scanline.err.malformed",
        "vertex {vertex}: '{text}' is not of the form X,Y with two integers",
        "Eckpunkt {vertex}: '{text}' hat nicht die Form X,Y mit zwei ganzen Zahlen",
    ),
    e(
        "scanline.err.colour_count",
        "{got} colours given for {expected} vertices",
        "{got} Farben angegeben für {expected} Eckpunkte",
    ),
    e(
        "scanline.err.bad_colour",
        "colour {vertex}: '{text}' is not three numbers R,G,B in [0, 1]",
        "Farbe {vertex}: '{text}' sind nicht drei Zahlen R,G,B in [0, 1]",
    ),
    e(
        "scanline.err.too_many_rows",
        "the polygon spans {n} scanlines; a trace holds at most {max} (the untraced fill takes any size)",
        "das Polygon überdeckt {n} Scanlines; eine Tabelle fasst höchstens {max} (die Füllung ohne Tabelle nimmt jede Größe)",
    ),
    e(
        "scanline.err.too_many_entries",
        "the trace would hold {n} AET entries; at most {max} (the untraced fill takes any size)",
        "die Tabelle hätte {n} Einträge in der AET; höchstens {max} (die Füllung ohne Tabelle nimmt jede Größe)",
    ),
    e(
        "scanline.err.buffer_size",
        "the pixel buffer holds {got} pixels, {width}×{height} needs {needed}",
        "der Pixelpuffer fasst {got} Pixel, {width}×{height} braucht {needed}",
    ),
    e(
        "scanline.title",
        "Scanline polygon fill (ET and AET)",
        "Scanline-Polygonfüllung (ET und AET)",
    ),
    e("scanline.table", "Scanlines", "Scanlines"),
    e("scanline.et", "Edge table (ET)", "Kantentabelle (ET)"),
    e(
        "scanline.dropped",
        "Dropped horizontal edges",
        "Verworfene waagerechte Kanten",
    ),
    e(
        "scanline.aet",
        "Active edge table (AET) per scanline",
        "Aktive Kantentabelle (AET) je Scanline",
    ),
    e(
        "scanline.aet_before",
        "AET before sorting",
        "AET vor dem Sortieren",
    ),
    e(
        "scanline.aet_sorted",
        "AET sorted by s_x",
        "AET nach s_x sortiert",
    ),
    e(
        "scanline.updates",
        "Updating x and k",
        "Fortschreiben von x und k",
    ),
    e("scanline.col.taken_in", "taken in", "aufgenommen"),
    e("scanline.col.removed", "removed", "entfernt"),
    e("scanline.col.aet", "AET order", "AET-Reihenfolge"),
    e("scanline.col.intersections", "s_x → p_x", "s_x → p_x"),
    e("scanline.col.spans", "spans", "Spannen"),
    e("scanline.col.pixels", "pixels", "Pixel"),
    e(
        "scanline.col.difference",
        "difference (− missing, + extra)",
        "Abweichung (− fehlt, + zu viel)",
    ),
    e("scanline.col.sx_dec", "s_x (decimal)", "s_x (dezimal)"),
    e("scanline.col.case", "case", "Fall"),
    e("scanline.col.colour", "colour", "Farbe"),
    e("scanline.col.from", "from", "von"),
    e("scanline.col.to", "to", "nach"),
    e("scanline.var.pixels", "pixels", "Pixel"),
    e(
        "scanline.code.et",
        "for each edge with Δy ≠ 0: ID, x = x(y_min), k = 0, y_min, y_max, dx = ⌊Δx/Δy⌋, rx = Δx − dx·Δy, Δy   (drop horizontal edges)",
        "für jede Kante mit Δy ≠ 0: ID, x = x(y_min), k = 0, y_min, y_max, dx = ⌊Δx/Δy⌋, rx = Δx − dx·Δy, Δy   (waagerechte Kanten verwerfen)",
    ),
    e(
        "scanline.code.sort_et",
        "sort the ET by (y_min, x, Δx/Δy)",
        "ET sortieren nach (y_min, x, Δx/Δy)",
    ),
    e(
        "scanline.code.init",
        "y ← y_min of the first ET edge;  AET ← ∅",
        "y ← y_min der ersten Kante der ET;  AET ← ∅",
    ),
    e(
        "scanline.code.loop",
        "while ET ≠ ∅ or AET ≠ ∅:",
        "solange ET ≠ ∅ oder AET ≠ ∅:",
    ),
    e(
        "scanline.code.take_in",
        "    move the ET edges with y_min = y into the AET",
        "    Kanten der ET mit y_min = y in die AET übernehmen",
    ),
    e(
        "scanline.code.remove",
        "    remove the AET edges with y_max = y",
        "    Kanten der AET mit y_max = y entfernen",
    ),
    e(
        "scanline.code.remove_after",
        "    remove the AET edges with y_max = y    (after drawing: wrong)",
        "    Kanten der AET mit y_max = y entfernen    (nach dem Zeichnen: falsch)",
    ),
    e(
        "scanline.code.sort",
        "    sort the AET by s_x = x + k/Δy (ties by Δx/Δy)",
        "    AET nach s_x = x + k/Δy sortieren (bei Gleichheit nach Δx/Δy)",
    ),
    e(
        "scanline.code.fill",
        "    for each pair (l, r) of the AET: set the pixels ⌈s_l⌉ … ⌈s_r⌉ − 1 of row y",
        "    für jedes Paar (l, r) der AET: Pixel ⌈s_l⌉ … ⌈s_r⌉ − 1 der Zeile y setzen",
    ),
    e(
        "scanline.code.fill_closed",
        "    for each pair (l, r): set ⌈s_l⌉ … ⌊s_r⌋; also the top vertices of the removed edges and the horizontal edges on y",
        "    für jedes Paar (l, r): ⌈s_l⌉ … ⌊s_r⌋ setzen; dazu die oberen Endpunkte der entfernten Kanten und die waagerechten Kanten auf y",
    ),
    e(
        "scanline.code.next",
        "    y ← y + 1;  for each AET edge:",
        "    y ← y + 1;  für jede Kante der AET:",
    ),
    e(
        "scanline.code.case_a",
        "        if k + rx < Δy:  x ← x + dx;  k ← k + rx",
        "        falls k + rx < Δy:  x ← x + dx;  k ← k + rx",
    ),
    e(
        "scanline.code.case_b",
        "        else:  x ← x + dx + 1;  k ← k + rx − Δy",
        "        sonst:  x ← x + dx + 1;  k ← k + rx − Δy",
    ),
    e(
        "scanline.msg.row",
        "Scanline y = {y}: take in {taken}, remove {removed}; sorted AET {aet}; spans {spans}; pixels set: {pixels}.",
        "Scanline y = {y}: aufnehmen {taken}, entfernen {removed}; sortierte AET {aet}; Spannen {spans}; gesetzte Pixel: {pixels}.",
    ),
    e(
        "scanline.msg.row_after",
        "Scanline y = {y}: take in {taken}; sorted AET {aet}; spans {spans}; pixels set: {pixels}; only then remove {removed}.",
        "Scanline y = {y}: aufnehmen {taken}; sortierte AET {aet}; Spannen {spans}; gesetzte Pixel: {pixels}; erst dann entfernen {removed}.",
    ),
    e(
        "scanline.msg.row_after_wrong",
        "Scanline y = {y}: take in {taken}; sorted AET {aet}; spans {spans}; pixels set: {pixels}; only then remove {removed}. Wrong: missing {missing}, extra {extra}.",
        "Scanline y = {y}: aufnehmen {taken}; sortierte AET {aet}; Spannen {spans}; gesetzte Pixel: {pixels}; erst dann entfernen {removed}. Falsch: es fehlen {missing}, zu viel {extra}.",
    ),
    e(
        "scanline.ev.take_in",
        "Move {ids} from the ET into the AET (y_min = {y}).",
        "{ids} aus der ET in die AET übernehmen (y_min = {y}).",
    ),
    e(
        "scanline.ev.take_none",
        "No ET edge starts at y = {y}.",
        "Keine Kante der ET beginnt bei y = {y}.",
    ),
    e(
        "scanline.ev.remove",
        "Remove {ids} (y_max = {y}) before drawing.",
        "{ids} (y_max = {y}) vor dem Zeichnen entfernen.",
    ),
    e(
        "scanline.ev.remove_after",
        "Remove {ids} (y_max = {y}) only now, after drawing: too late.",
        "{ids} (y_max = {y}) erst jetzt, nach dem Zeichnen, entfernen: zu spät.",
    ),
    e(
        "scanline.ev.remove_none",
        "No AET edge ends at y = {y}.",
        "Keine Kante der AET endet bei y = {y}.",
    ),
    e(
        "scanline.ev.sort",
        "Sort the AET by s_x ({sx}): {aet}.",
        "AET nach s_x sortieren ({sx}): {aet}.",
    ),
    e(
        "scanline.ev.span",
        "Pair {l}, {r}: set ⌈{sl}⌉ = {xl} … ⌈{sr}⌉ − 1 = {xr}.",
        "Paar {l}, {r}: ⌈{sl}⌉ = {xl} … ⌈{sr}⌉ − 1 = {xr} setzen.",
    ),
    e(
        "scanline.ev.span_empty",
        "Pair {l}, {r}: ⌈{sl}⌉ = {xl} > ⌈{sr}⌉ − 1 = {xr}, no pixel.",
        "Paar {l}, {r}: ⌈{sl}⌉ = {xl} > ⌈{sr}⌉ − 1 = {xr}, kein Pixel.",
    ),
    e(
        "scanline.ev.span_closed",
        "Pair {l}, {r}: set ⌈{sl}⌉ = {xl} … ⌊{sr}⌋ = {xr}.",
        "Paar {l}, {r}: ⌈{sl}⌉ = {xl} … ⌊{sr}⌋ = {xr} setzen.",
    ),
    e(
        "scanline.ev.span_closed_empty",
        "Pair {l}, {r}: ⌈{sl}⌉ = {xl} > ⌊{sr}⌋ = {xr}, no pixel.",
        "Paar {l}, {r}: ⌈{sl}⌉ = {xl} > ⌊{sr}⌋ = {xr}, kein Pixel.",
    ),
    e(
        "scanline.ev.top",
        "Closed rule: the top vertex of edge {id} at x = {x} lies on the boundary.",
        "Geschlossene Regel: der obere Endpunkt von Kante {id} bei x = {x} liegt auf dem Rand.",
    ),
    e(
        "scanline.ev.horizontal",
        "Closed rule: the horizontal edge {id} covers x = {xl} … {xr}.",
        "Geschlossene Regel: die waagerechte Kante {id} überdeckt x = {xl} … {xr}.",
    ),
    e(
        "scanline.ev.unpaired",
        "Odd number of intersections: edge {id} has no partner.",
        "Ungerade Anzahl von Schnittpunkten: Kante {id} hat keinen Partner.",
    ),
    e(
        "scanline.ev.wrong",
        "Compared with removing before drawing: missing {missing}, extra {extra}.",
        "Verglichen mit dem Entfernen vor dem Zeichnen: es fehlen {missing}, zu viel {extra}.",
    ),
    e(
        "scanline.ev.next",
        "Next scanline y = {y}: update x and k of every AET edge.",
        "Nächste Scanline y = {y}: x und k jeder Kante der AET fortschreiben.",
    ),
    e(
        "scanline.ev.done",
        "ET and AET are empty after y = {y}: done.",
        "ET und AET sind nach y = {y} leer: fertig.",
    ),
    e(
        "scanline.ev.update_a",
        "Edge {id}: k + rx = {k0} + {rx} = {sum} < Δy = {dy}: x = {x0} + {dx} = {x}, k = {k}.",
        "Kante {id}: k + rx = {k0} + {rx} = {sum} < Δy = {dy}: x = {x0} + {dx} = {x}, k = {k}.",
    ),
    e(
        "scanline.ev.update_b",
        "Edge {id}: k + rx = {k0} + {rx} = {sum} ≥ Δy = {dy}: x = {x0} + {dx} + 1 = {x}, k = {sum} − {dy} = {k}.",
        "Kante {id}: k + rx = {k0} + {rx} = {sum} ≥ Δy = {dy}: x = {x0} + {dx} + 1 = {x}, k = {sum} − {dy} = {k}.",
    ),
    e(
        "scanline.sum.pixels_half_open",
        "{n} pixels on {rows} scanlines (half-open rule: ⌈s_l⌉ … ⌈s_r⌉ − 1).",
        "{n} Pixel auf {rows} Scanlines (halboffene Regel: ⌈s_l⌉ … ⌈s_r⌉ − 1).",
    ),
    e(
        "scanline.sum.pixels_closed",
        "{n} pixels on {rows} scanlines (closed rule: inside or on the boundary).",
        "{n} Pixel auf {rows} Scanlines (geschlossene Regel: innen oder auf dem Rand).",
    ),
    e(
        "scanline.sum.dropped",
        "Horizontal edges dropped from the ET: {ids}.",
        "Aus der ET verworfene waagerechte Kanten: {ids}.",
    ),
    e(
        "scanline.sum.after_wrong",
        "Removing after drawing gets {n} scanlines wrong: y = {ys}.",
        "Entfernen nach dem Zeichnen macht {n} Scanlines falsch: y = {ys}.",
    ),
    e(
        "scanline.sum.after_same",
        "Removing after drawing happens to give the same pixels for this polygon.",
        "Entfernen nach dem Zeichnen ergibt bei diesem Polygon zufällig dieselben Pixel.",
    ),
    e(
        "scanline.sum.gouraud",
        "Colours interpolated along the edges, then along each span (Gouraud).",
        "Farben entlang der Kanten, dann entlang jeder Spanne interpoliert (Gouraud).",
    ),
    e(
        "scanline.sum.omitted",
        "{n} pixels: too many to list one by one; the spans of each scanline describe them.",
        "{n} Pixel: zu viele für eine Einzelliste; die Spannen jeder Scanline beschreiben sie.",
    ),
    e("scanline.preset.exam", "Exam polygon", "Klausurpolygon"),
    e("scanline.preset.triangle", "Triangle", "Dreieck"),
    e(
        "scanline.preset.concave",
        "Concave polygon",
        "Konkaves Polygon",
    ),
    e(
        "scanline.preset.star",
        "Star (pentagram)",
        "Stern (Pentagramm)",
    ),
    e(
        "scanline.preset.self_intersecting",
        "Self-intersecting (bow tie)",
        "Selbstüberschneidend (Fliege)",
    ),
    e(
        "scanline.preset.horizontal",
        "Horizontal edges",
        "Waagerechte Kanten",
    ),
    e(
        "scanline.preset.vertex_on_scanline",
        "Vertex on a scanline",
        "Eckpunkt auf einer Scanline",
    ),
    e(
        "scanline.preset.pitfall",
        "Pitfall: removing after drawing",
        "Falle: Entfernen nach dem Zeichnen",
    ),
    e(
        "scanline.preset.gouraud_triangle",
        "Gouraud triangle (RGB)",
        "Gouraud-Dreieck (RGB)",
    ),
    e(
        "scanline.preset.gouraud_quad",
        "Gouraud square (black and white corners)",
        "Gouraud-Quadrat (schwarze und weiße Ecken)",
    ),
    e(
        "scanline.preset.gouraud_diamond",
        "Gouraud square turned by 45°",
        "Gouraud-Quadrat um 45° gedreht",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn run(vertices: &[[i64; 2]], rule: Rule, removal: Removal) -> ScanlineFill {
        scanline(&ScanlineInput {
            vertices: vertices.to_vec(),
            rule,
            removal,
            colours: None,
        })
        .unwrap()
    }

    fn et_rows(f: &ScanlineFill) -> Vec<[i64; 8]> {
        f.edge_table
            .iter()
            .map(|e| [e.id as i64, e.x, e.k, e.y_min, e.y_max, e.dx, e.rx, e.dy])
            .collect()
    }

    /// `(id, x, k, p_x)` of the sorted AET of scanline y.
    fn aet(f: &ScanlineFill, y: i64) -> Vec<(usize, i64, i64, Option<i64>)> {
        f.row(y)
            .unwrap()
            .aet
            .iter()
            .map(|a| (a.id, a.x, a.k, a.px))
            .collect()
    }

    /// The exam polygon worked by hand (the lesson's table).
    #[test]
    fn exam_polygon_by_hand() {
        let f = run(&EXAM_POLYGON, Rule::HalfOpen, Removal::BeforeDrawing);
        // ID, x, k, y_min, y_max, dx, rx, Δy; edge 4 has Δx = −3: ⌊−3/4⌋ = −1, rx = 1.
        assert_eq!(
            et_rows(&f),
            vec![
                [5, 2, 0, 1, 7, 0, 1, 6],
                [2, 8, 0, 1, 5, 0, 3, 4],
                [4, 6, 0, 3, 7, -1, 1, 4],
                [3, 6, 0, 3, 5, 2, 1, 2],
            ]
        );
        assert_eq!(f.dropped.len(), 1);
        assert_eq!(f.dropped[0].id, 1);
        let ys: Vec<i64> = f.rows.iter().map(|r| r.y).collect();
        assert_eq!(ys, (1..=7).collect::<Vec<_>>());
        assert_eq!(aet(&f, 1), vec![(5, 2, 0, Some(2)), (2, 8, 0, Some(7))]);
        assert_eq!(aet(&f, 2), vec![(5, 2, 1, Some(3)), (2, 8, 3, Some(8))]);
        // y = 3: edges 4 and 3 start at x = 6; the tie goes by slope (−3/4 before 5/2).
        let r3 = f.row(3).unwrap();
        assert_eq!(r3.taken_in, vec![4, 3]);
        let before: Vec<usize> = r3.aet_unsorted.iter().map(|a| a.id).collect();
        assert_eq!(before, vec![5, 2, 4, 3]);
        assert_eq!(
            aet(&f, 3),
            vec![
                (5, 2, 2, Some(3)),
                (4, 6, 0, Some(5)),
                (3, 6, 0, Some(6)),
                (2, 9, 2, Some(9))
            ]
        );
        assert_eq!(r3.aet[3].sx_text(), "9 + 2/4");
        assert_eq!(r3.aet[3].sx, Rational::new(19, 2).unwrap());
        assert_eq!(
            aet(&f, 4),
            vec![
                (5, 2, 3, Some(3)),
                (4, 5, 1, Some(5)),
                (3, 8, 1, Some(9)),
                (2, 10, 1, Some(10))
            ]
        );
        // Both cases of the update at the end of y = 4.
        let u4: Vec<(usize, bool, i64, i64)> = f
            .row(4)
            .unwrap()
            .updates
            .iter()
            .map(|u| (u.id, u.carry, u.x, u.k))
            .collect();
        assert_eq!(
            u4,
            vec![
                (5, false, 2, 4),
                (4, false, 4, 2),
                (3, true, 11, 0),
                (2, true, 11, 0)
            ]
        );
        let r5 = f.row(5).unwrap();
        assert_eq!(r5.removed, vec![3, 2]);
        assert_eq!(aet(&f, 5), vec![(5, 2, 4, Some(3)), (4, 4, 2, Some(4))]);
        assert_eq!(aet(&f, 6), vec![(5, 2, 5, Some(3)), (4, 3, 3, Some(3))]);
        let r7 = f.row(7).unwrap();
        assert_eq!(r7.removed, vec![5, 4]);
        assert!(r7.aet.is_empty() && r7.spans.is_empty());
        let spans: Vec<Vec<[i64; 2]>> = f.rows.iter().map(|r| r.spans.clone()).collect();
        assert_eq!(
            spans,
            vec![
                vec![[2, 7]],
                vec![[3, 8]],
                vec![[3, 5], [6, 9]],
                vec![[3, 5], [9, 10]],
                vec![[3, 4]],
                vec![[3, 3]],
                vec![],
            ]
        );
        assert_eq!(f.pixel_count, 27);
        assert_eq!(f.trace.steps.len(), 7);
        assert_eq!(f.trace.table.rows.len(), 7);
    }

    #[test]
    fn floor_division_keeps_rx_non_negative() {
        let (et, _) = edge_table(&[[0, 0], [-7, 3], [5, 9]], None);
        // Edge 1: Δx = −7, Δy = 3: ⌊−7/3⌋ = −3, rx = −7 + 9 = 2 (not −2 with dx = −2, rx = −1).
        let e1 = et.iter().find(|e| e.id == 1).unwrap();
        assert_eq!((e1.dx, e1.rx, e1.dy), (-3, 2, 3));
        // Edge 2 runs from (−7, 3) up to (5, 9): Δx = 12, Δy = 6, dx = 2, rx = 0.
        let e2 = et.iter().find(|e| e.id == 2).unwrap();
        assert_eq!((e2.x, e2.dx, e2.rx, e2.dy), (-7, 2, 0, 6));
        // Edge 3 runs from (5, 9) down to (0, 0): stored from its lower end, Δx = 5, Δy = 9.
        let e3 = et.iter().find(|e| e.id == 3).unwrap();
        assert_eq!((e3.x, e3.y_min, e3.y_max, e3.dx, e3.rx), (0, 0, 9, 0, 5));
        // (0, 0) → (−4, 3): Δx = −4, Δy = 3, ⌊−4/3⌋ = −2, rx = −4 + 6 = 2.
        let (et, _) = edge_table(&[[0, 0], [-4, 3], [2, 5]], None);
        let e1 = et.iter().find(|e| e.id == 1).unwrap();
        assert_eq!((e1.dx, e1.rx, e1.dy), (-2, 2, 3));
    }

    /// Why floor division: with truncating `/` and `%` (as in C or Rust), edge 4 of the exam
    /// polygon (Δx = −3, Δy = 4) gets dx = 0, rx = −3; the two cases never carry, k runs
    /// 0, −3, −6, −9 and `⌈s_x⌉ = x + (k > 0)` stays 6, so rows 5 and 6 end at x = 5.
    #[test]
    fn truncating_division_pitfall() {
        let f = run(&EXAM_POLYGON, Rule::HalfOpen, Removal::BeforeDrawing);
        let (delta_x, dy) = (-3i64, 4i64);
        let (dx_t, rx_t) = (delta_x / dy, delta_x % dy);
        assert_eq!((dx_t, rx_t), (0, -3));
        let (mut x, mut k) = (6i64, 0i64);
        let mut wrong_right_ends = Vec::new();
        for _y in 3..=6 {
            wrong_right_ends.push(x + i64::from(k > 0) - 1);
            if k + rx_t < dy {
                x += dx_t;
                k += rx_t;
            } else {
                x += dx_t + 1;
                k += rx_t - dy;
            }
        }
        assert_eq!(wrong_right_ends, vec![5, 5, 5, 5]);
        // The floor-division ET gives the right ends 5, 5, 4, 3 of the first spans.
        let right: Vec<i64> = (3..=6).map(|y| f.row(y).unwrap().spans[0][1]).collect();
        assert_eq!(right, vec![5, 5, 4, 3]);
    }

    /// The pitfall quad (6,1), (16,6), (11,11), (1,6).
    #[test]
    fn pitfall_quad() {
        let good = run(&PITFALL_QUAD, Rule::HalfOpen, Removal::BeforeDrawing);
        assert_eq!(good.row(6).unwrap().spans, vec![[1, 15]]);
        assert_eq!(good.row(6).unwrap().removed, vec![4, 1]);
        assert!(good.differences.is_empty());
        let bad = run(&PITFALL_QUAD, Rule::HalfOpen, Removal::AfterDrawing);
        let r6 = bad.row(6).unwrap();
        // Four intersections 1, 1, 16, 16: both pairs are empty.
        assert_eq!(
            r6.aet.iter().map(|a| a.id).collect::<Vec<_>>(),
            vec![4, 3, 2, 1]
        );
        assert!(r6.spans.is_empty());
        assert_eq!(
            bad.differences,
            vec![RowDifference {
                y: 6,
                missing: vec![[1, 15]],
                extra: vec![]
            }]
        );
        assert_eq!(good.pixel_count - bad.pixel_count, 15);
        // With the closed rule the wrong order fills only x = 1 and 16 in row 6.
        let closed = run(&PITFALL_QUAD, Rule::Closed, Removal::BeforeDrawing);
        assert_eq!(closed.row(6).unwrap().spans, vec![[1, 16]]);
        let closed_bad = run(&PITFALL_QUAD, Rule::Closed, Removal::AfterDrawing);
        assert_eq!(closed_bad.row(6).unwrap().spans, vec![[1, 1], [16, 16]]);
        assert_eq!(closed_bad.differences.len(), 1);
        assert_eq!(closed_bad.differences[0].missing, vec![[2, 15]]);
        assert_eq!(bad.trace.result["wrong_scanlines"][0]["y"], 6);
    }

    #[test]
    fn odd_intersections_in_the_wrong_order() {
        // At y = 4 edge 1 ends and edge 2 starts at (8, 4): three intersections.
        let f = run(
            &[[2, 0], [8, 4], [4, 8]],
            Rule::HalfOpen,
            Removal::AfterDrawing,
        );
        let r = f.row(4).unwrap();
        assert_eq!(r.aet.len(), 3);
        assert_eq!(r.unpaired, Some(1));
    }

    #[test]
    fn closed_rule_adds_the_boundary() {
        let v = [[2, 1], [12, 1], [12, 4], [7, 4], [5, 8], [2, 8]];
        let open = run(&v, Rule::HalfOpen, Removal::BeforeDrawing);
        let closed = run(&v, Rule::Closed, Removal::BeforeDrawing);
        // Row 4: the horizontal edge 3 from x = 7 to 12 belongs only to the closed set.
        assert_eq!(open.row(4).unwrap().spans, vec![[2, 6]]);
        assert_eq!(closed.row(4).unwrap().spans, vec![[2, 12]]);
        // The top row y = 8 is empty in the half-open rule, the top edge in the closed one.
        assert!(open.row(8).unwrap().spans.is_empty());
        assert_eq!(closed.row(8).unwrap().spans, vec![[2, 5]]);
        // A triangle's top vertex is a pixel of its own.
        let t = run(
            &[[0, 0], [6, 0], [3, 3]],
            Rule::Closed,
            Removal::BeforeDrawing,
        );
        assert_eq!(t.row(3).unwrap().spans, vec![[3, 3]]);
        assert_eq!(t.row(3).unwrap().pieces[0].kind, PieceKind::TopVertex);
    }

    /// The lesson's numbers: the closed rule adds three pixels to the exam polygon, and the
    /// two Gouraud squares differ at the centre.
    #[test]
    fn lesson_claims() {
        let open = run(&EXAM_POLYGON, Rule::HalfOpen, Removal::BeforeDrawing);
        let closed = run(&EXAM_POLYGON, Rule::Closed, Removal::BeforeDrawing);
        let a: std::collections::BTreeSet<[i64; 2]> = open.pixels().collect();
        let b: std::collections::BTreeSet<[i64; 2]> = closed.pixels().collect();
        assert!(a.is_subset(&b));
        let added: Vec<[i64; 2]> = b.difference(&a).copied().collect();
        assert_eq!(added, vec![[3, 7], [8, 1], [11, 5]]);
        assert_eq!(closed.pixel_count, 30);
        let all = presets();
        let get = |key: &str| {
            let input = &all.iter().find(|(k, _)| *k == key).unwrap().1;
            scanline(input).unwrap()
        };
        let square = get("scanline.preset.gouraud_quad");
        let diamond = get("scanline.preset.gouraud_diamond");
        assert_eq!(square.colour_at(7, 7), Some([0.5; 3]));
        assert_eq!(diamond.colour_at(7, 7), Some([1.0; 3]));
    }

    /// A large polygon: the trace holds spans, and the pixel list is left out past the limit.
    #[test]
    fn big_polygon_trace_stays_bounded() {
        let f = run(
            &[[0, 0], [1200, 0], [1200, 1000], [0, 1000]],
            Rule::HalfOpen,
            Removal::BeforeDrawing,
        );
        assert_eq!(f.pixel_count, 1_200_000);
        assert_eq!(f.trace.steps.len(), 1001);
        assert_eq!(f.trace.result["pixels_listed"], false);
        assert!(f.trace.result.get("pixels").is_none());
        assert!(f.trace.to_json().len() < 8_000_000);
        assert_eq!(f.rows[500].spans, vec![[0, 1199]]);
    }

    #[test]
    fn flat_polygon() {
        let v = [[1, 2], [5, 2], [3, 2]];
        assert!(
            run(&v, Rule::HalfOpen, Removal::BeforeDrawing)
                .rows
                .is_empty()
        );
        let c = run(&v, Rule::Closed, Removal::BeforeDrawing);
        assert_eq!(c.rows.len(), 1);
        assert_eq!(c.rows[0].spans, vec![[1, 5]]);
    }

    #[test]
    fn gouraud_along_edges_and_spans() {
        let mut input = ScanlineInput::polygon(vec![[0, 0], [8, 0], [8, 4], [0, 4]]);
        input.colours = Some(vec![[0.0; 3], [1.0; 3], [1.0; 3], [0.0; 3]]);
        let f = scanline(&input).unwrap();
        // Left edge black, right edge white: grey rises by 1/8 per pixel.
        assert_eq!(f.colour_at(0, 2), Some([0.0; 3]));
        assert_eq!(f.colour_at(4, 2), Some([0.5; 3]));
        assert_eq!(f.colour_at(8, 2), None);
        // Along an edge: a triangle with a black bottom and a white top vertex.
        let mut tri = ScanlineInput::polygon(vec![[0, 0], [8, 0], [4, 8]]);
        tri.colours = Some(vec![[0.0; 3], [0.0; 3], [1.0; 3]]);
        let f = scanline(&tri).unwrap();
        let row = f.row(2).unwrap();
        assert_eq!(row.aet[0].colour, Some([0.25; 3]));
        assert_eq!(f.colour_at(4, 6), Some([0.75; 3]));
    }

    #[test]
    fn parses_and_refuses() {
        assert_eq!(
            parse_polygon("1,2 3, 4;(5,-6)").unwrap(),
            vec![[1, 2], [3, 4], [5, -6]]
        );
        assert_eq!(
            parse_polygon("1,2 3.5,4 5,6").unwrap_err(),
            ScanlineError::NotInteger {
                vertex: 2,
                text: "3.5".into()
            }
        );
        assert!(matches!(
            parse_polygon("1,2 3 5,6"),
            Err(ScanlineError::Malformed { vertex: 2, .. })
        ));
        assert!(matches!(
            parse_polygon("1,2,3"),
            Err(ScanlineError::Malformed { vertex: 1, .. })
        ));
        assert!(matches!(
            parse_polygon("1,x"),
            Err(ScanlineError::Malformed { .. })
        ));
        assert!(matches!(
            parse_polygon("1,99999999999999999999"),
            Err(ScanlineError::OutOfRange { .. })
        ));
        let two = ScanlineInput::polygon(vec![[0, 0], [1, 1]]);
        assert_eq!(
            scanline(&two).unwrap_err(),
            ScanlineError::TooFewVertices(2)
        );
        let far = ScanlineInput::polygon(vec![[0, 0], [MAX_COORD + 1, 0], [0, 1]]);
        assert!(matches!(
            scanline(&far),
            Err(ScanlineError::OutOfRange { vertex: 2, .. })
        ));
        let tall = ScanlineInput::polygon(vec![[0, 0], [1, 0], [0, MAX_TRACE_ROWS + 5]]);
        assert!(matches!(
            scanline(&tall),
            Err(ScanlineError::TooManyRows(_))
        ));
        let mut bad_colours = ScanlineInput::polygon(vec![[0, 0], [4, 0], [0, 4]]);
        bad_colours.colours = Some(vec![[0.0; 3]; 2]);
        assert!(matches!(
            scanline(&bad_colours),
            Err(ScanlineError::ColourCount { .. })
        ));
        assert!(matches!(
            parse_colours("1,0,0 0,2,0"),
            Err(ScanlineError::BadColour { vertex: 2, .. })
        ));
    }

    #[test]
    fn buffer_fill_clips_and_counts() {
        let mut buf = vec![0u8; 10 * 5];
        let n = fill_buffer(
            &[[-5, -5], [20, -5], [20, 20], [-5, 20]],
            Rule::HalfOpen,
            10,
            5,
            &mut buf,
            1,
        )
        .unwrap();
        assert_eq!(n, 50);
        assert!(buf.iter().all(|&b| b == 1));
        let mut small = vec![0u8; 3];
        assert!(matches!(
            fill_buffer(&PITFALL_QUAD, Rule::HalfOpen, 4, 4, &mut small, 1),
            Err(ScanlineError::BufferSize { .. })
        ));
        // The clipped fill sets exactly the visible pixels of the unclipped one.
        let mut buf = vec![0u8; 12 * 8];
        let n = fill_buffer(&PITFALL_QUAD, Rule::HalfOpen, 12, 8, &mut buf, 1).unwrap();
        let mut want = 0;
        fill_spans(&PITFALL_QUAD, Rule::HalfOpen, |y, a, b| {
            for x in a..=b {
                if (0..12).contains(&x) && (0..8).contains(&y) {
                    want += 1;
                    assert_eq!(buf[(y * 12 + x) as usize], 1);
                }
            }
        })
        .unwrap();
        assert_eq!(n, want);
    }

    #[test]
    fn trace_json_contract() {
        let f = run(&EXAM_POLYGON, Rule::HalfOpen, Removal::BeforeDrawing);
        let json: serde_json::Value = serde_json::from_str(&f.trace.to_json()).unwrap();
        assert_eq!(json["result"]["pixels"][0], serde_json::json!([2, 1]));
        assert_eq!(json["result"]["pixel_count"], 27);
        assert_eq!(
            json["result"]["edge_table"][2],
            serde_json::json!({"id": 4, "x": 6, "k": 0, "ymin": 3, "ymax": 7, "dx": -1, "rx": 1, "dy": 4})
        );
        let s3 = &json["steps"][2];
        assert_eq!(s3["y"], 3);
        assert_eq!(s3["spans"], serde_json::json!([[3, 5], [6, 9]]));
        assert_eq!(s3["aet"][3]["sx"], 9.5);
        assert_eq!(s3["aet"][3]["px"], 9);
        assert_eq!(s3["aet"][3]["k"], 2);
        assert!(s3["events"].as_array().unwrap().len() >= 8);
        // Every message renders in both languages without a missing argument.
        for step in &f.trace.steps {
            for lang in [crate::Lang::En, crate::Lang::De] {
                let text = step.message.render(lang);
                assert!(!text.contains('{'), "{text}");
            }
        }
        for ev in s3["events"].as_array().unwrap() {
            let m: Message = serde_json::from_value(ev["message"].clone()).unwrap();
            assert!(!m.render(crate::Lang::De).contains('{'), "{m:?}");
        }
        Trace::from_json(&f.trace.to_json()).unwrap();
    }

    /// The events of one scanline, by hand for row 3 of the exam polygon, and as the trace
    /// stores them in the step's data.
    #[test]
    fn events_of_a_scanline() {
        let f = run(&EXAM_POLYGON, Rule::HalfOpen, Removal::BeforeDrawing);
        let ev = f.events(2);
        let lines: Vec<usize> = ev.iter().map(|(l, _)| *l).collect();
        // Take in 4, 3; nothing ends; sort; pairs (5, 4) and (3, 2); y = 4; the updates of
        // 5, 4, 3 (k + rx < Δy) and 2 (k + rx = 2 + 3 ≥ 4, the carry).
        assert_eq!(lines, vec![4, 5, 6, 7, 7, 8, 9, 9, 9, 10]);
        assert_eq!(
            ev[3].1.render(crate::Lang::En),
            "Pair 5, 4: set ⌈2 + 2/6⌉ = 3 … ⌈6⌉ − 1 = 5."
        );
        assert_eq!(
            ev[9].1.render(crate::Lang::En),
            "Edge 2: k + rx = 2 + 3 = 5 ≥ Δy = 4: x = 9 + 0 + 1 = 10, k = 5 − 4 = 1."
        );
        let stored = f.trace.steps[2].data["events"].clone();
        let as_json: Vec<serde_json::Value> = ev
            .iter()
            .map(|(line, m)| serde_json::json!({ "line": line, "message": m }))
            .collect();
        assert_eq!(stored, serde_json::Value::Array(as_json));
        // Teaching mode: the removal comes after the pairs, on its own line.
        let wrong = run(&PITFALL_QUAD, Rule::HalfOpen, Removal::AfterDrawing);
        let i = wrong.rows.iter().position(|r| r.y == 6).unwrap();
        let lines: Vec<usize> = wrong.events(i).iter().map(|(l, _)| *l).collect();
        assert_eq!(&lines[..2], &[4, 5]);
        assert!(lines.contains(&7));
        assert!(wrong.events(99).is_empty());
    }

    #[test]
    fn presets_run() {
        let presets = presets();
        assert!(presets.len() >= 8);
        for (key, input) in presets {
            assert!(
                crate::i18n::template(key, crate::Lang::De).is_some(),
                "{key}"
            );
            let f = scanline(&input).unwrap();
            assert!(f.pixel_count > 0, "{key}");
            for row in &f.rows {
                for a in &row.aet {
                    assert!((0..a.dy).contains(&a.k));
                }
            }
        }
    }
}
