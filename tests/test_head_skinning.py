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
    # Target 100, not 80: from 80 the second mesh's target (~200-226) is where fTetWild 0.2.3 can run for
    # minutes in its edge swapping on this surface (seen in CI and here, 2026-12-17); from 100 it is ~270.
    head = build_module.build_head(surface, HeadOptions(vertices=100), progress=said.append)
    (first_vertices, first_contacts), (second_vertices, _) = calls
    assert first_contacts > first_vertices and len(calls) == 2
    raised = int(np.ceil(1.25 * 100 * first_contacts / first_vertices))
    assert f"tetrahedralising to ~{raised} vertices (fTetWild)" in said
    assert any("more contacts than the" in line for line in said)
    assert head.info["nvertex"] == second_vertices and head.info["nskull_contacts"] <= second_vertices


# --- the footprint rule ---------------------------------------------------------------------------------


def _one_tet() -> TetMesh:
    return TetMesh(
        np.array([[0, 0, 0], [0.01, 0, 0], [0, 0.01, 0], [0, 0, 0.01]], float), np.array([[0, 1, 2, 3]])
    )


def test_footprint_shares_each_triangle_among_its_elements_corners_by_barycentric_weight():
    from mjxbite.head.skinning import footprint_ties

    tets = _one_tet()
    centres = np.array(
        [
            [0.0, 0.0, 0.0],  # on corner 0: all of it there
            [0.0025, 0.0025, 0.0025],  # the centroid: a quarter to each corner
            [0.02, 0.0, 0.0],  # outside the tissue: ties nothing
            [0.005, 0.0, 0.0],  # half way along edge 0-1, another bone
        ]
    )
    areas = np.array([1.0, 2.0, 5.0, 4.0])
    bones = np.array([7, 7, 7, 9])
    vertex, bone, held, inside = footprint_ties(centres, areas, bones, tets)
    assert inside == 3
    got = {(int(b), int(v)): h for v, b, h in zip(vertex, bone, held, strict=True)}
    assert got == pytest.approx(
        {(7, 0): 1.5, (7, 1): 0.5, (7, 2): 0.5, (7, 3): 0.5, (9, 0): 2.0, (9, 1): 2.0}
    )
    assert held.sum() == pytest.approx(7.0)  # every area inside is held, none twice


def test_footprint_shares_keep_the_necks_reference_share_and_each_bones_total():
    from mjxbite.head.skinning import REFERENCE_NECK_TIES, REFERENCE_TENDONS, footprint_shares

    bodies = np.array([1, 1, 1, 2, 2, 1, 1])
    areas = np.array([1.0, 3.0, 0.0, 2.0, 2.0, 0.0, 0.0])
    neck = np.array([False, False, False, False, False, True, True])
    shares = footprint_shares(bodies, areas, neck, skull_body=1)
    neck_share = REFERENCE_NECK_TIES / REFERENCE_TENDONS["skull"]
    np.testing.assert_allclose(shares[neck], neck_share / 2)
    np.testing.assert_allclose(shares[:3], (1 - neck_share) * np.array([0.25, 0.75, 0.0]))
    np.testing.assert_allclose(shares[3:5], 0.5)
    assert shares[bodies == 1].sum() == pytest.approx(1.0) and shares[bodies == 2].sum() == pytest.approx(1.0)


@pytest.fixture(scope="module")
def coarse_build(procedural_surface):
    from mjxbite.head.build import build_head

    return build_head(procedural_surface, HeadOptions(vertices=150))


def _ties(head) -> tuple[list[tuple[str, str]], np.ndarray]:
    """Each skin tie's (vertex body, bone), sorted, and its anchor's position on the bone."""
    spec = head.spec()
    rows = sorted(
        (spec.site(t.name).parent.name, spec.site("anchor_" + t.name[5:]).parent.name, t.name[5:])
        for t in spec.tendons
        if t.name.startswith("skin_")
    )
    return [r[:2] for r in rows], np.array([spec.site("anchor_" + r[2]).pos for r in rows])


def test_reskin_by_contacts_gives_a_builds_own_ties_again(coarse_build, procedural_surface):
    """Reskinning keeps the mesh and only makes the ties again: by the rule the head was built with, the
    same ties (vertex, bone, anchor) come back, so a comparison of rules on one build is the rules'."""
    from mjxbite.head.reskin import reskin_head

    again = reskin_head(coarse_build, "contacts", surface=procedural_surface.mesh)
    (pairs, anchors), (built_pairs, built_anchors) = _ties(again), _ties(coarse_build)
    assert pairs == built_pairs
    np.testing.assert_allclose(anchors, built_anchors, atol=1e-6)  # MJCF's 6 significant digits
    for key in ("ntendon", "ntendon_mandible", "nneck_anchors", "nskull_contacts"):
        assert again.info[key] == coarse_build.info[key], key
    assert again.info["reskinned_from"] == "contacts"


def _stiffness_by_bone(head) -> tuple[dict[str, float], dict[str, float]]:
    """Each bone's total tendon stiffness, and the share of the mandible's within 30 mm of the lip centre."""
    model = head.spec().compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    total: dict[str, float] = {}
    near_lips = 0.0
    for t in range(model.ntendon):
        k = model.tendon(t).name[5:]
        bone = model.body(model.site_bodyid[model.site("anchor_" + k).id]).name
        total[bone] = total.get(bone, 0.0) + model.tendon_stiffness[t]
        if bone == "mandible" and np.linalg.norm(data.site_xpos[model.site("skin_" + k).id]) < 0.03:
            near_lips += model.tendon_stiffness[t]
    return total, {"mandible_near_lips": near_lips / total["mandible"]}


