#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/fuzz_*.cpp) with clang + ASan + UBSan into
# build-fuzz and runs each for SECONDS, starting from the committed seeds in
# tests/fuzz/corpus/<target>/ and an empty working corpus, so that a run's figures depend on
# the command and the commit only (and on the machine's speed: runs are time-bounded).
#
# Usage: bash scripts/fuzz.sh [--check] [--jobs N] [--runs N] [SECONDS] [TARGET...]
#   SECONDS   per target (default 60); every target when none is named
#   --jobs N  run N targets at a time (default 1), each under nice -n 19
#   --runs N  stop each target after N inputs, with a fixed mutation seed (-seed=1): the run is
#             then the same on every machine that is fast enough to finish it within SECONDS,
#             so CI cannot fail on a finding this commit's own run did not show
#   --check   CI mode: exit 1 on any finding or build failure, leave docs/FUZZING.md alone
# Without --check the table between the fuzz.sh markers in docs/FUZZING.md is replaced by
# this run's figures (executions, coverage, corpus size, findings per target).
# Findings land in BUILD/fuzz-artifacts/<target>/ (crash-*, leak-*, timeout-*, oom-*);
# reproduce one with: BUILD/<target> <artifact>. Each becomes a test in
# tests/io/test_fuzz_regressions.cpp.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
check=0
jobs=1
runs=0
while (($# > 0)); do
  case $1 in
    --check) check=1 ;;
    --jobs)
      jobs=${2:-}
      shift
      ;;
    --runs)
      runs=${2:-}
      shift
      ;;
    *) break ;;
  esac
  shift
done
seconds=${1:-60}
shift || true
build=${LIDAR_SLAM_FUZZ_BUILD:-$root/build-fuzz}
doc=$root/docs/FUZZING.md
if ! [[ $seconds =~ ^[0-9]+$ && $jobs =~ ^[0-9]+$ && $runs =~ ^[0-9]+$ ]] ||
  ((seconds == 0 || jobs == 0)); then
  echo "usage: $0 [--check] [--jobs N] [--runs N] [SECONDS] [TARGET...]" >&2
  exit 2
fi
if (($# > 0)); then
  targets=("$@")
else
  targets=()
  for src in "$root"/tests/fuzz/fuzz_*.cpp; do
    targets+=("$(basename "$src" .cpp)")
  done
fi
bounded=()
((runs > 0)) && bounded=(-runs="$runs" -seed=1)
command_line="bash scripts/fuzz.sh --jobs $jobs${bounded:+ --runs $runs} $seconds${*:+ $*}"

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DLIDAR_SLAM_FUZZ=ON -DLIDAR_SLAM_TESTS=OFF -DLIDAR_SLAM_BENCHMARKS=OFF "${launcher[@]}" > /dev/null
build_targets=()
for t in "${targets[@]}"; do build_targets+=(--target "$t"); done
mkdir -p "$build/fuzz-logs"
if ! cmake --build "$build" -j2 "${build_targets[@]}" > "$build/fuzz-logs/build.log" 2>&1; then
  tail -20 "$build/fuzz-logs/build.log" >&2
  echo "fuzz.sh: build failed, see $build/fuzz-logs/build.log" >&2
  exit 1
fi

# Leaks are findings too; UBSan stops at the first report so it is recorded as a crash.
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1

# One target: fresh working corpus, the committed seeds read-only after it (libFuzzer adds
# new inputs to the first folder only). -timeout: one input taking 30 s of wall time is a
# hang (10 s gave a false finding: a fuzz_config input of 0.09 s CPU, starved past 10 s in a
# niced run on the shared machine); -rss_limit_mb: a parser that sizes a buffer from a
# header must not take more than 2 GB.
run_target() {
  local t=$1 artifacts=$build/fuzz-artifacts/$1 corpus=$build/fuzz-corpus/$1
  rm -rf "$corpus"
  mkdir -p "$artifacts" "$corpus"
  local status=0
  nice -n 19 "$build/$t" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
    -print_final_stats=1 "${bounded[@]}" -artifact_prefix="$artifacts/" "$corpus" "$root/tests/fuzz/corpus/$t" \
    > "$build/fuzz-logs/$t.log" 2>&1 || status=$?
  echo "$status" > "$build/fuzz-logs/$t.status"
}

for t in "${targets[@]}"; do
  mkdir -p "$build/fuzz-artifacts/$t"
  find "$build/fuzz-artifacts/$t" -type f | wc -l > "$build/fuzz-logs/$t.before"
done
started=$(date +%s)
running=0
for t in "${targets[@]}"; do
  if ((running == jobs)); then
    wait -n || true
    running=$((running - 1))
  fi
  run_target "$t" &
  running=$((running + 1))
done
wait || true
elapsed=$(($(date +%s) - started))

# One summary row per target: seconds, executions, cov, ft, corpus files, findings.
summary() {
  local t=$1 log=$build/fuzz-logs/$1.log
  local status execs secs last cov ft files found kind
  status=$(cat "$build/fuzz-logs/$t.status")
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  secs=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
  files=$(find "$build/fuzz-corpus/$t" -type f | wc -l)
  found=$(($(find "$build/fuzz-artifacts/$t" -type f | wc -l) - $(cat "$build/fuzz-logs/$t.before")))
  if ((status != 0 || found != 0)); then
    kind=$(grep -m1 -oE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer): [a-zA-Z-]+|runtime error: .{0,60}|deadly signal' "$log" || echo "exit $status")
    echo "| $t | ${secs:-?} | ${execs:-?} | ${cov:-?} | ${ft:-?} | $files | $found: $kind |"
  else
    echo "| $t | ${secs:-?} | ${execs:-?} | ${cov:-?} | ${ft:-?} | $files | 0 |"
  fi
}

rows=()
failed=0
for t in "${targets[@]}"; do
  row=$(summary "$t")
  rows+=("$row")
  [[ $row == *"| 0 |" ]] || failed=1
done
header="| target | seconds | executions | cov | ft | corpus files | findings |"
printf '%s\n|---|---|---|---|---|---|---|\n' "$header"
printf '%s\n' "${rows[@]}"
echo "fuzz.sh: ${#targets[@]} targets, $jobs at a time, ${elapsed} s wall"

if ((check)); then
  ((failed == 0)) || echo "fuzz.sh: findings above; logs in $build/fuzz-logs" >&2
  exit "$failed"
fi

# docs/FUZZING.md: replace the table between the markers with this run's.
commit=$(git -C "$root" rev-parse --short HEAD 2> /dev/null || echo unknown)
dirty=$(git -C "$root" status --porcelain -- src include tests/fuzz 2> /dev/null | head -1)
[[ -n $dirty ]] && commit="$commit + uncommitted changes"
tmp=$(mktemp)
{
  sed '/<!-- fuzz.sh:begin -->/,$d' "$doc"
  echo '<!-- fuzz.sh:begin -->'
  echo "\`$command_line\` at $commit ($(date -u +%Y-%m-%dT%H:%MZ), ${elapsed} s wall on $(nproc) cores):"
  echo
  echo "$header"
  echo '|---|---|---|---|---|---|---|'
  printf '%s\n' "${rows[@]}"
  sed -n '/<!-- fuzz.sh:end -->/,$p' "$doc"
} > "$tmp"
grep -q '<!-- fuzz.sh:end -->' "$tmp" || echo '<!-- fuzz.sh:end -->' >> "$tmp"
mv "$tmp" "$doc"
echo "fuzz.sh: table written to $doc"
exit "$failed"
