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

# MuJoCo is imported inside the functions that need it: mjxbite.config reads TendonMaterial's defaults
# and TENDON_NORMALISATIONS without MuJoCo installed.

__all__ = [
    "SkinningError",
    "TendonMaterial",
    "add_tendons",
    "detect_skull_contacts",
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


def tendon_bones(spec: mujoco.MjSpec) -> dict[str, str]:
    """Each skin tendon of ``spec`` (``skin_<k>``, anchored at ``anchor_<k>``) by name: its bone's body."""
    return {
        t.name: spec.site("anchor_" + t.name.removeprefix("skin_")).parent.name
        for t in spec.tendons
        if t.name.startswith("skin_")
    }


def set_tendon_material(spec: mujoco.MjSpec, material: TendonMaterial) -> dict[str, float]:
    """Set every skin tendon of ``spec`` (``skin_<k>``, anchored at ``anchor_<k>``); returns the factor
    each bone's tendons got (1 for ``per_tendon``, and for a bone the reference does not know)."""
    bone_of = tendon_bones(spec)
    tendons = [spec.tendon(name) for name in bone_of]
    counts: dict[str, int] = {}
    for bone in bone_of.values():
        counts[bone] = counts.get(bone, 0) + 1
    factor = {
        bone: REFERENCE_TENDONS.get(bone, n) / n if material.normalisation == "per_bone_total" else 1.0
        for bone, n in counts.items()
    }
    for t in tendons:
        f = factor[bone_of[t.name]]
        t.stiffness = [material.stiffness_n_per_m * f, 0.0, 0.0]
        t.damping = [material.damping_ns_per_m * f, 0.0, 0.0]
        t.range = [0.0, material.max_stretch_m]
    return factor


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


def add_tendons(
    spec: mujoco.MjSpec,
    model: mujoco.MjModel,
    flex_name: str,
    vertices: np.ndarray,
    vertex_ids: np.ndarray,
    anchor_bodies: np.ndarray,
    material: TendonMaterial,
) -> None:
    """Put a site pair at each chosen vertex and join it with a spatial tendon ``skin_<k>``.

    The anchor site is expressed in its skull body's frame at the rest pose, so at rest every tendon
    has zero length: it carries no force until the skin moves relative to the bone.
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
