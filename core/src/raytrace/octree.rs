//! The course's octree (SYLLABUS 8): the scene's bounding cube is split into eight cells
//! until a cell holds few triangles; a ray walks the cells it passes front to back, tests
//! the triangles of each leaf cell, and stops at the first hit that lies in the current cell
//! (a nearer hit in a later cell is impossible). The number of ray–triangle tests is counted
//! against brute force (testing every triangle).

use super::Ray;
use super::accel::{Tri, brute_force};
use super::slab::slab_f32;
use crate::i18n::{Entry, Message, e};
use crate::trace::{Step, Table, Trace, Value};
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// Subdivide a cell holding more triangles than this.
pub const MAX_PER_CELL: usize = 8;
/// The deepest level of cells.
pub const MAX_DEPTH: u32 = 8;

#[derive(Debug, Clone, PartialEq)]
struct Cell {
    lo: Vec3,
    hi: Vec3,
    depth: u32,
    /// Inner: the first of eight children; leaf: none.
    children: Option<u32>,
    /// The triangles of a leaf.
    tris: Vec<u32>,
}

/// An octree over triangles.
#[derive(Debug, Clone, PartialEq)]
pub struct Octree {
    cells: Vec<Cell>,
    tris: Vec<Tri>,
}

/// One leaf cell of a walk.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CellVisit {
    /// The cell's number.
    pub cell: u32,
    /// Its level (the root cube is 0).
    pub depth: u32,
    /// Its box.
    pub lo: [f32; 3],
    /// See `lo`.
    pub hi: [f32; 3],
    /// Where the ray enters and leaves it.
    pub enter: f32,
    /// See `enter`.
    pub exit: f32,
    /// Triangles tested in it.
    pub tests: usize,
    /// The nearest hit found in it, if it lies in the cell.
    pub hit: Option<f32>,
}

/// A walk along one ray.
#[derive(Debug, Clone, PartialEq)]
pub struct OctreeWalk {
    /// The trace.
    pub trace: Trace,
    /// The nearest α > 0 found by the octree.
    pub hit: Option<f32>,
    /// The triangle hit.
    pub triangle: Option<u32>,
    /// Brute force: the nearest α.
    pub hit_brute_force: Option<f32>,
    /// Ray–triangle tests of the walk.
    pub tests: usize,
    /// Of brute force (every triangle).
    pub tests_brute_force: usize,
    /// Leaf cells walked.
    pub cells_visited: usize,
    /// The leaf cells walked in order.
    pub cells: Vec<CellVisit>,
}

fn overlaps(lo: Vec3, hi: Vec3, t: &(Vec3, Vec3)) -> bool {
    t.0.cmple(hi).all() && t.1.cmpge(lo).all()
}

impl Octree {
    /// Builds the octree: the bounding cube of all triangles, a cell split while it holds
    /// more than [`MAX_PER_CELL`] triangles and lies above [`MAX_DEPTH`]; a triangle belongs
    /// to every cell its bounding box meets.
    pub fn build(tris: &[Tri]) -> Self {
        let bounds: Vec<(Vec3, Vec3)> = tris.iter().map(Tri::bounds).collect();
        let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
        for b in &bounds {
            lo = lo.min(b.0);
            hi = hi.max(b.1);
        }
        if tris.is_empty() {
            (lo, hi) = (Vec3::ZERO, Vec3::ZERO);
        }
        let size = (hi - lo).max_element();
        let c = (lo + hi) * 0.5;
        let half = Vec3::splat(size * 0.5 * (1.0 + 1e-4) + 1e-6);
        let mut cells = vec![Cell {
            lo: c - half,
            hi: c + half,
            depth: 0,
            children: None,
            tris: (0..tris.len() as u32).collect(),
        }];
        let mut work = vec![0usize];
        while let Some(ci) = work.pop() {
            if cells[ci].tris.len() <= MAX_PER_CELL || cells[ci].depth >= MAX_DEPTH {
                continue;
            }
            let (clo, chi, depth) = (cells[ci].lo, cells[ci].hi, cells[ci].depth);
            let mid = (clo + chi) * 0.5;
            let first = cells.len() as u32;
            let mine = std::mem::take(&mut cells[ci].tris);
            for k in 0..8u32 {
                let pick = |bit: u32, axis: usize| {
                    if k & bit == 0 {
                        (clo[axis], mid[axis])
                    } else {
                        (mid[axis], chi[axis])
                    }
                };
                let (x, y, z) = (pick(1, 0), pick(2, 1), pick(4, 2));
                let lo = Vec3::new(x.0, y.0, z.0);
                let hi = Vec3::new(x.1, y.1, z.1);
                let t = mine
                    .iter()
                    .copied()
                    .filter(|&i| overlaps(lo, hi, &bounds[i as usize]))
                    .collect();
                cells.push(Cell {
                    lo,
                    hi,
                    depth: depth + 1,
                    children: None,
                    tris: t,
                });
                work.push(cells.len() - 1);
            }
            cells[ci].children = Some(first);
        }
        Self {
            cells,
            tris: tris.to_vec(),
        }
    }

