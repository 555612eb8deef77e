//! Simulation logs: one row per control sample, exportable as CSV.
//!
//! A [`Log`] does not depend on the robot's number of joints, so scenarios on
//! different robots return the same type. Signals a run does not produce
//! (a joint reference under an operational-space controller, parameter
//! estimates of a non-adaptive one) have width 0 and no CSV columns.
//!
//! The simulator hands each control sample to a [`Recorder`]: a [`Log`]
//! keeps every row (memory grows with the run), a [`CsvWriter`] streams rows
//! to a file and keeps none, and a [`Decimated`] log keeps at most a fixed
//! number of rows (every row while the run fits, then every 2nd, 4th, ...
//! sample, always the first and the last), so a run of any length has
//! bounded memory. A pair of recorders records into both.

use std::borrow::Cow;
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

    /// Removes every row, keeping the allocation.
    pub fn clear(&mut self) {
        self.data.clear();
    }

    /// Keeps rows 0, 2, 4, ... (in place, no allocation).
    fn retain_even_rows(&mut self) {
        let w = self.width;
        let rows = self.len();
        for (to, from) in (0..rows).step_by(2).enumerate() {
            self.data.copy_within(from * w..(from + 1) * w, to * w);
        }
        self.data.truncate(rows.div_ceil(2) * w);
    }

    /// Makes room for `rows` more rows exactly (no growth beyond it).
    fn reserve_exact(&mut self, rows: usize) {
        self.data.reserve_exact(rows * self.width);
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

/// One control sample as the simulator hands it to a [`Recorder`]: the
/// signals of a [`Log`] row, `None` (or empty) for those the run does not
/// produce.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample<'a> {
    /// Time \[s\].
    pub t: f64,
    /// Joint positions q.
    pub q: &'a [f64],
    /// Joint velocities q̇.
    pub qd: &'a [f64],
    /// Joint position reference q_d.
    pub q_d: Option<&'a [f64]>,
    /// Joint velocity reference q̇_d.
    pub qd_d: Option<&'a [f64]>,
    /// Commanded joint torques/forces τ.
    pub tau: &'a [f64],
    /// End-effector position x_e.
    pub x_e: &'a [f64],
    /// End-effector orientation, ZYZ.
    pub orientation: &'a [f64],
    /// End-effector position reference x_d.
    pub x_d: Option<&'a [f64]>,
    /// Orientation reference, ZYZ.
    pub orientation_d: Option<&'a [f64]>,
    /// Compliant reference x_t.
    pub x_t: Option<&'a [f64]>,
    /// Contact wrench h_e.
    pub h_e: &'a [f64],
    /// Force reference f_d.
    pub f_d: Option<&'a [f64]>,
    /// Parameter estimates π̂ (empty if none).
    pub estimates: &'a [f64],
}

impl<'a> Sample<'a> {
    /// The signals in CSV column order (`None`: not produced).
    fn signals(&self) -> [Option<&'a [f64]>; 13] {
        let nonempty = |s: &'a [f64]| Some(s).filter(|s| !s.is_empty());
        [
            Some(self.q),
            Some(self.qd),
            self.q_d,
            self.qd_d,
            Some(self.tau),
            Some(self.x_e),
            Some(self.orientation),
            self.x_d,
            self.orientation_d,
            self.x_t,
            Some(self.h_e),
            self.f_d,
            nonempty(self.estimates),
        ]
    }
}

/// Where the simulator puts each control sample.
pub trait Recorder {
    /// Records one sample. The first sample fixes the width of every signal:
    /// a later sample lacking a signal leaves it missing (NaN, an empty CSV
    /// field); extra components beyond the first sample's width are dropped.
    fn record(&mut self, sample: &Sample<'_>) -> io::Result<()>;
}

impl<A: Recorder, B: Recorder> Recorder for (A, B) {
    fn record(&mut self, sample: &Sample<'_>) -> io::Result<()> {
        self.0.record(sample)?;
        self.1.record(sample)
    }
}

impl<R: Recorder> Recorder for Option<R> {
    fn record(&mut self, sample: &Sample<'_>) -> io::Result<()> {
        match self {
            Some(r) => r.record(sample),
            None => Ok(()),
        }
    }
}

impl<R: Recorder + ?Sized> Recorder for &mut R {
    fn record(&mut self, sample: &Sample<'_>) -> io::Result<()> {
        (**self).record(sample)
    }
}

/// What a simulation recorded, one row per control sample.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Log {
    /// Time \[s\].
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

