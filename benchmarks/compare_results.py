"""Compare the metrics of two sweeps over the trajectories they share (e.g. a GPU sweep against a C
MuJoCo re-run of a few of its bites): per-bite values, relative differences and rank agreement.

    python -m mjxbite.sweep my_subset.toml --engine cpu --out cpu.h5
    python benchmarks/compare_results.py cpu.h5 benchmarks/results/full_factorial_warp_h100.csv

Either file may be a results file (HDF5) or the CSV table that ``store_layout.py --csv`` writes. The
first is the reference: differences are (second - first) / first.
"""

from __future__ import annotations

import argparse

import pandas as pd

from mjxbite import store
from mjxbite.schema import PARAMETER_NAMES

#: What is compared; onset in steps, the rest relative.
COMPARED = (
    "peak_force_n",
    "total_force_n",
    "soft_impulse_n_s",
    "soft_sustained_peak_force_n",
    "soft_robust_peak_force_n",
    "soft_peak_force_n",
    "bone_impulse_n_s",
    "peak_vertex_load_n",
    "contact_onset_step",
    "lip_force_share",
)


def _table(path: str) -> pd.DataFrame:
    return pd.read_csv(path) if path.endswith(".csv") else store.load(path)


def compare(
    reference: pd.DataFrame, other: pd.DataFrame
) -> tuple[pd.DataFrame, dict[str, float], dict[str, float]]:
    """Per-bite 'ref / other (diff)' cells, the Spearman rank correlation of each metric and its largest
    relative difference (metrics one of the files lacks are left out)."""
    keys = list(PARAMETER_NAMES)
    both = reference.merge(other, on=keys, suffixes=("_ref", "_other"))
    if both.empty:
        raise SystemExit("error: the two files share no trajectory (no equal alpha, d, beta, e)")
    cells = both[keys].astype(int).copy()
    ranks, worst = {}, {}
    for name in (n for n in COMPARED if n in reference.columns and n in other.columns):
        a, b = both[f"{name}_ref"], both[f"{name}_other"]
        if name == "contact_onset_step":
            diff = (b - a).map(lambda x: f"{x:+.0f}")
            worst[name] = float((b - a).abs().max())
        else:
            rel = (b - a) / a
            diff = (100 * rel).map(lambda x: f"{x:+.1f}%")
            worst[name] = float(rel.abs().max())
        cells[name] = a.map("{:.4g}".format) + " / " + b.map("{:.4g}".format) + " (" + diff + ")"
        ranks[name] = float(both[[f"{name}_ref", f"{name}_other"]].corr(method="spearman").iloc[0, 1])
    return cells, ranks, worst


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("reference")
    parser.add_argument("other")
    args = parser.parse_args(argv)
    cells, ranks, worst = compare(_table(args.reference), _table(args.other))
    print(cells.to_string(index=False))
    print("\nSpearman rank correlation: " + ", ".join(f"{k} {v:.2f}" for k, v in ranks.items()))
    print("largest difference: " + ", ".join(f"{k} {v:.3g}" for k, v in worst.items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
