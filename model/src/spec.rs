//! The robot description: plain data that every front end (the derive's
//! attributes, TOML spec files, URDF) produces and every algorithm consumes.
//!
//! A [`Spec`] is a serial chain of 1 to 12 revolute or prismatic joints. Joint
//! `i` (0-based) moves link `i`, whose inertial data lives in
//! [`Joint::link`], so joints and links can never disagree in number. All
//! quantities are SI (m, kg, rad, kg·m², N, N·m).

use std::f64::consts::PI;

/// Maximum number of joints of a chain (`symdyn-core`'s, which its DOF
/// dispatch covers).
pub use symdyn_core::MAX_DOF;

/// Which Denavit–Hartenberg convention the [`Geometry::Dh`] rows use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Convention {
    /// Standard DH: `T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)`, link `i` rigid with frame `i`.
    #[default]
    Standard,
    /// Modified (Craig) DH: `T_i = Rx(alpha) Tx(a) Rz(theta) Tz(d)`.
    Modified,
}

/// A revolute joint rotates about its axis, a prismatic one slides along it
/// (`symdyn-core`'s type, shared with the generated code).
pub use symdyn_core::JointKind;

/// A constant angle; when it was written as a rational multiple of pi
/// (`"pi/2"`) the fraction is kept so the symbolic run stays exact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angle {
    radians: f64,
    pi_fraction: Option<(i64, i64)>,
}

impl Angle {
    /// The zero angle (exact).
    pub const ZERO: Angle = Angle {
        radians: 0.0,
        pi_fraction: Some((0, 1)),
    };

    /// An angle in radians, as given (zero is recognised as exact).
    pub fn radians(radians: f64) -> Self {
        Angle {
            radians,
            pi_fraction: (radians == 0.0).then_some((0, 1)),
        }
    }

    /// The exact angle `p/q · pi`. `q` must be non-zero (a zero `q` gives a
    /// non-finite angle, which validation reports).
    pub fn pi_times(p: i64, q: i64) -> Self {
        Angle {
            radians: p as f64 * PI / q as f64,
            pi_fraction: if q == 0 { None } else { Some((p, q)) },
        }
    }

    /// The angle in radians.
    pub fn value(&self) -> f64 {
        self.radians
    }

    /// `Some((p, q))` when the angle is exactly `p/q · pi`.
    pub fn pi_fraction(&self) -> Option<(i64, i64)> {
        self.pi_fraction
    }
}

impl From<f64> for Angle {
    fn from(radians: f64) -> Self {
        Angle::radians(radians)
    }
}

/// A rigid transform: `p' = rotation · p + translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Rotation matrix, row-major (`rotation[row][col]`).
    pub rotation: [[f64; 3]; 3],
    /// Translation.
    pub translation: [f64; 3],
}

impl Default for Transform {
    fn default() -> Self {
        Transform::IDENTITY
    }
}

impl Transform {
    /// The identity transform.
    pub const IDENTITY: Transform = Transform {
        rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        translation: [0.0; 3],
    };

    /// A pure translation.
    pub fn translation(translation: [f64; 3]) -> Self {
        Transform {
            translation,
            ..Transform::IDENTITY
        }
    }

