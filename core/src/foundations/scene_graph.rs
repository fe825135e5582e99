//! The scene graph walked with a matrix stack (SYLLABUS 4), traced step by step with exact
//! matrices.
//!
//! A graph is a DAG of groups, transform nodes (a product written as for
//! [`super::transform`]) and primitives (leaves). The walk is depth-first: entering a
//! transform node pushes a copy of the CTM (the top of the stack) and multiplies the node's
//! matrix from the right (a transform in local coordinates); a primitive is drawn with the CTM;
//! leaving the node pops. Every root-to-leaf path is one drawn primitive, so a node with two
//! parents is drawn twice. The viewing transform would sit above the root; here the root's
//! CTM is the identity, so the CTMs are `world_from_model`.

use super::transform::{TransformError, compose, parse_ops};
use super::{Scalar, identity, mat_mul, matrix_json, matrix_table, matrix_text};
use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// What a node does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum NodeKind {
    /// Only groups its children.
    Group,
    /// Multiplies the product `ops` onto the CTM from the right.
    Transform {
        /// The product as written, e.g. `T(0,1,0) S(2,0.1,1)`.
        ops: String,
    },
    /// A leaf: draws this primitive with the CTM.
    Primitive {
        /// What is drawn (`cube`).
        shape: String,
    },
}

/// A node of the graph.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Node {
    /// The name the trace shows.
    pub name: String,
    /// What it does (written flat: `"kind": "transform", "ops": "…"`).
    #[serde(flatten)]
    pub kind: NodeKind,
    /// Children by index.
    #[serde(default)]
    pub children: Vec<usize>,
}

/// A scene graph: nodes and the root.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Graph {
    /// The nodes.
    pub nodes: Vec<Node>,
    /// The root's index.
    pub root: usize,
}

impl Graph {
    fn add(&mut self, name: &str, kind: NodeKind, children: Vec<usize>) -> usize {
        self.nodes.push(Node {
            name: name.to_string(),
            kind,
            children,
        });
        self.nodes.len() - 1
    }
}

/// The deepest path.
pub const MAX_DEPTH: usize = 32;
/// The most primitives drawn.
pub const MAX_DRAWS: usize = 256;

/// The built-in scenes.
pub const SCENES: [&str; 3] = ["table", "arm", "bicycle"];

/// Why a graph cannot be walked.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SceneGraphError {
    /// An unknown built-in scene.
    #[error("unknown scene '{name}'; the scenes are {known}", known = SCENES.join(", "))]
    Unknown {
        /// The name asked for.
        name: String,
    },
    /// A child or the root names no node.
    #[error("node {0} does not exist")]
    NoSuchNode(usize),
    /// A cycle, or deeper than [`MAX_DEPTH`], or more than [`MAX_DRAWS`] primitives.
    #[error(
        "the graph is too deep or has a cycle (at most {MAX_DEPTH} levels and {MAX_DRAWS} drawn primitives)"
    )]
    TooLarge,
    /// `--at` names no operation of the walk.
    #[error("the walk has operations 1 to {count}, not {at}")]
    NoSuchStep {
        /// The operation asked for.
        at: usize,
        /// How many operations the walk has.
        count: usize,
    },
    /// A graph given as JSON cannot be read.
    #[error("cannot read the graph: {0}")]
    BadGraph(String),
    /// A transform node's product cannot be read.
    #[error("node '{node}': {error}")]
    Ops {
        /// The node.
        node: String,
        /// Why.
        error: TransformError,
    },
}

impl crate::Explain for SceneGraphError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        match self {
            SceneGraphError::Unknown { name } => Message::new("scene_graph.err.unknown")
                .arg("name", name.as_str())
                .arg("known", SCENES.join(", ")),
            SceneGraphError::NoSuchNode(n) => {
                Message::new("scene_graph.err.no_such_node").arg("node", *n)
            }
            SceneGraphError::TooLarge => Message::new("scene_graph.err.too_large")
                .arg("depth", MAX_DEPTH)
                .arg("draws", MAX_DRAWS),
            SceneGraphError::NoSuchStep { at, count } => {
                Message::new("scene_graph.err.no_such_step")
                    .arg("at", *at)
                    .arg("count", *count)
            }
            SceneGraphError::BadGraph(reason) => {
                Message::new("scene_graph.err.bad_graph").arg("reason", reason.as_str())
            }
            SceneGraphError::Ops { node, error } => {
                let inner = error.message();
                Message::new("scene_graph.err.ops")
                    .arg("node", node.as_str())
                    .arg("inner", inner.key.as_str())
                    .args_from(&inner)
            }
        }
    }
}

