"""Tests of mjxbite.robot: the xArm-6 description, the MjSpec builder, differential IK, servo tracking."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from mjxbite.robot import (
    ROBOTS,
    XARM6,
    ArmDescription,
    UnknownRobotError,
    actuator_ids,
    build_arm_spec,
    get_robot,
    home_configuration,
    joint_qpos_adr,
    servo_targets,
    solve_batch,
    solve_joint_trajectory,
)

SHARED_XARM6 = Path(__file__).parents[1] / ".." / "shared" / "assets" / "xarm6"

# Published numbers (UFACTORY xarm6.urdf), typed in independently of mjxbite/robot/xarm6.py.
PUBLISHED_RANGES = [
    (-6.283185307179586, 6.283185307179586),
    (-2.059, 2.0944),
    (-3.927, 0.19198),
    (-6.283185307179586, 6.283185307179586),
    (-1.69297, 3.141592653589793),
    (-6.283185307179586, 6.283185307179586),
]
PUBLISHED_TORQUE = [50.0, 50.0, 32.0, 32.0, 32.0, 20.0]
PUBLISHED_MASS = {
    "link_base": 2.7,
    "link1": 2.3814,
    "link2": 2.2675,
    "link3": 1.875,
    "link4": 1.3192,
    "link5": 1.33854,
    "link6": 0.17,
}
# Flange (link6 origin) at q = 0 from the URDF chain: x = 0.0535 + 0.0775 + 0.076, z = 0.267 + 0.2845 -
# 0.3425 - 0.097.
FLANGE_AT_ZERO = np.array([0.207, 0.0, 0.112])

DT = 0.001
# Flange pointing forward (+x world), its x axis pointing down: a feeding-like pose.
FORWARD_QUAT = np.array([np.sqrt(0.5), 0.0, np.sqrt(0.5), 0.0])


def _model(integrator: int = mujoco.mjtIntegrator.mjINT_EULER, **kwargs) -> mujoco.MjModel:
    spec = build_arm_spec(XARM6, **kwargs)
    spec.option.timestep = DT
    spec.option.integrator = integrator
    return spec.compile()


def _line(n_steps: int = 1001, speed: float = 0.1, start=(0.30, 0.0, 0.30), direction=(1.0, 0.0, 0.0)):
    """A straight line at constant speed: 100 mm at 0.1 m/s over 1 s with 1 ms steps."""
    s = np.arange(n_steps) * DT * speed
    pos = np.asarray(start) + np.outer(s, direction)
    return pos, np.tile(FORWARD_QUAT, (n_steps, 1))


def test_spec_compiles_without_warnings(capfd):
    model = _model()
    data = mujoco.MjData(model)
    mujoco.mj_resetData(model, data)
    data.ctrl[:] = XARM6.home_qpos
    for _ in range(200):
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning), [w.number for w in data.warning]
    assert "warning" not in capfd.readouterr().err.lower()
    assert model.ngeom > 0 and model.nmesh == 0
    assert not model.neq, "no equality constraints (MJX compatibility)"
    g = mujoco.mjtGeom
    allowed = {int(g.mjGEOM_CAPSULE), int(g.mjGEOM_BOX), int(g.mjGEOM_SPHERE), int(g.mjGEOM_CYLINDER)}
    assert set(model.geom_type.tolist()) <= allowed


def test_joints_are_six_hinges_with_published_ranges():
    model = _model()
    assert model.njnt == 6
    assert (model.jnt_type == mujoco.mjtJoint.mjJNT_HINGE).all()
    assert model.jnt_limited.all()
    np.testing.assert_allclose(model.jnt_range, PUBLISHED_RANGES, atol=1e-12)
    assert [model.joint(i).name for i in range(6)] == [f"joint{i}" for i in range(1, 7)]


def test_masses_match_published():
    model = _model()
    for name, mass in PUBLISHED_MASS.items():
        assert model.body(name).mass[0] == pytest.approx(mass, abs=1e-12)
    assert model.body_mass.sum() == pytest.approx(sum(PUBLISHED_MASS.values()), abs=1e-9)
    assert XARM6.total_mass == pytest.approx(12.05164, abs=1e-9)


def test_forward_kinematics_at_zero():
    model = _model()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    np.testing.assert_allclose(data.site("flange").xpos, FLANGE_AT_ZERO, atol=1e-3)
    np.testing.assert_allclose(data.site("flange").xpos, FLANGE_AT_ZERO, atol=1e-5)  # 1.5708 vs pi/2
    # flange +z points down at q = 0
    np.testing.assert_allclose(data.site("flange").xmat.reshape(3, 3)[:, 2], [0, 0, -1], atol=1e-4)


@pytest.mark.shared
@pytest.mark.skipif(not SHARED_XARM6.is_dir(), reason=f"official xArm-6 assets not found at {SHARED_XARM6}")
def test_parity_with_official_mjcf():
    ours = _model()
    ref = mujoco.MjModel.from_xml_path(str(SHARED_XARM6 / "xarm6_converted.xml"))
    d_ours, d_ref = mujoco.MjData(ours), mujoco.MjData(ref)
    rng = np.random.default_rng(42)
    names = ["link_base"] + [f"link{i}" for i in range(1, 7)]
    for _ in range(50):
        q = rng.uniform(ours.jnt_range[:, 0], ours.jnt_range[:, 1])
        d_ours.qpos[:] = q
        d_ref.qpos[:] = q
        mujoco.mj_kinematics(ours, d_ours)
        mujoco.mj_kinematics(ref, d_ref)
        for n in names:
            np.testing.assert_allclose(d_ours.body(n).xpos, d_ref.body(n).xpos, atol=1e-6)
            np.testing.assert_allclose(d_ours.body(n).xipos, d_ref.body(n).xipos, atol=1e-6)
    # inertials: the official MJCF diagonalised the same URDF tensors
    for n in names:
        np.testing.assert_allclose(ours.body(n).inertia, ref.body(n).inertia, rtol=1e-4, atol=1e-9)
    np.testing.assert_allclose(ours.jnt_actfrcrange, ref.jnt_actfrcrange)


@pytest.mark.shared
@pytest.mark.skipif(not SHARED_XARM6.is_dir(), reason=f"official xArm-6 assets not found at {SHARED_XARM6}")
def test_visual_meshes_are_visual_only():
    model = _model(mesh_dir=SHARED_XARM6 / "assets", prefix="r_")
    mesh_geoms = np.flatnonzero(model.geom_type == mujoco.mjtGeom.mjGEOM_MESH)
    assert mesh_geoms.size == 7 and model.nmesh == 7
    assert (model.geom_contype[mesh_geoms] == 0).all() and (model.geom_conaffinity[mesh_geoms] == 0).all()
    assert (model.geom_group[mesh_geoms] == 1).all()
    assert model.site("r_flange").id >= 0
    assert model.body_mass.sum() == pytest.approx(XARM6.total_mass)


def test_actuators_are_position_servos_with_torque_limits():
    model = _model()
    assert model.nu == 6
    np.testing.assert_array_equal(model.actuator_forcelimited, 1)
    np.testing.assert_allclose(model.actuator_forcerange[:, 1], PUBLISHED_TORQUE)
    np.testing.assert_allclose(model.actuator_forcerange[:, 0], -np.array(PUBLISHED_TORQUE))
    np.testing.assert_allclose(model.jnt_actfrcrange[:, 1], PUBLISHED_TORQUE)
    np.testing.assert_allclose(model.actuator_ctrlrange, PUBLISHED_RANGES, atol=1e-12)
    kp = np.array([j.kp for j in XARM6.joints])
    np.testing.assert_allclose(model.actuator_gainprm[:, 0], kp)
    np.testing.assert_allclose(model.actuator_biasprm[:, 1], -kp)


def test_collision_off_by_default_and_on_request():
    model = _model()
    assert (model.geom_contype == 0).all() and (model.geom_conaffinity == 0).all()
    model = _model(collide=True, collision_bits=4)
    assert (model.geom_contype == 4).all() and (model.geom_conaffinity == 4).all()


def test_attach_tool_spec_at_flange_site():
    """The recommended way: build the tool as its own spec and attach it at the flange site."""
    arm = build_arm_spec(XARM6)
    tool = mujoco.MjSpec()
    spoon = tool.worldbody.add_body(name="spoon")
    spoon.gravcomp = 1.0  # the controller knows its payload
    spoon.add_geom(
        type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=[0, 0, 0, 0, 0, 0.15], size=[0.004, 0, 0], mass=0.04
    )
    spoon.add_site(name="tip", pos=[0, 0, 0.15])
    arm.attach(tool, site=arm.site("flange"), prefix="spoon_")
    model = arm.compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    np.testing.assert_allclose(data.site("spoon_tip").xpos, FLANGE_AT_ZERO - [0, 0, 0.15], atol=1e-5)
    assert model.body("spoon_spoon").parentid[0] == model.body(XARM6.flange_body).id


def test_unknown_robot_lists_known_names():
    assert get_robot("xarm6") is XARM6
    with pytest.raises(KeyError) as info:
        get_robot("ur5e")
    assert isinstance(info.value, UnknownRobotError)
    msg = str(info.value)
    assert "ur5e" in msg and all(name in msg for name in ROBOTS)


def test_attach_tool_to_flange_and_prefix_into_scene():
    """A tool goes on the flange body; the arm spec attaches into a scene under a prefix."""
    arm = build_arm_spec(XARM6)
    tool = arm.body(XARM6.flange_body).add_body(name="tool", pos=[0, 0, 0.05])
    tool.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[0.005, 0.05, 0], mass=0.05)
    tool.add_site(name="tool_tip", pos=[0, 0, 0.05])
    scene = mujoco.MjSpec()  # degree=True by default: the arm's radians must survive the attach
    frame = scene.worldbody.add_frame(pos=[0.1, 0.2, 0.0])
    frame.attach_body(arm.worldbody.first_body(), "left_", "")
    model = scene.compile()
    np.testing.assert_allclose(model.joint("left_joint2").range, PUBLISHED_RANGES[1], atol=1e-12)
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    np.testing.assert_allclose(data.site("left_flange").xpos, FLANGE_AT_ZERO + [0.1, 0.2, 0.0], atol=1e-5)
    np.testing.assert_allclose(data.site("left_tool_tip").xpos, FLANGE_AT_ZERO + [0.1, 0.2, -0.1], atol=1e-4)


def test_ik_tracks_straight_line():
    model = _model()
    data = mujoco.MjData(model)
    pos, quat = _line()
    q0, pe0, re0 = home_configuration(model, "flange", pos[0], quat[0])
    assert pe0 < 1e-6 and re0 < 1e-5
    q, pos_err, rot_err = solve_joint_trajectory(model, data, "flange", pos, quat, q0)
    assert q.shape == (len(pos), 6)
    assert pos_err.max() < 1e-3 and rot_err.max() < np.deg2rad(1.0)
    assert pos_err.max() < 1e-5  # in practice: converged
    assert ((q >= model.jnt_range[:, 0]) & (q <= model.jnt_range[:, 1])).all()
    assert np.abs(np.diff(q, axis=0)).max() < 0.01  # continuous (warm start), no branch flips


def test_ik_respects_joint_limits_when_target_unreachable():
    model = _model()
    data = mujoco.MjData(model)
    target = np.array([[1.5, 0.0, 0.3]])  # out of reach (~0.7 m)
    q, pos_err, _ = solve_joint_trajectory(
        model, data, "flange", target, FORWARD_QUAT[None], np.array(XARM6.home_qpos)
    )
    assert pos_err[0] > 0.5
    assert ((q >= model.jnt_range[:, 0] - 1e-12) & (q <= model.jnt_range[:, 1] + 1e-12)).all()


def test_solve_batch_stride_error_is_small():
    model = _model()
    data = mujoco.MjData(model)
    lines = [_line(start=(0.30, y, 0.30), direction=(1.0, 0.3, -0.2)) for y in (-0.05, 0.05)]
    pos = np.stack([p for p, _ in lines])
    quat = np.stack([r for _, r in lines])
    q0 = np.stack(
        [home_configuration(model, "flange", p[0], r[0])[0] for p, r in zip(pos, quat, strict=True)]
    )
    q1, pe1, re1 = solve_batch(model, data, "flange", pos, quat, q0, stride=1)
    q10, pe10, re10 = solve_batch(model, data, "flange", pos, quat, q0, stride=10)
    assert q10.shape == (2, pos.shape[1], 6) and pe10.shape == (2, pos.shape[1])
    assert pe1.max() < 1e-5
    assert pe10.max() < 1e-5 and re10.max() < 1e-4  # interpolation costs < 10 um at stride 10
    np.testing.assert_allclose(q10[:, ::10], q1[:, ::10], atol=1e-5)


@pytest.mark.parametrize(
    "integrator",
    [mujoco.mjtIntegrator.mjINT_EULER, mujoco.mjtIntegrator.mjINT_IMPLICITFAST],
    ids=["euler", "implicitfast"],
)
def test_closed_loop_servo_tracking(integrator):
    """Servos following the IK joint trajectory with gravity on: the error users see.

    Measured: ~2.2 mm for the plain trajectory (the servo lag (kv + damping)/kp = 20.5 ms at 0.1 m/s)
    and < 0.6 mm with the velocity feed-forward of servo_targets (0.2 mm after the start transient).
    """
    model = _model(integrator)
    assert model.opt.gravity[2] < -9
    data = mujoco.MjData(model)
    pos, quat = _line()
    q0, _, _ = home_configuration(model, "flange", pos[0], quat[0])
    q, _, _ = solve_joint_trajectory(model, data, "flange", pos, quat, q0)
    qadr, act = joint_qpos_adr(model, XARM6), actuator_ids(model, XARM6)
    errors = {}
    for ff in (False, True):
        ctrl = servo_targets(q, DT, XARM6, feedforward=ff)
        mujoco.mj_resetData(model, data)
        data.qpos[qadr] = q[0]
        err = np.empty(len(q) - 1)
        for t in range(len(q) - 1):
            data.ctrl[act] = ctrl[t]
            mujoco.mj_step(model, data)
            err[t] = np.linalg.norm(data.site("flange").xpos - pos[t + 1])
        errors[ff] = err
        assert np.isfinite(data.qpos).all()
    assert errors[False].max() < 3e-3
    assert errors[True].max() < 1e-3
    assert errors[True][200:].max() < 0.4e-3


def test_another_arm_is_just_data():
    """A two-link planar arm built by the same code: nothing is xArm-specific."""
    from mjxbite.robot import Inertial, Joint, Link, Primitive

    inertial = Inertial(mass=1.0, com=(0.1, 0, 0), diaginertia=(1e-3, 1e-2, 1e-2))
    arm = ArmDescription(
        name="planar2",
        flange_body="l2",
        flange_pos=(0.2, 0, 0),
        links=tuple(
            Link(
                name=f"l{i}",
                pos=(0.2 * (i - 1), 0, 0),
                joint=Joint(
                    name=f"j{i}", range=(-2.0, 2.0), torque_limit=10.0, kp=100.0, kv=5.0, axis=(0, 1, 0)
                ),
                inertial=inertial,
                primitives=(Primitive("capsule", (0.02,), fromto=(0, 0, 0, 0.2, 0, 0)),),
            )
            for i in (1, 2)
        ),
    )
    model = build_arm_spec(arm, prefix="p_").compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    np.testing.assert_allclose(data.site("p_flange").xpos, [0.4, 0, 0])
    assert model.nu == 2 and model.actuator("p_j1_servo").id == 0


def test_model_is_accepted_by_mjx():
    mjx = pytest.importorskip("mujoco.mjx", reason="mujoco-mjx not installed")
    model = _model(mujoco.mjtIntegrator.mjINT_IMPLICITFAST, collide=True)
    mjx.put_model(model)
