"""Run-to-run spread of two runs of one sweep (e.g. the full grid twice on one GPU), per metric.

    python benchmarks/run_to_run.py first.h5 second.h5 [--json spread.json]

Prints, per metric, the relative per-trajectory difference |a - b| / mean(a, b): its median, 95th
percentile and maximum, and how many of the best bites tie within the 95th percentile
(``mjxbite.ranking``). The 95th percentiles are what ``mjxbite.ranking.MEASURED_SPREAD`` records.
"""

from __future__ import annotations

import argparse
import json

from mjxbite import store
from mjxbite.ranking import run_to_run_spread, tied_best
from mjxbite.schema import METRIC_NAMES

#: Metrics that are counts, flags or steps, not forces: their spread says nothing about ranking.
_NOT_RANKED = {"contact_onset_step", "bite_detected", "max_contact_count"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("first")
    parser.add_argument("second")
    parser.add_argument("--json", help="write the spreads here")
    args = parser.parse_args()
    first, second = store.load(args.first), store.load(args.second)
    metrics = [m for m in METRIC_NAMES if m in first.columns and m in second.columns and m not in _NOT_RANKED]
    spreads = run_to_run_spread(first, second, metrics)
    ok = first["status"] == "ok"
    print(f"{'metric':28s} {'median':>8s} {'p95':>8s} {'max':>8s} {'tied best':>10s}")
    for metric, s in spreads.items():
        tie = tied_best(first, metric, s["quantile"], ok)
        s["tied_best"] = len(tie.tied) if tie else 0
        s["fit_for_ranking"] = bool(tie.fit_for_ranking) if tie else False
        print(f"{metric:28s} {s['median']:8.2%} {s['quantile']:8.2%} {s['max']:8.2%} {s['tied_best']:10d}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(spreads, fh, indent=1)


if __name__ == "__main__":
    main()
