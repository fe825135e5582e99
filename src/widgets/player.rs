//! The step player: first, back, play/pause, next, last, a scrub slider and the speed.

use crate::commands::Command;
use cg_core::Lang;
use serde::{Deserialize, Serialize};

/// Which step of a trace is shown, and whether it advances by itself.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Player {
    /// The current step.
    pub step: usize,
    /// Steps per second while playing.
    pub speed: f32,
    /// True while playing.
    #[serde(skip)]
    pub playing: bool,
    /// Time of the last automatic advance.
    #[serde(skip)]
    last_tick: f64,
}

impl Default for Player {
    fn default() -> Self {
        Self {
            step: 0,
            speed: 2.0,
            playing: false,
            last_tick: 0.0,
        }
    }
}

impl Player {
    /// Keeps the step inside `0..len`.
    pub fn clamp(&mut self, len: usize) {
        self.step = self.step.min(len.saturating_sub(1));
        if len == 0 {
            self.playing = false;
        }
    }

    /// Applies a player command to a trace of `len` steps; returns whether it was one.
    pub fn apply(&mut self, command: Command, len: usize) -> bool {
        let last = len.saturating_sub(1);
        match command {
            Command::First => self.step = 0,
            Command::Back => self.step = self.step.saturating_sub(1),
            Command::Next => self.step = (self.step + 1).min(last),
            Command::Last => self.step = last,
            Command::PlayPause => {
                if !self.playing && self.step >= last {
                    self.step = 0;
                }
                self.playing = !self.playing;
                self.last_tick = f64::NAN;
            }
            _ => return false,
        }
        if command != Command::PlayPause {
            self.playing = false;
        }
        true
    }

    /// Advances while playing, asking for repaints.
    pub fn tick(&mut self, ctx: &egui::Context, len: usize) {
        if !self.playing {
            return;
        }
        let now = ctx.input(|i| i.time);
        if self.last_tick.is_nan() {
            self.last_tick = now;
        }
        let period = 1.0 / f64::from(self.speed.max(0.1));
        if now - self.last_tick >= period {
            self.last_tick = now;
            if self.step + 1 >= len {
                self.playing = false;
            } else {
                self.step += 1;
            }
        }
        ctx.request_repaint_after(std::time::Duration::from_secs_f64(period / 4.0));
    }

    /// The player bar.
    pub fn ui(&mut self, ui: &mut egui::Ui, len: usize, lang: Lang) {
        self.clamp(len);
        ui.horizontal(|ui| {
            let last = len.saturating_sub(1);
            let btn = |ui: &mut egui::Ui, icon: &str, cmd: Command, enabled: bool| -> bool {
                let sc = cmd
                    .shortcut()
                    .map(|s| crate::commands::shortcut_text(ui.ctx(), &s, lang))
                    .unwrap_or_default();
                let tip = format!("{} ({sc})", cmd.label(lang));
                ui.add_enabled(
                    enabled,
                    egui::Button::new(egui::RichText::new(icon).size(16.0))
                        .min_size(egui::vec2(30.0, 26.0)),
                )
                .on_hover_text(&tip)
                .on_disabled_hover_text(&tip)
                .clicked()
            };
            let mut cmd = None;
            if btn(ui, "⏮", Command::First, self.step > 0) {
                cmd = Some(Command::First);
            }
            if btn(ui, "⏴", Command::Back, self.step > 0) {
                cmd = Some(Command::Back);
            }
            let play_icon = if self.playing { "⏸" } else { "⏵" };
            if btn(ui, play_icon, Command::PlayPause, len > 1) {
                cmd = Some(Command::PlayPause);
            }
            if btn(ui, "⏵⏵", Command::Next, self.step < last) {
                cmd = Some(Command::Next);
            }
            if btn(ui, "⏭", Command::Last, self.step < last) {
                cmd = Some(Command::Last);
            }
            if let Some(c) = cmd {
                self.apply(c, len);
            }
            ui.add_space(8.0);
            // Each slider has its label on its left: the step it shows, then the speed.
            let step_label = ui.label(format!(
                "{} {} / {}",
                lang.pick("Step", "Schritt"),
                self.step + 1,
                len.max(1)
            ));
            let mut s = self.step;
            let slider = egui::Slider::new(&mut s, 0..=last).show_value(false);
            let scrub = ui
                .add_enabled(len > 1, slider)
                .labelled_by(step_label.id)
                .on_hover_text(lang.pick("drag to any step", "zu einem beliebigen Schritt ziehen"));
            if scrub.changed() {
                self.step = s;
                self.playing = false;
            }
            ui.separator();
            let speed_label = ui.label(lang.pick("Speed", "Tempo"));
            ui.add(
                egui::Slider::new(&mut self.speed, 0.5..=20.0)
                    .logarithmic(true)
                    .suffix(lang.pick(" steps/s", " Schritte/s")),
            )
            .labelled_by(speed_label.id);
        });
    }
}

impl Player {
    /// Bounds a saved player: the speed to the slider's range (the step is clamped to the
    /// trace on every frame, and bounded here to a million). Returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = Vec::new();
        crate::panels::bounds::float32(
            &mut self.speed,
            0.5,
            20.0,
            2.0,
            "player.speed",
            &mut changed,
        );
        // No trace has this many steps; the frame clamps the step to the trace's own length.
        crate::panels::bounds::int(&mut self.step, 0, 1_000_000, "player.step", &mut changed);
        changed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_move_and_clamp() {
        let mut p = Player::default();
        p.apply(Command::Next, 3);
        p.apply(Command::Next, 3);
        p.apply(Command::Next, 3);
        assert_eq!(p.step, 2);
        p.apply(Command::Back, 3);
        assert_eq!(p.step, 1);
        p.apply(Command::First, 3);
        assert_eq!(p.step, 0);
        p.apply(Command::Last, 3);
        assert_eq!(p.step, 2);
        // Play at the end starts again from the first step.
        p.apply(Command::PlayPause, 3);
        assert!(p.playing);
        assert_eq!(p.step, 0);
        p.step = 9;
        p.clamp(4);
        assert_eq!(p.step, 3);
    }
}
