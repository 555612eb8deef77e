//! Emission: the forms become the straight-line program. Nodes read more
//! than once and sin/cos pairs of one argument become temporaries (a bare
//! operand never does), everything else is inlined; products carry at most
//! one, leading, constant and never a factor 1; a sum whose terms all
//! cancelled is the constant 0.

use rustc_hash::{FxHashMap, FxHashSet};

use crate::node::{Id, Node};
use crate::schedule::{Op, Operand, Schedule, Step, Term};

use super::lower::{Form, Lowering};

/// The program of `roots` from the lowered forms (`order`: post-order of
/// everything they reach; `uses`: how often each is read).
pub(super) fn emit(
    l: &Lowering<'_>,
    roots: &[Id],
    order: &[Id],
    uses: &FxHashMap<Id, usize>,
) -> Schedule {
    // Sines and cosines of one argument are computed together.
    let mut trig: FxHashMap<Id, (Option<Id>, Option<Id>)> = FxHashMap::default();
    for &id in order {
        if let Form::Call(Node::Sin(a)) = l.forms[&id] {
            trig.entry(a).or_default().0 = Some(id);
        } else if let Form::Call(Node::Cos(a)) = l.forms[&id] {
            trig.entry(a).or_default().1 = Some(id);
        }
    }
    let paired = |form: &Form| match form {
        Form::Call(Node::Sin(a) | Node::Cos(a)) => matches!(trig.get(a), Some((Some(_), Some(_)))),
        _ => false,
    };
    // A denominator shared by several products is divided once: `r = 1 / d`,
    // then multiplied (a division costs several multiplications).
    let mut divided_by: FxHashMap<Id, usize> = FxHashMap::default();
    for &id in order {
        if let Form::Product(_, fs) = &l.forms[&id] {
            for &(f, exponent) in fs {
                if exponent < 0 {
                    *divided_by.entry(f).or_default() += 1;
                }
            }
        }
    }
    let mut e = Emitter {
        temp_of: FxHashMap::default(),
        alias_of: FxHashMap::default(),
        reciprocal_of: FxHashMap::default(),
        shared_denominators: divided_by
            .into_iter()
            .filter(|&(_, n)| n > 1)
            .map(|(f, _)| f)
            .collect(),
        steps: Vec::new(),
        temps: 0,
    };
    let is_temp: FxHashSet<Id> = order
        .iter()
        .copied()
        .filter(|id| {
            let f = &l.forms[id];
            !matches!(f, Form::Leaf(..)) && (uses[id] > 1 || paired(f))
        })
        .collect();
    for &id in order {
        if !is_temp.contains(&id) || e.temp_of.contains_key(&id) {
            continue;
        }
        match &l.forms[&id] {
            &Form::Call(Node::Sin(a) | Node::Cos(a)) if paired(&l.forms[&id]) => {
                let (Some(s), Some(c)) = trig[&a] else {
                    unreachable!()
                };
                let arg = e.operand(l, &is_temp, a);
                let (sin, cos) = (e.temps, e.temps + 1);
                e.temps += 2;
                e.temp_of.insert(s, (sin, false));
                e.temp_of.insert(c, (cos, false));
                e.steps.push(Step::SinCos { sin, cos, arg });
            }
            _ => match e.build(l, &is_temp, id) {
                (Operand::Op(op), negated) => {
                    let temp = e.temps;
                    e.temps += 1;
                    e.temp_of.insert(id, (temp, negated));
                    e.steps.push(Step::Let { temp, op: *op });
                }
                // A bare operand (a temporary, symbol or constant, e.g. the
                // one-term sum `1·t`) needs no temporary of its own: readers
                // read it directly.
                bare => {
                    e.alias_of.insert(id, bare);
                }
            },
        }
    }
    let outputs = roots
        .iter()
        .map(|&r| {
            let (value, negated) = e.operand_signed(l, &is_temp, r);
            if negated {
                Operand::Op(Box::new(Op::Neg(value)))
            } else {
                value
            }
        })
        .collect();
    Schedule {
        steps: e.steps,
        outputs,
        temps: e.temps,
    }
}

