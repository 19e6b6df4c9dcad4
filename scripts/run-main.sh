#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, starts m3plan-server on the default config
# (configs/server.yaml, on a free loopback port), plans a shipped scene through the `m3plan` CLI
# with progress (scene (c) of the paper's Fig. 4 by default: three robots, two walls, a turn),
# prints the summary, writes out/plan-<scene>.json, out/plan-<scene>.png and
# out/metrics-<scene>.png, and stops the server. Usage: run-main.sh [scene-name]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scene="${1:-c}"
bash "$root/scripts/install-deps.sh"
build="${M3PLAN_BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh" "$build"
out="$root/out"
mkdir -p "$out"

port_file="$(mktemp -u)"
"$build/server/m3plan-server" --config "$root/configs/server.yaml" --listen 127.0.0.1:0 --port-file "$port_file" \
  2> "$out/server.log" &
server_pid=$!
trap 'kill -TERM $server_pid 2>/dev/null || true; wait $server_pid 2>/dev/null || true; rm -f "$port_file"' EXIT
for _ in $(seq 600); do
  [ -s "$port_file" ] && break
  kill -0 $server_pid 2>/dev/null || { cat "$out/server.log"; echo "m3plan-server did not start" >&2; exit 1; }
  sleep 0.1
done
[ -s "$port_file" ] || { echo "m3plan-server did not start within 60 s" >&2; exit 1; }
server="127.0.0.1:$(cat "$port_file")"
echo "m3plan-server on $server (log: out/server.log)"
"$build/clients/cli/m3plan" --server "$server" plan --scene "$root/configs/scenes/$scene.yaml" --time 60 --progress \
  --out "$out/plan-$scene.json" --png "$out/plan-$scene.png" --plot "$out/metrics-$scene.png"
