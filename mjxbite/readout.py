"""The readout stage: one world-step's spoon-head contacts -> one small per-step record (+ vertex loads).

Every engine hands this stage *every* spoon-head contact of a step (C MuJoCo's ``data.contact``, MJX's
contact arrays, MuJoCo Warp's contact pool on the device), so nothing is capped: the paper's f_t, the
summed forces, the lip force and the penetration check all see every contact. This module is the host
reference; MuJoCo Warp computes the same record on the device (``mjxbite.engines.warp_kernels``, held to
:func:`reduce_step` by a parity test) and MJX-JAX in JAX (same formulas); :func:`reduce_steps` is
:func:`reduce_step` over many steps at once, bit for bit (the cpu engine's rounds on an ``MjData``).

Each contact is classed by what the spoon touches (:class:`Tissue`): the soft head (a flex, or a rigid
tier's tissue proxy geoms) or bone (the skull and mandible geoms). Soft-tissue contact forces are also
given to the head's surface vertices by one rule (:func:`contact_vertex_weights`), identical on every
engine: among the surface triangles around the element (or vertex) the engine reports, take the one
nearest to the contact point; split the normal force over its three vertices by the barycentric
weights of the contact point projected onto it (negative weights clipped, then renormalised).
Summed per vertex this is the per-vertex load (N); over the vertex's rest area, the pressure (kPa).

A scene has at most one flex (the head), so element and vertex ids are the flex's own. Imports numpy
only: the scene builds the tables (:class:`SurfaceMap`, :class:`ReadoutSpec`) from a
compiled model.

A scene without a flex can also reduce its contacts in C: one MuJoCo contact sensor per head geom
(:class:`ContactSensors`) lists each of that geom's spoon contacts in ``sensordata``, which a batched C
rollout records like any sensor, and :func:`contact_sensor_records` reduces those slots to the same
record (a step whose contacts do not fit the slots is flagged, for the engine to read it whole).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

__all__ = [
    "CONTACT_SLOT_FIELDS",
    "CONTACT_SLOT_WIDTH",
    "LOADED_VERTEX_MIN_N",
    "NREDUCED",
    "REDUCED",
    "REDUCED_COLUMNS",
    "ReadoutSpec",
    "SensorLayout",
    "StepContacts",
    "SurfaceMap",
    "Tissue",
    "ContactSensors",
    "build_surface_map",
    "contact_sensor_records",
    "contact_tissue",
    "contact_vertex_weights",
    "reduce_step",
    "reduce_steps",
    "sensor_records",
]

#: The per-step record every engine reduces its contacts and sensors to.
REDUCED_COLUMNS: tuple[str, ...] = (
    "force_mean_n",  # f_t: mean normal force over every spoon-head contact (0 without contact)
    "force_sum_n",  # summed normal force over every spoon-head contact (soft + bone)
    "contact_count",  # every spoon-head contact
    "soft_force_n",  # summed normal force on soft tissue
    "soft_contact_count",
    "bone_force_n",  # summed normal force on bone (skull, mandible)
    "bone_contact_count",
    "max_contact_force_n",
    "net_force_x_n",
    "net_force_y_n",
    "net_force_z_n",
    "lip_force_n",  # summed normal force of the soft contacts in front of the lip-zone depth
    "lower_lip_force_n",  # the part of lip_force_n below the lip centre (z < 0): the lower lip
    "jaw_angle_rad",
    "tip_x_m",
    "tip_y_m",
    "tip_z_m",
    "kinetic_energy_j",
    "min_contact_dist_m",  # most negative distance (deepest penetration) of every contact, 0 if none
    "peak_vertex_load_n",  # largest per-vertex load of the step
    "peak_pressure_kpa",  # largest per-vertex load over its rest area
    "loaded_area_mm2",  # rest area of the vertices carrying at least LOADED_VERTEX_MIN_N
    "finite",  # 1 if every input of the step is finite
)
REDUCED = {name: i for i, name in enumerate(REDUCED_COLUMNS)}
NREDUCED = len(REDUCED_COLUMNS)

#: A vertex counts towards the loaded area from this load on (a contact's clipped barycentric weights
#: leave tiny shares on neighbours that carry nothing a person would feel).
LOADED_VERTEX_MIN_N = 0.01


class Tissue(enum.IntEnum):
    """What a contact's non-spoon side is."""

    NONE = 0  # not a spoon-head contact (e.g. the spoon itself, an arm link)
    SOFT = 1  # the soft head: a flex, or a rigid tier's tissue proxy
    BONE = 2  # rigid skull or mandible geoms


