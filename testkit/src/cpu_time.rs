//! A criterion measurement of the calling thread's CPU time
//! (`CLOCK_THREAD_CPUTIME_ID`), the clock the Pinocchio harness reports: on
//! a shared machine it does not count the time the scheduler gives other
//! processes, so figures stay comparable under load, where wall-clock
//! figures are not. It does not undo everything load does (caches are
//! shared, and cold after a context switch).

use std::time::Duration;

use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use rustix::time::{ClockId, clock_gettime};

/// The calling thread's CPU time since it started.
pub fn thread_cpu_time() -> Duration {
    let t = clock_gettime(ClockId::ThreadCPUTime);
    // The kernel's thread clock is never negative.
    Duration::new(
        u64::try_from(t.tv_sec).unwrap_or(0),
        u32::try_from(t.tv_nsec).unwrap_or(0),
    )
}

/// Thread CPU time as a criterion [`Measurement`], in nanoseconds (as
/// criterion's wall clock, whose formatter it shares).
#[derive(Clone, Copy, Debug, Default)]
pub struct ThreadCpuTime;

impl Measurement for ThreadCpuTime {
    type Intermediate = Duration;
    type Value = Duration;

    fn start(&self) -> Duration {
        thread_cpu_time()
    }

    fn end(&self, start: Duration) -> Duration {
        thread_cpu_time().saturating_sub(start)
    }

    fn add(&self, a: &Duration, b: &Duration) -> Duration {
        *a + *b
    }

    fn zero(&self) -> Duration {
        Duration::ZERO
    }

    fn to_f64(&self, value: &Duration) -> f64 {
        value.as_nanos() as f64
    }

    fn formatter(&self) -> &dyn ValueFormatter {
        WallTime.formatter()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::hint::black_box;
    use std::time::Instant;

    #[test]
    fn the_thread_clock_counts_work_and_not_sleep() {
        let m = ThreadCpuTime;
        let start = m.start();
        std::thread::sleep(Duration::from_millis(30));
        let slept = m.end(start);
        let start = m.start();
        let wall = Instant::now();
        let mut x = 0u64;
        while wall.elapsed() < Duration::from_millis(30) {
            x = black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
        }
        let worked = m.end(start);
        assert!(
            slept < Duration::from_millis(10),
            "sleeping used {slept:?} of CPU"
        );
        // Busy for 30 ms of wall time: at most that much CPU, and a good part
        // of it even on a loaded machine.
        assert!(
            worked <= wall.elapsed() + Duration::from_millis(2),
            "{worked:?}"
        );
        assert!(worked > slept, "work {worked:?} vs sleep {slept:?}");
        assert_eq!(m.to_f64(&Duration::from_micros(3)), 3000.0);
    }
}
