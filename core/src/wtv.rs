//! Window-to-viewport mapping, computed exactly.
//!
//! `q_x = x^V_min + (x^V_max − x^V_min)/(x^W_max − x^W_min) · (p_x − x^W_min)`, likewise for y;
//! as a homogeneous 3×3 matrix `T(V_min) · S(s_x, s_y) · T(−W_min)`. With the raster y axis
//! pointing down, y is measured from the window's top: `q_y = y^V_min + s_y·(y^W_max − p_y)`.
//! The letterboxed variant uses one scale `s = min(s_x, s_y)` and centres the image, so the
//! aspect ratio is kept.
//!
//! Inputs are exact decimals ([`Rational`]); every value of the trace is exact.

use crate::i18n::{Entry, Message, e};
use crate::rational::{Rational, RationalError};
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// Direction of the raster y axis in the viewport.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum YAxis {
    /// y grows upwards, as in mathematics.
    #[default]
    Up,
    /// y grows downwards, as on a screen.
    Down,
}

/// The input of one mapping.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WtvInput {
    /// Window `x_min, y_min, x_max, y_max` in world coordinates.
    pub window: [Rational; 4],
    /// Viewport `x_min, y_min, x_max, y_max` in device coordinates.
    pub viewport: [Rational; 4],
    /// The points to map.
    pub points: Vec<[Rational; 2]>,
    /// Raster y direction.
    #[serde(default)]
    pub y_axis: YAxis,
    /// Keep the aspect ratio with one scale and centre the picture.
    #[serde(default)]
    pub letterbox: bool,
}

impl Default for WtvInput {
    fn default() -> Self {
        let r = |n| Rational::int(n);
        Self {
            window: [r(-1), r(-1), r(3), r(2)],
            viewport: [r(0), r(0), r(400), r(300)],
            points: vec![
                [r(0), r(0)],
                [r(2), Rational::new(3, 2).unwrap_or(Rational::ONE)],
                [r(-1), r(2)],
            ],
            y_axis: YAxis::Up,
            letterbox: false,
        }
    }
}

/// Why a mapping is impossible.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum WtvError {
    /// A rectangle with `min ≥ max` on an axis.
    #[error("{what}: {axis}_max ({max}) must be greater than {axis}_min ({min})")]
    Degenerate {
        /// `window` or `viewport`.
        what: &'static str,
        /// `x` or `y`.
        axis: &'static str,
        /// The minimum given.
        min: String,
        /// The maximum given.
        max: String,
    },
    /// Exact arithmetic failed.
    #[error(transparent)]
    Arithmetic(#[from] RationalError),
    /// Too many points.
    #[error("at most {MAX_POINTS} points can be mapped at once")]
    TooManyPoints,
}

impl crate::Explain for WtvError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        match self {
            WtvError::Degenerate {
                what,
                axis,
                min,
                max,
            } => Message::new(if *what == "viewport" {
                "wtv.err.degenerate.viewport"
            } else {
                "wtv.err.degenerate.window"
            })
            .arg("axis", *axis)
            .arg("min", min.as_str())
            .arg("max", max.as_str()),
            WtvError::Arithmetic(RationalError::DivisionByZero) => {
                Message::new("wtv.err.division_by_zero")
            }
            WtvError::Arithmetic(RationalError::ExponentOutOfRange(text)) => {
                Message::new("wtv.err.exponent")
                    .arg("text", text.as_str())
                    .arg("max", i64::from(crate::rational::MAX_EXPONENT))
            }
            WtvError::Arithmetic(RationalError::Parse(text)) => {
                Message::new("wtv.err.parse").arg("text", text.as_str())
            }
            WtvError::TooManyPoints => {
                Message::new("wtv.err.too_many_points").arg("max", MAX_POINTS)
            }
        }
    }
}

/// The most points of one run.
pub const MAX_POINTS: usize = 1000;

