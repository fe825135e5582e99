//! Printable sheets: Markdown and LaTeX, with the picture a task needs (a pixel grid, a
//! window) as SVG files next to the Markdown or as `TikZ` inside the LaTeX.

use super::{Sheet, SheetTable, Task, Topic};
use crate::export::tex_escape;
use crate::i18n::{Lang, Message};
use std::fmt::Write as _;

/// A task's picture in its own coordinates.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Figure {
    /// The drawn area `[x_min, y_min, x_max, y_max]` (integers).
    pub bounds: [i64; 4],
    /// A pixel grid: cells centred on the integer points (otherwise a unit grid with axes).
    pub pixels: bool,
    /// Rectangles `[x_min, y_min, x_max, y_max]` (windows).
    pub rects: Vec<[f64; 4]>,
    /// Open polylines (segments).
    pub lines: Vec<Vec<[f64; 2]>>,
    /// Closed polygons.
    pub polygons: Vec<Vec<[f64; 2]>>,
    /// Labelled points.
    pub points: Vec<([f64; 2], String)>,
}

fn numbers(s: &str) -> Vec<f64> {
    s.split([',', ' '])
        .filter(|p| !p.is_empty())
        .filter_map(|p| match p.split_once('/') {
            Some((a, b)) => Some(a.parse::<f64>().ok()? / b.parse::<f64>().ok()?),
            None => p.parse::<f64>().ok(),
        })
        .collect()
}

fn flag<'a>(argv: &'a [String], name: &str) -> Option<&'a str> {
    argv.iter()
        .position(|a| a == name)
        .and_then(|i| argv.get(i + 1))
        .map(String::as_str)
}

fn flags<'a>(argv: &'a [String], name: &str) -> Vec<&'a str> {
    argv.windows(2)
        .filter(|w| w[0] == name)
        .map(|w| w[1].as_str())
        .collect()
}

fn pairs(v: &[f64]) -> Vec<[f64; 2]> {
    v.chunks_exact(2).map(|c| [c[0], c[1]]).collect()
}

fn bounds_of(points: &[[f64; 2]], margin: i64) -> [i64; 4] {
    let (mut b0, mut b1, mut b2, mut b3) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in points {
        b0 = b0.min(p[0]);
        b1 = b1.min(p[1]);
        b2 = b2.max(p[0]);
        b3 = b3.max(p[1]);
    }
    if b0 > b2 {
        return [0, 0, 1, 1];
    }
    [
        b0.floor() as i64 - margin,
        b1.floor() as i64 - margin,
        b2.ceil() as i64 + margin,
        b3.ceil() as i64 + margin,
    ]
}

/// The picture of `task`, where its topic has one: read back from its own command line.
pub fn figure(task: &Task) -> Option<Figure> {
    let a = &task.argv;
    let label = |i: usize, p: [f64; 2]| (p, format!("P{}", i + 1));
    match task.topic {
        Topic::Bresenham => {
            let p0 = numbers(flag(a, "--from")?);
            let p1 = numbers(flag(a, "--to")?);
            let pts = [[p0[0], p0[1]], [p1[0], p1[1]]];
            Some(Figure {
                bounds: bounds_of(&pts, 1),
                pixels: true,
                lines: vec![pts.to_vec()],
                points: vec![(pts[0], "P₀".into()), (pts[1], "P₁".into())],
                ..Figure::default()
            })
        }
        Topic::Scanline => {
            let poly = pairs(&numbers(flag(a, "--polygon")?));
            Some(Figure {
                bounds: bounds_of(&poly, 1),
                pixels: true,
                points: poly.iter().enumerate().map(|(i, p)| label(i, *p)).collect(),
                polygons: vec![poly],
                ..Figure::default()
            })
        }
        Topic::ClipLine | Topic::ClipPolygon => {
            let w = numbers(flag(a, "--window")?);
            let window = [w[0], w[1], w[2], w[3]];
            let (shape, closed) = if task.topic == Topic::ClipLine {
                let p1 = numbers(flag(a, "--from")?);
                let p2 = numbers(flag(a, "--to")?);
                (vec![[p1[0], p1[1]], [p2[0], p2[1]]], false)
            } else {
                (pairs(&numbers(flag(a, "--polygon")?)), true)
            };
            let mut all = shape.clone();
            all.extend([[w[0], w[1]], [w[2], w[3]]]);
            Some(Figure {
                bounds: bounds_of(&all, 1),
                pixels: false,
                rects: vec![window],
                points: shape
                    .iter()
                    .enumerate()
                    .map(|(i, p)| label(i, *p))
                    .collect(),
                lines: if closed { vec![] } else { vec![shape.clone()] },
                polygons: if closed { vec![shape] } else { vec![] },
            })
        }
        Topic::Wtv => {
            let w = numbers(flag(a, "--window")?);
            let pts: Vec<[f64; 2]> = flags(a, "--point")
                .iter()
                .map(|p| numbers(p))
                .filter(|v| v.len() == 2)
                .map(|v| [v[0], v[1]])
                .collect();
            let mut all = pts.clone();
            all.extend([[w[0], w[1]], [w[2], w[3]]]);
            Some(Figure {
                bounds: bounds_of(&all, 1),
                pixels: false,
                rects: vec![[w[0], w[1], w[2], w[3]]],
                points: pts.iter().enumerate().map(|(i, p)| label(i, *p)).collect(),
                ..Figure::default()
            })
        }
        _ => None,
    }
}

