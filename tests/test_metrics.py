"""mjxbite.metrics on hand-made sensordata: every number here is worked out by hand from the inputs."""

from __future__ import annotations

import numpy as np
import pytest

from mjxbite.metrics import (
    REDUCED,
    SLOT_WIDTH,
    ReadoutLayout,
    reduce_readout,
    step_traces,
    trajectory_metrics,
)
from mjxbite.schema import METRIC_NAMES, TRACE_FIELDS, Phase

K = 4  # contact slots of the synthetic readout
LIP_DEPTH = 0.012
DT = 2e-3
#: A layout like the scene's (contacts first, then net force, jaw, tip position, kinetic energy), with
#: the blocks in a different order than the scene so that a wrong address cannot pass by coincidence.
LAYOUT = ReadoutLayout(
    contact_adr=5,
    contact_slots=K,
    net_adr=0,
    jaw_adr=3,
    tip_pos_adr=5 + K * SLOT_WIDTH,
    kinetic_adr=4,
    nsensordata=5 + K * SLOT_WIDTH + 3,
)


def readout(nstep: int, batch: int = 1) -> np.ndarray:
    return np.zeros((batch, nstep, LAYOUT.nsensordata))


def put_contacts(
    sd: np.ndarray, b: int, t: int, contacts: list[tuple[float, float]], found: int = -1
) -> None:
    """Fill the slots of step t with (normal force, contact x) pairs; ``found`` defaults to len(contacts)."""
    found = len(contacts) if found < 0 else found
    for k, (normal, x) in enumerate(contacts[:K]):
        a = LAYOUT.contact_adr + k * SLOT_WIDTH
        sd[b, t, a] = found
        sd[b, t, a + 1 : a + 4] = (normal, 0.3 * normal, -0.1 * normal)  # contact frame, normal first
        sd[b, t, a + 4] = -0.001  # dist
        sd[b, t, a + 5 : a + 8] = (x, 0.002, -0.001)


def traces_of(sd: np.ndarray, phase: np.ndarray | None = None, planned: np.ndarray | None = None) -> dict:
    b, t = sd.shape[:2]
    phase = np.full((b, t), int(Phase.ENTRY), np.int8) if phase is None else phase
    planned = np.zeros((b, t, 3)) if planned is None else planned
    return step_traces(reduce_readout(sd, LAYOUT, LIP_DEPTH), planned, phase)


def test_mean_normal_over_used_slots_and_zero_without_contact():
    sd = readout(3)
    put_contacts(sd, 0, 1, [(6.0, 0.0), (2.0, -0.05)])
    # Stale values in a slot past ``found`` (as a buffer reused between steps would leave) are ignored.
    a = LAYOUT.contact_adr + 2 * SLOT_WIDTH
    sd[0, 1, a + 1] = 100.0
    put_contacts(sd, 0, 2, [(3.0, 0.0)])
    tr = traces_of(sd)
    np.testing.assert_array_equal(tr["force_mean_n"][0], [0.0, 4.0, 3.0])
    np.testing.assert_array_equal(tr["contact_count"][0], [0, 2, 1])
    np.testing.assert_array_equal(tr["max_contact_force_n"][0], [0.0, 6.0, 3.0])


def test_more_contacts_than_slots_mean_over_k_count_all():
    sd = readout(1)
    # 7 contacts found, the sensor keeps the K = 4 strongest (maxforce reduction).
    put_contacts(sd, 0, 0, [(8.0, 0.0), (6.0, 0.0), (4.0, 0.0), (2.0, 0.0)], found=7)
    tr = traces_of(sd)
    assert tr["force_mean_n"][0, 0] == pytest.approx(5.0)
    assert tr["contact_count"][0, 0] == 7
    assert tr["max_contact_force_n"][0, 0] == 8.0
    m = trajectory_metrics(tr, DT, np.array([0]), 0.1)
    # Summed force = f_t * min(count, K) = 20 N, all in the lip zone -> share 1.
    assert m["lip_force_share"][0] == pytest.approx(1.0)


