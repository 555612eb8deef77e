//! The numeric model's compiled kinematics (`KinematicModel`, behind
//! `RobotModel::fkine` and `RobotModel::jacobian`) against the generic
//! scalar algorithms the symbolic derivation uses, on random states of every
//! shipped robot and of test robots with a base and tool transform, prismatic
//! joints and general (URDF) axes, and the Jacobian against central finite
//! differences of the pose it returns; the local-frame CRBA behind
//! `RobotModel::mass_matrix` (`CompositeModel`) against the generic
//! link-frame CRBA the same way, and the composite-moment gravity behind
//! `RobotModel::gravity` (and the generated `g`) against `RNE(q, 0, 0)`,
//! and the grouped inertial parameters (`grouping.rs`, behind every
//! generated joint-space quantity) against the physical links: the same
//! τ, B, g and kinetic energy, and a potential energy a constant apart:
//! standard and modified DH (general7,
//! modified_seven), prismatic joints (stanford, rpr, modified_seven,
//! urdf_style), armature (puma560, puma_like, urdf_turns), full inertias and
//! twists off `{0, ±π/2}` (general6, general7), and URDF axes along `±x`,
//! `±y`, `−z` and off the principal axes behind origins that are exact
//! signed permutations or general rotations (urdf_style, urdf_turns).

use crate::common;

use nalgebra::{Matrix3, SVector, Vector3};
use symdyn_model::{
    Drive, Geometry, Joint, JointKind, Link, NumericModel, RobotModel, Spec, Transform, crba,
    energy, gravity, grouping, jacobian, kinematics, rne, toml_spec,
};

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
        let runs = kinematics::end_effector_in_runs(model.chain(), &q).to_homogeneous();
        let err = common::max_abs(&(runs - generic));
        assert!(err < 1e-12, "{name} #{k} fkine in balanced runs: {err:.3e}");
        let jac = model.jacobian(&q);
        let err = common::max_abs(&(jac - jacobian::jacobian(model.chain(), &q)));
        assert!(err < 1e-12, "{name} #{k} jacobian: {err:.3e}");
        let zero = SVector::<f64, N>::zeros();
        let g = rne::rne(model.chain(), &q, &zero, &zero, true);
        for (what, value) in [
            (
                "composite-moment gravity",
                gravity::gravity_torques(model.chain(), &q),
            ),
            ("numeric gravity", model.gravity(&q)),
        ] {
            let err = common::max_abs(&(value - g)) / common::max_abs(&g).max(1.0);
            assert!(
                err < 1e-12,
                "{name} #{k} {what} against RNE(q, 0, 0): {err:.3e}"
            );
        }
        let b = crba::mass_matrix(model.chain(), &q);
        let err = common::max_abs(&(model.mass_matrix(&q) - b)) / common::max_abs(&b);
        assert!(err < 1e-12, "{name} #{k} mass matrix: {err:.3e}");
        let mut grouped = model.chain().clone();
        grouped.links = grouping::grouped_links(model.chain());
        let (qd, qdd) = (
            common::random_vector::<N>(&mut rng, 2.0),
            common::random_vector::<N>(&mut rng, 5.0),
        );
        let tau = rne::rne(model.chain(), &q, &qd, &qdd, true);
        for (what, physical, value) in [
            ("τ", tau, rne::rne(&grouped, &q, &qd, &qdd, true)),
            ("g", g, gravity::gravity_torques(&grouped, &q)),
        ] {
            let err = common::max_abs(&(value - physical)) / common::max_abs(&physical).max(1.0);
            assert!(err < 1e-12, "{name} #{k} grouped {what}: {err:.3e}");
        }
        let err = common::max_abs(&(crba::mass_matrix(&grouped, &q) - b)) / common::max_abs(&b);
        assert!(err < 1e-12, "{name} #{k} grouped mass matrix: {err:.3e}");
        // The grouped links carry the same kinetic energy, and a potential
        // energy that differs by what reached the base: a constant.
        let t = energy::kinetic_energy(model.chain(), &q, &qd);
        let err = (energy::kinetic_energy(&grouped, &q, &qd) - t).abs() / t.max(1.0);
        assert!(err < 1e-12, "{name} #{k} grouped kinetic energy: {err:.3e}");
        let q0 = SVector::<f64, N>::zeros();
        let shift = |q: &SVector<f64, N>| {
            energy::potential_energy(&grouped, q) - energy::potential_energy(model.chain(), q)
        };
        let err = (shift(&q) - shift(&q0)).abs();
        assert!(
            err < 1e-12,
            "{name} #{k} grouped potential energy: {err:.3e}"
        );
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

