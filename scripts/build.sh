#!/usr/bin/env bash
# Configures and builds one CMake preset (default: release). Usage: scripts/build.sh [PRESET]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
# AIRPLANE_WERROR=ON in the environment (CI sets it) makes every warning an error.
cmake --preset "$preset" ${AIRPLANE_WERROR:+"-DAIRPLANE_WERROR=$AIRPLANE_WERROR"} >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
