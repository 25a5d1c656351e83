//! [`RegionCache`]: the regions R_q of recent references, kept for checks
//! that share the reference (o, p, q).
//!
//! In a localization many nodes are decided against the same reference in
//! quick succession (on a 2,000-node network a third of all checks repeat
//! a reference that was checked a few calls before; `check_workload`
//! in `afala-experiments` counts them). R_q depends only on the bands of d_op, d_oq,
//! d_pq (each reading ± ε, or an interval) and the tolerance, so it need not
//! be rebuilt.

use afala_geom::{Band, Region, Tolerance};

/// Everything R_q depends on, as bits (so equal keys mean equal inputs,
/// and a cached region is exactly the one that would be rebuilt): the three
/// bands' ends and half-widths, the segment of p (the whole S or a slice
/// of it) and the tolerance.
type Key = [u64; 13];

/// A small least-recently-used store of R_q regions.
///
/// Results never depend on it: a region is a deterministic function of its
/// key, so a check decided through the cache is bit-identical to one
/// decided without.
///
/// ```
/// use afala_core::criterion::{Criterion, Exact, RegionCache};
/// use afala_core::{LocalConfig, ThirdConstraint};
/// let exact = Exact::default();
/// let mut cache = RegionCache::new(16);
/// // Two nodes i checked against the same reference (o, p, q).
/// let a = LocalConfig::new(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, ThirdConstraint::qi(10.4))?;
/// let b = LocalConfig::new(0.2, 20.1, 18.0, 15.2, 25.0, 9.0, ThirdConstraint::qi(12.0))?;
/// let da = exact.decide_cached(&a, &mut cache)?;
/// let db = exact.decide_cached(&b, &mut cache)?;
/// assert_eq!((cache.hits(), cache.misses()), (1, 1));
/// assert_eq!(da, exact.decide(&a)?);
/// assert_eq!(db, exact.decide(&b)?);
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
#[derive(Debug, Clone)]
pub struct RegionCache {
    /// Oldest first.
    entries: Vec<(Key, Region)>,
    capacity: usize,
    hits: u64,
    misses: u64,
}

impl Default for RegionCache {
    /// Room for 16 regions: enough for nine in ten of the repeats a
    /// localization makes (the repeats come within a few checks).
    fn default() -> Self {
        Self::new(16)
    }
}

impl RegionCache {
    /// A cache holding at most `capacity` regions (at least one: the last
    /// one built).
    pub fn new(capacity: usize) -> Self {
        let capacity = capacity.max(1);
        Self {
            entries: Vec::with_capacity(capacity),
            capacity,
            hits: 0,
            misses: 0,
        }
    }

    /// Lookups answered from the cache.
    pub fn hits(&self) -> u64 {
        self.hits
    }

    /// Lookups that built the region.
    pub fn misses(&self) -> u64 {
        self.misses
    }

    /// The key of R_q for the bands of d_op, d_oq, d_pq, with p on the
    /// segment `s`.
    pub(crate) fn key([op, oq, pq]: [Band; 3], s: [f64; 2], tolerance: Tolerance) -> Key {
        let (tag, value) = match tolerance {
            Tolerance::RelativeToEps(f) => (0, f),
            Tolerance::Absolute(t) => (1, t),
        };
        let mut key = [0u64; 13];
        for (k, band) in [op, oq, pq].iter().enumerate() {
            key[3 * k..3 * k + 3].copy_from_slice(&band.to_bits());
        }
        key[9] = s[0].to_bits();
        key[10] = s[1].to_bits();
        key[11] = tag;
        key[12] = value.to_bits();
        key
    }

    /// The region under `key`, built by `build` when it is not cached.
    pub(crate) fn get_or_build<E>(
        &mut self,
        key: Key,
        build: impl FnOnce() -> Result<Region, E>,
    ) -> Result<&Region, E> {
        if let Some(pos) = self.entries.iter().rposition(|(k, _)| *k == key) {
            self.hits += 1;
            // Most recently used goes last.
            let entry = self.entries.remove(pos);
            self.entries.push(entry);
        } else {
            self.misses += 1;
            let region = build()?;
            if self.entries.len() >= self.capacity {
                self.entries.remove(0);
            }
            self.entries.push((key, region));
        }
        Ok(&self.entries.last().expect("just pushed").1)
    }
}

