"""Issue 18 items 3 and 4: the optimiser against the 600-point grid, median over 5 seeds, and the
robustness of the population's bite on held-out heads.

    python -m mjxbite.sweep sweeps/full_factorial.toml --engine warp --out results/full_factorial.h5
    python benchmarks/optimise_vs_grid.py grid --engine warp --grid results/full_factorial.h5
    python benchmarks/optimise_vs_grid.py robustness --engine warp

``grid``: runs sweeps/optimise_default.toml with optimize.seed 0..4 (``--seeds``) into
``--out-dir``/optimise_default_s<k>.h5 (``--resume`` continues a seed's file) on the grid's engine, and
prints per seed the evaluations it took to reach the grid's best soft-tissue impulse without bone contact
within the engine's run-to-run spread (``ranking.spread_for``: 0 on C MuJoCo, 0.51 % on MuJoCo Warp) and
within each of ``--tolerances``, its best after all evaluations, and the medians; ``--plot`` draws best so
far against evaluations.
``--set KEY=VALUE`` changes the optimiser's sweep keys as the grid's sweep was changed (the grid file must
have been run with the same [head], [scene] and [timing], or the comparison stops with the key that
differs): e.g. the quick timing at dt 2 ms on C MuJoCo, docs/optimisation.md. ``robustness``: optimises
over the population of sweeps/optimise_population.toml with its last two drawn heads held out
(``population.hold_out = 2``; ``--train-heads K``: K drawn heads to train on besides the base head, the
population drawn as K + 2 heads) and over the default head alone, then simulates both best bites on every
head and prints the table (soft-tissue impulse and bone impulse per head; worst and mean on the held-out
heads); ``--plot`` draws it.
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from mjxbite import store
from mjxbite.config import (
    BOUNDARY_HANDLINGS,
    OptimisationConfig,
    load_optimisation_config,
    parse_stored_config,
)
from mjxbite.optimize import run_optimisation
from mjxbite.optimize.run import _simulate_generation, head_scene
from mjxbite.population import split_population
from mjxbite.presets import apply_sets
from mjxbite.ranking import spread_for
from mjxbite.schema import PARAMETER_NAMES

ROOT = Path(__file__).resolve().parents[1]
OBJECTIVE = "soft_impulse_n_s"
HELD_OUT = 2  # robustness: the population's last drawn heads, never optimised over


def _optimiser_config(name: str, sets: Sequence[str], boundary: str | None = None) -> OptimisationConfig:
    base = load_optimisation_config(ROOT / "sweeps" / f"{name}.toml")
    optimize = dataclasses.replace(base.optimize, boundary=boundary or base.optimize.boundary)
    return dataclasses.replace(base, sweep=apply_sets(base.sweep, sets), optimize=optimize)


def _check_grid(path: Path, cfg: OptimisationConfig, engine: str) -> None:
    """Stop unless the grid file ran the optimiser's [head], [scene] and [timing] on its engine."""
    attrs = store.load_attrs(path)
    stored = parse_stored_config(attrs["config_text"])
    for section in ("head", "scene", "timing"):
        ran = dataclasses.asdict(getattr(stored, section))
        for key, value in dataclasses.asdict(getattr(cfg.sweep, section)).items():
            if ran[key] != value:
                raise SystemExit(
                    f"error: {path} ran {section}.{key} = {ran[key]!r}, the optimiser {value!r}: pass "
                    f"--set {section}.{key}=... as the grid's sweep had it"
                )
    grid_engine = str(attrs["engine"]).split(":")[0]
    if grid_engine != engine:
        raise SystemExit(f"error: {path} ran on engine {grid_engine}: pass --engine {grid_engine}")


def _grid_best(path: Path) -> tuple[float, str]:
    """The grid's lowest soft impulse without bone contact, and its bite."""
    frame = store.load(path)
    if not frame["done"].all():
        raise SystemExit(f"error: {path} is not finished ({int(frame['done'].sum())}/{len(frame)} done)")
    ok = frame[(frame["status"] == "ok") & (frame["bone_impulse_n_s"] <= 0)]
    row = ok.loc[ok[OBJECTIVE].idxmin()]
    return float(row[OBJECTIVE]), "/".join(f"{row[name]:g}" for name in PARAMETER_NAMES)


def _first_within(curve: np.ndarray, limit: float) -> float:
    """The 1-based evaluation at which the best so far first reaches ``limit`` (inf: never)."""
    hit = np.flatnonzero(curve <= limit)
    return int(hit[0]) + 1 if len(hit) else np.inf


