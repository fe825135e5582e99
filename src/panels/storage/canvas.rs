//! The drawings of the image-storage panel: the text and its code cell by cell, the Huffman
//! forest as it grows, the values and their differences as bars, the bits of RGB565, and the
//! 8×8 block through the DCT with the rebuilt blocks at several qualities.

use crate::canvas::{Align, Painter, Palette, with_alpha};
use cg_core::Lang;
use cg_core::storage::dct::{Dct, DctInput, ZIGZAG};
use cg_core::storage::diff::Diff;
use cg_core::storage::huffman::Huffman;
use cg_core::storage::quantize::{BITS, Quantize};
use cg_core::storage::rle::Rle;
use cg_core::storage::show_symbol;
use tiny_skia::Color;

fn grey(v: i64) -> Color {
    let g = u8::try_from(v.clamp(0, 255)).unwrap_or(0);
    Color::from_rgba8(g, g, g, 255)
}

fn title(p: &mut Painter, pos: [f32; 2], text: &str, pal: &Palette) {
    p.text(pos, text, 13.0, pal.text, Align::Left);
}

/// A row of character cells from `x0`, `size` pixels each; `tint(i)` colours cell `i`.
fn cells(
    p: &mut Painter,
    x0: f32,
    y: f32,
    size: f32,
    chars: &[char],
    tint: &dyn Fn(usize) -> Option<Color>,
    pal: &Palette,
) {
    for (i, &c) in chars.iter().enumerate() {
        let x = x0 + i as f32 * size;
        if let Some(t) = tint(i) {
            p.rect([x, y], [x + size, y + size], t);
        }
        p.rect_outline([x, y], [x + size, y + size], pal.grid, 1.0);
        let s = show_symbol(c);
        let font = (size / p.ppp * 0.55).clamp(7.0, 16.0);
        p.fitted_text(
            [x + size / 2.0, y + size / 2.0],
            &s,
            font,
            pal.text,
            Align::Center,
        );
    }
}

