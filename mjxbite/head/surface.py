"""Head surfaces: the procedural default head, user mesh import and repair, mouth-cavity carving.

Every surface leaves this module in the **mouth frame** of ``docs/design.md``: metres, origin at the lip
centre, +x out of the mouth, +z up. The procedural head is a signed-distance function (smooth unions of
ellipsoids, a lip ring and a rounded-box oral cavity) turned into a triangle mesh by marching cubes, so
it is deterministic and watertight by construction.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import trimesh

from mjxbite.errors import Error
from mjxbite.head.holes import BoundaryLoop, cap_holes
from mjxbite.head.innermouth import (
    MIN_LINING_DEPTH_M,
    InnerMouth,
    InnerMouthError,
    InnerMouthSelection,
    lining_cavity,
    select_lining,
)
from mjxbite.head.repair import (
    ClosureMethod,
    SurfaceRepairs,
    clean_mesh,
    ignored_attributes,
    mend_non_manifold,
    remesh_closed,
    rewind_consistently,
    self_intersections,
)
from mjxbite.head.teeth import Teeth, TeethSelection, select_teeth

__all__ = [
    "CavityShape",
    "HeadShape",
    "HeadSurface",
    "Scan",
    "SurfaceError",
    "axis_matrix",
    "carve_mouth",
    "cavity_depth_m",
    "load_surface",
    "procedural_head",
    "read_mesh",
    "read_scan",
    "to_mouth_axes",
    "unit_scale",
]

UNIT_SCALE = {"m": 1.0, "dm": 0.1, "cm": 0.01, "mm": 0.001}
_AXES = {"x": 0, "y": 1, "z": 2}
#: Plausible adult head extents (m); outside these the units are almost certainly wrong.
HEAD_SIZE_RANGE_M = (0.12, 0.45)


class SurfaceError(Error, ValueError):
    """A surface mesh that cannot become a head; the message names the file and the problem."""


@dataclass(frozen=True)
class CavityShape:
    """The oral cavity: a rounded box from the lips inward (mouth frame, metres)."""

    depth_m: float = 0.105  # lip plane to the back wall: the paper grid goes to d = 100 mm (>= 80 mm asked)
    half_width_m: float = 0.025
    half_height_m: float = 0.012  # at the rest (partly open) jaw pose
    rounding_m: float = 0.010


@dataclass(frozen=True)
class HeadShape:
    """Named shape parameters of the procedural adult head (defaults: a mid-size adult, metres)."""

    cranium_semi_axes_m: tuple[float, float, float] = (0.098, 0.074, 0.105)
    cranium_centre_m: tuple[float, float, float] = (-0.090, 0.0, 0.075)
    face_semi_axes_m: tuple[float, float, float] = (0.050, 0.058, 0.075)
    face_centre_m: tuple[float, float, float] = (-0.045, 0.0, 0.0)
    neck_radius_m: float = 0.055
    neck_bottom_z_m: float = -0.12
    mouth_half_width_m: float = 0.026  # lip ring, corner to centre
    mouth_half_height_m: float = 0.015
    lip_thickness_m: float = 0.009  # radius of the lip ring's cross-section
    cavity: CavityShape = CavityShape()
    rest_jaw_deg: float = 15.0  # the mouth opening the surface is modelled at
    grid_step_m: float = 0.002  # marching-cubes resolution


@dataclass(frozen=True)
class HeadSurface:
    """A watertight head surface in the mouth frame, with what later stages need to know about it."""

    mesh: trimesh.Trimesh
    cavity: CavityShape
    rest_jaw_deg: float
    source: str  # "procedural" or the file path
    source_sha256: str
    holes: tuple[dict, ...] = ()  # the boundary loops a scan had, as capped (mjxbite.head.holes)
    repairs: SurfaceRepairs | None = None  # what the loader changed in a scan (None: procedural)
    teeth: tuple[Teeth, ...] = ()  # a scan's parts kept as teeth (mjxbite.head.teeth; none by default)
    inner_mouth: InnerMouth | None = None  # the scan's own oral cavity (None: procedural or as loaded)

    @property
    def max_insertion_depth_mm(self) -> float:
        """Deepest spoon-tip insertion the cavity allows, lip plane to its back wall."""
        return 1000.0 * self.cavity.depth_m


# --- signed-distance primitives (negative inside) -------------------------------------------------------


def _ellipsoid(p: np.ndarray, centre: np.ndarray, radii: np.ndarray) -> np.ndarray:
    # The usual first-order ellipsoid bound: exact on the surface, which is all marching cubes needs.
    q = (p - centre) / radii
    k0 = np.linalg.norm(q, axis=-1)
    k1 = np.linalg.norm(q / radii, axis=-1)
    return k0 * (k0 - 1.0) / np.maximum(k1, 1e-12)


def _rounded_box(p: np.ndarray, centre: np.ndarray, half: np.ndarray, rounding: float) -> np.ndarray:
    q = np.abs(p - centre) - (half - rounding)
    return np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(axis=-1), 0.0) - rounding


def _lip_ring(p: np.ndarray, x: float, ry: float, rz: float, thickness: float) -> np.ndarray:
    # Distance to an elliptical ring in the plane x = const, approximated through the polar angle.
    ang = np.arctan2(p[..., 2] / rz, p[..., 1] / ry)
    ring = np.stack([np.full_like(ang, x), ry * np.cos(ang), rz * np.sin(ang)], axis=-1)
    return np.linalg.norm(p - ring, axis=-1) - thickness


def _smooth_union(a: np.ndarray, b: np.ndarray, k: float) -> np.ndarray:
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0.0, 1.0)
    return b * (1.0 - h) + a * h - k * h * (1.0 - h)


def _cavity_sdf(p: np.ndarray, cavity: CavityShape) -> np.ndarray:
    # The box reaches 40 mm out of the face so that it opens the mouth whatever the lip shape.
    front = 0.04
    half = np.array([(cavity.depth_m + front) / 2.0, cavity.half_width_m, cavity.half_height_m])
    centre = np.array([(front - cavity.depth_m) / 2.0, 0.0, 0.0])
    return _rounded_box(p, centre, half, cavity.rounding_m)


def procedural_head(shape: HeadShape | None = None) -> HeadSurface:
    """The default head: a watertight adult head with lips, an open mouth and an oral cavity."""
    shape = shape or HeadShape()
    h = shape.grid_step_m
    # Offsetting the grid by a fraction of a step keeps flat faces (neck cut, cavity walls) off grid points, where marching cubes
    # would otherwise emit non-manifold edges.
    lo = np.array([-0.22, -0.11, shape.neck_bottom_z_m]) - 3.37 * h
    hi = np.array([0.05, 0.11, 0.21])
    axes = [np.arange(lo[i], hi[i], h) for i in range(3)]
    p = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)

    cranium = _ellipsoid(p, np.array(shape.cranium_centre_m), np.array(shape.cranium_semi_axes_m))
    face = _ellipsoid(p, np.array(shape.face_centre_m), np.array(shape.face_semi_axes_m))
    neck_axis = np.array([shape.cranium_centre_m[0] - 0.01, 0.0])
    neck = np.linalg.norm(p[..., :2] - neck_axis, axis=-1) - shape.neck_radius_m
    neck = np.maximum(neck, p[..., 2])  # the neck only fills in below the face
    sdf = _smooth_union(_smooth_union(cranium, face, 0.03), neck, 0.03)
    lips = _lip_ring(p, -0.004, shape.mouth_half_width_m, shape.mouth_half_height_m, shape.lip_thickness_m)
    sdf = _smooth_union(sdf, lips, 0.008)
    sdf = -_smooth_union(-sdf, _cavity_sdf(p, shape.cavity), 0.004)  # smooth subtraction
    sdf = np.maximum(sdf, shape.neck_bottom_z_m - p[..., 2])  # flat neck cut

    from skimage.measure import marching_cubes

    verts, faces, _, _ = marching_cubes(sdf, 0.0, spacing=(h, h, h))
    mesh = trimesh.Trimesh(verts + lo, faces, process=True)
    _orient_outward(mesh)
    if not mesh.is_watertight:
        raise SurfaceError("procedural head: marching cubes produced an open surface (grid too coarse?)")
    digest = hashlib.sha256(repr(shape).encode()).hexdigest()
    return HeadSurface(mesh, shape.cavity, shape.rest_jaw_deg, "procedural", digest)


def cavity_depth_m(mesh: trimesh.Trimesh) -> float:
    """How far a ray from just outside the lip centre along -x travels through air into the head (m).

    Counts the free run from the lip plane to the first wall behind it; 0 when the lips are closed.
    """
    origin = np.array([0.03, 0.0, 0.0])
    hits = _ray_hits_minus_x(mesh, origin)
    # The ray starts in air and alternates air / tissue at each hit: find the air run just behind the lips.
    probe_x = -0.005
    air_start = origin[0]
    for i, x in enumerate(hits):
        in_air = i % 2 == 0
        if in_air and air_start >= probe_x > x:
            return float(-x)
        air_start = x
    return 0.0


def _ray_hits_minus_x(mesh: trimesh.Trimesh, origin: np.ndarray) -> np.ndarray:
    """x coordinates where the ray origin + t * (-1, 0, 0), t > 0, crosses the surface, descending."""
    tri = mesh.triangles
    # A ray along -x hits a triangle iff the (y, z) point lies in its (y, z) projection.
    a, b, c = tri[:, 0, 1:], tri[:, 1, 1:], tri[:, 2, 1:]
    q = origin[1:]

    def cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        return u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]

    d1, d2, d3 = cross(b - a, q - a), cross(c - b, q - b), cross(a - c, q - c)
    inside = ((d1 >= 0) & (d2 >= 0) & (d3 >= 0)) | ((d1 <= 0) & (d2 <= 0) & (d3 <= 0))
    area = cross(b - a, c - a)
    inside &= np.abs(area) > 1e-18
    if not inside.any():
        return np.zeros(0)
    t = tri[inside]
    w = np.stack([d2[inside], d3[inside], d1[inside]], axis=1) / area[inside][:, None]
    x = np.sum(w * t[:, :, 0], axis=1)
    x = np.unique(np.round(x[x < origin[0]], 9))
    return x[::-1]


def _orient_outward(mesh: trimesh.Trimesh) -> None:
    trimesh.repair.fix_normals(mesh)
    if mesh.volume < 0:
        mesh.invert()


def axis_matrix(up: str, forward: str) -> np.ndarray:
    """Rotation (3, 3) taking a file's axes to the mouth frame's: ``forward`` -> +x, ``up`` -> +z."""
    sign_f = -1.0 if forward.startswith("-") else 1.0
    sign_u = -1.0 if up.startswith("-") else 1.0
    f_axis, u_axis = forward.lstrip("-+"), up.lstrip("-+")
    if f_axis not in _AXES or u_axis not in _AXES or f_axis == u_axis:
        raise SurfaceError(f"up={up!r} and forward={forward!r} must be two different axes among x, y, z")
    rot = np.zeros((3, 3))
    rot[0, _AXES[f_axis]] = sign_f
    rot[2, _AXES[u_axis]] = sign_u
    rot[1] = np.cross(rot[2], rot[0])
    return rot


def load_surface(
    path: str | Path,
    *,
    units: str = "m",
    up: str = "y",
    forward: str = "z",
    mouth: tuple[float, float, float] | None = None,
    rest_jaw_deg: float = 15.0,
    cavity: CavityShape | None = None,
    teeth: TeethSelection | None = None,
    inner_mouth: InnerMouthSelection | None = None,
) -> HeadSurface:
    """Load a user head mesh (OBJ/STL/PLY) and bring it into the mouth frame.

    ``mouth`` is the lip centre in the file's own coordinates and units; without it the landmark is
    :func:`mouth_guess`'s. The mesh is repaired and closed (:func:`read_scan`: what was done is in the
    surface's ``repairs``); a mesh with closed lips or no cavity gets the procedural cavity carved at the
    landmark. ``teeth`` (None: none, as before) keeps the parts it selects as the surface's teeth
    (:mod:`mjxbite.head.teeth`) instead of dropping them; ``inner_mouth`` (None: the procedural cavity,
    as before) makes the scan's own inner mouth the oral cavity (:mod:`mjxbite.head.innermouth`), its
    measured depth the cavity's.
    """
    path = Path(path)
    scan = read_scan(path, units=units, up=up, forward=forward)
    mesh, loops, repairs = scan.skin, scan.loops, scan.repairs
    if mouth is not None:
        landmark = to_mouth_axes(mouth, units=units, up=up, forward=forward)
    else:
        landmark = mouth_guess(mesh, loops)
    mesh.apply_translation(-landmark)
    others = [part.copy().apply_translation(-landmark) for part in scan.others]
    chosen = () if teeth is None else select_teeth(others, teeth, str(path))
    cavity = cavity or CavityShape()
    scan_cavity = None
    if inner_mouth is not None:
        mesh, scan_cavity = _scan_cavity(mesh, others, inner_mouth, {t.part for t in chosen}, path)
        cavity = replace(cavity, depth_m=scan_cavity.depth_m)
    elif cavity_depth_m(mesh) < 0.8 * cavity.depth_m:
        mesh = carve_mouth(mesh, cavity, path)
    used = {t.part for t in chosen} | ({scan_cavity.part} if scan_cavity else set())
    if used:
        kept = tuple(len(p.faces) for k, p in enumerate(others, start=1) if k not in used)
        repairs = replace(repairs, dropped_parts=kept)
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    holes = tuple(loop.as_dict() for loop in loops)
    return HeadSurface(mesh, cavity, rest_jaw_deg, str(path), digest, holes, repairs, chosen, scan_cavity)


def _scan_cavity(
    mesh: trimesh.Trimesh,
    others: list[trimesh.Trimesh],
    selection: InnerMouthSelection,
    teeth: set[int],
    path: Path,
) -> tuple[trimesh.Trimesh, InnerMouth]:
    """The skin with the scan's own inner mouth as its oral cavity (mjxbite.head.innermouth): a lining
    part cut out of it, or its own inner surface as it is; refused where the mouth stays shut."""
    part = select_lining(others, selection, str(path), teeth)
    if part:
        volume = lining_cavity(others[part - 1], str(path))
        try:
            mesh = mesh.difference(volume, engine="manifold")
        except Exception as exc:  # the boolean backend raises its own types
            raise InnerMouthError(
                f"{path}: cutting the inner-mouth part {part} out of the skin failed ({exc})"
            ) from exc
    if not mesh.is_watertight:
        raise InnerMouthError(
            f"{path}: cutting the inner-mouth part {part} out of the skin left it open; repair the part, "
            "or leave out --inner-mouth for the procedural cavity"
        )
    depth = cavity_depth_m(mesh)
    if depth < MIN_LINING_DEPTH_M:
        what = f"part {part}" if part else "the skin's own inner surface (no lining part found)"
        raise InnerMouthError(
            f"{path}: --inner-mouth: with {what} as the oral cavity the mouth is {1000 * depth:.0f} mm deep "
            f"(at least {1000 * MIN_LINING_DEPTH_M:.0f} mm needed); check --mouth (the lip centre), name the "
            "lining part (--inner-mouth K, as inspect lists the parts), or leave out --inner-mouth for the "
            "procedural cavity"
        )
    return mesh, InnerMouth(part, len(others[part - 1].faces) if part else 0, depth)


@dataclass(frozen=True)
class Scan:
    """A mesh file read and repaired as the loader does, before the mouth frame's origin is set: metres,
    mouth-frame axes, the file's origin."""

    skin: trimesh.Trimesh  # the largest part, repaired and closed
    loops: list[BoundaryLoop]  # the skin's holes, as capped
    repairs: SurfaceRepairs  # what was done (``dropped_parts``: every part besides the skin)
    others: tuple[trimesh.Trimesh, ...]  # the other parts as read, largest first: part k is others[k - 1]


