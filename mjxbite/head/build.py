"""Assemble the soft head: tet mesh -> flexcomp, rigid skull + mandible, skinning; write / load a head folder.

A head folder holds ``head.xml`` (a self-contained MJCF that MuJoCo loads as is), ``head.json`` (counts,
material, quality, landmarks, source hash) and ``surface.stl`` (the surface it was built from).
"""

from __future__ import annotations

import hashlib
import json
import shutil
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import mujoco
import numpy as np
import trimesh

from mjxbite import __version__
from mjxbite.errors import Error
from mjxbite.head.mass import MASS_DISTRIBUTIONS, set_vertex_masses
from mjxbite.head.skinning import (
    TendonMaterial,
    add_tendons,
    bone_surface,
    detect_skull_contacts,
    footprint_shares,
    footprint_ties,
    injective_nearest,
    proximity_order,
    release_crushing_ties,
)
from mjxbite.head.skull import (
    LAYOUT_JAW_DEG,
    SkullShape,
    add_bone_parts,
    add_skull,
    fit_skull,
    head_dimensions,
    turn_mandible,
)
from mjxbite.head.skullmesh import SkullMeshes, fit_skull_meshes
from mjxbite.head.surface import HeadSurface, procedural_head
from mjxbite.head.teeth import teeth_geoms
from mjxbite.head.tetra import MouthRefinement, TetMesh, tet_quality, tetrahedralize
from mjxbite.head.tetwild import TETWILD_TIME_LIMIT_S
from mjxbite.resources import shipped_head_dir
from mjxbite.types import ElasticModel, SkinningRule

__all__ = [
    "ELASTIC_MODEL_TEXT",
    "FLEX_NAME",
    "FLEX_RADIUS_M",
    "SHIPPED_DEFAULT_DIR",
    "TISSUE_FRICTION",
    "BuiltHead",
    "ElasticModel",
    "HeadError",
    "HeadOptions",
    "SoftMaterial",
    "Ties",
    "build_head",
    "compile_model",
    "cached_head",
    "default_head",
    "elastic_model_of",
    "load_head",
    "neck_cut_normal",
    "neck_cut_vertices",
    "skin",
    "with_elastic_model",
    "write_head",
]

FLEX_NAME = "head"
#: Collision bits: the soft head is bit 0; the skull moves to bit 1 after skinning so that it no longer
#: touches the flex but still stops a spoon (teeth and bone are hard).
HEAD_BITS = 1
SKULL_BITS = 2
#: The tissue's flex vertex radius (m) and its contact friction (MuJoCo takes the larger of the two
#: frictions in a contact, or the one of higher priority).
FLEX_RADIUS_M = 0.001
TISSUE_FRICTION = 0.5


class HeadError(Error, ValueError):
    """A head folder or build request that cannot be used; the message names the problem."""


#: ``mjsFlex.elastic3d`` of each model.
ELASTIC3D: dict[ElasticModel, int] = {ElasticModel.STVK: 0, ElasticModel.STABLE_NEO_HOOKEAN: 1}
#: MJCF cannot say SNH (it is mjSpec-only, and a spec with it set cannot be written as MJCF), so the head's
#: MJCF names its model in this custom text and ``compile_model`` applies it. A plain MuJoCo load of such
#: a head.xml gives StVK.
ELASTIC_MODEL_TEXT = "mjxbite_elastic_model"


@dataclass(frozen=True)
class SoftMaterial:
    """Soft tissue, MuJoCo 4 convention (see docs/head-model.md for the MuJoCo 3.x conversion)."""

    young_pa: float = 5e4
    poisson: float = 0.4
    mass_kg: float = 5.0
    damping: float = 1e-3  # flex elasticity damping (s): mild, to bleed off element-scale ringing
    #: How ``mass_kg`` is shared among the vertices (``mjxbite.head.mass``): "even" as in the paper, or
    #: "volume" (lumped by element volume), which keeps thin parts of a scanned head from sagging.
    mass_distribution: str = "even"

    def __post_init__(self) -> None:
        if self.mass_distribution not in MASS_DISTRIBUTIONS:
            raise HeadError(
                f"unknown mass distribution {self.mass_distribution!r}; "
                f"choose one of {', '.join(MASS_DISTRIBUTIONS)}"
            )


