"""Repairs of a messy head scan, each counted for the report: what the loader changed and how it closed.

A scan as researchers have it: vertices duplicated (an OBJ split at its texture seams), vertices no
face uses, zero-area faces, faces wound against their neighbours or a whole surface turned inside
out, parts that cross themselves, texture coordinates and colours the simulation has no use for.
:class:`SurfaceRepairs` records what was done (``head.json`` ``surface_repairs``, the build's output).

Where capping the holes (mjxbite.head.holes) cannot close the surface, or the closed surface crosses
itself, :func:`remesh_closed` closes it the robust way: fTetWild (pytetwild) decides inside from the
generalised winding number of the input, which open, non-manifold and self-intersecting input does
not confuse; its tetrahedra are voxelised and marching cubes turns them into a watertight, manifold
surface again.
"""

from __future__ import annotations

import enum
from dataclasses import asdict, dataclass, field

import numpy as np
import trimesh

from mjxbite.head.tetwild import tetwild

__all__ = [
    "ClosureMethod",
    "SurfaceRepairs",
    "clean_mesh",
    "mend_non_manifold",
    "remesh_closed",
    "rewind_consistently",
    "self_intersections",
]


class ClosureMethod(enum.StrEnum):
    """How the loader got a closed surface (``head.json`` ``surface_repairs.closed_by``)."""

    ALREADY_CLOSED = "already_closed"
    CAPPED = "capped"  # every boundary loop capped by ear clipping (mjxbite.head.holes)
    FTETWILD_WINDING_NUMBER = "ftetwild_winding_number"  # remesh_closed


@dataclass(frozen=True)
class SurfaceRepairs:
    """What the loader changed in a scan, in the order it did it."""

    ignored: tuple[str, ...] = ()  # what the file carried that a head does not use (textures, colours)
    merged_vertices: int = 0  # duplicates of another vertex's position
    unreferenced_vertices: int = 0
    degenerate_faces: int = 0  # zero area
    duplicate_faces: int = 0
    dropped_parts: tuple[int, ...] = ()  # faces of each connected part dropped besides the skin
    decimated_from_faces: int = 0  # 0: not decimated
    mended_faces: int = 0  # on edges the decimation left shared by more than two faces: removed, gaps capped
    rewound_faces: int = 0  # wound against their neighbours
    inside_out: bool = False  # the surface's normals pointed inwards, all of it turned
    self_intersections: int = 0  # pairs of faces crossing each other, after closing by caps
    closed_by: ClosureMethod = ClosureMethod.ALREADY_CLOSED
    notes: tuple[str, ...] = field(default=())  # why a fallback ran

    def as_dict(self) -> dict[str, object]:
        out = asdict(self)
        out["closed_by"] = str(self.closed_by)
        out["ignored"], out["dropped_parts"], out["notes"] = (
            list(self.ignored),
            list(self.dropped_parts),
            list(self.notes),
        )
        return out

    def lines(self) -> list[str]:
        """One line per repair, for the build's output (nothing for a clean closed mesh)."""
        said = [f"ignored: {', '.join(self.ignored)}"] if self.ignored else []
        counts = (
            (self.merged_vertices, "duplicated vertices merged"),
            (self.unreferenced_vertices, "unreferenced vertices removed"),
            (self.degenerate_faces, "zero-area faces removed"),
            (self.duplicate_faces, "duplicated faces removed"),
            (self.rewound_faces, "faces wound against their neighbours re-wound"),
            (
                self.mended_faces,
                "faces on non-manifold edges the decimation left removed and their gaps capped",
            ),
            (self.self_intersections, "pairs of faces crossing each other found"),
        )
        said += [f"{n:,} {what}" for n, what in counts if n]
        if self.dropped_parts:
            more = f" and {len(self.dropped_parts) - 5} more" if len(self.dropped_parts) > 5 else ""
            listed = ", ".join(f"{n:,}" for n in self.dropped_parts[:5])
            said.append(f"kept the largest part as the skin; dropped parts of {listed} faces{more}")
        if self.decimated_from_faces:
            said.append(f"decimated from {self.decimated_from_faces:,} faces")
        if self.inside_out:
            said.append("the surface was inside out (normals pointing in): turned")
        if self.closed_by != ClosureMethod.ALREADY_CLOSED:
            said.append(
                f"closed by: {self.closed_by}" + (f" ({'; '.join(self.notes)})" if self.notes else "")
            )
        return said


def ignored_attributes(loaded: trimesh.Trimesh) -> tuple[str, ...]:
    """What a loaded file carried besides geometry: a head needs only positions and triangles."""
    kind = loaded.visual.kind if loaded.visual is not None else None
    return {
        "texture": ("texture coordinates and materials",),
        "vertex": ("vertex colours",),
        "face": ("face colours",),
    }.get(kind, ())


