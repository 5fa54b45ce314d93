"""Ask-and-tell samplers over the unit box, whose whole state is plain JSON (never a pickle).

A sampler proposes one generation of candidates in [0, 1]^dim (:meth:`Sampler.ask`), is told their
values (:meth:`Sampler.tell`, lower is better) and hands back its state as JSON-ready data
(:meth:`Sampler.state`), from which :func:`restore` rebuilds it exactly, random generator included: a
resumed run proposes what the uninterrupted one would have. ``SAMPLERS`` maps the config's
``optimize.sampler`` names (``mjxbite.config.SAMPLER_NAMES``) to their classes.
"""

from __future__ import annotations

import importlib.metadata
from typing import Any, Protocol

import numpy as np

from mjxbite.config import BOUNDARY_HANDLINGS
from mjxbite.errors import Error

__all__ = ["SAMPLERS", "CmaesSampler", "Sampler", "SamplerStateError", "restore"]


class SamplerStateError(Error, ValueError):
    """A stored sampler state this mjxbite cannot continue (another sampler or library version)."""


class Sampler(Protocol):
    """One ask-and-tell optimiser over the unit box."""

    name: str

    def ask(self) -> np.ndarray:
        """The next generation's candidates, (n, dim) in [0, 1]."""
        ...

    def tell(self, candidates: np.ndarray, values: np.ndarray) -> None:
        """The values (lower is better) of the candidates :meth:`ask` gave, in its order."""
        ...

    def state(self) -> dict[str, Any]:
        """Everything needed to continue, as JSON-ready data."""
        ...


def _encode(value: Any) -> Any:
    """JSON-ready data; arrays keep dtype, shape and their exact bytes (NaN and all)."""
    if isinstance(value, np.ndarray):
        return {"__ndarray__": value.tobytes().hex(), "dtype": value.dtype.str, "shape": list(value.shape)}
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {k: _encode(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_encode(v) for v in value]
    return value


def _decode(value: Any) -> Any:
    if isinstance(value, dict) and "__ndarray__" in value:
        flat = np.frombuffer(bytes.fromhex(value["__ndarray__"]), dtype=np.dtype(value["dtype"]))
        return flat.reshape(value["shape"]).copy()
    if isinstance(value, dict):
        return {k: _decode(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_decode(v) for v in value]
    return value


class CmaesSampler:
    """CMA-ES (the ``cmaes`` library's ``CMA``) in the unit box, started at its centre.

    ``boundary`` is how it keeps to the box (``config.BOUNDARY_HANDLINGS``). ``"resample"``: the
    library's own bounds, which draw again until a candidate lies inside, so a candidate comes near a
    bound but not onto it. ``"project"``: the search runs unbounded, each candidate is its draw clipped
    to the box, and the sampler is told ``value * (1 + |draw - candidate|^2)`` (a penalty growing with
    the distance outside, as in Hansen's boundary handling, so the mean comes back to the box): every
    draw past a bound is a bite on it, and an optimum on a bound is reached exactly. The penalty is
    relative, for values >= 0 (every objective metric and the infeasible/failed markers are): bites that
    score 0 (e.g. no bone impulse) stay tied wherever they were drawn.

    Its state is the library's own serialisable attributes (``CMA.__getstate__``, plain arrays and
    numbers) plus what that leaves out or rounds: the Mersenne Twister state of its generator, and the
    covariance matrix whole (``__getstate__`` keeps its upper triangle, but the updates leave it
    asymmetric in the last bits, and a resumed run must continue bit for bit).
    """

    name = "cmaes"
    LIBRARY = "cmaes"

    def __init__(
        self, dim: int, *, seed: int, population: int = 0, spread: float = 0.25, boundary: str = "project"
    ) -> None:
        import cmaes

        self.boundary = _checked_boundary(boundary)
        self._drawn: np.ndarray | None = None  # the last ask's draws, before clipping ("project")
        self._cma = cmaes.CMA(
            mean=np.full(dim, 0.5),
            sigma=spread,
            bounds=np.tile([0.0, 1.0], (dim, 1)) if self.boundary == "resample" else None,
            seed=seed,
            population_size=population or None,
        )

    @property
    def population(self) -> int:
        return int(self._cma.population_size)

    def ask(self) -> np.ndarray:
        drawn = np.array([self._cma.ask() for _ in range(self.population)])
        if self.boundary == "resample":
            return drawn
        self._drawn = drawn
        return np.clip(drawn, 0.0, 1.0)

    def tell(self, candidates: np.ndarray, values: np.ndarray) -> None:
        candidates, values = np.asarray(candidates, float), np.asarray(values, float)
        if self.boundary == "project":
            drawn = self._drawn
            if (
                drawn is None
                or drawn.shape != candidates.shape
                or not np.array_equal(np.clip(drawn, 0.0, 1.0), candidates)
            ):
                raise ValueError("tell() takes the candidates of the last ask(), in its order")
            values = values * (1.0 + ((drawn - candidates) ** 2).sum(axis=1))
            candidates, self._drawn = drawn, None
        self._cma.tell([(x, float(v)) for x, v in zip(candidates, values, strict=True)])

    def state(self) -> dict[str, Any]:
        rng = self._cma._rng.get_state()  # the library's generator: a tuple of plain values
        return {
            "sampler": self.name,
            "boundary": self.boundary,
            "library": f"{self.LIBRARY} {importlib.metadata.version(self.LIBRARY)}",
            "attributes": _encode(self._cma.__getstate__()),
            "covariance": _encode(self._cma._C),
            "rng": _encode(list(rng)),
        }

    @classmethod
    def from_state(cls, state: dict[str, Any]) -> CmaesSampler:
        import cmaes

        library = f"{cls.LIBRARY} {importlib.metadata.version(cls.LIBRARY)}"
        if state.get("library") != library:
            raise SamplerStateError(
                f"the stored CMA-ES state is from {state.get('library')}, this is {library}: install that "
                "version to resume (pyproject pins it), or start the run again with --force"
            )
        self = cls.__new__(cls)
        # A state stored before the option existed is the library's resampling.
        self.boundary, self._drawn = _checked_boundary(state.get("boundary", "resample")), None
        self._cma = cmaes.CMA.__new__(cmaes.CMA)
        self._cma.__setstate__(_decode(state["attributes"]))
        self._cma._C = _decode(state["covariance"])
        self._cma._rng.set_state(tuple(_decode(state["rng"])))
        return self


def _checked_boundary(boundary: str) -> str:
    if boundary not in BOUNDARY_HANDLINGS:
        raise SamplerStateError(f"boundary handling {boundary!r}; known: {', '.join(BOUNDARY_HANDLINGS)}")
    return boundary


#: ``optimize.sampler`` name -> class (each has ``from_state``).
SAMPLERS: dict[str, type] = {"cmaes": CmaesSampler}


def restore(state: dict[str, Any]) -> Sampler:
    """The sampler a stored :meth:`Sampler.state` describes."""
    name = state.get("sampler")
    if name not in SAMPLERS:
        raise SamplerStateError(
            f"the stored optimiser state names sampler {name!r}; known: {', '.join(SAMPLERS)}"
        )
    return SAMPLERS[name].from_state(state)