/// One operation of the walk.
#[derive(Debug, Clone, PartialEq)]
pub enum StackOp {
    /// Push a copy of the CTM.
    Push {
        /// The node entered.
        node: usize,
    },
    /// `CTM ← CTM · M`.
    Multiply {
        /// The node.
        node: usize,
        /// Its matrix M.
        matrix: Vec<Vec<Scalar>>,
    },
    /// Draw a primitive with the CTM.
    Draw {
        /// The node.
        node: usize,
    },
    /// Pop.
    Pop {
        /// The node left.
        node: usize,
    },
}

/// A drawn primitive.
#[derive(Debug, Clone, PartialEq)]
pub struct Draw {
    /// The primitive node.
    pub node: usize,
    /// Its shape.
    pub shape: String,
    /// The node path from the root.
    pub path: Vec<usize>,
    /// The CTM it is drawn with (`world_from_model`).
    pub ctm: Vec<Vec<Scalar>>,
}

/// A traced walk.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneWalk {
    /// The trace.
    pub trace: Trace,
    /// The graph walked.
    pub graph: Graph,
    /// Every operation in order, with the stack after it (bottom first; the top is the CTM).
    pub ops: Vec<(StackOp, Vec<Vec<Vec<Scalar>>>)>,
    /// The primitives drawn, in order.
    pub draws: Vec<Draw>,
}

struct Walker<'a> {
    graph: &'a Graph,
    matrices: Vec<Option<Vec<Vec<Scalar>>>>,
    stack: Vec<Vec<Vec<Scalar>>>,
    path: Vec<usize>,
    ops: Vec<(StackOp, Vec<Vec<Vec<Scalar>>>)>,
    draws: Vec<Draw>,
}

impl Walker<'_> {
    fn record(&mut self, op: StackOp) {
        self.ops.push((op, self.stack.clone()));
    }

    fn visit(&mut self, n: usize) -> Result<(), SceneGraphError> {
        let node = self
            .graph
            .nodes
            .get(n)
            .ok_or(SceneGraphError::NoSuchNode(n))?;
        if self.path.len() >= MAX_DEPTH || self.draws.len() >= MAX_DRAWS {
            return Err(SceneGraphError::TooLarge);
        }
        self.path.push(n);
        match &node.kind {
            NodeKind::Group => {
                for &c in &node.children {
                    self.visit(c)?;
                }
            }
            NodeKind::Transform { .. } => {
                let top = self.stack.last().cloned().unwrap_or_else(|| identity(4));
                self.stack.push(top.clone());
                self.record(StackOp::Push { node: n });
                let m = self
                    .matrices
                    .get(n)
                    .cloned()
                    .flatten()
                    .unwrap_or_else(|| identity(4));
                let ctm = mat_mul(&top, &m);
                if let Some(last) = self.stack.last_mut() {
                    *last = ctm;
                }
                self.record(StackOp::Multiply { node: n, matrix: m });
                for &c in &node.children {
                    self.visit(c)?;
                }
                self.stack.pop();
                self.record(StackOp::Pop { node: n });
            }
            NodeKind::Primitive { shape } => {
                let ctm = self.stack.last().cloned().unwrap_or_else(|| identity(4));
                self.draws.push(Draw {
                    node: n,
                    shape: shape.clone(),
                    path: self.path.clone(),
                    ctm,
                });
                self.record(StackOp::Draw { node: n });
                if self.draws.len() > MAX_DRAWS {
                    return Err(SceneGraphError::TooLarge);
                }
            }
        }
        self.path.pop();
        Ok(())
    }
}

mod line {
    pub const PUSH: usize = 0;
    pub const MULTIPLY: usize = 1;
    pub const DRAW: usize = 2;
    pub const POP: usize = 3;
    pub const DONE: usize = 4;
    pub const COUNT: usize = 5;
}