def test_lip_zone_by_contact_x():
    sd = readout(1)
    # x = 0 (lip plane), x = -11 mm (just inside the zone), x = -13 mm and -60 mm (inside the mouth).
    put_contacts(sd, 0, 0, [(1.0, 0.0), (2.0, -0.011), (4.0, -0.013), (8.0, -0.06)])
    tr = traces_of(sd)
    assert tr["lip_force_n"][0, 0] == pytest.approx(3.0)
    m = trajectory_metrics(tr, DT, np.array([0]), 0.1)
    assert m["lip_force_share"][0] == pytest.approx(3.0 / 15.0)


def test_other_trace_fields_and_dtypes():
    sd = readout(2)
    sd[0, :, LAYOUT.net_adr : LAYOUT.net_adr + 3] = (1.0, -2.0, 3.0)
    sd[0, :, LAYOUT.jaw_adr] = (0.4, 0.1)
    sd[0, :, LAYOUT.tip_pos_adr : LAYOUT.tip_pos_adr + 3] = (0.003, 0.004, 0.0)
    planned = np.zeros((1, 2, 3))
    planned[0, 1] = (0.003, 0.004, 0.0)
    tr = traces_of(sd, planned=planned)
    np.testing.assert_array_equal(tr["net_force_n"][0], [[1.0, -2.0, 3.0]] * 2)
    np.testing.assert_allclose(tr["jaw_angle_rad"][0], [0.4, 0.1], rtol=1e-6)
    np.testing.assert_allclose(tr["spoon_error_mm"][0], [5.0, 0.0], rtol=1e-6)  # 3-4-5 mm
    for name, (shape, dtype) in TRACE_FIELDS.items():
        assert tr[name].shape == (1, 2, *shape) and tr[name].dtype == dtype, name


def _phased_batch() -> tuple[dict, np.ndarray]:
    """Two trajectories of 10 steps; the second ends at step 7 (DONE padding after)."""
    phases = [Phase.SETTLE, Phase.ENTRY, Phase.ENTRY, Phase.CLOSING, Phase.BITE, Phase.BITE, Phase.EXIT]
    phase = np.array([[*phases, Phase.EXIT, Phase.EXIT, Phase.EXIT], [*phases, *[Phase.DONE] * 3]], np.int8)
    sd = readout(10, batch=2)
    for b in range(2):
        sd[b, :, LAYOUT.jaw_adr] = 0.3
        sd[b, 5, LAYOUT.jaw_adr] = 0.02  # closed within tolerance at the bite check (step 5)
        put_contacts(sd, b, 2, [(2.0, -0.05)])  # entry, deep: not lip
        put_contacts(sd, b, 3, [(4.0, -0.05), (6.0, 0.0)])  # closing: mean 5
        put_contacts(sd, b, 5, [(3.0, 0.0)])  # bite check step, lip contact
        put_contacts(sd, b, 6, [(1.0, 0.0)])  # exit
    # Padding garbage: a DONE step is not part of the trajectory and must not count.
    put_contacts(sd, 1, 8, [(50.0, 0.0)])
    sd[1, 8, LAYOUT.tip_pos_adr] = 1.0
    put_contacts(sd, 0, 8, [(7.0, 0.0)])  # trajectory 0 is still in EXIT here
    return traces_of(sd, phase=phase), np.array([5, 5])


