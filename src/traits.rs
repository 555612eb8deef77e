//! The trait impls of a derived robot, emitted as
//! `::symdyn::__impl_traits!(Type, N[, P][; no_derivatives])`.
//!
//! A macro in the facade rather than tokens from the derive, because whether
//! the traits exist depends on this crate's `std` feature, which the derive
//! cannot see: with `std` the macro delegates every method of
//! [`RobotModel`](crate::model::RobotModel) (and
//! [`RegressorModel`](crate::model::RegressorModel)) to the type's
//! generated associated functions; without it, it expands to nothing.

/// Implements the model traits by delegation (generated code only).
#[cfg(feature = "std")]
#[doc(hidden)]
#[macro_export]
macro_rules! __impl_traits {
    ($ty:ident, $n:literal) => {
        $crate::__impl_traits!(@robot $ty, $n, {
            #[inline]
            fn inverse_dynamics_derivatives(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
                qd: &$crate::nalgebra::SVector<f64, $n>,
                qdd: &$crate::nalgebra::SVector<f64, $n>,
            ) -> (
                $crate::nalgebra::SMatrix<f64, $n, $n>,
                $crate::nalgebra::SMatrix<f64, $n, $n>,
            ) {
                <$ty>::inverse_dynamics_derivatives(q, qd, qdd)
            }
            #[inline]
            fn forward_dynamics_derivatives(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
                qd: &$crate::nalgebra::SVector<f64, $n>,
                tau: &$crate::nalgebra::SVector<f64, $n>,
            ) -> (
                $crate::nalgebra::SMatrix<f64, $n, $n>,
                $crate::nalgebra::SMatrix<f64, $n, $n>,
                $crate::nalgebra::SMatrix<f64, $n, $n>,
            ) {
                <$ty>::forward_dynamics_derivatives(q, qd, tau)
            }
        });
    };
    // `skip(derivatives)`: the trait's default derivative methods.
    ($ty:ident, $n:literal; no_derivatives) => {
        $crate::__impl_traits!(@robot $ty, $n, {});
    };
    ($ty:ident, $n:literal, $p:literal) => {
        $crate::__impl_traits!($ty, $n);
        $crate::__impl_traits!(@regressor $ty, $n, $p);
    };
    ($ty:ident, $n:literal, $p:literal; no_derivatives) => {
        $crate::__impl_traits!($ty, $n; no_derivatives);
        $crate::__impl_traits!(@regressor $ty, $n, $p);
    };
    (@robot $ty:ident, $n:literal, { $($derivatives:tt)* }) => {
        #[automatically_derived]
        impl $crate::model::RobotModel<$n> for $ty {
            #[inline]
            fn fkine(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::Matrix4<f64> {
                <$ty>::fkine(q)
            }
            #[inline]
            fn jacobian(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::SMatrix<f64, 6, $n> {
                <$ty>::jacobian(q)
            }
            #[inline]
            fn jacobian_dot(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
                qd: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::SMatrix<f64, 6, $n> {
                <$ty>::jacobian_dot(q, qd)
            }
            #[inline]
            fn mass_matrix(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::SMatrix<f64, $n, $n> {
                <$ty>::mass_matrix(q)
            }
            #[inline]
            fn coriolis(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
                qd: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::SMatrix<f64, $n, $n> {
                <$ty>::coriolis(q, qd)
            }
            #[inline]
            fn gravity(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::SVector<f64, $n> {
                <$ty>::gravity(q)
            }
            #[inline]
            fn friction(
                &self,
                qd: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::SVector<f64, $n> {
                <$ty>::friction(qd)
            }
            #[inline]
            fn inverse_dynamics(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
                qd: &$crate::nalgebra::SVector<f64, $n>,
                qdd: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::SVector<f64, $n> {
                <$ty>::inverse_dynamics(q, qd, qdd)
            }
            #[inline]
            fn kinetic_energy(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
                qd: &$crate::nalgebra::SVector<f64, $n>,
            ) -> f64 {
                <$ty>::kinetic_energy(q, qd)
            }
            #[inline]
            fn potential_energy(&self, q: &$crate::nalgebra::SVector<f64, $n>) -> f64 {
                <$ty>::potential_energy(q)
            }
            #[inline]
            fn coriolis_torque(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
                qd: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::SVector<f64, $n> {
                <$ty>::coriolis_torque(q, qd)
            }
            #[inline]
            fn mass_matrix_inverse(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::SMatrix<f64, $n, $n> {
                <$ty>::mass_matrix_inverse(q)
            }
            /// The generated LDLᵀ forward dynamics; `Err` when a pivot of
            /// `B` vanishes (a non-finite `q̈`).
            #[inline]
            fn forward_dynamics(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
                qd: &$crate::nalgebra::SVector<f64, $n>,
                tau: &$crate::nalgebra::SVector<f64, $n>,
            ) -> ::core::result::Result<$crate::nalgebra::SVector<f64, $n>, $crate::model::ModelError>
            {
                let qdd = <$ty>::forward_dynamics(q, qd, tau);
                if qdd.iter().all(|x| x.is_finite()) {
                    Ok(qdd)
                } else {
                    Err($crate::model::ModelError::Singular($crate::__private::format!(
                        "the inertia matrix is not positive definite at q = {:?}",
                        q.as_slice()
                    )))
                }
            }
            $($derivatives)*
        }
    };
    (@regressor $ty:ident, $n:literal, $p:literal) => {
        #[automatically_derived]
        impl $crate::model::RegressorModel<$n, $p> for $ty {
            #[inline]
            fn regressor(
                &self,
                q: &$crate::nalgebra::SVector<f64, $n>,
                qd: &$crate::nalgebra::SVector<f64, $n>,
                qdd: &$crate::nalgebra::SVector<f64, $n>,
            ) -> $crate::nalgebra::SMatrix<f64, $n, $p> {
                <$ty>::regressor(q, qd, qdd)
            }
            #[inline]
            fn parameters(&self) -> $crate::nalgebra::SVector<f64, $p> {
                <$ty>::PARAMETERS
            }
        }
    };
}

/// Without `std` there are no model traits to implement.
#[cfg(not(feature = "std"))]
#[doc(hidden)]
#[macro_export]
macro_rules! __impl_traits {
    ($($t:tt)*) => {};
}
