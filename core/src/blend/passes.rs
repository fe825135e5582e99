//! Framebuffer passes drawn by a small 2D compositor (SYLLABUS 9): transparency in the right
//! and the wrong order, the stencil mask of a mirror in three passes, motion blur with two
//! ping-pong buffers, and antialiasing by jittered rendering and accumulation.
//!
//! The primitives are axis-aligned quads and triangles in unit coordinates ([0, 1]², y down)
//! with a depth; each pixel is sampled at its centre (or at jittered points), tested against a
//! depth buffer (`GL_LESS`) and a stencil buffer, and blended with `SRC_ALPHA,
//! ONE_MINUS_SRC_ALPHA`. Colours are kept in `f64` and rounded to 8 bits once per image, so the
//! images are the same on every machine (the golden images of `core/tests/passes_golden.rs`).

use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// Which scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PassScene {
    /// Opaque first, transparent back to front, beside the wrong order.
    #[default]
    Transparency,
    /// The mirror: stencil mask, reflected scene inside it, the mirror and the scene.
    StencilMirror,
    /// Motion blur with two ping-pong buffers.
    MotionBlur,
    /// Antialiasing by jittered rendering and accumulation.
    Accumulation,
}

/// The scene and the image size.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct PassesInput {
    /// Which scene.
    pub scene: PassScene,
    /// Width and height of each image in pixels (16–512).
    pub size: u32,
}

impl Default for PassesInput {
    fn default() -> Self {
        Self {
            scene: PassScene::Transparency,
            size: 96,
        }
    }
}

/// Why the passes cannot be drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PassesError {
    /// A size outside 16–512.
    #[error("the image size {value} lies outside 16–512")]
    Size {
        /// The value given.
        value: u32,
    },
}

impl crate::Explain for PassesError {
    fn message(&self) -> Message {
        match self {
            PassesError::Size { value } => {
                Message::new("passes.err.size").arg("value", i64::from(*value))
            }
        }
    }
}

/// An RGBA8 image, rows first.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    /// Width and height.
    pub size: u32,
    /// `size × size × 4` bytes.
    pub rgba: Vec<u8>,
}

/// One pass: what it shows and its image.
#[derive(Debug, Clone, PartialEq)]
pub struct Pass {
    /// Its title (a catalogue key).
    pub title: &'static str,
    /// The image after the pass.
    pub image: Image,
}

/// The traced passes of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Passes {
    /// The trace: one step per pass.
    pub trace: Trace,
    /// The passes in order.
    pub passes: Vec<Pass>,
}

type Rgba = [f64; 4];

/// A framebuffer: colour, depth and stencil per pixel.
struct Fb {
    n: usize,
    colour: Vec<Rgba>,
    depth: Vec<f64>,
    stencil: Vec<u8>,
}

/// How a primitive is drawn: the switches of the fixed-function pipeline, one bool each.
#[allow(clippy::struct_excessive_bools)]
#[derive(Clone, Copy)]
struct State {
    depth_test: bool,
    depth_write: bool,
    colour_write: bool,
    blend: bool,
    /// Draw only where the stencil equals this.
    stencil_equal: Option<u8>,
    /// Write this into the stencil where drawn.
    stencil_write: Option<u8>,
}

const OPAQUE: State = State {
    depth_test: true,
    depth_write: true,
    colour_write: true,
    blend: false,
    stencil_equal: None,
    stencil_write: None,
};

#[derive(Clone, Copy)]
enum Shape {
    Quad([f64; 4]),
    Triangle([[f64; 2]; 3]),
}

#[derive(Clone, Copy)]
struct Prim {
    shape: Shape,
    depth: f64,
    colour: Rgba,
}

fn quad(x0: f64, y0: f64, x1: f64, y1: f64, depth: f64, colour: Rgba) -> Prim {
    Prim {
        shape: Shape::Quad([x0, y0, x1, y1]),
        depth,
        colour,
    }
}

