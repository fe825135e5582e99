//! Triangle meshes: OBJ with MTL materials (through `tobj`), OFF, and procedural shapes.
//!
//! Front faces are counter-clockwise seen from outside, as in OBJ. A mesh without normals
//! gets vertex normals as the normalised sum of the unit normals of the faces around each
//! vertex (SYLLABUS 3: the average of the adjacent face normals).
//!
//! Files are not opened here: the caller hands over the bytes (the app reads files, the web
//! build downloads them), so the core stays free of platform calls.

use crate::i18n::Message;
use crate::texture::MaterialTexture;
use glam::{DMat4, DVec3, Vec2, Vec3};
use serde::{Deserialize, Serialize};

/// A Phong material: `k_a`, `k_d`, `k_s` per channel and the shininess exponent `n`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// The name (from the MTL file, or `default`).
    pub name: String,
    /// Ambient reflectance `k_a` (MTL `Ka`).
    pub ambient: Vec3,
    /// Diffuse reflectance `k_d` (MTL `Kd`); also the colour of unlit rendering.
    pub diffuse: Vec3,
    /// Specular reflectance `k_s` (MTL `Ks`).
    pub specular: Vec3,
    /// Shininess exponent `n` (MTL `Ns`).
    pub shininess: f32,
    /// The diffuse map's file name as the MTL file gives it (`map_Kd`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diffuse_map: Option<String>,
    /// The texture applied per fragment (loaded from `diffuse_map`, or set by the caller); not
    /// saved with the material.
    #[serde(skip)]
    pub texture: Option<std::sync::Arc<MaterialTexture>>,
    /// Opacity `α` in [0, 1] (MTL's `d`, which the OBJ loader does not read, so loaded meshes
    /// stay opaque). Below 1 the draw items of the mesh are drawn in the transparent pass,
    /// blended with `SRC_ALPHA, ONE_MINUS_SRC_ALPHA` (see
    /// [`Renderer::render`](super::Renderer::render)); the source alpha is `α` times the
    /// texel's alpha (1 without a texture). Saved states without it load as 1.
    #[serde(default = "opaque")]
    pub opacity: f32,
}

fn opaque() -> f32 {
    1.0
}

impl Default for Material {
    /// The bench scene's material: with a white light and ambient `L_a = 1` it gives
    /// `0.1 + max(n·l,0)·(0.8,0.6,0.5) + max(r·v,0)^32·0.5`.
    fn default() -> Self {
        Self {
            name: "default".into(),
            ambient: Vec3::splat(0.1),
            diffuse: Vec3::new(0.8, 0.6, 0.5),
            specular: Vec3::splat(0.5),
            shininess: 32.0,
            diffuse_map: None,
            texture: None,
            opacity: 1.0,
        }
    }
}

/// Why a mesh cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// The file is not valid OBJ/OFF.
    #[error("{format}: {}", .detail.render(crate::Lang::En))]
    Parse {
        /// `OBJ`, `MTL` or `OFF`.
        format: &'static str,
        /// What is wrong (with the line where known).
        detail: Message,
    },
    /// A face names a vertex that does not exist.
    #[error("face {face} names vertex {index}, but the mesh has {count} vertices")]
    IndexOutOfRange {
        /// The face.
        face: usize,
        /// The index given.
        index: u64,
        /// The number of vertices.
        count: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("vertex {0} has a coordinate that is NaN or infinite")]
    NotFinite(usize),
    /// No triangles at all.
    #[error("the mesh has no triangles")]
    Empty,
    /// More than [`MAX_TRIANGLES`] triangles or `u32` vertices.
    #[error("the mesh is too large (at most {MAX_TRIANGLES} triangles)")]
    TooLarge,
    /// A procedural shape with unusable parameters.
    #[error("{}", .0.render(crate::Lang::En))]
    BadParameter(Message),
}

impl MeshError {
    /// A parse error in a text that has no German form (the OBJ reader's English message,
    /// the compiled-in teapot data).
    pub fn parse_text(format: &'static str, text: impl Into<String>) -> Self {
        MeshError::Parse {
            format,
            detail: Message::new("render.mesh.err.text").arg("text", text.into()),
        }
    }
}

impl crate::Explain for MeshError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        match self {
            MeshError::Parse { format, detail } => Message::new("render.mesh.err.parse")
                .arg("format", *format)
                .arg("detail", detail.key.as_str())
                .args_from(detail),
            MeshError::IndexOutOfRange { face, index, count } => {
                Message::new("render.mesh.err.index")
                    .arg("face", *face)
                    .arg("index", index.to_string())
                    .arg("count", *count)
            }
            MeshError::NotFinite(i) => Message::new("render.mesh.err.not_finite").arg("i", *i),
            MeshError::Empty => Message::new("render.mesh.err.empty"),
            MeshError::TooLarge => {
                Message::new("render.mesh.err.too_large").arg("max", MAX_TRIANGLES)
            }
            MeshError::BadParameter(m) => m.clone(),
        }
    }
}

