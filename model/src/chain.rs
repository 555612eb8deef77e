//! The kinematic chain the algorithms run on: per joint a fixed placement
//! before it, its axis, and a fixed placement after it, with `S`-valued
//! constants, so both DH conventions and URDF compile into one form and the
//! inertial parameters can be symbols (for the regressor).
//!
//! Rotations are kept as sequences of axial rotations where possible: a DH
//! step is `Rz(θ)` then `Rx(α)`, each costing 4 mul + 2 add on a vector and
//! nothing in the symbolic run when `α ∈ {0, ±π/2}`; a general 3×3 product
//! costs 9 mul + 6 add and folds nothing.

use nalgebra::{Matrix3, Matrix4, SVector, Vector3};

use crate::error::ModelError;
use crate::scalar::{Scalar, angle_sin_cos, angle_value};
use crate::spec::{Angle, Convention, Drive, Geometry, JointKind, Link, Spec, Transform};

/// A principal axis of a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// x.
    X,
    /// y.
    Y,
    /// z.
    Z,
}

/// A rotation, as an axial rotation (cheap) or a general matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rotation<S: Scalar> {
    /// Rotation about a principal axis by the angle with this sine and cosine.
    Axial {
        /// The axis.
        axis: Axis,
        /// Sine of the angle.
        sin: S,
        /// Cosine of the angle.
        cos: S,
    },
    /// A general rotation matrix.
    Matrix(Matrix3<S>),
}

impl<S: Scalar> Rotation<S> {
    /// The identity, as an axial rotation by zero.
    #[inline]
    pub fn identity() -> Self {
        Rotation::Axial {
            axis: Axis::Z,
            sin: S::zero(),
            cos: S::one(),
        }
    }

    /// `R v`.
    #[inline]
    pub fn apply(&self, v: &Vector3<S>) -> Vector3<S> {
        let (x, y, z) = (v.x, v.y, v.z);
        match *self {
            Rotation::Axial {
                axis,
                sin: s,
                cos: c,
            } => match axis {
                Axis::X => Vector3::new(x, c * y - s * z, s * y + c * z),
                Axis::Y => Vector3::new(c * x + s * z, y, c * z - s * x),
                Axis::Z => Vector3::new(c * x - s * y, s * x + c * y, z),
            },
            Rotation::Matrix(m) => m * v,
        }
    }

    /// `Rᵀ v`: a vector of the outer frame expressed in the rotated frame.
    #[inline]
    pub fn apply_transpose(&self, v: &Vector3<S>) -> Vector3<S> {
        let (x, y, z) = (v.x, v.y, v.z);
        match *self {
            Rotation::Axial {
                axis,
                sin: s,
                cos: c,
            } => match axis {
                Axis::X => Vector3::new(x, c * y + s * z, c * z - s * y),
                Axis::Y => Vector3::new(c * x - s * z, y, s * x + c * z),
                Axis::Z => Vector3::new(c * x + s * y, c * y - s * x, z),
            },
            Rotation::Matrix(m) => m.tr_mul(v),
        }
    }

    /// `M R`, column operations only for an axial rotation: columns `i, j`
    /// (the plane of the rotation) become `c mᵢ + s mⱼ` and `c mⱼ − s mᵢ`.
    #[inline]
    pub fn right_multiply(&self, m: &Matrix3<S>) -> Matrix3<S> {
        match *self {
            Rotation::Axial { axis, sin, cos } => match axis {
                Axis::X => rotate_columns::<S, 1, 2>(m, sin, cos),
                Axis::Y => rotate_columns::<S, 2, 0>(m, sin, cos),
                Axis::Z => rotate_columns::<S, 0, 1>(m, sin, cos),
            },
            Rotation::Matrix(r) => m * r,
        }
    }

    /// The matrix.
    pub fn matrix(&self) -> Matrix3<S> {
        self.right_multiply(&Matrix3::identity())
    }
}

/// `M R` for the rotation by `(s, c)` in the plane of axes `I, J` (constant
/// indices, so the numeric build is straight-line code).
#[inline]
fn rotate_columns<S: Scalar, const I: usize, const J: usize>(
    m: &Matrix3<S>,
    s: S,
    c: S,
) -> Matrix3<S> {
    let mut out = *m;
    for r in 0..3 {
        let (mi, mj) = (m[(r, I)], m[(r, J)]);
        out[(r, I)] = mi * c + mj * s;
        out[(r, J)] = mj * c - mi * s;
    }
    out
}

