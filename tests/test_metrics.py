"""mjxbite.metrics on hand-made contacts: every number here is worked out by hand from the inputs.

Contacts go through the host readout (:func:`mjxbite.readout.reduce_step`) as an engine's would, so the
records the metrics read are the ones engines make.
"""

from __future__ import annotations

import numpy as np
import pytest

from mjxbite.metrics import ROBUST_WINDOW_S, SUSTAINED_WINDOW_S, step_traces, trajectory_metrics
from mjxbite.readout import NREDUCED, ReadoutSpec, SensorLayout, StepContacts, Tissue, reduce_step
from mjxbite.schema import METRIC_NAMES, TRACE_FIELDS, Phase

LIP_DEPTH = 0.012
DT = 2e-3
#: Sensor blocks in a different order than the scene's, so that a wrong address cannot pass by chance.
LAYOUT = SensorLayout(net_adr=0, jaw_adr=3, tip_pos_adr=5, kinetic_adr=4, nsensordata=8)
#: Geom 0 is the spoon, geom 1 bone; soft tissue is flex 0.
SPEC = ReadoutSpec(
    sensors=LAYOUT,
    geom_tissue=np.array([Tissue.NONE, Tissue.BONE], dtype=np.int8),
    spoon_geoms=np.array([0], dtype=np.int32),
    lip_zone_depth_m=LIP_DEPTH,
    surface=None,
)


class Readout:
    """Sensordata (batch, nstep, nsensordata) plus the contacts of each step."""

    def __init__(self, nstep: int, batch: int) -> None:
        self.sd = np.zeros((batch, nstep, LAYOUT.nsensordata))
        self.contacts: dict[tuple[int, int], list[tuple[float, float, bool]]] = {}

    def __getitem__(self, key):
        return self.sd[key]

    def __setitem__(self, key, value) -> None:
        self.sd[key] = value


def readout(nstep: int, batch: int = 1) -> Readout:
    return Readout(nstep, batch)


def put_contacts(r: Readout, b: int, t: int, contacts: list[tuple[float, float]], bone: bool = False) -> None:
    """Contacts of step t as (normal force, contact x) pairs, on soft tissue (or on bone)."""
    r.contacts.setdefault((b, t), []).extend((normal, x, bone) for normal, x in contacts)


def _step(contacts: list[tuple[float, float, bool]]) -> StepContacts:
    n = len(contacts)
    bone = np.array([c[2] for c in contacts], dtype=bool)
    return StepContacts(
        normal_n=np.array([c[0] for c in contacts], dtype=float),
        dist_m=np.full(n, -0.001),
        pos_m=np.array([(c[1], 0.002, -0.001) for c in contacts], dtype=float).reshape(n, 3),
        geom=np.stack([np.zeros(n, int), np.where(bone, 1, -1)], axis=1),
        flex=np.stack([np.full(n, -1), np.where(bone, -1, 0)], axis=1),
        elem=np.full((n, 2), -1),
        vert=np.full((n, 2), -1),
    )


def records_of(r: Readout) -> np.ndarray:
    batch, nstep = r.sd.shape[:2]
    out = np.zeros((batch, nstep, NREDUCED))
    for b in range(batch):
        for t in range(nstep):
            out[b, t] = reduce_step(_step(r.contacts.get((b, t), [])), r.sd[b, t], SPEC, None)[0]
    return out


def traces_of(r: Readout, phase: np.ndarray | None = None, planned: np.ndarray | None = None) -> dict:
    b, t = r.sd.shape[:2]
    phase = np.full((b, t), int(Phase.ENTRY), np.int8) if phase is None else phase
    planned = np.zeros((b, t, 3)) if planned is None else planned
    return step_traces(records_of(r), planned, phase)


