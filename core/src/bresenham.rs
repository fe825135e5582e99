//! Midpoint / Bresenham line rasterisation with integer endpoints.
//!
//! The basic algorithm handles `0 ≤ Dy ≤ Dx` with x increasing. Every other line is reduced to
//! that case: swap the roles of x and y when `|Dy| > |Dx|`, swap the endpoints when the driving
//! coordinate decreases, mirror the minor coordinate when it decreases. The trace shows the
//! reduced problem and maps each pixel back.
//!
//! After plotting `(x, y)` the midpoint `M = (x + 1, y + ½)` is tested with the decision variable
//! `d = 2·F(M)`, `F(x, y) = Dy·x − Dx·y + b`. `d < 0` (M above the line) steps E, otherwise NE;
//! the [`Ties`] setting decides `d = 0`.
//!
//! A line drawn in reverse is reduced to the same problem (the endpoints are swapped back), so
//! it gives exactly the same pixels, listed in the opposite order.

use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// Where a tie `d = 0` (the midpoint exactly on the line) goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Ties {
    /// `d ≥ 0` steps NE (the course's rule, as scikit-image's `draw.line`).
    #[default]
    Ne,
    /// `d ≤ 0` steps E (as in Foley et al.).
    E,
}

/// The input of one run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct BresenhamInput {
    /// Start point `(x0, y0)`.
    pub from: [i64; 2],
    /// End point `(x1, y1)`.
    pub to: [i64; 2],
    /// Tie rule.
    #[serde(default)]
    pub ties: Ties,
}

impl Default for BresenhamInput {
    fn default() -> Self {
        Self {
            from: [1, 1],
            to: [11, 5],
            ties: Ties::Ne,
        }
    }
}

/// The largest coordinate magnitude accepted.
pub const MAX_COORD: i64 = 1_000_000;
/// The most pixels a traced line may have.
pub const MAX_PIXELS: i64 = 100_000;

/// Why a line cannot be rasterised.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BresenhamError {
    /// A coordinate outside ±[`MAX_COORD`].
    #[error("coordinate {0} is outside the range ±{MAX_COORD}")]
    OutOfRange(i64),
    /// Too many pixels to trace.
    #[error("the line has {0} pixels; a trace holds at most {MAX_PIXELS}")]
    TooLong(i64),
}

impl crate::Explain for BresenhamError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        match self {
            BresenhamError::OutOfRange(c) => Message::new("bresenham.err.out_of_range")
                .arg("c", *c)
                .arg("max", MAX_COORD),
            BresenhamError::TooLong(n) => Message::new("bresenham.err.too_long")
                .arg("n", *n)
                .arg("max", MAX_PIXELS),
        }
    }
}

/// How the line was reduced to the basic case `0 ≤ Dy ≤ Dx`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Reduction {
    /// x and y swapped roles (`|Dy| > |Dx|`): y drives.
    pub swap_xy: bool,
    /// The endpoints were swapped (the driving coordinate decreased).
    pub reversed: bool,
    /// The minor coordinate was negated (it decreased).
    pub mirror: bool,
}

impl Reduction {
    /// Maps a reduced point `(u, v)` back to the original `(x, y)`.
    pub fn to_original(self, u: f64, v: f64) -> [f64; 2] {
        let b = if self.mirror { -v } else { v };
        if self.swap_xy { [b, u] } else { [u, b] }
    }

    fn to_original_int(self, u: i64, v: i64) -> [i64; 2] {
        let b = if self.mirror { -v } else { v };
        if self.swap_xy { [b, u] } else { [u, b] }
    }

    /// True when the basic algorithm applies unchanged.
    pub fn is_identity(self) -> bool {
        !(self.swap_xy || self.reversed || self.mirror)
    }
}

/// What the canvas shows at one step, in original coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// How many pixels (in plotting order) are set.
    pub plotted: usize,
    /// The midpoint tested, if this step tests one.
    pub midpoint: Option<[f64; 2]>,
    /// The two candidates E and NE, if this step chooses.
    pub candidates: Option<[[i64; 2]; 2]>,
    /// The chosen candidate (0 = E, 1 = NE) once decided.
    pub chosen: Option<usize>,
}

