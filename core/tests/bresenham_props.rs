//! Exact properties of Bresenham's algorithm over random lines in all octants.
//!
//! The oracle is integer arithmetic written here from the definitions, never the module's own
//! loop: the ideal line through the endpoints, the nearest pixel in the minor axis, and the
//! decision variable `d = 2·F(M)` with `F(x, y) = Dy·x − Dx·y + b` of the reduced problem.
//!
//! The tie rule outside the basic octant follows from the course's reduction (swap x/y when
//! |Dy| > |Dx|, swap the endpoints when the driving coordinate decreases, mirror the minor
//! coordinate when it decreases): `Ties::Ne` takes the larger reduced minor coordinate, i.e. in
//! original coordinates the one further along the direction the minor coordinate moves as the
//! driving coordinate *increases*.

use cg_core::bresenham::{
    Bresenham, BresenhamError, BresenhamInput, MAX_COORD, MAX_PIXELS, Ties, bresenham, line_pixels,
};
use cg_core::trace::{Trace, Value};
use proptest::prelude::*;
use std::cmp::Ordering;

const R: i64 = 60;

fn run(from: [i64; 2], to: [i64; 2], ties: Ties) -> Bresenham {
    bresenham(&BresenhamInput { from, to, ties }).expect("a valid line")
}

fn ties() -> impl Strategy<Value = Ties> {
    prop_oneof![Just(Ties::Ne), Just(Ties::E)]
}

fn point() -> impl Strategy<Value = [i64; 2]> {
    (-R..=R, -R..=R).prop_map(|(x, y)| [x, y])
}

/// Random lines in every octant, with the degenerate and tie-prone cases over-represented.
fn line() -> impl Strategy<Value = ([i64; 2], [i64; 2])> {
    let sign = || prop_oneof![Just(-1i64), Just(1i64)];
    prop_oneof![
        6 => (point(), point()),
        1 => point().prop_map(|a| (a, a)),
        1 => (point(), -R..=R).prop_map(|(a, x)| (a, [x, a[1]])),
        1 => (point(), -R..=R).prop_map(|(a, y)| (a, [a[0], y])),
        1 => (point(), 0..=R, sign()).prop_map(|(a, k, s)| (a, [a[0] + k, a[1] + s * k])),
        1 => (point(), 0..=R, sign()).prop_map(|(a, k, s)| (a, [a[0] - k, a[1] + s * k])),
        // Slope p/q with q even (p odd): a midpoint lies exactly on the line.
        3 => (point(), prop_oneof![Just(2i64), Just(4), Just(6), Just(8)], 0..4i64, 1..=7i64,
              sign(), sign(), any::<bool>())
            .prop_map(|(a, q, j, t, sa, sb, steep)| {
                let p = (2 * j + 1).min(q - 1);
                let (major, minor) = (q * t, p * t);
                let (dx, dy) = if steep { (minor, major) } else { (major, minor) };
                (a, [a[0] + sa * dx, a[1] + sb * dy])
            }),
    ]
}

/// Which coordinate drives (x when |Dx| ≥ |Dy|, as the course swaps only when |Dy| > |Dx|),
/// as `(x_drives, a0, b0, Da, Db)`: driving and minor start coordinates and deltas.
fn axes(from: [i64; 2], to: [i64; 2]) -> (bool, i64, i64, i64, i64) {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    if dx.abs() >= dy.abs() {
        (true, from[0], from[1], dx, dy)
    } else {
        (false, from[1], from[0], dy, dx)
    }
}

/// The exact nearest-pixel line from `from` to `to`, in order: at every driving coordinate the
/// integer nearest to the ideal minor coordinate; a tie broken as described in the module doc.
fn reference(from: [i64; 2], to: [i64; 2], ties: Ties) -> Vec<[i64; 2]> {
    let (x_drives, a0, b0, da, db) = axes(from, to);
    let n = da.abs();
    if n == 0 {
        return vec![from];
    }
    let up_on_tie = match ties {
        Ties::Ne => da * db > 0,
        Ties::E => da * db < 0,
    };
    (0..=n)
        .map(|k| {
            let a = a0 + da.signum() * k;
            let num = b0 * n + db * k; // ideal minor coordinate · n
            let (fl, rem) = (num.div_euclid(n), num.rem_euclid(n));
            let b = match (2 * rem).cmp(&n) {
                Ordering::Less => fl,
                Ordering::Greater => fl + 1,
                Ordering::Equal => fl + i64::from(up_on_tie),
            };
            if x_drives { [a, b] } else { [b, a] }
        })
        .collect()
}

