//! Panel 7.1: polygon clipping after Sutherland–Hodgman against the window or a convex clip
//! polygon. The subject P (and the clip polygon Q) are edited on the canvas; every clip edge
//! and every pair (S, E) is a step, with its case, the input list and the output list so far.

use super::shell::{Algorithm, Shell, SteppedPanel, algorithm, shell_regions};
use crate::canvas::View;
use cg_core::clip::{
    self, ClipError, ClipRegion, EdgeVertex, Point, PolygonClip, PolygonClipInput, Window,
};
use cg_core::{Lang, Rational};
use serde::{Deserialize, Serialize};

mod canvas;
mod controls;
mod lists;

/// What the subject is clipped against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum ClipKind {
    /// The window `[x_min, x_max] × [y_min, y_max]`, edges L, R, B, T.
    #[default]
    Window,
    /// A convex clip polygon Q.
    Convex,
}

/// Which polygon a click on the canvas extends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum EditTarget {
    /// The subject polygon P.
    #[default]
    Subject,
    /// The convex clip polygon Q.
    Clip,
}

/// Something on the canvas that can be dragged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Handle {
    Subject(usize),
    Clip(usize),
    /// A window corner, counter-clockwise from the bottom left.
    Corner(usize),
}

/// The polygon clipping panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct ClipPolygonPanel {
    /// Player, run, canvas (only the player is saved).
    #[serde(flatten)]
    pub shell: Shell<ClipPolygonAlgo>,
    /// The subject polygon P.
    pub subject: Vec<Point>,
    /// Window or convex clip polygon.
    pub kind: ClipKind,
    /// The window `x_min, y_min, x_max, y_max`.
    pub window: [Rational; 4],
    /// The convex clip polygon Q (kept while the window is used).
    pub clip_polygon: Vec<Point>,
    /// Which polygon a click extends.
    pub edit: EditTarget,
    /// How a vertex on a clip edge is written (the course writes it twice).
    pub on_edge: EdgeVertex,
    /// The model region shown, kept still while editing on the canvas.
    #[serde(skip)]
    bounds: Option<([f64; 2], [f64; 2])>,
    #[serde(skip)]
    dragging: Option<Handle>,
    /// The canvas and its view when the drag began: the drawing stays under the pointer even
    /// when the panel around it moves (an error line appearing above).
    #[serde(skip)]
    drag_view: Option<(egui::Rect, View)>,
    /// The height of the lists below the canvas, kept while dragging so the canvas stays put.
    #[serde(skip)]
    strip_h: Option<f32>,
}

impl Default for ClipPolygonPanel {
    fn default() -> Self {
        let input = PolygonClipInput::default();
        let hexagon = clip::polygon_presets()
            .into_iter()
            .find_map(|(_, i)| match i.clip {
                ClipRegion::Convex(q) => Some(q),
                ClipRegion::Window(_) => None,
            })
            .unwrap_or_default();
        Self {
            shell: Shell::default(),
            subject: input.subject,
            kind: ClipKind::Window,
            window: Window::NDC.rect(),
            clip_polygon: hexagon,
            edit: EditTarget::Subject,
            on_edge: EdgeVertex::Once,
            bounds: None,
            dragging: None,
            drag_view: None,
            strip_h: None,
        }
    }
}

/// Where a step stands in the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    /// The clip edges are set up.
    Setup,
    /// A clip edge begins with its input list.
    StageStart,
    /// One pair (S, E).
    Pair(usize),
    /// A clip edge ends with its output list.
    StageEnd,
    /// The list became empty; the rest is skipped.
    Empty,
    /// The clipped polygon.
    Result,
}

