//! Reuse: a sum (product) whose terms (factors) include all those of another
//! needed, smaller sum (product, or a power of one) reads that one
//! (`p₂ = p₁ + R·d`).

use rustc_hash::FxHashMap;

use crate::node::Id;
use crate::num::Num;

use super::fold::snap_unit;
use super::lower::{Lowering, degree};

/// At most this many candidates are tried per term when looking for reuse.
pub(super) const MAX_CANDIDATES: usize = 32;
/// A needed sum is reused inside a bigger one only when every coefficient
/// matches to this relative tolerance: a few ulps, so that the reuse never
/// changes a value by more than rounding.
pub(super) const REUSE_TOLERANCE: f64 = 1e-15;

impl Lowering<'_> {
    /// Replaces groups of terms that form another needed sum by that sum.
    pub(super) fn reuse_sums(
        &mut self,
        id: Id,
        mut c: f64,
        parts: Vec<(Num, Id)>,
    ) -> (f64, Vec<(Num, Id)>) {
        let mut left: FxHashMap<Id, Num> = parts.iter().map(|p| (p.1, p.0)).collect();
        let mut out = Vec::with_capacity(parts.len());
        for &(k, t) in &parts {
            if !left.contains_key(&t) {
                continue;
            }
            let candidates = self.sums_by_first.get(&t).cloned().unwrap_or_default();
            let mut matched = None;
            for &(size, d) in candidates
                .iter()
                .filter(|c| c.0 <= left.len() && c.0 < parts.len() && c.1 != id)
                .take(MAX_CANDIDATES)
            {
                let (cd, dparts) = self.split_sum(d);
                let Some(lambda) = dparts[0].0.recip().map(|r| snap_unit(k * r)) else {
                    continue;
                };
                let fits = dparts.iter().all(|&(kd, u)| {
                    left.get(&u)
                        .is_some_and(|&ku| ku.approx_eq(kd * lambda, REUSE_TOLERANCE))
                });
                let const_fits =
                    cd == 0.0 || (c - lambda.to_f64() * cd).abs() <= REUSE_TOLERANCE * c.abs();
                if fits && const_fits && size >= 2 {
                    matched = Some((d, lambda, cd, dparts));
                    break;
                }
            }
            match matched {
                Some((d, lambda, cd, dparts)) => {
                    for (_, u) in dparts {
                        left.remove(&u);
                    }
                    if cd != 0.0 {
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
    /// Replaces factors that form (a power of) another needed, smaller
    /// product by it: `x²y²` reads `(xy)²`, `x²·y·z` reads `(xy)·(xz)`.
    pub(super) fn reuse_products(
        &mut self,
        id: Id,
        mut c: Num,
        fs: Vec<(Id, i32)>,
    ) -> (Num, Vec<(Id, i32)>) {
        let mut left: FxHashMap<Id, i32> = fs.iter().copied().collect();
        let mut out = Vec::with_capacity(fs.len());
        for &(f, _) in &fs {
            while let Some(&e) = left.get(&f) {
                let left_degree: usize = left.values().map(|e| e.unsigned_abs() as usize).sum();
                let candidates = self.products_by_first.get(&f).cloned().unwrap_or_default();
                let mut matched = None;
                for &(_, d) in candidates
                    .iter()
                    .filter(|c| c.0 <= left_degree && c.1 != id)
                    .take(MAX_CANDIDATES)
                {
                    let (cd, dfs) = self.split_product(d);
                    let power = dfs
                        .iter()
                        .map(|(u, eu)| {
                            left.get(u)
                                .filter(|el| el.signum() == eu.signum())
                                .map_or(0, |el| el / eu)
                        })
                        .min()
                        .unwrap_or(0);
                    if power >= 1 && degree(&dfs) < degree(&fs) {
                        matched = Some((d, cd, dfs, power));
                        break;
                    }
                }
                let Some((d, cd, dfs, power)) = matched else {
                    left.remove(&f);
                    out.push((f, e));
                    break;
                };
                for (u, eu) in dfs {
                    let el = left.get_mut(&u).map_or(0, |el| {
                        *el -= eu * power;
                        *el
                    });
                    if el == 0 {
                        left.remove(&u);
                    }
                }
                c = c * cd.recip().and_then(|r| r.powi(power)).unwrap_or(Num::ONE);
                out.push((d, power));
            }
        }
        (c, out)
    }
}
