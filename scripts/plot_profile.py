#!/usr/bin/env python3
"""Plot profiling trial data against the piecewise-quadratic fits.

usage: plot_profile.py DATA.csv OUT.png [TITLE]
DATA.csv has columns trial,x,y,fit (written by `autonovi profile --plot`).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {
    "max_accel": ("speed (m/s)", "max acceleration (m/s^2)"),
    "max_brake": ("speed (m/s)", "max braking (m/s^2)"),
    "steer_rate": ("|steering angle| (rad)", "steering rate (rad/s)"),
}


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    rows = {}
    with open(argv[1], newline="") as f:
        for r in csv.DictReader(f):
            rows.setdefault(r["trial"], []).append((float(r["x"]), float(r["y"]), float(r["fit"])))
    fig, axes = plt.subplots(1, len(LABELS), figsize=(15, 4.2))
    for ax, (name, (xl, yl)) in zip(axes, LABELS.items()):
        pts = sorted(rows.get(name, []))
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], ".", ms=3, label="trial data (60 Hz)")
            ax.plot([p[0] for p in pts], [p[2] for p in pts], "-", lw=1.5, label="piecewise quadratic fit")
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.set_title(name)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    if len(argv) > 3:
        fig.suptitle(argv[3])
    fig.tight_layout()
    fig.savefig(argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
