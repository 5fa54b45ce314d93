"""Warp kernels of the warp engine (a module of their own: Warp reads their annotations at import).

Worlds and trajectories: a world runs one trajectory at a time (``Schedule.traj``); every per-trajectory
input (ctrl, spoon pose, phase: (ntraj, T, ...)) and the loop's state are indexed by the trajectory, so a
world that finishes its trajectory (the clock on DONE padding, or the plan's last step) takes the next
one from the device queue (:func:`retire_refill`): its state is restored to the initial one
(:func:`restore_world`, after MuJoCo Warp's own per-world ``reset_data``) and its records go to the new
trajectory. With one world per trajectory the queue is empty from the start and a finished world idles.

The readout runs on the device in three launches per step (and MuJoCo Warp's ``mul_m``), the same formulas as
:func:`mjxbite.readout.reduce_step` (held to it by a parity test):

- :func:`accumulate_contacts`, one thread per contact of the whole contact pool: classes the contact
  (soft tissue or bone), takes its normal force from the constraint forces, adds it to its world's
  accumulators and, on the flex, to the vertices of the nearest surface triangle;
- :func:`reduce_kinetic_energy`, one thread per dof: 0.5 qvel (M qvel) into the same accumulators (the
  fault check's kinetic energy, in place of MuJoCo Warp's sensor: ``engines/warp.py``);
- :func:`finish_record`, one thread per world: turns the accumulators and the vertex loads into the
  step's record in the ring, adds the loads to the per-vertex impulse map and clears both for the next
  step.
"""

import mujoco_warp as mjw
import warp as wp
from mujoco_warp._src.support import contact_force_fn

from mjxbite.readout import LOADED_VERTEX_MIN_N, NREDUCED, REDUCED, Tissue
from mjxbite.schema import Phase

__all__ = [
    "NACC",
    "NREDUCED",
    "LoopParams",
    "LoopState",
    "ReadoutTables",
    "Schedule",
    "SensorAddresses",
    "accumulate_contacts",
    "advance",
    "apply_inputs",
    "clear_reset",
    "apply_mocap",
    "finish_record",
    "jaw_torque",
    "loop_advance",
    "loop_params",
    "loop_state",
    "mark_live",
    "readout_tables",
    "reduce_kinetic_energy",
    "restore_world",
    "retire_refill",
    "schedule",
    "sensor_addresses",
]

_SOFT = wp.constant(int(Tissue.SOFT))
_BONE = wp.constant(int(Tissue.BONE))
_LOADED_MIN = wp.constant(LOADED_VERTEX_MIN_N)
_DONE = wp.constant(int(Phase.DONE))
_ENTRY = wp.constant(int(Phase.ENTRY))
_EXIT = wp.constant(int(Phase.EXIT))

# Per-world accumulators of one step (columns of ``acc``; BAD counts contacts whose force is not finite).
NACC = 12
A_SUM = wp.constant(0)
A_COUNT = wp.constant(1)
A_SOFT = wp.constant(2)
A_SOFT_N = wp.constant(3)
A_BONE = wp.constant(4)
A_BONE_N = wp.constant(5)
A_LIP = wp.constant(6)
A_MAX = wp.constant(7)
A_MIN_DIST = wp.constant(8)
A_BAD = wp.constant(9)
A_LOWER_LIP = wp.constant(10)
A_KINETIC = wp.constant(11)

# Columns of the record (``mjxbite.readout.REDUCED_COLUMNS``) as Warp compile-time constants.
C_MEAN = wp.constant(REDUCED["force_mean_n"])
C_SUM = wp.constant(REDUCED["force_sum_n"])
C_COUNT = wp.constant(REDUCED["contact_count"])
C_SOFT = wp.constant(REDUCED["soft_force_n"])
C_SOFT_N = wp.constant(REDUCED["soft_contact_count"])
C_BONE = wp.constant(REDUCED["bone_force_n"])
C_BONE_N = wp.constant(REDUCED["bone_contact_count"])
C_MAX = wp.constant(REDUCED["max_contact_force_n"])
C_NET = wp.constant(REDUCED["net_force_x_n"])
C_LIP = wp.constant(REDUCED["lip_force_n"])
C_LOWER_LIP = wp.constant(REDUCED["lower_lip_force_n"])
C_JAW = wp.constant(REDUCED["jaw_angle_rad"])
C_TIP = wp.constant(REDUCED["tip_x_m"])
C_KINETIC = wp.constant(REDUCED["kinetic_energy_j"])
C_MIN_DIST = wp.constant(REDUCED["min_contact_dist_m"])
C_PEAK_LOAD = wp.constant(REDUCED["peak_vertex_load_n"])
C_PRESSURE = wp.constant(REDUCED["peak_pressure_kpa"])
C_AREA = wp.constant(REDUCED["loaded_area_mm2"])
C_FINITE = wp.constant(REDUCED["finite"])


