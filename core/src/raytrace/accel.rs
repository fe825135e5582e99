//! The triangles of a scene in world coordinates and a flat bounding volume hierarchy over
//! them, built with the surface area heuristic over binned centroids.
//!
//! A node is 32 bytes (its box and two words); the nodes lie in one array, the two children
//! of an inner node next to each other. The traversal visits the nearer child first and skips
//! a box whose entry lies beyond the nearest hit so far; a leaf's triangles are tested by
//! Möller–Trumbore in `f32`. Shadow rays stop at the first occluder.

use super::Ray;
use super::slab::slab_f32;
use crate::render::{RenderError, Scene};
use glam::Vec3;

/// A triangle ready for the intersection test: a vertex and the two edges from it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tri {
    /// `A`.
    pub v0: Vec3,
    /// `B − A`.
    pub e1: Vec3,
    /// `C − A`.
    pub e2: Vec3,
}

impl Tri {
    /// From its three vertices.
    pub fn new(a: Vec3, b: Vec3, c: Vec3) -> Self {
        Self {
            v0: a,
            e1: b - a,
            e2: c - a,
        }
    }

    /// The geometric normal `(B − A) × (C − A)` (front: counter-clockwise seen from it).
    pub fn normal(&self) -> Vec3 {
        self.e1.cross(self.e2)
    }

    /// The smallest box around it.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let (b, c) = (self.v0 + self.e1, self.v0 + self.e2);
        (self.v0.min(b).min(c), self.v0.max(b).max(c))
    }

    /// Möller–Trumbore: `(α, u, v)` of the hit with `t_min < α < t_max`; with `cull` only a
    /// front face (counter-clockwise seen from the ray's origin) is hit.
    // The innermost test of every traversal: inlined by measurement.
    #[allow(clippy::inline_always)]
    #[inline(always)]
    pub fn hit(&self, ray: &Ray, t_min: f32, t_max: f32, cull: bool) -> Option<(f32, f32, f32)> {
        let p = ray.dir.cross(self.e2);
        let det = self.e1.dot(p);
        if cull {
            if det <= 0.0 {
                return None;
            }
        } else if det == 0.0 {
            return None;
        }
        let inv = 1.0 / det;
        let s = ray.origin - self.v0;
        let u = s.dot(p) * inv;
        if !(0.0..=1.0).contains(&u) {
            return None;
        }
        let q = s.cross(self.e1);
        let v = ray.dir.dot(q) * inv;
        if v < 0.0 || u + v > 1.0 {
            return None;
        }
        let t = self.e2.dot(q) * inv;
        (t > t_min && t < t_max).then_some((t, u, v))
    }
}

/// Every triangle of a scene in world coordinates, with the scene face number (as the
/// rasteriser numbers them: item by item, each item's triangles in order) and its
/// unlit colour.
#[derive(Debug, Clone, Default)]
pub struct SceneTriangles {
    /// The triangles.
    pub tris: Vec<Tri>,
    /// The material's diffuse colour `k_d` of each.
    pub diffuse: Vec<Vec3>,
    /// The scene face number of each.
    pub face: Vec<u32>,
}

impl SceneTriangles {
    /// Flattens the scene: every draw item's mesh through its `world_from_model` (in `f64`,
    /// then to `f32`, as the rasteriser's world positions). Triangles of zero area stay (they
    /// are never hit).
    pub fn from_scene(scene: &Scene) -> Result<Self, RenderError> {
        let mut out = SceneTriangles::default();
        let mut face = 0u32;
        let total: usize = scene
            .items
            .iter()
            .filter_map(|i| scene.meshes.get(i.mesh))
            .map(|m| m.triangles.len())
            .sum();
        if scene.items.len() > crate::render::pipeline::MAX_ITEMS
            || total > crate::render::pipeline::MAX_SCENE_TRIANGLES
        {
            return Err(RenderError::TooLarge);
        }
        out.tris.reserve(total);
        for (item, di) in scene.items.iter().enumerate() {
            let Some(mesh) = scene.meshes.get(di.mesh) else {
                return Err(RenderError::NoSuchMesh {
                    item,
                    mesh: di.mesh,
                    count: scene.meshes.len(),
                });
            };
            let m = di.world_from_model;
            let world: Vec<Vec3> = mesh
                .positions
                .iter()
                .map(|p| m.transform_point3(p.as_dvec3()).as_vec3())
                .collect();
            let default = crate::render::Material::default();
            for (t, tri) in mesh.triangles.iter().enumerate() {
                let [a, b, c] = tri.map(|i| world.get(i as usize).copied().unwrap_or(Vec3::ZERO));
                out.tris.push(Tri::new(a, b, c));
                let mi = mesh.face_material.get(t).copied().unwrap_or(0) as usize;
                let mat = mesh
                    .materials
                    .get(mi)
                    .or(mesh.materials.last())
                    .unwrap_or(&default);
                out.diffuse.push(mat.diffuse);
                out.face.push(face);
                face = face.wrapping_add(1);
            }
        }
        Ok(out)
    }
}

