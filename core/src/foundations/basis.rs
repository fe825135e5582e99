//! The change of basis (SYLLABUS 1.1): the matrix `B′ id B` taking coordinates with respect to
//! B to coordinates with respect to B′, whose columns are the B vectors written in B′, and its
//! inverse `B id B′ = (B′ id B)⁻¹`.
//!
//! Both bases are given in standard coordinates; then `B′ id B = B′⁻¹ · B` with the basis
//! vectors as the columns of B and B′. Every entry is exact.
//!
//! **Pitfall**: the inverse change of basis swaps the indices, `B id B′ = (B′ id B)⁻¹`; it is
//! not the transpose (that holds only for orthonormal bases).

use super::{
    Paper, Scalar, determinant, identity, inverse, mat_mul, mat_vec, matrix_exact_json,
    matrix_json, matrix_table, matrix_text, scalars, transpose, vec_value,
};
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::Trace;
use serde::{Deserialize, Serialize};

/// Two bases of R² or R³, their vectors in standard coordinates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BasisInput {
    /// B: the basis whose coordinates are given.
    pub from: Vec<Vec<Rational>>,
    /// B′: the basis whose coordinates are wanted.
    pub to: Vec<Vec<Rational>>,
}

impl Default for BasisInput {
    fn default() -> Self {
        let v = |a: &[i64]| a.iter().map(|&x| Rational::int(x)).collect::<Vec<_>>();
        Self {
            from: vec![v(&[1, 1]), v(&[1, -1])],
            to: vec![v(&[1, 0]), v(&[1, 1])],
        }
    }
}

/// Why the change of basis cannot be computed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BasisError {
    /// A basis of other than 2 or 3 vectors.
    #[error("the basis {which} has {got} vectors; give 2 (in 2D) or 3 (in 3D)")]
    Count {
        /// `B` or `B′`.
        which: &'static str,
        /// The count given.
        got: usize,
    },
    /// A vector with the wrong number of components.
    #[error("vector {index} of {which} has {got} components, but the basis has {want} vectors")]
    Dimension {
        /// `B` or `B′`.
        which: &'static str,
        /// 1-based.
        index: usize,
        /// Components given.
        got: usize,
        /// Components wanted.
        want: usize,
    },
    /// The bases have different dimensions.
    #[error("B has {from} vectors and B′ has {to}: both bases must have the same dimension")]
    Mismatch {
        /// Vectors of B.
        from: usize,
        /// Vectors of B′.
        to: usize,
    },
    /// Linearly dependent vectors.
    #[error("the vectors of {which} are linearly dependent (det = 0): they are not a basis")]
    Singular {
        /// `B` or `B′`.
        which: &'static str,
    },
}

impl crate::Explain for BasisError {
    /// The error as a catalogue message (the English text is the `Display` text).
    fn message(&self) -> Message {
        match self {
            BasisError::Count { which, got } => Message::new("basis.err.count")
                .arg("which", *which)
                .arg("got", *got),
            BasisError::Dimension {
                which,
                index,
                got,
                want,
            } => Message::new("basis.err.dimension")
                .arg("which", *which)
                .arg("index", *index)
                .arg("got", *got)
                .arg("want", *want),
            BasisError::Mismatch { from, to } => Message::new("basis.err.mismatch")
                .arg("from", *from)
                .arg("to", *to),
            BasisError::Singular { which } => {
                Message::new("basis.err.singular").arg("which", *which)
            }
        }
    }
}

/// A traced change of basis.
#[derive(Debug, Clone, PartialEq)]
pub struct Basis {
    /// The trace.
    pub trace: Trace,
    /// `B′ id B` (rows): B-coordinates → B′-coordinates.
    pub matrix: Vec<Vec<Scalar>>,
    /// `B id B′ = (B′ id B)⁻¹` (rows): B′-coordinates → B-coordinates.
    pub inverse: Vec<Vec<Scalar>>,
    /// The coordinates of each B vector with respect to B′ (the columns of `matrix`).
    pub coordinates: Vec<Vec<Scalar>>,
}

mod line {
    pub const MATRICES: usize = 0;
    pub const COORDINATES: usize = 1;
    pub const MATRIX: usize = 2;
    pub const INVERSE: usize = 3;
    pub const CHECK: usize = 4;
    pub const COUNT: usize = 5;
}

