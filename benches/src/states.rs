//! Pre-generated, seeded random states: every timed call reads a different
//! one, so no benchmark measures a single memoised input.

use nalgebra::SVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_model::JointKind;

/// States per robot. A power of two, so that "the next state" is a mask.
pub const COUNT: usize = 256;

/// The seed every benchmark uses (the Pinocchio harness uses 7 as well).
pub const SEED: u64 = 7;

/// One robot state and a joint torque to apply in it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State<const N: usize> {
    /// Joint positions: uniform in [−π, π] (revolute) or [−0.5, 0.5] m (prismatic).
    pub q: SVector<f64, N>,
    /// Joint velocities, uniform in [−2, 2].
    pub qd: SVector<f64, N>,
    /// Joint accelerations, uniform in [−2, 2].
    pub qdd: SVector<f64, N>,
    /// Joint torques for forward dynamics, uniform in [−10, 10].
    pub tau: SVector<f64, N>,
}

/// [`COUNT`] states for a chain with joints `kinds`, from `seed`.
///
/// # Panics
/// If `kinds.len() != N` (a programming error in a benchmark, not input).
pub fn states<const N: usize>(kinds: &[JointKind], seed: u64) -> Vec<State<N>> {
    assert_eq!(kinds.len(), N, "one joint kind per degree of freedom");
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut uniform = |bound: f64| rng.random_range(-bound..=bound);
    (0..COUNT)
        .map(|_| {
            let q = SVector::from_fn(|i, _| match kinds[i] {
                JointKind::Revolute => uniform(std::f64::consts::PI),
                JointKind::Prismatic => uniform(0.5),
            });
            let qd = SVector::from_fn(|_, _| uniform(2.0));
            let qdd = SVector::from_fn(|_, _| uniform(2.0));
            let tau = SVector::from_fn(|_, _| uniform(10.0));
            State { q, qd, qdd, tau }
        })
        .collect()
}

/// Cycles through states; `next` is one increment and one mask.
#[derive(Clone, Debug)]
pub struct Cycle<'a, const N: usize> {
    states: &'a [State<N>],
    k: usize,
}

impl<'a, const N: usize> Cycle<'a, N> {
    /// A cycle over `states` (of length [`COUNT`]).
    ///
    /// # Panics
    /// If `states.len() != COUNT`.
    pub fn new(states: &'a [State<N>]) -> Self {
        assert_eq!(states.len(), COUNT, "a cycle runs over COUNT states");
        Cycle { states, k: 0 }
    }

    /// The next state.
    #[inline]
    pub fn next_state(&mut self) -> &'a State<N> {
        let s = &self.states[self.k & (COUNT - 1)];
        self.k = self.k.wrapping_add(1);
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn states_are_reproducible_in_range_and_distinct() {
        let kinds = [
            JointKind::Revolute,
            JointKind::Prismatic,
            JointKind::Revolute,
        ];
        let a = states::<3>(&kinds, SEED);
        assert_eq!(a, states::<3>(&kinds, SEED));
        assert_ne!(a, states::<3>(&kinds, SEED + 1));
        for s in &a {
            assert!(s.q[0].abs() <= std::f64::consts::PI && s.q[1].abs() <= 0.5);
            assert!(s.qd.amax() <= 2.0 && s.qdd.amax() <= 2.0 && s.tau.amax() <= 10.0);
        }
        let distinct: std::collections::BTreeSet<u64> =
            a.iter().map(|s| s.q[0].to_bits()).collect();
        assert_eq!(distinct.len(), COUNT);
    }

    #[test]
    fn a_cycle_visits_every_state_then_wraps() {
        let s = states::<1>(&[JointKind::Revolute], SEED);
        let mut c = Cycle::new(&s);
        let first: Vec<f64> = (0..COUNT).map(|_| c.next_state().q[0]).collect();
        assert_eq!(first, s.iter().map(|x| x.q[0]).collect::<Vec<_>>());
        assert_eq!(c.next_state().q[0], s[0].q[0]);
    }
}
