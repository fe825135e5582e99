//! What a run yields: the edge records, the active edges, the pieces of each row and the rows.

use super::ScanlineInput;
use super::trace::{pseudocode, row_events};
use crate::i18n::Message;
use crate::rational::Rational;
use crate::trace::Trace;
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;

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
    pub(super) fn cmp_slope(&self, other: &Self) -> Ordering {
        (i128::from(self.delta_x) * i128::from(other.dy))
            .cmp(&(i128::from(other.delta_x) * i128::from(self.dy)))
    }

    /// The edge's colour at row y (linear from the lower to the upper vertex).
    pub(super) fn colour_at(&self, y: i64) -> Option<[f64; 3]> {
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

pub(super) fn sx_text(x: i64, k: i64, dy: i64) -> String {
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

pub(super) fn lerp(a: [f64; 3], b: [f64; 3], t: f64) -> [f64; 3] {
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
    ]
}

pub(super) fn span_pixels(spans: &[[i64; 2]]) -> u64 {
    spans.iter().map(|[a, b]| (b - a + 1).max(0) as u64).sum()
}
