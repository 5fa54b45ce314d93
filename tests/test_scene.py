"""mjxbite.scene: every tier builds and steps cleanly; readout addresses; spoon tracking; errors."""

from __future__ import annotations

import dataclasses
import warnings

import mujoco
import numpy as np
import pytest

from mjxbite.engines.base import reduce_mjdata
from mjxbite.metrics import step_traces
from mjxbite.readout import NREDUCED, Tissue
from mjxbite.scene import (
    JAW_SENSOR,
    KINETIC_SENSOR,
    NET_SENSOR,
    SPOON_SITE,
    SPOON_WELD_SOLREF,
    TIERS,
    TIP_POS_SENSOR,
    SceneError,
    SceneOptions,
    build_scene,
    controls_for,
)
from mjxbite.trajectory import BiteParameters, TrajectoryTiming, plan_batch
from mjxbite.types import SpoonKind, values

#: The rigid tier has no flex; implicitfast is its documented integrator (and MJX's).
TIER_OPTIONS = {
    "mocap": SceneOptions(tier="mocap"),
    "arm": SceneOptions(tier="arm"),
    "rigid": SceneOptions(tier="rigid", integrator="implicitfast"),
}
#: The kinematic spoon is welded with solref (tc, 1): a critically damped pull whose steady lag behind a
#: target moving at v is 2 tc v (2 mm at 0.1 m/s), plus one step of target motion (the tip sensor is read
#: before the step integrates). Bound: that, with 25% for the minimum-jerk profile's acceleration.
WELD_LAG_FACTOR = 1.25


def _build(head, tier: str, **kw):
    with warnings.catch_warnings():
        # Building a scene raises no warning either (the arm tier once attached its spoon with an
        # empty prefix, which MuJoCo warns about on every build).
        warnings.simplefilter("error")
        return build_scene(head, dataclasses.replace(TIER_OPTIONS[tier], **kw))


@pytest.fixture(
    scope="module", params=[(t, s) for t in sorted(TIERS) for s in values(SpoonKind)], ids="-".join
)
def tier_scene(request, head):
    """Every tier with every spoon (mjxbite.spoon.SPOONS)."""
    tier, spoon = request.param
    return _build(head, tier, spoon=spoon)


def test_every_tier_is_registered_here():
    assert set(TIER_OPTIONS) == set(TIERS), "add the new tier to TIER_OPTIONS"


