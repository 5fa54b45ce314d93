"""Typed, validated sweep configuration: TOML in (``tomllib``), frozen dataclasses out, errors that name the key.

A sweep config is one small frozen dataclass per section (``HeadConfig``, ``SceneConfig``,
``TimingConfig``, ``GridConfig``, ``RunConfig``) inside a :class:`SweepConfig`. Every field is checked on
construction, whether the value came from a file, from :func:`with_overrides` or from Python, and every
problem is a :class:`ConfigError` of one line that names the file, the key path and what is wrong::

    sweeps/x.toml: unknown key 'scene.timestp_s' (did you mean 'timestep_s'?)

``docs/sweeps.md`` ("Config reference") lists every key. Entry points: :func:`load_config`,
:func:`parse_config`, :func:`default_config`, :func:`config_to_toml` (canonical text, round-trips),
:func:`config_hash`, :func:`with_overrides`, :func:`expand_variants`.

This module imports only the standard library, numpy, :mod:`mjxbite.trajectory`, the tendon defaults of
:mod:`mjxbite.head.skinning`, the mass distributions of :mod:`mjxbite.head.mass` (plus
:mod:`mjxbite.robot`, lazily, to check a robot name against its registry), and none of them imports
MuJoCo, MJX or JAX: configs load and validate without them (``tests/test_cli.py`` checks it).
"""

from __future__ import annotations

import dataclasses
import difflib
import hashlib
import itertools
import math
import re
import tomllib
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from mjxbite.errors import Error
from mjxbite.head.mass import MASS_DISTRIBUTIONS
from mjxbite.head.skinning import TENDON_NORMALISATIONS, TendonMaterial
from mjxbite.schema import PARAMETER_NAMES
from mjxbite.trajectory import TrajectoryTiming, validate_parameters
from mjxbite.types import (
    BiteMode,
    ElasticModel,
    EngineName,
    ExitPivot,
    ForceLimit,
    Integrator,
    SettleMode,
    SkinningRule,
    Solver,
    SpoonKind,
    Tier,
    TimingMode,
    resolve_integrator,
    values,
)

if typing.TYPE_CHECKING:
    from mjxbite.head.tetra import MouthRefinement

__all__ = [
    "AGGREGATES",
    "BOUNDARY_HANDLINGS",
    "CONSTRAINT_METRICS",
    "DEFAULT_GRID",
    "ENGINE_NAMES",
    "GRID_MODES",
    "INTEGRATORS",
    "MATERIAL_CONVENTIONS",
    "OBJECTIVE_METRICS",
    "OPTIMISATION_SECTIONS",
    "OPTIONAL_PARAMETERS",
    "POPULATION_RANGES",
    "SAMPLER_NAMES",
    "SCENE_TIERS",
    "SECTIONS",
    "SOLVERS",
    "ConfigError",
    "GridConfig",
    "HeadConfig",
    "OptimisationConfig",
    "OptimizeConfig",
    "PopulationConfig",
    "RunConfig",
    "SceneConfig",
    "SweepConfig",
    "TimingConfig",
    "Variant",
    "config_hash",
    "results_config_text",
    "same_results_config",
    "config_to_dict",
    "config_to_toml",
    "default_config",
    "effective_material",
    "expand_variants",
    "load_config",
    "load_optimisation_config",
    "optimisation_config_hash",
    "optimisation_config_text",
    "parse_constraint",
    "parse_optimisation_config",
    "parse_config",
    "parse_override",
    "with_overrides",
]


class ConfigError(Error, ValueError):
    """A bad configuration: one line naming the source (file), the key path and the problem.

    ``source`` is the file (or ``"<string>"``, ``"<overrides>"``), ``key`` the dotted key path (``None`` for
    problems of the whole file, e.g. TOML syntax) and ``problem`` the message without the source.
    """

    def __init__(self, problem: str, *, key: str | None = None, source: str | None = None) -> None:
        self.problem = problem
        self.key = key
        self.source = source
        super().__init__(f"{source}: {problem}" if source else problem)

    def with_source(self, source: str) -> ConfigError:
        """The same error attributed to ``source`` (kept if it already has one)."""
        if self.source is not None:
            return self
        return ConfigError(self.problem, key=self.key, source=source)


# --------------------------------------------------------------------------------------------------------
# Registries: the valid names of every choice. Other modules (scene, engines) key their own registries by
# these names; a new engine or tier is a new entry here and there, not an if-chain.

#: The names each choice accepts, from its enum in :mod:`mjxbite.types` (the CLIs and the scene use the
#: same enums).
ENGINE_NAMES: tuple[str, ...] = values(EngineName)
SCENE_TIERS: tuple[str, ...] = values(Tier)
SOLVERS: tuple[str, ...] = values(Solver)
INTEGRATORS: tuple[str, ...] = values(Integrator)


def _mujoco4_material(young: float, poisson: float) -> tuple[float, float]:
    return float(young), float(poisson)


def _mujoco3_material(young: float, poisson: float) -> tuple[float, float]:
    # MuJoCo 3.x built the flex stiffness from mu and 2*lambda of the given pair; MuJoCo 4.x from mu and
    # lambda. The 4.x pair with the same behaviour has mu' = mu and lambda' = 2 lambda.
    mu = young / (2.0 * (1.0 + poisson))
    lam = 2.0 * young * poisson / ((1.0 + poisson) * (1.0 - 2.0 * poisson))
    return mu * (3.0 * lam + 2.0 * mu) / (lam + mu), lam / (2.0 * (lam + mu))


#: Material conventions: name -> converter from a (young, poisson) pair in that convention to MuJoCo 4.x.
MATERIAL_CONVENTIONS: dict[str, Callable[[float, float], tuple[float, float]]] = {
    "mujoco4": _mujoco4_material,
    "mujoco3": _mujoco3_material,
}


def effective_material(young: float, poisson: float, convention: str) -> tuple[float, float]:
    """The MuJoCo 4.x (young, poisson) pair that behaves like ``(young, poisson)`` in ``convention``.

    MuJoCo 3.x used twice the Lame lambda, so a 3.x pair maps to the 4.x pair with the same mu and twice
    the lambda: the paper's (5e4, 0.4) in 3.x is about (5.159e4, 0.4444) in 4.x. "mujoco4" is the identity.
    """
    if convention not in MATERIAL_CONVENTIONS:
        raise ConfigError(
            f"unknown material convention {convention!r}; valid: {', '.join(MATERIAL_CONVENTIONS)}",
            key="head.material_convention",
        )
    if not 0.0 < poisson < 0.5:
        raise ConfigError(f"poisson {poisson:g} is out of range (0, 0.5)", key="head.poisson")
    return MATERIAL_CONVENTIONS[convention](young, poisson)


def _robot_names() -> tuple[str, ...]:
    from mjxbite.robot import ROBOTS  # lazy: only a config that is validated loads the descriptions

    return tuple(sorted(ROBOTS))


# --------------------------------------------------------------------------------------------------------
# Field checks. Each field carries a _Spec in its metadata; __post_init__ of every section runs them.


@dataclass(frozen=True)
class _Spec:
    lo: float | None = None  # lower bound
    hi: float | None = None  # upper bound
    lo_open: bool = False  # lower bound excluded
    hi_open: bool = False
    choices: tuple[str, ...] | Callable[[], tuple[str, ...]] | None = None
    nonempty: bool = False


def _f(default: Any, **spec: Any) -> Any:
    return field(default=default, metadata={"spec": _Spec(**spec)})


def _show(value: Any) -> str:
    """A value as it would be written in TOML (strings in double quotes, floats shortest)."""
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:g}" if math.isfinite(value) and value == float(f"{value:g}") else repr(value)
    if isinstance(value, tuple):
        return "(" + ", ".join(_show(v) for v in value) + ")"
    if isinstance(value, list):
        return "[" + ", ".join(_show(v) for v in value) + "]"
    return repr(value)


_TYPE_NAMES = {int: "int", float: "float", str: "str", bool: "bool", dict: "table", list: "array"}


def _type_name(value: Any) -> str:
    for t, n in _TYPE_NAMES.items():
        if type(value) is t:
            return n
    if isinstance(value, tuple):
        return "array"
    return type(value).__name__


def _wrong_type(key: str, expected: str, value: Any) -> ConfigError:
    return ConfigError(
        f"wrong type for '{key}': expected {expected}, got {_type_name(value)} ({_show(value)})", key=key
    )


def _interval(spec: _Spec) -> str:
    lo = "-inf" if spec.lo is None else f"{spec.lo:g}"
    hi = "inf" if spec.hi is None else f"{spec.hi:g}"
    left = "(" if spec.lo is None or spec.lo_open else "["
    right = ")" if spec.hi is None or spec.hi_open else "]"
    return f"{left}{lo}, {hi}{right}"


