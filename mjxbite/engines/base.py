"""The engine interface: a batch of planned trajectories in, per-step traces and statuses out.

Every engine (cpu, mjx, warp) takes the same compiled :class:`~mjxbite.scene.Scene` and
:class:`~mjxbite.trajectory.TrajectoryBatch` and returns an :class:`~mjxbite.types.Batch` whose traces are made by
:func:`mjxbite.metrics.step_traces` from the per-step records of :mod:`mjxbite.readout` (computed over
every spoon-head contact, on the host or on the device), plus each trajectory's per-vertex impulse map,
so users read the same metric names whichever engine ran. Engines know nothing of HDF5.

Instability is labelled, never recorded as data: NaN/Inf in the readout, kinetic energy past
``MAX_KINETIC_ENERGY_J``, spoon-head penetration past ``MAX_PENETRATION_M``, MuJoCo warnings (C MuJoCo
silently resets after ``mjWARN_BADQACC``), buffer overflow on the GPU. A labelled trajectory keeps its
traces up to the failing step and zeros after it; the rest of the batch carries on.
"""

from __future__ import annotations

import abc
from collections.abc import Callable, Mapping

import numpy as np

from mjxbite.engines import bite_loop
from mjxbite.errors import Error
from mjxbite.metrics import step_traces
from mjxbite.readout import REDUCED, StepContacts, reduce_step
from mjxbite.scene import Scene
from mjxbite.schema import EVENT_NAMES, TRACE_FIELDS, Phase, Status
from mjxbite.trajectory import TrajectoryBatch
from mjxbite.types import Batch

__all__ = [
    "MAX_KINETIC_ENERGY_J",
    "MAX_PENETRATION_M",
    "Engine",
    "EngineError",
    "TraceBuffer",
    "apply_inputs",
    "check_loop",
    "CONTACT_FIELDS",
    "FLEX_CONTACT_FIELDS",
    "contact_normal_force",
    "contacts_in_problem",
    "loop_step",
    "mjdata_contacts",
    "probe_model_warnings",
    "readout_faults",
    "warning_message",
]

#: A 5 kg head moving as a whole at 3 m/s has ~22 J: far beyond anything a bite transfer does.
MAX_KINETIC_ENERGY_J = 20.0
#: The spoon sinking 15 mm into a contact means the contact solver has lost the plot.
MAX_PENETRATION_M = 0.015

Progress = Callable[[int], None]  # called with the number of world-steps just completed


class EngineError(Error, RuntimeError):
    """An engine cannot run this scene (the message names the unsupported feature)."""


def readout_faults(reduced: np.ndarray) -> tuple[np.ndarray, list[str]]:
    """First failing step per trajectory (-1 if none) and why, from reduced records (B, T, ncolumns)."""
    batch = reduced.shape[0]
    checks = (
        (
            "non-finite state (NaN/Inf)",
            (reduced[..., REDUCED["finite"]] < 0.5) | ~np.isfinite(reduced).all(axis=-1),
        ),
        ("kinetic energy blow-up", reduced[..., REDUCED["kinetic_energy_j"]] > MAX_KINETIC_ENERGY_J),
        ("penetration beyond bound", reduced[..., REDUCED["min_contact_dist_m"]] < -MAX_PENETRATION_M),
    )
    first = np.full(batch, -1, dtype=np.int64)
    why = [""] * batch
    for reason, bad in checks:
        hit = bad.any(axis=1)
        step = np.where(hit, bad.argmax(axis=1), -1)
        for b in np.flatnonzero(hit):
            if first[b] < 0 or step[b] < first[b]:
                first[b], why[b] = step[b], reason
    return first, why


def contact_normal_force(
    model, efc_force: np.ndarray, efc_address: np.ndarray, dim: np.ndarray
) -> np.ndarray:
    """The normal force (as ``mj_contactForce`` gives it) of contacts in the constraint problem whose rows
    start at ``efc_address`` (all >= 0) of ``efc_force``, their dimensions ``dim``."""
    import mujoco

    normal = np.zeros(len(efc_address))
    if model.opt.cone == mujoco.mjtCone.mjCONE_PYRAMIDAL:
        # A pyramidal contact's normal force is the sum of its 2 (dim - 1) edge forces (one row if dim 1).
        rows = np.where(dim > 1, 2 * (dim - 1), 1)
        for k in range(int(rows.max(initial=0))):
            use = k < rows
            normal[use] += efc_force[efc_address[use] + k]
    else:
        normal[:] = efc_force[efc_address]
    return normal


