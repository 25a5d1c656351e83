//! [`Propagation`]: i's side decided by the rigidity of the patch around
//! it (docs/geometry.md §10).
//!
//! [`Joint`](super::Joint) sees every w through its own measurements to
//! o, p, q and i, so each region is a ring intersection several ε wide.
//! Here every member of a [`Patch`] (q, i and further nodes) keeps its
//! region in the frame of (o, p), as one or two pieces (the halves of
//! line o–p it may be on), and every pair of members with a measurement
//! or an absent link cuts each other's pieces ([`Region::within_reach`])
//! until nothing shrinks: arc consistency on outer approximations. With
//! i held on one side, a member left without a piece excludes that side.
//! Each cut keeps every point that some point of the other region admits,
//! and the true positions admit each other, so by induction the true
//! position of every member stays in its region on the true side.

use afala_geom::{Band, DistanceBounds, Reach, Region, Ring, Side, SweptRing, Tolerance};
use serde::{Deserialize, Serialize};

use super::{Exact, reach, reach_width};
use crate::{ConfigError, LocalConfig, Measurement, MeasurementError, ThirdConstraint, Verdict};

/// A member of the patch besides q and i: its measured distances to o
/// and p, either of which may be absent (not both).
///
/// ```
/// use afala_core::criterion::PatchNode;
/// let w = PatchNode { o: Some(12.0.into()), p: None };
/// assert_eq!(serde_json::to_string(&w).unwrap(), r#"{"o":12.0,"p":null}"#);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PatchNode {
    /// d_ow, when measured.
    pub o: Option<Measurement>,
    /// d_pw, when measured.
    pub p: Option<Measurement>,
}

/// What is known of the distance between two members: `a` and `b` index
/// the members, 0 for q, 1 for i and 2 + k for `nodes[k]`; q–i itself
/// comes from the configuration.
///
/// ```
/// use afala_core::criterion::PatchLink;
/// use afala_core::ThirdConstraint;
/// let link = PatchLink { a: 1, b: 2, reach: ThirdConstraint::RangeLower(18.0) };
/// assert_eq!(serde_json::to_string(&link).unwrap(), r#"{"a":1,"b":2,"reach":{"range_lower":18.0}}"#);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PatchLink {
    /// One member.
    pub a: usize,
    /// The other.
    pub b: usize,
    /// Their measurement, or `RangeLower(D)` when they are not linked.
    pub reach: ThirdConstraint,
}

/// The members beyond o, p, q and i, and the pairs among all members.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Patch {
    /// Members 2, 3, ….
    pub nodes: Vec<PatchNode>,
    /// Pairs of members (q–i excluded).
    pub links: Vec<PatchLink>,
}

/// The propagation test (run where [`Exact`] and [`Joint`](super::Joint)
/// are ambiguous).
///
/// ```
/// use afala_core::criterion::{Criterion, Exact, Joint, JointNeighbor, Patch, PatchLink, PatchNode, Propagation};
/// use afala_core::{LocalConfig, Measurement, ThirdConstraint, Verdict};
/// // o = (0, 0), p = (20, 0), q = (10, 12), i = (14, ±6). q cannot tell
/// // i's side (not linked to i, D = 4), and w = (−6, 8), linked to o and i
/// // but not to p, constrains nothing alone; but u = (2, 14), linked to
/// // o, p, q and w, pins w above, and w's distance to i does the rest.
/// let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
/// let (o, p, q, i) = ([0.0, 0.0], [20.0, 0.0], [10.0, 12.0], [14.0, 6.0]);
/// let (w, u) = ([-6.0, 8.0], [2.0, 14.0]);
/// let eps = 0.1;
/// let cfg = LocalConfig::new(eps, 20.0, d(o, q), d(p, q), d(o, i), d(p, i),
///     ThirdConstraint::RangeLower(4.0))?;
/// assert_eq!(Exact::default().decide(&cfg)?.verdict, Verdict::Ambiguous);
/// let m = |a, b| ThirdConstraint::qi(d(a, b));
/// let patch = Patch {
///     nodes: vec![
///         PatchNode { o: Some(d(o, w).into()), p: None },
///         PatchNode { o: Some(d(o, u).into()), p: Some(d(p, u).into()) },
///     ],
///     links: vec![
///         PatchLink { a: 1, b: 2, reach: m(i, w) },
///         PatchLink { a: 2, b: 3, reach: m(w, u) },
///         PatchLink { a: 0, b: 3, reach: m(q, u) },
///     ],
/// };
/// assert_eq!(Propagation::default().decide(&cfg, &patch)?, Verdict::Same);
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Propagation {
    /// Polygonization tolerance of every region and cut.
    pub tolerance: Tolerance,
    /// Sweeps over the links, at most (each sweep cuts every member by
    /// every neighbour that shrank since).
    pub rounds: usize,
    /// Pieces S is cut into (p lies on one of them; a side is excluded
    /// when every piece excludes it).
    pub slices: usize,
}

