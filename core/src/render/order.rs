//! The order in which the setup visits a large mesh's triangles.
//!
//! A scanned mesh lists its triangles in no spatial order: consecutive triangles lie anywhere
//! on the model, so the setup gathers each triangle's vertices from all over the vertex stage's
//! output, a cache miss per vertex. For such a mesh the renderer keeps an order of its
//! triangles along a Z-order (Morton) curve through their centroids, computed once, and the
//! setup visits them in that order. The pixels do not depend on it: the raster pass of each
//! strip still takes the strip's triangles in submission order (it sorts them by face), so the
//! depth test, the front triangle of each pixel and every count are those of the mesh's own
//! order.

use super::mesh::Mesh;
use glam::Vec3;

/// Meshes with fewer triangles are set up in their own order.
pub(crate) const MIN_TRIANGLES: usize = 16_384;

/// Meshes with more triangles are set up in their own order too: the order and its copies
/// take about 60 bytes per triangle, which a mesh this large should not have to find.
pub(crate) const MAX_TRIANGLES: usize = 1 << 22;

/// The setup order of one mesh, kept by the renderer from frame to frame.
#[derive(Debug, Default)]
pub(crate) struct MeshOrder {
    /// The mesh's triangles when the order was made: the order is used only while the mesh
    /// has exactly these (empty when its own order is kept).
    source: Vec<[u32; 3]>,
    /// The triangle and vertex counts and a hash of every 61st triangle of the mesh whose
    /// own order is kept: the check that its triangles changed, without comparing them all
    /// (a changed mesh that is missed is only set up in its own order, still exactly).
    fingerprint: Option<(usize, usize, u64)>,
    /// The triangles in the setup's order, each with its index in the mesh and its vertices
    /// as slots of `slots`; empty when the mesh's own order is kept.
    order: Vec<(u32, [u32; 3])>,
    /// The vertex of each slot of the vertex stage's output: the vertices in the order the
    /// triangles of `order` first use them, then those no triangle uses.
    slots: Vec<u32>,
    /// The mesh's positions and normals when `vertices` was made (compared bit for bit).
    source_vertices: (Vec<Vec3>, Vec<Vec3>),
    /// The position and normal of each slot, so that the vertex stage reads them in order.
    vertices: Vec<[Vec3; 2]>,
}

/// The setup order of a mesh: its triangles with their slots, and the vertex of each slot.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Order<'a> {
    pub(crate) triangles: &'a [(u32, [u32; 3])],
    pub(crate) slots: &'a [u32],
    /// The position and normal of each slot's vertex.
    pub(crate) vertices: &'a [[Vec3; 2]],
}

impl MeshOrder {
    /// The setup order for `mesh`, remade when its triangles changed; `None` where the mesh's
    /// own order is kept (a small or a very large mesh, or one whose consecutive triangles are
    /// neighbours).
    pub(crate) fn update(&mut self, mesh: &Mesh) -> Option<Order<'_>> {
        if !(MIN_TRIANGLES..=MAX_TRIANGLES).contains(&mesh.triangles.len()) {
            *self = Self::default();
            return None;
        }
        let print = fingerprint(mesh);
        let same = if self.order.is_empty() {
            self.fingerprint == Some(print)
        } else {
            self.source == mesh.triangles && self.slots.len() == mesh.positions.len()
        };
        if !same {
            *self = Self::default();
            if coherent(&mesh.triangles) {
                self.fingerprint = Some(print);
            } else {
                self.source.clone_from(&mesh.triangles);
                self.order = morton_order(mesh);
                self.slots = renumber(&mut self.order, mesh.positions.len());
            }
        }
        if self.order.is_empty() || mesh.normals.len() != mesh.positions.len() {
            return None;
        }
        let (positions, normals) = &self.source_vertices;
        if !same_bits(positions, &mesh.positions) || !same_bits(normals, &mesh.normals) {
            self.source_vertices = (mesh.positions.clone(), mesh.normals.clone());
            self.vertices = self
                .slots
                .iter()
                .map(|&v| [mesh.positions[v as usize], mesh.normals[v as usize]])
                .collect();
        }
        Some(Order {
            triangles: &self.order,
            slots: &self.slots,
            vertices: &self.vertices,
        })
    }
}

