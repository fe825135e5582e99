//! The task generators of image storage and advanced raster graphics: a text to run-length
//! encode, a text to build a Huffman code for, two colours to blend and triangles to count.

use super::generate::Generated;
use super::rng::Rng;
use super::{Difficulty, Topic};
use crate::i18n::{Entry, Message, e};

fn argv(topic: Topic, rest: &[&str]) -> Vec<String> {
    let mut v = vec!["trace".to_string(), topic.name().to_string()];
    v.extend(rest.iter().map(|s| (*s).to_string()));
    v
}

const LETTERS: [char; 12] = ['A', 'B', 'C', 'D', 'E', 'H', 'L', 'M', 'N', 'O', 'R', 'S'];

/// `count` runs of different neighbouring symbols, each 1–`longest` long; with `digit`, one
/// run is of a digit.
fn runs_text(r: &mut Rng, count: usize, longest: i64, digit: bool) -> String {
    let digit_at = if digit {
        Some(r.below(count as u64) as usize)
    } else {
        None
    };
    let mut text = String::new();
    let mut last = ' ';
    for i in 0..count {
        let c = loop {
            let c = if digit_at == Some(i) {
                char::from(b'1' + u8::try_from(r.below(9)).unwrap_or(0))
            } else {
                *r.pick(&LETTERS[..6])
            };
            if c != last {
                break c;
            }
        };
        let n = r.range(1, longest);
        for _ in 0..n {
            text.push(c);
        }
        last = c;
    }
    text
}

pub(super) fn rle(r: &mut Rng, level: Difficulty) -> Generated {
    let text = match level {
        Difficulty::WarmUp => runs_text(r, 4, 5, false),
        Difficulty::Exam => {
            let digit = r.chance(1, 3);
            runs_text(r, 6, 6, digit)
        }
        Difficulty::Tricky => runs_text(r, 7, 12, true),
    };
    Generated {
        argv: argv(Topic::Rle, &["--text", &text]),
        question: Message::new("trainer.q.rle").arg("text", text.as_str()),
    }
}

pub(super) fn huffman(r: &mut Rng, level: Difficulty) -> Generated {
    let k = match level {
        Difficulty::WarmUp => 3,
        Difficulty::Exam => r.range(4, 5) as usize,
        Difficulty::Tricky => r.range(5, 6) as usize,
    };
    // Distinct symbols, their counts (ties on purpose when tricky).
    let mut symbols: Vec<char> = Vec::new();
    while symbols.len() < k {
        let c = *r.pick(&LETTERS);
        if !symbols.contains(&c) {
            symbols.push(c);
        }
    }
    let mut text: Vec<char> = Vec::new();
    for (i, &c) in symbols.iter().enumerate() {
        let n = match level {
            Difficulty::Tricky if i % 2 == 1 => 2,
            _ => r.range(1, 6),
        };
        for _ in 0..n {
            text.push(c);
        }
    }
    // Shuffle (Fisher–Yates) so the counts are to be found.
    for i in (1..text.len()).rev() {
        let j = r.below(i as u64 + 1) as usize;
        text.swap(i, j);
    }
    let text: String = text.into_iter().collect();
    Generated {
        argv: argv(Topic::Huffman, &["--text", &text]),
        question: Message::new("trainer.q.huffman").arg("text", text.as_str()),
    }
}

const QUARTERS: [&str; 5] = ["0", "0.25", "0.5", "0.75", "1"];

fn colour(r: &mut Rng, alpha: &str) -> [String; 4] {
    [
        (*r.pick(&QUARTERS)).to_string(),
        (*r.pick(&QUARTERS)).to_string(),
        (*r.pick(&QUARTERS)).to_string(),
        alpha.to_string(),
    ]
}