def read_scan(path: str | Path, *, units: str = "m", up: str = "y", forward: str = "z") -> Scan:
    """Read a head mesh, check its size (units) and repair it (:func:`_repair`); no mouth, no carving."""
    path = Path(path)
    vertices, faces, ignored = _read(path, units=units, up=up, forward=forward)
    mesh, cleaned = clean_mesh(vertices, faces)
    size = float(np.max(mesh.extents))
    if not HEAD_SIZE_RANGE_M[0] <= size <= HEAD_SIZE_RANGE_M[1]:
        raise SurfaceError(
            f"{path}: the head is {size:.3g} m across with units={units!r}; an adult head is "
            f"{HEAD_SIZE_RANGE_M[0]}-{HEAD_SIZE_RANGE_M[1]} m: pass the right --units"
        )
    parts = skin_parts(mesh)
    skin, loops, repairs = _repair(parts[0], path, SurfaceRepairs(ignored=ignored, **cleaned))
    if len(parts) > 1:
        repairs = replace(repairs, dropped_parts=tuple(len(part.faces) for part in parts[1:]))
    return Scan(skin, loops, repairs, tuple(parts[1:]))


def read_mesh(path: str | Path, *, units: str = "m", up: str = "y", forward: str = "z") -> trimesh.Trimesh:
    """Read a triangle mesh (OBJ/STL/PLY) into metres with the mouth frame's axes (+x forward, +z up).

    The origin stays the file's. Duplicated and unreferenced vertices, zero-area and duplicated faces
    are removed (:func:`~mjxbite.head.repair.clean_mesh`); an unreadable or empty file, NaN
    coordinates, unknown units or bad axes raise :class:`SurfaceError` naming the file.
    """
    vertices, faces, _ = _read(Path(path), units=units, up=up, forward=forward)
    return clean_mesh(vertices, faces)[0]