@dataclass(frozen=True)
class SensorLayout:
    """Where the non-contact readout sits in ``sensordata``."""

    net_adr: int
    jaw_adr: int
    tip_pos_adr: int
    kinetic_adr: int
    nsensordata: int


@dataclass(frozen=True)
class SurfaceMap:
    """The soft head's outer surface, for per-vertex loads (vertex ids are flex-local)."""

    triangles: np.ndarray  # (ntri, 3) int32: surface (shell) triangles
    surface_vertices: np.ndarray  # (nsurf,) int32: flex vertices on the surface, ascending
    vertex_slot: np.ndarray  # (nvert,) int32: index into surface_vertices, -1 for interior vertices
    vertex_area_m2: np.ndarray  # (nsurf,) rest area per surface vertex (a third of each triangle)
    rest_positions_m: np.ndarray  # (nsurf, 3) rest positions of the surface vertices
    elem_candidates: np.ndarray  # (nelem, K) int32: triangles to search for a contact on an element
    vert_candidates: np.ndarray  # (nvert, K) int32: the same for a contact on a vertex

    @property
    def nsurf(self) -> int:
        return int(self.surface_vertices.size)

    def arrays(self) -> dict[str, np.ndarray]:
        """The surface as a results file keeps it: rest ``vertices``, ``triangles`` indexing them, areas."""
        return {
            "vertices": self.rest_positions_m,
            "triangles": self.vertex_slot[self.triangles],
            "vertex_area_m2": self.vertex_area_m2,
        }


@dataclass(frozen=True)
class ReadoutSpec:
    """Everything the reduction needs to know about a scene, as plain arrays."""

    sensors: SensorLayout
    geom_tissue: np.ndarray  # (ngeom,) int8 Tissue of each geom as the spoon's partner
    spoon_geoms: np.ndarray  # (nspoon,) int32
    lip_zone_depth_m: float
    surface: SurfaceMap | None


#: What a contact sensor's slot holds, in MuJoCo's order: the matched count, the force in the contact
#: frame (normal first), the distance and the position.
CONTACT_SLOT_FIELDS: tuple[str, ...] = ("found", "force", "dist", "pos")
#: sensordata values of one slot: found 1, force 3, dist 1, pos 3.
CONTACT_SLOT_WIDTH = 8
_SLOT_FOUND, _SLOT_NORMAL, _SLOT_DIST, _SLOT_X, _SLOT_Z = 0, 1, 4, 5, 7


@dataclass(frozen=True)
class ContactSensors:
    """Contact sensors, one per head geom, each listing up to ``slots`` of the geom's spoon contacts.

    Only for a scene without a flex: a sensor names no flex element, so it cannot give vertex loads.
    """

    first_adr: int  # the first sensor's address in sensordata; the others follow it, ``dim`` apart
    tissue: np.ndarray  # (nsensor,) int8: the Tissue of each sensor's head geom
    slots: int

    @property
    def dim(self) -> int:
        """sensordata values of one sensor."""
        return self.slots * CONTACT_SLOT_WIDTH

    def blocks(self, sensordata: np.ndarray) -> np.ndarray:
        """The slots of ``sensordata`` (..., nsensordata) as a view (..., nsensor, slots, width)."""
        span = sensordata[..., self.first_adr : self.first_adr + len(self.tissue) * self.dim]
        return span.reshape(*span.shape[:-1], len(self.tissue), self.slots, CONTACT_SLOT_WIDTH)


