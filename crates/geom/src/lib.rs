//! # afala-geom
//!
//! Certified region geometry for flip-free localization (docs/design.md §1).
//!
//! In the local frame of one decision (o at the origin, p somewhere on the
//! segment `S = [d̂_op − ε, d̂_op + ε] × {0}`), a node measured at distances
//! d̂_o from o and d̂_p from p lies in
//! `Ring(o, d̂_o) ∩ SR(S, d̂_p) ∩ H`. This crate builds polygonal **outer**
//! approximations of such sets ([`Region`]) and [`DistanceBounds`] between
//! two of them that always enclose the truth: the reported minimum is at
//! most the true least distance and the reported maximum at least the true
//! greatest, polygonization and floating-point error included. The
//! soundness argument and the margins are in `docs/geometry.md`.
//!
//! ```
//! use afala_geom::{DistanceBounds, Region, Ring, Side, SweptRing, Tolerance};
//! let (eps, op) = (0.2, 20.1);
//! let s = (op - eps, op + eps);
//! let rq = Region::new(&Ring::new([0.0, 0.0], 18.0, eps)?,
//!     &SweptRing::new(s.0, s.1, 15.2, eps)?, Side::Upper, Tolerance::default())?;
//! let ri = Region::new(&Ring::new([0.0, 0.0], 17.3, eps)?,
//!     &SweptRing::new(s.0, s.1, 12.0, eps)?, Side::Upper, Tolerance::default())?;
//! let same = DistanceBounds::between(&rq, &ri).unwrap();
//! let opposite = DistanceBounds::between(&rq, &ri.mirrored()).unwrap();
//! assert!(same.max < opposite.min);
//! # Ok::<(), afala_geom::GeomError>(())
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod arc;
mod band;
mod bounds;
mod clip;
mod constraint;
mod dilation;
mod error;
mod far;
mod hull;
mod margin;
mod planar;
mod region;
mod ring;
mod short_float;
mod side;
mod swept_ring;
#[cfg(test)]
mod testing;
mod tolerance;
mod window;

pub use band::Band;
pub use bounds::DistanceBounds;
pub use constraint::Reach;
pub use error::{GeomError, MAX_VALUE};
pub use planar::apex;
pub use region::{Construction, Region};
pub use ring::Ring;
pub use short_float::ShortFloat;
pub use side::Side;
pub use swept_ring::SweptRing;
pub use tolerance::Tolerance;
