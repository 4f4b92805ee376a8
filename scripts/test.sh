#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test with ctest.
# Exits non-zero on any failure. Extra arguments go to ctest (e.g. -R bridge).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_setup
build_project
cd "$BUILD_DIR"
ctest --output-on-failure -j "$JOBS" --timeout 900 "$@"