def test_tier_holds_still_without_warnings(tier_scene):
    """Menagerie-style: step every scene 0.5 s (spoon held at its start pose); fail on any MuJoCo warning."""
    scene = tier_scene
    model = scene.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, scene.initial_state(), mujoco.mjtState.mjSTATE_FULLPHYSICS)
    plan = plan_batch([BiteParameters(90, 50, 90, 0)], TrajectoryTiming(), model.opt.timestep)
    controls = controls_for(scene, plan.select(nstep=1))
    data.ctrl[:] = controls.ctrl[0, 0]
    if scene.mocap_id is not None:
        data.mocap_pos[scene.mocap_id] = controls.mocap_pos[0, 0]
        data.mocap_quat[scene.mocap_id] = controls.mocap_quat[0, 0]
    mujoco.mj_forward(model, data)
    start = data.site(SPOON_SITE).xpos.copy()
    for _ in range(round(0.5 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    fired = {mujoco.mjtWarning(i).name: w.number for i, w in enumerate(data.warning) if w.number}
    assert not fired, f"{scene.tier}: MuJoCo warnings {fired}"
    assert np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all()
    assert np.isfinite(data.sensordata).all()
    assert data.ncon == 0, f"{scene.tier}: the spoon touches something at its start pose"
    # Held means held: the tip stays within a millimetre of its start pose (arm servos, or the weld).
    np.testing.assert_allclose(data.site(SPOON_SITE).xpos, start, atol=1e-3)
    np.testing.assert_allclose(start, plan.spoon_pos[0, 0], atol=1e-3)


def test_readout_spec_matches_model_sensors(tier_scene):
    model, spec = tier_scene.model, tier_scene.readout
    layout = spec.sensors
    sensor = {n: model.sensor(n) for n in (NET_SENSOR, JAW_SENSOR, TIP_POS_SENSOR, KINETIC_SENSOR)}
    assert layout.net_adr == sensor[NET_SENSOR].adr[0] and sensor[NET_SENSOR].dim[0] == 3
    assert layout.jaw_adr == sensor[JAW_SENSOR].adr[0] and sensor[JAW_SENSOR].dim[0] == 1
    assert layout.tip_pos_adr == sensor[TIP_POS_SENSOR].adr[0] and sensor[TIP_POS_SENSOR].dim[0] == 3
    assert layout.kinetic_adr == sensor[KINETIC_SENSOR].adr[0]
    assert layout.nsensordata == model.nsensordata
    # The addresses read what they claim: the jaw joint's qpos and the spoon tip's position.
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, tier_scene.initial_state(), mujoco.mjtState.mjSTATE_FULLPHYSICS)
    mujoco.mj_forward(model, data)
    jaw_q = data.qpos[model.jnt_qposadr[model.joint("jaw").id]]
    assert data.sensordata[layout.jaw_adr] == pytest.approx(jaw_q)
    tip = data.sensordata[layout.tip_pos_adr : layout.tip_pos_adr + 3]
    np.testing.assert_allclose(tip, data.site(SPOON_SITE).xpos)
    # Every head geom is soft tissue or bone; the spoon's are neither; a soft head has a surface.
    head_geoms = [g for g in range(model.ngeom) if g not in spec.spoon_geoms and model.geom_contype[g]]
    assert all(spec.geom_tissue[g] in (Tissue.SOFT, Tissue.BONE) for g in head_geoms)
    assert (spec.surface is not None) == tier_scene.has_flex
    if spec.surface is not None:
        assert spec.surface.nsurf == len(np.unique(spec.surface.triangles))
        assert (spec.surface.vertex_area_m2 > 0).all()


def test_mocap_spoon_follows_plan_in_free_air(head):
    """Settle and the approach up to 10 mm before the lips, at 0.2 m/s peak speed: no contact yet."""
    dt = 2e-3
    scene = _build(head, "mocap", timestep_s=dt)
    timing = TrajectoryTiming(settle_s=0.1, approach_speed_m_s=0.2, min_segment_s=0.1)
    plan = plan_batch([BiteParameters(90, 70, 90, 10)], timing, dt)
    n = int(np.argmax(plan.spoon_pos[0, :, 0] < 0.010))
    plan = plan.select(nstep=n)
    controls = controls_for(scene, plan)
    model = scene.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, scene.initial_state(), mujoco.mjtState.mjSTATE_FULLPHYSICS)
    records = np.empty((1, n, NREDUCED))
    for t in range(n):
        data.ctrl[:] = controls.ctrl[0, t]
        data.mocap_pos[scene.mocap_id] = controls.mocap_pos[0, t]
        data.mocap_quat[scene.mocap_id] = controls.mocap_quat[0, t]
        mujoco.mj_step(model, data)
        records[0, t] = reduce_mjdata(scene, data)[0]
    traces = step_traces(records, plan.spoon_pos, plan.phase)
    assert traces["contact_count"].max() == 0
    speed = np.linalg.norm(np.diff(plan.spoon_pos[0], axis=0), axis=1).max() / dt
    tc = SPOON_WELD_SOLREF[0]
    bound_mm = 1000 * WELD_LAG_FACTOR * speed * (2 * tc + dt)
    error = traces["spoon_error_mm"][0]
    assert error.max() < bound_mm, f"max tracking error {error.max():.2f} mm > {bound_mm:.2f} mm"
    # ... and it is a lag, not slack: at rest (settle) the spoon sits on its target.
    assert error[: plan.segment_end[0, 0]].max() < 0.05


