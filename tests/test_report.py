"""Tests of mjxbite.report on synthetic sweeps (no HDF5 needed except the store round-trip test)."""

from __future__ import annotations

import itertools
import subprocess
import sys
from pathlib import Path

import matplotlib.image as mpimg
import numpy as np
import pandas as pd
import pytest

from mjxbite import report
from mjxbite.ranking import HEADLINE_METRICS
from mjxbite.schema import METRIC_NAMES, PARAMETER_NAMES, TRACE_FIELDS, Phase
from mjxbite.types import Batch

ALPHAS = [80.0, 90.0, 100.0, 110.0]
DEPTHS = [50.0, 60.0, 70.0, 80.0, 90.0, 100.0]
BETAS = [80.0, 90.0, 100.0]
EXIT_DEPTHS = [10.0, 40.0]
NSTEP = 60
DT = 0.01


def total_fn(a, d, b, e):
    """Analytic total force, minimum 900 N at alpha 90, d 70, beta 90, e 10."""
    return 900.0 + 2.0 * (a - 90) ** 2 + 0.5 * (d - 70) ** 2 + 1.5 * (b - 90) ** 2 + 3.0 * (e - 10)


def peak_fn(a, d, b, e):
    """Analytic peak force, minimum 2.0 N at alpha 110, d 50, beta 90, e 10 (as in the paper)."""
    return 2.0 + 0.02 * (110 - a) + 0.01 * (d - 50) + 0.01 * abs(b - 90) + 0.05 * (e - 10)


def make_frame(rows=None) -> pd.DataFrame:
    grid = rows if rows is not None else list(itertools.product(ALPHAS, DEPTHS, BETAS, EXIT_DEPTHS))
    recs = []
    for a, d, b, e in grid:
        rec = dict(zip(PARAMETER_NAMES, (a, d, b, e), strict=True))
        rec.update({m: 0.0 for m in METRIC_NAMES})
        rec["total_force_n"] = total_fn(a, d, b, e)
        rec["peak_force_n"] = peak_fn(a, d, b, e)
        rec["impulse_n_s"] = rec["total_force_n"] * DT
        rec.update(status="ok", failed_step=-1, message="", done=True)
        recs.append(rec)
    return pd.DataFrame.from_records(recs)


def make_traces(frame: pd.DataFrame) -> dict[str, np.ndarray]:
    n = len(frame)
    phase = np.full((n, NSTEP), int(Phase.DONE), dtype=np.int8)
    bounds = [(Phase.SETTLE, 0, 5), (Phase.ENTRY, 5, 20), (Phase.CLOSING, 20, 28), (Phase.BITE, 28, 35)]
    bounds += [(Phase.EXIT, 35, 52)]
    for p, s, e in bounds:
        phase[:, s:e] = int(p)
    t = np.arange(NSTEP)
    shape = np.exp(-0.5 * ((t - 24) / 3.0) ** 2)
    force = (frame["peak_force_n"].to_numpy()[:, None] * shape[None, :]).astype(np.float32)
    force[phase == int(Phase.DONE)] = 0.0
    return {"force_mean_n": force, "phase": phase}


ATTRS = {"dt": DT, "nstep": NSTEP, "config_text": "[sweep]\nname = 'synthetic'\n", "engine": "cpu"}


def is_png_with_content(path: Path) -> bool:
    data = path.read_bytes()
    if len(data) < 100 or data[:8] != b"\x89PNG\r\n\x1a\n":
        return False
    img = mpimg.imread(path)
    return img.ndim == 3 and float(np.ptp(img[..., :3])) > 0.05


@pytest.fixture()
def sweep():
    frame = make_frame()
    return frame, make_traces(frame)


