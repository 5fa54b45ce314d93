"""Render one bite transfer offscreen: semi-transparent head, skull, spoon and contact forces as spheres.

One trajectory is simulated with C MuJoCo (the step loop of :mod:`mjxbite.engines.cpu`: ``ctrl`` and the
spoon's mocap pose from :func:`mjxbite.scene.controls_for` at every step) and drawn with
``mujoco.Renderer``. Each spoon-head contact becomes a sphere at the contact point whose radius and
colour (blue -> green -> red) grow with its normal force (``mujoco.mj_contactForce``), clamped at
``RenderStyle.force_scale_n``.

Library: :func:`iter_bite_frames` yields frames one at a time (a video never holds all of them),
:func:`render_bite` collects them into a :class:`RenderedBite` for notebooks. CLI (parses and calls)::

    python -m mjxbite.render --alpha 90 --depth 70 --beta 90 --exit-depth 10 --phase closing --out f.png
    python -m mjxbite.render --tier arm --out bite.mp4      # needs imageio-ffmpeg
    python -m mjxbite.render --phase exit --color-by impulse --out where.png   # per-vertex impulse so far

GL backend: ``MUJOCO_GL`` when set (egl, osmesa, glfw), else the first of egl, osmesa that starts
(probed in a subprocess, since PyOpenGL binds one platform per process). ``docs/rendering.md`` gives the
install commands.
"""

from __future__ import annotations

import argparse
import copy
import math
import os
import subprocess
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from mjxbite.cliargs import finite_float
from mjxbite.errors import Error, handle_errors
from mjxbite.presets import add_preset_argument, add_set_argument
from mjxbite.schema import Phase
from mjxbite.types import Tier, values

if TYPE_CHECKING:
    import mujoco

    from mjxbite.config import SweepConfig
    from mjxbite.scene import Scene
    from mjxbite.trajectory import TrajectoryBatch, TrajectoryTiming

__all__ = [
    "GL_BACKENDS",
    "RenderBackendError",
    "RenderError",
    "RenderStyle",
    "RenderedBite",
    "force_color",
    "frame_steps",
    "gl_backend",
    "iter_bite_frames",
    "main",
    "render_bite",
    "write_png",
    "write_video",
]

#: What the skin's vertices can be coloured by (RenderStyle.vertex_map).
VERTEX_MAPS: tuple[str | None, ...] = (None, "load", "impulse")

#: Backends tried, in order, when ``MUJOCO_GL`` is not set (glfw needs a display, so it is never guessed).
GL_BACKENDS: tuple[str, ...] = ("egl", "osmesa")
_CONTEXT_MODULES = {"egl": "mujoco.egl", "osmesa": "mujoco.osmesa", "glfw": "mujoco.glfw"}
INSTALL_HINT = (
    "install a GL backend: GPU machine: the NVIDIA driver's EGL (libegl1) and MUJOCO_GL=egl; "
    "CPU machine: apt-get install -y libegl1 libegl-mesa0 libgl1-mesa-dri (MUJOCO_GL=egl) "
    "or apt-get install -y libosmesa6 libgl1 (MUJOCO_GL=osmesa); plus pip install pyopengl"
)
FFMPEG_HINT = "writing .mp4 needs imageio-ffmpeg: pip install imageio-ffmpeg"


class RenderBackendError(Error, RuntimeError):
    """No OpenGL backend could start, or ffmpeg for .mp4 is missing; the message says what to install."""


class RenderError(Error, ValueError):
    """A render request that cannot be drawn: a bad style, frame time or phase; the message names it."""