def test_controls_for_shapes(head):
    dt = 2e-3
    plan = plan_batch(
        [BiteParameters(90, 50, 90, 0), BiteParameters(100, 60, 80, 20)], TrajectoryTiming(), dt
    )
    plan = plan.select(nstep=60)  # the arm tier solves IK per step: keep it short
    for tier in TIERS:
        scene = _build(head, tier, timestep_s=dt)
        c = controls_for(scene, plan)
        assert c.ctrl.shape == (2, 60, scene.model.nu) and c.batch_size == 2 and c.nstep == 60
        np.testing.assert_array_equal(c.ctrl[:, :, scene.jaw_actuator], plan.jaw_target_rad)
        if scene.mocap_id is None:
            assert c.mocap_pos is None and c.mocap_quat is None
            assert tier == "arm"
            # Servo targets start at the arm's home configuration (the start pose of every plan).
            home = scene.init_qpos[scene.arm_qpos_adr]
            np.testing.assert_allclose(
                c.ctrl[:, 0, scene.arm_actuators], np.broadcast_to(home, (2, 6)), atol=1e-3
            )
        else:
            assert c.mocap_pos.shape == (2, 60, 3) and c.mocap_quat.shape == (2, 60, 4)
            assert c.mocap_pos.dtype == np.float64
            np.testing.assert_array_equal(c.mocap_pos, plan.spoon_pos)


def test_unknown_tier_names_the_options(head):
    with pytest.raises(SceneError) as info:
        build_scene(head, SceneOptions(tier="soft"))
    assert "'soft'" in str(info.value) and all(t in str(info.value) for t in TIERS)


def test_unknown_integrator_and_solver_name_the_options(head):
    with pytest.raises(SceneError, match=r"'RK4'.*auto, discrete, Euler, implicitfast"):
        build_scene(head, SceneOptions(integrator="RK4"))
    with pytest.raises(SceneError, match=r"'PGS'.*CG, Newton"):
        build_scene(head, SceneOptions(solver="PGS"))


@pytest.mark.parametrize("tier", ["mocap", "arm"])
def test_implicitfast_with_flex_is_refused(head, tier):
    with pytest.raises(SceneError, match="flex"):
        build_scene(head, SceneOptions(tier=tier, integrator="implicitfast"))


@pytest.mark.parametrize(
    ("tier", "expected"),
    [("mocap", mujoco.mjtIntegrator.mjINT_DISCRETE), ("rigid", mujoco.mjtIntegrator.mjINT_IMPLICITFAST)],
)
def test_auto_integrator_is_discrete_for_flex_and_implicitfast_without(head, tier, expected):
    # implicitfast is what MJX-JAX runs: a rigid-tier config needs no integrator line to get the mjx engine.
    assert build_scene(head, SceneOptions(tier=tier)).model.opt.integrator == expected


def _vertex_masses(scene) -> np.ndarray:
    model = scene.model
    return model.body_mass[[model.body(f"head_{i}").id for i in range(scene.head_info["nvertex"])]]


def test_config_mass_distribution_keeps_the_heads_own_or_overrides_it(head, tmp_path):
    from mjxbite.config import default_config, with_overrides
    from mjxbite.head.build import SoftMaterial, write_head
    from mjxbite.head.material import with_material
    from mjxbite.head.skinning import TendonMaterial
    from mjxbite.scene import scene_from_config

    # "built" (the default) on the shipped head: the paper's even share.
    even = _vertex_masses(scene_from_config(default_config()))
    assert np.ptp(even) < 1e-12 and even.sum() == pytest.approx(5.0)
    # Overridden by the config ...
    volume = _vertex_masses(
        scene_from_config(with_overrides(default_config(), {"head.mass_distribution": "volume"}))
    )
    assert volume.sum() == pytest.approx(5.0) and volume.max() > 5 * volume.min()
    # ... or kept from a head folder built with it.
    folder = write_head(
        with_material(
            head, dataclasses.replace(SoftMaterial(), mass_distribution="volume"), TendonMaterial()
        ),
        tmp_path / "volume_head",
    )
    built = _vertex_masses(scene_from_config(with_overrides(default_config(), {"head.source": str(folder)})))
    np.testing.assert_allclose(built, volume, rtol=1e-6)


