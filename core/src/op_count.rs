//! Operation counts: what the expression engine's schedules, the code
//! generator and the generated `*_OPS` constants report.

/// The arithmetic of a straight-line program, counted as an emitter writing
/// it naively executes it (the figure symbolic-robotics papers report).
///
/// Rules: a sum of `n` terms is `n − 1` additions (a subtraction is an
/// addition); a product of `k` factors is `k − 1` multiplications (a
/// constant factor other than ±1 is a factor; `x²` is one multiplication,
/// `x³` two); a division is one division; `sin_cos` of one argument is one
/// `trig`, as is a lone `sin` or `cos`. Negations and absolute values are
/// not counted: they fold into a neighbouring addition or are a sign-bit
/// operation.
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

impl OpCount {
    /// No operations.
    pub const ZERO: OpCount = OpCount {
        add: 0,
        mul: 0,
        div: 0,
        trig: 0,
        sqrt: 0,
        atan2: 0,
    };

    /// The cost the scheduler minimises when it chooses between two forms of
    /// one value: every operation counts one, except that a division, a
    /// square root, a `sin_cos` and an `atan2` count as the multiplications
    /// they cost on a current core (latency, roughly).
    #[must_use]
    pub const fn cost(&self) -> u32 {
        self.add + self.mul + 4 * self.div + 4 * self.sqrt + 20 * self.trig + 20 * self.atan2
    }
}

impl core::ops::Add for OpCount {
    type Output = OpCount;
    fn add(self, o: OpCount) -> OpCount {
        OpCount {
            add: self.add + o.add,
            mul: self.mul + o.mul,
            div: self.div + o.div,
            trig: self.trig + o.trig,
            sqrt: self.sqrt + o.sqrt,
            atan2: self.atan2 + o.atan2,
        }
    }
}

impl core::ops::AddAssign for OpCount {
    fn add_assign(&mut self, o: OpCount) {
        *self = *self + o;
    }
}

impl core::iter::Sum for OpCount {
    fn sum<I: Iterator<Item = OpCount>>(iter: I) -> OpCount {
        iter.fold(OpCount::ZERO, |a, b| a + b)
    }
}

impl core::fmt::Display for OpCount {
    /// `"12 mul + 9 add + 1 div"`: multiplications and additions always, the
    /// other kinds when present.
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
