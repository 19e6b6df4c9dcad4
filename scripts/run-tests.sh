#!/usr/bin/env bash
# The README's test command: installs dependencies, builds everything and runs the whole test
# suite (GoogleTest through CTest). Extra arguments go to ctest (e.g. -R Ik).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
build="${M3PLAN_BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh" "$build" -DM3PLAN_WARNINGS_AS_ERRORS=ON
ctest --test-dir "$build" --output-on-failure --timeout 600 "$@"
