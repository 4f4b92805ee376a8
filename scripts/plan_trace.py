#!/usr/bin/env python3
"""Print a run's plan_trace.jsonl (written by `autonovi run --plan-trace FROM:TO`).

usage: plan_trace.py RUN_DIR_OR_FILE [--at T] [--top N]

Without --at: one line per traced update (behaviour, binding stop, chosen
control, fate counts). With --at T: the update nearest T in full: the stops,
the guide, the neighbours and the N cheapest candidates of each fate.
"""
import argparse
import collections
import json
import os
import sys


def load(path):
    if os.path.isdir(path):
        path = os.path.join(path, "plan_trace.jsonl")
    rows = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError as e:
                sys.exit(f"{path}:{n}: not JSON: {e}")
    if not rows:
        sys.exit(f"{path}: no traced update")
    return rows


def binding(u):
    for s in u["stops"]:
        if s["binding"]:
            return f'{s["reason"]}@{s["lane"]}:{s["s_m"]:.1f} d={s["distance_m"]} cap={s["speed_cap_mps"]}'
    return "-"


def summary(rows):
    for u in rows:
        fates = collections.Counter(c["fate"] for c in u["candidates"])
        ch = u["chosen"]
        print(f'{u["time_s"]:8.2f} v={u["ego"]["speed_mps"]:5.2f} {u["behavior"]:<16} '
              f'stop={binding(u)} guide v={u["guide"]["speed_mps"]:.2f} '
              f'chosen v={ch["speed_mps"]:.2f} phi={ch["steer_rad"]:+.3f} '
              + " ".join(f"{k}={v}" for k, v in sorted(fates.items())))


def detail(u, top):
    print(json.dumps({k: u[k] for k in ("time_s", "ego", "behavior", "behavior_reason", "emergency",
                                        "horizon_used_s", "rule", "guide", "chosen")}, indent=1))
    if "route" in u:
        print("route:", json.dumps(u["route"]))
    if "path_clear" in u:
        print("path_clear:", json.dumps(u["path_clear"]))
    print("stops:")
    for s in u["stops"]:
        print("  ", s)
    print("neighbors:")
    for n in u["neighbors"]:
        print(f'   {n["id"]:<20} {n["type"]:<10} lane={n["follows_lane"]} start={n.get("start")} end={n.get("end")}')
    by = collections.defaultdict(list)
    for c in u["candidates"]:
        by[c["fate"]].append(c)
    for fate, cs in sorted(by.items()):
        cs.sort(key=lambda c: c["cost"]["total"])
        print(f"{fate}: {len(cs)}")
        for c in cs[:top]:
            t = c["cost"]
            terms = " ".join(f"{k}={t[k]:.1f}" for k in ("vel", "drift", "prog", "accel", "yawr", "lane",
                                                         "mdist", "prox", "offroad", "total"))
            hit = f' hit={c["hit"]}@{c["hit_time_s"]:.2f}s' if c["hit"] else ""
            print(f'   v={c["speed_mps"]:5.2f} phi={c["steer_rad"]:+.3f} {c["source"]:<8}{hit} {terms}')


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("path")
    ap.add_argument("--at", type=float)
    ap.add_argument("--top", type=int, default=5)
    a = ap.parse_args()
    rows = load(a.path)
    if a.at is None:
        summary(rows)
    else:
        detail(min(rows, key=lambda u: abs(u["time_s"] - a.at)), a.top)


if __name__ == "__main__":
    main()
