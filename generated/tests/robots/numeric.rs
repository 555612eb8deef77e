//! Every generated function against the numeric model (the generic
//! algorithms run on `f64`) on 1000 seeded random states per robot.

use crate::common::{States, assert_close, assert_close_scalar, numeric, spec};
use symdyn::model::{RegressorModel, RobotModel, Spec};
use symdyn_robots::{General6, General7, Panda, Pendulum, Puma560, Puma560Rigid, Rpr, Stanford};

/// Relative tolerance against the numeric model.
const TOL: f64 = 1e-9;
const STATES: usize = 1000;

macro_rules! against_numeric {
    ($test:ident, $robot:ty, $n:literal, $p:literal, $spec:expr) => {
        #[test]
        fn $test() {
            let spec: Spec = $spec;
            let model = numeric::<$n>(&spec);
            let mut states = States::<$n>::new(&spec);
            assert_close(
                &<$robot>::PARAMETERS,
                &RegressorModel::<$n, $p>::parameters(&model),
                TOL,
                "parameters",
            );
            assert_eq!(<$robot>::DOF, $n);
            for i in 0..$n {
                assert_eq!(<$robot>::JOINT_NAMES[i], spec.joint_name(i));
                assert_eq!(<$robot>::JOINT_KINDS[i], spec.joints[i].kind);
                let limits = spec.joints[i].limits;
                assert_eq!(<$robot>::POSITION_LIMITS[i], limits.position);
                assert_eq!(<$robot>::VELOCITY_LIMITS[i], limits.velocity);
                assert_eq!(<$robot>::EFFORT_LIMITS[i], limits.effort);
            }
            for k in 0..STATES {
                let (q, qd, qdd) = states.next();
                let at = |f: &str| format!("{} {f}, state {k}: q = {q}", spec.name);
                assert_close(&<$robot>::fkine(&q), &model.fkine(&q), TOL, &at("fkine"));
                let (frames, reference) = (<$robot>::frames(&q), model.frame_poses(&q));
                for i in 0..$n {
                    assert_close(
                        &frames[i],
                        &reference[i],
                        TOL,
                        &at(&format!("frame {}", i + 1)),
                    );
                }
                assert_close(
                    &<$robot>::jacobian(&q),
                    &model.jacobian(&q),
                    TOL,
                    &at("jacobian"),
                );
                assert_close(
                    &<$robot>::jacobian_dot(&q, &qd),
                    &model.jacobian_dot(&q, &qd),
                    TOL,
                    &at("jacobian_dot"),
                );
                assert_close(
                    &<$robot>::mass_matrix(&q),
                    &model.mass_matrix(&q),
                    TOL,
                    &at("mass_matrix"),
                );
                assert_close(
                    &<$robot>::coriolis(&q, &qd),
                    &model.coriolis(&q, &qd),
                    TOL,
                    &at("coriolis"),
                );
                assert_close(
                    &<$robot>::gravity(&q),
                    &model.gravity(&q),
                    TOL,
                    &at("gravity"),
                );
                assert_close(
                    &<$robot>::friction(&qd),
                    &model.friction(&qd),
                    TOL,
                    &at("friction"),
                );
                assert_close(
                    &<$robot>::inverse_dynamics(&q, &qd, &qdd),
                    &model.inverse_dynamics(&q, &qd, &qdd),
                    TOL,
                    &at("inverse_dynamics"),
                );
                assert_close_scalar(
                    <$robot>::kinetic_energy(&q, &qd),
                    model.kinetic_energy(&q, &qd),
                    TOL,
                    &at("kinetic_energy"),
                );
                assert_close_scalar(
                    <$robot>::potential_energy(&q),
                    model.potential_energy(&q),
                    TOL,
                    &at("potential_energy"),
                );
                assert_close(
                    &<$robot>::regressor(&q, &qd, &qdd),
                    &RegressorModel::<$n, $p>::regressor(&model, &q, &qd, &qdd),
                    TOL,
                    &at("regressor"),
                );
            }
        }
    };
}

against_numeric!(rpr_matches_the_numeric_model, Rpr, 3, 30, Spec::study_rpr());
against_numeric!(
    pendulum_matches_the_numeric_model,
    Pendulum,
    1,
    10,
    spec("pendulum")
);
against_numeric!(
    puma560_matches_the_numeric_model,
    Puma560,
    6,
    60,
    spec("puma560")
);
against_numeric!(
    puma560_rigid_matches_the_numeric_model,
    Puma560Rigid,
    6,
    60,
    spec("puma560_nodrive")
);
against_numeric!(
    stanford_matches_the_numeric_model,
    Stanford,
    6,
    60,
    spec("stanford")
);
against_numeric!(panda_matches_the_numeric_model, Panda, 7, 70, spec("panda"));
against_numeric!(
    general6_matches_the_numeric_model,
    General6,
    6,
    60,
    spec("general6")
);
against_numeric!(
    general7_matches_the_numeric_model,
    General7,
    7,
    70,
    spec("general7")
);
