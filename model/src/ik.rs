//! Inverse kinematics: damped least squares (Levenberg–Marquardt) for any
//! robot, and the study arm's closed form with all solutions (ERRATA item 1).

use nalgebra::{Matrix3, Matrix4, SMatrix, SVector, Vector3, Vector6};

use crate::error::ModelError;
use crate::robot_model::RobotModel;
use crate::spec::{Convention, Geometry, JointKind, Spec};

/// Options of [`solve_dls`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions {
    /// Iteration limit.
    pub max_iterations: usize,
    /// Converged when the task error norm is below this (m and rad).
    pub tolerance: f64,
    /// Initial damping λ of `Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e`.
    pub damping: f64,
    /// Also match the orientation (6 task rows) or only the position (3).
    pub orientation: bool,
}

impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            max_iterations: 500,
            tolerance: 1e-10,
            damping: 1e-2,
            orientation: true,
        }
    }
}

/// Task error `[p_d − p; sin θ u]`, `sin θ u = ½ vex(R_e − R_eᵀ)` of
/// `R_e = R_d Rᵀ` (Siciliano eq. 3.85; accurate near zero, unlike `acos`).
fn task_error(target: &Matrix4<f64>, t: &Matrix4<f64>) -> Vector6<f64> {
    let p = target.fixed_view::<3, 1>(0, 3) - t.fixed_view::<3, 1>(0, 3);
    let r_d: Matrix3<f64> = target.fixed_view::<3, 3>(0, 0).into_owned();
    let r: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into_owned();
    let r_e = r_d * r.transpose();
    let w = Vector3::new(
        r_e[(2, 1)] - r_e[(1, 2)],
        r_e[(0, 2)] - r_e[(2, 0)],
        r_e[(1, 0)] - r_e[(0, 1)],
    ) * 0.5;
    Vector6::new(p.x, p.y, p.z, w.x, w.y, w.z)
}

/// Damping a rejected step raises λ to at least (a λ of 0, pure
/// Gauss–Newton, could otherwise never grow).
const MIN_REJECTED_DAMPING: f64 = 1e-6;
/// Damping beyond which the error is taken to have stopped decreasing.
const MAX_DAMPING: f64 = 1e8;

impl IkOptions {
    /// `Err(InvalidParameter)` naming the first unusable option.
    pub fn validate(&self) -> Result<(), ModelError> {
        let bad = |name, message: String| Err(ModelError::InvalidParameter { name, message });
        if self.max_iterations == 0 {
            return bad("max_iterations", "must be at least 1".into());
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return bad(
                "tolerance",
                format!("{} must be finite and > 0", self.tolerance),
            );
        }
        if !(self.damping.is_finite() && self.damping >= 0.0) {
            return bad(
                "damping",
                format!("{} must be finite and >= 0", self.damping),
            );
        }
        Ok(())
    }
}