/// Walks `graph` depth-first with a matrix stack and traces every operation.
pub fn walk(graph: &Graph, scene: &str) -> Result<SceneWalk, SceneGraphError> {
    if graph.root >= graph.nodes.len() {
        return Err(SceneGraphError::NoSuchNode(graph.root));
    }
    let mut matrices = Vec::with_capacity(graph.nodes.len());
    for node in &graph.nodes {
        for &c in &node.children {
            if c >= graph.nodes.len() {
                return Err(SceneGraphError::NoSuchNode(c));
            }
        }
        matrices.push(match &node.kind {
            NodeKind::Transform { ops } => Some(compose(&parse_ops(ops).map_err(|error| {
                SceneGraphError::Ops {
                    node: node.name.clone(),
                    error,
                }
            })?)),
            _ => None,
        });
    }
    let mut w = Walker {
        graph,
        matrices,
        stack: vec![identity(4)],
        path: Vec::new(),
        ops: Vec::new(),
        draws: Vec::new(),
    };
    w.visit(graph.root)?;
    let (ops, draws) = (w.ops, w.draws);
    let trace = trace_of(graph, scene, &ops, &draws);
    Ok(SceneWalk {
        trace,
        graph: graph.clone(),
        ops,
        draws,
    })
}

fn trace_of(
    graph: &Graph,
    scene: &str,
    ops: &[(StackOp, Vec<Vec<Vec<Scalar>>>)],
    draws: &[Draw],
) -> Trace {
    let name = |n: usize| graph.nodes.get(n).map_or("?", |x| x.name.as_str());
    let table = Table::new(
        "trace",
        "scene_graph.table",
        &[
            ("op", "scene_graph.col.op"),
            ("node", "scene_graph.col.node"),
            ("depth", "scene_graph.col.depth"),
            ("ctm", "scene_graph.col.ctm"),
        ],
    );
    let input = serde_json::json!({
        "scene": scene,
        "nodes": graph.nodes,
        "root": graph.root,
    });
    let mut trace = Trace::new("scene-graph", "scene_graph.title", input, table);
    trace.pseudocode = (0..line::COUNT)
        .map(|i| format!("scene_graph.code.{i}"))
        .collect();
    let mut draw_index = 0usize;
    for (op, stack) in ops {
        let depth = stack.len();
        let ctm = stack.last().cloned().unwrap_or_else(|| identity(4));
        let (line, message, node, op_name) = match op {
            StackOp::Push { node } => (
                line::PUSH,
                Message::new("scene_graph.msg.push")
                    .arg("node", name(*node))
                    .arg("depth", depth),
                *node,
                "push",
            ),
            StackOp::Multiply { node, matrix } => {
                let ops_text = match &graph.nodes[*node].kind {
                    NodeKind::Transform { ops } => ops.clone(),
                    _ => String::new(),
                };
                (
                    line::MULTIPLY,
                    Message::new("scene_graph.msg.multiply")
                        .arg("node", name(*node))
                        .arg("ops", ops_text)
                        .arg("matrix", matrix_text(matrix))
                        .arg("ctm", matrix_text(&ctm)),
                    *node,
                    "CTM·M",
                )
            }
            StackOp::Draw { node } => {
                draw_index += 1;
                let path: Vec<&str> = draws
                    .get(draw_index - 1)
                    .map(|d| d.path.iter().map(|&n| name(n)).collect())
                    .unwrap_or_default();
                (
                    line::DRAW,
                    Message::new("scene_graph.msg.draw")
                        .arg("node", name(*node))
                        .arg("i", draw_index)
                        .arg("path", path.join(" → "))
                        .arg("ctm", matrix_text(&ctm)),
                    *node,
                    "draw",
                )
            }
            StackOp::Pop { node } => (
                line::POP,
                Message::new("scene_graph.msg.pop")
                    .arg("node", name(*node))
                    .arg("depth", depth),
                *node,
                "pop",
            ),
        };
        let row = trace.table.rows.len();
        let mut step = Step::new(line, message).row(row);
        for (k, m) in stack.iter().enumerate() {
            let title = if k + 1 == depth {
                format!("stack[{k}] = CTM")
            } else {
                format!("stack[{k}]")
            };
            step.tables
                .push(matrix_table(&format!("stack_{k}"), &title, m));
        }
        step.data.insert(
            "stack".into(),
            serde_json::json!(stack.iter().map(|m| matrix_json(m)).collect::<Vec<_>>()),
        );
        step.data.insert("node".into(), serde_json::json!(node));
        let s = trace.push(step);
        trace.table.push(
            Some(s),
            vec![
                Value::from(op_name),
                Value::from(name(node)),
                Value::from(depth),
                Value::from(matrix_text(&ctm)),
            ],
        );
    }
    let shared: Vec<&str> = graph
        .nodes
        .iter()
        .enumerate()
        .filter(|(i, _)| {
            graph
                .nodes
                .iter()
                .filter(|n| n.children.contains(i))
                .count()
                > 1
        })
        .map(|(_, n)| n.name.as_str())
        .collect();
    trace.push(Step::new(
        line::DONE,
        Message::new(if shared.is_empty() {
            "scene_graph.msg.done"
        } else {
            "scene_graph.msg.done_shared"
        })
        .arg("draws", draws.len())
        .arg("shared", shared.join(", ")),
    ));
    let mut ctms = Table::new(
        "draws",
        "scene_graph.table.draws",
        &[
            ("i", "scene_graph.col.i"),
            ("shape", "scene_graph.col.shape"),
            ("path", "scene_graph.col.path"),
            ("ctm", "scene_graph.col.ctm"),
        ],
    );
    for (i, d) in draws.iter().enumerate() {
        let path: Vec<&str> = d.path.iter().map(|&n| name(n)).collect();
        ctms.push(
            None,
            vec![
                Value::from(i + 1),
                Value::from(d.shape.as_str()),
                Value::from(path.join(" → ")),
                Value::from(matrix_text(&d.ctm)),
            ],
        );
    }
    trace.tables.push(ctms);
    trace.summary.push(
        Message::new("scene_graph.sum")
            .arg("draws", draws.len())
            .arg("scene", scene),
    );
    trace.result = serde_json::json!({
        "scene": scene,
        "draws": draws.iter().map(|d| serde_json::json!({
            "node": name(d.node),
            "shape": d.shape,
            "path": d.path.iter().map(|&n| name(n)).collect::<Vec<_>>(),
            "ctm": matrix_json(&d.ctm),
        })).collect::<Vec<_>>(),
        "shared": shared,
    });
    trace
}

