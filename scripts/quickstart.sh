#!/usr/bin/env bash
# Quick start on a fresh Debian 12 machine (as root): installs the packages, builds the
# lidar_slam binary only (no tests or benchmarks), simulates the paper's setting, the 670 m
# offroad_atv trail (an ATV starting on an 8 deg roll / 6 deg pitch slope, RTK-GPS log with
# float and lost stretches), and runs the main job on it: every ground method through the same
# SLAM back end, scored against the RTK-GPS log (gps.nmea), as the paper's drift table.
# Results: out/offroad_atv (the sequence) and out/compare_atv (table.md, plots, report.md).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash scripts/install_deps.sh
# Configured like scripts/build.sh (so scripts/test.sh reuses the folder), one target built.
cmake -S "$root" -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target lidar_slam
bin=build/lidar_slam
$bin simulate --scenario data_samples/scenarios/offroad_atv.yaml --out out/offroad_atv --force
$bin compare --config out/offroad_atv/config.yaml --input out/offroad_atv \
  --gps out/offroad_atv/gps.nmea --methods lego,refined,gpf --out out/compare_atv --force
echo
cat out/compare_atv/table.md
echo
echo "The paper (ATV, 669.93 m): LeGO-LOAM 2.739 %, refined 0.950 %."
echo "Report: out/compare_atv/report.md (plots: trajectories.svg, error_over_distance.svg)"