def _check_range(key: str, value: float, spec: _Spec) -> None:
    if not math.isfinite(value):
        raise ConfigError(f"'{key}' value {_show(value)} is not finite", key=key)
    bad_lo = spec.lo is not None and (value <= spec.lo if spec.lo_open else value < spec.lo)
    bad_hi = spec.hi is not None and (value >= spec.hi if spec.hi_open else value > spec.hi)
    if bad_lo or bad_hi:
        raise ConfigError(f"'{key}' value {_show(value)} is out of range {_interval(spec)}", key=key)


def _suggest(word: str, options: typing.Iterable[str]) -> str:
    options = list(options)
    lowered = {o.lower(): o for o in options}
    match = difflib.get_close_matches(word.lower(), list(lowered), n=1, cutoff=0.6)
    return f" (did you mean '{lowered[match[0]]}'?)" if match else ""


def _is_int(value: Any) -> bool:
    return isinstance(value, int | np.integer) and not isinstance(value, bool | np.bool_)


def _is_number(value: Any) -> bool:
    return _is_int(value) or isinstance(value, float | np.floating)


def _as_float(key: str, value: Any) -> float:
    try:
        return float(value)
    except OverflowError:
        raise ConfigError(f"'{key}' value {value} is too large for a float", key=key) from None


def _check_value(key: str, value: Any, typ: Any, spec: _Spec) -> Any:
    """Check one scalar field and return it normalised (an int given for a float becomes a float)."""
    if typ is bool:
        if not isinstance(value, bool | np.bool_):
            raise _wrong_type(key, "bool", value)
        return bool(value)
    if typ is int:
        if not _is_int(value):
            raise _wrong_type(key, "int", value)
        value = int(value)
        _check_range(key, value, spec)
        return value
    if typ is float:
        if not _is_number(value):
            raise _wrong_type(key, "float", value)
        value = _as_float(key, value)
        _check_range(key, value, spec)
        return value
    if typ is str:
        if type(value) is not str:
            raise _wrong_type(key, "str", value)
        if spec.nonempty and not value.strip():
            raise ConfigError(f"'{key}' must not be empty", key=key)
        if spec.choices is not None:
            choices = spec.choices() if callable(spec.choices) else spec.choices
            if value not in choices:
                valid = ", ".join(_show(c) for c in choices)
                raise ConfigError(
                    f"'{key}' must be one of {valid}; got {_show(value)}{_suggest(value, choices)}", key=key
                )
        return value
    raise TypeError(f"no check for type {typ!r} of {key}")  # pragma: no cover - programming error


def _validate_fields(obj: Any, section: str) -> None:
    hints = typing.get_type_hints(type(obj))
    for f in fields(obj):
        spec = f.metadata.get("spec")
        if spec is None:
            continue
        value = _check_value(f"{section}.{f.name}", getattr(obj, f.name), hints[f.name], spec)
        object.__setattr__(obj, f.name, value)


# --------------------------------------------------------------------------------------------------------
# Sections.


@dataclass(frozen=True)
class HeadConfig:
    """The soft head: which mesh, how fine, its material and the skin-to-skull tendons (paper II-A, II-C).

    ``young_pa`` / ``poisson`` are read in ``material_convention``; :meth:`effective_material` gives the
    MuJoCo 4.x pair to put in the flexcomp. The defaults are the paper's numbers, which were MuJoCo 3.x
    numbers, hence ``"mujoco3"``. Tendon defaults are the head builder's (``TendonMaterial``).
    """

    source: str = _f("default", nonempty=True)  # "default" = procedural head, else a built head folder
    #: Tet-mesh vertices, surface and interior, after simplification (paper: 342).
    vertices: int = _f(342, lo=50, hi=100_000)
    young_pa: float = _f(5e4, lo=0.0, lo_open=True)
    poisson: float = _f(0.4, lo=0.0, hi=0.5, lo_open=True, hi_open=True)
    mass_kg: float = _f(5.0, lo=0.0, lo_open=True)  # total head mass (paper: 5 kg)
    #: How mass_kg is shared among the vertices: "built" keeps the head folder's own choice (the shipped
    #: head's is "even", the paper's), or "even" / "volume" (mjxbite.head.mass) override it.
    mass_distribution: str = _f("built", choices=("built", *MASS_DISTRIBUTIONS))
    material_convention: str = _f("mujoco3", choices=tuple(MATERIAL_CONVENTIONS))
    tendon_stiffness: float = _f(TendonMaterial.stiffness_n_per_m, lo=0.0)  # N/m per skin-skull tendon
    tendon_damping: float = _f(TendonMaterial.damping_ns_per_m, lo=0.0)  # N s/m per tendon
    tendon_max_stretch_m: float = _f(TendonMaterial.max_stretch_m, lo=0.0, lo_open=True)  # before the limit
    #: "per_bone_total" (default): tendon_stiffness/damping hold at the shipped head's tendon density and
    #: each bone's total is kept on any mesh; "per_tendon": every tendon gets them (the total grows).
    tendon_normalisation: str = _f(TendonMaterial.normalisation, choices=TENDON_NORMALISATIONS)
    #: A graded procedural head (source "default"): the surface within ``mouth_radius_mm`` of the mouth
    #: decimated as a surface of this many vertices would be, the rest to ``vertices`` (0: uniform, as
    #: shipped). docs/convergence.md's force-study recipe: vertices 1600, mouth_vertices 3000, radius 75.
    mouth_vertices: int = _f(0, lo=0, hi=100_000)
    mouth_radius_mm: float = _f(75.0, lo=0.0, lo_open=True)
    #: Bisect the elements within 30 mm of the lip centre until no edge there is longer (mm; 0: as built).
    #: For the procedural head and a head folder alike (``mjxbite.head.refine``; docs/convergence.md: 7).
    lip_max_edge_mm: float = _f(0.0, lo=0.0)
    #: The lip refinement also reaches along the mouth's axis this far behind the lip centre (mm; 0: the
    #: lips only): the cavity, where tilted bites press (docs/convergence.md, "The cavity": 90).
    refine_depth_mm: float = _f(0.0, lo=0.0, hi=200.0)
    #: The longest edge left in the cavity, behind the lips (mm; 0: ``lip_max_edge_mm``): a cavity coarser
    #: than the lips costs less (docs/convergence.md, "The cavity": 9 mm is within 4% of 7 mm).
    cavity_max_edge_mm: float = _f(0.0, lo=0.0)
    #: The tissue's element energy: "built" keeps the head's own (the shipped head's is StVK, new builds'
    #: Stable Neo-Hookean), "stvk" or "stable_neo_hookean" set it on any head (same mesh): compare heads
    #: on one energy, which moves the forces up to 3x on a refined head (docs/convergence.md).
    elastic_model: str = _f("built", choices=("built", *values(ElasticModel)))
    #: How the tissue is tied to the bones: "built" keeps the head's own ties (the shipped head's are the
    #: paper's contacts rule), "contacts" or "footprint" tie any head again by that rule, same mesh
    #: (``mjxbite.head.reskin``; footprint: the same stiffness per bone area on every build).
    skinning: str = _f("built", choices=("built", *values(SkinningRule)))

    def __post_init__(self) -> None:
        _validate_fields(self, "head")
        if 0 < self.mouth_vertices < 50:
            raise ConfigError(
                f"'head.mouth_vertices' {self.mouth_vertices} is below 50 (0: a uniform head)",
                key="head.mouth_vertices",
            )
        if self.mouth_vertices and self.source != "default":
            raise ConfigError(
                "'head.mouth_vertices' grades the procedural head (source \"default\"), but head.source is "
                f"{self.source!r}, a built folder: set mouth_vertices = 0, or build the folder graded "
                "(python -m mjxbite.head build --mouth-vertices N)",
                key="head.mouth_vertices",
            )

        if self.refine_depth_mm and not self.lip_max_edge_mm:
            raise ConfigError(
                f"'head.refine_depth_mm' {_show(self.refine_depth_mm)} extends the lip refinement into the "
                "cavity, but head.lip_max_edge_mm is 0 (no refinement): set lip_max_edge_mm (7: "
                "docs/convergence.md) or refine_depth_mm = 0",
                key="head.refine_depth_mm",
            )

        if self.cavity_max_edge_mm and not self.refine_depth_mm:
            raise ConfigError(
                f"'head.cavity_max_edge_mm' {_show(self.cavity_max_edge_mm)} sizes the cavity's refinement, but "
                "head.refine_depth_mm is 0 (the lips only): set refine_depth_mm (90: docs/convergence.md) or "
                "cavity_max_edge_mm = 0",
                key="head.cavity_max_edge_mm",
            )

    def refinements(self, shipped: bool) -> tuple[tuple[float, float], ...]:
        """The refinements to make, in order, as (max_edge_m, depth_m): the lips (with the cavity where
        both share one edge length), then the cavity at its own. ``shipped``: the head is a committed
        folder, whose lips are refined already."""
        lips_mm, depth_mm = self.lip_max_edge_mm, self.refine_depth_mm
        cavity_mm = self.cavity_max_edge_mm or lips_mm
        steps = []
        if lips_mm and not shipped:
            steps.append((lips_mm, depth_mm if cavity_mm == lips_mm else 0.0))
        if depth_mm and (shipped or cavity_mm != lips_mm):
            steps.append((cavity_mm, depth_mm))
        return tuple((edge_mm / 1000.0, reach_mm / 1000.0) for edge_mm, reach_mm in steps)

    def effective_material(self) -> tuple[float, float]:
        """(young_pa, poisson) for MuJoCo 4.x."""
        return effective_material(self.young_pa, self.poisson, self.material_convention)

    def mouth_refinement(self) -> MouthRefinement | None:
        """The graded mesh's ``mjxbite.head.tetra.MouthRefinement`` that procedural builds get, or None."""
        if not self.mouth_vertices:
            return None
        from mjxbite.head.tetra import MouthRefinement

        return MouthRefinement(self.mouth_vertices, self.mouth_radius_mm / 1000.0)


