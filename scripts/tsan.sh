#!/usr/bin/env bash
# ThreadSanitizer on the core's concurrency tests (8-thread kinematics, collision and planner
# tests: shared models, per-call workspaces, racing planners), in their own build directory, by
# hand (CI's time budget has no room for a third full build). The server's tests are left out:
# Debian's gRPC, protobuf and abseil are not built with TSan, and TSan then reports their internal
# synchronisation (absl's deadlock graph, gRPC's pollers) and even crashes in protobuf's map
# header, which the TSan-built code and the plain library see differently.
#   scripts/tsan.sh [build dir, default build-tsan]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-tsan}"
bash "$root/scripts/install-deps.sh"
M3PLAN_BUILD_TYPE=RelWithDebInfo bash "$root/scripts/build.sh" "$build" -DM3PLAN_TSAN=ON -DM3PLAN_BUILD_BENCH=OFF
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$root/tests/tsan.supp"
ctest --test-dir "$build" --output-on-failure --timeout 900 -R 'Concurrency|Concurrent|EightThreads|Racing' -E 'ServerTest'
