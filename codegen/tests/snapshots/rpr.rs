#[automatically_derived]
#[allow(clippy::approx_constant, clippy::needless_late_init)]
impl Rpr {
    /// Number of joints (degrees of freedom).
    pub const DOF: usize = 3;
    /// Joint names, base to tip.
    pub const JOINT_NAMES: [&'static str; 3] = ["q1", "q2", "q3"];
    /// Joint kinds, base to tip.
    pub const JOINT_KINDS: [::symdyn::JointKind; 3] = [
        ::symdyn::JointKind::Revolute,
        ::symdyn::JointKind::Prismatic,
        ::symdyn::JointKind::Revolute,
    ];
    /// Position limits `[lower, upper]` (rad or m), base to tip; `None`: unlimited.
    pub const POSITION_LIMITS: [::core::option::Option<[f64; 2]>; 3] = [
        ::core::option::Option::None,
        ::core::option::Option::None,
        ::core::option::Option::None,
    ];
    /// Speed limits (rad/s or m/s), base to tip; `None`: unlimited.
    pub const VELOCITY_LIMITS: [::core::option::Option<f64>; 3] = [
        ::core::option::Option::None,
        ::core::option::Option::None,
        ::core::option::Option::None,
    ];
    /// Torque or force limits (N m or N), base to tip; `None`: unlimited.
    pub const EFFORT_LIMITS: [::core::option::Option<f64>; 3] = [
        ::core::option::Option::None,
        ::core::option::Option::None,
        ::core::option::Option::None,
    ];
    /// The inertial parameters `π` of `τ = Y(q, q̇, q̈) π`, 10 per link in the link's frame: `m, m·cx, m·cy, m·cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz` (inertia about the link frame's origin).
    pub const PARAMETERS: ::symdyn::nalgebra::SVector<f64, 30> = ::symdyn::vector([
        3.5186,
        -0.7037200000000001,
        0.0,
        0.0,
        0.0014660833333333338,
        0.0,
        0.0,
        0.18839170833333338,
        0.0,
        0.18839170833333338,
        2.16,
        0.0,
        -0.324,
        0.0,
        0.06525,
        0.0,
        0.0,
        0.0009000000000000002,
        0.0,
        0.06525,
        2.41,
        -0.2892,
        0.0,
        0.0,
        0.0010041666666666669,
        0.0,
        0.0,
        0.046774083333333334,
        0.0,
        0.046774083333333334,
    ]);
    /// Operations of [`Self::fkine`], counted on the emitted code: 9 mul, 4 add, 2 sin/cos.
    pub const FKINE_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 4,
        mul: 9,
        div: 0,
        trig: 2,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::frames`], counted on the emitted code: 11 mul, 5 add, 2 sin/cos.
    pub const FRAMES_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 5,
        mul: 11,
        div: 0,
        trig: 2,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::jacobian`], counted on the emitted code: 11 mul, 2 add, 2 sin/cos.
    pub const JACOBIAN_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 2,
        mul: 11,
        div: 0,
        trig: 2,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::jacobian_dot`], counted on the emitted code: 20 mul, 6 add, 2 sin/cos.
    pub const JACOBIAN_DOT_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 6,
        mul: 20,
        div: 0,
        trig: 2,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::analytic_jacobian`], counted on the emitted code: 11 mul, 2 add, 2 sin/cos.
    pub const ANALYTIC_JACOBIAN_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 2,
        mul: 11,
        div: 0,
        trig: 2,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::analytic_jacobian_dot`], counted on the emitted code: 25 mul, 6 add, 2 sin/cos.
    pub const ANALYTIC_JACOBIAN_DOT_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 6,
        mul: 25,
        div: 0,
        trig: 2,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::mass_matrix`], counted on the emitted code: 4 mul, 2 add, 1 sin/cos.
    pub const MASS_MATRIX_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 2,
        mul: 4,
        div: 0,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::mass_matrix_dot`], counted on the emitted code: 5 mul, 1 add, 1 sin/cos.
    pub const MASS_MATRIX_DOT_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 1,
        mul: 5,
        div: 0,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::coriolis`], counted on the emitted code: 9 mul, 1 add, 1 sin/cos.
    pub const CORIOLIS_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 1,
        mul: 9,
        div: 0,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::coriolis_torque`], counted on the emitted code: 13 mul, 2 add, 1 sin/cos.
    pub const CORIOLIS_TORQUE_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 2,
        mul: 13,
        div: 0,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::gravity`], counted on the emitted code: 1 mul, 0 add, 1 sin/cos.
    pub const GRAVITY_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 0,
        mul: 1,
        div: 0,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::friction`], counted on the emitted code: 0 mul, 0 add.
    pub const FRICTION_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 0,
        mul: 0,
        div: 0,
        trig: 0,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::inverse_dynamics`], counted on the emitted code: 22 mul, 11 add, 1 sin/cos.
    pub const INVERSE_DYNAMICS_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 11,
        mul: 22,
        div: 0,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::kinetic_energy`], counted on the emitted code: 13 mul, 5 add, 1 sin/cos.
    pub const KINETIC_ENERGY_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 5,
        mul: 13,
        div: 0,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::potential_energy`], counted on the emitted code: 2 mul, 2 add, 1 sin/cos.
    pub const POTENTIAL_ENERGY_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 2,
        mul: 2,
        div: 0,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::forward_dynamics`], counted on the emitted code: 33 mul, 14 add, 2 div, 1 sin/cos.
    pub const FORWARD_DYNAMICS_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 14,
        mul: 33,
        div: 2,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::mass_matrix_inverse`], counted on the emitted code: 8 mul, 4 add, 2 div, 1 sin/cos.
    pub const MASS_MATRIX_INVERSE_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 4,
        mul: 8,
        div: 2,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::inverse_dynamics_derivatives`], counted on the emitted code: 29 mul, 11 add, 1 sin/cos.
    pub const INVERSE_DYNAMICS_DERIVATIVES_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 11,
        mul: 29,
        div: 0,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::forward_dynamics_derivatives`], counted on the emitted code: 83 mul, 36 add, 2 div, 1 sin/cos.
    pub const FORWARD_DYNAMICS_DERIVATIVES_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 36,
        mul: 83,
        div: 2,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Operations of [`Self::regressor`], counted on the emitted code: 49 mul, 21 add, 1 sin/cos.
    pub const REGRESSOR_OPS: ::symdyn::OpCount = ::symdyn::OpCount {
        add: 21,
        mul: 49,
        div: 0,
        trig: 1,
        sqrt: 0,
        atan2: 0,
    };
    /// Forward kinematics `T_E^W(q)`: the end-effector pose in the world frame (tool transform included). Frames: world (the base transform applied) to the frame in question; homogeneous 4×4, rotation then translation.
    #[inline]
    #[must_use]
    pub fn fkine(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::Matrix4<f64> {
        let [q1, q2, q3] = q.data.0[0];
        let ([s1, s3], [c1, c3]) = ::symdyn::math::sin_cos_array([q1, q3]);
        let t1 = c1 * s3;
        let t2 = s1 * s3;
        let t11 = -t1;
        let t21 = -t2;
        let t12 = -(c1 * c3);
        let t22 = -(s1 * c3);
        let t32 = -s3;
        let t23 = -c1;
        let t14 = 0.4 * c1 - 0.24 * t1;
        let t24 = 0.4 * s1 - 0.24 * t2;
        let t34 = q2 + 0.24 * c3 + 0.45;
        ::symdyn::from_columns([
            [t11, t21, c3, 0.0],
            [t12, t22, t32, 0.0],
            [s1, t23, 0.0, 0.0],
            [t14, t24, t34, 1.0],
        ])
    }
    /// Every link frame `T_i^W(q)`, `i = 1..N` (element `i - 1`), in the world frame; the tool transform is not applied. Frames: world (the base transform applied) to the frame in question; homogeneous 4×4, rotation then translation.
    #[inline]
    #[must_use]
    pub fn frames(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> [::symdyn::nalgebra::Matrix4<f64>; 3] {
        let [q1, q2, q3] = q.data.0[0];
        let ([s1, s3], [c1, c3]) = ::symdyn::math::sin_cos_array([q1, q3]);
        let f1_14 = 0.4 * c1;
        let f1_24 = 0.4 * s1;
        let t1 = c1 * s3;
        let t2 = s1 * s3;
        let f1_12 = -s1;
        let f2_23 = -c1;
        let f2_34 = q2 + 0.45;
        let f3_11 = -t1;
        let f3_21 = -t2;
        let f3_12 = -(c1 * c3);
        let f3_22 = -(s1 * c3);
        let f3_32 = -s3;
        let f3_23 = -c1;
        let f3_14 = 0.4 * c1 - 0.24 * t1;
        let f3_24 = 0.4 * s1 - 0.24 * t2;
        let f3_34 = q2 + 0.24 * c3 + 0.45;
        [
            ::symdyn::from_columns([
                [c1, s1, 0.0, 0.0],
                [f1_12, c1, 0.0, 0.0],
                [0.0, 0.0, 1.0, 0.0],
                [f1_14, f1_24, 0.15, 1.0],
            ]),
            ::symdyn::from_columns([
                [c1, s1, 0.0, 0.0],
                [0.0, 0.0, 1.0, 0.0],
                [s1, f2_23, 0.0, 0.0],
                [f1_14, f1_24, f2_34, 1.0],
            ]),
            ::symdyn::from_columns([
                [f3_11, f3_21, c3, 0.0],
                [f3_12, f3_22, f3_32, 0.0],
                [s1, f3_23, 0.0, 0.0],
                [f3_14, f3_24, f3_34, 1.0],
            ]),
        ]
    }
    /// Geometric Jacobian `J(q)` of the end effector in the world frame, rows `[v; ω]` (linear velocity of the end-effector origin, then angular velocity): `[v; ω] = J q̇`.
    #[inline]
    #[must_use]
    pub fn jacobian(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SMatrix<f64, 6, 3> {
        let [q1, _, q3] = q.data.0[0];
        let ([s1, s3], [c1, c3]) = ::symdyn::math::sin_cos_array([q1, q3]);
        let j11 = 0.24 * s1 * s3 - 0.4 * s1;
        let j21 = 0.4 * c1 - 0.24 * c1 * s3;
        let j13 = -(0.24 * c1 * c3);
        let j23 = -(0.24 * s1 * c3);
        let j33 = -(0.24 * s3);
        let j53 = -c1;
        ::symdyn::from_columns([
            [j11, j21, 0.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            [j13, j23, j33, s1, j53, 0.0],
        ])
    }
    /// Time derivative `J̇(q, q̇)` of the geometric Jacobian (world frame, rows `[v; ω]`): the end-effector acceleration is `J q̈ + J̇ q̇`. Emitted form: the expanded, trigonometry-collected (s² + c² = 1) form of the time derivative Σ_k ∂/∂q_k · q̇_k.
    #[inline]
    #[must_use]
    pub fn jacobian_dot(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SMatrix<f64, 6, 3> {
        let [q1, _, q3] = q.data.0[0];
        let [qd1, _, qd3] = qd.data.0[0];
        let ([s1, s3], [c1, c3]) = ::symdyn::math::sin_cos_array([q1, q3]);
        let t1 = qd3 * s1;
        let jd43 = qd1 * c1;
        let t2 = qd3 * c1;
        let jd53 = qd1 * s1;
        let jd11 = 0.24 * (t1 * c3 + jd43 * s3) - 0.4 * jd43;
        let jd21 = -(0.24 * (t2 * c3 - jd53 * s3) + 0.4 * jd53);
        let jd13 = 0.24 * (t2 * s3 + jd53 * c3);
        let jd23 = 0.24 * (t1 * s3 - jd43 * c3);
        let jd33 = -(0.24 * qd3 * c3);
        ::symdyn::from_columns([
            [jd11, jd21, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [jd13, jd23, jd33, jd43, jd53, 0.0],
        ])
    }
    /// Analytical Jacobian `J_A(q) = diag(I, T(φ)⁻¹) J(q)` for the Euler angles `φ` of the end-effector rotation (world frame, rows `[ṗ; φ̇]`), or the representation singularity. `T(φ)⁻¹` is applied by `symdyn::analytic` from the rotation's entries (no trigonometry; one square root, two divisions), which `ANALYTIC_JACOBIAN_OPS` does not count.
    #[inline]
    #[must_use]
    pub fn analytic_jacobian(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        euler: ::symdyn::Euler,
    ) -> ::core::result::Result<
        ::symdyn::nalgebra::SMatrix<f64, 6, 3>,
        ::symdyn::Singularity,
    > {
        let [q1, _, q3] = q.data.0[0];
        let ([s1, s3], [c1, c3]) = ::symdyn::math::sin_cos_array([q1, q3]);
        let t1 = c1 * s3;
        let t2 = s1 * s3;
        let t3 = c1 * c3;
        let t4 = s1 * c3;
        let r11 = -t1;
        let r21 = -t2;
        let r12 = -t3;
        let r22 = -t4;
        let r32 = -s3;
        let r23 = -c1;
        let j11 = 0.24 * t2 - 0.4 * s1;
        let j21 = 0.4 * c1 - 0.24 * t1;
        let j13 = -(0.24 * t3);
        let j23 = -(0.24 * t4);
        let j33 = -(0.24 * s3);
        let j53 = -c1;
        let r = ::symdyn::from_columns([
            [r11, r21, c3],
            [r12, r22, r32],
            [s1, r23, 0.0],
        ]);
        ::symdyn::analytic::analytic_jacobian(
            &r,
            &::symdyn::from_columns([
                [j11, j21, 0.0, 0.0, 0.0, 1.0],
                [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
                [j13, j23, j33, s1, j53, 0.0],
            ]),
            euler,
        )
    }
    /// Time derivative `J̇_A(q, q̇)` of the analytical Jacobian (operational-space inverse dynamics needs `J̇_A q̇`), or the representation singularity. The `T(φ)⁻¹` terms are applied by `symdyn::analytic` (not counted in `ANALYTIC_JACOBIAN_DOT_OPS`). Emitted form: the expanded, trigonometry-collected (s² + c² = 1) form of the time derivative Σ_k ∂/∂q_k · q̇_k.
    #[inline]
    #[must_use]
    pub fn analytic_jacobian_dot(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
        euler: ::symdyn::Euler,
    ) -> ::core::result::Result<
        ::symdyn::nalgebra::SMatrix<f64, 6, 3>,
        ::symdyn::Singularity,
    > {
        let [q1, _, q3] = q.data.0[0];
        let [qd1, _, qd3] = qd.data.0[0];
        let ([s1, s3], [c1, c3]) = ::symdyn::math::sin_cos_array([q1, q3]);
        let t1 = c1 * s3;
        let t2 = s1 * s3;
        let t3 = c1 * c3;
        let t4 = s1 * c3;
        let t5 = 0.4 * s1 - 0.24 * t2;
        let j21 = 0.4 * c1 - 0.24 * t1;
        let t6 = 0.24 * qd3 * c3;
        let jd53 = qd1 * s1;
        let jd43 = qd1 * c1;
        let r11 = -t1;
        let r21 = -t2;
        let r12 = -t3;
        let r22 = -t4;
        let r32 = -s3;
        let r23 = -c1;
        let j11 = -t5;
        let j13 = -(0.24 * t3);
        let j23 = -(0.24 * t4);
        let j33 = -(0.24 * s3);
        let j53 = -c1;
        let jd11 = t6 * s1 - qd1 * j21;
        let jd21 = -(t6 * c1 + qd1 * t5);
        let jd13 = 0.24 * (qd3 * t1 + jd53 * c3);
        let jd23 = 0.24 * (qd3 * t2 - jd43 * c3);
        let jd33 = -t6;
        let r = ::symdyn::from_columns([
            [r11, r21, c3],
            [r12, r22, r32],
            [s1, r23, 0.0],
        ]);
        ::symdyn::analytic::analytic_jacobian_dot(
            &r,
            &::symdyn::from_columns([
                [j11, j21, 0.0, 0.0, 0.0, 1.0],
                [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
                [j13, j23, j33, s1, j53, 0.0],
            ]),
            &::symdyn::from_columns([
                [jd11, jd21, 0.0, 0.0, 0.0, 0.0],
                [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                [jd13, jd23, jd33, jd43, jd53, 0.0],
            ]),
            qd,
            euler,
        )
    }
    /// Joint-space inertia matrix `B(q)` (symmetric positive definite; drive armature on the diagonal): `T = ½ q̇ᵀ B q̇`. Each symmetric pair is computed once. Emitted form: the expanded, trigonometry-collected (s² + c² = 1) form of the composite-rigid-body algorithm.
    #[inline]
    #[must_use]
    pub fn mass_matrix(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SMatrix<f64, 3, 3> {
        let [_, _, q3] = q.data.0[0];
        let s3 = ::symdyn::math::sin(q3);
        let b11 = 0.04576991666666666 * s3 * s3 - 0.23136 * s3 + 0.921495875;
        let b23 = -(0.2892 * s3);
        ::symdyn::from_columns([
            [b11, 0.0, 0.0],
            [0.0, 4.57, b23],
            [0.0, b23, 0.04677408333333333],
        ])
    }
    /// Time derivative `Ḃ(q, q̇)` of the inertia matrix (symmetric; `Ḃ − 2C` is skew-symmetric). Emitted form: the expanded, trigonometry-collected (s² + c² = 1) form of C + Cᵀ.
    #[inline]
    #[must_use]
    pub fn mass_matrix_dot(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SMatrix<f64, 3, 3> {
        let [_, _, q3] = q.data.0[0];
        let [_, _, qd3] = qd.data.0[0];
        let (s3, c3) = ::symdyn::math::sin_cos(q3);
        let t1 = qd3 * c3;
        let bd11 = 0.09153983333333332 * t1 * s3 - 0.23136 * t1;
        let bd23 = -(0.2892 * t1);
        ::symdyn::from_columns([[bd11, 0.0, 0.0], [0.0, 0.0, bd23], [0.0, bd23, 0.0]])
    }
    /// Coriolis and centrifugal matrix `C(q, q̇)` of the Christoffel symbols `c_ijk = ½(∂b_ij/∂q_k + ∂b_ik/∂q_j − ∂b_jk/∂q_i)`, `C_ij = Σ_k c_ijk q̇_k`, so `Ḃ − 2C` is skew-symmetric. Emitted form: the Christoffel symbols of ∂B/∂q.
    #[inline]
    #[must_use]
    pub fn coriolis(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SMatrix<f64, 3, 3> {
        let [_, _, q3] = q.data.0[0];
        let [qd1, _, qd3] = qd.data.0[0];
        let (s3, c3) = ::symdyn::math::sin_cos(q3);
        let t1 = 0.23136 * c3 - 0.09153983333333332 * c3 * s3;
        let c31 = 0.5 * qd1 * t1;
        let c11 = -(0.5 * qd3 * t1);
        let c13 = -c31;
        let c23 = -(0.2892 * qd3 * c3);
        ::symdyn::from_columns([[c11, 0.0, c31], [0.0, 0.0, 0.0], [c13, c23, 0.0]])
    }
    /// Coriolis and centrifugal torques `C(q, q̇) q̇` from the Newton–Euler recursion `RNE(q, q̇, 0)` without gravity or friction (cheaper than forming `C`). Emitted form: the expanded, trigonometry-collected (s² + c² = 1) derivation.
    #[inline]
    #[must_use]
    pub fn coriolis_torque(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SVector<f64, 3> {
        let [_, _, q3] = q.data.0[0];
        let [qd1, _, qd3] = qd.data.0[0];
        let (s3, c3) = ::symdyn::math::sin_cos(q3);
        let t1 = qd1 * qd3 * c3;
        let t2 = qd1 * qd1 * c3;
        let h1 = 0.09153983333333332 * t1 * s3 - 0.23136 * t1;
        let h2 = -(0.2892 * qd3 * qd3 * c3);
        let h3 = 0.11568 * t2 - 0.04576991666666666 * t2 * s3;
        ::symdyn::vector([h1, h2, h3])
    }
    /// Gravity torques `g(q) = ∂U/∂q` (the robot's gravity vector in the world frame), from the mass and first moment of each joint's subtree: `g_i = uᵢᵀ (h^C_i × a_i)`, `a_i = −g` in joint `i`'s axes.
    #[inline]
    #[must_use]
    pub fn gravity(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SVector<f64, 3> {
        let [_, _, q3] = q.data.0[0];
        let s3 = ::symdyn::math::sin(q3);
        let g3 = -(2.837052 * s3);
        ::symdyn::vector([0.0, 44.8317, g3])
    }
    /// Drive friction `τ_f(q̇) = F_v q̇ + τ_c(sign q̇)` (viscous, then Coulomb `τ_c⁺` for `q̇ > 0`, `τ_c⁻` for `q̇ < 0`, 0 at rest), included in [`Self::inverse_dynamics`]; zero for joints without drive parameters.
    #[inline]
    #[must_use]
    pub fn friction(
        _qd: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SVector<f64, 3> {
        ::symdyn::vector([0.0, 0.0, 0.0])
    }
    /// Inverse dynamics `τ = B(q) q̈ + C(q, q̇) q̇ + g(q) (+ friction)` from the symbolic recursive Newton–Euler algorithm (linear in the number of joints; drive armature and friction included). Emitted form: the expanded, trigonometry-collected (s² + c² = 1) derivation.
    #[inline]
    #[must_use]
    pub fn inverse_dynamics(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
        qdd: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SVector<f64, 3> {
        let [_, _, q3] = q.data.0[0];
        let [qd1, _, qd3] = qd.data.0[0];
        let [qdd1, qdd2, qdd3] = qdd.data.0[0];
        let (s3, c3) = ::symdyn::math::sin_cos(q3);
        let t1 = qdd1 * s3;
        let t2 = qd1 * qd3 * c3;
        let t3 = qd1 * qd1 * c3;
        let tau1 = 0.921495875 * qdd1 - 0.23136 * (t1 + t2)
            + 0.09153983333333332 * t2 * s3 + 0.04576991666666666 * t1 * s3;
        let tau2 = 4.57 * qdd2 - 0.2892 * (qd3 * qd3 * c3 + qdd3 * s3) + 44.8317;
        let tau3 = 0.04677408333333333 * qdd3 + 0.11568 * t3
            - 0.04576991666666666 * t3 * s3 - s3 * (0.2892 * qdd2 + 2.837052);
        ::symdyn::vector([tau1, tau2, tau3])
    }
    /// Kinetic energy `T(q, q̇) = ½ q̇ᵀ B(q) q̇`. Emitted form: the expanded, trigonometry-collected (s² + c² = 1) form of ½ q̇ᵀ RNE(q, 0, q̇).
    #[inline]
    #[must_use]
    pub fn kinetic_energy(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> f64 {
        let [_, _, q3] = q.data.0[0];
        let [qd1, qd2, qd3] = qd.data.0[0];
        let s3 = ::symdyn::math::sin(q3);
        let t1 = qd1 * qd1;
        let kinetic = 0.46074793750000004 * t1 + 0.022884958333333334 * t1 * s3 * s3
            + 0.023387041666666667 * qd3 * qd3 + 2.285 * qd2 * qd2
            - s3 * (0.11568 * t1 + 0.2892 * qd2 * qd3);
        kinetic
    }
    /// Gravitational potential energy `U(q) = −Σ m_i g₀ᵀ p_Ci` (zero at the world origin).
    #[inline]
    #[must_use]
    pub fn potential_energy(q: &::symdyn::nalgebra::SVector<f64, 3>) -> f64 {
        let [_, q2, q3] = q.data.0[0];
        let c3 = ::symdyn::math::cos(q3);
        let potential = 2.837052 * c3 + 44.8317 * q2 + 22.1734449;
        potential
    }
    /// Forward dynamics: the `q̈` with `inverse_dynamics(q, q̇, q̈) = τ` (friction included exactly as there), `q̈ = B⁻¹ (τ − τ_f − C q̇ − g)` by an unrolled LDLᵀ factorisation of `B`, tip joint first (no pivoting: `B` is positive definite), with `C q̇ + g` from one Newton–Euler pass; straight-line and allocation-free. Emitted entry by entry, each from its cheaper derivation: 2 from the derivation, 1 from the expanded, trigonometry-collected (s² + c² = 1) derivation (of 3).
    #[inline]
    #[must_use]
    pub fn forward_dynamics(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
        tau: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SVector<f64, 3> {
        let [_, _, q3] = q.data.0[0];
        let [qd1, _, qd3] = qd.data.0[0];
        let [tau1, tau2, tau3] = tau.data.0[0];
        let (s3, c3) = ::symdyn::math::sin_cos(q3);
        let t1 = s3 * s3;
        let t2 = 0.23136 * s3 - 0.04576991666666666 * t1 - 0.921495875;
        let t3 = 1.788097896092744 * t1 - 4.57;
        let t4 = qd1 * qd1 * t1;
        let t5 = qd1 * qd1 * c3;
        let t6 = 0.11568 * t5 - 0.04576991666666666 * t5 * s3 - tau3 - 2.837052 * s3;
        let t7 = 0.2892 * (c3 * (t4 + qd3 * qd3) - t4 * c3) + tau2
            - 6.1829111206526415 * s3 * t6 - 44.8317;
        let t8 = 1.0 / t2;
        let t9 = 1.0 / t3;
        let qdd1 = 0.09153983333333332 * qd1 * qd3 * c3 * s3 * t8
            - 0.23136 * qd1 * qd3 * c3 * t8 - tau1 * t8;
        let qdd2 = -(t9 * t7);
        let qdd3 = -(21.37936072148216 * t6 + 6.1829111206526415 * s3 * t9 * t7);
        ::symdyn::vector([qdd1, qdd2, qdd3])
    }
    /// Inverse inertia matrix `B⁻¹(q) = L⁻ᵀ D⁻¹ L⁻¹` from the unrolled LDLᵀ factorisation of `B`, tip joint first (symmetric; each pair computed once). Emitted form: the expanded, trigonometry-collected (s² + c² = 1) derivation.
    #[inline]
    #[must_use]
    pub fn mass_matrix_inverse(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SMatrix<f64, 3, 3> {
        let [_, _, q3] = q.data.0[0];
        let s3 = ::symdyn::math::sin(q3);
        let t1 = s3 * s3;
        let t2 = 1.788097896092744 * t1 - 4.57;
        let t3 = 1.0 / t2;
        let bi11 = -(1.0 / (0.23136 * s3 - 0.04576991666666666 * t1 - 0.921495875));
        let bi22 = -t3;
        let bi23 = -(6.1829111206526415 * s3 * t3);
        let bi33 = 21.37936072148216 - 38.228389925890106 * t1 * t3;
        ::symdyn::from_columns([[bi11, 0.0, 0.0], [0.0, bi22, bi23], [0.0, bi23, bi33]])
    }
    /// Partial derivatives `(∂τ/∂q, ∂τ/∂q̇)` of [`Self::inverse_dynamics`] (`∂τ/∂q̈ = B`), both scheduled together so shared terms are computed once; viscous friction on the diagonal of `∂τ/∂q̇` (Coulomb friction is constant in `q̇` away from rest). Emitted form: the expanded, trigonometry-collected (s² + c² = 1) form of the Newton–Euler graph differentiated.
    #[inline]
    #[must_use]
    pub fn inverse_dynamics_derivatives(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
        qdd: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> (
        ::symdyn::nalgebra::SMatrix<f64, 3, 3>,
        ::symdyn::nalgebra::SMatrix<f64, 3, 3>,
    ) {
        let [_, _, q3] = q.data.0[0];
        let [qd1, _, qd3] = qd.data.0[0];
        let [qdd1, qdd2, qdd3] = qdd.data.0[0];
        let (s3, c3) = ::symdyn::math::sin_cos(q3);
        let t1 = qdd1 * c3;
        let t2 = qd1 * qd3 * s3;
        let t3 = qd1 * c3;
        let t4 = qd3 * c3;
        let t5 = qd1 * qd1 * s3;
        let dqd31 = 0.23136 * t3 - 0.09153983333333332 * t3 * s3;
        let dq13 = 0.09153983333333332 * (t3 * t4 - t2 * s3 + t1 * s3)
            - 0.23136 * (t1 - t2);
        let dq23 = -(0.2892 * (qdd3 * c3 - qd3 * s3 * qd3));
        let dq33 = -(0.11568 * t5 + 0.04576991666666666 * (t3 * t3 - t5 * s3)
            + c3 * (0.2892 * qdd2 + 2.837052));
        let dqd11 = 0.09153983333333332 * t4 * s3 - 0.23136 * t4;
        let dqd13 = -dqd31;
        let dqd23 = -(0.5784 * t4);
        (
            ::symdyn::from_columns([
                [0.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
                [dq13, dq23, dq33],
            ]),
            ::symdyn::from_columns([
                [dqd11, 0.0, dqd31],
                [0.0, 0.0, 0.0],
                [dqd13, dqd23, 0.0],
            ]),
        )
    }
    /// Partial derivatives `(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ = B⁻¹)` of [`Self::forward_dynamics`]: `∂q̈/∂x = −B⁻¹ ∂τ/∂x` at `q̈ = FD(q, q̇, τ)` (differentiating `B q̈ + C q̇ + g + τ_f = τ`), the forward dynamics, `B⁻¹` and `∂τ` in one schedule. Emitted form: τ = B q̈ + C q̇ + g differentiated term by term (the CRBA's ∂B/∂q q̈, the recursion's ∂(C q̇ + g)/∂q, ∂τ/∂q̇ = 2C).
    #[inline]
    #[must_use]
    pub fn forward_dynamics_derivatives(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
        tau: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> (
        ::symdyn::nalgebra::SMatrix<f64, 3, 3>,
        ::symdyn::nalgebra::SMatrix<f64, 3, 3>,
        ::symdyn::nalgebra::SMatrix<f64, 3, 3>,
    ) {
        let [_, q2, q3] = q.data.0[0];
        let [qd1, _, qd3] = qd.data.0[0];
        let [tau1, tau2, tau3] = tau.data.0[0];
        let (s3, c3) = ::symdyn::math::sin_cos(q3);
        let t1 = s3 * s3;
        let t2 = q2 + 0.3;
        let t3 = 0.09304608333333333 * c3 * c3 + 0.138816 * t1
            + t2 * (0.2892 * c3 - 0.324) + 4.57 * t2 * t2
            - t2 * (4.57 * t2 + 0.2892 * c3 - 0.324) - 0.23136 * s3 + 0.8284497916666667;
        let t4 = qd1 * s3;
        let t5 = t4 * qd3;
        let t6 = qd1 * qd3 * c3;
        let t7 = 0.23136 * c3 - 0.09153983333333332 * c3 * s3;
        let bi11 = 1.0 / t3;
        let t8 = bi11 * t7;
        let t9 = 1.788097896092744 * t1 - 4.57;
        let t10 = t4 * qd1;
        let t11 = t10 * s3;
        let t12 = t11 + qd3 * qd3;
        let t13 = qd1 * qd1 * c3;
        let t14 = 0.11568 * t13 - 0.04576991666666666 * t10 * c3 - tau3 - 2.837052 * s3;
        let t15 = 1.0 / t9;
        let t16 = s3 * t15;
        let t17 = 0.2892 * (c3 * t12 - t11 * c3) + tau2 - 6.1829111206526415 * s3 * t14
            - 44.8317;
        let t18 = 0.2892
            * (s3 * t12 - t11 * s3
                + c3 * (21.37936072148216 * t14 + 6.1829111206526415 * t16 * t17));
        let t19 = t13 * c3 - t11;
        let t20 = 0.023638083333333337 * t19
            - 0.2892 * (9.81 * c3 + 0.4 * t10 + 0.24 * t19 - c3 * t15 * t17);
        let t21 = 38.228389925890106 * t1 * t15 - 21.37936072148216;
        let t22 = qd1 * t7;
        let t23 = qd3 * c3;
        let t24 = 6.1829111206526415 * s3 * t15;
        let dq13 = -(bi11
            * (0.23136 * t5 + 0.09153983333333332 * (t6 * c3 - t5 * s3)
                - t8 * (0.23136 * t6 + tau1 - 0.09153983333333332 * t5 * c3)));
        let dq23 = t15 * t18 + 6.1829111206526415 * t16 * t20;
        let dq33 = 6.1829111206526415 * t16 * t18 + t21 * t20;
        let dqd11 = qd3 * t8;
        let dqd21 = 6.1829111206526415 * t4 * t7 * t15;
        let dqd31 = t22 * t21;
        let dqd13 = t22 * bi11;
        let dqd23 = -(0.5784 * t23 * t15);
        let dqd33 = -(3.576195792185488 * t23 * s3 * t15);
        let bi22 = -t15;
        let bi32 = -t24;
        let bi23 = -t24;
        let bi33 = -t21;
        (
            ::symdyn::from_columns([
                [0.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
                [dq13, dq23, dq33],
            ]),
            ::symdyn::from_columns([
                [dqd11, dqd21, dqd31],
                [0.0, 0.0, 0.0],
                [dqd13, dqd23, dqd33],
            ]),
            ::symdyn::from_columns([
                [bi11, 0.0, 0.0],
                [0.0, bi22, bi32],
                [0.0, bi23, bi33],
            ]),
        )
    }
    /// Dynamic regressor `Y(q, q̇, q̈)`: `τ = Y π` with [`Self::PARAMETERS`] (friction excluded), N × 10N. Emitted entry by entry, each from its cheaper derivation: 81 from the derivation, 9 from the expanded, trigonometry-collected (s² + c² = 1) derivation (of 90).
    #[inline]
    #[must_use]
    pub fn regressor(
        q: &::symdyn::nalgebra::SVector<f64, 3>,
        qd: &::symdyn::nalgebra::SVector<f64, 3>,
        qdd: &::symdyn::nalgebra::SVector<f64, 3>,
    ) -> ::symdyn::nalgebra::SMatrix<f64, 3, 30> {
        let [_, _, q3] = q.data.0[0];
        let [qd1, _, qd3] = qd.data.0[0];
        let [qdd1, qdd2, qdd3] = qdd.data.0[0];
        let (s3, c3) = ::symdyn::math::sin_cos(q3);
        let y11 = 0.16 * qdd1;
        let y12 = 0.8 * qdd1;
        let y2_11 = qdd2 + 9.81;
        let t1 = qdd1 * s3;
        let t2 = qd1 * qd3;
        let t3 = t1 + 2.0 * t2 * c3;
        let t4 = 0.4 * qdd1 - 0.24 * t3;
        let t5 = qd3 * qd3 * c3 + qdd3 * s3;
        let t6 = qd1 * qd1 * c3;
        let t7 = 0.4 * t6 - y2_11 * s3;
        let t8 = qd1 * qd1 * s3;
        let y3_25 = t8 * c3;
        let t9 = qdd3 - y3_25;
        let y3_27 = qdd1 * c3;
        let t10 = y3_27 - 2.0 * t2 * s3;
        let t11 = s3 * t10;
        let y1_27 = qdd3 * c3 - qd3 * qd3 * s3;
        let y3_26 = t6 * c3 - t8 * s3;
        let y1_21 = 0.4 * t4 - 0.24 * s3 * t4;
        let y2_21 = qdd2 - 0.24 * t5 + 9.81;
        let y3_21 = 0.24 * (t7 + 0.24 * t9);
        let y1_22 = -(0.4 * t3 + s3 * (0.4 * qdd1 - 0.48 * t3));
        let y2_22 = -t5;
        let y3_22 = t7 + 0.48 * t9;
        let y1_23 = 0.24 * t11 - 0.4 * t10 - c3 * t4;
        let y2_23 = -y1_27;
        let y3_23 = -(y2_11 * c3 + 0.4 * t8 + 0.24 * y3_26);
        let y1_24 = -(0.24 * y1_27);
        let y3_24 = -(0.24 * y3_27);
        let y1_25 = c3 * t10;
        let y1_26 = -(t11 + c3 * t3);
        let y1_28 = s3 * t3;
        let y3_28 = -y3_25;
        let y1_29 = -t5;
        let y3_29 = -t1;
        ::symdyn::from_columns([
            [y11, 0.0, 0.0],
            [y12, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [qdd1, 0.0, 0.0],
            [y11, y2_11, 0.0],
            [y12, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [qdd1, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [y1_21, y2_21, y3_21],
            [y1_22, y2_22, y3_22],
            [y1_23, y2_23, y3_23],
            [y1_24, 0.0, y3_24],
            [y1_25, 0.0, y3_25],
            [y1_26, 0.0, y3_26],
            [y1_27, 0.0, y3_27],
            [y1_28, 0.0, y3_28],
            [y1_29, 0.0, y3_29],
            [0.0, 0.0, qdd3],
        ])
    }
}
::symdyn::__impl_traits!(Rpr, 3, 30);