/// The figure as `TikZ`: at most 10 cm wide and 5 cm high, so that the task's table fits
/// below it on the same page.
pub fn tikz(f: &Figure) -> String {
    let [x0, y0, x1, y1] = f.bounds;
    let width = (x1 - x0).max(1) as f64;
    let height = (y1 - y0).max(1) as f64;
    let scale = (10.0 / width).min(5.0 / height).min(0.8);
    let mut s = String::new();
    let _ = writeln!(s, "\\begin{{tikzpicture}}[scale={scale:.3}]");
    if f.pixels {
        let _ = writeln!(
            s,
            "\\draw[step=1,gray!50,very thin,shift={{(-0.5,-0.5)}}] ({x0},{y0}) grid ({},{});",
            x1 + 1,
            y1 + 1
        );
        for x in x0..=x1 {
            let _ = writeln!(
                s,
                "\\node[below,font=\\tiny] at ({x},{}) {{{x}}};",
                y0 as f64 - 0.5
            );
        }
        for y in y0..=y1 {
            let _ = writeln!(
                s,
                "\\node[left,font=\\tiny] at ({},{y}) {{{y}}};",
                x0 as f64 - 0.5
            );
        }
    } else {
        let _ = writeln!(
            s,
            "\\draw[step=1,gray!30,very thin] ({x0},{y0}) grid ({x1},{y1});"
        );
        if x0 <= 0 && 0 <= x1 {
            let _ = writeln!(
                s,
                "\\draw[->,gray] (0,{y0}) -- (0,{}) node[above] {{$y$}};",
                y1 as f64 + 0.3
            );
        }
        if y0 <= 0 && 0 <= y1 {
            let _ = writeln!(
                s,
                "\\draw[->,gray] ({x0},0) -- ({},0) node[right] {{$x$}};",
                x1 as f64 + 0.3
            );
        }
        for x in x0..=x1 {
            let _ = writeln!(s, "\\node[below,font=\\tiny] at ({x},{y0}) {{{x}}};");
        }
        for y in y0..=y1 {
            let _ = writeln!(s, "\\node[left,font=\\tiny] at ({x0},{y}) {{{y}}};");
        }
    }
    for r in &f.rects {
        let _ = writeln!(
            s,
            "\\draw[thick,blue] ({},{}) rectangle ({},{});",
            r[0], r[1], r[2], r[3]
        );
    }
    let path = |pts: &[[f64; 2]]| {
        pts.iter()
            .map(|p| format!("({},{})", p[0], p[1]))
            .collect::<Vec<_>>()
            .join(" -- ")
    };
    for l in &f.lines {
        let _ = writeln!(s, "\\draw[thick] {};", path(l));
    }
    for p in &f.polygons {
        let _ = writeln!(s, "\\draw[thick] {} -- cycle;", path(p));
    }
    for (p, name) in &f.points {
        let _ = writeln!(
            s,
            "\\fill ({},{}) circle (2pt) node[above right,font=\\small] {{{}}};",
            p[0],
            p[1],
            tex_escape(name)
        );
    }
    let _ = writeln!(s, "\\end{{tikzpicture}}");
    s
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The figure as an SVG image (32 px per unit, y up).
pub fn svg(f: &Figure) -> String {
    const U: f64 = 32.0;
    let [x0, y0, x1, y1] = f.bounds;
    let (pad, w, h) = (24.0, (x1 - x0 + 1) as f64 * U, (y1 - y0 + 1) as f64 * U);
    let sx = |x: f64| pad + (x - x0 as f64 + 0.5) * U;
    let sy = |y: f64| pad + (y1 as f64 + 0.5 - y) * U;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" font-family="sans-serif" font-size="12">"#,
        w + 2.0 * pad,
        h + 2.0 * pad
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    // Grid lines: between pixels for a pixel grid, through the integers otherwise.
    let off = if f.pixels { 0.5 } else { 0.0 };
    for x in x0..=x1 + i64::from(f.pixels) {
        let gx = sx(x as f64 - off);
        let _ = writeln!(
            s,
            r##"<line x1="{gx}" y1="{}" x2="{gx}" y2="{}" stroke="#bbb" stroke-width="0.6"/>"##,
            sy(y1 as f64 + 0.5),
            sy(y0 as f64 - 0.5)
        );
    }
    for y in y0..=y1 + i64::from(f.pixels) {
        let gy = sy(y as f64 - off);
        let _ = writeln!(
            s,
            r##"<line x1="{}" y1="{gy}" x2="{}" y2="{gy}" stroke="#bbb" stroke-width="0.6"/>"##,
            sx(x0 as f64 - 0.5),
            sx(x1 as f64 + 0.5)
        );
    }
    for x in x0..=x1 {
        let _ = writeln!(
            s,
            r##"<text x="{}" y="{}" text-anchor="middle" fill="#555">{x}</text>"##,
            sx(x as f64),
            h + pad + 14.0
        );
    }
    for y in y0..=y1 {
        let _ = writeln!(
            s,
            r##"<text x="{}" y="{}" text-anchor="end" fill="#555">{y}</text>"##,
            pad - 4.0,
            sy(y as f64) + 4.0
        );
    }
    for r in &f.rects {
        let _ = writeln!(
            s,
            r##"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#1f5fbf" stroke-width="2"/>"##,
            sx(r[0]),
            sy(r[3]),
            (r[2] - r[0]) * U,
            (r[3] - r[1]) * U
        );
    }
    let pts = |p: &[[f64; 2]]| {
        p.iter()
            .map(|q| format!("{},{}", sx(q[0]), sy(q[1])))
            .collect::<Vec<_>>()
            .join(" ")
    };
    for l in &f.lines {
        let _ = writeln!(
            s,
            r#"<polyline points="{}" fill="none" stroke="black" stroke-width="1.5"/>"#,
            pts(l)
        );
    }
    for p in &f.polygons {
        let _ = writeln!(
            s,
            r#"<polygon points="{}" fill="none" stroke="black" stroke-width="1.5"/>"#,
            pts(p)
        );
    }
    for (p, name) in &f.points {
        let _ = writeln!(
            s,
            r#"<circle cx="{}" cy="{}" r="3.5"/><text x="{}" y="{}">{}</text>"#,
            sx(p[0]),
            sy(p[1]),
            sx(p[0]) + 6.0,
            sy(p[1]) - 6.0,
            xml_escape(name)
        );
    }
    let _ = writeln!(s, "</svg>");
    s
}

fn md_cell(s: &str) -> String {
    if s.is_empty() {
        "   ".into()
    } else {
        s.replace('|', "\\|")
    }
}

fn md_table(t: &SheetTable) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| {} |",
        t.columns
            .iter()
            .map(|c| md_cell(c))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(s, "|{}|", vec!["---"; t.columns.len()].join("|"));
    for row in &t.rows {
        let _ = writeln!(
            s,
            "| {} |",
            row.iter()
                .map(|c| md_cell(c))
                .collect::<Vec<_>>()
                .join(" | ")
        );
    }
    s
}

