"""The skull: the procedural fit, and user skull meshes (convex decomposition, input checks, MyoSim)."""

from __future__ import annotations

import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest
import trimesh
from scipy.spatial import ConvexHull, cKDTree
from test_head_build import reported

from mjxbite.head import MAX_REST_SAG_M, MIN_LIP_OPENING_M, BuiltHead, load_head
from mjxbite.head.build import SKULL_BITS
from mjxbite.head.convex import convex_decomposition, points_in_hulls
from mjxbite.head.skull import SkullShape, fit_skull, head_dimensions
from mjxbite.head.skullmesh import SkullError, SkullMeshes, fit_skull_meshes, load_skull_meshes
from mjxbite.head.surface import axis_matrix

SHARED = Path(__file__).parents[1].parent / "shared"
MYOSIM = SHARED / "assets" / "skull" / "myosim"


def needs_shared(test):
    """Mark a test ``shared`` and skip it where ../shared (the MyoSim skull) is absent."""
    test = pytest.mark.skipif(not MYOSIM.is_dir(), reason=f"reference assets {MYOSIM} are absent")(test)
    return pytest.mark.shared(test)


#: The spoon's path into the mouth: along -x from outside the lips to the paper's deepest insertion
#: (d = 100 mm), 16 mm wide and 6 mm tall about the mouth centre line. At the procedural head's rest
#: opening (15 deg) the MyoSim incisal edges are 8.7 mm apart, so a taller corridor would hit teeth.
CORRIDOR = np.stack(
    np.meshgrid(
        np.arange(-0.100, 0.020, 0.001),
        np.linspace(-0.008, 0.008, 9),
        np.linspace(-0.003, 0.003, 7),
        indexing="ij",
    ),
    axis=-1,
).reshape(-1, 3)

# --- the procedural skull's fit ------------------------------------------------------------------------


def test_procedural_skull_fits_the_face_not_a_scans_shoulders(procedural_surface):
    head = procedural_surface.mesh
    # The default layout was drawn for the procedural head: it is fitted to it unchanged.
    fitted = fit_skull(head_dimensions(head))
    for part, drawn in zip(fitted.mandible, SkullShape().mandible, strict=True):
        np.testing.assert_allclose(part.fromto, drawn.fromto, atol=1e-5)
    # Shoulders (a wide slab below the chin, as where a scanned neck flares) and ears (flaps behind the
    # cheeks) widen the bounding box by half, not the face: the mandible keeps its span.
    low = head.vertices[:, 2].min()
    shoulders = trimesh.creation.box(extents=[0.10, 0.24, 0.02], transform=_moved(-0.10, 0.0, low))
    ears = [
        trimesh.creation.box(extents=[0.03, 0.02, 0.05], transform=_moved(-0.12, y, 0.03))
        for y in (-0.08, 0.08)
    ]
    scan = trimesh.util.concatenate([head, shoulders, *ears])
    assert scan.extents[1] > 1.5 * head.extents[1]
    np.testing.assert_allclose(head_dimensions(scan), head_dimensions(head), rtol=1e-9)


def _moved(x: float, y: float, z: float) -> np.ndarray:
    matrix = np.eye(4)
    matrix[:3, 3] = [x, y, z]
    return matrix


# --- convex decomposition on a synthetic U (no assets needed) ------------------------------------------


