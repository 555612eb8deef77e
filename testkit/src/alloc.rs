//! A global allocator that counts the calling thread's allocations.
//!
//! A test binary installs it once,
//!
//! ```ignore
//! #[global_allocator]
//! static GLOBAL: symdyn_testkit::CountingAllocator = symdyn_testkit::CountingAllocator;
//! ```
//!
//! and then asserts `allocations_in(|| hot_path()) == 0`. The count is per
//! thread, so tests running in parallel do not disturb each other.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;

thread_local! {
    // Const-initialised and without a destructor: reading it never
    // allocates and never fails, even while a thread is being torn down.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count_one() {
    // `try_with`: never panic inside the allocator, whatever the thread's state.
    let _ = ALLOCATIONS.try_with(|a| a.set(a.get() + 1));
}

/// The system allocator, counting every `alloc`, `alloc_zeroed` and
/// `realloc` made on the current thread (frees are not counted).
#[derive(Clone, Copy, Debug, Default)]
pub struct CountingAllocator;

// SAFETY: every method forwards its arguments unchanged to `System`, which
// upholds `GlobalAlloc`'s contract; the only extra work is incrementing a
// const-initialised thread-local `Cell`, which neither allocates nor unwinds.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count_one();
        // SAFETY: the caller upholds `GlobalAlloc::alloc`'s contract for us.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count_one();
        // SAFETY: as for `alloc`.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` was returned by this allocator, i.e. by `System`,
        // with `layout`.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count_one();
        // SAFETY: `ptr` came from `System` with `layout`; the caller upholds
        // the rest of `GlobalAlloc::realloc`'s contract.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Allocations made on the current thread so far (only while
/// [`CountingAllocator`] is the global allocator; 0 otherwise).
pub fn allocations() -> usize {
    ALLOCATIONS.try_with(Cell::get).unwrap_or(0)
}

/// Allocations made on the current thread while `f` runs; `f`'s result goes
/// through `black_box` and is dropped after counting, so neither the
/// optimiser nor the result's own destructor affects the figure.
pub fn allocations_in<T>(f: impl FnOnce() -> T) -> usize {
    let before = allocations();
    let result = black_box(f());
    let count = allocations() - before;
    drop(result);
    count
}

#[cfg(test)]
mod tests {
    use super::*;

    #[global_allocator]
    static GLOBAL: CountingAllocator = CountingAllocator;

    #[test]
    fn counts_allocations_and_reallocations_of_this_thread_only() {
        assert_eq!(allocations_in(|| [1.0f64; 8].iter().sum::<f64>()), 0);
        assert_eq!(allocations_in(|| vec![1.0f64; 8]), 1);
        assert_eq!(allocations_in(|| vec![0u8; 64]), 1, "alloc_zeroed");
        let grown = allocations_in(|| {
            let mut v = Vec::<u64>::with_capacity(1);
            v.push(1);
            v.reserve_exact(1000);
            v
        });
        assert_eq!(grown, 2, "one alloc, one realloc");
        // The first spawn initialises the standard library's lazy state.
        std::thread::spawn(|| ()).join().unwrap();
        let before = allocations();
        let other = std::thread::spawn(|| allocations_in(|| vec![1u8; 100]))
            .join()
            .unwrap();
        assert_eq!(other, 1);
        // Spawning allocates here (the thread's handle), the vector there.
        let here = allocations() - before;
        let spawned_only = allocations_in(|| std::thread::spawn(|| ()).join().unwrap());
        assert_eq!(
            here, spawned_only,
            "the other thread's vector is not counted here"
        );
    }
}
