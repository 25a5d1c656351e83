"""afala.check / check_many against `afala check`, and the round trip of
provenance through check."""

from __future__ import annotations

import json

import numpy as np
import pytest

import afala

LINES = [
    {"eps": 0.2, "op": 20.1, "oq": 18.0, "pq": 15.2, "oi": 17.3, "pi": 12.0, "qi": 3.2},
    {"eps": 0.2, "op": 20.1, "oq": 18.0, "pq": 15.2, "oi": 17.3, "pi": 12.0, "range_lower": 19.5},
    {"eps": 0.2, "op": 20.1, "oq": 18.0, "pq": 15.2, "oi": 17.3, "pi": 12.0, "qi": 23.4},
    {"eps": 1.5, "op": 20.1, "oq": 18.0, "pq": 15.2, "oi": 17.3, "pi": 12.0, "qi": 10.0},
    {"eps": 0.01, "op": 10.0, "oq": 10.0, "pq": 30.0, "oi": 5.0, "pi": 5.0, "qi": 5.0},
    {"eps": 0.5, "op": 20.0, "oq": 15.0, "pq": 15.0, "oi": 10.2, "pi": 10.2, "qi": 12.0},
]


@pytest.mark.parametrize("method", ["exact", "grid"])
def test_check_equals_cli(run_cli, method):
    stdin = "".join(json.dumps(line) + "\n" for line in LINES).encode()
    out = run_cli("check", "--method", method, stdin=stdin).decode().splitlines()
    assert len(out) == len(LINES)
    for line, cli in zip(LINES, out):
        assert afala.check(**line, method=method) == json.loads(cli)


def test_check_many_equals_check():
    cols = {k: np.array([line.get(k, np.nan) for line in LINES]) for k in LINES[1]}
    cols["qi"] = np.array([line.get("qi", np.nan) for line in LINES])
    r = afala.check_many(**cols)
    assert r["verdict"].shape == (len(LINES),)
    assert r["same"].shape == r["opposite"].shape == (len(LINES), 2)
    for k, line in enumerate(LINES):
        one = afala.check(**line)
        assert r["verdict"][k] == one["verdict"]
        for side in ("same", "opposite"):
            if one[side] is None:
                assert np.isnan(r[side][k]).all()
            else:
                assert r[side][k].tolist() == [one[side]["min"], one[side]["max"]]
    assert set(r["verdict"]) == {"same", "opposite", "ambiguous", "inconsistent"}


def test_check_many_broadcasts_scalars():
    r = afala.check_many(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, qi=np.linspace(1.0, 30.0, 7))
    assert r["verdict"].shape == (7,)


def test_bad_configurations_raise():
    base = dict(LINES[0])
    with pytest.raises(ValueError, match="not both"):
        afala.check(**base, range_lower=19.5)
    del base["qi"]
    with pytest.raises(ValueError, match="third constraint"):
        afala.check(**base)
    with pytest.raises(ValueError, match="negative"):
        afala.check(**{**LINES[0], "qi": -3.0})
    with pytest.raises(ValueError, match="method"):
        afala.check(**LINES[0], method="sampled")
    with pytest.raises(ValueError, match="tolerance"):
        afala.check(**LINES[0], tolerance=0.0)
    with pytest.raises(ValueError, match="configuration 1"):
        afala.check_many(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, qi=np.array([3.0, -3.0]))
    with pytest.raises(ValueError, match="broadcast"):
        afala.check_many(0.2, np.ones(2), np.ones(3), 15.2, 17.3, 12.0, qi=1.0)


def test_provenance_round_trips_through_check(run_cli):
    """Every decision of a localization, re-decided from its recorded config
    alone (by the module and by the CLI), gives the same verdict and bounds."""
    sim = afala.simulate(nodes=100, radius=25, delta=0.5, seed=11)
    res = afala.localize(sim.nodes, sim.edges, sim.distances, eps=sim.eps)
    provs = [p for p in res.provenance if p is not None]
    assert len(provs) > 50
    configs = [p["config"] for p in provs]
    stdin = "".join(json.dumps(c) + "\n" for c in configs).encode()
    cli = [json.loads(line) for line in run_cli("check", stdin=stdin).decode().splitlines()]
    cols = {k: np.array([c.get(k, np.nan) for c in configs]) for k in ("eps", "op", "oq", "pq", "oi", "pi", "qi", "range_lower")}
    many = afala.check_many(**cols)
    for k, (p, c) in enumerate(zip(provs, configs)):
        again = afala.check(**c)
        assert again == cli[k]
        assert again["verdict"] == p["verdict"] == many["verdict"][k]
        assert again["same"] == p["same"] and again["opposite"] == p["opposite"]
