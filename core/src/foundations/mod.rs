//! Foundations and transformations (SYLLABUS 1.1, 2, 3, 4): the vector calculator, planes,
//! the change of basis, refraction and the thin lens, composed transformations, the normal
//! matrix and the scene graph's matrix stack.
//!
//! Every module returns a typed result and a [`Trace`] whose steps are written as on paper:
//! the formula, the formula with the numbers put in, the value. Exact numbers ([`Rational`])
//! are kept where the course's numbers stay exact (dot and cross products, determinants,
//! plane conversions, the basis matrix, translations and scalings, rotations by multiples of
//! 90°); a root or an angle's sine makes a value a decimal ([`Scalar::Real`]).

pub mod basis;
pub mod optics;
pub mod plane;
pub mod scene_graph;
pub mod transform;
pub mod vector;

use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::{Step, Table, Trace, Value};

/// A number of a foundations trace: exact where the course's arithmetic keeps it exact, a
/// decimal after a root or a trigonometric function.
#[derive(Debug, Clone, PartialEq)]
#[must_use]
pub enum Scalar {
    /// An exact fraction.
    Exact(Rational),
    /// A decimal.
    Real(f64),
}

/// Below this a decimal counts as zero (a rotation's `cos 90°` computed in `f64`).
pub const EPS: f64 = 1e-12;

impl Scalar {
    /// Zero, exactly.
    pub const ZERO: Scalar = Scalar::Exact(Rational::ZERO);
    /// One, exactly.
    pub const ONE: Scalar = Scalar::Exact(Rational::ONE);

    /// An exact integer.
    pub fn int(n: i64) -> Self {
        Scalar::Exact(Rational::int(n))
    }

    /// The value as `f64`.
    pub fn to_f64(&self) -> f64 {
        match self {
            Scalar::Exact(r) => r.to_f64(),
            Scalar::Real(x) => *x,
        }
    }

    /// The exact value, where there is one.
    pub fn exact(&self) -> Option<&Rational> {
        match self {
            Scalar::Exact(r) => Some(r),
            Scalar::Real(_) => None,
        }
    }

    /// Zero: exactly, or a decimal below [`EPS`].
    pub fn is_zero(&self) -> bool {
        match self {
            Scalar::Exact(r) => r.signum() == 0,
            Scalar::Real(x) => x.abs() < EPS,
        }
    }

    /// The value for a trace: an exact number as [`Value::exact`] shows it, a decimal with a
    /// tiny rounding residue (below [`EPS`]) shown as 0.
    pub fn value(&self) -> Value {
        match self {
            Scalar::Exact(r) => Value::exact(r.clone()),
            Scalar::Real(x) => Value::from(if x.abs() < EPS { 0.0 } else { *x }),
        }
    }

    /// As written in a formula (4 places).
    pub fn text(&self) -> String {
        self.value().format(4)
    }

    /// As written after an operator: a negative number in parentheses.
    pub fn par(&self) -> String {
        if self.to_f64() < 0.0 && !self.is_zero() {
            format!("({})", self.text())
        } else {
            self.text()
        }
    }

    fn lift(
        &self,
        rhs: &Scalar,
        exact: impl Fn(&Rational, &Rational) -> Option<Rational>,
        real: impl Fn(f64, f64) -> f64,
    ) -> Scalar {
        if let (Scalar::Exact(a), Scalar::Exact(b)) = (self, rhs)
            && let Some(r) = exact(a, b)
        {
            return Scalar::Exact(r);
        }
        Scalar::Real(real(self.to_f64(), rhs.to_f64()))
    }

    /// `self + rhs`.
    pub fn add(&self, rhs: &Scalar) -> Scalar {
        self.lift(rhs, |a, b| a.checked_add(b).ok(), |a, b| a + b)
    }

    /// `self − rhs`.
    pub fn sub(&self, rhs: &Scalar) -> Scalar {
        self.lift(rhs, |a, b| a.checked_sub(b).ok(), |a, b| a - b)
    }

    /// `self · rhs`.
    pub fn mul(&self, rhs: &Scalar) -> Scalar {
        self.lift(rhs, |a, b| a.checked_mul(b).ok(), |a, b| a * b)
    }

    /// `self / rhs`, `None` where `rhs` is zero.
    pub fn div(&self, rhs: &Scalar) -> Option<Scalar> {
        if rhs.is_zero() {
            return None;
        }
        Some(self.lift(rhs, |a, b| a.checked_div(b).ok(), |a, b| a / b))
    }

