#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/fuzz_*.cpp) with clang + ASan + UBSan into
# build-fuzz and runs each for SECONDS, one after the other (one core: the machine is shared).
# Prints executions, coverage and findings per target and records them in docs/FUZZING.md:
# the table between the fuzz.sh markers is the latest run, and one row per target and run is
# appended to the run log, so the total time each target has been fuzzed stays on record.
#
# Usage: bash scripts/fuzz.sh [SECONDS] [TARGET...]      (default: 60 s, every target)
# Findings land in build-fuzz/fuzz-artifacts/<target>/ (crash-*, leak-*, timeout-*, oom-*);
# reproduce one with: build-fuzz/<target> <artifact>. Each becomes a test in
# tests/io/test_fuzz_regressions.cpp.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
shift || true
build=${LIDAR_SLAM_FUZZ_BUILD:-$root/build-fuzz}
doc=$root/docs/FUZZING.md

if ! [[ $seconds =~ ^[0-9]+$ ]] || ((seconds == 0)); then
  echo "usage: $0 [SECONDS] [TARGET...]" >&2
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

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DLIDAR_SLAM_FUZZ=ON -DLIDAR_SLAM_TESTS=OFF -DLIDAR_SLAM_BENCHMARKS=OFF > /dev/null

# Leaks are findings too; UBSan stops at the first report so it is recorded as a crash.
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1

# One fuzzer on one core (LIDAR_SLAM_FUZZ_CPU, default 1): the other core stays free for
# builds and tests of the engineers sharing the machine.
pin=()
command -v taskset > /dev/null && pin=(taskset -c "${LIDAR_SLAM_FUZZ_CPU:-1}")

commit=$(git -C "$root" rev-parse --short HEAD 2> /dev/null || echo unknown)
stamp=$(date -u +%Y-%m-%dT%H:%MZ)
rows=()
printf '%-20s %8s %12s %8s %8s  %s\n' target seconds executions cov ft findings
for t in "${targets[@]}"; do
  log=$build/fuzz-logs/$t.log
  artifacts=$build/fuzz-artifacts/$t
  corpus=$build/fuzz-corpus/$t
  seeds=$root/tests/fuzz/corpus/$t
  mkdir -p "$(dirname "$log")" "$artifacts" "$corpus" "$seeds"
  if ! cmake --build "$build" --target "$t" -j2 > "$log.build" 2>&1; then
    printf '%-20s build failed, see %s\n' "$t" "$log.build"
    rows+=("| $stamp | $t | 0 | 0 | - | - | build failed | $commit |")
    continue
  fi
  before=$(find "$artifacts" -type f | wc -l)
  started=$(date +%s)
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: a parser that sizes a buffer from
  # a header must not be able to take more than 2 GB; both end the run with an artifact.
  set +e
  "${pin[@]}" "$build/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$corpus" "$seeds" > "$log" 2>&1
  status=$?
  set -e
  elapsed=$(($(date +%s) - started))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
  found=$(($(find "$artifacts" -type f | wc -l) - before))
  if ((status != 0)); then
    kind=$(grep -m1 -oE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer): [a-zA-Z-]+|runtime error: .{0,60}|deadly signal' "$log" || echo "exit $status")
    finding="$found new: $kind"
  else
    finding="$found new"
  fi
  printf '%-20s %8s %12s %8s %8s  %s\n' "$t" "$elapsed" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$finding"
  rows+=("| $stamp | $t | $elapsed | ${execs:-?} | ${cov:-?} | ${ft:-?} | $finding | $commit |")
done

# docs/FUZZING.md: refresh the latest-run table, append to the run log, recompute totals.
mkdir -p "$(dirname "$doc")"
[[ -f $doc ]] || printf '# Fuzzing\n\n' > "$doc"
grep -q '<!-- fuzz.sh:log -->' "$doc" || printf '\n## Run log (appended by scripts/fuzz.sh)\n\n| date | target | seconds | executions | cov | ft | findings | commit |\n|---|---|---|---|---|---|---|---|\n<!-- fuzz.sh:log -->\n' >> "$doc"
tmp=$(mktemp)
{
  sed '/<!-- fuzz.sh:log -->/,$d' "$doc"
  printf '%s\n' "${rows[@]}"
  sed -n '/<!-- fuzz.sh:log -->/,$p' "$doc"
} > "$tmp"
# Totals per target over the whole log (seconds and executions summed, coverage the maximum).
totals=$(sed -n '/^## Run log/,/<!-- fuzz.sh:log -->/p' "$tmp" | awk -F'|' '
  NF > 8 && $3 ~ /fuzz_/ {
    t = $3; gsub(/ /, "", t); s[t] += $4; e[t] += $5; c = $6 + 0; if (c > m[t]) m[t] = c
    if (!(t in seen)) { seen[t] = 1; order[n++] = t }
  }
  END {
    print "| target | total seconds | total executions | max cov |"
    print "|---|---|---|---|"
    for (i = 0; i < n; ++i) { t = order[i]; printf "| %s | %d | %d | %d |\n", t, s[t], e[t], m[t] }
  }')
{
  sed '/<!-- fuzz.sh:totals:begin -->/,/<!-- fuzz.sh:totals:end -->/d' "$tmp" |
    sed '/^## Run log/,$d'
  printf '<!-- fuzz.sh:totals:begin -->\n## Totals (computed by scripts/fuzz.sh from the run log)\n\n%s\n<!-- fuzz.sh:totals:end -->\n\n' "$totals"
  sed -n '/^## Run log/,$p' "$tmp"
} > "$doc"
rm -f "$tmp"
# Collapse the blank lines the rewrite may leave before the totals heading.
sed -i '/^$/N;/^\n$/D' "$doc"
echo "summary written to $doc"