pub(super) fn blend(r: &mut Rng, level: Difficulty) -> Generated {
    let (sf, df) = match level {
        Difficulty::WarmUp => ("SRC_ALPHA", "ONE_MINUS_SRC_ALPHA"),
        Difficulty::Exam => *r.pick(&[
            ("SRC_ALPHA", "ONE_MINUS_SRC_ALPHA"),
            ("ONE", "ONE"),
            ("SRC_ALPHA", "ONE"),
            ("DST_COLOR", "ZERO"),
            ("ONE", "ONE_MINUS_SRC_ALPHA"),
        ]),
        Difficulty::Tricky => *r.pick(&[
            ("ONE_MINUS_DST_ALPHA", "DST_ALPHA"),
            ("SRC_COLOR", "ONE_MINUS_SRC_COLOR"),
            ("DST_COLOR", "SRC_COLOR"),
            ("ONE_MINUS_DST_COLOR", "ONE"),
        ]),
    };
    let src_alpha = *r.pick(&["0.25", "0.5", "0.75"]);
    let dst_alpha = *r.pick(&["0.5", "1"]);
    let src = colour(r, src_alpha).join(",");
    let dst = colour(r, dst_alpha).join(",");
    let shown = |c: &str| format!("({})", c.replace(',', ", "));
    Generated {
        argv: argv(
            Topic::Blend,
            &[
                "--src",
                &src,
                "--dst",
                &dst,
                "--sfactor",
                sf,
                "--dfactor",
                df,
            ],
        ),
        question: Message::new("trainer.q.blend")
            .arg("src", shown(&src))
            .arg("dst", shown(&dst))
            .arg("sfactor", sf)
            .arg("dfactor", df),
    }
}

pub(super) fn primitives(r: &mut Rng, level: Difficulty) -> Generated {
    let kind = match level {
        Difficulty::WarmUp => *r.pick(&["strip", "list"]),
        Difficulty::Exam => *r.pick(&["strip", "fan", "list"]),
        Difficulty::Tricky => *r.pick(&["strip", "fan", "indexed"]),
    };
    let n = r.range(3, 8);
    let n_text = n.to_string();
    Generated {
        argv: argv(Topic::Primitives, &["--kind", kind, "--triangles", &n_text]),
        question: Message::new("trainer.q.primitives")
            .arg("n", n)
            .arg("kind", format!("trainer.q.primitives.{kind}")),
    }
}

pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "trainer.q.rle",
        "Encode {text} by run-length encoding: a run of 3 or more as count and symbol, shorter runs as they are, a digit in the data escaped as \\digit. Give every run, what is written for it and what it saves.",
        "Kodieren Sie {text} mit Lauflängenkodierung: ein Lauf von 3 oder mehr als Anzahl und Symbol, kürzere Läufe unverändert, eine Ziffer in den Daten als \\Ziffer maskiert. Geben Sie jeden Lauf an, was dafür geschrieben wird und was er spart.",
    ),
    e(
        "trainer.q.huffman",
        "Build a Huffman code for {text}: always merge the two lightest nodes, the lighter on the left (0); ties: leaves before inner nodes, leaves alphabetically, inner nodes in the order made; name an inner node by its symbols, left first. Give every merge, the codes and the bits per symbol.",
        "Bauen Sie einen Huffman-Code für {text}: verschmelzen Sie stets die zwei leichtesten Knoten, den leichteren links (0); bei gleichen Gewichten (Grenzfall) Blätter vor inneren Knoten, Blätter alphabetisch, innere Knoten in der Reihenfolge ihrer Entstehung; benennen Sie einen inneren Knoten nach seinen Symbolen, links zuerst. Geben Sie jede Verschmelzung, die Codes und die Bits je Symbol an.",
    ),
    e(
        "trainer.q.blend",
        "Blend the source colour {src} with the destination colour {dst} by glBlendFunc({sfactor}, {dfactor}): give k_src, k_dst, both products, the sum and the result clamped to [0, 1] per channel R, G, B, A.",
        "Mischen Sie die Quellfarbe {src} mit der Zielfarbe {dst} durch glBlendFunc({sfactor}, {dfactor}): geben Sie je Kanal R, G, B, A k_src, k_dst, beide Produkte, die Summe und das auf [0, 1] begrenzte Ergebnis an.",
    ),
    e(
        "trainer.q.primitives",
        "{n} triangles are drawn as {@kind}. For each triangle, how many new vertices are sent, and how many in all so far?",
        "{n} Dreiecke werden als {@kind} gezeichnet. Wie viele neue Ecken werden je Dreieck gesendet, und wie viele insgesamt bis dahin?",
    ),
    e(
        "trainer.q.primitives.strip",
        "a triangle strip",
        "Dreiecksstreifen (Triangle Strip)",
    ),
    e(
        "trainer.q.primitives.fan",
        "a triangle fan",
        "Dreiecksfächer (Triangle Fan)",
    ),
    e(
        "trainer.q.primitives.list",
        "a list of separate triangles",
        "Liste einzelner Dreiecke",
    ),
    e(
        "trainer.q.primitives.indexed",
        "an indexed vertex buffer (count the indices)",
        "indizierter Vertexpuffer (zählen Sie die Indizes)",
    ),
];
