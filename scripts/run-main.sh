#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, and plans a shipped scene in process
# (scene (c) of the paper's Fig. 4 by default: three robots, two walls, a turn), printing a summary
# and writing a picture of the plan to out/plan-<scene>.png. Usage: run-main.sh [scene-name]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scene="${1:-c}"
bash "$root/scripts/install-deps.sh"
build="${M3PLAN_BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh" "$build"
out="$root/out"
mkdir -p "$out"
"$build/clients/scene/m3plan-scene" plan "$root/configs/scenes/$scene.yaml" --time 60 --png "$out/plan-$scene.png"
