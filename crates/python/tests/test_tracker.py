"""afala.Tracker against the `afala track` command, the no-flip promise
over a moving swarm with lost links, and bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

import afala


def orient(a, b, c) -> float:
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def trajectory(seed, n=40, side=60.0, radius=25.0, eps=0.5, step=0.2, epochs=6, loss=0.05):
    """Per epoch: the truth, the measured pairs (in range, 5 % lost after the
    first epoch) and their readings within ±eps."""
    rng = np.random.default_rng(seed)
    pts = rng.uniform(0, side, (n, 2))
    out = []
    for k in range(epochs):
        if k:
            angle = rng.uniform(0, 2 * np.pi, n)
            pts = pts + step * np.c_[np.cos(angle), np.sin(angle)] * rng.uniform(0, 1, (n, 1))
        pairs = np.array(
            [(a, b) for a in range(n) for b in range(a + 1, n) if np.hypot(*(pts[a] - pts[b])) <= radius]
        )
        keep = rng.uniform(0, 1, len(pairs)) >= (loss if k else 0.0)
        pairs = pairs[keep]
        true = np.hypot(*(pts[pairs[:, 0]] - pts[pairs[:, 1]]).T)
        # A reading is a length: two nodes closer than eps may read 0, never
        # below it (the clamp keeps the reading within its bound).
        dist = np.maximum(true + rng.uniform(-eps, eps, len(true)), 0.0)
        out.append((pts.copy(), pairs, dist))
    return out


def flips(truth, res):
    bad = []
    for i, prov in enumerate(res.provenance):
        if prov is None:
            continue
        o, p, q = prov["reference"]
        same = np.sign(orient(truth[o], truth[p], truth[q])) == np.sign(
            orient(truth[o], truth[p], truth[i])
        )
        if same != (prov["verdict"] == "same"):
            bad.append(i)
    return bad


@pytest.mark.parametrize("seed", [5, 6])
def test_tracker_equals_cli_track_and_never_flips(run_cli, tmp_path, seed):
    n, eps, step = 40, 0.5, 0.2
    epochs = trajectory(seed, n=n, eps=eps, step=step)
    lines = []
    for k, (_, pairs, dist) in enumerate(epochs):
        line = {
            "epoch": k,
            "edges": [{"a": int(a), "b": int(b), "distance": float(d)} for (a, b), d in zip(pairs, dist)],
        }
        if k == 0:
            line.update(nodes=n, eps=eps, absent="unknown")
        else:
            line["motion"] = step
        lines.append(json.dumps(line))
    path = tmp_path / "epochs.jsonl"
    path.write_text("\n".join(lines) + "\n")
    cli = [json.loads(line) for line in run_cli("track", "--input", str(path)).splitlines()]
    tracker = afala.Tracker(n, eps=eps, absent="unknown")
    assert len(cli) == len(epochs)
    for k, (truth, pairs, dist) in enumerate(epochs):
        res = tracker.update(pairs, dist, motion=step if k else None)
        want = cli[k]
        assert want.pop("epoch") == k
        got = res.to_dict()
        want["params"].pop("input")
        assert got["params"].pop("input") == "<tracker>"
        assert got == want
        assert flips(truth, res) == []
        assert res.localized > 3
    assert tracker.epochs == len(epochs)
    # A pair measured at the first epoch keeps an interval holding its truth.
    a, b = epochs[0][1][0]
    lo, hi = tracker.interval(int(a), int(b))
    truth = epochs[-1][0]
    assert lo <= np.hypot(*(truth[a] - truth[b])) <= hi


def test_per_node_motions_and_settings():
    epochs = trajectory(7, n=30, eps=0.5)
    tracker = afala.Tracker(30, e_max=0.4, d_max=0.1, refine="local", triangle="random", seed=3)
    first = tracker.update(epochs[0][1], epochs[0][2])
    assert first.to_dict()["params"]["triangle"] == "random"
    second = tracker.update(epochs[1][1], epochs[1][2], motions=np.full(30, 0.2), epoch=4)
    assert second.localized > 3
    assert tracker.epochs == 2
    assert tracker.interval(0, 0) is None


def test_bad_input_raises_value_error():
    (_, pairs, dist), (_, pairs1, dist1) = trajectory(8, n=30, eps=0.5)[:2]
    with pytest.raises(ValueError, match="eps"):
        afala.Tracker(30)
    with pytest.raises(ValueError, match="not both"):
        afala.Tracker(30, eps=0.5, e_max=0.5)
    with pytest.raises(ValueError, match="faults"):
        afala.Tracker(30, eps=0.5, faults=-1)
    with pytest.raises(ValueError, match="absent"):
        afala.Tracker(30, eps=0.5, absent="maybe")
    tracker = afala.Tracker(30, eps=0.5)
    with pytest.raises(ValueError, match="node"):
        tracker.update(np.array([[0, 31]]), np.array([5.0]))
    assert tracker.epochs == 0
    tracker.update(pairs, dist)
    with pytest.raises(ValueError, match="motion"):
        tracker.update(pairs1, dist1)
    with pytest.raises(ValueError, match="not both"):
        tracker.update(pairs1, dist1, motion=0.2, motions=np.full(30, 0.2))
    with pytest.raises(ValueError, match="motion"):
        tracker.update(pairs1, dist1, motion=-1.0)
    with pytest.raises(ValueError, match="epoch"):
        tracker.update(pairs1, dist1, motion=0.2, epoch=0)
    with pytest.raises(ValueError, match=">= 0"):
        tracker.update(pairs1, np.where(np.arange(len(dist1)) == 0, -0.2, dist1), motion=0.2)
    # A reading far outside the carried interval: the pair is named.
    a, b = (int(v) for v in pairs[0])
    with pytest.raises(ValueError, match=f"{a}.*{b}"):
        tracker.update(np.array([[a, b]]), np.array([dist[0] + 10.0]), motion=0.2)
    assert tracker.epochs == 1
