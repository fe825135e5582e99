//! What installing the workbench on a desktop needs from the command line, generated from the
//! clap definition ([`super::Cli`]) so it never falls behind the flags: `completions SHELL`
//! (a completion script for bash, zsh, fish or `PowerShell`) and `man` (the roff man page,
//! or with `--dir` one page for the program and one for every subcommand).

use super::{Cli, Failure, write_output};
use anyhow::Context as _;
use clap::{Args, CommandFactory as _, ValueEnum};
use std::path::{Path, PathBuf};

/// The name the program is installed and completed under.
pub const BIN_NAME: &str = "cg-workbench";

/// `cg-workbench completions`.
#[derive(Debug, Args)]
#[command(
    after_help = "Install (as the Debian package does):\n  bash: cg-workbench completions bash > /usr/share/bash-completion/completions/cg-workbench\n  zsh:  cg-workbench completions zsh > /usr/share/zsh/vendor-completions/_cg-workbench\n  fish: cg-workbench completions fish > /usr/share/fish/vendor_completions.d/cg-workbench.fish"
)]
pub struct CompletionsArgs {
    /// The shell to complete in.
    #[arg(value_enum)]
    pub shell: ShellArg,
}

/// `completions SHELL`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ShellArg {
    /// Bash (bash-completion).
    Bash,
    /// Zsh.
    Zsh,
    /// Fish.
    Fish,
    /// `PowerShell`.
    #[value(name = "powershell")]
    PowerShell,
}

impl From<ShellArg> for clap_complete::Shell {
    fn from(s: ShellArg) -> Self {
        match s {
            ShellArg::Bash => clap_complete::Shell::Bash,
            ShellArg::Zsh => clap_complete::Shell::Zsh,
            ShellArg::Fish => clap_complete::Shell::Fish,
            ShellArg::PowerShell => clap_complete::Shell::PowerShell,
        }
    }
}

/// `cg-workbench man`.
#[derive(Debug, Args)]
pub struct ManArgs {
    /// Write the pages into DIR instead of printing the main page: cg-workbench.1 and one page
    /// per subcommand (cg-workbench-trace.1, cg-workbench-trace-bresenham.1, ...).
    #[arg(long, value_name = "DIR")]
    pub dir: Option<PathBuf>,
}

/// The completion script for `shell`.
pub fn completion_script(shell: ShellArg) -> Result<String, Failure> {
    let mut buf = Vec::new();
    clap_complete::generate(
        clap_complete::Shell::from(shell),
        &mut Cli::command(),
        BIN_NAME,
        &mut buf,
    );
    let script = String::from_utf8(buf).context("the completion script is not UTF-8")?;
    Ok(match shell {
        ShellArg::Bash => bash_states_fixed(&script),
        ShellArg::Zsh | ShellArg::Fish | ShellArg::PowerShell => script,
    })
}

/// The bash script with its `case` arms spelled the way its dispatch loop spells the state.
/// `clap_complete`'s bash generator (4.6) writes the state of `cg-workbench trace` as
/// `cg__workbench__subcmd__trace` in the loop but labels the arm
/// `cg__subcmd__workbench__subcmd__trace` (the bin name's hyphen escaped like a subcommand
/// separator), so no subcommand's flags or algorithms would ever complete (clap issue 6421,
/// for every bin name with a hyphen). Once clap spells both alike this changes nothing.
fn bash_states_fixed(script: &str) -> String {
    let wrong = format!("{}__subcmd__", BIN_NAME.replace('-', "__subcmd__"));
    let right = format!("{}__subcmd__", BIN_NAME.replace('-', "__"));
    script.replace(&wrong, &right)
}

/// The clap command the man pages describe: the real one without clap's `help` subcommand,
/// which has no page of its own (`--help` is listed with every command).
fn man_command() -> clap::Command {
    let mut cmd = Cli::command().disable_help_subcommand(true);
    cmd.build();
    cmd
}

/// One man page (section 1) for `cmd`, titled with its display name in capitals
/// (`CG-WORKBENCH`, `CG-WORKBENCH-TRACE`).
///
/// The page starts with its `.TH` line, written here with every field quoted: `clap_mangen`
/// puts the `roff` crate's string definitions before it and leaves an empty date out
/// unquoted, which shifts the source into the date's place. `SOURCE_DATE_EPOCH` (seconds, as
/// reproducible builds set it) gives the date; without it the date is empty.
fn render_page(cmd: &clap::Command) -> Result<String, Failure> {
    let name = cmd.get_display_name().unwrap_or_else(|| cmd.get_name());
    let source = format!("{BIN_NAME} {}", env!("CARGO_PKG_VERSION"));
    let man = clap_mangen::Man::new(cmd.clone());
    let mut buf = Vec::new();
    man.render(&mut buf).context("cannot render the man page")?;
    let rendered = String::from_utf8(buf).context("the man page is not UTF-8")?;
    let date = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok())
        .map(iso_date)
        .unwrap_or_default();
    let quoted = |s: &str| format!("\"{}\"", s.replace('"', "'"));
    let mut page = format!(
        ".TH {} 1 {} {} {}\n",
        quoted(&name.to_uppercase()),
        quoted(&date),
        quoted(&source),
        quoted("cg-workbench manual"),
    );
    for line in rendered.lines().filter(|l| !l.starts_with(".TH ")) {
        page.push_str(line);
        page.push('\n');
    }
    Ok(page)
}

/// The UTC date `YYYY-MM-DD` of `seconds` after the Unix epoch (the proleptic Gregorian
/// calendar; H. Hinnant's `civil_from_days`).
fn iso_date(seconds: i64) -> String {
    let z = seconds.div_euclid(86_400) + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097; // [0, 146096]
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365; // [0, 399]
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100); // [0, 365]
    let mp = (5 * doy + 2) / 153; // [0, 11], March first
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}")
}

/// The main man page (`cg-workbench.1`): synopsis, description, options and the list of
/// subcommands, each naming its own page.
pub fn man_page() -> Result<String, Failure> {
    render_page(&man_command())
}

/// Every man page, as (file name, roff text): the main page first, then one per subcommand at
/// every level, depth first (`cg-workbench-trace.1`, `cg-workbench-trace-bresenham.1`, ...).
pub fn man_pages() -> Result<Vec<(String, String)>, Failure> {
    fn walk(cmd: &clap::Command, out: &mut Vec<(String, String)>) -> Result<(), Failure> {
        let name = cmd.get_display_name().unwrap_or_else(|| cmd.get_name());
        out.push((format!("{name}.1"), render_page(cmd)?));
        for sub in cmd.get_subcommands().filter(|s| !s.is_hide_set()) {
            walk(sub, out)?;
        }
        Ok(())
    }
    let mut pages = Vec::new();
    walk(&man_command(), &mut pages)?;
    Ok(pages)
}

/// Runs `completions`: the script on stdout.
pub fn run_completions(args: &CompletionsArgs) -> Result<(), Failure> {
    write_output(None, &completion_script(args.shell)?)?;
    Ok(())
}

/// Runs `man`: the main page on stdout, or every page written into `--dir`.
pub fn run_man(args: &ManArgs) -> Result<(), Failure> {
    match &args.dir {
        None => write_output(None, &man_page()?)?,
        Some(dir) => write_pages(dir)?,
    }
    Ok(())
}

/// Writes every page of [`man_pages`] into `dir` (created if missing).
fn write_pages(dir: &Path) -> Result<(), Failure> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    for (file, text) in man_pages()? {
        write_output(Some(&dir.join(file)), &text)?;
    }
    Ok(())
}
