//! The trace of a run: the pseudocode, the tables and one step per event of each row.

use super::records::{ActiveEdge, DroppedEdge, EdgeRecord, PieceKind, RowDifference, ScanlineRow};
use super::{MAX_LISTED_PIXELS, Removal, Rule, ScanlineInput};
use crate::i18n::Message;
use crate::trace::{Step, Table, Trace, Value};

/// Pseudocode line numbers, which depend on the removal order.
#[derive(Debug, Clone, Copy)]
pub(super) struct Lines {
    take_in: usize,
    remove: usize,
    sort: usize,
    fill: usize,
    next: usize,
    case_a: usize,
    case_b: usize,
}

pub(super) fn pseudocode(input: &ScanlineInput) -> (Vec<String>, Lines) {
    let fill = match input.rule {
        Rule::HalfOpen => "scanline.code.fill",
        Rule::Closed => "scanline.code.fill_closed",
    };
    let mut keys = vec![
        "scanline.code.et",
        "scanline.code.sort_et",
        "scanline.code.init",
        "scanline.code.loop",
        "scanline.code.take_in",
    ];
    let lines = match input.removal {
        Removal::BeforeDrawing => {
            keys.extend(["scanline.code.remove", "scanline.code.sort", fill]);
            Lines {
                take_in: 4,
                remove: 5,
                sort: 6,
                fill: 7,
                next: 8,
                case_a: 9,
                case_b: 10,
            }
        }
        Removal::AfterDrawing => {
            keys.extend(["scanline.code.sort", fill, "scanline.code.remove_after"]);
            Lines {
                take_in: 4,
                sort: 5,
                fill: 6,
                remove: 7,
                next: 8,
                case_a: 9,
                case_b: 10,
            }
        }
    };
    keys.extend([
        "scanline.code.next",
        "scanline.code.case_a",
        "scanline.code.case_b",
    ]);
    (keys.into_iter().map(String::from).collect(), lines)
}

pub(super) fn ids_value(ids: &[usize]) -> Value {
    if ids.is_empty() {
        Value::Text("—".into())
    } else {
        Value::Text(
            ids.iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", "),
        )
    }
}

pub(super) fn runs_value(runs: &[[i64; 2]]) -> Value {
    if runs.is_empty() {
        Value::Text("—".into())
    } else {
        Value::Text(
            runs.iter()
                .map(|[a, b]| {
                    if a == b {
                        format!("[{a}]")
                    } else {
                        format!("[{a}, {b}]")
                    }
                })
                .collect::<Vec<_>>()
                .join(" "),
        )
    }
}

pub(super) fn intersections_value(aet: &[ActiveEdge]) -> Value {
    if aet.is_empty() {
        return Value::Text("—".into());
    }
    Value::Text(
        aet.iter()
            .map(|a| match a.px {
                Some(p) => format!("{} → {p}", a.sx_text()),
                None => a.sx_text(),
            })
            .collect::<Vec<_>>()
            .join("; "),
    )
}

pub(super) fn colour_value(c: Option<[f64; 3]>) -> Value {
    c.map_or(Value::None, |c| Value::tuple(c.map(Value::Num)))
}

pub(super) fn aet_json(aet: &[ActiveEdge]) -> serde_json::Value {
    serde_json::Value::Array(
        aet.iter()
            .map(|a| {
                let mut m = serde_json::json!({
                    "id": a.id,
                    "x": a.x,
                    "k": a.k,
                    "sx": a.sx.to_f64(),
                    "px": a.px,
                    "dy": a.dy,
                    "sx_exact": a.sx_text(),
                });
                if let (Some(c), Some(obj)) = (a.colour, m.as_object_mut()) {
                    obj.insert("colour".into(), serde_json::json!(c));
                }
                m
            })
            .collect(),
    )
}