@wp.kernel
def apply_mocap(
    traj: wp.array(dtype=int),
    clock: wp.array(dtype=int),
    mocap_id: int,
    pos_all: wp.array2d(dtype=wp.vec3),
    quat_all: wp.array2d(dtype=wp.quat),
    mocap_pos: wp.array2d(dtype=wp.vec3),
    mocap_quat: wp.array2d(dtype=wp.quat),
):
    world = wp.tid()
    t = traj[world]
    if t >= 0:
        mocap_pos[world, mocap_id] = pos_all[t, clock[t]]
        mocap_quat[world, mocap_id] = quat_all[t, clock[t]]


@wp.struct
class LoopParams:
    """``bite_loop.LoopPlan`` on the device (plus where the jaw's ctrl and hinge sit)."""

    entry_start: wp.array(dtype=int)
    close_start: wp.array(dtype=int)
    hold_start: wp.array(dtype=int)
    pivot_start: wp.array(dtype=int)
    pivot_end: wp.array(dtype=int)
    last_step: int
    closed_loop: int
    max_wait_steps: int
    stall_steps: int
    stall_rad_per_step: float
    push_margin_rad: float
    force_limited: int
    back_off: int
    limit_n: float
    resume_n: float
    max_hold_steps: int
    kp: float
    cap: wp.array(dtype=float)  # per trajectory
    jaw_actuator: int
    jaw_qpos_adr: int


@wp.struct
class LoopState:
    """``bite_loop.LoopState`` on the device, one entry per trajectory (booleans as 0/1), plus how many
    steps each trajectory has run (``ran``: its own step, where its next record goes)."""

    clock: wp.array(dtype=int)
    ran: wp.array(dtype=int)
    detect_step: wp.array(dtype=int)
    timed_out: wp.array(dtype=int)
    waited: wp.array(dtype=int)
    stall: wp.array(dtype=int)
    prev_jaw: wp.array(dtype=float)
    latched: wp.array(dtype=int)
    hold_torque: wp.array(dtype=float)
    torque: wp.array(dtype=float)
    limiting: wp.array(dtype=int)
    held: wp.array(dtype=int)


def loop_params(loop, jaw_actuator: int, jaw_qpos_adr: int) -> LoopParams:
    """A ``bite_loop.LoopPlan`` as the kernels' struct (on Warp's current device)."""
    import numpy as np

    params = LoopParams()
    params.entry_start = wp.array(loop.entry_start.astype(np.int32), dtype=int)
    params.close_start = wp.array(loop.close_start.astype(np.int32), dtype=int)
    params.hold_start = wp.array(loop.hold_start.astype(np.int32), dtype=int)
    params.pivot_start = wp.array(loop.pivot_start.astype(np.int32), dtype=int)
    params.pivot_end = wp.array(loop.pivot_end.astype(np.int32), dtype=int)
    params.last_step = int(loop.last_step)
    params.closed_loop = int(loop.closed_loop)
    params.max_wait_steps = int(loop.max_wait_steps)
    params.stall_steps = int(loop.stall_steps)
    params.stall_rad_per_step = float(loop.stall_rad_per_step)
    params.push_margin_rad = float(loop.push_margin_rad)
    params.force_limited = int(loop.force_limited)
    params.back_off = int(loop.back_off)
    params.limit_n = float(loop.limit_n)
    params.resume_n = float(loop.resume_n)
    params.max_hold_steps = int(loop.max_hold_steps)
    params.kp = float(loop.kp_nm_per_rad)
    params.cap = wp.array(loop.cap_nm.astype(np.float32), dtype=float)
    params.jaw_actuator = int(jaw_actuator)
    params.jaw_qpos_adr = int(jaw_qpos_adr)
    return params


