"""Surface -> tetrahedral mesh with fTetWild (pytetwild), sized to a target vertex count, quality-checked.

fTetWild cannot be asked for a vertex count, so the surface is decimated (fast-simplification) to a
trial size and tetrahedralised coarsely; the trial size is bisected until the tet mesh has the target
number of vertices within a tolerance. The paper's head has 342 vertices.

fTetWild keeps its surface within an envelope of the input. Its default (1e-3 of the bounding-box
diagonal, ~0.4 mm on a head) is what the shipped head was built with; at 342 vertices, where edges are
~25 mm long, it forces slivers along every crease of a detailed scan, and every trial takes tens of
seconds. A ~2 mm envelope (``envelope_m``) meshed the ICT scan ~50x faster with better elements.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import trimesh

from mjxbite.errors import Error
from mjxbite.head.tetwild import TETWILD_TIME_LIMIT_S, tetwild

__all__ = [
    "MIN_VERTICES",
    "MouthRefinement",
    "TetError",
    "TetMesh",
    "TetQuality",
    "TET_EDGES",
    "check_quality",
    "quality_problem",
    "positively_oriented",
    "signed_volumes",
    "tet_quality",
    "tetrahedralize",
]

#: The six edges of a tetrahedron, as pairs of its corner positions.
TET_EDGES = ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))
#: Below this many vertices fTetWild cannot keep a head with a mouth cavity in one piece.
MIN_VERTICES = 60
#: Elements worse than these are rejected: they make the elastic solve ill-conditioned.
MIN_DIHEDRAL_DEG = 1.0
#: Shape quality 6*sqrt(2)*V / l_rms^3 (1 for a regular tet, 0 for a flat one). A *shape* criterion: a
#: small but well-shaped element (thin features such as a nose or ear need them) is not degenerate.
MIN_SHAPE_QUALITY = 1e-3


class TetError(Error, ValueError):
    """A tetrahedral mesh could not be made or is unusable; the message says why and what to change."""


@dataclass(frozen=True)
class TetMesh:
    """Vertices (n, 3) in metres and positively oriented tetrahedra (m, 4)."""

    vertices: np.ndarray
    tets: np.ndarray

    @property
    def nvert(self) -> int:
        return len(self.vertices)

    def boundary_faces(self) -> np.ndarray:
        """Boundary triangles (faces used by exactly one tet), (f, 3), wound with outward normals."""
        faces = self.tets[:, [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]]].reshape(-1, 3)
        _, inverse, counts = np.unique(
            np.sort(faces, axis=1), axis=0, return_inverse=True, return_counts=True
        )
        return faces[counts[inverse.ravel()] == 1]

    def boundary_vertices(self) -> np.ndarray:
        """Indices of vertices on the boundary surface."""
        return np.unique(self.boundary_faces())

    def contains(self, points: np.ndarray) -> np.ndarray:
        """Whether each of ``points`` (k, 3) lies in some element."""
        return self.locate(points)[0] >= 0

    def locate(self, points: np.ndarray, candidates: int = 32) -> tuple[np.ndarray, np.ndarray]:
        """For each point, the lowest-index element that holds it among the ``candidates`` whose
        centroids are nearest (all of them where none of those does), with its barycentric coordinates:
        (element (n,), -1 outside the tissue; coordinates (n, 4))."""
        from scipy.spatial import cKDTree

        points = np.asarray(points, float).reshape(-1, 3)
        if len(points) == 0:
            return np.zeros(0, dtype=np.int64), np.zeros((0, 4))
        corners = self.vertices[self.tets]
        centroid = corners.mean(axis=1)
        reach = float(np.linalg.norm(corners - centroid[:, None], axis=2).max())
        inverse = np.linalg.inv(np.transpose(corners[:, 1:] - corners[:, :1], (0, 2, 1)))

        def barycentric(rows: np.ndarray, elements: np.ndarray) -> np.ndarray:  # (n, k) -> (n, k, 4)
            local = np.einsum(
                "nkij,nkj->nki", inverse[elements], points[rows, None, :] - corners[elements, 0]
            )
            return np.concatenate([1.0 - local.sum(axis=2, keepdims=True), local], axis=2)

        distance, near = cKDTree(centroid).query(points, k=min(candidates, len(centroid)))
        near = near.reshape(len(points), -1)
        element = np.full(len(points), -1, dtype=np.int64)
        bary = np.zeros((len(points), 4))
        rows = np.arange(len(points))
        found = np.zeros(len(points), dtype=bool)
        for start in range(0, len(points), 8192):  # in blocks: (block, candidates, 4) at a time
            block = rows[start : start + 8192]
            full = barycentric(block, near[block])
            holds = (full >= -1e-9).all(axis=2)
            has = holds.any(axis=1)
            pick = np.where(holds, near[block], np.iinfo(np.int64).max).argmin(axis=1)
            found[block] = has
            element[block[has]] = near[block[has], pick[has]]
            bary[block[has]] = full[has, pick[has]]
        # Beyond every element's reach from its centroid a point is outside the tissue; nearer, with no
        # candidate holding it (a sliver's centroid can sit far from its corners), test every element.
        doubtful = rows[~found & (np.reshape(distance, (len(points), -1))[:, 0] <= reach)]
        for start in range(0, len(doubtful), 64):
            block = doubtful[start : start + 64]
            everyone = np.broadcast_to(np.arange(len(centroid)), (len(block), len(centroid)))
            full = barycentric(block, everyone)
            holds = (full >= -1e-9).all(axis=2)
            has = holds.any(axis=1)
            first = np.argmax(holds, axis=1)
            element[block[has]] = first[has]
            bary[block[has]] = full[has, first[has]]
        return element, bary


@dataclass(frozen=True)
class TetQuality:
    """Element-quality figures reported in ``head.json``."""

    n_tets: int
    n_inverted: int
    n_degenerate: int
    min_volume_m3: float
    volume_ratio: float  # smallest / mean element volume (reported; small elements are allowed)
    min_shape_quality: float  # 6 sqrt(2) V / l_rms^3, 1 = regular tetrahedron
    min_dihedral_deg: float
    max_dihedral_deg: float
    total_volume_m3: float


def signed_volumes(v: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Signed volume of each tetrahedron ``t`` (m, 4) over vertices ``v`` (n, 3); a TetMesh's are positive."""
    a, b, c, d = (v[t[:, i]] for i in range(4))
    return np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6.0


