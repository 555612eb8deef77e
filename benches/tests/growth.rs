//! How the generated code's cost grows with the number of joints, on the
//! synthetic family (each member is the previous one plus a link): τ comes
//! from the Newton–Euler recursion, so its operation count is linear in the
//! DOF; B has O(n²) entries of bounded cost, C O(n³) Christoffel terms.
//!
//! The test is the doubling ratio f(2m)/f(m), which is about 2ᵏ for a cost
//! growing like nᵏ: it must stay below the geometric midpoint 2^(k + ½)
//! towards the next power (2.83 for linear, 5.66 quadratic, 11.3 cubic).

use symdyn_benches::growth::{Counts, counts};
use symdyn_benches::synthetic::{SEED, arm};
use symdyn_expr::OpCount;

fn total(c: &OpCount) -> f64 {
    (c.mul + c.add) as f64
}

fn assert_grows_at_most(
    what: &str,
    degree: i32,
    f: fn(&Counts) -> &OpCount,
    family: &[(usize, Counts)],
    pairs: &[(usize, usize)],
) {
    let at = |n: usize| total(f(&family.iter().find(|(dof, _)| *dof == n).unwrap().1));
    let bound = 2f64.powf(f64::from(degree) + 0.5);
    for &(m, two_m) in pairs {
        let ratio = at(two_m) / at(m);
        assert!(
            ratio < bound,
            "{what}: {two_m} joints cost {} ops, {m} joints {} ops: ratio {ratio:.2} ≥ {bound:.2}, \
             faster growth than n^{degree}",
            at(two_m),
            at(m)
        );
    }
}

#[test]
fn tau_grows_linearly_b_at_most_quadratically_c_at_most_cubically() {
    let dofs = [3, 4, 6, 8];
    let family: Vec<(usize, Counts)> = dofs
        .iter()
        .map(|&n| (n, counts(&arm(n, SEED)).unwrap()))
        .collect();
    let pairs = [(3, 6), (4, 8)];
    assert_grows_at_most("τ", 1, |c| &c.tau, &family, &pairs);
    assert_grows_at_most("B", 2, |c| &c.mass_matrix, &family, &pairs);
    assert_grows_at_most("C", 3, |c| &c.coriolis, &family, &pairs);
    // And τ is not B q̈ + C q̇ + g expanded: beyond a few joints the recursion
    // is cheaper than the matrices it would otherwise be assembled from.
    for (n, c) in family.iter().filter(|(n, _)| *n >= 6) {
        assert!(
            total(&c.tau) < total(&c.mass_matrix) + total(&c.coriolis),
            "{n} joints: τ {:?}, B {:?}, C {:?}",
            c.tau,
            c.mass_matrix,
            c.coriolis
        );
    }
}
