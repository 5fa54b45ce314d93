"""Draw docs/img/trajectory.png: the four bite parameters (paper Fig. 3 style) and one phase timeline.

Run from the repository root: ``python docs/figures/trajectory_figure.py``. Everything drawn comes from
``mjxbite.trajectory.plan_batch``, so the figure shows the convention the code implements.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))  # run from a checkout without installing

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from mjxbite.schema import Phase  # noqa: E402
from mjxbite.trajectory import SEGMENT_NAMES, TrajectoryTiming, plan_batch, spoon_axis  # noqa: E402

OUT = Path(__file__).resolve().parents[1] / "img" / "trajectory.png"
SEG = {name: k for k, name in enumerate(SEGMENT_NAMES)}
TIMING = TrajectoryTiming()
DT = 0.002
BOWL_MM, HANDLE_MM = 60.0, 140.0  # bowl length from the paper; handle length only for the drawing


def head(ax: plt.Axes) -> None:
    """Schematic sagittal head profile facing +x, lips at the origin, mouth open."""
    face = np.array(
        [[2, 95], [6, 60], [8, 42], [24, 30], [8, 22], [10, 14], [6, 7], [0, 5]]
    )  # forehead, nose, upper lip
    chin = np.array([[0, -7], [7, -10], [5, -22], [10, -40], [0, -55], [-25, -70], [-70, -75]])
    cavity_top = np.array([[0, 5], [-10, 10], [-35, 20], [-70, 22], [-95, 12], [-100, -5]])
    cavity_bot = np.array([[0, -7], [-10, -12], [-30, -16], [-60, -14], [-90, -10], [-100, -5]])
    kw = {"color": "0.35", "lw": 1.2}
    for line in (face, chin):
        ax.plot(line[:, 0], line[:, 1], **kw)
    ax.fill(
        np.r_[cavity_top[:, 0], cavity_bot[::-1, 0]],
        np.r_[cavity_top[:, 1], cavity_bot[::-1, 1]],
        color="#f4d6d6",
        ec="0.55",
        lw=0.8,
        zorder=0,
    )
    ax.axvline(0, color="0.7", lw=0.6, ls=":", zorder=0)  # face plane through the lips
    ax.plot(0, 0, "k+", ms=8)
    ax.set_aspect("equal")
    ax.set_xlim(-115, 165)
    ax.set_ylim(-80, 100)
    ax.set_xticks([-100, -50, 0, 50, 100, 150])
    ax.tick_params(labelsize=7)


def spoon(ax: plt.Axes, tip_mm: np.ndarray, axis: np.ndarray, color: str, alpha: float = 1.0) -> None:
    """Spoon side view: bowl (thick) from the tip back BOWL_MM, then the handle."""
    tip = np.array([tip_mm[0], tip_mm[2]])
    back = -np.array([axis[0], axis[2]])
    bowl_end = tip + BOWL_MM * back
    ax.plot(*np.c_[tip, bowl_end], color=color, lw=4.5, solid_capstyle="round", alpha=alpha)
    ax.plot(*np.c_[bowl_end, bowl_end + HANDLE_MM * back], color=color, lw=1.8, alpha=alpha)
    ax.plot(*tip, "o", color=color, ms=3.5, alpha=alpha)


def pose(batch, b: int, t: int) -> tuple[np.ndarray, np.ndarray]:
    return batch.spoon_pos[b, t] * 1e3, spoon_axis(batch.spoon_quat[b, t])


def angle_arc(ax: plt.Axes, angle_deg: float, radius: float, label: str, color: str) -> None:
    """Arc from the face's up direction (+z) to the handle direction, centred on the lip centre."""
    th = np.deg2rad(np.linspace(0, angle_deg, 60))
    ax.plot(radius * np.sin(th), radius * np.cos(th), color=color, lw=0.9)
    ax.text(radius * np.sin(th[-1]) + 3, radius * np.cos(th[-1]) + 3, label, color=color, fontsize=8)


