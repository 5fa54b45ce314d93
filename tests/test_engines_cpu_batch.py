"""The cpu engine's two steppings (``mjxbite.engines.cpu.CpuStepping``) give the same bites.

``batch`` steps contact-free rounds in ``mujoco.batch`` and re-runs a round that touched the head on an
``MjData``; ``per_step`` is the engine as it was, every step from Python. Traces must agree bit for bit
(same physics, same readout); the impulse maps sum the same per-step loads in other groups (a round of
``round_steps`` instead of a chunk of ``CHUNK_STEPS``), so they agree to rounding.
"""

from __future__ import annotations

import numpy as np
import pytest

from mjxbite.engines.cpu import CpuEngine, CpuStepping, round_steps
from mjxbite.scene import SceneOptions, build_scene
from mjxbite.schema import Status
from mjxbite.trajectory import SHORT_TIMING, BiteParameters, plan_batch
from mjxbite.types import Batch

DT = 2e-3
BITES = [BiteParameters(90, 70, 90, 10), BiteParameters(100, 80, 80, 40)]
#: Impulse maps: the same float64 loads summed in rounds instead of chunks (measured 1.1e-15 relative).
MAP_RTOL = 1e-12


def both(scene, plan) -> tuple[Batch, Batch]:
    return tuple(CpuEngine(workers=2, stepping=s).run(scene, plan) for s in CpuStepping)


def assert_same(batched: Batch, per_step: Batch) -> None:
    assert batched.status.tolist() == per_step.status.tolist(), (batched.messages, per_step.messages)
    assert batched.failed_step.tolist() == per_step.failed_step.tolist()
    assert batched.messages == per_step.messages
    for name in per_step.traces:
        np.testing.assert_array_equal(batched.traces[name], per_step.traces[name], err_msg=name)
    for name in per_step.maps:
        np.testing.assert_allclose(
            batched.maps[name], per_step.maps[name], rtol=MAP_RTOL, atol=0, err_msg=name
        )


@pytest.fixture(scope="module")
def rigid(head):
    return build_scene(head, SceneOptions(tier="rigid", timestep_s=DT, integrator="implicitfast"))


def test_whole_rigid_bites_agree_bit_for_bit(rigid, head):
    """Whole bites: contact-free approach in the batch, the bite on MjData, the exit back in the batch."""
    plan = plan_batch(BITES, SHORT_TIMING, DT, max_insertion_depth_mm=head.max_insertion_depth_mm)
    batched, per_step = both(rigid, plan)
    assert batched.status.tolist() == [Status.OK, Status.OK]
    contact = batched.traces["contact_count"] > 0
    # Contact starts and ends inside the bite: both paths and both switches run (bite 0 returns to the
    # batch after a round that ends contact-free on MjData).
    steps = round_steps(rigid.model)
    assert contact.any(axis=1).all() and not contact[:, : steps * 2].any()
    assert not contact[0, -steps * 2 :].any()
    assert "batch" in batched.device and "per_step" in per_step.device
    assert_same(batched, per_step)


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
    steps = round_steps(rigid.model)
    plan = plan_batch(BITES, SHORT_TIMING, DT).select(nstep=3 * steps)
    plan.jaw_target_rad = plan.jaw_target_rad.copy()
    bad = steps + 17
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
