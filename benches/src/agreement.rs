//! Before anything is timed: the generated robot and the numeric model must
//! compute the same quantities on the benchmark's own states, or the ratio
//! would compare two different computations.

use nalgebra::{DMatrix, SMatrix};
use symdyn_model::{NumericModel, RegressorModel, RobotModel};

use crate::rows;
use crate::states::State;

/// Relative tolerance: `|a − b| ≤ TOLERANCE · (1 + |b|)` entry by entry.
pub const TOLERANCE: f64 = 1e-9;

/// One benchmarked quantity, computed through the trait on either side.
type Quantity<const N: usize> = fn(&dyn RobotModel<N>, &State<N>) -> DMatrix<f64>;

/// The quantities, by benchmark quantity name.
fn quantities<const N: usize>() -> [(&'static str, Quantity<N>); 10] {
    [
        ("rnea", |m, s| {
            dense(m.inverse_dynamics(&s.q, &s.qd, &s.qdd))
        }),
        ("crba", |m, s| dense(m.mass_matrix(&s.q))),
        ("gravity", |m, s| dense(m.gravity(&s.q))),
        ("coriolis", |m, s| dense(m.coriolis(&s.q, &s.qd))),
        ("coriolis_torque", |m, s| {
            dense(m.coriolis_torque(&s.q, &s.qd))
        }),
        ("nle", |m, s| dense(rows::nle(m, &s.q, &s.qd))),
        ("fkine", |m, s| dense(m.fkine(&s.q))),
        ("jacobian", |m, s| dense(m.jacobian(&s.q))),
        ("jacobian_dot", |m, s| dense(m.jacobian_dot(&s.q, &s.qd))),
        ("forward_dynamics", |m, s| {
            // A non-positive-definite B is a disagreement, not a pass.
            m.forward_dynamics(&s.q, &s.qd, &s.tau)
                .map_or_else(|_| DMatrix::from_element(N, 1, f64::NAN), dense)
        }),
    ]
}

/// The largest relative difference of each benchmarked quantity over
/// `states`, by benchmark quantity name.
pub fn differences<G: RobotModel<N>, const N: usize>(
    generated: &G,
    numeric: &NumericModel<N>,
    states: &[State<N>],
) -> Vec<(&'static str, f64)> {
    quantities::<N>()
        .iter()
        .map(|(name, f)| {
            let worst = states
                .iter()
                .map(|s| relative(&f(generated, s), &f(numeric, s)))
                .fold(0.0, f64::max);
            (*name, worst)
        })
        .collect()
}

/// The largest relative differences of M⁻¹, `(∂τ/∂q, ∂τ/∂q̇)` and
/// `(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ)` over `states`, by benchmark quantity name:
/// the generated functions against the numeric model's own (Cholesky of
/// CRBA; RNE on dual numbers; ABA), not the trait's finite-difference
/// defaults.
pub fn derivative_differences<G: RobotModel<N>, const N: usize>(
    generated: &G,
    numeric: &NumericModel<N>,
    states: &[State<N>],
) -> Vec<(&'static str, f64)> {
    let worst = |f: &dyn Fn(&State<N>) -> f64| states.iter().map(f).fold(0.0, f64::max);
    let stack = |ms: &[SMatrix<f64, N, N>]| {
        DMatrix::from_iterator(N, N * ms.len(), ms.iter().flat_map(|m| m.iter().copied()))
    };
    vec![
        (
            "minverse",
            worst(&|s| {
                relative(
                    &dense(generated.mass_matrix_inverse(&s.q)),
                    &dense(numeric.mass_matrix_inverse(&s.q)),
                )
            }),
        ),
        (
            "rnea_derivatives",
            worst(&|s| {
                let (a, b) = generated.inverse_dynamics_derivatives(&s.q, &s.qd, &s.qdd);
                let (c, d) = numeric.inverse_dynamics_derivatives(&s.q, &s.qd, &s.qdd);
                relative(&stack(&[a, b]), &stack(&[c, d]))
            }),
        ),
        (
            "aba_derivatives",
            worst(&|s| {
                let (a, b, c) = generated.forward_dynamics_derivatives(&s.q, &s.qd, &s.tau);
                let (d, e, f) = numeric.forward_dynamics_derivatives(&s.q, &s.qd, &s.tau);
                relative(&stack(&[a, b, c]), &stack(&[d, e, f]))
            }),
        ),
    ]
}

/// The regressor's largest relative difference over `states`.
pub fn regressor_difference<G, const N: usize, const P: usize>(
    generated: &G,
    numeric: &NumericModel<N>,
    states: &[State<N>],
) -> f64
where
    G: RegressorModel<N, P>,
    NumericModel<N>: RegressorModel<N, P>,
{
    states
        .iter()
        .map(|s| {
            relative(
                &dense(generated.regressor(&s.q, &s.qd, &s.qdd)),
                &dense(numeric.regressor(&s.q, &s.qd, &s.qdd)),
            )
        })
        .fold(0.0, f64::max)
}

/// `Err` naming every quantity above [`TOLERANCE`].
pub fn check(robot: &str, differences: &[(&'static str, f64)]) -> Result<(), String> {
    let bad: Vec<String> = differences
        .iter()
        .filter(|(_, d)| d.is_nan() || *d > TOLERANCE)
        .map(|(name, d)| format!("{name} differs by {d:.3e}"))
        .collect();
    if bad.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{robot}: generated and numeric disagree (relative tolerance {TOLERANCE:e}): {}",
            bad.join(", ")
        ))
    }
}

fn dense<const R: usize, const C: usize>(m: SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_column_slice(R, C, m.as_slice())
}

/// Largest entry-wise relative difference; NaN anywhere counts as infinite.
fn relative(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    a.iter()
        .zip(b.iter())
        .map(|(x, y)| (x - y).abs() / (1.0 + y.abs()))
        .fold(0.0, |worst, d| {
            if d.is_nan() {
                f64::INFINITY
            } else {
                worst.max(d)
            }
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::states::{SEED, states};
    use symdyn_model::JointKind;

    #[test]
    fn the_numeric_model_agrees_with_itself_and_a_perturbed_copy_does_not() {
        let spec = symdyn_model::Spec::study_rpr();
        let numeric = NumericModel::<3>::new(&spec).unwrap();
        let kinds = [
            JointKind::Revolute,
            JointKind::Prismatic,
            JointKind::Revolute,
        ];
        let s = &states::<3>(&kinds, SEED)[..16];
        let same = differences(&numeric, &numeric, s);
        assert_eq!(same.len(), 10);
        assert!(check("rpr", &same).is_ok(), "{same:?}");
        let mut heavier = spec.clone();
        heavier.joints[2].link.mass *= 1.01;
        let other = NumericModel::<3>::new(&heavier).unwrap();
        let err = check("rpr", &differences(&other, &numeric, s)).unwrap_err();
        // Mass changes dynamics, not kinematics.
        assert!(
            err.contains("rnea") && err.contains("crba") && err.contains("gravity"),
            "{err}"
        );
        assert!(!err.contains("fkine") && !err.contains("jacobian"), "{err}");
        assert_eq!(regressor_difference::<_, 3, 30>(&numeric, &numeric, s), 0.0);
    }
}
