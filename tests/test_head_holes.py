"""Open head scans close (issue 16 item 1): every boundary loop is found, classified and capped with a
triangulation that follows the loop; meshes made here from the procedural head."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import trimesh
from test_head_build import ICT_MOUTH, ICT_OPTIONS, SHARED

from mjxbite.head import (
    MAX_REST_SAG_M,
    MIN_LIP_OPENING_M,
    HeadOptions,
    build_checked_head,
    build_head,
    check_head,
    load_head,
)
from mjxbite.head.build import SoftMaterial, neck_cut_normal, write_head
from mjxbite.head.holes import boundary_loops, cap_holes, ear_clip
from mjxbite.head.repair import ClosureMethod
from mjxbite.head.surface import (
    MAX_SCAN_FACES,
    find_mouth,
    load_surface,
    read_mesh,
    to_mouth_axes,
)


@pytest.fixture(scope="module")
def closed_head(procedural_surface) -> trimesh.Trimesh:
    return procedural_surface.mesh


def _open(
    mesh: trimesh.Trimesh,
    neck: bool = True,
    eyes: bool = True,
    slit: bool = False,
    neck_tilt_deg: float = 0.0,
) -> trimesh.Trimesh:
    """The head with a neck cut (level, or rising towards the back of the neck by ``neck_tilt_deg``),
    two eye holes and optionally a slit between the lips (FLAME-like)."""
    centres = mesh.triangles_center
    lo, hi = mesh.bounds
    keep = np.ones(len(mesh.faces), bool)
    if neck:
        tilt = np.radians(neck_tilt_deg)
        down = np.array([-np.sin(tilt), 0.0, -np.cos(tilt)])  # the cut's outward normal
        keep &= (centres - [-0.1, 0.0, lo[2] + 0.02]) @ down < 0
    if eyes:
        for y in (0.03, -0.03):
            keep &= np.linalg.norm(centres - np.array([hi[0] - 0.01, y, 0.045]), axis=1) > 0.012
    if slit:  # no inner mouth: the oral cavity's walls go, the lips' inner edge is left as a slit
        inside = (
            (centres[:, 0] < -0.004)
            & (centres[:, 0] > -0.13)  # the cavity's back wall is at -0.105; the skull's back stays
            & (np.abs(centres[:, 1]) < 0.03)
            & (np.abs(centres[:, 2]) < 0.02)
        )
        keep &= ~inside
    out = trimesh.Trimesh(mesh.vertices, mesh.faces[keep], process=True)
    out.remove_unreferenced_vertices()
    return out


def _messy(mesh: trimesh.Trimesh) -> tuple[trimesh.Trimesh, int, int]:
    """The head open as a DECA/FLAME mesh is (a neck cut slanted 20 deg, eye holes, a lip slit) and
    messy as scans are: 2% of its faces flipped, every third face on a duplicate of its vertices, two
    eyeballs inside. Returns the mesh, how many faces were flipped and each eyeball's face count."""
    skin = _open(mesh, slit=True, neck_tilt_deg=20.0)
    faces = skin.faces.copy()
    flipped = np.random.default_rng(3).choice(len(faces), len(faces) // 50, replace=False)
    faces[flipped] = faces[flipped][:, ::-1]
    faces[1::3] += len(skin.vertices)
    parts = [trimesh.Trimesh(np.concatenate([skin.vertices, skin.vertices]), faces, process=False)]
    for y in (0.03, -0.03):
        eyeball = trimesh.creation.icosphere(subdivisions=3, radius=0.011)
        eyeball.apply_translation([mesh.bounds[1][0] - 0.025, y, 0.045])
        parts.append(eyeball)
    return trimesh.util.concatenate(parts), len(flipped), len(parts[1].faces)


def test_every_hole_is_found_named_and_capped_watertight(closed_head):
    scan = _open(closed_head)
    assert not scan.is_watertight
    loops = boundary_loops(scan)
    assert sorted(loop.kind for loop in loops) == ["eye", "eye", "neck"]
    closed, capped = cap_holes(scan)
    assert closed.is_watertight and closed.is_winding_consistent and len(capped) == 3
    # the caps follow the loops: the head keeps its volume (the neck cut removed a 2 cm slab)
    assert closed.volume == pytest.approx(closed_head.volume, rel=0.05)


def test_a_concave_loop_is_capped_without_folds():
    # a star: a fan from its first vertex would put triangles outside the polygon
    angles = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    radius = np.where(np.arange(16) % 2 == 0, 1.0, 0.35)
    star = np.stack([radius * np.cos(angles), radius * np.sin(angles)], axis=1)
    tris = ear_clip(star)
    assert tris is not None and len(tris) == 14
    p = star[tris]
    signed = 0.5 * (
        (p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1])
        - (p[:, 1, 1] - p[:, 0, 1]) * (p[:, 2, 0] - p[:, 0, 0])
    )
    assert (signed > 0).all(), "every triangle keeps the polygon's orientation: no fold"
    polygon_area = 0.5 * np.sum(star[:, 0] * np.roll(star[:, 1], -1) - np.roll(star[:, 0], -1) * star[:, 1])
    assert signed.sum() == pytest.approx(polygon_area)


