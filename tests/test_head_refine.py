"""Refining a head where the spoon touches (``mjxbite.head.refine``, ``python -m mjxbite.head refine``):
the elements near the lips get short edges, and the shape, skinning, labels and mass stay."""

from __future__ import annotations

import json
import shutil

import mujoco
import numpy as np
import pytest
import trimesh

from mjxbite.head import FLEX_NAME, HeadError, compile_model, default_head, refine_mouth
from mjxbite.head import __main__ as head_cli
from mjxbite.head.build import SHIPPED_DEFAULT_DIR
from mjxbite.head.refine import bisect_near_mouth, tet_mesh_of
from mjxbite.head.tetra import TET_EDGES, TetMesh, signed_volumes

MAX_EDGE_M = 0.010
RADIUS_M = 0.030


def _mesh(head) -> TetMesh:
    return tet_mesh_of(head.spec())


def _boundary_area(mesh: TetMesh) -> float:
    return trimesh.Trimesh(mesh.vertices, mesh.boundary_faces(), process=False).area


@pytest.fixture(scope="module")
def refined():
    head = default_head()
    return head, refine_mouth(head, max_edge_m=MAX_EDGE_M, radius_m=RADIUS_M)


def test_elements_near_the_lips_get_short_edges_and_the_old_vertices_stay(refined):
    head, fine = refined
    before, after = _mesh(head), _mesh(fine)
    assert after.nvert == fine.info["nvertex"] > 2 * before.nvert
    assert np.array_equal(after.vertices[: before.nvert], before.vertices)
    near = np.linalg.norm(after.vertices[after.tets].mean(axis=1), axis=1) < RADIUS_M
    ends = after.vertices[after.tets[near][:, TET_EDGES]]
    assert np.linalg.norm(ends[..., 0, :] - ends[..., 1, :], axis=-1).max() <= MAX_EDGE_M
    info = fine.info["lip_refinement"]
    assert info == {
        "radius_m": RADIUS_M,
        "depth_m": 0.0,
        "max_edge_m": MAX_EDGE_M,
        "from_vertices": before.nvert,
    }


def test_the_shape_is_the_same_and_the_mesh_conforming(refined):
    head, fine = refined
    before, after = _mesh(head), _mesh(fine)
    # bisection splits elements: the volume is the same, every element keeps its orientation
    # (new vertices are written to 7 digits, as every vertex is: the midpoints are that close)
    assert np.abs(signed_volumes(after.vertices, after.tets)).sum() == pytest.approx(
        np.abs(signed_volumes(before.vertices, before.tets)).sum(), rel=1e-6
    )
    vertices, tets = bisect_near_mouth(before.vertices, before.tets, max_edge_m=MAX_EDGE_M, radius_m=RADIUS_M)
    assert (signed_volumes(before.vertices, before.tets) > 0).all()  # a TetMesh's, whatever MuJoCo wrote
    assert (signed_volumes(vertices, tets) > 0).all()  # every half keeps its element's orientation
    faces = np.sort(after.tets[:, [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]].reshape(-1, 3), axis=1)
    _, count = np.unique(faces, axis=0, return_counts=True)
    assert count.max() == 2  # no face among three elements; a hanging node would add boundary area:
    assert _boundary_area(after) == pytest.approx(_boundary_area(before), rel=1e-6)


def test_every_element_is_split_across_its_longest_edge_so_no_slivers_appear(refined):
    """Splitting an element across a shorter edge makes slivers (a first version's 10 mm refinement of
    the shipped head: minimum dihedral angle 1.3 deg, shape quality 0.001); across its longest edge the
    refined mesh stays as good as fTetWild's (8.1 deg)."""
    head, fine = refined
    quality, base = fine.info["quality"], head.info["quality"]
    assert quality["n_inverted"] == quality["n_degenerate"] == 0
    assert quality["min_dihedral_deg"] >= 0.9 * base["min_dihedral_deg"]
    assert quality["min_shape_quality"] >= 0.4 * base["min_shape_quality"]


