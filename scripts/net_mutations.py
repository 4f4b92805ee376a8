#!/usr/bin/env python3
"""Robustness check of `autonovi run` against broken networks (issue 16).

Makes N deterministic mutations of a shipped network (truncation, byte flips,
garbage in a numeric or shape attribute, a deleted line, a duplicated line),
runs the scenario on each mutated copy with `autonovi run` and counts how each
run ended: finished (0), rejected as bad input (2), SUMO failure survived (3),
other exit codes, and crashes (killed by a signal) or hangs.

  scripts/net_mutations.py --autonovi build/bin/autonovi [--scenario dense_turn]
      [--count 300] [--seed 16] [--end 8] [--jobs 2] [--out out/net_mutations]

Writes OUT/results.json (one entry per mutation: kind, description, exit
code, last error line) and prints the counts. Exit status 1 when any run
crashed or hung.
"""
import argparse
import concurrent.futures
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KINDS = ["truncate", "flip", "garbage", "delete_line", "duplicate_line"]
ATTRS = ["x", "y", "length", "speed", "width", "shape", "index", "fromLane", "toLane", "linkIndex",
         "priority", "radius", "duration", "offset", "endOffset", "convBoundary", "origBoundary", "netOffset"]
GARBAGE = ["", "abc", "1e309", "-1", "nan", "inf", "-1e9", "1e9", "0", "1,2,3,", "0,0", "0,0 0,0",
           ",", "1,,2", "-", "99999999999999999999", "0x10", "1 2", "\u00e9", "1,2 3", "-0"]


def mutate(text, kind, rng):
    b = text.encode()
    if kind == "truncate":
        k = rng.randrange(1, len(b))
        return b[:k], f"truncated at byte {k} of {len(b)}"
    if kind == "flip":
        out = bytearray(b)
        n = rng.randint(1, 4)
        where = []
        for _ in range(n):
            i = rng.randrange(len(out))
            out[i] ^= 1 << rng.randrange(8)
            where.append(i)
        return bytes(out), f"{n} bit flip(s) at bytes {sorted(where)}"
    lines = text.split("\n")
    if kind == "garbage":
        spots = [(i, m) for i, line in enumerate(lines)
                 for m in re.finditer(r'\b(%s)="([^"]*)"' % "|".join(ATTRS), line)]
        i, m = rng.choice(spots)
        g = rng.choice(GARBAGE)
        lines[i] = lines[i][:m.start(2)] + g + lines[i][m.end(2):]
        return "\n".join(lines).encode(), f"line {i + 1}: {m.group(1)}=\"{m.group(2)[:30]}\" -> \"{g}\""
    body = [i for i, line in enumerate(lines) if line.strip()]
    i = rng.choice(body)
    if kind == "delete_line":
        desc = f"deleted line {i + 1}: {lines[i].strip()[:60]}"
        del lines[i]
    else:
        desc = f"duplicated line {i + 1}: {lines[i].strip()[:60]}"
        lines.insert(i, lines[i])
    return "\n".join(lines).encode(), desc


def run_one(args, idx, kind, desc, scen_file):
    run_dir = os.path.join(args.out, "runs", f"m{idx:03d}")
    shutil.rmtree(run_dir, ignore_errors=True)
    cmd = [args.autonovi, "run", scen_file, "--vehicle", "hatchback", "--end", str(args.end), "--out", run_dir]
    env = dict(os.environ, SUMO_HOME=os.environ.get("SUMO_HOME", "/usr/share/sumo"))
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=args.timeout, env=env)
        code = p.returncode
        out = p.stdout.decode(errors="replace")
    except subprocess.TimeoutExpired:
        code, out = "timeout", ""
    last = [l for l in out.splitlines() if l.strip()]
    status = None
    try:
        with open(os.path.join(run_dir, "status.json")) as f:
            status = json.load(f).get("state")
    except (OSError, ValueError):
        pass
    return {"index": idx, "kind": kind, "mutation": desc, "exit": code,
            "signal": signal.Signals(-code).name if isinstance(code, int) and code < 0 else None,
            "status": status, "last_line": last[-1][:300] if last else ""}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--autonovi", required=True)
    ap.add_argument("--scenario", default="dense_turn")
    ap.add_argument("--count", type=int, default=300)
    ap.add_argument("--seed", type=int, default=16)
    ap.add_argument("--end", type=float, default=8.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--out", default="out/net_mutations")
    args = ap.parse_args()
    args.autonovi = os.path.abspath(args.autonovi)
    args.out = os.path.abspath(args.out)
    with open(os.path.join(ROOT, "experiments", "scenarios", args.scenario + ".json")) as f:
        scen = json.load(f)
    scen.pop("variants", None)
    net_path = os.path.join(ROOT, scen["network"])
    with open(net_path) as f:
        text = f.read()
    rng = random.Random(args.seed)
    os.makedirs(os.path.join(args.out, "nets"), exist_ok=True)
    jobs = []
    for idx in range(args.count):
        kind = KINDS[idx % len(KINDS)]
        data, desc = mutate(text, kind, rng)
        net = os.path.join(args.out, "nets", f"m{idx:03d}.net.xml")
        with open(net, "wb") as f:
            f.write(data)
        d = dict(scen, name=f"m{idx:03d}", network=net,
                 route_files=[os.path.join(ROOT, r) for r in scen.get("route_files", [])],
                 additional_files=[os.path.join(ROOT, r) for r in scen.get("additional_files", [])])
        sf = os.path.join(args.out, "nets", f"m{idx:03d}.json")
        with open(sf, "w") as f:
            json.dump(d, f)
        jobs.append((idx, kind, desc, sf))
    results = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as ex:
        for r in ex.map(lambda j: run_one(args, *j), jobs):
            results.append(r)
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    def bucket(r):
        if r["exit"] == "timeout":
            return "hang"
        if r["signal"]:
            return "crash (" + r["signal"] + ")"
        return f"exit {r['exit']}"
    counts = {}
    for r in results:
        counts.setdefault(bucket(r), []).append(r)
    print(f"{len(results)} mutations of {os.path.relpath(net_path, ROOT)} ({args.scenario}, --end {args.end}):")
    for k in sorted(counts):
        per_kind = {}
        for r in counts[k]:
            per_kind[r["kind"]] = per_kind.get(r["kind"], 0) + 1
        print(f"  {k:20s} {len(counts[k]):4d}  {per_kind}")
    still_running = sum(1 for r in results if r["status"] == "running")
    print(f"  status.json left 'running': {still_running}")
    bad = [r for r in results if r["exit"] == "timeout" or r["signal"]]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
