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
    "force_mean_n": ((), np.dtype(np.float32)),  # f_t: mean normal force over every spoon-head contact
    "force_sum_n": ((), np.dtype(np.float32)),  # summed normal force, soft tissue and bone
    "contact_count": ((), np.dtype(np.int16)),
    "soft_force_n": ((), np.dtype(np.float32)),  # summed normal force on soft tissue
    "soft_contact_count": ((), np.dtype(np.int16)),
    "bone_force_n": ((), np.dtype(np.float32)),  # summed normal force on skull and mandible
    "bone_contact_count": ((), np.dtype(np.int16)),
    "max_contact_force_n": ((), np.dtype(np.float32)),
    "net_force_n": ((3,), np.dtype(np.float32)),  # world-frame net force of the spoon on the head
    "lip_force_n": ((), np.dtype(np.float32)),  # summed normal force of soft contacts in the lip zone
    "peak_vertex_load_n": ((), np.dtype(np.float32)),  # largest per-vertex load of the step
    "peak_pressure_kpa": ((), np.dtype(np.float32)),  # largest per-vertex load over its area
    "loaded_area_mm2": ((), np.dtype(np.float32)),
    "jaw_angle_rad": ((), np.dtype(np.float32)),  # mandible opening (0 = closed)
    "spoon_error_mm": ((), np.dtype(np.float32)),  # tracking error of the spoon tip vs the plan
    "phase": ((), np.dtype(np.int8)),
}

#: Per-trajectory metrics, computed by mjxbite.metrics identically for every engine (docs/metrics.md).
METRIC_NAMES: tuple[str, ...] = (
    # The paper's: f_t is a mean per contact point, so these depend on the engine's collider and the mesh.
    "peak_force_n",  # max_t f_t
    "total_force_n",  # sum_t f_t (the paper's "total"; depends on dt)
    "impulse_n_s",  # sum_t f_t * dt (independent of dt)
    "entry_peak_force_n",
    "entry_total_force_n",
    "closing_peak_force_n",
    "closing_total_force_n",
    "exit_peak_force_n",
    "exit_total_force_n",
    # Summed forces: the whole load, however many points a collider makes of it.
    "peak_summed_force_n",  # max_t of the summed normal force, soft tissue and bone
    "summed_impulse_n_s",  # sum_t summed normal force * dt
    "soft_peak_force_n",  # max_t of the summed normal force on soft tissue
    "soft_robust_peak_force_n",  # max_t of its moving mean over ROBUST_WINDOW_S
    "soft_sustained_peak_force_n",  # max_t of its moving mean over SUSTAINED_WINDOW_S
    "soft_impulse_n_s",
    "entry_soft_impulse_n_s",
    "closing_soft_impulse_n_s",
    "exit_soft_impulse_n_s",
    "bone_peak_force_n",  # the spoon on the skull or mandible: an event, not part of any average
    "bone_impulse_n_s",
    "bone_contact_s",  # time with at least one bone contact
    # Where on the face: per-vertex loads (the map itself is stored per trajectory).
    "peak_vertex_load_n",
    "peak_pressure_kpa",
    "max_loaded_area_mm2",
    # Other.
    "max_contact_force_n",  # largest single-contact normal force
    "max_contact_count",  # most spoon-head contacts in one step
    "lip_force_share",  # share of the summed normal force carried by the lip zone (0..1)
    "contact_onset_step",  # first step with a spoon-head contact (-1 if none)
    "bite_detected",  # 1 if the jaw closed within tolerance with lip contact at the bite check
    "max_spoon_error_mm",
    # The bite loop (docs/trajectory.md): NaN where it did not run or the event did not happen.
    "bite_detect_s",  # closed loop: time of the in-loop detection; NaN open-loop or "no bite"
    "jaw_hold_torque_nm",  # closed loop: the closing torque the jaw held after the cap or the detection
    "force_limit_hold_s",  # force limit: time the force limit held the spoon or backed it off (0: it never fired); NaN without it
)

#: The bite loop's metrics: NaN on an open-loop run without a force limit (nothing of the loop ran).
LOOP_METRIC_NAMES: tuple[str, ...] = ("bite_detect_s", "jaw_hold_torque_nm", "force_limit_hold_s")

#: What the per-world clock of a closed-loop or force-limited run did, per trajectory (engines give
#: these in ``Batch.events``; the metrics turn them into seconds). NaN where it did not happen.
EVENT_NAMES: tuple[str, ...] = ("bite_detect_step", "jaw_hold_torque_nm", "force_limit_hold_steps")

#: Per-trajectory maps over the soft head's surface vertices (``store`` keeps them with the surface).
MAP_NAMES: tuple[str, ...] = ("vertex_impulse_n_s",)
