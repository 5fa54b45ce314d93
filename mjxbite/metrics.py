"""Contact-force metrics, identical for every engine: sensor readout -> per-step traces -> per-trajectory metrics.

The paper's metrics: f_t = mean normal force over the spoon-head contacts at step t (0 without contact),
peak = max_t f_t, total = sum_t f_t. The total depends on the timestep, so the impulse sum_t f_t dt (N s)
is reported too. Contacts come from the scene's contact sensor (``maxforce`` reduction over K slots); with
more than K contacts the mean is over the K strongest and ``contact_count`` still counts all of them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mjxbite.schema import METRIC_NAMES, TRACE_FIELDS, Phase

__all__ = [
    "REDUCED",
    "REDUCED_COLUMNS",
    "ReadoutLayout",
    "SLOT_WIDTH",
    "reduce_readout",
    "step_traces",
    "trajectory_metrics",
]

#: Values per contact slot: found (1), force in the contact frame (3, normal first), dist (1), pos (3).
SLOT_WIDTH = 8

#: The per-step record every engine reduces its sensordata to, before traces and fault checks. It is
#: ~17x smaller than the sensordata (32 contact slots): MuJoCo Warp computes it on the device
#: (``mjxbite.engines.warp_kernels.reduce_readout``, held to this function by a parity test) and copies
#: only it back; the other engines call :func:`reduce_readout`.
REDUCED_COLUMNS: tuple[str, ...] = (
    "force_mean_n",  # f_t: mean normal force over the used contact slots (0 without contact)
    "force_sum_n",
    "contact_count",  # all matched contacts, also those beyond the slots
    "max_contact_force_n",
    "net_force_x_n",
    "net_force_y_n",
    "net_force_z_n",
    "lip_force_n",  # summed normal force of the used slots in front of the lip-zone depth
    "jaw_angle_rad",
    "tip_x_m",
    "tip_y_m",
    "tip_z_m",
    "kinetic_energy_j",
    "min_contact_dist_m",  # most negative distance (deepest penetration) of the used slots, 0 if none
    "finite",  # 1 if every sensordata value of the step is finite
)
REDUCED = {name: i for i, name in enumerate(REDUCED_COLUMNS)}


@dataclass(frozen=True)
class ReadoutLayout:
    """Where each quantity sits in ``sensordata`` (built by ``mjxbite.scene.readout_layout``)."""

    contact_adr: int
    contact_slots: int
    net_adr: int
    jaw_adr: int
    tip_pos_adr: int
    kinetic_adr: int
    nsensordata: int


def _slots(sensordata: np.ndarray, layout: ReadoutLayout) -> np.ndarray:
    a = layout.contact_adr
    block = sensordata[..., a : a + layout.contact_slots * SLOT_WIDTH]
    return block.reshape(*sensordata.shape[:-1], layout.contact_slots, SLOT_WIDTH)


def reduce_readout(sensordata: np.ndarray, layout: ReadoutLayout, lip_zone_depth_m: float) -> np.ndarray:
    """The per-step record (``REDUCED_COLUMNS``, last axis) of sensordata (..., nsensordata), float64."""
    slots = _slots(sensordata, layout)
    found = slots[..., 0, 0]  # every slot repeats the total match count
    used = np.arange(layout.contact_slots) < np.minimum(found, layout.contact_slots)[..., None]
    normal = np.where(used, slots[..., 1], 0.0)
    n_used = used.sum(axis=-1)
    out = np.empty((*sensordata.shape[:-1], len(REDUCED_COLUMNS)))
    out[..., REDUCED["force_mean_n"]] = np.where(n_used > 0, normal.sum(axis=-1) / np.maximum(n_used, 1), 0.0)
    out[..., REDUCED["force_sum_n"]] = normal.sum(axis=-1)
    out[..., REDUCED["contact_count"]] = found
    out[..., REDUCED["max_contact_force_n"]] = normal.max(axis=-1, initial=0.0)
    net = REDUCED["net_force_x_n"]
    out[..., net : net + 3] = sensordata[..., layout.net_adr : layout.net_adr + 3]
    lip = used & (slots[..., 5] > -lip_zone_depth_m)
    out[..., REDUCED["lip_force_n"]] = np.where(lip, normal, 0.0).sum(axis=-1)
    out[..., REDUCED["jaw_angle_rad"]] = sensordata[..., layout.jaw_adr]
    tip = REDUCED["tip_x_m"]
    out[..., tip : tip + 3] = sensordata[..., layout.tip_pos_adr : layout.tip_pos_adr + 3]
    out[..., REDUCED["kinetic_energy_j"]] = sensordata[..., layout.kinetic_adr]
    out[..., REDUCED["min_contact_dist_m"]] = np.where(used, slots[..., 4], 0.0).min(axis=-1, initial=0.0)
    out[..., REDUCED["finite"]] = np.isfinite(sensordata).all(axis=-1)
    return out


def step_traces(reduced: np.ndarray, planned_tip_pos: np.ndarray, phase: np.ndarray) -> dict[str, np.ndarray]:
    """Per-step traces (``schema.TRACE_FIELDS``) from reduced records of shape (B, T, len(REDUCED_COLUMNS))."""
    col = {name: reduced[..., i] for name, i in REDUCED.items()}
    net, tip = REDUCED["net_force_x_n"], REDUCED["tip_x_m"]
    traces = {
        "force_mean_n": col["force_mean_n"],
        "force_sum_n": col["force_sum_n"],
        "contact_count": col["contact_count"],
        "max_contact_force_n": col["max_contact_force_n"],
        "net_force_n": reduced[..., net : net + 3],
        "lip_force_n": col["lip_force_n"],
        "jaw_angle_rad": col["jaw_angle_rad"],
        "spoon_error_mm": 1000.0 * np.linalg.norm(reduced[..., tip : tip + 3] - planned_tip_pos, axis=-1),
        "phase": phase,
    }
    return {name: np.asarray(traces[name]).astype(TRACE_FIELDS[name][1]) for name in TRACE_FIELDS}


_PHASE_GROUPS = {
    "entry": (Phase.SETTLE, Phase.ENTRY),
    "closing": (Phase.CLOSING, Phase.BITE),
    "exit": (Phase.EXIT, Phase.DONE),
}


def trajectory_metrics(
    traces: dict[str, np.ndarray],
    dt: float,
    bite_check_step: np.ndarray,
    bite_jaw_tolerance_rad: float,
) -> dict[str, np.ndarray]:
    """Per-trajectory metrics (``schema.METRIC_NAMES``) from full traces of shape (B, T).

    f_t, the paper's metric, is a mean per contact point, so it depends on how many points an engine's
    collision pipeline makes of one touch (C MuJoCo and MuJoCo Warp differ by ~2x on the flex); the
    summed normal force does not, and the ``*_summed_*`` metrics report it.
    """
    phase = traces["phase"]
    # DONE steps are padding to the batch's (or sweep's) common length: they are not part of the
    # trajectory, so a trajectory's metrics do not depend on the other trajectories it is run with.
    live = phase != int(Phase.DONE)
    f = np.where(live, traces["force_mean_n"].astype(np.float64), 0.0)
    count = np.where(live, traces["contact_count"], 0)
    lip = np.where(live, traces["lip_force_n"].astype(np.float64), 0.0)
    load = np.where(live, traces["force_sum_n"].astype(np.float64), 0.0)
    out: dict[str, np.ndarray] = {
        "peak_force_n": f.max(axis=1),
        "total_force_n": f.sum(axis=1),
        "impulse_n_s": f.sum(axis=1) * dt,
        "peak_summed_force_n": load.max(axis=1),
        "summed_impulse_n_s": load.sum(axis=1) * dt,
        "max_contact_force_n": np.where(live, traces["max_contact_force_n"], 0)
        .max(axis=1)
        .astype(np.float64),
    }
    for name, phases in _PHASE_GROUPS.items():
        mask = np.isin(phase, [int(p) for p in phases])
        masked = np.where(mask, f, 0.0)
        out[f"{name}_peak_force_n"] = masked.max(axis=1)
        out[f"{name}_total_force_n"] = masked.sum(axis=1)
    summed = load.sum(axis=1)
    out["lip_force_share"] = np.where(
        summed > 0, np.minimum(lip.sum(axis=1) / np.maximum(summed, 1e-12), 1.0), 0.0
    )
    has = count > 0
    out["contact_onset_step"] = np.where(has.any(axis=1), has.argmax(axis=1), -1).astype(np.float64)
    rows = np.arange(len(f))
    check = np.clip(bite_check_step, 0, f.shape[1] - 1)
    jaw_closed = np.abs(traces["jaw_angle_rad"][rows, check]) <= bite_jaw_tolerance_rad
    lip_contact = lip[rows, check] > 0
    out["bite_detected"] = (jaw_closed & lip_contact).astype(np.float64)
    out["max_spoon_error_mm"] = np.where(live, traces["spoon_error_mm"], 0).max(axis=1).astype(np.float64)
    return {name: np.asarray(out[name], dtype=np.float64) for name in METRIC_NAMES}