def loop_state(ntraj: int, start, step: int) -> LoopState:
    """The ``LoopState`` of ``ntraj`` trajectories that all start at plan step ``step`` (clock and step
    count) in the loop state ``start`` (a ``bite_loop.LoopState`` of one world: t = 0, or after a shared
    settle)."""
    state = LoopState()
    for name in ("clock", "ran"):
        setattr(state, name, wp.full(ntraj, step, dtype=int))
    for name in ("detect_step", "timed_out", "waited", "stall", "latched", "limiting", "held"):
        setattr(state, name, wp.full(ntraj, int(getattr(start, name)[0]), dtype=int))
    for name in ("prev_jaw", "hold_torque", "torque"):
        setattr(state, name, wp.full(ntraj, float(getattr(start, name)[0]), dtype=float))
    return state


@wp.kernel
def apply_inputs(
    params: LoopParams,
    state: LoopState,
    traj: wp.array(dtype=int),
    phase_all: wp.array2d(dtype=int),
    ctrl_all: wp.array3d(dtype=float),
    ctrl_reverse: wp.array3d(dtype=float),
    ctrl: wp.array2d(dtype=float),
):
    """Each world's ctrl from its trajectory's clock (``bite_loop``: the clock is the step open-loop), from
    ``ctrl_reverse`` while the clock runs backwards (``bite_loop.reversing``); an idle world keeps its last
    inputs."""
    world, u = wp.tid()
    t = traj[world]
    if t < 0:
        return
    c = state.clock[t]
    if params.back_off == 1 and state.limiting[t] == 1 and phase_all[t, c] == _ENTRY:
        ctrl[world, u] = ctrl_reverse[t, c, u]
    else:
        ctrl[world, u] = ctrl_all[t, c, u]


@wp.struct
class Schedule:
    """Which trajectory each world runs (``traj``, -1: idle) and the queue the others wait in."""

    traj: wp.array(dtype=int)  # (nworld,)
    order: wp.array(dtype=int)  # (ntraj,) the queue: trajectory indices in the order worlds take them
    next: wp.array(dtype=int)  # (1,) position in ``order`` of the next trajectory to start
    active: wp.array(dtype=int)  # (1,) worlds running a trajectory: 0 ends the run
    reset: wp.array(dtype=wp.bool)  # (nworld,) worlds that took a new trajectory this step
    any_reset: wp.array(dtype=int)  # (1,) 1 if any did (the condition of the reset branch)
    nstep: int  # the plan's step count: a trajectory that has run it is done whatever its clock
    overflow: wp.array(dtype=int)  # (ntraj,) buffer overflow bits a trajectory's world raised
    overflow_step: wp.array(dtype=int)  # (ntraj,) the trajectory's step when they first appeared


def schedule(order, nworld: int, nstep: int) -> Schedule:
    """The schedule of a run: worlds ``0..nworld-1`` start ``order[:nworld]``, the rest wait in order."""
    import numpy as np

    order = np.asarray(order, dtype=np.int32)
    sched = Schedule()
    first = np.full(nworld, -1, dtype=np.int32)
    first[: min(nworld, order.size)] = order[:nworld]
    sched.traj = wp.array(first, dtype=int)
    sched.order = wp.array(order, dtype=int)
    sched.next = wp.array([min(nworld, order.size)], dtype=int)
    sched.active = wp.array([int((first >= 0).sum())], dtype=int)
    sched.reset = wp.zeros(nworld, dtype=wp.bool)
    sched.any_reset = wp.zeros(1, dtype=int)
    sched.nstep = int(nstep)
    sched.overflow = wp.zeros(order.size, dtype=int)
    sched.overflow_step = wp.full(order.size, -1, dtype=int)
    return sched