struct Emitter {
    temp_of: FxHashMap<Id, (usize, bool)>,
    /// Ids that lower to a bare operand (and its sign), read in place.
    alias_of: FxHashMap<Id, (Operand, bool)>,
    /// The temporary holding `1 / |d|` of a shared denominator `d`.
    reciprocal_of: FxHashMap<Id, Operand>,
    shared_denominators: FxHashSet<Id>,
    steps: Vec<Step>,
    temps: usize,
}

impl Emitter {
    fn operand(&mut self, l: &Lowering<'_>, is_temp: &FxHashSet<Id>, id: Id) -> Operand {
        let (v, negated) = self.operand_signed(l, is_temp, id);
        if negated {
            Operand::Op(Box::new(Op::Neg(v)))
        } else {
            v
        }
    }

    /// The magnitude of `id` as an operand, and whether it is negated.
    fn operand_signed(
        &mut self,
        l: &Lowering<'_>,
        is_temp: &FxHashSet<Id>,
        id: Id,
    ) -> (Operand, bool) {
        if let Some(&(t, negated)) = self.temp_of.get(&id) {
            return (Operand::Temp(t), negated);
        }
        if let Some((v, negated)) = self.alias_of.get(&id) {
            return (v.clone(), *negated);
        }
        debug_assert!(
            !is_temp.contains(&id) || matches!(l.forms[&id], Form::Leaf(..)),
            "temporary {id:?} used before defined: {:?}",
            l.forms[&id]
        );
        self.build(l, is_temp, id)
    }

    /// The temporary `1 / v` of the shared denominator `d` (magnitude `v`),
    /// defined the first time a product needs it.
    fn reciprocal(&mut self, d: Id, v: Operand) -> Operand {
        if let Some(r) = self.reciprocal_of.get(&d) {
            return r.clone();
        }
        let temp = self.temps;
        self.temps += 1;
        self.steps.push(Step::Let {
            temp,
            op: Op::Div(Operand::Const(1.0), v),
        });
        self.reciprocal_of.insert(d, Operand::Temp(temp));
        Operand::Temp(temp)
    }

