//! The intensity of a ray tree by hand (SYLLABUS 8): every node is a hit with its local Phong
//! intensity (visibility ρ of each light already in it) and the coefficients `k_s`, `k_t`;
//! `I = I_local + k_s I_r + k_t I_t`, summed from the leaves up; a reflected or transmitted
//! ray that is not given misses and brings the background intensity. Exact.
//!
//! A node is named by its path from the root: `""` (the primary ray's hit), `r` (the hit of
//! the reflected ray), `t` (of the transmitted ray), `rt`, … .

use super::{MAX_TREE_DEPTH, RayError, add, mul, par, txt};
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One hit of the tree.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RayNode {
    /// The path from the root (`""`, `r`, `t`, `rt`, …).
    pub path: String,
    /// `I_local`: ambient plus `ρ_j`-weighted diffuse and specular terms.
    pub local: Rational,
    /// `k_s`, the weight of the reflected ray.
    pub ks: Rational,
    /// `k_t`, the weight of the transmitted ray.
    pub kt: Rational,
}

/// The input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RaySumInput {
    /// The hits, the root (`""`) among them.
    pub nodes: Vec<RayNode>,
    /// The background intensity of a ray that misses.
    pub background: Rational,
}

impl Default for RaySumInput {
    fn default() -> Self {
        let q = |n: i128, d: i128| Rational::new(n, d).unwrap_or(Rational::ZERO);
        let node = |p: &str, l, s, t| RayNode {
            path: p.into(),
            local: l,
            ks: s,
            kt: t,
        };
        Self {
            nodes: vec![
                node("", q(1, 2), q(1, 2), q(1, 4)),
                node("r", q(2, 5), q(1, 2), Rational::ZERO),
                node("t", q(3, 5), Rational::ZERO, Rational::ZERO),
            ],
            background: q(1, 10),
        }
    }
}

/// One node's sum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NodeSum {
    /// The path.
    pub path: String,
    /// `I_r` (the child's sum, or the background).
    pub reflected: Rational,
    /// `I_t`.
    pub transmitted: Rational,
    /// `I = I_local + k_s I_r + k_t I_t`.
    pub intensity: Rational,
}

/// The result.
#[derive(Debug, Clone, PartialEq)]
pub struct RaySum {
    /// The trace.
    pub trace: Trace,
    /// The pixel's intensity, the root's `I`.
    pub intensity: Rational,
    /// Every node's sum, leaves first (the order of the table).
    pub sums: Vec<NodeSum>,
}

fn label(path: &str) -> String {
    if path.is_empty() {
        "I".to_string()
    } else {
        format!("I_{path}")
    }
}