fn covers(shape: &Shape, x: f64, y: f64) -> bool {
    match shape {
        Shape::Quad([x0, y0, x1, y1]) => x >= *x0 && x < *x1 && y >= *y0 && y < *y1,
        Shape::Triangle([a, b, c]) => {
            let edge = |p: &[f64; 2], q: &[f64; 2]| {
                (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0])
            };
            let (e0, e1, e2) = (edge(a, b), edge(b, c), edge(c, a));
            (e0 >= 0.0 && e1 >= 0.0 && e2 >= 0.0) || (e0 <= 0.0 && e1 <= 0.0 && e2 <= 0.0)
        }
    }
}

impl Fb {
    fn new(n: usize, clear: Rgba) -> Self {
        Self {
            n,
            colour: vec![clear; n * n],
            depth: vec![1.0; n * n],
            stencil: vec![0; n * n],
        }
    }

    /// Draws `p` sampled at the pixel centres offset by `jitter` (in pixels).
    fn draw(&mut self, p: &Prim, s: State, jitter: [f64; 2]) {
        let n = self.n as f64;
        for i in 0..self.n * self.n {
            let (px, py) = ((i % self.n) as f64, (i / self.n) as f64);
            let (x, y) = ((px + 0.5 + jitter[0]) / n, (py + 0.5 + jitter[1]) / n);
            if !covers(&p.shape, x, y) {
                continue;
            }
            if s.stencil_equal.is_some_and(|r| self.stencil[i] != r) {
                continue;
            }
            if s.depth_test && p.depth >= self.depth[i] {
                continue;
            }
            if let Some(v) = s.stencil_write {
                self.stencil[i] = v;
            }
            if s.depth_write {
                self.depth[i] = p.depth;
            }
            if s.colour_write {
                self.colour[i] = if s.blend {
                    let a = p.colour[3];
                    let d = self.colour[i];
                    std::array::from_fn(|c| {
                        let src = if c == 3 { a } else { p.colour[c] };
                        (a * src + (1.0 - a) * d[c]).clamp(0.0, 1.0)
                    })
                } else {
                    p.colour
                };
            }
        }
    }

    fn image(&self) -> Image {
        image_of(self.n, &self.colour)
    }

    fn stencil_image(&self) -> Image {
        let c: Vec<Rgba> = self
            .stencil
            .iter()
            .map(|&s| {
                if s > 0 {
                    [1.0; 4]
                } else {
                    [0.0, 0.0, 0.0, 1.0]
                }
            })
            .collect();
        image_of(self.n, &c)
    }
}

fn to8(x: f64) -> u8 {
    // Exact for the values in [0, 1]: round half up of x·255.
    let v = (x.clamp(0.0, 1.0) * 255.0 + 0.5).floor();
    u8::try_from(v as i64).unwrap_or(u8::MAX)
}

fn image_of(n: usize, colour: &[Rgba]) -> Image {
    let mut rgba = Vec::with_capacity(n * n * 4);
    for c in colour {
        rgba.extend([to8(c[0]), to8(c[1]), to8(c[2]), 255]);
    }
    Image {
        size: u32::try_from(n).unwrap_or(0),
        rgba,
    }
}

const BACK: Rgba = [0.92, 0.92, 0.9, 1.0];
const WALL: Rgba = [0.55, 0.57, 0.62, 1.0];
const BOX: Rgba = [0.2, 0.22, 0.28, 1.0];
const RED: Rgba = [0.9, 0.15, 0.15, 0.5];
const GREEN: Rgba = [0.15, 0.75, 0.25, 0.5];
const BLUE: Rgba = [0.15, 0.3, 0.9, 0.5];

