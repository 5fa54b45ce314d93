"""Engine registry and ``--engine auto``: the fastest engine that supports the scene, with the reason."""

from __future__ import annotations

import importlib
from collections.abc import Callable

from mjxbite.engines.base import Engine, EngineError
from mjxbite.scene import Scene

__all__ = ["ENGINE_MODULES", "cuda_available", "make_engine", "select_engine"]

#: name -> "module:Class"; imported lazily so that the CPU path never imports JAX or Warp.
ENGINE_MODULES: dict[str, str] = {
    "cpu": "mjxbite.engines.cpu:CpuEngine",
    "mjx": "mjxbite.engines.mjx:MjxEngine",
    "warp": "mjxbite.engines.warp:WarpEngine",
}


def _engine_class(name: str) -> type[Engine]:
    if name not in ENGINE_MODULES:
        raise EngineError(f"unknown engine {name!r}: choose one of auto, {', '.join(ENGINE_MODULES)}")
    module, cls = ENGINE_MODULES[name].split(":")
    return getattr(importlib.import_module(module), cls)


def cuda_available() -> bool:
    """True when a CUDA device is visible to Warp (the GPU engines' precondition)."""
    try:
        import warp as wp

        wp.config.quiet = True
        wp.init()
        return wp.get_cuda_device_count() > 0
    except Exception:  # warp missing or no driver: no GPU path
        return False


def make_engine(name: str, **kwargs) -> Engine:
    """Instantiate a named engine."""
    return _engine_class(name)(**kwargs)


def select_engine(
    requested: str,
    scene: Scene,
    *,
    workers: int = 0,
    strict: bool = False,
    has_cuda: Callable[[], bool] = cuda_available,
) -> tuple[Engine, str]:
    """Pick the engine for ``scene``; returns it and a one-line reason to print.

    ``auto``: MuJoCo Warp on a CUDA device, soft or rigid scene (on the rigid tier it measured 6.8x
    MJX-JAX at 4096 worlds, docs/performance.md), C MuJoCo otherwise. An explicitly requested engine
    that cannot run the scene falls back to cpu with the reason, or raises EngineError when ``strict``
    (the user insisted).
    """
    if requested != "auto":
        cls = _engine_class(requested)
        why = cls.unsupported(scene)
        if why:
            message = f"engine {requested!r} cannot run the {scene.tier} scene: {why}"
            if strict:
                raise EngineError(message)
            return make_engine("cpu", workers=workers), f"engine cpu ({message}; falling back to cpu)"
        kwargs = {"workers": workers} if requested == "cpu" else {}
        reason = f"engine {requested} (requested)"
        if requested == "warp" and not has_cuda():
            # Runs, but on Warp's CPU device: about 70 ms a step, far slower than C MuJoCo.
            reason = "engine warp (requested; no CUDA device: Warp's CPU device, much slower than cpu)"
        return cls(**kwargs), reason
    if has_cuda():
        try:
            cls = _engine_class("warp")
        except ImportError as exc:
            return make_engine("cpu", workers=workers), f"engine cpu (auto: warp not installed: {exc})"
        why = cls.unsupported(scene)
        if why is None:
            kind = "flex" if scene.has_flex else "rigid"
            return cls(), f"engine warp (auto: CUDA device found, {kind} scene)"
        return make_engine("cpu", workers=workers), f"engine cpu (auto: warp cannot run this scene: {why})"
    return make_engine("cpu", workers=workers), "engine cpu (auto: no CUDA device)"