/// A fixed rigid placement from a source frame to a destination frame:
/// the rotations in order, then `offset`, the destination origin relative to
/// the source origin **expressed in the destination frame** (so the RNE can
/// use it in the link's own frame, e.g. `(a, d sin α, d cos α)` for a
/// standard DH row), and the same vector in source axes, `source_offset`
/// (`(a, 0, d)` for that row), taken from the description rather than
/// rotated back, so that its zeros are exact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement<S: Scalar> {
    /// Rotations, applied in order (`R = R₀ R₁ R₂`); `count` are used.
    pub rotations: [Rotation<S>; 3],
    /// Number of rotations used.
    pub count: usize,
    /// Destination origin relative to the source origin, in destination axes.
    pub offset: Vector3<S>,
    /// The same vector in source axes, `R · offset`.
    pub source_offset: Vector3<S>,
}

impl<S: Scalar> Placement<S> {
    /// No rotation, no offset.
    #[inline]
    pub fn identity() -> Self {
        Placement {
            rotations: [Rotation::identity(); 3],
            count: 0,
            offset: Vector3::zeros(),
            source_offset: Vector3::zeros(),
        }
    }

    /// `source_offset` must be `R · offset`.
    fn with(rotations: &[Rotation<S>], offset: Vector3<S>, source_offset: Vector3<S>) -> Self {
        let mut p = Placement::identity();
        p.rotations[..rotations.len()].copy_from_slice(rotations);
        p.count = rotations.len();
        p.offset = offset;
        p.source_offset = source_offset;
        p
    }

    /// `Rᵀ v`: a source-frame vector in destination axes.
    #[inline]
    pub fn to_destination(&self, v: &Vector3<S>) -> Vector3<S> {
        self.rotations[..self.count]
            .iter()
            .fold(*v, |v, r| r.apply_transpose(&v))
    }

    /// `R v`: a destination-frame vector in source axes.
    #[inline]
    pub fn to_source(&self, v: &Vector3<S>) -> Vector3<S> {
        self.rotations[..self.count]
            .iter()
            .rev()
            .fold(*v, |v, r| r.apply(&v))
    }

    /// `R (n + offset × f)` from `f_source = R f`: a moment about the
    /// destination origin in destination axes, taken to the source origin
    /// and axes; as `R n + source_offset × f_source` when that vector has
    /// at least as many zeros.
    #[inline]
    pub fn moment_to_source(
        &self,
        n: &Vector3<S>,
        f: &Vector3<S>,
        f_source: &Vector3<S>,
    ) -> Vector3<S> {
        if self.source_is_sparser() {
            self.to_source(n) + self.source_offset.cross(f_source)
        } else {
            self.to_source(&(n + self.offset.cross(f)))
        }
    }

    /// Whether `source_offset` has at least as many zero entries as `offset`.
    #[inline]
    pub(crate) fn source_is_sparser(&self) -> bool {
        let zeros = |v: &Vector3<S>| v.iter().filter(|x| **x == S::zero()).count();
        zeros(&self.source_offset) >= zeros(&self.offset)
    }

    /// The world pose of the destination frame given the source's. The
    /// translation is `R_source · source_offset` or `R_destination · offset`,
    /// whichever vector has more zeros (a standard DH row's `(a, 0, d)`
    /// saves a third of the products); on a tie the source form, which
    /// does not wait for the rotation.
    #[inline]
    pub fn advance(&self, pose: &Pose<S>) -> Pose<S> {
        let rotation = self.rotations[..self.count]
            .iter()
            .fold(pose.rotation, |m, r| r.right_multiply(&m));
        let moved = if self.source_is_sparser() {
            pose.rotation * self.source_offset
        } else {
            rotation * self.offset
        };
        Pose {
            translation: pose.translation + moved,
            rotation,
        }
    }
}

/// A rigid pose `(R, p)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose<S: Scalar> {
    /// Orientation.
    pub rotation: Matrix3<S>,
    /// Position.
    pub translation: Vector3<S>,
}

impl<S: Scalar> Pose<S> {
    /// The identity pose.
    #[inline]
    pub fn identity() -> Self {
        Pose {
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        }
    }

    /// From a spec transform (its rotation as [`nearest_rotation`] takes it).
    pub fn from_transform(t: &Transform) -> Self {
        Pose {
            rotation: nearest_rotation(&t.rotation).map(S::from_f64),
            translation: Vector3::from_fn(|r, _| S::from_f64(t.translation[r])),
        }
    }

