//! [`JointCache`]: the sets of the joint criterion that do not depend on
//! the node being decided, kept for the next check that needs them.
//!
//! A joint check of node i against reference (o, p, q) builds R_q, i's two
//! regions cut by q, and for every neighbour w the two halves R_w^± cut by
//! q. The halves depend only on (o, p, q, w)'s measurements: every node i
//! that shares o, p, q and w, and every later visit of the same node,
//! rebuilds them. i's cut regions depend only on its configuration, which
//! a node's later visits try again with new neighbours w. Each set is a
//! deterministic function of the measurements' bands and the tolerance, so
//! keying it by their bits gives back exactly the set that would be built.

use std::collections::HashMap;
use std::sync::Arc;

use afala_geom::{Reach, Region, Tolerance};

use super::RegionCache;

/// The bits of a [`Reach`]: a tag and the band's three numbers (or D).
pub(super) fn reach_bits(reach: Reach) -> [u64; 4] {
    match reach {
        Reach::Band(b) => {
            let [a, c, h] = b.to_bits();
            [0, a, c, h]
        }
        Reach::AtLeast(d) => [1, d.to_bits(), 0, 0],
    }
}

/// The bits of a [`Tolerance`].
pub(super) fn tolerance_bits(tolerance: Tolerance) -> [u64; 2] {
    match tolerance {
        Tolerance::RelativeToEps(f) => [0, f.to_bits()],
        Tolerance::Absolute(t) => [1, t.to_bits()],
    }
}

/// What w's halves depend on: R_q's key (the bands of d_op, d_oq, d_pq, S,
/// the tolerance), the bands of d_ow and d_pw, and the q–w constraint.
pub(super) type HalvesKey = [u64; 23];

/// What i's cut regions depend on: the bands of d_op, d_oq, d_pq, d_oi,
/// d_pi, the q–i constraint and the tolerance.
pub(super) type SidesKey = [u64; 21];

/// Sets of the joint criterion kept between checks of one localization
/// ([`Joint::decide_cached`](super::Joint::decide_cached)).
///
/// Decisions never depend on it: every entry is the set its key's
/// measurements build, bit for bit, so a check decided through the cache
/// is identical to one decided without (`crates/verify/tests/joint_criterion.rs`
/// compares them on random configurations). It holds at most `capacity`
/// sets of each kind and starts over when full.
///
/// ```
/// use afala_core::criterion::{Joint, JointCache, JointNeighbor};
/// use afala_core::{LocalConfig, ThirdConstraint};
/// let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
/// let (o, p, q, w) = ([0.0, 0.0], [20.0, 0.0], [10.0, 12.0], [4.0, 9.0]);
/// let joint = Joint::default();
/// let mut cache = JointCache::default();
/// // Two nodes i checked against the same reference and neighbour w.
/// for i in [[14.0, 6.0], [12.0, -7.0]] {
///     let cfg = LocalConfig::new(0.1, 20.0, d(o, q), d(p, q), d(o, i), d(p, i),
///         ThirdConstraint::RangeLower(4.0))?;
///     let w = JointNeighbor { ow: d(o, w).into(), pw: d(p, w).into(),
///         qw: ThirdConstraint::qi(d(q, w)), wi: ThirdConstraint::qi(d(w, i)) };
///     let cached = joint.decide_cached(&cfg, &[w], &mut cache)?;
///     assert_eq!(cached, joint.decide(&cfg, &[w])?);
/// }
/// // w's halves were built once and reused for the second node.
/// assert_eq!(cache.hits(), 1);
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
#[derive(Debug, Clone)]
pub struct JointCache {
    pub(super) rq: RegionCache,
    halves: HashMap<HalvesKey, Arc<[Region; 2]>>,
    sides: HashMap<SidesKey, Arc<[Region; 2]>>,
    capacity: usize,
    hits: u64,
    misses: u64,
}

impl Default for JointCache {
    /// Room for 2,048 sets of each kind: every (o, p, q, w) of a Fig. 6
    /// network's joint checks (docs/coverage.md "Joint criterion").
    fn default() -> Self {
        Self::new(2048)
    }
}

