"""Built heads: the shipped default, the ICT scan, and the ``python -m mjxbite.head`` CLI."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest

from mjxbite.head import (
    MAX_REST_SAG_M,
    MIN_LIP_OPENING_M,
    SHIPPED_DEFAULT_DIR,
    HeadOptions,
    check_head,
    load_head,
    load_surface,
)
from mjxbite.head.build import (
    ELASTIC_MODEL_TEXT,
    ElasticModel,
    HeadError,
    SoftMaterial,
    _flexcomp_xml,
    compile_model,
    elastic_model_of,
    neck_cut_normal,
    neck_cut_vertices,
)
from mjxbite.head.tetra import MIN_DIHEDRAL_DEG, TetError, TetMesh, signed_volumes
from mjxbite.scene import SceneOptions, build_scene

SHARED = Path(__file__).parents[1].parent / "shared"
ICT_MESH = SHARED / "assets" / "heads" / "ict_facekit" / "ict_head_closed_jawOpen.stl"
#: The ICT head's lip centre in its own coordinates (metres, Y up, face toward +Z), read off the mesh:
#: at x = 0 the lower lip's front is at y ~ -0.072 (z 0.097), the upper lip's at y ~ -0.037 (z 0.115),
#: and no surface lies in front of the face between them (the open mouth). The landmark finder alone
#: picks a point off the lips, so the test passes it explicitly.
ICT_MOUTH = (0.0, -0.055, 0.105)
VERTEX_TOLERANCE = 0.12  # fTetWild's run-to-run spread around the target, and tetrahedralize's tolerance

# --- the shipped default ---------------------------------------------------------------------------------


def test_default_head_is_the_shipped_folder(head):
    assert head.info == json.loads((SHIPPED_DEFAULT_DIR / "head.json").read_text())
    assert head.xml == (SHIPPED_DEFAULT_DIR / "head.xml").read_text()
    assert head.info["source"] == "procedural"
    for name in ("README.md", "LICENSE"):
        assert (SHIPPED_DEFAULT_DIR / name).is_file()
    # built before the elastic model was a choice: StVK, and its head.json says nothing of it
    assert elastic_model_of(head.spec()) == ElasticModel.STVK and "elastic_model" not in head.info


def test_shipped_json_matches_xml(head):
    model = mujoco.MjModel.from_xml_path(str(SHIPPED_DEFAULT_DIR / "head.xml"))
    info = head.info
    assert model.nflexvert == info["nvertex"]
    assert model.flex_elemnum[0] == info["ntet"]
    assert model.ntendon == info["ntendon"]
    assert model.nv == info["nv"] == 3 * info["nvertex"] + 1  # vertices + the jaw hinge
    assert info["ntendon"] == info["nskull_contacts"] + info["nneck_anchors"]
    assert info["mujoco_version"] == mujoco.__version__


def test_shipped_head_size_and_quality(head):
    info = head.info
    assert abs(info["nvertex"] - 342) <= VERTEX_TOLERANCE * 342
    q = info["quality"]
    assert q["n_inverted"] == 0 and q["n_degenerate"] == 0
    assert q["min_dihedral_deg"] >= MIN_DIHEDRAL_DEG
    assert q["total_volume_m3"] > 0.003  # ~4.4 litres of tissue
    assert info["cavity_depth_mm"] >= 80.0


def test_shipped_head_is_stable_at_rest(head_check):
    c = head_check
    assert c.finite
    assert c.warnings == {}  # includes mjWARN_BADQACC, after which MuJoCo resets silently
    assert c.rest_sag_m < MAX_REST_SAG_M  # 10 mm after 1 s under gravity


def test_shipped_head_jaw_cycle_opens_the_lips_and_returns(head_check):
    c = head_check
    # Closed -> fully open (30 deg) must part the lips by more than 5 mm.
    assert c.lip_gap_open_m - c.lip_gap_closed_m > MIN_LIP_OPENING_M
    assert c.lip_gap_closed_m < c.lip_gap_rest_m < c.lip_gap_open_m
    assert c.returned_m < 0.002  # back within 2 mm of the settled pose after the cycle
    assert c.inverted_elements == 0 and c.largest_inverted_m3 == 0.0
    # Its mouth corners are not crushed at any step (closing the ICT scan crushed 2-19 on every build)
    assert c.crushed_in_cycle == 0
    assert c.ok


# --- the element energy --------------------------------------------------------------------------------


def _one_element_inverted(model: ElasticModel | None) -> np.ndarray:
    """One head element (20 mm, the head's material, no gravity) started with its apex pushed through
    the opposite face to half its volume inside out: its volume over 1 s, relative to its rest volume."""
    rest = 0.02 * np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    element = np.array([[0, 1, 2, 3]])
    spec = mujoco.MjSpec.from_string(_flexcomp_xml(TetMesh(rest, element), SoftMaterial()))
    spec.option.gravity = [0.0, 0.0, 0.0]
    if model is not None:
        spec.add_text(name=ELASTIC_MODEL_TEXT, data=str(model))
    compiled = compile_model(spec)
    data = mujoco.MjData(compiled)
    data.qpos[3 * 3 + 2] = -0.03  # the apex's z slide: from 20 mm above the base to 10 mm below it
    volumes = []
    for _ in range(1000):
        mujoco.mj_step(compiled, data)
        volumes.append(signed_volumes(data.flexvert_xpos, element)[0])
    return np.array(volumes) / signed_volumes(rest, element)[0]


def test_stable_neo_hookean_rights_an_element_crushed_inside_out():
    # StVK (no text in the MJCF, as the shipped head): edge lengths only, so the element settles into its
    # mirror image; SNH's volume term turns it back (measured over the last 0.3 s: -1.02 to -0.83, and
    # +0.17 to +1.92, ringing about +1).
    assert (_one_element_inverted(None)[-300:] < 0).all()
    assert (_one_element_inverted(ElasticModel.STABLE_NEO_HOOKEAN)[-300:] > 0).all()


def test_elastic_model_mistakes_are_named():
    with pytest.raises(HeadError, match="unknown elastic model 'neo'"):
        HeadOptions(elastic_model="neo")
    assert HeadOptions(elastic_model="stvk").elastic_model is ElasticModel.STVK
    spec = mujoco.MjSpec.from_string(
        _flexcomp_xml(TetMesh(np.eye(4)[:, :3], np.array([[0, 1, 2, 3]])), SoftMaterial())
    )
    spec.add_text(name=ELASTIC_MODEL_TEXT, data=str(ElasticModel.STABLE_NEO_HOOKEAN))
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    with pytest.raises(HeadError, match="discrete integrator only"):
        compile_model(spec)
    spec.texts[0].data = "neo"
    with pytest.raises(HeadError, match="names elastic model 'neo'"):
        compile_model(spec)


# --- the ICT scan ----------------------------------------------------------------------------------------


#: How the ICT scan is built (docs/head-model.md): fTetWild may move its surface by 2 mm (its ~0.5 mm default
#: took 20-210 s per build here and left slivers), and the mass is shared by element volume (an even
#: share sagged the ear by 4-16 mm, the volume share 1.3-3.4 mm, in builds on the same settings).
ICT_OPTIONS = HeadOptions(envelope_m=0.002, material=replace(SoftMaterial(), mass_distribution="volume"))


# --- the CLI ---------------------------------------------------------------------------------------------


def _cli(*args: str) -> subprocess.CompletedProcess:
    # room for one fTetWild stall (stopped at its 120 s limit) on top of a build's ~1-2 min
    return subprocess.run(
        [sys.executable, "-m", "mjxbite.head", *args], capture_output=True, text=True, timeout=600
    )


def reported(stdout: str, row: str) -> float:
    """The number in row ``row`` of the last check table that ``head build`` or ``head check`` printed: a
    build prints the check of every head it built, the last one being the head it wrote."""
    values = re.findall(rf"^{re.escape(row)}\s+(-?[0-9.]+)", stdout, re.M)
    assert values, f"no row {row!r} in:\n{stdout}"
    return float(values[-1])


def test_cli_build_and_check_a_coarse_head(tmp_path):
    out = tmp_path / "coarse"
    built = _cli("build", "--vertices", "150", "--rest-jaw-deg", "15", "--no-check", "--out", str(out))
    assert built.returncode == 0, built.stderr
    assert "trial 1" in built.stdout and "check of build" not in built.stdout  # progress lines
    for name in ("head.xml", "head.json", "surface.stl"):
        assert (out / name).is_file()
    head = load_head(out)
    assert abs(head.info["nvertex"] - 150) <= VERTEX_TOLERANCE * 150
    # a new build's element energy is SNH: said in head.json and in the MJCF, and a scene compiles with it
    assert head.info["elastic_model"] == "stable_neo_hookean"
    assert elastic_model_of(head.spec()) == ElasticModel.STABLE_NEO_HOOKEAN
    scene = build_scene(head, SceneOptions())
    assert scene.model.flex_stiffness[scene.model.flex_stiffnessadr[0] + 21] != 0  # SNH's coefficients
    assert ELASTIC_MODEL_TEXT in scene.xml
    checked = _cli("check", str(out))
    # A 150-vertex head resolves the lips with one or two vertices and may miss the lip-opening bound:
    # here only the report is tested (exit 1 = FAIL is a valid answer); the shipped head must pass.
    assert checked.returncode in (0, 1), checked.stderr
    assert "rest sag (mm)" in checked.stdout and "lip opening (mm)" in checked.stdout
    # The verdict follows the table; hints on what to change may follow the verdict.
    verdicts = [line for line in checked.stdout.splitlines() if line in ("OK", "FAIL")]
    assert verdicts == ["OK" if checked.returncode == 0 else "FAIL"]


@pytest.mark.shared
@pytest.mark.skipif(not SHARED.is_dir(), reason=f"reference assets {SHARED} are absent")
def test_cli_builds_the_ict_scan_as_documented_and_it_is_stable(tmp_path):
    """One ICT build (27-41 s of fTetWild and checks here, more when it rebuilds) serves the documented
    command, the written head and the check's bounds; the ``check`` command itself is run on the shipped
    and the coarse head."""
    # Metres, Y up, face toward +Z; open mouth with a ~10 cm cavity and the jaw ~4 cm open: rest 25 deg.
    surface = load_surface(ICT_MESH, units="m", up="y", forward="z", mouth=ICT_MOUTH, rest_jaw_deg=25.0)
    assert surface.mesh.is_watertight
    out = tmp_path / "ict"
    mouth = ",".join(str(x) for x in ICT_MOUTH)
    built = _cli(
        *("build", "--mesh", str(ICT_MESH), "--units", "m", "--up", "y", "--forward", "z"),
        *("--mouth", mouth, "--rest-jaw-deg", "25", "--envelope-mm", "2"),
        *("--mass-distribution", "volume", "--out", str(out)),
    )
    # fTetWild's mesh differs per build: of ~160 StVK ICT builds ~15 failed the jaw cycle (closing it from
    # 25 deg crushed mouth-corner elements inside out for good, or the mandible's contacts took an
    # upper-lip vertex), one let an ear sag 24 mm (docs/head-model.md); with the Stable Neo-Hookean
    # energy no element stayed crushed in 35 builds. Every build is sound as a mesh; the check decides:
    # the build checks its head and rebuilds while the check fails (--attempts, default 3).
    assert built.returncode == 0, built.stdout + built.stderr
    assert "check of build" in built.stdout and built.stdout.strip().splitlines()[-1] == "OK"
    assert reported(built.stdout, "rest sag (mm)") < 1000 * MAX_REST_SAG_M  # the written head's check
    assert "elements inverted by the cycle" in built.stdout
    head = load_head(out)
    info = head.info
    assert info["elastic_model"] == "stable_neo_hookean"
    assert info["envelope_m"] == 0.002 and info["material"]["mass_distribution"] == "volume"
    assert abs(info["nvertex"] - 342) <= VERTEX_TOLERANCE * 342
    q = info["quality"]
    assert q["n_inverted"] == 0 and q["n_degenerate"] == 0 and q["min_dihedral_deg"] >= MIN_DIHEDRAL_DEG
    assert info["mandible_turned_deg"] == 10.0 and "max_tie_compression" not in info  # 15 -> 25 deg
    assert info["ntendon_mandible"] > 20  # the jaw holds the lower face (31-41 turned, 47-66 before)
    c = check_head(head)  # the check of the written head, run again
    assert c.finite and c.warnings == {}, c.failures()
    assert c.rest_sag_m < MAX_REST_SAG_M  # 1.3-4.0 mm measured
    # The same checks and bounds as the shipped head.
    assert c.lip_gap_open_m - c.lip_gap_closed_m > MIN_LIP_OPENING_M
    assert c.lip_gap_closed_m < c.lip_gap_rest_m < c.lip_gap_open_m
    assert c.inverted_elements == 0
    assert c.returned_m < 0.002
    assert c.ok


def test_cli_check_of_the_shipped_head_passes():
    checked = _cli("check", str(SHIPPED_DEFAULT_DIR))
    assert checked.returncode == 0, checked.stdout + checked.stderr
    assert checked.stdout.strip().splitlines()[-1] == "OK"


def test_cli_rebuild_of_the_default_reproduces_the_shipped_counts(tmp_path, head):
    built = _cli("build", "--out", str(tmp_path / "default"))
    assert built.returncode == 0, built.stderr
    info = load_head(tmp_path / "default").info
    # tetrahedralize tries until the count is within its tolerance of the target, not of the shipped head's
    # own draw (366): a rebuild gave 317, 25 from the target but 49 from the shipped head.
    assert abs(info["nvertex"] - 342) <= VERTEX_TOLERANCE * 342
    assert info["source_sha256"] == head.info["source_sha256"]  # the same procedural surface
    # The tendon count follows fTetWild's mesh and is not reproducible: 15 rebuilds gave 179 (head) to
    # 257 tendons (+44%; a 35% bound failed in CI), 0.49-0.76 per vertex. What a rebuild must reproduce
    # is the skinning's share: a good part of the vertices tied to bone, far from none or all of them.
    assert 0.35 < info["ntendon"] / info["nvertex"] < 0.9
    assert info["ntendon_mandible"] > 20
    assert info["ntet"] > 0 and np.isclose(info["cavity_depth_mm"], head.info["cavity_depth_mm"])


@pytest.mark.parametrize(
    "args, message",
    [
        (["build", "--mesh", "/no/such/head.stl", "--out", "x"], "no such mesh file"),
        (["build", "--vertices", "10", "--out", "x"], "too small"),
        (["build", "--envelope-mm", "0", "--out", "x"], "--envelope-mm 0 must be positive"),
        (
            ["build", "--tetwild-time-limit-s", "0", "--out", "x"],
            "(--tetwild-time-limit-s) 0 must be positive",
        ),
        (["check", "/no/such/folder"], "not a head folder"),
    ],
)
def test_cli_user_errors_exit_2_with_one_line(args, message, tmp_path):
    args = [str(tmp_path / a) if a == "x" else a for a in args]
    result = _cli(*args)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], result.stderr


def test_lip_landmarks_widen_for_a_coarse_mesh_and_fail_clearly_without_a_face():
    from mjxbite.head.build import HeadError, _lip_vertices
    from mjxbite.head.tetra import TetMesh

    unit = np.array([[0, 0, 0], [0.004, 0, 0], [0, 0.004, 0], [0, 0, 0.004]], float)
    above = unit + [0.0, 0.0, 0.010]  # in front of the lips, above the mouth
    below = unit + [-0.040, 0.0, -0.020]  # only a deeper search window reaches it
    tets = TetMesh(np.vstack([above, below]), np.array([[0, 1, 2, 3], [4, 5, 6, 7]]))
    upper, lower = _lip_vertices(tets, 0.0125)
    assert set(upper) <= {0, 1, 2, 3} and set(lower) <= {4, 5, 6, 7}
    with pytest.raises(HeadError, match="above and below the mouth"):
        _lip_vertices(TetMesh(above, np.array([[0, 1, 2, 3]])), 0.0125)


# --- neck anchors ----------------------------------------------------------------------------------------


def _shipped_tets() -> TetMesh:
    model = mujoco.MjModel.from_xml_path(str(SHIPPED_DEFAULT_DIR / "head.xml"))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    adr, n = model.flex_vertadr[0], model.flex_vertnum[0]
    elems = model.flex_elem[model.flex_elemdataadr[0] : model.flex_elemdataadr[0] + 4 * model.flex_elemnum[0]]
    # MuJoCo stores the elements with the opposite winding to TetMesh's positive volumes.
    return TetMesh(
        data.flexvert_xpos[adr : adr + n].copy(), elems.reshape(-1, 4).astype(np.int64)[:, [0, 2, 1, 3]]
    )


def test_neck_anchors_follow_a_slanted_cut(procedural_surface):
    tets, surface = _shipped_tets(), procedural_surface.mesh
    level = neck_cut_vertices(tets, 0.01, neck_cut_normal(surface))
    # On the level cut of the procedural head: the vertices within 10 mm of the lowest point.
    z = tets.vertices[:, 2]
    assert set(level) == set(np.flatnonzero(z < z.min() + 0.01)) and len(level) > 20
    # The same head cut at 30 deg (a scan's neck often is): the same vertices, where "lowest + 10 mm"
    # would keep only the few at the low end of the slope.
    a = np.radians(30.0)
    tilt = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    slanted_surface = surface.copy()
    slanted_surface.vertices = surface.vertices @ tilt.T
    normal = neck_cut_normal(slanted_surface)
    np.testing.assert_allclose(normal, tilt @ [0.0, 0.0, -1.0], atol=1e-3)
    slanted = TetMesh(tets.vertices @ tilt.T, tets.tets)
    assert set(neck_cut_vertices(slanted, 0.01, normal)) == set(level)
    zs = slanted.vertices[:, 2]
    assert len(np.flatnonzero(zs < zs.min() + 0.01)) < len(level) / 2


def test_graded_input_is_fine_at_the_mouth_and_coarse_elsewhere(procedural_surface):
    """What fTetWild is given with a MouthRefinement: the fine decimation inside the sphere only."""
    from mjxbite.head.tetra import MouthRefinement, _decimate, _graded

    surface = procedural_surface.mesh
    mouth = MouthRefinement(surface_vertices=1500)

    def faces_in_and_out(verts, faces):
        near = np.linalg.norm(verts - np.array(mouth.centre_m), axis=1) < mouth.radius_m
        return int(near[faces].all(axis=1).sum()), int((~near[faces]).all(axis=1).sum())

    fine_in, _ = faces_in_and_out(*_decimate(surface, 1500))
    _, coarse_out = faces_in_and_out(*_decimate(surface, 200))
    # The mouth as a uniform 1500-vertex decimation has it, the rest as a 200-vertex one.
    assert faces_in_and_out(*_graded(surface, 200, mouth)) == (fine_in, coarse_out)
    assert fine_in > 3 * faces_in_and_out(*_decimate(surface, 200))[0]
    with pytest.raises(TetError, match="mouth refinement needs"):
        MouthRefinement(surface_vertices=10)


@pytest.mark.benchmark  # fTetWild takes 20 s to minutes for this input (it is not deterministic)
def test_cli_builds_a_graded_head_fine_at_the_mouth(tmp_path):
    """--mouth-vertices: elements around the mouth half the size of the cranium's, same vertex budget."""
    out = tmp_path / "graded"
    built = _cli("build", "--vertices", "500", "--mouth-vertices", "1000", "--out", str(out))
    assert built.returncode == 0, built.stderr
    head = load_head(out)
    assert head.info["mouth_refinement"] == {
        "surface_vertices": 1000,
        "radius_m": 0.075,
        "centre_m": [-0.05, 0.0, 0.0],
    }
    assert abs(head.info["nvertex"] - 500) <= VERTEX_TOLERANCE * 500
    model = head.spec().compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_flex(model, data)
    ends = data.flexvert_xpos[model.flex_edge.reshape(-1, 2)]
    length = np.linalg.norm(ends[:, 0] - ends[:, 1], axis=1)
    near = np.linalg.norm(ends.mean(axis=1) - np.array([-0.05, 0.0, 0.0]), axis=1) < 0.075
    assert np.median(length[near]) < 0.7 * np.median(length[~near])
    bad = _cli("build", "--vertices", "500", "--mouth-vertices", "10", "--out", str(tmp_path / "x"))
    assert bad.returncode == 2 and "mouth refinement needs >= 60 surface vertices" in bad.stderr