def _read(path: Path, *, units: str, up: str, forward: str) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """The file's vertices (in metres, mouth axes) and triangles as stored, and what it carried that a
    head does not use (texture coordinates, materials, colours)."""
    try:
        unit_scale(units)
    except SurfaceError as exc:
        raise SurfaceError(f"{path}: {exc}") from None
    if not path.is_file():
        raise SurfaceError(f"{path}: no such mesh file")
    try:
        # process=False: processing silently drops NaN vertices (and their faces) before they can be
        # reported; a missing material or texture file is no error here (only the geometry is used)
        loaded = trimesh.load(path, force="mesh", process=False)
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise SurfaceError(f"{path}: cannot read mesh ({exc})") from exc
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise SurfaceError(f"{path}: the mesh is empty (no triangles): export the head as a triangle mesh")
    if not np.isfinite(loaded.vertices).all():
        raise SurfaceError(f"{path}: the mesh has NaN or infinite vertex coordinates")
    verts = to_mouth_axes(loaded.vertices, units=units, up=up, forward=forward)
    return verts, np.asarray(loaded.faces), ignored_attributes(loaded)


def to_mouth_axes(points: np.ndarray, *, units: str, up: str, forward: str) -> np.ndarray:
    """File coordinates (..., 3) in ``units`` -> metres along the mouth frame's axes (origin unchanged)."""
    return (np.asarray(points, float) * unit_scale(units)) @ axis_matrix(up, forward).T