impl JointCache {
    /// A cache of at most `capacity` halves and as many cut regions of i
    /// (at least one of each).
    pub fn new(capacity: usize) -> Self {
        Self {
            rq: RegionCache::default(),
            halves: HashMap::new(),
            sides: HashMap::new(),
            capacity: capacity.max(1),
            hits: 0,
            misses: 0,
        }
    }

    /// Lookups of w's halves or i's cut regions answered from the cache.
    pub fn hits(&self) -> u64 {
        self.hits
    }

    /// Lookups that built the sets.
    pub fn misses(&self) -> u64 {
        self.misses
    }

    /// w's halves under `key`, built by `build` when not cached.
    pub(super) fn halves<E>(
        &mut self,
        key: HalvesKey,
        build: impl FnOnce() -> Result<[Region; 2], E>,
    ) -> Result<Arc<[Region; 2]>, E> {
        get_or_build(
            &mut self.halves,
            self.capacity,
            (&mut self.hits, &mut self.misses),
            key,
            build,
        )
    }

    /// i's cut regions under `key`, built by `build` when not cached.
    pub(super) fn sides<E>(
        &mut self,
        key: SidesKey,
        build: impl FnOnce() -> Result<[Region; 2], E>,
    ) -> Result<Arc<[Region; 2]>, E> {
        get_or_build(
            &mut self.sides,
            self.capacity,
            (&mut self.hits, &mut self.misses),
            key,
            build,
        )
    }
}

/// The entry under `key`, built when missing (a full map starts over: the
/// sets of the localization's frontier are what the next checks need).
fn get_or_build<K: std::hash::Hash + Eq, E>(
    map: &mut HashMap<K, Arc<[Region; 2]>>,
    capacity: usize,
    (hits, misses): (&mut u64, &mut u64),
    key: K,
    build: impl FnOnce() -> Result<[Region; 2], E>,
) -> Result<Arc<[Region; 2]>, E> {
    if let Some(sets) = map.get(&key) {
        *hits += 1;
        return Ok(Arc::clone(sets));
    }
    *misses += 1;
    let sets = Arc::new(build()?);
    if map.len() >= capacity {
        map.clear();
    }
    map.insert(key, Arc::clone(&sets));
    Ok(sets)
}

#[cfg(test)]
mod tests {
    use super::*;
    use afala_geom::Band;

    #[test]
    fn reaches_and_tolerances_have_distinct_bits() {
        let band = Reach::Band(Band::between(2.0, 3.0).unwrap());
        let at_least = Reach::AtLeast(2.0);
        assert_ne!(reach_bits(band), reach_bits(at_least));
        assert_ne!(
            reach_bits(Reach::AtLeast(2.0)),
            reach_bits(Reach::AtLeast(2.5))
        );
        assert_ne!(
            tolerance_bits(Tolerance::RelativeToEps(0.01)),
            tolerance_bits(Tolerance::Absolute(0.01))
        );
    }

    #[test]
    fn builds_once_and_starts_over_when_full() {
        let mut cache = JointCache::new(2);
        let builds = std::cell::Cell::new(0);
        let get = |cache: &mut JointCache, k: u64| {
            cache
                .halves([k; 23], || {
                    builds.set(builds.get() + 1);
                    Ok::<_, ()>([Region::empty(), Region::empty()])
                })
                .unwrap();
        };
        get(&mut cache, 1);
        get(&mut cache, 1);
        get(&mut cache, 2);
        get(&mut cache, 3); // full: starts over with 3 alone
        get(&mut cache, 1);
        assert_eq!((cache.hits(), cache.misses()), (1, 4));
        assert_eq!(builds.get(), 4);
        // A failed build is not kept.
        assert!(cache.sides([9; 21], || Err("bad")).is_err());
        assert!(
            cache
                .sides([9; 21], || Ok::<_, &str>([
                    Region::empty(),
                    Region::empty()
                ]))
                .is_ok()
        );
    }
}
