//! A synthetic family of arms, 1 to 12 joints, for "how cost grows".
//!
//! One seeded random 12-joint chain; the `n`-joint member is its first `n`
//! joints, so each step of the family adds one link and nothing else
//! changes (the increments of a cost are the cost of one more link).
//! Joints are revolute or prismatic (never two prismatic in a row, which
//! could make `B` singular); DH parameters are random lengths, with twists
//! from {0, ±π/2} as in industrial arms; links are solid boxes of random
//! size and mass, so every member passes the physical validation.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_model::{Angle, Joint, JointKind, Link, MAX_DOF, Spec};

/// The seed of the family in the README.
pub const SEED: u64 = 2026;

/// The first `dof` joints of the family's 12-joint chain from `seed`.
///
/// # Panics
/// If `dof` is 0 or more than [`MAX_DOF`] (a programming error).
pub fn arm(dof: usize, seed: u64) -> Spec {
    assert!((1..=MAX_DOF).contains(&dof), "1 to {MAX_DOF} joints");
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut joints = Vec::with_capacity(MAX_DOF);
    let mut previous = JointKind::Prismatic;
    for _ in 0..MAX_DOF {
        // The first joint is revolute (a base rotation), a third of the others prismatic.
        let kind = if previous == JointKind::Revolute && rng.random_bool(1.0 / 3.0) {
            JointKind::Prismatic
        } else {
            JointKind::Revolute
        };
        previous = kind;
        let mut length = |p_zero: f64| -> f64 {
            if rng.random_bool(p_zero) {
                0.0
            } else {
                rng.random_range(0.05..0.5)
            }
        };
        let (a, d) = (length(0.3), length(0.5));
        let d = if kind == JointKind::Prismatic {
            d.max(0.1)
        } else {
            d
        };
        let alpha = match rng.random_range(0..3) {
            0 => Angle::ZERO,
            1 => Angle::pi_times(1, 2),
            _ => Angle::pi_times(-1, 2),
        };
        let theta = if kind == JointKind::Prismatic && rng.random_bool(0.5) {
            Angle::pi_times(1, 2)
        } else {
            Angle::ZERO
        };
        let size = [0.0; 3].map(|_: f64| rng.random_range(0.04..0.4));
        let com = [0.0; 3].map(|_: f64| rng.random_range(-0.15..0.15));
        let link = Link::solid_box(rng.random_range(0.5..5.0), com, size);
        joints.push(Joint::dh(kind, theta, d, a, alpha, link));
    }
    joints.truncate(dof);
    let mut spec = Spec::new(format!("synthetic{dof}"));
    spec.joints = joints;
    spec
}

/// The family: [`arm`] with 1 to [`MAX_DOF`] joints.
pub fn family(seed: u64) -> Vec<Spec> {
    (1..=MAX_DOF).map(|dof| arm(dof, seed)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn members_are_valid_nested_and_mixed() {
        let all = family(SEED);
        for (i, spec) in all.iter().enumerate() {
            assert_eq!(spec.dof(), i + 1);
            spec.validate()
                .unwrap_or_else(|e| panic!("{}: {e}", spec.name));
            assert_eq!(spec.joints[..], all[MAX_DOF - 1].joints[..=i], "nested");
        }
        let kinds: Vec<JointKind> = all[MAX_DOF - 1].joints.iter().map(|j| j.kind).collect();
        let prismatic = kinds.iter().filter(|k| **k == JointKind::Prismatic).count();
        assert!((2..=6).contains(&prismatic), "{kinds:?}");
        assert_eq!(kinds[0], JointKind::Revolute);
        assert!(
            kinds.windows(2).all(|w| w != [JointKind::Prismatic; 2]),
            "{kinds:?}"
        );
        assert_eq!(arm(5, SEED), arm(5, SEED));
        assert_ne!(arm(5, SEED), arm(5, SEED + 1));
    }
}
