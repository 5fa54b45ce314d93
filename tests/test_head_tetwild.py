"""fTetWild in a child process: a run returns its mesh, one past its limit is stopped and leaves no process,
a failure is named, and a build goes on past a stalled trial."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from mjxbite.head import tetra
from mjxbite.head.tetra import TetError, tetrahedralize
from mjxbite.head.tetwild import tetwild

COARSE = {"edge_length_fac": 0.15, "optimize": False, "coarsen": True, "num_threads": 1}


def tetwild_children() -> list[int]:
    """This process's fTetWild children still alive (Linux: /proc)."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            cmdline = (stat.parent / "cmdline").read_bytes()
        except OSError:  # gone while we looked
            continue
        if int(fields[1]) == os.getpid() and b"mjxbite.head.tetwild" in cmdline and fields[0] != "Z":
            found.append(int(stat.parent.name))
    return found


@pytest.fixture(scope="module")
def small_surface(procedural_surface):
    return tetra._decimate(procedural_surface.mesh, 200)


def test_a_run_within_its_limit_returns_a_tet_mesh(small_surface):
    verts, tets = tetwild(*small_surface, **COARSE)
    assert verts.dtype == np.float64 and verts.shape[1] == 3
    assert tets.dtype == np.int64 and tets.shape[1] == 4 and len(tets) > 100
    assert tets.min() >= 0 and tets.max() < len(verts)
    assert not tetwild_children()


def test_a_run_past_its_limit_is_stopped_and_leaves_no_process(small_surface):
    with pytest.raises(
        TimeoutError, match=r"fTetWild ran past 0\.01 s on a \d+-vertex surface and was stopped"
    ):
        tetwild(*small_surface, time_limit_s=0.01, **COARSE)
    assert not tetwild_children()


def test_a_failure_in_the_child_is_named(small_surface):
    with pytest.raises(
        RuntimeError, match=r"fTetWild failed on a .*\(exit code 1\): TypeError.*no_such_option"
    ):
        tetwild(*small_surface, no_such_option=1)


def test_a_build_whose_every_trial_runs_past_the_limit_says_so(procedural_surface):
    with pytest.raises(TetError, match=r"no fTetWild trial gave usable elements \(last: fTetWild ran past"):
        tetrahedralize(procedural_surface.mesh, 150, max_trials=2, time_limit_s=0.01)


def test_a_stalled_trial_is_one_trial_and_the_next_meshes_one_vertex_more(procedural_surface, monkeypatch):
    """fTetWild's stalls are not reproducible, so the first run is made to stall by its limit: the real run
    with no time to finish."""
    runs: list[int] = []
    real = tetra.tetwild

    def stalls_once(verts, faces, *, time_limit_s, **options):
        runs.append(len(verts))
        return real(verts, faces, time_limit_s=0.01 if len(runs) == 1 else time_limit_s, **options)

    monkeypatch.setattr(tetra, "tetwild", stalls_once)
    said: list[str] = []
    tetrahedralize(procedural_surface.mesh, 150, progress=said.append)
    monkeypatch.undo()
    counts = [int(line.split(": ")[1].split()[0]) for line in said]
    stalled = ["ran past" in line for line in said]
    assert "ran past 0.01 s" in said[0] and not stalled[-1] and len(runs) == len(said)
    # A later trial may stall for real (CI saw one past 120 s): each stall, forced or not, is one trial and
    # the next meshes one vertex more.
    assert all(counts[i + 1] == counts[i] + 1 for i in range(len(said) - 1) if stalled[i]), said


def test_a_trial_far_off_the_target_is_followed_by_one_sized_by_the_ratio(procedural_surface, monkeypatch):
    """The first trial meshes a surface decimated to a third of its size, so its count lands far below the
    target; the next trials must step by the count's ratio. Halving towards the whole 57,024-vertex
    surface spent all ten trials above the target and raised."""
    real = tetra._decimate
    calls: list[int] = []

    def halved_once(surface, n_surface):
        calls.append(n_surface)
        return real(surface, n_surface // 3 if len(calls) == 1 else n_surface)

    monkeypatch.setattr(tetra, "_decimate", halved_once)
    said: list[str] = []
    mesh = tetrahedralize(procedural_surface.mesh, 342, progress=said.append)
    assert abs(mesh.nvert - 342) <= 0.12 * 342, said
    assert len(said) <= 5 and max(calls) < 4 * calls[0], said