def _u_tube(radius=0.006, half_width=0.04, arm=0.06, n_ring=16):
    """An open tube (no end caps) along a U: a front semicircle and two arms back along -x."""
    bend = [(half_width * np.cos(t), half_width * np.sin(t)) for t in np.linspace(-np.pi / 2, np.pi / 2, 25)]
    arms = [(-x, half_width) for x in np.linspace(0.0, arm, 13)[1:]]
    path = np.array([(-x, -half_width) for x in np.linspace(arm, 0.0, 13)[:-1]] + bend + arms)
    verts, faces = [], []
    for i, (x, y) in enumerate(path):
        a = path[min(i + 1, len(path) - 1)] - path[max(i - 1, 0)]
        side = np.array([a[1], -a[0], 0.0]) / np.linalg.norm(a)  # in-plane normal to the path
        for t in np.linspace(0, 2 * np.pi, n_ring, endpoint=False):
            verts.append([x, y, 0.0] + radius * (np.cos(t) * side + np.sin(t) * np.array([0, 0, 1.0])))
    for i in range(len(path) - 1):
        for j in range(n_ring):
            a, b = i * n_ring + j, i * n_ring + (j + 1) % n_ring
            faces += [[a, b, b + n_ring], [a, b + n_ring, a + n_ring]]
    mesh = trimesh.Trimesh(np.array(verts), np.array(faces), process=False)
    trimesh.repair.fix_normals(mesh)
    return mesh, path


def test_decomposition_of_a_u_keeps_its_inside_free_and_covers_the_bone():
    mesh, path = _u_tube()
    pieces = convex_decomposition(mesh.vertices, mesh.faces, max_concavity_m=0.004, max_pieces=24)
    hulls = [p.points for p in pieces]
    assert 2 < len(pieces) < 24
    assert max(p.concavity_m for p in pieces) <= 0.004
    # The inside of the U (more than the tube radius + the tolerance from the arms) is free...
    inside = np.stack(np.meshgrid(np.linspace(-0.06, 0.02, 41), np.linspace(-0.024, 0.024, 13), [0.0]), -1)
    inside = inside.reshape(-1, 3)
    assert not points_in_hulls(inside, hulls).any()
    # ... where one hull of the whole U fills it.
    assert points_in_hulls(inside, [mesh.vertices]).mean() > 0.9
    # And the bone itself (the tube's centre line) is covered.
    centre = np.column_stack([path, np.zeros(len(path))])
    assert points_in_hulls(centre, hulls, tol=1e-6).all()


def test_decomposition_of_a_convex_mesh_is_one_piece():
    box = trimesh.creation.box(extents=[0.05, 0.03, 0.02])
    pieces = convex_decomposition(box.vertices, box.faces)
    assert len(pieces) == 1
    assert pieces[0].volume_m3 == pytest.approx(0.05 * 0.03 * 0.02, rel=1e-6)
    assert pieces[0].concavity_m < 1e-3


def test_decomposition_refuses_bad_input():
    box = trimesh.creation.box(extents=[0.05, 0.03, 0.02])
    bad = box.vertices.copy()
    bad[0, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        convex_decomposition(bad, box.faces)
    with pytest.raises(ValueError, match="triangles"):
        convex_decomposition(box.vertices, np.zeros((0, 3), int))


def test_a_bone_in_pieces_gives_one_contact_per_flex_element():
    from mjxbite.head import HeadOptions, TetMesh, detect_skull_contacts
    from mjxbite.head.build import _flexcomp_xml

    tet = TetMesh(
        np.array([[0, 0, 0], [0.04, 0, 0], [0, 0.04, 0], [0, 0, 0.04]], float), np.array([[0, 1, 2, 3]])
    )
    spec = mujoco.MjSpec.from_string(_flexcomp_xml(tet, HeadOptions().material))
    bone = spec.worldbody.add_body(name="skull")
    for k, x in enumerate((0.008, 0.012)):  # two overlapping pieces inside the one element
        bone.add_geom(
            name=f"piece_{k}", type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.004] * 3, pos=[x, 0.008, 0.008]
        )
    model = spec.compile()
    body = {model.body("skull").id}
    assert len(detect_skull_contacts(model, body)[0]) == 2  # MuJoCo: one per (geom, element)
    pos, bodies = detect_skull_contacts(model, body, one_per_element=True)
    assert len(pos) == 1 and bodies.tolist() == [model.body("skull").id]


# --- bad skull input (synthetic files, no assets needed) -----------------------------------------------

#: OpenSim axes: Y up, X forward. Mouth-frame points p go to file coordinates as p @ R.
_TO_FILE = axis_matrix("y", "x")


