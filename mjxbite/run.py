"""Simulate one bite transfer and print its metrics.

``python -m mjxbite.run --alpha 90 --depth 70 --beta 90 --exit-depth 10 [--tier arm|mocap|rigid]
[--engine auto|cpu|mjx|warp] [--config CONFIG.toml] [--plot PATH.png] [--export-trajectory PATH]`` runs
the point on the config's head, scene and timing (the default config otherwise) through the same path as
a sweep (:func:`mjxbite.sweep.simulate_points`), so the metric names and values are those a sweep
stores, whichever engine ran. ``--export-trajectory`` also writes the bite as the config's arm would
execute it (:mod:`mjxbite.export`).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from mjxbite.cliargs import finite_float, nonnegative_int
from mjxbite.errors import handle_errors
from mjxbite.presets import add_preset_argument, add_set_argument
from mjxbite.schema import METRIC_NAMES, PARAMETER_NAMES, Status
from mjxbite.types import EngineName, Tier, values

__all__ = ["BiteResult", "export_bite", "main", "simulate_bite"]

_UNITS = {"_n_s": "N s", "_n": "N", "_mm": "mm", "_step": "step"}


@dataclass
class BiteResult:
    """One simulated bite transfer: status, metrics (``schema.METRIC_NAMES``) and its traces."""

    params: dict[str, float]
    status: str
    message: str
    metrics: dict[str, float]
    traces: dict[str, np.ndarray]
    dt: float
    nstep: int
    engine: str
    engine_reason: str
    device: str
    run_s: float
    notes: list[str] = field(default_factory=list)


def simulate_bite(
    alpha: float,
    depth: float,
    beta: float,
    exit_depth: float,
    *,
    cfg: Any = None,
    tier: str | None = None,
    engine: str | None = None,
    strict_engine: bool = False,
    workers: int | None = None,
) -> BiteResult:
    """Simulate the bite (alpha, d, beta, e) on ``cfg``'s head and scene (default config if None)."""
    from mjxbite.config import default_config, with_overrides
    from mjxbite.engines.select import select_engine
    from mjxbite.scene import scene_from_config
    from mjxbite.sweep import simulate_points, validate_grid

    cfg = cfg if cfg is not None else default_config()
    if tier is not None:
        cfg = with_overrides(cfg, {"scene.tier": tier})
    scene = scene_from_config(cfg)
    point = np.array([[alpha, depth, beta, exit_depth]], dtype=np.float64)
    validate_grid(point, scene.max_insertion_depth_mm)
    eng, reason = select_engine(
        engine or cfg.run.engine,
        scene,
        workers=cfg.run.workers if workers is None else workers,
        strict=strict_engine,
    )
    out = simulate_points(cfg, scene, eng, point)
    code = int(out.status[0])
    return BiteResult(
        params=dict(zip(PARAMETER_NAMES, point[0].tolist(), strict=True)),
        status=Status(code).name.lower(),
        message=out.messages[0],
        metrics={name: float(out.metrics[name][0]) for name in METRIC_NAMES},
        traces={name: values[0] for name, values in out.traces.items()},
        dt=float(cfg.scene.timestep_s),
        nstep=int(out.traces["force_mean_n"].shape[1]),
        engine=eng.name,
        engine_reason=reason,
        device=out.device,
        run_s=out.run_s,
    )


