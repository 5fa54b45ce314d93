"""Best bites as a set: ties within the run-to-run spread, and metrics too noisy to rank by.

Two runs of the same sweep on MuJoCo Warp differ per trajectory (float32 atomics on the GPU are not
deterministic), so a bite that beats another by less than that spread has not beaten it. For a metric,
every status-ok bite whose value is within the metric's 95th-percentile run-to-run spread of the best is
*tied* with it; a metric whose ties take in more than ``UNFIT_SHARE`` of the grid is said to be unfit
for ranking. C MuJoCo is deterministic: its spread is 0 and only equal values tie.

The spreads come from two runs of one sweep (:func:`run_to_run_spread`), or from the table
:data:`MEASURED_SPREAD` of spreads measured on the GPU (docs/metrics.md). Imports numpy and pandas only.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from mjxbite.schema import PARAMETER_NAMES

__all__ = [
    "HEADLINE_METRICS",
    "MEASURED_SPREAD",
    "UNFIT_SHARE",
    "TieSet",
    "best_sets",
    "describe",
    "run_to_run_spread",
    "spread_for",
    "tied_best",
]

#: The metrics the report and the sweep summary rank by, lowest first.
HEADLINE_METRICS: tuple[str, ...] = (
    "soft_impulse_n_s",
    "soft_sustained_peak_force_n",
    "total_force_n",
    "peak_force_n",
)

#: A metric whose tied set holds more than this share of the ok bites cannot rank them.
UNFIT_SHARE = 0.5

#: Relative 95th-percentile run-to-run spread per engine and metric (|a - b| / mean(a, b) over the
#: trajectories of two runs of one sweep). C MuJoCo is deterministic (``spread_for`` gives 0). MuJoCo
#: Warp: sweeps/full_factorial.toml run twice on one H100, 600 bites each, 2026-12-16
#: (benchmarks/results/run_to_run_warp_h100.json, docs/metrics.md).
MEASURED_SPREAD: dict[str, dict[str, float]] = {
    "warp": {
        "soft_impulse_n_s": 0.00508,
        "soft_robust_peak_force_n": 0.0158,
        "soft_peak_force_n": 0.0733,
        "total_force_n": 0.0109,
        "peak_force_n": 0.0696,
        "impulse_n_s": 0.0109,
        "summed_impulse_n_s": 0.00508,
        "peak_summed_force_n": 0.0713,
        "entry_soft_impulse_n_s": 0.00603,
        "closing_soft_impulse_n_s": 0.00735,
        "exit_soft_impulse_n_s": 0.00752,
        "bone_peak_force_n": 0.00695,
        "bone_impulse_n_s": 0.00102,
        "peak_vertex_load_n": 0.233,
        "peak_pressure_kpa": 0.264,
        "max_loaded_area_mm2": 0.0619,
        "lip_force_share": 0.0119,
    },
}


@dataclass(frozen=True)
class TieSet:
    """The bites tied for best on one metric."""

    metric: str
    spread_rel: float  # the relative spread that defines a tie
    best_label: object  # frame index label of the lowest value
    best_value: float
    tied: tuple  # frame index labels within the spread of the best, best first, then by value
    n_ranked: int  # ok bites with a finite value
    fit_for_ranking: bool
    #: The best bite's (alpha, d, beta, e) where the frame has them, for a line a person reads.
    best_parameters: tuple[float, ...] = ()

    @property
    def share_tied(self) -> float:
        return len(self.tied) / self.n_ranked if self.n_ranked else float("nan")


def spread_for(engine: str, metric: str, spreads: Mapping[str, float] | None = None) -> float:
    """The relative spread to tie ``metric`` with: ``spreads`` if given, else the measured table.

    ``engine`` is a results file's engine name (``cpu``, ``warp``, ``mjx``). C MuJoCo is deterministic
    (0); any other engine without a measurement raises KeyError rather than pretend a GPU run is exact.
    """
    if spreads is not None:
        return float(spreads[metric])
    name = engine.split(":")[0]
    if name == "cpu":
        return 0.0
    table = MEASURED_SPREAD.get(name, {})
    if metric not in table:
        raise KeyError(f"no run-to-run spread of {metric!r} measured for engine {name!r}")
    return float(table[metric])


def tied_best(
    frame: pd.DataFrame, metric: str, spread_rel: float, ok: pd.Series | np.ndarray
) -> TieSet | None:
    """The bites tied for the lowest ``metric`` among the rows where ``ok`` (None if none is finite)."""
    values = frame[metric].to_numpy(dtype=float)
    mask = np.asarray(ok, dtype=bool) & np.isfinite(values)
    if not mask.any():
        return None
    labels = frame.index[mask]
    vals = values[mask]
    order = np.argsort(vals, kind="stable")
    best = float(vals[order[0]])
    # A bite ties when the best could be it within the spread of either value.
    within = vals <= best + spread_rel * np.maximum(np.abs(vals), abs(best))
    tied = tuple(labels[i] for i in order if within[i])
    best_label = labels[order[0]]
    parameters = PARAMETER_NAMES if set(PARAMETER_NAMES) <= set(frame.columns) else ()
    return TieSet(
        metric=metric,
        spread_rel=float(spread_rel),
        best_label=best_label,
        best_value=best,
        tied=tied,
        n_ranked=int(mask.sum()),
        fit_for_ranking=len(tied) / int(mask.sum()) <= UNFIT_SHARE,
        best_parameters=tuple(float(frame.at[best_label, name]) for name in parameters),
    )


def run_to_run_spread(
    first: pd.DataFrame,
    second: pd.DataFrame,
    metrics: Sequence[str] = HEADLINE_METRICS,
    quantile: float = 0.95,
) -> dict[str, dict[str, float]]:
    """Per metric, the relative per-trajectory difference of two runs: its ``quantile``, median and max.

    Both tables hold the same sweep (same index); rows not ok in either run are left out.
    """
    ok = (first["status"] == "ok") & (second["status"] == "ok")
    out: dict[str, dict[str, float]] = {}
    for metric in metrics:
        a = first.loc[ok, metric].to_numpy(dtype=float)
        b = second.loc[ok, metric].to_numpy(dtype=float)
        scale = 0.5 * (np.abs(a) + np.abs(b))
        rel = np.where(scale > 0, np.abs(a - b) / np.where(scale > 0, scale, 1.0), 0.0)
        rel = rel[np.isfinite(rel)]
        if rel.size == 0:
            continue
        out[metric] = {
            "quantile": float(np.quantile(rel, quantile)),
            "median": float(np.median(rel)),
            "max": float(rel.max()),
            "n": int(rel.size),
        }
    return out


def best_row(frame: pd.DataFrame, metric: str) -> dict[str, Any] | None:
    """The finished bite (status ok, done) with the lowest finite ``metric``: its parameters, its total,
    peak and impulse (those the frame has) and its index; None if there is none."""
    ok = frame["status"] == "ok"
    if "done" in frame.columns:
        ok &= frame["done"].astype(bool)
    values = frame.loc[ok, metric].astype(float)
    values = values[np.isfinite(values)]
    if values.empty:
        return None
    label = values.idxmin()
    row = frame.loc[label]
    best: dict[str, Any] = {name: float(row[name]) for name in PARAMETER_NAMES if name in frame.columns}
    best.update(
        {m: float(row[m]) for m in ("total_force_n", "peak_force_n", "impulse_n_s") if m in frame.columns}
    )
    best["index"] = label.item() if hasattr(label, "item") else label
    return best


def best_sets(
    frame: pd.DataFrame, engine: str, spreads: Mapping[str, float] | None = None
) -> tuple[dict[str, TieSet], list[str]]:
    """The tied-best set of every headline metric in ``frame`` (status-ok, done rows), and notes on the
    metrics that could not be tied (no measured spread for this engine)."""
    ok = frame["status"] == "ok"
    if "done" in frame.columns:
        ok &= frame["done"].astype(bool)
    sets: dict[str, TieSet] = {}
    notes: list[str] = []
    for metric in HEADLINE_METRICS:
        if metric not in frame.columns:
            continue
        try:
            spread = spread_for(engine, metric, spreads)
        except KeyError as exc:
            notes.append(f"{exc.args[0]}: the best by {metric} is shown without its ties")
            spread = 0.0
        tie = tied_best(frame, metric, spread, ok)
        if tie is not None:
            sets[metric] = tie
    return sets, notes


def describe(tie: TieSet) -> str:
    """One line: the best value, the spread and how many bites tie with it."""
    verdict = "" if tie.fit_for_ranking else "; unfit for ranking (its spread ties most of the grid)"
    others = len(tie.tied) - 1
    ties = f"tied with {others} other bite{'s' * (others != 1)}" if others else "no tie"
    bite = "/".join(f"{value:g}" for value in tie.best_parameters)
    where = f"{bite} (trajectory {tie.best_label})" if bite else f"trajectory {tie.best_label}"
    return f"{tie.metric} {tie.best_value:.4g} at {where} ({ties} within {tie.spread_rel:.1%}{verdict})"
