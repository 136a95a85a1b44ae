"""Convex-Neural RRT*, its baselines and LTA* on 2D occupancy grids, from Python.

The planners of the cnrrt workspace (Rust) by name, on maps prepared once: inflation by the
safety margin, convex corners and LTA*'s structures are built when a ``Map`` is made, and any
number of queries, from any number of threads, plan on it with the GIL released.

Coordinates follow docs/conventions.md: a point is ``(x, y)`` in cells, ``x`` along the
columns and ``y`` along the rows (row 0 at the top); cell ``(row, col)`` is centred at
``(x = col, y = row)``. Arrays are indexed ``[row, col]``.

>>> import cnrrt
>>> m = cnrrt.Map("fixtures/maps/hard/map1.png", margin=2.0)
>>> r = m.plan((82, 26), (206, 116), "lta-star")
>>> r.success, r.path.shape[1]
(True, 2)

Every error the module raises for bad input is a ``CnrrtError`` (a ``ValueError``) carrying the
Rust error's message; arguments of the wrong Python type are ``TypeError``. An unreachable
goal is not an error: it is a ``PlanResult`` with ``success`` false.
"""

import os
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
"""The package's version (the workspace's)."""

PLANNERS: Tuple[str, ...]
"""Every planner's name, in the paper's table order: ``("rrt-star", "informed-rrt-star",
"neural-rrt-star", "neural-informed-rrt-star", "convex-neural-rrt-star", "lta-star")``."""

PROFILES: Tuple[str, ...]
"""The profile names, ``("paper", "practical")``."""

DEFAULT_MARGIN: float
"""The default safety margin ``r_c``, ``2.0`` cells."""

_Path = Union[str, os.PathLike[str]]
_XY = Union[Tuple[float, float], Sequence[float], npt.NDArray[Any]]
"""A point ``(x, y)``: any sequence of two numbers (tuple, list, NumPy array)."""
_Grid = Union[_Path, npt.NDArray[np.bool_], npt.NDArray[np.integer[Any]]]
"""A map or mask: a file path, or a 2-D array of dtype bool or an integer type (rows by
columns, non-zero = set)."""

class CnrrtError(ValueError):
    """Base of the errors cnrrt raises for bad input; a ValueError. The message is the Rust
    error's."""

class MapError(CnrrtError):
    """A map or mask that cannot be read (a file) or used (an array that is not 2-D, empty or
    too large)."""

class PlanError(CnrrtError):
    """A query, margin, option, planner or profile name that the planners reject."""

class ModelError(PlanError):
    """No guidance model was found, or it could not be loaded or run."""