fn phase_of(run: &PolygonClip, step: usize) -> Phase {
    let Some(fr) = run.frames.get(step) else {
        return Phase::Setup;
    };
    if fr.done {
        return Phase::Result;
    }
    if let Some(p) = fr.pair {
        return Phase::Pair(p);
    }
    if fr.stage.is_none() {
        return Phase::Setup;
    }
    match run.trace.steps.get(step).map(|s| s.message.key.as_str()) {
        Some("clip.sh.msg.stage_end") => Phase::StageEnd,
        Some("clip.sh.msg.empty") => Phase::Empty,
        _ => Phase::StageStart,
    }
}

algorithm! {
    /// Polygon clipping of the core (Sutherland–Hodgman).
    ClipPolygonAlgo: PolygonClipInput => PolygonClip, ClipError;
    run: clip::clip_polygon
}

impl ClipPolygonPanel {
    /// The input of the core run.
    pub fn input(&self) -> PolygonClipInput {
        PolygonClipInput {
            subject: self.subject.clone(),
            clip: match self.kind {
                ClipKind::Window => ClipRegion::Window(self.window.clone()),
                ClipKind::Convex => ClipRegion::Convex(self.clip_polygon.clone()),
            },
            on_edge: self.on_edge,
        }
    }

    /// The current run, if the input is valid.
    pub fn run(&self) -> Option<&PolygonClip> {
        self.shell.memo.ok()
    }

    /// Why the input is refused, in `lang`.
    pub fn error(&self, lang: Lang) -> Option<String> {
        self.shell
            .memo
            .err()
            .map(|e| ClipPolygonAlgo::error_text(e, lang))
    }

    /// The canvas rectangle of the last frame (for tests).
    pub fn canvas_rect(&self) -> Option<egui::Rect> {
        self.shell.last_view.map(|v| v.rect)
    }
}

impl SteppedPanel for ClipPolygonPanel {
    shell_regions!(
        ClipPolygonPanel,
        ClipPolygonAlgo,
        ClipPolygon,
        "clip-polygon"
    );

    fn task_rules(&self) -> Vec<super::practice::Rule> {
        if self.on_edge != EdgeVertex::Twice {
            return Vec::new();
        }
        vec![super::practice::Rule {
            args: vec!["--on-edge".into(), "twice".into()],
            en: "a vertex on a clip edge is written twice, as the course's loop writes it",
            de: "ein Eckpunkt auf einer Clip-Kante wird zweimal ausgegeben, wie in der Schleife des Kurses",
        }]
    }

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        let Ok(i) =
            serde_json::from_value::<PolygonClipInput>(super::practice::numbers_as_text(input))
        else {
            return false;
        };
        self.on_edge = i.on_edge;
        self.set_input(i);
        true
    }

    fn input(&self, _lang: Lang) -> Result<<ClipPolygonAlgo as Algorithm>::Input, String> {
        Ok(self.input())
    }
}

impl ClipPolygonPanel {
    /// Takes the subject and the clip region of `input` (a preset's or a task's).
    pub(super) fn set_input(&mut self, input: PolygonClipInput) {
        self.subject = input.subject;
        match input.clip {
            ClipRegion::Window(w) => {
                self.kind = ClipKind::Window;
                self.window = w;
            }
            ClipRegion::Convex(q) => {
                self.kind = ClipKind::Convex;
                self.clip_polygon = q;
            }
        }
    }

    /// The most vertices the panel's subject and clip polygon take.
    pub const MAX_VERTICES: usize = 64;

    /// Bounds a saved state to what the panel supports; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        let mut changed = self.shell.player.sanitize();
        super::bounds::len(
            &mut self.subject,
            Self::MAX_VERTICES,
            "subject",
            &mut changed,
        );
        super::bounds::len(
            &mut self.clip_polygon,
            Self::MAX_VERTICES,
            "clip_polygon",
            &mut changed,
        );
        super::bounds::rationals(
            self.subject
                .iter_mut()
                .chain(self.clip_polygon.iter_mut())
                .flatten()
                .chain(self.window.iter_mut()),
            cg_core::clip::MAX_COORD,
            "coordinates",
            &mut changed,
        );
        changed
    }
}
