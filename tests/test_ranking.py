"""mjxbite.ranking: ties within the run-to-run spread, unfit metrics, spreads from two runs."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from mjxbite.ranking import UNFIT_SHARE, best_sets, describe, run_to_run_spread, spread_for, tied_best


def frame_of(values: list[float], status: list[str] | None = None) -> pd.DataFrame:
    return pd.DataFrame(
        {
            "soft_impulse_n_s": values,
            "status": status or ["ok"] * len(values),
            "done": True,
        }
    )


def test_bites_within_the_spread_tie_with_the_best():
    frame = frame_of([10.4, 10.0, 13.0, 10.6, 9.0])
    ok = np.array([True, True, True, True, False])  # the 9.0 did not finish: it is not the best
    tie = tied_best(frame, "soft_impulse_n_s", 0.05, ok)
    assert tie.best_label == 1 and tie.best_value == 10.0
    assert tie.tied == (1, 0)  # 10.4 is within 5% of 10.4; 10.6 is not
    assert tie.n_ranked == 4 and tie.fit_for_ranking
    exact = tied_best(frame, "soft_impulse_n_s", 0.0, ok)
    assert exact.tied == (1,)


def test_the_line_names_the_best_bite_by_its_parameters():
    frame = frame_of([10.4, 10.0, 13.0, 14.0])
    tie = tied_best(frame, "soft_impulse_n_s", 0.05, np.ones(4, bool))
    assert describe(tie) == "soft_impulse_n_s 10 at trajectory 1 (tied with 1 other bite within 5.0%)"
    frame = frame.assign(
        entry_angle_deg=90.0, insertion_depth_mm=[50.0, 60.0, 70.0, 80.0], exit_angle_deg=90.0
    )
    frame["exit_depth_mm"] = 0.0
    tie = tied_best(frame, "soft_impulse_n_s", 0.0, np.ones(4, bool))
    assert describe(tie) == "soft_impulse_n_s 10 at 90/60/90/0 (trajectory 1) (no tie within 0.0%)"


def test_a_metric_whose_spread_ties_most_of_the_grid_is_unfit():
    frame = frame_of([1.0, 1.01, 1.02, 1.5])
    tie = tied_best(frame, "soft_impulse_n_s", 0.05, np.ones(4, bool))
    assert tie.share_tied == 0.75 > UNFIT_SHARE and not tie.fit_for_ranking


def test_spreads_from_two_runs_and_per_engine():
    first = frame_of([10.0, 20.0, 30.0, 40.0])
    second = frame_of([10.0, 21.0, 30.0, 0.0], status=["ok", "ok", "ok", "diverged"])
    spread = run_to_run_spread(first, second, metrics=("soft_impulse_n_s",))["soft_impulse_n_s"]
    assert spread["n"] == 3 and spread["max"] == pytest.approx(1.0 / 20.5)
    assert spread["median"] == 0.0
    assert spread_for("cpu", "soft_impulse_n_s") == 0.0  # C MuJoCo is deterministic
    assert spread_for("warp", "soft_impulse_n_s", {"soft_impulse_n_s": 0.02}) == 0.02
    with pytest.raises(KeyError, match="no run-to-run spread"):
        spread_for("someengine", "soft_impulse_n_s")
    sets, notes = best_sets(first, "someengine")
    assert sets["soft_impulse_n_s"].tied == (0,) and "shown without its ties" in notes[0]
