//! Huffman coding, the tree built step by step (SYLLABUS 5).
//!
//! **Tie rule.** The nodes waiting to be merged are ordered by their weight (the count of
//! their symbols); among equal weights a leaf comes before an inner node, leaves in the order
//! of their symbols (code points: `A` before `B`), inner nodes in the order they were made.
//! Each step takes the first two nodes of that order and makes them the children of a new
//! node: the first (the lighter) on the left with bit 0, the second on the right with bit 1.
//! An inner node is named by its symbols, left before right (`A` and `B` give `AB`). A text
//! of one distinct symbol gets the code `0` (one bit per symbol). Any Huffman code has the
//! optimal total length; the rule only picks one of the optimal trees, so that a hand
//! computation and the trace agree.

use super::{MAX_TEXT, show_symbol, show_text};
use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// How many decoded symbols get a step of their own (the rest is in the last step's table).
pub const DECODE_STEPS: usize = 24;

/// What to code.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct HuffmanInput {
    /// The text.
    pub text: String,
}

impl Default for HuffmanInput {
    fn default() -> Self {
        Self {
            text: "ABRACADABRA".to_string(),
        }
    }
}

/// Why a text cannot be coded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum HuffmanError {
    /// Nothing to code.
    #[error("the text is empty: give at least one character")]
    Empty,
    /// Longer than [`MAX_TEXT`].
    #[error("the text has {len} characters; at most {max} are traced")]
    TooLong {
        /// The characters given.
        len: usize,
        /// [`MAX_TEXT`].
        max: usize,
    },
}

impl crate::Explain for HuffmanError {
    fn message(&self) -> Message {
        match self {
            HuffmanError::Empty => Message::new("storage.err.empty"),
            HuffmanError::TooLong { len, max } => Message::new("storage.err.too_long")
                .arg("len", i64::try_from(*len).unwrap_or(i64::MAX))
                .arg("max", i64::try_from(*max).unwrap_or(i64::MAX)),
        }
    }
}

/// A node of the code tree.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Node {
    /// The symbols below it, left to right (a leaf: its symbol).
    pub symbols: Vec<char>,
    /// The count of those symbols in the text.
    pub weight: usize,
    /// The children (left = 0, right = 1), `None` for a leaf.
    pub children: Option<(usize, usize)>,
}

impl Node {
    /// The node's name as the tables show it: its symbols.
    pub fn name(&self) -> String {
        show_text(&self.symbols.iter().collect::<String>())
    }
}

/// A traced Huffman code.
#[derive(Debug, Clone, PartialEq)]
pub struct Huffman {
    /// The trace.
    pub trace: Trace,
    /// Every node: first the leaves in symbol order, then the inner nodes in the order made.
    pub nodes: Vec<Node>,
    /// The merges in order: (left, right, new node), indices into `nodes`.
    pub merges: Vec<(usize, usize, usize)>,
    /// The root (the last node made, or the only leaf).
    pub root: usize,
    /// The code of each symbol.
    pub codes: BTreeMap<char, String>,
    /// The text coded.
    pub encoded: String,
    /// The bits of a fixed-length code: ⌈log₂ k⌉ per symbol (at least 1) for k symbols.
    pub fixed_bits: usize,
}

impl Huffman {
    /// The length of the coded text in bits.
    pub fn bits(&self) -> usize {
        self.encoded.len()
    }
}

fn int(n: usize) -> Value {
    Value::Int(i64::try_from(n).unwrap_or(i64::MAX))
}

/// Bits per symbol of a fixed-length code for `k` symbols: ⌈log₂ k⌉, at least 1.
pub fn fixed_width(k: usize) -> usize {
    let mut w = 1;
    while (1usize << w) < k {
        w += 1;
    }
    w
}

