"""Run a sweep: config -> scene (once) -> engine (once) -> batches -> metrics -> HDF5 store -> report.

``python -m mjxbite.sweep [CONFIG.toml] --out RESULTS.h5 ...`` parses its arguments and calls
:func:`run_sweep`, which does the work (``docs/sweeps.md``, "Running a sweep"):

1. The config is compiled into one scene; the whole grid is checked against the head (a depth past the
   oral cavity is an input error naming the point, raised before anything is written) and planned in
   chunks only to find the sweep's step count T (the longest trajectory), so memory stays bounded.
2. One engine is chosen for the sweep (its one-line reason is printed and stored).
3. The pending trajectories are split into batches (``run.batch_size``; 0 = all). Each batch is planned
   with ``pad_to=T``, simulated, reduced to metrics and written to the store at once (streamed), so at
   most one batch of traces is in memory and a killed sweep loses at most the batches in flight.
4. With ``ray_address`` the batches go to Ray actors, each of which compiles the scene once from the
   config text; the driver alone writes the file, in arrival order. A trajectory's plan depends only on
   its own parameters and T, so the results equal a single-machine run on the same engine.

How the work is done (batch size, workers, Ray, progress: :class:`RunOptions`) is never stored: a sweep
may be resumed with another batch size or on a cluster, but not with another engine or seed (those are
part of the stored config, :func:`mjxbite.config.results_config_text`).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import datetime as _dt
import importlib.metadata
import math
import os
import platform
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from mjxbite import __version__
from mjxbite.cliargs import nonnegative_int
from mjxbite.config import (
    SweepConfig,
    expand_variants,
    results_config_text,
    same_results_config,
)
from mjxbite.errors import Error, handle_errors
from mjxbite.presets import add_preset_argument, add_set_argument, command_line_config, fidelity_line
from mjxbite.schema import PARAMETER_NAMES, Status
from mjxbite.types import Batch, EngineName, values

__all__ = [
    "AUTO",
    "Executor",
    "LocalExecutor",
    "Prepared",
    "RayExecutor",
    "RunOptions",
    "SweepSummary",
    "default_out",
    "execute",
    "main",
    "prepare",
    "provenance",
    "report",
    "run_sweep",
    "simulate_points",
    "summarise",
    "sweep_nstep",
    "validate_grid",
]

#: ``report_dir`` default: the report goes into ``<out stem>_report/`` next to the results file.
AUTO = "auto"
#: Trajectories planned at once while looking for the sweep's step count (bounds memory).
PLAN_CHUNK = 256
#: Packages whose versions go into the provenance (those installed).
_VERSIONED = ("mujoco", "mujoco-mjx", "mujoco-warp", "warp-lang", "jax", "numpy", "h5py")
_RAY_MISSING = 'Ray is not installed; install it with: pip install -e ".[distributed]"'


class SweepInputError(Error, ValueError):
    """An input of the whole sweep that cannot run (e.g. a grid point past the head's oral cavity)."""


# ---------------------------------------------------------------------------------------------------
# Planning and simulating batches (shared by the local runner, the Ray actors and mjxbite.run)
# ---------------------------------------------------------------------------------------------------


def _point_text(row: np.ndarray) -> str:
    return ", ".join(f"{name}={v:g}" for name, v in zip(PARAMETER_NAMES, row, strict=True))


def validate_grid(points: np.ndarray, max_insertion_depth_mm: float | None) -> np.ndarray:
    """Check every point against the planner's rules; the error names the first bad grid point."""
    from mjxbite.trajectory import ParameterError, validate_parameters

    points = np.asarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[0] == 0:
        raise SweepInputError("grid is empty")
    try:
        return validate_parameters(points, max_insertion_depth_mm)
    except ParameterError:  # only the planner's own refusals: a bug's ValueError stays a traceback
        pass
    for i, row in enumerate(points):
        try:
            validate_parameters(row[None], max_insertion_depth_mm)
        except ParameterError as exc:
            raise SweepInputError(f"grid point {i} ({_point_text(row)}): {exc}") from None
    raise AssertionError("unreachable")  # pragma: no cover


def sweep_nstep(cfg: SweepConfig, points: np.ndarray, max_insertion_depth_mm: float | None) -> int:
    """The sweep's common step count: the longest planned trajectory, planned ``PLAN_CHUNK`` at a time."""
    from mjxbite.trajectory import plan_batch

    timing = cfg.timing.to_timing()
    nstep = 0
    for a in range(0, len(points), PLAN_CHUNK):
        plan = plan_batch(
            points[a : a + PLAN_CHUNK], timing, cfg.scene.timestep_s, max_insertion_depth_mm, np.float32
        )
        nstep = max(nstep, plan.nstep)
        del plan
    return nstep


def simulate_points(
    cfg: SweepConfig,
    scene: Any,
    engine: Any,
    points: np.ndarray,
    *,
    indices: np.ndarray | None = None,
    nstep: int | None = None,
    progress: Callable[[int], None] | None = None,
    motion: Mapping[str, np.ndarray] | None = None,
    jaw_torque_cap_nm: np.ndarray | None = None,
) -> Batch:
    """Plan ``points`` (padded to ``nstep``; ``motion``: per-point moving-segment timings and
    ``jaw_torque_cap_nm``: per-point jaw torque caps, as ``trajectory.plan_batch`` takes them), run them on
    ``engine`` and reduce them to metrics."""
    from mjxbite.metrics import trajectory_metrics
    from mjxbite.trajectory import plan_batch

    timing = cfg.timing.to_timing()
    points = np.asarray(points, dtype=np.float64)
    plan = plan_batch(
        points,
        timing,
        cfg.scene.timestep_s,
        scene.max_insertion_depth_mm,
        pad_to=nstep,
        motion=motion,
        jaw_torque_cap_nm=jaw_torque_cap_nm,
    )
    batch = engine.run(scene, plan, progress)
    batch.metrics = trajectory_metrics(
        batch.traces,
        plan.dt,
        plan.bite_check_step,
        math.radians(timing.bite_jaw_tolerance_deg),
        has_surface=bool(batch.maps),
        events=batch.events,
    )
    # A bite that did not finish has no numbers: NaN and its status, never the zeros of blanked traces.
    unfinished = np.asarray(batch.status) != int(Status.OK)
    for column in batch.metrics.values():
        column[unfinished] = np.nan
    batch.maps = {name: np.asarray(vmap, dtype=np.float32) for name, vmap in batch.maps.items()}
    batch.indices = (
        np.arange(len(points), dtype=np.int64) if indices is None else np.asarray(indices, np.int64)
    )
    batch.status = np.asarray(batch.status, dtype=np.int64)
    batch.failed_step = np.asarray(batch.failed_step, dtype=np.int64)
    batch.messages = [str(m) for m in batch.messages]
    return batch


def _engine_kwargs(name: str, workers: int, warp_worlds: int = 0) -> dict[str, Any]:
    """The run options an engine takes, by engine name."""
    return {"cpu": {"workers": workers}, "warp": {"worlds": warp_worlds}}.get(name, {})


# ---------------------------------------------------------------------------------------------------
# Provenance
# ---------------------------------------------------------------------------------------------------


def _now() -> str:
    return _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds")


def _git(args: list[str], cwd: Path) -> str | None:
    try:
        out = subprocess.run(
            ["git", *args], cwd=cwd, capture_output=True, text=True, timeout=10, check=True
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return out or None


def git_commit() -> tuple[str, int]:
    """(commit of the mjxbite checkout, 1 if it has uncommitted changes); ("unknown", 0) outside git."""
    here = Path(__file__).resolve().parent
    top = _git(["rev-parse", "--show-toplevel"], here)
    if top is None or not (Path(top) / "mjxbite").is_dir():
        return "unknown", 0
    commit = _git(["rev-parse", "HEAD"], here) or "unknown"
    dirty = _git(["status", "--porcelain", "--untracked-files=no"], here)
    return commit, int(bool(dirty))


def _versions() -> dict[str, str]:
    out = {}
    for pkg in _VERSIONED:
        with contextlib.suppress(importlib.metadata.PackageNotFoundError):
            out[pkg.replace("-", "_") + "_version"] = importlib.metadata.version(pkg)
    return out


def _device(engine: Any) -> str:
    if getattr(engine, "name", "") == "cpu":
        cpu = platform.processor() or platform.machine()
        return f"cpu ({getattr(engine, 'workers', '?')} threads, {cpu}, {os.cpu_count()} cores)"
    return str(getattr(engine, "device", None) or getattr(engine, "name", "unknown"))


def provenance(
    cfg: SweepConfig, scene: Any, engine: Any, reason: str, nstep: int, **extra: str | int | float
) -> dict[str, str | int | float]:
    """Root attributes of a new results file (the store adds config_text/sha256, dt, nstep, times)."""
    commit, dirty = git_commit()
    xml = scene.xml or ""
    prov: dict[str, str | int | float] = {
        "mjxbite_version": __version__,
        "git_commit": commit,
        "git_dirty": dirty,
        **_versions(),
        "python_version": platform.python_version(),
        "hostname": platform.node(),
        "config_name": cfg.name,
        "description": cfg.description,
        "scene_tier": scene.tier,
        "scene_xml": xml,
        "scene_xml_sha256": scene.xml_sha256,
        "engine": engine.name,
        "engine_reason": reason,
        "device": _device(engine),
        "timestep_s": float(cfg.scene.timestep_s),
        "nstep": int(nstep),
        "start_time": _now(),
    }
    prov.update(extra)
    return prov


def _check_same_scene(out: Path, attrs: dict[str, Any], scene: Any) -> None:
    """Refuse to resume ``out`` with a scene or versions other than those it was written with.

    The config names a head folder by its path, and fTetWild builds differ: a head rebuilt into the same
    folder would otherwise put bites of two heads into one file.
    """
    from mjxbite import store as store_mod

    now = {
        "scene_xml_sha256": scene.xml_sha256,
        "mjxbite_version": __version__,
        **{k: v for k, v in _versions().items() if k in ("mujoco_version", "mujoco_warp_version")},
    }
    what = {
        "scene_xml_sha256": "compiled scene (head, skull, spoon, options)",
        "mjxbite_version": "mjxbite version",
        "mujoco_version": "MuJoCo version",
        "mujoco_warp_version": "MuJoCo Warp version",
    }
    for key, value in now.items():
        stored = attrs.get(key)
        if stored is not None and str(stored) != value:
            raise store_mod.StoreError(
                f"{out} was written with a different {what[key]} ({key} {str(stored)[:16]}, now {value[:16]}): "
                "resuming would mix the two in one file; pass --force to start it again or choose another --out"
            )


# ---------------------------------------------------------------------------------------------------
# The runner
# ---------------------------------------------------------------------------------------------------


@dataclass
class SweepSummary:
    """What :func:`run_sweep` did. ``best_by_*``: parameters + total/peak + index of the best ok row."""

    out: Path
    report_dir: Path | None
    n_total: int
    n_run: int  # trajectories simulated by this call
    n_already_done: int  # done before this call (resume)
    nstep: int
    engine: str
    engine_reason: str
    wall_s: float
    sim_s: float  # time spent in engine batches (world-steps / sim_s = world-steps/s)
    world_steps: int
    #: Of sim_s, the engine's kernel compile/load and its stepping (local batches; 0 under Ray).
    engine_compile_s: float = 0.0
    engine_run_s: float = 0.0
    counts_by_status: dict[str, int] = field(default_factory=dict)
    best_by_total: dict[str, Any] | None = None
    best_by_peak: dict[str, Any] | None = None
    #: Headline metric -> its tied-best set (``mjxbite.ranking``): the best bites within the spread.
    ties: dict[str, Any] = field(default_factory=dict)
    tie_notes: list[str] = field(default_factory=list)  # metrics whose ties could not be marked, and why
    #: Which preset's head the stored config has and what it is off by (``presets.fidelity_line``).
    head: str = ""

    @property
    def steps_per_s(self) -> float:
        return self.world_steps / self.sim_s if self.sim_s > 0 else 0.0

    @property
    def n_unstable(self) -> int:
        return sum(v for k, v in self.counts_by_status.items() if k not in ("ok", "pending"))


def default_out(cfg: SweepConfig) -> Path:
    """``results/<config name>.h5``."""
    return Path("results") / f"{cfg.name}.h5"


def _report_path(out: Path, report_dir: str | os.PathLike[str] | None) -> Path | None:
    if report_dir is None:
        return None
    if isinstance(report_dir, str) and report_dir == AUTO:
        return out.with_name(out.stem + "_report")
    return Path(report_dir)


def _check_report_folder(folder: Path | None) -> None:
    """Refuse, before any work, a report folder that could not be written after the sweep."""
    if folder is None:
        return
    if folder.exists() and not folder.is_dir():
        raise SweepInputError(f"--report {folder} is a file: give a folder for the report")
    existing = folder if folder.exists() else next((p for p in folder.parents if p.exists()), Path("."))
    if not existing.is_dir():
        raise SweepInputError(f"--report {folder}: {existing} is a file, not a folder")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise SweepInputError(
            f"--report {folder}: {existing} is not writable; choose another --report folder"
        )


class _Progress:
    """tqdm bar in world-steps (rate = world-steps/s, ETA) with the trajectory count as postfix."""

    def __init__(self, total_steps: int, n_traj: int, done0: int, n_all: int, name: str, enabled: bool):
        from tqdm import tqdm

        self._lock = threading.Lock()
        self._done, self._all = done0, n_all
        self.bar = tqdm(
            total=total_steps,
            unit="step",
            unit_scale=True,
            desc=name,
            file=sys.stderr,
            disable=not enabled,
            dynamic_ncols=True,
            smoothing=0.1,
        )
        self._post()

    def _post(self) -> None:
        self.bar.set_postfix_str(f"trajectories {self._done}/{self._all}", refresh=False)

    def steps(self, k: int) -> None:
        with self._lock:
            self.bar.update(k)

    def trajectories(self, k: int) -> None:
        with self._lock:
            self._done += k
            self._post()
            self.bar.refresh()

    def close(self) -> None:
        self.bar.close()


#: What one trajectory-step of a batch holds in memory: the plan (65 B), the traces (63 B), the per-step
#: inputs (64-112 B) and the metrics' float64 temporaries (~120 B), measured on the shipped scene; plus
#: 8 B per actuator. A batch may take up to MEMORY_SHARE of the memory available when the sweep starts.
BATCH_BYTES_PER_STEP = 400
MEMORY_SHARE = 0.5


def _available_memory_bytes() -> int:
    """MemAvailable from /proc/meminfo (Linux), else the physical memory."""
    with contextlib.suppress(OSError, ValueError):
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))


