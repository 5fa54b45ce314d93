"""mjxbite.head.shipped: every shipped head is the build of its recipe, and a config of that recipe gets
the committed folder (no build, no cache) and steps cleanly."""

from __future__ import annotations

import json

import mujoco
import numpy as np
import pytest

from mjxbite.config import default_config
from mjxbite.head.build import HeadOptions
from mjxbite.head.shipped import SHIPPED_HEADS, shipped_head
from mjxbite.head.tetra import MouthRefinement
from mjxbite.presets import apply_preset
from mjxbite.resources import shipped_head_dir
from mjxbite.scene import head_from_config, scene_from_config
from mjxbite.types import SkinningRule


@pytest.mark.parametrize("name", sorted(SHIPPED_HEADS))
def test_every_shipped_head_is_the_build_of_its_recipe(name):
    recipe = SHIPPED_HEADS[name]
    folder = shipped_head_dir(recipe.folder)
    for file in ("head.xml", "head.json", "README.md", "LICENSE"):
        assert (folder / file).is_file(), f"{folder}: no {file}"
    info = json.loads((folder / "head.json").read_text())
    assert info["source"] == "procedural"
    assert info.get("skinning", SkinningRule.CONTACTS) == recipe.skinning
    mouth = recipe.options.mouth
    if mouth is None:
        assert "mouth_refinement" not in info
    else:
        built = info["mouth_refinement"]
        assert (built["surface_vertices"], built["radius_m"]) == (mouth.surface_vertices, mouth.radius_m)
        assert tuple(built["centre_m"]) == mouth.centre_m
    refined = info.get("lip_refinement")
    assert (1000.0 * refined["max_edge_m"] if refined else 0.0) == pytest.approx(recipe.lip_max_edge_mm)
    assert not (refined or {}).get("depth_m"), "a shipped recipe refines the lips only"
    # fTetWild lands within about 10% of the target (before any refinement at the lips).
    built_vertices = refined["from_vertices"] if refined else info["nvertex"]
    assert abs(built_vertices / recipe.options.vertices - 1) < 0.1


def test_a_recipe_one_setting_off_is_not_shipped():
    graded = HeadOptions(vertices=1600, mouth=MouthRefinement(3000, 0.075))
    assert shipped_head(graded, SkinningRule.FOOTPRINT, 7.0) is not None
    assert shipped_head(graded, SkinningRule.FOOTPRINT, 6.0) is None
    assert shipped_head(graded, SkinningRule.CONTACTS, 7.0) is None
    assert shipped_head(HeadOptions(vertices=1600), SkinningRule.FOOTPRINT, 7.0) is None
    assert shipped_head(HeadOptions(vertices=700)) is None


@pytest.fixture(scope="module")
def reference_cfg():
    """The shipped reference recipe as it is (the ``fast`` preset: no cavity refinement on top)."""
    return apply_preset(default_config(), "fast")


def test_the_reference_config_gets_the_committed_folder_without_a_build(reference_cfg, tmp_path, monkeypatch):
    monkeypatch.setenv("MJXBITE_CACHE", str(tmp_path))
    head = head_from_config(reference_cfg)
    committed = json.loads((shipped_head_dir("reference") / "head.json").read_text())
    assert head.info["nvertex"] == committed["nvertex"]
    assert head.info["lip_refinement"] == committed["lip_refinement"]
    assert head.info["elastic_model"] == "stvk"  # the config's energy, set at load
    assert not list(tmp_path.rglob("*")), "a shipped recipe was built, reskinned or refined into the cache"


@pytest.mark.benchmark  # refining 3,944 to 8,353 / 12,878 vertices: 0.5-3 min on a 2-core machine
@pytest.mark.parametrize(
    ("preset", "cavity_mm", "nvertex"), [("converged", 9.0, 8353), ("reference", 7.0, 12878)]
)
def test_the_finer_presets_are_the_committed_head_refined_into_the_cavity(
    reference_cfg, preset, cavity_mm, nvertex, tmp_path, monkeypatch
):
    """The finer presets refine the committed folder (the same head on every machine: bisection is
    deterministic, these are the vertex counts docs/convergence.md measured) instead of building the
    recipe again with fTetWild."""
    monkeypatch.setenv("MJXBITE_CACHE", str(tmp_path))
    head = head_from_config(apply_preset(reference_cfg, preset))
    committed = json.loads((shipped_head_dir("reference") / "head.json").read_text())
    refined = head.info["lip_refinement"]
    assert refined["from_vertices"] == committed["nvertex"]
    assert refined["depth_m"] == pytest.approx(0.09) and refined["max_edge_m"] == pytest.approx(
        cavity_mm / 1000
    )
    assert head.info["nvertex"] == nvertex
    assert [p.name.split("-")[0] for p in (tmp_path / "heads").iterdir()] == [
        "refined"
    ]  # no build, no reskin


def test_the_reference_scene_holds_still_without_warnings(reference_cfg):
    """Menagerie-style, as tests/test_scene.py does for the default head: 0.1 s at rest, no warning."""
    scene = scene_from_config(reference_cfg)
    model = scene.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, scene.initial_state(), mujoco.mjtState.mjSTATE_FULLPHYSICS)
    mujoco.mj_forward(model, data)
    for _ in range(round(0.1 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    fired = {mujoco.mjtWarning(i).name: w.number for i, w in enumerate(data.warning) if w.number}
    assert not fired, f"MuJoCo warnings {fired}"
    assert np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all()
    assert model.nflexvert == 3944
