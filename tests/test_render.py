"""Offscreen rendering of one bite transfer (mjxbite.render): frames, contact spheres, video, CLI.

Skipped with the reason when no GL backend starts (docs/rendering.md says what to install).
"""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

from mjxbite import render
from mjxbite.render import RenderBackendError, RenderStyle, force_color, frame_steps, render_bite
from mjxbite.schema import Phase
from mjxbite.trajectory import SHORT_TIMING, BiteParameters, TrajectoryTiming, plan_batch

SHORT = SHORT_TIMING
DT = 2e-3
OPTIMUM = BiteParameters(90, 70, 90, 10)
SMALL = RenderStyle(width=320, height=240)


@pytest.fixture(scope="module")
def backend() -> str:
    try:
        return render.gl_backend()
    except RenderBackendError as exc:
        pytest.skip(f"no GL backend for offscreen rendering: {exc}")


@pytest.fixture(scope="module")
def settle_and_closing(backend: str) -> render.RenderedBite:
    plan = plan_batch([OPTIMUM], SHORT, DT)
    settle = int(frame_steps(plan, phase="settle")[0])
    closing = int(frame_steps(plan, phase="closing", phase_fraction=0.9)[0])
    return render_bite(OPTIMUM, timing=SHORT, dt=DT, times_s=[settle * DT, closing * DT], style=SMALL)


def test_force_color_runs_blue_green_red() -> None:
    rgba = force_color(np.array([0.0, 0.5, 1.0, 7.0]))
    assert rgba.shape == (4, 4)
    np.testing.assert_allclose(rgba[0, :3], [0, 0, 1])
    np.testing.assert_allclose(rgba[1, :3], [0, 1, 0])
    np.testing.assert_allclose(rgba[2, :3], [1, 0, 0])
    np.testing.assert_allclose(rgba[3], rgba[2])  # clamped


def test_frame_steps_pick_phase_middle_time_and_fps() -> None:
    plan = plan_batch([OPTIMUM], SHORT, DT)
    closing = np.flatnonzero(plan.phase[0] == Phase.CLOSING)
    (mid,) = frame_steps(plan, phase="closing")
    assert mid == closing[len(closing) // 2] or abs(mid - closing.mean()) <= 1
    assert frame_steps(plan, times_s=[0.5])[0] == 250
    every = frame_steps(plan, fps=10)
    assert every[0] == 0 and np.all(np.diff(every) == 50)
    with pytest.raises(ValueError, match="unknown phase"):
        frame_steps(plan, phase="chewing")
    with pytest.raises(ValueError, match="outside the trajectory"):
        frame_steps(plan, times_s=[1e3])


def test_frame_has_size_and_shows_the_head(settle_and_closing: render.RenderedBite) -> None:
    frames = settle_and_closing.frames
    assert frames.shape == (2, SMALL.height, SMALL.width, 3) and frames.dtype == np.uint8
    for frame in frames:
        assert frame.reshape(-1, 3).std(axis=0).max() > 10  # not blank
        rgb = frame.astype(int)
        skin = (rgb[..., 0] > rgb[..., 2] + 15) & (rgb[..., 0] > 120)  # the head's warm skin tone
        assert skin.mean() > 0.05, f"only {skin.mean():.1%} of pixels have the head's colour"


def test_contact_spheres_appear_only_with_forces(settle_and_closing: render.RenderedBite) -> None:
    bite = settle_and_closing
    assert list(bite.phases) == [Phase.SETTLE, Phase.CLOSING]
    assert bite.n_contact_geoms[0] == 0 and bite.max_force_n[0] == 0.0  # spoon outside the mouth
    assert bite.max_force_n[1] > 0 and bite.n_contact_geoms[1] > 0

    # Spheres are coloured blue..red: some strongly coloured pixels appear at the closing frame only.
    def vivid(frame: np.ndarray) -> int:
        return int((frame.max(axis=-1).astype(int) - frame.min(axis=-1) > 120).sum())

    assert vivid(bite.frames[1]) > vivid(bite.frames[0])


@pytest.mark.skipif(importlib.util.find_spec("imageio_ffmpeg") is None, reason=render.FFMPEG_HINT)
# imageio starts ffmpeg by fork + exec; JAX, imported by an earlier test file in the same pytest worker,
# warns on any fork (a fork that went on running Python could deadlock; one that execs at once cannot).
@pytest.mark.filterwarnings("ignore:os.fork\\(\\) was called:RuntimeWarning")
def test_mp4_is_written(backend: str, tmp_path) -> None:
    out = tmp_path / "bite.mp4"
    n = render.write_video(out, OPTIMUM, timing=SHORT, dt=DT, fps=4, style=RenderStyle(width=160, height=120))
    assert n >= 5
    assert out.stat().st_size > 1000
    import imageio.v2 as imageio

    with imageio.get_reader(str(out)) as reader:
        first = reader.get_data(0)
    assert first.shape == (120, 160, 3)


def test_cli_writes_png_from_config(backend: str, tmp_path, capsys) -> None:
    cfg = tmp_path / "short.toml"
    timing = "\n".join(f"{k} = {v}" for k, v in vars(SHORT).items() if v != getattr(TrajectoryTiming(), k))
    cfg.write_text(f'name = "short"\n[scene]\ntimestep_s = {DT}\n[timing]\n{timing}\n')
    out = tmp_path / "f.png"
    argv = ["--alpha", "90", "--depth", "70", "--beta", "90", "--exit-depth", "10", "--config", str(cfg)]
    rc = render.main([*argv, "--phase", "entry", "--out", str(out), "--width", "200", "--height", "150"])
    assert rc == 0, capsys.readouterr().err
    import imageio.v2 as imageio

    assert imageio.imread(out).shape[:2] == (150, 200)
    assert "entry" in capsys.readouterr().out


def test_cli_exits_2_with_one_line_without_gl(monkeypatch, tmp_path, capsys) -> None:
    def no_gl(preferred=None):
        raise RenderBackendError(f"no OpenGL backend could start (egl: test); {render.INSTALL_HINT}")

    monkeypatch.setattr(render, "gl_backend", no_gl)
    rc = render.main(["--out", str(tmp_path / "x.png")])
    err = capsys.readouterr().err.strip()
    assert rc == 2
    assert len(err.splitlines()) == 1 and "apt-get install" in err


def test_cli_rejects_other_extensions(tmp_path, capsys) -> None:
    assert render.main(["--out", str(tmp_path / "x.gif")]) == 2
    assert ".mp4 or .png" in capsys.readouterr().err


def test_skin_coloured_by_per_vertex_impulse(backend: str) -> None:
    plan = plan_batch([OPTIMUM], SHORT, DT)
    closing = int(frame_steps(plan, phase="closing", phase_fraction=0.9)[0])
    style = RenderStyle(width=320, height=240, contacts=False, vertex_map="impulse", vertex_scale=5.0)
    frames = render_bite(OPTIMUM, timing=SHORT, dt=DT, times_s=[DT, closing * DT], style=style)
    plain = render_bite(
        OPTIMUM,
        timing=SHORT,
        dt=DT,
        times_s=[closing * DT],
        style=RenderStyle(width=320, height=240, contacts=False),
    )
    assert frames.n_contact_geoms.tolist() == [0, 0]  # no contact spheres: the vertices carry the colour
    # In contact, the coloured vertices change the frame against the same frame without them.
    assert np.abs(frames.frames[1].astype(int) - plain.frames[0].astype(int)).max() > 100
    with pytest.raises(ValueError, match="vertex_map"):
        RenderStyle(vertex_map="pressure")
