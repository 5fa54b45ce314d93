"""Sweep report: heatmaps, force-over-time plots, rankings and an index page from a results table.

The core, :func:`write_report`, works from plain objects (a :class:`pandas.DataFrame` with one row per
trajectory, a dict of trace arrays, a dict of file attributes) so it can be tested without HDF5.
:func:`write_report_from_file` is the thin wrapper that reads a results file with :mod:`mjxbite.store`,
and ``python -m mjxbite.report RESULTS.h5 --out DIR`` is its command line.

Figures reproduce the paper's section III: Fig. 5 (entry heatmaps over alpha x d), Fig. 6 (exit heatmaps
over beta x e) and the bottom row of Fig. 4 (f_t over time). See ``docs/report.md`` for how to read them.
"""

from __future__ import annotations

import argparse
import html
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402

from mjxbite.cliargs import finite_float, positive_int
from mjxbite.errors import handle_errors
from mjxbite.presets import fidelity_line
from mjxbite.ranking import TieSet, best_row, best_sets, describe  # noqa: E402
from mjxbite.schema import PARAMETER_NAMES, Phase, Status  # noqa: E402

#: No default peak-force threshold: no published limit applies to the simulated quantity (f_t is the
#: *mean* normal force over spoon-head contacts of a simulated soft head, docs/report.md), so the share
#: of trajectories above a threshold is reported only for one the user gives (``--threshold``).
DEFAULT_FORCE_THRESHOLD_N: float | None = None

#: The paper's optimal and suboptimal example parameter sets (Fig. 4).
PAPER_OPTIMUM: dict[str, float] = {
    "entry_angle_deg": 90.0,
    "insertion_depth_mm": 70.0,
    "exit_angle_deg": 90.0,
    "exit_depth_mm": 10.0,
}
PAPER_SUBOPTIMAL: dict[str, float] = {
    "entry_angle_deg": 100.0,
    "insertion_depth_mm": 80.0,
    "exit_angle_deg": 80.0,
    "exit_depth_mm": 40.0,
}

DPI = 120
TOTAL = "total_force_n"
PEAK = "peak_force_n"
ENTRY_GRID = ("entry_angle_deg", "insertion_depth_mm")
EXIT_GRID = ("exit_angle_deg", "exit_depth_mm")
GRID_TOO_SMALL = "grid too small"

_SYMBOL = {
    "entry_angle_deg": "α",
    "insertion_depth_mm": "d",
    "exit_angle_deg": "β",
    "exit_depth_mm": "e",
}
_UNIT = {"entry_angle_deg": "°", "insertion_depth_mm": " mm", "exit_angle_deg": "°", "exit_depth_mm": " mm"}
_AXIS_LABEL = {
    "entry_angle_deg": "entry angle α (deg)",
    "insertion_depth_mm": "insertion depth d (mm)",
    "exit_angle_deg": "exit angle β (deg)",
    "exit_depth_mm": "exit depth e (mm)",
}
_PHASE_COLOR = {
    Phase.SETTLE: "#bdbdbd",
    Phase.ENTRY: "#9ecae1",
    Phase.CLOSING: "#fdae6b",
    Phase.BITE: "#a1d99b",
    Phase.EXIT: "#bcbddc",
    Phase.DONE: "#f0f0f0",
}
_METRIC_LABEL = {TOTAL: "total force Σf_t (N)", PEAK: "peak force max f_t (N)"}
_UNSTABLE = tuple(s.name.lower() for s in Status if s not in (Status.OK, Status.PENDING))


@dataclass
class ReportSummary:
    """What :func:`write_report` found and wrote.

    ``best_by_total`` / ``best_by_peak`` hold the four parameters, ``total_force_n``, ``peak_force_n``
    and ``index`` (the frame's index label) of the best status-ok trajectory, or None when there is none.
    ``n_unstable`` counts statuses warning / diverged / overflow; pending rows (never simulated) are only
    in ``counts_by_status``. ``share_above_threshold`` is the share of status-ok trajectories whose peak
    force exceeds ``threshold_n`` (NaN when there is no status-ok trajectory).
    """

    best_by_total: dict[str, Any] | None
    best_by_peak: dict[str, Any] | None
    n_total: int
    n_ok: int
    n_unstable: int
    share_above_threshold: float
    threshold_n: float | None  # None: no threshold given, no share
    counts_by_status: dict[str, int] = field(default_factory=dict)
    files: list[Path] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    ties: dict[str, TieSet] = field(default_factory=dict)  # headline metric -> its tied-best set


# ----------------------------------------------------------------------------------------------------
# helpers


def _status_names(frame: pd.DataFrame) -> pd.Series:
    """Lower-case status names, whether the column holds names or Status integers."""
    if "status" not in frame.columns:
        return pd.Series(["ok"] * len(frame), index=frame.index)
    col = frame["status"]

    def norm(v: Any) -> str:
        if isinstance(v, bytes):
            v = v.decode()
        if isinstance(v, str):
            return v.strip().lower()
        if v is None or (isinstance(v, float) and math.isnan(v)):
            return "pending"
        try:
            return Status(int(v)).name.lower()
        except (ValueError, TypeError):
            return str(v).lower()

    return col.map(norm)


def _fmt(v: Any, digits: int = 3) -> str:
    """Compact number: integers as such, 2 decimals from 1 up (993.99, 2.08), else 3 significant digits."""
    if v is None:
        return "-"
    try:
        x = float(v)
    except (TypeError, ValueError):
        return str(v)
    if not math.isfinite(x):
        return "nan"
    if x == int(x) and abs(x) < 1e6:
        return str(int(x))
    if abs(x) >= 1e4:
        return f"{x:.0f}"
    if abs(x) >= 1:
        return f"{x:.2f}".rstrip("0").rstrip(".")
    return f"{x:.{digits}g}"


def _params_text(row: dict[str, Any] | pd.Series, names: Sequence[str] = PARAMETER_NAMES) -> str:
    return ", ".join(f"{_SYMBOL.get(n, n)}={_fmt(row[n])}{_UNIT.get(n, '')}" for n in names if n in row)


def _match_rows(frame: pd.DataFrame, spec: dict[str, Any]) -> list[Any]:
    keys = [k for k in spec if k in PARAMETER_NAMES and k in frame.columns]
    if not keys:
        return []
    mask = np.ones(len(frame), dtype=bool)
    for k in keys:
        mask &= np.isclose(frame[k].to_numpy(dtype=float), float(spec[k]))
    return list(frame.index[mask])


