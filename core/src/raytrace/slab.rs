//! The slab test of Kay and Kajiya (SYLLABUS 8): a box `[min, max]` and the ray
//! `R(α) = V + α r`, per axis k the entry and exit `α = (min_k − V_k)/r_k`,
//! `(max_k − V_k)/r_k` (the smaller one enters), keeping `α_min ← max(α_min, α_near)` and
//! `α_max ← min(α_max, α_far)`. The ray misses when `α_min > α_max` or the exit lies behind
//! the origin (`α_max ≤ 0`); for `r_k = 0` it misses when `V_k` lies outside the slab, else the
//! axis is skipped.
//!
//! **Pitfall**: some notes print `α_max ← max{…}`. With `pitfall` on, the trace computes that
//! form, which never rejects (the largest exit is never before the largest entry), and shows
//! the false hit beside the correct answer. Everything is exact.

use super::{AXES, RayError, div, par, sub, three, txt, vvalue};
use crate::i18n::{Entry, Message, e};
use crate::rational::Rational;
use crate::trace::{Step, Table, Trace, Value};
use serde::{Deserialize, Serialize};

/// The input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SlabInput {
    /// The box's smallest corner.
    pub min: Vec<Rational>,
    /// The box's largest corner.
    pub max: Vec<Rational>,
    /// The ray's origin V.
    pub origin: Vec<Rational>,
    /// The ray's direction r.
    pub direction: Vec<Rational>,
    /// Compute the misprinted `α_max ← max{…}`.
    #[serde(default)]
    pub pitfall: bool,
}

impl Default for SlabInput {
    fn default() -> Self {
        let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
        Self {
            min: v([1, 1, 1]),
            max: v([3, 3, 3]),
            origin: v([0, 0, 2]),
            direction: v([1, 2, 0]),
            pitfall: false,
        }
    }
}

/// The presets: `(message key, input)`.
pub fn presets() -> Vec<(&'static str, SlabInput)> {
    let v = |a: [i64; 3]| a.map(Rational::int).to_vec();
    vec![
        ("slab.preset.hit", SlabInput::default()),
        (
            "slab.preset.miss",
            SlabInput {
                direction: v([1, 4, 0]),
                origin: v([0, 0, 2]),
                ..SlabInput::default()
            },
        ),
        (
            "slab.preset.pitfall",
            SlabInput {
                direction: v([1, 4, 0]),
                origin: v([0, 0, 2]),
                pitfall: true,
                ..SlabInput::default()
            },
        ),
        (
            "slab.preset.behind",
            SlabInput {
                origin: v([4, 4, 2]),
                direction: v([1, 1, 0]),
                ..SlabInput::default()
            },
        ),
    ]
}

/// What one axis did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "case")]
pub enum AxisCase {
    /// `r_k = 0`: the ray runs parallel to the slab.
    Parallel {
        /// `min_k ≤ V_k ≤ max_k`: the axis is skipped; otherwise a miss.
        inside: bool,
    },
    /// The ray crosses the slab.
    Crossing {
        /// `(min_k − V_k)/r_k`.
        alpha_lo: Rational,
        /// `(max_k − V_k)/r_k`.
        alpha_hi: Rational,
        /// The smaller: where the ray enters the slab.
        near: Rational,
        /// The larger: where it leaves.
        far: Rational,
    },
}

/// One axis of the test.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SlabAxis {
    /// 0, 1, 2 for x, y, z.
    pub axis: usize,
    /// The case.
    pub case: AxisCase,
    /// `α_min` after the axis (`None`: −∞).
    pub alpha_min: Option<Rational>,
    /// `α_max` after the axis (`None`: +∞).
    pub alpha_max: Option<Rational>,
}

/// The result.
#[derive(Debug, Clone, PartialEq)]
pub struct Slab {
    /// The trace.
    pub trace: Trace,
    /// The ray with α > 0 meets the box (by the rule computed: the pitfall's with `pitfall`).
    pub hit: bool,
    /// The correct answer (equal to `hit` without the pitfall).
    pub correct_hit: bool,
    /// `α_min` at the end (`None`: −∞).
    pub alpha_min: Option<Rational>,
    /// `α_max` at the end (`None`: +∞).
    pub alpha_max: Option<Rational>,
    /// The correct `α_max` (`min` of the exits).
    pub correct_alpha_max: Option<Rational>,
    /// One entry per axis.
    pub axes: Vec<SlabAxis>,
}

mod line {
    pub const INIT: usize = 0;
    pub const PARALLEL: usize = 2;
    pub const KEEP: usize = 4;
    pub const DECIDE: usize = 5;
    pub const COUNT: usize = 6;
}

