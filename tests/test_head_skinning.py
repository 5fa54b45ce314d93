"""Skinning (paper eq. 1): the injective nearest-vertex map, contact detection, tendons at rest."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from mjxbite.head import (
    FLEX_NAME,
    HeadOptions,
    SkinningError,
    TetMesh,
    default_head,
    detect_skull_contacts,
    fit_skull,
    injective_nearest,
    proximity_order,
    tetrahedralize,
)
from mjxbite.head.build import HEAD_BITS, _closed_jaw_positions, _flexcomp_xml
from mjxbite.head.skinning import release_crushing_ties
from mjxbite.head.skull import LAYOUT_JAW_DEG, SkullShape, add_skull, head_dimensions, turn_mandible

# --- the map on small point sets ------------------------------------------------------------------------


def test_ties_that_closing_the_jaw_crushes_together_are_released():
    skull, mandible = 0, 1
    rest = np.array([[0, 0, 0.01], [0, 0, -0.01], [0, 0.03, 0.01], [0, 0.03, -0.01], [0, -0.05, 0.0]])
    # Closing: the first mandible tie is driven to 2 mm of its skull neighbour, the second only to 15 mm.
    closed = rest + np.array([[0, 0, 0], [0, 0, 0.018], [0, 0, 0], [0, 0, 0.005], [0, 0, 0]])
    bones = np.array([skull, mandible, skull, mandible, skull])
    keep = release_crushing_ties(rest, closed, bones, max_compression=0.5)
    assert keep.tolist() == [True, False, True, True, True]  # of the crushed pair, the one taken last
    # The same points on one bone move together: nothing is crushed between different bones.
    assert release_crushing_ties(rest, closed, np.zeros(5, int), max_compression=0.5).all()
    # Air between the crushed pair (an open mouth: the lips close on nothing): both ties stay.
    in_air = release_crushing_ties(rest, closed, bones, 0.5, in_tissue=lambda p: np.abs(p[:, 1]) > 0.01)
    assert in_air.all()
    with pytest.raises(SkinningError, match="must lie in"):
        release_crushing_ties(rest, closed, bones, max_compression=1.5)


def test_the_mandible_turned_to_a_scans_opening_closes_where_the_layout_closes():
    # A surface modelled at 25 deg: its mandible is the layout (drawn at 15 deg) turned by 10 deg, so at
    # qpos 0 it is where the layout's mandible is when a 15-deg head closes, not 10 deg further up.
    layout = SkullShape()
    points = np.array([p.fromto[:3] for p in layout.mandible])  # one end of each capsule, rest pose
    closed = {}
    for rest_deg, shape in ((LAYOUT_JAW_DEG, layout), (25.0, turn_mandible(layout, 25.0 - LAYOUT_JAW_DEG))):
        spec = mujoco.MjSpec()
        spec.compiler.degree = False  # add_skull gives radians, as head.xml's compiler says
        add_skull(spec, shape, rest_deg, collision_bits=HEAD_BITS)
        model = spec.compile()
        turned = np.array([p.fromto[:3] for p in shape.mandible])
        mandible = np.full(len(points), model.body("mandible").id)
        closed[rest_deg] = _closed_jaw_positions(model, turned, mandible)
    assert np.allclose(closed[25.0], closed[LAYOUT_JAW_DEG], atol=1e-9)
    chin = [p.name for p in layout.mandible].index("chin")
    lowered = turn_mandible(layout, 10.0).mandible[chin].fromto[2]
    assert lowered < layout.mandible[chin].fromto[2] - 0.005  # a positive turn opens: the chin goes down


def test_each_contact_gets_its_nearest_vertex_when_free():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], float)
    contacts = np.array([[2.1, 0, 0], [0.2, 0, 0]])
    assert injective_nearest(contacts, vertices).tolist() == [2, 0]


def test_map_is_injective_nearest_among_the_unused():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], float)
    contacts = np.array([[0.1, 0, 0], [0.0, 0, 0], [0.05, 0, 0]])
    ids = injective_nearest(contacts, vertices)
    assert ids.tolist() == [0, 1, 2]  # the 2nd and 3rd contacts fall back to the nearest unused vertex
    assert len(set(ids.tolist())) == len(ids)


def test_map_follows_contact_order_deterministically():
    rng = np.random.default_rng(0)
    vertices = rng.normal(size=(50, 3))
    contacts = rng.normal(size=(30, 3))
    a = injective_nearest(contacts, vertices)
    assert np.array_equal(a, injective_nearest(contacts, vertices))
    assert len(np.unique(a)) == 30
    # Greedy in order: the first contact always gets its unconstrained nearest vertex.
    assert a[0] == np.argmin(np.linalg.norm(vertices - contacts[0], axis=1))


def test_ties_go_to_the_lowest_index():
    vertices = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], float)
    ids = injective_nearest(np.zeros((3, 3)), vertices)  # every vertex is at distance 1
    assert ids.tolist() == [0, 1, 2]


def test_proximity_order_lets_the_nearer_contact_have_a_contested_vertex():
    # The upper skull's contact (listed first) and the mandible's both want vertex 0, the mandible's from
    # nearer; in the listed order the mandible's would be sent to the far vertex 1.
    vertices = np.array([[0, 0, 0], [3, 0, 0]], float)
    contacts = np.array([[0.4, 0, 0], [0.1, 0, 0]])
    assert injective_nearest(contacts, vertices).tolist() == [0, 1]
    order = proximity_order(contacts, vertices)
    assert order.tolist() == [1, 0]
    assert injective_nearest(contacts[order], vertices).tolist() == [0, 1]  # mandible -> 0, skull -> 1


def test_proximity_order_is_stable_on_ties():
    vertices = np.array([[0, 0, 0], [1, 0, 0]], float)
    contacts = np.array([[0.5, 0, 0], [0.25, 0, 0], [0.5, 0, 0], [0.75, 0, 0]])
    assert proximity_order(contacts, vertices).tolist() == [1, 3, 0, 2]
    assert proximity_order(np.zeros((0, 3)), vertices).shape == (0,)


def test_more_contacts_than_vertices_fails_clearly():
    with pytest.raises(SkinningError, match="3 skull contacts but only 2 flex vertices"):
        injective_nearest(np.zeros((3, 3)), np.eye(3)[:2])


def test_no_contacts_is_an_empty_map():
    assert injective_nearest(np.zeros((0, 3)), np.eye(3)).shape == (0,)


# --- contact detection on a coarse head -----------------------------------------------------------------


@pytest.fixture(scope="module")
def coarse(procedural_surface):
    return procedural_surface, tetrahedralize(procedural_surface.mesh, 150)


def _unskinned(surface, tets: TetMesh) -> mujoco.MjModel:
    spec = mujoco.MjSpec.from_string(_flexcomp_xml(tets, HeadOptions().material))
    add_skull(spec, fit_skull(head_dimensions(surface.mesh)), surface.rest_jaw_deg, collision_bits=HEAD_BITS)
    return spec.compile()


def _raw_contacts(model: mujoco.MjModel) -> np.ndarray:
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return np.array([data.contact[i].pos for i in range(data.ncon)])


def test_detect_skull_contacts_does_not_depend_on_contact_order(coarse):
    surface, tets = coarse
    model = _unskinned(surface, tets)
    bodies = {model.body("skull").id, model.body("mandible").id}
    pos, body = detect_skull_contacts(model, bodies)
    assert len(pos) > 20 and set(body.tolist()) == bodies

    # The same mesh with its elements and vertices listed in another order: MuJoCo reports the contacts
    # in another order, detect_skull_contacts must not.
    rng = np.random.default_rng(1)
    perm = rng.permutation(tets.nvert)
    inverse = np.argsort(perm)
    shuffled = TetMesh(tets.vertices[perm], inverse[tets.tets][rng.permutation(len(tets.tets))])
    model2 = _unskinned(surface, shuffled)
    raw1, raw2 = _raw_contacts(model), _raw_contacts(model2)
    assert not np.array_equal(raw1, raw2)  # the pipeline's order did change
    pos2, body2 = detect_skull_contacts(model2, bodies)
    np.testing.assert_allclose(pos2, pos, atol=1e-8)
    assert np.array_equal(body2, body)
    # And so the map picks the same physical vertices.
    ids, ids2 = injective_nearest(pos, tets.vertices), injective_nearest(pos2, shuffled.vertices)
    assert np.array_equal(perm[ids2], ids)


# --- the skinned, shipped default head ------------------------------------------------------------------


@pytest.fixture(scope="module")
def shipped():
    head = default_head()
    model = head.spec().compile()
    data = mujoco.MjData(model)
    data.ctrl[model.actuator("jaw").id] = np.radians(head.info["rest_jaw_deg"])
    mujoco.mj_forward(model, data)
    return head, model, data


def test_every_tendon_has_zero_length_at_rest(shipped):
    head, model, data = shipped
    assert model.ntendon == head.info["ntendon"] > 100
    # Zero up to the ~7 significant digits head.xml stores positions with (about 1 um here).
    assert np.max(np.abs(data.ten_length)) < 1e-5
    assert np.max(model.tendon_stiffness * data.ten_length) < 0.01  # N: no tendon force at rest


def test_no_skull_flex_contact_after_skinning(shipped):
    _, model, data = shipped
    flex = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_FLEX, FLEX_NAME)
    skull = {model.body("skull").id, model.body("mandible").id}
    for i in range(data.ncon):
        c = data.contact[i]
        if flex in (c.flex[0], c.flex[1]):
            geom = max(c.geom[0], c.geom[1])
            assert geom < 0 or model.geom_bodyid[geom] not in skull


def test_tendons_share_each_bones_total_whatever_their_number():
    """per_bone_total keeps each bone's attachment stiffness when a mesh has other tendon counts."""
    from mjxbite.head.build import default_head
    from mjxbite.head.skinning import REFERENCE_TENDONS, TendonMaterial, set_tendon_material

    spec = default_head().spec()
    skull = [t for t in spec.tendons if spec.site("anchor_" + t.name[5:]).parent.name == "skull"]
    assert len(skull) == REFERENCE_TENDONS["skull"]  # the shipped head is the reference: unchanged
    assert set(set_tendon_material(spec, TendonMaterial()).values()) == {1.0}
    for t in skull[::2]:  # a head with half the skull tendons
        spec.delete(t)
    material = TendonMaterial(stiffness_n_per_m=500.0, damping_ns_per_m=2.0)
    factor = set_tendon_material(spec, material)
    assert factor == {"skull": 2.0, "mandible": 1.0}
    model = spec.compile()
    bone = {
        model.tendon(i).name: spec.site("anchor_" + model.tendon(i).name[5:]).parent.name
        for i in range(model.ntendon)
    }
    total = {
        b: sum(model.tendon_stiffness[i] for i in range(model.ntendon) if bone[model.tendon(i).name] == b)
        for b in ("skull", "mandible")
    }
    assert total["skull"] == pytest.approx(500.0 * REFERENCE_TENDONS["skull"])
    assert total["mandible"] == pytest.approx(500.0 * REFERENCE_TENDONS["mandible"])
    per_tendon = set_tendon_material(spec, TendonMaterial(normalisation="per_tendon"))
    assert set(per_tendon.values()) == {1.0}
    with pytest.raises(ValueError, match="tendon normalisation 'per_area'"):
        TendonMaterial(normalisation="per_area")


