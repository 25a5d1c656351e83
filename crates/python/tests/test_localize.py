"""afala.localize against the `afala localize` command, bad inputs, and the
no-flip promise on random networks with known truth."""

from __future__ import annotations

import json
import pathlib

import numpy as np
import pytest

import afala

EXAMPLE = pathlib.Path(__file__).resolve().parents[3] / "examples" / "network.json"


def load_example():
    spec = json.loads(EXAMPLE.read_text())
    edges = np.array([[e["a"], e["b"]] for e in spec["edges"]])
    dist = np.array([e["distance"] for e in spec["edges"]])
    return spec["nodes"], edges, dist, spec["eps"]


OPTIONS = [
    ({}, []),
    ({"triangle": "random", "seed": 4}, ["--triangle", "random", "--seed", "4"]),
    ({"refine": False}, ["--no-refine"]),
    ({"refine": "none", "range": 28.0}, ["--no-refine", "--range", "28"]),
    ({"refine": "local"}, ["--refine", "local"]),
    ({"refine": "global", "seed": 2}, ["--refine", "global", "--seed", "2"]),
]


@pytest.mark.parametrize("kwargs,flags", OPTIONS)
def test_example_network_equals_cli_json(run_cli, kwargs, flags):
    n, edges, dist, eps = load_example()
    res = afala.localize(n, edges, dist, eps=eps, input=str(EXAMPLE), **kwargs)
    out = run_cli("localize", "--input", str(EXAMPLE), *flags)
    assert res.to_dict() == json.loads(out)
    assert (res.to_json() + "\n").encode() == out


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_simulated_networks_equal_cli_json(run_cli, write_network, tmp_path, seed):
    sim = afala.simulate(nodes=120, radius=25, delta=0.5, seed=seed)
    path = tmp_path / "net.json"
    write_network(path, sim.nodes, sim.edges, sim.distances, sim.eps)
    o, p, q = sim.initial
    res = afala.localize(
        sim.nodes, sim.edges, sim.distances, eps=sim.eps, triangle=(o, p, q), input=str(path)
    )
    out = run_cli("localize", "--input", str(path), "--given", f"{o},{p},{q}")
    assert res.to_dict() == json.loads(out)
    d = res.to_dict()
    # The attributes are views of the same report.
    assert res.initial == tuple(d["params"]["initial"])
    for i, node in enumerate(d["nodes"]):
        if node["estimate"] is None:
            assert np.isnan(res.estimates[i]).all()
            assert res.status[i] == "unlocalized"
            assert res.reason[i] == node["unlocalized_reason"] is not None
        else:
            assert res.estimates[i].tolist() == node["estimate"]
        assert res.provenance[i] == node["provenance"]
    assert res.stats == d["metrics"]["stats"]


def test_per_node_ranges_equal_cli_json(run_cli, write_network, tmp_path):
    sim = afala.simulate(nodes=100, radius=25, delta=0.5, seed=7)
    ranges = np.full(sim.nodes, 25.0)
    path = tmp_path / "net.json"
    write_network(path, sim.nodes, sim.edges, sim.distances, sim.eps, ranges=ranges)
    res = afala.localize(
        sim.nodes, sim.edges, sim.distances, eps=sim.eps, ranges=ranges, input=str(path)
    )
    assert res.to_dict() == json.loads(run_cli("localize", "--input", str(path)))
    with pytest.raises(ValueError, match="range"):
        afala.localize(sim.nodes, sim.edges, sim.distances, eps=sim.eps, ranges=ranges[:-1])
    with pytest.raises(ValueError, match="range"):
        afala.localize(sim.nodes, sim.edges, sim.distances, eps=sim.eps, ranges=-ranges)


def test_edges_accept_int32_and_lists():
    n, edges, dist, eps = load_example()
    a = afala.localize(n, edges.astype(np.int32), dist, eps=eps)
    b = afala.localize(n, edges.tolist(), dist.tolist(), eps=eps)
    assert a.to_json() == b.to_json()