class Map:
    """A map prepared for planning: the raw grid, the planning grid (the raw grid inflated by
    ``margin`` cells), its convex corners and LTA*'s structures, built once. Plan as many
    queries on it as you like, from as many threads as you like: planning releases the GIL.

    ``map`` is a file path (``.png``, ``.pgm``, ``.yaml`` of ROS map_server, Moving AI
    ``.map``; docs/conventions.md) or a 2-D NumPy array, rows by columns, of dtype bool or an
    integer type where true or non-zero means occupied, or another ``Map`` (its raw grid,
    prepared again with this margin). ``margin`` is the safety margin ``r_c`` in cells (a
    finite number >= 0). ``preparation`` is ``"full"`` (the default: LTA*'s corner
    visibility graph and landmark heuristic too, worth it from a few dozen queries on) or
    ``"light"`` (inflation and corners only; LTA* runs its one-shot search, with the same
    answers).

    Raises ``MapError`` for a file that cannot be read or an unusable array, ``PlanError``
    for a bad margin, ``TypeError`` for anything else.
    """

    def __init__(
        self, map: Union[_Grid, "Map"], margin: float = 2.0, *, preparation: str = "full"
    ) -> None: ...
    @property
    def width(self) -> int:
        """Columns of the map."""
    @property
    def height(self) -> int:
        """Rows of the map."""
    @property
    def margin(self) -> float:
        """The safety margin ``r_c`` in cells."""
    @property
    def prepare_time(self) -> float:
        """Seconds the preparation took (inflation, corners, LTA*'s structures)."""
    @property
    def raw(self) -> npt.NDArray[np.bool_]:
        """The map as loaded, ``(height, width)`` bool, ``True`` = occupied (a new array each
        time)."""
    @property
    def planning(self) -> npt.NDArray[np.bool_]:
        """The planning grid: the raw map inflated by the margin, ``(height, width)`` bool,
        ``True`` = occupied. Every planner checks paths against it."""
    @property
    def corners(self) -> npt.NDArray[np.int64]:
        """The convex corners of the planning grid, ``(K, 2)`` int64 ``x, y`` rows (column,
        row: a corner's point is its cell centre), in row-major order."""
    def plan(
        self,
        start: _XY,
        goal: _XY,
        planner: str = "convex-neural-rrt-star",
        seed: int = 0,
        *,
        profile: str = "practical",
        mask: Optional[_Grid] = None,
        model: Optional[Union["Model", _Path]] = None,
        frame: Optional[str] = None,
        iterations: Optional[int] = None,
        step: Optional[float] = None,
        radius: Optional[float] = None,
        shortcut: bool = False,
        neural_alpha: Optional[float] = None,
        alpha_explore: Optional[float] = None,
        alpha_pred: Optional[float] = None,
        rescue_after: Optional[int] = None,
        rescue_region: Optional[str] = None,
    ) -> "PlanResult":
        """Plans from ``start`` to ``goal`` (each ``(x, y)`` in cells, x along the columns, y
        along the rows) with ``planner``, one of ``cnrrt.PLANNERS``, and returns a
        ``PlanResult``. The same seed gives the same path.

        Keyword arguments, as ``cnrrt plan``'s flags: ``profile`` (``"practical"`` or
        ``"paper"``); ``iterations``, ``step``, ``radius``, ``shortcut`` (RRT*'s budget and
        settings over the profile's); ``neural_alpha``, ``alpha_explore``, ``alpha_pred``,
        ``rescue_after``, ``rescue_region`` (``"uniform"`` or ``"path-region"``; the learned
        planners' sampling); ``mask``, the region for a learned planner (an ``(H, W)``
        bool/integer array, non-zero inside, or a PNG/PGM whose light pixels are inside),
        used as given; without it a learned planner runs ``model`` (a ``Model``, a path, or
        ``None`` for the shipped model, found as the command finds it) with ``frame``
        (``"squash"``, ``"native"``, ``"native:N"``, ``"auto"``, ``"detail"``; see ``Model``). The other planners ignore ``mask``,
        ``model`` and ``frame``; LTA* does not use the seed or RRT*'s settings (they are still
        checked).

        An unreachable goal is a result with ``success`` false (under the practical profile at
        once, without sampling or inference). A bad query, option, name or mask size raises ``PlanError``; an unreadable mask ``MapError``; a missing or broken
        model ``ModelError``. The GIL is released while planning.
        """
    def plan_many(
        self,
        queries: Iterable[Tuple[_XY, _XY]],
        planner: str = "convex-neural-rrt-star",
        seed: int = 0,
        *,
        profile: str = "practical",
        mask: Optional[_Grid] = None,
        model: Optional[Union["Model", _Path]] = None,
        frame: Optional[str] = None,
        iterations: Optional[int] = None,
        step: Optional[float] = None,
        radius: Optional[float] = None,
        shortcut: bool = False,
        neural_alpha: Optional[float] = None,
        alpha_explore: Optional[float] = None,
        alpha_pred: Optional[float] = None,
        rescue_after: Optional[int] = None,
        rescue_region: Optional[str] = None,
    ) -> List["PlanResult"]:
        """Plans many queries in one call: ``queries`` is an iterable of ``(start, goal)``
        pairs, and the rest is as for ``plan``, which each query's result equals (every
        query is planned with ``seed``). Returns a list of ``PlanResult`` in the order of
        ``queries``.

        The loop runs in Rust with the GIL released throughout, so it costs no Python work
        per query (the Python analogue of ``cnrrt batch``); ``plan`` from a thread pool is the
        way to use both cores. Every query is checked before any is planned: a bad one
        raises the error ``plan`` would, its message starting with ``query i:``.
        """
    def lta_star(self, start: _XY, goal: _XY) -> "Labels":
        """LTA*'s labels for the query ``start`` -> ``goal``, as ``cnrrt dataset`` writes
        them: a ``Labels`` with the optimal path, its waypoints and the waypoint and path
        masks. Raises ``PlanError`` for a bad query."""
    def encode(
        self, start: _XY, goal: _XY, walk: bool = False, *, octile: bool = False
    ) -> npt.NDArray[np.float32]:
        """The network input for the query, as the dataset and the predictor encode it:
        ``(3, H, W)`` float32 -- 1 where the planning grid is free, 1 where it is occupied, 1
        within 3 cells of the start or the goal. With ``walk=True``, ``(4, H, W)``: channel 3
        is the walk channel (docs/dataset.md), what a four-channel model reads and
        ``walks.npy`` stores as bytes. With ``octile=True``, ``(5, H, W)``: those four and
        channel 4, the octile walk channel (``octile_walks.npy``), what a five-channel model
        reads. Raises ``PlanError`` for a bad query."""
    def __repr__(self) -> str: ...

