//! Bresenham against scikit-image's `draw.line`.
//!
//! The reference vectors in `data/bresenham_skimage.json` come from
//! `scripts/bresenham_reference.py` (regenerate with `python3 scripts/bresenham_reference.py`).
//! skimage's tie rule (`while d >= 0: step the minor coordinate`) is the course's `Ties::Ne`.

use cg_core::bresenham::{BresenhamInput, Ties, bresenham, line_pixels};
use cg_core::trace::Value;
use serde::Deserialize;

#[derive(Deserialize)]
struct Reference {
    #[serde(rename = "reference")]
    generated_by: String,
    lines_with_ties: usize,
    octant_lines_with_ties: usize,
    lines: Vec<BasicLine>,
    octants: Vec<OctantLine>,
}

#[derive(Deserialize)]
struct BasicLine {
    from: [i64; 2],
    to: [i64; 2],
    note: String,
    pixels: Vec<[i64; 2]>,
}

#[derive(Deserialize)]
struct OctantLine {
    from: [i64; 2],
    to: [i64; 2],
    /// skimage's `line(from → to)`.
    pixels: Vec<[i64; 2]>,
    /// skimage's `line(to → from)`.
    pixels_reversed: Vec<[i64; 2]>,
}

fn load() -> Reference {
    let text = include_str!("data/bresenham_skimage.json");
    serde_json::from_str(text).expect("the reference file parses")
}

fn run(from: [i64; 2], to: [i64; 2], ties: Ties) -> cg_core::bresenham::Bresenham {
    bresenham(&BresenhamInput { from, to, ties }).expect("a valid line")
}

/// The number of table rows whose decision variable is exactly 0.
fn ties_in_table(b: &cg_core::bresenham::Bresenham) -> usize {
    let d = b
        .trace
        .table
        .columns
        .iter()
        .position(|c| c.key == "d")
        .expect("a d column");
    b.trace
        .table
        .rows
        .iter()
        .filter(|r| r.cells[d] == Value::Int(0))
        .count()
}

#[test]
fn reference_file_is_what_the_script_says() {
    let r = load();
    assert!(
        r.generated_by.starts_with("skimage.draw.line"),
        "{}",
        r.generated_by
    );
    assert_eq!(r.lines.len(), 420);
    assert_eq!(r.octants.len(), 400);
    // Hand-picked cases the brief asks for are present.
    let has = |from: [i64; 2], to: [i64; 2]| r.lines.iter().any(|l| l.from == from && l.to == to);
    assert!(has([0, 0], [6, 3]), "tie line");
    assert!(has([1, 3], [10, 3]), "horizontal");
    assert!(has([0, 0], [7, 7]), "45°");
    assert!(has([3, 3], [3, 3]), "single point");
    for l in &r.lines {
        let (dx, dy) = (l.to[0] - l.from[0], l.to[1] - l.from[1]);
        assert!(
            (0..=dx).contains(&dy),
            "slope in [0, 1]: {:?} → {:?}",
            l.from,
            l.to
        );
    }
}

#[test]
fn slopes_0_to_1_equal_skimage_exactly() {
    let r = load();
    let mut with_ties = 0;
    let mut total_ties = 0;
    for l in &r.lines {
        let b = run(l.from, l.to, Ties::Ne);
        assert_eq!(
            b.pixels, l.pixels,
            "bresenham() vs skimage for {:?} → {:?} ({})",
            l.from, l.to, l.note
        );
        assert_eq!(
            line_pixels(l.from, l.to, Ties::Ne).expect("in range"),
            l.pixels,
            "line_pixels() vs skimage for {:?} → {:?} ({})",
            l.from,
            l.to,
            l.note
        );
        // Slope in [0, 1] with x increasing: no reduction, plotting order = pixel order.
        assert!(b.reduction.is_identity());
        assert_eq!(b.plot_order, l.pixels);
        let ties = ties_in_table(&b);
        assert_eq!(b.trace.result["ties"], ties);
        if ties > 0 {
            with_ties += 1;
            total_ties += ties;
        }
    }
    // The script's own count (from |Dx|/gcd even) agrees with the ties the trace records.
    assert_eq!(with_ties, r.lines_with_ties);
    assert!(with_ties >= 100, "enough lines exercise the tie rule");
    assert!(total_ties >= with_ties);
}

/// skimage breaks ties NE, so `Ties::E` must differ from it on exactly the lines with a tie.
#[test]
fn ties_e_differs_from_skimage_exactly_where_a_tie_occurs() {
    let r = load();
    for l in &r.lines {
        let ne = run(l.from, l.to, Ties::Ne);
        let e = run(l.from, l.to, Ties::E);
        assert_eq!(
            e.pixels,
            line_pixels(l.from, l.to, Ties::E).expect("in range")
        );
        let tie = ties_in_table(&ne) > 0;
        assert_eq!(
            e.pixels != l.pixels,
            tie,
            "{:?} → {:?} ({}): E differs from skimage iff a tie occurs",
            l.from,
            l.to,
            l.note
        );
    }
}

/// The (0,0) → (6,3) example written out: ties at the midpoints (1, ½), (3, 1½), (5, 2½).
#[test]
fn tie_example_by_hand() {
    let r = load();
    let l = r
        .lines
        .iter()
        .find(|l| l.from == [0, 0] && l.to == [6, 3])
        .expect("present");
    let expect = vec![[0, 0], [1, 1], [2, 1], [3, 2], [4, 2], [5, 3], [6, 3]];
    assert_eq!(l.pixels, expect);
    assert_eq!(run([0, 0], [6, 3], Ties::Ne).pixels, expect);
    assert_eq!(
        run([0, 0], [6, 3], Ties::E).pixels,
        vec![[0, 0], [1, 0], [2, 1], [3, 1], [4, 2], [5, 2], [6, 3]]
    );
}

/// All octants. skimage walks from its first argument; the course swaps the endpoints when the
/// driving coordinate decreases. So: equal when the driving coordinate increases; otherwise the
/// course's pixels are skimage's `line(to → from)` reversed; and they differ from skimage's
/// `line(from → to)` exactly on reversed lines with a tie.
#[test]
fn all_octants_against_skimage() {
    let r = load();
    let (mut reversed_with_tie, mut with_ties) = (0, 0);
    for l in &r.octants {
        let b = run(l.from, l.to, Ties::Ne);
        assert_eq!(
            b.pixels,
            line_pixels(l.from, l.to, Ties::Ne).expect("in range")
        );
        let tie = ties_in_table(&b) > 0;
        with_ties += usize::from(tie);
        if b.reduction.reversed {
            let mut expect = l.pixels_reversed.clone();
            expect.reverse();
            assert_eq!(b.pixels, expect, "{:?} → {:?} reversed", l.from, l.to);
            assert_eq!(
                b.pixels != l.pixels,
                tie,
                "{:?} → {:?}: differs from skimage's own direction iff a tie occurs",
                l.from,
                l.to
            );
            reversed_with_tie += usize::from(tie);
        } else {
            assert_eq!(b.pixels, l.pixels, "{:?} → {:?}", l.from, l.to);
        }
        // Both skimage directions hold the same pixel set exactly when no tie occurs.
        let mut a = l.pixels.clone();
        let mut z = l.pixels_reversed.clone();
        a.sort_unstable();
        z.sort_unstable();
        assert_eq!(a == z, !tie, "{:?} → {:?}", l.from, l.to);
    }
    assert_eq!(with_ties, r.octant_lines_with_ties);
    assert!(
        reversed_with_tie >= 30,
        "the documented difference is exercised"
    );
}
