//! Texts of the Phong traces and errors, in English and German.

use crate::i18n::{Entry, e};

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    // Errors (the English text is the `Display` text).
    e(
        "phong.err.zero_normal",
        "the normal n is the zero vector and has no direction",
        "die Normale n ist der Nullvektor und hat keine Richtung",
    ),
    e(
        "phong.err.light_at_point",
        "light {light} sits at the point P itself: l = L − P is the zero vector",
        "Lichtquelle {light} liegt im Punkt P selbst: l = L − P ist der Nullvektor",
    ),
    e(
        "phong.err.zero_light_direction",
        "light {light}: the direction towards the light is the zero vector",
        "Lichtquelle {light}: die Richtung zum Licht ist der Nullvektor",
    ),
    e(
        "phong.err.zero_spot_direction",
        "light {light}: the spot direction is the zero vector",
        "Lichtquelle {light}: die Spotrichtung ist der Nullvektor",
    ),
    e(
        "phong.err.viewer_at_point",
        "the viewer V sits at the point P itself: v = V − P is the zero vector",
        "der Beobachterpunkt V liegt im Punkt P selbst: v = V − P ist der Nullvektor",
    ),
    e(
        "phong.err.negative_shininess",
        "the shininess exponent n = {n} is negative; it must be at least 0",
        "der Reflexionsexponent n = {n} ist negativ; er muss mindestens 0 sein",
    ),
    e(
        "phong.err.negative_spot_exponent",
        "light {light}: the spot exponent {value} is negative; it must be at least 0",
        "Lichtquelle {light}: der Spot-Exponent {value} ist negativ; er muss mindestens 0 sein",
    ),
    e(
        "phong.err.spot_cutoff",
        "light {light}: the spot cut-off {value}° is outside [0°, 90°]",
        "Lichtquelle {light}: der Grenzwinkel {value}° liegt nicht in [0°, 90°]",
    ),
    e(
        "phong.err.not_finite",
        "{@what} is not a finite number",
        "{@what} ist keine endliche Zahl",
    ),
    e(
        "phong.err.too_large",
        "{@what} = {value} is too large; magnitudes up to {max} are accepted",
        "{@what} = {value} ist zu groß; Beträge bis {max} sind erlaubt",
    ),
    e(
        "phong.err.negative_term",
        "{@what} = {value} is negative; coefficients and intensities must be at least 0",
        "{@what} = {value} ist negativ; Reflexionsfaktoren und Intensitäten müssen mindestens 0 sein",
    ),
    e(
        "phong.err.no_light",
        "there is no light source; give at least one",
        "es gibt keine Lichtquelle; mindestens eine ist nötig",
    ),
    e(
        "phong.err.too_many_lights",
        "{n} lights given; at most {max} are accepted",
        "{n} Lichtquellen angegeben; höchstens {max} sind erlaubt",
    ),
    e(
        "phong.what.shininess",
        "n (shininess)",
        "n (Reflexionsexponent)",
    ),
    e(
        "phong.what.direction",
        "direction of light {j}",
        "die Richtung von Lichtquelle {j}",
    ),
    e(
        "phong.what.spot_direction",
        "spot direction of light {j}",
        "die Spotrichtung von Lichtquelle {j}",
    ),
    e(
        "phong.what.spot_exponent",
        "spot exponent of light {j}",
        "der Spot-Exponent von Lichtquelle {j}",
    ),
    e(
        "phong.what.spot_cutoff",
        "spot cut-off of light {j}",
        "der Grenzwinkel von Lichtquelle {j}",
    ),
    e(
        "phong.what.of_light",
        "{sym} of light {j}",
        "{sym} von Lichtquelle {j}",
    ),
    e(
        "phong.title",
        "Phong lighting (hand computation)",
        "Phong-Beleuchtung (Handrechnung)",
    ),
    e("phong.table", "Hand computation", "Handrechnung"),
    e("phong.col.light", "light", "Licht"),
    e("phong.col.quantity", "quantity", "Größe"),
    e("phong.col.formula", "formula", "Formel"),
    e("phong.col.value", "value", "Wert"),
    e("phong.code.0", "n̂ ← n / |n|", "n̂ ← n / |n|"),
    e(
        "phong.code.1",
        "for each light: l ← L − P (directional: the given direction);  l̂ ← l / |l|",
        "für jede Lichtquelle: l ← L − P (Richtungslicht: die gegebene Richtung);  l̂ ← l / |l|",
    ),
    e(
        "phong.code.2",
        "    spot: d̂ ← −l̂;  f ← (d̂₀·d̂)^e if ∠(d̂₀, d̂) < cut-off, else 0",
        "    Spot: d̂ ← −l̂;  f ← (d̂₀·d̂)^e falls ∠(d̂₀, d̂) < Grenzwinkel, sonst 0",
    ),
    e(
        "phong.code.3",
        "v ← V − P;  v̂ ← v / |v|",
        "v ← V − P;  v̂ ← v / |v|",
    ),
    e(
        "phong.code.4",
        "r̂_v ← 2(n̂·v̂)n̂ − v̂    (Phong)",
        "r̂_v ← 2(n̂·v̂)n̂ − v̂    (Phong)",
    ),
    e(
        "phong.code.5",
        "for each light:  ĥ ← (l̂ + v̂) / |l̂ + v̂|    (Blinn–Phong)",
        "für jede Lichtquelle:  ĥ ← (l̂ + v̂) / |l̂ + v̂|    (Blinn–Phong)",
    ),
    e(
        "phong.code.6",
        "for each light:  cos Θ ← n̂·l̂;  max(cos Θ, 0)",
        "für jede Lichtquelle:  cos Θ ← n̂·l̂;  max(cos Θ, 0)",
    ),
    e(
        "phong.code.7",
        "    cos α ← l̂·r̂_v    (Blinn–Phong: cos α ← n̂·ĥ)",
        "    cos α ← l̂·r̂_v    (Blinn–Phong: cos α ← n̂·ĥ)",
    ),
    e(
        "phong.code.8",
        "    other form: r̂_l ← 2(n̂·l̂)n̂ − l̂;  r̂_l·v̂ = l̂·r̂_v",
        "    andere Form: r̂_l ← 2(n̂·l̂)n̂ − l̂;  r̂_l·v̂ = l̂·r̂_v",
    ),
    e(
        "phong.code.9",
        "    if n̂·l̂ ≤ 0: specular factor ← 0, else max(cos α, 0)^n",
        "    falls n̂·l̂ ≤ 0: Glanzfaktor ← 0, sonst max(cos α, 0)^n",
    ),
    e(
        "phong.code.10",
        "    I_a ← k_a * L_a",
        "    I_a ← k_a * L_a",
    ),
    e(
        "phong.code.11",
        "    I_d ← f · max(cos Θ, 0) · k_d * L_d    (f = 1 unless a spot)",
        "    I_d ← f · max(cos Θ, 0) · k_d * L_d    (f = 1 außer beim Spot)",
    ),
    e(
        "phong.code.12",
        "    I_s ← f · max(cos α, 0)^n · k_s * L_s",
        "    I_s ← f · max(cos α, 0)^n · k_s * L_s",
    ),
    e(
        "phong.code.13",
        "I ← Σ over the lights (I_a + I_d + I_s)",
        "I ← Σ über die Lichtquellen (I_a + I_d + I_s)",
    ),
    e(
        "phong.code.14",
        "I' ← clamp(I, 0, 1) per channel",
        "I' ← I auf [0, 1] begrenzen, je Kanal",
    ),
    e(
        "phong.msg.normal",
        "Normalise the normal: |n| = √(n·n) = √{sq} = {len}; n̂ = {n} / {len} = {n_hat}.",
        "Normale normieren: |n| = √(n·n) = √{sq} = {len}; n̂ = {n} / {len} = {n_hat}.",
    ),
    e(
        "phong.msg.light_point",
        "Light {j} (point light at L = {pos}): l = L − P = {pos} − {p} = {l}; |l| = √{sq} = {len}; l̂ = {l_hat}.",
        "Lichtquelle {j} (Punktlicht in L = {pos}): l = L − P = {pos} − {p} = {l}; |l| = √{sq} = {len}; l̂ = {l_hat}.",
    ),
    e(
        "phong.msg.light_spot",
        "Light {j} (spot light at L = {pos}): l = L − P = {pos} − {p} = {l}; |l| = √{sq} = {len}; l̂ = {l_hat}.",
        "Lichtquelle {j} (Spotlicht in L = {pos}): l = L − P = {pos} − {p} = {l}; |l| = √{sq} = {len}; l̂ = {l_hat}.",
    ),
    e(
        "phong.msg.light_dir",
        "Light {j} (directional light): l = {l} points towards the light, the same at every point; |l| = √{sq} = {len}; l̂ = {l_hat}.",
        "Lichtquelle {j} (Richtungslicht): l = {l} zeigt zum Licht, an jedem Punkt gleich; |l| = √{sq} = {len}; l̂ = {l_hat}.",
    ),
    e(
        "phong.msg.spot_inside",
        "Spot {j}: d̂ = −l̂ = {d_hat} (from the light to P); d̂₀ = {d0} / {d0_len} = {d0_hat}; d̂₀·d̂ = {cos}, angle {angle}° < cut-off {cutoff}°: inside the cone, f = {cos}^{e} = {f}.",
        "Spot {j}: d̂ = −l̂ = {d_hat} (vom Licht zu P); d̂₀ = {d0} / {d0_len} = {d0_hat}; d̂₀·d̂ = {cos}, Winkel {angle}° < Grenzwinkel {cutoff}°: im Lichtkegel, f = {cos}^{e} = {f}.",
    ),
    e(
        "phong.msg.spot_outside",
        "Spot {j}: d̂ = −l̂ = {d_hat} (from the light to P); d̂₀ = {d0} / {d0_len} = {d0_hat}; d̂₀·d̂ = {cos}, angle {angle}° ≥ cut-off {cutoff}°: outside the cone, f = {f}: no diffuse or specular light from this spot.",
        "Spot {j}: d̂ = −l̂ = {d_hat} (vom Licht zu P); d̂₀ = {d0} / {d0_len} = {d0_hat}; d̂₀·d̂ = {cos}, Winkel {angle}° ≥ Grenzwinkel {cutoff}°: außerhalb des Lichtkegels, f = {f}: kein diffuses und kein spiegelndes Licht von diesem Spot.",
    ),
    e(
        "phong.msg.viewer",
        "Viewer: v = V − P = {pos} − {p} = {v}; |v| = √{sq} = {len}; v̂ = {v_hat}.",
        "Beobachter: v = V − P = {pos} − {p} = {v}; |v| = √{sq} = {len}; v̂ = {v_hat}.",
    ),
    e(
        "phong.msg.reflect",
        "Reflect v̂ at n̂: n̂·v̂ = {ndotv}; r̂_v = 2(n̂·v̂)n̂ − v̂ = 2·{ndotv}·{n_hat} − {v_hat} = {r}.",
        "v̂ an n̂ spiegeln: n̂·v̂ = {ndotv}; r̂_v = 2(n̂·v̂)n̂ − v̂ = 2·{ndotv}·{n_hat} − {v_hat} = {r}.",
    ),
    e(
        "phong.msg.half",
        "Light {j}, half vector: l̂ + v̂ = {sum}; |l̂ + v̂| = {len}; ĥ = {h}.",
        "Lichtquelle {j}, Halbvektor: l̂ + v̂ = {sum}; |l̂ + v̂| = {len}; ĥ = {h}.",
    ),
    e(
        "phong.msg.half_undefined",
        "Light {j}: l̂ = −v̂, so l̂ + v̂ = 0 and the half vector is undefined; the specular term is 0.",
        "Lichtquelle {j}: l̂ = −v̂, also l̂ + v̂ = 0 und der Halbvektor ist nicht definiert; der spiegelnde Anteil ist 0.",
    ),
    e(
        "phong.msg.cos_theta",
        "Light {j}: cos Θ = n̂·l̂ = {n_hat}·{l_hat} = {cos}; max(cos Θ, 0) = {max}.",
        "Lichtquelle {j}: cos Θ = n̂·l̂ = {n_hat}·{l_hat} = {cos}; max(cos Θ, 0) = {max}.",
    ),
    e(
        "phong.msg.cos_theta_back",
        "Light {j}: cos Θ = n̂·l̂ = {n_hat}·{l_hat} = {cos} ≤ 0: the light is behind the surface or grazes it; max(cos Θ, 0) = {max}, no diffuse light.",
        "Lichtquelle {j}: cos Θ = n̂·l̂ = {n_hat}·{l_hat} = {cos} ≤ 0: das Licht liegt hinter der Fläche oder streift sie; max(cos Θ, 0) = {max}, kein diffuses Licht.",
    ),
    e(
        "phong.msg.cos_alpha",
        "Light {j}: cos α = l̂·r̂_v = {l_hat}·{r} = {cos}.",
        "Lichtquelle {j}: cos α = l̂·r̂_v = {l_hat}·{r} = {cos}.",
    ),
    e(
        "phong.msg.cos_alpha_blinn",
        "Light {j}: cos α = n̂·ĥ = {n_hat}·{h} = {cos}.",
        "Lichtquelle {j}: cos α = n̂·ĥ = {n_hat}·{h} = {cos}.",
    ),
    e(
        "phong.msg.other_form",
        "Light {j}, the other form: r̂_l = 2(n̂·l̂)n̂ − l̂ = 2·{ndotl}·{n_hat} − {l_hat} = {r_l}; r̂_l·v̂ = {r_l}·{v_hat} = {cos2}, the same as l̂·r̂_v = {cos}.",
        "Lichtquelle {j}, die andere Form: r̂_l = 2(n̂·l̂)n̂ − l̂ = 2·{ndotl}·{n_hat} − {l_hat} = {r_l}; r̂_l·v̂ = {r_l}·{v_hat} = {cos2}, dasselbe wie l̂·r̂_v = {cos}.",
    ),
    e(
        "phong.msg.power",
        "Light {j}: max(cos α, 0)^n = max({cos}, 0)^{n} = {max}^{n} = {power}.",
        "Lichtquelle {j}: max(cos α, 0)^n = max({cos}, 0)^{n} = {max}^{n} = {power}.",
    ),
    e(
        "phong.msg.power_dropped",
        "Light {j}: n̂·l̂ = {ndotl} ≤ 0, the light is behind the surface: the specular term is dropped (setting). Without the setting max({cos}, 0)^{n} = {power} would give a highlight on the unlit side.",
        "Lichtquelle {j}: n̂·l̂ = {ndotl} ≤ 0, das Licht liegt hinter der Fläche: der spiegelnde Anteil entfällt (Einstellung). Ohne die Einstellung gäbe max({cos}, 0)^{n} = {power} ein Glanzlicht auf der unbeleuchteten Seite.",
    ),
    e(
        "phong.msg.ambient",
        "Light {j}: I_a = k_a * L_a = {ka} * {la} = {ia}.",
        "Lichtquelle {j}: I_a = k_a * L_a = {ka} * {la} = {ia}.",
    ),
    e(
        "phong.msg.diffuse",
        "Light {j}: I_d = max(cos Θ, 0) · k_d * L_d = {max} · {kd} * {ld} = {max} · {kdld} = {id}.",
        "Lichtquelle {j}: I_d = max(cos Θ, 0) · k_d * L_d = {max} · {kd} * {ld} = {max} · {kdld} = {id}.",
    ),
    e(
        "phong.msg.ambient_spot",
        "Light {j}: the spot scales the whole light (the course's convention): I_a = f · k_a * L_a = {f} · {ka} * {la} = {f} · {kala} = {ia}.",
        "Lichtquelle {j}: der Spot skaliert das ganze Licht (Konvention des Kurses): I_a = f · k_a * L_a = {f} · {ka} * {la} = {f} · {kala} = {ia}.",
    ),
    e(
        "phong.msg.diffuse_spot",
        "Light {j}: I_d = f · max(cos Θ, 0) · k_d * L_d = {f} · {max} · {kd} * {ld} = {f} · {max} · {kdld} = {id}.",
        "Lichtquelle {j}: I_d = f · max(cos Θ, 0) · k_d * L_d = {f} · {max} · {kd} * {ld} = {f} · {max} · {kdld} = {id}.",
    ),
    e(
        "phong.msg.specular",
        "Light {j}: I_s = max(cos α, 0)^n · k_s * L_s = {power} · {ks} * {ls} = {power} · {ksls} = {is}.",
        "Lichtquelle {j}: I_s = max(cos α, 0)^n · k_s * L_s = {power} · {ks} * {ls} = {power} · {ksls} = {is}.",
    ),
    e(
        "phong.msg.specular_spot",
        "Light {j}: I_s = f · max(cos α, 0)^n · k_s * L_s = {f} · {power} · {ks} * {ls} = {f} · {power} · {ksls} = {is}.",
        "Lichtquelle {j}: I_s = f · max(cos α, 0)^n · k_s * L_s = {f} · {power} · {ks} * {ls} = {f} · {power} · {ksls} = {is}.",
    ),
    e(
        "phong.msg.sum",
        "Sum: I = I_a + I_d + I_s = {ia} + {id} + {is} = {total}.",
        "Summe: I = I_a + I_d + I_s = {ia} + {id} + {is} = {total}.",
    ),
    e(
        "phong.msg.sum_lights",
        "Sum over the {count} lights: I_a = {ia}, I_d = {id}, I_s = {is}; I = {ia} + {id} + {is} = {total}.",
        "Summe über die {count} Lichtquellen: I_a = {ia}, I_d = {id}, I_s = {is}; I = {ia} + {id} + {is} = {total}.",
    ),
    e(
        "phong.msg.clamp",
        "Clamp each channel to [0, 1]: {total} → {clamped}.",
        "Jeden Kanal auf [0, 1] begrenzen: {total} → {clamped}.",
    ),
    e(
        "phong.msg.clamp_none",
        "Every channel of {total} lies in [0, 1]: nothing to clamp, I' = {clamped}.",
        "Jeder Kanal von {total} liegt in [0, 1]: nichts zu begrenzen, I' = {clamped}.",
    ),
    e(
        "phong.sum.total",
        "I = {total} (unclamped), {clamped} clamped to [0, 1].",
        "I = {total} (unbegrenzt), {clamped} auf [0, 1] begrenzt.",
    ),
    e(
        "phong.sum.blinn",
        "Model: Blinn–Phong, cos α = n̂·ĥ with the half vector ĥ.",
        "Modell: Blinn–Phong, cos α = n̂·ĥ mit dem Halbvektor ĥ.",
    ),
    e(
        "phong.sum.viewer_behind",
        "n̂·v̂ = {ndotv} < 0: the viewer looks at the back of the surface; P is not visible from V.",
        "n̂·v̂ = {ndotv} < 0: der Beobachter sieht auf die Rückseite der Fläche; P ist von V aus nicht sichtbar.",
    ),
    e(
        "phong.sum.dropped",
        "Light {j}: n̂·l̂ ≤ 0, so its specular term was dropped.",
        "Lichtquelle {j}: n̂·l̂ ≤ 0, daher entfällt ihr spiegelnder Anteil.",
    ),
    e(
        "phong.sum.kept_back",
        "Light {j}: n̂·l̂ ≤ 0 but the specular term was kept (setting off): a highlight on the unlit side.",
        "Lichtquelle {j}: n̂·l̂ ≤ 0, der spiegelnde Anteil blieb aber erhalten (Einstellung aus): ein Glanzlicht auf der unbeleuchteten Seite.",
    ),
    e(
        "phong.sum.spot_outside",
        "Light {j}: P lies outside the spot's cone.",
        "Lichtquelle {j}: P liegt außerhalb des Lichtkegels.",
    ),
    e(
        "phong.sum.half_undefined",
        "Light {j}: l̂ = −v̂, the half vector is undefined; specular term 0.",
        "Lichtquelle {j}: l̂ = −v̂, der Halbvektor ist nicht definiert; spiegelnder Anteil 0.",
    ),
    e(
        "phong.sum.zero_exponent",
        "n = 0: max(cos α, 0)^0 = 1 (also 0⁰ = 1), so the specular term is k_s * L_s wherever it is not dropped.",
        "n = 0: max(cos α, 0)^0 = 1 (auch 0⁰ = 1), der spiegelnde Anteil ist also überall k_s * L_s, wo er nicht entfällt.",
    ),
    e(
        "phong.sum.clamped",
        "Channels above 1 were clamped to 1.",
        "Kanäle über 1 wurden auf 1 begrenzt.",
    ),
    e(
        "phong.preset.exam_grey",
        "Exam task: grey, one point light, n = (0, 0, 3)",
        "Klausuraufgabe: grau, ein Punktlicht, n = (0, 0, 3)",
    ),
    e(
        "phong.preset.exam_rgb",
        "Exam task: RGB, n = (1, 2, 2), thirds and ninths",
        "Klausuraufgabe: RGB, n = (1, 2, 2), Drittel und Neuntel",
    ),
    e(
        "phong.preset.mirror",
        "Viewer in the mirror direction: cos α = 1",
        "Beobachter in Spiegelrichtung: cos α = 1",
    ),
    e(
        "phong.preset.sharp",
        "Sharp highlight at P (n = 50): Gouraud shading misses it",
        "Scharfes Glanzlicht in P (n = 50): Gouraud-Shading verfehlt es",
    ),
    e(
        "phong.preset.light_behind",
        "Light behind the surface: n̂·l̂ < 0 but l̂·r̂_v > 0",
        "Licht hinter der Fläche: n̂·l̂ < 0, aber l̂·r̂_v > 0",
    ),
    e(
        "phong.preset.spot",
        "Spot light, P inside the cone",
        "Spotlicht, P im Lichtkegel",
    ),
    e(
        "phong.preset.spot_outside",
        "Spot light, P outside the cone",
        "Spotlicht, P außerhalb des Lichtkegels",
    ),
    e(
        "phong.preset.directional",
        "Directional light from straight above",
        "Richtungslicht senkrecht von oben",
    ),
    e(
        "phong.preset.two_lights",
        "Two lights, the sum exceeds 1 and is clamped",
        "Zwei Lichtquellen, die Summe übersteigt 1 und wird begrenzt",
    ),
    e(
        "phong.preset.blinn",
        "The grey exam task with Blinn–Phong",
        "Die graue Klausuraufgabe mit Blinn–Phong",
    ),
    e(
        "phong.preset.viewer_behind",
        "Viewer behind the surface (n̂·v̂ < 0)",
        "Beobachter hinter der Fläche (n̂·v̂ < 0)",
    ),
];
