"""Shared fixtures and markers. Keep this file small: a fixture belongs here only if several test
modules use it.

- ``head``: the shipped default head (``mjxbite.head.build.default_head()``), loaded once per
  session. Treat it as read-only (``with_material`` and ``build_scene`` copy it; nothing mutates it).
- ``head_check``: ``check_head`` of that head (rest under gravity and a jaw cycle, ~5-9 s), run once
  per session for every module that reads it.
- ``procedural_surface``: ``mjxbite.head.procedural_head()``, the default procedural surface (marching
  cubes on a 2 mm grid, ~3 s), made once per session. Read-only: a test that changes the mesh copies it.
- ``has_cuda``: whether a CUDA device is visible to Warp (``mjxbite.engines.select.cuda_available``).
- ``@pytest.mark.gpu`` (declared in pyproject.toml): the test needs a CUDA device; it is skipped with a
  reason when there is none, so CPU-only CI stays green and the GPU machine runs it. The CUDA probe
  imports Warp, so it only runs when a collected test carries the marker.
"""

from __future__ import annotations

import functools

import pytest


@functools.cache
def _cuda_available() -> bool:
    from mjxbite.engines.select import cuda_available

    return cuda_available()


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    gpu_items = [item for item in items if item.get_closest_marker("gpu")]
    if gpu_items and not _cuda_available():
        skip = pytest.mark.skip(reason="needs a CUDA device (none visible to Warp)")
        for item in gpu_items:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def has_cuda() -> bool:
    return _cuda_available()


@pytest.fixture(scope="session")
def head():
    from mjxbite.head.build import default_head

    return default_head()


@pytest.fixture(scope="session")
def head_check(head):
    from mjxbite.head import check_head

    return check_head(head)


@pytest.fixture(scope="session")
def procedural_surface():
    from mjxbite.head import procedural_head

    return procedural_head()
