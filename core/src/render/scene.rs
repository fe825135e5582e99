//! The scene graph (SYLLABUS 4): a DAG of transform, group and geometry nodes, walked
//! depth-first with a matrix stack.
//!
//! The current transformation matrix (CTM) is the top of the stack. Entering a node pushes a
//! copy of the CTM and multiplies the node's matrix from the right (a transform in local
//! coordinates); leaving it pops. Each root-to-leaf path is one drawn primitive whose
//! `world_from_model` is the CTM at the leaf. A node may have several parents (a DAG: one leg
//! drawn four times); a cycle is an error. The viewing transform `T_V` sits above the root:
//! the renderer multiplies it on, so the walk yields world coordinates.

use super::mesh::Mesh;
use super::pipeline::{DrawItem, Light, Scene};
use super::transform::{self, rows};
use crate::i18n::Message;
use crate::trace::{Step, Table, Trace, Value};
use glam::{DMat4, DVec3, Vec3};
use serde::{Deserialize, Serialize};

/// What a node does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum NodeKind {
    /// Only groups its children.
    Group,
    /// Multiplies this matrix onto the CTM from the right.
    Transform {
        /// The node's matrix, `parent_from_child`.
        matrix: DMat4,
    },
    /// A leaf: draws a mesh with the CTM.
    Geometry {
        /// Index into the scene's meshes.
        mesh: usize,
    },
}

/// A node of the graph.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Node {
    /// A name for the traces.
    pub name: String,
    /// What it does.
    pub kind: NodeKind,
    /// Children by index.
    pub children: Vec<usize>,
}

/// A scene graph with its meshes.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct SceneGraph {
    /// The nodes; `root` is the start.
    pub nodes: Vec<Node>,
    /// The root node.
    pub root: usize,
    /// The meshes the geometry nodes name.
    pub meshes: Vec<Mesh>,
}

/// Why a graph cannot be walked.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SceneError {
    /// A child or the root names no node.
    #[error("node {0} does not exist")]
    NoSuchNode(usize),
    /// A geometry node names no mesh.
    #[error("node '{node}' names mesh {mesh}, which does not exist")]
    NoSuchMesh {
        /// The node's name.
        node: String,
        /// The mesh index.
        mesh: usize,
    },
    /// A path returns to a node already on it.
    #[error("the graph has a cycle through node '{0}'; a scene graph must be acyclic")]
    Cycle(String),
    /// Deeper than [`MAX_DEPTH`] or more than [`MAX_PATHS`] leaves.
    #[error("the graph is too large (at most {MAX_DEPTH} levels and {MAX_PATHS} drawn paths)")]
    TooLarge,
    /// A matrix with NaN or infinite entries.
    #[error("node '{0}' has a matrix with a NaN or infinite entry")]
    NotFinite(String),
    /// An unknown preset name.
    #[error("unknown scene '{0}' (known: {known})", known = PRESET_NAMES.join(", "))]
    UnknownPreset(String),
}

impl crate::Explain for SceneError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        let m = Message::new;
        match self {
            SceneError::NoSuchNode(n) => m("render.scene.err.no_such_node").arg("node", *n),
            SceneError::NoSuchMesh { node, mesh } => m("render.scene.err.no_such_mesh")
                .arg("node", node.as_str())
                .arg("mesh", *mesh),
            SceneError::Cycle(node) => m("render.scene.err.cycle").arg("node", node.as_str()),
            SceneError::TooLarge => m("render.scene.err.too_large")
                .arg("depth", MAX_DEPTH)
                .arg("paths", MAX_PATHS),
            SceneError::NotFinite(node) => {
                m("render.scene.err.not_finite").arg("node", node.as_str())
            }
            SceneError::UnknownPreset(name) => m("render.scene.err.unknown_preset")
                .arg("name", name.as_str())
                .arg("known", PRESET_NAMES.join(", ")),
        }
    }
}

/// The deepest path.
pub const MAX_DEPTH: usize = 64;
/// The most leaves reached.
pub const MAX_PATHS: usize = 2048;

/// One operation on the matrix stack.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "op")]
pub enum StackOp {
    /// Push a copy of the CTM (entering `node`).
    Push {
        /// The node entered.
        node: usize,
        /// The stack depth after the push.
        depth: usize,
    },
    /// `CTM ← CTM · M` of a transform node.
    Multiply {
        /// The node.
        node: usize,
        /// The CTM after multiplying.
        ctm: DMat4,
    },
    /// Draw the mesh of a geometry node with the CTM.
    Draw {
        /// The node.
        node: usize,
        /// The mesh.
        mesh: usize,
        /// The CTM, `world_from_model` of this path.
        ctm: DMat4,
    },
    /// Pop (leaving `node`).
    Pop {
        /// The node left.
        node: usize,
        /// The stack depth after the pop.
        depth: usize,
    },
}

