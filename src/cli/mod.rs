//! The command line: `cg-workbench trace ...` runs the same core as the panels, without a window.
//!
//! Contract: a trace goes to stdout (or `-o FILE`) in the chosen format. Bad input prints one
//! line naming the problem to stderr and exits with status 2; a failed write exits with 1.

//!
//! Modules: [`trace`] (the `trace` command and its algorithms), [`render`] (`render`,
//! `bench`, `trace vertex`), [`input`] (reading untrusted files), [`numbers`] (the one
//! number grammar of every flag). `trace` uses `render` for `trace vertex`; `render` does not
//! use `trace`. [`install`] has `completions` and `man`, generated from this definition.

pub mod exam;
pub mod foundations;
pub mod input;
pub mod install;
pub mod numbers;
pub mod raytrace;
pub mod render;
pub mod storage;
pub mod texture;
pub mod trace;

pub use numbers::{
    NumberError, parse_colour, parse_floats, parse_int_pair, parse_num_pair, parse_numbers,
    parse_point4, parse_points2, parse_points4, parse_real, parse_rect, parse_size, parse_vec3,
};
pub use trace::{MatrixMapsArg, TraceArgs, TraceCommand, non_finite, parse_matrix, run_trace};

use anyhow::Context as _;
use cg_core::Explain;
use cg_core::{Format, Lang};
use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

/// The parsed command line.
#[derive(Debug, Parser)]
#[command(
    name = "cg-workbench",
    version,
    about = "Interactive teaching workbench for Computer Graphics I.\n\nWithout a subcommand the workbench window opens."
)]
pub struct Cli {
    /// What to run; none opens the window.
    #[command(subcommand)]
    pub command: Option<Command>,
    /// How the window is painted: OpenGL (glow) or wgpu (Vulkan, Metal, DirectX). Both work
    /// with a GPU; without one, software OpenGL paints several times faster than software
    /// Vulkan.
    #[arg(long, value_enum, default_value = "glow", global = false)]
    pub painter: PainterArg,
}

/// The window's painter (`--painter`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PainterArg {
    /// OpenGL through glow.
    Glow,
    /// wgpu.
    Wgpu,
}

impl From<PainterArg> for crate::Painter {
    fn from(p: PainterArg) -> Self {
        match p {
            PainterArg::Glow => crate::Painter::Glow,
            PainterArg::Wgpu => crate::Painter::Wgpu,
        }
    }
}

/// The subcommands.
#[derive(Debug, Subcommand)]
#[allow(clippy::large_enum_variant)] // parsed once per run
pub enum Command {
    /// Run an algorithm and print its trace.
    Trace(TraceArgs),
    /// Render a mesh or a built-in scene with the software pipeline into a PNG.
    Render(render::RenderArgs),
    /// Measure the renderer on the bench scene.
    Bench(render::BenchArgs),
    /// Write an exercise sheet of seeded tasks (JSON, Markdown or LaTeX), with or without the
    /// solutions.
    Exam(exam::ExamArgs),
    /// Check a student's answers (the exam's JSON with the cells filled in) cell by cell.
    Check(exam::CheckArgs),
    /// Print a shell completion script (bash, zsh, fish or powershell) to stdout.
    Completions(install::CompletionsArgs),
    /// Print the man page (roff) to stdout, or write one page per subcommand with --dir.
    Man(install::ManArgs),
}

/// Options shared by every trace.
#[derive(Debug, Args, Clone)]
pub struct OutputArgs {
    /// Output format: text, json, md, csv or tex. `trace quantize` also takes its pixel
    /// format here (rgb565); both may be given (the flag repeated).
    #[arg(long = "format", value_enum, global = true, action = clap::ArgAction::Append)]
    pub formats: Vec<FormatArg>,
    /// Language of headers and explanations.
    #[arg(long, value_enum, default_value = "en", global = true)]
    pub lang: LangArg,
    /// Decimal places for decimals.
    #[arg(long, default_value_t = 4, global = true, value_parser = clap::value_parser!(u8).range(0..=12))]
    pub decimals: u8,
    /// Write to FILE instead of stdout.
    #[arg(short = 'o', long = "output", value_name = "FILE", global = true)]
    pub out: Option<PathBuf>,
}

impl OutputArgs {
    /// The output format: the last one given, text by default.
    pub fn format(&self) -> FormatArg {
        self.formats
            .iter()
            .rev()
            .copied()
            .find(|f| *f != FormatArg::Rgb565)
            .unwrap_or(FormatArg::Text)
    }

    /// Whether a pixel format (rgb565) was given.
    pub fn pixel_format(&self) -> bool {
        self.formats.contains(&FormatArg::Rgb565)
    }
}

/// `--format`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// Aligned plain text.
    Text,
    /// Versioned JSON (loads back with --load).
    Json,
    /// Markdown tables.
    Md,
    /// CSV.
    Csv,
    /// LaTeX booktabs.
    Tex,
    /// Not an output format: the pixel format of `trace quantize` (16-bit high colour).
    Rgb565,
}

