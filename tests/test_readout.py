"""The readout stage: every spoon-head contact counted, soft tissue and bone apart, per-vertex loads.

The deep-bite test holds the CPU engine's traces to sums taken directly over C MuJoCo's ``data.contact``
with ``mj_contactForce`` at every step of a deep bite's entry, which makes more contacts than the old
32-slot sensor kept and reaches bone; the device test holds MuJoCo Warp's kernels to the host reduction
on the same C MuJoCo state.
"""

from __future__ import annotations

import copy

import mujoco
import numpy as np
import pytest

from mjxbite.config import default_config
from mjxbite.engines.base import apply_inputs, reduce_mjdata
from mjxbite.engines.cpu import CpuEngine
from mjxbite.readout import REDUCED, Tissue, build_surface_map, contact_vertex_weights
from mjxbite.scene import controls_for, scene_from_config
from mjxbite.schema import Phase, Status
from mjxbite.trajectory import plan_batch

#: Traces are float32; sums over ~60 contacts of float64 forces agree to float32 rounding.
TRACE_RTOL = 1e-5
TRACE_ATOL_N = 1e-4


def test_surface_weights_follow_the_nearest_triangle():
    # Two triangles of a unit square at z = 0 and a vertex above it (an element of four vertices).
    rest = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, -1.0]], dtype=float)
    tris = np.array([[0, 1, 2], [0, 2, 3]])
    surface = build_surface_map(tris, np.array([[0, 1, 2, 4], [0, 2, 3, 4]]), rest)
    assert surface.nsurf == 4 and surface.vertex_slot[4] == -1
    assert surface.vertex_area_m2.sum() == pytest.approx(1.0)
    points = np.array([[0.9, 0.2, 0.001], [0.1, 0.9, -0.002], [0.0, 0.0, 0.0], [2.0, 2.0, 0.0]])
    cand = surface.elem_candidates[[0, 0, 1, 1]]
    slots, weights = contact_vertex_weights(points, cand, surface, rest)
    np.testing.assert_allclose(weights.sum(axis=1), 1.0)
    assert (weights >= 0).all()
    # (0.9, 0.2) lies in triangle 0 = (0, 1, 2): weights (0.1, 0.7, 0.2).
    np.testing.assert_allclose(weights[0], [0.1, 0.7, 0.2], atol=1e-9)
    assert sorted(slots[1][weights[1] > 1e-9].tolist()) == [0, 2, 3]  # the other triangle
    assert weights[2][slots[2] == 0] == pytest.approx(1.0)  # on a vertex: all of it there
    # Outside the surface: clipped to the nearest corner, still a unit of force.
    assert weights[3][slots[3] == 2] == pytest.approx(1.0)
    # An interior vertex borrows the triangles of the nearest surface vertex.
    assert (surface.vert_candidates[4] >= 0).any()


#: The deep bite's first steps, the settle and most of the entry (of 9450): the lips are touched from step
#: 2620, more than 32 contacts form from 2985 and the bowl reaches the maxilla at 3198 (measured), so the
#: window holds every kind of contact the readout tells apart, at a third of the whole bite's cost.
DEEP_BITE_STEPS = 3500


@pytest.fixture(scope="module")
def deep_bite():
    """110/90/90/10 (default timing, dt 1 ms): the bowl reaches the maxilla and > 32 contacts form."""
    cfg = default_config()
    scene = scene_from_config(cfg)
    plan = plan_batch(
        np.array([[110.0, 90.0, 90.0, 10.0]]),
        cfg.timing.to_timing(),
        cfg.scene.timestep_s,
        scene.max_insertion_depth_mm,
    ).select(nstep=DEEP_BITE_STEPS)
    return scene, plan, CpuEngine(workers=1).run(scene, plan)


#: A contact-rich step for the device test: at least this many contacts and some force in the solve.
MID_CONTACTS = 10


def _direct_sums(scene, plan) -> tuple[dict[str, np.ndarray], mujoco.MjData | None]:
    """Per step, straight from data.contact and mj_contactForce (no mjxbite readout code); and a copy of
    the state at the first step with ``MID_CONTACTS`` contacts and some force (None if there is none)."""
    model = scene.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, scene.initial_state(), mujoco.mjtState.mjSTATE_FULLPHYSICS)
    controls = controls_for(scene, plan)
    spoon = set(np.flatnonzero(model.geom_bodyid == model.body("spoon").id).tolist())
    skull_bit = 2
    out = {k: np.zeros(plan.nstep) for k in ("soft", "bone", "mean", "lip", "count")}
    f6 = np.zeros(6)
    lip_depth = scene.lip_zone_depth_m
    mid = None
    for t in range(plan.nstep):
        apply_inputs(scene, data, controls, 0, t)
        mujoco.mj_step(model, data)
        forces = []
        for i in range(data.ncon):
            con = data.contact[i]
            if con.efc_address < 0:
                continue
            sides = [int(g) in spoon for g in con.geom]
            if sides[0] == sides[1]:
                continue
            other = 1 if sides[0] else 0
            mujoco.mj_contactForce(model, data, i, f6)
            forces.append(f6[0])
            if con.flex[other] >= 0:
                out["soft"][t] += f6[0]
                if con.pos[0] > -lip_depth:
                    out["lip"][t] += f6[0]
            elif model.geom_contype[con.geom[other]] & skull_bit:
                out["bone"][t] += f6[0]
        out["count"][t] = len(forces)
        out["mean"][t] = np.mean(forces) if forces else 0.0
        if mid is None and len(forces) >= MID_CONTACTS and data.efc_force.max() > 0.1:
            mid = copy.copy(data)
    return out, mid