@dataclass(frozen=True)
class SceneConfig:
    """Scene tier, robot and MuJoCo options shared by every world of the sweep."""

    tier: str = _f("mocap", choices=SCENE_TIERS)
    robot: str = _f("xarm6", choices=_robot_names)  # a name in mjxbite.robot.ROBOTS (used by tier "arm")
    timestep_s: float = _f(1e-3, lo=0.0, hi=0.01, lo_open=True)
    solver: str = _f("CG", choices=SOLVERS)  # Newton gave NaN with elastic flex on MuJoCo Warp 4.0.0
    iterations: int = _f(50, lo=1)
    tolerance: float = _f(1e-8, lo=0.0, hi=1.0, hi_open=True)
    integrator: str = _f("auto", choices=INTEGRATORS)
    gravity: bool = _f(True)
    #: Which spoon (mjxbite.spoon, docs/spoon.md): "box" (default, the original box bowl) or "soup".
    spoon: str = _f("box", choices=values(SpoonKind))
    #: The spoon-tissue contact's time constant (solref[0], damping ratio 1; soft tiers): MuJoCo's default
    #: 0.02 s. At 0.01 s both engines' soft force rose alike, by 7-8% (docs/equivalence.md).
    tissue_contact_timeconst_s: float = _f(0.02, lo=0.0, hi=1.0, lo_open=True)
    #: Its impedance over 1 mm of penetration (MuJoCo's solimp dmin, dmax; default MuJoCo's 0.9, 0.95): a
    #: contact row leaves (1 - d) / d of its force to regularisation, which makes the force depend on how
    #: many rows a collider makes for one touch; nearer 1, the engines agree (docs/equivalence.md).
    tissue_contact_dmin: float = _f(0.9, lo=0.0, hi=1.0, lo_open=True, hi_open=True)
    tissue_contact_dmax: float = _f(0.95, lo=0.0, hi=1.0, lo_open=True, hi_open=True)

    def __post_init__(self) -> None:
        _validate_fields(self, "scene")
        if self.tissue_contact_timeconst_s < 2 * self.timestep_s:
            raise ConfigError(
                f"'scene.tissue_contact_timeconst_s' {self.tissue_contact_timeconst_s:g} s is under twice "
                f"the timestep ({2 * self.timestep_s:g} s), where MuJoCo would silently use 2 x timestep: "
                "raise it or lower scene.timestep_s",
                key="scene.tissue_contact_timeconst_s",
            )
        if self.tissue_contact_dmin > self.tissue_contact_dmax:
            raise ConfigError(
                f"'scene.tissue_contact_dmin' {self.tissue_contact_dmin:g} exceeds 'scene.tissue_contact_dmax' "
                f"{self.tissue_contact_dmax:g}: the impedance rises with penetration, from dmin to dmax",
                key="scene.tissue_contact_dmin",
            )
        tissue = ("tissue_contact_timeconst_s", "tissue_contact_dmin", "tissue_contact_dmax")
        changed = [k for k in tissue if getattr(self, k) != getattr(SceneConfig, k)]
        if self.tier == Tier.RIGID and changed:
            raise ConfigError(
                f"'scene.{changed[0]}' applies to the soft head (tiers mocap and arm); the rigid tier's tissue "
                "geoms have their own contact softness standing in for the tissue: remove the key",
                key=f"scene.{changed[0]}",
            )
        try:
            resolve_integrator(self.integrator, soft_head=self.tier != Tier.RIGID)
        except ValueError as exc:
            raise ConfigError(f"'scene.integrator' {exc}", key="scene.integrator") from None


def _timing_post_init(self: Any) -> None:
    _validate_fields(self, "timing")
    try:
        self.to_timing()
    except ValueError as exc:  # TrajectoryTiming owns the rules; name the key it complains about
        msg = str(exc)
        m = re.search(r"TrajectoryTiming\.(\w+)", msg)
        key = f"timing.{m.group(1)}" if m else "timing"
        raise ConfigError(
            f"invalid '{key}': {msg.replace('TrajectoryTiming.', 'timing.')}", key=key
        ) from None


def _to_timing(self: Any) -> TrajectoryTiming:
    """The :class:`mjxbite.trajectory.TrajectoryTiming` these values describe."""
    return TrajectoryTiming(**{f.name: getattr(self, f.name) for f in fields(self)})


#: Checks of [timing] keys beyond TrajectoryTiming's own (which the config runs too).
_TIMING_SPECS = {
    "mode": _Spec(choices=values(TimingMode)),
    "exit_pivot": _Spec(choices=values(ExitPivot)),
    "bite_mode": _Spec(choices=values(BiteMode)),
    "force_limit": _Spec(choices=values(ForceLimit)),
    "settle": _Spec(choices=values(SettleMode)),
}


def _make_timing_config() -> type:
    hints = typing.get_type_hints(TrajectoryTiming)
    specs = [
        (
            f.name,
            hints[f.name],
            field(default=f.default, metadata={"spec": _TIMING_SPECS.get(f.name, _Spec())}),
        )
        for f in fields(TrajectoryTiming)
    ]
    cls = dataclasses.make_dataclass(
        "TimingConfig",
        specs,
        frozen=True,
        namespace={"__post_init__": _timing_post_init, "to_timing": _to_timing},
    )
    cls.__module__ = __name__
    cls.__doc__ = (
        "Timing mode, speeds, durations and holds of the planned trajectories: the fields of "
        "mjxbite.trajectory.TrajectoryTiming, "
        "generated from it (same names, defaults and rules). ``to_timing()`` returns the TrajectoryTiming."
    )
    return cls


#: The ``[timing]`` section, generated from :class:`TrajectoryTiming` (its fields, defaults and checks).
TimingConfig = _make_timing_config()

#: Per-parameter bounds of grid values: angles in the open (0, 180) deg of the planner; depths >= 0 and
#: <= 300 mm (past any mouth: catches unit slips; the head's own cavity limit is the planner's check).
_PARAM_SPECS: dict[str, _Spec] = {
    "entry_angle_deg": _Spec(lo=0.0, hi=180.0, lo_open=True, hi_open=True),
    "insertion_depth_mm": _Spec(lo=0.0, hi=300.0),
    "exit_angle_deg": _Spec(lo=0.0, hi=180.0, lo_open=True, hi_open=True),
    "exit_depth_mm": _Spec(lo=0.0, hi=300.0),
}
GRID_MODES: tuple[str, ...] = ("product", "zip")
_MAX_AXIS_VALUES = 10_000
_RANGE_KEYS = ("start", "stop", "step")


#: The most points one sweep takes (the paper's grid is 600): beyond this a sweep is hours of GPU time
#: per setting and its results file tens of GB; several sweeps keep each one resumable and readable.
MAX_GRID_POINTS = 100_000


