"""An optimisation over a tiny population end to end on C MuJoCo: the shipped head and one procedural
head built by the test (342 vertices, as the shipped head), one generation of four bites whose segment duration is searched
too, the worst-case objective, then the mean over the same heads and bites. Each stored objective must
be its per-head evaluations combined, so a wrong aggregate fails here whatever ``score_generation`` says.

Why this setting (docs/optimisation.md, "Measured"): 120-vertex procedural heads diverged at dt 2 ms on
the tests' tiny timing; 200-vertex ones finished every short bite but fail the head check (rest sag
18 mm, 47-71 elements inverted by the jaw cycle, in two builds), which a population member must pass
(``population.build_population`` refuses it). At 342 vertices a mouth 24.3 mm wide (half) failed it in
4 of 5 builds (lower-lip corners sagging 12-19 mm), the default 26 mm in none of 5: the member's mouth
stays near the default. The bites are
short (duration mode, 40-80 ms segments, the spoon starting 10 mm from the lips: about 0.4 s a bite).
"""

from __future__ import annotations

import dataclasses
import json

import numpy as np

from mjxbite.config import parse_optimisation_config
from mjxbite.optimize import run_optimisation
from mjxbite.store.evaluations import load_candidates, load_evaluations, load_run_attrs

CONFIG = """
name = "population"
[head]
vertices = 342
material_convention = "mujoco3"
[scene]
timestep_s = 2e-3
[timing]
mode = "duration"
segment_s = 0.06
start_offset_mm = 10.0
settle_s = 0.02
close_s = 0.05
bite_hold_s = 0.02
jaw_open_deg = 15.0
[run]
engine = "cpu"
[optimize]
generations = 1
candidates_per_generation = 4
seed = 1
aggregate = "worst"
objective = "soft_impulse_n_s"
constraints = ["bone_impulse_n_s <= 0"]
entry_angle_deg = [85.0, 95.0]
insertion_depth_mm = [40.0, 60.0]
exit_angle_deg = [85.0, 95.0]
exit_depth_mm = [0.0, 20.0]
segment_s = [0.04, 0.08]
report_best = 0
[population]
heads = 1
vertices = 342
mouth_half_width_mm = [25.5, 26.5]
young_pa = [4e4, 6e4]
"""
OBJECTIVE = "soft_impulse_n_s"
NAMES = ["entry_angle_deg", "insertion_depth_mm", "exit_angle_deg", "exit_depth_mm", "segment_s"]


def _run(cfg, out):
    return run_optimisation(
        cfg, out, force=True, workers=2, progress=False, report=False, echo=lambda _s: None
    )


def _per_head(evaluations) -> np.ndarray:
    """(heads, candidates) objective of every bite on every head, from the stored evaluations."""
    table = evaluations.pivot(index="head", columns="candidate", values=OBJECTIVE)
    return table.sort_index().to_numpy()


def test_a_population_objective_is_its_heads_evaluations_combined(tmp_path):
    worst_cfg = parse_optimisation_config(CONFIG)
    out = tmp_path / "pop.h5"
    summary = _run(worst_cfg, out)
    assert summary.n_heads == 2 and summary.n_evaluations == 8
    heads = [h["name"] for h in json.loads(load_run_attrs(out)["heads_json"])]
    assert heads == ["base", "head_00"] and (tmp_path / "pop_heads" / "head_00" / "head.json").is_file()
    evaluations, candidates = load_evaluations(out), load_candidates(out)
    assert (evaluations["status"] == "ok").all(), evaluations["status"].tolist()
    per_head = _per_head(evaluations)
    assert np.isfinite(per_head).all() and (per_head > 0).all()
    # The heads differ, so the worst and the mean differ and a wrong aggregate shows: by far more than the
    # 1e-12 the objectives are checked to below. How much is fTetWild's build of the member (its material
    # and mouth are drawn near the base's): 0.3-9% per bite in one CI run, which a 10% bound failed.
    assert (np.abs(per_head[0] - per_head[1]) > 0.01 * per_head.max(axis=0)).any()
    feasible = candidates["violation"].to_numpy() == 0
    assert feasible.any()
    np.testing.assert_allclose(candidates["objective"].to_numpy(), per_head.max(axis=0), rtol=1e-12)

    # The searched segment duration: within its bounds, and what every head simulated.
    segment = candidates["segment_s"].to_numpy()
    assert ((segment >= 0.04) & (segment <= 0.08)).all() and len(np.unique(segment)) == 4
    for head in (0, 1):
        on_head = evaluations[evaluations["head"] == head].sort_values("candidate")
        np.testing.assert_array_equal(on_head["segment_s"].to_numpy(), segment)

    # The mean over the same heads (the folder is reused, not rebuilt) and the same first bites.
    built = (tmp_path / "pop_heads" / "head_00" / "head.json").stat().st_mtime_ns
    mean_cfg = dataclasses.replace(
        worst_cfg, optimize=dataclasses.replace(worst_cfg.optimize, aggregate="mean")
    )
    _run(mean_cfg, out)
    assert (tmp_path / "pop_heads" / "head_00" / "head.json").stat().st_mtime_ns == built
    again, mean_candidates = load_evaluations(out), load_candidates(out)
    np.testing.assert_array_equal(again[NAMES].to_numpy(), evaluations[NAMES].to_numpy())
    np.testing.assert_array_equal(_per_head(again), per_head)  # C MuJoCo: the same bites, the same numbers
    np.testing.assert_allclose(mean_candidates["objective"].to_numpy(), per_head.mean(axis=0), rtol=1e-12)


def test_a_graded_base_grades_the_members_and_their_folders_are_sources():
    """A base head graded at the mouth (``head.mouth_vertices``) is built so for each member, whose config
    then names its folder with no grading of its own (a folder is built already: the config would refuse)."""
    from mjxbite.config import default_config, with_overrides
    from mjxbite.population import _member_config, members_from

    base = with_overrides(default_config(), {"head.mouth_vertices": 3000, "head.lip_max_edge_mm": 7})
    member = _member_config(base, "/heads/head_00", {"young_pa": 3e4})
    assert (member.head.source, member.head.mouth_vertices, member.head.young_pa) == (
        "/heads/head_00",
        0,
        3e4,
    )
    assert member.head.lip_max_edge_mm == 7  # the refinement applies to a folder as well
    same = _member_config(base, "default", {})  # a member differing in material only keeps the base's mesh
    assert same.head.mouth_vertices == 3000
    stored = [{"name": "base", "source": "default", "young_pa": 5e4, "parameters": {}}]
    assert members_from(base, stored)[0].config.head.mouth_vertices == 3000
