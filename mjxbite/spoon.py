"""The spoons a scene can hold, built from primitive geoms only, one entry per :class:`SpoonKind`.

Every spoon lives in the spoon frame of ``docs/design.md``: origin at the tip of the bowl, +x from the
handle to the tip (the bowl lies at x < 0), +z out of the concave side. Only primitives are used because
MuJoCo Warp's flex collider takes primitives, and capsules and spheres against tetrahedra analytically on
both engines (``docs/spoon.md``). The spoon's mass and inertia are given explicitly by the scene
(:meth:`Spoon.length_m`, :attr:`Spoon.mass_kg`): geom-derived inertia would weigh the geoms as solid steel.

- ``box``: the original spoon, a solid 60 x 40 x 10 mm box bowl with a capsule tip on a straight 4 mm
  capsule handle. Its bowl's side edges are sharp.
- ``soup``: an oval soup (dessert) spoon, a shallow doubly curved shell bowl of 60 x 40 mm whose rim is a
  chain of 2 mm capsules, a thin neck rising from the bowl's back to a 4 mm handle; no sharp edge anywhere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import mujoco
import numpy as np

from mjxbite.types import SpoonKind

__all__ = ["SPOONS", "SPOON_FRICTION", "BoxSpoon", "ShellSpoon", "Spoon", "spoon_for"]

#: What every spoon geom shares: it collides with head and skull (the bits the scene passes), condim 3,
#: the friction of polished steel on wet skin.
SPOON_FRICTION = [0.4, 0.005, 0.0001]
_STEEL = [0.75, 0.77, 0.8, 1.0]


class Spoon(Protocol):
    """A spoon shape: its geoms, its overall length (handle end to tip) and its mass."""

    mass_kg: float

    @property
    def length_m(self) -> float: ...

    def add_geoms(self, body: mujoco.MjsBody, contype: int) -> None:
        """Add the spoon's geoms to ``body`` (in the spoon frame), colliding with ``contype`` bits."""
        ...


def _capsule(
    body: mujoco.MjsBody, name: str, radius: float, a: np.ndarray, b: np.ndarray, contype: int
) -> None:
    body.add_geom(
        name=name,
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        size=[radius, 0, 0],
        fromto=[*map(float, a), *map(float, b)],
        contype=contype,
        conaffinity=contype,
        condim=3,
        friction=SPOON_FRICTION,
        rgba=_STEEL,
    )


@dataclass(frozen=True)
class BoxSpoon:
    """A teaspoon-like feeding spoon: 60 x 40 x 10 mm box bowl on a straight handle, ~30 g of steel."""

    bowl_length_m: float = 0.060
    bowl_width_m: float = 0.040
    bowl_depth_m: float = 0.010
    handle_length_m: float = 0.120
    handle_radius_m: float = 0.004
    mass_kg: float = 0.030

    @property
    def length_m(self) -> float:
        return self.bowl_length_m + self.handle_length_m

    def add_geoms(self, body: mujoco.MjsBody, contype: int) -> None:
        """Bowl as a box with a rounded (capsule) tip, handle as a capsule."""
        half_w = self.bowl_width_m / 2
        half_d = self.bowl_depth_m / 2
        tip_r = half_d
        box_len = self.bowl_length_m - tip_r
        body.add_geom(
            name="spoon_bowl",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[box_len / 2, half_w, half_d],
            pos=[-tip_r - box_len / 2, 0, 0],
            contype=contype,
            conaffinity=contype,
            condim=3,
            friction=SPOON_FRICTION,
            rgba=_STEEL,
        )
        rim_ends = np.array([[-tip_r, -half_w + tip_r, 0], [-tip_r, half_w - tip_r, 0]])
        _capsule(body, "spoon_rim", tip_r, rim_ends[0], rim_ends[1], contype)
        start = -self.bowl_length_m
        handle_ends = np.array([[start, 0, 0], [start - self.handle_length_m, 0, 0]])
        _capsule(body, "spoon_handle", self.handle_radius_m, handle_ends[0], handle_ends[1], contype)