def test_skinning_labels_and_mass_stay_and_it_steps_without_warnings(refined):
    head, fine = refined
    for key in ("ntendon", "ntendon_mandible", "upper_lip_vertices", "lower_lip_vertices", "material"):
        assert fine.info[key] == head.info[key]
    model = compile_model(fine.spec())
    assert model.ntendon == head.info["ntendon"] and model.nv == fine.info["nv"]
    flex_bodies = [model.body(f"{FLEX_NAME}_{i}").id for i in range(fine.info["nvertex"])]
    assert model.body_mass[flex_bodies].sum() == pytest.approx(head.info["material"]["mass_kg"], rel=1e-5)
    model.opt.iterations = 200
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data, nstep=50)
    assert np.isfinite(data.qpos).all() and not any(w.number for w in data.warning)


def test_bad_bounds_and_a_runaway_refinement_are_named():
    head = default_head()
    with pytest.raises(HeadError, match="--max-edge-mm -1 must be positive"):
        refine_mouth(head, max_edge_m=-0.001)
    with pytest.raises(HeadError, match="--depth-mm -5 must be 0 or more"):
        refine_mouth(head, max_edge_m=0.01, depth_m=-0.005)
    mesh = _mesh(head)
    with pytest.raises(HeadError, match="passes 400 vertices; pass a larger --max-edge-mm"):
        bisect_near_mouth(mesh.vertices, mesh.tets, max_edge_m=0.002, radius_m=RADIUS_M, max_vertices=400)


def test_cli_refines_a_head_folder_and_refuses_to_overwrite_it(tmp_path, capsys):
    source, out = tmp_path / "built", tmp_path / "lips10"
    source.mkdir()
    for name in ("head.xml", "head.json"):
        shutil.copyfile(SHIPPED_DEFAULT_DIR / name, source / name)
    trimesh.creation.box(extents=(0.2, 0.15, 0.25)).export(source / "surface.stl")  # a built folder has one
    argv = ["refine", str(source), "--out", str(out), "--max-edge-mm", "10"]
    assert head_cli.main(argv) == 0
    info = json.loads((out / "head.json").read_text())
    assert info["lip_refinement"]["max_edge_m"] == pytest.approx(0.010) and info["nvertex"] > 366
    assert (out / "surface.stl").read_bytes() == (source / "surface.stl").read_bytes()
    assert "refined" in capsys.readouterr().out
    assert head_cli.main(["refine", str(out), "--out", str(out), "--max-edge-mm", "10"]) == 2
    assert "write the refined head to a new folder" in capsys.readouterr().err


def test_a_config_names_the_refinement_and_the_energy_and_the_scene_gets_them(refined, tmp_path, monkeypatch):
    """``head.lip_max_edge_mm`` refines the config's head as ``refine_mouth`` does (made once, then read
    from mjxbite's cache), ``head.elastic_model`` sets the energy on the same mesh, "built" keeps the
    head's own; a graded procedural head is the procedural source's only."""
    from mjxbite.config import ConfigError, default_config, with_overrides
    from mjxbite.head.build import ElasticModel, elastic_model_of
    from mjxbite.scene import head_from_config, scene_from_config

    monkeypatch.setenv("MJXBITE_CACHE", str(tmp_path))
    _, fine = refined
    cfg = with_overrides(default_config(), {"head.lip_max_edge_mm": 1000 * MAX_EDGE_M})
    head = head_from_config(cfg)
    assert head.info["nvertex"] == fine.info["nvertex"] > default_head().info["nvertex"]
    assert head.info["lip_refinement"]["max_edge_m"] == pytest.approx(MAX_EDGE_M)
    assert len(list(tmp_path.glob("heads/refined-*/head.json"))) == 1
    assert head_from_config(cfg).xml == head.xml  # the cached folder, the same mesh
    assert elastic_model_of(head.spec()) == ElasticModel.STVK  # "built": the shipped head's own

    stiffness = {
        model: scene_from_config(with_overrides(cfg, {"head.elastic_model": model})).model.flex_stiffness
        for model in ("built", "stvk", "stable_neo_hookean")
    }  # the compiled element energies' coefficients
    assert stiffness["built"].size == stiffness["stable_neo_hookean"].size  # the same refined mesh
    np.testing.assert_array_equal(stiffness["built"], stiffness["stvk"])
    assert not np.array_equal(stiffness["stvk"], stiffness["stable_neo_hookean"])

    with pytest.raises(ConfigError, match=r"head.mouth_vertices.*built folder.*--mouth-vertices"):
        with_overrides(default_config(), {"head.source": str(tmp_path), "head.mouth_vertices": 3000})
    with pytest.raises(ConfigError, match="below 50"):
        with_overrides(default_config(), {"head.mouth_vertices": 10})


