"""The model MuJoCo Warp runs (``mjxbite.engines.warp.device_model``), on Warp's CPU device.

A contact sensor of MuJoCo Warp matches at most ``Option.contact_sensor_maxmatch`` contacts (64 by
default) and flags the rest as an overflow; C MuJoCo sums them all. The spoon's net-force sensor on a
3,950-vertex head matched more than 64 on an H200, and every bite came out OVERFLOW.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

#: 100 spheres under one plate: 100 contacts for the plate's one net-force sensor.
GRID = 10
SPHERES = "".join(
    f'<geom type="sphere" size="0.004" pos="{0.01 * i} {0.01 * j} 0"/>'
    for i in range(GRID)
    for j in range(GRID)
)
XML = f"""
<mujoco>
  <worldbody>
    {SPHERES}
    <body name="plate" pos="0.045 0.045 0.0085">
      <freejoint/>
      <geom type="box" size="0.06 0.06 0.005" mass="0.1"/>
    </body>
  </worldbody>
  <sensor><contact body1="plate" data="force" reduce="netforce" num="1"/></sensor>
</mujoco>
"""


def test_net_force_sensor_sums_every_contact_as_c_mujoco():
    pytest.importorskip("mujoco_warp")
    import mujoco_warp as mjw
    import warp as wp

    from mjxbite.engines.warp import device_model, quiet_warp

    model = mujoco.MjModel.from_xml_string(XML)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert data.ncon == GRID * GRID
    quiet_warp()
    with wp.ScopedDevice("cpu"):
        m = device_model(model, nconmax=256)
        d = mjw.put_data(model, data, nworld=1, nconmax=256, njmax=1024)
        mjw.forward(m, d)
        assert int(d.nacon.numpy()[0]) == GRID * GRID
        assert int(d.overflow.numpy()[0]) == 0  # no buffer, the sensor's matches included, overflowed
        # float32 on the device against float64 here; the normal force (~1.1 N) to 1e-4
        np.testing.assert_allclose(d.sensordata.numpy()[0], data.sensordata, rtol=1e-4, atol=2e-5)


#: A free body carrying a hinged arm: a mass matrix with off-diagonal terms between the dofs.
ARM_XML = """
<mujoco>
  <worldbody>
    <body name="base" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.05 0.03 0.02" mass="0.4"/>
      <body name="arm" pos="0.05 0 0">
        <joint name="hinge" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.01" mass="0.2"/>
      </body>
    </body>
  </worldbody>
  <sensor><e_kinetic/></sensor>
</mujoco>
"""


def test_kinetic_energy_reduced_by_the_engine_equals_c_mujocos_sensor():
    """The engine reduces 0.5 qvel (M qvel) itself: MuJoCo Warp's own sensor compiles one tile module
    per head size, for minutes on a fine head (engines/warp.py), so the device model turns it off."""
    pytest.importorskip("mujoco_warp")
    import mujoco_warp as mjw
    import warp as wp

    from mjxbite.engines import warp_kernels as wk
    from mjxbite.engines.warp import device_model, quiet_warp

    model = mujoco.MjModel.from_xml_string(ARM_XML)
    data = mujoco.MjData(model)
    data.qvel[:] = [0.3, -0.2, 0.1, 1.5, -0.7, 0.4, 2.0]
    mujoco.mj_forward(model, data)
    assert data.sensordata[0] > 0.01
    quiet_warp()
    with wp.ScopedDevice("cpu"):
        m = device_model(model, nconmax=8)
        assert not m.sensor_e_kinetic
        d = mjw.put_data(model, data, nworld=1, nconmax=8, njmax=32)
        mjw.forward(m, d)
        acc = wp.zeros((1, wk.NACC), dtype=float)
        wk.reduce_kinetic_energy(m, d, wp.zeros((1, model.nv), dtype=float), acc)
        # float32 on the device against float64 here
        np.testing.assert_allclose(acc.numpy()[0, wk.A_KINETIC], data.sensordata[0], rtol=1e-5)
