#!/usr/bin/env bash
# Measures speed, memory and accuracy and writes them into docs/PERFORMANCE.md, between the
# markers <!-- bench.sh:begin --> and <!-- bench.sh:end --> (the rest of the file is prose).
#   scripts/bench.sh [BUILD_DIR]     (default: build-bench; Release, benchmarks on)
# Every Google Benchmark binary built from tests/bench/ runs, then `lidar_slam run` on the real
# KITTI drive (whole pipeline, one core via taskset) and on a simulated VLP-16 sequence; then
# scripts/bench_sequences.sh: drift on every sequence of issue 19 (drive 0005 at stride 1, 2, 5,
# 10, the scenarios, speed and sensor-rate sweeps) beside KISS-ICP, whose runner it takes from
# KISS_RUN (default ../kiss_build/kiss_run; skipped with a note when absent), and the two
# tools' speed ratio from alternating runs on one core.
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
    --out "$out/kitti_$1" 2>"$out/kitti_$1.log" &&
    "$build/lidar_slam" eval --trajectory "$out/kitti_$1/trajectory.tum" --gps "$drive/oxts" \
      --out "$out/kitti_$1/eval" >/dev/null 2>&1
}
for g in refined lego gpf; do echo "== run $g" >&2; run_drive "$g" || true; done

# A simulated VLP-16 sequence of 1000 frames (the memory target is for 1000 frames): the first
# 1000 of the off-road trail, about 580 m.
sim_ok=0
echo "== simulate + run VLP-16, 1000 frames" >&2
rm -rf "$out/sim" "$out/sim_run"
if "$build/lidar_slam" simulate --scenario "$here/data_samples/scenarios/offroad_atv.yaml" \
    --frames 1000 --out "$out/sim" >/dev/null 2>&1; then
  /usr/bin/time -v -o "$out/sim_run.time" $one_core "$build/lidar_slam" run --quiet \
    --config "$out/sim/config.yaml" --input "$out/sim" --out "$out/sim_run" \
    2>"$out/sim_run.log" && sim_ok=1
  "$build/lidar_slam" eval --trajectory "$out/sim_run/trajectory.tum" \
    --gt-poses "$out/sim/poses.tum" --out "$out/sim_run/eval" >/dev/null 2>&1 || true
fi

# The other simulated VLP-16 scenarios, for their rates: a campus with buildings (about four
# times the off-road trail's features) and the short demo drive. They take a second or two,
# so each runs BENCH_REPEATS times (default 5) for a median and a range; the repeats must
# give the same trajectory bytes.
repeats="${BENCH_REPEATS:-5}"
for spec in campus_slopes:200 demo:150; do
  name=${spec%%:*}
  echo "== simulate + run VLP-16 $name ($repeats runs)" >&2
  rm -rf "$out/sim_$name" "$out/sim_${name}_run"*
  "$build/lidar_slam" simulate --scenario "$here/data_samples/scenarios/$name.yaml" \
    --frames "${spec##*:}" --out "$out/sim_$name" >/dev/null 2>&1 || continue
  for r in $(seq 1 "$repeats"); do
    run="$out/sim_${name}_run"
    [[ $r -gt 1 ]] && run="$out/sim_${name}_run_$r"
    /usr/bin/time -v -o "$run.time" $one_core "$build/lidar_slam" run --quiet \
      --config "$out/sim_$name/config.yaml" --input "$out/sim_$name" --out "$run" \
      2>"$run.log" || continue 2
  done
  "$build/lidar_slam" eval --trajectory "$out/sim_${name}_run/trajectory.tum" \
    --gt-poses "$out/sim_$name/poses.tum" --out "$out/sim_${name}_run/eval" >/dev/null 2>&1 || true
done

python3 - "$out" "$doc" "$sim_ok" <<'PY'
import json, os, re, statistics, subprocess, sys, datetime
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
def drift(run_dir):
    try:
        r = json.load(open(os.path.join(run_dir, "eval", "result.json")))
        return f"{r['drift_pct']:.3f} % of {r['distance_m']:.1f} m"
    except (OSError, KeyError, ValueError):
        return "-"
