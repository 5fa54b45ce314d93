"""Stability check of a built head: rest under gravity, then a jaw open-close cycle.

MuJoCo resets silently after some blow-ups (``mjWARN_BADQACC``), so a NaN check alone is not enough:
every warning counter is read as well.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass

import mujoco
import numpy as np

from mjxbite.head.build import FLEX_NAME, BuiltHead, HeadOptions, build_head, compile_model
from mjxbite.head.surface import HeadSurface
from mjxbite.head.tetra import signed_volumes

__all__ = ["CheckedHead", "HeadCheck", "build_checked_head", "check_head", "lip_gap_m"]

#: Bounds the default head must meet (and the test asserts).
MAX_REST_SAG_M = 0.010  # largest vertex displacement after 1 s at rest under gravity
MIN_LIP_OPENING_M = 0.005  # lip gap (open) minus lip gap (closed)


@dataclass(frozen=True)
class HeadCheck:
    """What ``python -m mjxbite.head check`` reports."""

    finite: bool
    warnings: dict[str, int]
    rest_sag_m: float
    rest_sag_at_m: tuple[float, float, float]  # where the vertex that sagged most started (mouth frame)
    lip_gap_rest_m: float
    lip_gap_closed_m: float
    lip_gap_open_m: float
    returned_m: float  # largest vertex distance from its post-settle position after the cycle
    #: Elements the jaw cycle left inside out that were not so at rest. Closing a mouth modelled open can
    #: crush an element at the mouth corners through itself, and under StVK it can stay so after the jaw
    #: reopens (about one ICT build in nine): the vertex is then millimetres to centimetres from where it
    #: belongs, with no force to return it. The Stable Neo-Hookean energy of new builds pushes it back.
    inverted_elements: int
    #: Elements inside out after the rest under gravity (a report, not a bound): a few slivers of a
    #: coarse mesh, 1-4 mm^3 where the median element is ~1400 mm^3, fold under their own weight and stay
    #: so, moving no vertex measurably (the return after the cycle shows it).
    inverted_at_rest: int
    #: Elements upright at rest that were inside out at some step of the jaw cycle (a report, not a
    #: bound): closing the ICT scan's jaw from 25 deg crushed 7-21 mouth-corner elements through
    #: themselves (2-12 with its mandible turned, none with the Stable Neo-Hookean energy), the shipped
    #: head none; most right themselves on reopening, ``inverted_elements`` are those that do not.
    crushed_in_cycle: int
    #: Rest volume of the largest element the cycle left inside out (0 if none): a sliver of 1-6 mm^3 at a
    #: sharp corner, or a mouth-corner element of 100-300 mm^3 (docs/head-model.md, "Known gaps").
    largest_inverted_m3: float
    steps_per_s: float

    def failures(self) -> list[str]:
        """The bounds this check misses, in words (empty when ``ok``)."""
        missed = {
            "not finite": not self.finite,
            f"warnings {sorted(self.warnings)}": bool(self.warnings),
            f"{self.inverted_elements} elements inverted by the jaw cycle": self.inverted_elements > 0,
            f"rest sag {1000 * self.rest_sag_m:.1f} mm": self.rest_sag_m >= MAX_REST_SAG_M,
            f"lip opening {1000 * (self.lip_gap_open_m - self.lip_gap_closed_m):.1f} mm": (
                self.lip_gap_open_m - self.lip_gap_closed_m <= MIN_LIP_OPENING_M
            ),
        }
        return [what for what, failed in missed.items() if failed]

    @property
    def ok(self) -> bool:
        return not self.failures()

    def as_dict(self) -> dict:
        return {**asdict(self), "ok": self.ok}


def lip_gap_m(data: mujoco.MjData, model: mujoco.MjModel, info: dict) -> float:
    """Mean height of the upper-lip vertices minus that of the lower-lip vertices."""
    adr = flex_vertex_adr(model)
    z = data.flexvert_xpos[adr : adr + info["nvertex"], 2]
    return float(np.mean(z[info["upper_lip_vertices"]]) - np.mean(z[info["lower_lip_vertices"]]))


def flex_vertex_adr(model: mujoco.MjModel) -> int:
    """First row of the head's vertices in ``data.flexvert_xpos``."""
    return int(model.flex_vertadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_FLEX, FLEX_NAME)])


def _element_volumes(model: mujoco.MjModel, vertices: np.ndarray) -> np.ndarray:
    """Signed volume of each head element over the head's ``vertices`` (n, 3)."""
    flex = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_FLEX, FLEX_NAME)
    start = model.flex_elemdataadr[flex]
    elements = model.flex_elem[start : start + 4 * model.flex_elemnum[flex]].reshape(-1, 4)
    return signed_volumes(vertices, elements)


