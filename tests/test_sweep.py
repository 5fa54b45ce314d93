"""The sweep runner: CLI end to end, resume, kill -9 + resume, input errors, Ray equals local (CPU engine).

CI-sized: the shipped 342-vertex head at dt 2 ms. One 4-trajectory reference run (module fixture) is
shared by the kill, Ray and resume tests; its timing is shortened (1408 steps) to keep the file's tests
in a few minutes on 2 cores.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from timings import tiny_config_text

from mjxbite import store
from mjxbite.config import config_to_toml, load_config, parse_config, results_config_text
from mjxbite.schema import LOOP_METRIC_NAMES, METRIC_NAMES, PARAMETER_NAMES, TRACE_FIELDS
from mjxbite.sweep import main, run_sweep

ROOT = Path(__file__).resolve().parents[1]
QUICK = ROOT / "sweeps" / "quick.toml"
POINTS = [(90, 70, 90, 10), (100, 80, 80, 40), (80, 60, 90, 10), (90, 60, 100, 20)]


def tiny_text(points=POINTS, name: str = "tiny", extra: str = "") -> str:
    """quick.toml's head and scene with a shorter timing and explicit points."""
    text = (
        tiny_config_text(name)
        + f"""[run]
engine = "cpu"
workers = 2
{extra}
"""
    )
    for p in points:
        text += "\n[[grid.points]]\n" + "\n".join(
            f"{k} = {v}" for k, v in zip(PARAMETER_NAMES, p, strict=True)
        )
    return text + "\n"


def sweep_cli(*args: str, cwd: Path | None = None, timeout: float = 300) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "mjxbite.sweep", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=cwd or ROOT,
    )


def assert_same_results(a: Path, b: Path) -> None:
    fa, fb = store.load(a), store.load(b)
    assert len(fa) == len(fb)
    np.testing.assert_array_equal(fa[list(PARAMETER_NAMES)].to_numpy(), fb[list(PARAMETER_NAMES)].to_numpy())
    for col in METRIC_NAMES:  # NaN where a part did not run: equal when both are NaN
        np.testing.assert_array_equal(fa[col].to_numpy(), fb[col].to_numpy(), err_msg=col)
    for col in ("status", "failed_step", "message", "done"):
        assert fa[col].tolist() == fb[col].tolist(), col
    ta, tb = store.load_traces(a), store.load_traces(b)
    for name in TRACE_FIELDS:
        np.testing.assert_array_equal(ta[name], tb[name], err_msg=name)