/// Run-length: the input on top, the output below, each run of the steps so far joined to
/// what it becomes; the current one highlighted.
pub fn draw_rle(p: &mut Painter, r: &Rle, step: usize, pal: &Palette, lang: Lang) {
    let m = 16.0 * p.ppp;
    let text: Vec<char> = r.text.chars().collect();
    let code: Vec<char> = r.code.chars().collect();
    let n = text.len().max(code.len()).max(1);
    let size = ((p.width() - 2.0 * m) / n as f32).clamp(6.0 * p.ppp, 44.0 * p.ppp);
    let shown = ((p.width() - 2.0 * m) / size).floor() as usize;
    let (top, bottom, top_name, bottom_name) = if r.decode {
        (
            &code,
            &text,
            lang.pick("code", "Code"),
            lang.pick("text", "Text"),
        )
    } else {
        (
            &text,
            &code,
            lang.pick("text", "Text"),
            lang.pick("code", "Code"),
        )
    };
    let y1 = m + 24.0 * p.ppp;
    let y2 = y1 + size + 70.0 * p.ppp;
    title(p, [m, y1 - 12.0 * p.ppp], top_name, pal);
    title(p, [m, y2 - 12.0 * p.ppp], bottom_name, pal);
    let done = step.min(r.pieces.len().saturating_sub(1));
    let all = step >= r.pieces.len();
    // Which piece each cell belongs to.
    let span = |piece: usize, on_top: bool| -> (usize, usize) {
        let pc = &r.pieces[piece];
        let (text_span, code_span) = (
            (pc.text_start, pc.text_start + pc.count),
            (pc.code_start, pc.code_start + pc.code.chars().count()),
        );
        // The input is on top: the text when encoding, the code when decoding.
        if on_top == r.decode {
            code_span
        } else {
            text_span
        }
    };
    let colours = [
        with_alpha(pal.accent, 0.18),
        with_alpha(pal.candidate, 0.22),
    ];
    let owner = |i: usize, on_top: bool| -> Option<usize> {
        (0..r.pieces.len()).find(|&k| {
            let (a, b) = span(k, on_top);
            (a..b).contains(&i)
        })
    };
    let tint = |on_top: bool| {
        move |i: usize| -> Option<Color> {
            let k = owner(i, on_top)?;
            if !all && k > done && !on_top {
                return None;
            }
            Some(if !all && k == done {
                with_alpha(pal.current, 0.55)
            } else {
                colours[k % 2]
            })
        }
    };
    let top_cells: Vec<char> = top.iter().take(shown).copied().collect();
    let visible_bottom = bottom
        .iter()
        .enumerate()
        .take(shown)
        .filter(|(i, _)| all || owner(*i, false).is_some_and(|k| k <= done))
        .count();
    let bottom_cells: Vec<char> = bottom.iter().take(visible_bottom).copied().collect();
    cells(p, m, y1, size, &top_cells, &tint(true), pal);
    cells(p, m, y2, size, &bottom_cells, &tint(false), pal);
    // The current piece joined to what it becomes.
    if !all && let Some(k) = Some(done).filter(|&k| k < r.pieces.len()) {
        let (a, b) = span(k, true);
        let (c, d) = span(k, false);
        let x = |i: usize| m + i.min(shown) as f32 * size;
        let quad = [[x(a), y1 + size], [x(b), y1 + size], [x(d), y2], [x(c), y2]];
        p.fill_polygon(&quad, with_alpha(pal.current, 0.25));
        p.polyline(&quad, true, pal.current, 1.5, None);
        let pc = &r.pieces[k];
        let label = format!(
            "{} × '{}' → {}",
            pc.count,
            show_symbol(pc.symbol),
            cg_core::storage::show_text(&pc.code)
        );
        let lx = crate::canvas::fit_within(f32::midpoint(x(a), x(d)), m, p.width() - m);
        p.label(
            [lx, (y1 + size + y2) / 2.0],
            &label,
            pal.tag(13.0, 0.9),
            Align::Center,
        );
    }
    // The lengths compared.
    let yb = y2 + size + 40.0 * p.ppp;
    let t = r.text.chars().count();
    let c = r.code.chars().count();
    let scale = (p.width() - 2.0 * m - 160.0 * p.ppp) / t.max(c).max(1) as f32;
    for (i, (name, len, colour)) in [
        (lang.pick("text", "Text"), t, pal.accent),
        (lang.pick("code", "Code"), c, pal.chosen),
    ]
    .into_iter()
    .enumerate()
    {
        let y = yb + i as f32 * 26.0 * p.ppp;
        p.text([m, y], name, 12.0, pal.text, Align::Left);
        let x0 = m + 60.0 * p.ppp;
        p.rect(
            [x0, y - 8.0 * p.ppp],
            [x0 + scale * len as f32, y + 8.0 * p.ppp],
            with_alpha(colour, 0.7),
        );
        p.text(
            [x0 + scale * len as f32 + 6.0 * p.ppp, y],
            &format!("{len}"),
            12.0,
            pal.text,
            Align::Left,
        );
    }
    let saved = r.saved();
    let verdict = if saved > 0 {
        format!("{} {saved}", lang.pick("saved:", "gespart:"))
    } else {
        format!("{} {}", lang.pick("longer by", "länger um"), -saved)
    };
    p.text(
        [m, yb + 56.0 * p.ppp],
        &verdict,
        13.0,
        if saved > 0 { pal.chosen } else { pal.warn },
        Align::Left,
    );
}