def test_full_report_figures_and_optimum(sweep, tmp_path):
    frame, traces = sweep
    s = report.write_report(frame, traces, ATTRS, tmp_path)
    pngs = sorted(p.name for p in s.files if p.suffix == ".png")
    assert pngs == sorted(
        [
            "heatmap_entry_total.png",
            "heatmap_entry_peak.png",
            "heatmap_exit_total.png",
            "heatmap_exit_peak.png",
            "force_over_time.png",
            "peak_force_histogram.png",
        ]
    )
    for p in s.files:
        assert p.exists() and p.stat().st_size > 0, p
        if p.suffix == ".png":
            assert is_png_with_content(p), p
    for name in ("index.html", "index.md", "ranking.csv", "ranking.md", "unstable.csv"):
        assert (tmp_path / name) in s.files

    i = frame["total_force_n"].idxmin()
    assert s.best_by_total["total_force_n"] == pytest.approx(frame["total_force_n"].min())
    assert (s.best_by_total["entry_angle_deg"], s.best_by_total["insertion_depth_mm"]) == (90.0, 70.0)
    assert (s.best_by_total["exit_angle_deg"], s.best_by_total["exit_depth_mm"]) == (90.0, 10.0)
    assert s.best_by_total["index"] == i
    assert s.best_by_peak["peak_force_n"] == pytest.approx(frame["peak_force_n"].min())
    assert (s.best_by_peak["entry_angle_deg"], s.best_by_peak["insertion_depth_mm"]) == (110.0, 50.0)
    assert s.n_total == len(frame) == s.n_ok and s.n_unstable == 0

    md = (tmp_path / "index.md").read_text()
    assert "α=90°, d=70 mm, β=90°, e=10 mm: total 900 N" in md
    ranking = pd.read_csv(tmp_path / "ranking.csv")
    assert ranking["total_force_n"].is_monotonic_increasing
    assert ranking.iloc[0]["total_force_n"] == pytest.approx(900.0)
    assert len(ranking) == len(frame)
    assert "Bottom" in (tmp_path / "ranking.md").read_text()


def test_index_html_references_every_image(sweep, tmp_path):
    frame, traces = sweep
    s = report.write_report(frame, traces, ATTRS, tmp_path)
    page = (tmp_path / "index.html").read_text()
    md = (tmp_path / "index.md").read_text()
    for p in s.files:
        if p.suffix == ".png":
            assert f'src="{p.name}"' in page
            assert f"]({p.name})" in md
    assert "synthetic" in page  # config text shown


def test_unstable_minimum_is_excluded(sweep, tmp_path):
    frame, traces = sweep
    frame = frame.copy()
    order = frame.sort_values("total_force_n").index
    true_min, second = order[0], order[1]
    frame.loc[true_min, ["status", "failed_step", "message"]] = ["diverged", 17, "energy blow-up"]
    frame.loc[order[5], "status"] = "warning"
    frame.loc[order[6], "status"] = "pending"
    s = report.write_report(frame, traces, ATTRS, tmp_path)
    assert s.best_by_total["index"] == second
    assert s.best_by_total["total_force_n"] == pytest.approx(frame.loc[second, "total_force_n"])
    assert s.n_ok == len(frame) - 3
    assert s.n_unstable == 2
    assert s.counts_by_status["diverged"] == 1 and s.counts_by_status["pending"] == 1
    unstable = pd.read_csv(tmp_path / "unstable.csv")
    assert set(unstable["index"]) == {true_min, order[5], order[6]}
    assert "energy blow-up" in set(unstable["message"])
    ranking = pd.read_csv(tmp_path / "ranking.csv")
    assert true_min not in set(ranking["index"])


def test_only_unstable_cell_is_not_zero(tmp_path):
    frame = make_frame()
    cell = (frame["entry_angle_deg"] == 80) & (frame["insertion_depth_mm"] == 100)
    frame.loc[cell, "status"] = "overflow"
    frame.loc[cell, "total_force_n"] = 0.0  # garbage of a failed run must not become the optimum
    frame = frame[~((frame["entry_angle_deg"] == 110) & (frame["insertion_depth_mm"] == 60))]  # empty cell
    s = report.write_report(frame, {}, ATTRS, tmp_path)
    assert s.best_by_total["total_force_n"] == pytest.approx(900.0)
    assert (tmp_path / "heatmap_entry_total.png").exists()
    assert "no force_mean_n traces given" in s.notes