/// A traced mapping.
#[derive(Debug, Clone, PartialEq)]
pub struct Wtv {
    /// The trace.
    pub trace: Trace,
    /// The images of the points, in input order.
    pub images: Vec<[Rational; 2]>,
    /// `viewport_from_window` as a homogeneous 3×3 matrix (row-major).
    pub viewport_from_window: [[Rational; 3]; 3],
    /// The scale factors used (equal when letterboxed).
    pub scale: [Rational; 2],
    /// The scale factors of the plain mapping, before letterboxing.
    pub plain_scale: [Rational; 2],
    /// The rectangle the window fills in the viewport (`x_min, y_min, x_max, y_max`).
    pub image_rect: [Rational; 4],
    /// True when the aspect ratios of window and viewport are equal.
    pub aspect_equal: bool,
}

fn check_rect(what: &'static str, r: &[Rational; 4]) -> Result<(), WtvError> {
    for (axis, lo, hi) in [
        ("x", r[0].clone(), r[2].clone()),
        ("y", r[1].clone(), r[3].clone()),
    ] {
        if lo >= hi {
            return Err(WtvError::Degenerate {
                what,
                axis,
                min: lo.to_string(),
                max: hi.to_string(),
            });
        }
    }
    Ok(())
}

fn ex(r: Rational) -> Value {
    Value::exact(r)
}

/// A value written after a minus sign: negative numbers in parentheses, `3 − (−1)`.
fn sub(r: Rational) -> Value {
    if r < Rational::ZERO {
        Value::Text(format!("({})", ex(r)))
    } else {
        ex(r)
    }
}

