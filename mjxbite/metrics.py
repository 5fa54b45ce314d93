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

__all__ = ["ReadoutLayout", "SLOT_WIDTH", "step_traces", "trajectory_metrics"]

#: Values per contact slot: found (1), force in the contact frame (3, normal first), dist (1), pos (3).
SLOT_WIDTH = 8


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


def step_traces(
    sensordata: np.ndarray,
    layout: ReadoutLayout,
    planned_tip_pos: np.ndarray,
    phase: np.ndarray,
    lip_zone_depth_m: float,
) -> dict[str, np.ndarray]:
    """Per-step traces (``schema.TRACE_FIELDS``) from sensordata of shape (B, T, nsensordata)."""
    slots = _slots(sensordata, layout)
    found = slots[..., 0, 0]  # every slot repeats the total match count
    normal = slots[..., 1]
    used = np.arange(layout.contact_slots) < np.minimum(found, layout.contact_slots)[..., None]
    normal = np.where(used, normal, 0.0)
    n_used = used.sum(axis=-1)
    force_mean = np.where(n_used > 0, normal.sum(axis=-1) / np.maximum(n_used, 1), 0.0)
    lip = used & (slots[..., 5] > -lip_zone_depth_m)
    tip = sensordata[..., layout.tip_pos_adr : layout.tip_pos_adr + 3]
    traces = {
        "force_mean_n": force_mean,
        "force_sum_n": normal.sum(axis=-1),
        "contact_count": found,
        "max_contact_force_n": normal.max(axis=-1, initial=0.0),
        "net_force_n": sensordata[..., layout.net_adr : layout.net_adr + 3],
        "lip_force_n": np.where(lip, normal, 0.0).sum(axis=-1),
        "jaw_angle_rad": sensordata[..., layout.jaw_adr],
        "spoon_error_mm": 1000.0 * np.linalg.norm(tip - planned_tip_pos, axis=-1),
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
