//! The numeric model's compiled kinematics (`KinematicModel`, behind
//! `RobotModel::fkine` and `RobotModel::jacobian`) against the generic
//! scalar algorithms the symbolic derivation uses, on random states of every
//! shipped robot and of test robots with a base and tool transform, prismatic
//! joints and general (URDF) axes, and the Jacobian against central finite
//! differences of the pose it returns; the world-axes CRBA behind
//! `RobotModel::mass_matrix` (`CompositeModel`) against the generic
//! link-frame CRBA the same way.

mod common;

use nalgebra::{Matrix3, SVector, Vector3};
use symdyn_model::{NumericModel, RobotModel, Spec, crba, jacobian, kinematics, toml_spec};

fn robot(stem: &str) -> Spec {
    let path = format!("{}/../robots/{stem}.toml", env!("CARGO_MANIFEST_DIR"));
    toml_spec::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// `ω` with `[ω]× = Ṙ Rᵀ` for the finite-difference `Ṙ`.
fn angular(r_dot: &Matrix3<f64>, r: &Matrix3<f64>) -> Vector3<f64> {
    let w = r_dot * r.transpose();
    Vector3::new(
        w[(2, 1)] - w[(1, 2)],
        w[(0, 2)] - w[(2, 0)],
        w[(1, 0)] - w[(0, 1)],
    ) / 2.0
}

fn check<const N: usize>(name: &str, spec: &Spec, seed: u64) {
    let model = NumericModel::<N>::new(spec).unwrap();
    let mut rng = common::rng(seed);
    for k in 0..5 {
        let q = common::random_vector::<N>(&mut rng, 3.0);
        let generic = kinematics::end_effector(model.chain(), &q).to_homogeneous();
        let err = common::max_abs(&(model.fkine(&q) - generic));
        assert!(err < 1e-12, "{name} #{k} fkine: {err:.3e}");
        let jac = model.jacobian(&q);
        let err = common::max_abs(&(jac - jacobian::jacobian(model.chain(), &q)));
        assert!(err < 1e-12, "{name} #{k} jacobian: {err:.3e}");
        let b = crba::mass_matrix(model.chain(), &q);
        let err = common::max_abs(&(model.mass_matrix(&q) - b)) / common::max_abs(&b);
        assert!(err < 1e-12, "{name} #{k} mass matrix: {err:.3e}");
        let h = 1e-6;
        for j in 0..N {
            let mut step = SVector::<f64, N>::zeros();
            step[j] = h;
            let (plus, minus) = (model.fkine(&(q + step)), model.fkine(&(q - step)));
            let d = (plus - minus) / (2.0 * h);
            let r = model.fkine(&q).fixed_view::<3, 3>(0, 0).into_owned();
            let v = d.fixed_view::<3, 1>(0, 3).into_owned();
            let w = angular(&d.fixed_view::<3, 3>(0, 0).into_owned(), &r);
            let column = jac.column(j);
            let err = (column.fixed_rows::<3>(0) - v)
                .amax()
                .max((column.fixed_rows::<3>(3) - w).amax());
            assert!(err < 1e-7, "{name} #{k} ∂T/∂q_{j}: {err:.3e}");
        }
    }
}

#[test]
fn shipped_robots() {
    check::<6>("puma560", &robot("puma560"), 41);
    check::<6>("stanford", &robot("stanford"), 42);
    check::<6>("general6", &robot("general6"), 43);
    check::<7>("general7", &robot("general7"), 44);
    check::<7>("panda", &robot("panda"), 45);
    check::<3>("rpr", &robot("rpr"), 46);
    check::<1>("pendulum", &robot("pendulum"), 47);
}

#[test]
fn test_robots() {
    check::<6>("puma_like", &common::puma_like(), 51);
    check::<7>("modified_seven", &common::modified_seven(), 52);
    check::<4>("urdf_style", &common::urdf_style(), 53);
}