/// Damped least squares with adaptive damping: a step that lowers the error
/// is taken and λ halves; otherwise λ doubles (to at least 1e-6, so that a
/// start at λ = 0, Gauss–Newton, can recover from a singular Jacobian).
///
/// Errors, each for its own cause: `InvalidParameter` for an unusable option
/// (checked first); `InvalidInput` for a non-finite target or start, or a
/// model whose pose is not finite there; `NotConverged` at the iteration
/// limit; `Unreachable` when the error stops decreasing above the tolerance
/// (the target is outside the workspace or behind a local minimum);
/// `InvalidParameter { name: "tolerance" }` when it stops at the rounding
/// floor of the pose, so that the tolerance itself is too tight.
pub fn solve_dls<R: RobotModel<N>, const N: usize>(
    model: &R,
    target: &Matrix4<f64>,
    q0: &SVector<f64, N>,
    options: &IkOptions,
) -> Result<SVector<f64, N>, ModelError> {
    options.validate()?;
    if target.iter().any(|v| !v.is_finite()) || q0.iter().any(|v| !v.is_finite()) {
        return Err(ModelError::InvalidInput(
            "the IK target and start must be finite".into(),
        ));
    }
    let rows = if options.orientation { 6 } else { 3 };
    let error_of = |q: &SVector<f64, N>| {
        let mut e = task_error(target, &model.fkine(q));
        if !options.orientation {
            e.fixed_rows_mut::<3>(3).fill(0.0);
        }
        e
    };
    let mut q = *q0;
    let mut e = error_of(&q);
    if !e.iter().all(|v| v.is_finite()) {
        return Err(ModelError::InvalidInput(format!(
            "the model's pose at the start {q0:?} is not finite"
        )));
    }
    // Relative rounding of the pose: an error this small is as good as zero.
    let floor = 1e3 * f64::EPSILON * (1.0 + target.fixed_view::<3, 1>(0, 3).norm());
    let mut lambda = options.damping;
    for iteration in 0..options.max_iterations {
        if e.norm() < options.tolerance {
            return Ok(q);
        }
        let mut j: SMatrix<f64, 6, N> = model.jacobian(&q);
        if rows == 3 {
            j.fixed_rows_mut::<3>(3).fill(0.0);
        }
        let mut a = j * j.transpose();
        for k in 0..6 {
            a[(k, k)] += if k < rows { lambda * lambda } else { 1.0 };
        }
        // J Jᵀ + λ² I is singular only for λ = 0 at a singular J: a
        // rejected step, like one that does not lower the error.
        let step = a.cholesky().map(|c| j.transpose() * c.solve(&e));
        let accepted = step.and_then(|step| {
            let q_new = q + step;
            let e_new = error_of(&q_new);
            (e_new.norm() < e.norm()).then_some((q_new, e_new))
        });
        match accepted {
            Some((q_new, e_new)) => {
                q = q_new;
                e = e_new;
                lambda = (lambda * 0.5).max(1e-12);
            }
            None => {
                lambda = (lambda * 2.0).max(MIN_REJECTED_DAMPING);
                if lambda > MAX_DAMPING {
                    return Err(stalled(e.norm(), floor, iteration, options));
                }
            }
        }
    }
    if e.norm() < options.tolerance {
        return Ok(q);
    }
    Err(ModelError::NotConverged {
        iterations: options.max_iterations,
        residual: e.norm(),
    })
}

/// The error of a search whose error stopped decreasing at `residual`.
fn stalled(residual: f64, floor: f64, iteration: usize, options: &IkOptions) -> ModelError {
    if residual <= floor {
        ModelError::InvalidParameter {
            name: "tolerance",
            message: format!(
                "{:.3e} is below the rounding floor of the pose: the error stopped at {residual:.3e} after {iteration} iterations; use a tolerance of at least {floor:.1e}",
                options.tolerance
            ),
        }
    } else {
        ModelError::Unreachable(format!(
            "the pose error stays at {residual:.3e} after {iteration} iterations: the target is outside the workspace or the start is behind a local minimum"
        ))
    }
}

/// The study arm's lengths, read from a spec of its structure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RprLengths {
    /// Base height `d_b`.
    pub d_b: f64,
    /// First link length `d1` (a of joint 1).
    pub d1: f64,
    /// Prismatic offset `d2` (d of joint 2).
    pub d2: f64,
    /// Last link length `d3` (a of joint 3).
    pub d3: f64,
}

