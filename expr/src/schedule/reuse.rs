//! Reuse: a sum (product) whose terms (factors) include all those of another
//! needed, smaller sum (product, or a power of one) reads that one
//! (`p₂ = p₁ + R·d`).

use std::cmp::Ordering;

use rustc_hash::FxHashMap;

use std::rc::Rc;

use crate::node::{Id, Node};
use crate::num::Num;

use super::fold::{SplitProduct, SplitSum, snap_unit};
use super::lower::{Lowering, degree};

/// At most this many candidates are tried per term when looking for reuse.
pub(super) const MAX_CANDIDATES: usize = 32;
/// A needed sum is reused inside a bigger one only when every coefficient
/// matches to this relative tolerance: a few ulps, so that the reuse never
/// changes a value by more than rounding.
pub(super) const REUSE_TOLERANCE: f64 = 1e-15;

/// A needed sum (product) that a bigger one may read.
#[derive(Clone, Debug)]
pub(super) struct Candidate<S> {
    /// Its number of terms (its total degree).
    pub(super) size: usize,
    /// Its node.
    pub(super) id: Id,
    /// Its terms (factors) as a 64-bit set ([`signature`]).
    pub(super) signature: u64,
    /// Its terms (factors).
    pub(super) split: S,
}

impl Candidate<SplitSum> {
    /// The needed sum `id` with its terms.
    pub(super) fn sum(id: Id, split: &SplitSum) -> Self {
        Candidate {
            size: split.1.len(),
            id,
            signature: signature(split.1.iter().map(|p| p.1)),
            split: Rc::clone(split),
        }
    }
}

impl Candidate<SplitProduct> {
    /// The needed product `id` with its factors.
    pub(super) fn product(id: Id, split: &SplitProduct) -> Self {
        Candidate {
            size: degree(&split.1),
            id,
            signature: signature(split.1.iter().map(|f| f.0)),
            split: Rc::clone(split),
        }
    }
}

impl<S> Candidate<S> {
    /// Adds `candidate` to `list` (kept largest first) unless its node is there.
    pub(super) fn offer(list: &mut Vec<Self>, candidate: Self) {
        if !list.iter().any(|e| e.id == candidate.id) {
            list.push(candidate);
            list.sort_by(Candidate::largest_first);
        }
    }

    /// The order the passes try candidates in: largest first, then by node.
    pub(super) fn largest_first(a: &Self, b: &Self) -> Ordering {
        b.size.cmp(&a.size).then(a.id.cmp(&b.id))
    }
}

/// A set of nodes as the bits `id mod 64`: a candidate with a bit that the
/// terms at hand lack cannot be among them, decided without a lookup per
/// term (most candidates fail so).
pub(super) fn signature(ids: impl Iterator<Item = Id>) -> u64 {
    ids.fold(0, |s, id| s | 1 << (id.index() % 64))
}