@wp.kernel
def jaw_torque(
    params: LoopParams,
    state: LoopState,
    traj: wp.array(dtype=int),
    ctrl_all: wp.array3d(dtype=float),
    qpos: wp.array2d(dtype=float),
    ctrl: wp.array2d(dtype=float),
):
    """``bite_loop.jaw_torque``: the closed-loop jaw's torque from its clock's target, latched at the cap."""
    world = wp.tid()
    t = traj[world]
    if t < 0:
        return
    law = params.kp * (ctrl_all[t, state.clock[t], params.jaw_actuator] - qpos[world, params.jaw_qpos_adr])
    if state.latched[t] == 0 and law <= -params.cap[t]:
        state.latched[t] = 1
        state.hold_torque[t] = -params.cap[t]
    torque = law
    if state.latched[t] == 1:
        torque = state.hold_torque[t]
    state.torque[t] = torque
    ctrl[world, params.jaw_actuator] = torque


@wp.kernel
def mark_live(traj: wp.array(dtype=int), live: wp.array(dtype=int)):
    """1 where a world runs a trajectory (its clock is never on DONE padding: it retires there)."""
    world = wp.tid()
    live[world] = int(traj[world] >= 0)


@wp.kernel
def loop_advance(
    step: wp.array(dtype=int),
    ring_len: int,
    params: LoopParams,
    state: LoopState,
    sched: Schedule,
    overflow_mask: int,
    overflow: wp.array(dtype=int),
    phase_all: wp.array2d(dtype=int),
    ctrl_all: wp.array3d(dtype=float),
    ring: wp.array3d(dtype=float),
    clock_ring: wp.array2d(dtype=int),
    traj_ring: wp.array2d(dtype=int),
    ran_ring: wp.array2d(dtype=int),
):
    """``bite_loop.advance``: each trajectory's clock past this step, from the step's record in the ring;
    the ring also gets, per world, the trajectory the record belongs to and that trajectory's step."""
    world = wp.tid()
    row = step[0] % ring_len
    t = sched.traj[world]
    traj_ring[row, world] = t
    if t < 0:
        return
    c = state.clock[t]
    local = state.ran[t]
    clock_ring[row, world] = c
    ran_ring[row, world] = local
    state.ran[t] = local + 1
    bits = overflow[world] & overflow_mask
    if bits != 0 and sched.overflow[t] == 0:
        sched.overflow[t] = bits
        sched.overflow_step[t] = local
    jaw = ring[row, world, C_JAW]
    nxt = c + 1
    if params.closed_loop == 1:
        target = ctrl_all[t, c, params.jaw_actuator]
        closing = (
            c >= params.close_start[t]
            and c < params.hold_start[t]
            and state.detect_step[t] < 0
            and state.timed_out[t] == 0
        )
        pushed = state.latched[t] == 1 or jaw - target >= params.push_margin_rad
        slow = wp.abs(jaw - state.prev_jaw[t]) <= params.stall_rad_per_step
        if closing and slow and pushed:
            state.stall[t] = state.stall[t] + 1
        else:
            state.stall[t] = 0
        lip = ring[row, world, C_LIP]
        lower = ring[row, world, C_LOWER_LIP]
        if closing and lower > 0.0 and lip - lower > 0.0 and state.stall[t] >= params.stall_steps:
            state.detect_step[t] = local
            if state.latched[t] == 0:
                state.hold_torque[t] = state.torque[t]
            state.latched[t] = 1
            nxt = params.hold_start[t]
        elif closing and c == params.hold_start[t] - 1:
            state.waited[t] = state.waited[t] + 1
            if state.waited[t] > params.max_wait_steps:
                state.timed_out[t] = 1
                nxt = params.hold_start[t]
            else:
                nxt = c
    state.prev_jaw[t] = jaw
    if params.force_limited == 1:
        phase = phase_all[t, c]
        moving = phase == _ENTRY or phase == _EXIT  # noqa: SIM109 (Warp kernels have no "in")
        if params.back_off == 1:  # the exit's straight moves are the back-off: only its pivot is limited
            moving = phase == _ENTRY or (c >= params.pivot_start[t] and c < params.pivot_end[t])
        spent = state.held[t] >= params.max_hold_steps
        soft = ring[row, world, C_SOFT]
        if state.limiting[t] == 1:
            state.limiting[t] = int(soft >= params.resume_n and not spent)
        else:
            state.limiting[t] = int(moving and soft > params.limit_n and not spent)
        if state.limiting[t] == 1:
            state.held[t] = state.held[t] + 1
            nxt = c
            if params.back_off == 1 and phase == _ENTRY:
                nxt = wp.max(c - 1, params.entry_start[t])
    state.clock[t] = wp.min(nxt, params.last_step)


