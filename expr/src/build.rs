//! Canonical construction of sums, products, powers and the other
//! elementary functions: constant folding, flattening, like terms, x·x = x².
//!
//! Products of sums are never expanded here: expansion roughly doubles the
//! operation count of the emitted code (DESIGN.md), and the shared factor
//! stays one node.

use std::ops::{Add, Mul, Neg};

use crate::graph::Graph;
use crate::node::{Id, Node};
use crate::num::Num;

impl Graph {
    /// `Σ kᵢ·xᵢ + c` in canonical form (one sort of all terms: linear in the
    /// number of terms up to the sort, so long sums are cheap).
    pub fn sum(&mut self, c: Num, parts: &[(Id, Num)]) -> Id {
        let mut constant = c;
        let mut terms: Vec<(Id, Num)> = Vec::with_capacity(parts.len() + 2);
        let mut work: Vec<(Id, Num)> = parts.to_vec();
        while let Some((x, k)) = work.pop() {
            if k.is_zero() {
                continue;
            }
            match self.node(x).clone() {
                Node::Undefined => return self.undefined(),
                Node::Num(n) => constant = constant.add(n.mul(k)),
                // ±(a + b) flattens; c·(a + b) stays one term (one
                // multiplication, and the inner sum stays shared).
                Node::Add(c0, ts) if k.is_unit() => {
                    constant = constant.add(c0.mul(k));
                    terms.extend(ts.iter().map(|&(t, kt)| (t, kt.mul(k))));
                }
                Node::Add(..) if self.leading_sign_negative(x) => {
                    let n = self.neg(x);
                    terms.push((n, k.neg()));
                }
                Node::Mul(m, fs) if !m.is_one() => {
                    let unit = self.intern(Node::Mul(Num::ONE, fs));
                    work.push((self.unit_product(unit), m.mul(k)));
                }
                _ => terms.push((x, k)),
            }
        }
        terms.sort_unstable_by_key(|t| t.0);
        let mut merged: Vec<(Id, Num)> = Vec::with_capacity(terms.len());
        for (t, k) in terms {
            match merged.last_mut() {
                Some(last) if last.0 == t => last.1 = cancel(last.1, k),
                _ => merged.push((t, k)),
            }
        }
        merged.retain(|t| !t.1.is_zero());
        match merged.as_slice() {
            [] => self.num(constant),
            [(t, k)] if constant.is_zero() => self.scale(*t, *k),
            _ => self.intern(Node::Add(constant, merged.into_boxed_slice())),
        }
    }

    /// A `Mul(1, [(x, 1)])` is just `x`.
    fn unit_product(&mut self, id: Id) -> Id {
        match self.node(id) {
            Node::Mul(_, fs) if fs.len() == 1 && fs[0].1 == 1 => fs[0].0,
            _ => id,
        }
    }

    /// `k · x` for a term `x` that is not itself a constant or a sum.
    fn scale(&mut self, x: Id, k: Num) -> Id {
        if k.is_one() {
            return x;
        }
        match self.node(x).clone() {
            Node::Mul(m, fs) => self.intern(Node::Mul(m.mul(k), fs)),
            _ => self.intern(Node::Mul(k, Box::new([(x, 1)]))),
        }
    }

