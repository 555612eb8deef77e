//! What a validation error says: where in the spec ([`Location`]), which
//! field ([`Field`]) and what is wrong.

use std::fmt;

/// Where in the spec an error is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// The robot as a whole (name, DOF, gravity).
    Robot,
    /// The base transform.
    Base,
    /// The tool transform.
    Tool,
    /// Joint `i` (0-based) or the link it moves.
    Joint(usize),
}

/// Which field of the spec an error is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    /// Robot or joint name.
    Name,
    /// Number of joints.
    Dof,
    /// Gravity vector.
    Gravity,
    /// Rotation of the base or tool transform.
    Rotation,
    /// Translation of the base or tool transform.
    Translation,
    /// DH `theta`.
    Theta,
    /// DH `d`.
    D,
    /// DH `a`.
    A,
    /// DH `alpha`.
    Alpha,
    /// URDF-style joint origin.
    Origin,
    /// URDF-style joint axis.
    Axis,
    /// Position limits.
    PositionLimit,
    /// Velocity limit.
    VelocityLimit,
    /// Effort limit.
    EffortLimit,
    /// Drive armature.
    Armature,
    /// Drive viscous friction.
    Viscous,
    /// Drive Coulomb friction.
    Coulomb,
    /// Link mass.
    Mass,
    /// Link centre of mass.
    Com,
    /// Link inertia.
    Inertia,
    /// The chain as a whole: products of its masses, lengths and gravity.
    Scale,
}

impl Field {
    /// The field's name as written in a TOML spec file.
    pub fn key(self) -> &'static str {
        match self {
            Field::Name => "name",
            Field::Dof => "joint",
            Field::Gravity => "gravity",
            Field::Rotation => "rotation",
            Field::Translation => "translation",
            Field::Theta => "theta",
            Field::D => "d",
            Field::A => "a",
            Field::Alpha => "alpha",
            Field::Origin => "origin",
            Field::Axis => "axis",
            Field::PositionLimit => "limits.position",
            Field::VelocityLimit => "limits.velocity",
            Field::EffortLimit => "limits.effort",
            Field::Armature => "drive.armature",
            Field::Viscous => "drive.viscous",
            Field::Coulomb => "drive.coulomb",
            Field::Mass => "mass",
            Field::Com => "com",
            Field::Inertia => "inertia",
            Field::Scale => "scale",
        }
    }
}

/// One validation failure.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidationError {
    location: Location,
    field: Field,
    message: String,
}

impl ValidationError {
    pub(super) fn new(location: Location, field: Field, message: impl Into<String>) -> Self {
        ValidationError {
            location,
            field,
            message: message.into(),
        }
    }

    /// Where the error is.
    pub fn location(&self) -> Location {
        self.location
    }

    /// The 0-based joint (= link) index, when the error is in a joint or link.
    pub fn joint(&self) -> Option<usize> {
        match self.location {
            Location::Joint(i) => Some(i),
            _ => None,
        }
    }

    /// The field at fault.
    pub fn field(&self) -> Field {
        self.field
    }

    /// What is wrong, without the location.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for ValidationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let part = match self.field {
            Field::Mass | Field::Com | Field::Inertia => "link",
            _ => "joint",
        };
        match self.location {
            Location::Robot => write!(f, "robot `{}`", self.field.key())?,
            Location::Base => write!(f, "base `{}`", self.field.key())?,
            Location::Tool => write!(f, "tool `{}`", self.field.key())?,
            Location::Joint(i) => write!(f, "{part} {} `{}`", i + 1, self.field.key())?,
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for ValidationError {}