/// Whether `a` and `b` hold the same numbers, bit for bit (so `−0` differs from `0`).
fn same_bits(a: &[Vec3], b: &[Vec3]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| x.to_array().map(f32::to_bits) == y.to_array().map(f32::to_bits))
}

/// The counts of `mesh` and an FNV-1a hash of every 61st triangle.
fn fingerprint(mesh: &Mesh) -> (usize, usize, u64) {
    let hash = mesh
        .triangles
        .iter()
        .step_by(61)
        .flatten()
        .fold(0xcbf2_9ce4_8422_2325_u64, |h, &v| {
            (h ^ u64::from(v)).wrapping_mul(0x0100_0000_01b3)
        });
    (mesh.triangles.len(), mesh.positions.len(), hash)
}

/// Whether at least half of the consecutive triangles share a vertex (a mesh generated or
/// stored strip by strip, as the built-in sphere).
fn coherent(tris: &[[u32; 3]]) -> bool {
    let shared = tris
        .windows(2)
        .filter(|w| w[0].iter().any(|v| w[1].contains(v)))
        .count();
    2 * shared >= tris.len().saturating_sub(1)
}

/// The triangles sorted by the Morton code of their centroids (10 bits per axis in the
/// mesh's bounding box), ties in mesh order.
fn morton_order(mesh: &Mesh) -> Vec<(u32, [u32; 3])> {
    let (lo, hi) = mesh.bounds();
    let extent = (hi - lo).max_element();
    let scale = if extent > 0.0 && extent.is_finite() {
        1023.0 / extent
    } else {
        0.0
    };
    let position = |i: u32| mesh.positions.get(i as usize).copied().unwrap_or(lo);
    let mut keyed: Vec<(u64, (u32, [u32; 3]))> = mesh
        .triangles
        .iter()
        .enumerate()
        .map(|(t, tri)| {
            let c = (position(tri[0]) + position(tri[1]) + position(tri[2])) / 3.0;
            let q = ((c - lo) * scale).to_array().map(|x| {
                // A cast saturates (NaN to 0): the order is only an order.
                #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                let v = x as u32;
                v.min(1023)
            });
            (u64::from(morton3(q)), (t as u32, *tri))
        })
        .collect();
    keyed.sort_by_key(|&(code, (t, _))| (code, t));
    keyed.into_iter().map(|(_, e)| e).collect()
}

/// Renumbers the vertices of `order` by first use and returns the vertex of each slot (every
/// vertex of `0..vertices` once; indices out of range are left as they are).
fn renumber(order: &mut [(u32, [u32; 3])], vertices: usize) -> Vec<u32> {
    let mut slot_of = vec![u32::MAX; vertices];
    let mut slots = Vec::with_capacity(vertices);
    for (_, tri) in order.iter_mut() {
        for v in tri.iter_mut() {
            if let Some(s) = slot_of.get_mut(*v as usize) {
                if *s == u32::MAX {
                    *s = slots.len() as u32;
                    slots.push(*v);
                }
                *v = *s;
            }
        }
    }
    for (v, s) in slot_of.iter().enumerate() {
        if *s == u32::MAX {
            slots.push(v as u32);
        }
    }
    slots
}