def test_an_open_scan_loads_and_reports_what_was_capped(closed_head, tmp_path):
    path = tmp_path / "scan_open.stl"
    _open(closed_head, slit=True).export(path)
    surface = load_surface(path, units="m", up="z", forward="x", rest_jaw_deg=15.0)
    assert surface.mesh.is_watertight
    kinds = sorted(hole["kind"] for hole in surface.holes)
    assert "neck" in kinds and kinds.count("eye") == 2 and "lip_slit" in kinds, kinds
    # the mouth was found from the slit and the oral cavity is open at it
    assert surface.max_insertion_depth_mm > 50


def test_only_the_outer_skin_is_kept_and_what_was_dropped_is_said(closed_head, tmp_path):
    eyeball = trimesh.creation.icosphere(subdivisions=3, radius=0.012)
    eyeball.apply_translation([-0.03, 0.03, 0.045])  # inside the head, as scans ship them
    path = tmp_path / "scan_parts.ply"
    trimesh.util.concatenate([_open(closed_head), eyeball]).export(path)
    surface = load_surface(path, units="m", up="z", forward="x", mouth=(0.0, 0.0, 0.0))
    assert surface.mesh.is_watertight
    assert surface.mesh.volume == pytest.approx(closed_head.volume, rel=0.05)  # not the head plus an eye
    assert surface.repairs.dropped_parts == (len(eyeball.faces),)
    assert f"dropped parts of {len(eyeball.faces):,} faces" in " ".join(surface.repairs.lines())


def test_a_dense_scan_is_decimated_first(closed_head, tmp_path, monkeypatch, capsys):
    from mjxbite.head import surface as surface_module

    monkeypatch.setattr(surface_module, "MAX_SCAN_FACES", 40_000)
    path = tmp_path / "scan_dense.stl"
    _open(closed_head).export(path)
    surface = load_surface(path, units="m", up="z", forward="x", mouth=(0.0, 0.0, 0.0))
    assert "decimating to 40,000 first" in capsys.readouterr().out
    assert surface.mesh.is_watertight and len(surface.mesh.faces) < 45_000
    assert surface.mesh.volume == pytest.approx(closed_head.volume, rel=0.05)


def test_inspect_guesses_units_and_axes_and_draws_a_preview(closed_head, tmp_path):
    from mjxbite.head import __main__ as head_cli
    from mjxbite.head.inspect import inspect_mesh
    from mjxbite.head.surface import axis_matrix

    # a scan in millimetres with y up and the face towards -z, open at the neck and the eyes
    to_file = axis_matrix("y", "-z")  # file axes -> mouth axes; rows map mouth vectors back
    scan = _open(closed_head)
    path = tmp_path / "scan_mm.stl"
    trimesh.Trimesh((scan.vertices @ to_file) * 1000.0, scan.faces).export(path)
    found = inspect_mesh(path)
    assert (found.units, found.up, found.forward) == ("mm", "y", "-z")
    assert sorted(h.kind for h in found.holes) == ["eye", "eye", "neck"]
    assert "--units mm --up y --forward -z" in found.build_command()
    preview = tmp_path / "preview.png"
    assert head_cli.main(["inspect", "--mesh", str(path), "--preview", str(preview)]) == 0
    assert preview.is_file() and preview.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# --- open and messy heads build and pass the check (issue 16 item 4) -------------------------------------

#: Scans share the mass by element volume (docs/head-model.md: an even share sags their thin parts).
#: fTetWild's default envelope: a 2 mm one tied every vertex of the procedural head to bone.
SCAN_OPTIONS = HeadOptions(material=replace(SoftMaterial(), mass_distribution="volume"))


def _build_and_check(surface, options: HeadOptions):
    """A head built from ``surface`` and its check, as ``head build`` does it: fTetWild's mesh differs per
    build and a few builds fail the check (docs/head-model.md "Known gaps"), so up to three builds."""
    checked = build_checked_head(surface, options, attempts=3)
    assert checked.check.finite and checked.check.warnings == {}, checked.check.failures()
    return checked.head, checked.check


def _assert_passes_the_shipped_heads_bounds(checked) -> None:
    assert checked.lip_gap_open_m - checked.lip_gap_closed_m > MIN_LIP_OPENING_M
    assert checked.lip_gap_closed_m < checked.lip_gap_rest_m < checked.lip_gap_open_m
    assert checked.inverted_elements == 0 and checked.returned_m < 0.002
    assert checked.ok