def unit_scale(units: str) -> float:
    """Metres per file unit (m, dm, cm, mm)."""
    if units not in UNIT_SCALE:
        raise SurfaceError(f"units must be one of {sorted(UNIT_SCALE)}, got {units!r}")
    return UNIT_SCALE[units]


#: Faces above which a scan is decimated before it is repaired: a head needs ~10^4 faces to keep its
#: shape at the resolution the tetrahedra have, and the repairs and fTetWild slow down with the count.
MAX_SCAN_FACES = 200_000


def _repair(
    mesh: trimesh.Trimesh, path: Path, repairs: SurfaceRepairs
) -> tuple[trimesh.Trimesh, list[BoundaryLoop], SurfaceRepairs]:
    """The skin (a scan's largest part), consistently wound and outward, closed (every boundary
    loop capped, mjxbite.head.holes), decimated if dense (once closed: decimating an open surface tears
    its boundary into non-manifold edges); where that fails or the result crosses itself, remeshed by
    fTetWild's winding number (mjxbite.head.repair). What was done, in ``repairs``."""
    repairs = replace(repairs, rewound_faces=rewind_consistently(mesh))
    if _enclosed_volume(mesh) < 0:  # open or not, the outward side is where the volume is positive
        mesh.invert()
        repairs = replace(repairs, inside_out=True)
    loops: list[BoundaryLoop] = []
    trouble = ""
    if not mesh.is_watertight:
        try:
            mesh, loops = cap_holes(mesh)
            repairs = replace(repairs, closed_by=ClosureMethod.CAPPED)
        except ValueError as exc:
            trouble = str(exc)
    if not trouble and len(mesh.faces) > MAX_SCAN_FACES:
        mesh, repairs, trouble = _decimate(mesh, path, repairs)
    if not trouble and not mesh.is_watertight:
        trouble = _why_open(mesh, loops, repairs.decimated_from_faces)
    if not trouble:
        crossing = self_intersections(mesh)
        repairs = replace(repairs, self_intersections=crossing)
        if crossing:
            trouble = f"{crossing} pairs of faces cross each other"
    if trouble:
        print(f"{path}: {trouble}; closing it by fTetWild's winding number instead", flush=True)
        try:
            mesh = remesh_closed(mesh)
        except (ValueError, TimeoutError, RuntimeError) as exc:
            raise SurfaceError(
                f"{path}: the surface cannot be closed ({trouble}) and fTetWild's winding number did not "
                f"close it ({exc}); repair it first (e.g. MeshLab: Select non-manifold edges, delete, "
                "then close holes)"
            ) from None
        repairs = replace(repairs, closed_by=ClosureMethod.FTETWILD_WINDING_NUMBER, notes=(trouble,))
    _orient_outward(mesh)
    return mesh, loops, repairs


