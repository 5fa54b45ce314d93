"""The records that travel between the pipeline's stages, one type per thing, and one enum per choice
(numpy only: the config, the command lines and the scene builder all use these without MuJoCo).

config -> scene -> plan -> engine -> :class:`Batch` -> metrics (the same :class:`Batch`) -> store.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np


@dataclass
class Batch:
    """One batch of trajectories: what an engine simulated, then its metrics; what the store writes.

    Engines fill the traces (``schema.TRACE_FIELDS``, each (b, T, ...)), one status, failing step and
    message per trajectory, the per-vertex maps (``schema.MAP_NAMES`` -> (b, nsurf), none for a scene
    without a soft head; NaN rows where a trajectory did not finish), what the bite loop did
    (``schema.EVENT_NAMES`` -> (b,), only when the loop ran) and their timings; the metrics
    stage adds ``metrics`` (``schema.METRIC_NAMES`` -> (b,), NaN where a trajectory did not finish) and
    the sweep its trajectories' ``indices`` in the sweep.
    """

    traces: dict[str, np.ndarray]
    status: np.ndarray
    failed_step: np.ndarray
    messages: list[str]
    maps: dict[str, np.ndarray] = field(default_factory=dict)
    events: dict[str, np.ndarray] = field(default_factory=dict)  # schema.EVENT_NAMES -> (b,); none open-loop
    metrics: dict[str, np.ndarray] = field(default_factory=dict)
    indices: np.ndarray | None = None  # None: 0..b-1
    device: str = "cpu"
    compile_s: float = 0.0
    run_s: float = 0.0
    notes: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        if self.indices is None:
            self.indices = np.arange(len(self.status), dtype=np.int64)

    def __len__(self) -> int:
        return len(self.status)


class EngineName(enum.StrEnum):
    """Which engine runs a sweep; AUTO picks the fastest one available (``mjxbite.engines.select``)."""

    AUTO = "auto"
    CPU = "cpu"  # C MuJoCo, multithreaded rollout: the reference
    MJX = "mjx"  # MJX-JAX, scenes without flex
    WARP = "warp"  # MuJoCo Warp (GPU)


class Tier(enum.StrEnum):
    """What holds the spoon and what the head is."""

    MOCAP = "mocap"  # kinematic spoon, soft head
    ARM = "arm"  # the spoon on the simulated arm, soft head
    RIGID = "rigid"  # kinematic spoon, rigid head proxy (no flex)


class Solver(enum.StrEnum):
    """MuJoCo's constraint solver."""

    CG = "CG"
    NEWTON = "Newton"


class Integrator(enum.StrEnum):
    """MuJoCo's integrator; AUTO: discrete for a soft head, implicitfast for a rigid one."""

    AUTO = "auto"
    DISCRETE = "discrete"
    EULER = "Euler"
    IMPLICITFAST = "implicitfast"


class TimingMode(enum.StrEnum):
    """How a plan times its moving segments (``mjxbite.trajectory.TrajectoryTiming``)."""

    SPEED = "speed"  # from peak speeds: longer moves take longer
    DURATION = "duration"  # every moving segment the same duration, as a scripted waypoint controller


class ExitPivot(enum.StrEnum):
    """The point the spoon rotates about from the entry angle to the exit angle, at exit depth e."""

    LIP_CENTRE = "lip_centre"  # the lips move least; the axis always passes through the lip centre
    SPOON_TIP = "spoon_tip"  # the tip holds still at depth e and the spoon sweeps through the lips
    TOOL_CENTRE = "tool_centre"  # a point on the axis ``exit_pivot_offset_mm`` behind the tip


class BiteMode(enum.StrEnum):
    """How the bite ends and the exit starts (``docs/trajectory.md``, "Closed-loop bite")."""

    OPEN_LOOP = "open_loop"  # the planned schedule; the bite is checked afterwards at a fixed step
    CLOSED_LOOP = "closed_loop"  # the jaw closes until the lips hold the spoon; the exit starts on detection


class ForceLimit(enum.StrEnum):
    """What the spoon does when the summed soft-tissue force passes ``timing.force_limit_n``."""

    OFF = "off"
    HOLD = "hold"  # the spoon holds its pose (its plan's clock stops) until the force falls below resume
    BACK_OFF = "back_off"  # ENTRY runs backwards (the spoon withdraws on its path), the exit pivot holds