/// Huffman: the forest after the merges of the steps so far, leaves in the order of the final
/// tree at the bottom, each inner node at the height of its subtree; 0 on left edges, 1 on
/// right ones; the codes under the leaves once they are read.
pub fn draw_huffman(p: &mut Painter, h: &Huffman, step: usize, pal: &Palette, lang: Lang) {
    let m = 24.0 * p.ppp;
    let merges = step.min(h.merges.len());
    let codes_shown = step > h.merges.len();
    // In-order leaves of the final tree, and every node's height.
    let mut order = Vec::new();
    let mut stack = vec![h.root];
    while let Some(i) = stack.pop() {
        match h.nodes[i].children {
            Some((l, r)) => {
                stack.push(r);
                stack.push(l);
            }
            None => order.push(i),
        }
    }
    let mut height = vec![0usize; h.nodes.len()];
    let mut x = vec![0.0f32; h.nodes.len()];
    for (k, &leaf) in order.iter().enumerate() {
        x[leaf] = k as f32;
    }
    for &(l, r, n) in &h.merges {
        height[n] = 1 + height[l].max(height[r]);
        x[n] = f32::midpoint(x[l], x[r]);
    }
    let levels = height.iter().copied().max().unwrap_or(0).max(1) as f32;
    let bottom_room = 64.0 * p.ppp;
    let (w, hgt) = (p.width() - 2.0 * m, p.height() - 2.0 * m - bottom_room);
    let step_x = w / order.len().max(1) as f32;
    let step_y = (hgt / levels).min(100.0 * p.ppp);
    // The tree stands in the middle of the room above the bits.
    let lift = (hgt - levels * step_y) / 2.0;
    let radius = (step_x * 0.32).clamp(9.0 * p.ppp, 17.0 * p.ppp);
    let ppp = p.ppp;
    let pos = |i: usize| -> [f32; 2] {
        [
            m + step_x * (x[i] + 0.5),
            m + hgt - lift - height[i] as f32 * step_y + 8.0 * ppp,
        ]
    };
    let made: Vec<(usize, usize, usize)> = h.merges[..merges].to_vec();
    let current = merges
        .checked_sub(1)
        .filter(|_| step <= h.merges.len() && step > 0);
    // While decoding: the edges from the root to the leaf of the step's symbol.
    let decode_from = h.merges.len() + 3;
    let mut path: Vec<(usize, usize)> = Vec::new();
    let decoding = step
        .checked_sub(decode_from)
        .filter(|&j| j < cg_core::storage::huffman::DECODE_STEPS);
    if let Some(j) = decoding
        && let Some(bits) = h
            .trace
            .steps
            .get(decode_from + j)
            .and_then(|s| s.get("bits"))
            .and_then(|v| match v {
                cg_core::Value::Text(t) => Some(t.clone()),
                _ => None,
            })
    {
        let mut node = h.root;
        for b in bits.chars() {
            let Some((l, r)) = h.nodes[node].children else {
                break;
            };
            let next = if b == '0' { l } else { r };
            path.push((node, next));
            node = next;
        }
    }
    for (k, &(l, r, n)) in made.iter().enumerate() {
        let colour = if Some(k) == current {
            pal.current
        } else {
            pal.muted
        };
        for (child, bit) in [(l, "0"), (r, "1")] {
            let (a, b) = (pos(n), pos(child));
            if path.contains(&(n, child)) {
                p.line(a, b, pal.current, 4.0, None);
            } else {
                p.line(a, b, colour, 2.0, None);
            }
            let mid = [f32::midpoint(a[0], b[0]), f32::midpoint(a[1], b[1])];
            let off = if bit == "0" { -10.0 } else { 10.0 } * p.ppp;
            p.text(
                [mid[0] + off, mid[1] - 6.0 * p.ppp],
                bit,
                12.0,
                pal.accent,
                Align::Center,
            );
        }
    }
    let mut drawn: Vec<usize> = order.clone();
    drawn.extend(made.iter().map(|m| m.2));
    for &i in &drawn {
        let c = pos(i);
        let leaf = h.nodes[i].children.is_none();
        let is_current = current.is_some_and(|k| made[k].2 == i);
        let fill = if is_current {
            with_alpha(pal.current, 0.9)
        } else if leaf {
            with_alpha(pal.accent, 0.25)
        } else {
            with_alpha(pal.candidate, 0.3)
        };
        // Opaque: the edges end at the rim, not across the weight.
        p.disc(c, radius, pal.bg);
        p.disc(c, radius, fill);
        p.circle(c, radius, pal.text, 1.2);
        p.text(
            c,
            &h.nodes[i].weight.to_string(),
            12.0,
            pal.text,
            Align::Center,
        );
        let name = h.nodes[i].name();
        let short = if name.chars().count() > 8 {
            format!("{}…", name.chars().take(7).collect::<String>())
        } else {
            name
        };
        if leaf {
            p.text(
                [c[0], c[1] + radius + 11.0 * p.ppp],
                &short,
                13.0,
                pal.text,
                Align::Center,
            );
            if codes_shown && let Some(code) = h.codes.get(&h.nodes[i].symbols[0]) {
                p.text(
                    [c[0], c[1] + radius + 27.0 * p.ppp],
                    code,
                    12.0,
                    pal.chosen,
                    Align::Center,
                );
            }
        } else {
            p.label(
                [c[0] + radius + 4.0 * p.ppp, c[1] - radius],
                &short,
                pal.tag_in(pal.muted, 11.0, 0.8),
                Align::Left,
            );
        }
    }
    let y = p.height() - m;
    let bits = h.bits();
    // Steps after the encoded text decode one symbol each.
    if step >= decode_from {
        let symbols: Vec<char> = h
            .trace
            .input
            .get("text")
            .and_then(serde_json::Value::as_str)
            .unwrap_or("")
            .chars()
            .collect();
        let stepped = symbols.len().min(cg_core::storage::huffman::DECODE_STEPS);
        // The last step holds the whole decoding.
        let n = if step - decode_from >= stepped {
            symbols.len()
        } else {
            step + 1 - decode_from
        };
        let done: String = symbols[..n].iter().map(|&c| show_symbol(c)).collect();
        let rest = if n < symbols.len() { " …" } else { "" };
        p.text(
            [m, y - 18.0 * p.ppp],
            &format!("{} {done}{rest}", lang.pick("decoded:", "dekodiert:")),
            12.0,
            pal.chosen,
            Align::Left,
        );
    }
    let text = if step > h.merges.len() + 1 {
        let shown: String = h.encoded.chars().take(64).collect();
        let more = if bits > 64 { "…" } else { "" };
        format!(
            "{shown}{more}  ({bits} {}; {} {})",
            lang.pick("bits", "Bits"),
            lang.pick("fixed length", "feste Länge"),
            h.fixed_bits
        )
    } else {
        lang.pick(
            "merge the two lightest nodes; the lighter goes left (0)",
            "die zwei leichtesten Knoten verschmelzen; der leichtere geht nach links (0)",
        )
        .to_string()
    };
    p.text([m, y], &text, 12.0, pal.text, Align::Left);
}