impl Lowering<'_> {
    /// Replaces groups of terms that form another needed sum by that sum.
    pub(super) fn reuse_sums(
        &self,
        id: Id,
        mut c: f64,
        parts: &[(Num, Id)],
    ) -> (f64, Vec<(Num, Id)>) {
        let mut left: FxHashMap<Id, Num> = parts.iter().map(|p| (p.1, p.0)).collect();
        // Terms only leave `left`, so this stays a superset of its signature.
        let present = signature(parts.iter().map(|p| p.1));
        let mut out = Vec::with_capacity(parts.len());
        for &(k, t) in parts {
            if !left.contains_key(&t) {
                continue;
            }
            let candidates = self.sums_by_first.get(&t).map_or(&[][..], Vec::as_slice);
            let mut matched: Option<(Id, Num, &SplitSum)> = None;
            for candidate in candidates
                .iter()
                .filter(|c| c.size <= left.len() && c.size < parts.len() && c.id != id)
                .take(MAX_CANDIDATES)
            {
                if candidate.signature & !present != 0 {
                    continue;
                }
                let (cd, dparts) = (candidate.split.0, &candidate.split.1);
                let Some(lambda) = dparts[0].0.recip().map(|r| snap_unit(k * r)) else {
                    continue;
                };
                let fits = dparts.iter().all(|&(kd, u)| {
                    left.get(&u)
                        .is_some_and(|&ku| ku.approx_eq(kd * lambda, REUSE_TOLERANCE))
                });
                let const_fits =
                    cd == 0.0 || (c - lambda.to_f64() * cd).abs() <= REUSE_TOLERANCE * c.abs();
                if fits && const_fits && candidate.size >= 2 {
                    matched = Some((candidate.id, lambda, &candidate.split));
                    break;
                }
            }
            match matched {
                Some((d, lambda, split)) => {
                    for (_, u) in &split.1 {
                        left.remove(u);
                    }
                    if split.0 != 0.0 {
                        c = 0.0;
                    }
                    out.push((lambda, d));
                }
                None => {
                    left.remove(&t);
                    out.push((k, t));
                }
            }
        }
        (c, out)
    }
    /// Replaces groups of terms that are one factor times the terms of
    /// another needed sum by that product: `c₁c₂c₃ − c₁s₂s₃` reads
    /// `c₁·(c₂c₃ − s₂s₃)` when `c₂c₃ − s₂s₃` (the cosine of `q₂ + q₃`) is
    /// computed anyway, one multiplication for the group's products and sum.
    pub(super) fn reuse_cofactors(&mut self, id: Id, parts: Vec<(Num, Id)>) -> Vec<(Num, Id)> {
        if parts.len() < 2 {
            return parts;
        }
        let factors: Vec<Option<SplitProduct>> = parts
            .iter()
            .map(|&(_, t)| {
                (!self.g.is_constant(t) && matches!(self.g.node(t), Node::Mul(..)))
                    .then(|| self.split_product(t))
            })
            .collect();
        let mut occurrences: FxHashMap<Id, usize> = FxHashMap::default();
        for split in factors.iter().flatten() {
            for &(f, e) in &split.1 {
                if e >= 1 {
                    *occurrences.entry(f).or_default() += 1;
                }
            }
        }
        let mut shared: Vec<Id> = occurrences
            .into_iter()
            .filter(|&(_, n)| n >= 2)
            .map(|(f, _)| f)
            .collect();
        shared.sort_unstable();
        let mut used = vec![false; parts.len()];
        let mut read: Vec<(Num, Id)> = Vec::new();
        for f in shared {
            // The unused terms divisible by f: quotient → (coefficient, index).
            let mut left: FxHashMap<Id, (Num, usize)> = FxHashMap::default();
            let mut quotients: Vec<Id> = Vec::new();
            for (i, split) in factors.iter().enumerate() {
                let Some(split) = split.as_ref().filter(|_| !used[i]) else {
                    continue;
                };
                if !split.1.iter().any(|&(g, e)| g == f && e >= 1) {
                    continue;
                }
                let rest: Vec<(Id, i32)> = split
                    .1
                    .iter()
                    .map(|&(g, e)| (g, if g == f { e - 1 } else { e }))
                    .filter(|p| p.1 != 0)
                    .collect();
                let q = self.g.product(Num::ONE, &rest);
                left.insert(q, (parts[i].0, i));
                quotients.push(q);
            }
            for q in quotients {
                let Some(&(k, _)) = left.get(&q) else {
                    continue;
                };
                let candidates = self.sums_by_first.get(&q).map_or(&[][..], Vec::as_slice);
                let matched = candidates
                    .iter()
                    .filter(|c| c.size >= 2 && c.size <= left.len() && c.id != id)
                    .take(MAX_CANDIDATES)
                    .find_map(|candidate| {
                        let (cd, dparts) = (candidate.split.0, &candidate.split.1);
                        let lambda = snap_unit(k * dparts[0].0.recip()?);
                        let fits = cd == 0.0
                            && dparts.iter().all(|&(kd, u)| {
                                left.get(&u).is_some_and(|&(ku, _)| {
                                    ku.approx_eq(kd * lambda, REUSE_TOLERANCE)
                                })
                            });
                        fits.then(|| (candidate.id, lambda, Rc::clone(&candidate.split)))
                    });
                if let Some((d, lambda, split)) = matched {
                    for (_, u) in &split.1 {
                        if let Some((_, i)) = left.remove(u) {
                            used[i] = true;
                        }
                    }
                    read.push((lambda, self.g.product(Num::ONE, &[(f, 1), (d, 1)])));
                }
            }
        }
        if read.is_empty() {
            return parts;
        }
        let mut out: Vec<(Num, Id)> = parts
            .into_iter()
            .zip(used)
            .filter(|(_, u)| !u)
            .map(|(p, _)| p)
            .collect();
        out.extend(read);
        out
    }
    /// Replaces factors that form (a power of) another needed, smaller
    /// product by it: `x²y²` reads `(xy)²`, `x²·y·z` reads `(xy)·(xz)`.
    pub(super) fn reuse_products(
        &self,
        id: Id,
        mut c: Num,
        fs: &[(Id, i32)],
    ) -> (Num, Vec<(Id, i32)>) {
        let mut left: FxHashMap<Id, i32> = fs.iter().copied().collect();
        // Factors only leave `left`, so this stays a superset of its signature.
        let present = signature(fs.iter().map(|f| f.0));
        let mut out = Vec::with_capacity(fs.len());
        for &(f, _) in fs {
            while let Some(&e) = left.get(&f) {
                let left_degree: usize = left.values().map(|e| e.unsigned_abs() as usize).sum();
                let candidates = self
                    .products_by_first
                    .get(&f)
                    .map_or(&[][..], Vec::as_slice);
                let mut matched: Option<(Id, &SplitProduct, i32)> = None;
                for candidate in candidates
                    .iter()
                    .filter(|c| c.size <= left_degree && c.id != id)
                    .take(MAX_CANDIDATES)
                {
                    if candidate.signature & !present != 0 {
                        continue;
                    }
                    let dfs = &candidate.split.1;
                    let power = dfs
                        .iter()
                        .map(|(u, eu)| {
                            left.get(u)
                                .filter(|el| el.signum() == eu.signum())
                                .map_or(0, |el| el / eu)
                        })
                        .min()
                        .unwrap_or(0);
                    // The same factors with another coefficient (`−a·b`
                    // and `a·b`): the later node reads the earlier one, so
                    // that two such never read each other.
                    let smaller = degree(dfs) < degree(fs)
                        || (degree(dfs) == degree(fs) && candidate.id < id);
                    if power >= 1 && smaller {
                        matched = Some((candidate.id, &candidate.split, power));
                        break;
                    }
                }
                let Some((d, split, power)) = matched else {
                    left.remove(&f);
                    out.push((f, e));
                    break;
                };
                for &(u, eu) in &split.1 {
                    let el = left.get_mut(&u).map_or(0, |el| {
                        *el -= eu * power;
                        *el
                    });
                    if el == 0 {
                        left.remove(&u);
                    }
                }
                c = c * split
                    .0
                    .recip()
                    .and_then(|r| r.powi(power))
                    .unwrap_or(Num::ONE);
                out.push((d, power));
            }
        }
        (c, out)
    }
}