@dataclass(frozen=True)
class GridConfig:
    """The bite parameters to simulate.

    Axes (one per ``schema.PARAMETER_NAMES``) are tuples of values or ``None``; ``mode`` "product" takes
    their full factorial product (first axis slowest), "zip" pairs equal-length axes element-wise.
    ``explicit_points`` (TOML ``[[grid.points]]``) are (alpha, d, beta, e) rows appended after the axes'
    points. Either all four axes
    are given or none; at least one point overall; no point twice.
    """

    mode: str = _f("product", choices=GRID_MODES)
    entry_angle_deg: tuple[float, ...] | None = None
    insertion_depth_mm: tuple[float, ...] | None = None
    exit_angle_deg: tuple[float, ...] | None = None
    exit_depth_mm: tuple[float, ...] | None = None
    explicit_points: tuple[tuple[float, float, float, float], ...] = ()  # TOML: [[grid.points]]

    def __post_init__(self) -> None:
        _validate_fields(self, "grid")
        axes = {}
        for name in PARAMETER_NAMES:
            raw = getattr(self, name)
            if raw is not None:
                axes[name] = _axis_values(f"grid.{name}", raw)
                object.__setattr__(self, name, axes[name])
        pts = _points_values("grid.points", self.explicit_points)
        object.__setattr__(self, "explicit_points", pts)
        if not axes and not pts:
            raise ConfigError("grid is empty", key="grid")
        if axes:
            missing = [n for n in PARAMETER_NAMES if n not in axes]
            if missing:
                raise ConfigError(
                    f"'grid.{missing[0]}' is missing: give all four axes ({', '.join(PARAMETER_NAMES)}) "
                    "or use [[grid.points]] only",
                    key=f"grid.{missing[0]}",
                )
            empty = [n for n in PARAMETER_NAMES if not axes[n]]
            if empty:
                raise ConfigError(f"grid is empty: 'grid.{empty[0]}' has no values", key=f"grid.{empty[0]}")
            if self.mode == "zip":
                lengths = {n: len(v) for n, v in axes.items()}
                if len(set(lengths.values())) > 1:
                    shown = ", ".join(f"{n}={k}" for n, k in lengths.items())
                    raise ConfigError(
                        f"'grid.mode' \"zip\" needs axes of equal length; got {shown}", key="grid"
                    )
        count = len(pts)
        if axes:
            sizes = [len(axes[n]) for n in PARAMETER_NAMES]
            count += math.prod(sizes) if self.mode == "product" else sizes[0]
        if count > MAX_GRID_POINTS:
            raise ConfigError(
                f"grid has {count:,} points, more than {MAX_GRID_POINTS:,}: split it into several sweeps "
                "(one per entry angle, say) or coarsen its steps",
                key="grid",
            )
        arr = self.points()
        try:
            validate_parameters(arr)
        except ValueError as exc:
            msg = str(exc)
            m = re.match(r"params\[(\d+)\]: ", msg)
            row = arr[int(m.group(1))] if m else arr[0]
            raise ConfigError(
                f"invalid grid point {_show(tuple(float(v) for v in row))}: {msg[m.end() if m else 0 :]}",
                key="grid",
            ) from None
        _, first, counts = np.unique(arr, axis=0, return_index=True, return_counts=True)
        if (counts > 1).any():
            row = arr[first[counts > 1].min()]
            raise ConfigError(f"grid lists the point {_show(tuple(float(v) for v in row))} twice", key="grid")

    def points(self) -> np.ndarray:
        """Every point of the grid, (N, 4) float64 in ``schema.PARAMETER_NAMES`` order."""
        rows: list[tuple[float, ...]] = []
        if self.entry_angle_deg is not None:
            axes = [getattr(self, n) for n in PARAMETER_NAMES]
            rows.extend(itertools.product(*axes) if self.mode == "product" else zip(*axes, strict=True))
        rows.extend(self.explicit_points)
        return np.array(rows, dtype=np.float64).reshape(-1, len(PARAMETER_NAMES))

    @property
    def n_points(self) -> int:
        return int(self.points().shape[0])


def _axis_values(key: str, raw: Any) -> tuple[float, ...]:
    """An axis given as a list of numbers or a {start, stop, step} table (stop included)."""
    spec = _PARAM_SPECS[key.split(".")[-1]]
    if isinstance(raw, Mapping):
        unknown = [k for k in raw if k not in _RANGE_KEYS]
        if unknown:
            raise ConfigError(
                f"unknown key '{key}.{unknown[0]}'{_suggest(unknown[0], _RANGE_KEYS)}; a range is "
                "{start, stop, step}",
                key=f"{key}.{unknown[0]}",
            )
        for k in _RANGE_KEYS:
            if k not in raw:
                raise ConfigError(
                    f"'{key}' range is missing '{k}' (a range is {{start, stop, step}})", key=key
                )
        start, stop, step = (_check_value(f"{key}.{k}", raw[k], float, _Spec()) for k in _RANGE_KEYS)
        if step <= 0:
            raise ConfigError(f"'{key}.step' value {_show(step)} must be > 0", key=f"{key}.step")
        if stop < start:
            raise ConfigError(
                f"'{key}' range stop {_show(stop)} is below start {_show(start)}", key=f"{key}.stop"
            )
        n = math.floor((stop - start) / step + 1e-9) + 1
        if n > _MAX_AXIS_VALUES:
            raise ConfigError(f"'{key}' range has {n} values; the limit is {_MAX_AXIS_VALUES}", key=key)
        values = [round(start + i * step, 9) for i in range(n)]
    elif isinstance(raw, list | tuple) or (isinstance(raw, np.ndarray) and raw.ndim == 1):
        values = list(raw)
        for v in values:
            if not _is_number(v):
                raise _wrong_type(key, "array of numbers", v)
    else:
        raise _wrong_type(key, "array of numbers or {start, stop, step} table", raw)
    out = []
    for v in values:
        v = _as_float(key, v)
        if not math.isfinite(v) or not _in_range(v, spec):
            raise ConfigError(f"'{key}' value {_show(v)} is out of range {_interval(spec)}", key=key)
        out.append(v)
    if len(set(out)) != len(out):
        dup = next(v for v in out if out.count(v) > 1)
        raise ConfigError(f"'{key}' lists {_show(dup)} twice", key=key)
    return tuple(out)


def _in_range(v: float, spec: _Spec) -> bool:
    try:
        _check_range("", v, spec)
    except ConfigError:
        return False
    return True


def _points_values(key: str, raw: Any) -> tuple[tuple[float, float, float, float], ...]:
    """Explicit points: tables with the four parameter names (TOML) or 4-sequences (Python)."""
    if isinstance(raw, np.ndarray) and raw.ndim == 2:
        raw = raw.tolist()
    if not isinstance(raw, list | tuple):
        raise _wrong_type(key, "array of tables", raw)
    out = []
    for i, p in enumerate(raw):
        k = f"{key}[{i}]"
        if isinstance(p, Mapping):
            unknown = [n for n in p if n not in PARAMETER_NAMES]
            if unknown:
                raise ConfigError(
                    f"unknown key '{k}.{unknown[0]}'{_suggest(unknown[0], PARAMETER_NAMES)}",
                    key=f"{k}.{unknown[0]}",
                )
            missing = [n for n in PARAMETER_NAMES if n not in p]
            if missing:
                raise ConfigError(f"'{k}' is missing '{missing[0]}'", key=f"{k}.{missing[0]}")
            values = [p[n] for n in PARAMETER_NAMES]
        elif isinstance(p, list | tuple) and len(p) == len(PARAMETER_NAMES):
            values = list(p)
        else:
            raise _wrong_type(k, f"table with {', '.join(PARAMETER_NAMES)}", p)
        row = []
        for name, v in zip(PARAMETER_NAMES, values, strict=True):
            kk = f"{k}.{name}"
            if not _is_number(v):
                raise _wrong_type(kk, "float", v)
            v = _as_float(kk, v)
            if not math.isfinite(v) or not _in_range(v, _PARAM_SPECS[name]):
                raise ConfigError(
                    f"'{kk}' value {_show(v)} is out of range {_interval(_PARAM_SPECS[name])}", key=kk
                )
            row.append(v)
        out.append(tuple(row))
    return tuple(out)


@dataclass(frozen=True)
class RunConfig:
    """How the sweep runs: engine, batching, CPU threads, seed."""

    engine: str = _f("auto", choices=ENGINE_NAMES)
    batch_size: int = _f(0, lo=0)  # trajectories per batch; 0 = all at once
    workers: int = _f(0, lo=0)  # CPU-engine threads; 0 = all cores
    seed: int = _f(0, lo=0)
    #: MuJoCo Warp worlds per batch; 0 = one per trajectory. Fewer worlds retire and refill: a world
    #: whose trajectory is done takes the next one, so no DONE padding is stepped (docs/performance.md).
    warp_worlds: int = _f(0, lo=0)

    def __post_init__(self) -> None:
        _validate_fields(self, "run")


#: Section name -> dataclass. The TOML tables, the dict form and the override keys all follow this.
SECTIONS: dict[str, type] = {
    "head": HeadConfig,
    "scene": SceneConfig,
    "timing": TimingConfig,
    "grid": GridConfig,
    "run": RunConfig,
}
#: Python field names whose TOML key differs.
_TOML_KEY = {("grid", "explicit_points"): "points"}
_NAME_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")