@dataclass(frozen=True)
class HeadOptions:
    """Everything that decides a head besides its surface."""

    vertices: int = 342
    material: SoftMaterial = SoftMaterial()
    tendon: TendonMaterial = TendonMaterial()
    skull: SkullShape | None = None  # None: the default layout fitted to the face (skull.head_dimensions)
    skull_meshes: SkullMeshes | None = None  # user skull + mandible meshes, fitted (ignored with skull)
    neck_anchor_m: float = 0.01  # vertices this close to the neck cut are tied to the skull (the spine)
    #: How far fTetWild may move the surface (None: its default, ~0.4 mm on a head, as the shipped head
    #: was built); ~2 mm suits a detailed scan at a few hundred vertices (mjxbite.head.tetra).
    envelope_m: float | None = None
    lip_zone_depth_m: float = 0.012  # contacts in front of this depth count as lip contacts
    #: A graded mesh, fine around the mouth and coarse over the cranium (None: uniform, as shipped).
    mouth: MouthRefinement | None = None
    #: Turn the fitted default layout's mandible from the opening it is drawn at (LAYOUT_JAW_DEG, 15 deg)
    #: to a loaded mesh's rest opening, so that closing the jaw brings it where the layout's closed jaw
    #: is. Changes nothing for a mesh modelled at 15 deg or a procedural head (whose surface is the same
    #: at every rest_jaw_deg); False: the layout as drawn, as heads were built before 2026-12-16.
    turn_mandible_to_rest: bool = True
    #: Release skull and mandible ties that closing the jaw would drive closer than (1 - this) of their
    #: rest distance (``skinning.release_crushing_ties``); None: keep every tie, as heads were built
    #: before 2026-12-16. At 0.5 it crushed a third as many elements on the ICT scan, but freed the lower
    #: lip of one fresh build in 12 (1.5 mm of lip opening): opt-in (docs/head-model.md, "Known gaps").
    max_tie_compression: float | None = None
    #: The element energy (``ElasticModel``): SNH for new builds; heads built before 2026-12-16, the shipped
    #: one among them, are StVK (their head.json has no ``elastic_model``).
    elastic_model: ElasticModel = ElasticModel.STABLE_NEO_HOOKEAN
    #: How the tissue is tied to the bones (``SkinningRule``): the paper's contacts, or the bone footprint.
    skinning: SkinningRule = SkinningRule.CONTACTS
    #: How long one fTetWild run may take (``mjxbite.head.tetwild``). It bounds the build, not the head,
    #: so it is left out of equality and of the cache key.
    tetwild_time_limit_s: float = field(default=TETWILD_TIME_LIMIT_S, compare=False, repr=False)

    def __post_init__(self) -> None:
        if not self.tetwild_time_limit_s > 0:
            raise HeadError(
                f"tetwild_time_limit_s (--tetwild-time-limit-s) {self.tetwild_time_limit_s:g} must be positive"
            )
        for name, kind in (("elastic_model", ElasticModel), ("skinning", SkinningRule)):
            try:
                object.__setattr__(self, name, kind(getattr(self, name)))
            except ValueError:
                raise HeadError(
                    f"unknown {name.replace('_', ' ')} {getattr(self, name)!r}; "
                    f"choose one of {', '.join(kind)}"
                ) from None


