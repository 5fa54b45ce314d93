"""mjxbite.optimize without the simulator: config checks, scoring, clipping, the sampler's JSON state,
the population's draws and shapes, and the evaluation store (docs/optimisation.md)."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from mjxbite import schema
from mjxbite.config import (
    BOUNDARY_HANDLINGS,
    OPTIONAL_PARAMETERS,
    ConfigError,
    config_hash,
    load_optimisation_config,
    optimisation_config_text,
    parse_config,
    parse_optimisation_config,
)
from mjxbite.optimize import (
    FAILED_VALUE,
    INFEASIBLE_VALUE,
    bites_for_head,
    score_generation,
)
from mjxbite.optimize.__main__ import main
from mjxbite.optimize.samplers import CmaesSampler, SamplerStateError, restore
from mjxbite.population import build_population, draw_parameters, head_shape, members_from, split_population
from mjxbite.store import StoreError
from mjxbite.store.evaluations import (
    EvaluationStore,
    Generation,
    load_candidates,
    load_evaluations,
    load_parameter_names,
    load_run_attrs,
)
from mjxbite.trajectory import ParameterError, TrajectoryTiming, plan_batch


def test_unknown_objective_names_the_key_and_the_valid_names(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('[optimize]\nobjective = "soft_impuls_n_s"\n')
    with pytest.raises(ConfigError) as err:
        parse_optimisation_config(path.read_text(), str(path))
    msg = str(err.value)
    assert "'optimize.objective'" in msg and "soft_impulse_n_s, bone_impulse_n_s" in msg
    assert "did you mean 'soft_impulse_n_s'" in msg
    assert main([str(path)]) == 2  # the command line: one line "error: ...", exit 2


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ('[optimize]\nobjective = "peak_pressure_kpa"', "does not converge"),
        ('[optimize]\nconstraints = ["peak_pressure_kpa <= 100"]', "does not converge"),
        ('[optimize]\nconstraints = ["bone_impulse_n_s < 0"]', 'is not "metric <= value"'),
        ("[optimize]\nentry_angle_deg = [100.0, 90.0]", "high is below low"),
        ("[optimize]\nexit_depth_mm = [0.0, 60.0]", "cannot exit deeper"),
        ("[optimize]\ncandidates_per_generation = 2", "below 4"),
        ("[grid]\nmode = 'zip'", "has no 'grid'"),
        ("[population]\nhead_scale = [0.5, 1.0]", "out of range"),
        ("[population]\ninclude_base = false", "population is empty"),
    ],
)
def test_bad_optimisation_configs_are_refused(text, needle):
    with pytest.raises(ConfigError, match=needle):
        parse_optimisation_config(text)


@pytest.mark.parametrize("name", ["optimise_default", "optimise_population", "optimise_timing"])
def test_shipped_optimisation_configs_load(name):
    from pathlib import Path

    cfg = load_optimisation_config(Path(__file__).resolve().parents[1] / "sweeps" / f"{name}.toml")
    assert (
        cfg.name == name and cfg.optimize.generations * max(cfg.optimize.candidates_per_generation, 8) <= 150
    )


def test_sweep_hashes_do_not_see_the_optimisation_sections():
    cfg = parse_optimisation_config('name = "default"\n[optimize]\ngenerations = 3\n')
    assert config_hash(cfg.sweep) == config_hash(parse_config('name = "default"\n'))


def _metrics(**columns: list[float]) -> dict[str, np.ndarray]:
    return {name: np.asarray(values, float) for name, values in columns.items()}


def test_scores_rank_feasible_then_infeasible_then_failed():
    cfg = parse_optimisation_config(
        '[optimize]\naggregate = "worst"\nconstraints = ["bone_impulse_n_s <= 0", "soft_robust_peak_force_n <= 5"]'
    ).optimize
    heads = [
        _metrics(
            soft_impulse_n_s=[1.0, 2.0, 3.0, 1.0],
            bone_impulse_n_s=[0, 0, 0.2, 0],
            soft_robust_peak_force_n=[1, 1, 1, 1],
        ),
        _metrics(
            soft_impulse_n_s=[3.0, 2.5, 1.0, 1.0],
            bone_impulse_n_s=[0, 0, 0, 0],
            soft_robust_peak_force_n=[1, 6, 1, 1],
        ),
    ]
    finished = np.array([[True, True, True, True], [True, True, True, False]])
    values, objective, violation = score_generation(heads, finished, cfg)
    assert objective[:3].tolist() == [3.0, 2.5, 3.0]  # the worst head
    assert values[0] == 3.0 and violation[0] == 0
    assert values[1] == INFEASIBLE_VALUE + 1.0 and values[2] == pytest.approx(INFEASIBLE_VALUE + 0.2)
    assert values[3] == FAILED_VALUE and np.isnan(objective[3])
    mean = parse_optimisation_config("[optimize]").optimize
    assert score_generation(heads, finished, mean)[1][:3].tolist() == [2.0, 2.25, 2.0]


def test_each_head_clips_the_insertion_depth_to_its_cavity():
    bites = np.array([[90.0, 95.0, 90.0, 40.0], [90.0, 60.0, 90.0, 10.0]])
    clipped = bites_for_head(bites, 70.0)
    assert clipped[:, 1].tolist() == [70.0, 60.0] and clipped[:, 3].tolist() == [40.0, 10.0]
    assert bites_for_head(bites, 30.0)[:, 3].tolist() == [30.0, 10.0]  # never exits deeper than it went


@pytest.mark.parametrize("boundary", BOUNDARY_HANDLINGS)
def test_a_restored_sampler_continues_as_the_uninterrupted_one(boundary):
    def f(x: np.ndarray) -> np.ndarray:
        return ((x - 0.3) ** 2).sum(axis=1)

    a = CmaesSampler(4, seed=7, boundary=boundary)
    for _ in range(3):
        x = a.ask()
        a.tell(x, f(x))
    b = restore(json.loads(json.dumps(a.state(), allow_nan=False)))  # plain JSON, no pickle
    for _ in range(2):
        xa, xb = a.ask(), b.ask()
        np.testing.assert_array_equal(xa, xb)
        assert ((xa >= 0) & (xa <= 1)).all()
        a.tell(xa, f(xa))
        b.tell(xb, f(xb))


def test_projection_reaches_an_optimum_on_a_bound_and_resampling_does_not():
    def f(x: np.ndarray) -> np.ndarray:  # lowest at the corner x = 0 of the box, rising inside it
        return 1.0 + x.sum(axis=1)

    on_bound = {}
    for boundary in BOUNDARY_HANDLINGS:
        sampler = CmaesSampler(4, seed=3, boundary=boundary)
        for _ in range(12):
            x = sampler.ask()
            assert ((x >= 0) & (x <= 1)).all()
            sampler.tell(x, f(x))
        on_bound[boundary] = int((x == 0.0).sum())  # coordinates of the last generation on their bound
    assert on_bound["project"] >= x.size // 4 and on_bound["resample"] == 0


def test_a_projecting_sampler_is_told_the_candidates_it_asked():
    sampler = CmaesSampler(4, seed=0, boundary="project")
    x = sampler.ask()
    with pytest.raises(ValueError, match="candidates of the last ask"):
        sampler.tell(x[::-1], np.arange(len(x), dtype=float))
    sampler.tell(x, np.arange(len(x), dtype=float))
    with pytest.raises(ValueError, match="candidates of the last ask"):
        sampler.tell(x, np.arange(len(x), dtype=float))  # told twice


def test_a_sampler_state_stored_before_the_boundary_option_resamples():
    state = CmaesSampler(4, seed=1, boundary="resample").state()
    del state["boundary"]
    assert restore(state).boundary == "resample"
    with pytest.raises(SamplerStateError, match="boundary handling 'clip'"):
        restore({**state, "boundary": "clip"})


def test_population_draws_one_value_per_stratum_within_the_ranges():
    draws = draw_parameters({"head_scale": (0.9, 1.1), "young_pa": (3e4, 8e4)}, 5, seed=1)
    assert draws == draw_parameters({"head_scale": (0.9, 1.1), "young_pa": (3e4, 8e4)}, 5, seed=1)
    scale = np.array([d["head_scale"] for d in draws])
    assert sorted(np.floor((scale - 0.9) / 0.04).astype(int).tolist()) == [0, 1, 2, 3, 4]
    shape = head_shape({"head_scale": 1.1, "cavity_depth_mm": 80.0, "jaw_opening_deg": 12.0})
    assert shape.cavity.depth_m == pytest.approx(0.08) and shape.rest_jaw_deg == 12.0
    assert shape.cranium_semi_axes_m[0] == pytest.approx(1.1 * 0.098)


def test_a_population_that_varies_the_tissue_only_shares_the_base_head(tmp_path):
    cfg = parse_optimisation_config("[population]\nheads = 2\nyoung_pa = [3e4, 8e4]\n")
    members = build_population(cfg, tmp_path / "heads")
    assert [m.name for m in members] == ["base", "head_00", "head_01"]
    assert {m.config.head.source for m in members} == {cfg.sweep.head.source}
    moduli = sorted(m.config.head.young_pa for m in members[1:])
    assert 3e4 <= moduli[0] < 5.5e4 <= moduli[1] <= 8e4  # one draw per stratum
    assert not (tmp_path / "heads").exists() or not any((tmp_path / "heads").iterdir())
    again = members_from(cfg.sweep, [m.as_dict() for m in members])
    assert [(m.config.head.source, m.config.head.young_pa) for m in again] == [
        (m.config.head.source, m.config.head.young_pa) for m in members
    ]


def test_held_out_heads_are_the_last_drawn_kept_apart_with_their_own_tissue(tmp_path):
    text = "[population]\nheads = 3\nyoung_pa = [3e4, 8e4]\n"
    whole = build_population(parse_optimisation_config(text), tmp_path / "heads")
    cfg = parse_optimisation_config(text + "hold_out = 2\n")
    trained, held = split_population(cfg, tmp_path / "heads")
    assert [m.name for m in trained] == ["base", "head_00"] and [m.name for m in held] == [
        "head_01",
        "head_02",
    ]
    assert [m.config.head.young_pa for m in trained + held] == [m.config.head.young_pa for m in whole]
    assert split_population(parse_optimisation_config(text), tmp_path / "heads")[1] == []
    assert build_population(cfg, tmp_path / "heads") == trained
    assert "hold_out = 2" in optimisation_config_text(cfg)  # another split is another run
    assert "hold_out" not in optimisation_config_text(parse_optimisation_config(text))  # old runs' hash


@pytest.mark.parametrize(
    ("text", "match"),
    [
        (
            "heads = 2\nhold_out = 3",
            r"'population.hold_out' 3 must be an int from 1 to 'population.heads' \(2\)",
        ),
        ("heads = 2\nhold_out = 0", r"'population.hold_out' 0 must be an int from 1"),
        ("heads = 2\nhold_out = 2\ninclude_base = false", "holds out every head: nothing is left"),
    ],
)
def test_a_hold_out_that_leaves_nothing_or_exceeds_the_heads_is_refused(text, match):
    with pytest.raises(ConfigError, match=match):
        parse_optimisation_config(f"[population]\n{text}\n")


def _generation(g: int, state: dict) -> Generation:
    c, heads = 2, 2
    return Generation(
        generation=g,
        candidate_params=np.full((c, 4), 10.0 + g),
        values=np.array([1.0, INFEASIBLE_VALUE]),
        objectives=np.array([1.0 - 0.1 * g, 0.5]),
        violations=np.array([0.0, 0.3]),
        candidate=np.tile(np.arange(c), heads),
        head=np.repeat(np.arange(heads), c),
        params=np.full((c * heads, 4), 10.0 + g),
        status=np.full(c * heads, int(schema.Status.OK)),
        metrics={name: np.full(c * heads, float(g)) for name in schema.METRIC_NAMES},
        sampler_state=state,
    )


def test_the_evaluation_store_appends_generations_and_refuses_another_config(tmp_path):
    path = tmp_path / "run.h5"
    with EvaluationStore.create(
        path, config_text="a = 1\n", heads=[{"name": "base"}], provenance={}
    ) as store:
        store.append(_generation(0, {"g": 0}))
        with pytest.raises(StoreError, match="appended in order"):
            store.append(_generation(2, {}))
        store.append(_generation(1, {"g": 1}))
    with EvaluationStore.open_resume(path, config_text="a = 1\n") as store:
        assert store.n_generations == 2 and store.sampler_state() == {"g": 1}
        assert store.heads() == [{"name": "base"}]
    evaluations, candidates = load_evaluations(path), load_candidates(path)
    assert len(evaluations) == 8 and set(evaluations["status"]) == {"ok"}
    assert candidates["best_so_far"].tolist() == [1.0, 1.0, 0.9, 0.9]  # the infeasible 0.5 never counts
    with pytest.raises(StoreError, match="different config"):
        EvaluationStore.open_resume(path, config_text="a = 2\n")


DURATION = '[timing]\nmode = "duration"\n'
CLOSED = '[timing]\nbite_mode = "closed_loop"\n'


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("[optimize]\njaw_torque_cap_nm = [4.0, 8.0]", 'only with timing.bite_mode = "closed_loop"'),
        ("[optimize]\nsegment_s = [0.5, 2.0]", 'only with timing.mode = "duration"'),
        (DURATION + "[optimize]\napproach_speed_m_s = [0.05, 0.15]", 'only with timing.mode = "speed"'),
        (DURATION + "[optimize]\nsegment_s = [0.0, 2.0]", "out of range"),
        (CLOSED + "[optimize]\njaw_torque_cap_nm = [8.0, 4.0]", "high is below low"),
    ],
)
def test_optional_parameters_are_refused_where_they_mean_nothing(text, needle):
    with pytest.raises(ConfigError, match=needle):
        parse_optimisation_config(text)


def test_the_open_loop_jaw_cap_error_names_the_key_and_the_fix():
    with pytest.raises(ConfigError) as err:
        parse_optimisation_config("[optimize]\njaw_torque_cap_nm = [4.0, 8.0]")
    assert err.value.key == "optimize.jaw_torque_cap_nm"
    assert 'set timing.bite_mode = "closed_loop" or remove' in str(err.value)
    assert "position servo" in str(err.value)


def test_optional_parameters_join_the_search_and_the_hash_but_not_when_left_out():
    plain = parse_optimisation_config(DURATION)
    searched = parse_optimisation_config(DURATION + "[optimize]\nsegment_s = [0.5, 2.0]\n")
    assert plain.optimize.parameter_names() == schema.PARAMETER_NAMES
    assert searched.optimize.parameter_names() == (*schema.PARAMETER_NAMES, "segment_s")
    assert searched.optimize.bounds()[-1].tolist() == [0.5, 2.0]
    # left out, a key is not in the canonical text: the hash of an older run's config is unchanged
    assert not any(
        name in optimisation_config_text(plain).split("[optimize]")[1] for name in OPTIONAL_PARAMETERS
    )
    assert "segment_s = [0.5, 2.0]" in optimisation_config_text(searched)
    closed = parse_optimisation_config(CLOSED + "[optimize]\njaw_torque_cap_nm = [4.0, 8.0]\n")
    assert closed.optimize.parameter_names()[-1] == "jaw_torque_cap_nm"


def test_a_run_does_not_resume_with_other_optional_parameter_bounds(tmp_path):
    searched = parse_optimisation_config(DURATION + "[optimize]\nsegment_s = [0.5, 2.0]\n")
    wider = parse_optimisation_config(DURATION + "[optimize]\nsegment_s = [0.5, 3.0]\n")
    path = tmp_path / "run.h5"
    EvaluationStore.create(
        path, config_text=optimisation_config_text(searched), heads=[], provenance={}
    ).close()
    with pytest.raises(StoreError, match="different config .*segment_s"):
        EvaluationStore.open_resume(path, config_text=optimisation_config_text(wider))


def test_per_candidate_timings_plan_each_bite_as_its_own_timing():
    """plan_batch(motion=...): one plan of several segment durations (or speeds) is, trajectory by
    trajectory, the plan of each timing alone (padded to one step count); without it, the shared timing."""
    bites = np.array([[90.0, 50.0, 90.0, 10.0], [100.0, 60.0, 80.0, 20.0], [85.0, 40.0, 95.0, 0.0]])
    for base, name, values in (
        (TrajectoryTiming(mode="duration"), "segment_s", [0.3, 0.7, 1.1]),
        (TrajectoryTiming(), "approach_speed_m_s", [0.05, 0.1, 0.2]),
        (TrajectoryTiming(exit_pivot="spoon_tip"), "rotate_speed_deg_s", [20.0, 45.0, 30.0]),
    ):
        together = plan_batch(bites, base, 2e-3, motion={name: np.array(values)})
        np.testing.assert_array_equal(together.motion[name], values)
        for i, value in enumerate(values):
            alone = plan_batch(
                bites[i : i + 1], dataclasses.replace(base, **{name: value}), 2e-3, pad_to=together.nstep
            )
            for field in ("spoon_pos", "spoon_quat", "jaw_target_rad", "phase", "segment_end"):
                np.testing.assert_array_equal(getattr(together, field)[i], getattr(alone, field)[0], field)
        assert len(np.unique(together.length)) == 3  # the timings took effect
        same = plan_batch(bites, base, 2e-3, motion={name: np.full(3, getattr(base, name))})
        np.testing.assert_array_equal(same.spoon_pos, plan_batch(bites, base, 2e-3).spoon_pos)
    with pytest.raises(ParameterError, match="only segment_s"):
        plan_batch(bites, TrajectoryTiming(), 2e-3, motion={"close_s": np.ones(3)})
    with pytest.raises(ParameterError, match=r"motion\['segment_s'\]\[1\]=0 must be"):
        plan_batch(bites, TrajectoryTiming(), 2e-3, motion={"segment_s": np.array([1.0, 0.0, 1.0])})


def test_a_version_1_results_file_resumes_with_the_four_bite_parameters(tmp_path):
    """A file written before optional parameters (format 1: no column names) reopens and grows."""
    import h5py

    path = tmp_path / "old.h5"
    with EvaluationStore.create(
        path, config_text="a = 1\n", heads=[{"name": "base"}], provenance={}
    ) as store:
        store.append(_generation(0, {"g": 0}))
    with h5py.File(path, "r+") as h5:  # what mjxbite wrote before format 2
        h5.attrs["format_version"] = 1
        for group in ("evaluations", "candidates"):
            del h5[group]["params"].attrs["names"]
    assert load_parameter_names(path) == list(schema.PARAMETER_NAMES)
    with EvaluationStore.open_resume(path, config_text="a = 1\n") as store:
        assert store.parameter_names == list(schema.PARAMETER_NAMES)
        store.append(_generation(1, {"g": 1}))
    assert load_candidates(path)[list(schema.PARAMETER_NAMES)].shape == (4, 4)
    assert int(load_run_attrs(path)["format_version"]) == 1


def test_the_store_keeps_optional_parameter_columns_by_name(tmp_path):
    path = tmp_path / "run.h5"
    names = (*schema.PARAMETER_NAMES, "segment_s")
    gen = _generation(0, {"g": 0})
    with EvaluationStore.create(
        path, config_text="a = 1\n", heads=[{"name": "base"}], provenance={}, parameter_names=names
    ) as store:
        with pytest.raises(StoreError, match="not the 5 columns"):
            store.append(gen)
        wide = dataclasses.replace(
            gen,
            candidate_params=np.column_stack([gen.candidate_params, [0.5, 0.6]]),
            params=np.column_stack([gen.params, [0.5, 0.6, 0.5, 0.6]]),
        )
        store.append(wide)
    assert load_parameter_names(path) == list(names)
    assert load_candidates(path)["segment_s"].tolist() == [0.5, 0.6]
    assert load_evaluations(path)["segment_s"].tolist() == [0.5, 0.6, 0.5, 0.6]