#: The ``MjData.contact`` fields a readout needs, with their shape per contact and dtype; the flex ones
#: only where the model has a flex (without one every contact's flex side is -1).
CONTACT_FIELDS: dict[str, tuple[tuple[int, ...], type]] = {
    "efc_address": ((), np.int32),
    "dim": ((), np.int32),
    "dist": ((), np.float64),
    "pos": ((3,), np.float64),
    "geom": ((2,), np.int32),
}
FLEX_CONTACT_FIELDS: dict[str, tuple[tuple[int, ...], type]] = {
    "flex": ((2,), np.int32),
    "elem": ((2,), np.int32),
    "vert": ((2,), np.int32),
}


def contacts_in_problem(
    model, fields: Mapping[str, np.ndarray], efc_force: np.ndarray, row_start: np.ndarray | None = None
) -> StepContacts:
    """The contacts of ``fields`` (``CONTACT_FIELDS``, and ``FLEX_CONTACT_FIELDS`` where present: arrays
    over contacts) that are in the constraint problem, with their normal force (as ``mj_contactForce``
    gives it). ``row_start``: each contact's first row in ``efc_force`` where that is not its
    ``efc_address`` (the contacts of several steps, their rows concatenated)."""
    # Only contacts in the constraint problem (efc_address >= 0) carry force; every engine counts those.
    keep = np.flatnonzero(fields["efc_address"] >= 0)
    start = fields["efc_address"] if row_start is None else row_start
    normal = contact_normal_force(model, efc_force, start[keep], fields["dim"][keep])
    no_flex = np.full((len(keep), 2), -1, dtype=np.int32)
    flex = {name: fields[name][keep] if name in fields else no_flex for name in FLEX_CONTACT_FIELDS}
    return StepContacts(
        normal_n=normal,
        dist_m=fields["dist"][keep],
        pos_m=fields["pos"][keep],
        geom=fields["geom"][keep],
        **flex,
    )


def mjdata_contacts(model, data) -> StepContacts:
    """Every contact of a C MuJoCo ``data`` with its normal force (as ``mj_contactForce`` gives it)."""
    con = data.contact
    fields = {name: getattr(con, name)[: data.ncon] for name in (*CONTACT_FIELDS, *FLEX_CONTACT_FIELDS)}
    return contacts_in_problem(model, fields, data.efc_force)


def reduce_mjdata(scene: Scene, data) -> tuple[np.ndarray, np.ndarray]:
    """The step record and per-vertex load of a C MuJoCo ``data`` (:func:`mjxbite.readout.reduce_step`)."""
    model = scene.model
    positions = data.flexvert_xpos[: model.flex_vertnum[0]] if model.nflex else None
    return reduce_step(mjdata_contacts(model, data), data.sensordata, scene.readout, positions)


def check_loop(scene: Scene, plan: TrajectoryBatch) -> None:
    """Refuse a plan whose bite mode does not match the scene's jaw, or whose per-trajectory jaw torque cap
    the jaw actuator cannot give (EngineError naming the fix)."""
    if plan.timing.closed_loop != (scene.jaw_law is not None):
        want = "a torque jaw" if plan.timing.closed_loop else "the jaw's position servo"
        raise EngineError(
            f"timing.bite_mode={plan.timing.bite_mode!r} needs {want}: build the scene with "
            "scene_from_config(cfg), or build_scene(..., jaw_torque_cap_nm=timing.jaw_torque_cap_nm) for "
            "a closed-loop bite"
        )
    if plan.jaw_torque_cap_nm is not None:
        # the torque jaw's ctrlrange is its actuator's forcerange (scene._torque_jaw)
        limit = -float(scene.model.actuator_ctrlrange[scene.jaw_actuator, 0])
        over = np.flatnonzero(plan.jaw_torque_cap_nm > limit)
        if over.size:
            i = int(over[0])
            raise EngineError(
                f"jaw_torque_cap_nm[{i}]={plan.jaw_torque_cap_nm[i]:g} exceeds the jaw actuator's torque "
                f"limit {limit:g} N m: lower the cap (e.g. optimize.jaw_torque_cap_nm's high bound)"
            )


def apply_inputs(scene: Scene, data, controls, row: int, step: int, reverse: bool = False) -> None:
    """Set C MuJoCo's inputs of trajectory ``row`` at plan step ``step`` (its clock): ctrl and the spoon's
    mocap target. ``reverse``: the clock runs backwards (``bite_loop.reversing``), so the arm's servo
    targets are those of the plan run backwards (``Controls.ctrl_reverse``, where the tier has them)."""
    backwards = reverse and controls.ctrl_reverse is not None
    data.ctrl[:] = (controls.ctrl_reverse if backwards else controls.ctrl)[row, step]
    if scene.mocap_id is not None:
        data.mocap_pos[scene.mocap_id] = controls.mocap_pos[row, step]
        data.mocap_quat[scene.mocap_id] = controls.mocap_quat[row, step]


