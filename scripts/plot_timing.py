#!/usr/bin/python3
"""Timing plots of the AutonoVi paper ("Timing Results") from a density sweep.

Usage:
    scripts/plot_timing.py OUT/sweep.csv [--out DIR]
    scripts/plot_timing.py OUT            (the sweep's output directory)

Reads the sweep CSV (written by `autonovi sweep`, one row per run) and, for
every finished run, its planner.csv (one row per planning update, logged by
the planner in the co-simulation; each run's first update, which pays one-time
set-up costs, is left out unless --keep-first). Writes, next to the CSV unless --out:

    collision_per_trajectory.png  collision-avoidance time of one trajectory
                                  (collision_ms / collision_checked) vs the
                                  number of nearby entities (neighbors)
    cost_vs_candidates.png        cost-function evaluation time (cost_ms) vs
                                  the number of candidate trajectories costed
    time_vs_candidates.png        per update against the candidate
                                  trajectories sampled (candidates; a sweep's
                                  --candidates list spreads it): the total
                                  update time, and the collision checking
                                  (collision_ms) and cost evaluation
                                  (cost_ms) of all of them
    total_time.png                total planning update time: histogram and
                                  vs the number of nearby entities
    total_vs_density.png          p50 / p99 of the update time per run vs the
                                  sweep's density (vehicles/km/lane): median
                                  over the runs of a density, bars from the
                                  smallest to the largest, and a fit
    timing_fits.json              slope, intercept, R^2 and point count of
                                  every linear fit

Each scatter has a least-squares line y = a + b x and its R^2 = 1 - SS_res /
SS_tot. No point is cut off: when the slowest updates are more than 10x the
90th percentile the axis is logarithmic. Only Debian's python3-matplotlib and python3-numpy are needed.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import run_dir_schema  # noqa: E402  (scripts/run_dir_schema.py)


def linear_fit(x, y):
    """Least squares y = a + b x; returns (a, b, r2)."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if len(x) < 2 or np.ptp(x) == 0:
        return float(np.mean(y)) if len(y) else float("nan"), 0.0, float("nan")
    b, a = np.polyfit(x, y, 1)
    ss_res = float(np.sum((y - (a + b * x)) ** 2))
    ss_tot = float(np.sum((y - np.mean(y)) ** 2))
    r2 = 1.0 - ss_res / ss_tot if ss_tot > 0 else float("nan")
    return float(a), float(b), r2


def find_run_dir(row, csv_dir):
    cands = [row.get(SWEEP_RUN_DIR, ""), os.path.join(csv_dir, row.get(SWEEP_RUN_DIR, "")),
             os.path.join(csv_dir, "runs", row.get(SWEEP_RUN_ID, ""))]
    for c in cands:
        if c and os.path.isfile(os.path.join(c, "planner.csv")):
            return c
    return None


SWEEP_STATE, SWEEP_RUN_DIR, SWEEP_RUN_ID, SWEEP_DENSITY, SWEEP_VEHICLE = run_dir_schema.columns(
    "sweep.csv", "state", "run_dir", "run_id", "vehicles_per_km_lane", "vehicle")
PLANNER_COLUMNS = run_dir_schema.columns("planner.csv", "neighbors", "candidates", "collision_checked",
                                         "costed", "collision_ms", "cost_ms", "total_ms")


def read_planner(path):
    cols = {k: [] for k in PLANNER_COLUMNS}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            try:
                vals = {k: float(r[k]) for k in cols}
            except (KeyError, TypeError, ValueError):
                continue  # incomplete last line of a killed run
            for k, v in vals.items():
                cols[k].append(v)
    return {k: np.asarray(v) for k, v in cols.items()}


def load(csv_path, keep_first=False):
    csv_dir = os.path.dirname(os.path.abspath(csv_path))
    runs, updates = [], {k: [] for k in ("neighbors", "candidates", "collision_checked", "costed",
                                          "collision_ms", "cost_ms", "total_ms", "density")}
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            if row.get(SWEEP_STATE) not in ("done", "skipped"):
                continue
            d = find_run_dir(row, csv_dir)
            if d is None:
                continue
            p = read_planner(os.path.join(d, "planner.csv"))
            if not keep_first:  # the first update of a run pays one-time set-up costs
                p = {k: v[1:] for k, v in p.items()}
            if len(p["total_ms"]) == 0:
                continue
            dens = float(row.get(SWEEP_DENSITY) or 0)
            for k in p:
                updates[k].append(p[k])
            updates["density"].append(np.full(len(p["total_ms"]), dens))
            runs.append({"density": dens, "vehicle": row.get(SWEEP_VEHICLE, ""),
                         "p50": float(np.percentile(p["total_ms"], 50)),
                         "p99": float(np.percentile(p["total_ms"], 99))})
    if not runs:
        return runs, None
    return runs, {k: np.concatenate(v) for k, v in updates.items()}


