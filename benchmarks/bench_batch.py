"""Batched throughput: world-steps/s per engine, tier and batch size, next to C MuJoCo on the same machine.

    python benchmarks/bench_batch.py --tier mocap --engines cpu,warp --batch-sizes 1,64,600,2048 \
        --steps 1500 --out bench.json

Every engine runs the same trajectories (the paper's full-factorial grid, cycled to the batch size),
the first ``--steps`` steps of each (from t = 0, so the head settles, the spoon approaches and enters,
and the jaw starts to close). C MuJoCo runs with one thread and with every core on a small batch; the
ratios printed are measured in the same run. Accuracy: peak and total force of the first
``--reference`` trajectories against C MuJoCo float64 on the same window. Kernel compile time is
reported apart from run time. Results also go to ``--out`` as JSON.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import sys
import time

import numpy as np

from mjxbite.config import load_config, with_overrides
from mjxbite.engines.select import make_engine
from mjxbite.metrics import trajectory_metrics
from mjxbite.scene import scene_from_config
from mjxbite.trajectory import SHORT_TIMING, TrajectoryBatch, plan_batch

#: Short timing so that contact happens inside a short benchmark window.
FAST_TIMING = {f"timing.{name}": value for name, value in dataclasses.asdict(SHORT_TIMING).items()}


def _metrics(result, plan: TrajectoryBatch, scene) -> dict[str, np.ndarray]:
    tol = np.radians(plan.timing.bite_jaw_tolerance_deg)
    return trajectory_metrics(result.traces, plan.dt, plan.bite_check_step, tol)


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    scale = np.maximum(np.abs(b), 1e-9)
    return float(np.max(np.abs(a - b) / scale))


def run(args: argparse.Namespace) -> dict:
    results: dict = {
        "machine": platform.node(),
        "cpu_count": os.cpu_count(),
        "python": sys.version.split()[0],
        "args": vars(args),
        "rows": [],
    }
    for tier in args.tier:
        overrides = {
            **FAST_TIMING,
            "scene.tier": tier,
            "scene.timestep_s": args.dt,
            "scene.iterations": args.iterations,
        }
        if tier == "rigid":
            overrides["scene.integrator"] = "implicitfast"
        cfg = with_overrides(load_config(args.config), overrides)
        scene = scene_from_config(cfg)
        points = load_config("sweeps/full_factorial.toml").points()
        full = plan_batch(
            points, cfg.timing.to_timing(), args.dt, max_insertion_depth_mm=scene.head_info["cavity_depth_mm"]
        )
        ref_rows = np.arange(args.reference)
        ref_plan = full.select(ref_rows, args.steps)
        reference = make_engine("cpu", workers=0).run(scene, ref_plan)
        ref_metrics = _metrics(reference, ref_plan, scene)

        cores = os.cpu_count() or 1
        baseline = {}
        for threads in sorted({1, cores}):
            # One trajectory per thread: C MuJoCo's rate per thread does not depend on the batch.
            cpu_batch = args.cpu_batch or threads
            plan = full.select(np.arange(cpu_batch) % len(points), args.steps)
            res = make_engine("cpu", workers=threads).run(scene, plan)
            ws = cpu_batch * plan.nstep / res.run_s
            baseline[threads] = ws
            results["rows"].append(
                {
                    "tier": tier,
                    "engine": f"cpu x{threads}",
                    "batch": cpu_batch,
                    "steps": plan.nstep,
                    "compile_s": 0.0,
                    "run_s": res.run_s,
                    "world_steps_per_s": ws,
                    "trajectories_per_s": cpu_batch / res.run_s,
                    "device": res.device,
                }
            )
            print(f"{tier:6s} cpu x{threads:<3d} batch {cpu_batch:5d}: {ws:12,.0f} world-steps/s", flush=True)
        for engine_name in args.engines:
            if engine_name == "cpu":
                continue
            for batch in args.batch_sizes:
                rows = np.arange(batch) % len(points)
                plan = full.select(rows, args.steps)
                engine = make_engine(engine_name)
                why = engine.unsupported(scene)
                if why:
                    print(f"{tier:6s} {engine_name}: skipped ({why})")
                    break
                res = engine.run(scene, plan)
                ws = batch * plan.nstep / res.run_s
                met = _metrics(res, plan, scene)
                k = min(args.reference, batch)
                row = {
                    "tier": tier,
                    "engine": engine_name,
                    "batch": batch,
                    "steps": plan.nstep,
                    "compile_s": res.compile_s,
                    "run_s": res.run_s,
                    "world_steps_per_s": ws,
                    "trajectories_per_s": batch / res.run_s,
                    "device": res.device,
                    "vs_cpu_1_thread": ws / baseline[1],
                    "vs_cpu_all_cores": ws / baseline[cores],
                    "peak_rel_err": _rel(met["peak_force_n"][:k], ref_metrics["peak_force_n"][:k]),
                    "total_rel_err": _rel(met["total_force_n"][:k], ref_metrics["total_force_n"][:k]),
                    "status_ok": int(np.sum(res.status == 1)),
                }
                results["rows"].append(row)
                print(
                    f"{tier:6s} {engine_name:5s} batch {batch:5d}: {ws:12,.0f} world-steps/s "
                    f"({row['vs_cpu_all_cores']:.1f}x all-core C, {row['vs_cpu_1_thread']:.0f}x 1 thread), "
                    f"compile {res.compile_s:.1f} s, run {res.run_s:.1f} s, peak err {row['peak_rel_err']:.3f}, "
                    f"total err {row['total_rel_err']:.3f}, ok {row['status_ok']}/{batch}",
                    flush=True,
                )
    return results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--config", default="sweeps/default.toml")
    parser.add_argument("--tier", action="append", choices=["mocap", "rigid", "arm"])
    parser.add_argument("--engines", default="cpu,warp,mjx", type=lambda s: s.split(","))
    parser.add_argument(
        "--batch-sizes",
        default="1,16,64,256,600,1024,2048,4096",
        type=lambda s: [int(x) for x in s.split(",")],
    )
    parser.add_argument("--steps", type=int, default=1500)
    parser.add_argument("--dt", type=float, default=1e-3)
    parser.add_argument("--iterations", type=int, default=50)
    parser.add_argument(
        "--reference", type=int, default=4, help="trajectories checked against C MuJoCo float64"
    )
    parser.add_argument(
        "--cpu-batch", type=int, default=0, help="batch for the C MuJoCo baseline (0: 2 x cores)"
    )
    parser.add_argument("--out", default="bench.json")
    args = parser.parse_args(argv)
    args.tier = args.tier or ["mocap"]
    t0 = time.perf_counter()
    results = run(args)
    results["wall_s"] = time.perf_counter() - t0
    with open(args.out, "w") as fh:
        json.dump(results, fh, indent=2)
    print(f"wrote {args.out} ({results['wall_s']:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
