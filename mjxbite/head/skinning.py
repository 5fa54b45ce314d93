"""Skinning (paper Sec. II-A, eq. 1): bind the soft head to the rigid skull with viscoelastic tendons.

Skull and flex are first compiled with contacts on; every skull-flex contact point c_i is mapped to its
nearest flex vertex not yet used, M(c_i) = argmin_{v in V \\ V_closest} ||c_i - v|| (an injective map,
contacts taken in a deterministic order: nearest to a vertex first, :func:`proximity_order`); a site
pair is put at each chosen vertex (one on the skull or mandible body that made the contact, one on the
vertex body) and joined by a spatial tendon; then
skull-flex contact is disabled so that all skin-skull force goes through the tendons.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from mjxbite.errors import Error

if TYPE_CHECKING:
    import mujoco

    from mjxbite.head.tetra import TetMesh

# MuJoCo is imported inside the functions that need it: mjxbite.config reads TendonMaterial's defaults
# and TENDON_NORMALISATIONS without MuJoCo installed.

__all__ = [
    "FOOTPRINT_EDGE_M",
    "REFERENCE_NECK_TIES",
    "SkinningError",
    "TendonMaterial",
    "add_tendons",
    "bone_surface",
    "detect_skull_contacts",
    "footprint_shares",
    "footprint_ties",
    "injective_nearest",
    "proximity_order",
    "release_crushing_ties",
    "set_tendon_material",
    "tendon_bones",
]


class SkinningError(Error, ValueError):
    """The skinning map cannot be built (e.g. more contacts than vertices)."""


@dataclass(frozen=True)
class TendonMaterial:
    """Viscoelastic fascia between skin and bone (paper: empirically tuned).

    Defaults hold the 5 kg head against gravity with a few mm of stretch over ~150 tendons while keeping
    the vertex-tendon oscillator (omega*dt ~ 0.2 at 1 ms) well inside the explicit stability limit.
    """

    stiffness_n_per_m: float = 500.0
    damping_ns_per_m: float = 2.0
    max_stretch_m: float = 0.02  # tendon length limit: beyond it a hard constraint takes over
    #: "per_bone_total": stiffness and damping are per tendon at the shipped head's density
    #: (REFERENCE_TENDONS), and each bone's total is kept, so a finer mesh's more tendons are each
    #: weaker; "per_tendon": every tendon gets them as they are (the total grows with the mesh).
    normalisation: str = "per_bone_total"

    def __post_init__(self) -> None:
        if self.normalisation not in TENDON_NORMALISATIONS:
            raise ValueError(
                f"tendon normalisation {self.normalisation!r}: choose one of {list(TENDON_NORMALISATIONS)}"
            )


#: How a tendon's stiffness follows the mesh (TendonMaterial.normalisation).
TENDON_NORMALISATIONS = ("per_bone_total", "per_tendon")
#: Tendons per bone of the shipped default head (366 vertices): the density at which TendonMaterial's
#: per-tendon numbers hold. Skinning gives a mesh more tendons the finer it is (179 / 297 / 630 at
#: 366 / 683 / 1235 vertices), which stiffened the whole attachment by 12-22% per refinement
#: (docs/convergence.md); per bone, the total stays the shipped head's.
REFERENCE_TENDONS = {"skull": 136, "mandible": 43}
#: Of the shipped head's skull tendons, those at the neck cut (the spine, which the skull primitives do
#: not reach): with the footprint rule the neck keeps this share of the skull's total, the bone area the rest.
REFERENCE_NECK_TIES = 46
#: The footprint rule cuts the bone surfaces into triangles no longer than this on a side: much finer
#: than the tissue's elements (5-20 mm), so the tied area is the bone's to within a few per cent.
FOOTPRINT_EDGE_M = 0.002


def tendon_bones(spec: mujoco.MjSpec) -> dict[str, str]:
    """Each skin tendon of ``spec`` (``skin_<k>``, anchored at ``anchor_<k>``) by name: its bone's body."""
    return {
        t.name: spec.site("anchor_" + t.name.removeprefix("skin_")).parent.name
        for t in spec.tendons
        if t.name.startswith("skin_")
    }


