//! Simulation logs: one row per control sample, exportable as CSV.
//!
//! A [`Log`] does not depend on the robot's number of joints, so scenarios on
//! different robots return the same type. Signals a run does not produce
//! (a joint reference under an operational-space controller, parameter
//! estimates of a non-adaptive one) have width 0 and no CSV columns.

use std::io::{self, Write};

/// A vector-valued time series stored row after row.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    width: usize,
    data: Vec<f64>,
}

impl Series {
    /// An empty series whose rows have `width` components.
    pub fn new(width: usize) -> Self {
        Series {
            width,
            data: Vec::new(),
        }
    }

    /// Components per row.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.data.len().checked_div(self.width).unwrap_or(0)
    }

    /// Whether the series has no rows (or no components).
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// Appends a row; a row shorter than the width is padded with NaN (the
    /// signal was not available at that sample).
    ///
    /// # Panics
    ///
    /// If the row is longer than the width (a programming error of the
    /// caller: the simulator sizes every series from the first sample).
    pub fn push(&mut self, row: &[f64]) {
        assert!(
            row.len() <= self.width,
            "row of {} components in a series of width {}",
            row.len(),
            self.width
        );
        self.data.extend_from_slice(row);
        self.data
            .extend(std::iter::repeat_n(f64::NAN, self.width - row.len()));
    }

    /// Row `i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.width..(i + 1) * self.width]
    }

    /// The last row, if any.
    pub fn last(&self) -> Option<&[f64]> {
        self.len().checked_sub(1).map(|i| self.row(i))
    }

    /// Component `j` of every row.
    pub fn component(&self, j: usize) -> impl Iterator<Item = f64> + '_ {
        assert!(
            j < self.width,
            "component {j} of a series of width {}",
            self.width
        );
        self.data.iter().skip(j).step_by(self.width).copied()
    }
}

/// What a simulation recorded, one row per control sample.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Log {
    /// Time [s].
    pub t: Vec<f64>,
    /// Joint positions q.
    pub q: Series,
    /// Joint velocities q̇.
    pub qd: Series,
    /// Joint position reference q_d (width 0 if the controller has none).
    pub q_d: Series,
    /// Joint velocity reference q̇_d (width 0 if none).
    pub qd_d: Series,
    /// Commanded joint torques/forces τ (held over the sample).
    pub tau: Series,
    /// End-effector position x_e in the base frame.
    pub x_e: Series,
    /// End-effector orientation as ZYZ Euler angles (φ, ϑ, ψ).
    pub orientation: Series,
    /// End-effector position reference x_d (width 0 if none).
    pub x_d: Series,
    /// Orientation reference, ZYZ (width 0 if none).
    pub orientation_d: Series,
    /// Compliant reference x_t of admittance control (width 0 if none).
    pub x_t: Series,
    /// Contact wrench h_e = [f; μ] the end effector exerts on the environment.
    pub h_e: Series,
    /// Force reference f_d (width 0 if none).
    pub f_d: Series,
    /// Parameter estimates π̂ of an adaptive controller (width 0 if none).
    pub estimates: Series,
}

/// Names of the signals of a [`Log`], in CSV column order.
const SIGNALS: [&str; 13] = [
    "q",
    "qd",
    "q_d",
    "qd_d",
    "tau",
    "x_e",
    "orientation",
    "x_d",
    "orientation_d",
    "x_t",
    "h_e",
    "f_d",
    "estimates",
];

impl Log {
    fn signals(&self) -> [&Series; 13] {
        [
            &self.q,
            &self.qd,
            &self.q_d,
            &self.qd_d,
            &self.tau,
            &self.x_e,
            &self.orientation,
            &self.x_d,
            &self.orientation_d,
            &self.x_t,
            &self.h_e,
            &self.f_d,
            &self.estimates,
        ]
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Index of the first row at or after time `t` (the last row if none).
    pub fn index_at(&self, t: f64) -> usize {
        self.t
            .partition_point(|&s| s < t)
            .min(self.len().saturating_sub(1))
    }

    /// The CSV header: `t`, then `q1..qN`, `qd1..`, and so on (1-based
    /// component numbers; `x_e` and the other Cartesian signals too).
    pub fn csv_header(&self) -> String {
        let mut header = String::from("t");
        for (name, s) in SIGNALS.iter().zip(self.signals()) {
            for j in 1..=s.width() {
                header.push(',');
                header.push_str(name);
                header.push_str(&j.to_string());
            }
        }
        header
    }

    /// Writes the log as CSV (header, then one line per row; missing values
    /// are empty fields).
    pub fn write_csv(&self, mut w: impl Write) -> io::Result<()> {
        writeln!(w, "{}", self.csv_header())?;
        let signals = self.signals();
        for (i, t) in self.t.iter().enumerate() {
            write!(w, "{t}")?;
            for s in signals {
                if s.width() == 0 {
                    continue;
                }
                for v in s.row(i) {
                    if v.is_nan() {
                        write!(w, ",")?;
                    } else {
                        write!(w, ",{v}")?;
                    }
                }
            }
            writeln!(w)?;
        }
        Ok(())
    }

    /// The CSV text of [`Log::write_csv`].
    pub fn to_csv(&self) -> String {
        let mut out = Vec::new();
        self.write_csv(&mut out)
            .expect("writing to a Vec cannot fail");
        String::from_utf8(out).expect("the CSV is ASCII")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_rows_and_components() {
        let mut s = Series::new(2);
        s.push(&[1.0, 2.0]);
        s.push(&[3.0]);
        assert_eq!(s.len(), 2);
        assert_eq!(s.row(0), &[1.0, 2.0]);
        assert!(s.row(1)[1].is_nan());
        assert_eq!(s.component(0).collect::<Vec<_>>(), vec![1.0, 3.0]);
        assert_eq!(s.last().unwrap()[0], 3.0);
        assert_eq!(Series::new(0).len(), 0);
    }

    #[test]
    fn csv_has_one_column_per_component_and_parses_back() {
        let mut log = Log {
            q: Series::new(2),
            tau: Series::new(2),
            h_e: Series::new(6),
            ..Default::default()
        };
        for k in 0..3 {
            let t = k as f64 * 1e-3;
            log.t.push(t);
            log.q.push(&[t, -t]);
            log.tau.push(&[1.5]);
            log.h_e.push(&[0.0; 6]);
        }
        let csv = log.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "t,q1,q2,tau1,tau2,h_e1,h_e2,h_e3,h_e4,h_e5,h_e6");
        assert_eq!(lines.len(), 4);
        for (k, line) in lines[1..].iter().enumerate() {
            let fields: Vec<&str> = line.split(',').collect();
            assert_eq!(fields.len(), 11);
            let t: f64 = fields[0].parse().unwrap();
            assert_eq!(t, k as f64 * 1e-3);
            assert_eq!(fields[2].parse::<f64>().unwrap(), -t);
            assert_eq!(fields[4], "", "a missing value is an empty field");
        }
        assert_eq!(log.index_at(0.0015), 2);
        assert_eq!(log.index_at(10.0), 2);
    }
}
