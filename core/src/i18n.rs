//! Messages in German and English.
//!
//! A trace never stores prose. It stores a [`Message`]: a key and named arguments. The text for
//! a key comes from a catalogue of [`Entry`] rows, one catalogue per algorithm module, so the
//! app, the command line and every export render the same trace in either language.
//!
//! This module is the bottom layer of the crate with [`crate::value`]: it names no algorithm
//! module. The modules' catalogues are registered once at the crate root
//! ([`crate::CATALOGUES`]) and indexed here once, on the first lookup.
//!
//! Templates name their arguments in braces: `"d = {d} < 0, so step E"`. A key without a dot
//! (`"x"`, `"Δy"`) is a literal symbol and renders as itself in both languages.

use crate::value::Value;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};
use std::sync::LazyLock;

/// The language of the UI, the lessons and the rendered traces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Lang {
    /// English.
    #[default]
    En,
    /// German (the course language).
    De,
}

impl Lang {
    /// The code used on the command line and in file names: `en` or `de`.
    pub fn code(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::De => "de",
        }
    }

    /// Picks the English or the German text.
    pub fn pick<'a>(self, en: &'a str, de: &'a str) -> &'a str {
        match self {
            Lang::En => en,
            Lang::De => de,
        }
    }
}

/// One catalogue row: a key and its English and German templates.
#[derive(Debug, Clone, Copy)]
pub struct Entry {
    /// The key, `module.name`.
    pub key: &'static str,
    /// English template.
    pub en: &'static str,
    /// German template.
    pub de: &'static str,
}

/// Shorthand for building catalogue tables.
pub(crate) const fn e(key: &'static str, en: &'static str, de: &'static str) -> Entry {
    Entry { key, en, de }
}

/// An error the core reports to a person: said as a catalogue message, so the app shows it in
/// German or English and the command line prints its one line in the language asked for.
pub trait Explain {
    /// The error as a catalogue message (its English text is the error's `Display` text).
    fn message(&self) -> Message;
}

/// A message: a catalogue key with its arguments.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Message {
    /// The catalogue key.
    pub key: String,
    /// The named arguments, substituted for `{name}` in the template.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub args: BTreeMap<String, Value>,
}

impl Message {
    /// A message without arguments.
    pub fn new(key: &str) -> Self {
        Self {
            key: key.to_string(),
            args: BTreeMap::new(),
        }
    }

    /// Adds an argument.
    #[must_use]
    pub fn arg(mut self, name: &str, value: impl Into<Value>) -> Self {
        self.args.insert(name.to_string(), value.into());
        self
    }

    /// Adds every argument of `other` (for a message that puts in `other` as `{@name}`).
    #[must_use]
    pub fn args_from(mut self, other: &Message) -> Self {
        for (k, v) in &other.args {
            self.args.entry(k.clone()).or_insert_with(|| v.clone());
        }
        self
    }

    /// Renders the message in `lang`, decimals with at most 4 places.
    pub fn render(&self, lang: Lang) -> String {
        self.render_with(lang, 4)
    }

    /// Renders the message in `lang`, decimals in the arguments with at most `decimals` places.
    pub fn render_with(&self, lang: Lang, decimals: usize) -> String {
        let Some(template) = template(&self.key, lang) else {
            return self.key.clone();
        };
        self.fill(template, lang, decimals, 3)
    }

    /// `pattern` with the arguments substituted. `{@name}` takes the argument `name` as a
    /// key and puts in its template in `lang`, filled from the same arguments (a phrase such as
    /// "the spot direction of light {j}" that has a German form; at most three levels deep).
    fn fill(&self, pattern: &str, lang: Lang, decimals: usize, depth: u8) -> String {
        let mut out = String::with_capacity(pattern.len() + 16);
        let mut rest = pattern;
        while let Some(open) = rest.find('{') {
            out.push_str(&rest[..open]);
            let after = &rest[open + 1..];
            let Some(close) = after.find('}') else {
                out.push_str(&rest[open..]);
                rest = "";
                break;
            };
            let name = &after[..close];
            let nested = name
                .strip_prefix('@')
                .filter(|_| depth > 0)
                .and_then(|n| self.args.get(n));
            if let Some(v) = nested {
                match v {
                    Value::Text(key) => match template(key, lang) {
                        Some(phrase) => out.push_str(&self.fill(phrase, lang, decimals, depth - 1)),
                        None => out.push_str(key),
                    },
                    other => out.push_str(&other.format(decimals)),
                }
            } else if let Some(v) = self.args.get(name) {
                out.push_str(&v.format(decimals));
            } else {
                out.push('{');
                out.push_str(name);
                out.push('}');
            }
            rest = &after[close + 1..];
        }
        out.push_str(rest);
        out
    }
}

/// Every entry of every registered catalogue, by key; built once.
static INDEX: LazyLock<HashMap<&'static str, &'static Entry>> =
    LazyLock::new(|| all_entries().map(|e| (e.key, e)).collect());

/// Every catalogue entry, for completeness tests and for the app.
pub fn all_entries() -> impl Iterator<Item = &'static Entry> {
    crate::CATALOGUES.iter().copied().flatten()
}

/// The catalogue entry of `key`, if there is one.
pub fn entry(key: &str) -> Option<&'static Entry> {
    INDEX.get(key).copied()
}

/// The template of `key` in `lang`; a key without a dot is a literal and renders as itself.
pub fn template(key: &str, lang: Lang) -> Option<&str> {
    if !key.contains('.') {
        return Some(key);
    }
    entry(key).map(|e| lang.pick(e.en, e.de))
}

/// Renders a key without arguments.
pub fn text(key: &str, lang: Lang) -> String {
    Message::new(key).render(lang)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_unique_and_translated() {
        let mut seen = std::collections::HashSet::new();
        for e in all_entries() {
            assert!(seen.insert(e.key), "duplicate key {}", e.key);
            assert!(e.key.contains('.'), "key without module: {}", e.key);
            assert!(
                !e.en.trim().is_empty() && !e.de.trim().is_empty(),
                "{}",
                e.key
            );
            // Both templates use the same arguments.
            let args = |t: &str| {
                let mut v: Vec<String> = t
                    .split('{')
                    .skip(1)
                    .filter_map(|s| s.split_once('}').map(|(a, _)| a.to_string()))
                    .collect();
                v.sort();
                v
            };
            assert_eq!(args(e.en), args(e.de), "arguments differ in {}", e.key);
        }
    }

    #[test]
    fn renders_arguments() {
        let m = Message::new("trace.step").arg("n", 3i64);
        assert_eq!(m.render(Lang::En), "Step 3");
        assert_eq!(m.render(Lang::De), "Schritt 3");
        assert_eq!(text("Δy", Lang::De), "Δy");
        assert_eq!(text("no.such.key", Lang::De), "no.such.key");
        // `{@what}` puts in the phrase named by the argument, in the same language.
        let m = Message::new("phong.err.not_finite")
            .arg("what", "phong.what.direction")
            .arg("j", 2i64);
        assert_eq!(
            m.render(Lang::De),
            "die Richtung von Lichtquelle 2 ist keine endliche Zahl"
        );
        assert_eq!(
            m.render(Lang::En),
            "direction of light 2 is not a finite number"
        );
    }
}
