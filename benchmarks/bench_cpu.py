"""Thread scaling of the cpu engine, per stepping (``batch`` on mujoco.batch, ``per_step`` from Python).

    python benchmarks/bench_cpu.py --tier rigid --tier mocap --steps 1500 --repeats 3 \
        --out benchmarks/results/bench_cpu_rollout_2core.json

The window and trajectories are those of ``bench_batch.py`` (the full-factorial grid's first points, the
first ``--steps`` steps from t = 0 at ``SHORT_TIMING``; ``--steps 0``: whole bites, contact included),
one trajectory per thread, or with ``--batch N`` the same N trajectories on 1 and on all threads (a
grid's batch: the engine's set-up is shared by more bites). For each tier and stepping, 1 and all threads
run back to back, ``--repeats`` times, so a machine shared with other work loads both alike; the medians
and their ratio are printed.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time

import numpy as np
from bench_batch import _grid_plan, _scene

from mjxbite.engines.cpu import CpuEngine, CpuStepping


def run(args: argparse.Namespace) -> dict:
    cores = os.cpu_count() or 1
    results: dict = {"machine": platform.node(), "cpu_count": cores, "args": vars(args), "rows": []}
    for tier in args.tier:
        cfg, scene = _scene(args, tier, (args.iterations, 1e-8))
        full = _grid_plan(cfg, scene, args.dt, max(cores, args.batch))
        for stepping in args.stepping:
            rates: dict[int, list[float]] = {1: [], cores: []}
            for _ in range(args.repeats):
                for threads in rates:
                    count = args.batch or threads
                    plan = full.select(np.arange(count), args.steps or None)
                    res = CpuEngine(workers=threads, stepping=stepping).run(scene, plan)
                    assert (res.status == 1).all(), res.messages
                    rates[threads].append(count * plan.nstep / res.run_s)
            contact = float((res.traces["contact_count"] > 0).mean())
            median = {threads: statistics.median(r) for threads, r in rates.items()}
            row = {
                "tier": tier,
                "stepping": str(stepping),
                "steps": plan.nstep,
                "trajectories": args.batch or "one per thread",
                "contact_step_share": contact,
                "world_steps_per_s": {str(k): v for k, v in rates.items()},
                "median_world_steps_per_s": {str(k): v for k, v in median.items()},
                "scaling": median[cores] / median[1],
            }
            results["rows"].append(row)
            print(
                f"{tier:6s} {stepping:9s} {plan.nstep} steps ({contact:.0%} in contact): 1 thread "
                f"{median[1]:9,.0f}, {cores} threads {median[cores]:9,.0f} world-steps/s, "
                f"{row['scaling']:.2f}x  (runs: {rates})",
                flush=True,
            )
    return results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--config", default="sweeps/default.toml")
    parser.add_argument("--tier", action="append", choices=["mocap", "rigid", "arm"])
    parser.add_argument("--steps", type=int, default=1500, help="steps from t = 0 (0: whole bites)")
    parser.add_argument("--dt", type=float, default=1e-3)
    parser.add_argument("--iterations", type=int, default=50)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--batch", type=int, default=0, help="trajectories per run (0: one per thread)")
    parser.add_argument("--stepping", action="append", choices=[str(s) for s in CpuStepping])
    parser.add_argument("--out", default="bench_cpu.json")
    args = parser.parse_args(argv)
    args.tier = args.tier or ["rigid", "mocap"]
    args.stepping = [CpuStepping(s) for s in args.stepping or CpuStepping]
    t0 = time.perf_counter()
    results = run(args)
    results["wall_s"] = time.perf_counter() - t0
    results["load_average"] = os.getloadavg()
    results["python"] = sys.version.split()[0]
    with open(args.out, "w") as fh:
        json.dump(results, fh, indent=2)
    print(f"wrote {args.out} ({results['wall_s']:.0f} s, load average {results['load_average']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
