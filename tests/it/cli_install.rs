//! Command-line contract of `completions SHELL` and `man`: generated from the clap definition,
//! so they name the real subcommands; bad input is one line and exit status 2.

use crate::common::run_cli as run;

/// The root's subcommands (clap's `help` aside).
const SUBCOMMANDS: [&str; 7] = [
    "trace",
    "render",
    "bench",
    "exam",
    "check",
    "completions",
    "man",
];

fn completions(shell: &str) -> String {
    let (code, out, err) = run(&["completions", shell]);
    assert_eq!(code, 0, "{shell}: {err}");
    assert!(err.is_empty(), "{shell}: {err}");
    assert!(
        out.len() > 1000,
        "{shell}: a whole script, got {} bytes",
        out.len()
    );
    out
}

#[test]
fn completions_name_the_real_subcommands() {
    for shell in ["bash", "zsh", "fish", "powershell"] {
        let script = completions(shell);
        for word in SUBCOMMANDS
            .iter()
            .chain(&["bresenham", "clip-line", "painter"])
        {
            assert!(script.contains(word), "{shell}: '{word}' missing");
        }
    }
}

#[test]
fn completion_scripts_register_for_the_binary() {
    let bash = completions("bash");
    assert!(
        bash.starts_with("_cg__workbench() {"),
        "bash: no completion function"
    );
    assert!(
        bash.lines().map(str::trim).any(|l| {
            l.starts_with("complete -F _cg__workbench ") && l.ends_with(" cg-workbench")
        }),
        "bash: no `complete -F _cg__workbench ... cg-workbench` line"
    );
    // Every state the dispatch loop reaches has its case arm (clap_complete's bash generator
    // misspells the arms for bin names with a hyphen; `completions` corrects that).
    assert!(
        !bash.contains("cg__subcmd__workbench"),
        "bash: misspelt states"
    );
    for state in [
        "cg__workbench__subcmd__trace",
        "cg__workbench__subcmd__trace__subcmd__clip__subcmd__line",
    ] {
        assert!(
            bash.contains(&format!("cmd=\"{state}\"")),
            "bash: {state} not reached"
        );
        assert!(
            bash.lines().any(|l| l.trim() == format!("{state})")),
            "bash: no case arm for {state}"
        );
    }
    let zsh = completions("zsh");
    assert_eq!(zsh.lines().next(), Some("#compdef cg-workbench"));
    let fish = completions("fish");
    assert!(
        fish.lines()
            .any(|l| l.starts_with("complete -c cg-workbench ")),
        "fish: no `complete -c cg-workbench` line"
    );
    let ps = completions("powershell");
    assert!(
        ps.contains("Register-ArgumentCompleter -Native -CommandName 'cg-workbench'"),
        "powershell: no completer registered"
    );
}

