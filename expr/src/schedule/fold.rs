//! Constant folding: symbol-free subtrees (`√2/2`, `π/3`, `0.3·0.5`) become
//! `f64` constants merged into the coefficient of their term, and a float
//! scale within rounding of ±1 is ±1.

use crate::node::{Id, Node};
use crate::num::Num;

use super::lower::Lowering;

/// A float scale within this relative distance of ±1 is ±1: the float
/// products that build it (a few roundings of 2⁻⁵³ each) cannot tell more.
pub(super) const UNIT_TOLERANCE: f64 = 1e-14;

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
    pub(super) fn split_sum(&mut self, id: Id) -> (f64, Vec<(Num, Id)>) {
        if let Some(s) = self.split_sums.get(&id) {
            return s.clone();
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
        self.split_sums.insert(id, (constant, merged.clone()));
        (constant, merged)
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
    pub(super) fn split_product(&mut self, id: Id) -> (Num, Vec<(Id, i32)>) {
        if let Some(s) = self.split_products.get(&id) {
            return s.clone();
        }
        let Node::Mul(c, fs) = self.g.node(id).clone() else {
            unreachable!()
        };
        let (scale, rest) = self.split_factors(&fs);
        let s = (c * Self::num(scale), rest);
        self.split_products.insert(id, s.clone());
        s
    }
}
