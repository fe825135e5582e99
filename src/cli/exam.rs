//! The trainer on the command line: `exam` writes a sheet of seeded tasks (JSON, Markdown or
//! LaTeX, with or without the solutions), `check` marks a student's answers against it.
//!
//! Every task's `command` is the argv of the `trace` call that computes it; both commands run
//! it again through [`super::trace::replay`], so a sheet and its check always agree with
//! `cg-workbench trace`.

use super::{Failure, LangArg, write_output};
use cg_core::Lang;
use cg_core::trainer::{
    self, Difficulty, SHEET_SCHEMA_VERSION, Sheet, SheetTask, Task, TaskReport, Topic,
};
use clap::{Args, ValueEnum};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The most tasks per topic on one sheet.
pub const MAX_COUNT: u32 = 50;

/// `cg-workbench exam`.
#[derive(Debug, Args)]
pub struct ExamArgs {
    /// The topics, comma-separated trace algorithm names: bresenham, scanline, clip-line,
    /// clip-polygon, clip-homogeneous, wtv, color, phong, vertex, vector, plane, basis, snell,
    /// lens, transform, point-in-polygon, slab, intersect (a ray and a sphere), ray-tree, rle,
    /// huffman, blend, primitives.
    #[arg(long, value_name = "T1,T2,...")]
    pub topics: String,
    /// The sheet's seed (a non-negative integer). The same arguments give the same sheet, byte
    /// for byte.
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub seed: String,
    /// Tasks per topic (1–50) [default: 1].
    #[arg(long, value_name = "K", allow_hyphen_values = true)]
    pub count: Option<String>,
    /// How hard the tasks are.
    #[arg(long, value_enum, default_value = "exam")]
    pub difficulty: DifficultyArg,
    /// Language of the questions and headers.
    #[arg(long, value_enum, default_value = "en")]
    pub lang: LangArg,
    /// json: the machine-readable sheet (`check` reads it); md: a printable Markdown sheet
    /// (with -o, the pictures are written next to it as SVG files); tex: a LaTeX document
    /// with `TikZ` pictures (compiles with pdflatex).
    #[arg(long, value_enum, default_value = "json")]
    pub format: SheetFormat,
    /// Fill every cell (the lecturer's solution sheet); without it the cells a student
    /// computes are empty.
    #[arg(long)]
    pub solutions: bool,
    /// Write to FILE instead of stdout.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// `exam --difficulty`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum DifficultyArg {
    /// The plain case with small numbers.
    WarmUp,
    /// What an exam asks (default).
    Exam,
    /// The cases that catch students out.
    Tricky,
}

impl From<DifficultyArg> for Difficulty {
    fn from(d: DifficultyArg) -> Self {
        match d {
            DifficultyArg::WarmUp => Difficulty::WarmUp,
            DifficultyArg::Exam => Difficulty::Exam,
            DifficultyArg::Tricky => Difficulty::Tricky,
        }
    }
}

/// `exam --format`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SheetFormat {
    /// The sheet as JSON.
    Json,
    /// A printable Markdown sheet.
    Md,
    /// A LaTeX document.
    Tex,
}

/// `cg-workbench check`.
#[derive(Debug, Args)]
#[command(after_help = CHECK_RULES)]
pub struct CheckArgs {
    /// The sheet written by `exam --format json` (with or without --solutions).
    #[arg(long, value_name = "EXAM.json")]
    pub exam: PathBuf,
    /// The exam's JSON with the student's cells filled in.
    #[arg(long, value_name = "ANSWERS.json")]
    pub answers: PathBuf,
    /// json: one object with a report per task and the score; text: a line per task.
    #[arg(long, value_enum, default_value = "json")]
    pub format: CheckFormat,
    /// Language of the explanations.
    #[arg(long, value_enum, default_value = "en")]
    pub lang: LangArg,
}

/// What counts as right, for `check --help`.
const CHECK_RULES: &str = "What counts as right: any equal form of a number (4, 4.0, \" 4 \"; 7/3, 14/6; \
a decimal comma in a single number); a decimal within half a unit of the task's stated places \
where the value is not exact in decimals; integers exactly; hues modulo 360° and \"undefined\" \
where the hue is undefined; tuples with or without spaces and brackets (commas, or semicolons \
with decimal commas); labels (E/NE, in → out, innen → außen, ✓/ja/yes) case-insensitively; the edges taken in or \
removed at a scanline in any order; run-length and Huffman codes and symbols exactly as \
written (4A is not 4a, 010 is not 10). \
An empty cell the student must compute counts as wrong; an empty working cell (a formula with \
the numbers put in) does not count.";

/// `check --format`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CheckFormat {
    /// JSON.
    Json,
    /// Lines of text.
    Text,
}