    /// `−self`.
    pub fn neg(&self) -> Scalar {
        match self {
            Scalar::Exact(r) => Scalar::Exact(-r.clone()),
            Scalar::Real(x) => Scalar::Real(-x),
        }
    }

    /// The square root of a non-negative number: exact where numerator and denominator are
    /// perfect squares (`√(9/4) = 3/2`), a decimal otherwise.
    pub fn sqrt(&self) -> Scalar {
        if let Scalar::Exact(r) = self
            && let Some(root) = exact_sqrt(r)
        {
            return Scalar::Exact(root);
        }
        Scalar::Real(self.to_f64().max(0.0).sqrt())
    }
}

impl From<Rational> for Scalar {
    fn from(r: Rational) -> Self {
        Scalar::Exact(r)
    }
}

/// The integer square root of `n ≥ 0`, where `n` is a perfect square.
fn isqrt_exact(n: i64) -> Option<i64> {
    if n < 0 {
        return None;
    }
    let mut r = (n as f64).sqrt() as i64;
    while r > 0 && r.checked_mul(r).is_none_or(|sq| sq > n) {
        r -= 1;
    }
    while (r + 1).checked_mul(r + 1).is_some_and(|sq| sq <= n) {
        r += 1;
    }
    (r * r == n).then_some(r)
}

/// `√r` where it is rational.
pub fn exact_sqrt(r: &Rational) -> Option<Rational> {
    let (n, d) = r.to_i64_parts()?;
    let (a, b) = (isqrt_exact(n)?, isqrt_exact(d)?);
    Rational::new(i128::from(a), i128::from(b)).ok()
}

/// A vector of exact numbers as scalars.
pub fn scalars(v: &[Rational]) -> Vec<Scalar> {
    v.iter().cloned().map(Scalar::Exact).collect()
}

/// A vector as a trace value: `(1, 2, 3)`.
pub fn vec_value(v: &[Scalar]) -> Value {
    Value::List(v.iter().map(Scalar::value).collect())
}

/// A vector as written in a formula: `(1, 2, 3)`.
pub fn vec_text(v: &[Scalar]) -> String {
    let parts: Vec<String> = v.iter().map(Scalar::text).collect();
    format!("({})", parts.join(", "))
}

/// A vector as JSON numbers.
pub fn vec_json(v: &[Scalar]) -> serde_json::Value {
    serde_json::json!(v.iter().map(|s| s.value().as_f64()).collect::<Vec<_>>())
}

/// The exact components as strings (`"1/3"`), or `null` when one is a decimal.
pub fn vec_exact_json(v: &[Scalar]) -> serde_json::Value {
    let exact: Option<Vec<String>> = v
        .iter()
        .map(|s| s.exact().map(ToString::to_string))
        .collect();
    serde_json::json!(exact)
}

/// One scalar as JSON: its decimal value.
pub fn scalar_json(s: &Scalar) -> serde_json::Value {
    serde_json::json!(s.value().as_f64())
}

/// The exact value as a string, or `null`.
pub fn scalar_exact_json(s: &Scalar) -> serde_json::Value {
    serde_json::json!(s.exact().map(ToString::to_string))
}

/// `a·b` summed: the dot product.
pub fn dot(a: &[Scalar], b: &[Scalar]) -> Scalar {
    a.iter()
        .zip(b)
        .fold(Scalar::ZERO, |acc, (x, y)| acc.add(&x.mul(y)))
}

/// The dot product written out: `1·4 + 2·(−5) + 3·6`.
pub fn dot_text(a: &[Scalar], b: &[Scalar]) -> String {
    let terms: Vec<String> = a
        .iter()
        .zip(b)
        .map(|(x, y)| format!("{}·{}", x.par(), y.par()))
        .collect();
    terms.join(" + ")
}

/// The cross product of two 3D vectors.
pub fn cross(a: &[Scalar], b: &[Scalar]) -> Vec<Scalar> {
    let c = |i: usize, j: usize| a[i].mul(&b[j]).sub(&a[j].mul(&b[i]));
    vec![c(1, 2), c(2, 0), c(0, 1)]
}

/// The cross product written out component by component.
pub fn cross_text(a: &[Scalar], b: &[Scalar]) -> String {
    let c = |i: usize, j: usize| {
        format!(
            "{}·{} − {}·{}",
            a[i].par(),
            b[j].par(),
            a[j].par(),
            b[i].par()
        )
    };
    format!("({}, {}, {})", c(1, 2), c(2, 0), c(0, 1))
}

