//! The straight-line program for a set of outputs, as plain data: what the
//! code generator emits and what op counts are counted on.
//!
//! A [`Schedule`] is a list of [`Step`]s, each defining one or two numbered
//! temporaries (in order: step `i` never reads a temporary defined later),
//! followed by one [`Operand`] per output. An operand is a temporary, a
//! symbol, a constant, or an inlined operation (nodes used once are inlined
//! into their single user). `sin` and `cos` of one argument are one
//! [`Step::SinCos`], so emission can write `let (s1, c1) = q1.sin_cos();`.
//!
//! Sign conventions, so that negation is free wherever it can be: constants
//! inside [`Op::Sum`] and [`Op::Product`] are positive, the first term of a
//! sum is never negated, and a negative value that is not absorbed by a
//! parent sum is an explicit [`Op::Neg`].

mod emit;
mod extract;
mod factor;
mod fold;
mod lower;
mod merge;
mod reuse;

/// Operation counts of a schedule, as an emitter writing it naively
/// executes them: `symdyn-core`'s one type (its docs state the rules).
pub use symdyn_core::OpCount;

use crate::error::EvalError;
use crate::eval::{Env, sqrt_checked};
use crate::handle::Expr;

/// Index of a temporary: `t0`, `t1`, … in definition order.
pub type Temp = usize;

/// A value read by an operation.
#[derive(Clone, Debug, PartialEq)]
pub enum Operand {
    /// A temporary defined by an earlier step.
    Temp(Temp),
    /// An input symbol, by name.
    Sym(String),
    /// A constant (positive when it is a term of a sum or a factor).
    Const(f64),
    /// An operation inlined here (its value is used only once).
    Op(Box<Op>),
}

/// One term of a sum: `value` added, or subtracted when `negated`.
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// Subtract instead of add.
    pub negated: bool,
    /// The term.
    pub value: Operand,
}

/// An operation.
#[derive(Clone, Debug, PartialEq)]
pub enum Op {
    /// `t₀ ± t₁ ± …`; the first term is never negated.
    Sum(Vec<Term>),
    /// `f₀ · f₁ · …` (at least two factors; a constant factor comes first).
    Product(Vec<Operand>),
    /// `a / b`.
    Div(Operand, Operand),
    /// `−a`.
    Neg(Operand),
    /// `sin(a)` (only when `cos(a)` is not needed too).
    Sin(Operand),
    /// `cos(a)` (only when `sin(a)` is not needed too).
    Cos(Operand),
    /// `√a`.
    Sqrt(Operand),
    /// `atan2(y, x)`.
    Atan2(Operand, Operand),
    /// `|a|`.
    Abs(Operand),
}

/// One statement of the program.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    /// `let t{temp} = op;`
    Let {
        /// The temporary defined.
        temp: Temp,
        /// Its value.
        op: Op,
    },
    /// `let (t{sin}, t{cos}) = arg.sin_cos();`
    SinCos {
        /// The temporary holding the sine.
        sin: Temp,
        /// The temporary holding the cosine.
        cos: Temp,
        /// The common argument.
        arg: Operand,
    },
}

/// A straight-line program computing a set of outputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    /// The statements, in execution order.
    pub steps: Vec<Step>,
    /// One value per output, in the order given to [`Schedule::new`].
    pub outputs: Vec<Operand>,
    /// Number of temporaries (`t0 … t{temps−1}`).
    pub temps: usize,
}

impl Schedule {
    /// The schedule of `outputs` (common subexpressions once, sums and
    /// products that contain another needed sum or product reuse it, equal
    /// coefficients factored out of sums). Fails when an output divides by
    /// an exact zero.
    pub fn new(outputs: &[Expr]) -> Result<Schedule, EvalError> {
        lower::schedule(outputs)
    }

    /// Operation counts (see [`OpCount`] for the rules).
    pub fn op_count(&self) -> OpCount {
        let mut n = OpCount::default();
        for s in &self.steps {
            n += match s {
                Step::Let { op, .. } => op.op_count(),
                Step::SinCos { arg, .. } => {
                    arg.op_count()
                        + OpCount {
                            trig: 1,
                            ..OpCount::default()
                        }
                }
            };
        }
        for o in &self.outputs {
            n += o.op_count();
        }
        n
    }