    fn signals_mut(&mut self) -> [&mut Series; 13] {
        [
            &mut self.q,
            &mut self.qd,
            &mut self.q_d,
            &mut self.qd_d,
            &mut self.tau,
            &mut self.x_e,
            &mut self.orientation,
            &mut self.x_d,
            &mut self.orientation_d,
            &mut self.x_t,
            &mut self.h_e,
            &mut self.f_d,
            &mut self.estimates,
        ]
    }

    /// An empty log whose signal widths are those of `sample`.
    pub fn layout_of(sample: &Sample<'_>) -> Log {
        let mut log = Log::default();
        for (series, signal) in log.signals_mut().into_iter().zip(sample.signals()) {
            *series = Series::new(signal.map_or(0, <[f64]>::len));
        }
        log
    }

    /// Appends `sample` as a row (see [`Recorder::record`] for the widths).
    pub fn push(&mut self, sample: &Sample<'_>) {
        if self.is_empty() && self.signals().iter().all(|s| s.width() == 0) {
            *self = Log::layout_of(sample);
        }
        self.t.push(sample.t);
        for (series, signal) in self.signals_mut().into_iter().zip(sample.signals()) {
            if series.width() > 0 {
                let row = signal.unwrap_or(&[]);
                series.push(&row[..row.len().min(series.width())]);
            }
        }
    }

    /// Removes every row, keeping the widths and the allocation.
    pub fn clear(&mut self) {
        self.t.clear();
        for series in self.signals_mut() {
            series.clear();
        }
    }

    /// Appends row `i` of `other` (a log of the same widths).
    fn push_row_of(&mut self, other: &Log, i: usize) {
        self.t.push(other.t[i]);
        for (series, from) in self.signals_mut().into_iter().zip(other.signals()) {
            if series.width() > 0 {
                series.push(from.row(i));
            }
        }
    }

    fn retain_even_rows(&mut self) {
        let rows = self.t.len();
        for (to, from) in (0..rows).step_by(2).enumerate() {
            self.t[to] = self.t[from];
        }
        self.t.truncate(rows.div_ceil(2));
        for series in self.signals_mut() {
            series.retain_even_rows();
        }
    }

    fn reserve_exact(&mut self, rows: usize) {
        self.t.reserve_exact(rows);
        for series in self.signals_mut() {
            series.reserve_exact(rows);
        }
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
    /// component numbers; `x_e` and the other Cartesian signals too). Every
    /// name passes through [`csv_field`].
    pub fn csv_header(&self) -> String {
        let mut header = String::from("t");
        for (name, s) in SIGNALS.iter().zip(self.signals()) {
            for j in 1..=s.width() {
                header.push(',');
                header.push_str(&csv_field(&format!("{name}{j}")));
            }
        }
        header
    }

    /// Writes the log as CSV (header, then one line per row; missing values
    /// are empty fields).
    pub fn write_csv(&self, mut w: impl Write) -> io::Result<()> {
        writeln!(w, "{}", self.csv_header())?;
        for i in 0..self.len() {
            let row = self.signals().map(|s| Some(s.row(i)));
            self.write_csv_row(&mut w, self.t[i], &row)?;
        }
        Ok(())
    }

    /// One CSV line of values in this log's layout: each signal's values,
    /// padded with empty fields to its width.
    fn write_csv_row(
        &self,
        w: &mut impl Write,
        t: f64,
        values: &[Option<&[f64]>; 13],
    ) -> io::Result<()> {
        write!(w, "{t}")?;
        for (s, v) in self.signals().iter().zip(values) {
            let v = v.unwrap_or(&[]);
            for j in 0..s.width() {
                match v.get(j) {
                    Some(x) if !x.is_nan() => write!(w, ",{x}")?,
                    _ => write!(w, ",")?,
                }
            }
        }
        writeln!(w)
    }

    /// The CSV text of [`Log::write_csv`].
    pub fn to_csv(&self) -> String {
        let mut out = Vec::new();
        self.write_csv(&mut out)
            .expect("writing to a Vec cannot fail");
        String::from_utf8(out).expect("the CSV is ASCII")
    }
}

impl Recorder for Log {
    fn record(&mut self, sample: &Sample<'_>) -> io::Result<()> {
        self.push(sample);
        Ok(())
    }
}

/// One CSV field holding the text `s` (RFC 4180): quoted, with quotes
/// doubled, when it contains a comma, a quote, a line break or leading or
/// trailing space; a leading `=`, `+`, `-`, `@`, tab or carriage return gets
/// a `'` in front so that a spreadsheet shows the text instead of running it
/// as a formula (OWASP's "CSV injection" advice).
pub fn csv_field(s: &str) -> Cow<'_, str> {
    let formula = s.starts_with(['=', '+', '-', '@', '\t', '\r']);
    let quote = s.contains([',', '"', '\n', '\r']) || s.trim() != s;
    let text = if formula {
        Cow::Owned(format!("'{s}"))
    } else {
        Cow::Borrowed(s)
    };
    if quote {
        Cow::Owned(format!("\"{}\"", text.replace('"', "\"\"")))
    } else {
        text
    }
}

