"""The contact-sensor readout of a scene without a flex (``scene.ContactSensorModel``).

The twin model carries one contact sensor per head geom: it must step exactly as the scene's own model,
and its slots must give every step the record ``readout.reduce_step`` gives from ``data.contact`` (the same
numbers summed in another order: counts and extremes exactly, sums to ``SUM_RTOL``), or flag the step where
a sensor found more contacts than it lists.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from mjxbite import scene as scene_module
from mjxbite.engines.base import apply_inputs, reduce_mjdata
from mjxbite.readout import REDUCED, Tissue, contact_sensor_records
from mjxbite.scene import SceneOptions, build_scene, controls_for
from mjxbite.trajectory import SHORT_TIMING, BiteParameters, plan_batch

DT = 2e-3
#: A sum over a step's contacts in the sensors' order (geom by geom) against data.contact's order.
SUM_RTOL = 1e-12
SUMS = ("force_mean_n", "force_sum_n", "soft_force_n", "bone_force_n", "lip_force_n", "lower_lip_force_n")
#: The deepest bite of the grid: the most contacts a geom.
DEEP = BiteParameters(110, 100, 80, 40)


@pytest.fixture(scope="module")
def rigid(head):
    return build_scene(head, SceneOptions(tier="rigid", timestep_s=DT, integrator="implicitfast"))


def _step_both(scene, model, bite, head):
    """Every step of ``bite`` on the scene's model and on ``model``: the scene's records (reduce_step),
    the twin's sensordata, and the largest difference in qpos between the two."""
    plan = plan_batch([bite], SHORT_TIMING, DT, max_insertion_depth_mm=head.max_insertion_depth_mm)
    controls = controls_for(scene, plan)
    own, twin = mujoco.MjData(scene.model), mujoco.MjData(model)
    records, sensordata, qpos_gap = [], [], 0.0
    for t in range(int(plan.length[0])):
        for data, m in ((own, scene.model), (twin, model)):
            apply_inputs(scene, data, controls, 0, t)
            mujoco.mj_step(m, data)
        qpos_gap = max(qpos_gap, float(np.abs(own.qpos - twin.qpos).max()))
        records.append(reduce_mjdata(scene, own)[0])
        sensordata.append(twin.sensordata.copy())
    return np.array(records), np.array(sensordata), qpos_gap


def _assert_records_agree(got: np.ndarray, want: np.ndarray) -> None:
    sums = [REDUCED[name] for name in SUMS]
    exact = [i for i in range(want.shape[1]) if i not in sums]
    np.testing.assert_array_equal(got[:, exact], want[:, exact])
    np.testing.assert_allclose(got[:, sums], want[:, sums], rtol=SUM_RTOL, atol=1e-12)


def test_only_a_scene_without_a_flex_has_the_twin(rigid, head):
    twin = rigid.contact_sensor_model
    assert twin is not None
    sensors = twin.sensors
    assert len(sensors.tissue) == int((rigid.readout.geom_tissue != int(Tissue.NONE)).sum())
    assert twin.model.nsensordata == rigid.model.nsensordata + len(sensors.tissue) * sensors.dim
    assert build_scene(head, SceneOptions(tier="mocap", timestep_s=DT)).contact_sensor_model is None


def test_twin_steps_exactly_as_the_scene_and_its_slots_give_every_record(rigid, head):
    records, sensordata, qpos_gap = _step_both(rigid, rigid.contact_sensor_model.model, DEEP, head)
    assert qpos_gap == 0.0
    got, fits = contact_sensor_records(sensordata, rigid.readout, rigid.contact_sensor_model.sensors)
    assert fits.all()
    contact = records[:, REDUCED["contact_count"]] > 0
    assert contact.mean() > 0.2 and records[:, REDUCED["contact_count"]].max() >= 4
    _assert_records_agree(got, records)


def test_a_step_with_more_contacts_than_slots_is_flagged(head, monkeypatch):
    """Two slots a geom: the steps whose geoms touch at most twice still agree, the others are flagged."""
    monkeypatch.setattr(scene_module, "CONTACT_SENSOR_SLOTS", 2)
    scene = build_scene(head, SceneOptions(tier="rigid", timestep_s=DT, integrator="implicitfast"))
    twin = scene.contact_sensor_model
    assert twin.sensors.slots == 2
    records, sensordata, qpos_gap = _step_both(scene, twin.model, DEEP, head)
    assert qpos_gap == 0.0
    got, fits = contact_sensor_records(sensordata, scene.readout, twin.sensors)
    assert 0 < (~fits).sum() < (records[:, REDUCED["contact_count"]] > 0).sum()
    _assert_records_agree(got[fits], records[fits])


def test_a_contact_at_the_margin_is_read_whole(rigid):
    """A listed contact at a distance of 0 may be outside the contact problem (MuJoCo excludes it, the
    sensor lists it with no force): its step does not fit; one inside fits and is counted."""
    sensors = rigid.contact_sensor_model.sensors
    sensordata = np.zeros((2, rigid.contact_sensor_model.model.nsensordata))
    slots = sensors.blocks(sensordata)  # a view: writing it writes sensordata
    slots[:, 0, 0, :] = [1.0, 2.5, 0.1, 0.0, -1e-3, 0.0, 0.0, 0.01]  # found, force, dist, pos
    slots[1, 0, 0, 4] = 0.0
    records, fits = contact_sensor_records(sensordata, rigid.readout, sensors)
    assert fits.tolist() == [True, False]
    assert records[0, REDUCED["contact_count"]] == 1 and records[0, REDUCED["force_sum_n"]] == 2.5
    assert records[0, REDUCED["min_contact_dist_m"]] == -1e-3