impl Default for Propagation {
    /// τ = ε/8: the regions are many ε wide, so a coarse polygonization
    /// costs little tightness and keeps the cuts cheap (docs/coverage.md,
    /// "The patch"), three slices of S, at most 6 sweeps.
    fn default() -> Self {
        Self {
            tolerance: Tolerance::RelativeToEps(1.0 / 8.0),
            rounds: 6,
            slices: 3,
        }
    }
}

/// A member's region: the pieces it may lie in (an empty list: none).
type Pieces = Vec<Region>;

/// A cut that moves no side of the box by more than this fraction of its
/// extent is dropped (its region is a subset; dropping keeps a superset,
/// which is sound and keeps the hole lists short).
const SHRINK: f64 = 1e-2;

impl Propagation {
    /// Decides i's side from `cfg` (o, p, q, i) and the patch.
    ///
    /// # Errors
    /// [`ConfigError`] when `cfg`, a measurement or a link is invalid (a
    /// link naming no member, a member with neither o nor p, a self link).
    pub fn decide(&self, cfg: &LocalConfig, patch: &Patch) -> Result<Verdict, ConfigError> {
        cfg.validate()?;
        let members = patch.nodes.len() + 2;
        validate(cfg, patch, members)?;
        let s = cfg.band(cfg.op)?;
        let mut links: Vec<(usize, usize, Reach, f64)> = Vec::with_capacity(patch.links.len() + 1);
        links.push((0, 1, reach(cfg, cfg.third)?, 0.0));
        for l in &patch.links {
            links.push((l.a, l.b, reach(cfg, l.reach)?, 0.0));
        }
        // Polygonized at the widest band, but never finer than 10⁻³ of the
        // configuration's scale: with ε = 0 the arcs of a dilation would
        // otherwise be cut to 10⁻¹² of it (any width is sound).
        let width = cfg.resolution()?.max(1e-3 * cfg.scale());
        for l in &mut links {
            l.3 = width.max(reach_width(l.2));
        }
        // p lies on one slice of S: a side is excluded when it is on
        // every slice (each slice's regions hold the truth if p is on it).
        let k = self.slices.max(1);
        let (lo, hi) = (s.inner(), s.outer());
        let cut_at = |j: usize| match j {
            0 => lo,
            j if j == k => hi,
            j => lo + (hi - lo) * j as f64 / k as f64,
        };
        let mut excluded = [true; 2];
        for j in 0..k {
            let slice = Band::between(cut_at(j), cut_at(j + 1))?;
            // A side some slice left open stays open whatever the later
            // slices say: only the sides still excluded are tried.
            let on = self.excluded_on(cfg, patch, &links, slice, excluded)?;
            excluded = [excluded[0] && on[0], excluded[1] && on[1]];
            if excluded == [false; 2] {
                break;
            }
        }
        Ok(Verdict::from_exclusions(excluded[0], excluded[1]))
    }

