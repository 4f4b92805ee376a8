#!/usr/bin/env bash
# The project's main job: installs what is missing, builds, and runs the
# benchmark suite (every scenario variant x hatchback/sports/suv x AutonoVi and
# SUMO's own driver) with embedded SUMO, then writes the report.
# Extra arguments go to `autonovi suite` (e.g. --only bicycle --jobs 1).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_setup
build_project
OUT="${OUT:-$ROOT/out/suite}"
"$BUILD_DIR/bin/autonovi" suite --out "$OUT" "$@"
echo "report: $OUT/report.md"