pub(super) fn aet_table(
    id: &str,
    title: &str,
    aet: &[ActiveEdge],
    with_px: bool,
    gouraud: bool,
) -> Table {
    let mut cols = vec![
        ("id", "ID"),
        ("x", "x"),
        ("k", "k"),
        ("sx", "s_x = x + k/Δy"),
        ("sx_dec", "scanline.col.sx_dec"),
    ];
    if with_px {
        cols.push(("px", "p_x"));
    }
    if gouraud {
        cols.push(("colour", "scanline.col.colour"));
    }
    let mut t = Table::new(id, title, &cols);
    for a in aet {
        let mut cells = vec![
            Value::from(a.id),
            Value::from(a.x),
            Value::from(a.k),
            Value::Text(a.sx_text()),
            Value::Num(a.sx.to_f64()),
        ];
        if with_px {
            cells.push(Value::from(a.px));
        }
        if gouraud {
            cells.push(colour_value(a.colour));
        }
        t.push(None, cells);
    }
    t
}

/// The events of one scanline in order, each with its pseudocode line, for a step player.
pub(super) fn row_events(
    input: &ScanlineInput,
    et: &[EdgeRecord],
    row: &ScanlineRow,
    lines: Lines,
) -> Vec<(usize, Message)> {
    let y = row.y;
    let mut ev = Vec::new();
    ev.push((
        lines.take_in,
        if row.taken_in.is_empty() {
            Message::new("scanline.ev.take_none").arg("y", y)
        } else {
            Message::new("scanline.ev.take_in")
                .arg("ids", ids_value(&row.taken_in))
                .arg("y", y)
        },
    ));
    let remove = if row.removed.is_empty() {
        Message::new("scanline.ev.remove_none").arg("y", y)
    } else {
        Message::new(match input.removal {
            Removal::BeforeDrawing => "scanline.ev.remove",
            Removal::AfterDrawing => "scanline.ev.remove_after",
        })
        .arg("ids", ids_value(&row.removed))
        .arg("y", y)
    };
    if input.removal == Removal::BeforeDrawing {
        ev.push((lines.remove, remove.clone()));
    }
    let order: Vec<usize> = row.aet.iter().map(|a| a.id).collect();
    ev.push((
        lines.sort,
        Message::new("scanline.ev.sort")
            .arg("aet", ids_value(&order))
            .arg("sx", intersections_value(&row.aet_unsorted)),
    ));
    let mut pair = 0usize;
    for p in &row.pieces {
        // A pair's ends as the course writes them, x + k/Δy; other pieces end at integers.
        let (sl, sr) = if p.kind == PieceKind::Pair {
            pair += 1;
            (
                row.aet.get(2 * pair - 2).map(ActiveEdge::sx_text),
                row.aet.get(2 * pair - 1).map(ActiveEdge::sx_text),
            )
        } else {
            (None, None)
        };
        let key = match (p.kind, input.rule, p.is_empty()) {
            (PieceKind::Pair, Rule::HalfOpen, false) => "scanline.ev.span",
            (PieceKind::Pair, Rule::HalfOpen, true) => "scanline.ev.span_empty",
            (PieceKind::Pair, Rule::Closed, false) => "scanline.ev.span_closed",
            (PieceKind::Pair, Rule::Closed, true) => "scanline.ev.span_closed_empty",
            (PieceKind::TopVertex, _, _) => "scanline.ev.top",
            (PieceKind::Horizontal, _, _) => "scanline.ev.horizontal",
        };
        ev.push((
            lines.fill,
            Message::new(key)
                .arg("l", p.left)
                .arg("r", p.right)
                .arg(
                    "sl",
                    sl.map_or_else(|| Value::exact(p.s_left.clone()), Value::Text),
                )
                .arg(
                    "sr",
                    sr.map_or_else(|| Value::exact(p.s_right.clone()), Value::Text),
                )
                .arg("xl", p.x_left)
                .arg("xr", p.x_right)
                .arg("id", p.left)
                .arg("x", p.x_left),
        ));
    }
    if let Some(id) = row.unpaired {
        ev.push((
            lines.fill,
            Message::new("scanline.ev.unpaired").arg("id", id),
        ));
    }
    if let Some(d) = &row.difference {
        ev.push((
            lines.fill,
            Message::new("scanline.ev.wrong")
                .arg("missing", runs_value(&d.missing))
                .arg("extra", runs_value(&d.extra)),
        ));
    }
    if input.removal == Removal::AfterDrawing {
        ev.push((lines.remove, remove));
    }
    if row.updates.is_empty() {
        ev.push((lines.next, Message::new("scanline.ev.done").arg("y", y)));
    } else {
        ev.push((lines.next, Message::new("scanline.ev.next").arg("y", y + 1)));
    }
    for u in &row.updates {
        let Some(edge) = et.iter().find(|e| e.id == u.id) else {
            continue;
        };
        let (line, key) = if u.carry {
            (lines.case_b, "scanline.ev.update_b")
        } else {
            (lines.case_a, "scanline.ev.update_a")
        };
        ev.push((
            line,
            Message::new(key)
                .arg("id", u.id)
                .arg("k0", u.k_before)
                .arg("rx", edge.rx)
                .arg("sum", u.k_before + edge.rx)
                .arg("dy", edge.dy)
                .arg("x0", u.x_before)
                .arg("dx", edge.dx)
                .arg("x", u.x)
                .arg("k", u.k),
        ));
    }
    ev
}

