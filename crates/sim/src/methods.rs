//! The methods by name. [`MethodKind`] lives in `afala-core`
//! (`afala_core::methods::MethodKind`); it is re-exported here where the
//! simulator and the sweeps use it.

pub use afala_core::methods::{MethodKind, UnknownMethod};
