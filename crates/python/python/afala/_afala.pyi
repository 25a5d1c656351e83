"""Type stubs of the extension module afala._afala (see the docstrings)."""

from os import PathLike
from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

Triangle = Union[Literal["special", "random"], Tuple[int, int, int]]
Refine = Union[bool, Literal["local", "none", "global"]]
Verdict = Literal["same", "opposite", "ambiguous", "inconsistent"]
# The input form of ``afala localize`` (NetworkSpec): "nodes", "eps" or
# "e_max"/"d_max", "edges" (each {"a", "b", "distance"} with optionally its
# own "eps", "below"/"above" or "interval"), "ranges", "error_model",
# "altitudes" ([{"h", "eps"}, ...]). A dict, or its JSON text.
Network = Union[Dict[str, Any], str]
# ``afala simulate --error-model``: "constant" or "affine:A,B".
ErrorModel = str

class Localization:
    """The result of :func:`localize`."""

    @property
    def estimates(self) -> npt.NDArray[np.float64]:
        """n × 2 estimates in the network frame, NaN rows where unlocalized."""
    @property
    def status(self) -> List[Literal["initial", "localized", "unlocalized"]]: ...
    @property
    def reason(
        self,
    ) -> List[Optional[Literal["too_few_localized_neighbors", "always_ambiguous", "inconsistent"]]]: ...
    @property
    def provenance(self) -> List[Optional[Dict[str, Any]]]:
        """Per node: reference, theorem, verdict, same, opposite, config, step."""
    @property
    def initial(self) -> Tuple[int, int, int]: ...
    @property
    def stats(self) -> Dict[str, int]: ...
    @property
    def localized(self) -> int: ...
    @property
    def fraction(self) -> float: ...
    def to_dict(self) -> Dict[str, Any]:
        """Equal to the parsed JSON of ``afala localize``."""
    def to_json(self) -> str:
        """The JSON ``afala localize`` writes, without the final newline."""

@overload
def localize(
    n: int,
    edges: npt.ArrayLike,
    distances: npt.ArrayLike,
    eps: Optional[float] = None,
    *,
    e_max: Optional[float] = None,
    d_max: Optional[float] = None,
    bounds: Optional[npt.ArrayLike] = None,
    ranges: Optional[npt.ArrayLike] = None,
    triangle: Optional[Triangle] = None,
    seed: int = 0,
    range: Optional[float] = None,
    refine: Optional[Refine] = None,
    joint: Optional[Union[bool, str]] = None,
    patch: bool = True,
    initial_triangles: Optional[int] = None,
    input: Optional[str] = None,
) -> Localization: ...
@overload
def localize(
    n: Network,
    *,
    triangle: Optional[Triangle] = None,
    seed: int = 0,
    range: Optional[float] = None,
    refine: Optional[Refine] = None,
    joint: Optional[Union[bool, str]] = None,
    patch: bool = True,
    initial_triangles: Optional[int] = None,
    input: Optional[str] = None,
) -> Localization: ...
def localize(
    n: Union[int, Network],
    edges: Optional[npt.ArrayLike] = None,
    distances: Optional[npt.ArrayLike] = None,
    eps: Optional[float] = None,
    *,
    e_max: Optional[float] = None,
    d_max: Optional[float] = None,
    bounds: Optional[npt.ArrayLike] = None,
    ranges: Optional[npt.ArrayLike] = None,
    triangle: Optional[Triangle] = None,
    seed: int = 0,
    range: Optional[float] = None,
    refine: Optional[Refine] = None,
    joint: Optional[Union[bool, str]] = None,
    patch: bool = True,
    initial_triangles: Optional[int] = None,
    input: Optional[str] = None,
) -> Localization:
    """Localize a measured network: arrays (edges m × 2 ids, distances m
    floats, eps) or one network dict in the ``afala localize`` input form.

    ``bounds``: each edge's own interval [lo, hi] (m × 2), instead of ±eps.
    ``ranges``: per-node communication ranges (n values), when known.
    ``refine``: "global" (default; True), "local" or "none" (False), as the
    CLI's ``--refine``; ``joint``: "kept" (default), "every" (True) or "off"
    (False), as its ``--joint``; ``patch``: False as its ``--no-patch``
    (theorem 4 off); ``initial_triangles``
    as its ``--initial-triangles`` (at least 1; default 8; 1 is the
    paper's single triangle).
    """

