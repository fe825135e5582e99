//! How many vertices a triangle list, a strip, a fan and an indexed buffer send for N
//! triangles (SYLLABUS 9).
//!
//! - **list** (`GL_TRIANGLES`): three vertices per triangle, `3N`;
//! - **strip** (`GL_TRIANGLE_STRIP`): the first triangle three, every further one a single
//!   vertex that forms a triangle with the two before it, `N + 2` (triangle i is
//!   `v_i, v_{i+1}, v_{i+2}`, every second one with two vertices swapped so that all keep the
//!   same orientation);
//! - **fan** (`GL_TRIANGLE_FAN`): a centre vertex shared by all, `N + 2` (triangle i is
//!   `v_0, v_{i+1}, v_{i+2}`);
//! - **indexed** (`glDrawElements`): the same band of triangles as the strip, each distinct
//!   vertex stored once (`N + 2`) and `3N` indices naming them.
//!
//! Bytes: a vertex of 32 bytes (position, normal and texture coordinates as floats) and an
//! index of 4 bytes by default.

use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// The most triangles traced.
pub const MAX_TRIANGLES: u32 = 1000;

/// How the triangles are sent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PrimitiveKind {
    /// Separate triangles.
    #[default]
    List,
    /// A triangle strip.
    Strip,
    /// A triangle fan.
    Fan,
    /// Distinct vertices and an index list.
    Indexed,
}

impl PrimitiveKind {
    /// Every kind.
    pub const ALL: [PrimitiveKind; 4] = [
        PrimitiveKind::List,
        PrimitiveKind::Strip,
        PrimitiveKind::Fan,
        PrimitiveKind::Indexed,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            PrimitiveKind::List => "list",
            PrimitiveKind::Strip => "strip",
            PrimitiveKind::Fan => "fan",
            PrimitiveKind::Indexed => "indexed",
        }
    }
}

/// The primitive and the count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct PrimitivesInput {
    /// How the triangles are sent.
    pub kind: PrimitiveKind,
    /// The number of triangles N.
    pub triangles: u32,
    /// Bytes per vertex.
    pub vertex_bytes: u32,
    /// Bytes per index.
    pub index_bytes: u32,
}

impl Default for PrimitivesInput {
    fn default() -> Self {
        Self {
            kind: PrimitiveKind::Strip,
            triangles: 6,
            vertex_bytes: 32,
            index_bytes: 4,
        }
    }
}

/// Why the count cannot be traced.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PrimitivesError {
    /// N outside 1–[`MAX_TRIANGLES`].
    #[error("the number of triangles {value} lies outside 1–{max}")]
    Triangles {
        /// The value given.
        value: u32,
        /// [`MAX_TRIANGLES`].
        max: u32,
    },
    /// A size of 0 or above 1024 bytes.
    #[error("the size {value} bytes lies outside 1–1024")]
    Bytes {
        /// The value given.
        value: u32,
    },
}

impl crate::Explain for PrimitivesError {
    fn message(&self) -> Message {
        match self {
            PrimitivesError::Triangles { value, max } => Message::new("prim.err.triangles")
                .arg("value", i64::from(*value))
                .arg("max", i64::from(*max)),
            PrimitivesError::Bytes { value } => {
                Message::new("prim.err.bytes").arg("value", i64::from(*value))
            }
        }
    }
}

/// A traced count.
#[derive(Debug, Clone, PartialEq)]
pub struct Primitives {
    /// The trace.
    pub trace: Trace,
    /// The vertices of each triangle, as indices of the vertices sent (list: every triangle its
    /// own three).
    pub triangles: Vec<[u32; 3]>,
    /// The vertices sent (stored, for indexed).
    pub vertices: u32,
    /// The indices (indexed only).
    pub indices: Option<u32>,
}

/// The vertices of triangle `i` of a band (strip and indexed), orientation kept.
pub fn band_triangle(i: u32) -> [u32; 3] {
    if i.is_multiple_of(2) {
        [i, i + 1, i + 2]
    } else {
        [i + 1, i, i + 2]
    }
}