    /// `self · other`.
    #[inline]
    pub fn compose(&self, other: &Pose<S>) -> Pose<S> {
        Pose {
            rotation: self.rotation * other.rotation,
            translation: self.translation + self.rotation * other.translation,
        }
    }

    /// The 4×4 homogeneous matrix.
    pub fn to_homogeneous(&self) -> Matrix4<S> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotation);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.translation);
        m
    }
}

/// A joint axis in the joint frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointAxis<S: Scalar> {
    /// A principal axis, possibly reversed.
    Principal {
        /// The axis.
        axis: Axis,
        /// Whether it points the negative way.
        negative: bool,
    },
    /// Any unit vector.
    General(Vector3<S>),
}

impl<S: Scalar> JointAxis<S> {
    fn from_unit(u: [f64; 3]) -> Self {
        for (k, axis) in [Axis::X, Axis::Y, Axis::Z].into_iter().enumerate() {
            let others_zero = (0..3).all(|j| j == k || u[j] == 0.0);
            if others_zero && u[k].abs() == 1.0 {
                return JointAxis::Principal {
                    axis,
                    negative: u[k] < 0.0,
                };
            }
        }
        JointAxis::General(Vector3::from_fn(|r, _| S::from_f64(u[r])))
    }

    /// The unit vector `u`.
    #[inline]
    pub fn unit(&self) -> Vector3<S> {
        match *self {
            JointAxis::Principal { axis, negative } => {
                let one = if negative { -S::one() } else { S::one() };
                let mut u = Vector3::zeros();
                u[axis as usize] = one;
                u
            }
            JointAxis::General(u) => u,
        }
    }

    /// The rotation by the angle with sine `s` and cosine `c` about `u`
    /// (Rodrigues: `R = c I + s [u]× + (1 − c) u uᵀ`).
    #[inline]
    pub fn rotation(&self, s: S, c: S) -> Rotation<S> {
        match *self {
            JointAxis::Principal { axis, negative } => Rotation::Axial {
                axis,
                sin: if negative { -s } else { s },
                cos: c,
            },
            JointAxis::General(u) => {
                let ux = Matrix3::new(
                    S::zero(),
                    -u.z,
                    u.y,
                    u.z,
                    S::zero(),
                    -u.x,
                    -u.y,
                    u.x,
                    S::zero(),
                );
                Rotation::Matrix(
                    Matrix3::identity() * c + ux * s + u * u.transpose() * (S::one() - c),
                )
            }
        }
    }
}

/// A spec's rotation matrix as the chain uses it: as given when it is
/// orthonormal to rounding (`|RᵀR − I| ≤ 1e-12`: every `rpy`, every exact
/// quarter turn, bit for bit), else the nearest rotation (`U Vᵀ` of its
/// singular value decomposition). Validation accepts `|RᵀR − I| ≤ 1e-6`
/// (a matrix typed with six to eight digits); the algorithms read `Rᵀ` as
/// the inverse and an offset in either frame's axes, which agree only for
/// a true rotation.
pub fn nearest_rotation(rows: &[[f64; 3]; 3]) -> Matrix3<f64> {
    let r = Matrix3::from_fn(|i, j| rows[i][j]);
    let error = (r.transpose() * r - Matrix3::identity()).abs().max();
    if error <= 1e-12 || !error.is_finite() {
        return r;
    }
    match r.try_svd(true, true, f64::EPSILON, 200) {
        Some(nalgebra::SVD {
            u: Some(u),
            v_t: Some(v_t),
            ..
        }) => u * v_t,
        _ => r,
    }
}

