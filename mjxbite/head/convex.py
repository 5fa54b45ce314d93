"""Approximate convex decomposition of (open) triangle meshes, for MuJoCo mesh geoms.

MuJoCo collides a mesh geom as its convex hull, and the hull of a U-shaped mandible fills the oral
cavity between its arms. Here a mesh is split recursively until every piece's hull hugs the surface: a
piece's **concavity** is the largest distance from its hull's surface to the mesh's surface (sampled on
both), and the worst piece is bisected (2-means on its vertices, started from a split across its
principal axis) until every concavity is within tolerance or the piece budget is spent. The distance is
measured to the whole mesh, not only to the piece's own part: a hull may overlap bone of another piece,
but not reach into space where there is no bone, which is what keeps the mouth free. It needs vertices
and triangles only, so open, non-watertight meshes (OpenSim skulls) work.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import ConvexHull, QhullError, cKDTree

__all__ = [
    "ConvexPiece",
    "SampledSurface",
    "convex_decomposition",
    "hull_concavity",
    "points_in_hulls",
    "sample_surface",
]

#: Pieces whose hull holds less than this volume (m^3) are flat slivers: MuJoCo cannot give them inertia.
_MIN_HULL_VOLUME_M3 = 1e-9


@dataclass(frozen=True)
class ConvexPiece:
    """One convex piece: its hull's vertices (k, 3) and how far the hull strays from the mesh (m)."""

    points: np.ndarray
    concavity_m: float
    volume_m3: float


def sample_surface(
    mesh: trimesh.Trimesh, spacing_m: float, *, at_least: int, at_most: int, seed: int = 0
) -> tuple[np.ndarray, np.ndarray]:
    """Points about ``spacing_m`` apart on ``mesh`` (their count kept in [at_least, at_most]), and their faces."""
    count = int(min(at_most, max(at_least, mesh.area / spacing_m**2)))
    return trimesh.sample.sample_surface(mesh, count, seed=seed)


class SampledSurface:
    """A surface sampled about ``spacing_m`` apart, with the outward normal at each sample."""

    def __init__(
        self,
        mesh: trimesh.Trimesh,
        face_normals: np.ndarray,
        spacing_m: float,
        *,
        at_least: int,
        at_most: int,
    ) -> None:
        self.points, face = sample_surface(mesh, spacing_m, at_least=at_least, at_most=at_most)
        self.normals = np.asarray(face_normals)[face]
        self.tree = cKDTree(self.points)

    def depth(self, points: np.ndarray) -> np.ndarray:
        """Distance of each point to the nearest sample: negative in front of it (outside), else positive.

        A point in the sample's tangent plane counts as on or behind the surface: a hull face lying on a
        flat face of the mesh is not outside it.
        """
        dist, idx = self.tree.query(points)
        front = np.einsum("ij,ij->i", points - self.points[idx], self.normals[idx]) > 0
        return np.where(front, -dist, dist)


def _outward_face_normals(mesh: trimesh.Trimesh) -> np.ndarray:
    """Face normals made consistent per connected part and pointing away from that part's centre.

    An open mesh has no inside to orient by; on a bone surface the area-weighted majority of the faces
    faces away from the part's centroid, which decides the part's sign.
    """
    mesh = mesh.copy()
    trimesh.repair.fix_winding(mesh)
    normals = mesh.face_normals.copy()
    for part in trimesh.graph.connected_components(mesh.face_adjacency, nodes=np.arange(len(mesh.faces))):
        centre = mesh.triangles_center[part].mean(axis=0)
        score = np.sum(
            np.einsum("ij,ij->i", mesh.triangles_center[part] - centre, normals[part]) * mesh.area_faces[part]
        )
        if score < 0:
            normals[part] *= -1.0
    return normals


def hull_concavity(points: np.ndarray, surface: SampledSurface, spacing_m: float) -> tuple[float, float]:
    """(how far the hull of ``points`` reaches outside the surface, hull volume).

    The hull's own surface is sampled about ``spacing_m`` apart and each sample's distance to the mesh
    counts where it lies in front of the mesh (outside the bone); behind it (e.g. across the inside of a
    cranium shell) the hull covers bone, not air. A flat or too small point set has no hull: (0, 0).
    """
    try:
        hull = ConvexHull(points)
    except (QhullError, ValueError):
        return 0.0, 0.0
    tri = trimesh.Trimesh(points, hull.simplices, process=False)  # unused points do not matter here
    samples, _ = sample_surface(tri, spacing_m, at_least=200, at_most=100_000, seed=1)
    return float(np.maximum(-surface.depth(samples), 0.0).max()), float(hull.volume)


