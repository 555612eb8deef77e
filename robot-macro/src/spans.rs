//! Where each part of a spec was written, so a validation error about
//! "link 2, mass" lands on the `mass = …` the user typed.

use proc_macro2::Span;
use std::collections::BTreeMap;
use symdyn_model::{Field, Location, ValidationError};

/// The validation field a row key sets.
pub fn field_of_key(key: &str) -> Field {
    match key {
        "theta" => Field::Theta,
        "d" => Field::D,
        "a" => Field::A,
        "alpha" => Field::Alpha,
        "name" => Field::Name,
        "limits" => Field::PositionLimit,
        "velocity" => Field::VelocityLimit,
        "effort" => Field::EffortLimit,
        "armature" => Field::Armature,
        "viscous" => Field::Viscous,
        "coulomb" => Field::Coulomb,
        "mass" => Field::Mass,
        "com" => Field::Com,
        _ => Field::Inertia,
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
            Location::Base => self.robot("base"),
            Location::Tool => self.robot("tool"),
            Location::Robot => match error.field() {
                Field::Name => self.robot("name"),
                Field::Gravity => self.robot("gravity"),
                _ => self.file.unwrap_or(self.ident),
            },
        }
    }
}