/// The result of a walk.
#[derive(Debug, Clone, PartialEq)]
pub struct Walk {
    /// One draw item per root-to-leaf path, in depth-first order.
    pub items: Vec<DrawItem>,
    /// The node path of each item.
    pub paths: Vec<Vec<usize>>,
    /// Every stack operation in order.
    pub ops: Vec<StackOp>,
    /// The trace of the walk.
    pub trace: Trace,
}

impl SceneGraph {
    /// Adds a node and returns its index.
    pub fn add(&mut self, name: &str, kind: NodeKind, children: Vec<usize>) -> usize {
        self.nodes.push(Node {
            name: name.to_string(),
            kind,
            children,
        });
        self.nodes.len() - 1
    }

    /// Walks the graph depth-first with a matrix stack.
    pub fn walk(&self) -> Result<Walk, SceneError> {
        if self.root >= self.nodes.len() {
            return Err(SceneError::NoSuchNode(self.root));
        }
        let mut w = Walker {
            graph: self,
            stack: vec![DMat4::IDENTITY],
            path: Vec::new(),
            items: Vec::new(),
            paths: Vec::new(),
            ops: Vec::new(),
        };
        w.visit(self.root)?;
        let trace = self.trace(&w.ops, &w.paths);
        Ok(Walk {
            items: w.items,
            paths: w.paths,
            ops: w.ops,
            trace,
        })
    }

    fn trace(&self, ops: &[StackOp], paths: &[Vec<usize>]) -> Trace {
        let table = Table::new(
            "trace",
            "render.scene.table",
            &[
                ("op", "render.scene.col.op"),
                ("node", "render.scene.col.node"),
                ("depth", "render.scene.col.depth"),
            ],
        );
        let name = |n: usize| self.nodes.get(n).map_or("?", |x| x.name.as_str());
        let input = serde_json::json!({
            "nodes": self.nodes.iter().map(|n| serde_json::json!({
                "name": n.name,
                "kind": match &n.kind {
                    NodeKind::Group => "group",
                    NodeKind::Transform { .. } => "transform",
                    NodeKind::Geometry { .. } => "geometry",
                },
                "children": n.children,
            })).collect::<Vec<_>>(),
            "root": self.root,
        });
        let mut trace = Trace::new("scene_graph", "render.scene.title", input, table);
        trace.pseudocode = (0..5).map(|i| format!("render.scene.code.{i}")).collect();
        let mut depth = 1usize;
        for op in ops {
            let (line, msg, node, d, ctm) = match op {
                StackOp::Push { node, depth: d } => {
                    depth = *d;
                    (
                        0,
                        Message::new("render.scene.msg.push")
                            .arg("node", name(*node))
                            .arg("depth", *d),
                        *node,
                        *d,
                        None,
                    )
                }
                StackOp::Multiply { node, ctm } => (
                    1,
                    Message::new("render.scene.msg.multiply").arg("node", name(*node)),
                    *node,
                    depth,
                    Some(ctm),
                ),
                StackOp::Draw { node, mesh, ctm } => (
                    2,
                    Message::new("render.scene.msg.draw")
                        .arg("node", name(*node))
                        .arg("mesh", *mesh),
                    *node,
                    depth,
                    Some(ctm),
                ),
                StackOp::Pop { node, depth: d } => {
                    depth = *d;
                    (
                        3,
                        Message::new("render.scene.msg.pop")
                            .arg("node", name(*node))
                            .arg("depth", *d),
                        *node,
                        *d,
                        None,
                    )
                }
            };
            let row = trace.table.rows.len();
            let mut step = Step::new(line, msg).row(row);
            if let Some(m) = ctm {
                step.tables.push(matrix_table("ctm", "render.scene.ctm", m));
            }
            let s = trace.push(step);
            let op_name = match op {
                StackOp::Push { .. } => "push",
                StackOp::Multiply { .. } => "CTM·M",
                StackOp::Draw { .. } => "draw",
                StackOp::Pop { .. } => "pop",
            };
            trace.table.push(
                Some(s),
                vec![
                    Value::from(op_name),
                    Value::from(name(node)),
                    Value::from(d),
                ],
            );
        }
        trace.push(Step::new(
            4,
            Message::new("render.scene.msg.done").arg("paths", paths.len()),
        ));
        trace.result = serde_json::json!({
            "paths": paths.iter().map(|p| p.iter().map(|&n| name(n)).collect::<Vec<_>>()).collect::<Vec<_>>(),
        });
        trace
    }