/// Difference coding: the values as bars on top, the code (first value, then differences)
/// below around a zero line; the step's value highlighted.
pub fn draw_diff(p: &mut Painter, d: &Diff, step: usize, pal: &Palette, lang: Lang) {
    let m = 20.0 * p.ppp;
    let n = d.values.len().max(1);
    let w = (p.width() - 2.0 * m - 40.0 * p.ppp) / n as f32;
    let x0 = m + 40.0 * p.ppp;
    let half = (p.height() - 3.0 * m) / 2.0;
    let max_v = d.values.iter().map(|v| v.abs()).max().unwrap_or(1).max(1) as f32;
    let rest = &d.encoded[1..];
    let max_d = rest.iter().map(|v| v.abs()).max().unwrap_or(1).max(1) as f32;
    let font = (w / p.ppp * 0.4).clamp(7.0, 12.0);
    // Values.
    let base1 = m + half;
    title(p, [m, m], lang.pick("values", "Werte"), pal);
    p.line([x0, base1], [x0 + w * n as f32, base1], pal.axis, 1.0, None);
    for (i, &v) in d.values.iter().enumerate() {
        let hgt = (half - 24.0 * p.ppp) * v.abs() as f32 / max_v;
        let x = x0 + i as f32 * w;
        let top = if v >= 0 { base1 - hgt } else { base1 };
        let bot = if v >= 0 { base1 } else { base1 + hgt };
        let c = if i == step { pal.current } else { pal.accent };
        p.rect(
            [x + w * 0.15, top],
            [x + w * 0.85, bot],
            with_alpha(c, 0.75),
        );
        p.fitted_text(
            [x + w / 2.0, top - 8.0 * p.ppp],
            &v.to_string(),
            font,
            pal.text,
            Align::Center,
        );
    }
    // Differences.
    let base2 = 2.0 * m + half + half / 2.0;
    title(
        p,
        [m, 2.0 * m + half],
        lang.pick(
            "code: first value, then differences",
            "Code: erster Wert, dann Differenzen",
        ),
        pal,
    );
    p.line([x0, base2], [x0 + w * n as f32, base2], pal.axis, 1.0, None);
    for (i, &v) in d.encoded.iter().enumerate().take(step.saturating_add(1)) {
        let x = x0 + i as f32 * w;
        let c = if i == step { pal.current } else { pal.chosen };
        if i == 0 {
            p.rect_outline(
                [x + w * 0.15, base2 - 14.0 * p.ppp],
                [x + w * 0.85, base2 + 14.0 * p.ppp],
                c,
                1.5,
            );
            p.fitted_text(
                [x + w / 2.0, base2],
                &v.to_string(),
                font,
                pal.text,
                Align::Center,
            );
            continue;
        }
        let hgt = (half / 2.0 - 16.0 * p.ppp) * v.abs() as f32 / max_d;
        let (top, bot) = if v >= 0 {
            (base2 - hgt, base2)
        } else {
            (base2, base2 + hgt)
        };
        p.rect(
            [x + w * 0.15, top],
            [x + w * 0.85, bot.max(top + 1.0)],
            with_alpha(c, 0.75),
        );
        let ty = if v >= 0 {
            top - 8.0 * p.ppp
        } else {
            bot + 8.0 * p.ppp
        };
        p.fitted_text(
            [x + w / 2.0, ty],
            &v.to_string(),
            font,
            pal.text,
            Align::Center,
        );
    }
}

