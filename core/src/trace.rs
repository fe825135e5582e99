//! The trace model: one run of an algorithm as plain, serialisable data.
//!
//! A [`Trace`] holds the input, the pseudocode (as message keys), the ordered [`Step`]s and the
//! result. Each step names the pseudocode line it executes, explains itself with a [`Message`],
//! and carries the state a student writes down: named variables, the row of the trace table it
//! belongs to, and any tables of its own (an active edge table, say). A trace is computed once;
//! stepping, jumping and exporting only read it.
//!
//! The JSON form is versioned by [`SCHEMA_VERSION`] and documented in `docs/trace-schema.md`.

use crate::i18n::{Entry, Lang, Message, e};
pub use crate::value::{Frac, LongFrac, MAX_FORMAT_DECIMALS, Value, format_decimal};
use serde::{Deserialize, Serialize};

/// The version of the JSON schema written by this build.
pub const SCHEMA_VERSION: u32 = 1;

/// A named variable of a step: `d = -3`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Var {
    /// The name as the course writes it.
    pub name: String,
    /// The value.
    pub value: Value,
}

/// A column of a table: a machine key (JSON, CSV) and a label (message key or literal symbol).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Column {
    /// Stable machine name.
    pub key: String,
    /// Header: a catalogue key, or a literal symbol without a dot.
    pub label: String,
}

/// A row of a table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The step a click on this row jumps to.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<usize>,
    /// One cell per column.
    pub cells: Vec<Value>,
}

/// A table a student writes: the trace table, an edge table, an AET.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Table {
    /// Stable machine name (`trace`, `edge_table`, `aet`).
    pub id: String,
    /// Title: a catalogue key.
    pub title: String,
    /// The columns.
    pub columns: Vec<Column>,
    /// The rows.
    pub rows: Vec<Row>,
}

impl Table {
    /// An empty table with the given columns, each `(key, label)`.
    pub fn new(id: &str, title: &str, columns: &[(&str, &str)]) -> Self {
        Self {
            id: id.to_string(),
            title: title.to_string(),
            columns: columns
                .iter()
                .map(|(key, label)| Column {
                    key: (*key).to_string(),
                    label: (*label).to_string(),
                })
                .collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row; `cells` must have one value per column.
    pub fn push(&mut self, step: Option<usize>, cells: Vec<Value>) {
        debug_assert_eq!(cells.len(), self.columns.len(), "row width in {}", self.id);
        self.rows.push(Row { step, cells });
    }
}

/// One step of a run.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Step {
    /// The pseudocode line executed (index into [`Trace::pseudocode`]).
    pub line: Option<usize>,
    /// What happens, in words.
    pub message: Message,
    /// The variables after the step, in the order a student lists them.
    #[serde(default)]
    pub vars: Vec<Var>,
    /// The row of the main trace table this step belongs to.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub row: Option<usize>,
    /// Tables that belong to this step alone (for example the AET of one scanline).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tables: Vec<Table>,
    /// Algorithm-specific machine-readable state, flattened into the step's JSON object.
    #[serde(flatten)]
    pub data: serde_json::Map<String, serde_json::Value>,
}

impl Step {
    /// A step at pseudocode `line` with its explanation.
    pub fn new(line: usize, message: Message) -> Self {
        Self {
            line: Some(line),
            message,
            ..Self::default()
        }
    }

    /// Adds a variable.
    #[must_use]
    pub fn var(mut self, name: &str, value: impl Into<Value>) -> Self {
        self.vars.push(Var {
            name: name.to_string(),
            value: value.into(),
        });
        self
    }

    /// Sets the highlighted row.
    #[must_use]
    pub fn row(mut self, row: usize) -> Self {
        self.row = Some(row);
        self
    }

    /// Looks a variable up by name.
    pub fn get(&self, name: &str) -> Option<&Value> {
        self.vars.iter().find(|v| v.name == name).map(|v| &v.value)
    }
}

/// One run of an algorithm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trace {
    /// Schema version of this JSON form.
    pub schema_version: u32,
    /// Machine name of the algorithm (`bresenham`, `wtv`, ...).
    pub algorithm: String,
    /// Title: a catalogue key.
    pub title: String,
    /// The input, as the algorithm's own input struct serialises it.
    pub input: serde_json::Value,
    /// The pseudocode, one catalogue key per line.
    pub pseudocode: Vec<String>,
    /// The main trace table, one row per thing a student writes a line for.
    pub table: Table,
    /// Further tables of the whole run (for example an edge table).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tables: Vec<Table>,
    /// The steps in order.
    pub steps: Vec<Step>,
    /// The result, machine-readable.
    pub result: serde_json::Value,
    /// The result and any notices in words.
    #[serde(default)]
    pub summary: Vec<Message>,
}

