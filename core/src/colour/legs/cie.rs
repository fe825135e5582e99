//! The legs RGB ↔ XYZ (by the chosen matrix) and XYZ ↔ xyY.

use super::{LegOut, SNAP, Tracer, m, rgb3, snap, tuple};
use crate::colour::matrix::{self, Mat3, RgbSpace};
use crate::trace::{Table, Value};

/// The names `m{i}1, m{i}2, m{i}3` of the entries of row `i` (0-based).
pub(crate) fn entry_names(i: usize) -> [String; 3] {
    [1, 2, 3].map(|j| format!("m{}{j}", i + 1))
}

pub(super) fn matrix_table(id: &str, title: &str, mat: &Mat3) -> Table {
    let mut table = Table::new(id, title, &[("c1", "·1"), ("c2", "·2"), ("c3", "·3")]);
    for row in mat {
        table.push(None, row.iter().map(|x| Value::from(*x)).collect());
    }
    table
}

/// The two matrices of a space as tables.
pub(crate) fn matrix_tables(space: &RgbSpace) -> [Table; 2] {
    [
        matrix_table(
            "rgb_from_xyz",
            "colour.matrix.rgb_from_xyz",
            &space.rgb_from_xyz,
        ),
        matrix_table(
            "xyz_from_rgb",
            "colour.matrix.xyz_from_rgb",
            &space.xyz_from_rgb,
        ),
    ]
}

/// The space's name as the messages show it (a proper name, the same in both languages).
pub(crate) fn space_name(space: &RgbSpace) -> &'static str {
    match space.name {
        "cie-rgb" => "CIE RGB",
        "srgb" => "sRGB",
        "srgb-linear" => "sRGB (lin.)",
        _ => "M",
    }
}

pub(super) fn matrix_steps(t: &mut Tracer, line: usize, space: &RgbSpace, rgb_from_xyz: bool) {
    let (q, mat, title) = if rgb_from_xyz {
        (
            "rgb_from_xyz",
            &space.rgb_from_xyz,
            "colour.matrix.rgb_from_xyz",
        )
    } else {
        (
            "xyz_from_rgb",
            &space.xyz_from_rgb,
            "colour.matrix.xyz_from_rgb",
        )
    };
    let key = match space.name {
        "cie-rgb" => "colour.msg.matrix.cie",
        "srgb" => "colour.msg.matrix.srgb",
        "srgb-linear" => "colour.msg.matrix.srgb_linear",
        _ => "colour.msg.matrix.custom",
    };
    t.fact(line, m(key), q, q, Value::from(space_name(space)));
    t.attach(matrix_table(q, title, mat));
    let white_xyz = matrix::xyz_of_xy(space.white);
    let white = tuple(&white_xyz);
    let d65 = matches!(space.name, "srgb" | "srgb-linear");
    if rgb_from_xyz {
        let w = tuple(&space.white_rgb);
        let key = match (space.white_ok, d65) {
            (true, true) => "colour.msg.white_ok_d65",
            (true, false) => "colour.msg.white_ok",
            (false, _) => "colour.msg.white_wrong",
        };
        let subst = format!("rgb_from_xyz·{}", white.format(4));
        t.push(
            Some(line),
            m(key).arg("white", white).arg("rgb", w.clone()),
            "RGB(W)",
            "rgb_from_xyz·XYZ_W",
            &subst,
            w,
        );
    } else {
        let sums = matrix::row_sums(&space.xyz_from_rgb);
        let ok = sums
            .iter()
            .zip(white_xyz)
            .all(|(a, b)| (a - b).abs() <= 5e-4);
        let key = match (ok, d65) {
            (true, true) => "colour.msg.white_back_ok_d65",
            (true, false) => "colour.msg.white_back_ok",
            (false, _) => "colour.msg.white_back_wrong",
        };
        let v = tuple(&sums);
        t.push(
            Some(line),
            m(key).arg("white", white).arg("xyz", v.clone()),
            "XYZ(1, 1, 1)",
            "xyz_from_rgb·(1, 1, 1)",
            "Σⱼ m_ij",
            v,
        );
    }
}

