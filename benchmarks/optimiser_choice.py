"""Which ask-and-tell library drives mjxbite.optimize: a small measurement on the measured 600-point grid.

The landscape is the full-factorial grid measured on MuJoCo Warp (``results/full_factorial_warp_h100.csv``,
the 342-vertex head; its summed impulse, the only impulse that format-1 file has), interpolated
linearly between the grid points, so every library meets the same deterministic 4-D landscape in the
grid's box. Each library proposes generations of 8 bites (one engine batch each in the real run), 150
evaluations in all, 5 seeds; reported: the median best value after 150 evaluations against the grid's
best, the median evaluations until a bite is within the run-to-run spread of the grid's best (0.5 %,
the summed impulse's p95 in ``results/run_to_run_warp_h100.txt``), and the library's own time per
evaluation. nevergrad's NGOpt is left out: with numpy 2 its meta-model raises a TypeError in a worker
thread (nevergrad 1.0.12) and the process then hangs. The simulator is not run: this chooses the library, ``docs/optimisation.md`` reports it.
``--landscape cpu`` uses the grid measured on C MuJoCo at the quick timing instead
(``results/full_factorial_quick_cpu_2core.csv``, the default head): the soft-tissue impulse, a bite with
bone contact told ``1e6 + its bone impulse`` as ``mjxbite.optimize`` tells it, the spread 0 (a
deterministic engine), 20 seeds; it compares the two ``optimize.boundary`` handlings of mjxbite's own
``CmaesSampler`` with the libraries.

    python benchmarks/optimiser_choice.py [--landscape cpu]  # ~1 min on 2 cores
"""

from __future__ import annotations

import argparse
import time
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.interpolate import RegularGridInterpolator

from mjxbite.optimize.run import INFEASIBLE_VALUE
from mjxbite.optimize.samplers import CmaesSampler
from mjxbite.schema import PARAMETER_NAMES

HERE = Path(__file__).parent
BUDGET, BATCH = 150, 8
#: name -> (the grid's CSV, the objective, the constraint metric or None, the run-to-run spread, seeds)
LANDSCAPES: dict[str, tuple[str, str, str | None, float, int]] = {
    "warp": ("full_factorial_warp_h100.csv", "summed_impulse_n_s", None, 0.005, 5),
    "cpu": ("full_factorial_quick_cpu_2core.csv", "soft_impulse_n_s", "bone_impulse_n_s", 0.0, 20),
}


def landscape(name: str) -> tuple[Callable[[np.ndarray], np.ndarray], np.ndarray, float]:
    """(f of (n, 4) points in the unit box, the box's bounds (4, 2), the grid's best feasible value)."""
    csv, metric, constraint, _spread, _seeds = LANDSCAPES[name]
    frame = pd.read_csv(HERE / "results" / csv).sort_values(list(PARAMETER_NAMES))
    axes = [np.unique(frame[name].to_numpy()) for name in PARAMETER_NAMES]
    shape = [len(a) for a in axes]
    objective = RegularGridInterpolator(axes, frame[metric].to_numpy().reshape(shape))
    excess = (
        RegularGridInterpolator(axes, frame[constraint].to_numpy().reshape(shape)) if constraint else None
    )
    bounds = np.array([[a[0], a[-1]] for a in axes])
    feasible = frame if constraint is None else frame[frame[constraint] <= 0]

    def f(unit: np.ndarray) -> np.ndarray:
        x = bounds[:, 0] + np.clip(unit, 0, 1) * (bounds[:, 1] - bounds[:, 0])
        if excess is None:
            return objective(x)
        over = excess(x)
        return np.where(over > 0, INFEASIBLE_VALUE + over, objective(x))

    return f, bounds, float(feasible[metric].min())


def _run_sampler(f: Callable, seed: int, boundary: str) -> np.ndarray:
    sampler = CmaesSampler(4, seed=seed, population=BATCH, boundary=boundary)
    out: list[float] = []
    while len(out) < BUDGET:
        x = sampler.ask()
        ys = f(x)
        sampler.tell(x, ys)
        out.extend(ys)
    return np.array(out[:BUDGET])


def run_mjxbite_project(f: Callable, seed: int) -> np.ndarray:
    return _run_sampler(f, seed, "project")