impl RprLengths {
    /// Extract the lengths; `Err` unless the spec has the study arm's
    /// structure (standard DH R-P-R, `α = (0, π/2, 0)`, `θ₃ = π/2 + q₃`, a
    /// base translation along z, no tool).
    pub fn from_spec(spec: &Spec) -> Result<Self, ModelError> {
        let wrong =
            |what: &str| ModelError::InvalidInput(format!("not the study's R-P-R arm: {what}"));
        if spec.convention != Convention::Standard || spec.dof() != 3 {
            return Err(wrong("needs 3 standard-DH joints"));
        }
        let kinds = [
            JointKind::Revolute,
            JointKind::Prismatic,
            JointKind::Revolute,
        ];
        let mut rows = [(0.0, 0.0, 0.0, 0.0); 3];
        for (i, joint) in spec.joints.iter().enumerate() {
            let Geometry::Dh { theta, d, a, alpha } = joint.geometry else {
                return Err(wrong("joints must be DH rows"));
            };
            if joint.kind != kinds[i] {
                return Err(wrong("joint types must be revolute, prismatic, revolute"));
            }
            rows[i] = (theta.value(), d, a, alpha.value());
        }
        let close = |x: f64, y: f64| (x - y).abs() < 1e-12;
        let pi2 = std::f64::consts::FRAC_PI_2;
        let shape = close(rows[0].0, 0.0)
            && close(rows[0].1, 0.0)
            && close(rows[0].3, 0.0)
            && close(rows[1].0, 0.0)
            && close(rows[1].2, 0.0)
            && close(rows[1].3, pi2)
            && close(rows[2].0, pi2)
            && close(rows[2].1, 0.0)
            && close(rows[2].3, 0.0);
        let b = &spec.base;
        let base_ok = b.rotation == crate::spec::Transform::IDENTITY.rotation
            && b.translation[0] == 0.0
            && b.translation[1] == 0.0;
        if !shape || !base_ok || !spec.tool.is_identity() {
            return Err(wrong("the DH table, base or tool differs from the study's"));
        }
        Ok(RprLengths {
            d_b: b.translation[2],
            d1: rows[0].2,
            d2: rows[1].1,
            d3: rows[2].2,
        })
    }
}

fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(2.0 * std::f64::consts::PI);
    if a > std::f64::consts::PI {
        a - 2.0 * std::f64::consts::PI
    } else {
        a
    }
}

/// All joint solutions reaching the position `p` (ERRATA item 1):
/// `x = cos q1 (d1 − d3 sin q3)`, `y = sin q1 (d1 − d3 sin q3)`,
/// `z = d_b + d2 + q2 + d3 cos q3`. With `ρ = √(x² + y²)` and branch
/// `σ = ±1` (`q1 = atan2(σy, σx)`, radius `d1 − d3 sin q3 = σρ`):
/// `sin q3 = (d1 − σρ)/d3`, `q3 ∈ {asin, π − asin}`, `q2 = z − d_b − d2 − d3 cos q3`.
/// On the axis (`ρ = 0`) q1 is arbitrary and 0 is returned for it.
/// `Err(Unreachable)` when no branch has `|sin q3| ≤ 1`.
pub fn rpr_closed_form(
    lengths: &RprLengths,
    p: &Vector3<f64>,
) -> Result<Vec<SVector<f64, 3>>, ModelError> {
    if p.iter().any(|v| !v.is_finite()) {
        return Err(ModelError::InvalidInput(format!(
            "the target {p:?} is not finite"
        )));
    }
    let RprLengths { d_b, d1, d2, d3 } = *lengths;
    let rho = p.x.hypot(p.y);
    let mut solutions: Vec<SVector<f64, 3>> = Vec::new();
    for sigma in [1.0, -1.0] {
        let q1 = if rho == 0.0 {
            0.0
        } else {
            (sigma * p.y).atan2(sigma * p.x)
        };
        let s3 = (d1 - sigma * rho) / d3;
        if s3.abs() > 1.0 + 1e-12 {
            continue;
        }
        let a = s3.clamp(-1.0, 1.0).asin();
        for q3 in [a, std::f64::consts::PI - a] {
            let q = SVector::<f64, 3>::new(wrap(q1), p.z - d_b - d2 - d3 * q3.cos(), wrap(q3));
            if !solutions.iter().any(|s| (s - q).abs().max() < 1e-12) {
                solutions.push(q);
            }
        }
    }
    if solutions.is_empty() {
        return Err(ModelError::Unreachable(format!(
            "the position ({:.4e}, {:.4e}, {:.4e}) m is at radius {rho:.4e} m from the base axis; the arm reaches radii with |d1 − ρ| ≤ d3, i.e. [{:.4}, {:.4}] m",
            p.x,
            p.y,
            p.z,
            (d1 - d3).max(0.0),
            d1 + d3
        )));
    }
    Ok(solutions)
}

#[cfg(test)]
mod option_tests {
    use super::*;
    use crate::numeric::NumericModel;

    fn rpr() -> NumericModel<3> {
        NumericModel::new(&Spec::study_rpr()).unwrap()
    }

    fn position_only() -> IkOptions {
        IkOptions {
            orientation: false,
            ..IkOptions::default()
        }
    }

