"""Indentation of a block of the head's tissue: does a contact force converge as the tet mesh is refined?

The head's soft-tissue force falls by about half per halving of the element size (docs/convergence.md)
wherever the lips close on an edge or a thin capsule, and converges where a flat face presses. This
study takes the head out of it: a block of the head's tissue (E, nu, density, damping, flex radius and
energy as the shipped head; bottom face pinned, no gravity) meshed with a structured grid of tetrahedra
at element size h, indented to a fixed depth by a rigid indenter on a mocap body, with near-rigid
contacts (the tissue alone; ``--contact spoon`` for the spoon's). The force at rest is the sum of the
normal forces of every indenter-block contact.

    python benchmarks/indentation.py --sizes-mm 8,4,2,1.33 --offsets 0,0.5 --out indentation.csv
    python benchmarks/indentation.py --contact spoon --sizes-mm 8,4,2

A wide capsule's force converges at coarse h; a narrow one's falls with h until the elements resolve
its contact patch (``Indenter.contact_half_width_m``). The flat punch's sharp edges cut into the mesh,
and the sphere, a contact in three dimensions, needs a block wider along y than the default 8 mm:
neither is in the default set.
"""

from __future__ import annotations

import argparse
import csv
import itertools
import time
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from mjxbite.head.build import ELASTIC3D, FLEX_RADIUS_M, TISSUE_FRICTION, ElasticModel, SoftMaterial
from mjxbite.head.tetra import signed_volumes
from mjxbite.spoon import SPOON_FRICTION

#: The shipped head's tissue: 5 kg over 4.418 litres of tetrahedra.
DENSITY_KG_M3 = 1132.0

#: Kuhn's split of the unit cube into six tetrahedra along its main diagonal (corner index = x + 2y + 4z);
#: every cube split the same way makes a conforming mesh.
_KUHN = ((0, 1, 3, 7), (0, 1, 5, 7), (0, 2, 3, 7), (0, 2, 6, 7), (0, 4, 5, 7), (0, 4, 6, 7))


@dataclass(frozen=True)
class Indenter:
    """A rigid indenter: a capsule lying along y (a lip on a rim), a sphere, or a flat punch."""

    name: str
    kind: str  # "capsule" | "sphere" | "flat"
    size_m: float  # radius (capsule, sphere) or half-width in x (flat)

    def contact_half_width_m(self, depth_m: float) -> float:
        """Half-width of the contact patch by geometry alone (the flat punch's is its own; a capsule or
        sphere pressed deeper than its radius touches across its whole diameter)."""
        if self.kind == "flat" or depth_m >= self.size_m:
            return self.size_m
        return float(np.sqrt(2 * self.size_m * depth_m - depth_m**2))


INDENTERS = {
    "capsule25": Indenter("capsule25", "capsule", 0.025),
    "flat": Indenter("flat", "flat", 0.010),
    "capsule2": Indenter("capsule2", "capsule", 0.002),
    "capsule5": Indenter("capsule5", "capsule", 0.005),
    "sphere5": Indenter("sphere5", "sphere", 0.005),
}


#: Where the block is held: its bottom face (indentation: the tissue under the contact is compressed),
#: or its -x end face (a flap, as a lip stands off the jaw: the load near the free end bends it).
SUPPORTS = ("bottom", "end")
#: How far from the free end a flap is pressed.
FLAP_LOAD_FROM_END_M = 0.004


