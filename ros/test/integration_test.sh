#!/usr/bin/env bash
# ROS integration test: a ROS master on loopback, the simulator and the controller
# (DWA) on a small scenario. Checks that the robot reaches the goal, that cmd_vel
# goes to zero within 0.5 s after the scan stops, that odd scans (NaN/inf, another
# ray count) are handled, that `hrlnav explain` works on a bag recorded here, and
# that with a route layer in ~deploy the controller follows a route planned on the simulator's
# map: the `straight` agent, which drives into the room's wall bare, gets round it;
# and that with a shield layer the same agent, bare, stops short of the wall instead.
# Usage: integration_test.sh BUILD_DIR SOURCE_DIR. Cleans up every process it starts.
set -uo pipefail
build=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d /tmp/hrlnav_ros_test.XXXXXX)
port=$((11400 + RANDOM % 400))
export ROS_MASTER_URI="http://127.0.0.1:${port}" ROS_IP=127.0.0.1 ROS_HOME="$work/ros_home" ROS_LOG_DIR="$work/log"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null; done
  sleep 0.5
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
  [ -n "${KEEP_WORK:-}" ] || rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$work"/*.log; do echo "--- $f"; tail -n 20 "$f"; done; exit 1; }

roscore -p "$port" >"$work/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do rostopic list >/dev/null 2>&1 && break; sleep 0.1; done
rostopic list >/dev/null 2>&1 || fail "ROS master did not start"

scenario="$src/tests/data/ros_room_scenario.yaml"
"$build/ros/hrlnav_sim" _scenario:="$scenario" _seed:=3 >"$work/sim.log" 2>&1 &
sim=$!
pids+=($sim)
# Timeout 0.25 s: a stop comes at the first 5 Hz tick after the scan is that old, so at
# most 0.45 s after it, inside step 2's 0.5 s with room for scheduling jitter (0.3 s
# left no room: 0.501 s measured once on a loaded machine).
"$build/ros/hrlnav_controller" _agent:=dwa _timeout:=0.25 _goal_tolerance:=0.5 >"$work/controller.log" 2>&1 &
controller=$!
pids+=($controller)
rosbag record -O "$work/run.bag" /scan /odom /move_base_simple/goal >"$work/bag.log" 2>&1 &
bag=$!
pids+=($bag)

echo "== 1. the robot reaches the goal (8, 6)"
"$build/ros/hrlnav_ros_check" reach 8.0 6.0 0.6 90 || fail "goal not reached"

kill -INT "$bag"; wait "$bag" 2>/dev/null
echo "== 2. the scan stops: cmd_vel must be zero within 0.5 s"
# Drive somewhere else first, so that the controller is moving when the scan stops.
"$build/ros/hrlnav_ros_check" goal 2.0 8.5 || fail "could not send a goal"
"$build/ros/hrlnav_ros_check" stop 0.5 10 >"$work/stop.out" 2>&1 &
checker=$!
sleep 3
kill -INT "$sim"; wait "$sim" 2>/dev/null
wait "$checker"; rc=$?
cat "$work/stop.out"
[ $rc -eq 0 ] || fail "cmd_vel did not stop in time"

echo "== 3. NaN/inf and a 1081-ray 270-degree scan are handled"
"$build/ros/hrlnav_ros_check" robust 3 || fail "odd scans were not handled"

echo "== 4. hrlnav explain on the recorded bag"
"$build/apps/hrlnav/hrlnav" explain --agent dwa --bag "$work/run.bag" --out "$work/explain" || fail "explain failed"
rows=$(($(wc -l <"$work/explain/explanation.csv") - 1))
[ "$rows" -gt 20 ] || fail "explanation trace has only $rows rows"
[ -s "$work/explain/explanation.png" ] || fail "no explanation plot"
echo "explain: $rows steps"

echo "== 5. route guide: the straight agent follows a route round the wall to (8, 6)"
kill -INT "$controller"; wait "$controller" 2>/dev/null
"$build/ros/hrlnav_sim" _scenario:="$scenario" _seed:=3 _end_on_crash:=true >"$work/sim2.log" 2>&1 &
sim2=$!
pids+=($sim2)
"$build/ros/hrlnav_controller" _agent:=straight _timeout:=0.3 _goal_tolerance:=0.5 _deploy:=none _deploy_set:="route.lookahead_m=2.0" \
  >"$work/controller2.log" 2>&1 &
controller2=$!
pids+=($controller2)
"$build/ros/hrlnav_ros_check" route 8.0 6.0 1.0 30 >"$work/route.out" 2>&1 &
route_check=$!
"$build/ros/hrlnav_ros_check" reach 8.0 6.0 0.6 90 || fail "goal not reached with the route guide"
wait "$route_check"; rc=$?
cat "$work/route.out"
[ $rc -eq 0 ] || fail "no route round the wall on ~route"
grep -q "hrlnav_sim: collision" "$work/sim2.log" && fail "the robot touched something on the way"

echo "== 6. safety shield: the straight agent, without the route, stops short of the wall"
kill -INT "$controller2" "$sim2"; wait "$controller2" "$sim2" 2>/dev/null
"$build/ros/hrlnav_sim" _scenario:="$scenario" _seed:=3 _end_on_crash:=true >"$work/sim3.log" 2>&1 &
sim3=$!
pids+=($sim3)
# _deploy_set set again: private parameters stay on the server from the node before.
"$build/ros/hrlnav_controller" _agent:=straight _timeout:=0.3 _goal_tolerance:=0.5 _deploy:=none _deploy_set:="shield=on" \
  >"$work/controller3.log" 2>&1 &
controller3=$!
pids+=($controller3)
"$build/ros/hrlnav_ros_check" goal 8.0 6.0 || fail "could not send a goal"
sleep 20
kill -INT "$controller3" "$sim3"; wait "$controller3" "$sim3" 2>/dev/null  # their logs are complete on exit
grep -q "hrlnav_sim: collision" "$work/sim3.log" && fail "the shielded robot touched the wall"
grep -q "safety shield changed the command" "$work/controller3.log" || fail "the shield never stepped in"
echo "shield: no collision in 20 s, the shield stepped in"
echo "1 passed, 0 failed"