@dataclass
class BuiltHead:
    """A head ready to simulate: MJCF text plus the facts later stages need."""

    xml: str
    info: dict
    surface: HeadSurface | None = None
    tets: TetMesh | None = field(default=None, repr=False)

    def spec(self) -> mujoco.MjSpec:
        """A fresh MjSpec of the head, for a scene to add a spoon and a robot to; compile it with
        ``compile_model`` (the head's elastic model is not MJCF)."""
        return mujoco.MjSpec.from_string(self.xml)

    @property
    def max_insertion_depth_mm(self) -> float:
        return float(self.info["cavity_depth_mm"])


def _flexcomp_xml(tets: TetMesh, material: SoftMaterial) -> str:
    points = " ".join(f"{x:.7g}" for x in tets.vertices.ravel())
    elements = " ".join(str(int(i)) for i in tets.tets.ravel())
    return f"""<mujoco model="mjxbite_head">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="discrete" solver="CG" iterations="50" tolerance="1e-8"/>
  <visual><global offwidth="1280" offheight="960"/></visual>
  <worldbody>
    <flexcomp name="{FLEX_NAME}" type="direct" dim="3" dof="full" radius="{FLEX_RADIUS_M}" mass="{material.mass_kg}"
              rgba="0.92 0.74 0.64 0.55" point="{points}" element="{elements}">
      <elasticity young="{material.young_pa}" poisson="{material.poisson}" damping="{material.damping}"/>
      <contact contype="{HEAD_BITS}" conaffinity="{HEAD_BITS}" condim="3" friction="{TISSUE_FRICTION}" selfcollide="none"/>
      <edge equality="false"/>
    </flexcomp>
  </worldbody>
</mujoco>"""


def elastic_model_of(spec: mujoco.MjSpec) -> ElasticModel:
    """The elastic model a spec's head MJCF names (StVK where it names none, as heads built before)."""
    text = next((t for t in spec.texts if t.name == ELASTIC_MODEL_TEXT), None)
    if text is None:
        return ElasticModel.STVK
    try:
        return ElasticModel(text.data)
    except ValueError:
        raise HeadError(
            f"the head's MJCF names elastic model {text.data!r} in <custom><text name="
            f"{ELASTIC_MODEL_TEXT!r}>; use one of {', '.join(ELASTIC3D)} or rebuild the head"
        ) from None


def compile_model(spec: mujoco.MjSpec) -> mujoco.MjModel:
    """Compile a spec that holds the head, with the head's elastic model.

    The model is set on a copy: a spec with SNH set cannot be written as MJCF, and scenes write theirs
    after compiling.
    """
    model = elastic_model_of(spec)
    if model == ElasticModel.STVK:
        return spec.compile()
    if spec.option.integrator != mujoco.mjtIntegrator.mjINT_DISCRETE:
        raise HeadError(
            f"the head's {model} elasticity is integrated by MuJoCo's discrete integrator only; use "
            "integrator discrete, or rebuild the head with --elastic-model stvk"
        )
    compiled = spec.copy()
    compiled.flex(FLEX_NAME).elastic3d = ELASTIC3D[model]
    return compiled.compile()


def neck_cut_normal(surface: trimesh.Trimesh, *, max_tilt_deg: float = 60.0) -> np.ndarray:
    """Outward normal of the neck cut, the flat face a head surface ends in below; -z if there is none.

    The cut is the largest (by area) set of coplanar, downward-facing triangles whose plane passes
    through the surface's lowest point (so not the palate or the underside of the nose). It is read off
    the surface, where the cut is crisp: a coarse tet mesh rounds it into facets.
    """
    v, normal, area = surface.vertices, surface.face_normals, surface.area_faces
    centre = surface.triangles_center
    lowest = v[np.argmin(v[:, 2])]
    through_lowest = np.abs(np.einsum("ij,ij->i", lowest - centre, normal)) < 0.003
    down = np.flatnonzero((normal[:, 2] < -np.cos(np.radians(max_tilt_deg))) & through_lowest)
    if len(down) == 0:
        return np.array([0.0, 0.0, -1.0])
    # Coplanar with candidate i: normals within 10 deg, centres within 3 mm of its plane.
    aligned = normal[down] @ normal[down].T > np.cos(np.radians(10.0))
    offset = np.abs(
        np.einsum("ijk,ik->ij", centre[down][None, :, :] - centre[down][:, None, :], normal[down])
    )
    members = aligned & (offset < 0.003)
    best = members[int(np.argmax(members @ area[down]))]
    plane_normal = area[down][best] @ normal[down][best]
    return plane_normal / np.linalg.norm(plane_normal)