fn transparency(n: usize) -> Vec<(&'static str, Message, Image, [&'static str; 3])> {
    let opaque = [
        quad(0.0, 0.6, 1.0, 1.0, 0.95, WALL),
        quad(0.55, 0.2, 0.85, 0.8, 0.5, BOX),
    ];
    // Depths: red in front (0.3), green (0.4), blue behind the box (0.7).
    let red = quad(0.1, 0.15, 0.5, 0.55, 0.3, RED);
    let green = quad(0.3, 0.35, 0.7, 0.75, 0.4, GREEN);
    let blue = quad(0.45, 0.05, 0.95, 0.45, 0.7, BLUE);
    let see_through = State {
        depth_write: false,
        blend: true,
        ..OPAQUE
    };
    let mut out = Vec::new();
    let mut fb = Fb::new(n, BACK);
    for p in &opaque {
        fb.draw(p, OPAQUE, [0.0; 2]);
    }
    out.push((
        "passes.t.opaque",
        Message::new("passes.msg.t.opaque"),
        fb.image(),
        [
            "passes.cell.opaque",
            "passes.cell.on",
            "passes.cell.write_on",
        ],
    ));
    for p in [blue, green, red] {
        fb.draw(&p, see_through, [0.0; 2]);
    }
    out.push((
        "passes.t.right",
        Message::new("passes.msg.t.right"),
        fb.image(),
        [
            "passes.cell.back_to_front",
            "passes.cell.on",
            "passes.cell.off",
        ],
    ));
    let mut wrong = Fb::new(n, BACK);
    let careless = State {
        blend: true,
        ..OPAQUE
    };
    for p in [red, green, blue] {
        wrong.draw(&p, careless, [0.0; 2]);
    }
    for p in &opaque {
        wrong.draw(p, OPAQUE, [0.0; 2]);
    }
    out.push((
        "passes.t.wrong",
        Message::new("passes.msg.t.wrong"),
        wrong.image(),
        [
            "passes.cell.front_to_back",
            "passes.cell.on",
            "passes.cell.write_on",
        ],
    ));
    out
}

fn mirror(n: usize) -> Vec<(&'static str, Message, Image, [&'static str; 3])> {
    // The scene stands on the floor line y = 0.55; the mirror lies on the floor below it and
    // shows the scene flipped about that line.
    let scene = [
        quad(0.15, 0.2, 0.35, 0.55, 0.5, [0.85, 0.35, 0.2, 1.0]),
        quad(0.45, 0.35, 0.6, 0.55, 0.5, [0.2, 0.55, 0.85, 1.0]),
        Prim {
            shape: Shape::Triangle([[0.65, 0.55], [0.9, 0.55], [0.775, 0.1]]),
            depth: 0.5,
            colour: [0.3, 0.7, 0.3, 1.0],
        },
    ];
    let line = 0.55;
    let flip = |p: &Prim| -> Prim {
        let shape = match p.shape {
            Shape::Quad([x0, y0, x1, y1]) => {
                Shape::Quad([x0, 2.0 * line - y1, x1, 2.0 * line - y0])
            }
            Shape::Triangle(t) => Shape::Triangle(t.map(|[x, y]| [x, 2.0 * line - y])),
        };
        Prim { shape, ..*p }
    };
    let mirror = quad(0.1, 0.58, 0.9, 0.95, 0.6, [0.7, 0.85, 1.0, 0.35]);
    let mut out = Vec::new();
    let mut fb = Fb::new(n, BACK);
    let mask = State {
        colour_write: false,
        depth_write: false,
        depth_test: false,
        stencil_write: Some(1),
        ..OPAQUE
    };
    fb.draw(&mirror, mask, [0.0; 2]);
    out.push((
        "passes.m.stencil",
        Message::new("passes.msg.m.stencil"),
        fb.stencil_image(),
        [
            "passes.cell.mirror",
            "passes.cell.off",
            "passes.cell.write1",
        ],
    ));
    let inside = State {
        stencil_equal: Some(1),
        ..OPAQUE
    };
    for p in &scene {
        fb.draw(&flip(p), inside, [0.0; 2]);
    }
    out.push((
        "passes.m.reflected",
        Message::new("passes.msg.m.reflected"),
        fb.image(),
        [
            "passes.cell.reflected",
            "passes.cell.on",
            "passes.cell.equal1",
        ],
    ));
    // The mirror's glass over the reflection, then the scene itself; the depth of the
    // reflection is cleared first so that the glass is not hidden by it.
    fb.depth.iter_mut().for_each(|d| *d = 1.0);
    fb.draw(
        &mirror,
        State {
            blend: true,
            depth_write: false,
            ..OPAQUE
        },
        [0.0; 2],
    );
    for p in &scene {
        fb.draw(p, OPAQUE, [0.0; 2]);
    }
    out.push((
        "passes.m.final",
        Message::new("passes.msg.m.final"),
        fb.image(),
        [
            "passes.cell.glass_scene",
            "passes.cell.on",
            "passes.cell.off",
        ],
    ));
    out
}