/// Maps the points and traces every step.
pub fn wtv(input: &WtvInput) -> Result<Wtv, WtvError> {
    check_rect("window", &input.window)?;
    check_rect("viewport", &input.viewport)?;
    if input.points.len() > MAX_POINTS {
        return Err(WtvError::TooManyPoints);
    }
    let [wx0, wy0, wx1, wy1] = &input.window;
    let [vx0, vy0, vx1, vy1] = &input.viewport;
    let wdx = wx1.checked_sub(wx0)?;
    let wdy = wy1.checked_sub(wy0)?;
    let vdx = vx1.checked_sub(vx0)?;
    let vdy = vy1.checked_sub(vy0)?;
    let sx0 = vdx.checked_div(&wdx)?;
    let sy0 = vdy.checked_div(&wdy)?;
    let aspect_w = wdx.checked_div(&wdy)?;
    let aspect_v = vdx.checked_div(&vdy)?;
    let aspect_equal = aspect_w == aspect_v;
    let (sx, sy, ox, oy) = if input.letterbox {
        let s = sx0.clone().min(sy0.clone());
        let two = Rational::int(2);
        let ox = vdx.checked_sub(s.checked_mul(&wdx)?)?.checked_div(&two)?;
        let oy = vdy.checked_sub(s.checked_mul(&wdy)?)?.checked_div(two)?;
        (s.clone(), s, ox, oy)
    } else {
        (sx0.clone(), sy0.clone(), Rational::ZERO, Rational::ZERO)
    };
    let down = input.y_axis == YAxis::Down;
    // q = t + S·p with t from the fixed points of each axis.
    let tx = vx0.checked_add(&ox)?.checked_sub(sx.checked_mul(wx0)?)?;
    let (myy, ty) = if down {
        (
            -sy.clone(),
            vy0.checked_add(&oy)?.checked_add(sy.checked_mul(wy1)?)?,
        )
    } else {
        (
            sy.clone(),
            vy0.checked_add(&oy)?.checked_sub(sy.checked_mul(wy0)?)?,
        )
    };
    let z = Rational::ZERO;
    let m = [
        [sx.clone(), z.clone(), tx.clone()],
        [z.clone(), myy.clone(), ty.clone()],
        [z.clone(), z, Rational::ONE],
    ];
    let image_rect = [
        vx0.checked_add(&ox)?,
        vy0.checked_add(&oy)?,
        vx0.checked_add(&ox)?.checked_add(sx.checked_mul(&wdx)?)?,
        vy0.checked_add(&oy)?.checked_add(sy.checked_mul(&wdy)?)?,
    ];

    let table = Table::new(
        "trace",
        "wtv.table",
        &[
            ("i", "i"),
            ("px", "p_x"),
            ("py", "p_y"),
            ("qx", "q_x"),
            ("qy", "q_y"),
            ("inside", "wtv.col.inside"),
        ],
    );
    let input_json = serde_json::json!({
        "window": input.window.each_ref().map(Rational::to_f64),
        "viewport": input.viewport.each_ref().map(Rational::to_f64),
        "points": input.points.iter().map(|p| p.each_ref().map(Rational::to_f64)).collect::<Vec<_>>(),
        "y_axis": input.y_axis,
        "letterbox": input.letterbox,
    });
    let mut trace = Trace::new("wtv", "wtv.title", input_json, table);
    trace.pseudocode = (0..6).map(|i| format!("wtv.code.{i}")).collect();

    trace.push(
        Step::new(
            0,
            Message::new("wtv.msg.deltas")
                .arg("wdx", ex(wdx.clone()))
                .arg("wdy", ex(wdy.clone()))
                .arg("vdx", ex(vdx.clone()))
                .arg("vdy", ex(vdy.clone())),
        )
        .var("Δx_W", ex(wdx.clone()))
        .var("Δy_W", ex(wdy.clone()))
        .var("Δx_V", ex(vdx.clone()))
        .var("Δy_V", ex(vdy.clone())),
    );
    trace.push(
        Step::new(
            1,
            Message::new("wtv.msg.scale")
                .arg("vdx", ex(vdx))
                .arg("wdx", ex(wdx))
                .arg("sx", ex(sx0.clone()))
                .arg("vdy", ex(vdy))
                .arg("wdy", ex(wdy))
                .arg("sy", ex(sy0.clone())),
        )
        .var("s_x", ex(sx0.clone()))
        .var("s_y", ex(sy0.clone())),
    );
    let aspect_msg = if aspect_equal {
        Message::new("wtv.msg.aspect_equal")
            .arg("aw", ex(aspect_w.clone()))
            .arg("av", ex(aspect_v.clone()))
    } else {
        Message::new("wtv.msg.aspect_differs")
            .arg("aw", ex(aspect_w.clone()))
            .arg("av", ex(aspect_v.clone()))
            .arg("ratio", ex(sx0.checked_div(&sy0)?))
    };
    trace.push(
        Step::new(2, aspect_msg)
            .var("Δx_W/Δy_W", ex(aspect_w))
            .var("Δx_V/Δy_V", ex(aspect_v))
            .var("s_x/s_y", ex(sx0.checked_div(&sy0)?)),
    );
    if input.letterbox {
        trace.push(
            Step::new(
                3,
                Message::new("wtv.msg.letterbox")
                    .arg("s", ex(sx.clone()))
                    .arg("ox", ex(ox.clone()))
                    .arg("oy", ex(oy.clone())),
            )
            .var("s", ex(sx.clone()))
            .var("o_x", ex(ox.clone()))
            .var("o_y", ex(oy.clone())),
        );
    }
    let mut matrix = Table::new(
        "matrix",
        "wtv.matrix",
        &[("c0", "·"), ("c1", "·"), ("c2", "·")],
    );
    for row in &m {
        matrix.push(None, row.iter().map(|r| ex(r.clone())).collect());
    }
    let mut mstep = Step::new(
        4,
        Message::new(if down {
            "wtv.msg.matrix_down"
        } else {
            "wtv.msg.matrix"
        })
        .arg("sx", ex(sx.clone()))
        .arg("sy", ex(sy.clone()))
        .arg("tx", ex(tx.clone()))
        .arg("ty", ex(ty.clone())),
    )
    .var("s_x", ex(sx.clone()))
    .var("s_y", ex(myy.clone()))
    .var("t_x", ex(tx.clone()))
    .var("t_y", ex(ty.clone()));
    mstep.tables.push(matrix.clone());
    trace.push(mstep);
    trace.tables.push(matrix);

    let mut images = Vec::with_capacity(input.points.len());
    let mut outside = Vec::new();
    for (i, p) in input.points.iter().enumerate() {
        let [px, py] = p;
        let qx = m[0][0].checked_mul(px)?.checked_add(&m[0][2])?;
        let qy = m[1][1].checked_mul(py)?.checked_add(&m[1][2])?;
        let inside = px >= wx0 && px <= wx1 && py >= wy0 && py <= wy1;
        if !inside {
            outside.push(i + 1);
        }
        let yref = if down { wy1 } else { wy0 };
        let key = if down {
            "wtv.msg.point_down"
        } else {
            "wtv.msg.point"
        };
        let step = Step::new(
            5,
            Message::new(key)
                .arg("i", i + 1)
                .arg("px", ex(px.clone()))
                .arg("py", ex(py.clone()))
                .arg("vx", ex(vx0.checked_add(&ox)?))
                .arg("vy", ex(vy0.checked_add(&oy)?))
                .arg("sx", ex(sx.clone()))
                .arg("sy", ex(sy.clone()))
                .arg("wx", sub(wx0.clone()))
                .arg(
                    "wy",
                    if down {
                        ex(yref.clone())
                    } else {
                        sub(yref.clone())
                    },
                )
                .arg("py_sub", sub(py.clone()))
                .arg("qx", ex(qx.clone()))
                .arg("qy", ex(qy.clone())),
        )
        .var("P", Value::tuple([ex(px.clone()), ex(py.clone())]))
        .var("Q", Value::tuple([ex(qx.clone()), ex(qy.clone())]))
        .row(i);
        let s = trace.push(step);
        trace.table.push(
            Some(s),
            vec![
                Value::from(i + 1),
                ex(px.clone()),
                ex(py.clone()),
                ex(qx.clone()),
                ex(qy.clone()),
                Value::from(if inside { "✓" } else { "✗" }),
            ],
        );
        images.push([qx, qy]);
    }

    trace.summary.push(
        Message::new("wtv.sum.matrix")
            .arg("sx", ex(sx.clone()))
            .arg("sy", ex(myy.clone()))
            .arg("tx", ex(tx))
            .arg("ty", ex(ty)),
    );
    if !aspect_equal && !input.letterbox {
        trace
            .summary
            .push(Message::new("wtv.sum.distorted").arg("ratio", ex(sx0.checked_div(&sy0)?)));
    }
    if !outside.is_empty() {
        let list: Vec<String> = outside.iter().map(ToString::to_string).collect();
        trace
            .summary
            .push(Message::new("wtv.sum.outside").arg("list", list.join(", ")));
    }
    trace.result = serde_json::json!({
        "points": images.iter().map(|q| q.each_ref().map(Rational::to_f64)).collect::<Vec<_>>(),
        "points_exact": images.iter().map(|q| q.each_ref().map(ToString::to_string)).collect::<Vec<_>>(),
        "matrix": m.clone().map(|row| row.each_ref().map(Rational::to_f64)),
        "scale": [sx.to_f64(), myy.to_f64()],
        "aspect_equal": aspect_equal,
        "image_rect": image_rect.each_ref().map(Rational::to_f64),
    });
    for (i, step) in trace.steps.iter_mut().enumerate() {
        let _ = i;
        if let Some(row) = step.row {
            step.data.insert("point".into(), serde_json::json!(row));
        }
    }
    Ok(Wtv {
        trace,
        images,
        viewport_from_window: m,
        scale: [sx, sy],
        plain_scale: [sx0, sy0],
        image_rect,
        aspect_equal,
    })
}

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, WtvInput)> {
    let r = |s: &str| Rational::parse(s).unwrap_or(Rational::ZERO);
    let rect = |a: &str, b: &str, c: &str, d: &str| [r(a), r(b), r(c), r(d)];
    let pts = |v: &[(&str, &str)]| v.iter().map(|(x, y)| [r(x), r(y)]).collect::<Vec<_>>();
    let house = pts(&[("0", "0"), ("2", "0"), ("2", "1"), ("1", "2"), ("0", "1")]);
    vec![
        ("wtv.preset.equal", WtvInput::default()),
        (
            "wtv.preset.exam",
            WtvInput {
                window: rect("-1", "-1", "1", "1"),
                viewport: rect("0", "0", "640", "480"),
                points: pts(&[("0", "0"), ("0.5", "0.5"), ("-1", "1"), ("0.25", "-0.75")]),
                ..WtvInput::default()
            },
        ),
        (
            "wtv.preset.stretched",
            WtvInput {
                window: rect("-1", "-1", "3", "3"),
                viewport: rect("0", "0", "400", "200"),
                points: house.clone(),
                ..WtvInput::default()
            },
        ),
        (
            "wtv.preset.letterbox",
            WtvInput {
                window: rect("-1", "-1", "3", "3"),
                viewport: rect("0", "0", "400", "200"),
                points: house.clone(),
                letterbox: true,
                ..WtvInput::default()
            },
        ),
        (
            "wtv.preset.ydown",
            WtvInput {
                window: rect("0", "0", "4", "3"),
                viewport: rect("0", "0", "800", "600"),
                points: house,
                y_axis: YAxis::Down,
                ..WtvInput::default()
            },
        ),
        (
            "wtv.preset.thirds",
            WtvInput {
                window: rect("0", "0", "3", "3"),
                viewport: rect("0", "0", "100", "100"),
                points: pts(&[("1", "1"), ("2", "0.5")]),
                ..WtvInput::default()
            },
        ),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "wtv.err.degenerate.window",
        "window: {axis}_max ({max}) must be greater than {axis}_min ({min})",
        "Fenster: {axis}_max ({max}) muss größer als {axis}_min ({min}) sein",
    ),
    e(
        "wtv.err.degenerate.viewport",
        "viewport: {axis}_max ({max}) must be greater than {axis}_min ({min})",
        "Viewport: {axis}_max ({max}) muss größer als {axis}_min ({min}) sein",
    ),
    e(
        "wtv.err.division_by_zero",
        "division by zero",
        "Division durch null",
    ),
    e(
        "wtv.err.exponent",
        "the exponent of '{text}' is beyond ±{max}",
        "der Exponent von '{text}' liegt jenseits von ±{max}",
    ),
    e(
        "wtv.err.parse",
        "'{text}' is not a number",
        "'{text}' ist keine Zahl",
    ),
    e(
        "wtv.err.too_many_points",
        "at most {max} points can be mapped at once",
        "höchstens {max} Punkte lassen sich auf einmal abbilden",
    ),
    e(
        "wtv.title",
        "Window-to-viewport mapping",
        "Window-to-Viewport-Mapping",
    ),
    e("wtv.table", "Mapped points", "Abgebildete Punkte"),
    e(
        "wtv.matrix",
        "Matrix viewport_from_window",
        "Matrix (Fenster → Viewport)",
    ),
    e("wtv.col.inside", "in window", "im Fenster"),
    e(
        "wtv.preset.equal",
        "Equal aspect ratios",
        "Gleiche Seitenverhältnisse",
    ),
    e(
        "wtv.preset.exam",
        "NDC window onto 640×480",
        "NDC-Fenster auf 640×480",
    ),
    e(
        "wtv.preset.stretched",
        "Different aspect ratios: distortion",
        "Verschiedene Seitenverhältnisse: Verzerrung",
    ),
    e(
        "wtv.preset.letterbox",
        "Different aspect ratios, letterboxed",
        "Verschiedene Seitenverhältnisse, Letterbox",
    ),
    e(
        "wtv.preset.ydown",
        "Screen raster, y down",
        "Bildschirmraster, y nach unten",
    ),
    e(
        "wtv.preset.thirds",
        "Non-terminating fractions (thirds)",
        "Periodische Brüche (Drittel)",
    ),
    e(
        "wtv.code.0",
        "Δx_W ← x_max^W − x_min^W;  Δy_W ← y_max^W − y_min^W  (Δx_V, Δy_V likewise)",
        "Δx_W ← x_max^W − x_min^W;  Δy_W ← y_max^W − y_min^W  (Δx_V, Δy_V ebenso)",
    ),
    e(
        "wtv.code.1",
        "s_x ← Δx_V / Δx_W;  s_y ← Δy_V / Δy_W",
        "s_x ← Δx_V / Δx_W;  s_y ← Δy_V / Δy_W",
    ),
    e(
        "wtv.code.2",
        "compare the aspect ratios Δx_W/Δy_W and Δx_V/Δy_V",
        "Seitenverhältnisse Δx_W/Δy_W und Δx_V/Δy_V vergleichen",
    ),
    e(
        "wtv.code.3",
        "letterbox: s ← min(s_x, s_y); centre with offsets o_x, o_y",
        "Letterbox: s ← min(s_x, s_y); mit Versatz o_x, o_y zentrieren",
    ),
    e(
        "wtv.code.4",
        "M ← T(x_min^V, y_min^V) · S(s_x, s_y) · T(−x_min^W, −y_min^W)",
        "M ← T(x_min^V, y_min^V) · S(s_x, s_y) · T(−x_min^W, −y_min^W)",
    ),
    e(
        "wtv.code.5",
        "for each P:  q_x ← x_min^V + s_x·(p_x − x_min^W);  q_y ← y_min^V + s_y·(p_y − y_min^W)",
        "für jedes P:  q_x ← x_min^V + s_x·(p_x − x_min^W);  q_y ← y_min^V + s_y·(p_y − y_min^W)",
    ),
    e(
        "wtv.msg.deltas",
        "Window size Δx_W = {wdx}, Δy_W = {wdy}; viewport size Δx_V = {vdx}, Δy_V = {vdy}.",
        "Fenstergröße Δx_W = {wdx}, Δy_W = {wdy}; Viewport Δx_V = {vdx}, Δy_V = {vdy}.",
    ),
    e(
        "wtv.msg.scale",
        "Scale factors s_x = {vdx}/{wdx} = {sx}, s_y = {vdy}/{wdy} = {sy}.",
        "Skalierungsfaktoren s_x = {vdx}/{wdx} = {sx}, s_y = {vdy}/{wdy} = {sy}.",
    ),
    e(
        "wtv.msg.aspect_equal",
        "Aspect ratios {aw} (window) and {av} (viewport) are equal: no distortion.",
        "Seitenverhältnisse {aw} (Fenster) und {av} (Viewport) sind gleich: keine Verzerrung.",
    ),
    e(
        "wtv.msg.aspect_differs",
        "Aspect ratios {aw} (window) and {av} (viewport) differ: the picture is stretched, s_x/s_y = {ratio}.",
        "Seitenverhältnisse {aw} (Fenster) und {av} (Viewport) sind verschieden: das Bild wird verzerrt, s_x/s_y = {ratio}.",
    ),
    e(
        "wtv.msg.letterbox",
        "Letterbox: one scale s = {s} for both axes; the picture is centred with offsets o_x = {ox}, o_y = {oy}.",
        "Letterbox: ein Faktor s = {s} für beide Achsen; das Bild wird mit Versatz o_x = {ox}, o_y = {oy} zentriert.",
    ),
    e(
        "wtv.msg.matrix",
        "M = [[{sx}, 0, {tx}], [0, {sy}, {ty}], [0, 0, 1]]: scale, then translate.",
        "M = [[{sx}, 0, {tx}], [0, {sy}, {ty}], [0, 0, 1]]: erst skalieren, dann verschieben.",
    ),
    e(
        "wtv.msg.matrix_down",
        "Raster y points down: y is measured from the window's top, so the y scale is negative: M = [[{sx}, 0, {tx}], [0, −{sy}, {ty}], [0, 0, 1]].",
        "Die Raster-y-Achse zeigt nach unten: y wird von der Oberkante des Fensters gemessen, der y-Faktor ist negativ: M = [[{sx}, 0, {tx}], [0, −{sy}, {ty}], [0, 0, 1]].",
    ),
    e(
        "wtv.msg.point",
        "P{i} = ({px}, {py}): q_x = {vx} + {sx}·({px} − {wx}) = {qx}, q_y = {vy} + {sy}·({py} − {wy}) = {qy}.",
        "P{i} = ({px}, {py}): q_x = {vx} + {sx}·({px} − {wx}) = {qx}, q_y = {vy} + {sy}·({py} − {wy}) = {qy}.",
    ),
    e(
        "wtv.msg.point_down",
        "P{i} = ({px}, {py}): q_x = {vx} + {sx}·({px} − {wx}) = {qx}, q_y = {vy} + {sy}·({wy} − {py_sub}) = {qy}.",
        "P{i} = ({px}, {py}): q_x = {vx} + {sx}·({px} − {wx}) = {qx}, q_y = {vy} + {sy}·({wy} − {py_sub}) = {qy}.",
    ),
    e(
        "wtv.sum.matrix",
        "M = [[{sx}, 0, {tx}], [0, {sy}, {ty}], [0, 0, 1]]",
        "M = [[{sx}, 0, {tx}], [0, {sy}, {ty}], [0, 0, 1]]",
    ),
    e(
        "wtv.sum.distorted",
        "The aspect ratios differ: shapes are distorted by s_x/s_y = {ratio}.",
        "Die Seitenverhältnisse sind verschieden: Formen werden um s_x/s_y = {ratio} verzerrt.",
    ),
    e(
        "wtv.sum.outside",
        "Outside the window (their images lie outside the viewport): P{list}.",
        "Außerhalb des Fensters (ihre Bilder liegen außerhalb des Viewports): P{list}.",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Rational {
        Rational::parse(s).unwrap()
    }

    /// Worked by hand: window [−1,3]×[−1,2] onto [0,400]×[0,300]: `s_x` = 100, `s_y` = 100,
    /// t = (100, 100); P = (2, 1.5) ↦ (300, 250).
    #[test]
    fn hand_worked() {
        let w = wtv(&WtvInput::default()).unwrap();
        assert_eq!(w.scale, [Rational::int(100), Rational::int(100)]);
        assert!(w.aspect_equal);
        assert_eq!(
            w.images,
            vec![
                [q("100"), q("100")],
                [q("300"), q("250")],
                [q("0"), q("300")]
            ]
        );
    }

    #[test]
    fn y_down_flips() {
        let input = WtvInput {
            y_axis: YAxis::Down,
            ..WtvInput::default()
        };
        let w = wtv(&input).unwrap();
        // The window's top edge y = 2 maps to the viewport's y_min = 0.
        assert_eq!(w.images[2], [q("0"), q("0")]);
        assert_eq!(w.images[0], [q("100"), q("200")]);
    }

    #[test]
    fn thirds_stay_exact() {
        let input = WtvInput {
            window: [q("0"), q("0"), q("3"), q("3")],
            viewport: [q("0"), q("0"), q("1"), q("2")],
            points: vec![[q("1"), q("1")]],
            ..WtvInput::default()
        };
        let w = wtv(&input).unwrap();
        assert_eq!(w.images[0], [q("1/3"), q("2/3")]);
        assert!(!w.aspect_equal);
        let lb = wtv(&WtvInput {
            letterbox: true,
            ..input
        })
        .unwrap();
        assert_eq!(lb.scale, [q("1/3"), q("1/3")]);
        assert_eq!(lb.images[0], [q("1/3"), q("5/6")]);
        assert_eq!(lb.image_rect, [q("0"), q("1/2"), q("1"), q("3/2")]);
    }

    #[test]
    fn degenerate_window_is_refused() {
        let input = WtvInput {
            window: [q("1"), q("0"), q("1"), q("2")],
            ..WtvInput::default()
        };
        assert_eq!(
            wtv(&input).unwrap_err().to_string(),
            "window: x_max (1) must be greater than x_min (1)"
        );
    }
}
