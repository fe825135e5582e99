//! Panel 5: image storage. Run-length encoding with its digit escape, Huffman coding with the
//! tree merge by merge, difference coding, quantisation to high colour (RGB565) and the DCT of
//! an 8×8 block with the JPEG table, the zig-zag order and the block rebuilt at several
//! qualities; each stepped as on paper.

mod canvas;

use super::preset_picker;
use super::shell::{CanvasView, Shell, SteppedPanel, shell_regions};
use crate::widgets::controls::{checkboxes, radios};
use crate::widgets::number::int_edit;
use cg_core::Lang;
use cg_core::storage::dct::{self, Dct, DctError, DctInput};
use cg_core::storage::diff::{self, Diff, DiffError, DiffInput};
use cg_core::storage::huffman::{self, Huffman, HuffmanError, HuffmanInput};
use cg_core::storage::quantize::{self, Quantize, QuantizeError, QuantizeInput};
use cg_core::storage::rle::{self, Rle, RleError, RleInput};
use cg_core::trainer::Topic;
use serde::{Deserialize, Serialize};

// A run holds one of the five results; the DCT's 8×8 tables make it the largest, and a run
// is made once per input.
#[allow(clippy::large_enum_variant)]
mod algo {
    use super::{
        Dct, DctError, DctInput, Diff, DiffError, DiffInput, Huffman, HuffmanError, HuffmanInput,
        Quantize, QuantizeError, QuantizeInput, Rle, RleError, RleInput, dct, diff, huffman,
        quantize, rle,
    };
    use crate::panels::shell::algorithms;
    algorithms! {
        /// The lossless and lossy codes of the core.
        StorageAlgo: StorageTask => StorageRun(StorageOut), StorageError, mode StorageMode {
            /// Run-length encoding.
            Rle ("Run-length", "Lauflänge"), (RleInput) => Rle, RleError: rle::rle;
            /// Huffman coding.
            Huffman ("Huffman", "Huffman"), (HuffmanInput) => Huffman, HuffmanError: huffman::huffman;
            /// Difference coding.
            Diff ("Differences", "Differenzen"), (DiffInput) => Diff, DiffError: diff::diff;
            /// True colour to RGB565.
            Quantize ("High colour", "High Color"),
                (QuantizeInput) => Quantize, QuantizeError: quantize::quantize;
            /// The DCT of a block.
            Dct ("DCT (JPEG)", "DCT (JPEG)"), (DctInput) => Dct, DctError: dct::dct;
        }
    }
}
pub use algo::{StorageAlgo, StorageError, StorageMode, StorageOut, StorageRun, StorageTask};

/// The image-storage panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct StoragePanel {
    /// What is computed.
    pub mode: StorageMode,
    /// The run-length text (or code) and the direction.
    pub rle: RleInput,
    /// The text to build a Huffman code for.
    pub huffman: HuffmanInput,
    /// The sequence of difference coding, as typed.
    pub diff_text: String,
    /// The true-colour pixel.
    pub quantize: QuantizeInput,
    /// The 8×8 block and the quality.
    pub dct: DctInput,
    /// The grey value a click on the block paints.
    pub brush: i64,
    /// Player, run, canvas.
    #[serde(flatten)]
    pub shell: Shell<StorageAlgo>,
    /// Where the canvas was last shown (screen rectangle, pixels per point).
    #[serde(skip)]
    pub canvas_at: Option<(egui::Rect, f32)>,
}

impl Default for StoragePanel {
    fn default() -> Self {
        Self {
            mode: StorageMode::Rle,
            rle: RleInput::default(),
            huffman: HuffmanInput::default(),
            diff_text: values_text(&DiffInput::default().values),
            quantize: QuantizeInput::default(),
            dct: DctInput::default(),
            brush: 255,
            shell: Shell::default(),
            canvas_at: None,
        }
    }
}

fn values_text(v: &[i64]) -> String {
    v.iter().map(i64::to_string).collect::<Vec<_>>().join(" ")
}

/// The values of the difference field: integers separated by spaces or commas.
fn parse_values(text: &str, lang: Lang) -> Result<Vec<i64>, String> {
    text.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .map(|t| {
            t.replace('−', "-").parse::<i64>().map_err(|_| {
                format!(
                    "'{t}' {}",
                    lang.pick("is not an integer", "ist keine ganze Zahl")
                )
            })
        })
        .collect()
}

