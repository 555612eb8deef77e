//! Constant folding: symbol-free subtrees (`√2/2`, `π/3`, `0.3·0.5`) become
//! `f64` constants merged into the coefficient of their term, and a float
//! scale within rounding of ±1 is ±1.

use std::rc::Rc;

use crate::node::{Id, Node};
use crate::num::Num;
use crate::simplify::trig;

use super::lower::Lowering;

/// A sum with its symbol-free parts folded: the constant and the other
/// terms `(coefficient, term)`, sorted by term. Shared, not copied: the
/// passes read the same splits many times.
pub(super) type SplitSum = Rc<(f64, Vec<(Num, Id)>)>;
/// A product with its symbol-free factors folded: the scale and the other
/// factors `(factor, exponent)`.
pub(super) type SplitProduct = Rc<(Num, Vec<(Id, i32)>)>;

/// A float scale within this relative distance of ±1 is ±1: the float
/// products that build it (a few roundings of 2⁻⁵³ each) cannot tell more.
pub(super) const UNIT_TOLERANCE: f64 = 1e-14;

/// Coefficients of `sin²x` and `cos²x` that agree to this relative
/// tolerance pair up in `sin² + cos² = 1`, as in the simplifier (floats
/// computed along different paths differ by ulps).
const PYTHAGORAS_TOLERANCE: f64 = 1e-12;

/// A float scale within rounding error of ±1 is ±1 (no multiplication).
pub(super) fn snap_unit(k: Num) -> Num {
    if !k.is_exact() && (k.to_f64().abs() - 1.0).abs() <= UNIT_TOLERANCE {
        if k.is_negative() {
            Num::MINUS_ONE
        } else {
            Num::ONE
        }
    } else {
        k
    }
}

impl Lowering<'_> {
    /// The value of a constant node.
    pub(super) fn constant(&mut self, id: Id) -> f64 {
        if let Some(&v) = self.constants.get(&id) {
            return v;
        }
        let v = match self.g.node(id).clone() {
            Node::Num(n) => n.to_f64(),
            Node::Pi => std::f64::consts::PI,
            Node::Add(c, ts) => ts.iter().fold(c.to_f64(), |acc, &(t, k)| {
                acc + k.to_f64() * self.constant(t)
            }),
            Node::Mul(c, fs) => fs
                .iter()
                .fold(c.to_f64(), |acc, &(f, e)| acc * self.constant(f).powi(e)),
            Node::Sin(a) => self.constant(a).sin(),
            Node::Cos(a) => self.constant(a).cos(),
            Node::Sqrt(a) => self.constant(a).sqrt(),
            Node::Atan2(y, x) => self.constant(y).atan2(self.constant(x)),
            Node::Abs(a) => self.constant(a).abs(),
            Node::Sym(_) | Node::Undefined => unreachable!("only symbol-free nodes are constants"),
        };
        self.constants.insert(id, v);
        v
    }
    pub(super) fn num(v: f64) -> Num {
        Num::float(v).unwrap_or(Num::Float(v))
    }
    /// The terms of a sum with constant parts folded.
    pub(super) fn split_sum(&mut self, id: Id) -> SplitSum {
        if let Some(s) = self.split_sums.get(&id) {
            return Rc::clone(s);
        }
        let Node::Add(c, ts) = self.g.node(id).clone() else {
            unreachable!()
        };
        let mut constant = c.to_f64();
        let mut parts: Vec<(Num, Id)> = Vec::with_capacity(ts.len());
        for &(t, k) in ts.iter() {
            if self.g.is_constant(t) {
                constant += k.to_f64() * self.constant(t);
                continue;
            }
            match self.g.node(t).clone() {
                Node::Mul(m, fs) if fs.iter().any(|f| self.g.is_constant(f.0)) => {
                    let (scale, rest) = self.split_factors(&fs);
                    let rest = self.g.product(Num::ONE, &rest);
                    parts.push((k * m * Self::num(scale), rest));
                }
                _ => parts.push((k, t)),
            }
        }
        parts.sort_by_key(|p| p.1);
        let mut merged: Vec<(Num, Id)> = Vec::with_capacity(parts.len());
        for (k, t) in parts {
            match merged.last_mut() {
                Some(last) if last.1 == t => last.0 = last.0 + k,
                _ => merged.push((k, t)),
            }
        }
        merged.retain(|p| !p.0.is_zero());
        while let Some(next) = self.pythagoras(&mut constant, &merged) {
            merged = next;
        }
        let split = Rc::new((constant, merged));
        self.split_sums.insert(id, Rc::clone(&split));
        split
    }
    /// The terms with one pair `k·R·sin²x + k·R·cos²x` replaced by `k·R`
    /// (`None` when there is no such pair): the graph's simplifier does this
    /// only on small robots, as it also expands products, but a link whose
    /// inertia is symmetric about its joint axis (the Puma's wrist) leaves
    /// such pairs in the composite-inertia recursion of every robot.
    fn pythagoras(&mut self, constant: &mut f64, parts: &[(Num, Id)]) -> Option<Vec<(Num, Id)>> {
        for (i, &(k, t)) in parts.iter().enumerate() {
            let factors = trig::factors(self.g, t);
            for (f, &(sin, e)) in factors.iter().enumerate() {
                let Node::Sin(x) = *self.g.node(sin) else {
                    continue;
                };
                let Some(cos) = self.g.find_node(&Node::Cos(x)).filter(|_| e >= 2) else {
                    continue;
                };
                let mut rest = factors.clone();
                rest[f].1 -= 2;
                let mut partner = rest.clone();
                partner.push((cos, 2));
                let partner = self.g.product(Num::ONE, &partner);
                let Some(j) = parts
                    .iter()
                    .position(|&(kp, u)| u == partner && kp.approx_eq(k, PYTHAGORAS_TOLERANCE))
                else {
                    continue;
                };
                let rest = self.g.product(Num::ONE, &rest);
                let mut out: Vec<(Num, Id)> = parts
                    .iter()
                    .enumerate()
                    .filter(|&(m, _)| m != i && m != j)
                    .map(|(_, &p)| p)
                    .collect();
                if self.g.is_constant(rest) {
                    *constant += k.to_f64() * self.constant(rest);
                } else {
                    match out.iter_mut().find(|p| p.1 == rest) {
                        Some(p) => p.0 = p.0 + k,
                        None => out.push((k, rest)),
                    }
                    out.retain(|p| !p.0.is_zero());
                    out.sort_by_key(|p| p.1);
                }
                return Some(out);
            }
        }
        None
    }
    /// `(Π constant factors, other factors)`.
    pub(super) fn split_factors(&mut self, fs: &[(Id, i32)]) -> (f64, Vec<(Id, i32)>) {
        let mut scale = 1.0;
        let mut rest = Vec::with_capacity(fs.len());
        for &(f, e) in fs {
            if self.g.is_constant(f) {
                scale *= self.constant(f).powi(e);
            } else {
                rest.push((f, e));
            }
        }
        (scale, rest)
    }
    pub(super) fn split_product(&mut self, id: Id) -> SplitProduct {
        if let Some(s) = self.split_products.get(&id) {
            return Rc::clone(s);
        }
        let Node::Mul(c, fs) = self.g.node(id).clone() else {
            unreachable!()
        };
        let (scale, rest) = self.split_factors(&fs);
        let split = Rc::new((c * Self::num(scale), rest));
        self.split_products.insert(id, Rc::clone(&split));
        split
    }
}