fn columns(
    which: &'static str,
    vs: &[Vec<Rational>],
    dim: usize,
) -> Result<Vec<Vec<Scalar>>, BasisError> {
    for (i, v) in vs.iter().enumerate() {
        if v.len() != dim {
            return Err(BasisError::Dimension {
                which,
                index: i + 1,
                got: v.len(),
                want: dim,
            });
        }
    }
    // The vectors as columns: row i holds the i-th components.
    let cols: Vec<Vec<Scalar>> = vs.iter().map(|v| scalars(v)).collect();
    Ok(transpose(&cols))
}

/// Computes `B′ id B` and its inverse and traces every step.
pub fn basis(input: &BasisInput) -> Result<Basis, BasisError> {
    let (nf, nt) = (input.from.len(), input.to.len());
    for (which, n) in [("B", nf), ("B′", nt)] {
        if n != 2 && n != 3 {
            return Err(BasisError::Count { which, got: n });
        }
    }
    if nf != nt {
        return Err(BasisError::Mismatch { from: nf, to: nt });
    }
    let dim = nf;
    let b = columns("B", &input.from, dim)?;
    let b2 = columns("B′", &input.to, dim)?;
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let mut p = Paper::new("basis", "basis.title", "basis", line::COUNT, input_json);
    let det_b = determinant(&b);
    let det_b2 = determinant(&b2);
    let s = p.line(
        line::MATRICES,
        Message::new("basis.msg.det")
            .arg("which", "B")
            .arg("value", det_b.value()),
        "det B",
        "det(b₁ | b₂ …)",
        &matrix_text(&b),
        det_b.value(),
    );
    p.trace.steps[s]
        .tables
        .push(matrix_table("b", "basis.table.b", &b));
    let s = p.line(
        line::MATRICES,
        Message::new("basis.msg.det")
            .arg("which", "B′")
            .arg("value", det_b2.value()),
        "det B′",
        "det(b′₁ | b′₂ …)",
        &matrix_text(&b2),
        det_b2.value(),
    );
    p.trace.steps[s]
        .tables
        .push(matrix_table("b_prime", "basis.table.b_prime", &b2));
    if det_b.is_zero() {
        return Err(BasisError::Singular { which: "B" });
    }
    let b2_inv = inverse(&b2).ok_or(BasisError::Singular { which: "B′" })?;
    let s = p.note(
        line::COORDINATES,
        Message::new("basis.msg.b_prime_inverse").arg("value", matrix_text(&b2_inv)),
    );
    p.trace.steps[s].tables.push(matrix_table(
        "b_prime_inverse",
        "basis.table.b_prime_inverse",
        &b2_inv,
    ));
    let b_cols = transpose(&b);
    let mut coordinates = Vec::with_capacity(dim);
    for (j, bj) in b_cols.iter().enumerate() {
        let c = mat_vec(&b2_inv, bj);
        let terms: Vec<String> = c
            .iter()
            .enumerate()
            .map(|(i, ci)| format!("{}·b′{}", ci.par(), sub_digit(i + 1)))
            .collect();
        let subst = format!("{} = {}", vec_value(bj).format(4), terms.join(" + "));
        p.line(
            line::COORDINATES,
            Message::new("basis.msg.coordinates")
                .arg("j", j + 1)
                .arg("b", vec_value(bj))
                .arg("value", vec_value(&c))
                .arg("sub", subst.as_str()),
            &format!("b{} in B′", sub_digit(j + 1)),
            &format!("B′⁻¹ · b{}", sub_digit(j + 1)),
            &subst,
            vec_value(&c),
        );
        coordinates.push(c);
    }
    let matrix = transpose(&coordinates);
    let s = p.note(
        line::MATRIX,
        Message::new("basis.msg.matrix").arg("value", matrix_text(&matrix)),
    );
    let m_table = matrix_table("matrix", "basis.table.matrix", &matrix);
    p.trace.steps[s].tables.push(m_table.clone());
    let inv = inverse(&matrix).ok_or(BasisError::Singular { which: "B" })?;
    let s = p.note(
        line::INVERSE,
        Message::new("basis.msg.inverse").arg("value", matrix_text(&inv)),
    );
    let i_table = matrix_table("inverse", "basis.table.inverse", &inv);
    p.trace.steps[s].tables.push(i_table.clone());
    let mt = transpose(&matrix);
    let s = p.note(
        line::INVERSE,
        Message::new(if mt == inv {
            "basis.msg.pitfall_orthonormal"
        } else {
            "basis.msg.pitfall"
        })
        .arg("transpose", matrix_text(&mt)),
    );
    p.trace.steps[s]
        .tables
        .push(matrix_table("transpose", "basis.table.transpose", &mt));
    let product = mat_mul(&matrix, &inv);
    p.note(
        line::CHECK,
        Message::new(if product == identity(dim) {
            "basis.msg.check"
        } else {
            "basis.msg.check_failed"
        })
        .arg("value", matrix_text(&product)),
    );
    let mut trace = p.trace;
    trace.tables.push(m_table);
    trace.tables.push(i_table);
    trace.summary.push(
        Message::new("basis.sum")
            .arg("matrix", matrix_text(&matrix))
            .arg("inverse", matrix_text(&inv)),
    );
    trace.result = serde_json::json!({
        "matrix": matrix_json(&matrix),
        "matrix_exact": matrix_exact_json(&matrix),
        "inverse": matrix_json(&inv),
        "inverse_exact": matrix_exact_json(&inv),
    });
    Ok(Basis {
        trace,
        matrix,
        inverse: inv,
        coordinates,
    })
}