def _unit(name: str) -> str:
    for suffix, unit in _UNITS.items():
        if name.endswith(suffix):
            return " " + unit
    return ""


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m mjxbite.run", description="Simulate one bite transfer.")
    p.add_argument("--alpha", type=finite_float, required=True, help="entry angle alpha, deg")
    p.add_argument("--depth", type=finite_float, required=True, help="insertion depth d, mm")
    p.add_argument("--beta", type=finite_float, required=True, help="exit angle beta, deg")
    p.add_argument("--exit-depth", type=finite_float, required=True, help="exit depth e, mm")
    p.add_argument("--tier", choices=values(Tier), help="scene tier (default: the config's)")
    p.add_argument("--engine", choices=values(EngineName), help="default: the config's run.engine")
    p.add_argument("--strict-engine", action="store_true", help="fail instead of falling back to cpu")
    p.add_argument("--workers", type=nonnegative_int, help="CPU engine threads (default: the config's)")
    p.add_argument("--config", type=Path, help="sweep config whose head, scene and timing to use")
    add_preset_argument(p)
    add_set_argument(p)
    p.add_argument("--plot", type=Path, metavar="PATH.png", help="save the f_t trace with the phases shaded")
    p.add_argument(
        "--export-trajectory",
        type=Path,
        metavar="PATH",
        help="write the bite as the arm executes it (joint positions and spoon pose per control step) to "
        "PATH.csv and PATH.json, for replay on a real arm (docs/trajectory.md)",
    )
    return p


def export_bite(cfg: Any, params: np.ndarray, path: Path) -> tuple[Path, Path]:
    """Plan the bite ``params`` (alpha, d, beta, e) on ``cfg`` and export it on the config's arm."""
    from mjxbite.config import with_overrides
    from mjxbite.export import export_trajectory
    from mjxbite.scene import scene_from_config
    from mjxbite.trajectory import plan_batch

    # the arm scene only for its kinematics: any integrator the head allows
    scene = scene_from_config(with_overrides(cfg, {"scene.tier": "arm", "scene.integrator": "auto"}))
    plan = plan_batch(
        params[None], cfg.timing.to_timing(), cfg.scene.timestep_s, scene.max_insertion_depth_mm
    )
    return export_trajectory(scene, plan, path)


@handle_errors  # a user error (mjxbite.errors.Error) is one line "error: ..." and exit 2; a bug, a traceback
def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    from mjxbite.presets import command_line_config

    cfg = command_line_config(args.config, args.preset, args.set)
    res = simulate_bite(
        args.alpha,
        args.depth,
        args.beta,
        args.exit_depth,
        cfg=cfg,
        tier=args.tier,
        engine=args.engine,
        strict_engine=args.strict_engine,
        workers=args.workers,
    )
    print(res.engine_reason)
    print(
        f"alpha {args.alpha:g} deg, d {args.depth:g} mm, beta {args.beta:g} deg, e {args.exit_depth:g} mm: "
        f"{res.nstep} steps of {res.dt * 1000:g} ms on {res.device} in {res.run_s:.1f} s"
    )
    print(f"status: {res.status}" + (f" ({res.message})" if res.message else ""))
    width = max(len(n) for n in METRIC_NAMES)
    for name in METRIC_NAMES:
        print(f"{name:<{width}}  {res.metrics[name]:.6g}{_unit(name)}")
    if args.plot:
        from mjxbite.report import plot_force_trace

        try:
            args.plot.parent.mkdir(parents=True, exist_ok=True)
            path = plot_force_trace(
                res.traces["force_mean_n"],
                res.traces["phase"],
                res.dt,
                args.plot,
                title=f"α {args.alpha:g}°, d {args.depth:g} mm, β {args.beta:g}°, e {args.exit_depth:g} mm"
                f" — peak {res.metrics['peak_force_n']:.3g} N, total {res.metrics['total_force_n']:.4g} N"
                f" [{res.status}, {res.engine}]",
            )
        except OSError as exc:
            print(f"error: cannot write the plot {args.plot}: {exc}", file=sys.stderr)
            return 2
        print(f"plot: {path}")
    if args.export_trajectory:
        params = np.array([args.alpha, args.depth, args.beta, args.exit_depth], dtype=np.float64)
        try:
            written = export_bite(cfg, params, args.export_trajectory)
        except OSError as exc:
            print(f"error: cannot write the trajectory {args.export_trajectory}: {exc}", file=sys.stderr)
            return 2
        print("trajectory: " + ", ".join(map(str, written)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