    /// `a + b`.
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        self.sum(Num::ZERO, &[(a, Num::ONE), (b, Num::ONE)])
    }

    /// `a − b`.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        self.sum(Num::ZERO, &[(a, Num::ONE), (b, Num::MINUS_ONE)])
    }

    /// `−a` (free: it becomes a coefficient).
    pub fn neg(&mut self, a: Id) -> Id {
        self.sum(Num::ZERO, &[(a, Num::MINUS_ONE)])
    }

    /// `k · a` for a numeric `k`.
    pub fn mul_num(&mut self, a: Id, k: Num) -> Id {
        self.sum(Num::ZERO, &[(a, k)])
    }

    /// `c · Π xᵢ^eᵢ` in canonical form.
    pub fn product(&mut self, c: Num, parts: &[(Id, i32)]) -> Id {
        let mut coef = c;
        let mut factors: Vec<(Id, i32)> = Vec::with_capacity(parts.len() + 2);
        let mut work: Vec<(Id, i32)> = parts.to_vec();
        while let Some((x, e)) = work.pop() {
            if e == 0 {
                continue;
            }
            match self.node(x).clone() {
                Node::Undefined => return self.undefined(),
                Node::Num(n) => match n.powi(e) {
                    Some(p) => coef = coef.mul(p),
                    None => return self.undefined(),
                },
                Node::Mul(m, fs) => {
                    match m.powi(e) {
                        Some(p) => coef = coef.mul(p),
                        None => return self.undefined(),
                    }
                    work.extend(fs.iter().map(|&(f, ef)| (f, ef.saturating_mul(e))));
                }
                _ => factors.push((x, e)),
            }
        }
        if coef.is_zero() {
            return self.num(Num::ZERO);
        }
        factors.sort_unstable_by_key(|f| f.0);
        let mut merged: Vec<(Id, i32)> = Vec::with_capacity(factors.len());
        for (f, e) in factors {
            match merged.last_mut() {
                Some(last) if last.0 == f => last.1 = last.1.saturating_add(e),
                _ => merged.push((f, e)),
            }
        }
        merged.retain(|f| f.1 != 0);
        // (−a − b)·x = −(a + b)·x: a sum factor keeps a positive leading
        // sign, so a product and its negation share their factors.
        if merged
            .iter()
            .any(|&(f, _)| matches!(self.node(f), Node::Add(..)) && self.leading_sign_negative(f))
        {
            for (f, e) in merged.iter_mut() {
                if matches!(self.node(*f), Node::Add(..)) && self.leading_sign_negative(*f) {
                    *f = self.neg(*f);
                    if *e % 2 != 0 {
                        coef = coef.neg();
                    }
                }
            }
            return self.product(coef, &merged);
        }
        // √y · √y = y: pull whole powers out of square roots.
        if let Some(i) = merged
            .iter()
            .position(|&(f, e)| e.abs() >= 2 && matches!(self.node(f), Node::Sqrt(_)))
        {
            let (f, e) = merged[i];
            let Node::Sqrt(y) = *self.node(f) else {
                unreachable!()
            };
            merged[i].1 = e.rem_euclid(2);
            merged.push((y, e.div_euclid(2)));
            return self.product(coef, &merged);
        }
        match merged.as_slice() {
            [] => self.num(coef),
            [(x, 1)] if coef.is_one() => *x,
            [(x, 1)] if coef.is_unit() && matches!(self.node(*x), Node::Add(..)) => {
                self.mul_num(*x, coef)
            }
            _ => self.intern(Node::Mul(coef, merged.into_boxed_slice())),
        }
    }

    /// `a · b`.
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        if let Some(n) = self.as_num(a) {
            return self.mul_num(b, n);
        }
        if let Some(n) = self.as_num(b) {
            return self.mul_num(a, n);
        }
        self.product(Num::ONE, &[(a, 1), (b, 1)])
    }

    /// `a / b`; dividing by an exact zero gives `Undefined`.
    pub fn div(&mut self, a: Id, b: Id) -> Id {
        if let Some(n) = self.as_num(b) {
            return match n.recip() {
                Some(r) => self.mul_num(a, r),
                None => self.undefined(),
            };
        }
        self.product(Num::ONE, &[(a, 1), (b, -1)])
    }

    /// `aⁿ`.
    pub fn powi(&mut self, a: Id, n: i32) -> Id {
        self.product(Num::ONE, &[(a, n)])
    }

    /// `√a`: exact for rational squares (and `√(s²·r) = s·√r` for small
    /// square factors), `Undefined` for a negative constant.
    pub fn sqrt(&mut self, a: Id) -> Id {
        match self.node(a).clone() {
            Node::Undefined => self.undefined(),
            Node::Num(n) if n.is_negative() => self.undefined(),
            Node::Num(n) => {
                if let Some(r) = n.exact_sqrt() {
                    return self.num(r);
                }
                match n {
                    Num::Rat(p, q) => {
                        // √(p/q) = √(p·q)/q, then take square factors out.
                        let Some(mut m) = p.checked_mul(q) else {
                            return self.num(Num::Float(n.to_f64().sqrt()));
                        };
                        let mut outside: i64 = 1;
                        let mut s: i64 = 2;
                        while s <= 1000 && s * s <= m {
                            while m % (s * s) == 0 {
                                m /= s * s;
                                outside *= s;
                            }
                            s += 1;
                        }
                        let k = Num::Rat(outside, 1).mul(Num::Rat(1, q));
                        if m == 1 {
                            return self.num(k);
                        }
                        let radicand = self.num(Num::int(m));
                        let root = self.intern(Node::Sqrt(radicand));
                        self.product(k, &[(root, 1)])
                    }
                    Num::Float(v) => self.num(Num::Float(v.sqrt())),
                }
            }
            // √(x²) stays √(x²): it is |x|, which the pow rules simplify.
            _ => self.intern(Node::Sqrt(a)),
        }
    }

    /// `|a|`.
    pub fn abs(&mut self, a: Id) -> Id {
        match self.node(a).clone() {
            Node::Undefined => self.undefined(),
            Node::Num(n) => self.num(n.abs()),
            Node::Abs(_) | Node::Pi => a,
            _ if self.leading_sign_negative(a) => {
                let m = self.neg(a);
                self.abs(m)
            }
            _ => self.intern(Node::Abs(a)),
        }
    }

    /// `atan2(y, x)`; folds constants.
    pub fn atan2(&mut self, y: Id, x: Id) -> Id {
        if self.info(y).undefined || self.info(x).undefined {
            return self.undefined();
        }
        if let (Some(ny), Some(nx)) = (self.as_num(y), self.as_num(x)) {
            if ny.is_zero() && !nx.is_negative() {
                return self.num(Num::ZERO);
            }
            return self.num(Num::Float(ny.to_f64().atan2(nx.to_f64())));
        }
        self.intern(Node::Atan2(y, x))
    }

    /// `true` when the canonical form of `a` carries a leading minus sign
    /// (a negative constant, product coefficient, or first sum coefficient),
    /// so that odd/even functions can take it out deterministically.
    pub fn leading_sign_negative(&self, a: Id) -> bool {
        match self.node(a) {
            Node::Num(n) => n.is_negative(),
            Node::Mul(c, _) => c.is_negative(),
            Node::Add(c, ts) => match ts.first() {
                Some((_, k)) => k.is_negative(),
                None => c.is_negative(),
            },
            _ => false,
        }
    }
}