/// A URDF-style arm whose joint axes need every kind of turn onto `z`
/// (`x`, `−z`, `−y`, a general unit axis, `z`), behind origins that are
/// exact quarter turns, the identity or general rotations, with a prismatic
/// joint, armature on every joint and full link inertias.
fn urdf_turns() -> Spec {
    let quarter_z = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let minus_quarter_x = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]];
    let identity = Transform::IDENTITY.rotation;
    let joints = [
        (
            JointKind::Revolute,
            [1.0, 0.0, 0.0],
            Transform {
                rotation: quarter_z,
                translation: [0.0, 0.0, 0.3],
            },
        ),
        (
            JointKind::Revolute,
            [0.0, 0.0, -1.0],
            Transform {
                rotation: identity,
                translation: [0.1, 0.0, 0.25],
            },
        ),
        (
            JointKind::Prismatic,
            [0.0, -1.0, 0.0],
            Transform::from_rpy([0.3, -0.2, 0.5], [0.0, 0.2, 0.05]),
        ),
        (
            JointKind::Revolute,
            [0.48, -0.6, 0.64],
            Transform::from_rpy([-0.4, 0.1, 0.2], [0.05, -0.1, 0.2]),
        ),
        (
            JointKind::Revolute,
            [0.0, 0.0, 1.0],
            Transform {
                rotation: minus_quarter_x,
                translation: [0.0, 0.15, 0.1],
            },
        ),
    ];
    let mut spec = Spec::new("urdf_turns");
    spec.base = Transform::from_rpy([0.2, 0.0, -0.1], [0.0, 0.1, 0.0]);
    spec.joints = joints
        .into_iter()
        .enumerate()
        .map(|(i, (kind, axis, origin))| Joint {
            name: Some(format!("j{i}")),
            kind,
            geometry: Geometry::Axis { origin, axis },
            limits: Default::default(),
            drive: Drive {
                armature: 0.05 * (i + 1) as f64,
                ..Drive::default()
            },
            link: {
                let mut l = Link::solid_box(
                    2.0 - 0.3 * i as f64,
                    [0.03, -0.02 * i as f64, 0.08],
                    [0.1, 0.07, 0.25],
                );
                for (r, c, v) in [(0, 1, 0.0004), (0, 2, -0.0003), (1, 2, 0.0005)] {
                    l.inertia[r][c] = v;
                    l.inertia[c][r] = v;
                }
                l
            },
        })
        .collect();
    spec
}

#[test]
fn test_robots() {
    check::<6>("puma_like", &common::puma_like(), 51);
    check::<7>("modified_seven", &common::modified_seven(), 52);
    check::<4>("urdf_style", &common::urdf_style(), 53);
    check::<5>("urdf_turns", &urdf_turns(), 54);
}

/// A rotation typed with eight digits passes validation (|RᵀR − I| ≤ 1e-6)
/// without being orthonormal to rounding: the chain takes the nearest
/// rotation, so that every algorithm (the RNE's source-axes offsets, the
/// ABA's destination-axes ones, `Rᵀ` as the inverse) describes the same
/// rigid transform, and inverse and forward dynamics stay each other's
/// inverse to rounding.
#[test]
fn a_nearly_orthonormal_rotation_is_taken_as_the_nearest_rotation() {
    let mut spec = urdf_turns();
    let Geometry::Axis { origin, .. } = &mut spec.joints[3].geometry else {
        panic!("urdf_turns has axis joints");
    };
    for row in origin.rotation.iter_mut() {
        for x in row.iter_mut() {
            *x = (*x * 1e8).round() / 1e8;
        }
    }
    let model = NumericModel::<5>::new(&spec).expect("within the validation tolerance");
    check::<5>("urdf_turns, eight digits", &spec, 55);
    let mut rng = common::rng(56);
    for k in 0..5 {
        let q = common::random_vector::<5>(&mut rng, 3.0);
        let qd = common::random_vector::<5>(&mut rng, 2.0);
        let qdd = common::random_vector::<5>(&mut rng, 2.0);
        let tau = rne::rne(model.chain(), &q, &qd, &qdd, true);
        let back = model.aba(&q, &qd, &tau);
        let err = common::max_abs(&(back - qdd));
        assert!(err < 1e-10, "#{k}: ABA(RNE(q̈)) − q̈ = {err:.3e}");
    }
}
