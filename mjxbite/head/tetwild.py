"""fTetWild (pytetwild) in a child process, stopped after a time limit.

fTetWild 0.2.3 finishes most inputs in seconds but runs on for many minutes on a few (a 180-vertex
decimation of the procedural head on a 4 mm grid was still swapping edges after 150 s, where its
neighbours took seconds). A call in this process cannot be interrupted, so each run goes to a child
that is killed at the limit; the caller then tries a nearby input. The child imports numpy and
pytetwild only (mjxbite's packages load lazily), so a run costs ~0.5 s more than in process.
"""

from __future__ import annotations

import multiprocessing
from multiprocessing.connection import Connection
from typing import Any

import numpy as np

__all__ = ["TETWILD_TIME_LIMIT_S", "tetwild"]

#: How long one fTetWild run may take: ten times a build's runs on the 2-core CI machine (~10 s for the
#: default head's and a graded head's, two builds at once), so a run past it is one of fTetWild's stalls.
TETWILD_TIME_LIMIT_S = 120.0


def _child(conn: Connection, verts: np.ndarray, faces: np.ndarray, options: dict[str, Any]) -> None:
    import pytetwild

    try:
        tv, tt = pytetwild.tetrahedralize(verts, faces, **options)
        conn.send(("ok", np.asarray(tv, np.float64), np.asarray(tt, np.int64)))
    except Exception as exc:  # noqa: BLE001 -- sent to the parent, which raises it with its context
        conn.send(("error", f"{type(exc).__name__}: {exc}", None))
    finally:
        conn.close()


def tetwild(
    verts: np.ndarray, faces: np.ndarray, *, time_limit_s: float = TETWILD_TIME_LIMIT_S, **options: Any
) -> tuple[np.ndarray, np.ndarray]:
    """``pytetwild.tetrahedralize(verts, faces, **options)`` -> (vertices, tetrahedra), run in a child
    process. TimeoutError when it runs past ``time_limit_s``; RuntimeError when fTetWild fails or the
    child dies (fTetWild aborts the process on some inputs)."""
    # spawn, not fork: the parent may hold MuJoCo's or JAX's threads, which a forked child inherits locked
    context = multiprocessing.get_context("spawn")
    receive, send = context.Pipe(duplex=False)
    child = context.Process(
        target=_child,
        args=(send, np.asarray(verts, np.float64), np.asarray(faces, np.int32), options),
        daemon=True,
    )
    child.start()
    send.close()
    try:
        if not receive.poll(time_limit_s):
            raise TimeoutError(
                f"fTetWild ran past {time_limit_s:g} s on a {len(verts)}-vertex surface and was stopped"
            )
        try:
            status, first, second = receive.recv()
        except EOFError:
            child.join(5)
            raise RuntimeError(
                f"fTetWild's process died (exit code {child.exitcode}) on a {len(verts)}-vertex surface"
            ) from None
        child.join(10)
    finally:
        if child.is_alive():
            child.kill()
        child.join()
        receive.close()
    if status != "ok":
        raise RuntimeError(f"fTetWild failed on a {len(verts)}-vertex surface: {first}")
    return first, second
