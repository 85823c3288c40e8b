#!/usr/bin/env bash
# shellcheck disable=SC2086  # $core is "taskset -c 1" or empty: split on purpose
# Drift of lidar_slam's three ground methods and of KISS-ICP on every sequence issue 19 names,
# and the two tools' frame rates side by side; writes the tables into docs/PERFORMANCE.md
# between <!-- bench_sequences:begin --> and <!-- bench_sequences:end -->.
#   scripts/bench_sequences.sh [BUILD_DIR]     (default: build-bench; scripts/bench.sh calls it)
# KISS_RUN: the KISS-ICP 1.2.3 single-core runner built by the anchor recipe
#   (../shared/anchors/kiss_icp/README.md; default ../kiss_build/kiss_run beside the checkout).
#   Its source is fetched, so CI cannot build it: when it is absent the KISS-ICP column says
#   so and everything else is still measured.
# SPEED_PAIRS: alternating lidar_slam / KISS-ICP runs on drive 0005 for the speed ratio (5).
# BENCH_ONLY: names of the sequences to measure again ("offroad_atv speed"), keeping the
#   others' results; by default every one is measured afresh.
# Sequences: KITTI 0005 at stride 1, 2, 5, 10 against OXTS (as the drift gate scores it); every
# scenario in data_samples/scenarios, whole, against its exact poses; offroad_atv's first
# 200 m at constant 3, 6, 9, 12, 15 m/s (10 Hz) and with 5, 10, 20 Hz sensors (6 m/s). Every
# run is pinned to core 1 (taskset), one at a time.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build-bench}"
out="$build/bench-results/sequences"
doc="$here/docs/PERFORMANCE.md"
kiss="${KISS_RUN:-$here/../kiss_build/kiss_run}"
pairs="${SPEED_PAIRS:-5}"
core=""
command -v taskset >/dev/null && core="taskset -c 1"
bin="$build/lidar_slam"

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"${JOBS:-2}" --target lidar_slam >/dev/null
bash "$here/../shared/data/unpack.sh" "$build/data" >/dev/null
drive="$build/data/kitti_2011_09_26_drive_0005"
# True when sequence $1 is to be measured in this call.
wanted() { [[ -z ${BENCH_ONLY:-} || " $BENCH_ONLY " == *" $1 "* ]]; }
[[ -n ${BENCH_ONLY:-} ]] || rm -rf "$out"
mkdir -p "$out"
have_kiss=0
[[ -x "$kiss" ]] && have_kiss=1
[[ $have_kiss == 1 ]] || echo "bench_sequences: no KISS-ICP runner at $kiss (set KISS_RUN)" >&2
uptime >"$out/load_start.txt"

# KISS-ICP's LiDAR poses as the vehicle poses lidar_slam writes, scored like lidar_slam's.
#   kiss_score DIR CONFIG REFERENCE_ARGS...
kiss_score() {
  local dir=$1 config=$2
  shift 2
  rm -rf "$dir/kiss_eval"
  python3 "$here/scripts/kiss_to_vehicle.py" "$config" "$dir/kiss.tum" "$dir/kiss_vehicle.tum"
  "$bin" eval --config "$config" --trajectory "$dir/kiss_vehicle.tum" "$@" --method kiss-icp \
    --out "$dir/kiss_eval" >"$dir/kiss_eval.log" 2>&1 || true
}