/// A built-in scene by name.
pub fn scene(name: &str) -> Result<Graph, SceneGraphError> {
    let mut g = Graph::default();
    let t = |ops: &str| NodeKind::Transform { ops: ops.into() };
    match name.trim().to_ascii_lowercase().as_str() {
        "table" => {
            // One leg node under four placements: a DAG, each leg a path of its own.
            let cube = g.add(
                "cube",
                NodeKind::Primitive {
                    shape: "cube".into(),
                },
                vec![],
            );
            let leg = g.add("leg", t("T(0,0.5,0) S(0.1,1,0.1)"), vec![cube]);
            let top = g.add("top", t("T(0,1,0) S(2,0.1,1)"), vec![cube]);
            let mut children = vec![top];
            for (i, (x, z)) in [
                ("0.9", "0.4"),
                ("-0.9", "0.4"),
                ("0.9", "-0.4"),
                ("-0.9", "-0.4"),
            ]
            .iter()
            .enumerate()
            {
                children.push(g.add(
                    &format!("leg {}", i + 1),
                    t(&format!("T({x},0,{z})")),
                    vec![leg],
                ));
            }
            g.root = g.add("table", t("T(0,0,-5)"), children);
        }
        "arm" => {
            let cube = g.add(
                "cube",
                NodeKind::Primitive {
                    shape: "cube".into(),
                },
                vec![],
            );
            let link3 = g.add("link 3", t("T(0.5,0,0) S(1,0.2,0.2)"), vec![cube]);
            let wrist = g.add("wrist", t("T(1.5,0,0) Rz(-90)"), vec![link3]);
            let link2 = g.add("link 2", t("T(0.75,0,0) S(1.5,0.2,0.2)"), vec![cube]);
            let elbow = g.add("elbow", t("T(2,0,0) Rz(90)"), vec![link2, wrist]);
            let link1 = g.add("link 1", t("T(1,0,0) S(2,0.2,0.2)"), vec![cube]);
            let shoulder = g.add("shoulder", t("Rz(30)"), vec![link1, elbow]);
            g.root = g.add("base", t("T(0,1,0)"), vec![shoulder]);
        }
        "bicycle" => {
            // The one wheel node has two parents: it is drawn twice.
            let disc = g.add(
                "disc",
                NodeKind::Primitive {
                    shape: "disc".into(),
                },
                vec![],
            );
            let wheel = g.add("wheel", t("S(0.5,0.5,1)"), vec![disc]);
            let front = g.add("front", t("T(1,0.5,0)"), vec![wheel]);
            let rear = g.add("rear", t("T(-1,0.5,0)"), vec![wheel]);
            let cube = g.add(
                "cube",
                NodeKind::Primitive {
                    shape: "cube".into(),
                },
                vec![],
            );
            let frame = g.add("frame", t("T(0,1,0) S(2,0.1,0.1)"), vec![cube]);
            g.root = g.add("bicycle", NodeKind::Group, vec![frame, front, rear]);
        }
        _ => {
            return Err(SceneGraphError::Unknown {
                name: name.to_string(),
            });
        }
    }
    Ok(g)
}

