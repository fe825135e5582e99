//! Texts of the colour module, English and German.

use crate::i18n::{Entry, e};

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    // Titles, tables, columns.
    e("colour.title", "Colour conversion", "Farbumrechnung"),
    e("colour.spectral.title", "Spectral colour", "Spektralfarbe"),
    e("colour.table", "Hand computation", "Rechnung von Hand"),
    e(
        "colour.models",
        "The colour in every model",
        "Die Farbe in jedem Farbmodell",
    ),
    e("colour.col.leg", "conversion", "Umrechnung"),
    e("colour.col.quantity", "quantity", "Größe"),
    e("colour.col.formula", "formula", "Formel"),
    e(
        "colour.col.substituted",
        "numbers substituted",
        "eingesetzt",
    ),
    e("colour.col.value", "value", "Wert"),
    e("colour.col.model", "model", "Farbmodell"),
    e("colour.col.components", "components", "Komponenten"),
    e(
        "colour.matrix.rgb_from_xyz",
        "Matrix XYZ → RGB",
        "Matrix XYZ → RGB",
    ),
    e(
        "colour.matrix.xyz_from_rgb",
        "Matrix RGB → XYZ",
        "Matrix RGB → XYZ",
    ),
    e(
        "colour.space.cie_rgb",
        "CIE 1931 RGB (white E)",
        "CIE-1931-RGB (Weißpunkt E)",
    ),
    e(
        "colour.space.srgb",
        "sRGB (D65, with transfer function)",
        "sRGB (D65, mit Übertragungsfunktion)",
    ),
    e(
        "colour.space.srgb_linear",
        "linear sRGB (D65)",
        "lineares sRGB (D65)",
    ),
    e(
        "colour.space.custom",
        "user-entered matrix",
        "eigene Matrix",
    ),
    // Pseudocode.
    e(
        "colour.code.input",
        "check the input: every component in its range",
        "Eingabe prüfen: jede Komponente in ihrem Bereich",
    ),
    e(
        "colour.code.clip",
        "setting \"clip\": clip each RGB channel to [0, 1]",
        "Einstellung „abschneiden“: jeden RGB-Kanal auf [0, 1] begrenzen",
    ),
    e("colour.code.rgb_cmy.0", "RGB → CMY:", "RGB → CMY:"),
    e(
        "colour.code.rgb_cmy.1",
        "(C, M, Y) ← (1 − R, 1 − G, 1 − B)",
        "(C, M, Y) ← (1 − R, 1 − G, 1 − B)",
    ),
    e("colour.code.cmy_rgb.0", "CMY → RGB:", "CMY → RGB:"),
    e(
        "colour.code.cmy_rgb.1",
        "(R, G, B) ← (1 − C, 1 − M, 1 − Y)",
        "(R, G, B) ← (1 − C, 1 − M, 1 − Y)",
    ),
    e("colour.code.rgb_cmyk.0", "RGB → CMYK:", "RGB → CMYK:"),
    e("colour.code.cmy_cmyk.0", "CMY → CMYK:", "CMY → CMYK:"),
    e("colour.code.cmyk.k", "K ← min(C, M, Y)", "K ← min(C, M, Y)"),
    e(
        "colour.code.cmyk.black",
        "if K = 1: C′, M′, Y′ ← 0 (black)",
        "falls K = 1: C′, M′, Y′ ← 0 (Schwarz)",
    ),
    e(
        "colour.code.cmyk.sub",
        "else C′ ← C − K;  M′ ← M − K;  Y′ ← Y − K",
        "sonst C′ ← C − K;  M′ ← M − K;  Y′ ← Y − K",
    ),
    e(
        "colour.code.cmyk.norm",
        "else C′ ← (C − K)/(1 − K);  M′ ← (M − K)/(1 − K);  Y′ ← (Y − K)/(1 − K)",
        "sonst C′ ← (C − K)/(1 − K);  M′ ← (M − K)/(1 − K);  Y′ ← (Y − K)/(1 − K)",
    ),
    e("colour.code.cmyk_rgb.0", "CMYK → RGB:", "CMYK → RGB:"),
    e(
        "colour.code.cmyk_rgb.sub",
        "R ← 1 − (C′ + K);  G ← 1 − (M′ + K);  B ← 1 − (Y′ + K)",
        "R ← 1 − (C′ + K);  G ← 1 − (M′ + K);  B ← 1 − (Y′ + K)",
    ),
    e(
        "colour.code.cmyk_rgb.norm",
        "R ← (1 − C′)·(1 − K);  G ← (1 − M′)·(1 − K);  B ← (1 − Y′)·(1 − K)",
        "R ← (1 − C′)·(1 − K);  G ← (1 − M′)·(1 − K);  B ← (1 − Y′)·(1 − K)",
    ),
    e("colour.code.cmyk_cmy.0", "CMYK → CMY:", "CMYK → CMY:"),
    e(
        "colour.code.cmyk_cmy.sub",
        "C ← C′ + K;  M ← M′ + K;  Y ← Y′ + K",
        "C ← C′ + K;  M ← M′ + K;  Y ← Y′ + K",
    ),
    e(
        "colour.code.cmyk_cmy.norm",
        "C ← C′·(1 − K) + K;  M ← M′·(1 − K) + K;  Y ← Y′·(1 − K) + K",
        "C ← C′·(1 − K) + K;  M ← M′·(1 − K) + K;  Y ← Y′·(1 − K) + K",
    ),
    e(
        "colour.code.maxmin",
        "max ← max(R, G, B);  min ← min(R, G, B)",
        "max ← max(R, G, B);  min ← min(R, G, B)",
    ),
    e(
        "colour.code.rgb_hls.0",
        "RGB → HLS (Foley):",
        "RGB → HLS (Foley):",
    ),
    e(
        "colour.code.rgb_hls.2",
        "L ← (max + min)/2",
        "L ← (max + min)/2",
    ),
    e(
        "colour.code.rgb_hls.3",
        "if max = min: S ← 0, H undefined (grey; compute with H = 0)",
        "falls max = min: S ← 0, H undefiniert (Grau; rechne mit H = 0)",
    ),
    e(
        "colour.code.rgb_hls.4",
        "else S ← (max − min)/(max + min) if L ≤ 0.5, else S ← (max − min)/(2 − max − min)",
        "sonst S ← (max − min)/(max + min) falls L ≤ 0,5, sonst S ← (max − min)/(2 − max − min)",
    ),
    e(
        "colour.code.hue.sector",
        "Δ ← max − min;  R = max: H′ ← (G − B)/Δ;  G = max: H′ ← 2 + (B − R)/Δ;  B = max: H′ ← 4 + (R − G)/Δ",
        "Δ ← max − min;  R = max: H′ ← (G − B)/Δ;  G = max: H′ ← 2 + (B − R)/Δ;  B = max: H′ ← 4 + (R − G)/Δ",
    ),
    e(
        "colour.code.hue.degrees",
        "H ← 60°·H′;  if H < 0: H ← H + 360°",
        "H ← 60°·H′;  falls H < 0: H ← H + 360°",
    ),
    e(
        "colour.code.hls_rgb.0",
        "HLS → RGB (Foley):",
        "HLS → RGB (Foley):",
    ),
    e(
        "colour.code.hls_rgb.1",
        "if S = 0: R ← G ← B ← L (grey; H is ignored)",
        "falls S = 0: R ← G ← B ← L (Grau; H wird ignoriert)",
    ),
    e(
        "colour.code.hls_rgb.2",
        "m2 ← L·(1 + S) if L ≤ 0.5, else m2 ← L + S − L·S;  m1 ← 2L − m2",
        "m2 ← L·(1 + S) falls L ≤ 0,5, sonst m2 ← L + S − L·S;  m1 ← 2L − m2",
    ),
    e(
        "colour.code.hls_rgb.3",
        "R ← value(m1, m2, H + 120°);  G ← value(m1, m2, H);  B ← value(m1, m2, H − 120°)",
        "R ← value(m1, m2, H + 120°);  G ← value(m1, m2, H);  B ← value(m1, m2, H − 120°)",
    ),
    e(
        "colour.code.hls_rgb.4",
        "value(n1, n2, h):  if h ≥ 360°: h ← h − 360°;  if h < 0°: h ← h + 360°",
        "value(n1, n2, h):  falls h ≥ 360°: h ← h − 360°;  falls h < 0°: h ← h + 360°",
    ),
    e(
        "colour.code.hls_rgb.5",
        "    h < 60°:  return n1 + (n2 − n1)·h/60°",
        "    h < 60°:  gib n1 + (n2 − n1)·h/60° zurück",
    ),
    e(
        "colour.code.hls_rgb.6",
        "    h < 180°: return n2",
        "    h < 180°: gib n2 zurück",
    ),
    e(
        "colour.code.hls_rgb.7",
        "    h < 240°: return n1 + (n2 − n1)·(240° − h)/60°",
        "    h < 240°: gib n1 + (n2 − n1)·(240° − h)/60° zurück",
    ),
    e(
        "colour.code.hls_rgb.8",
        "    otherwise: return n1",
        "    sonst: gib n1 zurück",
    ),
    e("colour.code.rgb_hsv.0", "RGB → HSV:", "RGB → HSV:"),
    e("colour.code.rgb_hsv.2", "V ← max", "V ← max"),
    e(
        "colour.code.rgb_hsv.3",
        "S ← (max − min)/max  (S ← 0 if max = 0)",
        "S ← (max − min)/max  (S ← 0 falls max = 0)",
    ),
    e(
        "colour.code.rgb_hsv.4",
        "if S = 0: H undefined (grey; compute with H = 0)",
        "falls S = 0: H undefiniert (Grau; rechne mit H = 0)",
    ),
    e("colour.code.hsv_rgb.0", "HSV → RGB:", "HSV → RGB:"),
    e(
        "colour.code.hsv_rgb.1",
        "if S = 0: R ← G ← B ← V (grey)",
        "falls S = 0: R ← G ← B ← V (Grau)",
    ),
    e(
        "colour.code.hsv_rgb.2",
        "h ← H/60°;  i ← ⌊h⌋;  f ← h − i",
        "h ← H/60°;  i ← ⌊h⌋;  f ← h − i",
    ),
    e(
        "colour.code.hsv_rgb.3",
        "p ← V·(1 − S);  q ← V·(1 − S·f);  t ← V·(1 − S·(1 − f))",
        "p ← V·(1 − S);  q ← V·(1 − S·f);  t ← V·(1 − S·(1 − f))",
    ),
    e(
        "colour.code.hsv_rgb.4",
        "(R, G, B) ← i = 0: (V, t, p);  1: (q, V, p);  2: (p, V, t);  3: (p, q, V);  4: (t, p, V);  5: (V, p, q)",
        "(R, G, B) ← i = 0: (V, t, p);  1: (q, V, p);  2: (p, V, t);  3: (p, q, V);  4: (t, p, V);  5: (V, p, q)",
    ),
    e("colour.code.rgb_hsi.0", "RGB → HSI:", "RGB → HSI:"),
    e(
        "colour.code.rgb_hsi.1",
        "I ← (R + G + B)/3",
        "I ← (R + G + B)/3",
    ),
    e(
        "colour.code.rgb_hsi.2",
        "if I = 0: S ← 0, H undefined (black)",
        "falls I = 0: S ← 0, H undefiniert (Schwarz)",
    ),
    e(
        "colour.code.rgb_hsi.3",
        "S ← 1 − min(R, G, B)/I",
        "S ← 1 − min(R, G, B)/I",
    ),
    e(
        "colour.code.rgb_hsi.4",
        "if S = 0: H undefined (grey; compute with H = 0)",
        "falls S = 0: H undefiniert (Grau; rechne mit H = 0)",
    ),
    e(
        "colour.code.rgb_hsi.5",
        "θ ← arccos( ½((R − G) + (R − B)) / √((R − G)² + (R − B)(G − B)) )",
        "θ ← arccos( ½((R − G) + (R − B)) / √((R − G)² + (R − B)(G − B)) )",
    ),
    e(
        "colour.code.rgb_hsi.6",
        "H ← θ if B ≤ G, else H ← 360° − θ",
        "H ← θ falls B ≤ G, sonst H ← 360° − θ",
    ),
    e("colour.code.hsi_rgb.0", "HSI → RGB:", "HSI → RGB:"),
    e(
        "colour.code.hsi_rgb.1",
        "if S = 0: R ← G ← B ← I (grey)",
        "falls S = 0: R ← G ← B ← I (Grau)",
    ),
    e(
        "colour.code.hsi_rgb.2",
        "sector RG: 0° ≤ H < 120°, H′ ← H;  GB: 120° ≤ H < 240°, H′ ← H − 120°;  BR: H′ ← H − 240°",
        "Sektor RG: 0° ≤ H < 120°, H′ ← H;  GB: 120° ≤ H < 240°, H′ ← H − 120°;  BR: H′ ← H − 240°",
    ),
    e(
        "colour.code.hsi_rgb.3",
        "the sector's weakest channel (RG: B, GB: R, BR: G) ← I·(1 − S)",
        "schwächster Kanal des Sektors (RG: B, GB: R, BR: G) ← I·(1 − S)",
    ),
    e(
        "colour.code.hsi_rgb.4",
        "the sector's first channel (RG: R, GB: G, BR: B) ← I·(1 + S·cos H′ / cos(60° − H′))",
        "erster Kanal des Sektors (RG: R, GB: G, BR: B) ← I·(1 + S·cos H′ / cos(60° − H′))",
    ),
    e(
        "colour.code.hsi_rgb.5",
        "the remaining channel ← 3I − (the other two)",
        "übriger Kanal ← 3I − (die beiden anderen)",
    ),
    e("colour.code.rgb_xyz.0", "RGB → XYZ:", "RGB → XYZ:"),
    e(
        "colour.code.rgb_xyz.1",
        "sRGB only: decode C ← C′/12.92 if C′ ≤ 0.04045, else ((C′ + 0.055)/1.055)^2.4",
        "nur sRGB: dekodieren C ← C′/12,92 falls C′ ≤ 0,04045, sonst ((C′ + 0,055)/1,055)^2,4",
    ),
    e(
        "colour.code.rgb_xyz.2",
        "(X, Y, Z) ← xyz_from_rgb · (R, G, B)",
        "(X, Y, Z) ← xyz_from_rgb · (R, G, B)",
    ),
    e("colour.code.xyz_rgb.0", "XYZ → RGB:", "XYZ → RGB:"),
    e(
        "colour.code.xyz_rgb.1",
        "(R, G, B) ← rgb_from_xyz · (X, Y, Z)",
        "(R, G, B) ← rgb_from_xyz · (X, Y, Z)",
    ),
    e(
        "colour.code.xyz_rgb.2",
        "sRGB only: encode C′ ← 12.92·C if C ≤ 0.0031308, else 1.055·C^(1/2.4) − 0.055",
        "nur sRGB: kodieren C′ ← 12,92·C falls C ≤ 0,0031308, sonst 1,055·C^(1/2,4) − 0,055",
    ),
    e(
        "colour.code.xyz_rgb.3",
        "a weight < 0 or > 1: the colour lies outside the gamut",
        "ein Gewicht < 0 oder > 1: die Farbe liegt außerhalb des Gamuts",
    ),
    e("colour.code.xyz_xyy.0", "XYZ → xyY:", "XYZ → xyY:"),
    e(
        "colour.code.xyz_xyy.1",
        "s ← X + Y + Z;  if s = 0 (black): x, y undefined, use the white point",
        "s ← X + Y + Z;  falls s = 0 (Schwarz): x, y undefiniert, nimm den Weißpunkt",
    ),
    e(
        "colour.code.xyz_xyy.2",
        "x ← X/s;  y ← Y/s;  Y stays",
        "x ← X/s;  y ← Y/s;  Y bleibt",
    ),
    e("colour.code.xyy_xyz.0", "xyY → XYZ:", "xyY → XYZ:"),
    e(
        "colour.code.xyy_xyz.1",
        "if y = 0 (only with Y = 0): black",
        "falls y = 0 (nur mit Y = 0): Schwarz",
    ),
    e(
        "colour.code.xyy_xyz.2",
        "X ← x·Y/y;  Z ← (1 − x − y)·Y/y",
        "X ← x·Y/y;  Z ← (1 − x − y)·Y/y",
    ),
    e(
        "colour.code.spectral.0",
        "look up x̄, ȳ, z̄ at λ (linear between the 1 nm rows)",
        "x̄, ȳ, z̄ bei λ nachschlagen (linear zwischen den 1-nm-Zeilen)",
    ),
    e(
        "colour.code.spectral.1",
        "s ← x̄ + ȳ + z̄;  x ← x̄/s;  y ← ȳ/s",
        "s ← x̄ + ȳ + z̄;  x ← x̄/s;  y ← ȳ/s",
    ),
    e(
        "colour.code.spectral.2",
        "(r̄, ḡ, b̄) ← rgb_from_xyz · (x̄, ȳ, z̄)   (CIE RGB)",
        "(r̄, ḡ, b̄) ← rgb_from_xyz · (x̄, ȳ, z̄)   (CIE-RGB)",
    ),
    e(
        "colour.code.spectral.3",
        "a negative weight: outside the CIE RGB triangle",
        "ein negatives Gewicht: außerhalb des CIE-RGB-Dreiecks",
    ),
    // Steps.
    e(
        "colour.msg.input.rgb",
        "Input RGB = {value} (0–255: {v255}); R, G, B ∈ [0, 1].",
        "Eingabe RGB = {value} (0–255: {v255}); R, G, B ∈ [0, 1].",
    ),
    e(
        "colour.msg.input.cmy",
        "Input CMY = {value}; C, M, Y ∈ [0, 1].",
        "Eingabe CMY = {value}; C, M, Y ∈ [0, 1].",
    ),
    e(
        "colour.msg.input.cmyk",
        "Input CMYK = {value}; C, M, Y, K ∈ [0, 1].",
        "Eingabe CMYK = {value}; C, M, Y, K ∈ [0, 1].",
    ),
    e(
        "colour.msg.input.hls",
        "Input HLS = {value}; H ∈ [0°, 360°), L and S ∈ [0, 1].",
        "Eingabe HLS = {value}; H ∈ [0°, 360°), L und S ∈ [0, 1].",
    ),
    e(
        "colour.msg.input.hsv",
        "Input HSV = {value}; H ∈ [0°, 360°), S and V ∈ [0, 1].",
        "Eingabe HSV = {value}; H ∈ [0°, 360°), S und V ∈ [0, 1].",
    ),
    e(
        "colour.msg.input.hsi",
        "Input HSI = {value}; H ∈ [0°, 360°), S and I ∈ [0, 1].",
        "Eingabe HSI = {value}; H ∈ [0°, 360°), S und I ∈ [0, 1].",
    ),
    e(
        "colour.msg.input.xyz",
        "Input XYZ = {value}; X, Y, Z ≥ 0.",
        "Eingabe XYZ = {value}; X, Y, Z ≥ 0.",
    ),
    e(
        "colour.msg.input.xyy",
        "Input xyY = {value}; x, y ∈ [0, 1] with x + y ≤ 1, Y ≥ 0.",
        "Eingabe xyY = {value}; x, y ∈ [0, 1] mit x + y ≤ 1, Y ≥ 0.",
    ),
    e(
        "colour.msg.input.grey",
        "S = 0: a grey. Its hue is undefined; the given H = {h} has no effect.",
        "S = 0: ein Grau (unbunt). Sein Farbton ist undefiniert; das angegebene H = {h} wirkt nicht.",
    ),
    e(
        "colour.msg.clip",
        "{c} = {from} is outside [0, 1]: clipped to {to}.",
        "{c} = {from} liegt außerhalb von [0, 1]: auf {to} begrenzt.",
    ),
    e(
        "colour.msg.result",
        "Result: {model} = {value}.",
        "Ergebnis: {model} = {value}.",
    ),
    e(
        "colour.msg.sub_from_one",
        "Subtract from white: {eq}",
        "Von Weiß abziehen: {eq}",
    ),
    e(
        "colour.msg.k",
        "Black is the common part of the three inks: {eq}",
        "Schwarz ist der gemeinsame Anteil der drei Farben: {eq}",
    ),
    e(
        "colour.msg.k_black",
        "K = 1: pure black, so C′ = M′ = Y′ = 0.",
        "K = 1: reines Schwarz, also C′ = M′ = Y′ = 0.",
    ),
    e(
        "colour.msg.k_sub",
        "Remove the black from the ink (undercolour removal): {eq}",
        "Schwarzanteil abziehen (Unterfarbenentfernung): {eq}",
    ),
    e(
        "colour.msg.k_norm",
        "Remove the black and rescale to what is left, 1 − K: {eq}",
        "Schwarzanteil abziehen und auf den Rest 1 − K umrechnen: {eq}",
    ),
    e(
        "colour.msg.cmyk_rgb",
        "Add the black back and subtract from white: {eq}",
        "Schwarz wieder hinzunehmen und von Weiß abziehen: {eq}",
    ),
    e(
        "colour.msg.cmyk_cmy",
        "Add the black back: {eq}",
        "Schwarz wieder hinzunehmen: {eq}",
    ),
    e(
        "colour.msg.max",
        "The largest channel: {eq}",
        "Der größte Kanal: {eq}",
    ),
    e(
        "colour.msg.min",
        "The smallest channel: {eq}",
        "Der kleinste Kanal: {eq}",
    ),
    e(
        "colour.msg.delta",
        "The spread of the channels: {eq}",
        "Die Spanne der Kanäle: {eq}",
    ),
    e(
        "colour.msg.max_channel",
        "{channel} is the largest channel (max = {max}), so the hue lies in the sector of {channel}.",
        "{channel} ist der größte Kanal (max = {max}), der Farbton liegt also im Sektor von {channel}.",
    ),
    e(
        "colour.msg.hue_sector",
        "The hue in sixths of the circle: {eq}",
        "Der Farbton in Sechsteln des Farbkreises: {eq}",
    ),
    e(
        "colour.msg.hue_degrees",
        "In degrees: {eq}",
        "In Grad: {eq}",
    ),
    e(
        "colour.msg.hue_negative",
        "H < 0, so add a full turn: {eq}",
        "H < 0, also eine volle Umdrehung addieren: {eq}",
    ),
    e(
        "colour.msg.hls.l",
        "Lightness, the mean of the largest and the smallest channel: {eq}",
        "Helligkeit, der Mittelwert aus größtem und kleinstem Kanal: {eq}",
    ),
    e(
        "colour.msg.grey_s",
        "max = min = {max}: a grey (achromatic), so S = 0.",
        "max = min = {max}: ein Grau (unbunt), also S = 0.",
    ),
    e(
        "colour.msg.hue_undefined",
        "S = 0: the hue H is undefined; by convention we compute with H = 0.",
        "S = 0: der Farbton H ist undefiniert; wir rechnen vereinbarungsgemäß mit H = 0.",
    ),
    e(
        "colour.msg.hls.s_low",
        "L = {l} ≤ 0.5, so the lower cone: {eq}",
        "L = {l} ≤ 0,5, also der untere Kegel: {eq}",
    ),
    e(
        "colour.msg.hls.s_high",
        "L = {l} > 0.5, so the upper cone: {eq}",
        "L = {l} > 0,5, also der obere Kegel: {eq}",
    ),
    e(
        "colour.msg.hls.grey",
        "S = 0: a grey, all channels equal L = {l}.",
        "S = 0: ein Grau, alle Kanäle gleich L = {l}.",
    ),
    e(
        "colour.msg.hls.m2_low",
        "L = {l} ≤ 0.5: {eq}",
        "L = {l} ≤ 0,5: {eq}",
    ),
    e(
        "colour.msg.hls.m2_high",
        "L = {l} > 0.5: {eq}",
        "L = {l} > 0,5: {eq}",
    ),
    e(
        "colour.msg.hls.m1",
        "The other end of the range: {eq}",
        "Das andere Ende des Bereichs: {eq}",
    ),
    e(
        "colour.msg.hls.h_arg",
        "The angle at which channel {c} is read: {eq}",
        "Der Winkel, an dem Kanal {c} abgelesen wird: {eq}",
    ),
    e(
        "colour.msg.hls.h_wrap",
        "Bring the angle into [0°, 360°): {eq}",
        "Den Winkel nach [0°, 360°) bringen: {eq}",
    ),
    e(
        "colour.msg.hls.rise",
        "h = {h}° < 60°: rising edge, {eq}",
        "h = {h}° < 60°: steigende Flanke, {eq}",
    ),
    e(
        "colour.msg.hls.top",
        "60° ≤ h = {h}° < 180°: the top, {eq}",
        "60° ≤ h = {h}° < 180°: das Maximum, {eq}",
    ),
    e(
        "colour.msg.hls.fall",
        "180° ≤ h = {h}° < 240°: falling edge, {eq}",
        "180° ≤ h = {h}° < 240°: fallende Flanke, {eq}",
    ),
    e(
        "colour.msg.hls.bottom",
        "h = {h}° ≥ 240°: the bottom, {eq}",
        "h = {h}° ≥ 240°: das Minimum, {eq}",
    ),
    e(
        "colour.msg.hsv.v",
        "The value is the largest channel: {eq}",
        "Der Hellwert ist der größte Kanal: {eq}",
    ),
    e(
        "colour.msg.hsv.black",
        "max = 0: black, so S = 0.",
        "max = 0: Schwarz, also S = 0.",
    ),
    e(
        "colour.msg.hsv.s",
        "Saturation relative to the value: {eq}",
        "Sättigung relativ zum Hellwert: {eq}",
    ),
    e(
        "colour.msg.hsv.grey",
        "S = 0: a grey, all channels equal V = {v}.",
        "S = 0: ein Grau, alle Kanäle gleich V = {v}.",
    ),
    e(
        "colour.msg.hsv.h6",
        "The hue in sixths of the circle: {eq}",
        "Der Farbton in Sechsteln des Farbkreises: {eq}",
    ),
    e(
        "colour.msg.hsv.i",
        "The sector: i = ⌊{h}⌋ = {i}.",
        "Der Sektor: i = ⌊{h}⌋ = {i}.",
    ),
    e(
        "colour.msg.hsv.f",
        "The position inside the sector: {eq}",
        "Die Lage im Sektor: {eq}",
    ),
    e(
        "colour.msg.hsv.p",
        "The smallest channel: {eq}",
        "Der kleinste Kanal: {eq}",
    ),
    e(
        "colour.msg.hsv.q",
        "The falling channel: {eq}",
        "Der fallende Kanal: {eq}",
    ),
    e(
        "colour.msg.hsv.t",
        "The rising channel: {eq}",
        "Der steigende Kanal: {eq}",
    ),
    e(
        "colour.msg.hsv.case",
        "Sector i = {i}: (R, G, B) = {names}.",
        "Sektor i = {i}: (R, G, B) = {names}.",
    ),
    e(
        "colour.msg.hsi.i",
        "Intensity, the mean of the channels: {eq}",
        "Intensität, der Mittelwert der Kanäle: {eq}",
    ),
    e(
        "colour.msg.hsi.black",
        "I = 0: black, so S = 0.",
        "I = 0: Schwarz, also S = 0.",
    ),
    e("colour.msg.hsi.s", "Saturation: {eq}", "Sättigung: {eq}"),
    e(
        "colour.msg.hsi.num",
        "Numerator of the arccos: {eq}",
        "Zähler des arccos: {eq}",
    ),
    e(
        "colour.msg.hsi.den",
        "Denominator of the arccos: {eq}",
        "Nenner des arccos: {eq}",
    ),
    e(
        "colour.msg.hsi.theta",
        "The angle from red: {eq}",
        "Der Winkel ab Rot: {eq}",
    ),
    e(
        "colour.msg.hsi.h_low",
        "B = {b} ≤ G = {g}, so H = θ: {eq}",
        "B = {b} ≤ G = {g}, also H = θ: {eq}",
    ),
    e(
        "colour.msg.hsi.h_high",
        "B = {b} > G = {g}, so H = 360° − θ: {eq}",
        "B = {b} > G = {g}, also H = 360° − θ: {eq}",
    ),
    e(
        "colour.msg.hsi.grey",
        "S = 0: a grey, all channels equal I = {i}.",
        "S = 0: ein Grau, alle Kanäle gleich I = {i}.",
    ),
    e(
        "colour.msg.hsi.sector",
        "Sector {sector}: {eq}",
        "Sektor {sector}: {eq}",
    ),
    e(
        "colour.msg.hsi.low",
        "The weakest channel of the sector: {eq}",
        "Der schwächste Kanal des Sektors: {eq}",
    ),
    e(
        "colour.msg.hsi.first",
        "The first channel of the sector: {eq}",
        "Der erste Kanal des Sektors: {eq}",
    ),
    e(
        "colour.msg.hsi.rest",
        "The sum is 3I: {eq}",
        "Die Summe ist 3I: {eq}",
    ),
    e(
        "colour.msg.decode_low",
        "{c} ≤ 0.04045, the linear piece: {eq}",
        "{c} ≤ 0,04045, der lineare Teil: {eq}",
    ),
    e(
        "colour.msg.decode_high",
        "{c} > 0.04045, the power piece: {eq}",
        "{c} > 0,04045, der Potenzteil: {eq}",
    ),
    e(
        "colour.msg.encode_low",
        "{c} ≤ 0.0031308, the linear piece: {eq}",
        "{c} ≤ 0,0031308, der lineare Teil: {eq}",
    ),
    e(
        "colour.msg.encode_high",
        "{c} > 0.0031308, the power piece: {eq}",
        "{c} > 0,0031308, der Potenzteil: {eq}",
    ),
    e(
        "colour.msg.matrix.cie",
        "The matrix of CIE 1931 RGB (primaries 700, 546.1, 435.8 nm, white E).",
        "Die Matrix von CIE-1931-RGB (Primärvalenzen 700 nm, 546,1 nm und 435,8 nm, Weißpunkt E).",
    ),
    e(
        "colour.msg.matrix.srgb",
        "The matrix of sRGB, computed from its primaries and D65; RGB is gamma-encoded.",
        "Die Matrix von sRGB, aus den Primärvalenzen und D65 berechnet; RGB ist gammakodiert.",
    ),
    e(
        "colour.msg.matrix.srgb_linear",
        "The matrix of linear sRGB, computed from its primaries and D65.",
        "Die Matrix von linearem sRGB, aus den Primärvalenzen und D65 berechnet.",
    ),
    e(
        "colour.msg.matrix.custom",
        "The user-entered matrix (its inverse is computed for the other direction).",
        "Die eingegebene Matrix (für die Gegenrichtung wird ihre Inverse berechnet).",
    ),
    e(
        "colour.msg.white_ok",
        "Check: white E, XYZ = {white}, gives RGB = {rgb} = (1, 1, 1). ✓",
        "Probe: Weißpunkt E, XYZ = {white}, ergibt RGB = {rgb} = (1, 1, 1). ✓",
    ),
    e(
        "colour.msg.white_ok_d65",
        "Check: white D65, XYZ = {white}, gives RGB = {rgb} = (1, 1, 1). ✓",
        "Probe: Weißpunkt D65, XYZ = {white}, ergibt RGB = {rgb} = (1, 1, 1). ✓",
    ),
    e(
        "colour.msg.white_wrong",
        "Warning: white XYZ = {white} gives RGB = {rgb}, not (1, 1, 1): the rows of the matrix do not sum to 1.",
        "Achtung: Weiß XYZ = {white} ergibt RGB = {rgb}, nicht (1, 1, 1): die Zeilensummen der Matrix sind nicht 1.",
    ),
    e(
        "colour.msg.white_back_ok",
        "Check: RGB = (1, 1, 1) gives XYZ = {xyz}, the white E {white}. ✓",
        "Probe: RGB = (1, 1, 1) ergibt XYZ = {xyz}, den Weißpunkt E {white}. ✓",
    ),
    e(
        "colour.msg.white_back_ok_d65",
        "Check: RGB = (1, 1, 1) gives XYZ = {xyz}, the white D65 {white}. ✓",
        "Probe: RGB = (1, 1, 1) ergibt XYZ = {xyz}, den Weißpunkt D65 {white}. ✓",
    ),
    e(
        "colour.msg.white_back_wrong",
        "Warning: RGB = (1, 1, 1) gives XYZ = {xyz}, not the white {white}.",
        "Achtung: RGB = (1, 1, 1) ergibt XYZ = {xyz}, nicht den Weißpunkt {white}.",
    ),
    e(
        "colour.msg.row",
        "Row {row} of the matrix times the vector: {eq}",
        "Zeile {row} der Matrix mal Vektor: {eq}",
    ),
    e(
        "colour.msg.gamut_negative",
        "{c} = {w} < 0: a negative amount of a primary. The colour lies outside the gamut of {space}.",
        "{c} = {w} < 0: ein negativer Anteil einer Primärvalenz. Die Farbe liegt außerhalb des Gamuts von {space}.",
    ),
    e(
        "colour.msg.gamut_above",
        "{c} = {w} > 1: brighter than the device can show. The colour lies outside the gamut of {space}.",
        "{c} = {w} > 1: heller als das Gerät darstellen kann. Die Farbe liegt außerhalb des Gamuts von {space}.",
    ),
    e(
        "colour.msg.gamut_inside",
        "All weights lie in [0, 1]: the colour is inside the gamut of {space}.",
        "Alle Gewichte liegen in [0, 1]: die Farbe liegt im Gamut von {space}.",
    ),
    e(
        "colour.msg.xyy.sum",
        "The sum of the tristimulus values: {eq}",
        "Die Summe der Farbwerte: {eq}",
    ),
    e(
        "colour.msg.xyy.black",
        "s = 0: black has no chromaticity; we use the white point ({x}, {y}).",
        "s = 0: Schwarz hat keine Farbart; wir nehmen den Weißpunkt ({x}, {y}).",
    ),
    e(
        "colour.msg.xyy.x",
        "Chromaticity x: {eq}",
        "Farbwertanteil x: {eq}",
    ),
    e(
        "colour.msg.xyy.y",
        "Chromaticity y: {eq}",
        "Farbwertanteil y: {eq}",
    ),
    e(
        "colour.msg.xyy.big_y",
        "The luminance Y stays as it is.",
        "Die Leuchtdichte Y bleibt unverändert.",
    ),
    e(
        "colour.msg.xyy.y0",
        "y = 0 and Y = 0: black, X = Y = Z = 0.",
        "y = 0 und Y = 0: Schwarz, X = Y = Z = 0.",
    ),
    e(
        "colour.msg.xyy.to_x",
        "Back from the chromaticity: {eq}",
        "Zurück aus der Farbart: {eq}",
    ),
    e(
        "colour.msg.xyy.to_z",
        "With z = 1 − x − y: {eq}",
        "Mit z = 1 − x − y: {eq}",
    ),
    e(
        "colour.msg.spectral.cmf",
        "The colour matching functions at {nm} nm (between the rows {lo} and {hi} nm).",
        "Die Spektralwertfunktionen bei {nm} nm (zwischen den Zeilen {lo} und {hi} nm).",
    ),
    e(
        "colour.msg.spectral.inside",
        "No weight is negative: the primaries can mix this spectral colour.",
        "Kein Gewicht ist negativ: die Primärvalenzen können diese Spektralfarbe mischen.",
    ),
    e(
        "colour.msg.spectral.negative",
        "Negative weight of {channels}: no mixture of the three primaries matches this colour; in the experiment that primary is added to the test colour instead.",
        "Negatives Gewicht bei {channels}: keine Mischung der drei Primärvalenzen trifft diese Farbe; im Experiment wird diese Primärvalenz stattdessen der Testfarbe zugemischt.",
    ),
    // Summary.
    e(
        "colour.sum.result",
        "{path}: {model} = {value}",
        "{path}: {model} = {value}",
    ),
    e(
        "colour.sum.rgb255",
        "RGB = {rgb}, in 0–255: {v255}.",
        "RGB = {rgb}, in 0–255: {v255}.",
    ),
    e(
        "colour.sum.hue_undefined",
        "The hue is undefined (a grey); H = 0 is a convention.",
        "Der Farbton ist undefiniert (ein Grau); H = 0 ist eine Vereinbarung.",
    ),
    e(
        "colour.sum.chromaticity_undefined",
        "Black has no chromaticity; x and y are those of the white point.",
        "Schwarz hat keine Farbart; x und y sind die des Weißpunkts.",
    ),
    e(
        "colour.sum.out_of_gamut",
        "An RGB value lies outside [0, 1]: the colour is outside the RGB gamut (nothing was clipped).",
        "Ein RGB-Wert liegt außerhalb von [0, 1]: die Farbe liegt außerhalb des RGB-Gamuts (nichts wurde abgeschnitten).",
    ),
    e(
        "colour.sum.clipped",
        "An RGB value lay outside [0, 1] and was clipped: the result is not the same colour.",
        "Ein RGB-Wert lag außerhalb von [0, 1] und wurde abgeschnitten: das Ergebnis ist nicht dieselbe Farbe.",
    ),
    e(
        "colour.sum.white_wrong",
        "The matrix maps white to RGB = {rgb}, not (1, 1, 1): its rows do not sum to 1 (check the printed matrix).",
        "Die Matrix bildet Weiß auf RGB = {rgb} ab, nicht auf (1, 1, 1): ihre Zeilensummen sind nicht 1 (gedruckte Matrix prüfen).",
    ),
    e(
        "colour.sum.xyy_y_zero",
        "Y = 0 with X + Z > 0: xyY loses X and Z; converting back gives black.",
        "Y = 0 bei X + Z > 0: xyY verliert X und Z; die Rückrechnung ergibt Schwarz.",
    ),
    e(
        "colour.sum.outside_locus",
        "The chromaticity lies outside the spectral locus: not a real colour.",
        "Die Farbart liegt außerhalb des Spektralfarbenzugs: keine reale Farbe.",
    ),
    e(
        "colour.sum.cie_negative",
        "In CIE RGB this colour needs a negative weight of {channels}.",
        "In CIE-RGB braucht diese Farbe ein negatives Gewicht bei {channels}.",
    ),
    e(
        "colour.sum.spectral",
        "λ = {nm} nm: (x, y) = {xy}, CIE RGB weights (r̄, ḡ, b̄) = {rgb}.",
        "λ = {nm} nm: (x, y) = {xy}, CIE-RGB-Gewichte (r̄, ḡ, b̄) = {rgb}.",
    ),
    // Input errors.
    e(
        "colour.err.wrong_count",
        "{model} takes {expected} values ({components}), got {got}",
        "{model} hat {expected} Werte ({components}), eingegeben: {got}",
    ),
    e(
        "colour.err.not_finite",
        "{model}: {component} is not a finite number",
        "{model}: {component} ist keine endliche Zahl",
    ),
    e(
        "colour.err.out_of_range",
        "{model}: {component} = {value} is outside {range}",
        "{model}: {component} = {value} liegt außerhalb von {range}",
    ),
    e(
        "colour.err.zero_y",
        "xyY: y = 0 with Y = {big_y} > 0 has no XYZ (X = x·Y/y divides by 0)",
        "xyY: y = 0 bei Y = {big_y} > 0 hat kein XYZ (X = x·Y/y teilt durch 0)",
    ),
    e(
        "colour.err.singular",
        "the matrix is singular (det = {det}), so it has no inverse: it is refused",
        "die Matrix ist singulär (det = {det}), hat also keine Inverse: sie wird abgelehnt",
    ),
    e(
        "colour.err.out_of_gamut",
        "{component} = {value} lies outside [0, 1] (the colour is outside the RGB gamut), so it has no {next} value; clip it or convert to RGB",
        "{component} = {value} liegt außerhalb von [0, 1] (die Farbe liegt außerhalb des RGB-Gamuts), daher gibt es keinen {next}-Wert; abschneiden oder nach RGB umrechnen",
    ),
    e(
        "colour.err.wavelength",
        "wavelength {nm} nm is outside the colour matching table (380–780 nm)",
        "die Wellenlänge {nm} nm liegt außerhalb der Normspektralwert-Tabelle (380–780 nm)",
    ),
    // Presets.
    e(
        "colour.preset.exam_hls",
        "Exam: RGB (0.8, 0.2, 0.4) → HLS",
        "Klausur: RGB (0.8, 0.2, 0.4) → HLS",
    ),
    e(
        "colour.preset.hls_back",
        "HLS (210°, 0.25, 0.8) → RGB",
        "HLS (210°, 0.25, 0.8) → RGB",
    ),
    e(
        "colour.preset.grey",
        "Grey: the hue is undefined",
        "Grau: der Farbton ist undefiniert",
    ),
    e("colour.preset.black", "Black → HSI", "Schwarz → HSI"),
    e("colour.preset.white", "White → CMYK", "Weiß → CMYK"),
    e(
        "colour.preset.pure_green",
        "Pure hue: HLS (120°, 0.5, 1) → RGB",
        "Reiner Farbton: HLS (120°, 0.5, 1) → RGB",
    ),
    e(
        "colour.preset.hsv",
        "RGB (0.2, 0.6, 0.4) → HSV",
        "RGB (0.2, 0.6, 0.4) → HSV",
    ),
    e(
        "colour.preset.hsi",
        "RGB (0.8, 0.4, 0.2) → HSI (arccos)",
        "RGB (0.8, 0.4, 0.2) → HSI (arccos)",
    ),
    e(
        "colour.preset.cmyk",
        "RGB (0.8, 0.4, 0.2) → CMYK",
        "RGB (0.8, 0.4, 0.2) → CMYK",
    ),
    e(
        "colour.preset.white_e",
        "White E: XYZ (1, 1, 1) → CIE RGB",
        "Weißpunkt E: XYZ (1, 1, 1) → CIE-RGB",
    ),
    e(
        "colour.preset.chain",
        "Chain HLS → RGB → XYZ → xyY",
        "Kette HLS → RGB → XYZ → xyY",
    ),
    e(
        "colour.preset.out_of_gamut",
        "Out of gamut: the spectral colour 500 nm in CIE RGB",
        "Außerhalb des Gamuts: die Spektralfarbe 500 nm in CIE-RGB",
    ),
    e(
        "colour.preset.pitfall",
        "Pitfall: the misprinted matrix (−0.875) and white E",
        "Falle: die falsch gedruckte Matrix (−0,875) und Weißpunkt E",
    ),
    e(
        "colour.preset.srgb_orange",
        "sRGB orange (1, 0.5, 0) → XYZ",
        "sRGB-Orange (1, 0.5, 0) → XYZ",
    ),
];