def _toml_keys(section: str) -> dict[str, str]:
    """TOML key -> field name for a section."""
    return {_TOML_KEY.get((section, f.name), f.name): f.name for f in fields(SECTIONS[section])}


def _check_name(key: str, value: Any) -> str:
    if type(value) is not str:
        raise _wrong_type(key, "str", value)
    if not _NAME_RE.fullmatch(value):
        raise ConfigError(
            f"'{key}' {_show(value)} must be letters, digits, '_', '-' or '.' (it names output files)",
            key=key,
        )
    return value


@dataclass(frozen=True)
class Variant:
    """A named set of dotted overrides (``"head.young_pa" = 5e5``) applied on top of the base config."""

    name: str
    description: str = ""
    overrides: tuple[tuple[str, Any], ...] = ()

    def __post_init__(self) -> None:
        _check_name("variants.name", self.name)
        if type(self.description) is not str:
            raise _wrong_type("variants.description", "str", self.description)
        if not self.overrides:
            raise ConfigError(f"variant {_show(self.name)} overrides nothing", key="variants")
        object.__setattr__(self, "overrides", tuple((str(k), v) for k, v in self.overrides))


#: The grid that ``default_config()`` and a file without ``[grid]`` use: alpha 80/90/100 x d 60/70/80 at
#: the paper's optimal exit (beta 90, e 10), 9 trajectories around the paper's optimum (90, 70, 90, 10).
DEFAULT_GRID = GridConfig(
    entry_angle_deg=(80.0, 90.0, 100.0),
    insertion_depth_mm=(60.0, 70.0, 80.0),
    exit_angle_deg=(90.0,),
    exit_depth_mm=(10.0,),
)


@dataclass(frozen=True)
class SweepConfig:
    """One sweep: a head, a scene, a timing, a grid of bite parameters and how to run it.

    ``variants`` are named override sets; :func:`expand_variants` turns the config into one config per
    variant (the base first). Every field is validated on construction.
    """

    name: str = "default"
    description: str = ""
    head: HeadConfig = field(default_factory=HeadConfig)
    scene: SceneConfig = field(default_factory=SceneConfig)
    timing: TimingConfig = field(default_factory=TimingConfig)  # type: ignore[valid-type]
    grid: GridConfig = DEFAULT_GRID
    run: RunConfig = field(default_factory=RunConfig)
    variants: tuple[Variant, ...] = ()

    def __post_init__(self) -> None:
        _check_name("name", self.name)
        if type(self.description) is not str:
            raise _wrong_type("description", "str", self.description)
        for sec, cls in SECTIONS.items():
            if not isinstance(getattr(self, sec), cls):
                raise _wrong_type(sec, cls.__name__, getattr(self, sec))
        variants = tuple(self.variants)
        object.__setattr__(self, "variants", variants)
        seen: set[str] = set()
        for i, v in enumerate(variants):
            if not isinstance(v, Variant):
                raise _wrong_type(f"variants[{i}]", "Variant", v)
            if v.name in seen:
                raise ConfigError(
                    f"'variants[{i}].name' {_show(v.name)} is used twice", key=f"variants[{i}].name"
                )
            seen.add(v.name)
        if variants:  # each variant must give a valid config; store its values normalised
            base = dataclasses.replace(self, variants=())
            object.__setattr__(
                self, "variants", tuple(_normalise_variant(base, i, v) for i, v in enumerate(variants))
            )

    def points(self) -> np.ndarray:
        """The grid's (N, 4) points, ``schema.PARAMETER_NAMES`` order."""
        return self.grid.points()


def _normalise_variant(base: SweepConfig, index: int, variant: Variant) -> Variant:
    label = f"variants[{index}] {_show(variant.name)}"
    raw = config_to_dict(base)
    try:
        for key, value in variant.overrides:
            _split_override_key(key, sections_only=True)
            _set_override(raw, key, value)
        derived = _from_dict(raw, default_name=base.name)
    except ConfigError as exc:
        raise ConfigError(f"{label}: {exc.problem}", key=exc.key, source=exc.source) from None
    out = []
    for key, _ in variant.overrides:
        section, toml_key = key.split(".")
        value = getattr(getattr(derived, section), _toml_keys(section)[toml_key])
        out.append((key, value))
    return dataclasses.replace(variant, overrides=tuple(out))


def _split_override_key(key: str, sections_only: bool = False) -> tuple[str, str | None]:
    parts = key.split(".")
    if len(parts) == 1 and not sections_only and key in ("name", "description"):
        return key, None
    top = ("name", "description", *SECTIONS) if not sections_only else tuple(SECTIONS)
    if parts[0] not in SECTIONS or len(parts) != 2:
        if parts[0] in SECTIONS and len(parts) > 2:
            raise ConfigError(f"unknown key '{key}'", key=key)
        raise ConfigError(f"unknown key '{key}'{_suggest(parts[0], top)}", key=key)
    keys = _toml_keys(parts[0])
    _check_removed(key)
    if parts[1] not in keys:
        raise ConfigError(f"unknown key '{key}'{_suggest(parts[1], keys)}", key=key)
    return parts[0], parts[1]


def _set_override(raw: dict[str, Any], key: str, value: Any) -> None:
    section, sub = _split_override_key(key)
    if sub is None:
        raw[section] = value
    else:
        raw.setdefault(section, {})[sub] = value


# --------------------------------------------------------------------------------------------------------
# dict <-> config


#: Keys that older mjxbite versions read, with what to do instead.
_REMOVED_KEYS = {
    "scene.contact_slots": "every spoon-head contact is read now (there are no readout slots): delete the key",
}


def _check_removed(key: str) -> None:
    if key in _REMOVED_KEYS:
        raise ConfigError(f"'{key}' was removed: {_REMOVED_KEYS[key]}", key=key)


def _section_from_table(section: str, table: Any) -> Any:
    if not isinstance(table, Mapping):
        raise _wrong_type(section, "table", table)
    keys = _toml_keys(section)
    kwargs = {}
    for k, v in table.items():
        _check_removed(f"{section}.{k}")
        if k not in keys:
            raise ConfigError(f"unknown key '{section}.{k}'{_suggest(k, keys)}", key=f"{section}.{k}")
        kwargs[keys[k]] = v
    return SECTIONS[section](**kwargs)


def _flatten_variant(index: int, table: Any) -> Variant:
    key = f"variants[{index}]"
    if not isinstance(table, Mapping):
        raise _wrong_type(key, "table", table)
    if "name" not in table:
        raise ConfigError(f"'{key}' is missing 'name'", key=f"{key}.name")
    name = _check_name(f"{key}.name", table["name"])
    description = table.get("description", "")
    if type(description) is not str:
        raise _wrong_type(f"{key}.description", "str", description)
    overrides: list[tuple[str, Any]] = []
    for k, v in table.items():
        if k in ("name", "description"):
            continue
        if k in SECTIONS and isinstance(v, Mapping):  # unquoted dotted keys: head.young_pa = 5e5
            overrides.extend((f"{k}.{sk}", sv) for sk, sv in v.items())
        else:
            overrides.append((k, v))
    if not overrides:
        raise ConfigError(f"'{key}' {_show(name)} overrides nothing", key=key)
    return Variant(name=name, description=description, overrides=tuple(overrides))


_TOP_KEYS = ("name", "description", *SECTIONS, "variants")


def _from_dict(data: Mapping[str, Any], default_name: str = "default") -> SweepConfig:
    for k in data:
        if k not in _TOP_KEYS:
            raise ConfigError(f"unknown key '{k}'{_suggest(k, _TOP_KEYS)}", key=k)
    kwargs: dict[str, Any] = {
        "name": _check_name("name", data.get("name", default_name)),
        "description": data.get("description", ""),
    }
    for section in SECTIONS:
        if section in data:
            kwargs[section] = _section_from_table(section, data[section])
    raw_variants = data.get("variants", [])
    if not isinstance(raw_variants, list | tuple):
        raise _wrong_type("variants", "array of tables", raw_variants)
    kwargs["variants"] = tuple(
        v if isinstance(v, Variant) else _flatten_variant(i, v) for i, v in enumerate(raw_variants)
    )
    return SweepConfig(**kwargs)


def _plain(value: Any) -> Any:
    if isinstance(value, tuple | list):
        return [_plain(v) for v in value]
    return value


