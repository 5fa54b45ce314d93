"""C MuJoCo, float64: the reference engine every other engine is compared against.

Two ways of stepping the same trajectories, bit for bit the same physics (:class:`CpuStepping`):

- ``batch`` (open-loop plans): ``mujoco.batch.Batch``, MuJoCo 4's persistent thread pool over many
  simulations of one model, steps every trajectory in rounds (:func:`round_steps`) with the inputs of
  the whole round given at once, in C, off the GIL. Each trajectory's state (``mjSTATE_INTEGRATION``, the
  warmstart included) stays in the batch between rounds. A round records the sensors and the contact
  count of every step; a trajectory without a contact in the round is reduced from its sensors alone,
  all steps at once (:func:`mjxbite.readout.sensor_records`). A scene without a flex steps its
  :class:`~mjxbite.scene.ContactSensorModel` instead, whose sensors list each head geom's spoon contacts:
  its contact steps are reduced from the recorded sensordata too (:func:`mjxbite.readout.
  contact_sensor_records`), so a rigid bite runs in C from start to end. A trajectory that touched the
  head in the round (without a flex: whose contacts overflowed a sensor's slots) goes back to the round's
  start and runs it again step by step on an ``MjData``, where every contact is read (``data.contact``
  has no batched view; the steps before its first contact keep the batch's records): a step only copies
  its raw contacts, and the round is reduced at once after it (:func:`mjxbite.readout.reduce_steps`), so
  that little of a step's time holds the GIL. It goes back to the batch after a round whose last
  ``ROUND_STEPS`` steps had no contact (without a flex: at once). Enough trajectories step in two
  groups that take turns (:meth:`_BatchedRun.run`): the batch steps one group's round on a helper thread
  while this one keeps the other's records, so no core waits for the Python. ``mujoco.rollout`` is not
  used: its state output has no warmstart, so a chunked rollout could not continue a trajectory bit for
  bit.
- ``per_step``: a thread pool runs one trajectory per task on its own ``MjData`` (``mj_step`` releases
  the GIL, the readout between steps holds it). Closed-loop and force-limited plans always run this way:
  their inputs depend on the previous step's record (``bite_loop``).

Either way every trajectory starts from the batch's ``settle.Start`` (t = 0, or after the shared
settle, ``timing.settle = "once"``: then bit for bit as if it had settled itself). A MuJoCo warning
(e.g. ``mjWARN_BADQACC``, after which C MuJoCo silently resets the state) labels exactly the trajectory
that raised it, at the step it fired: the batch stops a simulation whose warning counters rise, and each
``MjData`` path reads the counters after every step.
"""

from __future__ import annotations

import collections
import enum
import math
import os
import threading
import time
from collections.abc import Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass

import mujoco
import mujoco.batch
import numpy as np

from mjxbite.engines import bite_loop
from mjxbite.engines.base import (
    CONTACT_FIELDS,
    FLEX_CONTACT_FIELDS,
    Engine,
    Progress,
    TraceBuffer,
    check_loop,
    contacts_in_problem,
    loop_step,
    warning_message,
)
from mjxbite.engines.settle import INTEGRATION, Start, start_of
from mjxbite.readout import NREDUCED, contact_sensor_records, reduce_steps, sensor_records
from mjxbite.scene import Controls, Scene, controls_for
from mjxbite.schema import Status
from mjxbite.trajectory import TrajectoryBatch
from mjxbite.types import Batch

__all__ = ["CHUNK_STEPS", "RIGID_ROUND_STEPS", "ROUND_STEPS", "CpuEngine", "CpuStepping", "round_steps"]

#: Steps simulated between two reductions of the readout on the per-step path (bounds memory per worker).
CHUNK_STEPS = 500
#: What a batched round records of the trajectories of one rollout call (their sensordata), at most, unless
#: that is fewer than ``4 x threads`` trajectories; a round of more calls the batch several times. Bounds
#: memory where contact sensors make a step's sensordata long (the rigid tier's: 584 values).
ROLLOUT_BYTES = 64 * 2**20
#: Steps of one round of the batched path on a model with a flex: a trajectory that touches the head
#: re-runs at most this many steps (measured: one re-run per bite, 2.3% of the steps of two SHORT_TIMING
#: bites).
ROUND_STEPS = 50
#: The same without a flex (the rigid tier): its contacts come from sensors, so a round re-runs only where
#: they overflow, and its steps take microseconds, not milliseconds, so the round's Python (the inputs, the
#: records, the reduction: ~1-9 ms for 64 trajectories) is spread over more of them.
RIGID_ROUND_STEPS = 500

