//! Merging: a sum read only once goes back into its parent sum when its
//! terms meet like terms there and that is cheaper.

use rustc_hash::FxHashMap;

use crate::OpCount;
use crate::node::Id;
use crate::num::Num;

use super::lower::{Form, Lowering};

impl Lowering<'_> {
    /// `0.34·x + 0.09·(x − 0.032·y)` → `0.43·x − 0.00288·y`: a sum read only
    /// once is merged into its parent sum when that is cheaper by
    /// [`OpCount::cost`] (its terms meet like terms of the parent; with a
    /// unit coefficient, `a·b − (a·b + c)`, they may cancel). Returns
    /// whether any form changed.
    pub(super) fn merge_single_use_sums(
        &mut self,
        order: &[Id],
        uses: &FxHashMap<Id, usize>,
    ) -> bool {
        let mut changed = false;
        let mergeable = |forms: &FxHashMap<Id, Form>, t: Id| {
            uses.get(&t) == Some(&1) && matches!(forms.get(&t), Some(Form::Sum(..)))
        };
        for &id in order {
            let candidate = match &self.forms[&id] {
                Form::Sum(_, parts) => parts.iter().any(|&(_, t)| mergeable(&self.forms, t)),
                _ => false,
            };
            if !candidate {
                continue;
            }
            let Form::Sum(mut c, mut parts) = self.forms[&id].clone() else {
                continue;
            };
            let mut rewritten = false;
            let mut i = 0;
            while i < parts.len() {
                let t = parts[i].1;
                let (ct, tparts) = match self.forms.get(&t) {
                    Some(Form::Sum(ct, tparts)) if mergeable(&self.forms, t) => {
                        (*ct, tparts.clone())
                    }
                    _ => {
                        i += 1;
                        continue;
                    }
                };
                let nested = sum_ops(c, &parts) + sum_ops(ct, &tparts);
                let (c_merged, parts_merged) = merged(c, &parts, i, ct, &tparts);
                if sum_ops(c_merged, &parts_merged).cost() >= nested.cost() {
                    i += 1;
                    continue;
                }
                (c, parts) = (c_merged, parts_merged);
                rewritten = true;
            }
            if rewritten {
                self.forms.insert(id, Form::Sum(c, parts));
                changed = true;
            }
        }
        changed
    }
}

/// What `c + Σ kᵢ·xᵢ` costs as one sum: an addition per term after the
/// first (a nonzero constant is a term), a multiplication per coefficient
/// other than ±1.
fn sum_ops(c: f64, parts: &[(Num, Id)]) -> OpCount {
    let terms = parts.len() + usize::from(c != 0.0);
    let scaled = parts.iter().filter(|p| !p.0.abs().is_one()).count();
    OpCount {
        add: u32::try_from(terms.saturating_sub(1)).unwrap_or(u32::MAX),
        mul: u32::try_from(scaled).unwrap_or(u32::MAX),
        ..OpCount::ZERO
    }
}

/// `c + Σ parts` with its term `i = k·(ct + Σ tparts)` expanded and like
/// terms combined (cancelled ones dropped).
fn merged(
    c: f64,
    parts: &[(Num, Id)],
    i: usize,
    ct: f64,
    tparts: &[(Num, Id)],
) -> (f64, Vec<(Num, Id)>) {
    let k = parts[i].0;
    let mut out: Vec<(Num, Id)> = parts.to_vec();
    out.remove(i);
    for &(ki, u) in tparts {
        let new = k * ki;
        match out.iter_mut().find(|p| p.1 == u) {
            Some(p) => p.0 = p.0 + new,
            None => out.push((new, u)),
        }
    }
    out.retain(|p| !p.0.is_zero());
    (c + k.to_f64() * ct, out)
}

#[cfg(test)]
mod tests {
    use super::super::table::{Row, am, check};

    #[test]
    fn a_scaled_sum_read_once_merges_when_cheaper() {
        let rows: [Row; 2] = [
            // 0.34a + 0.09(a − 0.032b) = 0.43a − 0.00288b: 2 mul + 1 add
            // instead of 3 mul + 2 add.
            (
                "merged",
                |[a, b, ..]| vec![a * 0.34 + (a - b * 0.032) * 0.09],
                am(1, 2),
            ),
            // Read twice, the inner sum stays a temporary: 1 mul + 1 add for
            // it, 2 mul + 1 add for the parent.
            (
                "kept",
                |[a, b, ..]| {
                    let inner = a - b * 0.032;
                    vec![a * 0.34 + inner * 0.09, inner]
                },
                am(2, 3),
            ),
        ];
        check(&rows);
    }
}
