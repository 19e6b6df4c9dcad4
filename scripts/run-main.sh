#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, and runs the kinematics benchmark on
# every shipped robot (10 000 reachable poses each), printing one summary line per robot.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
build="${M3PLAN_BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh" "$build"
out="$root/out"
mkdir -p "$out"
for robot in "$root"/configs/robots/*.yaml; do
  name="$(basename "$robot" .yaml)"
  "$build/bench/m3plan-bench" ik --robot "$robot" --samples 10000 --json | tee "$out/ik-$name.json" |
    /usr/bin/python3 -c 'import json,sys; r=json.load(sys.stdin); print(f"{r[\"robot\"]:>12}: {r[\"arm_dof\"]}-DOF arm, IK success {100*r[\"success_rate\"]:.2f} %, median {r[\"median_us\"]:.1f} us, p99 {r[\"p99_us\"]:.1f} us, FK {r[\"fk_median_us\"]:.2f} us, Jacobian {r[\"jacobian_median_us\"]:.2f} us")'
done
echo "reports written to $out/"