def _plot(curves: dict[int, np.ndarray], best: float, spread: float, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for seed, curve in curves.items():
        ax.step(np.arange(1, len(curve) + 1), curve, where="post", label=f"seed {seed}")
    ax.axhline(best, color="k", ls="--", lw=1, label="the 600-point grid's best (no bone contact)")
    if spread > 0:
        ax.axhspan(best, best * (1 + spread), color="k", alpha=0.1, label="within the run-to-run spread")
    ax.set_xlabel("evaluations")
    ax.set_ylabel("best so far: soft impulse (N s)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def grid(
    engine: str,
    grid_file: Path,
    seeds: Sequence[int],
    sets: Sequence[str],
    out_dir: Path,
    plot: Path | None,
    resume: bool,
    tolerances: Sequence[float],
    boundary: str | None = None,
) -> None:
    base = _optimiser_config("optimise_default", sets, boundary)
    _check_grid(grid_file, base, engine)  # before any seed runs; its best is read after them
    spread = spread_for(engine, OBJECTIVE)
    tolerances = sorted({spread, *tolerances})
    curves, found, sim = {}, {}, {}
    for seed in seeds:
        cfg = dataclasses.replace(base, optimize=dataclasses.replace(base.optimize, seed=seed))
        out = out_dir / f"optimise_default_s{seed}.h5"
        t0 = time.perf_counter()
        # run_optimisation starts a seed afresh where --resume finds no file
        summary = run_optimisation(
            cfg, out, resume=resume, force=not resume, engine=engine, progress=False, report=False
        )
        wall = time.perf_counter() - t0
        curves[seed] = store.load_candidates(out)["best_so_far"].to_numpy()
        best_bite = summary.best or {}
        found[seed] = "/".join(f"{best_bite[name]:.1f}" for name in PARAMETER_NAMES) if best_bite else "none"
        sim[seed] = summary.sim_s
        print(
            f"seed {seed}: {len(curves[seed])} evaluations, {summary.sim_s:.0f} s simulating ({wall:.0f} s "
            f"this call), best {curves[seed][-1]:.4g} at {found[seed]}"
        )
    best, bite = _grid_best(grid_file)
    n = len(next(iter(curves.values())))
    print(f"grid best {OBJECTIVE} (no bone contact): {best:.4g} at {bite}; run-to-run spread {spread:.2%}")
    within = " | ".join(f"evaluations to within {tol:.2%}" for tol in tolerances)
    print(f"| seed | {within} | best after {n} | at | vs grid | simulating s |")
    print("|---|" + "---|" * (len(tolerances) + 4))
    rows = []
    for seed, curve in curves.items():
        reached = [_first_within(curve, best * (1 + tol)) for tol in tolerances]
        rows.append((seed, reached, float(curve[-1]), found[seed], sim[seed]))
    for seed, reached, value, found_bite, sim_s in rows:
        cells = " | ".join(str(r) for r in reached)
        print(
            f"| {seed} | {cells} | {value:.4g} | {found_bite} | {100 * (value / best - 1):+.2f} % | {sim_s:.0f} |"
        )
    medians = ", ".join(
        f"{np.median([r[1][k] for r in rows])} within {tol:.2%}" for k, tol in enumerate(tolerances)
    )
    print(f"median over {len(rows)} seeds: {medians}; {np.median([r[4] for r in rows]):.0f} s simulating")
    if plot is not None:
        _plot(curves, best, spread, plot)
        print(f"wrote {plot}")


def robustness(
    engine: str,
    sets: Sequence[str],
    out_dir: Path,
    resume: bool,
    boundary: str | None = None,
    train_heads: int | None = None,
    plot: Path | None = None,
) -> None:
    cfg = _optimiser_config("optimise_population", sets, boundary)
    pop = cfg.population
    drawn = pop.heads - HELD_OUT if train_heads is None else train_heads
    if drawn < 0:
        raise SystemExit(f"error: --train-heads {train_heads} is below 0")
    train = dataclasses.replace(
        cfg, population=dataclasses.replace(pop, heads=drawn + HELD_OUT, hold_out=HELD_OUT)
    )
    alone = dataclasses.replace(cfg, population=dataclasses.replace(pop, heads=0))
    bites = {}
    for label, run_cfg in (("population", train), ("default head", alone)):
        out = out_dir / f"robustness_{label.replace(' ', '_')}.h5"
        best = run_optimisation(
            run_cfg, out, resume=resume, force=not resume, engine=engine, progress=False, report=False
        ).best
        bites[label] = [best[n] for n in PARAMETER_NAMES]
        print(f"best bite over the {label}: {'/'.join(f'{v:.1f}' for v in bites[label])}")
    from mjxbite.engines.select import select_engine

    heads_dir = out_dir / "robustness_population_heads"  # run_optimisation's <out stem>_heads
    trained, held_out = split_population(train, heads_dir)
    heads = [*trained, *held_out]
    roles = ["train"] * len(trained) + ["held out"] * len(held_out)
    scenes = [head_scene(m, cfg.optimize) for m in heads]
    eng, _ = select_engine(engine, scenes[0])
    metrics, finished, _, _ = _simulate_generation(
        heads, scenes, eng, np.array(list(bites.values())), PARAMETER_NAMES
    )
    for h, b in zip(*np.nonzero(~finished), strict=True):
        print(
            f"note: the bite over the {list(bites)[b]} did not finish on {heads[h].name}: its numbers are NaN"
        )
    soft = np.array([m["soft_impulse_n_s"] for m in metrics])  # (heads, bites)
    bone = np.array([m["bone_impulse_n_s"] for m in metrics])
    print(
        "| head | role | " + " | ".join(f"bite over the {k}: soft / bone impulse (N s)" for k in bites) + " |"
    )
    print("|---|---|" + "---|" * len(bites))
    for h, member in enumerate(heads):
        cells = [f"{soft[h, b]:.4g} / {bone[h, b]:.3g}" for b in range(len(bites))]
        print(f"| {member.name} | {roles[h]} | " + " | ".join(cells) + " |")
    out_rows = [h for h, role in enumerate(roles) if role == "held out"]
    for b, label in enumerate(bites):
        held = soft[out_rows, b]
        touched = int((bone[out_rows, b] > 0).sum())
        print(
            f"bite over the {label} on the held-out heads: worst {held.max():.4g}, mean {held.mean():.4g} N s; "
            f"bone contact on {touched} of {len(out_rows)}"
        )
    if plot is not None:
        _plot_robustness([m.name for m in heads], roles, list(bites), soft, bone, plot)
        print(f"wrote {plot}")


def _plot_robustness(
    names: list[str],
    roles: list[str],
    labels: list[str],
    soft: np.ndarray,
    bone: np.ndarray,
    path: Path,
) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.0, 3.8))
    x = np.arange(len(names))
    width = 0.8 / len(labels)
    for b, label in enumerate(labels):
        bars = ax.bar(
            x + (b - (len(labels) - 1) / 2) * width, soft[:, b], width, label=f"bite over the {label}"
        )
        for bar, touched in zip(bars, bone[:, b] > 0, strict=True):
            if touched:
                bar.set_hatch("//")
    for h, role in enumerate(roles):
        if role == "held out":
            ax.axvspan(h - 0.5, h + 0.5, color="k", alpha=0.08, lw=0)
    ax.set_xticks(x, [f"{n}\n({r})" for n, r in zip(names, roles, strict=True)], fontsize=8)
    ax.set_ylabel("soft-tissue impulse (N s)")
    ax.set_title("hatched: bone contact; shaded: held-out heads", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study", choices=("grid", "robustness"))
    p.add_argument("--engine", default="auto", help="cpu, warp or mjx (grid: the grid file's)")
    p.add_argument(
        "--grid", type=Path, default=ROOT / "results" / "full_factorial.h5", help="the grid's results"
    )
    p.add_argument("--seeds", default="0,1,2,3,4", help="grid: the optimiser seeds, comma-separated")
    p.add_argument("--resume", action="store_true", help="continue an optimiser's file if it is there")
    p.add_argument(
        "--tolerances",
        default="0.0051,0.01",
        help="grid: also count evaluations to within these shares of the grid's best (0.0051: the p95 "
        "run-to-run spread of MuJoCo Warp, for a deterministic engine)",
    )
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a sweep key of the optimisers' configs (grid: as the grid's sweep had it)",
    )
    p.add_argument(
        "--boundary",
        choices=BOUNDARY_HANDLINGS,
        help="the optimisers' optimize.boundary (default: the configs')",
    )
    p.add_argument(
        "--train-heads",
        type=int,
        help="robustness: draw K heads to train on besides the base head and the two held out (default: "
        "optimise_population.toml's heads less two)",
    )
    p.add_argument("--out-dir", type=Path, default=ROOT / "results", help="the optimisers' files")
    p.add_argument(
        "--plot",
        type=Path,
        metavar="PNG",
        help="grid: best so far against evaluations; robustness: both bites on every head",
    )
    args = p.parse_args()
    if args.study == "grid":
        seeds = [int(k) for k in args.seeds.split(",")]
        tolerances = [float(t) for t in args.tolerances.split(",")]
        grid(
            args.engine,
            args.grid,
            seeds,
            args.set,
            args.out_dir,
            args.plot,
            args.resume,
            tolerances,
            args.boundary,
        )
    else:
        robustness(
            args.engine, args.set, args.out_dir, args.resume, args.boundary, args.train_heads, args.plot
        )


if __name__ == "__main__":
    main()
