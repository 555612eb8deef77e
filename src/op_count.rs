//! Operation counts of generated functions.

/// The arithmetic of one generated function, counted on the emitted code:
/// the figure symbolic-robotics papers report. A `sin_cos` pair counts as
/// one `trig`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct OpCount {
    /// Additions and subtractions.
    pub add: u32,
    /// Multiplications.
    pub mul: u32,
    /// Divisions.
    pub div: u32,
    /// `sin`, `cos` and `sin_cos` calls.
    pub trig: u32,
    /// Square roots.
    pub sqrt: u32,
    /// `atan2` calls.
    pub atan2: u32,
}

impl core::fmt::Display for OpCount {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "{} mul + {} add", self.mul, self.add)?;
        for (n, what) in [
            (self.div, "div"),
            (self.trig, "trig"),
            (self.sqrt, "sqrt"),
            (self.atan2, "atan2"),
        ] {
            if n > 0 {
                write!(f, " + {n} {what}")?;
            }
        }
        Ok(())
    }
}
