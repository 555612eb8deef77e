//! Operation counts of generated functions: `symdyn-core`'s one type, the
//! same the expression engine's schedules report.

pub use symdyn_core::OpCount;
