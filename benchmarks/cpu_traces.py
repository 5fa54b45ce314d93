"""The cpu engine's traces and maps on ``bench_cpu.py``'s trajectories, to hold a change of the engine to
the engine before it bit for bit (the same inputs, two checkouts):

    PYTHONPATH=OLD_CHECKOUT python benchmarks/cpu_traces.py --out before.npz
    PYTHONPATH=NEW_CHECKOUT python benchmarks/cpu_traces.py --out after.npz
    python benchmarks/cpu_traces.py --compare before.npz after.npz

The trajectories are the full-factorial grid's first points at ``SHORT_TIMING``: 4 whole rigid bites and
2 soft bites over their first 1500 steps (``--soft-steps``), on 2 threads. ``--compare`` prints every
array that differs (with its largest relative difference) and exits 1 if any does.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
from bench_batch import _grid_plan, _scene

from mjxbite.engines.cpu import CpuEngine


def dump(args: argparse.Namespace) -> None:
    arrays: dict[str, np.ndarray] = {}
    for tier, count, steps in (("rigid", 4, None), ("mocap", 2, args.soft_steps)):
        cfg, scene = _scene(args, tier, (args.iterations, 1e-8))
        plan = _grid_plan(cfg, scene, args.dt, count).select(np.arange(count), steps)
        result = CpuEngine(workers=2).run(scene, plan)
        arrays[f"{tier}/status"] = result.status
        arrays.update({f"{tier}/{name}": values for name, values in result.traces.items()})
        arrays.update({f"{tier}/maps/{name}": values for name, values in result.maps.items()})
        print(
            f"{tier}: {plan.nstep} steps, status {result.status.tolist()}, {result.run_s:.2f} s", flush=True
        )
    np.savez(args.out, **arrays)
    print(f"wrote {args.out} ({len(arrays)} arrays)")


def compare(first: str, second: str) -> int:
    a, b = np.load(first), np.load(second)
    differ = sorted(set(a.files) ^ set(b.files))
    for name in sorted(set(a.files) & set(b.files)):
        if not np.array_equal(a[name], b[name], equal_nan=True):
            rel = np.nanmax(np.abs(a[name] - b[name]) / np.maximum(np.abs(a[name]), 1e-30))
            print(f"{name}: differs, largest relative difference {rel:.3g}")
            differ.append(name)
    print(f"{len(a.files)} arrays compared, {len(differ)} differ")
    return 1 if differ else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--config", default="sweeps/default.toml")
    parser.add_argument("--dt", type=float, default=1e-3)
    parser.add_argument("--iterations", type=int, default=50)
    parser.add_argument("--soft-steps", type=int, default=1500)
    parser.add_argument("--out", default="cpu_traces.npz")
    parser.add_argument("--compare", nargs=2, metavar=("FIRST", "SECOND"))
    args = parser.parse_args(argv)
    if args.compare:
        return compare(*args.compare)
    dump(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