def _decimate(
    mesh: trimesh.Trimesh, path: Path, repairs: SurfaceRepairs
) -> tuple[trimesh.Trimesh, SurfaceRepairs, str]:
    """A closed scan decimated to :data:`MAX_SCAN_FACES` and mended where the decimation left edges
    more than two faces share; what went wrong ("" if nothing did)."""
    import fast_simplification

    print(f"{path}: {len(mesh.faces):,} faces, decimating to {MAX_SCAN_FACES:,} first", flush=True)
    verts, faces = fast_simplification.simplify(
        mesh.vertices, mesh.faces, target_reduction=1.0 - MAX_SCAN_FACES / len(mesh.faces)
    )
    repairs = replace(repairs, decimated_from_faces=len(mesh.faces))
    mesh = trimesh.Trimesh(verts, faces, process=True)
    if mesh.is_watertight:
        return mesh, repairs, ""
    try:
        mesh, mended = mend_non_manifold(mesh)
    except ValueError as exc:
        return (
            mesh,
            repairs,
            f"decimating from {repairs.decimated_from_faces:,} faces tore the surface ({exc})",
        )
    return mesh, replace(repairs, mended_faces=mended), ""


def _enclosed_volume(mesh: trimesh.Trimesh) -> float:
    """Signed volume the faces sweep about their centroid: the volume of a closed surface, close to it
    for one with small holes; negative when the faces are wound inward."""
    tri = mesh.triangles - mesh.triangles.mean(axis=(0, 1))
    return float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6.0)


