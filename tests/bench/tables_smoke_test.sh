#!/usr/bin/env bash
# `m3plan-bench tables --profile smoke`: the one cell runs, lands in results.jsonl and tables.md
# (beside the paper's number) and an OMPL benchmark log; a second call resumes and runs nothing.
# Then the scaling benchmark's smallest run.
# Every record names the build that planned it. With a server binary, the same cell once more on
# a server (--server, --jobs), its host and build recorded.
#   tables_smoke_test.sh <m3plan-bench> <source dir> <scratch dir> [<m3plan-server>]
set -uo pipefail
bench="$1" src="$2" scratch="$3" server_bin="${4:-}"
rm -rf "$scratch" "$scratch.remote"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
run() {
  "$bench" --json tables --profile smoke --out "$scratch" --scenes-dir "$src/configs/scenes" \
    --paper-numbers "$src/docs/reference/paper-tables.json" --progress never > "$scratch.json" 2> "$scratch.err"
}
run || fail "first run exited $?: $(cat "$scratch.err")"
[ "$(wc -l < "$scratch/results.jsonl")" -eq 1 ] || fail "results.jsonl has $(wc -l < "$scratch/results.jsonl") lines, expected 1"
grep -q '"success":true' "$scratch/results.jsonl" || fail "the smoke cell did not succeed: $(cat "$scratch/results.jsonl")"
grep -q '| (a) | SCHF, default |  | 1/1 · ' "$scratch/tables.md" || fail "tables.md lacks the cell: $(cat "$scratch/tables.md")"
grep -q '| | \*paper\* | 10/10 · 7.34 ± 4.34 | 10/10 · 0.97 ± 0.10 |' "$scratch/tables.md" && fail "the paper's SCHF row belongs to the paper mode only"
grep -q '"build":"[^"]*, gcc ' "$scratch/results.jsonl" || fail "the record lacks the build: $(cat "$scratch/results.jsonl")"
grep -q '^Builds (runs): `[^`]*, gcc [^`]*` (1)\.$' "$scratch/tables.md" || fail "tables.md does not name the build: $(head -8 "$scratch/tables.md")"
grep -q 'properties for each run' "$scratch/ompl/tableIII-a.log" || fail "no OMPL benchmark log"
grep -q '"runs_now":1' "$scratch.json" || fail "first run: $(cat "$scratch.json")"
run || fail "second run exited $?"
grep -q '"runs_now":0' "$scratch.json" || fail "the second run did not resume: $(cat "$scratch.json")"
grep -q '"runs_before":1' "$scratch.json" || fail "the second run did not find the first: $(cat "$scratch.json")"
[ "$(wc -l < "$scratch/results.jsonl")" -eq 1 ] || fail "the second run appended to results.jsonl"
# Another seed is another run: it is made, and both stay in the file.
"$bench" --json tables --profile smoke --out "$scratch" --scenes-dir "$src/configs/scenes" --seed 2 \
  --paper-numbers "$src/docs/reference/paper-tables.json" --progress never > "$scratch.json" 2> "$scratch.err" ||
  fail "the run with seed 2 exited $?"
grep -q '"runs_now":1' "$scratch.json" || fail "seed 2 reused seed 1's run: $(cat "$scratch.json")"
[ "$(wc -l < "$scratch/results.jsonl")" -eq 2 ] || fail "results.jsonl should hold both seeds' runs"
# A run planned on another version of its scene file is not this one either: made again, both kept.
grep -q '"scene_file":"[0-9a-f]\{16\}"' "$scratch/results.jsonl" || fail "the record lacks the scene file's fingerprint"
mkdir -p "$scratch.scenes" && sed "s|\.\./robots/|$src/configs/robots/|" "$src/configs/scenes/a.yaml" > "$scratch.scenes/a.yaml"
"$bench" --json tables --profile smoke --out "$scratch" --scenes-dir "$scratch.scenes" \
  --paper-numbers "$src/docs/reference/paper-tables.json" --progress never > "$scratch.json" 2> "$scratch.err" ||
  fail "the run on the edited scene exited $?: $(cat "$scratch.err")"
grep -q '"runs_now":1' "$scratch.json" || fail "a run on another version of the scene was reused: $(cat "$scratch.json")"
[ "$(wc -l < "$scratch/results.jsonl")" -eq 3 ] || fail "results.jsonl should keep the runs on both versions"
# The scaling benchmark's smallest run: a generated 2-robot corridor, both frameworks' checks.
"$bench" --json scaling --robots 2 --checks 5 --plans 0 --robots-dir "$src/configs/robots" > "$scratch.scaling.json" 2>&1 ||
  fail "scaling exited $?: $(cat "$scratch.scaling.json")"
grep -q '"framework":"pj"' "$scratch.scaling.json" && grep -q '"framework":"schf"' "$scratch.scaling.json" ||
  fail "scaling rows: $(cat "$scratch.scaling.json")"
if [ -n "$server_bin" ]; then
  rm -f "$scratch.port"
  "$server_bin" --config "$src/tests/data/server-test.yaml" --port-file "$scratch.port" 2> "$scratch.server.log" &
  pid=$!
  trap 'kill -9 $pid 2>/dev/null' EXIT
  for _ in $(seq 600); do [ -s "$scratch.port" ] && break; sleep 0.1; done
  "$bench" --json tables --profile smoke --out "$scratch.remote" --scenes-dir "$src/configs/scenes" \
    --paper-numbers "$src/docs/reference/paper-tables.json" --progress never --server "127.0.0.1:$(cat "$scratch.port")" \
    --jobs 2 > "$scratch.remote.json" 2>&1 || fail "remote run exited $?: $(cat "$scratch.remote.json")"
  grep -q '"success":true' "$scratch.remote/results.jsonl" || fail "remote cell: $(cat "$scratch.remote/results.jsonl")"
  grep -q "\"host\":\"$(hostname)\"" "$scratch.remote/results.jsonl" || fail "the remote record lacks the server's host"
  grep -q '"build":"[^"]*, gcc ' "$scratch.remote/results.jsonl" || fail "the remote record lacks the server's build"
  grep -q '| (a) | SCHF, default |  | 1/1 · ' "$scratch.remote/tables.md" || fail "remote tables.md: $(cat "$scratch.remote/tables.md")"
fi
[ "$failures" -eq 0 ] && echo "tables smoke: ok"
exit "$failures"
