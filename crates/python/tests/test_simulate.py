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
        ({"seed": 4, "patch": False, "joint": "every"}, ["--seed", "4", "--no-patch", "--joint=every"]),
        (
            {"seed": 6, "link_loss": 0.05, "outliers": 0.01, "outlier_sign": "both",
             "outlier_magnitude": (2.0, 6.0), "absent": "unknown"},
            ["--seed", "6", "--link-loss", "0.05", "--outliers", "0.01", "--outlier-sign", "both",
             "--outlier-magnitude", "2,6", "--absent", "unknown"],
        ),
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


# Realistic ranging (error models, LOS laws): the CLI's options of the same names.
RANGING = [
    (
        {"error_model": "affine:0.1,0.01", "nlos_fraction": 0.1, "nlos_bias": 1.0},
        ["--error-model", "affine:0.1,0.01", "--nlos-fraction", "0.1", "--nlos-bias", "1"],
    ),
    ({"radius_min": 20.0}, ["--radius-min", "20"]),
    ({"altitude_spread": 10.0, "altitude_eps": 0.3}, ["--altitude-spread", "10", "--altitude-eps", "0.3"]),
    ({"altitude_spread": 5.0}, ["--altitude-spread", "5"]),
    ({"error_model": "constant", "refine": "local"}, ["--error-model", "constant", "--refine", "local"]),
    ({"refine": False, "crlb_max_nodes": 10}, ["--refine", "none", "--crlb-max-nodes", "10"]),
]


@pytest.mark.parametrize("kwargs,flags", RANGING)
def test_ranging_options_equal_cli_json(run_cli, kwargs, flags):
    sim = afala.simulate(nodes=80, radius=30, delta=0.1, seed=2, **kwargs)
    out = run_cli("simulate", "--nodes", "80", "--radius", "30", "--delta", "0.1", "--seed", "2", *flags)
    assert (sim.to_json() + "\n").encode() == out
    assert sim.to_dict() == json.loads(out)


def test_defaults_are_the_cli_defaults(run_cli):
    """Every new keyword at its default gives the paper's model, byte for
    byte the CLI's output without the options."""
    explicit = afala.simulate(
        nodes=60, radius=30, delta=0.2, seed=1, error_model="constant", nlos_fraction=0.0,
        nlos_bias=0.0, radius_min=None, altitude_spread=None, altitude_eps=None, refine="global",
    )
    out = run_cli("simulate", "--nodes", "60", "--radius", "30", "--delta", "0.2", "--seed", "1")
    assert (explicit.to_json() + "\n").encode() == out
    d = explicit.to_dict()
    assert "ranging" not in d["params"] and "radius_min" not in d["params"]
    assert explicit.ranges is None and explicit.heights is None and explicit.altitudes is None


def true_distance(sim, a, b):
    t = sim.truth
    horizontal = np.hypot(*(t[a] - t[b]))
    if sim.heights is None:
        return horizontal
    return np.hypot(horizontal, sim.heights[a] - sim.heights[b])


def test_uwb_like_network_tells_intervals_that_hold_the_truth():
    sim = afala.simulate(
        nodes=100, radius=30, delta=0.1, seed=5,
        error_model="affine:0.1,0.01", nlos_fraction=0.2, nlos_bias=1.5,
    )
    net = sim.network
    assert net["nodes"] == 100 and len(net["edges"]) == sim.edges.shape[0]
    long = 0
    for e in net["edges"]:
        lo, hi = e["interval"]
        d = true_distance(sim, e["a"], e["b"])
        assert lo <= d <= hi, e
        long += e["distance"] - d > 0.1 + 0.01 * d
    assert long > 0, "some NLOS links read beyond the line-of-sight bound"
    assert sim.metrics["flips"] == 0
    assert sim.metrics["crlb"] is None
    assert sim.metrics["crlb_absent"] == "biased_errors"
    assert sim.to_dict()["params"]["ranging"] == {
        "law": {"affine": {"a": 0.1, "b": 0.01}}, "nlos_fraction": 0.2, "nlos_bias": 1.5,
        "altitude": None,
    }


def test_affine_without_nlos_keeps_the_bound():
    sim = afala.simulate(nodes=100, radius=30, delta=0.1, seed=5, error_model="affine:0.1,0.01")
    assert sim.metrics["crlb_absent"] is None and sim.metrics["crlb"] > 0


def test_per_node_ranges_are_drawn_and_told():
    sim = afala.simulate(nodes=100, radius=30, delta=0.2, seed=3, radius_min=18.0)
    r = sim.ranges
    assert r.shape == (100,) and np.all((18.0 <= r) & (r <= 30.0)) and r.min() < r.max()
    assert sim.network["ranges"] == r.tolist()
    assert sim.to_dict()["params"]["radius_min"] == 18.0
    # Neighbours iff d ≤ min(r_a, r_b).
    t = sim.truth
    linked = {tuple(e) for e in sim.edges.tolist()}
    for a in range(100):
        for b in range(a + 1, 100):
            within = np.hypot(*(t[a] - t[b])) <= min(r[a], r[b])
            assert ((a, b) in linked) == within, (a, b)