/// Why a stored trace cannot be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// Not JSON of the trace schema.
    #[error("not a trace file: {0}")]
    Json(#[from] serde_json::Error),
    /// Written by a newer version.
    #[error("trace schema version {found} is newer than this program's version {SCHEMA_VERSION}")]
    Version {
        /// The version in the file.
        found: u32,
    },
    /// Internally inconsistent.
    #[error("inconsistent trace: {0}")]
    Inconsistent(String),
}

impl crate::Explain for LoadError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        match self {
            LoadError::Json(e) => Message::new("trace.err.json").arg("text", e.to_string()),
            LoadError::Version { found } => Message::new("trace.err.version")
                .arg("found", i64::from(*found))
                .arg("ours", i64::from(SCHEMA_VERSION)),
            LoadError::Inconsistent(text) => {
                Message::new("trace.err.inconsistent").arg("text", text.as_str())
            }
        }
    }
}

impl Trace {
    /// A new trace with no steps.
    pub fn new(algorithm: &str, title: &str, input: serde_json::Value, table: Table) -> Self {
        Self {
            schema_version: SCHEMA_VERSION,
            algorithm: algorithm.to_string(),
            title: title.to_string(),
            input,
            pseudocode: Vec::new(),
            table,
            tables: Vec::new(),
            steps: Vec::new(),
            result: serde_json::Value::Null,
            summary: Vec::new(),
        }
    }

    /// Appends a step and returns its index.
    pub fn push(&mut self, step: Step) -> usize {
        self.steps.push(step);
        self.steps.len() - 1
    }

    /// The JSON form (pretty-printed).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    /// Loads a trace from its JSON form and checks that it is consistent.
    pub fn from_json(text: &str) -> Result<Self, LoadError> {
        let trace: Trace = serde_json::from_str(text)?;
        if trace.schema_version > SCHEMA_VERSION {
            return Err(LoadError::Version {
                found: trace.schema_version,
            });
        }
        let all_tables = std::iter::once(&trace.table)
            .chain(&trace.tables)
            .chain(trace.steps.iter().flat_map(|s| &s.tables));
        for table in all_tables {
            if let Some(r) = table
                .rows
                .iter()
                .find(|r| r.cells.len() != table.columns.len())
            {
                return Err(LoadError::Inconsistent(format!(
                    "a row of table '{}' has {} cells for {} columns",
                    table.id,
                    r.cells.len(),
                    table.columns.len()
                )));
            }
        }
        for (i, s) in trace.steps.iter().enumerate() {
            if s.line.is_some_and(|l| l >= trace.pseudocode.len()) {
                return Err(LoadError::Inconsistent(format!(
                    "step {i} names a pseudocode line that does not exist"
                )));
            }
            if s.row.is_some_and(|r| r >= trace.table.rows.len()) {
                return Err(LoadError::Inconsistent(format!(
                    "step {i} names a table row that does not exist"
                )));
            }
        }
        Ok(trace)
    }

    /// The title in `lang`.
    pub fn title_text(&self, lang: Lang) -> String {
        crate::i18n::text(&self.title, lang)
    }
}