def test_trajectory_metrics_by_hand():
    tr, check = _phased_batch()
    m = trajectory_metrics(tr, DT, check, bite_jaw_tolerance_rad=0.05)
    assert set(m) == set(METRIC_NAMES)
    assert all(v.shape == (2,) and v.dtype == np.float64 for v in m.values())
    np.testing.assert_allclose(m["peak_force_n"], [7.0, 5.0])
    np.testing.assert_allclose(m["total_force_n"], [2 + 5 + 3 + 1 + 7, 2 + 5 + 3 + 1])
    np.testing.assert_allclose(m["impulse_n_s"], m["total_force_n"] * DT)
    np.testing.assert_allclose(m["max_contact_force_n"], [7.0, 6.0])
    np.testing.assert_allclose(m["entry_peak_force_n"], [2.0, 2.0])
    np.testing.assert_allclose(m["entry_total_force_n"], [2.0, 2.0])
    np.testing.assert_allclose(m["closing_peak_force_n"], [5.0, 5.0])  # CLOSING + BITE
    np.testing.assert_allclose(m["closing_total_force_n"], [8.0, 8.0])
    np.testing.assert_allclose(m["exit_peak_force_n"], [7.0, 1.0])
    np.testing.assert_allclose(m["exit_total_force_n"], [8.0, 1.0])
    # Summed normal force: 2 + 10 + 3 + 1 (+ 7); lip part 6 + 3 + 1 (+ 7).
    np.testing.assert_allclose(m["lip_force_share"], [17 / 23, 10 / 16])
    np.testing.assert_array_equal(m["contact_onset_step"], [2.0, 2.0])
    np.testing.assert_array_equal(m["bite_detected"], [1.0, 1.0])
    assert m["max_spoon_error_mm"][1] == 0.0  # the 1 m padding error is not counted


def test_done_padding_does_not_change_metrics():
    """A trajectory's metrics do not depend on how much padding its batch-mates force on it."""
    tr, check = _phased_batch()
    full = trajectory_metrics(tr, DT, check, 0.05)
    cut = {name: v[1:2, :7] for name, v in tr.items()}
    alone = trajectory_metrics(cut, DT, check[1:], 0.05)
    for name in METRIC_NAMES:
        assert alone[name][0] == full[name][1], name


def test_no_contact_gives_zero_metrics_and_onset_minus_one():
    tr = traces_of(readout(5, batch=1))
    m = trajectory_metrics(tr, DT, np.array([4]), 0.05)
    assert m["contact_onset_step"][0] == -1
    for name in ("peak_force_n", "total_force_n", "impulse_n_s", "lip_force_share", "bite_detected"):
        assert m[name][0] == 0.0, name


@pytest.mark.parametrize(
    ("jaw", "lip_x", "expected"),
    [
        (0.02, 0.0, 1.0),  # closed within 0.05 rad, lip contact: a bite
        (-0.04, 0.0, 1.0),  # |jaw| counts (an overshoot past closed is still closed)
        (0.08, 0.0, 0.0),  # jaw still open at the check
        (0.02, -0.05, 0.0),  # jaw closed but the only contact is deep in the mouth, not at the lips
        (0.02, None, 0.0),  # jaw closed on nothing
    ],
)
def test_bite_detected_rules(jaw, lip_x, expected):
    sd = readout(4)
    sd[0, :, LAYOUT.jaw_adr] = 0.3
    sd[0, 2, LAYOUT.jaw_adr] = jaw
    if lip_x is not None:
        put_contacts(sd, 0, 2, [(3.0, lip_x)])
    put_contacts(sd, 0, 3, [(3.0, 0.0)])  # lip contact one step after the check does not count
    sd[0, 3, LAYOUT.jaw_adr] = 0.0
    m = trajectory_metrics(traces_of(sd), DT, np.array([2]), 0.05)
    assert m["bite_detected"][0] == expected


def test_bite_check_step_past_the_end_is_clipped():
    sd = readout(3)
    sd[0, 2, LAYOUT.jaw_adr] = 0.0
    put_contacts(sd, 0, 2, [(3.0, 0.0)])
    m = trajectory_metrics(traces_of(sd), DT, np.array([10]), 0.05)
    assert m["bite_detected"][0] == 1.0