def run_cmaes(f: Callable, seed: int) -> np.ndarray:
    """``cmaes.CMA`` with its own bounds: mjxbite's ``CmaesSampler`` resampling is exactly that."""
    return _run_sampler(f, seed, "resample")


def _run_optuna(f: Callable, sampler: object) -> np.ndarray:
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(sampler=sampler)
    dists = {f"x{i}": optuna.distributions.FloatDistribution(0.0, 1.0) for i in range(4)}
    out: list[float] = []
    while len(out) < BUDGET:
        trials = [study.ask(dists) for _ in range(BATCH)]
        ys = f(np.array([[t.params[f"x{i}"] for i in range(4)] for t in trials]))
        for t, y in zip(trials, ys, strict=True):
            study.tell(t, float(y))
        out.extend(ys)
    return np.array(out[:BUDGET])


def run_optuna_cma(f: Callable, seed: int) -> np.ndarray:
    import optuna

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return _run_optuna(
            f,
            optuna.samplers.CmaEsSampler(
                seed=seed, popsize=BATCH, n_startup_trials=0, warn_independent_sampling=False
            ),
        )


def run_optuna_tpe(f: Callable, seed: int) -> np.ndarray:
    import optuna

    return _run_optuna(f, optuna.samplers.TPESampler(seed=seed, n_startup_trials=BATCH))


def _run_nevergrad(f: Callable, seed: int, name: str) -> np.ndarray:
    import nevergrad as ng

    param = ng.p.Array(init=np.full(4, 0.5)).set_bounds(0.0, 1.0)
    param.random_state.seed(seed)
    opt = ng.optimizers.registry[name](parametrization=param, budget=BUDGET, num_workers=BATCH)
    out: list[float] = []
    while len(out) < BUDGET:
        cands = [opt.ask() for _ in range(BATCH)]
        ys = f(np.array([c.value for c in cands]))
        for c, y in zip(cands, ys, strict=True):
            opt.tell(c, float(y))
        out.extend(ys)
    return np.array(out[:BUDGET])


def run_nevergrad_cma(f: Callable, seed: int) -> np.ndarray:
    return _run_nevergrad(f, seed, "CMA")


def run_random(f: Callable, seed: int) -> np.ndarray:
    return f(np.random.default_rng(seed).random((BUDGET, 4)))


LIBRARIES: dict[str, Callable[[Callable, int], np.ndarray]] = {
    "mjxbite CmaesSampler, boundary project": run_mjxbite_project,
    "cmaes.CMA (mjxbite CmaesSampler, boundary resample)": run_cmaes,
    "optuna CmaEsSampler": run_optuna_cma,
    "optuna TPESampler": run_optuna_tpe,
    "nevergrad CMA": run_nevergrad_cma,
    "random (numpy)": run_random,
}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--landscape", choices=LANDSCAPES, default="warp")
    name = p.parse_args().landscape
    f, _bounds, best = landscape(name)
    _csv, metric, _constraint, spread, seeds = LANDSCAPES[name]
    print(
        f"grid best {metric} = {best:.4g}; within spread: <= {best * (1 + spread):.4g}; 1 %: {best * 1.01:.4g}"
    )
    print(
        f"| library | best after 150 (median of {seeds}) | vs grid best | evaluations to the spread (median) "
        "| seeds within 1 % | ms / evaluation |"
    )
    print("|---|---|---|---|---|---|")
    for label, fn in LIBRARIES.items():
        finals, reach, within, times = [], [], 0, []
        for seed in range(seeds):
            t0 = time.perf_counter()
            ys = fn(f, seed)
            times.append((time.perf_counter() - t0) / BUDGET * 1e3)
            so_far = np.minimum.accumulate(ys)
            finals.append(so_far[-1])
            hit = np.flatnonzero(so_far <= best * (1 + spread))
            reach.append(hit[0] + 1 if len(hit) else np.inf)
            within += bool(so_far[-1] <= best * 1.01)
        med = float(np.median(finals))
        r = float(np.median(reach))
        print(
            f"| {label} | {med:.4g} | {100 * (med / best - 1):+.2f} % | "
            f"{'not in 150' if not np.isfinite(r) else f'{r:.0f}'} | {within}/{seeds} | {np.median(times):.2f} |"
        )


if __name__ == "__main__":
    main()
