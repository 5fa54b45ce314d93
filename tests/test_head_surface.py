"""Head surfaces: the procedural head's shape and determinism, and clear errors for bad input."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from mjxbite.head import (
    MIN_VERTICES,
    HeadError,
    SurfaceError,
    TetError,
    cavity_depth_m,
    load_head,
    load_surface,
    procedural_head,
    tetrahedralize,
)


def test_procedural_head_is_watertight_adult_sized_with_a_deep_cavity(procedural_surface):
    mesh = procedural_surface.mesh
    assert mesh.is_watertight
    assert mesh.volume > 0  # outward normals
    x, y, z = mesh.extents
    # An adult head (with a neck stub): 17-25 cm deep, 13-18 cm wide, 22-35 cm tall.
    assert 0.17 < x < 0.25 and 0.13 < y < 0.18 and 0.22 < z < 0.35, mesh.extents
    assert cavity_depth_m(mesh) >= 0.080  # a 60 mm spoon bowl plus margin fits
    assert procedural_surface.max_insertion_depth_mm >= 80.0


def test_procedural_head_is_deterministic(procedural_surface):
    again = procedural_head()
    assert np.array_equal(procedural_surface.mesh.vertices, again.mesh.vertices)
    assert np.array_equal(procedural_surface.mesh.faces, again.mesh.faces)
    assert procedural_surface.source_sha256 == again.source_sha256


def _write(tmp_path, name, mesh: trimesh.Trimesh):
    path = tmp_path / name
    mesh.export(path)
    return path


def test_empty_mesh(tmp_path):
    path = tmp_path / "empty.obj"
    path.write_text("# no vertices, no faces\n")
    with pytest.raises(SurfaceError, match="empty"):
        load_surface(path)


def test_nan_vertices(tmp_path):
    path = tmp_path / "nan.obj"
    path.write_text("v 0 0 0\nv 0.2 0 0\nv nan 0.2 0\nv 0 0 0.2\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n")
    with pytest.raises(SurfaceError, match="NaN"):
        load_surface(path)


def test_wrong_units_two_metre_head(tmp_path):
    # A 2 m "head" (the units are wrong, e.g. a cm mesh read as dm): the error must point at --units.
    path = _write(tmp_path, "big.stl", trimesh.creation.icosphere(subdivisions=2, radius=1.0))
    with pytest.raises(SurfaceError, match="units"):
        load_surface(path, units="m")


def test_open_mesh_that_cannot_be_closed(tmp_path):
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.1)
    bowl = trimesh.Trimesh(sphere.vertices, sphere.faces[sphere.triangles_center[:, 2] < 0.03])
    path = _write(tmp_path, "bowl.stl", bowl)
    with pytest.raises(SurfaceError, match="open"):
        load_surface(path)


def test_unreadable_and_missing_files(tmp_path):
    bad = tmp_path / "bad.ply"
    bad.write_bytes(b"ply\nformat nonsense\n")
    with pytest.raises(SurfaceError, match="bad.ply"):
        load_surface(bad)
    with pytest.raises(SurfaceError, match="no such mesh file"):
        load_surface(tmp_path / "missing.stl")
    with pytest.raises(SurfaceError, match="units"):
        load_surface(bad, units="inch")


def test_axes_must_differ(tmp_path):
    path = _write(tmp_path, "ball.stl", trimesh.creation.icosphere(subdivisions=2, radius=0.1))
    with pytest.raises(SurfaceError, match="different axes"):
        load_surface(path, up="y", forward="-y")


def test_vertex_target_too_small():
    box = trimesh.creation.box(extents=[0.1, 0.1, 0.1])
    with pytest.raises(TetError, match="too small"):
        tetrahedralize(box, MIN_VERTICES - 1)


def test_folder_that_is_not_a_head(tmp_path):
    with pytest.raises(HeadError, match="not a head folder"):
        load_head(tmp_path)
    (tmp_path / "head.xml").write_text("<mujoco/>")
    (tmp_path / "head.json").write_text("{not json")
    with pytest.raises(HeadError, match="not valid JSON"):
        load_head(tmp_path)


def test_a_vertex_target_beyond_the_surface_says_so():
    import trimesh

    from mjxbite.head.tetra import TetError, tetrahedralize

    sphere = trimesh.creation.icosphere(subdivisions=2, radius=0.1)  # 162 vertices
    with pytest.raises(TetError, match="vertex target 100000 is more than this surface gives"):
        tetrahedralize(sphere, 100_000)
