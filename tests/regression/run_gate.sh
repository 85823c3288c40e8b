#!/usr/bin/env bash
# CI regression gate on drift %: runs `lidar_slam compare` on the three gated sequences and
# checks every method against tests/regression/baseline.yaml.
# Then scores the offroad_atv trajectories against the trail's GPS log (gps_acceptance.sh).
#
#   tests/regression/run_gate.sh BUILD_DIR [WORK_DIR]
#
# BUILD_DIR holds the lidar_slam binary and the unpacked real data (BUILD_DIR/data, see
# ../shared/data/unpack.sh). WORK_DIR (default BUILD_DIR/regression) is replaced.
# Exit code: 0 all within the baseline, 3 a drift regression (the output names the method and
# the margin), 2 a bad input, 1 anything else. All three sequences run even when one fails.
set -uo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: $0 BUILD_DIR [WORK_DIR]" >&2
  exit 2
fi
BUILD=$(cd "$1" && pwd) || exit 2
SOURCE=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
BIN="$BUILD/lidar_slam"
BASELINE="$SOURCE/tests/regression/baseline.yaml"
WORK=${2:-"$BUILD/regression"}
KITTI="$BUILD/data/kitti_2011_09_26_drive_0005"
# The whole offroad trail (1152 frames, 670 m): over its first 200 frames lego leads, over the
# whole of it refined drifts 0.456 % against lego's 2.647 %, the difference the gate must see.
OFFROAD_FRAMES=""  # a range for simulate --frames; empty: the whole trail

[[ -x "$BIN" ]] || { echo "run_gate: no lidar_slam binary in $BUILD" >&2; exit 2; }
rm -rf "$WORK" && mkdir -p "$WORK"

worst=0
results=()
# Records one step's exit code; a regression (3) outranks an error, which outranks success.
record() {
  local name=$1 code=$2
  results+=("$name: exit $code")
  if [[ $code -eq 3 ]]; then
    worst=3
  elif [[ $code -ne 0 && $worst -ne 3 ]]; then
    worst=$code
  fi
}

# Simulated sequences are gated against their exact ground-truth poses: the gate should see the
# SLAM change, not the simulated GPS noise.
simulated() {
  local name=$1 frames=$2
  local sim="$WORK/sim/$name"
  if ! "$BIN" simulate --scenario "$SOURCE/data_samples/scenarios/$name.yaml" --out "$sim" \
      ${frames:+--frames "$frames"} > "$WORK/$name.simulate.log" 2>&1; then
    echo "run_gate: simulate $name failed:" >&2
    tail -5 "$WORK/$name.simulate.log" >&2
    record "$name" 1
    return
  fi
  echo "== $name (simulated, $( (ls "$sim/frames" | wc -l) 2>/dev/null) frames)"
  "$BIN" compare --config "$sim/config.yaml" --input "$sim" --gt-poses "$sim/poses.tum" \
    --out "$WORK/$name" --baseline "$BASELINE" --sequence "$name" --quiet
  record "$name" $?
}

start=$SECONDS
simulated demo ""
simulated offroad_atv "$OFFROAD_FRAMES"
# The same trajectories against the trail's RTK-GPS log (position only): the start attitude
# and the drift's uncertainty as issue 17 accepts them, a few seconds of `eval` (no SLAM run).
if [[ -f "$WORK/offroad_atv/refined/result.json" ]]; then
  echo "== offroad_atv against gps.nmea and gps.csv (start attitude from the log)"
  bash "$SOURCE/tests/regression/gps_acceptance.sh" "$BIN" "$WORK/sim/offroad_atv" \
    "$WORK/offroad_atv" "$WORK/offroad_atv_gps"
  record offroad_atv_gps $?
fi

echo "== kitti_2011_09_26_drive_0005 (real, OXTS reference)"
if [[ ! -d "$KITTI/velodyne_points/data" ]]; then
  bash "$SOURCE/../shared/data/unpack.sh" "$BUILD/data" > /dev/null 2>&1 || true
fi
if [[ -d "$KITTI/velodyne_points/data" ]]; then
  "$BIN" compare --config "$SOURCE/configs/hdl64e_kitti.yaml" --input "$KITTI" \
    --gps "$KITTI/oxts" --out "$WORK/kitti_2011_09_26_drive_0005" --baseline "$BASELINE" \
    --sequence kitti_2011_09_26_drive_0005 --quiet
  record kitti_2011_09_26_drive_0005 $?
else
  echo "run_gate: no KITTI drive at $KITTI (unpack ../shared/data first)" >&2
  record kitti_2011_09_26_drive_0005 2
fi

echo "== gate summary ($((SECONDS - start)) s)"
printf '  %s\n' "${results[@]}"
case $worst in
  0) echo "gate: passed" ;;
  3) echo "gate: DRIFT REGRESSION (see REGRESSION lines above)" ;;
  *) echo "gate: could not run every sequence (exit $worst)" ;;
esac
exit "$worst"
