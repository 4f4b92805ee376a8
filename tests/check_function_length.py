#!/usr/bin/env python3
"""The planner's shape rule (issue 11): no function in controller/ is longer
than 80 lines, Planner::Plan, which composes the stages, at most 60, and
every stage of the planner has its own unit-test file,
tests/controller/<stage>_test.cc.

A function is counted from the first line of its signature to its closing
brace, both included. The sources are clang-formatted (Google style:
namespaces not indented), so a function defined at namespace scope starts at
column 0 and its body ends with a line holding only "}". Member functions
defined inside a class body in a header are short accessors and are not
counted. Usage: check_function_length.py SOURCE_ROOT
"""
import pathlib
import re
import sys

MAX_LINES = 80
# The planner's stages (controller/planner.h, in the order Plan runs them).
STAGES = ["world_model", "tracking", "route", "lane_sequence", "traffic_rules", "right_of_way",
          "stop_sources", "stop_point", "behavior", "guiding_path", "prediction", "control_obstacle",
          "sampling", "cost", "selection"]
PLAN_MAX_LINES = 60
NOT_A_FUNCTION = re.compile(r"^(namespace|struct|class|enum|union|using|typedef|template\s*<[^>]*>\s*(struct|class))\b")


def functions(path):
    lines = path.read_text().splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if not line or line[0] in " \t#/}" or NOT_A_FUNCTION.match(line) or line.endswith(";"):
            i += 1
            continue
        # The signature runs to the line that opens the body.
        j = i
        while j < len(lines) and not lines[j].rstrip().endswith("{") and not lines[j].rstrip().endswith(";"):
            j += 1
        if j >= len(lines) or lines[j].rstrip().endswith(";") or "(" not in " ".join(lines[i:j + 1]):
            i = j + 1
            continue
        k = j
        while k < len(lines) and lines[k] != "}" and not (k == j and lines[k].rstrip().endswith("}")):
            k += 1
        name = re.sub(r"\(.*", "", line).split()[-1] if "(" in line else line.strip()
        yield name, i + 1, k - i + 1
        i = k + 1


def main():
    root = pathlib.Path(sys.argv[1])
    bad = []
    seen_plan = False
    for path in sorted((root / "controller").glob("*.cc")):
        for name, first, count in functions(path):
            limit = MAX_LINES
            if name.endswith("Planner::Plan") and count > 5:  # not the one-line wrapper
                limit = PLAN_MAX_LINES
                seen_plan = True
            if count > limit:
                bad.append(f"{path.relative_to(root)}:{first}: {name} has {count} lines (at most {limit})")
    for stage in STAGES:
        if not (root / "controller" / f"{stage}.cc").exists():
            bad.append(f"controller/{stage}.cc: the stage is listed but its source is gone (update STAGES)")
        if not (root / "tests" / "controller" / f"{stage}_test.cc").exists():
            bad.append(f"tests/controller/{stage}_test.cc: the stage {stage} has no unit-test file")
    if not seen_plan:
        bad.append("controller/planner.cc: Planner::Plan not found (was it renamed?)")
    for b in bad:
        print(b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
