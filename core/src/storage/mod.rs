//! Image storage (SYLLABUS 5): the lossless codes a student works by hand (run-length
//! encoding, Huffman coding, difference coding) and the lossy steps of high colour and JPEG
//! (quantisation to RGB565, the 8×8 DCT with the luminance table and the zig-zag order).
//!
//! Every function returns a typed result and a [`crate::Trace`] with one step per line a
//! student writes: a run, a merge of two nodes, a difference, a channel, a stage of the block.

pub mod dct;
pub mod diff;
pub mod huffman;
pub mod quantize;
pub mod rle;

use crate::i18n::{Entry, e};

/// The longest text the text codes take (characters): a trace row per run or symbol stays
/// readable, and a loaded state cannot ask for more.
pub const MAX_TEXT: usize = 4096;

/// A symbol as a table shows it: a space as `␣`, a control character as `U+000A`.
pub fn show_symbol(c: char) -> String {
    match c {
        ' ' => "␣".to_string(),
        c if c.is_control() => format!("U+{:04X}", u32::from(c)),
        c => c.to_string(),
    }
}

/// A text as a message shows it: every symbol by [`show_symbol`].
pub fn show_text(s: &str) -> String {
    s.chars().map(show_symbol).collect()
}

/// Shared words of the chapter.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "storage.err.empty",
        "the text is empty: give at least one character",
        "der Text ist leer: mindestens ein Zeichen angeben",
    ),
    e(
        "storage.err.too_long",
        "the text has {len} characters; at most {max} are traced",
        "der Text hat {len} Zeichen; höchstens {max} sind erlaubt",
    ),
];