fn parse_topics(list: &str) -> Result<Vec<Topic>, Failure> {
    let mut topics = Vec::new();
    for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        let Some(t) = Topic::from_name(name) else {
            return Err(Failure::refused(
                format!(
                    "--topics: unknown topic \"{name}\"; the topics are {}",
                    Topic::names()
                ),
                format!(
                    "--topics: unbekanntes Thema \"{name}\"; die Themen sind {}",
                    Topic::names()
                ),
            ));
        };
        topics.push(t);
    }
    if topics.is_empty() {
        return Err(Failure::refused(
            format!("--topics: name at least one topic of {}", Topic::names()),
            format!("--topics: mindestens ein Thema nennen: {}", Topic::names()),
        ));
    }
    Ok(topics)
}

fn parse_whole(flag: &str, text: &str, max: u64) -> Result<u64, Failure> {
    let t = text.trim();
    match t.parse::<u64>() {
        Ok(n) if n <= max => Ok(n),
        _ => Err(Failure::refused(
            format!("{flag}: \"{t}\" is not a whole number from 0 to {max}"),
            format!("{flag}: \"{t}\" ist keine ganze Zahl von 0 bis {max}"),
        )),
    }
}

/// The tasks of a sheet and their traces.
fn build(
    topics: &[Topic],
    seed: u64,
    count: u32,
    difficulty: Difficulty,
) -> Result<Vec<(Task, cg_core::Trace)>, Failure> {
    trainer::exam(topics, seed, count, difficulty)
        .into_iter()
        .map(|t| {
            let trace = super::trace::replay(&t.argv)?;
            Ok((t, trace))
        })
        .collect()
}

/// Runs `exam`.
pub fn run_exam(a: &ExamArgs) -> Result<(), Failure> {
    let topics = parse_topics(&a.topics)?;
    let seed = parse_whole("--seed", &a.seed, u64::MAX)?;
    let count = match &a.count {
        Some(c) => {
            let n = parse_whole("--count", c, u64::from(MAX_COUNT))?;
            if n == 0 {
                return Err(Failure::refused(
                    format!("--count: \"{c}\" is not a whole number from 1 to {MAX_COUNT}"),
                    format!("--count: \"{c}\" ist keine ganze Zahl von 1 bis {MAX_COUNT}"),
                ));
            }
            n as u32
        }
        None => 1,
    };
    let lang: Lang = a.lang.into();
    let built = build(&topics, seed, count, a.difficulty.into())?;
    let sheet = Sheet {
        schema_version: SHEET_SCHEMA_VERSION,
        seed,
        lang: lang.code().to_string(),
        tasks: built
            .iter()
            .map(|(t, trace)| trainer::sheet_task(t, trace, lang, a.solutions))
            .collect(),
    };
    let tasks: Vec<Task> = built.into_iter().map(|(t, _)| t).collect();
    let text = match a.format {
        SheetFormat::Json => {
            let mut s = serde_json::to_string_pretty(&sheet)
                .map_err(|e| Failure::Other(anyhow::anyhow!("cannot write the sheet: {e}")))?;
            s.push('\n');
            s
        }
        SheetFormat::Tex => trainer::sheet::latex(&sheet, &tasks, lang, a.solutions),
        SheetFormat::Md => {
            let stem = a.out.as_deref().map(figure_stem);
            if let Some((dir, stem)) = &stem {
                for (i, t) in tasks.iter().enumerate() {
                    if let Some(f) = trainer::sheet::figure(t) {
                        let path = dir.join(format!("{stem}-{}.svg", sheet.tasks[i].id));
                        write_output(Some(&path), &trainer::sheet::svg(&f))?;
                    }
                }
            }
            let name = |i: usize| {
                stem.as_ref()
                    .map(|(_, stem)| format!("{stem}-{}.svg", sheet.tasks[i].id))
            };
            trainer::sheet::markdown(&sheet, &tasks, lang, a.solutions, &name)
        }
    };
    write_output(a.out.as_deref(), &text)?;
    Ok(())
}

/// The folder and file stem of the sheet's pictures: `sheet.md` → `sheet-<task>.svg` beside it.
fn figure_stem(out: &Path) -> (PathBuf, String) {
    let dir = out.parent().map(Path::to_path_buf).unwrap_or_default();
    let stem = out
        .file_stem()
        .map_or_else(|| "sheet".to_string(), |s| s.to_string_lossy().into_owned());
    (dir, stem)
}

fn read_sheet(path: &Path, what: (&str, &str)) -> Result<Sheet, Failure> {
    let bytes = super::input::read_limited(path, super::input::MAX_TRACE_BYTES, what)?;
    let text = String::from_utf8(bytes).map_err(|_| {
        Failure::refused(
            format!(
                "{}: not an exam sheet: the text is not UTF-8",
                path.display()
            ),
            format!(
                "{}: kein Übungsblatt: der Text ist kein UTF-8",
                path.display()
            ),
        )
    })?;
    let sheet: Sheet = serde_json::from_str(&text).map_err(|e| {
        Failure::refused(
            format!("{}: not an exam sheet: {e}", path.display()),
            format!("{}: kein Übungsblatt: {e}", path.display()),
        )
    })?;
    if sheet.schema_version > SHEET_SCHEMA_VERSION {
        return Err(Failure::refused(
            format!(
                "{}: sheet schema version {} is newer than this program's {SHEET_SCHEMA_VERSION}",
                path.display(),
                sheet.schema_version
            ),
            format!(
                "{}: die Schema-Version {} des Blatts ist neuer als die dieses Programms ({SHEET_SCHEMA_VERSION})",
                path.display(),
                sheet.schema_version
            ),
        ));
    }
    Ok(sheet)
}

