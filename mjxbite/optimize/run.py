"""The optimisation loop: ask a generation, simulate it on every head (one engine batch per head),
score it, tell the sampler, stream the generation and the sampler state to the results file.

Stages: request (paths, resume/force checked before any work) -> population (built once, or the stored
one on resume) -> one scene per head and one engine -> results file (new, or resumed: the sampler
continues from its stored state) -> generations -> the best bites re-simulated with traces and face maps
into a sweep results file, and the report (``mjxbite.optimize.report``).
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from mjxbite.config import (
    OptimisationConfig,
    OptimizeConfig,
    optimisation_config_text,
    parse_constraint,
    with_overrides,
)
from mjxbite.errors import Error
from mjxbite.population import HeadMember, members_from, split_population
from mjxbite.schema import METRIC_NAMES, PARAMETER_NAMES, Status

__all__ = [
    "FAILED_VALUE",
    "INFEASIBLE_VALUE",
    "OptimisationError",
    "OptimisationSummary",
    "bites_for_head",
    "head_scene",
    "run_optimisation",
    "score_generation",
]

#: What the sampler is told for a bite that breaks a constraint on some head: above any bite's metric
#: (N s or N: bites are O(0.1-100)), plus its summed violation, so infeasible bites rank after every
#: feasible one and among themselves by how far they miss. A bite that did not finish on some head
#: (diverged, a warning) ranks after all of them.
INFEASIBLE_VALUE = 1e6
FAILED_VALUE = 2e6


class OptimisationError(Error, ValueError):
    """A request that cannot run (an existing results file without --resume/--force, ...)."""


@dataclass
class OptimisationSummary:
    """What :func:`run_optimisation` did; ``best`` is the best feasible candidate so far (None if none)."""

    out: Path
    heads_dir: Path
    n_heads: int
    n_generations: int
    n_candidates: int
    n_evaluations: int
    generations_run: int
    engine: str
    engine_reason: str
    parameter_names: tuple[str, ...] = PARAMETER_NAMES  # the searched parameters, in order
    wall_s: float = 0.0
    sim_s: float = 0.0
    best: dict[str, Any] | None = None
    best_files: list[Path] = field(default_factory=list)  # the best bites re-simulated (sweep results)
    report_dir: Path | None = None
    notes: list[str] = field(default_factory=list)


def bites_for_head(candidates: np.ndarray, max_insertion_depth_mm: float | None) -> np.ndarray:
    """The bites (c, 4) a head simulates from the candidates' first four columns: each insertion depth
    clipped to the head's own cavity, and the exit depth to the insertion depth (the planner's rules)."""
    bites = np.array(candidates[:, : len(PARAMETER_NAMES)], dtype=np.float64)
    if max_insertion_depth_mm is not None:
        bites[:, 1] = np.minimum(bites[:, 1], max_insertion_depth_mm)
    bites[:, 3] = np.minimum(bites[:, 3], bites[:, 1])
    return bites


def score_generation(
    metrics: list[dict[str, np.ndarray]], finished: np.ndarray, opt: OptimizeConfig
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(values told to the sampler, aggregate objectives, summed violations), each (c,).

    ``metrics[h]`` are head h's metrics of the c candidates, ``finished`` (heads, c) whether each bite
    finished ok. The objective is the mean or the worst (largest) over the heads (``opt.aggregate``);
    every constraint must hold on every head, so its violation is its worst head's excess.
    """
    per_head = np.stack([m[opt.objective] for m in metrics])  # (heads, c)
    objective = per_head.mean(axis=0) if opt.aggregate == "mean" else per_head.max(axis=0)
    violation = np.zeros(per_head.shape[1])
    for text in opt.constraints:
        name, limit = parse_constraint(text)
        worst = np.stack([m[name] for m in metrics]).max(axis=0)
        violation += np.maximum(worst - limit, 0.0)
    failed = ~finished.all(axis=0) | ~np.isfinite(objective) | ~np.isfinite(violation)
    objective = np.where(failed, np.nan, objective)
    violation = np.where(failed, np.inf, violation)
    values = np.where(
        violation > 0, INFEASIBLE_VALUE + np.minimum(violation, INFEASIBLE_VALUE - 1), objective
    )
    return np.where(failed, FAILED_VALUE, values), objective, violation


def _to_bounds(unit: np.ndarray, bounds: np.ndarray) -> np.ndarray:
    return bounds[:, 0] + np.clip(unit, 0.0, 1.0) * (bounds[:, 1] - bounds[:, 0])


def _paths(cfg: OptimisationConfig, out: str | os.PathLike[str] | None) -> tuple[Path, Path]:
    path = Path(out) if out is not None else Path("results") / f"{cfg.name}.h5"
    return path, path.with_name(path.stem + "_heads")


def _provenance(cfg: OptimisationConfig, engine: Any, reason: str) -> dict[str, str | int | float]:
    from mjxbite import __version__
    from mjxbite.sweep import git_commit

    commit, dirty = git_commit()
    return {
        "mjxbite_version": __version__,
        "git_commit": commit,
        "git_dirty": dirty,
        "config_name": cfg.name,
        "description": cfg.sweep.description,
        "engine": engine.name,
        "engine_reason": reason,
    }