def set_tendon_material(spec: mujoco.MjSpec, material: TendonMaterial) -> dict[str, float]:
    """Set every skin tendon of ``spec`` (``skin_<k>``, anchored at ``anchor_<k>``); returns the mean
    factor each bone's tendons got (1 for ``per_tendon``, and for a bone the reference does not know).

    ``per_bone_total`` gives each tendon its share of its bone's total: the share its MJCF ``user`` value
    holds (a footprint head's area share), or an equal share where tendons have none (contacts heads).
    """
    bone_of = tendon_bones(spec)
    tendons = [spec.tendon(name) for name in bone_of]
    counts: dict[str, int] = {}
    for bone in bone_of.values():
        counts[bone] = counts.get(bone, 0) + 1
    for t in tendons:
        bone = bone_of[t.name]
        n = counts[bone]
        share = t.userdata[0] if len(t.userdata) else 1.0 / n
        f = REFERENCE_TENDONS.get(bone, n) * share if material.normalisation == "per_bone_total" else 1.0
        t.stiffness = [material.stiffness_n_per_m * f, 0.0, 0.0]
        t.damping = [material.damping_ns_per_m * f, 0.0, 0.0]
        t.range = [0.0, material.max_stretch_m]
    if material.normalisation != "per_bone_total":
        return dict.fromkeys(counts, 1.0)
    return {bone: REFERENCE_TENDONS.get(bone, n) / n for bone, n in counts.items()}


