"""The cpu engine's two steppings (``mjxbite.engines.cpu.CpuStepping``) give the same bites.

``batch`` steps contact-free rounds in ``mujoco.batch`` and re-runs a round that touched the head on an
``MjData``; without a flex (the rigid tier) it reads contacts from the scene's contact sensors in the batch
too, and re-runs on an ``MjData`` only a round whose contacts overflowed the sensors' slots. ``per_step`` is
the engine as it was, every step from Python. Traces must agree bit for bit where both read
``data.contact`` (same physics, same readout); from the sensors a step's sums add the same forces in
another order, so they agree to ``SUM_RTOL`` (on the bites here they came out identical). The impulse maps
sum the same per-step loads in other groups (a round of ``round_steps`` instead of a chunk of
``CHUNK_STEPS``), so they agree to rounding.
"""

from __future__ import annotations

from concurrent.futures import Future

import numpy as np
import pytest

from mjxbite import scene as scene_module
from mjxbite.engines import cpu
from mjxbite.engines.cpu import CpuEngine, CpuStepping, round_steps
from mjxbite.scene import SceneOptions, build_scene
from mjxbite.schema import Status
from mjxbite.trajectory import SHORT_TIMING, BiteParameters, plan_batch
from mjxbite.types import Batch

DT = 2e-3
BITES = [BiteParameters(90, 70, 90, 10), BiteParameters(100, 80, 80, 40)]
#: Impulse maps: the same float64 loads summed in rounds instead of chunks (measured 1.1e-15 relative).
MAP_RTOL = 1e-12
#: Force sums from the contact sensors, geom by geom, against data.contact's order.
SUM_RTOL = 1e-12
SUMS = ("force_mean_n", "force_sum_n", "soft_force_n", "bone_force_n", "lip_force_n", "lower_lip_force_n")
DEEP = BiteParameters(110, 100, 80, 40)  # the most contacts a geom: 6 (more than 2 slots hold)


def both(scene, plan) -> tuple[Batch, Batch]:
    return tuple(CpuEngine(workers=2, stepping=s).run(scene, plan) for s in CpuStepping)


def assert_same(batched: Batch, per_step: Batch, sum_rtol: float = 0.0) -> None:
    assert batched.status.tolist() == per_step.status.tolist(), (batched.messages, per_step.messages)
    assert batched.failed_step.tolist() == per_step.failed_step.tolist()
    assert batched.messages == per_step.messages
    for name in per_step.traces:
        if name in SUMS and sum_rtol:
            np.testing.assert_allclose(
                batched.traces[name], per_step.traces[name], rtol=sum_rtol, atol=1e-12, err_msg=name
            )
        else:
            np.testing.assert_array_equal(batched.traces[name], per_step.traces[name], err_msg=name)
    for name in per_step.maps:
        np.testing.assert_allclose(
            batched.maps[name], per_step.maps[name], rtol=MAP_RTOL, atol=0, err_msg=name
        )


@pytest.fixture(scope="module")
def rigid(head):
    return build_scene(head, SceneOptions(tier="rigid", timestep_s=DT, integrator="implicitfast"))


def test_whole_rigid_bites_agree_with_contacts_from_sensors(rigid, head):
    """Whole bites, contact included, all in the batch: the contacts come from the sensors."""
    plan = plan_batch(BITES, SHORT_TIMING, DT, max_insertion_depth_mm=head.max_insertion_depth_mm)
    batched, per_step = both(rigid, plan)
    assert batched.status.tolist() == [Status.OK, Status.OK]
    assert (batched.traces["contact_count"] > 0).any(axis=1).all()
    assert "contacts from sensors" in batched.device and "per_step" in per_step.device
    assert_same(batched, per_step, SUM_RTOL)


def test_rigid_contacts_that_overflow_the_slots_run_on_mjdata(head, monkeypatch):
    """Two slots a geom: the deep bite's rounds of more contacts (``test_contact_sensors`` shows they
    overflow) re-run on an MjData, where every contact is read, then go back to the batch."""
    monkeypatch.setattr(scene_module, "CONTACT_SENSOR_SLOTS", 2)
    scene = build_scene(head, SceneOptions(tier="rigid", timestep_s=DT, integrator="implicitfast"))
    plan = plan_batch([DEEP, BITES[0]], SHORT_TIMING, DT, max_insertion_depth_mm=head.max_insertion_depth_mm)
    batched, per_step = both(scene, plan)
    assert batched.status.tolist() == [Status.OK, Status.OK]
    assert per_step.traces["contact_count"][0].max() > 2
    assert_same(batched, per_step, SUM_RTOL)