class Tracker:
    """A moving swarm localized epoch after epoch on certified intervals
    carried from the earlier epochs (``afala track``)."""

    def __init__(
        self,
        n: int,
        eps: Optional[float] = None,
        *,
        e_max: Optional[float] = None,
        d_max: Optional[float] = None,
        ranges: Optional[npt.ArrayLike] = None,
        absent: Optional[Literal["out_of_range", "unknown"]] = None,
        triangle: Optional[Triangle] = None,
        seed: int = 0,
        range: Optional[float] = None,
        refine: Optional[Refine] = None,
        joint: Optional[Union[bool, str]] = None,
        patch: bool = True,
        initial_triangles: Optional[int] = None,
        faults: Optional[int] = None,
    ) -> None: ...
    def update(
        self,
        edges: npt.ArrayLike,
        distances: npt.ArrayLike,
        motion: Optional[float] = None,
        *,
        motions: Optional[npt.ArrayLike] = None,
        bounds: Optional[npt.ArrayLike] = None,
        epoch: Optional[int] = None,
    ) -> Localization:
        """One epoch's readings and every node's displacement bound since the
        previous epoch (``motion``, or ``motions`` per node)."""
    @property
    def epochs(self) -> int: ...
    @property
    def nodes(self) -> int: ...
    def interval(self, a: int, b: int) -> Optional[Tuple[float, float]]: ...

def check(
    eps: float,
    op: float,
    oq: float,
    pq: float,
    oi: float,
    pi: float,
    qi: Optional[float] = None,
    range_lower: Optional[float] = None,
    *,
    method: Literal["exact", "grid"] = "exact",
    tolerance: float = 0.0025,
) -> Dict[str, Any]:
    """One side decision: {"verdict", "same", "opposite"} as ``afala check``."""

def check_many(
    eps: npt.ArrayLike,
    op: npt.ArrayLike,
    oq: npt.ArrayLike,
    pq: npt.ArrayLike,
    oi: npt.ArrayLike,
    pi: npt.ArrayLike,
    qi: Optional[npt.ArrayLike] = None,
    range_lower: Optional[npt.ArrayLike] = None,
    *,
    method: Literal["exact", "grid"] = "exact",
    tolerance: float = 0.0025,
) -> Dict[str, npt.NDArray[Any]]:
    """Vectorized :func:`check`: "verdict" (str array), "same"/"opposite" (k × 2)."""

class Simulation:
    """A simulated network and one method's result (see :func:`simulate`)."""

    @property
    def nodes(self) -> int: ...
    @property
    def truth(self) -> npt.NDArray[np.float64]: ...
    @property
    def edges(self) -> npt.NDArray[np.int64]: ...
    @property
    def distances(self) -> npt.NDArray[np.float64]: ...
    @property
    def eps(self) -> float: ...
    @property
    def network(self) -> Dict[str, Any]:
        """What the method was told, in the ``afala localize`` input form."""
    @property
    def ranges(self) -> Optional[npt.NDArray[np.float64]]:
        """Per-node ranges drawn with ``radius_min``, else None."""
    @property
    def heights(self) -> Optional[npt.NDArray[np.float64]]:
        """True heights with ``altitude_spread``, else None."""
    @property
    def altitudes(self) -> Optional[List[Dict[str, float]]]:
        """Told altitudes ``{"h", "eps"}`` with ``altitude_spread``, else None."""
    @property
    def estimates(self) -> npt.NDArray[np.float64]: ...
    @property
    def references(self) -> List[Optional[Tuple[int, int, int]]]: ...
    @property
    def initial(self) -> Tuple[int, int, int]: ...
    @property
    def metrics(self) -> Dict[str, Any]: ...
    @property
    def summary(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]:
        """Equal to the parsed JSON of ``afala simulate``."""
    def to_json(self) -> str: ...

def simulate(
    nodes: int,
    radius: float,
    delta: float,
    *,
    epsilon: Optional[float] = None,
    dmax: float = 0.0,
    triangle: Literal["special", "random"] = "special",
    method: Literal["afala", "afala-grid", "tla", "sela", "robust-quad"] = "afala",
    seed: int = 0,
    side: float = 100.0,
    refine: Optional[Refine] = None,
    initial_triangles: Optional[int] = None,
    crlb_max_nodes: int = 3000,
    radius_min: Optional[float] = None,
    error_model: ErrorModel = "constant",
    nlos_fraction: float = 0.0,
    nlos_bias: float = 0.0,
    altitude_spread: Optional[float] = None,
    altitude_eps: Optional[float] = None,
    joint: Optional[Union[bool, str]] = None,
    patch: bool = True,
) -> Simulation:
    """One random network, as ``afala simulate`` (same seed, same network;
    the keywords are its options, ``--error-model`` "constant" or
    "affine:A,B", ``--nlos-fraction``, ``--radius-min``, ...)."""

def sweep_shard(
    figure: int,
    shard: int,
    count: int,
    *,
    instances: int = 100,
    seed: int = 1,
    methods: Optional[Sequence[str]] = None,
    out: Union[str, PathLike[str]] = ".",
    threads: Optional[int] = None,
    refine: Optional[Refine] = None,
    joint: Optional[Union[bool, str]] = None,
    patch: bool = True,
    initial_triangles: Optional[int] = None,
) -> str:
    """Run shard ``shard`` of ``count`` of a figure; returns the partial file's path."""

def sweep_merge(
    parts: Sequence[Union[str, PathLike[str]]],
    *,
    out: Union[str, PathLike[str]] = ".",
    format: Literal["svg", "png"] = "svg",
) -> str:
    """Merge the partials of all shards into fig{N}.csv and charts; returns the CSV path."""
