"""How the head's mass is shared among its vertices (mjxbite.head.mass), on small meshes and the shipped head."""

from __future__ import annotations

from dataclasses import replace

import mujoco
import numpy as np
import pytest

from mjxbite.head import FLEX_NAME, HeadError, check_head
from mjxbite.head.build import SoftMaterial
from mjxbite.head.mass import MIN_VOLUME_MASS_SHARE, vertex_mass_weights
from mjxbite.head.material import with_material
from mjxbite.head.skinning import TendonMaterial

#: Two tetrahedra sharing the face (0, 1, 2): the second is 9x the volume of the first.
TWO_TETS_VERTICES = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, -9]], float)
TWO_TETS = np.array([[0, 1, 2, 3], [0, 2, 1, 4]])


def test_even_gives_every_vertex_the_same_share():
    weights = vertex_mass_weights(TWO_TETS_VERTICES, TWO_TETS, "even")
    assert weights == pytest.approx(np.full(5, 0.2))


def test_volume_lumps_a_quarter_of_each_element_on_its_vertices():
    weights = vertex_mass_weights(TWO_TETS_VERTICES, TWO_TETS, "volume")
    small, large = 1.0 / 6.0, 9.0 / 6.0
    lumped = np.array([small + large, small + large, small + large, small, large]) / 4.0
    assert weights.sum() == pytest.approx(1.0)
    assert weights == pytest.approx(lumped / lumped.sum())
    assert weights[4] == pytest.approx(9 * weights[3])  # the big element's tip against the small one's


def test_volume_floors_a_vertex_that_only_slivers_touch():
    # Vertex 4 sits almost in the plane of face (0, 1, 2): its element has next to no volume.
    vertices = TWO_TETS_VERTICES.copy()
    vertices[4] = [0.3, 0.3, -1e-9]
    weights = vertex_mass_weights(vertices, TWO_TETS, "volume")
    assert weights.sum() == pytest.approx(1.0)
    # The floor is on the share before renormalising, which the floor itself raises by ~1% here.
    assert weights[4] / weights.mean() == pytest.approx(MIN_VOLUME_MASS_SHARE, rel=0.02)


def test_unknown_distribution_names_the_choices():
    with pytest.raises(ValueError, match="'bogus'.*even, volume"):
        vertex_mass_weights(TWO_TETS_VERTICES, TWO_TETS, "bogus")
    with pytest.raises(HeadError, match="unknown mass distribution 'lumped'"):
        SoftMaterial(mass_distribution="lumped")


@pytest.fixture(scope="module")
def volume_head(head):
    return with_material(head, replace(SoftMaterial(), mass_distribution="volume"), TendonMaterial())


def test_volume_head_keeps_the_total_mass_and_moves_it_inward(volume_head, head):
    model = volume_head.spec().compile()
    even = head.spec().compile()
    vertex = [model.body(f"{FLEX_NAME}_{i}").id for i in range(volume_head.info["nvertex"])]
    assert model.body_mass[vertex].sum() == pytest.approx(5.0)
    assert np.ptp(even.body_mass[vertex]) == pytest.approx(0.0, abs=1e-9)  # the paper's even share
    assert model.body_mass[vertex].min() > 0.0
    # The lip vertices (surface, small elements) get less than the even share.
    lips = np.array(vertex)[volume_head.info["upper_lip_vertices"] + volume_head.info["lower_lip_vertices"]]
    assert model.body_mass[lips].mean() < 5.0 / len(vertex)
    assert volume_head.info["material"]["mass_distribution"] == "volume"


def test_volume_head_is_stable_and_sags_less_than_even(volume_head, head_check):
    volume, even = check_head(volume_head), head_check
    assert volume.ok and volume.warnings == {}
    assert volume.rest_sag_m < even.rest_sag_m  # measured 2.1 mm against 4.9 mm
    data = mujoco.MjData(volume_head.spec().compile())
    assert np.isfinite(data.qpos).all()