def config_to_dict(cfg: SweepConfig) -> dict[str, Any]:
    """The config as plain TOML-shaped data (what ``tomllib`` would return for its canonical text)."""
    out: dict[str, Any] = {"name": cfg.name, "description": cfg.description}
    for section in SECTIONS:
        obj = getattr(cfg, section)
        table: dict[str, Any] = {}
        for f in fields(obj):
            value = getattr(obj, f.name)
            if value is None:
                continue
            if section == "grid" and f.name == "explicit_points":
                if value:
                    table["points"] = [dict(zip(PARAMETER_NAMES, p, strict=True)) for p in value]
                continue
            table[f.name] = _plain(value)
        out[section] = table
    if cfg.variants:
        out["variants"] = []
        for v in cfg.variants:
            vt: dict[str, Any] = {"name": v.name}
            if v.description:
                vt["description"] = v.description
            for k, val in v.overrides:
                if k == "grid.points":
                    val = [dict(zip(PARAMETER_NAMES, p, strict=True)) for p in val]
                vt[k] = _plain(val)
            out["variants"].append(vt)
    return out


# --------------------------------------------------------------------------------------------------------
# TOML text


def _toml_str(s: str) -> str:
    out = []
    for ch in s:
        if ch == "\\":
            out.append("\\\\")
        elif ch == '"':
            out.append('\\"')
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def _toml_key(k: str) -> str:
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else _toml_str(k)


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v)  # shortest round-trip form; always has '.' or 'e' (inf/nan are rejected earlier)
    if isinstance(v, str):
        return _toml_str(v)
    if isinstance(v, list | tuple):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, Mapping):
        return "{" + ", ".join(f"{_toml_key(k)} = {_toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")  # pragma: no cover


#: The ``[run]`` keys that say how a sweep is run, not what it computes: they are kept out of the config
#: text a results file stores and of its hash, so a sweep resumes with another batch size or thread count
#: (the engine and the seed change results: they stay in).
RUN_OPTION_KEYS = ("batch_size", "workers", "warp_worlds")


def config_to_toml(cfg: SweepConfig, *, run_options: bool = True) -> str:
    """Canonical TOML text of ``cfg``: every key, in field order, values normalised (ranges expanded).

    ``parse_config(config_to_toml(cfg)) == cfg``; equal configs give identical text, hence one hash.
    ``run_options=False`` leaves out :data:`RUN_OPTION_KEYS` (:func:`results_config_text`).
    """
    d = config_to_dict(cfg)
    lines = [f"name = {_toml_value(d['name'])}", f"description = {_toml_value(d['description'])}"]
    for section in SECTIONS:
        lines += ["", f"[{section}]"]
        table = d[section]
        skip = {"points"} | (set() if run_options or section != "run" else set(RUN_OPTION_KEYS))
        lines += [f"{_toml_key(k)} = {_toml_value(v)}" for k, v in table.items() if k not in skip]
        for p in table.get("points", []):
            lines += ["", "[[grid.points]]"] + [f"{k} = {_toml_value(v)}" for k, v in p.items()]
    for vt in d.get("variants", []):
        lines += ["", "[[variants]]"] + [f"{_toml_key(k)} = {_toml_value(v)}" for k, v in vt.items()]
    return "\n".join(lines) + "\n"


def results_config_text(cfg: SweepConfig) -> str:
    """The config text a results file stores and a resume compares: what the results depend on
    (:func:`config_to_toml` without the run options :data:`RUN_OPTION_KEYS`)."""
    return config_to_toml(cfg, run_options=False)


#: The meaning of a key in a stored config text that predates it, where today's default differs.
#: A stored text is canonical (:func:`config_to_toml`: every key), so a key it lacks did not exist when
#: it was written, and the results behind it ran with the behaviour of that time, not today's default.
PREDATED_DEFAULTS: dict[str, Any] = {
    # the default until the exit study compared the pivots (docs/trajectory.md, "The exit pivot")
    "timing.exit_pivot": ExitPivot.LIP_CENTRE.value,
}


def parse_stored_config(text: str, source: str = "<stored config>") -> SweepConfig:
    """The config a results file's stored text describes: keys it predates read as
    :data:`PREDATED_DEFAULTS`, everything else as :func:`parse_config`."""

    def build(data: dict) -> SweepConfig:
        for dotted, value in PREDATED_DEFAULTS.items():
            section, key = dotted.split(".")
            table = data.setdefault(section, {})
            if isinstance(table, dict):
                table.setdefault(key, value)
        return _from_dict(data)

    return _parse_toml(text, source, build)


def same_results_config(stored_text: str, cfg: SweepConfig) -> bool:
    """Whether a results file's stored config text describes the results of ``cfg``.

    Parsed (:func:`parse_stored_config`), the stored text must give ``cfg``'s results text. This admits
    files written before run options left the stored text (they hold ``run.batch_size`` and
    ``run.workers``) and reads keys a file predates as what they meant then.
    """
    try:
        return results_config_text(parse_stored_config(stored_text)) == results_config_text(cfg)
    except ConfigError:
        return False


def config_hash(cfg: SweepConfig) -> str:
    """sha256 (hex) of :func:`results_config_text`: equal configs, however written and however run,
    hash equal."""
    return hashlib.sha256(results_config_text(cfg).encode("utf-8")).hexdigest()


_Config = TypeVar("_Config")


def _parse_toml(text: str, source: str, build: Callable[[dict], _Config]) -> _Config:
    """``build(data)`` of the TOML ``text``; every ConfigError names ``source``."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"invalid TOML: {exc}", source=source) from None
    try:
        return build(data)
    except ConfigError as exc:
        raise exc.with_source(source) from None


def _read_config_file(path: str | Path, fallback_name: str) -> tuple[str, str]:
    """A config file's text and the name it gives by default: its stem, characters a name may not hold
    turned into _ (``fallback_name`` if nothing is left)."""
    try:
        text = Path(path).read_bytes().decode("utf-8")
    except FileNotFoundError:
        raise ConfigError("no such config file", source=str(path)) from None
    except UnicodeDecodeError as exc:
        raise ConfigError(f"not UTF-8 text ({exc.reason} at byte {exc.start})", source=str(path)) from None
    return text, re.sub(r"[^A-Za-z0-9_.-]", "_", Path(path).stem) or fallback_name


def parse_config(text: str, source: str = "<string>", *, default_name: str = "default") -> SweepConfig:
    """Parse TOML text into a validated :class:`SweepConfig`; errors are ``ConfigError`` naming ``source``."""
    return _parse_toml(text, source, lambda data: _from_dict(data, default_name=default_name))


def load_config(path: str | Path) -> SweepConfig:
    """Load and validate a sweep config file; ``name`` defaults to the file's stem."""
    text, name = _read_config_file(path, "sweep")
    return parse_config(text, source=str(path), default_name=name)


def default_config() -> SweepConfig:
    """What ``python -m mjxbite.sweep`` runs without a config (``sweeps/default.toml`` holds the same)."""
    return SweepConfig(
        name="default",
        description="Small sweep around the paper's optimum (alpha 90, d 70, beta 90, e 10): "
        "alpha 80/90/100 x d 60/70/80 at beta 90, e 10; 9 trajectories on the 342-vertex head.",
    )


def with_overrides(
    cfg: SweepConfig, overrides: Mapping[str, Any] | None = None, /, **dotted: Any
) -> SweepConfig:
    """A copy of ``cfg`` with dotted keys replaced and everything re-validated.

    ``with_overrides(cfg, {"run.engine": "cpu", "run.batch_size": 8})`` (dotted keys are not Python
    identifiers, so pass a mapping or ``**{...}``). Keys are ``name``, ``description`` or
    ``<section>.<key>`` with the TOML key names; a grid axis takes a list or a {start, stop, step} table.
    Errors are ``ConfigError`` with source ``<overrides>``.
    """
    raw = config_to_dict(cfg)
    items = {**(overrides or {}), **dotted}
    try:
        for key, value in items.items():
            _set_override(raw, key, value)
        return _from_dict(raw, default_name=cfg.name)
    except ConfigError as exc:
        raise exc.with_source("<overrides>") from None


def parse_override(text: str) -> tuple[str, Any]:
    """``"run.batch_size=8"`` -> ``("run.batch_size", 8)``: the value is read as a TOML value, else a string."""
    key, sep, value = text.partition("=")
    key, value = key.strip(), value.strip()
    if not sep or not key:
        raise ConfigError(f"override {text!r} is not KEY=VALUE", source="<overrides>")
    try:
        return key, tomllib.loads(f"v = {value}")["v"]
    except tomllib.TOMLDecodeError:
        return key, value


def expand_variants(cfg: SweepConfig) -> list[SweepConfig]:
    """The base config followed by one config per variant (named ``<name>-<variant>``), none with variants.

    A config without variants gives ``[cfg]``.
    """
    base = dataclasses.replace(cfg, variants=())
    out = [base]
    for v in cfg.variants:
        desc = (
            f"{cfg.description} Variant {v.name}: {v.description}".strip()
            if v.description
            else cfg.description
        )
        derived = with_overrides(base, dict(v.overrides))
        out.append(dataclasses.replace(derived, name=f"{cfg.name}-{v.name}", description=desc))
    return out


