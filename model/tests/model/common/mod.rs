//! Robots and random states shared by the integration tests.
#![allow(dead_code)]

use nalgebra::SVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_model::{
    Angle, BodyAxis, Convention, Drive, Geometry, Joint, JointKind, Link, Spec, Transform,
};

/// A Puma-560-like 6-DoF standard-DH arm with physical (box/cylinder) links
/// and drive terms.
pub fn puma_like() -> Spec {
    let pi2 = Angle::pi_times(1, 2);
    let npi2 = Angle::pi_times(-1, 2);
    let z = Angle::ZERO;
    let r = JointKind::Revolute;
    let mut spec = Spec::new("puma_like");
    spec.base = Transform::translation([0.0, 0.0, 0.6]);
    spec.tool = Transform::translation([0.0, 0.0, 0.1]);
    spec.joints = vec![
        Joint::dh(
            r,
            z,
            0.0,
            0.0,
            pi2,
            Link::cylinder(5.0, [0.0, 0.05, 0.0], 0.08, 0.3, BodyAxis::Y),
        ),
        Joint::dh(
            r,
            z,
            0.0,
            0.4318,
            z,
            Link::solid_box(17.4, [-0.3638, 0.006, 0.2275], [0.45, 0.1, 0.1]),
        ),
        Joint::dh(
            r,
            z,
            0.15005,
            0.0203,
            npi2,
            Link::solid_box(4.8, [-0.0203, -0.0141, 0.07], [0.08, 0.1, 0.25]),
        ),
        Joint::dh(
            r,
            z,
            0.4318,
            0.0,
            pi2,
            Link::cylinder(0.82, [0.0, 0.019, 0.0], 0.04, 0.1, BodyAxis::Y),
        ),
        Joint::dh(
            r,
            z,
            0.0,
            0.0,
            npi2,
            Link::sphere(0.34, [0.0, 0.0, 0.0], 0.04),
        ),
        Joint::dh(
            r,
            z,
            0.0,
            0.0,
            z,
            Link::cylinder(0.09, [0.0, 0.0, 0.032], 0.03, 0.02, BodyAxis::Z),
        ),
    ];
    for (i, j) in spec.joints.iter_mut().enumerate() {
        j.drive = Drive {
            armature: 0.1 + 0.05 * i as f64,
            viscous: 0.5,
            coulomb: [0.3, -0.4],
        };
    }
    spec
}

/// A 7-DoF modified-DH arm (Panda's kinematics) with a prismatic joint
/// swapped in to exercise the modified-prismatic placement.
pub fn modified_seven() -> Spec {
    let pi2 = Angle::pi_times(1, 2);
    let npi2 = Angle::pi_times(-1, 2);
    let z = Angle::ZERO;
    let r = JointKind::Revolute;
    let mut spec = Spec::new("modified_seven");
    spec.convention = Convention::Modified;
    spec.gravity = [0.3, -0.2, -9.81];
    let rows = [
        (r, z, 0.333, 0.0, z),
        (r, z, 0.0, 0.0, npi2),
        (r, Angle::radians(0.3), 0.316, 0.0, pi2),
        (JointKind::Prismatic, Angle::radians(0.4), 0.2, 0.0825, pi2),
        (r, z, 0.384, -0.0825, npi2),
        (r, z, 0.0, 0.0, pi2),
        (r, z, 0.0, 0.088, pi2),
    ];
    spec.joints = rows
        .iter()
        .enumerate()
        .map(|(i, &(kind, theta, d, a, alpha))| {
            let m = 3.0 - 0.3 * i as f64;
            let com = [0.01 * i as f64, -0.02, 0.05 - 0.01 * i as f64];
            let mut link = Link::solid_box(m, com, [0.1, 0.12 + 0.01 * i as f64, 0.2]);
            link.inertia[0][1] = 0.001;
            link.inertia[1][0] = 0.001;
            Joint::dh(kind, theta, d, a, alpha, link)
        })
        .collect();
    spec
}

/// A 4-DoF URDF-style chain with general axes and rotated origins.
pub fn urdf_style() -> Spec {
    let mut spec = Spec::new("urdf_style");
    let axes = [
        [0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0],
        [0.6, 0.0, 0.8],
        [0.0, -1.0, 0.0],
    ];
    let kinds = [
        JointKind::Revolute,
        JointKind::Revolute,
        JointKind::Prismatic,
        JointKind::Revolute,
    ];
    spec.base = Transform::from_rpy([0.1, -0.2, 0.3], [0.1, 0.0, 0.2]);
    spec.tool = Transform::from_rpy([0.0, 0.5, 0.0], [0.0, 0.05, 0.1]);
    spec.joints = (0..4)
        .map(|i| Joint {
            name: Some(format!("j{i}")),
            kind: kinds[i],
            geometry: Geometry::Axis {
                origin: Transform::from_rpy(
                    [0.2 * i as f64, 0.1, -0.3],
                    [0.05, 0.1 * i as f64, 0.3],
                ),
                axis: axes[i],
            },
            limits: Default::default(),
            drive: Drive::default(),
            link: {
                let mut l = Link::solid_box(1.0 + i as f64, [0.02, -0.03, 0.1], [0.1, 0.08, 0.3]);
                l.inertia[1][2] = -0.002;
                l.inertia[2][1] = -0.002;
                l
            },
        })
        .collect();
    spec
}

/// A seeded random state in [-lim, lim].
pub fn random_vector<const N: usize>(rng: &mut ChaCha8Rng, lim: f64) -> SVector<f64, N> {
    SVector::from_fn(|_, _| rng.random_range(-lim..lim))
}

/// A seeded generator.
pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// Largest absolute entry of a difference.
pub fn max_abs<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> f64 {
    m.abs().max()
}
