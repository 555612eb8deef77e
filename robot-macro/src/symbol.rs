//! The attribute keys as named constants (serde_derive's `Symbol` pattern),
//! and for each attribute the table from its keys to what they set, so a
//! key is spelt once and dispatch is an exhaustive `match`.

use std::fmt;
use syn::Ident;

/// An attribute key as written.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct Symbol(pub &'static str);

impl Symbol {
    /// The key's text.
    pub fn as_str(self) -> &'static str {
        self.0
    }
}

impl PartialEq<Symbol> for Ident {
    fn eq(&self, word: &Symbol) -> bool {
        self == word.0
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0)
    }
}

/// The attributes the derive reads.
pub const ROBOT: Symbol = Symbol("robot");
/// `#[dh(…)]`.
pub const DH: Symbol = Symbol("dh");
/// `#[inertial(…)]`.
pub const INERTIAL: Symbol = Symbol("inertial");

pub const NAME: Symbol = Symbol("name");
pub const CONVENTION: Symbol = Symbol("convention");
pub const GRAVITY: Symbol = Symbol("gravity");
pub const BASE: Symbol = Symbol("base");
pub const TOOL: Symbol = Symbol("tool");
pub const ALLOW_NONPHYSICAL: Symbol = Symbol("allow_nonphysical");
pub const SKIP: Symbol = Symbol("skip");
pub const SPEC: Symbol = Symbol("spec");
pub const URDF: Symbol = Symbol("urdf");
pub const BASE_LINK: Symbol = Symbol("base_link");
pub const TIP_LINK: Symbol = Symbol("tip_link");
pub const LOCK: Symbol = Symbol("lock");

pub const THETA: Symbol = Symbol("theta");
pub const D: Symbol = Symbol("d");
pub const A: Symbol = Symbol("a");
pub const ALPHA: Symbol = Symbol("alpha");
pub const LIMITS: Symbol = Symbol("limits");
pub const VELOCITY: Symbol = Symbol("velocity");
pub const EFFORT: Symbol = Symbol("effort");
pub const ARMATURE: Symbol = Symbol("armature");
pub const VISCOUS: Symbol = Symbol("viscous");
pub const COULOMB: Symbol = Symbol("coulomb");

pub const MASS: Symbol = Symbol("mass");
pub const COM: Symbol = Symbol("com");
pub const INERTIA: Symbol = Symbol("inertia");

/// The skippable outputs of `skip(…)`.
pub const REGRESSOR: Symbol = Symbol("regressor");
pub const DERIVATIVES: Symbol = Symbol("derivatives");

/// What a `#[robot(…)]` key sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RobotKey {
    Name,
    Convention,
    Gravity,
    Base,
    Tool,
    AllowNonphysical,
    Skip,
    Spec,
    Urdf,
    BaseLink,
    TipLink,
    Lock,
}

/// `#[robot(…)]`'s keys.
pub const ROBOT_KEYS: &[(Symbol, RobotKey)] = &[
    (NAME, RobotKey::Name),
    (CONVENTION, RobotKey::Convention),
    (GRAVITY, RobotKey::Gravity),
    (BASE, RobotKey::Base),
    (TOOL, RobotKey::Tool),
    (ALLOW_NONPHYSICAL, RobotKey::AllowNonphysical),
    (SKIP, RobotKey::Skip),
    (SPEC, RobotKey::Spec),
    (URDF, RobotKey::Urdf),
    (BASE_LINK, RobotKey::BaseLink),
    (TIP_LINK, RobotKey::TipLink),
    (LOCK, RobotKey::Lock),
];

/// What a `#[dh(…)]` key sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum DhKey {
    Theta,
    D,
    A,
    Alpha,
    Name,
    Limits,
    Velocity,
    Effort,
    Armature,
    Viscous,
    Coulomb,
}

/// `#[dh(…)]`'s keys.
pub const DH_KEYS: &[(Symbol, DhKey)] = &[
    (THETA, DhKey::Theta),
    (D, DhKey::D),
    (A, DhKey::A),
    (ALPHA, DhKey::Alpha),
    (NAME, DhKey::Name),
    (LIMITS, DhKey::Limits),
    (VELOCITY, DhKey::Velocity),
    (EFFORT, DhKey::Effort),
    (ARMATURE, DhKey::Armature),
    (VISCOUS, DhKey::Viscous),
    (COULOMB, DhKey::Coulomb),
];

/// What an `#[inertial(…)]` key sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkKey {
    Mass,
    Com,
    Inertia,
}

/// `#[inertial(…)]`'s keys.
pub const LINK_KEYS: &[(Symbol, LinkKey)] = &[
    (MASS, LinkKey::Mass),
    (COM, LinkKey::Com),
    (INERTIA, LinkKey::Inertia),
];

/// The symbols of a key table, for "expected one of" lists.
pub fn names<K>(table: &[(Symbol, K)]) -> Vec<&'static str> {
    table.iter().map(|(s, _)| s.as_str()).collect()
}