def loop_step(
    scene: Scene,
    data,
    controls,
    row: int,
    loop: bite_loop.LoopPlan,
    state: bite_loop.LoopState,
    step: int,
    phase: np.ndarray,
) -> tuple[np.ndarray, np.ndarray | None, int]:
    """One C MuJoCo step of trajectory ``row`` at its clock, its loop a batch of one (``loop``, ``state``):
    the inputs (the closed-loop jaw's torque from the state), ``mj_step``, the step's record and
    per-vertex load, and the clock moved on (``bite_loop.advance``; ``phase`` is the row's plan phase).
    Returns the record, the load and the plan step the step ran at."""
    import mujoco

    clock = int(state.clock[0])
    apply_inputs(scene, data, controls, row, clock, bool(bite_loop.reversing(loop, state, phase[clock])[0]))
    target = controls.ctrl[row, clock : clock + 1, scene.jaw_actuator]
    law = scene.jaw_law
    if law is not None:
        jaw = np.array([data.qpos[law.qpos_adr]])
        data.ctrl[scene.jaw_actuator] = bite_loop.jaw_torque(loop, state, target, jaw)[0]
    mujoco.mj_step(scene.model, data)
    record, load = reduce_mjdata(scene, data)
    bite_loop.advance(
        loop,
        state,
        step,
        phase[clock : clock + 1],
        target,
        record[None, REDUCED["jaw_angle_rad"]],
        record[None, REDUCED["lip_force_n"]],
        record[None, REDUCED["lower_lip_force_n"]],
        record[None, REDUCED["soft_force_n"]],
    )
    return record, load, clock


#: What a user can do about a MuJoCo warning, where the warning alone does not say.
WARNING_FIXES = {
    "mjWARN_INERTIA": "the flex's implicit M+K solve did not converge: raise scene.iterations (a head "
    "refined past ~2,000 vertices needs 200, docs/convergence.md) or lower scene.timestep_s",
}


def _with_fixes(text: str, names: list[str]) -> str:
    fixes = [WARNING_FIXES[name] for name in names if name in WARNING_FIXES]
    return f"{text} ({'; '.join(fixes)})" if fixes else text


def warning_message(counts: np.ndarray, step: int) -> str:
    """The label of a trajectory whose MuJoCo warning counters (mjNWARNING,) rose at ``step``."""
    import mujoco

    names = [mujoco.mjtWarning(i).name for i in np.flatnonzero(counts)]
    return _with_fixes(f"MuJoCo warning {', '.join(names)} at step {step}", names)


def probe_model_warnings(scene: Scene, controls, steps: int = 2) -> str | None:
    """MuJoCo warnings C MuJoCo raises in the first ``steps`` steps of world 0, or None.

    Engines that raise no MuJoCo warnings (MuJoCo Warp) run this probe so that a model C MuJoCo rejects
    at once (e.g. ``mjWARN_INERTIA``: the M+K solve of a too stiff flex did not converge) is labelled,
    not simulated as if nothing were wrong.
    """
    import mujoco

    model = scene.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, scene.initial_state(), mujoco.mjtState.mjSTATE_FULLPHYSICS)
    for t in range(min(steps, controls.nstep)):
        apply_inputs(scene, data, controls, 0, t)
        mujoco.mj_step(model, data)
        names = [mujoco.mjtWarning(i).name for i, w in enumerate(data.warning) if w.number]
        if names:
            return _with_fixes(f"C MuJoCo raised {', '.join(names)} at step {t} on this model", names)
    return None