    /// Rotation from roll–pitch–yaw (URDF convention, `R = Rz(yaw) Ry(pitch) Rx(roll)`)
    /// and a translation.
    pub fn from_rpy(rpy: [f64; 3], translation: [f64; 3]) -> Self {
        let [roll, pitch, yaw] = rpy;
        let (sr, cr) = roll.sin_cos();
        let (sp, cp) = pitch.sin_cos();
        let (sy, cy) = yaw.sin_cos();
        Transform {
            rotation: [
                [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                [-sp, cp * sr, cp * cr],
            ],
            translation,
        }
    }

    /// Whether this is exactly the identity.
    pub fn is_identity(&self) -> bool {
        *self == Transform::IDENTITY
    }

    /// The composition `self · other`.
    pub fn compose(&self, other: &Transform) -> Transform {
        let a = &self.rotation;
        let b = &other.rotation;
        let mut rotation = [[0.0; 3]; 3];
        let mut translation = self.translation;
        for r in 0..3 {
            for c in 0..3 {
                rotation[r][c] = (0..3).map(|k| a[r][k] * b[k][c]).sum();
            }
            translation[r] += (0..3).map(|k| a[r][k] * other.translation[k]).sum::<f64>();
        }
        Transform {
            rotation,
            translation,
        }
    }
}

/// Where a joint sits on its parent link and how it moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Geometry {
    /// One row of a DH table in the robot's [`Convention`]. The parameter
    /// that carries the joint variable (`theta` for a revolute joint, `d`
    /// for a prismatic one) holds the constant offset added to `q`.
    Dh {
        /// Rotation about z (offset for a revolute joint).
        theta: Angle,
        /// Translation along z (offset for a prismatic joint).
        d: f64,
        /// Translation along x.
        a: f64,
        /// Rotation about x.
        alpha: Angle,
    },
    /// URDF style: the joint frame is `origin` in the parent link's frame;
    /// the joint rotates about / slides along the unit `axis` of that frame,
    /// and the child link's frame is the moved joint frame.
    Axis {
        /// Parent link frame → joint frame at `q = 0`.
        origin: Transform,
        /// Unit joint axis in the joint frame.
        axis: [f64; 3],
    },
}

/// Joint limits; `None` means unlimited.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Limits {
    /// `[lower, upper]` position limit (rad or m).
    pub position: Option<[f64; 2]>,
    /// Maximum speed magnitude.
    pub velocity: Option<f64>,
    /// Maximum torque / force magnitude.
    pub effort: Option<f64>,
}

impl Limits {
    /// The position `q` within the position limits, or `None` when it is
    /// outside them: for a revolute joint, the equivalent `q + 2πk` nearest
    /// to `q` that lies within them (the same pose of the joint).
    pub fn admit(&self, kind: JointKind, q: f64) -> Option<f64> {
        let Some([lo, hi]) = self.position else {
            return Some(q);
        };
        let inside = |x: f64| (lo..=hi).contains(&x);
        if inside(q) || kind == JointKind::Prismatic {
            return inside(q).then_some(q);
        }
        let turn = 2.0 * PI;
        let k = if q < lo {
            ((lo - q) / turn).ceil()
        } else {
            -((q - hi) / turn).ceil()
        };
        let shifted = q + k * turn;
        inside(shifted).then_some(shifted)
    }
}

/// Drive-train parameters, all on the **joint side** (as the Robotics
/// Toolbox's `G² Jm`, `G² B`, `|G| Tc`).
///
/// `armature` adds to `B(q)`'s diagonal; the friction torque
/// `τ_f = viscous · q̇ + (coulomb[0] if q̇ > 0, coulomb[1] if q̇ < 0, else 0)`
/// adds to the inverse-dynamics torque.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Drive {
    /// Reflected rotor inertia `G² J_m` (kg·m² or kg).
    pub armature: f64,
    /// Viscous friction coefficient (N·m·s/rad or N·s/m).
    pub viscous: f64,
    /// Coulomb friction `[τ_c⁺, τ_c⁻]` for positive and negative speed
    /// (`τ_c⁺ ≥ 0 ≥ τ_c⁻`).
    pub coulomb: [f64; 2],
}

impl Drive {
    /// Whether every parameter is zero (no drive dynamics).
    pub fn is_zero(&self) -> bool {
        *self == Drive::default()
    }

    /// Whether it has viscous or Coulomb friction, which adds to the torque.
    pub fn has_friction(&self) -> bool {
        self.viscous != 0.0 || self.coulomb != [0.0, 0.0]
    }
}

/// Inertial data of one link, in the link's own frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the link frame (m).
    pub com: [f64; 3],
    /// Inertia tensor about the centre of mass, in link-frame axes (kg·m²),
    /// row-major, symmetric.
    pub inertia: [[f64; 3]; 3],
}

/// A body axis, for the shape constructors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyAxis {
    /// The link frame's x axis.
    X,
    /// The link frame's y axis.
    Y,
    /// The link frame's z axis.
    Z,
}

impl BodyAxis {
    fn index(self) -> usize {
        match self {
            BodyAxis::X => 0,
            BodyAxis::Y => 1,
            BodyAxis::Z => 2,
        }
    }
}