#: The messy scan's one CI build: within a 1 mm envelope (as the teeth and inner-mouth tests build) it
#: took 14 s and its check 9 s, where fTetWild's default envelope took 388 s in a full CI-class run. It
#: ties more vertices to bone (287 tendons at 361 vertices); the default envelope's jaw cycle is measured
#: by `benchmarks/jaw_cycle.py --head messy` (docs/head-model.md).
MESSY_CI_OPTIONS = replace(SCAN_OPTIONS, envelope_m=0.001)


@pytest.fixture(scope="module")
def messy_scan(closed_head, tmp_path_factory):
    mesh, flipped, eyeball_faces = _messy(closed_head)
    path = tmp_path_factory.mktemp("messy") / "messy_scan.ply"
    mesh.export(path)
    surface = load_surface(path, units="m", up="z", forward="x", rest_jaw_deg=15.0)  # no --mouth: the slit
    head = build_head(surface, MESSY_CI_OPTIONS)
    return surface, head, check_head(head), flipped, eyeball_faces


def test_a_messy_open_scan_is_repaired_and_says_what_was_done(messy_scan, tmp_path):
    surface, head, _, flipped, eyeball_faces = messy_scan
    r = surface.repairs
    assert r.rewound_faces == flipped and not r.inside_out
    assert r.merged_vertices > 0 and r.dropped_parts == (eyeball_faces, eyeball_faces)
    assert r.closed_by == ClosureMethod.CAPPED and r.self_intersections == 0
    assert sorted(h["kind"] for h in surface.holes) == ["eye", "eye", "lip_slit", "neck"]
    written = load_head(write_head(head, tmp_path / "messy"))
    assert written.info["surface_repairs"] == r.as_dict() and written.info["holes_capped"] == list(
        surface.holes
    )
    # the slanted cut is followed: its outward normal leans 20 deg towards the back of the neck
    normal = neck_cut_normal(surface.mesh)
    assert np.degrees(np.arccos(-normal[2])) == pytest.approx(20.0, abs=5.0) and normal[0] < 0


def test_a_messy_open_scan_builds_and_passes_the_check(messy_scan):
    surface, head, checked, *_ = messy_scan
    assert surface.max_insertion_depth_mm >= 80.0  # the cavity is carved at the lip slit's centre
    assert head.info["quality"]["n_inverted"] == 0
    assert checked.finite and checked.warnings == {} and checked.rest_sag_m < MAX_REST_SAG_M
    # The jaw cycle too, on one build: with StVK 5 of 13 builds (and 4 of 17 more) ended it with mouth-
    # corner slivers inside out; the Stable Neo-Hookean energy of new builds left none in those 17
    # (docs/head-model.md, "Element energy").
    assert head.info["elastic_model"] == "stable_neo_hookean"
    _assert_passes_the_shipped_heads_bounds(checked)


ICT_OPEN = SHARED / "assets" / "heads" / "ict_facekit" / "ict_head_mouth_jawOpen.obj"


@pytest.mark.shared
@pytest.mark.skipif(not ICT_OPEN.is_file(), reason=f"reference asset {ICT_OPEN} is absent")
def test_the_open_ict_scan_builds_without_a_mouth_landmark():
    # centimetres, Y up, the face toward +Z; open at the neck and the eyes, an inner mouth in the mesh
    surface = load_surface(ICT_OPEN, units="cm", up="y", forward="z", rest_jaw_deg=25.0)
    assert surface.repairs.closed_by == ClosureMethod.CAPPED
    assert {"neck", "eye"} <= {h["kind"] for h in surface.holes}
    # no landmark given: the open mouth is found within 6 mm of the one read off the mesh by hand
    landmark = to_mouth_axes(np.array(ICT_MOUTH), units="m", up="y", forward="z")
    assert np.linalg.norm(find_mouth(read_mesh(ICT_OPEN, units="cm", up="y", forward="z")) - landmark) < 0.006
    _, checked = _build_and_check(surface, ICT_OPTIONS)
    _assert_passes_the_shipped_heads_bounds(checked)


@pytest.mark.benchmark  # a 460k-face scan: decimated, then closed, then a default-envelope build (minutes)
def test_a_dense_remeshed_scan_builds_and_passes_the_check(closed_head, tmp_path):
    scan = _open(closed_head, slit=True)
    dense = trimesh.Trimesh(*trimesh.remesh.subdivide(scan.vertices, scan.faces))
    assert len(dense.faces) > MAX_SCAN_FACES
    path = tmp_path / "dense_scan.ply"
    dense.export(path)
    surface = load_surface(path, units="m", up="z", forward="x", rest_jaw_deg=15.0)
    assert surface.repairs.decimated_from_faces == len(dense.faces)
    _, checked = _build_and_check(surface, SCAN_OPTIONS)
    _assert_passes_the_shipped_heads_bounds(checked)