    /// Which sides of i the patch excludes with p on `segment`, of those
    /// `wanted` (a side not wanted is reported not excluded, untried).
    fn excluded_on(
        &self,
        cfg: &LocalConfig,
        patch: &Patch,
        links: &[(usize, usize, Reach, f64)],
        segment: Band,
        wanted: [bool; 2],
    ) -> Result<[bool; 2], ConfigError> {
        let exact = Exact::with_tolerance(self.tolerance);
        let rq = exact.region_on(cfg, cfg.oq, cfg.pq, segment)?;
        if rq.is_empty() {
            return Ok([true; 2]);
        }
        let ri = exact.region_on(cfg, cfg.oi, cfg.pi, segment)?;
        let mut start: Vec<Pieces> = vec![vec![rq], Vec::new()];
        for node in &patch.nodes {
            start.push(halves(self.tolerance, cfg, *node, segment)?);
        }
        // The members without i first: what both sides start from.
        let mut version = vec![1u32; start.len()];
        let mut seen = vec![[0u32; 2]; links.len()];
        let without_i: Vec<bool> = links.iter().map(|l| l.0 != 1 && l.1 != 1).collect();
        if self.empties(&mut start, links, &without_i, &mut version, &mut seen) {
            return Ok([true; 2]);
        }
        let all = vec![true; links.len()];
        let mut excluded = [false; 2];
        for side in (0..2).filter(|&side| wanted[side]) {
            let piece = if side == 0 { ri.clone() } else { ri.mirrored() };
            let (mut pieces, mut version, mut seen) =
                (start.clone(), version.clone(), seen.clone());
            pieces[1] = vec![piece];
            version[1] += 1;
            excluded[side] = self.empties(&mut pieces, links, &all, &mut version, &mut seen);
        }
        Ok(excluded)
    }

    /// Cuts the members by the links `active` marks until nothing shrinks
    /// or the rounds run out; true when some member is left without a
    /// piece. A member's version counts its shrinks, and a directed cut
    /// is redone only when its source shrank since (`seen`).
    fn empties(
        &self,
        pieces: &mut [Pieces],
        links: &[(usize, usize, Reach, f64)],
        active: &[bool],
        version: &mut [u32],
        seen: &mut [[u32; 2]],
    ) -> bool {
        if pieces
            .iter()
            .enumerate()
            .any(|(k, p)| p.is_empty() && k != 1)
        {
            return true;
        }
        for _ in 0..self.rounds.max(1) {
            let mut shrank = false;
            for (k, &(a, b, reach, width)) in links.iter().enumerate() {
                if !active[k] {
                    continue;
                }
                for (dir, (x, y)) in [(a, b), (b, a)].into_iter().enumerate() {
                    if seen[k][dir] == version[y] || pieces[y].is_empty() {
                        continue;
                    }
                    seen[k][dir] = version[y];
                    let (cut, changed) = cut(&pieces[x], &pieces[y], reach, self.tolerance, width);
                    if cut.is_empty() {
                        return true;
                    }
                    if changed {
                        pieces[x] = cut;
                        version[x] += 1;
                        shrank = true;
                    }
                }
            }
            if !shrank {
                break;
            }
        }
        false
    }
}

/// `x`'s pieces cut by `y`'s: a piece no piece of y admits is dropped;
/// one that a single piece admits is cut by it; one that both admit is
/// kept (the true y is in one of them, and without a union of the two no
/// tighter set is certain). Whether anything was dropped or shrank.
fn cut(
    x: &[Region],
    y: &[Region],
    reach: Reach,
    tolerance: Tolerance,
    width: f64,
) -> (Pieces, bool) {
    let mut out = Vec::with_capacity(x.len());
    let mut changed = false;
    for h in x {
        // With one piece of y, the cut alone says whether h keeps a point
        // (the bounds would only tighten an empty verdict slightly).
        let open: Vec<&Region> = match y {
            [g] => vec![g],
            _ => y
                .iter()
                .filter(|g| DistanceBounds::meet(h, g, reach))
                .collect(),
        };
        match open.as_slice() {
            [] => changed = true,
            [g] if removes_nothing(h, g, reach) => out.push(h.clone()),
            [g] => {
                let c = h.within_reach(g, reach, tolerance, width);
                if c.is_empty() {
                    changed = true;
                } else if shrinks(h, &c) {
                    out.push(c);
                    changed = true;
                } else {
                    out.push(h.clone());
                }
            }
            _ => out.push(h.clone()),
        }
    }
    (out, changed)
}

