"""Shared fixtures: the `afala` binary the results are compared with."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def afala_bin() -> str:
    """The `afala` command: $AFALA_BIN, else target/{release,debug}/afala of
    this checkout, else built with cargo."""
    env = os.environ.get("AFALA_BIN")
    if env:
        return env
    for profile in ("release", "debug"):
        p = REPO / "target" / profile / "afala"
        if p.exists():
            return str(p)
    subprocess.run(["cargo", "build", "-p", "afala-cli"], cwd=REPO, check=True)
    return str(REPO / "target" / "debug" / "afala")


@pytest.fixture()
def run_cli(afala_bin):
    """Runs `afala ARGS` and returns its stdout (bytes); fails on error."""

    def run(*args: str, stdin: bytes | None = None) -> bytes:
        out = subprocess.run([afala_bin, *args], input=stdin, capture_output=True)
        assert out.returncode == 0, out.stderr.decode()
        return out.stdout

    return run


@pytest.fixture()
def cli_error(afala_bin):
    """Runs `afala ARGS` that must fail with a usage/input error (status 2)
    and returns its message (stderr without the `afala: ` prefix)."""

    def run(*args: str) -> str:
        out = subprocess.run([afala_bin, *args], capture_output=True)
        assert out.returncode == 2, out.stdout.decode()
        return out.stderr.decode().strip().removeprefix("afala: ")

    return run


@pytest.fixture()
def write_network():
    """Writes a network in the `afala localize` input format (Python's float
    repr round-trips, so the CLI reads exactly the arrays' values)."""
    return _write_network


def _write_network(path: pathlib.Path, n: int, edges, distances, eps: float, ranges=None) -> None:
    spec = {
        "nodes": n,
        "eps": eps,
        "edges": [
            {"a": int(a), "b": int(b), "distance": float(d)} for (a, b), d in zip(edges, distances)
        ],
    }
    if ranges is not None:
        spec["ranges"] = [float(r) for r in ranges]
    path.write_text(json.dumps(spec))