fn sub_digit(n: usize) -> &'static str {
    ["₀", "₁", "₂", "₃"].get(n).copied().unwrap_or("ₙ")
}

/// Named example inputs: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, BasisInput)> {
    let v = |a: &[i64]| a.iter().map(|&x| Rational::int(x)).collect::<Vec<_>>();
    vec![
        ("basis.preset.plane", BasisInput::default()),
        (
            "basis.preset.space",
            BasisInput {
                from: vec![v(&[1, 0, 0]), v(&[0, 1, 0]), v(&[0, 0, 1])],
                to: vec![v(&[1, 1, 0]), v(&[0, 1, 1]), v(&[1, 0, 1])],
            },
        ),
    ]
}

/// Texts of this module.
pub(crate) const MESSAGES: &[Entry] = &[
    e("basis.title", "Change of basis", "Basiswechsel"),
    e(
        "basis.table.b",
        "B (basis vectors as columns)",
        "B (Basisvektoren als Spalten)",
    ),
    e(
        "basis.table.b_prime",
        "B′ (basis vectors as columns)",
        "B′ (Basisvektoren als Spalten)",
    ),
    e("basis.table.b_prime_inverse", "B′⁻¹", "B′⁻¹"),
    e("basis.table.matrix", "B′ id B (B → B′)", "B′ id B (B → B′)"),
    e(
        "basis.table.inverse",
        "B id B′ = (B′ id B)⁻¹ (B′ → B)",
        "B id B′ = (B′ id B)⁻¹ (B′ → B)",
    ),
    e(
        "basis.table.transpose",
        "(B′ id B)ᵀ — not the inverse in general",
        "(B′ id B)ᵀ — im Allgemeinen nicht die Inverse",
    ),
    e(
        "basis.err.count",
        "the basis {which} has {got} vectors; give 2 (in 2D) or 3 (in 3D)",
        "die Basis {which} hat {got} Vektoren; 2 (in 2D) oder 3 (in 3D) angeben",
    ),
    e(
        "basis.err.dimension",
        "vector {index} of {which} has {got} components, but the basis has {want} vectors",
        "Vektor {index} von {which} hat {got} Komponenten, die Basis aber {want} Vektoren",
    ),
    e(
        "basis.err.mismatch",
        "B has {from} vectors and B′ has {to}: both bases must have the same dimension",
        "B hat {from} Vektoren und B′ hat {to}: beide Basen müssen dieselbe Dimension haben",
    ),
    e(
        "basis.err.singular",
        "the vectors of {which} are linearly dependent (det = 0): they are not a basis",
        "die Vektoren von {which} sind linear abhängig (det = 0): sie bilden keine Basis",
    ),
    e(
        "basis.code.0",
        "B ← (b₁ | b₂ | b₃), B′ ← (b′₁ | b′₂ | b′₃); both need det ≠ 0",
        "B ← (b₁ | b₂ | b₃), B′ ← (b′₁ | b′₂ | b′₃); beide brauchen det ≠ 0",
    ),
    e(
        "basis.code.1",
        "for each j: [b_j]_B′ ← B′⁻¹ b_j (b_j written in B′)",
        "für jedes j: [b_j]_B′ ← B′⁻¹ b_j (b_j in B′ ausgedrückt)",
    ),
    e(
        "basis.code.2",
        "B′ id B ← ([b₁]_B′ | [b₂]_B′ | [b₃]_B′)",
        "B′ id B ← ([b₁]_B′ | [b₂]_B′ | [b₃]_B′)",
    ),
    e(
        "basis.code.3",
        "B id B′ ← (B′ id B)⁻¹  (the indices swap)",
        "B id B′ ← (B′ id B)⁻¹  (die Indizes tauschen)",
    ),
    e(
        "basis.code.4",
        "check: (B′ id B) · (B id B′) = I",
        "Probe: (B′ id B) · (B id B′) = I",
    ),
    e(
        "basis.msg.det",
        "The vectors of {which} as the columns of a matrix; det {which} = {value} ≠ 0 is needed for a basis.",
        "Die Vektoren von {which} als Spalten einer Matrix; für eine Basis muss det {which} = {value} ≠ 0 sein.",
    ),
    e(
        "basis.msg.b_prime_inverse",
        "B′⁻¹ = {value} writes a vector in the coordinates of B′.",
        "B′⁻¹ = {value} drückt einen Vektor in den Koordinaten von B′ aus.",
    ),
    e(
        "basis.msg.coordinates",
        "Write b{j} = {b} in B′: {sub}, so [b{j}]_B′ = {value} — column {j} of the matrix.",
        "b{j} = {b} in B′ ausdrücken: {sub}, also [b{j}]_B′ = {value} — Spalte {j} der Matrix.",
    ),
    e(
        "basis.msg.matrix",
        "B′ id B = {value}: its columns are the B vectors written in B′; it takes B-coordinates to B′-coordinates.",
        "B′ id B = {value}: ihre Spalten sind die Vektoren von B in B′ ausgedrückt; sie bildet B-Koordinaten auf B′-Koordinaten ab.",
    ),
    e(
        "basis.msg.inverse",
        "The way back, B′ → B: B id B′ = (B′ id B)⁻¹ = {value}.",
        "Der Rückweg B′ → B: B id B′ = (B′ id B)⁻¹ = {value}.",
    ),
    e(
        "basis.msg.pitfall",
        "Pitfall: the inverse change of basis swaps the indices, B id B′ = (B′ id B)⁻¹. It is not the transpose (B′ id B)ᵀ = {transpose}, which is the inverse only for orthonormal bases.",
        "Falle: beim inversen Basiswechsel tauschen die Indizes, B id B′ = (B′ id B)⁻¹. Das ist nicht die Transponierte (B′ id B)ᵀ = {transpose}; die ist nur bei Orthonormalbasen die Inverse.",
    ),
    e(
        "basis.msg.pitfall_orthonormal",
        "Pitfall: the inverse change of basis swaps the indices, B id B′ = (B′ id B)⁻¹. Here the transpose {transpose} happens to be the inverse (the matrix is orthogonal); in general it is not.",
        "Falle: beim inversen Basiswechsel tauschen die Indizes, B id B′ = (B′ id B)⁻¹. Hier ist die Transponierte {transpose} zufällig die Inverse (die Matrix ist orthogonal); im Allgemeinen nicht.",
    ),
    e(
        "basis.msg.check",
        "Check: (B′ id B)·(B id B′) = {value} = I.",
        "Probe: (B′ id B)·(B id B′) = {value} = I.",
    ),
    e(
        "basis.msg.check_failed",
        "Check: (B′ id B)·(B id B′) = {value} is not I (rounding).",
        "Probe: (B′ id B)·(B id B′) = {value} ist nicht I (Rundung).",
    ),
    e(
        "basis.sum",
        "B′ id B = {matrix}; B id B′ = {inverse}",
        "B′ id B = {matrix}; B id B′ = {inverse}",
    ),
    e(
        "basis.preset.plane",
        "Two bases of the plane",
        "Zwei Basen der Ebene",
    ),
    e(
        "basis.preset.space",
        "Standard basis to a skew basis",
        "Standardbasis in eine schiefe Basis",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn by_hand() {
        // b1 = (1,1) = 0·(1,0) + 1·(1,1); b2 = (1,−1) = 2·(1,0) − 1·(1,1).
        let r = basis(&BasisInput::default()).unwrap();
        let i = Scalar::int;
        assert_eq!(r.matrix, vec![vec![i(0), i(2)], vec![i(1), i(-1)]]);
        let half = Scalar::Exact(Rational::new(1, 2).unwrap());
        assert_eq!(r.inverse, vec![vec![half.clone(), i(1)], vec![half, i(0)]]);
    }

    #[test]
    fn singular_is_refused() {
        let v = |a: &[i64]| a.iter().map(|&x| Rational::int(x)).collect::<Vec<_>>();
        let e = basis(&BasisInput {
            from: vec![v(&[1, 2]), v(&[2, 4])],
            to: vec![v(&[1, 0]), v(&[0, 1])],
        })
        .unwrap_err();
        assert_eq!(e, BasisError::Singular { which: "B" });
    }
}
