"""``python -m mjxbite.paper``: the entry study, then the exit study at its best entry, with a table per
metric. The real studies are 49 bites; here ``--set`` cuts them to two entries and one exit on the paper
head at quick.toml's short timing (dt 2 ms), so both sweeps run end to end in seconds on C MuJoCo."""

from __future__ import annotations

import re

import numpy as np
import pytest

from mjxbite import paper
from mjxbite.config import parse_stored_config
from mjxbite.schema import METRIC_NAMES, PARAMETER_NAMES
from mjxbite.store import load, load_attrs

QUICK = (
    "scene.timestep_s=2e-3",
    "timing.settle_s=0.1",
    "timing.approach_speed_m_s=0.2",
    "timing.exit_speed_m_s=0.2",
    "timing.rotate_speed_deg_s=60.0",
    "timing.min_segment_s=0.1",
    "timing.close_s=0.4",
    "timing.bite_hold_s=0.2",
    "run.workers=2",
)
#: Two entries (90/50 and 90/60); the exit study's grid keeps beta 90, e 10, so its one bite is the
#: entry study's bite at the best entry.
SMALL = ("grid.entry_angle_deg=[90]", "grid.insertion_depth_mm=[50, 60]", "grid.exit_angle_deg=[90]")


def _table_cell(text: str, section: str, metric: str, row: float, col: float) -> float:
    """The number a printed table shows at (row, col), read back from the Markdown."""
    block = text.split(f"## {section}")[1].split(f"\n{metric} (rows")[1].split("```")[1]
    lines = [ln.split() for ln in block.strip().splitlines()]
    cols = [float(c) for c in lines[0][1:]]
    body = {float(ln[0]): [float(v) for v in ln[1:]] for ln in lines[2:]}
    return body[row][cols.index(col)]


def test_the_exit_study_runs_at_the_entry_best_and_every_metric_is_tabulated(tmp_path):
    text = paper.run_paper(tmp_path, engine="cpu", sets=(*QUICK, *SMALL, "grid.exit_depth_mm=[10]"))
    entry, exit_ = load(tmp_path / "paper_entry.h5"), load(tmp_path / "paper_exit.h5")
    assert len(entry) == 2 and len(exit_) == 1 and (entry["status"] == "ok").all()
    best = entry.loc[entry["total_force_n"].idxmin()]  # the paper's procedure: lowest f_t total
    assert exit_.iloc[0]["insertion_depth_mm"] == best["insertion_depth_mm"]
    # the same bite on the same deterministic engine: every number the same, NaN where NaN
    for name in (*PARAMETER_NAMES, *METRIC_NAMES):
        np.testing.assert_array_equal(exit_.iloc[0][name], best[name], err_msg=name)
    # both studies ran the --set keys, and the stored configs say so
    for name in ("paper_entry.h5", "paper_exit.h5"):
        cfg = parse_stored_config(load_attrs(tmp_path / name)["config_text"])
        assert cfg.scene.timestep_s == 2e-3 and cfg.timing.close_s == 0.4
    for metric in paper.TABLE_METRICS:
        for _, row in entry.iterrows():
            shown = _table_cell(text, "Entry study", metric, 90.0, row["insertion_depth_mm"])
            assert shown == pytest.approx(round(row[metric], 2), abs=0.006), metric
    assert "best by soft_impulse_n_s" in text and "head: paper preset" in text
    assert (tmp_path / "tables.md").read_text() == text


def test_exit_at_soft_picks_the_lowest_soft_impulse():
    import pandas as pd

    frame = pd.DataFrame(
        {
            "entry_angle_deg": [90.0, 90.0, 100.0],
            "insertion_depth_mm": [50.0, 60.0, 50.0],
            "total_force_n": [3.0, 1.0, 2.0],
            "soft_impulse_n_s": [2.0, 3.0, 1.0],
            "status": ["ok", "ok", "ok"],
        }
    )
    assert paper._exit_entry(frame, "best") == (90.0, 60.0)
    assert paper._exit_entry(frame, "soft") == (100.0, 50.0)
    assert paper._exit_entry(frame, "paper") == paper.PAPER_ENTRY
    frame["status"] = "diverged"  # no stable entry: the paper's entry
    assert paper._exit_entry(frame, "best") == paper.PAPER_ENTRY


def test_a_bad_set_fails_before_any_bite_runs(tmp_path, capsys):
    code = paper.main(["--engine", "cpu", "--out-dir", str(tmp_path / "out"), "--set", "timing.close=0.4"])
    err = capsys.readouterr().err
    assert code == 2 and re.search(r"timing\.close\b", err), err
    assert "close_s" in err  # the fix: the key it most likely meant
    assert not (tmp_path / "out").exists()