/// RGB565: per channel the 8 bits with the kept ones marked, the field, the restored byte by
/// bit replication; the 16-bit word; the two colours side by side.
pub fn draw_quantize(p: &mut Painter, q: &Quantize, step: usize, pal: &Palette, lang: Lang) {
    let m = 20.0 * p.ppp;
    // Room for the names, the "= 200" after the bits, the arrow and the "= 206 (+6)" at the end.
    let fixed = (30.0 + 70.0 + 24.0 + 84.0) * p.ppp;
    let s = ((p.width() - 2.0 * m - fixed) / 22.0).clamp(9.0 * p.ppp, 26.0 * p.ppp);
    let channel_colour = [
        Color::from_rgba8(220, 60, 60, 255),
        Color::from_rgba8(50, 170, 70, 255),
        Color::from_rgba8(60, 110, 230, 255),
    ];
    let names = ["R", "G", "B"];
    let original: [u8; 3] = std::array::from_fn(|i| {
        let back = i64::from(q.rgb[i]) + q.error[i];
        u8::try_from(back).unwrap_or(0)
    });
    let bits_of = |v: u32, n: u32| -> Vec<bool> { (0..n).rev().map(|k| v >> k & 1 == 1).collect() };
    let x_bits = m + 30.0 * p.ppp;
    let x_field = x_bits + 8.0 * s + 70.0 * p.ppp;
    let x_back = x_field + 6.0 * s + 24.0 * p.ppp;
    title(p, [x_bits, m], lang.pick("8 bits", "8 Bit"), pal);
    title(p, [x_field, m], lang.pick("field", "Feld"), pal);
    title(
        p,
        [x_back, m],
        lang.pick("back (bits repeated)", "zurück (Bits wiederholt)"),
        pal,
    );
    for i in 0..3 {
        let y = m + 20.0 * p.ppp + i as f32 * (s + 22.0 * p.ppp);
        let active = step == i || step >= 3;
        let ink = if active { pal.text } else { pal.muted };
        p.text([m, y + s / 2.0], names[i], 14.0, ink, Align::Left);
        let kept = BITS[i] as usize;
        for (k, b) in bits_of(u32::from(original[i]), 8).into_iter().enumerate() {
            let x = x_bits + k as f32 * s;
            let fill = if k < kept {
                with_alpha(channel_colour[i], if active { 0.55 } else { 0.25 })
            } else {
                with_alpha(pal.muted, 0.15)
            };
            p.rect([x, y], [x + s, y + s], fill);
            p.rect_outline([x, y], [x + s, y + s], pal.grid, 1.0);
            p.text(
                [x + s / 2.0, y + s / 2.0],
                if b { "1" } else { "0" },
                11.0,
                ink,
                Align::Center,
            );
        }
        p.text(
            [x_bits + 8.0 * s + 6.0 * p.ppp, y + s / 2.0],
            &format!("= {}", original[i]),
            11.0,
            ink,
            Align::Left,
        );
        if step < i {
            continue;
        }
        p.arrow(
            [x_bits + 8.0 * s + 46.0 * p.ppp, y + s / 2.0],
            [x_field - 4.0 * p.ppp, y + s / 2.0],
            pal.muted,
            1.2,
        );
        for (k, b) in bits_of(u32::from(q.fields[i]), BITS[i])
            .into_iter()
            .enumerate()
        {
            let x = x_field + k as f32 * s;
            p.rect([x, y], [x + s, y + s], with_alpha(channel_colour[i], 0.55));
            p.rect_outline([x, y], [x + s, y + s], pal.grid, 1.0);
            p.text(
                [x + s / 2.0, y + s / 2.0],
                if b { "1" } else { "0" },
                11.0,
                pal.text,
                Align::Center,
            );
        }
        for (k, b) in bits_of(u32::from(q.rgb[i]), 8).into_iter().enumerate() {
            let x = x_back + k as f32 * s;
            let a = if k < kept { 0.55 } else { 0.25 };
            p.rect([x, y], [x + s, y + s], with_alpha(channel_colour[i], a));
            p.rect_outline([x, y], [x + s, y + s], pal.grid, 1.0);
            p.text(
                [x + s / 2.0, y + s / 2.0],
                if b { "1" } else { "0" },
                11.0,
                pal.text,
                Align::Center,
            );
        }
        p.text(
            [x_back + 8.0 * s + 6.0 * p.ppp, y + s / 2.0],
            &format!("= {} ({:+})", q.rgb[i], -q.error[i]),
            11.0,
            pal.text,
            Align::Left,
        );
    }
    // The 16-bit word.
    let y = m + 20.0 * p.ppp + 3.0 * (s + 22.0 * p.ppp) + 10.0 * p.ppp;
    if step >= 3 {
        title(
            p,
            [x_bits, y],
            &format!(
                "{} = {} = 0x{:04X}",
                lang.pick("16-bit word", "16-Bit-Wort"),
                q.packed,
                q.packed
            ),
            pal,
        );
        let y = y + 14.0 * p.ppp;
        for k in 0..16usize {
            let ch = if k < 5 {
                0
            } else if k < 11 {
                1
            } else {
                2
            };
            let bit = q.packed >> (15 - k) & 1 == 1;
            let x = x_bits + k as f32 * s;
            p.rect([x, y], [x + s, y + s], with_alpha(channel_colour[ch], 0.55));
            p.rect_outline([x, y], [x + s, y + s], pal.grid, 1.0);
            p.text(
                [x + s / 2.0, y + s / 2.0],
                if bit { "1" } else { "0" },
                11.0,
                pal.text,
                Align::Center,
            );
        }
    }
    // The colours.
    let sw = (3.0 * s).max(50.0 * p.ppp);
    let ys = p.height() - m - sw;
    let xs = x_bits;
    let c0 = Color::from_rgba8(original[0], original[1], original[2], 255);
    let c1 = Color::from_rgba8(q.rgb[0], q.rgb[1], q.rgb[2], 255);
    p.rect([xs, ys], [xs + sw, ys + sw], c0);
    p.rect_outline([xs, ys], [xs + sw, ys + sw], pal.grid, 1.0);
    p.text(
        [xs + sw + 8.0 * p.ppp, ys + sw / 2.0],
        lang.pick("true colour (24 bits)", "True Color (24 Bit)"),
        12.0,
        pal.text,
        Align::Left,
    );
    let xs2 = xs + sw + 150.0 * p.ppp;
    if step >= 3 {
        p.rect([xs2, ys], [xs2 + sw, ys + sw], c1);
        p.rect_outline([xs2, ys], [xs2 + sw, ys + sw], pal.grid, 1.0);
        p.text(
            [xs2 + sw + 8.0 * p.ppp, ys + sw / 2.0],
            lang.pick("high colour (16 bits)", "High Color (16 Bit)"),
            12.0,
            pal.text,
            Align::Left,
        );
    }
}

