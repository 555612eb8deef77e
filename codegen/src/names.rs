//! Local names in generated functions: `q1`, `qd1` for inputs, `s1`/`c1`
//! for sin/cos of `q1`, `s23` for `q2 + q3`, entry names like `b12` (row 1,
//! column 2, 1-based like the textbook) and temporaries `t1, t2, …`.

use std::collections::BTreeSet;

/// The names taken in one function body.
#[derive(Default)]
pub struct Names {
    used: BTreeSet<String>,
    temporaries: usize,
    angles: usize,
}

impl Names {
    /// A body whose inputs are already called `inputs`.
    pub fn with_inputs(inputs: impl IntoIterator<Item = String>) -> Self {
        Names {
            used: inputs.into_iter().collect(),
            ..Names::default()
        }
    }

    /// `name`, or `name_2`, `name_3`, … when taken.
    pub fn claim(&mut self, name: &str) -> String {
        let mut candidate = name.to_owned();
        let mut k = 2;
        while self.used.contains(&candidate) {
            candidate = format!("{name}_{k}");
            k += 1;
        }
        self.used.insert(candidate.clone());
        candidate
    }

    /// The next temporary, `t1`, `t2`, ….
    pub fn temporary(&mut self) -> String {
        loop {
            self.temporaries += 1;
            let name = format!("t{}", self.temporaries);
            if !self.used.contains(&name) {
                self.used.insert(name.clone());
                return name;
            }
        }
    }

    /// Names of the sine and cosine of the angle labelled `label` (`1` for
    /// `q1`, `23` for `q2 + q3`; empty for other angles: `sa1`/`ca1`, …).
    pub fn sin_cos(&mut self, label: &str) -> (String, String) {
        if label.is_empty() {
            self.angles += 1;
            let n = self.angles;
            return (self.claim(&format!("sa{n}")), self.claim(&format!("ca{n}")));
        }
        (
            self.claim(&format!("s{label}")),
            self.claim(&format!("c{label}")),
        )
    }
}

/// Entry `(i, j)` (0-based) of a matrix called `prefix`, printed 1-based:
/// `b12`, or `b1_10` when an index has two digits.
pub fn entry(prefix: &str, i: usize, j: usize) -> String {
    if i < 9 && j < 9 {
        format!("{prefix}{}{}", i + 1, j + 1)
    } else {
        format!("{prefix}{}_{}", i + 1, j + 1)
    }
}

/// Element `i` (0-based) of a vector called `prefix`, printed 1-based: `tau1`.
pub fn element(prefix: &str, i: usize) -> String {
    format!("{prefix}{}", i + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_textbook_indexed() {
        let mut n = Names::with_inputs(["q1".to_owned(), "t1".to_owned()]);
        assert_eq!(n.temporary(), "t2");
        assert_eq!(n.claim("b11"), "b11");
        assert_eq!(n.claim("b11"), "b11_2");
        assert_eq!(n.sin_cos("1"), ("s1".to_owned(), "c1".to_owned()));
        assert_eq!(n.sin_cos(""), ("sa1".to_owned(), "ca1".to_owned()));
        assert_eq!(entry("b", 0, 1), "b12");
        assert_eq!(entry("y", 2, 10), "y3_11");
        assert_eq!(element("tau", 0), "tau1");
    }
}