def clean_mesh(vertices: np.ndarray, faces: np.ndarray) -> tuple[trimesh.Trimesh, dict[str, int]]:
    """The mesh with duplicated and unreferenced vertices, zero-area and duplicated faces removed, and
    how many of each went."""
    mesh = trimesh.Trimesh(vertices, faces, process=False)
    used = np.zeros(len(mesh.vertices), bool)
    used[mesh.faces.ravel()] = True
    unreferenced = int(np.sum(~used))
    mesh.remove_unreferenced_vertices()
    before = len(mesh.vertices)
    mesh.merge_vertices()
    merged = before - len(mesh.vertices)
    # after merging: a face whose corners were duplicates of one vertex is degenerate now
    nondegenerate = mesh.nondegenerate_faces()
    degenerate = int(np.sum(~nondegenerate))
    mesh.update_faces(nondegenerate)
    unique = mesh.unique_faces()
    duplicate = len(mesh.faces) - int(np.sum(unique))
    mesh.update_faces(unique)
    mesh.remove_unreferenced_vertices()
    counts = {
        "merged_vertices": merged,
        "unreferenced_vertices": unreferenced,
        "degenerate_faces": degenerate,
        "duplicate_faces": duplicate,
    }
    return mesh, counts


def mend_non_manifold(mesh: trimesh.Trimesh, rounds: int = 3) -> tuple[trimesh.Trimesh, int]:
    """A closed surface again from one whose few edges more than two faces share (a decimation's
    collapses over flat caps leave some): those faces go, the largest part is kept and its gaps are
    capped, for up to ``rounds`` rounds (a gap's cap can meet the next gap). Returns it and how many
    faces went; ValueError where the gaps do not close into loops."""
    from mjxbite.head.holes import cap_holes

    removed = 0
    for _round in range(rounds):
        edges = np.sort(mesh.edges, axis=1)
        _, inverse, counts = np.unique(edges, axis=0, return_inverse=True, return_counts=True)
        bad = np.zeros(len(mesh.faces), bool)
        bad[mesh.edges_face[counts[inverse.ravel()] > 2]] = True
        kept = trimesh.Trimesh(mesh.vertices, mesh.faces[~bad], process=True)
        kept = max(kept.split(only_watertight=False), key=lambda part: part.area)
        mesh, removed = cap_holes(kept)[0], removed + int(bad.sum())
        if mesh.is_watertight:
            break
    return mesh, removed