def test_soft_head_onset_agrees_and_maps_to_rounding(head):
    """The soft head: trajectory 0 touches the lips at step ~300 (re-run on MjData, vertex loads), 1 not yet."""
    scene = build_scene(head, SceneOptions(tier="mocap", timestep_s=DT))
    plan = plan_batch(BITES, SHORT_TIMING, DT).select(nstep=420)
    batched, per_step = both(scene, plan)
    contact = batched.traces["contact_count"] > 0
    assert contact[0].sum() > round_steps(scene.model) and not contact[1].any()
    assert (batched.maps["vertex_impulse_n_s"][0] > 0).any()
    assert_same(batched, per_step)


def test_warning_in_a_batch_round_labels_the_trajectory_and_step(rigid):
    """A NaN ctrl (mjWARN_BADCTRL) in a contact-free round: the batch stops exactly that simulation."""
    steps = round_steps(rigid.model)  # contact starts at step ~770
    plan = plan_batch(BITES, SHORT_TIMING, DT).select(nstep=steps + 100)
    plan.jaw_target_rad = plan.jaw_target_rad.copy()
    bad = steps // 2 + 17
    plan.jaw_target_rad[1, bad] = np.nan  # C MuJoCo warns, zeroes every ctrl and goes on
    batched, per_step = both(rigid, plan)
    assert not batched.traces["contact_count"].any()  # every step ran in the batch
    assert batched.status.tolist() == [Status.OK, Status.WARNING]
    assert batched.failed_step.tolist() == [-1, bad]
    assert batched.messages[1] == f"MuJoCo warning mjWARN_BADCTRL at step {bad}"
    np.testing.assert_array_equal(batched.traces["phase"][1], plan.phase[1])  # phases kept after the stop
    assert_same(batched, per_step)


def test_a_last_round_of_one_step_runs(rigid):
    """A plan of ``k * round_steps + 1`` steps ends in a batch round of one step (it once raised)."""
    plan = plan_batch(BITES, SHORT_TIMING, DT).select(nstep=2 * round_steps(rigid.model) + 1)
    batched, per_step = both(rigid, plan)
    assert batched.status.tolist() == [Status.OK, Status.OK]
    assert_same(batched, per_step)


def test_two_groups_take_turns_with_overflows_and_a_warning(head, monkeypatch):
    """16 trajectories on 2 threads step in two groups that take turns in the batch (8 a thread), with
    MjData rounds (2 slots a geom: the deep bites overflow) and a warning in one of them."""
    _two_groups_agree(head, monkeypatch)


class _AtOnce:
    """An executor of one thread whose calls run at submit, as an idle stepper may start them."""

    def __init__(self, max_workers: int) -> None:
        pass

    def __enter__(self) -> _AtOnce:
        return self

    def __exit__(self, *exc) -> None:
        return None

    def submit(self, function, *args, **kwargs) -> Future:
        future: Future = Future()
        future.set_result(function(*args, **kwargs))
        return future


def test_a_batch_call_that_starts_at_once_keeps_its_start(head, monkeypatch):
    """A round's states and warning counts are taken before its call is handed to the stepper (an idle one
    runs it at once: taken after, the warning went unseen and an overflow re-ran from the round's end)."""
    executor = cpu.ThreadPoolExecutor
    monkeypatch.setattr(
        cpu,
        "ThreadPoolExecutor",
        lambda max_workers: _AtOnce(1) if max_workers == 1 else executor(max_workers),
    )
    _two_groups_agree(head, monkeypatch)


def _two_groups_agree(head, monkeypatch) -> None:
    monkeypatch.setattr(scene_module, "CONTACT_SENSOR_SLOTS", 2)
    scene = build_scene(head, SceneOptions(tier="rigid", timestep_s=DT, integrator="implicitfast"))
    bites = [DEEP, *BITES, BiteParameters(80, 50, 120, 0)] * 4
    plan = plan_batch(bites, SHORT_TIMING, DT, max_insertion_depth_mm=head.max_insertion_depth_mm)
    plan.jaw_target_rad = plan.jaw_target_rad.copy()
    plan.jaw_target_rad[13, 900] = np.nan  # in contact, in the second group
    batched, per_step = both(scene, plan)
    assert batched.status.tolist() == [Status.OK] * 13 + [Status.WARNING] + [Status.OK] * 2
    assert batched.failed_step[13] == 900
    assert_same(batched, per_step, SUM_RTOL)
