//! cg-workbench: the window, or the command line when a subcommand is given.

use cg_workbench::{app, cli};
use clap::Parser as _;

fn main() -> std::process::ExitCode {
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
