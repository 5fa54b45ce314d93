"""Fidelity presets (``mjxbite.presets``): what each sets, in which order, and that every finer one is
the committed reference head refined on, the same mesh on every machine."""

from __future__ import annotations

from pathlib import Path

import pytest

from mjxbite.config import (
    ConfigError,
    config_hash,
    default_config,
    load_config,
    parse_config,
    results_config_text,
    with_overrides,
)
from mjxbite.head.build import HeadOptions
from mjxbite.head.shipped import shipped_head
from mjxbite.presets import PRESETS, apply_preset, command_line_config, fidelity_line, fidelity_of
from mjxbite.types import Fidelity, SkinningRule, values

SWEEPS = Path(__file__).resolve().parents[1] / "sweeps"


def test_the_main_job_runs_the_paper_preset():
    assert apply_preset(default_config(), "paper") == default_config()


def test_force_reference_toml_is_the_converged_preset_written_out():
    cfg = load_config(SWEEPS / "force_reference.toml")
    assert apply_preset(cfg, "converged") == cfg


def test_a_preset_replaces_the_head_a_file_names_and_the_stored_text_lists_it():
    text = (
        'name = "mine"\n[head]\nsource = "my/head"\nlip_max_edge_mm = 5.0\n[scene]\niterations = 30\n'
        "[grid]\nentry_angle_deg = [90]\ninsertion_depth_mm = [70]\nexit_angle_deg = [90]\nexit_depth_mm = [10]\n"
    )
    cfg = apply_preset(parse_config(text), "converged")
    assert (cfg.head.source, cfg.head.vertices, cfg.head.lip_max_edge_mm) == ("default", 1600, 7.0)
    assert (cfg.head.refine_depth_mm, cfg.head.cavity_max_edge_mm, cfg.scene.iterations) == (90.0, 9.0, 200)
    # the result's hash is that of the keys written out: a preset's later meaning cannot change it
    explicit = parse_config(
        text.replace('source = "my/head"\nlip_max_edge_mm = 5.0\n', "").replace("iterations = 30\n", "")
    )
    explicit = apply_preset(explicit, "converged")
    assert config_hash(cfg) == config_hash(explicit)
    assert cfg.name == "mine" and cfg.grid == parse_config(text).grid


def test_a_key_set_on_the_command_line_wins_over_the_preset():
    cfg = command_line_config(None, "converged", ["scene.iterations=300"])
    assert cfg.scene.iterations == 300 and cfg.head.cavity_max_edge_mm == 9.0
    assert command_line_config(None, None) == default_config()


def test_an_unknown_preset_names_the_choices():
    with pytest.raises(ConfigError, match="unknown preset 'fine'.*paper, fast, converged, reference"):
        apply_preset(default_config(), "fine")


@pytest.mark.parametrize(
    ("fidelity", "refinements"),
    [("fast", ()), ("converged", ((0.009, 0.09),)), ("reference", ((0.007, 0.09),))],
)
def test_finer_presets_refine_the_committed_reference_head(fidelity, refinements):
    # fTetWild differs every build: a preset that built its own head would be another head per machine
    head = apply_preset(default_config(), fidelity).head
    options = HeadOptions(vertices=head.vertices, mouth=head.mouth_refinement())
    built = shipped_head(options, SkinningRule(head.skinning), head.lip_max_edge_mm)
    assert built is not None and built.info["nvertex"] == 3944
    assert head.refinements(shipped=True) == refinements


def test_every_fidelity_has_a_preset_coarse_to_fine():
    assert tuple(PRESETS) == tuple(Fidelity) and values(Fidelity)[0] == "paper"
    vertices = [apply_preset(default_config(), f).head.vertices for f in values(Fidelity)]
    assert vertices == sorted(vertices)


@pytest.mark.parametrize("command", ["sweep", "run", "render", "warmup", "paper"])
def test_the_commands_that_read_a_config_take_a_preset_and_sets(command, capsys):
    import importlib

    parser = importlib.import_module(f"mjxbite.{command}")._parser()
    with pytest.raises(SystemExit) as exc:
        parser.parse_args(["--preset", "fine"])
    assert exc.value.code == 2 and "invalid choice: 'fine'" in capsys.readouterr().err
    required = {"run": ["--alpha", "90", "--depth", "70", "--beta", "90", "--exit-depth", "10"]}
    positional = {"warmup": ["x.toml"], "render": ["--out", "x.png"]}
    argv = [*required.get(command, []), *positional.get(command, []), "--preset", "fast"]
    args = parser.parse_args([*argv, "--set", "scene.iterations=25", "--set", "run.workers=1"])
    assert args.preset == "fast" and args.set == ["scene.iterations=25", "run.workers=1"]


def test_a_report_line_names_the_preset_of_a_stored_config_and_where_its_solver_differs():
    quick = fidelity_line(results_config_text(load_config(SWEEPS / "quick.toml")))
    assert (
        quick.startswith("paper preset: ") and "run at scene.timestep_s 0.002 (the preset's 0.001)" in quick
    )
    converged = fidelity_line(results_config_text(load_config(SWEEPS / "force_reference.toml")))
    assert converged.startswith("converged preset: ") and "; run at" not in converged
    other = with_overrides(default_config(), {"head.vertices": 700})
    assert fidelity_of(other) is None and fidelity_line(results_config_text(other)).startswith(
        "no preset's head"
    )
    stiff = fidelity_line(results_config_text(with_overrides(default_config(), {"head.young_pa": 5e5})))
    assert stiff.startswith("paper preset: ") and stiff.endswith("not at head.young_pa 500000.0")
    assert fidelity_line("[sweep]\n").startswith("unknown: the stored config does not load (unknown key")
    assert fidelity_line(None) == "unknown: the file stores no config"


def test_every_head_key_is_a_preset_key_or_a_material_key():
    # a new [head] key must be one or the other, or fidelity_line would call a head a preset's unseen
    from dataclasses import fields

    from mjxbite.config import HeadConfig
    from mjxbite.presets import _MATERIAL_KEYS

    mesh = {k.removeprefix("head.") for p in PRESETS.values() for k in p.overrides if k.startswith("head.")}
    assert mesh.isdisjoint(_MATERIAL_KEYS)
    assert mesh | set(_MATERIAL_KEYS) == {f.name for f in fields(HeadConfig)}