@dataclass(frozen=True)
class StepContacts:
    """One world-step's contacts, as every engine can report them (n contacts, any order)."""

    normal_n: np.ndarray  # (n,) normal force
    dist_m: np.ndarray  # (n,)
    pos_m: np.ndarray  # (n, 3)
    geom: np.ndarray  # (n, 2) geom ids, -1 for a flex side
    flex: np.ndarray  # (n, 2) flex ids, -1 for a geom side
    elem: np.ndarray  # (n, 2) element ids, -1 where none
    vert: np.ndarray  # (n, 2) vertex ids, -1 where none


def _incident(triangles: np.ndarray, nvert: int) -> list[list[int]]:
    inc: list[list[int]] = [[] for _ in range(nvert)]
    for t, tri in enumerate(triangles):
        for v in tri:
            inc[int(v)].append(t)
    return inc


def _pad(rows: list[list[int]], width: int) -> np.ndarray:
    out = np.full((len(rows), width), -1, dtype=np.int32)
    for i, r in enumerate(rows):
        out[i, : len(r)] = r
    return out


def build_surface_map(
    triangles: np.ndarray, elements: np.ndarray, rest_positions_m: np.ndarray
) -> SurfaceMap:
    """Tables of :class:`SurfaceMap` from the shell triangles, the elements and the rest positions.

    An element (or vertex) with no surface vertex of its own searches the triangles around the surface
    vertex nearest to it at rest, so every contact finds a triangle.
    """
    triangles = np.asarray(triangles, dtype=np.int32).reshape(-1, 3)
    elements = np.asarray(elements, dtype=np.int32)
    rest = np.asarray(rest_positions_m, dtype=np.float64)
    nvert = len(rest)
    surface = np.unique(triangles)
    slot = np.full(nvert, -1, dtype=np.int32)
    slot[surface] = np.arange(surface.size, dtype=np.int32)
    a, b, c = (rest[triangles[:, k]] for k in range(3))
    tri_area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    area = np.zeros(surface.size)
    for k in range(3):
        np.add.at(area, slot[triangles[:, k]], tri_area / 3.0)
    incident = _incident(triangles, nvert)
    surf_pos = rest[surface]

    def nearest_surface(point: np.ndarray) -> int:
        return int(surface[np.argmin(np.linalg.norm(surf_pos - point, axis=1))])

    vert_rows = [incident[v] if incident[v] else incident[nearest_surface(rest[v])] for v in range(nvert)]
    elem_rows = []
    for elem in elements:
        rows = sorted({t for v in elem for t in incident[int(v)]})
        elem_rows.append(rows or incident[nearest_surface(rest[elem].mean(axis=0))])
    # One width for both tables, so a contact's candidates come from either without reshaping.
    width = max(len(r) for r in [*vert_rows, *elem_rows])
    return SurfaceMap(
        triangles=triangles,
        surface_vertices=surface.astype(np.int32),
        vertex_slot=slot,
        vertex_area_m2=area,
        rest_positions_m=surf_pos,
        elem_candidates=_pad(elem_rows, width),
        vert_candidates=_pad(vert_rows, width),
    )


