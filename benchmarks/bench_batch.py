"""Batched throughput: world-steps/s per engine, tier and batch size, next to C MuJoCo on the same machine.

    python benchmarks/bench_batch.py --tier mocap --engines cpu,warp --batch-sizes 1,64,600,2048 \
        --steps 1500 --out bench.json

Every engine runs the same trajectories (the paper's full-factorial grid, cycled to the batch size),
the first ``--steps`` steps of each (from t = 0, so the head settles, the spoon approaches and enters,
and the jaw starts to close). C MuJoCo runs with one thread and with every core on a small batch; the
ratios printed are measured in the same run, at the same solver iteration cap. Accuracy: the paper's
peak and total of f_t, and the summed-force peak and impulse, of the first ``--reference`` trajectories
against C MuJoCo float64 at ``--reference-solver`` on the same window, so ``--solver 50:1e-8,25:1e-8``
prints the speed each solver budget (iterations:tolerance) buys and the accuracy it costs. Kernel compile time is
reported apart from run time. Results also go to ``--out`` as JSON.

``--whole`` runs the trajectories whole instead of a window (their lengths differ: the batch is padded to
the longest), and ``--warp-worlds 0,300`` times MuJoCo Warp with one world per trajectory (0) and with
fewer worlds that retire and refill (``docs/performance.md``); world-steps/s counts the planned steps of
the trajectories (no padding), so the two compare by wall time.
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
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


#: What users read, compared against the C MuJoCo float64 reference: the paper's per-contact mean f_t
#: (peak and total) and the summed normal force, which does not depend on how many contact points an
#: engine makes for the same touch (docs/equivalence.md).
ACCURACY_METRICS = {
    "peak": "peak_force_n",
    "total": "total_force_n",
    "peak_summed": "peak_summed_force_n",
    "impulse_summed": "summed_impulse_n_s",
}


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    """Largest relative error over the checked trajectories (against a floor of 1 mN for no contact)."""
    scale = np.maximum(np.abs(b), 1e-3)
    return float(np.max(np.abs(a - b) / scale))


def _solver_settings(text: str) -> list[tuple[int, float]]:
    """``"50:1e-8,20:1e-6"`` -> [(50, 1e-8), (20, 1e-6)]: solver iteration cap and tolerance pairs."""
    pairs = []
    for item in text.split(","):
        iterations, _, tolerance = item.partition(":")
        pairs.append((int(iterations), float(tolerance or 1e-8)))
    return pairs


def _scene(args: argparse.Namespace, tier: str, solver: tuple[int, float]):
    overrides = {
        **FAST_TIMING,
        "scene.tier": tier,
        "scene.timestep_s": args.dt,
        "scene.iterations": solver[0],
        "scene.tolerance": solver[1],
    }
    cfg = with_overrides(load_config(args.config), overrides)
    return cfg, scene_from_config(cfg)


def _grid_plan(cfg, scene, dt: float, count: int | None = None) -> TrajectoryBatch:
    """The full-factorial grid's first ``count`` points (None: all), planned at ``cfg``'s timing on
    ``scene``: the trajectories every benchmark here runs."""
    points = load_config("sweeps/full_factorial.toml").points()[:count]
    return plan_batch(points, cfg.timing.to_timing(), dt, max_insertion_depth_mm=scene.max_insertion_depth_mm)


def _row(tier, engine, batch, plan, res, **extra) -> dict:
    ws = float(plan.length.sum()) / res.run_s  # planned steps: DONE padding does not count
    return {
        "tier": tier,
        "engine": engine,
        "batch": batch,
        "steps": plan.nstep,
        "compile_s": res.compile_s,
        "run_s": res.run_s,
        "world_steps_per_s": ws,
        "trajectories_per_s": batch / res.run_s,
        "device": res.device,
        **extra,
    }


def run(args: argparse.Namespace) -> dict:
    results: dict = {
        "machine": platform.node(),
        "cpu_count": os.cpu_count(),
        "python": sys.version.split()[0],
        "args": vars(args),
        "rows": [],
    }
    cores = os.cpu_count() or 1
    for tier in args.tier:
        # The reference: C MuJoCo float64 at the reference solver budget, whatever the setting under test.
        cfg, ref_scene = _scene(args, tier, args.reference_solver)
        full = _grid_plan(cfg, ref_scene, args.dt)
        window = None if args.whole else args.steps
        ref_plan = full.select(np.arange(args.reference), window)
        ref_metrics = _metrics(make_engine("cpu", workers=0).run(ref_scene, ref_plan), ref_plan, ref_scene)
        for solver in args.solver:
            _, scene = _scene(args, tier, solver)
            setting = f"{solver[0]}:{solver[1]:g}"
            baseline = {}
            for threads in sorted({1, cores}):
                # One trajectory per thread: C MuJoCo's rate per thread does not depend on the batch.
                cpu_batch = args.cpu_batch or threads
                plan = full.select(np.arange(cpu_batch) % full.batch_size, window)
                res = make_engine("cpu", workers=threads).run(scene, plan)
                row = _row(
                    tier, f"cpu x{threads}", cpu_batch, plan, res, iterations=solver[0], tolerance=solver[1]
                )
                row["status_ok"] = int(np.sum(res.status == 1))
                # A trajectory that stops at a MuJoCo warning (e.g. the discrete integrator's M+K solve
                # running out of iterations) steps less: its rate is no baseline.
                valid = row["status_ok"] == cpu_batch
                baseline[threads] = row["world_steps_per_s"] if valid else float("nan")
                results["rows"].append(row)
                note = "" if valid else f"  (NOT A BASELINE: {res.messages[int(np.argmin(res.status == 1))]})"
                print(
                    f"{tier:6s} {setting:>8s} cpu x{threads:<3d} batch {cpu_batch:5d}: "
                    f"{row['world_steps_per_s']:12,.0f} world-steps/s{note}",
                    flush=True,
                )
            for engine_name in args.engines:
                if engine_name == "cpu":
                    continue
                why = make_engine(engine_name).unsupported(scene)
                if why:
                    print(f"{tier:6s} {engine_name}: skipped ({why})")
                    continue
                for batch, worlds in itertools.product(
                    args.batch_sizes, args.warp_worlds if engine_name == "warp" else [0]
                ):
                    engine = make_engine(engine_name, **({"worlds": worlds} if engine_name == "warp" else {}))
                    plan = full.select(np.arange(batch) % full.batch_size, window)
                    res = engine.run(scene, plan)
                    if res.run_s == 0.0:  # the engine refused the model (e.g. C MuJoCo warns at t = 0)
                        print(f"{tier:6s} {setting:>8s} {engine_name}: not run ({res.messages[0]})")
                        break
                    met = _metrics(res, plan, scene)
                    k = min(args.reference, batch)
                    errors = {
                        f"{label}_rel_err": _rel(met[name][:k], ref_metrics[name][:k])
                        for label, name in ACCURACY_METRICS.items()
                    }
                    row = _row(
                        tier,
                        engine_name,
                        batch,
                        plan,
                        res,
                        iterations=solver[0],
                        tolerance=solver[1],
                        worlds=engine.world_count(batch) if engine_name == "warp" else batch,
                        **errors,
                    )
                    row["vs_cpu_1_thread"] = row["world_steps_per_s"] / baseline[1]
                    row["vs_cpu_all_cores"] = row["world_steps_per_s"] / baseline[cores]
                    row["status_ok"] = int(np.sum(res.status == 1))
                    results["rows"].append(row)
                    print(
                        f"{tier:6s} {setting:>8s} {engine_name:5s} batch {batch:5d} in {row['worlds']:5d} worlds: "
                        f"{row['world_steps_per_s']:12,.0f} world-steps/s "
                        f"({row['vs_cpu_all_cores']:.1f}x all-core C, {row['vs_cpu_1_thread']:.0f}x 1 thread), "
                        f"compile {res.compile_s:.1f} s, run {res.run_s:.1f} s, err peak/total "
                        f"{errors['peak_rel_err']:.3f}/{errors['total_rel_err']:.3f}, summed "
                        f"{errors['peak_summed_rel_err']:.3f}/{errors['impulse_summed_rel_err']:.3f}, "
                        f"ok {row['status_ok']}/{batch}",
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
    parser.add_argument(
        "--solver",
        default="50:1e-8",
        type=_solver_settings,
        help="solver ITERATIONS:TOLERANCE settings to time, comma-separated; accuracy is always "
        "measured against --reference-solver",
    )
    parser.add_argument("--reference-solver", default="50:1e-8", type=lambda s: _solver_settings(s)[0])
    parser.add_argument(
        "--reference", type=int, default=4, help="trajectories checked against C MuJoCo float64"
    )
    parser.add_argument(
        "--cpu-batch", type=int, default=0, help="batch for the C MuJoCo baseline (0: 2 x cores)"
    )
    parser.add_argument("--whole", action="store_true", help="whole trajectories, not --steps of each")
    parser.add_argument(
        "--warp-worlds",
        default="0",
        type=lambda s: [int(x) for x in s.split(",")],
        help="MuJoCo Warp world counts to time, comma-separated (0: one world per trajectory)",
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
