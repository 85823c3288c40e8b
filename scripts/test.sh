#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run calls exactly this):
#   1. installs the Debian packages (idempotent),
#   2. builds Release with warnings on,
#   3. runs every GoogleTest through CTest (unit, real-data integration, CLI),
#   4. runs the drift-regression gate on the simulator and the real KITTI drive,
#   5. runs the parser and core unit tests again under AddressSanitizer + UBSan.
# Usage: bash scripts/test.sh [BUILD_DIR]      (default: build)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
cd "$root"
start=$(date +%s)
stage() { echo "=== [$(( $(date +%s) - start ))s] $*"; }

stage "install dependencies"
bash scripts/install_deps.sh
stage "build (Release)"
bash scripts/build.sh "$build"
stage "unit and integration tests"
ctest --test-dir "$build" --output-on-failure -j2 --timeout 1200
if [[ -f tests/regression/run_gate.sh ]]; then
  stage "drift regression gate"
  bash tests/regression/run_gate.sh "$build"
fi
if [[ "${LIDAR_SLAM_SKIP_SANITIZERS:-0}" != 1 ]]; then
  stage "sanitizer build (ASan + UBSan) of the unit tests"
  asan="$build-asan"
  cmake -S "$root" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIDAR_SLAM_SANITIZE=ON \
    -DLIDAR_SLAM_BENCHMARKS=OFF -DLIDAR_SLAM_DATA_DIR="$build/data" > /dev/null
  targets=()
  for t in test_common test_config test_io test_eval test_frontend test_sim; do
    [[ -n $(ls tests/${t#test_}/*.cpp 2>/dev/null) ]] && targets+=(--target "$t")
  done
  cmake --build "$asan" -j"$(nproc)" "${targets[@]}"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$asan" --output-on-failure -j2 --timeout 1200 \
    -L '^(common|config|io|eval|frontend|sim)$' -E '^CliSimulate\.'  # CLI tests need the binary
fi
stage "all tests passed"