impl Link {
    /// A link with the given mass, centre of mass and inertia entries about
    /// the centre of mass `[ixx, iyy, izz, ixy, ixz, iyz]`.
    pub fn new(mass: f64, com: [f64; 3], inertia: [f64; 6]) -> Self {
        let [xx, yy, zz, xy, xz, yz] = inertia;
        Link {
            mass,
            com,
            inertia: [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]],
        }
    }

    /// A point mass (zero inertia about its centre).
    pub fn point_mass(mass: f64, com: [f64; 3]) -> Self {
        Link::new(mass, com, [0.0; 6])
    }

    /// Solid box of edge lengths `size = [x, y, z]` centred at `com`:
    /// `Ixx = m(y² + z²)/12` and cyclically.
    pub fn solid_box(mass: f64, com: [f64; 3], size: [f64; 3]) -> Self {
        let [x, y, z] = size.map(|s| s * s);
        Link::new(
            mass,
            com,
            [
                mass * (y + z) / 12.0,
                mass * (x + z) / 12.0,
                mass * (x + y) / 12.0,
                0.0,
                0.0,
                0.0,
            ],
        )
    }

    /// Solid cylinder of `radius` and `length` along `axis` (ERRATA item 3):
    /// `m r²/2` about the axis, `m(3r² + h²)/12` about the two others.
    pub fn cylinder(mass: f64, com: [f64; 3], radius: f64, length: f64, axis: BodyAxis) -> Self {
        let along = mass * radius * radius / 2.0;
        let across = mass * (3.0 * radius * radius + length * length) / 12.0;
        Link::diagonal(mass, com, axis, along, across)
    }

    /// Solid sphere: `2 m r² / 5` about every axis.
    pub fn sphere(mass: f64, com: [f64; 3], radius: f64) -> Self {
        let i = 2.0 * mass * radius * radius / 5.0;
        Link::new(mass, com, [i, i, i, 0.0, 0.0, 0.0])
    }

    /// Thin rod of `length` along `axis`: `m l²/12` across, zero along it
    /// (a degenerate inertia: needs [`Spec::allow_nonphysical`]).
    pub fn rod(mass: f64, com: [f64; 3], length: f64, axis: BodyAxis) -> Self {
        Link::diagonal(mass, com, axis, 0.0, mass * length * length / 12.0)
    }

    fn diagonal(mass: f64, com: [f64; 3], axis: BodyAxis, along: f64, across: f64) -> Self {
        let mut d = [across; 3];
        d[axis.index()] = along;
        Link::new(mass, com, [d[0], d[1], d[2], 0.0, 0.0, 0.0])
    }
}

/// A solid of uniform density a link's inertia is computed from. Every front
/// end (derive, TOML) builds links from shapes through [`Shape::link`], so a
/// size is checked once, by [`Shape::check`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A box of edge lengths `[x, y, z]` (m).
    Box([f64; 3]),
    /// A cylinder of `radius` and `length` (m) along `axis`.
    Cylinder {
        /// Radius (m).
        radius: f64,
        /// Length (m).
        length: f64,
        /// The body axis it lies along.
        axis: BodyAxis,
    },
    /// A sphere of the given radius (m).
    Sphere(f64),
    /// A thin rod of `length` (m) along `axis`.
    Rod {
        /// Length (m).
        length: f64,
        /// The body axis it lies along.
        axis: BodyAxis,
    },
}

impl Shape {
    /// `Err` naming the first size that is not a positive finite number, or
    /// whose square overflows (the inertia squares every size).
    pub fn check(&self) -> Result<(), String> {
        let sizes: Vec<(&str, f64)> = match *self {
            Shape::Box([x, y, z]) => vec![("box x", x), ("box y", y), ("box z", z)],
            Shape::Cylinder { radius, length, .. } => {
                vec![("cylinder radius", radius), ("cylinder length", length)]
            }
            Shape::Sphere(r) => vec![("sphere radius", r)],
            Shape::Rod { length, .. } => vec![("rod length", length)],
        };
        for (what, v) in sizes {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!(
                    "the {what} must be a positive finite length (m), found {v}"
                ));
            }
            if !(v * v).is_finite() {
                return Err(format!("the {what} {v} squared overflows f64"));
            }
        }
        Ok(())
    }

    /// The link of this shape with `mass` and its centre at `com`.
    pub fn link(&self, mass: f64, com: [f64; 3]) -> Link {
        match *self {
            Shape::Box(size) => Link::solid_box(mass, com, size),
            Shape::Cylinder {
                radius,
                length,
                axis,
            } => Link::cylinder(mass, com, radius, length, axis),
            Shape::Sphere(r) => Link::sphere(mass, com, r),
            Shape::Rod { length, axis } => Link::rod(mass, com, length, axis),
        }
    }
}