def test_mean_normal_over_every_contact_and_zero_without_contact():
    sd = readout(3)
    put_contacts(sd, 0, 1, [(6.0, 0.0), (2.0, -0.05)])
    put_contacts(sd, 0, 2, [(3.0, 0.0)])
    tr = traces_of(sd)
    np.testing.assert_array_equal(tr["force_mean_n"][0], [0.0, 4.0, 3.0])
    np.testing.assert_array_equal(tr["contact_count"][0], [0, 2, 1])
    np.testing.assert_array_equal(tr["max_contact_force_n"][0], [0.0, 6.0, 3.0])


def test_many_contacts_all_count_and_bone_is_apart():
    sd = readout(2)
    # 61 soft contacts of 0.5 N (more than any fixed slot count) and two bone contacts of 4 N.
    put_contacts(sd, 0, 1, [(0.5, -0.02)] * 61)
    put_contacts(sd, 0, 1, [(4.0, -0.05)] * 2, bone=True)
    tr = traces_of(sd)
    assert tr["contact_count"][0, 1] == 63
    assert tr["soft_contact_count"][0, 1] == 61 and tr["bone_contact_count"][0, 1] == 2
    assert tr["soft_force_n"][0, 1] == pytest.approx(30.5)
    assert tr["bone_force_n"][0, 1] == pytest.approx(8.0)
    assert tr["force_sum_n"][0, 1] == pytest.approx(38.5)
    assert tr["force_mean_n"][0, 1] == pytest.approx(38.5 / 63)  # the paper's f_t: every contact
    assert tr["lip_force_n"][0, 1] == 0.0
    m = trajectory_metrics(tr, DT, np.array([1]), 0.1, has_surface=False)
    assert m["soft_impulse_n_s"][0] == pytest.approx(30.5 * DT)
    assert m["bone_peak_force_n"][0] == pytest.approx(8.0) and m["bone_contact_s"][0] == pytest.approx(DT)
    assert m["max_contact_count"][0] == 63
    assert np.isnan(m["peak_vertex_load_n"][0])  # no surface: no per-vertex numbers, not zeros


def test_robust_peak_ignores_a_release_spike():
    # A 10 N squeeze held for 0.2 s, then one 60 N step as the last vertex lets go.
    n = 200
    sd = readout(n)
    for t in range(50, 150):
        put_contacts(sd, 0, t, [(10.0, -0.02)])
    put_contacts(sd, 0, 160, [(60.0, 0.0)])
    m = trajectory_metrics(traces_of(sd), DT, np.array([0]), 0.1, has_surface=False)
    assert m["soft_peak_force_n"][0] == pytest.approx(60.0)
    assert m["soft_robust_peak_force_n"][0] == pytest.approx(10.0)
    assert pytest.approx(25) == ROBUST_WINDOW_S / DT


def test_sustained_peak_averages_a_short_transient_with_the_hold_and_keeps_a_held_squeeze():
    # 10 N held for 0.6 s with a 0.1 s bump to 30 N in it (the kind of transient one mesh makes and a
    # finer one does not, docs/metrics.md); then, in the first trace only, 25 N held for 0.3 s.
    sd = readout(600, batch=2)
    for b in (0, 1):
        for t in range(0, 300):
            put_contacts(sd, b, t, [(30.0 if 125 <= t < 175 else 10.0, -0.02)])
    for t in range(400, 550):
        put_contacts(sd, 0, t, [(25.0, -0.02)])
    m = trajectory_metrics(traces_of(sd), DT, np.array([0, 0]), 0.1, has_surface=False)
    assert pytest.approx(100) == SUSTAINED_WINDOW_S / DT
    assert m["soft_robust_peak_force_n"][0] == pytest.approx(30.0)  # 50 ms fits inside the bump
    assert m["soft_sustained_peak_force_n"][0] == pytest.approx(25.0)  # the held squeeze, not the bump
    assert m["soft_sustained_peak_force_n"][1] == pytest.approx(20.0)  # bump only: half bump, half hold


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
        np.testing.assert_equal(alone[name][0], full[name][1], err_msg=name)  # NaN equals NaN here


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
