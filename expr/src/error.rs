//! Errors of evaluation and of operations given unsuitable arguments.

use std::fmt;

/// What went wrong while evaluating an expression or a schedule, or while
/// looking a symbol up.
#[derive(Clone, Debug, PartialEq)]
pub enum EvalError {
    /// The expression uses a symbol the environment gives no value.
    MissingSymbol(String),
    /// A symbol name that no expression of this graph uses.
    UnknownSymbol(String),
    /// A division by an exact zero constant at construction, or by a
    /// denominator that evaluated to zero.
    DivisionByZero,
    /// A function outside its domain (`√` of a negative value) or a
    /// non-finite value given for a symbol.
    Domain(String),
    /// An operation that needs a symbol was given another expression.
    NotASymbol(String),
}

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EvalError::MissingSymbol(s) => write!(f, "no value given for symbol `{s}`"),
            EvalError::UnknownSymbol(s) => {
                write!(
                    f,
                    "unknown symbol `{s}`: no expression of this graph uses it"
                )
            }
            EvalError::DivisionByZero => write!(f, "division by zero"),
            EvalError::Domain(s) => write!(f, "outside the domain: {s}"),
            EvalError::NotASymbol(s) => write!(f, "`{s}` is not a symbol"),
        }
    }
}

impl std::error::Error for EvalError {}