/// True when an "at least D" cut of `h` by `g` certainly removes nothing:
/// some vertex v of g's hull is at least D from all of h's box, so no
/// point of h is in `⋂_v D°(v, D)`, which holds all the cut removes
/// (docs/geometry.md §9). Skipping it saves building the removed set
/// (most absent links of a patch are between members far apart).
fn removes_nothing(h: &Region, g: &Region, reach: Reach) -> bool {
    let (Reach::AtLeast(d), Some((lo, hi))) = (reach, h.bounding_box()) else {
        return false;
    };
    g.hull().iter().any(|v| {
        let dx = (lo[0] - v[0]).max(v[0] - hi[0]).max(0.0);
        let dy = (lo[1] - v[1]).max(v[1] - hi[1]).max(0.0);
        dx.hypot(dy) >= d
    })
}

/// Whether `after` (a subset of `before`) moved a side of the box by
/// more than [`SHRINK`] of the extent.
fn shrinks(before: &Region, after: &Region) -> bool {
    let (Some((lo, hi)), Some((alo, ahi))) = (before.bounding_box(), after.bounding_box()) else {
        return true;
    };
    let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(f64::MIN_POSITIVE);
    let moved = [
        alo[0] - lo[0],
        alo[1] - lo[1],
        hi[0] - ahi[0],
        hi[1] - ahi[1],
    ];
    moved.iter().any(|&m| m > SHRINK * extent)
}

/// A member's two halves in the frame of (o, p): the ring intersection
/// when it is linked to both, else the ring (or swept ring) of the one
/// it is linked to, bounded by the farthest the other can be.
fn halves(
    tolerance: Tolerance,
    cfg: &LocalConfig,
    node: PatchNode,
    s: Band,
) -> Result<Pieces, ConfigError> {
    // A missing distance is at most the other plus |o − p| (the triangle
    // inequality through the other end, rounded up).
    let far = |b: Band| Band::between(0.0, (b.outer() + s.outer()).next_up());
    let (bo, bp) = match (node.o, node.p) {
        (Some(o), Some(p)) => (cfg.band(o)?, cfg.band(p)?),
        (Some(o), None) => (cfg.band(o)?, far(cfg.band(o)?)?),
        (None, Some(p)) => (far(cfg.band(p)?)?, cfg.band(p)?),
        (None, None) => return Ok(Vec::new()),
    };
    // What `Exact::region_on` builds when both are measured.
    let upper = Region::new(
        &Ring::with_band([0.0, 0.0], bo)?,
        &SweptRing::over(s, bp),
        Side::Upper,
        tolerance,
    )?;
    let lower = upper.mirrored();
    Ok([upper, lower]
        .into_iter()
        .filter(|r| !r.is_empty())
        .collect())
}

/// Every member measured to o or p, every measurement valid (with `eps`
/// when a reading), every link between two different members.
fn validate(cfg: &LocalConfig, patch: &Patch, members: usize) -> Result<(), ConfigError> {
    let bad = |index, field, error: MeasurementError| ConfigError::PatchMeasurement {
        index,
        field,
        error,
    };
    for (index, node) in patch.nodes.iter().enumerate() {
        if node.o.is_none() && node.p.is_none() {
            return Err(ConfigError::PatchMemberUnplaced { index });
        }
        for (field, m) in [("o", node.o), ("p", node.p)] {
            if let Some(m) = m {
                m.band(cfg.eps).map_err(|e| bad(index, field, e))?;
            }
        }
    }
    for (index, l) in patch.links.iter().enumerate() {
        if l.a == l.b
            || l.a >= members
            || l.b >= members
            || (l.a.min(l.b) == 0 && l.a.max(l.b) == 1)
        {
            return Err(ConfigError::PatchLink {
                index,
                a: l.a,
                b: l.b,
                members,
            });
        }
        match l.reach {
            ThirdConstraint::Measured(m) => m.band(cfg.eps).map(|_| ()),
            ThirdConstraint::RangeLower(d) => Measurement::Reading(d).validate(),
        }
        .map_err(|e| bad(index, "reach", e))?;
    }
    Ok(())
}
