//! The texts of the clipping module, English and German.

use crate::i18n::{Entry, e};

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e("clip.cell.in_in", "in → in", "innen → innen"),
    e("clip.cell.out_in", "out → in", "außen → innen"),
    e("clip.cell.in_out", "in → out", "innen → außen"),
    e("clip.cell.out_out", "out → out", "außen → außen"),
    e("clip.cell.entering", "p < 0: in", "p < 0: eintretend"),
    e("clip.cell.leaving", "p > 0: out", "p > 0: austretend"),
    // Errors (the English text is the `Display` text of `ClipError`).
    e(
        "clip.err.degenerate_window",
        "window: {axis}_max ({max}) must be greater than {axis}_min ({min})",
        "Fenster: {axis}_max ({max}) muss größer als {axis}_min ({min}) sein",
    ),
    e(
        "clip.err.too_few.polygon",
        "the polygon needs at least three vertices, got {count}",
        "das Polygon braucht mindestens drei Eckpunkte, es hat {count}",
    ),
    e(
        "clip.err.too_few.clip",
        "the clip polygon needs at least three vertices, got {count}",
        "das Clip-Polygon braucht mindestens drei Eckpunkte, es hat {count}",
    ),
    e(
        "clip.err.too_many.polygon",
        "the polygon has {count} vertices; at most {max} are accepted",
        "das Polygon hat {count} Eckpunkte; höchstens {max} sind erlaubt",
    ),
    e(
        "clip.err.too_many.clip",
        "the clip polygon has {count} vertices; at most {max} are accepted",
        "das Clip-Polygon hat {count} Eckpunkte; höchstens {max} sind erlaubt",
    ),
    e(
        "clip.err.out_of_range",
        "coordinate {c} is outside the range ±{max}",
        "die Koordinate {c} liegt außerhalb des Bereichs ±{max}",
    ),
    e(
        "clip.err.repeated",
        "the clip polygon is degenerate: Q{first} and Q{second} are the same point {point}; give each vertex once",
        "das Clip-Polygon ist entartet: Q{first} und Q{second} sind derselbe Punkt {point}; jeden Eckpunkt nur einmal angeben",
    ),
    e(
        "clip.err.collinear",
        "the clip polygon is degenerate: its vertices lie on one line (area 0)",
        "das Clip-Polygon ist entartet: seine Eckpunkte liegen auf einer Geraden (Fläche 0)",
    ),
    e(
        "clip.err.not_convex",
        "the clip polygon is not convex: Q{vertex} lies outside the line through its edge Q{edge_from}Q{edge_to}; Sutherland–Hodgman needs a convex clip polygon",
        "das Clip-Polygon ist nicht konvex: Q{vertex} liegt außerhalb der Geraden durch seine Kante Q{edge_from}Q{edge_to}; Sutherland–Hodgman braucht ein konvexes Clip-Polygon",
    ),
    e(
        "clip.err.zero_homogeneous",
        "vertex {i} is (0, 0, 0, 0), which is no point in homogeneous coordinates",
        "Eckpunkt {i} ist (0, 0, 0, 0), das ist kein Punkt in homogenen Koordinaten",
    ),
    e(
        "clip.err.division_by_zero",
        "division by zero",
        "Division durch null",
    ),
    e(
        "clip.err.exponent",
        "the exponent of '{text}' is beyond ±{max}",
        "der Exponent von '{text}' liegt jenseits von ±{max}",
    ),
    e(
        "clip.err.parse",
        "'{text}' is not a number",
        "'{text}' ist keine Zahl",
    ),
    // Edges and columns.
    e("clip.edge.l", "left", "links"),
    e("clip.edge.r", "right", "rechts"),
    e("clip.edge.b", "bottom", "unten"),
    e("clip.edge.t", "top", "oben"),
    e("clip.edge.n", "near", "vorne (near)"),
    e("clip.edge.f", "far", "hinten (far)"),
    e("clip.col.edge", "edge", "Kante"),
    e("clip.col.decision", "decision", "Entscheidung"),
    e("clip.col.new_point", "new endpoint", "neuer Endpunkt"),
    e("clip.col.case", "case", "Fall"),
    e("clip.col.point", "point", "Punkt"),
    e("clip.col.outcode", "outcode", "Outcode"),
    e("clip.col.input_list", "input list", "Eingabeliste"),
    e("clip.col.output_list", "output list", "Ausgabeliste"),
    e("clip.col.output", "output", "Ausgabe"),
    e("clip.col.from", "from", "von"),
    e("clip.col.to", "to", "bis"),
    e(
        "clip.col.normal",
        "outward normal n",
        "Normale n nach außen",
    ),
    e("clip.col.in_cube", "in the NDC cube", "im NDC-Würfel"),
    e(
        "clip.col.inside",
        "inside (clipped first)",
        "innen (vorher geclippt)",
    ),
    // Tables.
    e(
        "clip.table.wec",
        "Window edge coordinates and outcodes",
        "Fensterkantenkoordinaten und Outcodes",
    ),
    e(
        "clip.table.wec_clip",
        "WEC in clip space and outcodes",
        "Fensterkantenkoordinaten im Clip-Raum und Outcodes",
    ),
    e(
        "clip.table.lists",
        "Input and output list per clip edge",
        "Eingabe- und Ausgabeliste je Clip-Kante",
    ),
    e(
        "clip.table.pairs",
        "Vertex pairs (S, E) per clip edge",
        "Eckpunktpaare (S, E) je Clip-Kante",
    ),
    e(
        "clip.table.pairs_planes",
        "Vertex pairs (S, E) per clip plane",
        "Eckpunktpaare (S, E) je Clip-Ebene",
    ),
    e(
        "clip.table.edges",
        "Clip edges with outward normals",
        "Clip-Kanten mit Normalen nach außen",
    ),
    e(
        "clip.table.ndc",
        "Clipped vertices and the divide by w",
        "Geclippte Eckpunkte und die Division durch w",
    ),
    e(
        "clip.table.divide_first",
        "For comparison: dividing before clipping",
        "Zum Vergleich: Division vor dem Clipping",
    ),
    // Line clipping: titles and tables.
    e(
        "clip.line.title_outcode",
        "Line clipping with outcodes (Cohen–Sutherland with WEC)",
        "Linien-Clipping mit Outcodes (Cohen–Sutherland mit Fensterkantenkoordinaten)",
    ),
    e(
        "clip.line.title_lb",
        "Line clipping after Liang–Barsky (parametric)",
        "Linien-Clipping nach Liang–Barsky (parametrisch)",
    ),
    e(
        "clip.line.table_outcode",
        "Tests per window edge",
        "Tests je Fensterkante",
    ),
    e(
        "clip.line.table_lb",
        "Liang–Barsky table",
        "Liang–Barsky-Tabelle",
    ),
    // Outcode algorithm pseudocode.
    e(
        "clip.line.oc.code.0",
        "compute WEC(P1), WEC(P2) and the outcodes oc1, oc2 (bit = 1 where wec < 0)",
        "WEC(P1), WEC(P2) und die Outcodes oc1, oc2 berechnen (Bit = 1, wo wec < 0)",
    ),
    e(
        "clip.line.oc.code.1",
        "for each window edge e in L, R, B, T:",
        "für jede Fensterkante e in L, R, B, T:",
    ),
    e(
        "clip.line.oc.code.2",
        "    if oc1 AND oc2 ≠ 0: trivially reject; stop",
        "    falls oc1 AND oc2 ≠ 0: trivial verwerfen (TR); Ende",
    ),
    e(
        "clip.line.oc.code.3",
        "    if oc1 OR oc2 = 0: trivially accept; stop",
        "    falls oc1 OR oc2 = 0: trivial akzeptieren (TA); Ende",
    ),
    e(
        "clip.line.oc.code.4",
        "    if the bit of e is set in oc_i (P_i outside e):",
        "    falls das Bit von e in oc_i gesetzt ist (P_i außerhalb von e):",
    ),
    e(
        "clip.line.oc.code.5",
        "        α ← wec_e(P1) / (wec_e(P1) − wec_e(P2))",
        "        α ← wec_e(P1) / (wec_e(P1) − wec_e(P2))",
    ),
    e(
        "clip.line.oc.code.6",
        "        P_i ← P1 + α (P2 − P1); set its coordinate exactly onto the edge e",
        "        P_i ← P1 + α (P2 − P1); die Koordinate exakt auf die Kante e setzen",
    ),
    e(
        "clip.line.oc.code.7",
        "        recompute WEC(P_i) and oc_i",
        "        WEC(P_i) und oc_i neu berechnen",
    ),
    e(
        "clip.line.oc.code.8",
        "after T: oc1 OR oc2 = 0, accept P1 P2",
        "nach T: oc1 OR oc2 = 0, P1 P2 akzeptieren",
    ),
    // Liang–Barsky pseudocode.
    e(
        "clip.line.lb.code.0",
        "compute WEC(P1) and WEC(P2)",
        "WEC(P1) und WEC(P2) berechnen",
    ),
    e(
        "clip.line.lb.code.1",
        "α_in ← 0; α_out ← 1",
        "α_in ← 0; α_out ← 1",
    ),
    e(
        "clip.line.lb.code.2",
        "for each edge k in L, R, B, T: p_k ← wec_k(P1) − wec_k(P2); q_k ← wec_k(P1)",
        "für jede Kante k in L, R, B, T: p_k ← wec_k(P1) − wec_k(P2); q_k ← wec_k(P1)",
    ),
    e(
        "clip.line.lb.code.3",
        "    p_k = 0 (parallel): q_k < 0 means outside: reject; q_k ≥ 0: no bound",
        "    p_k = 0 (parallel): q_k < 0 heißt außen: verwerfen; q_k ≥ 0: keine Schranke",
    ),
    e(
        "clip.line.lb.code.4",
        "    p_k < 0 (entering): α_in ← max(α_in, q_k/p_k)",
        "    p_k < 0 (eintretend): α_in ← max(α_in, q_k/p_k)",
    ),
    e(
        "clip.line.lb.code.5",
        "    p_k > 0 (leaving): α_out ← min(α_out, q_k/p_k)",
        "    p_k > 0 (austretend): α_out ← min(α_out, q_k/p_k)",
    ),
    e(
        "clip.line.lb.code.6",
        "if α_in > α_out: reject",
        "falls α_in > α_out: verwerfen",
    ),
    e(
        "clip.line.lb.code.7",
        "else visible from P(α_in) to P(α_out), P(α) = P1 + α (P2 − P1)",
        "sonst sichtbar von P(α_in) bis P(α_out), P(α) = P1 + α (P2 − P1)",
    ),
    // Outcode algorithm steps.
    e(
        "clip.line.msg.init",
        "P1 = {p1}: WEC = {w1}, oc1 = {oc1}; P2 = {p2}: WEC = {w2}, oc2 = {oc2} (bits in the order {order}).",
        "P1 = {p1}: WEC = {w1}, oc1 = {oc1}; P2 = {p2}: WEC = {w2}, oc2 = {oc2} (Bits in der Reihenfolge {order}).",
    ),
    e(
        "clip.line.msg.reject",
        "Edge {edge}: oc1 AND oc2 = {oc1} AND {oc2} = {and} ≠ 0: both ends lie outside the same edge; the segment is trivially rejected.",
        "Kante {edge}: oc1 AND oc2 = {oc1} AND {oc2} = {and} ≠ 0: beide Enden liegen außerhalb derselben Kante; die Strecke wird trivial verworfen (TR).",
    ),
    e(
        "clip.line.msg.accept",
        "Edge {edge}: oc1 OR oc2 = {oc1} OR {oc2} = {or} = 0: both ends are inside; the segment is trivially accepted.",
        "Kante {edge}: oc1 OR oc2 = {oc1} OR {oc2} = {or} = 0: beide Enden liegen innen; die Strecke wird trivial akzeptiert (TA).",
    ),
    e(
        "clip.line.msg.outside",
        "Edge {edge}: AND = {and} = 0 and OR = {or} ≠ 0: not trivial; {which} lies outside {edge} and is clipped.",
        "Kante {edge}: AND = {and} = 0 und OR = {or} ≠ 0: nicht trivial; {which} liegt außerhalb von {edge} und wird geclippt.",
    ),
    e(
        "clip.line.msg.nothing",
        "Edge {edge}: AND = {and} = 0 and OR = {or} ≠ 0: not trivial, but neither end lies outside {edge}: nothing to clip here.",
        "Kante {edge}: AND = {and} = 0 und OR = {or} ≠ 0: nicht trivial, aber kein Ende liegt außerhalb von {edge}: hier nichts zu clippen.",
    ),
    e(
        "clip.line.msg.alpha",
        "α = wec_{edge}(P1) / (wec_{edge}(P1) − wec_{edge}(P2)) = {w1} / ({w1} − ({w2})) = {alpha}.",
        "α = wec_{edge}(P1) / (wec_{edge}(P1) − wec_{edge}(P2)) = {w1} / ({w1} − ({w2})) = {alpha}.",
    ),
    e(
        "clip.line.msg.point",
        "P(α) = P1 + {alpha}·(P2 − P1) = {p}; {coord} is set exactly to {value} (edge {edge}); {which} ← P(α), new outcode {oc}.",
        "P(α) = P1 + {alpha}·(P2 − P1) = {p}; {coord} wird exakt auf {value} gesetzt (Kante {edge}); {which} ← P(α), neuer Outcode {oc}.",
    ),
    e(
        "clip.line.msg.final",
        "After T: oc1 = {oc1}, oc2 = {oc2}, OR = {or} = 0: the remaining segment lies in the window and is accepted.",
        "Nach T: oc1 = {oc1}, oc2 = {oc2}, OR = {or} = 0: die restliche Strecke liegt im Fenster und wird akzeptiert.",
    ),
    // Liang–Barsky steps.
    e(
        "clip.line.msg.lb_wec",
        "WEC(P1 = {p1}) = {w1}; WEC(P2 = {p2}) = {w2}.",
        "WEC(P1 = {p1}) = {w1}; WEC(P2 = {p2}) = {w2}.",
    ),
    e(
        "clip.line.msg.lb_init",
        "The whole segment is the parameter interval [α_in, α_out] = [0, 1].",
        "Die ganze Strecke ist das Parameterintervall [α_in, α_out] = [0, 1].",
    ),
    e(
        "clip.line.msg.lb_enter",
        "k = {edge}: p = {w1} − ({w2}) = {p} < 0, q = {q}: the line enters here, q/p = {ratio}; α_in = max({old}, {ratio}) = {new}.",
        "k = {edge}: p = {w1} − ({w2}) = {p} < 0, q = {q}: die Gerade tritt hier ein, q/p = {ratio}; α_in = max({old}, {ratio}) = {new}.",
    ),
    e(
        "clip.line.msg.lb_leave",
        "k = {edge}: p = {w1} − ({w2}) = {p} > 0, q = {q}: the line leaves here, q/p = {ratio}; α_out = min({old}, {ratio}) = {new}.",
        "k = {edge}: p = {w1} − ({w2}) = {p} > 0, q = {q}: die Gerade tritt hier aus, q/p = {ratio}; α_out = min({old}, {ratio}) = {new}.",
    ),
    e(
        "clip.line.msg.lb_parallel_in",
        "k = {edge}: p = {w1} − ({w2}) = 0: parallel to the edge; q = {q} ≥ 0, on its inner side: no bound.",
        "k = {edge}: p = {w1} − ({w2}) = 0: parallel zur Kante; q = {q} ≥ 0, auf der Innenseite: keine Schranke.",
    ),
    e(
        "clip.line.msg.lb_parallel_out",
        "k = {edge}: p = {w1} − ({w2}) = 0: parallel to the edge; q = {q} < 0, entirely outside it: nothing is visible.",
        "k = {edge}: p = {w1} − ({w2}) = 0: parallel zur Kante; q = {q} < 0, ganz außerhalb: nichts ist sichtbar.",
    ),
    e(
        "clip.line.msg.lb_reject_parallel",
        "Rejected: parallel to {edge} and outside it (p = 0, q < 0).",
        "Verworfen: parallel zu {edge} und außerhalb (p = 0, q < 0).",
    ),
    e(
        "clip.line.msg.lb_reject_empty",
        "α_in = {ai} > α_out = {ao}: the interval is empty; the segment is rejected.",
        "α_in = {ai} > α_out = {ao}: das Intervall ist leer; die Strecke wird verworfen.",
    ),
    e(
        "clip.line.msg.lb_visible",
        "α_in = {ai} ≤ α_out = {ao}: visible from P(α_in) = {p1} to P(α_out) = {p2}.",
        "α_in = {ai} ≤ α_out = {ao}: sichtbar von P(α_in) = {p1} bis P(α_out) = {p2}.",
    ),
    e(
        "clip.line.sum.visible",
        "Visible part: from {from} to {to}.",
        "Sichtbarer Teil: von {from} bis {to}.",
    ),
    e(
        "clip.line.sum.point",
        "The segment only touches the window, in the point {p}.",
        "Die Strecke berührt das Fenster nur im Punkt {p}.",
    ),
    e(
        "clip.line.sum.rejected",
        "Nothing of the segment is visible.",
        "Von der Strecke ist nichts sichtbar.",
    ),
    e(
        "clip.sum.ndc",
        "Window: NDC [−1, 1]², WEC = (1 + x, 1 − x, 1 + y, 1 − y).",
        "Fenster: NDC [−1, 1]², WEC = (1 + x, 1 − x, 1 + y, 1 − y).",
    ),
    e(
        "clip.sum.bits",
        "Outcodes are written in the bit order {order} (left and below: {example}).",
        "Outcodes in der Bitreihenfolge {order} (links und unten: {example}).",
    ),
    e(
        "clip.sum.bits6",
        "Outcodes are written in the bit order {order} (left of L and in front of N: {example}).",
        "Outcodes in der Bitreihenfolge {order} (links von L und vor N: {example}).",
    ),
    // Line presets.
    e(
        "clip.preset.line.worked",
        "Worked example: clipped at L and R",
        "Rechenbeispiel: an L und R geclippt",
    ),
    e(
        "clip.preset.line.inside",
        "Inside: trivially accepted",
        "Innen: trivial akzeptiert",
    ),
    e(
        "clip.preset.line.trivial_reject",
        "Above the window: trivially rejected",
        "Über dem Fenster: trivial verworfen",
    ),
    e(
        "clip.preset.line.late_reject",
        "Past a corner: rejected only after a clip",
        "An einer Ecke vorbei: erst nach einem Clip verworfen",
    ),
    e(
        "clip.preset.line.corner",
        "Through a corner: a single point",
        "Durch eine Ecke: ein einzelner Punkt",
    ),
    e(
        "clip.preset.line.on_edge",
        "Along the left edge",
        "Entlang der linken Kante",
    ),
    e(
        "clip.preset.line.parallel_outside",
        "Parallel to T and outside (p = 0, q < 0)",
        "Parallel zu T und außerhalb (p = 0, q < 0)",
    ),
    e(
        "clip.preset.line.vertical",
        "Vertical, through B and T",
        "Senkrecht, durch B und T",
    ),
    e(
        "clip.preset.line.point_inside",
        "A point segment inside",
        "Eine Punkt-Strecke innen",
    ),
    e(
        "clip.preset.line.point_outside",
        "A point segment outside",
        "Eine Punkt-Strecke außen",
    ),
    e(
        "clip.preset.line.window",
        "General window [1, 7] × [1, 5]",
        "Allgemeines Fenster [1, 7] × [1, 5]",
    ),
    e(
        "clip.preset.line.thirds",
        "Exact thirds and sixths",
        "Exakte Drittel und Sechstel",
    ),
    // Polygon clipping.
    e(
        "clip.poly.title",
        "Polygon clipping after Sutherland–Hodgman",
        "Polygon-Clipping nach Sutherland–Hodgman",
    ),
    e(
        "clip.poly.code.0",
        "clip edges: the window's L, R, B, T, or the convex polygon's Q_i Q_{i+1} with outward normal n_i, wec_i(P) = −(n_i · (P − Q_i))",
        "Clip-Kanten: L, R, B, T des Fensters oder Q_i Q_{i+1} des konvexen Polygons mit Normale n_i nach außen, wec_i(P) = −(n_i · (P − Q_i))",
    ),
    e(
        "clip.poly.code.1",
        "for each clip edge: input list ← previous output list (first: the polygon); output list ← empty",
        "für jede Clip-Kante: Eingabeliste ← vorige Ausgabeliste (zuerst: das Polygon); Ausgabeliste ← leer",
    ),
    e(
        "clip.poly.code.2",
        "    if the input list is empty: nothing is left; stop",
        "    falls die Eingabeliste leer ist: nichts bleibt übrig; Ende",
    ),
    e(
        "clip.poly.code.3",
        "    for each pair (S, E) of consecutive vertices, S = last vertex for the first E (inside: wec ≥ 0):",
        "    für jedes Paar (S, E) aufeinanderfolgender Eckpunkte, S = letzter Eckpunkt beim ersten E (innen: wec ≥ 0):",
    ),
    e(
        "clip.poly.code.4",
        "        in → in: output E",
        "        innen → innen: E ausgeben",
    ),
    e(
        "clip.poly.code.5",
        "        out → in: output I, then E   (I = S + α (E − S), α = wec(S) / (wec(S) − wec(E)))",
        "        außen → innen: I, dann E ausgeben   (I = S + α (E − S), α = wec(S) / (wec(S) − wec(E)))",
    ),
    e(
        "clip.poly.code.6",
        "        in → out: output I",
        "        innen → außen: I ausgeben",
    ),
    e(
        "clip.poly.code.7",
        "        out → out: output nothing",
        "        außen → außen: nichts ausgeben",
    ),
    e(
        "clip.poly.code.8",
        "    the output list is the input list of the next edge",
        "    die Ausgabeliste ist die Eingabeliste der nächsten Kante",
    ),
    e(
        "clip.poly.code.9",
        "remove repeated consecutive vertices: the clipped polygon",
        "aufeinanderfolgende doppelte Eckpunkte entfernen: das geclippte Polygon",
    ),
    e(
        "clip.poly.msg.window",
        "Window [{x_min}, {x_max}] × [{y_min}, {y_max}]; the edges are processed in the order L, R, B, T.",
        "Fenster [{x_min}, {x_max}] × [{y_min}, {y_max}]; die Kanten werden in der Reihenfolge L, R, B, T bearbeitet.",
    ),
    e(
        "clip.poly.msg.ccw",
        "Convex clip polygon with {n} vertices, counter-clockwise (2·area = {area2} > 0): the outward normal of Q_i Q_{i+1} is n_i = (Δy, −Δx).",
        "Konvexes Clip-Polygon mit {n} Eckpunkten, gegen den Uhrzeigersinn (2·Fläche = {area2} > 0): die Normale nach außen von Q_i Q_{i+1} ist n_i = (Δy, −Δx).",
    ),
    e(
        "clip.poly.msg.cw",
        "Convex clip polygon with {n} vertices, clockwise (2·area = {area2} < 0): the outward normal of Q_i Q_{i+1} is n_i = (−Δy, Δx).",
        "Konvexes Clip-Polygon mit {n} Eckpunkten, im Uhrzeigersinn (2·Fläche = {area2} < 0): die Normale nach außen von Q_i Q_{i+1} ist n_i = (−Δy, Δx).",
    ),
    e("clip.sh.var.subject", "polygon", "Polygon"),
    e("clip.sh.var.input", "input list", "Eingabeliste"),
    e("clip.sh.var.output", "output list", "Ausgabeliste"),
    e(
        "clip.sh.msg.stage",
        "Clip edge {edge} (wec = {formula}): input list of {n} vertices {list}.",
        "Clip-Kante {edge} (wec = {formula}): Eingabeliste mit {n} Eckpunkten {list}.",
    ),
    e(
        "clip.sh.msg.in_in",
        "{edge}: S = {s} (wec {ws}) in, E = {e} (wec {we}) in: output E.",
        "{edge}: S = {s} (wec {ws}) innen, E = {e} (wec {we}) innen: E ausgeben.",
    ),
    e(
        "clip.sh.msg.out_in",
        "{edge}: S = {s} (wec {ws}) out, E = {e} (wec {we}) in: α = {ws}/({ws} − {we}) = {alpha}, I = {i}; output I, E.",
        "{edge}: S = {s} (wec {ws}) außen, E = {e} (wec {we}) innen: α = {ws}/({ws} − {we}) = {alpha}, I = {i}; I und E ausgeben.",
    ),
    e(
        "clip.sh.msg.out_in_on_edge",
        "{edge}: S = {s} (wec {ws}) out, E = {e} (wec 0) lies on the edge, so I = E: output E once.",
        "{edge}: S = {s} (wec {ws}) außen, E = {e} (wec 0) liegt auf der Kante, also I = E: E einmal ausgeben.",
    ),
    e(
        "clip.sh.msg.in_out",
        "{edge}: S = {s} (wec {ws}) in, E = {e} (wec {we}) out: α = {ws}/({ws} − ({we})) = {alpha}, I = {i}; output I.",
        "{edge}: S = {s} (wec {ws}) innen, E = {e} (wec {we}) außen: α = {ws}/({ws} − ({we})) = {alpha}, I = {i}; I ausgeben.",
    ),
    e(
        "clip.sh.msg.out_in_on_edge_twice",
        "{edge}: S = {s} (wec {ws}) out, E = {e} (wec 0) lies on the edge, so I = E: by the course's rule output I and then E, the same point twice.",
        "{edge}: S = {s} (wec {ws}) außen, E = {e} (wec 0) liegt auf der Kante, also I = E: nach der Regel des Kurses I und dann E ausgeben, denselben Punkt zweimal.",
    ),
    e(
        "clip.sh.msg.in_out_on_edge_twice",
        "{edge}: S = {s} (wec 0) lies on the edge, E = {e} (wec {we}) out: I = S; by the course's rule output I, although S is already in the output list.",
        "{edge}: S = {s} (wec 0) liegt auf der Kante, E = {e} (wec {we}) außen: I = S; nach der Regel des Kurses I ausgeben, obwohl S schon in der Ausgabeliste steht.",
    ),
    e(
        "clip.sh.msg.in_out_on_edge",
        "{edge}: S = {s} (wec 0) lies on the edge, E = {e} (wec {we}) out: I = S is already in the output list; output nothing.",
        "{edge}: S = {s} (wec 0) liegt auf der Kante, E = {e} (wec {we}) außen: I = S steht schon in der Ausgabeliste; nichts ausgeben.",
    ),
    e(
        "clip.sh.msg.out_out",
        "{edge}: S = {s} (wec {ws}) out, E = {e} (wec {we}) out: output nothing.",
        "{edge}: S = {s} (wec {ws}) außen, E = {e} (wec {we}) außen: nichts ausgeben.",
    ),
    e(
        "clip.sh.msg.stage_end",
        "Output list of {edge}: {n} vertices {list}.",
        "Ausgabeliste von {edge}: {n} Eckpunkte {list}.",
    ),
    e(
        "clip.sh.msg.empty",
        "The input list of {edge} is empty: nothing is left; the remaining edges are skipped.",
        "Die Eingabeliste von {edge} ist leer: nichts bleibt übrig; die übrigen Kanten entfallen.",
    ),
    e(
        "clip.poly.msg.result",
        "The clipped polygon has {n} vertices {list}; area {area}.",
        "Das geclippte Polygon hat {n} Eckpunkte {list}; Fläche {area}.",
    ),
    e(
        "clip.poly.msg.result_dedup",
        "{removed} repeated vertices removed; the clipped polygon has {n} vertices {list}; area {area}.",
        "{removed} doppelte Eckpunkte entfernt; das geclippte Polygon hat {n} Eckpunkte {list}; Fläche {area}.",
    ),
    e(
        "clip.poly.msg.result_empty",
        "The last output list is empty: nothing of the polygon is inside.",
        "Die letzte Ausgabeliste ist leer: vom Polygon liegt nichts innen.",
    ),
    e(
        "clip.poly.msg.result_degenerate",
        "What is left has area 0 (the polygon only touches the clip region along its boundary): nothing is left.",
        "Was übrig bleibt, hat Fläche 0 (das Polygon berührt den Clip-Bereich nur am Rand): nichts bleibt übrig.",
    ),
    e(
        "clip.poly.sum.polygon",
        "Clipped polygon: {n} vertices {list}, area {area}.",
        "Geclipptes Polygon: {n} Eckpunkte {list}, Fläche {area}.",
    ),
    e(
        "clip.poly.sum.empty",
        "Nothing of the polygon is left.",
        "Vom Polygon bleibt nichts übrig.",
    ),
    e(
        "clip.poly.sum.ccw",
        "The clip polygon is counter-clockwise: outward normals n_i = (Δy, −Δx). Either order is accepted.",
        "Das Clip-Polygon läuft gegen den Uhrzeigersinn: Normalen nach außen n_i = (Δy, −Δx). Beide Reihenfolgen sind erlaubt.",
    ),
    e(
        "clip.poly.sum.cw",
        "The clip polygon is clockwise: outward normals n_i = (−Δy, Δx). Either order is accepted.",
        "Das Clip-Polygon läuft im Uhrzeigersinn: Normalen nach außen n_i = (−Δy, Δx). Beide Reihenfolgen sind erlaubt.",
    ),
    e(
        "clip.poly.sum.concave",
        "The polygon is concave: Sutherland–Hodgman returns one polygon, where the true intersection may fall into pieces joined along the clip edges by doubled edges of area 0.",
        "Das Polygon ist konkav: Sutherland–Hodgman liefert ein einziges Polygon; zerfällt der Schnitt in Teile, so sind sie entlang der Clip-Kanten durch doppelte Kanten der Fläche 0 verbunden.",
    ),
    e(
        "clip.poly.sum.self_intersecting",
        "The polygon intersects itself (its edges P{i}P{i1} and P{j}P{j1} meet): the area given is the area it covers by the even-odd rule, not its signed area, which counts overlapping parts with opposite signs.",
        "Das Polygon schneidet sich selbst (seine Kanten P{i}P{i1} und P{j}P{j1} treffen sich): angegeben ist die Fläche, die es nach der Gerade-ungerade-Regel überdeckt, nicht seine vorzeichenbehaftete Fläche, in der sich gegenläufige Teile aufheben.",
    ),
    e(
        "clip.poly.sum.area_rounded",
        "The covered area is rounded to 12 decimal places: its exact fraction is too large for exact arithmetic.",
        "Die überdeckte Fläche ist auf 12 Nachkommastellen gerundet: ihr exakter Bruch ist zu groß für exakte Arithmetik.",
    ),
    // Polygon presets.
    e(
        "clip.preset.poly.worked",
        "Worked example: triangle out through R and T",
        "Rechenbeispiel: Dreieck ragt über R und T hinaus",
    ),
    e("clip.preset.poly.inside", "Entirely inside", "Ganz innen"),
    e("clip.preset.poly.outside", "Entirely outside", "Ganz außen"),
    e(
        "clip.preset.poly.covers",
        "Covers the window",
        "Überdeckt das Fenster",
    ),
    e(
        "clip.preset.poly.concave",
        "Concave U: two arms joined along T",
        "Konkaves U: zwei Arme, entlang T verbunden",
    ),
    e(
        "clip.preset.poly.on_edges",
        "Vertices on the edges",
        "Eckpunkte auf den Kanten",
    ),
    e(
        "clip.preset.poly.repeated",
        "Repeated vertices",
        "Doppelte Eckpunkte",
    ),
    e(
        "clip.preset.poly.touching",
        "Touches R along an edge: area 0",
        "Berührt R entlang einer Kante: Fläche 0",
    ),
    e(
        "clip.preset.poly.window",
        "Diamond in the window [1, 7] × [1, 5]",
        "Raute im Fenster [1, 7] × [1, 5]",
    ),
    e(
        "clip.preset.poly.convex_ccw",
        "Against a hexagon, counter-clockwise",
        "Gegen ein Sechseck, gegen den Uhrzeigersinn",
    ),
    e(
        "clip.preset.poly.convex_cw",
        "Against the same hexagon, clockwise",
        "Gegen dasselbe Sechseck, im Uhrzeigersinn",
    ),
    e(
        "clip.preset.poly.convex_triangle",
        "Square against a triangle",
        "Quadrat gegen ein Dreieck",
    ),
    // Homogeneous clipping.
    e(
        "clip.hom.title",
        "Clipping in homogeneous clip space",
        "Clipping im homogenen Clip-Raum",
    ),
    e(
        "clip.hom.code.0",
        "for each vertex: WEC = (w+x, w−x, w+y, w−y, w+z, w−z) for L, R, B, T, N, F; outcode bit = 1 where wec < 0",
        "für jeden Eckpunkt: WEC = (w+x, w−x, w+y, w−y, w+z, w−z) für L, R, B, T, N, F; Outcode-Bit = 1, wo wec < 0",
    ),
    e(
        "clip.hom.code.1",
        "point: inside when every WEC ≥ 0 (w+x ≥ 0 and w−x ≥ 0 give w ≥ 0: w < 0 is always outside)",
        "Punkt: innen, wenn alle WEC ≥ 0 (aus w+x ≥ 0 und w−x ≥ 0 folgt w ≥ 0: w < 0 liegt immer außen)",
    ),
    e(
        "clip.hom.code.2",
        "segment: for each plane k in L, R, B, T, N, F: p_k ← wec_k(P1) − wec_k(P2); q_k ← wec_k(P1); α_in ← max over p_k < 0, α_out ← min over p_k > 0 of q_k/p_k",
        "Strecke: für jede Ebene k in L, R, B, T, N, F: p_k ← wec_k(P1) − wec_k(P2); q_k ← wec_k(P1); α_in ← Max. über p_k < 0, α_out ← Min. über p_k > 0 von q_k/p_k",
    ),
    e(
        "clip.hom.code.3",
        "    reject where p_k = 0 and q_k < 0, or α_in > α_out",
        "    verwerfen, wo p_k = 0 und q_k < 0, oder bei α_in > α_out",
    ),
    e(
        "clip.hom.code.4",
        "    visible from P(α_in) to P(α_out)",
        "    sichtbar von P(α_in) bis P(α_out)",
    ),
    e(
        "clip.hom.code.5",
        "triangle: for each plane L, R, B, T, N, F: input list ← previous output list; output list ← empty",
        "Dreieck: für jede Ebene L, R, B, T, N, F: Eingabeliste ← vorige Ausgabeliste; Ausgabeliste ← leer",
    ),
    e(
        "clip.hom.code.6",
        "    if the input list is empty: nothing is left; stop",
        "    falls die Eingabeliste leer ist: nichts bleibt übrig; Ende",
    ),
    e(
        "clip.hom.code.7",
        "    for each pair (S, E) of consecutive vertices (inside: wec ≥ 0):",
        "    für jedes Paar (S, E) aufeinanderfolgender Eckpunkte (innen: wec ≥ 0):",
    ),
    e(
        "clip.hom.code.8",
        "        in → in: output E",
        "        innen → innen: E ausgeben",
    ),
    e(
        "clip.hom.code.9",
        "        out → in: output I, then E   (I = S + α (E − S) in all four coordinates)",
        "        außen → innen: I, dann E ausgeben   (I = S + α (E − S) in allen vier Koordinaten)",
    ),
    e(
        "clip.hom.code.10",
        "        in → out: output I",
        "        innen → außen: I ausgeben",
    ),
    e(
        "clip.hom.code.11",
        "        out → out: output nothing",
        "        außen → außen: nichts ausgeben",
    ),
    e(
        "clip.hom.code.12",
        "    the output list is the input list of the next plane",
        "    die Ausgabeliste ist die Eingabeliste der nächsten Ebene",
    ),
    e(
        "clip.hom.code.13",
        "only now divide: NDC = (x/w, y/w, z/w)",
        "erst jetzt dividieren: NDC = (x/w, y/w, z/w)",
    ),
    e(
        "clip.hom.msg.wec",
        "{name} = {p}: WEC (w+x, w−x, w+y, w−y, w+z, w−z) = {wec}, outcode {oc} (bits {order}).",
        "{name} = {p}: WEC (w+x, w−x, w+y, w−y, w+z, w−z) = {wec}, Outcode {oc} (Bits {order}).",
    ),
    e(
        "clip.hom.msg.point_inside",
        "Outcode {oc} = 0: every WEC ≥ 0, the point is inside the view volume.",
        "Outcode {oc} = 0: alle WEC ≥ 0, der Punkt liegt im Sichtbereich.",
    ),
    e(
        "clip.hom.msg.point_outside",
        "Outcode {oc} ≠ 0: the point is outside the view volume.",
        "Outcode {oc} ≠ 0: der Punkt liegt außerhalb des Sichtbereichs.",
    ),
    e(
        "clip.hom.msg.point_behind",
        "w = {w} ≤ 0: the point lies behind the eye (or in its plane); w+x and w−x cannot both be ≥ 0, outcode {oc}: outside.",
        "w = {w} ≤ 0: der Punkt liegt hinter dem Auge (oder in seiner Ebene); w+x und w−x können nicht beide ≥ 0 sein, Outcode {oc}: außen.",
    ),
    e(
        "clip.hom.msg.divide",
        "Divide the {n} clipped vertices by w: NDC {ndc}.",
        "Die {n} geclippten Eckpunkte durch w dividieren: NDC {ndc}.",
    ),
    e(
        "clip.hom.msg.nothing",
        "Nothing is inside the view volume; nothing is divided.",
        "Nichts liegt im Sichtbereich; es wird nichts dividiert.",
    ),
    e(
        "clip.hom.sum.visible",
        "{n} vertices remain inside the view volume (clip space and NDC in the table).",
        "{n} Eckpunkte bleiben im Sichtbereich (Clip-Raum und NDC in der Tabelle).",
    ),
    e(
        "clip.hom.sum.nothing",
        "Nothing is inside the view volume.",
        "Nichts liegt im Sichtbereich.",
    ),
    e(
        "clip.hom.sum.divide_first",
        "Dividing before clipping would put {list} inside the NDC cube although it lies outside the view volume.",
        "Eine Division vor dem Clipping brächte {list} in den NDC-Würfel, obwohl es außerhalb des Sichtbereichs liegt.",
    ),
    e(
        "clip.hom.sum.w_nonpositive",
        "A vertex has w ≤ 0 (behind the eye): only clipping before the divide removes the part behind the eye correctly.",
        "Ein Eckpunkt hat w ≤ 0 (hinter dem Auge): nur Clipping vor der Division entfernt den Teil hinter dem Auge richtig.",
    ),
    // Homogeneous presets.
    e(
        "clip.preset.hom.worked",
        "Worked example: triangle out through R and T",
        "Rechenbeispiel: Dreieck ragt über R und T hinaus",
    ),
    e(
        "clip.preset.hom.point_inside",
        "A point inside",
        "Ein Punkt innen",
    ),
    e(
        "clip.preset.hom.point_behind",
        "A point behind the eye (w < 0)",
        "Ein Punkt hinter dem Auge (w < 0)",
    ),
    e(
        "clip.preset.hom.segment_near",
        "A segment through the near plane",
        "Eine Strecke durch die vordere Ebene",
    ),
    e(
        "clip.preset.hom.segment_behind",
        "A segment from w = 1 to w = −1",
        "Eine Strecke von w = 1 nach w = −1",
    ),
    e(
        "clip.preset.hom.triangle_inside",
        "A triangle inside",
        "Ein Dreieck innen",
    ),
    e(
        "clip.preset.hom.triangle_outside",
        "A triangle outside R",
        "Ein Dreieck außerhalb von R",
    ),
    e(
        "clip.preset.hom.triangle_near",
        "A triangle through the near plane",
        "Ein Dreieck durch die vordere Ebene",
    ),
    e(
        "clip.preset.hom.triangle_behind",
        "A triangle with a vertex behind the eye",
        "Ein Dreieck mit einem Eckpunkt hinter dem Auge",
    ),
];
