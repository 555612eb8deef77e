//! A simulation streamed to CSV with a decimated in-memory copy has bounded
//! memory: a byte-counting global allocator sees the same peak for a run ten
//! times longer, and that peak is within the decimated log's own size.
//!
//! The `unsafe` is confined to this test helper: `GlobalAlloc` is an unsafe
//! trait; the impl forwards to the system allocator and counts bytes.

use nalgebra::SVector;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::f64::consts::PI;
use symdyn_control::controllers::{GravityCompensation, JointPd};
use symdyn_control::log::{CsvWriter, Decimated, Log};
use symdyn_control::simulator::Simulator;
use symdyn_control::trajectory::Constant;
use symdyn_model::{NumericModel, Spec};

struct Counting;

thread_local! {
    /// Bytes currently allocated by this thread, and the highest value since
    /// the last reset.
    static LIVE: Cell<isize> = const { Cell::new(0) };
    static PEAK: Cell<isize> = const { Cell::new(0) };
}

fn add(bytes: isize) {
    // `try_with`: the thread-locals may already be gone when a thread's
    // last allocations are freed.
    let _ = LIVE.try_with(|live| {
        live.set(live.get() + bytes);
        let _ = PEAK.try_with(|peak| peak.set(peak.get().max(live.get())));
    });
}

// SAFETY: every method forwards to `System` with the caller's arguments
// unchanged; the counters are thread-local `Cell`s, which do not allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        add(layout.size() as isize);
        // SAFETY: forwarded verbatim (same contract as ours).
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        add(-(layout.size() as isize));
        // SAFETY: forwarded verbatim.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        add(new_size as isize - layout.size() as isize);
        // SAFETY: forwarded verbatim.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Runs `f` and returns its result and the peak of extra live bytes during it.
fn peak_bytes<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let base = LIVE.with(|l| l.get());
    PEAK.with(|p| p.set(base));
    let out = f();
    let peak = PEAK.with(|p| p.get()) - base;
    (out, peak.max(0) as usize)
}

type V3 = SVector<f64, 3>;

const CAPACITY: usize = 500;
const RATE: f64 = 10_000.0;

/// Joint PD with g(q) on the study's arm at 10 kHz for `duration` seconds,
/// every sample written as CSV to a sink and a decimated copy kept.
fn streamed(plant: &NumericModel<3>, duration: f64) -> (usize, Log, usize) {
    let mut c = JointPd::new(
        plant,
        Constant {
            position: V3::new(PI / 6.0, 0.1, PI / 3.0),
        },
        V3::new(50.0, 200.0, 20.0),
        V3::new(15.0, 60.0, 2.0),
        GravityCompensation::Measured,
    );
    let mut sim = Simulator::new(plant);
    sim.control_period = 1.0 / RATE;
    let mut recorder = (CsvWriter::new(std::io::sink()), Decimated::new(CAPACITY));
    let samples = sim
        .run_recorded(&mut c, V3::zeros(), V3::zeros(), duration, &mut recorder)
        .expect("the run succeeds");
    let (csv, decimated) = recorder;
    assert_eq!(csv.rows(), samples, "every sample is streamed");
    let stride = decimated.stride();
    (samples, decimated.finish(), stride)
}

#[test]
fn a_long_streamed_run_has_the_memory_of_its_decimated_copy() {
    let plant = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    // Warm up (lazily initialised statics of the standard library).
    streamed(&plant, 0.01);
    let ((short_samples, short, _), short_peak) = peak_bytes(|| streamed(&plant, 1.0));
    let ((long_samples, long, stride), long_peak) = peak_bytes(|| streamed(&plant, 10.0));
    assert_eq!(short_samples, 10_001);
    assert_eq!(long_samples, 100_001);
    assert!(long.len() <= CAPACITY + 1 && short.len() <= CAPACITY + 1);
    assert!(
        stride >= 128,
        "100 001 samples in 500 rows: stride {stride}"
    );
    // The decimated log's own size: 8 bytes per value, t plus every signal.
    let row_bytes = 8 * (1 + row_width(&long));
    let log_bytes = (CAPACITY + 1) * row_bytes;
    for (name, peak) in [("1 s", short_peak), ("10 s", long_peak)] {
        assert!(
            peak <= log_bytes + 64 * 1024,
            "{name}: peak {peak} B, the decimated log is {log_bytes} B"
        );
    }
    // Ten times the samples, not more memory (a full log would need 10x).
    assert!(
        long_peak <= short_peak + 16 * 1024,
        "peak {short_peak} B for 1 s, {long_peak} B for 10 s"
    );
    // What a full-rate log of the long run would hold, for scale.
    assert!(long_samples * row_bytes > 100 * long_peak);
    // The decimated copy ends at the run's last sample, t = 10 s.
    assert!((long.t[long.len() - 1] - 10.0).abs() < 1e-9);
}

fn row_width(log: &Log) -> usize {
    [
        &log.q,
        &log.qd,
        &log.q_d,
        &log.qd_d,
        &log.tau,
        &log.x_e,
        &log.orientation,
        &log.x_d,
        &log.orientation_d,
        &log.x_t,
        &log.h_e,
        &log.f_d,
        &log.estimates,
    ]
    .iter()
    .map(|s| s.width())
    .sum()
}
