#!/usr/bin/env bash
# The project's main job: installs what is missing, builds, and runs the
# default experiment with embedded SUMO. Extra arguments go to the command.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_setup
build_project
OUT="${OUT:-$ROOT/out/demo}"
"$BUILD_DIR/bin/autonovi" demo --out "$OUT" "$@"
echo "outputs in $OUT"