def _write(path: Path, mesh: trimesh.Trimesh) -> str:
    moved = mesh.copy()
    moved.vertices = mesh.vertices @ _TO_FILE
    moved.export(path)
    return str(path)


def _pair(tmp_path: Path, *, skull_size=0.16, jaw_offset=(0.04, 0.0, -0.07)):
    skull = trimesh.creation.icosphere(subdivisions=2, radius=0.5 * skull_size)
    jaw, _ = _u_tube(half_width=0.045, arm=0.05)
    jaw.apply_translation(jaw_offset)
    return _write(tmp_path / "skull.stl", skull), _write(tmp_path / "jaw.stl", jaw)


def test_a_plausible_synthetic_pair_loads(tmp_path):
    skull_path, jaw_path = _pair(tmp_path)
    skull, jaw = load_skull_meshes(SkullMeshes(skull_path, jaw_path))
    assert skull.extents.max() == pytest.approx(0.16, rel=0.02)  # metres, mouth-frame axes
    assert jaw.vertices[:, 2].mean() < skull.vertices[:, 2].mean()


@pytest.mark.parametrize(
    "case, message",
    [
        ("empty", "empty"),
        ("nan", "NaN"),
        ("two_metres", "2 m across"),
        ("jaw_above", "above the upper skull"),
        ("jaw_far", "one frame"),
        ("swapped_up", "above the upper skull"),
    ],
)
def test_bad_skull_input_fails_clearly(tmp_path, case, message):
    skull_path, jaw_path = _pair(tmp_path)
    up = "y"
    if case == "empty":
        Path(skull_path).write_text("solid empty\nendsolid empty\n")
    elif case == "nan":
        Path(jaw_path).with_suffix(".obj").write_text("v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n")
        jaw_path = str(Path(jaw_path).with_suffix(".obj"))
    elif case == "two_metres":
        skull_path, jaw_path = _pair(tmp_path, skull_size=2.0)
    elif case == "jaw_above":
        skull_path, jaw_path = _pair(tmp_path, jaw_offset=(0.04, 0.0, 0.07))
    elif case == "jaw_far":
        skull_path, jaw_path = _pair(tmp_path, jaw_offset=(0.04, 0.0, -0.2))
    elif case == "swapped_up":
        up = "-y"  # the files are Y up: declaring -Y puts the jaw on top
    with pytest.raises(SkullError, match=message):
        load_skull_meshes(SkullMeshes(skull_path, jaw_path, up=up))