@pytest.fixture(scope="module")
def tiny_cfg(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("cfg") / "tiny.toml"
    path.write_text(tiny_text())
    return path


@pytest.fixture(scope="module")
def reference(tiny_cfg, tmp_path_factory) -> Path:
    """An uninterrupted local run of the tiny config: one batch, 2 threads."""
    out = tmp_path_factory.mktemp("ref") / "tiny.h5"
    summary = run_sweep(load_config(tiny_cfg), out, report_dir=None, progress=False, durable=False)
    assert summary.n_run == 4 and summary.counts_by_status == {"ok": 4}
    return out


def test_quick_cli_runs_and_reports(tmp_path):
    out = tmp_path / "tmp.h5"
    t0 = time.perf_counter()
    res = sweep_cli(QUICK, "--out", out, "--no-progress")
    wall = time.perf_counter() - t0
    assert res.returncode == 0, res.stderr[-2000:]
    frame = store.load(out)
    assert len(frame) == 2 and frame["done"].all() and (frame["status"] == "ok").all()
    ran = [m for m in METRIC_NAMES if m not in LOOP_METRIC_NAMES]
    assert np.isfinite(frame[ran].to_numpy()).all()
    assert frame[list(LOOP_METRIC_NAMES)].isna().all().all()  # open loop: the loop's metrics are NaN
    attrs = store.load_attrs(out)
    cfg = load_config(QUICK)
    assert attrs["config_text"] == results_config_text(cfg) and attrs["finalized"] == 1
    for key in ("mjxbite_version", "git_commit", "mujoco_version", "scene_xml", "scene_xml_sha256", "engine",
                "engine_reason", "device", "timestep_s", "nstep", "start_time", "end_time"):  # fmt: skip
        assert key in attrs, key
    assert attrs["engine"] == "cpu" and attrs["scene_xml"].startswith("<mujoco")
    assert (
        "engine cpu" in res.stdout
        and "best by total: alpha " in res.stdout
        and "best by peak:  alpha " in res.stdout
        and "head: paper preset: " in res.stdout  # what the forces are worth, said where they are read
    )
    assert "unstable: none" in res.stdout
    report = tmp_path / "tmp_report" / "index.html"
    assert report.is_file() and str(report.relative_to(tmp_path)) in res.stdout
    print(f"\nquick sweep CLI: {wall:.1f} s wall; {res.stdout.strip().splitlines()[-5]}")


def test_resume_of_a_complete_file_runs_nothing(reference, tiny_cfg, tmp_path):
    copy = tmp_path / "done.h5"
    copy.write_bytes(reference.read_bytes())
    before = copy.read_bytes()
    summary = run_sweep(load_config(tiny_cfg), copy, resume=True, report_dir=None, progress=False)
    assert summary.n_run == 0 and summary.n_already_done == 4
    assert copy.read_bytes() == before  # already finalized: not touched
    assert_same_results(copy, reference)


def test_run_options_are_not_stored_and_may_change_on_resume(reference, tiny_cfg, tmp_path, capsys):
    import hashlib

    import h5py

    stored = store.load_attrs(reference)["config_text"]
    assert "batch_size" not in stored and "workers" not in stored and 'engine = "cpu"' in stored
    copy = tmp_path / "done.h5"
    copy.write_bytes(reference.read_bytes())
    common = [str(tiny_cfg), "--out", str(copy), "--resume", "--no-report", "--no-progress"]
    # how the work is done may change, given either way; what the results depend on may not
    assert main([*common, "--set", "run.batch_size=8", "--set", "run.workers=1"]) == 0
    assert main([*common, "--batch", "8"]) == 0
    capsys.readouterr()
    assert main([*common, "--set", "run.seed=1"]) == 2
    assert "changed run.seed: 0 -> 1" in capsys.readouterr().err
    # a file written before run options left the stored text resumes through the stated rule
    with h5py.File(copy, "r+") as h5:
        old = config_to_toml(load_config(tiny_cfg))
        assert "batch_size = 0" in old
        h5.attrs["config_text"] = old
        h5.attrs["config_sha256"] = hashlib.sha256(old.encode()).hexdigest()
    assert main([*common, "--set", "run.batch_size=2"]) == 0
    capsys.readouterr()
    assert main([*common, "--set", "scene.timestep_s=1e-3"]) == 2
    assert "different config" in capsys.readouterr().err


def test_a_file_that_predates_a_changed_default_keeps_its_meaning(reference, tiny_cfg, tmp_path, capsys):
    import hashlib

    import h5py

    # Files written before timing.exit_pivot existed ran with the lip-centre pivot, today's default is
    # the spoon tip: resuming one under today's default would mix the two pivots in one file.
    copy = tmp_path / "old.h5"
    copy.write_bytes(reference.read_bytes())
    text = config_to_toml(load_config(tiny_cfg), run_options=False)
    assert 'exit_pivot = "spoon_tip"' in text
    old = text.replace('exit_pivot = "spoon_tip"\n', "")
    with h5py.File(copy, "r+") as h5:
        h5.attrs["config_text"] = old
        h5.attrs["config_sha256"] = hashlib.sha256(old.encode()).hexdigest()
    common = [str(tiny_cfg), "--out", str(copy), "--resume", "--no-report", "--no-progress"]
    assert main(common) == 2
    assert "timing.exit_pivot" in capsys.readouterr().err
    assert main([*common, "--set", 'timing.exit_pivot="lip_centre"']) == 0


def test_kill_minus_nine_then_resume_equals_uninterrupted(reference, tiny_cfg, tmp_path):
    out = tmp_path / "killed.h5"
    cmd = [sys.executable, "-m", "mjxbite.sweep", str(tiny_cfg), "--out", str(out), "--batch", "1",
           "--workers", "1", "--no-report", "--no-progress"]  # fmt: skip
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 240
        done = 0
        while time.monotonic() < deadline and proc.poll() is None:
            if out.exists():
                try:
                    done = int(store.load(out)["done"].sum())
                except store.StoreError:
                    done = 0  # created but not readable yet (between mkstemp and rename)
                if done >= 1:
                    break
            time.sleep(0.1)
        assert proc.poll() is None, "the sweep ended before it could be killed"
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    after_kill = store.load(out)
    assert 1 <= after_kill["done"].sum() < 4
    res = sweep_cli(tiny_cfg, "--out", out, "--resume", "--no-report", "--no-progress", "--batch", "1")
    assert res.returncode == 0, res.stderr[-2000:]
    assert f"resuming {out}: {int(after_kill['done'].sum())}/4 done" in res.stdout
    frame = store.load(out)
    assert len(frame) == 4 and frame["done"].all()
    assert not Path(str(out) + ".journal").exists()
    assert_same_results(out, reference)
    # A second resume runs nothing.
    res = sweep_cli(tiny_cfg, "--out", out, "--resume", "--no-report", "--no-progress")
    assert res.returncode == 0 and "nothing to run" in res.stdout


def _error_line(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "\n" not in err, err
    return err


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        ("[scene]\ntimestp_s = 1e-3\n", "unknown key 'scene.timestp_s'"),
        ('[scene]\ntimestep_s = "fast"\n', "wrong type for 'scene.timestep_s'"),
        ("[scene]\ntimestep_s = 0.5\n", "out of range"),
        ("[grid]\nentry_angle_deg = []\ninsertion_depth_mm = []\nexit_angle_deg = []\nexit_depth_mm = []\n", "grid is empty"),
    ],
)  # fmt: skip
def test_bad_config_is_one_line_exit_2(tmp_path, capsys, extra, needle):
    cfg = tmp_path / "bad.toml"
    cfg.write_text(f'name = "bad"\n{extra}')
    out = tmp_path / "bad.h5"
    assert main([str(cfg), "--out", str(out), "--no-progress"]) == 2
    assert needle in _error_line(capsys)
    assert not out.exists()


