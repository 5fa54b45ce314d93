"""fTetWild (pytetwild) in a child process, stopped after a time limit.

fTetWild 0.2.3 finishes most inputs in seconds but runs on for many minutes on a few, not reproducibly
(in CI a build's run went past 900 s, and a default rebuild past 300 s, where the same inputs take
seconds here). A call in this process cannot be interrupted, so each run goes to a child that is killed
at the limit; the caller then tries a nearby input. The child is ``python -m mjxbite.head.tetwild``,
which imports numpy and pytetwild only (a multiprocessing child would import the parent's main module
again: ~3 s a run under ``python -m mjxbite.head``, against ~0.5 s this way); the arrays travel as
``.npz`` over its stdin and stdout.
"""

from __future__ import annotations

import io
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["TETWILD_TIME_LIMIT_S", "tetwild"]

#: How long one fTetWild run may take: ten times a build's runs on the 2-core CI machine (~10 s for the
#: default head's and a graded head's, two builds at once), so a run past it is one of fTetWild's stalls.
TETWILD_TIME_LIMIT_S = 120.0


def tetwild(
    verts: np.ndarray, faces: np.ndarray, *, time_limit_s: float = TETWILD_TIME_LIMIT_S, **options: Any
) -> tuple[np.ndarray, np.ndarray]:
    """``pytetwild.tetrahedralize(verts, faces, **options)`` -> (vertices (n, 3) float64, tetrahedra
    (m, 4) int64), run in a child process. TimeoutError when it runs past ``time_limit_s`` (the child is
    killed); RuntimeError when fTetWild fails or its process dies. ``options`` must be JSON values."""
    sent = io.BytesIO()
    np.savez(
        sent,
        verts=np.asarray(verts, np.float64),
        faces=np.asarray(faces, np.int32),
        options=json.dumps(options),
    )
    # the child must find this mjxbite, installed or not
    package_root = str(Path(__file__).resolve().parents[2])
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join(filter(None, [package_root, os.environ.get("PYTHONPATH")])),
    }
    try:  # subprocess.run kills the child at the timeout
        child = subprocess.run(
            [sys.executable, "-m", __name__],
            input=sent.getvalue(),
            capture_output=True,
            timeout=time_limit_s,
            env=env,
        )
    except subprocess.TimeoutExpired:
        raise TimeoutError(
            f"fTetWild ran past {time_limit_s:g} s on a {len(verts)}-vertex surface and was stopped"
        ) from None
    if child.returncode != 0:
        last = child.stderr.decode(errors="replace").strip().splitlines()[-1:] or ["no message"]
        raise RuntimeError(
            f"fTetWild failed on a {len(verts)}-vertex surface (exit code {child.returncode}): {last[0]}"
        )
    with np.load(io.BytesIO(child.stdout)) as result:
        return result["verts"], result["tets"]


def _serve() -> None:
    """The child's side: the arrays and options from stdin, the mesh to stdout; fTetWild's own output to
    stderr, so that it cannot mix into the arrays."""
    import pytetwild

    with np.load(io.BytesIO(sys.stdin.buffer.read())) as received:
        verts, faces, options = received["verts"], received["faces"], json.loads(str(received["options"]))
    result = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)
    tv, tt = pytetwild.tetrahedralize(verts, faces, **options)
    reply = io.BytesIO()
    np.savez(reply, verts=np.asarray(tv, np.float64), tets=np.asarray(tt, np.int64))
    result.write(reply.getvalue())
    result.close()


if __name__ == "__main__":
    _serve()
