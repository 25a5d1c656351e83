"""afala.simulate against `afala simulate`: same seed, same network, same JSON."""

from __future__ import annotations

import json

import numpy as np
import pytest

import afala


@pytest.mark.parametrize(
    "kwargs,flags",
    [
        ({"seed": 3}, ["--seed", "3"]),
        ({"seed": 5, "method": "tla", "triangle": "random"}, ["--seed", "5", "--method", "tla", "--triangle", "random"]),
        ({"seed": 2, "epsilon": 0.1, "dmax": 0.3, "side": 80.0}, ["--seed", "2", "--epsilon", "0.1", "--dmax", "0.3", "--side", "80"]),
    ],
)
def test_simulate_equals_cli_json(run_cli, kwargs, flags):
    sim = afala.simulate(nodes=70, radius=30, delta=0.2, **kwargs)
    out = run_cli("simulate", "--nodes", "70", "--radius", "30", "--delta", "0.2", *flags)
    assert sim.to_dict() == json.loads(out)
    assert (sim.to_json() + "\n").encode() == out
    d = sim.to_dict()
    assert sim.truth.tolist() == [n["truth"] for n in d["nodes"]]
    assert sim.metrics == d["metrics"]
    assert sim.edges.shape == (d["params"]["links"], 2)


def test_measurements_are_within_eps_of_the_truth():
    sim = afala.simulate(nodes=80, radius=30, delta=0.5, dmax=0.2, seed=4)
    t = sim.truth
    true = np.hypot(*(t[sim.edges[:, 0]] - t[sim.edges[:, 1]]).T)
    assert sim.eps == pytest.approx(0.7)
    assert np.all(np.abs(sim.distances - true) <= sim.eps + 1e-12)
    assert np.all(true <= 30.0)


def test_same_seed_same_network_other_seed_other_network():
    a = afala.simulate(nodes=50, radius=30, delta=0.2, seed=9)
    b = afala.simulate(nodes=50, radius=30, delta=0.2, seed=9)
    c = afala.simulate(nodes=50, radius=30, delta=0.2, seed=10)
    assert a.to_json() == b.to_json()
    assert not np.array_equal(a.truth, c.truth)


def test_bad_parameters_raise():
    with pytest.raises(ValueError, match="method"):
        afala.simulate(nodes=50, radius=30, delta=0.2, method="gps")
    with pytest.raises(ValueError, match="triangle"):
        afala.simulate(nodes=50, radius=30, delta=0.2, triangle="acute")
    with pytest.raises(ValueError, match="delta"):
        afala.simulate(nodes=50, radius=30, delta=-1.0)
