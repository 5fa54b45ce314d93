"""Warp kernels of the warp engine (a module of their own: Warp reads their annotations at import)."""

import warp as wp

from mjxbite.metrics import REDUCED, SLOT_WIDTH

__all__ = ["NREDUCED", "advance", "apply_inputs", "apply_mocap", "readout_addresses", "reduce_readout"]

#: Columns of the reduced record (``mjxbite.metrics.REDUCED_COLUMNS``), as Warp compile-time constants.
NREDUCED = len(REDUCED)
_FORCE_MEAN = wp.constant(REDUCED["force_mean_n"])
_FORCE_SUM = wp.constant(REDUCED["force_sum_n"])
_COUNT = wp.constant(REDUCED["contact_count"])
_MAX_FORCE = wp.constant(REDUCED["max_contact_force_n"])
_NET = wp.constant(REDUCED["net_force_x_n"])
_LIP = wp.constant(REDUCED["lip_force_n"])
_JAW = wp.constant(REDUCED["jaw_angle_rad"])
_TIP = wp.constant(REDUCED["tip_x_m"])
_KINETIC = wp.constant(REDUCED["kinetic_energy_j"])
_MIN_DIST = wp.constant(REDUCED["min_contact_dist_m"])
_FINITE = wp.constant(REDUCED["finite"])
_SLOT_WIDTH = wp.constant(SLOT_WIDTH)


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


@wp.struct
class ReadoutAddresses:
    """Where the reduction reads in sensordata (``mjxbite.metrics.ReadoutLayout``)."""

    contact: int
    slots: int
    net: int
    jaw: int
    tip: int
    kinetic: int


def readout_addresses(layout) -> ReadoutAddresses:
    """The kernel's view of a ``mjxbite.metrics.ReadoutLayout``."""
    adr = ReadoutAddresses()
    adr.contact, adr.slots = layout.contact_adr, layout.contact_slots
    adr.net, adr.jaw, adr.tip, adr.kinetic = (
        layout.net_adr,
        layout.jaw_adr,
        layout.tip_pos_adr,
        layout.kinetic_adr,
    )
    return adr


@wp.kernel
def reduce_readout(
    step: wp.array(dtype=int),
    ring_len: int,
    adr: ReadoutAddresses,
    lip_zone_depth_m: float,
    sensordata: wp.array2d(dtype=float),
    ring: wp.array3d(dtype=float),
):
    """One world's step reduced to the record of ``mjxbite.metrics.reduce_readout``, into the ring."""
    world = wp.tid()
    row = step[0] % ring_len
    found = sensordata[world, adr.contact]
    n = wp.min(int(found), adr.slots)
    total = wp.float32(0.0)
    biggest = wp.float32(0.0)
    lip = wp.float32(0.0)
    deepest = wp.float32(0.0)
    for k in range(n):
        base = adr.contact + k * _SLOT_WIDTH
        normal = sensordata[world, base + 1]
        total += normal
        biggest = wp.max(biggest, normal)
        deepest = wp.min(deepest, sensordata[world, base + 4])
        if sensordata[world, base + 5] > -lip_zone_depth_m:
            lip += normal
    finite = wp.float32(1.0)
    for i in range(sensordata.shape[1]):
        if not wp.isfinite(sensordata[world, i]):
            finite = 0.0
    mean = wp.float32(0.0)
    if n > 0:
        mean = total / wp.float32(n)
    ring[row, world, _FORCE_MEAN] = mean
    ring[row, world, _FORCE_SUM] = total
    ring[row, world, _COUNT] = found
    ring[row, world, _MAX_FORCE] = biggest
    for j in range(3):
        ring[row, world, _NET + j] = sensordata[world, adr.net + j]
        ring[row, world, _TIP + j] = sensordata[world, adr.tip + j]
    ring[row, world, _LIP] = lip
    ring[row, world, _JAW] = sensordata[world, adr.jaw]
    ring[row, world, _KINETIC] = sensordata[world, adr.kinetic]
    ring[row, world, _MIN_DIST] = deepest
    ring[row, world, _FINITE] = finite


@wp.kernel
def advance(step: wp.array(dtype=int)):
    step[0] = step[0] + 1