@dataclass(frozen=True)
class RenderStyle:
    """How a bite is drawn. Lengths in metres, angles in degrees (MuJoCo free camera)."""

    width: int = 960
    height: int = 720
    head_alpha: float = 0.28  # flex skin opacity (the head ships with 0.55)
    skull_alpha: float = 0.85  # skull and mandible geoms
    tendons: bool = False  # draw the skinning tendons and their sites (group 4)
    # Camera: from the front-side of the face (+x is out of the mouth, azimuth 180 looks along -x).
    lookat: tuple[float, float, float] = (-0.045, 0.0, 0.0)
    distance: float = 0.26
    azimuth: float = 122.0
    elevation: float = -12.0
    # Contact spheres: radius grows linearly from min to max with force / force_scale_n (clamped).
    force_scale_n: float = 5.0
    sphere_min_radius_m: float = 0.0015
    sphere_max_radius_m: float = 0.007
    min_force_n: float = 1e-3  # contacts below this are not drawn
    contacts: bool = True
    colorbar: bool = True  # a blue -> red strip at the right edge: 0 N (bottom) to force_scale_n (top)
    # An opaque backdrop behind the head (None: MuJoCo's black), so the transparent skin reads as skin.
    background: tuple[float, float, float] | None = (0.82, 0.84, 0.87)
    # Colour the skin's surface vertices by what the readout gives them (docs/metrics.md): "load" (the
    # step's per-vertex pressure, kPa) or "impulse" (impulse per area so far, kPa s), None for neither;
    # full colour at vertex_scale (kPa or kPa s). The same rule and numbers as the HDF5 maps.
    vertex_map: str | None = None
    vertex_scale: float = 50.0
    vertex_radius_m: float = 0.0025

    def __post_init__(self) -> None:
        if self.width < 16 or self.height < 16:
            raise RenderError(f"image size {self.width}x{self.height}: both sides must be >= 16 px")
        if not 0 <= self.head_alpha <= 1 or not 0 <= self.skull_alpha <= 1:
            raise RenderError("head_alpha and skull_alpha must lie in [0, 1]")
        if self.force_scale_n <= 0:
            raise RenderError(f"force_scale_n={self.force_scale_n:g} must be > 0")
        if self.vertex_map not in VERTEX_MAPS:
            raise RenderError(
                f"vertex_map={self.vertex_map!r}: choose one of {sorted(map(str, VERTEX_MAPS))}"
            )
        if self.vertex_scale <= 0:
            raise RenderError(f"vertex_scale={self.vertex_scale:g} must be > 0")


@dataclass
class RenderedBite:
    """Frames of one rendered bite transfer and what each shows."""

    frames: np.ndarray  # (N, H, W, 3) uint8
    steps: np.ndarray  # (N,) int: simulation step of each frame
    times_s: np.ndarray  # (N,) float
    phases: np.ndarray  # (N,) int8 values of schema.Phase
    n_contact_geoms: np.ndarray  # (N,) int: contact spheres added to each frame
    max_force_n: np.ndarray  # (N,) float: largest contact normal force in each frame
    backend: str
    fps: float


# ---------------------------------------------------------------------------------------------------------
# GL backend


_chosen_backend: str | None = None

_PROBE = (
    "import importlib, sys\n"
    "C = importlib.import_module(sys.argv[1]).GLContext\n"
    "c = C(16, 16)\n"
    "c.make_current()\n"
    "c.free()\n"
)


def _probe(name: str) -> str | None:
    """Start ``name`` in a fresh interpreter; None if it works, else the last line of its error."""
    env = dict(os.environ, MUJOCO_GL=name, PYOPENGL_PLATFORM="" if name == "glfw" else name)
    if name == "glfw":
        env.pop("PYOPENGL_PLATFORM")
    try:
        proc = subprocess.run(
            [sys.executable, "-c", _PROBE, _CONTEXT_MODULES[name]],
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
        )
    except (OSError, subprocess.TimeoutExpired) as exc:
        return str(exc)
    if proc.returncode == 0:
        return None
    lines = [ln for ln in proc.stderr.strip().splitlines() if ln.strip()]
    return lines[-1] if lines else f"exit status {proc.returncode}"


