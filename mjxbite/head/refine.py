"""Refine a head's tetrahedra where the spoon touches (the lips, optionally the cavity), keeping its
shape, skinning and labels: ``python -m mjxbite.head refine DIR --out OUT --max-edge-mm 7``.

The lips' force falls with their element size long after a compressed block's has converged: a lip is a
flap that the spoon bends, and linear tetrahedra are too stiff in bending until several lie through the
thickness (docs/convergence.md, "A block of tissue" and "A lip is a flap"). fTetWild cannot grade a mesh
that finely at the mouth, so a built head is refined instead: longest-edge bisection of every element
with its centroid within ``radius_m`` of the lip centre (the mouth frame's origin; with ``depth_m``, of
the mouth's axis from there that far back into the cavity, where the bowl touches) until none there has
an edge longer than ``max_edge_m``. A bisected edge splits every element around it, so the mesh stays
conforming; new vertices sit on edge midpoints, so the surface keeps its facets (the shape does not
change), and the old vertices keep their indices, their skin tendons and their lip labels. The vertex
masses are shared again as the head's material says.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import asdict

import mujoco
import numpy as np

from mjxbite import __version__
from mjxbite.head.build import FLEX_NAME, BuiltHead, HeadError, SoftMaterial, cached_head, compile_model
from mjxbite.head.mass import set_vertex_masses
from mjxbite.head.tetra import TET_EDGES, TetMesh, positively_oriented, tet_quality

__all__ = ["MAX_REFINED_VERTICES", "bisect_near_mouth", "refine_mouth", "refined_head", "tet_mesh_of"]

#: A refinement that would pass this many vertices stops with an error: a bound of a few mm over a wide
#: region makes hundreds of thousands, more than any engine steps at a usable rate.
MAX_REFINED_VERTICES = 50_000
#: The bisection's version, part of a cached refinement's key: a head refined by an earlier one (whose
#: elements were split across shorter edges, making slivers) is made again, not read back.
BISECTION = 2


def tet_mesh_of(spec: mujoco.MjSpec) -> TetMesh:
    """The head's flex as a TetMesh: its vertex bodies' rest positions and its elements."""
    flex = spec.flex(FLEX_NAME)
    vertices = np.array([spec.body(name).pos for name in flex.vertbody])
    # MuJoCo orders each element's corners its own way when it compiles, and a compiled head's XML keeps
    # that order (negative volumes here): a TetMesh's elements are positive.
    return TetMesh(vertices, positively_oriented(vertices, np.asarray(flex.elem).reshape(-1, 4)))


def _distance_to_axis(points: np.ndarray, depth_m: float) -> np.ndarray:
    """Distance from the segment that runs from the lip centre ``depth_m`` back into the mouth (-x)."""
    offset = points.copy()
    offset[:, 0] -= np.clip(points[:, 0], -depth_m, 0.0)
    return np.linalg.norm(offset, axis=1)


def _longest_edges(xyz: np.ndarray, elem: np.ndarray) -> tuple[np.ndarray, ...]:
    """The mesh's edges (k, 2); each element's six edges as indices into them (m, 6); each element's
    longest edge; every edge's rank and length. Edges are ranked by (length, first vertex, second vertex):
    a total order, so that every element around an edge agrees on whether it is their longest."""
    pairs = np.sort(elem[:, TET_EDGES], axis=2).reshape(-1, 2)
    edges, of_element = np.unique(pairs, axis=0, return_inverse=True)
    of_element = of_element.reshape(-1, 6)
    length = np.linalg.norm(xyz[edges[:, 0]] - xyz[edges[:, 1]], axis=1)
    rank = np.empty(len(edges), np.int64)
    rank[np.lexsort((edges[:, 1], edges[:, 0], length))] = np.arange(len(edges))
    longest = of_element[np.arange(len(elem)), np.argmax(rank[of_element], axis=1)]
    return edges, of_element, longest, rank, length


def bisect_near_mouth(
    vertices: np.ndarray,
    tets: np.ndarray,
    *,
    max_edge_m: float,
    radius_m: float,
    depth_m: float = 0.0,
    max_vertices: int = MAX_REFINED_VERTICES,
) -> tuple[np.ndarray, np.ndarray]:
    """Longest-edge bisection of the elements within ``radius_m`` of the mouth's axis (lip centre to
    ``depth_m`` behind it, in the mouth frame) until their edges are <= ``max_edge_m``; (vertices, tets),
    the given ones first and unchanged in order.

    Every element is split across its own longest edge (Rivara's terminal-edge bisection): an edge is split
    only once it is the longest of every element around it, reached from an element that needs splitting
    along ever longer edges. Splitting an element across a shorter edge instead makes slivers (a first
    version did: minimum dihedral angle 1.7 deg against fTetWild's 8 deg)."""
    xyz = np.asarray(vertices, np.float64)
    elem = np.array(tets, np.int64)  # a copy: the caller's elements stay as they are
    while True:
        edges, of_element, longest, rank, length = _longest_edges(xyz, elem)
        near = _distance_to_axis(xyz[elem].mean(axis=1), depth_m) < radius_m
        start = longest[near & (length[longest] > max_edge_m)]
        if not len(start):
            break
        if len(xyz) > max_vertices:
            raise HeadError(
                f"refining to {1000 * max_edge_m:g} mm within {1000 * radius_m:g} mm of the mouth passes "
                f"{max_vertices:,} vertices; pass a larger --max-edge-mm or a smaller --radius-mm"
            )
        # Each edge leads to the highest-ranked longest edge among its elements: itself where it is the
        # longest of them all (terminal). Following those links ends on terminal edges, no two of which
        # share an element (an element has one longest edge), so one pass splits them all.
        by_rank = np.argsort(rank)
        lead = rank.copy()
        np.maximum.at(lead, of_element.ravel(), np.repeat(rank[longest], 6))
        lead = by_rank[lead]
        split = np.unique(start)
        while not np.array_equal(lead[split], split):
            split = np.unique(lead[split])
        mid = len(xyz) + np.arange(len(split))
        xyz = np.vstack([xyz, xyz[edges[split]].mean(axis=1)])
        midpoint_of = dict(zip(split.tolist(), mid.tolist(), strict=True))
        cut = np.flatnonzero(np.isin(longest, split))
        halves = []
        for index in cut:
            a, b = edges[longest[index]]
            tet, m = elem[index], midpoint_of[int(longest[index])]
            # Replacing one end by the midpoint keeps each half's orientation.
            halves.append(np.where(tet == a, m, tet))
            elem[index] = np.where(tet == b, m, tet)
        elem = np.vstack([elem, np.asarray(halves, np.int64).reshape(-1, 4)])
    return xyz, elem


def refine_mouth(
    head: BuiltHead, *, max_edge_m: float, radius_m: float = 0.03, depth_m: float = 0.0
) -> BuiltHead:
    """``head`` with its elements near the lips (and the mouth's axis to ``depth_m``) bisected until no
    edge there is longer than ``max_edge_m`` (module docstring); ``head.json`` records it as
    ``lip_refinement`` with the new counts and element quality."""
    for name, value, ok, must in (
        ("--max-edge-mm", max_edge_m, max_edge_m > 0, "positive"),
        ("--radius-mm", radius_m, radius_m > 0, "positive"),
        ("--depth-mm", depth_m, depth_m >= 0, "0 or more"),
    ):
        if not ok:
            raise HeadError(f"{name} {1000 * value:g} must be {must}")
    spec = head.spec()
    names = list(spec.flex(FLEX_NAME).vertbody)
    mesh = tet_mesh_of(spec)
    new_vertices, new_tets = bisect_near_mouth(
        mesh.vertices, mesh.tets, max_edge_m=max_edge_m, radius_m=radius_m, depth_m=depth_m
    )
    # The new vertex bodies go into the MJCF text after the old ones: MjSpec would append them after the
    # skull and mandible, which would put the jaw's degree of freedom among the vertices'.
    template = re.search(rf'<body name="{names[0]}" pos="[^"]*">.*?</body>', head.xml, re.S).group(0)
    template = re.sub(r"\s*<site [^>]*/>", "", template)
    bodies = "".join(
        "\n    "
        + re.sub(
            rf'<body name="{names[0]}" pos="[^"]*">',
            f'<body name="{FLEX_NAME}_{i}" pos="{x:.7g} {y:.7g} {z:.7g}">',
            template,
        )
        for i, (x, y, z) in enumerate(new_vertices[len(names) :], start=len(names))
    )
    last = re.search(rf'<body name="{names[-1]}" pos="[^"]*">.*?</body>', head.xml, re.S)
    xml = head.xml[: last.end()] + bodies + head.xml[last.end() :]
    all_names = names + [f"{FLEX_NAME}_{i}" for i in range(len(names), len(new_vertices))]
    xml = re.sub(rf'(<flex name="{FLEX_NAME}"[^>]*?) body="[^"]*"', rf'\1 body="{" ".join(all_names)}"', xml)
    xml = re.sub(
        rf'(<flex name="{FLEX_NAME}"[^>]*?) element="[^"]*"',
        rf'\1 element="{" ".join(map(str, new_tets.ravel()))}"',
        xml,
    )
    spec = mujoco.MjSpec.from_string(xml)
    material = head.info["material"]
    distribution = material.get("mass_distribution", SoftMaterial.mass_distribution)
    set_vertex_masses(spec, FLEX_NAME, material["mass_kg"], distribution)
    model = compile_model(spec)
    info = {
        **head.info,
        "nvertex": len(new_vertices),
        "ntet": len(new_tets),
        "nv": int(model.nv),
        "quality": asdict(tet_quality(TetMesh(new_vertices, new_tets))),
        "lip_refinement": {
            "radius_m": radius_m,
            "depth_m": depth_m,
            "max_edge_m": max_edge_m,
            "from_vertices": len(names),
        },
    }
    return BuiltHead(spec.to_xml(), info, head.surface)


def refined_head(head: BuiltHead, *, max_edge_m: float, depth_m: float = 0.0) -> BuiltHead:
    """``refine_mouth(head, max_edge_m=..., depth_m=...)`` (the default radius), made once per head and
    bound and kept in mjxbite's cache: a sweep's config (``head.lip_max_edge_mm``, ``refine_depth_mm``)
    names the refinement, and refining a 1,600-vertex head to 5 mm takes about a minute."""
    bound = f"{max_edge_m!r}" + (f"|{depth_m!r}" if depth_m else "")  # lips-only keys stay as they were
    key = hashlib.sha256(f"{__version__}|{BISECTION}|{bound}|{head.xml}".encode()).hexdigest()[:16]
    return cached_head(f"refined-{key}", lambda: refine_mouth(head, max_edge_m=max_edge_m, depth_m=depth_m))
