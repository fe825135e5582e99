//! The exam trainer: seeded tasks for every topic, the exam's tables with the cells a student
//! computes left empty, and the check of a student's cells against the trace.
//!
//! A task is the `trace` command line that computes it (so anyone can replay it) and a question
//! in words. Its tables are the trace's own tables: the cells given in the task stay filled,
//! the cells to compute ([`CellRole::Asked`]) are left empty, and the working cells
//! ([`CellRole::Working`], such as a formula with the numbers put in) are empty too but count
//! only where the student wrote something. [`check`] compares answers with the trace's typed
//! values by the rules of the lesson "How tasks are checked".

pub mod check;
mod generate;
mod generate_foundations;
mod generate_raytrace;
mod generate_storage;
mod generate_texture;
mod messages;
pub mod rng;
pub mod sheet;

pub use check::{CellVerdict, FirstWrong, TaskReport, check_table, check_task};
pub use generate::Generated;
pub(crate) use generate_foundations::MESSAGES as FOUNDATIONS_MESSAGES;
pub(crate) use generate_raytrace::MESSAGES as RAYTRACE_MESSAGES;
pub(crate) use generate_storage::MESSAGES as STORAGE_MESSAGES;
pub(crate) use generate_texture::MESSAGES as TEXTURE_MESSAGES;
pub(crate) use messages::MESSAGES;
pub use rng::Rng;

use crate::i18n::{Lang, Message, text};
use crate::trace::{Table, Trace};
use serde::{Deserialize, Serialize};

/// The version of the exam sheet's JSON form.
pub const SHEET_SCHEMA_VERSION: u32 = 1;

/// A topic of the trainer: one `trace` algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Topic {
    /// Midpoint line rasterisation.
    Bresenham,
    /// Scanline fill with ET and AET.
    Scanline,
    /// Line clipping (outcodes or Liang–Barsky).
    ClipLine,
    /// Sutherland–Hodgman.
    ClipPolygon,
    /// Clipping in homogeneous coordinates.
    ClipHomogeneous,
    /// Window-to-viewport mapping.
    Wtv,
    /// Colour conversion.
    Color,
    /// Phong lighting.
    Phong,
    /// A vertex through `T_V` and `T_P`.
    Vertex,
    /// Dot and cross products, angles, areas, reflections, independence.
    Vector,
    /// Conversions between the forms of a plane.
    Plane,
    /// The change-of-basis matrix and its inverse.
    Basis,
    /// Refraction and total internal reflection.
    Snell,
    /// The thin lens.
    Lens,
    /// A composed transformation applied to a point.
    Transform,
    /// The matrix stack of a scene-graph walk at a given operation.
    SceneGraph,
    /// Point in polygon by the crossings with the positive x axis.
    PointInPolygon,
    /// The slab test of a ray against a box.
    Slab,
    /// A ray against a surface (the trainer sets spheres).
    Intersect,
    /// The intensity of a ray tree.
    RayTree,
    /// A texture sampled bilinearly.
    Texture,
    /// The face and (s, t) of a cube-map direction.
    CubeMap,
    /// The mip level of a footprint.
    Mipmap,
    /// Perspective-correct interpolation.
    Perspective,
    /// Run-length encoding of a text.
    Rle,
    /// A Huffman code built by hand.
    Huffman,
    /// Two colours blended with given factors.
    Blend,
    /// The vertices of a triangle strip, fan, list or indexed buffer.
    Primitives,
}

impl Topic {
    /// Every topic, in the order of the course.
    pub const ALL: [Topic; 28] = [
        Topic::Bresenham,
        Topic::Scanline,
        Topic::ClipLine,
        Topic::ClipPolygon,
        Topic::ClipHomogeneous,
        Topic::Wtv,
        Topic::Color,
        Topic::Phong,
        Topic::Vertex,
        Topic::Vector,
        Topic::Plane,
        Topic::Basis,
        Topic::Snell,
        Topic::Lens,
        Topic::Transform,
        Topic::SceneGraph,
        Topic::PointInPolygon,
        Topic::Slab,
        Topic::Intersect,
        Topic::RayTree,
        Topic::Texture,
        Topic::CubeMap,
        Topic::Mipmap,
        Topic::Perspective,
        Topic::Rle,
        Topic::Huffman,
        Topic::Blend,
        Topic::Primitives,
    ];