    fn build(&mut self, l: &Lowering<'_>, is_temp: &FxHashSet<Id>, id: Id) -> (Operand, bool) {
        match l.forms[&id].clone() {
            Form::Leaf(op, negated) => (op, negated),
            Form::Sum(c, parts) => {
                let mut terms: Vec<Term> = Vec::with_capacity(parts.len() + 1);
                for (k, t) in parts {
                    let (v, s) = self.operand_signed(l, is_temp, t);
                    let negated = k.is_negative() != s;
                    let a = k.abs();
                    match v {
                        Operand::Op(op) if a.is_one() && matches!(*op, Op::Sum(_)) => {
                            let Op::Sum(inner) = *op else { unreachable!() };
                            terms.extend(inner.into_iter().map(|t| Term {
                                negated: t.negated != negated,
                                value: t.value,
                            }));
                        }
                        v if a.is_one() => terms.push(Term { negated, value: v }),
                        v => terms.push(Term {
                            negated,
                            value: scaled(a.to_f64(), v),
                        }),
                    }
                }
                // An inlined unit-coefficient sum brings its own terms: a
                // symbol or temporary it subtracts where the parent adds it
                // (or the reverse) cancels, and its constant joins the
                // parent's, so that no addition is spent on either.
                cancel_opposite_terms(&mut terms);
                let mut constant = c;
                terms.retain(|t| match t.value {
                    Operand::Const(k) => {
                        constant += if t.negated { -k } else { k };
                        false
                    }
                    _ => true,
                });
                if constant != 0.0 {
                    terms.push(Term {
                        negated: constant < 0.0,
                        value: Operand::Const(constant.abs()),
                    });
                }
                let negated = match terms.iter().position(|t| !t.negated) {
                    Some(i) => {
                        let first = terms.remove(i);
                        terms.insert(0, first);
                        false
                    }
                    None => {
                        terms.iter_mut().for_each(|t| t.negated = false);
                        true
                    }
                };
                match terms.len() {
                    // Every term cancelled: the sum is zero, not an empty sum.
                    0 => return (Operand::Const(0.0), false),
                    1 => {
                        return (
                            terms.pop().map(|t| t.value).unwrap_or(Operand::Const(0.0)),
                            negated,
                        );
                    }
                    _ => {}
                }
                (Operand::Op(Box::new(Op::Sum(terms))), negated)
            }
            Form::Product(c, fs) => {
                let mut negated = c.is_negative();
                let mut num: Vec<Operand> = Vec::new();
                let mut den: Vec<Operand> = Vec::new();
                let k = c.abs().to_f64();
                if k != 1.0 {
                    num.push(Operand::Const(k));
                }
                for (f, e) in fs {
                    let (v, s) = self.operand_signed(l, is_temp, f);
                    negated ^= s && e % 2 != 0;
                    if e < 0 && self.shared_denominators.contains(&f) {
                        let r = self.reciprocal(f, v);
                        num.extend(std::iter::repeat_n(r, e.unsigned_abs() as usize));
                        continue;
                    }
                    let list = if e > 0 { &mut num } else { &mut den };
                    for _ in 0..e.unsigned_abs() {
                        match v.clone() {
                            Operand::Op(op) if matches!(*op, Op::Product(_)) => {
                                let Op::Product(inner) = *op else {
                                    unreachable!()
                                };
                                list.extend(inner);
                            }
                            v => list.push(v),
                        }
                    }
                }
                let product = |v: Vec<Operand>| {
                    let mut v = leading_constant(v);
                    match v.len() {
                        0 => Operand::Const(1.0),
                        1 => v.pop().unwrap_or(Operand::Const(1.0)),
                        _ => Operand::Op(Box::new(Op::Product(v))),
                    }
                };
                let n = product(num);
                if den.is_empty() {
                    (n, negated)
                } else {
                    (Operand::Op(Box::new(Op::Div(n, product(den)))), negated)
                }
            }
            Form::Call(node) => {
                let arg = |e: &mut Emitter, a: Id| e.operand(l, is_temp, a);
                let op = match node {
                    Node::Sin(a) => Op::Sin(arg(self, a)),
                    Node::Cos(a) => Op::Cos(arg(self, a)),
                    Node::Sqrt(a) => Op::Sqrt(arg(self, a)),
                    Node::Abs(a) => Op::Abs(arg(self, a)),
                    Node::Atan2(y, x) => {
                        let y = arg(self, y);
                        Op::Atan2(y, arg(self, x))
                    }
                    other => unreachable!("not a call node: {other:?}"),
                };
                (Operand::Op(Box::new(op)), false)
            }
        }
    }
}

/// Removes each pair of terms `x` and `−x` (`x` a symbol or a temporary: a
/// cheap comparison, and what inlined sums repeat).
fn cancel_opposite_terms(terms: &mut Vec<Term>) {
    let mut i = 0;
    while i < terms.len() {
        let opposite = matches!(terms[i].value, Operand::Sym(_) | Operand::Temp(_))
            .then(|| {
                (i + 1..terms.len()).find(|&j| {
                    terms[j].negated != terms[i].negated && terms[j].value == terms[i].value
                })
            })
            .flatten();
        match opposite {
            Some(j) => {
                terms.remove(j);
                terms.remove(i);
            }
            None => i += 1,
        }
    }
}

/// The factors with their constants multiplied into one leading constant,
/// dropped when it is 1 (inlined inner products bring their own).
fn leading_constant(factors: Vec<Operand>) -> Vec<Operand> {
    let mut k = 1.0;
    let mut out: Vec<Operand> = Vec::with_capacity(factors.len() + 1);
    for f in factors {
        match f {
            Operand::Const(c) => k *= c,
            f => out.push(f),
        }
    }
    if k != 1.0 {
        out.insert(0, Operand::Const(k));
    }
    out
}