def _bisect(points: np.ndarray) -> np.ndarray:
    """Boolean labels splitting ``points`` in two compact halves (2-means from a principal-axis split)."""
    centred = points - points.mean(axis=0)
    axis = np.linalg.svd(centred, full_matrices=False)[2][0]
    proj = centred @ axis
    labels = proj > np.median(proj)
    for _ in range(25):
        if labels.all() or not labels.any():
            break
        c0, c1 = points[~labels].mean(axis=0), points[labels].mean(axis=0)
        new = np.sum((points - c1) ** 2, axis=1) < np.sum((points - c0) ** 2, axis=1)
        if np.array_equal(new, labels):
            break
        labels = new
    if labels.all() or not labels.any():  # every point identical along the axis: split by order
        labels = np.arange(len(points)) >= len(points) // 2
    return labels


def _components(vertices: np.ndarray, faces: np.ndarray) -> list[np.ndarray]:
    """Vertex indices of each connected piece of the mesh (vertices sharing a triangle are joined)."""
    n = len(vertices)
    edges = np.vstack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    graph = coo_matrix((np.ones(len(edges)), (edges[:, 0], edges[:, 1])), shape=(n, n))
    ncomp, label = connected_components(graph, directed=False)
    used = np.zeros(n, bool)
    used[faces.ravel()] = True
    return [np.where((label == k) & used)[0] for k in range(ncomp) if np.any((label == k) & used)]


def convex_decomposition(
    vertices: np.ndarray,
    faces: np.ndarray,
    *,
    max_concavity_m: float = 0.004,
    max_pieces: int = 24,
    min_piece_vertices: int = 12,
    spacing_m: float = 0.001,
) -> list[ConvexPiece]:
    """Split a triangle mesh into convex pieces whose hulls stay within ``max_concavity_m`` of it.

    Connected parts of the mesh start as separate pieces; a part whose hull has no volume (a stray flat
    triangle) is dropped. The worst piece is bisected until every piece is within tolerance, a piece
    has fewer than ``2 * min_piece_vertices`` vertices, or there are ``max_pieces`` pieces. Returns the
    pieces in a deterministic order (the order they were made).
    """
    vertices = np.asarray(vertices, float)
    faces = np.asarray(faces, np.int64)
    if len(faces) == 0 or len(vertices) < 4:
        raise ValueError("convex decomposition needs a mesh with triangles")
    if not np.isfinite(vertices).all():
        raise ValueError("convex decomposition: the mesh has NaN or infinite vertices")
    mesh = trimesh.Trimesh(vertices, faces, process=False)
    surface = SampledSurface(mesh, _outward_face_normals(mesh), spacing_m, at_least=1000, at_most=400_000)

    heap: list[tuple[float, int, np.ndarray, float]] = []
    done: list[tuple[int, np.ndarray, float, float]] = []
    counter = 0

    def push(ids: np.ndarray) -> None:
        nonlocal counter
        concavity, volume = hull_concavity(vertices[ids], surface, 2.0 * spacing_m)
        if volume < _MIN_HULL_VOLUME_M3:
            return  # flat sliver: no volume to collide with, and MuJoCo could not give it inertia
        heapq.heappush(heap, (-concavity, counter, ids, volume))
        counter += 1

    for ids in _components(vertices, faces):
        push(ids)
    while heap:
        neg, order, ids, volume = heapq.heappop(heap)
        concavity = -neg
        full = len(done) + len(heap) + 1 >= max_pieces
        if concavity <= max_concavity_m or len(ids) < 2 * min_piece_vertices or full:
            done.append((order, ids, concavity, volume))
            continue
        labels = _bisect(vertices[ids])
        push(ids[~labels])
        push(ids[labels])
    done.sort(key=lambda item: item[0])
    pieces = []
    for _, ids, concavity, volume in done:
        pts = vertices[ids]
        hull = ConvexHull(pts)
        pieces.append(ConvexPiece(pts[hull.vertices], concavity, volume))
    return pieces


def points_in_hulls(points: np.ndarray, hulls: list[np.ndarray], tol: float = 0.0) -> np.ndarray:
    """Which of ``points`` (n, 3) lie inside at least one of the convex hulls (given by their vertices)."""
    points = np.asarray(points, float)
    inside = np.zeros(len(points), bool)
    for h in hulls:
        eq = ConvexHull(h).equations  # rows (normal, offset): normal . x + offset <= 0 inside
        inside |= np.all(points @ eq[:, :3].T + eq[:, 3] <= tol, axis=1)
    return inside