/// Interleaves the 10-bit coordinates `q` into a 30-bit Morton code.
fn morton3(q: [u32; 3]) -> u32 {
    fn spread(mut v: u32) -> u32 {
        v &= 0x3ff;
        v = (v | (v << 16)) & 0x0300_00ff;
        v = (v | (v << 8)) & 0x0300_f00f;
        v = (v | (v << 4)) & 0x030c_30c3;
        (v | (v << 2)) & 0x0924_9249
    }
    spread(q[0]) | (spread(q[1]) << 1) | (spread(q[2]) << 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn morton_interleaves_bits() {
        assert_eq!(morton3([1, 0, 0]), 1);
        assert_eq!(morton3([0, 1, 0]), 2);
        assert_eq!(morton3([0, 0, 1]), 4);
        assert_eq!(morton3([2, 0, 0]), 8);
        assert_eq!(morton3([1023, 1023, 1023]), (1 << 30) - 1);
        assert_eq!(morton3([0b11, 0b01, 0b10]), 0b10_1011);
    }

    fn grid(n: u32, shuffled: bool) -> Mesh {
        let mut m = Mesh::default();
        for y in 0..=n {
            for x in 0..=n {
                m.positions.push(Vec3::new(x as f32, y as f32, 0.0));
                m.normals.push(Vec3::Z);
            }
        }
        for y in 0..n {
            for x in 0..n {
                let v = y * (n + 1) + x;
                m.triangles.push([v, v + 1, v + n + 2]);
                m.triangles.push([v, v + n + 2, v + n + 1]);
            }
        }
        if shuffled {
            // A fixed permutation that scatters neighbours (multiplication by an odd number
            // modulo a power of two).
            let len = m.triangles.len();
            let tris = m.triangles.clone();
            for (k, t) in m.triangles.iter_mut().enumerate() {
                *t = tris[(k * 40_503) % len];
            }
        }
        m
    }

    #[test]
    fn small_and_coherent_meshes_keep_their_order() {
        let mut o = MeshOrder::default();
        assert!(o.update(&grid(8, true)).is_none());
        assert!(o.update(&grid(96, false)).is_none());
        assert!(o.update(&grid(96, false)).is_none());
        // The same counts, other triangles: looked at again, and reordered.
        assert!(o.update(&grid(96, true)).is_some());
        assert!(o.update(&grid(96, false)).is_none());
    }

    #[test]
    fn a_shuffled_mesh_gets_a_permutation_of_its_triangles() {
        let mesh = grid(96, true);
        assert_eq!(mesh.triangles.len(), 18_432);
        let mut o = MeshOrder::default();
        let got = o.update(&mesh).expect("a scattered mesh is reordered");
        let (order, slots) = (got.triangles.to_vec(), got.slots.to_vec());
        assert_eq!(order.len(), mesh.triangles.len());
        // Every vertex has one slot.
        let mut sorted = slots.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..mesh.positions.len() as u32).collect::<Vec<_>>());
        let mut seen = vec![false; mesh.triangles.len()];
        for &(t, tri) in &order {
            assert_eq!(mesh.triangles[t as usize], tri.map(|s| slots[s as usize]));
            assert!(!seen[t as usize]);
            seen[t as usize] = true;
        }
        // Neighbours in the new order are neighbours on the mesh far more often.
        let tris: Vec<[u32; 3]> = order.iter().map(|e| e.1).collect();
        assert!(coherent(&tris));
        assert!(!coherent(&mesh.triangles));
        // A changed mesh gets a new order; the same mesh keeps it.
        let again = o.update(&mesh).expect("kept");
        assert_eq!(again.triangles, order.as_slice());
        for (s, &v) in slots.iter().enumerate() {
            let [p, n] = again.vertices[s];
            assert_eq!(
                (p, n),
                (mesh.positions[v as usize], mesh.normals[v as usize])
            );
        }
        // A moved vertex is read from the mesh again (bit for bit: −0 is not 0).
        let mut moved = mesh.clone();
        moved.positions[5].z = -0.0;
        let got = o.update(&moved).expect("kept");
        let s5 = slots.iter().position(|&v| v == 5).expect("a slot");
        assert_eq!(got.vertices[s5][0].z.to_bits(), (-0.0f32).to_bits());
        let mut changed = mesh.clone();
        changed.triangles.swap(0, 1);
        let new = o.update(&changed).expect("remade");
        let first = new.triangles.iter().find(|e| e.0 == 0).map(|e| e.1);
        assert_eq!(
            first.map(|tri| tri.map(|s| new.slots[s as usize])),
            Some(changed.triangles[0])
        );
    }
}