def gl_backend(preferred: str | None = None) -> str:
    """Start an offscreen GL backend for ``mujoco.Renderer`` in this process and return its name.

    ``preferred`` (or ``MUJOCO_GL``) is used alone when given; otherwise egl, then osmesa. The choice is
    installed as the context class ``mujoco.Renderer`` uses, so it works even when ``mujoco`` was imported
    before ``MUJOCO_GL`` was set. Raises :class:`RenderBackendError` (one line, with what to install).
    """
    global _chosen_backend
    if _chosen_backend is not None and preferred in (None, _chosen_backend):
        return _chosen_backend
    import importlib

    wanted = (preferred or os.environ.get("MUJOCO_GL", "")).strip().lower()
    if wanted and wanted not in _CONTEXT_MODULES:
        raise RenderBackendError(
            f"MUJOCO_GL={wanted!r} is not an offscreen backend: use one of {sorted(_CONTEXT_MODULES)}"
        )
    platform = os.environ.get("PYOPENGL_PLATFORM", "").strip().lower()
    if wanted:
        candidates = [wanted]
    elif "OpenGL" in sys.modules and platform in GL_BACKENDS:
        candidates = [platform]  # PyOpenGL is already bound to this platform in this process
    else:
        candidates = list(GL_BACKENDS)
    errors = []
    chosen = None
    if len(candidates) == 1:
        chosen = candidates[0]
    else:
        for name in candidates:
            why = _probe(name)
            if why is None:
                chosen = name
                break
            errors.append(f"{name}: {why}")
    if chosen is None:
        raise RenderBackendError(f"no OpenGL backend could start ({'; '.join(errors)}); {INSTALL_HINT}")
    try:
        if chosen != "glfw" and not platform:
            os.environ["PYOPENGL_PLATFORM"] = chosen
        cls = importlib.import_module(_CONTEXT_MODULES[chosen]).GLContext
        ctx = cls(16, 16)
        ctx.make_current()
        ctx.free()
    except Exception as exc:  # noqa: BLE001 - any failure to start GL is the same user-facing problem
        detail = str(exc).strip().splitlines()[-1] if str(exc).strip() else type(exc).__name__
        if "glGetError" in detail:  # PyOpenGL found no library for the platform
            detail = f"PyOpenGL found no {'libOSMesa' if chosen == 'osmesa' else 'GL library'} ({detail})"
        raise RenderBackendError(
            f"no OpenGL backend could start (MUJOCO_GL={chosen}: {detail}); {INSTALL_HINT}"
        ) from exc
    from mujoco.rendering.classic import gl_context

    gl_context.GLContext = cls  # what mujoco.Renderer instantiates
    os.environ["MUJOCO_GL"] = chosen
    _chosen_backend = chosen
    return chosen


# ---------------------------------------------------------------------------------------------------------
# Contacts as spheres


def force_color(frac: np.ndarray | float) -> np.ndarray:
    """Colormap blue (0) -> green (0.5) -> red (1) for force fractions in [0, 1]; returns (..., 4) RGBA."""
    f = np.clip(np.asarray(frac, dtype=np.float64), 0.0, 1.0)
    low = f < 0.5
    s = np.where(low, f * 2, (f - 0.5) * 2)
    r = np.where(low, 0.0, s)
    g = np.where(low, s, 1.0 - s)
    b = np.where(low, 1.0 - s, 0.0)
    # Keep the mid-tones bright: normalise by the largest channel.
    rgb = np.stack([r, g, b], axis=-1)
    rgb = rgb / np.maximum(rgb.max(axis=-1, keepdims=True), 1e-9)
    return np.concatenate([rgb, np.ones(f.shape + (1,))], axis=-1)