/// The most triangles one mesh may have.
pub const MAX_TRIANGLES: usize = 1 << 26;

/// An indexed triangle mesh with per-vertex normals and per-face materials.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Mesh {
    /// Vertex positions in model coordinates.
    pub positions: Vec<Vec3>,
    /// Unit vertex normals, one per position.
    pub normals: Vec<Vec3>,
    /// Triangles as vertex indices, counter-clockwise seen from the front.
    pub triangles: Vec<[u32; 3]>,
    /// The material of each triangle (index into `materials`).
    pub face_material: Vec<u32>,
    /// The material of each vertex (the first face using it), for per-vertex lighting.
    pub vertex_material: Vec<u32>,
    /// The materials (at least one).
    pub materials: Vec<Material>,
    /// Optional vertex colours in [0, 1] (empty: none), drawn by `Shading::VertexColour`.
    #[serde(default)]
    pub colours: Vec<Vec3>,
    /// Optional texture coordinates `(s, t)`, one per position (empty: none; then `(0, 0)`).
    #[serde(default)]
    pub uvs: Vec<Vec2>,
}

/// The unit normal of a triangle (counter-clockwise front), or `None` when degenerate.
pub fn face_normal(a: Vec3, b: Vec3, c: Vec3) -> Option<Vec3> {
    let n = (b - a).cross(c - a);
    let len = n.length();
    (len > 0.0 && len.is_finite()).then(|| n / len)
}