def medians_per_x(x, y, min_points=3, max_bins=40):
    """Median of y per distinct x (the counts are integers), or per equal-width
    bin when there are many distinct x. Medians are robust to the occasional
    slow update (a cache-cold one; with wall-clock stage times, one stretched
    by the OS scheduling another process: sweeps time in the planner thread's
    CPU time, config.json "planner_clock"); bins with fewer than min_points
    updates are dropped."""
    ux = np.unique(x)
    if len(ux) > max_bins:
        edges = np.linspace(float(np.min(x)), float(np.max(x)), max_bins + 1)
        idx = np.clip(np.digitize(x, edges) - 1, 0, max_bins - 1)
        groups = [(0.5 * (edges[i] + edges[i + 1]), y[idx == i]) for i in range(max_bins)]
    else:
        groups = [(float(v), y[x == v]) for v in ux]
    gx = np.array([g[0] for g in groups if len(g[1]) >= min_points])
    gy = np.array([float(np.median(g[1])) for g in groups if len(g[1]) >= min_points])
    return gx, gy


def wide_range(y):
    """True when y's maximum is more than 10x its 90th percentile and every
    value is positive: a linear axis would squash the bulk into its bottom
    tenth, so the plots switch to a log axis rather than cut the maximum off."""
    y = np.asarray(y, dtype=float)
    if len(y) == 0 or np.min(y) <= 0:
        return False
    return float(np.max(y)) > 10.0 * float(np.percentile(y, 90))


def density_fit(ax, runs, key, marker, label):
    """Per density: the median over the runs of each run's p50 (or p99), with
    error bars from the smallest to the largest run; a least-squares line
    through the per-run values and its R^2."""
    d = np.array([r["density"] for r in runs])
    v = np.array([r[key] for r in runs])
    ux = np.unique(d)
    med = np.array([float(np.median(v[d == x])) for x in ux])
    lo = med - np.array([float(np.min(v[d == x])) for x in ux])
    hi = np.array([float(np.max(v[d == x])) for x in ux]) - med
    line = ax.errorbar(ux, med, yerr=[lo, hi], fmt=marker, capsize=3,
                       label=f"{label}: median over runs, bars min..max")
    a, b, r2 = linear_fit(d, v)
    if len(ux) >= 2 and np.isfinite(b):
        xs = np.linspace(float(np.min(d)), float(np.max(d)), 50)
        ax.plot(xs, a + b * xs, "-", lw=1.2, color=line[0].get_color(),
                label=f"{label} fit y = {a:.4g} + {b:.4g} x, R\u00b2 = {r2:.3f}")
    return {"intercept": a, "slope": b, "r2": r2, "points": int(len(v)), "densities": int(len(ux))}