/// Counts the vertices of `input.triangles` triangles and traces each triangle.
pub fn primitives(input: &PrimitivesInput) -> Result<Primitives, PrimitivesError> {
    let n = input.triangles;
    if n == 0 || n > MAX_TRIANGLES {
        return Err(PrimitivesError::Triangles {
            value: n,
            max: MAX_TRIANGLES,
        });
    }
    for b in [input.vertex_bytes, input.index_bytes] {
        if b == 0 || b > 1024 {
            return Err(PrimitivesError::Bytes { value: b });
        }
    }
    let kind = input.kind;
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "prim.table",
        &[
            ("t", "prim.col.triangle"),
            ("vertices", "prim.col.vertices"),
            ("new", "prim.col.new"),
            ("sent", "prim.col.sent"),
        ],
    );
    let mut trace = Trace::new("primitives", "prim.title", input_json, table);
    trace.pseudocode = (0..4).map(|i| format!("prim.code.{i}")).collect();
    let mut triangles = Vec::new();
    let mut sent = 0u32;
    for i in 0..n {
        let tri = match kind {
            PrimitiveKind::List => [3 * i, 3 * i + 1, 3 * i + 2],
            PrimitiveKind::Strip | PrimitiveKind::Indexed => band_triangle(i),
            PrimitiveKind::Fan => [0, i + 1, i + 2],
        };
        let new = match kind {
            PrimitiveKind::List | PrimitiveKind::Indexed => 3,
            _ if i == 0 => 3,
            _ => 1,
        };
        sent += new;
        let names: Vec<String> = tri.iter().map(|v| format!("v{v}")).collect();
        let line = match kind {
            PrimitiveKind::List => 0,
            PrimitiveKind::Strip | PrimitiveKind::Fan => 1,
            PrimitiveKind::Indexed => 2,
        };
        let key = match (kind, i) {
            (PrimitiveKind::List, _) => "prim.msg.list",
            (PrimitiveKind::Indexed, _) => "prim.msg.indexed",
            (_, 0) => "prim.msg.first",
            (PrimitiveKind::Strip, _) => "prim.msg.strip",
            (PrimitiveKind::Fan, _) => "prim.msg.fan",
        };
        let row = trace.table.rows.len();
        let s = trace.push(
            Step::new(
                line,
                Message::new(key)
                    .arg("t", i64::from(i + 1))
                    .arg("vertices", names.join(", "))
                    .arg("new", i64::from(new))
                    .arg("sent", i64::from(sent)),
            )
            .var("sent", i64::from(sent))
            .row(row),
        );
        trace.table.push(
            Some(s),
            vec![
                Value::Int(i64::from(i + 1)),
                Value::Text(names.join(", ")),
                Value::Int(i64::from(new)),
                Value::Int(i64::from(sent)),
            ],
        );
        triangles.push(tri);
    }
    let list = 3 * n;
    let (vertices, indices) = match kind {
        PrimitiveKind::List => (list, None),
        PrimitiveKind::Strip | PrimitiveKind::Fan => (n + 2, None),
        PrimitiveKind::Indexed => (n + 2, Some(3 * n)),
    };
    let (vb, ib) = (u64::from(input.vertex_bytes), u64::from(input.index_bytes));
    let bytes = u64::from(vertices) * vb + u64::from(indices.unwrap_or(0)) * ib;
    let list_bytes = u64::from(list) * vb;
    let saved = i64::from(list) - i64::from(vertices);
    let saved_bytes = i64::try_from(list_bytes).unwrap_or(0) - i64::try_from(bytes).unwrap_or(0);
    trace.push(
        Step::new(
            3,
            Message::new(if indices.is_some() {
                "prim.msg.count_indexed"
            } else {
                "prim.msg.count"
            })
            .arg("n", i64::from(n))
            .arg("vertices", i64::from(vertices))
            .arg("indices", i64::from(indices.unwrap_or(0)))
            .arg("list", i64::from(list))
            .arg("saved", saved)
            .arg("bytes", i64::try_from(bytes).unwrap_or(0))
            .arg("list_bytes", i64::try_from(list_bytes).unwrap_or(0))
            .arg("saved_bytes", saved_bytes),
        )
        .var("vertices", i64::from(vertices))
        .var("saved", saved),
    );
    trace.summary.push(
        Message::new("prim.sum")
            .arg("vertices", i64::from(vertices))
            .arg("saved", saved),
    );
    let mut result = serde_json::json!({
        "vertices": vertices,
        "list_vertices": list,
        "saved": saved,
        "bytes": bytes,
        "list_bytes": list_bytes,
    });
    if let Some(ix) = indices {
        result["indices"] = serde_json::json!(ix);
    }
    trace.result = result;
    Ok(Primitives {
        trace,
        triangles,
        vertices,
        indices,
    })
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "prim.title",
        "Triangle lists, strips, fans, indexed buffers",
        "Dreieckslisten, -streifen, -fächer, indizierte Puffer",
    ),
    e("prim.table", "Triangles", "Dreiecke"),
    e("prim.col.triangle", "triangle", "Dreieck"),
    e("prim.col.vertices", "vertices", "Ecken"),
    e("prim.col.new", "new vertices", "neue Ecken"),
    e("prim.col.sent", "sent so far", "bisher gesendet"),
    e(
        "prim.err.triangles",
        "the number of triangles {value} lies outside 1–{max}",
        "die Anzahl der Dreiecke {value} liegt außerhalb von 1–{max}",
    ),
    e(
        "prim.err.bytes",
        "the size {value} bytes lies outside 1–1024",
        "die Größe {value} Byte liegt außerhalb von 1–1024",
    ),
    e(
        "prim.code.0",
        "list: every triangle sends its own three vertices",
        "Liste: jedes Dreieck sendet seine eigenen drei Ecken",
    ),
    e(
        "prim.code.1",
        "strip / fan: three for the first, then one new vertex per triangle",
        "Streifen / Fächer: drei für das erste, dann eine neue Ecke je Dreieck",
    ),
    e(
        "prim.code.2",
        "indexed: every distinct vertex once, three indices per triangle",
        "indiziert: jede verschiedene Ecke einmal, drei Indizes je Dreieck",
    ),
    e(
        "prim.code.3",
        "count and compare with the list (3N)",
        "zählen und mit der Liste (3N) vergleichen",
    ),
    e(
        "prim.msg.list",
        "Triangle {t}: its own vertices {vertices}, 3 new; {sent} sent so far.",
        "Dreieck {t}: seine eigenen Ecken {vertices}, 3 neue; bisher {sent} gesendet.",
    ),
    e(
        "prim.msg.first",
        "Triangle {t}: {vertices}, all 3 new; {sent} sent so far.",
        "Dreieck {t}: {vertices}, alle 3 neu; bisher {sent} gesendet.",
    ),
    e(
        "prim.msg.strip",
        "Triangle {t}: {vertices}; the two vertices before are reused, 1 new (every second triangle with two swapped, so that all face the same way); {sent} sent so far.",
        "Dreieck {t}: {vertices}; die zwei vorigen Ecken werden wiederverwendet, 1 neue (jedes zweite Dreieck mit zwei vertauschten, damit alle gleich orientiert sind); bisher {sent} gesendet.",
    ),
    e(
        "prim.msg.fan",
        "Triangle {t}: {vertices}; the centre v0 and the vertex before are reused, 1 new; {sent} sent so far.",
        "Dreieck {t}: {vertices}; das Zentrum v0 und die vorige Ecke werden wiederverwendet, 1 neue; bisher {sent} gesendet.",
    ),
    e(
        "prim.msg.indexed",
        "Triangle {t}: the indices {vertices}, 3 indices; {sent} indices so far.",
        "Dreieck {t}: die Indizes {vertices}, 3 Indizes; bisher {sent} Indizes.",
    ),
    e(
        "prim.msg.count",
        "{n} triangles send {vertices} vertices ({bytes} bytes) instead of {list} as a list ({list_bytes} bytes): {saved} vertices saved.",
        "{n} Dreiecke senden {vertices} Ecken ({bytes} Byte) statt {list} als Liste ({list_bytes} Byte): {saved} Ecken gespart.",
    ),
    e(
        "prim.msg.count_indexed",
        "{n} triangles store {vertices} vertices and {indices} indices ({bytes} bytes) instead of {list} vertices as a list ({list_bytes} bytes): {saved} vertices, {saved_bytes} bytes saved.",
        "{n} Dreiecke speichern {vertices} Ecken und {indices} Indizes ({bytes} Byte) statt {list} Ecken als Liste ({list_bytes} Byte): {saved} Ecken, {saved_bytes} Byte gespart.",
    ),
    e(
        "prim.sum",
        "{vertices} vertices, {saved} saved",
        "{vertices} Ecken, {saved} gespart",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn count(kind: PrimitiveKind, n: u32) -> Primitives {
        primitives(&PrimitivesInput {
            kind,
            triangles: n,
            ..PrimitivesInput::default()
        })
        .unwrap()
    }

    #[test]
    fn counts_by_hand() {
        assert_eq!(count(PrimitiveKind::List, 6).vertices, 18);
        assert_eq!(count(PrimitiveKind::Strip, 6).vertices, 8);
        assert_eq!(count(PrimitiveKind::Fan, 6).vertices, 8);
        let i = count(PrimitiveKind::Indexed, 6);
        assert_eq!((i.vertices, i.indices), (8, Some(18)));
        assert_eq!(i.trace.result["bytes"], 8 * 32 + 18 * 4);
        assert_eq!(
            count(PrimitiveKind::Strip, 2).triangles,
            vec![[0, 1, 2], [2, 1, 3]]
        );
        assert_eq!(
            count(PrimitiveKind::Fan, 2).triangles,
            vec![[0, 1, 2], [0, 2, 3]]
        );
    }
}