/// The ray tree's sum, stepped from the leaves up.
pub fn ray_sum(input: &RaySumInput) -> Result<RaySum, RayError> {
    let mut nodes: BTreeMap<String, &RayNode> = BTreeMap::new();
    for n in &input.nodes {
        if !n.path.chars().all(|c| c == 'r' || c == 't') {
            return Err(RayError::BadNode(n.path.clone()));
        }
        if n.path.len() > MAX_TREE_DEPTH || nodes.insert(n.path.clone(), n).is_some() {
            return Err(RayError::NodeTwice(n.path.clone()));
        }
        for (name, v) in [("k_s", &n.ks), ("k_t", &n.kt)] {
            if v.signum() < 0 || *v > Rational::ONE {
                return Err(RayError::Coefficient { name });
            }
        }
    }
    if !nodes.contains_key("") {
        return Err(RayError::BadNode(String::new()));
    }
    for p in nodes.keys() {
        if !p.is_empty() && !nodes.contains_key(&p[..p.len() - 1]) {
            return Err(RayError::BadNode(p.clone()));
        }
    }
    // Deepest first, then by path: every child before its parent.
    let mut order: Vec<&String> = nodes.keys().collect();
    order.sort_by(|a, b| b.len().cmp(&a.len()).then(a.cmp(b)));

    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "rsum.table",
        &[
            ("node", "rsum.col.node"),
            ("local", "I_local"),
            ("ks", "k_s"),
            ("ir", "I_r"),
            ("kt", "k_t"),
            ("it", "I_t"),
            ("substituted", "rsum.col.substituted"),
            ("i", "I"),
        ],
    );
    let mut trace = Trace::new("ray-tree", "rsum.title", input_json, table);
    trace.pseudocode = (0..3).map(|i| format!("rsum.code.{i}")).collect();
    let mut sums: BTreeMap<String, Rational> = BTreeMap::new();
    let mut out = Vec::new();
    for path in order {
        let n = nodes[path.as_str()];
        let child = |c: char| -> (Rational, bool) {
            let p = format!("{path}{c}");
            match sums.get(&p) {
                Some(v) => (v.clone(), true),
                None => (input.background.clone(), false),
            }
        };
        let (ir, r_given) = child('r');
        let (it, t_given) = child('t');
        let i = add(&add(&n.local, &mul(&n.ks, &ir)), &mul(&n.kt, &it));
        let sub = format!(
            "{} + {}·{} + {}·{}",
            txt(&n.local),
            par(&n.ks),
            par(&ir),
            par(&n.kt),
            par(&it)
        );
        let name = label(path);
        let row = trace.table.rows.len();
        let s = trace.push(
            Step::new(
                1,
                Message::new(
                    if (r_given || n.ks.signum() == 0) && (t_given || n.kt.signum() == 0) {
                        "rsum.msg.node"
                    } else {
                        "rsum.msg.node_bg"
                    },
                )
                .arg("name", name.as_str())
                .arg("sub", sub.as_str())
                .arg("value", Value::exact(i.clone())),
            )
            .var(&name, Value::exact(i.clone()))
            .row(row),
        );
        trace.table.push(
            Some(s),
            vec![
                Value::from(name.as_str()),
                Value::exact(n.local.clone()),
                Value::exact(n.ks.clone()),
                Value::exact(ir.clone()),
                Value::exact(n.kt.clone()),
                Value::exact(it.clone()),
                Value::from(sub.as_str()),
                Value::exact(i.clone()),
            ],
        );
        sums.insert(path.clone(), i.clone());
        out.push(NodeSum {
            path: path.clone(),
            reflected: ir,
            transmitted: it,
            intensity: i,
        });
    }
    let intensity = sums.get("").cloned().unwrap_or(Rational::ZERO);
    let msg = Message::new("rsum.msg.result").arg("value", Value::exact(intensity.clone()));
    trace.push(Step::new(2, msg.clone()));
    trace.summary.push(msg);
    trace.result = serde_json::json!({
        "intensity": intensity.to_f64(),
        "intensity_exact": intensity.to_string(),
    });
    Ok(RaySum {
        trace,
        intensity,
        sums: out,
    })
}

/// The texts of the ray tree's sum.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "rsum.title",
        "Intensity of the ray tree",
        "Intensität des Strahlbaums",
    ),
    e(
        "rsum.table",
        "Nodes, leaves first",
        "Knoten, Blätter zuerst",
    ),
    e("rsum.col.node", "node", "Knoten"),
    e("rsum.col.substituted", "numbers put in", "eingesetzt"),
    e(
        "rsum.code.0",
        "I_local = k_a L_a + Σ_j ρ_j (k_d L_d (n̂·l̂_j) + k_s L_s (r̂·v̂)^n), ρ_j ∈ {0, 1} by the shadow ray",
        "I_lokal = k_a L_a + Σ_j ρ_j (k_d L_d (n̂·l̂_j) + k_s L_s (r̂·v̂)^n), ρ_j ∈ {0, 1} durch den Schattenstrahl",
    ),
    e(
        "rsum.code.1",
        "I = I_local + k_s I_r + k_t I_t (a ray that misses: the background)",
        "I = I_lokal + k_s I_r + k_t I_t (ein Strahl ohne Treffer: der Hintergrund)",
    ),
    e(
        "rsum.code.2",
        "the pixel gets the root's I",
        "das Pixel erhält das I der Wurzel",
    ),
    e(
        "rsum.msg.node",
        "{name} = {sub} = {value}",
        "{name} = {sub} = {value}",
    ),
    e(
        "rsum.msg.node_bg",
        "{name} = {sub} = {value} (a child ray that is not given misses and sees the background)",
        "{name} = {sub} = {value} (ein nicht angegebener Kindstrahl trifft nichts und sieht den Hintergrund)",
    ),
    e(
        "rsum.msg.result",
        "The pixel's intensity I = {value}.",
        "Die Intensität des Pixels I = {value}.",
    ),
];