def test_set_overrides_a_config_key_and_names_a_typo(tmp_path, capsys):
    cfg = tmp_path / "one.toml"
    cfg.write_text(tiny_text([(90, 70, 90, 10)], name="one"))
    bad = tmp_path / "bad.h5"
    assert main([str(cfg), "--set", "scene.iteratons=30", "--out", str(bad), "--no-progress"]) == 2
    assert "unknown key 'scene.iteratons'" in _error_line(capsys) and not bad.exists()
    out = tmp_path / "one.h5"
    args = ["--set", "scene.iterations=30", "--set", "scene.tolerance=1e-6", "--no-report", "--no-progress"]
    assert main([str(cfg), "--out", str(out), *args]) == 0
    stored = parse_config(store.load_attrs(out)["config_text"])
    assert (stored.scene.iterations, stored.scene.tolerance) == (30, 1e-6)


def test_depth_past_the_cavity_is_an_input_error_before_writing(tmp_path, capsys):
    cfg = tmp_path / "deep.toml"
    cfg.write_text(tiny_text([(90, 70, 90, 10), (90, 120, 90, 10)], name="deep"))
    out = tmp_path / "deep.h5"
    assert main([str(cfg), "--out", str(out), "--no-progress"]) == 2
    err = _error_line(capsys)
    assert "grid point 1 (entry_angle_deg=90, insertion_depth_mm=120" in err and "oral cavity" in err
    assert not out.exists() and not Path(str(out) + ".journal").exists()


def test_unwritable_output_folder(tmp_path, capsys, tiny_cfg):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    assert main([str(tiny_cfg), "--out", str(blocker / "x.h5"), "--no-progress"]) == 2
    assert "does not exist" in _error_line(capsys)
    if os.geteuid() != 0:  # root writes anywhere
        ro = tmp_path / "ro"
        ro.mkdir()
        ro.chmod(0o500)
        try:
            assert main([str(tiny_cfg), "--out", str(ro / "x.h5"), "--no-progress"]) == 2
            assert "not writable" in _error_line(capsys)
        finally:
            ro.chmod(0o700)