# One sequence: lidar_slam compare (lego, refined, gpf) and KISS-ICP on the same frames,
# each scored by lidar_slam eval with the same config and reference.
#   cell NAME INPUT CONFIG STRIDE REFERENCE_ARGS...
cell() {
  local name=$1 input=$2 config=$3 stride=$4
  shift 4
  local dir="$out/$name"
  rm -rf "$dir" && mkdir -p "$dir"
  echo "== $name" >&2
  $core "$bin" compare --config "$config" --input "$input" --stride "$stride" "$@" \
    --out "$dir/cmp" --quiet >"$dir/compare.log" 2>&1 || echo "(compare exit $?)" >>"$dir/compare.log"
  [[ $have_kiss == 1 ]] || return 0
  python3 "$here/scripts/kiss_input.py" "$input" "$stride" "$dir/kiss_input"
  if $core "$kiss" "$dir/kiss_input/frames" --out "$dir/kiss.tum" \
      --times "$dir/kiss_input/times.txt" --quiet >"$dir/kiss.txt" 2>"$dir/kiss.log"; then
    kiss_score "$dir" "$config" "$@"
  fi
}

for stride in 1 2 5 10; do
  wanted "kitti_0005_stride$stride" || continue
  cell "kitti_0005_stride$stride" "$drive" "$here/configs/hdl64e_kitti.yaml" "$stride" \
    --gps "$drive/oxts"
done

simulated() {  # NAME SCENARIO_YAML [FRAMES: a range for simulate --frames; empty: all]
  local sim="$out/sim/$1"
  wanted "$1" || return 0
  rm -rf "$sim"
  "$bin" simulate --scenario "$2" ${3:+--frames "$3"} --out "$sim" >/dev/null 2>&1 || {
    echo "bench_sequences: simulate $1 failed" >&2
    return 0
  }
  cell "$1" "$sim" "$sim/config.yaml" 1 --gt-poses "$sim/poses.tum"
}
for f in "$here"/data_samples/scenarios/*.yaml; do
  s=$(basename "$f" .yaml)
  grep -qx "$s" "$out/scenarios.txt" 2>/dev/null || echo "$s" >>"$out/scenarios.txt"
  simulated "$s" "$f"
done

# offroad_atv at one constant speed and sensor rate, cut to its first 200 m.
variant() {  # SPEED_MPS RATE_HZ
  local name="sweep_${1}mps_${2}hz" yaml="$out/sim/sweep_${1}mps_${2}hz.yaml"
  wanted "$name" || return 0
  mkdir -p "$out/sim"
  python3 - "$here/data_samples/scenarios/offroad_atv.yaml" "$yaml" "$1" "$2" <<'PY'
import sys, yaml
base, dst, speed, rate = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
s = yaml.safe_load(open(base))
s["name"] = f"offroad_atv_{speed:g}mps_{rate:g}hz"
s["path"]["speed"] = speed
for w in s["path"]["waypoints"]:
    w.pop("speed", None)
s["sensor"]["rate"] = rate
yaml.safe_dump(s, open(dst, "w"), sort_keys=False)
PY
  simulated "$name" "$yaml" "$(python3 -c "print(int(200 / $1 * $2) + 1)")"
}
for v in 3 6 9 12 15; do variant "$v" 10; done
for r in 5 20; do variant 6 "$r"; done

# Speed: the two tools in turn on drive 0005, each whole process timed, pinned to core 1.
if [[ $have_kiss == 1 ]] && wanted speed; then
  for p in $(seq 1 "$pairs"); do
    echo "== speed pair $p of $pairs" >&2
    rm -rf "$out/speed_ls_$p"
    /usr/bin/time -v -o "$out/speed_ls_$p.time" $core "$bin" run --quiet \
      --config "$here/configs/hdl64e_kitti.yaml" --input "$drive" --ground refined \
      --out "$out/speed_ls_$p" 2>/dev/null || true
    /usr/bin/time -v -o "$out/speed_kiss_$p.time" $core "$kiss" "$out/kitti_0005_stride1/kiss_input/frames" \
      --out "$out/speed_kiss_$p.tum" --quiet >"$out/speed_kiss_$p.txt" 2>/dev/null || true
  done
  uptime >"$out/load_speed.txt"
fi
uptime >"$out/load_end.txt"

python3 "$here/scripts/bench_sequences_table.py" "$out" "$doc" "$have_kiss" "$kiss"
