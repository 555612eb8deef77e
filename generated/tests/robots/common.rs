//! Shared helpers: reference specs, seeded random states, tolerances.

use nalgebra::{SMatrix, SVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn::model::{JointKind, NumericModel, Spec};

/// The spec file of a robot, as the model's TOML loader reads it.
pub fn spec(stem: &str) -> Spec {
    let path = format!("{}/../robots/{stem}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    symdyn::model::toml_spec::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The numeric reference model of a spec.
pub fn numeric<const N: usize>(spec: &Spec) -> NumericModel<N> {
    NumericModel::new(spec).unwrap_or_else(|e| panic!("{}: {e}", spec.name))
}

/// A random state `(q, q̇, q̈)`: positions within the joint limits (revolute
/// joints without limits in `[−π, π]`, prismatic ones in `[0.1, 0.9]` m),
/// speeds in `[−2, 2]`, accelerations in `[−5, 5]`.
pub struct States<const N: usize> {
    rng: ChaCha8Rng,
    ranges: [(f64, f64); N],
}

impl<const N: usize> States<N> {
    /// Seeded from the robot's name, so each robot has its own stream.
    pub fn new(spec: &Spec) -> Self {
        let seed = spec.name.bytes().fold(20260312u64, |h, b| {
            h.wrapping_mul(31).wrapping_add(u64::from(b))
        });
        let ranges = std::array::from_fn(|i| {
            let joint = &spec.joints[i];
            match (joint.limits.position, joint.kind) {
                (Some([lo, hi]), _) => (lo, hi),
                (None, JointKind::Revolute) => (-std::f64::consts::PI, std::f64::consts::PI),
                (None, JointKind::Prismatic) => (0.1, 0.9),
            }
        });
        States {
            rng: ChaCha8Rng::seed_from_u64(seed),
            ranges,
        }
    }

    /// The next state.
    pub fn next(&mut self) -> (SVector<f64, N>, SVector<f64, N>, SVector<f64, N>) {
        let q = SVector::from_fn(|i, _| self.rng.random_range(self.ranges[i].0..=self.ranges[i].1));
        let qd = SVector::from_fn(|_, _| self.rng.random_range(-2.0..=2.0));
        let qdd = SVector::from_fn(|_, _| self.rng.random_range(-5.0..=5.0));
        (q, qd, qdd)
    }
}

/// `‖a − b‖∞ ≤ tol · max(1, ‖b‖∞)`: relative to the size of the reference.
pub fn assert_close<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
    tol: f64,
    what: &str,
) {
    let scale = b.amax().max(1.0);
    let err = (a - b).amax();
    assert!(
        err <= tol * scale,
        "{what}: off by {err:.3e} (tolerance {:.1e})\ngenerated: {a}\nreference: {b}",
        tol * scale
    );
}

/// [`assert_close`] for scalars.
pub fn assert_close_scalar(a: f64, b: f64, tol: f64, what: &str) {
    let err = (a - b).abs();
    assert!(
        err <= tol * b.abs().max(1.0),
        "{what}: {a} vs {b} (off by {err:.3e})"
    );
}