def test_motion_bound_is_eps_sum():
    n, edges, dist, eps = load_example()
    a = afala.localize(n, edges, dist, e_max=eps / 2, d_max=eps / 2)
    assert a.to_dict()["params"]["eps"] == pytest.approx(eps)


BAD = [
    (lambda e, d: (e, np.where(np.arange(len(d)) == 3, np.nan, d)), "edge 3"),
    (lambda e, d: (e, np.where(np.arange(len(d)) == 2, -1.0, d)), "edge 2"),
    (lambda e, d: (np.vstack([e, [[4, 4]]]), np.append(d, 1.0)), "edge"),
    (lambda e, d: (np.vstack([e, [[0, 99]]]), np.append(d, 1.0)), "99"),
    (lambda e, d: (np.vstack([e, [[0, -1]]]), np.append(d, 1.0)), "negative"),
    (lambda e, d: (e, d[:-1]), "distances"),
    (lambda e, d: (e.astype(float) + 0.5, d), "integer"),
    (lambda e, d: (np.hstack([e, e]), d), "m × 2"),
]


@pytest.mark.parametrize("mutate,needle", BAD)
def test_bad_networks_raise_value_error_naming_the_item(mutate, needle):
    n, edges, dist, eps = load_example()
    e, d = mutate(edges, dist)
    with pytest.raises(ValueError, match=needle):
        afala.localize(n, e, d, eps=eps)


def test_bad_options_raise():
    n, edges, dist, eps = load_example()
    with pytest.raises(ValueError, match="eps"):
        afala.localize(n, edges, dist, eps=-0.1)
    with pytest.raises(ValueError, match="eps"):
        afala.localize(n, edges, dist)
    with pytest.raises(ValueError, match="not both"):
        afala.localize(n, edges, dist, eps=0.1, e_max=0.1)
    with pytest.raises(ValueError, match="triangle"):
        afala.localize(n, edges, dist, eps=eps, triangle="acute")
    with pytest.raises(TypeError, match="triangle"):
        afala.localize(n, edges, dist, eps=eps, triangle=1.5)
    with pytest.raises(ValueError, match="refine"):
        afala.localize(n, edges, dist, eps=eps, refine="sometimes")
    with pytest.raises(ValueError):
        afala.localize(n, edges, dist, eps=eps, triangle=(0, 1, 99))


@pytest.mark.parametrize(
    "kwargs,needle",
    [
        ({"bounds": np.zeros((3, 2))}, "bounds"),
    ],
)
def test_options_the_library_lacks_raise_not_implemented(kwargs, needle):
    n, edges, dist, eps = load_example()
    with pytest.raises(NotImplementedError, match=needle):
        afala.localize(n, edges, dist, eps=eps, **kwargs)


def orient(a, b, c) -> float:
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


@pytest.mark.parametrize("radius,delta", [(30, 0.2), (25, 1.0), (20, 0.5)])
def test_no_accepted_node_is_flipped(radius, delta):
    """Every measurement is within ±eps in the simulator, so every accepted
    node must lie on its verdict's side of its reference line, in the truth
    and in the estimates."""
    checked = 0
    for seed in range(8):
        sim = afala.simulate(nodes=100, radius=radius, delta=delta, seed=seed)
        res = afala.localize(sim.nodes, sim.edges, sim.distances, eps=sim.eps)
        t, est = sim.truth, res.estimates
        for i, prov in enumerate(res.provenance):
            if prov is None:
                continue
            o, p, q = prov["reference"]
            want_same = prov["verdict"] == "same"
            truth_same = np.sign(orient(t[o], t[p], t[q])) == np.sign(orient(t[o], t[p], t[i]))
            est_same = np.sign(orient(est[o], est[p], est[q])) == np.sign(
                orient(est[o], est[p], est[i])
            )
            assert truth_same == want_same, f"seed {seed}: node {i} flipped"
            assert est_same == want_same, f"seed {seed}: node {i} placed against its verdict"
            checked += 1
    assert checked > 200