/// A traced run.
#[derive(Debug, Clone, PartialEq)]
pub struct Bresenham {
    /// The trace.
    pub trace: Trace,
    /// The pixels in the order the algorithm plots them.
    pub plot_order: Vec<[i64; 2]>,
    /// The pixels from `from` to `to`.
    pub pixels: Vec<[i64; 2]>,
    /// The reduction used.
    pub reduction: Reduction,
    /// One frame per step.
    pub frames: Vec<Frame>,
}

/// Pseudocode line numbers.
mod line {
    pub const REDUCE: usize = 0;
    pub const DELTAS: usize = 1;
    pub const INIT: usize = 2;
    pub const START: usize = 3;
    pub const TEST: usize = 5;
    pub const STEP_E: usize = 6;
    pub const STEP_NE: usize = 8;
    pub const PLOT: usize = 9;
}

fn compass(dx: i64, dy: i64) -> &'static str {
    match (dx.signum(), dy.signum()) {
        (1, 0) => "E",
        (1, 1) => "NE",
        (0, 1) => "N",
        (-1, 1) => "NW",
        (-1, 0) => "W",
        (-1, -1) => "SW",
        (0, -1) => "S",
        (1, -1) => "SE",
        _ => "·",
    }
}

fn tick(b: bool) -> &'static str {
    if b { "✓" } else { "✗" }
}

fn half(v: i64) -> Value {
    // v + ½, exact (always a terminating decimal).
    Value::exact(
        crate::rational::Rational::new(2 * i128::from(v) + 1, 2)
            .unwrap_or(crate::rational::Rational::ZERO),
    )
}