/// The setup order changes no pixel and no count: the same frames with the order (clipped
/// triangles not recorded) and without it (recorded), on a scattered mesh with coincident
/// duplicate triangles (depth ties, won by the earlier face) that the near plane clips.
#[cfg(test)]
mod frames {
    use super::MeshOrder;
    use crate::render::bench::BenchScene;
    use crate::render::mesh::Material;
    use crate::render::{Framebuffer, Mesh, Renderer, Shading, Workers};
    use glam::Vec3;

    fn scattered() -> Mesh {
        let sphere = Mesh::icosphere(5).expect("icosphere");
        let n = sphere.triangles.len();
        let mut triangles: Vec<[u32; 3]> =
            (0..n).map(|k| sphere.triangles[(k * 40_503) % n]).collect();
        // Every seventh triangle again, later and in another colour: it ties in depth with
        // the first one everywhere, so the first must win.
        let copies: Vec<[u32; 3]> = triangles.iter().step_by(7).copied().collect();
        let mut face_material = vec![0; triangles.len()];
        face_material.extend(std::iter::repeat_n(1, copies.len()));
        triangles.extend(copies);
        let red = Material {
            diffuse: Vec3::new(0.9, 0.1, 0.1),
            ..Material::default()
        };
        Mesh::from_parts(
            sphere.positions,
            triangles,
            Some(sphere.normals),
            Some(face_material),
            vec![Material::default(), red],
        )
        .expect("mesh")
    }

    #[test]
    fn the_setup_order_changes_no_pixel_and_no_count() {
        let mesh = scattered();
        assert!(
            MeshOrder::default().update(&mesh).is_some(),
            "the test mesh is set up in its own order"
        );
        for (distance, cull, depth_test, shading, threads) in [
            (3.0, true, true, Shading::Phong, 2),
            (3.0, false, true, Shading::Phong, 2),
            (1.02, false, true, Shading::Phong, 2),
            (1.02, false, true, Shading::Gouraud, 1),
            (2.0, false, false, Shading::Flat, 2),
            (2.0, true, true, Shading::VertexColour, 2),
        ] {
            let mut bench = BenchScene::new(mesh.clone(), distance);
            bench.settings.cull_back_faces = cull;
            bench.settings.depth_test = depth_test;
            bench.settings.shading = shading;
            bench.scene.items[0].world_from_model = bench.model(3);
            let mut renderer = Renderer::new(Workers::new(threads));
            let mut frames = [true, false].map(|record| {
                let mut settings = bench.settings;
                settings.record_clipping = record;
                let mut fb = Framebuffer::new(160, 120).expect("framebuffer");
                let frame = renderer
                    .render(&bench.scene, &bench.camera, &settings, &mut fb)
                    .expect("frame");
                (fb, frame.stats)
            });
            let case = format!("distance {distance}, cull {cull}, depth test {depth_test}");
            let (ordered, plain) = (frames[1].clone(), &mut frames[0]);
            assert!(ordered.1.rasterised > 1000, "{case}: {:?}", ordered.1);
            if distance < 2.5 {
                assert!(ordered.1.clipped > 0, "{case}: nothing clipped");
            }
            assert_eq!(ordered.1, plain.1, "{case}: counts");
            assert!(ordered.0.colour == plain.0.colour, "{case}: colours");
            assert!(ordered.0.depth == plain.0.depth, "{case}: depths");
            assert!(ordered.0.face == plain.0.face, "{case}: faces");
            if depth_test {
                // The duplicates lose every tie: no pixel shows one of them.
                let originals = Mesh::icosphere(5).expect("icosphere").triangles.len() as u32;
                assert!(
                    ordered
                        .0
                        .face
                        .iter()
                        .all(|&f| f == u32::MAX || f < originals),
                    "{case}: a duplicate won a tie"
                );
                assert!(ordered.0.face.iter().any(|&f| f != u32::MAX));
            }
        }
    }
}
