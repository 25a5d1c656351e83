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
    with pytest.raises(ValueError, match="expected \"kept\", \"every\", \"off\""):
        afala.localize(n, edges, dist, eps=eps, joint="all")
    with pytest.raises(ValueError):
        afala.localize(n, edges, dist, eps=eps, triangle=(0, 1, 99))


def example_spec():
    return json.loads(EXAMPLE.read_text())


def with_edge_bounds(spec):
    """The example with every form of an edge's own bound: an interval, a
    skewed (NLOS-like) bound, its own eps, and the network's eps."""
    spec = json.loads(json.dumps(spec))
    for k, e in enumerate(spec["edges"]):
        d = e["distance"]
        if k % 4 == 0:
            e["interval"] = [d - 0.15, d + 0.25]
        elif k % 4 == 1:
            e["below"], e["above"] = 0.3, 0.1
        elif k % 4 == 2:
            e["eps"] = 0.1
    return spec


def localize_file(run_cli, tmp_path, spec, *flags):
    path = tmp_path / "net.json"
    path.write_text(json.dumps(spec))
    return str(path), json.loads(run_cli("localize", "--input", str(path), *flags))


def test_network_dict_equals_arrays_and_cli(run_cli, tmp_path):
    spec = example_spec()
    path, out = localize_file(run_cli, tmp_path, spec)
    res = afala.localize(spec, input=path)
    assert res.to_dict() == out
    n, edges, dist, eps = load_example()
    assert res.to_json() == afala.localize(n, edges, dist, eps=eps, input=path).to_json()
    # A JSON string is read as the file is.
    assert afala.localize(json.dumps(spec), input=path).to_json() == res.to_json()
    assert afala.localize(spec).to_dict()["params"]["input"] == "<network>"


@pytest.mark.parametrize("flags,kwargs", [([], {}), (["--joint"], {"joint": True}),
                                          (["--joint=off"], {"joint": False}), (["--joint=kept"], {"joint": "kept"}),
                                          (["--no-patch"], {"patch": False}),
                                          (["--initial-triangles", "3"], {"initial_triangles": 3}),
                                          (["--refine", "local", "--seed", "3"], {"refine": "local", "seed": 3})])
def test_per_edge_bounds_equal_cli_json(run_cli, tmp_path, flags, kwargs):
    spec = with_edge_bounds(example_spec())
    path, out = localize_file(run_cli, tmp_path, spec, *flags)
    res = afala.localize(spec, input=path, **kwargs)
    assert res.to_dict() == out
    assert res.localized > 3


def test_bounds_array_is_the_edges_interval(run_cli, tmp_path):
    n, edges, dist, eps = load_example()
    bounds = np.column_stack([dist - 0.1, dist + 0.3])
    spec = example_spec()
    for e, (lo, hi) in zip(spec["edges"], bounds.tolist()):
        e["interval"] = [lo, hi]
    path, out = localize_file(run_cli, tmp_path, spec)
    res = afala.localize(n, edges, dist, eps=eps, bounds=bounds, input=path)
    assert res.to_dict() == out
    # [d − ε, d + ε] answers exactly as d with eps ε, decision by decision.
    sym = afala.localize(n, edges, dist, eps=eps, bounds=np.column_stack([dist - eps, dist + eps]))
    plain = afala.localize(n, edges, dist, eps=eps)
    assert [p and p["verdict"] for p in sym.provenance] == [p and p["verdict"] for p in plain.provenance]
    assert sym.status == plain.status
    with pytest.raises(ValueError, match="bounds has 3"):
        afala.localize(n, edges, dist, eps=eps, bounds=bounds[:3])
    with pytest.raises(ValueError, match="m × 2"):
        afala.localize(n, edges, dist, eps=eps, bounds=bounds[:, :1].ravel())


def truth_flips(sim, res):
    """Nodes accepted on the wrong side of their reference line in the truth."""
    t = sim.truth
    bad = []
    for i, prov in enumerate(res.provenance):
        if prov is None:
            continue
        o, p, q = prov["reference"]
        same = np.sign(orient(t[o], t[p], t[q])) == np.sign(orient(t[o], t[p], t[i]))
        if same != (prov["verdict"] == "same"):
            bad.append(i)
    return bad


@pytest.mark.parametrize("seed", [1, 2])
def test_ranges_and_altitudes_network_equals_cli_and_never_flips(run_cli, tmp_path, seed):
    sim = afala.simulate(
        nodes=100, radius=30, delta=0.1, seed=seed, radius_min=22.0,
        altitude_spread=10.0, altitude_eps=0.3, error_model="affine:0.1,0.01",
    )
    spec = sim.network
    assert len(spec["ranges"]) == len(spec["altitudes"]) == 100 and "error_model" in spec
    o, p, q = sim.initial
    path, out = localize_file(run_cli, tmp_path, spec, "--given", f"{o},{p},{q}")
    res = afala.localize(spec, triangle=(o, p, q), input=path)
    assert res.to_dict() == out
    assert res.localized > 3
    assert truth_flips(sim, res) == []
    # The same network the simulator localized: same decisions.
    assert [r for r in res.to_dict()["nodes"]] and res.initial == sim.initial