fn mismatch(en: &str, de: &str) -> Failure {
    Failure::refused(
        format!("the answers do not match the exam: {en}"),
        format!("die Antworten passen nicht zum Übungsblatt: {de}"),
    )
}

/// Checks one task of the answers against the exam's task.
fn check_one(exam: &SheetTask, answers: &SheetTask, lang: Lang) -> Result<TaskReport, Failure> {
    if exam.id != answers.id || exam.command != answers.command {
        return Err(mismatch(
            &format!("task {} is not task {}", answers.id, exam.id),
            &format!("Aufgabe {} ist nicht Aufgabe {}", answers.id, exam.id),
        ));
    }
    let Some(topic) = Topic::from_name(&exam.topic) else {
        return Err(mismatch(
            &format!("unknown topic \"{}\"", exam.topic),
            &format!("unbekanntes Thema \"{}\"", exam.topic),
        ));
    };
    let trace = super::trace::replay(&exam.command)?;
    let tables = trainer::task_tables(topic, &trace);
    if answers.tables.len() != tables.len() || exam.tables.len() != tables.len() {
        return Err(mismatch(
            &format!(
                "task {} has {} tables, not {}",
                exam.id,
                tables.len(),
                answers.tables.len()
            ),
            &format!(
                "Aufgabe {} hat {} Tabellen, nicht {}",
                exam.id,
                tables.len(),
                answers.tables.len()
            ),
        ));
    }
    for (i, (want, got)) in tables.iter().zip(&answers.tables).enumerate() {
        let shape_ok = got.rows.len() == want.rows.len()
            && got.rows.iter().all(|r| r.len() == want.columns.len());
        if got.id != want.id || !shape_ok {
            return Err(mismatch(
                &format!(
                    "table {i} of task {} must have {} rows of {} cells",
                    exam.id,
                    want.rows.len(),
                    want.columns.len()
                ),
                &format!(
                    "Tabelle {i} der Aufgabe {} muss {} Zeilen mit je {} Zellen haben",
                    exam.id,
                    want.rows.len(),
                    want.columns.len()
                ),
            ));
        }
    }
    let grids: Vec<Vec<Vec<String>>> = answers.tables.iter().map(|t| t.rows.clone()).collect();
    Ok(trainer::check_task(&exam.id, topic, &trace, &grids, lang))
}

/// The report of `check`.
#[derive(Debug, serde::Serialize)]
struct CheckReport {
    tasks: Vec<TaskReport>,
    score: f64,
}

/// Runs `check`.
pub fn run_check(a: &CheckArgs) -> Result<(), Failure> {
    let lang: Lang = a.lang.into();
    let exam = read_sheet(&a.exam, ("exam", "Übungsblatt"))?;
    let answers = read_sheet(&a.answers, ("answers", "Antworten"))?;
    if exam.tasks.len() != answers.tasks.len() {
        return Err(mismatch(
            &format!("{} tasks, not {}", exam.tasks.len(), answers.tasks.len()),
            &format!(
                "{} Aufgaben, nicht {}",
                exam.tasks.len(),
                answers.tasks.len()
            ),
        ));
    }
    let tasks = exam
        .tasks
        .iter()
        .zip(&answers.tasks)
        .map(|(e, g)| check_one(e, g, lang))
        .collect::<Result<Vec<_>, _>>()?;
    let (cells, right) = tasks
        .iter()
        .fold((0, 0), |(c, r), t| (c + t.cells, r + t.right));
    let score = if cells == 0 {
        1.0
    } else {
        right as f64 / cells as f64
    };
    let report = CheckReport { tasks, score };
    let text = match a.format {
        CheckFormat::Json => {
            let mut s = serde_json::to_string_pretty(&report)
                .map_err(|e| Failure::Other(anyhow::anyhow!("cannot write the report: {e}")))?;
            s.push('\n');
            s
        }
        CheckFormat::Text => {
            let mut s = String::new();
            for t in &report.tasks {
                let mark = if t.correct { "✓" } else { "✗" };
                let _ = write!(s, "{mark} {}: {}/{}", t.id, t.right, t.cells);
                if let Some(w) = &t.first_wrong {
                    let _ = write!(
                        s,
                        " — {} {}, {} {}, {} {}: {}",
                        lang.pick("table", "Tabelle"),
                        w.table,
                        lang.pick("row", "Zeile"),
                        w.row,
                        lang.pick("column", "Spalte"),
                        w.column,
                        w.explanation
                    );
                }
                s.push('\n');
            }
            let _ = writeln!(
                s,
                "{}: {:.1} % ({right}/{cells})",
                lang.pick("score", "Punkte"),
                100.0 * score
            );
            s
        }
    };
    write_output(None, &text)?;
    Ok(())
}
