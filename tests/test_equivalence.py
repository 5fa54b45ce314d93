"""Engine equivalence: MJX-JAX and MuJoCo Warp against the C MuJoCo reference, same inputs.

What is compared is what users read: contact onset step, peak, total and impulse of the contact force,
and the force trace as the normalised error of its cumulative impulse curve,
``max_t |F_a(t) - F_b(t)| / F_a(T)`` with ``F = cumsum(force * dt)``. Contact forces ring and chatter
(contacts open and close every few steps), so a pointwise or L2 trace error is dominated by sub-step
time shifts that no user-facing number depends on; the cumulative curve is not.

Two force signals are compared:
- the *summed* normal force over every spoon-head contact (the physics: what the head feels);
- the paper's f_t, the *mean* normal force per contact. It also depends on how many contact points the
  collider emits for the same touch, and that differs between engines (C MuJoCo: two points for a
  capsule lying on a box where MJX gives one; many more small flex contacts than MuJoCo Warp), so its
  tolerances are wider and say so.

docs/equivalence.md records the measured numbers behind every tolerance.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from mjxbite.engines.cpu import CpuEngine
from mjxbite.metrics import trajectory_metrics
from mjxbite.scene import SceneOptions, build_scene
from mjxbite.schema import Status
from mjxbite.trajectory import SHORT_TIMING, BiteParameters, plan_batch
from mjxbite.types import Batch

DT = 2e-3
FAST = SHORT_TIMING
STRAIGHT = BiteParameters(90, 70, 90, 10)  # the straight-in optimum
TILTED = BiteParameters(100, 80, 80, 40)

#: Contact onset: the first touch happens while forces are tiny, before float32 vs float64 differences
#: have had time to grow; measured identical (0 steps) for both engines. 2 steps of slack.
ONSET_TOL_STEPS = 2


def cumulative_error(a: np.ndarray, b: np.ndarray) -> float:
    """max_t |F_a(t) - F_b(t)| / F_a(T), F = cumulative sum (dt cancels)."""
    fa, fb = np.cumsum(a.astype(np.float64)), np.cumsum(b.astype(np.float64))
    return float(np.abs(fa - fb).max() / fa[-1])


def compare(ref: Batch, other: Batch, scene, plan) -> list[dict[str, float]]:
    """Per trajectory: relative errors of other vs ref (reference = C MuJoCo) for the compared numbers."""
    tol = np.deg2rad(plan.timing.bite_jaw_tolerance_deg)
    m = [trajectory_metrics(r.traces, plan.dt, plan.bite_check_step, tol) for r in (ref, other)]

    def summed(r: Batch, b: int) -> np.ndarray:
        return r.traces["force_sum_n"][b].astype(np.float64)

    out = []
    for b in range(plan.batch_size):
        sa, sb = summed(ref, b), summed(other, b)
        fa, fb = ref.traces["force_mean_n"][b], other.traces["force_mean_n"][b]
        rel = lambda x, y: abs(float(y) - float(x)) / abs(float(x))  # noqa: E731
        out.append(
            {
                "onset_steps": abs(m[1]["contact_onset_step"][b] - m[0]["contact_onset_step"][b]),
                "peak": rel(m[0]["peak_force_n"][b], m[1]["peak_force_n"][b]),
                "total": rel(m[0]["total_force_n"][b], m[1]["total_force_n"][b]),
                "impulse": rel(m[0]["impulse_n_s"][b], m[1]["impulse_n_s"][b]),
                "cumulative": cumulative_error(fa, fb),
                "summed_peak": rel(sa.max(), sb.max()),
                "summed_total": rel(sa.sum(), sb.sum()),
                "summed_cumulative": cumulative_error(sa, sb),
            }
        )
    for b, errors in enumerate(out):  # shown with -s, and in the report of a failing test
        print(f"trajectory {b}: " + ", ".join(f"{k} {v:.4f}" for k, v in errors.items()))
    return out


# --- MJX-JAX (JAX's CPU backend here; float32) vs C MuJoCo (float64): rigid tier --------------------

#: MJX-JAX vs C MuJoCo, rigid tier, whole FAST bites (measured on a 2-core CPU, see docs/equivalence.md).
#: Summed normal force: float32 vs float64 through the same CG budget; measured totals within 2.2%.
MJX_SUMMED_TOTAL_RTOL = 0.05
#: f_t total and its cumulative curve: also carry the contact-count difference (C MuJoCo's capsule-box
#: gives 2 points where MJX gives 1 during the exit); measured 8.3% / 3.8% (cumulative), 8.3% / 3.8%
#: (total) for the straight / tilted bite.
MJX_FT_TOTAL_RTOL = 0.12
MJX_FT_CUMULATIVE_TOL = 0.12
#: f_t peak: a single step of a chattering exit contact, at the same step in both engines but with one
#: contact point in MJX where C MuJoCo has two (so half the mean); measured 24% / 31%. Peaks of f_t are
#: not comparable across engines better than this; compare totals or impulses.
MJX_FT_PEAK_RTOL = 0.40


@pytest.fixture(scope="module")
def rigid_bites(head):
    """The rigid tier's scene, two whole FAST bites and C MuJoCo's run of them."""
    scene = build_scene(head, SceneOptions(tier="rigid", timestep_s=DT, integrator="implicitfast"))
    plan = plan_batch([STRAIGHT, TILTED], FAST, DT, max_insertion_depth_mm=head.max_insertion_depth_mm)
    return scene, plan, CpuEngine(workers=2).run(scene, plan)


@pytest.fixture(scope="module")
def mjx_runs(rigid_bites):
    pytest.importorskip("mujoco.mjx")
    from mjxbite.engines.mjx import MjxEngine

    scene, plan, ref = rigid_bites
    return scene, plan, ref, MjxEngine().run(scene, plan)


def test_mjx_matches_cpu_on_rigid_bites(mjx_runs):
    scene, plan, ref, other = mjx_runs
    assert ref.status.tolist() == other.status.tolist() == [Status.OK, Status.OK], other.messages
    for errors in compare(ref, other, scene, plan):
        assert errors["onset_steps"] <= ONSET_TOL_STEPS
        assert errors["summed_total"] < MJX_SUMMED_TOTAL_RTOL
        assert errors["total"] < MJX_FT_TOTAL_RTOL
        assert errors["impulse"] < MJX_FT_TOTAL_RTOL
        assert errors["cumulative"] < MJX_FT_CUMULATIVE_TOL
        assert errors["peak"] < MJX_FT_PEAK_RTOL


# --- MuJoCo Warp (float32) vs C MuJoCo: rigid tier (auto's engine for it on a GPU) ----------------------

#: MuJoCo Warp vs C MuJoCo on the same whole rigid bites, Warp's CPU device (~70 s for the two bites on a
#: 2-core CPU): measured f_t peak 0.8% / 0.01%, total 2.1% / 0.2%, cumulative 2.3% / 0.2%, summed total
#: 0.4% / 0.1% (straight / tilted). MuJoCo Warp's capsule-box gives C MuJoCo's contact points, unlike
#: MJX-JAX, so the per-contact f_t agrees as well as the summed force.
WARP_RIGID_SUMMED_TOTAL_RTOL = 0.02
WARP_RIGID_FT_RTOL = 0.05


def check_warp_rigid(ref: Batch, other: Batch, scene, plan) -> None:
    assert ref.status.tolist() == other.status.tolist() == [Status.OK, Status.OK], other.messages
    for errors in compare(ref, other, scene, plan):
        assert errors["onset_steps"] <= ONSET_TOL_STEPS
        assert errors["summed_total"] < WARP_RIGID_SUMMED_TOTAL_RTOL
        assert errors["summed_cumulative"] < WARP_RIGID_FT_RTOL
        for name in ("peak", "total", "impulse", "cumulative"):
            assert errors[name] < WARP_RIGID_FT_RTOL, name


def test_warp_cpu_matches_cpu_on_rigid_bites(rigid_bites):
    # Also the first test with spoon contacts on a model without a flex: MuJoCo Warp leaves the contacts'
    # flex ids empty there, and the readout kernel that read them crashed Warp's CPU device.
    pytest.importorskip("mujoco_warp")
    from mjxbite.engines.warp import WarpEngine

    scene, plan, ref = rigid_bites
    check_warp_rigid(ref, WarpEngine(device="cpu").run(scene, plan), scene, plan)


# --- MuJoCo Warp (float32) vs C MuJoCo: soft (mocap) tier ---------------------------------------------

#: Warp on its CPU device costs ~0.1-0.2 s a step (plus ~60 s of kernel compile on a fresh machine), so
#: the CPU check is one short window: the spoon starts 10 mm in front of the lips and is 48 steps into
#: contact at the end. Past ~140 steps the float32 and float64 runs separate as the contact set grows
#: (summed-force cumulative error 0.5% at 140 steps, 4% at 150, 11% at 160, measured).
WARP_CPU_STEPS = 140
SHORT = dataclasses.replace(FAST, start_offset_mm=10.0, settle_s=0.02)
#: Summed normal force over the window: float32 vs float64, CG capped at 50 iterations in both; measured
#: 0.5% total, 0.5% cumulative, 1.6% peak.
WARP_SUMMED_TOTAL_RTOL = 0.02
WARP_SUMMED_CUMULATIVE_TOL = 0.02
WARP_SUMMED_PEAK_RTOL = 0.05
#: f_t peak over the window (measured 0.6%). f_t totals are NOT comparable: C MuJoCo reports about
#: twice as many flex contacts as MuJoCo Warp for the same touch, most of them carrying almost no force,
#: so the per-contact mean differs by ~29% (total) while the summed force agrees to 0.5%. See the xfail.
WARP_FT_PEAK_RTOL = 0.05
#: Per-vertex loads over the window (the readout's one rule on both engines, docs/metrics.md): measured
#: impulse maps L1 1.3% apart (correlation 0.99994, the same 10 vertices loaded), peak vertex load 3.3%,
#: largest loaded area 1.6%.
WARP_MAP_L1_RTOL = 0.03
WARP_PEAK_VERTEX_LOAD_RTOL = 0.06
WARP_LOADED_AREA_RTOL = 0.05
#: The whole-bite GPU check (lead's machine): first bounds, to be confirmed there (docs/equivalence.md).
WARP_GPU_SUMMED_TOTAL_RTOL = 0.10
WARP_GPU_SUMMED_CUMULATIVE_TOL = 0.10


def at_first_pose(scene, plan):
    """The scene with its spoon body starting at the plan's first pose (not the default 50 mm out)."""
    model = scene.model
    qpos = model.qpos0.copy()
    adr = model.jnt_qposadr[model.joint("spoon_free").id]
    qpos[adr : adr + 3] = plan.spoon_pos[0, 0]
    qpos[adr + 3 : adr + 7] = plan.spoon_quat[0, 0]
    return dataclasses.replace(scene, init_qpos=qpos)