/// `s·v`.
pub fn scale(s: &Scalar, v: &[Scalar]) -> Vec<Scalar> {
    v.iter().map(|x| s.mul(x)).collect()
}

/// `a − b`.
pub fn sub(a: &[Scalar], b: &[Scalar]) -> Vec<Scalar> {
    a.iter().zip(b).map(|(x, y)| x.sub(y)).collect()
}

/// Whether every component is zero.
pub fn is_zero_vec(v: &[Scalar]) -> bool {
    v.iter().all(Scalar::is_zero)
}

/// A trace in the paper layout of this chapter: a main table with the quantity, its formula,
/// the formula with the numbers put in, and the value; one step per line a student writes.
pub(crate) struct Paper {
    pub trace: Trace,
}

impl Paper {
    /// A new trace of `algorithm` titled `title` with `lines` pseudocode lines
    /// `<prefix>.code.N`.
    pub fn new(
        algorithm: &str,
        title: &str,
        prefix: &str,
        lines: usize,
        input: serde_json::Value,
    ) -> Self {
        let table = Table::new(
            "trace",
            "found.table",
            &[
                ("quantity", "found.col.quantity"),
                ("formula", "found.col.formula"),
                ("substituted", "found.col.substituted"),
                ("value", "found.col.value"),
            ],
        );
        let mut trace = Trace::new(algorithm, title, input, table);
        trace.pseudocode = (0..lines).map(|i| format!("{prefix}.code.{i}")).collect();
        Self { trace }
    }

    /// A step with one row of the main table: `quantity = formula = substituted = value`.
    pub fn line(
        &mut self,
        line: usize,
        message: Message,
        quantity: &str,
        formula: &str,
        substituted: &str,
        value: Value,
    ) -> usize {
        let row = self.trace.table.rows.len();
        let step = Step::new(line, message)
            .var(quantity, value.clone())
            .row(row);
        let s = self.trace.push(step);
        self.trace.table.push(
            Some(s),
            vec![
                Value::from(quantity),
                Value::from(formula),
                Value::from(substituted),
                value,
            ],
        );
        s
    }

    /// A step without a row of the main table (a remark, a pitfall, a matrix).
    pub fn note(&mut self, line: usize, message: Message) -> usize {
        self.trace.push(Step::new(line, message))
    }
}

/// A matrix as a trace table, rows of [`Scalar`]s.
pub fn matrix_table(id: &str, title: &str, m: &[Vec<Scalar>]) -> Table {
    let width = m.first().map_or(0, Vec::len);
    let keys: Vec<String> = (0..width).map(|j| format!("c{j}")).collect();
    let cols: Vec<(&str, &str)> = keys.iter().map(|k| (k.as_str(), "·")).collect();
    let mut t = Table::new(id, title, &cols);
    for row in m {
        t.push(None, row.iter().map(Scalar::value).collect());
    }
    t
}

/// A matrix as JSON rows of numbers.
pub fn matrix_json(m: &[Vec<Scalar>]) -> serde_json::Value {
    serde_json::json!(
        m.iter()
            .map(|r| r.iter().map(|s| s.value().as_f64()).collect::<Vec<_>>())
            .collect::<Vec<_>>()
    )
}

/// The exact entries as strings, or `null` when one is a decimal.
pub fn matrix_exact_json(m: &[Vec<Scalar>]) -> serde_json::Value {
    let exact: Option<Vec<Vec<String>>> = m
        .iter()
        .map(|r| {
            r.iter()
                .map(|s| s.exact().map(ToString::to_string))
                .collect()
        })
        .collect();
    serde_json::json!(exact)
}

/// A matrix written in one line: `[[1, 0], [0, 1]]`.
pub fn matrix_text(m: &[Vec<Scalar>]) -> String {
    let rows: Vec<String> = m
        .iter()
        .map(|r| {
            let cells: Vec<String> = r.iter().map(Scalar::text).collect();
            format!("[{}]", cells.join(", "))
        })
        .collect();
    format!("[{}]", rows.join(", "))
}

/// `a · b` of matrices (`a` is n×k, `b` is k×m).
pub fn mat_mul(a: &[Vec<Scalar>], b: &[Vec<Scalar>]) -> Vec<Vec<Scalar>> {
    let m = b.first().map_or(0, Vec::len);
    a.iter()
        .map(|row| {
            (0..m)
                .map(|j| {
                    row.iter()
                        .zip(b)
                        .fold(Scalar::ZERO, |acc, (x, brow)| acc.add(&x.mul(&brow[j])))
                })
                .collect()
        })
        .collect()
}