/// What bash completes for the words `line` (the last one being completed, as after a Tab),
/// with `script` (the output of `completions bash`) sourced: `COMPREPLY`, in order.
fn bash_complete(script: &std::path::Path, line: &[&str]) -> Vec<String> {
    const PROGRAM: &str = r#"source "$1" || exit 9
shift
COMP_WORDS=("$@")
COMP_CWORD=$(($# - 1))
COMP_LINE="$*"
COMP_POINT=${#COMP_LINE}
_cg__workbench cg-workbench "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
printf '%s\n' "${COMPREPLY[@]}"
"#;
    let out = std::process::Command::new("bash")
        .args(["--norc", "--noprofile", "-c", PROGRAM, "bash"])
        .arg(script)
        .args(line)
        .output()
        .expect("bash runs");
    assert!(
        out.status.success(),
        "{line:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter(|w| !w.is_empty())
        .map(str::to_string)
        .collect()
}

#[test]
fn bash_completes_subcommands_flags_and_values() {
    let dir = tempfile::tempdir().expect("temp dir");
    let script = dir.path().join("cg-workbench.bash");
    std::fs::write(&script, completions("bash")).expect("write the script");
    let words = |w: &[&str]| w.iter().map(ToString::to_string).collect::<Vec<_>>();
    assert_eq!(
        bash_complete(&script, &["cg-workbench", "tr"]),
        words(&["trace"])
    );
    let all = bash_complete(&script, &["cg-workbench", ""]);
    for sub in SUBCOMMANDS {
        assert!(all.iter().any(|w| w == sub), "'{sub}' not offered: {all:?}");
    }
    assert_eq!(
        bash_complete(&script, &["cg-workbench", "completions", "p"]),
        words(&["powershell"])
    );
    assert_eq!(
        bash_complete(&script, &["cg-workbench", "trace", "bres"]),
        words(&["bresenham"])
    );
    // A subcommand's own flags and values, two levels down.
    let flags = bash_complete(&script, &["cg-workbench", "trace", "bresenham", "--"]);
    for flag in ["--from", "--to", "--ties", "--format", "--lang"] {
        assert!(
            flags.iter().any(|w| w == flag),
            "'{flag}' not offered: {flags:?}"
        );
    }
    assert_eq!(
        bash_complete(
            &script,
            &["cg-workbench", "trace", "bresenham", "--lang", ""]
        ),
        words(&["en", "de"])
    );
    assert_eq!(
        bash_complete(&script, &["cg-workbench", "render", "--shadi"]),
        words(&["--shading"])
    );
}

#[test]
fn unknown_or_missing_shell_is_one_line_and_status_2() {
    let (code, out, err) = run(&["completions", "tcsh"]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(out.is_empty(), "{out}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("'tcsh'"), "{err}");
    assert!(err.contains("bash, zsh, fish, powershell"), "{err}");
    let (code, out, err) = run(&["completions"]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(out.is_empty(), "{out}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("<SHELL>"), "{err}");
}

/// Roff text with its escaped hyphens (`\-`) plain, for searching.
fn unescaped(roff: &str) -> String {
    roff.replace("\\-", "-")
}

/// The arguments of the `.TH` line `line`, quotes removed.
fn th_arguments(line: &str) -> Vec<String> {
    let rest = line.strip_prefix(".TH ").expect("a .TH line");
    let mut args = Vec::new();
    let mut chars = rest.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            ' ' => {}
            '"' => args.push(chars.by_ref().take_while(|&c| c != '"').collect()),
            c => {
                let mut word = c.to_string();
                while let Some(&n) = chars.peek() {
                    if n == ' ' {
                        break;
                    }
                    word.push(n);
                    chars.next();
                }
                args.push(word);
            }
        }
    }
    args
}

#[test]
fn man_page_has_a_title_header_and_lists_the_subcommands() {
    let (code, out, err) = run(&["man"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "{err}");
    let page = unescaped(&out);
    let first = page.lines().next().expect("a first line");
    let th = th_arguments(first);
    assert_eq!(th[0], "CG-WORKBENCH", "{first}");
    assert_eq!(th.len(), 5, "title, section, date, source, manual: {first}");
    assert_eq!(th[1], "1", "{first}");
    assert_eq!(th[4], "cg-workbench manual", "{first}");
    assert_eq!(
        th[3],
        format!("cg-workbench {}", env!("CARGO_PKG_VERSION")),
        "{first}"
    );
    for section in [".SH NAME", ".SH SYNOPSIS", ".SH DESCRIPTION", ".SH OPTIONS"] {
        assert!(page.lines().any(|l| l == section), "{section} missing");
    }
    assert!(page.contains("Interactive teaching workbench"), "{page}");
    assert!(page.contains("--painter"), "{page}");
    for sub in SUBCOMMANDS {
        assert!(
            page.contains(&format!("cg-workbench-{sub}(1)")),
            "cg-workbench-{sub}(1) not listed"
        );
    }
    assert!(
        !page.contains("cg-workbench-help"),
        "clap's help has no page"
    );
}

#[test]
fn man_dir_writes_one_page_per_subcommand() {
    let dir = tempfile::tempdir().expect("temp dir");
    let target = dir.path().join("man1");
    let target_arg = target.to_str().expect("a UTF-8 path");
    let (code, out, err) = run(&["man", "--dir", target_arg]);
    assert_eq!(code, 0, "{err}");
    assert!(out.is_empty() && err.is_empty(), "{out}{err}");
    let mut names: Vec<String> = std::fs::read_dir(&target)
        .expect("the directory was made")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    for name in [
        "cg-workbench.1",
        "cg-workbench-trace.1",
        "cg-workbench-trace-bresenham.1",
        "cg-workbench-render.1",
        "cg-workbench-completions.1",
        "cg-workbench-man.1",
    ] {
        assert!(names.iter().any(|n| n == name), "{name} missing: {names:?}");
    }
    assert!(!names.iter().any(|n| n.contains("help")), "{names:?}");
    // The main page is the one `man` prints.
    let main = std::fs::read_to_string(target.join("cg-workbench.1")).expect("main page");
    assert_eq!(main, run(&["man"]).1);
    // Each page is titled with its own name in capitals and documents its own flags.
    let bresenham = unescaped(
        &std::fs::read_to_string(target.join("cg-workbench-trace-bresenham.1")).expect("page"),
    );
    let th = th_arguments(bresenham.lines().next().expect("a first line"));
    assert_eq!(th[0], "CG-WORKBENCH-TRACE-BRESENHAM");
    assert!(bresenham.contains("--from"), "{bresenham}");
    assert!(bresenham.contains("--ties"), "{bresenham}");
    for name in &names {
        let text = std::fs::read_to_string(target.join(name)).expect("page");
        let th = th_arguments(&unescaped(text.lines().next().expect("a first line")));
        assert_eq!(
            format!("{}.1", th[0].to_lowercase()),
            *name,
            "title of {name}"
        );
    }
}

/// The date field of the main page's `.TH` line when `SOURCE_DATE_EPOCH` is `epoch`.
fn man_date(epoch: &str) -> String {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cg-workbench"))
        .arg("man")
        .env("SOURCE_DATE_EPOCH", epoch)
        .output()
        .expect("the binary runs");
    assert!(out.status.success(), "{epoch}");
    let page = String::from_utf8(out.stdout).expect("UTF-8");
    th_arguments(page.lines().next().expect("a first line"))[2].clone()
}

#[test]
fn man_date_is_the_utc_day_of_source_date_epoch() {
    for (epoch, date) in [
        ("0", "1970-01-01"),
        ("951782400", "2000-02-29"),
        ("1798761599", "2026-12-31"),
        ("-86400", "1969-12-31"),
        ("4107542400", "2100-03-01"),
    ] {
        assert_eq!(man_date(epoch), date, "SOURCE_DATE_EPOCH={epoch}");
    }
    // Not a number: no date, the other fields in their places.
    assert_eq!(man_date("yesterday"), "");
}