fn motion_blur(n: usize) -> Vec<(&'static str, Message, Image, [&'static str; 3])> {
    const FRAMES: usize = 6;
    let mut out = Vec::new();
    // B holds the previous result; A receives the new frame blended over it; then they swap.
    let mut b = Fb::new(n, BACK);
    for k in 0..FRAMES {
        let x = 0.08 + 0.12 * k as f64;
        let mut frame = Fb::new(n, BACK);
        frame.draw(
            &quad(x, 0.35, x + 0.25, 0.65, 0.5, [0.85, 0.3, 0.2, 1.0]),
            OPAQUE,
            [0.0; 2],
        );
        let mut a = Fb::new(n, BACK);
        for i in 0..n * n {
            let (f, old) = (frame.colour[i], b.colour[i]);
            a.colour[i] = std::array::from_fn(|c| 0.5 * f[c] + 0.5 * old[c]);
        }
        std::mem::swap(&mut a, &mut b);
        out.push((
            "passes.b.frame",
            Message::new("passes.msg.b.frame")
                .arg("k", i64::try_from(k + 1).unwrap_or(0))
                .arg("into", if k % 2 == 0 { "A" } else { "B" })
                .arg("from", if k % 2 == 0 { "B" } else { "A" }),
            b.image(),
            ["passes.cell.frame", "passes.cell.half", "passes.cell.swap"],
        ));
    }
    out
}

fn accumulation(n: usize) -> Vec<(&'static str, Message, Image, [&'static str; 3])> {
    let tri = Prim {
        shape: Shape::Triangle([[0.1, 0.85], [0.9, 0.7], [0.35, 0.12]]),
        depth: 0.5,
        colour: [0.15, 0.25, 0.6, 1.0],
    };
    let mut out = Vec::new();
    for (k, key) in [
        (1usize, "passes.cell.k1"),
        (4, "passes.cell.k4"),
        (16, "passes.cell.k16"),
    ] {
        let side = (k as f64).sqrt().round() as usize;
        let mut acc = vec![[0.0f64; 4]; n * n];
        for j in 0..k {
            // A regular grid of offsets inside the pixel, centred on its middle.
            let jitter = if k == 1 {
                [0.0, 0.0]
            } else {
                [
                    ((j % side) as f64 + 0.5) / side as f64 - 0.5,
                    ((j / side) as f64 + 0.5) / side as f64 - 0.5,
                ]
            };
            let mut fb = Fb::new(n, BACK);
            fb.draw(&tri, OPAQUE, jitter);
            for (a, c) in acc.iter_mut().zip(&fb.colour) {
                for ch in 0..4 {
                    a[ch] += c[ch] / k as f64;
                }
            }
        }
        out.push((
            "passes.a.k",
            Message::new("passes.msg.a.k").arg("k", i64::try_from(k).unwrap_or(0)),
            image_of(n, &acc),
            [key, "passes.cell.jitter", "passes.cell.weight"],
        ));
    }
    out
}