fn bound(v: Option<&Rational>, neg: bool) -> Value {
    match v {
        Some(r) => Value::exact(r.clone()),
        None => Value::from(if neg { "−∞" } else { "∞" }),
    }
}

fn bound_json(v: Option<&Rational>) -> serde_json::Value {
    serde_json::json!(v.map(Rational::to_f64))
}

/// The slab test, stepped per axis.
pub fn slab(input: &SlabInput) -> Result<Slab, RayError> {
    let lo = three("min", &input.min)?;
    let hi = three("max", &input.max)?;
    let v = three("V", &input.origin)?;
    let r = three("r", &input.direction)?;
    if super::vzero(&r) {
        return Err(RayError::ZeroDirection);
    }
    if let Some(k) = (0..3).find(|&k| lo[k] > hi[k]) {
        return Err(RayError::EmptyBox { axis: AXES[k] });
    }
    let input_json = serde_json::to_value(input).unwrap_or_default();
    let table = Table::new(
        "trace",
        "slab.table",
        &[
            ("axis", "slab.col.axis"),
            ("v", "V_k"),
            ("r", "r_k"),
            ("alpha_lo", "(min_k − V_k)/r_k"),
            ("alpha_hi", "(max_k − V_k)/r_k"),
            ("near", "α_near"),
            ("far", "α_far"),
            ("alpha_min", "α_min"),
            ("alpha_max", "α_max"),
        ],
    );
    let mut trace = Trace::new("slab", "slab.title", input_json, table);
    trace.pseudocode = (0..line::COUNT)
        .map(|i| {
            if i == line::KEEP && input.pitfall {
                "slab.code.pitfall".to_string()
            } else {
                format!("slab.code.{i}")
            }
        })
        .collect();
    trace.push(Step::new(
        line::INIT,
        Message::new("slab.msg.init")
            .arg("min", vvalue(&lo))
            .arg("max", vvalue(&hi)),
    ));
    let mut amin: Option<Rational> = None;
    let mut amax: Option<Rational> = None;
    let mut correct_max: Option<Rational> = None;
    let mut parallel_miss = false;
    let mut axes = Vec::new();
    for k in 0..3 {
        let row = trace.table.rows.len();
        let case;
        let msg;
        let line_no;
        if r[k].signum() == 0 {
            let inside = lo[k] <= v[k] && v[k] <= hi[k];
            parallel_miss |= !inside;
            case = AxisCase::Parallel { inside };
            line_no = line::PARALLEL;
            msg = Message::new(if inside {
                "slab.msg.parallel_inside"
            } else {
                "slab.msg.parallel_outside"
            })
            .arg("axis", AXES[k])
            .arg("v", Value::exact(v[k].clone()))
            .arg("lo", Value::exact(lo[k].clone()))
            .arg("hi", Value::exact(hi[k].clone()));
        } else {
            let a1 = div(&sub(&lo[k], &v[k]), &r[k]);
            let a2 = div(&sub(&hi[k], &v[k]), &r[k]);
            let (near, far) = if a1 <= a2 {
                (a1.clone(), a2.clone())
            } else {
                (a2.clone(), a1.clone())
            };
            amin = Some(match amin {
                Some(m) if m >= near => m,
                _ => near.clone(),
            });
            correct_max = Some(match correct_max {
                Some(m) if m <= far => m,
                _ => far.clone(),
            });
            amax = Some(match amax {
                Some(m) if input.pitfall && m >= far => m,
                Some(m) if !input.pitfall && m <= far => m,
                _ => far.clone(),
            });
            line_no = line::KEEP;
            msg = Message::new(if input.pitfall {
                "slab.msg.axis_pitfall"
            } else {
                "slab.msg.axis"
            })
            .arg("axis", AXES[k])
            .arg(
                "sub",
                format!(
                    "({} − {})/{} = {}, ({} − {})/{} = {}",
                    txt(&lo[k]),
                    par(&v[k]),
                    par(&r[k]),
                    txt(&a1),
                    txt(&hi[k]),
                    par(&v[k]),
                    par(&r[k]),
                    txt(&a2)
                ),
            )
            .arg("near", Value::exact(near.clone()))
            .arg("far", Value::exact(far.clone()))
            .arg("amin", bound(amin.as_ref(), true))
            .arg("amax", bound(amax.as_ref(), false));
            case = AxisCase::Crossing {
                alpha_lo: a1,
                alpha_hi: a2,
                near,
                far,
            };
        }
        let (c_lo, c_hi, c_near, c_far) = match &case {
            AxisCase::Parallel { inside } => {
                // Words of the catalogue, shown in the table's language.
                let t = if *inside {
                    "slab.cell.skip"
                } else {
                    "slab.cell.miss"
                };
                (
                    Value::from("—"),
                    Value::from("—"),
                    Value::from(t),
                    Value::from(t),
                )
            }
            AxisCase::Crossing {
                alpha_lo,
                alpha_hi,
                near,
                far,
            } => (
                Value::exact(alpha_lo.clone()),
                Value::exact(alpha_hi.clone()),
                Value::exact(near.clone()),
                Value::exact(far.clone()),
            ),
        };
        let s = trace.push(
            Step::new(line_no, msg)
                .var("α_min", bound(amin.as_ref(), true))
                .var("α_max", bound(amax.as_ref(), false))
                .row(row),
        );
        trace.table.push(
            Some(s),
            vec![
                Value::from(AXES[k]),
                Value::exact(v[k].clone()),
                Value::exact(r[k].clone()),
                c_lo,
                c_hi,
                c_near,
                c_far,
                bound(amin.as_ref(), true),
                bound(amax.as_ref(), false),
            ],
        );
        axes.push(SlabAxis {
            axis: k,
            case,
            alpha_min: amin.clone(),
            alpha_max: amax.clone(),
        });
    }
    let decide = |max: &Option<Rational>| -> bool {
        if parallel_miss {
            return false;
        }
        match (&amin, max) {
            (Some(a), Some(b)) => a <= b && b.signum() > 0,
            _ => true,
        }
    };
    let hit = decide(&amax);
    let correct_hit = decide(&correct_max);
    let key = if parallel_miss {
        "slab.msg.miss_parallel"
    } else if hit {
        "slab.msg.hit"
    } else if amax.as_ref().is_some_and(|m| m.signum() <= 0) {
        "slab.msg.behind"
    } else {
        "slab.msg.miss"
    };
    let msg = Message::new(key)
        .arg("amin", bound(amin.as_ref(), true))
        .arg("amax", bound(amax.as_ref(), false));
    trace.push(Step::new(line::DECIDE, msg.clone()).var("hit", hit));
    trace.summary.push(msg);
    if input.pitfall && hit != correct_hit {
        let m = Message::new("slab.msg.false_hit").arg("amax", bound(correct_max.as_ref(), false));
        trace.push(Step::new(line::DECIDE, m.clone()));
        trace.summary.push(m);
    }
    trace.result = serde_json::json!({
        "hit": hit,
        "alpha_min": bound_json(amin.as_ref()),
        "alpha_max": bound_json(amax.as_ref()),
        "correct_hit": correct_hit,
        "pitfall": input.pitfall,
    });
    Ok(Slab {
        trace,
        hit,
        correct_hit,
        alpha_min: amin,
        alpha_max: amax,
        correct_alpha_max: correct_max,
        axes,
    })
}

