//! Where each part of a spec was written, so a validation error about
//! "link 2, mass" lands on the `mass = …` the user typed.

use crate::symbol::{BASE, DhKey, GRAVITY, LinkKey, NAME, TOOL};
use proc_macro2::Span;
use std::collections::BTreeMap;
use symdyn_model::{Field, Location, ValidationError};

/// The validation field a `#[dh]` key sets.
pub fn field_of_dh(key: DhKey) -> Field {
    match key {
        DhKey::Theta => Field::Theta,
        DhKey::D => Field::D,
        DhKey::A => Field::A,
        DhKey::Alpha => Field::Alpha,
        DhKey::Name => Field::Name,
        DhKey::Limits => Field::PositionLimit,
        DhKey::Velocity => Field::VelocityLimit,
        DhKey::Effort => Field::EffortLimit,
        DhKey::Armature => Field::Armature,
        DhKey::Viscous => Field::Viscous,
        DhKey::Coulomb => Field::Coulomb,
    }
}

/// The validation field an `#[inertial]` key sets.
pub fn field_of_link(key: LinkKey) -> Field {
    match key {
        LinkKey::Mass => Field::Mass,
        LinkKey::Com => Field::Com,
        LinkKey::Inertia => Field::Inertia,
    }
}

/// Spans of the rows and their values.
pub struct Spans {
    /// The derived type's name: the fallback for errors about the whole robot.
    pub ident: Span,
    /// `#[robot]` keys.
    pub robot: BTreeMap<&'static str, Span>,
    /// Each `#[dh]` row.
    pub joint_rows: Vec<Span>,
    /// Each `#[inertial]` row.
    pub link_rows: Vec<Span>,
    fields: Vec<(usize, Field, Span)>,
    file: Option<Span>,
}

impl Spans {
    /// No spans recorded yet.
    pub fn new(ident: Span) -> Self {
        Spans {
            ident,
            robot: BTreeMap::new(),
            joint_rows: Vec::new(),
            link_rows: Vec::new(),
            fields: Vec::new(),
            file: None,
        }
    }

    /// Records where joint/link `index`'s `field` was written.
    pub fn insert(&mut self, index: usize, field: Field, span: Span) {
        self.fields.push((index, field, span));
    }

    /// The spec came from a file named at `span`: every error points there.
    pub fn set_file(&mut self, span: Span) {
        self.file = Some(span);
    }

    /// Best span for joint/link `index`'s `field`: the value, else the row,
    /// else the type.
    pub fn field(&self, index: usize, field: Field) -> Span {
        if let Some(file) = self.file {
            return file;
        }
        let row = match field {
            Field::Mass | Field::Com | Field::Inertia => self.link_rows.get(index),
            _ => self.joint_rows.get(index),
        };
        self.fields
            .iter()
            .find(|(i, f, _)| *i == index && *f == field)
            .map(|(_, _, span)| span)
            .or(row)
            .copied()
            .unwrap_or(self.ident)
    }

    /// Best span for a robot-level key.
    pub fn robot(&self, key: &str) -> Span {
        self.file
            .or_else(|| self.robot.get(key).copied())
            .unwrap_or(self.ident)
    }

    /// Where a validation error belongs.
    pub fn of_error(&self, error: &ValidationError) -> Span {
        match error.location() {
            Location::Joint(i) => self.field(i, error.field()),
            Location::Base => self.robot(BASE.as_str()),
            Location::Tool => self.robot(TOOL.as_str()),
            Location::Robot => match error.field() {
                Field::Name => self.robot(NAME.as_str()),
                Field::Gravity => self.robot(GRAVITY.as_str()),
                _ => self.file.unwrap_or(self.ident),
            },
        }
    }
}