    /// The `trace` algorithm's name.
    pub fn name(self) -> &'static str {
        match self {
            Topic::Bresenham => "bresenham",
            Topic::Scanline => "scanline",
            Topic::ClipLine => "clip-line",
            Topic::ClipPolygon => "clip-polygon",
            Topic::ClipHomogeneous => "clip-homogeneous",
            Topic::Wtv => "wtv",
            Topic::Color => "color",
            Topic::Phong => "phong",
            Topic::Vertex => "vertex",
            Topic::Vector => "vector",
            Topic::Plane => "plane",
            Topic::Basis => "basis",
            Topic::Snell => "snell",
            Topic::Lens => "lens",
            Topic::Transform => "transform",
            Topic::SceneGraph => "scene-graph",
            Topic::PointInPolygon => "point-in-polygon",
            Topic::Slab => "slab",
            Topic::Intersect => "intersect",
            Topic::RayTree => "ray-tree",
            Topic::Texture => "texture",
            Topic::CubeMap => "cube-map",
            Topic::Mipmap => "mipmap",
            Topic::Perspective => "perspective",
            Topic::Rle => "rle",
            Topic::Huffman => "huffman",
            Topic::Blend => "blend",
            Topic::Primitives => "primitives",
        }
    }

    /// The topic of a `trace` name (`colour` is accepted for `color`).
    pub fn from_name(name: &str) -> Option<Topic> {
        let name = name.trim().to_ascii_lowercase();
        if name == "colour" {
            return Some(Topic::Color);
        }
        Topic::ALL.into_iter().find(|t| t.name() == name)
    }

    /// Every name, comma-separated (for messages and `--help`).
    pub fn names() -> String {
        Topic::ALL.map(Topic::name).join(", ")
    }

    /// The decimal places a task of this topic asks for (0: the values are integers or exact
    /// fractions).
    pub fn places(self) -> u32 {
        match self {
            Topic::Bresenham
            | Topic::Scanline
            | Topic::Rle
            | Topic::Huffman
            | Topic::Blend
            | Topic::Primitives => 0,
            Topic::ClipLine
            | Topic::ClipPolygon
            | Topic::ClipHomogeneous
            | Topic::Wtv
            | Topic::Vector
            | Topic::Basis
            | Topic::Snell
            | Topic::Lens
            | Topic::Transform
            | Topic::SceneGraph
            | Topic::PointInPolygon
            | Topic::Slab
            | Topic::Intersect
            | Topic::CubeMap
            | Topic::Mipmap
            | Topic::Perspective => 2,
            Topic::Color
            | Topic::Phong
            | Topic::Vertex
            | Topic::Plane
            | Topic::RayTree
            | Topic::Texture => 3,
        }
    }
}

/// How hard a task is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Difficulty {
    /// The plain case, small numbers.
    WarmUp,
    /// What an exam asks.
    #[default]
    Exam,
    /// The cases that catch students out.
    Tricky,
}

impl Difficulty {
    /// All, easiest first.
    pub const ALL: [Difficulty; 3] = [Difficulty::WarmUp, Difficulty::Exam, Difficulty::Tricky];

    /// The catalogue key of its name.
    pub fn key(self) -> &'static str {
        match self {
            Difficulty::WarmUp => "trainer.level.warm_up",
            Difficulty::Exam => "trainer.level.exam",
            Difficulty::Tricky => "trainer.level.tricky",
        }
    }
}

/// One task: its topic, seed and difficulty, the `trace` command that computes it and the
/// question.
#[derive(Debug, Clone, PartialEq)]
pub struct Task {
    /// The task's id on a sheet (`bresenham-1`).
    pub id: String,
    /// The topic.
    pub topic: Topic,
    /// The seed the task was drawn from.
    pub seed: u64,
    /// Its difficulty.
    pub difficulty: Difficulty,
    /// `["trace", "<topic>", …]`.
    pub argv: Vec<String>,
    /// The question.
    pub question: Message,
}

/// The task of `topic` drawn from `seed`.
pub fn task(topic: Topic, seed: u64, difficulty: Difficulty) -> Task {
    let mut rng = Rng::new(seed);
    let Generated { argv, question } = generate::generate(topic, &mut rng, difficulty);
    Task {
        id: format!("{}-1", topic.name()),
        topic,
        seed,
        difficulty,
        argv,
        question,
    }
}