/// Builds the code of `input.text` and traces every merge, the codes and the decoding.
pub fn huffman(input: &HuffmanInput) -> Result<Huffman, HuffmanError> {
    let text: Vec<char> = input.text.chars().collect();
    if text.is_empty() {
        return Err(HuffmanError::Empty);
    }
    if text.len() > MAX_TEXT {
        return Err(HuffmanError::TooLong {
            len: text.len(),
            max: MAX_TEXT,
        });
    }
    let mut freq: BTreeMap<char, usize> = BTreeMap::new();
    for &c in &text {
        *freq.entry(c).or_default() += 1;
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "huffman.table.merges",
        &[
            ("k", "k"),
            ("left", "huffman.col.left"),
            ("w_left", "huffman.col.w_left"),
            ("right", "huffman.col.right"),
            ("w_right", "huffman.col.w_left"),
            ("node", "huffman.col.node"),
            ("weight", "huffman.col.weight"),
        ],
    );
    let mut trace = Trace::new("huffman", "huffman.title", input_json, table);
    trace.pseudocode = (0..6).map(|i| format!("huffman.code.{i}")).collect();
    let n = text.len();

    // The frequency table.
    let mut freq_table = Table::new(
        "frequencies",
        "huffman.table.frequencies",
        &[
            ("symbol", "huffman.col.symbol"),
            ("count", "huffman.col.count"),
            ("p", "huffman.col.p"),
        ],
    );
    let mut nodes: Vec<Node> = Vec::new();
    for (&c, &w) in &freq {
        freq_table.push(
            None,
            vec![
                Value::Text(show_symbol(c)),
                int(w),
                Value::Num(((w as f64) / (n as f64) * 1e4).round() / 1e4),
            ],
        );
        nodes.push(Node {
            symbols: vec![c],
            weight: w,
            children: None,
        });
    }
    let mut step = Step::new(
        0,
        Message::new("huffman.msg.frequencies")
            .arg("n", int(n))
            .arg("k", int(freq.len())),
    );
    step.tables.push(freq_table.clone());
    trace.push(step);
    trace.tables.push(freq_table);

    // The merges: the open nodes in the order of the tie rule.
    let mut open: Vec<usize> = (0..nodes.len()).collect();
    let mut merges = Vec::new();
    while open.len() > 1 {
        // Stable: equal weights keep the order leaves (by symbol), then inner nodes as made.
        open.sort_by_key(|&i| (nodes[i].weight, i));
        let (a, b) = (open[0], open[1]);
        let tie = open
            .get(2)
            .is_some_and(|&c| nodes[c].weight == nodes[b].weight)
            || nodes[a].weight == nodes[b].weight;
        let mut symbols = nodes[a].symbols.clone();
        symbols.extend(&nodes[b].symbols);
        let weight = nodes[a].weight + nodes[b].weight;
        nodes.push(Node {
            symbols,
            weight,
            children: Some((a, b)),
        });
        let new = nodes.len() - 1;
        open.drain(..2);
        open.push(new);
        merges.push((a, b, new));
        let waiting: Vec<String> = {
            let mut o = open.clone();
            o.sort_by_key(|&i| (nodes[i].weight, i));
            o.iter()
                .map(|&i| format!("{}:{}", nodes[i].name(), nodes[i].weight))
                .collect()
        };
        let row = trace.table.rows.len();
        let k = merges.len();
        let s = trace.push(
            Step::new(
                if tie { 2 } else { 1 },
                Message::new(if tie {
                    "huffman.msg.merge_tie"
                } else {
                    "huffman.msg.merge"
                })
                .arg("k", int(k))
                .arg("left", nodes[a].name())
                .arg("w_left", int(nodes[a].weight))
                .arg("right", nodes[b].name())
                .arg("w_right", int(nodes[b].weight))
                .arg("node", nodes[new].name())
                .arg("weight", int(weight))
                .arg("waiting", waiting.join(", ")),
            )
            .var("node", nodes[new].name())
            .var("weight", int(weight))
            .row(row),
        );
        trace.table.push(
            Some(s),
            vec![
                int(k),
                Value::Text(nodes[a].name()),
                int(nodes[a].weight),
                Value::Text(nodes[b].name()),
                int(nodes[b].weight),
                Value::Text(nodes[new].name()),
                int(weight),
            ],
        );
    }
    let root = open.first().copied().unwrap_or(0);

    // The codes: 0 to the left, 1 to the right; a lone leaf gets 0.
    let mut codes: BTreeMap<char, String> = BTreeMap::new();
    if nodes[root].children.is_none() {
        codes.insert(nodes[root].symbols[0], "0".to_string());
    } else {
        let mut stack = vec![(root, String::new())];
        while let Some((i, prefix)) = stack.pop() {
            match nodes[i].children {
                Some((l, r)) => {
                    stack.push((r, format!("{prefix}1")));
                    stack.push((l, format!("{prefix}0")));
                }
                None => {
                    codes.insert(nodes[i].symbols[0], prefix);
                }
            }
        }
    }
    let mut code_table = Table::new(
        "codes",
        "huffman.table.codes",
        &[
            ("symbol", "huffman.col.symbol"),
            ("count", "huffman.col.count"),
            ("code", "huffman.col.code"),
            ("length", "huffman.col.length"),
            ("bits", "huffman.col.bits"),
        ],
    );
    for (c, code) in &codes {
        let w = freq.get(c).copied().unwrap_or(0);
        code_table.push(
            None,
            vec![
                Value::Text(show_symbol(*c)),
                int(w),
                Value::Text(code.clone()),
                int(code.len()),
                int(code.len() * w),
            ],
        );
    }
    let mut step = Step::new(
        3,
        Message::new(if nodes[root].children.is_none() {
            "huffman.msg.codes_single"
        } else {
            "huffman.msg.codes"
        }),
    );
    step.tables.push(code_table.clone());
    trace.push(step);
    trace.tables.push(code_table);

    let encoded: String = text
        .iter()
        .map(|c| codes.get(c).map_or("", String::as_str))
        .collect();
    let bits = encoded.len();
    let fixed = fixed_width(freq.len());
    let fixed_bits = fixed * n;
    let shown_bits = if bits > 120 {
        format!("{}…", &encoded[..120])
    } else {
        encoded.clone()
    };
    let mean = ((bits as f64) / (n as f64) * 1e4).round() / 1e4;
    trace.push(
        Step::new(
            4,
            Message::new("huffman.msg.encoded")
                .arg("bits", int(bits))
                .arg("encoded", shown_bits)
                .arg("mean", mean)
                .arg("fixed", int(fixed))
                .arg("fixed_bits", int(fixed_bits))
                .arg("ascii_bits", int(8 * n)),
        )
        .var("bits", int(bits))
        .var("fixed", int(fixed_bits))
        .var("ascii", int(8 * n)),
    );

    // Decoding: walk from the root, a bit at a time, until a leaf.
    let mut decode_table = Table::new(
        "decode",
        "huffman.table.decode",
        &[
            ("k", "k"),
            ("bits", "huffman.col.read"),
            ("symbol", "huffman.col.symbol"),
        ],
    );
    let by_code: BTreeMap<&str, char> = codes.iter().map(|(c, s)| (s.as_str(), *c)).collect();
    let mut pos = 0;
    let mut k = 0;
    while pos < encoded.len() && k < 200 {
        let Some((len, c)) = (1..=encoded.len() - pos)
            .find_map(|l| by_code.get(&encoded[pos..pos + l]).map(|c| (l, *c)))
        else {
            break;
        };
        k += 1;
        let read = &encoded[pos..pos + len];
        decode_table.push(
            None,
            vec![
                int(k),
                Value::Text(read.to_string()),
                Value::Text(show_symbol(c)),
            ],
        );
        // The first symbols one step each, as a student decodes them.
        if k <= DECODE_STEPS {
            let path: String = read
                .chars()
                .map(|b| if b == '0' { 'L' } else { 'R' })
                .collect();
            let mut step = Step::new(
                5,
                Message::new("huffman.msg.decode_symbol")
                    .arg("k", int(k))
                    .arg("bits", read)
                    .arg("path", path.as_str())
                    .arg("symbol", show_symbol(c)),
            )
            .var("bits", read)
            .var("symbol", show_symbol(c));
            step.tables.push(decode_table.clone());
            trace.push(step);
        }
        pos += len;
    }
    let mut step = Step::new(5, Message::new("huffman.msg.decode").arg("n", int(k)));
    step.tables.push(decode_table);
    trace.push(step);

    trace.summary.push(
        Message::new("huffman.sum")
            .arg("bits", int(bits))
            .arg("fixed_bits", int(fixed_bits)),
    );
    let code_json: serde_json::Map<String, serde_json::Value> = codes
        .iter()
        .map(|(c, s)| (c.to_string(), serde_json::json!(s)))
        .collect();
    let freq_json: serde_json::Map<String, serde_json::Value> = freq
        .iter()
        .map(|(c, w)| (c.to_string(), serde_json::json!(w)))
        .collect();
    trace.result = serde_json::json!({
        "codes": code_json,
        "frequencies": freq_json,
        "bits": bits,
        "encoded": encoded,
        "fixed_bits": fixed_bits,
        "ascii_bits": 8 * n,
    });
    Ok(Huffman {
        trace,
        nodes,
        merges,
        root,
        codes,
        encoded,
        fixed_bits,
    })
}

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, HuffmanInput)> {
    let t = |s: &str| HuffmanInput { text: s.into() };
    vec![
        ("huffman.preset.abracadabra", HuffmanInput::default()),
        ("huffman.preset.mississippi", t("MISSISSIPPI")),
        ("huffman.preset.skewed", t("AAAAAAAABBBBCCD")),
        ("huffman.preset.even", t("ABCDABCD")),
        ("huffman.preset.single", t("AAAA")),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e("huffman.title", "Huffman coding", "Huffman-Kodierung"),
    e(
        "huffman.table.merges",
        "Building the tree",
        "Aufbau des Baums",
    ),
    e("huffman.table.frequencies", "Frequencies", "Häufigkeiten"),
    e("huffman.table.codes", "Codes", "Codes"),
    e("huffman.table.decode", "Decoding", "Dekodierung"),
    e("huffman.col.left", "left (0)", "links (0)"),
    e("huffman.col.w_left", "weight", "Gewicht"),
    e("huffman.col.right", "right (1)", "rechts (1)"),
    e("huffman.col.node", "new node", "neuer Knoten"),
    e("huffman.col.weight", "its weight", "sein Gewicht"),
    e("huffman.col.symbol", "symbol", "Symbol"),
    e("huffman.col.count", "count", "Anzahl"),
    e("huffman.col.p", "p", "p"),
    e("huffman.col.code", "code", "Code"),
    e("huffman.col.length", "length", "Länge"),
    e("huffman.col.bits", "bits", "Bits"),
    e("huffman.col.read", "bits read", "gelesene Bits"),
    e(
        "huffman.code.0",
        "count every symbol; every symbol is a leaf, weighted by its count",
        "zähle jedes Symbol; jedes Symbol ist ein Blatt, gewichtet mit seiner Anzahl",
    ),
    e(
        "huffman.code.1",
        "while more than one node is open: take the two lightest, left (0) the lighter",
        "solange mehr als ein Knoten offen ist: nimm die zwei leichtesten, links (0) den leichteren",
    ),
    e(
        "huffman.code.2",
        "  ties: leaves before inner nodes, leaves by symbol, inner nodes as made",
        "  Grenzfall gleicher Gewichte: Blätter vor inneren Knoten, Blätter nach Symbol, innere Knoten wie erzeugt",
    ),
    e(
        "huffman.code.3",
        "the code of a symbol: the bits on the path from the root to its leaf",
        "der Code eines Symbols: die Bits auf dem Weg von der Wurzel zu seinem Blatt",
    ),
    e(
        "huffman.code.4",
        "encode: the codes one after the other; compare with a fixed-length code",
        "kodiere: die Codes hintereinander; vergleiche mit einem Code fester Länge",
    ),
    e(
        "huffman.code.5",
        "decode: from the root, follow the bits until a leaf; write its symbol; start again",
        "dekodiere: von der Wurzel den Bits folgen bis zu einem Blatt; sein Symbol schreiben; von vorn",
    ),
    e(
        "huffman.msg.frequencies",
        "The text has {n} symbols, {k} of them different. Each becomes a leaf weighted by its count.",
        "Der Text hat {n} Symbole, davon {k} verschiedene. Jedes wird ein Blatt mit seiner Anzahl als Gewicht.",
    ),
    e(
        "huffman.msg.merge",
        "Merge {k}: the two lightest nodes {left} ({w_left}) and {right} ({w_right}) become the children of {node} with weight {weight}. Open: {waiting}.",
        "Verschmelzung {k}: die zwei leichtesten Knoten {left} ({w_left}) und {right} ({w_right}) werden Kinder von {node} mit Gewicht {weight}. Offen: {waiting}.",
    ),
    e(
        "huffman.msg.merge_tie",
        "Merge {k}: equal weights, decided by the tie rule (leaves first, by symbol; inner nodes as made): {left} ({w_left}) left and {right} ({w_right}) right become {node} with weight {weight}. Open: {waiting}.",
        "Verschmelzung {k}: gleiche Gewichte, entschieden nach der Regel (Blätter zuerst, nach Symbol; innere Knoten wie erzeugt): {left} ({w_left}) links und {right} ({w_right}) rechts werden {node} mit Gewicht {weight}. Offen: {waiting}.",
    ),
    e(
        "huffman.msg.codes",
        "The codes are read from the root to the leaves: 0 for every step to the left, 1 to the right. No code is the beginning of another (every symbol is a leaf), so the bits decode without separators.",
        "Die Codes werden von der Wurzel zu den Blättern gelesen: 0 für jeden Schritt nach links, 1 nach rechts. Kein Code ist der Anfang eines anderen (jedes Symbol ist ein Blatt), also lassen sich die Bits ohne Trennzeichen dekodieren.",
    ),
    e(
        "huffman.msg.codes_single",
        "Only one symbol: the tree is a single leaf; by convention its code is 0, one bit per symbol.",
        "Nur ein Symbol: der Baum ist ein einzelnes Blatt; vereinbarungsgemäß ist sein Code 0, ein Bit je Symbol.",
    ),
    e(
        "huffman.msg.encoded",
        "The coded text has {bits} bits ({mean} per symbol): {encoded}. A fixed-length code needs {fixed} bits per symbol, {fixed_bits} bits; ASCII needs {ascii_bits}.",
        "Der kodierte Text hat {bits} Bits ({mean} je Symbol): {encoded}. Ein Code fester Länge braucht {fixed} Bits je Symbol, {fixed_bits} Bits; ASCII braucht {ascii_bits}.",
    ),
    e(
        "huffman.msg.decode",
        "Decoding walks the tree from the root, one bit at a time, and writes a symbol at each leaf: {n} symbols.",
        "Beim Dekodieren wird der Baum von der Wurzel aus Bit für Bit durchlaufen; an jedem Blatt wird ein Symbol geschrieben: {n} Symbole.",
    ),
    e(
        "huffman.msg.decode_symbol",
        "Decoding symbol {k}: from the root the bits {bits} lead {path} (L = 0, R = 1) to the leaf {symbol}; write {symbol} and start again at the root.",
        "Dekodieren von Symbol {k}: von der Wurzel führen die Bits {bits} über {path} (L = 0, R = 1) zum Blatt {symbol}; {symbol} schreiben und wieder bei der Wurzel beginnen.",
    ),
    e(
        "huffman.sum",
        "{bits} bits (fixed length: {fixed_bits})",
        "{bits} Bits (feste Länge: {fixed_bits})",
    ),
    e("huffman.preset.abracadabra", "ABRACADABRA", "ABRACADABRA"),
    e("huffman.preset.mississippi", "MISSISSIPPI", "MISSISSIPPI"),
    e(
        "huffman.preset.skewed",
        "Skewed counts 8, 4, 2, 1",
        "Schiefe Häufigkeiten 8, 4, 2, 1",
    ),
    e(
        "huffman.preset.even",
        "Equal counts: no gain over fixed length",
        "Gleiche Häufigkeiten: kein Gewinn gegenüber fester Länge",
    ),
    e("huffman.preset.single", "One symbol only", "Nur ein Symbol"),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn code(t: &str) -> Huffman {
        huffman(&HuffmanInput { text: t.into() }).unwrap()
    }

    #[test]
    fn abracadabra_by_hand() {
        // A 5, B 2, C 1, D 1, R 2: C+D = 2 (CD); then B 2 and R 2 (leaves before CD) = BR 4;
        // CD 2 + BR 4 = CDBR 6; A 5 + CDBR 6 = 11.
        let h = code("ABRACADABRA");
        let c = |s: char| h.codes[&s].as_str();
        assert_eq!(
            (c('A'), c('C'), c('D'), c('B'), c('R')),
            ("0", "100", "101", "110", "111")
        );
        assert_eq!(h.bits(), 5 + 3 * 2 * 2 + 3 + 3);
        assert_eq!(h.fixed_bits, 33);
        assert_eq!(h.trace.table.rows[0].cells[5], Value::Text("CD".into()));
        assert_eq!(h.trace.table.rows[1].cells[5], Value::Text("BR".into()));
        // Frequencies, 4 merges, the codes, the encoded text, 11 symbols decoded, the table.
        assert_eq!(h.trace.steps.len(), 1 + 4 + 1 + 1 + 11 + 1);
        let third = &h.trace.steps[7 + 2];
        assert_eq!(third.get("bits"), Some(&Value::Text("111".into())));
        assert_eq!(third.get("symbol"), Some(&Value::Text("R".into())));
    }

    #[test]
    fn one_symbol_gets_one_bit() {
        let h = code("AAAA");
        assert_eq!(h.codes[&'A'], "0");
        assert_eq!(h.bits(), 4);
        assert!(h.merges.is_empty());
    }
}