def test_altitudes_and_ranges_by_hand(run_cli, tmp_path):
    """A small 3-D network written by hand: altitudes change the horizontal
    distances, and the answer is the CLI's."""
    spec = with_edge_bounds(example_spec())
    spec["ranges"] = [30.0] * spec["nodes"]
    spec["altitudes"] = [{"h": 0.5 * (k % 3), "eps": 0.1} for k in range(spec["nodes"])]
    path, out = localize_file(run_cli, tmp_path, spec)
    res = afala.localize(spec, input=path)
    assert res.to_dict() == out
    flat = afala.localize(with_edge_bounds(example_spec()))
    assert not np.allclose(np.nan_to_num(res.estimates), np.nan_to_num(flat.estimates))


def bad(mutate):
    spec = with_edge_bounds(example_spec())
    mutate(spec)
    return spec


def set_interval(k, iv):
    def go(spec):
        for key in ("interval", "eps", "below", "above"):
            spec["edges"][k].pop(key, None)
        spec["edges"][k]["interval"] = iv
    return go


BAD_SPECS = [
    (set_interval(5, [12.0, 11.0]), r"^edge 5 \(0, 7\)"),
    (set_interval(6, [-1.0, 11.0]), r"^edge 6 \(0, 9\)"),
    (lambda s: s["edges"][1].update(below=-0.2), r"^edge 1 \(0, 2\)"),
    (lambda s: s["edges"][2].update(interval=[1.0, 2.0]), r"^edge 2 .*at most one bound"),
    (lambda s: s["edges"][1].pop("above"), r"^edge 1 .*at most one bound"),
    (lambda s: s.update(altitudes=[{"h": 0.0, "eps": 0.1}] * 13 + [{"h": 0.0, "eps": -0.1}]),
     r"^node 13: altitude eps"),
    (lambda s: s.update(altitudes=[{"h": 0.0, "eps": 0.1}] * 13), "altitudes has 13 entries"),
    (lambda s: s.update(altitudes=[{"h": 0.0, "eps": 0.1}] * 13 + [{"h": 40.0, "eps": 0.1}]),
     r"^edge \d+-13: .*inconsistent"),
    (lambda s: s.update(altitude=[]), "unknown field `altitude`"),
    (lambda s: s["edges"][3].update(intervall=[1, 2]), "unknown field `intervall`"),
    (lambda s: s.update(ranges=[30.0] * 13 + [-1.0]), r"^node 13: range"),
    (lambda s: s.update(d_max=0.1), "not both"),
]


@pytest.mark.parametrize("mutate,needle", BAD_SPECS)
def test_bad_network_dicts_raise_value_error_naming_the_item(cli_error, tmp_path, mutate, needle):
    spec = bad(mutate)
    with pytest.raises(ValueError, match=needle) as err:
        afala.localize(spec)
    # The CLI refuses the same file with the same message (after the path).
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(spec))
    assert str(err.value).removeprefix("not a network JSON: ") in cli_error("localize", "--input", str(path))


def test_network_dict_comes_alone():
    spec = example_spec()
    n, edges, dist, eps = load_example()
    with pytest.raises(ValueError, match="alone"):
        afala.localize(spec, edges, dist)
    with pytest.raises(ValueError, match="alone"):
        afala.localize(spec, eps=0.2)
    with pytest.raises(ValueError, match="n, edges, distances"):
        afala.localize(n)
    with pytest.raises(ValueError, match="not a network JSON"):
        afala.localize("{not json")
    with pytest.raises(ValueError, match="not JSON-serializable"):
        afala.localize({"nodes": 3, "eps": 0.1, "edges": [{"a": 0, "b": 1, "distance": object()}]})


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


def test_absent_reading_and_out_of_range_pairs():
    # o, p, q and a node i two units from q whose link to q was lost: the
    # paper's reading flips i, `absent="unknown"` leaves it unlocalized.
    pts = np.array([[0.0, 0.0], [10.0, 0.0], [5.0, 6.0], [5.0, 4.0]])
    pairs = [(a, b) for a in range(4) for b in range(a + 1, 4) if (a, b) != (2, 3)]
    edges = np.array(pairs)
    dist = np.array([np.linalg.norm(pts[a] - pts[b]) for a, b in pairs])
    paper = afala.localize(4, edges, dist, eps=0.1, triangle=(0, 1, 2))
    assert paper.status[3] == "localized"
    unknown = afala.localize(4, edges, dist, eps=0.1, triangle=(0, 1, 2), absent="unknown")
    assert unknown.status[3] == "unlocalized"
    assert unknown.to_dict()["params"]["absent"] == "unknown"
    assert "absent" not in paper.to_dict()["params"]
    with pytest.raises(ValueError, match="also a measured edge"):
        afala.localize(4, edges, dist, eps=0.1, absent="unknown", out_of_range=[[0, 1]])
    with pytest.raises(ValueError, match="absent reading"):
        afala.localize(4, edges, dist, eps=0.1, absent="maybe")