/// The geometric properties every rasterised line must have.
fn check_geometry(from: [i64; 2], to: [i64; 2], px: &[[i64; 2]]) -> Result<(), TestCaseError> {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    prop_assert_eq!(px.len() as i64, dx.abs().max(dy.abs()) + 1);
    prop_assert_eq!(px.first(), Some(&from));
    prop_assert_eq!(px.last(), Some(&to));
    let (x_drives, a0, b0, da, db) = axes(from, to);
    let split = |p: [i64; 2]| if x_drives { (p[0], p[1]) } else { (p[1], p[0]) };
    for w in px.windows(2) {
        let ((a, b), (a2, b2)) = (split(w[0]), split(w[1]));
        prop_assert_eq!(a2 - a, da.signum(), "driving step {:?} → {:?}", w[0], w[1]);
        prop_assert!(
            b2 == b || b2 - b == db.signum(),
            "minor step {:?} → {:?} (Db = {})",
            w[0],
            w[1],
            db
        );
    }
    // Within ½ of the ideal line in the minor axis: |2·(b·D − ideal·D)| ≤ |D|, where
    // ideal·D = b0·D + Db·(a − a0) is an integer.
    for &p in px {
        let (a, b) = split(p);
        if da == 0 {
            prop_assert_eq!(p, from);
            continue;
        }
        let dev = 2 * (b * da - (b0 * da + db * (a - a0)));
        prop_assert!(dev.abs() <= da.abs(), "{:?} is {}/{} off", p, dev, 2 * da);
    }
    Ok(())
}

/// The course's reduction, written out independently: `(swap_xy, reversed, mirror, u0, v0, u1,
/// v1)`.
#[allow(clippy::type_complexity)]
fn reduce(from: [i64; 2], to: [i64; 2]) -> (bool, bool, bool, i64, i64, i64, i64) {
    let swap = (to[1] - from[1]).abs() > (to[0] - from[0]).abs();
    let s = |p: [i64; 2]| if swap { (p[1], p[0]) } else { (p[0], p[1]) };
    let (mut p, mut q) = (s(from), s(to));
    let reversed = q.0 < p.0;
    if reversed {
        std::mem::swap(&mut p, &mut q);
    }
    let mirror = q.1 < p.1;
    let m = |v: i64| if mirror { -v } else { v };
    (swap, reversed, mirror, p.0, m(p.1), q.0, m(q.1))
}

fn col(b: &Bresenham, key: &str) -> Option<usize> {
    b.trace.table.columns.iter().position(|c| c.key == key)
}

fn d_column(b: &Bresenham) -> Vec<Value> {
    let d = col(b, "d").expect("d column");
    b.trace
        .table
        .rows
        .iter()
        .map(|r| r.cells[d].clone())
        .collect()
}

fn compass(dx: i64, dy: i64) -> &'static str {
    match (dx, dy) {
        (1, 0) => "E",
        (1, 1) => "NE",
        (0, 1) => "N",
        (-1, 1) => "NW",
        (-1, 0) => "W",
        (-1, -1) => "SW",
        (0, -1) => "S",
        (1, -1) => "SE",
        _ => "?",
    }
}