def test_footprint_ties_the_same_bone_area_on_any_mesh_of_a_surface_and_keeps_the_jaws_grip_off_the_lips():
    """The contacts rule's injective map reaches the lower lip where contacts crowd: 7% of the shipped
    head's mandible stiffness holds tissue within 30 mm of the lip centre, about 30 mm in front of the
    chin. The footprint ties the bone's own surface: the same area on two meshes of one surface (the
    shipped head, and the same head with its lips refined: other elements, other vertices), each bone's
    total kept, and the jaw's grip where the bone is. (Builds of one decimated surface tie the same area
    to 0.1%: docs/convergence.md, "Skinning by footprint"; fTetWild's output surface itself moves at
    150 vertices, so two such builds can differ by several per cent.)"""
    from mjxbite.head.refine import refine_mouth
    from mjxbite.head.reskin import reskin_head
    from mjxbite.head.skinning import REFERENCE_TENDONS

    shipped = default_head()
    refined = refine_mouth(shipped, max_edge_m=0.007)
    footprints = [reskin_head(head, "footprint") for head in (shipped, refined)]
    areas = [fp.info["footprint_area_m2"] for fp in footprints]
    for bone in ("skull", "mandible"):
        assert areas[0][bone] == pytest.approx(areas[1][bone], rel=0.005), bone
    assert 0.008 < areas[0]["mandible"] < 0.016  # ~100-120 cm2 of the procedural mandible lies in tissue
    for fp in footprints:
        total, _ = _stiffness_by_bone(fp)
        for bone, n in REFERENCE_TENDONS.items():
            assert total[bone] == pytest.approx(500.0 * n, rel=1e-5), bone  # MJCF: 6 digits a tendon
        assert fp.info["skinning"] == "footprint" and fp.info["reskinned_from"] == "contacts"
    assert _stiffness_by_bone(shipped)[1]["mandible_near_lips"] > 0.05
    assert _stiffness_by_bone(footprints[0])[1]["mandible_near_lips"] < 0.02


def test_setting_the_tendon_material_again_keeps_the_footprints_shares(coarse_build):
    from mjxbite.head.reskin import reskin_head
    from mjxbite.head.skinning import REFERENCE_TENDONS, TendonMaterial, set_tendon_material

    spec = reskin_head(coarse_build, "footprint").spec()
    before = spec.compile().tendon_stiffness.copy()
    assert before.max() > 5 * before.min()  # the shares differ by area, not one per tie
    set_tendon_material(spec, TendonMaterial(stiffness_n_per_m=1000.0, damping_ns_per_m=4.0))
    model = spec.compile()
    np.testing.assert_allclose(model.tendon_stiffness, 2.0 * before, rtol=1e-5)  # MJCF: 6 digits
    np.testing.assert_allclose(model.tendon_damping, 4.0 * model.tendon_stiffness / 1000.0, rtol=1e-5)
    assert model.tendon_stiffness.sum() == pytest.approx(1000.0 * sum(REFERENCE_TENDONS.values()), rel=1e-5)
    flat = set_tendon_material(spec, TendonMaterial(normalisation="per_tendon"))
    assert set(flat.values()) == {1.0} and np.all(spec.compile().tendon_stiffness == 500.0)


def test_a_config_skins_its_head_again_and_the_cli_reskins_a_folder(tmp_path, capsys):
    from mjxbite.config import ConfigError, default_config, with_overrides
    from mjxbite.head.__main__ import main
    from mjxbite.head.build import SHIPPED_DEFAULT_DIR, load_head
    from mjxbite.scene import head_from_config

    head = head_from_config(with_overrides(default_config(), {"head.skinning": "footprint"}))
    assert head.info["skinning"] == "footprint" and head.info["ntendon"] != default_head().info["ntendon"]
    assert head_from_config(with_overrides(default_config(), {"head.skinning": "contacts"})).xml == (
        head_from_config(default_config()).xml
    )  # the shipped head is a contacts build: kept as it is
    with pytest.raises(ConfigError, match="'head.skinning' must be one of"):
        with_overrides(default_config(), {"head.skinning": "area"})
    out = tmp_path / "fp"
    assert main(["reskin", str(SHIPPED_DEFAULT_DIR), "--out", str(out), "--skinning", "footprint"]) == 0
    assert "skinned" in capsys.readouterr().out
    written = load_head(out)
    assert (
        written.info["skinning"] == "footprint"
        and (out / "surface.stl").is_file() == (SHIPPED_DEFAULT_DIR / "surface.stl").is_file()
    )
    assert written.info["ntendon"] == head.info["ntendon"]
    assert main(["reskin", str(out), "--out", str(out), "--skinning", "contacts"]) == 2
    assert "the head being skinned again" in capsys.readouterr().err


def test_the_shipped_mesh_skinned_by_footprint_passes_the_head_check():
    """Tied where the bone is, the lower lip follows the jaw through the tissue: the lips still part well
    past the check's bound through the jaw cycle (16.8 mm on this machine, against 26.5 mm tied by
    contacts) and the head rests under gravity within it (docs/head-model.md, "Skinning rules")."""
    from mjxbite.head import MIN_LIP_OPENING_M, check_head
    from mjxbite.head.reskin import reskinned_head

    result = check_head(reskinned_head(default_head(), "footprint"))
    assert result.ok, result.failures()
    assert result.lip_gap_open_m - result.lip_gap_closed_m > 2 * MIN_LIP_OPENING_M
    assert result.crushed_in_cycle == 0 and result.inverted_elements == 0
