#!/usr/bin/env bash
# Screenshot of RViz watching the simulator and the controller (headless, Xvfb and
# Mesa's llvmpipe). Usage: rviz_screenshot.sh BUILD_DIR OUT.png [SCENARIO] [SECONDS]
# Needs: rviz xvfb x11-apps imagemagick (Debian packages).
set -uo pipefail
build=$(realpath "$1")
out=$2
scenario=${3:-mall}
seconds=${4:-40}
work=$(mktemp -d)
export ROS_MASTER_URI="http://127.0.0.1:$((11800 + RANDOM % 100))" ROS_IP=127.0.0.1 ROS_HOME="$work"
display=":$((90 + RANDOM % 9))"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null; done; sleep 1; for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$work"; }
trap cleanup EXIT
Xvfb "$display" -screen 0 1200x800x24 >"$work/xvfb.log" 2>&1 & pids+=($!)
roscore -p "${ROS_MASTER_URI##*:}" >"$work/core.log" 2>&1 & pids+=($!)
for _ in $(seq 100); do rostopic list >/dev/null 2>&1 && break; sleep 0.1; done
"$build/ros/hrlnav_sim" _scenario:="$scenario" _seed:=1 >"$work/sim.log" 2>&1 & pids+=($!)
"$build/ros/hrlnav_controller" _agent:=dwa >"$work/ctl.log" 2>&1 & pids+=($!)
DISPLAY=$display LIBGL_ALWAYS_SOFTWARE=1 rviz -d "$build/ros/rviz/hrlnav.rviz" >"$work/rviz.log" 2>&1 & pids+=($!)
sleep "$seconds"
DISPLAY=$display xwd -root -silent | /usr/bin/convert xwd:- "$out" && echo "wrote $out"