class TraceBuffer:
    """Full-length traces and per-vertex impulse maps for a batch, filled chunk by chunk."""

    def __init__(self, scene: Scene, plan: TrajectoryBatch) -> None:
        batch, nstep = plan.spoon_pos.shape[:2]
        self.scene = scene
        self.plan = plan
        self.traces = {
            name: np.zeros((batch, nstep, *shape), dtype) for name, (shape, dtype) in TRACE_FIELDS.items()
        }
        self.status = np.full(batch, int(Status.OK), dtype=np.int64)
        self.failed_step = np.full(batch, -1, dtype=np.int64)
        self.messages = [""] * batch
        surface = scene.readout.surface
        self.vertex_impulse = None if surface is None else np.zeros((batch, surface.nsurf))
        self.events: dict[str, np.ndarray] = {}

    def add(
        self, rows: np.ndarray | slice, start: int, reduced: np.ndarray, clock: np.ndarray | None = None
    ) -> None:
        """Store reduced records (b, t, ncolumns) of trajectories ``rows`` for steps ``start:start+t``.

        ``clock`` (b, t): the plan step each world ran at each step (``bite_loop``); None: the step.
        """
        stop = start + reduced.shape[1]
        idx = np.arange(self.status.size)[rows]
        if clock is None:
            planned, phase = self.plan.spoon_pos[rows, start:stop], self.plan.phase[rows, start:stop]
        else:
            planned, phase = self.plan.spoon_pos[idx[:, None], clock], self.plan.phase[idx[:, None], clock]
        chunk = step_traces(reduced, planned, phase)
        first, why = readout_faults(reduced)
        for name, values in chunk.items():
            self.traces[name][rows, start:stop] = values
        for k in np.flatnonzero(first >= 0):
            step = start + int(first[k])
            self.fail(int(idx[k]), step, Status.DIVERGED, f"{why[k]} at step {step}")

    def keep_plan_phase(self, rows: np.ndarray, start: int) -> None:
        """Give open-loop trajectories ``rows``, stopped at or after step ``start``, the plan's phases from
        there on (their other traces stay zero): a stopped trajectory shows the phases it would have run."""
        self.traces["phase"][rows, start:] = self.plan.phase[rows, start:]

    def add_vertex_load(self, rows: np.ndarray | slice, start: int, load_n: np.ndarray) -> None:
        """Accumulate per-vertex loads (b, t, nsurf) of steps ``start:start+t`` into the impulse maps.

        Padding steps (phase DONE) carry nothing, so a map does not depend on the batch it ran in.
        """
        stop = start + load_n.shape[1]
        live = self.traces["phase"][rows, start:stop] != int(Phase.DONE)
        self.vertex_impulse[rows] += np.einsum("bt,btv->bv", live, load_n) * self.plan.dt

    def add_vertex_impulse(self, impulse_n_s: np.ndarray) -> None:
        """Add impulse maps (B, nsurf) accumulated elsewhere (on the device) to the buffer's own (a shared
        settle's); failed rows stay NaN."""
        self.vertex_impulse += impulse_n_s

    def set_loop_outcome(
        self,
        loop,
        detect_step: np.ndarray,
        timed_out: np.ndarray,
        latched: np.ndarray,
        hold_torque: np.ndarray,
        held: np.ndarray,
    ) -> None:
        """Keep what the loop (``bite_loop``) did per trajectory as ``schema.EVENT_NAMES``; label "no bite".

        Only the parts that ran give events; what did not happen is NaN (no detection step without a
        bite, no hold torque where the jaw never latched).
        """
        if loop.closed_loop:
            detected = np.asarray(detect_step) >= 0
            self.events["bite_detect_step"] = np.where(detected, detect_step, np.nan)
            self.events["jaw_hold_torque_nm"] = np.where(latched, hold_torque, np.nan)
        if loop.force_limited:
            self.events["force_limit_hold_steps"] = np.asarray(held, np.float64)
        for row in np.flatnonzero(np.asarray(timed_out)):
            if self.status[row] == Status.OK:
                self.messages[row] = (
                    f"no bite: not detected within timing.bite_max_wait_s ({loop.max_wait_steps} steps) after "
                    "the closing ramp; the spoon exited anyway"
                )

    def fail(self, row: int, step: int, status: Status, message: str) -> None:
        """Label a trajectory and blank its traces from the failing step on (never keep garbage)."""
        if self.status[row] != Status.OK and self.failed_step[row] <= step:
            return
        self.status[row] = int(status)
        self.failed_step[row] = step
        self.messages[row] = message
        for name, values in self.traces.items():
            if name != "phase":
                values[row, step:] = 0
        if self.vertex_impulse is not None:
            self.vertex_impulse[row] = np.nan  # a bite that did not finish has no map

    def result(self, **kw) -> Batch:
        maps = {} if self.vertex_impulse is None else {"vertex_impulse_n_s": self.vertex_impulse}
        events = {name: self.events[name] for name in EVENT_NAMES if name in self.events}
        return Batch(
            self.traces, self.status, self.failed_step, self.messages, maps=maps, events=events, **kw
        )


class Engine(abc.ABC):
    """One way of simulating a batch. Subclasses register themselves in ``mjxbite.engines.ENGINES``."""

    name: str = ""

    @classmethod
    @abc.abstractmethod
    def unsupported(cls, scene: Scene) -> str | None:
        """Why this engine cannot run ``scene`` (None if it can). Cheap: no compilation."""

    @abc.abstractmethod
    def run(self, scene: Scene, plan: TrajectoryBatch, progress: Progress | None = None) -> Batch:
        """Simulate every trajectory of ``plan`` on ``scene``."""