def contact_forces(scene: Scene, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
    """(positions (K, 3), normal forces (K,)) of the spoon-head contacts, as the readout counts them."""
    from mjxbite.engines.base import mjdata_contacts
    from mjxbite.readout import Tissue, contact_tissue

    contacts = mjdata_contacts(scene.model, data)
    head = contact_tissue(contacts, scene.readout) != int(Tissue.NONE)
    return contacts.pos_m[head], np.abs(contacts.normal_n[head])


def _spheres(scn: mujoco.MjvScene, pos: np.ndarray, radii: np.ndarray, colors: np.ndarray) -> int:
    import mujoco

    eye = np.eye(3).ravel()
    added = 0
    for p, r, rgba in zip(pos, radii, colors, strict=True):
        if scn.ngeom >= scn.maxgeom:
            break
        mujoco.mjv_initGeom(
            scn.geoms[scn.ngeom],
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            size=np.array([r, 0.0, 0.0]),
            pos=p,
            mat=eye,
            rgba=rgba.astype(np.float32),
        )
        scn.ngeom += 1
        added += 1
    return added


def _add_vertex_spheres(
    scn: mujoco.MjvScene, scene: Scene, data, value: np.ndarray, style: RenderStyle
) -> int:
    """A sphere on every surface vertex with a nonzero ``value`` (per area), coloured by it."""
    surface = scene.readout.surface
    keep = value > 0
    pos = data.flexvert_xpos[surface.surface_vertices[keep]]
    frac = np.clip(value[keep] / style.vertex_scale, 0.0, 1.0)
    return _spheres(scn, pos, np.full(len(pos), style.vertex_radius_m), force_color(frac))


def _add_contact_spheres(scn: mujoco.MjvScene, pos: np.ndarray, force: np.ndarray, style: RenderStyle) -> int:
    keep = force >= style.min_force_n
    frac = np.clip(force[keep] / style.force_scale_n, 0.0, 1.0)
    radii = style.sphere_min_radius_m + (style.sphere_max_radius_m - style.sphere_min_radius_m) * frac
    return _spheres(scn, pos[keep], radii, force_color(frac))


def _add_backdrop(scn: mujoco.MjvScene, cam: mujoco.MjvCamera, rgb: tuple[float, float, float]) -> None:
    """A large emissive square facing the camera, 0.5 m behind the look-at point."""
    import mujoco

    if scn.ngeom >= scn.maxgeom:
        return
    az, el = math.radians(cam.azimuth), math.radians(cam.elevation)
    fwd = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
    right = np.cross(fwd, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    mat = np.column_stack([right, up, -fwd])  # box z towards the camera
    mujoco.mjv_initGeom(
        scn.geoms[scn.ngeom],
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=np.array([3.0, 3.0, 0.001]),
        pos=np.asarray(cam.lookat) + 0.5 * fwd,
        mat=mat.ravel(),
        rgba=np.array([*rgb, 1.0], dtype=np.float32),
    )
    g = scn.geoms[scn.ngeom]
    g.emission = 0.0
    g.specular = 0.0
    g.shininess = 0.0
    g.reflectance = 0.0
    scn.ngeom += 1


def _paint_colorbar(frame: np.ndarray) -> np.ndarray:
    """Paint the force colormap as a vertical strip near the top-right corner (red = force_scale_n)."""
    h, w = frame.shape[:2]
    bar_h, bar_w, margin = max(8, int(0.3 * h)), max(3, w // 80), max(2, w // 60)
    frac = np.linspace(1.0, 0.0, bar_h)
    strip = (force_color(frac)[:, None, :3] * 255).astype(np.uint8)
    frame = frame.copy()
    y0, x0 = margin, w - margin - bar_w
    frame[y0 - 1 : y0 + bar_h + 1, x0 - 1 : x0 + bar_w + 1] = 60  # thin dark frame
    frame[y0 : y0 + bar_h, x0 : x0 + bar_w] = strip
    return frame


# ---------------------------------------------------------------------------------------------------------
# Which steps to draw


def _phase_id(phase: str | int | Phase) -> Phase:
    if isinstance(phase, str):
        try:
            return Phase[phase.strip().upper()]
        except KeyError:
            names = ", ".join(p.name.lower() for p in Phase if p != Phase.DONE)
            raise RenderError(f"unknown phase {phase!r}: choose one of {names}") from None
    return Phase(int(phase))


def frame_steps(
    plan: TrajectoryBatch,
    *,
    times_s: Sequence[float] | None = None,
    phase: str | int | Phase | None = None,
    phase_fraction: float = 0.5,
    fps: float = 30.0,
) -> np.ndarray:
    """Steps of ``plan`` (row 0) to draw: at ``times_s``; or at ``phase_fraction`` of ``phase`` (0.5 = its
    middle, from the plan's phase array); or every ``1 / fps`` seconds over the whole trajectory."""
    length = int(plan.length[0])
    if times_s is not None:
        steps = [int(round(float(t) / plan.dt)) for t in times_s]
        bad = [t for t, s in zip(times_s, steps, strict=True) if not 0 <= s < length]
        if bad:
            raise RenderError(
                f"time {bad[0]:g} s is outside the trajectory (0 to {(length - 1) * plan.dt:.3f} s)"
            )
        return np.array(steps, dtype=np.int64)
    if phase is not None:
        pid = _phase_id(phase)
        where = np.flatnonzero(plan.phase[0, :length] == pid)
        if where.size == 0:
            raise RenderError(f"the plan has no {pid.name.lower()} phase")
        if not 0 <= phase_fraction <= 1:
            raise RenderError(f"phase_fraction={phase_fraction:g} must lie in [0, 1]")
        return np.array([where[int(round(phase_fraction * (where.size - 1)))]], dtype=np.int64)
    if fps <= 0:
        raise RenderError(f"fps={fps:g} must be > 0")
    every = max(1, int(round(1.0 / (fps * plan.dt))))
    return np.arange(0, length, every, dtype=np.int64)


# ---------------------------------------------------------------------------------------------------------
# Simulate and draw


def _params_array(params: object) -> np.ndarray:
    from mjxbite.trajectory import BiteParameters, validate_parameters

    if isinstance(params, BiteParameters):
        return params.as_array()[None]
    return validate_parameters(np.asarray(params, dtype=np.float64).reshape(1, 4))


def _prepare(
    params: object,
    config: SweepConfig | None,
    scene: Scene | None,
    tier: str | None,
    timing: TrajectoryTiming | None,
    dt: float | None,
) -> tuple[Scene, TrajectoryBatch]:
    from mjxbite.config import default_config, with_overrides
    from mjxbite.scene import scene_from_config
    from mjxbite.trajectory import plan_batch

    cfg = config or default_config()
    overrides: dict = {}
    if tier is not None:
        overrides["scene.tier"] = tier
    if dt is not None:
        overrides["scene.timestep_s"] = float(dt)
    if overrides:
        cfg = with_overrides(cfg, overrides)
    if scene is None:
        scene = scene_from_config(cfg)
    elif overrides.get("scene.tier", scene.tier) != scene.tier:
        raise ValueError(f"scene is tier {scene.tier!r}, not {tier!r}")
    timing = timing or cfg.timing.to_timing()
    plan = plan_batch(
        _params_array(params),
        timing,
        float(scene.model.opt.timestep),
        scene.max_insertion_depth_mm,
    )
    return scene, plan


def _style_model(model: mujoco.MjModel, style: RenderStyle, spoon_geoms: np.ndarray) -> mujoco.MjModel:

    model = copy.copy(model)  # the simulated model keeps its colours
    if model.nflex:
        model.flex_rgba[:, 3] = style.head_alpha
    skullish = np.ones(model.ngeom, dtype=bool)
    skullish[spoon_geoms] = False
    model.geom_rgba[skullish, 3] = np.minimum(model.geom_rgba[skullish, 3], style.skull_alpha)
    model.vis.headlight.ambient[:] = 0.45
    model.vis.headlight.diffuse[:] = 0.65
    model.vis.headlight.specular[:] = 0.15
    model.vis.quality.offsamples = max(int(model.vis.quality.offsamples), 8)
    model.vis.global_.offwidth = max(int(model.vis.global_.offwidth), style.width)
    model.vis.global_.offheight = max(int(model.vis.global_.offheight), style.height)
    if style.tendons:
        model.tendon_width[:] = np.maximum(model.tendon_width, 0.0008)
    return model


def iter_bite_frames(
    params: object = (90.0, 70.0, 90.0, 10.0),
    *,
    config: SweepConfig | None = None,
    scene: Scene | None = None,
    tier: str | None = None,
    timing: TrajectoryTiming | None = None,
    dt: float | None = None,
    times_s: Sequence[float] | None = None,
    phase: str | int | Phase | None = None,
    phase_fraction: float = 0.5,
    fps: float = 30.0,
    style: RenderStyle | None = None,
    backend: str | None = None,
    info: dict | None = None,
) -> Iterator[tuple[int, np.ndarray, int, float]]:
    """Simulate one bite transfer and yield ``(step, frame, n_contact_spheres, max_force_n)`` per frame.

    ``params``: a :class:`~mjxbite.trajectory.BiteParameters` or (alpha, d, beta, e) in deg/mm/deg/mm.
    The scene comes from ``scene`` or ``config`` (default: :func:`mjxbite.config.default_config`), with
    ``tier`` and ``dt`` (timestep, s) overriding the config; ``timing`` overrides the config's timing.
    Frames are drawn at ``times_s``, at ``phase_fraction`` of ``phase``, or every ``1/fps`` s (see
    :func:`frame_steps`). ``info``, if given, receives ``backend``, ``plan``, ``scene`` and ``steps``
    before the first frame. Raises :class:`RenderBackendError` when no GL backend starts.
    """
    import mujoco

    style = style or RenderStyle()
    chosen = gl_backend(backend)
    scene, plan = _prepare(params, config, scene, tier, timing, dt)
    steps = frame_steps(plan, times_s=times_s, phase=phase, phase_fraction=phase_fraction, fps=fps)
    if info is not None:
        info.update(backend=chosen, plan=plan, scene=scene, steps=steps)
    from mjxbite.engines.base import apply_inputs, reduce_mjdata
    from mjxbite.scene import controls_for

    controls = controls_for(scene, plan)
    model = scene.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, scene.initial_state(), mujoco.mjtState.mjSTATE_FULLPHYSICS)
    view_model = _style_model(model, style, scene.readout.spoon_geoms)
    surface = scene.readout.surface
    if style.vertex_map is not None and surface is None:
        raise RenderError(f"vertex_map {style.vertex_map!r} needs a soft head; tier {scene.tier!r} has none")
    impulse = np.zeros(surface.nsurf) if surface is not None else None
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = style.lookat
    cam.distance = style.distance
    cam.azimuth = style.azimuth
    cam.elevation = style.elevation
    opt = mujoco.MjvOption()
    if style.tendons:
        opt.tendongroup[4] = 1
        opt.sitegroup[4] = 1
    wanted = set(int(s) for s in steps)
    last = int(steps.max()) if steps.size else -1
    with mujoco.Renderer(view_model, style.height, style.width) as renderer:
        # Step t of the plan is the target at t * dt: the state after applying step t's inputs is frame t.
        for t in range(last + 1):
            apply_inputs(scene, data, controls, 0, t)
            mujoco.mj_step(model, data)
            if style.vertex_map is not None:
                load = reduce_mjdata(scene, data)[1] / surface.vertex_area_m2 / 1000.0  # kPa
                impulse += load * plan.dt
            if t not in wanted:
                continue
            renderer.update_scene(data, camera=cam, scene_option=opt)
            if style.background is not None:
                _add_backdrop(renderer.scene, cam, style.background)
            pos, force = contact_forces(scene, data)
            added = _add_contact_spheres(renderer.scene, pos, force, style) if style.contacts else 0
            if style.vertex_map is not None:
                shown = load if style.vertex_map == "load" else impulse
                _add_vertex_spheres(renderer.scene, scene, data, shown, style)
            frame = renderer.render()
            if style.colorbar and style.contacts:
                frame = _paint_colorbar(frame)
            yield t, frame, added, float(force.max()) if force.size else 0.0


def render_bite(params: object = (90.0, 70.0, 90.0, 10.0), **kwargs) -> RenderedBite:
    """Simulate and render one bite transfer; all frames in memory (keyword arguments of
    :func:`iter_bite_frames`). For long videos prefer :func:`iter_bite_frames` or :func:`write_video`."""
    info: dict = {}
    out = list(iter_bite_frames(params, info=info, **kwargs))
    plan = info["plan"]
    steps = np.array([o[0] for o in out], dtype=np.int64)
    style = kwargs.get("style") or RenderStyle()
    frames = np.stack([o[1] for o in out]) if out else np.zeros((0, style.height, style.width, 3), np.uint8)
    return RenderedBite(
        frames=frames,
        steps=steps,
        times_s=steps * plan.dt,
        phases=plan.phase[0, steps].astype(np.int8),
        n_contact_geoms=np.array([o[2] for o in out], dtype=np.int64),
        max_force_n=np.array([o[3] for o in out]),
        backend=info["backend"],
        fps=float(kwargs.get("fps", 30.0)),
    )


def _need_ffmpeg() -> None:
    try:
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        raise RenderBackendError(FFMPEG_HINT) from None


def write_video(path: str | Path, params: object = (90.0, 70.0, 90.0, 10.0), **kwargs) -> int:
    """Render the whole bite at ``fps`` (keyword of :func:`iter_bite_frames`) to an .mp4, frame by frame.

    Returns the number of frames written. Raises ``RuntimeError`` (with the pip command) without
    imageio-ffmpeg, before anything is simulated.
    """
    _need_ffmpeg()
    import imageio.v2 as imageio

    fps = float(kwargs.get("fps", 30.0))
    n = 0
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with imageio.get_writer(str(path), fps=fps, codec="libx264", quality=8, macro_block_size=2) as writer:
        for _, frame, _, _ in iter_bite_frames(params, **kwargs):
            writer.append_data(frame)
            n += 1
    return n


def write_png(path: str | Path, frame: np.ndarray) -> None:
    """Write one frame (H, W, 3) uint8 as PNG."""
    import imageio.v2 as imageio

    Path(path).parent.mkdir(parents=True, exist_ok=True)
    imageio.imwrite(str(path), frame)


# ---------------------------------------------------------------------------------------------------------
# CLI


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m mjxbite.render",
        description="Simulate one bite transfer with C MuJoCo and render it offscreen (.mp4 or .png).",
    )
    p.add_argument("--alpha", type=finite_float, default=90.0, help="entry angle, deg (default 90)")
    p.add_argument("--depth", type=finite_float, default=70.0, help="insertion depth, mm (default 70)")
    p.add_argument("--beta", type=finite_float, default=90.0, help="exit angle, deg (default 90)")
    p.add_argument("--exit-depth", type=finite_float, default=10.0, help="exit depth, mm (default 10)")
    p.add_argument("--tier", choices=values(Tier), help="scene tier (default: the config's)")
    p.add_argument("--config", help="sweep config TOML (head, scene, timing); default: the built-in default")
    add_preset_argument(p)
    add_set_argument(p)
    p.add_argument("--dt", type=finite_float, help="timestep, s (default: the config's)")
    when = p.add_mutually_exclusive_group()
    when.add_argument("--time", type=finite_float, help="for .png: time of the frame, s")
    when.add_argument(
        "--phase", help="for .png: draw the middle of this phase (settle|entry|closing|bite|exit)"
    )
    p.add_argument(
        "--phase-fraction", type=finite_float, default=0.5, help="where in --phase, 0..1 (default 0.5)"
    )
    p.add_argument("--out", required=True, help="output .mp4 (whole bite) or .png (one frame)")
    p.add_argument("--width", type=int, default=960)
    p.add_argument("--height", type=int, default=720)
    p.add_argument("--fps", type=finite_float, default=30.0)
    p.add_argument("--tendons", action="store_true", help="draw the skinning tendons")
    p.add_argument(
        "--head-alpha", type=finite_float, default=RenderStyle.head_alpha, help="skin opacity, 0..1"
    )
    p.add_argument(
        "--force-scale", type=finite_float, default=RenderStyle.force_scale_n, help="N at full sphere"
    )
    p.add_argument(
        "--color-by",
        choices=("load", "impulse"),
        help="colour the skin's vertices by the step's pressure (kPa) or the impulse per area so far (kPa s)",
    )
    p.add_argument(
        "--vertex-scale",
        type=finite_float,
        default=RenderStyle.vertex_scale,
        help="kPa (or kPa s) at full colour",
    )
    p.add_argument("--azimuth", type=finite_float, default=RenderStyle.azimuth, help="camera azimuth, deg")
    p.add_argument(
        "--elevation", type=finite_float, default=RenderStyle.elevation, help="camera elevation, deg"
    )
    p.add_argument("--distance", type=finite_float, default=RenderStyle.distance, help="camera distance, m")
    p.add_argument(
        "--backend",
        choices=sorted(_CONTEXT_MODULES),
        help="GL backend (default: MUJOCO_GL, else egl, osmesa)",
    )
    return p


@handle_errors  # a user error (mjxbite.errors.Error) is one line "error: ..." and exit 2; a bug, a traceback
def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    out = Path(args.out)
    suffix = out.suffix.lower()
    if suffix not in (".mp4", ".png"):
        print(f"error: --out {args.out}: use a .mp4 or .png file", file=sys.stderr)
        return 2
    # Before anything imports mujoco: with a broken MUJOCO_GL, ``import mujoco`` itself fails.
    gl_backend(args.backend)
    from mjxbite.presets import command_line_config

    style = RenderStyle(
        width=args.width,
        height=args.height,
        tendons=args.tendons,
        head_alpha=args.head_alpha,
        force_scale_n=args.force_scale,
        vertex_map=args.color_by,
        vertex_scale=args.vertex_scale,
        contacts=args.color_by is None,  # one kind of sphere at a time
        azimuth=args.azimuth,
        elevation=args.elevation,
        distance=args.distance,
    )
    kwargs = dict(
        config=command_line_config(args.config, args.preset, args.set),
        tier=args.tier,
        dt=args.dt,
        style=style,
        backend=args.backend,
    )
    params = (args.alpha, args.depth, args.beta, args.exit_depth)
    if suffix == ".mp4":
        if args.time is not None or args.phase is not None:
            print("error: --time/--phase pick one frame: use them with a .png --out", file=sys.stderr)
            return 2
        n = write_video(out, params, fps=args.fps, **kwargs)
        print(f"wrote {out} ({n} frames at {args.fps:g} fps)")
        return 0
    when = {"times_s": [args.time]} if args.time is not None else {}
    if args.phase is not None:
        when = {"phase": args.phase, "phase_fraction": args.phase_fraction}
    elif not when:
        when = {"phase": "closing"}
    info: dict = {}
    step, frame, n_spheres, fmax = next(iter_bite_frames(params, info=info, **when, **kwargs))
    write_png(out, frame)
    phase = Phase(int(info["plan"].phase[0, step])).name.lower()
    print(
        f"wrote {out} (t = {step * info['plan'].dt:.3f} s, {phase}, {n_spheres} contact spheres, "
        f"max force {fmax:.2f} N, backend {info['backend']})"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