class Model:
    """The guidance model of the learned planners (an ONNX file, run by tract).

    ``Model()`` finds the shipped model as the ``cnrrt`` command does: ``$CNRRT_MODEL`` when
    set, else ``fixtures/models/guidance.onnx`` under the current directory, next to the
    Python executable and up to four folders above it, or in the checkout the package was
    built from. ``Model(path)`` loads that file. ``frame`` says how a map larger than 224
    cells a side is shown to the model: ``"squash"`` (the default), ``"native"``,
    ``"native:N"``, ``"auto"`` (squash up to 512 a side, native up to 1024 above;
    ``"auto:S"`` squashes up to S), or ``"detail"`` (native up to 1024 where squashing would lose
    detail the query needs: its shortest walks run in a narrow band, as through a maze, or the
    obstacles are thin; squashed otherwise; ``"detail:N:B:T"`` up to N a side, a band of B
    cells, obstacles of T squashed cells).

    A file is loaded once per process; later ``Model`` objects and ``plan`` calls on the same
    file share it. Raises ``ModelError`` when no model is found or it cannot be loaded.
    """

    def __init__(self, path: Optional[_Path] = None, frame: Optional[str] = None) -> None: ...
    @property
    def path(self) -> str:
        """The file the model was loaded from."""
    @property
    def load_time(self) -> float:
        """Seconds it took to load and optimise the model (at its first load in this
        process)."""
    @property
    def frame(self) -> str:
        """How maps larger than 224 cells a side are framed: ``"squash"``, ``"native:N"`` or
        ``"auto:S"`` / ``"auto:S:N"`` or ``"detail"`` / ``"detail:N"`` / ``"detail:N:B:T"``."""
    def __repr__(self) -> str: ...

class PlanResult:
    """One plan's answer (``Map.plan``, ``cnrrt.plan``).

    ``path`` is an ``(N, 2)`` float64 array of ``x, y`` rows (x along the columns, y along
    the rows, docs/conventions.md), from the start to the goal exactly; it is empty (shape
    ``(0, 2)``), and ``length`` and ``smoothness`` are ``inf``, when the planner found no path
    (an unreachable goal is a result, not an error). ``time`` is the query's wall-clock
    seconds in Rust, model inference included; ``inference_time`` is the model's part
    (``None`` without a model).
    """

    @property
    def planner(self) -> str:
        """The planner's name, e.g. ``"convex-neural-rrt-star"``."""
    @property
    def profile(self) -> str:
        """``"paper"`` or ``"practical"``."""
    @property
    def seed(self) -> int:
        """The seed of the random stream (the same seed gives the same path)."""
    @property
    def margin(self) -> float:
        """The safety margin of the map, in cells."""
    @property
    def start(self) -> Tuple[float, float]:
        """The start as ``(x, y)``."""
    @property
    def goal(self) -> Tuple[float, float]:
        """The goal as ``(x, y)``."""
    @property
    def success(self) -> bool:
        """Whether a valid path was found."""
    @property
    def path(self) -> npt.NDArray[np.float64]:
        """The path, ``(N, 2)`` float64, ``x, y`` per row (made on the first read and kept:
        a caller that reads only ``success`` or ``length`` pays for no array)."""
    @property
    def length(self) -> float:
        """The path's length in cells (``inf`` without a path)."""
    @property
    def smoothness(self) -> float:
        """The sum of the heading changes in radians (``inf`` without a path)."""
    @property
    def iterations(self) -> int:
        """RRT* iterations run (LTA*: nodes expanded)."""
    @property
    def time(self) -> float:
        """Seconds the query took in Rust, inference included."""
    @property
    def call_time(self) -> float:
        """Seconds the whole Rust call took: ``time`` plus the query check, the options, the
        model lookup and freeing what the result does not keep (the prediction). What a
        call costs beyond it is Python's: converting arguments and building the result."""
    @property
    def inference_time(self) -> Optional[float]:
        """Seconds of model inference, or ``None`` when no model ran."""
    @property
    def stop_reason(self) -> str:
        """Why the planner stopped: ``"max-iterations"``, ``"cost-plateau"``,
        ``"search-complete"`` (LTA*, and the practical profile's answer to an unreachable
        goal, with 0 iterations), ``"time-limit"``, ``"first-solution"``, ``"callback"``."""
    @property
    def grid_fallback(self) -> bool:
        """LTA*: the corners did not join start and goal and the path follows the grid."""
    @property
    def region(self) -> Optional[npt.NDArray[np.bool_]]:
        """The region the learned planner followed, ``(H, W)`` bool (the predicted or given
        path region for Neural and Neural Informed RRT*, the waypoint region widened by the
        corner radius for Convex-Neural RRT*), or ``None`` for the other planners."""
    def to_dict(self) -> Dict[str, Any]:
        """The fields of ``cnrrt plan --json`` (docs/conventions.md, "The command-line
        contract") but ``map``: ``planner``, ``profile``, ``margin``, ``seed``, ``start``,
        ``goal``, ``success``, ``path`` as a list of ``[x, y]``, ``length`` and
        ``smoothness`` (``None`` without a path), ``time_s``, ``iterations`` and
        ``inference_s``."""
    def __repr__(self) -> str: ...

