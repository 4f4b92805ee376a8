#!/usr/bin/python3
"""Run directories, sweeps, suites and replay stay the same byte for byte.

Runs a small fixed set of autonovi commands (short runs of two scenario
variants with both drivers, a one-run sweep, a one-variant suite, a replay of
one second) and compares every file they write with the checked-in golden
outputs in tests/experiments/data/golden/.

Before comparing, each file is normalised, and only in ways that do not hide a
change of behaviour:
  - the output directory and the source tree are replaced by <OUT> and <SRC>
    (a clone elsewhere writes other absolute paths);
  - wall-clock measurements (CSV columns and JSON keys ending in "_ms", the
    report columns that hold them, "wall" durations) become "*": they are the
    machine's speed, not the program's behaviour;
  - SUMO's "generated on <date>" comment line is dropped;
  - the run directory's "schema_version" line is dropped.
Everything else must match to the byte. Small files are stored whole (a
mismatch prints a diff); large ones (fcd.xml, plan_overlay.csv, ...) only as
their SHA-256 in MANIFEST.

  golden_outputs.py --bin build/bin/autonovi --src . --work /tmp/g [--update]

--update rewrites the golden data from the current binary (after a change
whose new outputs were checked by hand).
"""
import argparse
import csv
import hashlib
import io
import json
import os
import re
import shutil
import subprocess
import sys

KEEP_WHOLE_BYTES = 6000  # larger normalised files are kept as a hash only

# (case name, autonovi arguments; {out} is the case's output directory)
CASES = [
    ("run_bicycle_adjacent_autonovi", ["run", "bicycle:adjacent", "--vehicle", "suv", "--driver", "autonovi",
                                       "--end", "5", "--out", "{out}"]),
    ("run_bicycle_adjacent_sumo", ["run", "bicycle:adjacent", "--vehicle", "suv", "--driver", "sumo",
                                   "--end", "5", "--out", "{out}"]),
    ("run_jaywalk_near_autonovi", ["run", "jaywalk:near", "--vehicle", "hatchback", "--driver", "autonovi",
                                   "--end", "5", "--out", "{out}"]),
    ("run_jaywalk_near_sumo", ["run", "jaywalk:near", "--vehicle", "hatchback", "--driver", "sumo",
                               "--end", "5", "--out", "{out}"]),
    ("sweep_highway", ["sweep", "--scenario", "highway:empty", "--vehicles", "hatchback", "--densities", "10",
                       "--seeds", "1", "--end", "4", "--jobs", "1", "--out", "{out}"]),
    ("suite_bicycle", ["suite", "--only", "bicycle:adjacent", "--vehicles", "sports", "--jobs", "1",
                       "--no-plots", "--out", "{out}"]),
]
# Replay of the first case (stdout only: the frames are pixels of sumo-gui).
REPLAY = ("replay_bicycle", "run_bicycle_adjacent_autonovi",
          ["replay", "{run}", "--headless", "--screenshot", "{out}", "--every", "100", "--from", "1", "--to", "2",
           "--size", "320x240"])

TIMING_NAME = re.compile(r"(^|[_ .(])ms($|[_ ./)])|wall")


def is_timing_name(name):
    return TIMING_NAME.search(name.strip().lower()) is not None


def mask_figures(line):
    line = re.sub(r"[0-9.]+ ms\b", "* ms", line)
    return re.sub(r"[0-9.]+ s wall", "* s wall", line)


def mask_json(v):
    if isinstance(v, dict):
        return {k: ("*" if is_timing_name(k) else mask_json(x)) for k, x in v.items()}
    if isinstance(v, list):
        return [mask_json(x) for x in v]
    return v


def mask_csv(text):
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return text
    timing = [is_timing_name(h) for h in rows[0]]
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(rows[0])
    for r in rows[1:]:
        w.writerow(["*" if i < len(timing) and timing[i] else c for i, c in enumerate(r)])
    return out.getvalue()


def mask_markdown(text):
    """Table cells under a timing header become '*'; 'N s wall' / 'N ms' figures too."""
    out = []
    timing = None
    for line in text.split("\n"):
        if line.startswith("|"):
            cells = re.split(r"(?<!\\)\|", line)
            if timing is None:
                timing = [is_timing_name(c) for c in cells]
            elif not set(line) <= set("|-: "):
                cells = ["*" if i < len(timing) and timing[i] else c for i, c in enumerate(cells)]
            line = "|".join(cells)
        else:
            timing = None
        out.append(mask_figures(line))
    return "\n".join(out)