/// Where the four blocks and the quality strip of the DCT drawing lie: `(x, y, cell)` of each
/// 8×8 grid in pixels (original, coefficients, quantised, rebuilt), then the strip's cell.
fn dct_layout(size: [f32; 2], ppp: f32) -> ([[f32; 3]; 4], f32, f32) {
    let m = 16.0 * ppp;
    let gap = 18.0 * ppp;
    let head = 22.0 * ppp;
    let strip_h = (size[1] * 0.22).clamp(60.0 * ppp, 130.0 * ppp) + head;
    // Four blocks in a row, or two rows of two in a narrow canvas: whichever gives larger
    // cells.
    let fit = |cols: f32, rows: f32| {
        let w = size[0] - 2.0 * m - (cols - 1.0) * gap;
        let h = size[1] - 2.0 * m - strip_h - rows * head - rows * gap;
        (w / (8.0 * cols)).min(h / (8.0 * rows)).max(2.0)
    };
    let (wide, narrow) = (fit(4.0, 1.0), fit(2.0, 2.0));
    let (cols, cell) = if wide >= narrow {
        (4, wide)
    } else {
        (2, narrow)
    };
    let mut grids = [[0.0; 3]; 4];
    for (k, g) in grids.iter_mut().enumerate() {
        let (c, r) = ((k % cols) as f32, (k / cols) as f32);
        *g = [
            m + c * (8.0 * cell + gap),
            m + head + r * (8.0 * cell + gap + head),
            cell,
        ];
    }
    let rows = (4 / cols) as f32;
    let strip_y = m + rows * (8.0 * cell + gap + head) + head;
    let strip_cell = ((size[1] - strip_y - m - head) / 8.0)
        .min((size[0] - 2.0 * m - 4.0 * gap) / 40.0)
        .min(cell)
        .max(1.0);
    (grids, strip_y, strip_cell)
}

