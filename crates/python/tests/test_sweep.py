"""Sweep shards from Python, and the Dask driver on a LocalCluster: the
merged CSV and charts equal a single `afala sweep` run's."""

from __future__ import annotations

import importlib.util
import pathlib

import pytest

import afala

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "dask_sweep.py"
ARGS = {"instances": 2, "seed": 5, "methods": ["afala", "tla"]}
CHARTS = [
    "fig7_fraction.svg",
    "fig7_mean_error.svg",
    "fig7_flips.svg",
    "fig7_gross.svg",
    "fig7_rms_over_crlb.svg",
]


def untimed(csv: pathlib.Path) -> list[str]:
    """The CSV without its method_seconds column (wall time, different on
    every run, sharded or not)."""
    lines = csv.read_text().splitlines()
    timing = lines[0].split(",").index("method_seconds")
    out = []
    for line in lines:
        cells = line.split(",")
        del cells[timing]
        out.append(",".join(cells))
    return out


@pytest.fixture(scope="module")
def single(tmp_path_factory, afala_bin):
    import subprocess

    out = tmp_path_factory.mktemp("single")
    subprocess.run(
        [afala_bin, "sweep", "--figure", "7", "--instances", "2", "--seed", "5",
         "--methods", "afala,tla", "--out", str(out)],
        check=True,
        capture_output=True,
    )
    return out


def assert_same_outputs(merged_dir: pathlib.Path, single_dir: pathlib.Path):
    assert untimed(merged_dir / "fig7.csv") == untimed(single_dir / "fig7.csv")
    for c in CHARTS:
        assert (merged_dir / c).read_bytes() == (single_dir / c).read_bytes(), c


def test_python_shards_merge_to_the_single_run(tmp_path, single):
    parts = [afala.sweep_shard(7, k, 3, out=tmp_path, **ARGS) for k in (2, 0, 1)]
    assert [pathlib.Path(p).name for p in parts] == [f"fig7.shard-{k}-of-3.json" for k in (2, 0, 1)]
    csv = afala.sweep_merge(parts, out=tmp_path)
    assert pathlib.Path(csv) == tmp_path / "fig7.csv"
    assert_same_outputs(tmp_path, single)


def test_merge_refuses_missing_or_foreign_shards(tmp_path):
    a = afala.sweep_shard(7, 0, 2, out=tmp_path / "a", **ARGS)
    with pytest.raises(ValueError, match="missing shard"):
        afala.sweep_merge([a], out=tmp_path)
    b = afala.sweep_shard(7, 1, 2, out=tmp_path / "b", **{**ARGS, "seed": 6})
    with pytest.raises(ValueError, match="seed"):
        afala.sweep_merge([a, b], out=tmp_path)
    with pytest.raises(ValueError, match="0 <= K < N"):
        afala.sweep_shard(7, 2, 2, out=tmp_path, **ARGS)
    with pytest.raises(ValueError, match="figure"):
        afala.sweep_shard(4, 0, 1, out=tmp_path, **ARGS)


def test_dask_driver_on_a_local_cluster(tmp_path, single):
    distributed = pytest.importorskip("dask.distributed")
    spec = importlib.util.spec_from_file_location("dask_sweep", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        csv = mod.sweep_on_dask(client, 7, 4, out=str(tmp_path), threads=1, **ARGS)
    assert pathlib.Path(csv) == tmp_path / "fig7.csv"
    assert sorted(p.name for p in tmp_path.glob("*.json")) == [
        f"fig7.shard-{k}-of-4.json" for k in range(4)
    ]
    assert_same_outputs(tmp_path, single)


@pytest.mark.parametrize("kwargs,flags", [({"joint": True}, ["--joint"]), ({"joint": "off"}, ["--joint=off"]),
                                          ({"refine": "local"}, ["--refine", "local"]),
                                          ({"initial_triangles": 3}, ["--initial-triangles", "3"])])
def test_shard_options_equal_the_cli_shard(tmp_path, afala_bin, kwargs, flags):
    """`joint` and `refine` are the CLI's `--joint` and `--refine`: the same
    partial file, timing aside."""
    import json
    import subprocess

    args = {"instances": 1, "seed": 5, "methods": ["afala"]}
    part = afala.sweep_shard(7, 0, 2, out=tmp_path / "py", **args, **kwargs)
    subprocess.run(
        [afala_bin, "sweep", "--figure", "7", "--instances", "1", "--seed", "5", "--methods", "afala",
         "--shard", "0/2", "--out", str(tmp_path / "cli"), *flags],
        check=True,
        capture_output=True,
    )
    cli = tmp_path / "cli" / pathlib.Path(part).name

    def strip_seconds(obj):
        if isinstance(obj, dict):
            return {k: strip_seconds(v) for k, v in obj.items() if "seconds" not in k}
        if isinstance(obj, list):
            return [strip_seconds(v) for v in obj]
        return obj

    assert strip_seconds(json.loads(pathlib.Path(part).read_text())) == strip_seconds(
        json.loads(cli.read_text())
    )
    # The partial records the option (so shards run with and without it
    # cannot be merged).
    spec = json.loads(pathlib.Path(part).read_text())["spec"]
    # A bool joint is recorded as its mode.
    mode = {True: "every", False: "off"}
    want = {k: mode[v] if k == "joint" and isinstance(v, bool) else v for k, v in kwargs.items()}
    assert {k: spec[k] for k in want} == want
    with pytest.raises(ValueError, match="refine"):
        afala.sweep_shard(7, 0, 2, out=tmp_path, refine="later", **args)
    with pytest.raises(ValueError, match="joint 'sometimes'"):
        afala.sweep_shard(7, 0, 2, out=tmp_path, joint="sometimes", **args)
    with pytest.raises(ValueError, match="initial_triangles 0"):
        afala.sweep_shard(7, 0, 2, out=tmp_path, initial_triangles=0, **args)