/// `a + b` for like-term coefficients; a float sum that cancels to within
/// rounding error (a few ulp of the operands) is an exact zero, so that
/// `0.0203·x − 0.0203·x` computed along two paths leaves no dead term.
fn cancel(a: Num, b: Num) -> Num {
    let s = a.add(b);
    if !s.is_exact()
        && s.to_f64().abs() <= 4.0 * f64::EPSILON * a.to_f64().abs().max(b.to_f64().abs())
    {
        Num::ZERO
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn graph() -> (Graph, Id, Id) {
        let mut g = Graph::new();
        let x = g.sym("x");
        let y = g.sym("y");
        (g, x, y)
    }

    #[test]
    fn like_terms_and_powers_combine() {
        let (mut g, x, y) = graph();
        let two_x = g.mul_num(x, Num::int(2));
        let three_x = g.mul_num(x, Num::int(3));
        let five_x = g.mul_num(x, Num::int(5));
        assert_eq!(g.add(two_x, three_x), five_x);
        let xx = g.mul(x, x);
        assert_eq!(xx, g.powi(x, 2));
        let xy = g.mul(x, y);
        assert_eq!(xy, g.mul(y, x));
        let zero = g.num(Num::ZERO);
        assert_eq!(g.sub(xy, xy), zero);
        assert_eq!(g.mul(xy, zero), zero);
        let one = g.num(Num::ONE);
        assert_eq!(g.mul(xy, one), xy);
        assert_eq!(g.add(xy, zero), xy);
        assert_eq!(g.div(xy, y), x);
    }

    #[test]
    fn negation_is_a_coefficient_and_a_scaled_sum_stays_one_term() {
        let (mut g, x, y) = graph();
        let s = g.add(x, y);
        let m = g.neg(s);
        let Node::Add(_, ts) = g.node(m).clone() else {
            panic!("−(x+y) must be a sum")
        };
        assert!(ts.iter().all(|t| t.1 == Num::MINUS_ONE));
        // 2·(x + y) is one product of the shared sum, also when built as
        // −2·(−x − y), and halving it gives back the sum itself.
        let two_s = g.mul_num(s, Num::int(2));
        assert_eq!(g.node(two_s), &Node::Mul(Num::int(2), Box::new([(s, 1)])));
        assert_eq!(g.mul_num(m, Num::int(-2)), two_s);
        assert_eq!(g.mul_num(two_s, Num::Rat(1, 2)), s);
        let z = g.sym("z");
        let sum = g.add(two_s, z);
        assert_eq!(
            g.node(sum),
            &Node::Add(Num::ZERO, Box::new([(s, Num::int(2)), (z, Num::ONE)]))
        );
        let xy = g.mul(x, y);
        let n = g.neg(xy);
        assert!(matches!(g.node(n), Node::Mul(c, _) if *c == Num::MINUS_ONE));
        assert_eq!(g.neg(n), xy);
    }

    #[test]
    fn exact_square_roots() {
        let mut g = Graph::new();
        let two = g.num(Num::int(2));
        let r2 = g.sqrt(two);
        assert_eq!(g.mul(r2, r2), two);
        let eight = g.num(Num::int(8));
        let r8 = g.sqrt(eight);
        assert_eq!(r8, g.mul_num(r2, Num::int(2)));
        let nine_quarters = g.num(Num::Rat(9, 4));
        let r = g.sqrt(nine_quarters);
        assert_eq!(g.as_num(r), Some(Num::Rat(3, 2)));
        let minus = g.num(Num::int(-1));
        let u = g.sqrt(minus);
        assert!(g.info(u).undefined);
    }

    #[test]
    fn division_by_exact_zero_is_undefined_and_absorbing() {
        let (mut g, x, y) = graph();
        let zero = g.num(Num::ZERO);
        let u = g.div(x, zero);
        assert!(matches!(g.node(u), Node::Undefined));
        let v = g.add(u, y);
        assert!(g.info(v).undefined);
    }
}
