//! Estimation after the certified decisions: the global side-keeping
//! least-squares solve ([`global`]), the rigidity test that says which
//! nodes it may move ([`rigidity`]), and the sparse symmetric positive
//! definite algebra both it and the Cramér–Rao bound ([`crate::crlb`]) use
//! ([`sparse`]); the MDS start ([`mds`]) with its stress majorization
//! ([`stress`]). The consistency of a layout with the intervals
//! ([`consistency`]) is core's: the escalation test reads it.

pub use afala_core::solve::consistency;

pub mod global;
pub mod mds;
pub mod normal;
pub mod pcg;
pub mod rigidity;
pub mod sparse;
pub mod stress;