def scatter_fit(ax, x, y, xlabel, ylabel, title, color):
    a, b, r2 = linear_fit(x, y)
    ax.scatter(x, y, s=4, alpha=0.25, color=color, label="planning updates")
    gx, gy = medians_per_x(x, y)
    ma = mb = mr2 = float("nan")
    if len(gx) >= 2:
        ma, mb, mr2 = linear_fit(gx, gy)
        ax.plot(gx, gy, "o", ms=4, color="black", label="median per count")
    if np.isfinite(b) and len(x) >= 2:
        xs = np.linspace(float(np.min(x)), float(np.max(x)), 50)
        ax.plot(xs, a + b * xs, "-", color="red", lw=1.5,
                label=f"fit (all updates) y = {a:.4g} + {b:.4g} x, R\u00b2 = {r2:.3f}")
        if np.isfinite(mb):
            ax.plot(xs, ma + mb * xs, "--", color="black", lw=1.5,
                    label=f"fit (medians) y = {ma:.4g} + {mb:.4g} x, R\u00b2 = {mr2:.3f}")
    # Every point stays on the chart: a log axis when the slowest updates
    # (the OS scheduling another process mid-update) are far above the bulk.
    log = wide_range(y)
    if log:
        ax.set_yscale("log")
    else:
        ax.set_ylim(0, 1.05 * float(np.max(y)) if len(y) else 1.0)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel + (" (log scale)" if log else ""))
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    return {"intercept": a, "slope": b, "r2": r2, "points": int(len(x)),
            "median_fit": {"intercept": ma, "slope": mb, "r2": mr2, "groups": int(len(gx))}}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sweep", help="sweep.csv or the sweep's output directory")
    ap.add_argument("--out", help="directory for the PNGs (default: next to the CSV)")
    ap.add_argument("--keep-first", action="store_true",
                    help="keep each run's first planning update (dropped by default: cold start)")
    args = ap.parse_args()
    csv_path = args.sweep
    if os.path.isdir(csv_path):
        csv_path = os.path.join(csv_path, "sweep.csv")
    if not os.path.isfile(csv_path):
        sys.exit(f"plot_timing: {csv_path}: no such sweep CSV")
    out = args.out or os.path.dirname(os.path.abspath(csv_path))
    os.makedirs(out, exist_ok=True)
    runs, u = load(csv_path, args.keep_first)
    if u is None:
        sys.exit(f"plot_timing: {csv_path}: no finished run with a planner.csv (AutonoVi driver)")
    fits = {}

    m = u["collision_checked"] > 0
    fig, ax = plt.subplots(figsize=(7, 4.5))
    fits["collision_per_trajectory_vs_neighbors"] = scatter_fit(
        ax, u["neighbors"][m], u["collision_ms"][m] / u["collision_checked"][m],
        "nearby entities (neighbors)", "collision avoidance per trajectory (ms)",
        "Collision-avoidance time of one trajectory", "tab:blue")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "collision_per_trajectory.png"), dpi=120)
    plt.close(fig)

    m = u["costed"] > 0
    fig, ax = plt.subplots(figsize=(7, 4.5))
    fits["cost_vs_candidates"] = scatter_fit(
        ax, u["costed"][m], u["cost_ms"][m], "candidate trajectories costed",
        "cost evaluation per update (ms)", "Cost-function evaluation time", "tab:green")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "cost_vs_candidates.png"), dpi=120)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.5))
    fits["total_vs_candidates"] = scatter_fit(
        a1, u["candidates"], u["total_ms"], "candidate trajectories sampled (candidates)",
        "planning update time (ms)", "Total update time vs candidates", "tab:purple")
    fits["collision_and_cost_vs_candidates"] = scatter_fit(
        a2, u["candidates"], u["collision_ms"] + u["cost_ms"], "candidate trajectories sampled (candidates)",
        "collision checking + cost evaluation (ms)", "Selection time vs candidates", "tab:orange")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "time_vs_candidates.png"), dpi=120)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.5))
    t = u["total_ms"]
    if wide_range(t):  # log-spaced bins over the whole range: the slowest update is drawn
        a1.hist(t, bins=np.geomspace(float(np.min(t)), float(np.max(t)), 61), color="tab:purple", alpha=0.8)
        a1.set_xscale("log")
    else:
        a1.hist(t, bins=60, range=(0.0, float(np.max(t))), color="tab:purple", alpha=0.8)
    for q, ls in ((50, "--"), (99, ":")):
        v = float(np.percentile(t, q))
        a1.axvline(v, color="black", ls=ls, label=f"p{q} = {v:.3f} ms")
    a1.set_xlabel("planning update time (ms)")
    a1.set_ylabel("updates")
    a1.set_title(f"Total planning update time ({len(t)} updates, {len(runs)} runs)")
    a1.legend(fontsize=8)
    a1.grid(alpha=0.3)
    fits["total_vs_neighbors"] = scatter_fit(
        a2, u["neighbors"], t, "nearby entities (neighbors)", "planning update time (ms)",
        "Total update time vs nearby entities", "tab:purple")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "total_time.png"), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    fits["p50_vs_density"] = density_fit(ax, runs, "p50", "o", "p50 of a run")
    fits["p99_vs_density"] = density_fit(ax, runs, "p99", "^", "p99 of a run")
    ax.set_ylim(0, 1.1 * max(r["p99"] for r in runs))
    ax.set_xlabel("density (vehicles / km / lane)")
    ax.set_ylabel("planning update time (ms)")
    ax.set_title("Planning update time vs demand density")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "total_vs_density.png"), dpi=120)
    plt.close(fig)

    with open(os.path.join(out, "timing_fits.json"), "w") as f:
        json.dump(fits, f, indent=2)
    for name, fit in fits.items():
        if "median_fit" not in fit:
            print(f"{name}: y = {fit['intercept']:.5g} + {fit['slope']:.5g} x, R^2 = {fit['r2']:.3f} "
                  f"({fit['points']} runs, {fit['densities']} densities)")
            continue
        mf = fit["median_fit"]
        print(f"{name}: y = {fit['intercept']:.5g} + {fit['slope']:.5g} x, R^2 = {fit['r2']:.3f} "
              f"({fit['points']} updates); medians: y = {mf['intercept']:.5g} + {mf['slope']:.5g} x, "
              f"R^2 = {mf['r2']:.3f} ({mf['groups']} groups)")
    print(f"plot_timing: {len(runs)} runs -> {out}")


if __name__ == "__main__":
    main()