/// A DH row's placements before and after its joint motion and the
/// constant added to `q`: `(pre, offset, post)`, with `d` and `a` of any
/// scalar (symbols for the study's closed forms).
pub fn dh_placements<S: Scalar>(
    convention: Convention,
    kind: JointKind,
    theta: Angle,
    d: S,
    a: S,
    alpha: Angle,
) -> (Placement<S>, S, Placement<S>) {
    let (sa, ca) = angle_sin_cos::<S>(alpha);
    let (st, ct) = angle_sin_cos::<S>(theta);
    let rx = Rotation::Axial {
        axis: Axis::X,
        sin: sa,
        cos: ca,
    };
    let rz = Rotation::Axial {
        axis: Axis::Z,
        sin: st,
        cos: ct,
    };
    let zero = S::zero();
    match (convention, kind) {
        // T = Rz(θ+q) · [Tz(d) Tx(a) Rx(α)]
        (Convention::Standard, JointKind::Revolute) => (
            Placement::identity(),
            angle_value::<S>(theta),
            Placement::with(
                &[rx],
                Vector3::new(a, d * sa, d * ca),
                Vector3::new(a, zero, d),
            ),
        ),
        // T = [Rz(θ)] · Tz(d+q) · [Tx(a) Rx(α)]
        (Convention::Standard, JointKind::Prismatic) => (
            Placement::with(&[rz], Vector3::zeros(), Vector3::zeros()),
            d,
            Placement::with(
                &[rx],
                Vector3::new(a, zero, zero),
                Vector3::new(a, zero, zero),
            ),
        ),
        // T = [Rx(α) Tx(a) Tz(d)] · Rz(θ+q)
        (Convention::Modified, JointKind::Revolute) => (
            Placement::with(
                &[rx],
                Vector3::new(a, zero, d),
                Vector3::new(a, -(d * sa), d * ca),
            ),
            angle_value::<S>(theta),
            Placement::identity(),
        ),
        // T = [Rx(α) Tx(a) Rz(θ)] · Tz(d+q)
        (Convention::Modified, JointKind::Prismatic) => (
            Placement::with(
                &[rx, rz],
                Vector3::new(a * ct, -(a * st), zero),
                Vector3::new(a, zero, zero),
            ),
            d,
            Placement::identity(),
        ),
    }
}

/// A joint's motion at one value of its variable, from its joint frame
/// to its moved frame.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Motion<S: Scalar> {
    /// A rotation (vectors of the moved frame are `R v` in the joint frame).
    Rotate(Rotation<S>),
    /// A translation: the moved origin at `δ` in the joint frame.
    Slide(Vector3<S>),
}

impl<S: Scalar> Motion<S> {
    /// Joint `k`'s motion at `q_k` (the joint's constant offset added).
    pub(crate) fn of<const N: usize>(chain: &Chain<S, N>, k: usize, q: S) -> Self {
        let joint = &chain.joints[k];
        match joint.kind {
            JointKind::Revolute => {
                let (s, c) = chain.joint_angle(k, q);
                Motion::Rotate(joint.axis.rotation(s, c))
            }
            JointKind::Prismatic => Motion::Slide(joint.axis.unit() * (q + joint.offset)),
        }
    }
}

/// One joint of the chain: `parent frame → pre → motion(q) → post → link frame`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainJoint<S: Scalar> {
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Parent link frame → joint frame.
    pub pre: Placement<S>,
    /// Axis in the joint frame.
    pub axis: JointAxis<S>,
    /// Constant added to `q` (angle or length).
    pub offset: S,
    /// Moved joint frame → link frame.
    pub post: Placement<S>,
    /// Reflected rotor inertia, added to `B`'s diagonal.
    pub armature: S,
}

/// Inertial parameters of a link about its **frame origin**, in its axes:
/// the 10 parameters τ is linear in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainLink<S: Scalar> {
    /// Mass `m`.
    pub mass: S,
    /// First moment `h = m r_c`.
    pub first_moment: Vector3<S>,
    /// Inertia about the frame origin `I_o = I_c + m (r_cᵀ r_c 1 − r_c r_cᵀ)`.
    pub inertia: Matrix3<S>,
    /// Centre of mass `r_c` and inertia about it `I_c`, when the link comes
    /// from spec data. The RNE then uses the centroidal form, which folds
    /// better (published inertias are mostly diagonal about the centre of
    /// mass, rarely about the joint); `None` (parameters as given, e.g.
    /// symbols for the regressor) uses the first-moment form, linear in
    /// the parameters.
    pub centroidal: Option<(Vector3<S>, Matrix3<S>)>,
}

/// Number of inertial parameters per link.
pub const PARAMS_PER_LINK: usize = 10;

impl<S: Scalar> ChainLink<S> {
    /// From spec data (inertia about the centre of mass), by the parallel-axis theorem.
    pub fn from_link(link: &Link) -> Self {
        let m = link.mass;
        let c = nalgebra::Vector3::from(link.com);
        let ic = nalgebra::Matrix3::from_fn(|r, k| link.inertia[r][k]);
        let io = ic + (nalgebra::Matrix3::identity() * c.dot(&c) - c * c.transpose()) * m;
        ChainLink {
            mass: S::from_f64(m),
            first_moment: (c * m).map(S::from_f64),
            inertia: io.map(S::from_f64),
            centroidal: Some((c.map(S::from_f64), ic.map(S::from_f64))),
        }
    }

