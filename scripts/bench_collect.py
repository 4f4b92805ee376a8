#!/usr/bin/env python3
"""Cost of a sweep's collect step versus the number of runs.

    scripts/bench_collect.py TEMPLATE_RUN_DIR N [N ...] [--autonovi build/bin/autonovi] [--work DIR]

For each N it builds OUT/ with N run directories copied from TEMPLATE_RUN_DIR
(a finished run of `autonovi sweep`: status.json, metrics.json, planner.csv,
sweep_run.json; the other files are not read by the collect step and are
left out), a sweep.json whose grid names exactly those N runs (N densities,
one seed) and a submission directory, then times
`autonovi sweep collect OUT --submission OUT/slurm/1` (wall clock, best of
three) and prints seconds per run, so a collect step that grows worse than
linearly shows as a growing per-run cost.
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import time

import run_dir_schema  # scripts/run_dir_schema.py

# The names read below, from experiments/run_dir_schema.json.
SCENARIO, VEHICLE, DRIVER, SEED, DENSITY, PEDS, BIKES, CANDIDATES, END, REPLACE, FULL = (
    k.split(".", 1)[1] for k in run_dir_schema.sweep_run(
        "params.scenario", "params.vehicle", "params.driver", "params.seed", "params.vehicles_per_km_lane",
        "params.pedestrians_per_hour", "params.cyclists_per_hour", "params.candidates", "params.end_s",
        "params.replace_routes", "params.full_evaluation"))
STATE, = run_dir_schema.columns("sweep.csv", "state")
READ_BY_COLLECT = ["status.json", "metrics.json", "planner.csv", "sweep_run.json"]


def build(template, n, out):
    if os.path.exists(out):
        shutil.rmtree(out)
    os.makedirs(os.path.join(out, "slurm", "1", "logs"))
    with open(os.path.join(template, "sweep_run.json")) as f:
        run = json.load(f)
    params = run["params"]
    scenario = params[SCENARIO]
    run_id_prefix = scenario.replace(":", "-")
    peds, bikes = params.get(PEDS, 0.0), params.get(BIKES, 0.0)
    label = (f"-p{peds:g}" if peds > 0 else "") + (f"-c{bikes:g}" if bikes > 0 else "")
    tasks = []
    for k in range(1, n + 1):
        d = os.path.join(out, "runs", f"{run_id_prefix}-{params[VEHICLE]}-d{k}{label}-s1")
        os.makedirs(d)
        for name in READ_BY_COLLECT:
            src = os.path.join(template, name)
            if name == "sweep_run.json":
                p = dict(params, **{DENSITY: float(k), SEED: 1})
                with open(os.path.join(d, name), "w") as f:
                    json.dump(dict(run, params=p), f)
            else:
                shutil.copyfile(src, os.path.join(d, name))
        tasks.append({"id": os.path.basename(d), "argv": ["true"], "run_dir": d, "log": os.path.join(d, "stdout.log")})
    spec = {
        "scenario": scenario,
        "vehicles": [params[VEHICLE]],
        "densities": [{"vehicles_per_km_lane": float(k), "pedestrians_per_hour": peds, "cyclists_per_hour": bikes}
                      for k in range(1, n + 1)],
        "seeds": [1],
        "candidates": [params.get(CANDIDATES, 0)],
        "driver": params[DRIVER],
        "end_s": params[END],
        "replace_routes": params[REPLACE],
        "full_evaluation": params[FULL],
        "out": out,
        "plots": False,
    }
    with open(os.path.join(out, "slurm", "1", "sweep.json"), "w") as f:
        json.dump(spec, f)
    with open(os.path.join(out, "slurm", "1", "tasks.jsonl"), "w") as f:
        for t in tasks:
            f.write(json.dumps(t) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("template")
    ap.add_argument("n", type=int, nargs="+")
    ap.add_argument("--autonovi", default=os.path.join(os.path.dirname(__file__), "..", "build", "bin", "autonovi"))
    ap.add_argument("--work", default="/tmp/autonovi_bench_collect")
    a = ap.parse_args()
    print("runs,collect_s,ms_per_run,sweep_csv_bytes")
    for n in a.n:
        out = os.path.abspath(os.path.join(a.work, f"n{n}"))
        build(a.template, n, out)
        best = None
        for _ in range(3):
            t0 = time.monotonic()
            r = subprocess.run([a.autonovi, "sweep", "collect", out, "--submission", os.path.join(out, "slurm", "1")],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            dt = time.monotonic() - t0
            if r.returncode != 0:
                sys.exit(f"collect failed for N={n}:\n{r.stdout[-2000:]}")
            best = dt if best is None else min(best, dt)
        csv_path = os.path.join(out, "sweep.csv")
        with open(csv_path) as f:
            rows = list(csv.DictReader(f))
        if len(rows) != n or any(r[STATE] != "done" for r in rows):
            sys.exit(f"N={n}: sweep.csv has {len(rows)} rows, states {sorted(set(r[STATE] for r in rows))}")
        size = os.path.getsize(csv_path)
        print(f"{n},{best:.3f},{1000 * best / n:.3f},{size}")
        sys.stdout.flush()
        shutil.rmtree(out)


if __name__ == "__main__":
    main()
