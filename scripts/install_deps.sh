#!/usr/bin/env bash
# Installs exactly the Debian packages lidar_slam needs to build, test and benchmark.
# Idempotent: when every package is already installed it changes nothing.
# Usage (as root on Debian 12): bash scripts/install_deps.sh [--fuzz]
set -euo pipefail

packages=(
  cmake g++ make xz-utils            # toolchain; xz for the packed sample recordings
  libpcl-dev                         # PCD I/O, k-d trees, voxel grids
  libeigen3-dev                      # linear algebra
  libceres-dev                       # least squares (odometry, mapping)
  libgeographiclib-dev               # geodetic -> local ENU
  libpcap-dev                        # Velodyne pcap captures
  libsqlite3-dev                     # ROS 2 .db3 bags
  python3                            # tests/fixtures/write_ros2_bag.py, the independent bag writer
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  snakemake                          # workflow/Snakefile: the study on many cores or Slurm
)
if [[ "${1:-}" == "--fuzz" ]]; then
  packages+=(clang libclang-rt-14-dev)  # libFuzzer + sanitizer runtimes
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[[ $(id -u) -eq 0 ]] || SUDO="sudo"
echo "install_deps: installing ${missing[*]}"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