def neck_cut_vertices(tets: TetMesh, depth_m: float, cut_normal: np.ndarray) -> np.ndarray:
    """Vertices within ``depth_m`` of the tet mesh's extreme along the neck cut's outward normal.

    A slanted cut (scans and FLAME meshes are often cut at an angle across the neck) is anchored along
    its whole face; on a level cut (normal -z) this is "within ``depth_m`` of the lowest point".
    """
    height = tets.vertices @ np.asarray(cut_normal, float)
    return np.flatnonzero(height > height.max() - depth_m)


def _lip_vertices(tets: TetMesh, mouth_half_width_m: float) -> tuple[list[int], list[int]]:
    """The three boundary vertices nearest the mouth centre above and below it (for lip-gap checks).

    A coarse mesh may have no vertex right at the lips: the search window widens (deeper, wider) until
    both sides have one, and only a mesh with nothing in front of the face at all is an error.
    """
    v = tets.vertices
    bnd = tets.boundary_vertices()
    for scale in (1.0, 1.5, 2.0, 3.0):
        front = bnd[(v[bnd, 0] > -0.03 * scale) & (np.abs(v[bnd, 1]) < mouth_half_width_m * scale)]
        upper = front[v[front, 2] > 0]
        lower = front[v[front, 2] < 0]
        if len(upper) and len(lower):
            upper = upper[np.argsort(v[upper, 2])][:3]
            lower = lower[np.argsort(-v[lower, 2])][:3]
            return [int(i) for i in upper], [int(i) for i in lower]
    raise HeadError("no surface vertices above and below the mouth: is the mouth landmark at the lips?")


def _closed_jaw_positions(model: mujoco.MjModel, points: np.ndarray, bodies: np.ndarray) -> np.ndarray:
    """Where ``points`` (rest jaw pose), each carried by its body, are with the jaw closed (qpos 0)."""
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    rest_pos, rest_mat = data.xpos.copy(), data.xmat.reshape(-1, 3, 3).copy()
    data.qpos[model.joint("jaw").qposadr[0]] = 0.0
    mujoco.mj_kinematics(model, data)
    local = np.einsum("nji,nj->ni", rest_mat[bodies], points - rest_pos[bodies])
    return np.einsum("nij,nj->ni", data.xmat.reshape(-1, 3, 3)[bodies], local) + data.xpos[bodies]


#: How often a build re-meshes finer when the skull makes more contacts than the mesh has vertices.
MAX_REMESH = 2


