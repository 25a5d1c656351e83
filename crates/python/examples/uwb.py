"""A UWB-like swarm from Python: the run of ``crates/sim/examples/uwb.rs``.

Ranging error 0.1 m + 1 % of the distance, about 10 % of the links
non-line-of-sight (reading long by up to 1 m), UAVs spread over 10 m of
height read by barometers within ±0.3 m, per-node ranges of 30–40 m; 150
UAVs over 200 m × 200 m. ``afala.simulate`` draws the readings from the
model it tells the method; the measured network (3-D readings, each edge's
interval, ranges, altitudes) is ``sim.network``, in the input form of
``afala localize``, so it can be saved, or localized again with
``afala.localize(sim.network)`` without the truth::

    python crates/python/examples/uwb.py [SEED]

The same run from the CLI::

    afala simulate --nodes 150 --radius 40 --radius-min 30 --delta 0.1 \\
      --error-model affine:0.1,0.01 --nlos-fraction 0.1 --nlos-bias 1 \\
      --altitude-spread 10 --altitude-eps 0.3 --side 200 --seed 1
"""

from __future__ import annotations

import sys

import afala


def run(seed: int = 1) -> dict:
    sim = afala.simulate(
        nodes=150, radius=40, delta=0.1, side=200, seed=seed, radius_min=30,
        error_model="affine:0.1,0.01", nlos_fraction=0.1, nlos_bias=1.0,
        altitude_spread=10, altitude_eps=0.3,
    )
    m = sim.metrics
    print(f"UWB-like swarm, n = {sim.nodes}, seed {seed}: {len(sim.network['edges'])} links")
    print(f"localized {m['localized']}/{sim.nodes} ({100 * m['fraction']:.1f} %), flips {m['flips']}")
    rms = m["rms_fit"]
    print("RMS error after the rigid fit:", "n/a" if rms is None else f"{rms:.3f} m")
    if m["crlb"] is None:
        print(f"Cramér–Rao bound: not defined ({m['crlb_absent']})")
    else:
        print(f"Cramér–Rao bound: {m['crlb']:.3f} m")
    # The network alone, as a user without the truth would give it.
    res = afala.localize(sim.network, triangle=sim.initial)
    print(f"afala.localize(sim.network): {res.localized} localized")
    return {"sim": sim, "res": res}


if __name__ == "__main__":
    run(int(sys.argv[1]) if len(sys.argv) > 1 else 1)
