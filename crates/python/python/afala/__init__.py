"""afala: anchor-free localization of micro-UAV networks that never flips a node.

Python bindings of the Rust library (certified AFALA, Guo et al., IEEE TMC).
Everything is computed in Rust, with the GIL released; this package only
re-exports the extension module ``afala._afala``.

>>> import afala
>>> sim = afala.simulate(nodes=100, radius=30, delta=0.2, seed=1)
>>> res = afala.localize(sim.nodes, sim.edges, sim.distances, eps=sim.eps)
>>> res.localized > 3
True
"""

from afala._afala import (
    Localization,
    Simulation,
    Tracker,
    __version__,
    check,
    check_many,
    localize,
    simulate,
    sweep_merge,
    sweep_shard,
)

__all__ = [
    "Localization",
    "Simulation",
    "Tracker",
    "__version__",
    "check",
    "check_many",
    "localize",
    "simulate",
    "sweep_merge",
    "sweep_shard",
]
