"""mjxbite.engines.select: auto selection, explicit requests, fallbacks and their printed reasons.

``has_cuda`` is injected, so these run (and mean the same) on a machine with or without a GPU.
"""

from __future__ import annotations

import pytest

from mjxbite.engines.base import EngineError
from mjxbite.engines.cpu import CpuEngine
from mjxbite.engines.select import ENGINE_MODULES, make_engine, select_engine
from mjxbite.scene import SceneOptions, build_scene


def no_cuda() -> bool:
    return False


def cuda() -> bool:
    return True


@pytest.fixture(scope="module")
def flex_scene(head):
    return build_scene(head, SceneOptions(tier="mocap"))


@pytest.fixture(scope="module")
def rigid_scene(head):
    return build_scene(head, SceneOptions(tier="rigid", integrator="implicitfast"))


def test_auto_without_cuda_is_cpu_with_reason(flex_scene, rigid_scene):
    for scene in (flex_scene, rigid_scene):
        engine, why = select_engine("auto", scene, workers=2, has_cuda=no_cuda)
        assert isinstance(engine, CpuEngine) and engine.workers == 2
        assert why == "engine cpu (auto: no CUDA device)"


def test_auto_with_cuda_is_warp_for_flex_and_rigid(flex_scene, rigid_scene):
    engine, why = select_engine("auto", flex_scene, has_cuda=cuda)
    assert engine.name == "warp" and "flex" in why and "CUDA" in why
    engine, why = select_engine("auto", rigid_scene, has_cuda=cuda)
    assert engine.name == "warp" and "rigid" in why


def test_auto_with_cuda_falls_back_when_the_gpu_engine_cannot(head):
    # MuJoCo Warp 4.0.0 gives NaN with Newton on an elastic flex: a soft scene on Newton goes to cpu.
    scene = build_scene(head, SceneOptions(tier="mocap", solver="Newton"))
    engine, why = select_engine("auto", scene, workers=2, has_cuda=cuda)
    assert isinstance(engine, CpuEngine) and engine.workers == 2
    assert "warp cannot run" in why and "Newton" in why


def test_requested_mjx_on_flex_falls_back_naming_flex(flex_scene):
    engine, why = select_engine("mjx", flex_scene, has_cuda=no_cuda)
    assert engine.name == "cpu"
    assert "'mjx'" in why and "flex" in why and "falling back to cpu" in why


def test_requested_unsupported_engine_strict_raises(flex_scene):
    with pytest.raises(EngineError, match="flex"):
        select_engine("mjx", flex_scene, strict=True, has_cuda=no_cuda)


def test_requested_warp_with_newton_on_flex_falls_back(head):
    scene = build_scene(head, SceneOptions(tier="mocap", solver="Newton"))
    engine, why = select_engine("warp", scene, has_cuda=cuda)
    assert engine.name == "cpu" and "Newton" in why and "CG" in why


def test_requested_supported_engine_is_used(flex_scene, rigid_scene):
    engine, why = select_engine("cpu", flex_scene, workers=3, has_cuda=cuda)
    assert isinstance(engine, CpuEngine) and engine.workers == 3 and why == "engine cpu (requested)"
    engine, why = select_engine("mjx", rigid_scene, has_cuda=no_cuda)
    assert engine.name == "mjx" and why == "engine mjx (requested)"


def test_unknown_engine_lists_the_names(flex_scene):
    for call in (lambda: select_engine("gpu", flex_scene, has_cuda=no_cuda), lambda: make_engine("gpu")):
        with pytest.raises(EngineError) as info:
            call()
        msg = str(info.value)
        assert "'gpu'" in msg and "auto" in msg and all(name in msg for name in ENGINE_MODULES)


def test_requested_warp_without_cuda_says_it_runs_on_the_cpu_device(head):
    scene = build_scene(head, SceneOptions())
    engine, reason = select_engine("warp", scene, has_cuda=lambda: False)
    assert engine.name == "warp"
    assert "no CUDA device" in reason


def test_a_head_too_big_for_mujoco_warps_put_model_is_refused_by_name(flex_scene):
    """MuJoCo Warp 4.0.0's put_model grows with dofs squared (~16 nv² bytes: OOM-killed at nv 38,634 on
    a 23 GB machine): past the host's memory the engine says so, instead of the process being killed."""
    pytest.importorskip("mujoco_warp")
    from mjxbite.engines.warp import PUT_MODEL_BYTES_PER_NV2, available_memory_bytes, too_big_for_put_model

    model = flex_scene.model
    need = PUT_MODEL_BYTES_PER_NV2 * model.nv**2
    why = too_big_for_put_model(model, need - 1)
    assert why is not None and f"{model.nv} dofs" in why and "--engine cpu" in why
    assert too_big_for_put_model(model, need) is None
    assert too_big_for_put_model(model, None) is None  # memory unknown: let MuJoCo Warp try
    available = available_memory_bytes()
    assert available is None or available > need  # the shipped head fits any machine that runs the tests


def test_loading_a_head_too_big_for_the_host_raises_before_put_model(flex_scene, monkeypatch):
    """Every path to MuJoCo Warp's put_model (a run, ``mjxbite warmup``'s walk) stops with the reason."""
    pytest.importorskip("mujoco_warp")
    from mjxbite.engines import warp

    monkeypatch.setattr(warp, "available_memory_bytes", lambda: 1)  # a host with no memory free
    with pytest.raises(EngineError, match=rf"{flex_scene.model.nv} dofs.*--engine cpu"):
        warp.device_model(flex_scene.model, nconmax=8)