def _why_open(mesh: trimesh.Trimesh, loops: list[BoundaryLoop], decimated_from_faces: int) -> str:
    """Why a surface is not closed after its holes were capped (and it was decimated)."""
    counts = np.unique(np.sort(mesh.edges, axis=1), axis=0, return_counts=True)[1]
    shared = int(np.sum(counts > 2))
    what = f"{shared} edges shared by more than two faces (non-manifold)" if shared else "it overlaps itself"
    if decimated_from_faces:  # flat caps and flat patches let the decimation collapse edges into each other
        return f"decimating from {decimated_from_faces:,} faces left {what}"
    found = ", ".join(f"{loop.kind} ({len(loop.vertices)} edges)" for loop in loops)
    return (
        "not closed"
        + (f" after capping its holes ({found})" if found else " though it has no holes")
        + f": {what}"
    )


def skin_parts(mesh: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    """The connected parts of a scan, largest surface first: the first is its skin."""
    return sorted(mesh.split(only_watertight=False), key=lambda part: part.area, reverse=True)


def mouth_guess(mesh: trimesh.Trimesh, loops: list[BoundaryLoop]) -> np.ndarray:
    """The lip centre of a surface in the mouth axes: the centre of a lip slit among its holes (an
    open-lipped FLAME/DECA scan), else :func:`find_mouth`."""
    slits = [loop for loop in loops if loop.kind == "lip_slit"]
    if slits:
        return np.asarray(slits[0].centre, float)
    return find_mouth(mesh)


def find_mouth(mesh: trimesh.Trimesh) -> np.ndarray:
    """Lip centre guess: the centre of an open mouth, else the forward-most surface point near mid-width
    in the lower half of the face (closed lips).

    The open mouth is found by rays along -x in the mid-width plane, 2 mm apart in height: the rays
    through the lips' gap travel deep into the cavity, those above and below it stop at the lips. The
    chin's or the nose's step back is not a mouth: under the chin the deep rays run on down the neck,
    under the nose they stop within a few centimetres.
    """
    v = mesh.vertices
    lo, hi = mesh.bounds
    mid_y = 0.5 * (lo[1] + hi[1])
    opening = _mouth_opening(mesh, mid_y)
    if opening is not None:
        return opening
    height = hi[2] - lo[2]
    band = (
        (np.abs(v[:, 1] - mid_y) < 0.01)
        & (v[:, 2] > lo[2] + 0.25 * height)
        & (v[:, 2] < lo[2] + 0.55 * height)
    )
    if not band.any():
        raise SurfaceError("cannot find the mouth: pass --mouth X,Y,Z (the lip centre in file coordinates)")
    front = v[band][np.argmax(v[band][:, 0])]
    return front - np.array([0.004, 0.0, 0.0])


#: A ray through an open mouth reaches this much deeper than the lips above and below it (m): a cavity
#: is ~10 cm deep, the step under a nose 1-2 cm.
MOUTH_OPENING_DEPTH_M = 0.03


def _mouth_opening(mesh: trimesh.Trimesh, mid_y: float) -> np.ndarray | None:
    """The centre of the deepest run of deep rays with shallow rays (lips) above and below it, or None."""
    lo, hi = mesh.bounds
    y = mesh.vertices[mesh.faces, 1]
    across = (y.min(axis=1) <= mid_y) & (y.max(axis=1) >= mid_y)  # the only faces a mid-width ray can hit
    mesh = trimesh.Trimesh(mesh.vertices, mesh.faces[across], process=False)
    start_x = hi[0] + 0.01
    heights = np.arange(lo[2] + 0.15 * (hi[2] - lo[2]), lo[2] + 0.75 * (hi[2] - lo[2]), 0.002)
    first_hit = np.full(len(heights), -np.inf)  # a ray that misses the head: nothing to stop it
    for k, z in enumerate(heights):
        hits = _ray_hits_minus_x(mesh, np.array([start_x, mid_y, z]))
        if len(hits):
            first_hit[k] = hits[0]
    best, best_depth = None, 0.0
    k = 0
    while k < len(heights):
        if k == 0 or first_hit[k] >= first_hit[k - 1] - MOUTH_OPENING_DEPTH_M:
            k += 1
            continue
        end = k  # a run of rays deeper than the ray above it (k - 1) by the threshold
        while end < len(heights) and first_hit[end] < first_hit[k - 1] - MOUTH_OPENING_DEPTH_M:
            end += 1
        if end < len(heights):
            lips = first_hit[[k - 1, end]]
            depth = float(lips.min() - first_hit[k:end].min())
            if np.isfinite(lips).all() and depth >= MOUTH_OPENING_DEPTH_M and depth > best_depth:
                best_depth = depth
                best = np.array([lips.mean() - 0.004, mid_y, 0.5 * (heights[k] + heights[end - 1])])
        k = end
    return best


def carve_mouth(mesh: trimesh.Trimesh, cavity: CavityShape, source: str | Path = "mesh") -> trimesh.Trimesh:
    """Cut the procedural oral cavity into a head with closed lips, at its mouth frame origin."""
    front = 0.04
    extents = [cavity.depth_m + front, 2 * cavity.half_width_m, 2 * cavity.half_height_m]
    box = trimesh.creation.box(extents=extents)
    box.apply_translation([(front - cavity.depth_m) / 2.0, 0.0, 0.0])
    try:
        carved = mesh.difference(box, engine="manifold")
    except Exception as exc:  # the boolean backend raises its own types
        raise SurfaceError(
            f"{source}: this head has closed lips or no oral cavity and carving one failed ({exc}); "
            "pass a mesh with an open mouth and a cavity, or --mouth at the lip centre"
        ) from exc
    if not carved.is_watertight or cavity_depth_m(carved) < 0.8 * cavity.depth_m:
        raise SurfaceError(
            f"{source}: carving an oral cavity at the mouth landmark did not open the mouth; "
            "check --mouth (lip centre in file coordinates), --up and --forward"
        )
    return carved