/// Shared words of every trace.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "trace.err.json",
        "not a trace file: {text}",
        "keine Trace-Datei: {text}",
    ),
    e(
        "trace.err.version",
        "trace schema version {found} is newer than this program's version {ours}",
        "die Schema-Version {found} der Trace-Datei ist neuer als die dieses Programms ({ours})",
    ),
    e(
        "trace.err.inconsistent",
        "inconsistent trace: {text}",
        "widersprüchliche Trace-Datei: {text}",
    ),
    e("trace.step", "Step {n}", "Schritt {n}"),
    e("trace.steps", "Steps", "Schritte"),
    e("trace.input", "Input", "Eingabe"),
    e("trace.result", "Result", "Ergebnis"),
    e("trace.table", "Trace table", "Tabelle"),
    e("trace.pseudocode", "Pseudocode", "Pseudocode"),
    e("trace.variables", "Variables", "Variablen"),
    e("trace.explanation", "Explanation", "Erklärung"),
    e("trace.line", "line", "Zeile"),
    // The inputs' fields, as exports list them: English keeps the machine name of the JSON.
    e("input.from", "from", "von"),
    e("input.to", "to", "nach"),
    e("input.ties", "ties", "Grenzfall"),
    e("input.window", "window", "Fenster"),
    e("input.viewport", "viewport", "Viewport"),
    e("input.points", "points", "Punkte"),
    e("input.y_axis", "y_axis", "y-Achse"),
    e("input.letterbox", "letterbox", "Seitenverhältnis erhalten"),
    e("input.point", "point", "Punkt"),
    e("input.normal", "normal", "Normale"),
    e("input.viewer", "viewer", "Beobachterpunkt"),
    e("input.material", "material", "Material"),
    e("input.lights", "lights", "Lichtquellen"),
    e("input.model", "model", "Modell"),
    e(
        "input.drop_specular_when_unlit",
        "drop_specular_when_unlit",
        "Glanzlicht weglassen, wo unbeleuchtet",
    ),
    e("input.value", "value", "Wert"),
    e("input.matrix", "matrix", "Matrix"),
    e("input.cmyk", "cmyk", "CMYK-Regel"),
    e("input.out_of_gamut", "out_of_gamut", "außerhalb des Gamuts"),
    e("input.method", "method", "Verfahren"),
    e("input.bits", "bits", "Bitreihenfolge"),
    e("input.subject", "subject", "Polygon"),
    e("input.clip", "clip", "Clipbereich"),
    e("input.primitive", "primitive", "Primitiv"),
    e("input.vertices", "vertices", "Ecken"),
    e("input.rule", "rule", "Regel"),
    e("input.removal", "removal", "Entfernen der Kanten"),
    e("input.colours", "colours", "Farben"),
    e("input.world_from_model", "world_from_model", "Modellmatrix"),
    e("input.camera", "camera", "Kamera"),
    e("input.op", "op", "Operation"),
    e("input.u", "u", "u"),
    e("input.v", "v", "v"),
    e("input.w", "w", "w"),
    e("input.n", "n", "n"),
    e("input.form", "form", "Darstellung"),
    e("input.r1", "r1", "r1"),
    e("input.r2", "r2", "r2"),
    e("input.d", "d", "d"),
    e("input.n1", "n1", "n1"),
    e("input.n2", "n2", "n2"),
    e("input.angle", "angle", "Winkel"),
    e("input.focal", "focal", "Brennweite f"),
    e("input.object", "object", "Gegenstandsweite g"),
    e("input.ops", "ops", "Transformationen"),
    e("input.scene", "scene", "Szene"),
    e("input.nodes", "nodes", "Knoten"),
    e("input.root", "root", "Wurzel"),
    e("input.polygon", "polygon", "Polygon"),
    e("input.min", "min", "kleinste Ecke"),
    e("input.max", "max", "größte Ecke"),
    e("input.origin", "origin", "Ursprung V"),
    e("input.direction", "direction", "Richtung r"),
    e("input.pitfall", "pitfall", "Druckfehler α_max ← max"),
    e("input.surface", "surface", "Fläche"),
    e("input.mesh", "mesh", "Netz"),
    e("input.background", "background", "Hintergrund"),
    e("input.pixel", "pixel", "Pixel"),
    e("input.depth", "depth", "Rekursionstiefe"),
    e("input.shadows", "shadows", "Schatten"),
    e("input.texture", "texture", "Textur"),
    e("input.s", "s", "s"),
    e("input.t", "t", "t"),
    e("input.filter", "filter", "Filter"),
    e("input.wrap_s", "wrap of s", "Randbehandlung von s"),
    e("input.wrap_t", "wrap of t", "Randbehandlung von t"),
    e("input.texture_size", "texture size", "Texturgröße"),
    e(
        "input.footprint",
        "pixels across the texture",
        "Pixel über die Texturbreite",
    ),
    e("input.table", "table", "Tabelle"),
    e("input.plane_s", "plane of s", "Ebene von s"),
    e("input.plane_t", "plane of t", "Ebene von t"),
    e("input.z1", "z₁", "z₁"),
    e("input.z2", "z₂", "z₂"),
    e("input.s1", "S₁", "S₁"),
    e("input.s2", "S₂", "S₂"),
    e("input.beta", "β", "β"),
    e("input.formula", "formula", "Formel"),
    e("input.text", "text", "Text"),
    e("input.decode", "decode", "dekodieren"),
    e("input.values", "values", "Werte"),
    e("input.rgb", "rgb", "RGB"),
    e("input.block", "block", "Block"),
    e("input.quality", "quality", "Qualität"),
    e("input.src", "src", "Quelle"),
    e("input.dst", "dst", "Ziel"),
    e("input.sfactor", "sfactor", "Quellfaktor"),
    e("input.dfactor", "dfactor", "Zielfaktor"),
    e("input.kind", "kind", "Art"),
    e("input.triangles", "triangles", "Dreiecke"),
    e("input.size", "image size", "Bildgröße"),
    e("input.vertex_bytes", "vertex_bytes", "Byte je Ecke"),
    e("input.index_bytes", "index_bytes", "Byte je Index"),
];

