//! The numeric reference model: the generic algorithms on `f64`.

use nalgebra::{Matrix4, SMatrix, SVector};

use crate::chain::{Chain, ChainLink, PARAMS_PER_LINK};
use crate::error::ModelError;
use crate::kinematic_model::KinematicModel;
use crate::kinematics::{Kinematics, forward_kinematics};
use crate::local_crba::CompositeModel;
use crate::robot_model::{RegressorModel, RobotModel};
use crate::spec::Spec;
use crate::{aba, cholesky, coriolis, energy, gravity, jacobian, rne, rnea_derivatives};

/// An `N`-joint robot evaluated numerically. Built once from a [`Spec`]
/// (validated); every method is fixed-size and allocation-free.
#[derive(Clone, Debug)]
pub struct NumericModel<const N: usize> {
    chain: Chain<f64, N>,
    /// The chain's constant placements, compiled for FK and the Jacobian.
    kinematic: KinematicModel<N>,
    /// The chain's constant inertias and joint-to-joint placements, compiled for `B`.
    composite: CompositeModel<N>,
    spec: Spec,
}

impl<const N: usize> NumericModel<N> {
    /// Validate the spec and compile it; `Err` when invalid or when `N` is
    /// not its DOF.
    pub fn new(spec: &Spec) -> Result<Self, ModelError> {
        spec.validate()?;
        let chain = Chain::from_spec(spec)?;
        Ok(NumericModel {
            kinematic: KinematicModel::new(&chain),
            composite: CompositeModel::new(&chain),
            chain,
            spec: spec.clone(),
        })
    }

    /// The chain the algorithms run on.
    pub fn chain(&self) -> &Chain<f64, N> {
        &self.chain
    }

    /// The spec it was built from (names, limits).
    pub fn spec(&self) -> &Spec {
        &self.spec
    }

    /// All frames at `q`.
    pub fn kinematics(&self, q: &SVector<f64, N>) -> Kinematics<f64, N> {
        forward_kinematics(&self.chain, q)
    }

    /// World pose of every link frame.
    pub fn frame_poses(&self, q: &SVector<f64, N>) -> [Matrix4<f64>; N] {
        self.kinematics(q).links.map(|p| p.to_homogeneous())
    }

    /// Geometric Jacobian of link `link`'s centre of mass.
    pub fn com_jacobian(&self, q: &SVector<f64, N>, link: usize) -> SMatrix<f64, 6, N> {
        jacobian::com_jacobian(&self.chain, q, link)
    }

    /// `RNE(q, q̇, q̈)` with gravity: `B q̈ + C q̇ + g`, without friction.
    pub fn rne(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        rne::rne(&self.chain, q, qd, qdd, true)
    }

    /// `q̈ = ABA(q, q̇, τ)` with gravity, the inverse of [`Self::rne`]
    /// (no friction; [`RobotModel::forward_dynamics`] subtracts it first).
    /// Not a factorisation: for a `B` that is not positive definite the
    /// result is not finite or meaningless, which the trait method reports.
    pub fn aba(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        aba::aba(&self.chain, q, qd, tau).qdd
    }

    /// `B(q)⁻¹`, by the local-frame composite-rigid-body algorithm
    /// ([`CompositeModel`]) and a Cholesky
    /// factorisation ([`cholesky::spd_inverse`]). `B` of a validated spec is
    /// positive definite at every finite `q`; where it is not (a non-finite
    /// `q`) every entry is NaN.
    pub fn mass_matrix_inverse(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        cholesky::spd_inverse(&self.mass_matrix(q)).unwrap_or(SMatrix::from_element(f64::NAN))
    }

    /// `(∂τ/∂q, ∂τ/∂q̇)` of [`RobotModel::inverse_dynamics`] at `(q, q̇, q̈)`
    /// (`∂τ/∂q̈` is `B`), exact, by the analytical RNEA derivatives
    /// ([`rnea_derivatives::rnea_derivatives`], Carpentier & Mansard, RSS 2018).
    /// Friction contributes its viscous term to `∂τ/∂q̇`; its Coulomb term is
    /// constant away from `q̇_i = 0`, where it jumps, and is taken as constant
    /// there too.
    pub fn inverse_dynamics_derivatives(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
        let (_, d_q, mut d_qd) = rnea_derivatives::rnea_derivatives(&self.chain, q, qd, qdd);
        for (i, drive) in self.chain.drives.iter().enumerate() {
            d_qd[(i, i)] += drive.viscous;
        }
        (d_q, d_qd)
    }

    /// `(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ)` of [`RobotModel::forward_dynamics`] at
    /// `(q, q̇, τ)`. Differentiating `ID(q, q̇, FD(q, q̇, τ)) = τ` gives
    /// `∂q̈/∂x = −B⁻¹ ∂τ/∂x` at `q̈ = FD(q, q̇, τ)` and `∂q̈/∂τ = B⁻¹`
    /// (Carpentier & Mansard, RSS 2018, §III-B), all from one pass of the
    /// analytical recursion at `q̈ = 0`: the same run-time half as a large
    /// arm's generated code, `symdyn_core::rnea_derivatives::forward_dynamics_derivatives`
    /// (`B` from the composites, `q̈` and `B⁻¹` by Cholesky, the recursion's
    /// vectors moved to that `q̈`). Friction as in
    /// [`Self::inverse_dynamics_derivatives`]; NaN where `B` is not positive
    /// definite (see [`Self::mass_matrix_inverse`]).
    pub fn forward_dynamics_derivatives(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
        let (_, stage) =
            rnea_derivatives::rnea_derivative_stage(&self.chain, q, qd, &SVector::zeros());
        let armature = self.chain.joints.map(|j| j.armature);
        let viscous = std::array::from_fn(|i| self.chain.drives[i].viscous);
        symdyn_core::rnea_derivatives::forward_dynamics_derivatives(
            &stage,
            &(tau - self.friction(qd)),
            &armature,
            &viscous,
        )
    }
}