def _mesh_and_skull_contacts(
    surface: HeadSurface, skull: SkullShape, options: HeadOptions, say: Callable[[str], None]
) -> tuple[TetMesh, mujoco.MjSpec, mujoco.MjModel, np.ndarray, np.ndarray]:
    """Tetrahedralise, add the skull and find its contacts with the flex: (tets, spec, model, contacts,
    the contacts' bodies).

    Eq. 1 needs a vertex per contact. Near the target a coarse head can be a few vertices short, and
    fTetWild's mesh (so which side of the line a build lands) differs between machines: then the target
    is raised, in proportion and with a margin, and the mesh made again, rather than a build that works
    on one machine failing on the next. The contacts per vertex fall as the mesh is refined.
    """
    # A mesh skull is each bone cut into convex pieces: count its contacts per bone, not per piece.
    pieces = any(part.type == "mesh" for part in (*skull.upper, *skull.mandible))
    target = options.vertices
    for attempt in range(MAX_REMESH + 1):
        say(f"tetrahedralising to ~{target} vertices (fTetWild)")
        tets = tetrahedralize(
            surface.mesh,
            target,
            envelope_m=options.envelope_m,
            mouth=options.mouth,
            time_limit_s=options.tetwild_time_limit_s,
            progress=say,
        )
        spec = mujoco.MjSpec.from_string(_flexcomp_xml(tets, options.material))
        set_vertex_masses(spec, FLEX_NAME, options.material.mass_kg, options.material.mass_distribution)
        add_skull(spec, skull, surface.rest_jaw_deg, collision_bits=HEAD_BITS)
        model = spec.compile()
        skull_bodies = {model.body("skull").id, model.body("mandible").id}
        contacts, bodies = detect_skull_contacts(model, skull_bodies, one_per_element=pieces)
        say(f"skinning: {len(contacts)} skull-flex contacts")
        if len(contacts) <= tets.nvert or attempt == MAX_REMESH:
            break  # enough vertices, or injective_nearest says why not
        target = int(np.ceil(1.25 * target * len(contacts) / tets.nvert))
        say(f"skinning: more contacts than the {tets.nvert} vertices; meshing again, finer")
    return tets, spec, model, contacts, bodies


@dataclass(frozen=True)
class Ties:
    """What skinning tied: the mandible's ties (after any release), the neck ties added (before it), the
    ties released, and for the footprint rule the bone area each bone's ties hold."""

    mandible_ties: int
    neck_ties: int
    contacts: int  # skull-flex contacts tied (contacts rule) or bone triangles tied (footprint rule)
    released: int
    footprint_area_m2: dict[str, float] | None

    def info(self, options: HeadOptions) -> dict:
        """head.json's records of the rule: none for a contacts build without ``max_tie_compression``, as
        before."""
        info: dict = {}
        if options.max_tie_compression is not None:
            info["max_tie_compression"] = options.max_tie_compression
            info["ties_released"] = self.released
        if options.skinning != SkinningRule.CONTACTS:
            info["skinning"] = str(options.skinning)
            info["footprint_area_m2"] = self.footprint_area_m2
        return info


