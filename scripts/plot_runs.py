#!/usr/bin/python3
"""Plots of a suite (or any directory of runs): for every scenario variant,
PNGs of the ego's speed profile, its lateral position along the route (the
distance from the road's right edge against the distance driven: lane changes
and swerves are steps and bumps), and its gaps to the nearest vehicle /
pedestrian / cyclist over time (one panel per kind the runs met), each with
one line per vehicle x driver (colour by vehicle, AutonoVi solid, SUMO's driver
dashed; later lines thinner with shifted markers, so identical lines stay
visible).

Usage: scripts/plot_runs.py OUT_DIR [--data-dir DIR]

Reads every OUT_DIR/**/metrics.json (keys: scenario, vehicle, driver; the names come from
experiments/run_dir_schema.json through scripts/run_dir_schema.py) and the
trace.csv beside it (written by experiments/metrics.cc WriteTraceCsv: time_s,
x_m, y_m, speed_mps, gap_*_m, ttc_s, ...). Writes OUT_DIR/plots/<kind>_<id>.png
and OUT_DIR/plots/plots.md (a Markdown list of the images), plus three overview
figures with one panel per scenario variant: OUT_DIR/speed_profiles.png,
OUT_DIR/ego_paths.png and OUT_DIR/gaps.png (the nearest gap of any type). The lanes for the
lateral position come from the scenario's network (experiments/scenarios/<name>.json
-> "network", relative to the data dir, default: this repository).
Only Debian's python3-matplotlib and python3-numpy are needed.
"""
import argparse
import csv
import glob
import json
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import run_dir_schema  # noqa: E402  (scripts/run_dir_schema.py)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VEHICLE_COLORS = {"hatchback": "tab:blue", "sports": "tab:red", "suv": "tab:green"}
DRIVER_STYLES = {"autonovi": "-", "sumo": "--"}
TIME, X, Y, SPEED, LANE, TTC_ACTOR, GAP_VEHICLE, GAP_PEDESTRIAN, GAP_CYCLIST = run_dir_schema.columns(
    "trace.csv", "time_s", "x_m", "y_m", "speed_mps", "lane_id", "ttc_actor", "gap_vehicle_m",
    "gap_pedestrian_m", "gap_cyclist_m")
GAP_KEYS = ((GAP_VEHICLE, "vehicle"), (GAP_PEDESTRIAN, "pedestrian"), (GAP_CYCLIST, "cyclist"))
M_SCENARIO, M_VEHICLE, M_DRIVER = run_dir_schema.metrics("scenario", "vehicle", "driver")


