"""The engine interface: a batch of planned trajectories in, per-step traces and statuses out.

Every engine (cpu, mjx, warp) takes the same compiled :class:`~mjxbite.scene.Scene` and
:class:`~mjxbite.trajectory.TrajectoryBatch` and returns an :class:`EngineResult` whose traces are made by
:func:`mjxbite.metrics.step_traces` from the per-step records of :func:`mjxbite.metrics.reduce_readout`
(computed on the host, or on the device by MuJoCo Warp), so users read the same metric names whichever
engine ran. Engines know nothing of HDF5.

Instability is labelled, never recorded as data: NaN/Inf in the readout, kinetic energy past
``MAX_KINETIC_ENERGY_J``, spoon-head penetration past ``MAX_PENETRATION_M``, MuJoCo warnings (C MuJoCo
silently resets after ``mjWARN_BADQACC``), buffer overflow on the GPU. A labelled trajectory keeps its
traces up to the failing step and zeros after it; the rest of the batch carries on.
"""

from __future__ import annotations

import abc
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from mjxbite.metrics import REDUCED, reduce_readout, step_traces
from mjxbite.scene import Scene
from mjxbite.schema import TRACE_FIELDS, Status
from mjxbite.trajectory import TrajectoryBatch

__all__ = [
    "MAX_KINETIC_ENERGY_J",
    "MAX_PENETRATION_M",
    "Engine",
    "EngineError",
    "EngineResult",
    "TraceBuffer",
    "apply_inputs",
    "probe_model_warnings",
    "readout_faults",
]

#: A 5 kg head moving as a whole at 3 m/s has ~22 J: far beyond anything a bite transfer does.
MAX_KINETIC_ENERGY_J = 20.0
#: The spoon sinking 15 mm into a contact means the contact solver has lost the plot.
MAX_PENETRATION_M = 0.015

Progress = Callable[[int], None]  # called with the number of world-steps just completed


class EngineError(RuntimeError):
    """An engine cannot run this scene (the message names the unsupported feature)."""


@dataclass
class EngineResult:
    """Traces (``schema.TRACE_FIELDS``, each (B, T, ...)) and one status per trajectory."""

    traces: dict[str, np.ndarray]
    status: np.ndarray
    failed_step: np.ndarray
    messages: list[str]
    compile_s: float = 0.0
    run_s: float = 0.0
    device: str = "cpu"
    notes: list[str] = field(default_factory=list)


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


def apply_inputs(scene: Scene, data, controls, row: int, step: int) -> None:
    """Set C MuJoCo's inputs of trajectory ``row`` at ``step``: ctrl and the spoon's mocap target."""
    data.ctrl[:] = controls.ctrl[row, step]
    if scene.mocap_id is not None:
        data.mocap_pos[scene.mocap_id] = controls.mocap_pos[row, step]
        data.mocap_quat[scene.mocap_id] = controls.mocap_quat[row, step]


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
            return f"C MuJoCo raised {', '.join(names)} at step {t} on this model"
    return None


class TraceBuffer:
    """Full-length traces for a batch, filled chunk by chunk from sensordata."""

    def __init__(self, scene: Scene, plan: TrajectoryBatch) -> None:
        batch, nstep = plan.spoon_pos.shape[:2]
        self.scene = scene
        self.plan = plan
        self.layout = scene.layout
        self.traces = {
            name: np.zeros((batch, nstep, *shape), dtype) for name, (shape, dtype) in TRACE_FIELDS.items()
        }
        self.status = np.full(batch, int(Status.OK), dtype=np.int64)
        self.failed_step = np.full(batch, -1, dtype=np.int64)
        self.messages = [""] * batch

    def add(self, rows: np.ndarray | slice, start: int, reduced: np.ndarray) -> None:
        """Store reduced records (b, t, ncolumns) of trajectories ``rows`` for steps ``start:start+t``."""
        stop = start + reduced.shape[1]
        chunk = step_traces(reduced, self.plan.spoon_pos[rows, start:stop], self.plan.phase[rows, start:stop])
        first, why = readout_faults(reduced)
        idx = np.arange(self.status.size)[rows]
        for name, values in chunk.items():
            self.traces[name][rows, start:stop] = values
        for k in np.flatnonzero(first >= 0):
            step = start + int(first[k])
            self.fail(int(idx[k]), step, Status.DIVERGED, f"{why[k]} at step {step}")

    def add_sensordata(self, rows: np.ndarray | slice, start: int, sensordata: np.ndarray) -> None:
        """Reduce sensordata (b, t, nsensordata) on the host and store it (see :meth:`add`)."""
        self.add(rows, start, reduce_readout(sensordata, self.layout, self.scene.lip_zone_depth_m))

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

    def result(self, **kw) -> EngineResult:
        return EngineResult(self.traces, self.status, self.failed_step, self.messages, **kw)


class Engine(abc.ABC):
    """One way of simulating a batch. Subclasses register themselves in ``mjxbite.engines.ENGINES``."""

    name: str = ""

    @classmethod
    @abc.abstractmethod
    def unsupported(cls, scene: Scene) -> str | None:
        """Why this engine cannot run ``scene`` (None if it can). Cheap: no compilation."""

    @abc.abstractmethod
    def run(self, scene: Scene, plan: TrajectoryBatch, progress: Progress | None = None) -> EngineResult:
        """Simulate every trajectory of ``plan`` on ``scene``."""
