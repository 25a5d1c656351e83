//! The no-flip suite over moving swarms: trajectories of 8–20 nodes over
//! 21–25 epochs, every reading within ±ε of its epoch's truth and every
//! node within its motion bound, tracked by `afala track`'s
//! [`Tracker`](afala_core::tracker::Tracker); every epoch is judged as the
//! snapshot suites judge a network (no flip, no wrong verdict, every
//! provenance matches the fused network and re-checks), without link loss
//! and with 2–20 % of the links lost per epoch (absent pairs read as
//! unknown).
//!
//! `AFALA_VERIFY_CASES=N` runs N / 10 trajectories of each kind (the long
//! run of docs/verification.md, "Trajectories", used 100 000 in release:
//! 10 000 of each).

use std::time::Instant;

use afala_verify::cases::cases_div;
use afala_verify::trajectory_harness::{Tally, Trajectory};

fn suite(link_loss: bool) {
    let count = cases_div(6, 10);
    let start = Instant::now();
    let mut total = Tally::default();
    for index in 0..u64::from(count) {
        let case = Trajectory::draw(index, link_loss);
        let tally = case
            .run()
            .unwrap_or_else(|e| panic!("trajectory {index} {case:?}: {e}"));
        total.epochs += tally.epochs;
        total.untriangulated += tally.untriangulated;
        total.decided += tally.decided;
    }
    eprintln!(
        "trajectories (link loss: {link_loss}): {count}, epochs {}, without a triangle {}, \
         side decisions judged {}, 0 flips, {:.1} s",
        total.epochs,
        total.untriangulated,
        total.decided,
        start.elapsed().as_secs_f64()
    );
    // Not vacuous: most epochs localize and decide nodes.
    assert!(total.decided > 2 * total.epochs, "{total:?}");
}

#[test]
fn trajectories_never_flip() {
    suite(false);
}

#[test]
fn trajectories_with_link_loss_never_flip() {
    suite(true);
}
