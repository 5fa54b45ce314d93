"""Which moving-mean window gives a soft-tissue peak that converges with the mesh (docs/metrics.md, "The
sustained peak"): the peak of the summed soft-tissue force's moving mean, per window, on the same bites
run on successively finer heads, beside what the bite's soft impulse does between them.

    python benchmarks/peak_windows.py "12 mm=ref.h5" "9 mm=cav9.h5" "7 mm=cav7.h5" [--csv out.csv]

Each argument is LABEL=RESULTS.h5 (several files may share a label: their bites are pooled), coarse to
fine. A bite counts where every label has it finished with status ok. Per successive pair of labels and
per window: the summed peak's change, the change bite by bite, the Spearman rank correlation, and the
excess, max over bites of |peak change| - |impulse change|: how much mesh dependence the peak adds to
what the bite's own impulse has.
"""

from __future__ import annotations

import argparse
import os

import numpy as np
import pandas as pd
from scipy.stats import spearmanr

from mjxbite import store
from mjxbite.metrics import moving_mean
from mjxbite.schema import PARAMETER_NAMES, Phase

#: The windows compared, s (0: the raw peak).
WINDOWS_S = (0.0, 0.05, 0.1, 0.2, 0.3, 0.5)


def _bites(path: str) -> dict[tuple[float, ...], tuple[np.ndarray, float, float]]:
    """Per finished bite: its soft-tissue force trace (padding zeroed), dt and its soft impulse."""
    frame = store.load(path)
    dt = float(store.load_attrs(path)["dt"])
    rows = np.flatnonzero((frame["status"] == "ok").to_numpy() & frame["done"].astype(bool).to_numpy())
    traces = store.load_traces(path, ["soft_force_n", "phase"], rows)
    out = {}
    for k, row in enumerate(rows):
        soft = np.where(traces["phase"][k] != int(Phase.DONE), traces["soft_force_n"][k], 0.0)
        key = tuple(float(frame.iloc[row][p]) for p in PARAMETER_NAMES)
        out[key] = (soft.astype(np.float64), dt, float(frame.iloc[row]["soft_impulse_n_s"]))
    return out


def peak_table(runs: dict[str, list[str]]) -> pd.DataFrame:
    """One row per (label, bite, window): the windowed peak and the bite's soft impulse."""
    rows = []
    for label, paths in runs.items():
        bites = {}
        for path in paths:
            bites.update(_bites(path))
        for key, (soft, dt, impulse) in bites.items():
            for window in WINDOWS_S:
                smooth = moving_mean(soft, round(window / dt)) if window else soft
                rows.append(
                    {
                        "head": label,
                        **dict(zip(PARAMETER_NAMES, key, strict=True)),
                        "window_s": window,
                        "peak_n": float(smooth.max()),
                        "soft_impulse_n_s": impulse,
                    }
                )
    return pd.DataFrame(rows)


def step_summary(table: pd.DataFrame, coarse: str, fine: str) -> pd.DataFrame:
    """Per window, coarse -> fine over the bites both have (see the module docstring)."""
    out = []
    for window, group in table.groupby("window_s"):
        wide = group.pivot_table(index=list(PARAMETER_NAMES), columns="head", values="peak_n")
        impulse = group.pivot_table(index=list(PARAMETER_NAMES), columns="head", values="soft_impulse_n_s")
        both = wide[[coarse, fine]].dropna()
        if len(both) < 2:
            continue
        change = 100 * (both[fine] / both[coarse] - 1)
        impulse_change = 100 * (impulse.loc[both.index, fine] / impulse.loc[both.index, coarse] - 1)
        out.append(
            {
                "step": f"{coarse} -> {fine}",
                "window_ms": round(1000 * window),
                "bites": len(both),
                "sum_change_pct": 100 * (both[fine].sum() / both[coarse].sum() - 1),
                "min_change_pct": change.min(),
                "max_change_pct": change.max(),
                "spearman": spearmanr(both[coarse], both[fine])[0],
                "excess_pct": float((change.abs() - impulse_change.abs()).max()),
            }
        )
    return pd.DataFrame(out)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="+", metavar="LABEL=RESULTS.h5", help="coarse to fine")
    p.add_argument("--csv", help="write the per-bite, per-window peaks here")
    args = p.parse_args(argv)
    os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")  # the files of a sweep still running
    runs: dict[str, list[str]] = {}
    for text in args.runs:
        label, sep, path = text.partition("=")
        if not sep:
            p.error(f"{text!r} is not LABEL=RESULTS.h5")
        runs.setdefault(label, []).append(path)
    table = peak_table(runs)
    if args.csv:
        table.to_csv(args.csv, index=False)
    labels = list(runs)
    for coarse, fine in zip(labels, labels[1:], strict=False):
        print(step_summary(table, coarse, fine).round(3).to_string(index=False), end="\n\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