def contact_vertex_weights(
    point_m: np.ndarray,
    candidates: np.ndarray,
    surface: SurfaceMap,
    vertex_pos_m: np.ndarray,
    step: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Surface slots (n, 3) and weights (n, 3) that contacts at ``point_m`` (n, 3) load.

    ``candidates`` (n, K) are each contact's triangles to search (-1 padded), ``vertex_pos_m`` the flex's
    current vertex positions (nvert, 3), or those of several steps (nstep, nvert, 3) with ``step`` (n,)
    each contact's step. The nearest candidate (lowest index among equals) wins.
    """
    valid = candidates >= 0
    tri = surface.triangles[np.where(valid, candidates, 0)]  # (n, K, 3)
    if step is None:
        a, b, c = (vertex_pos_m[tri[..., k]] for k in range(3))
    else:
        a, b, c = (vertex_pos_m[step[:, None], tri[..., k]] for k in range(3))
    e0, e1, ep = b - a, c - a, point_m[:, None, :] - a
    d00 = np.einsum("nki,nki->nk", e0, e0)
    d01 = np.einsum("nki,nki->nk", e0, e1)
    d11 = np.einsum("nki,nki->nk", e1, e1)
    d20 = np.einsum("nki,nki->nk", ep, e0)
    d21 = np.einsum("nki,nki->nk", ep, e1)
    den = d00 * d11 - d01 * d01
    ok = den > 1e-30
    v = np.where(ok, (d11 * d20 - d01 * d21) / np.where(ok, den, 1.0), 1.0 / 3.0)
    w = np.where(ok, (d00 * d21 - d01 * d20) / np.where(ok, den, 1.0), 1.0 / 3.0)
    bary = np.clip(np.stack([1.0 - v - w, v, w], axis=-1), 0.0, None)
    bary /= bary.sum(axis=-1, keepdims=True)
    closest = bary[..., 0:1] * a + bary[..., 1:2] * b + bary[..., 2:3] * c
    gap = np.where(valid, np.linalg.norm(point_m[:, None, :] - closest, axis=-1), np.inf)
    best = np.argmin(gap, axis=1)
    rows = np.arange(len(point_m))
    return surface.vertex_slot[tri[rows, best]], bary[rows, best]


def contact_tissue(contacts: StepContacts, spec: ReadoutSpec) -> np.ndarray:
    """Each contact's :class:`Tissue` (NONE where it is not a spoon-head contact)."""
    return _partner(contacts, spec)[0]


def _partner(contacts: StepContacts, spec: ReadoutSpec) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each contact's Tissue, the side (0/1) that is not the spoon, and whether that side is the flex."""
    geom = contacts.geom
    spoon = (geom[..., None] == spec.spoon_geoms).any(axis=-1)  # np.isin costs several times more
    other = np.where(spoon[:, 0], 1, 0)
    rows = np.arange(len(geom))
    is_spoon_contact = spoon.any(axis=1) & ~spoon.all(axis=1)
    other_geom = geom[rows, other]
    on_flex = contacts.flex[rows, other] >= 0
    tissue = np.where(
        on_flex, int(Tissue.SOFT), spec.geom_tissue[np.clip(other_geom, 0, None)].astype(np.int64)
    )
    return np.where(is_spoon_contact, tissue, int(Tissue.NONE)), other, on_flex


def sensor_records(sensordata: np.ndarray, spec: ReadoutSpec) -> np.ndarray:
    """Records (..., ``NREDUCED``) of steps without a contact, from their sensordata (..., nsensordata).

    The sensor columns and ``finite``; every contact column is 0, as :func:`reduce_step` gives a step
    with no contact. Any leading shape, so an engine reduces a whole chunk of contact-free steps at once.
    """
    out = np.zeros((*sensordata.shape[:-1], NREDUCED))
    s = spec.sensors
    net = REDUCED["net_force_x_n"]
    out[..., net : net + 3] = sensordata[..., s.net_adr : s.net_adr + 3]
    out[..., REDUCED["jaw_angle_rad"]] = sensordata[..., s.jaw_adr]
    tip = REDUCED["tip_x_m"]
    out[..., tip : tip + 3] = sensordata[..., s.tip_pos_adr : s.tip_pos_adr + 3]
    out[..., REDUCED["kinetic_energy_j"]] = sensordata[..., s.kinetic_adr]
    out[..., REDUCED["finite"]] = np.isfinite(sensordata).all(axis=-1)
    return out


def _lip_zones(
    soft: np.ndarray, x_m: np.ndarray, z_m: np.ndarray, spec: ReadoutSpec
) -> tuple[np.ndarray, np.ndarray]:
    """Which soft contacts at ``x_m``, ``z_m`` (mouth frame) are lip contacts (in front of the lip-zone
    depth), and which of those are on the lower lip (below the lip centre)."""
    lip = soft & (x_m > -spec.lip_zone_depth_m)
    return lip, lip & (z_m < 0.0)


def contact_sensor_records(
    sensordata: np.ndarray, spec: ReadoutSpec, sensors: ContactSensors
) -> tuple[np.ndarray, np.ndarray]:
    """Records (..., ``NREDUCED``) from sensordata (..., nsensordata) that holds ``sensors``, and whether
    every contact of each step fit its sensor's slots (...,) bool.

    The record :func:`reduce_step` gives the same step, but for the order of the sums (per geom here, in
    ``data.contact``'s order there: they agree to rounding). Where a step does not fit, a sensor found more
    contacts than it lists, or lists one at the margin that may not be in the contact problem, and the
    step's contact columns may be wrong: read that step whole instead. Any leading shape, so an engine
    reduces a whole round of recorded steps at once.
    """
    # The sensor columns alone decide "finite" here: a state gone NaN reaches the spoon's position and the
    # kinetic energy, and a contact step checks its listed forces.
    out = sensor_records(sensordata[..., : spec.sensors.nsensordata], spec)
    blocks = sensors.blocks(sensordata)
    found = blocks[..., 0, _SLOT_FOUND]  # (..., nsensor): each sensor's every match, listed or not
    fits = (found <= sensors.slots).all(axis=-1)
    flat = out.reshape(-1, NREDUCED)
    outside = _add_contact_slots(flat, blocks.reshape(-1, *blocks.shape[-3:]), spec, sensors)
    return flat.reshape(out.shape), fits & ~outside.reshape(fits.shape)


def _add_contact_slots(
    out: np.ndarray, blocks: np.ndarray, spec: ReadoutSpec, sensors: ContactSensors
) -> np.ndarray:
    """Fill the contact columns of ``out`` (n, ``NREDUCED``), the sensor records of n steps, from their
    sensors' slots ``blocks`` (n, nsensor, slots, width), those of the sensors that found a contact only
    (most steps touch nothing, and a touching step few geoms). Returns the steps (n,) bool that list a
    contact at a distance of 0 or more: MuJoCo may have left it out of the contact problem (at the margin,
    0 on a scene with contact sensors), which a sensor cannot tell, so they are to be read whole."""
    n = len(out)
    step, sensor = np.nonzero(blocks[:, :, 0, _SLOT_FOUND] > 0)
    if not step.size:
        return np.zeros(n, dtype=bool)
    slot = blocks[step, sensor]  # (m, slots, width)
    valid = np.arange(sensors.slots) < slot[:, :1, _SLOT_FOUND]
    normal = np.where(valid, slot[..., _SLOT_NORMAL], 0.0)
    soft = (sensors.tissue[sensor] == int(Tissue.SOFT))[:, None]
    lip, lower_lip = _lip_zones(soft, slot[..., _SLOT_X], slot[..., _SLOT_Z], spec)

    def per_step(values: np.ndarray) -> np.ndarray:
        return np.bincount(step, weights=values.sum(axis=1), minlength=n)

    count = per_step(valid)
    total = per_step(normal)
    out[:, REDUCED["force_sum_n"]] = total
    out[:, REDUCED["force_mean_n"]] = np.divide(total, count, out=np.zeros(n), where=count > 0)
    out[:, REDUCED["contact_count"]] = count
    out[:, REDUCED["soft_force_n"]] = per_step(np.where(soft, normal, 0.0))
    out[:, REDUCED["soft_contact_count"]] = per_step(valid & soft)
    bone = (sensors.tissue[sensor] == int(Tissue.BONE))[:, None]
    out[:, REDUCED["bone_force_n"]] = per_step(np.where(bone, normal, 0.0))
    out[:, REDUCED["bone_contact_count"]] = per_step(valid & bone)
    peak = np.zeros(n)
    np.maximum.at(peak, step, normal.max(axis=1))
    out[:, REDUCED["max_contact_force_n"]] = peak
    out[:, REDUCED["lip_force_n"]] = per_step(np.where(lip, normal, 0.0))
    out[:, REDUCED["lower_lip_force_n"]] = per_step(np.where(lower_lip, normal, 0.0))
    deepest = np.zeros(n)
    np.minimum.at(deepest, step, np.where(valid, slot[..., _SLOT_DIST], 0.0).min(axis=1))
    out[:, REDUCED["min_contact_dist_m"]] = deepest
    infinite = np.bincount(step, weights=~np.isfinite(normal).all(axis=1), minlength=n) > 0
    out[infinite, REDUCED["finite"]] = 0.0
    at_margin = (valid & (slot[..., _SLOT_DIST] >= 0.0)).any(axis=1)
    return np.bincount(step, weights=at_margin, minlength=n) > 0


@dataclass(frozen=True)
class _Classified:
    """Each contact's part in the record (arrays over the contacts)."""

    normal_n: np.ndarray  # normal force of a spoon-head contact, 0 for any other
    dist_m: np.ndarray  # distance of a spoon-head contact, 0 for any other
    head: np.ndarray  # a spoon-head contact
    soft: np.ndarray
    bone: np.ndarray
    lip: np.ndarray  # soft, in front of the lip-zone depth
    lower_lip: np.ndarray  # lip, below the lip centre
    loads_surface: np.ndarray  # soft, on the flex: its force goes to surface vertices
    other: np.ndarray  # the side (0/1) that is not the spoon


def _classify(contacts: StepContacts, spec: ReadoutSpec) -> _Classified:
    tissue, other, on_flex = _partner(contacts, spec)
    head = tissue != int(Tissue.NONE)
    soft = tissue == int(Tissue.SOFT)
    lip, lower_lip = _lip_zones(soft, contacts.pos_m[:, 0], contacts.pos_m[:, 2], spec)
    return _Classified(
        normal_n=np.where(head, contacts.normal_n, 0.0),
        dist_m=np.where(head, contacts.dist_m, 0.0),
        head=head,
        soft=soft,
        bone=tissue == int(Tissue.BONE),
        lip=lip,
        lower_lip=lower_lip,
        loads_surface=on_flex & soft,
        other=other,
    )


def _surface_loads(
    contacts: StepContacts,
    classified: _Classified,
    surface: SurfaceMap,
    vertex_pos_m: np.ndarray,
    step: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The contacts that load the surface (indices, m), the slots (m, 3) each loads and the loads (m, 3, N).

    ``vertex_pos_m`` and ``step`` as in :func:`contact_vertex_weights`.
    """
    idx = np.flatnonzero(classified.loads_surface)
    side = classified.other[idx]
    elem = contacts.elem[idx, side]
    vert = contacts.vert[idx, side]
    cand = np.where(
        (elem >= 0)[:, None],
        surface.elem_candidates[np.clip(elem, 0, None)],
        surface.vert_candidates[np.clip(vert, 0, None)],
    )
    slots, weights = contact_vertex_weights(
        contacts.pos_m[idx], cand, surface, vertex_pos_m, None if step is None else step[idx]
    )
    return idx, slots, weights * classified.normal_n[idx, None]


def reduce_step(
    contacts: StepContacts,
    sensordata: np.ndarray,
    spec: ReadoutSpec,
    flex_vertex_pos_m: np.ndarray | None,
) -> tuple[np.ndarray, np.ndarray]:
    """The step's record (``REDUCED_COLUMNS``) and per-surface-vertex load (nsurf,) in float64.

    ``flex_vertex_pos_m`` is the soft head's current vertex positions (nvert, 3), None without a flex.
    The reference reduction (one step, every sum in numpy's order); :func:`reduce_steps` is the same over
    many steps at once.
    """
    out = sensor_records(sensordata, spec)
    c = _classify(contacts, spec)
    count = int(c.head.sum())
    total = c.normal_n.sum()
    out[REDUCED["force_sum_n"]] = total
    out[REDUCED["force_mean_n"]] = total / count if count else 0.0
    out[REDUCED["contact_count"]] = count
    out[REDUCED["soft_force_n"]] = c.normal_n[c.soft].sum()
    out[REDUCED["soft_contact_count"]] = c.soft.sum()
    out[REDUCED["bone_force_n"]] = c.normal_n[c.bone].sum()
    out[REDUCED["bone_contact_count"]] = c.bone.sum()
    out[REDUCED["max_contact_force_n"]] = c.normal_n.max(initial=0.0)
    out[REDUCED["lip_force_n"]] = c.normal_n[c.lip].sum()
    out[REDUCED["lower_lip_force_n"]] = c.normal_n[c.lower_lip].sum()
    out[REDUCED["min_contact_dist_m"]] = c.dist_m.min(initial=0.0)
    finite = bool(out[REDUCED["finite"]]) and np.isfinite(contacts.normal_n).all()
    surface = spec.surface
    load = np.zeros(surface.nsurf if surface is not None else 0)
    if surface is not None and flex_vertex_pos_m is not None and c.loads_surface.any():
        finite = finite and np.isfinite(flex_vertex_pos_m).all()
        _, slots, loads = _surface_loads(contacts, c, surface, flex_vertex_pos_m)
        np.add.at(load, slots.ravel(), loads.ravel())
        pressure = load / surface.vertex_area_m2
        out[REDUCED["peak_vertex_load_n"]] = load.max()
        out[REDUCED["peak_pressure_kpa"]] = pressure.max() / 1000.0
        out[REDUCED["loaded_area_mm2"]] = surface.vertex_area_m2[load >= LOADED_VERTEX_MIN_N].sum() * 1e6
    out[REDUCED["finite"]] = float(finite)
    return out, load


#: numpy sums fewer numbers than this in order, and more pairwise, in an order that depends on how many.
_PAIRWISE_FROM = 8


def _step_sums(values: np.ndarray, step: np.ndarray, nstep: int) -> np.ndarray:
    """Per-step sums (nstep,) of ``values`` grouped by their ``step`` (ascending), each bit for bit
    ``values[step == t].sum()``: the steps with equally many values are summed as the rows of one array."""
    count = np.bincount(step, minlength=nstep)
    first = np.cumsum(count) - count
    out = np.zeros(nstep)
    for n in np.unique(count[count > 0]):
        rows = np.flatnonzero(count == n)
        out[rows] = values[first[rows, None] + np.arange(n)].sum(axis=1)
    return out


def _masked_step_sums(values: np.ndarray, masks: np.ndarray, step: np.ndarray, nstep: int) -> np.ndarray:
    """Per-step sums (nstep, k) of ``values`` (n,) under each of ``masks`` (k, n), each bit for bit
    ``values[mask & (step == t)].sum()``, ``step`` ascending.

    A step of fewer than ``_PAIRWISE_FROM`` contacts has every sum in order, hence all of them from one
    ``np.add.at`` (the contacts a mask leaves out add exact zeros); only a step of more is summed mask by
    mask (:func:`_step_sums`).
    """
    out = np.zeros((nstep, len(masks)))
    np.add.at(out, step, np.where(masks.T, values[:, None], 0.0))
    count = np.bincount(step, minlength=nstep)
    many = np.flatnonzero(count >= _PAIRWISE_FROM)
    if many.size:
        of_many = count[step] >= _PAIRWISE_FROM
        for j, mask in enumerate(masks):
            chosen = mask & of_many
            out[many, j] = _step_sums(values[chosen], step[chosen], nstep)[many]
    return out


def reduce_steps(
    contacts: StepContacts,
    step: np.ndarray,
    sensordata: np.ndarray,
    spec: ReadoutSpec,
    flex_vertex_pos_m: np.ndarray | None,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`reduce_step` of ``nstep`` steps at once, bit for bit: records (nstep, ``NREDUCED``) and
    per-surface-vertex loads (nstep, nsurf).

    ``contacts`` are every contact of the steps, ``step`` (n,) the step (0 .. nstep - 1) of each, in
    ascending order; ``sensordata`` is (nstep, nsensordata) and ``flex_vertex_pos_m`` (nstep, nvert, 3)
    (None without a flex). One pass of numpy over every contact, for an engine that steps from Python
    (its per-step work holds the GIL: ``mjxbite.engines.cpu``).
    """
    nstep = len(sensordata)
    out = sensor_records(sensordata, spec)
    c = _classify(contacts, spec)

    def count(mask: np.ndarray) -> np.ndarray:
        return np.bincount(step[mask], minlength=nstep)

    every = np.ones_like(c.head)
    force, soft, bone, lip, lower_lip = _masked_step_sums(
        c.normal_n, np.stack([every, c.soft, c.bone, c.lip, c.lower_lip]), step, nstep
    ).T
    head = count(c.head)
    out[:, REDUCED["force_sum_n"]] = force
    out[:, REDUCED["force_mean_n"]] = np.divide(force, head, out=np.zeros(nstep), where=head > 0)
    out[:, REDUCED["contact_count"]] = head
    out[:, REDUCED["soft_force_n"]] = soft
    out[:, REDUCED["soft_contact_count"]] = count(c.soft)
    out[:, REDUCED["bone_force_n"]] = bone
    out[:, REDUCED["bone_contact_count"]] = count(c.bone)
    peak = np.zeros(nstep)
    np.maximum.at(peak, step, c.normal_n)
    out[:, REDUCED["max_contact_force_n"]] = peak
    out[:, REDUCED["lip_force_n"]] = lip
    out[:, REDUCED["lower_lip_force_n"]] = lower_lip
    deepest = np.zeros(nstep)
    np.minimum.at(deepest, step, c.dist_m)
    out[:, REDUCED["min_contact_dist_m"]] = deepest
    finite = (out[:, REDUCED["finite"]] != 0.0) & (count(~np.isfinite(contacts.normal_n)) == 0)
    surface = spec.surface
    load = np.zeros((nstep, surface.nsurf if surface is not None else 0))
    if surface is not None and flex_vertex_pos_m is not None and c.loads_surface.any():
        idx, slots, loads = _surface_loads(contacts, c, surface, flex_vertex_pos_m, step)
        loaded = np.flatnonzero(count(c.loads_surface))
        finite[loaded] &= np.isfinite(flex_vertex_pos_m[loaded]).all(axis=(1, 2))
        np.add.at(load, (step[idx, None], slots), loads)
        step_load = load[loaded]
        out[loaded, REDUCED["peak_vertex_load_n"]] = step_load.max(axis=1)
        out[loaded, REDUCED["peak_pressure_kpa"]] = (step_load / surface.vertex_area_m2).max(axis=1) / 1000.0
        rows, vertices = np.nonzero(step_load >= LOADED_VERTEX_MIN_N)
        area = _step_sums(surface.vertex_area_m2[vertices], rows, len(loaded))
        out[loaded, REDUCED["loaded_area_mm2"]] = area * 1e6
    out[:, REDUCED["finite"]] = finite
    return out, load