/// Rasterises the line and traces every step.
pub fn bresenham(input: &BresenhamInput) -> Result<Bresenham, BresenhamError> {
    let [x0, y0] = input.from;
    let [x1, y1] = input.to;
    for c in [x0, y0, x1, y1] {
        // Not `c.abs()`: it overflows for i64::MIN.
        if !(-MAX_COORD..=MAX_COORD).contains(&c) {
            return Err(BresenhamError::OutOfRange(c));
        }
    }
    let (dx, dy) = (x1 - x0, y1 - y0);
    let count = dx.abs().max(dy.abs()) + 1;
    if count > MAX_PIXELS {
        return Err(BresenhamError::TooLong(count));
    }

    // Reduction to 0 ≤ Dy ≤ Dx.
    let swap_xy = dy.abs() > dx.abs();
    let (mut a0, mut b0, mut a1, mut b1) = if swap_xy {
        (y0, x0, y1, x1)
    } else {
        (x0, y0, x1, y1)
    };
    let reversed = a1 < a0;
    if reversed {
        std::mem::swap(&mut a0, &mut a1);
        std::mem::swap(&mut b0, &mut b1);
    }
    let mirror = b1 < b0;
    let (u0, v0, u1, v1) = if mirror {
        (a0, -b0, a1, -b1)
    } else {
        (a0, b0, a1, b1)
    };
    let red = Reduction {
        swap_xy,
        reversed,
        mirror,
    };

    let big_dx = u1 - u0;
    let big_dy = v1 - v0;
    let inc_e = 2 * big_dy;
    let inc_ne = 2 * (big_dy - big_dx);
    let mut d = 2 * big_dy - big_dx;

    let show_reduced = !red.is_identity();
    let mut columns: Vec<(&str, &str)> = vec![("i", "i"), ("x", "x"), ("y", "y")];
    if show_reduced {
        columns.extend([("u", "bresenham.col.u"), ("v", "bresenham.col.v")]);
    }
    columns.extend([
        ("m", "bresenham.col.m"),
        ("d", "bresenham.col.d"),
        ("decision", "bresenham.col.decision"),
        ("move", "bresenham.col.move"),
        ("d_next", "bresenham.col.d_next"),
    ]);
    let table = Table::new("trace", "bresenham.table", &columns);
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut trace = Trace::new("bresenham", "bresenham.title", input_json, table);
    trace.pseudocode = (0..10).map(|i| format!("bresenham.code.{i}")).collect();

    let mut frames = Vec::new();
    let mut plot_order = Vec::with_capacity(count as usize);

    // Step: reduction.
    let reduce_msg = if red.is_identity() {
        Message::new("bresenham.msg.no_reduction")
    } else {
        Message::new("bresenham.msg.reduction")
            .arg("swap", if swap_xy { "✓" } else { "✗" })
            .arg("reversed", if reversed { "✓" } else { "✗" })
            .arg("mirror", if mirror { "✓" } else { "✗" })
    };
    trace.push(
        Step::new(
            line::REDUCE,
            reduce_msg
                .arg("from", Value::tuple([u0, v0]))
                .arg("to", Value::tuple([u1, v1])),
        )
        .var("Δx", dx)
        .var("Δy", dy)
        .var("x↔y", tick(swap_xy))
        .var("P₀↔P₁", tick(reversed))
        .var("y↦−y", tick(mirror))
        .var("(u_0, v_0)", Value::tuple([u0, v0]))
        .var("(u_1, v_1)", Value::tuple([u1, v1])),
    );
    frames.push(Frame {
        plotted: 0,
        midpoint: None,
        candidates: None,
        chosen: None,
    });
    trace.push(
        Step::new(
            line::DELTAS,
            Message::new("bresenham.msg.deltas")
                .arg("dx", big_dx)
                .arg("dy", big_dy),
        )
        .var("Dx", big_dx)
        .var("Dy", big_dy),
    );
    frames.push(Frame {
        plotted: 0,
        midpoint: None,
        candidates: None,
        chosen: None,
    });
    trace.push(
        Step::new(
            line::INIT,
            Message::new("bresenham.msg.init")
                .arg("dx", big_dx)
                .arg("dy", big_dy)
                .arg("d", d)
                .arg("inc_e", inc_e)
                .arg("inc_ne", inc_ne),
        )
        .var("Dx", big_dx)
        .var("Dy", big_dy)
        .var("d", d)
        .var("inc_E", inc_e)
        .var("inc_NE", inc_ne),
    );
    frames.push(Frame {
        plotted: 0,
        midpoint: None,
        candidates: None,
        chosen: None,
    });

    let (mut u, mut v) = (u0, v0);
    let mut ties = 0usize;
    let mut i = 0usize;
    plot_order.push(red.to_original_int(u, v));
    let mut step_of_row = trace.push(
        Step::new(
            line::START,
            Message::new("bresenham.msg.start").arg("p", Value::tuple(red.to_original_int(u, v))),
        )
        .var("u", u)
        .var("v", v)
        .var("d", d)
        .row(0),
    );
    frames.push(Frame {
        plotted: 1,
        midpoint: None,
        candidates: None,
        chosen: None,
    });

    let mut rows: Vec<Vec<Value>> = Vec::new();
    let mut row_steps: Vec<usize> = Vec::new();
    while u < u1 {
        let m = red.to_original(u as f64 + 1.0, v as f64 + 0.5);
        let cand_e = red.to_original_int(u + 1, v);
        let cand_ne = red.to_original_int(u + 1, v + 1);
        let go_e = match input.ties {
            Ties::Ne => d < 0,
            Ties::E => d <= 0,
        };
        if d == 0 {
            ties += 1;
        }
        let test_key = match (d.signum(), go_e) {
            (0, true) => "bresenham.msg.test_tie_e",
            (0, false) => "bresenham.msg.test_tie_ne",
            (-1, _) => "bresenham.msg.test_e",
            _ => "bresenham.msg.test_ne",
        };
        let m_reduced = Value::List(vec![Value::Int(u + 1), half(v)]);
        trace.push(
            Step::new(
                line::TEST,
                Message::new(test_key)
                    .arg("d", d)
                    .arg("m", m_reduced.clone()),
            )
            .var("u", u)
            .var("v", v)
            .var("M", m_reduced.clone())
            .var("d", d)
            .row(i),
        );
        frames.push(Frame {
            plotted: i + 1,
            midpoint: Some(m),
            candidates: Some([cand_e, cand_ne]),
            chosen: None,
        });
        let d_before = d;
        let (next_u, next_v) = if go_e { (u + 1, v) } else { (u + 1, v + 1) };
        d += if go_e { inc_e } else { inc_ne };
        let here = red.to_original_int(u, v);
        let there = red.to_original_int(next_u, next_v);
        let mv = compass(there[0] - here[0], there[1] - here[1]);
        let (line_no, key, inc) = if go_e {
            (line::STEP_E, "bresenham.msg.step_e", inc_e)
        } else {
            (line::STEP_NE, "bresenham.msg.step_ne", inc_ne)
        };
        trace.push(
            Step::new(
                line_no,
                Message::new(key)
                    .arg("d", d_before)
                    .arg("inc", inc)
                    .arg("d_next", d)
                    .arg("move", mv),
            )
            .var("u", next_u)
            .var("v", next_v)
            .var("d", d)
            .row(i),
        );
        frames.push(Frame {
            plotted: i + 1,
            midpoint: Some(m),
            candidates: Some([cand_e, cand_ne]),
            chosen: Some(usize::from(!go_e)),
        });
        // Row i is complete: pixel i with the test that chose pixel i + 1.
        let mut cells = vec![Value::from(i), Value::from(here[0]), Value::from(here[1])];
        if show_reduced {
            cells.extend([Value::from(u), Value::from(v)]);
        }
        cells.extend([
            m_reduced,
            Value::from(d_before),
            Value::from(if go_e { "E" } else { "NE" }),
            Value::from(mv),
            Value::from(d),
        ]);
        rows.push(cells);
        row_steps.push(step_of_row);

        u = next_u;
        v = next_v;
        i += 1;
        plot_order.push(there);
        step_of_row = trace.push(
            Step::new(
                line::PLOT,
                Message::new("bresenham.msg.plot").arg("p", Value::tuple(there)),
            )
            .var("u", u)
            .var("v", v)
            .var("d", d)
            .row(i),
        );
        frames.push(Frame {
            plotted: i + 1,
            midpoint: None,
            candidates: None,
            chosen: None,
        });
    }
    // The last pixel has no test.
    let last = red.to_original_int(u, v);
    let mut cells = vec![Value::from(i), Value::from(last[0]), Value::from(last[1])];
    if show_reduced {
        cells.extend([Value::from(u), Value::from(v)]);
    }
    cells.extend([
        Value::None,
        Value::None,
        Value::None,
        Value::None,
        Value::None,
    ]);
    rows.push(cells);
    row_steps.push(step_of_row);
    for (cells, step) in rows.into_iter().zip(row_steps) {
        trace.table.push(Some(step), cells);
    }

    let mut pixels = plot_order.clone();
    if reversed {
        pixels.reverse();
    }
    trace.summary.push(
        Message::new("bresenham.sum.pixels")
            .arg("n", pixels.len())
            .arg("from", Value::tuple(input.from))
            .arg("to", Value::tuple(input.to)),
    );
    if reversed {
        trace.summary.push(Message::new("bresenham.sum.reversed"));
    }
    if ties > 0 {
        trace.summary.push(
            Message::new(match input.ties {
                Ties::Ne => "bresenham.sum.ties_ne",
                Ties::E => "bresenham.sum.ties_e",
            })
            .arg("n", ties),
        );
    }
    trace.result = serde_json::json!({
        "pixels": pixels,
        "count": pixels.len(),
        "reduction": red,
        "dx": big_dx,
        "dy": big_dy,
        "ties": ties,
    });
    for (step, frame) in trace.steps.iter_mut().zip(&frames) {
        step.data.insert("plotted".into(), frame.plotted.into());
        if let Some(m) = frame.midpoint {
            step.data.insert("midpoint".into(), serde_json::json!(m));
        }
    }
    Ok(Bresenham {
        trace,
        plot_order,
        pixels,
        reduction: red,
        frames,
    })
}

