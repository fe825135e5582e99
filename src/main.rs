//! cg-workbench: the window, or the command line when a subcommand is given.

#[cfg(not(target_arch = "wasm32"))]
use cg_workbench::{app, cli};
#[cfg(not(target_arch = "wasm32"))]
use clap::Parser as _;

/// In the browser: the workbench in the page (the command line is the desktop's).
#[cfg(target_arch = "wasm32")]
fn main() {
    cg_workbench::web::start();
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cg_workbench::platform::mark_start();
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return std::process::ExitCode::SUCCESS;
            }
            // A number a flag refused: the flag and the problem, in the language asked for.
            let args: Vec<String> = std::env::args().collect();
            if let Some(line) = cli::numbers::clap_error_line(&e, cli::numbers::lang_of_args(&args))
            {
                eprintln!("{}", cli::one_line(&line));
                return std::process::ExitCode::from(2);
            }
            // clap's own errors (unknown or missing flags) in German when German is asked for.
            if cli::numbers::lang_of_args(&args) == cg_core::Lang::De
                && let Some(line) = clap_error_in_german(&e)
            {
                eprintln!("{}", cli::one_line(&line));
                return std::process::ExitCode::from(2);
            }
            // One line naming the problem, as the command-line contract promises: the first
            // paragraph of clap's message, folded (it lists missing arguments below the title).
            let rendered = e.render().to_string();
            let first: Vec<&str> = rendered
                .lines()
                .map(str::trim)
                .skip_while(|l| l.is_empty())
                .take_while(|l| !l.is_empty())
                .collect();
            let line = if first.is_empty() {
                "error: invalid arguments".to_string()
            } else {
                cli::one_line(&first.join(" "))
            };
            eprintln!("{line}");
            return std::process::ExitCode::from(2);
        }
    };
    match cli.command {
        None => match app::run(cli.painter.into()) {
            Ok(()) => std::process::ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: {e}");
                std::process::ExitCode::from(1)
            }
        },
        Some(command) => match cli::run(&command) {
            Ok(()) => std::process::ExitCode::SUCCESS,
            Err(failure) => {
                eprintln!("{}", failure.line(command.lang()));
                std::process::ExitCode::from(failure.exit_status())
            }
        },
    }
}

#[cfg(not(target_arch = "wasm32"))]
/// One German line for the usage errors clap reports (the names and values it found inserted),
/// or `None` for a kind without a German text (then clap's English line is printed).
fn clap_error_in_german(e: &clap::Error) -> Option<String> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    let get = |kind: ContextKind| -> String {
        match e.get(kind) {
            Some(ContextValue::String(s)) => s.clone(),
            Some(ContextValue::Strings(v)) => v.join(", "),
            Some(ContextValue::StyledStr(s)) => s.to_string(),
            Some(ContextValue::StyledStrs(v)) => v
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", "),
            Some(ContextValue::Number(n)) => n.to_string(),
            _ => String::new(),
        }
    };
    let arg = get(ContextKind::InvalidArg);
    let text = match e.kind() {
        ErrorKind::UnknownArgument => format!("unbekanntes Argument '{arg}'"),
        ErrorKind::InvalidSubcommand => format!(
            "unbekannter Unterbefehl '{}'",
            get(ContextKind::InvalidSubcommand)
        ),
        ErrorKind::MissingRequiredArgument => format!("es fehlen die Argumente {arg}"),
        ErrorKind::MissingSubcommand => "ein Unterbefehl fehlt (siehe --help)".to_string(),
        ErrorKind::InvalidValue | ErrorKind::ValueValidation => format!(
            "ungültiger Wert '{}' für '{arg}'",
            get(ContextKind::InvalidValue)
        ),
        ErrorKind::ArgumentConflict => {
            let prior = get(ContextKind::PriorArg);
            if prior.is_empty() || prior == arg {
                format!("'{arg}' darf nur einmal angegeben werden")
            } else {
                format!("'{arg}' kann nicht zusammen mit '{prior}' angegeben werden")
            }
        }
        ErrorKind::TooManyValues | ErrorKind::TooFewValues | ErrorKind::WrongNumberOfValues => {
            format!("falsche Anzahl von Werten für '{arg}'")
        }
        ErrorKind::NoEquals => format!("'{arg}' braucht '=' vor dem Wert"),
        _ => return None,
    };
    Some(format!("Fehler: {text}"))
}