/// Walks the built-in scene `name`.
pub fn scene_graph(name: &str) -> Result<SceneWalk, SceneGraphError> {
    let g = scene(name)?;
    walk(&g, name.trim())
}

/// What a walk is asked for: a built-in scene or a graph of one's own, and the operation
/// after which the stack is wanted (the exam's "the stack at step k").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SceneGraphInput {
    /// A built-in scene (used when `graph` is `None`; the graph's name otherwise).
    pub scene: String,
    /// A graph of one's own.
    pub graph: Option<Graph>,
    /// The operation (1-based) after which the stack is shown as tables `stack_at_<level>`.
    pub at: Option<usize>,
}

impl Default for SceneGraphInput {
    fn default() -> Self {
        Self {
            scene: "table".into(),
            graph: None,
            at: None,
        }
    }
}

/// A graph written as JSON: `{"root": 0, "nodes": [{"name": "arm", "kind": "transform",
/// "ops": "Rz(90)", "children": [1]}, {"name": "box", "kind": "primitive", "shape": "cube",
/// "children": []}]}` (the form the trace's input records; a group is `"kind": "group"`).
pub fn graph_from_json(text: &str) -> Result<Graph, SceneGraphError> {
    serde_json::from_str(text).map_err(|e| SceneGraphError::BadGraph(e.to_string()))
}