@wp.kernel
def retire_refill(
    state: LoopState,
    sched: Schedule,
    phase_all: wp.array2d(dtype=int),
    world_impulse: wp.array2d(dtype=float),
    impulse: wp.array2d(dtype=float),
):
    """A world whose trajectory is done (clock on DONE padding, or every planned step run) hands its
    impulse map to the trajectory and takes the next trajectory of the queue (marked for reset), or
    idles when the queue is empty."""
    world = wp.tid()
    t = sched.traj[world]
    if t < 0:
        return
    if phase_all[t, state.clock[t]] != _DONE and state.ran[t] < sched.nstep:
        return
    for v in range(world_impulse.shape[1]):
        impulse[t, v] = impulse[t, v] + world_impulse[world, v]
        world_impulse[world, v] = 0.0
    k = wp.atomic_add(sched.next, 0, 1)
    if k < sched.order.shape[0]:
        sched.traj[world] = sched.order[k]
        sched.reset[world] = True
        sched.any_reset[0] = 1
    else:
        sched.traj[world] = -1
        wp.atomic_sub(sched.active, 0, 1)


@wp.kernel
def restore_world(
    reset: wp.array(dtype=wp.bool),
    # The initial state (a Data of one world):
    time0: wp.array(dtype=float),
    qpos0: wp.array2d(dtype=float),
    qvel0: wp.array2d(dtype=float),
    act0: wp.array2d(dtype=float),
    warmstart0: wp.array2d(dtype=float),
    qacc0: wp.array2d(dtype=float),
    ctrl0: wp.array2d(dtype=float),
    qfrc_applied0: wp.array2d(dtype=float),
    eq_active0: wp.array2d(dtype=wp.bool),
    mocap_pos0: wp.array2d(dtype=wp.vec3),
    mocap_quat0: wp.array2d(dtype=wp.quat),
    # Data out:
    time: wp.array(dtype=float),
    qpos: wp.array2d(dtype=float),
    qvel: wp.array2d(dtype=float),
    act: wp.array2d(dtype=float),
    warmstart: wp.array2d(dtype=float),
    qacc: wp.array2d(dtype=float),
    ctrl: wp.array2d(dtype=float),
    qfrc_applied: wp.array2d(dtype=float),
    eq_active: wp.array2d(dtype=wp.bool),
    mocap_pos: wp.array2d(dtype=wp.vec3),
    mocap_quat: wp.array2d(dtype=wp.quat),
):
    """The state ``put_data`` gave every world at the start, copied into the worlds being reset (after
    ``mjw.reset_data``, which clears the rest: caches, contacts, overflow, applied forces)."""
    world = wp.tid()
    if not reset[world]:
        return
    time[world] = time0[0]
    for i in range(qpos.shape[1]):
        qpos[world, i] = qpos0[0, i]
    for i in range(qvel.shape[1]):
        qvel[world, i] = qvel0[0, i]
        warmstart[world, i] = warmstart0[0, i]
        qacc[world, i] = qacc0[0, i]
        qfrc_applied[world, i] = qfrc_applied0[0, i]
    for i in range(act.shape[1]):
        act[world, i] = act0[0, i]
    for i in range(ctrl.shape[1]):
        ctrl[world, i] = ctrl0[0, i]
    for i in range(eq_active.shape[1]):
        eq_active[world, i] = eq_active0[0, i]
    for i in range(mocap_pos.shape[1]):
        mocap_pos[world, i] = mocap_pos0[0, i]
        mocap_quat[world, i] = mocap_quat0[0, i]


@wp.kernel
def clear_reset(sched: Schedule):
    world = wp.tid()
    sched.reset[world] = False
    if world == 0:
        sched.any_reset[0] = 0