/// `a · v`.
pub fn mat_vec(a: &[Vec<Scalar>], v: &[Scalar]) -> Vec<Scalar> {
    a.iter().map(|row| dot(row, v)).collect()
}

/// The transpose.
pub fn transpose(a: &[Vec<Scalar>]) -> Vec<Vec<Scalar>> {
    let m = a.first().map_or(0, Vec::len);
    (0..m)
        .map(|j| a.iter().map(|r| r[j].clone()).collect())
        .collect()
}

/// The identity of size `n`.
pub fn identity(n: usize) -> Vec<Vec<Scalar>> {
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| if i == j { Scalar::ONE } else { Scalar::ZERO })
                .collect()
        })
        .collect()
}

/// The determinant of a square matrix (Gaussian elimination; exact where the entries are).
pub fn determinant(a: &[Vec<Scalar>]) -> Scalar {
    let n = a.len();
    let mut m: Vec<Vec<Scalar>> = a.to_vec();
    let mut det = Scalar::ONE;
    for col in 0..n {
        let Some(p) = pivot(&m, col) else {
            return Scalar::ZERO;
        };
        if p != col {
            m.swap(p, col);
            det = det.neg();
        }
        det = det.mul(&m[col][col]);
        let pivot_row = m[col].clone();
        for row in m.iter_mut().skip(col + 1) {
            let Some(f) = row[col].div(&pivot_row[col]) else {
                return Scalar::ZERO;
            };
            for (x, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                *x = x.sub(&f.mul(p));
            }
        }
    }
    det
}

/// The row from `col` down with the largest entry in column `col`, `None` where all are zero.
fn pivot(m: &[Vec<Scalar>], col: usize) -> Option<usize> {
    (col..m.len())
        .filter(|&r| !m[r][col].is_zero())
        .max_by(|&a, &b| {
            m[a][col]
                .to_f64()
                .abs()
                .total_cmp(&m[b][col].to_f64().abs())
        })
}

/// The inverse of a square matrix by Gauss–Jordan; `None` where it is singular.
pub fn inverse(a: &[Vec<Scalar>]) -> Option<Vec<Vec<Scalar>>> {
    let n = a.len();
    let mut m: Vec<Vec<Scalar>> = a.to_vec();
    let mut inv = identity(n);
    for col in 0..n {
        let p = pivot(&m, col)?;
        m.swap(p, col);
        inv.swap(p, col);
        let d = m[col][col].clone();
        for c in 0..n {
            m[col][c] = m[col][c].div(&d)?;
            inv[col][c] = inv[col][c].div(&d)?;
        }
        for r in 0..n {
            if r == col || m[r][col].is_zero() {
                continue;
            }
            let f = m[r][col].clone();
            for c in 0..n {
                let a = m[r][c].sub(&f.mul(&m[col][c]));
                let b = inv[r][c].sub(&f.mul(&inv[col][c]));
                m[r][c] = a;
                inv[r][c] = b;
            }
        }
    }
    Some(inv)
}

/// Shared words of the chapter.
pub(crate) const MESSAGES: &[Entry] = &[
    e("found.table", "Computation", "Rechnung"),
    e("found.col.quantity", "quantity", "Größe"),
    e("found.col.formula", "formula", "Formel"),
    e("found.col.substituted", "numbers put in", "eingesetzt"),
    e("found.col.value", "value", "Wert"),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Scalar {
        Scalar::Exact(Rational::parse(s).unwrap())
    }

    #[test]
    fn roots_stay_exact_where_they_can() {
        assert_eq!(q("9/4").sqrt(), q("3/2"));
        assert_eq!(q("0").sqrt(), q("0"));
        assert!(matches!(q("2").sqrt(), Scalar::Real(x) if (x - 2f64.sqrt()).abs() < 1e-15));
        assert_eq!(isqrt_exact(i64::MAX), None);
        assert_eq!(
            isqrt_exact(3_037_000_499 * 3_037_000_499),
            Some(3_037_000_499)
        );
    }

    #[test]
    fn inverse_and_determinant_by_hand() {
        let m = vec![vec![q("2"), q("1")], vec![q("1"), q("1")]];
        assert_eq!(determinant(&m), q("1"));
        let inv = inverse(&m).unwrap();
        assert_eq!(inv, vec![vec![q("1"), q("-1")], vec![q("-1"), q("2")]]);
        let singular = vec![vec![q("1"), q("2")], vec![q("2"), q("4")]];
        assert_eq!(determinant(&singular), q("0"));
        assert!(inverse(&singular).is_none());
    }
}