/// The trace table, cell by cell, against `d = 2·F(M)` of the independently reduced problem.
fn check_table(
    from: [i64; 2],
    to: [i64; 2],
    ties: Ties,
    b: &Bresenham,
) -> Result<(), TestCaseError> {
    let (swap, reversed, mirror, u0, v0, u1, v1) = reduce(from, to);
    prop_assert_eq!(
        (
            b.reduction.swap_xy,
            b.reduction.reversed,
            b.reduction.mirror
        ),
        (swap, reversed, mirror)
    );
    let (big_dx, big_dy) = (u1 - u0, v1 - v0);
    prop_assert!(0 <= big_dy && big_dy <= big_dx);
    let c = big_dx * v0 - big_dy * u0; // F(u0, v0) = 0
    let two_f = |x2: i64, y2: i64| big_dy * x2 - big_dx * y2 + 2 * c; // 2·F(x2/2, y2/2)
    prop_assert_eq!(two_f(2 * u1, 2 * v1), 0, "the line passes through the end");
    // The variables of the set-up steps.
    let s = &b.trace.steps;
    prop_assert_eq!(s[0].get("(u_0, v_0)"), Some(&Value::tuple([u0, v0])));
    prop_assert_eq!(s[0].get("(u_1, v_1)"), Some(&Value::tuple([u1, v1])));
    prop_assert_eq!(s[1].get("Dx"), Some(&Value::Int(big_dx)));
    prop_assert_eq!(s[1].get("Dy"), Some(&Value::Int(big_dy)));
    prop_assert_eq!(s[2].get("d"), Some(&Value::Int(2 * big_dy - big_dx)));
    prop_assert_eq!(s[2].get("inc_E"), Some(&Value::Int(2 * big_dy)));
    prop_assert_eq!(s[2].get("inc_NE"), Some(&Value::Int(2 * (big_dy - big_dx))));

    let to_reduced = |p: [i64; 2]| {
        let (a, b) = if swap { (p[1], p[0]) } else { (p[0], p[1]) };
        (a, if mirror { -b } else { b })
    };
    let key = |k: &str| col(b, k).expect(k);
    let (cx, cy, cm, cd, cdec, cmove, cnext) = (
        key("x"),
        key("y"),
        key("m"),
        key("d"),
        key("decision"),
        key("move"),
        key("d_next"),
    );
    let reduced_cols = col(b, "u").zip(col(b, "v"));
    prop_assert_eq!(reduced_cols.is_some(), swap || reversed || mirror);
    let rows = &b.trace.table.rows;
    prop_assert_eq!(rows.len() as i64, big_dx + 1);
    let mut d_values = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let p = [
            row.cells[cx].as_f64().expect("x") as i64,
            row.cells[cy].as_f64().expect("y") as i64,
        ];
        prop_assert_eq!(row.cells[0].clone(), Value::from(i));
        prop_assert_eq!(p, b.plot_order[i]);
        let (u, v) = to_reduced(p);
        prop_assert_eq!(u, u0 + i as i64, "one column per row");
        if let Some((cu, cv)) = reduced_cols {
            prop_assert_eq!(&row.cells[cu], &Value::Int(u));
            prop_assert_eq!(&row.cells[cv], &Value::Int(v));
        }
        if i + 1 == rows.len() {
            for k in [cm, cd, cdec, cmove, cnext] {
                prop_assert_eq!(&row.cells[k], &Value::None, "last row, column {}", k);
            }
            continue;
        }
        // M = (u + 1, v + ½), d = 2·F(M).
        let d = two_f(2 * (u + 1), 2 * v + 1);
        d_values.push(d);
        prop_assert_eq!(
            &row.cells[cm],
            &Value::List(vec![Value::Int(u + 1), Value::Num(v as f64 + 0.5)])
        );
        prop_assert_eq!(&row.cells[cd], &Value::Int(d), "row {}", i);
        let go_e = match ties {
            Ties::Ne => d < 0,
            Ties::E => d <= 0,
        };
        prop_assert_eq!(
            &row.cells[cdec],
            &Value::from(if go_e { "E" } else { "NE" })
        );
        let next = b.plot_order[i + 1];
        let (_, v_next) = to_reduced(next);
        prop_assert_eq!(
            v_next - v,
            i64::from(!go_e),
            "the decision is what was plotted"
        );
        prop_assert_eq!(
            &row.cells[cmove],
            &Value::from(compass(next[0] - p[0], next[1] - p[1]))
        );
        let d_next = two_f(2 * (u + 2), 2 * v_next + 1);
        prop_assert_eq!(&row.cells[cnext], &Value::Int(d_next));
    }
    let tie_count = d_values.iter().filter(|&&d| d == 0).count();
    prop_assert_eq!(&b.trace.result["ties"], &serde_json::json!(tie_count));
    prop_assert_eq!(&b.trace.result["dx"], &serde_json::json!(big_dx));
    prop_assert_eq!(&b.trace.result["dy"], &serde_json::json!(big_dy));
    prop_assert_eq!(&b.trace.result["pixels"], &serde_json::json!(b.pixels));
    Ok(())
}