/// The slab test in floating point (the accelerators' box test): the entry and exit α of
/// the ray against `[lo, hi]` within `[t0, t1]`, `None` when it misses. `inv` is `1/r`
/// per component (±∞ for a zero component).
// The box test of every BVH and octree node: inlined by measurement.
#[allow(clippy::inline_always)]
#[inline(always)]
pub fn slab_f32(
    origin: glam::Vec3,
    inv: glam::Vec3,
    lo: glam::Vec3,
    hi: glam::Vec3,
    t0: f32,
    t1: f32,
) -> Option<(f32, f32)> {
    let a = (lo - origin) * inv;
    let b = (hi - origin) * inv;
    // min/max of glam ignore a NaN (0·∞ where the origin lies on a slab's plane) in favour of
    // the other operand, so such an axis does not reject.
    let near = a.min(b).max_element().max(t0);
    let far = a.max(b).min_element().min(t1);
    (near <= far).then_some((near, far))
}

/// The texts of the slab test.
pub(crate) const MESSAGES: &[Entry] = &[
    e("slab.cell.skip", "skip", "überspringen"),
    e("slab.cell.miss", "miss", "verfehlt"),
    e(
        "slab.title",
        "Slab test (Kay–Kajiya)",
        "Slab-Test (Kay–Kajiya)",
    ),
    e("slab.table", "Slabs per axis", "Slabs je Achse"),
    e("slab.col.axis", "axis", "Achse"),
    e("slab.preset.hit", "A hit", "Ein Treffer"),
    e("slab.preset.miss", "A miss", "Kein Treffer"),
    e(
        "slab.preset.pitfall",
        "Pitfall: α_max ← max",
        "Falle: α_max ← max",
    ),
    e(
        "slab.preset.behind",
        "The box behind the origin",
        "Der Quader hinter dem Ursprung",
    ),
    e(
        "slab.code.0",
        "α_min ← −∞, α_max ← ∞",
        "α_min ← −∞, α_max ← ∞",
    ),
    e("slab.code.1", "for each axis k:", "für jede Achse k:"),
    e(
        "slab.code.2",
        "  r_k = 0: miss when V_k ∉ [min_k, max_k], else skip the axis",
        "  r_k = 0: kein Treffer, wenn V_k ∉ [min_k, max_k], sonst die Achse überspringen",
    ),
    e(
        "slab.code.3",
        "  α = (min_k − V_k)/r_k, (max_k − V_k)/r_k; α_near the smaller, α_far the larger",
        "  α = (min_k − V_k)/r_k, (max_k − V_k)/r_k; α_near das kleinere, α_far das größere",
    ),
    e(
        "slab.code.4",
        "  α_min ← max(α_min, α_near), α_max ← min(α_max, α_far)",
        "  α_min ← max(α_min, α_near), α_max ← min(α_max, α_far)",
    ),
    e(
        "slab.code.pitfall",
        "  α_min ← max(α_min, α_near), α_max ← max(α_max, α_far)   (misprinted)",
        "  α_min ← max(α_min, α_near), α_max ← max(α_max, α_far)   (Druckfehler)",
    ),
    e(
        "slab.code.5",
        "miss when α_min > α_max or α_max ≤ 0, else hit",
        "kein Treffer, wenn α_min > α_max oder α_max ≤ 0, sonst Treffer",
    ),
    e(
        "slab.msg.init",
        "The box [{min}, {max}]: α_min = −∞, α_max = ∞.",
        "Der Quader [{min}, {max}]: α_min = −∞, α_max = ∞.",
    ),
    e(
        "slab.msg.parallel_inside",
        "r_{axis} = 0 and V_{axis} = {v} lies in [{lo}, {hi}]: skip the axis.",
        "r_{axis} = 0 und V_{axis} = {v} liegt in [{lo}, {hi}]: Achse überspringen.",
    ),
    e(
        "slab.msg.parallel_outside",
        "r_{axis} = 0 and V_{axis} = {v} lies outside [{lo}, {hi}]: the ray misses the box.",
        "r_{axis} = 0 und V_{axis} = {v} liegt außerhalb von [{lo}, {hi}]: der Strahl verfehlt den Quader.",
    ),
    e(
        "slab.msg.axis",
        "Axis {axis}: α = {sub}; enters at {near}, leaves at {far}; α_min = {amin}, α_max = {amax}.",
        "Achse {axis}: α = {sub}; Eintritt bei {near}, Austritt bei {far}; α_min = {amin}, α_max = {amax}.",
    ),
    e(
        "slab.msg.axis_pitfall",
        "Axis {axis}: α = {sub}; enters at {near}, leaves at {far}; α_min = {amin}, α_max = {amax} (with the misprinted max).",
        "Achse {axis}: α = {sub}; Eintritt bei {near}, Austritt bei {far}; α_min = {amin}, α_max = {amax} (mit dem falsch gedruckten max).",
    ),
    e(
        "slab.msg.hit",
        "α_min = {amin} ≤ α_max = {amax} and α_max > 0: the ray hits the box.",
        "α_min = {amin} ≤ α_max = {amax} und α_max > 0: der Strahl trifft den Quader.",
    ),
    e(
        "slab.msg.miss",
        "α_min = {amin} > α_max = {amax}: the ray misses the box.",
        "α_min = {amin} > α_max = {amax}: der Strahl verfehlt den Quader.",
    ),
    e(
        "slab.msg.behind",
        "α_max = {amax} ≤ 0: the box lies behind the origin; no hit.",
        "α_max = {amax} ≤ 0: der Quader liegt hinter dem Ursprung; kein Treffer.",
    ),
    e(
        "slab.msg.miss_parallel",
        "A slab parallel to the ray does not contain V: no hit.",
        "Ein zum Strahl paralleler Slab enthält V nicht: kein Treffer.",
    ),
    e(
        "slab.msg.false_hit",
        "Pitfall: with α_max ← max the test never rejects. The correct α_max = min of the exits = {amax}, and the ray misses the box: this hit is false.",
        "Falle: mit α_max ← max verwirft der Test nie. Richtig ist α_max = min der Austritte = {amax}, und der Strahl verfehlt den Quader: dieser Treffer ist falsch.",
    ),
];
