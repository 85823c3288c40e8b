#!/usr/bin/env bash
# Installs exactly the Debian packages lidar_slam needs to build, test and benchmark, and the
# npm packages of the independent MCAP fixture writer (tests/fixtures/package-lock.json).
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
  libzstd-dev liblz4-dev zlib1g-dev  # MCAP bags: chunk compression, CRC-32
  nodejs                             # tests/fixtures/write_mcap.js (@mcap/core), the MCAP writer
  libtbb-dev                         # oneTBB: compare's methods and a run's frames on --jobs threads
  librosbag-storage-dev              # ROS 1 .bag files (rosbag_storage: none/bz2/lz4 chunks)
  libclass-loader-dev libtinyxml2-dev librcpputils-dev libament-index-cpp-dev  # what
                                     # rosbag/bag.h includes through pluginlib, not Depends
  python3-rosbag python3-sensor-msgs # tests/fixtures/write_ros1_bag.py, the ROS 1 writer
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
# Debian's nodejs comes without npm; other builds of nodejs bring their own (and conflict
# with Debian's npm package), so npm is asked for only when the command is missing.
[[ " ${missing[*]} " == *" nodejs "* ]] || command -v npm > /dev/null || missing+=(npm)

SUDO=""
[[ $(id -u) -eq 0 ]] || SUDO="sudo"
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install_deps: all ${#packages[@]} packages present"
else
  echo "install_deps: installing ${missing[*]}"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
  command -v npm > /dev/null ||
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends npm
fi

# The npm packages exactly as locked, installed again only when the lock file changed.
fixtures=$(cd "$(dirname "${BASH_SOURCE[0]}")/../tests/fixtures" && pwd)
if cmp -s "$fixtures/package-lock.json" "$fixtures/node_modules/.installed-lock.json"; then
  echo "install_deps: npm packages of tests/fixtures present"
else
  echo "install_deps: npm ci in tests/fixtures"
  npm ci --prefix "$fixtures" --no-audit --no-fund
  cp "$fixtures/package-lock.json" "$fixtures/node_modules/.installed-lock.json"
fi