pub(super) fn build_trace(
    input: &ScanlineInput,
    et: &[EdgeRecord],
    dropped: &[DroppedEdge],
    rows: &[ScanlineRow],
    pixel_count: u64,
    differences: &[RowDifference],
) -> Trace {
    let gouraud = input.colours.is_some();
    let wrong_mode = input.removal == Removal::AfterDrawing;
    let mut columns = vec![
        ("y", "y"),
        ("taken_in", "scanline.col.taken_in"),
        ("removed", "scanline.col.removed"),
        ("aet", "scanline.col.aet"),
        ("intersections", "scanline.col.intersections"),
        ("spans", "scanline.col.spans"),
        ("pixels", "scanline.col.pixels"),
    ];
    if wrong_mode {
        columns.push(("difference", "scanline.col.difference"));
    }
    let table = Table::new("trace", "scanline.table", &columns);
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut trace = Trace::new("scanline", "scanline.title", input_json, table);
    let (code, lines) = pseudocode(input);
    trace.pseudocode = code;

    // The ET, the dropped edges, and the AET of every scanline: the tables a student writes.
    let mut et_table = Table::new(
        "edge_table",
        "scanline.et",
        &[
            ("id", "ID"),
            ("x", "x"),
            ("k", "k"),
            ("ymin", "y_min"),
            ("ymax", "y_max"),
            ("dx", "dx"),
            ("rx", "rx"),
            ("dy", "Δy"),
        ],
    );
    for e in et {
        et_table.push(
            None,
            vec![
                Value::from(e.id),
                Value::from(e.x),
                Value::from(e.k),
                Value::from(e.y_min),
                Value::from(e.y_max),
                Value::from(e.dx),
                Value::from(e.rx),
                Value::from(e.dy),
            ],
        );
    }
    trace.tables.push(et_table);
    if !dropped.is_empty() {
        let mut t = Table::new(
            "dropped_edges",
            "scanline.dropped",
            &[
                ("id", "ID"),
                ("from", "scanline.col.from"),
                ("to", "scanline.col.to"),
            ],
        );
        for d in dropped {
            t.push(
                None,
                vec![Value::from(d.id), Value::tuple(d.from), Value::tuple(d.to)],
            );
        }
        trace.tables.push(t);
    }
    let mut aet_all_cols = vec![
        ("y", "y"),
        ("id", "ID"),
        ("x", "x"),
        ("k", "k"),
        ("sx", "s_x = x + k/Δy"),
        ("sx_dec", "scanline.col.sx_dec"),
        ("px", "p_x"),
    ];
    if gouraud {
        aet_all_cols.push(("colour", "scanline.col.colour"));
    }
    let mut aet_all = Table::new("aet", "scanline.aet", &aet_all_cols);

    for (i, row) in rows.iter().enumerate() {
        let order: Vec<usize> = row.aet.iter().map(|a| a.id).collect();
        let mut cells = vec![
            Value::from(row.y),
            ids_value(&row.taken_in),
            ids_value(&row.removed),
            ids_value(&order),
            intersections_value(&row.aet),
            runs_value(&row.spans),
            Value::Int(row.pixel_count() as i64),
        ];
        if wrong_mode {
            cells.push(match &row.difference {
                None => Value::Text("—".into()),
                Some(d) => {
                    let mut parts = Vec::new();
                    if !d.missing.is_empty() {
                        parts.push(format!("−{}", runs_value(&d.missing)));
                    }
                    if !d.extra.is_empty() {
                        parts.push(format!("+{}", runs_value(&d.extra)));
                    }
                    Value::Text(parts.join(" "))
                }
            });
        }
        trace.table.push(Some(i), cells);
        for a in &row.aet {
            let mut cells = vec![
                Value::from(row.y),
                Value::from(a.id),
                Value::from(a.x),
                Value::from(a.k),
                Value::Text(a.sx_text()),
                Value::Num(a.sx.to_f64()),
                Value::from(a.px),
            ];
            if gouraud {
                cells.push(colour_value(a.colour));
            }
            aet_all.push(Some(i), cells);
        }

        let key = match (wrong_mode, row.difference.is_some()) {
            (false, _) => "scanline.msg.row",
            (true, false) => "scanline.msg.row_after",
            (true, true) => "scanline.msg.row_after_wrong",
        };
        let (missing, extra) = row
            .difference
            .as_ref()
            .map_or((Value::None, Value::None), |d| {
                (runs_value(&d.missing), runs_value(&d.extra))
            });
        let message = Message::new(key)
            .arg("y", row.y)
            .arg("taken", ids_value(&row.taken_in))
            .arg("removed", ids_value(&row.removed))
            .arg("aet", ids_value(&order))
            .arg("spans", runs_value(&row.spans))
            .arg("pixels", row.pixel_count() as i64)
            .arg("missing", missing)
            .arg("extra", extra);
        let mut step = Step::new(lines.fill, message)
            .var("y", row.y)
            .var("|AET|", row.aet.len())
            .var("scanline.var.pixels", row.pixel_count() as i64)
            .row(i);
        step.tables.push(aet_table(
            "aet_before",
            "scanline.aet_before",
            &row.aet_unsorted,
            false,
            gouraud,
        ));
        step.tables.push(aet_table(
            "aet",
            "scanline.aet_sorted",
            &row.aet,
            true,
            gouraud,
        ));
        let mut updates = Table::new(
            "updates",
            "scanline.updates",
            &[
                ("id", "ID"),
                ("test", "k + rx < Δy?"),
                ("case", "scanline.col.case"),
                ("x", "x"),
                ("k", "k"),
            ],
        );
        for u in &row.updates {
            let rx = et.iter().find(|e| e.id == u.id).map_or(0, |e| e.rx);
            let dy = et.iter().find(|e| e.id == u.id).map_or(0, |e| e.dy);
            updates.push(
                None,
                vec![
                    Value::from(u.id),
                    Value::Text(format!(
                        "{} + {rx} = {} {} {dy}",
                        u.k_before,
                        u.k_before + rx,
                        if u.carry { "≥" } else { "<" }
                    )),
                    Value::Text(if u.carry { "x + dx + 1" } else { "x + dx" }.into()),
                    Value::from(u.x),
                    Value::from(u.k),
                ],
            );
        }
        step.tables.push(updates);

        let events: Vec<serde_json::Value> = row_events(input, et, row, lines)
            .into_iter()
            .map(|(line, m)| serde_json::json!({ "line": line, "message": m }))
            .collect();
        let d = &mut step.data;
        d.insert("y".into(), row.y.into());
        d.insert("aet".into(), aet_json(&row.aet));
        d.insert("spans".into(), serde_json::json!(row.spans));
        d.insert("taken_in".into(), serde_json::json!(row.taken_in));
        d.insert("removed".into(), serde_json::json!(row.removed));
        d.insert("aet_unsorted".into(), aet_json(&row.aet_unsorted));
        d.insert(
            "pieces".into(),
            serde_json::to_value(&row.pieces).unwrap_or_default(),
        );
        d.insert("unpaired".into(), serde_json::json!(row.unpaired));
        d.insert(
            "updates".into(),
            serde_json::to_value(&row.updates).unwrap_or_default(),
        );
        d.insert("pixel_count".into(), row.pixel_count().into());
        if let Some(diff) = &row.difference {
            d.insert(
                "difference".into(),
                serde_json::to_value(diff).unwrap_or_default(),
            );
        }
        d.insert("events".into(), serde_json::Value::Array(events));
        trace.push(step);
    }
    trace.tables.push(aet_all);

    // Summary and result.
    let sum_key = match input.rule {
        Rule::HalfOpen => "scanline.sum.pixels_half_open",
        Rule::Closed => "scanline.sum.pixels_closed",
    };
    trace.summary.push(
        Message::new(sum_key)
            .arg("n", pixel_count as i64)
            .arg("rows", rows.len()),
    );
    if !dropped.is_empty() {
        let ids: Vec<usize> = dropped.iter().map(|d| d.id).collect();
        trace
            .summary
            .push(Message::new("scanline.sum.dropped").arg("ids", ids_value(&ids)));
    }
    if wrong_mode {
        if differences.is_empty() {
            trace.summary.push(Message::new("scanline.sum.after_same"));
        } else {
            let ys: Vec<String> = differences.iter().map(|d| d.y.to_string()).collect();
            trace.summary.push(
                Message::new("scanline.sum.after_wrong")
                    .arg("n", differences.len())
                    .arg("ys", ys.join(", ")),
            );
        }
    }
    if gouraud {
        trace.summary.push(Message::new("scanline.sum.gouraud"));
    }
    let listed = pixel_count <= MAX_LISTED_PIXELS;
    if !listed {
        trace
            .summary
            .push(Message::new("scanline.sum.omitted").arg("n", pixel_count as i64));
    }
    let mut result = serde_json::Map::new();
    if listed {
        let pixels: Vec<[i64; 2]> = rows
            .iter()
            .flat_map(|r| {
                r.spans
                    .iter()
                    .flat_map(move |&[a, b]| (a..=b).map(move |x| [x, r.y]))
            })
            .collect();
        result.insert("pixels".into(), serde_json::json!(pixels));
    }
    result.insert("pixels_listed".into(), listed.into());
    result.insert("pixel_count".into(), pixel_count.into());
    result.insert(
        "edge_table".into(),
        serde_json::Value::Array(
            et.iter()
                .map(|e| {
                    serde_json::json!({
                        "id": e.id, "x": e.x, "k": e.k, "ymin": e.y_min, "ymax": e.y_max,
                        "dx": e.dx, "rx": e.rx, "dy": e.dy,
                    })
                })
                .collect(),
        ),
    );
    result.insert(
        "dropped_edges".into(),
        serde_json::Value::Array(
            dropped
                .iter()
                .map(|d| serde_json::json!({ "id": d.id, "from": d.from, "to": d.to }))
                .collect(),
        ),
    );
    result.insert(
        "rule".into(),
        serde_json::to_value(input.rule).unwrap_or_default(),
    );
    result.insert(
        "removal".into(),
        serde_json::to_value(input.removal).unwrap_or_default(),
    );
    result.insert("scanlines".into(), rows.len().into());
    result.insert(
        "wrong_scanlines".into(),
        serde_json::to_value(differences).unwrap_or_default(),
    );
    trace.result = serde_json::Value::Object(result);
    trace
}
