"""docs/img/metrics_release_spike.png: the paper's f_t, the summed soft-tissue force and its robust peak
over one bite (the paper's optimum, default config, C MuJoCo), and the numbers docs/metrics.md quotes.

    python docs/figures/metrics_figure.py [--out docs/img/metrics_release_spike.png]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from mjxbite.metrics import ROBUST_WINDOW_S, moving_mean  # noqa: E402
from mjxbite.run import simulate_bite  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", type=Path, default=Path("docs/img/metrics_release_spike.png"))
    args = parser.parse_args()
    bite = simulate_bite(90, 70, 90, 10, engine="cpu")
    dt = bite.dt
    t = np.arange(bite.nstep) * dt
    f_t = bite.traces["force_mean_n"].astype(float)
    soft = bite.traces["soft_force_n"].astype(float)
    count = bite.traces["contact_count"].astype(int)
    robust = moving_mean(soft[None], round(ROBUST_WINDOW_S / dt))[0]
    k = int(np.argmax(f_t))
    numbers = {
        "f_t_peak_n": float(f_t[k]),
        "f_t_peak_time_s": float(t[k]),
        "contacts_at_f_t_peak": int(count[k]),
        "soft_peak_n": float(soft.max()),
        "soft_peak_time_s": float(t[int(np.argmax(soft))]),
        "soft_robust_peak_n": float(robust.max()),
        "soft_robust_peak_time_s": float(t[int(np.argmax(robust))]),
        "metrics": {
            m: bite.metrics[m]
            for m in (
                "peak_force_n",
                "soft_peak_force_n",
                "soft_robust_peak_force_n",
                "soft_impulse_n_s",
                "peak_vertex_load_n",
                "peak_pressure_kpa",
            )
        },
    }
    print(json.dumps(numbers, indent=1))
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    axes[0].plot(t, f_t, lw=0.8, label="f_t (mean per contact, the paper's)")
    axes[0].plot(t, count / 10.0, lw=0.6, color="0.6", label="contacts / 10")
    axes[0].axvline(t[k], color="r", ls=":", lw=0.8)
    axes[0].set_ylabel("N")
    axes[0].legend(loc="upper left", fontsize=8)
    axes[0].set_title(f"90/70/90/10: f_t peaks at {f_t[k]:.1f} N on a step with {count[k]} contact(s)")
    axes[1].plot(t, soft, lw=0.8, label="summed soft-tissue force")
    axes[1].plot(t, robust, lw=1.2, label=f"its {ROBUST_WINDOW_S * 1000:.0f} ms moving mean (robust peak)")
    axes[1].axvline(t[k], color="r", ls=":", lw=0.8)
    axes[1].set_xlabel("time (s)")
    axes[1].set_ylabel("N")
    axes[1].legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
