#!/usr/bin/env bash
# The README's test command: installs dependencies, builds everything and runs the whole test
# suite (GoogleTest through CTest), then every fuzz target for 30 s (scripts/fuzz.sh) and the
# concurrency tests under ThreadSanitizer (scripts/tsan.sh). Extra arguments go to ctest (e.g.
# -R Ik) and skip the fuzz and TSan stages.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
build="${M3PLAN_BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh" "$build" -DM3PLAN_WARNINGS_AS_ERRORS=ON
ctest --test-dir "$build" --output-on-failure --timeout 600 "$@"
if [ $# -eq 0 ]; then
  bash "$root/scripts/fuzz.sh" --time 30 --seed 1  # a fixed seed: the same inputs every run
  bash "$root/scripts/tsan.sh"
fi