def fit_batch_size(
    requested: int, n_points: int, nstep: int, nu: int, available_bytes: int | None = None
) -> int:
    """The batch size to run: ``requested`` if it fits in memory, for 0 (one batch) the most that fits.

    Refuses (SweepInputError, with the numbers) a requested batch, or a single trajectory, that does not.
    """
    per = nstep * (BATCH_BYTES_PER_STEP + 8 * nu)
    available = _available_memory_bytes() if available_bytes is None else available_bytes
    fits = int(MEMORY_SHARE * available // per)
    gb = 1e9
    if fits < 1:
        raise SweepInputError(
            f"one trajectory of {nstep} steps needs ~{per / gb:.1f} GB and {available / gb:.1f} GB are "
            "available: shorten the timing or lengthen the timestep"
        )
    if requested == 0:
        return 0 if n_points <= fits else fits
    if requested > fits:
        raise SweepInputError(
            f"a batch of {requested} trajectories x {nstep} steps needs ~{requested * per / gb:.1f} GB and "
            f"{available / gb:.1f} GB are available: use --batch {fits} or less (or 0 to fit it automatically)"
        )
    return requested


def _batches(pending: np.ndarray, batch_size: int, min_batches: int = 1) -> list[np.ndarray]:
    if len(pending) == 0:
        return []
    size = batch_size if batch_size > 0 else math.ceil(len(pending) / max(1, min_batches))
    return [pending[a : a + size] for a in range(0, len(pending), size)]


def _best_text(best: dict[str, Any] | None) -> str:
    if best is None:
        return "none (no trajectory with status ok)"
    return (
        f"alpha {best['entry_angle_deg']:g} deg, d {best['insertion_depth_mm']:g} mm, "
        f"beta {best['exit_angle_deg']:g} deg, e {best['exit_depth_mm']:g} mm "
        f"(total {best['total_force_n']:.4g} N, peak {best['peak_force_n']:.4g} N, "
        f"impulse {best['impulse_n_s']:.4g} N s; trajectory {best['index']})"
    )


@dataclass(frozen=True)
class RunOptions:
    """How a sweep is run, not what it computes: never part of the stored config, free to change on resume."""

    batch_size: int = 0  # trajectories per batch; 0 = as many as fit in memory
    workers: int = 0  # CPU-engine threads, or Ray CPU actors; 0 = all cores
    warp_worlds: int = 0  # MuJoCo Warp worlds per batch (retire and refill); 0 = one per trajectory
    ray_address: str | None = None  # "local" or a Ray cluster's address: the batches go to Ray actors
    progress: bool = True  # a progress bar on stderr
    verbose: bool = True  # the engine choice and the summary on stdout
    durable: bool = True  # fsync every commit of the results file (survives power loss)

    def __post_init__(self) -> None:
        if self.batch_size < 0 or self.workers < 0 or self.warp_worlds < 0:
            raise SweepInputError("batch size, workers and warp worlds must be >= 0")

    @classmethod
    def from_config(cls, cfg: SweepConfig, **given: Any) -> RunOptions:
        """``cfg.run``'s batch size, workers and warp worlds, replaced by each of ``given`` that is not None."""
        values: dict[str, Any] = {
            "batch_size": cfg.run.batch_size,
            "workers": cfg.run.workers,
            "warp_worlds": cfg.run.warp_worlds,
        }
        values.update({k: v for k, v in given.items() if v is not None})
        return cls(**values)


@dataclass
class _Request:
    """A checked request: what to run, into which file, how (stage 1, before any work)."""

    cfg: SweepConfig
    out: Path
    report_dir: Path | None
    config_text: str  # what the results file stores: the config without the run options
    engine: str  # the engine asked for ("auto" or a name)
    strict_engine: bool
    resume: bool
    force: bool
    options: RunOptions


@dataclass
class Prepared:
    """The compiled sweep (stage 2): the scene, the checked grid, its common step count, the engine."""

    scene: Any
    points: np.ndarray
    nstep: int
    engine: Any
    engine_reason: str
    batch_size: int  # the options' batch size, or what fits in memory


@dataclass
class _Executed:
    """What the execute stage did: trajectories run and where the time went."""

    n_run: int = 0
    nstep: int = 0
    sim_s: float = 0.0  # in engine batches, as the driver saw it
    compile_s: float = 0.0  # of which the engine's kernel compile/load (local batches)
    run_s: float = 0.0  # and its stepping (local batches)


def _request(
    cfg: SweepConfig,
    out: str | os.PathLike[str] | None,
    engine: str | None,
    strict_engine: bool,
    resume: bool,
    force: bool,
    report_dir: str | os.PathLike[str] | None,
    options: RunOptions,
    echo: Callable[[str], None],
) -> _Request:
    from mjxbite import store as store_mod

    if cfg.variants:
        raise SweepInputError(
            f"config {cfg.name!r} has {len(cfg.variants)} variants: run each of "
            "mjxbite.config.expand_variants(cfg) (the command line does)"
        )
    if resume and force:
        raise SweepInputError("choose one of resume and force")
    path = Path(out) if out is not None else default_out(cfg)
    if path.is_dir():
        raise SweepInputError(
            f"--out {path} is a folder: give a results file, e.g. {path / (cfg.name + '.h5')}"
        )
    report = _report_path(path, report_dir)
    if path.parent.is_dir():  # else the store refuses the results file first, naming its folder
        _check_report_folder(report)
    if out is None:
        path.parent.mkdir(parents=True, exist_ok=True)
    if resume and not path.exists():
        echo(f"note: {path} does not exist yet; starting a new sweep")
        resume = False
    if not resume and not force and path.exists():  # the store's refusal, before any work
        raise store_mod.StoreError(
            f"{path} already exists; pass --resume to continue it, --force to overwrite it or choose another --out"
        )
    return _Request(
        cfg=cfg,
        out=path,
        report_dir=report,
        config_text=results_config_text(cfg),
        engine=engine or cfg.run.engine,
        strict_engine=strict_engine,
        resume=resume,
        force=force,
        options=options,
    )


def prepare(
    cfg: SweepConfig, options: RunOptions, engine: str, strict_engine: bool = False, scene: Any = None
) -> tuple[Prepared, Any]:
    """Compile the scene, check the whole grid against it, find the common step count, fit the batch
    size to memory and choose the engine; returns the Prepared sweep and Ray (None without Ray)."""
    from mjxbite.engines.select import make_engine, select_engine
    from mjxbite.scene import scene_from_config

    scene = scene if scene is not None else scene_from_config(cfg)
    points = validate_grid(cfg.points(), scene.max_insertion_depth_mm)
    nstep = sweep_nstep(cfg, points, scene.max_insertion_depth_mm)
    batch_size = fit_batch_size(options.batch_size, len(points), nstep, scene.model.nu)
    ray = _import_ray() if options.ray_address is not None else None
    workers = 1 if ray is not None else options.workers
    eng, reason = select_engine(engine, scene, workers=workers, strict=strict_engine)
    eng = make_engine(eng.name, **_engine_kwargs(eng.name, workers, options.warp_worlds))  # the run options
    return Prepared(scene, points, nstep, eng, reason, batch_size), ray


def _create_store(req: _Request, prepared: Prepared) -> Any:
    """A new results file for the prepared sweep, every trajectory pending."""
    from mjxbite import store as store_mod

    scene, options = prepared.scene, req.options
    prov = provenance(
        req.cfg,
        scene,
        prepared.engine,
        prepared.engine_reason,
        prepared.nstep,
        engine_requested=req.engine,
        batch_size=prepared.batch_size,
        workers=options.workers,
        ray_address=options.ray_address or "",
    )
    return store_mod.SweepStore.create(
        req.out,
        params=prepared.points,
        nstep=prepared.nstep,
        dt=req.cfg.scene.timestep_s,
        config_text=req.config_text,
        provenance=prov,
        surface=None if scene.readout.surface is None else scene.readout.surface.arrays(),
        force=req.force,
        durable=options.durable,
    )


def _check_resumable(req: _Request, prepared: Prepared, writer: Any, attrs: dict[str, Any]) -> None:
    """The file being resumed holds this very sweep: its size, scene, versions and engine."""
    from mjxbite import store as store_mod

    if writer.nstep != prepared.nstep or writer.n != len(prepared.points):
        raise store_mod.StoreError(
            f"{req.out} holds {writer.n} trajectories x {writer.nstep} steps, but this config plans "
            f"{len(prepared.points)} x {prepared.nstep}; pass --force to overwrite it or choose another --out"
        )
    _check_same_scene(req.out, attrs, prepared.scene)
    stored = str(attrs.get("engine", prepared.engine.name))
    if stored != prepared.engine.name:
        raise store_mod.StoreError(
            f"{req.out} was written with engine {stored}, not {prepared.engine.name}; resume it with "
            f"--engine {stored} (mixing engines in one file is refused)"
        )


class Executor(Protocol):
    """Runs batches of a sweep's pending trajectories somewhere and hands each back as it finishes."""

    def batches(self, pending: np.ndarray, on_steps: Callable[[int], None]) -> Iterator[Batch]:
        """Simulated batches (with metrics) covering ``pending``, in the order they finish."""
        ...


@dataclass
class LocalExecutor:
    """Batches one after another on this machine's engine."""

    cfg: SweepConfig
    prepared: Prepared

    def batches(self, pending: np.ndarray, on_steps: Callable[[int], None]) -> Iterator[Batch]:
        p = self.prepared
        for idx in _batches(pending, p.batch_size):
            yield simulate_points(
                self.cfg, p.scene, p.engine, p.points[idx], indices=idx, nstep=p.nstep, progress=on_steps
            )


def execute(writer: Any, executor: Executor, pending: np.ndarray, nstep: int, bar: _Progress) -> _Executed:
    """Stream every batch the executor finishes into the store (the driver alone writes)."""
    done = _Executed(n_run=len(pending), nstep=nstep)
    start = time.perf_counter()
    try:
        for batch in executor.batches(pending, bar.steps):
            writer.write_batch(batch)
            done.compile_s += batch.compile_s
            done.run_s += batch.run_s
            bar.trajectories(len(batch))
    finally:
        done.sim_s = time.perf_counter() - start
        bar.close()
    return done


def summarise(out: Path, engine: str, reason: str, n_done0: int, executed: _Executed) -> SweepSummary:
    """What the results file holds now, and what this call did."""
    from mjxbite import store as store_mod
    from mjxbite.ranking import best_row, best_sets

    frame = store_mod.load(out)
    ties, notes = best_sets(frame, engine)
    head = fidelity_line(store_mod.load_attrs(out).get("config_text"))
    return SweepSummary(
        out=out,
        report_dir=None,
        n_total=len(frame),
        n_run=executed.n_run,
        n_already_done=n_done0,
        nstep=executed.nstep,
        engine=engine,
        engine_reason=reason,
        wall_s=0.0,
        sim_s=executed.sim_s,
        world_steps=executed.n_run * executed.nstep,
        engine_compile_s=executed.compile_s,
        engine_run_s=executed.run_s,
        counts_by_status={k: int(v) for k, v in frame["status"].value_counts().items()},
        best_by_total=best_row(frame, "total_force_n"),
        best_by_peak=best_row(frame, "peak_force_n"),
        ties=ties,
        tie_notes=notes,
        head=head,
    )


def report(summary: SweepSummary, report_dir: Path | None, echo: Callable[[str], None]) -> None:
    """Write the report folder; a report that fails is a warning (the results are safe in the file)."""
    if report_dir is None:
        return
    from mjxbite.report import write_report_from_file

    try:
        write_report_from_file(summary.out, report_dir)
        summary.report_dir = report_dir
    except Exception as exc:
        echo(f"warning: the report could not be written ({type(exc).__name__}: {exc})")


def _print_summary(summary: SweepSummary, echo: Callable[[str], None]) -> None:
    from mjxbite.ranking import describe

    if summary.n_run:
        echo(
            f"ran {summary.n_run} trajectories x {summary.nstep} steps on engine {summary.engine} in "
            f"{summary.sim_s:.1f} s ({summary.steps_per_s:,.0f} world-steps/s)"
        )
        if summary.engine_compile_s > 0:
            echo(
                f"  of which kernel compile/load {summary.engine_compile_s:.1f} s, stepping "
                f"{summary.engine_run_s:.1f} s ({summary.world_steps / summary.engine_run_s:,.0f} world-steps/s)"
            )
    echo(f"head: {summary.head}")
    echo(f"best by total: {_best_text(summary.best_by_total)}")
    echo(f"best by peak:  {_best_text(summary.best_by_peak)}")
    for tie in summary.ties.values():
        echo(f"best by {describe(tie)}")
    for note in summary.tie_notes:
        echo(f"note: {note}")
    counts = summary.counts_by_status
    unstable = {k: v for k, v in counts.items() if k not in ("ok", "pending")}
    echo(
        "unstable: "
        + (", ".join(f"{v} {k}" for k, v in sorted(unstable.items())) if unstable else "none")
        + (f" ({counts['pending']} pending)" if counts.get("pending") else "")
    )
    echo(f"results: {summary.out} ({summary.n_total - counts.get('pending', 0)}/{summary.n_total} done)")
    if summary.report_dir is not None:
        echo(f"report: {summary.report_dir / 'index.html'}")


def run_sweep(
    cfg: SweepConfig,
    out: str | os.PathLike[str] | None = None,
    *,
    engine: str | None = None,
    strict_engine: bool = False,
    resume: bool = False,
    force: bool = False,
    report_dir: str | os.PathLike[str] | None = AUTO,
    options: RunOptions | None = None,
    **run_options: Any,
) -> SweepSummary:
    """Run (or resume) the sweep ``cfg`` into the HDF5 file ``out`` (default ``results/<name>.h5``).

    ``engine`` defaults to ``cfg.run.engine``. ``resume`` reopens ``out`` (its stored config must
    describe the same results; the run options may differ) and runs only its pending trajectories (a
    missing file starts a new sweep); ``force`` overwrites an existing file; neither: an existing file
    is refused. ``report_dir``: ``AUTO`` = ``<out stem>_report/``, None = no report. How the work is done
    is ``options`` (:class:`RunOptions`), or its fields as keywords (``batch_size=8``), unset ones from
    ``cfg.run``. The stages: request -> [resume: open the file] -> prepare -> open the store -> execute
    (locally or on Ray actors) -> summarise -> report. Input errors are raised before the file is touched.
    """
    from mjxbite import store as store_mod

    t_start = time.perf_counter()
    options = options or RunOptions.from_config(cfg, **run_options)
    echo: Callable[[str], None] = print if options.verbose else (lambda _s: None)
    req = _request(cfg, out, engine, strict_engine, resume, force, report_dir, options, echo)
    with contextlib.ExitStack() as stack:
        writer, attrs = None, {}
        if req.resume:  # config match and a readable file are checked first; the file is left as is
            writer = stack.enter_context(
                store_mod.SweepStore.open_resume(
                    req.out,
                    config_text=req.config_text,
                    same_config=lambda text: same_results_config(text, cfg),
                    durable=options.durable,
                )
            )
            attrs = store_mod.load_attrs(req.out)
            if len(writer.pending()) == 0:
                echo(f"{req.out}: all {writer.n} trajectories are done; nothing to run")
                if not int(attrs.get("finalized", 0)):
                    writer.finalize()
                stack.close()
                summary = summarise(
                    req.out,
                    str(attrs.get("engine", "?")),
                    str(attrs.get("engine_reason", "")),
                    writer.n,
                    _Executed(nstep=writer.nstep),
                )
                return _conclude(summary, req, t_start, echo)
        prepared, ray = prepare(cfg, options, req.engine, strict_engine)
        if prepared.batch_size != options.batch_size:
            echo(
                f"note: {len(prepared.points)} trajectories do not fit in one batch here: batches of {prepared.batch_size}"
            )
        echo(prepared.engine_reason)
        if writer is None:
            writer = stack.enter_context(_create_store(req, prepared))
        else:
            _check_resumable(req, prepared, writer, attrs)
        pending = writer.pending()
        n_done0 = writer.n - len(pending)
        if n_done0:
            echo(f"resuming {req.out}: {n_done0}/{writer.n} done, {len(pending)} to run")
        executor: Executor = (
            LocalExecutor(cfg, prepared)
            if ray is None
            else RayExecutor(
                ray, options.ray_address, req.config_text, prepared, options.workers, options.warp_worlds
            )
        )
        bar = _Progress(
            len(pending) * prepared.nstep, len(pending), n_done0, writer.n, cfg.name, options.progress
        )
        executed = execute(writer, executor, pending, prepared.nstep, bar)
        writer.finalize({"wall_time_s": round(time.perf_counter() - t_start, 3)})
    summary = summarise(req.out, prepared.engine.name, prepared.engine_reason, n_done0, executed)
    return _conclude(summary, req, t_start, echo)


def _conclude(
    summary: SweepSummary, req: _Request, t_start: float, echo: Callable[[str], None]
) -> SweepSummary:
    report(summary, req.report_dir, echo)
    summary.wall_s = time.perf_counter() - t_start
    _print_summary(summary, echo)
    return summary


# ---------------------------------------------------------------------------------------------------
# Ray
# ---------------------------------------------------------------------------------------------------


def _import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise SweepInputError(_RAY_MISSING) from None
    return ray


class SweepWorker:
    """Body of a Ray actor: compiles the driver's scene once, then simulates batches.

    The driver sends its head (MJCF text and info) and its scene's sha256: an actor on another node
    would otherwise build its own head (a head that is not the shipped one is built per machine, and
    fTetWild differs every build), and one file would hold bites of several heads.
    """

    def __init__(
        self,
        config_text: str,
        engine_name: str,
        workers: int,
        head_xml: str,
        head_info: dict,
        scene_sha256: str,
        warp_worlds: int = 0,
    ) -> None:
        from mjxbite.config import parse_config
        from mjxbite.engines.select import make_engine
        from mjxbite.head.build import BuiltHead
        from mjxbite.scene import scene_from_config

        self.cfg = parse_config(config_text, source="<ray>")
        self.scene = scene_from_config(self.cfg, BuiltHead(head_xml, head_info))
        got = self.scene.xml_sha256
        if got != scene_sha256:
            raise SweepInputError(
                f"a Ray actor compiled another scene than the driver (sha256 {got[:12]}, driver "
                f"{scene_sha256[:12]}): are the nodes' MuJoCo and mjxbite versions the driver's?"
            )
        self.engine = make_engine(engine_name, **_engine_kwargs(engine_name, workers, warp_worlds))

    def run(self, indices: np.ndarray, points: np.ndarray, nstep: int) -> Batch:
        return simulate_points(self.cfg, self.scene, self.engine, points, indices=indices, nstep=nstep)

    def ready(self) -> bool:
        return True


@dataclass
class RayExecutor:
    """Batches on Ray actors (one per GPU for the GPU engines, else ``workers`` CPU actors), handed back
    in the order they finish; each actor compiles the driver's scene once."""

    ray: Any
    address: str
    config_text: str
    prepared: Prepared
    workers: int
    warp_worlds: int = 0

    def batches(self, pending: np.ndarray, on_steps: Callable[[int], None]) -> Iterator[Batch]:
        ray, p = self.ray, self.prepared
        if not ray.is_initialized():
            ray.init(address=None if self.address == "local" else self.address, log_to_driver=False)
        resources = ray.cluster_resources()
        engine_name = p.engine.name
        if engine_name in ("mjx", "warp"):
            n_actors = int(resources.get("GPU", 0))
            if n_actors < 1:
                raise SweepInputError(f"engine {engine_name} needs GPUs, but the Ray cluster has none")
            options = {"num_gpus": 1, "num_cpus": 1}
        else:
            n_actors = self.workers or int(resources.get("CPU", 1))
            options = {"num_cpus": 1}
        batches = _batches(pending, p.batch_size, min_batches=max(1, min(n_actors, len(pending))))
        n_actors = max(1, min(n_actors, len(batches)))
        actor_cls = ray.remote(SweepWorker)
        head = (p.scene.head_xml, p.scene.head_info, p.scene.xml_sha256)
        actors = [
            actor_cls.options(**options).remote(self.config_text, engine_name, 1, *head, self.warp_worlds)
            for _ in range(n_actors)
        ]
        todo: Iterator[np.ndarray] = iter(batches)
        running: dict[Any, Any] = {}

        def submit(actor: Any) -> None:
            idx = next(todo, None)
            if idx is not None:
                running[actor.run.remote(idx, p.points[idx], p.nstep)] = actor

        try:
            for actor in actors:
                submit(actor)
            while running:
                done, _ = ray.wait(list(running), num_returns=1)
                actor = running.pop(done[0])
                batch: Batch = ray.get(done[0])
                on_steps(len(batch) * p.nstep)
                yield batch
                submit(actor)
        finally:
            for actor in actors:
                with contextlib.suppress(Exception):
                    ray.kill(actor)


# ---------------------------------------------------------------------------------------------------
# Command line
# ---------------------------------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m mjxbite.sweep",
        description="Run a bite-transfer sweep into an HDF5 results file (docs/sweeps.md).",
    )
    p.add_argument("config", nargs="?", type=Path, help="sweep config (TOML); default: the default sweep")
    p.add_argument("--out", type=Path, help="results file (default: results/<config name>.h5)")
    p.add_argument("--engine", choices=values(EngineName), help="default: the config's run.engine")
    p.add_argument("--strict-engine", action="store_true", help="fail instead of falling back to cpu")
    add_preset_argument(p)
    add_set_argument(p)
    p.add_argument(
        "--batch", type=nonnegative_int, metavar="N", help="trajectories per batch (0 = all; default: config)"
    )
    p.add_argument(
        "--workers", type=nonnegative_int, metavar="N", help="CPU threads, or Ray CPU actors (0 = all cores)"
    )
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--resume", action="store_true", help="continue the pending trajectories of --out")
    mode.add_argument("--force", action="store_true", help="overwrite an existing --out")
    p.add_argument("--ray", metavar="ADDRESS", help="run the batches on Ray actors ('local' or an address)")
    rep = p.add_mutually_exclusive_group()
    rep.add_argument("--report", type=Path, metavar="DIR", help="report folder (default: <out stem>_report/)")
    rep.add_argument("--no-report", action="store_true", help="do not write the report")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


@handle_errors  # a user error (mjxbite.errors.Error) is one line "error: ..." and exit 2; a bug, a traceback
def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        cfg = command_line_config(args.config, args.preset, args.set)
        configs = expand_variants(cfg)
        for sub in configs:
            out = args.out
            if out is not None and sub is not configs[0]:
                out = out.with_name(f"{out.stem}-{sub.name.removeprefix(cfg.name + '-')}{out.suffix}")
            report: Any = None if args.no_report else (args.report or AUTO)
            if report is not AUTO and report is not None and len(configs) > 1:
                report = Path(report) / sub.name
            run_sweep(
                dataclasses.replace(sub, variants=()),
                out,
                engine=args.engine,
                strict_engine=args.strict_engine,
                batch_size=args.batch,
                workers=args.workers,
                resume=args.resume,
                force=args.force,
                ray_address=args.ray,
                progress=not args.no_progress,
                report_dir=report,
            )
    except KeyboardInterrupt:
        print("interrupted: the completed batches are stored; continue with --resume", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
