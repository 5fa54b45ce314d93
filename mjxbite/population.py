"""A population of heads for an optimisation: the config's head, procedural heads drawn from named
ranges, and user head folders (``[population]``, docs/optimisation.md).

fTetWild differs every build, so a population is built once into a folder of head folders kept with
the run (``<out stem>_heads/head_00``, ...), and a resumed run loads exactly those folders. Each member
is a sweep config of its own (its head folder and Young's modulus as overrides of the base config), so
every later stage (scene, engine, metrics) treats it as any sweep's head.
"""

from __future__ import annotations

import dataclasses
import shutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from mjxbite.config import OptimisationConfig, SweepConfig, with_overrides
from mjxbite.errors import Error

if TYPE_CHECKING:
    from mjxbite.head.build import HeadOptions

__all__ = [
    "MATERIAL_PARAMETERS",
    "HeadMember",
    "PopulationError",
    "build_population",
    "draw_parameters",
    "head_shape",
    "members_from",
    "split_population",
]


#: Population parameters that change the head's material, not its mesh (no build needed).
MATERIAL_PARAMETERS = frozenset({"young_pa"})


class PopulationError(Error, ValueError):
    """A population that cannot be built or reloaded (a head folder missing or changed)."""


@dataclass(frozen=True)
class HeadMember:
    """One head of the population: its name, the sweep config that builds its scene, what it varies."""

    name: str
    config: SweepConfig
    #: The population parameters it was drawn with (``config.POPULATION_RANGES`` names); {} if none.
    parameters: dict[str, float]

    def as_dict(self) -> dict[str, object]:
        """What the results file keeps of it (plain JSON)."""
        return {
            "name": self.name,
            "source": self.config.head.source,
            "young_pa": self.config.head.young_pa,
            "parameters": dict(self.parameters),
        }


def draw_parameters(ranges: dict[str, tuple[float, float]], count: int, seed: int) -> list[dict[str, float]]:
    """``count`` parameter sets from ``ranges``, a Latin hypercube (each range cut into ``count`` strata,
    one draw per stratum, strata shuffled per parameter) seeded by ``seed``."""
    rng = np.random.default_rng(seed)
    columns = {}
    for name, (lo, hi) in ranges.items():
        strata = (rng.permutation(count) + rng.random(count)) / count
        columns[name] = lo + strata * (hi - lo)
    return [{name: float(col[i]) for name, col in columns.items()} for i in range(count)]


def _scaled(values: tuple[float, ...], scale: float) -> tuple[float, ...]:
    return tuple(scale * v for v in values)


def head_shape(parameters: dict[str, float]):  # -> mjxbite.head.surface.HeadShape
    """The procedural head's :class:`~mjxbite.head.surface.HeadShape` for a member's shape parameters.

    ``head_scale`` scales the cranium, face and neck about the lip centre (the mouth frame's origin),
    so the mouth stays where the planner puts it; the mouth, lips, cavity and jaw keep their own keys.
    """
    from mjxbite.head.surface import HeadShape

    shape = HeadShape()
    s = parameters.get("head_scale", 1.0)
    changes: dict[str, object] = {
        "cranium_semi_axes_m": _scaled(shape.cranium_semi_axes_m, s),
        "cranium_centre_m": _scaled(shape.cranium_centre_m, s),
        "face_semi_axes_m": _scaled(shape.face_semi_axes_m, s),
        "face_centre_m": _scaled(shape.face_centre_m, s),
        "neck_radius_m": s * shape.neck_radius_m,
        "neck_bottom_z_m": s * shape.neck_bottom_z_m,
    }
    if "mouth_half_width_mm" in parameters:
        changes["mouth_half_width_m"] = parameters["mouth_half_width_mm"] / 1000.0
    if "lip_thickness_mm" in parameters:
        changes["lip_thickness_m"] = parameters["lip_thickness_mm"] / 1000.0
    if "cavity_depth_mm" in parameters:
        changes["cavity"] = dataclasses.replace(shape.cavity, depth_m=parameters["cavity_depth_mm"] / 1000.0)
    if "jaw_opening_deg" in parameters:
        changes["rest_jaw_deg"] = parameters["jaw_opening_deg"]
    return dataclasses.replace(shape, **changes)


def _member_config(base: SweepConfig, folder: str, parameters: dict[str, float]) -> SweepConfig:
    overrides: dict[str, object] = {"head.source": folder}
    if folder != "default":  # a built folder holds the base's graded mesh already
        overrides["head.mouth_vertices"] = 0
    if "young_pa" in parameters:
        overrides["head.young_pa"] = parameters["young_pa"]
    return with_overrides(base, overrides)