def read_trace(path):
    """Columns of trace.csv as float arrays (NaN for empty cells)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {}
    if not rows:
        return cols
    cols["_lanes"] = [r.get(LANE, "") for r in rows]
    for key in rows[0].keys():
        if key in (LANE, TTC_ACTOR):  # the text columns
            continue
        cols[key] = np.array([float(r[key]) if r[key] not in ("", None) else np.nan for r in rows])
    return cols


def find_runs(out_dir):
    runs = []
    for mpath in sorted(glob.glob(os.path.join(out_dir, "**", "metrics.json"), recursive=True)):
        try:
            with open(mpath) as f:
                m = json.load(f)
        except (OSError, ValueError) as e:
            print(f"plot_runs: skipping {mpath}: {e}", file=sys.stderr)
            continue
        tpath = os.path.join(os.path.dirname(mpath), "trace.csv")
        trace = read_trace(tpath) if os.path.exists(tpath) else {}
        runs.append({"metrics": m, "trace": trace, "dir": os.path.dirname(mpath)})
    return runs


def lane_table(scenario, data_dir):
    """The lanes of the scenario's network: lane id -> (centre line as an Nx2
    array, centre's distance from its edge's right border in m). Internal
    (junction) lanes included. {} when the network is unknown."""
    name = scenario.split(":")[0]
    spath = os.path.join(data_dir, "experiments", "scenarios", name + ".json")
    try:
        with open(spath) as f:
            net = json.load(f)["network"]
        root = ET.parse(os.path.join(data_dir, net)).getroot()
    except (OSError, ValueError, KeyError, ET.ParseError):
        return {}
    table = {}
    for edge in root.iter("edge"):
        lanes = sorted(edge.iter("lane"), key=lambda l: int(l.get("index", "0")))
        right = 0.0  # SUMO's lane 0 is the rightmost
        for lane in lanes:
            width = float(lane.get("width", "3.2"))
            pts = [tuple(float(v) for v in p.split(",")[:2]) for p in lane.get("shape", "").split()]
            if len(pts) >= 2:
                table[lane.get("id")] = (np.array(pts), right + 0.5 * width)
            right += width
    return table


def signed_offset(shape, p):
    """Signed distance of point p from the polyline, left of its direction
    positive: the perpendicular distance to the line of its nearest segment
    (also beyond the polyline's ends, where a car entering or leaving a lane
    still is)."""
    a, b = shape[:-1], shape[1:]
    d = b - a
    l2 = np.maximum(np.sum(d * d, axis=1), 1e-12)
    u = np.clip(np.sum((p - a) * d, axis=1) / l2, 0.0, 1.0)
    q = a + u[:, None] * d
    k = int(np.argmin(np.hypot(p[0] - q[:, 0], p[1] - q[:, 1])))
    return float((d[k, 0] * (p[1] - a[k, 1]) - d[k, 1] * (p[0] - a[k, 0])) / np.sqrt(l2[k]))


def route_profile(t, lanes):
    """Distance driven (m, along the ego's own path) and lateral position: the
    ego centre's distance from the right border of the road it is on (its
    lane's place among the edge's lanes plus its offset from the lane's centre
    line). A lane change is a step of one lane width. NaN where the lane is
    unknown (off-lane, inside a junction, or the network could not be read)."""
    if X not in t or len(t[X]) == 0:
        return None, None
    x, y = t[X], t[Y]
    step = np.hypot(np.diff(x), np.diff(y))
    dist = np.concatenate([[0.0], np.cumsum(np.nan_to_num(step))])
    lat = np.full(len(x), np.nan)
    for i, lane in enumerate(t.get("_lanes", [])):
        # Inside a junction (internal lanes ':...') lanes cross and overlap:
        # no lateral position there, the line has a gap.
        if lane in lanes and not lane.startswith(":") and np.isfinite(x[i]) and np.isfinite(y[i]):
            shape, centre = lanes[lane]
            lat[i] = centre + signed_offset(shape, np.array([x[i], y[i]]))
    return dist, lat


def label(m):
    return f"{m.get(M_VEHICLE, '?')} / {m.get(M_DRIVER, '?')}"


VEHICLE_MARKERS = {"hatchback": "o", "sports": "s", "suv": "^"}


def style(m, i=0, n=1):
    """Colour by vehicle, line style by driver. Lines drawn later are thinner
    and carry markers at places shifted per line, so a line drawn exactly over
    another still shows both."""
    return dict(color=VEHICLE_COLORS.get(m.get(M_VEHICLE), "black"),
                linestyle=DRIVER_STYLES.get(m.get(M_DRIVER), ":"),
                linewidth=max(0.8, 2.6 - 0.5 * i), marker=VEHICLE_MARKERS.get(m.get(M_VEHICLE), "x"),
                markersize=4, markevery=(0.1 * i / max(1, n), 0.1), alpha=0.9)


def draw_speed(ax, runs, title):
    for i, r in enumerate(runs):
        t = r["trace"]
        if TIME in t:
            ax.plot(t[TIME], t[SPEED], label=label(r["metrics"]), **style(r["metrics"], i, len(runs)))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("ego speed (m/s)")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)


def draw_path(ax, runs, title, lanes):
    for i, r in enumerate(runs):
        dist, lat = route_profile(r["trace"], lanes)
        if dist is not None and np.any(np.isfinite(lat)):
            ax.plot(dist, lat, label=label(r["metrics"]), **style(r["metrics"], i, len(runs)))
    ax.set_ylim(bottom=min(0.0, ax.get_ylim()[0]), top=max(4.0, ax.get_ylim()[1]))  # at least a lane
    ax.ticklabel_format(axis="y", useOffset=False)
    ax.set_xlabel("distance driven (m)")
    ax.set_ylabel("from the road's right edge (m)")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)


def nearest_gap(t):
    cols = [t[k] for k, _ in GAP_KEYS if k in t]
    if not cols:
        return None
    with np.errstate(all="ignore"):
        stacked = np.vstack(cols)
        out = np.full(stacked.shape[1], np.nan)
        ok = np.any(np.isfinite(stacked), axis=0)
        out[ok] = np.nanmin(stacked[:, ok], axis=0)
    return out


def has_gap(runs, key=None):
    """True when some run has a finite gap of this kind (any kind for None)."""
    for r in runs:
        g = nearest_gap(r["trace"]) if key is None else r["trace"].get(key)
        if g is not None and np.any(np.isfinite(g)):
            return True
    return False


def draw_gap(ax, runs, title, key=None):
    for i, r in enumerate(runs):
        t = r["trace"]
        g = nearest_gap(t) if key is None else t.get(key)
        if g is not None and np.any(np.isfinite(g)):
            ax.plot(t[TIME], g, label=label(r["metrics"]), **style(r["metrics"], i, len(runs)))
    ax.set_ylabel("nearest gap (m)" if key is None else key.replace("_m", " (m)").replace("_", " "))
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)


def legend_once(fig, axes):
    handles, labels = [], []
    for ax in np.ravel(axes):
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    if handles:
        fig.legend(handles, labels, loc="lower center", ncol=min(6, len(labels)), fontsize=8)


def save(fig, path):
    fig.savefig(path, dpi=100)
    plt.close(fig)


def per_scenario(group, scenario, plot_dir, lanes):
    sid = scenario.replace(":", "-").replace("/", "_")
    files = [f"speed_{sid}.png", f"path_{sid}.png", f"gaps_{sid}.png"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    draw_speed(ax, group, f"{scenario}: speed profile")
    legend_once(fig, ax)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    save(fig, os.path.join(plot_dir, files[0]))
    fig, ax = plt.subplots(figsize=(8, 4.5))
    draw_path(ax, group, f"{scenario}: lateral position along the route (a lane change is a step)", lanes)
    legend_once(fig, ax)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    save(fig, os.path.join(plot_dir, files[1]))
    # One panel per kind of actor the runs met (no empty panels).
    kinds = [(k, n) for k, n in GAP_KEYS if has_gap(group, k)] or GAP_KEYS[:1]
    fig, axes = plt.subplots(len(kinds), 1, figsize=(8, 2.5 * len(kinds) + 1.0), sharex=True, squeeze=False)
    axes = axes[:, 0]
    for ax, (key, name) in zip(axes, kinds):
        draw_gap(ax, group, f"{scenario}: closest {name}" if ax is axes[0] else f"closest {name}", key)
    axes[-1].set_xlabel("time (s)")
    legend_once(fig, axes)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    save(fig, os.path.join(plot_dir, files[2]))
    return files


def overview(by_scenario, out_dir, lanes_of):
    for fname, kind in (("speed_profiles.png", "speed"), ("ego_paths.png", "path"),
                        ("gaps.png", "gap")):
        # Only scenarios with something to draw get a panel.
        if kind == "gap":
            names = [n for n in sorted(by_scenario) if has_gap(by_scenario[n])]
        else:
            names = [n for n in sorted(by_scenario) if any(TIME in r["trace"] for r in by_scenario[n])]
        names = names or sorted(by_scenario)
        ncols = min(3, len(names))
        nrows = max(1, (len(names) + ncols - 1) // ncols)
        fig, axes = plt.subplots(nrows, ncols, figsize=(5 * ncols, 3.4 * nrows), squeeze=False)
        for i, ax in enumerate(np.ravel(axes)):
            if i >= len(names):
                ax.axis("off")
                continue
            group = by_scenario[names[i]]
            if kind == "speed":
                draw_speed(ax, group, names[i])
            elif kind == "path":
                draw_path(ax, group, names[i], lanes_of(names[i]))
            else:
                draw_gap(ax, group, names[i])
                ax.set_xlabel("time (s)")
        legend_once(fig, axes)
        fig.tight_layout(rect=(0, 0.04, 1, 1))
        save(fig, os.path.join(out_dir, fname))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out_dir")
    ap.add_argument("--data-dir", default=os.environ.get("AUTONOVI_DATA_DIR", ROOT))
    args = ap.parse_args(argv)
    runs = find_runs(args.out_dir)
    if not runs:
        print(f"plot_runs: no metrics.json under {args.out_dir}", file=sys.stderr)
        return 2
    by_scenario = {}
    for r in runs:
        by_scenario.setdefault(r["metrics"].get(M_SCENARIO, "?"), []).append(r)
    plot_dir = os.path.join(args.out_dir, "plots")
    os.makedirs(plot_dir, exist_ok=True)
    lanes_cache = {}

    def lanes_of(scenario):
        base = scenario.split(":")[0]
        if base not in lanes_cache:
            lanes_cache[base] = lane_table(scenario, args.data_dir)
        return lanes_cache[base]

    lines = ["# Plots", ""]
    for scenario in sorted(by_scenario):
        by_scenario[scenario].sort(
            key=lambda r: (r["metrics"].get(M_VEHICLE, ""), r["metrics"].get(M_DRIVER, "")))
        files = per_scenario(by_scenario[scenario], scenario, plot_dir, lanes_of(scenario))
        lines += [f"## {scenario}", ""] + [f"![{f[:-4]}]({f})" for f in files] + [""]
    overview(by_scenario, args.out_dir, lanes_of)
    with open(os.path.join(plot_dir, "plots.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"plot_runs: {3 * len(by_scenario)} plots in {plot_dir}, overviews in {args.out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