L = []
L.append("<!-- bench.sh:begin -->")
L.append("## Measured by `scripts/bench.sh`\n")
L.append("Every number in this section is written by that script.\n")
L.append(f"- Date: {datetime.datetime.utcnow().strftime('%Y-%m-%d %H:%M UTC')}")
L.append(f"- Machine: {nproc} cores, {cpu}; load average at the end {' '.join(load)}")
L.append("- Build: Release; runs pinned to one core with `taskset -c 0` when available.")
L.append("- The machine is shared: wall-clock rates suffer when other jobs run, so the CPU-time rate")
L.append("  (frames / (user + sys seconds)) is given too; it is the single-core throughput.\n")
L.append("### `lidar_slam run` on KITTI 2011_09_26_drive_0005 (154 HDL-64E frames)\n")
L.append("| ground | frames | complete | wall Hz | CPU Hz | read | projection | ground | segmentation | features | odometry | mapping | degenerate | skipped | path m | peak RSS MB | drift vs OXTS INS |")
L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for g in ["refined", "lego", "gpf"]:
    p = os.path.join(out, f"kitti_{g}", "run.json")
    if not os.path.exists(p):
        L.append(f"| {g} | failed, see bench-results/kitti_{g}.log |"); continue
    r = json.load(open(p)); st = r["stage_ms"]
    c = cpu_s(os.path.join(out, f"kitti_{g}.time"))
    ms = lambda k: f"{st[k]['mean']:.1f}" if k in st else "-"
    L.append(f"| {g} | {r['frames']} | {r['complete']} | {r['hz']:.1f} | {r['frames']/c:.1f} | {ms('read')} | {ms('projection')} | {ms('ground')} | {ms('segmentation')} | {ms('features')} | {ms('odometry')} | {ms('mapping')} | {r['degenerate_frames']} | {r['skipped_frames']} | {r['path_length_m']:.2f} | {rss_mb(os.path.join(out, f'kitti_{g}.time')):.0f} | {drift(os.path.join(out, f'kitti_{g}'))} |")
L.append("\nStage columns are mean wall milliseconds per frame from run.json.\n")
if sim_ok:
    r = json.load(open(os.path.join(out, "sim_run", "run.json")))
    c = cpu_s(os.path.join(out, "sim_run.time"))
    st = r["stage_ms"]
    L.append("### Simulated VLP-16: offroad_atv, first 1000 frames, --ground refined\n")
    L.append(f"- {r['frames']} frames, wall {r['hz']:.1f} Hz, CPU {r['frames']/c:.1f} Hz, peak RSS {rss_mb(os.path.join(out, 'sim_run.time')):.0f} MB (target < 1024 MB), drift {drift(os.path.join(out, 'sim_run'))} against the simulator's poses")
    L.append("- mean ms per frame: " + ", ".join(f"{k} {v['mean']:.1f}" for k, v in sorted(st.items())) + "\n")
L.append("### Other simulated VLP-16 scenarios, --ground refined\n")
L.append("Each scenario ran several times in a row; rates are the median over the runs, with the")
L.append("slowest and fastest run; mapping ms is the median run's.\n")
L.append("| scenario | frames | runs | wall Hz | wall Hz range | CPU Hz | mapping ms | less-flat features | same trajectory bytes | drift |")
L.append("|---|---|---|---|---|---|---|---|---|---|")
for name in ["campus_slopes", "demo"]:
    first = os.path.join(out, f"sim_{name}_run")
    if not os.path.exists(os.path.join(first, "run.json")):
        L.append(f"| {name} | failed, see bench-results/sim_{name}_run.log |"); continue
    runs = [first]
    while os.path.exists(os.path.join(out, f"sim_{name}_run_{len(runs) + 1}", "run.json")):
        runs.append(os.path.join(out, f"sim_{name}_run_{len(runs) + 1}"))
    rs = [json.load(open(os.path.join(d, "run.json"))) for d in runs]
    hz = [r["hz"] for r in rs]
    cpu = [r["frames"] / cpu_s(d + ".time") for r, d in zip(rs, runs)]
    mid = rs[sorted(range(len(rs)), key=lambda i: hz[i])[len(rs) // 2]]
    trajectories = {open(os.path.join(d, "trajectory.kitti"), "rb").read() for d in runs}
    L.append(f"| {name} | {mid['frames']} | {len(rs)} | {statistics.median(hz):.1f} | {min(hz):.1f} - {max(hz):.1f} | {statistics.median(cpu):.1f} | {mid['stage_ms']['mapping']['mean']:.1f} | {mid['features_mean']['less_flat']:.0f} | {'yes' if len(trajectories) == 1 else 'NO'} | {drift(first)} |")
L.append("")
L.append("### Google Benchmark binaries (tests/bench)\n")
for f in sorted(os.listdir(out)):
    if f.startswith("bench_") and f.endswith(".txt"):
        L.append(f"#### {f[:-4]}\n\n```\n{open(os.path.join(out, f)).read().strip()}\n```\n")
L.append("<!-- bench.sh:end -->")
block = "\n".join(L) + "\n"
text = open(doc).read() if os.path.exists(doc) else "# Performance\n\n"
b, e = text.find("<!-- bench.sh:begin -->"), text.find("<!-- bench.sh:end -->")
if b >= 0 and e > b:
    text = text[:b] + block + text[e + len("<!-- bench.sh:end -->\n"):]
else:
    text = text.rstrip("\n") + "\n\n" + block
open(doc, "w").write(text)
print(f"wrote {doc}")
PY

bash "$here/scripts/bench_sequences.sh" "$build"
