#!/usr/bin/env bash
# Measures speed, memory and accuracy and writes docs/PERFORMANCE.md.
#   scripts/bench.sh [BUILD_DIR]     (default: build-bench; Release, benchmarks on)
# Every Google Benchmark binary built from tests/bench/ runs, then `lidar_slam run` on the real
# KITTI drive (whole pipeline, one core via taskset) and on a simulated VLP-16 sequence.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build-bench}"
jobs="${JOBS:-2}"
out="$build/bench-results"
doc="$here/docs/PERFORMANCE.md"
one_core=""
command -v taskset >/dev/null && one_core="taskset -c 0"

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DLIDAR_SLAM_BENCHMARKS=ON >/dev/null
targets="lidar_slam"
for src in "$here"/tests/bench/*.cpp; do targets="$targets $(basename "$src" .cpp)"; done
# shellcheck disable=SC2086
cmake --build "$build" -j"$jobs" --target $targets >/dev/null
bash "$here/../shared/data/unpack.sh" "$build/data" >/dev/null
rm -rf "$out" && mkdir -p "$out"

drive="$build/data/kitti_2011_09_26_drive_0005"
for b in "$build"/bench_*; do
  [ -x "$b" ] || continue
  name="$(basename "$b")"
  echo "== $name" >&2
  $one_core "$b" --benchmark_format=console >"$out/$name.txt" 2>&1 || echo "($name failed)" >>"$out/$name.txt"
done

run_drive() {  # ground method
  rm -rf "$out/kitti_$1"
  /usr/bin/time -v -o "$out/kitti_$1.time" $one_core "$build/lidar_slam" run --quiet \
    --config "$here/configs/hdl64e_kitti.yaml" --input "$drive" --ground "$1" \
    --out "$out/kitti_$1" 2>"$out/kitti_$1.log"
}
for g in refined lego gpf; do echo "== run $g" >&2; run_drive "$g" || true; done

# A simulated VLP-16 sequence (when the simulator and the scenario exist).
sim_ok=0
if [ -f "$here/data_samples/scenarios/campus_slopes.yaml" ]; then
  echo "== simulate + run VLP-16" >&2
  rm -rf "$out/sim" "$out/sim_run"
  if "$build/lidar_slam" simulate --scenario "$here/data_samples/scenarios/campus_slopes.yaml" \
      --out "$out/sim" >/dev/null 2>&1; then
    cfg="$out/sim/config.yaml"; [ -f "$cfg" ] || cfg="$here/configs/vlp16.yaml"
    /usr/bin/time -v -o "$out/sim_run.time" $one_core "$build/lidar_slam" run --quiet \
      --config "$cfg" --input "$out/sim" --out "$out/sim_run" 2>"$out/sim_run.log" && sim_ok=1
  fi
fi

python3 - "$out" "$doc" "$sim_ok" <<'PY'
import json, os, re, subprocess, sys, datetime
out, doc, sim_ok = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
cpu = "unknown"
for line in open("/proc/cpuinfo"):
    if line.startswith("model name"):
        cpu = line.split(":", 1)[1].strip(); break
nproc = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip()
load = open("/proc/loadavg").read().split()[:3]
def rss_mb(path):
    try:
        m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(path).read())
        return int(m.group(1)) / 1024 if m else float("nan")
    except OSError:
        return float("nan")
def cpu_s(path):
    try:
        t = open(path).read()
        u = float(re.search(r"User time \(seconds\): ([\d.]+)", t).group(1))
        s = float(re.search(r"System time \(seconds\): ([\d.]+)", t).group(1))
        return u + s
    except (OSError, AttributeError):
        return float("nan")
L = []
L.append("# Performance\n")
L.append("Written by `scripts/bench.sh`; every number below is measured by that script.\n")
L.append(f"- Date: {datetime.datetime.utcnow().strftime('%Y-%m-%d %H:%M UTC')}")
L.append(f"- Machine: {nproc} cores, {cpu}; load average at the end {' '.join(load)}")
L.append("- Build: Release; runs pinned to one core with `taskset -c 0` when available.")
L.append("- The machine is shared: wall-clock rates suffer when other jobs run, so the CPU-time rate")
L.append("  (frames / (user + sys seconds)) is given too; it is the single-core throughput.\n")
L.append("## `lidar_slam run` on KITTI 2011_09_26_drive_0005 (154 HDL-64E frames)\n")
L.append("| ground | frames | complete | wall Hz | CPU Hz | read | projection | ground | segmentation | features | odometry | mapping | degenerate | skipped | path m | peak RSS MB |")
L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for g in ["refined", "lego", "gpf"]:
    p = os.path.join(out, f"kitti_{g}", "run.json")
    if not os.path.exists(p):
        L.append(f"| {g} | failed, see bench-results/kitti_{g}.log |"); continue
    r = json.load(open(p)); st = r["stage_ms"]
    c = cpu_s(os.path.join(out, f"kitti_{g}.time"))
    ms = lambda k: f"{st[k]['mean']:.1f}" if k in st else "-"
    L.append(f"| {g} | {r['frames']} | {r['complete']} | {r['hz']:.1f} | {r['frames']/c:.1f} | {ms('read')} | {ms('projection')} | {ms('ground')} | {ms('segmentation')} | {ms('features')} | {ms('odometry')} | {ms('mapping')} | {r['degenerate_frames']} | {r['skipped_frames']} | {r['path_length_m']:.2f} | {rss_mb(os.path.join(out, f'kitti_{g}.time')):.0f} |")
L.append("\nStage columns are mean wall milliseconds per frame from run.json.\n")
if sim_ok:
    r = json.load(open(os.path.join(out, "sim_run", "run.json")))
    c = cpu_s(os.path.join(out, "sim_run.time"))
    L.append("## Simulated VLP-16 (campus_slopes scenario)\n")
    L.append(f"- {r['frames']} frames, wall {r['hz']:.1f} Hz, CPU {r['frames']/c:.1f} Hz, peak RSS {rss_mb(os.path.join(out, 'sim_run.time')):.0f} MB\n")
L.append("## Google Benchmark binaries (tests/bench)\n")
for f in sorted(os.listdir(out)):
    if f.startswith("bench_") and f.endswith(".txt"):
        L.append(f"### {f[:-4]}\n\n```\n{open(os.path.join(out, f)).read().strip()}\n```\n")
open(doc, "w").write("\n".join(L) + "\n")
print(f"wrote {doc}")
PY