#[cfg(test)]
mod tests {
    use super::super::table::{Row, am, check};

    #[test]
    fn terms_sharing_a_factor_read_a_needed_sum_of_the_rest() {
        let rows: [Row; 2] = [
            // b·c + d, then a·(b·c + d): 2 multiplications, 1 addition
            // (not a·b·c + a·d: 3 and 2).
            (
                "bc+d and abc+ad",
                |[a, b, c, d]| vec![b * c + d, a * b * c + a * d],
                am(1, 2),
            ),
            // Up to a scale and beside another term: 3a·(b − c) + d.
            (
                "b−c and 3ab−3ac+d",
                |[a, b, c, d]| vec![b - c, a * b * 3.0 - a * c * 3.0 + d],
                am(2, 2),
            ),
        ];
        check(&rows);
    }

    #[test]
    fn a_node_containing_a_needed_one_reads_it() {
        let rows: [Row; 4] = [
            (
                "a+b+c and a+b+c+d",
                |[a, b, c, d]| vec![a + b + c, a + b + c + d],
                am(3, 0),
            ),
            (
                "a+b and 2a+2b+c",
                |[a, b, c, _]| vec![a + b, a * 2.0 + b * 2.0 + c],
                am(2, 1),
            ),
            (
                "ab and a²b² = (ab)²",
                |[a, b, ..]| vec![a * b, a * a * b * b],
                am(0, 2),
            ),
            // The same factors, another coefficient: 0.5·(a·b).
            (
                "ab + c and 0.5ab",
                |[a, b, c, _]| vec![a * b + c, a * b * 0.5],
                am(1, 2),
            ),
        ];
        check(&rows);
    }
}
