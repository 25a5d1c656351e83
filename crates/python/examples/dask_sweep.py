"""Farm the shards of one of the paper's sweeps to a Dask cluster.

Each shard is one task: ``afala.sweep_shard`` runs it in Rust (GIL
released) and writes its partial file; the client merges the partials into
the same ``fig{N}.csv`` and charts a single ``afala sweep`` run writes.
Dask does the scheduling; afala only knows shard K of N.

The partial files are written to ``out``, so on a real cluster ``out`` must
be on a file system every worker and the client see (as for a Slurm job
array). On one machine::

    python crates/python/examples/dask_sweep.py --figure 7 --shards 4 --instances 100 --out fig7

or against a running scheduler::

    python crates/python/examples/dask_sweep.py --scheduler tcp://host:8786 --figure 6 --shards 64 --out /shared/fig6
"""

from __future__ import annotations

import argparse
import os
from typing import Optional, Sequence

import afala


def sweep_on_dask(
    client,
    figure: int,
    shards: int,
    *,
    out: str,
    instances: int = 100,
    seed: int = 1,
    methods: Optional[Sequence[str]] = None,
    threads: Optional[int] = None,
    chart_format: str = "svg",
) -> str:
    """Run every shard of ``figure`` on ``client``'s workers, merge, return the CSV path.

    ``threads`` is the number of Rust threads each shard uses (default: all
    cores of its worker); with several Dask workers per machine set it to
    the cores per worker.
    """
    os.makedirs(out, exist_ok=True)
    futures = client.map(
        afala.sweep_shard,
        [figure] * shards,
        range(shards),
        [shards] * shards,
        instances=instances,
        seed=seed,
        methods=list(methods) if methods else None,
        out=out,
        threads=threads,
    )
    parts = client.gather(futures)
    return afala.sweep_merge(parts, out=out, format=chart_format)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--figure", type=int, required=True, choices=[5, 6, 7, 8])
    ap.add_argument("--shards", type=int, required=True)
    ap.add_argument("--instances", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--methods", default=None, help="comma separated (default: all)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--scheduler", default=None, help="address of a running Dask scheduler")
    ap.add_argument("--workers", type=int, default=2, help="local workers when no --scheduler")
    args = ap.parse_args()

    from dask.distributed import Client, LocalCluster

    methods = args.methods.split(",") if args.methods else None
    if args.scheduler:
        client = Client(args.scheduler)
        threads = None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1)
        client = Client(cluster)
        threads = max(1, (os.cpu_count() or 1) // args.workers)
    with client:
        csv = sweep_on_dask(
            client,
            args.figure,
            args.shards,
            out=args.out,
            instances=args.instances,
            seed=args.seed,
            methods=methods,
            threads=threads,
        )
    print(csv)


if __name__ == "__main__":
    main()
