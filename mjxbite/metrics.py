"""Contact-force metrics, identical for every engine: per-step records -> per-step traces -> metrics.

The records come from :mod:`mjxbite.readout`, over every spoon-head contact. The paper's metrics:
f_t = mean normal force over the spoon-head contacts at step t (0 without contact), peak = max_t f_t,
total = sum_t f_t; the impulse sum_t f_t dt (N s) does not depend on dt. A mean per contact point
depends on how many points a collider makes of one touch, so the summed forces (soft tissue and bone
apart), the per-vertex loads and a robust peak are reported too; ``docs/metrics.md`` says what each
depends on.
"""

from __future__ import annotations

import numpy as np

from mjxbite.readout import REDUCED
from mjxbite.schema import METRIC_NAMES, TRACE_FIELDS, Phase

__all__ = ["ROBUST_WINDOW_S", "SUSTAINED_WINDOW_S", "moving_mean", "step_traces", "trajectory_metrics"]

#: Window of the robust peak: the summed soft-tissue force averaged over this long before its maximum
#: is taken. Long enough that one vertex slipping off the spoon (a spike of a few steps) does not set the
#: peak, short next to the jaw's closing (~1 s), so a real squeeze still does (docs/metrics.md).
ROBUST_WINDOW_S = 0.05
#: Window of the sustained peak: of 0.05 / 0.1 / 0.2 / 0.3 / 0.5 s, the one whose peak adds the least
#: mesh dependence to the bite's own impulse as the cavity is refined 12 -> 9 -> 7 mm (at most 5.8 points
#: bite by bite, where the 50 ms peak adds 16.8 following a ~0.1 s transient one mesh makes and the
#: other does not; docs/metrics.md). A force held this long is what ISO/TS 15066's quasi-static limits
#: bound.
SUSTAINED_WINDOW_S = 0.2


def step_traces(reduced: np.ndarray, planned_tip_pos: np.ndarray, phase: np.ndarray) -> dict[str, np.ndarray]:
    """Per-step traces (``schema.TRACE_FIELDS``) from reduced records of shape (B, T, len(REDUCED_COLUMNS))."""
    net, tip = REDUCED["net_force_x_n"], REDUCED["tip_x_m"]
    traces = {name: reduced[..., REDUCED[name]] for name in TRACE_FIELDS if name in REDUCED}
    traces["net_force_n"] = reduced[..., net : net + 3]
    traces["spoon_error_mm"] = 1000.0 * np.linalg.norm(reduced[..., tip : tip + 3] - planned_tip_pos, axis=-1)
    traces["phase"] = phase
    return {name: np.asarray(traces[name]).astype(TRACE_FIELDS[name][1]) for name in TRACE_FIELDS}


_PHASE_GROUPS = {
    "entry": (Phase.SETTLE, Phase.ENTRY),
    "closing": (Phase.CLOSING, Phase.BITE),
    "exit": (Phase.EXIT, Phase.DONE),
}


def moving_mean(values: np.ndarray, window_steps: int) -> np.ndarray:
    """Centred moving mean along the last axis over ``window_steps`` steps (zeros beyond the ends)."""
    from scipy.ndimage import uniform_filter1d

    return uniform_filter1d(values.astype(np.float64), max(1, int(window_steps)), axis=-1, mode="constant")


def trajectory_metrics(
    traces: dict[str, np.ndarray],
    dt: float,
    bite_check_step: np.ndarray,
    bite_jaw_tolerance_rad: float,
    has_surface: bool = True,
    events: dict[str, np.ndarray] | None = None,
) -> dict[str, np.ndarray]:
    """Per-trajectory metrics (``schema.METRIC_NAMES``) from full traces of shape (B, T).

    ``has_surface`` False (a rigid head) makes the per-vertex metrics NaN: there are no vertices.
    ``events`` (``Batch.events``, from a closed-loop or force-limited run): a closed-loop bite is detected
    where the loop detected it, not by the check at ``bite_check_step``; without them the loop's metrics
    are NaN.
    """
    phase = traces["phase"]
    # DONE steps are padding to the batch's (or sweep's) common length: they are not part of the
    # trajectory, so a trajectory's metrics do not depend on the other trajectories it is run with.
    live = phase != int(Phase.DONE)

    def trace(name: str) -> np.ndarray:
        return np.where(live, traces[name].astype(np.float64), 0.0)

    f, load, soft, bone, lip = (
        trace(n) for n in ("force_mean_n", "force_sum_n", "soft_force_n", "bone_force_n", "lip_force_n")
    )
    count = trace("contact_count")
    out: dict[str, np.ndarray] = {
        "peak_force_n": f.max(axis=1),
        "total_force_n": f.sum(axis=1),
        "impulse_n_s": f.sum(axis=1) * dt,
        "peak_summed_force_n": load.max(axis=1),
        "summed_impulse_n_s": load.sum(axis=1) * dt,
        "soft_peak_force_n": soft.max(axis=1),
        "soft_robust_peak_force_n": moving_mean(soft, round(ROBUST_WINDOW_S / dt)).max(axis=1),
        "soft_sustained_peak_force_n": moving_mean(soft, round(SUSTAINED_WINDOW_S / dt)).max(axis=1),
        "soft_impulse_n_s": soft.sum(axis=1) * dt,
        "bone_peak_force_n": bone.max(axis=1),
        "bone_impulse_n_s": bone.sum(axis=1) * dt,
        "bone_contact_s": (trace("bone_contact_count") > 0).sum(axis=1) * dt,
        "max_contact_force_n": trace("max_contact_force_n").max(axis=1),
        "max_contact_count": count.max(axis=1),
    }
    surface_metrics = {
        "peak_vertex_load_n": "peak_vertex_load_n",
        "peak_pressure_kpa": "peak_pressure_kpa",
        "max_loaded_area_mm2": "loaded_area_mm2",
    }
    for metric, name in surface_metrics.items():
        out[metric] = trace(name).max(axis=1) if has_surface else np.full(len(f), np.nan)
    for name, phases in _PHASE_GROUPS.items():
        mask = np.isin(phase, [int(p) for p in phases])
        masked = np.where(mask, f, 0.0)
        out[f"{name}_peak_force_n"] = masked.max(axis=1)
        out[f"{name}_total_force_n"] = masked.sum(axis=1)
        out[f"{name}_soft_impulse_n_s"] = np.where(mask, soft, 0.0).sum(axis=1) * dt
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
    out["max_spoon_error_mm"] = trace("spoon_error_mm").max(axis=1)
    events = events or {}
    nan = np.full(len(f), np.nan)
    detect = np.asarray(events.get("bite_detect_step", nan), dtype=np.float64)
    out["bite_detect_s"] = detect * dt
    out["jaw_hold_torque_nm"] = np.asarray(events.get("jaw_hold_torque_nm", nan), dtype=np.float64)
    out["force_limit_hold_s"] = np.asarray(events.get("force_limit_hold_steps", nan), dtype=np.float64) * dt
    if "bite_detect_step" in events:  # closed loop: the loop's own detection
        out["bite_detected"] = np.isfinite(detect).astype(np.float64)
    return {name: np.asarray(out[name], dtype=np.float64) for name in METRIC_NAMES}
