"""Stability at the extremes: every detector catches a model or trajectory made to blow up, labels only
that trajectory (the rest of the batch carries on), and a reduced extremes config runs to completion with
every trajectory either ok (finite metrics) or labelled. Measured results: docs/stability.md."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from timings import TINY_TIMING

from mjxbite.config import default_config, load_config, with_overrides
from mjxbite.engines.cpu import CpuEngine
from mjxbite.scene import scene_from_config
from mjxbite.schema import Status
from mjxbite.studies.runs import FAST_TIMING
from mjxbite.studies.stability import run_stability
from mjxbite.sweep import SweepInputError, validate_grid
from mjxbite.trajectory import plan_batch

EXTREMES = Path(__file__).resolve().parents[1] / "sweeps" / "extremes.toml"
OPT = (90.0, 70.0, 90.0, 10.0)


def _cfg(**overrides):
    base = with_overrides(default_config(), {f"timing.{k}": v for k, v in FAST_TIMING.items()})
    return with_overrides(base, overrides)


def _short(plan, n):
    """The first ``n`` steps of a plan (enough to reach the failure, CI-sized)."""
    kw = {}
    for f in dataclasses.fields(plan):
        v = getattr(plan, f.name)
        if isinstance(v, np.ndarray) and v.ndim >= 2 and v.shape[1] == plan.nstep and f.name != "segment_end":
            v = v[:, :n].copy()
        kw[f.name] = v
    kw["nstep"] = n
    return type(plan)(**kw)


@pytest.fixture(scope="module")
def scene2ms():
    return scene_from_config(_cfg(**{"scene.timestep_s": 2e-3}))


def _plan(scene, n=300, points=(OPT, OPT)):
    plan = plan_batch(np.array(points), _cfg().timing.to_timing(), scene.model.opt.timestep, 105.0)
    return _short(plan, n)


# The readout detectors themselves are tested on hand-made records in test_engines_cpu.py.


# ---- C MuJoCo engine: models and trajectories made to blow up ----


def test_cpu_labels_badqacc_warning_only_that_trajectory(scene2ms):
    """A NaN spoon target makes C MuJoCo raise mjWARN_BADQACC (after which it silently resets): WARNING
    at that step, traces blanked from it, the other trajectory of the batch OK."""
    plan = _plan(scene2ms)
    plan.spoon_pos[1, 100:] = np.nan
    r = CpuEngine(workers=2).run(scene2ms, plan)
    assert r.status.tolist() == [Status.OK, Status.WARNING]
    assert r.failed_step.tolist() == [-1, 100]
    assert "mjWARN_BADQACC" in r.messages[1]
    assert np.all(r.traces["force_mean_n"][1, 100:] == 0)
    assert np.isfinite(r.traces["force_mean_n"]).all()


def test_cpu_labels_energy_blowup_only_that_trajectory(scene2ms):
    """The spoon target jumped 30 cm through the head: the weld flings it, kinetic energy blows up."""
    plan = _plan(scene2ms)
    plan.spoon_pos[1, 100:] += np.array([-0.3, 0.0, 0.05])
    r = CpuEngine(workers=2).run(scene2ms, plan)
    assert r.status[0] == Status.OK and r.failed_step[0] == -1
    assert r.status[1] in (Status.DIVERGED, Status.WARNING)
    assert 100 <= r.failed_step[1] < 150
    assert r.messages[1]


@pytest.mark.parametrize(
    "overrides",
    [
        {"scene.timestep_s": 5e-3, "head.young_pa": 5e5},  # the extremes' dt 5 ms with the stiff head
        {"scene.timestep_s": 2e-3, "head.tendon_stiffness": 1e7},  # absurd skin-skull tendons
    ],
    ids=["dt5ms-stiff", "tendon1e7"],
)
def test_cpu_labels_ill_conditioned_model(overrides):
    """M+K too ill-conditioned: mjWARN_INERTIA at the first step, every trajectory labelled WARNING."""
    scene = scene_from_config(_cfg(**overrides))
    r = CpuEngine(workers=2).run(scene, _plan(scene, n=50))
    assert r.status.tolist() == [Status.WARNING, Status.WARNING]
    assert r.failed_step.tolist() == [0, 0]
    assert all("mjWARN_INERTIA" in m for m in r.messages)
    assert all("raise scene.iterations" in m and "scene.timestep_s" in m for m in r.messages)  # the fix


# ---- input errors: d = 120 mm is past the default head's 105 mm oral cavity ----


def test_extremes_config_is_runnable_and_d120_is_an_input_error():
    cfg = load_config(EXTREMES)
    assert (cfg.points()[:, 1] <= 105).all()  # the runnable grid stays inside the cavity
    assert len(cfg.variants) == 9
    with pytest.raises(SweepInputError, match=r"grid point 1 .*insertion_depth_mm=120.*oral cavity"):
        validate_grid(np.array([OPT, (90, 120, 90, 10)]), 105.0)
    with pytest.raises(ValueError, match="oral cavity"):
        plan_batch(np.array([(90, 120, 90, 10)]), _cfg().timing.to_timing(), 1e-3, 105.0)


# ---- a reduced extremes config runs to completion ----


def test_reduced_extremes_run_to_completion():
    """CI-sized: two grid-beyond points plus the d=120 input error, on the base (at 2 ms, short timing)
    and the dt 5 ms variant. Every simulated trajectory is ok with finite metrics, or labelled with its
    failing step; d=120 is an input error row, never simulated."""
    cfg = with_overrides(load_config(EXTREMES), {"scene.timestep_s": 2e-3})
    timing = {**FAST_TIMING, **TINY_TIMING}
    points = [(130.0, 70.0, 90.0, 10.0), (80.0, 100.0, 120.0, 40.0), (90.0, 120.0, 90.0, 10.0)]
    frame = run_stability(
        cfg, points=points, timing=timing, variants=["extremes", "dt5ms"], workers=2, log=None
    )
    assert set(frame["config"]) == {"extremes", "extremes-dt5ms"}
    inputs = frame[frame["status"] == "input error"]
    assert len(inputs) == 2 and (inputs["insertion_depth_mm"] == 120).all()
    sim = frame[frame["status"] != "input error"]
    assert len(sim) == 4
    ok = sim[sim["status"] == "ok"]
    assert ok["metrics_finite"].all() and (ok["failed_step"] == -1).all()
    bad = sim[sim["status"] != "ok"]
    assert (bad["failed_step"] >= 0).all() and bad["message"].str.len().gt(0).all()
    # measured (docs/stability.md): the base at 2 ms is stable, dt 5 ms warns at step 0
    assert (sim[sim["config"] == "extremes"]["status"] == "ok").all()
    assert (sim[sim["config"] == "extremes-dt5ms"]["status"] == "warning").all()
    summary = frame.attrs["summary"]
    assert summary["extremes-dt5ms"] == {"warning": 2, "input error": 1}


@pytest.mark.gpu
def test_warp_labels_nan_trajectory_only(scene2ms):
    """MuJoCo Warp raises no MuJoCo warnings: a NaN spoon target must be caught by the readout detectors
    (DIVERGED, or OVERFLOW if the NaN blows the contact buffers) with the batch-mate OK. Measured on Warp's
    CPU device (~2 min, hence GPU-only in CI): OVERFLOW, failed_step 0 = the start of the chunk whose
    overflow flags were set (Warp reports overflow per chunk of steps, not per step)."""
    from mjxbite.engines.warp import WarpEngine

    plan = _plan(scene2ms, n=200)
    plan.spoon_pos[1, 100:] = np.nan
    r = WarpEngine().run(scene2ms, plan)
    assert r.status[0] == Status.OK and r.failed_step[0] == -1
    assert r.status[1] in (Status.DIVERGED, Status.OVERFLOW)
    assert 0 <= r.failed_step[1] <= 102
    assert r.messages[1]
    assert np.isfinite(r.traces["force_mean_n"]).all()


@pytest.mark.gpu
def test_warp_labels_energy_blowup_only_that_trajectory(scene2ms):
    """The C MuJoCo test's flung spoon on MuJoCo Warp, whose kinetic energy the engine reduces itself
    (engines/warp.py). Measured on Warp's CPU device (~2 min, hence GPU-only in CI): DIVERGED, "kinetic
    energy blow-up at step 101" (C MuJoCo: WARNING or DIVERGED by step 150)."""
    from mjxbite.engines.warp import WarpEngine

    plan = _plan(scene2ms, n=200)
    plan.spoon_pos[1, 100:] += np.array([-0.3, 0.0, 0.05])
    r = WarpEngine().run(scene2ms, plan)
    assert r.status[0] == Status.OK and r.failed_step[0] == -1
    assert r.status[1] == Status.DIVERGED
    assert 100 <= r.failed_step[1] < 150
    assert "kinetic energy blow-up" in r.messages[1]


def test_warp_refuses_a_model_c_mujoco_rejects_at_step_0():
    """MuJoCo Warp raises no MuJoCo warnings, so it used to run the stiff dt 5 ms head (which C MuJoCo
    rejects with mjWARN_INERTIA at step 0) with no label; a C MuJoCo probe now labels the whole batch."""
    from mjxbite.engines.warp import WarpEngine

    scene = scene_from_config(_cfg(**{"scene.timestep_s": 5e-3, "head.young_pa": 5e5}))
    r = WarpEngine(device="cpu").run(scene, _plan(scene, n=50))
    assert r.status.tolist() == [Status.WARNING, Status.WARNING]
    assert r.failed_step.tolist() == [0, 0]
    assert all("mjWARN_INERTIA" in m and "not run" in m and "scene.iterations" in m for m in r.messages)