fn heading(sheet: &Sheet, lang: Lang, solutions: bool) -> String {
    Message::new(if solutions {
        "trainer.sheet.solutions"
    } else {
        "trainer.sheet.title"
    })
    .arg("seed", sheet.seed.to_string())
    .render(lang)
}

fn table_title(id: &str, lang: Lang) -> Option<String> {
    let key = match id {
        "edge_table" => "trainer.sheet.et",
        "matrix" => "trainer.sheet.matrix",
        _ => return None,
    };
    Some(Message::new(key).render(lang))
}

/// The sheet as Markdown. `figure_file(i)` names the SVG file of task `i` when the pictures
/// are written next to the sheet (`None`: no pictures).
pub fn markdown(
    sheet: &Sheet,
    tasks: &[Task],
    lang: Lang,
    solutions: bool,
    figure_file: &dyn Fn(usize) -> Option<String>,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# {}\n", heading(sheet, lang, solutions));
    for (i, t) in sheet.tasks.iter().enumerate() {
        let _ = writeln!(
            s,
            "## {} {} (`{}`)\n",
            Message::new("trainer.sheet.task").render(lang),
            i + 1,
            t.id
        );
        let _ = writeln!(s, "{}\n", t.question);
        if tasks.get(i).and_then(figure).is_some()
            && let Some(file) = figure_file(i)
        {
            let _ = writeln!(s, "![{}]({file})\n", t.id);
        }
        for table in &t.tables {
            if let Some(title) = table_title(&table.id, lang) {
                let _ = writeln!(s, "**{title}**\n");
            }
            let _ = writeln!(s, "{}", md_table(table));
        }
    }
    s
}

