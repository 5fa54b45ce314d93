"""``readout.reduce_steps`` (many steps at once, the cpu engine's MjData rounds) is ``reduce_step`` of each
step, bit for bit: the float64 records and per-vertex loads are compared exactly, on steps of 8 contacts
and more (where numpy sums pairwise) as well as fewer."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from mjxbite.engines.base import apply_inputs, mjdata_contacts
from mjxbite.readout import (
    NREDUCED,
    ReadoutSpec,
    SensorLayout,
    StepContacts,
    Tissue,
    reduce_step,
    reduce_steps,
)
from mjxbite.scene import SceneOptions, build_scene, controls_for
from mjxbite.trajectory import SHORT_TIMING, BiteParameters, plan_batch

LAYOUT = SensorLayout(net_adr=0, jaw_adr=3, tip_pos_adr=5, kinetic_adr=4, nsensordata=8)
#: Geom 0 is the spoon, 1 bone, 2 a tissue proxy, 3 neither (an arm link); soft tissue is also flex 0.
SPEC = ReadoutSpec(
    sensors=LAYOUT,
    geom_tissue=np.array([Tissue.NONE, Tissue.BONE, Tissue.SOFT, Tissue.NONE], dtype=np.int8),
    spoon_geoms=np.array([0], dtype=np.int32),
    lip_zone_depth_m=0.012,
    surface=None,
)


def _concatenated(steps: list[StepContacts]) -> tuple[StepContacts, np.ndarray]:
    fields = {
        name: np.concatenate([getattr(s, name) for s in steps]) for name in StepContacts.__annotations__
    }
    step = np.repeat(np.arange(len(steps)), [len(s.normal_n) for s in steps])
    return StepContacts(**fields), step


def _random_step(rng: np.random.Generator, n: int) -> StepContacts:
    partner = rng.integers(-1, 4, size=n)  # -1: the flex, else a geom
    geom = np.stack([np.zeros(n, int), partner], axis=1)
    geom[rng.random(n) < 0.1] = [1, 3]  # not a spoon contact
    flex = np.stack([np.full(n, -1), np.where(partner < 0, 0, -1)], axis=1)
    return StepContacts(
        normal_n=rng.random(n) * 10.0 ** rng.uniform(-4, 2, n),
        dist_m=rng.uniform(-0.003, 0.001, n),
        pos_m=rng.uniform([-0.03, -0.02, -0.01], [0.0, 0.02, 0.01], (n, 3)),
        geom=geom,
        flex=flex,
        elem=np.full((n, 2), -1),
        vert=np.full((n, 2), -1),
    )


def test_many_steps_of_random_contacts_reduce_as_each_step():
    rng = np.random.default_rng(7)
    counts = [0, 3, 7, 8, 9, 16, 0, 1, 30, 12, 12, 5, 129]  # around numpy's 8-number pairwise threshold
    steps = [_random_step(rng, n) for n in counts]
    steps[4].normal_n[2] = np.nan  # one non-finite force: that step alone is not finite
    sensordata = rng.standard_normal((len(counts), LAYOUT.nsensordata))
    sensordata[6, 1] = np.inf
    contacts, step = _concatenated(steps)
    records, load = reduce_steps(contacts, step, sensordata, SPEC, None)
    assert records.shape == (len(counts), NREDUCED) and load.shape == (len(counts), 0)
    for t, one in enumerate(steps):
        np.testing.assert_array_equal(records[t], reduce_step(one, sensordata[t], SPEC, None)[0], err_msg=t)
    assert records[:, -1].tolist().count(0.0) == 2  # the NaN force and the infinite sensor


@pytest.fixture(scope="module")
def soft_window(head):
    """The soft head as the spoon reaches the lips (2 ms steps 290-420): up to ~23 contacts a step."""
    dt = 2e-3
    scene = build_scene(head, SceneOptions(tier="mocap", timestep_s=dt))
    plan = plan_batch([BiteParameters(90, 70, 90, 10)], SHORT_TIMING, dt).select(nstep=420)
    model = scene.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, scene.initial_state(), mujoco.mjtState.mjSTATE_FULLPHYSICS)
    controls = controls_for(scene, plan)
    contacts, sensordata, positions = [], [], []
    for t in range(plan.nstep):
        apply_inputs(scene, data, controls, 0, t)
        mujoco.mj_step(model, data)
        if t >= 290:
            contacts.append(mjdata_contacts(model, data))
            sensordata.append(data.sensordata.copy())
            positions.append(data.flexvert_xpos[: model.flex_vertnum[0]].copy())
    return scene, contacts, np.array(sensordata), np.array(positions)


def test_soft_head_steps_reduce_as_each_step_with_vertex_loads(soft_window):
    scene, steps, sensordata, positions = soft_window
    counts = np.array([len(s.normal_n) for s in steps])
    assert counts.max() >= 16 and (counts == 0).any(), counts  # pairwise sums and empty steps both run
    contacts, step = _concatenated(steps)
    records, load = reduce_steps(contacts, step, sensordata, scene.readout, positions)
    assert (load > 0).any()
    for t, one in enumerate(steps):
        want, want_load = reduce_step(one, sensordata[t], scene.readout, positions[t])
        np.testing.assert_array_equal(records[t], want, err_msg=t)
        np.testing.assert_array_equal(load[t], want_load, err_msg=t)