@dataclass(frozen=True)
class ShellSpoon:
    """An oval soup spoon: a shallow shell bowl with a rounded rim, a thin neck and a handle (~30 g).

    The bowl's outline is an ellipse of ``bowl_length_m`` x ``bowl_width_m``; its overall height (the
    shell's underside to the rim's top) is ``bowl_depth_m``, centred on the spoon axis as the box bowl
    is. The rim is a closed chain of ``rim_segments`` capsules of ``rim_radius_m`` along the ellipse.
    The shell's mid-surface is the elliptic paraboloid through the rim's centre line, laid with
    longitudinal polylines of capsules of ``shell_radius_m``, ``shell_spacing_m`` apart along the bowl's
    cross-section, each cut into segments no longer than ``shell_segment_m``: neighbouring capsules
    overlap, so both faces of the shell follow the paraboloid to a groove of
    ``r - sqrt(r^2 - (spacing/2)^2)`` (0.30 mm here) plus half a segment's chord sag (0.11 mm), and a
    union of convex pieces has no edge sharper than its pieces'. The neck rises from the rim's back to
    the handle on the spoon axis.
    """

    bowl_length_m: float = 0.060
    bowl_width_m: float = 0.040
    bowl_depth_m: float = 0.010
    rim_radius_m: float = 0.002
    rim_segments: int = 20
    shell_radius_m: float = 0.0015
    shell_spacing_m: float = 0.0018
    shell_segment_m: float = 0.010
    neck_length_m: float = 0.020
    neck_radius_m: float = 0.0025
    handle_length_m: float = 0.100
    handle_radius_m: float = 0.004
    mass_kg: float = 0.030

    @property
    def length_m(self) -> float:
        return self.bowl_length_m + self.neck_length_m + self.handle_length_m

    @property
    def rim_height_m(self) -> float:
        """Height of the rim's centre line above the spoon axis."""
        return self.bowl_depth_m / 2 - self.rim_radius_m

    @property
    def sag_m(self) -> float:
        """How far the shell's mid-surface sinks below the rim's centre line at the bowl's centre."""
        return self.bowl_depth_m - self.rim_radius_m - self.shell_radius_m

    @property
    def rim_semi_axes_m(self) -> tuple[float, float]:
        """Semi-axes (along x, along y) of the rim's centre line."""
        return self.bowl_length_m / 2 - self.rim_radius_m, self.bowl_width_m / 2 - self.rim_radius_m

    def mid_surface_z(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """The shell's mid-surface height at (x, y) in the spoon frame (inside the rim's outline)."""
        a, b = self.rim_semi_axes_m
        u2 = ((x + self.bowl_length_m / 2) / a) ** 2 + (y / b) ** 2
        return self.rim_height_m - self.sag_m * (1.0 - u2)

    def shell_lines_y(self) -> np.ndarray:
        """The y of each longitudinal shell line: equal steps of arc length along the cross-section."""
        _, b = self.rim_semi_axes_m
        y = np.linspace(0.0, b, 2001)
        z = self.mid_surface_z(np.full_like(y, -self.bowl_length_m / 2), y)
        arc = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
        n = math.ceil(arc[-1] / self.shell_spacing_m)  # the outermost line lies within a step of the rim
        half = np.interp(np.arange(n) * arc[-1] / n, arc, y)
        return np.concatenate([-half[:0:-1], half])

    def add_geoms(self, body: mujoco.MjsBody, contype: int) -> None:
        """Rim chain, shell lines, neck and handle."""
        a, b = self.rim_semi_axes_m
        xc, zr = -self.bowl_length_m / 2, self.rim_height_m
        # Equal steps of the ellipse's angle put the rim's joints closest together at the tip and the
        # back, where its curvature is largest; t = 0 is the tip (x = -rim radius, the spoon frame's
        # origin on the capsule's surface).
        t = np.linspace(0.0, 2 * math.pi, self.rim_segments + 1)
        rim = np.stack([xc + a * np.cos(t), b * np.sin(t), np.full_like(t, zr)], axis=1)
        for i in range(self.rim_segments):
            _capsule(body, f"spoon_rim_{i}", self.rim_radius_m, rim[i], rim[i + 1], contype)
        for j, y in enumerate(self.shell_lines_y()):
            half = a * math.sqrt(1.0 - (y / b) ** 2)
            if 2 * half < self.shell_spacing_m:
                continue  # a line this short lies inside the rim's capsules
            nseg = math.ceil(2 * half / self.shell_segment_m)
            x = xc + half * np.linspace(-1.0, 1.0, nseg + 1)
            # A chord lies above the paraboloid by up to its sag (curvature x length^2 / 8); lowering the
            # joints by half of it halves the faces' error.
            sag = (2 * self.sag_m / a**2) * (2 * half / nseg) ** 2 / 8
            z = self.mid_surface_z(x, np.full_like(x, y)) - sag / 2
            points = np.stack([x, np.full_like(x, y), z], axis=1)
            for k in range(nseg):
                _capsule(body, f"spoon_shell_{j}_{k}", self.shell_radius_m, points[k], points[k + 1], contype)
        neck_start = np.array([-self.bowl_length_m + self.rim_radius_m, 0.0, zr])
        neck_end = np.array([-self.bowl_length_m - self.neck_length_m, 0.0, 0.0])
        _capsule(body, "spoon_neck", self.neck_radius_m, neck_start, neck_end, contype)
        handle_end = neck_end - np.array([self.handle_length_m, 0.0, 0.0])
        _capsule(body, "spoon_handle", self.handle_radius_m, neck_end, handle_end, contype)


#: Spoon registry: kind -> shape. A new spoon is a new entry (and a SpoonKind), not a new branch.
SPOONS: dict[SpoonKind, Spoon] = {
    SpoonKind.BOX: BoxSpoon(),
    SpoonKind.SOUP: ShellSpoon(),
}


def spoon_for(kind: str) -> Spoon:
    """The registered spoon of ``kind`` (a :class:`SpoonKind` value); ValueError naming the choices."""
    try:
        return SPOONS[SpoonKind(kind)]
    except ValueError:
        raise ValueError(f"spoon {kind!r}: choose one of {', '.join(SPOONS)}") from None