/// Walks the input's graph; with `at`, the stack after that operation is a table per level
/// (bottom first, the top is the CTM) and `result.stack_at`.
pub fn run(input: &SceneGraphInput) -> Result<SceneWalk, SceneGraphError> {
    let mut w = match &input.graph {
        Some(g) => walk(g, input.scene.trim())?,
        None => scene_graph(&input.scene)?,
    };
    let Some(at) = input.at else {
        return Ok(w);
    };
    let count = w.ops.len();
    let Some((op, stack)) = at.checked_sub(1).and_then(|k| w.ops.get(k)) else {
        return Err(SceneGraphError::NoSuchStep { at, count });
    };
    let node = match op {
        StackOp::Push { node }
        | StackOp::Multiply { node, .. }
        | StackOp::Draw { node }
        | StackOp::Pop { node } => *node,
    };
    let name = w.graph.nodes.get(node).map_or("?", |n| n.name.as_str());
    for (level, m) in stack.iter().enumerate() {
        let title = if level + 1 == stack.len() {
            format!("stack[{level}] = CTM")
        } else {
            format!("stack[{level}]")
        };
        w.trace
            .tables
            .push(matrix_table(&format!("stack_at_{level}"), &title, m));
    }
    w.trace.summary.push(
        Message::new("scene_graph.sum.stack_at")
            .arg("at", at)
            .arg("node", name)
            .arg("depth", stack.len()),
    );
    if let Some(obj) = w.trace.input.as_object_mut() {
        obj.insert("at".into(), serde_json::json!(at));
    }
    if let Some(obj) = w.trace.result.as_object_mut() {
        obj.insert(
            "stack_at".into(),
            serde_json::json!(stack.iter().map(|m| matrix_json(m)).collect::<Vec<_>>()),
        );
    }
    Ok(w)
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "scene_graph.title",
        "Scene graph and matrix stack",
        "Szenengraph und Matrix-Stack",
    ),
    e(
        "scene_graph.table",
        "Matrix stack operations",
        "Operationen auf dem Matrix-Stack",
    ),
    e(
        "scene_graph.table.draws",
        "Drawn primitives and their CTM",
        "Gezeichnete Primitive und ihre CTM",
    ),
    e("scene_graph.col.op", "operation", "Operation"),
    e("scene_graph.col.node", "node", "Knoten"),
    e("scene_graph.col.depth", "stack depth", "Stack-Tiefe"),
    e("scene_graph.col.ctm", "CTM", "CTM"),
    e("scene_graph.col.i", "#", "Nr."),
    e("scene_graph.col.shape", "primitive", "Primitiv"),
    e("scene_graph.col.path", "path", "Pfad"),
    e(
        "scene_graph.err.unknown",
        "unknown scene '{name}'; the scenes are {known}",
        "unbekannte Szene '{name}'; die Szenen sind {known}",
    ),
    e(
        "scene_graph.err.no_such_node",
        "node {node} does not exist",
        "Knoten {node} gibt es nicht",
    ),
    e(
        "scene_graph.err.too_large",
        "the graph is too deep or has a cycle (at most {depth} levels and {draws} drawn primitives)",
        "der Graph ist zu tief oder hat einen Zyklus (höchstens {depth} Ebenen und {draws} gezeichnete Primitive)",
    ),
    e(
        "scene_graph.err.ops",
        "node '{node}': {@inner}",
        "Knoten '{node}': {@inner}",
    ),
    e(
        "scene_graph.code.0",
        "enter a transform node: push (copy the CTM onto the stack)",
        "Transformationsknoten betreten: push (CTM auf den Stack kopieren)",
    ),
    e(
        "scene_graph.code.1",
        "CTM ← CTM · M (multiply from the right: M acts in local coordinates)",
        "CTM ← CTM · M (von rechts multiplizieren: M wirkt in lokalen Koordinaten)",
    ),
    e(
        "scene_graph.code.2",
        "at a primitive: draw it with the CTM (world_from_model of this path)",
        "an einem Primitiv: mit der CTM zeichnen (Modell → Welt für diesen Pfad)",
    ),
    e(
        "scene_graph.code.3",
        "after the children: pop (the parent's CTM is on top again)",
        "nach den Kindern: pop (die CTM des Elternknotens liegt wieder oben)",
    ),
    e(
        "scene_graph.code.4",
        "every root-to-leaf path is one drawn primitive",
        "jeder Pfad von der Wurzel zu einem Blatt ist ein gezeichnetes Primitiv",
    ),
    e(
        "scene_graph.msg.push",
        "Enter '{node}': push a copy of the CTM; stack depth {depth}.",
        "'{node}' betreten: push, eine Kopie der CTM; Stack-Tiefe {depth}.",
    ),
    e(
        "scene_graph.msg.multiply",
        "'{node}' = {ops} = {matrix}: CTM ← CTM · M = {ctm}.",
        "'{node}' = {ops} = {matrix}: CTM ← CTM · M = {ctm}.",
    ),
    e(
        "scene_graph.msg.draw",
        "Draw primitive {i} '{node}' (path {path}) with the CTM {ctm}.",
        "Primitiv {i} '{node}' (Pfad {path}) mit der CTM {ctm} zeichnen.",
    ),
    e(
        "scene_graph.msg.pop",
        "Leave '{node}': pop; stack depth {depth}, the parent's CTM is on top again.",
        "'{node}' verlassen: pop; Stack-Tiefe {depth}, die CTM des Elternknotens liegt wieder oben.",
    ),
    e(
        "scene_graph.msg.done",
        "Done: {draws} primitives drawn, one per root-to-leaf path.{shared}",
        "Fertig: {draws} Primitive gezeichnet, eines je Pfad von der Wurzel zu einem Blatt.{shared}",
    ),
    e(
        "scene_graph.msg.done_shared",
        "Done: {draws} primitives drawn, one per root-to-leaf path. Nodes with more than one parent ({shared}) are drawn once per path: the graph is a DAG, not a tree.",
        "Fertig: {draws} Primitive gezeichnet, eines je Pfad von der Wurzel zu einem Blatt. Knoten mit mehreren Eltern ({shared}) werden je Pfad einmal gezeichnet: der Graph ist ein DAG, kein Baum.",
    ),
    e(
        "scene_graph.sum",
        "{scene}: {draws} primitives drawn",
        "{scene}: {draws} Primitive gezeichnet",
    ),
    e(
        "scene_graph.sum.stack_at",
        "After operation {at} (at '{node}') the stack holds {depth} matrices; the top one is the CTM.",
        "Nach Operation {at} (bei '{node}') liegen {depth} Matrizen auf dem Stack; die oberste ist die CTM.",
    ),
    e(
        "scene_graph.err.no_such_step",
        "the walk has operations 1 to {count}, not {at}",
        "der Durchlauf hat die Operationen 1 bis {count}, nicht {at}",
    ),
    e(
        "scene_graph.err.bad_graph",
        "cannot read the graph: {reason}",
        "der Graph ist nicht lesbar: {reason}",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stack_at_a_step_of_a_graph_given_as_json() {
        // scene → arm = T(2,0,0) → joint = Rz(90) → box. The walk: push arm, CTM·M, push
        // joint, CTM·M, draw box (operation 5), pop, pop. After operation 5 the stack is
        // I, T(2,0,0), T(2,0,0)·Rz(90) = [[0,−1,0,2],[1,0,0,0],[0,0,1,0],[0,0,0,1]] (by hand).
        let json = r#"{"root": 0, "nodes": [
            {"name": "scene", "kind": "group", "children": [1]},
            {"name": "arm", "kind": "transform", "ops": "T(2,0,0)", "children": [2]},
            {"name": "joint", "kind": "transform", "ops": "Rz(90)", "children": [3]},
            {"name": "box", "kind": "primitive", "shape": "cube"}]}"#;
        let graph = graph_from_json(json).unwrap();
        let input = SceneGraphInput {
            scene: "arm".into(),
            graph: Some(graph.clone()),
            at: Some(5),
        };
        let w = run(&input).unwrap();
        assert_eq!(w.ops.len(), 7);
        let int = |rows: [[i64; 4]; 4]| -> Vec<Vec<Scalar>> {
            rows.iter()
                .map(|r| r.iter().map(|&x| Scalar::int(x)).collect())
                .collect()
        };
        let t = int([[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
        let tr = int([[0, -1, 0, 2], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
        assert_eq!(w.ops[4].1, vec![identity(4), t, tr.clone()]);
        let ids: Vec<&str> = w.trace.tables.iter().map(|t| t.id.as_str()).collect();
        assert_eq!(ids, ["draws", "stack_at_0", "stack_at_1", "stack_at_2"]);
        assert_eq!(w.trace.result["stack_at"][2], matrix_json(&tr));
        assert_eq!(w.trace.input["at"], 5);
        // The trace's input holds the graph in the form it is read from.
        let again: Graph = serde_json::from_value(w.trace.input.clone()).unwrap();
        assert_eq!(again, graph);
        for at in [0, 8] {
            let e = run(&SceneGraphInput {
                at: Some(at),
                ..input.clone()
            })
            .unwrap_err();
            assert_eq!(e, SceneGraphError::NoSuchStep { at, count: 7 });
        }
        assert!(matches!(
            graph_from_json("{\"root\": 0"),
            Err(SceneGraphError::BadGraph(_))
        ));
        let cyclic = r#"{"root": 0, "nodes": [{"name": "a", "kind": "group", "children": [0]}]}"#;
        let e = run(&SceneGraphInput {
            graph: Some(graph_from_json(cyclic).unwrap()),
            at: None,
            scene: "a".into(),
        });
        assert_eq!(e.unwrap_err(), SceneGraphError::TooLarge);
    }

    #[test]
    fn the_table_draws_its_shared_leg_four_times() {
        let w = scene_graph("table").unwrap();
        assert_eq!(w.draws.len(), 5);
        // Leg 1: T(0,0,−5)·T(0.9,0,0.4)·T(0,0.5,0)·S(0.1,1,0.1): translation (0.9, 0.5, −4.6).
        let ctm = &w.draws[1].ctm;
        let q = |s: &str| Scalar::Exact(crate::Rational::parse(s).unwrap());
        assert_eq!(ctm[0][3], q("0.9"));
        assert_eq!(ctm[1][3], q("0.5"));
        assert_eq!(ctm[2][3], q("-4.6"));
        assert_eq!(ctm[0][0], q("0.1"));
        // The stack is back at the identity alone.
        assert_eq!(w.ops.last().map(|(_, s)| s.len()), Some(1));
    }

    #[test]
    fn the_arm_chains_its_joints_and_the_bicycle_shares_a_wheel() {
        let arm = scene_graph("arm").unwrap();
        assert_eq!(arm.draws.len(), 3);
        let bike = scene_graph("bicycle").unwrap();
        assert_eq!(bike.draws.len(), 3);
        assert_eq!(bike.draws[1].node, bike.draws[2].node);
        assert!(matches!(
            scene_graph("house"),
            Err(SceneGraphError::Unknown { .. })
        ));
    }
}