    /// The number of cells (inner and leaves).
    pub fn cell_count(&self) -> usize {
        self.cells.len()
    }

    /// The nearest hit with α in `(t_min, t_max)`, walking the cells front to back;
    /// the leaf cells visited are appended to `visits`.
    pub fn closest(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        cull: bool,
        visits: &mut Vec<CellVisit>,
    ) -> Option<(f32, u32)> {
        let inv = ray.dir.recip();
        self.walk(0, ray, inv, t_min, t_max, cull, visits)
    }

    #[allow(clippy::too_many_arguments, clippy::single_match_else)]
    fn walk(
        &self,
        ci: usize,
        ray: &Ray,
        inv: Vec3,
        t_min: f32,
        t_max: f32,
        cull: bool,
        visits: &mut Vec<CellVisit>,
    ) -> Option<(f32, u32)> {
        let cell = &self.cells[ci];
        let (enter, exit) = slab_f32(ray.origin, inv, cell.lo, cell.hi, t_min, t_max)?;
        match cell.children {
            Some(first) => {
                let mut order: Vec<(f32, usize)> = (first as usize..first as usize + 8)
                    .filter_map(|c| {
                        let k = &self.cells[c];
                        slab_f32(ray.origin, inv, k.lo, k.hi, t_min, t_max).map(|(n, _)| (n, c))
                    })
                    .collect();
                order.sort_by(|a, b| a.0.total_cmp(&b.0));
                order
                    .into_iter()
                    .find_map(|(_, c)| self.walk(c, ray, inv, t_min, t_max, cull, visits))
            }
            None => {
                let mut best: Option<(f32, u32)> = None;
                for &i in &cell.tris {
                    let limit = best.map_or(f32::INFINITY, |b| b.0);
                    if let Some((t, _, _)) = self.tris[i as usize].hit(ray, t_min, limit, cull) {
                        best = Some((t, i));
                    }
                }
                // Only a hit inside this cell ends the walk: one beyond its exit may be hidden
                // by a triangle of a later cell.
                let inside = best.filter(|b| b.0 <= exit * (1.0 + 1e-6) + 1e-6);
                visits.push(CellVisit {
                    cell: ci as u32,
                    depth: cell.depth,
                    lo: cell.lo.to_array(),
                    hi: cell.hi.to_array(),
                    enter,
                    exit,
                    tests: cell.tris.len(),
                    hit: inside.map(|b| b.0),
                });
                inside
            }
        }
    }

