//! Panel 8: ray tracing. The core's recursive tracer draws a scene; a click on a pixel traces
//! its ray tree, drawn in a side view of the scene with the table of its nodes. The hand
//! computations of the chapter each have a mode with a 2D view: point in polygon in the
//! projected plane, the slab test as α intervals, the ray against a sphere, plane or triangle,
//! the octree walk with its tests against brute force, and the intensity sum of a ray tree.

mod canvas;
mod controls;
mod hand;
pub mod scenes;

use super::shell::{Shell, SteppedPanel, algorithms, mode_topics, shell_regions};
use cg_core::Explain;
use cg_core::raytrace::RayError;
use cg_core::raytrace::intersect::{self, IntersectInput, Intersection};
use cg_core::raytrace::polygon::{self, PointInPolygon, PolygonInput};
use cg_core::raytrace::raysum::{self, RaySum, RaySumInput};
use cg_core::raytrace::slab::{self, Slab, SlabInput};
use cg_core::trainer::Topic;
use cg_core::{Lang, Rational};
use scenes::{OctreeInput, OctreeRun, Picture, SceneError, TraceSwitches, TreeInput, TreeRun};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

algorithms! {
    /// The ray computations of the core, one per mode.
    RtAlgo: RtTask => RtRun(RtOut), RtError, mode RtMode {
        /// The traced picture and the ray tree of a clicked pixel.
        Tracer ("Ray tracer", "Raytracer"),
            (TreeInput) => Box<TreeRun>, SceneError: scenes::ray_tree;
        /// Point in polygon.
        PointInPolygon ("Point in polygon", "Punkt im Polygon"),
            (PolygonInput) => PointInPolygon, RayError: polygon::point_in_polygon;
        /// The slab test.
        Slab ("Slab test", "Slab-Test"), (SlabInput) => Slab, RayError: slab::slab;
        /// A ray against a sphere, plane or triangle.
        Intersect ("Intersection", "Schnittpunkt"),
            (IntersectInput) => Intersection, RayError: intersect::intersect;
        /// The octree walk.
        Octree ("Octree", "Octree"),
            (OctreeInput) => Box<OctreeRun>, SceneError: scenes::octree_walk;
        /// The intensity of a ray tree given by hand.
        RaySum ("Ray-tree sum", "Strahlbaum-Summe"),
            (RaySumInput) => RaySum, RayError: raysum::ray_sum;
    }
}

/// The ray-tracing panel.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct RaytracePanel {
    /// What is shown.
    pub mode: RtMode,
    /// The tracer's scene, depth limit, shadows and samples.
    pub switches: TraceSwitches,
    /// The pixel whose ray tree is shown.
    pub pixel: [u32; 2],
    /// Point in polygon: the polygon and S.
    pub pip: PolygonInput,
    /// The slab test: the box, the ray and the pitfall switch.
    pub slab: SlabInput,
    /// The intersection: the ray and the surface.
    pub intersect: IntersectInput,
    /// The octree walk: the scene and the ray.
    pub octree: OctreeInput,
    /// The ray-tree sum: the nodes and the background.
    pub sum: RaySumInput,
    /// Player, run, canvas.
    #[serde(flatten)]
    pub shell: Shell<RtAlgo>,
    /// The traced picture for the current switches.
    #[serde(skip)]
    pub picture: Option<Result<Arc<Picture>, String>>,
    /// Where the picture was last shown on screen (points), for clicks.
    #[serde(skip)]
    pub picture_shown: Option<crate::canvas::pixels::ShownPicture>,
}

impl Default for RaytracePanel {
    fn default() -> Self {
        Self {
            mode: RtMode::Tracer,
            switches: TraceSwitches::default(),
            // A pixel on the glass sphere: its tree has reflected, transmitted and shadow rays
            // down to the depth limit.
            pixel: [108, 66],
            pip: PolygonInput::default(),
            slab: SlabInput::default(),
            intersect: IntersectInput::default(),
            octree: OctreeInput::default(),
            sum: RaySumInput::default(),
            shell: Shell::default(),
            picture: None,
            picture_shown: None,
        }
    }
}

impl RaytracePanel {
    /// The computation of the current mode.
    pub fn task(&self) -> RtTask {
        match self.mode {
            RtMode::Tracer => RtTask::Tracer(TreeInput {
                switches: self.switches,
                pixel: self.pixel,
            }),
            RtMode::PointInPolygon => RtTask::PointInPolygon(self.pip.clone()),
            RtMode::Slab => RtTask::Slab(self.slab.clone()),
            RtMode::Intersect => RtTask::Intersect(self.intersect.clone()),
            RtMode::Octree => RtTask::Octree(self.octree.clone()),
            RtMode::RaySum => RtTask::RaySum(self.sum.clone()),
        }
    }

    /// The picture for the current switches, traced when they changed.
    pub fn picture_for_switches(&mut self, lang: Lang) -> Option<&Result<Arc<Picture>, String>> {
        let stale = match &self.picture {
            Some(Ok(p)) => p.switches != self.switches,
            _ => true,
        };
        if stale {
            self.picture = Some(
                scenes::picture(self.switches)
                    .map(Arc::new)
                    .map_err(|e| e.message().render(lang)),
            );
        }
        self.picture.as_ref()
    }