/// The cell of the original block under the pixel `px` (row-major index), if any.
pub fn dct_cell_at(size: [f32; 2], ppp: f32, px: [f32; 2]) -> Option<usize> {
    let (grids, _, _) = dct_layout(size, ppp);
    let [x, y, cell] = grids[0];
    let (cx, cy) = ((px[0] - x) / cell, (px[1] - y) / cell);
    if (0.0..8.0).contains(&cx) && (0.0..8.0).contains(&cy) {
        Some(cy as usize * 8 + cx as usize)
    } else {
        None
    }
}

/// The centre of cell `cell` (rows first) of the original block, in pixels.
pub fn dct_cell_centre(size: [f32; 2], ppp: f32, cell: usize) -> [f32; 2] {
    let (grids, _, _) = dct_layout(size, ppp);
    let [x, y, c] = grids[0];
    [
        x + ((cell % 8) as f32 + 0.5) * c,
        y + ((cell / 8) as f32 + 0.5) * c,
    ]
}

/// The DCT: the block, its coefficients, the quantised values with the zig-zag path and the
/// rebuilt block; below, the block rebuilt at several qualities with its largest error.
pub fn draw_dct(p: &mut Painter, d: &Dct, step: usize, quality: i64, pal: &Palette, lang: Lang) {
    let (grids, strip_y, strip_cell) = dct_layout([p.width(), p.height()], p.ppp);
    let titles = [
        lang.pick("original f", "Original f"),
        lang.pick("coefficients F", "Koeffizienten F"),
        lang.pick("quantised F/Q", "quantisiert F/Q"),
        lang.pick("rebuilt f′", "rekonstruiert f′"),
    ];
    let stage = [0usize, 1, 3, 5];
    let show_numbers = grids[0][2] >= 20.0 * p.ppp;
    for (k, &[x, y, cell]) in grids.iter().enumerate() {
        let highlighted = match k {
            0 => step == 0,
            1 => step == 1 || step == 2,
            2 => step == 3 || step == 4,
            _ => step >= 5,
        };
        p.text(
            [x, y - 11.0 * p.ppp],
            titles[k],
            12.0,
            if highlighted { pal.accent } else { pal.text },
            Align::Left,
        );
        if step < stage[k] {
            p.rect_outline([x, y], [x + 8.0 * cell, y + 8.0 * cell], pal.grid, 1.0);
            continue;
        }
        for r in 0..8 {
            for c in 0..8 {
                let (cx, cy) = (x + c as f32 * cell, y + r as f32 * cell);
                let (fill, number) = match k {
                    0 => (grey(d.block[r][c]), d.block[r][c].to_string()),
                    1 => {
                        let f = d.coefficients[r][c];
                        let t = (f.abs().ln_1p() / 7.0).min(1.0) as f32;
                        let base = if f >= 0.0 { pal.accent } else { pal.ideal };
                        (with_alpha(base, t), format!("{}", f.round() as i64))
                    }
                    2 => {
                        let v = d.quantized[r][c];
                        let fill = if v == 0 {
                            with_alpha(pal.muted, 0.08)
                        } else {
                            with_alpha(pal.current, 0.5)
                        };
                        (fill, v.to_string())
                    }
                    _ => (
                        grey(d.reconstructed[r][c]),
                        d.reconstructed[r][c].to_string(),
                    ),
                };
                p.rect([cx, cy], [cx + cell, cy + cell], fill);
                if show_numbers {
                    let ink = if k == 0 || k == 3 {
                        if d.block[r][c].max(d.reconstructed[r][c]) > 140 {
                            Color::from_rgba8(20, 20, 20, 255)
                        } else {
                            Color::from_rgba8(235, 235, 235, 255)
                        }
                    } else {
                        pal.text
                    };
                    let size = (cell / p.ppp * 0.32).clamp(6.0, 11.0);
                    p.fitted_text(
                        [cx + cell / 2.0, cy + cell / 2.0],
                        &number,
                        size,
                        ink,
                        Align::Center,
                    );
                }
            }
        }
        p.rect_outline([x, y], [x + 8.0 * cell, y + 8.0 * cell], pal.grid, 1.0);
        // The zig-zag path over the quantised values, up to the last one that is not 0.
        if k == 2 && step >= 4 {
            let last = d.last_nonzero.unwrap_or(0);
            let pts: Vec<[f32; 2]> = ZIGZAG
                .iter()
                .map(|&(r, c)| [x + (c as f32 + 0.5) * cell, y + (r as f32 + 0.5) * cell])
                .collect();
            p.polyline(&pts[..=last], false, pal.accent, 1.5, None);
            p.polyline(
                &pts[last..],
                false,
                with_alpha(pal.muted, 0.6),
                1.0,
                Some(4.0),
            );
            let eob = 63 - last;
            let end = pts[63];
            p.label(
                [end[0], end[1] + cell * 0.9],
                &format!("EOB: {eob} × 0"),
                pal.tag_in(pal.muted, 11.0, 0.9),
                Align::Right,
            );
        }
    }
    // The strip: the block rebuilt at several qualities.
    let m = 16.0 * p.ppp;
    let gap = 18.0 * p.ppp;
    p.text(
        [m, strip_y - 14.0 * p.ppp],
        lang.pick(
            "rebuilt at other qualities (largest error, values not 0)",
            "rekonstruiert bei anderen Qualitäten (größter Fehler, Werte ≠ 0)",
        ),
        12.0,
        pal.text,
        Align::Left,
    );
    let block: Vec<i64> = d.block.iter().flatten().copied().collect();
    for (k, q) in [5i64, 10, 25, 50, 90].into_iter().enumerate() {
        let x = m + k as f32 * (8.0 * strip_cell + gap);
        let Ok(out) = cg_core::storage::dct::dct(&DctInput {
            block: block.clone(),
            quality: q,
        }) else {
            continue;
        };
        for r in 0..8 {
            for c in 0..8 {
                let (cx, cy) = (x + c as f32 * strip_cell, strip_y + r as f32 * strip_cell);
                p.rect(
                    [cx, cy],
                    [cx + strip_cell, cy + strip_cell],
                    grey(out.reconstructed[r][c]),
                );
            }
        }
        let ink = if q == quality { pal.accent } else { pal.text };
        p.rect_outline(
            [x, strip_y],
            [x + 8.0 * strip_cell, strip_y + 8.0 * strip_cell],
            ink,
            if q == quality { 2.0 } else { 1.0 },
        );
        p.text(
            [x, strip_y + 8.0 * strip_cell + 10.0 * p.ppp],
            &format!("q = {q}: ±{}, {}", out.max_error(), out.nonzero()),
            11.0,
            ink,
            Align::Left,
        );
    }
}