def _save(fig: plt.Figure, path: Path, files: list[Path]) -> None:
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    files.append(path)


# ----------------------------------------------------------------------------------------------------
# heatmaps


@dataclass
class _Grid:
    params: tuple[str, str]
    rows: np.ndarray  # values of params[0] (y axis)
    cols: np.ndarray  # values of params[1] (x axis)
    value: np.ndarray  # (len(rows), len(cols)); NaN where no ok data
    n_any: np.ndarray  # simulated (not pending) trajectories per cell, any status
    note: str  # how the other parameters were reduced


def _grid(frame: pd.DataFrame, ok: pd.Series, params: tuple[str, str], metric: str) -> _Grid | None:
    if any(p not in frame.columns for p in params):
        return None
    a = frame[params[0]].to_numpy(dtype=float)
    b = frame[params[1]].to_numpy(dtype=float)
    have = np.isfinite(a) & np.isfinite(b)
    rows = np.unique(a[have])
    cols = np.unique(b[have])
    if len(rows) * len(cols) < 2:
        return None
    value = np.full((len(rows), len(cols)), np.nan)
    n_any = np.zeros((len(rows), len(cols)), dtype=int)
    vals = frame[metric].to_numpy(dtype=float)
    okv = ok.to_numpy() & np.isfinite(vals)
    ia = np.searchsorted(rows, a[have])
    ib = np.searchsorted(cols, b[have])
    ran = (_status_names(frame) != "pending").to_numpy()[have]
    np.add.at(n_any, (ia[ran], ib[ran]), 1)
    sel = okv[have]
    for i, j, v in zip(ia[sel], ib[sel], vals[have][sel], strict=True):
        if not (v >= value[i, j]):  # NaN-aware min
            value[i, j] = v
    others = [p for p in PARAMETER_NAMES if p not in params and p in frame.columns]
    varying = [(p, frame[p].nunique(dropna=True)) for p in others]
    varying_multi = [(p, n) for p, n in varying if n > 1]
    if varying_multi:
        note = "cell = min over " + ", ".join(f"{_SYMBOL.get(p, p)} ({n} values)" for p, n in varying_multi)
    elif varying:
        note = "at " + ", ".join(f"{_SYMBOL.get(p, p)}={_fmt(frame[p].dropna().iloc[0])}" for p, _ in varying)
    else:
        note = ""
    return _Grid(params, rows, cols, value, n_any, note)


def _cell_of(grid: _Grid, best: dict[str, Any] | None) -> tuple[int, int] | None:
    if best is None:
        return None
    i = np.flatnonzero(np.isclose(grid.rows, best[grid.params[0]]))
    j = np.flatnonzero(np.isclose(grid.cols, best[grid.params[1]]))
    return (int(i[0]), int(j[0])) if len(i) and len(j) else None


def _plot_heatmap(
    grid: _Grid,
    metric: str,
    best: dict[str, Any] | None,
    other_best: dict[str, Any] | None,
    other_label: str,
    title: str,
    path: Path,
    files: list[Path],
) -> None:
    nr, nc = grid.value.shape
    fig, ax = plt.subplots(figsize=(max(6.4, 1.05 * nc + 2.6), max(4.0, 0.75 * nr + 2.5)))
    cmap = plt.get_cmap("viridis").with_extremes(bad=(0.0, 0.0, 0.0, 0.0))
    data = np.ma.masked_invalid(grid.value)
    finite = grid.value[np.isfinite(grid.value)]
    if finite.size:
        im = ax.imshow(data, cmap=cmap, origin="lower", aspect="auto", vmin=finite.min(), vmax=finite.max())
        fig.colorbar(im, ax=ax, label=_METRIC_LABEL.get(metric, metric))
    else:
        ax.imshow(np.zeros_like(grid.value), cmap=cmap, origin="lower", aspect="auto", alpha=0.0)
    span = (finite.max() - finite.min()) if finite.size else 0.0
    for i in range(nr):
        for j in range(nc):
            v = grid.value[i, j]
            if np.isfinite(v):
                bright = span > 0 and (v - finite.min()) / span > 0.6
                ax.text(
                    j, i, _fmt(v), ha="center", va="center", fontsize=8, color="black" if bright else "white"
                )
            else:
                ax.add_patch(
                    Rectangle(
                        (j - 0.5, i - 0.5), 1, 1, facecolor="0.85", edgecolor="0.45", hatch="///", lw=0.0
                    )
                )
                ax.text(
                    j,
                    i,
                    "unstable" if grid.n_any[i, j] else "no data",
                    ha="center",
                    va="center",
                    fontsize=7,
                    color="0.2",
                    bbox={"facecolor": "0.85", "edgecolor": "none", "pad": 1},
                )
    cell = _cell_of(grid, best)
    if cell is not None:
        i, j = cell
        ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, edgecolor="red", lw=2.8))
        ax.annotate(
            f"min {_fmt(best[metric])} N",
            xy=(j, i + 0.5),
            xytext=(0, 4),
            textcoords="offset points",
            ha="center",
            va="bottom",
            fontsize=8,
            color="red",
            fontweight="bold",
            bbox={"facecolor": "white", "edgecolor": "red", "pad": 1.5, "alpha": 0.9},
            annotation_clip=False,
        )
    ocell = _cell_of(grid, other_best)
    if ocell is not None and ocell != cell:
        i, j = ocell
        ax.add_patch(
            Rectangle((j - 0.45, i - 0.45), 0.9, 0.9, fill=False, edgecolor="orange", lw=1.8, ls="--")
        )
    ax.set_xticks(range(nc), [_fmt(v) for v in grid.cols])
    ax.set_yticks(range(nr), [_fmt(v) for v in grid.rows])
    ax.set_xlabel(_AXIS_LABEL.get(grid.params[1], grid.params[1]))
    ax.set_ylabel(_AXIS_LABEL.get(grid.params[0], grid.params[0]))
    sub = (grid.note + "\n" if grid.note else "") + "status ok only; hatched = no ok data"
    ax.set_title(f"{title}\n{sub}", fontsize=9)
    handles = []
    if best is not None:
        label = f"min {metric.split('_')[0]} {_fmt(best[metric])} N: {_params_text(best)}"
        handles.append(Patch(facecolor="none", edgecolor="red", lw=2, label=label))
    if ocell is not None and ocell != cell and other_best is not None:
        label = f"{other_label}: {_params_text(other_best)}"
        handles.append(Patch(facecolor="none", edgecolor="orange", ls="--", lw=1.5, label=label))
    if handles:
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(0.0, -0.14), fontsize=7, frameon=False)
    fig.tight_layout()
    _save(fig, path, files)