def main() -> None:
    colors = ["tab:blue", "tab:green", "tab:red"]
    fig = plt.figure(figsize=(10, 10.5))
    grid = fig.add_gridspec(3, 2, height_ratios=[1, 1, 0.9], hspace=0.35, wspace=0.12)

    # (a) entry angle: start pose p(alpha), 50 mm out on the entry line.
    ax = fig.add_subplot(grid[0, 0])
    head(ax)
    alphas = [80, 90, 110]
    b = plan_batch(np.array([[a, 70, 90, 10] for a in alphas], float), TIMING, DT)
    for i, a in enumerate(alphas):
        spoon(ax, *pose(b, i, b.segment_end[i, SEG["insert"]] - 1), colors[i], 0.25)
        spoon(ax, *pose(b, i, b.segment_end[i, SEG["pre_entry_arc"]] - 1), colors[i])
        angle_arc(ax, a, 28 + 14 * i, f"{a}°", colors[i])
    ax.annotate("", xy=(0, 60), xytext=(0, 0), arrowprops={"arrowstyle": "->", "color": "k", "lw": 0.8})
    ax.text(-3, 62, "+z (up)", fontsize=7, ha="right")
    ax.set_title(r"(a) entry angle $\alpha$: handle vs. face-up; start pose $p$ 50 mm out", fontsize=9)

    # (b) insertion depth d along u(alpha) at alpha = 90.
    ax = fig.add_subplot(grid[0, 1])
    head(ax)
    depths = [50, 70, 100]
    b = plan_batch(np.array([[90, d, 90, 0] for d in depths], float), TIMING, DT)
    for i, d in enumerate(depths):
        tip, axis = pose(b, i, b.segment_end[i, SEG["insert"]] - 1)
        spoon(ax, tip, axis, colors[i], 0.6)
        ax.annotate(
            "",
            xy=(tip[0], -30 - 10 * i),
            xytext=(0, -30 - 10 * i),
            arrowprops={"arrowstyle": "<->", "color": colors[i], "lw": 0.8},
        )
        ax.text(tip[0] / 2, -29 - 10 * i, f"d={d}", color=colors[i], fontsize=7, ha="center", va="bottom")
    ax.set_title("(b) insertion depth $d$: tip distance past the lips along the spoon", fontsize=9)

    # (c) exit angle beta: pivot about the lip centre at depth e, then withdraw along u(beta).
    ax = fig.add_subplot(grid[1, 0])
    head(ax)
    betas = [80, 90, 120]
    b = plan_batch(np.array([[90, 70, be, 20] for be in betas], float), TIMING, DT)
    spoon(ax, *pose(b, 1, b.segment_end[1, SEG["retract"]] - 1), "0.5", 0.35)
    for i, be in enumerate(betas):
        spoon(ax, *pose(b, i, b.segment_end[i, SEG["pivot"]] - 1), colors[i])
        out, _ = pose(b, i, b.segment_end[i, SEG["withdraw"]] - 1)
        ax.plot(out[0], out[2], "o", mfc="none", color=colors[i], ms=5)
        angle_arc(ax, be, 28 + 14 * i, f"{be}°", colors[i])
    ax.set_title(r"(c) exit angle $\beta$: pivot about the lips at depth $e$ (here 20 mm)", fontsize=9)
    ax.text(
        40, 85, "grey: retracted to e at alpha=90\no: tip after withdrawal (50 mm out)", fontsize=7, va="top"
    )

    # (d) exit depth e: retract along u(alpha) from d to e before the pivot.
    ax = fig.add_subplot(grid[1, 1])
    head(ax)
    exits = [0, 20, 40]
    b = plan_batch(np.array([[90, 70, 110, e] for e in exits], float), TIMING, DT)
    spoon(ax, *pose(b, 0, b.segment_end[0, SEG["insert"]] - 1), "0.5", 0.35)
    for i, e in enumerate(exits):
        tip, axis = pose(b, i, b.segment_end[i, SEG["retract"]] - 1)
        spoon(ax, tip, axis, colors[i], 0.8)
        piv, paxis = pose(b, i, b.segment_end[i, SEG["pivot"]] - 1)
        spoon(ax, piv, paxis, colors[i], 0.25)
        ax.plot(tip[0], tip[2], "|", color=colors[i], ms=14, mew=2)
        ax.text(tip[0], 9 + 9 * i, f"e={e}", color=colors[i], fontsize=7, ha="center")
    ax.set_title(r"(d) exit depth $e$: retract to $e$, then pivot ($\beta$=110°, faint)", fontsize=9)

    # Timeline of the paper's "suboptimal" set: the rotation inside the mouth shows as the angle change.
    ax = fig.add_subplot(grid[2, :])
    b = plan_batch(np.array([[100, 80, 80, 40], [90, 70, 90, 10]], float), TIMING, DT)
    t = np.arange(b.nstep) * DT
    n = b.length[0]
    tip = b.spoon_pos[0, :n] * 1e3
    ang = np.rad2deg(np.arccos(-spoon_axis(b.spoon_quat[0, :n])[:, 2]))
    ax.plot(t[:n], tip[:, 0], label="tip x [mm]")
    ax.plot(t[:n], tip[:, 2], label="tip z [mm]")
    ax.plot(t[:n], ang - 90, label="spoon angle − 90 [deg]")
    ax.plot(t[:n], np.rad2deg(b.jaw_target_rad[0, :n]), label="jaw target [deg]", color="k", lw=1)
    m = b.length[1]
    ax.plot(t[:m], b.spoon_pos[1, :m, 0] * 1e3, ":", color="tab:blue", label="tip x, 90/70/90/10")
    shade = {Phase.SETTLE: "0.9", Phase.ENTRY: "#dbe8f6", Phase.CLOSING: "#f6e3c8", Phase.BITE: "#f6d0d0"}
    shade[Phase.EXIT] = "#dcf0dc"
    for ph, c in shade.items():
        steps = np.flatnonzero(b.phase[0] == ph)
        ax.axvspan(t[steps[0]], t[steps[-1]] + DT, color=c, zorder=0)
        ax.text((t[steps[0]] + t[steps[-1]]) / 2, 103, ph.name, ha="center", fontsize=7)
    ax.axvline(b.bite_check_step[0] * DT, color="k", ls="--", lw=0.8)
    ax.text(b.bite_check_step[0] * DT, -95, " bite check", fontsize=7)
    ax.set_ylim(-100, 100)
    ax.set_xlim(0, t[n - 1])
    ax.set_xlabel("time [s]")
    ax.set_title(
        r"(e) timeline, $\alpha$=100°, $d$=80 mm, $\beta$=80°, $e$=40 mm (dotted: 90/70/90/10)",
        fontsize=9,
        pad=14,
    )
    ax.legend(fontsize=7, ncol=5, loc="upper center", bbox_to_anchor=(0.5, -0.16), frameon=False)
    ax.tick_params(labelsize=7)

    fig.suptitle(
        "Bite parameters in the mouth frame (mm): +x out of the mouth towards the robot, +z up, lip centre at +",
        fontsize=10,
        y=0.93,
    )
    OUT.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(OUT, dpi=130, bbox_inches="tight")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