    /// The scene to render: the walk's draw items with the graph's meshes and `lights`.
    pub fn to_scene(&self, lights: Vec<Light>) -> Result<(Scene, Walk), SceneError> {
        let walk = self.walk()?;
        Ok((
            Scene {
                meshes: self.meshes.clone(),
                items: walk.items.clone(),
                lights,
            },
            walk,
        ))
    }

    /// A table: a top and four legs, where the one leg node is shared by four transforms (a
    /// DAG, not a tree).
    pub fn table_example() -> Self {
        let mut g = SceneGraph {
            meshes: vec![Mesh::cube()],
            ..SceneGraph::default()
        };
        let cube = g.add("cube", NodeKind::Geometry { mesh: 0 }, vec![]);
        let leg = g.add(
            "leg",
            NodeKind::Transform {
                matrix: transform::scaling(DVec3::new(0.08, 0.5, 0.08)),
            },
            vec![cube],
        );
        let top_shape = g.add(
            "top",
            NodeKind::Transform {
                matrix: transform::translation(DVec3::new(0.0, 0.55, 0.0))
                    * transform::scaling(DVec3::new(1.0, 0.05, 0.6)),
            },
            vec![cube],
        );
        let mut corners = Vec::new();
        for (i, (x, z)) in [(-0.85, -0.45), (0.85, -0.45), (-0.85, 0.45), (0.85, 0.45)]
            .iter()
            .enumerate()
        {
            corners.push(g.add(
                &format!("corner {}", i + 1),
                NodeKind::Transform {
                    matrix: transform::translation(DVec3::new(*x, 0.0, *z)),
                },
                vec![leg],
            ));
        }
        let mut children = vec![top_shape];
        children.extend(corners);
        let table = g.add(
            "table",
            NodeKind::Transform {
                matrix: transform::rotation_y(0.5),
            },
            children,
        );
        g.root = table;
        g
    }
}

fn matrix_table(id: &str, title: &str, m: &DMat4) -> Table {
    let mut t = Table::new(
        id,
        title,
        &[("c0", "·"), ("c1", "·"), ("c2", "·"), ("c3", "·")],
    );
    for r in rows(m) {
        t.push(None, r.iter().map(|x| Value::from(*x)).collect());
    }
    t
}

struct Walker<'a> {
    graph: &'a SceneGraph,
    stack: Vec<DMat4>,
    path: Vec<usize>,
    items: Vec<DrawItem>,
    paths: Vec<Vec<usize>>,
    ops: Vec<StackOp>,
}

impl Walker<'_> {
    fn visit(&mut self, n: usize) -> Result<(), SceneError> {
        let node = self.graph.nodes.get(n).ok_or(SceneError::NoSuchNode(n))?;
        if self.path.contains(&n) {
            return Err(SceneError::Cycle(node.name.clone()));
        }
        if self.path.len() >= MAX_DEPTH || self.ops.len() > 64 * MAX_PATHS {
            return Err(SceneError::TooLarge);
        }
        let ctm = self.stack.last().copied().unwrap_or(DMat4::IDENTITY);
        self.stack.push(ctm);
        self.path.push(n);
        self.ops.push(StackOp::Push {
            node: n,
            depth: self.stack.len(),
        });
        match &node.kind {
            NodeKind::Group => {}
            NodeKind::Transform { matrix } => {
                if !matrix.is_finite() {
                    return Err(SceneError::NotFinite(node.name.clone()));
                }
                let top = ctm * *matrix;
                if let Some(t) = self.stack.last_mut() {
                    *t = top;
                }
                self.ops.push(StackOp::Multiply { node: n, ctm: top });
            }
            NodeKind::Geometry { mesh } => {
                if *mesh >= self.graph.meshes.len() {
                    return Err(SceneError::NoSuchMesh {
                        node: node.name.clone(),
                        mesh: *mesh,
                    });
                }
                if self.items.len() >= MAX_PATHS {
                    return Err(SceneError::TooLarge);
                }
                self.items.push(DrawItem {
                    mesh: *mesh,
                    world_from_model: ctm,
                });
                self.paths.push(self.path.clone());
                self.ops.push(StackOp::Draw {
                    node: n,
                    mesh: *mesh,
                    ctm,
                });
            }
        }
        for &c in &node.children {
            self.visit(c)?;
        }
        self.stack.pop();
        self.path.pop();
        self.ops.push(StackOp::Pop {
            node: n,
            depth: self.stack.len(),
        });
        Ok(())
    }
}