/// Bresenham's pixels without a trace (for previews and large lines). The same input checks as
/// [`bresenham`]: coordinates within ±[`MAX_COORD`], at most [`MAX_PIXELS`] pixels.
pub fn line_pixels(
    from: [i64; 2],
    to: [i64; 2],
    ties: Ties,
) -> Result<Vec<[i64; 2]>, BresenhamError> {
    for c in [from[0], from[1], to[0], to[1]] {
        if !(-MAX_COORD..=MAX_COORD).contains(&c) {
            return Err(BresenhamError::OutOfRange(c));
        }
    }
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let count = dx.abs().max(dy.abs()) + 1;
    if count > MAX_PIXELS {
        return Err(BresenhamError::TooLong(count));
    }
    let swap_xy = dy.abs() > dx.abs();
    let (mut a0, mut b0, mut a1, mut b1) = if swap_xy {
        (from[1], from[0], to[1], to[0])
    } else {
        (from[0], from[1], to[0], to[1])
    };
    let reversed = a1 < a0;
    if reversed {
        std::mem::swap(&mut a0, &mut a1);
        std::mem::swap(&mut b0, &mut b1);
    }
    let step = if b1 < b0 { -1 } else { 1 };
    let (ddx, ddy) = (a1 - a0, (b1 - b0).abs());
    let mut d = 2 * ddy - ddx;
    let (mut a, mut b) = (a0, b0);
    let mut out = Vec::with_capacity((ddx + 1) as usize);
    loop {
        out.push(if swap_xy { [b, a] } else { [a, b] });
        if a >= a1 {
            break;
        }
        let go_e = match ties {
            Ties::Ne => d < 0,
            Ties::E => d <= 0,
        };
        a += 1;
        if go_e {
            d += 2 * ddy;
        } else {
            b += step;
            d += 2 * (ddy - ddx);
        }
    }
    if reversed {
        out.reverse();
    }
    Ok(out)
}