@dataclass(frozen=True)
class Block:
    """The tissue block: size (x, y, z) in metres, element size in metres, and where it is held."""

    #: Thin along the capsules' axis (y): a line contact is the same along it, and a thin slab keeps the
    #: fine meshes small enough for Newton on a CPU.
    size_m: tuple[float, float, float] = (0.040, 0.008, 0.016)
    element_m: float = 0.005
    support: str = "bottom"

    def load_x_m(self) -> float:
        """Where the indenter presses along x: the centre, or near a flap's free end."""
        return self.size_m[0] / 2 - FLAP_LOAD_FROM_END_M if self.support == "end" else 0.0

    def grid(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Vertices (top face at z = 0), tetrahedra, and the indices of the pinned face."""
        counts = [max(1, round(s / self.element_m)) for s in self.size_m]
        axes = [np.linspace(-s / 2, s / 2, n + 1) for s, n in zip(self.size_m[:2], counts[:2], strict=True)]
        axes.append(np.linspace(-self.size_m[2], 0.0, counts[2] + 1))
        nx, ny, nz = (n + 1 for n in counts)
        xyz = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        index = np.arange(nx * ny * nz).reshape(nx, ny, nz)
        tets = []
        for i, j, k in itertools.product(*(range(n) for n in counts)):
            corner = [index[i + c % 2, j + (c // 2) % 2, k + c // 4] for c in range(8)]
            tets.extend([corner[a] for a in tet] for tet in _KUHN)
        tets = np.array(tets)
        # MuJoCo's flex elements run the other way round from a TetMesh's (the shipped head's all do).
        positive = signed_volumes(xyz, tets) > 0
        tets[positive] = tets[positive][:, [0, 2, 1, 3]]
        return xyz, tets, (index[0, :, :] if self.support == "end" else index[:, :, 0]).ravel()


#: Contact parameters: the spoon's (MuJoCo's defaults), or near-rigid. A MuJoCo contact is a spring whose
#: stiffness scales with the effective mass of what it touches, so on a fine mesh of light vertices the
#: spoon's contacts are soft; "hard" takes that compliance out of the measurement (priority: its
#: solref and solimp are not mixed with the flex's).
CONTACTS = {
    "spoon": "",
    "hard": 'priority="1" solref="0.004 1" solimp="0.99 0.999 0.0001"',
}


def model_xml(
    block: Block,
    indenter: Indenter,
    material: SoftMaterial,
    timestep_s: float,
    contact: str = "hard",
    offset_m: float = 0.0,
) -> str:
    """The block and the indenter (its lowest point 0.5 mm above the top face, ``offset_m`` off where
    the block is loaded in x) as MJCF."""
    xyz, tets, pinned = block.grid()
    volume = np.prod(block.size_m)
    geom = {
        "capsule": f'type="capsule" size="{indenter.size_m}" fromto="0 -0.05 0 0 0.05 0"',
        "sphere": f'type="sphere" size="{indenter.size_m}"',
        "flat": f'type="box" size="{indenter.size_m} 0.05 0.005"',
    }[indenter.kind]
    lowest = indenter.size_m if indenter.kind != "flat" else 0.005
    friction = " ".join(map(str, SPOON_FRICTION))
    return f"""<mujoco model="indentation">
  <option timestep="{timestep_s}" integrator="discrete" solver="Newton" iterations="200" tolerance="1e-8"
          gravity="0 0 0"/>
  <worldbody>
    <body name="indenter" mocap="true" pos="{block.load_x_m() + offset_m} 0 {lowest + 0.0005}">
      <geom name="indenter" {geom} condim="3" friction="{friction}" {CONTACTS[contact]}/>
    </body>
    <flexcomp name="block" type="direct" dim="3" dof="full" radius="{FLEX_RADIUS_M}"
              mass="{DENSITY_KG_M3 * volume}" point="{" ".join(f"{x:.7g}" for x in xyz.ravel())}"
              element="{" ".join(map(str, tets.ravel()))}">
      <elasticity young="{material.young_pa}" poisson="{material.poisson}" damping="{material.damping}"/>
      <contact condim="3" friction="{TISSUE_FRICTION}" selfcollide="none"/>
      <edge equality="false"/>
      <pin id="{" ".join(map(str, pinned))}"/>
    </flexcomp>
  </worldbody>
</mujoco>"""


@dataclass(frozen=True)
class Indentation:
    """One run's result: the force at rest and what the mesh made of the contact."""

    indenter: str
    support: str
    element_mm: float
    offset_mm: float
    energy: str
    contact: str
    vertices: int
    contacts: int
    force_n: float
    force_spread_n: float
    surface_depth_mm: float
    timestep_ms: float
    warnings: int
    wall_s: float


def indent(
    block: Block,
    indenter: Indenter,
    depth_m: float,
    energy: ElasticModel = ElasticModel.STVK,
    timestep_s: float = 1e-3,
    speed_m_s: float = 0.02,
    hold_s: float = 0.4,
    contact: str = "hard",
    offset_m: float = 0.0,
) -> Indentation:
    """Press ``indenter`` ``depth_m`` into ``block`` at ``speed_m_s``, hold, and read the force at rest.

    The force is the mean over the last 0.1 s of the hold; its spread (max - min there) says whether the
    block had come to rest. The surface depth is how far the top face went down under the indenter: the
    depth less what the contacts let through.
    """
    spec = mujoco.MjSpec.from_string(
        model_xml(block, indenter, SoftMaterial(), timestep_s, contact, offset_m)
    )
    spec.flex("block").elastic3d = ELASTIC3D[energy]
    model = spec.compile()
    data = mujoco.MjData(model)
    start_z = float(model.body_pos[model.body("indenter").id][2])
    travel_s = (depth_m + 0.0005) / speed_m_s
    nstep = int(round((travel_s + hold_s) / timestep_s))
    tail = max(1, int(round(0.1 / timestep_s)))
    forces = np.zeros(tail)
    mujoco.mj_forward(model, data)
    top = data.flexvert_xpos[:, 2] > -1e-9
    wrench = np.zeros(6)
    began = time.perf_counter()
    for step in range(nstep):
        t = (step + 1) * timestep_s
        data.mocap_pos[0, 2] = start_z - speed_m_s * min(t, travel_s)
        mujoco.mj_step(model, data)
        if step >= nstep - tail:
            total = 0.0
            for c in range(data.ncon):
                mujoco.mj_contactForce(model, data, c, wrench)
                total += wrench[0]
            forces[step - (nstep - tail)] = total
    if not np.isfinite(data.qpos).all():
        raise RuntimeError(f"{indenter.name} at h {block.element_m * 1e3:g} mm diverged")
    return Indentation(
        indenter=indenter.name,
        support=block.support,
        element_mm=block.element_m * 1e3,
        offset_mm=offset_m * 1e3,
        energy=str(energy),
        contact=contact,
        vertices=model.flex_vertnum[0],
        contacts=int(data.ncon),
        force_n=float(forces.mean()),
        force_spread_n=float(forces.max() - forces.min()),
        surface_depth_mm=float(-data.flexvert_xpos[top, 2].min() * 1e3),
        timestep_ms=timestep_s * 1e3,
        warnings=int(sum(w.number for w in data.warning)),
        wall_s=time.perf_counter() - began,
    )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--indenters", default="capsule25,capsule5,capsule2", help=f"of {', '.join(INDENTERS)}"
    )
    parser.add_argument("--sizes-mm", default="8,4,2", help="element sizes, coarse to fine")
    parser.add_argument("--depth-mm", type=float, default=3.0)
    parser.add_argument("--support", default="bottom", choices=SUPPORTS, help="the face that is pinned")
    parser.add_argument("--block-mm", default="40,8,16", help="the block's size x,y,z")
    parser.add_argument("--energy", default="stvk", choices=[str(e) for e in ElasticModel])
    parser.add_argument("--contact", default="hard", choices=list(CONTACTS))
    parser.add_argument("--timestep", type=float, default=1e-3)
    parser.add_argument("--hold-s", type=float, default=0.4, help="hold at depth before the force is read")
    parser.add_argument(
        "--offsets",
        default="0",
        help="indenter positions off the block's centre, in elements: where a coarse mesh's vertices fall "
        "under the contact changes its force (0,0.5 measures that spread)",
    )
    parser.add_argument("--out", type=Path, help="CSV to append each run to")
    args = parser.parse_args(argv)
    depth_m = args.depth_mm * 1e-3
    block_m = tuple(float(x) * 1e-3 for x in args.block_mm.split(","))
    if len(block_m) != 3:
        parser.error(f"--block-mm {args.block_mm!r}: give the block's x,y,z size in mm")
    fields = ["depth_mm", "block_mm", *Indentation.__dataclass_fields__]
    for name in args.indenters.split(","):
        indenter = INDENTERS[name]
        previous = None
        for size in (float(s) * 1e-3 for s in args.sizes_mm.split(",")):
            # The M+K solve of the discrete integrator needs a smaller step as the elements shrink.
            timestep = args.timestep * min(1.0, size / 0.004)
            results = [
                indent(
                    Block(block_m, size, args.support),
                    indenter,
                    depth_m,
                    ElasticModel(args.energy),
                    timestep,
                    hold_s=args.hold_s,
                    contact=args.contact,
                    offset_m=float(offset) * size,
                )
                for offset in args.offsets.split(",")
            ]
            forces = [r.force_n for r in results]
            mean = float(np.mean(forces))
            ratio = f"  x{mean / previous:.2f}" if previous else ""
            previous = mean
            print(
                f"{name:9s} h {size * 1e3:5.2f} mm  {results[0].vertices:6d} v  "
                f"{'/'.join(str(r.contacts) for r in results)} contacts  {mean:7.3f} N "
                f"({' / '.join(f'{f:.3f}' for f in forces)}){ratio}  "
                f"patch half-width {indenter.contact_half_width_m(depth_m + FLEX_RADIUS_M) * 1e3:.1f} mm  "
                f"warnings {sum(r.warnings for r in results)}  {sum(r.wall_s for r in results):.0f} s",
                flush=True,
            )
            if args.out:
                new = not args.out.exists()
                with args.out.open("a", newline="") as fh:
                    writer = csv.DictWriter(fh, fieldnames=fields)
                    if new:
                        writer.writeheader()
                    writer.writerows(
                        {"depth_mm": args.depth_mm, "block_mm": args.block_mm, **r.__dict__} for r in results
                    )


if __name__ == "__main__":
    main()