def test_summed_force_does_not_depend_on_how_many_points_a_touch_makes():
    # The same 6 N touch reported as one contact point or as three: f_t differs 3x, the load does not.
    one, three = readout(2), readout(2)
    put_contacts(one, 0, 1, [(6.0, 0.0)])
    put_contacts(three, 0, 1, [(2.0, 0.0), (2.0, 0.0), (2.0, 0.0)])
    m_one = trajectory_metrics(traces_of(one), DT, np.array([1]), 0.05)
    m_three = trajectory_metrics(traces_of(three), DT, np.array([1]), 0.05)
    np.testing.assert_array_equal(traces_of(three)["force_sum_n"][0], [0.0, 6.0])
    assert m_one["peak_force_n"][0] == pytest.approx(3 * m_three["peak_force_n"][0])
    assert m_one["peak_summed_force_n"][0] == pytest.approx(m_three["peak_summed_force_n"][0]) == 6.0
    assert m_one["summed_impulse_n_s"][0] == pytest.approx(6.0 * DT)


def _parity_readout() -> np.ndarray:
    """One step of six worlds covering every branch of the reduction."""
    sd = readout(1, batch=6)
    put_contacts(sd, 1, 0, [(6.0, 0.0), (2.0, -0.05)])  # one in the lip zone, one deep in the mouth
    put_contacts(sd, 2, 0, [(1.0, -0.001)] * K, found=K + 3)  # more contacts than slots
    put_contacts(sd, 3, 0, [(3.0, -0.02)])
    sd[3, 0, LAYOUT.contact_adr + SLOT_WIDTH + 1] = 100.0  # stale slot past the found count
    sd[3, 0, LAYOUT.contact_adr + SLOT_WIDTH + 4] = -0.5
    put_contacts(sd, 4, 0, [(2.0, 0.0)])
    sd[4, 0, LAYOUT.jaw_adr] = np.nan
    rng = np.random.default_rng(7)
    forces, xs = rng.uniform(0, 9, 3), rng.uniform(-0.03, 0, 3)
    put_contacts(sd, 5, 0, [(float(f), float(x)) for f, x in zip(forces, xs, strict=True)])
    for b in range(6):  # net force, jaw, tip and kinetic energy: distinct values per world
        sd[b, 0, LAYOUT.net_adr : LAYOUT.net_adr + 3] = rng.normal(size=3)
        sd[b, 0, LAYOUT.tip_pos_adr : LAYOUT.tip_pos_adr + 3] = rng.normal(scale=0.05, size=3)
        sd[b, 0, LAYOUT.kinetic_adr] = rng.uniform(0, 2)
        if b != 4:
            sd[b, 0, LAYOUT.jaw_adr] = rng.uniform(0, 0.5)
    return sd[:, 0]


def test_warp_device_reduction_matches_reduce_readout():
    """The MuJoCo Warp engine reduces on the device with its own kernel: it must equal the host reduction."""
    wp = pytest.importorskip("warp")
    from mjxbite.engines.warp_kernels import NREDUCED, readout_addresses
    from mjxbite.engines.warp_kernels import reduce_readout as reduce_kernel

    sd = _parity_readout().astype(np.float32)  # MuJoCo Warp's sensordata is float32
    nworld, ring_len, step = len(sd), 4, 6  # step 6 lands in ring row 2
    with wp.ScopedDevice("cpu"):
        ring = wp.zeros((ring_len, nworld, NREDUCED), dtype=float)
        inputs = [
            wp.array([step], dtype=int),
            ring_len,
            readout_addresses(LAYOUT),
            LIP_DEPTH,
            wp.array(sd),
            ring,
        ]
        wp.launch(reduce_kernel, dim=nworld, inputs=inputs)
        got = ring.numpy()
    want = reduce_readout(sd.astype(np.float64), LAYOUT, LIP_DEPTH)
    assert np.count_nonzero(got[[0, 1, 3]]) == 0  # only the step's ring row is written
    finite = [0, 1, 2, 3, 5]
    np.testing.assert_allclose(got[2][finite], want[finite], rtol=1e-6, atol=1e-7)  # float32 sums
    assert got[2][4, REDUCED["finite"]] == want[4, REDUCED["finite"]] == 0.0
    # The branches were really taken: overfull slots, the stale slot ignored, the lip split.
    assert want[2, REDUCED["contact_count"]] == K + 3
    assert want[3, REDUCED["min_contact_dist_m"]] == pytest.approx(-0.001)
    assert want[1, REDUCED["lip_force_n"]] == 6.0
