//! The 3D software renderer: the course's pipeline from model coordinates to pixels.
//!
//! - [`transform`]: translation, scaling, rotations, the normal matrix, `T_V`, `T_O`, `T_P` and
//!   OpenGL's glOrtho / glFrustum / gluPerspective.
//! - [`scene`]: a scene graph (DAG) walked with a matrix stack.
//! - [`mesh`]: OBJ + MTL, OFF and procedural meshes (the colour solids are in
//!   [`crate::colour::solids`]).
//! - [`teapot`]: Newell's teapot, 32 bicubic Bézier patches tessellated into a mesh.
//! - [`pipeline`]: the renderer, [`Renderer::render`] reads as the sequence of its stages, each
//!   in its own module: `workers` (the threads), `camera`, `light` (lights, the scalar lighting
//!   and the batch kernel), `vertex` (the vertex stage), `clip` (homogeneous clipping), `setup`
//!   (divide, viewport, culling, edge functions, attribute planes, binning), `raster`
//!   (rasterisation, z-buffer), `shade` (the fragment stage) and `framebuffer`.
//! - [`trace`]: one vertex through every space; one pixel through every test.
//! - [`overlay`]: wireframe, near-plane cuts and the view volume, for panels to draw.
//! - [`multipass`]: billboards, the mirror reflection, accumulation antialiasing and motion
//!   blur with ping-pong buffers, built from several frames; `forward` draws transparent
//!   items and the passes of the stencil mirror fragment by fragment with OpenGL's switches.
//!
//! The small entry point for panels is [`render_mesh`]: a mesh, a model matrix, a light and a
//! camera give an RGBA8 [`Framebuffer`].

pub mod bench;
mod camera;
mod clip;
mod forward;
mod framebuffer;
mod light;
pub mod mesh;
pub mod multipass;
mod order;
pub mod overlay;
pub mod pipeline;
mod raster;
pub mod scene;
mod setup;
mod shade;
pub mod teapot;
pub mod texturing;
pub mod trace;
pub mod transform;
mod vertex;
mod workers;

/// The colour solids, under their old path (they live in [`crate::colour::solids`]).
pub use crate::colour::solids;
pub use mesh::{Material, Mesh, MeshError};
pub use pipeline::{
    Camera, DrawItem, DrawState, Frame, FrameStats, Framebuffer, Light, LightKind, Projection,
    Reflection, RenderError, RenderSettings, Renderer, Scene, Shading, SwapChain, Texturing,
    TransparentOrder, Workers, blend_rgba8, lighting_kernel, render_mesh,
};

use crate::i18n::{Entry, e};