/// `a · v` for a positive constant `a`: `v` itself when `a` is 1, merged into
/// `v`'s leading constant or factors when `v` is a product (so a product
/// never carries two constants), `a·c` folded when `v` is a constant.
fn scaled(a: f64, v: Operand) -> Operand {
    if a == 1.0 {
        return v;
    }
    match v {
        Operand::Const(c) => Operand::Const(a * c),
        Operand::Op(op) if matches!(*op, Op::Product(_)) => {
            let Op::Product(mut fs) = *op else {
                unreachable!()
            };
            match fs.first_mut() {
                Some(Operand::Const(c)) => *c *= a,
                _ => fs.insert(0, Operand::Const(a)),
            }
            if fs.first() == Some(&Operand::Const(1.0)) {
                fs.remove(0);
            }
            match fs.len() {
                1 => fs.pop().unwrap_or(Operand::Const(a)),
                _ => Operand::Op(Box::new(Op::Product(fs))),
            }
        }
        v => Operand::Op(Box::new(Op::Product(vec![Operand::Const(a), v]))),
    }
}

#[cfg(test)]
mod tests {
    use super::super::table::{Row, am, check};
    use crate::{Expr, OpCount};

    #[test]
    fn temporaries_only_for_shared_values_and_sin_cos_pairs() {
        let rows: [Row; 4] = [
            (
                "sin and cos of one argument: one call",
                |[a, ..]| vec![a.sin(), a.cos()],
                OpCount {
                    trig: 1,
                    ..OpCount::ZERO
                },
            ),
            (
                "−c read twice needs no temporary",
                |[_, _, c, d]| vec![-c, -c, (-c).atan2(d)],
                OpCount {
                    atan2: 1,
                    ..OpCount::ZERO
                },
            ),
            (
                "a·b read twice: one temporary",
                |[a, b, c, _]| vec![a * b, a * b * c],
                am(0, 2),
            ),
            ("a − a is the constant 0", |[a, ..]| vec![a - a], am(0, 0)),
        ];
        let steps: Vec<usize> = check(&rows).iter().map(|s| s.steps.len()).collect();
        assert_eq!(steps, [1, 0, 1, 0]);
    }

    #[test]
    fn inlined_sums_cancel_their_opposite_terms_and_fold_constants() {
        let rows: [Row; 4] = [
            // a/2 + b: 1 mul, 1 add; the second is −(a + d + 1.5·(a + ½) + ½)
            // once b − b is gone: 1 mul, 4 adds (7 with b − b left in).
            (
                "b − 2((a + d + ½)/2 + (b + 3(a + ½)/2)/2): b cancels",
                |[a, b, _, d]| {
                    let half = Expr::from(0.5);
                    vec![
                        a / 2.0 + b,
                        b - ((a + d + half) / 2.0 + (b + (a + half) * 3.0 / 2.0) / 2.0) * 2.0,
                    ]
                },
                am(5, 2),
            ),
            (
                "b − (2(b + c − 2) − ½)/2 − 2 is ¼ − c",
                |[_, b, c, _]| vec![b - ((b + c - 2.0) * 2.0 - 0.5) / 2.0 - 2.0],
                am(1, 0),
            ),
            (
                "b − (2(bd + c − 2) − ½)/2 − 2: one constant",
                |[_, b, c, d]| vec![b - ((b * d + c - 2.0) * 2.0 - 0.5) / 2.0 - 2.0],
                am(3, 1),
            ),
            (
                "ab − (2(ab + c) − 1)/2 is ½ − c",
                |[a, b, c, _]| vec![a * b - ((a * b + c) * 2.0 - 1.0) / 2.0],
                am(1, 0),
            ),
        ];
        check(&rows);
    }

    #[test]
    fn a_shared_denominator_is_divided_once() {
        let rows: [Row; 2] = [
            (
                "a/(c + d) and b/(c + d): one division, two products",
                |[a, b, c, d]| vec![a / (c + d), b / (c + d)],
                OpCount {
                    add: 1,
                    mul: 2,
                    div: 1,
                    ..OpCount::ZERO
                },
            ),
            (
                "a/(c + d) alone: the division itself",
                |[a, _, c, d]| vec![a / (c + d)],
                OpCount {
                    add: 1,
                    div: 1,
                    ..OpCount::ZERO
                },
            ),
        ];
        check(&rows);
    }
}
