//! Lowering the canonical graph of a set of outputs to a [`Schedule`]: the
//! driver that runs the passes in order, and the per-node form they
//! rewrite.
//!
//! Hash-consing already shares identical subtrees. Flattening at
//! construction, though, copies the terms of a sum into every sum built on
//! it (`p₂ = p₁ + R·d` stores all terms of `p₁` again), so lowering undoes
//! that where it pays, one pass per module:
//!
//! 1. [`fold`](super::fold): symbol-free subtrees (`√2/2`, `π/3`) become
//!    `f64` constants, merged into the coefficient of their term, and
//!    `k·R·sin²x + k·R·cos²x` in a sum is `k·R`.
//! 2. [`extract`](super::extract): partial sums (products) shared by two
//!    needed nodes become nodes of their own.
//! 3. [`reuse`](super::reuse): a sum (product) whose terms (factors) include
//!    all those of another needed, smaller sum (product), up to one common
//!    scale factor, reads that one instead of recomputing it (of two
//!    products of the same factors, the later reads the earlier); terms that
//!    share a factor and whose quotients are another needed sum read that
//!    sum times the factor (`c₁c₂c₃ − c₁s₂s₃` → `c₁·c₂₃`).
//! 4. [`factor`](super::factor): `2a + 2b + c` → `2·(a + b) + c`.
//! 5. [`merge`](super::merge): a sum read once merges into its parent
//!    when that is cheaper ([`OpCount::cost`](crate::OpCount::cost)).
//! 6. [`emit`](super::emit): nodes read more than once and sin/cos pairs of
//!    one argument become temporaries, everything else is inlined.

use rustc_hash::{FxHashMap, FxHashSet};

use crate::error::EvalError;
use crate::graph::{Graph, with_graph};
use crate::handle::Expr;
use crate::node::{Id, Node};
use crate::num::Num;
use crate::schedule::{Operand, Schedule};

use super::emit;
use super::fold::{SplitProduct, SplitSum};
use super::reuse::Candidate;

/// How an id is computed, after constant folding, reuse and factoring.
#[derive(Clone, Debug)]
pub(super) enum Form {
    /// A symbol or a constant: no operation.
    Leaf(Operand, bool),
    /// `c + Σ kᵢ·xᵢ`.
    Sum(f64, Vec<(Num, Id)>),
    /// `c · Π xᵢ^eᵢ`.
    Product(Num, Vec<(Id, i32)>),
    /// A function of its children (`Sin`, `Cos`, `Sqrt`, `Atan2`, `Abs`).
    Call(Node),
}

impl Form {
    /// Each child with how often this form reads it, last child first (the
    /// order a depth-first stack visits them first to last).
    fn for_each_child_rev(&self, mut f: impl FnMut(Id, usize)) {
        match self {
            Form::Leaf(..) => {}
            Form::Sum(_, ps) => ps.iter().rev().for_each(|p| f(p.1, 1)),
            Form::Product(_, fs) => fs
                .iter()
                .rev()
                .for_each(|p| f(p.0, p.1.unsigned_abs() as usize)),
            Form::Call(n) => n.children().into_iter().rev().for_each(|c| f(c, 1)),
        }
    }
}

/// Total degree of a list of factors.
pub(super) fn degree(fs: &[(Id, i32)]) -> usize {
    fs.iter().map(|f| f.1.unsigned_abs() as usize).sum()
}

pub(super) struct Lowering<'g> {
    pub(super) g: &'g mut Graph,
    pub(super) constants: FxHashMap<Id, f64>,
    pub(super) split_sums: FxHashMap<Id, SplitSum>,
    pub(super) split_products: FxHashMap<Id, SplitProduct>,
    /// Needed sums by their first term, largest first.
    pub(super) sums_by_first: FxHashMap<Id, Vec<Candidate<SplitSum>>>,
    /// Needed products by their first factor, largest first.
    pub(super) products_by_first: FxHashMap<Id, Vec<Candidate<SplitProduct>>>,
    pub(super) forms: FxHashMap<Id, Form>,
    pub(super) in_progress: FxHashSet<Id>,
}

/// Builds the schedule of `outputs` in the thread's graph.
pub(crate) fn schedule(outputs: &[Expr]) -> Result<Schedule, EvalError> {
    let roots: Vec<Id> = outputs.iter().map(|e| e.id()).collect();
    with_graph(|g| schedule_ids(g, &roots))
}

