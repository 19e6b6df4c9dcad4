#!/usr/bin/env bash
# ThreadSanitizer on the concurrency tests: the 8-thread kinematics, collision and planner tests
# and the server's concurrent-call tests, in their own build directory (by hand; not part of CI,
# whose time budget a third full build would exceed).
#   scripts/tsan.sh [build dir, default build-tsan]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-tsan}"
bash "$root/scripts/install-deps.sh"
M3PLAN_BUILD_TYPE=RelWithDebInfo bash "$root/scripts/build.sh" "$build" -DM3PLAN_TSAN=ON -DM3PLAN_BUILD_BENCH=OFF
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$root/tests/tsan.supp"
ctest --test-dir "$build" --output-on-failure --timeout 900 \
  -R 'Concurrency|Concurrent|EightThreads|Racing|ServerTest\.(ServesConcurrent|ResolvesOne|ClientCancellation|RefusesPlans)|Replicas'