#[cfg(test)]
mod tests {
    use super::super::table::{Row, am, check};
    use crate::{Expr, OpCount};

    #[test]
    fn symbol_free_parts_fold_into_coefficients() {
        let rows: [Row; 4] = [
            (
                "√2/2·a is one multiplication",
                |[a, ..]| vec![Expr::int(2).sqrt() / 2.0 * a],
                am(0, 1),
            ),
            (
                "π/3 + a is one addition",
                |[a, ..]| vec![Expr::pi() / 3.0 + a],
                am(1, 0),
            ),
            (
                "sin(π/7)·a: no call at run time",
                |[a, ..]| vec![(Expr::pi() / 7.0).sin() * a],
                am(0, 1),
            ),
            (
                "√3·a + √3·b + c: one folded factor",
                |[a, b, c, _]| vec![Expr::int(3).sqrt() * a + Expr::int(3).sqrt() * b + c],
                OpCount {
                    add: 2,
                    mul: 1,
                    ..OpCount::ZERO
                },
            ),
        ];
        check(&rows);
    }

    #[test]
    fn sine_and_cosine_squared_with_one_coefficient_are_one() {
        let rows: [Row; 3] = [
            (
                "3a·sin²b + 3a·cos²b + c is 3a + c",
                |[a, b, c, _]| {
                    let (s, co) = b.sin_cos();
                    vec![a * s * s * 3.0 + a * co * co * 3.0 + c]
                },
                am(1, 1),
            ),
            (
                "2sin²b + 2cos²b + a is a + 2",
                |[a, b, ..]| {
                    let (s, co) = b.sin_cos();
                    vec![s * s * 2.0 + co * co * 2.0 + a]
                },
                am(1, 0),
            ),
            (
                "2sin²b + 3cos²b + a is not",
                |[a, b, ..]| {
                    let (s, co) = b.sin_cos();
                    vec![s * s * 2.0 + co * co * 3.0 + a]
                },
                OpCount {
                    add: 2,
                    mul: 4,
                    trig: 1,
                    ..OpCount::ZERO
                },
            ),
        ];
        check(&rows);
    }
}