def _check_heads(path: Path, stored: list[dict], scenes: list[Any]) -> None:
    for entry, scene in zip(stored, scenes, strict=True):
        if entry["scene_xml_sha256"] != scene.xml_sha256:
            raise OptimisationError(
                f"{path}: head {entry['name']!r} ({entry['source']}) is not the head this run was written "
                "with (its compiled scene differs): resuming would mix two heads; restore the folder or "
                "start again with --force"
            )


class _Bar:
    """tqdm over generations with the best feasible objective so far as postfix."""

    def __init__(self, total: int, done: int, enabled: bool, name: str) -> None:
        self._bar = None
        if enabled:
            from tqdm.auto import tqdm

            self._bar = tqdm(
                total=total, initial=done, desc=f"{name} generations", unit="gen", dynamic_ncols=True
            )

    def step(self, best: float | None, evaluations: int) -> None:
        if self._bar is not None:
            best_text = "none feasible" if best is None else f"{best:.4g}"
            self._bar.set_postfix_str(f"best {best_text}, {evaluations} evaluations", refresh=False)
            self._bar.update(1)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


def head_scene(member: HeadMember, opt: OptimizeConfig) -> Any:
    """The scene a head's bites run on. With a searched jaw torque cap it is built at the cap's high
    bound, so a cap the jaw actuator cannot give is refused (``SceneError``) before any work; each
    candidate then bites with its own cap (``plan_batch(jaw_torque_cap_nm=...)``)."""
    from mjxbite.scene import scene_from_config

    config = member.config
    if opt.jaw_torque_cap_nm is not None:
        config = with_overrides(config, {"timing.jaw_torque_cap_nm": opt.jaw_torque_cap_nm[1]})
    return scene_from_config(config)


def _simulate_generation(
    members: list[HeadMember],
    scenes: list[Any],
    engine: Any,
    candidates: np.ndarray,
    names: tuple[str, ...],
) -> tuple[list[dict[str, np.ndarray]], np.ndarray, np.ndarray, np.ndarray]:
    """Every candidate on every head, one engine batch per head: each candidate's searched timings and jaw
    torque cap are its own trajectory's (``plan_batch(motion=..., jaw_torque_cap_nm=...)``). Returns
    (metrics per head, finished (heads, c), the parameters as simulated (heads, c, p), statuses
    (heads, c))."""
    from mjxbite.sweep import simulate_points
    from mjxbite.trajectory import MOTION_FIELDS

    motion = {name: candidates[:, j] for j, name in enumerate(names) if name in MOTION_FIELDS}
    caps = candidates[:, names.index("jaw_torque_cap_nm")] if "jaw_torque_cap_nm" in names else None
    metrics, finished, simulated, status = [], [], [], []
    for member, scene in zip(members, scenes, strict=True):
        points = bites_for_head(candidates, scene.max_insertion_depth_mm)
        batch = simulate_points(
            member.config, scene, engine, points, motion=motion or None, jaw_torque_cap_nm=caps
        )
        metrics.append({name: np.asarray(batch.metrics[name]) for name in METRIC_NAMES})
        head_status = np.asarray(batch.status, dtype=np.int64)
        finished.append(head_status == int(Status.OK))
        simulated.append(np.column_stack([points, candidates[:, len(PARAMETER_NAMES) :]]))
        status.append(head_status)
    return metrics, np.array(finished), np.array(simulated), np.array(status)


def _best(store_path: Path) -> dict[str, Any] | None:
    from mjxbite.store.evaluations import load_candidates

    frame = load_candidates(store_path)
    feasible = frame[frame["violation"] == 0]
    if feasible.empty:
        return None
    row = feasible.loc[feasible["objective"].idxmin()]
    return {k: (int(v) if k in ("generation", "candidate") else float(v)) for k, v in row.items()}