def positively_oriented(v: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The tetrahedra ``t`` over vertices ``v`` with two corners swapped where their volume is negative."""
    t = np.array(t, np.int64)
    flip = signed_volumes(v, t) < 0
    t[flip] = t[flip][:, [0, 2, 1, 3]]
    return t


def tet_quality(mesh: TetMesh) -> TetQuality:
    """Volumes and dihedral angles of every element."""
    v, t = mesh.vertices, mesh.tets
    vol = signed_volumes(v, t)
    mean = float(np.mean(np.abs(vol)))
    # Dihedral angles from the four outward face normals: the angle at an edge is pi - angle(n_i, n_j).
    faces = t[:, [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]]]
    p = v[faces]
    n = np.cross(p[..., 1, :] - p[..., 0, :], p[..., 2, :] - p[..., 0, :])
    n /= np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-300)
    # Any two of the four faces meet at an edge: their six pairs are the same index pairs as the edges.
    cos = np.stack([np.einsum("ij,ij->i", n[:, i], n[:, j]) for i, j in TET_EDGES], axis=1)
    dihedral = 180.0 - np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    l_rms = np.sqrt(np.mean([np.sum((v[t[:, i]] - v[t[:, j]]) ** 2, axis=1) for i, j in TET_EDGES], axis=0))
    shape = 6.0 * np.sqrt(2.0) * vol / np.maximum(l_rms, 1e-300) ** 3
    return TetQuality(
        n_tets=len(t),
        n_inverted=int(np.sum(vol < 0)),
        n_degenerate=int(np.sum(np.abs(shape) < MIN_SHAPE_QUALITY)),
        min_volume_m3=float(vol.min()),
        volume_ratio=float(np.abs(vol).min() / mean),
        min_shape_quality=float(np.abs(shape).min()),
        min_dihedral_deg=float(dihedral.min()),
        max_dihedral_deg=float(dihedral.max()),
        total_volume_m3=float(vol.sum()),
    )


@dataclass(frozen=True)
class MouthRefinement:
    """A graded mesh: the surface inside a sphere around the mouth is decimated to ``surface_vertices``
    (as if the whole surface had that many), the rest as coarse as the vertex target needs.

    The contact forces fall with element size where the spoon presses (docs/convergence.md); the cranium
    carries none. Fine inside and coarse outside, a 766-vertex head gave the forces of a uniform 1244-vertex
    one. Mouth frame, metres; the default sphere takes in the lips and the whole 105 mm cavity.
    """

    surface_vertices: int = 1500
    radius_m: float = 0.075
    centre_m: tuple[float, float, float] = (-0.05, 0.0, 0.0)

    def __post_init__(self) -> None:
        if self.surface_vertices < MIN_VERTICES or not self.radius_m > 0:
            raise TetError(
                f"mouth refinement needs >= {MIN_VERTICES} surface vertices and a positive radius, got "
                f"{self.surface_vertices} and {self.radius_m:g} m"
            )


def _decimate(surface: trimesh.Trimesh, n_surface: int) -> tuple[np.ndarray, np.ndarray]:
    import fast_simplification

    reduction = 1.0 - n_surface / len(surface.vertices)
    if reduction <= 0:
        return np.asarray(surface.vertices, np.float64), np.asarray(surface.faces)
    verts, faces = fast_simplification.simplify(surface.vertices, surface.faces, target_reduction=reduction)
    return np.asarray(verts, np.float64), np.asarray(faces)


def _graded(
    surface: trimesh.Trimesh, n_surface: int, mouth: MouthRefinement
) -> tuple[np.ndarray, np.ndarray]:
    """The fine decimation's faces inside the sphere and the coarse one's outside it. The strip between
    them stays open: fTetWild's winding-number inside test closes it."""
    parts = []
    for n, inside in ((mouth.surface_vertices, True), (n_surface, False)):
        verts, faces = _decimate(surface, n)
        near = np.linalg.norm(verts - np.asarray(mouth.centre_m), axis=1) < mouth.radius_m
        keep = near[faces].all(axis=1) if inside else (~near[faces]).all(axis=1)
        parts.append((verts, faces[keep]))
    (v_in, f_in), (v_out, f_out) = parts
    return np.concatenate([v_in, v_out]), np.concatenate([f_in, f_out + len(v_in)])


def _tetwild(
    surface: trimesh.Trimesh,
    n_surface: int,
    envelope_m: float | None,
    mouth: MouthRefinement | None = None,
    time_limit_s: float = TETWILD_TIME_LIMIT_S,
) -> TetMesh:
    verts, faces = _decimate(surface, n_surface) if mouth is None else _graded(surface, n_surface, mouth)
    envelope = {} if envelope_m is None else {"epsilon": envelope_m / float(np.linalg.norm(np.ptp(verts, 0)))}
    # One thread: fewer run-to-run differences, though fTetWild is not deterministic even so (the same
    # input gave 349/359/365 vertices), which is why the default head is shipped built.
    tv, tt = tetwild(
        verts,
        faces,
        time_limit_s=time_limit_s,
        edge_length_fac=0.15,
        optimize=True,
        coarsen=True,
        num_threads=1,
        **envelope,
    )
    if len(tt) == 0:
        raise TetError(f"fTetWild produced no tetrahedra from a {len(verts)}-vertex surface")
    used, tt = np.unique(tt, return_inverse=True)
    tt = tt.reshape(-1, 4)
    tv = tv[used]
    return TetMesh(tv, positively_oriented(tv, tt))  # fTetWild's come out negative


def _nudged(n_surface: int, n_max: int) -> int:
    """The next trial's size where this one failed or had the right size but bad elements: a slightly
    different decimation gives a different mesh."""
    return n_surface + 1 if n_surface < n_max else n_surface - 1


def tetrahedralize(
    surface: trimesh.Trimesh,
    target_vertices: int = 342,
    *,
    tolerance: float = 0.12,
    max_trials: int = 10,
    envelope_m: float | None = None,
    mouth: MouthRefinement | None = None,
    time_limit_s: float = TETWILD_TIME_LIMIT_S,
    progress: Callable[[str], None] | None = None,
) -> TetMesh:
    """Tetrahedralise a watertight surface to about ``target_vertices`` vertices and check its quality.

    ``envelope_m``: how far the tet mesh's surface may stray from the input (None: fTetWild's default).
    ``mouth``: grade the mesh, fine around the mouth (the coarse rest is what the target adjusts).
    ``time_limit_s``: one fTetWild run's limit; a run past it (fTetWild stalls on a few inputs, not
    reproducibly) or that fails counts as a trial, and the next trial meshes a decimation one vertex larger.

    Trials go on until a mesh with good elements is within ``tolerance`` of the target or ``max_trials``
    have run; then the closest good mesh is taken if it is within 50% of the target (a user's surface
    may not mesh closer), else this raises.
    """
    if envelope_m is not None and not envelope_m > 0:
        raise TetError(f"envelope {envelope_m:g} m must be positive")
    if target_vertices < MIN_VERTICES:
        raise TetError(
            f"vertex target {target_vertices} is too small to mesh a head with a mouth cavity "
            f"(minimum {MIN_VERTICES}); pass --vertices {MIN_VERTICES} or more"
        )
    if not surface.is_watertight:
        raise TetError("the surface is not watertight; repair it before tetrahedralising")
    lo, hi = 20, len(surface.vertices)
    n_surface = int(min(hi, max(lo, 0.8 * target_vertices)))
    best: TetMesh | None = None
    best_count: TetMesh | None = None  # closest count regardless of quality, for the error message
    problem: str | None = None
    for trial in range(max_trials):
        started = time.perf_counter()
        try:
            mesh = _tetwild(surface, n_surface, envelope_m, mouth, time_limit_s)
        except (TimeoutError, RuntimeError) as exc:
            problem = str(exc)
            if progress:
                progress(f"trial {trial + 1}: {n_surface} surface vertices -> {problem}")
            n_surface = _nudged(n_surface, len(surface.vertices))
            continue
        trouble = quality_problem(tet_quality(mesh))
        if progress:
            note = f" (rejected: {trouble})" if trouble else ""
            progress(
                f"trial {trial + 1}: {n_surface} surface vertices -> {mesh.nvert} tet vertices in "
                f"{time.perf_counter() - started:.1f} s{note}"
            )
        if best_count is None or abs(mesh.nvert - target_vertices) < abs(best_count.nvert - target_vertices):
            best_count = mesh
        if trouble:
            problem = trouble
        elif best is None or abs(mesh.nvert - target_vertices) < abs(best.nvert - target_vertices):
            best = mesh
        if abs(mesh.nvert - target_vertices) <= tolerance * target_vertices:
            if not trouble:
                break
            n_surface = _nudged(n_surface, len(surface.vertices))
            continue
        if mesh.nvert > target_vertices:
            hi = n_surface
        else:
            lo = n_surface
        if hi - lo <= 1:  # the bracket has closed on fTetWild's noise: a neighbouring decimation may land
            n_surface = _nudged(n_surface, len(surface.vertices))
            continue
        # The tet count is about proportional to the surface's, so step by the ratio (kept inside the
        # bracket): halving towards the whole surface's tens of thousands spent the trials far from the target.
        n_surface = min(hi - 1, max(lo + 1, round(n_surface * target_vertices / mesh.nvert)))
    if best is None or best_count is None:
        raise TetError(
            f"no fTetWild trial gave usable elements (last: {problem}); try another --vertices (or a longer "
            "time_limit_s where fTetWild ran past it)"
        )
    if best.nvert < 0.5 * target_vertices and n_surface >= len(surface.vertices) - 1:
        raise TetError(
            f"vertex target {target_vertices} is more than this surface gives: its finest mesh had "
            f"{best_count.nvert} vertices from all {len(surface.vertices)} surface vertices; pass a smaller "
            "--vertices or a denser surface mesh"
        )
    if abs(best.nvert - target_vertices) > 0.5 * target_vertices:
        raise TetError(
            f"could not mesh this surface near {target_vertices} vertices with good elements "
            f"(best {best.nvert}, closest count {best_count.nvert}); "
            "the target is too small for the surface's features"
        )
    check_quality(tet_quality(best))
    return best


def quality_problem(quality: TetQuality) -> str | None:
    """Why the elements are unusable (inverted or degenerate), or None when they are fine."""
    if quality.n_inverted:
        return f"{quality.n_inverted} inverted tetrahedra"
    if quality.min_dihedral_deg < MIN_DIHEDRAL_DEG or quality.n_degenerate:
        return (
            f"degenerate tetrahedra: min dihedral {quality.min_dihedral_deg:.2f} deg, "
            f"{quality.n_degenerate} elements of shape quality below {MIN_SHAPE_QUALITY:g}"
        )
    return None


def check_quality(quality: TetQuality) -> None:
    """Reject inverted or degenerate elements, which would break the elastic solve."""
    trouble = quality_problem(quality)
    if trouble:
        raise TetError(trouble)