class SettleMode(enum.StrEnum):
    """How the worlds of a batch simulate the settle, the steps where every world holds the same home pose
    (``mjxbite.engines.settle``)."""

    PER_WORLD = "per_world"  # every world simulates it itself, on its engine
    ONCE = "once"  # C MuJoCo simulates it once; every world starts from the settled state and its records


class ElasticModel(enum.StrEnum):
    """The soft tissue's element energy (MuJoCo's ``mjsFlex.elastic3d``).

    ``stvk``, Saint Venant-Kirchhoff, is MuJoCo's default: built from edge lengths, so an element's mirror
    image is as relaxed as the element, and one that closing the jaw crushes inside out can stay so.
    ``stable_neo_hookean`` (MuJoCo 4's experimental SNH) has a volume term that pushes an inverted element
    back: on the ICT scan no element stayed crushed (docs/head-model.md, "Known gaps"). Both give the same
    small-strain material (``SoftMaterial``'s Young's modulus and Poisson's ratio).
    """

    STVK = "stvk"
    STABLE_NEO_HOOKEAN = "stable_neo_hookean"


class SkinningRule(enum.StrEnum):
    """How the soft head is tied to its bones (``mjxbite.head.skinning``).

    ``contacts`` is the paper's eq. 1: each skull-flex contact at rest takes its nearest unused vertex,
    every tie of a bone an equal share of its stiffness. Where contacts crowd, the injective map reaches
    vertices 20-30 mm from the bone (the lower lip, on some builds), so how widely the jaw grips the lips
    is fTetWild's choice (docs/convergence.md). ``footprint`` ties the bone surface that lies in the
    tissue, each patch to a corner of the element it lies in (not injective), each tie's share of its
    bone's stiffness its patch's area: the same footprint and stiffness per area on every build.
    """

    CONTACTS = "contacts"
    FOOTPRINT = "footprint"


class SpoonKind(enum.StrEnum):
    """Which spoon the scene holds (``mjxbite.spoon.SPOONS``, ``docs/spoon.md``)."""

    BOX = "box"  # a solid 60 x 40 x 10 mm box bowl on a capsule handle: sharp side edges
    SOUP = "soup"  # an oval soup spoon: a 60 x 40 mm shell bowl, rounded rim, thin neck, handle


class Fidelity(enum.StrEnum):
    """How fine a soft head a sweep runs on (``mjxbite.presets.PRESETS``, ``docs/convergence.md``): each
    step finer costs more and moves the soft-tissue forces less."""

    PAPER = "paper"  # the paper's 342-vertex target (366 built): minutes on a laptop, for ranking bites
    FAST = "fast"  # the shipped reference head, lips at 7 mm, cavity ~12 mm (3,944 vertices)
    CONVERGED = "converged"  # the reference with its cavity refined to 9 mm (8,353 vertices)
    REFERENCE = "reference"  # the cavity refined to 7 mm as well (12,878 vertices): the check of converged


def values(choice: type[enum.StrEnum]) -> tuple[str, ...]:
    """The names a config key or a command-line flag accepts for ``choice``."""
    return tuple(member.value for member in choice)


def resolve_integrator(name: str, soft_head: bool) -> Integrator:
    """The integrator a scene gets: AUTO resolved, and the one rule checked (ValueError naming the fix).

    MuJoCo 4's implicitfast does not integrate flex elasticity: a soft head needs discrete (implicit in
    velocity) or Euler; a scene without flex takes implicitfast, which every engine (MJX too) runs and
    which damps the servos implicitly.
    """
    integrator = Integrator(name)
    if integrator is Integrator.AUTO:
        return Integrator.DISCRETE if soft_head else Integrator.IMPLICITFAST
    if soft_head and integrator is Integrator.IMPLICITFAST:
        raise ValueError(
            '"implicitfast" does not integrate flex elasticity in MuJoCo 4; use "discrete" (or "Euler" with '
            'a small timestep) for a soft head, or tier "rigid"'
        )
    return integrator
