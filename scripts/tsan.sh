#!/usr/bin/env bash
# ThreadSanitizer on the core's concurrency tests (8-thread kinematics and collision tests, the
# plugin conformance suites' concurrent metric and sampler calls: shared models, per-call
# workspaces; the smoothing's wavefront over threads; the racers' finishing gate, the crew that
# splits the edge checks' robots and racing two-thread plans of two and four robots), in their own build directory with only
# those test programs built; CI runs it after the test suite (scripts/run-tests.sh). The server's tests are left out:
# Debian's gRPC, protobuf and abseil are not built with TSan, and TSan then reports their internal
# synchronisation (absl's deadlock graph, gRPC's pollers) and even crashes in protobuf's map
# header, which the TSan-built code and the plain library see differently.
#   scripts/tsan.sh [build dir, default build-tsan]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-tsan}"
bash "$root/scripts/install-deps.sh"
M3PLAN_BUILD_TYPE=RelWithDebInfo M3PLAN_BUILD_TARGETS="m3plan_kinematics_tests m3plan_collision_tests m3plan_plugin_tests m3plan_redundancy_tests m3plan_planning_tests" \
  bash "$root/scripts/build.sh" "$build" -DM3PLAN_TSAN=ON -DM3PLAN_BUILD_BENCH=OFF
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$root/tests/tsan.supp"
ctest --test-dir "$build" --output-on-failure --timeout 900 -R 'Concurrency|Concurrent|EightThreads|Racing|Wavefront|ThreadsGiveTheOneThreadResult|ACancelStopsEveryThread|HelperCrew|TeamFollowing|FinishingGate|SolvesWithGenerousTime/a_RRTConnect' -E 'ServerTest'