@wp.struct
class SensorAddresses:
    """Where the record's sensor columns sit in sensordata (``mjxbite.readout.SensorLayout``; the kinetic
    energy is reduced by ``reduce_kinetic_energy`` instead)."""

    net: int
    jaw: int
    tip: int


def sensor_addresses(layout) -> SensorAddresses:
    """The kernel's view of a ``mjxbite.readout.SensorLayout``."""
    adr = SensorAddresses()
    adr.net, adr.jaw, adr.tip = layout.net_adr, layout.jaw_adr, layout.tip_pos_adr
    return adr


@wp.struct
class ReadoutTables:
    """``mjxbite.readout.ReadoutSpec`` on the device (surface tables have one dummy row without a flex)."""

    geom_tissue: wp.array(dtype=int)
    geom_is_spoon: wp.array(dtype=int)
    lip_zone_depth_m: float
    has_surface: int
    triangles: wp.array2d(dtype=int)
    vertex_slot: wp.array(dtype=int)
    vertex_area_m2: wp.array(dtype=float)
    elem_candidates: wp.array2d(dtype=int)
    vert_candidates: wp.array2d(dtype=int)


def readout_tables(spec) -> ReadoutTables:
    """A ``mjxbite.readout.ReadoutSpec`` as device arrays (on Warp's current device)."""
    import numpy as np

    tables = ReadoutTables()
    is_spoon = np.zeros(len(spec.geom_tissue), dtype=np.int32)
    is_spoon[spec.spoon_geoms] = 1
    tables.geom_tissue = wp.array(spec.geom_tissue.astype(np.int32), dtype=int)
    tables.geom_is_spoon = wp.array(is_spoon, dtype=int)
    tables.lip_zone_depth_m = float(spec.lip_zone_depth_m)
    surface = spec.surface
    tables.has_surface = int(surface is not None)
    if surface is None:
        none = np.full((1, 1), -1, dtype=np.int32)
        surface_arrays = (np.zeros((1, 3), np.int32), np.zeros(1, np.int32), np.ones(1), none, none)
    else:
        surface_arrays = (
            surface.triangles,
            surface.vertex_slot,
            surface.vertex_area_m2,
            surface.elem_candidates,
            surface.vert_candidates,
        )
    tri, slot, area, elem, vert = surface_arrays
    tables.triangles = wp.array(np.ascontiguousarray(tri, dtype=np.int32), dtype=int)
    tables.vertex_slot = wp.array(np.ascontiguousarray(slot, dtype=np.int32), dtype=int)
    tables.vertex_area_m2 = wp.array(np.ascontiguousarray(area, dtype=np.float32), dtype=float)
    tables.elem_candidates = wp.array(np.ascontiguousarray(elem, dtype=np.int32), dtype=int)
    tables.vert_candidates = wp.array(np.ascontiguousarray(vert, dtype=np.int32), dtype=int)
    return tables


@wp.func
def _nearest_triangle(
    tables: ReadoutTables,
    xpos: wp.array2d(dtype=wp.vec3),
    world: int,
    point: wp.vec3,
    elem: int,
    vert: int,
) -> wp.vec4:
    """(triangle, w0, w1, w2) of the nearest candidate triangle (triangle -1 if none): readout's rule."""
    best = float(1.0e30)
    best_tri = int(-1)
    best_w = wp.vec3(0.0, 0.0, 0.0)
    for k in range(tables.elem_candidates.shape[1]):
        tri = int(-1)
        if elem >= 0:
            tri = tables.elem_candidates[elem, k]
        elif vert >= 0:
            tri = tables.vert_candidates[vert, k]
        if tri >= 0:
            a = xpos[world, tables.triangles[tri, 0]]
            b = xpos[world, tables.triangles[tri, 1]]
            c = xpos[world, tables.triangles[tri, 2]]
            e0 = b - a
            e1 = c - a
            ep = point - a
            d00 = wp.dot(e0, e0)
            d01 = wp.dot(e0, e1)
            d11 = wp.dot(e1, e1)
            d20 = wp.dot(ep, e0)
            d21 = wp.dot(ep, e1)
            den = d00 * d11 - d01 * d01
            v = float(1.0 / 3.0)
            w = float(1.0 / 3.0)
            if den > 1.0e-30:
                v = (d11 * d20 - d01 * d21) / den
                w = (d00 * d21 - d01 * d20) / den
            bary = wp.vec3(wp.max(1.0 - v - w, 0.0), wp.max(v, 0.0), wp.max(w, 0.0))
            bary = bary / (bary[0] + bary[1] + bary[2])
            closest = bary[0] * a + bary[1] * b + bary[2] * c
            gap = wp.length(point - closest)
            if gap < best:
                best = gap
                best_tri = tri
                best_w = bary
    return wp.vec4(float(best_tri), best_w[0], best_w[1], best_w[2])