/// Steps and table rows point at each other consistently; the per-step data matches the frames.
fn check_links(b: &Bresenham) -> Result<(), TestCaseError> {
    let t = &b.trace;
    prop_assert_eq!(b.frames.len(), t.steps.len());
    let cdec = col(b, "decision").expect("decision");
    let cd = col(b, "d").expect("d");
    for (r, row) in t.table.rows.iter().enumerate() {
        let s = row.step.expect("each row names its step");
        let step = &t.steps[s];
        prop_assert_eq!(step.row, Some(r), "row {} → step {}", r, s);
        // The row's step is the one that plotted its pixel.
        prop_assert_eq!(step.line, Some(if r == 0 { 3 } else { 9 }));
        prop_assert_eq!(
            step.message.args.get("p"),
            Some(&Value::tuple(b.plot_order[r]))
        );
        prop_assert_eq!(b.frames[s].plotted, r + 1);
        // Every step of this row: the plot, then (except the last row) one test and one move.
        let of_row: Vec<usize> = (0..t.steps.len())
            .filter(|&i| t.steps[i].row == Some(r))
            .collect();
        let lines: Vec<Option<usize>> = of_row.iter().map(|&i| t.steps[i].line).collect();
        if r + 1 == t.table.rows.len() {
            prop_assert_eq!(of_row, vec![s]);
        } else {
            let mv = if row.cells[cdec] == Value::from("E") {
                6
            } else {
                8
            };
            prop_assert_eq!(
                lines,
                vec![Some(if r == 0 { 3 } else { 9 }), Some(5), Some(mv)]
            );
            prop_assert_eq!(of_row[0], s);
            prop_assert_eq!(t.steps[of_row[1]].get("d"), Some(&row.cells[cd]));
            prop_assert!(b.frames[of_row[1]].midpoint.is_some());
            prop_assert_eq!(b.frames[of_row[2]].chosen, Some(usize::from(mv == 8)));
        }
    }
    // Rows only move forward; the first three steps (reduction, deltas, start value) have none.
    let rows: Vec<usize> = t.steps.iter().filter_map(|s| s.row).collect();
    prop_assert!(rows.windows(2).all(|w| w[0] <= w[1]));
    prop_assert!(t.steps[..3].iter().all(|s| s.row.is_none()));
    prop_assert_eq!(rows.len(), t.steps.len() - 3);
    for (step, frame) in t.steps.iter().zip(&b.frames) {
        prop_assert_eq!(&step.data["plotted"], &serde_json::json!(frame.plotted));
        prop_assert_eq!(
            step.data.get("midpoint").cloned(),
            frame.midpoint.map(|m| serde_json::json!(m))
        );
        prop_assert!(step.line.is_some_and(|l| l < t.pseudocode.len()));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    /// Count, endpoints, unit steps, within ½, and equal to the exact nearest-pixel line.
    #[test]
    fn pixels_are_the_nearest_pixel_line((from, to) in line(), ties in ties()) {
        let b = run(from, to, ties);
        check_geometry(from, to, &b.pixels)?;
        prop_assert_eq!(&b.pixels, &reference(from, to, ties));
        prop_assert_eq!(&line_pixels(from, to, ties).expect("in range"), &b.pixels);
        let mut order = b.pixels.clone();
        if b.reduction.reversed {
            order.reverse();
        }
        prop_assert_eq!(&b.plot_order, &order);
        let (_, _, _, da, _) = axes(from, to);
        prop_assert_eq!(b.reduction.reversed, da < 0);
    }

    /// The d column is 2·F(M) of the reduced problem; decisions, moves and d_next follow.
    #[test]
    fn table_is_two_f_of_the_midpoint((from, to) in line(), ties in ties()) {
        let b = run(from, to, ties);
        check_table(from, to, ties, &b)?;
        check_links(&b)?;
    }

    /// A line drawn backwards gives the same pixels in reverse order, from the same reduced
    /// problem (the same d column).
    #[test]
    fn reverse_gives_the_same_pixels((from, to) in line(), ties in ties()) {
        let fwd = run(from, to, ties);
        let back = run(to, from, ties);
        let mut rev = fwd.pixels.clone();
        rev.reverse();
        prop_assert_eq!(&back.pixels, &rev);
        prop_assert_eq!(&back.plot_order, &fwd.plot_order);
        prop_assert_eq!(d_column(&back), d_column(&fwd));
        prop_assert_eq!(back.reduction.swap_xy, fwd.reduction.swap_xy);
        prop_assert_eq!(back.reduction.mirror, fwd.reduction.mirror);
        prop_assert_eq!(back.reduction.reversed, from != to && !fwd.reduction.reversed);
    }

    /// NE and E differ exactly at the pixels chosen by a test with d = 0, in both traces.
    #[test]
    fn tie_rules_differ_only_at_ties((from, to) in line()) {
        let ne = run(from, to, Ties::Ne);
        let e = run(from, to, Ties::E);
        prop_assert_eq!(ne.reduction, e.reduction);
        prop_assert_eq!(ne.plot_order[0], e.plot_order[0]);
        let (dn, de) = (d_column(&ne), d_column(&e));
        for i in 0..ne.plot_order.len() - 1 {
            let differs = ne.plot_order[i + 1] != e.plot_order[i + 1];
            prop_assert_eq!(differs, dn[i] == Value::Int(0), "pixel {} vs NE's d", i + 1);
            prop_assert_eq!(differs, de[i] == Value::Int(0), "pixel {} vs E's d", i + 1);
        }
        if !dn.contains(&Value::Int(0)) {
            prop_assert_eq!(&ne.trace.table, &e.trace.table);
            prop_assert_eq!(&ne.pixels, &e.pixels);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    /// The JSON form loads back into the identical trace.
    #[test]
    fn trace_json_round_trips((from, to) in line(), ties in ties()) {
        let b = run(from, to, ties);
        let json = b.trace.to_json();
        let back = Trace::from_json(&json).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(&back, &b.trace);
        prop_assert_eq!(back.to_json(), json);
    }

    /// Any i64 coordinates: a line or a clear error, never a panic.
    #[test]
    fn any_coordinates_give_a_line_or_an_error(c in prop::array::uniform4(coordinate())) {
        let (from, to) = ([c[0], c[1]], [c[2], c[3]]);
        let r = bresenham(&BresenhamInput { from, to, ties: Ties::Ne });
        let bad = c.iter().find(|c| c.unsigned_abs() > MAX_COORD.unsigned_abs());
        match (r, bad) {
            (Err(BresenhamError::OutOfRange(got)), Some(&first)) => prop_assert_eq!(got, first),
            (Err(BresenhamError::TooLong(n)), None) => {
                prop_assert_eq!(n, (c[2] - c[0]).abs().max((c[3] - c[1]).abs()) + 1);
                prop_assert!(n > MAX_PIXELS);
            }
            (Ok(b), None) => check_geometry(from, to, &b.pixels)?,
            (other, bad) => prop_assert!(
                false, "{:?} for {:?} (out of range: {:?})", other.map(|b| b.pixels.len()), c, bad
            ),
        }
    }
}

/// Coordinates from everywhere in i64, with the range limits and short lines near them.
fn coordinate() -> impl Strategy<Value = i64> {
    prop_oneof![
        any::<i64>(),
        Just(i64::MIN),
        Just(i64::MAX),
        Just(MAX_COORD),
        Just(-MAX_COORD),
        Just(MAX_COORD + 1),
        Just(-MAX_COORD - 1),
        -2 * MAX_COORD..=2 * MAX_COORD,
        -100i64..=100,
    ]
}

/// Every pair of endpoints in a small grid: exactly the nearest-pixel line, both tie rules.
#[test]
fn exhaustive_small_grid() {
    let pts: Vec<[i64; 2]> = (-5..=5)
        .flat_map(|x| (-5..=5).map(move |y| [x, y]))
        .collect();
    let mut ties_seen = 0;
    for &from in &pts {
        for &to in &pts {
            for ties in [Ties::Ne, Ties::E] {
                let b = run(from, to, ties);
                assert_eq!(
                    b.pixels,
                    reference(from, to, ties),
                    "{from:?} → {to:?} {ties:?}"
                );
                ties_seen += b.trace.result["ties"].as_u64().unwrap_or(0);
            }
        }
    }
    assert!(ties_seen > 1000, "{ties_seen}");
}

/// Edge values of the accepted range.
#[test]
fn range_limits() {
    let m = MAX_COORD;
    assert!(
        bresenham(&BresenhamInput {
            from: [m, -m],
            to: [m, -m],
            ties: Ties::Ne
        })
        .is_ok()
    );
    for c in [m + 1, -m - 1, i64::MIN, i64::MAX] {
        let r = bresenham(&BresenhamInput {
            from: [0, 0],
            to: [0, c],
            ties: Ties::Ne,
        });
        assert_eq!(r.expect_err("out of range"), BresenhamError::OutOfRange(c));
    }
    // MAX_PIXELS pixels are accepted, one more is refused.
    let ok = run([0, 0], [MAX_PIXELS - 1, 7], Ties::Ne);
    assert_eq!(ok.pixels.len() as i64, MAX_PIXELS);
    let r = bresenham(&BresenhamInput {
        from: [0, 0],
        to: [3, MAX_PIXELS],
        ties: Ties::E,
    });
    assert_eq!(
        r.expect_err("too long"),
        BresenhamError::TooLong(MAX_PIXELS + 1)
    );
}
