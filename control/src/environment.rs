//! The contact environment: a compliant planar surface.
//!
//! Sign convention (Siciliano et al., ch. 9): `h_e` is the wrench the end
//! effector exerts **on the environment**, so the manipulator dynamics read
//! B q̈ + C q̇ + g = τ − Jᵀ h_e, and a force sensor at the wrist reads `h_e`.
//! For the surface model f_e = K (x_e − x_r) along the normal while the end
//! effector penetrates, which is the elastic model of Siciliano eq. (9.23).

use nalgebra::{Unit, Vector3, Vector6};
use std::fmt;

/// An infinite plane that pushes back, along its normal, on an end effector
/// that has moved behind it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanarSurface {
    /// A point of the undeformed surface (its rest position x_r).
    pub point: Vector3<f64>,
    /// Unit normal pointing out of the surface into free space.
    pub normal: Unit<Vector3<f64>>,
    /// Stiffness K [N/m] (> 0).
    pub stiffness: f64,
    /// Damping [N s/m] (>= 0), active only while penetrating and only as long
    /// as the total normal force still pushes (a surface never pulls).
    pub damping: f64,
}

/// A surface whose parameters make no physical sense.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceError(pub String);

impl fmt::Display for SurfaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "planar surface: {}", self.0)
    }
}

impl std::error::Error for SurfaceError {}

impl PlanarSurface {
    /// A surface through `point` with outward `normal` (any non-zero length),
    /// stiffness `stiffness` and no damping.
    pub fn new(
        point: Vector3<f64>,
        normal: Vector3<f64>,
        stiffness: f64,
    ) -> Result<Self, SurfaceError> {
        PlanarSurface {
            point,
            normal: Unit::new_unchecked(normal),
            stiffness,
            damping: 0.0,
        }
        .with_damping(0.0)
    }

    /// The same surface with damping `damping`; checks every field.
    pub fn with_damping(self, damping: f64) -> Result<Self, SurfaceError> {
        if !self.point.iter().all(|v| v.is_finite()) {
            return Err(SurfaceError(format!(
                "point {:?} is not finite",
                self.point
            )));
        }
        let n = self.normal.into_inner();
        let norm = n.norm();
        if !(norm.is_finite() && norm > 1e-12) {
            return Err(SurfaceError(format!("normal {n:?} has no direction")));
        }
        if !(self.stiffness.is_finite() && self.stiffness > 0.0) {
            return Err(SurfaceError(format!(
                "stiffness {} must be finite and > 0",
                self.stiffness
            )));
        }
        if !(damping.is_finite() && damping >= 0.0) {
            return Err(SurfaceError(format!(
                "damping {damping} must be finite and >= 0"
            )));
        }
        Ok(PlanarSurface {
            normal: Unit::new_normalize(n),
            damping,
            ..self
        })
    }

    /// Penetration depth of the point `p` (positive behind the surface).
    pub fn penetration(&self, p: &Vector3<f64>) -> f64 {
        (self.point - p).dot(&self.normal)
    }

    /// The wrench `h_e = [f; μ]` the end effector at `p` with linear
    /// velocity `v` exerts on the surface (zero out of contact; no moment,
    /// the contact is a point at the end-effector origin).
    pub fn wrench(&self, p: &Vector3<f64>, v: &Vector3<f64>) -> Vector6<f64> {
        let delta = self.penetration(p);
        if delta <= 0.0 {
            return Vector6::zeros();
        }
        // Normal push of the surface on the end effector: K δ + D δ̇.
        let delta_dot = -v.dot(&self.normal);
        let push = (self.stiffness * delta + self.damping * delta_dot).max(0.0);
        let f = -self.normal.into_inner() * push;
        Vector6::new(f.x, f.y, f.z, 0.0, 0.0, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrench_is_the_elastic_model_while_penetrating() {
        let s = PlanarSurface::new(
            Vector3::new(0.0, 0.0, 0.5),
            Vector3::new(0.0, 0.0, 2.0),
            500.0,
        )
        .unwrap();
        // Above the surface: no force.
        assert_eq!(
            s.wrench(&Vector3::new(0.3, 0.1, 0.51), &Vector3::zeros()),
            Vector6::zeros()
        );
        // 1 cm below: h_e = K (x_e − x_r) along z, i.e. −5 N (pushing down on the surface).
        let h = s.wrench(&Vector3::new(0.3, 0.1, 0.49), &Vector3::zeros());
        assert!((h[2] - 500.0 * (0.49 - 0.5)).abs() < 1e-12);
        assert_eq!((h[0], h[1], h[3], h[4], h[5]), (0.0, 0.0, 0.0, 0.0, 0.0));
    }

    #[test]
    fn damping_acts_only_in_contact_and_never_pulls() {
        let s = PlanarSurface::new(Vector3::zeros(), Vector3::z(), 100.0)
            .unwrap()
            .with_damping(10.0)
            .unwrap();
        let p = Vector3::new(0.0, 0.0, -0.01);
        // Moving further in: the surface pushes harder, K δ + D δ̇ = 1 + 1 N.
        let h = s.wrench(&p, &Vector3::new(0.0, 0.0, -0.1));
        assert!((h[2] + 2.0).abs() < 1e-12);
        // Leaving fast: the damping term would pull; the force is clamped to 0.
        assert_eq!(s.wrench(&p, &Vector3::new(0.0, 0.0, 1.0))[2], 0.0);
        // Out of contact: damping does nothing.
        assert_eq!(
            s.wrench(&Vector3::new(0.0, 0.0, 0.01), &Vector3::new(0.0, 0.0, -1.0)),
            Vector6::zeros()
        );
    }

    #[test]
    fn bad_parameters_are_named() {
        let e = PlanarSurface::new(Vector3::zeros(), Vector3::zeros(), 1.0).unwrap_err();
        assert!(e.to_string().contains("normal"), "{e}");
        let e = PlanarSurface::new(Vector3::zeros(), Vector3::z(), -1.0).unwrap_err();
        assert!(e.to_string().contains("stiffness"), "{e}");
        let e = PlanarSurface::new(Vector3::zeros(), Vector3::z(), 1.0)
            .unwrap()
            .with_damping(f64::NAN)
            .unwrap_err();
        assert!(e.to_string().contains("damping"), "{e}");
        let e = PlanarSurface::new(Vector3::new(f64::INFINITY, 0.0, 0.0), Vector3::z(), 1.0)
            .unwrap_err();
        assert!(e.to_string().contains("point"), "{e}");
    }
}