impl<const N: usize> RobotModel<N> for NumericModel<N> {
    fn fkine(&self, q: &SVector<f64, N>) -> Matrix4<f64> {
        self.kinematic.fkine(q)
    }

    fn jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        self.kinematic.jacobian(q)
    }

    fn jacobian_dot(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        jacobian::jacobian_dot(&self.chain, q, qd)
    }

    /// The composite-rigid-body algorithm in each joint's local frame over
    /// compiled placements ([`CompositeModel`]), as Pinocchio's `crba`.
    fn mass_matrix(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        self.composite.mass_matrix(q)
    }

    /// One pass over world-frame composites ([`coriolis::coriolis_matrix`]).
    fn coriolis(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        coriolis::coriolis_matrix(&self.chain, q, qd)
    }

    fn coriolis_torque(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SVector<f64, N> {
        rne::rne(&self.chain, q, qd, &SVector::zeros(), false)
    }

    /// Composite first moments ([`gravity::gravity_torques`]).
    fn gravity(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        gravity::gravity_torques(&self.chain, q)
    }

    fn friction(&self, qd: &SVector<f64, N>) -> SVector<f64, N> {
        SVector::from_fn(|i, _| {
            let drive = &self.chain.drives[i];
            let coulomb = if qd[i] > 0.0 {
                drive.coulomb[0]
            } else if qd[i] < 0.0 {
                drive.coulomb[1]
            } else {
                0.0
            };
            drive.viscous * qd[i] + coulomb
        })
    }

    fn inverse_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        self.rne(q, qd, qdd) + self.friction(qd)
    }

    /// By the articulated-body algorithm ([`aba::aba`]) on `τ − τ_f(q̇)`;
    /// `Err` when an articulated pivot is not positive, i.e. when `B(q)` is
    /// not positive definite.
    fn forward_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, ModelError> {
        let fd = aba::aba(&self.chain, q, qd, &(tau - self.friction(qd)));
        // The pivots are computed tip to base: the tip-most bad one is the cause.
        match fd
            .pivots
            .iter()
            .rposition(|d| d.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater))
        {
            None => Ok(fd.qdd),
            Some(i) => Err(ModelError::Singular(format!(
                "the inertia matrix is not positive definite at q = {:?}: the articulated pivot of joint {} is {}",
                q.as_slice(),
                i + 1,
                fd.pivots[i]
            ))),
        }
    }

    fn kinetic_energy(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> f64 {
        energy::kinetic_energy(&self.chain, q, qd)
    }

    fn potential_energy(&self, q: &SVector<f64, N>) -> f64 {
        energy::potential_energy(&self.chain, q)
    }

    fn mass_matrix_inverse(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        NumericModel::mass_matrix_inverse(self, q)
    }

    fn inverse_dynamics_derivatives(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
        NumericModel::inverse_dynamics_derivatives(self, q, qd, qdd)
    }

    fn forward_dynamics_derivatives(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
        NumericModel::forward_dynamics_derivatives(self, q, qd, tau)
    }
}

impl<const N: usize> NumericModel<N> {
    /// Column `k` of `Y` is the rigid-body RNE of the chain whose only
    /// non-zero parameter is `π_k = 1` (τ is linear in `π`).
    fn regressor_columns<const P: usize>(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> SMatrix<f64, N, P> {
        let mut unit = self.chain.clone();
        for joint in &mut unit.joints {
            joint.armature = 0.0;
        }
        let zero_link = ChainLink::from_parameters(&[0.0; PARAMS_PER_LINK]);
        let mut y = SMatrix::<f64, N, P>::zeros();
        for k in 0..P.min(N * PARAMS_PER_LINK) {
            let mut p = [0.0; PARAMS_PER_LINK];
            p[k % PARAMS_PER_LINK] = 1.0;
            unit.links = [zero_link; N];
            unit.links[k / PARAMS_PER_LINK] = ChainLink::from_parameters(&p);
            y.set_column(k, &rne::rne(&unit, q, qd, qdd, true));
        }
        y
    }
}

macro_rules! regressor_model {
    ($($n:literal => $p:literal),*) => {$(
        impl RegressorModel<$n, $p> for NumericModel<$n> {
            fn regressor(
                &self,
                q: &SVector<f64, $n>,
                qd: &SVector<f64, $n>,
                qdd: &SVector<f64, $n>,
            ) -> SMatrix<f64, $n, $p> {
                self.regressor_columns(q, qd, qdd)
            }
            fn parameters(&self) -> SVector<f64, $p> {
                self.chain.parameters()
            }
        }
    )*};
}

regressor_model!(1 => 10, 2 => 20, 3 => 30, 4 => 40, 5 => 50, 6 => 60, 7 => 70, 8 => 80,
    9 => 90, 10 => 100, 11 => 110, 12 => 120);
