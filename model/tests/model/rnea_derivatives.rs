//! The analytical RNEA derivatives (`symdyn_model::rnea_derivatives`, used by
//! `NumericModel::inverse_dynamics_derivatives`) against an independent
//! computation: the plain link-frame RNE run on dual numbers seeded with the
//! `N` joint positions, then the `N` velocities (exact forward-mode
//! derivatives, no shared formula), on random states of every shipped robot
//! (standard and modified DH, prismatic joints, general URDF axes). The `τ`
//! the world-frame recursion returns must also be the link-frame RNE's.

use crate::common;

use nalgebra::{SMatrix, SVector};
use symdyn_model::chain::ChainLink;
use symdyn_model::{Chain, Dual, NumericModel, Spec, rne, rnea_derivatives, toml_spec};

fn robot(stem: &str) -> Spec {
    let path = format!("{}/../robots/{stem}.toml", env!("CARGO_MANIFEST_DIR"));
    toml_spec::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// `(∂τ/∂q, ∂τ/∂q̇)` of the rigid-body RNE by two dual-number passes.
fn dual_derivatives<const N: usize>(
    spec: &Spec,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    qdd: &SVector<f64, N>,
) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
    let chain = Chain::<Dual<N>, N>::from_spec(spec).unwrap();
    let seeded =
        |x: &SVector<f64, N>| SVector::<Dual<N>, N>::from_fn(|i, _| Dual::variable(x[i], i));
    let constant = |x: &SVector<f64, N>| x.map(Dual::constant);
    let by_q = rne::rne(&chain, &seeded(q), &constant(qd), &constant(qdd), true);
    let by_qd = rne::rne(&chain, &constant(q), &seeded(qd), &constant(qdd), true);
    (
        SMatrix::from_fn(|i, j| by_q[i].eps[j]),
        SMatrix::from_fn(|i, j| by_qd[i].eps[j]),
    )
}

/// The chain with every link as its 10 parameters only (what the regressor
/// builds), without the centre of mass and centroidal inertia.
fn first_moment_form<const N: usize>(chain: &Chain<f64, N>) -> Chain<f64, N> {
    let mut parameters_only = chain.clone();
    for link in &mut parameters_only.links {
        *link = ChainLink::from_parameters(&link.parameters());
    }
    parameters_only
}

fn assert_close<const R: usize, const C: usize>(
    what: &str,
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
) {
    let scale = common::max_abs(b).max(1.0);
    let err = common::max_abs(&(a - b));
    assert!(
        err <= 1e-10 * scale,
        "{what}: error {err:.3e} (scale {scale:.3e})\n{a}\n{b}"
    );
}

fn check<const N: usize>(name: &str, spec: &Spec, seed: u64) {
    let model = NumericModel::<N>::new(spec).unwrap();
    let mut rng = common::rng(seed);
    for k in 0..4 {
        let q = common::random_vector::<N>(&mut rng, 3.0);
        let qd = common::random_vector::<N>(&mut rng, 2.0);
        let qdd = common::random_vector::<N>(&mut rng, 3.0);
        let (tau, d_q, d_qd) = rnea_derivatives::rnea_derivatives(model.chain(), &q, &qd, &qdd);
        let (dual_q, dual_qd) = dual_derivatives(spec, &q, &qd, &qdd);
        assert_close(&format!("{name} #{k} τ"), &tau, &model.rne(&q, &qd, &qdd));
        assert_close(&format!("{name} #{k} ∂τ/∂q"), &d_q, &dual_q);
        assert_close(&format!("{name} #{k} ∂τ/∂q̇ (rigid)"), &d_qd, &dual_qd);
        // The first-moment form (links given as parameters, no centre of
        // mass), which the world inertia takes when `centroidal` is absent.
        let (tau_p, d_q_p, d_qd_p) =
            rnea_derivatives::rnea_derivatives(&first_moment_form(model.chain()), &q, &qd, &qdd);
        assert_close(
            &format!("{name} #{k} τ (first moments)"),
            &tau_p,
            &model.rne(&q, &qd, &qdd),
        );
        assert_close(
            &format!("{name} #{k} ∂τ/∂q (first moments)"),
            &d_q_p,
            &dual_q,
        );
        assert_close(
            &format!("{name} #{k} ∂τ/∂q̇ (first moments)"),
            &d_qd_p,
            &dual_qd,
        );
        // The model's derivative adds exactly the viscous friction on the diagonal.
        let (model_q, model_qd) = model.inverse_dynamics_derivatives(&q, &qd, &qdd);
        let viscous = SMatrix::<f64, N, N>::from_diagonal(&SVector::from_fn(|i, _| {
            spec.joints[i].drive.viscous
        }));
        assert_close(&format!("{name} #{k} model ∂τ/∂q"), &model_q, &dual_q);
        assert_close(
            &format!("{name} #{k} model ∂τ/∂q̇"),
            &model_qd,
            &(dual_qd + viscous),
        );
    }
}

#[test]
fn shipped_robots_agree_with_dual_numbers() {
    check::<6>("puma560", &robot("puma560"), 11);
    check::<6>("puma560_nodrive", &robot("puma560_nodrive"), 12);
    check::<6>("stanford", &robot("stanford"), 13);
    check::<6>("general6", &robot("general6"), 14);
    check::<7>("general7", &robot("general7"), 15);
    check::<7>("panda", &robot("panda"), 16);
    check::<3>("rpr", &robot("rpr"), 17);
    check::<1>("pendulum", &robot("pendulum"), 18);
}

#[test]
fn test_robots_agree_with_dual_numbers() {
    check::<6>("puma_like", &common::puma_like(), 21);
    check::<7>("modified_seven", &common::modified_seven(), 22);
    check::<4>("urdf_style", &common::urdf_style(), 23);
}

/// The world-frame recursion with the robot's own base pose moved must
/// give the same joint-space derivatives (they do not depend on where the
/// world origin is), checked on the Stanford arm (prismatic joint).
#[test]
fn derivatives_do_not_depend_on_the_world_origin() {
    let spec = robot("stanford");
    let mut moved = spec.clone();
    moved.base = symdyn_model::Transform::translation([3.0, -2.0, 1.5]);
    let (a, b) = (
        NumericModel::<6>::new(&spec).unwrap(),
        NumericModel::<6>::new(&moved).unwrap(),
    );
    let mut rng = common::rng(31);
    let q = common::random_vector::<6>(&mut rng, 2.0);
    let qd = common::random_vector::<6>(&mut rng, 2.0);
    let qdd = common::random_vector::<6>(&mut rng, 2.0);
    let (aq, aqd) = a.inverse_dynamics_derivatives(&q, &qd, &qdd);
    let (bq, bqd) = b.inverse_dynamics_derivatives(&q, &qd, &qdd);
    assert_close("∂τ/∂q", &bq, &aq);
    assert_close("∂τ/∂q̇", &bqd, &aqd);
}