pub(crate) fn rgb_to_xyz(t: &mut Tracer, v: &[f64], space: &RgbSpace) -> LegOut {
    t.block(
        "RGB → XYZ".into(),
        &[
            "colour.code.rgb_xyz.0",
            "colour.code.rgb_xyz.1",
            "colour.code.rgb_xyz.2",
        ],
    );
    let mut lin = rgb3(v);
    if space.transfer {
        for (k, name) in ["R", "G", "B"].iter().enumerate() {
            let enc = format!("{name}′");
            let c = lin[k];
            lin[k] = if c <= 0.04045 {
                t.calc(
                    1,
                    m("colour.msg.decode_low").arg("c", c),
                    name,
                    &format!("{{{enc}}}/12.92"),
                    &[(&enc, c)],
                    matrix::srgb_decode(c),
                )
            } else {
                t.calc(
                    1,
                    m("colour.msg.decode_high").arg("c", c),
                    name,
                    &format!("(({{{enc}}} + 0.055)/1.055)^2.4"),
                    &[(&enc, c)],
                    matrix::srgb_decode(c),
                )
            };
        }
    }
    matrix_steps(t, 2, space, false);
    let mat = space.xyz_from_rgb;
    let out = ["X", "Y", "Z"]
        .iter()
        .enumerate()
        .map(|(i, q)| {
            let n = entry_names(i);
            let args = [
                (n[0].as_str(), mat[i][0]),
                (n[1].as_str(), mat[i][1]),
                (n[2].as_str(), mat[i][2]),
                ("R", lin[0]),
                ("G", lin[1]),
                ("B", lin[2]),
            ];
            let x = mat[i][0] * lin[0] + mat[i][1] * lin[1] + mat[i][2] * lin[2];
            let tpl = format!(
                "{{{}}}·{{R}} + {{{}}}·{{G}} + {{{}}}·{{B}}",
                n[0], n[1], n[2]
            );
            let x = t.calc(
                2,
                m("colour.msg.row").arg("row", (i + 1) as i64),
                q,
                &tpl,
                &args,
                x,
            );
            if x.abs() <= SNAP { 0.0 } else { x }
        })
        .collect();
    LegOut::plain(out)
}

pub(crate) fn xyz_to_rgb(t: &mut Tracer, v: &[f64], space: &RgbSpace) -> LegOut {
    t.block(
        "XYZ → RGB".into(),
        &[
            "colour.code.xyz_rgb.0",
            "colour.code.xyz_rgb.1",
            "colour.code.xyz_rgb.2",
            "colour.code.xyz_rgb.3",
        ],
    );
    matrix_steps(t, 1, space, true);
    let mat = space.rgb_from_xyz;
    let xyz = rgb3(v);
    let mut rgb = [0.0; 3];
    for (i, q) in ["R", "G", "B"].iter().enumerate() {
        let n = entry_names(i);
        let args = [
            (n[0].as_str(), mat[i][0]),
            (n[1].as_str(), mat[i][1]),
            (n[2].as_str(), mat[i][2]),
            ("X", xyz[0]),
            ("Y", xyz[1]),
            ("Z", xyz[2]),
        ];
        let x = mat[i][0] * xyz[0] + mat[i][1] * xyz[1] + mat[i][2] * xyz[2];
        let tpl = &format!(
            "{{{}}}·{{X}} + {{{}}}·{{Y}} + {{{}}}·{{Z}}",
            n[0], n[1], n[2]
        );
        let name = if space.transfer {
            format!("{q} (lin.)")
        } else {
            (*q).to_string()
        };
        rgb[i] = snap(t.calc(
            1,
            m("colour.msg.row").arg("row", (i + 1) as i64),
            &name,
            tpl,
            &args,
            x,
        ));
    }
    let linear = rgb;
    if space.transfer {
        for (k, name) in ["R", "G", "B"].iter().enumerate() {
            let c = rgb[k];
            let enc = format!("{name}′");
            rgb[k] = snap(if c <= 0.003_130_8 {
                t.calc(
                    2,
                    m("colour.msg.encode_low").arg("c", c),
                    &enc,
                    &format!("12.92·{{{name}}}"),
                    &[(name, c)],
                    matrix::srgb_encode(c),
                )
            } else {
                t.calc(
                    2,
                    m("colour.msg.encode_high").arg("c", c),
                    &enc,
                    &format!("1.055·{{{name}}}^(1/2.4) − 0.055"),
                    &[(name, c)],
                    matrix::srgb_encode(c),
                )
            });
        }
    }
    let sname = space_name(space);
    let mut inside = true;
    for (k, name) in ["R", "G", "B"].iter().enumerate() {
        let w = linear[k];
        if w < 0.0 {
            inside = false;
            t.fact(
                3,
                m("colour.msg.gamut_negative")
                    .arg("c", *name)
                    .arg("w", w)
                    .arg("space", sname),
                name,
                "< 0",
                Value::from(w),
            );
        } else if w > 1.0 {
            inside = false;
            t.fact(
                3,
                m("colour.msg.gamut_above")
                    .arg("c", *name)
                    .arg("w", w)
                    .arg("space", sname),
                name,
                "> 1",
                Value::from(w),
            );
        }
    }
    if inside {
        t.fact(
            3,
            m("colour.msg.gamut_inside").arg("space", sname),
            "RGB",
            "∈ [0, 1]³",
            Value::Bool(true),
        );
    }
    LegOut::plain(rgb.to_vec())
}