    /// From the parameter vector `[m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]`.
    pub fn from_parameters(p: &[S; PARAMS_PER_LINK]) -> Self {
        ChainLink {
            mass: p[0],
            first_moment: Vector3::new(p[1], p[2], p[3]),
            inertia: Matrix3::new(p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9]),
            centroidal: None,
        }
    }

    /// The parameter vector `[m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]`.
    pub fn parameters(&self) -> [S; PARAMS_PER_LINK] {
        let (h, i) = (&self.first_moment, &self.inertia);
        [
            self.mass,
            h.x,
            h.y,
            h.z,
            i[(0, 0)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 1)],
            i[(1, 2)],
            i[(2, 2)],
        ]
    }
}

/// The chain of an `N`-joint robot over scalar `S`.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain<S: Scalar, const N: usize> {
    /// Joints, base to tip.
    pub joints: [ChainJoint<S>; N],
    /// Links, `links[i]` moved by `joints[i]`.
    pub links: [ChainLink<S>; N],
    /// World → frame 0.
    pub base: Pose<S>,
    /// Last link frame → end effector.
    pub tool: Pose<S>,
    /// Gravity in the world frame.
    pub gravity: Vector3<S>,
    /// Drive parameters (friction is not polynomial, so it stays `f64`).
    pub drives: [Drive; N],
}

impl<S: Scalar, const N: usize> Chain<S, N> {
    /// Compile a spec into a chain. `Err` when `N` is not the spec's DOF.
    /// The spec is not validated here (see [`Spec::validate`]).
    pub fn from_spec(spec: &Spec) -> Result<Self, ModelError> {
        if spec.dof() != N {
            return Err(ModelError::Dof {
                expected: N,
                found: spec.dof(),
            });
        }
        let joints = std::array::from_fn(|i| {
            let j = &spec.joints[i];
            let armature = S::from_f64(j.drive.armature);
            match (&j.geometry, spec.convention, j.kind) {
                (Geometry::Dh { theta, d, a, alpha }, convention, kind) => {
                    let (d, a) = (S::from_f64(*d), S::from_f64(*a));
                    let (pre, offset, post) = dh_placements(convention, kind, *theta, d, a, *alpha);
                    ChainJoint {
                        kind,
                        pre,
                        axis: JointAxis::Principal {
                            axis: Axis::Z,
                            negative: false,
                        },
                        offset,
                        post,
                        armature,
                    }
                }
                (Geometry::Axis { origin, axis }, _, kind) => {
                    let r = nearest_rotation(&origin.rotation);
                    let t = nalgebra::Vector3::from(origin.translation);
                    let rotation = if r == nalgebra::Matrix3::identity() {
                        Vec::new()
                    } else {
                        vec![Rotation::Matrix(r.map(S::from_f64))]
                    };
                    ChainJoint {
                        kind,
                        pre: Placement::with(
                            &rotation,
                            r.tr_mul(&t).map(S::from_f64),
                            t.map(S::from_f64),
                        ),
                        axis: JointAxis::from_unit(*axis),
                        offset: S::zero(),
                        post: Placement::identity(),
                        armature,
                    }
                }
            }
        });
        let base = Pose::from_transform(&spec.base);
        Ok(Chain {
            joints,
            links: std::array::from_fn(|i| ChainLink::from_link(&spec.joints[i].link)),
            base,
            tool: Pose::from_transform(&spec.tool),
            gravity: Vector3::from_fn(|r, _| S::from_f64(spec.gravity[r])),
            drives: std::array::from_fn(|i| spec.joints[i].drive),
        })
    }

    /// Gravity in frame-0 axes, `R_baseᵀ g`.
    pub fn gravity_in_base(&self) -> Vector3<S> {
        self.base.rotation.tr_mul(&self.gravity)
    }

    /// All inertial parameters, link by link (see [`ChainLink::parameters`]);
    /// `P` is `10 N`.
    pub(crate) fn parameters<const P: usize>(&self) -> SVector<S, P> {
        SVector::from_fn(|k, _| self.links[k / PARAMS_PER_LINK].parameters()[k % PARAMS_PER_LINK])
    }

    /// The joint-variable contribution to the joint's motion: `(sin, cos)`
    /// of `q + offset` for a revolute joint.
    #[inline]
    pub(crate) fn joint_angle(&self, i: usize, q: S) -> (S, S) {
        (q + self.joints[i].offset).sin_cos()
    }
}
