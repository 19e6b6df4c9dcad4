#!/usr/bin/env bash
# Reference object paths for the plan-quality goals (issue 15, docs/benchmarks.md "Plan quality"):
# per scene, each asymptotically optimal planner searches for SECONDS on the real validity check
# (optimize_time), one run, one thread; the reference is the path of least state-space length
# (translation + rotation at the object's half length, as the planner's state space weighs it).
#
#   scripts/reference-paths.sh [--seconds S] [--out FILE] [scene.yaml ...]
#
# Needs build/bench/m3plan-bench (scripts/build.sh). Writes one JSON object per scene and planner to
# FILE (default docs/reference/reference-paths.jsonl) and prints the table of the best per scene.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=60
out=docs/reference/reference-paths.jsonl
scenes=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n 2,10p "$0"; exit 0 ;;
    *) scenes+=("$1"); shift ;;
  esac
done
[[ ${#scenes[@]} -gt 0 ]] || scenes=(configs/scenes/{a,b,c,d,e,f}.yaml)
bench=${M3PLAN_BENCH:-build/bench/m3plan-bench}  # another build: M3PLAN_BENCH=path
[[ -x $bench ]] || { echo "reference-paths: $bench missing (run scripts/build.sh)" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
: > "$out"

planners=(BITstar PRMstar RRTstar RRTsharp)
limit=$(awk -v s="$seconds" 'BEGIN { print s + 20 }')  # one anytime search and its resolution
for scene in "${scenes[@]}"; do
  for planner in "${planners[@]}"; do
    echo "reference-paths: $scene $planner ($seconds s)" >&2
    $bench --json plan --scene "$scene" --planner "$planner" --optimize-time "$seconds" --time "$limit" \
      --threads 1 --runs 1 --seed 1 |
      /usr/bin/python3 -c '
import json, sys, yaml
scene, planner, seconds = sys.argv[1:4]
run = json.load(sys.stdin)["runs"][0]
size = yaml.safe_load(open(scene))["object"]["size"]
weight = 0.5 * max(size)
record = {"scene": scene, "planner": planner, "optimize_time_s": float(seconds), "status": run["status"],
          "time_s": run["time_s"]}
if run["success"]:
    record.update(path_length=run["path_length"], rotation=run["rotation"], rotation_weight=weight,
                  cost=run["path_length"] + weight * run["rotation"], max_yaw_excursion=run["max_yaw_excursion"])
print(json.dumps(record))
' "$scene" "$planner" "$seconds" >> "$out"
  done
done

/usr/bin/python3 - "$out" <<'EOF'
import json, sys
best = {}
for line in open(sys.argv[1]):
    r = json.loads(line)
    if "cost" in r and (r["scene"] not in best or r["cost"] < best[r["scene"]]["cost"]):
        best[r["scene"]] = r
print("| scene | reference planner | path length [m] | rotation [rad] | cost |")
print("|---|---|---|---|---|")
for scene, r in sorted(best.items()):
    print(f"| {scene} | {r['planner']} | {r['path_length']:.2f} | {r['rotation']:.2f} | {r['cost']:.2f} |")
EOF