def rewind_consistently(mesh: trimesh.Trimesh) -> int:
    """Re-wind faces against their neighbours in place (each connected part keeps the winding most of
    its faces have); how many were turned.

    A breadth-first walk over the faces that share a manifold edge: a face whose shared edge runs the
    same way as in its parent is wound against it. (trimesh's fix_winding does the same face by face in
    Python, ~10 s on 100k faces.)
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import breadth_first_order, connected_components

    faces = np.asarray(mesh.faces)
    n = len(faces)
    pairs = mesh.face_adjacency
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n)).tocsr()
    nparts, label = connected_components(graph, directed=False)
    flip = np.zeros(n, bool)
    for part in range(nparts):
        members = np.flatnonzero(label == part)
        order, parent = breadth_first_order(graph, members[0], directed=False)
        child = order[1:]
        against = _same_direction(faces[parent[child]], faces[child])
        for c, p, a in zip(child.tolist(), parent[child].tolist(), against.tolist(), strict=True):
            flip[c] = flip[p] ^ a
        if 2 * int(flip[members].sum()) > len(members):
            flip[members] = ~flip[members]
    if flip.any():
        turned = faces.copy()
        turned[flip] = turned[flip][:, ::-1]
        mesh.faces = turned
    return int(flip.sum())


def _same_direction(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """For faces a and b (n, 3) sharing an edge: whether both run along it the same way."""
    same = np.zeros(len(a), bool)
    for k in range(3):
        for m in range(3):
            same |= (a[:, k] == b[:, m]) & (a[:, (k + 1) % 3] == b[:, (m + 1) % 3])
    return same


def self_intersections(mesh: trimesh.Trimesh) -> int:
    """How many pairs of faces that share no vertex cross each other (coplanar overlaps not counted)."""
    tri = mesh.triangles
    pairs = _candidate_pairs(tri)
    f = mesh.faces
    shared = (f[pairs[:, 0], :, None] == f[pairs[:, 1], None, :]).any(axis=(1, 2))
    pairs = pairs[~shared]
    a, b = tri[pairs[:, 0]], tri[pairs[:, 1]]
    crossing = np.zeros(len(pairs), bool)
    for first, second in ((a, b), (b, a)):
        for k in range(3):
            crossing |= _segment_hits_triangle(first[:, k], first[:, (k + 1) % 3], second)
    # two faces can share several cells: count each crossing pair once
    return len(np.unique(pairs[crossing, 0] * len(tri) + pairs[crossing, 1]))


#: A face whose box spans more cells than this (a cap's long thin triangles) is paired by distance.
_MAX_CELLS_PER_FACE = 512


def _candidate_pairs(tri: np.ndarray) -> np.ndarray:
    """Pairs of faces (i < j) whose bounding boxes overlap, a pair listed once or more.

    Most faces go into a uniform grid of cells the size of the median face and pair with the faces in
    their cells; the few large ones (a cap's long thin triangles would fill thousands of cells) pair
    with every face whose centre is within their reach."""
    from scipy.spatial import cKDTree

    lo, hi = tri.min(axis=1), tri.max(axis=1)
    cell = float(np.median(np.max(hi - lo, axis=1))) + 1e-12
    c0 = np.floor((lo - lo.min(axis=0)) / cell).astype(np.int64)
    c1 = np.floor((hi - lo.min(axis=0)) / cell).astype(np.int64)
    span = c1 - c0 + 1
    count = span.prod(axis=1)
    large = count > _MAX_CELLS_PER_FACE
    count[large] = 0
    face = np.repeat(np.arange(len(tri)), count)
    k = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    sx, sy = span[face, 0], span[face, 1]
    ijk = c0[face] + np.stack([k % sx, (k // sx) % sy, k // (sx * sy)], axis=1)
    dims = c1.max(axis=0) + 1
    key = (ijk[:, 0] * dims[1] + ijk[:, 1]) * dims[2] + ijk[:, 2]
    order = np.argsort(key, kind="stable")
    key, face = key[order], face[order]
    # every entry pairs with the entries after it in its cell
    starts = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    ends = np.r_[starts[1:], len(key)]
    after = np.repeat(ends, ends - starts) - np.arange(len(key)) - 1
    first = np.repeat(np.arange(len(key)), after)
    second = first + 1 + np.arange(after.sum()) - np.repeat(np.cumsum(after) - after, after)
    found = [np.stack([face[first], face[second]], axis=1)]
    if large.any():
        centre = tri.mean(axis=1)
        reach = np.linalg.norm(tri - centre[:, None], axis=2).max(axis=1)
        tree = cKDTree(centre)
        big = np.flatnonzero(large)
        small_reach = float(reach[~large].max()) if (~large).any() else 0.0
        # the small faces near each large one, then the large ones among themselves
        for reach_others, tree_others, ids in (
            (small_reach, tree, None),
            (float(reach[big].max()), cKDTree(centre[big]), big),
        ):
            near = tree_others.query_ball_point(centre[big], reach[big] + reach_others)
            lengths = [len(n) for n in near]
            others = np.concatenate([np.asarray(n, np.int64) for n in near])
            found.append(np.stack([np.repeat(big, lengths), others if ids is None else ids[others]], axis=1))
    pairs = np.concatenate(found)
    pairs = np.stack([pairs.min(axis=1), pairs.max(axis=1)], axis=1)
    pairs = pairs[pairs[:, 0] != pairs[:, 1]]
    overlap = np.all((lo[pairs[:, 0]] <= hi[pairs[:, 1]]) & (lo[pairs[:, 1]] <= hi[pairs[:, 0]]), axis=1)
    return pairs[overlap]


def _segment_hits_triangle(p: np.ndarray, q: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """Whether each segment p -> q (n, 3) passes through the inside of its triangle (n, 3, 3)."""
    # Moller-Trumbore with the segment's parameter in (0, 1); segments parallel to the plane miss
    d = q - p
    e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    h = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, h)
    scale = np.linalg.norm(d, axis=1) * np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1)
    ok = np.abs(det) > 1e-9 * np.maximum(scale, 1e-300)
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = p - tri[:, 0]
    u = inv * np.einsum("ij,ij->i", s, h)
    qv = np.cross(s, e1)
    v = inv * np.einsum("ij,ij->i", d, qv)
    t = inv * np.einsum("ij,ij->i", e2, qv)
    eps = 1e-9
    return ok & (u > eps) & (v > eps) & (u + v < 1 - eps) & (t > eps) & (t < 1 - eps)


#: Grid step of the remesh: fine against the ~25 mm edges of a 342-vertex head, coarse enough that the
#: surface stays ~10^5 faces.
REMESH_STEP_M = 0.002
#: Faces fTetWild is given: enough for a head's shape at the remesh's resolution (the tet build decimates
#: to a few hundred vertices later); fTetWild's time grows with them (28k faces: 8 s on 2 cores, 6k: 5 s).
REMESH_INPUT_FACES = 20_000
#: fTetWild's envelope, relative to the bounding-box diagonal: 0.8 mm on a head, 30% faster than its
#: 1e-3 default and well inside the grid step.
REMESH_EPSILON = 2e-3


def remesh_closed(mesh: trimesh.Trimesh, step_m: float = REMESH_STEP_M) -> trimesh.Trimesh:
    """A watertight, manifold, outward surface of what ``mesh`` encloses by its winding number.

    fTetWild (envelope :data:`REMESH_EPSILON` of the diagonal) fills what the (open,
    non-manifold, self-intersecting) input winds around; its tetrahedra's boundary is voxelised on a
    ``step_m`` grid by ray parity and turned back into a surface by marching cubes; the largest part
    is kept. ValueError where fTetWild finds no inside; TimeoutError or RuntimeError where it stalls
    or fails (:func:`mjxbite.head.tetwild.tetwild`).
    """
    import fast_simplification
    from scipy.ndimage import gaussian_filter
    from skimage.measure import marching_cubes

    verts, faces = np.asarray(mesh.vertices, np.float64), np.asarray(mesh.faces)
    if len(faces) > REMESH_INPUT_FACES:
        verts, faces = fast_simplification.simplify(
            verts, faces, target_reduction=1.0 - REMESH_INPUT_FACES / len(faces)
        )
    tv, tt = tetwild(
        verts,
        faces,
        edge_length_abs=4.0 * step_m,
        epsilon=REMESH_EPSILON,
        optimize=False,
        num_threads=1,
    )
    if len(tt) == 0:
        raise ValueError("fTetWild's winding number found no inside")
    # each tetrahedron's faces; those two tetrahedra share cancel, the rest is the closed boundary
    tet_faces = tt[:, [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]]].reshape(-1, 3)
    _, inverse, counts = np.unique(
        np.sort(tet_faces, axis=1), axis=0, return_inverse=True, return_counts=True
    )
    boundary = tv[tet_faces[counts[inverse.ravel()] == 1]]
    # an irrational fraction of a step off the bounds keeps grid rays off the boundary's edges
    lo = tv.min(axis=0) - 3.37 * step_m
    shape = np.ceil((tv.max(axis=0) + 3.0 * step_m - lo) / step_m).astype(int)
    inside = _parity_voxels(boundary, lo, step_m, shape)
    level = gaussian_filter(inside.astype(np.float32), sigma=0.6)
    v, f, _, _ = marching_cubes(level, 0.5, spacing=(step_m,) * 3)
    closed = trimesh.Trimesh(v + lo, f, process=True)
    closed = max(closed.split(only_watertight=False), key=lambda part: part.area)
    if closed.volume < 0:
        closed.invert()
    return closed


def _parity_voxels(triangles: np.ndarray, lo: np.ndarray, step: float, shape: np.ndarray) -> np.ndarray:
    """Grid points (shape, at lo + step * index) inside a closed triangle soup, by the parity of its
    crossings along +x."""
    yz = triangles[:, :, 1:]
    j0 = np.ceil((yz.min(axis=1) - lo[1:]) / step).astype(int)
    j1 = np.floor((yz.max(axis=1) - lo[1:]) / step).astype(int)
    ny, nz = np.maximum(j1[:, 0] - j0[:, 0] + 1, 0), np.maximum(j1[:, 1] - j0[:, 1] + 1, 0)
    count = ny * nz
    tri = np.repeat(np.arange(len(triangles)), count)
    k = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    jy = j0[tri, 0] + k % ny[tri]
    jz = j0[tri, 1] + k // ny[tri]
    point = lo[1:] + step * np.stack([jy, jz], axis=1)
    a, b, c = (triangles[tri, i] for i in range(3))

    def cross(o: np.ndarray, u: np.ndarray, w: np.ndarray) -> np.ndarray:
        return (u[:, 1] - o[:, 1]) * (w[:, 2] - o[:, 2]) - (u[:, 2] - o[:, 2]) * (w[:, 1] - o[:, 1])

    p3 = np.concatenate([np.zeros((len(point), 1)), point], axis=1)
    d1, d2, d3 = cross(a, b, p3), cross(b, c, p3), cross(c, a, p3)
    hit = ((d1 > 0) & (d2 > 0) & (d3 > 0)) | ((d1 < 0) & (d2 < 0) & (d3 < 0))
    area = cross(a, b, c)
    w = np.stack([d2, d3, d1], axis=1)[hit] / area[hit, None]
    x = np.einsum("ij,ij->i", w, np.stack([a[hit, 0], b[hit, 0], c[hit, 0]], axis=1))
    ix = np.clip(np.ceil((x - lo[0]) / step).astype(int), 0, shape[0])
    toggles = np.zeros((shape[0] + 1, shape[1], shape[2]), np.int32)
    np.add.at(toggles, (ix, jy[hit], jz[hit]), 1)
    return (np.cumsum(toggles, axis=0)[: shape[0]] % 2).astype(bool)
