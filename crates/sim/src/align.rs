//! Alignment of estimates to the truth. [`RigidMotion`] lives in
//! `afala-core` (users with real data need it without the simulator); it is
//! re-exported here where the simulator's metrics use it.

pub use afala_core::rigid::RigidMotion;
