#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test with ctest; then the
# sanitizer step (scripts/sanitize.sh: ASan + UBSan build in build-asan, unit
# and scenario tests under the sanitizers, fuzz campaigns of the file
# readers). AUTONOVI_SKIP_SANITIZE=1 leaves the sanitizer step out (a quick
# local run). Exits non-zero on any failure.
# Extra arguments go to ctest (e.g. -R bridge).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_setup
start=$(date +%s)
build_project
cd "$BUILD_DIR"
ctest --output-on-failure -j "$JOBS" --timeout 900 "$@"
echo "test: build and tests took $(( $(date +%s) - start )) s"
if [ "${AUTONOVI_SKIP_SANITIZE:-0}" = 1 ]; then
  echo "test: sanitizer step skipped (AUTONOVI_SKIP_SANITIZE=1)"
  exit 0
fi
"$ROOT/scripts/sanitize.sh"
