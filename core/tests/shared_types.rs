//! The spatial helpers against the textbook formulas they rewrite, the DOF
//! dispatch and the operation count's arithmetic.

use nalgebra::{Matrix3, Vector3};
use symdyn_core::spatial::{
    motion_axis, parallel_axis_shift, rotate_symmetric, skew, skew_commutator,
};
use symdyn_core::{JointKind, MAX_DOF, OpCount, with_dof};

#[test]
fn skew_is_the_cross_product() {
    let (v, w) = (Vector3::new(0.3, -1.2, 2.0), Vector3::new(-0.7, 0.4, 1.1));
    assert!((skew(&v) * w - v.cross(&w)).norm() < 1e-15);
}

#[test]
fn parallel_axis_shift_matches_the_skew_product_form() {
    // A body of mass m with first moment h and inertia I about its origin,
    // seen from a point at −p: I_O = I − [h]×[p]× − [p]×[h]× − m [p]×[p]×
    // (Featherstone 2.63 written with the first moment).
    let m = 2.5;
    let h = Vector3::new(0.1, -0.3, 0.2);
    let i = Matrix3::new(0.4, 0.01, -0.02, 0.01, 0.3, 0.03, -0.02, 0.03, 0.2);
    let p = Vector3::new(0.5, 0.2, -0.4);
    let (h_o, i_o) = parallel_axis_shift(m, &h, &i, &p);
    let expected = i - skew(&h) * skew(&p) - skew(&p) * skew(&h) - skew(&p) * skew(&p) * m;
    assert!((h_o - (h + p * m)).norm() < 1e-15);
    assert!((i_o - expected).norm() < 1e-14, "{i_o} vs {expected}");
}

#[test]
fn symmetric_shortcuts_match_the_full_products() {
    // A rotation (unit quaternion) and a symmetric inertia, not aligned.
    let r = nalgebra::UnitQuaternion::from_euler_angles(0.3, -1.1, 2.4)
        .to_rotation_matrix()
        .into_inner();
    let i = Matrix3::new(0.4, 0.01, -0.02, 0.01, 0.3, 0.03, -0.02, 0.03, 0.2);
    let omega = Vector3::new(0.7, -0.2, 1.3);
    let rotated = rotate_symmetric(&r, &i);
    assert!((rotated - r * i * r.transpose()).norm() < 1e-15);
    assert_eq!(rotated, rotated.transpose());
    let commutator = skew_commutator(&omega, &i);
    assert!((commutator - (skew(&omega) * i - i * skew(&omega))).norm() < 1e-15);
    assert_eq!(commutator, commutator.transpose());
}

#[test]
fn motion_axes_move_a_point_as_the_joint_does() {
    // A revolute joint about z through p moves the point x with velocity
    // z × (x − p) = v + ω × x.
    let z = Vector3::new(0.0, 0.6, 0.8);
    let p = Vector3::new(1.0, -2.0, 0.5);
    let x = Vector3::new(0.3, 0.4, -0.1);
    let (omega, v) = motion_axis(JointKind::Revolute, &z, &p);
    assert!((v + omega.cross(&x) - z.cross(&(x - p))).norm() < 1e-15);
    let (omega, v) = motion_axis(JointKind::Prismatic, &z, &p);
    assert_eq!((omega, v), (Vector3::zeros(), z));
}

#[test]
fn with_dof_reaches_every_supported_const() {
    for dof in 0..=MAX_DOF + 1 {
        let n = with_dof!(dof, N => [(); N].len(), _ => usize::MAX);
        let expected = if (1..=MAX_DOF).contains(&dof) {
            dof
        } else {
            usize::MAX
        };
        assert_eq!(n, expected);
    }
}

#[test]
fn op_counts_add_and_print() {
    let a = OpCount {
        add: 2,
        mul: 3,
        ..OpCount::ZERO
    };
    let b = OpCount {
        add: 1,
        div: 1,
        trig: 2,
        ..OpCount::ZERO
    };
    let total: OpCount = [a, b].into_iter().sum();
    assert_eq!(
        total,
        OpCount {
            add: 3,
            mul: 3,
            div: 1,
            trig: 2,
            ..OpCount::ZERO
        }
    );
    assert_eq!(total.to_string(), "3 mul + 3 add + 1 div + 2 trig");
    assert_eq!(OpCount::default(), OpCount::ZERO);
}
