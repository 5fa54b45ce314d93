"""mjxbite.metrics on hand-made sensordata: every number here is worked out by hand from the inputs."""

from __future__ import annotations

import numpy as np
import pytest

from mjxbite.metrics import SLOT_WIDTH, ReadoutLayout, step_traces, trajectory_metrics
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
    return step_traces(sd, LAYOUT, planned, phase, LIP_DEPTH)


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