def skin(
    spec: mujoco.MjSpec,
    model: mujoco.MjModel,
    tets: TetMesh,
    bone_geoms: list[int],
    neck: np.ndarray,
    options: HeadOptions,
    say: Callable[[str], None] | None = None,
    contacts: tuple[np.ndarray, np.ndarray] | None = None,
) -> Ties:
    """Tie the tissue to the bones by the rule of ``options.skinning``, plus the ``neck`` vertices to the
    skull, and add the tendons to ``spec``. ``model`` is ``spec`` compiled with the ``bone_geoms`` (the
    skull's and mandible's, teeth apart) in contact with the flex and no skin tendons yet; ``contacts``:
    its skull-flex contacts and their bodies (``detect_skull_contacts``) where the caller has them."""
    say = say or (lambda _msg: None)
    skull_id, mandible_id = model.body("skull").id, model.body("mandible").id
    held = None
    if options.skinning == SkinningRule.FOOTPRINT:
        centres, areas, owners = bone_surface(model, bone_geoms)
        vertex_ids, bodies, held, ntied = footprint_ties(centres, areas, owners, tets)
        say(f"skinning: {len(vertex_ids)} ties hold {1e4 * held.sum():.0f} cm2 of bone in the tissue")
    else:
        # A mesh skull is each bone cut into convex pieces: count its contacts per bone, not per piece.
        pieces = any(model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH for g in bone_geoms)
        if contacts is None:
            contacts = detect_skull_contacts(model, {skull_id, mandible_id}, one_per_element=pieces)
        points, contact_bodies = contacts
        order = proximity_order(points, tets.vertices)
        vertex_ids, bodies = injective_nearest(points[order], tets.vertices), contact_bodies[order]
        ntied = len(points)
    # The neck cut rests on the spine, which the skull primitives do not reach: tie it to the skull.
    extra = np.array([i for i in neck if i not in set(vertex_ids.tolist())], dtype=np.int64)
    vertex_ids = np.concatenate([vertex_ids, extra])
    bodies = np.concatenate([bodies, np.full(len(extra), skull_id)])
    is_neck = np.arange(len(vertex_ids)) >= len(vertex_ids) - len(extra)
    keep = np.ones(len(vertex_ids), dtype=bool)
    if options.max_tie_compression is not None:
        closed = _closed_jaw_positions(model, tets.vertices[vertex_ids], bodies)
        keep = release_crushing_ties(
            tets.vertices[vertex_ids], closed, bodies, options.max_tie_compression, in_tissue=tets.contains
        )
        say(f"skinning: released {int(np.sum(~keep))} ties that closing the jaw would crush together")
    vertex_ids, bodies, is_neck = vertex_ids[keep], bodies[keep], is_neck[keep]
    shares = None
    area = None
    if held is not None:
        held = np.concatenate([held, np.zeros(len(extra))])[keep]
        shares = footprint_shares(bodies, held, is_neck, skull_id)
        area = {name: float(held[bodies == model.body(name).id].sum()) for name in ("skull", "mandible")}
    add_tendons(spec, model, FLEX_NAME, tets.vertices, vertex_ids, bodies, options.tendon, shares)
    return Ties(
        mandible_ties=int(np.sum(bodies == mandible_id)),
        neck_ties=len(extra),
        released=int(np.sum(~keep)),
        contacts=ntied,
        footprint_area_m2=area,
    )


