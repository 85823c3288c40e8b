#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run calls exactly this):
#   1. installs the Debian packages (idempotent),
#   2. builds Release with warnings on,
#   3. runs every GoogleTest through CTest (unit, real-data integration, CLI),
#   4. runs the drift-regression gate on the simulator and the real KITTI drive,
#   5. runs the tests again under AddressSanitizer + UBSan (binary included), except the
#      slow full-drive runs,
#   6. builds the libFuzzer targets with clang and runs each for 30000 inputs from a fixed seed
#      on the committed corpus, two at a time (scripts/fuzz.sh --check: any finding fails the
#      suite); the run is the same on every machine, so it passes here if it passed there.
# Usage: bash scripts/test.sh [BUILD_DIR]      (default: build)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
cd "$root"
start=$(date +%s)
stage() { echo "=== [$(( $(date +%s) - start ))s] $*"; }

stage "install dependencies"
bash scripts/install_deps.sh --fuzz
stage "build (Release)"
bash scripts/build.sh "$build"
stage "unit and integration tests"
ctest --test-dir "$build" --output-on-failure -j2 --timeout 1200
if [[ -f tests/regression/run_gate.sh ]]; then
  stage "drift regression gate"
  bash tests/regression/run_gate.sh "$build"
fi
if [[ "${LIDAR_SLAM_SKIP_SANITIZERS:-0}" != 1 ]]; then
  stage "sanitizer build (ASan + UBSan) of every test and of the lidar_slam binary"
  asan="$build-asan"
  # -O1 -g1: the sanitizers need no more, and this build is most of the suite's time.
  cmake -S "$root" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DLIDAR_SLAM_SANITIZE=ON \
    -DLIDAR_SLAM_BENCHMARKS=OFF -DLIDAR_SLAM_DATA_DIR="$build/data" > /dev/null
  # The CLI, app and integration tests run the lidar_slam of this build tree as a child
  # (LIDAR_SLAM_BINARY), so the binary is sanitized too and inherits the options below.
  layers=(common config io frontend backend eval report sim app integration)
  targets=(--target lidar_slam)
  for layer in "${layers[@]}"; do
    [[ -n $(ls tests/$layer/*.cpp 2> /dev/null) ]] && targets+=(--target "test_$layer")
  done
  cmake --build "$asan" -j"$(nproc)" "${targets[@]}"
  stage "unit, CLI and integration tests under ASan + UBSan"
  # Left to the Release stage above (they check accuracy over long drives, and exercise no
  # code the short runs miss): SLAM over the whole 154-frame KITTI drive (KittiRun) and over
  # the long simulated drives of tests/app/test_simulated_drift.cpp, 1-2 min each under ASan;
  # Snakemake's run of a study, whose cells are the commands Study.Interrupted... runs; the
  # traffic standstill runs (TrafficStandstill.*; the filter itself is covered by MovingPoints.*).
  # FuzzRegressionOxts.UnlistableDataFolder runs a child with no file descriptors left, in which
  # UBSan's own vptr check cannot work (a false 'invalid vptr'): it runs in the Release stage.
  slow='^(TrafficStandstill\.|FuzzRegressionOxts\.UnlistableDataFolder|KittiRun\.|SimulatedDrift\.|EveryMethod/CorridorDegeneracy\.|DistortedSweeps\.|Study\.Snakemake|SensorAuto\.(Hdl32e|ExplicitColumns))'
  labels=$(IFS='|' && echo "${layers[*]}")
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$asan" --output-on-failure -j2 --timeout 1200 -L "^($labels)\$" -E "$slow"
fi
if [[ "${LIDAR_SLAM_SKIP_FUZZ:-0}" != 1 ]]; then
  stage "fuzz targets (clang, ASan + UBSan): 30000 inputs each from seed 1, two at a time"
  LIDAR_SLAM_FUZZ_BUILD="$build-fuzz" bash scripts/fuzz.sh --check --jobs 2 --runs 30000 120
fi
stage "all tests passed"