def run_optimisation(
    cfg: OptimisationConfig,
    out: str | os.PathLike[str] | None = None,
    *,
    resume: bool = False,
    force: bool = False,
    engine: str | None = None,
    workers: int = 0,
    progress: bool = True,
    report: bool = True,
    durable: bool = True,
    echo: Callable[[str], None] = print,
) -> OptimisationSummary:
    """Run (or, with ``resume``, continue) the optimisation ``cfg`` into ``out`` (default
    ``results/<name>.h5``; its heads in ``<out stem>_heads/``, its report in ``<out stem>_report/``)."""
    from mjxbite.engines.select import select_engine
    from mjxbite.optimize.samplers import SAMPLERS, restore
    from mjxbite.store.evaluations import EvaluationStore, Generation, load_run_attrs

    t0 = time.perf_counter()
    if resume and force:
        raise OptimisationError("choose one of --resume and --force")
    path, heads_dir = _paths(cfg, out)
    if resume and not path.exists():
        echo(f"note: {path} does not exist yet; starting a new optimisation")
        resume = False
    if path.exists() and not (resume or force):
        raise OptimisationError(
            f"{path} already exists; pass --resume to continue it or --force to start it again"
        )
    path.parent.mkdir(parents=True, exist_ok=True)
    text = optimisation_config_text(cfg)
    opt = cfg.optimize
    bounds, names = opt.bounds(), opt.parameter_names()
    if resume:
        stored_heads = json.loads(load_run_attrs(path)["heads_json"])
        members = members_from(cfg.sweep, stored_heads)
    else:
        members, held_out = split_population(cfg, heads_dir, say=echo)
        if held_out:
            held = ", ".join(m.name for m in held_out)
            echo(f"held out (built in {heads_dir}, not optimised over): {held}")
    scenes = [head_scene(m, opt) for m in members]
    eng, reason = select_engine(engine or cfg.sweep.run.engine, scenes[0], workers=workers)
    echo(reason)
    heads = [{**m.as_dict(), "scene_xml_sha256": s.xml_sha256} for m, s in zip(members, scenes, strict=True)]
    if resume:
        _check_heads(path, stored_heads, scenes)
        store = EvaluationStore.open_resume(path, config_text=text, durable=durable)
    else:
        store = EvaluationStore.create(
            path,
            config_text=text,
            heads=heads,
            provenance=_provenance(cfg, eng, reason),
            parameter_names=names,
            force=force,
            durable=durable,
        )
    summary = OptimisationSummary(path, heads_dir, len(members), 0, 0, 0, 0, eng.name, reason, names)
    with store:
        state = store.sampler_state()
        sampler = (
            restore(state)
            if state is not None
            else SAMPLERS[opt.sampler](
                len(bounds),
                seed=opt.seed,
                population=opt.candidates_per_generation,
                spread=opt.initial_spread,
                boundary=opt.boundary,
            )
        )
        start = store.n_generations
        if start:
            echo(f"resuming {path}: {start}/{opt.generations} generations done")
        best = _best(path) if start else None
        bar = _Bar(opt.generations, start, progress, cfg.name)
        try:
            for generation in range(start, opt.generations):
                unit = sampler.ask()
                candidates = _to_bounds(unit, bounds)
                t_sim = time.perf_counter()
                metrics, finished, simulated, status = _simulate_generation(
                    members, scenes, eng, candidates, names
                )
                summary.sim_s += time.perf_counter() - t_sim
                values, objectives, violations = score_generation(metrics, finished, opt)
                sampler.tell(unit, values)
                heads_n, c = finished.shape
                store.append(
                    Generation(
                        generation=generation,
                        candidate_params=candidates,
                        values=values,
                        objectives=objectives,
                        violations=violations,
                        candidate=np.tile(np.arange(c), heads_n),
                        head=np.repeat(np.arange(heads_n), c),
                        params=simulated.reshape(-1, len(names)),
                        status=status.reshape(-1),
                        metrics={name: np.concatenate([m[name] for m in metrics]) for name in METRIC_NAMES},
                        # named, so the stored state says what its dimensions are (the config's hash
                        # already holds the searched keys: a resume cannot change them)
                        sampler_state={**sampler.state(), "parameters": list(names)},
                    )
                )
                feasible = violations == 0
                if feasible.any():
                    gen_best = float(objectives[feasible].min())
                    best_value = gen_best if best is None else min(best["objective"], gen_best)
                    best = {"objective": best_value}
                bar.step(None if best is None else best["objective"], store.attrs["n_evaluations"])
                summary.generations_run += 1
        finally:
            bar.close()
        if store.n_generations == opt.generations and not int(store.attrs.get("finalized", 0)):
            store.finalize({"wall_time_s": round(time.perf_counter() - t0, 3)})
        summary.n_generations = store.n_generations
        summary.n_candidates = int(store.attrs["n_candidates"])
        summary.n_evaluations = int(store.attrs["n_evaluations"])
    summary.best = _best(path)
    if report and summary.best is not None and opt.report_best:
        from mjxbite.optimize.report import write_optimisation_report

        summary.best_files, summary.report_dir = write_optimisation_report(
            cfg, path, members[0], engine=eng.name, workers=workers, echo=echo
        )
    summary.wall_s = time.perf_counter() - t0
    _print_summary(summary, echo)
    return summary


def _print_summary(s: OptimisationSummary, echo: Callable[[str], None]) -> None:
    echo(
        f"{s.n_generations} generations, {s.n_candidates} bites x {s.n_heads} heads = {s.n_evaluations} "
        f"evaluations ({s.generations_run} run now, {s.sim_s:.1f} s in the engine, {s.wall_s:.1f} s in all)"
    )
    if s.best is None:
        echo("no feasible bite yet")
    else:
        bite = ", ".join(f"{n}={s.best[n]:.4g}" for n in s.parameter_names)
        echo(f"best: {bite}: objective {s.best['objective']:.4g} (generation {s.best['generation']})")
    echo(f"results: {s.out}; heads: {s.heads_dir if s.n_heads else '-'}")
    if s.report_dir is not None:
        echo(f"report: {s.report_dir}")
