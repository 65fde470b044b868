#!/usr/bin/env bash
# A ros_ test: a real roscore on a free port, the node and rosbag play through replay.launch,
# and ros_replay_check watching the node. Everything it starts is stopped at exit.
#   run_replay_test.sh MODE BAG PACKAGE_DIR CHECKER [CHECKER ARGS...]
#   MODE: equivalence | stale (the bag is cut at STALE_FROM s, lasers only) | services |
#         wallclock (no bag: walkmate.launch on the wall clock with MAP_YAML, nothing publishing)
set -euo pipefail
mode=$1 bag=$2 package_dir=$3 checker=$4
shift 4
work=$(mktemp -d "${TMPDIR:-/tmp}/walkmate_ros_test.XXXXXX")
pids=()
cleanup() {
  local rc=$?
  for p in "${pids[@]}"; do kill -INT -- "-$p" 2>/dev/null || true; done
  for _ in $(seq 50); do
    local alive=0
    for p in "${pids[@]}"; do kill -0 -- "-$p" 2>/dev/null && alive=1; done
    [ "$alive" = 0 ] && break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL -- "-$p" 2>/dev/null || true; done
  if [ "$rc" -ne 0 ]; then
    for f in "$work"/*.log; do echo "---- $f (last lines)"; tail -n 30 "$f"; done
  fi
  rm -rf "$work"
  exit "$rc"
}
trap cleanup EXIT

port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_HOSTNAME=127.0.0.1 ROS_HOME="$work" ROS_LOG_DIR="$work/log"
export ROS_PACKAGE_PATH="$package_dir${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
setsid roscore -p "$port" > "$work/roscore.log" 2>&1 &
pids+=($!)
for i in $(seq 300); do
  rosparam get /run_id > /dev/null 2>&1 && break
  [ "$i" = 300 ] && { echo "roscore did not come up on port $port within 30 s"; exit 1; }
  sleep 0.1
done

play_bag="$bag"
if [ "$mode" = stale ]; then
  cut=$(python3 -c "print(1000.0 + float('${STALE_FROM:?STALE_FROM is required in stale mode}'))")
  rosbag filter "$bag" "$work/cut.bag" "not topic.startswith('/naoqi_driver/laser') or t.to_sec() < $cut" > "$work/filter.log" 2>&1
  play_bag="$work/cut.bag"
  set -- "$@" --stale-from "$STALE_FROM"
fi

setsid "$checker" --bag "$bag" --mode "$mode" "$@" > "$work/check.log" 2>&1 &
checker_pid=$!
pids+=($checker_pid)
if [ "$mode" = wallclock ]; then
  setsid roslaunch "$package_dir/walkmate/launch/walkmate.launch" map_yaml:="${MAP_YAML:?MAP_YAML is required in wallclock mode}" \
    > "$work/roslaunch.log" 2>&1 &
else
  setsid roslaunch "$package_dir/walkmate/launch/replay.launch" bag:="$play_bag" planning_seed:="${PLANNING_SEED:-0}" \
    > "$work/roslaunch.log" 2>&1 &
fi
launch_pid=$!
pids+=($launch_pid)
# The checker decides; roslaunch ending first (the bag over, or a launch error) leaves it 15 s.
launch_gone=0
while kill -0 "$checker_pid" 2>/dev/null; do
  if ! kill -0 "$launch_pid" 2>/dev/null; then
    launch_gone=$((launch_gone + 1))
    [ "$launch_gone" -gt 150 ] && { echo "roslaunch ended and the checker did not finish"; exit 1; }
  fi
  sleep 0.1
done
rc=0
wait "$checker_pid" || rc=$?
cat "$work/check.log"
exit "$rc"