    /// The walk of one ray with its trace, against brute force.
    pub fn trace(&self, ray: &Ray, cull: bool, input: serde_json::Value) -> OctreeWalk {
        let mut visits = Vec::new();
        let hit = self.closest(ray, 0.0, f32::INFINITY, cull, &mut visits);
        let brute = brute_force(&self.tris, ray, 0.0, f32::INFINITY, cull);
        let tests: usize = visits.iter().map(|v| v.tests).sum();
        let table = Table::new(
            "trace",
            "oct.table",
            &[
                ("cell", "oct.col.cell"),
                ("depth", "oct.col.depth"),
                ("enter", "α_enter"),
                ("exit", "α_exit"),
                ("tests", "oct.col.tests"),
                ("hit", "oct.col.hit"),
            ],
        );
        let mut trace = Trace::new("octree", "oct.title", input, table);
        trace.pseudocode = (0..4).map(|i| format!("oct.code.{i}")).collect();
        trace.push(Step::new(
            0,
            Message::new("oct.msg.build")
                .arg("cells", self.cells.len())
                .arg("triangles", self.tris.len())
                .arg("max", MAX_PER_CELL),
        ));
        let mut sum = 0usize;
        for v in &visits {
            sum += v.tests;
            let row = trace.table.rows.len();
            let hit_v = v
                .hit
                .map_or(Value::from("—"), |a| Value::from(f64::from(a)));
            let s = trace.push(
                Step::new(
                    if v.hit.is_some() { 3 } else { 2 },
                    Message::new(if v.hit.is_some() {
                        "oct.msg.cell_hit"
                    } else {
                        "oct.msg.cell"
                    })
                    .arg("cell", i64::from(v.cell))
                    .arg("enter", f64::from(v.enter))
                    .arg("exit", f64::from(v.exit))
                    .arg("tests", v.tests)
                    .arg("sum", sum)
                    .arg("hit", hit_v.clone()),
                )
                .var("tests", sum)
                .row(row),
            );
            trace.table.push(
                Some(s),
                vec![
                    Value::from(i64::from(v.cell)),
                    Value::from(i64::from(v.depth)),
                    Value::from(f64::from(v.enter)),
                    Value::from(f64::from(v.exit)),
                    Value::from(v.tests),
                    hit_v,
                ],
            );
        }
        let msg = Message::new("oct.msg.result")
            .arg("tests", tests)
            .arg("brute", self.tris.len())
            .arg("cells", visits.len());
        trace.push(Step::new(3, msg.clone()));
        trace.summary.push(msg);
        trace.result = serde_json::json!({
            "hit": hit.map(|h| f64::from(h.0)),
            "hit_brute_force": brute.map(|h| f64::from(h.alpha)),
            "tests": tests,
            "tests_brute_force": self.tris.len(),
            "cells_visited": visits.len(),
            "cells": self.cells.len(),
        });
        OctreeWalk {
            trace,
            hit: hit.map(|h| h.0),
            triangle: hit.map(|h| h.1),
            hit_brute_force: brute.map(|h| h.alpha),
            tests,
            tests_brute_force: self.tris.len(),
            cells_visited: visits.len(),
            cells: visits,
        }
    }
}

/// The texts of the octree.
pub(crate) const MESSAGES: &[Entry] = &[
    e("oct.title", "Octree walk", "Lauf durch den Octree"),
    e(
        "oct.table",
        "Cells along the ray",
        "Zellen entlang des Strahls",
    ),
    e("oct.col.cell", "cell", "Zelle"),
    e("oct.col.depth", "level", "Ebene"),
    e("oct.col.tests", "tests", "Tests"),
    e("oct.col.hit", "hit α", "Treffer α"),
    e(
        "oct.code.0",
        "split the bounding cube into eight until a cell holds few triangles",
        "den umgebenden Würfel in acht teilen, bis eine Zelle wenige Dreiecke enthält",
    ),
    e(
        "oct.code.1",
        "walk the cells the ray passes, front to back",
        "die Zellen entlang des Strahls von vorn nach hinten durchlaufen",
    ),
    e(
        "oct.code.2",
        "  test the triangles of the cell",
        "  die Dreiecke der Zelle testen",
    ),
    e(
        "oct.code.3",
        "  stop at the first hit that lies in the current cell",
        "  beim ersten Treffer, der in der aktuellen Zelle liegt, aufhören",
    ),
    e(
        "oct.msg.build",
        "{cells} cells over {triangles} triangles (at most {max} per cell).",
        "{cells} Zellen über {triangles} Dreiecken (höchstens {max} je Zelle).",
    ),
    e(
        "oct.msg.cell",
        "Cell {cell}, α ∈ [{enter}, {exit}]: {tests} tests ({sum} so far), no hit in the cell.",
        "Zelle {cell}, α ∈ [{enter}, {exit}]: {tests} Tests (bisher {sum}), kein Treffer in der Zelle.",
    ),
    e(
        "oct.msg.cell_hit",
        "Cell {cell}, α ∈ [{enter}, {exit}]: {tests} tests ({sum} so far), a hit at α = {hit} in the cell: stop.",
        "Zelle {cell}, α ∈ [{enter}, {exit}]: {tests} Tests (bisher {sum}), Treffer bei α = {hit} in der Zelle: aufhören.",
    ),
    e(
        "oct.msg.result",
        "{tests} ray–triangle tests in {cells} cells, against {brute} by brute force.",
        "{tests} Strahl-Dreieck-Tests in {cells} Zellen, gegenüber {brute} ohne Octree.",
    ),
];