@wp.kernel
def accumulate_contacts(
    # Model:
    opt_cone: int,
    tables: ReadoutTables,
    # Data in:
    nacon: wp.array(dtype=int),
    contact_frame: wp.array(dtype=wp.mat33),
    contact_friction: wp.array(dtype=wp.types.vector(5, float)),
    contact_dim: wp.array(dtype=int),
    contact_efc_address: wp.array2d(dtype=int),
    contact_adhesion: wp.array(dtype=float),
    contact_worldid: wp.array(dtype=int),
    contact_dist: wp.array(dtype=float),
    contact_pos: wp.array(dtype=wp.vec3),
    contact_geom: wp.array(dtype=wp.vec2i),
    contact_flex: wp.array(dtype=wp.vec2i),
    contact_elem: wp.array(dtype=wp.vec2i),
    contact_vert: wp.array(dtype=wp.vec2i),
    efc_force: wp.array2d(dtype=float),
    njmax: int,
    flexvert_xpos: wp.array2d(dtype=wp.vec3),
    # Out:
    acc: wp.array2d(dtype=float),
    load: wp.array2d(dtype=float),
):
    i = wp.tid()
    if i >= nacon[0] or contact_efc_address[i, 0] < 0:
        return
    geom = contact_geom[i]
    spoon0 = int(0)
    spoon1 = int(0)
    if geom[0] >= 0:
        spoon0 = tables.geom_is_spoon[geom[0]]
    if geom[1] >= 0:
        spoon1 = tables.geom_is_spoon[geom[1]]
    if spoon0 == spoon1:
        return
    other = int(0)
    if spoon0 == 1:
        other = 1
    # MuJoCo Warp allocates the contacts' flex, element and vertex ids only for a model with a flex: on
    # the rigid tier they are empty, and reading them crashed Warp's CPU device at the first contact.
    on_flex = False
    if contact_flex.shape[0] > 0:
        on_flex = contact_flex[i][other] >= 0
    tissue = _SOFT
    if not on_flex:
        tissue = tables.geom_tissue[geom[other]]
    if tissue != _SOFT and tissue != _BONE:
        return
    world = contact_worldid[i]
    force = contact_force_fn(
        opt_cone,
        contact_frame,
        contact_friction,
        contact_dim,
        contact_efc_address,
        contact_adhesion,
        efc_force,
        njmax,
        nacon,
        world,
        i,
        False,
    )
    normal = force[0]
    if not wp.isfinite(normal):
        wp.atomic_add(acc, world, A_BAD, 1.0)
    wp.atomic_add(acc, world, A_SUM, normal)
    wp.atomic_add(acc, world, A_COUNT, 1.0)
    wp.atomic_max(acc, world, A_MAX, normal)
    wp.atomic_min(acc, world, A_MIN_DIST, contact_dist[i])
    if tissue == _BONE:
        wp.atomic_add(acc, world, A_BONE, normal)
        wp.atomic_add(acc, world, A_BONE_N, 1.0)
        return
    wp.atomic_add(acc, world, A_SOFT, normal)
    wp.atomic_add(acc, world, A_SOFT_N, 1.0)
    pos = contact_pos[i]
    if pos[0] > -tables.lip_zone_depth_m:
        wp.atomic_add(acc, world, A_LIP, normal)
        if pos[2] < 0.0:
            wp.atomic_add(acc, world, A_LOWER_LIP, normal)
    if on_flex and tables.has_surface == 1:
        hit = _nearest_triangle(
            tables, flexvert_xpos, world, pos, contact_elem[i][other], contact_vert[i][other]
        )
        tri = int(hit[0])
        if tri >= 0:
            for k in range(3):
                slot = tables.vertex_slot[tables.triangles[tri, k]]
                wp.atomic_add(load, world, slot, normal * hit[k + 1])