@pytest.fixture(scope="module")
def warp_cpu_runs(head):
    pytest.importorskip("mujoco_warp")
    from mjxbite.engines.warp import WarpEngine

    scene = build_scene(head, SceneOptions(tier="mocap", timestep_s=DT))
    plan = plan_batch([STRAIGHT], SHORT, DT).select(nstep=WARP_CPU_STEPS)
    scene = at_first_pose(scene, plan)
    ref = CpuEngine(workers=1).run(scene, plan)
    other = WarpEngine(device="cpu", chunk_steps=WARP_CPU_STEPS).run(scene, plan)
    return scene, plan, ref, other


def test_warp_cpu_matches_cpu_on_a_soft_contact_window(warp_cpu_runs):
    scene, plan, ref, other = warp_cpu_runs
    assert ref.status.tolist() == other.status.tolist() == [Status.OK], other.messages
    onset = int(np.argmax(ref.traces["contact_count"][0] > 0))
    assert 0 < onset < WARP_CPU_STEPS - 40, "the window must start in free air and end well into contact"
    (errors,) = compare(ref, other, scene, plan)
    assert errors["onset_steps"] <= ONSET_TOL_STEPS
    assert errors["summed_total"] < WARP_SUMMED_TOTAL_RTOL
    assert errors["summed_cumulative"] < WARP_SUMMED_CUMULATIVE_TOL
    assert errors["summed_peak"] < WARP_SUMMED_PEAK_RTOL
    assert errors["peak"] < WARP_FT_PEAK_RTOL
    # The lip force (summed over lip-zone contacts) is the same physics: as close as the summed force.
    lip = cumulative_error(ref.traces["lip_force_n"][0], other.traces["lip_force_n"][0])
    assert lip < WARP_SUMMED_CUMULATIVE_TOL