def test_cli_skull_without_jaw_exits_2_with_one_line(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "mjxbite.head", "build", "--skull", "s.stl", "--out", str(tmp_path / "x")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "--skull and --jaw go together" in lines[0], result.stderr


# --- the MyoSim skull in the procedural head ------------------------------------------------------------


@pytest.fixture(scope="module")
def myosim() -> SkullMeshes:
    return SkullMeshes(str(MYOSIM / "hat_skull.stl"), str(MYOSIM / "hat_jaw.stl"), up="y", forward="x")


@pytest.fixture(scope="module")
def fitted(myosim, procedural_surface):
    return procedural_surface, fit_skull_meshes(procedural_surface, myosim)


@needs_shared
def test_myosim_fit_places_the_skull_inside_the_head(fitted):
    surface, fit = fitted
    # Measured: scale 0.940, 4.0 mm of tissue over the vault (the bound), 32 + 10 pieces + the spine.
    assert 0.85 < fit.scale < 1.05
    assert fit.vault_tissue_m >= 0.004 - 1e-6
    tmj = np.array(fit.shape.tmj_pos_m)
    assert -0.10 < tmj[0] < -0.06 and abs(tmj[1]) < 0.002 and 0.03 < tmj[2] < 0.07  # measured (-79, 0, 52) mm
    np.testing.assert_allclose(fit.shape.tmj_axis, [0.0, 1.0, 0.0], atol=0.02)
    # Bone outside the skin is only ever teeth in the oral cavity (the procedural cavity box).
    cavity = surface.cavity
    from mjxbite.head.skullmesh import tissue_depth

    depth = tissue_depth(surface.mesh)
    for part in (*fit.shape.upper, *fit.shape.mandible):
        if part.type != "mesh":
            continue
        p = np.array(part.points)
        out = p[depth(p) < 0]
        in_cavity = (
            (out[:, 0] > -cavity.depth_m - 0.001)
            & (np.abs(out[:, 1]) < cavity.half_width_m + 0.001)
            & (np.abs(out[:, 2]) < cavity.half_height_m + 0.001)
        )
        assert in_cavity.all(), (part.name, out[~in_cavity][:3])


@needs_shared
def test_myosim_pieces_leave_the_spoon_path_free(fitted):
    _, fit = fitted
    parts = (*fit.shape.upper, *fit.shape.mandible)
    hulls = [np.array(p.points) for p in parts if p.type == "mesh"]
    assert not points_in_hulls(CORRIDOR, hulls).any()
    # The spine capsule (the one primitive) stays behind it too.
    (spine,) = [p for p in parts if p.type == "capsule"]
    a, b = np.reshape(spine.fromto, (2, 3))
    t = np.clip((CORRIDOR - a) @ (b - a) / np.dot(b - a, b - a), 0.0, 1.0)
    assert np.linalg.norm(CORRIDOR - (a + t[:, None] * (b - a)), axis=1).min() > spine.size[0]
    # The mandible as one convex hull (what MuJoCo would collide without the decomposition) blocks it.
    whole = np.vstack([np.array(p.points) for p in fit.shape.mandible])
    assert points_in_hulls(CORRIDOR, [whole[ConvexHull(whole).vertices]]).mean() > 0.4  # measured 47%


@pytest.fixture(scope="module")
def myosim_build(myosim, tmp_path_factory) -> tuple[BuiltHead, str]:
    """The procedural head at the paper's 342 vertices on the MyoSim skull, built through the CLI flags,
    and what the build printed: the check of every head it built, the last the one it wrote."""
    out = tmp_path_factory.mktemp("myosim") / "head"
    built = subprocess.run(
        [sys.executable, "-m", "mjxbite.head", "build", "--vertices", "342", "--out", str(out)]
        + ["--skull", myosim.skull_path, "--jaw", myosim.jaw_path]
        + ["--skull-units", "m", "--skull-up", "y", "--skull-forward", "x"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert built.returncode == 0, built.stdout + built.stderr
    assert "skull fitted: scale" in built.stdout
    return load_head(out), built.stdout


@needs_shared
def test_myosim_head_is_skinned_to_both_bones(myosim_build):
    head, _ = myosim_build
    info = head.info
    assert info["skull_meshes"]["n_upper_pieces"] > 4 and info["skull_meshes"]["n_mandible_pieces"] > 4
    model = head.spec().compile()
    data = mujoco.MjData(model)
    data.ctrl[model.actuator("jaw").id] = np.radians(info["rest_jaw_deg"])
    mujoco.mj_forward(model, data)
    skull, mandible = model.body("skull").id, model.body("mandible").id
    anchors = np.array(
        [model.site_bodyid[model.wrap_objid[model.tendon_adr[k]]] for k in range(model.ntendon)]
    )
    # Measured: 132-146 tendons at ~150 vertices, 26-37 of them on the mandible; more at 342.
    assert np.sum(anchors == mandible) == info["ntendon_mandible"] >= 10
    assert np.sum(anchors == skull) >= 50
    assert np.max(np.abs(data.ten_length)) < 1e-5  # zero length at rest
    # The bones are on the skull's collision bit: no skull-flex contact remains.
    bones = [g for g in range(model.ngeom) if model.geom_bodyid[g] in (skull, mandible)]
    assert all(model.geom_contype[g] == model.geom_conaffinity[g] == SKULL_BITS for g in bones)
    pieces = [g for g in bones if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]
    assert [model.geom(g).name for g in bones if g not in pieces] == ["spine"]  # the one capsule
    for i in range(data.ncon):
        c = data.contact[i]
        assert not (max(c.geom) >= 0 and model.geom_bodyid[max(c.geom)] in (skull, mandible))
    # Near-zero skull mass, as the procedural skull (3e-4 + 5e-4 kg, + 1e-4 for the spine).
    assert model.body_mass[skull] + model.body_mass[mandible] == pytest.approx(9e-4, rel=1e-6)
    # And the mouth stays free in the compiled model too (hull vertices in world coordinates).
    hulls = []
    for g in pieces:
        m = model.geom_dataid[g]
        local = model.mesh_vert[model.mesh_vertadr[m] : model.mesh_vertadr[m] + model.mesh_vertnum[m]]
        hulls.append(local @ data.geom_xmat[g].reshape(3, 3).T + data.geom_xpos[g])
    assert not points_in_hulls(CORRIDOR, hulls).any()


@needs_shared
def test_myosim_head_is_stable_and_the_lips_part(myosim_build):
    # Read off the build's own check of the head it wrote. Its verdict OK: finite, no MuJoCo warning, no
    # element left inside out by the jaw cycle, rest sag under MAX_REST_SAG_M (measured 1.7-2.9 mm at 329-355
    # vertices) and the lips parting more than MIN_LIP_OPENING_M, on the exact values. The table's rows are
    # rounded, so they are only held to agree with it (a CI build parted the lips 5.0x mm: a strict check
    # of the printed "5.0" failed). At ~150 vertices the mouth is a handful of vertices inside
    # the cavity and the MyoSim teeth sit right at it: the lips parted only 2.7-5.5 mm in seven builds; at
    # 329-355 vertices 5.0-16.9 mm in four (10-13 s to build, as at 150).
    _, report = myosim_build
    assert report.strip().splitlines()[-1] == "OK", report
    assert reported(report, "rest sag (mm)") <= 1000 * MAX_REST_SAG_M
    assert reported(report, "lip opening (mm)") >= 1000 * MIN_LIP_OPENING_M
    assert reported(report, "return after cycle (mm)") < 2.0


@needs_shared
def test_myosim_overrides_scale_tmj_and_transform(fitted, myosim):
    surface, _ = fitted
    tmj_file = (0.0118, 0.52, 0.0)  # OpenSim file coordinates (X forward, Y up), 19 mm below the condyles
    fixed = fit_skull_meshes(surface, replace(myosim, scale=1.0, tmj=tmj_file))
    assert fixed.scale == 1.0
    # At scale 1 the upper skull is only translated: the hinge keeps its offset from every skull vertex.
    rot = axis_matrix("y", "x")
    files = trimesh.load(myosim.skull_path, force="mesh").vertices @ rot.T
    shift = np.array(fixed.shape.tmj_pos_m) - np.asarray(tmj_file) @ rot.T
    placed = np.vstack([p.points for p in fixed.shape.upper if p.type == "mesh"])
    assert cKDTree(files + shift).query(placed)[0].max() < 1e-9
    # An explicit transform places the files' vertices exactly where it says.
    offset = np.array([-0.09, 0.0, -0.50])
    matrix = np.eye(4)
    matrix[:3, :3], matrix[:3, 3] = rot, offset
    moved = fit_skull_meshes(surface, replace(myosim, transform=tuple(matrix.ravel())))
    assert moved.scale == pytest.approx(1.0)
    hull_points = np.vstack([np.array(p.points) for p in moved.shape.upper if p.type == "mesh"])
    assert cKDTree(files + offset).query(hull_points)[0].max() < 1e-9
    with pytest.raises(SkullError, match="mirroring"):
        fit_skull_meshes(surface, replace(myosim, transform=tuple(np.diag([1.0, -1.0, 1.0, 1.0]).ravel())))
    with pytest.raises(SkullError, match="does not fit inside the head"):
        fit_skull_meshes(surface, replace(myosim, tissue_m=0.2))
