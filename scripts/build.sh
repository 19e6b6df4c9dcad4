#!/usr/bin/env bash
# Configures (once) and builds m3plan. Usage: scripts/build.sh [build-dir] [cmake -D options...]
# Uses Ninja and ccache; the build directory defaults to ./build. M3PLAN_BUILD_TARGETS (space-
# separated) builds only those targets and what they need.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
shift || true

launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
  # Paths below the checkout hash as relative ones, so that another clone (CI's) hits the cache.
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
fi

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${M3PLAN_BUILD_TYPE:-Release}" "${launcher[@]}" "$@" >/dev/null
targets=()
for t in ${M3PLAN_BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" --parallel "$(nproc)" "${targets[@]}"