impl Mesh {
    /// Builds a mesh from its parts, checking every index and coordinate. Missing normals
    /// (`None`, or a wrong count) are computed from the faces; given normals are normalised.
    /// Without materials, [`Material::default`] is used for every face.
    pub fn from_parts(
        positions: Vec<Vec3>,
        triangles: Vec<[u32; 3]>,
        normals: Option<Vec<Vec3>>,
        face_material: Option<Vec<u32>>,
        materials: Vec<Material>,
    ) -> Result<Self, MeshError> {
        if triangles.is_empty() {
            return Err(MeshError::Empty);
        }
        if triangles.len() > MAX_TRIANGLES || positions.len() >= u32::MAX as usize {
            return Err(MeshError::TooLarge);
        }
        if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
            return Err(MeshError::NotFinite(i));
        }
        for (f, t) in triangles.iter().enumerate() {
            if let Some(&i) = t.iter().find(|&&i| i as usize >= positions.len()) {
                return Err(MeshError::IndexOutOfRange {
                    face: f,
                    index: u64::from(i),
                    count: positions.len(),
                });
            }
        }
        let materials = if materials.is_empty() {
            vec![Material::default()]
        } else {
            materials
        };
        let last = (materials.len() - 1) as u32;
        let face_material = match face_material {
            Some(fm) if fm.len() == triangles.len() => {
                fm.into_iter().map(|m| m.min(last)).collect()
            }
            _ => vec![0; triangles.len()],
        };
        let mut vertex_material = vec![u32::MAX; positions.len()];
        for (t, &m) in triangles.iter().zip(&face_material) {
            for &i in t {
                if vertex_material[i as usize] == u32::MAX {
                    vertex_material[i as usize] = m;
                }
            }
        }
        for m in &mut vertex_material {
            if *m == u32::MAX {
                *m = 0;
            }
        }
        let normals = match normals {
            Some(n) if n.len() == positions.len() && n.iter().all(|v| v.is_finite()) => n
                .into_iter()
                .map(|v| v.try_normalize().unwrap_or(Vec3::Z))
                .collect(),
            _ => vertex_normals(&positions, &triangles),
        };
        Ok(Self {
            positions,
            normals,
            triangles,
            face_material,
            vertex_material,
            materials,
            colours: Vec::new(),
            uvs: Vec::new(),
        })
    }

    /// The axis-aligned bounding box `(min, max)`.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for p in &self.positions {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        (lo, hi)
    }

    /// `world_from_model` that centres the mesh on its bounding box and scales it so its
    /// largest extent is 2 (the bench scene's normalisation): `S(2/extent) · T(−centre)`.
    pub fn fit_to_extent_2(&self) -> DMat4 {
        let (lo, hi) = self.bounds();
        let centre = ((lo + hi) * 0.5).as_dvec3();
        let extent = f64::from((hi - lo).max_element());
        let s = if extent > 0.0 && extent.is_finite() {
            2.0 / extent
        } else {
            1.0
        };
        DMat4::from_scale(DVec3::splat(s)) * DMat4::from_translation(-centre)
    }

    /// Parses an OBJ file (triangulating polygons). `load_mtl` is asked for the bytes of each
    /// `mtllib` the file names; return `None` when it cannot be read (faces then get the
    /// default material).
    pub fn from_obj(
        obj: &[u8],
        load_mtl: &mut dyn FnMut(&str) -> Option<Vec<u8>>,
    ) -> Result<Self, MeshError> {
        let options = tobj::LoadOptions {
            single_index: true,
            triangulate: true,
            ignore_points: true,
            ignore_lines: true,
        };
        obj_face_indices_in_range(obj)?;
        let loader = std::cell::RefCell::new(load_mtl);
        let mut reader = std::io::BufReader::new(obj);
        // tobj is a guest here: should it still panic on a file the checks above let through,
        // the file is refused instead of taking the program down.
        let loaded = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            tobj::load_obj_buf(&mut reader, &options, |path| {
                let name = path.to_string_lossy();
                let bytes = (loader.borrow_mut())(&name).ok_or(tobj::LoadError::OpenFileFailed)?;
                if !mtl_colours_have_three_numbers(&bytes) {
                    return Err(tobj::LoadError::MaterialParseError);
                }
                tobj::load_mtl_buf(&mut std::io::BufReader::new(bytes.as_slice()))
            })
        }))
        .map_err(|_| MeshError::parse_text("OBJ", "the OBJ reader failed on this file"))?;
        let (models, materials) =
            loaded.map_err(|e| MeshError::parse_text("OBJ", e.to_string()))?;
        let materials: Vec<Material> = materials
            .unwrap_or_default()
            .into_iter()
            .map(|m| {
                let d = Material::default();
                let v = |c: Option<[f32; 3]>, dflt: Vec3| c.map_or(dflt, Vec3::from_array);
                Material {
                    name: m.name,
                    ambient: v(m.ambient, d.ambient),
                    diffuse: v(m.diffuse, d.diffuse),
                    specular: v(m.specular, d.specular),
                    shininess: m.shininess.filter(|s| s.is_finite()).unwrap_or(d.shininess),
                    diffuse_map: m.diffuse_texture.filter(|t| !t.trim().is_empty()),
                    texture: None,
                    opacity: 1.0,
                }
            })
            .collect();
        let mut positions = Vec::new();
        let mut normals = Vec::new();
        let mut all_have_normals = true;
        let mut uvs = Vec::new();
        let mut all_have_uvs = true;
        let mut triangles = Vec::new();
        let mut face_material = Vec::new();
        for model in &models {
            let m = &model.mesh;
            if positions.len() + m.positions.len() / 3 >= u32::MAX as usize
                || triangles.len() + m.indices.len() / 3 > MAX_TRIANGLES
            {
                return Err(MeshError::TooLarge);
            }
            let base = positions.len() as u32;
            let count = m.positions.len() / 3;
            positions.extend(
                m.positions
                    .chunks_exact(3)
                    .map(|c| Vec3::new(c[0], c[1], c[2])),
            );
            if m.normals.len() == m.positions.len() {
                normals.extend(
                    m.normals
                        .chunks_exact(3)
                        .map(|c| Vec3::new(c[0], c[1], c[2])),
                );
            } else {
                all_have_normals = false;
            }
            if m.texcoords.len() == 2 * count {
                uvs.extend(m.texcoords.chunks_exact(2).map(|c| Vec2::new(c[0], c[1])));
            } else {
                all_have_uvs = false;
            }
            let mat = m
                .material_id
                .filter(|&id| id < materials.len())
                .map_or(0, |id| id as u32);
            for (f, t) in m.indices.chunks_exact(3).enumerate() {
                if let Some(&i) = t.iter().find(|&&i| i as usize >= count) {
                    return Err(MeshError::IndexOutOfRange {
                        face: triangles.len() + f,
                        index: u64::from(i),
                        count,
                    });
                }
                triangles.push([base + t[0], base + t[1], base + t[2]]);
                face_material.push(mat);
            }
        }
        let normals = (all_have_normals && !normals.is_empty()).then_some(normals);
        let mut mesh = Self::from_parts(
            positions,
            triangles,
            normals,
            Some(face_material),
            materials,
        )?;
        if all_have_uvs && uvs.len() == mesh.positions.len() && uvs.iter().all(|t| t.is_finite()) {
            mesh.uvs = uvs;
        }
        Ok(mesh)
    }

    /// Parses an OFF file: `OFF`, then `vertices faces edges`, the vertices, and faces as
    /// `k i_1 … i_k` (polygons are split into fans; colours after the indices are ignored).
    ///
    /// Every count is checked against what the text holds before it is used: the header's
    /// counts against the lines left, a face's `k` against the numbers on its line, and
    /// nothing is allocated for more elements than the text can describe.
    pub fn from_off(text: &str) -> Result<Self, MeshError> {
        let err = |line: usize, detail: Message| MeshError::Parse {
            format: "OFF",
            detail: detail.arg("line", line),
        };
        let m = Message::new;
        // Non-empty lines with their numbers, comments removed.
        let mut lines = text.lines().enumerate().filter_map(|(i, l)| {
            let toks: Vec<&str> = l
                .split('#')
                .next()
                .unwrap_or("")
                .split_whitespace()
                .collect();
            (!toks.is_empty()).then_some((i + 1, toks))
        });
        let (mut line, mut head) = lines.next().ok_or_else(|| err(1, m("render.off.empty")))?;
        if head[0] == "OFF" {
            head.remove(0);
            if head.is_empty() {
                (line, head) = lines
                    .next()
                    .ok_or_else(|| err(line, m("render.off.no_counts")))?;
            }
        } else if head[0].parse::<usize>().is_err() {
            return Err(err(line, m("render.off.no_header")));
        }
        let counts: Vec<usize> = head
            .iter()
            .take(2)
            .map(|t| t.parse::<usize>())
            .collect::<Result<_, _>>()
            .map_err(|_| err(line, m("render.off.counts_not_integers")))?;
        let [nv, nf] = counts[..] else {
            return Err(err(line, m("render.off.two_counts")));
        };
        if nf > MAX_TRIANGLES || nv >= u32::MAX as usize {
            return Err(MeshError::TooLarge);
        }
        // Each vertex and each face needs a line of its own: a header that promises more
        // than the text has lines is refused before anything is allocated for it.
        let lines_left = text.lines().count().saturating_sub(line);
        if nv.saturating_add(nf) > lines_left {
            return Err(err(
                line,
                m("render.off.promises")
                    .arg("nv", nv)
                    .arg("nf", nf)
                    .arg("left", lines_left),
            ));
        }
        let mut positions = Vec::with_capacity(nv.min(1 << 20));
        for i in 0..nv {
            let (line, toks) = lines
                .next()
                .ok_or_else(|| err(0, m("render.off.few_vertices").arg("nv", nv).arg("i", i)))?;
            if toks.len() < 3 {
                return Err(err(line, m("render.off.vertex_xyz")));
            }
            let mut c = [0f32; 3];
            for (o, t) in c.iter_mut().zip(&toks) {
                *o = t
                    .parse()
                    .map_err(|_| err(line, m("render.off.not_a_number").arg("t", *t)))?;
            }
            let p = Vec3::from_array(c);
            if !p.is_finite() {
                return Err(MeshError::NotFinite(i));
            }
            positions.push(p);
        }
        let mut triangles = Vec::new();
        for f in 0..nf {
            let (line, toks) = lines
                .next()
                .ok_or_else(|| err(0, m("render.off.few_faces").arg("nf", nf).arg("f", f)))?;
            let k: usize = toks[0]
                .parse()
                .map_err(|_| err(line, m("render.off.not_a_count").arg("t", toks[0])))?;
            // `k` is compared with the numbers on the line, never added to (it may be
            // 2^64 − 1).
            let given = toks.len() - 1;
            if k > given {
                return Err(err(
                    line,
                    m("render.off.face_count")
                        .arg("k", k.to_string())
                        .arg("given", given),
                ));
            }
            let idx: Vec<u64> = toks[1..=k]
                .iter()
                .map(|t| {
                    t.parse::<u64>()
                        .map_err(|_| err(line, m("render.off.not_an_index").arg("t", *t)))
                })
                .collect::<Result<_, _>>()?;
            if let Some(&i) = idx.iter().find(|&&i| i >= nv as u64) {
                return Err(MeshError::IndexOutOfRange {
                    face: f,
                    index: i,
                    count: nv,
                });
            }
            if triangles.len() + k.saturating_sub(2) > MAX_TRIANGLES {
                return Err(MeshError::TooLarge);
            }
            for j in 1..k.saturating_sub(1) {
                triangles.push([idx[0] as u32, idx[j] as u32, idx[j + 1] as u32]);
            }
        }
        Self::from_parts(positions, triangles, None, None, Vec::new())
    }

    /// The cube `[−1,1]³` with one normal per face (24 vertices, 12 triangles).
    pub fn cube() -> Self {
        let mut positions = Vec::with_capacity(24);
        let mut normals = Vec::with_capacity(24);
        let mut triangles = Vec::with_capacity(12);
        let mut uvs = Vec::with_capacity(24);
        for n in [Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z] {
            // u ⊥ n and v = n × u, so u × v = n: corners in (u, v) order are CCW from outside.
            let u = Vec3::new(n.y, n.z, n.x);
            let v = n.cross(u);
            let base = positions.len() as u32;
            for (s, t) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                positions.push(n + s * u + t * v);
                normals.push(n);
                uvs.push(Vec2::new(0.5 * (s + 1.0), 0.5 * (t + 1.0)));
            }
            triangles.push([base, base + 1, base + 2]);
            triangles.push([base, base + 2, base + 3]);
        }
        let mut m = Self::from_parts(positions, triangles, Some(normals), None, Vec::new())
            .unwrap_or_default();
        if m.positions.len() == uvs.len() {
            m.uvs = uvs;
        }
        m
    }

    /// The RGB colour cube: the cube `[−1,1]³` whose vertex colours are `(p + 1)/2`, so black
    /// sits at `(−1,−1,−1)` and white at `(1,1,1)`.
    pub fn rgb_cube() -> Self {
        let mut m = Self::cube();
        m.colours = m.positions.iter().map(|p| (*p + Vec3::ONE) * 0.5).collect();
        m
    }

    /// The unit sphere with `segments` slices around the y axis and `rings` stacks from pole
    /// to pole: `2·segments·(rings − 1)` triangles.
    pub fn uv_sphere(segments: u32, rings: u32) -> Result<Self, MeshError> {
        if !(3..=4096).contains(&segments) || !(2..=4096).contains(&rings) {
            return Err(MeshError::BadParameter(Message::new(
                "render.mesh.err.uv_sphere",
            )));
        }
        let mut positions = Vec::new();
        for j in 0..=rings {
            let theta = std::f32::consts::PI * j as f32 / rings as f32;
            for i in 0..=segments {
                let phi = std::f32::consts::TAU * i as f32 / segments as f32;
                positions.push(Vec3::new(
                    theta.sin() * phi.sin(),
                    theta.cos(),
                    theta.sin() * phi.cos(),
                ));
            }
        }
        let row = segments + 1;
        let mut triangles = Vec::new();
        for j in 0..rings {
            for i in 0..segments {
                let a = j * row + i;
                let b = a + row;
                if j != 0 {
                    triangles.push([a, b, a + 1]);
                }
                if j != rings - 1 {
                    triangles.push([a + 1, b, b + 1]);
                }
            }
        }
        let normals = positions.clone();
        let uvs = (0..=rings)
            .flat_map(|j| {
                (0..=segments).map(move |i| {
                    Vec2::new(i as f32 / segments as f32, 1.0 - j as f32 / rings as f32)
                })
            })
            .collect();
        let mut m = Self::from_parts(positions, triangles, Some(normals), None, Vec::new())?;
        m.uvs = uvs;
        Ok(m)
    }

    /// The unit icosphere: an icosahedron whose faces are split into four `subdivisions`
    /// times (0–7), `20·4^k` triangles.
    pub fn icosphere(subdivisions: u32) -> Result<Self, MeshError> {
        if subdivisions > 7 {
            return Err(MeshError::BadParameter(Message::new(
                "render.mesh.err.icosphere",
            )));
        }
        let t = f32::midpoint(1.0, 5f32.sqrt());
        let mut positions: Vec<Vec3> = [
            (-1.0, t, 0.0),
            (1.0, t, 0.0),
            (-1.0, -t, 0.0),
            (1.0, -t, 0.0),
            (0.0, -1.0, t),
            (0.0, 1.0, t),
            (0.0, -1.0, -t),
            (0.0, 1.0, -t),
            (t, 0.0, -1.0),
            (t, 0.0, 1.0),
            (-t, 0.0, -1.0),
            (-t, 0.0, 1.0),
        ]
        .iter()
        .map(|&(x, y, z)| Vec3::new(x, y, z).normalize())
        .collect();
        let mut triangles: Vec<[u32; 3]> = vec![
            [0, 11, 5],
            [0, 5, 1],
            [0, 1, 7],
            [0, 7, 10],
            [0, 10, 11],
            [1, 5, 9],
            [5, 11, 4],
            [11, 10, 2],
            [10, 7, 6],
            [7, 1, 8],
            [3, 9, 4],
            [3, 4, 2],
            [3, 2, 6],
            [3, 6, 8],
            [3, 8, 9],
            [4, 9, 5],
            [2, 4, 11],
            [6, 2, 10],
            [8, 6, 7],
            [9, 8, 1],
        ];
        for _ in 0..subdivisions {
            let mut cache = std::collections::HashMap::new();
            let mut mid = |a: u32, b: u32, positions: &mut Vec<Vec3>| -> u32 {
                let key = (a.min(b), a.max(b));
                *cache.entry(key).or_insert_with(|| {
                    let p = (positions[a as usize] + positions[b as usize]).normalize();
                    positions.push(p);
                    (positions.len() - 1) as u32
                })
            };
            let mut next = Vec::with_capacity(triangles.len() * 4);
            for [a, b, c] in triangles {
                let ab = mid(a, b, &mut positions);
                let bc = mid(b, c, &mut positions);
                let ca = mid(c, a, &mut positions);
                next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
            }
            triangles = next;
        }
        let normals = positions.clone();
        Self::from_parts(positions, triangles, Some(normals), None, Vec::new())
    }

    /// A torus around the y axis with tube centre radius `major` and tube radius `minor`:
    /// `2·major_segments·minor_segments` triangles.
    pub fn torus(
        major: f32,
        minor: f32,
        major_segments: u32,
        minor_segments: u32,
    ) -> Result<Self, MeshError> {
        let ok = major.is_finite()
            && minor.is_finite()
            && minor > 0.0
            && major > minor
            && (3..=4096).contains(&major_segments)
            && (3..=4096).contains(&minor_segments);
        if !ok {
            return Err(MeshError::BadParameter(Message::new(
                "render.mesh.err.torus",
            )));
        }
        let mut positions = Vec::new();
        let mut normals = Vec::new();
        for i in 0..=major_segments {
            let u = std::f32::consts::TAU * i as f32 / major_segments as f32;
            let centre = Vec3::new(u.cos(), 0.0, -u.sin()) * major;
            for j in 0..=minor_segments {
                let v = std::f32::consts::TAU * j as f32 / minor_segments as f32;
                let n = Vec3::new(v.cos() * u.cos(), v.sin(), -v.cos() * u.sin());
                positions.push(centre + n * minor);
                normals.push(n);
            }
        }
        let row = minor_segments + 1;
        let mut triangles = Vec::new();
        for i in 0..major_segments {
            for j in 0..minor_segments {
                let a = i * row + j;
                let b = a + row;
                triangles.push([a, b, b + 1]);
                triangles.push([a, b + 1, a + 1]);
            }
        }
        let uvs = (0..=major_segments)
            .flat_map(|i| {
                (0..=minor_segments).map(move |j| {
                    Vec2::new(
                        i as f32 / major_segments as f32,
                        j as f32 / minor_segments as f32,
                    )
                })
            })
            .collect();
        let mut m = Self::from_parts(positions, triangles, Some(normals), None, Vec::new())?;
        m.uvs = uvs;
        Ok(m)
    }

    /// The square `[−1,1]²` in the plane z = 0, facing +z, split into `n × n` cells of two
    /// triangles each.
    pub fn plane(n: u32) -> Result<Self, MeshError> {
        if !(1..=4096).contains(&n) {
            return Err(MeshError::BadParameter(Message::new(
                "render.mesh.err.plane",
            )));
        }
        let mut positions = Vec::new();
        for j in 0..=n {
            for i in 0..=n {
                positions.push(Vec3::new(
                    -1.0 + 2.0 * i as f32 / n as f32,
                    -1.0 + 2.0 * j as f32 / n as f32,
                    0.0,
                ));
            }
        }
        let row = n + 1;
        let mut triangles = Vec::new();
        for j in 0..n {
            for i in 0..n {
                let a = j * row + i;
                triangles.push([a, a + 1, a + row + 1]);
                triangles.push([a, a + row + 1, a + row]);
            }
        }
        let normals = vec![Vec3::Z; positions.len()];
        let uvs = positions
            .iter()
            .map(|p| Vec2::new(0.5 * (p.x + 1.0), 0.5 * (p.y + 1.0)))
            .collect();
        let mut m = Self::from_parts(positions, triangles, Some(normals), None, Vec::new())?;
        m.uvs = uvs;
        Ok(m)
    }

    /// The built-in mesh of the bench: a UV sphere of 256 × 148, 75 264 triangles.
    pub fn bench_default() -> Self {
        Self::uv_sphere(256, 148).unwrap_or_else(|_| Self::cube())
    }
}