def test_threshold_share(sweep, tmp_path):
    frame, traces = sweep
    frame = frame.copy()
    frame.loc[frame.index[0], "status"] = "diverged"
    frame.loc[frame.index[0], "peak_force_n"] = 1e6
    thr = 2.6
    ok = frame["status"] == "ok"
    expected = float((frame.loc[ok, "peak_force_n"] > thr).mean())
    assert 0.0 < expected < 1.0
    s = report.write_report(frame, traces, ATTRS, tmp_path, force_threshold_n=thr)
    assert s.share_above_threshold == pytest.approx(expected)
    assert s.threshold_n == thr
    # no threshold by default: no published limit applies to the simulated force, so there is no share
    s2 = report.write_report(frame, traces, ATTRS, tmp_path / "default")
    assert s2.threshold_n is None and np.isnan(s2.share_above_threshold)
    page = (tmp_path / "default" / "index.md").read_text()
    assert "no threshold given" in page and "placeholder" not in page


def test_single_trajectory_report(tmp_path):
    frame = make_frame([(90.0, 70.0, 90.0, 10.0)])
    s = report.write_report(frame, make_traces(frame), ATTRS, tmp_path)
    assert s.n_total == 1 and s.best_by_total["total_force_n"] == pytest.approx(900.0)
    assert not list(tmp_path.glob("heatmap_*.png"))
    page = (tmp_path / "index.html").read_text()
    assert report.GRID_TOO_SMALL in page and report.GRID_TOO_SMALL in (tmp_path / "index.md").read_text()
    assert is_png_with_content(tmp_path / "force_over_time.png")


def test_entry_only_sweep_has_entry_heatmaps_and_says_exit_fixed(tmp_path):
    rows = [(a, d, 90.0, 10.0) for a in ALPHAS for d in DEPTHS]
    frame = make_frame(rows)
    s = report.write_report(frame, make_traces(frame), ATTRS, tmp_path)
    names = {p.name for p in s.files}
    assert {"heatmap_entry_total.png", "heatmap_entry_peak.png"} <= names
    assert "heatmap_exit_total.png" not in names


def test_highlight_and_paper_example(sweep, tmp_path):
    frame, traces = sweep
    chosen = report.select_trajectories(frame)
    labels = [name for name, _ in chosen]
    assert labels[0].startswith("optimum") and labels[1].startswith("worst")
    assert "paper suboptimal example" in labels
    idx = dict((n, i) for n, i in chosen)["paper suboptimal example"]
    assert frame.loc[idx, list(PARAMETER_NAMES)].tolist() == [100.0, 80.0, 80.0, 40.0]
    custom = report.select_trajectories(
        frame, [{"entry_angle_deg": 80, "insertion_depth_mm": 100, "label": "x"}]
    )
    assert [n for n, _ in custom] == ["x"]
    s = report.write_report(frame, traces, ATTRS, tmp_path, highlight=[{"entry_angle_deg": 80, "label": "x"}])
    assert (tmp_path / "force_over_time.png") in s.files


def test_traces_with_trace_index(sweep, tmp_path):
    frame, traces = sweep
    best = frame["total_force_n"].idxmin()
    sub = {k: v[[best]] for k, v in traces.items()}
    s = report.write_report(frame, sub, ATTRS, tmp_path, trace_index=[best])
    assert is_png_with_content(tmp_path / "force_over_time.png")
    assert any("no traces for" in n for n in s.notes)


def test_cli_missing_file_exits_2(tmp_path):
    missing = tmp_path / "nope.h5"
    proc = subprocess.run(
        [sys.executable, "-m", "mjxbite.report", str(missing), "--out", str(tmp_path / "out")],
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[1],
    )
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "nope.h5" in lines[0]
    assert proc.stdout == ""


def test_cli_unreadable_file_exits_2(tmp_path):
    pytest.importorskip("mjxbite.store")
    bad = tmp_path / "bad.h5"
    bad.write_bytes(b"not an hdf5 file")
    proc = subprocess.run(
        [sys.executable, "-m", "mjxbite.report", str(bad), "--out", str(tmp_path / "out")],
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[1],
    )
    assert proc.returncode == 2
    assert len(proc.stderr.strip().splitlines()) == 1


