#!/usr/bin/env bash
# Fuzzes m3plan with libFuzzer: robot descriptions + URDF, octree files, problem files and the
# server's PlanObjectPath / ResolveRedundancy request handling (tests/fuzz/README.md). Builds the
# targets with clang in their own build directory (coverage, ASan, UBSan), runs each for the
# given time, starting from its committed corpus (tests/fuzz/corpus/<target>, never written to)
# plus what earlier runs found (build-fuzz/corpus/<target>), and keeps every crash, leak or
# timeout input of this run in build-fuzz/findings/<target>/ (emptied when the target starts: copy a
# finding into tests/fuzz/corpus/<target>/ once fixed). Exit 1 when any target found something.
#   scripts/fuzz.sh [--time SECONDS (default 60)] [--seed N (default random)] [--jobs N (targets
#                   at once, default 1)] [--build DIR] [target ...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
all_targets=(robot_description_fuzzer octree_fuzzer problem_fuzzer plan_request_fuzzer resolve_request_fuzzer)
seconds=60
seed=0
jobs=1
build="$root/build-fuzz"
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --time) seconds="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  [[ " ${all_targets[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target $t (known: ${all_targets[*]})" >&2; exit 2; }
done

bash "$root/scripts/install-deps.sh"
# Only what the targets need: the core, the plugins, the service.
M3PLAN_BUILD_TYPE=RelWithDebInfo M3PLAN_BUILD_TARGETS="${targets[*]}" \
  bash "$root/scripts/build.sh" "$build" -DCMAKE_CXX_COMPILER=clang++ -DM3PLAN_FUZZ=ON -DM3PLAN_BUILD_BENCH=OFF \
  -DM3PLAN_WARNINGS_AS_ERRORS=ON

export M3PLAN_SOURCE_DIR="$root"
# Leaks are findings (the suppressions cover third-party code only). An allocation that cannot be
# served fails as in a release build (std::bad_alloc, which assimp turns into an import error for
# a garbage COLLADA index) instead of ending the run; memory actually used is bounded by
# -rss_limit_mb below.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp}"
# One target: its run, then one summary line in $build/summary-<target> and its exit status.
fuzz_target() {
  local t="$1" work="$build/corpus/$1" findings="$build/findings/$1" log="$build/fuzz-$1.log" rc runs cov found slow
  rm -rf "$findings"
  mkdir -p "$work" "$findings"
  echo "fuzz.sh: $t for ${seconds} s (log $log)"
  set +e
  # -timeout: one input may take at most 20 s; -rss_limit_mb: 3 GiB; both count as findings.
  "$build/tests/fuzz/$t" "$work" "$root/tests/fuzz/corpus/$t" -max_total_time="$seconds" -seed="$seed" -timeout=20 \
    -rss_limit_mb=3072 -malloc_limit_mb=1048576 -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(grep -a -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  cov=$(grep -a -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || true)
  # Inputs slower than 10 s are kept (slow-unit-*) but are not failures: ASan and coverage make
  # the fuzz build about ten times slower than the release build.
  found=$(find "$findings" -type f ! -name 'slow-unit-*' | wc -l)
  slow=$(find "$findings" -type f -name 'slow-unit-*' | wc -l)
  printf '%-24s %10s runs  cov %6s  corpus %5s  findings %s  slow %s\n' "$t" "${runs:-?}" "${cov:-?}" \
    "$(find "$work" -type f | wc -l)" "$found" "$slow" >"$build/summary-$t"
  if [ $rc -ne 0 ] || [ "$found" -gt 0 ]; then
    echo "fuzz.sh: $t FOUND something (exit $rc); the input is in $findings/, the report in $log:" >&2
    grep -a -m1 -A14 'ERROR: \|contract broken\|==ERROR\|Sanitizer' "$log" >&2 || tail -30 "$log" >&2
    return 1
  fi
}

status=0
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n || status=1
    running=$((running - 1))
  fi
  fuzz_target "$t" &
  running=$((running + 1))
done
while [ "$running" -gt 0 ]; do
  wait -n || status=1
  running=$((running - 1))
done
echo "fuzz.sh: ${seconds} s per target"
for t in "${targets[@]}"; do cat "$build/summary-$t"; done
exit $status