/// Draws the passes of `input.scene` and traces each one.
pub fn passes(input: &PassesInput) -> Result<Passes, PassesError> {
    if !(16..=512).contains(&input.size) {
        return Err(PassesError::Size { value: input.size });
    }
    let n = input.size as usize;
    let (title, drawn) = match input.scene {
        PassScene::Transparency => ("passes.title.transparency", transparency(n)),
        PassScene::StencilMirror => ("passes.title.mirror", mirror(n)),
        PassScene::MotionBlur => ("passes.title.blur", motion_blur(n)),
        PassScene::Accumulation => ("passes.title.accumulation", accumulation(n)),
    };
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "passes.table",
        &[
            ("pass", "passes.col.pass"),
            ("drawn", "passes.col.drawn"),
            ("a", "passes.col.a"),
            ("b", "passes.col.b"),
        ],
    );
    let mut trace = Trace::new("passes", title, input_json, table);
    trace.pseudocode = vec!["passes.code.0".to_string()];
    let mut out = Vec::new();
    for (i, (key, message, image, cells)) in drawn.into_iter().enumerate() {
        let row = trace.table.rows.len();
        let s = trace.push(Step::new(0, message).row(row));
        trace.table.push(
            Some(s),
            vec![
                Value::Int(i64::try_from(i + 1).unwrap_or(0)),
                Value::from(cells[0]),
                Value::from(cells[1]),
                Value::from(cells[2]),
            ],
        );
        out.push(Pass { title: key, image });
    }
    trace.result = serde_json::json!({ "passes": out.len() });
    Ok(Passes { trace, passes: out })
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "passes.title.transparency",
        "Transparency: the drawing order",
        "Transparenz: die Zeichenreihenfolge",
    ),
    e(
        "passes.title.mirror",
        "A mirror with the stencil buffer",
        "Ein Spiegel mit dem Stencil-Puffer",
    ),
    e(
        "passes.title.blur",
        "Motion blur with two ping-pong buffers",
        "Bewegungsunschärfe mit zwei Ping-Pong-Puffern",
    ),
    e(
        "passes.title.accumulation",
        "Antialiasing by accumulation",
        "Antialiasing durch Akkumulation",
    ),
    e(
        "passes.err.size",
        "the image size {value} lies outside 16–512",
        "die Bildgröße {value} liegt außerhalb von 16–512",
    ),
    e("passes.table", "Passes", "Durchgänge"),
    e("passes.col.pass", "pass", "Durchgang"),
    e("passes.col.drawn", "drawn", "gezeichnet"),
    e("passes.col.a", "setting", "Einstellung"),
    e("passes.col.b", "buffer", "Puffer"),
    e(
        "passes.code.0",
        "one pass: draw into the framebuffer with the settings of the row",
        "ein Durchgang: mit den Einstellungen der Zeile in den Framebuffer zeichnen",
    ),
    e("passes.t.opaque", "opaque", "deckend"),
    e("passes.t.right", "right order", "richtige Reihenfolge"),
    e("passes.t.wrong", "wrong order", "falsche Reihenfolge"),
    e("passes.m.stencil", "stencil mask", "Stencil-Maske"),
    e("passes.m.reflected", "reflection", "Spiegelbild"),
    e(
        "passes.m.final",
        "3: mirror and scene",
        "3: Spiegel und Szene",
    ),
    e("passes.b.frame", "frame", "Bild"),
    e("passes.a.k", "samples", "Abtastwerte"),
    e(
        "passes.cell.opaque",
        "wall and box (opaque)",
        "Wand und Kiste (deckend)",
    ),
    e("passes.cell.write_on", "depth writes on", "Tiefe schreiben"),
    e("passes.cell.on", "depth test on", "Tiefentest an"),
    e(
        "passes.cell.off",
        "depth writes off",
        "Tiefe nicht schreiben",
    ),
    e(
        "passes.cell.back_to_front",
        "transparent, back to front",
        "transparent, von hinten nach vorn",
    ),
    e(
        "passes.cell.front_to_back",
        "transparent first, front to back, then opaque",
        "zuerst transparent, von vorn nach hinten, dann deckend",
    ),
    e(
        "passes.cell.mirror",
        "the mirror, no colour",
        "der Spiegel, keine Farbe",
    ),
    e("passes.cell.write1", "stencil ← 1", "Stencil ← 1"),
    e(
        "passes.cell.reflected",
        "the scene reflected",
        "die gespiegelte Szene",
    ),
    e(
        "passes.cell.equal1",
        "only where stencil = 1",
        "nur wo Stencil = 1",
    ),
    e(
        "passes.cell.glass_scene",
        "the glass blended, the scene",
        "das Glas gemischt, die Szene",
    ),
    e(
        "passes.cell.frame",
        "the frame at its time",
        "das Bild zu seiner Zeit",
    ),
    e(
        "passes.cell.half",
        "new = ½ frame + ½ old",
        "neu = ½ Bild + ½ alt",
    ),
    e("passes.cell.swap", "swap A and B", "A und B tauschen"),
    e(
        "passes.cell.k1",
        "1 sample per pixel",
        "1 Abtastwert je Pixel",
    ),
    e(
        "passes.cell.k4",
        "4 jittered samples",
        "4 verschobene Abtastwerte",
    ),
    e(
        "passes.cell.k16",
        "16 jittered samples",
        "16 verschobene Abtastwerte",
    ),
    e(
        "passes.cell.jitter",
        "camera moved < 1 pixel",
        "Kamera um < 1 Pixel verschoben",
    ),
    e(
        "passes.cell.weight",
        "each added with weight 1/k",
        "jedes mit Gewicht 1/k addiert",
    ),
    e(
        "passes.msg.t.opaque",
        "Pass 1: the opaque wall and box, with the depth test and depth writes on.",
        "Durchgang 1: die deckende Wand und die Kiste, mit Tiefentest und Schreiben der Tiefe.",
    ),
    e(
        "passes.msg.t.right",
        "Pass 2: the transparent quads sorted back to front (blue, green, red), blended with SRC_ALPHA, ONE_MINUS_SRC_ALPHA; the depth test on (the box hides the blue one's lower part), depth writes off. Every quad shows through the one in front.",
        "Durchgang 2: die transparenten Vierecke von hinten nach vorn sortiert (blau, grün, rot), gemischt mit SRC_ALPHA, ONE_MINUS_SRC_ALPHA; Tiefentest an (die Kiste verdeckt den unteren Teil des blauen), Tiefe nicht schreiben. Jedes Viereck scheint durch das vordere hindurch.",
    ),
    e(
        "passes.msg.t.wrong",
        "The wrong order: the transparent quads first, front to back, writing their depth, then the opaque ones. Green fails the depth test behind red and vanishes there, and the box and wall behind the quads are never drawn: the quads are blended over the empty background.",
        "Die falsche Reihenfolge: zuerst die transparenten Vierecke, von vorn nach hinten, mit Schreiben der Tiefe, dann die deckenden. Grün scheitert hinter Rot am Tiefentest und verschwindet dort, und Kiste und Wand hinter den Vierecken werden nie gezeichnet: die Vierecke sind über den leeren Hintergrund gemischt.",
    ),
    e(
        "passes.msg.m.stencil",
        "Pass 1: the mirror is drawn into the stencil buffer only (colour and depth writes off): 1 inside the mirror, 0 elsewhere (white and black here).",
        "Durchgang 1: der Spiegel wird nur in den Stencil-Puffer gezeichnet (ohne Farbe und Tiefe): 1 im Spiegel, sonst 0 (hier weiß und schwarz).",
    ),
    e(
        "passes.msg.m.reflected",
        "Pass 2: the scene reflected at the floor line, drawn only where the stencil is 1: the reflection does not spill out of the mirror.",
        "Durchgang 2: die an der Bodenlinie gespiegelte Szene, nur gezeichnet, wo der Stencil 1 ist: das Spiegelbild reicht nicht über den Spiegel hinaus.",
    ),
    e(
        "passes.msg.m.final",
        "Pass 3: the mirror's glass blended over the reflection, then the scene itself.",
        "Durchgang 3: das Glas des Spiegels über das Spiegelbild gemischt, dann die Szene selbst.",
    ),
    e(
        "passes.msg.b.frame",
        "Frame {k}: the moving square drawn at its time, blended into {into} as ½ frame + ½ of {from} (the result so far); then A and B swap. Older frames fade by half each time.",
        "Bild {k}: das bewegte Quadrat zu seiner Zeit gezeichnet und in {into} als ½ Bild + ½ von {from} (dem bisherigen Ergebnis) gemischt; dann tauschen A und B. Ältere Bilder verblassen jedes Mal um die Hälfte.",
    ),
    e(
        "passes.msg.a.k",
        "{k} sample(s) per pixel: the triangle rendered {k} times with the camera moved by less than a pixel, the images added with weight 1/{k}. Edge pixels get in-between colours; with one sample they are all or nothing (jagged).",
        "{k} Abtastwert(e) je Pixel: das Dreieck {k}-mal mit um weniger als ein Pixel verschobener Kamera gerendert, die Bilder mit Gewicht 1/{k} addiert. Kantenpixel bekommen Zwischenfarben; mit einem Abtastwert sind sie ganz oder gar nicht (treppig).",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn pixel(img: &Image, x: f64, y: f64) -> [u8; 3] {
        let n = img.size as usize;
        let (i, j) = ((x * n as f64) as usize, (y * n as f64) as usize);
        let k = (j * n + i) * 4;
        [img.rgba[k], img.rgba[k + 1], img.rgba[k + 2]]
    }

    #[test]
    fn transparency_in_the_right_and_the_wrong_order() {
        let p = passes(&PassesInput::default()).unwrap();
        let (right, wrong) = (&p.passes[1].image, &p.passes[2].image);
        // Where red lies over green (0.35..0.5 × 0.4..0.55): right, green shows through red:
        // 0.5·red + 0.5·(0.5·green + 0.5·back).
        let want = |c: usize| 0.5 * RED[c] + 0.5 * (0.5 * GREEN[c] + 0.5 * BACK[c]);
        let got = pixel(right, 0.42, 0.48);
        assert_eq!(got, [to8(want(0)), to8(want(1)), to8(want(2))]);
        // Wrong: green failed the depth test there, only red over the background.
        let w = pixel(wrong, 0.42, 0.48);
        let over_back = |c: usize| to8(0.5 * RED[c] + 0.5 * BACK[c]);
        assert_eq!(w, [over_back(0), over_back(1), over_back(2)]);
        // The box hides the blue quad's part behind it in the right order.
        assert_eq!(
            pixel(right, 0.7, 0.3),
            [to8(BOX[0]), to8(BOX[1]), to8(BOX[2])]
        );
    }

    #[test]
    fn mirror_stays_inside_its_stencil_and_accumulation_softens_edges() {
        let p = passes(&PassesInput {
            scene: PassScene::StencilMirror,
            size: 64,
        })
        .unwrap();
        assert_eq!(pixel(&p.passes[0].image, 0.5, 0.7), [255, 255, 255]);
        assert_eq!(pixel(&p.passes[0].image, 0.05, 0.7), [0, 0, 0]);
        let a = passes(&PassesInput {
            scene: PassScene::Accumulation,
            size: 64,
        })
        .unwrap();
        let distinct = |img: &Image| {
            let mut v: Vec<[u8; 4]> = img
                .rgba
                .chunks(4)
                .map(|c| [c[0], c[1], c[2], c[3]])
                .collect();
            v.sort_unstable();
            v.dedup();
            v.len()
        };
        assert_eq!(distinct(&a.passes[0].image), 2);
        assert!(distinct(&a.passes[2].image) > 10);
        assert!(
            passes(&PassesInput {
                size: 8,
                ..PassesInput::default()
            })
            .is_err()
        );
    }
}