@wp.kernel
def _kinetic_share(
    qvel: wp.array2d(dtype=float), mqvel: wp.array2d(dtype=float), acc: wp.array2d(dtype=float)
):
    """One dof's share of its world's kinetic energy, 0.5 qvel (M qvel), into the step's accumulators."""
    world, dof = wp.tid()
    wp.atomic_add(acc, world, A_KINETIC, 0.5 * qvel[world, dof] * mqvel[world, dof])


def reduce_kinetic_energy(m: mjw.Model, d: mjw.Data, mqvel: wp.array, acc: wp.array) -> None:
    """Every world's kinetic energy, 0.5 qvel (M qvel) with ``d``'s mass matrix, into ``acc``'s column
    A_KINETIC (``mqvel``: an (nworld, nv) scratch array)."""
    mjw.mul_m(m, d, mqvel, d.qvel)
    wp.launch(_kinetic_share, dim=mqvel.shape, inputs=[d.qvel, mqvel], outputs=[acc])


@wp.kernel
def finish_record(
    step: wp.array(dtype=int),
    ring_len: int,
    dt: float,
    live: wp.array(dtype=int),
    adr: SensorAddresses,
    tables: ReadoutTables,
    sensordata: wp.array2d(dtype=float),
    acc: wp.array2d(dtype=float),
    load: wp.array2d(dtype=float),
    ring: wp.array3d(dtype=float),
    impulse: wp.array2d(dtype=float),
):
    """One world's step record into the ring; its loads into the impulse map; accumulators cleared."""
    world = wp.tid()
    row = step[0] % ring_len
    count = acc[world, A_COUNT]
    total = acc[world, A_SUM]
    mean = float(0.0)
    if count > 0.0:
        mean = total / count
    ring[row, world, C_MEAN] = mean
    ring[row, world, C_SUM] = total
    ring[row, world, C_COUNT] = count
    ring[row, world, C_SOFT] = acc[world, A_SOFT]
    ring[row, world, C_SOFT_N] = acc[world, A_SOFT_N]
    ring[row, world, C_BONE] = acc[world, A_BONE]
    ring[row, world, C_BONE_N] = acc[world, A_BONE_N]
    ring[row, world, C_MAX] = acc[world, A_MAX]
    ring[row, world, C_LIP] = acc[world, A_LIP]
    ring[row, world, C_LOWER_LIP] = acc[world, A_LOWER_LIP]
    ring[row, world, C_MIN_DIST] = acc[world, A_MIN_DIST]
    for j in range(3):
        ring[row, world, C_NET + j] = sensordata[world, adr.net + j]
        ring[row, world, C_TIP + j] = sensordata[world, adr.tip + j]
    ring[row, world, C_JAW] = sensordata[world, adr.jaw]
    ring[row, world, C_KINETIC] = acc[world, A_KINETIC]
    finite = float(1.0)
    if acc[world, A_BAD] > 0.0:
        finite = 0.0
    for i in range(sensordata.shape[1]):
        if not wp.isfinite(sensordata[world, i]):
            finite = 0.0
    peak = float(0.0)
    pressure = float(0.0)
    area = float(0.0)
    if tables.has_surface == 1:
        for v in range(load.shape[1]):
            value = load[world, v]
            peak = wp.max(peak, value)
            pressure = wp.max(pressure, value / tables.vertex_area_m2[v])
            if value >= _LOADED_MIN:
                area += tables.vertex_area_m2[v]
            if live[world] == 1:
                impulse[world, v] = impulse[world, v] + value * dt
            load[world, v] = 0.0
    ring[row, world, C_PEAK_LOAD] = peak
    ring[row, world, C_PRESSURE] = pressure / 1000.0
    ring[row, world, C_AREA] = area * 1.0e6
    ring[row, world, C_FINITE] = finite
    for k in range(acc.shape[1]):
        acc[world, k] = 0.0


@wp.kernel
def advance(step: wp.array(dtype=int)):
    step[0] = step[0] + 1