@pytest.fixture(scope="module")
def direct_run(deep_bite):
    """The deep bite stepped once more on C MuJoCo, for the host sums and the device test's state."""
    scene, plan, _ = deep_bite
    return _direct_sums(scene, plan)


def test_every_contact_is_counted_and_bone_is_apart(deep_bite, direct_run):
    scene, plan, result = deep_bite
    assert result.status.tolist() == [Status.OK], result.messages
    direct, _ = direct_run
    traces = {k: v[0].astype(np.float64) for k, v in result.traces.items()}
    assert direct["count"].max() > 32, "this bite must make more contacts than the old 32 slots"
    np.testing.assert_array_equal(traces["contact_count"], direct["count"])
    for trace, key in (
        ("soft_force_n", "soft"),
        ("bone_force_n", "bone"),
        ("force_mean_n", "mean"),
        ("lip_force_n", "lip"),
    ):
        np.testing.assert_allclose(
            traces[trace], direct[key], rtol=TRACE_RTOL, atol=TRACE_ATOL_N, err_msg=trace
        )
    np.testing.assert_allclose(
        traces["force_sum_n"],
        traces["soft_force_n"] + traces["bone_force_n"],
        rtol=TRACE_RTOL,
        atol=TRACE_ATOL_N,
    )
    assert direct["bone"].max() > 0, "at 110 deg the bowl reaches the maxilla: bone contact expected"
    # The per-vertex map carries the soft-tissue impulse, none of the bone's.
    live = plan.phase[0] != int(Phase.DONE)
    soft_impulse = (traces["soft_force_n"] * live).sum() * plan.dt
    assert result.maps["vertex_impulse_n_s"][0].sum() == pytest.approx(soft_impulse, rel=1e-4)


def test_warp_device_readout_matches_the_host(deep_bite, direct_run):
    """MuJoCo Warp's readout kernels (Warp's CPU device) vs reduce_step, on the same C MuJoCo state."""
    pytest.importorskip("mujoco_warp")
    import mujoco_warp as mjw
    import warp as wp

    from mjxbite.engines.warp import device_model
    from mjxbite.engines.warp_kernels import (
        NACC,
        NREDUCED,
        accumulate_contacts,
        finish_record,
        readout_tables,
        reduce_kinetic_energy,
        sensor_addresses,
    )

    scene = deep_bite[0]
    model = scene.model
    _, data = direct_run
    assert data is not None, "no contact-rich step in the plan"
    want, want_load = reduce_mjdata(scene, data)
    # The engine's kinetic energy is the step's end (the new velocity in the mass matrix of the step's
    # start: engines/warp.py), where C MuJoCo's sensor is the step's start: the same from this state.
    mqvel = np.zeros(model.nv)
    mujoco.mj_mulM(model, data, mqvel, data.qvel)
    want[REDUCED["kinetic_energy_j"]] = 0.5 * data.qvel @ mqvel
    nworld = 2
    with wp.ScopedDevice("cpu"):
        m = device_model(model, nconmax=256)
        d = mjw.put_data(model, data, nworld=nworld, nconmax=256, njmax=2048)
        tables = readout_tables(scene.readout)
        nsurf = scene.readout.surface.nsurf
        acc = wp.zeros((nworld, NACC), dtype=float)
        load = wp.zeros((nworld, nsurf), dtype=float)
        impulse = wp.zeros((nworld, nsurf), dtype=float)
        ring = wp.zeros((1, nworld, NREDUCED), dtype=float)
        step = wp.zeros(1, dtype=int)
        live = wp.array(np.array([1, 0], dtype=np.int32), dtype=int)  # world 1: a padding step (not live)
        wp.launch(
            accumulate_contacts,
            dim=d.naconmax,
            inputs=[
                int(model.opt.cone), tables, d.nacon, d.contact.frame, d.contact.friction, d.contact.dim,
                d.contact.efc_address, d.contact.adhesion, d.contact.worldid, d.contact.dist, d.contact.pos,
                d.contact.geom, d.contact.flex, d.contact.elem, d.contact.vert, d.efc.force, d.njmax,
                d.flexvert_xpos,
            ],
            outputs=[acc, load],
        )  # fmt: skip
        reduce_kinetic_energy(m, d, wp.zeros((nworld, model.nv), dtype=float), acc)
        dt = float(model.opt.timestep)
        wp.launch(
            finish_record,
            dim=nworld,
            inputs=[step, 1, dt, live, sensor_addresses(scene.readout.sensors), tables, d.sensordata],
            outputs=[acc, load, ring, impulse],
        )
        got = ring.numpy()[0]
        got_impulse = impulse.numpy()
        assert not acc.numpy().any() and not load.numpy().any(), "the step's accumulators are cleared"
    for world in range(nworld):
        np.testing.assert_allclose(got[world], want, rtol=2e-4, atol=1e-4)
    np.testing.assert_allclose(got_impulse[0], want_load * dt, rtol=2e-4, atol=1e-7)
    assert not got_impulse[1].any(), "padding steps add nothing to the map"
    assert want[REDUCED["contact_count"]] >= 10 and want[REDUCED["peak_vertex_load_n"]] > 0


def test_tissue_classes_of_the_soft_scene(deep_bite):
    scene = deep_bite[0]
    tissue = scene.readout.geom_tissue
    model = scene.model
    names = [model.geom(i).name for i in range(model.ngeom)]
    assert all(tissue[i] == Tissue.NONE for i in scene.readout.spoon_geoms)
    assert tissue[names.index("maxilla")] == Tissue.BONE and tissue[names.index("chin")] == Tissue.BONE
