//! Every algorithm's exports: LaTeX that compiles (ASCII only), and input labels that follow
//! `--lang`.
#![allow(clippy::unwrap_used)]

use std::fmt::Write as _;
use std::process::Command;

use crate::samples::SAMPLES;

fn trace(args: &[&str], format: &str, lang: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_cg-workbench"))
        .arg("trace")
        .args(args)
        .args(["--format", format, "--lang", lang])
        .output()
        .expect("binary runs");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn samples_cover_every_algorithm_of_the_help() {
    let out = Command::new(env!("CARGO_BIN_EXE_cg-workbench"))
        .args(["trace", "--help"])
        .output()
        .unwrap();
    let help = String::from_utf8_lossy(&out.stdout);
    let commands: Vec<&str> = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .collect();
    assert_eq!(commands.len(), 35, "{help}");
    for c in commands {
        assert!(SAMPLES.iter().any(|(_, a)| a[0] == c), "no sample for {c}");
    }
}

#[test]
fn tex_is_ascii_in_both_languages() {
    for (name, args) in SAMPLES {
        for lang in ["en", "de"] {
            let tex = trace(args, "tex", lang);
            assert!(tex.contains("\\begin{tabular}"), "{name}: {tex}");
            if let Some((i, c)) = tex.chars().enumerate().find(|(_, c)| !c.is_ascii()) {
                let around: String = tex.chars().skip(i.saturating_sub(40)).take(80).collect();
                panic!("{name} ({lang}): non-ASCII {c:?} in ...{around}...");
            }
            // Maths is balanced: an even number of unescaped dollars.
            let dollars = tex.matches('$').count() - tex.matches("\\$").count();
            assert_eq!(dollars % 2, 0, "{name} ({lang}): {tex}");
            assert!(!tex.contains("$$"), "{name} ({lang}): {tex}");
        }
    }
}

#[test]
fn tex_compiles_with_pdflatex() {
    let have = Command::new("pdflatex")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !have {
        println!("note: pdflatex is not installed; the LaTeX exports are not compiled");
        return;
    }
    // The exports ask for booktabs, nothing else.
    let booktabs = Command::new("kpsewhich")
        .arg("booktabs.sty")
        .output()
        .is_ok_and(|o| o.status.success() && !o.stdout.is_empty());
    if !booktabs {
        println!("note: booktabs.sty is not installed; the LaTeX exports are not compiled");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let mut body = String::new();
    for (name, args) in SAMPLES {
        for lang in ["en", "de"] {
            let _ = writeln!(body, "\\section*{{{name} {lang}}}");
            body.push_str(&trace(args, "tex", lang));
            body.push_str("\n\\clearpage\n");
        }
    }
    let doc = format!(
        "\\documentclass{{article}}\n\\usepackage{{booktabs}}\n\\begin{{document}}\n\\tiny\n{body}\\end{{document}}\n"
    );
    std::fs::write(dir.path().join("all.tex"), doc).unwrap();
    let out = Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", "all.tex"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "pdflatex failed:\n{log}");
    assert!(dir.path().join("all.pdf").exists());
    // No glyph went missing (a character the font does not have).
    let log_file = std::fs::read_to_string(dir.path().join("all.log")).unwrap();
    assert!(!log_file.contains("Missing character"), "{log_file}");
}

/// The input lines of a text or Markdown export: `label: value`.
fn input_labels(export: &str, format: &str) -> Vec<String> {
    let lines: Vec<&str> = export.lines().collect();
    let start = lines
        .iter()
        .position(|l| l.starts_with("Eingabe:") || l.starts_with("**Eingabe:**"))
        .expect("an input heading");
    lines[start + 1..]
        .iter()
        .skip_while(|l| l.is_empty())
        .take_while(|l| {
            if format == "md" {
                l.starts_with("- `")
            } else {
                l.starts_with("  ")
            }
        })
        .map(|l| {
            let l = l.trim_start_matches("- `").trim_start();
            l.split_once(": ").expect("label: value").0.to_string()
        })
        .collect()
}

#[test]
fn input_labels_follow_the_language() {
    for (name, args) in SAMPLES {
        let json: serde_json::Value = serde_json::from_str(&trace(args, "json", "en")).unwrap();
        let keys: Vec<String> = json["input"].as_object().unwrap().keys().cloned().collect();
        assert!(!keys.is_empty(), "{name}");
        let german: Vec<String> = keys
            .iter()
            .map(|k| {
                let key = format!("input.{k}");
                cg_core::i18n::template(&key, cg_core::Lang::De)
                    .unwrap_or_else(|| panic!("{name}: no German label for the input {k}"))
                    .to_string()
            })
            .collect();
        for format in ["md", "text"] {
            let export = trace(args, format, "de");
            assert_eq!(input_labels(&export, format), german, "{name} {format}");
        }
    }
    // The example of the issue, in words.
    let md = trace(SAMPLES[0].1, "md", "de");
    assert!(md.contains("- `von: [0,0]`"), "{md}");
    assert!(md.contains("- `nach: [8,3]`"), "{md}");
    assert!(md.contains("- `Grenzfall: "), "{md}");
    assert!(!md.contains("- `from: "), "{md}");
    let en = trace(SAMPLES[0].1, "md", "en");
    assert!(en.contains("- `from: [0,0]`"), "{en}");
}