/// The names of the built-in scenes of `render --scene`.
pub const PRESET_NAMES: [&str; 8] = [
    "cube",
    "sphere",
    "icosphere",
    "torus",
    "plane",
    "table",
    "teapot",
    "bench",
];

/// The presets for the app and the lessons: `(message key, scene name)`.
pub fn presets() -> Vec<(&'static str, &'static str)> {
    vec![
        ("render.preset.cube", "cube"),
        ("render.preset.sphere", "sphere"),
        ("render.preset.icosphere", "icosphere"),
        ("render.preset.torus", "torus"),
        ("render.preset.plane", "plane"),
        ("render.preset.table", "table"),
        ("render.preset.teapot", "teapot"),
        ("render.preset.bench", "bench"),
    ]
}

/// The light of the built-in scenes and the bench: white, at (3, 3, 3).
pub fn default_light() -> Light {
    Light::white_point(Vec3::new(3.0, 3.0, 3.0))
}

/// A built-in scene by name (see [`PRESET_NAMES`]); meshes are fitted to extent 2 around the
/// origin.
pub fn preset_scene(name: &str) -> Result<Scene, SceneError> {
    let mesh = match name {
        "cube" => Mesh::cube(),
        "sphere" => Mesh::uv_sphere(48, 24).unwrap_or_else(|_| Mesh::cube()),
        "icosphere" => Mesh::icosphere(3).unwrap_or_else(|_| Mesh::cube()),
        "torus" => Mesh::torus(1.0, 0.4, 64, 32).unwrap_or_else(|_| Mesh::cube()),
        "plane" => Mesh::plane(8).unwrap_or_else(|_| Mesh::cube()),
        "teapot" => {
            Mesh::teapot(super::teapot::PRESET_SUBDIVISIONS).unwrap_or_else(|_| Mesh::cube())
        }
        "bench" => Mesh::bench_default(),
        "table" => {
            let (scene, _) = SceneGraph::table_example().to_scene(vec![default_light()])?;
            return Ok(scene);
        }
        other => return Err(SceneError::UnknownPreset(other.to_string())),
    };
    let fit = mesh.fit_to_extent_2();
    Ok(Scene::single(mesh, fit, default_light()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_walk_shares_the_leg() {
        let g = SceneGraph::table_example();
        let w = g.walk().unwrap();
        assert_eq!(w.items.len(), 5);
        // The four leg paths end in the same nodes (leg → cube) under different corners.
        let leg = g.nodes.iter().position(|n| n.name == "leg").unwrap();
        assert_eq!(w.paths.iter().filter(|p| p.contains(&leg)).count(), 4);
        // The CTM of leg 1 is R_y(0.5) · T(corner) · S(leg), built by multiplying from the right.
        let expect = transform::rotation_y(0.5)
            * transform::translation(DVec3::new(-0.85, 0.0, -0.45))
            * transform::scaling(DVec3::new(0.08, 0.5, 0.08));
        assert!(w.items[1].world_from_model.abs_diff_eq(expect, 1e-12));
        // Pushes and pops balance.
        let pushes = w
            .ops
            .iter()
            .filter(|o| matches!(o, StackOp::Push { .. }))
            .count();
        let pops = w
            .ops
            .iter()
            .filter(|o| matches!(o, StackOp::Pop { .. }))
            .count();
        assert_eq!(pushes, pops);
        assert!(matches!(w.ops.last(), Some(StackOp::Pop { depth: 1, .. })));
    }

    #[test]
    fn cycles_and_bad_indices_are_errors() {
        let mut g = SceneGraph::default();
        let a = g.add("a", NodeKind::Group, vec![1]);
        g.add("b", NodeKind::Group, vec![a]);
        assert_eq!(g.walk().unwrap_err(), SceneError::Cycle("a".into()));
        let mut g = SceneGraph::default();
        g.add("a", NodeKind::Geometry { mesh: 3 }, vec![]);
        assert!(matches!(g.walk(), Err(SceneError::NoSuchMesh { .. })));
        let mut g = SceneGraph::default();
        g.add("a", NodeKind::Group, vec![9]);
        assert_eq!(g.walk().unwrap_err(), SceneError::NoSuchNode(9));
        assert!(matches!(
            preset_scene("nope"),
            Err(SceneError::UnknownPreset(_))
        ));
    }
}