# ----------------------------------------------------------------------------------------------------
# force over time


def _phase_runs(phase: np.ndarray) -> list[tuple[int, int, int]]:
    """(start, stop, phase) runs of constant phase; stop is exclusive."""
    if phase.size == 0:
        return []
    edges = np.flatnonzero(np.diff(phase)) + 1
    starts = np.concatenate([[0], edges])
    stops = np.concatenate([edges, [phase.size]])
    return [(int(s), int(e), int(phase[s])) for s, e in zip(starts, stops, strict=True)]


def _plot_traces(
    chosen: list[tuple[str, Any]],
    frame: pd.DataFrame,
    status: pd.Series,
    traces: dict[str, np.ndarray],
    row_of: dict[Any, int],
    dt: float | None,
    path: Path,
    files: list[Path],
) -> None:
    force = np.asarray(traces["force_mean_n"])
    phases = np.asarray(traces["phase"]) if "phase" in traces else None
    fig, axes = plt.subplots(len(chosen), 1, figsize=(9.0, 2.5 * len(chosen) + 0.6), squeeze=False)
    seen_phases: set[int] = set()
    for ax, (label, idx) in zip(axes[:, 0], chosen, strict=True):
        k = row_of[idx]
        f = force[k].astype(float)
        ph = phases[k].astype(int) if phases is not None else None
        n = f.size
        if ph is not None:
            live = np.flatnonzero(ph != int(Phase.DONE))
            n = int(live[-1]) + 1 if live.size else n
        t = np.arange(n) * (dt if dt else 1.0)
        step = dt if dt else 1.0
        if ph is not None:
            for s, e, p in _phase_runs(ph[:n]):
                try:
                    color = _PHASE_COLOR[Phase(p)]
                except ValueError:
                    color = "white"
                ax.axvspan(s * step, e * step, color=color, alpha=0.6, lw=0)
                seen_phases.add(p)
        ax.plot(t, f[:n], color="black", lw=1.0)
        if n and np.isfinite(f[:n]).any():
            kmax = int(np.nanargmax(f[:n]))
            where = ""
            if ph is not None:
                try:
                    where = f" ({Phase(int(ph[kmax])).name.lower()})"
                except ValueError:
                    where = ""
            ax.plot(t[kmax], f[kmax], "o", color="red", ms=4)
            ax.annotate(
                f"peak {_fmt(f[kmax])} N{where}",
                xy=(t[kmax], f[kmax]),
                xytext=(5, -2),
                textcoords="offset points",
                fontsize=7,
                color="red",
                va="top",
            )
        row = frame.loc[idx]
        st = status.loc[idx]
        ax.set_title(
            f"{label}: {_params_text(row)} — total {_fmt(row[TOTAL])} N, peak {_fmt(row[PEAK])} N"
            + ("" if st == "ok" else f" [status {st}]"),
            fontsize=8,
        )
        ax.set_ylabel("f_t (N)")
        ax.set_xlim(0, max(t[-1] if n else 1.0, step))
        ax.set_ylim(bottom=0)
    axes[-1, 0].set_xlabel("time (s)" if dt else "step (dt unknown)")
    handles = [
        Patch(facecolor=_PHASE_COLOR[Phase(p)], alpha=0.6, label=Phase(p).name.lower())
        for p in sorted(seen_phases)
        if p in Phase._value2member_map_
    ]
    if handles:
        fig.legend(handles=handles, loc="upper center", ncol=len(handles), fontsize=8, frameon=False)
        fig.tight_layout(rect=(0, 0, 1, 1 - 0.35 / fig.get_figheight()))
    else:
        fig.tight_layout()
    _save(fig, path, files)


def plot_force_trace(
    force: np.ndarray,
    phase: np.ndarray | None,
    dt: float | None,
    path: Path | str,
    *,
    title: str = "",
) -> Path:
    """Save one f_t trace over time with its phases shaded (as in the report's trace figure) to ``path``.

    ``force`` and ``phase`` are one trajectory's ``(nstep,)`` traces; DONE padding is cut off. Used by
    ``python -m mjxbite.run --plot``.
    """
    path = Path(path)
    f = np.asarray(force, dtype=float)
    ph = None if phase is None else np.asarray(phase).astype(int)
    n = f.size
    if ph is not None:
        live = np.flatnonzero(ph != int(Phase.DONE))
        n = int(live[-1]) + 1 if live.size else n
    step = dt if dt else 1.0
    t = np.arange(n) * step
    fig, ax = plt.subplots(figsize=(9.0, 3.2))
    handles = []
    if ph is not None:
        seen: set[int] = set()
        for s, e, p in _phase_runs(ph[:n]):
            color = _PHASE_COLOR.get(Phase(p), "white") if p in Phase._value2member_map_ else "white"
            ax.axvspan(s * step, e * step, color=color, alpha=0.6, lw=0)
            seen.add(p)
        handles = [
            Patch(facecolor=_PHASE_COLOR[Phase(p)], alpha=0.6, label=Phase(p).name.lower())
            for p in sorted(seen)
            if p in Phase._value2member_map_
        ]
    ax.plot(t, f[:n], color="black", lw=1.0)
    ax.set_xlabel("time (s)" if dt else "step (dt unknown)")
    ax.set_ylabel("f_t (N)")
    ax.set_xlim(0, max(t[-1] if n else 1.0, step))
    ax.set_ylim(bottom=0)
    if title:
        ax.set_title(title, fontsize=9)
    if handles:
        ax.legend(handles=handles, loc="upper right", fontsize=7, ncol=len(handles), frameon=False)
    fig.tight_layout()
    _save(fig, path, [])
    return path


