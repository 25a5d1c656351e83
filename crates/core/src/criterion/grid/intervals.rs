//! [`Intervals`]: a column's cross-section, as sorted disjoint intervals.

/// Intervals kept inline before [`Intervals`] spills to the heap.
const INLINE: usize = 8;

/// A sorted set of disjoint closed intervals. A column's cross-section has
/// at most five (an annulus gives two, the union of two annuli four, and
/// intersecting two with four adds at most three), so they live inline;
/// were more ever to come, they spill to the heap instead of being dropped,
/// so no sample can go missing.
#[derive(Debug, Clone)]
pub(super) enum Intervals {
    Inline { n: usize, v: [(f64, f64); INLINE] },
    Heap(Vec<(f64, f64)>),
}

impl Intervals {
    pub(super) fn new() -> Self {
        Self::Inline {
            n: 0,
            v: [(0.0, 0.0); INLINE],
        }
    }

    pub(super) fn as_slice(&self) -> &[(f64, f64)] {
        match self {
            Self::Inline { n, v } => &v[..*n],
            Self::Heap(v) => v,
        }
    }

    fn last_mut(&mut self) -> Option<&mut (f64, f64)> {
        match self {
            Self::Inline { n, v } => v[..*n].last_mut(),
            Self::Heap(v) => v.last_mut(),
        }
    }

    /// Appends an interval that lies after every stored one (coalescing a
    /// touching or overlapping one).
    pub(super) fn push(&mut self, lo: f64, hi: f64) {
        if lo > hi {
            return;
        }
        if let Some(last) = self.last_mut()
            && lo <= last.1
        {
            last.1 = last.1.max(hi);
            return;
        }
        match self {
            Self::Inline { n, v } if *n < INLINE => {
                v[*n] = (lo, hi);
                *n += 1;
            }
            Self::Inline { v, .. } => {
                let mut all = Vec::with_capacity(2 * INLINE);
                all.extend_from_slice(v);
                all.push((lo, hi));
                *self = Self::Heap(all);
            }
            Self::Heap(v) => v.push((lo, hi)),
        }
    }

    pub(super) fn union(&self, other: &Self) -> Self {
        let (a, b) = (self.as_slice(), other.as_slice());
        let m = a.len() + b.len();
        let mut inline = [(0.0, 0.0); 2 * INLINE];
        let mut heap = Vec::new();
        let all: &mut [(f64, f64)] = if m <= inline.len() {
            &mut inline[..m]
        } else {
            heap.resize(m, (0.0, 0.0));
            &mut heap
        };
        all[..a.len()].copy_from_slice(a);
        all[a.len()..].copy_from_slice(b);
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut out = Self::new();
        for &(lo, hi) in all.iter() {
            out.push(lo, hi);
        }
        out
    }

    pub(super) fn intersect(&self, other: &Self) -> Self {
        let mut out = Self::new();
        let (a, b) = (self.as_slice(), other.as_slice());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            let lo = a[i].0.max(b[j].0);
            let hi = a[i].1.min(b[j].1);
            if lo <= hi {
                out.push(lo, hi);
            }
            if a[i].1 < b[j].1 {
                i += 1;
            } else {
                j += 1;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Past the inline capacity intervals spill to the heap: none is lost,
    /// and union and intersection see them all.
    #[test]
    fn intervals_beyond_the_inline_capacity_are_kept() {
        let mut many = Intervals::new();
        for k in 0..3 * INLINE {
            many.push(2.0 * k as f64, 2.0 * k as f64 + 1.0);
        }
        assert_eq!(many.as_slice().len(), 3 * INLINE);
        assert!(matches!(many, Intervals::Heap(_)));
        let mut shifted = Intervals::new();
        for k in 0..3 * INLINE {
            shifted.push(2.0 * k as f64 + 0.5, 2.0 * k as f64 + 2.0);
        }
        // [2k, 2k+1] ∪ [2k+.5, 2k+2] is one interval [0, 6·INLINE].
        assert_eq!(
            many.union(&shifted).as_slice(),
            &[(0.0, 6.0 * INLINE as f64)]
        );
        // [2k, 2k+1] ∩ [2k+.5, 2k+2] = [2k+.5, 2k+1], and the touching
        // [2k, 2k] where the previous shifted interval ends (k ≥ 1).
        let both = many.intersect(&shifted);
        assert_eq!(both.as_slice().len(), 6 * INLINE - 1);
        assert!(
            both.as_slice()
                .iter()
                .all(|&(lo, hi)| hi - lo == 0.5 || hi == lo)
        );
        // Coalescing and empty intervals.
        let mut one = Intervals::new();
        one.push(1.0, 2.0);
        one.push(1.5, 3.0);
        one.push(4.0, 3.9);
        assert_eq!(one.as_slice(), &[(1.0, 3.0)]);
    }
}