class Labels:
    """LTA*'s labels for one query, as ``cnrrt dataset`` writes them (docs/dataset.md): the
    exact shortest path on the planning grid, its intermediate waypoints, and the two masks
    (``(H, W)`` uint8, 1 inside) -- discs of radius 6 cells around each waypoint, and every
    cell the path touches widened by 3 cells. Without a path the masks are all 0 and
    ``success`` is ``False``.
    """

    @property
    def success(self) -> bool:
        """Whether start and goal are joined."""
    @property
    def path(self) -> npt.NDArray[np.float64]:
        """The optimal path, ``(N, 2)`` float64 ``x, y`` rows."""
    @property
    def length(self) -> float:
        """Its length in cells (``inf`` without a path)."""
    @property
    def waypoints(self) -> npt.NDArray[np.float64]:
        """The intermediate waypoints (start and goal excluded), ``(K, 2)`` float64."""
    @property
    def waypoint_mask(self) -> npt.NDArray[np.uint8]:
        """The waypoint-region mask, ``(H, W)`` uint8 (Convex-Neural RRT*'s label)."""
    @property
    def path_mask(self) -> npt.NDArray[np.uint8]:
        """The path-region mask, ``(H, W)`` uint8 (Neural and Neural Informed RRT*'s label)."""
    @property
    def grid_fallback(self) -> bool:
        """The path follows the grid because the corners did not join start and goal."""
    @property
    def time(self) -> float:
        """Seconds of the LTA* search in Rust (the masks excluded)."""
    def __repr__(self) -> str: ...

def load_map(path: _Path) -> npt.NDArray[np.bool_]:
    """Reads a map file in any format the library reads (``.png``, ``.pgm``/``.pnm``, ROS
    map_server ``.yaml``, Moving AI ``.map``) and returns its raw occupancy, ``(height,
    width)`` bool, ``True`` = occupied. Raises ``MapError`` naming the file."""

def prepare(
    map: Union[_Grid, Map], margin: float = 2.0, *, preparation: str = "full"
) -> Map:
    """``Map(map, margin, preparation=...)``: the map prepared once for many queries."""

def plan(
    map: _Grid,
    start: _XY,
    goal: _XY,
    planner: str = "convex-neural-rrt-star",
    margin: float = 2.0,
    seed: int = 0,
    *,
    profile: str = "practical",
    mask: Optional[_Grid] = None,
    model: Optional[Union[Model, _Path]] = None,
    frame: Optional[str] = None,
    iterations: Optional[int] = None,
    step: Optional[float] = None,
    radius: Optional[float] = None,
    shortcut: bool = False,
    neural_alpha: Optional[float] = None,
    alpha_explore: Optional[float] = None,
    alpha_pred: Optional[float] = None,
    rescue_after: Optional[int] = None,
    rescue_region: Optional[str] = None,
) -> PlanResult:
    """Plans one query on a map given as a file path or a 2-D array (true or non-zero =
    occupied), prepared with ``margin``: ``Map(map, margin).plan(start, goal, planner, seed,
    **keywords)``, whose documentation lists the keywords. To plan several queries on one
    map, prepare it once with ``Map``; a ``Map`` passed here is a ``TypeError``."""

def lta_star(map: _Grid, start: _XY, goal: _XY, margin: float = 2.0) -> Labels:
    """LTA*'s labels (``Labels``) for one query on a map given as a path or an array,
    prepared with ``margin``: ``Map(map, margin).lta_star(start, goal)``. A ``Map`` passed
    here is a ``TypeError``."""

def encode(
    map: _Grid,
    start: _XY,
    goal: _XY,
    margin: float = 2.0,
    walk: bool = False,
    *,
    octile: bool = False,
) -> npt.NDArray[np.float32]:
    """The dataset's input encoding of one sample, ``(3, H, W)`` float32 (``(4, H, W)`` with
    ``walk=True``, ``(5, H, W)`` with ``octile=True``), on a map given as a path or an array
    prepared with ``margin``: ``Map(map, margin).encode(start, goal, walk, octile=octile)``.
    A ``Map`` passed here is a ``TypeError``."""

def find_model(path: Optional[_Path] = None) -> str:
    """The path of the guidance model the learned planners would use: ``path`` itself when
    given and a file, else the first file of the lookup ``Model()`` describes. Raises
    ``ModelError`` listing every place looked at when there is none."""