impl From<FormatArg> for Format {
    fn from(f: FormatArg) -> Self {
        match f {
            // `OutputArgs::format` never gives Rgb565; a trace prints as text by default.
            FormatArg::Text | FormatArg::Rgb565 => Format::Text,
            FormatArg::Json => Format::Json,
            FormatArg::Md => Format::Md,
            FormatArg::Csv => Format::Csv,
            FormatArg::Tex => Format::Tex,
        }
    }
}

/// `--lang`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum LangArg {
    /// English.
    En,
    /// German.
    De,
}

impl From<LangArg> for Lang {
    fn from(l: LangArg) -> Self {
        match l {
            LangArg::En => Lang::En,
            LangArg::De => Lang::De,
        }
    }
}

/// A failure of a command: bad input (exit 2) or a failed write (exit 1).
#[derive(Debug)]
pub enum Failure {
    /// The user's input is unusable (the message in English only).
    Input(String),
    /// The user's input is unusable, said in English and in German.
    Refused {
        /// English.
        en: String,
        /// German.
        de: String,
    },
    /// The user's input is unusable, said by a core error's catalogue message.
    Core(cg_core::Message),
    /// Something else went wrong.
    Other(anyhow::Error),
}

impl From<NumberError> for Failure {
    fn from(e: NumberError) -> Self {
        Failure::Refused { en: e.en, de: e.de }
    }
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Failure::Other(e)
    }
}

impl Failure {
    /// Bad input, said in English and in German.
    pub fn refused(en: impl Into<String>, de: impl Into<String>) -> Self {
        Failure::Refused {
            en: en.into(),
            de: de.into(),
        }
    }

    /// A core error, by its catalogue message: printed in the chosen language.
    pub fn core(message: cg_core::Message) -> Self {
        Failure::Core(message)
    }

    /// A core error, by the catalogue message it explains itself with (for `map_err`, which
    /// hands the error over by value).
    #[allow(clippy::needless_pass_by_value)]
    pub fn explained(error: impl cg_core::Explain) -> Self {
        Failure::Core(error.message())
    }

    /// A mesh that cannot be used, in both languages, prefixed with its file.
    pub fn mesh(path: &std::path::Path, e: &cg_core::render::MeshError) -> Self {
        Failure::file(path, &e.message())
    }

    /// A core error about a file, prefixed with the file's name.
    pub fn file(path: &std::path::Path, message: &cg_core::Message) -> Self {
        Failure::refused(
            format!("{}: {}", path.display(), message.render(Lang::En)),
            format!("{}: {}", path.display(), message.render(Lang::De)),
        )
    }

    /// The exit status: 2 for bad input, 1 for anything else.
    pub fn exit_status(&self) -> u8 {
        match self {
            Failure::Input(_) | Failure::Refused { .. } | Failure::Core(_) => 2,
            Failure::Other(_) => 1,
        }
    }

    /// The one line printed to stderr, in `lang` where the message has a German form.
    /// Control characters of the input echoed in it (a newline in a path or a value) are
    /// escaped, so the message is always one line.
    pub fn line(&self, lang: Lang) -> String {
        let prefix = lang.pick("error", "Fehler");
        let message = match self {
            Failure::Input(m) => m.clone(),
            Failure::Refused { en, de } => lang.pick(en, de).to_string(),
            Failure::Core(m) => m.render(lang),
            Failure::Other(e) => format!("{e:#}"),
        };
        one_line(&format!("{prefix}: {message}"))
    }
}

/// `s` with every control character (newline, carriage return, tab, the Unicode line and
/// paragraph separators, ...) written as its Rust escape (`\n`), so it prints as one line.
pub fn one_line(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_control() || matches!(c, '\u{2028}' | '\u{2029}') {
            out.extend(c.escape_debug());
        } else {
            out.push(c);
        }
    }
    out
}

impl Command {
    /// The language chosen for this command's output and messages.
    pub fn lang(&self) -> Lang {
        match self {
            Command::Trace(a) => a.output.lang.into(),
            Command::Render(a) => a.lang.into(),
            Command::Bench(a) => a.lang.into(),
            Command::Exam(a) => a.lang.into(),
            Command::Check(a) => a.lang.into(),
            Command::Completions(_) | Command::Man(_) => Lang::En,
        }
    }
}

/// Runs a parsed subcommand.
pub fn run(command: &Command) -> Result<(), Failure> {
    match command {
        Command::Trace(args) => run_trace(args),
        Command::Render(args) => render::run_render(args),
        Command::Bench(args) => render::run_bench(args),
        Command::Exam(args) => exam::run_exam(args),
        Command::Check(args) => exam::run_check(args),
        Command::Completions(args) => install::run_completions(args),
        Command::Man(args) => install::run_man(args),
    }
}

pub(crate) fn write_output(path: Option<&std::path::Path>, text: &str) -> anyhow::Result<()> {
    use std::io::Write as _;
    if let Some(p) = path {
        return std::fs::write(p, text).with_context(|| format!("cannot write {}", p.display()));
    }
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .context("cannot write to stdout")?;
    if !text.ends_with('\n') {
        out.write_all(b"\n").context("cannot write to stdout")?;
    }
    Ok(())
}
