//! Panel 7.1 (clip space): clipping a point, a segment or a triangle in homogeneous clip
//! coordinates before the divide. Left the x–w plane (or y–w, z–w) with the wedge
//! `−w ≤ x ≤ w`, right the same after the divide in the NDC square, below the WEC of every
//! vertex; every plane and every pair is a step.

use super::shell::{Algorithm, Shell, SteppedPanel, algorithm, shell_regions};
use cg_core::clip::{
    self, BitOrder, ClipError, Edge, HomogeneousClip, HomogeneousInput, Point4, Primitive,
};
use cg_core::{Lang, Rational};
use serde::{Deserialize, Serialize};

mod canvas;
mod controls;

/// What is clipped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum PrimitiveKind {
    /// One point.
    Point,
    /// A segment P1 P2.
    Segment,
    /// A triangle A B C.
    #[default]
    Triangle,
}

/// Which plane of clip space the left view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum ViewAxis {
    /// The plane of the current step's clipping plane (x–w for L and R, ...).
    #[default]
    Follow,
    /// The x–w plane (L, R).
    X,
    /// The y–w plane (B, T).
    Y,
    /// The z–w plane (N, F).
    Z,
}

/// The homogeneous clipping panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct ClipHomogeneousPanel {
    /// Player, run, canvas (only the player is saved).
    #[serde(flatten)]
    pub shell: Shell<ClipHomogeneousAlgo>,
    /// Point, segment or triangle.
    pub kind: PrimitiveKind,
    /// Up to three vertices `(x, y, z, w)`; a point uses the first, a segment two.
    pub vertices: [Point4; 3],
    /// How the six-bit outcodes are written.
    pub bits: BitOrder,
    /// The plane shown on the left.
    pub axis: ViewAxis,
}

impl Default for ClipHomogeneousPanel {
    fn default() -> Self {
        let mut panel = Self {
            shell: Shell::default(),
            kind: PrimitiveKind::Triangle,
            vertices: std::array::from_fn(|_| [Rational::ZERO; 4]),
            bits: BitOrder::Lrbt,
            axis: ViewAxis::Follow,
        };
        panel.set_input(&HomogeneousInput::default());
        panel
    }
}

/// The plane letters of a view axis: the one with `w + c` and the one with `w − c`.
fn planes_of(axis: usize) -> (Edge, Edge) {
    match axis {
        0 => (Edge::L, Edge::R),
        1 => (Edge::B, Edge::T),
        _ => (Edge::N, Edge::F),
    }
}

fn axis_of(plane: Edge) -> usize {
    match plane {
        Edge::L | Edge::R => 0,
        Edge::B | Edge::T => 1,
        Edge::N | Edge::F => 2,
    }
}

fn plane_index(plane: Edge) -> usize {
    Edge::CLIP_SPACE
        .iter()
        .position(|e| *e == plane)
        .unwrap_or(0)
}

algorithm! {
    /// Clipping in homogeneous clip space of the core.
    ClipHomogeneousAlgo: HomogeneousInput => HomogeneousClip, ClipError;
    run: clip::clip_homogeneous
}

impl ClipHomogeneousPanel {
    /// The input of the core run.
    pub fn input(&self) -> HomogeneousInput {
        let v = &self.vertices;
        HomogeneousInput {
            primitive: match self.kind {
                PrimitiveKind::Point => Primitive::Point(v[0].clone()),
                PrimitiveKind::Segment => Primitive::Segment([v[0].clone(), v[1].clone()]),
                PrimitiveKind::Triangle => Primitive::Triangle(v.clone()),
            },
            bits: self.bits,
        }
    }

    /// Takes over a core input (a preset).
    pub fn set_input(&mut self, input: &HomogeneousInput) {
        match &input.primitive {
            Primitive::Point(p) => {
                self.kind = PrimitiveKind::Point;
                self.vertices[0].clone_from(p);
            }
            Primitive::Segment(s) => {
                self.kind = PrimitiveKind::Segment;
                self.vertices[..2].clone_from_slice(s);
            }
            Primitive::Triangle(t) => {
                self.kind = PrimitiveKind::Triangle;
                self.vertices.clone_from(t);
            }
        }
        self.bits = input.bits;
    }

    /// Whether the panel shows `input`'s primitive (whatever the bit order).
    fn shows(&self, input: &HomogeneousInput) -> bool {
        match &input.primitive {
            Primitive::Point(p) => self.kind == PrimitiveKind::Point && self.vertices[0] == *p,
            Primitive::Segment(s) => {
                self.kind == PrimitiveKind::Segment && self.vertices.get(..2) == Some(&s[..])
            }
            Primitive::Triangle(t) => self.kind == PrimitiveKind::Triangle && self.vertices == *t,
        }
    }

    /// The current run, if the input is valid.
    pub fn run(&self) -> Option<&HomogeneousClip> {
        self.shell.memo.ok()
    }

    fn names(&self) -> &'static [&'static str] {
        match self.kind {
            PrimitiveKind::Point => &["P"],
            PrimitiveKind::Segment => &["P1", "P2"],
            PrimitiveKind::Triangle => &["A", "B", "C"],
        }
    }

    /// The axis shown on the left at `step`: 0 = x, 1 = y, 2 = z.
    pub fn shown_axis(&self, step: usize) -> usize {
        match self.axis {
            ViewAxis::X => 0,
            ViewAxis::Y => 1,
            ViewAxis::Z => 2,
            ViewAxis::Follow => self
                .run()
                .and_then(|r| r.frames.get(step))
                .and_then(|fr| fr.plane)
                .map_or(0, axis_of),
        }
    }
}

impl SteppedPanel for ClipHomogeneousPanel {
    shell_regions!(
        ClipHomogeneousPanel,
        ClipHomogeneousAlgo,
        ClipHomogeneous,
        "clip-homogeneous"
    );

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        // The trace's input: `{ "primitive": "point" | "segment" | "triangle",
        // "vertices": [[x, y, z, w], …], "bits" }`.
        let exact = super::practice::numbers_as_text(input);
        let Ok(vertices) = serde_json::from_value::<Vec<Point4>>(exact["vertices"].clone()) else {
            return false;
        };
        let Ok(bits) = serde_json::from_value::<BitOrder>(exact["bits"].clone()) else {
            return false;
        };
        let (kind, count) = match exact["primitive"].as_str() {
            Some("point") => (PrimitiveKind::Point, 1),
            Some("segment") => (PrimitiveKind::Segment, 2),
            Some("triangle") => (PrimitiveKind::Triangle, 3),
            _ => return false,
        };
        if vertices.len() != count {
            return false;
        }
        self.kind = kind;
        for (slot, v) in self.vertices.iter_mut().zip(vertices) {
            *slot = v;
        }
        self.bits = bits;
        true
    }

    fn input(&self, _lang: Lang) -> Result<<ClipHomogeneousAlgo as Algorithm>::Input, String> {
        Ok(self.input())
    }
}

impl ClipHomogeneousPanel {
    /// Bounds a saved state to the core's coordinate range; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        super::bounds::rationals(
            self.vertices.iter_mut().flatten(),
            cg_core::clip::MAX_COORD,
            "vertices",
            &mut changed,
        );
        changed
    }
}
