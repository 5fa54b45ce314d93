"""MuJoCo Warp: the whole batch as ``nworld`` worlds on one GPU (or Warp's CPU device, slowly).

One ``put_model`` per scene; the per-step inputs of every trajectory (ctrl, spoon mocap pose) live on the
device as (ntraj, T, ...) arrays, read at each world's trajectory and clock, so one captured CUDA graph
(inputs -> ``mjw.step`` -> readout -> clocks -> retire and refill) is replayed chunk by chunk with no host
round trip per step, until every world is idle. ``worlds`` below the trajectory count retire and refill
(``warp_kernels``): no world steps DONE padding while the queue still holds trajectories. Every world
starts from the batch's ``settle.Start`` (t = 0, or after a shared settle simulated once on C MuJoCo:
``timing.settle``).
Each step, every contact of the device's contact pool is reduced on the device to the small per-step
record of :mod:`mjxbite.readout` (f_t, soft-tissue and bone forces, lip force, per-vertex load peaks,
the fault checks' inputs; ``warp_kernels``), and the per-vertex loads are added to each world's impulse
map there. Records go into a device ring of two halves of ``chunk_steps`` steps: while the GPU fills one
half, the other is copied asynchronously into pinned host memory, where :mod:`mjxbite.metrics` turns it
into traces exactly as for every other engine, so the host's work stays off the GPU's critical path.

Kernel compilation: Warp compiles one module at a time, when a kernel is first launched, and MuJoCo Warp
makes many kernels per model (420 s for the soft head on an H100, one module after another). Before the
first step the engine walks one step with launches recorded but not run, then compiles every module
that step needs in parallel (``precompile_workers`` threads); the cache (``~/.cache/warp``) makes later
runs load in seconds.

Solver and integrator: use ``discrete`` + CG. On MuJoCo Warp 4.0.0 elastic flex gave NaN from the first
step with Newton, and by step 100 with Euler, where C MuJoCo stayed finite (``docs/equivalence.md``).
Contact and constraint buffers hold ``contacts_per_world`` contacts a world (the shipped scenes make at
most ~60 spoon-head contacts); any world that overflows them is labelled OVERFLOW, never truncated
(overflow can silently turn into NaN otherwise).
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from mjxbite.engines.base import (
    Engine,
    EngineError,
    Progress,
    TraceBuffer,
    probe_model_warnings,
)
from mjxbite.engines.bite_loop import LoopPlan
from mjxbite.engines.settle import Start, initial_start, start_of
from mjxbite.scene import Controls, Scene, controls_for
from mjxbite.schema import Phase, Status
from mjxbite.trajectory import TrajectoryBatch
from mjxbite.types import Batch

if TYPE_CHECKING:  # mujoco_warp is an optional dependency (the gpu extra), imported where it runs
    import mujoco_warp

__all__ = ["WarpEngine"]


def _buffer_overflows(kind):
    """The overflow bits that mean a buffer was too small (contacts, constraints, sensor matches)."""
    names = (
        "NEFC",
        "NJMAX_NNZ",
        "BROADPHASE",
        "NARROWPHASE",
        "CCD",
        "HFIELD",
        "CONTACT_MATCH",
        "NVMAX",
        "EPA_HORIZON",
    )
    mask = kind.NONE
    for name in names:
        mask |= getattr(kind, name)
    return mask


#: Host bytes per nv² that MuJoCo Warp 4.0.0's ``put_model`` peaks at: it builds ``np.triu_indices(nv)``
#: (two int64 arrays of nv(nv+1)/2) and a bodies-by-dofs table. Measured: killed for want of memory at
#: 23.7 GB on a 23 GB machine at nv 38,634 (the 12,878-vertex cavity head; 16 nv² = 23.9 GB), and
#: "Unable to allocate 26.1 GiB" at nv 83,733 (27,911 vertices).
PUT_MODEL_BYTES_PER_NV2 = 16


def available_memory_bytes() -> int | None:
    """This machine's available memory (Linux's MemAvailable), or None where it cannot be read."""
    try:
        with open("/proc/meminfo") as meminfo:
            for line in meminfo:
                if line.startswith("MemAvailable:"):
                    return 1024 * int(line.split()[1])
    except OSError:
        pass
    return None


def too_big_for_put_model(model: mujoco.MjModel, available_bytes: int | None) -> str | None:
    """Why MuJoCo Warp cannot take ``model`` on a host with ``available_bytes`` free, or None."""
    need = PUT_MODEL_BYTES_PER_NV2 * model.nv**2
    if available_bytes is None or need <= available_bytes:
        return None
    return (
        f"MuJoCo Warp 4.0.0 needs ~{need / 1e9:.0f} GB of host memory to load a model of {model.nv} dofs "
        f"(its put_model grows with dofs squared) and {available_bytes / 1e9:.0f} GB is available: run "
        "this head on the CPU engine (--engine cpu), or use a coarser head"
    )


def device_model(model: mujoco.MjModel, nconmax: int) -> mujoco_warp.Model:
    """``model`` on Warp's current device (``mujoco_warp.Model``) for worlds of ``nconmax`` contacts.

    A contact sensor may match every contact of its world: MuJoCo Warp's default of 64 matches a sensor
    is too few for the spoon's net-force sensor on a finer head (on an H200 a 3,950-vertex head overflowed
    it on every step of three bites, each one then labelled OVERFLOW), and C MuJoCo sums all matches.
    """
    import mujoco_warp as mjw

    if (why := too_big_for_put_model(model, available_memory_bytes())) is not None:
        raise EngineError(why)
    try:
        m = mjw.put_model(model)
    except NotImplementedError as exc:
        raise EngineError(f"MuJoCo Warp cannot run this scene: {exc}") from exc
    # Hitting the solver's iteration cap is how CG runs at a fixed budget (C MuJoCo does it silently):
    # only buffer overflows, which corrupt results, are reported and labelled.
    m.opt.warn_overflow = int(_buffer_overflows(mjw.OverflowType))
    m.opt.contact_sensor_maxmatch = int(nconmax)
    # MuJoCo Warp's kinetic-energy sensor loads a world's qvel as one tile of nv: a module per head
    # size whose sm_90 compile grows faster than nv (one CPU core: 2 min at 8,131 dofs, 8-10 min at
    # ~11,900, unfinished after 18 min at 25,066). The engine reduces the energy itself instead.
    m.sensor_e_kinetic = False
    return m


def quiet_warp() -> None:
    """No Warp banner and no line per module load (mjxbite reports the modules itself)."""
    import warp as wp

    wp.config.quiet = True
    wp.config.log_level = max(wp.config.log_level, wp.LOG_WARNING)


#: A Warp kernel module and the block size it is launched with (each pair is one compiled variant).
KernelVariant = tuple[object, int | None]


def walk_step(step: Callable[[], None]) -> list[KernelVariant]:
    """Every Warp module variant that ``step()`` launches, without running a kernel.

    ``step`` is run once with ``wp.launch``/``wp.launch_tiled`` replaced by a recorder (so kernels are
    created, as MuJoCo Warp does lazily per model, but nothing runs) and each graph-conditional body
    entered once. Whatever the walk misses is compiled on first launch as usual.
    """
    import warp as wp

    variants: dict[tuple[int, int | None], KernelVariant] = {}

    def record(*args, **kwargs) -> None:
        kernel = args[0] if args else kwargs["kernel"]
        block_dim = kwargs.get("block_dim")
        variants[(id(kernel.module), block_dim)] = (kernel.module, block_dim)

    def body_once(condition, while_body, stream=None, **kwargs) -> None:
        if callable(while_body):
            while_body(**kwargs)

    def both_branches(condition, on_true=None, on_false=None, stream=None, **kwargs) -> None:
        for branch in (on_true, on_false):
            if callable(branch):
                branch(**kwargs)

    names = ("launch", "launch_tiled", "capture_while", "capture_if")
    saved = {name: getattr(wp, name) for name in names}
    for name, fake in zip(names, (record, record, body_once, both_branches), strict=True):
        setattr(wp, name, fake)
    try:
        step()
    finally:
        for name, real in saved.items():
            setattr(wp, name, real)
    return list(variants.values())


def _launch_block_dim(module, block_dim: int | None, device) -> int:
    """The block size a launch with ``block_dim`` (None: the default) compiles for on ``device``."""
    from warp._src.context import _resolve_launch_block_dim

    requested = module.options["block_dim"] if block_dim is None and not device.is_cpu else block_dim
    return _resolve_launch_block_dim(device, requested)


def _cached(module, block: int, device) -> bool:
    """Whether a variant's binary for ``device`` is in Warp's kernel cache (Warp 1.19's cache layout)."""
    import warp as wp

    name = module._get_compile_output_name(device, block_dim=block)
    return os.path.exists(os.path.join(wp.config.kernel_cache_dir, module.get_module_identifier(block), name))


def load_variants(variants: list[KernelVariant], device, workers: int) -> tuple[int, int]:
    """Compile (in parallel, ``workers`` threads) or load from the cache every module variant on
    ``device``; returns how many variants there were and how many of them had to be compiled."""
    import concurrent.futures as cf

    resolved = {(id(m), _launch_block_dim(m, block, device)): m for m, block in variants}
    jobs = [(m, block) for (_, block), m in resolved.items()]
    missing = sum(not _cached(m, block, device) for m, block in jobs)
    with cf.ThreadPoolExecutor(max(1, workers)) as pool:
        list(pool.map(lambda job: job[0].load(device, block_dim=job[1]), jobs))
    return len(jobs), missing


def precompile(step: Callable[[], None], device, workers: int) -> tuple[int, int]:
    """Compile, in parallel, every Warp module that ``step()`` launches (:func:`walk_step`,
    :func:`load_variants`); returns how many modules there were and how many were compiled."""
    return load_variants(walk_step(step), device, workers)


def queue_order(plan: TrajectoryBatch) -> np.ndarray:
    """The order trajectories start in: longest planned first, so the last to start are the shortest
    and the worlds finish close together (the longest-processing-time rule)."""
    return np.argsort(-plan.length, kind="stable")


def schedule_steps(lengths: np.ndarray, nworld: int) -> int:
    """Steps a batch takes when ``nworld`` worlds run open-loop trajectories of ``lengths`` steps from
    the :func:`queue_order` queue, each world taking the next trajectory as soon as its own is done."""
    import heapq

    free = [0] * max(1, min(nworld, len(lengths)))
    for length in sorted((int(n) for n in lengths), reverse=True):
        heapq.heapreplace(free, free[0] + length)
    return max(free)


@dataclass
class _Program:
    """Everything one step of a run touches on the device, and the step itself (``one_step``)."""

    step: Callable[[object, object, object], None]  # one_step(d, state, sched)
    fresh: Callable[[], tuple[object, object, object]]  # new (d, state, sched) at the start
    ring: object
    clock_ring: object
    traj_ring: object
    ran_ring: object
    impulse: object
    world_impulse: object
    acc: object
    load: object
    counter: object
    chunk: int
    loop: LoopPlan


class WarpEngine(Engine):
    """MuJoCo Warp over the batch; CUDA graph capture on a GPU.

    ``worlds``: how many worlds run the batch (0: one per trajectory). Fewer worlds than trajectories
    retire and refill: a world whose trajectory is done starts the next one of the queue (longest
    first), so no world steps DONE padding while others still run; the stored traces hold phase DONE
    and zeros on the padding steps that were not simulated.
    """

    name = "warp"

    def __init__(
        self,
        device: str | None = None,
        chunk_steps: int = 250,
        contacts_per_world: int = 256,
        precompile_workers: int | None = None,
        worlds: int = 0,
    ) -> None:
        if worlds < 0:
            raise EngineError(f"warp worlds={worlds} must be >= 0 (0: one world per trajectory)")
        self.device_name = device
        self.chunk_steps = chunk_steps
        self.contacts_per_world = contacts_per_world
        self.precompile_workers = precompile_workers or min(os.cpu_count() or 1, 16)
        self.worlds = worlds

    @classmethod
    def unsupported(cls, scene: Scene) -> str | None:
        try:
            import mujoco_warp  # noqa: F401
        except ImportError:
            return 'mujoco-warp is not installed (pip install -e ".[gpu]")'
        if scene.model.opt.solver == mujoco.mjtSolver.mjSOL_NEWTON and scene.has_flex:
            return "Newton with elastic flex gives NaN on MuJoCo Warp 4.0.0: use solver CG"
        return too_big_for_put_model(scene.model, available_memory_bytes())

    def world_count(self, ntraj: int) -> int:
        """Worlds a batch of ``ntraj`` trajectories runs in."""
        return ntraj if self.worlds == 0 else min(self.worlds, ntraj)

    def _program(self, scene: Scene, plan: TrajectoryBatch, controls: Controls, start: Start) -> _Program:
        """Put the model, the plan's inputs (``controls``, its per-step inputs) and the readout on Warp's
        current device and build the step; every world starts from ``start``."""
        import mujoco_warp as mjw
        import warp as wp

        from mjxbite.engines import warp_kernels as wk

        model = scene.model
        ntraj, nstep = controls.batch_size, controls.nstep
        nworld = self.world_count(ntraj)
        nconmax = int(self.contacts_per_world)
        njmax = int(4 * nconmax + model.ntendon + model.njnt + model.nv // 4)
        m = device_model(model, nconmax)
        data0 = start.data(model)
        initial = mjw.put_data(model, data0, nworld=1, nconmax=nconmax, njmax=njmax)
        ctrl_all = wp.array(np.ascontiguousarray(controls.ctrl), dtype=float)
        # a second control array on the device only where the tier has reversed inputs
        ctrl_reverse = (
            ctrl_all
            if controls.ctrl_reverse is None
            else wp.array(np.ascontiguousarray(controls.ctrl_reverse), dtype=float)
        )
        chunk = min(self.chunk_steps, nstep)
        ring = wp.zeros((2 * chunk, nworld, wk.NREDUCED), dtype=float)
        clock_ring = wp.zeros((2 * chunk, nworld), dtype=int)
        traj_ring = wp.zeros((2 * chunk, nworld), dtype=int)
        ran_ring = wp.zeros((2 * chunk, nworld), dtype=int)
        adr = wk.sensor_addresses(scene.readout.sensors)
        tables = wk.readout_tables(scene.readout)
        nsurf = max(1, scene.readout.surface.nsurf if scene.readout.surface is not None else 0)
        acc = wp.zeros((nworld, wk.NACC), dtype=float)
        mqvel = wp.zeros((nworld, model.nv), dtype=float)
        load = wp.zeros((nworld, nsurf), dtype=float)
        world_impulse = wp.zeros((nworld, nsurf), dtype=float)
        impulse = wp.zeros((ntraj, nsurf), dtype=float)
        counter = wp.zeros(1, dtype=int)
        live = wp.zeros(nworld, dtype=int)
        loop = LoopPlan.of(plan, scene.jaw_law)
        params = wk.loop_params(
            loop, scene.jaw_actuator, -1 if scene.jaw_law is None else scene.jaw_law.qpos_adr
        )
        phase_all = wp.array(np.ascontiguousarray(plan.phase.astype(np.int32)), dtype=int)
        order = queue_order(plan)
        has_mocap = scene.mocap_id is not None
        if has_mocap:
            pos_all = wp.array(np.ascontiguousarray(controls.mocap_pos), dtype=wp.vec3)
            # MuJoCo Warp keeps MuJoCo's wxyz order inside wp.quat: no reordering.
            quat_all = wp.array(np.ascontiguousarray(controls.mocap_quat), dtype=wp.quat)

        def fresh():
            d = mjw.put_data(model, data0, nworld=nworld, nconmax=nconmax, njmax=njmax)
            return d, wk.loop_state(ntraj, start.loop, start.step), wk.schedule(order, nworld, nstep)

        def reset_worlds(d, sched) -> None:
            # MuJoCo Warp clears the worlds' caches, contacts and overflow bits; then the initial state.
            mjw.reset_data(m, d, reset=sched.reset)
            i = initial
            wp.launch(
                wk.restore_world,
                dim=nworld,
                inputs=[
                    sched.reset, i.time, i.qpos, i.qvel, i.act, i.qacc_warmstart, i.qacc, i.ctrl,
                    i.qfrc_applied, i.eq_active, i.mocap_pos, i.mocap_quat,
                ],
                outputs=[
                    d.time, d.qpos, d.qvel, d.act, d.qacc_warmstart, d.qacc, d.ctrl, d.qfrc_applied,
                    d.eq_active, d.mocap_pos, d.mocap_quat,
                ],
            )  # fmt: skip
            wp.launch(wk.clear_reset, dim=nworld, inputs=[sched])

        def one_step(d, state, sched) -> None:
            # Every input comes from the trajectory's own clock (the step itself open-loop: bite_loop).
            if model.nu:
                wp.launch(
                    wk.apply_inputs,
                    dim=(nworld, model.nu),
                    inputs=[params, state, sched.traj, phase_all, ctrl_all, ctrl_reverse, d.ctrl],
                )
            if scene.jaw_law is not None:
                wp.launch(
                    wk.jaw_torque, dim=nworld, inputs=[params, state, sched.traj, ctrl_all, d.qpos, d.ctrl]
                )
            if has_mocap:
                wp.launch(
                    wk.apply_mocap,
                    dim=nworld,
                    inputs=[
                        sched.traj,
                        state.clock,
                        scene.mocap_id,
                        pos_all,
                        quat_all,
                        d.mocap_pos,
                        d.mocap_quat,
                    ],
                )
            wp.launch(wk.mark_live, dim=nworld, inputs=[sched.traj, live])
            mjw.step(m, d)
            wp.launch(
                wk.accumulate_contacts,
                dim=d.naconmax,
                inputs=[
                    m.opt.cone, tables, d.nacon, d.contact.frame, d.contact.friction, d.contact.dim,
                    d.contact.efc_address, d.contact.adhesion, d.contact.worldid, d.contact.dist,
                    d.contact.pos, d.contact.geom, d.contact.flex, d.contact.elem, d.contact.vert,
                    d.efc.force, d.njmax, d.flexvert_xpos,
                ],
                outputs=[acc, load],
            )  # fmt: skip
            # After the step, like MJX-JAX's: the new velocities in the mass matrix of the step's start.
            wk.reduce_kinetic_energy(m, d, mqvel, acc)
            wp.launch(
                wk.finish_record,
                dim=nworld,
                inputs=[counter, 2 * chunk, model.opt.timestep, live, adr, tables, d.sensordata],
                outputs=[acc, load, ring, world_impulse],
            )
            wp.launch(
                wk.loop_advance,
                dim=nworld,
                inputs=[
                    counter, 2 * chunk, params, state, sched, m.opt.warn_overflow, d.overflow, phase_all, ctrl_all,
                    ring, clock_ring, traj_ring, ran_ring,
                ],
            )  # fmt: skip
            wp.launch(wk.retire_refill, dim=nworld, inputs=[state, sched, phase_all, world_impulse, impulse])
            wp.capture_if(sched.any_reset, on_true=lambda: reset_worlds(d, sched))
            wp.launch(wk.advance, dim=1, inputs=[counter])

        return _Program(
            step=one_step,
            fresh=fresh,
            ring=ring,
            clock_ring=clock_ring,
            traj_ring=traj_ring,
            ran_ring=ran_ring,
            impulse=impulse,
            world_impulse=world_impulse,
            acc=acc,
            load=load,
            counter=counter,
            chunk=chunk,
            loop=loop,
        )

    def kernel_variants(self, scene: Scene, plan: TrajectoryBatch) -> list[KernelVariant]:
        """Every Warp module variant a run of ``plan`` on ``scene`` launches (on Warp's current device):
        what ``mjxbite warmup`` compiles ahead of a run."""
        # The kernels do not depend on where the worlds start: no settle is simulated for them.
        program = self._program(scene, plan, controls_for(scene, plan), initial_start(scene))
        return walk_step(lambda: program.step(*program.fresh()))

    def run(self, scene: Scene, plan: TrajectoryBatch, progress: Progress | None = None) -> Batch:
        import warp as wp

        quiet_warp()
        device = wp.get_device(self.device_name)
        controls = controls_for(scene, plan)
        ntraj, nstep = controls.batch_size, controls.nstep
        rejected = probe_model_warnings(scene, controls)
        if rejected:
            # A model-level failure (same for every world at t = 0): label the batch, simulate nothing.
            buffer = TraceBuffer(scene, plan)
            for row in range(ntraj):
                buffer.fail(row, 0, Status.WARNING, f"{rejected}; MuJoCo Warp raises no warnings: not run")
            return buffer.result(device="warp (not run)")
        buffer = TraceBuffer(scene, plan)
        start = start_of(scene, plan, controls)
        if not start.apply(buffer, LoopPlan.of(plan, scene.jaw_law).active):
            return buffer.result(device="warp (not run: every trajectory failed in the shared settle)")
        t_compile = time.perf_counter()
        nworld = self.world_count(ntraj)
        with wp.ScopedDevice(device):
            program = self._program(scene, plan, controls, start)
            # The walk's copies and fills (which do run) leave its data inconsistent: use it for nothing else.
            t_load = time.perf_counter()
            nmodule, ncompiled = precompile(
                lambda: program.step(*program.fresh()), device, self.precompile_workers
            )
            print(
                f"MuJoCo Warp: {nmodule} kernel modules ({ncompiled} compiled, the rest from the cache) on "
                f"{device.alias} in {time.perf_counter() - t_load:.0f} s ({self.precompile_workers} threads); "
                f"{ntraj} trajectories in {nworld} worlds",
                file=sys.stderr,
                flush=True,
            )
            graph = None
            if device.is_cuda:
                # The first real step loads whatever the walk missed: take it on scratch data, then
                # capture the graph on the data the run uses (a graph is bound to its arrays).
                program.step(*program.fresh())
                wp.synchronize()
                for array in (
                    program.counter,
                    program.acc,
                    program.load,
                    program.impulse,
                    program.world_impulse,
                ):
                    array.zero_()
                d, state, sched = program.fresh()
                with wp.ScopedCapture() as capture:
                    program.step(d, state, sched)
                graph = capture.graph
            else:
                d, state, sched = program.fresh()
            compile_s = time.perf_counter() - t_compile
            t_run = time.perf_counter()
            useful = _run_chunks(program, d, state, sched, graph, device, buffer, plan, progress)
            if progress:
                progress(ntraj * nstep - useful)  # the shared settle and the padding, not simulated here
            _label_overflow(buffer, sched)
            if scene.readout.surface is not None:
                buffer.add_vertex_impulse(program.impulse.numpy().astype(np.float64))
            buffer.set_loop_outcome(
                program.loop,
                detect_step=state.detect_step.numpy(),
                timed_out=state.timed_out.numpy().astype(bool),
                latched=state.latched.numpy().astype(bool),
                hold_torque=state.hold_torque.numpy(),
                held=state.held.numpy(),
            )
            run_s = time.perf_counter() - t_run
        return buffer.result(
            compile_s=compile_s,
            run_s=run_s,
            device=f"warp:{device.alias} ({device.name})",
        )


def _place_records(
    buffer: TraceBuffer, readout: np.ndarray, clock: np.ndarray, traj: np.ndarray, ran: np.ndarray
) -> int:
    """Give a chunk's records (t, nworld, ...) to the trajectories that made them; returns how many.

    A world's records of one trajectory are consecutive steps of it; runs of equal start and length
    (every world, without refill) go to the buffer together.
    """
    runs: dict[tuple[int, int], list[tuple[int, int, int]]] = {}
    for world in range(traj.shape[1]):
        column = traj[:, world]
        edges = np.flatnonzero(np.diff(column)) + 1
        for a, b in zip(np.r_[0, edges], np.r_[edges, len(column)], strict=True):
            if column[a] >= 0:
                runs.setdefault((int(ran[a, world]), int(b - a)), []).append((int(column[a]), world, int(a)))
    for (start, n), members in runs.items():
        rows = np.array([t for t, _, _ in members])
        steps = np.array([a for _, _, a in members])[:, None] + np.arange(n)
        worlds = np.array([w for _, w, _ in members])[:, None]
        buffer.add(
            rows, start, readout[steps, worlds].astype(np.float64), clock[steps, worlds].astype(np.int64)
        )
        buffer.traces["phase"][rows, start + n :] = int(Phase.DONE)  # until later records overwrite it
    return int((traj >= 0).sum())


def _steps_left(
    nstep: int, lengths: np.ndarray, loop_active: bool, traj: np.ndarray, clock: np.ndarray, ran: np.ndarray
) -> int:
    """At most how many more steps the worlds need, once the queue is empty, from each world's
    trajectory ``traj`` (nworld,, -1 idle) and every trajectory's ``clock`` and steps ``ran`` (ntraj,):
    open loop exactly (to the first DONE step or the plan's end), the loop's waits bounded by the end."""
    t = traj[traj >= 0]
    if t.size == 0:
        return 0
    left = nstep - ran[t]
    if not loop_active:
        left = np.minimum(left, lengths[t] - clock[t])
    return int(max(0, left.max()))


def _run_chunks(
    program: _Program, d, state, sched, graph, device, buffer: TraceBuffer, plan, progress
) -> int:
    """Step until every world is idle, ``program.chunk`` steps at a time; returns the useful world-steps.

    Records go into a device ring of two halves: while the device fills one, the other is copied into
    (pinned) host memory and placed by the host, so the host's work stays off the device's critical path.
    Once the queue is empty the host knows how many steps remain and sizes the last chunk to them.
    """
    import warp as wp

    from mjxbite.engines.warp_kernels import NREDUCED

    chunk = program.chunk
    nworld = sched.traj.shape[0]
    ntraj = sched.order.shape[0]
    pinned = device.is_cuda
    loop_active = program.loop.active

    def host(shape, dtype):
        return [wp.empty(shape, dtype=dtype, device="cpu", pinned=pinned) for _ in range(2)]

    readout_host = host((chunk, nworld, NREDUCED), float)
    rings = (program.clock_ring, program.traj_ring, program.ran_ring)
    ring_hosts = [host((chunk, nworld), int) for _ in rings]
    active_host, next_host = host(1, int), host(1, int)
    traj_host, clock_host, ran_host = host(nworld, int), host(ntraj, int), host(ntraj, int)
    lengths = plan.length

    def take(half: int, n: int, event) -> tuple[int, int | None]:
        """Place a finished chunk; returns its useful world-steps and, once the queue is empty, how many
        steps the worlds still need after it (None while trajectories wait)."""
        if event is not None:
            wp.synchronize_event(event)
        clock, traj, ran = (h[half].numpy()[:n] for h in ring_hosts)
        useful = _place_records(buffer, readout_host[half].numpy()[:n], clock, traj, ran)
        if progress:
            progress(useful)
        if int(active_host[half].numpy()[0]) == 0:
            return useful, 0
        if int(next_host[half].numpy()[0]) < ntraj:
            return useful, None
        return useful, _steps_left(
            plan.nstep,
            lengths,
            loop_active,
            traj_host[half].numpy(),
            clock_host[half].numpy(),
            ran_host[half].numpy(),
        )

    def launch(half: int, n: int) -> tuple[int, int, object]:
        for _ in range(n):
            if graph is not None:
                wp.capture_launch(graph)
            else:
                program.step(d, state, sched)
        # Queued behind this chunk's steps; the host meanwhile places the previous chunk.
        wp.copy(readout_host[half], program.ring[half * chunk : (half + 1) * chunk])
        for ring, ring_host in zip(rings, ring_hosts, strict=True):
            wp.copy(ring_host[half], ring[half * chunk : (half + 1) * chunk])
        wp.copy(active_host[half], sched.active)
        wp.copy(next_host[half], sched.next)
        for source, target in ((sched.traj, traj_host), (state.clock, clock_host), (state.ran, ran_host)):
            wp.copy(target[half], source)
        return half, n, wp.record_event() if device.is_cuda else None

    # Only the last chunk may be shorter (so each chunk fills one half of the ring): what remains after
    # a chunk is known once it is placed, while the next chunk already runs.
    useful, k, n = 0, 1, chunk
    pending = launch(0, chunk)
    while pending is not None:
        current = launch(k % 2, n) if n > 0 else None
        done, left = take(*pending)
        useful += done
        if current is not None and left is not None:
            n = max(0, min(chunk, left - current[1]))
        pending, k = current, k + 1
    if int(sched.active.numpy()[0]) != 0:
        raise RuntimeError("MuJoCo Warp run ended with worlds still running (a scheduling bug)")
    return useful


def _label_overflow(buffer: TraceBuffer, sched) -> None:
    """Label OVERFLOW every trajectory whose world overflowed a buffer while running it."""
    bits, steps = sched.overflow.numpy(), sched.overflow_step.numpy()
    for row in np.flatnonzero(bits):
        buffer.fail(
            int(row),
            int(steps[row]),
            Status.OVERFLOW,
            f"contact/constraint buffer overflow (mask {int(bits[row])}) at step {int(steps[row])}",
        )