def test_altitudes_are_drawn_and_told_with_their_bound():
    sim = afala.simulate(
        nodes=100, radius=30, delta=0.1, seed=4, altitude_spread=10.0, altitude_eps=0.3
    )
    h, told = sim.heights, sim.altitudes
    assert h.shape == (100,) and np.all((0 <= h) & (h <= 10.0)) and np.ptp(h) > 5
    assert [n["height"] for n in sim.to_dict()["nodes"]] == h.tolist()
    assert told == sim.network["altitudes"] and len(told) == 100
    assert all(a["eps"] == 0.3 and abs(a["h"] - z) <= 0.3 for a, z in zip(told, h))
    # The network's distances are the 3-D readings, within ±eps of the truth.
    for e in sim.network["edges"]:
        assert abs(e["distance"] - true_distance(sim, e["a"], e["b"])) <= sim.eps + 1e-12
    assert sim.metrics["flips"] == 0
    assert sim.metrics["crlb_absent"] == "altitudes"


@pytest.mark.parametrize("seed", range(4))
def test_realistic_ranging_never_flips(seed):
    sim = afala.simulate(
        nodes=120, radius=30, delta=0.1, seed=seed, error_model="affine:0.1,0.01",
        nlos_fraction=0.1, nlos_bias=1.0, radius_min=22.0, altitude_spread=10.0, altitude_eps=0.2,
    )
    assert sim.metrics["localized"] > 3
    assert sim.metrics["flips"] == 0


BAD_RANGING = [
    ({"error_model": "affine:0.1"}, ["--error-model", "affine:0.1"]),
    ({"error_model": "linear"}, ["--error-model", "linear"]),
    ({"error_model": "affine:0.1,1.5"}, ["--error-model", "affine:0.1,1.5"]),
    ({"error_model": "affine:-0.1,0.01"}, ["--error-model", "affine:-0.1,0.01"]),
    ({"nlos_fraction": 1.5}, ["--nlos-fraction", "1.5"]),
    ({"nlos_bias": -1.0}, ["--nlos-bias=-1"]),
    ({"radius_min": 40.0}, ["--radius-min", "40"]),
    ({"altitude_spread": -1.0}, ["--altitude-spread=-1"]),
    ({"altitude_spread": 5.0, "altitude_eps": -0.1}, ["--altitude-spread", "5", "--altitude-eps=-0.1"]),
]


@pytest.mark.parametrize("kwargs,flags", BAD_RANGING)
def test_bad_ranging_raises_the_library_message(cli_error, kwargs, flags):
    with pytest.raises(ValueError) as err:
        afala.simulate(nodes=50, radius=30, delta=0.2, **kwargs)
    message = str(err.value)
    assert message
    # The CLI says the same (clap wraps its parse errors in its own usage text).
    assert message in cli_error("simulate", "--nodes", "50", "--radius", "30", "--delta", "0.2", *flags)


def test_messages_name_the_parameter():
    with pytest.raises(ValueError, match=r'"affine:0\.1": expected `constant` or `affine:A,B`'):
        afala.simulate(nodes=50, radius=30, delta=0.2, error_model="affine:0.1")
    with pytest.raises(ValueError, match=r"invalid parameter error-model b = 1\.5: must be < 1"):
        afala.simulate(nodes=50, radius=30, delta=0.2, error_model="affine:0.1,1.5")
    with pytest.raises(ValueError, match="nlos-fraction"):
        afala.simulate(nodes=50, radius=30, delta=0.2, nlos_fraction=-0.5)
    with pytest.raises(ValueError, match="radius-min"):
        afala.simulate(nodes=50, radius=30, delta=0.2, radius_min=0.0)
    with pytest.raises(ValueError, match="altitude-eps = -0.1"):
        afala.simulate(nodes=50, radius=30, delta=0.2, altitude_spread=5.0, altitude_eps=-0.1)
    # The CLI refuses this pair in its argument parser; here the library does.
    with pytest.raises(ValueError, match="altitude-eps = 0.3: needs altitude-spread"):
        afala.simulate(nodes=50, radius=30, delta=0.2, altitude_eps=0.3)
    with pytest.raises(ValueError, match="refine"):
        afala.simulate(nodes=50, radius=30, delta=0.2, refine="always")


def test_uwb_example_runs_and_never_flips(capsys):
    import importlib.util
    import pathlib

    path = pathlib.Path(__file__).resolve().parents[1] / "examples" / "uwb.py"
    spec = importlib.util.spec_from_file_location("uwb", path)
    uwb = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(uwb)
    out = uwb.run(1)
    sim, res = out["sim"], out["res"]
    assert sim.metrics["flips"] == 0 and sim.metrics["crlb_absent"] == "altitudes"
    # Localizing the told network again gives the simulator's decisions.
    assert res.localized == sim.metrics["localized"]
    assert "flips 0" in capsys.readouterr().out


def test_fault_keywords_are_checked_and_counted():
    lossy = afala.simulate(nodes=100, radius=30, delta=1, seed=2, link_loss=0.05, absent="unknown")
    faults = lossy.metrics["faults"]
    assert faults["dropped"] > 0 and faults["outliers"] == 0
    assert lossy.metrics["flips"] == faults["wrongly_certified"] == 0
    assert lossy.to_dict()["params"]["absent"] == "unknown"
    assert "faults" not in afala.simulate(nodes=60, radius=30, delta=0.2, seed=3).metrics
    with pytest.raises(ValueError, match="link-loss"):
        afala.simulate(nodes=60, radius=30, delta=0.2, link_loss=1.5)
    with pytest.raises(ValueError, match="outlier-sign"):
        afala.simulate(nodes=60, radius=30, delta=0.2, outliers=0.1, outlier_sign="up")
    with pytest.raises(ValueError, match="absent reading"):
        afala.simulate(nodes=60, radius=30, delta=0.2, absent="maybe")