/// A one-line text field named `label`; true when it changed.
fn text_field(ui: &mut egui::Ui, label: &str, text: &mut String, width: f32) -> bool {
    let l = ui.label(label);
    ui.add(egui::TextEdit::singleline(text).desired_width(width))
        .labelled_by(l.id)
        .changed()
}

impl StoragePanel {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        ui.vertical(|ui| {
            ui.horizontal_wrapped(|ui| {
                radios(ui, &mut self.mode, StorageMode::CHOICES, lang);
                ui.separator();
                self.presets_ui(ui, lang);
            });
            ui.horizontal_wrapped(|ui| self.inputs_ui(ui, lang));
        });
    }

    fn presets_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        match self.mode {
            StorageMode::Rle => {
                preset_picker(ui, "storage-rle", &rle::presets(), &mut self.rle, lang);
            }
            StorageMode::Huffman => {
                let h = &mut self.huffman;
                preset_picker(ui, "storage-huffman", &huffman::presets(), h, lang);
            }
            StorageMode::Diff => {
                let mut current = DiffInput {
                    values: parse_values(&self.diff_text, lang).unwrap_or_default(),
                };
                if preset_picker(ui, "storage-diff", &diff::presets(), &mut current, lang) {
                    self.diff_text = values_text(&current.values);
                }
            }
            StorageMode::Quantize => {
                let q = &mut self.quantize;
                preset_picker(ui, "storage-quantize", &quantize::presets(), q, lang);
            }
            StorageMode::Dct => {
                let presets = dct::presets();
                // A preset keeps the quality chosen.
                let mut current = DctInput {
                    quality: 50,
                    ..self.dct.clone()
                };
                if preset_picker(ui, "storage-dct", &presets, &mut current, lang) {
                    self.dct.block = current.block;
                }
            }
        }
    }

    fn inputs_ui(&mut self, ui: &mut egui::Ui, lang: Lang) {
        match self.mode {
            StorageMode::Rle => {
                let label = if self.rle.decode {
                    lang.pick("Code", "Code")
                } else {
                    lang.pick("Text", "Text")
                };
                text_field(ui, label, &mut self.rle.text, 260.0);
                let decode = (&mut self.rle.decode, ("decode", "dekodieren"));
                checkboxes(ui, &mut [decode], lang);
                ui.weak(lang.pick(
                    "runs of 3 or more → count + symbol; a digit is written \\5",
                    "Läufe ab 3 → Anzahl + Symbol; eine Ziffer wird \\5 geschrieben",
                ));
            }
            StorageMode::Huffman => {
                text_field(ui, lang.pick("Text", "Text"), &mut self.huffman.text, 260.0);
            }
            StorageMode::Diff => {
                text_field(ui, lang.pick("Values", "Werte"), &mut self.diff_text, 260.0);
            }
            StorageMode::Quantize => {
                for (i, name) in ["R", "G", "B"].iter().enumerate() {
                    int_edit(ui, &mut self.quantize.rgb[i], 0..=255, name);
                }
            }
            StorageMode::Dct => {
                int_edit(
                    ui,
                    &mut self.dct.quality,
                    1..=100,
                    lang.pick("Quality", "Qualität"),
                );
                ui.add_space(10.0);
                int_edit(
                    ui,
                    &mut self.brush,
                    0..=255,
                    lang.pick("Brush (click the block)", "Pinsel (Block anklicken)"),
                );
            }
        }
    }

    fn task(&self, lang: Lang) -> Result<StorageTask, String> {
        Ok(match self.mode {
            StorageMode::Rle => StorageTask::Rle(self.rle.clone()),
            StorageMode::Huffman => StorageTask::Huffman(self.huffman.clone()),
            StorageMode::Diff => StorageTask::Diff(DiffInput {
                values: parse_values(&self.diff_text, lang)?,
            }),
            StorageMode::Quantize => StorageTask::Quantize(self.quantize),
            StorageMode::Dct => StorageTask::Dct(self.dct.clone()),
        })
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, lang: Lang) {
        let rect = ui.available_rect_before_wrap();
        let (response, ppp, size) = CanvasView::allocate(ui, rect);
        let dark = ui.visuals().dark_mode;
        self.canvas_at = Some((rect, ppp));
        let (run, done, run_id) = self.shell.drawn(step);
        let key = crate::canvas::hash_of(
            &(self.mode, step, done, dark, lang, run_id),
            ppp.to_bits().into(),
        );
        // A click on the block of the DCT paints a cell.
        if self.mode == StorageMode::Dct
            && (response.clicked() || response.dragged())
            && let Some(pos) = response.interact_pointer_pos()
        {
            let px = [(pos.x - rect.min.x) * ppp, (pos.y - rect.min.y) * ppp];
            if let Some(cell) = canvas::dct_cell_at(size, ppp, px)
                && self.dct.block.len() == 64
                && self.dct.block[cell] != self.brush
            {
                self.dct.block[cell] = self.brush;
                ui.ctx().request_repaint();
            }
        }
        if self.mode == StorageMode::Dct {
            response.on_hover_text(lang.pick(
                "Click or drag on the original block to paint it with the brush's grey",
                "Auf den Originalblock klicken oder ziehen, um ihn mit dem Grau des Pinsels zu malen",
            ));
        }
        let quality = self.dct.quality;
        self.shell.canvas.show(ui, rect, key, |p| {
            let pal = crate::canvas::Palette::new(dark);
            let Some(run) = run.as_deref() else {
                return;
            };
            match &run.out {
                StorageOut::Rle(r) => canvas::draw_rle(p, r, step, &pal, lang),
                StorageOut::Huffman(h) => canvas::draw_huffman(p, h, step, &pal, lang),
                StorageOut::Diff(d) => canvas::draw_diff(p, d, step, &pal, lang),
                StorageOut::Quantize(q) => canvas::draw_quantize(p, q, step, &pal, lang),
                StorageOut::Dct(d) => canvas::draw_dct(p, d, step, quality, &pal, lang),
            }
        });
    }

    /// The centre on screen of cell `cell` (rows first) of the DCT's original block, as the
    /// canvas was last shown.
    pub fn dct_cell_pos(&self, cell: usize) -> Option<egui::Pos2> {
        let (rect, ppp) = self.canvas_at?;
        let size = [rect.width() * ppp, rect.height() * ppp];
        let [x, y] = canvas::dct_cell_centre(size, ppp, cell);
        Some(egui::pos2(rect.min.x + x / ppp, rect.min.y + y / ppp))
    }

    /// Bounds a saved state to what the controls produce; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        let max = cg_core::storage::MAX_TEXT;
        for (text, name) in [
            (&mut self.rle.text, "rle"),
            (&mut self.huffman.text, "huffman"),
            (&mut self.diff_text, "diff_text"),
        ] {
            if text.chars().count() > max {
                *text = text.chars().take(max).collect();
                changed.push(name);
            }
        }
        for c in &mut self.quantize.rgb {
            super::bounds::int(c, 0, 255, "quantize", &mut changed);
        }
        if self.dct.block.len() != 64 {
            self.dct.block = DctInput::default().block;
            changed.push("dct");
        }
        for v in &mut self.dct.block {
            super::bounds::int(v, 0, 255, "dct", &mut changed);
        }
        super::bounds::int(&mut self.dct.quality, 1, 100, "dct", &mut changed);
        super::bounds::int(&mut self.brush, 0, 255, "brush", &mut changed);
        changed.dedup();
        changed
    }
}

impl SteppedPanel for StoragePanel {
    shell_regions!(StoragePanel, StorageAlgo, Storage, "storage");

    fn input(&self, lang: Lang) -> Result<StorageTask, String> {
        self.task(lang)
    }

    fn topic(&self) -> Option<Topic> {
        let set = self.shell.practice.task_topic();
        if let Some(t) = set.filter(|t| [Topic::Rle, Topic::Huffman].contains(t)) {
            return Some(t);
        }
        Some(match self.mode {
            StorageMode::Huffman => Topic::Huffman,
            _ => Topic::Rle,
        })
    }

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        let mode = match self.topic() {
            Some(Topic::Rle) => {
                super::practice::load_plain(&mut self.rle, input).then_some(StorageMode::Rle)
            }
            Some(Topic::Huffman) => super::practice::load_plain(&mut self.huffman, input)
                .then_some(StorageMode::Huffman),
            _ => None,
        };
        mode.map(|m| self.mode = m).is_some()
    }
}