def test_a_config_refines_along_the_cavity_and_needs_the_lip_bound_for_it(refined, tmp_path, monkeypatch):
    """``head.refine_depth_mm`` carries the config's refinement along the mouth's axis: more elements than
    the lips alone, recorded in ``head.json`` and cached apart from the lips-only head; without a lip
    bound it is refused, naming both keys."""
    from mjxbite.config import ConfigError, default_config, with_overrides
    from mjxbite.scene import head_from_config

    monkeypatch.setenv("MJXBITE_CACHE", str(tmp_path))
    _, lips = refined
    cfg = with_overrides(
        default_config(), {"head.lip_max_edge_mm": 1000 * MAX_EDGE_M, "head.refine_depth_mm": 60}
    )
    head = head_from_config(cfg)
    assert head.info["lip_refinement"]["depth_m"] == pytest.approx(0.060)
    assert head.info["nvertex"] > lips.info["nvertex"]
    deep = _mesh(head)
    centres = deep.vertices[deep.tets].mean(axis=1)
    # the mouth frame's x points out of the mouth: the cavity lies at negative x behind the lip centre
    behind = (
        (centres[:, 0] < -0.04)
        & (centres[:, 0] > -0.06)
        & (np.linalg.norm(centres[:, 1:], axis=1) < RADIUS_M)
    )
    ends = deep.vertices[deep.tets[behind][:, TET_EDGES]]
    assert behind.any() and np.linalg.norm(ends[..., 0, :] - ends[..., 1, :], axis=-1).max() <= MAX_EDGE_M
    assert head_from_config(cfg).xml == head.xml  # made once, then read from the cache
    with pytest.raises(ConfigError, match=r"head.refine_depth_mm.*lip_max_edge_mm is 0"):
        with_overrides(default_config(), {"head.refine_depth_mm": 60})


def test_a_config_refines_the_cavity_coarser_than_the_lips(refined, tmp_path, monkeypatch):
    """``head.cavity_max_edge_mm``: the lips are refined at their edge, then the cavity at its own, so
    that a coarser cavity leaves fewer elements than one edge for both; a cavity edge without a cavity
    depth is refused, naming both keys."""
    from mjxbite.config import ConfigError, default_config, with_overrides
    from mjxbite.scene import head_from_config

    monkeypatch.setenv("MJXBITE_CACHE", str(tmp_path))
    _, lips = refined
    deep = {"head.lip_max_edge_mm": 1000 * MAX_EDGE_M, "head.refine_depth_mm": 60}
    cfg = with_overrides(default_config(), {**deep, "head.cavity_max_edge_mm": 1500 * MAX_EDGE_M})
    assert cfg.head.refinements(shipped=False) == ((MAX_EDGE_M, 0.0), (1.5 * MAX_EDGE_M, 0.060))
    assert cfg.head.refinements(shipped=True) == ((1.5 * MAX_EDGE_M, 0.060),)
    coarse = head_from_config(cfg)
    assert (
        lips.info["nvertex"]
        < coarse.info["nvertex"]
        < head_from_config(with_overrides(default_config(), deep)).info["nvertex"]
    )
    assert coarse.info["lip_refinement"]["max_edge_m"] == pytest.approx(1.5 * MAX_EDGE_M)
    mesh = _mesh(coarse)
    centres = mesh.vertices[mesh.tets].mean(axis=1)
    lengths = np.linalg.norm(
        np.diff(mesh.vertices[mesh.tets[:, TET_EDGES]], axis=-2)[..., 0, :], axis=-1
    ).max(axis=1)
    assert lengths[np.linalg.norm(centres, axis=1) < RADIUS_M].max() <= MAX_EDGE_M  # the lips as refined
    behind = (
        (centres[:, 0] < -0.04)
        & (centres[:, 0] > -0.06)
        & (np.linalg.norm(centres[:, 1:], axis=1) < RADIUS_M)
    )
    assert behind.any() and lengths[behind].max() <= 1.5 * MAX_EDGE_M
    with pytest.raises(ConfigError, match=r"head.cavity_max_edge_mm.*refine_depth_mm is 0"):
        with_overrides(default_config(), {"head.lip_max_edge_mm": 10, "head.cavity_max_edge_mm": 15})
