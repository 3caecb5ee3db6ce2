//! Test support for the "the step allocates nothing" tests of the workspace: a global
//! allocator that forwards to the system allocator and counts, per thread, the calls that
//! allocate (`alloc`, `alloc_zeroed`, `realloc`).
//!
//! A test binary installs it and reads the count around the code under test:
//!
//! ```
//! use seatvib_alloc_count::{allocations, CountingAllocator};
//! #[global_allocator]
//! static GLOBAL: CountingAllocator = CountingAllocator;
//!
//! let before = allocations();
//! let sum: f64 = [1.0, 2.0].iter().sum(); // no allocation
//! assert_eq!(allocations() - before, 0);
//! let boxed = std::hint::black_box(Box::new(sum));
//! assert_eq!(allocations() - before, 1);
//! # drop(boxed);
//! ```
//!
//! Not for: production code (it is only ever a dev-dependency).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: the allocator also runs while thread-locals are being torn down.
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

/// Forwards to the system allocator; counts the allocating calls of each thread.
pub struct CountingAllocator;

// SAFETY: forwards every call to the system allocator unchanged; only counts.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: as above.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Allocating calls made by the current thread so far (0 if no [`CountingAllocator`] is the
/// global allocator).
pub fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}