/// What a criterion keeps between checks ([`Criterion::Cache`](super::Criterion::Cache)):
/// made empty with `Default`, and counting the checks it saved work on, for
/// the localizer's statistics.
///
/// ```
/// use afala_core::criterion::{CheckCache, RegionCache};
/// assert_eq!(CheckCache::hits(&()), 0);
/// assert_eq!(CheckCache::hits(&RegionCache::default()), 0);
/// ```
pub trait CheckCache: Default {
    /// Checks that reused what the cache held.
    fn hits(&self) -> u64;
}

/// Nothing kept, nothing reused.
impl CheckCache for () {
    fn hits(&self) -> u64 {
        0
    }
}

impl CheckCache for RegionCache {
    fn hits(&self) -> u64 {
        self.hits
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(k: u64) -> Key {
        [k; 13]
    }

    #[test]
    fn keeps_the_most_recently_used() {
        let mut cache = RegionCache::new(2);
        let builds = std::cell::Cell::new(0);
        let get = |cache: &mut RegionCache, k: u64| {
            cache
                .get_or_build(key(k), || {
                    builds.set(builds.get() + 1);
                    Ok::<_, ()>(Region::empty())
                })
                .map(|_| ())
                .unwrap();
        };
        get(&mut cache, 1);
        get(&mut cache, 2);
        get(&mut cache, 1); // hit; 2 is now the oldest
        get(&mut cache, 3); // evicts 2
        get(&mut cache, 1); // hit
        get(&mut cache, 2); // rebuilt
        assert_eq!((cache.hits(), cache.misses()), (2, 4));
        assert_eq!(builds.get(), 4);
    }

    #[test]
    fn a_failed_build_is_not_cached() {
        let mut cache = RegionCache::new(4);
        assert!(cache.get_or_build(key(1), || Err("bad")).is_err());
        let ok = cache.get_or_build(key(1), || Ok::<_, &str>(Region::empty()));
        assert!(ok.is_ok());
        assert_eq!((cache.hits(), cache.misses()), (0, 2));
    }

    fn bands(bands: [(f64, f64); 3]) -> [Band; 3] {
        bands.map(|(lo, hi)| Band::between(lo, hi).unwrap())
    }

    #[test]
    fn keys_tell_tolerances_apart() {
        let b = bands([(19.8, 20.2), (17.8, 18.2), (14.8, 15.2)]);
        let s = [19.8, 20.2];
        let k1 = RegionCache::key(b, s, Tolerance::RelativeToEps(0.01));
        let k2 = RegionCache::key(b, s, Tolerance::Absolute(0.01));
        assert_ne!(k1, k2);
        // A slice of S is another region.
        let k3 = RegionCache::key(b, [19.8, 20.0], Tolerance::Absolute(0.01));
        assert_ne!(k2, k3);
    }

    #[test]
    fn keys_tell_intervals_apart() {
        // Same readings' midpoints, different skew: different regions.
        let tol = Tolerance::default();
        let s = [19.8, 20.2];
        let a = RegionCache::key(bands([(19.8, 20.2), (17.8, 18.2), (14.8, 15.2)]), s, tol);
        let b = RegionCache::key(bands([(19.8, 20.2), (17.7, 18.3), (14.8, 15.2)]), s, tol);
        let c = RegionCache::key(bands([(19.8, 20.2), (17.8, 18.2), (14.8, 15.25)]), s, tol);
        assert!(a != b && a != c && b != c);
        // A reading and its interval differ in half-width bits at most.
        let read = [20.0, 18.0, 15.0].map(|d| Band::around(d, 0.25).unwrap());
        let iv = bands([(19.75, 20.25), (17.75, 18.25), (14.75, 15.25)]);
        let s = [19.75, 20.25];
        assert_eq!(RegionCache::key(read, s, tol), RegionCache::key(iv, s, tol));
    }
}