/// One joint and the link it moves.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Optional name (`q1`, `shoulder`, …); unique when given.
    pub name: Option<String>,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Placement and axis.
    pub geometry: Geometry,
    /// Optional limits.
    pub limits: Limits,
    /// Drive-train parameters (all zero: none).
    pub drive: Drive,
    /// The link this joint moves.
    pub link: Link,
}

impl Joint {
    /// A DH joint with no name, limits or drive.
    pub fn dh(kind: JointKind, theta: Angle, d: f64, a: f64, alpha: Angle, link: Link) -> Self {
        Joint {
            name: None,
            kind,
            geometry: Geometry::Dh { theta, d, a, alpha },
            limits: Limits::default(),
            drive: Drive::default(),
            link,
        }
    }
}

/// A serial robot.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// Robot name.
    pub name: String,
    /// DH convention of the [`Geometry::Dh`] joints.
    pub convention: Convention,
    /// Gravity acceleration in the world frame (m/s²), e.g. `[0, 0, -9.81]`.
    pub gravity: [f64; 3],
    /// World → frame 0.
    pub base: Transform,
    /// Last link frame → end effector.
    pub tool: Transform,
    /// The joints, base to tip.
    pub joints: Vec<Joint>,
    /// Opt-out for reproducing published, non-physical data as is (the
    /// Robotics Toolbox's Puma 560 and Stanford arm): when `true`,
    /// validation still rejects non-finite numbers and structural errors but
    /// accepts zero masses, singular or triangle-violating inertias and
    /// implausibly distant centres of mass. TOML: `allow_nonphysical = true`.
    pub allow_nonphysical: bool,
    /// What a front end removed to reach this serial chain (URDF: locked
    /// joints and merged links), in the order it did so; empty for DH specs.
    /// Plain data for the generated doc comment and `symdyn generate`'s
    /// header (see [`Spec::reduction_lines`]); validation reads the merged
    /// links' distances.
    pub reductions: Vec<Reduction>,
}

/// Why a joint off the chain sits where it was locked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LockSource {
    /// Its zero, clamped into its position limits.
    Default,
    /// A value the user gave (`lock(name = value)`, `--lock name=value`).
    User,
    /// A `<mimic>` joint: `multiplier · master + offset`.
    Mimic,
}

/// One step of reducing a robot description to the serial chain.
#[derive(Clone, Debug, PartialEq)]
pub enum Reduction {
    /// A movable joint off the base→tip path, locked at `value` (rad or m).
    Locked {
        /// The joint's name.
        joint: String,
        /// Where it is locked.
        value: f64,
        /// Why there.
        source: LockSource,
    },
    /// A link whose inertia was merged into the chain link `into` (its
    /// nearest moving ancestor on the path) at the locked pose.
    Merged {
        /// The merged link.
        link: String,
        /// The chain link (the child link of a movable path joint) it joined.
        into: String,
        /// Its mass (kg).
        mass: f64,
        /// How much longer it makes the chain (m), for the centre-of-mass
        /// plausibility check: the distance of its frame from the path link
        /// its branch hangs from, 0 for a link on the path (whose offset the
        /// chain already counts).
        distance: f64,
    },
    /// A link rigid with the fixed base (before the first movable joint, or
    /// outside the base link's subtree): no dynamic effect, listed only.
    OnBase {
        /// The link.
        link: String,
        /// Its mass (kg).
        mass: f64,
    },
    /// A `<mimic>` on a fixed joint: a fixed joint has no coordinate to
    /// follow its master with (urdfdom and Pinocchio ignore it too), so it
    /// stays at its origin.
    FixedMimic {
        /// The fixed joint.
        joint: String,
        /// The joint its `<mimic>` names.
        master: String,
    },
}