/// Refuses an OBJ face whose vertex, texture or normal index lies outside the elements the
/// file declares (`tobj` 4.0 computes offsets from an index without checking, which overflows
/// for a huge one). Negative indices count back from the end; the check allows the whole file.
fn obj_face_indices_in_range(obj: &[u8]) -> Result<(), MeshError> {
    let text = String::from_utf8_lossy(obj);
    let mut counts = [0_u64; 3];
    for line in text.lines() {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => counts[0] += 1,
            Some("vt") => counts[1] += 1,
            Some("vn") => counts[2] += 1,
            _ => {}
        }
    }
    for (n, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        if words.next() != Some("f") {
            continue;
        }
        for word in words {
            for (kind, part) in word.split('/').enumerate().take(3) {
                if part.is_empty() {
                    continue;
                }
                let Ok(i) = part.parse::<i64>() else {
                    continue; // not a number: tobj reports it
                };
                if i == 0 || i.unsigned_abs() > counts[kind] {
                    let what = ["vertex", "texture coordinate", "normal"][kind];
                    return Err(MeshError::parse_text(
                        "OBJ",
                        format!(
                            "line {}: the face names {what} {i}, but the file has {}",
                            n + 1,
                            counts[kind]
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Whether every colour line of an MTL file (`Ka`, `Kd`, `Ks`, `Ke`) has at least three
/// values: `tobj` 4.0 panics on fewer (`parse_float3` unwraps), so such a file is refused
/// before it gets there.
fn mtl_colours_have_three_numbers(mtl: &[u8]) -> bool {
    mtl.split(|&b| b == b'\n').all(|line| {
        let line = String::from_utf8_lossy(line);
        let mut words = line.split_whitespace();
        !matches!(words.next(), Some("Ka" | "Kd" | "Ks" | "Ke")) || words.count() >= 3
    })
}

/// Vertex normals as the normalised sum of the unit normals of the adjacent faces;
/// degenerate faces add nothing, a vertex without any usable face gets `+z`.
pub fn vertex_normals(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<Vec3> {
    let mut sum = vec![Vec3::ZERO; positions.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| positions[i as usize]);
        if let Some(n) = face_normal(a, b, c) {
            for &i in t {
                sum[i as usize] += n;
            }
        }
    }
    sum.into_iter()
        .map(|s| s.try_normalize().unwrap_or(Vec3::Z))
        .collect()
}

#[cfg(test)]
mod tests {

    #[test]
    fn face_indices_beyond_the_file_are_refused_before_tobj() {
        let mut none = |_: &str| None;
        // tobj 4.0.5 overflowed computing `vt * 2 + 1` for this index.
        let obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/9223372036854775807 3/1\n";
        let e = Mesh::from_obj(obj, &mut none).expect_err("refused");
        let text = e.to_string();
        assert!(
            text.contains("line 5") && text.contains("texture coordinate"),
            "{text}"
        );
        let e = Mesh::from_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", &mut none)
            .expect_err("refused");
        assert!(
            e.to_string().contains("vertex 4, but the file has 3"),
            "{e}"
        );
        // Negative (relative) indices within the file are fine.
        let m = Mesh::from_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n", &mut none)
            .expect("relative indices");
        assert_eq!(m.triangles.len(), 1);
    }
    use super::*;

    fn outward(mesh: &Mesh, centre_of: impl Fn(Vec3) -> Vec3) {
        for t in &mesh.triangles {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            let n = face_normal(a, b, c).expect("no degenerate face");
            let g = (a + b + c) / 3.0;
            assert!(n.dot(g - centre_of(g)) > 0.0, "inward face {t:?}");
        }
    }

    #[test]
    fn procedural_faces_point_outwards() {
        outward(&Mesh::cube(), |_| Vec3::ZERO);
        let s = Mesh::uv_sphere(16, 9).unwrap();
        assert_eq!(s.triangles.len(), 2 * 16 * 8);
        outward(&s, |_| Vec3::ZERO);
        let ico = Mesh::icosphere(2).unwrap();
        assert_eq!(ico.triangles.len(), 320);
        assert_eq!(ico.positions.len(), 162);
        outward(&ico, |_| Vec3::ZERO);
        let torus = Mesh::torus(1.0, 0.25, 24, 12).unwrap();
        outward(&torus, |g| Vec3::new(g.x, 0.0, g.z).normalize());
        let plane = Mesh::plane(3).unwrap();
        for t in &plane.triangles {
            let [a, b, c] = t.map(|i| plane.positions[i as usize]);
            assert!(face_normal(a, b, c).unwrap().abs_diff_eq(Vec3::Z, 1e-6));
        }
        assert_eq!(Mesh::bench_default().triangles.len(), 75_264);
    }

    #[test]
    fn vertex_normal_is_normalised_sum_of_face_normals() {
        // A corner of a cube: three faces meet at the origin; the normal is −(1,1,1)/√3.
        let p = vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
        let t = vec![[0, 2, 1], [0, 3, 2], [0, 1, 3]];
        let m = Mesh::from_parts(p, t, None, None, Vec::new()).unwrap();
        assert!(m.normals[0].abs_diff_eq(-Vec3::ONE.normalize(), 1e-6));
        // A degenerate face contributes nothing.
        let m = Mesh::from_parts(
            vec![Vec3::ZERO, Vec3::X, Vec3::X * 2.0],
            vec![[0, 1, 2]],
            None,
            None,
            Vec::new(),
        )
        .unwrap();
        assert_eq!(m.normals[0], Vec3::Z);
    }

    #[test]
    fn off_parses_and_checks() {
        let off = "OFF\n# a square\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 255 0 0\n";
        let m = Mesh::from_off(off).unwrap();
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert!(m.normals[0].abs_diff_eq(Vec3::Z, 1e-6));
        let bad = "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 7\n";
        assert_eq!(
            Mesh::from_off(bad),
            Err(MeshError::IndexOutOfRange {
                face: 0,
                index: 7,
                count: 3
            })
        );
        let nan = "OFF\n3 1 0\n0 0 0\nnan 0 0\n1 1 0\n3 0 1 2\n";
        assert_eq!(Mesh::from_off(nan), Err(MeshError::NotFinite(1)));
        assert!(matches!(
            Mesh::from_off("OFF\n3 x 0\n"),
            Err(MeshError::Parse { .. })
        ));
        assert!(Mesh::from_off("").is_err());
    }

    #[test]
    fn obj_with_mtl() {
        let obj = b"mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nusemtl red\nf 1 2 3\nusemtl blue\nf 1 3 4\n";
        let mtl = b"newmtl red\nKd 1 0 0\nNs 10\nnewmtl blue\nKd 0 0 1\n".to_vec();
        let mut asked = Vec::new();
        let m = Mesh::from_obj(obj, &mut |name: &str| {
            asked.push(name.to_string());
            Some(mtl.clone())
        })
        .unwrap();
        assert_eq!(asked, vec!["m.mtl".to_string()]);
        assert_eq!(m.triangles.len(), 2);
        let kd: Vec<Vec3> = m
            .face_material
            .iter()
            .map(|&i| m.materials[i as usize].diffuse)
            .collect();
        assert_eq!(kd, vec![Vec3::X, Vec3::Z]);
        assert!((m.materials[m.face_material[0] as usize].shininess - 10.0).abs() < 1e-6);
        // Without the MTL, faces fall back to the default material.
        let m = Mesh::from_obj(obj, &mut |_| None).unwrap();
        assert_eq!(
            m.materials[m.face_material[0] as usize],
            Material::default()
        );
        assert!(Mesh::from_obj(b"v 0 0 0\nf 1 2 3\n", &mut |_| None).is_err());
        assert_eq!(
            Mesh::from_obj(b"v 0 0 0\n", &mut |_| None),
            Err(MeshError::Empty)
        );
    }

    #[test]
    fn short_mtl_colours_fall_back_to_the_default_material() {
        // tobj 4.0 would panic on `Kd 1`.
        let obj = b"mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
        for mtl in [
            "newmtl red\nKd 1\n",
            "newmtl red\nKs\n",
            "newmtl red\n  Ka 1 2\r\n",
        ] {
            let m = Mesh::from_obj(obj, &mut |_| Some(mtl.as_bytes().to_vec())).unwrap();
            assert_eq!(m.materials, vec![Material::default()], "{mtl:?}");
        }
        assert!(mtl_colours_have_three_numbers(b"Kd 1 0 0\nNs 3\nKdx 1"));
        assert!(!mtl_colours_have_three_numbers(b"Kd 1 0 0\nKe 1 0"));
    }

    #[test]
    fn fit_centres_and_scales() {
        let m = Mesh::from_parts(
            vec![
                Vec3::new(1.0, 1.0, 1.0),
                Vec3::new(5.0, 2.0, 1.0),
                Vec3::new(1.0, 3.0, 2.0),
            ],
            vec![[0, 1, 2]],
            None,
            None,
            Vec::new(),
        )
        .unwrap();
        let f = m.fit_to_extent_2();
        let lo = f.transform_point3(DVec3::new(1.0, 1.0, 1.0));
        let hi = f.transform_point3(DVec3::new(5.0, 3.0, 2.0));
        assert!(lo.abs_diff_eq(DVec3::new(-1.0, -0.5, -0.25), 1e-12));
        assert!(hi.abs_diff_eq(DVec3::new(1.0, 0.5, 0.25), 1e-12));
    }
}