/// Texts of the renderer's traces.
pub(crate) const MESSAGES: &[Entry] = &[
    // Errors (the English text is the `Display` text).
    e(
        "render.mesh.err.parse",
        "{format}: {@detail}",
        "{format}: {@detail}",
    ),
    e("render.mesh.err.text", "{text}", "{text}"),
    e(
        "render.mesh.err.index",
        "face {face} names vertex {index}, but the mesh has {count} vertices",
        "Fläche {face} nennt Ecke {index}, aber das Netz hat {count} Ecken",
    ),
    e(
        "render.mesh.err.not_finite",
        "vertex {i} has a coordinate that is NaN or infinite",
        "Ecke {i} hat eine Koordinate, die NaN oder unendlich ist",
    ),
    e(
        "render.mesh.err.empty",
        "the mesh has no triangles",
        "das Netz hat keine Dreiecke",
    ),
    e(
        "render.mesh.err.too_large",
        "the mesh is too large (at most {max} triangles)",
        "das Netz ist zu groß (höchstens {max} Dreiecke)",
    ),
    e(
        "render.mesh.err.uv_sphere",
        "a UV sphere needs 3–4096 segments and 2–4096 rings",
        "eine UV-Kugel braucht 3–4096 Segmente und 2–4096 Ringe",
    ),
    e(
        "render.mesh.err.icosphere",
        "an icosphere takes 0–7 subdivisions",
        "eine Ikosaederkugel nimmt 0–7 Unterteilungen",
    ),
    e(
        "render.mesh.err.torus",
        "a torus needs 0 < minor < major and 3–4096 segments each way",
        "ein Torus braucht 0 < minor < major und 3–4096 Segmente in jeder Richtung",
    ),
    e(
        "render.mesh.err.plane",
        "a plane takes 1–4096 cells per side",
        "eine Ebene nimmt 1–4096 Zellen je Seite",
    ),
    e(
        "render.mesh.err.teapot",
        "a Bézier patch mesh takes 1–{max} subdivisions (got {n})",
        "ein Netz aus Bézier-Flächen nimmt 1–{max} Unterteilungen (angegeben: {n})",
    ),
    e(
        "render.mesh.err.cone",
        "a colour cone takes 6–720 segments",
        "ein Farbkegel nimmt 6–720 Segmente",
    ),
    e(
        "render.mesh.err.cut_hue",
        "the hue of the cut must be a finite number",
        "der Farbton des Schnitts muss eine endliche Zahl sein",
    ),
    e(
        "render.mesh.err.cut_corner",
        "the corner of the cut must be finite",
        "die Ecke des Schnitts muss endlich sein",
    ),
    e(
        "render.off.empty",
        "line {line}: the file is empty",
        "Zeile {line}: die Datei ist leer",
    ),
    e(
        "render.off.no_counts",
        "line {line}: missing the counts",
        "Zeile {line}: die Anzahlen fehlen",
    ),
    e(
        "render.off.no_header",
        "line {line}: expected the header OFF",
        "Zeile {line}: erwartet wurde die Kopfzeile OFF",
    ),
    e(
        "render.off.counts_not_integers",
        "line {line}: the counts must be whole numbers",
        "Zeile {line}: die Anzahlen müssen ganze Zahlen sein",
    ),
    e(
        "render.off.two_counts",
        "line {line}: expected the vertex and face counts",
        "Zeile {line}: erwartet wurden die Anzahl der Ecken und der Flächen",
    ),
    e(
        "render.off.promises",
        "line {line}: the header promises {nv} vertices and {nf} faces, more than the {left} lines after it",
        "Zeile {line}: die Kopfzeile verspricht {nv} Ecken und {nf} Flächen, mehr als die {left} Zeilen danach",
    ),
    e(
        "render.off.few_vertices",
        "line {line}: expected {nv} vertices, found {i}",
        "Zeile {line}: erwartet wurden {nv} Ecken, gefunden {i}",
    ),
    e(
        "render.off.vertex_xyz",
        "line {line}: a vertex needs x y z",
        "Zeile {line}: eine Ecke braucht x y z",
    ),
    e(
        "render.off.not_a_number",
        "line {line}: '{t}' is not a number",
        "Zeile {line}: '{t}' ist keine Zahl",
    ),
    e(
        "render.off.few_faces",
        "line {line}: expected {nf} faces, found {f}",
        "Zeile {line}: erwartet wurden {nf} Flächen, gefunden {f}",
    ),
    e(
        "render.off.not_a_count",
        "line {line}: '{t}' is not a vertex count",
        "Zeile {line}: '{t}' ist keine Eckenanzahl",
    ),
    e(
        "render.off.face_count",
        "line {line}: the face says {k} vertices, but its line has {given} indices",
        "Zeile {line}: die Fläche nennt {k} Ecken, ihre Zeile hat aber {given} Indizes",
    ),
    e(
        "render.off.not_an_index",
        "line {line}: index '{t}' is not a vertex number",
        "Zeile {line}: der Index '{t}' ist keine Eckennummer",
    ),
    e(
        "render.err.not_finite",
        "{@what} must be a finite number",
        "{@what} muss eine endliche Zahl sein",
    ),
    e(
        "render.err.zero_axis",
        "the rotation axis must not be the zero vector",
        "die Drehachse darf nicht der Nullvektor sein",
    ),
    e(
        "render.err.singular",
        "the matrix is singular (determinant 0), so it has no inverse",
        "die Matrix ist singulär (Determinante 0) und hat daher keine Inverse",
    ),
    e(
        "render.err.eye_is_target",
        "eye and target must differ",
        "Beobachterpunkt und Zielpunkt müssen verschieden sein",
    ),
    e(
        "render.err.up_parallel",
        "the up vector must not be zero or parallel to the viewing direction",
        "der Up-Vektor darf weder null noch parallel zur Blickrichtung sein",
    ),
    e(
        "render.err.axes",
        "the camera axes v_x, v_y, v_z must be orthonormal",
        "die Kameraachsen v_x, v_y, v_z müssen orthonormal sein",
    ),
    e(
        "render.err.near_not_positive",
        "near must be greater than 0 (got {near})",
        "near muss größer als 0 sein (angegeben: {near})",
    ),
    e(
        "render.err.near_far",
        "near ({near}) must be less than far ({far})",
        "near ({near}) muss kleiner als far ({far}) sein",
    ),
    e(
        "render.err.empty_volume",
        "the {@what} of the view volume must be greater than 0",
        "{@what} des Sichtbereichs muss größer als 0 sein",
    ),
    e(
        "render.err.fov",
        "the vertical field of view must lie strictly between 0° and 180° (got {fov}°)",
        "der vertikale Öffnungswinkel muss echt zwischen 0° und 180° liegen (angegeben: {fov}°)",
    ),
    e("render.what.matrix", "the matrix", "die Matrix"),
    e("render.what.near", "near", "near"),
    e("render.what.far", "far", "far"),
    e("render.what.angle", "the angle", "der Winkel"),
    e(
        "render.what.camera_axis",
        "a camera axis",
        "eine Kameraachse",
    ),
    e("render.what.eye", "the eye", "der Beobachterpunkt"),
    e("render.what.target", "the target", "der Zielpunkt"),
    e("render.what.up", "the up vector", "der Up-Vektor"),
    e(
        "render.what.rotation_axis",
        "the rotation axis",
        "die Drehachse",
    ),
    e("render.what.point", "the point", "der Punkt"),
    e("render.what.width", "width", "die Breite"),
    e("render.what.height", "height", "die Höhe"),
    e("render.what.jitter", "the jitter", "der Jitter-Versatz"),
    e("render.what.depth", "depth", "die Tiefe"),
    e("render.what.aspect", "aspect ratio", "das Seitenverhältnis"),
    e("render.err.camera", "camera: {@inner}", "Kamera: {@inner}"),
    e(
        "render.err.empty_viewport",
        "the viewport must not be empty (got {width}×{height})",
        "der Viewport darf nicht leer sein (angegeben: {width}×{height})",
    ),
    e(
        "render.err.viewport_too_large",
        "the viewport may be at most {max}×{max} (got {width}×{height})",
        "der Viewport darf höchstens {max}×{max} groß sein (angegeben: {width}×{height})",
    ),
    e(
        "render.err.no_such_mesh",
        "draw item {item} names mesh {mesh}, but the scene has {count} meshes",
        "Zeichenobjekt {item} nennt Netz {mesh}, aber die Szene hat {count} Netze",
    ),
    e(
        "render.err.model_not_finite",
        "draw item {item}: the model matrix has a NaN or infinite entry",
        "Zeichenobjekt {item}: die Modellmatrix hat einen Eintrag NaN oder unendlich",
    ),
    e(
        "render.err.model_singular",
        "draw item {item}: the model matrix is singular, so normals cannot be transformed",
        "Zeichenobjekt {item}: die Modellmatrix ist singulär, Normalen lassen sich nicht transformieren",
    ),
    e(
        "render.err.scene_too_large",
        "the scene is too large (at most {items} items and {triangles} triangles)",
        "die Szene ist zu groß (höchstens {items} Objekte und {triangles} Dreiecke)",
    ),
    e(
        "render.err.bad_light",
        "light {i} has a value that is NaN or infinite",
        "Lichtquelle {i} hat einen Wert NaN oder unendlich",
    ),
    e(
        "render.err.out_of_memory",
        "not enough memory for the framebuffer ({bytes} bytes)",
        "nicht genug Speicher für den Framebuffer ({bytes} Bytes)",
    ),
    e(
        "render.err.pixel_outside",
        "pixel ({x}, {y}) lies outside the {width}×{height} viewport",
        "Pixel ({x}, {y}) liegt außerhalb des Viewports {width}×{height}",
    ),
    e(
        "render.scene.err.no_such_node",
        "node {node} does not exist",
        "Knoten {node} gibt es nicht",
    ),
    e(
        "render.scene.err.no_such_mesh",
        "node '{node}' names mesh {mesh}, which does not exist",
        "Knoten '{node}' nennt Netz {mesh}, das es nicht gibt",
    ),
    e(
        "render.scene.err.cycle",
        "the graph has a cycle through node '{node}'; a scene graph must be acyclic",
        "der Graph hat einen Zyklus durch Knoten '{node}'; ein Szenengraph muss azyklisch sein",
    ),
    e(
        "render.scene.err.too_large",
        "the graph is too large (at most {depth} levels and {paths} drawn paths)",
        "der Graph ist zu groß (höchstens {depth} Ebenen und {paths} gezeichnete Pfade)",
    ),
    e(
        "render.scene.err.not_finite",
        "node '{node}' has a matrix with a NaN or infinite entry",
        "Knoten '{node}' hat eine Matrix mit einem Eintrag NaN oder unendlich",
    ),
    e(
        "render.scene.err.unknown_preset",
        "unknown scene '{name}' (known: {known})",
        "unbekannte Szene '{name}' (bekannt: {known})",
    ),
    e("render.title", "3D pipeline", "3D-Pipeline"),
    // Scene graph.
    e(
        "render.scene.title",
        "Scene graph with matrix stack",
        "Szenengraph mit Matrix-Stack",
    ),
    e(
        "render.scene.table",
        "Stack operations",
        "Stack-Operationen",
    ),
    e(
        "render.scene.ctm",
        "CTM",
        "CTM (aktuelle Transformationsmatrix)",
    ),
    e("render.scene.col.op", "operation", "Operation"),
    e("render.scene.col.node", "node", "Knoten"),
    e("render.scene.col.depth", "stack depth", "Stack-Tiefe"),
    e(
        "render.scene.code.0",
        "enter node: push(CTM)",
        "Knoten betreten: push(CTM)",
    ),
    e(
        "render.scene.code.1",
        "transform node: CTM ← CTM · M (from the right: local coordinates)",
        "Transformationsknoten: CTM ← CTM · M (von rechts: lokale Koordinaten)",
    ),
    e(
        "render.scene.code.2",
        "geometry leaf: draw the primitive with world_from_model = CTM",
        "Geometrieblatt: Primitiv mit CTM als Modell-zu-Welt-Matrix zeichnen",
    ),
    e(
        "render.scene.code.3",
        "leave node: pop()",
        "Knoten verlassen: pop()",
    ),
    e(
        "render.scene.code.4",
        "every root-to-leaf path is one drawn primitive",
        "jeder Pfad von der Wurzel zu einem Blatt ist ein gezeichnetes Primitiv",
    ),
    e(
        "render.scene.msg.push",
        "Enter '{node}': push a copy of the CTM (depth {depth}).",
        "Betrete „{node}“: Kopie der CTM auf den Stack legen (Tiefe {depth}).",
    ),
    e(
        "render.scene.msg.multiply",
        "'{node}': CTM ← CTM · M.",
        "„{node}“: CTM ← CTM · M.",
    ),
    e(
        "render.scene.msg.draw",
        "'{node}': draw mesh {mesh} with the CTM.",
        "„{node}“: Netz {mesh} mit der CTM zeichnen.",
    ),
    e(
        "render.scene.msg.pop",
        "Leave '{node}': pop (depth {depth}).",
        "Verlasse „{node}“: pop (Tiefe {depth}).",
    ),
    e(
        "render.scene.msg.done",
        "{paths} root-to-leaf paths, one drawn primitive each.",
        "{paths} Pfade von der Wurzel zu einem Blatt, je ein gezeichnetes Primitiv.",
    ),
    // Vertex trace.
    e(
        "render.vertex.title",
        "A vertex through the pipeline",
        "Ein Eckpunkt durch die Pipeline",
    ),
    e(
        "render.vertex.table",
        "Coordinates in each space",
        "Koordinaten in jedem Raum",
    ),
    e("render.vertex.col.space", "space", "Raum"),
    e(
        "render.vertex.m.world",
        "world_from_model (M)",
        "Modell → Welt (M)",
    ),
    e(
        "render.vertex.m.view",
        "view_from_world T_V = [Aᵀ | −AᵀV]",
        "Welt → Beobachter T_V = [Aᵀ | −AᵀV]",
    ),
    e(
        "render.vertex.m.clip",
        "clip_from_view (T_P or T_O)",
        "Beobachter → Clip (T_P oder T_O)",
    ),
    e(
        "render.vertex.m.raster",
        "raster_from_ndc (window to viewport)",
        "NDC → Raster (Window-to-Viewport-Mapping)",
    ),
    e(
        "render.vertex.code.0",
        "p_MC = (x, y, z, 1)",
        "p_MC = (x, y, z, 1)",
    ),
    e("render.vertex.code.1", "p_WC ← M · p_MC", "p_WC ← M · p_MC"),
    e(
        "render.vertex.code.2",
        "p_VC ← T_V · p_WC",
        "p_VC ← T_V · p_WC",
    ),
    e(
        "render.vertex.code.3",
        "p_clip ← T_P · p_VC (or T_O)",
        "p_clip ← T_P · p_VC (oder T_O)",
    ),
    e(
        "render.vertex.code.4",
        "inside if w±x, w±y, w±z ≥ 0; p_NDC ← p_clip / w",
        "innen, wenn w±x, w±y, w±z ≥ 0; p_NDC ← p_clip / w",
    ),
    e(
        "render.vertex.code.5",
        "p_RC ← window-to-viewport(p_NDC), depth (z+1)/2",
        "p_RC ← Window-to-Viewport(p_NDC), Tiefe (z+1)/2",
    ),
    e(
        "render.vertex.msg.model",
        "Model coordinates (MC): p = {p}, w = 1 for a point.",
        "Modellkoordinaten (MC): p = {p}, w = 1 für einen Punkt.",
    ),
    e(
        "render.vertex.msg.world",
        "World coordinates (WC): p_WC = M · p_MC = {p}.",
        "Weltkoordinaten (WC): p_WC = M · p_MC = {p}.",
    ),
    e(
        "render.vertex.msg.view",
        "Viewing transform with V = {eye}, v_x = {vx}, v_y = {vy}, v_z = {vz} (the viewer looks along −v_z): p_VC = {p}.",
        "Viewing-Transformation mit V = {eye}, v_x = {vx}, v_y = {vy}, v_z = {vz} (Blick entlang −v_z): Beobachterkoordinaten p_VC = {p}.",
    ),
    e(
        "render.vertex.msg.clip_persp",
        "Perspective T_P: clip coordinates p_clip = {p} (w = −z_VC/n).",
        "Perspektive T_P: Clipkoordinaten p_clip = {p} (w = −z_VC/n).",
    ),
    e(
        "render.vertex.msg.clip_ortho",
        "Orthographic T_O: clip coordinates p_clip = {p} (w = 1).",
        "Orthographische Projektion T_O: Clipkoordinaten p_clip = {p} (w = 1).",
    ),
    e(
        "render.vertex.msg.inside",
        "All six tests w±x, w±y, w±z ≥ 0: the vertex lies in the view volume.",
        "Alle sechs Tests w±x, w±y, w±z ≥ 0: der Eckpunkt liegt im Sichtbereich.",
    ),
    e(
        "render.vertex.msg.outside",
        "Outside the view volume: negative for {planes}; a triangle with this vertex is clipped.",
        "Außerhalb des Sichtbereichs: negativ für {planes}; ein Dreieck mit diesem Eckpunkt wird geclippt.",
    ),
    e(
        "render.vertex.msg.ndc",
        "Divide by w = {w}: normalised device coordinates p_NDC = {p}.",
        "Division durch w = {w}: normierte Gerätekoordinaten p_NDC = {p}.",
    ),
    e(
        "render.vertex.msg.ndc_behind",
        "w = {w} < 0: the point lies behind the eye; dividing gives {p}, mirrored through the centre, which is why clipping comes before the divide.",
        "w = {w} < 0: der Punkt liegt hinter dem Auge; die Division ergibt {p}, am Zentrum gespiegelt – deshalb wird vor der Division geclippt.",
    ),
    e(
        "render.vertex.msg.w_zero",
        "w = 0: the point lies in the eye's plane and has no image; clipping removes it.",
        "w = 0: der Punkt liegt in der Ebene des Auges und hat kein Bild; Clipping entfernt ihn.",
    ),
    e(
        "render.vertex.msg.raster",
        "Window to viewport for {w}×{h} pixels (y down, depth (z+1)/2): p_RC = {p}.",
        "Window-to-Viewport-Mapping auf {w}×{h} Pixel (y nach unten, Tiefe (z+1)/2): Rasterkoordinaten p_RC = {p}.",
    ),
    // Pixel trace.
    e(
        "render.pixel.title",
        "A pixel through rasterisation and the z-buffer",
        "Ein Pixel durch Rasterung und z-Buffer",
    ),
    e(
        "render.pixel.table",
        "Fragments at the pixel",
        "Fragmente am Pixel",
    ),
    e("render.pixel.col.face", "triangle", "Dreieck"),
    e(
        "render.pixel.col.zbuf",
        "z-buffer before",
        "z-Buffer vorher",
    ),
    e("render.pixel.col.passed", "kept", "behalten"),
    e(
        "render.pixel.code.0",
        "clear: depth ← 1.0, colour ← background",
        "Löschen: Tiefe ← 1.0, Farbe ← Hintergrund",
    ),
    e(
        "render.pixel.code.1",
        "for each triangle: is the centre (x+½, y+½) inside all three edges (top-left rule)?",
        "für jedes Dreieck: liegt das Zentrum (x+½, y+½) innerhalb aller drei Kanten (Top-left-Regel)?",
    ),
    e(
        "render.pixel.code.2",
        "z ← Σ λ_i z_i;  if z < depth (GL_LESS): depth ← z, keep the fragment",
        "z ← Σ λ_i z_i;  falls z < Tiefe (GL_LESS): Tiefe ← z, Fragment behalten",
    ),
    e(
        "render.pixel.code.3",
        "shade the kept fragment (perspective-correct interpolation, lighting)",
        "das behaltene Fragment schattieren (perspektivisch korrekte Interpolation, Beleuchtung)",
    ),
    e(
        "render.pixel.code.4",
        "write the colour into the framebuffer",
        "Farbe in den Framebuffer schreiben",
    ),
    e(
        "render.pixel.msg.clear",
        "Pixel ({x}, {y}), sampled at its centre ({cx}, {cy}); the z-buffer starts at 1.0.",
        "Pixel ({x}, {y}), abgetastet in seinem Zentrum ({cx}, {cy}); der z-Buffer beginnt bei 1.0.",
    ),
    e(
        "render.pixel.msg.pass",
        "Triangle {face} covers the centre: z = {z} < {zbuf}, so it passes and the z-buffer becomes {z}.",
        "Dreieck {face} überdeckt das Zentrum: z = {z} < {zbuf}, also besteht es den Test und der z-Buffer wird {z}.",
    ),
    e(
        "render.pixel.msg.fail",
        "Triangle {face} covers the centre: z = {z} ≥ {zbuf}, hidden; the fragment is discarded.",
        "Dreieck {face} überdeckt das Zentrum: z = {z} ≥ {zbuf}, verdeckt; das Fragment wird verworfen.",
    ),
    e(
        "render.pixel.msg.no_test",
        "Triangle {face} covers the centre (z = {z}); the depth test is off, so it overwrites the pixel.",
        "Dreieck {face} überdeckt das Zentrum (z = {z}); der Tiefentest ist aus, es überschreibt das Pixel.",
    ),
    e(
        "render.pixel.msg.interp",
        "Perspective-correct interpolation (S/w and 1/w are affine on screen) gives the position P and the normal n.",
        "Perspektivisch korrekte Interpolation (S/w und 1/w sind auf dem Bildschirm affin) ergibt die Position P und die Normale n.",
    ),
    e(
        "render.pixel.msg.interp_ortho",
        "Orthographic projection: every vertex has w = 1, so the screen barycentrics interpolate affinely, and the position P and the normal n come out of them directly.",
        "Orthographische Projektion: jeder Eckpunkt hat w = 1, die Bildschirm-Baryzentrischen interpolieren also affin und ergeben direkt die Position P und die Normale n.",
    ),
    e(
        "render.pixel.msg.light",
        "Light {i}: n̂·l̂ = {ndl}, specular dot = {sd}; I = I_a + I_d + I_s.",
        "Licht {i}: n̂·l̂ = {ndl}, spekulares Skalarprodukt = {sd}; I = I_a + I_d + I_s.",
    ),
    e(
        "render.pixel.msg.tex",
        "Texture: (s, t) = (s/w, t/w)/(1/w) = ({s}, {t}) perspective-correct; λ = log₂ ρ = {lambda}, mip levels {lo} and {hi} (weight {w}); I = I_B * I_T.",
        "Textur: (s, t) = (s/w, t/w)/(1/w) = ({s}, {t}) perspektivisch korrekt; λ = log₂ ρ = {lambda}, Mip-Stufen {lo} und {hi} (Gewicht {w}); I = I_B * I_T.",
    ),
    e(
        "render.pixel.msg.tex_affine",
        "Texture: (s, t) = ({s}, {t}) interpolated affinely on the screen (wrong under perspective); λ = {lambda}, mip levels {lo} and {hi} (weight {w}).",
        "Textur: (s, t) = ({s}, {t}) affin auf dem Bildschirm interpoliert (falsch bei Perspektive); λ = {lambda}, Mip-Stufen {lo} und {hi} (Gewicht {w}).",
    ),
    e(
        "render.pixel.msg.tex_cube",
        "Cube map: direction {d}, face {face}, (s, t) = ({s}, {t}).",
        "Cube-Map: Richtung {d}, Seite {face}, (s, t) = ({s}, {t}).",
    ),
    e(
        "render.pixel.msg.texel",
        "Texel ({i}, {j}) with weight {w}.",
        "Texel ({i}, {j}) mit Gewicht {w}.",
    ),
    e(
        "render.pixel.msg.write",
        "Colour {rgba} (clamped to [0, 1], times 255), depth {depth}.",
        "Farbe {rgba} (auf [0, 1] begrenzt, mal 255), Tiefe {depth}.",
    ),
    e(
        "render.pixel.msg.empty",
        "No triangle covers the pixel: the background colour {rgba} stays, depth {depth}.",
        "Kein Dreieck überdeckt das Pixel: die Hintergrundfarbe {rgba} bleibt, Tiefe {depth}.",
    ),
    // Presets.
    e("render.preset.cube", "Cube", "Würfel"),
    e("render.preset.sphere", "UV sphere", "UV-Kugel"),
    e("render.preset.icosphere", "Icosphere", "Ikosaederkugel"),
    e("render.preset.torus", "Torus", "Torus"),
    e("render.preset.plane", "Plane", "Ebene"),
    e(
        "render.preset.table",
        "Table (scene graph, shared leg)",
        "Tisch (Szenengraph, gemeinsames Bein)",
    ),
    e(
        "render.preset.teapot",
        "Utah teapot (Newell)",
        "Utah-Teapot (Newell)",
    ),
    e(
        "render.preset.bench",
        "Bench sphere (75 264 triangles)",
        "Benchmark-Kugel (75 264 Dreiecke)",
    ),
];
