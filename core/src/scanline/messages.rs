//! Texts of the scanline traces and errors, in English and German.

use crate::i18n::{Entry, e};

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "scanline.err.too_few",
        "a polygon needs at least 3 vertices, got {n}",
        "ein Polygon braucht mindestens 3 Eckpunkte, angegeben sind {n}",
    ),
    e(
        "scanline.err.too_many",
        "at most {max} vertices are accepted, got {n}",
        "höchstens {max} Eckpunkte sind erlaubt, angegeben sind {n}",
    ),
    e(
        "scanline.err.out_of_range",
        "vertex {vertex}: coordinate {value} is outside the range ±{max}",
        "Eckpunkt {vertex}: die Koordinate {value} liegt außerhalb des Bereichs ±{max}",
    ),
    e(
        "scanline.err.not_integer",
        "vertex {vertex}: coordinate '{text}' is not an integer; the scanline fill takes integer vertices",
        "Eckpunkt {vertex}: die Koordinate '{text}' ist keine ganze Zahl; die Scanline-Füllung nimmt ganzzahlige Eckpunkte",
    ),
    e(
        "scanline.err.malformed",
        "vertex {vertex}: '{text}' is not of the form X,Y with two integers",
        "Eckpunkt {vertex}: '{text}' hat nicht die Form X,Y mit zwei ganzen Zahlen",
    ),
    e(
        "scanline.err.colour_count",
        "{got} colours given for {expected} vertices",
        "{got} Farben angegeben für {expected} Eckpunkte",
    ),
    e(
        "scanline.err.bad_colour",
        "colour {vertex}: '{text}' is not three numbers R,G,B in [0, 1]",
        "Farbe {vertex}: '{text}' sind nicht drei Zahlen R,G,B in [0, 1]",
    ),
    e(
        "scanline.err.too_many_rows",
        "the polygon spans {n} scanlines; a trace holds at most {max} (the untraced fill takes any size)",
        "das Polygon überdeckt {n} Scanlines; eine Tabelle fasst höchstens {max} (die Füllung ohne Tabelle nimmt jede Größe)",
    ),
    e(
        "scanline.err.too_many_entries",
        "the trace would hold {n} AET entries; at most {max} (the untraced fill takes any size)",
        "die Tabelle hätte {n} Einträge in der AET; höchstens {max} (die Füllung ohne Tabelle nimmt jede Größe)",
    ),
    e(
        "scanline.err.buffer_size",
        "the pixel buffer holds {got} pixels, {width}×{height} needs {needed}",
        "der Pixelpuffer fasst {got} Pixel, {width}×{height} braucht {needed}",
    ),
    e(
        "scanline.title",
        "Scanline polygon fill (ET and AET)",
        "Scanline-Polygonfüllung (ET und AET)",
    ),
    e("scanline.table", "Scanlines", "Scanlines"),
    e("scanline.et", "Edge table (ET)", "Kantentabelle (ET)"),
    e(
        "scanline.dropped",
        "Dropped horizontal edges",
        "Verworfene waagerechte Kanten",
    ),
    e(
        "scanline.aet",
        "Active edge table (AET) per scanline",
        "Aktive Kantentabelle (AET) je Scanline",
    ),
    e(
        "scanline.aet_before",
        "AET before sorting",
        "AET vor dem Sortieren",
    ),
    e(
        "scanline.aet_sorted",
        "AET sorted by s_x",
        "AET nach s_x sortiert",
    ),
    e(
        "scanline.updates",
        "Updating x and k",
        "Fortschreiben von x und k",
    ),
    e("scanline.col.taken_in", "taken in", "aufgenommen"),
    e("scanline.col.removed", "removed", "entfernt"),
    e("scanline.col.aet", "AET order", "AET-Reihenfolge"),
    e("scanline.col.intersections", "s_x → p_x", "s_x → p_x"),
    e("scanline.col.spans", "spans", "Spans"),
    e("scanline.col.pixels", "pixels", "Pixel"),
    e(
        "scanline.col.difference",
        "difference (− missing, + extra)",
        "Abweichung (− fehlt, + zu viel)",
    ),
    e("scanline.col.sx_dec", "s_x (decimal)", "s_x (dezimal)"),
    e("scanline.col.case", "case", "Fall"),
    e("scanline.col.colour", "colour", "Farbe"),
    e("scanline.col.from", "from", "von"),
    e("scanline.col.to", "to", "nach"),
    e("scanline.var.pixels", "pixels", "Pixel"),
    e(
        "scanline.code.et",
        "for each edge with Δy ≠ 0: ID, x = x(y_min), k = 0, y_min, y_max, dx = ⌊Δx/Δy⌋, rx = Δx − dx·Δy, Δy   (drop horizontal edges)",
        "für jede Kante mit Δy ≠ 0: ID, x = x(y_min), k = 0, y_min, y_max, dx = ⌊Δx/Δy⌋, rx = Δx − dx·Δy, Δy   (waagerechte Kanten verwerfen)",
    ),
    e(
        "scanline.code.sort_et",
        "sort the ET by (y_min, x, Δx/Δy)",
        "ET sortieren nach (y_min, x, Δx/Δy)",
    ),
    e(
        "scanline.code.init",
        "y ← y_min of the first ET edge;  AET ← ∅",
        "y ← y_min der ersten Kante der ET;  AET ← ∅",
    ),
    e(
        "scanline.code.loop",
        "while ET ≠ ∅ or AET ≠ ∅:",
        "solange ET ≠ ∅ oder AET ≠ ∅:",
    ),
    e(
        "scanline.code.take_in",
        "    move the ET edges with y_min = y into the AET",
        "    Kanten der ET mit y_min = y in die AET übernehmen",
    ),
    e(
        "scanline.code.remove",
        "    remove the AET edges with y_max = y",
        "    Kanten der AET mit y_max = y entfernen",
    ),
    e(
        "scanline.code.remove_after",
        "    remove the AET edges with y_max = y    (after drawing: wrong)",
        "    Kanten der AET mit y_max = y entfernen    (nach dem Zeichnen: falsch)",
    ),
    e(
        "scanline.code.sort",
        "    sort the AET by s_x = x + k/Δy (ties by Δx/Δy)",
        "    AET nach s_x = x + k/Δy sortieren (bei Gleichheit nach Δx/Δy)",
    ),
    e(
        "scanline.code.fill",
        "    for each pair (l, r) of the AET: set the pixels ⌈s_l⌉ … ⌈s_r⌉ − 1 of row y",
        "    für jedes Paar (l, r) der AET: Pixel ⌈s_l⌉ … ⌈s_r⌉ − 1 der Zeile y setzen",
    ),
    e(
        "scanline.code.fill_closed",
        "    for each pair (l, r): set ⌈s_l⌉ … ⌊s_r⌋; also the top vertices of the removed edges and the horizontal edges on y",
        "    für jedes Paar (l, r): ⌈s_l⌉ … ⌊s_r⌋ setzen; dazu die oberen Endpunkte der entfernten Kanten und die waagerechten Kanten auf y",
    ),
    e(
        "scanline.code.next",
        "    y ← y + 1;  for each AET edge:",
        "    y ← y + 1;  für jede Kante der AET:",
    ),
    e(
        "scanline.code.case_a",
        "        if k + rx < Δy:  x ← x + dx;  k ← k + rx",
        "        falls k + rx < Δy:  x ← x + dx;  k ← k + rx",
    ),
    e(
        "scanline.code.case_b",
        "        else:  x ← x + dx + 1;  k ← k + rx − Δy",
        "        sonst:  x ← x + dx + 1;  k ← k + rx − Δy",
    ),
    e(
        "scanline.msg.row",
        "Scanline y = {y}: take in {taken}, remove {removed}; sorted AET {aet}; spans {spans}; pixels set: {pixels}.",
        "Scanline y = {y}: aufnehmen {taken}, entfernen {removed}; sortierte AET {aet}; Spans {spans}; gesetzte Pixel: {pixels}.",
    ),
    e(
        "scanline.msg.row_after",
        "Scanline y = {y}: take in {taken}; sorted AET {aet}; spans {spans}; pixels set: {pixels}; only then remove {removed}.",
        "Scanline y = {y}: aufnehmen {taken}; sortierte AET {aet}; Spans {spans}; gesetzte Pixel: {pixels}; erst dann entfernen {removed}.",
    ),
    e(
        "scanline.msg.row_after_wrong",
        "Scanline y = {y}: take in {taken}; sorted AET {aet}; spans {spans}; pixels set: {pixels}; only then remove {removed}. Wrong: missing {missing}, extra {extra}.",
        "Scanline y = {y}: aufnehmen {taken}; sortierte AET {aet}; Spans {spans}; gesetzte Pixel: {pixels}; erst dann entfernen {removed}. Falsch: es fehlen {missing}, zu viel {extra}.",
    ),
    e(
        "scanline.ev.take_in",
        "Move {ids} from the ET into the AET (y_min = {y}).",
        "{ids} aus der ET in die AET übernehmen (y_min = {y}).",
    ),
    e(
        "scanline.ev.take_none",
        "No ET edge starts at y = {y}.",
        "Keine Kante der ET beginnt bei y = {y}.",
    ),
    e(
        "scanline.ev.remove",
        "Remove {ids} (y_max = {y}) before drawing.",
        "{ids} (y_max = {y}) vor dem Zeichnen entfernen.",
    ),
    e(
        "scanline.ev.remove_after",
        "Remove {ids} (y_max = {y}) only now, after drawing: too late.",
        "{ids} (y_max = {y}) erst jetzt, nach dem Zeichnen, entfernen: zu spät.",
    ),
    e(
        "scanline.ev.remove_none",
        "No AET edge ends at y = {y}.",
        "Keine Kante der AET endet bei y = {y}.",
    ),
    e(
        "scanline.ev.sort",
        "Sort the AET by s_x ({sx}): {aet}.",
        "AET nach s_x sortieren ({sx}): {aet}.",
    ),
    e(
        "scanline.ev.span",
        "Pair {l}, {r}: set ⌈{sl}⌉ = {xl} … ⌈{sr}⌉ − 1 = {xr}.",
        "Paar {l}, {r}: ⌈{sl}⌉ = {xl} … ⌈{sr}⌉ − 1 = {xr} setzen.",
    ),
    e(
        "scanline.ev.span_empty",
        "Pair {l}, {r}: ⌈{sl}⌉ = {xl} > ⌈{sr}⌉ − 1 = {xr}, no pixel.",
        "Paar {l}, {r}: ⌈{sl}⌉ = {xl} > ⌈{sr}⌉ − 1 = {xr}, kein Pixel.",
    ),
    e(
        "scanline.ev.span_closed",
        "Pair {l}, {r}: set ⌈{sl}⌉ = {xl} … ⌊{sr}⌋ = {xr}.",
        "Paar {l}, {r}: ⌈{sl}⌉ = {xl} … ⌊{sr}⌋ = {xr} setzen.",
    ),
    e(
        "scanline.ev.span_closed_empty",
        "Pair {l}, {r}: ⌈{sl}⌉ = {xl} > ⌊{sr}⌋ = {xr}, no pixel.",
        "Paar {l}, {r}: ⌈{sl}⌉ = {xl} > ⌊{sr}⌋ = {xr}, kein Pixel.",
    ),
    e(
        "scanline.ev.top",
        "Closed rule: the top vertex of edge {id} at x = {x} lies on the boundary.",
        "Geschlossene Regel: der obere Endpunkt von Kante {id} bei x = {x} liegt auf dem Rand.",
    ),
    e(
        "scanline.ev.horizontal",
        "Closed rule: the horizontal edge {id} covers x = {xl} … {xr}.",
        "Geschlossene Regel: die waagerechte Kante {id} überdeckt x = {xl} … {xr}.",
    ),
    e(
        "scanline.ev.unpaired",
        "Odd number of intersections: edge {id} has no partner.",
        "Ungerade Anzahl von Schnittpunkten: Kante {id} hat keinen Partner.",
    ),
    e(
        "scanline.ev.wrong",
        "Compared with removing before drawing: missing {missing}, extra {extra}.",
        "Verglichen mit dem Entfernen vor dem Zeichnen: es fehlen {missing}, zu viel {extra}.",
    ),
    e(
        "scanline.ev.next",
        "Next scanline y = {y}: update x and k of every AET edge.",
        "Nächste Scanline y = {y}: x und k jeder Kante der AET fortschreiben.",
    ),
    e(
        "scanline.ev.done",
        "ET and AET are empty after y = {y}: done.",
        "ET und AET sind nach y = {y} leer: fertig.",
    ),
    e(
        "scanline.ev.update_a",
        "Edge {id}: k + rx = {k0} + {rx} = {sum} < Δy = {dy}: x = {x0} + {dx} = {x}, k = {k}.",
        "Kante {id}: k + rx = {k0} + {rx} = {sum} < Δy = {dy}: x = {x0} + {dx} = {x}, k = {k}.",
    ),
    e(
        "scanline.ev.update_b",
        "Edge {id}: k + rx = {k0} + {rx} = {sum} ≥ Δy = {dy}: x = {x0} + {dx} + 1 = {x}, k = {sum} − {dy} = {k}.",
        "Kante {id}: k + rx = {k0} + {rx} = {sum} ≥ Δy = {dy}: x = {x0} + {dx} + 1 = {x}, k = {sum} − {dy} = {k}.",
    ),
    e(
        "scanline.sum.pixels_half_open",
        "{n} pixels on {rows} scanlines (half-open rule: ⌈s_l⌉ … ⌈s_r⌉ − 1).",
        "{n} Pixel auf {rows} Scanlines (halboffene Regel: ⌈s_l⌉ … ⌈s_r⌉ − 1).",
    ),
    e(
        "scanline.sum.pixels_closed",
        "{n} pixels on {rows} scanlines (closed rule: inside or on the boundary).",
        "{n} Pixel auf {rows} Scanlines (geschlossene Regel: innen oder auf dem Rand).",
    ),
    e(
        "scanline.sum.dropped",
        "Horizontal edges dropped from the ET: {ids}.",
        "Aus der ET verworfene waagerechte Kanten: {ids}.",
    ),
    e(
        "scanline.sum.after_wrong",
        "Removing after drawing gets {n} scanlines wrong: y = {ys}.",
        "Entfernen nach dem Zeichnen macht {n} Scanlines falsch: y = {ys}.",
    ),
    e(
        "scanline.sum.after_same",
        "Removing after drawing happens to give the same pixels for this polygon.",
        "Entfernen nach dem Zeichnen ergibt bei diesem Polygon zufällig dieselben Pixel.",
    ),
    e(
        "scanline.sum.gouraud",
        "Colours interpolated along the edges, then along each span (Gouraud).",
        "Farben entlang der Kanten, dann entlang jeder Spanne interpoliert (Gouraud).",
    ),
    e(
        "scanline.sum.omitted",
        "{n} pixels: too many to list one by one; the spans of each scanline describe them.",
        "{n} Pixel: zu viele für eine Einzelliste; die Spans jeder Scanline beschreiben sie.",
    ),
    e("scanline.preset.exam", "Exam polygon", "Klausurpolygon"),
    e("scanline.preset.triangle", "Triangle", "Dreieck"),
    e(
        "scanline.preset.concave",
        "Concave polygon",
        "Konkaves Polygon",
    ),
    e(
        "scanline.preset.star",
        "Star (pentagram)",
        "Stern (Pentagramm)",
    ),
    e(
        "scanline.preset.self_intersecting",
        "Self-intersecting (bow tie)",
        "Selbstüberschneidend (Fliege)",
    ),
    e(
        "scanline.preset.horizontal",
        "Horizontal edges",
        "Waagerechte Kanten",
    ),
    e(
        "scanline.preset.vertex_on_scanline",
        "Vertex on a scanline",
        "Eckpunkt auf einer Scanline",
    ),
    e(
        "scanline.preset.pitfall",
        "Pitfall: removing after drawing",
        "Falle: Entfernen nach dem Zeichnen",
    ),
    e(
        "scanline.preset.gouraud_triangle",
        "Gouraud triangle (RGB)",
        "Gouraud-Dreieck (RGB)",
    ),
    e(
        "scanline.preset.gouraud_quad",
        "Gouraud square (black and white corners)",
        "Gouraud-Quadrat (schwarze und weiße Ecken)",
    ),
    e(
        "scanline.preset.gouraud_diamond",
        "Gouraud square turned by 45°",
        "Gouraud-Quadrat um 45° gedreht",
    ),
];