def _plot_peak_hist(
    vals: np.ndarray, threshold: float | None, share: float, path: Path, files: list[Path]
) -> None:
    fig, ax = plt.subplots(figsize=(6.0, 3.4))
    ax.hist(vals, bins=min(40, max(5, vals.size // 3)), color="#4c72b0", edgecolor="white")
    ax.set_xlabel("peak force max f_t (N)")
    ax.set_ylabel("trajectories (status ok)")
    if threshold is None:
        ax.set_title("peak force of the status-ok trajectories (no threshold given)", fontsize=9)
    else:
        ax.axvline(threshold, color="red", ls="--", lw=1.5, label=f"threshold {_fmt(threshold)} N")
        ax.set_title(f"{share:.1%} of ok trajectories exceed {_fmt(threshold)} N", fontsize=9)
        ax.legend(fontsize=8)
    fig.tight_layout()
    _save(fig, path, files)


# ----------------------------------------------------------------------------------------------------
# tables


def _md_table(df: pd.DataFrame) -> str:
    cols = [str(c) for c in df.columns]
    lines = ["| " + " | ".join(cols) + " |", "|" + "|".join("---" for _ in cols) + "|"]
    for _, r in df.iterrows():
        lines.append("| " + " | ".join(_fmt(v) if not isinstance(v, str) else v for v in r) + " |")
    return "\n".join(lines)


def _html_table(df: pd.DataFrame) -> str:
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in df.columns)
    body = []
    for _, r in df.iterrows():
        cells = "".join(f"<td>{html.escape(v if isinstance(v, str) else _fmt(v))}</td>" for v in r)
        body.append(f"<tr>{cells}</tr>")
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


# ----------------------------------------------------------------------------------------------------
# the report


def select_trajectories(frame: pd.DataFrame, highlight: list[dict] | None = None) -> list[tuple[str, Any]]:
    """(label, frame index label) of the trajectories whose f_t is plotted.

    ``highlight``: dicts of parameter values (any subset of ``schema.PARAMETER_NAMES``) and an optional
    ``"label"``; each picks the best status-ok match by total force (or the first match when none is ok).
    Default: the optimum and the worst status-ok trajectory by total force, plus the paper's suboptimal
    example (alpha 100, d 80, beta 80, e 40) when present. Specs that match nothing are skipped.
    """
    status = _status_names(frame)
    ok = (status == "ok") & np.isfinite(frame[TOTAL].to_numpy(dtype=float))
    chosen: list[tuple[str, Any]] = []
    if highlight is None:
        if ok.any():
            tot = frame.loc[ok, TOTAL]
            chosen.append(("optimum (min total)", tot.idxmin()))
            if len(tot) > 1:
                chosen.append(("worst (max total)", tot.idxmax()))
        specs: list[dict] = [{"label": "paper suboptimal example", **PAPER_SUBOPTIMAL}]
    else:
        specs = list(highlight)
    simulated = status != "pending"  # a pending row has no traces to plot
    for i, spec in enumerate(specs):
        labels = [lb for lb in _match_rows(frame, spec) if simulated.loc[lb]]
        if not labels:
            continue
        ok_labels = [lb for lb in labels if ok.loc[lb]]
        pick = frame.loc[ok_labels, TOTAL].idxmin() if ok_labels else labels[0]
        name = str(spec.get("label", f"highlight {i + 1}"))
        chosen.append((name, pick))
    out: list[tuple[str, Any]] = []
    seen: set[Any] = set()
    for name, idx in chosen:
        if idx in seen:
            out = [(f"{n} = {name}" if i == idx else n, i) for n, i in out]
            continue
        seen.add(idx)
        out.append((name, idx))
    return out


def write_report(
    frame: pd.DataFrame,
    traces: dict[str, np.ndarray],
    attrs: dict[str, Any],
    out_dir: Path,
    *,
    force_threshold_n: float | None = DEFAULT_FORCE_THRESHOLD_N,
    highlight: list[dict] | None = None,
    top_n: int = 10,
    trace_index: Sequence[Any] | None = None,
    maps: dict[str, np.ndarray] | None = None,
    spreads: dict[str, float] | None = None,
) -> ReportSummary:
    """Write the sweep report into ``out_dir`` and return what it found.

    ``frame``: one row per trajectory, columns ``schema.PARAMETER_NAMES``, at least ``total_force_n`` and
    ``peak_force_n``, ``status`` (lower-case Status names, or Status integers) and optionally
    ``failed_step`` / ``message``. ``traces``: field -> array (n, nstep, ...); only ``force_mean_n`` and
    ``phase`` are used. Row k of a trace array belongs to the frame row with index label
    ``trace_index[k]``, or, without ``trace_index``, to ``frame.iloc[k]``. ``attrs``: ``dt`` (s) turns
    steps into seconds; ``engine``, ``nstep`` and ``config_text`` are shown when present.
    Only status-ok trajectories with a finite metric count for optima, heatmaps, rankings and the
    threshold share; the others are listed in ``unstable.csv``.
    ``maps`` (``mjxbite.store.load_maps``: the surface and ``vertex_impulse_n_s`` with one row per frame
    row) draws where on the face the best, worst and the paper's bites load the head. ``spreads``
    (metric -> relative run-to-run spread) sets which bites tie with the best; without it the spread
    measured for the file's engine is used (``mjxbite.ranking``).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    for col in (TOTAL, PEAK):
        if col not in frame.columns:
            raise ValueError(f"results table has no {col!r} column")
    files: list[Path] = []
    notes: list[str] = []
    status = _status_names(frame)
    total = frame[TOTAL].to_numpy(dtype=float)
    peak = frame[PEAK].to_numpy(dtype=float)
    is_ok = (status == "ok").to_numpy()
    ok_total = pd.Series(is_ok & np.isfinite(total), index=frame.index)
    ok_peak = pd.Series(is_ok & np.isfinite(peak), index=frame.index)
    n_ok_nan = int((is_ok & ~np.isfinite(total)).sum())
    if n_ok_nan:
        notes.append(f"{n_ok_nan} status-ok trajectories have a non-finite total force and were ignored")

    counts = {s.name.lower(): 0 for s in Status}
    for name, c in status.value_counts().items():
        counts[str(name)] = int(c)
    n_unstable = int(status.isin(_UNSTABLE).sum())

    best_total = best_row(frame.assign(status=status), TOTAL)
    best_peak = best_row(frame.assign(status=status), PEAK)
    peaks_ok = peak[ok_peak.to_numpy()]
    share = (
        float(np.mean(peaks_ok > force_threshold_n))
        if peaks_ok.size and force_threshold_n is not None
        else float("nan")
    )

    # -- the best bites as sets: ties within the run-to-run spread
    ties, tie_notes = best_sets(frame.assign(status=status), str(attrs.get("engine", "?")), spreads)
    notes.extend(tie_notes)
    best_set_md = out_dir / "best_set.md"
    best_set_md.write_text(_best_set_md(frame, ties))
    files.append(best_set_md)

    # -- where on the face (per-vertex impulse maps)
    face_fig: Path | None = None
    if maps is not None and "vertex_impulse_n_s" in maps:
        face_fig = out_dir / "face_map.png"
        if not _plot_face_maps(frame, status, maps, face_fig, files):
            face_fig = None
            notes.append("no finished soft-head bite to draw on the face map")

    # -- heatmaps (paper Figs. 5 and 6)
    heatmaps: dict[str, dict[str, Path | str]] = {}
    for key, params, phase_name in (("entry", ENTRY_GRID, "Entry"), ("exit", EXIT_GRID, "Exit")):
        heatmaps[key] = {}
        for metric, best, other, other_label in (
            (TOTAL, best_total, best_peak, "min peak"),
            (PEAK, best_peak, best_total, "min total"),
        ):
            ok_mask = ok_total if metric == TOTAL else ok_peak
            g = _grid(frame, ok_mask, params, metric)
            mname = "total" if metric == TOTAL else "peak"
            if g is None:
                heatmaps[key][mname] = GRID_TOO_SMALL
                continue
            path = out_dir / f"heatmap_{key}_{mname}.png"
            title = (
                f"{phase_name} phase: {mname} contact force over {_SYMBOL[params[0]]} x {_SYMBOL[params[1]]}"
            )
            _plot_heatmap(g, metric, best, other, other_label, title, path, files)
            heatmaps[key][mname] = path

    # -- force over time (paper Fig. 4, bottom row)
    chosen = select_trajectories(frame, highlight)
    trace_fig: Path | None = None
    trace_note = ""
    if "force_mean_n" in traces and chosen:
        n_tr = np.asarray(traces["force_mean_n"]).shape[0]
        if trace_index is not None:
            row_of = {lb: k for k, lb in enumerate(trace_index)}
        elif n_tr == len(frame):
            row_of = {lb: k for k, lb in enumerate(frame.index)}
        else:
            row_of = {}
            trace_note = f"trace arrays have {n_tr} rows but the table {len(frame)}; pass trace_index"
        missing = [name for name, idx in chosen if idx not in row_of]
        chosen = [(name, idx) for name, idx in chosen if idx in row_of]
        if missing and not trace_note:
            trace_note = "no traces for: " + ", ".join(missing)
        if chosen:
            dt = attrs.get("dt")
            dt = float(dt) if dt is not None and float(dt) > 0 else None
            trace_fig = out_dir / "force_over_time.png"
            _plot_traces(chosen, frame, status, traces, row_of, dt, trace_fig, files)
    else:
        trace_note = "no force_mean_n traces given" if chosen else "no trajectory to plot"
    if trace_note:
        notes.append(trace_note)

    # -- threshold share histogram
    hist_fig: Path | None = None
    if peaks_ok.size:
        hist_fig = out_dir / "peak_force_histogram.png"
        _plot_peak_hist(peaks_ok, force_threshold_n, share, hist_fig, files)

    # -- ranking tables
    pcols = [p for p in PARAMETER_NAMES if p in frame.columns]
    extra = [c for c in ("impulse_n_s", "max_contact_force_n", "bite_detected") if c in frame.columns]
    ranked = frame.loc[ok_total, pcols + [TOTAL, PEAK] + extra].sort_values(TOTAL, kind="stable")
    ranked.insert(0, "rank", np.arange(1, len(ranked) + 1))
    ranked.insert(1, "index", ranked.index)
    ranking_csv = out_dir / "ranking.csv"
    ranked.to_csv(ranking_csv, index=False)
    files.append(ranking_csv)
    top = ranked.head(top_n)
    bottom = ranked.iloc[max(len(top), len(ranked) - top_n) :]
    ranking_md_text = f"## Top {len(top)} by total force (lowest first)\n\n" + (
        _md_table(top) if len(top) else "_no status-ok trajectories_"
    )
    if len(bottom):
        ranking_md_text += f"\n\n## Bottom {len(bottom)} by total force\n\n" + _md_table(bottom)
    ranking_md = out_dir / "ranking.md"
    ranking_md.write_text(ranking_md_text + "\n")
    files.append(ranking_md)

    # -- unstable / not ok list
    not_ok = frame.loc[status != "ok"]
    ucols = pcols + [c for c in ("failed_step", "message") if c in frame.columns]
    unstable = not_ok[ucols].copy()
    unstable.insert(0, "status", status.loc[not_ok.index])
    unstable.insert(0, "index", unstable.index)
    unstable_csv = out_dir / "unstable.csv"
    unstable.to_csv(unstable_csv, index=False)
    files.append(unstable_csv)

    summary = ReportSummary(
        best_by_total=best_total,
        best_by_peak=best_peak,
        n_total=len(frame),
        n_ok=int(is_ok.sum()),
        n_unstable=n_unstable,
        share_above_threshold=share,
        threshold_n=None if force_threshold_n is None else float(force_threshold_n),
        counts_by_status={k: v for k, v in counts.items() if v or k in ("ok",)},
        files=files,
        notes=notes,
        ties=ties,
    )
    ctx = {
        "face_fig": face_fig,
        "attrs": attrs,
        "heatmaps": heatmaps,
        "trace_fig": trace_fig,
        "hist_fig": hist_fig,
        "top": top,
        "bottom": bottom,
        "unstable": unstable,
        "paper": _paper_rows(frame, status, ranked),
    }
    md = out_dir / "index.md"
    md.write_text(_index_md(summary, ctx))
    hp = out_dir / "index.html"
    hp.write_text(_index_html(summary, ctx))
    files.extend([md, hp])
    return summary


#: Metric labels of the best-set table and the face maps.
_BEST_SET_LABEL = {
    "soft_impulse_n_s": "soft-tissue impulse (N s): the summed force on the soft head over time",
    "soft_sustained_peak_force_n": "sustained soft-tissue peak (N): summed force, 200 ms moving mean",
    TOTAL: "the paper's total Σf_t (N): mean per contact point, engine- and mesh-dependent",
    PEAK: "the paper's peak max f_t (N): mean per contact point, engine- and mesh-dependent",
}


def _best_set_md(frame: pd.DataFrame, ties: dict[str, TieSet]) -> str:
    out = [
        "# The best bites, as sets",
        "",
        "A bite ties with the best when its value is within the metric's 95th-percentile run-to-run",
        "spread of the best value (docs/metrics.md); a metric whose ties hold more than half of the",
        "ranked bites is unfit for ranking.",
        "",
    ]
    if not ties:
        return "\n".join([*out, "_no status-ok bite to rank_"]) + "\n"
    for metric, tie in ties.items():
        out += [f"## {_BEST_SET_LABEL.get(metric, metric)}", "", describe(tie) + ".", ""]
        rows = frame.loc[list(tie.tied[:20]), [p for p in PARAMETER_NAMES if p in frame.columns] + [metric]]
        out += [_md_table(rows.reset_index()), ""]
        if len(tie.tied) > 20:
            out += [f"… and {len(tie.tied) - 20} more tied bites", ""]
    return "\n".join(out) + "\n"


def _face_choices(frame: pd.DataFrame, ok: np.ndarray) -> list[tuple[str, int]]:
    """(label, row position) of the best and worst bite by soft-tissue impulse and the paper's optimum."""
    metric = "soft_impulse_n_s" if "soft_impulse_n_s" in frame.columns else TOTAL
    values = np.where(ok, frame[metric].to_numpy(dtype=float), np.nan)
    if not np.isfinite(values).any():
        return []
    chosen = [("best", int(np.nanargmin(values))), ("worst", int(np.nanargmax(values)))]
    paper = _match_rows(frame, PAPER_OPTIMUM)
    if paper and ok[frame.index.get_loc(paper[0])]:
        chosen.append(("paper optimum", int(frame.index.get_loc(paper[0]))))
    unique: dict[int, list[str]] = {}
    for label, row in chosen:
        unique.setdefault(row, []).append(label)
    return [(" = ".join(labels), row) for row, labels in unique.items()]


def _plot_face_maps(
    frame: pd.DataFrame, status: pd.Series, maps: dict[str, np.ndarray], path: Path, files: list[Path]
) -> bool:
    """Per-vertex impulse per area (kPa s) on the head surface: a front view and the mouth cut open."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    impulse = np.asarray(maps["vertex_impulse_n_s"], dtype=float)
    ok = (status == "ok").to_numpy() & np.isfinite(impulse).all(axis=1)
    chosen = _face_choices(frame, ok)
    if not chosen:
        return False
    verts = np.asarray(maps["vertices"], dtype=float)
    tris = np.asarray(maps["triangles"], dtype=int)
    density = impulse / np.asarray(maps["vertex_area_m2"], dtype=float)[None, :] / 1000.0  # kPa s
    corners = verts[tris]  # (ntri, 3, 3), mouth frame: x forward, y left, z up
    face = (
        (corners[..., 0] > -0.10) & (np.abs(corners[..., 1]) < 0.065) & (np.abs(corners[..., 2]) < 0.06)
    ).all(axis=1)
    views = (
        ("front", 0.0, 10.0, face),
        ("mouth, cut at the mid-plane", 90.0, 5.0, face & (corners[..., 1].max(axis=1) <= 0.005)),
    )
    vmax = max(float(np.nanmax(density[[r for _, r in chosen]])), 1e-9)
    norm = matplotlib.colors.PowerNorm(0.5, vmin=0.0, vmax=vmax)
    cmap = plt.get_cmap("YlOrRd")
    fig = plt.figure(figsize=(4.2 * len(chosen), 7.6))
    for col, (label, row) in enumerate(chosen):
        face_value = density[row][tris].mean(axis=1)
        for k, (view, azim, elev, mask) in enumerate(views):
            ax = fig.add_subplot(2, len(chosen), 1 + col + k * len(chosen), projection="3d")
            colours = cmap(norm(face_value[mask]))
            colours[face_value[mask] <= 0] = (0.93, 0.93, 0.93, 1.0)  # unloaded skin in light grey
            poly = Poly3DCollection(
                corners[mask], facecolors=colours, linewidths=0.2, edgecolors=(0, 0, 0, 0.25)
            )
            ax.add_collection3d(poly)
            lo, hi = corners[mask].reshape(-1, 3).min(axis=0), corners[mask].reshape(-1, 3).max(axis=0)
            ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), zlim=(lo[2], hi[2]))
            ax.set_box_aspect(hi - lo)
            ax.view_init(elev=elev, azim=azim)
            ax.set_axis_off()
            title = f"{label}\n{_params_text(frame.iloc[row])}" if k == 0 else view
            ax.set_title(title, fontsize=8)
    mappable = plt.cm.ScalarMappable(cmap=cmap, norm=norm)
    fig.colorbar(mappable, ax=fig.axes, shrink=0.6, label="impulse per area (kPa s)")
    fig.suptitle("Where the spoon loads the face: per-vertex impulse over the bite")
    _save(fig, path, files)
    return True


def _paper_rows(frame: pd.DataFrame, status: pd.Series, ranked: pd.DataFrame) -> list[dict[str, Any]]:
    out = []
    rank_of = dict(zip(ranked["index"], ranked["rank"], strict=True))
    for name, spec in (("paper optimum", PAPER_OPTIMUM), ("paper suboptimal example", PAPER_SUBOPTIMAL)):
        labels = _match_rows(frame, spec)
        if not labels:
            continue
        lb = labels[0]
        row = frame.loc[lb]
        out.append(
            {
                "set": name,
                "parameters": _params_text(spec),
                "status": status.loc[lb],
                TOTAL: float(row[TOTAL]),
                PEAK: float(row[PEAK]),
                "rank": f"{rank_of[lb]} / {len(ranked)}" if lb in rank_of else "-",
            }
        )
    return out


def _summary_lines(s: ReportSummary, attrs: dict[str, Any]) -> list[tuple[str, str]]:
    dt = attrs.get("dt")
    lines = [
        ("engine", str(attrs.get("engine", "?"))),
        ("dt", f"{_fmt(dt)} s" if dt is not None else "?"),
        ("steps per trajectory", _fmt(attrs.get("nstep"))),
        ("head", fidelity_line(attrs.get("config_text"))),
        ("trajectories", str(s.n_total)),
        ("status ok", str(s.n_ok)),
        ("unstable (warning / diverged / overflow)", str(s.n_unstable)),
    ]
    if s.best_by_total:
        b = s.best_by_total
        lines.append(
            ("best by total", f"{_params_text(b)}: total {_fmt(b[TOTAL])} N, peak {_fmt(b[PEAK])} N")
        )
    else:
        lines.append(("best by total", "none (no status-ok trajectory)"))
    if s.best_by_peak:
        b = s.best_by_peak
        lines.append(("best by peak", f"{_params_text(b)}: peak {_fmt(b[PEAK])} N, total {_fmt(b[TOTAL])} N"))
    else:
        lines.append(("best by peak", "none (no status-ok trajectory)"))
    if s.threshold_n is None:
        lines.append(("peak force above threshold", "no threshold given (--threshold N; docs/report.md)"))
    else:
        share = "n/a" if math.isnan(s.share_above_threshold) else f"{s.share_above_threshold:.1%}"
        lines.append(
            (
                "peak force above threshold",
                f"{share} of status-ok trajectories exceed {_fmt(s.threshold_n)} N",
            )
        )
    return lines


_HEATMAP_CAPTION = {
    "entry": "Entry phase (paper Fig. 5): each (α, d) cell shows the minimum over the exit parameters "
    "(β, e) of the status-ok trajectories in that cell, or their fixed values (plot title says which). "
    "Red box: the optimum of that metric; dashed orange: the optimum of the other metric.",
    "exit": "Exit phase (paper Fig. 6): each (β, e) cell shows the minimum over the entry parameters "
    "(α, d) of the status-ok trajectories in that cell, or their fixed values (plot title says which). "
    "Red box: the optimum of that metric; dashed orange: the optimum of the other metric.",
}


def _index_md(s: ReportSummary, ctx: dict[str, Any]) -> str:
    attrs = ctx["attrs"]
    out = ["# Bite-transfer sweep report", ""]
    out += [f"- **{k}**: {v}" for k, v in _summary_lines(s, attrs)]
    out += ["", "Total force is Σ_t f_t and depends on dt; impulse_n_s = Σ_t f_t·dt does not.", ""]
    out += ["## Counts by status", "", "| status | trajectories |", "|---|---|"]
    out += [f"| {k} | {v} |" for k, v in s.counts_by_status.items()]
    if ctx["paper"]:
        out += ["", "## The paper's parameter sets in this sweep", "", _md_table(pd.DataFrame(ctx["paper"]))]
    out += [
        "",
        "## The best bites, as sets",
        "",
        "Ties within the run-to-run spread: [best_set.md](best_set.md).",
        "",
    ]
    out += [f"- {describe(t)}" for t in s.ties.values()]
    if ctx["face_fig"] is not None:
        out += ["", "## Where on the face", "", f"![per-vertex impulse]({ctx['face_fig'].name})"]
    for key in ("entry", "exit"):
        out += ["", f"## {key.capitalize()} heatmaps", "", _HEATMAP_CAPTION[key], ""]
        for mname in ("total", "peak"):
            v = ctx["heatmaps"][key][mname]
            out.append(
                f"![{key} {mname} force]({Path(v).name})" if isinstance(v, Path) else f"{mname}: *{v}*"
            )
            out.append("")
    out += ["## Contact force over time", ""]
    if ctx["trace_fig"] is not None:
        out.append(f"![f_t over time]({ctx['trace_fig'].name})")
    else:
        out.append("*no traces to plot*")
    if ctx["hist_fig"] is not None:
        out += ["", "## Peak force distribution", "", f"![peak force histogram]({ctx['hist_fig'].name})"]
    out += ["", "## Ranking by total force", "", "Full ranking: [ranking.csv](ranking.csv).", "", "Top:", ""]
    out.append(_md_table(ctx["top"]) if len(ctx["top"]) else "_no status-ok trajectories_")
    if len(ctx["bottom"]):
        out += ["", "Bottom:", "", _md_table(ctx["bottom"])]
    out += [
        "",
        f"## Not ok ({len(ctx['unstable'])})",
        "",
        "Excluded from optima: [unstable.csv](unstable.csv).",
        "",
    ]
    if len(ctx["unstable"]):
        out.append(_md_table(ctx["unstable"].head(50).astype(str)))
        if len(ctx["unstable"]) > 50:
            out.append(f"\n… {len(ctx['unstable']) - 50} more in unstable.csv")
    if s.notes:
        out += ["", "## Notes", ""] + [f"- {n}" for n in s.notes]
    if attrs.get("config_text"):
        out += ["", "## Sweep configuration", "", "```toml", str(attrs["config_text"]).rstrip(), "```"]
    return "\n".join(out) + "\n"


def _index_html(s: ReportSummary, ctx: dict[str, Any]) -> str:
    attrs = ctx["attrs"]
    e = html.escape
    out = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8"><title>Bite-transfer sweep report</title>',
        "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
        "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;"
        "font-size:90%}th{background:#eee}img{max-width:100%;border:1px solid #ddd}"
        ".na{color:#777;font-style:italic}</style></head><body>",
        "<h1>Bite-transfer sweep report</h1>",
        "<table>",
    ]
    out += [f"<tr><th>{e(k)}</th><td>{e(v)}</td></tr>" for k, v in _summary_lines(s, attrs)]
    out += [
        "</table>",
        "<p>Total force is Σ<sub>t</sub> f<sub>t</sub> and depends on dt; impulse_n_s does not.</p>",
    ]
    out += [
        "<h2>Counts by status</h2>",
        _html_table(pd.DataFrame(list(s.counts_by_status.items()), columns=["status", "trajectories"])),
    ]
    if ctx["paper"]:
        out += ["<h2>The paper's parameter sets in this sweep</h2>", _html_table(pd.DataFrame(ctx["paper"]))]
    out += [
        "<h2>The best bites, as sets</h2>",
        '<p>Ties within the run-to-run spread: <a href="best_set.md">best_set.md</a>.</p>',
        "<ul>",
    ]
    out += [f"<li>{e(describe(t))}</li>" for t in s.ties.values()] + ["</ul>"]
    if ctx["face_fig"] is not None:
        out += [
            "<h2>Where on the face</h2>",
            f'<p><img src="{e(ctx["face_fig"].name)}" alt="per-vertex impulse"></p>',
        ]
    for key in ("entry", "exit"):
        out += [f"<h2>{key.capitalize()} heatmaps</h2>", f"<p>{e(_HEATMAP_CAPTION[key])}</p>"]
        for mname in ("total", "peak"):
            v = ctx["heatmaps"][key][mname]
            if isinstance(v, Path):
                out.append(f'<p><img src="{e(v.name)}" alt="{key} {mname} force heatmap"></p>')
            else:
                out.append(f'<p class="na">{e(mname)}: {e(v)}</p>')
    out.append("<h2>Contact force over time</h2>")
    if ctx["trace_fig"] is not None:
        out.append(f'<p><img src="{e(ctx["trace_fig"].name)}" alt="f_t over time"></p>')
    else:
        out.append('<p class="na">no traces to plot</p>')
    if ctx["hist_fig"] is not None:
        out += [
            "<h2>Peak force distribution</h2>",
            f'<p><img src="{e(ctx["hist_fig"].name)}" alt="peak force histogram"></p>',
        ]
    out += ["<h2>Ranking by total force</h2>", '<p>Full ranking: <a href="ranking.csv">ranking.csv</a>.</p>']
    out.append(_html_table(ctx["top"]) if len(ctx["top"]) else '<p class="na">no status-ok trajectories</p>')
    if len(ctx["bottom"]):
        out += ["<p>Bottom:</p>", _html_table(ctx["bottom"])]
    out += [
        f"<h2>Not ok ({len(ctx['unstable'])})</h2>",
        '<p>Excluded from optima: <a href="unstable.csv">unstable.csv</a>.</p>',
    ]
    if len(ctx["unstable"]):
        out.append(_html_table(ctx["unstable"].head(50).astype(str)))
    if s.notes:
        out += ["<h2>Notes</h2>", "<ul>"] + [f"<li>{e(n)}</li>" for n in s.notes] + ["</ul>"]
    if attrs.get("config_text"):
        out += ["<h2>Sweep configuration</h2>", f"<pre>{e(str(attrs['config_text']))}</pre>"]
    out.append("</body></html>")
    return "\n".join(out) + "\n"


# ----------------------------------------------------------------------------------------------------
# file wrapper and CLI


def write_report_from_file(
    path: Path | str,
    out_dir: Path | str,
    *,
    force_threshold_n: float | None = DEFAULT_FORCE_THRESHOLD_N,
    highlight: list[dict] | None = None,
    top_n: int = 10,
    spreads: dict[str, float] | None = None,
) -> ReportSummary:
    """Read a results file with :mod:`mjxbite.store` and write its report (see :func:`write_report`).

    Only the traces of the plotted trajectories are read (the store's frame index is the trajectory
    number, which is also the trace row). Raises FileNotFoundError for a missing file; the store's own
    errors (``mjxbite.store.StoreError``, OSError) pass through.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no such results file: {path}")
    from mjxbite import store

    frame = store.load(path)
    attrs = store.load_attrs(path)
    chosen = select_trajectories(frame, highlight) if TOTAL in frame.columns else []
    traces: dict[str, np.ndarray] = {}
    trace_index: list[Any] = []
    if chosen:
        labels = sorted({idx for _, idx in chosen}, key=lambda lb: frame.index.get_loc(lb))
        positions = np.array([frame.index.get_loc(lb) for lb in labels], dtype=np.int64)
        for fields in (["force_mean_n", "phase"], ["force_mean_n"]):
            try:  # a store made with custom trace fields may lack phase (or force_mean_n)
                traces = store.load_traces(path, fields=fields, index=positions)
            except store.StoreError:
                continue
            trace_index = labels
            break
    try:
        maps = store.load_maps(path)
    except store.StoreError:  # a rigid-tier sweep, or a file from before per-vertex maps
        maps = None
    return write_report(
        frame,
        traces,
        attrs,
        Path(out_dir),
        force_threshold_n=force_threshold_n,
        highlight=highlight,
        top_n=top_n,
        trace_index=trace_index,
        maps=maps,
        spreads=spreads,
    )


def _store_errors() -> tuple[type[BaseException], ...]:
    try:
        from mjxbite.store import StoreError
    except Exception:  # store not importable: only the OS errors are expected
        return (FileNotFoundError, OSError)
    return (StoreError, FileNotFoundError, OSError)


@handle_errors  # a user error (mjxbite.errors.Error) is one line "error: ..." and exit 2; a bug, a traceback
def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m mjxbite.report", description="Write the HTML/Markdown report of a sweep results file."
    )
    parser.add_argument("results", type=Path, help="results file (HDF5, written by mjxbite.store)")
    parser.add_argument("--out", type=Path, required=True, help="output folder")
    parser.add_argument(
        "--threshold",
        type=finite_float,
        default=DEFAULT_FORCE_THRESHOLD_N,
        help="peak-force threshold in N: the report gives the share of bites above it (default: none, as no "
        "published limit applies to the simulated force; docs/report.md)",
    )
    parser.add_argument(
        "--top", type=positive_int, default=10, help="rows in the top / bottom ranking tables"
    )
    args = parser.parse_args(argv)
    if args.out.exists() and not args.out.is_dir():
        print(
            f"mjxbite.report: error: --out {args.out} is a file: give a folder for the report",
            file=sys.stderr,
        )
        return 2
    if not args.results.is_file():
        why = "is a folder, not a results file" if args.results.is_dir() else "no such file"
        print(f"mjxbite.report: error: cannot read {args.results}: {why}", file=sys.stderr)
        return 2
    try:
        summary = write_report_from_file(
            args.results, args.out, force_threshold_n=args.threshold, top_n=args.top
        )
    except _store_errors() as exc:
        msg = " ".join(str(exc).split())
        print(f"mjxbite.report: error: cannot read {args.results}: {msg}", file=sys.stderr)
        return 2
    print(
        f"wrote {args.out / 'index.html'} ({len(summary.files)} files, {summary.n_ok}/{summary.n_total} ok)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