def build_head(
    surface: HeadSurface,
    options: HeadOptions | None = None,
    *,
    progress: Callable[[str], None] | None = None,
) -> BuiltHead:
    """Tetrahedralise the surface, add the skull, skin it, and return the finished head."""
    options = options or HeadOptions()
    say = progress or (lambda _msg: None)
    fit = None
    if options.skull is None and options.skull_meshes is not None:
        # Before fTetWild: a skull that cannot be fitted should fail in seconds, not after minutes.
        say(f"fitting the skull meshes {options.skull_meshes.skull_path}, {options.skull_meshes.jaw_path}")
        fit = fit_skull_meshes(surface, options.skull_meshes)
        say(
            f"skull fitted: scale {fit.scale:.3f}, {len(fit.shape.upper)} + {len(fit.shape.mandible)} "
            f"convex pieces, {1000 * fit.vault_tissue_m:.1f} mm of tissue over the vault"
        )
    skull = options.skull or (fit.shape if fit else fit_skull(head_dimensions(surface.mesh)))
    # Only the default layout is drawn at an opening (a user's layout and fitted meshes are at rest
    # already), and only a loaded mesh is modelled at its rest opening: the procedural surface is the same
    # at every rest_jaw_deg, fitted by the layout as drawn.
    turn_deg = surface.rest_jaw_deg - LAYOUT_JAW_DEG
    turned = (
        options.skull is None
        and fit is None
        and surface.source != "procedural"
        and options.turn_mandible_to_rest
        and turn_deg != 0
    )
    if turned:
        skull = turn_mandible(skull, turn_deg)
    tets, spec, model, contacts, bodies = _mesh_and_skull_contacts(surface, skull, options, say)
    quality = tet_quality(tets)

    neck = neck_cut_vertices(tets, options.neck_anchor_m, neck_cut_normal(surface.mesh))
    bones = [
        g
        for g in range(model.ngeom)
        if model.geom_bodyid[g] in (model.body("skull").id, model.body("mandible").id)
    ]
    ties = skin(spec, model, tets, bones, neck, options, say, contacts=(contacts, bodies))
    for part in (*skull.upper, *skull.mandible):
        geom = spec.geom(part.name)
        geom.contype = SKULL_BITS
        geom.conaffinity = SKULL_BITS
    # A scan's teeth join the bones after skinning: gums hold to the jaw bone, not to the crowns, and
    # on bit 1 the teeth stop the spoon but never touch the flex.
    teeth = teeth_geoms(surface.teeth, surface.source)
    for tooth, parts in teeth:
        add_bone_parts(spec, skull, str(tooth.bone), parts, collision_bits=SKULL_BITS)
    if teeth:
        say("teeth: " + ", ".join(f"part {t.part} -> {t.bone} ({len(p)} convex pieces)" for t, p in teeth))
    if options.elastic_model != ElasticModel.STVK:  # only then: a StVK head's MJCF stays as it was
        spec.add_text(name=ELASTIC_MODEL_TEXT, data=str(options.elastic_model))
    final = compile_model(spec)

    upper, lower = _lip_vertices(tets, 0.5 * getattr(surface.cavity, "half_width_m", 0.025))
    info = {
        "mjxbite_version": __version__,
        "mujoco_version": mujoco.__version__,
        "source": surface.source,
        "source_sha256": surface.source_sha256,
        "holes_capped": list(surface.holes),
        "nvertex": tets.nvert,
        "ntet": len(tets.tets),
        "ntendon": int(final.ntendon),
        "ntendon_mandible": ties.mandible_ties,
        "nskull_contacts": ties.contacts,
        "nneck_anchors": ties.neck_ties,
        "nv": int(final.nv),
        "material": asdict(options.material),
        "tendon": asdict(options.tendon),
        "quality": asdict(quality),
        "rest_jaw_deg": surface.rest_jaw_deg,
        "jaw_max_deg": skull.jaw.max_opening_deg,
        "cavity_depth_mm": 1000.0 * surface.cavity.depth_m,
        "lip_zone_depth_m": options.lip_zone_depth_m,
        "upper_lip_vertices": upper,
        "lower_lip_vertices": lower,
        "extents_m": [float(x) for x in surface.mesh.extents],
    }
    if teeth:  # only then: a head built without teeth has the head.json it had
        info["teeth"] = [{**t.as_dict(), "geoms": [part.name for part in p]} for t, p in teeth]
    if surface.inner_mouth is not None:  # likewise
        info["inner_mouth"] = surface.inner_mouth.as_dict()
    if surface.repairs is not None:  # a loaded mesh's repairs; a procedural head's head.json stays as it was
        info["surface_repairs"] = surface.repairs.as_dict()
    if options.envelope_m is not None:  # only then: a default build's head.json stays as it was
        info["envelope_m"] = options.envelope_m
    if options.mouth is not None:
        info["mouth_refinement"] = asdict(options.mouth)
    if turned:  # only then: a head modelled at the layout's opening has the head.json it had
        info["mandible_turned_deg"] = turn_deg
    info.update(ties.info(options))
    if options.elastic_model != ElasticModel.STVK:  # likewise
        info["elastic_model"] = str(options.elastic_model)
    if fit is not None:  # only then: a procedural head's head.json stays as it was
        info["skull_meshes"] = {
            "skull": options.skull_meshes.skull_path,
            "jaw": options.skull_meshes.jaw_path,
            "sha256": options.skull_meshes.sha256(),
            **fit.as_dict(),
        }
    say(f"built: {tets.nvert} vertices, {len(tets.tets)} tets, {final.ntendon} tendons, nv {final.nv}")
    return BuiltHead(spec.to_xml(), info, surface, tets)


def write_head(head: BuiltHead, out_dir: str | Path) -> Path:
    """Write ``head.xml``, ``head.json`` and ``surface.stl`` into ``out_dir``."""
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
        (out / "head.xml").write_text(head.xml)
        (out / "head.json").write_text(json.dumps(head.info, indent=2, sort_keys=True))
        if head.surface is not None:
            head.surface.mesh.export(out / "surface.stl")
    except OSError as exc:
        raise HeadError(f"cannot write the head to {out}: {exc.strerror or exc}") from exc
    return out


