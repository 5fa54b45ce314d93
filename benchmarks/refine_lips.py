"""Refine a head folder's tetrahedra where the spoon touches (the lips, optionally the cavity), keeping its
shape, skinning and labels.

The block study of docs/convergence.md ("A block of tissue") predicts that the lips' force converges
once their elements are no larger than the spoon rim's contact patch (about 4 mm for the box spoon).
fTetWild cannot build that on this surface, so this script refines a built head instead: longest-edge
bisection of every element with its centroid within ``--radius-mm`` of the lip centre (the mouth
frame's origin; with ``--depth-mm``, of the mouth's axis from there that far back into the cavity, where
the bowl touches) until none there has an edge longer than ``--max-edge-mm``. A bisected edge splits
every element around it, so the mesh stays conforming; new vertices sit on edge midpoints, so the
surface keeps its facets (the shape does not change), and the old vertices keep their indices, their
skin tendons and their lip labels. The vertex masses are shared again as the head's material says.

    python benchmarks/refine_lips.py .convheads/v366 .convheads/v366lip7 --max-edge-mm 7
    python benchmarks/refine_lips.py .convheads/v366 .convheads/v366cav10 --max-edge-mm 10 --depth-mm 80
"""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import mujoco
import numpy as np

from mjxbite.head.build import FLEX_NAME, BuiltHead, SoftMaterial, compile_model, load_head, write_head
from mjxbite.head.mass import set_vertex_masses
from mjxbite.head.tetra import TET_EDGES


def _distance_to_axis(points: np.ndarray, depth_m: float) -> np.ndarray:
    """Distance from the segment that runs from the lip centre ``depth_m`` back into the mouth (-x)."""
    offset = points.copy()
    offset[:, 0] -= np.clip(points[:, 0], -depth_m, 0.0)
    return np.linalg.norm(offset, axis=1)


def bisect_region(
    vertices: np.ndarray, tets: np.ndarray, depth_m: float, radius_m: float, max_edge_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """Longest-edge bisection of the elements within ``radius_m`` of the mouth's axis (lip centre to
    ``depth_m`` behind it) until their edges are <= ``max_edge_m``."""
    verts = [tuple(v) for v in vertices]
    tets = [list(t) for t in tets]
    while True:
        xyz = np.asarray(verts)
        elem = np.asarray(tets)
        near = _distance_to_axis(xyz[elem].mean(axis=1), depth_m) < radius_m
        edges = np.sort(elem[near][:, TET_EDGES].reshape(-1, 2), axis=1)
        if not len(edges):
            break
        length = np.linalg.norm(xyz[edges[:, 0]] - xyz[edges[:, 1]], axis=1)
        if length.max() <= max_edge_m:
            break
        # One pass splits the longest edges that share no element, longest first.
        order = np.argsort(-length)
        touched: set[int] = set()
        around: dict[tuple[int, int], list[int]] = {}
        for index, tet in enumerate(tets):
            for a, b in TET_EDGES:
                around.setdefault(tuple(sorted((tet[a], tet[b]))), []).append(index)
        for a, b in edges[order][length[order] > max_edge_m]:
            owners = around[(int(a), int(b))]
            if touched.intersection(owners):
                continue
            touched.update(owners)
            mid = len(verts)
            verts.append(tuple((xyz[a] + xyz[b]) / 2))
            for index in owners:
                tet = tets[index]
                # Replacing one end by the midpoint keeps each half's orientation.
                tets[index] = [mid if v == b else v for v in tet]
                tets.append([mid if v == a else v for v in tet])
    return np.asarray(verts), np.asarray(tets)


def refine_head(head: BuiltHead, radius_m: float, max_edge_m: float, depth_m: float = 0.0) -> BuiltHead:
    """``head`` with its elements near the lips (and the mouth's axis to ``depth_m``) bisected (module
    docstring)."""
    spec = head.spec()
    flex = spec.flex(FLEX_NAME)
    names = list(flex.vertbody)
    vertices = np.array([spec.body(name).pos for name in names])
    tets = np.asarray(flex.elem).reshape(-1, 4)
    new_vertices, new_tets = bisect_region(vertices, tets, depth_m, radius_m, max_edge_m)
    # The new vertex bodies go into the MJCF text after the old ones: MjSpec would append them after the
    # skull and mandible, which would put the jaw's degree of freedom among the vertices'.
    template = re.search(rf'<body name="{names[0]}" pos="[^"]*">.*?</body>', head.xml, re.S).group(0)
    template = re.sub(r"\s*<site [^>]*/>", "", template)
    bodies = "".join(
        "\n    "
        + re.sub(
            rf'<body name="{names[0]}" pos="[^"]*">',
            f'<body name="head_{i}" pos="{x:.7g} {y:.7g} {z:.7g}">',
            template,
        )
        for i, (x, y, z) in enumerate(new_vertices[len(names) :], start=len(names))
    )
    last = re.search(rf'<body name="{names[-1]}" pos="[^"]*">.*?</body>', head.xml, re.S)
    xml = head.xml[: last.end()] + bodies + head.xml[last.end() :]
    all_names = names + [f"head_{i}" for i in range(len(names), len(new_vertices))]
    xml = re.sub(r'(<flex name="head"[^>]*?) body="[^"]*"', rf'\1 body="{" ".join(all_names)}"', xml)
    xml = re.sub(
        r'(<flex name="head"[^>]*?) element="[^"]*"',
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
        "lip_refinement": {
            "radius_m": radius_m,
            "depth_m": depth_m,
            "max_edge_m": max_edge_m,
            "from_vertices": len(names),
        },
    }
    return BuiltHead(spec.to_xml(), info)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("source", type=Path, help="head folder to refine")
    parser.add_argument("out", type=Path, help="head folder to write")
    parser.add_argument("--max-edge-mm", type=float, default=6.0)
    parser.add_argument("--radius-mm", type=float, default=30.0, help="around the lip centre (or the axis)")
    parser.add_argument(
        "--depth-mm",
        type=float,
        default=0.0,
        help="refine along the mouth's axis this far behind the lips too (where the bowl touches the cavity)",
    )
    args = parser.parse_args(argv)
    head = refine_head(
        load_head(args.source), args.radius_mm * 1e-3, args.max_edge_mm * 1e-3, args.depth_mm * 1e-3
    )
    write_head(head, args.out)
    print(f"{args.out}: {head.info['nvertex']} vertices, {head.info['ntet']} elements")
    print(json.dumps(head.info["lip_refinement"]))


if __name__ == "__main__":
    main()
