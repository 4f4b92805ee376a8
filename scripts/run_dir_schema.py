"""Names the scripts read from a run directory, from experiments/run_dir_schema.json.

The C++ module experiments/run_dir.h owns the run directory; the schema file
repeats its CSV headers, the keys of metrics.json and sweep_run.json and the
columns of a sweep's sweep.csv for the scripts, and a C++ test
(tests/experiments/run_dir_test.cc) keeps the two equal. A script asks here
for the names it reads, so a renamed column or key fails with a clear
message instead of plotting nothing.
"""
import json
import os
import sys

SCHEMA = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "experiments",
                      "run_dir_schema.json")


def _names(what, path):
    try:
        with open(SCHEMA) as f:
            node = json.load(f)
        for part in path:
            node = node[part]
        return node
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"{SCHEMA}: cannot read the {what}: {e}")


def _pick(what, known, names):
    missing = [n for n in names if n not in known]
    if missing:
        sys.exit(f"{SCHEMA}: {what} has no {', '.join(missing)}")
    return tuple(names) if names else tuple(known)


def columns(csv_file, *names):
    """`names` (all of them columns of `csv_file`), or every column without names.

    sweep.csv's list holds the columns before its metric columns, which are
    "m." + a metrics.json key (see metrics())."""
    path = ("sweep_csv",) if csv_file == "sweep.csv" else ("csv", csv_file)
    return _pick(csv_file, _names(f"columns of {csv_file}", path), names)


def metrics(*names):
    """`names` (all of them keys of metrics.json, nested keys joined with '.'), or every key."""
    return _pick("metrics.json", _names("keys of metrics.json", ("metrics",)), names)


def sweep_run(*names):
    """`names` (all of them keys of sweep_run.json, nested keys joined with '.'), or every key."""
    return _pick("sweep_run.json", _names("keys of sweep_run.json", ("sweep_run",)), names)


def get(obj, key, default=None):
    """The value at a dotted key ("params.seed") of a parsed JSON object, `default` when absent."""
    for part in key.split("."):
        if not isinstance(obj, dict) or part not in obj:
            return default
        obj = obj[part]
    return obj
