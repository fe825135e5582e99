//! The texts of the trainer, English and German.

use crate::i18n::{Entry, e};

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e("trainer.level.warm_up", "warm-up", "Aufwärmen"),
    e("trainer.level.exam", "exam", "Klausur"),
    e("trainer.level.tricky", "tricky", "knifflig"),
    e(
        "trainer.exact",
        "Give integers and fractions exactly.",
        "Geben Sie ganze Zahlen und Brüche exakt an.",
    ),
    e(
        "trainer.places",
        "Give values that are not exact as decimals to {places} places or as fractions.",
        "Geben Sie nicht exakte Werte als Dezimalzahl mit {places} Nachkommastellen oder als Bruch an.",
    ),
    e(
        "trainer.q.bresenham",
        "Rasterise the line from P₀ = {p0} to P₁ = {p1} with the midpoint algorithm (Bresenham); a tie d = 0 steps NE. Fill in one row per pixel.",
        "Rastern Sie die Strecke von P₀ = {p0} nach P₁ = {p1} mit dem Mittelpunktverfahren (Bresenham); im Grenzfall d = 0 geht der Schritt nach NE. Tragen Sie je Pixel eine Zeile ein.",
    ),
    e(
        "trainer.q.bresenham.e",
        "Rasterise the line from P₀ = {p0} to P₁ = {p1} with the midpoint algorithm (Bresenham); a tie d = 0 steps E. Fill in one row per pixel.",
        "Rastern Sie die Strecke von P₀ = {p0} nach P₁ = {p1} mit dem Mittelpunktverfahren (Bresenham); im Grenzfall d = 0 geht der Schritt nach E. Tragen Sie je Pixel eine Zeile ein.",
    ),
    e(
        "trainer.q.scanline",
        "Fill the polygon {polygon} with the scanline algorithm (spans ⌈s_l⌉ … ⌈s_r⌉ − 1). Edge i runs from P_i to P_i+1, the last back to P1. Fill in the edge table (ET) and, per scanline, the AET, the spans and the pixels.",
        "Füllen Sie das Polygon {polygon} mit dem Scanline-Verfahren (Spans ⌈s_l⌉ … ⌈s_r⌉ − 1). Kante i läuft von P_i nach P_i+1, die letzte zurück nach P1. Tragen Sie die Kantentabelle (ET) und je Scanline die AET, die Spans und die Pixel ein.",
    ),
    e(
        "trainer.q.scanline.closed",
        "Fill the polygon {polygon} with the scanline algorithm, counting every pixel inside or on the boundary. Edge i runs from P_i to P_i+1, the last back to P1. Fill in the edge table (ET) and, per scanline, the AET, the spans and the pixels.",
        "Füllen Sie das Polygon {polygon} mit dem Scanline-Verfahren; jedes Pixel innen oder auf dem Rand zählt. Kante i läuft von P_i nach P_i+1, die letzte zurück nach P1. Tragen Sie die Kantentabelle (ET) und je Scanline die AET, die Spans und die Pixel ein.",
    ),
    e(
        "trainer.q.clip_line",
        "Clip the segment from P1 = {p1} to P2 = {p2} against the window {window} with outcodes and window edge coordinates (WEC), edges in the order L, R, B, T.",
        "Clippen Sie die Strecke von P1 = {p1} nach P2 = {p2} am Fenster {window} mit Outcodes und Fensterkantenkoordinaten (WEC), Kanten in der Reihenfolge L, R, B, T.",
    ),
    e(
        "trainer.q.clip_line.lb",
        "Clip the segment from P1 = {p1} to P2 = {p2} against the window {window} with the p/q table of Liang–Barsky, edges in the order L, R, B, T.",
        "Clippen Sie die Strecke von P1 = {p1} nach P2 = {p2} am Fenster {window} mit der p/q-Tabelle von Liang–Barsky, Kanten in der Reihenfolge L, R, B, T.",
    ),
    e(
        "trainer.q.clip_polygon",
        "Clip the polygon {polygon} against the window {window} with Sutherland–Hodgman, edges in the order L, R, B, T. Write one row per polygon edge and clip edge.",
        "Clippen Sie das Polygon {polygon} am Fenster {window} mit Sutherland–Hodgman, Fensterkanten in der Reihenfolge L, R, B, T. Schreiben Sie je Polygonkante und Fensterkante eine Zeile.",
    ),
    e("trainer.prim.point", "the point", "den Punkt"),
    e("trainer.prim.segment", "the segment", "die Strecke"),
    e(
        "trainer.q.clip_homogeneous",
        "Clip {@primitive} {points}, given in homogeneous clip coordinates, against the view volume −w ≤ x, y, z ≤ w: window edge coordinates, outcodes, and for a segment the parameters α of the six planes.",
        "Clippen Sie {@primitive} {points} in homogenen Clip-Koordinaten am Sichtbereich −w ≤ x, y, z ≤ w: Fensterkantenkoordinaten, Outcodes und für eine Strecke die Parameter α der sechs Ebenen.",
    ),
    e(
        "trainer.q.wtv.up",
        "Map {points} from the window {window} to the viewport {viewport} (y axis up). Give the matrix and the image points.",
        "Bilden Sie {points} vom Fenster {window} auf den Viewport {viewport} ab (y-Achse nach oben). Geben Sie die Matrix und die Bildpunkte an.",
    ),
    e(
        "trainer.q.wtv.down",
        "Map {points} from the window {window} to the viewport {viewport} with the raster y axis pointing down. Give the matrix and the image points.",
        "Bilden Sie {points} vom Fenster {window} auf den Viewport {viewport} ab; die y-Achse des Rasters zeigt nach unten. Geben Sie die Matrix und die Bildpunkte an.",
    ),
    e(
        "trainer.q.wtv.letterbox",
        "Map {points} from the window {window} to the viewport {viewport} with the raster y axis pointing down, keeping the aspect ratio (letterbox, centred). Give the matrix and the image points.",
        "Bilden Sie {points} vom Fenster {window} auf den Viewport {viewport} ab; die y-Achse des Rasters zeigt nach unten, das Seitenverhältnis bleibt erhalten (Letterbox, zentriert). Geben Sie die Matrix und die Bildpunkte an.",
    ),
    e(
        "trainer.q.colour",
        "Convert the {from} colour {value} to {to}, step by step (hues in degrees).",
        "Rechnen Sie die {from}-Farbe {value} Schritt für Schritt nach {to} um (Farbtöne in Grad).",
    ),
    e(
        "trainer.q.colour.matrix",
        "Convert the {from} colour {value} to {to} with the rounded matrix XYZ → RGB with the rows {matrix}.",
        "Rechnen Sie die {from}-Farbe {value} mit der gerundeten Matrix XYZ → RGB mit den Zeilen {matrix} nach {to} um.",
    ),
    e(
        "trainer.q.phong",
        "Compute the Phong intensity at P = {p} with the normal n = {n}, {@lights} and the viewer at V = {v}: k_a = {ka}, k_d = {kd}, k_s = {ks}, exponent n = {shininess}, L_a = {la}, L_d = L_s = {ld}. The specular term is dropped where n̂·l̂ ≤ 0.",
        "Berechnen Sie die Phong-Intensität in P = {p} mit der Normalen n = {n}, {@lights} und dem Beobachterpunkt V = {v}: k_a = {ka}, k_d = {kd}, k_s = {ks}, Reflexionsexponent n = {shininess}, L_a = {la}, L_d = L_s = {ld}. Wo n̂·l̂ ≤ 0 ist, entfällt der spiegelnde Anteil.",
    ),
    e(
        "trainer.q.phong.keep",
        "Compute the Phong intensity at P = {p} with the normal n = {n}, {@lights} and the viewer at V = {v}: k_a = {ka}, k_d = {kd}, k_s = {ks}, exponent n = {shininess}, L_a = {la}, L_d = L_s = {ld}. Use the formula as written: the specular term stays even where n̂·l̂ ≤ 0.",
        "Berechnen Sie die Phong-Intensität in P = {p} mit der Normalen n = {n}, {@lights} und dem Beobachterpunkt V = {v}: k_a = {ka}, k_d = {kd}, k_s = {ks}, Reflexionsexponent n = {shininess}, L_a = {la}, L_d = L_s = {ld}. Rechnen Sie mit der Formel, wie sie dasteht: der spiegelnde Anteil bleibt auch, wo n̂·l̂ ≤ 0 ist.",
    ),
    e(
        "trainer.q.light1",
        "a point light at L = {l}",
        "einer Punktlichtquelle in L = {l}",
    ),
    e(
        "trainer.q.light2",
        "two point lights at L₁ = {l} and L₂ = {l2} (each with these intensities)",
        "zwei Punktlichtquellen in L₁ = {l} und L₂ = {l2} (jede mit diesen Intensitäten)",
    ),
    e(
        "trainer.q.vertex",
        "Follow the point {p} through the viewing transformation T_V and the perspective projection T_P: eye point V = {eye} looking at the origin, up (0, 1, 0), field of view 90°, near 1, far {far}, viewport {w} × {h} pixels.",
        "Verfolgen Sie den Punkt {p} durch die Betrachtungstransformation T_V und die perspektivische Projektion T_P: Beobachterpunkt V = {eye} mit Blick auf den Ursprung, oben (0, 1, 0), Öffnungswinkel 90°, near 1, far {far}, Viewport {w} × {h} Pixel.",
    ),
    e(
        "trainer.q.vertex.ortho",
        "Follow the point {p} through the viewing transformation T_V and the orthographic projection T_O: eye point V = {eye} looking at the origin, up (0, 1, 0), the view volume as high as a 90° frustum at the origin's distance, near 1, far {far}, viewport {w} × {h} pixels.",
        "Verfolgen Sie den Punkt {p} durch die Betrachtungstransformation T_V und die orthographische Projektion T_O: Beobachterpunkt V = {eye} mit Blick auf den Ursprung, oben (0, 1, 0), der Sichtbereich so hoch wie ein Pyramidenstumpf von 90° im Abstand des Ursprungs, near 1, far {far}, Viewport {w} × {h} Pixel.",
    ),
    e(
        "trainer.sheet.title",
        "Exercise sheet (seed {seed})",
        "Übungsblatt (Seed {seed})",
    ),
    e(
        "trainer.sheet.solutions",
        "Solutions (seed {seed})",
        "Lösungen (Seed {seed})",
    ),
    e("trainer.sheet.task", "Task", "Aufgabe"),
    e("trainer.sheet.et", "Edge table (ET)", "Kantentabelle (ET)"),
    e(
        "trainer.sheet.matrix",
        "Matrix of the mapping",
        "Matrix der Abbildung",
    ),
    e(
        "trainer.check.wrong",
        "{column}: expected {expected}, you wrote {got}.",
        "{column}: erwartet {expected}, Sie haben {got} geschrieben.",
    ),
    e(
        "trainer.check.empty",
        "{column}: expected {expected}, the cell is empty.",
        "{column}: erwartet {expected}, die Zelle ist leer.",
    ),
];