_TIME = mujoco.mjtState.mjSTATE_TIME


def _windows(first: int, nstep: int, size: int) -> list[tuple[int, int]]:
    """Windows of ``size`` steps on the grid of multiples of ``size`` up to ``nstep``, the first starting
    at ``first`` (after a shared settle): the same windows, hence the same sums, whatever came before."""
    edges = [first, *range((first // size + 1) * size, nstep, size), nstep]
    return [(a, b) for a, b in zip(edges[:-1], edges[1:], strict=True) if a < b]


def round_steps(model: mujoco.MjModel) -> int:
    """Steps of one round of the batched path on ``model``: ``ROUND_STEPS``, or ``RIGID_ROUND_STEPS``
    without a flex."""
    return ROUND_STEPS if model.nflex else RIGID_ROUND_STEPS


class CpuStepping(enum.StrEnum):
    """How the cpu engine steps an open-loop plan (closed-loop plans always run ``per_step``)."""

    BATCH = "batch"  # mujoco.batch rounds in C; contact rounds step by step
    PER_STEP = "per_step"  # one Python thread per trajectory, every step from Python


class CpuEngine(Engine):
    """Multithreaded C MuJoCo over the batch."""

    name = "cpu"

    def __init__(self, workers: int = 0, stepping: CpuStepping | str = CpuStepping.BATCH) -> None:
        self.workers = workers or os.cpu_count() or 1
        self.stepping = CpuStepping(stepping)

    @classmethod
    def unsupported(cls, scene: Scene) -> str | None:
        return None

    def run(self, scene: Scene, plan: TrajectoryBatch, progress: Progress | None = None) -> Batch:
        t0 = time.perf_counter()
        check_loop(scene, plan)
        controls = controls_for(scene, plan)
        buffer = TraceBuffer(scene, plan)
        loop = bite_loop.LoopPlan.of(plan, scene.jaw_law)
        start = start_of(scene, plan, controls)
        stepping = CpuStepping.PER_STEP if loop.active else self.stepping
        if start.apply(buffer, loop.active):
            if progress:
                progress(controls.batch_size * start.step)
            if stepping == CpuStepping.PER_STEP:
                self._run_per_step(scene, controls, start, buffer, loop, progress)
            else:
                _BatchedRun(scene, controls, start, buffer, self.workers, progress).run()
        elif progress:
            progress(controls.batch_size * controls.nstep)
        sensors = stepping == CpuStepping.BATCH and scene.contact_sensor_model is not None
        how = f"{stepping}, contacts from sensors" if sensors else str(stepping)
        return buffer.result(run_s=time.perf_counter() - t0, device=f"cpu ({self.workers} threads, {how})")

    def _run_per_step(
        self,
        scene: Scene,
        controls: Controls,
        start: Start,
        buffer: TraceBuffer,
        loop: bite_loop.LoopPlan,
        progress: Progress | None,
    ) -> None:
        lock = threading.Lock()
        states = [None] * controls.batch_size

        def one(row: int) -> None:
            states[row] = self._simulate(scene, controls, start, row, buffer, lock, loop, progress)

        with ThreadPoolExecutor(max_workers=self.workers) as pool:
            list(pool.map(one, range(controls.batch_size)))

        def gather(name: str) -> np.ndarray:
            return np.concatenate([getattr(state, name) for state in states])

        buffer.set_loop_outcome(
            loop,
            detect_step=gather("detect_step"),
            timed_out=gather("timed_out"),
            latched=gather("latched"),
            hold_torque=gather("hold_torque"),
            held=gather("held"),
        )

    @staticmethod
    def _simulate(
        scene: Scene,
        controls: Controls,
        start: Start,
        row: int,
        buffer: TraceBuffer,
        lock: threading.Lock,
        loop: bite_loop.LoopPlan,
        progress: Progress | None,
    ) -> bite_loop.LoopState:
        """Simulate trajectory ``row`` from ``start``, its inputs taken at its clock (``bite_loop``);
        returns the loop's final state (a batch of one)."""
        model = scene.model
        data = mujoco.MjData(model)
        mujoco.mj_setState(model, data, start.state, INTEGRATION)
        warnings = data.warning.number  # a live view: read after every step at the cost of one call
        nstep = controls.nstep
        state = start.loop.copy()
        row_loop = loop.world(row)
        phase = buffer.plan.phase[row]
        chunk = min(CHUNK_STEPS, nstep)
        records = np.empty((1, chunk, NREDUCED))
        clocks = np.empty((1, chunk), dtype=np.int64)
        loads = (
            None if buffer.vertex_impulse is None else np.empty((1, chunk, buffer.vertex_impulse.shape[1]))
        )
        for first, stop in _windows(start.step, nstep, CHUNK_STEPS):
            failed = None
            for t in range(first, stop):
                records[0, t - first], load, clocks[0, t - first] = loop_step(
                    scene, data, controls, row, row_loop, state, t, phase
                )
                if loads is not None:
                    loads[0, t - first] = load
                if warnings.any():
                    failed = t
                    break
            end = stop if failed is None else failed + 1
            with lock:
                rows = np.array([row])
                buffer.add(rows, first, records[:, : end - first], clocks[:, : end - first])
                if loads is not None:
                    buffer.add_vertex_load(rows, first, loads[:, : end - first])
                if failed is not None:
                    buffer.fail(row, failed, Status.WARNING, warning_message(data.warning.number, failed))
            if progress:
                progress(end - first)
            if failed is not None or buffer.status[row] != Status.OK:
                if not loop.active:
                    buffer.keep_plan_phase(np.array([row]), first)
                if progress:
                    progress(nstep - end)
                return state
        return state


class _BatchedRun:
    """One open-loop batch on ``mujoco.batch`` (see the module docstring): rounds of :func:`round_steps`."""

    def __init__(
        self,
        scene: Scene,
        controls: Controls,
        start: Start,
        buffer: TraceBuffer,
        workers: int,
        progress: Progress | None,
    ) -> None:
        twin = scene.contact_sensor_model
        # Without a flex, the model whose sensors reduce the contacts: the same physics, bit for bit.
        model = self.model = scene.model if twin is None else twin.model
        self.sensors = None if twin is None else twin.sensors
        self.scene, self.controls, self.buffer, self.progress = scene, controls, buffer, progress
        self.workers, self.first = workers, start.step
        data = mujoco.MjData(model)
        mujoco.mj_setState(model, data, start.state, INTEGRATION)
        self.batch = mujoco.batch.Batch(model, nsim=controls.batch_size, nthread=workers)
        self.batch.state[:] = start.state
        self.mocap0 = (data.mocap_pos.copy(), data.mocap_quat.copy())
        self.control_spec = mujoco.mjtState.mjSTATE_CTRL
        if scene.mocap_id is not None:
            self.control_spec |= mujoco.mjtState.mjSTATE_MOCAP_POS | mujoco.mjtState.mjSTATE_MOCAP_QUAT
        # Whether a trajectory steps in the batch (no contact in its last round) or on an MjData.
        self.in_batch = np.ones(controls.batch_size, dtype=bool)
        self.stopped = np.zeros(controls.batch_size, dtype=bool)  # failed: steps no more
        # The sensordata of the steps before a round's first contact, by trajectory, for its MjData round.
        self.contact_free_start: dict[int, np.ndarray] = {}
        self.local = threading.local()
        # The trace buffer and `stopped` are written from the MjData rounds' threads too.
        self.lock = threading.Lock()
        self.record_memory: dict = {}  # by record item and memory: a flat array (_records)

    def run(self) -> None:
        """Every round of every trajectory, in groups that take turns in the batch (:meth:`_groups`): one
        group steps while this thread keeps the records of the other, so that no core waits for the
        Python; at most two groups are under way (one on one thread), each with its own record memory."""
        waiting, under_way = collections.deque(self._groups()), collections.deque()
        # One thread steps and keeps in turn (the Python may not take a second core).
        free_memory = [1, 0] if self.workers > 1 else [0]
        with (
            ThreadPoolExecutor(max_workers=self.workers) as pool,
            ThreadPoolExecutor(max_workers=1) as stepper,
        ):
            self.pool, self.stepper = pool, stepper  # the MjData rounds; the batch's calls, in turn
            while waiting or under_way:
                while waiting and free_memory:
                    # first, so that its first call steps while the group under way is kept
                    memory = free_memory.pop()
                    under_way.appendleft((self._rounds(waiting.popleft(), memory), memory))
                rounds, memory = under_way.popleft()
                if next(rounds, None) is None:  # done
                    free_memory.append(memory)
                else:  # its next round is launched (the first: it just started)
                    under_way.append((rounds, memory))

    def _groups(self) -> list[np.ndarray]:
        """The trajectories split into groups, each stepped in one call into the batch a round: as many as
        half of ``ROLLOUT_BYTES`` of records allows, and two where there are enough for both to keep every
        thread busy."""
        rows = np.arange(self.controls.batch_size)
        steps = round_steps(self.scene.model)
        fit = ROLLOUT_BYTES // 2 // (steps * self.model.nsensordata * 8)
        per_call = max(4 * self.workers, fit // self.workers * self.workers)
        count = max(1, -(-len(rows) // per_call))
        if self.workers > 1 and len(rows) >= 8 * self.workers:
            count = max(count, 2)
        return np.array_split(rows, count)

    def _rounds(self, group: np.ndarray, memory: int) -> Iterator[bool]:
        """Step ``group`` round by round; yields each time its batch call is launched (its records to be
        kept at the next turn), recording into ``memory`` (0 or 1)."""
        nstep = self.controls.nstep
        member = np.zeros(self.controls.batch_size, dtype=bool)
        member[group] = True
        for start, stop in _windows(self.first, nstep, round_steps(self.scene.model)):
            live = member & ~self.stopped
            in_batch = live & self.in_batch  # before an MjData round of this round can change it
            # The MjData rounds run on the pool while the batch steps the others (it releases the GIL),
            # so that a trajectory in contact never leaves a core idle.
            pending = [
                self.pool.submit(self._mjdata_round, row, start, stop)
                for row in np.flatnonzero(live & ~in_batch)
            ]
            call = self._launch(np.flatnonzero(in_batch), start, stop, memory)
            yield True
            touched = self._keep(call, start, stop)
            pending += [self.pool.submit(self._mjdata_round, row, start, stop) for row in touched]
            for future in pending:
                future.result()
            with self.lock:  # the other group's MjData rounds may be writing the buffer
                newly_stopped = live & (self.stopped | (self.buffer.status != Status.OK))
                self.buffer.keep_plan_phase(np.flatnonzero(newly_stopped), start)
                self.stopped |= newly_stopped
            if self.progress:
                self.progress(int(live.sum()) * (stop - start))
                self.progress(int(newly_stopped.sum()) * (nstep - stop))

    def _records(self, nrow: int, nstep: int, memory: int) -> dict:
        """Arrays for what a round records of every step (sensordata, ncon, time) of ``nrow`` trajectories
        over ``nstep`` steps, by record item: views of the same ``memory`` for every call of a group (fresh
        arrays would cost the page faults of writing them anew)."""
        out = {}
        for item, shape, dtype in (
            ("sensordata", (self.model.nsensordata,), np.float64),
            ("ncon", (), np.int32),
            (_TIME, (1,), np.float64),
        ):
            size, key = nrow * nstep * math.prod(shape), (item, memory)
            if self.record_memory.get(key, np.zeros(0)).size < size:
                self.record_memory[key] = np.empty(size, dtype)
            out[item] = self.record_memory[key][:size].reshape(nrow, nstep, *shape)
        return out

    def _inputs(self, rows: np.ndarray, start: int, stop: int) -> np.ndarray:
        """The round's inputs of trajectories ``rows`` as ``control_spec`` vectors (n, steps, ncontrol)."""
        controls, mocap_id = self.controls, self.scene.mocap_id
        parts = [controls.ctrl[rows, start:stop]]
        if mocap_id is not None:
            shape = (len(rows), stop - start)
            pos = np.broadcast_to(self.mocap0[0], (*shape, *self.mocap0[0].shape)).copy()
            quat = np.broadcast_to(self.mocap0[1], (*shape, *self.mocap0[1].shape)).copy()
            pos[:, :, mocap_id] = controls.mocap_pos[rows, start:stop]
            quat[:, :, mocap_id] = controls.mocap_quat[rows, start:stop]
            parts += [pos.reshape(*shape, -1), quat.reshape(*shape, -1)]
        return np.concatenate(parts, axis=-1)

    def _launch(self, rows: np.ndarray, start: int, stop: int, memory: int) -> _Call:
        """Start stepping ``rows`` through the round in the batch, on the stepper thread."""
        batch = self.batch
        # Before the call: an idle stepper starts it at once.
        saved, warnings_before = batch.state[rows].copy(), batch.warning[rows, :, 1].copy()
        records = None
        if rows.size:
            out = self._records(len(rows), stop - start, memory)
            records = self.stepper.submit(
                batch.rollout,
                stop - start,
                control=self._inputs(rows, start, stop),
                control_spec=int(self.control_spec),
                record=tuple(out),
                ids=rows,
                out=out,
            )
        return _Call(rows, saved, warnings_before, records)

    def _keep(self, call: _Call, start: int, stop: int) -> np.ndarray:
        """Keep the records of a launched round's trajectories that need no MjData round (no contact, or
        without a flex every contact in the sensors' slots); returns the others, set back to the round's
        start for an MjData round."""
        if call.records is None:
            return call.rows
        batch, buffer = self.batch, self.buffer
        rows, saved, warnings_before = call.rows, call.saved, call.warnings_before
        out = call.records.result()
        if self.sensors is None:
            touched = out["ncon"].any(axis=1)
            records = sensor_records(out["sensordata"][~touched], self.scene.readout)
        else:
            every, fits = contact_sensor_records(out["sensordata"], self.scene.readout, self.sensors)
            touched = ~fits.all(axis=1)
            records = every[~touched]
        batch.state[rows[touched]] = saved[touched]
        self.in_batch[rows[touched]] = False
        for k in np.flatnonzero(touched):
            # Its MjData round takes the records of the steps before its first contact from here.
            first = int(np.argmax(out["ncon"][k] > 0))
            self.contact_free_start[int(rows[k])] = out["sensordata"][k, :first].copy()
        free = ~touched
        warned = (batch.warning[rows[free], :, 1] > warnings_before[free]).any(axis=1)
        # A simulation stops at the step its warning fired; its later records repeat that step's.
        clock = out[_TIME][free, :, 0]
        stalled = np.diff(clock, axis=1) == 0  # no column in a round of one step
        first_stall = stalled.argmax(axis=1) if stalled.shape[1] else np.zeros(len(clock), dtype=np.int64)
        last = np.where(stalled.any(axis=1), first_stall, stop - start - 1)
        ok = np.flatnonzero(~warned)
        with self.lock:
            buffer.add(rows[free][ok], start, records[ok])
            for k in np.flatnonzero(warned):
                row, end = int(rows[free][k]), int(last[k]) + 1
                buffer.add(np.array([row]), start, records[k : k + 1, :end])
                counts = batch.warning[row, :, 1] - warnings_before[free][k]
                buffer.fail(row, start + end - 1, Status.WARNING, warning_message(counts, start + end - 1))
                self.stopped[row] = True
        return rows[touched]

    def _mjdata_round(self, row: int, start: int, stop: int) -> None:
        """Step trajectory ``row`` through the round on this thread's ``MjData``, reading every contact."""
        scene, buffer, model = self.scene, self.buffer, self.model
        data = getattr(self.local, "data", None)
        if data is None:
            data = self.local.data = mujoco.MjData(model)
        state = self.batch.state[row]
        mujoco.mj_setState(model, data, state, INTEGRATION)
        warnings = data.warning.number
        warnings[:] = 0  # this MjData last ran another trajectory; a failed one never continues
        # Comparing the counters' bytes costs a tenth of warnings.any(), and the loop holds the GIL.
        no_warning = warnings.tobytes()
        inputs = self._inputs(np.array([row]), start, stop)[0]
        spec = int(self.control_spec)
        log = _RoundLog(scene, model, stop - start)
        # A trajectory that touched the head in this round's batch call has the records of the steps before
        # its first contact from there: they are stepped again, not read.
        contact_free = self.contact_free_start.pop(row, np.zeros((0, model.nsensordata)))
        log.sensordata[: len(contact_free)] = contact_free
        failed = None
        for k in range(stop - start):
            mujoco.mj_setState(model, data, inputs[k], spec)
            mujoco.mj_step(model, data)
            if k >= len(contact_free):
                log.record(data, k)
            if warnings.tobytes() != no_warning:
                failed = start + k
                break
        end = stop if failed is None else failed + 1
        records, loads = log.reduce(end - start)
        rows = np.array([row])
        with self.lock:
            buffer.add(rows, start, records[None])
            if buffer.vertex_impulse is not None:
                buffer.add_vertex_load(rows, start, loads[None])
            if failed is not None:
                buffer.fail(row, failed, Status.WARNING, warning_message(warnings, failed))
                self.stopped[row] = True
        if failed is not None:
            return
        mujoco.mj_getState(model, data, state, INTEGRATION)
        # Back to the batch after ROUND_STEPS steps without contact (a whole round of a model with a flex):
        # a trajectory that touches again soon costs the batch a round it steps again, less than an MjData's.
        # With contact sensors the batch reads contacts too: back at once (only an overflow came here).
        self.in_batch[row] = self.sensors is not None or not log.contact_in_last(ROUND_STEPS)


@dataclass(frozen=True)
class _Call:
    """A round of trajectories ``rows`` launched in the batch: their states and warning counts before it,
    and its records to come (None for no rows)."""

    rows: np.ndarray
    saved: np.ndarray
    warnings_before: np.ndarray
    records: Future | None


class _RoundLog:
    """What an MjData round keeps of each step: the sensors, the flex's vertex positions and the raw
    contacts, copied step by step and reduced once after the round (:func:`mjxbite.readout.reduce_steps`),
    so that the Python work of a step, which holds the GIL while the other threads step, stays small."""

    def __init__(self, scene: Scene, model: mujoco.MjModel, nstep: int) -> None:
        self.model, self.readout = model, scene.readout
        self.sensordata = np.empty((nstep, model.nsensordata))
        self.nvert = int(model.flex_vertnum[0]) if model.nflex else 0
        loads = model.nflex > 0 and scene.readout.surface is not None
        self.vertex_pos = np.empty((nstep, self.nvert, 3)) if loads else None
        kept = {**CONTACT_FIELDS, **(FLEX_CONTACT_FIELDS if model.nflex else {})}
        # Each field's parts start with an empty array of its shape, so a round without contacts concatenates.
        self.fields = {name: [np.zeros((0, *shape), dtype)] for name, (shape, dtype) in kept.items()}
        self.efc_force = [np.zeros(0)]
        self.steps: list[int] = []  # the steps with contacts ...
        self.ncon: list[int] = []  # ... and how many each had

    def contact_in_last(self, nstep: int) -> bool:
        """Whether any of the round's last ``nstep`` steps had a contact."""
        return bool(self.steps) and self.steps[-1] >= len(self.sensordata) - nstep

    def record(self, data: mujoco.MjData, k: int) -> None:
        """Keep step ``k`` of the round (``data`` just stepped)."""
        self.sensordata[k] = data.sensordata
        if self.vertex_pos is not None:
            self.vertex_pos[k] = data.flexvert_xpos[: self.nvert]
        if data.ncon:
            con = data.contact
            for name, parts in self.fields.items():
                parts.append(getattr(con, name).copy())
            self.efc_force.append(data.efc_force.copy())
            self.steps.append(k)
            self.ncon.append(data.ncon)

    def reduce(self, nstep: int) -> tuple[np.ndarray, np.ndarray]:
        """The records (nstep, ``NREDUCED``) and per-vertex loads (nstep, nsurf) of the round's first
        ``nstep`` steps, all recorded."""
        raw = {name: np.concatenate(parts) for name, parts in self.fields.items()}
        nefc = np.array([len(force) for force in self.efc_force[1:]], dtype=np.int64)
        # each contact's rows in the round's efc_force: its address in its step's rows, after earlier steps'
        address = raw["efc_address"] + np.repeat(np.cumsum(nefc) - nefc, self.ncon)
        contacts = contacts_in_problem(self.model, raw, np.concatenate(self.efc_force), address)
        keep = np.flatnonzero(raw["efc_address"] >= 0)
        step = np.repeat(np.array(self.steps, dtype=np.int64), self.ncon)[keep]
        positions = None if self.vertex_pos is None else self.vertex_pos[:nstep]
        # the scene's own sensors: a twin's contact slots are not part of the record
        sensordata = self.sensordata[:nstep, : self.readout.sensors.nsensordata]
        return reduce_steps(contacts, step, sensordata, self.readout, positions)
