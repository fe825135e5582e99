//! One list of commands drives the menus, their tooltips and the keyboard shortcuts.

use cg_core::Lang;
use egui::{Key, KeyboardShortcut, Modifiers};

/// Everything the user can trigger from a menu or a key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Command {
    /// Go to the first step.
    First,
    /// One step back.
    Back,
    /// Play or pause.
    PlayPause,
    /// One step forward.
    Next,
    /// Go to the last step.
    Last,
    /// Copy the trace as Markdown.
    CopyMarkdown,
    /// Open the export dialog.
    Export,
    /// Switch between German and English.
    ToggleLanguage,
    /// Switch between light and dark.
    ToggleTheme,
    /// Show or hide the lesson.
    ToggleLesson,
}

impl Command {
    /// Every command, in menu order.
    pub const ALL: [Command; 10] = [
        Command::First,
        Command::Back,
        Command::PlayPause,
        Command::Next,
        Command::Last,
        Command::CopyMarkdown,
        Command::Export,
        Command::ToggleLanguage,
        Command::ToggleTheme,
        Command::ToggleLesson,
    ];

    /// The keyboard shortcut, if any.
    pub fn shortcut(self) -> Option<KeyboardShortcut> {
        let k = |key| Some(KeyboardShortcut::new(Modifiers::NONE, key));
        match self {
            Command::First => k(Key::Home),
            Command::Back => k(Key::ArrowLeft),
            Command::PlayPause => k(Key::Space),
            Command::Next => k(Key::ArrowRight),
            Command::Last => k(Key::End),
            Command::CopyMarkdown => Some(KeyboardShortcut::new(
                Modifiers::COMMAND | Modifiers::SHIFT,
                Key::C,
            )),
            Command::Export => Some(KeyboardShortcut::new(Modifiers::COMMAND, Key::E)),
            Command::ToggleLanguage => Some(KeyboardShortcut::new(Modifiers::COMMAND, Key::L)),
            Command::ToggleTheme => Some(KeyboardShortcut::new(Modifiers::COMMAND, Key::T)),
            Command::ToggleLesson => Some(KeyboardShortcut::new(Modifiers::NONE, Key::F1)),
        }
    }

    /// The menu text.
    pub fn label(self, lang: Lang) -> &'static str {
        match self {
            Command::First => lang.pick("First step", "Erster Schritt"),
            Command::Back => lang.pick("Step back", "Schritt zurück"),
            Command::PlayPause => lang.pick("Play / pause", "Abspielen / Pause"),
            Command::Next => lang.pick("Next step", "Nächster Schritt"),
            Command::Last => lang.pick("Last step", "Letzter Schritt"),
            Command::CopyMarkdown => {
                lang.pick("Copy trace as Markdown", "Tabelle als Markdown kopieren")
            }
            Command::Export => lang.pick("Export…", "Exportieren…"),
            Command::ToggleLanguage => lang.pick("Deutsch", "English"),
            Command::ToggleTheme => lang.pick("Light / dark theme", "Helles / dunkles Design"),
            Command::ToggleLesson => lang.pick("Show / hide lesson", "Lektion ein- / ausblenden"),
        }
    }

    /// Whether the shortcut works while a text field has focus (arrows and space do not).
    pub fn works_in_text(self) -> bool {
        !matches!(
            self,
            Command::First | Command::Back | Command::PlayPause | Command::Next | Command::Last
        )
    }
}

/// Consumes the shortcuts pressed this frame and returns their commands.
pub fn pressed(ctx: &egui::Context) -> Vec<Command> {
    let typing = ctx.egui_wants_keyboard_input();
    let mut out = Vec::new();
    for c in Command::ALL {
        if typing && !c.works_in_text() {
            continue;
        }
        if let Some(sc) = c.shortcut()
            && ctx.input_mut(|i| i.consume_shortcut(&sc))
        {
            out.push(c);
        }
    }
    out
}

/// A shortcut as the keyboard of the language labels it (German keyboards: Strg, Umschalt,
/// Pos1, Ende, Leertaste, Links, Rechts).
pub fn shortcut_text(ctx: &egui::Context, shortcut: &KeyboardShortcut, lang: Lang) -> String {
    let text = ctx.format_shortcut(shortcut);
    if lang == Lang::En {
        return text;
    }
    text.split('+')
        .map(|part| match part {
            "Ctrl" => "Strg",
            "Shift" => "Umschalt",
            "Home" => "Pos1",
            "End" => "Ende",
            "Space" => "Leertaste",
            "Left" => "Links",
            "Right" => "Rechts",
            "Up" => "Hoch",
            "Down" => "Runter",
            "Escape" => "Esc",
            other => other,
        })
        .collect::<Vec<_>>()
        .join("+")
}

/// A menu button for `command` with its shortcut shown beside it.
pub fn menu_button(ui: &mut egui::Ui, command: Command, lang: Lang) -> bool {
    let mut button = egui::Button::new(command.label(lang));
    if let Some(sc) = command.shortcut() {
        button = button.shortcut_text(shortcut_text(ui.ctx(), &sc, lang));
    }
    ui.add(button).clicked()
}

/// The commands of the menu "File".
pub const FILE_MENU: [Command; 2] = [Command::Export, Command::CopyMarkdown];

/// The commands of the menu "Step".
pub const STEP_MENU: [Command; 5] = [
    Command::First,
    Command::Back,
    Command::PlayPause,
    Command::Next,
    Command::Last,
];

/// The commands of the menu "View" (the decimals follow them).
pub const VIEW_MENU: [Command; 3] = [
    Command::ToggleLanguage,
    Command::ToggleTheme,
    Command::ToggleLesson,
];

/// A [`menu_button`] per command; the one clicked, which also closes the menu.
pub fn menu_buttons(ui: &mut egui::Ui, commands: &[Command], lang: Lang) -> Option<Command> {
    let clicked = commands.iter().fold(None, |clicked, &c| {
        menu_button(ui, c, lang).then_some(c).or(clicked)
    });
    if clicked.is_some() {
        ui.close();
    }
    clicked
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn german_shortcuts_name_the_german_keys() {
        let ctx = egui::Context::default();
        let text = |c: Command, lang| c.shortcut().map(|s| shortcut_text(&ctx, &s, lang));
        assert_eq!(text(Command::First, Lang::En).as_deref(), Some("Home"));
        assert_eq!(text(Command::First, Lang::De).as_deref(), Some("Pos1"));
        assert_eq!(text(Command::Last, Lang::De).as_deref(), Some("Ende"));
        assert_eq!(
            text(Command::PlayPause, Lang::De).as_deref(),
            Some("Leertaste")
        );
        // Every shortcut reads in German without an English key name left.
        for c in Command::ALL {
            if let Some(t) = text(c, Lang::De) {
                for english in ["Ctrl", "Shift", "Home", "End", "Space"] {
                    assert!(!t.split('+').any(|p| p == english), "{c:?}: {t}");
                }
            }
        }
    }
}