def element_orientation(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """Sign of each head element's volume (+1 / -1) in the current pose."""
    return np.sign(_element_volumes(model, data.flexvert_xpos[flex_vertex_adr(model) :]))


def _warnings(data: mujoco.MjData) -> dict[str, int]:
    return {mujoco.mjtWarning(i).name: int(w.number) for i, w in enumerate(data.warning) if w.number}


def check_head(
    head: BuiltHead,
    *,
    rest_s: float = 1.0,
    move_s: float = 0.6,
    progress: Callable[[float], None] | None = None,
) -> HeadCheck:
    """Rest under gravity, close the jaw, open it fully, return to rest; measure and report."""
    import time

    model = compile_model(head.spec())
    data = mujoco.MjData(model)
    info = head.info
    adr = flex_vertex_adr(model)
    nvert = info["nvertex"]
    jaw = model.actuator("jaw").id
    rest = math.radians(info["rest_jaw_deg"])
    opened = math.radians(info["jaw_max_deg"])
    # The servo's command starts at the rest opening: ctrl 0 would mean "close" and pull the jaw shut
    # during the rest phase, which the sag measurement would then count as sag.
    data.ctrl[jaw] = rest
    mujoco.mj_forward(model, data)
    start = data.flexvert_xpos[adr : adr + nvert].copy()
    orientation = element_orientation(model, data)
    flipped_in_cycle = np.zeros(len(orientation), dtype=bool)
    gap_rest = lip_gap_m(data, model, info)

    dt = model.opt.timestep
    targets = [(rest, rest_s), (0.0, move_s), (opened, move_s), (rest, move_s)]
    total = sum(d for _, d in targets)
    gaps = []
    settled = start
    t0 = time.perf_counter()
    nstep = 0
    for target, duration in targets:
        begin = float(data.ctrl[jaw])
        steps = int(round(duration / dt))
        for k in range(steps):
            # A smooth ramp keeps the servo from kicking the soft tissue.
            s = (k + 1) / steps
            data.ctrl[jaw] = begin + (target - begin) * (3 * s * s - 2 * s * s * s)
            mujoco.mj_step(model, data)
            nstep += 1
            if gaps:  # the jaw cycle, after the rest
                flipped_in_cycle |= element_orientation(model, data) != orientation
        if target == rest and not gaps:
            settled = data.flexvert_xpos[adr : adr + nvert].copy()
            at_rest = element_orientation(model, data)
        gaps.append(lip_gap_m(data, model, info))
        if progress:
            progress(nstep * dt / total)
    elapsed = time.perf_counter() - t0
    final = data.flexvert_xpos[adr : adr + nvert]
    finite = bool(np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all())
    sag = np.linalg.norm(settled - start, axis=1)
    upright_at_rest = at_rest == orientation
    inverted = (element_orientation(model, data) != orientation) & upright_at_rest
    rest_volumes = np.abs(_element_volumes(model, start))
    return HeadCheck(
        finite=finite,
        warnings=_warnings(data),
        rest_sag_m=float(sag.max()),
        rest_sag_at_m=tuple(float(x) for x in start[int(np.argmax(sag))]),
        lip_gap_rest_m=gap_rest,
        lip_gap_closed_m=gaps[1],
        lip_gap_open_m=gaps[2],
        returned_m=float(np.max(np.linalg.norm(final - settled, axis=1))),
        inverted_elements=int(np.sum(inverted)),
        inverted_at_rest=int(np.sum(~upright_at_rest)),
        crushed_in_cycle=int(np.sum(flipped_in_cycle & upright_at_rest)),
        largest_inverted_m3=float(rest_volumes[inverted].max(initial=0.0)),
        steps_per_s=nstep / elapsed,
    )


@dataclass(frozen=True)
class CheckedHead:
    """A built head with its check, and how many builds it took to get it."""

    head: BuiltHead
    check: HeadCheck
    builds: int


def build_checked_head(
    surface: HeadSurface,
    options: HeadOptions | None = None,
    *,
    attempts: int = 3,
    progress: Callable[[str], None] | None = None,
) -> CheckedHead:
    """Build and check ``surface``, rebuilding while the check fails, at most ``attempts`` builds.

    fTetWild's mesh differs per build, and some builds fail a check that the next one passes (on the
    ICT scan built as before 2026-12-16: about one in eight crushed mouth-corner elements for good in
    the jaw cycle, and about as many with its mandible turned to the scan's opening; one in ~60 let an ear sag
    24 mm; the messy test scan: slivers at its lip corners; ``docs/head-model.md``).
    Returns the first head that passes, else the last one built, with its failed check: the caller
    decides what a failure means.
    """
    if attempts < 1:
        raise ValueError(f"attempts must be at least 1, got {attempts}")
    say = progress or (lambda _msg: None)
    for build in range(1, attempts + 1):
        head = build_head(surface, options, progress=progress)
        check = check_head(head)
        if check.ok:
            break
        say(f"build {build} of {attempts} failed its check ({', '.join(check.failures())})")
    return CheckedHead(head=head, check=check, builds=build)
