//! Merging: a scaled sum read only once goes back into its parent sum when
//! its terms meet like terms there and that is cheaper.

use rustc_hash::FxHashMap;

use crate::node::Id;
use crate::num::Num;

use super::lower::{Form, Lowering};

impl Lowering<'_> {
    /// `0.34·x + 0.09·(x − 0.032·y)` → `0.43·x − 0.00288·y`: a scaled sum read
    /// only once is merged into its parent sum when that costs fewer
    /// operations (its terms meet like terms of the parent). Returns whether
    /// any form changed.
    pub(super) fn merge_single_use_sums(
        &mut self,
        order: &[Id],
        uses: &FxHashMap<Id, usize>,
    ) -> bool {
        let nonunit = |k: Num| isize::from(!k.abs().is_one() && !k.is_zero());
        let mut changed = false;
        for &id in order {
            let Form::Sum(mut c, mut parts) = self.forms[&id].clone() else {
                continue;
            };
            let mut rewritten = false;
            let mut i = 0;
            while i < parts.len() {
                let (k, t) = parts[i];
                let inner = match self.forms.get(&t) {
                    Some(Form::Sum(ct, tparts))
                        if !k.abs().is_one() && uses.get(&t) == Some(&1) =>
                    {
                        (*ct, tparts.clone())
                    }
                    _ => {
                        i += 1;
                        continue;
                    }
                };
                let (ct, tparts) = inner;
                // Nested: k·(…) is one multiplication and one addition in the
                // parent, plus the inner sum's own operations.
                let nested = 1
                    + tparts.len() as isize
                    + isize::from(ct != 0.0)
                    + tparts.iter().map(|p| nonunit(p.0)).sum::<isize>();
                let position: FxHashMap<Id, usize> = parts
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != i)
                    .map(|(j, p)| (p.1, j))
                    .collect();
                let mut merged = isize::from(ct != 0.0 && c == 0.0);
                for &(ki, u) in &tparts {
                    let new = k * ki;
                    match position.get(&u) {
                        Some(&j) => {
                            let combined = parts[j].0 + new;
                            // A cancelled term also saves its addition.
                            merged += nonunit(combined)
                                - nonunit(parts[j].0)
                                - isize::from(combined.is_zero());
                        }
                        None => merged += 1 + nonunit(new),
                    }
                }
                if merged >= nested {
                    i += 1;
                    continue;
                }
                c += k.to_f64() * ct;
                parts.remove(i);
                for (ki, u) in tparts {
                    let new = k * ki;
                    match parts.iter_mut().find(|p| p.1 == u) {
                        Some(p) => p.0 = p.0 + new,
                        None => parts.push((new, u)),
                    }
                }
                parts.retain(|p| !p.0.is_zero());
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