/// The label of the input field `key` in `lang` (the key itself where none is catalogued).
pub fn input_label(key: &str, lang: Lang) -> String {
    let catalogued = format!("input.{key}");
    match crate::i18n::template(&catalogued, lang) {
        Some(t) => t.to_string(),
        None => key.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Rational;

    #[test]
    fn values_round_trip_through_json() {
        let values = vec![
            Value::None,
            Value::Bool(true),
            Value::Int(-3),
            Value::Num(1.5),
            Value::from(Rational::new(13, 6).unwrap()),
            Value::Text("NE".into()),
            Value::tuple([Value::Int(3), Value::Num(1.5)]),
            Value::tuple([4i64, 2]),
        ];
        let json = serde_json::to_string(&values).unwrap();
        let back: Vec<Value> = serde_json::from_str(&json).unwrap();
        assert_eq!(values, back);
        assert_eq!(
            json,
            r#"[null,true,-3,1.5,{"num":13,"den":6},"NE",[3,1.5],[4,2]]"#
        );
    }

    #[test]
    fn formats_values() {
        assert_eq!(Value::Num(2.50).format(4), "2.5");
        assert_eq!(Value::Num(-0.00001).format(3), "0");
        assert_eq!(Value::Num(1.0 / 3.0).format(3), "1/3");
        assert_eq!(Value::Num(0.3334).format(3), "0.333");
        assert_eq!(Value::from(Rational::new(-4, 6).unwrap()).format(2), "-2/3");
        assert_eq!(Value::tuple([1i64, 2]).format(2), "(1, 2)");
        assert_eq!(Value::from(f64::NAN), Value::Text("NaN".into()));
    }

    #[test]
    fn catalogue_words_in_cells_follow_the_language() {
        let v = Value::from("pip.cell.vertex");
        assert_eq!(v.format(2), "vertex");
        assert_eq!(v.format_in(2, Lang::De), "Ecke");
        assert_eq!(crate::export::csv_value_in(&v, 2, Lang::De), "Ecke");
        // Texts that are no catalogue key stay as they are.
        for t in ["1.5", "x < 0", "P0P1", "trace.step x", "no.such.key"] {
            assert_eq!(Value::from(t).format_in(2, Lang::De), t);
            assert_eq!(Value::from(t).format(2), t);
        }
        let pair = Value::tuple([Value::from("slab.cell.skip"), Value::Int(1)]);
        assert_eq!(pair.format_in(0, Lang::De), "(überspringen, 1)");
        // The JSON keeps the key.
        assert_eq!(serde_json::to_string(&v).unwrap(), "\"pip.cell.vertex\"");
    }

    #[test]
    fn load_rejects_newer_and_inconsistent() {
        let mut t = Trace::new(
            "x",
            "trace.table",
            serde_json::json!({}),
            Table::new("trace", "trace.table", &[("a", "a")]),
        );
        t.table.push(Some(0), vec![Value::Int(1)]);
        t.pseudocode.push("trace.line".into());
        t.push(Step::new(0, Message::new("trace.step")).row(0));
        let ok = Trace::from_json(&t.to_json()).unwrap();
        assert_eq!(ok, t);
        let mut newer = t.clone();
        newer.schema_version = SCHEMA_VERSION + 1;
        assert!(matches!(
            Trace::from_json(&newer.to_json()),
            Err(LoadError::Version { .. })
        ));
        let mut bad = t.clone();
        bad.steps[0].row = Some(5);
        assert!(matches!(
            Trace::from_json(&bad.to_json()),
            Err(LoadError::Inconsistent(_))
        ));
        assert!(matches!(Trace::from_json("{"), Err(LoadError::Json(_))));
    }
}