def normalise(path, text, out_dir, src):
    text = text.replace(os.path.abspath(out_dir), "<OUT>").replace(os.path.abspath(src), "<SRC>")
    lines = [l for l in text.split("\n") if "generated on" not in l and '"schema_version"' not in l]
    text = "\n".join(lines)
    name = os.path.basename(path)
    if name.endswith(".json"):
        try:
            return json.dumps(mask_json(json.loads(text)), indent=2, sort_keys=True) + "\n"
        except ValueError:
            return text
    if name.endswith(".csv"):
        return mask_csv(text)
    if name.endswith(".md"):
        return mask_markdown(text)
    if name.endswith(".log") and name != "sumo.log":
        return "\n".join(mask_figures(l) for l in text.split("\n"))
    if name == "sumo.log":
        # SUMO's closing statistics hold wall-clock durations and speeds.
        return "\n".join(l for l in text.split("\n")
                         if not re.search(r"Duration|Real time factor|UPS|ms\)|\(\d+ms\)", l)) + "\n"
    return text


def run(binary, args, log):
    env = dict(os.environ, SUMO_HOME=os.environ.get("SUMO_HOME", "/usr/share/sumo"))
    env.pop("DISPLAY", None)
    p = subprocess.run([binary] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, text=True)
    with open(log, "w") as f:
        f.write(p.stdout)
    return p.returncode, p.stdout


def collect(case_dir, out_dir, src):
    """{relative path: normalised text} of every file below case_dir."""
    files = {}
    for root, _, names in os.walk(case_dir):
        for n in names:
            p = os.path.join(root, n)
            rel = os.path.relpath(p, case_dir)
            if rel.endswith(".png"):
                continue
            with open(p, "rb") as f:
                data = f.read()
            try:
                text = data.decode("utf-8")
            except UnicodeDecodeError:
                files[rel] = data
                continue
            files[rel] = normalise(rel, text, out_dir, src).encode("utf-8")
    return files


def produce(binary, src, work):
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    results = {}
    for name, args in CASES:
        out = os.path.join(work, name)
        rc, text = run(binary, [a.format(out=out) for a in args], os.path.join(work, name + ".log"))
        if rc not in (0, 1):  # 1: a run that does not pass its declared outcome
            sys.exit(f"{name}: autonovi exited {rc}:\n{text[-3000:]}")
        files = collect(out, out, src)
        files["exit_code"] = f"{rc}\n".encode()
        results[name] = files
    name, of, args = REPLAY
    out = os.path.join(work, name)
    run_dir = os.path.join(work, of)
    rc, text = run(binary, [a.format(out=out, run=run_dir) for a in args], os.path.join(work, name + ".log"))
    if rc != 0:
        sys.exit(f"{name}: autonovi exited {rc}:\n{text[-3000:]}")
    stdout = "\n".join(l for l in text.split("\n") if l.startswith("replay:") and "warning" not in l)
    stdout = stdout.replace(os.path.abspath(run_dir), "<RUN>").replace(os.path.abspath(out), "<OUT>")
    results[name] = {"stdout": (stdout + "\n").encode()}
    return results


def manifest(results):
    lines = []
    for case in sorted(results):
        for rel in sorted(results[case]):
            lines.append(f"{hashlib.sha256(results[case][rel]).hexdigest()}  {case}/{rel}")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--src", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--golden", default=None)
    ap.add_argument("--update", action="store_true")
    a = ap.parse_args()
    golden = a.golden or os.path.join(a.src, "tests", "experiments", "data", "golden")
    results = produce(a.bin, a.src, a.work)
    if a.update:
        if os.path.exists(golden):
            shutil.rmtree(golden)
        os.makedirs(golden)
        for case, files in results.items():
            for rel, data in files.items():
                if len(data) <= KEEP_WHOLE_BYTES:
                    p = os.path.join(golden, case, rel)
                    os.makedirs(os.path.dirname(p), exist_ok=True)
                    with open(p, "wb") as f:
                        f.write(data)
        with open(os.path.join(golden, "MANIFEST"), "w") as f:
            f.write(manifest(results))
        print(f"golden outputs written to {golden}")
        return 0
    with open(os.path.join(golden, "MANIFEST")) as f:
        want = f.read()
    got = manifest(results)
    if want == got:
        print(f"{len(want.splitlines())} files identical to {golden}")
        return 0
    want_map = {l.split("  ", 1)[1]: l.split("  ", 1)[0] for l in want.splitlines()}
    got_map = {l.split("  ", 1)[1]: l.split("  ", 1)[0] for l in got.splitlines()}
    for rel in sorted(set(want_map) | set(got_map)):
        if rel not in got_map:
            print(f"MISSING  {rel} (not written any more)")
        elif rel not in want_map:
            print(f"NEW      {rel} (not in the golden outputs)")
        elif want_map[rel] != got_map[rel]:
            print(f"CHANGED  {rel}")
            case, file = rel.split("/", 1)
            g = os.path.join(golden, rel)
            if os.path.exists(g):
                import difflib
                with open(g, encoding="utf-8", errors="replace") as f:
                    old = f.read().splitlines()
                new = results[case][file].decode("utf-8", errors="replace").splitlines()
                for l in list(difflib.unified_diff(old, new, "golden/" + rel, "now/" + rel, lineterm=""))[:40]:
                    print("    " + l)
    print(f"outputs differ from {golden} (work files in {a.work})")
    return 1


if __name__ == "__main__":
    sys.exit(main())
