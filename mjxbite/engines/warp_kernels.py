"""Warp kernels of the warp engine (a module of their own: Warp reads their annotations at import)."""

import warp as wp

__all__ = ["advance", "apply_inputs", "apply_mocap", "record"]


@wp.kernel
def apply_inputs(
    step: wp.array(dtype=int),
    ctrl_all: wp.array3d(dtype=float),
    ctrl: wp.array2d(dtype=float),
):
    world, u = wp.tid()
    ctrl[world, u] = ctrl_all[step[0], world, u]


@wp.kernel
def apply_mocap(
    step: wp.array(dtype=int),
    mocap_id: int,
    pos_all: wp.array2d(dtype=wp.vec3),
    quat_all: wp.array2d(dtype=wp.quat),
    mocap_pos: wp.array2d(dtype=wp.vec3),
    mocap_quat: wp.array2d(dtype=wp.quat),
):
    world = wp.tid()
    mocap_pos[world, mocap_id] = pos_all[step[0], world]
    mocap_quat[world, mocap_id] = quat_all[step[0], world]


@wp.kernel
def record(
    step: wp.array(dtype=int),
    ring_len: int,
    sensordata: wp.array2d(dtype=float),
    ring: wp.array3d(dtype=float),
):
    world, i = wp.tid()
    ring[step[0] % ring_len, world, i] = sensordata[world, i]


@wp.kernel
def advance(step: wp.array(dtype=int)):
    step[0] = step[0] + 1