/// The sheet as a LaTeX document that compiles with pdflatex (booktabs, tikz).
pub fn latex(sheet: &Sheet, tasks: &[Task], lang: Lang, solutions: bool) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "\\documentclass[a4paper,11pt]{{article}}");
    let _ = writeln!(
        s,
        "\\usepackage[margin=2cm,landscape]{{geometry}}\n\\usepackage{{booktabs}}\n\\usepackage{{tikz}}\n\\usepackage{{amssymb}}"
    );
    let _ = writeln!(
        s,
        "\\setlength{{\\parindent}}{{0pt}}\n\\renewcommand{{\\arraystretch}}{{1.3}}"
    );
    let _ = writeln!(s, "\\begin{{document}}");
    let _ = writeln!(
        s,
        "\\section*{{{}}}",
        tex_escape(&heading(sheet, lang, solutions))
    );
    for (i, t) in sheet.tasks.iter().enumerate() {
        // One task per page: room to work beside the table.
        if i > 0 {
            let _ = writeln!(s, "\\clearpage");
        }
        let _ = writeln!(
            s,
            "\\subsection*{{{} {} \\texttt{{({})}}}}",
            tex_escape(&Message::new("trainer.sheet.task").render(lang)),
            i + 1,
            tex_escape(&t.id)
        );
        let _ = writeln!(s, "{}\n", tex_escape(&t.question));
        if let Some(f) = tasks.get(i).and_then(figure) {
            let _ = writeln!(s, "\\begin{{center}}\n{}\\end{{center}}\n", tikz(&f));
        }
        for table in &t.tables {
            // A title and its table stay together on one page.
            let _ = writeln!(s, "\\par\\noindent\\begin{{minipage}}{{\\linewidth}}");
            if let Some(title) = table_title(&table.id, lang) {
                let _ = writeln!(s, "\\textbf{{{}}}\\\\[2pt]", tex_escape(&title));
            }
            let _ = writeln!(
                s,
                "{{\\small\\begin{{tabular}}{{{}}}",
                "l".repeat(table.columns.len())
            );
            let _ = writeln!(s, "\\toprule");
            let head: Vec<String> = table.columns.iter().map(|c| tex_escape(c)).collect();
            let _ = writeln!(s, "{} \\\\", head.join(" & "));
            let _ = writeln!(s, "\\midrule");
            for row in &table.rows {
                let cells: Vec<String> = row
                    .iter()
                    .map(|c| {
                        if c.is_empty() {
                            "\\hspace{1.6cm}".to_string()
                        } else {
                            tex_escape(c)
                        }
                    })
                    .collect();
                let _ = writeln!(s, "{} \\\\", cells.join(" & "));
            }
            let _ = writeln!(s, "\\bottomrule\n\\end{{tabular}}}}\n\\end{{minipage}}\n");
        }
        let _ = writeln!(s, "\\bigskip");
    }
    let _ = writeln!(s, "\\end{{document}}");
    s
}
