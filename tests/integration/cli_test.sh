#!/usr/bin/env bash
# The m3plan CLI against a real server: exit codes (0 solved, 3 ran but not solved, 1 error,
# 2 usage), a scene file uploaded and planned, and the plan it writes read back and validated.
#   cli_test.sh <m3plan-server> <m3plan> <source dir> <scratch dir>
set -uo pipefail
server_bin="$1" cli="$2" src="$3" scratch="$4"
rm -rf "$scratch" && mkdir -p "$scratch"
"$server_bin" --config "$src/tests/data/server-test.yaml" --port-file "$scratch/port" 2> "$scratch/server.log" &
pid=$!
trap 'kill -9 $pid 2>/dev/null' EXIT
for _ in $(seq 600); do [ -s "$scratch/port" ] && break; sleep 0.1; done
export M3PLAN_SERVER="127.0.0.1:$(cat "$scratch/port")"
failures=0
expect() {  # expect <code> <description> <command...>
  local want="$1" what="$2"
  shift 2
  "$@" > "$scratch/out.txt" 2>&1
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; cat "$scratch/out.txt"; failures=$((failures + 1))
  else
    echo "ok: $what (exit $got)"
  fi
}
expect 0 "health" "$cli" health
expect 0 "plan a preloaded problem" "$cli" plan --problem b --time 30
expect 3 "a goal no robot can hold (threshold 1)" "$cli" plan --problem a --threshold 1.0 --time 5
expect 1 "an unknown problem" "$cli" plan --problem nowhere
grep -q "NOT_FOUND: problem_id: unknown problem 'nowhere'" "$scratch/out.txt" || { echo "FAIL: message"; failures=$((failures + 1)); }
expect 2 "usage: no problem" "$cli" plan
expect 2 "usage: unknown flag" "$cli" plan --problem b --wings 2
expect 1 "no server there" "$cli" --server 127.0.0.1:1 --deadline 2 info
expect 0 "upload a scene file and plan it, writing JSON and pictures" \
  "$cli" plan --scene "$src/configs/scenes/b.yaml" --time 30 --out "$scratch/plan-b.json" --png "$scratch/plan-b.png" \
  --plot "$scratch/metrics-b.svg"
expect 0 "the plan read back passes the validation again" "$cli" validate "$scratch/plan-b.json" --scene "$src/configs/scenes/b.yaml"
grep -q "start_and_goal passed" "$scratch/out.txt" || { echo "FAIL: validate checks the start and goal"; failures=$((failures + 1)); }
# Against a scene with another goal (b's, moved 0.5 m along y) the same plan is not valid.
sed "s|^goal: {xyz: \[22.0, 7.5,|goal: {xyz: [22.0, 8.0,|" "$src/configs/scenes/b.yaml" |
  sed "s|\.\./robots/|$src/configs/robots/|" > "$scratch/b-other-goal.yaml"
