#!/usr/bin/env bash
# Quick start on a fresh Debian 12 machine (as root): installs the packages, builds, makes the
# embedded demo sequence with the simulator and runs the main job on it: every ground method
# through the same SLAM back end, scored against the exact ground truth, as a drift table.
# Results: out/demo (the sequence) and out/compare_demo (table.md, plots, report.md).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash scripts/install_deps.sh
bash scripts/build.sh build
bin=build/lidar_slam
$bin simulate --scenario data_samples/scenarios/demo.yaml --out out/demo --force
$bin compare --config out/demo/config.yaml --input out/demo --gt-poses out/demo/poses.tum \
  --methods lego,refined,gpf --out out/compare_demo --force
echo
cat out/compare_demo/table.md
echo
echo "Report: out/compare_demo/report.md (plots: trajectories.svg, error_over_distance.svg)"