    /// Bounds a saved state to what the controls produce; returns the fields changed.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        use super::bounds;
        let mut changed = self.shell.player.sanitize();
        let limit = cg_core::clip::MAX_COORD;
        let s = &mut self.switches;
        bounds::int(
            &mut s.depth,
            0,
            controls::MAX_DEPTH_SHOWN,
            "depth",
            &mut changed,
        );
        bounds::int(&mut s.samples, 1, 16, "samples", &mut changed);
        bounds::int(
            &mut self.pixel[0],
            0,
            scenes::PICTURE_W - 1,
            "pixel",
            &mut changed,
        );
        bounds::int(
            &mut self.pixel[1],
            0,
            scenes::PICTURE_H - 1,
            "pixel",
            &mut changed,
        );
        let three = |v: &mut Vec<Rational>, field, changed: &mut Vec<&'static str>| {
            if v.len() != 3 {
                v.resize(3, Rational::ZERO);
                changed.push(field);
            }
            bounds::rationals(v.iter_mut(), limit, field, changed);
        };
        bounds::len(
            &mut self.pip.polygon,
            controls::MAX_POLYGON,
            "pip",
            &mut changed,
        );
        for p in &mut self.pip.polygon {
            three(p, "pip", &mut changed);
        }
        let pip_default = || PolygonInput::default().polygon;
        bounds::at_least(&mut self.pip.polygon, 3, pip_default, "pip", &mut changed);
        three(&mut self.pip.point, "pip", &mut changed);
        for v in [
            &mut self.slab.min,
            &mut self.slab.max,
            &mut self.slab.origin,
            &mut self.slab.direction,
        ] {
            three(v, "slab", &mut changed);
        }
        three(&mut self.intersect.origin, "intersect", &mut changed);
        three(&mut self.intersect.direction, "intersect", &mut changed);
        let mut reset = false;
        match &mut self.intersect.surface {
            intersect::Surface::Sphere { center, radius } => {
                three(center, "intersect", &mut changed);
                bounds::rationals([radius], limit, "intersect", &mut changed);
            }
            intersect::Surface::Plane { point, normal } => {
                three(point, "intersect", &mut changed);
                three(normal, "intersect", &mut changed);
            }
            intersect::Surface::Triangle { vertices } => {
                if vertices.len() != 3 {
                    *vertices = controls::default_triangle();
                    changed.push("intersect");
                }
                for v in vertices {
                    three(v, "intersect", &mut changed);
                }
            }
            // The panel offers spheres, planes and triangles; the others come from the
            // command line only.
            _ => reset = true,
        }
        if reset {
            self.intersect = IntersectInput::default();
            changed.push("intersect");
        }
        let o = &mut self.octree;
        if !scenes::OCTREE_SCENES.iter().any(|(n, _)| *n == o.scene) {
            o.scene = OctreeInput::default().scene;
            changed.push("octree");
        }
        for x in o.origin.iter_mut().chain(o.direction.iter_mut()) {
            bounds::float(x, -1e4, 1e4, 0.0, "octree", &mut changed);
        }
        bounds::len(
            &mut self.sum.nodes,
            controls::MAX_NODES,
            "sum",
            &mut changed,
        );
        for n in &mut self.sum.nodes {
            if n.path.len() > cg_core::raytrace::MAX_TREE_DEPTH
                || !n.path.chars().all(|c| c == 'r' || c == 't')
            {
                n.path.clear();
                changed.push("sum");
            }
            bounds::rationals(
                [&mut n.local, &mut n.ks, &mut n.kt],
                limit,
                "sum",
                &mut changed,
            );
        }
        bounds::rationals([&mut self.sum.background], limit, "sum", &mut changed);
        changed.dedup();
        changed
    }
}

impl SteppedPanel for RaytracePanel {
    shell_regions!(RaytracePanel, RtAlgo, Raytrace, "raytrace");

    // The tracer and the octree have no hand task of their own: the practice bar offers the
    // ray-tree sum there.
    mode_topics!(
        RtMode::PointInPolygon => Topic::PointInPolygon,
        RtMode::Slab => Topic::Slab,
        RtMode::Intersect => Topic::Intersect,
        RtMode::RaySum => Topic::RayTree,
        RtMode::Tracer => Topic::RayTree,
        RtMode::Octree => Topic::RayTree,
    );

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        use super::practice::load_exact;
        let mode = match self.topic() {
            Some(Topic::PointInPolygon) => {
                load_exact(&mut self.pip, input).then_some(RtMode::PointInPolygon)
            }
            Some(Topic::Slab) => load_exact(&mut self.slab, input).then_some(RtMode::Slab),
            Some(Topic::Intersect) => {
                load_exact(&mut self.intersect, input).then_some(RtMode::Intersect)
            }
            Some(Topic::RayTree) => load_exact(&mut self.sum, input).then_some(RtMode::RaySum),
            _ => None,
        };
        mode.map(|m| self.mode = m).is_some()
    }
}