def load_head(path: str | Path) -> BuiltHead:
    """Load a head folder written by :func:`write_head` (or ``python -m mjxbite.head build``)."""
    folder = Path(path)
    xml_path, json_path = folder / "head.xml", folder / "head.json"
    for p in (xml_path, json_path):
        if not p.is_file():
            raise HeadError(
                f"{folder}: not a head folder (missing {p.name}); build one with `python -m mjxbite.head build`"
            )
    try:
        info = json.loads(json_path.read_text())
    except json.JSONDecodeError as exc:
        raise HeadError(f"{json_path}: not valid JSON ({exc})") from exc
    return BuiltHead(xml_path.read_text(), info)


def _cache_dir() -> Path:
    import os

    return Path(os.environ.get("MJXBITE_CACHE", Path.home() / ".cache" / "mjxbite")) / "heads"


#: The committed default head (``assets/heads/default``, shipped in the wheel as package data; resolved by
#: ``mjxbite.resources``). fTetWild is not deterministic run to run, so the default is built once and
#: shipped instead of rebuilt per machine.
SHIPPED_DEFAULT_DIR = shipped_head_dir("default")


def default_head(
    options: HeadOptions | None = None, *, progress: Callable[[str], None] | None = None
) -> BuiltHead:
    """The procedural default head.

    With default options this is the shipped, committed head (``assets/heads/default``, the registry of
    ``mjxbite.head.shipped``), identical on every machine; it was built before new builds took the Stable
    Neo-Hookean energy and is StVK (its mouth corners crush no element in the jaw cycle). Other options
    build the procedural head once per option set and cache it under ``~/.cache/mjxbite`` (or
    ``$MJXBITE_CACHE``).
    """
    from mjxbite.head.shipped import shipped_head  # it names HeadOptions: imported here, not at the top

    options = options or HeadOptions()
    if (shipped := shipped_head(options)) is not None:
        return shipped
    meshes = options.skull_meshes.sha256() if options.skull_meshes else ""  # edited files: a new key
    key = hashlib.sha256(f"{__version__}|{mujoco.__version__}|{options!r}{meshes}".encode()).hexdigest()[:16]
    return cached_head(f"default-{key}", lambda: build_head(procedural_head(), options, progress=progress))


def cached_head(name: str, make: Callable[[], BuiltHead]) -> BuiltHead:
    """The head folder ``name`` of mjxbite's cache (``~/.cache/mjxbite`` or ``$MJXBITE_CACHE``), made by
    ``make`` and written there the first time: fTetWild differs every build, so a machine keeps its first.
    ``name`` must change with everything ``make`` depends on."""
    folder = _cache_dir() / name
    if (folder / "head.json").is_file():
        return load_head(folder)
    head = make()
    tmp = folder.with_name(folder.name + f".tmp{np.random.default_rng().integers(1 << 30)}")
    write_head(head, tmp)
    try:
        tmp.rename(folder)
    except OSError:  # another process made it meanwhile: use theirs and drop ours
        shutil.rmtree(tmp, ignore_errors=True)
    return head


def with_elastic_model(head: BuiltHead, model: ElasticModel) -> BuiltHead:
    """``head`` (same mesh and skinning) with the element energy ``model``: the MJCF's elastic-model text
    replaced (none for StVK, as heads were written before), ``head.json``'s record with it."""
    spec = head.spec()
    for text in [t for t in spec.texts if t.name == ELASTIC_MODEL_TEXT]:
        spec.delete(text)
    if model != ElasticModel.STVK:
        spec.add_text(name=ELASTIC_MODEL_TEXT, data=str(model))
    return BuiltHead(spec.to_xml(), {**head.info, "elastic_model": str(model)}, head.surface, head.tets)
