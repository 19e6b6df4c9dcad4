#!/usr/bin/env bash
# The Docker image's layout without a Docker engine: install into a staging prefix, lay out the
# runtime stage with docker/stage-runtime.sh (what the Dockerfile copies), start the server from
# there as a non-root user with the image's config, check health with the image's HEALTHCHECK
# command, plan a scene through it, and stop it with SIGTERM.
#   staging_test.sh <build dir> <source dir>
set -uo pipefail
build="$1" src="$2"
scratch=$(mktemp -d /tmp/m3plan-staging.XXXXXX)
pid=""
cleanup() { [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$scratch"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; [ -f "$scratch/run/server.log" ] && tail -20 "$scratch/run/server.log"; exit 1; }

cmake --install "$build" --prefix "$scratch/install" > "$scratch/install.log" || fail "cmake --install"
bash "$src/docker/stage-runtime.sh" "$scratch/install" "$scratch/opt/m3plan" || fail "stage-runtime.sh"
runtime="$scratch/opt/m3plan"
for f in bin/m3plan-server bin/m3plan share/m3plan/configs/server-docker.yaml share/m3plan/runtime-packages.txt; do
  [ -e "$runtime/$f" ] || fail "$f missing from the runtime layout"
done
ls "$runtime"/lib/m3plan/plugins/*.so > /dev/null || fail "no built-in plugins in the runtime layout"
[ ! -e "$runtime/include" ] || fail "headers in the runtime layout"
# Every package the image installs exists in Debian's archive (it is installed here).
while read -r package; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    fail "runtime package '$package' is not a Debian package installed here"
done < "$runtime/share/m3plan/runtime-packages.txt"
grep -qx "libgrpc++1.51" "$runtime/share/m3plan/runtime-packages.txt" || fail "gRPC missing from the runtime packages"

# Non-root, as the image's USER: nobody when this runs as root.
mkdir -p "$scratch/run"
as_user=()
if [ "$(id -u)" -eq 0 ]; then
  chmod -R a+rX "$scratch" && chmod a+rwx "$scratch/run"
  as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
fi
"${as_user[@]}" "$runtime/bin/m3plan-server" --config "$runtime/share/m3plan/configs/server-docker.yaml" \
  --listen 127.0.0.1:0 --port-file "$scratch/run/port" 2> "$scratch/run/server.log" &
pid=$!
for _ in $(seq 600); do [ -s "$scratch/run/port" ] && break; sleep 0.1; done
[ -s "$scratch/run/port" ] || fail "the staged server did not start"
[ "$(awk '/^Uid:/ {print $2}' "/proc/$pid/status")" != "0" ] || fail "the server runs as root"
address="127.0.0.1:$(cat "$scratch/run/port")"
cli=("${as_user[@]}" "$runtime/bin/m3plan" --server "$address" --deadline 60)
"${cli[@]}" health > "$scratch/out.txt" 2>&1 || fail "health: $(cat "$scratch/out.txt")"
"${cli[@]}" plan --problem b --time 30 > "$scratch/out.txt" 2>&1 || fail "plan: $(cat "$scratch/out.txt")"
grep -q "status SOLVED" "$scratch/out.txt" || fail "plan not solved: $(cat "$scratch/out.txt")"
kill -TERM "$pid"
wait "$pid"
code=$?
pid=""
[ "$code" -eq 0 ] || fail "server exit $code after SIGTERM"
grep -q '"message"' "$scratch/run/server.log" || fail "the image's config logs JSON lines"
echo "ok: staged runtime ($(wc -l < "$runtime/share/m3plan/runtime-packages.txt") packages) served health and planned scene (b) as uid $(id -u nobody 2>/dev/null || id -u)"