/// The tasks of one sheet: `count` per topic, in the order given, each drawn from a seed
/// derived from `seed`, the topic and its number.
pub fn exam(topics: &[Topic], seed: u64, count: u32, difficulty: Difficulty) -> Vec<Task> {
    let mut tasks = Vec::new();
    for &topic in topics {
        for k in 1..=u64::from(count) {
            let mut t = task(topic, Rng::derive(seed, topic.name(), k), difficulty);
            t.id = format!("{}-{k}", topic.name());
            tasks.push(t);
        }
    }
    tasks
}

/// What a cell of a task's table is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum CellRole {
    /// Given in the task (filled on both sheets).
    Given,
    /// Computed by the student; counts.
    Asked,
    /// Working (a formula with the numbers put in): empty on the task sheet, checked and
    /// counted only where the student wrote something.
    Working,
}

/// The tables of a trace a task asks for, in sheet order: always the main table first.
pub fn task_tables(topic: Topic, trace: &Trace) -> Vec<&Table> {
    let mut tables = vec![&trace.table];
    let extra: &[&str] = match topic {
        Topic::Scanline => &["edge_table"],
        Topic::Wtv | Topic::Transform => &["matrix"],
        Topic::Basis => &["matrix", "inverse"],
        Topic::SceneGraph => &["stack_at"],
        Topic::Huffman => &["codes"],
        _ => &[],
    };
    tables.extend(trace.tables.iter().filter(|t| {
        extra
            .iter()
            .any(|id| t.id == *id || t.id.starts_with(&format!("{id}_")))
    }));
    tables
}

/// The role of every cell of `table`, the `index`-th table of a task of `topic`.
pub fn roles(topic: Topic, index: usize, table: &Table) -> Vec<Vec<CellRole>> {
    let keys: Vec<&str> = table.columns.iter().map(|c| c.key.as_str()).collect();
    let given_cols: &[&str] = match (topic, index) {
        (Topic::Bresenham, 0) => &["i"],
        (Topic::Scanline, 0) => &["y"],
        (Topic::ClipLine | Topic::ClipPolygon | Topic::ClipHomogeneous, 0) => &["edge", "k"],
        (Topic::Wtv, 0) => &["i", "px", "py"],
        (Topic::Color, _) => &["leg", "quantity", "formula"],
        (Topic::Phong, _) => &["light", "quantity", "formula"],
        (Topic::Vertex, _) => &["space"],
        (
            Topic::Vector
            | Topic::Plane
            | Topic::Basis
            | Topic::Snell
            | Topic::Lens
            | Topic::Transform
            | Topic::Intersect
            | Topic::Perspective,
            0,
        ) => &["quantity", "formula"],
        (Topic::PointInPolygon, 0) => &["edge"],
        (Topic::Slab, 0) => &["axis", "v", "r"],
        (Topic::RayTree, 0) => &["node", "local", "ks", "kt"],
        // The walk's order is given; the matrices are the task.
        (Topic::SceneGraph, 0) => &["op", "node", "depth"],
        (Topic::Texture, 0) => &["tap"],
        (Topic::CubeMap, 0) => &["coord"],
        (Topic::Mipmap, 0) => &["level"],
        (Topic::Rle | Topic::Huffman, 0) => &["k"],
        (Topic::Huffman, _) => &["symbol", "count"],
        (Topic::Blend, 0) => &["channel"],
        (Topic::Primitives, 0) => &["t"],
        _ => &[],
    };
    let working_cols: &[&str] = match (topic, index) {
        (Topic::Scanline, 0) => &["intersections"],
        (Topic::Scanline, _) => &["k"],
        (Topic::ClipLine | Topic::ClipHomogeneous, 0) => &["decision", "case"],
        (Topic::Color, _)
        | (
            Topic::Vector
            | Topic::Plane
            | Topic::Basis
            | Topic::Snell
            | Topic::Lens
            | Topic::Transform
            | Topic::Intersect
            | Topic::RayTree,
            0,
        ) => &["substituted"],
        // The case is a short text of the course's conditions: checked where written.
        (Topic::PointInPolygon, 0) => &["case"],
        // The CTM of every operation is working towards the stack asked for.
        (Topic::SceneGraph, 0) => &["ctm"],
        (Topic::Texture, 0) => &["part"],
        (Topic::CubeMap, 0) => &["divided"],
        (Topic::Mipmap, 0) => &["texels_per_pixel"],
        // What a run saves follows from its count and code; the triangle's vertex names are
        // a convention of the strip's order.
        (Topic::Rle, 0) => &["saved"],
        (Topic::Primitives, 0) => &["vertices"],
        _ => &[],
    };
    table
        .rows
        .iter()
        .enumerate()
        .map(|(r, row)| {
            row.cells
                .iter()
                .enumerate()
                .map(|(c, value)| {
                    let key = keys.get(c).copied().unwrap_or("");
                    let given_here = match (topic, index) {
                        // The first pixel is the start point.
                        (Topic::Bresenham, 0) => r == 0 && (key == "x" || key == "y"),
                        // The input polygon meets the first clip edge.
                        (Topic::ClipPolygon, 0) => {
                            (key == "s" || key == "e")
                                && row.cells.first() == table.rows[0].cells.first()
                        }
                        // The model coordinates are the task's point; the first row of a
                        // colour trace is the colour given.
                        (Topic::Vertex | Topic::Color, 0) => r == 0,
                        _ => false,
                    };
                    // A dash is an answer where the scanline asks which edges come and go
                    // ("none"); elsewhere an empty cell has nothing to compute.
                    let nothing = matches!(value, crate::trace::Value::None)
                        || (is_blank(value) && topic != Topic::Scanline);
                    if nothing || given_cols.contains(&key) || given_here {
                        CellRole::Given
                    } else if working_cols.contains(&key) {
                        CellRole::Working
                    } else {
                        CellRole::Asked
                    }
                })
                .collect()
        })
        .collect()
}