# --------------------------------------------------------------------------------------------------------
# Optimisation configs (``python -m mjxbite.optimize``, docs/optimisation.md): a sweep config without a
# grid, plus the sections below. They are parsed and hashed apart from a sweep's, so a sweep config's
# canonical text and hash do not change.

#: Metrics an optimisation may minimise, with why they may (docs/convergence.md, docs/metrics.md).
OBJECTIVE_METRICS: dict[str, str] = {
    "soft_impulse_n_s": "ranks bites the same across meshes (Spearman 0.96-0.98), though its value is mesh-dependent",
    "bone_impulse_n_s": "bone contact converges with the mesh (within 1%)",
}
#: Metrics a constraint may bound: the objectives, the converged bone metrics, the sustained peak and the
#: robust peak (it ranks bites to Spearman 0.83-0.93 only: a threshold on it is a guard, not a target).
CONSTRAINT_METRICS: dict[str, str] = {
    **OBJECTIVE_METRICS,
    "bone_peak_force_n": "bone contact converges with the mesh",
    "bone_contact_s": "bone contact converges with the mesh",
    "soft_sustained_peak_force_n": "converged with the mesh where the robust peak is not (docs/metrics.md); "
    "the force ISO/TS 15066's quasi-static limits bound",
    "soft_robust_peak_force_n": "ranks bites to Spearman 0.83-0.93 across meshes only",
}
#: Metrics that must never steer an optimisation, and why (the error for them says so).
_UNFIT_METRICS = {
    "peak_pressure_kpa": "the per-vertex peak pressure does not converge with the mesh (docs/convergence.md)",
    "peak_vertex_load_n": "per-vertex loads do not converge with the mesh (docs/convergence.md)",
}
#: How the objective of one bite over the population's heads is reduced (constraints hold on every head).
AGGREGATES: tuple[str, ...] = ("mean", "worst")
#: Ask-and-tell samplers (``mjxbite.optimize.samplers.SAMPLERS`` implements each).
SAMPLER_NAMES: tuple[str, ...] = ("cmaes",)
#: How a sampler keeps to the bounds (``optimize.samplers.CmaesSampler`` says what each does).
BOUNDARY_HANDLINGS: tuple[str, ...] = ("project", "resample")
_CONSTRAINT_RE = re.compile(r"\s*([A-Za-z0-9_]+)\s*<=\s*(\S+)\s*")
#: Parameters an optimisation may search besides the bite's four ([timing] keys, each per candidate):
#: name -> (the [timing] key and value it needs, why: it means nothing otherwise).
_SPEEDS_ONLY = "a duration-mode plan does not use the speeds"
OPTIONAL_PARAMETERS: dict[str, tuple[str, str, str]] = {
    "segment_s": ("mode", TimingMode.DURATION.value, "a speed-mode plan times its segments from the speeds"),
    "approach_speed_m_s": ("mode", TimingMode.SPEED.value, _SPEEDS_ONLY),
    "exit_speed_m_s": ("mode", TimingMode.SPEED.value, _SPEEDS_ONLY),
    "rotate_speed_deg_s": ("mode", TimingMode.SPEED.value, _SPEEDS_ONLY),
    "jaw_torque_cap_nm": (
        "bite_mode",
        BiteMode.CLOSED_LOOP.value,
        "an open-loop jaw is a position servo with no torque cap",
    ),
}


def _metric_name(key: str, name: Any, valid: Mapping[str, str]) -> str:
    if type(name) is not str:
        raise _wrong_type(key, "str", name)
    if name in valid:
        return name
    why = f": {_UNFIT_METRICS[name]}" if name in _UNFIT_METRICS else ""
    raise ConfigError(
        f"'{key}' {_show(name)} is not a metric an optimisation may use{why}; valid: "
        f"{', '.join(valid)}{_suggest(name, valid)}",
        key=key,
    )


def _bounds(key: str, raw: Any, spec: _Spec) -> tuple[float, float]:
    if not isinstance(raw, list | tuple) or len(raw) != 2:
        raise _wrong_type(key, "array [low, high]", raw)
    lo, hi = (_check_value(key, v, float, spec) for v in raw)
    if hi < lo:
        raise ConfigError(f"'{key}' [{_show(lo)}, {_show(hi)}]: high is below low", key=key)
    return lo, hi


def _constraint(key: str, raw: Any) -> str:
    """``"metric <= value"`` checked and written canonically (one space each side, shortest float)."""
    if type(raw) is not str:
        raise _wrong_type(key, 'str "metric <= value"', raw)
    m = _CONSTRAINT_RE.fullmatch(raw)
    if m is None:
        raise ConfigError(f"'{key}' {_show(raw)} is not \"metric <= value\"", key=key)
    name = _metric_name(key, m.group(1), CONSTRAINT_METRICS)
    try:
        limit = float(m.group(2))
    except ValueError:
        raise ConfigError(f"'{key}' limit {m.group(2)!r} is not a number", key=key) from None
    _check_range(key, limit, _Spec(lo=0.0))
    return f"{name} <= {limit!r}"


def parse_constraint(text: str) -> tuple[str, float]:
    """A checked constraint string ``"metric <= value"`` -> ``(metric, value)``."""
    name, _, limit = text.partition(" <= ")
    return name, float(limit)


@dataclass(frozen=True)
class OptimizeConfig:
    """``[optimize]``: what is minimised, subject to what, within which bounds, by which sampler.

    Each bound is ``[low, high]`` of one ``schema.PARAMETER_NAMES`` parameter (defaults: the paper's
    Table II ranges, the 600-point grid's box); the exit depth's high may not exceed the insertion
    depth's low, so every candidate is a valid bite. ``generations`` x ``candidates_per_generation``
    bites are evaluated, each on every head of the population (one engine batch per head and generation).
    """

    sampler: str = _f("cmaes", choices=SAMPLER_NAMES)
    seed: int = _f(0, lo=0)
    generations: int = _f(18, lo=1, hi=10_000)
    #: Bites per generation; 0: the sampler's default (CMA-ES: 4 + floor(3 ln 4) = 8).
    candidates_per_generation: int = _f(0, lo=0, hi=10_000)
    #: The search's initial spread, as a share of each bound's width.
    initial_spread: float = _f(0.25, lo=0.0, hi=1.0, lo_open=True)
    #: How the search keeps to the bounds: ``"project"`` reaches an optimum on a bound exactly.
    boundary: str = _f("project", choices=BOUNDARY_HANDLINGS)
    objective: str = "soft_impulse_n_s"
    aggregate: str = _f("mean", choices=AGGREGATES)
    constraints: tuple[str, ...] = ()
    entry_angle_deg: tuple[float, float] = (80.0, 110.0)
    insertion_depth_mm: tuple[float, float] = (50.0, 100.0)
    exit_angle_deg: tuple[float, float] = (80.0, 120.0)
    exit_depth_mm: tuple[float, float] = (0.0, 40.0)
    #: Optional [timing] parameters searched with the bite (:data:`OPTIONAL_PARAMETERS`), each
    #: ``[low, high]`` > 0; None (left out): the [timing] value holds for every candidate.
    segment_s: tuple[float, float] | None = None
    approach_speed_m_s: tuple[float, float] | None = None
    exit_speed_m_s: tuple[float, float] | None = None
    rotate_speed_deg_s: tuple[float, float] | None = None
    jaw_torque_cap_nm: tuple[float, float] | None = None
    #: The best bites re-simulated with traces and face maps into ``<out stem>_best.h5`` for the report.
    report_best: int = _f(3, lo=0, hi=100)

    def __post_init__(self) -> None:
        _validate_fields(self, "optimize")
        if 0 < self.candidates_per_generation < 4:
            raise ConfigError(
                f"'optimize.candidates_per_generation' {self.candidates_per_generation} is below 4: CMA-ES "
                "recombines the better half of a generation (0: its default, 8 for four parameters)",
                key="optimize.candidates_per_generation",
            )
        object.__setattr__(
            self, "objective", _metric_name("optimize.objective", self.objective, OBJECTIVE_METRICS)
        )
        if not isinstance(self.constraints, list | tuple):
            raise _wrong_type("optimize.constraints", 'array of "metric <= value"', self.constraints)
        checked = tuple(_constraint(f"optimize.constraints[{i}]", c) for i, c in enumerate(self.constraints))
        object.__setattr__(self, "constraints", checked)
        for name in PARAMETER_NAMES:
            object.__setattr__(
                self, name, _bounds(f"optimize.{name}", getattr(self, name), _PARAM_SPECS[name])
            )
        for name in OPTIONAL_PARAMETERS:
            if getattr(self, name) is not None:
                object.__setattr__(
                    self, name, _bounds(f"optimize.{name}", getattr(self, name), _Spec(lo=0.0, lo_open=True))
                )
        if self.exit_depth_mm[1] > self.insertion_depth_mm[0]:
            raise ConfigError(
                f"'optimize.exit_depth_mm' high {_show(self.exit_depth_mm[1])} exceeds 'optimize.insertion_depth_mm' "
                f"low {_show(self.insertion_depth_mm[0])}: a bite cannot exit deeper than it went in",
                key="optimize.exit_depth_mm",
            )

    def parameter_names(self) -> tuple[str, ...]:
        """The parameters searched: ``schema.PARAMETER_NAMES``, then the optional ones given."""
        return PARAMETER_NAMES + tuple(n for n in OPTIONAL_PARAMETERS if getattr(self, n) is not None)

    def bounds(self) -> np.ndarray:
        """(p, 2) [low, high] per searched parameter, :meth:`parameter_names` order."""
        return np.array([getattr(self, name) for name in self.parameter_names()], dtype=np.float64)