def injective_nearest(contacts: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """Eq. 1: for each contact in order, the index of the nearest vertex not chosen before.

    Ties go to the lowest vertex index, so the map is deterministic for a given contact order.
    """
    contacts = np.asarray(contacts, float).reshape(-1, 3)
    vertices = np.asarray(vertices, float).reshape(-1, 3)
    if len(contacts) > len(vertices):
        raise SkinningError(
            f"{len(contacts)} skull contacts but only {len(vertices)} flex vertices: an injective map "
            "is impossible; use a finer mesh (more --vertices) or a smaller skull"
        )
    dist = np.linalg.norm(contacts[:, None, :] - vertices[None, :, :], axis=-1)
    chosen = np.empty(len(contacts), dtype=np.int64)
    free = np.ones(len(vertices), dtype=bool)
    for i in range(len(contacts)):
        row = np.where(free, dist[i], np.inf)
        chosen[i] = int(np.argmin(row))  # argmin returns the first minimum: lowest index on ties
        free[chosen[i]] = False
    return chosen


def proximity_order(contacts: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """Contact indices, the contact nearest to a vertex first (stable: ties keep the given order).

    Eq. 1 is greedy, so the order decides who gets a contested vertex, and the paper leaves it open.
    Taken bone by bone, the upper skull's contacts came first and, once the vertices next to them were
    used, took lower-lip vertices that the mandible's contacts were nearer to: that head's lips could
    not part (an ICT build: 0.2 mm of lip opening, against 25.6 mm in this order).
    """
    contacts = np.asarray(contacts, float).reshape(-1, 3)
    vertices = np.asarray(vertices, float).reshape(-1, 3)
    if len(contacts) == 0:
        return np.zeros(0, dtype=np.int64)
    nearest = np.linalg.norm(contacts[:, None, :] - vertices[None, :, :], axis=-1).min(axis=1)
    return np.argsort(nearest, kind="stable")


def detect_skull_contacts(
    model: mujoco.MjModel, skull_bodies: set[int], *, one_per_element: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Skull-flex contacts at the rest pose: (positions (n, 3), body id of the skull part (n,)).

    Sorted by (body, geom, position) so the order, and therefore the map, does not depend on the
    collision pipeline's internal ordering. MuJoCo reports one contact per (geom, flex element) pair;
    with ``one_per_element`` only the deepest contact of each (body, element) pair is kept, so a bone cut
    into convex pieces (a user skull mesh) gives the contacts of one bone, as the paper's single mesh
    geom per body does, instead of one per piece that an element overlaps.
    """
    import mujoco

    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rows = []
    for i in range(data.ncon):
        con = data.contact[i]
        geom = con.geom[0] if con.geom[0] >= 0 else con.geom[1]
        if geom < 0 or con.flex[0] < 0 and con.flex[1] < 0:
            continue
        body = int(model.geom_bodyid[geom])
        if body in skull_bodies:
            elem = int(max(con.elem[0], con.elem[1]))
            rows.append((body, int(geom), *np.round(con.pos, 9), float(con.dist), elem))
    if not rows:
        return np.zeros((0, 3)), np.zeros(0, dtype=np.int64)
    rows.sort()
    if one_per_element:
        deepest: dict[tuple[int, int], tuple] = {}
        for row in rows:
            key = (row[0], row[6])
            if key not in deepest or row[5] < deepest[key][5]:  # ties: the first in sorted order
                deepest[key] = row
        rows = sorted(deepest.values())
    arr = np.array([row[:5] for row in rows], dtype=float)
    return arr[:, 2:5], arr[:, 0].astype(np.int64)


def _geom_mesh(model: mujoco.MjModel, data: mujoco.MjData, geom: int):
    """Geom ``geom``'s collision surface as a closed, convex trimesh in the world frame (rest pose)."""
    import mujoco
    import trimesh

    kind, size = model.geom_type[geom], model.geom_size[geom]
    if kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
        mesh = trimesh.creation.capsule(height=2.0 * size[1], radius=size[0], count=[24, 24])
    elif kind == mujoco.mjtGeom.mjGEOM_BOX:
        mesh = trimesh.creation.box(extents=2.0 * size[:3])
    elif kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        mesh = trimesh.creation.icosphere(subdivisions=3, radius=size[0])
    elif kind == mujoco.mjtGeom.mjGEOM_MESH:  # MuJoCo collides a mesh's convex hull
        mesh_id = model.geom_dataid[geom]
        start, count = model.mesh_vertadr[mesh_id], model.mesh_vertnum[mesh_id]
        mesh = trimesh.convex.convex_hull(model.mesh_vert[start : start + count])
    else:
        raise SkinningError(
            f"skull geom {model.geom(geom).name!r} is a {mujoco.mjtGeom(kind).name}: the footprint rule "
            "ties capsules, boxes, spheres and meshes; use one of those, or --skinning contacts"
        )
    pose = np.eye(4)
    pose[:3, :3] = data.geom_xmat[geom].reshape(3, 3)
    pose[:3, 3] = data.geom_xpos[geom]
    return mesh.apply_transform(pose)


def _inside_convex(mesh, points: np.ndarray) -> np.ndarray:
    """Whether each of ``points`` lies strictly inside the convex ``mesh`` (behind all its face planes)."""
    normals = mesh.face_normals
    offsets = np.einsum("ij,ij->i", normals, mesh.triangles[:, 0])
    return np.all(points @ normals.T < offsets - 1e-9, axis=1)


def bone_surface(
    model: mujoco.MjModel, geoms: list[int], max_edge_m: float = FOOTPRINT_EDGE_M
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The surface of the bones that ``geoms`` make up at the rest pose, cut into triangles no longer
    than ``max_edge_m``: (centres (n, 3), areas (n,), body id of each (n,)).

    A bone is the union of its body's geoms: a triangle inside another geom of the same body is inside
    the bone, not on its surface, and is left out (capsules that overlap where they join would count it
    twice).
    """
    import mujoco
    import trimesh

    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    centres, areas, owners = [], [], []
    for body in sorted({int(model.geom_bodyid[g]) for g in geoms}):
        meshes = [_geom_mesh(model, data, g) for g in sorted(geoms) if model.geom_bodyid[g] == body]
        for k, mesh in enumerate(meshes):
            vertices, faces = trimesh.remesh.subdivide_to_size(mesh.vertices, mesh.faces, max_edge=max_edge_m)
            tri = trimesh.Trimesh(vertices, faces, process=False)
            centre, area = tri.triangles_center, tri.area_faces
            outside = np.ones(len(centre), dtype=bool)
            for j, other in enumerate(meshes):
                if j != k:
                    outside &= ~_inside_convex(other, centre)
            centres.append(centre[outside])
            areas.append(area[outside])
            owners.append(np.full(int(outside.sum()), body, dtype=np.int64))
    if not centres:
        return np.zeros((0, 3)), np.zeros(0), np.zeros(0, dtype=np.int64)
    return np.concatenate(centres), np.concatenate(areas), np.concatenate(owners)


def footprint_ties(
    centres: np.ndarray, areas: np.ndarray, bodies: np.ndarray, tets: TetMesh
) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """The footprint rule's ties: (vertex ids (k,), bone body ids (k,), area each holds (k,), how many
    triangles lie in the tissue), one tie per (vertex, bone) pair, sorted by (bone, vertex).

    Each bone-surface triangle (``bone_surface``) whose centre lies in an element of ``tets`` is held by
    that element's four corners, its area shared by its barycentric weights: the row-sum lumping of a
    spring embedded at that point, which a finite element's corners carry in those proportions. A tie
    so never reaches across the mouth (the nearest vertex of all can lie on the far side of a closed
    lip) or beyond its element, and the tied area converges to the bone's as the mesh is refined;
    triangles outside the tissue (facing the cavity, or outside the head) tie nothing.
    """
    centres = np.asarray(centres, float).reshape(-1, 3)
    element, bary = tets.locate(centres)
    tied = element >= 0
    weight = np.clip(bary[tied], 0.0, None)
    weight = weight / weight.sum(axis=1, keepdims=True)
    vertex = tets.tets[element[tied]].ravel()  # (4n,): each triangle's four corners
    bone = np.repeat(np.asarray(bodies)[tied], 4)
    area = (np.asarray(areas, float)[tied, None] * weight).ravel()
    carries = area > 0.0  # a corner of zero weight (the triangle on the opposite face) ties nothing
    pairs, index = np.unique(np.stack([bone[carries], vertex[carries]], axis=1), axis=0, return_inverse=True)
    held = np.bincount(index.ravel(), weights=area[carries], minlength=len(pairs))
    return pairs[:, 1].astype(np.int64), pairs[:, 0].astype(np.int64), held, int(tied.sum())


def footprint_shares(bodies: np.ndarray, areas: np.ndarray, neck: np.ndarray, skull_body: int) -> np.ndarray:
    """Each tie's share of its bone's total stiffness: the area it holds over its bone's tied area; the
    neck ties (``neck``, which hold no bone area) share ``REFERENCE_NECK_TIES`` of the skull's
    ``REFERENCE_TENDONS`` equally, the skull's area ties the rest."""
    bodies, areas, neck = np.asarray(bodies), np.asarray(areas, float), np.asarray(neck, bool)
    shares = np.zeros(len(bodies))
    neck_share = REFERENCE_NECK_TIES / REFERENCE_TENDONS["skull"] if neck.any() else 0.0
    shares[neck] = neck_share / max(int(neck.sum()), 1)
    for body in np.unique(bodies):
        mine = (bodies == body) & ~neck
        rest = 1.0 - neck_share if body == skull_body else 1.0
        if mine.any():
            shares[mine] = rest * areas[mine] / areas[mine].sum()
    return shares


def add_tendons(
    spec: mujoco.MjSpec,
    model: mujoco.MjModel,
    flex_name: str,
    vertices: np.ndarray,
    vertex_ids: np.ndarray,
    anchor_bodies: np.ndarray,
    material: TendonMaterial,
    shares: np.ndarray | None = None,
) -> None:
    """Put a site pair at each chosen vertex and join it with a spatial tendon ``skin_<k>``.

    The anchor site is expressed in its skull body's frame at the rest pose, so at rest every tendon
    has zero length: it carries no force until the skin moves relative to the bone. ``shares``: each
    tendon's share of its bone's stiffness, kept as its MJCF ``user`` value (None: equal shares).
    """
    import mujoco

    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    for k, (vid, body) in enumerate(zip(vertex_ids, anchor_bodies, strict=True)):
        rot = data.xmat[body].reshape(3, 3)
        local = rot.T @ (vertices[vid] - data.xpos[body])
        spec.body(model.body(body).name).add_site(name=f"anchor_{k}", pos=local, size=[0.0015, 0, 0], group=4)
        spec.body(f"{flex_name}_{vid}").add_site(name=f"skin_{k}", size=[0.0015, 0, 0], group=4)
        tendon = spec.add_tendon(
            name=f"skin_{k}",
            stiffness=material.stiffness_n_per_m,
            damping=material.damping_ns_per_m,
            springlength=[0.0, 0.0],
            range=[0.0, material.max_stretch_m],
            limited=mujoco.mjtLimited.mjLIMITED_TRUE,
            width=0.0008,
            group=4,
        )
        tendon.rgba = [0.2, 0.5, 1.0, 1.0]
        if shares is not None:
            tendon.userdata = [float(shares[k])]
        tendon.wrap_site(f"anchor_{k}")
        tendon.wrap_site(f"skin_{k}")
    set_tendon_material(spec, material)


def release_crushing_ties(
    rest: np.ndarray,
    closed: np.ndarray,
    bones: np.ndarray,
    max_compression: float,
    in_tissue: Callable[[np.ndarray], np.ndarray] | None = None,
) -> np.ndarray:
    """Which ties to keep (a boolean mask) so that no two vertices tied to different bones are driven
    closer than ``1 - max_compression`` of their rest distance when the jaw closes.

    ``rest`` / ``closed``: where the tied vertices' anchors are at the rest jaw and the closed jaw (n, 3);
    ``bones``: the body each is tied to. Where skull and mandible ties lie a few millimetres apart (the
    mouth corners of a scan modelled open), closing the jaw drives them together by up to the jaw's
    travel, which crushes the elements between them through themselves; MuJoCo's flex elasticity,
    built from edge lengths, can hold such an element inside out. Greedy and deterministic: the tie in
    most such pairs goes first, of equals the one taken last (the farthest from its contact in the
    nearest-first order); a freed vertex moves with the tissue around it. ``in_tissue`` (points (m, 3)
    -> bool (m,)): a pair counts only where the midpoint between its rest positions is in the tissue;
    across an open mouth the lips close on air, and their ties must stay (without it every pair counts).
    """
    if not 0.0 < max_compression < 1.0:
        raise SkinningError(f"max_compression {max_compression:g} must lie in (0, 1)")
    rest, closed, bones = np.asarray(rest, float), np.asarray(closed, float), np.asarray(bones)
    at_rest = np.linalg.norm(rest[:, None, :] - rest[None, :, :], axis=-1)
    shut = np.linalg.norm(closed[:, None, :] - closed[None, :, :], axis=-1)
    conflict = (bones[:, None] != bones[None, :]) & (shut < (1.0 - max_compression) * at_rest)
    if in_tissue is not None:
        i, j = np.nonzero(np.triu(conflict))
        across_air = ~np.asarray(in_tissue(0.5 * (rest[i] + rest[j])), bool)
        conflict[i[across_air], j[across_air]] = conflict[j[across_air], i[across_air]] = False
    keep = np.ones(len(rest), dtype=bool)
    count = conflict.sum(axis=1)
    while count.max(initial=0) > 0:
        worst = len(count) - 1 - int(np.argmax(count[::-1]))
        keep[worst] = False
        count -= conflict[:, worst]
        count[worst] = 0
        conflict[worst, :] = conflict[:, worst] = False
    return keep