/// A cell with nothing to compute (an empty text or a dash).
fn is_blank(v: &crate::trace::Value) -> bool {
    match v {
        crate::trace::Value::Text(t) => {
            let t = t.trim();
            t.is_empty() || t == "—"
        }
        _ => false,
    }
}

/// A table of a sheet: its id, the column labels and the cells as text.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SheetTable {
    /// The trace table's id.
    pub id: String,
    /// The column labels in the sheet's language.
    pub columns: Vec<String>,
    /// The cells, written as `trace … --format csv` writes them; empty where the student
    /// writes.
    pub rows: Vec<Vec<String>>,
}

/// A task on a sheet.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SheetTask {
    /// `bresenham-1`.
    pub id: String,
    /// The topic's `trace` name.
    pub topic: String,
    /// The argv of the `cg-workbench trace …` call that computes the task.
    pub command: Vec<String>,
    /// The question in the sheet's language.
    pub question: String,
    /// The tables, the trace's main table first.
    pub tables: Vec<SheetTable>,
}

/// An exam sheet (or a student's answers in its shape).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Sheet {
    /// [`SHEET_SCHEMA_VERSION`].
    pub schema_version: u32,
    /// The sheet's seed.
    pub seed: u64,
    /// `en` or `de`.
    pub lang: String,
    /// The tasks.
    pub tasks: Vec<SheetTask>,
}

/// The question of `task` in `lang`, with the places it asks for.
pub fn question_text(task: &Task, lang: Lang) -> String {
    let q = task.question.render(lang);
    match task.topic.places() {
        0 => format!("{q} {}", text("trainer.exact", lang)),
        p => format!(
            "{q} {}",
            Message::new("trainer.places")
                .arg("places", i64::from(p))
                .render(lang)
        ),
    }
}

/// The sheet form of `task` whose trace is `trace`: with `solutions` every cell filled,
/// otherwise the asked and working cells empty.
pub fn sheet_task(task: &Task, trace: &Trace, lang: Lang, solutions: bool) -> SheetTask {
    let tables = task_tables(task.topic, trace)
        .into_iter()
        .enumerate()
        .map(|(i, table)| {
            let roles = roles(task.topic, i, table);
            SheetTable {
                id: table.id.clone(),
                columns: table.columns.iter().map(|c| text(&c.label, lang)).collect(),
                rows: table
                    .rows
                    .iter()
                    .zip(&roles)
                    .map(|(row, roles)| {
                        row.cells
                            .iter()
                            .zip(roles)
                            .map(|(v, role)| {
                                if solutions || *role == CellRole::Given {
                                    crate::export::csv_value_in(v, 4, lang)
                                } else {
                                    String::new()
                                }
                            })
                            .collect()
                    })
                    .collect(),
            }
        })
        .collect();
    SheetTask {
        id: task.id.clone(),
        topic: task.topic.name().to_string(),
        command: task.argv.clone(),
        question: question_text(task, lang),
        tables,
    }
}
