//! What the localizer reads of the estimation without running it: the
//! global solve's settings and report ([`options`]) and the consistency
//! of a layout with the measured intervals ([`consistency`]), which the
//! escalation test reads, and the self-check of a finished layout
//! ([`self_check`]). The solves are in `afala-estimate`.

pub mod consistency;
pub mod options;
pub mod self_check;