def test_warp_cpu_gives_the_same_vertex_loads(warp_cpu_runs):
    scene, plan, ref, other = warp_cpu_runs
    a, b = ref.maps["vertex_impulse_n_s"][0], other.maps["vertex_impulse_n_s"][0]
    assert a.sum() > 0 and np.count_nonzero(a) >= 5, "the window must load several vertices"
    assert np.abs(a - b).sum() / a.sum() < WARP_MAP_L1_RTOL
    for name, tol in (
        ("peak_vertex_load_n", WARP_PEAK_VERTEX_LOAD_RTOL),
        ("loaded_area_mm2", WARP_LOADED_AREA_RTOL),
    ):
        x, y = ref.traces[name][0].max(), other.traces[name][0].max()
        assert abs(float(y) - float(x)) / float(x) < tol, name


@pytest.mark.xfail(
    strict=True,
    reason="known: C MuJoCo emits ~2x the flex contacts of MuJoCo Warp, so the per-contact mean f_t "
    "differs (~29% total) though the summed force agrees (docs/equivalence.md); XPASS means the "
    "engines now agree: tighten the tolerances and update the docs",
)
def test_warp_cpu_mean_force_total_agrees(warp_cpu_runs):
    scene, plan, ref, other = warp_cpu_runs
    (errors,) = compare(ref, other, scene, plan)
    assert errors["total"] < 0.10