#: Population keys that draw a value per head from a ``[low, high]`` range: name -> (spec, unit/meaning).
POPULATION_RANGES: dict[str, _Spec] = {
    #: The cranium, face and neck scaled about the lip centre (beyond 1.15 the head leaves the procedural
    #: head's sampling box).
    "head_scale": _Spec(lo=0.8, hi=1.15),
    "mouth_half_width_mm": _Spec(lo=15.0, hi=40.0),
    "lip_thickness_mm": _Spec(lo=4.0, hi=15.0),
    "cavity_depth_mm": _Spec(lo=60.0, hi=120.0),
    "jaw_opening_deg": _Spec(lo=5.0, hi=30.0),  # the rest opening the surface is modelled at
    "young_pa": _Spec(lo=0.0, lo_open=True),  # in the config's head.material_convention
}


@dataclass(frozen=True)
class PopulationConfig:
    """``[population]``: the heads every bite is evaluated on.

    The population is the config's ``[head]`` (unless ``include_base = false``), then ``heads``
    procedural heads whose named parameters are drawn (Latin hypercube, ``seed``) from the ranges given
    (a range left out keeps the procedural head's value), then the built head folders of ``meshes``.
    """

    heads: int = _f(0, lo=0, hi=1000)
    seed: int = _f(0, lo=0)
    #: Tet-mesh vertices of the procedural heads; 0: ``head.vertices``.
    vertices: int = _f(0, lo=0, hi=100_000)
    include_base: bool = _f(True)
    meshes: tuple[str, ...] = ()
    head_scale: tuple[float, float] | None = None
    mouth_half_width_mm: tuple[float, float] | None = None
    lip_thickness_mm: tuple[float, float] | None = None
    cavity_depth_mm: tuple[float, float] | None = None
    jaw_opening_deg: tuple[float, float] | None = None
    young_pa: tuple[float, float] | None = None
    #: The last K drawn heads are held out: built and kept with the run, never optimised over (for
    #: checking the optimised bite on heads it did not see). None (left out): none held out.
    hold_out: int | None = None

    def __post_init__(self) -> None:
        _validate_fields(self, "population")
        if self.hold_out is not None:
            if not _is_int(self.hold_out) or not 1 <= self.hold_out <= self.heads:
                raise ConfigError(
                    f"'population.hold_out' {_show(self.hold_out)} must be an int from 1 to 'population.heads' "
                    f"({self.heads}): the held-out heads are the last drawn ones",
                    key="population.hold_out",
                )
            if not self.include_base and not self.meshes and self.hold_out == self.heads:
                raise ConfigError(
                    "'population.hold_out' holds out every head: nothing is left to optimise over",
                    key="population.hold_out",
                )
        if 0 < self.vertices < 50:
            raise ConfigError(
                f"'population.vertices' {self.vertices} is below 50 (0: head.vertices)",
                key="population.vertices",
            )
        if not isinstance(self.meshes, list | tuple) or any(type(m) is not str or not m for m in self.meshes):
            raise _wrong_type("population.meshes", "array of head folder paths", self.meshes)
        object.__setattr__(self, "meshes", tuple(self.meshes))
        for name, spec in POPULATION_RANGES.items():
            raw = getattr(self, name)
            if raw is not None:
                object.__setattr__(self, name, _bounds(f"population.{name}", raw, spec))
        if not self.include_base and not self.heads and not self.meshes:
            raise ConfigError(
                "the population is empty: set 'population.heads' > 0, list 'population.meshes' or keep "
                "'population.include_base'",
                key="population",
            )

    def ranges(self) -> dict[str, tuple[float, float]]:
        """The ranges given, name -> (low, high), in :data:`POPULATION_RANGES` order."""
        return {name: getattr(self, name) for name in POPULATION_RANGES if getattr(self, name) is not None}


#: Section name -> dataclass of an optimisation config's own sections (besides a sweep's, less [grid]).
OPTIMISATION_SECTIONS: dict[str, type] = {"optimize": OptimizeConfig, "population": PopulationConfig}


@dataclass(frozen=True)
class OptimisationConfig:
    """An optimisation: the sweep config's head, scene, timing and run, and the sections above."""

    sweep: SweepConfig
    optimize: OptimizeConfig = field(default_factory=OptimizeConfig)
    population: PopulationConfig = field(default_factory=PopulationConfig)

    def __post_init__(self) -> None:
        timing = self.sweep.timing
        for name, (key, needed, why) in OPTIONAL_PARAMETERS.items():
            if getattr(self.optimize, name) is not None and getattr(timing, key) != needed:
                raise ConfigError(
                    f"'optimize.{name}' is searched only with timing.{key} = {_show(needed)} ({why}; this "
                    f"config has {_show(getattr(timing, key))}): set timing.{key} = {_show(needed)} or "
                    f"remove 'optimize.{name}'",
                    key=f"optimize.{name}",
                )

    @property
    def name(self) -> str:
        return self.sweep.name


def _optimisation_from_dict(data: Mapping[str, Any], default_name: str) -> OptimisationConfig:
    for key in ("grid", "variants"):
        if key in data:
            raise ConfigError(
                f"an optimisation config has no '{key}': it searches the bounds of [optimize] "
                f"(docs/optimisation.md); remove '{key}'",
                key=key,
            )
    rest = {k: v for k, v in data.items() if k not in OPTIMISATION_SECTIONS}
    sections = {}
    for section, cls in OPTIMISATION_SECTIONS.items():
        table = data.get(section, {})
        if not isinstance(table, Mapping):
            raise _wrong_type(section, "table", table)
        names = [f.name for f in fields(cls)]
        for k in table:
            if k not in names:
                raise ConfigError(f"unknown key '{section}.{k}'{_suggest(k, names)}", key=f"{section}.{k}")
        sections[section] = cls(**table)
    return OptimisationConfig(sweep=_from_dict(rest, default_name=default_name), **sections)


def parse_optimisation_config(
    text: str, source: str = "<string>", *, default_name: str = "optimise"
) -> OptimisationConfig:
    """Parse an optimisation config (TOML); errors are ``ConfigError`` naming ``source`` and the key."""
    return _parse_toml(text, source, lambda data: _optimisation_from_dict(data, default_name))


def load_optimisation_config(path: str | Path) -> OptimisationConfig:
    """Load and validate an optimisation config file; ``name`` defaults to the file's stem."""
    text, name = _read_config_file(path, "optimise")
    return parse_optimisation_config(text, source=str(path), default_name=name)


def optimisation_config_text(cfg: OptimisationConfig) -> str:
    """Canonical text of what an optimisation's results depend on: the sweep's results text without its
    (unused) grid, then every key of :data:`OPTIMISATION_SECTIONS`; equal configs give equal text."""
    blocks = [
        b for b in results_config_text(cfg.sweep).rstrip("\n").split("\n\n") if not b.startswith("[grid]")
    ]
    for section in OPTIMISATION_SECTIONS:
        obj = getattr(cfg, section)
        lines = [f"[{section}]"]
        lines += [
            f"{f.name} = {_toml_value(_plain(getattr(obj, f.name)))}"
            for f in fields(obj)
            if getattr(obj, f.name) is not None
        ]
        blocks.append("\n".join(lines))
    return "\n\n".join(blocks) + "\n"


def optimisation_config_hash(cfg: OptimisationConfig) -> str:
    """sha256 (hex) of :func:`optimisation_config_text`."""
    return hashlib.sha256(optimisation_config_text(cfg).encode("utf-8")).hexdigest()
