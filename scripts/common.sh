# Sourced by the other scripts: paths and environment.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
JOBS="${JOBS:-$(nproc)}"

ensure_setup() {
  if [ "$(id -u)" -eq 0 ]; then
    "$ROOT/scripts/setup.sh"
  elif command -v sudo >/dev/null 2>&1; then
    sudo "$ROOT/scripts/setup.sh"
  else
    "$ROOT/scripts/setup.sh"
  fi
}

build_project() {
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}" "$@" >/dev/null
  cmake --build "$BUILD_DIR" -j "$JOBS"
}