def test_report_from_store_file(tmp_path):
    store = pytest.importorskip("mjxbite.store")
    frame = make_frame()
    traces = make_traces(frame)
    params = frame[list(PARAMETER_NAMES)].to_numpy()
    n = len(frame)
    path = tmp_path / "results.h5"
    full = {name: np.zeros((n, NSTEP, *shape), dtype=dtype) for name, (shape, dtype) in TRACE_FIELDS.items()}
    full.update(traces)
    status = np.full(n, 1, dtype=np.int8)  # Status.OK
    best = int(frame["total_force_n"].idxmin())
    status[best] = 3  # DIVERGED: the true minimum must not be reported
    done = np.arange(n - 2)  # the last two stay pending
    with store.SweepStore.create(
        path,
        params=params,
        nstep=NSTEP,
        dt=DT,
        config_text="[sweep]\n",
        provenance={"engine": "cpu"},
        durable=False,
    ) as st:
        st.write_batch(
            Batch(
                {k: v[done] for k, v in full.items()},
                status[done],
                np.where(status[done] == 3, 30, -1).astype(np.int64),
                ["energy blow-up" if s == 3 else "" for s in status[done]],
                metrics={m: frame[m].to_numpy()[done] for m in METRIC_NAMES},
                indices=done,
            )
        )
        st.finalize()
    s = report.write_report_from_file(path, tmp_path / "rep")
    second = frame.drop(index=[best, n - 2, n - 1])["total_force_n"].idxmin()
    assert s.best_by_total["index"] == second
    assert s.n_total == n and s.n_ok == n - 3 and s.n_unstable == 1
    assert s.counts_by_status["pending"] == 2
    assert is_png_with_content(tmp_path / "rep" / "force_over_time.png")
    page = (tmp_path / "rep" / "index.html").read_text()
    assert "cpu" in page and "heatmap_entry_total.png" in page
    assert "unknown: the stored config does not load" in page  # the head line: "[sweep]" is no config

    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "mjxbite.report",
            str(path),
            "--out",
            str(tmp_path / "cli"),
            "--threshold",
            "3",
        ],
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[1],
    )
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "cli" / "index.md").exists()


def _face_maps(frame: pd.DataFrame) -> dict[str, np.ndarray]:
    """A small closed surface around the mouth and one impulse map per bite (larger for worse bites)."""
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=2, radius=0.03)
    n = len(sphere.vertices)
    rng = np.random.default_rng(3)
    weight = frame["total_force_n"].to_numpy()[:, None] / 1000.0
    impulse = weight * rng.uniform(0, 1e-3, (len(frame), n)) * (sphere.vertices[:, 0] > 0.02)
    return {
        "vertices": np.asarray(sphere.vertices),
        "triangles": np.asarray(sphere.faces),
        "vertex_area_m2": np.full(n, sphere.area / n),
        "vertex_impulse_n_s": impulse,
    }


def test_best_sets_and_face_maps(sweep, tmp_path):
    frame, traces = sweep
    frame = frame.assign(soft_impulse_n_s=frame["total_force_n"] / 100.0)
    s = report.write_report(
        frame, traces, ATTRS, tmp_path, maps=_face_maps(frame), spreads=dict.fromkeys(HEADLINE_METRICS, 0.06)
    )
    tie = s.ties["soft_impulse_n_s"]
    values = frame["soft_impulse_n_s"]
    best = values.idxmin()
    expected = set(frame.index[values <= values.min() + 0.06 * values])  # within 6% of either value
    assert tie.best_label == best and set(tie.tied) == expected and len(expected) > 1
    assert "tied with" in (tmp_path / "best_set.md").read_text()
    assert "The best bites, as sets" in (tmp_path / "index.md").read_text()
    assert is_png_with_content(tmp_path / "face_map.png")
    # An engine with no measured spread: the best is still shown, and the report says its ties are not.
    s2 = report.write_report(frame, traces, {**ATTRS, "engine": "unmeasured"}, tmp_path / "u")
    assert any("shown without its ties" in n for n in s2.notes)
    assert s2.ties["soft_impulse_n_s"].tied == (best,)


def test_a_file_with_no_finished_trajectory_gets_a_report(tmp_path):
    from mjxbite.store import SweepStore

    path = tmp_path / "pending.h5"
    params = np.array([[90, 70, 90, 10.0], [100, 80, 80, 40.0]])  # the paper's two bites, never run
    SweepStore.create(
        path, params=params, nstep=10, dt=0.01, config_text="x", provenance={"engine": "cpu"}
    ).close()
    s = report.write_report_from_file(path, tmp_path / "rep")
    assert s.n_ok == 0 and s.best_by_total is None and not s.ties
    assert "no trajectory to plot" in s.notes
    assert (tmp_path / "rep" / "index.html").is_file()