/// Named example inputs, including the edge cases of the lesson: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, BresenhamInput)> {
    let p = |key, from, to| {
        (
            key,
            BresenhamInput {
                from,
                to,
                ties: Ties::Ne,
            },
        )
    };
    vec![
        p("bresenham.preset.exam", [1, 1], [11, 5]),
        p("bresenham.preset.gentle", [0, 0], [8, 3]),
        p("bresenham.preset.ties", [0, 0], [6, 3]),
        p("bresenham.preset.horizontal", [1, 3], [10, 3]),
        p("bresenham.preset.vertical", [4, 0], [4, 8]),
        p("bresenham.preset.diagonal", [0, 0], [7, 7]),
        p("bresenham.preset.point", [3, 3], [3, 3]),
        p("bresenham.preset.steep", [2, 1], [5, 10]),
        p("bresenham.preset.negative", [0, 6], [9, 1]),
        p("bresenham.preset.reversed", [11, 5], [1, 1]),
        p("bresenham.preset.steep_negative", [3, 9], [1, 0]),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "bresenham.err.out_of_range",
        "coordinate {c} is outside the range ±{max}",
        "die Koordinate {c} liegt außerhalb des Bereichs ±{max}",
    ),
    e(
        "bresenham.err.too_long",
        "the line has {n} pixels; a trace holds at most {max}",
        "die Linie hat {n} Pixel; eine Tabelle fasst höchstens {max}",
    ),
    e(
        "bresenham.title",
        "Line rasterisation (midpoint / Bresenham)",
        "Linienrasterung (Mittelpunkt / Bresenham)",
    ),
    e("bresenham.table", "Trace table", "Tabelle"),
    e(
        "bresenham.preset.exam",
        "Exam line (1, 1) → (11, 5)",
        "Klausurlinie (1, 1) → (11, 5)",
    ),
    e(
        "bresenham.preset.gentle",
        "Gentle slope (0, 0) → (8, 3)",
        "Flache Steigung (0, 0) → (8, 3)",
    ),
    e(
        "bresenham.preset.ties",
        "Slope ½ with ties (0, 0) → (6, 3)",
        "Steigung ½ mit Grenzfall (0, 0) → (6, 3)",
    ),
    e("bresenham.preset.horizontal", "Horizontal", "Waagerecht"),
    e("bresenham.preset.vertical", "Vertical", "Senkrecht"),
    e("bresenham.preset.diagonal", "45°", "45°"),
    e(
        "bresenham.preset.point",
        "A single point",
        "Ein einzelner Punkt",
    ),
    e(
        "bresenham.preset.steep",
        "Steep (|Dy| > |Dx|)",
        "Steil (|Dy| > |Dx|)",
    ),
    e(
        "bresenham.preset.negative",
        "Negative slope",
        "Negative Steigung",
    ),
    e(
        "bresenham.preset.reversed",
        "Reversed direction (11, 5) → (1, 1)",
        "Umgekehrte Richtung (11, 5) → (1, 1)",
    ),
    e(
        "bresenham.preset.steep_negative",
        "Steep, negative, reversed",
        "Steil, negativ, umgekehrt",
    ),
    e("bresenham.col.u", "u (reduced)", "u (reduziert)"),
    e("bresenham.col.v", "v (reduced)", "v (reduziert)"),
    e("bresenham.col.m", "M", "M"),
    e("bresenham.col.d", "d", "d"),
    e("bresenham.col.decision", "choice", "Wahl"),
    e(
        "bresenham.col.decision.hint",
        "The next pixel of the reduced line, chosen by the sign of d: E = (u + 1, v) or NE = (u + 1, v + 1).",
        "Das nächste Pixel der reduzierten Linie, nach dem Vorzeichen von d gewählt: E = (u + 1, v) oder NE = (u + 1, v + 1).",
    ),
    e("bresenham.col.move", "step", "Schritt"),
    e(
        "bresenham.col.move.hint",
        "The same step in the original coordinates (x, y), as a compass direction: the reduction (swap, reversal, mirror) undone.",
        "Derselbe Schritt in den ursprünglichen Koordinaten (x, y) als Himmelsrichtung: die Reduktion (Tausch, Umkehr, Spiegelung) rückgängig gemacht.",
    ),
    e("bresenham.col.d_next", "d new", "d neu"),
    e(
        "bresenham.code.0",
        "reduce (x, y) to (u, v) with 0 ≤ Dy ≤ Dx (swap x/y, swap ends, mirror y)",
        "(x, y) auf (u, v) mit 0 ≤ Dy ≤ Dx zurückführen (x/y tauschen, Enden tauschen, y spiegeln)",
    ),
    e(
        "bresenham.code.1",
        "Dx ← u_1 − u_0;  Dy ← v_1 − v_0",
        "Dx ← u_1 − u_0;  Dy ← v_1 − v_0",
    ),
    e(
        "bresenham.code.2",
        "d ← 2·Dy − Dx;  inc_E ← 2·Dy;  inc_NE ← 2·(Dy − Dx)",
        "d ← 2·Dy − Dx;  inc_E ← 2·Dy;  inc_NE ← 2·(Dy − Dx)",
    ),
    e(
        "bresenham.code.3",
        "u ← u_0;  v ← v_0;  plot(u, v)",
        "u ← u_0;  v ← v_0;  setze(u, v)",
    ),
    e("bresenham.code.4", "while u < u_1:", "solange u < u_1:"),
    e(
        "bresenham.code.5",
        "    if d < 0:    // M = (u+1, v+½) above the line",
        "    falls d < 0:    // M = (u+1, v+½) über der Linie",
    ),
    e(
        "bresenham.code.6",
        "        d ← d + inc_E;  u ← u + 1                (E)",
        "        d ← d + inc_E;  u ← u + 1                (E)",
    ),
    e("bresenham.code.7", "    else:", "    sonst:"),
    e(
        "bresenham.code.8",
        "        d ← d + inc_NE;  u ← u + 1;  v ← v + 1   (NE)",
        "        d ← d + inc_NE;  u ← u + 1;  v ← v + 1   (NE)",
    ),
    e(
        "bresenham.code.9",
        "    plot(u, v)    // as (x, y), mapped back to the original octant",
        "    setze(u, v)    // als (x, y), zurück in den ursprünglichen Oktanten",
    ),
    e(
        "bresenham.msg.no_reduction",
        "0 ≤ Dy ≤ Dx already holds: no reduction. Reduced line {from} → {to}.",
        "0 ≤ Dy ≤ Dx gilt schon: keine Zurückführung. Linie {from} → {to}.",
    ),
    e(
        "bresenham.msg.reduction",
        "Reduce: swap x/y {swap}, swap endpoints {reversed}, mirror y {mirror}. Reduced line {from} → {to}.",
        "Zurückführen: x/y tauschen {swap}, Endpunkte tauschen {reversed}, y spiegeln {mirror}. Reduzierte Linie {from} → {to}.",
    ),
    e(
        "bresenham.msg.deltas",
        "Dx = {dx}, Dy = {dy}.",
        "Dx = {dx}, Dy = {dy}.",
    ),
    e(
        "bresenham.msg.init",
        "Start value d = 2·{dy} − {dx} = {d}; inc_E = {inc_e}, inc_NE = {inc_ne}.",
        "Startwert d = 2·{dy} − {dx} = {d}; inc_E = {inc_e}, inc_NE = {inc_ne}.",
    ),
    e(
        "bresenham.msg.start",
        "Plot the first endpoint {p}.",
        "Ersten Endpunkt {p} setzen.",
    ),
    e(
        "bresenham.msg.test_e",
        "Test the midpoint M = {m}: d = {d} < 0, M lies above the line, so E is closer.",
        "Mittelpunkt M = {m} testen: d = {d} < 0, M liegt über der Linie, also ist E näher.",
    ),
    e(
        "bresenham.msg.test_ne",
        "Test the midpoint M = {m}: d = {d} > 0, M lies below the line, so NE is closer.",
        "Mittelpunkt M = {m} testen: d = {d} > 0, M liegt unter der Linie, also ist NE näher.",
    ),
    e(
        "bresenham.msg.test_tie_ne",
        "Test the midpoint M = {m}: d = 0, M lies exactly on the line; the tie rule chooses NE.",
        "Mittelpunkt M = {m} testen: d = 0, M liegt genau auf der Linie; die Regel für den Grenzfall wählt NE.",
    ),
    e(
        "bresenham.msg.test_tie_e",
        "Test the midpoint M = {m}: d = 0, M lies exactly on the line; the tie rule chooses E.",
        "Mittelpunkt M = {m} testen: d = 0, M liegt genau auf der Linie; die Regel für den Grenzfall wählt E.",
    ),
    e(
        "bresenham.msg.step_e",
        "E: d = {d} + {inc} = {d_next}; x grows by 1 (in the picture: {move}).",
        "E: d = {d} + {inc} = {d_next}; x wächst um 1 (im Bild: {move}).",
    ),
    e(
        "bresenham.msg.step_ne",
        "NE: d = {d} + ({inc}) = {d_next}; x and y grow by 1 (in the picture: {move}).",
        "NE: d = {d} + ({inc}) = {d_next}; x und y wachsen um 1 (im Bild: {move}).",
    ),
    e("bresenham.msg.plot", "Plot {p}.", "Pixel {p} setzen."),
    e(
        "bresenham.sum.pixels",
        "{n} pixels from {from} to {to}.",
        "{n} Pixel von {from} bis {to}.",
    ),
    e(
        "bresenham.sum.reversed",
        "The driving coordinate decreases: the algorithm runs from the other end; the same pixels, listed from the start point.",
        "Die führende Koordinate fällt: der Algorithmus läuft vom anderen Ende; dieselben Pixel, ab dem Startpunkt aufgelistet.",
    ),
    e(
        "bresenham.sum.ties_ne",
        "Ties (d = 0): {n}, each went NE.",
        "{n}-mal Grenzfall (d = 0), jeweils NE gewählt.",
    ),
    e(
        "bresenham.sum.ties_e",
        "Ties (d = 0): {n}, each went E.",
        "{n}-mal Grenzfall (d = 0), jeweils E gewählt.",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn run(from: [i64; 2], to: [i64; 2], ties: Ties) -> Bresenham {
        bresenham(&BresenhamInput { from, to, ties }).unwrap()
    }

    /// Worked by hand: (0,0) → (8,3), Dx = 8, Dy = 3, d0 = −2, `inc_E` = 6, `inc_NE` = −10.
    #[test]
    fn hand_worked_table() {
        let b = run([0, 0], [8, 3], Ties::Ne);
        assert_eq!(
            b.pixels,
            vec![
                [0, 0],
                [1, 0],
                [2, 1],
                [3, 1],
                [4, 2],
                [5, 2],
                [6, 2],
                [7, 3],
                [8, 3]
            ]
        );
        let d: Vec<Value> = b
            .trace
            .table
            .rows
            .iter()
            .map(|r| r.cells[4].clone())
            .collect();
        let expect: Vec<Value> = [-2, 4, -6, 0, -10, -4, 2, -8]
            .into_iter()
            .map(Value::Int)
            .chain([Value::None])
            .collect();
        assert_eq!(d, expect);
        let choice: Vec<String> = b
            .trace
            .table
            .rows
            .iter()
            .map(|r| r.cells[5].to_string())
            .collect();
        assert_eq!(choice, ["E", "NE", "E", "NE", "E", "E", "NE", "E", "—"]);
        // The tie at x = 3 goes E under the other rule, changing the rest of the line.
        let e = run([0, 0], [8, 3], Ties::E);
        assert_eq!(
            e.pixels,
            vec![
                [0, 0],
                [1, 0],
                [2, 1],
                [3, 1],
                [4, 1],
                [5, 2],
                [6, 2],
                [7, 3],
                [8, 3]
            ]
        );
    }

    #[test]
    fn single_point() {
        let b = run([4, -2], [4, -2], Ties::Ne);
        assert_eq!(b.pixels, vec![[4, -2]]);
        assert_eq!(b.trace.table.rows.len(), 1);
    }

    #[test]
    fn steep_negative_reversed() {
        let b = run([1, 9], [3, 1], Ties::Ne);
        assert!(b.reduction.swap_xy && b.reduction.reversed && b.reduction.mirror);
        assert_eq!(b.pixels.first(), Some(&[1, 9]));
        assert_eq!(b.pixels.last(), Some(&[3, 1]));
        assert_eq!(b.pixels.len(), 9);
    }

    #[test]
    fn fast_path_matches_traced() {
        for (from, to) in [
            ([0, 0], [8, 3]),
            ([3, 9], [1, 1]),
            ([-5, 2], [7, -9]),
            ([0, 0], [0, 0]),
            ([2, 2], [-6, 2]),
        ] {
            for ties in [Ties::Ne, Ties::E] {
                assert_eq!(
                    line_pixels(from, to, ties).expect("in range"),
                    run(from, to, ties).pixels
                );
            }
        }
    }

    #[test]
    fn rejects_out_of_range() {
        let r = bresenham(&BresenhamInput {
            from: [0, 0],
            to: [MAX_COORD + 1, 0],
            ties: Ties::Ne,
        });
        assert_eq!(r.unwrap_err(), BresenhamError::OutOfRange(MAX_COORD + 1));
        let r = bresenham(&BresenhamInput {
            from: [-MAX_COORD, 0],
            to: [MAX_COORD, 0],
            ties: Ties::Ne,
        });
        assert!(matches!(r, Err(BresenhamError::TooLong(_))));
        // The untraced version checks the same: no overflow for i64 extremes.
        assert_eq!(
            line_pixels([0, 0], [i64::MIN, i64::MAX], Ties::Ne),
            Err(BresenhamError::OutOfRange(i64::MIN))
        );
        assert!(matches!(
            line_pixels([-MAX_COORD, 0], [MAX_COORD, 0], Ties::E),
            Err(BresenhamError::TooLong(_))
        ));
    }
}
