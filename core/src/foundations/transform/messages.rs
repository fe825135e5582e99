//! The texts of the composed transformation and the normal transformation, in English and
//! German.

use crate::i18n::{Entry, e};

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e(
        "transform.title",
        "Composed transformation",
        "Zusammengesetzte Transformation",
    ),
    e(
        "normal.title",
        "Transforming a normal",
        "Transformation einer Normale",
    ),
    e(
        "transform.table.matrix",
        "M (composed)",
        "M (zusammengesetzt)",
    ),
    e(
        "normal.table.a",
        "A (upper 3×3 of M)",
        "A (oberer 3×3-Block von M)",
    ),
    e("normal.table.a_inverse", "A⁻¹", "A⁻¹"),
    e(
        "normal.table.normal_matrix",
        "(A⁻¹)ᵀ (normal matrix)",
        "(A⁻¹)ᵀ (Normalenmatrix)",
    ),
    e(
        "transform.err.empty",
        "no transformation given; write factors such as T(2,0,0) Rz(90) S(2,2,2)",
        "keine Transformation angegeben; Faktoren wie T(2,0,0) Rz(90) S(2,2,2) schreiben",
    ),
    e(
        "transform.err.unknown",
        "unknown transformation '{name}'; the factors are T(x,y,z), S(x,y,z), Rx(deg), Ry(deg), Rz(deg), R(ax,ay,az,deg)",
        "unbekannte Transformation '{name}'; die Faktoren sind T(x,y,z), S(x,y,z), Rx(Grad), Ry(Grad), Rz(Grad), R(ax,ay,az,Grad)",
    ),
    e(
        "transform.err.malformed",
        "cannot read '{text}': write a factor as Name(numbers), e.g. T(2,0,0) Rz(90)",
        "'{text}' ist nicht lesbar: einen Faktor als Name(Zahlen) schreiben, z. B. T(2,0,0) Rz(90)",
    ),
    e(
        "transform.err.arguments",
        "{op} takes {want} numbers, got {got}",
        "{op} nimmt {want} Zahlen, angegeben sind {got}",
    ),
    e(
        "transform.err.number",
        "'{text}' is not a number (write an integer, a decimal such as -0.25 or a fraction such as 1/3)",
        "'{text}' ist keine Zahl (erlaubt sind ganze Zahlen, Dezimalzahlen wie -0.25 und Brüche wie 1/3)",
    ),
    e(
        "transform.err.too_many",
        "at most {max} factors",
        "höchstens {max} Faktoren",
    ),
    e(
        "transform.err.zero_axis",
        "the rotation axis of R must not be the zero vector",
        "die Drehachse von R darf nicht der Nullvektor sein",
    ),
    e(
        "transform.err.dimension_point",
        "point must have {want} components, not {got}",
        "der Punkt muss {want} Komponenten haben, nicht {got}",
    ),
    e(
        "transform.err.dimension_normal",
        "normal must have {want} components, not {got}",
        "die Normale muss {want} Komponenten haben, nicht {got}",
    ),
    e(
        "transform.err.zero_normal",
        "the normal n is the zero vector",
        "die Normale n ist der Nullvektor",
    ),
    e(
        "transform.err.singular",
        "the upper 3×3 block of M is singular (det = 0, e.g. a scaling by 0): it has no inverse, so normals cannot be transformed",
        "der obere 3×3-Block von M ist singulär (det = 0, z. B. eine Skalierung mit 0): er hat keine Inverse, Normalen lassen sich nicht transformieren",
    ),
    e(
        "transform.code.0",
        "M = F₁ · F₂ · … · Fₙ;  P′ = M·P",
        "M = F₁ · F₂ · … · Fₙ;  P′ = M·P",
    ),
    e(
        "transform.code.1",
        "left to right: M ← M · F_k (F_k acts in the model's coordinates)",
        "von links nach rechts: M ← M · F_k (F_k wirkt in Modellkoordinaten)",
    ),
    e(
        "transform.code.2",
        "right to left: P ← F_k · P (F_k acts in world coordinates)",
        "von rechts nach links: P ← F_k · P (F_k wirkt in Weltkoordinaten)",
    ),
    e("transform.code.3", "P′ ← M · P", "P′ ← M · P"),
    e(
        "transform.code.4",
        "undo, the first factor first: M⁻¹ ← F_k⁻¹ · M⁻¹, P ← F_k⁻¹ · P; so M⁻¹ = Fₙ⁻¹ · … · F₁⁻¹",
        "rückgängig, der erste Faktor zuerst: M⁻¹ ← F_k⁻¹ · M⁻¹, P ← F_k⁻¹ · P; also M⁻¹ = Fₙ⁻¹ · … · F₁⁻¹",
    ),
    e("transform.table.inverse", "M⁻¹ (inverse)", "M⁻¹ (Inverse)"),
    e(
        "transform.msg.inverse_factor",
        "Undo factor {k}: {op}⁻¹ = {inverse} = {factor}, multiplied from the left: {product} = {value}; the point {before} goes back to {point}.",
        "Faktor {k} rückgängig machen: {op}⁻¹ = {inverse} = {factor}, von links multipliziert: {product} = {value}; der Punkt {before} geht zurück nach {point}.",
    ),
    e(
        "transform.msg.no_inverse",
        "{op} scales by 0: it flattens the model, so neither it nor M has an inverse.",
        "{op} skaliert mit 0: der Faktor drückt das Modell flach, also haben weder er noch M eine Inverse.",
    ),
    e(
        "transform.msg.inverse_check",
        "Check: M·M⁻¹ = I. M⁻¹ = {inverse} takes P′ = {image} back to {value} = P.",
        "Probe: M·M⁻¹ = I. M⁻¹ = {inverse} bringt P′ = {image} zurück nach {value} = P.",
    ),
    e(
        "transform.msg.inverse_check_failed",
        "Check failed: M·M⁻¹ is not I (rounding in a rotation by an angle without exact sine); M⁻¹ = {inverse} gives {value}.",
        "Probe misslungen: M·M⁻¹ ist nicht I (Rundung bei einer Drehung um einen Winkel ohne exakten Sinus); M⁻¹ = {inverse} ergibt {value}.",
    ),
    e(
        "normal.code.0",
        "M = F₁ · F₂ · … · Fₙ",
        "M = F₁ · F₂ · … · Fₙ",
    ),
    e(
        "normal.code.1",
        "M = F₁ · F₂ · … · Fₙ (running product)",
        "M = F₁ · F₂ · … · Fₙ (laufendes Produkt)",
    ),
    e(
        "normal.code.2",
        "A ← upper 3×3 block of M (the translation does not act on normals); N ← (A⁻¹)ᵀ",
        "A ← oberer 3×3-Block von M (die Translation wirkt nicht auf Normalen); N ← (A⁻¹)ᵀ",
    ),
    e("normal.code.3", "n′ ← N · n", "n′ ← N · n"),
    e("normal.code.4", "n̂′ ← n′ / |n′|", "n̂′ ← n′ / |n′|"),
    e(
        "normal.code.5",
        "pitfall: A · n is not the normal (unless A is a rotation times a uniform scaling)",
        "Falle: A · n ist nicht die Normale (außer A ist eine Drehung mal gleichmäßige Skalierung)",
    ),
    e(
        "transform.msg.reading",
        "M = {product}. Read right to left, every factor acts in world coordinates ({first_world} first); read left to right, every factor acts in the model's own, already moved coordinates ({first_model} first). Both readings give the same M.",
        "M = {product}. Von rechts nach links gelesen wirkt jeder Faktor in Weltkoordinaten (zuerst {first_world}); von links nach rechts gelesen wirkt jeder Faktor in den bereits bewegten Modellkoordinaten (zuerst {first_model}). Beide Lesarten ergeben dasselbe M.",
    ),
    e(
        "transform.msg.first_factor",
        "Factor {k}: {op} = {factor}; so far M = {value}.",
        "Faktor {k}: {op} = {factor}; bisher M = {value}.",
    ),
    e(
        "transform.msg.factor",
        "Factor {k}: {op} = {factor}, multiplied from the right (in model coordinates): {product} = {value}.",
        "Faktor {k}: {op} = {factor}, von rechts multipliziert (in Modellkoordinaten): {product} = {value}.",
    ),
    e(
        "transform.msg.rodrigues",
        "Rotation about the axis a = {axis} through the origin (Rodrigues): R = cos θ I + (1 − cos θ) â âᵀ + sin θ [â]× with |a| = {len}, â = {hat}, θ = {angle}°, cos θ = {cos}, sin θ = {sin}; [â]× is the matrix of â × ·.",
        "Drehung um die Achse a = {axis} durch den Ursprung (Rodrigues): R = cos θ I + (1 − cos θ) â âᵀ + sin θ [â]× mit |a| = {len}, â = {hat}, θ = {angle}°, cos θ = {cos}, sin θ = {sin}; [â]× ist die Matrix von â × ·.",
    ),
    e(
        "transform.msg.vector",
        "w = 0: P is a vector (a direction); translations do not move it.",
        "w = 0: P ist ein Vektor (eine Richtung); Translationen verändern ihn nicht.",
    ),
    e(
        "transform.msg.point",
        "Right to left, in world coordinates: {op}·{before} = {value} (so far {applied}·P).",
        "Von rechts nach links, in Weltkoordinaten: {op}·{before} = {value} (bisher {applied}·P).",
    ),
    e(
        "transform.msg.result",
        "The same with the composed matrix: P′ = M·{point} = {value}.",
        "Dasselbe mit der zusammengesetzten Matrix: P′ = M·{point} = {value}.",
    ),
    e(
        "transform.msg.divide",
        "w = {w} is neither 0 nor 1: divide by w for the Cartesian point {value}.",
        "w = {w} ist weder 0 noch 1: durch w teilen ergibt den kartesischen Punkt {value}.",
    ),
    e(
        "transform.sum",
        "M = {matrix}; P′ = {value}",
        "M = {matrix}; P′ = {value}",
    ),
    e(
        "normal.msg.block",
        "Normals are directions: only the upper 3×3 block A of M acts on them; det A = {value} ≠ 0 is needed for the inverse.",
        "Normalen sind Richtungen: nur der obere 3×3-Block A von M wirkt auf sie; für die Inverse muss det A = {value} ≠ 0 sein.",
    ),
    e(
        "normal.msg.normal_matrix",
        "A⁻¹ = {inverse}; the normal matrix is its transpose (A⁻¹)ᵀ = {value}.",
        "A⁻¹ = {inverse}; die Normalenmatrix ist ihre Transponierte (A⁻¹)ᵀ = {value}.",
    ),
    e(
        "normal.msg.normal",
        "The transformed normal n′ = (A⁻¹)ᵀ·{n} = {value}.",
        "Die transformierte Normale n′ = (A⁻¹)ᵀ·{n} = {value}.",
    ),
    e(
        "normal.msg.unit",
        "Normalise again (the transformation changes lengths): |n′| = {len}, n̂′ = {value}.",
        "Erneut normieren (die Transformation ändert Längen): |n′| = {len}, n̂′ = {value}.",
    ),
    e(
        "normal.msg.pitfall",
        "Pitfall: transforming the normal like a point gives A n = {value}, which is wrong here. A tangent t = {t} of the surface becomes A t = {at}: n′·(A t) = {right} (perpendicular), but (A n)·(A t) = {wrong_dot}.",
        "Falle: die Normale wie einen Punkt zu transformieren ergibt A n = {value}, hier falsch. Eine Tangente t = {t} der Fläche wird zu A t = {at}: n′·(A t) = {right} (senkrecht), aber (A n)·(A t) = {wrong_dot}.",
    ),
    e(
        "normal.msg.pitfall_same",
        "Pitfall check: A n = {value} points the same way as n′ here (A is a rotation times a uniform scaling), but not in general; a tangent t = {t} becomes A t = {at} and n′·(A t) = {right}.",
        "Prüfung der Falle: A n = {value} zeigt hier in dieselbe Richtung wie n′ (A ist eine Drehung mal gleichmäßige Skalierung), im Allgemeinen aber nicht; eine Tangente t = {t} wird zu A t = {at} und n′·(A t) = {right}.",
    ),
    e(
        "transform.preset.course",
        "T(2,0,0)·Rz(90)·S(2,2,2)",
        "T(2,0,0)·Rz(90)·S(2,2,2)",
    ),
    e(
        "transform.preset.order",
        "The other order: S·Rz·T",
        "Die andere Reihenfolge: S·Rz·T",
    ),
    e(
        "transform.preset.vector",
        "A vector (w = 0)",
        "Ein Vektor (w = 0)",
    ),
    e(
        "transform.preset.axis",
        "About the axis (1,1,1) by 120°",
        "Um die Achse (1,1,1) um 120°",
    ),
    e(
        "normal.preset.stretch",
        "Non-uniform scaling: M n is wrong",
        "Ungleichmäßige Skalierung: M n ist falsch",
    ),
    e(
        "normal.preset.rotation",
        "A rotation: M n happens to be right",
        "Eine Drehung: M n ist zufällig richtig",
    ),
    e(
        "normal.sum",
        "n′ = {value}; n̂′ = {unit}",
        "n′ = {value}; n̂′ = {unit}",
    ),
];