def test_existing_corrupt_or_foreign_files_are_refused_unchanged(reference, tiny_cfg, tmp_path, capsys):
    existing = tmp_path / "existing.h5"
    existing.write_bytes(reference.read_bytes())
    before = existing.read_bytes()
    # 1. existing file without --resume/--force
    assert main([str(tiny_cfg), "--out", str(existing), "--no-progress"]) == 2
    assert "already exists" in _error_line(capsys)
    # 2. a different config into the existing file, with --resume
    other = tmp_path / "other.toml"
    other.write_text(tiny_text(POINTS[:2]))
    assert main([str(other), "--out", str(existing), "--resume", "--no-progress"]) == 2
    assert "different config" in _error_line(capsys)
    assert existing.read_bytes() == before
    # 3. a corrupt HDF5 file given to --resume
    corrupt = tmp_path / "corrupt.h5"
    blob = bytearray(before)
    blob[: len(blob) // 2] = bytes(len(blob) // 2)
    corrupt.write_bytes(bytes(blob))
    assert main([str(tiny_cfg), "--out", str(corrupt), "--resume", "--no-progress"]) == 2
    assert "not a readable mjxbite results file" in _error_line(capsys)
    assert corrupt.read_bytes() == bytes(blob)
    # The same refusals through the real command line (exit status 2, one line).
    res = sweep_cli(other, "--out", existing, "--resume")
    assert res.returncode == 2 and res.stderr.strip().startswith("error: ")
    assert len(res.stderr.strip().splitlines()) == 1
    assert existing.read_bytes() == before


def test_ray_actors_equal_local_run(reference, tiny_cfg, tmp_path):
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        out = tmp_path / "ray.h5"
        t0 = time.perf_counter()
        summary = run_sweep(
            load_config(tiny_cfg), out, ray_address="local", workers=2, batch_size=1,
            report_dir=None, progress=False, durable=False,
        )  # fmt: skip
        wall = time.perf_counter() - t0
    finally:
        ray.shutdown()
    assert summary.n_run == 4
    assert store.load_attrs(out)["ray_address"] == "local"
    assert_same_results(out, reference)
    print(f"\nray (2 actors): {wall:.1f} s wall, equal to the local run trajectory by trajectory")


def test_ray_missing_says_how_to_install(monkeypatch, tiny_cfg, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    assert main([str(tiny_cfg), "--out", str(tmp_path / "x.h5"), "--ray", "local", "--no-progress"]) == 2
    assert 'pip install -e ".[distributed]"' in _error_line(capsys)
    assert not (tmp_path / "x.h5").exists()


def test_resume_refuses_a_head_rebuilt_into_the_same_folder(tmp_path):
    """The config names the head folder by path: a rebuild there must not be mixed into the file."""
    import shutil

    from mjxbite.engines.cpu import CpuEngine
    from mjxbite.head.build import SHIPPED_DEFAULT_DIR
    from mjxbite.scene import scene_from_config
    from mjxbite.sweep import provenance, sweep_nstep

    head = tmp_path / "head"
    shutil.copytree(SHIPPED_DEFAULT_DIR, head)
    text = tiny_text(points=POINTS[:2]).replace("[head]\nvertices = 342\n", f'[head]\nsource = "{head}"\n')
    cfg = parse_config(text, source="tiny.toml")
    scene = scene_from_config(cfg)
    points = cfg.points()
    nstep = sweep_nstep(cfg, points, scene.max_insertion_depth_mm)
    out = tmp_path / "r.h5"
    prov = provenance(cfg, scene, CpuEngine(), "test", nstep)
    config_text = config_to_toml(cfg)
    store.SweepStore.create(
        out, params=points, nstep=nstep, dt=cfg.scene.timestep_s, config_text=config_text, provenance=prov
    ).close()
    xml = (head / "head.xml").read_text()
    (head / "head.xml").write_text(xml.replace('mass="0.0136612"', 'mass="0.0136613"', 1))  # "rebuilt"
    with pytest.raises(store.StoreError, match="written with a different compiled scene"):
        run_sweep(cfg, out, resume=True, report_dir=None, progress=False, verbose=False)
    assert store.load(out)["done"].sum() == 0  # nothing written


def test_batches_fit_the_memory_or_are_refused_with_the_numbers():
    from mjxbite.sweep import BATCH_BYTES_PER_STEP, SweepInputError, fit_batch_size

    per = 1000 * (BATCH_BYTES_PER_STEP + 8)  # one trajectory of 1000 steps, one actuator
    available = 10 * per  # half of it, 5 trajectories, may be used
    assert fit_batch_size(0, 4, 1000, 1, available) == 0  # fits in one batch
    assert fit_batch_size(0, 20_736, 1000, 1, available) == 5  # a 12^4 grid: batches that fit
    assert fit_batch_size(3, 20_736, 1000, 1, available) == 3
    with pytest.raises(SweepInputError, match=r"a batch of 8 trajectories .* use --batch 5 or less"):
        fit_batch_size(8, 20_736, 1000, 1, available)
    with pytest.raises(SweepInputError, match="one trajectory of 1000 steps needs"):
        fit_batch_size(0, 1, 1000, 1, per)


def test_output_paths_are_checked_before_any_work(tmp_path, capsys):
    folder = tmp_path / "results"
    folder.mkdir()
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    assert main([str(QUICK), "--out", str(folder), "--no-progress"]) == 2
    assert f"--out {folder} is a folder: give a results file, e.g. {folder / 'quick.h5'}" in _error_line(
        capsys
    )
    out = tmp_path / "r.h5"
    assert main([str(QUICK), "--out", str(out), "--report", str(a_file), "--no-progress"]) == 2
    assert "is a file: give a folder for the report" in _error_line(capsys)
    assert main([str(QUICK), "--out", str(out), "--report", str(a_file / "sub"), "--no-progress"]) == 2
    assert "is a file, not a folder" in _error_line(capsys)
    assert not out.exists()  # refused before the results file was made


def test_a_config_file_name_with_spaces_names_the_sweep(tmp_path):
    path = tmp_path / "my quick sweep.toml"
    path.write_text(QUICK.read_text().replace('name = "quick"\n', ""))
    assert load_config(path).name == "my_quick_sweep"


def test_results_files_follow_the_umask(tmp_path):
    import stat

    old = os.umask(0o022)
    try:
        path = tmp_path / "p.h5"
        store.SweepStore.create(
            path, params=np.zeros((1, 4)), nstep=2, dt=0.01, config_text="x", provenance={}
        ).close()
    finally:
        os.umask(old)
    assert stat.S_IMODE(path.stat().st_mode) == 0o644


def test_a_ray_worker_compiles_the_drivers_scene_or_refuses(tmp_path):
    """Actors get the driver's head, not a build of their own; another scene is refused, not mixed in."""
    import hashlib

    from mjxbite.scene import scene_from_config
    from mjxbite.sweep import SweepInputError, SweepWorker

    cfg = parse_config(tiny_text(points=POINTS[:1]), source="tiny.toml")
    text = config_to_toml(cfg)
    scene = scene_from_config(cfg)
    sha = hashlib.sha256(scene.xml.encode()).hexdigest()
    worker = SweepWorker(text, "cpu", 1, scene.head_xml, scene.head_info, sha)
    assert worker.scene.xml == scene.xml
    other = scene.head_xml.replace('mass="0.0136612"', 'mass="0.0136613"', 1)  # another build's head
    with pytest.raises(SweepInputError, match="a Ray actor compiled another scene than the driver"):
        SweepWorker(text, "cpu", 1, other, scene.head_info, sha)


def test_a_bite_that_did_not_run_has_nan_metrics_not_zeros():
    """At dt 10 ms the flex M+K solve fails at step 0: the bite is labelled and has no numbers."""
    from mjxbite.engines.cpu import CpuEngine
    from mjxbite.scene import scene_from_config
    from mjxbite.sweep import simulate_points

    cfg = parse_config(
        tiny_text(points=POINTS[:1]).replace("timestep_s = 2e-3", "timestep_s = 1e-2"), source="t.toml"
    )
    out = simulate_points(cfg, scene_from_config(cfg), CpuEngine(workers=1), cfg.points())
    assert out.status.tolist() != [1], "this bite was expected to fail"
    assert all(np.isnan(values[0]) for values in out.metrics.values())
    assert np.isnan(out.maps["vertex_impulse_n_s"][0]).all()