    /// Runs the program (the interpreter tests use to show that scheduling
    /// preserved meaning).
    pub fn eval(&self, env: &Env) -> Result<Vec<f64>, EvalError> {
        let mut t = vec![0.0; self.temps];
        for s in &self.steps {
            match s {
                Step::Let { temp, op } => t[*temp] = op.eval(env, &t)?,
                Step::SinCos { sin, cos, arg } => {
                    (t[*sin], t[*cos]) = arg.eval(env, &t)?.sin_cos();
                }
            }
        }
        self.outputs.iter().map(|o| o.eval(env, &t)).collect()
    }
}

impl Operand {
    /// Operations performed to compute this operand (zero unless inlined).
    pub fn op_count(&self) -> OpCount {
        match self {
            Operand::Op(op) => op.op_count(),
            _ => OpCount::default(),
        }
    }

    fn eval(&self, env: &Env, t: &[f64]) -> Result<f64, EvalError> {
        match self {
            Operand::Temp(i) => Ok(t[*i]),
            Operand::Sym(name) => {
                let v = env
                    .get(name)
                    .ok_or_else(|| EvalError::MissingSymbol(name.clone()))?;
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(EvalError::Domain(format!(
                        "symbol `{name}` given the non-finite value {v}"
                    )))
                }
            }
            Operand::Const(c) => Ok(*c),
            Operand::Op(op) => op.eval(env, t),
        }
    }
}

/// A count of operations as `OpCount` stores it (saturating; a schedule is
/// far below `u32::MAX` operations).
fn count(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX)
}

impl Op {
    /// Operations performed by this operation and its inlined operands.
    pub fn op_count(&self) -> OpCount {
        let one = |f: fn(&mut OpCount)| {
            let mut n = OpCount::default();
            f(&mut n);
            n
        };
        match self {
            Op::Sum(ts) => ts.iter().fold(
                OpCount {
                    add: count(ts.len().saturating_sub(1)),
                    ..OpCount::default()
                },
                |n, t| n + t.value.op_count(),
            ),
            Op::Product(fs) => fs.iter().fold(
                OpCount {
                    mul: count(fs.len().saturating_sub(1)),
                    ..OpCount::default()
                },
                |n, f| n + f.op_count(),
            ),
            Op::Div(a, b) => a.op_count() + b.op_count() + one(|n| n.div = 1),
            // Not counted: they fold into a neighbouring addition or are a
            // sign-bit operation (see `OpCount`).
            Op::Neg(a) | Op::Abs(a) => a.op_count(),
            Op::Sin(a) | Op::Cos(a) => a.op_count() + one(|n| n.trig = 1),
            Op::Sqrt(a) => a.op_count() + one(|n| n.sqrt = 1),
            Op::Atan2(y, x) => y.op_count() + x.op_count() + one(|n| n.atan2 = 1),
        }
    }

    fn eval(&self, env: &Env, t: &[f64]) -> Result<f64, EvalError> {
        Ok(match self {
            Op::Sum(ts) => {
                let mut acc = 0.0;
                for term in ts {
                    let v = term.value.eval(env, t)?;
                    acc += if term.negated { -v } else { v };
                }
                acc
            }
            Op::Product(fs) => {
                let mut acc = 1.0;
                for f in fs {
                    acc *= f.eval(env, t)?;
                }
                acc
            }
            Op::Div(a, b) => {
                let d = b.eval(env, t)?;
                if d == 0.0 {
                    return Err(EvalError::DivisionByZero);
                }
                a.eval(env, t)? / d
            }
            Op::Neg(a) => -a.eval(env, t)?,
            Op::Sin(a) => a.eval(env, t)?.sin(),
            Op::Cos(a) => a.eval(env, t)?.cos(),
            Op::Sqrt(a) => sqrt_checked(a.eval(env, t)?)?,
            Op::Atan2(y, x) => y.eval(env, t)?.atan2(x.eval(env, t)?),
            Op::Abs(a) => a.eval(env, t)?.abs(),
        })
    }
}