impl std::fmt::Display for Reduction {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Reduction::Locked {
                joint,
                value,
                source,
            } => {
                let why = match source {
                    LockSource::Default => "its zero clamped into its limits",
                    LockSource::User => "given",
                    LockSource::Mimic => "mimic of its master",
                };
                write!(f, "locked joint `{joint}` at {value} ({why})")
            }
            Reduction::Merged {
                link, into, mass, ..
            } => {
                write!(f, "merged link `{link}` ({mass} kg) into `{into}`")
            }
            Reduction::OnBase { link, mass } => write!(
                f,
                "link `{link}` ({mass} kg) is rigid with the fixed base: no dynamic effect"
            ),
            Reduction::FixedMimic { joint, master } => write!(
                f,
                "fixed joint `{joint}` has a <mimic> of `{master}`, which cannot move it: it stays at its origin"
            ),
        }
    }
}

impl Spec {
    /// One line per entry of [`Spec::reductions`] (locked joints with their
    /// values, merged links, links on the fixed base), for doc comments and
    /// file headers.
    pub fn reduction_lines(&self) -> Vec<String> {
        self.reductions.iter().map(ToString::to_string).collect()
    }

    /// An empty standard-DH robot with gravity `(0, 0, -9.81)`.
    pub fn new(name: impl Into<String>) -> Self {
        Spec {
            name: name.into(),
            convention: Convention::Standard,
            gravity: [0.0, 0.0, -9.81],
            base: Transform::IDENTITY,
            tool: Transform::IDENTITY,
            joints: Vec::new(),
            allow_nonphysical: false,
            reductions: Vec::new(),
        }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Joint `i`'s name, or `q{i+1}` when it has none.
    pub fn joint_name(&self, i: usize) -> String {
        self.joints
            .get(i)
            .and_then(|j| j.name.clone())
            .unwrap_or_else(|| format!("q{}", i + 1))
    }

    /// The study's 3-DoF revolute–prismatic–revolute arm (ERRATA, "The robot").
    pub fn study_rpr() -> Self {
        let mut spec = Spec::new("rpr");
        spec.base = Transform::translation([0.0, 0.0, 0.15]);
        spec.joints = vec![
            Joint::dh(
                JointKind::Revolute,
                Angle::ZERO,
                0.0,
                0.40,
                Angle::ZERO,
                Link::solid_box(3.5186, [-0.20, 0.0, 0.0], [0.40, 0.05, 0.05]),
            ),
            Joint::dh(
                JointKind::Prismatic,
                Angle::ZERO,
                0.30,
                0.0,
                Angle::pi_times(1, 2),
                Link::solid_box(2.16, [0.0, -0.15, 0.0], [0.05, 0.30, 0.05]),
            ),
            Joint::dh(
                JointKind::Revolute,
                Angle::pi_times(1, 2),
                0.0,
                0.24,
                Angle::ZERO,
                Link::solid_box(2.41, [-0.12, 0.0, 0.0], [0.24, 0.05, 0.05]),
            ),
        ];
        spec
    }
}

#[cfg(test)]
mod tests {
    use super::{JointKind, Limits};
    use std::f64::consts::PI;

    #[test]
    fn positions_are_admitted_within_the_limits_a_revolute_one_a_turn_away() {
        let limits = Limits {
            position: Some([-1.0, 5.0]),
            ..Limits::default()
        };
        assert_eq!(limits.admit(JointKind::Prismatic, 4.31), Some(4.31));
        assert_eq!(limits.admit(JointKind::Prismatic, 5.5), None);
        assert_eq!(limits.admit(JointKind::Revolute, 0.5), Some(0.5));
        // −2 rad is outside [−1, 5]; −2 + 2π = 4.28 is the same pose, inside.
        let admitted = limits.admit(JointKind::Revolute, -2.0).unwrap();
        assert!((admitted - (2.0 * PI - 2.0)).abs() < 1e-15);
        let admitted = limits.admit(JointKind::Revolute, 5.5 + 4.0 * PI).unwrap();
        assert!((admitted - (5.5 - 2.0 * PI)).abs() < 1e-12);
        let narrow = Limits {
            position: Some([0.0, 1.0]),
            ..Limits::default()
        };
        assert_eq!(narrow.admit(JointKind::Revolute, 3.0), None);
        assert_eq!(narrow.admit(JointKind::Revolute, -3.0), None);
        assert_eq!(Limits::default().admit(JointKind::Revolute, 1e9), Some(1e9));
    }
}