expect 3 "validate: a plan for another goal" "$cli" validate "$scratch/plan-b.json" --scene "$scratch/b-other-goal.yaml"
grep -q "INVALID: the plan's object ends .* from the scene's goal pose" "$scratch/out.txt" ||
  { echo "FAIL: validate names the goal mismatch"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
for f in plan-b.json plan-b.png metrics-b.svg; do
  [ -s "$scratch/$f" ] || { echo "FAIL: $f missing"; failures=$((failures + 1)); }
done
# The same plan through the same service in process.
expect 0 "plan --local" "$cli" plan --local --scene "$src/configs/scenes/b.yaml" --time 30
expect 0 "the uploaded problem is listed once" "$cli" problems
[ "$(grep -c ' b ' "$scratch/out.txt")" -eq 1 ] || { echo "FAIL: problem b listed $(grep -c ' b ' "$scratch/out.txt") times"; failures=$((failures + 1)); }
expect 0 "offline check" "$cli" check "$src/configs/scenes/b.yaml"
grep -q "f_RC at the start" "$scratch/out.txt" || { echo "FAIL: check reports the start's f_RC"; failures=$((failures + 1)); }
# Scene (b)'s goal moved north, r2's base toward the workspace edge: at y 12.3 its best f_RC at the
# goal beats thres by a hair (check warns), at 12.35 by nothing (check says how far off it is).
for y in 12.3 12.35; do
  sed "s|\.\./robots/|$src/configs/robots/|; s|^goal: {xyz: \[22.0, 7.5, 1.0\]|goal: {xyz: [22.0, $y, 1.0]|" \
    "$src/configs/scenes/b.yaml" > "$scratch/b-north-$y.yaml"
done
expect 0 "check: a thin goal" "$cli" check "$scratch/b-north-12.3.yaml"
grep -q "r2 .*best f_RC start 0.747, goal 0.41" "$scratch/out.txt" && grep -q "warning: its best f_RC at the goal beats the threshold by 0.01" "$scratch/out.txt" ||
  { echo "FAIL: check warns of a thin goal"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
expect 3 "check: a goal below thres" "$cli" check "$scratch/b-north-12.35.yaml"
grep -q "the best f_RC 0.3[0-9]* against the threshold 0.400" "$scratch/out.txt" && grep -q "best f_RC start 0.747, goal none above the threshold" "$scratch/out.txt" ||
  { echo "FAIL: check names the best f_RC below thres"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
# A wall across the open hall between start and goal: check and plan say the goal is cut off.
sed "s|\.\./\.\./configs/robots/|$src/configs/robots/|; s|  obstacles: \[\]|  obstacles:\n    - box: {center: [4.5, 5], size: [0.3, 10], height: 2.5}|" \
  "$src/tests/data/open_pair.yaml" > "$scratch/walled.yaml"
expect 3 "check: a goal behind a wall" "$cli" check "$scratch/walled.yaml"
grep -q "the goal is unreachable: robot 'r1': its base cannot get from its start" "$scratch/out.txt" ||
  { echo "FAIL: check says the goal is cut off"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
expect 3 "plan: a goal behind a wall" "$cli" plan --local --scene "$scratch/walled.yaml" --time 30
grep -q "INVALID_GOAL: goal unreachable: robot 'r1'" "$scratch/out.txt" ||
  { echo "FAIL: plan says the goal is cut off"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
# The goal inside that wall: check and plan both say it is an invalid goal (exit 3).
sed "s|^goal: {xyz: \[[0-9.]*, |goal: {xyz: [4.5, |" "$scratch/walled.yaml" > "$scratch/goal-in-wall.yaml"
expect 3 "check: a goal inside a wall" "$cli" check "$scratch/goal-in-wall.yaml"
grep -q "invalid goal: the object collides with the environment" "$scratch/out.txt" ||
  { echo "FAIL: check names the invalid goal"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
expect 3 "plan: a goal inside a wall" "$cli" plan --local --scene "$scratch/goal-in-wall.yaml" --time 5
# Plan quality options: the strict threshold, the base clearance, 100 Hz resampling.
expect 0 "plan --strict-threshold --control-period 0.01" "$cli" plan --local --scene "$src/configs/scenes/a.yaml" --time 30 \
  --strict-threshold --control-period 0.01 --min-base-clearance 0.05
grep -q "resampled every 0.010 s" "$scratch/out.txt" && grep -q "timing: .* s to execute within the velocity and acceleration limits" "$scratch/out.txt" ||
  { echo "FAIL: plan report lacks the timing or the resampling"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
! grep -q "note: robot" "$scratch/out.txt" || { echo "FAIL: a strict plan notes f_RC below thres"; failures=$((failures + 1)); }
# By default the threshold binds at the checked states only: the report says where a robot passes lower.
expect 0 "plan: f_RC below thres between checked states" "$cli" plan --local --scene "$src/configs/scenes/a.yaml" --seed 3 --threads 1
grep -q "note: robot 'r[12]' passes f_RC 0\.[0-3][0-9]* on the way, not above the threshold 0.40 (it binds at checked states; --strict-threshold" \
  "$scratch/out.txt" || { echo "FAIL: the report notes f_RC below thres"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
# Scene (e) with r4 where it first stood, 0.25 m from the first wall: f_RC 0.28 at the start.
sed "s|\.\./robots/|$src/configs/robots/|; /name: r4/,/start:/ s|start: \[.*\]|start: [5.300000, 7.500000, 3.141593, -0.617046, 2.086629, -1.071090, 1.475366, -0.118054, 0.699664, -0.608142]|" \
  "$src/configs/scenes/e.yaml" > "$scratch/e-low-start.yaml"
expect 3 "a start whose robot is below the strict threshold" "$cli" plan --local --scene "$scratch/e-low-start.yaml" --time 5 \
  --strict-threshold
grep -q "f_RC at the start is 0.28" "$scratch/out.txt" || { echo "FAIL: the strict start names the robot"; failures=$((failures + 1)); }
expect 1 "a base clearance out of range" "$cli" plan --local --scene "$src/configs/scenes/a.yaml" --min-base-clearance 20
grep -q "tuning.min_base_clearance_m: must be within \[0, 10\] m" "$scratch/out.txt" ||
  { echo "FAIL: the clearance error names the field"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
expect 0 "solve-start proposes a valid start" "$cli" solve-start "$src/configs/scenes/c.yaml"
grep -q "# valid start" "$scratch/out.txt" && grep -q "from the nearest joint limit" "$scratch/out.txt" ||
  { echo "FAIL: solve-start report"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
# A new scene without robot starts: check names what is missing, solve-start proposes them.
sed "s|\.\./\.\./configs/robots/|$src/configs/robots/|; /^    start: \[/d" "$src/tests/data/open_pair.yaml" > "$scratch/no-starts.yaml"
expect 1 "check: a scene without robot starts" "$cli" check "$scratch/no-starts.yaml"
grep -q "missing required key 'team\[0\].start' (\`m3plan solve-start\` proposes" "$scratch/out.txt" ||
  { echo "FAIL: check points to solve-start"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
expect 0 "solve-start: a scene without robot starts" "$cli" solve-start "$scratch/no-starts.yaml"
grep -q "# r1: no start of 9 values in the file; solved from its grasp" "$scratch/out.txt" && grep -q "# valid start" "$scratch/out.txt" ||
  { echo "FAIL: solve-start proposes the missing starts"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
expect 1 "solve-start --keep-bases: a scene without robot starts" "$cli" solve-start --keep-bases "$scratch/no-starts.yaml"
grep -q "robot 'r1': --keep-bases needs its start" "$scratch/out.txt" ||
  { echo "FAIL: --keep-bases names the robot without a start"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
# Two robots grasping a crate from above (the grasps point nowhere on the ground): their bases
# stand outward of the crate, apart, not on top of each other.
cat > "$scratch/from-above.yaml" <<EOF
name: from-above
environment:
  resolution: 0.05
  workspace: {min: [0, 0, 0], max: [14, 8, 3]}
  obstacles: []
object: {name: crate, size: [0.6, 0.4, 0.3]}
team:
  - {name: left, robot: $src/configs/robots/ur5_omni.yaml, grasp: {xyz: [-0.2, 0, 0.15], rpy: [3.14159265, 0, 0]}}
  - {name: right, robot: $src/configs/robots/iiwa14_omni.yaml, grasp: {xyz: [0.2, 0, 0.15], rpy: [3.14159265, 0, 0]}}
start: {xyz: [2.5, 4.0, 0.8], rpy: [0, 0, 0.785398]}
goal: {xyz: [12.0, 4.2, 0.8], rpy: [0, 0, 0]}
bounds: {x: [0.5, 13.5], y: [0.5, 7.5], z: [0.5, 1.3], roll: [-0.25, 0.25], pitch: [-0.25, 0.25], yaw: [-3.1416, 3.1416]}
EOF
expect 0 "solve-start: grasps from above" "$cli" solve-start "$scratch/from-above.yaml"
grep -q "# valid start" "$scratch/out.txt" || { echo "FAIL: solve-start places the bases apart"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
# Robots given only where their bases are parked, [x, y, yaw]: the bases stay, the arms are solved.
sed "/name: left/ s|grasp: {|start: [1.71, 3.6, 0.385], grasp: {|; /name: right/ s|grasp: {|start: [3.017, 5.068, -2.356], grasp: {|" \
  "$scratch/from-above.yaml" > "$scratch/parked.yaml"
expect 0 "solve-start: bases given alone" "$cli" solve-start "$scratch/parked.yaml"
grep -q "# left: only its base in the file (1.710, 3.600, 0.385); its arm solved there" "$scratch/out.txt" &&
  grep -qF "start: [1.710000, 3.600000, 0.385000, " "$scratch/out.txt" && grep -q "# valid start" "$scratch/out.txt" ||
  { echo "FAIL: solve-start keeps bases given alone"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
# A base kept where the grasp is out of its arm's reach: solve-start says so.
sed "/name: right/ s|grasp: {|start: [5.5, 4.0, 0, 0, 0, 0, 0, 0, 0, 0], grasp: {|; /name: left/ s|grasp: {|start: [1.9, 3.4, 0.785398, 0, 0, 0, 0, 0, 0], grasp: {|" \
  "$scratch/from-above.yaml" > "$scratch/out-of-reach.yaml"
expect 1 "solve-start --keep-bases: a grasp out of reach" "$cli" solve-start --keep-bases "$scratch/out-of-reach.yaml"
grep -q "robot 'right': the grasp is out of the arm's reach from its start base" "$scratch/out.txt" ||
  { echo "FAIL: solve-start names the unreachable grasp"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
# A scene file the server refuses: the message names the file and the coordinate out of range.
sed "s|^goal: {xyz: \[12.0, 4.2, 0.8\]|goal: {xyz: [12.0, 4.2, 0.15]|" "$scratch/out-of-reach.yaml" > "$scratch/goal-low.yaml"
expect 1 "a goal below the bounds" "$cli" plan --scene "$scratch/goal-low.yaml" --time 5
grep -qF "INVALID_ARGUMENT: $scratch/goal-low.yaml: the goal object pose is outside 'bounds' (z = 0.150 m, not in [0.500, 1.300])" \
  "$scratch/out.txt" || { echo "FAIL: the refusal names the file and the coordinate"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
# A start joint at its limit: check warns, solve-start --keep-bases gives that arm room and keeps
# every base and every arm that had room, and check is then quiet.
pinned_r3="[2.000000, 7.500000, -0.000000, 6.099538, 6.261305, -1.121065, -1.998647, -1.387149, -3.141593]"
r1_start="[3.500000, 5.300000, 1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, 1.570796]"
sed "s|\.\./robots/|$src/configs/robots/|; /name: r3/,/start:/ s|start: \[.*\]|start: $pinned_r3|" \
  "$src/configs/scenes/d.yaml" > "$scratch/pinned.yaml"
expect 0 "check: a start joint at its limit" "$cli" check "$scratch/pinned.yaml"
grep -q "warning: joint 'shoulder_lift_joint' starts 0.022 rad from its limit" "$scratch/out.txt" ||
  { echo "FAIL: check names the joint at its limit"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
expect 0 "solve-start --keep-bases" "$cli" solve-start --keep-bases "$scratch/pinned.yaml"
grep -q "# valid start" "$scratch/out.txt" && grep -qF "start: $r1_start   # r1" "$scratch/out.txt" &&
  grep -qF "start: [2.000000, 7.500000, -0.000000, " "$scratch/out.txt" && ! grep -qF "start: $pinned_r3" "$scratch/out.txt" ||
  { echo "FAIL: solve-start --keep-bases"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
solved_r3="$(sed -n 's|^ *start: \(\[.*\]\)   # r3$|\1|p' "$scratch/out.txt")"
sed "/name: r3/,/start:/ s|start: \[.*\]|start: $solved_r3|" "$scratch/pinned.yaml" > "$scratch/unpinned.yaml"
expect 0 "check after solve-start --keep-bases" "$cli" check "$scratch/unpinned.yaml"
! grep -q "warning: joint" "$scratch/out.txt" || { echo "FAIL: the solved start still warns"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
# Robot descriptions: the shipped mesh robot checks, uploads with its meshes and SRDF, and plans.
expect 0 "check-robot on the mesh robot" "$cli" check-robot "$src/configs/robots/ur5_omni_mesh.yaml" --samples 200 \
  --srdf-out "$scratch/written.srdf"
grep -q "13 mesh (convex hull)" "$scratch/out.txt" && grep -q "usable: yes" "$scratch/out.txt" ||
  { echo "FAIL: check-robot report"; cat "$scratch/out.txt"; failures=$((failures + 1)); }
grep -q '<disable_collisions link1="base_link" link2="wheel_fl" reason="Adjacent"/>' "$scratch/written.srdf" ||
  { echo "FAIL: check-robot --srdf-out"; failures=$((failures + 1)); }
sed "s|neutral: \[.*\]|neutral: [0.0, -1.5708, 3.14, 0.0, 0.0, 0.0]|; s|urdf: ur5_omni.urdf|urdf: $src/configs/robots/ur5_omni.urdf|" \
  "$src/configs/robots/ur5_omni.yaml" > "$scratch/folded.yaml"
expect 3 "check-robot: the neutral configuration collides with itself" "$cli" check-robot "$scratch/folded.yaml" --samples 50
grep -q "self-collision at the neutral configuration (shoulder_link - forearm_link)" "$scratch/out.txt" ||
  { echo "FAIL: check-robot names the pair"; failures=$((failures + 1)); }
sed "s|package://ur5_omni_mesh/meshes/forearm_link_0.stl|package://ur5_omni_mesh/meshes/none.stl|" \
  "$src/configs/robots/ur5_omni_mesh/urdf/ur5_omni_mesh.urdf" > "$scratch/broken.urdf"
sed "s|urdf: .*|urdf: $scratch/broken.urdf|; s|{ur5_omni_mesh: ur5_omni_mesh}|{ur5_omni_mesh: $src/configs/robots/ur5_omni_mesh}|" \
  "$src/configs/robots/ur5_omni_mesh.yaml" > "$scratch/broken.yaml"
expect 1 "check-robot: a mesh that is not there" "$cli" check-robot "$scratch/broken.yaml"
grep -q "link 'forearm_link' mesh 'package://ur5_omni_mesh/meshes/none.stl'" "$scratch/out.txt" ||
  { echo "FAIL: the missing mesh is named"; failures=$((failures + 1)); }
expect 0 "load-robot uploads the mesh robot's files" "$cli" load-robot "$src/configs/robots/ur5_omni_mesh.yaml"
expect 0 "plan scene (c) with mesh robots, uploaded from the scene file" "$cli" plan --scene "$src/configs/scenes/c-mesh.yaml" --time 30
# A client that dies mid-plan (SIGKILL, no cancel sent): the server sees the connection go and
# stops the plan long before its 20 s limit.
"$cli" plan --problem decoupled_trap --framework decoupled --time 20 > /dev/null 2>&1 &
client=$!
for _ in $(seq 100); do "$cli" info 2>/dev/null | grep -q '"activePlans": 1' && break; sleep 0.05; done
kill -9 $client; wait $client 2>/dev/null
killed_at=$(date +%s%N)
for _ in $(seq 500); do "$cli" info 2>/dev/null | grep -q '"activePlans"' || break; sleep 0.01; done
stopped_ms=$(( ($(date +%s%N) - killed_at) / 1000000 ))
if "$cli" info 2>/dev/null | grep -q '"activePlans"' || [ "$stopped_ms" -gt 2000 ]; then
  echo "FAIL: the plan of a killed client still runs ${stopped_ms} ms later"; failures=$((failures + 1))
else
  echo "ok: the plan of a killed client stopped within ${stopped_ms} ms (polling with the CLI)"
fi
# TLS and a bearer token: the CLI's --tls-ca and --token-file (M3PLAN_TOKEN), and the image's
# HEALTHCHECK command staying open without a token.
"$src/tests/integration/make_test_certs.sh" "$scratch/certs"
echo "cli-test-token" > "$scratch/token"
printf 'listen: 127.0.0.1:0\npreload: {problems: [%s]}\ntls: {certificate: %s, private_key: %s}\nauth: {tokens_file: %s}\n' \
  "$src/configs/scenes/b.yaml" "$scratch/certs/server.crt" "$scratch/certs/server.key" "$scratch/token" > "$scratch/tls.yaml"
"$server_bin" --config "$scratch/tls.yaml" --port-file "$scratch/tls-port" 2> "$scratch/tls-server.log" &
tls_pid=$!
for _ in $(seq 600); do [ -s "$scratch/tls-port" ] && break; sleep 0.1; done
tls_server="127.0.0.1:$(cat "$scratch/tls-port")"
expect 0 "TLS: health without a token" "$cli" --server "$tls_server" --tls-ca "$scratch/certs/ca.crt" health
expect 1 "TLS: a plan without a token" "$cli" --server "$tls_server" --tls-ca "$scratch/certs/ca.crt" plan --problem b
grep -q "UNAUTHENTICATED" "$scratch/out.txt" || { echo "FAIL: UNAUTHENTICATED expected"; failures=$((failures + 1)); }
expect 0 "TLS: a plan with --token-file" "$cli" --server "$tls_server" --tls-ca "$scratch/certs/ca.crt" \
  --token-file "$scratch/token" plan --problem b --time 30
expect 0 "TLS: a plan with M3PLAN_TOKEN" env M3PLAN_TOKEN=cli-test-token "$cli" --server "$tls_server" \
  --tls-ca "$scratch/certs/ca.crt" plan --problem b --time 30
kill -TERM $tls_pid
wait $tls_pid || { echo "FAIL: the TLS server did not exit 0"; failures=$((failures + 1)); }
kill -TERM $pid
wait $pid
code=$?
[ "$code" -eq 0 ] || { echo "FAIL: server exit $code after SIGTERM"; failures=$((failures + 1)); }
trap - EXIT
echo "$((12 - 0)) checks, $failures failed"
exit $((failures > 0))
