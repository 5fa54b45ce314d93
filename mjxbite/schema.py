"""Names shared by every stage: bite parameters, per-step trace fields, per-trajectory metrics, statuses.

This module imports nothing but numpy so that the store, the report and the engines can all agree on
names without importing each other.
"""

from __future__ import annotations

import enum

import numpy as np

#: Bite-transfer parameters, in the order of the parameter table (paper Table II names in comments).
PARAMETER_NAMES: tuple[str, ...] = (
    "entry_angle_deg",  # alpha
    "insertion_depth_mm",  # d
    "exit_angle_deg",  # beta
    "exit_depth_mm",  # e
)


class Phase(enum.IntEnum):
    """Phase of a bite transfer at one step (stored per step as int8)."""

    SETTLE = 0  # spoon at its start pose while the head settles under gravity
    ENTRY = 1  # pre-entry arc and insertion to depth d at angle alpha
    CLOSING = 2  # mandible closes on the spoon
    BITE = 3  # jaw held closed; the bite is checked at the end of this phase
    EXIT = 4  # retract to exit depth e, rotate to beta, withdraw to the start pose
    DONE = 5  # padding after the trajectory ended (batches share one step count)


class Status(enum.IntEnum):
    """Outcome of one simulated trajectory."""

    PENDING = 0  # not simulated yet (only ever seen in a store)
    OK = 1
    WARNING = 2  # MuJoCo raised a warning (e.g. mjWARN_BADQACC); results are suspect
    DIVERGED = 3  # NaN/Inf, energy or velocity blow-up, penetration past the bound
    OVERFLOW = 4  # contact / constraint buffers overflowed (GPU engines)


#: Per-step trace fields every engine produces: name -> (trailing shape, dtype).
TRACE_FIELDS: dict[str, tuple[tuple[int, ...], np.dtype]] = {
    "force_mean_n": ((), np.dtype(np.float32)),  # f_t: mean normal force over spoon-head contacts
    "force_sum_n": ((), np.dtype(np.float32)),  # summed normal force: the whole load on the head
    "contact_count": ((), np.dtype(np.int16)),
    "max_contact_force_n": ((), np.dtype(np.float32)),
    "net_force_n": ((3,), np.dtype(np.float32)),  # world-frame net force of the spoon on the head
    "lip_force_n": ((), np.dtype(np.float32)),  # summed normal force of contacts in the lip zone
    "jaw_angle_rad": ((), np.dtype(np.float32)),  # mandible opening (0 = closed)
    "spoon_error_mm": ((), np.dtype(np.float32)),  # tracking error of the spoon tip vs the plan
    "phase": ((), np.dtype(np.int8)),
}

#: Per-trajectory metrics, computed by mjxbite.metrics identically for every engine.
METRIC_NAMES: tuple[str, ...] = (
    "peak_force_n",  # max_t f_t
    "total_force_n",  # sum_t f_t (the paper's "total"; depends on dt)
    "impulse_n_s",  # sum_t f_t * dt (independent of dt)
    "peak_summed_force_n",  # max_t of the summed normal force (independent of how many contact points)
    "summed_impulse_n_s",  # sum_t summed normal force * dt
    "max_contact_force_n",  # largest single-contact normal force
    "entry_peak_force_n",
    "entry_total_force_n",
    "closing_peak_force_n",
    "closing_total_force_n",
    "exit_peak_force_n",
    "exit_total_force_n",
    "lip_force_share",  # share of summed normal force carried by the lip zone (0..1)
    "contact_onset_step",  # first step with a spoon-head contact (-1 if none)
    "bite_detected",  # 1 if the jaw closed within tolerance with lip contact at the bite check
    "max_spoon_error_mm",
)