/// A [`Recorder`] that writes each sample as a CSV line as it comes (the
/// header before the first) and keeps nothing.
pub struct CsvWriter<W: Write> {
    out: W,
    layout: Option<Log>,
    rows: usize,
}

impl<W: Write> CsvWriter<W> {
    /// A writer into `out` (wrap a file in a `BufWriter`).
    pub fn new(out: W) -> Self {
        CsvWriter {
            out,
            layout: None,
            rows: 0,
        }
    }

    /// Rows written so far.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Flushes and returns the output.
    pub fn finish(mut self) -> io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}

impl<W: Write> Recorder for CsvWriter<W> {
    fn record(&mut self, sample: &Sample<'_>) -> io::Result<()> {
        let layout = match &self.layout {
            Some(layout) => layout,
            None => {
                let layout = Log::layout_of(sample);
                writeln!(self.out, "{}", layout.csv_header())?;
                self.layout.insert(layout)
            }
        };
        layout.write_csv_row(&mut self.out, sample.t, &sample.signals())?;
        self.rows += 1;
        Ok(())
    }
}

/// A [`Recorder`] that keeps at most `capacity` + 1 rows however long the
/// run: every sample while they fit, then every 2nd, 4th, 8th, ... (the
/// stride doubles each time the log is full; the rows kept are the samples
/// whose index is a multiple of the stride), plus the last sample.
#[derive(Clone, Debug)]
pub struct Decimated {
    log: Log,
    last: Log,
    capacity: usize,
    stride: usize,
    samples: usize,
}

impl Decimated {
    /// At most `capacity` rows (at least 2) plus the last sample.
    pub fn new(capacity: usize) -> Self {
        Decimated {
            log: Log::default(),
            last: Log::default(),
            capacity: capacity.max(2),
            stride: 1,
            samples: 0,
        }
    }

    /// Samples recorded (kept or not).
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// Every how many samples a row is kept (1: every sample, nothing lost).
    pub fn stride(&self) -> usize {
        self.stride
    }

    /// The rows kept, ending with the last sample.
    pub fn finish(mut self) -> Log {
        if !self.last.is_empty() {
            self.log.push_row_of(&self.last, 0);
        }
        self.log
    }
}

impl Recorder for Decimated {
    fn record(&mut self, sample: &Sample<'_>) -> io::Result<()> {
        let k = self.samples;
        self.samples += 1;
        if self.log.is_empty() {
            self.log = Log::layout_of(sample);
            self.last = Log::layout_of(sample);
            self.last.reserve_exact(1);
        }
        self.last.clear();
        if !k.is_multiple_of(self.stride) {
            self.last.push(sample);
            return Ok(());
        }
        if self.log.len() == self.capacity {
            self.log.retain_even_rows();
            self.stride *= 2;
            if !k.is_multiple_of(self.stride) {
                self.last.push(sample);
                return Ok(());
            }
        }
        if self.log.t.capacity() == self.log.len() {
            // Grow without overshooting capacity + 1 rows (the last sample).
            let len = self.log.len();
            self.log
                .reserve_exact(len.max(64).min(self.capacity + 1 - len));
        }
        self.log.push(sample);
        Ok(())
    }
}

#[cfg(test)]
mod tests;