def _build_one(
    folder: Path, parameters: dict[str, float], options: HeadOptions, say: Callable[[str], None]
) -> None:
    from mjxbite.head.build import write_head
    from mjxbite.head.check import build_checked_head
    from mjxbite.head.surface import procedural_head

    # A member is checked as `head build` checks (fTetWild's mesh differs per build, a few fail):
    # an unsound head would put its failure into every bite's objective.
    checked = build_checked_head(procedural_head(head_shape(parameters)), options, progress=say)
    if not checked.check.ok:
        raise PopulationError(
            f"population head {folder.name} {parameters} failed its check in {checked.builds} builds "
            f"({', '.join(checked.check.failures())}): change its shape parameters or population.vertices"
        )
    head = checked.head
    tmp = folder.with_name(folder.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    write_head(head, tmp)
    tmp.rename(folder)  # a half-written folder is never taken for a head


def build_population(
    cfg: OptimisationConfig, heads_dir: str | Path, *, say: Callable[[str], None] = lambda _m: None
) -> list[HeadMember]:
    """The members the bites of ``cfg`` are optimised over (:func:`split_population`'s first list)."""
    return split_population(cfg, heads_dir, say=say)[0]


def split_population(
    cfg: OptimisationConfig, heads_dir: str | Path, *, say: Callable[[str], None] = lambda _m: None
) -> tuple[list[HeadMember], list[HeadMember]]:
    """Build the population of ``cfg`` into ``heads_dir`` (procedural heads only; the base head and the
    ``meshes`` folders are used where they are, and so is the base head for a member that differs from it
    in material only) and return (the members the bites are optimised over, base first: every drawn head
    but the last ``population.hold_out``, then the meshes; those held-out heads, drawn with the others,
    kept with the run, never optimised over: [] without ``hold_out``)."""
    pop = cfg.population
    members = [HeadMember("base", cfg.sweep, {})] if pop.include_base else []
    drawn = _drawn_members(cfg, Path(heads_dir), say)
    kept = len(drawn) - (pop.hold_out or 0)
    members += drawn[:kept]
    for path in pop.meshes:
        if not (Path(path) / "head.json").is_file():
            raise PopulationError(
                f"population.meshes: {path} is not a head folder (no head.json); build it with "
                "`mjxbite head build --mesh FILE --out FOLDER`"
            )
        members.append(HeadMember(Path(path).name, _member_config(cfg.sweep, str(path), {}), {}))
    return members, drawn[kept:]


def _drawn_members(cfg: OptimisationConfig, folder: Path, say: Callable[[str], None]) -> list[HeadMember]:
    """The ``population.heads`` procedural heads, each built once into ``folder/head_NN``."""
    from mjxbite.head.build import HeadOptions

    pop, base = cfg.population, cfg.sweep
    if pop.heads:
        folder.mkdir(parents=True, exist_ok=True)
    options = HeadOptions(vertices=pop.vertices or base.head.vertices, mouth=base.head.mouth_refinement())
    members = []
    for i, parameters in enumerate(draw_parameters(pop.ranges(), pop.heads, pop.seed)):
        if not set(parameters) - MATERIAL_PARAMETERS:
            # Only the tissue differs: the base head's mesh serves, and no fTetWild build adds its spread.
            members.append(
                HeadMember(f"head_{i:02d}", _member_config(base, base.head.source, parameters), parameters)
            )
            continue
        head_dir = folder / f"head_{i:02d}"
        if not (head_dir / "head.json").is_file():
            say(
                f"building head_{i:02d} ({', '.join(f'{k} {v:.4g}' for k, v in parameters.items()) or 'default shape'})"
            )
            _build_one(head_dir, parameters, options, say)
        members.append(
            HeadMember(f"head_{i:02d}", _member_config(base, str(head_dir), parameters), parameters)
        )
    return members


def members_from(base: SweepConfig, stored: list[dict]) -> list[HeadMember]:
    """The members a results file lists (``HeadMember.as_dict``), to resume on exactly those heads."""
    members = []
    for entry in stored:
        source = str(entry["source"])
        if source != "default" and not (Path(source) / "head.json").is_file():
            raise PopulationError(
                f"head {entry['name']!r} of this run was {source}, which is gone: the run cannot resume on "
                "other heads (fTetWild differs every build); restore the folder or start again with --force"
            )
        cfg = with_overrides(_member_config(base, source, {}), {"head.young_pa": float(entry["young_pa"])})
        members.append(
            HeadMember(str(entry["name"]), cfg, {k: float(v) for k, v in entry["parameters"].items()})
        )
    return members