    #[test]
    fn unusable_options_are_rejected_up_front_naming_the_option() {
        let m = rpr();
        let target = m.fkine(&SVector::<f64, 3>::new(0.3, 0.1, -0.4));
        let cases = [
            (
                "tolerance",
                IkOptions {
                    tolerance: 0.0,
                    ..position_only()
                },
            ),
            (
                "tolerance",
                IkOptions {
                    tolerance: -1.0,
                    ..position_only()
                },
            ),
            (
                "tolerance",
                IkOptions {
                    tolerance: f64::NAN,
                    ..position_only()
                },
            ),
            (
                "tolerance",
                IkOptions {
                    tolerance: f64::INFINITY,
                    ..position_only()
                },
            ),
            (
                "damping",
                IkOptions {
                    damping: f64::NAN,
                    ..position_only()
                },
            ),
            (
                "damping",
                IkOptions {
                    damping: -0.1,
                    ..position_only()
                },
            ),
            (
                "damping",
                IkOptions {
                    damping: f64::INFINITY,
                    ..position_only()
                },
            ),
            (
                "max_iterations",
                IkOptions {
                    max_iterations: 0,
                    ..position_only()
                },
            ),
        ];
        for (option, options) in cases {
            match solve_dls(&m, &target, &SVector::zeros(), &options) {
                Err(ModelError::InvalidParameter { name, message }) => {
                    assert_eq!(name, option, "{options:?}: {message}");
                }
                other => panic!("{options:?}: {other:?}"),
            }
        }
    }

    #[test]
    fn zero_damping_is_gauss_newton_and_still_converges() {
        // From q = 0 the arm's position Jacobian is singular (q3 = 0 puts
        // joint 3's lever along joint 1's radius): λ = 0 must grow past it.
        let m = rpr();
        let goal = SVector::<f64, 3>::new(0.3, 0.1, -0.4);
        let target = m.fkine(&goal);
        let options = IkOptions {
            damping: 0.0,
            ..position_only()
        };
        for start in [SVector::zeros(), SVector::<f64, 3>::new(0.2, 0.0, -0.2)] {
            let q = solve_dls(&m, &target, &start, &options).expect("converges");
            let reached = m.fkine(&q);
            let gap = (reached.fixed_view::<3, 1>(0, 3) - target.fixed_view::<3, 1>(0, 3)).norm();
            assert!(gap < options.tolerance, "from {start:?}: {gap:e}");
        }
    }

    #[test]
    fn a_tolerance_below_rounding_blames_the_tolerance_not_the_target() {
        // Reachable targets: the error falls to rounding (~1e-16 m) and
        // stops there (or, by luck, at exactly 0); 1e-300 can never be met
        // otherwise, and the error must say that the tolerance is the cause.
        let m = rpr();
        let options = IkOptions {
            tolerance: 1e-300,
            ..position_only()
        };
        let mut blamed = 0;
        for k in 0..20 {
            let x = k as f64 * 0.1;
            let goal = SVector::<f64, 3>::new(x.sin(), 0.05 + 0.01 * x, 0.3 + x.cos());
            let target = m.fkine(&goal);
            match solve_dls(&m, &target, &SVector::zeros(), &options) {
                Ok(q) => {
                    let reached = m.fkine(&q);
                    assert_eq!(
                        reached.fixed_view::<3, 1>(0, 3),
                        target.fixed_view::<3, 1>(0, 3)
                    );
                }
                Err(ModelError::InvalidParameter { name, message }) => {
                    assert_eq!(name, "tolerance", "{message}");
                    assert!(message.contains("rounding"), "{message}");
                    blamed += 1;
                }
                other => panic!("{goal:?}: {other:?}"),
            }
        }
        assert!(blamed > 0, "no search stopped at the rounding floor");
        // An unreachable target (2 m away; the arm reaches ≤ 0.64 m radius)
        // is still Unreachable.
        let mut far = m.fkine(&SVector::zeros());
        far[(0, 3)] = 2.0;
        let e = solve_dls(&m, &far, &SVector::zeros(), &position_only()).unwrap_err();
        assert!(
            matches!(
                e,
                ModelError::Unreachable(_) | ModelError::NotConverged { .. }
            ),
            "{e}"
        );
    }
}