/// A node of the flat BVH.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
struct Node {
    lo: Vec3,
    /// Leaf: the first triangle; inner: the left child (the right one follows it).
    a: u32,
    hi: Vec3,
    /// Leaf: the number of triangles (> 0); inner: `INNER | split axis`.
    b: u32,
}

const INNER: u32 = 1 << 31;

/// A hit of the closest-hit query.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// α along the ray.
    pub alpha: f32,
    /// The triangle's index in the BVH's input order.
    pub tri: u32,
    /// The barycentric coordinates of B and C.
    pub u: f32,
    /// See `u`.
    pub v: f32,
}

/// The counts of the queries made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Counts {
    /// Ray–triangle tests.
    pub tests: u64,
    /// Nodes (boxes) visited.
    pub nodes: u64,
}

/// A flat BVH over triangles.
#[derive(Debug, Clone, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// The triangles in the order of the leaves.
    tris: Vec<Tri>,
    /// For each of them, its index in the input.
    index: Vec<u32>,
}

const BINS: usize = 12;
/// The cost of a box test against a triangle test.
const TRAVERSAL_COST: f32 = 1.0;
const MAX_LEAF: usize = 8;

fn area(lo: Vec3, hi: Vec3) -> f32 {
    let d = (hi - lo).max(Vec3::ZERO);
    2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
}

impl Bvh {
    /// Builds the hierarchy (binned SAH, 12 bins per axis, at most 8 triangles per leaf
    /// unless their centroids coincide).
    pub fn build(tris: &[Tri]) -> Self {
        let n = tris.len();
        let bounds: Vec<(Vec3, Vec3)> = tris.iter().map(Tri::bounds).collect();
        let centroid: Vec<Vec3> = bounds.iter().map(|(l, h)| (*l + *h) * 0.5).collect();
        let mut index: Vec<u32> = (0..n as u32).collect();
        let mut nodes = Vec::with_capacity(2 * n.max(1));
        nodes.push(Node {
            lo: Vec3::ZERO,
            a: 0,
            hi: Vec3::ZERO,
            b: 0,
        });
        // (node, start, end)
        let mut work = vec![(0usize, 0usize, n)];
        while let Some((ni, start, end)) = work.pop() {
            let ids = &mut index[start..end];
            let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
            let (mut clo, mut chi) = (lo, hi);
            for &i in ids.iter() {
                let (l, h) = bounds[i as usize];
                lo = lo.min(l);
                hi = hi.max(h);
                clo = clo.min(centroid[i as usize]);
                chi = chi.max(centroid[i as usize]);
            }
            if ids.is_empty() {
                lo = Vec3::ZERO;
                hi = Vec3::ZERO;
            }
            nodes[ni].lo = lo;
            nodes[ni].hi = hi;
            let count = ids.len();
            let leaf = |nodes: &mut Vec<Node>| {
                nodes[ni].a = start as u32;
                nodes[ni].b = count as u32;
            };
            if count <= 2 {
                leaf(&mut nodes);
                continue;
            }
            let split = best_split(ids, &bounds, &centroid, clo, chi, area(lo, hi));
            let mid = match split {
                Some((axis, bin, cost)) if cost < count as f32 || count > MAX_LEAF => {
                    let scale = BINS as f32 / (chi[axis] - clo[axis]);
                    let mut m = 0;
                    for k in 0..ids.len() {
                        let b = bin_of(centroid[ids[k] as usize][axis], clo[axis], scale);
                        if b <= bin {
                            ids.swap(k, m);
                            m += 1;
                        }
                    }
                    if m == 0 || m == count { count / 2 } else { m }
                }
                None if count > MAX_LEAF => count / 2,
                _ => {
                    leaf(&mut nodes);
                    continue;
                }
            };
            let axis = split.map_or(0, |s| s.0);
            let left = nodes.len();
            nodes.push(nodes[ni]);
            nodes.push(nodes[ni]);
            nodes[ni].a = left as u32;
            nodes[ni].b = INNER | axis as u32;
            work.push((left + 1, start + mid, end));
            work.push((left, start, start + mid));
        }
        let sorted = index.iter().map(|&i| tris[i as usize]).collect();
        Self {
            nodes,
            tris: sorted,
            index,
        }
    }

    /// The number of nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The nearest hit with `t_min < α < t_max`.
    #[inline]
    pub fn closest(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        cull: bool,
        counts: &mut Counts,
    ) -> Option<Hit> {
        self.walk(ray, t_min, t_max, cull, false, counts)
    }

    /// Whether anything lies on the ray with `t_min < α < t_max` (both faces count).
    #[inline]
    pub fn occluded(&self, ray: &Ray, t_min: f32, t_max: f32, counts: &mut Counts) -> bool {
        self.walk(ray, t_min, t_max, false, true, counts).is_some()
    }

