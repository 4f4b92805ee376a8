#!/usr/bin/env bash
# Installs every dependency of AutonoVi-SUMO from Debian's archive. Idempotent:
# when everything is already present it does nothing (no network access).
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  sumo sumo-tools
  libeigen3-dev libfmt-dev libtinyxml2-dev
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev
  libcli11-dev nlohmann-json3-dev
  python3 python3-matplotlib python3-numpy
  xvfb xauth
  # a one-node Slurm for the slurm tests (scripts/slurm-local.sh)
  slurm-wlm munge
  # the sanitizer and fuzz step of scripts/test.sh: clang with libFuzzer and
  # the sanitizer runtimes, llvm-symbolizer for readable sanitizer reports
  clang libclang-rt-14-dev llvm
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
echo "setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