# --- a mesh a few vertices short of its skull contacts ---------------------------------------------------


def test_a_mesh_short_of_vertices_for_the_skull_contacts_is_made_again_finer(monkeypatch):
    """fTetWild's mesh differs between machines, and a coarse head can land a few vertices short of eq. 1's
    one vertex per contact (CI: 373 contacts, 371 vertices, where this machine's mesh had room): the build
    raises the target in proportion and meshes again. Here the first mesh's contacts are counted twice, so
    it is short on every machine; the second mesh's are MuJoCo's own."""
    from mjxbite.head import build as build_module
    from mjxbite.head.surface import HeadShape, procedural_head

    calls: list[tuple[int, int]] = []  # (vertices, contacts) per mesh

    def counted_twice_at_first(model, bodies, **kw):
        contacts, bones = detect_skull_contacts(model, bodies, **kw)
        if not calls:
            contacts, bones = np.concatenate([contacts, contacts]), np.concatenate([bones, bones])
        calls.append((model.nflexvert, len(contacts)))
        return contacts, bones

    monkeypatch.setattr(build_module, "detect_skull_contacts", counted_twice_at_first)
    said: list[str] = []
    surface = procedural_head(HeadShape(grid_step_m=0.004))
    head = build_module.build_head(surface, HeadOptions(vertices=80), progress=said.append)
    (first_vertices, first_contacts), (second_vertices, _) = calls
    assert first_contacts > first_vertices and len(calls) == 2
    raised = int(np.ceil(1.25 * 80 * first_contacts / first_vertices))
    assert f"tetrahedralising to ~{raised} vertices (fTetWild)" in said
    assert any("more contacts than the" in line for line in said)
    assert head.info["nvertex"] == second_vertices and head.info["nskull_contacts"] <= second_vertices