    #[allow(clippy::inline_always)]
    #[inline(always)]
    fn walk(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        cull: bool,
        any: bool,
        counts: &mut Counts,
    ) -> Option<Hit> {
        if self.tris.is_empty() {
            return None;
        }
        let inv = ray.dir.recip();
        let neg = [inv.x < 0.0, inv.y < 0.0, inv.z < 0.0];
        let mut best: Option<Hit> = None;
        let mut t_best = t_max;
        let mut stack = [0u32; 64];
        let mut sp = 0usize;
        let root = &self.nodes[0];
        slab_f32(ray.origin, inv, root.lo, root.hi, t_min, t_best)?;
        let mut node = 0usize;
        loop {
            let nd = &self.nodes[node];
            counts.nodes += 1;
            if nd.b & INNER == 0 {
                let s = nd.a as usize;
                let e = s + nd.b as usize;
                for (k, tri) in self.tris[s..e].iter().enumerate() {
                    counts.tests += 1;
                    if let Some((t, u, v)) = tri.hit(ray, t_min, t_best, cull) {
                        t_best = t;
                        best = Some(Hit {
                            alpha: t,
                            tri: self.index[s + k],
                            u,
                            v,
                        });
                        if any {
                            return best;
                        }
                    }
                }
            } else {
                let l = nd.a as usize;
                let (first, second) = if neg[(nd.b & 3) as usize] {
                    (l + 1, l)
                } else {
                    (l, l + 1)
                };
                let (f, g) = (&self.nodes[first], &self.nodes[second]);
                let hf = slab_f32(ray.origin, inv, f.lo, f.hi, t_min, t_best);
                let hg = slab_f32(ray.origin, inv, g.lo, g.hi, t_min, t_best);
                match (hf, hg) {
                    (Some(_), Some(_)) => {
                        if sp < stack.len() {
                            stack[sp] = second as u32;
                            sp += 1;
                        }
                        node = first;
                        continue;
                    }
                    (Some(_), None) => {
                        node = first;
                        continue;
                    }
                    (None, Some(_)) => {
                        node = second;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            // Pop the next node whose box still starts before the nearest hit.
            loop {
                if sp == 0 {
                    return best;
                }
                sp -= 1;
                let c = stack[sp] as usize;
                let nd = &self.nodes[c];
                if slab_f32(ray.origin, inv, nd.lo, nd.hi, t_min, t_best).is_some() {
                    node = c;
                    break;
                }
            }
        }
    }
}

fn bin_of(c: f32, lo: f32, scale: f32) -> usize {
    (((c - lo) * scale) as usize).min(BINS - 1)
}

/// The best binned SAH split: `(axis, last bin of the left side, cost in triangle tests)`.
fn best_split(
    ids: &[u32],
    bounds: &[(Vec3, Vec3)],
    centroid: &[Vec3],
    clo: Vec3,
    chi: Vec3,
    parent_area: f32,
) -> Option<(usize, usize, f32)> {
    let mut best: Option<(usize, usize, f32)> = None;
    for axis in 0..3 {
        let extent = chi[axis] - clo[axis];
        if !extent.is_finite() || extent <= 0.0 {
            continue;
        }
        let scale = BINS as f32 / extent;
        let mut count = [0usize; BINS];
        let mut blo = [Vec3::splat(f32::INFINITY); BINS];
        let mut bhi = [Vec3::splat(f32::NEG_INFINITY); BINS];
        for &i in ids {
            let b = bin_of(centroid[i as usize][axis], clo[axis], scale);
            count[b] += 1;
            blo[b] = blo[b].min(bounds[i as usize].0);
            bhi[b] = bhi[b].max(bounds[i as usize].1);
        }
        // Sweep from the right: the area and count right of each plane.
        let mut right_area = [0.0f32; BINS];
        let mut right_count = [0usize; BINS];
        let (mut lo, mut hi, mut c) = (
            Vec3::splat(f32::INFINITY),
            Vec3::splat(f32::NEG_INFINITY),
            0usize,
        );
        for b in (1..BINS).rev() {
            lo = lo.min(blo[b]);
            hi = hi.max(bhi[b]);
            c += count[b];
            right_area[b] = area(lo, hi);
            right_count[b] = c;
        }
        let (mut lo, mut hi, mut c) = (
            Vec3::splat(f32::INFINITY),
            Vec3::splat(f32::NEG_INFINITY),
            0usize,
        );
        for b in 0..BINS - 1 {
            lo = lo.min(blo[b]);
            hi = hi.max(bhi[b]);
            c += count[b];
            if c == 0 || right_count[b + 1] == 0 {
                continue;
            }
            let cost = TRAVERSAL_COST
                + (area(lo, hi) * c as f32 + right_area[b + 1] * right_count[b + 1] as f32)
                    / parent_area.max(f32::MIN_POSITIVE);
            if best.is_none_or(|(_, _, bc)| cost < bc) {
                best = Some((axis, b, cost));
            }
        }
    }
    best
}

/// The nearest hit by testing every triangle (the reference and the count of brute force).
pub fn brute_force(tris: &[Tri], ray: &Ray, t_min: f32, t_max: f32, cull: bool) -> Option<Hit> {
    let mut best: Option<Hit> = None;
    let mut t_best = t_max;
    for (i, tri) in tris.iter().enumerate() {
        if let Some((t, u, v)) = tri.hit(ray, t_min, t_best, cull) {
            t_best = t;
            best = Some(Hit {
                alpha: t,
                tri: i as u32,
                u,
                v,
            });
        }
    }
    best
}