fn schedule_ids(g: &mut Graph, roots: &[Id]) -> Result<Schedule, EvalError> {
    if roots.iter().any(|&r| g.info(r).undefined) {
        return Err(EvalError::DivisionByZero);
    }
    let needed = g.reachable(roots);
    let mut l = Lowering {
        g,
        constants: FxHashMap::default(),
        split_sums: FxHashMap::default(),
        split_products: FxHashMap::default(),
        sums_by_first: FxHashMap::default(),
        products_by_first: FxHashMap::default(),
        forms: FxHashMap::default(),
        in_progress: FxHashSet::default(),
    };
    l.index(&needed);
    l.extract_common_sums(&needed);
    l.extract_common_products(&needed);
    let (mut order, mut uses) = l.walk(roots);
    if l.merge_single_use_sums(&order, &uses) {
        (order, uses) = l.walk(roots);
    }
    Ok(emit::emit(&l, roots, &order, &uses))
}

impl Lowering<'_> {
    /// Indexes the needed sums and products by their first term/factor.
    pub(super) fn index(&mut self, needed: &[Id]) {
        for &id in needed {
            if self.g.is_constant(id) {
                continue;
            }
            match self.g.node(id) {
                Node::Add(..) => {
                    let split = self.split_sum(id);
                    let parts = &split.1;
                    if parts.len() >= 2 {
                        self.sums_by_first
                            .entry(parts[0].1)
                            .or_default()
                            .push(Candidate::sum(id, &split));
                    }
                }
                Node::Mul(..) => {
                    let split = self.split_product(id);
                    let fs = &split.1;
                    if degree(fs) >= 2 && fs.iter().all(|f| f.1 > 0) {
                        self.products_by_first
                            .entry(fs[0].0)
                            .or_default()
                            .push(Candidate::product(id, &split));
                    }
                }
                _ => {}
            }
        }
        for v in self.sums_by_first.values_mut() {
            v.sort_by(Candidate::largest_first);
        }
        for v in self.products_by_first.values_mut() {
            v.sort_by(Candidate::largest_first);
        }
    }

    /// The forms of everything the outputs reach, in post order (a node
    /// after all it reads), and how often each is read.
    fn walk(&mut self, roots: &[Id]) -> (Vec<Id>, FxHashMap<Id, usize>) {
        let mut uses: FxHashMap<Id, usize> = FxHashMap::default();
        let mut order: Vec<Id> = Vec::new();
        let mut seen: FxHashSet<Id> = FxHashSet::default();
        for &r in roots {
            *uses.entry(r).or_default() += 1;
            self.post_order(r, &mut seen, &mut order, &mut uses);
        }
        (order, uses)
    }

    /// Post-order walk over forms, counting reads.
    pub(super) fn post_order(
        &mut self,
        root: Id,
        seen: &mut FxHashSet<Id>,
        order: &mut Vec<Id>,
        uses: &mut FxHashMap<Id, usize>,
    ) {
        let mut stack: Vec<(Id, bool)> = vec![(root, false)];
        while let Some((id, expanded)) = stack.pop() {
            if expanded {
                order.push(id);
                continue;
            }
            if !seen.insert(id) {
                continue;
            }
            stack.push((id, true));
            self.form(id).for_each_child_rev(|c, n| {
                *uses.entry(c).or_default() += n;
                if !seen.contains(&c) {
                    stack.push((c, false));
                }
            });
        }
    }

    pub(super) fn form(&mut self, id: Id) -> &Form {
        if !self.forms.contains_key(&id) {
            let first_visit = self.in_progress.insert(id);
            let form = self.compute_form(id, first_visit);
            self.in_progress.remove(&id);
            self.forms.insert(id, form);
        }
        &self.forms[&id]
    }

    pub(super) fn compute_form(&mut self, id: Id, rewrite: bool) -> Form {
        if self.g.is_constant(id) {
            let v = self.constant(id);
            return Form::Leaf(Operand::Const(v.abs()), v < 0.0);
        }
        match self.g.node(id).clone() {
            Node::Sym(s) => Form::Leaf(Operand::Sym(self.g.name(s).to_owned()), false),
            // S and −S are one temporary: the sum with a positive leading
            // term is computed, its negation is free.
            Node::Add(..) if self.g.leading_sign_negative(id) => {
                let n = self.g.neg(id);
                Form::Sum(0.0, vec![(Num::MINUS_ONE, n)])
            }
            Node::Add(..) => {
                let split = self.split_sum(id);
                if !rewrite {
                    return Form::Sum(split.0, split.1.clone());
                }
                let (c, parts) = self.reuse_sums(id, split.0, &split.1);
                let parts = self.reuse_cofactors(id, parts);
                let factored = self.factor_coefficients(parts.clone());
                // A sum that is one coefficient times itself gains nothing.
                if factored.iter().any(|p| p.1 == id) {
                    return Form::Sum(c, parts);
                }
                Form::Sum(c, factored)
            }
            Node::Mul(..) => {
                let split = self.split_product(id);
                if !rewrite {
                    return Form::Product(split.0, split.1.clone());
                }
                let (c, fs) = self.reuse_products(id, split.0, &split.1);
                Form::Product(c, fs)
            }
            node => Form::Call(node),
        }
    }
}
