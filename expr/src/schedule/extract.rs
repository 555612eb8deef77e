//! Extraction: the largest set of terms (factors) a needed sum (product)
//! shares with another, up to one scale factor, becomes a node of its own
//! and is offered to [`reuse`](super::reuse).

use rustc_hash::FxHashMap;

use crate::node::{Id, Node};
use crate::num::Num;

use super::lower::Lowering;
use super::reuse::Candidate;

/// At most this many sums (products) containing one term (factor) are
/// compared when looking for shared partial sums (products).
pub(super) const MAX_POSTINGS: usize = 64;
/// Terms of two sums share a common scale λ when their coefficients agree to
/// this relative tolerance (ratios computed along different float paths, as
/// coarse as `ratio_key`'s 11 significant digits allow).
pub(super) const SCALE_TOLERANCE: f64 = 1e-12;

/// A scale factor rounded to about 11 significant digits, so that ratios
/// computed along different float paths compare equal.
pub(super) fn ratio_key(r: f64) -> u64 {
    r.to_bits() & !0xffff
}

impl Lowering<'_> {
    /// For each needed sum, the largest set of terms it shares (up to one
    /// scale factor) with another needed sum becomes a sum node of its own,
    /// offered to the reuse pass: flattening `n₃ + …` into `n₂` copied
    /// those terms, and this recovers the shared partial sum.
    pub(super) fn extract_common_sums(&mut self, needed: &[Id]) {
        let sums: Vec<Id> = needed
            .iter()
            .copied()
            .filter(|&id| !self.g.is_constant(id) && matches!(self.g.node(id), Node::Add(..)))
            .collect();
        let mut postings: FxHashMap<Id, Vec<(Id, Num)>> = FxHashMap::default();
        for &s in &sums {
            for &(k, t) in &self.split_sum(s).1 {
                postings.entry(t).or_default().push((s, k));
            }
        }
        for &s in &sums {
            let split = self.split_sum(s);
            let parts = &split.1;
            if parts.len() < 3 {
                continue;
            }
            let mut overlap: FxHashMap<(Id, u64), usize> = FxHashMap::default();
            for &(k, t) in parts {
                let Some(list) = postings.get(&t) else {
                    continue;
                };
                for &(other, ko) in list.iter().take(MAX_POSTINGS) {
                    if other != s {
                        *overlap
                            .entry((other, ratio_key(ko.to_f64() / k.to_f64())))
                            .or_default() += 1;
                    }
                }
            }
            let best = overlap
                .into_iter()
                .filter(|&(_, n)| n >= 2 && n < parts.len())
                .max_by(|a, b| {
                    a.1.cmp(&b.1)
                        .then(b.0.0.cmp(&a.0.0))
                        .then(b.0.1.cmp(&a.0.1))
                });
            let Some(((other, _), _)) = best else {
                continue;
            };
            let other_split = self.split_sum(other);
            let other_parts = &other_split.1;
            let theirs: FxHashMap<Id, Num> = other_parts.iter().map(|p| (p.1, p.0)).collect();
            let first = parts
                .iter()
                .find_map(|&(k, t)| theirs.get(&t).map(|&ko| ko.to_f64() / k.to_f64()));
            let Some(lambda) = first else { continue };
            let common: Vec<(Id, Num)> = parts
                .iter()
                .filter(|&&(k, t)| {
                    theirs.get(&t).is_some_and(|&ko| {
                        (ko.to_f64() - lambda * k.to_f64()).abs()
                            <= SCALE_TOLERANCE * ko.to_f64().abs()
                    })
                })
                .map(|&(k, t)| (t, k))
                .collect();
            if common.len() < 2 || common.len() >= other_parts.len() {
                continue;
            }
            let mut i = self.g.sum(Num::ZERO, &common);
            if self.g.leading_sign_negative(i) {
                i = self.g.neg(i);
            }
            if matches!(self.g.node(i), Node::Add(..)) {
                self.offer_sum(i);
            }
        }
    }
    /// Makes `i` a candidate for reuse.
    pub(super) fn offer_sum(&mut self, i: Id) {
        let split = self.split_sum(i);
        let parts = &split.1;
        if parts.len() < 2 {
            return;
        }
        let list = self.sums_by_first.entry(parts[0].1).or_default();
        Candidate::offer(list, Candidate::sum(i, &split));
    }
    /// The products' counterpart of [`Lowering::extract_common_sums`]:
    /// shared sets of factors (same exponents) become a product node.
    pub(super) fn extract_common_products(&mut self, needed: &[Id]) {
        let products: Vec<Id> = needed
            .iter()
            .copied()
            .filter(|&id| !self.g.is_constant(id) && matches!(self.g.node(id), Node::Mul(..)))
            .collect();
        let mut postings: FxHashMap<(Id, i32), Vec<Id>> = FxHashMap::default();
        for &p in &products {
            for &f in &self.split_product(p).1 {
                postings.entry(f).or_default().push(p);
            }
        }
        for &p in &products {
            let split = self.split_product(p);
            let fs = &split.1;
            if fs.len() < 3 {
                continue;
            }
            let mut overlap: FxHashMap<Id, usize> = FxHashMap::default();
            for f in fs {
                for &other in postings.get(f).into_iter().flatten().take(MAX_POSTINGS) {
                    if other != p {
                        *overlap.entry(other).or_default() += 1;
                    }
                }
            }
            let best = overlap
                .into_iter()
                .filter(|&(_, n)| n >= 2 && n < fs.len())
                .max_by(|a, b| a.1.cmp(&b.1).then(b.0.cmp(&a.0)));
            let Some((other, _)) = best else { continue };
            let other_split = self.split_product(other);
            let other_fs = &other_split.1;
            let common: Vec<(Id, i32)> = fs
                .iter()
                .copied()
                .filter(|f| other_fs.contains(f))
                .collect();
            if common.len() < 2 || common.len() >= other_fs.len() {
                continue;
            }
            let i = self.g.product(Num::ONE, &common);
            if matches!(self.g.node(i), Node::Mul(..)) {
                let split = self.split_product(i);
                let ifs = &split.1;
                let list = self.products_by_first.entry(ifs[0].0).or_default();
                Candidate::offer(list, Candidate::product(i, &split));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::table::{Row, am, check};

    #[test]
    fn shared_partial_sums_and_products_are_computed_once() {
        let rows: [Row; 3] = [
            // (a + b + c) once: 2 additions, then one each.
            (
                "a+b+c+d and a+b+c+2d",
                |[a, b, c, d]| vec![a + b + c + d, a + b + c + d * 2.0],
                am(4, 1),
            ),
            // (a·b·c) once: 2 multiplications, then one each.
            (
                "abcd and abc·(d+1)",
                |[a, b, c, d]| vec![a * b * c * d, a * b * c * (d + 1.0)],
                am(1, 4),
            ),
            // Up to a common scale: 2(a + b + c) + d reads a + b + c.
            (
                "a+b+c+d and 2a+2b+2c+3d",
                |[a, b, c, d]| vec![a + b + c + d, a * 2.0 + b * 2.0 + c * 2.0 + d * 3.0],
                am(4, 2),
            ),
        ];
        check(&rows);
    }
}