@pytest.mark.gpu
def test_warp_cuda_matches_cpu_on_whole_soft_bites(head):
    from mjxbite.engines.warp import WarpEngine

    scene = build_scene(head, SceneOptions(tier="mocap", timestep_s=DT))
    plan = plan_batch([STRAIGHT, TILTED], FAST, DT, max_insertion_depth_mm=head.max_insertion_depth_mm)
    ref = CpuEngine().run(scene, plan)
    other = WarpEngine(device="cuda").run(scene, plan)
    assert ref.status.tolist() == other.status.tolist() == [Status.OK, Status.OK], other.messages
    for errors in compare(ref, other, scene, plan):
        assert errors["onset_steps"] <= ONSET_TOL_STEPS
        assert errors["summed_total"] < WARP_GPU_SUMMED_TOTAL_RTOL
        assert errors["summed_cumulative"] < WARP_GPU_SUMMED_CUMULATIVE_TOL


@pytest.mark.gpu
def test_warp_cuda_matches_cpu_on_rigid_bites(rigid_bites):
    from mjxbite.engines.warp import WarpEngine

    scene, plan, ref = rigid_bites
    check_warp_rigid(ref, WarpEngine(device="cuda").run(scene, plan), scene, plan)


@pytest.mark.gpu
def test_mjx_cuda_matches_cpu_on_rigid_bites(head):
    import jax

    from mjxbite.engines.mjx import MjxEngine

    if jax.default_backend() != "gpu":
        pytest.skip("JAX has no GPU backend here")
    scene = build_scene(head, SceneOptions(tier="rigid", timestep_s=DT, integrator="implicitfast"))
    plan = plan_batch([STRAIGHT, TILTED], FAST, DT, max_insertion_depth_mm=head.max_insertion_depth_mm)
    ref = CpuEngine().run(scene, plan)
    other = MjxEngine().run(scene, plan)
    assert other.status.tolist() == [Status.OK, Status.OK], other.messages
    for errors in compare(ref, other, scene, plan):
        assert errors["onset_steps"] <= ONSET_TOL_STEPS
        assert errors["summed_total"] < MJX_SUMMED_TOTAL_RTOL
        assert errors["total"] < MJX_FT_TOTAL_RTOL
        assert errors["cumulative"] < MJX_FT_CUMULATIVE_TOL