pub(crate) fn xyz_to_xyy(t: &mut Tracer, v: &[f64], white: [f64; 2]) -> LegOut {
    t.block(
        "XYZ → xyY".into(),
        &[
            "colour.code.xyz_xyy.0",
            "colour.code.xyz_xyy.1",
            "colour.code.xyz_xyy.2",
        ],
    );
    let [x, y, z] = rgb3(v);
    let s = t.calc(
        1,
        m("colour.msg.xyy.sum"),
        "s",
        "{X} + {Y} + {Z}",
        &[("X", x), ("Y", y), ("Z", z)],
        x + y + z,
    );
    if s == 0.0 {
        t.fact(
            1,
            m("colour.msg.xyy.black")
                .arg("x", white[0])
                .arg("y", white[1]),
            "(x, y)",
            "s = 0 ⇒ (x_W, y_W)",
            tuple(&white),
        );
        return LegOut {
            value: vec![white[0], white[1], 0.0],
            hue_undefined: false,
            chromaticity_undefined: true,
        };
    }
    let cx = t.calc(
        2,
        m("colour.msg.xyy.x"),
        "x",
        "{X}/{s}",
        &[("X", x), ("s", s)],
        x / s,
    );
    let cy = t.calc(
        2,
        m("colour.msg.xyy.y"),
        "y",
        "{Y}/{s}",
        &[("Y", y), ("s", s)],
        y / s,
    );
    t.fact(2, m("colour.msg.xyy.big_y"), "Y", "Y", Value::from(y));
    LegOut::plain(vec![cx, cy, y])
}

pub(crate) fn xyy_to_xyz(t: &mut Tracer, v: &[f64]) -> LegOut {
    t.block(
        "xyY → XYZ".into(),
        &[
            "colour.code.xyy_xyz.0",
            "colour.code.xyy_xyz.1",
            "colour.code.xyy_xyz.2",
        ],
    );
    let [x, y, big_y] = rgb3(v);
    if y == 0.0 {
        // Only Y = 0 reaches here (validated): black.
        t.fact(
            1,
            m("colour.msg.xyy.y0"),
            "(X, Y, Z)",
            "y = 0, Y = 0",
            tuple(&[0.0, 0.0, 0.0]),
        );
        return LegOut::plain(vec![0.0, 0.0, 0.0]);
    }
    let args = [("x", x), ("y", y), ("Y", big_y)];
    let cx = t.calc(
        2,
        m("colour.msg.xyy.to_x"),
        "X",
        "{x}·{Y}/{y}",
        &args,
        x * big_y / y,
    );
    t.fact(2, m("colour.msg.xyy.big_y"), "Y", "Y", Value::from(big_y));
    let cz = t.calc(
        2,
        m("colour.msg.xyy.to_z"),
        "Z",
        "(1 − {x} − {y})·{Y}/{y}",
        &args,
        (1.0 - x - y) * big_y / y,
    );
    LegOut::plain(vec![cx, big_y, if cz.abs() <= SNAP { 0.0 } else { cz }])
}
