//! Factoring: equal coefficients come out of a sum, `2a + 2b + c` →
//! `2·(a + b) + c` (one multiplication instead of two); the inner sum is a
//! canonical node, so it is shared wherever it recurs.

use rustc_hash::FxHashMap;

use crate::node::Id;
use crate::num::Num;

use super::lower::Lowering;

impl Lowering<'_> {
    /// `2a + 2b + c` → `2·(a + b) + c`, the inner sum a canonical node.
    pub(super) fn factor_coefficients(&mut self, parts: Vec<(Num, Id)>) -> Vec<(Num, Id)> {
        let mut groups: Vec<(Num, Vec<usize>)> = Vec::new();
        for (i, &(k, _)) in parts.iter().enumerate() {
            let a = k.abs();
            if a.is_one() {
                continue;
            }
            match groups.iter_mut().find(|g| g.0 == a) {
                Some(g) => g.1.push(i),
                None => groups.push((a, vec![i])),
            }
        }
        let mut replaced: FxHashMap<usize, Option<(Num, Id)>> = FxHashMap::default();
        for (a, members) in groups.into_iter().filter(|g| g.1.len() >= 2) {
            let sign = |k: Num| {
                if k.is_negative() {
                    Num::MINUS_ONE
                } else {
                    Num::ONE
                }
            };
            let inner: Vec<(Id, Num)> = members
                .iter()
                .map(|&i| (parts[i].1, sign(parts[i].0)))
                .collect();
            let mut g_id = self.g.sum(Num::ZERO, &inner);
            let mut coef = a;
            if self.g.leading_sign_negative(g_id) {
                g_id = self.g.neg(g_id);
                coef = -a;
            }
            replaced.insert(
                members[0],
                (!self.g.as_num(g_id).is_some_and(|n| n.is_zero())).then_some((coef, g_id)),
            );
            for &i in &members[1..] {
                replaced.insert(i, None);
            }
        }
        if replaced.is_empty() {
            return parts;
        }
        let mut out = Vec::with_capacity(parts.len());
        for (i, p) in parts.into_iter().enumerate() {
            match replaced.get(&i) {
                Some(Some(r)) => out.push(*r),
                Some(None) => {}
                None => out.push(p),
            }
        }
        out
    }
}