def test_scene_options_and_the_scene_config_section_agree():
    # The config's [scene] section is validated without MuJoCo and maps onto SceneOptions one to one
    # (scene_from_config): the same names and defaults, so neither can drift from the other.
    from mjxbite.config import SceneConfig

    config_fields = {f.name: f.default for f in dataclasses.fields(SceneConfig)}
    option_fields = {f.name: f.default for f in dataclasses.fields(SceneOptions)}
    assert config_fields == option_fields


def test_the_tissue_contact_time_constant_reaches_the_spoons_contacts(head):
    # The spoon pushed 15 mm into the closed lips: every spoon-flex contact carries the configured
    # solref and solimp, not an average with the spoon geom's own (MuJoCo's default), and the friction that the
    # larger of the two gave before (the tissue's).
    scene = _build(
        head, "mocap", tissue_contact_timeconst_s=0.01, tissue_contact_dmin=0.95, tissue_contact_dmax=0.99
    )
    model = scene.model
    data = mujoco.MjData(model)
    adr = model.jnt_qposadr[model.body("spoon").jntadr[0]]
    data.qpos[adr : adr + 7] = [-0.015, 0.0, 0.0, 0, 0, 0, 1]
    mujoco.mj_forward(model, data)
    flex_contacts = [c for c in data.contact[: data.ncon] if max(c.flex) >= 0]
    assert flex_contacts, "the spoon pushed into the lips touches no flex"
    for con in flex_contacts:
        np.testing.assert_allclose(con.solref, [0.01, 1.0])
        np.testing.assert_allclose(con.solimp, [0.95, 0.99, 0.001, 0.5, 2.0])
        assert con.friction[0] == pytest.approx(0.5)
    np.testing.assert_allclose(
        _build(head, "arm", tissue_contact_timeconst_s=0.01).model.flex_solref[0], [0.01, 1]
    )
    np.testing.assert_allclose(_build(head, "mocap").model.flex_solref[0], [0.02, 1.0])


def test_a_tissue_contact_faster_than_two_steps_or_on_the_rigid_tier_is_refused():
    # ... or one whose impedance falls with penetration
    from mjxbite.config import ConfigError, default_config, with_overrides

    cfg = default_config()
    with pytest.raises(ConfigError, match=r"scene\.tissue_contact_timeconst_s.*under twice the timestep"):
        with_overrides(cfg, {"scene.tissue_contact_timeconst_s": 0.0015})
    with pytest.raises(ConfigError, match=r"scene\.tissue_contact_timeconst_s.*rigid.*remove the key"):
        with_overrides(cfg, {"scene.tier": "rigid", "scene.tissue_contact_timeconst_s": 0.01})
    with pytest.raises(ConfigError, match=r"scene\.tissue_contact_dmax.*rigid"):
        with_overrides(cfg, {"scene.tier": "rigid", "scene.tissue_contact_dmax": 0.97})
    with pytest.raises(ConfigError, match=r"scene\.tissue_contact_dmin.*exceeds"):
        with_overrides(cfg, {"scene.tissue_contact_dmin": 0.995})


def test_the_kinetic_energy_sensor_reads_the_state_it_was_given(head):
    # The readout's blow-up check reads this sensor, and mujoco.batch's threads reuse their MjData from
    # one trajectory to the next: after a fast one, the next must not report the old energy.
    model = _build(head, "mocap").model
    adr = model.sensor_adr[model.sensor(KINETIC_SENSOR).id]
    spoon_dof = model.jnt_dofadr[model.body("spoon").jntadr[0]]
    used = mujoco.MjData(model)
    used.qvel[spoon_dof : spoon_dof + 3] = [5.0, 0.0, 0.0]
    mujoco.mj_step(model, used)
    assert used.sensordata[adr] > 1.0
    fresh = mujoco.MjData(model)
    integration = mujoco.mjtState.mjSTATE_INTEGRATION
    state = np.empty(mujoco.mj_stateSize(model, integration))
    mujoco.mj_getState(model, fresh, state, integration)
    mujoco.mj_setState(model, used, state, integration)
    mujoco.mj_step(model, used)
    mujoco.mj_step(model, fresh)
    assert used.sensordata[adr] == pytest.approx(fresh.sensordata[adr], abs=1e-9)
